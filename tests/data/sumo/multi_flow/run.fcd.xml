<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="mper.0" speed="0.000000" pos="5.100000" lane="mid_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="mper.0" speed="2.450429" pos="7.550429" lane="mid_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="mper.0" speed="4.404509" pos="11.954938" lane="mid_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="mper.0" speed="6.212723" pos="18.167661" lane="mid_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="mper.0" speed="8.678934" pos="26.846595" lane="mid_0"/>
        <vehicle id="zp.0" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="mper.0" speed="11.105525" pos="37.952120" lane="mid_0"/>
        <vehicle id="zp.0" speed="1.514705" pos="6.614705" lane="west_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="bp.0" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.0" speed="12.978482" pos="50.930603" lane="mid_0"/>
        <vehicle id="zp.0" speed="3.552401" pos="10.167106" lane="west_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="bp.0" speed="2.113098" pos="7.213098" lane="east_0"/>
        <vehicle id="mper.0" speed="12.859120" pos="63.789723" lane="mid_0"/>
        <vehicle id="zp.0" speed="6.016166" pos="16.183272" lane="west_0"/>
        <vehicle id="zp.1" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="bp.0" speed="3.677592" pos="10.890690" lane="east_0"/>
        <vehicle id="mper.0" speed="12.948115" pos="76.737838" lane="mid_0"/>
        <vehicle id="zp.0" speed="8.574859" pos="24.758131" lane="west_0"/>
        <vehicle id="zp.1" speed="1.631967" pos="6.731967" lane="west_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="bp.0" speed="5.041663" pos="15.932353" lane="east_0"/>
        <vehicle id="mper.0" speed="12.746606" pos="89.484444" lane="mid_0"/>
        <vehicle id="mper.1" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.0" speed="10.358653" pos="35.116784" lane="west_0"/>
        <vehicle id="zp.1" speed="3.763316" pos="10.495284" lane="west_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="bp.0" speed="7.403198" pos="23.335551" lane="east_0"/>
        <vehicle id="mper.0" speed="12.117540" pos="101.601984" lane="mid_0"/>
        <vehicle id="mper.1" speed="1.483121" pos="6.583121" lane="mid_0"/>
        <vehicle id="zp.0" speed="12.718909" pos="47.835693" lane="west_0"/>
        <vehicle id="zp.1" speed="5.896212" pos="16.391496" lane="west_0"/>
        <vehicle id="zp.2" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="bp.0" speed="9.051606" pos="32.387157" lane="east_0"/>
        <vehicle id="bp.1" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.0" speed="13.074723" pos="114.676707" lane="mid_0"/>
        <vehicle id="mper.1" speed="3.217204" pos="9.800325" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.506180" pos="62.341873" lane="west_0"/>
        <vehicle id="zp.1" speed="7.704202" pos="24.095698" lane="west_0"/>
        <vehicle id="zp.2" speed="2.265942" pos="7.365942" lane="west_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="bp.0" speed="10.638008" pos="43.025165" lane="east_0"/>
        <vehicle id="bp.1" speed="1.821744" pos="6.921744" lane="east_0"/>
        <vehicle id="mper.0" speed="13.113318" pos="127.790025" lane="mid_0"/>
        <vehicle id="mper.1" speed="5.113693" pos="14.914018" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.379556" pos="76.721429" lane="west_0"/>
        <vehicle id="zp.1" speed="9.420300" pos="33.515998" lane="west_0"/>
        <vehicle id="zp.2" speed="4.334148" pos="11.700090" lane="west_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="ap.0" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.0" speed="12.462103" pos="55.487268" lane="east_0"/>
        <vehicle id="bp.1" speed="4.218920" pos="11.140664" lane="east_0"/>
        <vehicle id="mper.0" speed="12.376115" pos="140.166141" lane="mid_0"/>
        <vehicle id="mper.1" speed="7.675975" pos="22.589993" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.524141" pos="91.245570" lane="west_0"/>
        <vehicle id="zp.1" speed="11.357427" pos="44.873425" lane="west_0"/>
        <vehicle id="zp.2" speed="5.742253" pos="17.442343" lane="west_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="ap.0" speed="1.779023" pos="6.879023" lane="west_0"/>
        <vehicle id="bp.0" speed="14.482520" pos="69.969788" lane="east_0"/>
        <vehicle id="bp.1" speed="6.616127" pos="17.756791" lane="east_0"/>
        <vehicle id="mper.0" speed="12.398610" pos="152.564751" lane="mid_0"/>
        <vehicle id="mper.1" speed="9.322102" pos="31.912096" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.968277" pos="105.213846" lane="west_0"/>
        <vehicle id="zp.1" speed="11.969313" pos="56.842738" lane="west_0"/>
        <vehicle id="zp.2" speed="7.093569" pos="24.535911" lane="west_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="ap.0" speed="3.686599" pos="10.565622" lane="west_0"/>
        <vehicle id="bp.0" speed="16.007435" pos="85.977222" lane="east_0"/>
        <vehicle id="bp.1" speed="9.140618" pos="26.897409" lane="east_0"/>
        <vehicle id="mper.0" speed="12.846093" pos="165.410844" lane="mid_0"/>
        <vehicle id="mper.1" speed="11.408667" pos="43.320763" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.297862" pos="119.511708" lane="west_0"/>
        <vehicle id="zp.1" speed="11.201656" pos="68.044394" lane="west_0"/>
        <vehicle id="zp.2" speed="9.137622" pos="33.673533" lane="west_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="ap.0" speed="6.055902" pos="16.621524" lane="west_0"/>
        <vehicle id="bp.0" speed="15.540378" pos="101.517601" lane="east_0"/>
        <vehicle id="bp.1" speed="10.614589" pos="37.511998" lane="east_0"/>
        <vehicle id="mper.0" speed="12.980309" pos="178.391153" lane="mid_0"/>
        <vehicle id="mper.1" speed="12.966006" pos="56.286769" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.743966" pos="134.255674" lane="west_0"/>
        <vehicle id="zp.1" speed="12.012636" pos="80.057030" lane="west_0"/>
        <vehicle id="zp.2" speed="11.454353" pos="45.127886" lane="west_0"/>
        <vehicle id="zp.3" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="ap.0" speed="8.136109" pos="24.757633" lane="west_0"/>
        <vehicle id="bp.0" speed="15.703581" pos="117.221181" lane="east_0"/>
        <vehicle id="bp.1" speed="12.433140" pos="49.945138" lane="east_0"/>
        <vehicle id="mper.0" speed="13.157215" pos="191.548368" lane="mid_0"/>
        <vehicle id="mper.1" speed="14.739903" pos="71.026672" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.646755" pos="147.902429" lane="west_0"/>
        <vehicle id="zp.1" speed="11.285987" pos="91.343017" lane="west_0"/>
        <vehicle id="zp.2" speed="11.708012" pos="56.835898" lane="west_0"/>
        <vehicle id="zp.3" speed="1.453628" pos="6.553628" lane="west_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="ap.0" speed="10.458136" pos="35.215770" lane="west_0"/>
        <vehicle id="bp.0" speed="15.951675" pos="133.172857" lane="east_0"/>
        <vehicle id="bp.1" speed="13.382039" pos="63.327176" lane="east_0"/>
        <vehicle id="mper.0" speed="12.563337" pos="4.111705" lane="east_0"/>
        <vehicle id="mper.1" speed="14.996700" pos="86.023371" lane="mid_0"/>
        <vehicle id="mper.2" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.225793" pos="162.128222" lane="west_0"/>
        <vehicle id="zp.1" speed="11.399534" pos="102.742551" lane="west_0"/>
        <vehicle id="zp.2" speed="12.881087" pos="69.716984" lane="west_0"/>
        <vehicle id="zp.3" speed="3.437172" pos="9.990801" lane="west_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="ap.0" speed="12.016668" pos="47.232438" lane="west_0"/>
        <vehicle id="ap.1" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.0" speed="15.291247" pos="148.464104" lane="east_0"/>
        <vehicle id="bp.1" speed="14.275773" pos="77.602949" lane="east_0"/>
        <vehicle id="mper.0" speed="13.098552" pos="17.210257" lane="east_0"/>
        <vehicle id="mper.1" speed="13.829486" pos="99.852857" lane="mid_0"/>
        <vehicle id="mper.2" speed="1.473357" pos="6.573357" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.063587" pos="176.191810" lane="west_0"/>
        <vehicle id="zp.1" speed="12.225804" pos="114.968355" lane="west_0"/>
        <vehicle id="zp.2" speed="12.753478" pos="82.470462" lane="west_0"/>
        <vehicle id="zp.3" speed="5.440857" pos="15.431658" lane="west_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="ap.0" speed="14.280683" pos="61.513121" lane="west_0"/>
        <vehicle id="ap.1" speed="1.735694" pos="6.835694" lane="west_0"/>
        <vehicle id="bp.0" speed="14.876519" pos="163.340623" lane="east_0"/>
        <vehicle id="bp.1" speed="13.363935" pos="90.966884" lane="east_0"/>
        <vehicle id="mper.0" speed="12.089712" pos="29.299969" lane="east_0"/>
        <vehicle id="mper.1" speed="14.348138" pos="114.200995" lane="mid_0"/>
        <vehicle id="mper.2" speed="3.786019" pos="10.359376" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.708510" pos="190.900319" lane="west_0"/>
        <vehicle id="zp.1" speed="11.103846" pos="126.072201" lane="west_0"/>
        <vehicle id="zp.2" speed="12.551486" pos="95.021949" lane="west_0"/>
        <vehicle id="zp.3" speed="6.930158" pos="22.361816" lane="west_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="ap.0" speed="15.531367" pos="77.044488" lane="west_0"/>
        <vehicle id="ap.1" speed="3.603859" pos="10.439552" lane="west_0"/>
        <vehicle id="bp.0" speed="14.917283" pos="178.257906" lane="east_0"/>
        <vehicle id="bp.1" speed="14.026492" pos="104.993376" lane="east_0"/>
        <vehicle id="bp.2" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.0" speed="13.170875" pos="42.470844" lane="east_0"/>
        <vehicle id="mper.1" speed="14.226012" pos="128.427007" lane="mid_0"/>
        <vehicle id="mper.2" speed="5.859533" pos="16.218909" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.851478" pos="204.751798" lane="west_0"/>
        <vehicle id="zp.1" speed="11.118391" pos="137.190592" lane="west_0"/>
        <vehicle id="zp.2" speed="12.431542" pos="107.453491" lane="west_0"/>
        <vehicle id="zp.3" speed="8.439463" pos="30.801279" lane="west_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="ap.0" speed="15.093008" pos="92.137496" lane="west_0"/>
        <vehicle id="ap.1" speed="6.068629" pos="16.508181" lane="west_0"/>
        <vehicle id="ap.2" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.0" speed="15.901030" pos="194.158936" lane="east_0"/>
        <vehicle id="bp.1" speed="13.012658" pos="118.006034" lane="east_0"/>
        <vehicle id="bp.2" speed="1.797274" pos="6.897274" lane="east_0"/>
        <vehicle id="mper.0" speed="12.933461" pos="55.404305" lane="east_0"/>
        <vehicle id="mper.1" speed="14.315510" pos="142.742517" lane="mid_0"/>
        <vehicle id="mper.2" speed="8.048607" pos="24.267516" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.421139" pos="219.172936" lane="west_0"/>
        <vehicle id="zp.1" speed="12.032966" pos="149.223558" lane="west_0"/>
        <vehicle id="zp.2" speed="11.753654" pos="119.207145" lane="west_0"/>
        <vehicle id="zp.3" speed="10.742280" pos="41.543559" lane="west_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="ap.0" speed="13.552243" pos="105.689739" lane="west_0"/>
        <vehicle id="ap.1" speed="7.635681" pos="24.143862" lane="west_0"/>
        <vehicle id="ap.2" speed="1.323476" pos="6.423476" lane="west_0"/>
        <vehicle id="bp.1" speed="13.507384" pos="131.513418" lane="east_0"/>
        <vehicle id="bp.2" speed="4.388088" pos="11.285362" lane="east_0"/>
        <vehicle id="mper.0" speed="12.489704" pos="67.894008" lane="east_0"/>
        <vehicle id="mper.1" speed="14.851104" pos="157.593620" lane="mid_0"/>
        <vehicle id="mper.2" speed="10.548946" pos="34.816462" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.262345" pos="233.435282" lane="west_0"/>
        <vehicle id="zp.1" speed="11.976049" pos="161.199607" lane="west_0"/>
        <vehicle id="zp.2" speed="12.078616" pos="131.285760" lane="west_0"/>
        <vehicle id="zp.3" speed="11.977042" pos="53.520601" lane="west_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="ap.0" speed="13.076386" pos="118.766125" lane="west_0"/>
        <vehicle id="ap.1" speed="9.887988" pos="34.031850" lane="west_0"/>
        <vehicle id="ap.2" speed="3.253017" pos="9.676493" lane="west_0"/>
        <vehicle id="bp.1" speed="13.741004" pos="145.254422" lane="east_0"/>
        <vehicle id="bp.2" speed="6.609490" pos="17.894852" lane="east_0"/>
        <vehicle id="mper.0" speed="13.141906" pos="81.035914" lane="east_0"/>
        <vehicle id="mper.1" speed="14.530021" pos="172.123641" lane="mid_0"/>
        <vehicle id="mper.2" speed="12.052754" pos="46.869216" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.603400" pos="247.038681" lane="west_0"/>
        <vehicle id="zp.1" speed="12.120126" pos="173.319733" lane="west_0"/>
        <vehicle id="zp.2" speed="11.887846" pos="143.173606" lane="west_0"/>
        <vehicle id="zp.3" speed="11.767285" pos="65.287886" lane="west_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="ap.0" speed="12.621119" pos="131.387244" lane="west_0"/>
        <vehicle id="ap.1" speed="11.641401" pos="45.673251" lane="west_0"/>
        <vehicle id="ap.2" speed="4.583595" pos="14.260088" lane="west_0"/>
        <vehicle id="ap.3" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.1" speed="13.620326" pos="158.874748" lane="east_0"/>
        <vehicle id="bp.2" speed="8.689671" pos="26.584523" lane="east_0"/>
        <vehicle id="mper.0" speed="12.376478" pos="93.412392" lane="east_0"/>
        <vehicle id="mper.1" speed="14.221743" pos="186.345383" lane="mid_0"/>
        <vehicle id="mper.2" speed="12.711373" pos="59.580589" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.226477" pos="261.265158" lane="west_0"/>
        <vehicle id="zp.1" speed="12.163299" pos="185.483033" lane="west_0"/>
        <vehicle id="zp.2" speed="12.403694" pos="155.577300" lane="west_0"/>
        <vehicle id="zp.3" speed="11.747322" pos="77.035208" lane="west_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="ap.0" speed="12.703079" pos="144.090323" lane="west_0"/>
        <vehicle id="ap.1" speed="10.921994" pos="56.595245" lane="west_0"/>
        <vehicle id="ap.2" speed="6.260295" pos="20.520383" lane="west_0"/>
        <vehicle id="ap.3" speed="1.098328" pos="6.198328" lane="west_0"/>
        <vehicle id="bp.1" speed="14.121191" pos="172.995939" lane="east_0"/>
        <vehicle id="bp.2" speed="10.909883" pos="37.494405" lane="east_0"/>
        <vehicle id="mper.0" speed="13.111222" pos="106.523614" lane="east_0"/>
        <vehicle id="mper.1" speed="14.263907" pos="0.609290" lane="east_0"/>
        <vehicle id="mper.2" speed="12.552089" pos="72.132678" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.744074" pos="275.009232" lane="west_0"/>
        <vehicle id="zp.1" speed="11.936819" pos="197.419852" lane="west_0"/>
        <vehicle id="zp.2" speed="11.990493" pos="167.567793" lane="west_0"/>
        <vehicle id="zp.3" speed="11.174549" pos="88.209757" lane="west_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="ap.0" speed="13.215314" pos="157.305637" lane="west_0"/>
        <vehicle id="ap.1" speed="11.487180" pos="68.082425" lane="west_0"/>
        <vehicle id="ap.2" speed="8.736831" pos="29.257215" lane="west_0"/>
        <vehicle id="ap.3" speed="2.630112" pos="8.828440" lane="west_0"/>
        <vehicle id="bp.1" speed="13.036651" pos="186.032590" lane="east_0"/>
        <vehicle id="bp.2" speed="12.695659" pos="50.190064" lane="east_0"/>
        <vehicle id="mper.0" speed="12.695617" pos="119.219231" lane="east_0"/>
        <vehicle id="mper.1" speed="14.477759" pos="15.087049" lane="east_0"/>
        <vehicle id="mper.2" speed="13.290093" pos="85.422771" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.984810" pos="288.994042" lane="west_0"/>
        <vehicle id="zp.1" speed="12.161098" pos="209.580950" lane="west_0"/>
        <vehicle id="zp.2" speed="11.725234" pos="179.293027" lane="west_0"/>
        <vehicle id="zp.3" speed="11.111750" pos="99.321507" lane="west_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="ap.0" speed="11.853627" pos="169.159264" lane="west_0"/>
        <vehicle id="ap.1" speed="11.592055" pos="79.674480" lane="west_0"/>
        <vehicle id="ap.2" speed="11.136977" pos="40.394191" lane="west_0"/>
        <vehicle id="ap.3" speed="5.162292" pos="13.990733" lane="west_0"/>
        <vehicle id="ap.4" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.2" speed="12.194360" pos="62.384425" lane="east_0"/>
        <vehicle id="mper.0" speed="12.151158" pos="131.370389" lane="east_0"/>
        <vehicle id="mper.1" speed="14.811074" pos="29.898123" lane="east_0"/>
        <vehicle id="mper.2" speed="13.314004" pos="98.736775" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.298024" pos="3.292066" lane="mid_0"/>
        <vehicle id="zp.1" speed="10.989601" pos="220.570550" lane="west_0"/>
        <vehicle id="zp.2" speed="12.293827" pos="191.586855" lane="west_0"/>
        <vehicle id="zp.3" speed="12.116259" pos="111.437766" lane="west_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="ap.0" speed="12.818387" pos="181.977651" lane="west_0"/>
        <vehicle id="ap.1" speed="10.569364" pos="90.243843" lane="west_0"/>
        <vehicle id="ap.2" speed="12.575249" pos="52.969440" lane="west_0"/>
        <vehicle id="ap.3" speed="7.548787" pos="21.539520" lane="west_0"/>
        <vehicle id="ap.4" speed="1.045375" pos="6.145375" lane="west_0"/>
        <vehicle id="bp.2" speed="12.329757" pos="74.714182" lane="east_0"/>
        <vehicle id="mper.0" speed="12.674686" pos="144.045075" lane="east_0"/>
        <vehicle id="mper.1" speed="13.792450" pos="43.690573" lane="east_0"/>
        <vehicle id="mper.2" speed="12.679098" pos="111.415873" lane="mid_0"/>
        <vehicle id="mper.3" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.650634" pos="16.942700" lane="mid_0"/>
        <vehicle id="zp.1" speed="10.960299" pos="231.530849" lane="west_0"/>
        <vehicle id="zp.2" speed="12.080169" pos="203.667023" lane="west_0"/>
        <vehicle id="zp.3" speed="11.157412" pos="122.595178" lane="west_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="ap.0" speed="12.370344" pos="194.347995" lane="west_0"/>
        <vehicle id="ap.1" speed="11.336012" pos="101.579855" lane="west_0"/>
        <vehicle id="ap.2" speed="13.409301" pos="66.378741" lane="west_0"/>
        <vehicle id="ap.3" speed="9.600116" pos="31.139636" lane="west_0"/>
        <vehicle id="ap.4" speed="3.311547" pos="9.456922" lane="west_0"/>
        <vehicle id="bp.2" speed="12.391470" pos="87.105652" lane="east_0"/>
        <vehicle id="mper.0" speed="12.401748" pos="156.446823" lane="east_0"/>
        <vehicle id="mper.1" speed="15.010264" pos="58.700838" lane="east_0"/>
        <vehicle id="mper.2" speed="13.093410" pos="124.509283" lane="mid_0"/>
        <vehicle id="mper.3" speed="2.042415" pos="7.142415" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.311983" pos="31.254683" lane="mid_0"/>
        <vehicle id="zp.1" speed="12.067802" pos="243.598651" lane="west_0"/>
        <vehicle id="zp.2" speed="12.152080" pos="215.819104" lane="west_0"/>
        <vehicle id="zp.3" speed="11.374776" pos="133.969955" lane="west_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="ap.0" speed="12.019592" pos="206.367586" lane="west_0"/>
        <vehicle id="ap.1" speed="11.611791" pos="113.191646" lane="west_0"/>
        <vehicle id="ap.2" speed="12.880897" pos="79.259638" lane="west_0"/>
        <vehicle id="ap.3" speed="10.284368" pos="41.424004" lane="west_0"/>
        <vehicle id="ap.4" speed="5.896102" pos="15.353024" lane="west_0"/>
        <vehicle id="ap.5" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.2" speed="12.208454" pos="99.314106" lane="east_0"/>
        <vehicle id="mper.0" speed="12.053964" pos="168.500788" lane="east_0"/>
        <vehicle id="mper.1" speed="13.912289" pos="72.613127" lane="east_0"/>
        <vehicle id="mper.2" speed="12.944352" pos="137.453635" lane="mid_0"/>
        <vehicle id="mper.3" speed="4.535165" pos="11.677581" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.709869" pos="45.964552" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.809573" pos="255.408224" lane="west_0"/>
        <vehicle id="zp.2" speed="12.220045" pos="228.039149" lane="west_0"/>
        <vehicle id="zp.3" speed="11.105810" pos="145.075764" lane="west_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="ap.0" speed="11.685378" pos="218.052965" lane="west_0"/>
        <vehicle id="ap.1" speed="10.563394" pos="123.755040" lane="west_0"/>
        <vehicle id="ap.2" speed="13.660320" pos="92.919959" lane="west_0"/>
        <vehicle id="ap.3" speed="11.301124" pos="52.725128" lane="west_0"/>
        <vehicle id="ap.4" speed="7.281610" pos="22.634634" lane="west_0"/>
        <vehicle id="ap.5" speed="1.490213" pos="6.590213" lane="west_0"/>
        <vehicle id="bp.2" speed="12.412613" pos="111.726719" lane="east_0"/>
        <vehicle id="mper.0" speed="12.950206" pos="181.450993" lane="east_0"/>
        <vehicle id="mper.1" speed="14.194655" pos="86.807781" lane="east_0"/>
        <vehicle id="mper.2" speed="13.515683" pos="150.969318" lane="mid_0"/>
        <vehicle id="mper.3" speed="6.878873" pos="18.556454" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.725241" pos="59.689793" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.890615" pos="267.298839" lane="west_0"/>
        <vehicle id="zp.2" speed="12.078612" pos="240.117761" lane="west_0"/>
        <vehicle id="zp.3" speed="11.116841" pos="156.192605" lane="west_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="ap.0" speed="12.058408" pos="230.111373" lane="west_0"/>
        <vehicle id="ap.1" speed="11.440853" pos="135.195893" lane="west_0"/>
        <vehicle id="ap.2" speed="13.503647" pos="106.423606" lane="west_0"/>
        <vehicle id="ap.3" speed="11.072170" pos="63.797298" lane="west_0"/>
        <vehicle id="ap.4" speed="9.148086" pos="31.782719" lane="west_0"/>
        <vehicle id="ap.5" speed="2.994277" pos="9.584490" lane="west_0"/>
        <vehicle id="bp.2" speed="11.764711" pos="123.491430" lane="east_0"/>
        <vehicle id="mper.0" speed="13.154643" pos="194.605636" lane="east_0"/>
        <vehicle id="mper.1" speed="12.710929" pos="99.518710" lane="east_0"/>
        <vehicle id="mper.2" speed="13.427589" pos="164.396907" lane="mid_0"/>
        <vehicle id="mper.3" speed="9.137877" pos="27.694331" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.853429" pos="73.543222" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.603289" pos="278.902128" lane="west_0"/>
        <vehicle id="zp.2" speed="12.056080" pos="252.173841" lane="west_0"/>
        <vehicle id="zp.3" speed="12.208941" pos="168.401546" lane="west_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="ap.0" speed="12.006152" pos="242.117525" lane="west_0"/>
        <vehicle id="ap.1" speed="10.913500" pos="146.109393" lane="west_0"/>
        <vehicle id="ap.2" speed="13.038588" pos="119.462194" lane="west_0"/>
        <vehicle id="ap.3" speed="10.101426" pos="73.898724" lane="west_0"/>
        <vehicle id="ap.4" speed="11.209522" pos="42.992241" lane="west_0"/>
        <vehicle id="ap.5" speed="4.636021" pos="14.220511" lane="west_0"/>
        <vehicle id="bp.2" speed="12.265987" pos="135.757417" lane="east_0"/>
        <vehicle id="mper.1" speed="12.282797" pos="111.801507" lane="east_0"/>
        <vehicle id="mper.2" speed="13.382966" pos="177.779873" lane="mid_0"/>
        <vehicle id="mper.3" speed="11.190452" pos="38.884783" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.884801" pos="88.428023" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.467567" pos="290.369695" lane="west_0"/>
        <vehicle id="zp.2" speed="12.049354" pos="264.223195" lane="west_0"/>
        <vehicle id="zp.3" speed="11.236093" pos="179.637639" lane="west_0"/>
        <vehicle id="zp.4" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="ap.0" speed="12.577201" pos="254.694726" lane="west_0"/>
        <vehicle id="ap.1" speed="11.460307" pos="157.569700" lane="west_0"/>
        <vehicle id="ap.2" speed="12.976574" pos="132.438767" lane="west_0"/>
        <vehicle id="ap.3" speed="10.348046" pos="84.246769" lane="west_0"/>
        <vehicle id="ap.4" speed="12.682745" pos="55.674986" lane="west_0"/>
        <vehicle id="ap.5" speed="6.191792" pos="20.412303" lane="west_0"/>
        <vehicle id="bp.2" speed="12.497221" pos="148.254637" lane="east_0"/>
        <vehicle id="mper.1" speed="13.225723" pos="125.027230" lane="east_0"/>
        <vehicle id="mper.2" speed="13.108831" pos="190.888704" lane="mid_0"/>
        <vehicle id="mper.3" speed="13.172177" pos="52.056960" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.313201" pos="102.741224" lane="mid_0"/>
        <vehicle id="zp.1" speed="12.237294" pos="2.606989" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.966056" pos="276.189251" lane="west_0"/>
        <vehicle id="zp.3" speed="12.116374" pos="191.754013" lane="west_0"/>
        <vehicle id="zp.4" speed="1.739509" pos="6.839509" lane="west_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="ap.0" speed="12.404104" pos="267.098830" lane="west_0"/>
        <vehicle id="ap.1" speed="11.589177" pos="169.158877" lane="west_0"/>
        <vehicle id="ap.2" speed="13.216344" pos="145.655111" lane="west_0"/>
        <vehicle id="ap.3" speed="10.212452" pos="94.459221" lane="west_0"/>
        <vehicle id="ap.4" speed="13.651451" pos="69.326437" lane="west_0"/>
        <vehicle id="ap.5" speed="8.728802" pos="29.141105" lane="west_0"/>
        <vehicle id="bp.2" speed="12.977506" pos="161.232143" lane="east_0"/>
        <vehicle id="mper.1" speed="13.428238" pos="138.455469" lane="east_0"/>
        <vehicle id="mper.2" speed="12.742796" pos="3.631500" lane="east_0"/>
        <vehicle id="mper.3" speed="15.459247" pos="67.516207" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.064183" pos="116.805407" lane="mid_0"/>
        <vehicle id="zp.1" speed="10.968203" pos="13.575192" lane="mid_0"/>
        <vehicle id="zp.2" speed="12.833487" pos="289.022738" lane="west_0"/>
        <vehicle id="zp.3" speed="11.165216" pos="202.919229" lane="west_0"/>
        <vehicle id="zp.4" speed="3.345778" pos="10.185286" lane="west_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="ap.0" speed="12.575543" pos="279.674373" lane="west_0"/>
        <vehicle id="ap.1" speed="11.480984" pos="180.639861" lane="west_0"/>
        <vehicle id="ap.2" speed="12.066228" pos="157.721339" lane="west_0"/>
        <vehicle id="ap.3" speed="10.532447" pos="104.991668" lane="west_0"/>
        <vehicle id="ap.4" speed="12.233840" pos="81.560277" lane="west_0"/>
        <vehicle id="ap.5" speed="10.350222" pos="39.491327" lane="west_0"/>
        <vehicle id="bp.2" speed="12.698100" pos="173.930243" lane="east_0"/>
        <vehicle id="mper.1" speed="12.793169" pos="151.248637" lane="east_0"/>
        <vehicle id="mper.2" speed="13.501661" pos="17.133161" lane="east_0"/>
        <vehicle id="mper.3" speed="14.489436" pos="82.005644" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.375766" pos="131.181174" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.103274" pos="24.678466" lane="mid_0"/>
        <vehicle id="zp.2" speed="12.285110" pos="1.307848" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.603908" pos="214.523137" lane="west_0"/>
        <vehicle id="zp.4" speed="4.734933" pos="14.920219" lane="west_0"/>
        <vehicle id="zp.5" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="ap.0" speed="11.787234" pos="291.461607" lane="west_0"/>
        <vehicle id="ap.1" speed="11.442132" pos="192.081993" lane="west_0"/>
        <vehicle id="ap.2" speed="12.076694" pos="169.798034" lane="west_0"/>
        <vehicle id="ap.3" speed="11.131543" pos="116.123211" lane="west_0"/>
        <vehicle id="ap.4" speed="12.256940" pos="93.817217" lane="west_0"/>
        <vehicle id="ap.5" speed="12.719304" pos="52.210630" lane="west_0"/>
        <vehicle id="bp.2" speed="12.426064" pos="186.356307" lane="east_0"/>
        <vehicle id="bp.3" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.1" speed="12.630959" pos="163.879596" lane="east_0"/>
        <vehicle id="mper.2" speed="13.656344" pos="30.789505" lane="east_0"/>
        <vehicle id="mper.3" speed="14.418246" pos="96.423890" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.708270" pos="144.889444" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.557036" pos="36.235502" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.658404" pos="12.966253" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.868957" pos="226.392094" lane="west_0"/>
        <vehicle id="zp.4" speed="6.561034" pos="21.481254" lane="west_0"/>
        <vehicle id="zp.5" speed="1.939696" pos="7.039696" lane="west_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="ap.0" speed="11.604194" pos="3.065801" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.772109" pos="202.854102" lane="west_0"/>
        <vehicle id="ap.2" speed="12.477231" pos="182.275264" lane="west_0"/>
        <vehicle id="ap.3" speed="11.193153" pos="127.316363" lane="west_0"/>
        <vehicle id="ap.4" speed="12.084840" pos="105.902057" lane="west_0"/>
        <vehicle id="ap.5" speed="13.311226" pos="65.521856" lane="west_0"/>
        <vehicle id="bp.2" speed="12.205266" pos="198.561573" lane="east_0"/>
        <vehicle id="bp.3" speed="2.555295" pos="7.655295" lane="east_0"/>
        <vehicle id="mper.1" speed="12.632216" pos="176.511812" lane="east_0"/>
        <vehicle id="mper.2" speed="12.731841" pos="43.521346" lane="east_0"/>
        <vehicle id="mper.3" speed="15.516710" pos="111.940600" lane="mid_0"/>
        <vehicle id="zp.0" speed="14.756244" pos="159.645688" lane="mid_0"/>
        <vehicle id="zp.1" speed="12.004679" pos="48.240181" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.715546" pos="24.681799" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.021689" pos="237.413784" lane="west_0"/>
        <vehicle id="zp.4" speed="8.133659" pos="29.614913" lane="west_0"/>
        <vehicle id="zp.5" speed="3.643665" pos="10.683361" lane="west_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="ap.0" speed="11.390841" pos="14.456643" lane="mid_0"/>
        <vehicle id="ap.1" speed="11.498850" pos="214.352952" lane="west_0"/>
        <vehicle id="ap.2" speed="11.039617" pos="193.314881" lane="west_0"/>
        <vehicle id="ap.3" speed="11.318435" pos="138.634799" lane="west_0"/>
        <vehicle id="ap.4" speed="11.028380" pos="116.930437" lane="west_0"/>
        <vehicle id="ap.5" speed="13.411614" pos="78.933470" lane="west_0"/>
        <vehicle id="ap.6" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.3" speed="4.818881" pos="12.474176" lane="east_0"/>
        <vehicle id="mper.1" speed="11.804315" pos="188.316127" lane="east_0"/>
        <vehicle id="mper.2" speed="13.306615" pos="56.827961" lane="east_0"/>
        <vehicle id="mper.3" speed="15.471202" pos="127.411802" lane="mid_0"/>
        <vehicle id="mper.4" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.652517" pos="173.298205" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.704329" pos="59.944510" lane="mid_0"/>
        <vehicle id="zp.2" speed="12.319548" pos="37.001347" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.244273" pos="248.658057" lane="west_0"/>
        <vehicle id="zp.4" speed="10.684643" pos="40.299556" lane="west_0"/>
        <vehicle id="zp.5" speed="5.334799" pos="16.018160" lane="west_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="ap.0" speed="12.029032" pos="26.485674" lane="mid_0"/>
        <vehicle id="ap.1" speed="11.191046" pos="225.543998" lane="west_0"/>
        <vehicle id="ap.2" speed="11.003332" pos="204.318213" lane="west_0"/>
        <vehicle id="ap.3" speed="10.906942" pos="149.541740" lane="west_0"/>
        <vehicle id="ap.4" speed="11.358445" pos="128.288882" lane="west_0"/>
        <vehicle id="ap.5" speed="13.483581" pos="92.417051" lane="west_0"/>
        <vehicle id="ap.6" speed="2.253581" pos="7.353581" lane="west_0"/>
        <vehicle id="bp.3" speed="6.436911" pos="18.911087" lane="east_0"/>
        <vehicle id="mper.2" speed="12.953715" pos="69.781676" lane="east_0"/>
        <vehicle id="mper.3" speed="14.796868" pos="142.208670" lane="mid_0"/>
        <vehicle id="mper.4" speed="2.241774" pos="7.341774" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.956766" pos="187.254971" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.896001" pos="71.840511" lane="mid_0"/>
        <vehicle id="zp.2" speed="12.116946" pos="49.118293" lane="mid_0"/>
        <vehicle id="zp.3" speed="12.194463" pos="260.852520" lane="west_0"/>
        <vehicle id="zp.4" speed="11.901047" pos="52.200603" lane="west_0"/>
        <vehicle id="zp.5" speed="7.527867" pos="23.546027" lane="west_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="ap.0" speed="12.075973" pos="38.561647" lane="mid_0"/>
        <vehicle id="ap.1" speed="11.465633" pos="237.009631" lane="west_0"/>
        <vehicle id="ap.2" speed="11.863918" pos="216.182132" lane="west_0"/>
        <vehicle id="ap.3" speed="11.182879" pos="160.724619" lane="west_0"/>
        <vehicle id="ap.4" speed="10.974758" pos="139.263640" lane="west_0"/>
        <vehicle id="ap.5" speed="13.125912" pos="105.542963" lane="west_0"/>
        <vehicle id="ap.6" speed="3.738927" pos="11.092509" lane="west_0"/>
        <vehicle id="bp.3" speed="8.484208" pos="27.395295" lane="east_0"/>
        <vehicle id="mper.2" speed="13.409770" pos="83.191446" lane="east_0"/>
        <vehicle id="mper.3" speed="14.504927" pos="156.713596" lane="mid_0"/>
        <vehicle id="mper.4" speed="4.316047" pos="11.657820" lane="mid_0"/>
        <vehicle id="zp.0" speed="11.985376" pos="199.240347" lane="mid_0"/>
        <vehicle id="zp.1" speed="12.064600" pos="83.905110" lane="mid_0"/>
        <vehicle id="zp.2" speed="12.665409" pos="61.783702" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.776353" pos="272.628874" lane="west_0"/>
        <vehicle id="zp.4" speed="11.514614" pos="63.715217" lane="west_0"/>
        <vehicle id="zp.5" speed="9.025137" pos="32.571164" lane="west_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="ap.0" speed="13.237625" pos="51.799272" lane="mid_0"/>
        <vehicle id="ap.1" speed="11.735188" pos="248.744819" lane="west_0"/>
        <vehicle id="ap.2" speed="11.985974" pos="228.168105" lane="west_0"/>
        <vehicle id="ap.3" speed="10.308850" pos="171.033470" lane="west_0"/>
        <vehicle id="ap.4" speed="11.422000" pos="150.685640" lane="west_0"/>
        <vehicle id="ap.5" speed="12.729450" pos="118.272413" lane="west_0"/>
        <vehicle id="ap.6" speed="5.338171" pos="16.430680" lane="west_0"/>
        <vehicle id="bp.3" speed="10.813884" pos="38.209180" lane="east_0"/>
        <vehicle id="mper.2" speed="13.138906" pos="96.330351" lane="east_0"/>
        <vehicle id="mper.3" speed="14.379054" pos="171.092650" lane="mid_0"/>
        <vehicle id="mper.4" speed="6.337467" pos="17.995287" lane="mid_0"/>
        <vehicle id="zp.0" speed="11.520789" pos="10.761136" lane="east_0"/>
        <vehicle id="zp.1" speed="11.547704" pos="95.452814" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.960091" pos="73.743793" lane="mid_0"/>
        <vehicle id="zp.3" speed="12.186076" pos="284.814950" lane="west_0"/>
        <vehicle id="zp.4" speed="11.289963" pos="75.005180" lane="west_0"/>
        <vehicle id="zp.5" speed="11.541756" pos="44.112920" lane="west_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="ap.0" speed="12.253269" pos="64.052541" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.694706" pos="259.439525" lane="west_0"/>
        <vehicle id="ap.2" speed="11.731548" pos="239.899654" lane="west_0"/>
        <vehicle id="ap.3" speed="11.302251" pos="182.335720" lane="west_0"/>
        <vehicle id="ap.4" speed="10.060666" pos="160.746306" lane="west_0"/>
        <vehicle id="ap.5" speed="12.791885" pos="131.064299" lane="west_0"/>
        <vehicle id="ap.6" speed="7.601757" pos="24.032437" lane="west_0"/>
        <vehicle id="bp.3" speed="11.401850" pos="49.611029" lane="east_0"/>
        <vehicle id="mper.2" speed="13.104271" pos="109.434622" lane="east_0"/>
        <vehicle id="mper.3" speed="14.884411" pos="185.977061" lane="mid_0"/>
        <vehicle id="mper.4" speed="8.452909" pos="26.448196" lane="mid_0"/>
        <vehicle id="zp.0" speed="13.528392" pos="24.289528" lane="east_0"/>
        <vehicle id="zp.1" speed="11.511006" pos="106.963820" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.425654" pos="85.169447" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.698900" pos="296.513850" lane="west_0"/>
        <vehicle id="zp.4" speed="11.548001" pos="86.553181" lane="west_0"/>
        <vehicle id="zp.5" speed="13.238201" pos="57.351121" lane="west_0"/>
        <vehicle id="zp.6" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="ap.0" speed="12.089802" pos="76.142343" lane="mid_0"/>
        <vehicle id="ap.1" speed="11.583658" pos="271.023183" lane="west_0"/>
        <vehicle id="ap.2" speed="10.998457" pos="250.898110" lane="west_0"/>
        <vehicle id="ap.3" speed="10.520752" pos="192.856473" lane="west_0"/>
        <vehicle id="ap.4" speed="11.812124" pos="172.558429" lane="west_0"/>
        <vehicle id="ap.5" speed="13.302185" pos="144.366484" lane="west_0"/>
        <vehicle id="ap.6" speed="10.176991" pos="34.209429" lane="west_0"/>
        <vehicle id="bp.3" speed="10.879400" pos="60.490429" lane="east_0"/>
        <vehicle id="mper.2" speed="13.774287" pos="123.208909" lane="east_0"/>
        <vehicle id="mper.3" speed="14.725614" pos="0.702675" lane="east_0"/>
        <vehicle id="mper.4" speed="10.181720" pos="36.629916" lane="mid_0"/>
        <vehicle id="zp.0" speed="12.436080" pos="36.725608" lane="east_0"/>
        <vehicle id="zp.1" speed="11.505075" pos="118.468895" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.919506" pos="97.088953" lane="mid_0"/>
        <vehicle id="zp.3" speed="10.973285" pos="7.487135" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.030008" pos="97.583189" lane="west_0"/>
        <vehicle id="zp.5" speed="13.237784" pos="70.588905" lane="west_0"/>
        <vehicle id="zp.6" speed="2.128708" pos="7.228708" lane="west_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="ap.0" speed="11.419582" pos="87.561925" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.823664" pos="281.846847" lane="west_0"/>
        <vehicle id="ap.2" speed="10.655584" pos="261.553695" lane="west_0"/>
        <vehicle id="ap.3" speed="10.353443" pos="203.209915" lane="west_0"/>
        <vehicle id="ap.4" speed="10.752124" pos="183.310554" lane="west_0"/>
        <vehicle id="ap.5" speed="12.786795" pos="157.153279" lane="west_0"/>
        <vehicle id="ap.6" speed="11.897125" pos="46.106553" lane="west_0"/>
        <vehicle id="bp.3" speed="11.555180" pos="72.045609" lane="east_0"/>
        <vehicle id="bp.4" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.2" speed="12.807321" pos="136.016230" lane="east_0"/>
        <vehicle id="mper.3" speed="15.157003" pos="15.859677" lane="east_0"/>
        <vehicle id="mper.4" speed="11.989292" pos="48.619209" lane="mid_0"/>
        <vehicle id="zp.0" speed="11.452858" pos="48.178467" lane="east_0"/>
        <vehicle id="zp.1" speed="11.672367" pos="130.141262" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.380234" pos="108.469186" lane="mid_0"/>
        <vehicle id="zp.3" speed="12.257455" pos="19.744590" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.132951" pos="108.716140" lane="west_0"/>
        <vehicle id="zp.5" speed="13.617605" pos="84.206510" lane="west_0"/>
        <vehicle id="zp.6" speed="4.256923" pos="11.485631" lane="west_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="ap.0" speed="11.787670" pos="99.349595" lane="mid_0"/>
        <vehicle id="ap.1" speed="11.387058" pos="293.233905" lane="west_0"/>
        <vehicle id="ap.2" speed="10.817029" pos="272.370724" lane="west_0"/>
        <vehicle id="ap.3" speed="10.670546" pos="213.880461" lane="west_0"/>
        <vehicle id="ap.4" speed="10.493786" pos="193.804340" lane="west_0"/>
        <vehicle id="ap.5" speed="12.860450" pos="170.013729" lane="west_0"/>
        <vehicle id="ap.6" speed="13.941560" pos="60.048113" lane="west_0"/>
        <vehicle id="ap.7" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.3" speed="10.935203" pos="82.980812" lane="east_0"/>
        <vehicle id="bp.4" speed="1.401563" pos="6.501563" lane="east_0"/>
        <vehicle id="mper.2" speed="12.651718" pos="148.667948" lane="east_0"/>
        <vehicle id="mper.3" speed="14.360423" pos="30.220100" lane="east_0"/>
        <vehicle id="mper.4" speed="13.534189" pos="62.153397" lane="mid_0"/>
        <vehicle id="zp.0" speed="12.381564" pos="60.560031" lane="east_0"/>
        <vehicle id="zp.1" speed="11.537823" pos="141.679085" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.433862" pos="119.903049" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.999015" pos="31.743605" lane="mid_0"/>
        <vehicle id="zp.4" speed="12.038275" pos="120.754415" lane="west_0"/>
        <vehicle id="zp.5" speed="12.144786" pos="96.351296" lane="west_0"/>
        <vehicle id="zp.6" speed="6.384749" pos="17.870380" lane="west_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="ap.0" speed="11.301412" pos="110.651007" lane="mid_0"/>
        <vehicle id="ap.1" speed="11.218450" pos="4.452355" lane="mid_0"/>
        <vehicle id="ap.2" speed="10.904293" pos="283.275017" lane="west_0"/>
        <vehicle id="ap.3" speed="10.295647" pos="224.176108" lane="west_0"/>
        <vehicle id="ap.4" speed="10.706488" pos="204.510828" lane="west_0"/>
        <vehicle id="ap.5" speed="12.234501" pos="182.248230" lane="west_0"/>
        <vehicle id="ap.6" speed="14.109859" pos="74.157972" lane="west_0"/>
        <vehicle id="ap.7" speed="2.190577" pos="7.290577" lane="west_0"/>
        <vehicle id="bp.3" speed="12.024820" pos="95.005632" lane="east_0"/>
        <vehicle id="bp.4" speed="3.324479" pos="9.826042" lane="east_0"/>
        <vehicle id="mper.2" speed="13.390491" pos="162.058439" lane="east_0"/>
        <vehicle id="mper.3" speed="15.020737" pos="45.240837" lane="east_0"/>
        <vehicle id="mper.4" speed="15.756756" pos="77.910154" lane="mid_0"/>
        <vehicle id="zp.0" speed="11.521819" pos="72.081850" lane="east_0"/>
        <vehicle id="zp.1" speed="11.073217" pos="152.752301" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.415767" pos="131.318816" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.222709" pos="42.966314" lane="mid_0"/>
        <vehicle id="zp.4" speed="10.960801" pos="131.715216" lane="west_0"/>
        <vehicle id="zp.5" speed="13.383713" pos="109.735009" lane="west_0"/>
        <vehicle id="zp.6" speed="8.724463" pos="26.594843" lane="west_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="ap.0" speed="11.609946" pos="122.260953" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.829514" pos="15.281869" lane="mid_0"/>
        <vehicle id="ap.2" speed="11.065301" pos="294.340318" lane="west_0"/>
        <vehicle id="ap.3" speed="10.690691" pos="234.866800" lane="west_0"/>
        <vehicle id="ap.4" speed="10.058412" pos="214.569239" lane="west_0"/>
        <vehicle id="ap.5" speed="11.532215" pos="193.780445" lane="west_0"/>
        <vehicle id="ap.6" speed="14.534488" pos="88.692461" lane="west_0"/>
        <vehicle id="ap.7" speed="3.872681" pos="11.163259" lane="west_0"/>
        <vehicle id="bp.3" speed="10.890336" pos="105.895969" lane="east_0"/>
        <vehicle id="bp.4" speed="5.419198" pos="15.245241" lane="east_0"/>
        <vehicle id="mper.2" speed="13.756199" pos="175.814638" lane="east_0"/>
        <vehicle id="mper.3" speed="12.873019" pos="58.113856" lane="east_0"/>
        <vehicle id="mper.4" speed="14.140314" pos="92.050467" lane="mid_0"/>
        <vehicle id="zp.0" speed="12.734545" pos="84.816394" lane="east_0"/>
        <vehicle id="zp.1" speed="11.387116" pos="164.139418" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.502442" pos="142.821257" lane="mid_0"/>
        <vehicle id="zp.3" speed="12.070103" pos="55.036417" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.727334" pos="143.442550" lane="west_0"/>
        <vehicle id="zp.5" speed="10.851124" pos="120.586134" lane="west_0"/>
        <vehicle id="zp.6" speed="10.716615" pos="37.311458" lane="west_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="ap.0" speed="11.618046" pos="133.878998" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.767242" pos="26.049111" lane="mid_0"/>
        <vehicle id="ap.2" speed="11.260429" pos="5.600747" lane="mid_0"/>
        <vehicle id="ap.3" speed="11.205214" pos="246.072013" lane="west_0"/>
        <vehicle id="ap.4" speed="10.809638" pos="225.378877" lane="west_0"/>
        <vehicle id="ap.5" speed="10.150844" pos="203.931289" lane="west_0"/>
        <vehicle id="ap.6" speed="14.153710" pos="102.846171" lane="west_0"/>
        <vehicle id="ap.7" speed="5.539220" pos="16.702479" lane="west_0"/>
        <vehicle id="bp.3" speed="11.787106" pos="117.683075" lane="east_0"/>
        <vehicle id="bp.4" speed="7.256422" pos="22.501663" lane="east_0"/>
        <vehicle id="mper.2" speed="12.843478" pos="188.658116" lane="east_0"/>
        <vehicle id="mper.3" speed="13.465298" pos="71.579154" lane="east_0"/>
        <vehicle id="mper.4" speed="13.608414" pos="105.658881" lane="mid_0"/>
        <vehicle id="zp.0" speed="11.084816" pos="95.901210" lane="east_0"/>
        <vehicle id="zp.1" speed="11.714724" pos="175.854142" lane="mid_0"/>
        <vehicle id="zp.2" speed="12.128788" pos="154.950046" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.941508" pos="66.977925" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.951987" pos="155.394537" lane="west_0"/>
        <vehicle id="zp.5" speed="12.383705" pos="132.969839" lane="west_0"/>
        <vehicle id="zp.6" speed="12.170563" pos="49.482021" lane="west_0"/>
        <vehicle id="zp.7" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="ap.0" speed="12.290262" pos="146.169260" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.981650" pos="37.030762" lane="mid_0"/>
        <vehicle id="ap.2" speed="10.557759" pos="16.158506" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.907784" pos="256.979797" lane="west_0"/>
        <vehicle id="ap.4" speed="10.707238" pos="236.086115" lane="west_0"/>
        <vehicle id="ap.5" speed="11.568116" pos="215.499405" lane="west_0"/>
        <vehicle id="ap.6" speed="14.585121" pos="117.431292" lane="west_0"/>
        <vehicle id="ap.7" speed="7.733441" pos="24.435920" lane="west_0"/>
        <vehicle id="bp.3" speed="10.885028" pos="128.568103" lane="east_0"/>
        <vehicle id="bp.4" speed="9.150917" pos="31.652580" lane="east_0"/>
        <vehicle id="mper.3" speed="12.207751" pos="83.786905" lane="east_0"/>
        <vehicle id="mper.4" speed="13.073069" pos="118.731950" lane="mid_0"/>
        <vehicle id="mper.5" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.0" speed="12.253144" pos="108.154354" lane="east_0"/>
        <vehicle id="zp.1" speed="11.475333" pos="187.329475" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.714326" pos="166.664372" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.285823" pos="78.263748" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.151780" pos="166.546317" lane="west_0"/>
        <vehicle id="zp.5" speed="12.558645" pos="145.528484" lane="west_0"/>
        <vehicle id="zp.6" speed="13.889298" pos="63.371320" lane="west_0"/>
        <vehicle id="zp.7" speed="2.390711" pos="7.490711" lane="west_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="ap.0" speed="10.931891" pos="157.101152" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.508926" pos="47.539687" lane="mid_0"/>
        <vehicle id="ap.2" speed="10.796297" pos="26.954803" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.417742" pos="267.397539" lane="west_0"/>
        <vehicle id="ap.4" speed="11.585470" pos="247.671585" lane="west_0"/>
        <vehicle id="ap.5" speed="10.746640" pos="226.246045" lane="west_0"/>
        <vehicle id="ap.6" speed="14.110880" pos="131.542171" lane="west_0"/>
        <vehicle id="ap.7" speed="9.714248" pos="34.150168" lane="west_0"/>
        <vehicle id="bp.3" speed="11.781061" pos="140.349164" lane="east_0"/>
        <vehicle id="bp.4" speed="10.708061" pos="42.360641" lane="east_0"/>
        <vehicle id="mper.3" speed="13.333029" pos="97.119934" lane="east_0"/>
        <vehicle id="mper.4" speed="14.370643" pos="133.102593" lane="mid_0"/>
        <vehicle id="mper.5" speed="1.945658" pos="7.045658" lane="mid_0"/>
        <vehicle id="zp.0" speed="11.377733" pos="119.532088" lane="east_0"/>
        <vehicle id="zp.1" speed="11.067515" pos="198.396990" lane="mid_0"/>
        <vehicle id="zp.2" speed="11.134417" pos="177.798789" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.856870" pos="90.120618" lane="mid_0"/>
        <vehicle id="zp.4" speed="12.007223" pos="178.553540" lane="west_0"/>
        <vehicle id="zp.5" speed="11.433737" pos="156.962221" lane="west_0"/>
        <vehicle id="zp.6" speed="13.978583" pos="77.349902" lane="west_0"/>
        <vehicle id="zp.7" speed="4.190710" pos="11.681421" lane="west_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="ap.0" speed="11.648884" pos="168.750035" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.962877" pos="58.502565" lane="mid_0"/>
        <vehicle id="ap.2" speed="11.021163" pos="37.975966" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.697515" pos="278.095054" lane="west_0"/>
        <vehicle id="ap.4" speed="10.852577" pos="258.524162" lane="west_0"/>
        <vehicle id="ap.5" speed="12.052233" pos="238.298278" lane="west_0"/>
        <vehicle id="ap.6" speed="12.853952" pos="144.396123" lane="west_0"/>
        <vehicle id="ap.7" speed="11.680991" pos="45.831159" lane="west_0"/>
        <vehicle id="ap.8" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.3" speed="11.925013" pos="152.274177" lane="east_0"/>
        <vehicle id="bp.4" speed="12.025108" pos="54.385749" lane="east_0"/>
        <vehicle id="mper.3" speed="12.535213" pos="109.655147" lane="east_0"/>
        <vehicle id="mper.4" speed="12.528960" pos="145.631553" lane="mid_0"/>
        <vehicle id="mper.5" speed="3.290627" pos="10.336286" lane="mid_0"/>
        <vehicle id="zp.0" speed="12.195817" pos="131.727905" lane="east_0"/>
        <vehicle id="zp.1" speed="11.018878" pos="9.415868" lane="east_0"/>
        <vehicle id="zp.2" speed="10.574501" pos="188.373290" lane="mid_0"/>
        <vehicle id="zp.3" speed="11.067717" pos="101.188335" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.411039" pos="189.964580" lane="west_0"/>
        <vehicle id="zp.5" speed="11.593107" pos="168.555329" lane="west_0"/>
        <vehicle id="zp.6" speed="14.402234" pos="91.752136" lane="west_0"/>
        <vehicle id="zp.7" speed="6.110643" pos="17.792064" lane="west_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="ap.0" speed="9.792112" pos="178.542147" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.521756" pos="69.024321" lane="mid_0"/>
        <vehicle id="ap.2" speed="11.024757" pos="49.000722" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.607491" pos="288.702546" lane="west_0"/>
        <vehicle id="ap.4" speed="9.884876" pos="268.409038" lane="west_0"/>
        <vehicle id="ap.5" speed="10.203992" pos="248.502269" lane="west_0"/>
        <vehicle id="ap.6" speed="12.950480" pos="157.346603" lane="west_0"/>
        <vehicle id="ap.7" speed="14.199435" pos="60.030594" lane="west_0"/>
        <vehicle id="ap.8" speed="2.482914" pos="7.582914" lane="west_0"/>
        <vehicle id="bp.3" speed="11.589438" pos="163.863615" lane="east_0"/>
        <vehicle id="bp.4" speed="14.366778" pos="68.752526" lane="east_0"/>
        <vehicle id="mper.3" speed="12.474451" pos="122.129598" lane="east_0"/>
        <vehicle id="mper.4" speed="12.293360" pos="157.924912" lane="mid_0"/>
        <vehicle id="mper.5" speed="4.726869" pos="15.063154" lane="mid_0"/>
        <vehicle id="zp.0" speed="11.294515" pos="143.022419" lane="east_0"/>
        <vehicle id="zp.1" speed="11.858333" pos="21.274201" lane="east_0"/>
        <vehicle id="zp.2" speed="11.308026" pos="199.681316" lane="mid_0"/>
        <vehicle id="zp.3" speed="12.226506" pos="113.414841" lane="mid_0"/>
        <vehicle id="zp.4" speed="12.034064" pos="201.998643" lane="west_0"/>
        <vehicle id="zp.5" speed="12.020999" pos="180.576328" lane="west_0"/>
        <vehicle id="zp.6" speed="13.890381" pos="105.642517" lane="west_0"/>
        <vehicle id="zp.7" speed="7.792446" pos="25.584510" lane="west_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="ap.0" speed="11.700407" pos="190.242554" lane="mid_0"/>
        <vehicle id="ap.1" speed="10.995149" pos="80.019470" lane="mid_0"/>
        <vehicle id="ap.2" speed="10.357350" pos="59.358072" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.162090" pos="298.864635" lane="west_0"/>
        <vehicle id="ap.4" speed="10.831859" pos="279.240897" lane="west_0"/>
        <vehicle id="ap.5" speed="10.197932" pos="258.700202" lane="west_0"/>
        <vehicle id="ap.6" speed="13.126431" pos="170.473034" lane="west_0"/>
        <vehicle id="ap.7" speed="14.294890" pos="74.325484" lane="west_0"/>
        <vehicle id="ap.8" speed="4.483145" pos="12.066060" lane="west_0"/>
        <vehicle id="bp.3" speed="12.132681" pos="175.996296" lane="east_0"/>
        <vehicle id="bp.4" speed="14.714925" pos="83.467451" lane="east_0"/>
        <vehicle id="mper.3" speed="10.933517" pos="133.063115" lane="east_0"/>
        <vehicle id="mper.4" speed="10.817316" pos="168.742228" lane="mid_0"/>
        <vehicle id="mper.5" speed="7.320260" pos="22.383415" lane="mid_0"/>
        <vehicle id="zp.0" speed="12.154720" pos="155.177139" lane="east_0"/>
        <vehicle id="zp.1" speed="11.320953" pos="32.595155" lane="east_0"/>
        <vehicle id="zp.2" speed="12.224001" pos="11.905317" lane="east_0"/>
        <vehicle id="zp.3" speed="11.079581" pos="124.494422" lane="mid_0"/>
        <vehicle id="zp.4" speed="12.136367" pos="214.135010" lane="west_0"/>
        <vehicle id="zp.5" speed="11.676257" pos="192.252584" lane="west_0"/>
        <vehicle id="zp.6" speed="13.649780" pos="119.292297" lane="west_0"/>
        <vehicle id="zp.7" speed="10.128946" pos="35.713456" lane="west_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="ap.0" speed="11.669884" pos="1.912438" lane="east_0"/>
        <vehicle id="ap.1" speed="10.604425" pos="90.623895" lane="mid_0"/>
        <vehicle id="ap.2" speed="10.683052" pos="70.041124" lane="mid_0"/>
        <vehicle id="ap.3" speed="9.501834" pos="8.366469" lane="mid_0"/>
        <vehicle id="ap.4" speed="9.902693" pos="289.143590" lane="west_0"/>
        <vehicle id="ap.5" speed="10.545014" pos="269.245216" lane="west_0"/>
        <vehicle id="ap.6" speed="11.503861" pos="181.976896" lane="west_0"/>
        <vehicle id="ap.7" speed="14.679622" pos="89.005107" lane="west_0"/>
        <vehicle id="ap.8" speed="6.984299" pos="19.050358" lane="west_0"/>
        <vehicle id="ap.9" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.3" speed="11.215115" pos="187.211412" lane="east_0"/>
        <vehicle id="bp.4" speed="13.970769" pos="97.438220" lane="east_0"/>
        <vehicle id="mper.3" speed="11.946927" pos="145.010042" lane="east_0"/>
        <vehicle id="mper.4" speed="11.672052" pos="180.414281" lane="mid_0"/>
        <vehicle id="mper.5" speed="8.771578" pos="31.154993" lane="mid_0"/>
        <vehicle id="zp.0" speed="11.580130" pos="166.757270" lane="east_0"/>
        <vehicle id="zp.1" speed="11.452120" pos="44.047275" lane="east_0"/>
        <vehicle id="zp.2" speed="11.847323" pos="23.752640" lane="east_0"/>
        <vehicle id="zp.3" speed="11.916250" pos="136.410672" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.344173" pos="225.479183" lane="west_0"/>
        <vehicle id="zp.5" speed="12.877072" pos="205.129657" lane="west_0"/>
        <vehicle id="zp.6" speed="13.849395" pos="133.141692" lane="west_0"/>
        <vehicle id="zp.7" speed="11.737732" pos="47.451188" lane="west_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="ap.0" speed="11.572900" pos="13.485338" lane="east_0"/>
        <vehicle id="ap.1" speed="10.668743" pos="101.292638" lane="mid_0"/>
        <vehicle id="ap.2" speed="10.468384" pos="80.509508" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.779574" pos="19.146043" lane="mid_0"/>
        <vehicle id="ap.4" speed="9.924852" pos="299.068441" lane="west_0"/>
        <vehicle id="ap.5" speed="10.681154" pos="279.926370" lane="west_0"/>
        <vehicle id="ap.6" speed="13.689368" pos="195.666264" lane="west_0"/>
        <vehicle id="ap.7" speed="15.472187" pos="104.477294" lane="west_0"/>
        <vehicle id="ap.8" speed="8.585216" pos="27.635574" lane="west_0"/>
        <vehicle id="ap.9" speed="1.982657" pos="7.082657" lane="west_0"/>
        <vehicle id="bp.3" speed="10.935669" pos="198.147081" lane="east_0"/>
        <vehicle id="bp.4" speed="14.822790" pos="112.261010" lane="east_0"/>
        <vehicle id="mper.3" speed="11.622430" pos="156.632471" lane="east_0"/>
        <vehicle id="mper.4" speed="12.333495" pos="192.747776" lane="mid_0"/>
        <vehicle id="mper.5" speed="10.171128" pos="41.326121" lane="mid_0"/>
        <vehicle id="zp.0" speed="11.328452" pos="178.085722" lane="east_0"/>
        <vehicle id="zp.1" speed="11.050420" pos="55.097695" lane="east_0"/>
        <vehicle id="zp.2" speed="10.777257" pos="34.529897" lane="east_0"/>
        <vehicle id="zp.3" speed="11.017310" pos="147.427982" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.198585" pos="236.677769" lane="west_0"/>
        <vehicle id="zp.5" speed="11.771345" pos="216.901002" lane="west_0"/>
        <vehicle id="zp.6" speed="13.954507" pos="147.096199" lane="west_0"/>
        <vehicle id="zp.7" speed="12.871335" pos="60.322523" lane="west_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="ap.0" speed="11.295081" pos="24.780419" lane="east_0"/>
        <vehicle id="ap.1" speed="10.868398" pos="112.161036" lane="mid_0"/>
        <vehicle id="ap.2" speed="10.388202" pos="90.897711" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.990179" pos="30.136222" lane="mid_0"/>
        <vehicle id="ap.4" speed="10.102331" pos="9.170772" lane="mid_0"/>
        <vehicle id="ap.5" speed="9.506380" pos="289.432750" lane="west_0"/>
        <vehicle id="ap.6" speed="12.045883" pos="207.712147" lane="west_0"/>
        <vehicle id="ap.7" speed="15.181947" pos="119.659240" lane="west_0"/>
        <vehicle id="ap.8" speed="10.914038" pos="38.549613" lane="west_0"/>
        <vehicle id="ap.9" speed="3.456338" pos="10.538995" lane="west_0"/>
        <vehicle id="bp.4" speed="14.849387" pos="127.110397" lane="east_0"/>
        <vehicle id="mper.3" speed="11.772884" pos="168.405356" lane="east_0"/>
        <vehicle id="mper.4" speed="11.484735" pos="4.232511" lane="east_0"/>
        <vehicle id="mper.5" speed="12.083711" pos="53.409832" lane="mid_0"/>
        <vehicle id="zp.0" speed="10.892946" pos="188.978668" lane="east_0"/>
        <vehicle id="zp.1" speed="12.157242" pos="67.254937" lane="east_0"/>
        <vehicle id="zp.2" speed="11.240482" pos="45.770380" lane="east_0"/>
        <vehicle id="zp.3" speed="11.692843" pos="159.120825" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.515176" pos="248.192945" lane="west_0"/>
        <vehicle id="zp.5" speed="11.341524" pos="228.242525" lane="west_0"/>
        <vehicle id="zp.6" speed="13.582940" pos="160.679139" lane="west_0"/>
        <vehicle id="zp.7" speed="12.297644" pos="72.620166" lane="west_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="ap.0" speed="11.161151" pos="35.941569" lane="east_0"/>
        <vehicle id="ap.1" speed="11.159355" pos="123.320390" lane="mid_0"/>
        <vehicle id="ap.2" speed="10.948934" pos="101.846645" lane="mid_0"/>
        <vehicle id="ap.3" speed="11.043706" pos="41.179928" lane="mid_0"/>
        <vehicle id="ap.4" speed="11.680578" pos="20.851349" lane="mid_0"/>
        <vehicle id="ap.5" speed="10.745102" pos="0.177851" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.293390" pos="219.005537" lane="west_0"/>
        <vehicle id="ap.7" speed="14.676456" pos="134.335696" lane="west_0"/>
        <vehicle id="ap.8" speed="11.375563" pos="49.925176" lane="west_0"/>
        <vehicle id="ap.9" speed="5.526631" pos="16.065625" lane="west_0"/>
        <vehicle id="bp.4" speed="14.107721" pos="141.218118" lane="east_0"/>
        <vehicle id="mper.3" speed="11.196663" pos="179.602019" lane="east_0"/>
        <vehicle id="mper.4" speed="11.521885" pos="15.754395" lane="east_0"/>
        <vehicle id="mper.5" speed="12.671282" pos="66.081114" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.291380" pos="78.546317" lane="east_0"/>
        <vehicle id="zp.2" speed="11.997327" pos="57.767707" lane="east_0"/>
        <vehicle id="zp.3" speed="11.892121" pos="171.012946" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.051076" pos="259.244021" lane="west_0"/>
        <vehicle id="zp.5" speed="10.565857" pos="238.808383" lane="west_0"/>
        <vehicle id="zp.6" speed="14.480627" pos="175.159766" lane="west_0"/>
        <vehicle id="zp.7" speed="12.384033" pos="85.004200" lane="west_0"/>
        <vehicle id="zp.8" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="ap.0" speed="12.617791" pos="48.559360" lane="east_0"/>
        <vehicle id="ap.1" speed="11.098518" pos="134.418909" lane="mid_0"/>
        <vehicle id="ap.2" speed="11.863750" pos="113.710395" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.897258" pos="52.077186" lane="mid_0"/>
        <vehicle id="ap.4" speed="11.233215" pos="32.084564" lane="mid_0"/>
        <vehicle id="ap.5" speed="10.990901" pos="11.168753" lane="mid_0"/>
        <vehicle id="ap.6" speed="10.050967" pos="229.056504" lane="west_0"/>
        <vehicle id="ap.7" speed="15.437579" pos="149.773275" lane="west_0"/>
        <vehicle id="ap.8" speed="11.711937" pos="61.637113" lane="west_0"/>
        <vehicle id="ap.9" speed="7.494179" pos="23.559805" lane="west_0"/>
        <vehicle id="bp.4" speed="14.243804" pos="155.461921" lane="east_0"/>
        <vehicle id="mper.3" speed="12.643287" pos="192.245306" lane="east_0"/>
        <vehicle id="mper.4" speed="10.406266" pos="26.160661" lane="east_0"/>
        <vehicle id="mper.5" speed="13.415184" pos="79.496298" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.625989" pos="90.172306" lane="east_0"/>
        <vehicle id="zp.2" speed="11.455652" pos="69.223358" lane="east_0"/>
        <vehicle id="zp.3" speed="12.006815" pos="183.019762" lane="mid_0"/>
        <vehicle id="zp.4" speed="11.793827" pos="271.037847" lane="west_0"/>
        <vehicle id="zp.5" speed="10.931906" pos="249.740289" lane="west_0"/>
        <vehicle id="zp.6" speed="13.745486" pos="188.905252" lane="west_0"/>
        <vehicle id="zp.7" speed="12.862684" pos="97.866884" lane="west_0"/>
        <vehicle id="zp.8" speed="1.699163" pos="6.799163" lane="west_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="ap.0" speed="11.295107" pos="59.854467" lane="east_0"/>
        <vehicle id="ap.1" speed="11.644816" pos="146.063725" lane="mid_0"/>
        <vehicle id="ap.2" speed="10.871368" pos="124.581763" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.097718" pos="62.174905" lane="mid_0"/>
        <vehicle id="ap.4" speed="10.926914" pos="43.011478" lane="mid_0"/>
        <vehicle id="ap.5" speed="10.950449" pos="22.119202" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.316237" pos="240.372741" lane="west_0"/>
        <vehicle id="ap.7" speed="15.345628" pos="165.118904" lane="west_0"/>
        <vehicle id="ap.8" speed="11.480501" pos="73.117614" lane="west_0"/>
        <vehicle id="ap.9" speed="10.049420" pos="33.609224" lane="west_0"/>
        <vehicle id="bp.4" speed="13.869832" pos="169.331753" lane="east_0"/>
        <vehicle id="mper.4" speed="12.699486" pos="38.860147" lane="east_0"/>
        <vehicle id="mper.5" speed="12.459466" pos="91.955765" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.250847" pos="101.423153" lane="east_0"/>
        <vehicle id="zp.2" speed="11.295060" pos="80.518418" lane="east_0"/>
        <vehicle id="zp.3" speed="11.280273" pos="194.300035" lane="mid_0"/>
        <vehicle id="zp.4" speed="12.008448" pos="283.046296" lane="west_0"/>
        <vehicle id="zp.5" speed="11.729012" pos="261.469301" lane="west_0"/>
        <vehicle id="zp.6" speed="13.466021" pos="202.371272" lane="west_0"/>
        <vehicle id="zp.7" speed="12.461833" pos="110.328717" lane="west_0"/>
        <vehicle id="zp.8" speed="4.086832" pos="10.885995" lane="west_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="ap.0" speed="11.865127" pos="71.719594" lane="east_0"/>
        <vehicle id="ap.1" speed="11.455864" pos="157.519589" lane="mid_0"/>
        <vehicle id="ap.10" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="ap.2" speed="12.056419" pos="136.638182" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.320645" pos="72.495550" lane="mid_0"/>
        <vehicle id="ap.4" speed="9.901345" pos="52.912822" lane="mid_0"/>
        <vehicle id="ap.5" speed="11.660320" pos="33.779523" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.544256" pos="251.916997" lane="west_0"/>
        <vehicle id="ap.7" speed="14.334905" pos="179.453808" lane="west_0"/>
        <vehicle id="ap.8" speed="11.644832" pos="84.762446" lane="west_0"/>
        <vehicle id="ap.9" speed="11.770736" pos="45.379960" lane="west_0"/>
        <vehicle id="bp.4" speed="13.971163" pos="183.302916" lane="east_0"/>
        <vehicle id="mper.4" speed="11.348292" pos="50.208439" lane="east_0"/>
        <vehicle id="mper.5" speed="12.296837" pos="104.252602" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.906979" pos="113.330132" lane="east_0"/>
        <vehicle id="zp.2" speed="11.326542" pos="91.844961" lane="east_0"/>
        <vehicle id="zp.3" speed="12.240534" pos="6.540569" lane="east_0"/>
        <vehicle id="zp.4" speed="11.744993" pos="294.791289" lane="west_0"/>
        <vehicle id="zp.5" speed="11.646781" pos="273.116083" lane="west_0"/>
        <vehicle id="zp.6" speed="13.773333" pos="216.144605" lane="west_0"/>
        <vehicle id="zp.7" speed="12.525128" pos="122.853845" lane="west_0"/>
        <vehicle id="zp.8" speed="5.944532" pos="16.830526" lane="west_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="ap.0" speed="11.726106" pos="83.445699" lane="east_0"/>
        <vehicle id="ap.1" speed="10.637294" pos="168.156883" lane="mid_0"/>
        <vehicle id="ap.10" speed="1.424005" pos="6.524005" lane="west_0"/>
        <vehicle id="ap.2" speed="10.976044" pos="147.614226" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.521056" pos="83.016605" lane="mid_0"/>
        <vehicle id="ap.4" speed="9.830023" pos="62.742845" lane="mid_0"/>
        <vehicle id="ap.5" speed="9.881388" pos="43.660911" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.862859" pos="263.779856" lane="west_0"/>
        <vehicle id="ap.7" speed="15.121998" pos="194.575806" lane="west_0"/>
        <vehicle id="ap.8" speed="12.246707" pos="97.009153" lane="west_0"/>
        <vehicle id="ap.9" speed="13.223991" pos="58.603952" lane="west_0"/>
        <vehicle id="bp.4" speed="14.049558" pos="197.352474" lane="east_0"/>
        <vehicle id="bp.5" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.4" speed="12.008998" pos="62.217438" lane="east_0"/>
        <vehicle id="mper.5" speed="12.274064" pos="116.526666" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.684065" pos="125.014197" lane="east_0"/>
        <vehicle id="zp.2" speed="12.455219" pos="104.300179" lane="east_0"/>
        <vehicle id="zp.3" speed="12.117666" pos="18.658235" lane="east_0"/>
        <vehicle id="zp.4" speed="12.148363" pos="6.939652" lane="mid_0"/>
        <vehicle id="zp.5" speed="12.385200" pos="285.501283" lane="west_0"/>
        <vehicle id="zp.6" speed="13.645562" pos="229.790167" lane="west_0"/>
        <vehicle id="zp.7" speed="12.733334" pos="135.587179" lane="west_0"/>
        <vehicle id="zp.8" speed="8.301328" pos="25.131855" lane="west_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="ap.0" speed="11.927305" pos="95.373005" lane="east_0"/>
        <vehicle id="ap.1" speed="11.223204" pos="179.380086" lane="mid_0"/>
        <vehicle id="ap.10" speed="3.343390" pos="9.867395" lane="west_0"/>
        <vehicle id="ap.2" speed="10.569954" pos="158.184180" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.530550" pos="93.547155" lane="mid_0"/>
        <vehicle id="ap.4" speed="10.709116" pos="73.451961" lane="mid_0"/>
        <vehicle id="ap.5" speed="10.219973" pos="53.880884" lane="mid_0"/>
        <vehicle id="ap.6" speed="12.662646" pos="276.442501" lane="west_0"/>
        <vehicle id="ap.7" speed="14.620879" pos="209.196685" lane="west_0"/>
        <vehicle id="ap.8" speed="11.668872" pos="108.678025" lane="west_0"/>
        <vehicle id="ap.9" speed="13.630859" pos="72.234811" lane="west_0"/>
        <vehicle id="bp.5" speed="1.867742" pos="6.967742" lane="east_0"/>
        <vehicle id="mper.4" speed="11.775176" pos="73.992614" lane="east_0"/>
        <vehicle id="mper.5" speed="12.695655" pos="129.222321" lane="mid_0"/>
        <vehicle id="zp.1" speed="12.199010" pos="137.213207" lane="east_0"/>
        <vehicle id="zp.2" speed="11.029223" pos="115.329402" lane="east_0"/>
        <vehicle id="zp.3" speed="11.849262" pos="30.507497" lane="east_0"/>
        <vehicle id="zp.4" speed="11.274972" pos="18.214624" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.859574" pos="297.360857" lane="west_0"/>
        <vehicle id="zp.6" speed="13.433914" pos="243.224081" lane="west_0"/>
        <vehicle id="zp.7" speed="11.996880" pos="147.584059" lane="west_0"/>
        <vehicle id="zp.8" speed="10.324411" pos="35.456266" lane="west_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="ap.0" speed="10.324778" pos="105.697783" lane="east_0"/>
        <vehicle id="ap.1" speed="10.600589" pos="189.980676" lane="mid_0"/>
        <vehicle id="ap.10" speed="5.453885" pos="15.321280" lane="west_0"/>
        <vehicle id="ap.2" speed="11.417012" pos="169.601192" lane="mid_0"/>
        <vehicle id="ap.3" speed="11.155001" pos="104.702156" lane="mid_0"/>
        <vehicle id="ap.4" speed="10.387934" pos="83.839895" lane="mid_0"/>
        <vehicle id="ap.5" speed="10.325088" pos="64.205972" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.544798" pos="287.987299" lane="west_0"/>
        <vehicle id="ap.7" speed="14.382172" pos="223.578857" lane="west_0"/>
        <vehicle id="ap.8" speed="11.770764" pos="120.448789" lane="west_0"/>
        <vehicle id="ap.9" speed="13.682044" pos="85.916855" lane="west_0"/>
        <vehicle id="bp.5" speed="3.681999" pos="10.649741" lane="east_0"/>
        <vehicle id="mper.4" speed="12.396870" pos="86.389484" lane="east_0"/>
        <vehicle id="mper.5" speed="12.918337" pos="142.140658" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.578726" pos="148.791933" lane="east_0"/>
        <vehicle id="zp.2" speed="12.022771" pos="127.352173" lane="east_0"/>
        <vehicle id="zp.3" speed="11.933845" pos="42.441343" lane="east_0"/>
        <vehicle id="zp.4" speed="12.117904" pos="30.332528" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.317083" pos="8.677940" lane="mid_0"/>
        <vehicle id="zp.6" speed="13.933738" pos="257.157819" lane="west_0"/>
        <vehicle id="zp.7" speed="12.153183" pos="159.737242" lane="west_0"/>
        <vehicle id="zp.8" speed="11.711818" pos="47.168084" lane="west_0"/>
        <vehicle id="zp.9" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="ap.0" speed="11.750761" pos="117.448544" lane="east_0"/>
        <vehicle id="ap.1" speed="8.567914" pos="198.548590" lane="mid_0"/>
        <vehicle id="ap.10" speed="7.378675" pos="22.699955" lane="west_0"/>
        <vehicle id="ap.2" speed="11.045415" pos="180.646607" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.221488" pos="114.923644" lane="mid_0"/>
        <vehicle id="ap.4" speed="11.753118" pos="95.593013" lane="mid_0"/>
        <vehicle id="ap.5" speed="10.344217" pos="74.550189" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.725906" pos="299.713205" lane="west_0"/>
        <vehicle id="ap.7" speed="14.853383" pos="238.432240" lane="west_0"/>
        <vehicle id="ap.8" speed="11.958840" pos="132.407629" lane="west_0"/>
        <vehicle id="ap.9" speed="13.098873" pos="99.015728" lane="west_0"/>
        <vehicle id="bp.5" speed="5.056290" pos="15.706030" lane="east_0"/>
        <vehicle id="mper.4" speed="10.554972" pos="96.944456" lane="east_0"/>
        <vehicle id="mper.5" speed="12.504856" pos="154.645514" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.706370" pos="160.498303" lane="east_0"/>
        <vehicle id="zp.2" speed="11.663611" pos="139.015784" lane="east_0"/>
        <vehicle id="zp.3" speed="11.960487" pos="54.401830" lane="east_0"/>
        <vehicle id="zp.4" speed="12.167861" pos="42.500388" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.963873" pos="20.641813" lane="mid_0"/>
        <vehicle id="zp.6" speed="13.646442" pos="270.804261" lane="west_0"/>
        <vehicle id="zp.7" speed="12.854820" pos="172.592062" lane="west_0"/>
        <vehicle id="zp.8" speed="12.560135" pos="59.728219" lane="west_0"/>
        <vehicle id="zp.9" speed="1.634604" pos="6.734604" lane="west_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="ap.0" speed="12.087810" pos="129.536354" lane="east_0"/>
        <vehicle id="ap.1" speed="6.921529" pos="5.470119" lane="east_0"/>
        <vehicle id="ap.10" speed="8.695763" pos="31.395718" lane="west_0"/>
        <vehicle id="ap.2" speed="8.689546" pos="189.336153" lane="mid_0"/>
        <vehicle id="ap.3" speed="10.573329" pos="125.496974" lane="mid_0"/>
        <vehicle id="ap.4" speed="9.846268" pos="105.439281" lane="mid_0"/>
        <vehicle id="ap.5" speed="11.804691" pos="86.354879" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.319454" pos="11.032658" lane="mid_0"/>
        <vehicle id="ap.7" speed="15.278813" pos="253.711053" lane="west_0"/>
        <vehicle id="ap.8" speed="11.367040" pos="143.774669" lane="west_0"/>
        <vehicle id="ap.9" speed="13.210932" pos="112.226660" lane="west_0"/>
        <vehicle id="bp.5" speed="6.511681" pos="22.217712" lane="east_0"/>
        <vehicle id="mper.4" speed="11.264983" pos="108.209439" lane="east_0"/>
        <vehicle id="mper.5" speed="12.213268" pos="166.858782" lane="mid_0"/>
        <vehicle id="zp.1" speed="12.139794" pos="172.638097" lane="east_0"/>
        <vehicle id="zp.2" speed="11.686228" pos="150.702012" lane="east_0"/>
        <vehicle id="zp.3" speed="12.048337" pos="66.450167" lane="east_0"/>
        <vehicle id="zp.4" speed="11.639572" pos="54.139960" lane="mid_0"/>
        <vehicle id="zp.5" speed="12.145880" pos="32.787693" lane="mid_0"/>
        <vehicle id="zp.6" speed="14.119281" pos="284.923542" lane="west_0"/>
        <vehicle id="zp.7" speed="12.346810" pos="184.938872" lane="west_0"/>
        <vehicle id="zp.8" speed="11.939394" pos="71.667613" lane="west_0"/>
        <vehicle id="zp.9" speed="3.497153" pos="10.231757" lane="west_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="ap.0" speed="11.295148" pos="140.831502" lane="east_0"/>
        <vehicle id="ap.1" speed="6.746238" pos="12.216357" lane="east_0"/>
        <vehicle id="ap.10" speed="10.353392" pos="41.749110" lane="west_0"/>
        <vehicle id="ap.2" speed="7.620270" pos="196.956423" lane="mid_0"/>
        <vehicle id="ap.3" speed="11.243266" pos="136.740240" lane="mid_0"/>
        <vehicle id="ap.4" speed="10.224490" pos="115.663771" lane="mid_0"/>
        <vehicle id="ap.5" speed="9.481237" pos="95.836116" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.639705" pos="22.672363" lane="mid_0"/>
        <vehicle id="ap.7" speed="14.847011" pos="268.558064" lane="west_0"/>
        <vehicle id="ap.8" speed="11.901667" pos="155.676336" lane="west_0"/>
        <vehicle id="ap.9" speed="13.469056" pos="125.695716" lane="west_0"/>
        <vehicle id="bp.5" speed="8.974539" pos="31.192251" lane="east_0"/>
        <vehicle id="mper.4" speed="12.282855" pos="120.492293" lane="east_0"/>
        <vehicle id="mper.5" speed="9.617632" pos="176.476414" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.031261" pos="183.669359" lane="east_0"/>
        <vehicle id="zp.10" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="zp.2" speed="12.093231" pos="162.795243" lane="east_0"/>
        <vehicle id="zp.3" speed="11.434500" pos="77.884667" lane="east_0"/>
        <vehicle id="zp.4" speed="11.008340" pos="65.148300" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.199717" pos="43.987410" lane="mid_0"/>
        <vehicle id="zp.6" speed="13.522654" pos="298.446196" lane="west_0"/>
        <vehicle id="zp.7" speed="12.112975" pos="197.051847" lane="west_0"/>
        <vehicle id="zp.8" speed="12.350492" pos="84.018105" lane="west_0"/>
        <vehicle id="zp.9" speed="4.856113" pos="15.087870" lane="west_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="ap.0" speed="12.599095" pos="153.430597" lane="east_0"/>
        <vehicle id="ap.1" speed="8.197974" pos="20.414331" lane="east_0"/>
        <vehicle id="ap.10" speed="12.552471" pos="54.301581" lane="west_0"/>
        <vehicle id="ap.2" speed="7.231753" pos="4.188176" lane="east_0"/>
        <vehicle id="ap.3" speed="10.562356" pos="147.302596" lane="mid_0"/>
        <vehicle id="ap.4" speed="11.851134" pos="127.514905" lane="mid_0"/>
        <vehicle id="ap.5" speed="9.978026" pos="105.814142" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.395284" pos="34.067647" lane="mid_0"/>
        <vehicle id="ap.7" speed="14.847971" pos="283.406035" lane="west_0"/>
        <vehicle id="ap.8" speed="11.895796" pos="167.572133" lane="west_0"/>
        <vehicle id="ap.9" speed="13.282123" pos="138.977840" lane="west_0"/>
        <vehicle id="bp.5" speed="10.414212" pos="41.606463" lane="east_0"/>
        <vehicle id="mper.4" speed="11.566961" pos="132.059254" lane="east_0"/>
        <vehicle id="mper.5" speed="9.484274" pos="185.960688" lane="mid_0"/>
        <vehicle id="zp.1" speed="11.646373" pos="195.315732" lane="east_0"/>
        <vehicle id="zp.10" speed="2.051264" pos="7.151264" lane="west_0"/>
        <vehicle id="zp.2" speed="10.767106" pos="173.562348" lane="east_0"/>
        <vehicle id="zp.3" speed="11.716462" pos="89.601129" lane="east_0"/>
        <vehicle id="zp.4" speed="11.877596" pos="77.025897" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.512333" pos="55.499743" lane="mid_0"/>
        <vehicle id="zp.6" speed="12.827707" pos="11.273903" lane="mid_0"/>
        <vehicle id="zp.7" speed="11.986986" pos="209.038834" lane="west_0"/>
        <vehicle id="zp.8" speed="12.328199" pos="96.346304" lane="west_0"/>
        <vehicle id="zp.9" speed="6.452756" pos="21.540626" lane="west_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="ap.0" speed="10.338649" pos="163.769246" lane="east_0"/>
        <vehicle id="ap.1" speed="10.384569" pos="30.798900" lane="east_0"/>
        <vehicle id="ap.10" speed="14.751196" pos="69.052776" lane="west_0"/>
        <vehicle id="ap.2" speed="7.282688" pos="11.470863" lane="east_0"/>
        <vehicle id="ap.3" speed="10.974303" pos="158.276899" lane="mid_0"/>
        <vehicle id="ap.4" speed="10.077827" pos="137.592732" lane="mid_0"/>
        <vehicle id="ap.5" speed="11.500232" pos="117.314375" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.826466" pos="45.894113" lane="mid_0"/>
        <vehicle id="ap.7" speed="14.402985" pos="297.809020" lane="west_0"/>
        <vehicle id="ap.8" speed="12.459182" pos="180.031315" lane="west_0"/>
        <vehicle id="ap.9" speed="13.080499" pos="152.058339" lane="west_0"/>
        <vehicle id="bp.5" speed="12.551025" pos="54.157488" lane="east_0"/>
        <vehicle id="mper.4" speed="12.864130" pos="144.923384" lane="east_0"/>
        <vehicle id="mper.5" speed="8.299483" pos="194.260171" lane="mid_0"/>
        <vehicle id="zp.10" speed="4.200277" pos="11.351541" lane="west_0"/>
        <vehicle id="zp.2" speed="12.093395" pos="185.655743" lane="east_0"/>
        <vehicle id="zp.3" speed="11.093006" pos="100.694136" lane="east_0"/>
        <vehicle id="zp.4" speed="11.402138" pos="88.428034" lane="mid_0"/>
        <vehicle id="zp.5" speed="12.041677" pos="67.541420" lane="mid_0"/>
        <vehicle id="zp.6" speed="11.935941" pos="23.209844" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.287824" pos="221.326658" lane="west_0"/>
        <vehicle id="zp.8" speed="11.838384" pos="108.184687" lane="west_0"/>
        <vehicle id="zp.9" speed="7.940017" pos="29.480644" lane="west_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="ap.0" speed="12.503657" pos="176.272903" lane="east_0"/>
        <vehicle id="ap.1" speed="11.734985" pos="42.533885" lane="east_0"/>
        <vehicle id="ap.10" speed="14.689946" pos="83.742722" lane="west_0"/>
        <vehicle id="ap.11" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="ap.2" speed="8.819268" pos="20.290132" lane="east_0"/>
        <vehicle id="ap.3" speed="10.746878" pos="169.023777" lane="mid_0"/>
        <vehicle id="ap.4" speed="11.077613" pos="148.670345" lane="mid_0"/>
        <vehicle id="ap.5" speed="10.037721" pos="127.352095" lane="mid_0"/>
        <vehicle id="ap.6" speed="12.507225" pos="58.401338" lane="mid_0"/>
        <vehicle id="ap.7" speed="13.325645" pos="11.134665" lane="mid_0"/>
        <vehicle id="ap.8" speed="12.281454" pos="192.312770" lane="west_0"/>
        <vehicle id="ap.9" speed="12.907650" pos="164.965989" lane="west_0"/>
        <vehicle id="bp.5" speed="14.595785" pos="68.753272" lane="east_0"/>
        <vehicle id="mper.4" speed="10.377737" pos="155.301121" lane="east_0"/>
        <vehicle id="mper.5" speed="8.395365" pos="2.655536" lane="east_0"/>
        <vehicle id="zp.10" speed="5.713782" pos="17.065323" lane="west_0"/>
        <vehicle id="zp.2" speed="12.791301" pos="198.447044" lane="east_0"/>
        <vehicle id="zp.3" speed="11.415928" pos="112.110064" lane="east_0"/>
        <vehicle id="zp.4" speed="11.568711" pos="99.996745" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.626301" pos="79.167721" lane="mid_0"/>
        <vehicle id="zp.6" speed="12.163780" pos="35.373624" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.835194" pos="234.161852" lane="west_0"/>
        <vehicle id="zp.8" speed="11.947028" pos="120.131715" lane="west_0"/>
        <vehicle id="zp.9" speed="10.198532" pos="39.679176" lane="west_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="ap.0" speed="12.299631" pos="188.572534" lane="east_0"/>
        <vehicle id="ap.1" speed="11.071690" pos="53.605574" lane="east_0"/>
        <vehicle id="ap.10" speed="13.894045" pos="97.636767" lane="west_0"/>
        <vehicle id="ap.11" speed="1.828034" pos="6.928034" lane="west_0"/>
        <vehicle id="ap.2" speed="10.724952" pos="31.015084" lane="east_0"/>
        <vehicle id="ap.3" speed="11.230562" pos="180.254339" lane="mid_0"/>
        <vehicle id="ap.4" speed="10.441473" pos="159.111818" lane="mid_0"/>
        <vehicle id="ap.5" speed="11.329904" pos="138.681999" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.026175" pos="69.427513" lane="mid_0"/>
        <vehicle id="ap.7" speed="13.501090" pos="24.635755" lane="mid_0"/>
        <vehicle id="ap.8" speed="12.030524" pos="204.343293" lane="west_0"/>
        <vehicle id="ap.9" speed="12.753306" pos="177.719294" lane="west_0"/>
        <vehicle id="bp.5" speed="15.795561" pos="84.548834" lane="east_0"/>
        <vehicle id="mper.4" speed="12.429816" pos="167.730937" lane="east_0"/>
        <vehicle id="mper.5" speed="8.774987" pos="11.430523" lane="east_0"/>
        <vehicle id="mper.6" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.10" speed="7.514057" pos="24.579380" lane="west_0"/>
        <vehicle id="zp.3" speed="12.248887" pos="124.358951" lane="east_0"/>
        <vehicle id="zp.4" speed="12.143858" pos="112.140604" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.723742" pos="90.891462" lane="mid_0"/>
        <vehicle id="zp.6" speed="13.231444" pos="48.605068" lane="mid_0"/>
        <vehicle id="zp.7" speed="11.815737" pos="245.977588" lane="west_0"/>
        <vehicle id="zp.8" speed="12.310220" pos="132.441935" lane="west_0"/>
        <vehicle id="zp.9" speed="10.937365" pos="50.616541" lane="west_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="ap.1" speed="11.385425" pos="64.990999" lane="east_0"/>
        <vehicle id="ap.10" speed="14.036483" pos="111.673250" lane="west_0"/>
        <vehicle id="ap.11" speed="3.563260" pos="10.491295" lane="west_0"/>
        <vehicle id="ap.2" speed="11.972057" pos="42.987141" lane="east_0"/>
        <vehicle id="ap.3" speed="11.198685" pos="191.453024" lane="mid_0"/>
        <vehicle id="ap.4" speed="11.668918" pos="170.780736" lane="mid_0"/>
        <vehicle id="ap.5" speed="10.181278" pos="148.863278" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.219989" pos="80.647502" lane="mid_0"/>
        <vehicle id="ap.7" speed="12.888389" pos="37.524145" lane="mid_0"/>
        <vehicle id="ap.8" speed="11.392652" pos="215.735945" lane="west_0"/>
        <vehicle id="ap.9" speed="12.598835" pos="190.318130" lane="west_0"/>
        <vehicle id="bp.5" speed="15.853789" pos="100.402623" lane="east_0"/>
        <vehicle id="mper.4" speed="12.357879" pos="180.088817" lane="east_0"/>
        <vehicle id="mper.5" speed="10.860459" pos="22.290982" lane="east_0"/>
        <vehicle id="mper.6" speed="2.566249" pos="7.666249" lane="mid_0"/>
        <vehicle id="zp.10" speed="9.217135" pos="33.796515" lane="west_0"/>
        <vehicle id="zp.3" speed="11.357758" pos="135.716709" lane="east_0"/>
        <vehicle id="zp.4" speed="11.163508" pos="123.304112" lane="mid_0"/>
        <vehicle id="zp.5" speed="12.216973" pos="103.108435" lane="mid_0"/>
        <vehicle id="zp.6" speed="10.716444" pos="59.321512" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.838453" pos="258.816041" lane="west_0"/>
        <vehicle id="zp.8" speed="12.910813" pos="145.352749" lane="west_0"/>
        <vehicle id="zp.9" speed="10.433867" pos="61.050408" lane="west_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="ap.1" speed="11.451268" pos="76.442267" lane="east_0"/>
        <vehicle id="ap.10" speed="14.585263" pos="126.258513" lane="west_0"/>
        <vehicle id="ap.11" speed="5.963299" pos="16.454594" lane="west_0"/>
        <vehicle id="ap.2" speed="11.750142" pos="54.737282" lane="east_0"/>
        <vehicle id="ap.3" speed="10.294692" pos="1.747716" lane="east_0"/>
        <vehicle id="ap.4" speed="11.853308" pos="182.634044" lane="mid_0"/>
        <vehicle id="ap.5" speed="11.340400" pos="160.203677" lane="mid_0"/>
        <vehicle id="ap.6" speed="12.255180" pos="92.902682" lane="mid_0"/>
        <vehicle id="ap.7" speed="10.616493" pos="48.140638" lane="mid_0"/>
        <vehicle id="ap.8" speed="12.058161" pos="227.794106" lane="west_0"/>
        <vehicle id="ap.9" speed="13.154021" pos="203.472151" lane="west_0"/>
        <vehicle id="bp.5" speed="15.586987" pos="115.989610" lane="east_0"/>
        <vehicle id="mper.4" speed="13.732097" pos="193.820913" lane="east_0"/>
        <vehicle id="mper.5" speed="11.654225" pos="33.945207" lane="east_0"/>
        <vehicle id="mper.6" speed="4.226181" pos="11.892430" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.157296" pos="44.953812" lane="west_0"/>
        <vehicle id="zp.11" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="zp.3" speed="12.039147" pos="147.755856" lane="east_0"/>
        <vehicle id="zp.4" speed="10.975620" pos="134.279732" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.278329" pos="114.386765" lane="mid_0"/>
        <vehicle id="zp.6" speed="11.082257" pos="70.403769" lane="mid_0"/>
        <vehicle id="zp.7" speed="11.835737" pos="270.651778" lane="west_0"/>
        <vehicle id="zp.8" speed="11.828896" pos="157.181645" lane="west_0"/>
        <vehicle id="zp.9" speed="10.407051" pos="71.457460" lane="west_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="ap.1" speed="11.651301" pos="88.093568" lane="east_0"/>
        <vehicle id="ap.10" speed="14.055953" pos="140.314466" lane="west_0"/>
        <vehicle id="ap.11" speed="7.467357" pos="23.921951" lane="west_0"/>
        <vehicle id="ap.2" speed="11.105523" pos="65.842806" lane="east_0"/>
        <vehicle id="ap.3" speed="10.070558" pos="11.818274" lane="east_0"/>
        <vehicle id="ap.4" speed="10.110663" pos="192.744706" lane="mid_0"/>
        <vehicle id="ap.5" speed="12.173596" pos="172.377273" lane="mid_0"/>
        <vehicle id="ap.6" speed="10.941946" pos="103.844628" lane="mid_0"/>
        <vehicle id="ap.7" speed="12.092990" pos="60.233628" lane="mid_0"/>
        <vehicle id="ap.8" speed="11.989608" pos="239.783714" lane="west_0"/>
        <vehicle id="ap.9" speed="13.529555" pos="217.001706" lane="west_0"/>
        <vehicle id="bp.5" speed="14.988166" pos="130.977776" lane="east_0"/>
        <vehicle id="mper.5" speed="11.933696" pos="45.878903" lane="east_0"/>
        <vehicle id="mper.6" speed="6.329960" pos="18.222390" lane="mid_0"/>
        <vehicle id="zp.10" speed="13.188015" pos="58.141827" lane="west_0"/>
        <vehicle id="zp.11" speed="2.595625" pos="7.695625" lane="west_0"/>
        <vehicle id="zp.3" speed="11.732938" pos="159.488794" lane="east_0"/>
        <vehicle id="zp.4" speed="11.970484" pos="146.250216" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.152527" pos="125.539292" lane="mid_0"/>
        <vehicle id="zp.6" speed="12.185558" pos="82.589327" lane="mid_0"/>
        <vehicle id="zp.7" speed="13.010687" pos="283.662465" lane="west_0"/>
        <vehicle id="zp.8" speed="12.165896" pos="169.347540" lane="west_0"/>
        <vehicle id="zp.9" speed="10.237096" pos="81.694555" lane="west_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="ap.1" speed="10.830465" pos="98.924033" lane="east_0"/>
        <vehicle id="ap.10" speed="13.747605" pos="154.062072" lane="west_0"/>
        <vehicle id="ap.11" speed="9.150343" pos="33.072294" lane="west_0"/>
        <vehicle id="ap.2" speed="12.037698" pos="77.880504" lane="east_0"/>
        <vehicle id="ap.3" speed="10.930597" pos="22.748871" lane="east_0"/>
        <vehicle id="ap.4" speed="10.091157" pos="2.835863" lane="east_0"/>
        <vehicle id="ap.5" speed="9.865621" pos="182.242895" lane="mid_0"/>
        <vehicle id="ap.6" speed="12.060106" pos="115.904734" lane="mid_0"/>
        <vehicle id="ap.7" speed="12.485121" pos="72.718749" lane="mid_0"/>
        <vehicle id="ap.8" speed="12.143891" pos="251.927605" lane="west_0"/>
        <vehicle id="ap.9" speed="12.712982" pos="229.714689" lane="west_0"/>
        <vehicle id="bp.5" speed="14.166656" pos="145.144432" lane="east_0"/>
        <vehicle id="mper.5" speed="10.632031" pos="56.510934" lane="east_0"/>
        <vehicle id="mper.6" speed="8.121944" pos="26.344335" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.820953" pos="69.962780" lane="west_0"/>
        <vehicle id="zp.11" speed="4.788415" pos="12.484040" lane="west_0"/>
        <vehicle id="zp.3" speed="11.936986" pos="171.425780" lane="east_0"/>
        <vehicle id="zp.4" speed="10.962435" pos="157.212651" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.454410" pos="136.993703" lane="mid_0"/>
        <vehicle id="zp.6" speed="10.819276" pos="93.408603" lane="mid_0"/>
        <vehicle id="zp.7" speed="11.804793" pos="295.467258" lane="west_0"/>
        <vehicle id="zp.8" speed="12.847621" pos="182.195161" lane="west_0"/>
        <vehicle id="zp.9" speed="11.202451" pos="92.897007" lane="west_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="ap.1" speed="10.438598" pos="109.362632" lane="east_0"/>
        <vehicle id="ap.10" speed="14.112634" pos="168.174706" lane="west_0"/>
        <vehicle id="ap.11" speed="10.454270" pos="43.526564" lane="west_0"/>
        <vehicle id="ap.2" speed="11.686534" pos="89.567038" lane="east_0"/>
        <vehicle id="ap.3" speed="10.529305" pos="33.278177" lane="east_0"/>
        <vehicle id="ap.4" speed="10.154801" pos="12.990664" lane="east_0"/>
        <vehicle id="ap.5" speed="9.937949" pos="192.180844" lane="mid_0"/>
        <vehicle id="ap.6" speed="11.511383" pos="127.416117" lane="mid_0"/>
        <vehicle id="ap.7" speed="11.295357" pos="84.014106" lane="mid_0"/>
        <vehicle id="ap.8" speed="11.713865" pos="263.641469" lane="west_0"/>
        <vehicle id="ap.9" speed="11.911486" pos="241.626175" lane="west_0"/>
        <vehicle id="bp.5" speed="13.668287" pos="158.812720" lane="east_0"/>
        <vehicle id="mper.5" speed="12.301174" pos="68.812108" lane="east_0"/>
        <vehicle id="mper.6" speed="9.425360" pos="35.769695" lane="mid_0"/>
        <vehicle id="zp.10" speed="12.608493" pos="82.571273" lane="west_0"/>
        <vehicle id="zp.11" speed="6.147142" pos="18.631182" lane="west_0"/>
        <vehicle id="zp.3" speed="12.065412" pos="183.491192" lane="east_0"/>
        <vehicle id="zp.4" speed="11.802380" pos="169.015031" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.132380" pos="148.126082" lane="mid_0"/>
        <vehicle id="zp.6" speed="11.786993" pos="105.195596" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.187646" pos="7.654904" lane="mid_0"/>
        <vehicle id="zp.8" speed="12.811417" pos="195.006578" lane="west_0"/>
        <vehicle id="zp.9" speed="10.937328" pos="103.834335" lane="west_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="ap.1" speed="11.668739" pos="121.031370" lane="east_0"/>
        <vehicle id="ap.10" speed="13.694268" pos="181.868974" lane="west_0"/>
        <vehicle id="ap.11" speed="12.045994" pos="55.572558" lane="west_0"/>
        <vehicle id="ap.2" speed="11.014298" pos="100.581335" lane="east_0"/>
        <vehicle id="ap.3" speed="10.873146" pos="44.151323" lane="east_0"/>
        <vehicle id="ap.4" speed="10.100962" pos="23.091626" lane="east_0"/>
        <vehicle id="ap.5" speed="10.701447" pos="2.882291" lane="east_0"/>
        <vehicle id="ap.6" speed="11.406896" pos="138.823013" lane="mid_0"/>
        <vehicle id="ap.7" speed="11.152688" pos="95.166793" lane="mid_0"/>
        <vehicle id="ap.8" speed="11.478402" pos="275.119872" lane="west_0"/>
        <vehicle id="ap.9" speed="12.490463" pos="254.116638" lane="west_0"/>
        <vehicle id="bp.5" speed="13.167726" pos="171.980445" lane="east_0"/>
        <vehicle id="mper.5" speed="11.846759" pos="80.658867" lane="east_0"/>
        <vehicle id="mper.6" speed="11.155476" pos="46.925171" lane="mid_0"/>
        <vehicle id="mper.7" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.478603" pos="94.049876" lane="west_0"/>
        <vehicle id="zp.11" speed="7.669070" pos="26.300253" lane="west_0"/>
        <vehicle id="zp.3" speed="11.604442" pos="195.095634" lane="east_0"/>
        <vehicle id="zp.4" speed="11.215084" pos="180.230115" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.795244" pos="159.921326" lane="mid_0"/>
        <vehicle id="zp.6" speed="12.548101" pos="117.743696" lane="mid_0"/>
        <vehicle id="zp.7" speed="11.749932" pos="19.404836" lane="mid_0"/>
        <vehicle id="zp.8" speed="12.196088" pos="207.202666" lane="west_0"/>
        <vehicle id="zp.9" speed="11.236107" pos="115.070442" lane="west_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="ap.1" speed="10.850744" pos="131.882114" lane="east_0"/>
        <vehicle id="ap.10" speed="13.685896" pos="195.554870" lane="west_0"/>
        <vehicle id="ap.11" speed="14.224553" pos="69.797111" lane="west_0"/>
        <vehicle id="ap.2" speed="11.907141" pos="112.488476" lane="east_0"/>
        <vehicle id="ap.3" speed="10.685450" pos="54.836773" lane="east_0"/>
        <vehicle id="ap.4" speed="11.186212" pos="34.277838" lane="east_0"/>
        <vehicle id="ap.5" speed="9.688741" pos="12.571032" lane="east_0"/>
        <vehicle id="ap.6" speed="11.387672" pos="150.210684" lane="mid_0"/>
        <vehicle id="ap.7" speed="12.636725" pos="107.803518" lane="mid_0"/>
        <vehicle id="ap.8" speed="11.356927" pos="286.476799" lane="west_0"/>
        <vehicle id="ap.9" speed="11.343458" pos="265.460096" lane="west_0"/>
        <vehicle id="bp.5" speed="12.629594" pos="184.610039" lane="east_0"/>
        <vehicle id="mper.5" speed="10.793140" pos="91.452006" lane="east_0"/>
        <vehicle id="mper.6" speed="13.174297" pos="60.099468" lane="mid_0"/>
        <vehicle id="mper.7" speed="1.676773" pos="6.776773" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.172700" pos="105.222577" lane="west_0"/>
        <vehicle id="zp.11" speed="9.660894" pos="35.961147" lane="west_0"/>
        <vehicle id="zp.4" speed="11.066040" pos="191.296154" lane="mid_0"/>
        <vehicle id="zp.5" speed="11.167208" pos="171.088535" lane="mid_0"/>
        <vehicle id="zp.6" speed="12.072533" pos="129.816230" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.693431" pos="32.098267" lane="mid_0"/>
        <vehicle id="zp.8" speed="12.275714" pos="219.478380" lane="west_0"/>
        <vehicle id="zp.9" speed="10.681461" pos="125.751903" lane="west_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="ap.1" speed="11.420989" pos="143.303103" lane="east_0"/>
        <vehicle id="ap.10" speed="13.143730" pos="208.698600" lane="west_0"/>
        <vehicle id="ap.11" speed="14.469774" pos="84.266886" lane="west_0"/>
        <vehicle id="ap.2" speed="10.427536" pos="122.916012" lane="east_0"/>
        <vehicle id="ap.3" speed="11.216630" pos="66.053403" lane="east_0"/>
        <vehicle id="ap.4" speed="10.486173" pos="44.764011" lane="east_0"/>
        <vehicle id="ap.5" speed="11.712192" pos="24.283224" lane="east_0"/>
        <vehicle id="ap.6" speed="11.695173" pos="161.905858" lane="mid_0"/>
        <vehicle id="ap.7" speed="12.311674" pos="120.115192" lane="mid_0"/>
        <vehicle id="ap.8" speed="8.366416" pos="294.843214" lane="west_0"/>
        <vehicle id="ap.9" speed="11.632956" pos="277.093052" lane="west_0"/>
        <vehicle id="bp.5" speed="14.510833" pos="199.120872" lane="east_0"/>
        <vehicle id="mper.5" speed="11.576141" pos="103.028147" lane="east_0"/>
        <vehicle id="mper.6" speed="13.719648" pos="73.819116" lane="mid_0"/>
        <vehicle id="mper.7" speed="3.416210" pos="10.192983" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.750492" pos="115.973069" lane="west_0"/>
        <vehicle id="zp.11" speed="11.429875" pos="47.391022" lane="west_0"/>
        <vehicle id="zp.4" speed="10.905353" pos="2.201507" lane="east_0"/>
        <vehicle id="zp.5" speed="10.799007" pos="181.887542" lane="mid_0"/>
        <vehicle id="zp.6" speed="11.017755" pos="140.833984" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.828600" pos="44.926867" lane="mid_0"/>
        <vehicle id="zp.8" speed="12.930503" pos="232.408883" lane="west_0"/>
        <vehicle id="zp.9" speed="10.285620" pos="136.037523" lane="west_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="ap.1" speed="11.420853" pos="154.723957" lane="east_0"/>
        <vehicle id="ap.10" speed="13.121126" pos="221.819726" lane="west_0"/>
        <vehicle id="ap.11" speed="14.100739" pos="98.367624" lane="west_0"/>
        <vehicle id="ap.2" speed="10.962675" pos="133.878688" lane="east_0"/>
        <vehicle id="ap.3" speed="10.843621" pos="76.897024" lane="east_0"/>
        <vehicle id="ap.4" speed="11.462493" pos="56.226504" lane="east_0"/>
        <vehicle id="ap.5" speed="10.495380" pos="34.778605" lane="east_0"/>
        <vehicle id="ap.6" speed="11.240681" pos="173.146538" lane="mid_0"/>
        <vehicle id="ap.7" speed="10.984450" pos="131.099642" lane="mid_0"/>
        <vehicle id="ap.8" speed="5.675746" pos="0.518960" lane="mid_0"/>
        <vehicle id="ap.9" speed="8.747844" pos="285.840896" lane="west_0"/>
        <vehicle id="mper.5" speed="10.036564" pos="113.064711" lane="east_0"/>
        <vehicle id="mper.6" speed="14.565218" pos="88.384334" lane="mid_0"/>
        <vehicle id="mper.7" speed="4.758067" pos="14.951050" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.695809" pos="126.668878" lane="west_0"/>
        <vehicle id="zp.11" speed="13.672526" pos="61.063548" lane="west_0"/>
        <vehicle id="zp.4" speed="10.898913" pos="13.100420" lane="east_0"/>
        <vehicle id="zp.5" speed="10.302275" pos="192.189816" lane="mid_0"/>
        <vehicle id="zp.6" speed="11.819145" pos="152.653130" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.773211" pos="57.700078" lane="mid_0"/>
        <vehicle id="zp.8" speed="12.848601" pos="245.257484" lane="west_0"/>
        <vehicle id="zp.9" speed="10.359841" pos="146.397364" lane="west_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="ap.1" speed="10.912072" pos="165.636029" lane="east_0"/>
        <vehicle id="ap.10" speed="13.537671" pos="235.357397" lane="west_0"/>
        <vehicle id="ap.11" speed="12.948878" pos="111.316502" lane="west_0"/>
        <vehicle id="ap.2" speed="11.543520" pos="145.422208" lane="east_0"/>
        <vehicle id="ap.3" speed="10.260378" pos="87.157402" lane="east_0"/>
        <vehicle id="ap.4" speed="11.501544" pos="67.728048" lane="east_0"/>
        <vehicle id="ap.5" speed="11.252780" pos="46.031384" lane="east_0"/>
        <vehicle id="ap.6" speed="10.302471" pos="183.449009" lane="mid_0"/>
        <vehicle id="ap.7" speed="12.512333" pos="143.611975" lane="mid_0"/>
        <vehicle id="ap.8" speed="4.865883" pos="5.384843" lane="mid_0"/>
        <vehicle id="ap.9" speed="6.058050" pos="291.898946" lane="west_0"/>
        <vehicle id="mper.5" speed="11.049602" pos="124.114313" lane="east_0"/>
        <vehicle id="mper.6" speed="14.329976" pos="102.714309" lane="mid_0"/>
        <vehicle id="mper.7" speed="6.443466" pos="21.394515" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.141335" pos="136.810213" lane="west_0"/>
        <vehicle id="zp.11" speed="13.785002" pos="74.848550" lane="west_0"/>
        <vehicle id="zp.12" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="zp.4" speed="10.636755" pos="23.737175" lane="east_0"/>
        <vehicle id="zp.5" speed="10.702212" pos="2.892028" lane="east_0"/>
        <vehicle id="zp.6" speed="11.369192" pos="164.022322" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.406603" pos="70.106680" lane="mid_0"/>
        <vehicle id="zp.8" speed="12.973867" pos="258.231351" lane="west_0"/>
        <vehicle id="zp.9" speed="10.926126" pos="157.323489" lane="west_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="ap.1" speed="11.539728" pos="177.175757" lane="east_0"/>
        <vehicle id="ap.10" speed="13.221960" pos="248.579357" lane="west_0"/>
        <vehicle id="ap.11" speed="12.657573" pos="123.974075" lane="west_0"/>
        <vehicle id="ap.2" speed="11.095308" pos="156.517516" lane="east_0"/>
        <vehicle id="ap.3" speed="11.079265" pos="98.236666" lane="east_0"/>
        <vehicle id="ap.4" speed="9.911813" pos="77.639861" lane="east_0"/>
        <vehicle id="ap.5" speed="12.346576" pos="58.377960" lane="east_0"/>
        <vehicle id="ap.6" speed="10.892365" pos="194.341374" lane="mid_0"/>
        <vehicle id="ap.7" speed="11.101200" pos="154.713175" lane="mid_0"/>
        <vehicle id="ap.8" speed="6.391331" pos="11.776174" lane="mid_0"/>
        <vehicle id="ap.9" speed="4.156771" pos="296.055717" lane="west_0"/>
        <vehicle id="mper.5" speed="11.637320" pos="135.751633" lane="east_0"/>
        <vehicle id="mper.6" speed="14.226917" pos="116.941227" lane="mid_0"/>
        <vehicle id="mper.7" speed="7.932277" pos="29.326792" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.473177" pos="148.283390" lane="west_0"/>
        <vehicle id="zp.11" speed="14.766114" pos="89.614664" lane="west_0"/>
        <vehicle id="zp.12" speed="1.832038" pos="6.932038" lane="west_0"/>
        <vehicle id="zp.4" speed="11.061497" pos="34.798672" lane="east_0"/>
        <vehicle id="zp.5" speed="10.771058" pos="13.663086" lane="east_0"/>
        <vehicle id="zp.6" speed="9.902829" pos="173.925151" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.840221" pos="82.946901" lane="mid_0"/>
        <vehicle id="zp.8" speed="11.996596" pos="270.227946" lane="west_0"/>
        <vehicle id="zp.9" speed="10.281156" pos="167.604646" lane="west_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="ap.1" speed="11.311914" pos="188.487672" lane="east_0"/>
        <vehicle id="ap.10" speed="11.532204" pos="260.111562" lane="west_0"/>
        <vehicle id="ap.11" speed="12.622176" pos="136.596250" lane="west_0"/>
        <vehicle id="ap.2" speed="11.198066" pos="167.715581" lane="east_0"/>
        <vehicle id="ap.3" speed="11.300175" pos="109.536841" lane="east_0"/>
        <vehicle id="ap.4" speed="10.826951" pos="88.466812" lane="east_0"/>
        <vehicle id="ap.5" speed="9.862454" pos="68.240415" lane="east_0"/>
        <vehicle id="ap.6" speed="11.065722" pos="5.407096" lane="east_0"/>
        <vehicle id="ap.7" speed="9.623929" pos="164.337104" lane="mid_0"/>
        <vehicle id="ap.8" speed="7.716166" pos="19.492340" lane="mid_0"/>
        <vehicle id="ap.9" speed="6.285835" pos="2.341553" lane="mid_0"/>
        <vehicle id="mper.5" speed="11.532186" pos="147.283819" lane="east_0"/>
        <vehicle id="mper.6" speed="14.272437" pos="131.213663" lane="mid_0"/>
        <vehicle id="mper.7" speed="9.452353" pos="38.779145" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.500285" pos="158.783675" lane="west_0"/>
        <vehicle id="zp.11" speed="14.290190" pos="103.904854" lane="west_0"/>
        <vehicle id="zp.12" speed="3.286743" pos="10.218781" lane="west_0"/>
        <vehicle id="zp.4" speed="11.125012" pos="45.923683" lane="east_0"/>
        <vehicle id="zp.5" speed="11.624748" pos="25.287834" lane="east_0"/>
        <vehicle id="zp.6" speed="11.134139" pos="185.059289" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.669094" pos="95.615995" lane="mid_0"/>
        <vehicle id="zp.8" speed="10.436507" pos="280.664454" lane="west_0"/>
        <vehicle id="zp.9" speed="11.388539" pos="178.993184" lane="west_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="ap.1" speed="11.282395" pos="199.770067" lane="east_0"/>
        <vehicle id="ap.10" speed="10.250409" pos="270.361970" lane="west_0"/>
        <vehicle id="ap.11" speed="11.354338" pos="147.950588" lane="west_0"/>
        <vehicle id="ap.12" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="ap.2" speed="11.126248" pos="178.841830" lane="east_0"/>
        <vehicle id="ap.3" speed="11.095063" pos="120.631904" lane="east_0"/>
        <vehicle id="ap.4" speed="10.833780" pos="99.300591" lane="east_0"/>
        <vehicle id="ap.5" speed="10.561547" pos="78.801962" lane="east_0"/>
        <vehicle id="ap.6" speed="11.203335" pos="16.610431" lane="east_0"/>
        <vehicle id="ap.7" speed="11.361775" pos="175.698879" lane="mid_0"/>
        <vehicle id="ap.8" speed="9.862316" pos="29.354656" lane="mid_0"/>
        <vehicle id="ap.9" speed="7.430441" pos="9.771994" lane="mid_0"/>
        <vehicle id="mper.5" speed="11.650602" pos="158.934421" lane="east_0"/>
        <vehicle id="mper.6" speed="14.166779" pos="145.380443" lane="mid_0"/>
        <vehicle id="mper.7" speed="11.937467" pos="50.716612" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.564185" pos="169.347860" lane="west_0"/>
        <vehicle id="zp.11" speed="13.570729" pos="117.475582" lane="west_0"/>
        <vehicle id="zp.12" speed="5.630263" pos="15.849044" lane="west_0"/>
        <vehicle id="zp.4" speed="10.996703" pos="56.920386" lane="east_0"/>
        <vehicle id="zp.5" speed="11.292201" pos="36.580036" lane="east_0"/>
        <vehicle id="zp.6" speed="10.399630" pos="195.458919" lane="mid_0"/>
        <vehicle id="zp.7" speed="12.336831" pos="107.952826" lane="mid_0"/>
        <vehicle id="zp.8" speed="8.810966" pos="289.475420" lane="west_0"/>
        <vehicle id="zp.9" speed="10.481387" pos="189.474572" lane="west_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="ap.10" speed="8.937515" pos="279.299485" lane="west_0"/>
        <vehicle id="ap.11" speed="10.585835" pos="158.536423" lane="west_0"/>
        <vehicle id="ap.12" speed="1.354149" pos="6.454149" lane="west_0"/>
        <vehicle id="ap.2" speed="10.908319" pos="189.750149" lane="east_0"/>
        <vehicle id="ap.3" speed="10.443342" pos="131.075246" lane="east_0"/>
        <vehicle id="ap.4" speed="11.563426" pos="110.864018" lane="east_0"/>
        <vehicle id="ap.5" speed="10.599282" pos="89.401244" lane="east_0"/>
        <vehicle id="ap.6" speed="10.482234" pos="27.092665" lane="east_0"/>
        <vehicle id="ap.7" speed="9.733339" pos="185.432218" lane="mid_0"/>
        <vehicle id="ap.8" speed="11.356684" pos="40.711340" lane="mid_0"/>
        <vehicle id="ap.9" speed="10.010330" pos="19.782323" lane="mid_0"/>
        <vehicle id="mper.5" speed="11.374191" pos="170.308612" lane="east_0"/>
        <vehicle id="mper.6" speed="14.091997" pos="159.472440" lane="mid_0"/>
        <vehicle id="mper.7" speed="13.402932" pos="64.119544" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.143398" pos="180.491258" lane="west_0"/>
        <vehicle id="zp.11" speed="14.354338" pos="131.829920" lane="west_0"/>
        <vehicle id="zp.12" speed="8.061761" pos="23.910805" lane="west_0"/>
        <vehicle id="zp.4" speed="11.687041" pos="68.607427" lane="east_0"/>
        <vehicle id="zp.5" speed="11.339126" pos="47.919162" lane="east_0"/>
        <vehicle id="zp.6" speed="11.828733" pos="7.287652" lane="east_0"/>
        <vehicle id="zp.7" speed="11.853466" pos="119.806291" lane="mid_0"/>
        <vehicle id="zp.8" speed="8.547231" pos="298.022651" lane="west_0"/>
        <vehicle id="zp.9" speed="10.310159" pos="199.784730" lane="west_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="ap.10" speed="8.665819" pos="287.965304" lane="west_0"/>
        <vehicle id="ap.11" speed="11.538111" pos="170.074534" lane="west_0"/>
        <vehicle id="ap.12" speed="2.924115" pos="9.378264" lane="west_0"/>
        <vehicle id="ap.3" speed="10.417219" pos="141.492465" lane="east_0"/>
        <vehicle id="ap.4" speed="10.863647" pos="121.727664" lane="east_0"/>
        <vehicle id="ap.5" speed="12.065761" pos="101.467004" lane="east_0"/>
        <vehicle id="ap.6" speed="10.938861" pos="38.031526" lane="east_0"/>
        <vehicle id="ap.7" speed="11.691538" pos="197.123756" lane="mid_0"/>
        <vehicle id="ap.8" speed="11.859090" pos="52.570431" lane="mid_0"/>
        <vehicle id="ap.9" speed="11.144867" pos="30.927190" lane="mid_0"/>
        <vehicle id="mper.5" speed="10.111851" pos="180.420463" lane="east_0"/>
        <vehicle id="mper.6" speed="12.339894" pos="171.812333" lane="mid_0"/>
        <vehicle id="mper.7" speed="13.073316" pos="77.192860" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.154448" pos="190.645707" lane="west_0"/>
        <vehicle id="zp.11" speed="13.128591" pos="144.958511" lane="west_0"/>
        <vehicle id="zp.12" speed="10.172939" pos="34.083744" lane="west_0"/>
        <vehicle id="zp.4" speed="10.639147" pos="79.246575" lane="east_0"/>
        <vehicle id="zp.5" speed="11.959674" pos="59.878836" lane="east_0"/>
        <vehicle id="zp.6" speed="9.812675" pos="17.100327" lane="east_0"/>
        <vehicle id="zp.7" speed="12.439064" pos="132.245356" lane="mid_0"/>
        <vehicle id="zp.8" speed="10.956718" pos="8.979369" lane="mid_0"/>
        <vehicle id="zp.9" speed="10.244514" pos="210.029244" lane="west_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="ap.10" speed="10.637137" pos="298.602441" lane="west_0"/>
        <vehicle id="ap.11" speed="10.419158" pos="180.493692" lane="west_0"/>
        <vehicle id="ap.12" speed="5.437573" pos="14.815837" lane="west_0"/>
        <vehicle id="ap.3" speed="10.650112" pos="152.142577" lane="east_0"/>
        <vehicle id="ap.4" speed="10.344201" pos="132.071865" lane="east_0"/>
        <vehicle id="ap.5" speed="11.156573" pos="112.623577" lane="east_0"/>
        <vehicle id="ap.6" speed="12.634186" pos="50.665712" lane="east_0"/>
        <vehicle id="ap.7" speed="10.561334" pos="7.685090" lane="east_0"/>
        <vehicle id="ap.8" speed="11.786038" pos="64.356468" lane="mid_0"/>
        <vehicle id="ap.9" speed="11.873081" pos="42.800271" lane="mid_0"/>
        <vehicle id="mper.5" speed="11.990090" pos="192.410553" lane="east_0"/>
        <vehicle id="mper.6" speed="13.598954" pos="185.411287" lane="mid_0"/>
        <vehicle id="mper.7" speed="13.415443" pos="90.608304" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.252448" pos="200.898155" lane="west_0"/>
        <vehicle id="zp.11" speed="13.516106" pos="158.474617" lane="west_0"/>
        <vehicle id="zp.12" speed="11.681647" pos="45.765390" lane="west_0"/>
        <vehicle id="zp.13" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="zp.4" speed="11.862955" pos="91.109530" lane="east_0"/>
        <vehicle id="zp.5" speed="9.753215" pos="69.632051" lane="east_0"/>
        <vehicle id="zp.6" speed="10.514262" pos="27.614588" lane="east_0"/>
        <vehicle id="zp.7" speed="11.879908" pos="144.125264" lane="mid_0"/>
        <vehicle id="zp.8" speed="10.955859" pos="19.935228" lane="mid_0"/>
        <vehicle id="zp.9" speed="10.564330" pos="220.593574" lane="west_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="ap.10" speed="11.832814" pos="10.435255" lane="mid_0"/>
        <vehicle id="ap.11" speed="10.350518" pos="190.844209" lane="west_0"/>
        <vehicle id="ap.12" speed="7.733461" pos="22.549298" lane="west_0"/>
        <vehicle id="ap.3" speed="10.595958" pos="162.738535" lane="east_0"/>
        <vehicle id="ap.4" speed="10.119436" pos="142.191300" lane="east_0"/>
        <vehicle id="ap.5" speed="9.731136" pos="122.354713" lane="east_0"/>
        <vehicle id="ap.6" speed="9.883184" pos="60.548896" lane="east_0"/>
        <vehicle id="ap.7" speed="10.698368" pos="18.383458" lane="east_0"/>
        <vehicle id="ap.8" speed="12.124574" pos="76.481042" lane="mid_0"/>
        <vehicle id="ap.9" speed="11.436699" pos="54.236970" lane="mid_0"/>
        <vehicle id="mper.6" speed="11.598681" pos="197.009969" lane="mid_0"/>
        <vehicle id="mper.7" speed="13.330906" pos="103.939209" lane="mid_0"/>
        <vehicle id="zp.10" speed="9.878032" pos="210.776186" lane="west_0"/>
        <vehicle id="zp.11" speed="11.221150" pos="169.695767" lane="west_0"/>
        <vehicle id="zp.12" speed="12.961373" pos="58.726764" lane="west_0"/>
        <vehicle id="zp.13" speed="2.205337" pos="7.305337" lane="west_0"/>
        <vehicle id="zp.4" speed="11.285699" pos="102.395229" lane="east_0"/>
        <vehicle id="zp.5" speed="12.107895" pos="81.739946" lane="east_0"/>
        <vehicle id="zp.6" speed="12.751729" pos="40.366317" lane="east_0"/>
        <vehicle id="zp.7" speed="12.147917" pos="156.273180" lane="mid_0"/>
        <vehicle id="zp.8" speed="12.811233" pos="32.746461" lane="mid_0"/>
        <vehicle id="zp.9" speed="10.706812" pos="231.300386" lane="west_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="ap.10" speed="12.782413" pos="23.217668" lane="mid_0"/>
        <vehicle id="ap.11" speed="10.236435" pos="201.080644" lane="west_0"/>
        <vehicle id="ap.12" speed="9.043829" pos="31.593127" lane="west_0"/>
        <vehicle id="ap.3" speed="10.411274" pos="173.149809" lane="east_0"/>
        <vehicle id="ap.4" speed="10.468974" pos="152.660275" lane="east_0"/>
        <vehicle id="ap.5" speed="9.757493" pos="132.112206" lane="east_0"/>
        <vehicle id="ap.6" speed="11.329972" pos="71.878868" lane="east_0"/>
        <vehicle id="ap.7" speed="12.284530" pos="30.667988" lane="east_0"/>
        <vehicle id="ap.8" speed="12.160902" pos="88.641944" lane="mid_0"/>
        <vehicle id="ap.9" speed="12.032525" pos="66.269495" lane="mid_0"/>
        <vehicle id="mper.6" speed="11.705863" pos="8.715832" lane="east_0"/>
        <vehicle id="mper.7" speed="12.973538" pos="116.912747" lane="mid_0"/>
        <vehicle id="mper.8" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.716924" pos="221.493110" lane="west_0"/>
        <vehicle id="zp.11" speed="10.288382" pos="179.984149" lane="west_0"/>
        <vehicle id="zp.12" speed="12.480769" pos="71.207533" lane="west_0"/>
        <vehicle id="zp.13" speed="3.614869" pos="10.920206" lane="west_0"/>
        <vehicle id="zp.4" speed="9.474009" pos="111.869238" lane="east_0"/>
        <vehicle id="zp.5" speed="10.795339" pos="92.535285" lane="east_0"/>
        <vehicle id="zp.6" speed="10.290122" pos="50.656439" lane="east_0"/>
        <vehicle id="zp.7" speed="12.988248" pos="169.261428" lane="mid_0"/>
        <vehicle id="zp.8" speed="11.825103" pos="44.571564" lane="mid_0"/>
        <vehicle id="zp.9" speed="10.340374" pos="241.640760" lane="west_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="ap.10" speed="11.980529" pos="35.198197" lane="mid_0"/>
        <vehicle id="ap.11" speed="10.997405" pos="212.078049" lane="west_0"/>
        <vehicle id="ap.12" speed="10.996678" pos="42.589805" lane="west_0"/>
        <vehicle id="ap.3" speed="10.167638" pos="183.317447" lane="east_0"/>
        <vehicle id="ap.4" speed="10.435719" pos="163.095994" lane="east_0"/>
        <vehicle id="ap.5" speed="10.222132" pos="142.334338" lane="east_0"/>
        <vehicle id="ap.6" speed="11.371914" pos="83.250782" lane="east_0"/>
        <vehicle id="ap.7" speed="9.854444" pos="40.522432" lane="east_0"/>
        <vehicle id="ap.8" speed="11.729057" pos="100.371002" lane="mid_0"/>
        <vehicle id="ap.9" speed="12.137851" pos="78.407346" lane="mid_0"/>
        <vehicle id="mper.6" speed="12.137054" pos="20.852885" lane="east_0"/>
        <vehicle id="mper.7" speed="13.806887" pos="130.719634" lane="mid_0"/>
        <vehicle id="mper.8" speed="2.214621" pos="7.314621" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.490400" pos="231.983510" lane="west_0"/>
        <vehicle id="zp.11" speed="11.110493" pos="191.094642" lane="west_0"/>
        <vehicle id="zp.12" speed="13.099180" pos="84.306713" lane="west_0"/>
        <vehicle id="zp.13" speed="5.205126" pos="16.125331" lane="west_0"/>
        <vehicle id="zp.4" speed="10.642937" pos="122.512174" lane="east_0"/>
        <vehicle id="zp.5" speed="9.043998" pos="101.579283" lane="east_0"/>
        <vehicle id="zp.6" speed="11.106181" pos="61.762620" lane="east_0"/>
        <vehicle id="zp.7" speed="12.425063" pos="181.686491" lane="mid_0"/>
        <vehicle id="zp.8" speed="12.642269" pos="57.213833" lane="mid_0"/>
        <vehicle id="zp.9" speed="11.289751" pos="252.930511" lane="west_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="ap.10" speed="12.516088" pos="47.714285" lane="mid_0"/>
        <vehicle id="ap.11" speed="10.252624" pos="222.330673" lane="west_0"/>
        <vehicle id="ap.12" speed="11.434254" pos="54.024058" lane="west_0"/>
        <vehicle id="ap.13" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="ap.3" speed="10.533381" pos="193.850828" lane="east_0"/>
        <vehicle id="ap.4" speed="10.263683" pos="173.359678" lane="east_0"/>
        <vehicle id="ap.5" speed="11.365409" pos="153.699747" lane="east_0"/>
        <vehicle id="ap.6" speed="8.416325" pos="91.667107" lane="east_0"/>
        <vehicle id="ap.7" speed="10.718087" pos="51.240519" lane="east_0"/>
        <vehicle id="ap.8" speed="12.439321" pos="112.810323" lane="mid_0"/>
        <vehicle id="ap.9" speed="11.792449" pos="90.199796" lane="mid_0"/>
        <vehicle id="mper.6" speed="10.619232" pos="31.472117" lane="east_0"/>
        <vehicle id="mper.7" speed="13.764450" pos="144.484084" lane="mid_0"/>
        <vehicle id="mper.8" speed="4.027466" pos="11.342087" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.201244" pos="243.184755" lane="west_0"/>
        <vehicle id="zp.11" speed="11.385718" pos="202.480360" lane="west_0"/>
        <vehicle id="zp.12" speed="13.159708" pos="97.466421" lane="west_0"/>
        <vehicle id="zp.13" speed="6.713683" pos="22.839014" lane="west_0"/>
        <vehicle id="zp.4" speed="10.437842" pos="132.950016" lane="east_0"/>
        <vehicle id="zp.5" speed="11.440675" pos="113.019958" lane="east_0"/>
        <vehicle id="zp.6" speed="11.381111" pos="73.143731" lane="east_0"/>
        <vehicle id="zp.7" speed="12.400488" pos="194.086978" lane="mid_0"/>
        <vehicle id="zp.8" speed="12.360752" pos="69.574585" lane="mid_0"/>
        <vehicle id="zp.9" speed="11.406189" pos="264.336700" lane="west_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="ap.10" speed="12.993969" pos="60.708254" lane="mid_0"/>
        <vehicle id="ap.11" speed="11.908751" pos="234.239424" lane="west_0"/>
        <vehicle id="ap.12" speed="10.249659" pos="64.273717" lane="west_0"/>
        <vehicle id="ap.13" speed="1.994146" pos="7.094146" lane="west_0"/>
        <vehicle id="ap.4" speed="11.143254" pos="184.502931" lane="east_0"/>
        <vehicle id="ap.5" speed="10.498459" pos="164.198206" lane="east_0"/>
        <vehicle id="ap.6" speed="10.116861" pos="101.783969" lane="east_0"/>
        <vehicle id="ap.7" speed="11.540595" pos="62.781115" lane="east_0"/>
        <vehicle id="ap.8" speed="12.303720" pos="125.114043" lane="mid_0"/>
        <vehicle id="ap.9" speed="12.195134" pos="102.394929" lane="mid_0"/>
        <vehicle id="mper.6" speed="9.941731" pos="41.413848" lane="east_0"/>
        <vehicle id="mper.7" speed="13.125149" pos="157.609232" lane="mid_0"/>
        <vehicle id="mper.8" speed="6.576800" pos="17.918886" lane="mid_0"/>
        <vehicle id="mper.9" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.10" speed="12.056750" pos="255.241505" lane="west_0"/>
        <vehicle id="zp.11" speed="10.298268" pos="212.778628" lane="west_0"/>
        <vehicle id="zp.12" speed="12.096492" pos="109.562913" lane="west_0"/>
        <vehicle id="zp.13" speed="9.094964" pos="31.933979" lane="west_0"/>
        <vehicle id="zp.4" speed="11.279829" pos="144.229845" lane="east_0"/>
        <vehicle id="zp.5" speed="10.470282" pos="123.490240" lane="east_0"/>
        <vehicle id="zp.6" speed="8.896616" pos="82.040347" lane="east_0"/>
        <vehicle id="zp.7" speed="12.161923" pos="6.248902" lane="east_0"/>
        <vehicle id="zp.8" speed="12.207419" pos="81.782004" lane="mid_0"/>
        <vehicle id="zp.9" speed="11.092224" pos="275.428924" lane="west_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="ap.10" speed="12.188721" pos="72.896975" lane="mid_0"/>
        <vehicle id="ap.11" speed="12.149641" pos="246.389065" lane="west_0"/>
        <vehicle id="ap.12" speed="10.642870" pos="74.916587" lane="west_0"/>
        <vehicle id="ap.13" speed="4.277294" pos="11.371440" lane="west_0"/>
        <vehicle id="ap.4" speed="13.451704" pos="197.954635" lane="east_0"/>
        <vehicle id="ap.5" speed="11.468041" pos="175.666248" lane="east_0"/>
        <vehicle id="ap.6" speed="11.406855" pos="113.190824" lane="east_0"/>
        <vehicle id="ap.7" speed="9.461930" pos="72.243044" lane="east_0"/>
        <vehicle id="ap.8" speed="11.992001" pos="137.106044" lane="mid_0"/>
        <vehicle id="ap.9" speed="13.028167" pos="115.423096" lane="mid_0"/>
        <vehicle id="mper.6" speed="12.083350" pos="53.497197" lane="east_0"/>
        <vehicle id="mper.7" speed="13.933329" pos="171.542562" lane="mid_0"/>
        <vehicle id="mper.8" speed="8.475895" pos="26.394782" lane="mid_0"/>
        <vehicle id="mper.9" speed="1.918594" pos="7.018594" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.099534" pos="266.341039" lane="west_0"/>
        <vehicle id="zp.11" speed="12.468121" pos="225.246749" lane="west_0"/>
        <vehicle id="zp.12" speed="12.829860" pos="122.392773" lane="west_0"/>
        <vehicle id="zp.13" speed="11.294619" pos="43.228597" lane="west_0"/>
        <vehicle id="zp.4" speed="10.228927" pos="154.458772" lane="east_0"/>
        <vehicle id="zp.5" speed="11.909256" pos="135.399497" lane="east_0"/>
        <vehicle id="zp.6" speed="10.183386" pos="92.223733" lane="east_0"/>
        <vehicle id="zp.7" speed="12.077827" pos="18.326729" lane="east_0"/>
        <vehicle id="zp.8" speed="11.359838" pos="93.141842" lane="mid_0"/>
        <vehicle id="zp.9" speed="10.381451" pos="285.810375" lane="west_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="ap.10" speed="11.149836" pos="84.046811" lane="mid_0"/>
        <vehicle id="ap.11" speed="11.006863" pos="257.395928" lane="west_0"/>
        <vehicle id="ap.12" speed="10.657234" pos="85.573821" lane="west_0"/>
        <vehicle id="ap.13" speed="5.676756" pos="17.048196" lane="west_0"/>
        <vehicle id="ap.5" speed="12.914911" pos="188.581159" lane="east_0"/>
        <vehicle id="ap.6" speed="11.904840" pos="125.095664" lane="east_0"/>
        <vehicle id="ap.7" speed="10.548342" pos="82.791386" lane="east_0"/>
        <vehicle id="ap.8" speed="11.876010" pos="148.982054" lane="mid_0"/>
        <vehicle id="ap.9" speed="12.014489" pos="127.437585" lane="mid_0"/>
        <vehicle id="mper.6" speed="9.317434" pos="62.814632" lane="east_0"/>
        <vehicle id="mper.7" speed="13.345759" pos="184.888320" lane="mid_0"/>
        <vehicle id="mper.8" speed="9.914175" pos="36.308956" lane="mid_0"/>
        <vehicle id="mper.9" speed="3.366336" pos="10.384931" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.050354" pos="276.391393" lane="west_0"/>
        <vehicle id="zp.11" speed="12.279871" pos="237.526621" lane="west_0"/>
        <vehicle id="zp.12" speed="12.347729" pos="134.740502" lane="west_0"/>
        <vehicle id="zp.13" speed="13.856874" pos="57.085472" lane="west_0"/>
        <vehicle id="zp.4" speed="11.209941" pos="165.668713" lane="east_0"/>
        <vehicle id="zp.5" speed="9.568053" pos="144.967549" lane="east_0"/>
        <vehicle id="zp.6" speed="11.238370" pos="103.462103" lane="east_0"/>
        <vehicle id="zp.7" speed="12.342964" pos="30.669693" lane="east_0"/>
        <vehicle id="zp.8" speed="12.774712" pos="105.916554" lane="mid_0"/>
        <vehicle id="zp.9" speed="8.453220" pos="294.263595" lane="west_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="ap.10" speed="12.046088" pos="96.092900" lane="mid_0"/>
        <vehicle id="ap.11" speed="10.513397" pos="267.909325" lane="west_0"/>
        <vehicle id="ap.12" speed="10.448388" pos="96.022209" lane="west_0"/>
        <vehicle id="ap.13" speed="7.491812" pos="24.540008" lane="west_0"/>
        <vehicle id="ap.6" speed="9.675098" pos="134.770762" lane="east_0"/>
        <vehicle id="ap.7" speed="11.556552" pos="94.347938" lane="east_0"/>
        <vehicle id="ap.8" speed="12.052476" pos="161.034530" lane="mid_0"/>
        <vehicle id="ap.9" speed="12.320396" pos="139.757982" lane="mid_0"/>
        <vehicle id="mper.6" speed="10.873626" pos="73.688258" lane="east_0"/>
        <vehicle id="mper.7" speed="12.855384" pos="197.743705" lane="mid_0"/>
        <vehicle id="mper.8" speed="11.432293" pos="47.741249" lane="mid_0"/>
        <vehicle id="mper.9" speed="5.279205" pos="15.664136" lane="mid_0"/>
        <vehicle id="zp.10" speed="8.177346" pos="284.568739" lane="west_0"/>
        <vehicle id="zp.11" speed="10.691557" pos="248.218178" lane="west_0"/>
        <vehicle id="zp.12" speed="11.986703" pos="146.727205" lane="west_0"/>
        <vehicle id="zp.13" speed="12.788610" pos="69.874082" lane="west_0"/>
        <vehicle id="zp.4" speed="11.515905" pos="177.184618" lane="east_0"/>
        <vehicle id="zp.5" speed="11.395318" pos="156.362868" lane="east_0"/>
        <vehicle id="zp.6" speed="12.302650" pos="115.764754" lane="east_0"/>
        <vehicle id="zp.7" speed="12.281434" pos="42.951126" lane="east_0"/>
        <vehicle id="zp.8" speed="11.617625" pos="117.534179" lane="mid_0"/>
        <vehicle id="zp.9" speed="6.010363" pos="0.273958" lane="mid_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="ap.10" speed="11.383948" pos="107.476847" lane="mid_0"/>
        <vehicle id="ap.11" speed="8.019513" pos="275.928838" lane="west_0"/>
        <vehicle id="ap.12" speed="10.937644" pos="106.959853" lane="west_0"/>
        <vehicle id="ap.13" speed="8.961960" pos="33.501967" lane="west_0"/>
        <vehicle id="ap.6" speed="11.764071" pos="146.534833" lane="east_0"/>
        <vehicle id="ap.7" speed="11.680711" pos="106.028650" lane="east_0"/>
        <vehicle id="ap.8" speed="11.651421" pos="172.685951" lane="mid_0"/>
        <vehicle id="ap.9" speed="12.368892" pos="152.126874" lane="mid_0"/>
        <vehicle id="mper.6" speed="10.912667" pos="84.600924" lane="east_0"/>
        <vehicle id="mper.7" speed="13.256465" pos="11.000169" lane="east_0"/>
        <vehicle id="mper.8" speed="11.620913" pos="59.362162" lane="mid_0"/>
        <vehicle id="mper.9" speed="7.872144" pos="23.536280" lane="mid_0"/>
        <vehicle id="zp.10" speed="6.342644" pos="290.911384" lane="west_0"/>
        <vehicle id="zp.11" speed="10.397483" pos="258.615661" lane="west_0"/>
        <vehicle id="zp.12" speed="12.752802" pos="159.480007" lane="west_0"/>
        <vehicle id="zp.13" speed="13.009487" pos="82.883569" lane="west_0"/>
        <vehicle id="zp.4" speed="10.912449" pos="188.097067" lane="east_0"/>
        <vehicle id="zp.5" speed="10.844959" pos="167.207827" lane="east_0"/>
        <vehicle id="zp.6" speed="9.652303" pos="125.417057" lane="east_0"/>
        <vehicle id="zp.7" speed="12.227786" pos="55.178912" lane="east_0"/>
        <vehicle id="zp.8" speed="12.028945" pos="129.563124" lane="mid_0"/>
        <vehicle id="zp.9" speed="5.798410" pos="6.072367" lane="mid_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="ap.10" speed="12.033329" pos="119.510177" lane="mid_0"/>
        <vehicle id="ap.11" speed="6.319655" pos="282.248493" lane="west_0"/>
        <vehicle id="ap.12" speed="10.356414" pos="117.316267" lane="west_0"/>
        <vehicle id="ap.13" speed="11.543973" pos="45.045940" lane="west_0"/>
        <vehicle id="ap.6" speed="11.165536" pos="157.700368" lane="east_0"/>
        <vehicle id="ap.7" speed="9.558704" pos="115.587353" lane="east_0"/>
        <vehicle id="ap.8" speed="12.517159" pos="185.203110" lane="mid_0"/>
        <vehicle id="ap.9" speed="11.614135" pos="163.741009" lane="mid_0"/>
        <vehicle id="mper.6" speed="11.679408" pos="96.280332" lane="east_0"/>
        <vehicle id="mper.7" speed="13.388627" pos="24.388796" lane="east_0"/>
        <vehicle id="mper.8" speed="12.399842" pos="71.762003" lane="mid_0"/>
        <vehicle id="mper.9" speed="9.405196" pos="32.941475" lane="mid_0"/>
        <vehicle id="zp.10" speed="6.648771" pos="297.560155" lane="west_0"/>
        <vehicle id="zp.11" speed="7.916189" pos="266.531850" lane="west_0"/>
        <vehicle id="zp.12" speed="12.932257" pos="172.412265" lane="west_0"/>
        <vehicle id="zp.13" speed="12.082146" pos="94.965715" lane="west_0"/>
        <vehicle id="zp.4" speed="11.612650" pos="199.709718" lane="east_0"/>
        <vehicle id="zp.5" speed="10.704458" pos="177.912285" lane="east_0"/>
        <vehicle id="zp.6" speed="11.598875" pos="137.015932" lane="east_0"/>
        <vehicle id="zp.7" speed="12.178665" pos="67.357577" lane="east_0"/>
        <vehicle id="zp.8" speed="12.335830" pos="141.898954" lane="mid_0"/>
        <vehicle id="zp.9" speed="8.054986" pos="14.127353" lane="mid_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="ap.10" speed="12.020612" pos="131.530789" lane="mid_0"/>
        <vehicle id="ap.11" speed="6.454789" pos="288.703281" lane="west_0"/>
        <vehicle id="ap.12" speed="11.016845" pos="128.333113" lane="west_0"/>
        <vehicle id="ap.13" speed="10.614296" pos="55.660236" lane="west_0"/>
        <vehicle id="ap.6" speed="11.074037" pos="168.774405" lane="east_0"/>
        <vehicle id="ap.7" speed="11.509752" pos="127.097105" lane="east_0"/>
        <vehicle id="ap.8" speed="12.277565" pos="197.480675" lane="mid_0"/>
        <vehicle id="ap.9" speed="12.941256" pos="176.682264" lane="mid_0"/>
        <vehicle id="mper.6" speed="9.942805" pos="106.223137" lane="east_0"/>
        <vehicle id="mper.7" speed="13.997289" pos="38.386086" lane="east_0"/>
        <vehicle id="mper.8" speed="12.512180" pos="84.274183" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.215161" pos="44.156636" lane="mid_0"/>
        <vehicle id="zp.10" speed="7.693706" pos="5.253861" lane="mid_0"/>
        <vehicle id="zp.11" speed="6.840161" pos="273.372011" lane="west_0"/>
        <vehicle id="zp.12" speed="12.624521" pos="185.036786" lane="west_0"/>
        <vehicle id="zp.13" speed="10.799556" pos="105.765271" lane="west_0"/>
        <vehicle id="zp.14" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="zp.5" speed="12.253428" pos="190.165714" lane="east_0"/>
        <vehicle id="zp.6" speed="10.898981" pos="147.914913" lane="east_0"/>
        <vehicle id="zp.7" speed="12.304661" pos="79.662237" lane="east_0"/>
        <vehicle id="zp.8" speed="12.446001" pos="154.344955" lane="mid_0"/>
        <vehicle id="zp.9" speed="9.148274" pos="23.275628" lane="mid_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="ap.10" speed="12.772852" pos="144.303640" lane="mid_0"/>
        <vehicle id="ap.11" speed="8.334667" pos="297.037948" lane="west_0"/>
        <vehicle id="ap.12" speed="10.236676" pos="138.569789" lane="west_0"/>
        <vehicle id="ap.13" speed="11.486893" pos="67.147129" lane="west_0"/>
        <vehicle id="ap.6" speed="11.959941" pos="180.734346" lane="east_0"/>
        <vehicle id="ap.7" speed="11.474680" pos="138.571785" lane="east_0"/>
        <vehicle id="ap.8" speed="12.555046" pos="10.035721" lane="east_0"/>
        <vehicle id="ap.9" speed="11.648983" pos="188.331248" lane="mid_0"/>
        <vehicle id="mper.6" speed="10.837909" pos="117.061046" lane="east_0"/>
        <vehicle id="mper.7" speed="13.417972" pos="51.804058" lane="east_0"/>
        <vehicle id="mper.8" speed="11.813493" pos="96.087676" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.047081" pos="55.203717" lane="mid_0"/>
        <vehicle id="zp.10" speed="8.733961" pos="13.987821" lane="mid_0"/>
        <vehicle id="zp.11" speed="6.027440" pos="279.399451" lane="west_0"/>
        <vehicle id="zp.12" speed="12.479643" pos="197.516428" lane="west_0"/>
        <vehicle id="zp.13" speed="12.174939" pos="117.940210" lane="west_0"/>
        <vehicle id="zp.14" speed="1.959626" pos="7.059626" lane="west_0"/>
        <vehicle id="zp.6" speed="11.778837" pos="159.693750" lane="east_0"/>
        <vehicle id="zp.7" speed="11.759241" pos="91.421478" lane="east_0"/>
        <vehicle id="zp.8" speed="12.346874" pos="166.691829" lane="mid_0"/>
        <vehicle id="zp.9" speed="10.507844" pos="33.783471" lane="mid_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="ap.10" speed="12.641056" pos="156.944696" lane="mid_0"/>
        <vehicle id="ap.11" speed="8.023137" pos="5.061086" lane="mid_0"/>
        <vehicle id="ap.12" speed="10.393329" pos="148.963118" lane="west_0"/>
        <vehicle id="ap.13" speed="11.671988" pos="78.819117" lane="west_0"/>
        <vehicle id="ap.6" speed="13.319834" pos="194.054180" lane="east_0"/>
        <vehicle id="ap.7" speed="11.203556" pos="149.775341" lane="east_0"/>
        <vehicle id="ap.8" speed="12.565635" pos="22.601357" lane="east_0"/>
        <vehicle id="ap.9" speed="12.524680" pos="0.855928" lane="east_0"/>
        <vehicle id="mper.6" speed="11.171157" pos="128.232203" lane="east_0"/>
        <vehicle id="mper.7" speed="13.056866" pos="64.860923" lane="east_0"/>
        <vehicle id="mper.8" speed="11.604058" pos="107.691734" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.580143" pos="66.783860" lane="mid_0"/>
        <vehicle id="zp.10" speed="9.875700" pos="23.863522" lane="mid_0"/>
        <vehicle id="zp.11" speed="8.114344" pos="287.513795" lane="west_0"/>
        <vehicle id="zp.12" speed="12.739861" pos="210.256290" lane="west_0"/>
        <vehicle id="zp.13" speed="10.069952" pos="128.010162" lane="west_0"/>
        <vehicle id="zp.14" speed="3.277810" pos="10.337436" lane="west_0"/>
        <vehicle id="zp.6" speed="12.123064" pos="171.816815" lane="east_0"/>
        <vehicle id="zp.7" speed="12.567060" pos="103.988538" lane="east_0"/>
        <vehicle id="zp.8" speed="11.598359" pos="178.290188" lane="mid_0"/>
        <vehicle id="zp.9" speed="11.280775" pos="45.064246" lane="mid_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="ap.10" speed="11.320775" pos="168.265471" lane="mid_0"/>
        <vehicle id="ap.11" speed="9.508665" pos="14.569750" lane="mid_0"/>
        <vehicle id="ap.12" speed="11.306458" pos="160.269576" lane="west_0"/>
        <vehicle id="ap.13" speed="11.547198" pos="90.366315" lane="west_0"/>
        <vehicle id="ap.7" speed="12.498892" pos="162.274233" lane="east_0"/>
        <vehicle id="ap.8" speed="11.841749" pos="34.443106" lane="east_0"/>
        <vehicle id="ap.9" speed="11.872527" pos="12.728455" lane="east_0"/>
        <vehicle id="mper.6" speed="11.593111" pos="139.825314" lane="east_0"/>
        <vehicle id="mper.7" speed="12.772249" pos="77.633172" lane="east_0"/>
        <vehicle id="mper.8" speed="11.750208" pos="119.441942" lane="mid_0"/>
        <vehicle id="mper.9" speed="10.650376" pos="77.434236" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.906811" pos="34.770333" lane="mid_0"/>
        <vehicle id="zp.11" speed="7.846920" pos="295.360715" lane="west_0"/>
        <vehicle id="zp.12" speed="12.902301" pos="223.158591" lane="west_0"/>
        <vehicle id="zp.13" speed="10.648775" pos="138.658938" lane="west_0"/>
        <vehicle id="zp.14" speed="5.769521" pos="16.106958" lane="west_0"/>
        <vehicle id="zp.6" speed="12.512194" pos="184.329009" lane="east_0"/>
        <vehicle id="zp.7" speed="12.309732" pos="116.298270" lane="east_0"/>
        <vehicle id="zp.8" speed="12.746995" pos="191.037184" lane="mid_0"/>
        <vehicle id="zp.9" speed="11.213738" pos="56.277984" lane="mid_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="ap.10" speed="13.248683" pos="181.514154" lane="mid_0"/>
        <vehicle id="ap.11" speed="11.082828" pos="25.652578" lane="mid_0"/>
        <vehicle id="ap.12" speed="11.405085" pos="171.674661" lane="west_0"/>
        <vehicle id="ap.13" speed="10.986032" pos="101.352347" lane="west_0"/>
        <vehicle id="ap.7" speed="12.083809" pos="174.358042" lane="east_0"/>
        <vehicle id="ap.8" speed="12.085102" pos="46.528207" lane="east_0"/>
        <vehicle id="ap.9" speed="12.384198" pos="25.112653" lane="east_0"/>
        <vehicle id="mper.6" speed="13.217284" pos="153.042598" lane="east_0"/>
        <vehicle id="mper.7" speed="13.631494" pos="91.264666" lane="east_0"/>
        <vehicle id="mper.8" speed="12.159613" pos="131.601556" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.238084" pos="88.672320" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.488530" pos="46.258863" lane="mid_0"/>
        <vehicle id="zp.11" speed="9.094832" pos="4.455547" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.062931" pos="235.221522" lane="west_0"/>
        <vehicle id="zp.13" speed="11.856868" pos="150.515806" lane="west_0"/>
        <vehicle id="zp.14" speed="7.857322" pos="23.964280" lane="west_0"/>
        <vehicle id="zp.6" speed="13.301735" pos="197.630744" lane="east_0"/>
        <vehicle id="zp.7" speed="12.665482" pos="128.963753" lane="east_0"/>
        <vehicle id="zp.8" speed="12.115452" pos="3.152635" lane="east_0"/>
        <vehicle id="zp.9" speed="10.626391" pos="66.904375" lane="mid_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="ap.10" speed="12.132675" pos="193.646829" lane="mid_0"/>
        <vehicle id="ap.11" speed="11.304256" pos="36.956835" lane="mid_0"/>
        <vehicle id="ap.12" speed="11.444728" pos="183.119389" lane="west_0"/>
        <vehicle id="ap.13" speed="11.086385" pos="112.438733" lane="west_0"/>
        <vehicle id="ap.14" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="ap.7" speed="13.619776" pos="187.977818" lane="east_0"/>
        <vehicle id="ap.8" speed="12.101236" pos="58.629444" lane="east_0"/>
        <vehicle id="ap.9" speed="11.971078" pos="37.083731" lane="east_0"/>
        <vehicle id="mper.10" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="mper.6" speed="12.248689" pos="165.291287" lane="east_0"/>
        <vehicle id="mper.7" speed="13.808559" pos="105.073225" lane="east_0"/>
        <vehicle id="mper.8" speed="12.685045" pos="144.286601" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.302102" pos="99.974423" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.526162" pos="56.785025" lane="mid_0"/>
        <vehicle id="zp.11" speed="10.812607" pos="15.268155" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.063629" pos="247.285151" lane="west_0"/>
        <vehicle id="zp.13" speed="12.097118" pos="162.612924" lane="west_0"/>
        <vehicle id="zp.14" speed="9.268198" pos="33.232477" lane="west_0"/>
        <vehicle id="zp.7" speed="12.417402" pos="141.381155" lane="east_0"/>
        <vehicle id="zp.8" speed="12.562706" pos="15.715341" lane="east_0"/>
        <vehicle id="zp.9" speed="11.223284" pos="78.127659" lane="mid_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="ap.10" speed="12.532816" pos="6.179645" lane="east_0"/>
        <vehicle id="ap.11" speed="10.574503" pos="47.531338" lane="mid_0"/>
        <vehicle id="ap.12" speed="10.971866" pos="194.091255" lane="west_0"/>
        <vehicle id="ap.13" speed="11.030266" pos="123.468998" lane="west_0"/>
        <vehicle id="ap.14" speed="1.300142" pos="6.400142" lane="west_0"/>
        <vehicle id="ap.8" speed="11.844649" pos="70.474093" lane="east_0"/>
        <vehicle id="ap.9" speed="12.657521" pos="49.741252" lane="east_0"/>
        <vehicle id="mper.10" speed="2.506762" pos="7.606762" lane="mid_0"/>
        <vehicle id="mper.6" speed="12.913737" pos="178.205024" lane="east_0"/>
        <vehicle id="mper.7" speed="12.819878" pos="117.893104" lane="east_0"/>
        <vehicle id="mper.8" speed="11.595353" pos="155.881954" lane="mid_0"/>
        <vehicle id="mper.9" speed="10.676491" pos="110.650914" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.404977" pos="68.190002" lane="mid_0"/>
        <vehicle id="zp.11" speed="11.397685" pos="26.665840" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.501073" pos="259.786224" lane="west_0"/>
        <vehicle id="zp.13" speed="10.994479" pos="173.607403" lane="west_0"/>
        <vehicle id="zp.14" speed="11.761953" pos="44.994430" lane="west_0"/>
        <vehicle id="zp.7" speed="12.143427" pos="153.524582" lane="east_0"/>
        <vehicle id="zp.8" speed="12.476852" pos="28.192194" lane="east_0"/>
        <vehicle id="zp.9" speed="10.933425" pos="89.061084" lane="mid_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="ap.10" speed="12.824671" pos="19.004317" lane="east_0"/>
        <vehicle id="ap.11" speed="11.897909" pos="59.429247" lane="mid_0"/>
        <vehicle id="ap.12" speed="11.218320" pos="205.309575" lane="west_0"/>
        <vehicle id="ap.13" speed="10.529197" pos="133.998196" lane="west_0"/>
        <vehicle id="ap.14" speed="3.470436" pos="9.870578" lane="west_0"/>
        <vehicle id="ap.8" speed="11.298659" pos="81.772752" lane="east_0"/>
        <vehicle id="ap.9" speed="11.840806" pos="61.582058" lane="east_0"/>
        <vehicle id="bp.6" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.10" speed="4.529759" pos="12.136521" lane="mid_0"/>
        <vehicle id="mper.6" speed="14.711549" pos="192.916573" lane="east_0"/>
        <vehicle id="mper.7" speed="13.156413" pos="131.049517" lane="east_0"/>
        <vehicle id="mper.8" speed="12.374763" pos="168.256717" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.797118" pos="122.448032" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.606790" pos="79.796792" lane="mid_0"/>
        <vehicle id="zp.11" speed="10.419478" pos="37.085318" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.387079" pos="272.173303" lane="west_0"/>
        <vehicle id="zp.13" speed="11.156218" pos="184.763621" lane="west_0"/>
        <vehicle id="zp.14" speed="11.700244" pos="56.694674" lane="west_0"/>
        <vehicle id="zp.7" speed="12.248757" pos="165.773339" lane="east_0"/>
        <vehicle id="zp.8" speed="12.909216" pos="41.101409" lane="east_0"/>
        <vehicle id="zp.9" speed="10.926161" pos="99.987245" lane="mid_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="ap.10" speed="12.565388" pos="31.569704" lane="east_0"/>
        <vehicle id="ap.11" speed="11.471157" pos="70.900403" lane="mid_0"/>
        <vehicle id="ap.12" speed="10.415496" pos="215.725071" lane="west_0"/>
        <vehicle id="ap.13" speed="11.338125" pos="145.336321" lane="west_0"/>
        <vehicle id="ap.14" speed="6.055086" pos="15.925665" lane="west_0"/>
        <vehicle id="ap.8" speed="12.166413" pos="93.939165" lane="east_0"/>
        <vehicle id="ap.9" speed="10.799338" pos="72.381396" lane="east_0"/>
        <vehicle id="bp.6" speed="2.422392" pos="7.522392" lane="east_0"/>
        <vehicle id="mper.10" speed="6.682060" pos="18.818581" lane="mid_0"/>
        <vehicle id="mper.7" speed="12.888315" pos="143.937832" lane="east_0"/>
        <vehicle id="mper.8" speed="11.810518" pos="180.067235" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.681388" pos="134.129420" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.432550" pos="91.229342" lane="mid_0"/>
        <vehicle id="zp.11" speed="11.848273" pos="48.933592" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.679001" pos="284.852304" lane="west_0"/>
        <vehicle id="zp.13" speed="10.898162" pos="195.661783" lane="west_0"/>
        <vehicle id="zp.14" speed="11.861120" pos="68.555794" lane="west_0"/>
        <vehicle id="zp.7" speed="12.664388" pos="178.437727" lane="east_0"/>
        <vehicle id="zp.8" speed="11.117149" pos="52.218559" lane="east_0"/>
        <vehicle id="zp.9" speed="10.853812" pos="110.841056" lane="mid_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="ap.10" speed="11.408588" pos="42.978292" lane="east_0"/>
        <vehicle id="ap.11" speed="11.660384" pos="82.560787" lane="mid_0"/>
        <vehicle id="ap.12" speed="10.302870" pos="226.027941" lane="west_0"/>
        <vehicle id="ap.13" speed="11.714013" pos="157.050334" lane="west_0"/>
        <vehicle id="ap.14" speed="8.394355" pos="24.320019" lane="west_0"/>
        <vehicle id="ap.8" speed="12.118391" pos="106.057556" lane="east_0"/>
        <vehicle id="ap.9" speed="12.077866" pos="84.459262" lane="east_0"/>
        <vehicle id="bp.6" speed="3.970223" pos="11.492615" lane="east_0"/>
        <vehicle id="mper.10" speed="8.227887" pos="27.046468" lane="mid_0"/>
        <vehicle id="mper.7" speed="13.107316" pos="157.045148" lane="east_0"/>
        <vehicle id="mper.8" speed="10.968761" pos="191.035996" lane="mid_0"/>
        <vehicle id="mper.9" speed="10.904603" pos="145.034023" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.007477" pos="102.236820" lane="mid_0"/>
        <vehicle id="zp.11" speed="11.267329" pos="60.200920" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.279491" pos="297.131795" lane="west_0"/>
        <vehicle id="zp.13" speed="10.204533" pos="205.866316" lane="west_0"/>
        <vehicle id="zp.14" speed="12.135647" pos="80.691441" lane="west_0"/>
        <vehicle id="zp.7" speed="12.135037" pos="190.572764" lane="east_0"/>
        <vehicle id="zp.8" speed="11.038502" pos="63.257060" lane="east_0"/>
        <vehicle id="zp.9" speed="10.275918" pos="121.116974" lane="mid_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="ap.10" speed="10.431045" pos="53.409337" lane="east_0"/>
        <vehicle id="ap.11" speed="11.057732" pos="93.618519" lane="mid_0"/>
        <vehicle id="ap.12" speed="11.108894" pos="237.136836" lane="west_0"/>
        <vehicle id="ap.13" speed="11.513769" pos="168.564102" lane="west_0"/>
        <vehicle id="ap.14" speed="10.317553" pos="34.637573" lane="west_0"/>
        <vehicle id="ap.15" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="ap.8" speed="12.252660" pos="118.310215" lane="east_0"/>
        <vehicle id="ap.9" speed="11.650831" pos="96.110093" lane="east_0"/>
        <vehicle id="bp.6" speed="6.464150" pos="17.956765" lane="east_0"/>
        <vehicle id="mper.10" speed="10.040574" pos="37.087042" lane="mid_0"/>
        <vehicle id="mper.7" speed="12.975753" pos="170.020900" lane="east_0"/>
        <vehicle id="mper.8" speed="7.515850" pos="198.551846" lane="mid_0"/>
        <vehicle id="mper.9" speed="10.799965" pos="155.833988" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.632137" pos="112.868957" lane="mid_0"/>
        <vehicle id="zp.11" speed="11.923858" pos="72.124778" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.342848" pos="9.474642" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.663551" pos="216.529867" lane="west_0"/>
        <vehicle id="zp.14" speed="12.126313" pos="92.817754" lane="west_0"/>
        <vehicle id="zp.8" speed="11.824010" pos="75.081070" lane="east_0"/>
        <vehicle id="zp.9" speed="10.944780" pos="132.061754" lane="mid_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="ap.10" speed="11.568467" pos="64.977804" lane="east_0"/>
        <vehicle id="ap.11" speed="10.246579" pos="103.865098" lane="mid_0"/>
        <vehicle id="ap.12" speed="11.212378" pos="248.349214" lane="west_0"/>
        <vehicle id="ap.13" speed="11.308828" pos="179.872930" lane="west_0"/>
        <vehicle id="ap.14" speed="11.657145" pos="46.294718" lane="west_0"/>
        <vehicle id="ap.15" speed="1.565178" pos="6.665178" lane="west_0"/>
        <vehicle id="ap.8" speed="12.578989" pos="130.889204" lane="east_0"/>
        <vehicle id="ap.9" speed="12.416176" pos="108.526269" lane="east_0"/>
        <vehicle id="bp.6" speed="8.811594" pos="26.768360" lane="east_0"/>
        <vehicle id="mper.10" speed="11.622022" pos="48.709065" lane="mid_0"/>
        <vehicle id="mper.11" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="mper.7" speed="13.364155" pos="183.385055" lane="east_0"/>
        <vehicle id="mper.8" speed="8.069932" pos="6.621778" lane="east_0"/>
        <vehicle id="mper.9" speed="11.679673" pos="167.513660" lane="mid_0"/>
        <vehicle id="zp.10" speed="11.096971" pos="123.965928" lane="mid_0"/>
        <vehicle id="zp.11" speed="12.022289" pos="84.147067" lane="mid_0"/>
        <vehicle id="zp.12" speed="13.008240" pos="22.482882" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.640238" pos="227.170105" lane="west_0"/>
        <vehicle id="zp.14" speed="12.705413" pos="105.523167" lane="west_0"/>
        <vehicle id="zp.8" speed="11.460299" pos="86.541369" lane="east_0"/>
        <vehicle id="zp.9" speed="10.230674" pos="142.292428" lane="mid_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="ap.10" speed="11.293190" pos="76.270994" lane="east_0"/>
        <vehicle id="ap.11" speed="10.739501" pos="114.604599" lane="mid_0"/>
        <vehicle id="ap.12" speed="10.510762" pos="258.859976" lane="west_0"/>
        <vehicle id="ap.13" speed="11.546253" pos="191.419183" lane="west_0"/>
        <vehicle id="ap.14" speed="14.121898" pos="60.416616" lane="west_0"/>
        <vehicle id="ap.15" speed="3.641724" pos="10.306902" lane="west_0"/>
        <vehicle id="ap.8" speed="12.493506" pos="143.382710" lane="east_0"/>
        <vehicle id="ap.9" speed="12.427414" pos="120.953683" lane="east_0"/>
        <vehicle id="bp.6" speed="11.345595" pos="38.113955" lane="east_0"/>
        <vehicle id="mper.10" speed="13.590609" pos="62.299673" lane="mid_0"/>
        <vehicle id="mper.11" speed="2.147623" pos="7.247623" lane="mid_0"/>
        <vehicle id="mper.7" speed="13.183947" pos="196.569002" lane="east_0"/>
        <vehicle id="mper.8" speed="8.995385" pos="15.617163" lane="east_0"/>
        <vehicle id="mper.9" speed="11.283761" pos="178.797422" lane="mid_0"/>
        <vehicle id="zp.10" speed="9.676645" pos="133.642572" lane="mid_0"/>
        <vehicle id="zp.11" speed="10.597047" pos="94.744114" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.695850" pos="35.178732" lane="mid_0"/>
        <vehicle id="zp.13" speed="11.662781" pos="238.832886" lane="west_0"/>
        <vehicle id="zp.14" speed="12.372761" pos="117.895928" lane="west_0"/>
        <vehicle id="zp.8" speed="12.575506" pos="99.116875" lane="east_0"/>
        <vehicle id="zp.9" speed="10.287848" pos="152.580277" lane="mid_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="ap.10" speed="12.746107" pos="89.017101" lane="east_0"/>
        <vehicle id="ap.11" speed="9.758418" pos="124.363017" lane="mid_0"/>
        <vehicle id="ap.12" speed="10.330381" pos="269.190358" lane="west_0"/>
        <vehicle id="ap.13" speed="10.904362" pos="202.323545" lane="west_0"/>
        <vehicle id="ap.14" speed="14.182627" pos="74.599243" lane="west_0"/>
        <vehicle id="ap.15" speed="6.108006" pos="16.414908" lane="west_0"/>
        <vehicle id="ap.8" speed="12.146335" pos="155.529045" lane="east_0"/>
        <vehicle id="ap.9" speed="13.269111" pos="134.222794" lane="east_0"/>
        <vehicle id="bp.6" speed="13.823419" pos="51.937373" lane="east_0"/>
        <vehicle id="mper.10" speed="12.692507" pos="74.992180" lane="mid_0"/>
        <vehicle id="mper.11" speed="4.185683" pos="11.433306" lane="mid_0"/>
        <vehicle id="mper.8" speed="11.025369" pos="26.642532" lane="east_0"/>
        <vehicle id="mper.9" speed="11.094715" pos="189.892137" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.303627" pos="143.946200" lane="mid_0"/>
        <vehicle id="zp.11" speed="10.709442" pos="105.453556" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.024076" pos="47.202808" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.533783" pos="249.366669" lane="west_0"/>
        <vehicle id="zp.14" speed="11.832569" pos="129.728497" lane="west_0"/>
        <vehicle id="zp.15" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="zp.8" speed="12.575287" pos="111.692162" lane="east_0"/>
        <vehicle id="zp.9" speed="11.276359" pos="163.856635" lane="mid_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="ap.10" speed="13.014947" pos="102.032048" lane="east_0"/>
        <vehicle id="ap.11" speed="9.668832" pos="134.031849" lane="mid_0"/>
        <vehicle id="ap.12" speed="10.414706" pos="279.605063" lane="west_0"/>
        <vehicle id="ap.13" speed="11.634306" pos="213.957852" lane="west_0"/>
        <vehicle id="ap.14" speed="13.116913" pos="87.716155" lane="west_0"/>
        <vehicle id="ap.15" speed="7.409492" pos="23.824399" lane="west_0"/>
        <vehicle id="ap.8" speed="11.833965" pos="167.363010" lane="east_0"/>
        <vehicle id="ap.9" speed="11.825673" pos="146.048467" lane="east_0"/>
        <vehicle id="bp.6" speed="14.062563" pos="65.999936" lane="east_0"/>
        <vehicle id="mper.10" speed="13.741275" pos="88.733455" lane="mid_0"/>
        <vehicle id="mper.11" speed="6.365876" pos="17.799181" lane="mid_0"/>
        <vehicle id="mper.12" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="mper.8" speed="12.525853" pos="39.168385" lane="east_0"/>
        <vehicle id="mper.9" speed="11.800887" pos="1.693024" lane="east_0"/>
        <vehicle id="zp.10" speed="11.133238" pos="155.079438" lane="mid_0"/>
        <vehicle id="zp.11" speed="9.275156" pos="114.728712" lane="mid_0"/>
        <vehicle id="zp.12" speed="13.118809" pos="60.321617" lane="mid_0"/>
        <vehicle id="zp.13" speed="9.765422" pos="259.132091" lane="west_0"/>
        <vehicle id="zp.14" speed="12.468555" pos="142.197052" lane="west_0"/>
        <vehicle id="zp.15" speed="2.300125" pos="7.400125" lane="west_0"/>
        <vehicle id="zp.8" speed="13.044600" pos="124.736762" lane="east_0"/>
        <vehicle id="zp.9" speed="10.547274" pos="174.403909" lane="mid_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="ap.10" speed="12.607615" pos="114.639663" lane="east_0"/>
        <vehicle id="ap.11" speed="11.481519" pos="145.513368" lane="mid_0"/>
        <vehicle id="ap.12" speed="9.475103" pos="289.080166" lane="west_0"/>
        <vehicle id="ap.13" speed="10.506925" pos="224.464776" lane="west_0"/>
        <vehicle id="ap.14" speed="13.723455" pos="101.439610" lane="west_0"/>
        <vehicle id="ap.15" speed="9.654036" pos="33.478436" lane="west_0"/>
        <vehicle id="ap.8" speed="11.880291" pos="179.243301" lane="east_0"/>
        <vehicle id="ap.9" speed="11.217431" pos="157.265898" lane="east_0"/>
        <vehicle id="bp.6" speed="13.899757" pos="79.899693" lane="east_0"/>
        <vehicle id="mper.10" speed="11.661108" pos="100.394563" lane="mid_0"/>
        <vehicle id="mper.11" speed="8.538955" pos="26.338136" lane="mid_0"/>
        <vehicle id="mper.12" speed="1.458382" pos="6.558382" lane="mid_0"/>
        <vehicle id="mper.8" speed="11.608881" pos="50.777266" lane="east_0"/>
        <vehicle id="mper.9" speed="11.900194" pos="13.593217" lane="east_0"/>
        <vehicle id="zp.10" speed="10.375932" pos="165.455370" lane="mid_0"/>
        <vehicle id="zp.11" speed="9.834389" pos="124.563101" lane="mid_0"/>
        <vehicle id="zp.12" speed="13.217244" pos="73.538860" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.471215" pos="269.603306" lane="west_0"/>
        <vehicle id="zp.14" speed="12.790798" pos="154.987850" lane="west_0"/>
        <vehicle id="zp.15" speed="4.848938" pos="12.249063" lane="west_0"/>
        <vehicle id="zp.8" speed="12.114847" pos="136.851609" lane="east_0"/>
        <vehicle id="zp.9" speed="10.717360" pos="185.121269" lane="mid_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="ap.10" speed="11.910833" pos="126.550496" lane="east_0"/>
        <vehicle id="ap.11" speed="9.901147" pos="155.414515" lane="mid_0"/>
        <vehicle id="ap.12" speed="6.408236" pos="295.488402" lane="west_0"/>
        <vehicle id="ap.13" speed="10.764054" pos="235.228831" lane="west_0"/>
        <vehicle id="ap.14" speed="14.039244" pos="115.478854" lane="west_0"/>
        <vehicle id="ap.15" speed="11.197935" pos="44.676370" lane="west_0"/>
        <vehicle id="ap.8" speed="12.260402" pos="191.503703" lane="east_0"/>
        <vehicle id="ap.9" speed="12.697109" pos="169.963007" lane="east_0"/>
        <vehicle id="bp.6" speed="14.273595" pos="94.173287" lane="east_0"/>
        <vehicle id="mper.10" speed="10.833458" pos="111.228021" lane="mid_0"/>
        <vehicle id="mper.11" speed="10.585161" pos="36.923297" lane="mid_0"/>
        <vehicle id="mper.12" speed="3.349528" pos="9.907910" lane="mid_0"/>
        <vehicle id="mper.8" speed="12.259159" pos="63.036425" lane="east_0"/>
        <vehicle id="mper.9" speed="11.241637" pos="24.834854" lane="east_0"/>
        <vehicle id="zp.10" speed="10.415294" pos="175.870664" lane="mid_0"/>
        <vehicle id="zp.11" speed="12.061360" pos="136.624461" lane="mid_0"/>
        <vehicle id="zp.12" speed="13.071113" pos="86.609973" lane="mid_0"/>
        <vehicle id="zp.13" speed="9.518677" pos="279.121982" lane="west_0"/>
        <vehicle id="zp.14" speed="12.529902" pos="167.517751" lane="west_0"/>
        <vehicle id="zp.15" speed="6.800948" pos="19.050011" lane="west_0"/>
        <vehicle id="zp.16" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="zp.8" speed="11.732232" pos="148.583841" lane="east_0"/>
        <vehicle id="zp.9" speed="11.337434" pos="196.458703" lane="mid_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="ap.10" speed="11.589373" pos="138.139869" lane="east_0"/>
        <vehicle id="ap.11" speed="10.714075" pos="166.128591" lane="mid_0"/>
        <vehicle id="ap.12" speed="5.193309" pos="0.681711" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.579365" pos="245.808196" lane="west_0"/>
        <vehicle id="ap.14" speed="13.604344" pos="129.083198" lane="west_0"/>
        <vehicle id="ap.15" speed="11.368045" pos="56.044416" lane="west_0"/>
        <vehicle id="ap.9" speed="12.428854" pos="182.391861" lane="east_0"/>
        <vehicle id="bp.6" speed="13.666848" pos="107.840136" lane="east_0"/>
        <vehicle id="mper.10" speed="12.441168" pos="123.669189" lane="mid_0"/>
        <vehicle id="mper.11" speed="12.148336" pos="49.071633" lane="mid_0"/>
        <vehicle id="mper.12" speed="5.623387" pos="15.531297" lane="mid_0"/>
        <vehicle id="mper.8" speed="12.374401" pos="75.410826" lane="east_0"/>
        <vehicle id="mper.9" speed="11.659277" pos="36.494131" lane="east_0"/>
        <vehicle id="zp.10" speed="11.497406" pos="187.368070" lane="mid_0"/>
        <vehicle id="zp.11" speed="9.654667" pos="146.279128" lane="mid_0"/>
        <vehicle id="zp.12" speed="11.697512" pos="98.307485" lane="mid_0"/>
        <vehicle id="zp.13" speed="7.594301" pos="286.716283" lane="west_0"/>
        <vehicle id="zp.14" speed="12.827711" pos="180.345462" lane="west_0"/>
        <vehicle id="zp.15" speed="9.071961" pos="28.121972" lane="west_0"/>
        <vehicle id="zp.16" speed="1.788736" pos="6.888736" lane="west_0"/>
        <vehicle id="zp.8" speed="12.411878" pos="160.995720" lane="east_0"/>
        <vehicle id="zp.9" speed="10.520240" pos="6.978943" lane="east_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="ap.10" speed="12.798424" pos="150.938293" lane="east_0"/>
        <vehicle id="ap.11" speed="11.846153" pos="177.974744" lane="mid_0"/>
        <vehicle id="ap.12" speed="5.669919" pos="6.351630" lane="mid_0"/>
        <vehicle id="ap.13" speed="11.359547" pos="257.167743" lane="west_0"/>
        <vehicle id="ap.14" speed="13.235757" pos="142.318955" lane="west_0"/>
        <vehicle id="ap.15" speed="11.523049" pos="67.567464" lane="west_0"/>
        <vehicle id="ap.9" speed="12.610171" pos="195.002031" lane="east_0"/>
        <vehicle id="bp.6" speed="14.556888" pos="122.397024" lane="east_0"/>
        <vehicle id="mper.10" speed="11.164211" pos="134.833400" lane="mid_0"/>
        <vehicle id="mper.11" speed="13.256704" pos="62.328337" lane="mid_0"/>
        <vehicle id="mper.12" speed="7.308470" pos="22.839767" lane="mid_0"/>
        <vehicle id="mper.8" speed="11.632777" pos="87.043603" lane="east_0"/>
        <vehicle id="mper.9" speed="11.872658" pos="48.366789" lane="east_0"/>
        <vehicle id="zp.10" speed="10.649744" pos="198.017815" lane="mid_0"/>
        <vehicle id="zp.11" speed="11.202421" pos="157.481548" lane="mid_0"/>
        <vehicle id="zp.12" speed="11.958486" pos="110.265971" lane="mid_0"/>
        <vehicle id="zp.13" speed="5.519343" pos="292.235626" lane="west_0"/>
        <vehicle id="zp.14" speed="12.602771" pos="192.948234" lane="west_0"/>
        <vehicle id="zp.15" speed="11.510880" pos="39.632852" lane="west_0"/>
        <vehicle id="zp.16" speed="3.554855" pos="10.443591" lane="west_0"/>
        <vehicle id="zp.8" speed="12.107859" pos="173.103578" lane="east_0"/>
        <vehicle id="zp.9" speed="11.184332" pos="18.163275" lane="east_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="ap.10" speed="12.257175" pos="163.195468" lane="east_0"/>
        <vehicle id="ap.11" speed="11.082912" pos="189.057656" lane="mid_0"/>
        <vehicle id="ap.12" speed="7.432912" pos="13.784542" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.724042" pos="267.891786" lane="west_0"/>
        <vehicle id="ap.14" speed="12.988402" pos="155.307357" lane="west_0"/>
        <vehicle id="ap.15" speed="11.372030" pos="78.939494" lane="west_0"/>
        <vehicle id="ap.16" speed="0.000000" pos="5.100000" lane="west_0"/>
        <vehicle id="bp.6" speed="13.758474" pos="136.155498" lane="east_0"/>
        <vehicle id="mper.10" speed="11.291092" pos="146.124492" lane="mid_0"/>
        <vehicle id="mper.11" speed="14.154537" pos="76.482874" lane="mid_0"/>
        <vehicle id="mper.12" speed="9.840836" pos="32.680603" lane="mid_0"/>
        <vehicle id="mper.8" speed="11.898748" pos="98.942351" lane="east_0"/>
        <vehicle id="mper.9" speed="11.759985" pos="60.126774" lane="east_0"/>
        <vehicle id="zp.10" speed="10.731940" pos="8.749755" lane="east_0"/>
        <vehicle id="zp.11" speed="11.381547" pos="168.863096" lane="mid_0"/>
        <vehicle id="zp.12" speed="13.046477" pos="123.312449" lane="mid_0"/>
        <vehicle id="zp.13" speed="5.724809" pos="297.960435" lane="west_0"/>
        <vehicle id="zp.14" speed="12.412222" pos="205.360456" lane="west_0"/>
        <vehicle id="zp.15" speed="13.700659" pos="53.333511" lane="west_0"/>
        <vehicle id="zp.16" speed="6.091006" pos="16.534597" lane="west_0"/>
        <vehicle id="zp.8" speed="12.556565" pos="185.660143" lane="east_0"/>
        <vehicle id="zp.9" speed="10.493107" pos="28.656382" lane="east_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="ap.10" speed="12.090327" pos="175.285795" lane="east_0"/>
        <vehicle id="ap.11" speed="10.581503" pos="199.639159" lane="mid_0"/>
        <vehicle id="ap.12" speed="9.276241" pos="23.060783" lane="mid_0"/>
        <vehicle id="ap.13" speed="11.179113" pos="279.070899" lane="west_0"/>
        <vehicle id="ap.14" speed="13.261719" pos="168.569076" lane="west_0"/>
        <vehicle id="ap.15" speed="11.756502" pos="90.695996" lane="west_0"/>
        <vehicle id="ap.16" speed="2.214104" pos="7.314104" lane="west_0"/>
        <vehicle id="bp.6" speed="13.127932" pos="149.283430" lane="east_0"/>
        <vehicle id="mper.10" speed="11.619174" pos="157.743665" lane="mid_0"/>
        <vehicle id="mper.11" speed="13.215806" pos="89.698680" lane="mid_0"/>
        <vehicle id="mper.12" speed="11.184694" pos="43.865297" lane="mid_0"/>
        <vehicle id="mper.8" speed="12.056217" pos="110.998568" lane="east_0"/>
        <vehicle id="mper.9" speed="11.010870" pos="71.137644" lane="east_0"/>
        <vehicle id="zp.10" speed="11.077226" pos="19.826981" lane="east_0"/>
        <vehicle id="zp.11" speed="11.527882" pos="180.390978" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.489621" pos="135.802070" lane="mid_0"/>
        <vehicle id="zp.13" speed="6.631209" pos="4.591644" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.798189" pos="217.158645" lane="west_0"/>
        <vehicle id="zp.15" speed="12.653159" pos="65.986670" lane="west_0"/>
        <vehicle id="zp.16" speed="8.272711" pos="24.807308" lane="west_0"/>
        <vehicle id="zp.8" speed="12.918756" pos="198.578899" lane="east_0"/>
        <vehicle id="zp.9" speed="11.017183" pos="39.673565" lane="east_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="ap.10" speed="13.263937" pos="188.549732" lane="east_0"/>
        <vehicle id="ap.11" speed="10.429888" pos="10.069047" lane="east_0"/>
        <vehicle id="ap.12" speed="11.035304" pos="34.096087" lane="mid_0"/>
        <vehicle id="ap.13" speed="11.041159" pos="290.112058" lane="west_0"/>
        <vehicle id="ap.14" speed="13.425553" pos="181.994629" lane="west_0"/>
        <vehicle id="ap.15" speed="11.462885" pos="102.158881" lane="west_0"/>
        <vehicle id="ap.16" speed="3.979934" pos="11.294038" lane="west_0"/>
        <vehicle id="bp.6" speed="13.693423" pos="162.976853" lane="east_0"/>
        <vehicle id="mper.10" speed="12.125628" pos="169.869293" lane="mid_0"/>
        <vehicle id="mper.11" speed="14.392723" pos="104.091402" lane="mid_0"/>
        <vehicle id="mper.12" speed="12.558910" pos="56.424208" lane="mid_0"/>
        <vehicle id="mper.8" speed="12.163830" pos="123.162398" lane="east_0"/>
        <vehicle id="mper.9" speed="11.369181" pos="82.506825" lane="east_0"/>
        <vehicle id="zp.10" speed="11.357990" pos="31.184970" lane="east_0"/>
        <vehicle id="zp.11" speed="10.848656" pos="191.239633" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.104745" pos="147.906815" lane="mid_0"/>
        <vehicle id="zp.13" speed="8.378716" pos="12.970360" lane="mid_0"/>
        <vehicle id="zp.14" speed="12.055364" pos="229.214009" lane="west_0"/>
        <vehicle id="zp.15" speed="12.866947" pos="78.853617" lane="west_0"/>
        <vehicle id="zp.16" speed="9.961441" pos="34.768749" lane="west_0"/>
        <vehicle id="zp.9" speed="10.469771" pos="50.143335" lane="east_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="ap.11" speed="11.553492" pos="21.622539" lane="east_0"/>
        <vehicle id="ap.12" speed="10.511313" pos="44.607401" lane="mid_0"/>
        <vehicle id="ap.13" speed="9.651215" pos="299.763273" lane="west_0"/>
        <vehicle id="ap.14" speed="13.496634" pos="195.491264" lane="west_0"/>
        <vehicle id="ap.15" speed="12.116270" pos="114.275151" lane="west_0"/>
        <vehicle id="ap.16" speed="5.579136" pos="16.873174" lane="west_0"/>
        <vehicle id="bp.6" speed="14.491982" pos="177.468835" lane="east_0"/>
        <vehicle id="mper.10" speed="11.292069" pos="181.161363" lane="mid_0"/>
        <vehicle id="mper.11" speed="13.238806" pos="117.330209" lane="mid_0"/>
        <vehicle id="mper.12" speed="14.254012" pos="70.678219" lane="mid_0"/>
        <vehicle id="mper.8" speed="12.487773" pos="135.650171" lane="east_0"/>
        <vehicle id="mper.9" speed="10.688401" pos="93.195226" lane="east_0"/>
        <vehicle id="zp.10" speed="9.712194" pos="40.897165" lane="east_0"/>
        <vehicle id="zp.11" speed="10.510680" pos="1.750314" lane="east_0"/>
        <vehicle id="zp.12" speed="12.641757" pos="160.548571" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.667020" pos="23.637380" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.698301" pos="240.912309" lane="west_0"/>
        <vehicle id="zp.15" speed="12.049611" pos="90.903229" lane="west_0"/>
        <vehicle id="zp.16" speed="11.892387" pos="46.661136" lane="west_0"/>
        <vehicle id="zp.9" speed="11.331891" pos="61.475226" lane="east_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="ap.11" speed="9.209560" pos="30.832099" lane="east_0"/>
        <vehicle id="ap.12" speed="10.640419" pos="55.247820" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.822668" pos="10.585941" lane="mid_0"/>
        <vehicle id="ap.14" speed="14.075132" pos="209.566396" lane="west_0"/>
        <vehicle id="ap.15" speed="11.840092" pos="126.115243" lane="west_0"/>
        <vehicle id="ap.16" speed="8.142593" pos="25.015767" lane="west_0"/>
        <vehicle id="bp.6" speed="13.763074" pos="191.231909" lane="east_0"/>
        <vehicle id="mper.10" speed="11.156392" pos="192.317755" lane="mid_0"/>
        <vehicle id="mper.11" speed="14.302006" pos="131.632215" lane="mid_0"/>
        <vehicle id="mper.12" speed="15.230933" pos="85.909152" lane="mid_0"/>
        <vehicle id="mper.8" speed="11.832357" pos="147.482528" lane="east_0"/>
        <vehicle id="mper.9" speed="11.408205" pos="104.603431" lane="east_0"/>
        <vehicle id="zp.10" speed="11.688332" pos="52.585497" lane="east_0"/>
        <vehicle id="zp.11" speed="11.622702" pos="13.373015" lane="east_0"/>
        <vehicle id="zp.12" speed="11.544700" pos="172.093271" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.349342" pos="33.986723" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.997388" pos="252.909698" lane="west_0"/>
        <vehicle id="zp.15" speed="12.600603" pos="103.503832" lane="west_0"/>
        <vehicle id="zp.16" speed="13.675724" pos="60.336860" lane="west_0"/>
        <vehicle id="zp.9" speed="11.361374" pos="72.836601" lane="east_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="ap.11" speed="10.880586" pos="41.712685" lane="east_0"/>
        <vehicle id="ap.12" speed="10.561772" pos="65.809592" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.773890" pos="21.359831" lane="mid_0"/>
        <vehicle id="ap.14" speed="13.999668" pos="223.566064" lane="west_0"/>
        <vehicle id="ap.15" speed="11.593280" pos="137.708524" lane="west_0"/>
        <vehicle id="ap.16" speed="9.846392" pos="34.862159" lane="west_0"/>
        <vehicle id="mper.10" speed="10.992892" pos="3.310647" lane="east_0"/>
        <vehicle id="mper.11" speed="13.434991" pos="145.067206" lane="mid_0"/>
        <vehicle id="mper.12" speed="14.805573" pos="100.714726" lane="mid_0"/>
        <vehicle id="mper.13" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="mper.8" speed="12.402091" pos="159.884619" lane="east_0"/>
        <vehicle id="mper.9" speed="11.628120" pos="116.231552" lane="east_0"/>
        <vehicle id="zp.10" speed="11.702249" pos="64.287746" lane="east_0"/>
        <vehicle id="zp.11" speed="9.221343" pos="22.594358" lane="east_0"/>
        <vehicle id="zp.12" speed="11.554254" pos="183.647524" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.549927" pos="44.536649" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.765618" pos="264.675315" lane="west_0"/>
        <vehicle id="zp.15" speed="12.784420" pos="116.288252" lane="west_0"/>
        <vehicle id="zp.16" speed="14.170731" pos="74.507591" lane="west_0"/>
        <vehicle id="zp.9" speed="10.723031" pos="83.559632" lane="east_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="ap.11" speed="11.584861" pos="53.297546" lane="east_0"/>
        <vehicle id="ap.12" speed="10.857214" pos="76.666805" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.980048" pos="32.339880" lane="mid_0"/>
        <vehicle id="ap.14" speed="13.757669" pos="237.323733" lane="west_0"/>
        <vehicle id="ap.15" speed="11.455052" pos="149.163576" lane="west_0"/>
        <vehicle id="ap.16" speed="11.754765" pos="46.616924" lane="west_0"/>
        <vehicle id="mper.10" speed="9.115866" pos="12.426513" lane="east_0"/>
        <vehicle id="mper.11" speed="14.276868" pos="159.344074" lane="mid_0"/>
        <vehicle id="mper.12" speed="15.570329" pos="116.285055" lane="mid_0"/>
        <vehicle id="mper.13" speed="1.627738" pos="6.727738" lane="mid_0"/>
        <vehicle id="mper.8" speed="11.869150" pos="171.753770" lane="east_0"/>
        <vehicle id="mper.9" speed="10.724846" pos="126.956397" lane="east_0"/>
        <vehicle id="zp.10" speed="10.242565" pos="74.530310" lane="east_0"/>
        <vehicle id="zp.11" speed="10.454461" pos="33.048819" lane="east_0"/>
        <vehicle id="zp.12" speed="10.731643" pos="194.379168" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.453965" pos="54.990614" lane="mid_0"/>
        <vehicle id="zp.14" speed="12.016189" pos="276.691504" lane="west_0"/>
        <vehicle id="zp.15" speed="11.633391" pos="127.921643" lane="west_0"/>
        <vehicle id="zp.16" speed="14.138544" pos="88.646136" lane="west_0"/>
        <vehicle id="zp.9" speed="11.073112" pos="94.632744" lane="east_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="ap.11" speed="10.456580" pos="63.754126" lane="east_0"/>
        <vehicle id="ap.12" speed="11.102324" pos="87.769129" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.549478" pos="42.889357" lane="mid_0"/>
        <vehicle id="ap.14" speed="13.217574" pos="250.541307" lane="west_0"/>
        <vehicle id="ap.15" speed="12.089712" pos="161.253288" lane="west_0"/>
        <vehicle id="ap.16" speed="13.896681" pos="60.513605" lane="west_0"/>
        <vehicle id="mper.10" speed="11.281378" pos="23.707891" lane="east_0"/>
        <vehicle id="mper.11" speed="14.142704" pos="173.486778" lane="mid_0"/>
        <vehicle id="mper.12" speed="15.721380" pos="132.006434" lane="mid_0"/>
        <vehicle id="mper.13" speed="3.073836" pos="9.801574" lane="mid_0"/>
        <vehicle id="mper.8" speed="11.873162" pos="183.626932" lane="east_0"/>
        <vehicle id="mper.9" speed="11.219184" pos="138.175581" lane="east_0"/>
        <vehicle id="zp.10" speed="10.787316" pos="85.317626" lane="east_0"/>
        <vehicle id="zp.11" speed="11.427003" pos="44.475822" lane="east_0"/>
        <vehicle id="zp.12" speed="9.346529" pos="3.725697" lane="east_0"/>
        <vehicle id="zp.13" speed="11.623188" pos="66.613802" lane="mid_0"/>
        <vehicle id="zp.14" speed="10.735487" pos="287.426991" lane="west_0"/>
        <vehicle id="zp.15" speed="11.144848" pos="139.066491" lane="west_0"/>
        <vehicle id="zp.16" speed="14.087021" pos="102.733157" lane="west_0"/>
        <vehicle id="zp.9" speed="10.870651" pos="105.503395" lane="east_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="ap.11" speed="10.893844" pos="74.647970" lane="east_0"/>
        <vehicle id="ap.12" speed="10.904577" pos="98.673706" lane="mid_0"/>
        <vehicle id="ap.13" speed="11.080470" pos="53.969827" lane="mid_0"/>
        <vehicle id="ap.14" speed="13.270658" pos="263.811965" lane="west_0"/>
        <vehicle id="ap.15" speed="11.482958" pos="172.736246" lane="west_0"/>
        <vehicle id="ap.16" speed="14.338361" pos="74.851966" lane="west_0"/>
        <vehicle id="mper.10" speed="12.021601" pos="35.729492" lane="east_0"/>
        <vehicle id="mper.11" speed="13.534973" pos="187.021752" lane="mid_0"/>
        <vehicle id="mper.12" speed="15.737901" pos="147.744335" lane="mid_0"/>
        <vehicle id="mper.13" speed="5.551688" pos="15.353262" lane="mid_0"/>
        <vehicle id="mper.8" speed="12.405357" pos="196.032289" lane="east_0"/>
        <vehicle id="mper.9" speed="11.203996" pos="149.379577" lane="east_0"/>
        <vehicle id="zp.10" speed="11.269117" pos="96.586743" lane="east_0"/>
        <vehicle id="zp.11" speed="10.740607" pos="55.216429" lane="east_0"/>
        <vehicle id="zp.12" speed="11.236874" pos="14.962570" lane="east_0"/>
        <vehicle id="zp.13" speed="11.578354" pos="78.192156" lane="mid_0"/>
        <vehicle id="zp.14" speed="9.376568" pos="296.803560" lane="west_0"/>
        <vehicle id="zp.15" speed="11.985439" pos="151.051930" lane="west_0"/>
        <vehicle id="zp.16" speed="14.096502" pos="116.829658" lane="west_0"/>
        <vehicle id="zp.9" speed="10.974262" pos="116.477657" lane="east_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="ap.11" speed="12.272388" pos="86.920358" lane="east_0"/>
        <vehicle id="ap.12" speed="10.590417" pos="109.264123" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.613852" pos="64.583679" lane="mid_0"/>
        <vehicle id="ap.14" speed="14.083311" pos="277.895276" lane="west_0"/>
        <vehicle id="ap.15" speed="12.491682" pos="185.227927" lane="west_0"/>
        <vehicle id="ap.16" speed="14.529326" pos="89.381292" lane="west_0"/>
        <vehicle id="mper.10" speed="10.043618" pos="45.773111" lane="east_0"/>
        <vehicle id="mper.11" speed="12.831568" pos="199.853320" lane="mid_0"/>
        <vehicle id="mper.12" speed="14.906446" pos="162.650782" lane="mid_0"/>
        <vehicle id="mper.13" speed="7.508377" pos="22.861639" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.820505" pos="161.200082" lane="east_0"/>
        <vehicle id="zp.10" speed="11.323742" pos="107.910484" lane="east_0"/>
        <vehicle id="zp.11" speed="10.834572" pos="66.051001" lane="east_0"/>
        <vehicle id="zp.12" speed="11.163011" pos="26.125581" lane="east_0"/>
        <vehicle id="zp.13" speed="11.268940" pos="89.461096" lane="mid_0"/>
        <vehicle id="zp.14" speed="7.827299" pos="4.630859" lane="mid_0"/>
        <vehicle id="zp.15" speed="11.691010" pos="162.742940" lane="west_0"/>
        <vehicle id="zp.16" speed="14.853580" pos="131.683239" lane="west_0"/>
        <vehicle id="zp.9" speed="11.377223" pos="127.854879" lane="east_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="ap.11" speed="12.023227" pos="98.943585" lane="east_0"/>
        <vehicle id="ap.12" speed="10.646280" pos="119.910403" lane="mid_0"/>
        <vehicle id="ap.13" speed="11.421674" pos="76.005353" lane="mid_0"/>
        <vehicle id="ap.14" speed="10.762162" pos="288.657438" lane="west_0"/>
        <vehicle id="ap.15" speed="12.445290" pos="197.673217" lane="west_0"/>
        <vehicle id="ap.16" speed="13.895334" pos="103.276626" lane="west_0"/>
        <vehicle id="mper.10" speed="10.489638" pos="56.262748" lane="east_0"/>
        <vehicle id="mper.11" speed="13.406305" pos="13.259625" lane="east_0"/>
        <vehicle id="mper.12" speed="15.406976" pos="178.057758" lane="mid_0"/>
        <vehicle id="mper.13" speed="9.170460" pos="32.032099" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.025089" pos="172.225171" lane="east_0"/>
        <vehicle id="zp.10" speed="11.116187" pos="119.026672" lane="east_0"/>
        <vehicle id="zp.11" speed="12.510527" pos="78.561528" lane="east_0"/>
        <vehicle id="zp.12" speed="10.105488" pos="36.231069" lane="east_0"/>
        <vehicle id="zp.13" speed="10.014926" pos="99.476022" lane="mid_0"/>
        <vehicle id="zp.14" speed="7.897551" pos="12.528410" lane="mid_0"/>
        <vehicle id="zp.15" speed="12.795399" pos="175.538339" lane="west_0"/>
        <vehicle id="zp.16" speed="14.381062" pos="146.064301" lane="west_0"/>
        <vehicle id="zp.9" speed="11.209097" pos="139.063976" lane="east_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="ap.11" speed="11.379658" pos="110.323243" lane="east_0"/>
        <vehicle id="ap.12" speed="10.898529" pos="130.808932" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.797397" pos="86.802750" lane="mid_0"/>
        <vehicle id="ap.14" speed="9.967199" pos="298.624637" lane="west_0"/>
        <vehicle id="ap.15" speed="12.039252" pos="209.712469" lane="west_0"/>
        <vehicle id="ap.16" speed="13.842099" pos="117.118725" lane="west_0"/>
        <vehicle id="mper.10" speed="12.525631" pos="68.788379" lane="east_0"/>
        <vehicle id="mper.11" speed="11.375751" pos="24.635376" lane="east_0"/>
        <vehicle id="mper.12" speed="15.534762" pos="193.592520" lane="mid_0"/>
        <vehicle id="mper.13" speed="11.594838" pos="43.626937" lane="mid_0"/>
        <vehicle id="mper.9" speed="10.890857" pos="183.116028" lane="east_0"/>
        <vehicle id="zp.10" speed="11.201304" pos="130.227975" lane="east_0"/>
        <vehicle id="zp.11" speed="11.705094" pos="90.266622" lane="east_0"/>
        <vehicle id="zp.12" speed="10.325279" pos="46.556348" lane="east_0"/>
        <vehicle id="zp.13" speed="10.603152" pos="110.079173" lane="mid_0"/>
        <vehicle id="zp.14" speed="9.404193" pos="21.932603" lane="mid_0"/>
        <vehicle id="zp.15" speed="12.609935" pos="188.148273" lane="west_0"/>
        <vehicle id="zp.16" speed="15.141139" pos="161.205440" lane="west_0"/>
        <vehicle id="zp.9" speed="10.821513" pos="149.885489" lane="east_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="ap.11" speed="10.776491" pos="121.099734" lane="east_0"/>
        <vehicle id="ap.12" speed="10.239245" pos="141.048177" lane="mid_0"/>
        <vehicle id="ap.13" speed="11.540664" pos="98.343414" lane="mid_0"/>
        <vehicle id="ap.14" speed="10.897945" pos="9.522581" lane="mid_0"/>
        <vehicle id="ap.15" speed="12.188058" pos="221.900527" lane="west_0"/>
        <vehicle id="ap.16" speed="14.088763" pos="131.207487" lane="west_0"/>
        <vehicle id="mper.10" speed="12.403582" pos="81.191961" lane="east_0"/>
        <vehicle id="mper.11" speed="11.203181" pos="35.838556" lane="east_0"/>
        <vehicle id="mper.12" speed="14.561158" pos="8.153679" lane="east_0"/>
        <vehicle id="mper.13" speed="13.662605" pos="57.289543" lane="mid_0"/>
        <vehicle id="mper.9" speed="11.877367" pos="194.993395" lane="east_0"/>
        <vehicle id="zp.10" speed="10.032623" pos="140.260599" lane="east_0"/>
        <vehicle id="zp.11" speed="10.618961" pos="100.885583" lane="east_0"/>
        <vehicle id="zp.12" speed="12.586117" pos="59.142466" lane="east_0"/>
        <vehicle id="zp.13" speed="11.202137" pos="121.281310" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.777008" pos="33.709611" lane="mid_0"/>
        <vehicle id="zp.15" speed="12.074461" pos="200.222734" lane="west_0"/>
        <vehicle id="zp.16" speed="14.168661" pos="175.374101" lane="west_0"/>
        <vehicle id="zp.9" speed="10.636421" pos="160.521909" lane="east_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="ap.11" speed="9.920960" pos="131.020694" lane="east_0"/>
        <vehicle id="ap.12" speed="10.276789" pos="151.324967" lane="mid_0"/>
        <vehicle id="ap.13" speed="11.708964" pos="110.052378" lane="mid_0"/>
        <vehicle id="ap.14" speed="13.271797" pos="22.794378" lane="mid_0"/>
        <vehicle id="ap.15" speed="12.061149" pos="233.961676" lane="west_0"/>
        <vehicle id="ap.16" speed="13.965737" pos="145.173224" lane="west_0"/>
        <vehicle id="bp.7" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.10" speed="10.030078" pos="91.222039" lane="east_0"/>
        <vehicle id="mper.11" speed="12.762484" pos="48.601040" lane="east_0"/>
        <vehicle id="mper.12" speed="13.133407" pos="21.287085" lane="east_0"/>
        <vehicle id="mper.13" speed="15.651456" pos="72.940998" lane="mid_0"/>
        <vehicle id="mper.14" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.130917" pos="150.391516" lane="east_0"/>
        <vehicle id="zp.11" speed="10.770693" pos="111.656276" lane="east_0"/>
        <vehicle id="zp.12" speed="12.417363" pos="71.559828" lane="east_0"/>
        <vehicle id="zp.13" speed="9.938441" pos="131.219751" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.781288" pos="45.490898" lane="mid_0"/>
        <vehicle id="zp.15" speed="12.117379" pos="212.340113" lane="west_0"/>
        <vehicle id="zp.16" speed="13.534501" pos="188.908602" lane="west_0"/>
        <vehicle id="zp.9" speed="10.623408" pos="171.145318" lane="east_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="ap.11" speed="10.618812" pos="141.639507" lane="east_0"/>
        <vehicle id="ap.12" speed="10.679616" pos="162.004583" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.116412" pos="120.168790" lane="mid_0"/>
        <vehicle id="ap.14" speed="12.247582" pos="35.041960" lane="mid_0"/>
        <vehicle id="ap.15" speed="12.431160" pos="246.392836" lane="west_0"/>
        <vehicle id="ap.16" speed="13.565243" pos="158.738467" lane="west_0"/>
        <vehicle id="bp.7" speed="1.838492" pos="6.938492" lane="east_0"/>
        <vehicle id="mper.10" speed="10.656396" pos="101.878435" lane="east_0"/>
        <vehicle id="mper.11" speed="13.396373" pos="61.997413" lane="east_0"/>
        <vehicle id="mper.12" speed="13.582122" pos="34.869208" lane="east_0"/>
        <vehicle id="mper.13" speed="14.675463" pos="87.616462" lane="mid_0"/>
        <vehicle id="mper.14" speed="2.576733" pos="7.676733" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.699266" pos="161.090782" lane="east_0"/>
        <vehicle id="zp.11" speed="9.341387" pos="120.997663" lane="east_0"/>
        <vehicle id="zp.12" speed="9.512929" pos="81.072757" lane="east_0"/>
        <vehicle id="zp.13" speed="10.849844" pos="142.069596" lane="mid_0"/>
        <vehicle id="zp.14" speed="12.492073" pos="57.982971" lane="mid_0"/>
        <vehicle id="zp.15" speed="11.691551" pos="224.031664" lane="west_0"/>
        <vehicle id="zp.16" speed="13.086190" pos="201.994792" lane="west_0"/>
        <vehicle id="zp.9" speed="11.225211" pos="182.370529" lane="east_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="ap.11" speed="10.075035" pos="151.714542" lane="east_0"/>
        <vehicle id="ap.12" speed="10.909638" pos="172.914221" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.746133" pos="130.914923" lane="mid_0"/>
        <vehicle id="ap.14" speed="13.254617" pos="48.296577" lane="mid_0"/>
        <vehicle id="ap.15" speed="12.325250" pos="258.718086" lane="west_0"/>
        <vehicle id="ap.16" speed="13.858677" pos="172.597144" lane="west_0"/>
        <vehicle id="bp.7" speed="4.271441" pos="11.209933" lane="east_0"/>
        <vehicle id="mper.10" speed="9.220015" pos="111.098450" lane="east_0"/>
        <vehicle id="mper.11" speed="9.454690" pos="71.452103" lane="east_0"/>
        <vehicle id="mper.12" speed="14.143713" pos="49.012921" lane="east_0"/>
        <vehicle id="mper.13" speed="14.591567" pos="102.208029" lane="mid_0"/>
        <vehicle id="mper.14" speed="4.378638" pos="12.055371" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.854091" pos="171.944872" lane="east_0"/>
        <vehicle id="zp.11" speed="10.711373" pos="131.709036" lane="east_0"/>
        <vehicle id="zp.12" speed="11.034536" pos="92.107292" lane="east_0"/>
        <vehicle id="zp.13" speed="11.161043" pos="153.230639" lane="mid_0"/>
        <vehicle id="zp.14" speed="12.059755" pos="70.042725" lane="mid_0"/>
        <vehicle id="zp.15" speed="13.031286" pos="237.062950" lane="west_0"/>
        <vehicle id="zp.16" speed="12.170077" pos="214.164869" lane="west_0"/>
        <vehicle id="zp.9" speed="10.609701" pos="192.980230" lane="east_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="ap.11" speed="10.769869" pos="162.484410" lane="east_0"/>
        <vehicle id="ap.12" speed="11.266581" pos="184.180801" lane="mid_0"/>
        <vehicle id="ap.13" speed="10.872926" pos="141.787849" lane="mid_0"/>
        <vehicle id="ap.14" speed="11.994455" pos="60.291032" lane="mid_0"/>
        <vehicle id="ap.15" speed="12.168815" pos="270.886901" lane="west_0"/>
        <vehicle id="ap.16" speed="14.049671" pos="186.646815" lane="west_0"/>
        <vehicle id="bp.7" speed="5.621894" pos="16.831827" lane="east_0"/>
        <vehicle id="mper.10" speed="10.286873" pos="121.385323" lane="east_0"/>
        <vehicle id="mper.11" speed="11.239153" pos="82.691257" lane="east_0"/>
        <vehicle id="mper.12" speed="10.215966" pos="59.228887" lane="east_0"/>
        <vehicle id="mper.13" speed="13.231440" pos="115.439468" lane="mid_0"/>
        <vehicle id="mper.14" speed="6.937370" pos="18.992741" lane="mid_0"/>
        <vehicle id="zp.10" speed="10.530021" pos="182.474894" lane="east_0"/>
        <vehicle id="zp.11" speed="9.818027" pos="141.527063" lane="east_0"/>
        <vehicle id="zp.12" speed="9.163008" pos="101.270300" lane="east_0"/>
        <vehicle id="zp.13" speed="10.734100" pos="163.964739" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.962009" pos="82.004735" lane="mid_0"/>
        <vehicle id="zp.15" speed="12.827865" pos="249.890815" lane="west_0"/>
        <vehicle id="zp.16" speed="13.639966" pos="227.804835" lane="west_0"/>
        <vehicle id="zp.17" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="ap.11" speed="10.006219" pos="172.490630" lane="east_0"/>
        <vehicle id="ap.12" speed="11.151594" pos="195.332395" lane="mid_0"/>
        <vehicle id="ap.13" speed="11.768007" pos="153.555856" lane="mid_0"/>
        <vehicle id="ap.14" speed="11.966950" pos="72.257982" lane="mid_0"/>
        <vehicle id="ap.15" speed="12.294548" pos="283.181449" lane="west_0"/>
        <vehicle id="ap.16" speed="13.632300" pos="200.279115" lane="west_0"/>
        <vehicle id="bp.7" speed="8.090882" pos="24.922709" lane="east_0"/>
        <vehicle id="mper.10" speed="10.504403" pos="131.889726" lane="east_0"/>
        <vehicle id="mper.11" speed="9.711183" pos="92.402440" lane="east_0"/>
        <vehicle id="mper.12" speed="12.534260" pos="71.763146" lane="east_0"/>
        <vehicle id="mper.13" speed="12.314125" pos="127.753593" lane="mid_0"/>
        <vehicle id="mper.14" speed="8.783513" pos="27.776255" lane="mid_0"/>
        <vehicle id="zp.10" speed="12.283091" pos="194.757985" lane="east_0"/>
        <vehicle id="zp.11" speed="11.396672" pos="152.923735" lane="east_0"/>
        <vehicle id="zp.12" speed="10.706440" pos="111.976740" lane="east_0"/>
        <vehicle id="zp.13" speed="11.016407" pos="174.981145" lane="mid_0"/>
        <vehicle id="zp.14" speed="12.751709" pos="94.756444" lane="mid_0"/>
        <vehicle id="zp.15" speed="12.030544" pos="261.921359" lane="west_0"/>
        <vehicle id="zp.16" speed="13.266836" pos="241.071671" lane="west_0"/>
        <vehicle id="zp.17" speed="2.565563" pos="7.665563" lane="west_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="ap.11" speed="12.582531" pos="185.073161" lane="east_0"/>
        <vehicle id="ap.12" speed="10.933298" pos="6.265693" lane="east_0"/>
        <vehicle id="ap.13" speed="11.579780" pos="165.135636" lane="mid_0"/>
        <vehicle id="ap.14" speed="12.785865" pos="85.043847" lane="mid_0"/>
        <vehicle id="ap.15" speed="11.775093" pos="294.956542" lane="west_0"/>
        <vehicle id="ap.16" speed="14.569107" pos="214.848221" lane="west_0"/>
        <vehicle id="bp.7" speed="10.598337" pos="35.521046" lane="east_0"/>
        <vehicle id="mper.10" speed="11.986008" pos="143.875735" lane="east_0"/>
        <vehicle id="mper.11" speed="10.274152" pos="102.676591" lane="east_0"/>
        <vehicle id="mper.12" speed="10.416033" pos="82.179179" lane="east_0"/>
        <vehicle id="mper.13" speed="13.408423" pos="141.162016" lane="mid_0"/>
        <vehicle id="mper.14" speed="10.880346" pos="38.656601" lane="mid_0"/>
        <vehicle id="zp.11" speed="10.642126" pos="163.565861" lane="east_0"/>
        <vehicle id="zp.12" speed="10.336534" pos="122.313274" lane="east_0"/>
        <vehicle id="zp.13" speed="11.618928" pos="186.600073" lane="mid_0"/>
        <vehicle id="zp.14" speed="12.004854" pos="106.761298" lane="mid_0"/>
        <vehicle id="zp.15" speed="12.325757" pos="274.247116" lane="west_0"/>
        <vehicle id="zp.16" speed="11.814807" pos="252.886478" lane="west_0"/>
        <vehicle id="zp.17" speed="4.794618" pos="12.460181" lane="west_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="ap.11" speed="13.897352" pos="198.970513" lane="east_0"/>
        <vehicle id="ap.12" speed="10.433777" pos="16.699470" lane="east_0"/>
        <vehicle id="ap.13" speed="11.383571" pos="176.519207" lane="mid_0"/>
        <vehicle id="ap.14" speed="12.184718" pos="97.228565" lane="mid_0"/>
        <vehicle id="ap.15" speed="11.936839" pos="6.893380" lane="mid_0"/>
        <vehicle id="ap.16" speed="13.722729" pos="228.570951" lane="west_0"/>
        <vehicle id="bp.7" speed="12.555450" pos="48.076496" lane="east_0"/>
        <vehicle id="mper.10" speed="10.656777" pos="154.532512" lane="east_0"/>
        <vehicle id="mper.11" speed="10.050153" pos="112.726744" lane="east_0"/>
        <vehicle id="mper.12" speed="11.151318" pos="93.330498" lane="east_0"/>
        <vehicle id="mper.13" speed="11.980572" pos="153.142588" lane="mid_0"/>
        <vehicle id="mper.14" speed="11.714153" pos="50.370754" lane="mid_0"/>
        <vehicle id="zp.11" speed="12.642452" pos="176.208313" lane="east_0"/>
        <vehicle id="zp.12" speed="11.579488" pos="133.892762" lane="east_0"/>
        <vehicle id="zp.13" speed="10.093941" pos="196.694014" lane="mid_0"/>
        <vehicle id="zp.14" speed="12.682076" pos="119.443374" lane="mid_0"/>
        <vehicle id="zp.15" speed="11.825547" pos="286.072663" lane="west_0"/>
        <vehicle id="zp.16" speed="12.697164" pos="265.583643" lane="west_0"/>
        <vehicle id="zp.17" speed="6.348375" pos="18.808557" lane="west_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="ap.12" speed="10.674960" pos="27.374430" lane="east_0"/>
        <vehicle id="ap.13" speed="10.733266" pos="187.252474" lane="mid_0"/>
        <vehicle id="ap.14" speed="13.253348" pos="110.481912" lane="mid_0"/>
        <vehicle id="ap.15" speed="11.716084" pos="18.609464" lane="mid_0"/>
        <vehicle id="ap.16" speed="14.253808" pos="242.824758" lane="west_0"/>
        <vehicle id="bp.7" speed="12.545424" pos="60.621920" lane="east_0"/>
        <vehicle id="mper.10" speed="12.508387" pos="167.040899" lane="east_0"/>
        <vehicle id="mper.11" speed="11.373907" pos="124.100651" lane="east_0"/>
        <vehicle id="mper.12" speed="9.759426" pos="103.089923" lane="east_0"/>
        <vehicle id="mper.13" speed="12.384820" pos="165.527408" lane="mid_0"/>
        <vehicle id="mper.14" speed="11.860494" pos="62.231248" lane="mid_0"/>
        <vehicle id="zp.11" speed="13.871902" pos="190.080216" lane="east_0"/>
        <vehicle id="zp.12" speed="11.330487" pos="145.223249" lane="east_0"/>
        <vehicle id="zp.13" speed="10.119224" pos="6.813238" lane="east_0"/>
        <vehicle id="zp.14" speed="12.383150" pos="131.826524" lane="mid_0"/>
        <vehicle id="zp.15" speed="12.071597" pos="298.144259" lane="west_0"/>
        <vehicle id="zp.16" speed="11.757769" pos="277.341411" lane="west_0"/>
        <vehicle id="zp.17" speed="8.857605" pos="27.666161" lane="west_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="ap.12" speed="10.234731" pos="37.609162" lane="east_0"/>
        <vehicle id="ap.13" speed="9.902034" pos="197.154508" lane="mid_0"/>
        <vehicle id="ap.14" speed="11.687079" pos="122.168992" lane="mid_0"/>
        <vehicle id="ap.15" speed="11.321808" pos="29.931272" lane="mid_0"/>
        <vehicle id="ap.16" speed="14.456103" pos="257.280861" lane="west_0"/>
        <vehicle id="bp.7" speed="11.953737" pos="72.575657" lane="east_0"/>
        <vehicle id="mper.10" speed="12.615942" pos="179.656841" lane="east_0"/>
        <vehicle id="mper.11" speed="11.138598" pos="135.239249" lane="east_0"/>
        <vehicle id="mper.12" speed="11.542518" pos="114.632441" lane="east_0"/>
        <vehicle id="mper.13" speed="10.712973" pos="176.240381" lane="mid_0"/>
        <vehicle id="mper.14" speed="11.121578" pos="73.352826" lane="mid_0"/>
        <vehicle id="zp.12" speed="13.060199" pos="158.283448" lane="east_0"/>
        <vehicle id="zp.13" speed="11.103393" pos="17.916631" lane="east_0"/>
        <vehicle id="zp.14" speed="11.761047" pos="143.587571" lane="mid_0"/>
        <vehicle id="zp.15" speed="11.190810" pos="9.335069" lane="mid_0"/>
        <vehicle id="zp.16" speed="12.312410" pos="289.653822" lane="west_0"/>
        <vehicle id="zp.17" speed="10.190124" pos="37.856285" lane="west_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="ap.12" speed="10.443701" pos="48.052862" lane="east_0"/>
        <vehicle id="ap.13" speed="11.229242" pos="8.383750" lane="east_0"/>
        <vehicle id="ap.14" speed="11.499511" pos="133.668503" lane="mid_0"/>
        <vehicle id="ap.15" speed="11.515549" pos="41.446821" lane="mid_0"/>
        <vehicle id="ap.16" speed="14.504368" pos="271.785229" lane="west_0"/>
        <vehicle id="bp.7" speed="12.259186" pos="84.834843" lane="east_0"/>
        <vehicle id="mper.10" speed="13.044293" pos="192.701134" lane="east_0"/>
        <vehicle id="mper.11" speed="13.188086" pos="148.427335" lane="east_0"/>
        <vehicle id="mper.12" speed="10.818536" pos="125.450977" lane="east_0"/>
        <vehicle id="mper.13" speed="10.424457" pos="186.664838" lane="mid_0"/>
        <vehicle id="mper.14" speed="11.366681" pos="84.719507" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.804088" pos="171.087536" lane="east_0"/>
        <vehicle id="zp.13" speed="10.138296" pos="28.054927" lane="east_0"/>
        <vehicle id="zp.14" speed="12.516207" pos="156.103778" lane="mid_0"/>
        <vehicle id="zp.15" speed="10.745337" pos="20.080406" lane="mid_0"/>
        <vehicle id="zp.16" speed="10.489231" pos="0.143052" lane="mid_0"/>
        <vehicle id="zp.17" speed="12.425022" pos="50.281307" lane="west_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="ap.12" speed="11.167565" pos="59.220427" lane="east_0"/>
        <vehicle id="ap.13" speed="10.060882" pos="18.444632" lane="east_0"/>
        <vehicle id="ap.14" speed="13.071226" pos="146.739729" lane="mid_0"/>
        <vehicle id="ap.15" speed="11.837702" pos="53.284523" lane="mid_0"/>
        <vehicle id="ap.16" speed="13.782320" pos="285.567550" lane="west_0"/>
        <vehicle id="bp.7" speed="12.514638" pos="97.349481" lane="east_0"/>
        <vehicle id="mper.11" speed="13.030441" pos="161.457777" lane="east_0"/>
        <vehicle id="mper.12" speed="13.252539" pos="138.703516" lane="east_0"/>
        <vehicle id="mper.13" speed="10.994744" pos="197.659582" lane="mid_0"/>
        <vehicle id="mper.14" speed="11.205690" pos="95.925196" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.301307" pos="183.388843" lane="east_0"/>
        <vehicle id="zp.13" speed="10.118776" pos="38.173702" lane="east_0"/>
        <vehicle id="zp.14" speed="11.869194" pos="167.972972" lane="mid_0"/>
        <vehicle id="zp.15" speed="11.811718" pos="31.892124" lane="mid_0"/>
        <vehicle id="zp.16" speed="10.738818" pos="10.881871" lane="mid_0"/>
        <vehicle id="zp.17" speed="14.372951" pos="64.654258" lane="west_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="ap.12" speed="10.376649" pos="69.597076" lane="east_0"/>
        <vehicle id="ap.13" speed="10.264182" pos="28.708814" lane="east_0"/>
        <vehicle id="ap.14" speed="12.268320" pos="159.008048" lane="mid_0"/>
        <vehicle id="ap.15" speed="11.315335" pos="64.599859" lane="mid_0"/>
        <vehicle id="ap.16" speed="12.754127" pos="298.321676" lane="west_0"/>
        <vehicle id="bp.7" speed="12.267835" pos="109.617316" lane="east_0"/>
        <vehicle id="mper.11" speed="11.883642" pos="173.341418" lane="east_0"/>
        <vehicle id="mper.12" speed="12.493551" pos="151.197067" lane="east_0"/>
        <vehicle id="mper.13" speed="10.906047" pos="8.565629" lane="east_0"/>
        <vehicle id="mper.14" speed="11.321181" pos="107.246377" lane="mid_0"/>
        <vehicle id="zp.12" speed="12.809404" pos="196.198247" lane="east_0"/>
        <vehicle id="zp.13" speed="11.650109" pos="49.823811" lane="east_0"/>
        <vehicle id="zp.14" speed="11.869489" pos="179.842461" lane="mid_0"/>
        <vehicle id="zp.15" speed="11.783478" pos="43.675602" lane="mid_0"/>
        <vehicle id="zp.16" speed="12.164322" pos="23.046192" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.013054" pos="80.667313" lane="west_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="ap.12" speed="11.182879" pos="80.779955" lane="east_0"/>
        <vehicle id="ap.13" speed="11.283505" pos="39.992319" lane="east_0"/>
        <vehicle id="ap.14" speed="11.261990" pos="170.270038" lane="mid_0"/>
        <vehicle id="ap.15" speed="11.595029" pos="76.194888" lane="mid_0"/>
        <vehicle id="ap.16" speed="13.691607" pos="12.013283" lane="mid_0"/>
        <vehicle id="bp.7" speed="12.017356" pos="121.634673" lane="east_0"/>
        <vehicle id="mper.11" speed="12.642527" pos="185.983945" lane="east_0"/>
        <vehicle id="mper.12" speed="11.841664" pos="163.038731" lane="east_0"/>
        <vehicle id="mper.13" speed="9.883531" pos="18.449159" lane="east_0"/>
        <vehicle id="mper.14" speed="11.334613" pos="118.580990" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.874460" pos="60.698271" lane="east_0"/>
        <vehicle id="zp.14" speed="12.790612" pos="192.633073" lane="mid_0"/>
        <vehicle id="zp.15" speed="11.847647" pos="55.523249" lane="mid_0"/>
        <vehicle id="zp.16" speed="11.500149" pos="34.546341" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.463426" pos="97.130739" lane="west_0"/>
        <vehicle id="zp.18" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="ap.12" speed="10.418191" pos="91.198147" lane="east_0"/>
        <vehicle id="ap.13" speed="11.235227" pos="51.227546" lane="east_0"/>
        <vehicle id="ap.14" speed="12.294406" pos="182.564444" lane="mid_0"/>
        <vehicle id="ap.15" speed="11.416065" pos="87.610953" lane="mid_0"/>
        <vehicle id="ap.16" speed="11.816530" pos="23.829813" lane="mid_0"/>
        <vehicle id="bp.7" speed="12.352732" pos="133.987405" lane="east_0"/>
        <vehicle id="mper.11" speed="13.794033" pos="199.777979" lane="east_0"/>
        <vehicle id="mper.12" speed="12.900489" pos="175.939220" lane="east_0"/>
        <vehicle id="mper.13" speed="11.816131" pos="30.265290" lane="east_0"/>
        <vehicle id="mper.14" speed="11.344559" pos="129.925549" lane="mid_0"/>
        <vehicle id="mper.15" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.13" speed="11.142311" pos="71.840582" lane="east_0"/>
        <vehicle id="zp.14" speed="12.147109" pos="4.780182" lane="east_0"/>
        <vehicle id="zp.15" speed="10.918355" pos="66.441605" lane="mid_0"/>
        <vehicle id="zp.16" speed="11.282455" pos="45.828796" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.242360" pos="113.373099" lane="west_0"/>
        <vehicle id="zp.18" speed="1.700663" pos="6.800663" lane="west_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="ap.12" speed="11.423055" pos="102.621202" lane="east_0"/>
        <vehicle id="ap.13" speed="10.528449" pos="61.755995" lane="east_0"/>
        <vehicle id="ap.14" speed="12.794252" pos="195.358696" lane="mid_0"/>
        <vehicle id="ap.15" speed="12.179174" pos="99.790127" lane="mid_0"/>
        <vehicle id="ap.16" speed="11.352725" pos="35.182538" lane="mid_0"/>
        <vehicle id="bp.7" speed="12.492300" pos="146.479705" lane="east_0"/>
        <vehicle id="mper.12" speed="14.299984" pos="190.239204" lane="east_0"/>
        <vehicle id="mper.13" speed="10.800240" pos="41.065530" lane="east_0"/>
        <vehicle id="mper.14" speed="12.106376" pos="142.031925" lane="mid_0"/>
        <vehicle id="mper.15" speed="2.086602" pos="7.186602" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.883560" pos="82.724142" lane="east_0"/>
        <vehicle id="zp.14" speed="11.731685" pos="16.511867" lane="east_0"/>
        <vehicle id="zp.15" speed="11.286433" pos="77.728038" lane="mid_0"/>
        <vehicle id="zp.16" speed="11.013892" pos="56.842689" lane="mid_0"/>
        <vehicle id="zp.17" speed="15.856305" pos="129.229404" lane="west_0"/>
        <vehicle id="zp.18" speed="3.374834" pos="10.175497" lane="west_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="ap.12" speed="11.077478" pos="113.698680" lane="east_0"/>
        <vehicle id="ap.13" speed="10.509675" pos="72.265670" lane="east_0"/>
        <vehicle id="ap.14" speed="11.383418" pos="6.742115" lane="east_0"/>
        <vehicle id="ap.15" speed="11.325763" pos="111.115890" lane="mid_0"/>
        <vehicle id="ap.16" speed="11.683666" pos="46.866204" lane="mid_0"/>
        <vehicle id="bp.7" speed="12.536885" pos="159.016590" lane="east_0"/>
        <vehicle id="mper.13" speed="10.535653" pos="51.601183" lane="east_0"/>
        <vehicle id="mper.14" speed="11.975644" pos="154.007569" lane="mid_0"/>
        <vehicle id="mper.15" speed="3.528580" pos="10.715182" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.503549" pos="93.227691" lane="east_0"/>
        <vehicle id="zp.14" speed="11.597182" pos="28.109049" lane="east_0"/>
        <vehicle id="zp.15" speed="11.870759" pos="89.598797" lane="mid_0"/>
        <vehicle id="zp.16" speed="11.652050" pos="68.494739" lane="mid_0"/>
        <vehicle id="zp.17" speed="15.731798" pos="144.961202" lane="west_0"/>
        <vehicle id="zp.18" speed="5.423916" pos="15.599413" lane="west_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="ap.12" speed="10.747117" pos="124.445797" lane="east_0"/>
        <vehicle id="ap.13" speed="10.667984" pos="82.933655" lane="east_0"/>
        <vehicle id="ap.14" speed="12.234217" pos="18.976332" lane="east_0"/>
        <vehicle id="ap.15" speed="12.044245" pos="123.160135" lane="mid_0"/>
        <vehicle id="ap.16" speed="12.034807" pos="58.901011" lane="mid_0"/>
        <vehicle id="bp.7" speed="12.370985" pos="171.387575" lane="east_0"/>
        <vehicle id="bp.8" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.13" speed="11.286009" pos="62.887193" lane="east_0"/>
        <vehicle id="mper.14" speed="11.694005" pos="165.701574" lane="mid_0"/>
        <vehicle id="mper.15" speed="5.433199" pos="16.148381" lane="mid_0"/>
        <vehicle id="mper.16" speed="0.000000" pos="5.100000" lane="mid_0"/>
        <vehicle id="zp.13" speed="11.067382" pos="104.295073" lane="east_0"/>
        <vehicle id="zp.14" speed="11.771168" pos="39.880217" lane="east_0"/>
        <vehicle id="zp.15" speed="11.212648" pos="100.811445" lane="mid_0"/>
        <vehicle id="zp.16" speed="12.017912" pos="80.512651" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.128165" pos="161.089366" lane="west_0"/>
        <vehicle id="zp.18" speed="7.356751" pos="22.956164" lane="west_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="ap.12" speed="10.709413" pos="135.155210" lane="east_0"/>
        <vehicle id="ap.13" speed="11.054739" pos="93.988394" lane="east_0"/>
        <vehicle id="ap.14" speed="11.336987" pos="30.313319" lane="east_0"/>
        <vehicle id="ap.15" speed="11.612351" pos="134.772486" lane="mid_0"/>
        <vehicle id="ap.16" speed="11.711726" pos="70.612737" lane="mid_0"/>
        <vehicle id="bp.7" speed="12.617088" pos="184.004663" lane="east_0"/>
        <vehicle id="bp.8" speed="1.369947" pos="6.469947" lane="east_0"/>
        <vehicle id="mper.13" speed="10.419536" pos="73.306729" lane="east_0"/>
        <vehicle id="mper.14" speed="11.048502" pos="176.750076" lane="mid_0"/>
        <vehicle id="mper.15" speed="7.354025" pos="23.502406" lane="mid_0"/>
        <vehicle id="mper.16" speed="2.126307" pos="7.226307" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.954055" pos="115.249128" lane="east_0"/>
        <vehicle id="zp.14" speed="12.416119" pos="52.296335" lane="east_0"/>
        <vehicle id="zp.15" speed="12.826226" pos="113.637671" lane="mid_0"/>
        <vehicle id="zp.16" speed="10.804433" pos="91.317083" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.344172" pos="177.433539" lane="west_0"/>
        <vehicle id="zp.18" speed="9.793836" pos="32.750000" lane="west_0"/>
        <vehicle id="zp.19" speed="0.000000" pos="5.100000" lane="west_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="ap.12" speed="10.476901" pos="145.632111" lane="east_0"/>
        <vehicle id="ap.13" speed="11.627049" pos="105.615443" lane="east_0"/>
        <vehicle id="ap.14" speed="12.462005" pos="42.775324" lane="east_0"/>
        <vehicle id="ap.15" speed="12.258056" pos="147.030542" lane="mid_0"/>
        <vehicle id="ap.16" speed="11.097511" pos="81.710248" lane="mid_0"/>
        <vehicle id="bp.7" speed="11.969209" pos="195.973872" lane="east_0"/>
        <vehicle id="bp.8" speed="2.703424" pos="9.173372" lane="east_0"/>
        <vehicle id="mper.13" speed="11.644813" pos="84.951542" lane="east_0"/>
        <vehicle id="mper.14" speed="10.608557" pos="187.358633" lane="mid_0"/>
        <vehicle id="mper.15" speed="9.554184" pos="33.056590" lane="mid_0"/>
        <vehicle id="mper.16" speed="3.886026" pos="11.112333" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.248132" pos="125.497260" lane="east_0"/>
        <vehicle id="zp.14" speed="10.239281" pos="62.535616" lane="east_0"/>
        <vehicle id="zp.15" speed="12.064693" pos="125.702364" lane="mid_0"/>
        <vehicle id="zp.16" speed="12.634676" pos="103.951759" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.281214" pos="193.714753" lane="west_0"/>
        <vehicle id="zp.18" speed="11.983246" pos="44.733246" lane="west_0"/>
        <vehicle id="zp.19" speed="2.103516" pos="7.203516" lane="west_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="ap.12" speed="10.197875" pos="155.829986" lane="east_0"/>
        <vehicle id="ap.13" speed="10.886395" pos="116.501837" lane="east_0"/>
        <vehicle id="ap.14" speed="9.758603" pos="52.533926" lane="east_0"/>
        <vehicle id="ap.15" speed="11.407606" pos="158.438148" lane="mid_0"/>
        <vehicle id="ap.16" speed="12.175782" pos="93.886030" lane="mid_0"/>
        <vehicle id="bp.8" speed="4.593734" pos="13.767105" lane="east_0"/>
        <vehicle id="mper.13" speed="11.565010" pos="96.516552" lane="east_0"/>
        <vehicle id="mper.14" speed="8.434167" pos="195.792800" lane="mid_0"/>
        <vehicle id="mper.15" speed="11.019042" pos="44.075633" lane="mid_0"/>
        <vehicle id="mper.16" speed="6.070421" pos="17.182754" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.481497" pos="135.978757" lane="east_0"/>
        <vehicle id="zp.14" speed="11.776704" pos="74.312321" lane="east_0"/>
        <vehicle id="zp.15" speed="11.850240" pos="137.552604" lane="mid_0"/>
        <vehicle id="zp.16" speed="11.694476" pos="115.646235" lane="mid_0"/>
        <vehicle id="zp.17" speed="15.839132" pos="209.553885" lane="west_0"/>
        <vehicle id="zp.18" speed="11.566099" pos="56.299345" lane="west_0"/>
        <vehicle id="zp.19" speed="4.604920" pos="11.808435" lane="west_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="ap.12" speed="11.036396" pos="166.866383" lane="east_0"/>
        <vehicle id="ap.13" speed="10.827451" pos="127.329288" lane="east_0"/>
        <vehicle id="ap.14" speed="11.464164" pos="63.998090" lane="east_0"/>
        <vehicle id="ap.15" speed="11.395119" pos="169.833267" lane="mid_0"/>
        <vehicle id="ap.16" speed="11.912822" pos="105.798852" lane="mid_0"/>
        <vehicle id="bp.8" speed="6.203770" pos="19.970876" lane="east_0"/>
        <vehicle id="mper.13" speed="10.159777" pos="106.676329" lane="east_0"/>
        <vehicle id="mper.14" speed="6.407422" pos="2.200222" lane="east_0"/>
        <vehicle id="mper.15" speed="12.763868" pos="56.839500" lane="mid_0"/>
        <vehicle id="mper.16" speed="8.385145" pos="25.567899" lane="mid_0"/>
        <vehicle id="zp.13" speed="9.997746" pos="145.976503" lane="east_0"/>
        <vehicle id="zp.14" speed="12.425195" pos="86.737515" lane="east_0"/>
        <vehicle id="zp.15" speed="11.635992" pos="149.188595" lane="mid_0"/>
        <vehicle id="zp.16" speed="11.420375" pos="127.066610" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.113158" pos="225.667043" lane="west_0"/>
        <vehicle id="zp.18" speed="11.828788" pos="68.128133" lane="west_0"/>
        <vehicle id="zp.19" speed="6.054026" pos="17.862461" lane="west_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="ap.12" speed="10.404533" pos="177.270916" lane="east_0"/>
        <vehicle id="ap.13" speed="9.253639" pos="136.582927" lane="east_0"/>
        <vehicle id="ap.14" speed="13.253599" pos="77.251689" lane="east_0"/>
        <vehicle id="ap.15" speed="12.126328" pos="181.959594" lane="mid_0"/>
        <vehicle id="ap.16" speed="11.696991" pos="117.495843" lane="mid_0"/>
        <vehicle id="bp.8" speed="8.249851" pos="28.220727" lane="east_0"/>
        <vehicle id="mper.13" speed="11.470827" pos="118.147156" lane="east_0"/>
        <vehicle id="mper.14" speed="7.325452" pos="9.525674" lane="east_0"/>
        <vehicle id="mper.15" speed="12.454514" pos="69.294014" lane="mid_0"/>
        <vehicle id="mper.16" speed="10.738740" pos="36.306639" lane="mid_0"/>
        <vehicle id="zp.13" speed="11.016874" pos="156.993377" lane="east_0"/>
        <vehicle id="zp.14" speed="9.829098" pos="96.566613" lane="east_0"/>
        <vehicle id="zp.15" speed="11.612709" pos="160.801304" lane="mid_0"/>
        <vehicle id="zp.16" speed="11.383166" pos="138.449776" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.343697" pos="242.010739" lane="west_0"/>
        <vehicle id="zp.18" speed="11.125019" pos="79.253152" lane="west_0"/>
        <vehicle id="zp.19" speed="8.542903" pos="26.405364" lane="west_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="ap.12" speed="11.203237" pos="188.474152" lane="east_0"/>
        <vehicle id="ap.13" speed="11.132086" pos="147.715013" lane="east_0"/>
        <vehicle id="ap.14" speed="9.572592" pos="86.824281" lane="east_0"/>
        <vehicle id="ap.15" speed="11.396617" pos="193.356211" lane="mid_0"/>
        <vehicle id="ap.16" speed="11.725709" pos="129.221552" lane="mid_0"/>
        <vehicle id="bp.8" speed="10.659265" pos="38.879992" lane="east_0"/>
        <vehicle id="mper.13" speed="8.745599" pos="126.892755" lane="east_0"/>
        <vehicle id="mper.14" speed="9.375548" pos="18.901222" lane="east_0"/>
        <vehicle id="mper.15" speed="12.416064" pos="81.710078" lane="mid_0"/>
        <vehicle id="mper.16" speed="13.109837" pos="49.416476" lane="mid_0"/>
        <vehicle id="zp.13" speed="11.100610" pos="168.093987" lane="east_0"/>
        <vehicle id="zp.14" speed="11.180933" pos="107.747546" lane="east_0"/>
        <vehicle id="zp.15" speed="12.011177" pos="172.812481" lane="mid_0"/>
        <vehicle id="zp.16" speed="11.809076" pos="150.258852" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.525419" pos="258.536158" lane="west_0"/>
        <vehicle id="zp.18" speed="12.120026" pos="91.373178" lane="west_0"/>
        <vehicle id="zp.19" speed="10.223380" pos="36.628744" lane="west_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="ap.12" speed="10.825262" pos="199.299414" lane="east_0"/>
        <vehicle id="ap.13" speed="11.389868" pos="159.104881" lane="east_0"/>
        <vehicle id="ap.14" speed="11.441492" pos="98.265773" lane="east_0"/>
        <vehicle id="ap.15" speed="11.882872" pos="5.239083" lane="east_0"/>
        <vehicle id="ap.16" speed="12.184672" pos="141.406224" lane="mid_0"/>
        <vehicle id="bp.8" speed="12.137185" pos="51.017176" lane="east_0"/>
        <vehicle id="mper.13" speed="10.062967" pos="136.955722" lane="east_0"/>
        <vehicle id="mper.14" speed="10.783598" pos="29.684820" lane="east_0"/>
        <vehicle id="mper.15" speed="12.826665" pos="94.536743" lane="mid_0"/>
        <vehicle id="mper.16" speed="14.715819" pos="64.132295" lane="mid_0"/>
        <vehicle id="zp.13" speed="11.651591" pos="179.745577" lane="east_0"/>
        <vehicle id="zp.14" speed="9.040905" pos="116.788452" lane="east_0"/>
        <vehicle id="zp.15" speed="10.707470" pos="183.519951" lane="mid_0"/>
        <vehicle id="zp.16" speed="12.869084" pos="163.127937" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.830601" pos="275.366759" lane="west_0"/>
        <vehicle id="zp.18" speed="12.057611" pos="103.430789" lane="west_0"/>
        <vehicle id="zp.19" speed="12.072305" pos="48.701049" lane="west_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="ap.13" speed="11.466862" pos="170.571743" lane="east_0"/>
        <vehicle id="ap.14" speed="8.419362" pos="106.685135" lane="east_0"/>
        <vehicle id="ap.15" speed="12.151280" pos="17.390364" lane="east_0"/>
        <vehicle id="ap.16" speed="13.067395" pos="154.473619" lane="mid_0"/>
        <vehicle id="bp.8" speed="13.581693" pos="64.598869" lane="east_0"/>
        <vehicle id="mper.13" speed="11.244542" pos="148.200264" lane="east_0"/>
        <vehicle id="mper.14" speed="11.127132" pos="40.811953" lane="east_0"/>
        <vehicle id="mper.15" speed="12.387306" pos="106.924049" lane="mid_0"/>
        <vehicle id="mper.16" speed="14.987114" pos="79.119409" lane="mid_0"/>
        <vehicle id="zp.13" speed="10.177814" pos="189.923391" lane="east_0"/>
        <vehicle id="zp.14" speed="9.750733" pos="126.539185" lane="east_0"/>
        <vehicle id="zp.15" speed="12.079584" pos="195.599535" lane="mid_0"/>
        <vehicle id="zp.16" speed="10.368415" pos="173.496352" lane="mid_0"/>
        <vehicle id="zp.17" speed="15.655040" pos="291.021799" lane="west_0"/>
        <vehicle id="zp.18" speed="10.873318" pos="114.304107" lane="west_0"/>
        <vehicle id="zp.19" speed="13.830172" pos="62.531221" lane="west_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="ap.13" speed="9.814790" pos="180.386533" lane="east_0"/>
        <vehicle id="ap.14" speed="9.607881" pos="116.293016" lane="east_0"/>
        <vehicle id="ap.15" speed="11.689954" pos="29.080318" lane="east_0"/>
        <vehicle id="ap.16" speed="9.510036" pos="163.983655" lane="mid_0"/>
        <vehicle id="bp.8" speed="13.859764" pos="78.458633" lane="east_0"/>
        <vehicle id="mper.13" speed="12.492850" pos="160.693114" lane="east_0"/>
        <vehicle id="mper.14" speed="11.380598" pos="52.192551" lane="east_0"/>
        <vehicle id="mper.15" speed="12.863746" pos="119.787795" lane="mid_0"/>
        <vehicle id="mper.16" speed="13.583936" pos="92.703345" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.590220" pos="138.129405" lane="east_0"/>
        <vehicle id="zp.15" speed="12.198209" pos="7.797744" lane="east_0"/>
        <vehicle id="zp.16" speed="12.269446" pos="185.765798" lane="mid_0"/>
        <vehicle id="zp.17" speed="16.650823" pos="7.672622" lane="mid_0"/>
        <vehicle id="zp.18" speed="11.926064" pos="126.230171" lane="west_0"/>
        <vehicle id="zp.19" speed="14.167745" pos="76.698966" lane="west_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="ap.13" speed="11.223064" pos="191.609597" lane="east_0"/>
        <vehicle id="ap.14" speed="11.778553" pos="128.071568" lane="east_0"/>
        <vehicle id="ap.15" speed="11.966151" pos="41.046469" lane="east_0"/>
        <vehicle id="ap.16" speed="11.493082" pos="175.476737" lane="mid_0"/>
        <vehicle id="bp.8" speed="14.206591" pos="92.665225" lane="east_0"/>
        <vehicle id="mper.13" speed="10.283992" pos="170.977106" lane="east_0"/>
        <vehicle id="mper.14" speed="11.541737" pos="63.734288" lane="east_0"/>
        <vehicle id="mper.15" speed="12.844376" pos="132.632171" lane="mid_0"/>
        <vehicle id="mper.16" speed="13.435904" pos="106.139248" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.654710" pos="149.784115" lane="east_0"/>
        <vehicle id="zp.15" speed="12.057374" pos="19.855118" lane="east_0"/>
        <vehicle id="zp.16" speed="12.252130" pos="198.017927" lane="mid_0"/>
        <vehicle id="zp.17" speed="15.768728" pos="23.441350" lane="mid_0"/>
        <vehicle id="zp.18" speed="11.340602" pos="137.570773" lane="west_0"/>
        <vehicle id="zp.19" speed="14.259345" pos="90.958311" lane="west_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="ap.14" speed="11.764074" pos="139.835643" lane="east_0"/>
        <vehicle id="ap.15" speed="12.452101" pos="53.498570" lane="east_0"/>
        <vehicle id="ap.16" speed="13.112004" pos="188.588741" lane="mid_0"/>
        <vehicle id="bp.8" speed="14.277954" pos="106.943178" lane="east_0"/>
        <vehicle id="mper.13" speed="11.332444" pos="182.309550" lane="east_0"/>
        <vehicle id="mper.14" speed="11.143258" pos="74.877546" lane="east_0"/>
        <vehicle id="mper.15" speed="12.752784" pos="145.384955" lane="mid_0"/>
        <vehicle id="mper.16" speed="13.303123" pos="119.442371" lane="mid_0"/>
        <vehicle id="zp.14" speed="10.810732" pos="160.594848" lane="east_0"/>
        <vehicle id="zp.15" speed="11.543531" pos="31.398649" lane="east_0"/>
        <vehicle id="zp.16" speed="11.759134" pos="9.777061" lane="east_0"/>
        <vehicle id="zp.17" speed="15.682831" pos="39.124180" lane="mid_0"/>
        <vehicle id="zp.18" speed="10.877480" pos="148.448253" lane="west_0"/>
        <vehicle id="zp.19" speed="14.247234" pos="105.205544" lane="west_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="ap.14" speed="10.782583" pos="150.618226" lane="east_0"/>
        <vehicle id="ap.15" speed="11.169479" pos="64.668049" lane="east_0"/>
        <vehicle id="ap.16" speed="12.251412" pos="0.840154" lane="east_0"/>
        <vehicle id="bp.8" speed="13.383673" pos="120.326851" lane="east_0"/>
        <vehicle id="mper.13" speed="13.779660" pos="196.089210" lane="east_0"/>
        <vehicle id="mper.14" speed="11.136666" pos="86.014211" lane="east_0"/>
        <vehicle id="mper.15" speed="12.899302" pos="158.284257" lane="mid_0"/>
        <vehicle id="mper.16" speed="14.314747" pos="133.757118" lane="mid_0"/>
        <vehicle id="zp.14" speed="11.223236" pos="171.818084" lane="east_0"/>
        <vehicle id="zp.15" speed="12.409328" pos="43.807977" lane="east_0"/>
        <vehicle id="zp.16" speed="12.093792" pos="21.870853" lane="east_0"/>
        <vehicle id="zp.17" speed="16.022233" pos="55.146413" lane="mid_0"/>
        <vehicle id="zp.18" speed="11.781024" pos="160.229277" lane="west_0"/>
        <vehicle id="zp.19" speed="13.975010" pos="119.180554" lane="west_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="ap.14" speed="11.561112" pos="162.179337" lane="east_0"/>
        <vehicle id="ap.15" speed="11.931739" pos="76.599788" lane="east_0"/>
        <vehicle id="ap.16" speed="12.281753" pos="13.121907" lane="east_0"/>
        <vehicle id="bp.8" speed="13.730119" pos="134.056970" lane="east_0"/>
        <vehicle id="bp.9" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="mper.14" speed="11.735098" pos="97.749310" lane="east_0"/>
        <vehicle id="mper.15" speed="12.253854" pos="170.538111" lane="mid_0"/>
        <vehicle id="mper.16" speed="13.545607" pos="147.302725" lane="mid_0"/>
        <vehicle id="zp.14" speed="12.312681" pos="184.130765" lane="east_0"/>
        <vehicle id="zp.15" speed="10.770165" pos="54.578142" lane="east_0"/>
        <vehicle id="zp.16" speed="12.398046" pos="34.268899" lane="east_0"/>
        <vehicle id="zp.17" speed="15.726324" pos="70.872737" lane="mid_0"/>
        <vehicle id="zp.18" speed="12.026488" pos="172.255765" lane="west_0"/>
        <vehicle id="zp.19" speed="14.453133" pos="133.633687" lane="west_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="ap.14" speed="11.773074" pos="173.952411" lane="east_0"/>
        <vehicle id="ap.15" speed="11.101635" pos="87.701423" lane="east_0"/>
        <vehicle id="ap.16" speed="12.757920" pos="25.879827" lane="east_0"/>
        <vehicle id="bp.8" speed="13.268156" pos="147.325125" lane="east_0"/>
        <vehicle id="bp.9" speed="2.180508" pos="7.280508" lane="east_0"/>
        <vehicle id="mper.14" speed="12.090723" pos="109.840033" lane="east_0"/>
        <vehicle id="mper.15" speed="12.986989" pos="183.525100" lane="mid_0"/>
        <vehicle id="mper.16" speed="12.166868" pos="159.469592" lane="mid_0"/>
        <vehicle id="zp.14" speed="12.265734" pos="196.396499" lane="east_0"/>
        <vehicle id="zp.15" speed="11.533866" pos="66.112008" lane="east_0"/>
        <vehicle id="zp.16" speed="10.726718" pos="44.995616" lane="east_0"/>
        <vehicle id="zp.17" speed="15.756301" pos="86.629038" lane="mid_0"/>
        <vehicle id="zp.18" speed="11.154906" pos="183.410672" lane="west_0"/>
        <vehicle id="zp.19" speed="14.090236" pos="147.723924" lane="west_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="ap.14" speed="13.101765" pos="187.054176" lane="east_0"/>
        <vehicle id="ap.15" speed="11.315710" pos="99.017133" lane="east_0"/>
        <vehicle id="ap.16" speed="10.693854" pos="36.573681" lane="east_0"/>
        <vehicle id="bp.8" speed="13.357097" pos="160.682222" lane="east_0"/>
        <vehicle id="bp.9" speed="4.060497" pos="11.341005" lane="east_0"/>
        <vehicle id="mper.14" speed="10.904488" pos="120.744521" lane="east_0"/>
        <vehicle id="mper.15" speed="8.624818" pos="192.149918" lane="mid_0"/>
        <vehicle id="mper.16" speed="13.691113" pos="173.160705" lane="mid_0"/>
        <vehicle id="zp.15" speed="10.902378" pos="77.014386" lane="east_0"/>
        <vehicle id="zp.16" speed="12.131772" pos="57.127388" lane="east_0"/>
        <vehicle id="zp.17" speed="16.085110" pos="102.714148" lane="mid_0"/>
        <vehicle id="zp.18" speed="11.723237" pos="195.133909" lane="west_0"/>
        <vehicle id="zp.19" speed="14.623473" pos="162.347396" lane="west_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="ap.15" speed="11.331760" pos="110.348894" lane="east_0"/>
        <vehicle id="ap.16" speed="12.156899" pos="48.730580" lane="east_0"/>
        <vehicle id="bp.8" speed="13.091055" pos="173.773277" lane="east_0"/>
        <vehicle id="bp.9" speed="5.756024" pos="17.097029" lane="east_0"/>
        <vehicle id="mper.14" speed="12.008459" pos="132.752980" lane="east_0"/>
        <vehicle id="mper.15" speed="7.122657" pos="199.272575" lane="mid_0"/>
        <vehicle id="mper.16" speed="9.191113" pos="182.351818" lane="mid_0"/>
        <vehicle id="zp.15" speed="12.161642" pos="89.176028" lane="east_0"/>
        <vehicle id="zp.16" speed="10.578700" pos="67.706088" lane="east_0"/>
        <vehicle id="zp.17" speed="15.927094" pos="118.641242" lane="mid_0"/>
        <vehicle id="zp.18" speed="11.767958" pos="206.901866" lane="west_0"/>
        <vehicle id="zp.19" speed="14.002587" pos="176.349983" lane="west_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="ap.15" speed="11.311983" pos="121.660877" lane="east_0"/>
        <vehicle id="ap.16" speed="10.117694" pos="58.848274" lane="east_0"/>
        <vehicle id="bp.8" speed="13.968306" pos="187.741583" lane="east_0"/>
        <vehicle id="bp.9" speed="7.856561" pos="24.953590" lane="east_0"/>
        <vehicle id="mper.14" speed="11.515621" pos="144.268600" lane="east_0"/>
        <vehicle id="mper.15" speed="7.701311" pos="6.973886" lane="east_0"/>
        <vehicle id="mper.16" speed="7.442527" pos="189.794345" lane="mid_0"/>
        <vehicle id="zp.15" speed="11.295970" pos="100.471998" lane="east_0"/>
        <vehicle id="zp.16" speed="11.858072" pos="79.564160" lane="east_0"/>
        <vehicle id="zp.17" speed="16.691239" pos="135.332481" lane="mid_0"/>
        <vehicle id="zp.18" speed="11.188708" pos="218.090575" lane="west_0"/>
        <vehicle id="zp.19" speed="13.921570" pos="190.271553" lane="west_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="ap.15" speed="12.547484" pos="134.208361" lane="east_0"/>
        <vehicle id="ap.16" speed="11.064031" pos="69.912304" lane="east_0"/>
        <vehicle id="bp.9" speed="9.221027" pos="34.174617" lane="east_0"/>
        <vehicle id="mper.14" speed="11.148293" pos="155.416893" lane="east_0"/>
        <vehicle id="mper.15" speed="9.036532" pos="16.010418" lane="east_0"/>
        <vehicle id="mper.16" speed="7.921574" pos="197.715919" lane="mid_0"/>
        <vehicle id="zp.15" speed="10.914118" pos="111.386116" lane="east_0"/>
        <vehicle id="zp.16" speed="11.634340" pos="91.198501" lane="east_0"/>
        <vehicle id="zp.17" speed="15.795159" pos="151.127640" lane="mid_0"/>
        <vehicle id="zp.18" speed="12.161346" pos="230.251920" lane="west_0"/>
        <vehicle id="zp.19" speed="13.243627" pos="203.515179" lane="west_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="ap.15" speed="11.488495" pos="145.696855" lane="east_0"/>
        <vehicle id="ap.16" speed="11.545120" pos="81.457424" lane="east_0"/>
        <vehicle id="bp.9" speed="11.384668" pos="45.559285" lane="east_0"/>
        <vehicle id="mper.14" speed="10.949181" pos="166.366074" lane="east_0"/>
        <vehicle id="mper.15" speed="9.341155" pos="25.351573" lane="east_0"/>
        <vehicle id="mper.16" speed="8.540058" pos="6.255977" lane="east_0"/>
        <vehicle id="zp.15" speed="12.879717" pos="124.265833" lane="east_0"/>
        <vehicle id="zp.16" speed="11.366167" pos="102.564668" lane="east_0"/>
        <vehicle id="zp.17" speed="15.952739" pos="167.080379" lane="mid_0"/>
        <vehicle id="zp.18" speed="11.923765" pos="242.175686" lane="west_0"/>
        <vehicle id="zp.19" speed="14.079278" pos="217.594457" lane="west_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="ap.15" speed="11.444303" pos="157.141158" lane="east_0"/>
        <vehicle id="ap.16" speed="11.608111" pos="93.065535" lane="east_0"/>
        <vehicle id="bp.9" speed="12.613910" pos="58.173195" lane="east_0"/>
        <vehicle id="mper.14" speed="11.885940" pos="178.252014" lane="east_0"/>
        <vehicle id="mper.15" speed="11.527136" pos="36.878710" lane="east_0"/>
        <vehicle id="mper.16" speed="9.333549" pos="15.589526" lane="east_0"/>
        <vehicle id="zp.15" speed="11.461434" pos="135.727267" lane="east_0"/>
        <vehicle id="zp.16" speed="12.717058" pos="115.281726" lane="east_0"/>
        <vehicle id="zp.17" speed="14.609147" pos="181.689526" lane="mid_0"/>
        <vehicle id="zp.18" speed="11.311142" pos="253.486828" lane="west_0"/>
        <vehicle id="zp.19" speed="12.668495" pos="230.262952" lane="west_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="ap.15" speed="12.359524" pos="169.500682" lane="east_0"/>
        <vehicle id="ap.16" speed="13.045168" pos="106.110703" lane="east_0"/>
        <vehicle id="bp.9" speed="11.791194" pos="69.964389" lane="east_0"/>
        <vehicle id="mper.14" speed="11.760805" pos="190.012819" lane="east_0"/>
        <vehicle id="mper.15" speed="12.417889" pos="49.296598" lane="east_0"/>
        <vehicle id="mper.16" speed="11.025939" pos="26.615465" lane="east_0"/>
        <vehicle id="zp.15" speed="11.798717" pos="147.525984" lane="east_0"/>
        <vehicle id="zp.16" speed="10.689090" pos="125.970816" lane="east_0"/>
        <vehicle id="zp.17" speed="14.379159" pos="196.068685" lane="mid_0"/>
        <vehicle id="zp.18" speed="10.897707" pos="264.384535" lane="west_0"/>
        <vehicle id="zp.19" speed="11.645398" pos="241.908350" lane="west_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="ap.15" speed="11.480657" pos="180.981339" lane="east_0"/>
        <vehicle id="ap.16" speed="10.711196" pos="116.821898" lane="east_0"/>
        <vehicle id="bp.9" speed="12.015334" pos="81.979724" lane="east_0"/>
        <vehicle id="mper.15" speed="11.466110" pos="60.762708" lane="east_0"/>
        <vehicle id="mper.16" speed="12.448487" pos="39.063952" lane="east_0"/>
        <vehicle id="zp.15" speed="12.700556" pos="160.226540" lane="east_0"/>
        <vehicle id="zp.16" speed="12.148148" pos="138.118964" lane="east_0"/>
        <vehicle id="zp.17" speed="13.716293" pos="9.784978" lane="east_0"/>
        <vehicle id="zp.18" speed="12.081136" pos="276.465671" lane="west_0"/>
        <vehicle id="zp.19" speed="11.502555" pos="253.410905" lane="west_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="ap.15" speed="12.254319" pos="193.235658" lane="east_0"/>
        <vehicle id="ap.16" speed="11.513249" pos="128.335147" lane="east_0"/>
        <vehicle id="bp.10" speed="0.000000" pos="5.100000" lane="east_0"/>
        <vehicle id="bp.9" speed="12.974208" pos="94.953931" lane="east_0"/>
        <vehicle id="mper.15" speed="11.512930" pos="72.275638" lane="east_0"/>
        <vehicle id="mper.16" speed="11.153967" pos="50.217919" lane="east_0"/>
        <vehicle id="zp.15" speed="11.860302" pos="172.086842" lane="east_0"/>
        <vehicle id="zp.16" speed="13.162755" pos="151.281720" lane="east_0"/>
        <vehicle id="zp.17" speed="13.808997" pos="23.593975" lane="east_0"/>
        <vehicle id="zp.18" speed="11.676048" pos="288.141719" lane="west_0"/>
        <vehicle id="zp.19" speed="12.506339" pos="265.917243" lane="west_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="ap.16" speed="13.020331" pos="141.355478" lane="east_0"/>
        <vehicle id="bp.10" speed="1.460340" pos="6.560340" lane="east_0"/>
        <vehicle id="bp.9" speed="11.878338" pos="106.832270" lane="east_0"/>
        <vehicle id="mper.15" speed="12.958753" pos="85.234391" lane="east_0"/>
        <vehicle id="mper.16" speed="12.419953" pos="62.637872" lane="east_0"/>
        <vehicle id="zp.15" speed="11.775383" pos="183.862225" lane="east_0"/>
        <vehicle id="zp.16" speed="11.586064" pos="162.867784" lane="east_0"/>
        <vehicle id="zp.17" speed="12.520173" pos="36.114148" lane="east_0"/>
        <vehicle id="zp.18" speed="11.966423" pos="0.108142" lane="mid_0"/>
        <vehicle id="zp.19" speed="12.011959" pos="277.929202" lane="west_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="ap.16" speed="12.335694" pos="153.691172" lane="east_0"/>
        <vehicle id="bp.10" speed="3.049457" pos="9.609797" lane="east_0"/>
        <vehicle id="bp.9" speed="12.858983" pos="119.691253" lane="east_0"/>
        <vehicle id="mper.15" speed="12.583575" pos="97.817966" lane="east_0"/>
        <vehicle id="mper.16" speed="13.093625" pos="75.731497" lane="east_0"/>
        <vehicle id="zp.15" speed="13.249500" pos="197.111724" lane="east_0"/>
        <vehicle id="zp.16" speed="11.631004" pos="174.498788" lane="east_0"/>
        <vehicle id="zp.17" speed="13.851255" pos="49.965403" lane="east_0"/>
        <vehicle id="zp.18" speed="11.012113" pos="11.120255" lane="mid_0"/>
        <vehicle id="zp.19" speed="12.612072" pos="290.541275" lane="west_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="ap.16" speed="10.906083" pos="164.597255" lane="east_0"/>
        <vehicle id="bp.10" speed="4.675005" pos="14.284802" lane="east_0"/>
        <vehicle id="bp.9" speed="11.792396" pos="131.483649" lane="east_0"/>
        <vehicle id="mper.15" speed="13.167876" pos="110.985842" lane="east_0"/>
        <vehicle id="mper.16" speed="12.761112" pos="88.492609" lane="east_0"/>
        <vehicle id="zp.16" speed="13.153253" pos="187.652041" lane="east_0"/>
        <vehicle id="zp.17" speed="13.715716" pos="63.681119" lane="east_0"/>
        <vehicle id="zp.18" speed="10.908929" pos="22.029185" lane="mid_0"/>
        <vehicle id="zp.19" speed="10.758494" pos="1.299769" lane="mid_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="ap.16" speed="12.995197" pos="177.592451" lane="east_0"/>
        <vehicle id="bp.10" speed="6.185178" pos="20.469980" lane="east_0"/>
        <vehicle id="bp.9" speed="11.812379" pos="143.296029" lane="east_0"/>
        <vehicle id="mper.15" speed="11.115953" pos="122.101795" lane="east_0"/>
        <vehicle id="mper.16" speed="12.612242" pos="101.104851" lane="east_0"/>
        <vehicle id="zp.17" speed="13.343373" pos="77.024492" lane="east_0"/>
        <vehicle id="zp.18" speed="11.494284" pos="33.523469" lane="mid_0"/>
        <vehicle id="zp.19" speed="10.653932" pos="11.953700" lane="mid_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="ap.16" speed="14.753344" pos="192.345795" lane="east_0"/>
        <vehicle id="bp.10" speed="8.429749" pos="28.899729" lane="east_0"/>
        <vehicle id="bp.9" speed="12.463967" pos="155.759995" lane="east_0"/>
        <vehicle id="mper.15" speed="12.391462" pos="134.493257" lane="east_0"/>
        <vehicle id="mper.16" speed="11.370018" pos="112.474869" lane="east_0"/>
        <vehicle id="zp.17" speed="13.651953" pos="90.676444" lane="east_0"/>
        <vehicle id="zp.18" speed="11.915376" pos="45.438845" lane="mid_0"/>
        <vehicle id="zp.19" speed="11.099455" pos="23.053155" lane="mid_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="bp.10" speed="9.972977" pos="38.872707" lane="east_0"/>
        <vehicle id="bp.9" speed="12.999980" pos="168.759975" lane="east_0"/>
        <vehicle id="mper.15" speed="12.799924" pos="147.293181" lane="east_0"/>
        <vehicle id="mper.16" speed="11.975965" pos="124.450834" lane="east_0"/>
        <vehicle id="zp.17" speed="11.446591" pos="102.123036" lane="east_0"/>
        <vehicle id="zp.18" speed="11.518142" pos="56.956987" lane="mid_0"/>
        <vehicle id="zp.19" speed="12.743592" pos="35.796748" lane="mid_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="bp.10" speed="10.995804" pos="49.868510" lane="east_0"/>
        <vehicle id="bp.9" speed="12.378618" pos="181.138593" lane="east_0"/>
        <vehicle id="mper.15" speed="12.022285" pos="159.315466" lane="east_0"/>
        <vehicle id="mper.16" speed="12.635415" pos="137.086249" lane="east_0"/>
        <vehicle id="zp.17" speed="11.630615" pos="113.753651" lane="east_0"/>
        <vehicle id="zp.18" speed="12.017589" pos="68.974575" lane="mid_0"/>
        <vehicle id="zp.19" speed="11.387172" pos="47.183920" lane="mid_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="bp.10" speed="10.954724" pos="60.823234" lane="east_0"/>
        <vehicle id="bp.9" speed="12.351207" pos="193.489800" lane="east_0"/>
        <vehicle id="mper.15" speed="12.265760" pos="171.581226" lane="east_0"/>
        <vehicle id="mper.16" speed="11.924579" pos="149.010828" lane="east_0"/>
        <vehicle id="zp.17" speed="12.706650" pos="126.460301" lane="east_0"/>
        <vehicle id="zp.18" speed="11.388002" pos="80.362577" lane="mid_0"/>
        <vehicle id="zp.19" speed="11.872845" pos="59.056764" lane="mid_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="bp.10" speed="11.869509" pos="72.692743" lane="east_0"/>
        <vehicle id="mper.15" speed="11.932121" pos="183.513347" lane="east_0"/>
        <vehicle id="mper.16" speed="12.709100" pos="161.719928" lane="east_0"/>
        <vehicle id="zp.17" speed="12.644676" pos="139.104976" lane="east_0"/>
        <vehicle id="zp.18" speed="11.105299" pos="91.467876" lane="mid_0"/>
        <vehicle id="zp.19" speed="12.070843" pos="71.127607" lane="mid_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="bp.10" speed="11.856044" pos="84.548786" lane="east_0"/>
        <vehicle id="mper.15" speed="12.916762" pos="196.430109" lane="east_0"/>
        <vehicle id="mper.16" speed="12.452328" pos="174.172256" lane="east_0"/>
        <vehicle id="zp.17" speed="13.340131" pos="152.445107" lane="east_0"/>
        <vehicle id="zp.18" speed="11.856028" pos="103.323904" lane="mid_0"/>
        <vehicle id="zp.19" speed="10.595854" pos="81.723462" lane="mid_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="bp.10" speed="11.913523" pos="96.462309" lane="east_0"/>
        <vehicle id="mper.16" speed="13.165443" pos="187.337699" lane="east_0"/>
        <vehicle id="zp.17" speed="12.255575" pos="164.700682" lane="east_0"/>
        <vehicle id="zp.18" speed="11.443351" pos="114.767256" lane="mid_0"/>
        <vehicle id="zp.19" speed="11.320009" pos="93.043470" lane="mid_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="bp.10" speed="11.309708" pos="107.772018" lane="east_0"/>
        <vehicle id="zp.17" speed="12.600039" pos="177.300720" lane="east_0"/>
        <vehicle id="zp.18" speed="11.944978" pos="126.712234" lane="mid_0"/>
        <vehicle id="zp.19" speed="11.437527" pos="104.480998" lane="mid_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="bp.10" speed="11.379352" pos="119.151370" lane="east_0"/>
        <vehicle id="zp.17" speed="14.215940" pos="191.516660" lane="east_0"/>
        <vehicle id="zp.18" speed="11.138604" pos="137.850838" lane="mid_0"/>
        <vehicle id="zp.19" speed="11.904521" pos="116.385518" lane="mid_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="bp.10" speed="11.717307" pos="130.868677" lane="east_0"/>
        <vehicle id="zp.18" speed="11.782108" pos="149.632946" lane="mid_0"/>
        <vehicle id="zp.19" speed="10.830250" pos="127.215768" lane="mid_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="bp.10" speed="11.833645" pos="142.702322" lane="east_0"/>
        <vehicle id="zp.18" speed="10.908329" pos="160.541275" lane="mid_0"/>
        <vehicle id="zp.19" speed="12.764067" pos="139.979835" lane="mid_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="bp.10" speed="12.035294" pos="154.737616" lane="east_0"/>
        <vehicle id="zp.18" speed="11.427500" pos="171.968775" lane="mid_0"/>
        <vehicle id="zp.19" speed="10.777780" pos="150.757616" lane="mid_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="bp.10" speed="12.154079" pos="166.891695" lane="east_0"/>
        <vehicle id="zp.18" speed="11.653705" pos="183.622480" lane="mid_0"/>
        <vehicle id="zp.19" speed="11.116199" pos="161.873814" lane="mid_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="bp.10" speed="11.309874" pos="178.201569" lane="east_0"/>
        <vehicle id="zp.18" speed="11.421184" pos="195.043664" lane="mid_0"/>
        <vehicle id="zp.19" speed="11.513636" pos="173.387450" lane="mid_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="bp.10" speed="11.535304" pos="189.736873" lane="east_0"/>
        <vehicle id="zp.18" speed="12.150749" pos="7.194413" lane="east_0"/>
        <vehicle id="zp.19" speed="12.303430" pos="185.690880" lane="mid_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="zp.18" speed="11.549955" pos="18.744368" lane="east_0"/>
        <vehicle id="zp.19" speed="11.730565" pos="197.421445" lane="mid_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="zp.18" speed="11.165015" pos="29.909383" lane="east_0"/>
        <vehicle id="zp.19" speed="11.871314" pos="9.292759" lane="east_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="zp.18" speed="11.088246" pos="40.997629" lane="east_0"/>
        <vehicle id="zp.19" speed="11.139006" pos="20.431764" lane="east_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="zp.18" speed="11.768919" pos="52.766548" lane="east_0"/>
        <vehicle id="zp.19" speed="10.639283" pos="31.071047" lane="east_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="zp.18" speed="11.107728" pos="63.874275" lane="east_0"/>
        <vehicle id="zp.19" speed="11.859967" pos="42.931014" lane="east_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="zp.18" speed="10.910663" pos="74.784938" lane="east_0"/>
        <vehicle id="zp.19" speed="11.156686" pos="54.087700" lane="east_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="zp.18" speed="12.054098" pos="86.839037" lane="east_0"/>
        <vehicle id="zp.19" speed="10.532872" pos="64.620572" lane="east_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="zp.18" speed="11.139666" pos="97.978702" lane="east_0"/>
        <vehicle id="zp.19" speed="12.417359" pos="77.037931" lane="east_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="zp.18" speed="11.402086" pos="109.380789" lane="east_0"/>
        <vehicle id="zp.19" speed="11.732148" pos="88.770079" lane="east_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="zp.18" speed="11.544969" pos="120.925758" lane="east_0"/>
        <vehicle id="zp.19" speed="11.933877" pos="100.703956" lane="east_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="zp.18" speed="11.622332" pos="132.548090" lane="east_0"/>
        <vehicle id="zp.19" speed="10.955235" pos="111.659191" lane="east_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="zp.18" speed="11.148960" pos="143.697051" lane="east_0"/>
        <vehicle id="zp.19" speed="11.404452" pos="123.063643" lane="east_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="zp.18" speed="11.337859" pos="155.034910" lane="east_0"/>
        <vehicle id="zp.19" speed="10.894806" pos="133.958449" lane="east_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="zp.18" speed="11.122471" pos="166.157381" lane="east_0"/>
        <vehicle id="zp.19" speed="11.806873" pos="145.765322" lane="east_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="zp.18" speed="10.994933" pos="177.152313" lane="east_0"/>
        <vehicle id="zp.19" speed="11.534717" pos="157.300039" lane="east_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="zp.18" speed="11.366586" pos="188.518900" lane="east_0"/>
        <vehicle id="zp.19" speed="11.428138" pos="168.728178" lane="east_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="zp.18" speed="10.894427" pos="199.413327" lane="east_0"/>
        <vehicle id="zp.19" speed="11.218534" pos="179.946712" lane="east_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="zp.19" speed="10.484597" pos="190.431309" lane="east_0"/>
    </timestep>
    <timestep time="208.000"/>
    <timestep time="209.000"/>
    <timestep time="210.000"/>
    <timestep time="211.000"/>
    <timestep time="212.000"/>
    <timestep time="213.000"/>
    <timestep time="214.000"/>
    <timestep time="215.000"/>
    <timestep time="216.000"/>
    <timestep time="217.000"/>
    <timestep time="218.000"/>
    <timestep time="219.000"/>
    <timestep time="220.000"/>
    <timestep time="221.000"/>
    <timestep time="222.000"/>
    <timestep time="223.000"/>
    <timestep time="224.000"/>
    <timestep time="225.000"/>
    <timestep time="226.000"/>
    <timestep time="227.000"/>
    <timestep time="228.000"/>
    <timestep time="229.000"/>
    <timestep time="230.000"/>
    <timestep time="231.000"/>
    <timestep time="232.000"/>
    <timestep time="233.000"/>
    <timestep time="234.000"/>
    <timestep time="235.000"/>
    <timestep time="236.000"/>
    <timestep time="237.000"/>
    <timestep time="238.000"/>
    <timestep time="239.000"/>
    <timestep time="240.000"/>
    <timestep time="241.000"/>
    <timestep time="242.000"/>
    <timestep time="243.000"/>
    <timestep time="244.000"/>
    <timestep time="245.000"/>
    <timestep time="246.000"/>
    <timestep time="247.000"/>
    <timestep time="248.000"/>
    <timestep time="249.000"/>
</fcd-export>
