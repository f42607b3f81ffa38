<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000"/>
    <timestep time="1.000"/>
    <timestep time="2.000"/>
    <timestep time="3.000"/>
    <timestep time="4.000"/>
    <timestep time="5.000"/>
    <timestep time="6.000"/>
    <timestep time="7.000"/>
    <timestep time="8.000"/>
    <timestep time="9.000"/>
    <timestep time="10.000"/>
    <timestep time="11.000">
        <vehicle id="f.0" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="f.0" speed="2.113098" pos="7.213098" lane="e_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="f.0" speed="3.677592" pos="10.890690" lane="e_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="f.0" speed="5.041663" pos="15.932353" lane="e_0"/>
        <vehicle id="f.1" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="f.0" speed="7.403198" pos="23.335551" lane="e_0"/>
        <vehicle id="f.1" speed="1.648408" pos="6.748408" lane="e_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="f.0" speed="8.989600" pos="32.325151" lane="e_0"/>
        <vehicle id="f.1" speed="3.470152" pos="10.218560" lane="e_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="f.0" speed="10.813695" pos="43.138846" lane="e_0"/>
        <vehicle id="f.1" speed="5.867328" pos="16.085887" lane="e_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="f.0" speed="12.592304" pos="55.731150" lane="e_0"/>
        <vehicle id="f.1" speed="8.264535" pos="24.350422" lane="e_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="f.0" speed="13.041920" pos="68.773070" lane="e_0"/>
        <vehicle id="f.1" speed="10.789026" pos="35.139448" lane="e_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="f.0" speed="12.574863" pos="81.347933" lane="e_0"/>
        <vehicle id="f.1" speed="12.262997" pos="47.402445" lane="e_0"/>
        <vehicle id="f.2" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="f.0" speed="12.738066" pos="94.085999" lane="e_0"/>
        <vehicle id="f.1" speed="14.081548" pos="61.483993" lane="e_0"/>
        <vehicle id="f.2" speed="2.414273" pos="7.514273" lane="e_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="f.0" speed="12.251393" pos="106.337392" lane="e_0"/>
        <vehicle id="f.1" speed="14.045314" pos="75.529307" lane="e_0"/>
        <vehicle id="f.2" speed="4.987513" pos="12.501786" lane="e_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="f.0" speed="13.098552" pos="119.435944" lane="e_0"/>
        <vehicle id="f.1" speed="13.630586" pos="89.159893" lane="e_0"/>
        <vehicle id="f.2" speed="6.648915" pos="19.150701" lane="e_0"/>
        <vehicle id="f.3" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="f.0" speed="12.089712" pos="131.525655" lane="e_0"/>
        <vehicle id="f.1" speed="13.671350" pos="102.831243" lane="e_0"/>
        <vehicle id="f.2" speed="8.972874" pos="28.123575" lane="e_0"/>
        <vehicle id="f.3" speed="2.598988" pos="7.698988" lane="e_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="f.0" speed="12.935515" pos="144.461170" lane="e_0"/>
        <vehicle id="f.1" speed="13.428334" pos="116.259577" lane="e_0"/>
        <vehicle id="f.2" speed="11.334448" pos="39.458024" lane="e_0"/>
        <vehicle id="f.3" speed="4.396262" pos="12.095249" lane="e_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="f.0" speed="12.776372" pos="157.237542" lane="e_0"/>
        <vehicle id="f.1" speed="14.096320" pos="130.355897" lane="e_0"/>
        <vehicle id="f.2" speed="13.252265" pos="52.710288" lane="e_0"/>
        <vehicle id="f.3" speed="6.987075" pos="19.082325" lane="e_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="f.0" speed="12.610358" pos="169.847900" lane="e_0"/>
        <vehicle id="f.1" speed="14.578366" pos="144.934263" lane="e_0"/>
        <vehicle id="f.2" speed="15.473667" pos="68.183955" lane="e_0"/>
        <vehicle id="f.3" speed="8.904868" pos="27.987193" lane="e_0"/>
        <vehicle id="f.4" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="f.0" speed="12.376478" pos="182.224379" lane="e_0"/>
        <vehicle id="f.1" speed="13.513519" pos="158.447782" lane="e_0"/>
        <vehicle id="f.2" speed="15.956060" pos="84.140015" lane="e_0"/>
        <vehicle id="f.3" speed="11.444203" pos="39.431396" lane="e_0"/>
        <vehicle id="f.4" speed="2.220212" pos="7.320212" lane="e_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="f.0" speed="11.906005" pos="194.130383" lane="e_0"/>
        <vehicle id="f.1" speed="13.155868" pos="171.603650" lane="e_0"/>
        <vehicle id="f.2" speed="15.834799" pos="99.974815" lane="e_0"/>
        <vehicle id="f.3" speed="11.646977" pos="51.078373" lane="e_0"/>
        <vehicle id="f.4" speed="4.702424" pos="12.022636" lane="e_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="f.0" speed="12.151158" pos="206.281542" lane="e_0"/>
        <vehicle id="f.1" speed="12.142012" pos="183.745663" lane="e_0"/>
        <vehicle id="f.2" speed="15.877826" pos="115.852641" lane="e_0"/>
        <vehicle id="f.3" speed="11.742667" pos="62.821041" lane="e_0"/>
        <vehicle id="f.4" speed="6.633919" pos="18.656554" lane="e_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="f.0" speed="11.893687" pos="218.175229" lane="e_0"/>
        <vehicle id="f.1" speed="12.342260" pos="196.087922" lane="e_0"/>
        <vehicle id="f.2" speed="15.530610" pos="131.383251" lane="e_0"/>
        <vehicle id="f.3" speed="12.179482" pos="75.000523" lane="e_0"/>
        <vehicle id="f.4" speed="8.115996" pos="26.772551" lane="e_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="f.0" speed="12.382079" pos="230.557307" lane="e_0"/>
        <vehicle id="f.1" speed="11.906827" pos="207.994749" lane="e_0"/>
        <vehicle id="f.2" speed="15.915721" pos="147.298971" lane="e_0"/>
        <vehicle id="f.3" speed="11.654219" pos="86.654742" lane="e_0"/>
        <vehicle id="f.4" speed="10.631429" pos="37.403980" lane="e_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="f.0" speed="13.154643" pos="243.711950" lane="e_0"/>
        <vehicle id="f.1" speed="12.041687" pos="220.036436" lane="e_0"/>
        <vehicle id="f.2" speed="14.912540" pos="162.211511" lane="e_0"/>
        <vehicle id="f.3" speed="10.984546" pos="97.639288" lane="e_0"/>
        <vehicle id="f.4" speed="12.202093" pos="49.606073" lane="e_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="f.0" speed="12.120970" pos="255.832920" lane="e_0"/>
        <vehicle id="f.1" speed="13.494908" pos="233.531345" lane="e_0"/>
        <vehicle id="f.2" speed="15.741404" pos="177.952915" lane="e_0"/>
        <vehicle id="f.3" speed="12.219112" pos="109.858400" lane="e_0"/>
        <vehicle id="f.4" speed="12.807394" pos="62.413467" lane="e_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="f.0" speed="12.871725" pos="268.704645" lane="e_0"/>
        <vehicle id="f.1" speed="12.124669" pos="245.656014" lane="e_0"/>
        <vehicle id="f.2" speed="15.824069" pos="193.776984" lane="e_0"/>
        <vehicle id="f.3" speed="11.667670" pos="121.526070" lane="e_0"/>
        <vehicle id="f.4" speed="12.046125" pos="74.459593" lane="e_0"/>
        <vehicle id="f.5" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="f.0" speed="13.013237" pos="281.717883" lane="e_0"/>
        <vehicle id="f.1" speed="12.904775" pos="258.560789" lane="e_0"/>
        <vehicle id="f.2" speed="15.493672" pos="209.270656" lane="e_0"/>
        <vehicle id="f.3" speed="11.156715" pos="132.682785" lane="e_0"/>
        <vehicle id="f.4" speed="12.889663" pos="87.349256" lane="e_0"/>
        <vehicle id="f.5" speed="2.374626" pos="7.474626" lane="e_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="f.0" speed="11.989770" pos="293.707653" lane="e_0"/>
        <vehicle id="f.1" speed="13.287263" pos="271.848052" lane="e_0"/>
        <vehicle id="f.2" speed="15.800988" pos="225.071644" lane="e_0"/>
        <vehicle id="f.3" speed="12.002961" pos="144.685746" lane="e_0"/>
        <vehicle id="f.4" speed="12.073089" pos="99.422345" lane="e_0"/>
        <vehicle id="f.5" speed="3.992656" pos="11.467282" lane="e_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="f.0" speed="12.766663" pos="306.474316" lane="e_0"/>
        <vehicle id="f.1" speed="12.226678" pos="284.074730" lane="e_0"/>
        <vehicle id="f.2" speed="15.461314" pos="240.532958" lane="e_0"/>
        <vehicle id="f.3" speed="11.969544" pos="156.655289" lane="e_0"/>
        <vehicle id="f.4" speed="12.223645" pos="111.645989" lane="e_0"/>
        <vehicle id="f.5" speed="5.854646" pos="17.321928" lane="e_0"/>
        <vehicle id="f.6" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="f.0" speed="12.931576" pos="319.405892" lane="e_0"/>
        <vehicle id="f.1" speed="13.436596" pos="297.511326" lane="e_0"/>
        <vehicle id="f.2" speed="14.876942" pos="255.409900" lane="e_0"/>
        <vehicle id="f.3" speed="11.144898" pos="167.800187" lane="e_0"/>
        <vehicle id="f.4" speed="11.926695" pos="123.572685" lane="e_0"/>
        <vehicle id="f.5" speed="7.869965" pos="25.191893" lane="e_0"/>
        <vehicle id="f.6" speed="1.378651" pos="6.478651" lane="e_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="f.0" speed="12.658192" pos="332.064084" lane="e_0"/>
        <vehicle id="f.1" speed="12.255630" pos="309.766957" lane="e_0"/>
        <vehicle id="f.2" speed="14.932745" pos="270.342645" lane="e_0"/>
        <vehicle id="f.3" speed="11.462598" pos="179.262785" lane="e_0"/>
        <vehicle id="f.4" speed="11.988914" pos="135.561599" lane="e_0"/>
        <vehicle id="f.5" speed="9.271529" pos="34.463422" lane="e_0"/>
        <vehicle id="f.6" speed="3.554148" pos="10.032800" lane="e_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="f.0" speed="13.056847" pos="345.120930" lane="e_0"/>
        <vehicle id="f.1" speed="12.629260" pos="322.396216" lane="e_0"/>
        <vehicle id="f.2" speed="15.882624" pos="286.225270" lane="e_0"/>
        <vehicle id="f.3" speed="11.562783" pos="190.825569" lane="e_0"/>
        <vehicle id="f.4" speed="12.875573" pos="148.437172" lane="e_0"/>
        <vehicle id="f.5" speed="10.622005" pos="45.085427" lane="e_0"/>
        <vehicle id="f.6" speed="5.731219" pos="15.764019" lane="e_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="f.0" speed="12.073993" pos="357.194923" lane="e_0"/>
        <vehicle id="f.1" speed="13.204071" pos="335.600288" lane="e_0"/>
        <vehicle id="f.2" speed="15.165886" pos="301.391155" lane="e_0"/>
        <vehicle id="f.3" speed="11.887114" pos="202.712683" lane="e_0"/>
        <vehicle id="f.4" speed="12.232768" pos="160.669940" lane="e_0"/>
        <vehicle id="f.5" speed="12.144646" pos="57.230074" lane="e_0"/>
        <vehicle id="f.6" speed="7.568442" pos="23.332461" lane="e_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="f.0" speed="12.708108" pos="369.903031" lane="e_0"/>
        <vehicle id="f.1" speed="11.492375" pos="347.092663" lane="e_0"/>
        <vehicle id="f.2" speed="15.772187" pos="317.163343" lane="e_0"/>
        <vehicle id="f.3" speed="11.450723" pos="214.163406" lane="e_0"/>
        <vehicle id="f.4" speed="12.228863" pos="172.898803" lane="e_0"/>
        <vehicle id="f.5" speed="14.385847" pos="71.615921" lane="e_0"/>
        <vehicle id="f.6" speed="9.985241" pos="33.317702" lane="e_0"/>
        <vehicle id="f.7" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="f.0" speed="12.786731" pos="382.689762" lane="e_0"/>
        <vehicle id="f.1" speed="12.513540" pos="359.606203" lane="e_0"/>
        <vehicle id="f.2" speed="14.513421" pos="331.676763" lane="e_0"/>
        <vehicle id="f.3" speed="12.142952" pos="226.306359" lane="e_0"/>
        <vehicle id="f.4" speed="12.914041" pos="185.812844" lane="e_0"/>
        <vehicle id="f.5" speed="13.787697" pos="85.403618" lane="e_0"/>
        <vehicle id="f.6" speed="12.034819" pos="45.352521" lane="e_0"/>
        <vehicle id="f.7" speed="1.596082" pos="6.696082" lane="e_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="f.0" speed="12.658541" pos="395.348303" lane="e_0"/>
        <vehicle id="f.1" speed="13.405675" pos="373.011878" lane="e_0"/>
        <vehicle id="f.2" speed="14.357345" pos="346.034108" lane="e_0"/>
        <vehicle id="f.3" speed="12.232689" pos="238.539048" lane="e_0"/>
        <vehicle id="f.4" speed="12.916064" pos="198.728908" lane="e_0"/>
        <vehicle id="f.5" speed="14.010550" pos="99.414168" lane="e_0"/>
        <vehicle id="f.6" speed="14.044038" pos="59.396559" lane="e_0"/>
        <vehicle id="f.7" speed="3.277167" pos="9.973249" lane="e_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="f.0" speed="12.247142" pos="407.595446" lane="e_0"/>
        <vehicle id="f.1" speed="12.436460" pos="385.448338" lane="e_0"/>
        <vehicle id="f.2" speed="13.919802" pos="359.953910" lane="e_0"/>
        <vehicle id="f.3" speed="11.237217" pos="249.776264" lane="e_0"/>
        <vehicle id="f.4" speed="12.146620" pos="210.875528" lane="e_0"/>
        <vehicle id="f.5" speed="14.974392" pos="114.388560" lane="e_0"/>
        <vehicle id="f.6" speed="13.098342" pos="72.494901" lane="e_0"/>
        <vehicle id="f.7" speed="5.411162" pos="15.384411" lane="e_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="f.0" speed="12.325487" pos="419.920933" lane="e_0"/>
        <vehicle id="f.1" speed="12.896168" pos="398.344506" lane="e_0"/>
        <vehicle id="f.2" speed="12.902139" pos="372.856049" lane="e_0"/>
        <vehicle id="f.3" speed="11.117834" pos="260.894098" lane="e_0"/>
        <vehicle id="f.4" speed="11.829318" pos="222.704846" lane="e_0"/>
        <vehicle id="f.5" speed="14.260362" pos="128.648923" lane="e_0"/>
        <vehicle id="f.6" speed="13.718247" pos="86.213148" lane="e_0"/>
        <vehicle id="f.7" speed="7.580994" pos="22.965405" lane="e_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="f.0" speed="13.047854" pos="432.968787" lane="e_0"/>
        <vehicle id="f.1" speed="12.826174" pos="411.170680" lane="e_0"/>
        <vehicle id="f.2" speed="13.837884" pos="386.693934" lane="e_0"/>
        <vehicle id="f.3" speed="11.835591" pos="272.729689" lane="e_0"/>
        <vehicle id="f.4" speed="12.064874" pos="234.769720" lane="e_0"/>
        <vehicle id="f.5" speed="14.647912" pos="143.296834" lane="e_0"/>
        <vehicle id="f.6" speed="13.436834" pos="99.649982" lane="e_0"/>
        <vehicle id="f.7" speed="9.232506" pos="32.197912" lane="e_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="f.0" speed="12.403200" pos="445.371986" lane="e_0"/>
        <vehicle id="f.1" speed="12.635447" pos="423.806127" lane="e_0"/>
        <vehicle id="f.2" speed="13.674885" pos="400.368819" lane="e_0"/>
        <vehicle id="f.3" speed="11.086491" pos="283.816180" lane="e_0"/>
        <vehicle id="f.4" speed="12.204752" pos="246.974472" lane="e_0"/>
        <vehicle id="f.5" speed="14.456771" pos="157.753605" lane="e_0"/>
        <vehicle id="f.6" speed="13.804728" pos="113.454710" lane="e_0"/>
        <vehicle id="f.7" speed="11.677034" pos="43.874945" lane="e_0"/>
        <vehicle id="f.8" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="f.0" speed="11.908661" pos="457.280648" lane="e_0"/>
        <vehicle id="f.1" speed="12.029868" pos="435.835995" lane="e_0"/>
        <vehicle id="f.2" speed="12.573212" pos="412.942031" lane="e_0"/>
        <vehicle id="f.3" speed="11.250847" pos="295.067028" lane="e_0"/>
        <vehicle id="f.4" speed="11.996120" pos="258.970591" lane="e_0"/>
        <vehicle id="f.5" speed="14.340990" pos="172.094595" lane="e_0"/>
        <vehicle id="f.6" speed="13.995753" pos="127.450463" lane="e_0"/>
        <vehicle id="f.7" speed="13.274776" pos="57.149722" lane="e_0"/>
        <vehicle id="f.8" speed="2.267111" pos="7.367111" lane="e_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="f.0" speed="12.529953" pos="469.810600" lane="e_0"/>
        <vehicle id="f.1" speed="12.534428" pos="448.370423" lane="e_0"/>
        <vehicle id="f.2" speed="12.471347" pos="425.413379" lane="e_0"/>
        <vehicle id="f.3" speed="11.316006" pos="306.383034" lane="e_0"/>
        <vehicle id="f.4" speed="12.378565" pos="271.349156" lane="e_0"/>
        <vehicle id="f.5" speed="14.926492" pos="187.021086" lane="e_0"/>
        <vehicle id="f.6" speed="14.269488" pos="141.719951" lane="e_0"/>
        <vehicle id="f.7" speed="15.153732" pos="72.303453" lane="e_0"/>
        <vehicle id="f.8" speed="4.726852" pos="12.093964" lane="e_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="f.0" speed="12.909652" pos="482.720253" lane="e_0"/>
        <vehicle id="f.1" speed="12.958836" pos="461.329259" lane="e_0"/>
        <vehicle id="f.2" speed="12.341732" pos="437.755111" lane="e_0"/>
        <vehicle id="f.3" speed="11.412534" pos="317.795569" lane="e_0"/>
        <vehicle id="f.4" speed="12.316387" pos="283.665543" lane="e_0"/>
        <vehicle id="f.5" speed="14.661987" pos="201.683074" lane="e_0"/>
        <vehicle id="f.6" speed="13.570275" pos="155.290225" lane="e_0"/>
        <vehicle id="f.7" speed="15.063727" pos="87.367181" lane="e_0"/>
        <vehicle id="f.8" speed="6.422681" pos="18.516645" lane="e_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="f.0" speed="11.992051" pos="494.712303" lane="e_0"/>
        <vehicle id="f.1" speed="13.055301" pos="474.384561" lane="e_0"/>
        <vehicle id="f.2" speed="13.548625" pos="451.303737" lane="e_0"/>
        <vehicle id="f.3" speed="11.454125" pos="329.249694" lane="e_0"/>
        <vehicle id="f.4" speed="12.400870" pos="296.066413" lane="e_0"/>
        <vehicle id="f.5" speed="14.368857" pos="216.051930" lane="e_0"/>
        <vehicle id="f.6" speed="13.320317" pos="168.610542" lane="e_0"/>
        <vehicle id="f.7" speed="15.460889" pos="102.828070" lane="e_0"/>
        <vehicle id="f.8" speed="8.725244" pos="27.241889" lane="e_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="f.1" speed="12.170207" pos="486.554768" lane="e_0"/>
        <vehicle id="f.2" speed="13.019082" pos="464.322818" lane="e_0"/>
        <vehicle id="f.3" speed="11.863191" pos="341.112885" lane="e_0"/>
        <vehicle id="f.4" speed="12.031148" pos="308.097561" lane="e_0"/>
        <vehicle id="f.5" speed="14.861062" pos="230.912993" lane="e_0"/>
        <vehicle id="f.6" speed="13.157925" pos="181.768467" lane="e_0"/>
        <vehicle id="f.7" speed="14.516262" pos="117.344332" lane="e_0"/>
        <vehicle id="f.8" speed="10.513584" pos="37.755472" lane="e_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="f.2" speed="12.639464" pos="476.962283" lane="e_0"/>
        <vehicle id="f.3" speed="11.416443" pos="352.529328" lane="e_0"/>
        <vehicle id="f.4" speed="12.797225" pos="320.894786" lane="e_0"/>
        <vehicle id="f.5" speed="13.937751" pos="244.850744" lane="e_0"/>
        <vehicle id="f.6" speed="13.709038" pos="195.477505" lane="e_0"/>
        <vehicle id="f.7" speed="14.680095" pos="132.024427" lane="e_0"/>
        <vehicle id="f.8" speed="11.973952" pos="49.729425" lane="e_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="f.2" speed="14.996923" pos="491.959206" lane="e_0"/>
        <vehicle id="f.3" speed="11.698405" pos="364.227733" lane="e_0"/>
        <vehicle id="f.4" speed="11.774041" pos="332.668827" lane="e_0"/>
        <vehicle id="f.5" speed="13.922386" pos="258.773129" lane="e_0"/>
        <vehicle id="f.6" speed="13.601388" pos="209.078893" lane="e_0"/>
        <vehicle id="f.7" speed="15.303220" pos="147.327648" lane="e_0"/>
        <vehicle id="f.8" speed="11.208253" pos="60.937678" lane="e_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="f.3" speed="11.074949" pos="375.302683" lane="e_0"/>
        <vehicle id="f.4" speed="12.471181" pos="345.140008" lane="e_0"/>
        <vehicle id="f.5" speed="14.657245" pos="273.430375" lane="e_0"/>
        <vehicle id="f.6" speed="13.123656" pos="222.202549" lane="e_0"/>
        <vehicle id="f.7" speed="15.581802" pos="162.909449" lane="e_0"/>
        <vehicle id="f.8" speed="11.904153" pos="72.841831" lane="e_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="f.3" speed="11.943552" pos="387.246235" lane="e_0"/>
        <vehicle id="f.4" speed="12.092371" pos="357.232379" lane="e_0"/>
        <vehicle id="f.5" speed="14.515410" pos="287.945785" lane="e_0"/>
        <vehicle id="f.6" speed="14.301857" pos="236.504405" lane="e_0"/>
        <vehicle id="f.7" speed="14.661450" pos="177.570899" lane="e_0"/>
        <vehicle id="f.8" speed="11.799585" pos="84.641416" lane="e_0"/>
        <vehicle id="f.9" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="f.3" speed="11.120918" pos="398.367153" lane="e_0"/>
        <vehicle id="f.4" speed="12.538152" pos="369.770531" lane="e_0"/>
        <vehicle id="f.5" speed="15.061612" pos="303.007397" lane="e_0"/>
        <vehicle id="f.6" speed="14.088480" pos="250.592886" lane="e_0"/>
        <vehicle id="f.7" speed="15.060898" pos="192.631797" lane="e_0"/>
        <vehicle id="f.8" speed="11.563609" pos="96.205025" lane="e_0"/>
        <vehicle id="f.9" speed="2.057366" pos="7.157366" lane="e_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="f.3" speed="11.609589" pos="409.976742" lane="e_0"/>
        <vehicle id="f.4" speed="12.645628" pos="382.416159" lane="e_0"/>
        <vehicle id="f.5" speed="14.170483" pos="317.177880" lane="e_0"/>
        <vehicle id="f.6" speed="14.146708" pos="264.739594" lane="e_0"/>
        <vehicle id="f.7" speed="15.374633" pos="208.006430" lane="e_0"/>
        <vehicle id="f.8" speed="11.819025" pos="108.024050" lane="e_0"/>
        <vehicle id="f.9" speed="4.340003" pos="11.497368" lane="e_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="f.3" speed="11.014085" pos="420.990828" lane="e_0"/>
        <vehicle id="f.4" speed="12.715590" pos="395.131749" lane="e_0"/>
        <vehicle id="f.5" speed="14.650486" pos="331.828366" lane="e_0"/>
        <vehicle id="f.6" speed="14.018140" pos="278.757733" lane="e_0"/>
        <vehicle id="f.7" speed="15.050441" pos="223.056871" lane="e_0"/>
        <vehicle id="f.8" speed="11.532392" pos="119.556443" lane="e_0"/>
        <vehicle id="f.9" speed="6.026078" pos="17.523446" lane="e_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="f.3" speed="11.714881" pos="432.705709" lane="e_0"/>
        <vehicle id="f.4" speed="12.461650" pos="407.593398" lane="e_0"/>
        <vehicle id="f.5" speed="14.986290" pos="346.814656" lane="e_0"/>
        <vehicle id="f.6" speed="13.039216" pos="291.796950" lane="e_0"/>
        <vehicle id="f.7" speed="15.394779" pos="238.451650" lane="e_0"/>
        <vehicle id="f.8" speed="11.006744" pos="130.563186" lane="e_0"/>
        <vehicle id="f.9" speed="8.305139" pos="25.828585" lane="e_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="f.3" speed="11.912551" pos="444.618260" lane="e_0"/>
        <vehicle id="f.4" speed="12.029172" pos="419.622571" lane="e_0"/>
        <vehicle id="f.5" speed="14.424227" pos="361.238883" lane="e_0"/>
        <vehicle id="f.6" speed="13.376581" pos="305.173531" lane="e_0"/>
        <vehicle id="f.7" speed="15.333727" pos="253.785377" lane="e_0"/>
        <vehicle id="f.8" speed="12.065412" pos="142.628598" lane="e_0"/>
        <vehicle id="f.9" speed="10.534846" pos="36.363431" lane="e_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="f.10" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.3" speed="10.942805" pos="455.561065" lane="e_0"/>
        <vehicle id="f.4" speed="12.886415" pos="432.508986" lane="e_0"/>
        <vehicle id="f.5" speed="14.723835" pos="375.962718" lane="e_0"/>
        <vehicle id="f.6" speed="13.510099" pos="318.683630" lane="e_0"/>
        <vehicle id="f.7" speed="14.455270" pos="268.240646" lane="e_0"/>
        <vehicle id="f.8" speed="11.604442" pos="154.233040" lane="e_0"/>
        <vehicle id="f.9" speed="11.201313" pos="47.564744" lane="e_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="f.10" speed="1.715083" pos="6.815083" lane="e_0"/>
        <vehicle id="f.3" speed="12.172946" pos="467.734010" lane="e_0"/>
        <vehicle id="f.4" speed="12.435931" pos="444.944916" lane="e_0"/>
        <vehicle id="f.5" speed="14.708410" pos="390.671128" lane="e_0"/>
        <vehicle id="f.6" speed="13.853940" pos="332.537571" lane="e_0"/>
        <vehicle id="f.7" speed="14.544123" pos="282.784770" lane="e_0"/>
        <vehicle id="f.8" speed="11.433268" pos="165.666309" lane="e_0"/>
        <vehicle id="f.9" speed="11.424231" pos="58.988975" lane="e_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="f.10" speed="3.544577" pos="10.359660" lane="e_0"/>
        <vehicle id="f.3" speed="12.051505" pos="479.785515" lane="e_0"/>
        <vehicle id="f.4" speed="12.244153" pos="457.189069" lane="e_0"/>
        <vehicle id="f.5" speed="14.434361" pos="405.105489" lane="e_0"/>
        <vehicle id="f.6" speed="13.720415" pos="346.257986" lane="e_0"/>
        <vehicle id="f.7" speed="14.443523" pos="297.228293" lane="e_0"/>
        <vehicle id="f.8" speed="11.539164" pos="177.205473" lane="e_0"/>
        <vehicle id="f.9" speed="11.420989" pos="70.409964" lane="e_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="f.10" speed="5.100495" pos="15.460156" lane="e_0"/>
        <vehicle id="f.11" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.3" speed="11.366092" pos="491.151607" lane="e_0"/>
        <vehicle id="f.4" speed="12.829259" pos="470.018328" lane="e_0"/>
        <vehicle id="f.5" speed="14.080545" pos="419.186034" lane="e_0"/>
        <vehicle id="f.6" speed="13.821982" pos="360.079968" lane="e_0"/>
        <vehicle id="f.7" speed="15.415940" pos="312.644233" lane="e_0"/>
        <vehicle id="f.8" speed="11.943117" pos="189.148590" lane="e_0"/>
        <vehicle id="f.9" speed="10.788980" pos="81.198944" lane="e_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="f.10" speed="6.639134" pos="22.099290" lane="e_0"/>
        <vehicle id="f.11" speed="2.482623" pos="7.582623" lane="e_0"/>
        <vehicle id="f.4" speed="11.510097" pos="481.528425" lane="e_0"/>
        <vehicle id="f.5" speed="14.248652" pos="433.434686" lane="e_0"/>
        <vehicle id="f.6" speed="13.024083" pos="373.104051" lane="e_0"/>
        <vehicle id="f.7" speed="14.901280" pos="327.545514" lane="e_0"/>
        <vehicle id="f.8" speed="11.739453" pos="200.888043" lane="e_0"/>
        <vehicle id="f.9" speed="11.039154" pos="92.238098" lane="e_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="f.10" speed="8.334577" pos="30.433867" lane="e_0"/>
        <vehicle id="f.11" speed="5.029616" pos="12.612239" lane="e_0"/>
        <vehicle id="f.4" speed="11.896519" pos="493.424944" lane="e_0"/>
        <vehicle id="f.5" speed="13.984757" pos="447.419443" lane="e_0"/>
        <vehicle id="f.6" speed="14.106600" pos="387.210651" lane="e_0"/>
        <vehicle id="f.7" speed="15.307855" pos="342.853369" lane="e_0"/>
        <vehicle id="f.8" speed="11.597267" pos="212.485309" lane="e_0"/>
        <vehicle id="f.9" speed="11.493187" pos="103.731285" lane="e_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="f.10" speed="10.010083" pos="40.443950" lane="e_0"/>
        <vehicle id="f.11" speed="6.963895" pos="19.576134" lane="e_0"/>
        <vehicle id="f.5" speed="14.302489" pos="461.721932" lane="e_0"/>
        <vehicle id="f.6" speed="13.878786" pos="401.089437" lane="e_0"/>
        <vehicle id="f.7" speed="14.844035" pos="357.697404" lane="e_0"/>
        <vehicle id="f.8" speed="11.971612" pos="224.456921" lane="e_0"/>
        <vehicle id="f.9" speed="11.714097" pos="115.445381" lane="e_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="f.10" speed="12.383407" pos="52.827357" lane="e_0"/>
        <vehicle id="f.11" speed="8.341214" pos="27.917348" lane="e_0"/>
        <vehicle id="f.5" speed="14.018299" pos="475.740231" lane="e_0"/>
        <vehicle id="f.6" speed="14.008088" pos="415.097526" lane="e_0"/>
        <vehicle id="f.7" speed="15.271603" pos="372.969007" lane="e_0"/>
        <vehicle id="f.8" speed="11.419200" pos="235.876121" lane="e_0"/>
        <vehicle id="f.9" speed="11.610631" pos="127.056013" lane="e_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="f.10" speed="12.816256" pos="65.643612" lane="e_0"/>
        <vehicle id="f.11" speed="10.762437" pos="38.679785" lane="e_0"/>
        <vehicle id="f.5" speed="14.172431" pos="489.912662" lane="e_0"/>
        <vehicle id="f.6" speed="13.785689" pos="428.883215" lane="e_0"/>
        <vehicle id="f.7" speed="15.222113" pos="388.191120" lane="e_0"/>
        <vehicle id="f.8" speed="11.584848" pos="247.460970" lane="e_0"/>
        <vehicle id="f.9" speed="10.517912" pos="137.573925" lane="e_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="f.10" speed="12.703177" pos="78.346790" lane="e_0"/>
        <vehicle id="f.11" speed="12.658555" pos="51.338340" lane="e_0"/>
        <vehicle id="f.12" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.6" speed="13.859147" pos="442.742362" lane="e_0"/>
        <vehicle id="f.7" speed="14.769088" pos="402.960208" lane="e_0"/>
        <vehicle id="f.8" speed="12.110409" pos="259.571379" lane="e_0"/>
        <vehicle id="f.9" speed="11.463868" pos="149.037793" lane="e_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="f.10" speed="13.047300" pos="91.394089" lane="e_0"/>
        <vehicle id="f.11" speed="13.587553" pos="64.925893" lane="e_0"/>
        <vehicle id="f.12" speed="1.537611" pos="6.637611" lane="e_0"/>
        <vehicle id="f.6" speed="13.161992" pos="455.904354" lane="e_0"/>
        <vehicle id="f.7" speed="14.820349" pos="417.780558" lane="e_0"/>
        <vehicle id="f.8" speed="11.922601" pos="271.493980" lane="e_0"/>
        <vehicle id="f.9" speed="11.438546" pos="160.476339" lane="e_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="f.10" speed="13.566201" pos="104.960291" lane="e_0"/>
        <vehicle id="f.11" speed="13.500586" pos="78.426479" lane="e_0"/>
        <vehicle id="f.12" speed="2.842481" pos="9.480092" lane="e_0"/>
        <vehicle id="f.6" speed="13.025714" pos="468.930068" lane="e_0"/>
        <vehicle id="f.7" speed="15.003108" pos="432.783666" lane="e_0"/>
        <vehicle id="f.8" speed="11.586298" pos="283.080278" lane="e_0"/>
        <vehicle id="f.9" speed="11.047115" pos="171.523454" lane="e_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="f.10" speed="12.734736" pos="117.695026" lane="e_0"/>
        <vehicle id="f.11" speed="12.667567" pos="91.094045" lane="e_0"/>
        <vehicle id="f.12" speed="4.619449" pos="14.099542" lane="e_0"/>
        <vehicle id="f.13" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.6" speed="14.181499" pos="483.111567" lane="e_0"/>
        <vehicle id="f.7" speed="14.469824" pos="447.253489" lane="e_0"/>
        <vehicle id="f.8" speed="11.091545" pos="294.171823" lane="e_0"/>
        <vehicle id="f.9" speed="11.009880" pos="182.533334" lane="e_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="f.10" speed="12.994814" pos="130.689840" lane="e_0"/>
        <vehicle id="f.11" speed="12.871252" pos="103.965297" lane="e_0"/>
        <vehicle id="f.12" speed="6.118790" pos="20.218332" lane="e_0"/>
        <vehicle id="f.13" speed="0.892233" pos="5.992233" lane="e_0"/>
        <vehicle id="f.6" speed="14.057214" pos="497.168781" lane="e_0"/>
        <vehicle id="f.7" speed="15.284130" pos="462.537620" lane="e_0"/>
        <vehicle id="f.8" speed="11.895392" pos="306.067215" lane="e_0"/>
        <vehicle id="f.9" speed="11.281689" pos="193.815022" lane="e_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="f.10" speed="12.751178" pos="143.441018" lane="e_0"/>
        <vehicle id="f.11" speed="12.980353" pos="116.945650" lane="e_0"/>
        <vehicle id="f.12" speed="7.612583" pos="27.830915" lane="e_0"/>
        <vehicle id="f.13" speed="3.382851" pos="9.375084" lane="e_0"/>
        <vehicle id="f.7" speed="14.571657" pos="477.109276" lane="e_0"/>
        <vehicle id="f.8" speed="11.732064" pos="317.799280" lane="e_0"/>
        <vehicle id="f.9" speed="10.721823" pos="204.536845" lane="e_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="f.10" speed="12.737159" pos="156.178176" lane="e_0"/>
        <vehicle id="f.11" speed="12.945309" pos="129.890959" lane="e_0"/>
        <vehicle id="f.12" speed="9.424225" pos="37.255140" lane="e_0"/>
        <vehicle id="f.13" speed="5.227958" pos="14.603043" lane="e_0"/>
        <vehicle id="f.7" speed="14.508544" pos="491.617820" lane="e_0"/>
        <vehicle id="f.8" speed="12.047808" pos="329.847087" lane="e_0"/>
        <vehicle id="f.9" speed="10.714718" pos="215.251563" lane="e_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="f.10" speed="12.683106" pos="168.861282" lane="e_0"/>
        <vehicle id="f.11" speed="12.952442" pos="142.843401" lane="e_0"/>
        <vehicle id="f.12" speed="10.055976" pos="47.311116" lane="e_0"/>
        <vehicle id="f.13" speed="7.821378" pos="22.424421" lane="e_0"/>
        <vehicle id="f.8" speed="11.773957" pos="341.621045" lane="e_0"/>
        <vehicle id="f.9" speed="11.603748" pos="226.855311" lane="e_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="f.10" speed="13.508306" pos="182.369588" lane="e_0"/>
        <vehicle id="f.11" speed="13.101640" pos="155.945041" lane="e_0"/>
        <vehicle id="f.12" speed="10.690441" pos="58.001557" lane="e_0"/>
        <vehicle id="f.13" speed="9.521915" pos="31.946336" lane="e_0"/>
        <vehicle id="f.8" speed="11.888828" pos="353.509872" lane="e_0"/>
        <vehicle id="f.9" speed="11.526611" pos="238.381922" lane="e_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="f.10" speed="12.612484" pos="194.982072" lane="e_0"/>
        <vehicle id="f.11" speed="13.523444" pos="169.468485" lane="e_0"/>
        <vehicle id="f.12" speed="11.093036" pos="69.094593" lane="e_0"/>
        <vehicle id="f.13" speed="11.196082" pos="43.142417" lane="e_0"/>
        <vehicle id="f.8" speed="11.674974" pos="365.184846" lane="e_0"/>
        <vehicle id="f.9" speed="10.888111" pos="249.270033" lane="e_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="f.10" speed="13.263217" pos="208.245289" lane="e_0"/>
        <vehicle id="f.11" speed="13.391974" pos="182.860459" lane="e_0"/>
        <vehicle id="f.12" speed="11.089269" pos="80.183863" lane="e_0"/>
        <vehicle id="f.13" speed="12.563873" pos="55.706291" lane="e_0"/>
        <vehicle id="f.8" speed="12.234427" pos="377.419273" lane="e_0"/>
        <vehicle id="f.9" speed="11.427237" pos="260.697270" lane="e_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="f.10" speed="12.937857" pos="221.183147" lane="e_0"/>
        <vehicle id="f.11" speed="12.711004" pos="195.571463" lane="e_0"/>
        <vehicle id="f.12" speed="10.384517" pos="90.568380" lane="e_0"/>
        <vehicle id="f.13" speed="12.196807" pos="67.903098" lane="e_0"/>
        <vehicle id="f.14" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.8" speed="11.781516" pos="389.200789" lane="e_0"/>
        <vehicle id="f.9" speed="10.891138" pos="271.588408" lane="e_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="f.10" speed="13.199977" pos="234.383123" lane="e_0"/>
        <vehicle id="f.11" speed="13.693217" pos="209.264680" lane="e_0"/>
        <vehicle id="f.12" speed="10.660281" pos="101.228661" lane="e_0"/>
        <vehicle id="f.13" speed="11.499742" pos="79.402839" lane="e_0"/>
        <vehicle id="f.14" speed="1.772768" pos="6.872768" lane="e_0"/>
        <vehicle id="f.8" speed="11.857446" pos="401.058235" lane="e_0"/>
        <vehicle id="f.9" speed="10.996860" pos="282.585268" lane="e_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="f.10" speed="13.588092" pos="247.971216" lane="e_0"/>
        <vehicle id="f.11" speed="13.048162" pos="222.312841" lane="e_0"/>
        <vehicle id="f.12" speed="10.056825" pos="111.285486" lane="e_0"/>
        <vehicle id="f.13" speed="10.609234" pos="90.012073" lane="e_0"/>
        <vehicle id="f.14" speed="3.861741" pos="10.734508" lane="e_0"/>
        <vehicle id="f.8" speed="11.913162" pos="412.971396" lane="e_0"/>
        <vehicle id="f.9" speed="11.410061" pos="293.995329" lane="e_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="f.10" speed="12.727351" pos="260.698566" lane="e_0"/>
        <vehicle id="f.11" speed="12.994514" pos="235.307355" lane="e_0"/>
        <vehicle id="f.12" speed="10.757026" pos="122.042512" lane="e_0"/>
        <vehicle id="f.13" speed="10.262100" pos="100.274173" lane="e_0"/>
        <vehicle id="f.14" speed="6.006639" pos="16.741147" lane="e_0"/>
        <vehicle id="f.8" speed="11.625160" pos="424.596557" lane="e_0"/>
        <vehicle id="f.9" speed="10.576000" pos="304.571329" lane="e_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="f.10" speed="13.155304" pos="273.853870" lane="e_0"/>
        <vehicle id="f.11" speed="12.945393" pos="248.252748" lane="e_0"/>
        <vehicle id="f.12" speed="10.681466" pos="132.723978" lane="e_0"/>
        <vehicle id="f.13" speed="10.803713" pos="111.077886" lane="e_0"/>
        <vehicle id="f.14" speed="8.352823" pos="25.093970" lane="e_0"/>
        <vehicle id="f.8" speed="11.604497" pos="436.201053" lane="e_0"/>
        <vehicle id="f.9" speed="10.897027" pos="315.468356" lane="e_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="f.10" speed="13.256328" pos="287.110198" lane="e_0"/>
        <vehicle id="f.11" speed="13.449990" pos="261.702738" lane="e_0"/>
        <vehicle id="f.12" speed="10.578134" pos="143.302112" lane="e_0"/>
        <vehicle id="f.13" speed="11.804397" pos="122.882283" lane="e_0"/>
        <vehicle id="f.14" speed="9.953703" pos="35.047672" lane="e_0"/>
        <vehicle id="f.8" speed="11.958684" pos="448.159738" lane="e_0"/>
        <vehicle id="f.9" speed="10.796473" pos="326.264829" lane="e_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="f.10" speed="13.675035" pos="300.785233" lane="e_0"/>
        <vehicle id="f.11" speed="12.522078" pos="274.224816" lane="e_0"/>
        <vehicle id="f.12" speed="10.099143" pos="153.401255" lane="e_0"/>
        <vehicle id="f.13" speed="10.747437" pos="133.629720" lane="e_0"/>
        <vehicle id="f.14" speed="11.313595" pos="46.361267" lane="e_0"/>
        <vehicle id="f.8" speed="11.418811" pos="459.578549" lane="e_0"/>
        <vehicle id="f.9" speed="11.678976" pos="337.943805" lane="e_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="f.10" speed="12.756737" pos="313.541970" lane="e_0"/>
        <vehicle id="f.11" speed="13.333788" pos="287.558604" lane="e_0"/>
        <vehicle id="f.12" speed="10.349705" pos="163.750959" lane="e_0"/>
        <vehicle id="f.13" speed="10.802846" pos="144.432567" lane="e_0"/>
        <vehicle id="f.14" speed="11.759269" pos="58.120536" lane="e_0"/>
        <vehicle id="f.8" speed="11.894497" pos="471.473045" lane="e_0"/>
        <vehicle id="f.9" speed="10.546337" pos="348.490143" lane="e_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="f.10" speed="13.348640" pos="326.890609" lane="e_0"/>
        <vehicle id="f.11" speed="13.096400" pos="300.655003" lane="e_0"/>
        <vehicle id="f.12" speed="10.065088" pos="173.816047" lane="e_0"/>
        <vehicle id="f.13" speed="10.094954" pos="154.527520" lane="e_0"/>
        <vehicle id="f.14" speed="11.745556" pos="69.866092" lane="e_0"/>
        <vehicle id="f.8" speed="11.051111" pos="482.524156" lane="e_0"/>
        <vehicle id="f.9" speed="11.305686" pos="359.795828" lane="e_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="f.10" speed="13.807329" pos="340.697938" lane="e_0"/>
        <vehicle id="f.11" speed="13.432210" pos="314.087214" lane="e_0"/>
        <vehicle id="f.12" speed="10.924333" pos="184.740380" lane="e_0"/>
        <vehicle id="f.13" speed="10.138607" pos="164.666127" lane="e_0"/>
        <vehicle id="f.14" speed="12.750078" pos="82.616170" lane="e_0"/>
        <vehicle id="f.8" speed="10.983494" pos="493.507650" lane="e_0"/>
        <vehicle id="f.9" speed="10.626749" pos="370.422577" lane="e_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="f.10" speed="13.493280" pos="354.191219" lane="e_0"/>
        <vehicle id="f.11" speed="13.184130" pos="327.271344" lane="e_0"/>
        <vehicle id="f.12" speed="11.101398" pos="195.841778" lane="e_0"/>
        <vehicle id="f.13" speed="10.989480" pos="175.655607" lane="e_0"/>
        <vehicle id="f.14" speed="12.274420" pos="94.890590" lane="e_0"/>
        <vehicle id="f.9" speed="11.386644" pos="381.809221" lane="e_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="f.10" speed="12.688278" pos="366.879497" lane="e_0"/>
        <vehicle id="f.11" speed="12.717517" pos="339.988861" lane="e_0"/>
        <vehicle id="f.12" speed="10.416900" pos="206.258678" lane="e_0"/>
        <vehicle id="f.13" speed="10.420301" pos="186.075908" lane="e_0"/>
        <vehicle id="f.14" speed="12.257182" pos="107.147773" lane="e_0"/>
        <vehicle id="f.9" speed="11.222562" pos="393.031783" lane="e_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="f.10" speed="13.522773" pos="380.402270" lane="e_0"/>
        <vehicle id="f.11" speed="13.543400" pos="353.532261" lane="e_0"/>
        <vehicle id="f.12" speed="10.522230" pos="216.780908" lane="e_0"/>
        <vehicle id="f.13" speed="10.299370" pos="196.375278" lane="e_0"/>
        <vehicle id="f.14" speed="11.711192" pos="118.858965" lane="e_0"/>
        <vehicle id="f.9" speed="11.644120" pos="404.675903" lane="e_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="f.10" speed="13.171515" pos="393.573785" lane="e_0"/>
        <vehicle id="f.11" speed="13.484581" pos="367.016842" lane="e_0"/>
        <vehicle id="f.12" speed="10.647910" pos="227.428819" lane="e_0"/>
        <vehicle id="f.13" speed="10.932485" pos="207.307764" lane="e_0"/>
        <vehicle id="f.14" speed="11.857677" pos="130.716642" lane="e_0"/>
        <vehicle id="f.9" speed="11.269420" pos="415.945323" lane="e_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="f.10" speed="11.506794" pos="405.080578" lane="e_0"/>
        <vehicle id="f.11" speed="12.711723" pos="379.728565" lane="e_0"/>
        <vehicle id="f.12" speed="10.415619" pos="237.844437" lane="e_0"/>
        <vehicle id="f.13" speed="11.127684" pos="218.435448" lane="e_0"/>
        <vehicle id="f.14" speed="12.085033" pos="142.801674" lane="e_0"/>
        <vehicle id="f.9" speed="11.316345" pos="427.261668" lane="e_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="f.10" speed="11.970255" pos="417.050833" lane="e_0"/>
        <vehicle id="f.11" speed="12.872484" pos="392.601049" lane="e_0"/>
        <vehicle id="f.12" speed="10.940070" pos="248.784507" lane="e_0"/>
        <vehicle id="f.13" speed="10.527612" pos="228.963060" lane="e_0"/>
        <vehicle id="f.14" speed="11.946092" pos="154.747767" lane="e_0"/>
        <vehicle id="f.15" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.9" speed="10.814077" pos="438.075745" lane="e_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="f.10" speed="10.664208" pos="427.715041" lane="e_0"/>
        <vehicle id="f.11" speed="13.264254" pos="405.865304" lane="e_0"/>
        <vehicle id="f.12" speed="10.194545" pos="258.979052" lane="e_0"/>
        <vehicle id="f.13" speed="10.605227" pos="239.568287" lane="e_0"/>
        <vehicle id="f.14" speed="11.811049" pos="166.558816" lane="e_0"/>
        <vehicle id="f.15" speed="2.493928" pos="7.593928" lane="e_0"/>
        <vehicle id="f.9" speed="11.189946" pos="449.265690" lane="e_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="f.10" speed="12.136440" pos="439.851481" lane="e_0"/>
        <vehicle id="f.11" speed="11.240413" pos="417.105716" lane="e_0"/>
        <vehicle id="f.12" speed="10.505476" pos="269.484528" lane="e_0"/>
        <vehicle id="f.13" speed="9.728501" pos="249.296788" lane="e_0"/>
        <vehicle id="f.14" speed="12.745706" pos="179.304522" lane="e_0"/>
        <vehicle id="f.15" speed="4.248974" pos="11.842902" lane="e_0"/>
        <vehicle id="f.9" speed="11.070916" pos="460.336606" lane="e_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="f.10" speed="10.796095" pos="450.647576" lane="e_0"/>
        <vehicle id="f.11" speed="12.656729" pos="429.762446" lane="e_0"/>
        <vehicle id="f.12" speed="10.287209" pos="279.771736" lane="e_0"/>
        <vehicle id="f.13" speed="11.166565" pos="260.463353" lane="e_0"/>
        <vehicle id="f.14" speed="11.841255" pos="191.145777" lane="e_0"/>
        <vehicle id="f.15" speed="5.696372" pos="17.539274" lane="e_0"/>
        <vehicle id="f.9" speed="11.643438" pos="471.980044" lane="e_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="f.10" speed="12.336879" pos="462.984456" lane="e_0"/>
        <vehicle id="f.11" speed="11.170516" pos="440.932962" lane="e_0"/>
        <vehicle id="f.12" speed="10.569215" pos="290.340951" lane="e_0"/>
        <vehicle id="f.13" speed="10.671757" pos="271.135110" lane="e_0"/>
        <vehicle id="f.14" speed="12.428246" pos="203.574023" lane="e_0"/>
        <vehicle id="f.15" speed="7.544608" pos="25.083882" lane="e_0"/>
        <vehicle id="f.9" speed="11.296267" pos="483.276311" lane="e_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="f.10" speed="11.747738" pos="474.732194" lane="e_0"/>
        <vehicle id="f.11" speed="12.648152" pos="453.581114" lane="e_0"/>
        <vehicle id="f.12" speed="10.716462" pos="301.057413" lane="e_0"/>
        <vehicle id="f.13" speed="10.746203" pos="281.881313" lane="e_0"/>
        <vehicle id="f.14" speed="12.292824" pos="215.866847" lane="e_0"/>
        <vehicle id="f.15" speed="8.868215" pos="33.952097" lane="e_0"/>
        <vehicle id="f.9" speed="10.862027" pos="494.138338" lane="e_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="f.10" speed="10.119119" pos="484.851313" lane="e_0"/>
        <vehicle id="f.11" speed="11.613769" pos="465.194883" lane="e_0"/>
        <vehicle id="f.12" speed="10.203213" pos="311.260626" lane="e_0"/>
        <vehicle id="f.13" speed="10.996357" pos="292.877670" lane="e_0"/>
        <vehicle id="f.14" speed="12.672935" pos="228.539782" lane="e_0"/>
        <vehicle id="f.15" speed="11.419662" pos="45.371759" lane="e_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="f.10" speed="12.668634" pos="497.519947" lane="e_0"/>
        <vehicle id="f.11" speed="9.728509" pos="474.923392" lane="e_0"/>
        <vehicle id="f.12" speed="10.927494" pos="322.188119" lane="e_0"/>
        <vehicle id="f.13" speed="9.961213" pos="302.838883" lane="e_0"/>
        <vehicle id="f.14" speed="12.300055" pos="240.839837" lane="e_0"/>
        <vehicle id="f.15" speed="13.594255" pos="58.966014" lane="e_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="f.11" speed="11.649593" pos="486.572985" lane="e_0"/>
        <vehicle id="f.12" speed="10.245509" pos="332.433629" lane="e_0"/>
        <vehicle id="f.13" speed="10.233416" pos="313.072299" lane="e_0"/>
        <vehicle id="f.14" speed="12.645256" pos="253.485093" lane="e_0"/>
        <vehicle id="f.15" speed="13.478867" pos="72.444881" lane="e_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="f.11" speed="12.560167" pos="499.133151" lane="e_0"/>
        <vehicle id="f.12" speed="10.511981" pos="342.945610" lane="e_0"/>
        <vehicle id="f.13" speed="10.189338" pos="323.261637" lane="e_0"/>
        <vehicle id="f.14" speed="12.887310" pos="266.372403" lane="e_0"/>
        <vehicle id="f.15" speed="12.664804" pos="85.109685" lane="e_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="f.12" speed="11.069045" pos="354.014655" lane="e_0"/>
        <vehicle id="f.13" speed="10.378218" pos="333.639855" lane="e_0"/>
        <vehicle id="f.14" speed="12.463502" pos="278.835905" lane="e_0"/>
        <vehicle id="f.15" speed="13.056608" pos="98.166293" lane="e_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="f.12" speed="10.412373" pos="364.427028" lane="e_0"/>
        <vehicle id="f.13" speed="10.841971" pos="344.481826" lane="e_0"/>
        <vehicle id="f.14" speed="12.818403" pos="291.654308" lane="e_0"/>
        <vehicle id="f.15" speed="12.815515" pos="110.981809" lane="e_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="f.12" speed="11.149170" pos="375.576198" lane="e_0"/>
        <vehicle id="f.13" speed="9.821042" pos="354.302868" lane="e_0"/>
        <vehicle id="f.14" speed="11.737864" pos="303.392172" lane="e_0"/>
        <vehicle id="f.15" speed="13.088244" pos="124.070052" lane="e_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="f.12" speed="10.392765" pos="385.968964" lane="e_0"/>
        <vehicle id="f.13" speed="11.603713" pos="365.906581" lane="e_0"/>
        <vehicle id="f.14" speed="12.944874" pos="316.337046" lane="e_0"/>
        <vehicle id="f.15" speed="12.725692" pos="136.795744" lane="e_0"/>
        <vehicle id="f.16" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="f.12" speed="10.803272" pos="396.772235" lane="e_0"/>
        <vehicle id="f.13" speed="10.763556" pos="376.670137" lane="e_0"/>
        <vehicle id="f.14" speed="12.434685" pos="328.771731" lane="e_0"/>
        <vehicle id="f.15" speed="13.188771" pos="149.984515" lane="e_0"/>
        <vehicle id="f.16" speed="1.632745" pos="6.732745" lane="e_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="f.12" speed="11.219746" pos="407.991981" lane="e_0"/>
        <vehicle id="f.13" speed="11.076429" pos="387.746566" lane="e_0"/>
        <vehicle id="f.14" speed="12.965306" pos="341.737037" lane="e_0"/>
        <vehicle id="f.15" speed="13.519800" pos="163.504316" lane="e_0"/>
        <vehicle id="f.16" speed="2.981302" pos="9.714046" lane="e_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="f.12" speed="11.216604" pos="419.208585" lane="e_0"/>
        <vehicle id="f.13" speed="10.641195" pos="398.387760" lane="e_0"/>
        <vehicle id="f.14" speed="12.441453" pos="354.178491" lane="e_0"/>
        <vehicle id="f.15" speed="12.854668" pos="176.358983" lane="e_0"/>
        <vehicle id="f.16" speed="4.686252" pos="14.400298" lane="e_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="f.12" speed="10.790100" pos="429.998685" lane="e_0"/>
        <vehicle id="f.13" speed="11.842026" pos="410.229786" lane="e_0"/>
        <vehicle id="f.14" speed="12.772979" pos="366.951470" lane="e_0"/>
        <vehicle id="f.15" speed="12.569656" pos="188.928639" lane="e_0"/>
        <vehicle id="f.16" speed="7.082884" pos="21.483182" lane="e_0"/>
        <vehicle id="f.17" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="f.12" speed="10.746681" pos="440.745366" lane="e_0"/>
        <vehicle id="f.13" speed="10.957384" pos="421.187170" lane="e_0"/>
        <vehicle id="f.14" speed="12.686538" pos="379.638008" lane="e_0"/>
        <vehicle id="f.15" speed="13.045439" pos="201.974079" lane="e_0"/>
        <vehicle id="f.16" speed="9.560848" pos="31.044030" lane="e_0"/>
        <vehicle id="f.17" speed="1.671025" pos="6.771025" lane="e_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="f.12" speed="11.084013" pos="451.829380" lane="e_0"/>
        <vehicle id="f.13" speed="10.325263" pos="431.512433" lane="e_0"/>
        <vehicle id="f.14" speed="11.783264" pos="391.421272" lane="e_0"/>
        <vehicle id="f.15" speed="13.395520" pos="215.369599" lane="e_0"/>
        <vehicle id="f.16" speed="11.331097" pos="42.375126" lane="e_0"/>
        <vehicle id="f.17" speed="3.029700" pos="9.800726" lane="e_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="f.12" speed="10.650034" pos="462.479414" lane="e_0"/>
        <vehicle id="f.13" speed="10.702058" pos="442.214492" lane="e_0"/>
        <vehicle id="f.14" speed="12.144017" pos="403.565289" lane="e_0"/>
        <vehicle id="f.15" speed="13.038774" pos="228.408372" lane="e_0"/>
        <vehicle id="f.16" speed="13.364722" pos="55.739848" lane="e_0"/>
        <vehicle id="f.17" speed="4.834463" pos="14.635189" lane="e_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="f.12" speed="10.372688" pos="472.852101" lane="e_0"/>
        <vehicle id="f.13" speed="10.809183" pos="453.023675" lane="e_0"/>
        <vehicle id="f.14" speed="12.936231" pos="416.501520" lane="e_0"/>
        <vehicle id="f.15" speed="13.437384" pos="241.845756" lane="e_0"/>
        <vehicle id="f.16" speed="14.934850" pos="70.674698" lane="e_0"/>
        <vehicle id="f.17" speed="6.971699" pos="21.606888" lane="e_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="f.12" speed="11.115499" pos="483.967600" lane="e_0"/>
        <vehicle id="f.13" speed="10.039068" pos="463.062742" lane="e_0"/>
        <vehicle id="f.14" speed="12.842048" pos="429.343568" lane="e_0"/>
        <vehicle id="f.15" speed="13.740722" pos="255.586478" lane="e_0"/>
        <vehicle id="f.16" speed="15.226254" pos="85.900952" lane="e_0"/>
        <vehicle id="f.17" speed="9.420805" pos="31.027693" lane="e_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="f.12" speed="11.202400" pos="495.170000" lane="e_0"/>
        <vehicle id="f.13" speed="11.818482" pos="474.881224" lane="e_0"/>
        <vehicle id="f.14" speed="12.875858" pos="442.219426" lane="e_0"/>
        <vehicle id="f.15" speed="13.706487" pos="269.292965" lane="e_0"/>
        <vehicle id="f.16" speed="15.265861" pos="101.166813" lane="e_0"/>
        <vehicle id="f.17" speed="10.908706" pos="41.936399" lane="e_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="f.13" speed="10.816104" pos="485.697328" lane="e_0"/>
        <vehicle id="f.14" speed="12.770333" pos="454.989759" lane="e_0"/>
        <vehicle id="f.15" speed="13.143008" pos="282.435973" lane="e_0"/>
        <vehicle id="f.16" speed="15.648389" pos="116.815201" lane="e_0"/>
        <vehicle id="f.17" speed="12.050179" pos="53.986577" lane="e_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="f.13" speed="12.423730" pos="498.121058" lane="e_0"/>
        <vehicle id="f.14" speed="12.359161" pos="467.348920" lane="e_0"/>
        <vehicle id="f.15" speed="12.710447" pos="295.146420" lane="e_0"/>
        <vehicle id="f.16" speed="15.055185" pos="131.870386" lane="e_0"/>
        <vehicle id="f.17" speed="11.727167" pos="65.713744" lane="e_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="f.14" speed="12.394186" pos="479.743106" lane="e_0"/>
        <vehicle id="f.15" speed="13.195427" pos="308.341847" lane="e_0"/>
        <vehicle id="f.16" speed="14.825992" pos="146.696378" lane="e_0"/>
        <vehicle id="f.17" speed="11.659307" pos="77.373051" lane="e_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="f.14" speed="12.935785" pos="492.678892" lane="e_0"/>
        <vehicle id="f.15" speed="12.958829" pos="321.300676" lane="e_0"/>
        <vehicle id="f.16" speed="14.436809" pos="161.133187" lane="e_0"/>
        <vehicle id="f.17" speed="11.351741" pos="88.724793" lane="e_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="f.15" speed="13.700539" pos="335.001215" lane="e_0"/>
        <vehicle id="f.16" speed="15.331536" pos="176.464723" lane="e_0"/>
        <vehicle id="f.17" speed="11.690367" pos="100.415159" lane="e_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="f.15" speed="13.739538" pos="348.740753" lane="e_0"/>
        <vehicle id="f.16" speed="14.857080" pos="191.321803" lane="e_0"/>
        <vehicle id="f.17" speed="10.963896" pos="111.379055" lane="e_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="f.15" speed="13.105357" pos="361.846110" lane="e_0"/>
        <vehicle id="f.16" speed="15.019346" pos="206.341149" lane="e_0"/>
        <vehicle id="f.17" speed="11.063926" pos="122.442981" lane="e_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="f.15" speed="13.058243" pos="374.904353" lane="e_0"/>
        <vehicle id="f.16" speed="14.814396" pos="221.155546" lane="e_0"/>
        <vehicle id="f.17" speed="11.288210" pos="133.731191" lane="e_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="f.15" speed="13.547619" pos="388.451972" lane="e_0"/>
        <vehicle id="f.16" speed="14.870091" pos="236.025637" lane="e_0"/>
        <vehicle id="f.17" speed="12.085624" pos="145.816815" lane="e_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="f.15" speed="12.532375" pos="400.984347" lane="e_0"/>
        <vehicle id="f.16" speed="14.835553" pos="250.861190" lane="e_0"/>
        <vehicle id="f.17" speed="10.949836" pos="156.766651" lane="e_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="f.15" speed="13.724969" pos="414.709316" lane="e_0"/>
        <vehicle id="f.16" speed="14.543339" pos="265.404530" lane="e_0"/>
        <vehicle id="f.17" speed="11.415855" pos="168.182506" lane="e_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="f.15" speed="12.932109" pos="427.641426" lane="e_0"/>
        <vehicle id="f.16" speed="14.448399" pos="279.852928" lane="e_0"/>
        <vehicle id="f.17" speed="11.136129" pos="179.318634" lane="e_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="f.15" speed="13.011318" pos="440.652743" lane="e_0"/>
        <vehicle id="f.16" speed="14.790379" pos="294.643307" lane="e_0"/>
        <vehicle id="f.17" speed="11.672742" pos="190.991377" lane="e_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="f.15" speed="13.014057" pos="453.666800" lane="e_0"/>
        <vehicle id="f.16" speed="14.834423" pos="309.477731" lane="e_0"/>
        <vehicle id="f.17" speed="12.010313" pos="203.001689" lane="e_0"/>
        <vehicle id="f.18" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="f.15" speed="13.163705" pos="466.830505" lane="e_0"/>
        <vehicle id="f.16" speed="14.616133" pos="324.093863" lane="e_0"/>
        <vehicle id="f.17" speed="11.468061" pos="214.469750" lane="e_0"/>
        <vehicle id="f.18" speed="1.533169" pos="6.633169" lane="e_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="f.15" speed="12.535530" pos="479.366035" lane="e_0"/>
        <vehicle id="f.16" speed="14.856976" pos="338.950840" lane="e_0"/>
        <vehicle id="f.17" speed="11.675430" pos="226.145180" lane="e_0"/>
        <vehicle id="f.18" speed="3.066614" pos="9.699782" lane="e_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="f.15" speed="12.509886" pos="491.875921" lane="e_0"/>
        <vehicle id="f.16" speed="14.823768" pos="353.774608" lane="e_0"/>
        <vehicle id="f.17" speed="11.000407" pos="237.145587" lane="e_0"/>
        <vehicle id="f.18" speed="5.397924" pos="15.097707" lane="e_0"/>
        <vehicle id="f.19" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="f.16" speed="15.314549" pos="369.089156" lane="e_0"/>
        <vehicle id="f.17" speed="12.087193" pos="249.232780" lane="e_0"/>
        <vehicle id="f.18" speed="7.718958" pos="22.816665" lane="e_0"/>
        <vehicle id="f.19" speed="2.468989" pos="7.568989" lane="e_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="f.16" speed="15.180261" pos="384.269417" lane="e_0"/>
        <vehicle id="f.17" speed="12.153675" pos="261.386455" lane="e_0"/>
        <vehicle id="f.18" speed="10.268306" pos="33.084971" lane="e_0"/>
        <vehicle id="f.19" speed="4.946213" pos="12.515201" lane="e_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="f.16" speed="14.866968" pos="399.136385" lane="e_0"/>
        <vehicle id="f.17" speed="11.289454" pos="272.675909" lane="e_0"/>
        <vehicle id="f.18" speed="12.430786" pos="45.515757" lane="e_0"/>
        <vehicle id="f.19" speed="7.453668" pos="19.968869" lane="e_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="f.16" speed="14.818259" pos="413.954644" lane="e_0"/>
        <vehicle id="f.17" speed="11.762695" pos="284.438604" lane="e_0"/>
        <vehicle id="f.18" speed="13.404263" pos="58.920020" lane="e_0"/>
        <vehicle id="f.19" speed="8.955330" pos="28.924198" lane="e_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="f.16" speed="14.784600" pos="428.739244" lane="e_0"/>
        <vehicle id="f.17" speed="12.147109" pos="296.585713" lane="e_0"/>
        <vehicle id="f.18" speed="13.462467" pos="72.382487" lane="e_0"/>
        <vehicle id="f.19" speed="10.496521" pos="39.420719" lane="e_0"/>
        <vehicle id="f.20" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="f.16" speed="15.331795" pos="444.071039" lane="e_0"/>
        <vehicle id="f.17" speed="11.810952" pos="308.396665" lane="e_0"/>
        <vehicle id="f.18" speed="13.260430" pos="85.642918" lane="e_0"/>
        <vehicle id="f.19" speed="12.942906" pos="52.363625" lane="e_0"/>
        <vehicle id="f.20" speed="1.699243" pos="6.799243" lane="e_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="f.16" speed="14.764940" pos="458.835979" lane="e_0"/>
        <vehicle id="f.17" speed="11.724525" pos="320.121191" lane="e_0"/>
        <vehicle id="f.18" speed="13.087653" pos="98.730571" lane="e_0"/>
        <vehicle id="f.19" speed="14.325264" pos="66.688889" lane="e_0"/>
        <vehicle id="f.20" speed="3.158529" pos="9.957771" lane="e_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="f.16" speed="15.619756" pos="474.455735" lane="e_0"/>
        <vehicle id="f.17" speed="11.221771" pos="331.342961" lane="e_0"/>
        <vehicle id="f.18" speed="13.361949" pos="112.092520" lane="e_0"/>
        <vehicle id="f.19" speed="15.009472" pos="81.698361" lane="e_0"/>
        <vehicle id="f.20" speed="4.500674" pos="14.458446" lane="e_0"/>
        <vehicle id="f.21" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="f.16" speed="15.304053" pos="489.759788" lane="e_0"/>
        <vehicle id="f.17" speed="11.465000" pos="342.807961" lane="e_0"/>
        <vehicle id="f.18" speed="13.674608" pos="125.767128" lane="e_0"/>
        <vehicle id="f.19" speed="15.228752" pos="96.927113" lane="e_0"/>
        <vehicle id="f.20" speed="6.124875" pos="20.583321" lane="e_0"/>
        <vehicle id="f.21" speed="1.329930" pos="6.429930" lane="e_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="f.17" speed="11.428661" pos="354.236622" lane="e_0"/>
        <vehicle id="f.18" speed="12.617622" pos="138.384750" lane="e_0"/>
        <vehicle id="f.19" speed="14.639567" pos="111.566680" lane="e_0"/>
        <vehicle id="f.20" speed="8.188472" pos="28.771793" lane="e_0"/>
        <vehicle id="f.21" speed="3.763934" pos="10.193864" lane="e_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="f.17" speed="11.693739" pos="365.930361" lane="e_0"/>
        <vehicle id="f.18" speed="13.580258" pos="151.965008" lane="e_0"/>
        <vehicle id="f.19" speed="13.503742" pos="125.070422" lane="e_0"/>
        <vehicle id="f.20" speed="10.033765" pos="38.805557" lane="e_0"/>
        <vehicle id="f.21" speed="5.920889" pos="16.114753" lane="e_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="f.17" speed="11.050111" pos="376.980473" lane="e_0"/>
        <vehicle id="f.18" speed="12.695294" pos="164.660302" lane="e_0"/>
        <vehicle id="f.19" speed="14.303163" pos="139.373585" lane="e_0"/>
        <vehicle id="f.20" speed="11.517828" pos="50.323386" lane="e_0"/>
        <vehicle id="f.21" speed="8.210713" pos="24.325467" lane="e_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="f.17" speed="11.619671" pos="388.600143" lane="e_0"/>
        <vehicle id="f.18" speed="13.021481" pos="177.681783" lane="e_0"/>
        <vehicle id="f.19" speed="13.192944" pos="152.566529" lane="e_0"/>
        <vehicle id="f.20" speed="13.155947" pos="63.479333" lane="e_0"/>
        <vehicle id="f.21" speed="9.829808" pos="34.155274" lane="e_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="f.17" speed="11.867656" pos="400.467799" lane="e_0"/>
        <vehicle id="f.18" speed="13.771218" pos="191.453001" lane="e_0"/>
        <vehicle id="f.19" speed="13.798256" pos="166.364785" lane="e_0"/>
        <vehicle id="f.20" speed="14.041787" pos="77.521120" lane="e_0"/>
        <vehicle id="f.21" speed="11.445234" pos="45.600508" lane="e_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="f.17" speed="11.520535" pos="411.988334" lane="e_0"/>
        <vehicle id="f.18" speed="13.259749" pos="204.712750" lane="e_0"/>
        <vehicle id="f.19" speed="13.650823" pos="180.015608" lane="e_0"/>
        <vehicle id="f.20" speed="14.708602" pos="92.229722" lane="e_0"/>
        <vehicle id="f.21" speed="11.723796" pos="57.324304" lane="e_0"/>
        <vehicle id="f.22" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="f.17" speed="11.790437" pos="423.778772" lane="e_0"/>
        <vehicle id="f.18" speed="12.741099" pos="217.453849" lane="e_0"/>
        <vehicle id="f.19" speed="14.173930" pos="194.189538" lane="e_0"/>
        <vehicle id="f.20" speed="14.709144" pos="106.938866" lane="e_0"/>
        <vehicle id="f.21" speed="12.070329" pos="69.394633" lane="e_0"/>
        <vehicle id="f.22" speed="2.585911" pos="7.685911" lane="e_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="f.17" speed="10.931259" pos="434.710031" lane="e_0"/>
        <vehicle id="f.18" speed="12.728282" pos="230.182131" lane="e_0"/>
        <vehicle id="f.19" speed="12.585091" pos="206.774629" lane="e_0"/>
        <vehicle id="f.20" speed="15.096433" pos="122.035299" lane="e_0"/>
        <vehicle id="f.21" speed="11.678483" pos="81.073116" lane="e_0"/>
        <vehicle id="f.22" speed="4.770803" pos="12.456714" lane="e_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="f.17" speed="10.933522" pos="445.643553" lane="e_0"/>
        <vehicle id="f.18" speed="12.670198" pos="242.852330" lane="e_0"/>
        <vehicle id="f.19" speed="12.835966" pos="219.610595" lane="e_0"/>
        <vehicle id="f.20" speed="13.979317" pos="136.014616" lane="e_0"/>
        <vehicle id="f.21" speed="11.512583" pos="92.585699" lane="e_0"/>
        <vehicle id="f.22" speed="6.625334" pos="19.082048" lane="e_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="f.17" speed="11.536430" pos="457.179982" lane="e_0"/>
        <vehicle id="f.18" speed="13.083891" pos="255.936221" lane="e_0"/>
        <vehicle id="f.19" speed="13.537013" pos="233.147608" lane="e_0"/>
        <vehicle id="f.20" speed="14.632127" pos="150.646743" lane="e_0"/>
        <vehicle id="f.21" speed="12.020645" pos="104.606344" lane="e_0"/>
        <vehicle id="f.22" speed="8.844160" pos="27.926209" lane="e_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="f.17" speed="11.394190" pos="468.574172" lane="e_0"/>
        <vehicle id="f.18" speed="13.478015" pos="269.414236" lane="e_0"/>
        <vehicle id="f.19" speed="13.019034" pos="246.166643" lane="e_0"/>
        <vehicle id="f.20" speed="14.340832" pos="164.987575" lane="e_0"/>
        <vehicle id="f.21" speed="11.863314" pos="116.469657" lane="e_0"/>
        <vehicle id="f.22" speed="10.466073" pos="38.392282" lane="e_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="f.17" speed="10.947310" pos="479.521482" lane="e_0"/>
        <vehicle id="f.18" speed="12.876226" pos="282.290462" lane="e_0"/>
        <vehicle id="f.19" speed="13.034971" pos="259.201614" lane="e_0"/>
        <vehicle id="f.20" speed="14.188602" pos="179.176177" lane="e_0"/>
        <vehicle id="f.21" speed="11.992356" pos="128.462013" lane="e_0"/>
        <vehicle id="f.22" speed="12.947505" pos="51.339787" lane="e_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="f.17" speed="10.967155" pos="490.488637" lane="e_0"/>
        <vehicle id="f.18" speed="13.262533" pos="295.552994" lane="e_0"/>
        <vehicle id="f.19" speed="12.443553" pos="271.645166" lane="e_0"/>
        <vehicle id="f.20" speed="15.140280" pos="194.316457" lane="e_0"/>
        <vehicle id="f.21" speed="10.845149" pos="139.307163" lane="e_0"/>
        <vehicle id="f.22" speed="13.861778" pos="65.201565" lane="e_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="f.18" speed="13.331289" pos="308.884284" lane="e_0"/>
        <vehicle id="f.19" speed="13.149827" pos="284.794993" lane="e_0"/>
        <vehicle id="f.20" speed="14.061091" pos="208.377547" lane="e_0"/>
        <vehicle id="f.21" speed="11.430169" pos="150.737332" lane="e_0"/>
        <vehicle id="f.22" speed="14.119976" pos="79.321542" lane="e_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="f.18" speed="12.987698" pos="321.871982" lane="e_0"/>
        <vehicle id="f.19" speed="14.035530" pos="298.830523" lane="e_0"/>
        <vehicle id="f.20" speed="13.955858" pos="222.333406" lane="e_0"/>
        <vehicle id="f.21" speed="11.953971" pos="162.691303" lane="e_0"/>
        <vehicle id="f.22" speed="13.681727" pos="93.003269" lane="e_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="f.18" speed="12.915315" pos="334.787297" lane="e_0"/>
        <vehicle id="f.19" speed="12.665911" pos="311.496434" lane="e_0"/>
        <vehicle id="f.20" speed="14.411423" pos="236.744828" lane="e_0"/>
        <vehicle id="f.21" speed="11.012931" pos="173.704234" lane="e_0"/>
        <vehicle id="f.22" speed="14.444707" pos="107.447975" lane="e_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="f.18" speed="12.815254" pos="347.602551" lane="e_0"/>
        <vehicle id="f.19" speed="13.670785" pos="325.167219" lane="e_0"/>
        <vehicle id="f.20" speed="14.661187" pos="251.406016" lane="e_0"/>
        <vehicle id="f.21" speed="11.228600" pos="184.932834" lane="e_0"/>
        <vehicle id="f.22" speed="14.286817" pos="121.734792" lane="e_0"/>
        <vehicle id="f.23" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="f.18" speed="13.810687" pos="361.413238" lane="e_0"/>
        <vehicle id="f.19" speed="13.000563" pos="338.167782" lane="e_0"/>
        <vehicle id="f.20" speed="14.146688" pos="265.552703" lane="e_0"/>
        <vehicle id="f.21" speed="10.980394" pos="195.913228" lane="e_0"/>
        <vehicle id="f.22" speed="13.658051" pos="135.392843" lane="e_0"/>
        <vehicle id="f.23" speed="2.409414" pos="7.509414" lane="e_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="f.18" speed="13.799526" pos="375.212764" lane="e_0"/>
        <vehicle id="f.19" speed="13.626805" pos="351.794587" lane="e_0"/>
        <vehicle id="f.20" speed="15.104817" pos="280.657520" lane="e_0"/>
        <vehicle id="f.21" speed="11.836664" pos="207.749891" lane="e_0"/>
        <vehicle id="f.22" speed="13.293535" pos="148.686378" lane="e_0"/>
        <vehicle id="f.23" speed="4.253717" pos="11.763130" lane="e_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="f.18" speed="13.418727" pos="388.631491" lane="e_0"/>
        <vehicle id="f.19" speed="13.206858" pos="365.001445" lane="e_0"/>
        <vehicle id="f.20" speed="14.733271" pos="295.390792" lane="e_0"/>
        <vehicle id="f.21" speed="10.995392" pos="218.745283" lane="e_0"/>
        <vehicle id="f.22" speed="13.519527" pos="162.205904" lane="e_0"/>
        <vehicle id="f.23" speed="6.546026" pos="18.309156" lane="e_0"/>
        <vehicle id="f.24" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="f.18" speed="12.673856" pos="401.305347" lane="e_0"/>
        <vehicle id="f.19" speed="12.936623" pos="377.938068" lane="e_0"/>
        <vehicle id="f.20" speed="13.933305" pos="309.324096" lane="e_0"/>
        <vehicle id="f.21" speed="11.370405" pos="230.115688" lane="e_0"/>
        <vehicle id="f.22" speed="13.596774" pos="175.802679" lane="e_0"/>
        <vehicle id="f.23" speed="8.690742" pos="26.999899" lane="e_0"/>
        <vehicle id="f.24" speed="2.110863" pos="7.210863" lane="e_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="f.18" speed="12.984643" pos="414.289990" lane="e_0"/>
        <vehicle id="f.19" speed="13.569947" pos="391.508015" lane="e_0"/>
        <vehicle id="f.20" speed="14.588939" pos="323.913035" lane="e_0"/>
        <vehicle id="f.21" speed="11.129569" pos="241.245257" lane="e_0"/>
        <vehicle id="f.22" speed="14.084782" pos="189.887461" lane="e_0"/>
        <vehicle id="f.23" speed="10.564817" pos="37.564715" lane="e_0"/>
        <vehicle id="f.24" speed="3.794253" pos="11.005115" lane="e_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="f.18" speed="13.353790" pos="427.643780" lane="e_0"/>
        <vehicle id="f.19" speed="13.364224" pos="404.872239" lane="e_0"/>
        <vehicle id="f.20" speed="14.036845" pos="337.949881" lane="e_0"/>
        <vehicle id="f.21" speed="11.710532" pos="252.955789" lane="e_0"/>
        <vehicle id="f.22" speed="14.431609" pos="204.319070" lane="e_0"/>
        <vehicle id="f.23" speed="12.600029" pos="50.164745" lane="e_0"/>
        <vehicle id="f.24" speed="5.753840" pos="16.758956" lane="e_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="f.18" speed="13.575492" pos="441.219273" lane="e_0"/>
        <vehicle id="f.19" speed="13.854771" pos="418.727010" lane="e_0"/>
        <vehicle id="f.20" speed="14.688343" pos="352.638224" lane="e_0"/>
        <vehicle id="f.21" speed="11.530601" pos="264.486390" lane="e_0"/>
        <vehicle id="f.22" speed="13.833251" pos="218.152321" lane="e_0"/>
        <vehicle id="f.23" speed="15.126835" pos="65.291580" lane="e_0"/>
        <vehicle id="f.24" speed="7.390574" pos="24.149530" lane="e_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="f.18" speed="13.750816" pos="454.970088" lane="e_0"/>
        <vehicle id="f.19" speed="12.932082" pos="431.659091" lane="e_0"/>
        <vehicle id="f.20" speed="15.062322" pos="367.700546" lane="e_0"/>
        <vehicle id="f.21" speed="11.070233" pos="275.556623" lane="e_0"/>
        <vehicle id="f.22" speed="13.732193" pos="231.884514" lane="e_0"/>
        <vehicle id="f.23" speed="14.607382" pos="79.898961" lane="e_0"/>
        <vehicle id="f.24" speed="9.020716" pos="33.170246" lane="e_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="f.18" speed="13.019928" pos="467.990016" lane="e_0"/>
        <vehicle id="f.19" speed="13.507232" pos="445.166323" lane="e_0"/>
        <vehicle id="f.20" speed="14.906348" pos="382.606893" lane="e_0"/>
        <vehicle id="f.21" speed="10.889036" pos="286.445658" lane="e_0"/>
        <vehicle id="f.22" speed="14.055876" pos="245.940390" lane="e_0"/>
        <vehicle id="f.23" speed="15.087525" pos="94.986487" lane="e_0"/>
        <vehicle id="f.24" speed="10.999687" pos="44.169932" lane="e_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="f.18" speed="13.533853" pos="481.523869" lane="e_0"/>
        <vehicle id="f.19" speed="13.607878" pos="458.774201" lane="e_0"/>
        <vehicle id="f.20" speed="14.085927" pos="396.692820" lane="e_0"/>
        <vehicle id="f.21" speed="11.452979" pos="297.898637" lane="e_0"/>
        <vehicle id="f.22" speed="14.285491" pos="260.225881" lane="e_0"/>
        <vehicle id="f.23" speed="15.007620" pos="109.994107" lane="e_0"/>
        <vehicle id="f.24" speed="12.221111" pos="56.391043" lane="e_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="f.18" speed="12.862537" pos="494.386406" lane="e_0"/>
        <vehicle id="f.19" speed="13.946756" pos="472.720958" lane="e_0"/>
        <vehicle id="f.20" speed="13.943835" pos="410.636656" lane="e_0"/>
        <vehicle id="f.21" speed="10.879018" pos="308.777655" lane="e_0"/>
        <vehicle id="f.22" speed="13.853359" pos="274.079241" lane="e_0"/>
        <vehicle id="f.23" speed="15.518749" pos="125.512856" lane="e_0"/>
        <vehicle id="f.24" speed="13.053808" pos="69.444851" lane="e_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="f.19" speed="13.240087" pos="485.961044" lane="e_0"/>
        <vehicle id="f.20" speed="14.529095" pos="425.165750" lane="e_0"/>
        <vehicle id="f.21" speed="10.937824" pos="319.715478" lane="e_0"/>
        <vehicle id="f.22" speed="13.285312" pos="287.364553" lane="e_0"/>
        <vehicle id="f.23" speed="14.380007" pos="139.892863" lane="e_0"/>
        <vehicle id="f.24" speed="13.377364" pos="82.822215" lane="e_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="f.20" speed="14.495095" pos="439.660846" lane="e_0"/>
        <vehicle id="f.21" speed="11.235826" pos="330.951304" lane="e_0"/>
        <vehicle id="f.22" speed="13.316073" pos="300.680625" lane="e_0"/>
        <vehicle id="f.23" speed="15.476792" pos="155.369655" lane="e_0"/>
        <vehicle id="f.24" speed="12.793273" pos="95.615488" lane="e_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="f.20" speed="14.999026" pos="454.659871" lane="e_0"/>
        <vehicle id="f.21" speed="11.321642" pos="342.272946" lane="e_0"/>
        <vehicle id="f.22" speed="14.294314" pos="314.974940" lane="e_0"/>
        <vehicle id="f.23" speed="14.670384" pos="170.040039" lane="e_0"/>
        <vehicle id="f.24" speed="13.090458" pos="108.705946" lane="e_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="f.20" speed="14.624203" pos="469.284074" lane="e_0"/>
        <vehicle id="f.21" speed="10.845279" pos="353.118225" lane="e_0"/>
        <vehicle id="f.22" speed="13.169247" pos="328.144186" lane="e_0"/>
        <vehicle id="f.23" speed="14.668854" pos="184.708893" lane="e_0"/>
        <vehicle id="f.24" speed="12.713691" pos="121.419637" lane="e_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="f.20" speed="14.715644" pos="483.999718" lane="e_0"/>
        <vehicle id="f.21" speed="10.968355" pos="364.086579" lane="e_0"/>
        <vehicle id="f.22" speed="12.096301" pos="340.240488" lane="e_0"/>
        <vehicle id="f.23" speed="15.515777" pos="200.224670" lane="e_0"/>
        <vehicle id="f.24" speed="12.283469" pos="133.703107" lane="e_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="f.20" speed="14.849854" pos="498.849572" lane="e_0"/>
        <vehicle id="f.21" speed="10.893547" pos="374.980126" lane="e_0"/>
        <vehicle id="f.22" speed="11.525065" pos="351.765553" lane="e_0"/>
        <vehicle id="f.23" speed="15.499634" pos="215.724304" lane="e_0"/>
        <vehicle id="f.24" speed="12.315957" pos="146.019064" lane="e_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="f.21" speed="11.547506" pos="386.527632" lane="e_0"/>
        <vehicle id="f.22" speed="12.361439" pos="364.126992" lane="e_0"/>
        <vehicle id="f.23" speed="14.768685" pos="230.492988" lane="e_0"/>
        <vehicle id="f.24" speed="13.036942" pos="159.056006" lane="e_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="f.21" speed="11.779264" pos="398.306897" lane="e_0"/>
        <vehicle id="f.22" speed="12.444300" pos="376.571293" lane="e_0"/>
        <vehicle id="f.23" speed="15.330299" pos="245.823288" lane="e_0"/>
        <vehicle id="f.24" speed="12.632397" pos="171.688403" lane="e_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="f.21" speed="11.537052" pos="409.843949" lane="e_0"/>
        <vehicle id="f.22" speed="12.092962" pos="388.664255" lane="e_0"/>
        <vehicle id="f.23" speed="15.115499" pos="260.938787" lane="e_0"/>
        <vehicle id="f.24" speed="13.175087" pos="184.863490" lane="e_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="f.21" speed="11.381107" pos="421.225056" lane="e_0"/>
        <vehicle id="f.22" speed="11.905213" pos="400.569468" lane="e_0"/>
        <vehicle id="f.23" speed="15.473802" pos="276.412589" lane="e_0"/>
        <vehicle id="f.24" speed="13.004851" pos="197.868341" lane="e_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="f.21" speed="10.873147" pos="432.098203" lane="e_0"/>
        <vehicle id="f.22" speed="11.634332" pos="412.203801" lane="e_0"/>
        <vehicle id="f.23" speed="14.292783" pos="290.705372" lane="e_0"/>
        <vehicle id="f.24" speed="12.884087" pos="210.752428" lane="e_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="f.21" speed="11.232250" pos="443.330453" lane="e_0"/>
        <vehicle id="f.22" speed="11.337888" pos="423.541689" lane="e_0"/>
        <vehicle id="f.23" speed="14.877932" pos="305.583304" lane="e_0"/>
        <vehicle id="f.24" speed="13.109607" pos="223.862035" lane="e_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="f.21" speed="11.737474" pos="455.067927" lane="e_0"/>
        <vehicle id="f.22" speed="11.049519" pos="434.591208" lane="e_0"/>
        <vehicle id="f.23" speed="14.516923" pos="320.100227" lane="e_0"/>
        <vehicle id="f.24" speed="12.689684" pos="236.551719" lane="e_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="f.21" speed="11.249709" pos="466.317636" lane="e_0"/>
        <vehicle id="f.22" speed="11.797977" pos="446.389185" lane="e_0"/>
        <vehicle id="f.23" speed="15.363455" pos="335.463682" lane="e_0"/>
        <vehicle id="f.24" speed="13.300159" pos="249.851878" lane="e_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="f.21" speed="10.955655" pos="477.273291" lane="e_0"/>
        <vehicle id="f.22" speed="11.543229" pos="457.932415" lane="e_0"/>
        <vehicle id="f.23" speed="14.505559" pos="349.969241" lane="e_0"/>
        <vehicle id="f.24" speed="12.250609" pos="262.102487" lane="e_0"/>
        <vehicle id="f.25" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="f.21" speed="10.905120" pos="488.178411" lane="e_0"/>
        <vehicle id="f.22" speed="10.708764" pos="468.641179" lane="e_0"/>
        <vehicle id="f.23" speed="14.631422" pos="364.600662" lane="e_0"/>
        <vehicle id="f.24" speed="12.717789" pos="274.820275" lane="e_0"/>
        <vehicle id="f.25" speed="1.802560" pos="6.902560" lane="e_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="f.21" speed="10.944930" pos="499.123341" lane="e_0"/>
        <vehicle id="f.22" speed="10.738441" pos="479.379620" lane="e_0"/>
        <vehicle id="f.23" speed="15.467284" pos="380.067946" lane="e_0"/>
        <vehicle id="f.24" speed="12.260753" pos="287.081028" lane="e_0"/>
        <vehicle id="f.25" speed="3.262900" pos="10.165461" lane="e_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="f.22" speed="10.660463" pos="490.040083" lane="e_0"/>
        <vehicle id="f.23" speed="15.516073" pos="395.584019" lane="e_0"/>
        <vehicle id="f.24" speed="13.259015" pos="300.340044" lane="e_0"/>
        <vehicle id="f.25" speed="5.828623" pos="15.994084" lane="e_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="f.23" speed="15.085455" pos="410.669474" lane="e_0"/>
        <vehicle id="f.24" speed="12.462417" pos="312.802461" lane="e_0"/>
        <vehicle id="f.25" speed="7.374904" pos="23.368988" lane="e_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="f.23" speed="14.950376" pos="425.619850" lane="e_0"/>
        <vehicle id="f.24" speed="12.189841" pos="324.992302" lane="e_0"/>
        <vehicle id="f.25" speed="8.694032" pos="32.063020" lane="e_0"/>
        <vehicle id="f.26" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="f.23" speed="15.379315" pos="440.999165" lane="e_0"/>
        <vehicle id="f.24" speed="12.983539" pos="337.975841" lane="e_0"/>
        <vehicle id="f.25" speed="10.521662" pos="42.584682" lane="e_0"/>
        <vehicle id="f.26" speed="1.625548" pos="6.725548" lane="e_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="f.23" speed="15.079699" pos="456.078864" lane="e_0"/>
        <vehicle id="f.24" speed="12.962414" pos="350.938255" lane="e_0"/>
        <vehicle id="f.25" speed="11.860773" pos="54.445455" lane="e_0"/>
        <vehicle id="f.26" speed="3.147635" pos="9.873183" lane="e_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="f.23" speed="14.480102" pos="470.558966" lane="e_0"/>
        <vehicle id="f.24" speed="12.733494" pos="363.671749" lane="e_0"/>
        <vehicle id="f.25" speed="13.370946" pos="67.816401" lane="e_0"/>
        <vehicle id="f.26" speed="5.665069" pos="15.538252" lane="e_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="f.23" speed="14.965556" pos="485.524522" lane="e_0"/>
        <vehicle id="f.24" speed="13.425432" pos="377.097181" lane="e_0"/>
        <vehicle id="f.25" speed="14.434155" pos="82.250556" lane="e_0"/>
        <vehicle id="f.26" speed="8.091062" pos="23.629314" lane="e_0"/>
        <vehicle id="f.27" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="f.24" speed="13.455526" pos="390.552707" lane="e_0"/>
        <vehicle id="f.25" speed="14.900132" pos="97.150688" lane="e_0"/>
        <vehicle id="f.26" speed="10.593095" pos="34.222409" lane="e_0"/>
        <vehicle id="f.27" speed="1.475861" pos="6.575861" lane="e_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="f.24" speed="12.574071" pos="403.126778" lane="e_0"/>
        <vehicle id="f.25" speed="13.916649" pos="111.067337" lane="e_0"/>
        <vehicle id="f.26" speed="12.353616" pos="46.576025" lane="e_0"/>
        <vehicle id="f.27" speed="2.776228" pos="9.352089" lane="e_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="f.24" speed="12.498416" pos="415.625194" lane="e_0"/>
        <vehicle id="f.25" speed="13.677792" pos="124.745129" lane="e_0"/>
        <vehicle id="f.26" speed="11.861151" pos="58.437175" lane="e_0"/>
        <vehicle id="f.27" speed="4.654167" pos="14.006256" lane="e_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="f.24" speed="12.712606" pos="428.337800" lane="e_0"/>
        <vehicle id="f.25" speed="13.973736" pos="138.718865" lane="e_0"/>
        <vehicle id="f.26" speed="12.104309" pos="70.541484" lane="e_0"/>
        <vehicle id="f.27" speed="6.025971" pos="20.032227" lane="e_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="f.24" speed="12.489094" pos="440.826894" lane="e_0"/>
        <vehicle id="f.25" speed="13.868878" pos="152.587743" lane="e_0"/>
        <vehicle id="f.26" speed="12.557060" pos="83.098544" lane="e_0"/>
        <vehicle id="f.27" speed="8.304419" pos="28.336646" lane="e_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="f.24" speed="13.159890" pos="453.986784" lane="e_0"/>
        <vehicle id="f.25" speed="14.387713" pos="166.975456" lane="e_0"/>
        <vehicle id="f.26" speed="12.781707" pos="95.880251" lane="e_0"/>
        <vehicle id="f.27" speed="10.736512" pos="39.073157" lane="e_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="f.24" speed="13.146425" pos="467.133209" lane="e_0"/>
        <vehicle id="f.25" speed="13.733154" pos="180.708610" lane="e_0"/>
        <vehicle id="f.26" speed="12.691115" pos="108.571366" lane="e_0"/>
        <vehicle id="f.27" speed="11.797702" pos="50.870859" lane="e_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="f.24" speed="13.203904" pos="480.337113" lane="e_0"/>
        <vehicle id="f.25" speed="14.676184" pos="195.384794" lane="e_0"/>
        <vehicle id="f.26" speed="11.906579" pos="120.477945" lane="e_0"/>
        <vehicle id="f.27" speed="11.712518" pos="62.583377" lane="e_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="f.24" speed="12.489201" pos="492.826314" lane="e_0"/>
        <vehicle id="f.25" speed="14.169853" pos="209.554647" lane="e_0"/>
        <vehicle id="f.26" speed="12.987301" pos="133.465246" lane="e_0"/>
        <vehicle id="f.27" speed="12.120117" pos="74.703495" lane="e_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="f.25" speed="14.825795" pos="224.380443" lane="e_0"/>
        <vehicle id="f.26" speed="13.019426" pos="146.484672" lane="e_0"/>
        <vehicle id="f.27" speed="11.712684" pos="86.416178" lane="e_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="f.25" speed="14.325805" pos="238.706248" lane="e_0"/>
        <vehicle id="f.26" speed="12.371866" pos="158.856538" lane="e_0"/>
        <vehicle id="f.27" speed="11.966655" pos="98.382834" lane="e_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="f.25" speed="13.969406" pos="252.675654" lane="e_0"/>
        <vehicle id="f.26" speed="11.967483" pos="170.824021" lane="e_0"/>
        <vehicle id="f.27" speed="11.909516" pos="110.292350" lane="e_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="f.25" speed="14.573310" pos="267.248963" lane="e_0"/>
        <vehicle id="f.26" speed="11.940430" pos="182.764451" lane="e_0"/>
        <vehicle id="f.27" speed="11.524428" pos="121.816778" lane="e_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="f.25" speed="14.255941" pos="281.504905" lane="e_0"/>
        <vehicle id="f.26" speed="11.789900" pos="194.554351" lane="e_0"/>
        <vehicle id="f.27" speed="11.856510" pos="133.673287" lane="e_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="f.25" speed="14.858489" pos="296.363394" lane="e_0"/>
        <vehicle id="f.26" speed="11.908616" pos="206.462967" lane="e_0"/>
        <vehicle id="f.27" speed="11.556366" pos="145.229653" lane="e_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="f.25" speed="14.448892" pos="310.812286" lane="e_0"/>
        <vehicle id="f.26" speed="12.281323" pos="218.744290" lane="e_0"/>
        <vehicle id="f.27" speed="12.411509" pos="157.641162" lane="e_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="f.25" speed="14.349360" pos="325.161646" lane="e_0"/>
        <vehicle id="f.26" speed="13.010849" pos="231.755139" lane="e_0"/>
        <vehicle id="f.27" speed="12.039032" pos="169.680195" lane="e_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="f.25" speed="13.991742" pos="339.153388" lane="e_0"/>
        <vehicle id="f.26" speed="12.028197" pos="243.783336" lane="e_0"/>
        <vehicle id="f.27" speed="11.779327" pos="181.459521" lane="e_0"/>
        <vehicle id="f.28" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="f.25" speed="14.142250" pos="353.295638" lane="e_0"/>
        <vehicle id="f.26" speed="12.132962" pos="255.916299" lane="e_0"/>
        <vehicle id="f.27" speed="11.539171" pos="192.998692" lane="e_0"/>
        <vehicle id="f.28" speed="2.323147" pos="7.423147" lane="e_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="f.25" speed="13.799324" pos="367.094962" lane="e_0"/>
        <vehicle id="f.26" speed="12.870983" pos="268.787282" lane="e_0"/>
        <vehicle id="f.27" speed="11.783286" pos="204.781978" lane="e_0"/>
        <vehicle id="f.28" speed="4.904239" pos="12.327385" lane="e_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="f.25" speed="13.698818" pos="380.793780" lane="e_0"/>
        <vehicle id="f.26" speed="12.592502" pos="281.379784" lane="e_0"/>
        <vehicle id="f.27" speed="11.795215" pos="216.577193" lane="e_0"/>
        <vehicle id="f.28" speed="6.737346" pos="19.064731" lane="e_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="f.25" speed="14.145782" pos="394.939563" lane="e_0"/>
        <vehicle id="f.26" speed="12.538349" pos="293.918133" lane="e_0"/>
        <vehicle id="f.27" speed="11.864469" pos="228.441662" lane="e_0"/>
        <vehicle id="f.28" speed="8.768628" pos="27.833359" lane="e_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="f.25" speed="14.855117" pos="409.794680" lane="e_0"/>
        <vehicle id="f.26" speed="11.872860" pos="305.790992" lane="e_0"/>
        <vehicle id="f.27" speed="11.641413" pos="240.083075" lane="e_0"/>
        <vehicle id="f.28" speed="10.915896" pos="38.749255" lane="e_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="f.25" speed="14.261740" pos="424.056420" lane="e_0"/>
        <vehicle id="f.26" speed="12.380080" pos="318.171072" lane="e_0"/>
        <vehicle id="f.27" speed="11.999545" pos="252.082620" lane="e_0"/>
        <vehicle id="f.28" speed="12.497147" pos="51.246402" lane="e_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="f.25" speed="13.789807" pos="437.846227" lane="e_0"/>
        <vehicle id="f.26" speed="12.532760" pos="330.703832" lane="e_0"/>
        <vehicle id="f.27" speed="12.198382" pos="264.281002" lane="e_0"/>
        <vehicle id="f.28" speed="13.056285" pos="64.302687" lane="e_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="f.25" speed="14.292737" pos="452.138964" lane="e_0"/>
        <vehicle id="f.26" speed="11.927193" pos="342.631025" lane="e_0"/>
        <vehicle id="f.27" speed="11.678795" pos="275.959796" lane="e_0"/>
        <vehicle id="f.28" speed="12.630621" pos="76.933308" lane="e_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="f.25" speed="13.938007" pos="466.076971" lane="e_0"/>
        <vehicle id="f.26" speed="12.857070" pos="355.488096" lane="e_0"/>
        <vehicle id="f.27" speed="11.988578" pos="287.948375" lane="e_0"/>
        <vehicle id="f.28" speed="12.660434" pos="89.593743" lane="e_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="f.25" speed="13.878701" pos="479.955672" lane="e_0"/>
        <vehicle id="f.26" speed="12.408515" pos="367.896611" lane="e_0"/>
        <vehicle id="f.27" speed="11.586136" pos="299.534511" lane="e_0"/>
        <vehicle id="f.28" speed="13.529280" pos="103.123023" lane="e_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="f.25" speed="14.887313" pos="494.842985" lane="e_0"/>
        <vehicle id="f.26" speed="12.451390" pos="380.348000" lane="e_0"/>
        <vehicle id="f.27" speed="12.526109" pos="312.060620" lane="e_0"/>
        <vehicle id="f.28" speed="12.590956" pos="115.713978" lane="e_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="f.26" speed="12.407862" pos="392.755863" lane="e_0"/>
        <vehicle id="f.27" speed="12.134092" pos="324.194711" lane="e_0"/>
        <vehicle id="f.28" speed="13.437621" pos="129.151599" lane="e_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="f.26" speed="12.776396" pos="405.532259" lane="e_0"/>
        <vehicle id="f.27" speed="11.762308" pos="335.957019" lane="e_0"/>
        <vehicle id="f.28" speed="13.111453" pos="142.263052" lane="e_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="f.26" speed="12.736077" pos="418.268335" lane="e_0"/>
        <vehicle id="f.27" speed="12.141697" pos="348.098716" lane="e_0"/>
        <vehicle id="f.28" speed="13.766376" pos="156.029428" lane="e_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="f.26" speed="12.349824" pos="430.618159" lane="e_0"/>
        <vehicle id="f.27" speed="12.418185" pos="360.516902" lane="e_0"/>
        <vehicle id="f.28" speed="13.266843" pos="169.296271" lane="e_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="f.26" speed="12.881806" pos="443.499965" lane="e_0"/>
        <vehicle id="f.27" speed="11.825533" pos="372.342435" lane="e_0"/>
        <vehicle id="f.28" speed="13.667524" pos="182.963796" lane="e_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="f.26" speed="12.527875" pos="456.027841" lane="e_0"/>
        <vehicle id="f.27" speed="12.405254" pos="384.747688" lane="e_0"/>
        <vehicle id="f.28" speed="12.958030" pos="195.921826" lane="e_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="f.26" speed="12.215129" pos="468.242970" lane="e_0"/>
        <vehicle id="f.27" speed="12.351642" pos="397.099330" lane="e_0"/>
        <vehicle id="f.28" speed="13.628554" pos="209.550380" lane="e_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="f.26" speed="12.142814" pos="480.385784" lane="e_0"/>
        <vehicle id="f.27" speed="12.136362" pos="409.235691" lane="e_0"/>
        <vehicle id="f.28" speed="13.329838" pos="222.880218" lane="e_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="f.26" speed="11.882441" pos="492.268225" lane="e_0"/>
        <vehicle id="f.27" speed="11.449116" pos="420.684807" lane="e_0"/>
        <vehicle id="f.28" speed="13.248848" pos="236.129066" lane="e_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="f.27" speed="11.717904" pos="432.402711" lane="e_0"/>
        <vehicle id="f.28" speed="12.599955" pos="248.729021" lane="e_0"/>
    </timestep>
    <timestep time="240.000">
        <vehicle id="f.27" speed="12.361713" pos="444.764425" lane="e_0"/>
        <vehicle id="f.28" speed="13.082482" pos="261.811503" lane="e_0"/>
    </timestep>
    <timestep time="241.000">
        <vehicle id="f.27" speed="12.335753" pos="457.100178" lane="e_0"/>
        <vehicle id="f.28" speed="13.573994" pos="275.385497" lane="e_0"/>
    </timestep>
    <timestep time="242.000">
        <vehicle id="f.27" speed="12.532600" pos="469.632778" lane="e_0"/>
        <vehicle id="f.28" speed="12.796670" pos="288.182167" lane="e_0"/>
    </timestep>
    <timestep time="243.000">
        <vehicle id="f.27" speed="12.366113" pos="481.998891" lane="e_0"/>
        <vehicle id="f.28" speed="13.416391" pos="301.598558" lane="e_0"/>
    </timestep>
    <timestep time="244.000">
        <vehicle id="f.27" speed="12.223562" pos="494.222453" lane="e_0"/>
        <vehicle id="f.28" speed="13.413093" pos="315.011651" lane="e_0"/>
    </timestep>
    <timestep time="245.000">
        <vehicle id="f.28" speed="13.823652" pos="328.835302" lane="e_0"/>
    </timestep>
    <timestep time="246.000">
        <vehicle id="f.28" speed="13.749685" pos="342.584987" lane="e_0"/>
    </timestep>
    <timestep time="247.000">
        <vehicle id="f.28" speed="13.151668" pos="355.736655" lane="e_0"/>
    </timestep>
    <timestep time="248.000">
        <vehicle id="f.28" speed="13.708171" pos="369.444827" lane="e_0"/>
    </timestep>
    <timestep time="249.000">
        <vehicle id="f.28" speed="13.170247" pos="382.615074" lane="e_0"/>
    </timestep>
    <timestep time="250.000">
        <vehicle id="f.28" speed="13.265986" pos="395.881060" lane="e_0"/>
    </timestep>
    <timestep time="251.000">
        <vehicle id="f.28" speed="13.402209" pos="409.283269" lane="e_0"/>
        <vehicle id="f.29" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="252.000">
        <vehicle id="f.28" speed="13.596764" pos="422.880033" lane="e_0"/>
        <vehicle id="f.29" speed="1.437518" pos="6.537518" lane="e_0"/>
    </timestep>
    <timestep time="253.000">
        <vehicle id="f.28" speed="13.391447" pos="436.271480" lane="e_0"/>
        <vehicle id="f.29" speed="3.870145" pos="10.407662" lane="e_0"/>
    </timestep>
    <timestep time="254.000">
        <vehicle id="f.28" speed="13.210556" pos="449.482036" lane="e_0"/>
        <vehicle id="f.29" speed="6.041015" pos="16.448677" lane="e_0"/>
    </timestep>
    <timestep time="255.000">
        <vehicle id="f.28" speed="12.967485" pos="462.449520" lane="e_0"/>
        <vehicle id="f.29" speed="8.222958" pos="24.671635" lane="e_0"/>
    </timestep>
    <timestep time="256.000">
        <vehicle id="f.28" speed="13.813892" pos="476.263413" lane="e_0"/>
        <vehicle id="f.29" speed="10.702980" pos="35.374615" lane="e_0"/>
        <vehicle id="f.30" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="257.000">
        <vehicle id="f.28" speed="12.825764" pos="489.089177" lane="e_0"/>
        <vehicle id="f.29" speed="12.677491" pos="48.052106" lane="e_0"/>
        <vehicle id="f.30" speed="1.783729" pos="6.883729" lane="e_0"/>
    </timestep>
    <timestep time="258.000">
        <vehicle id="f.29" speed="14.876856" pos="62.928962" lane="e_0"/>
        <vehicle id="f.30" speed="3.718575" pos="10.602305" lane="e_0"/>
    </timestep>
    <timestep time="259.000">
        <vehicle id="f.29" speed="13.847491" pos="76.776453" lane="e_0"/>
        <vehicle id="f.30" speed="6.114504" pos="16.716809" lane="e_0"/>
    </timestep>
    <timestep time="260.000">
        <vehicle id="f.29" speed="13.786009" pos="90.562462" lane="e_0"/>
        <vehicle id="f.30" speed="8.224033" pos="24.940842" lane="e_0"/>
    </timestep>
    <timestep time="261.000">
        <vehicle id="f.29" speed="14.903742" pos="105.466204" lane="e_0"/>
        <vehicle id="f.30" speed="10.820659" pos="35.761501" lane="e_0"/>
    </timestep>
    <timestep time="262.000">
        <vehicle id="f.29" speed="14.623202" pos="120.089406" lane="e_0"/>
        <vehicle id="f.30" speed="11.962534" pos="47.724035" lane="e_0"/>
    </timestep>
    <timestep time="263.000">
        <vehicle id="f.29" speed="13.935081" pos="134.024487" lane="e_0"/>
        <vehicle id="f.30" speed="12.981453" pos="60.705487" lane="e_0"/>
    </timestep>
    <timestep time="264.000">
        <vehicle id="f.29" speed="14.010405" pos="148.034892" lane="e_0"/>
        <vehicle id="f.30" speed="12.314863" pos="73.020351" lane="e_0"/>
    </timestep>
    <timestep time="265.000">
        <vehicle id="f.29" speed="14.743266" pos="162.778158" lane="e_0"/>
        <vehicle id="f.30" speed="11.809191" pos="84.829542" lane="e_0"/>
    </timestep>
    <timestep time="266.000">
        <vehicle id="f.29" speed="14.710989" pos="177.489147" lane="e_0"/>
        <vehicle id="f.30" speed="12.393757" pos="97.223299" lane="e_0"/>
    </timestep>
    <timestep time="267.000">
        <vehicle id="f.29" speed="14.501529" pos="191.990676" lane="e_0"/>
        <vehicle id="f.30" speed="11.890071" pos="109.113370" lane="e_0"/>
    </timestep>
    <timestep time="268.000">
        <vehicle id="f.29" speed="14.353263" pos="206.343939" lane="e_0"/>
        <vehicle id="f.30" speed="12.784374" pos="121.897743" lane="e_0"/>
    </timestep>
    <timestep time="269.000">
        <vehicle id="f.29" speed="14.179412" pos="220.523351" lane="e_0"/>
        <vehicle id="f.30" speed="12.103383" pos="134.001126" lane="e_0"/>
    </timestep>
    <timestep time="270.000">
        <vehicle id="f.29" speed="14.503555" pos="235.026906" lane="e_0"/>
        <vehicle id="f.30" speed="12.400680" pos="146.401806" lane="e_0"/>
    </timestep>
    <timestep time="271.000">
        <vehicle id="f.29" speed="14.381848" pos="249.408754" lane="e_0"/>
        <vehicle id="f.30" speed="12.154654" pos="158.556460" lane="e_0"/>
    </timestep>
    <timestep time="272.000">
        <vehicle id="f.29" speed="14.011431" pos="263.420185" lane="e_0"/>
        <vehicle id="f.30" speed="13.010281" pos="171.566741" lane="e_0"/>
    </timestep>
    <timestep time="273.000">
        <vehicle id="f.29" speed="14.935455" pos="278.355640" lane="e_0"/>
        <vehicle id="f.30" speed="12.899264" pos="184.466005" lane="e_0"/>
    </timestep>
    <timestep time="274.000">
        <vehicle id="f.29" speed="14.654975" pos="293.010615" lane="e_0"/>
        <vehicle id="f.30" speed="12.918273" pos="197.384278" lane="e_0"/>
    </timestep>
    <timestep time="275.000">
        <vehicle id="f.29" speed="14.055789" pos="307.066403" lane="e_0"/>
        <vehicle id="f.30" speed="12.198010" pos="209.582288" lane="e_0"/>
    </timestep>
    <timestep time="276.000">
        <vehicle id="f.29" speed="13.819374" pos="320.885777" lane="e_0"/>
        <vehicle id="f.30" speed="11.993552" pos="221.575840" lane="e_0"/>
    </timestep>
    <timestep time="277.000">
        <vehicle id="f.29" speed="14.317962" pos="335.203740" lane="e_0"/>
        <vehicle id="f.30" speed="12.116824" pos="233.692664" lane="e_0"/>
        <vehicle id="f.31" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="278.000">
        <vehicle id="f.29" speed="14.291395" pos="349.495135" lane="e_0"/>
        <vehicle id="f.30" speed="13.051711" pos="246.744375" lane="e_0"/>
        <vehicle id="f.31" speed="2.460676" pos="7.560676" lane="e_0"/>
    </timestep>
    <timestep time="279.000">
        <vehicle id="f.29" speed="13.855764" pos="363.350899" lane="e_0"/>
        <vehicle id="f.30" speed="12.509689" pos="259.254064" lane="e_0"/>
        <vehicle id="f.31" speed="4.600286" pos="12.160962" lane="e_0"/>
    </timestep>
    <timestep time="280.000">
        <vehicle id="f.29" speed="14.290741" pos="377.641639" lane="e_0"/>
        <vehicle id="f.30" speed="12.575012" pos="271.829076" lane="e_0"/>
        <vehicle id="f.31" speed="6.885074" pos="19.046036" lane="e_0"/>
    </timestep>
    <timestep time="281.000">
        <vehicle id="f.29" speed="14.846813" pos="392.488452" lane="e_0"/>
        <vehicle id="f.30" speed="12.741309" pos="284.570385" lane="e_0"/>
        <vehicle id="f.31" speed="8.526447" pos="27.572483" lane="e_0"/>
    </timestep>
    <timestep time="282.000">
        <vehicle id="f.29" speed="14.492674" pos="406.981126" lane="e_0"/>
        <vehicle id="f.30" speed="12.854356" pos="297.424741" lane="e_0"/>
        <vehicle id="f.31" speed="11.100355" pos="38.672838" lane="e_0"/>
    </timestep>
    <timestep time="283.000">
        <vehicle id="f.29" speed="14.249988" pos="421.231114" lane="e_0"/>
        <vehicle id="f.30" speed="12.672622" pos="310.097363" lane="e_0"/>
        <vehicle id="f.31" speed="12.607432" pos="51.280270" lane="e_0"/>
    </timestep>
    <timestep time="284.000">
        <vehicle id="f.29" speed="14.708261" pos="435.939375" lane="e_0"/>
        <vehicle id="f.30" speed="12.975359" pos="323.072722" lane="e_0"/>
        <vehicle id="f.31" speed="14.521282" pos="65.801552" lane="e_0"/>
    </timestep>
    <timestep time="285.000">
        <vehicle id="f.29" speed="14.287207" pos="450.226582" lane="e_0"/>
        <vehicle id="f.30" speed="12.935634" pos="336.008357" lane="e_0"/>
        <vehicle id="f.31" speed="14.643848" pos="80.445400" lane="e_0"/>
    </timestep>
    <timestep time="286.000">
        <vehicle id="f.29" speed="13.825458" pos="464.052039" lane="e_0"/>
        <vehicle id="f.30" speed="12.645520" pos="348.653877" lane="e_0"/>
        <vehicle id="f.31" speed="14.175359" pos="94.620759" lane="e_0"/>
    </timestep>
    <timestep time="287.000">
        <vehicle id="f.29" speed="14.366982" pos="478.419021" lane="e_0"/>
        <vehicle id="f.30" speed="12.208492" pos="360.862369" lane="e_0"/>
        <vehicle id="f.31" speed="14.485393" pos="109.106152" lane="e_0"/>
    </timestep>
    <timestep time="288.000">
        <vehicle id="f.29" speed="13.957220" pos="492.376242" lane="e_0"/>
        <vehicle id="f.30" speed="12.247855" pos="373.110224" lane="e_0"/>
        <vehicle id="f.31" speed="14.299054" pos="123.405206" lane="e_0"/>
    </timestep>
    <timestep time="289.000">
        <vehicle id="f.30" speed="12.978329" pos="386.088553" lane="e_0"/>
        <vehicle id="f.31" speed="14.187570" pos="137.592776" lane="e_0"/>
    </timestep>
    <timestep time="290.000">
        <vehicle id="f.30" speed="12.393086" pos="398.481639" lane="e_0"/>
        <vehicle id="f.31" speed="13.989160" pos="151.581936" lane="e_0"/>
        <vehicle id="f.32" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="291.000">
        <vehicle id="f.30" speed="12.328432" pos="410.810071" lane="e_0"/>
        <vehicle id="f.31" speed="14.221964" pos="165.803900" lane="e_0"/>
        <vehicle id="f.32" speed="1.630929" pos="6.730929" lane="e_0"/>
    </timestep>
    <timestep time="292.000">
        <vehicle id="f.30" speed="12.328829" pos="423.138900" lane="e_0"/>
        <vehicle id="f.31" speed="14.385872" pos="180.189772" lane="e_0"/>
        <vehicle id="f.32" speed="3.497133" pos="10.228061" lane="e_0"/>
    </timestep>
    <timestep time="293.000">
        <vehicle id="f.30" speed="12.925471" pos="436.064370" lane="e_0"/>
        <vehicle id="f.31" speed="14.454625" pos="194.644396" lane="e_0"/>
        <vehicle id="f.32" speed="5.728224" pos="15.956285" lane="e_0"/>
    </timestep>
    <timestep time="294.000">
        <vehicle id="f.30" speed="12.652644" pos="448.717014" lane="e_0"/>
        <vehicle id="f.31" speed="14.475022" pos="209.119418" lane="e_0"/>
        <vehicle id="f.32" speed="7.158682" pos="23.114967" lane="e_0"/>
    </timestep>
    <timestep time="295.000">
        <vehicle id="f.30" speed="12.251633" pos="460.968647" lane="e_0"/>
        <vehicle id="f.31" speed="14.157207" pos="223.276625" lane="e_0"/>
        <vehicle id="f.32" speed="9.016670" pos="32.131638" lane="e_0"/>
    </timestep>
    <timestep time="296.000">
        <vehicle id="f.30" speed="12.773666" pos="473.742313" lane="e_0"/>
        <vehicle id="f.31" speed="14.484103" pos="237.760729" lane="e_0"/>
        <vehicle id="f.32" speed="10.789304" pos="42.920942" lane="e_0"/>
        <vehicle id="f.33" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="297.000">
        <vehicle id="f.30" speed="11.808855" pos="485.551168" lane="e_0"/>
        <vehicle id="f.31" speed="14.517576" pos="252.278305" lane="e_0"/>
        <vehicle id="f.32" speed="10.649519" pos="53.570461" lane="e_0"/>
        <vehicle id="f.33" speed="1.386201" pos="6.486201" lane="e_0"/>
    </timestep>
    <timestep time="298.000">
        <vehicle id="f.30" speed="12.782930" pos="498.334098" lane="e_0"/>
        <vehicle id="f.31" speed="14.937234" pos="267.215539" lane="e_0"/>
        <vehicle id="f.32" speed="11.304709" pos="64.875169" lane="e_0"/>
        <vehicle id="f.33" speed="3.693268" pos="10.179469" lane="e_0"/>
    </timestep>
    <timestep time="299.000">
        <vehicle id="f.31" speed="14.472065" pos="281.687604" lane="e_0"/>
        <vehicle id="f.32" speed="11.117281" pos="75.992450" lane="e_0"/>
        <vehicle id="f.33" speed="5.659115" pos="15.838584" lane="e_0"/>
        <vehicle id="f.34" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
</fcd-export>
