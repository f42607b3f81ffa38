<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000"/>
    <timestep time="1.000"/>
    <timestep time="2.000">
        <vehicle id="f.0" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="f.0" speed="1.441689" pos="6.541689" lane="e_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="f.0" speed="3.115447" pos="9.657136" lane="e_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="f.0" speed="5.656324" pos="15.313460" lane="e_0"/>
        <vehicle id="f.1" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="f.0" speed="7.617445" pos="22.930905" lane="e_0"/>
        <vehicle id="f.1" speed="1.833059" pos="6.933059" lane="e_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="f.0" speed="10.160750" pos="33.091655" lane="e_0"/>
        <vehicle id="f.1" speed="3.466824" pos="10.399883" lane="e_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="f.0" speed="12.438999" pos="45.530654" lane="e_0"/>
        <vehicle id="f.1" speed="5.357966" pos="15.757849" lane="e_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="f.0" speed="13.754745" pos="59.285399" lane="e_0"/>
        <vehicle id="f.1" speed="7.950121" pos="23.707970" lane="e_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="f.0" speed="13.848495" pos="73.133894" lane="e_0"/>
        <vehicle id="f.1" speed="9.944106" pos="33.652076" lane="e_0"/>
        <vehicle id="f.2" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="f.0" speed="14.135655" pos="87.269549" lane="e_0"/>
        <vehicle id="f.1" speed="11.807948" pos="45.460025" lane="e_0"/>
        <vehicle id="f.2" speed="2.256130" pos="7.356130" lane="e_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="f.0" speed="14.645066" pos="101.914615" lane="e_0"/>
        <vehicle id="f.1" speed="11.894728" pos="57.354753" lane="e_0"/>
        <vehicle id="f.2" speed="4.437577" pos="11.793706" lane="e_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="f.0" speed="13.834711" pos="115.749326" lane="e_0"/>
        <vehicle id="f.1" speed="12.972930" pos="70.327683" lane="e_0"/>
        <vehicle id="f.2" speed="6.370720" pos="18.164427" lane="e_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="f.0" speed="14.324217" pos="130.073543" lane="e_0"/>
        <vehicle id="f.1" speed="12.209467" pos="82.537150" lane="e_0"/>
        <vehicle id="f.2" speed="7.749969" pos="25.914396" lane="e_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="f.0" speed="13.651800" pos="143.725343" lane="e_0"/>
        <vehicle id="f.1" speed="11.879074" pos="94.416225" lane="e_0"/>
        <vehicle id="f.2" speed="9.834418" pos="35.748815" lane="e_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="f.0" speed="14.015793" pos="157.741136" lane="e_0"/>
        <vehicle id="f.1" speed="12.725254" pos="107.141479" lane="e_0"/>
        <vehicle id="f.2" speed="12.392276" pos="48.141090" lane="e_0"/>
        <vehicle id="f.3" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="f.0" speed="14.331109" pos="172.072245" lane="e_0"/>
        <vehicle id="f.1" speed="12.039134" pos="119.180613" lane="e_0"/>
        <vehicle id="f.2" speed="13.827617" pos="61.968708" lane="e_0"/>
        <vehicle id="f.3" speed="1.356433" pos="6.456433" lane="e_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="f.0" speed="14.684630" pos="186.756875" lane="e_0"/>
        <vehicle id="f.1" speed="12.142395" pos="131.323008" lane="e_0"/>
        <vehicle id="f.2" speed="13.603756" pos="75.572464" lane="e_0"/>
        <vehicle id="f.3" speed="3.788244" pos="10.244677" lane="e_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="f.0" speed="14.560403" pos="201.317278" lane="e_0"/>
        <vehicle id="f.1" speed="12.498238" pos="143.821246" lane="e_0"/>
        <vehicle id="f.2" speed="12.780550" pos="88.353014" lane="e_0"/>
        <vehicle id="f.3" speed="6.044950" pos="16.289627" lane="e_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="f.0" speed="14.433329" pos="215.750608" lane="e_0"/>
        <vehicle id="f.1" speed="12.814650" pos="156.635896" lane="e_0"/>
        <vehicle id="f.2" speed="13.291365" pos="101.644379" lane="e_0"/>
        <vehicle id="f.3" speed="8.331144" pos="24.620771" lane="e_0"/>
        <vehicle id="f.4" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="f.0" speed="13.668190" pos="229.418797" lane="e_0"/>
        <vehicle id="f.1" speed="12.917258" pos="169.553154" lane="e_0"/>
        <vehicle id="f.2" speed="13.165892" pos="114.810271" lane="e_0"/>
        <vehicle id="f.3" speed="10.000917" pos="34.621688" lane="e_0"/>
        <vehicle id="f.4" speed="1.824905" pos="6.924905" lane="e_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="f.0" speed="13.824309" pos="243.243106" lane="e_0"/>
        <vehicle id="f.1" speed="11.817418" pos="181.370572" lane="e_0"/>
        <vehicle id="f.2" speed="12.786533" pos="127.596805" lane="e_0"/>
        <vehicle id="f.3" speed="12.200795" pos="46.822483" lane="e_0"/>
        <vehicle id="f.4" speed="3.784562" pos="10.709467" lane="e_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="f.0" speed="13.969311" pos="257.212417" lane="e_0"/>
        <vehicle id="f.1" speed="12.814068" pos="194.184640" lane="e_0"/>
        <vehicle id="f.2" speed="12.793079" pos="140.389884" lane="e_0"/>
        <vehicle id="f.3" speed="14.562430" pos="61.384914" lane="e_0"/>
        <vehicle id="f.4" speed="5.550431" pos="16.259898" lane="e_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="f.0" speed="14.526018" pos="271.738435" lane="e_0"/>
        <vehicle id="f.1" speed="12.996798" pos="207.181438" lane="e_0"/>
        <vehicle id="f.2" speed="13.671962" pos="154.061846" lane="e_0"/>
        <vehicle id="f.3" speed="14.327903" pos="75.712817" lane="e_0"/>
        <vehicle id="f.4" speed="6.943892" pos="23.203790" lane="e_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="f.0" speed="14.636334" pos="286.374770" lane="e_0"/>
        <vehicle id="f.1" speed="12.800316" pos="219.981753" lane="e_0"/>
        <vehicle id="f.2" speed="12.744506" pos="166.806351" lane="e_0"/>
        <vehicle id="f.3" speed="14.630684" pos="90.343501" lane="e_0"/>
        <vehicle id="f.4" speed="9.103174" pos="32.306964" lane="e_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="f.0" speed="14.611577" pos="300.986347" lane="e_0"/>
        <vehicle id="f.1" speed="12.295696" pos="232.277449" lane="e_0"/>
        <vehicle id="f.2" speed="13.765135" pos="180.571486" lane="e_0"/>
        <vehicle id="f.3" speed="14.803841" pos="105.147342" lane="e_0"/>
        <vehicle id="f.4" speed="11.642276" pos="43.949240" lane="e_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="f.0" speed="14.619401" pos="315.605747" lane="e_0"/>
        <vehicle id="f.1" speed="12.094548" pos="244.371998" lane="e_0"/>
        <vehicle id="f.2" speed="13.577056" pos="194.148542" lane="e_0"/>
        <vehicle id="f.3" speed="14.661654" pos="119.808996" lane="e_0"/>
        <vehicle id="f.4" speed="13.966200" pos="57.915440" lane="e_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="f.0" speed="13.841119" pos="329.446866" lane="e_0"/>
        <vehicle id="f.1" speed="12.482801" pos="256.854798" lane="e_0"/>
        <vehicle id="f.2" speed="13.234806" pos="207.383349" lane="e_0"/>
        <vehicle id="f.3" speed="14.532028" pos="134.341024" lane="e_0"/>
        <vehicle id="f.4" speed="13.644199" pos="71.559639" lane="e_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="f.0" speed="13.650208" pos="343.097074" lane="e_0"/>
        <vehicle id="f.1" speed="12.272466" pos="269.127264" lane="e_0"/>
        <vehicle id="f.2" speed="13.492128" pos="220.875477" lane="e_0"/>
        <vehicle id="f.3" speed="14.563975" pos="148.905000" lane="e_0"/>
        <vehicle id="f.4" speed="13.040997" pos="84.600636" lane="e_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="f.0" speed="14.692401" pos="357.789475" lane="e_0"/>
        <vehicle id="f.1" speed="12.639427" pos="281.766691" lane="e_0"/>
        <vehicle id="f.2" speed="13.898322" pos="234.773799" lane="e_0"/>
        <vehicle id="f.3" speed="13.900503" pos="162.805503" lane="e_0"/>
        <vehicle id="f.4" speed="13.498069" pos="98.098705" lane="e_0"/>
        <vehicle id="f.5" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="f.0" speed="13.521023" pos="371.310498" lane="e_0"/>
        <vehicle id="f.1" speed="12.392503" pos="294.159193" lane="e_0"/>
        <vehicle id="f.2" speed="13.481822" pos="248.255621" lane="e_0"/>
        <vehicle id="f.3" speed="14.114730" pos="176.920233" lane="e_0"/>
        <vehicle id="f.4" speed="13.718357" pos="111.817062" lane="e_0"/>
        <vehicle id="f.5" speed="1.464020" pos="6.564020" lane="e_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="f.0" speed="13.977651" pos="385.288149" lane="e_0"/>
        <vehicle id="f.1" speed="11.770055" pos="305.929248" lane="e_0"/>
        <vehicle id="f.2" speed="13.649240" pos="261.904860" lane="e_0"/>
        <vehicle id="f.3" speed="14.504299" pos="191.424532" lane="e_0"/>
        <vehicle id="f.4" speed="13.865133" pos="125.682196" lane="e_0"/>
        <vehicle id="f.5" speed="3.154693" pos="9.718713" lane="e_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="f.0" speed="14.591416" pos="399.879566" lane="e_0"/>
        <vehicle id="f.1" speed="12.426764" pos="318.356012" lane="e_0"/>
        <vehicle id="f.2" speed="13.174093" pos="275.078953" lane="e_0"/>
        <vehicle id="f.3" speed="14.023402" pos="205.447933" lane="e_0"/>
        <vehicle id="f.4" speed="13.945298" pos="139.627494" lane="e_0"/>
        <vehicle id="f.5" speed="4.828810" pos="14.547523" lane="e_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="f.0" speed="14.561813" pos="414.441379" lane="e_0"/>
        <vehicle id="f.1" speed="12.105728" pos="330.461741" lane="e_0"/>
        <vehicle id="f.2" speed="13.850953" pos="288.929907" lane="e_0"/>
        <vehicle id="f.3" speed="13.892106" pos="219.340039" lane="e_0"/>
        <vehicle id="f.4" speed="13.827772" pos="153.455266" lane="e_0"/>
        <vehicle id="f.5" speed="6.804781" pos="21.352304" lane="e_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="f.0" speed="14.668027" pos="429.109406" lane="e_0"/>
        <vehicle id="f.1" speed="12.525126" pos="342.986867" lane="e_0"/>
        <vehicle id="f.2" speed="13.156525" pos="302.086431" lane="e_0"/>
        <vehicle id="f.3" speed="13.767025" pos="233.107064" lane="e_0"/>
        <vehicle id="f.4" speed="13.211733" pos="166.667000" lane="e_0"/>
        <vehicle id="f.5" speed="9.205151" pos="30.557455" lane="e_0"/>
        <vehicle id="f.6" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="f.0" speed="13.547645" pos="442.657052" lane="e_0"/>
        <vehicle id="f.1" speed="12.585064" pos="355.571931" lane="e_0"/>
        <vehicle id="f.2" speed="13.172163" pos="315.258594" lane="e_0"/>
        <vehicle id="f.3" speed="14.478587" pos="247.585652" lane="e_0"/>
        <vehicle id="f.4" speed="13.545047" pos="180.212047" lane="e_0"/>
        <vehicle id="f.5" speed="11.182121" pos="41.739576" lane="e_0"/>
        <vehicle id="f.6" speed="2.106708" pos="7.206708" lane="e_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="f.0" speed="13.838297" pos="456.495349" lane="e_0"/>
        <vehicle id="f.1" speed="12.262494" pos="367.834425" lane="e_0"/>
        <vehicle id="f.2" speed="13.289117" pos="328.547711" lane="e_0"/>
        <vehicle id="f.3" speed="14.904964" pos="262.490616" lane="e_0"/>
        <vehicle id="f.4" speed="13.197338" pos="193.409385" lane="e_0"/>
        <vehicle id="f.5" speed="10.709130" pos="52.448706" lane="e_0"/>
        <vehicle id="f.6" speed="3.639278" pos="10.845986" lane="e_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="f.0" speed="13.495181" pos="469.990530" lane="e_0"/>
        <vehicle id="f.1" speed="12.318977" pos="380.153402" lane="e_0"/>
        <vehicle id="f.2" speed="14.015443" pos="342.563154" lane="e_0"/>
        <vehicle id="f.3" speed="13.763460" pos="276.254076" lane="e_0"/>
        <vehicle id="f.4" speed="13.157496" pos="206.566881" lane="e_0"/>
        <vehicle id="f.5" speed="10.915092" pos="63.363798" lane="e_0"/>
        <vehicle id="f.6" speed="5.064905" pos="15.910891" lane="e_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="f.0" speed="14.505645" pos="484.496175" lane="e_0"/>
        <vehicle id="f.1" speed="12.583405" pos="392.736807" lane="e_0"/>
        <vehicle id="f.2" speed="12.997113" pos="355.560268" lane="e_0"/>
        <vehicle id="f.3" speed="14.427331" pos="290.681407" lane="e_0"/>
        <vehicle id="f.4" speed="13.870354" pos="220.437235" lane="e_0"/>
        <vehicle id="f.5" speed="11.541478" pos="74.905276" lane="e_0"/>
        <vehicle id="f.6" speed="6.808689" pos="22.719580" lane="e_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="f.0" speed="13.529183" pos="498.025357" lane="e_0"/>
        <vehicle id="f.1" speed="13.017821" pos="405.754627" lane="e_0"/>
        <vehicle id="f.2" speed="13.402123" pos="368.962390" lane="e_0"/>
        <vehicle id="f.3" speed="13.856809" pos="304.538216" lane="e_0"/>
        <vehicle id="f.4" speed="13.775450" pos="234.212685" lane="e_0"/>
        <vehicle id="f.5" speed="11.393945" pos="86.299221" lane="e_0"/>
        <vehicle id="f.6" speed="8.302005" pos="31.021586" lane="e_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="f.1" speed="12.521476" pos="418.276103" lane="e_0"/>
        <vehicle id="f.2" speed="12.738684" pos="381.701074" lane="e_0"/>
        <vehicle id="f.3" speed="14.405026" pos="318.943242" lane="e_0"/>
        <vehicle id="f.4" speed="13.093843" pos="247.306528" lane="e_0"/>
        <vehicle id="f.5" speed="10.523344" pos="96.822565" lane="e_0"/>
        <vehicle id="f.6" speed="10.300252" pos="41.321838" lane="e_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="f.1" speed="11.936212" pos="430.212315" lane="e_0"/>
        <vehicle id="f.2" speed="13.601779" pos="395.302853" lane="e_0"/>
        <vehicle id="f.3" speed="14.768945" pos="333.712188" lane="e_0"/>
        <vehicle id="f.4" speed="14.111518" pos="261.418046" lane="e_0"/>
        <vehicle id="f.5" speed="10.962101" pos="107.784666" lane="e_0"/>
        <vehicle id="f.6" speed="12.479798" pos="53.801636" lane="e_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="f.1" speed="12.092902" pos="442.305217" lane="e_0"/>
        <vehicle id="f.2" speed="13.456477" pos="408.759330" lane="e_0"/>
        <vehicle id="f.3" speed="14.562241" pos="348.274428" lane="e_0"/>
        <vehicle id="f.4" speed="13.268597" pos="274.686643" lane="e_0"/>
        <vehicle id="f.5" speed="11.337690" pos="119.122356" lane="e_0"/>
        <vehicle id="f.6" speed="13.772729" pos="67.574366" lane="e_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="f.1" speed="12.864641" pos="455.169858" lane="e_0"/>
        <vehicle id="f.2" speed="13.008078" pos="421.767408" lane="e_0"/>
        <vehicle id="f.3" speed="14.889639" pos="363.164067" lane="e_0"/>
        <vehicle id="f.4" speed="14.183853" pos="288.870496" lane="e_0"/>
        <vehicle id="f.5" speed="11.248819" pos="130.371175" lane="e_0"/>
        <vehicle id="f.6" speed="14.230091" pos="81.804457" lane="e_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="f.1" speed="12.779044" pos="467.948902" lane="e_0"/>
        <vehicle id="f.2" speed="12.839033" pos="434.606441" lane="e_0"/>
        <vehicle id="f.3" speed="14.621615" pos="377.785682" lane="e_0"/>
        <vehicle id="f.4" speed="13.985213" pos="302.855709" lane="e_0"/>
        <vehicle id="f.5" speed="10.436591" pos="140.807766" lane="e_0"/>
        <vehicle id="f.6" speed="13.920587" pos="95.725044" lane="e_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="f.1" speed="12.785307" pos="480.734209" lane="e_0"/>
        <vehicle id="f.2" speed="13.724512" pos="448.330953" lane="e_0"/>
        <vehicle id="f.3" speed="13.815786" pos="391.601468" lane="e_0"/>
        <vehicle id="f.4" speed="14.024058" pos="316.879767" lane="e_0"/>
        <vehicle id="f.5" speed="10.349168" pos="151.156934" lane="e_0"/>
        <vehicle id="f.6" speed="13.786993" pos="109.512037" lane="e_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="f.1" speed="12.002076" pos="492.736285" lane="e_0"/>
        <vehicle id="f.2" speed="13.510139" pos="461.841092" lane="e_0"/>
        <vehicle id="f.3" speed="14.928744" pos="406.530212" lane="e_0"/>
        <vehicle id="f.4" speed="13.570411" pos="330.450178" lane="e_0"/>
        <vehicle id="f.5" speed="11.497570" pos="162.654504" lane="e_0"/>
        <vehicle id="f.6" speed="13.551723" pos="123.063760" lane="e_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="f.2" speed="13.168519" pos="475.009611" lane="e_0"/>
        <vehicle id="f.3" speed="14.883445" pos="421.413658" lane="e_0"/>
        <vehicle id="f.4" speed="13.718449" pos="344.168627" lane="e_0"/>
        <vehicle id="f.5" speed="11.533056" pos="174.187560" lane="e_0"/>
        <vehicle id="f.6" speed="13.761165" pos="136.824925" lane="e_0"/>
        <vehicle id="f.7" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="f.2" speed="13.923871" pos="488.933483" lane="e_0"/>
        <vehicle id="f.3" speed="14.479343" pos="435.893001" lane="e_0"/>
        <vehicle id="f.4" speed="13.280170" pos="357.448797" lane="e_0"/>
        <vehicle id="f.5" speed="10.581848" pos="184.769408" lane="e_0"/>
        <vehicle id="f.6" speed="13.740258" pos="150.565182" lane="e_0"/>
        <vehicle id="f.7" speed="2.352229" pos="7.452229" lane="e_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="f.3" speed="14.525932" pos="450.418933" lane="e_0"/>
        <vehicle id="f.4" speed="14.168299" pos="371.617096" lane="e_0"/>
        <vehicle id="f.5" speed="10.855769" pos="195.625178" lane="e_0"/>
        <vehicle id="f.6" speed="14.511014" pos="165.076196" lane="e_0"/>
        <vehicle id="f.7" speed="4.199298" pos="11.651527" lane="e_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="f.3" speed="14.739253" pos="465.158186" lane="e_0"/>
        <vehicle id="f.4" speed="13.601461" pos="385.218558" lane="e_0"/>
        <vehicle id="f.5" speed="10.317898" pos="205.943076" lane="e_0"/>
        <vehicle id="f.6" speed="13.349848" pos="178.426045" lane="e_0"/>
        <vehicle id="f.7" speed="6.510797" pos="18.162324" lane="e_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="f.3" speed="13.848384" pos="479.006570" lane="e_0"/>
        <vehicle id="f.4" speed="14.010580" pos="399.229137" lane="e_0"/>
        <vehicle id="f.5" speed="11.298200" pos="217.241276" lane="e_0"/>
        <vehicle id="f.6" speed="13.087217" pos="191.513262" lane="e_0"/>
        <vehicle id="f.7" speed="8.767218" pos="26.929543" lane="e_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="f.3" speed="14.457659" pos="493.464229" lane="e_0"/>
        <vehicle id="f.4" speed="13.917803" pos="413.146941" lane="e_0"/>
        <vehicle id="f.5" speed="10.553275" pos="227.794551" lane="e_0"/>
        <vehicle id="f.6" speed="12.504164" pos="204.017426" lane="e_0"/>
        <vehicle id="f.7" speed="10.964377" pos="37.893920" lane="e_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="f.4" speed="13.835674" pos="426.982614" lane="e_0"/>
        <vehicle id="f.5" speed="11.525305" pos="239.319856" lane="e_0"/>
        <vehicle id="f.6" speed="12.185674" pos="216.203100" lane="e_0"/>
        <vehicle id="f.7" speed="11.558381" pos="49.452301" lane="e_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="f.4" speed="14.247204" pos="441.229818" lane="e_0"/>
        <vehicle id="f.5" speed="11.501593" pos="250.821449" lane="e_0"/>
        <vehicle id="f.6" speed="12.847833" pos="229.050933" lane="e_0"/>
        <vehicle id="f.7" speed="11.112776" pos="60.565077" lane="e_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="f.4" speed="14.048334" pos="455.278152" lane="e_0"/>
        <vehicle id="f.5" speed="11.096797" pos="261.918245" lane="e_0"/>
        <vehicle id="f.6" speed="12.054062" pos="241.104994" lane="e_0"/>
        <vehicle id="f.7" speed="12.255126" pos="72.820203" lane="e_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="f.4" speed="13.277372" pos="468.555524" lane="e_0"/>
        <vehicle id="f.5" speed="10.834531" pos="272.752777" lane="e_0"/>
        <vehicle id="f.6" speed="11.076644" pos="252.181638" lane="e_0"/>
        <vehicle id="f.7" speed="11.647530" pos="84.467733" lane="e_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="f.4" speed="13.691738" pos="482.247262" lane="e_0"/>
        <vehicle id="f.5" speed="10.627142" pos="283.379919" lane="e_0"/>
        <vehicle id="f.6" speed="10.544295" pos="262.725933" lane="e_0"/>
        <vehicle id="f.7" speed="11.683838" pos="96.151571" lane="e_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="f.4" speed="13.810440" pos="496.057702" lane="e_0"/>
        <vehicle id="f.5" speed="11.098797" pos="294.478715" lane="e_0"/>
        <vehicle id="f.6" speed="10.314974" pos="273.040908" lane="e_0"/>
        <vehicle id="f.7" speed="11.925045" pos="108.076616" lane="e_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="f.5" speed="11.261821" pos="305.740536" lane="e_0"/>
        <vehicle id="f.6" speed="11.630001" pos="284.670909" lane="e_0"/>
        <vehicle id="f.7" speed="11.457532" pos="119.534148" lane="e_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="f.5" speed="11.228638" pos="316.969174" lane="e_0"/>
        <vehicle id="f.6" speed="10.737802" pos="295.408710" lane="e_0"/>
        <vehicle id="f.7" speed="11.144855" pos="130.679003" lane="e_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="f.5" speed="10.690445" pos="327.659619" lane="e_0"/>
        <vehicle id="f.6" speed="12.109177" pos="307.517887" lane="e_0"/>
        <vehicle id="f.7" speed="11.114674" pos="141.793677" lane="e_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="f.5" speed="10.581445" pos="338.241064" lane="e_0"/>
        <vehicle id="f.6" speed="11.326118" pos="318.844005" lane="e_0"/>
        <vehicle id="f.7" speed="11.842394" pos="153.636071" lane="e_0"/>
        <vehicle id="f.8" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="f.5" speed="10.347956" pos="348.589020" lane="e_0"/>
        <vehicle id="f.6" speed="10.013006" pos="328.857011" lane="e_0"/>
        <vehicle id="f.7" speed="11.344255" pos="164.980325" lane="e_0"/>
        <vehicle id="f.8" speed="1.562396" pos="6.662396" lane="e_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="f.5" speed="11.507983" pos="360.097003" lane="e_0"/>
        <vehicle id="f.6" speed="10.226233" pos="339.083244" lane="e_0"/>
        <vehicle id="f.7" speed="11.697518" pos="176.677843" lane="e_0"/>
        <vehicle id="f.8" speed="3.646685" pos="10.309081" lane="e_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="f.5" speed="11.303769" pos="371.400773" lane="e_0"/>
        <vehicle id="f.6" speed="11.487948" pos="350.571191" lane="e_0"/>
        <vehicle id="f.7" speed="11.210356" pos="187.888199" lane="e_0"/>
        <vehicle id="f.8" speed="5.401728" pos="15.710809" lane="e_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="f.5" speed="10.339023" pos="381.739796" lane="e_0"/>
        <vehicle id="f.6" speed="11.665938" pos="362.237129" lane="e_0"/>
        <vehicle id="f.7" speed="11.141397" pos="199.029596" lane="e_0"/>
        <vehicle id="f.8" speed="7.343540" pos="23.054349" lane="e_0"/>
        <vehicle id="f.9" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="f.5" speed="11.013738" pos="392.753534" lane="e_0"/>
        <vehicle id="f.6" speed="10.499250" pos="372.736379" lane="e_0"/>
        <vehicle id="f.7" speed="11.135150" pos="210.164746" lane="e_0"/>
        <vehicle id="f.8" speed="8.703177" pos="31.757526" lane="e_0"/>
        <vehicle id="f.9" speed="1.698735" pos="6.798735" lane="e_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="f.5" speed="10.801063" pos="403.554597" lane="e_0"/>
        <vehicle id="f.6" speed="11.088751" pos="383.825129" lane="e_0"/>
        <vehicle id="f.7" speed="11.039752" pos="221.204498" lane="e_0"/>
        <vehicle id="f.8" speed="10.123399" pos="41.880926" lane="e_0"/>
        <vehicle id="f.9" speed="3.271751" pos="10.070486" lane="e_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="f.5" speed="10.757027" pos="414.311624" lane="e_0"/>
        <vehicle id="f.6" speed="11.255534" pos="395.080663" lane="e_0"/>
        <vehicle id="f.7" speed="11.750471" pos="232.954969" lane="e_0"/>
        <vehicle id="f.8" speed="11.478449" pos="53.359374" lane="e_0"/>
        <vehicle id="f.9" speed="4.713841" pos="14.784326" lane="e_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="f.5" speed="11.124585" pos="425.436209" lane="e_0"/>
        <vehicle id="f.6" speed="10.979405" pos="406.060068" lane="e_0"/>
        <vehicle id="f.7" speed="11.198469" pos="244.153438" lane="e_0"/>
        <vehicle id="f.8" speed="12.573838" pos="65.933213" lane="e_0"/>
        <vehicle id="f.9" speed="7.303657" pos="22.087984" lane="e_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="f.10" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.5" speed="10.257142" pos="435.693351" lane="e_0"/>
        <vehicle id="f.6" speed="10.262867" pos="416.322935" lane="e_0"/>
        <vehicle id="f.7" speed="12.119435" pos="256.272873" lane="e_0"/>
        <vehicle id="f.8" speed="12.953538" pos="78.886751" lane="e_0"/>
        <vehicle id="f.9" speed="9.821637" pos="31.909620" lane="e_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="f.10" speed="1.439930" pos="6.539930" lane="e_0"/>
        <vehicle id="f.5" speed="11.218342" pos="446.911694" lane="e_0"/>
        <vehicle id="f.6" speed="10.738532" pos="427.061467" lane="e_0"/>
        <vehicle id="f.7" speed="11.604062" pos="267.876935" lane="e_0"/>
        <vehicle id="f.8" speed="12.139900" pos="91.026651" lane="e_0"/>
        <vehicle id="f.9" speed="10.986322" pos="42.895943" lane="e_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="f.10" speed="3.157217" pos="9.697147" lane="e_0"/>
        <vehicle id="f.5" speed="11.256023" pos="458.167717" lane="e_0"/>
        <vehicle id="f.6" speed="10.605266" pos="437.666733" lane="e_0"/>
        <vehicle id="f.7" speed="11.136912" pos="279.013847" lane="e_0"/>
        <vehicle id="f.8" speed="12.252592" pos="103.279243" lane="e_0"/>
        <vehicle id="f.9" speed="11.562622" pos="54.458565" lane="e_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="f.10" speed="5.610982" pos="15.308129" lane="e_0"/>
        <vehicle id="f.5" speed="11.047757" pos="469.215474" lane="e_0"/>
        <vehicle id="f.6" speed="10.776791" pos="448.443523" lane="e_0"/>
        <vehicle id="f.7" speed="12.112242" pos="291.126089" lane="e_0"/>
        <vehicle id="f.8" speed="12.670883" pos="115.950125" lane="e_0"/>
        <vehicle id="f.9" speed="11.236000" pos="65.694565" lane="e_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="f.10" speed="7.040102" pos="22.348231" lane="e_0"/>
        <vehicle id="f.11" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.5" speed="11.433708" pos="480.649182" lane="e_0"/>
        <vehicle id="f.6" speed="11.681991" pos="460.125514" lane="e_0"/>
        <vehicle id="f.7" speed="12.042992" pos="303.169081" lane="e_0"/>
        <vehicle id="f.8" speed="11.939274" pos="127.889399" lane="e_0"/>
        <vehicle id="f.9" speed="11.352640" pos="77.047205" lane="e_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="f.10" speed="8.963417" pos="31.311648" lane="e_0"/>
        <vehicle id="f.11" speed="2.133449" pos="7.233449" lane="e_0"/>
        <vehicle id="f.5" speed="10.275632" pos="490.924814" lane="e_0"/>
        <vehicle id="f.6" speed="11.885017" pos="472.010532" lane="e_0"/>
        <vehicle id="f.7" speed="11.160691" pos="314.329772" lane="e_0"/>
        <vehicle id="f.8" speed="12.337723" pos="140.227122" lane="e_0"/>
        <vehicle id="f.9" speed="11.746906" pos="88.794111" lane="e_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="f.10" speed="10.347473" pos="41.659121" lane="e_0"/>
        <vehicle id="f.11" speed="3.471382" pos="10.704831" lane="e_0"/>
        <vehicle id="f.6" speed="10.306040" pos="482.316572" lane="e_0"/>
        <vehicle id="f.7" speed="11.747851" pos="326.077623" lane="e_0"/>
        <vehicle id="f.8" speed="12.719204" pos="152.946326" lane="e_0"/>
        <vehicle id="f.9" speed="11.606295" pos="100.400406" lane="e_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="f.10" speed="12.274958" pos="53.934080" lane="e_0"/>
        <vehicle id="f.11" speed="5.270551" pos="15.975381" lane="e_0"/>
        <vehicle id="f.12" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.6" speed="12.121673" pos="494.438245" lane="e_0"/>
        <vehicle id="f.7" speed="11.193603" pos="337.271226" lane="e_0"/>
        <vehicle id="f.8" speed="11.740014" pos="164.686340" lane="e_0"/>
        <vehicle id="f.9" speed="11.076200" pos="111.476605" lane="e_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="f.10" speed="14.447119" pos="68.381199" lane="e_0"/>
        <vehicle id="f.11" speed="6.771851" pos="22.747232" lane="e_0"/>
        <vehicle id="f.12" speed="2.409678" pos="7.509678" lane="e_0"/>
        <vehicle id="f.7" speed="11.604195" pos="348.875421" lane="e_0"/>
        <vehicle id="f.8" speed="11.894824" pos="176.581165" lane="e_0"/>
        <vehicle id="f.9" speed="10.949981" pos="122.426587" lane="e_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="f.10" speed="14.160093" pos="82.541292" lane="e_0"/>
        <vehicle id="f.11" speed="8.316280" pos="31.063512" lane="e_0"/>
        <vehicle id="f.12" speed="4.957809" pos="12.467488" lane="e_0"/>
        <vehicle id="f.7" speed="11.565295" pos="360.440715" lane="e_0"/>
        <vehicle id="f.8" speed="13.008823" pos="189.589988" lane="e_0"/>
        <vehicle id="f.9" speed="11.747260" pos="134.173846" lane="e_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="f.10" speed="13.914009" pos="96.455301" lane="e_0"/>
        <vehicle id="f.11" speed="10.078765" pos="41.142278" lane="e_0"/>
        <vehicle id="f.12" speed="6.681659" pos="19.149147" lane="e_0"/>
        <vehicle id="f.7" speed="12.124890" pos="372.565606" lane="e_0"/>
        <vehicle id="f.8" speed="12.959243" pos="202.549231" lane="e_0"/>
        <vehicle id="f.9" speed="10.639750" pos="144.813597" lane="e_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="f.10" speed="14.125279" pos="110.580579" lane="e_0"/>
        <vehicle id="f.11" speed="11.621956" pos="52.764234" lane="e_0"/>
        <vehicle id="f.12" speed="8.730178" pos="27.879325" lane="e_0"/>
        <vehicle id="f.7" speed="11.330609" pos="383.896215" lane="e_0"/>
        <vehicle id="f.8" speed="12.340188" pos="214.889420" lane="e_0"/>
        <vehicle id="f.9" speed="11.630300" pos="156.443897" lane="e_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="f.10" speed="14.442247" pos="125.022827" lane="e_0"/>
        <vehicle id="f.11" speed="14.026787" pos="66.791021" lane="e_0"/>
        <vehicle id="f.12" speed="10.777180" pos="38.656505" lane="e_0"/>
        <vehicle id="f.7" speed="11.750926" pos="395.647141" lane="e_0"/>
        <vehicle id="f.8" speed="12.352725" pos="227.242145" lane="e_0"/>
        <vehicle id="f.9" speed="11.222187" pos="167.666084" lane="e_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="f.10" speed="14.813003" pos="139.835829" lane="e_0"/>
        <vehicle id="f.11" speed="14.099688" pos="80.890709" lane="e_0"/>
        <vehicle id="f.12" speed="12.171613" pos="50.828118" lane="e_0"/>
        <vehicle id="f.7" speed="11.584395" pos="407.231536" lane="e_0"/>
        <vehicle id="f.8" speed="11.737776" pos="238.979921" lane="e_0"/>
        <vehicle id="f.9" speed="11.795090" pos="179.461174" lane="e_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="f.10" speed="14.923403" pos="154.759232" lane="e_0"/>
        <vehicle id="f.11" speed="14.168944" pos="95.059653" lane="e_0"/>
        <vehicle id="f.12" speed="14.160385" pos="64.988503" lane="e_0"/>
        <vehicle id="f.7" speed="11.091504" pos="418.323040" lane="e_0"/>
        <vehicle id="f.8" speed="12.860890" pos="251.840811" lane="e_0"/>
        <vehicle id="f.9" speed="11.105756" pos="190.566930" lane="e_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="f.10" speed="14.780192" pos="169.539424" lane="e_0"/>
        <vehicle id="f.11" speed="14.007884" pos="109.067537" lane="e_0"/>
        <vehicle id="f.12" speed="14.223884" pos="79.212387" lane="e_0"/>
        <vehicle id="f.7" speed="11.252637" pos="429.575677" lane="e_0"/>
        <vehicle id="f.8" speed="12.885592" pos="264.726403" lane="e_0"/>
        <vehicle id="f.9" speed="10.782764" pos="201.349695" lane="e_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="f.10" speed="14.338298" pos="183.877722" lane="e_0"/>
        <vehicle id="f.11" speed="13.326300" pos="122.393837" lane="e_0"/>
        <vehicle id="f.12" speed="14.110372" pos="93.322759" lane="e_0"/>
        <vehicle id="f.7" speed="11.064263" pos="440.639941" lane="e_0"/>
        <vehicle id="f.8" speed="11.900262" pos="276.626665" lane="e_0"/>
        <vehicle id="f.9" speed="10.688941" pos="212.038635" lane="e_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="f.10" speed="13.339555" pos="197.217278" lane="e_0"/>
        <vehicle id="f.11" speed="13.056446" pos="135.450283" lane="e_0"/>
        <vehicle id="f.12" speed="13.813781" pos="107.136539" lane="e_0"/>
        <vehicle id="f.7" speed="11.104884" pos="451.744825" lane="e_0"/>
        <vehicle id="f.8" speed="11.892783" pos="288.519448" lane="e_0"/>
        <vehicle id="f.9" speed="11.034035" pos="223.072670" lane="e_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="f.10" speed="13.096658" pos="210.313936" lane="e_0"/>
        <vehicle id="f.11" speed="13.240986" pos="148.691270" lane="e_0"/>
        <vehicle id="f.12" speed="13.994259" pos="121.130798" lane="e_0"/>
        <vehicle id="f.7" speed="11.052730" pos="462.797555" lane="e_0"/>
        <vehicle id="f.8" speed="12.920511" pos="301.439959" lane="e_0"/>
        <vehicle id="f.9" speed="11.649665" pos="234.722335" lane="e_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="f.10" speed="12.824883" pos="223.138819" lane="e_0"/>
        <vehicle id="f.11" speed="13.490728" pos="162.181997" lane="e_0"/>
        <vehicle id="f.12" speed="14.143261" pos="135.274059" lane="e_0"/>
        <vehicle id="f.7" speed="11.026798" pos="473.824353" lane="e_0"/>
        <vehicle id="f.8" speed="12.724567" pos="314.164526" lane="e_0"/>
        <vehicle id="f.9" speed="11.691467" pos="246.413802" lane="e_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="f.10" speed="12.280120" pos="235.418939" lane="e_0"/>
        <vehicle id="f.11" speed="13.577509" pos="175.759507" lane="e_0"/>
        <vehicle id="f.12" speed="14.025839" pos="149.299897" lane="e_0"/>
        <vehicle id="f.13" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.7" speed="11.672435" pos="485.496788" lane="e_0"/>
        <vehicle id="f.8" speed="12.726299" pos="326.890825" lane="e_0"/>
        <vehicle id="f.9" speed="10.852023" pos="257.265825" lane="e_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="f.10" speed="11.063214" pos="246.482153" lane="e_0"/>
        <vehicle id="f.11" speed="13.593258" pos="189.352765" lane="e_0"/>
        <vehicle id="f.12" speed="14.286117" pos="163.586014" lane="e_0"/>
        <vehicle id="f.13" speed="2.569352" pos="7.669352" lane="e_0"/>
        <vehicle id="f.7" speed="11.182101" pos="496.678889" lane="e_0"/>
        <vehicle id="f.8" speed="11.898182" pos="338.789007" lane="e_0"/>
        <vehicle id="f.9" speed="11.461867" pos="268.727692" lane="e_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="f.10" speed="11.965966" pos="258.448119" lane="e_0"/>
        <vehicle id="f.11" speed="13.160009" pos="202.512774" lane="e_0"/>
        <vehicle id="f.12" speed="14.189714" pos="177.775728" lane="e_0"/>
        <vehicle id="f.13" speed="4.925268" pos="12.594620" lane="e_0"/>
        <vehicle id="f.8" speed="12.363110" pos="351.152118" lane="e_0"/>
        <vehicle id="f.9" speed="11.128658" pos="279.856349" lane="e_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="f.10" speed="11.593552" pos="270.041671" lane="e_0"/>
        <vehicle id="f.11" speed="13.356952" pos="215.869726" lane="e_0"/>
        <vehicle id="f.12" speed="14.084947" pos="191.860675" lane="e_0"/>
        <vehicle id="f.13" speed="6.774841" pos="19.369461" lane="e_0"/>
        <vehicle id="f.8" speed="12.298277" pos="363.450394" lane="e_0"/>
        <vehicle id="f.9" speed="11.070307" pos="290.926657" lane="e_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="f.10" speed="11.610959" pos="281.652630" lane="e_0"/>
        <vehicle id="f.11" speed="13.189925" pos="229.059652" lane="e_0"/>
        <vehicle id="f.12" speed="13.041368" pos="204.902043" lane="e_0"/>
        <vehicle id="f.13" speed="9.281449" pos="28.650910" lane="e_0"/>
        <vehicle id="f.8" speed="12.105348" pos="375.555742" lane="e_0"/>
        <vehicle id="f.9" speed="11.081130" pos="302.007787" lane="e_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="f.10" speed="10.482359" pos="292.134989" lane="e_0"/>
        <vehicle id="f.11" speed="13.007086" pos="242.066738" lane="e_0"/>
        <vehicle id="f.12" speed="13.071772" pos="217.973815" lane="e_0"/>
        <vehicle id="f.13" speed="10.967541" pos="39.618451" lane="e_0"/>
        <vehicle id="f.8" speed="12.860707" pos="388.416449" lane="e_0"/>
        <vehicle id="f.9" speed="11.027313" pos="313.035100" lane="e_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="f.10" speed="11.014626" pos="303.149615" lane="e_0"/>
        <vehicle id="f.11" speed="13.126522" pos="255.193260" lane="e_0"/>
        <vehicle id="f.12" speed="12.964893" pos="230.938709" lane="e_0"/>
        <vehicle id="f.13" speed="12.292296" pos="51.910747" lane="e_0"/>
        <vehicle id="f.8" speed="11.797600" pos="400.214049" lane="e_0"/>
        <vehicle id="f.9" speed="11.878792" pos="324.913892" lane="e_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="f.10" speed="11.491747" pos="314.641362" lane="e_0"/>
        <vehicle id="f.11" speed="14.215173" pos="269.408432" lane="e_0"/>
        <vehicle id="f.12" speed="13.223362" pos="244.162071" lane="e_0"/>
        <vehicle id="f.13" speed="14.627088" pos="66.537835" lane="e_0"/>
        <vehicle id="f.8" speed="12.315397" pos="412.529447" lane="e_0"/>
        <vehicle id="f.9" speed="11.412357" pos="336.326249" lane="e_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="f.10" speed="11.261137" pos="325.902499" lane="e_0"/>
        <vehicle id="f.11" speed="13.391600" pos="282.800033" lane="e_0"/>
        <vehicle id="f.12" speed="13.402634" pos="257.564705" lane="e_0"/>
        <vehicle id="f.13" speed="15.389662" pos="81.927497" lane="e_0"/>
        <vehicle id="f.8" speed="11.751035" pos="424.280482" lane="e_0"/>
        <vehicle id="f.9" speed="11.699119" pos="348.025368" lane="e_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="f.10" speed="11.829599" pos="337.732098" lane="e_0"/>
        <vehicle id="f.11" speed="13.095063" pos="295.895095" lane="e_0"/>
        <vehicle id="f.12" speed="14.462182" pos="272.026887" lane="e_0"/>
        <vehicle id="f.13" speed="15.566756" pos="97.494252" lane="e_0"/>
        <vehicle id="f.8" speed="12.363597" pos="436.644079" lane="e_0"/>
        <vehicle id="f.9" speed="11.384780" pos="359.410148" lane="e_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="f.10" speed="11.384461" pos="349.116559" lane="e_0"/>
        <vehicle id="f.11" speed="13.273714" pos="309.168810" lane="e_0"/>
        <vehicle id="f.12" speed="12.724579" pos="284.751466" lane="e_0"/>
        <vehicle id="f.13" speed="14.625945" pos="112.120197" lane="e_0"/>
        <vehicle id="f.8" speed="12.858463" pos="449.502542" lane="e_0"/>
        <vehicle id="f.9" speed="11.729834" pos="371.139981" lane="e_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="f.10" speed="12.519020" pos="361.635579" lane="e_0"/>
        <vehicle id="f.11" speed="13.771128" pos="322.939938" lane="e_0"/>
        <vehicle id="f.12" speed="13.317993" pos="298.069459" lane="e_0"/>
        <vehicle id="f.13" speed="15.287544" pos="127.407741" lane="e_0"/>
        <vehicle id="f.8" speed="12.414817" pos="461.917359" lane="e_0"/>
        <vehicle id="f.9" speed="11.102741" pos="382.242723" lane="e_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="f.10" speed="11.754569" pos="373.390147" lane="e_0"/>
        <vehicle id="f.11" speed="13.340254" pos="336.280192" lane="e_0"/>
        <vehicle id="f.12" speed="13.958950" pos="312.028409" lane="e_0"/>
        <vehicle id="f.13" speed="14.598855" pos="142.006596" lane="e_0"/>
        <vehicle id="f.8" speed="12.843480" pos="474.760839" lane="e_0"/>
        <vehicle id="f.9" speed="11.149557" pos="393.392280" lane="e_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="f.10" speed="11.010537" pos="384.400685" lane="e_0"/>
        <vehicle id="f.11" speed="13.469081" pos="349.749273" lane="e_0"/>
        <vehicle id="f.12" speed="13.881991" pos="325.910400" lane="e_0"/>
        <vehicle id="f.13" speed="15.310971" pos="157.317567" lane="e_0"/>
        <vehicle id="f.8" speed="12.503599" pos="487.264438" lane="e_0"/>
        <vehicle id="f.9" speed="11.716257" pos="405.108537" lane="e_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="f.10" speed="12.082297" pos="396.482982" lane="e_0"/>
        <vehicle id="f.11" speed="14.064043" pos="363.813317" lane="e_0"/>
        <vehicle id="f.12" speed="12.941515" pos="338.851916" lane="e_0"/>
        <vehicle id="f.13" speed="15.320356" pos="172.637922" lane="e_0"/>
        <vehicle id="f.8" speed="12.073776" pos="499.338214" lane="e_0"/>
        <vehicle id="f.9" speed="10.962632" pos="416.071169" lane="e_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="f.10" speed="10.706164" pos="407.189145" lane="e_0"/>
        <vehicle id="f.11" speed="12.978424" pos="376.791741" lane="e_0"/>
        <vehicle id="f.12" speed="14.236297" pos="353.088212" lane="e_0"/>
        <vehicle id="f.13" speed="14.912366" pos="187.550288" lane="e_0"/>
        <vehicle id="f.9" speed="11.626849" pos="427.698018" lane="e_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="f.10" speed="11.111535" pos="418.300681" lane="e_0"/>
        <vehicle id="f.11" speed="14.029201" pos="390.820942" lane="e_0"/>
        <vehicle id="f.12" speed="13.197236" pos="366.285449" lane="e_0"/>
        <vehicle id="f.13" speed="14.860059" pos="202.410347" lane="e_0"/>
        <vehicle id="f.9" speed="11.191786" pos="438.889804" lane="e_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="f.10" speed="10.706447" pos="429.007127" lane="e_0"/>
        <vehicle id="f.11" speed="13.822232" pos="404.643174" lane="e_0"/>
        <vehicle id="f.12" speed="13.996348" pos="380.281796" lane="e_0"/>
        <vehicle id="f.13" speed="14.843972" pos="217.254319" lane="e_0"/>
        <vehicle id="f.9" speed="11.009057" pos="449.898861" lane="e_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="f.10" speed="11.568563" pos="440.575690" lane="e_0"/>
        <vehicle id="f.11" speed="12.156250" pos="416.799424" lane="e_0"/>
        <vehicle id="f.12" speed="13.802608" pos="394.084404" lane="e_0"/>
        <vehicle id="f.13" speed="14.780158" pos="232.034477" lane="e_0"/>
        <vehicle id="f.9" speed="11.466804" pos="461.365665" lane="e_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="f.10" speed="11.117559" pos="451.693249" lane="e_0"/>
        <vehicle id="f.11" speed="12.739102" pos="429.538527" lane="e_0"/>
        <vehicle id="f.12" speed="11.962380" pos="406.046784" lane="e_0"/>
        <vehicle id="f.13" speed="15.072859" pos="247.107336" lane="e_0"/>
        <vehicle id="f.9" speed="11.719304" pos="473.084969" lane="e_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="f.10" speed="11.257938" pos="462.951187" lane="e_0"/>
        <vehicle id="f.11" speed="11.637188" pos="441.175715" lane="e_0"/>
        <vehicle id="f.12" speed="12.703495" pos="418.750279" lane="e_0"/>
        <vehicle id="f.13" speed="14.982655" pos="262.089991" lane="e_0"/>
        <vehicle id="f.9" speed="10.938738" pos="484.023707" lane="e_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="f.10" speed="11.191540" pos="474.142727" lane="e_0"/>
        <vehicle id="f.11" speed="11.769387" pos="452.945102" lane="e_0"/>
        <vehicle id="f.12" speed="12.266148" pos="431.016428" lane="e_0"/>
        <vehicle id="f.13" speed="15.526513" pos="277.616503" lane="e_0"/>
        <vehicle id="f.9" speed="11.494648" pos="495.518355" lane="e_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="f.10" speed="11.037333" pos="485.180060" lane="e_0"/>
        <vehicle id="f.11" speed="11.294499" pos="464.239602" lane="e_0"/>
        <vehicle id="f.12" speed="12.163630" pos="443.180057" lane="e_0"/>
        <vehicle id="f.13" speed="14.319238" pos="291.935741" lane="e_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="f.10" speed="12.955068" pos="498.135128" lane="e_0"/>
        <vehicle id="f.11" speed="11.807019" pos="476.046621" lane="e_0"/>
        <vehicle id="f.12" speed="11.081699" pos="454.261757" lane="e_0"/>
        <vehicle id="f.13" speed="14.935279" pos="306.871020" lane="e_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="f.11" speed="12.502172" pos="488.548793" lane="e_0"/>
        <vehicle id="f.12" speed="12.242712" pos="466.504469" lane="e_0"/>
        <vehicle id="f.13" speed="15.217449" pos="322.088469" lane="e_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="f.12" speed="12.147929" pos="478.652398" lane="e_0"/>
        <vehicle id="f.13" speed="15.235513" pos="337.323982" lane="e_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="f.12" speed="14.225461" pos="492.877859" lane="e_0"/>
        <vehicle id="f.13" speed="15.448223" pos="352.772205" lane="e_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="f.13" speed="14.414316" pos="367.186522" lane="e_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="f.13" speed="14.309358" pos="381.495879" lane="e_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="f.13" speed="14.686362" pos="396.182241" lane="e_0"/>
        <vehicle id="f.14" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="f.13" speed="14.371183" pos="410.553425" lane="e_0"/>
        <vehicle id="f.14" speed="1.313400" pos="6.413400" lane="e_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="f.13" speed="14.419459" pos="424.972883" lane="e_0"/>
        <vehicle id="f.14" speed="2.873902" pos="9.287303" lane="e_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="f.13" speed="14.869554" pos="439.842437" lane="e_0"/>
        <vehicle id="f.14" speed="5.036243" pos="14.323545" lane="e_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="f.13" speed="14.366373" pos="454.208810" lane="e_0"/>
        <vehicle id="f.14" speed="6.987571" pos="21.311116" lane="e_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="f.13" speed="14.346015" pos="468.554825" lane="e_0"/>
        <vehicle id="f.14" speed="9.554939" pos="30.866055" lane="e_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="f.13" speed="14.476728" pos="483.031553" lane="e_0"/>
        <vehicle id="f.14" speed="12.068293" pos="42.934348" lane="e_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="f.13" speed="15.571923" pos="498.603476" lane="e_0"/>
        <vehicle id="f.14" speed="13.599903" pos="56.534252" lane="e_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="f.14" speed="13.486724" pos="70.020976" lane="e_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="f.14" speed="13.638136" pos="83.659111" lane="e_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="f.14" speed="13.026335" pos="96.685446" lane="e_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="f.14" speed="13.307044" pos="109.992491" lane="e_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="f.14" speed="13.736254" pos="123.728745" lane="e_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="f.14" speed="12.898196" pos="136.626941" lane="e_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="f.14" speed="13.283685" pos="149.910626" lane="e_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="f.14" speed="13.417616" pos="163.328242" lane="e_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="f.14" speed="13.205585" pos="176.533828" lane="e_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="f.14" speed="12.745405" pos="189.279232" lane="e_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="f.14" speed="12.535536" pos="201.814768" lane="e_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="f.14" speed="12.740676" pos="214.555444" lane="e_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="f.14" speed="13.489672" pos="228.045116" lane="e_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="f.14" speed="12.880656" pos="240.925772" lane="e_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="f.14" speed="13.695916" pos="254.621688" lane="e_0"/>
        <vehicle id="f.15" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="f.14" speed="13.451437" pos="268.073125" lane="e_0"/>
        <vehicle id="f.15" speed="1.449865" pos="6.549865" lane="e_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="f.14" speed="12.982688" pos="281.055813" lane="e_0"/>
        <vehicle id="f.15" speed="3.430814" pos="9.980679" lane="e_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="f.14" speed="12.715375" pos="293.771188" lane="e_0"/>
        <vehicle id="f.15" speed="5.184309" pos="15.164988" lane="e_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="f.14" speed="12.692330" pos="306.463518" lane="e_0"/>
        <vehicle id="f.15" speed="7.379283" pos="22.544271" lane="e_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="f.14" speed="13.277640" pos="319.741158" lane="e_0"/>
        <vehicle id="f.15" speed="8.706667" pos="31.250938" lane="e_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="f.14" speed="12.631370" pos="332.372529" lane="e_0"/>
        <vehicle id="f.15" speed="11.023550" pos="42.274488" lane="e_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="f.14" speed="12.761353" pos="345.133881" lane="e_0"/>
        <vehicle id="f.15" speed="12.339379" pos="54.613867" lane="e_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="f.14" speed="13.589143" pos="358.723024" lane="e_0"/>
        <vehicle id="f.15" speed="11.813435" pos="66.427302" lane="e_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="f.14" speed="12.819623" pos="371.542647" lane="e_0"/>
        <vehicle id="f.15" speed="12.091378" pos="78.518680" lane="e_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="f.14" speed="12.625665" pos="384.168312" lane="e_0"/>
        <vehicle id="f.15" speed="11.668606" pos="90.187286" lane="e_0"/>
        <vehicle id="f.16" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="f.14" speed="13.482525" pos="397.650837" lane="e_0"/>
        <vehicle id="f.15" speed="11.928173" pos="102.115459" lane="e_0"/>
        <vehicle id="f.16" speed="2.119538" pos="7.219538" lane="e_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="f.14" speed="13.553282" pos="411.204119" lane="e_0"/>
        <vehicle id="f.15" speed="11.601578" pos="113.717036" lane="e_0"/>
        <vehicle id="f.16" speed="4.032788" pos="11.252325" lane="e_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="f.14" speed="13.296201" pos="424.500320" lane="e_0"/>
        <vehicle id="f.15" speed="12.442216" pos="126.159253" lane="e_0"/>
        <vehicle id="f.16" speed="5.736777" pos="16.989102" lane="e_0"/>
        <vehicle id="f.17" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="f.14" speed="12.829609" pos="437.329929" lane="e_0"/>
        <vehicle id="f.15" speed="12.701536" pos="138.860789" lane="e_0"/>
        <vehicle id="f.16" speed="8.241380" pos="25.230482" lane="e_0"/>
        <vehicle id="f.17" speed="1.551834" pos="6.651834" lane="e_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="f.14" speed="12.995753" pos="450.325682" lane="e_0"/>
        <vehicle id="f.15" speed="12.425731" pos="151.286520" lane="e_0"/>
        <vehicle id="f.16" speed="9.766366" pos="34.996847" lane="e_0"/>
        <vehicle id="f.17" speed="3.455749" pos="10.107583" lane="e_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="f.14" speed="13.558853" pos="463.884535" lane="e_0"/>
        <vehicle id="f.15" speed="12.765726" pos="164.052246" lane="e_0"/>
        <vehicle id="f.16" speed="11.872059" pos="46.868907" lane="e_0"/>
        <vehicle id="f.17" speed="5.536288" pos="15.643872" lane="e_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="f.14" speed="13.716619" pos="477.601154" lane="e_0"/>
        <vehicle id="f.15" speed="11.593434" pos="175.645681" lane="e_0"/>
        <vehicle id="f.16" speed="11.666915" pos="58.535821" lane="e_0"/>
        <vehicle id="f.17" speed="7.440291" pos="23.084162" lane="e_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="f.14" speed="12.642749" pos="490.243902" lane="e_0"/>
        <vehicle id="f.15" speed="12.795122" pos="188.440802" lane="e_0"/>
        <vehicle id="f.16" speed="11.103601" pos="69.639422" lane="e_0"/>
        <vehicle id="f.17" speed="8.917207" pos="32.001370" lane="e_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="f.15" speed="12.341060" pos="200.781863" lane="e_0"/>
        <vehicle id="f.16" speed="11.088069" pos="80.727491" lane="e_0"/>
        <vehicle id="f.17" speed="10.627656" pos="42.629026" lane="e_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="f.15" speed="12.697331" pos="213.479194" lane="e_0"/>
        <vehicle id="f.16" speed="11.193954" pos="91.921445" lane="e_0"/>
        <vehicle id="f.17" speed="12.547002" pos="55.176028" lane="e_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="f.15" speed="11.835038" pos="225.314232" lane="e_0"/>
        <vehicle id="f.16" speed="11.752197" pos="103.673642" lane="e_0"/>
        <vehicle id="f.17" speed="12.977573" pos="68.153600" lane="e_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="f.15" speed="12.065546" pos="237.379778" lane="e_0"/>
        <vehicle id="f.16" speed="11.972089" pos="115.645731" lane="e_0"/>
        <vehicle id="f.17" speed="12.313108" pos="80.466708" lane="e_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="f.15" speed="12.248851" pos="249.628629" lane="e_0"/>
        <vehicle id="f.16" speed="11.884018" pos="127.529749" lane="e_0"/>
        <vehicle id="f.17" speed="12.986825" pos="93.453534" lane="e_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="f.15" speed="11.912408" pos="261.541037" lane="e_0"/>
        <vehicle id="f.16" speed="11.921128" pos="139.450877" lane="e_0"/>
        <vehicle id="f.17" speed="12.608793" pos="106.062327" lane="e_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="f.15" speed="12.294530" pos="273.835567" lane="e_0"/>
        <vehicle id="f.16" speed="11.537619" pos="150.988496" lane="e_0"/>
        <vehicle id="f.17" speed="12.917903" pos="118.980230" lane="e_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="f.15" speed="11.849908" pos="285.685475" lane="e_0"/>
        <vehicle id="f.16" speed="10.935594" pos="161.924090" lane="e_0"/>
        <vehicle id="f.17" speed="11.843053" pos="130.823283" lane="e_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="f.15" speed="12.156487" pos="297.841962" lane="e_0"/>
        <vehicle id="f.16" speed="11.544224" pos="173.468313" lane="e_0"/>
        <vehicle id="f.17" speed="12.393575" pos="143.216858" lane="e_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="f.15" speed="12.575207" pos="310.417169" lane="e_0"/>
        <vehicle id="f.16" speed="11.859216" pos="185.327529" lane="e_0"/>
        <vehicle id="f.17" speed="12.347167" pos="155.564025" lane="e_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="f.15" speed="12.363069" pos="322.780238" lane="e_0"/>
        <vehicle id="f.16" speed="11.557568" pos="196.885098" lane="e_0"/>
        <vehicle id="f.17" speed="12.096340" pos="167.660366" lane="e_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="f.15" speed="12.049003" pos="334.829241" lane="e_0"/>
        <vehicle id="f.16" speed="11.533369" pos="208.418467" lane="e_0"/>
        <vehicle id="f.17" speed="12.530685" pos="180.191050" lane="e_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="f.15" speed="11.588383" pos="346.417624" lane="e_0"/>
        <vehicle id="f.16" speed="11.995753" pos="220.414220" lane="e_0"/>
        <vehicle id="f.17" speed="13.016347" pos="193.207398" lane="e_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="f.15" speed="11.864598" pos="358.282221" lane="e_0"/>
        <vehicle id="f.16" speed="11.578321" pos="231.992541" lane="e_0"/>
        <vehicle id="f.17" speed="12.275298" pos="205.482695" lane="e_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="f.15" speed="12.067048" pos="370.349269" lane="e_0"/>
        <vehicle id="f.16" speed="11.735097" pos="243.727639" lane="e_0"/>
        <vehicle id="f.17" speed="12.852683" pos="218.335379" lane="e_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="f.15" speed="11.788234" pos="382.137504" lane="e_0"/>
        <vehicle id="f.16" speed="11.618003" pos="255.345642" lane="e_0"/>
        <vehicle id="f.17" speed="11.995495" pos="230.330873" lane="e_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="f.15" speed="12.764556" pos="394.902060" lane="e_0"/>
        <vehicle id="f.16" speed="11.587715" pos="266.933357" lane="e_0"/>
        <vehicle id="f.17" speed="12.570981" pos="242.901854" lane="e_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="f.15" speed="11.779792" pos="406.681852" lane="e_0"/>
        <vehicle id="f.16" speed="11.460070" pos="278.393428" lane="e_0"/>
        <vehicle id="f.17" speed="12.456635" pos="255.358489" lane="e_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="f.15" speed="11.649878" pos="418.331730" lane="e_0"/>
        <vehicle id="f.16" speed="12.114714" pos="290.508142" lane="e_0"/>
        <vehicle id="f.17" speed="12.236331" pos="267.594820" lane="e_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="f.15" speed="11.866291" pos="430.198021" lane="e_0"/>
        <vehicle id="f.16" speed="11.964960" pos="302.473102" lane="e_0"/>
        <vehicle id="f.17" speed="12.391131" pos="279.985951" lane="e_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="f.15" speed="11.656504" pos="441.854525" lane="e_0"/>
        <vehicle id="f.16" speed="11.978991" pos="314.452092" lane="e_0"/>
        <vehicle id="f.17" speed="12.870251" pos="292.856202" lane="e_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="f.15" speed="11.805954" pos="453.660479" lane="e_0"/>
        <vehicle id="f.16" speed="10.943362" pos="325.395454" lane="e_0"/>
        <vehicle id="f.17" speed="12.067432" pos="304.923634" lane="e_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="f.15" speed="12.416431" pos="466.076911" lane="e_0"/>
        <vehicle id="f.16" speed="12.112709" pos="337.508163" lane="e_0"/>
        <vehicle id="f.17" speed="11.308073" pos="316.231707" lane="e_0"/>
        <vehicle id="f.18" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="f.15" speed="12.341805" pos="478.418716" lane="e_0"/>
        <vehicle id="f.16" speed="11.641330" pos="349.149493" lane="e_0"/>
        <vehicle id="f.17" speed="12.443146" pos="328.674853" lane="e_0"/>
        <vehicle id="f.18" speed="1.817457" pos="6.917457" lane="e_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="f.15" speed="12.860909" pos="491.279625" lane="e_0"/>
        <vehicle id="f.16" speed="11.001296" pos="360.150790" lane="e_0"/>
        <vehicle id="f.17" speed="11.075312" pos="339.750165" lane="e_0"/>
        <vehicle id="f.18" speed="4.059456" pos="10.976913" lane="e_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="f.16" speed="11.331441" pos="371.482231" lane="e_0"/>
        <vehicle id="f.17" speed="11.003118" pos="350.753283" lane="e_0"/>
        <vehicle id="f.18" speed="6.104122" pos="17.081036" lane="e_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="f.16" speed="12.134147" pos="383.616378" lane="e_0"/>
        <vehicle id="f.17" speed="11.644599" pos="362.397882" lane="e_0"/>
        <vehicle id="f.18" speed="8.555103" pos="25.636139" lane="e_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="f.16" speed="11.837621" pos="395.453999" lane="e_0"/>
        <vehicle id="f.17" speed="11.432960" pos="373.830842" lane="e_0"/>
        <vehicle id="f.18" speed="10.001177" pos="35.637316" lane="e_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="f.16" speed="11.356763" pos="406.810762" lane="e_0"/>
        <vehicle id="f.17" speed="12.359739" pos="386.190580" lane="e_0"/>
        <vehicle id="f.18" speed="11.561380" pos="47.198696" lane="e_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="f.16" speed="11.129418" pos="417.940180" lane="e_0"/>
        <vehicle id="f.17" speed="10.816469" pos="397.007050" lane="e_0"/>
        <vehicle id="f.18" speed="12.499932" pos="59.698628" lane="e_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="f.16" speed="11.533859" pos="429.474039" lane="e_0"/>
        <vehicle id="f.17" speed="11.214923" pos="408.221973" lane="e_0"/>
        <vehicle id="f.18" speed="12.540944" pos="72.239572" lane="e_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="f.16" speed="11.808482" pos="441.282522" lane="e_0"/>
        <vehicle id="f.17" speed="11.069243" pos="419.291216" lane="e_0"/>
        <vehicle id="f.18" speed="12.922694" pos="85.162266" lane="e_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="f.16" speed="11.130235" pos="452.412756" lane="e_0"/>
        <vehicle id="f.17" speed="12.517421" pos="431.808637" lane="e_0"/>
        <vehicle id="f.18" speed="12.448636" pos="97.610903" lane="e_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="f.16" speed="11.228351" pos="463.641107" lane="e_0"/>
        <vehicle id="f.17" speed="10.875270" pos="442.683907" lane="e_0"/>
        <vehicle id="f.18" speed="11.806135" pos="109.417037" lane="e_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="f.16" speed="12.078708" pos="475.719815" lane="e_0"/>
        <vehicle id="f.17" speed="11.071291" pos="453.755198" lane="e_0"/>
        <vehicle id="f.18" speed="12.328685" pos="121.745722" lane="e_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="f.16" speed="11.635789" pos="487.355604" lane="e_0"/>
        <vehicle id="f.17" speed="11.839107" pos="465.594304" lane="e_0"/>
        <vehicle id="f.18" speed="12.612799" pos="134.358521" lane="e_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="f.16" speed="11.037780" pos="498.393384" lane="e_0"/>
        <vehicle id="f.17" speed="11.480501" pos="477.074806" lane="e_0"/>
        <vehicle id="f.18" speed="12.621292" pos="146.979813" lane="e_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="f.17" speed="11.179128" pos="488.253934" lane="e_0"/>
        <vehicle id="f.18" speed="11.991312" pos="158.971125" lane="e_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="f.18" speed="12.769487" pos="171.740612" lane="e_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="f.18" speed="12.789439" pos="184.530051" lane="e_0"/>
        <vehicle id="f.19" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="f.18" speed="12.246354" pos="196.776405" lane="e_0"/>
        <vehicle id="f.19" speed="2.140929" pos="7.240929" lane="e_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="f.18" speed="12.404726" pos="209.181131" lane="e_0"/>
        <vehicle id="f.19" speed="3.680439" pos="10.921368" lane="e_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="f.18" speed="12.931617" pos="222.112748" lane="e_0"/>
        <vehicle id="f.19" speed="5.914867" pos="16.836236" lane="e_0"/>
        <vehicle id="f.20" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="f.18" speed="12.898729" pos="235.011477" lane="e_0"/>
        <vehicle id="f.19" speed="8.378854" pos="25.215089" lane="e_0"/>
        <vehicle id="f.20" speed="1.600581" pos="6.700581" lane="e_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="f.18" speed="12.336517" pos="247.347994" lane="e_0"/>
        <vehicle id="f.19" speed="10.008351" pos="35.223441" lane="e_0"/>
        <vehicle id="f.20" speed="3.182020" pos="9.882601" lane="e_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="f.18" speed="11.753678" pos="259.101672" lane="e_0"/>
        <vehicle id="f.19" speed="11.597634" pos="46.821075" lane="e_0"/>
        <vehicle id="f.20" speed="5.776977" pos="15.659578" lane="e_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="f.18" speed="12.764292" pos="271.865964" lane="e_0"/>
        <vehicle id="f.19" speed="13.620771" pos="60.441846" lane="e_0"/>
        <vehicle id="f.20" speed="7.950151" pos="23.609729" lane="e_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="f.18" speed="12.996581" pos="284.862545" lane="e_0"/>
        <vehicle id="f.19" speed="15.476086" pos="75.917932" lane="e_0"/>
        <vehicle id="f.20" speed="9.664048" pos="33.273778" lane="e_0"/>
        <vehicle id="f.21" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="f.18" speed="11.890016" pos="296.752562" lane="e_0"/>
        <vehicle id="f.19" speed="15.501500" pos="91.419432" lane="e_0"/>
        <vehicle id="f.20" speed="12.045235" pos="45.319013" lane="e_0"/>
        <vehicle id="f.21" speed="1.975329" pos="7.075329" lane="e_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="f.18" speed="12.494488" pos="309.247050" lane="e_0"/>
        <vehicle id="f.19" speed="15.314653" pos="106.734084" lane="e_0"/>
        <vehicle id="f.20" speed="13.170702" pos="58.489715" lane="e_0"/>
        <vehicle id="f.21" speed="4.405459" pos="11.480788" lane="e_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="f.18" speed="11.922953" pos="321.170003" lane="e_0"/>
        <vehicle id="f.19" speed="15.788510" pos="122.522595" lane="e_0"/>
        <vehicle id="f.20" speed="14.033428" pos="72.523142" lane="e_0"/>
        <vehicle id="f.21" speed="5.741795" pos="17.222583" lane="e_0"/>
        <vehicle id="f.22" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="f.18" speed="12.615206" pos="333.785209" lane="e_0"/>
        <vehicle id="f.19" speed="15.311922" pos="137.834517" lane="e_0"/>
        <vehicle id="f.20" speed="13.129423" pos="85.652565" lane="e_0"/>
        <vehicle id="f.21" speed="8.330274" pos="25.552857" lane="e_0"/>
        <vehicle id="f.22" speed="2.363166" pos="7.463166" lane="e_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="f.18" speed="12.868638" pos="346.653848" lane="e_0"/>
        <vehicle id="f.19" speed="15.422470" pos="153.256987" lane="e_0"/>
        <vehicle id="f.20" speed="13.302627" pos="98.955192" lane="e_0"/>
        <vehicle id="f.21" speed="10.009582" pos="35.562439" lane="e_0"/>
        <vehicle id="f.22" speed="3.842982" pos="11.306148" lane="e_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="f.18" speed="12.402594" pos="359.056442" lane="e_0"/>
        <vehicle id="f.19" speed="14.905699" pos="168.162686" lane="e_0"/>
        <vehicle id="f.20" speed="14.136512" pos="113.091704" lane="e_0"/>
        <vehicle id="f.21" speed="11.689686" pos="47.252125" lane="e_0"/>
        <vehicle id="f.22" speed="5.434119" pos="16.740267" lane="e_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="f.18" speed="12.230606" pos="371.287048" lane="e_0"/>
        <vehicle id="f.19" speed="15.363262" pos="183.525947" lane="e_0"/>
        <vehicle id="f.20" speed="13.276379" pos="126.368083" lane="e_0"/>
        <vehicle id="f.21" speed="13.220811" pos="60.472937" lane="e_0"/>
        <vehicle id="f.22" speed="8.027484" pos="24.767750" lane="e_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="f.18" speed="12.752525" pos="384.039573" lane="e_0"/>
        <vehicle id="f.19" speed="15.182028" pos="198.707976" lane="e_0"/>
        <vehicle id="f.20" speed="13.292348" pos="139.660431" lane="e_0"/>
        <vehicle id="f.21" speed="13.484007" pos="73.956944" lane="e_0"/>
        <vehicle id="f.22" speed="9.518446" pos="34.286197" lane="e_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="f.18" speed="12.118679" pos="396.158252" lane="e_0"/>
        <vehicle id="f.19" speed="15.533070" pos="214.241045" lane="e_0"/>
        <vehicle id="f.20" speed="13.314852" pos="152.975283" lane="e_0"/>
        <vehicle id="f.21" speed="13.198138" pos="87.155082" lane="e_0"/>
        <vehicle id="f.22" speed="11.154809" pos="45.441006" lane="e_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="f.18" speed="12.455968" pos="408.614220" lane="e_0"/>
        <vehicle id="f.19" speed="15.850878" pos="230.091924" lane="e_0"/>
        <vehicle id="f.20" speed="13.389129" pos="166.364413" lane="e_0"/>
        <vehicle id="f.21" speed="13.767741" pos="100.922822" lane="e_0"/>
        <vehicle id="f.22" speed="12.781389" pos="58.222395" lane="e_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="f.18" speed="12.601545" pos="421.215765" lane="e_0"/>
        <vehicle id="f.19" speed="15.536157" pos="245.628080" lane="e_0"/>
        <vehicle id="f.20" speed="13.592823" pos="179.957236" lane="e_0"/>
        <vehicle id="f.21" speed="13.653288" pos="114.576110" lane="e_0"/>
        <vehicle id="f.22" speed="12.760414" pos="70.982809" lane="e_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="f.18" speed="11.737832" pos="432.953597" lane="e_0"/>
        <vehicle id="f.19" speed="15.573110" pos="261.201190" lane="e_0"/>
        <vehicle id="f.20" speed="13.772302" pos="193.729537" lane="e_0"/>
        <vehicle id="f.21" speed="13.540774" pos="128.116884" lane="e_0"/>
        <vehicle id="f.22" speed="12.496329" pos="83.479138" lane="e_0"/>
        <vehicle id="f.23" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="f.18" speed="12.271769" pos="445.225366" lane="e_0"/>
        <vehicle id="f.19" speed="16.064473" pos="277.265663" lane="e_0"/>
        <vehicle id="f.20" speed="13.780678" pos="207.510215" lane="e_0"/>
        <vehicle id="f.21" speed="13.106376" pos="141.223260" lane="e_0"/>
        <vehicle id="f.22" speed="12.306238" pos="95.785375" lane="e_0"/>
        <vehicle id="f.23" speed="2.431690" pos="7.531690" lane="e_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="f.18" speed="12.429219" pos="457.654585" lane="e_0"/>
        <vehicle id="f.19" speed="15.142409" pos="292.408072" lane="e_0"/>
        <vehicle id="f.20" speed="13.406097" pos="220.916312" lane="e_0"/>
        <vehicle id="f.21" speed="13.830618" pos="155.053878" lane="e_0"/>
        <vehicle id="f.22" speed="12.701259" pos="108.486634" lane="e_0"/>
        <vehicle id="f.23" speed="4.984515" pos="12.516205" lane="e_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="f.18" speed="11.735073" pos="469.389658" lane="e_0"/>
        <vehicle id="f.19" speed="15.673615" pos="308.081687" lane="e_0"/>
        <vehicle id="f.20" speed="12.950284" pos="233.866596" lane="e_0"/>
        <vehicle id="f.21" speed="13.947999" pos="169.001877" lane="e_0"/>
        <vehicle id="f.22" speed="13.050988" pos="121.537622" lane="e_0"/>
        <vehicle id="f.23" speed="6.603458" pos="19.119663" lane="e_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="f.18" speed="12.211395" pos="481.601053" lane="e_0"/>
        <vehicle id="f.19" speed="15.333239" pos="323.414926" lane="e_0"/>
        <vehicle id="f.20" speed="13.971352" pos="247.837948" lane="e_0"/>
        <vehicle id="f.21" speed="13.397535" pos="182.399412" lane="e_0"/>
        <vehicle id="f.22" speed="12.591210" pos="134.128831" lane="e_0"/>
        <vehicle id="f.23" speed="8.653048" pos="27.772711" lane="e_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="f.18" speed="12.244047" pos="493.845100" lane="e_0"/>
        <vehicle id="f.19" speed="15.929229" pos="339.344155" lane="e_0"/>
        <vehicle id="f.20" speed="13.599262" pos="261.437210" lane="e_0"/>
        <vehicle id="f.21" speed="12.984658" pos="195.384070" lane="e_0"/>
        <vehicle id="f.22" speed="12.580771" pos="146.709602" lane="e_0"/>
        <vehicle id="f.23" speed="10.555922" pos="38.328633" lane="e_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="f.19" speed="15.188111" pos="354.532266" lane="e_0"/>
        <vehicle id="f.20" speed="13.621924" pos="275.059134" lane="e_0"/>
        <vehicle id="f.21" speed="13.540478" pos="208.924549" lane="e_0"/>
        <vehicle id="f.22" speed="12.895328" pos="159.604930" lane="e_0"/>
        <vehicle id="f.23" speed="12.198171" pos="50.526804" lane="e_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="f.19" speed="14.950646" pos="369.482912" lane="e_0"/>
        <vehicle id="f.20" speed="13.985351" pos="289.044485" lane="e_0"/>
        <vehicle id="f.21" speed="13.534640" pos="222.459189" lane="e_0"/>
        <vehicle id="f.22" speed="13.275422" pos="172.880352" lane="e_0"/>
        <vehicle id="f.23" speed="11.798390" pos="62.325194" lane="e_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="f.19" speed="15.923280" pos="385.406192" lane="e_0"/>
        <vehicle id="f.20" speed="14.078462" pos="303.122947" lane="e_0"/>
        <vehicle id="f.21" speed="13.295617" pos="235.754806" lane="e_0"/>
        <vehicle id="f.22" speed="12.859109" pos="185.739462" lane="e_0"/>
        <vehicle id="f.23" speed="11.623801" pos="73.948994" lane="e_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="f.19" speed="14.810056" pos="400.216248" lane="e_0"/>
        <vehicle id="f.20" speed="13.677215" pos="316.800162" lane="e_0"/>
        <vehicle id="f.21" speed="13.591382" pos="249.346188" lane="e_0"/>
        <vehicle id="f.22" speed="13.002660" pos="198.742122" lane="e_0"/>
        <vehicle id="f.23" speed="11.307384" pos="85.256378" lane="e_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="f.19" speed="15.521704" pos="415.737952" lane="e_0"/>
        <vehicle id="f.20" speed="13.772976" pos="330.573138" lane="e_0"/>
        <vehicle id="f.21" speed="13.654987" pos="263.001175" lane="e_0"/>
        <vehicle id="f.22" speed="12.685507" pos="211.427629" lane="e_0"/>
        <vehicle id="f.23" speed="12.287609" pos="97.543987" lane="e_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="f.19" speed="14.928650" pos="430.666602" lane="e_0"/>
        <vehicle id="f.20" speed="12.955202" pos="343.528340" lane="e_0"/>
        <vehicle id="f.21" speed="12.774593" pos="275.775768" lane="e_0"/>
        <vehicle id="f.22" speed="13.531056" pos="224.958686" lane="e_0"/>
        <vehicle id="f.23" speed="12.065124" pos="109.609111" lane="e_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="f.19" speed="15.992395" pos="446.658997" lane="e_0"/>
        <vehicle id="f.20" speed="14.034567" pos="357.562907" lane="e_0"/>
        <vehicle id="f.21" speed="13.004111" pos="288.779880" lane="e_0"/>
        <vehicle id="f.22" speed="13.388808" pos="238.347494" lane="e_0"/>
        <vehicle id="f.23" speed="12.171954" pos="121.781065" lane="e_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="f.19" speed="15.670491" pos="462.329488" lane="e_0"/>
        <vehicle id="f.20" speed="13.407675" pos="370.970582" lane="e_0"/>
        <vehicle id="f.21" speed="14.009020" pos="302.788900" lane="e_0"/>
        <vehicle id="f.22" speed="12.617834" pos="250.965327" lane="e_0"/>
        <vehicle id="f.23" speed="11.262437" pos="133.043502" lane="e_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="f.19" speed="14.891572" pos="477.221060" lane="e_0"/>
        <vehicle id="f.20" speed="13.628660" pos="384.599242" lane="e_0"/>
        <vehicle id="f.21" speed="12.906672" pos="315.695572" lane="e_0"/>
        <vehicle id="f.22" speed="12.841763" pos="263.807091" lane="e_0"/>
        <vehicle id="f.23" speed="11.981133" pos="145.024635" lane="e_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="f.19" speed="15.589217" pos="492.810277" lane="e_0"/>
        <vehicle id="f.20" speed="12.972467" pos="397.571709" lane="e_0"/>
        <vehicle id="f.21" speed="12.991761" pos="328.687334" lane="e_0"/>
        <vehicle id="f.22" speed="13.354513" pos="277.161604" lane="e_0"/>
        <vehicle id="f.23" speed="11.829751" pos="156.854386" lane="e_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="f.20" speed="13.830501" pos="411.402209" lane="e_0"/>
        <vehicle id="f.21" speed="12.943701" pos="341.631034" lane="e_0"/>
        <vehicle id="f.22" speed="12.433052" pos="289.594655" lane="e_0"/>
        <vehicle id="f.23" speed="11.466742" pos="168.321128" lane="e_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="f.20" speed="13.880869" pos="425.283079" lane="e_0"/>
        <vehicle id="f.21" speed="13.440085" pos="355.071119" lane="e_0"/>
        <vehicle id="f.22" speed="12.588584" pos="302.183240" lane="e_0"/>
        <vehicle id="f.23" speed="12.328890" pos="180.650019" lane="e_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="f.20" speed="12.866919" pos="438.149998" lane="e_0"/>
        <vehicle id="f.21" speed="13.858252" pos="368.929372" lane="e_0"/>
        <vehicle id="f.22" speed="12.720048" pos="314.903288" lane="e_0"/>
        <vehicle id="f.23" speed="11.605189" pos="192.255207" lane="e_0"/>
    </timestep>
    <timestep time="240.000">
        <vehicle id="f.20" speed="13.669991" pos="451.819989" lane="e_0"/>
        <vehicle id="f.21" speed="13.783364" pos="382.712736" lane="e_0"/>
        <vehicle id="f.22" speed="12.881716" pos="327.785004" lane="e_0"/>
        <vehicle id="f.23" speed="11.723635" pos="203.978843" lane="e_0"/>
        <vehicle id="f.24" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="241.000">
        <vehicle id="f.20" speed="13.589988" pos="465.409976" lane="e_0"/>
        <vehicle id="f.21" speed="13.189270" pos="395.902006" lane="e_0"/>
        <vehicle id="f.22" speed="12.525922" pos="340.310927" lane="e_0"/>
        <vehicle id="f.23" speed="12.297612" pos="216.276455" lane="e_0"/>
        <vehicle id="f.24" speed="1.982340" pos="7.082340" lane="e_0"/>
    </timestep>
    <timestep time="242.000">
        <vehicle id="f.20" speed="12.990834" pos="478.400811" lane="e_0"/>
        <vehicle id="f.21" speed="13.878688" pos="409.780694" lane="e_0"/>
        <vehicle id="f.22" speed="13.428773" pos="353.739700" lane="e_0"/>
        <vehicle id="f.23" speed="11.183846" pos="227.460301" lane="e_0"/>
        <vehicle id="f.24" speed="4.502645" pos="11.584985" lane="e_0"/>
    </timestep>
    <timestep time="243.000">
        <vehicle id="f.20" speed="13.226428" pos="491.627239" lane="e_0"/>
        <vehicle id="f.21" speed="13.151032" pos="422.931726" lane="e_0"/>
        <vehicle id="f.22" speed="12.458952" pos="366.198652" lane="e_0"/>
        <vehicle id="f.23" speed="11.574963" pos="239.035264" lane="e_0"/>
        <vehicle id="f.24" speed="7.045120" pos="18.630105" lane="e_0"/>
        <vehicle id="f.25" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="244.000">
        <vehicle id="f.21" speed="12.832387" pos="435.764114" lane="e_0"/>
        <vehicle id="f.22" speed="13.520844" pos="379.719496" lane="e_0"/>
        <vehicle id="f.23" speed="12.343637" pos="251.378900" lane="e_0"/>
        <vehicle id="f.24" speed="8.867726" pos="27.497831" lane="e_0"/>
        <vehicle id="f.25" speed="1.381728" pos="6.481728" lane="e_0"/>
    </timestep>
    <timestep time="245.000">
        <vehicle id="f.21" speed="13.960991" pos="449.725104" lane="e_0"/>
        <vehicle id="f.22" speed="12.576714" pos="392.296210" lane="e_0"/>
        <vehicle id="f.23" speed="11.549852" pos="262.928752" lane="e_0"/>
        <vehicle id="f.24" speed="10.488972" pos="37.986804" lane="e_0"/>
        <vehicle id="f.25" speed="3.875090" pos="10.356817" lane="e_0"/>
    </timestep>
    <timestep time="246.000">
        <vehicle id="f.21" speed="13.809964" pos="463.535069" lane="e_0"/>
        <vehicle id="f.22" speed="12.262099" pos="404.558308" lane="e_0"/>
        <vehicle id="f.23" speed="11.322727" pos="274.251479" lane="e_0"/>
        <vehicle id="f.24" speed="10.623212" pos="48.610016" lane="e_0"/>
        <vehicle id="f.25" speed="6.030904" pos="16.387722" lane="e_0"/>
        <vehicle id="f.26" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="247.000">
        <vehicle id="f.21" speed="13.747500" pos="477.282569" lane="e_0"/>
        <vehicle id="f.22" speed="12.826853" pos="417.385161" lane="e_0"/>
        <vehicle id="f.23" speed="12.205954" pos="286.457433" lane="e_0"/>
        <vehicle id="f.24" speed="10.946633" pos="59.556649" lane="e_0"/>
        <vehicle id="f.25" speed="7.755575" pos="24.143296" lane="e_0"/>
        <vehicle id="f.26" speed="2.371825" pos="7.471825" lane="e_0"/>
    </timestep>
    <timestep time="248.000">
        <vehicle id="f.21" speed="13.052868" pos="490.335436" lane="e_0"/>
        <vehicle id="f.22" speed="13.312397" pos="430.697559" lane="e_0"/>
        <vehicle id="f.23" speed="11.102961" pos="297.560395" lane="e_0"/>
        <vehicle id="f.24" speed="11.039634" pos="70.596283" lane="e_0"/>
        <vehicle id="f.25" speed="9.788086" pos="33.931382" lane="e_0"/>
        <vehicle id="f.26" speed="4.009934" pos="11.481759" lane="e_0"/>
    </timestep>
    <timestep time="249.000">
        <vehicle id="f.22" speed="12.339107" pos="443.036666" lane="e_0"/>
        <vehicle id="f.23" speed="11.675703" pos="309.236098" lane="e_0"/>
        <vehicle id="f.24" speed="11.136537" pos="81.732820" lane="e_0"/>
        <vehicle id="f.25" speed="11.123836" pos="45.055219" lane="e_0"/>
        <vehicle id="f.26" speed="6.311548" pos="17.793307" lane="e_0"/>
        <vehicle id="f.27" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="250.000">
        <vehicle id="f.22" speed="12.906711" pos="455.943377" lane="e_0"/>
        <vehicle id="f.23" speed="12.080204" pos="321.316302" lane="e_0"/>
        <vehicle id="f.24" speed="10.840636" pos="92.573456" lane="e_0"/>
        <vehicle id="f.25" speed="11.864903" pos="56.920121" lane="e_0"/>
        <vehicle id="f.26" speed="8.707452" pos="26.500759" lane="e_0"/>
        <vehicle id="f.27" speed="2.241766" pos="7.341766" lane="e_0"/>
    </timestep>
    <timestep time="251.000">
        <vehicle id="f.22" speed="12.751096" pos="468.694473" lane="e_0"/>
        <vehicle id="f.23" speed="11.346154" pos="332.662455" lane="e_0"/>
        <vehicle id="f.24" speed="10.700528" pos="103.273984" lane="e_0"/>
        <vehicle id="f.25" speed="10.905944" pos="67.826065" lane="e_0"/>
        <vehicle id="f.26" speed="10.058127" pos="36.558887" lane="e_0"/>
        <vehicle id="f.27" speed="3.750536" pos="11.092302" lane="e_0"/>
    </timestep>
    <timestep time="252.000">
        <vehicle id="f.22" speed="13.407365" pos="482.101838" lane="e_0"/>
        <vehicle id="f.23" speed="11.630660" pos="344.293116" lane="e_0"/>
        <vehicle id="f.24" speed="10.972562" pos="114.246546" lane="e_0"/>
        <vehicle id="f.25" speed="11.342903" pos="79.168969" lane="e_0"/>
        <vehicle id="f.26" speed="12.337916" pos="48.896803" lane="e_0"/>
        <vehicle id="f.27" speed="5.729991" pos="16.822293" lane="e_0"/>
        <vehicle id="f.28" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="253.000">
        <vehicle id="f.22" speed="13.388424" pos="495.490262" lane="e_0"/>
        <vehicle id="f.23" speed="11.932164" pos="356.225280" lane="e_0"/>
        <vehicle id="f.24" speed="11.081416" pos="125.327962" lane="e_0"/>
        <vehicle id="f.25" speed="11.217546" pos="90.386515" lane="e_0"/>
        <vehicle id="f.26" speed="12.117454" pos="61.014257" lane="e_0"/>
        <vehicle id="f.27" speed="7.036391" pos="23.858684" lane="e_0"/>
        <vehicle id="f.28" speed="2.522462" pos="7.622462" lane="e_0"/>
    </timestep>
    <timestep time="254.000">
        <vehicle id="f.23" speed="12.040630" pos="368.265911" lane="e_0"/>
        <vehicle id="f.24" speed="10.319607" pos="135.647569" lane="e_0"/>
        <vehicle id="f.25" speed="11.228238" pos="101.614753" lane="e_0"/>
        <vehicle id="f.26" speed="11.850198" pos="72.864455" lane="e_0"/>
        <vehicle id="f.27" speed="9.237469" pos="33.096153" lane="e_0"/>
        <vehicle id="f.28" speed="5.118650" pos="12.741112" lane="e_0"/>
    </timestep>
    <timestep time="255.000">
        <vehicle id="f.23" speed="11.638902" pos="379.904813" lane="e_0"/>
        <vehicle id="f.24" speed="10.432679" pos="146.080248" lane="e_0"/>
        <vehicle id="f.25" speed="11.291322" pos="112.906075" lane="e_0"/>
        <vehicle id="f.26" speed="11.820845" pos="84.685300" lane="e_0"/>
        <vehicle id="f.27" speed="11.161674" pos="44.257827" lane="e_0"/>
        <vehicle id="f.28" speed="6.850236" pos="19.591348" lane="e_0"/>
    </timestep>
    <timestep time="256.000">
        <vehicle id="f.23" speed="11.523375" pos="391.428187" lane="e_0"/>
        <vehicle id="f.24" speed="10.828115" pos="156.908363" lane="e_0"/>
        <vehicle id="f.25" speed="11.602711" pos="124.508786" lane="e_0"/>
        <vehicle id="f.26" speed="11.850456" pos="96.535757" lane="e_0"/>
        <vehicle id="f.27" speed="12.300112" pos="56.557939" lane="e_0"/>
        <vehicle id="f.28" speed="8.333381" pos="27.924729" lane="e_0"/>
    </timestep>
    <timestep time="257.000">
        <vehicle id="f.23" speed="11.168013" pos="402.596200" lane="e_0"/>
        <vehicle id="f.24" speed="11.341957" pos="168.250320" lane="e_0"/>
        <vehicle id="f.25" speed="11.014087" pos="135.522873" lane="e_0"/>
        <vehicle id="f.26" speed="11.972443" pos="108.508200" lane="e_0"/>
        <vehicle id="f.27" speed="12.514642" pos="69.072581" lane="e_0"/>
        <vehicle id="f.28" speed="10.016954" pos="37.941683" lane="e_0"/>
    </timestep>
    <timestep time="258.000">
        <vehicle id="f.23" speed="12.091862" pos="414.688062" lane="e_0"/>
        <vehicle id="f.24" speed="11.006417" pos="179.256736" lane="e_0"/>
        <vehicle id="f.25" speed="10.926733" pos="146.449607" lane="e_0"/>
        <vehicle id="f.26" speed="12.025546" pos="120.533745" lane="e_0"/>
        <vehicle id="f.27" speed="12.206197" pos="81.278779" lane="e_0"/>
        <vehicle id="f.28" speed="11.863004" pos="49.804687" lane="e_0"/>
    </timestep>
    <timestep time="259.000">
        <vehicle id="f.23" speed="12.222405" pos="426.910467" lane="e_0"/>
        <vehicle id="f.24" speed="10.421341" pos="189.678077" lane="e_0"/>
        <vehicle id="f.25" speed="11.196079" pos="157.645686" lane="e_0"/>
        <vehicle id="f.26" speed="11.504574" pos="132.038319" lane="e_0"/>
        <vehicle id="f.27" speed="13.178293" pos="94.457071" lane="e_0"/>
        <vehicle id="f.28" speed="13.318579" pos="63.123266" lane="e_0"/>
    </timestep>
    <timestep time="260.000">
        <vehicle id="f.23" speed="11.616526" pos="438.526992" lane="e_0"/>
        <vehicle id="f.24" speed="11.433776" pos="201.111853" lane="e_0"/>
        <vehicle id="f.25" speed="11.493283" pos="169.138969" lane="e_0"/>
        <vehicle id="f.26" speed="12.692418" pos="144.730737" lane="e_0"/>
        <vehicle id="f.27" speed="12.682933" pos="107.140004" lane="e_0"/>
        <vehicle id="f.28" speed="15.190373" pos="78.313639" lane="e_0"/>
    </timestep>
    <timestep time="261.000">
        <vehicle id="f.23" speed="11.854114" pos="450.381106" lane="e_0"/>
        <vehicle id="f.24" speed="10.675822" pos="211.787676" lane="e_0"/>
        <vehicle id="f.25" speed="12.045896" pos="181.184865" lane="e_0"/>
        <vehicle id="f.26" speed="11.522597" pos="156.253334" lane="e_0"/>
        <vehicle id="f.27" speed="11.937450" pos="119.077454" lane="e_0"/>
        <vehicle id="f.28" speed="14.400898" pos="92.714537" lane="e_0"/>
    </timestep>
    <timestep time="262.000">
        <vehicle id="f.23" speed="11.587566" pos="461.968672" lane="e_0"/>
        <vehicle id="f.24" speed="10.381092" pos="222.168768" lane="e_0"/>
        <vehicle id="f.25" speed="11.290041" pos="192.474906" lane="e_0"/>
        <vehicle id="f.26" speed="12.315402" pos="168.568737" lane="e_0"/>
        <vehicle id="f.27" speed="13.079266" pos="132.156720" lane="e_0"/>
        <vehicle id="f.28" speed="13.557867" pos="106.272404" lane="e_0"/>
    </timestep>
    <timestep time="263.000">
        <vehicle id="f.23" speed="11.237608" pos="473.206280" lane="e_0"/>
        <vehicle id="f.24" speed="11.063164" pos="233.231932" lane="e_0"/>
        <vehicle id="f.25" speed="11.449301" pos="203.924207" lane="e_0"/>
        <vehicle id="f.26" speed="12.087711" pos="180.656447" lane="e_0"/>
        <vehicle id="f.27" speed="12.183462" pos="144.340182" lane="e_0"/>
        <vehicle id="f.28" speed="13.974245" pos="120.246649" lane="e_0"/>
    </timestep>
    <timestep time="264.000">
        <vehicle id="f.23" speed="11.056822" pos="484.263102" lane="e_0"/>
        <vehicle id="f.24" speed="10.173233" pos="243.405165" lane="e_0"/>
        <vehicle id="f.25" speed="10.993849" pos="214.918057" lane="e_0"/>
        <vehicle id="f.26" speed="11.540866" pos="192.197314" lane="e_0"/>
        <vehicle id="f.27" speed="12.679849" pos="157.020031" lane="e_0"/>
        <vehicle id="f.28" speed="13.574081" pos="133.820730" lane="e_0"/>
    </timestep>
    <timestep time="265.000">
        <vehicle id="f.23" speed="12.010602" pos="496.273704" lane="e_0"/>
        <vehicle id="f.24" speed="10.351447" pos="253.756612" lane="e_0"/>
        <vehicle id="f.25" speed="11.015818" pos="225.933875" lane="e_0"/>
        <vehicle id="f.26" speed="11.369621" pos="203.566935" lane="e_0"/>
        <vehicle id="f.27" speed="12.379111" pos="169.399142" lane="e_0"/>
        <vehicle id="f.28" speed="12.584971" pos="146.405701" lane="e_0"/>
    </timestep>
    <timestep time="266.000">
        <vehicle id="f.24" speed="11.299246" pos="265.055858" lane="e_0"/>
        <vehicle id="f.25" speed="11.721151" pos="237.655025" lane="e_0"/>
        <vehicle id="f.26" speed="11.100068" pos="214.667003" lane="e_0"/>
        <vehicle id="f.27" speed="11.931054" pos="181.330196" lane="e_0"/>
        <vehicle id="f.28" speed="12.521723" pos="158.927424" lane="e_0"/>
    </timestep>
    <timestep time="267.000">
        <vehicle id="f.24" speed="11.321920" pos="276.377778" lane="e_0"/>
        <vehicle id="f.25" speed="11.881602" pos="249.536628" lane="e_0"/>
        <vehicle id="f.26" speed="12.465228" pos="227.132231" lane="e_0"/>
        <vehicle id="f.27" speed="12.405707" pos="193.735902" lane="e_0"/>
        <vehicle id="f.28" speed="11.937575" pos="170.864999" lane="e_0"/>
    </timestep>
    <timestep time="268.000">
        <vehicle id="f.24" speed="11.358767" pos="287.736546" lane="e_0"/>
        <vehicle id="f.25" speed="10.929969" pos="260.466596" lane="e_0"/>
        <vehicle id="f.26" speed="12.427437" pos="239.559668" lane="e_0"/>
        <vehicle id="f.27" speed="13.022961" pos="206.758863" lane="e_0"/>
        <vehicle id="f.28" speed="12.699871" pos="183.564871" lane="e_0"/>
    </timestep>
    <timestep time="269.000">
        <vehicle id="f.24" speed="11.334968" pos="299.071513" lane="e_0"/>
        <vehicle id="f.25" speed="10.863022" pos="271.329618" lane="e_0"/>
        <vehicle id="f.26" speed="11.481559" pos="251.041227" lane="e_0"/>
        <vehicle id="f.27" speed="11.974531" pos="218.733394" lane="e_0"/>
        <vehicle id="f.28" speed="12.718016" pos="196.282887" lane="e_0"/>
    </timestep>
    <timestep time="270.000">
        <vehicle id="f.24" speed="10.785880" pos="309.857393" lane="e_0"/>
        <vehicle id="f.25" speed="10.952091" pos="282.281710" lane="e_0"/>
        <vehicle id="f.26" speed="11.197835" pos="262.239062" lane="e_0"/>
        <vehicle id="f.27" speed="12.326657" pos="231.060051" lane="e_0"/>
        <vehicle id="f.28" speed="12.045071" pos="208.327958" lane="e_0"/>
    </timestep>
    <timestep time="271.000">
        <vehicle id="f.24" speed="10.390638" pos="320.248032" lane="e_0"/>
        <vehicle id="f.25" speed="11.897524" pos="294.179234" lane="e_0"/>
        <vehicle id="f.26" speed="11.382420" pos="273.621482" lane="e_0"/>
        <vehicle id="f.27" speed="12.169138" pos="243.229189" lane="e_0"/>
        <vehicle id="f.28" speed="12.207638" pos="220.535595" lane="e_0"/>
        <vehicle id="f.29" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="272.000">
        <vehicle id="f.24" speed="11.021760" pos="331.269792" lane="e_0"/>
        <vehicle id="f.25" speed="11.961121" pos="306.140354" lane="e_0"/>
        <vehicle id="f.26" speed="12.069960" pos="285.691442" lane="e_0"/>
        <vehicle id="f.27" speed="11.991412" pos="255.220601" lane="e_0"/>
        <vehicle id="f.28" speed="12.051828" pos="232.587424" lane="e_0"/>
        <vehicle id="f.29" speed="2.568981" pos="7.668981" lane="e_0"/>
    </timestep>
    <timestep time="273.000">
        <vehicle id="f.24" speed="10.539080" pos="341.808873" lane="e_0"/>
        <vehicle id="f.25" speed="10.879909" pos="317.020263" lane="e_0"/>
        <vehicle id="f.26" speed="11.021722" pos="296.713164" lane="e_0"/>
        <vehicle id="f.27" speed="12.855112" pos="268.075713" lane="e_0"/>
        <vehicle id="f.28" speed="12.223526" pos="244.810949" lane="e_0"/>
        <vehicle id="f.29" speed="4.550416" pos="12.219397" lane="e_0"/>
    </timestep>
    <timestep time="274.000">
        <vehicle id="f.24" speed="10.801976" pos="352.610849" lane="e_0"/>
        <vehicle id="f.25" speed="11.460218" pos="328.480481" lane="e_0"/>
        <vehicle id="f.26" speed="11.181963" pos="307.895126" lane="e_0"/>
        <vehicle id="f.27" speed="12.584704" pos="280.660417" lane="e_0"/>
        <vehicle id="f.28" speed="12.506110" pos="257.317059" lane="e_0"/>
        <vehicle id="f.29" speed="6.636538" pos="18.855936" lane="e_0"/>
        <vehicle id="f.30" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="275.000">
        <vehicle id="f.24" speed="10.708220" pos="363.319068" lane="e_0"/>
        <vehicle id="f.25" speed="11.808731" pos="340.289213" lane="e_0"/>
        <vehicle id="f.26" speed="11.509593" pos="319.404719" lane="e_0"/>
        <vehicle id="f.27" speed="12.547069" pos="293.207487" lane="e_0"/>
        <vehicle id="f.28" speed="12.488704" pos="269.805764" lane="e_0"/>
        <vehicle id="f.29" speed="8.300861" pos="27.156797" lane="e_0"/>
        <vehicle id="f.30" speed="2.408536" pos="7.508536" lane="e_0"/>
    </timestep>
    <timestep time="276.000">
        <vehicle id="f.24" speed="10.798568" pos="374.117636" lane="e_0"/>
        <vehicle id="f.25" speed="11.373036" pos="351.662249" lane="e_0"/>
        <vehicle id="f.26" speed="12.041520" pos="331.446240" lane="e_0"/>
        <vehicle id="f.27" speed="12.318596" pos="305.526083" lane="e_0"/>
        <vehicle id="f.28" speed="12.844120" pos="282.649884" lane="e_0"/>
        <vehicle id="f.29" speed="10.728676" pos="37.885473" lane="e_0"/>
        <vehicle id="f.30" speed="4.627224" pos="12.135760" lane="e_0"/>
    </timestep>
    <timestep time="277.000">
        <vehicle id="f.24" speed="11.005559" pos="385.123195" lane="e_0"/>
        <vehicle id="f.25" speed="11.227087" pos="362.889336" lane="e_0"/>
        <vehicle id="f.26" speed="11.575938" pos="343.022178" lane="e_0"/>
        <vehicle id="f.27" speed="12.199363" pos="317.725446" lane="e_0"/>
        <vehicle id="f.28" speed="12.210719" pos="294.860603" lane="e_0"/>
        <vehicle id="f.29" speed="12.364559" pos="50.250032" lane="e_0"/>
        <vehicle id="f.30" speed="6.522346" pos="18.658106" lane="e_0"/>
    </timestep>
    <timestep time="278.000">
        <vehicle id="f.24" speed="10.776933" pos="395.900129" lane="e_0"/>
        <vehicle id="f.25" speed="11.734003" pos="374.623340" lane="e_0"/>
        <vehicle id="f.26" speed="10.486711" pos="353.508889" lane="e_0"/>
        <vehicle id="f.27" speed="12.936324" pos="330.661770" lane="e_0"/>
        <vehicle id="f.28" speed="12.141356" pos="307.001959" lane="e_0"/>
        <vehicle id="f.29" speed="11.945262" pos="62.195294" lane="e_0"/>
        <vehicle id="f.30" speed="7.935520" pos="26.593626" lane="e_0"/>
    </timestep>
    <timestep time="279.000">
        <vehicle id="f.24" speed="10.591600" pos="406.491728" lane="e_0"/>
        <vehicle id="f.25" speed="11.082569" pos="385.705909" lane="e_0"/>
        <vehicle id="f.26" speed="11.321370" pos="364.830260" lane="e_0"/>
        <vehicle id="f.27" speed="12.096445" pos="342.758215" lane="e_0"/>
        <vehicle id="f.28" speed="13.670597" pos="320.672556" lane="e_0"/>
        <vehicle id="f.29" speed="12.330386" pos="74.525681" lane="e_0"/>
        <vehicle id="f.30" speed="9.477515" pos="36.071141" lane="e_0"/>
    </timestep>
    <timestep time="280.000">
        <vehicle id="f.24" speed="10.677607" pos="417.169335" lane="e_0"/>
        <vehicle id="f.25" speed="10.275432" pos="395.981340" lane="e_0"/>
        <vehicle id="f.26" speed="11.322711" pos="376.152970" lane="e_0"/>
        <vehicle id="f.27" speed="12.334714" pos="355.092929" lane="e_0"/>
        <vehicle id="f.28" speed="11.825335" pos="332.497891" lane="e_0"/>
        <vehicle id="f.29" speed="12.702284" pos="87.227965" lane="e_0"/>
        <vehicle id="f.30" speed="11.604936" pos="47.676077" lane="e_0"/>
        <vehicle id="f.31" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="281.000">
        <vehicle id="f.24" speed="10.898425" pos="428.067760" lane="e_0"/>
        <vehicle id="f.25" speed="10.617867" pos="406.599207" lane="e_0"/>
        <vehicle id="f.26" speed="10.322418" pos="386.475389" lane="e_0"/>
        <vehicle id="f.27" speed="11.220552" pos="366.313481" lane="e_0"/>
        <vehicle id="f.28" speed="12.975037" pos="345.472929" lane="e_0"/>
        <vehicle id="f.29" speed="12.170777" pos="99.398741" lane="e_0"/>
        <vehicle id="f.30" speed="14.130961" pos="61.807038" lane="e_0"/>
        <vehicle id="f.31" speed="2.286752" pos="7.386752" lane="e_0"/>
    </timestep>
    <timestep time="282.000">
        <vehicle id="f.24" speed="11.227498" pos="439.295259" lane="e_0"/>
        <vehicle id="f.25" speed="11.871831" pos="418.471038" lane="e_0"/>
        <vehicle id="f.26" speed="10.777373" pos="397.252762" lane="e_0"/>
        <vehicle id="f.27" speed="10.249213" pos="376.562694" lane="e_0"/>
        <vehicle id="f.28" speed="10.955045" pos="356.427974" lane="e_0"/>
        <vehicle id="f.29" speed="12.629971" pos="112.028713" lane="e_0"/>
        <vehicle id="f.30" speed="15.562853" pos="77.369891" lane="e_0"/>
        <vehicle id="f.31" speed="4.457317" pos="11.844069" lane="e_0"/>
    </timestep>
    <timestep time="283.000">
        <vehicle id="f.24" speed="10.997697" pos="450.292955" lane="e_0"/>
        <vehicle id="f.25" speed="11.347945" pos="429.818984" lane="e_0"/>
        <vehicle id="f.26" speed="12.009603" pos="409.262365" lane="e_0"/>
        <vehicle id="f.27" speed="10.935652" pos="387.498346" lane="e_0"/>
        <vehicle id="f.28" speed="10.822164" pos="367.250137" lane="e_0"/>
        <vehicle id="f.29" speed="12.851091" pos="124.879804" lane="e_0"/>
        <vehicle id="f.30" speed="15.325718" pos="92.695609" lane="e_0"/>
        <vehicle id="f.31" speed="6.547488" pos="18.391557" lane="e_0"/>
    </timestep>
    <timestep time="284.000">
        <vehicle id="f.24" speed="11.186556" pos="461.479512" lane="e_0"/>
        <vehicle id="f.25" speed="10.679422" pos="440.498406" lane="e_0"/>
        <vehicle id="f.26" speed="10.626523" pos="419.888888" lane="e_0"/>
        <vehicle id="f.27" speed="11.970446" pos="399.468792" lane="e_0"/>
        <vehicle id="f.28" speed="10.819540" pos="378.069678" lane="e_0"/>
        <vehicle id="f.29" speed="12.893577" pos="137.773381" lane="e_0"/>
        <vehicle id="f.30" speed="15.056380" pos="107.751989" lane="e_0"/>
        <vehicle id="f.31" speed="8.630163" pos="27.021720" lane="e_0"/>
    </timestep>
    <timestep time="285.000">
        <vehicle id="f.24" speed="10.691467" pos="472.170978" lane="e_0"/>
        <vehicle id="f.25" speed="11.227039" pos="451.725445" lane="e_0"/>
        <vehicle id="f.26" speed="10.484915" pos="430.373804" lane="e_0"/>
        <vehicle id="f.27" speed="11.150766" pos="410.619558" lane="e_0"/>
        <vehicle id="f.28" speed="12.014971" pos="390.084649" lane="e_0"/>
        <vehicle id="f.29" speed="12.723033" pos="150.496414" lane="e_0"/>
        <vehicle id="f.30" speed="14.210691" pos="121.962680" lane="e_0"/>
        <vehicle id="f.31" speed="11.208396" pos="38.230116" lane="e_0"/>
    </timestep>
    <timestep time="286.000">
        <vehicle id="f.24" speed="10.920915" pos="483.091893" lane="e_0"/>
        <vehicle id="f.25" speed="10.153803" pos="461.879248" lane="e_0"/>
        <vehicle id="f.26" speed="11.199752" pos="441.573556" lane="e_0"/>
        <vehicle id="f.27" speed="10.833373" pos="421.452931" lane="e_0"/>
        <vehicle id="f.28" speed="11.320216" pos="401.404865" lane="e_0"/>
        <vehicle id="f.29" speed="12.084979" pos="162.581393" lane="e_0"/>
        <vehicle id="f.30" speed="14.177686" pos="136.140365" lane="e_0"/>
        <vehicle id="f.31" speed="13.598045" pos="51.828161" lane="e_0"/>
    </timestep>
    <timestep time="287.000">
        <vehicle id="f.24" speed="10.862188" pos="493.954081" lane="e_0"/>
        <vehicle id="f.25" speed="11.365470" pos="473.244718" lane="e_0"/>
        <vehicle id="f.26" speed="10.148767" pos="451.722323" lane="e_0"/>
        <vehicle id="f.27" speed="10.536787" pos="431.989718" lane="e_0"/>
        <vehicle id="f.28" speed="10.617783" pos="412.022648" lane="e_0"/>
        <vehicle id="f.29" speed="11.784052" pos="174.365445" lane="e_0"/>
        <vehicle id="f.30" speed="13.373246" pos="149.513611" lane="e_0"/>
        <vehicle id="f.31" speed="14.982951" pos="66.811112" lane="e_0"/>
    </timestep>
    <timestep time="288.000">
        <vehicle id="f.25" speed="10.374528" pos="483.619246" lane="e_0"/>
        <vehicle id="f.26" speed="12.125776" pos="463.848099" lane="e_0"/>
        <vehicle id="f.27" speed="9.886029" pos="441.875748" lane="e_0"/>
        <vehicle id="f.28" speed="10.880239" pos="422.902887" lane="e_0"/>
        <vehicle id="f.29" speed="11.753791" pos="186.119236" lane="e_0"/>
        <vehicle id="f.30" speed="13.092272" pos="162.605883" lane="e_0"/>
        <vehicle id="f.31" speed="15.996241" pos="82.807353" lane="e_0"/>
    </timestep>
    <timestep time="289.000">
        <vehicle id="f.25" speed="11.895607" pos="495.514853" lane="e_0"/>
        <vehicle id="f.26" speed="10.476963" pos="474.325061" lane="e_0"/>
        <vehicle id="f.27" speed="12.385833" pos="454.261581" lane="e_0"/>
        <vehicle id="f.28" speed="9.968968" pos="432.871854" lane="e_0"/>
        <vehicle id="f.29" speed="12.190674" pos="198.309910" lane="e_0"/>
        <vehicle id="f.30" speed="12.103735" pos="174.709618" lane="e_0"/>
        <vehicle id="f.31" speed="15.222874" pos="98.030227" lane="e_0"/>
    </timestep>
    <timestep time="290.000">
        <vehicle id="f.26" speed="11.537213" pos="485.862274" lane="e_0"/>
        <vehicle id="f.27" speed="10.859747" pos="465.121328" lane="e_0"/>
        <vehicle id="f.28" speed="12.554408" pos="445.426263" lane="e_0"/>
        <vehicle id="f.29" speed="12.418465" pos="210.728375" lane="e_0"/>
        <vehicle id="f.30" speed="12.919600" pos="187.629218" lane="e_0"/>
        <vehicle id="f.31" speed="14.916445" pos="112.946672" lane="e_0"/>
    </timestep>
    <timestep time="291.000">
        <vehicle id="f.26" speed="11.552313" pos="497.414587" lane="e_0"/>
        <vehicle id="f.27" speed="11.534429" pos="476.655757" lane="e_0"/>
        <vehicle id="f.28" speed="10.502961" pos="455.929224" lane="e_0"/>
        <vehicle id="f.29" speed="12.292053" pos="223.020428" lane="e_0"/>
        <vehicle id="f.30" speed="12.246950" pos="199.876168" lane="e_0"/>
        <vehicle id="f.31" speed="15.279701" pos="128.226373" lane="e_0"/>
    </timestep>
    <timestep time="292.000">
        <vehicle id="f.27" speed="11.774318" pos="488.430075" lane="e_0"/>
        <vehicle id="f.28" speed="11.463122" pos="467.392346" lane="e_0"/>
        <vehicle id="f.29" speed="12.362207" pos="235.382635" lane="e_0"/>
        <vehicle id="f.30" speed="12.227390" pos="212.103558" lane="e_0"/>
        <vehicle id="f.31" speed="15.271878" pos="143.498251" lane="e_0"/>
    </timestep>
    <timestep time="293.000">
        <vehicle id="f.28" speed="12.045184" pos="479.437529" lane="e_0"/>
        <vehicle id="f.29" speed="12.722409" pos="248.105044" lane="e_0"/>
        <vehicle id="f.30" speed="12.239049" pos="224.342608" lane="e_0"/>
        <vehicle id="f.31" speed="15.148803" pos="158.647053" lane="e_0"/>
    </timestep>
    <timestep time="294.000">
        <vehicle id="f.28" speed="14.129866" pos="493.567396" lane="e_0"/>
        <vehicle id="f.29" speed="12.042295" pos="260.147339" lane="e_0"/>
        <vehicle id="f.30" speed="13.352928" pos="237.695536" lane="e_0"/>
        <vehicle id="f.31" speed="15.225308" pos="173.872361" lane="e_0"/>
    </timestep>
    <timestep time="295.000">
        <vehicle id="f.29" speed="12.414044" pos="272.561383" lane="e_0"/>
        <vehicle id="f.30" speed="12.507328" pos="250.202864" lane="e_0"/>
        <vehicle id="f.31" speed="14.893301" pos="188.765662" lane="e_0"/>
    </timestep>
    <timestep time="296.000">
        <vehicle id="f.29" speed="12.290814" pos="284.852197" lane="e_0"/>
        <vehicle id="f.30" speed="13.173130" pos="263.375994" lane="e_0"/>
        <vehicle id="f.31" speed="15.860595" pos="204.626257" lane="e_0"/>
    </timestep>
    <timestep time="297.000">
        <vehicle id="f.29" speed="12.796283" pos="297.648479" lane="e_0"/>
        <vehicle id="f.30" speed="11.982611" pos="275.358605" lane="e_0"/>
        <vehicle id="f.31" speed="15.907432" pos="220.533690" lane="e_0"/>
    </timestep>
    <timestep time="298.000">
        <vehicle id="f.29" speed="12.718672" pos="310.367151" lane="e_0"/>
        <vehicle id="f.30" speed="12.500367" pos="287.858972" lane="e_0"/>
        <vehicle id="f.31" speed="15.425269" pos="235.958959" lane="e_0"/>
    </timestep>
    <timestep time="299.000">
        <vehicle id="f.29" speed="12.126291" pos="322.493442" lane="e_0"/>
        <vehicle id="f.30" speed="12.820324" pos="300.679296" lane="e_0"/>
        <vehicle id="f.31" speed="14.839312" pos="250.798270" lane="e_0"/>
    </timestep>
</fcd-export>
