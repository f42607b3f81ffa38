<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="follow" speed="16.500000" pos="350.000000" lane="AB_0"/>
        <vehicle id="lead" speed="16.500000" pos="376.000000" lane="AB_0"/>
        <vehicle id="third" speed="16.000000" pos="320.000000" lane="AB_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="follow" speed="16.073509" pos="366.073509" lane="AB_0"/>
        <vehicle id="lead" speed="15.511689" pos="391.511689" lane="AB_0"/>
        <vehicle id="third" speed="17.940627" pos="337.940627" lane="AB_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="follow" speed="15.351120" pos="381.424629" lane="AB_0"/>
        <vehicle id="lead" speed="16.031121" pos="7.542810" lane="BC_0"/>
        <vehicle id="third" speed="17.156407" pos="355.097033" lane="AB_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="follow" speed="16.677636" pos="398.102265" lane="AB_0"/>
        <vehicle id="lead" speed="16.666356" pos="24.209166" lane="BC_0"/>
        <vehicle id="third" speed="15.898238" pos="370.995272" lane="AB_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="follow" speed="16.442385" pos="14.544650" lane="BC_0"/>
        <vehicle id="lead" speed="16.265198" pos="40.474364" lane="BC_0"/>
        <vehicle id="third" speed="12.782277" pos="383.777549" lane="AB_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="f.0" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="follow" speed="15.951543" pos="30.496193" lane="BC_0"/>
        <vehicle id="lead" speed="15.752580" pos="56.226944" lane="BC_0"/>
        <vehicle id="third" speed="9.565972" pos="393.343520" lane="AB_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="f.0" speed="1.993986" pos="7.093986" lane="AB_0"/>
        <vehicle id="follow" speed="15.140732" pos="45.636925" lane="BC_0"/>
        <vehicle id="lead" speed="15.782451" pos="72.009395" lane="BC_0"/>
        <vehicle id="third" speed="5.065972" pos="398.409492" lane="AB_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="f.0" speed="3.857827" pos="10.951813" lane="AB_0"/>
        <vehicle id="follow" speed="15.543563" pos="61.180489" lane="BC_0"/>
        <vehicle id="lead" speed="16.280472" pos="88.289867" lane="BC_0"/>
        <vehicle id="third" speed="0.565972" pos="398.975463" lane="AB_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="f.0" speed="6.379493" pos="17.331306" lane="AB_0"/>
        <vehicle id="follow" speed="16.233354" pos="77.413843" lane="BC_0"/>
        <vehicle id="lead" speed="16.570250" pos="104.860117" lane="BC_0"/>
        <vehicle id="third" speed="0.020424" pos="398.995887" lane="AB_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="f.0" speed="8.560940" pos="25.892246" lane="AB_0"/>
        <vehicle id="follow" speed="16.406988" pos="93.820830" lane="BC_0"/>
        <vehicle id="lead" speed="16.084265" pos="120.944382" lane="BC_0"/>
        <vehicle id="third" speed="0.001750" pos="398.997637" lane="AB_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="f.0" speed="11.100883" pos="36.993129" lane="AB_0"/>
        <vehicle id="f.1" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="follow" speed="15.899291" pos="109.720121" lane="BC_0"/>
        <vehicle id="lead" speed="16.295359" pos="137.239741" lane="BC_0"/>
        <vehicle id="third" speed="0.000897" pos="398.998534" lane="AB_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="f.0" speed="13.301700" pos="50.294829" lane="AB_0"/>
        <vehicle id="f.1" speed="1.776480" pos="6.876480" lane="AB_0"/>
        <vehicle id="follow" speed="16.338275" pos="126.058396" lane="BC_0"/>
        <vehicle id="lead" speed="16.065318" pos="153.305059" lane="BC_0"/>
        <vehicle id="third" speed="0.000346" pos="398.998881" lane="AB_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="f.0" speed="14.830100" pos="65.124929" lane="AB_0"/>
        <vehicle id="f.1" speed="3.222568" pos="10.099048" lane="AB_0"/>
        <vehicle id="follow" speed="16.298290" pos="142.356686" lane="BC_0"/>
        <vehicle id="lead" speed="16.219593" pos="169.524653" lane="BC_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998881" lane="AB_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="f.0" speed="16.722493" pos="81.847422" lane="AB_0"/>
        <vehicle id="f.1" speed="5.514835" pos="15.613883" lane="AB_0"/>
        <vehicle id="follow" speed="16.401729" pos="158.758415" lane="BC_0"/>
        <vehicle id="lead" speed="15.609272" pos="185.133924" lane="BC_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998881" lane="AB_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="f.0" speed="17.277909" pos="99.125332" lane="AB_0"/>
        <vehicle id="f.1" speed="7.120982" pos="22.734865" lane="AB_0"/>
        <vehicle id="follow" speed="15.517570" pos="174.275984" lane="BC_0"/>
        <vehicle id="lead" speed="16.550644" pos="201.684568" lane="BC_0"/>
        <vehicle id="third" speed="0.000118" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="f.0" speed="16.426633" pos="115.551964" lane="AB_0"/>
        <vehicle id="f.1" speed="9.682212" pos="32.417077" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="follow" speed="16.149481" pos="190.425465" lane="BC_0"/>
        <vehicle id="lead" speed="16.381632" pos="218.066200" lane="BC_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="f.0" speed="17.239500" pos="132.791464" lane="AB_0"/>
        <vehicle id="f.1" speed="12.114024" pos="44.531101" lane="AB_0"/>
        <vehicle id="f.2" speed="2.437003" pos="7.537003" lane="AB_0"/>
        <vehicle id="follow" speed="17.136339" pos="207.561804" lane="BC_0"/>
        <vehicle id="lead" speed="16.427991" pos="234.494192" lane="BC_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="f.0" speed="16.416294" pos="149.207759" lane="AB_0"/>
        <vehicle id="f.1" speed="14.370730" pos="58.901831" lane="AB_0"/>
        <vehicle id="f.2" speed="4.746933" pos="12.283936" lane="AB_0"/>
        <vehicle id="follow" speed="16.972473" pos="224.534276" lane="BC_0"/>
        <vehicle id="lead" speed="16.380189" pos="250.874381" lane="BC_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="f.0" speed="16.927109" pos="166.134867" lane="AB_0"/>
        <vehicle id="f.1" speed="15.327655" pos="74.229487" lane="AB_0"/>
        <vehicle id="f.2" speed="6.291722" pos="18.575658" lane="AB_0"/>
        <vehicle id="follow" speed="16.259722" pos="240.793998" lane="BC_0"/>
        <vehicle id="lead" speed="16.217349" pos="267.091729" lane="BC_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="f.0" speed="16.801636" pos="182.936504" lane="AB_0"/>
        <vehicle id="f.1" speed="14.711233" pos="88.940720" lane="AB_0"/>
        <vehicle id="f.2" speed="8.116628" pos="26.692286" lane="AB_0"/>
        <vehicle id="follow" speed="15.811657" pos="256.605656" lane="BC_0"/>
        <vehicle id="lead" speed="16.511977" pos="283.603706" lane="BC_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="f.0" speed="16.454631" pos="199.391135" lane="AB_0"/>
        <vehicle id="f.1" speed="14.393538" pos="103.334258" lane="AB_0"/>
        <vehicle id="f.2" speed="10.316506" pos="37.008792" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="follow" speed="16.171720" pos="272.777375" lane="BC_0"/>
        <vehicle id="lead" speed="16.173042" pos="299.776748" lane="BC_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="f.0" speed="16.916111" pos="216.307246" lane="AB_0"/>
        <vehicle id="f.1" speed="15.422542" pos="118.756801" lane="AB_0"/>
        <vehicle id="f.2" speed="11.675129" pos="48.683921" lane="AB_0"/>
        <vehicle id="f.3" speed="2.361635" pos="7.461635" lane="AB_0"/>
        <vehicle id="follow" speed="16.346751" pos="289.124127" lane="BC_0"/>
        <vehicle id="lead" speed="15.417090" pos="15.193839" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="f.0" speed="17.472818" pos="233.780065" lane="AB_0"/>
        <vehicle id="f.1" speed="15.605272" pos="134.362072" lane="AB_0"/>
        <vehicle id="f.2" speed="13.912635" pos="62.596556" lane="AB_0"/>
        <vehicle id="f.3" speed="4.250835" pos="11.712471" lane="AB_0"/>
        <vehicle id="follow" speed="16.100049" pos="5.224176" lane="CD_0"/>
        <vehicle id="lead" speed="15.820653" pos="31.014492" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="f.0" speed="17.583134" pos="251.363199" lane="AB_0"/>
        <vehicle id="f.1" speed="15.408790" pos="149.770862" lane="AB_0"/>
        <vehicle id="f.2" speed="15.222685" pos="77.819241" lane="AB_0"/>
        <vehicle id="f.3" speed="6.442816" pos="18.155287" lane="AB_0"/>
        <vehicle id="follow" speed="15.927539" pos="21.151714" lane="CD_0"/>
        <vehicle id="lead" speed="15.976188" pos="46.990680" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="f.0" speed="17.558377" pos="268.921576" lane="AB_0"/>
        <vehicle id="f.1" speed="14.904170" pos="164.675032" lane="AB_0"/>
        <vehicle id="f.2" speed="16.574047" pos="94.393287" lane="AB_0"/>
        <vehicle id="f.3" speed="8.807955" pos="26.963241" lane="AB_0"/>
        <vehicle id="follow" speed="15.559394" pos="36.711108" lane="CD_0"/>
        <vehicle id="lead" speed="15.653199" pos="62.643879" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="f.0" speed="17.566201" pos="286.487776" lane="AB_0"/>
        <vehicle id="f.1" speed="14.703022" pos="179.378054" lane="AB_0"/>
        <vehicle id="f.2" speed="16.385968" pos="110.779256" lane="AB_0"/>
        <vehicle id="f.3" speed="11.030906" pos="37.994147" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="follow" speed="15.488446" pos="52.199554" lane="CD_0"/>
        <vehicle id="lead" speed="16.157662" pos="78.801541" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="f.0" speed="16.787919" pos="303.275695" lane="AB_0"/>
        <vehicle id="f.1" speed="15.091275" pos="194.469329" lane="AB_0"/>
        <vehicle id="f.2" speed="16.043718" pos="126.822974" lane="AB_0"/>
        <vehicle id="f.3" speed="13.124231" pos="51.118378" lane="AB_0"/>
        <vehicle id="f.4" speed="1.933332" pos="7.033332" lane="AB_0"/>
        <vehicle id="follow" speed="16.457321" pos="68.656874" lane="CD_0"/>
        <vehicle id="lead" speed="16.156185" pos="94.957726" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="f.0" speed="16.909679" pos="320.185374" lane="AB_0"/>
        <vehicle id="f.1" speed="15.099133" pos="209.568462" lane="AB_0"/>
        <vehicle id="f.2" speed="16.368640" pos="143.191614" lane="AB_0"/>
        <vehicle id="f.3" speed="14.454361" pos="65.572739" lane="AB_0"/>
        <vehicle id="f.4" speed="4.502333" pos="11.535665" lane="AB_0"/>
        <vehicle id="follow" speed="16.140915" pos="84.797789" lane="CD_0"/>
        <vehicle id="lead" speed="16.037202" pos="110.994928" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="f.0" speed="17.534066" pos="337.719440" lane="AB_0"/>
        <vehicle id="f.1" speed="14.503261" pos="224.071723" lane="AB_0"/>
        <vehicle id="f.2" speed="16.030570" pos="159.222184" lane="AB_0"/>
        <vehicle id="f.3" speed="15.851984" pos="81.424723" lane="AB_0"/>
        <vehicle id="f.4" speed="6.461848" pos="17.997513" lane="AB_0"/>
        <vehicle id="follow" speed="15.507658" pos="100.305447" lane="CD_0"/>
        <vehicle id="lead" speed="16.052166" pos="127.047095" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="f.0" speed="16.746227" pos="354.465667" lane="AB_0"/>
        <vehicle id="f.1" speed="15.048951" pos="239.120674" lane="AB_0"/>
        <vehicle id="f.2" speed="15.707388" pos="174.929572" lane="AB_0"/>
        <vehicle id="f.3" speed="17.302860" pos="98.727584" lane="AB_0"/>
        <vehicle id="f.4" speed="7.798916" pos="25.796429" lane="AB_0"/>
        <vehicle id="follow" speed="16.121067" pos="116.426513" lane="CD_0"/>
        <vehicle id="lead" speed="15.398768" pos="142.445863" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="f.0" speed="15.473679" pos="369.939346" lane="AB_0"/>
        <vehicle id="f.1" speed="15.195727" pos="254.316402" lane="AB_0"/>
        <vehicle id="f.2" speed="15.934041" pos="190.863613" lane="AB_0"/>
        <vehicle id="f.3" speed="17.916625" pos="116.644209" lane="AB_0"/>
        <vehicle id="f.4" speed="9.792693" pos="35.589122" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="follow" speed="15.477410" pos="131.903923" lane="CD_0"/>
        <vehicle id="lead" speed="15.397252" pos="157.843115" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="f.0" speed="10.973679" pos="380.913025" lane="AB_0"/>
        <vehicle id="f.1" speed="15.275892" pos="269.592294" lane="AB_0"/>
        <vehicle id="f.2" speed="15.917486" pos="206.781099" lane="AB_0"/>
        <vehicle id="f.3" speed="17.887022" pos="134.531231" lane="AB_0"/>
        <vehicle id="f.4" speed="11.465434" pos="47.054556" lane="AB_0"/>
        <vehicle id="f.5" speed="2.416497" pos="7.516497" lane="AB_0"/>
        <vehicle id="follow" speed="15.240644" pos="147.144567" lane="CD_0"/>
        <vehicle id="lead" speed="16.197977" pos="174.041093" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="f.0" speed="7.059392" pos="387.972417" lane="AB_0"/>
        <vehicle id="f.1" speed="15.017432" pos="284.609726" lane="AB_0"/>
        <vehicle id="f.2" speed="16.787995" pos="223.569094" lane="AB_0"/>
        <vehicle id="f.3" speed="17.540748" pos="152.071980" lane="AB_0"/>
        <vehicle id="f.4" speed="13.187503" pos="60.242059" lane="AB_0"/>
        <vehicle id="f.5" speed="3.744820" pos="11.261317" lane="AB_0"/>
        <vehicle id="follow" speed="16.454903" pos="163.599470" lane="CD_0"/>
        <vehicle id="lead" speed="16.550055" pos="190.591148" lane="CD_0"/>
        <vehicle id="third" speed="0.000000" pos="398.998998" lane="AB_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="f.0" speed="3.325951" pos="391.298367" lane="AB_0"/>
        <vehicle id="f.1" speed="14.465706" pos="299.075432" lane="AB_0"/>
        <vehicle id="f.2" speed="16.395445" pos="239.964539" lane="AB_0"/>
        <vehicle id="f.3" speed="17.186316" pos="169.258296" lane="AB_0"/>
        <vehicle id="f.4" speed="15.227387" pos="75.469447" lane="AB_0"/>
        <vehicle id="f.5" speed="5.579000" pos="16.840318" lane="AB_0"/>
        <vehicle id="follow" speed="16.036473" pos="179.635944" lane="CD_0"/>
        <vehicle id="lead" speed="15.831218" pos="206.422366" lane="CD_0"/>
        <vehicle id="third" speed="1.500866" pos="0.499864" lane="BC_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="f.0" speed="1.464737" pos="392.763104" lane="AB_0"/>
        <vehicle id="f.1" speed="15.148169" pos="314.223601" lane="AB_0"/>
        <vehicle id="f.2" speed="15.958265" pos="255.922804" lane="AB_0"/>
        <vehicle id="f.3" speed="17.278116" pos="186.536412" lane="AB_0"/>
        <vehicle id="f.4" speed="16.429762" pos="91.899209" lane="AB_0"/>
        <vehicle id="f.5" speed="8.045261" pos="24.885579" lane="AB_0"/>
        <vehicle id="follow" speed="15.756052" pos="195.391995" lane="CD_0"/>
        <vehicle id="lead" speed="16.590726" pos="223.013092" lane="CD_0"/>
        <vehicle id="third" speed="3.852182" pos="4.352046" lane="BC_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="f.0" speed="2.951208" pos="395.714312" lane="AB_0"/>
        <vehicle id="f.1" speed="14.808001" pos="329.031602" lane="AB_0"/>
        <vehicle id="f.2" speed="15.775938" pos="271.698742" lane="AB_0"/>
        <vehicle id="f.3" speed="16.820390" pos="203.356802" lane="AB_0"/>
        <vehicle id="f.4" speed="16.461091" pos="108.360299" lane="AB_0"/>
        <vehicle id="f.5" speed="10.626248" pos="35.511827" lane="AB_0"/>
        <vehicle id="f.6" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="follow" speed="16.905047" pos="212.297042" lane="CD_0"/>
        <vehicle id="lead" speed="16.666558" pos="239.679651" lane="CD_0"/>
        <vehicle id="third" speed="5.496705" pos="9.848751" lane="BC_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="f.0" speed="4.275965" pos="399.990278" lane="AB_0"/>
        <vehicle id="f.1" speed="14.488090" pos="343.519692" lane="AB_0"/>
        <vehicle id="f.2" speed="16.215870" pos="287.914612" lane="AB_0"/>
        <vehicle id="f.3" speed="16.874236" pos="220.231038" lane="AB_0"/>
        <vehicle id="f.4" speed="16.957346" pos="125.317645" lane="AB_0"/>
        <vehicle id="f.5" speed="12.776666" pos="48.288493" lane="AB_0"/>
        <vehicle id="f.6" speed="1.562657" pos="6.662657" lane="AB_0"/>
        <vehicle id="follow" speed="17.068133" pos="229.365175" lane="CD_0"/>
        <vehicle id="lead" speed="16.605103" pos="256.284754" lane="CD_0"/>
        <vehicle id="third" speed="6.993578" pos="16.842329" lane="BC_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="f.0" speed="6.264594" pos="6.254871" lane="BC_0"/>
        <vehicle id="f.1" speed="15.200948" pos="358.720640" lane="AB_0"/>
        <vehicle id="f.2" speed="16.842256" pos="304.756868" lane="AB_0"/>
        <vehicle id="f.3" speed="17.192393" pos="237.423431" lane="AB_0"/>
        <vehicle id="f.4" speed="15.980884" pos="141.298529" lane="AB_0"/>
        <vehicle id="f.5" speed="13.837604" pos="62.126096" lane="AB_0"/>
        <vehicle id="f.6" speed="3.530324" pos="10.192981" lane="AB_0"/>
        <vehicle id="follow" speed="16.953080" pos="246.318255" lane="CD_0"/>
        <vehicle id="lead" speed="15.667219" pos="271.951973" lane="CD_0"/>
        <vehicle id="third" speed="8.746825" pos="25.589154" lane="BC_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="f.0" speed="7.948085" pos="14.202956" lane="BC_0"/>
        <vehicle id="f.1" speed="14.459567" pos="373.180207" lane="AB_0"/>
        <vehicle id="f.2" speed="16.307951" pos="321.064819" lane="AB_0"/>
        <vehicle id="f.3" speed="17.899964" pos="255.323395" lane="AB_0"/>
        <vehicle id="f.4" speed="16.068417" pos="157.366946" lane="AB_0"/>
        <vehicle id="f.5" speed="12.787616" pos="74.913712" lane="AB_0"/>
        <vehicle id="f.6" speed="5.618813" pos="15.811794" lane="AB_0"/>
        <vehicle id="follow" speed="16.097973" pos="262.416228" lane="CD_0"/>
        <vehicle id="lead" speed="15.439027" pos="287.391000" lane="CD_0"/>
        <vehicle id="third" speed="10.107101" pos="35.696255" lane="BC_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="f.0" speed="10.350560" pos="24.553516" lane="BC_0"/>
        <vehicle id="f.1" speed="14.345689" pos="387.525897" lane="AB_0"/>
        <vehicle id="f.2" speed="16.209691" pos="337.274510" lane="AB_0"/>
        <vehicle id="f.3" speed="16.831585" pos="272.154981" lane="AB_0"/>
        <vehicle id="f.4" speed="16.155855" pos="173.522801" lane="AB_0"/>
        <vehicle id="f.5" speed="13.251017" pos="88.164729" lane="AB_0"/>
        <vehicle id="f.6" speed="7.122037" pos="22.933831" lane="AB_0"/>
        <vehicle id="follow" speed="15.858957" pos="278.275186" lane="CD_0"/>
        <vehicle id="third" speed="11.897446" pos="47.593701" lane="BC_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="f.0" speed="12.296038" pos="36.849554" lane="BC_0"/>
        <vehicle id="f.1" speed="15.208784" pos="2.734680" lane="BC_0"/>
        <vehicle id="f.2" speed="16.573610" pos="353.848120" lane="AB_0"/>
        <vehicle id="f.3" speed="17.849260" pos="290.004240" lane="AB_0"/>
        <vehicle id="f.4" speed="16.594612" pos="190.117413" lane="AB_0"/>
        <vehicle id="f.5" speed="13.432316" pos="101.597045" lane="AB_0"/>
        <vehicle id="f.6" speed="8.781952" pos="31.715784" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="follow" speed="17.452993" pos="295.728179" lane="CD_0"/>
        <vehicle id="third" speed="13.712166" pos="61.305867" lane="BC_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="f.0" speed="14.327652" pos="51.177206" lane="BC_0"/>
        <vehicle id="f.1" speed="14.982052" pos="17.716733" lane="BC_0"/>
        <vehicle id="f.2" speed="16.265389" pos="370.113509" lane="AB_0"/>
        <vehicle id="f.3" speed="17.572147" pos="307.576387" lane="AB_0"/>
        <vehicle id="f.4" speed="16.132831" pos="206.250244" lane="AB_0"/>
        <vehicle id="f.5" speed="13.647870" pos="115.244915" lane="AB_0"/>
        <vehicle id="f.6" speed="10.628520" pos="42.344303" lane="AB_0"/>
        <vehicle id="f.7" speed="2.431654" pos="7.531654" lane="AB_0"/>
        <vehicle id="third" speed="15.342764" pos="76.648631" lane="BC_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="f.0" speed="15.575797" pos="66.753003" lane="BC_0"/>
        <vehicle id="f.1" speed="14.934748" pos="32.651480" lane="BC_0"/>
        <vehicle id="f.2" speed="15.816990" pos="385.930499" lane="AB_0"/>
        <vehicle id="f.3" speed="17.899545" pos="325.475932" lane="AB_0"/>
        <vehicle id="f.4" speed="17.048087" pos="223.298331" lane="AB_0"/>
        <vehicle id="f.5" speed="13.558999" pos="128.803914" lane="AB_0"/>
        <vehicle id="f.6" speed="12.932449" pos="55.276752" lane="AB_0"/>
        <vehicle id="f.7" speed="4.777711" pos="12.309365" lane="AB_0"/>
        <vehicle id="third" speed="17.133546" pos="93.782177" lane="BC_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="f.0" speed="16.527717" pos="83.280720" lane="BC_0"/>
        <vehicle id="f.1" speed="14.769503" pos="47.420984" lane="BC_0"/>
        <vehicle id="f.2" speed="15.647945" pos="1.578444" lane="BC_0"/>
        <vehicle id="f.3" speed="17.631521" pos="343.107453" lane="AB_0"/>
        <vehicle id="f.4" speed="16.849447" pos="240.147778" lane="AB_0"/>
        <vehicle id="f.5" speed="12.746771" pos="141.550685" lane="AB_0"/>
        <vehicle id="f.6" speed="14.926874" pos="70.203626" lane="AB_0"/>
        <vehicle id="f.7" speed="7.130031" pos="19.439396" lane="AB_0"/>
        <vehicle id="third" speed="17.618789" pos="111.400966" lane="BC_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="f.0" speed="16.521886" pos="99.802607" lane="BC_0"/>
        <vehicle id="f.1" speed="15.038101" pos="62.459085" lane="BC_0"/>
        <vehicle id="f.2" speed="16.749289" pos="18.327733" lane="BC_0"/>
        <vehicle id="f.3" speed="17.738665" pos="360.846119" lane="AB_0"/>
        <vehicle id="f.4" speed="15.952184" pos="256.099962" lane="AB_0"/>
        <vehicle id="f.5" speed="13.565961" pos="155.116646" lane="AB_0"/>
        <vehicle id="f.6" speed="16.240064" pos="86.443690" lane="AB_0"/>
        <vehicle id="f.7" speed="8.990862" pos="28.430258" lane="AB_0"/>
        <vehicle id="third" speed="17.724229" pos="129.125195" lane="BC_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="f.0" speed="17.030570" pos="116.833177" lane="BC_0"/>
        <vehicle id="f.1" speed="15.440685" pos="77.899770" lane="BC_0"/>
        <vehicle id="f.2" speed="15.780502" pos="34.108235" lane="BC_0"/>
        <vehicle id="f.3" speed="17.017698" pos="377.863817" lane="AB_0"/>
        <vehicle id="f.4" speed="16.650784" pos="272.750746" lane="AB_0"/>
        <vehicle id="f.5" speed="13.742811" pos="168.859458" lane="AB_0"/>
        <vehicle id="f.6" speed="16.693030" pos="103.136720" lane="AB_0"/>
        <vehicle id="f.7" speed="11.545842" pos="39.976100" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="third" speed="17.976263" pos="147.101458" lane="BC_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="f.0" speed="17.415617" pos="134.248794" lane="BC_0"/>
        <vehicle id="f.1" speed="14.670009" pos="92.569779" lane="BC_0"/>
        <vehicle id="f.2" speed="16.188410" pos="50.296645" lane="BC_0"/>
        <vehicle id="f.3" speed="17.074170" pos="394.937987" lane="AB_0"/>
        <vehicle id="f.4" speed="16.211702" pos="288.962448" lane="AB_0"/>
        <vehicle id="f.5" speed="12.986833" pos="181.846291" lane="AB_0"/>
        <vehicle id="f.6" speed="17.278228" pos="120.414948" lane="AB_0"/>
        <vehicle id="f.7" speed="13.553424" pos="53.529524" lane="AB_0"/>
        <vehicle id="f.8" speed="2.590466" pos="7.690466" lane="AB_0"/>
        <vehicle id="third" speed="17.655687" pos="164.757145" lane="BC_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="f.0" speed="17.617256" pos="151.866050" lane="BC_0"/>
        <vehicle id="f.1" speed="15.072891" pos="107.642670" lane="BC_0"/>
        <vehicle id="f.2" speed="15.765863" pos="66.062508" lane="BC_0"/>
        <vehicle id="f.3" speed="17.283612" pos="12.221599" lane="BC_0"/>
        <vehicle id="f.4" speed="17.064516" pos="306.026965" lane="AB_0"/>
        <vehicle id="f.5" speed="13.293410" pos="195.139701" lane="AB_0"/>
        <vehicle id="f.6" speed="16.402789" pos="136.817737" lane="AB_0"/>
        <vehicle id="f.7" speed="13.808878" pos="67.338402" lane="AB_0"/>
        <vehicle id="f.8" speed="4.404562" pos="12.095028" lane="AB_0"/>
        <vehicle id="third" speed="17.268402" pos="182.025547" lane="BC_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="f.0" speed="16.596753" pos="168.462803" lane="BC_0"/>
        <vehicle id="f.1" speed="14.571394" pos="122.214064" lane="BC_0"/>
        <vehicle id="f.2" speed="15.956687" pos="82.019195" lane="BC_0"/>
        <vehicle id="f.3" speed="17.680151" pos="29.901749" lane="BC_0"/>
        <vehicle id="f.4" speed="16.927330" pos="322.954295" lane="AB_0"/>
        <vehicle id="f.5" speed="12.575790" pos="207.715490" lane="AB_0"/>
        <vehicle id="f.6" speed="16.920715" pos="153.738453" lane="AB_0"/>
        <vehicle id="f.7" speed="14.627052" pos="81.965455" lane="AB_0"/>
        <vehicle id="f.8" speed="6.317742" pos="18.412770" lane="AB_0"/>
        <vehicle id="third" speed="17.164971" pos="199.190519" lane="BC_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="f.0" speed="17.516110" pos="185.978913" lane="BC_0"/>
        <vehicle id="f.1" speed="15.018266" pos="137.232330" lane="BC_0"/>
        <vehicle id="f.2" speed="16.129933" pos="98.149128" lane="BC_0"/>
        <vehicle id="f.3" speed="17.390999" pos="47.292749" lane="BC_0"/>
        <vehicle id="f.4" speed="17.159953" pos="340.114247" lane="AB_0"/>
        <vehicle id="f.5" speed="13.099839" pos="220.815330" lane="AB_0"/>
        <vehicle id="f.6" speed="17.134036" pos="170.872488" lane="AB_0"/>
        <vehicle id="f.7" speed="14.060214" pos="96.025669" lane="AB_0"/>
        <vehicle id="f.8" speed="7.693050" pos="26.105820" lane="AB_0"/>
        <vehicle id="third" speed="17.495388" pos="216.685906" lane="BC_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="f.0" speed="16.929468" pos="202.908381" lane="BC_0"/>
        <vehicle id="f.1" speed="15.134489" pos="152.366818" lane="BC_0"/>
        <vehicle id="f.2" speed="16.007474" pos="114.156601" lane="BC_0"/>
        <vehicle id="f.3" speed="16.860722" pos="64.153471" lane="BC_0"/>
        <vehicle id="f.4" speed="15.998787" pos="356.113035" lane="AB_0"/>
        <vehicle id="f.5" speed="13.564269" pos="234.379599" lane="AB_0"/>
        <vehicle id="f.6" speed="16.243167" pos="187.115655" lane="AB_0"/>
        <vehicle id="f.7" speed="14.469333" pos="110.495002" lane="AB_0"/>
        <vehicle id="f.8" speed="10.048659" pos="36.154479" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="third" speed="17.784640" pos="234.470546" lane="BC_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="f.0" speed="17.213615" pos="220.121996" lane="BC_0"/>
        <vehicle id="f.1" speed="14.376503" pos="166.743322" lane="BC_0"/>
        <vehicle id="f.2" speed="15.765479" pos="129.922081" lane="BC_0"/>
        <vehicle id="f.3" speed="17.344861" pos="81.498332" lane="BC_0"/>
        <vehicle id="f.4" speed="16.724361" pos="372.837396" lane="AB_0"/>
        <vehicle id="f.5" speed="13.509191" pos="247.888790" lane="AB_0"/>
        <vehicle id="f.6" speed="16.852442" pos="203.968097" lane="AB_0"/>
        <vehicle id="f.7" speed="14.376556" pos="124.871558" lane="AB_0"/>
        <vehicle id="f.8" speed="11.659345" pos="47.813824" lane="AB_0"/>
        <vehicle id="f.9" speed="1.523311" pos="6.623311" lane="AB_0"/>
        <vehicle id="third" speed="17.834825" pos="252.305371" lane="BC_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="f.0" speed="17.015836" pos="237.137832" lane="BC_0"/>
        <vehicle id="f.1" speed="14.763451" pos="181.506773" lane="BC_0"/>
        <vehicle id="f.2" speed="15.611344" pos="145.533425" lane="BC_0"/>
        <vehicle id="f.3" speed="17.106548" pos="98.604880" lane="BC_0"/>
        <vehicle id="f.4" speed="16.772260" pos="389.609656" lane="AB_0"/>
        <vehicle id="f.5" speed="12.634034" pos="260.522824" lane="AB_0"/>
        <vehicle id="f.6" speed="16.958293" pos="220.926390" lane="AB_0"/>
        <vehicle id="f.7" speed="14.752335" pos="139.623893" lane="AB_0"/>
        <vehicle id="f.8" speed="13.984126" pos="61.797951" lane="AB_0"/>
        <vehicle id="f.9" speed="3.375152" pos="9.998463" lane="AB_0"/>
        <vehicle id="third" speed="18.028246" pos="270.333617" lane="BC_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="f.0" speed="17.501405" pos="254.639237" lane="BC_0"/>
        <vehicle id="f.1" speed="15.404106" pos="196.910879" lane="BC_0"/>
        <vehicle id="f.2" speed="16.263588" pos="161.797013" lane="BC_0"/>
        <vehicle id="f.3" speed="17.626325" pos="116.231205" lane="BC_0"/>
        <vehicle id="f.4" speed="17.111438" pos="6.721093" lane="BC_0"/>
        <vehicle id="f.5" speed="13.811773" pos="274.334597" lane="AB_0"/>
        <vehicle id="f.6" speed="17.392531" pos="238.318920" lane="AB_0"/>
        <vehicle id="f.7" speed="13.575856" pos="153.199749" lane="AB_0"/>
        <vehicle id="f.8" speed="15.372260" pos="77.170211" lane="AB_0"/>
        <vehicle id="f.9" speed="5.529359" pos="15.527823" lane="AB_0"/>
        <vehicle id="third" speed="13.528246" pos="283.861863" lane="BC_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="f.0" speed="14.421804" pos="269.061041" lane="BC_0"/>
        <vehicle id="f.1" speed="14.868066" pos="211.778945" lane="BC_0"/>
        <vehicle id="f.2" speed="15.974654" pos="177.771667" lane="BC_0"/>
        <vehicle id="f.3" speed="17.710919" pos="133.942123" lane="BC_0"/>
        <vehicle id="f.4" speed="16.186360" pos="22.907453" lane="BC_0"/>
        <vehicle id="f.5" speed="13.482598" pos="287.817194" lane="AB_0"/>
        <vehicle id="f.6" speed="17.382072" pos="255.700992" lane="AB_0"/>
        <vehicle id="f.7" speed="13.736125" pos="166.935874" lane="AB_0"/>
        <vehicle id="f.8" speed="14.926734" pos="92.096945" lane="AB_0"/>
        <vehicle id="f.9" speed="7.370721" pos="22.898544" lane="AB_0"/>
        <vehicle id="third" speed="9.419423" pos="293.281286" lane="BC_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="f.0" speed="11.786939" pos="280.847980" lane="BC_0"/>
        <vehicle id="f.1" speed="15.216272" pos="226.995217" lane="BC_0"/>
        <vehicle id="f.10" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="16.230273" pos="194.001940" lane="BC_0"/>
        <vehicle id="f.3" speed="17.249842" pos="151.191965" lane="BC_0"/>
        <vehicle id="f.4" speed="16.940062" pos="39.847515" lane="BC_0"/>
        <vehicle id="f.5" speed="13.193760" pos="301.010954" lane="AB_0"/>
        <vehicle id="f.6" speed="15.650971" pos="271.351963" lane="AB_0"/>
        <vehicle id="f.7" speed="13.854172" pos="180.790046" lane="AB_0"/>
        <vehicle id="f.8" speed="14.599354" pos="106.696299" lane="AB_0"/>
        <vehicle id="f.9" speed="9.348020" pos="32.246563" lane="AB_0"/>
        <vehicle id="third" speed="11.995128" pos="5.276414" lane="CD_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="f.0" speed="13.086509" pos="293.934489" lane="BC_0"/>
        <vehicle id="f.1" speed="15.203141" pos="242.198358" lane="BC_0"/>
        <vehicle id="f.10" speed="2.319231" pos="7.419231" lane="AB_0"/>
        <vehicle id="f.2" speed="16.555786" pos="210.557726" lane="BC_0"/>
        <vehicle id="f.3" speed="17.628001" pos="168.819965" lane="BC_0"/>
        <vehicle id="f.4" speed="16.733633" pos="56.581148" lane="BC_0"/>
        <vehicle id="f.5" speed="13.352343" pos="314.363297" lane="AB_0"/>
        <vehicle id="f.6" speed="15.067585" pos="286.419548" lane="AB_0"/>
        <vehicle id="f.7" speed="13.615504" pos="194.405550" lane="AB_0"/>
        <vehicle id="f.8" speed="15.253298" pos="121.949597" lane="AB_0"/>
        <vehicle id="f.9" speed="11.748365" pos="43.994929" lane="AB_0"/>
        <vehicle id="third" speed="13.846276" pos="19.122690" lane="CD_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="f.0" speed="14.591102" pos="8.525592" lane="CD_0"/>
        <vehicle id="f.1" speed="15.554012" pos="257.752370" lane="BC_0"/>
        <vehicle id="f.10" speed="4.067086" pos="11.486317" lane="AB_0"/>
        <vehicle id="f.2" speed="16.789498" pos="227.347224" lane="BC_0"/>
        <vehicle id="f.3" speed="17.735637" pos="186.555602" lane="BC_0"/>
        <vehicle id="f.4" speed="16.974764" pos="73.555912" lane="BC_0"/>
        <vehicle id="f.5" speed="13.437971" pos="327.801268" lane="AB_0"/>
        <vehicle id="f.6" speed="14.312851" pos="300.732398" lane="AB_0"/>
        <vehicle id="f.7" speed="14.455668" pos="208.861218" lane="AB_0"/>
        <vehicle id="f.8" speed="14.341838" pos="136.291435" lane="AB_0"/>
        <vehicle id="f.9" speed="13.122838" pos="57.117767" lane="AB_0"/>
        <vehicle id="third" speed="15.956634" pos="35.079324" lane="CD_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="f.0" speed="16.304419" pos="24.830011" lane="CD_0"/>
        <vehicle id="f.1" speed="14.674899" pos="272.427269" lane="BC_0"/>
        <vehicle id="f.10" speed="5.472452" pos="16.958768" lane="AB_0"/>
        <vehicle id="f.2" speed="16.631312" pos="243.978536" lane="BC_0"/>
        <vehicle id="f.3" speed="17.358576" pos="203.914179" lane="BC_0"/>
        <vehicle id="f.4" speed="15.921021" pos="89.476933" lane="BC_0"/>
        <vehicle id="f.5" speed="13.789700" pos="341.590968" lane="AB_0"/>
        <vehicle id="f.6" speed="13.794086" pos="314.526485" lane="AB_0"/>
        <vehicle id="f.7" speed="13.808475" pos="222.669693" lane="AB_0"/>
        <vehicle id="f.8" speed="15.620370" pos="151.911805" lane="AB_0"/>
        <vehicle id="f.9" speed="13.820377" pos="70.938144" lane="AB_0"/>
        <vehicle id="third" speed="17.060207" pos="52.139531" lane="CD_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="f.0" speed="17.291023" pos="42.121034" lane="CD_0"/>
        <vehicle id="f.1" speed="14.833006" pos="287.260275" lane="BC_0"/>
        <vehicle id="f.10" speed="7.463429" pos="24.422198" lane="AB_0"/>
        <vehicle id="f.2" speed="15.281085" pos="259.259620" lane="BC_0"/>
        <vehicle id="f.3" speed="17.846447" pos="221.760625" lane="BC_0"/>
        <vehicle id="f.4" speed="16.225259" pos="105.702192" lane="BC_0"/>
        <vehicle id="f.5" speed="12.846126" pos="354.437094" lane="AB_0"/>
        <vehicle id="f.6" speed="14.270860" pos="328.797345" lane="AB_0"/>
        <vehicle id="f.7" speed="13.732016" pos="236.401709" lane="AB_0"/>
        <vehicle id="f.8" speed="15.600186" pos="167.511992" lane="AB_0"/>
        <vehicle id="f.9" speed="13.535115" pos="84.473259" lane="AB_0"/>
        <vehicle id="third" speed="18.007078" pos="70.146609" lane="CD_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="f.0" speed="17.255961" pos="59.376995" lane="CD_0"/>
        <vehicle id="f.1" speed="14.566569" pos="1.826844" lane="CD_0"/>
        <vehicle id="f.10" speed="8.859862" pos="33.282060" lane="AB_0"/>
        <vehicle id="f.11" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="15.842378" pos="275.101998" lane="BC_0"/>
        <vehicle id="f.3" speed="17.394695" pos="239.155320" lane="BC_0"/>
        <vehicle id="f.4" speed="16.395629" pos="122.097821" lane="BC_0"/>
        <vehicle id="f.5" speed="13.337059" pos="367.774153" lane="AB_0"/>
        <vehicle id="f.6" speed="14.093930" pos="342.891275" lane="AB_0"/>
        <vehicle id="f.7" speed="14.081326" pos="250.483035" lane="AB_0"/>
        <vehicle id="f.8" speed="14.538609" pos="182.050601" lane="AB_0"/>
        <vehicle id="f.9" speed="13.439566" pos="97.912826" lane="AB_0"/>
        <vehicle id="third" speed="17.753709" pos="87.900317" lane="CD_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="f.0" speed="17.192108" pos="76.569103" lane="CD_0"/>
        <vehicle id="f.1" speed="14.475508" pos="16.302351" lane="CD_0"/>
        <vehicle id="f.10" speed="10.288473" pos="43.570533" lane="AB_0"/>
        <vehicle id="f.11" speed="1.359638" pos="6.459638" lane="AB_0"/>
        <vehicle id="f.2" speed="15.599385" pos="290.701383" lane="BC_0"/>
        <vehicle id="f.3" speed="17.599856" pos="256.755177" lane="BC_0"/>
        <vehicle id="f.4" speed="16.714238" pos="138.812059" lane="BC_0"/>
        <vehicle id="f.5" speed="13.540001" pos="381.314154" lane="AB_0"/>
        <vehicle id="f.6" speed="13.223856" pos="356.115131" lane="AB_0"/>
        <vehicle id="f.7" speed="14.111432" pos="264.594466" lane="AB_0"/>
        <vehicle id="f.8" speed="15.105941" pos="197.156542" lane="AB_0"/>
        <vehicle id="f.9" speed="13.890535" pos="111.803361" lane="AB_0"/>
        <vehicle id="third" speed="17.913461" pos="105.813778" lane="CD_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="f.0" speed="16.832747" pos="93.401850" lane="CD_0"/>
        <vehicle id="f.1" speed="14.799620" pos="31.101972" lane="CD_0"/>
        <vehicle id="f.10" speed="11.861489" pos="55.432021" lane="AB_0"/>
        <vehicle id="f.11" speed="3.174074" pos="9.633712" lane="AB_0"/>
        <vehicle id="f.2" speed="15.192813" pos="5.894195" lane="CD_0"/>
        <vehicle id="f.3" speed="17.485135" pos="274.240311" lane="BC_0"/>
        <vehicle id="f.4" speed="16.151622" pos="154.963682" lane="BC_0"/>
        <vehicle id="f.5" speed="12.951505" pos="394.265659" lane="AB_0"/>
        <vehicle id="f.6" speed="13.837980" pos="369.953111" lane="AB_0"/>
        <vehicle id="f.7" speed="14.343827" pos="278.938293" lane="AB_0"/>
        <vehicle id="f.8" speed="14.368005" pos="211.524547" lane="AB_0"/>
        <vehicle id="f.9" speed="13.104745" pos="124.908106" lane="AB_0"/>
        <vehicle id="third" speed="17.379283" pos="123.193061" lane="CD_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="f.0" speed="16.466364" pos="109.868213" lane="CD_0"/>
        <vehicle id="f.1" speed="15.610198" pos="46.712169" lane="CD_0"/>
        <vehicle id="f.10" speed="14.359556" pos="69.791577" lane="AB_0"/>
        <vehicle id="f.11" speed="4.666003" pos="14.299715" lane="AB_0"/>
        <vehicle id="f.2" speed="14.599228" pos="20.493423" lane="CD_0"/>
        <vehicle id="f.3" speed="17.109333" pos="291.349645" lane="BC_0"/>
        <vehicle id="f.4" speed="16.176246" pos="171.139927" lane="BC_0"/>
        <vehicle id="f.5" speed="13.831439" pos="8.097098" lane="BC_0"/>
        <vehicle id="f.6" speed="13.455403" pos="383.408514" lane="AB_0"/>
        <vehicle id="f.7" speed="13.524669" pos="292.462963" lane="AB_0"/>
        <vehicle id="f.8" speed="14.476883" pos="226.001429" lane="AB_0"/>
        <vehicle id="f.9" speed="13.866518" pos="138.774624" lane="AB_0"/>
        <vehicle id="third" speed="18.225439" pos="141.418500" lane="CD_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="f.0" speed="16.464063" pos="126.332277" lane="CD_0"/>
        <vehicle id="f.1" speed="15.519789" pos="62.231959" lane="CD_0"/>
        <vehicle id="f.10" speed="16.772451" pos="86.564028" lane="AB_0"/>
        <vehicle id="f.11" speed="7.192110" pos="21.491825" lane="AB_0"/>
        <vehicle id="f.2" speed="16.193913" pos="36.687336" lane="CD_0"/>
        <vehicle id="f.3" speed="16.019462" pos="7.369107" lane="CD_0"/>
        <vehicle id="f.4" speed="16.551204" pos="187.691131" lane="BC_0"/>
        <vehicle id="f.5" speed="13.509815" pos="21.606913" lane="BC_0"/>
        <vehicle id="f.6" speed="9.243236" pos="392.651750" lane="AB_0"/>
        <vehicle id="f.7" speed="14.759437" pos="307.222400" lane="AB_0"/>
        <vehicle id="f.8" speed="14.349345" pos="240.350775" lane="AB_0"/>
        <vehicle id="f.9" speed="13.172619" pos="151.947243" lane="AB_0"/>
        <vehicle id="third" speed="17.851314" pos="159.269814" lane="CD_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="f.0" speed="16.544756" pos="142.877033" lane="CD_0"/>
        <vehicle id="f.1" speed="14.618747" pos="76.850706" lane="CD_0"/>
        <vehicle id="f.10" speed="17.294438" pos="103.858466" lane="AB_0"/>
        <vehicle id="f.11" speed="8.876091" pos="30.367916" lane="AB_0"/>
        <vehicle id="f.12" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="15.261216" pos="51.948553" lane="CD_0"/>
        <vehicle id="f.3" speed="16.500607" pos="23.869714" lane="CD_0"/>
        <vehicle id="f.4" speed="16.973353" pos="204.664484" lane="BC_0"/>
        <vehicle id="f.5" speed="13.727205" pos="35.334119" lane="BC_0"/>
        <vehicle id="f.6" speed="5.341604" pos="397.993354" lane="AB_0"/>
        <vehicle id="f.7" speed="14.445372" pos="321.667772" lane="AB_0"/>
        <vehicle id="f.8" speed="15.578758" pos="255.929532" lane="AB_0"/>
        <vehicle id="f.9" speed="13.582045" pos="165.529288" lane="AB_0"/>
        <vehicle id="third" speed="17.344216" pos="176.614029" lane="CD_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="f.0" speed="16.938874" pos="159.815906" lane="CD_0"/>
        <vehicle id="f.1" speed="14.575989" pos="91.426695" lane="CD_0"/>
        <vehicle id="f.10" speed="17.407130" pos="121.265596" lane="AB_0"/>
        <vehicle id="f.11" speed="11.136372" pos="41.504288" lane="AB_0"/>
        <vehicle id="f.12" speed="1.717286" pos="6.817286" lane="AB_0"/>
        <vehicle id="f.2" speed="14.673679" pos="66.622232" lane="CD_0"/>
        <vehicle id="f.3" speed="15.483651" pos="39.353364" lane="CD_0"/>
        <vehicle id="f.4" speed="17.113673" pos="221.778158" lane="BC_0"/>
        <vehicle id="f.5" speed="13.270538" pos="48.604657" lane="BC_0"/>
        <vehicle id="f.6" speed="0.841604" pos="398.834959" lane="AB_0"/>
        <vehicle id="f.7" speed="14.483053" pos="336.150825" lane="AB_0"/>
        <vehicle id="f.8" speed="14.644755" pos="270.574287" lane="AB_0"/>
        <vehicle id="f.9" speed="13.114895" pos="178.644183" lane="AB_0"/>
        <vehicle id="third" speed="18.219955" pos="194.833984" lane="CD_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="f.0" speed="16.517842" pos="176.333748" lane="CD_0"/>
        <vehicle id="f.1" speed="14.353798" pos="105.780493" lane="CD_0"/>
        <vehicle id="f.10" speed="17.515628" pos="138.781224" lane="AB_0"/>
        <vehicle id="f.11" speed="13.590138" pos="55.094426" lane="AB_0"/>
        <vehicle id="f.12" speed="4.208404" pos="11.025690" lane="AB_0"/>
        <vehicle id="f.2" speed="14.776837" pos="81.399069" lane="CD_0"/>
        <vehicle id="f.3" speed="15.293222" pos="54.646587" lane="CD_0"/>
        <vehicle id="f.4" speed="16.468656" pos="238.246814" lane="BC_0"/>
        <vehicle id="f.5" speed="13.690097" pos="62.294754" lane="BC_0"/>
        <vehicle id="f.6" speed="0.132821" pos="398.967780" lane="AB_0"/>
        <vehicle id="f.7" speed="13.709067" pos="349.859892" lane="AB_0"/>
        <vehicle id="f.8" speed="15.440495" pos="286.014783" lane="AB_0"/>
        <vehicle id="f.9" speed="13.927975" pos="192.572158" lane="AB_0"/>
        <vehicle id="third" speed="17.477809" pos="212.311794" lane="CD_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="f.0" speed="17.221158" pos="193.554906" lane="CD_0"/>
        <vehicle id="f.1" speed="14.755810" pos="120.536303" lane="CD_0"/>
        <vehicle id="f.10" speed="17.011089" pos="155.792313" lane="AB_0"/>
        <vehicle id="f.11" speed="14.923180" pos="70.017607" lane="AB_0"/>
        <vehicle id="f.12" speed="6.730061" pos="17.755751" lane="AB_0"/>
        <vehicle id="f.2" speed="14.384787" pos="95.783856" lane="CD_0"/>
        <vehicle id="f.3" speed="15.310166" pos="69.956753" lane="CD_0"/>
        <vehicle id="f.4" speed="16.122663" pos="254.369476" lane="BC_0"/>
        <vehicle id="f.5" speed="13.695065" pos="75.989818" lane="BC_0"/>
        <vehicle id="f.6" speed="0.029938" pos="398.997717" lane="AB_0"/>
        <vehicle id="f.7" speed="14.506072" pos="364.365964" lane="AB_0"/>
        <vehicle id="f.8" speed="14.546636" pos="300.561418" lane="AB_0"/>
        <vehicle id="f.9" speed="13.734822" pos="206.306979" lane="AB_0"/>
        <vehicle id="third" speed="18.222077" pos="230.533871" lane="CD_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="f.0" speed="17.435630" pos="210.990536" lane="CD_0"/>
        <vehicle id="f.1" speed="14.899415" pos="135.435718" lane="CD_0"/>
        <vehicle id="f.10" speed="17.715418" pos="173.507731" lane="AB_0"/>
        <vehicle id="f.11" speed="15.997938" pos="86.015545" lane="AB_0"/>
        <vehicle id="f.12" speed="8.981252" pos="26.737002" lane="AB_0"/>
        <vehicle id="f.2" speed="14.497330" pos="110.281186" lane="CD_0"/>
        <vehicle id="f.3" speed="15.057634" pos="85.014387" lane="CD_0"/>
        <vehicle id="f.4" speed="16.344619" pos="270.714096" lane="BC_0"/>
        <vehicle id="f.5" speed="13.244411" pos="89.234229" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000717" pos="398.998435" lane="AB_0"/>
        <vehicle id="f.7" speed="12.842980" pos="377.208944" lane="AB_0"/>
        <vehicle id="f.8" speed="15.479358" pos="316.040776" lane="AB_0"/>
        <vehicle id="f.9" speed="13.607838" pos="219.914817" lane="AB_0"/>
        <vehicle id="third" speed="17.231124" pos="247.764995" lane="CD_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="f.0" speed="16.807096" pos="227.797632" lane="CD_0"/>
        <vehicle id="f.1" speed="14.630358" pos="150.066076" lane="CD_0"/>
        <vehicle id="f.10" speed="16.919902" pos="190.427633" lane="AB_0"/>
        <vehicle id="f.11" speed="16.324054" pos="102.339598" lane="AB_0"/>
        <vehicle id="f.12" speed="10.468315" pos="37.205317" lane="AB_0"/>
        <vehicle id="f.13" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="14.423428" pos="124.704614" lane="CD_0"/>
        <vehicle id="f.3" speed="14.182175" pos="99.196561" lane="CD_0"/>
        <vehicle id="f.4" speed="16.398451" pos="287.112547" lane="BC_0"/>
        <vehicle id="f.5" speed="13.132644" pos="102.366873" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000444" pos="398.998879" lane="AB_0"/>
        <vehicle id="f.7" speed="8.954604" pos="386.163548" lane="AB_0"/>
        <vehicle id="f.8" speed="15.338747" pos="331.379524" lane="AB_0"/>
        <vehicle id="f.9" speed="13.068579" pos="232.983396" lane="AB_0"/>
        <vehicle id="third" speed="18.088677" pos="265.853672" lane="CD_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="f.0" speed="16.445996" pos="244.243628" lane="CD_0"/>
        <vehicle id="f.1" speed="14.376290" pos="164.442366" lane="CD_0"/>
        <vehicle id="f.10" speed="18.175269" pos="208.602902" lane="AB_0"/>
        <vehicle id="f.11" speed="16.406076" pos="118.745674" lane="AB_0"/>
        <vehicle id="f.12" speed="11.935708" pos="49.141025" lane="AB_0"/>
        <vehicle id="f.13" speed="1.647640" pos="6.747640" lane="AB_0"/>
        <vehicle id="f.2" speed="14.252588" pos="138.957202" lane="CD_0"/>
        <vehicle id="f.3" speed="14.205857" pos="113.402418" lane="CD_0"/>
        <vehicle id="f.4" speed="17.116004" pos="4.228551" lane="CD_0"/>
        <vehicle id="f.5" speed="13.569106" pos="115.935980" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998879" lane="AB_0"/>
        <vehicle id="f.7" speed="4.454604" pos="390.618151" lane="AB_0"/>
        <vehicle id="f.8" speed="14.962278" pos="346.341802" lane="AB_0"/>
        <vehicle id="f.9" speed="13.483692" pos="246.467088" lane="AB_0"/>
        <vehicle id="third" speed="17.643332" pos="283.497004" lane="CD_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="f.0" speed="16.611720" pos="260.855347" lane="CD_0"/>
        <vehicle id="f.1" speed="15.138356" pos="179.580722" lane="CD_0"/>
        <vehicle id="f.10" speed="17.689035" pos="226.291937" lane="AB_0"/>
        <vehicle id="f.11" speed="16.953340" pos="135.699014" lane="AB_0"/>
        <vehicle id="f.12" speed="13.545978" pos="62.687003" lane="AB_0"/>
        <vehicle id="f.13" speed="3.192069" pos="9.939710" lane="AB_0"/>
        <vehicle id="f.2" speed="14.607500" pos="153.564701" lane="CD_0"/>
        <vehicle id="f.3" speed="13.928979" pos="127.331397" lane="CD_0"/>
        <vehicle id="f.4" speed="17.092699" pos="21.321250" lane="CD_0"/>
        <vehicle id="f.5" speed="12.597806" pos="128.533786" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000101" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.507975" pos="391.126126" lane="AB_0"/>
        <vehicle id="f.8" speed="15.444471" pos="361.786273" lane="AB_0"/>
        <vehicle id="f.9" speed="13.543278" pos="260.010366" lane="AB_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="f.0" speed="16.671012" pos="277.526359" lane="CD_0"/>
        <vehicle id="f.1" speed="14.779981" pos="194.360703" lane="CD_0"/>
        <vehicle id="f.10" speed="15.476001" pos="241.767938" lane="AB_0"/>
        <vehicle id="f.11" speed="16.270907" pos="151.969920" lane="AB_0"/>
        <vehicle id="f.12" speed="15.269828" pos="77.956831" lane="AB_0"/>
        <vehicle id="f.13" speed="4.816138" pos="14.755848" lane="AB_0"/>
        <vehicle id="f.2" speed="15.208342" pos="168.773044" lane="CD_0"/>
        <vehicle id="f.3" speed="14.548008" pos="141.879405" lane="CD_0"/>
        <vehicle id="f.4" speed="17.065308" pos="38.386558" lane="CD_0"/>
        <vehicle id="f.5" speed="13.189035" pos="141.722821" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.345874" pos="391.472000" lane="AB_0"/>
        <vehicle id="f.8" speed="11.711430" pos="373.497703" lane="AB_0"/>
        <vehicle id="f.9" speed="13.021932" pos="273.032298" lane="AB_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="f.0" speed="17.324134" pos="294.850493" lane="CD_0"/>
        <vehicle id="f.1" speed="15.542148" pos="209.902851" lane="CD_0"/>
        <vehicle id="f.10" speed="15.275325" pos="257.043263" lane="AB_0"/>
        <vehicle id="f.11" speed="16.552807" pos="168.522728" lane="AB_0"/>
        <vehicle id="f.12" speed="16.780451" pos="94.737282" lane="AB_0"/>
        <vehicle id="f.13" speed="6.735984" pos="21.491832" lane="AB_0"/>
        <vehicle id="f.2" speed="15.191027" pos="183.964071" lane="CD_0"/>
        <vehicle id="f.3" speed="15.831359" pos="157.710764" lane="CD_0"/>
        <vehicle id="f.4" speed="17.028827" pos="55.415385" lane="CD_0"/>
        <vehicle id="f.5" speed="13.016215" pos="154.739036" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.023261" pos="391.495262" lane="AB_0"/>
        <vehicle id="f.8" speed="7.211430" pos="380.709133" lane="AB_0"/>
        <vehicle id="f.9" speed="13.227713" pos="286.260011" lane="AB_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="f.1" speed="15.488776" pos="225.391627" lane="CD_0"/>
        <vehicle id="f.10" speed="14.128139" pos="271.171402" lane="AB_0"/>
        <vehicle id="f.11" speed="17.001170" pos="185.523897" lane="AB_0"/>
        <vehicle id="f.12" speed="17.118337" pos="111.855619" lane="AB_0"/>
        <vehicle id="f.13" speed="9.180366" pos="30.672198" lane="AB_0"/>
        <vehicle id="f.14" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="15.306646" pos="199.270718" lane="CD_0"/>
        <vehicle id="f.3" speed="15.148943" pos="172.859707" lane="CD_0"/>
        <vehicle id="f.4" speed="16.938220" pos="72.353605" lane="CD_0"/>
        <vehicle id="f.5" speed="13.352493" pos="168.091529" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.002514" pos="391.497776" lane="AB_0"/>
        <vehicle id="f.8" speed="2.732130" pos="383.441263" lane="AB_0"/>
        <vehicle id="f.9" speed="13.562378" pos="299.822390" lane="AB_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="f.1" speed="14.697608" pos="240.089235" lane="CD_0"/>
        <vehicle id="f.10" speed="15.232861" pos="286.404263" lane="AB_0"/>
        <vehicle id="f.11" speed="17.022058" pos="202.545955" lane="AB_0"/>
        <vehicle id="f.12" speed="17.071323" pos="128.926942" lane="AB_0"/>
        <vehicle id="f.13" speed="10.726463" pos="41.398660" lane="AB_0"/>
        <vehicle id="f.14" speed="2.458161" pos="7.558161" lane="AB_0"/>
        <vehicle id="f.2" speed="16.189586" pos="215.460303" lane="CD_0"/>
        <vehicle id="f.3" speed="15.510578" pos="188.370285" lane="CD_0"/>
        <vehicle id="f.4" speed="17.023889" pos="89.377493" lane="CD_0"/>
        <vehicle id="f.5" speed="12.612218" pos="180.703747" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000109" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.519930" pos="383.961193" lane="AB_0"/>
        <vehicle id="f.9" speed="13.487938" pos="313.310328" lane="AB_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="f.1" speed="14.677307" pos="254.766543" lane="CD_0"/>
        <vehicle id="f.10" speed="13.727959" pos="300.132222" lane="AB_0"/>
        <vehicle id="f.11" speed="15.981252" pos="218.527207" lane="AB_0"/>
        <vehicle id="f.12" speed="16.241757" pos="145.168698" lane="AB_0"/>
        <vehicle id="f.13" speed="12.821061" pos="54.219721" lane="AB_0"/>
        <vehicle id="f.14" speed="4.129154" pos="11.687315" lane="AB_0"/>
        <vehicle id="f.2" speed="15.299125" pos="230.759429" lane="CD_0"/>
        <vehicle id="f.3" speed="16.164503" pos="204.534788" lane="CD_0"/>
        <vehicle id="f.4" speed="16.761203" pos="106.138696" lane="CD_0"/>
        <vehicle id="f.5" speed="13.467858" pos="194.171605" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.032295" pos="383.993488" lane="AB_0"/>
        <vehicle id="f.9" speed="13.964188" pos="327.274516" lane="AB_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="f.1" speed="14.997854" pos="269.764397" lane="CD_0"/>
        <vehicle id="f.10" speed="14.838572" pos="314.970793" lane="AB_0"/>
        <vehicle id="f.11" speed="15.909560" pos="234.436767" lane="AB_0"/>
        <vehicle id="f.12" speed="16.724719" pos="161.893417" lane="AB_0"/>
        <vehicle id="f.13" speed="14.167251" pos="68.386972" lane="AB_0"/>
        <vehicle id="f.14" speed="6.622234" pos="18.309549" lane="AB_0"/>
        <vehicle id="f.2" speed="14.210351" pos="244.969780" lane="CD_0"/>
        <vehicle id="f.3" speed="15.804337" pos="220.339125" lane="CD_0"/>
        <vehicle id="f.4" speed="16.758673" pos="122.897369" lane="CD_0"/>
        <vehicle id="f.5" speed="12.950393" pos="207.121998" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.001914" pos="383.995402" lane="AB_0"/>
        <vehicle id="f.9" speed="13.416217" pos="340.690733" lane="AB_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="f.1" speed="14.461211" pos="284.225608" lane="CD_0"/>
        <vehicle id="f.10" speed="13.358101" pos="328.328895" lane="AB_0"/>
        <vehicle id="f.11" speed="16.805557" pos="251.242324" lane="AB_0"/>
        <vehicle id="f.12" speed="17.244283" pos="179.137700" lane="AB_0"/>
        <vehicle id="f.13" speed="16.189890" pos="84.576861" lane="AB_0"/>
        <vehicle id="f.14" speed="8.457655" pos="26.767204" lane="AB_0"/>
        <vehicle id="f.2" speed="14.825171" pos="259.794950" lane="CD_0"/>
        <vehicle id="f.3" speed="14.752662" pos="235.091786" lane="CD_0"/>
        <vehicle id="f.4" speed="16.873853" pos="139.771223" lane="CD_0"/>
        <vehicle id="f.5" speed="12.997039" pos="220.119036" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000904" pos="383.996306" lane="AB_0"/>
        <vehicle id="f.9" speed="13.734563" pos="354.425296" lane="AB_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="f.1" speed="14.394845" pos="298.620453" lane="CD_0"/>
        <vehicle id="f.10" speed="14.177587" pos="342.506482" lane="AB_0"/>
        <vehicle id="f.11" speed="16.430623" pos="267.672947" lane="AB_0"/>
        <vehicle id="f.12" speed="16.936777" pos="196.074477" lane="AB_0"/>
        <vehicle id="f.13" speed="17.594304" pos="102.171165" lane="AB_0"/>
        <vehicle id="f.14" speed="9.928406" pos="36.695610" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="14.003559" pos="273.798509" lane="CD_0"/>
        <vehicle id="f.3" speed="14.724724" pos="249.816510" lane="CD_0"/>
        <vehicle id="f.4" speed="17.107459" pos="156.878682" lane="CD_0"/>
        <vehicle id="f.5" speed="12.795807" pos="232.914843" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000511" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="10.806352" pos="365.231647" lane="AB_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="f.10" speed="12.248309" pos="354.754790" lane="AB_0"/>
        <vehicle id="f.11" speed="16.025998" pos="283.698946" lane="AB_0"/>
        <vehicle id="f.12" speed="16.790836" pos="212.865313" lane="AB_0"/>
        <vehicle id="f.13" speed="17.945060" pos="120.116225" lane="AB_0"/>
        <vehicle id="f.14" speed="11.938282" pos="48.633892" lane="AB_0"/>
        <vehicle id="f.15" speed="1.504702" pos="6.604702" lane="AB_0"/>
        <vehicle id="f.2" speed="14.188889" pos="287.987398" lane="CD_0"/>
        <vehicle id="f.3" speed="13.748298" pos="263.564808" lane="CD_0"/>
        <vehicle id="f.4" speed="17.158064" pos="174.036747" lane="CD_0"/>
        <vehicle id="f.5" speed="13.184598" pos="246.099440" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="7.623983" pos="372.855631" lane="AB_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="f.10" speed="8.613311" pos="363.368101" lane="AB_0"/>
        <vehicle id="f.11" speed="16.210066" pos="299.909012" lane="AB_0"/>
        <vehicle id="f.12" speed="17.276088" pos="230.141401" lane="AB_0"/>
        <vehicle id="f.13" speed="17.968316" pos="138.084541" lane="AB_0"/>
        <vehicle id="f.14" speed="13.616199" pos="62.250091" lane="AB_0"/>
        <vehicle id="f.15" speed="3.283491" pos="9.888193" lane="AB_0"/>
        <vehicle id="f.3" speed="14.205860" pos="277.770668" lane="CD_0"/>
        <vehicle id="f.4" speed="16.697153" pos="190.733900" lane="CD_0"/>
        <vehicle id="f.5" speed="12.730226" pos="258.829666" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="3.123983" pos="375.979614" lane="AB_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="f.10" speed="4.638532" pos="368.006633" lane="AB_0"/>
        <vehicle id="f.11" speed="16.233393" pos="316.142405" lane="AB_0"/>
        <vehicle id="f.12" speed="16.265376" pos="246.406778" lane="AB_0"/>
        <vehicle id="f.13" speed="17.470522" pos="155.555064" lane="AB_0"/>
        <vehicle id="f.14" speed="15.153856" pos="77.403947" lane="AB_0"/>
        <vehicle id="f.15" speed="4.969583" pos="14.857776" lane="AB_0"/>
        <vehicle id="f.3" speed="16.780561" pos="294.551230" lane="CD_0"/>
        <vehicle id="f.4" speed="17.040063" pos="207.773963" lane="CD_0"/>
        <vehicle id="f.5" speed="12.661560" pos="271.491226" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.497662" pos="376.477276" lane="AB_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="f.10" speed="0.573718" pos="368.580352" lane="AB_0"/>
        <vehicle id="f.11" speed="15.833177" pos="331.975581" lane="AB_0"/>
        <vehicle id="f.12" speed="16.743123" pos="263.149901" lane="AB_0"/>
        <vehicle id="f.13" speed="18.228759" pos="173.783822" lane="AB_0"/>
        <vehicle id="f.14" speed="15.341430" pos="92.745377" lane="AB_0"/>
        <vehicle id="f.15" speed="7.529449" pos="22.387225" lane="AB_0"/>
        <vehicle id="f.4" speed="16.963577" pos="224.737539" lane="CD_0"/>
        <vehicle id="f.5" speed="13.107547" pos="284.598773" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.010492" pos="376.487768" lane="AB_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="f.10" speed="0.238369" pos="368.818721" lane="AB_0"/>
        <vehicle id="f.11" speed="13.162236" pos="345.137817" lane="AB_0"/>
        <vehicle id="f.12" speed="16.313572" pos="279.463473" lane="AB_0"/>
        <vehicle id="f.13" speed="18.511324" pos="192.295146" lane="AB_0"/>
        <vehicle id="f.14" speed="15.859470" pos="108.604848" lane="AB_0"/>
        <vehicle id="f.15" speed="9.611888" pos="31.999113" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.4" speed="16.047064" pos="240.784603" lane="CD_0"/>
        <vehicle id="f.5" speed="8.607547" pos="293.206320" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.007421" pos="376.495188" lane="AB_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="f.10" speed="0.164065" pos="368.982785" lane="AB_0"/>
        <vehicle id="f.11" speed="9.720794" pos="354.858611" lane="AB_0"/>
        <vehicle id="f.12" speed="16.524081" pos="295.987554" lane="AB_0"/>
        <vehicle id="f.13" speed="17.737150" pos="210.032296" lane="AB_0"/>
        <vehicle id="f.14" speed="15.233550" pos="123.838398" lane="AB_0"/>
        <vehicle id="f.15" speed="11.240752" pos="43.239865" lane="AB_0"/>
        <vehicle id="f.16" speed="1.987386" pos="7.087386" lane="AB_0"/>
        <vehicle id="f.4" speed="16.927044" pos="257.711647" lane="CD_0"/>
        <vehicle id="f.5" speed="4.107547" pos="297.313866" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000622" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="f.10" speed="0.010594" pos="368.993379" lane="AB_0"/>
        <vehicle id="f.11" speed="5.377636" pos="360.236247" lane="AB_0"/>
        <vehicle id="f.12" speed="16.702373" pos="312.689927" lane="AB_0"/>
        <vehicle id="f.13" speed="18.702769" pos="228.735066" lane="AB_0"/>
        <vehicle id="f.14" speed="15.608251" pos="139.446649" lane="AB_0"/>
        <vehicle id="f.15" speed="13.255482" pos="56.495347" lane="AB_0"/>
        <vehicle id="f.16" speed="3.589160" pos="10.676546" lane="AB_0"/>
        <vehicle id="f.4" speed="17.024538" pos="274.736184" lane="CD_0"/>
        <vehicle id="f.5" speed="1.343224" pos="298.657090" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="f.10" speed="0.001238" pos="368.994617" lane="AB_0"/>
        <vehicle id="f.11" speed="1.117904" pos="361.354151" lane="AB_0"/>
        <vehicle id="f.12" speed="16.027084" pos="328.717011" lane="AB_0"/>
        <vehicle id="f.13" speed="17.779034" pos="246.514099" lane="AB_0"/>
        <vehicle id="f.14" speed="16.392478" pos="155.839127" lane="AB_0"/>
        <vehicle id="f.15" speed="15.258492" pos="71.753839" lane="AB_0"/>
        <vehicle id="f.16" speed="4.936666" pos="15.613212" lane="AB_0"/>
        <vehicle id="f.4" speed="17.091271" pos="291.827455" lane="CD_0"/>
        <vehicle id="f.5" speed="0.210060" pos="298.867150" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="f.10" speed="0.000000" pos="368.994617" lane="AB_0"/>
        <vehicle id="f.11" speed="0.122949" pos="361.477100" lane="AB_0"/>
        <vehicle id="f.12" speed="12.193998" pos="340.911009" lane="AB_0"/>
        <vehicle id="f.13" speed="18.008188" pos="264.522288" lane="AB_0"/>
        <vehicle id="f.14" speed="15.547649" pos="171.386776" lane="AB_0"/>
        <vehicle id="f.15" speed="15.223650" pos="86.977490" lane="AB_0"/>
        <vehicle id="f.16" speed="6.819058" pos="22.432270" lane="AB_0"/>
        <vehicle id="f.5" speed="0.105051" pos="298.972202" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="f.10" speed="0.000152" pos="368.994770" lane="AB_0"/>
        <vehicle id="f.11" speed="0.011733" pos="361.488833" lane="AB_0"/>
        <vehicle id="f.12" speed="8.347008" pos="349.258018" lane="AB_0"/>
        <vehicle id="f.13" speed="18.484357" pos="283.006645" lane="AB_0"/>
        <vehicle id="f.14" speed="15.920939" pos="187.307715" lane="AB_0"/>
        <vehicle id="f.15" speed="14.708145" pos="101.685634" lane="AB_0"/>
        <vehicle id="f.16" speed="8.602135" pos="31.034405" lane="AB_0"/>
        <vehicle id="f.17" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="0.018613" pos="298.990815" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="f.10" speed="0.000000" pos="368.994770" lane="AB_0"/>
        <vehicle id="f.11" speed="0.003107" pos="361.491940" lane="AB_0"/>
        <vehicle id="f.12" speed="3.847008" pos="353.105026" lane="AB_0"/>
        <vehicle id="f.13" speed="18.059652" pos="301.066296" lane="AB_0"/>
        <vehicle id="f.14" speed="15.484562" pos="202.792278" lane="AB_0"/>
        <vehicle id="f.15" speed="14.835330" pos="116.520965" lane="AB_0"/>
        <vehicle id="f.16" speed="10.794442" pos="41.828847" lane="AB_0"/>
        <vehicle id="f.17" speed="1.975208" pos="7.075208" lane="AB_0"/>
        <vehicle id="f.5" speed="0.004951" pos="298.995766" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="f.10" speed="0.000000" pos="368.994770" lane="AB_0"/>
        <vehicle id="f.11" speed="0.001314" pos="361.493254" lane="AB_0"/>
        <vehicle id="f.12" speed="0.718321" pos="353.823348" lane="AB_0"/>
        <vehicle id="f.13" speed="16.606589" pos="317.672886" lane="AB_0"/>
        <vehicle id="f.14" speed="15.841039" pos="218.633317" lane="AB_0"/>
        <vehicle id="f.15" speed="15.418734" pos="131.939698" lane="AB_0"/>
        <vehicle id="f.16" speed="12.426960" pos="54.255807" lane="AB_0"/>
        <vehicle id="f.17" speed="3.913406" pos="10.988613" lane="AB_0"/>
        <vehicle id="f.5" speed="0.001997" pos="298.997763" lane="BC_0"/>
        <vehicle id="f.6" speed="0.000000" pos="398.998980" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="f.10" speed="0.000000" pos="368.994770" lane="AB_0"/>
        <vehicle id="f.11" speed="0.000310" pos="361.493565" lane="AB_0"/>
        <vehicle id="f.12" speed="0.145418" pos="353.968766" lane="AB_0"/>
        <vehicle id="f.13" speed="13.593607" pos="331.266493" lane="AB_0"/>
        <vehicle id="f.14" speed="16.374446" pos="235.007763" lane="AB_0"/>
        <vehicle id="f.15" speed="14.251620" pos="146.191318" lane="AB_0"/>
        <vehicle id="f.16" speed="13.460163" pos="67.715971" lane="AB_0"/>
        <vehicle id="f.17" speed="5.225683" pos="16.214296" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000917" pos="298.998680" lane="BC_0"/>
        <vehicle id="f.6" speed="1.473194" pos="0.472174" lane="BC_0"/>
        <vehicle id="f.7" speed="0.000000" pos="391.497885" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="f.10" speed="0.000000" pos="368.994770" lane="AB_0"/>
        <vehicle id="f.11" speed="0.000123" pos="361.493688" lane="AB_0"/>
        <vehicle id="f.12" speed="0.017140" pos="353.985905" lane="AB_0"/>
        <vehicle id="f.13" speed="9.129431" pos="340.395924" lane="AB_0"/>
        <vehicle id="f.14" speed="15.292596" pos="250.300359" lane="AB_0"/>
        <vehicle id="f.15" speed="14.801084" pos="160.992402" lane="AB_0"/>
        <vehicle id="f.16" speed="13.391862" pos="81.107832" lane="AB_0"/>
        <vehicle id="f.17" speed="7.793051" pos="24.007347" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000247" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="3.562601" pos="4.034776" lane="BC_0"/>
        <vehicle id="f.7" speed="0.957231" pos="392.455115" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="383.996818" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="f.10" speed="0.000000" pos="368.994770" lane="AB_0"/>
        <vehicle id="f.11" speed="0.000000" pos="361.493688" lane="AB_0"/>
        <vehicle id="f.12" speed="0.006049" pos="353.991955" lane="AB_0"/>
        <vehicle id="f.13" speed="5.164858" pos="345.560782" lane="AB_0"/>
        <vehicle id="f.14" speed="15.781871" pos="266.082230" lane="AB_0"/>
        <vehicle id="f.15" speed="14.989032" pos="175.981435" lane="AB_0"/>
        <vehicle id="f.16" speed="14.611414" pos="95.719246" lane="AB_0"/>
        <vehicle id="f.17" speed="9.523479" pos="33.530827" lane="AB_0"/>
        <vehicle id="f.18" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="5.528593" pos="9.563369" lane="BC_0"/>
        <vehicle id="f.7" speed="2.436878" pos="394.891993" lane="AB_0"/>
        <vehicle id="f.8" speed="0.925396" pos="384.922213" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="376.495810" lane="AB_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="f.10" speed="0.000000" pos="368.994770" lane="AB_0"/>
        <vehicle id="f.11" speed="0.000000" pos="361.493688" lane="AB_0"/>
        <vehicle id="f.12" speed="0.000444" pos="353.992398" lane="AB_0"/>
        <vehicle id="f.13" speed="0.830681" pos="346.391463" lane="AB_0"/>
        <vehicle id="f.14" speed="15.636192" pos="281.718422" lane="AB_0"/>
        <vehicle id="f.15" speed="15.377904" pos="191.359338" lane="AB_0"/>
        <vehicle id="f.16" speed="14.326597" pos="110.045843" lane="AB_0"/>
        <vehicle id="f.17" speed="10.973344" pos="44.504170" lane="AB_0"/>
        <vehicle id="f.18" speed="1.814920" pos="6.914920" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="7.086279" pos="16.649648" lane="BC_0"/>
        <vehicle id="f.7" speed="4.552795" pos="399.444788" lane="AB_0"/>
        <vehicle id="f.8" speed="2.136300" pos="387.058513" lane="AB_0"/>
        <vehicle id="f.9" speed="0.725309" pos="377.221119" lane="AB_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="f.10" speed="0.425323" pos="369.420093" lane="AB_0"/>
        <vehicle id="f.11" speed="0.000000" pos="361.493688" lane="AB_0"/>
        <vehicle id="f.12" speed="0.000235" pos="353.992633" lane="AB_0"/>
        <vehicle id="f.13" speed="0.051020" pos="346.442483" lane="AB_0"/>
        <vehicle id="f.14" speed="15.386906" pos="297.105328" lane="AB_0"/>
        <vehicle id="f.15" speed="15.166639" pos="206.525978" lane="AB_0"/>
        <vehicle id="f.16" speed="13.636513" pos="123.682356" lane="AB_0"/>
        <vehicle id="f.17" speed="13.039471" pos="57.543641" lane="AB_0"/>
        <vehicle id="f.18" speed="4.236295" pos="11.151216" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="8.874878" pos="25.524526" lane="BC_0"/>
        <vehicle id="f.7" speed="6.533744" pos="5.978532" lane="BC_0"/>
        <vehicle id="f.8" speed="3.666641" pos="390.725155" lane="AB_0"/>
        <vehicle id="f.9" speed="1.575714" pos="378.796832" lane="AB_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="f.10" speed="1.311666" pos="370.731758" lane="AB_0"/>
        <vehicle id="f.11" speed="0.238537" pos="361.732225" lane="AB_0"/>
        <vehicle id="f.12" speed="0.000000" pos="353.992633" lane="AB_0"/>
        <vehicle id="f.13" speed="0.043758" pos="346.486241" lane="AB_0"/>
        <vehicle id="f.14" speed="15.578225" pos="312.683553" lane="AB_0"/>
        <vehicle id="f.15" speed="14.969294" pos="221.495271" lane="AB_0"/>
        <vehicle id="f.16" speed="14.428442" pos="138.110798" lane="AB_0"/>
        <vehicle id="f.17" speed="14.367796" pos="71.911437" lane="AB_0"/>
        <vehicle id="f.18" speed="6.149545" pos="17.300761" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="10.558582" pos="36.083108" lane="BC_0"/>
        <vehicle id="f.7" speed="7.883982" pos="13.862514" lane="BC_0"/>
        <vehicle id="f.8" speed="5.206825" pos="395.931979" lane="AB_0"/>
        <vehicle id="f.9" speed="3.227568" pos="382.024401" lane="AB_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="f.10" speed="2.895631" pos="373.627390" lane="AB_0"/>
        <vehicle id="f.11" speed="0.957817" pos="362.690042" lane="AB_0"/>
        <vehicle id="f.12" speed="0.222834" pos="354.215467" lane="AB_0"/>
        <vehicle id="f.13" speed="0.005194" pos="346.491435" lane="AB_0"/>
        <vehicle id="f.14" speed="12.219064" pos="324.902616" lane="AB_0"/>
        <vehicle id="f.15" speed="14.677741" pos="236.173012" lane="AB_0"/>
        <vehicle id="f.16" speed="14.195407" pos="152.306205" lane="AB_0"/>
        <vehicle id="f.17" speed="14.618124" pos="86.529561" lane="AB_0"/>
        <vehicle id="f.18" speed="8.053460" pos="25.354222" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="13.154469" pos="49.237577" lane="BC_0"/>
        <vehicle id="f.7" speed="9.420260" pos="23.282774" lane="BC_0"/>
        <vehicle id="f.8" speed="7.335258" pos="3.267237" lane="BC_0"/>
        <vehicle id="f.9" speed="5.375666" pos="387.400067" lane="AB_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="f.10" speed="5.388106" pos="379.015495" lane="AB_0"/>
        <vehicle id="f.11" speed="3.107431" pos="365.797473" lane="AB_0"/>
        <vehicle id="f.12" speed="0.779062" pos="354.994529" lane="AB_0"/>
        <vehicle id="f.13" speed="0.218644" pos="346.710080" lane="AB_0"/>
        <vehicle id="f.14" speed="7.916122" pos="332.818738" lane="AB_0"/>
        <vehicle id="f.15" speed="14.915695" pos="251.088707" lane="AB_0"/>
        <vehicle id="f.16" speed="13.946930" pos="166.253136" lane="AB_0"/>
        <vehicle id="f.17" speed="14.568119" pos="101.097680" lane="AB_0"/>
        <vehicle id="f.18" speed="10.575330" pos="35.929552" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="14.864344" pos="64.101920" lane="BC_0"/>
        <vehicle id="f.7" speed="11.186265" pos="34.469039" lane="BC_0"/>
        <vehicle id="f.8" speed="9.364364" pos="12.631601" lane="BC_0"/>
        <vehicle id="f.9" speed="7.641799" pos="395.041866" lane="AB_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="f.10" speed="6.865023" pos="385.880518" lane="AB_0"/>
        <vehicle id="f.11" speed="4.336626" pos="370.134099" lane="AB_0"/>
        <vehicle id="f.12" speed="2.769752" pos="357.764281" lane="AB_0"/>
        <vehicle id="f.13" speed="0.448101" pos="347.158180" lane="AB_0"/>
        <vehicle id="f.14" speed="4.555620" pos="337.374358" lane="AB_0"/>
        <vehicle id="f.15" speed="15.273835" pos="266.362542" lane="AB_0"/>
        <vehicle id="f.16" speed="13.635906" pos="179.889041" lane="AB_0"/>
        <vehicle id="f.17" speed="15.164094" pos="116.261773" lane="AB_0"/>
        <vehicle id="f.18" speed="12.137116" pos="48.066668" lane="AB_0"/>
        <vehicle id="f.19" speed="2.151221" pos="7.251221" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.366820" pos="80.468740" lane="BC_0"/>
        <vehicle id="f.7" speed="12.676200" pos="47.145239" lane="BC_0"/>
        <vehicle id="f.8" speed="11.129603" pos="23.761203" lane="BC_0"/>
        <vehicle id="f.9" speed="8.508446" pos="3.550311" lane="BC_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="f.10" speed="9.127273" pos="395.007791" lane="AB_0"/>
        <vehicle id="f.11" speed="6.128921" pos="376.263020" lane="AB_0"/>
        <vehicle id="f.12" speed="4.455522" pos="362.219803" lane="AB_0"/>
        <vehicle id="f.13" speed="2.285163" pos="349.443343" lane="AB_0"/>
        <vehicle id="f.14" speed="1.734593" pos="339.108951" lane="AB_0"/>
        <vehicle id="f.15" speed="15.132798" pos="281.495340" lane="AB_0"/>
        <vehicle id="f.16" speed="14.553707" pos="194.442749" lane="AB_0"/>
        <vehicle id="f.17" speed="14.732294" pos="130.994067" lane="AB_0"/>
        <vehicle id="f.18" speed="14.457268" pos="62.523936" lane="AB_0"/>
        <vehicle id="f.19" speed="4.283968" pos="11.535189" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.158592" pos="96.627333" lane="BC_0"/>
        <vehicle id="f.7" speed="14.689572" pos="61.834810" lane="BC_0"/>
        <vehicle id="f.8" speed="12.746436" pos="36.507639" lane="BC_0"/>
        <vehicle id="f.9" speed="10.465287" pos="14.015599" lane="BC_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="f.10" speed="10.233739" pos="5.241530" lane="BC_0"/>
        <vehicle id="f.11" speed="8.065563" pos="384.328584" lane="AB_0"/>
        <vehicle id="f.12" speed="6.177426" pos="368.397230" lane="AB_0"/>
        <vehicle id="f.13" speed="3.861818" pos="353.305161" lane="AB_0"/>
        <vehicle id="f.14" speed="1.568010" pos="340.676961" lane="AB_0"/>
        <vehicle id="f.15" speed="14.216763" pos="295.712103" lane="AB_0"/>
        <vehicle id="f.16" speed="13.926163" pos="208.368912" lane="AB_0"/>
        <vehicle id="f.17" speed="15.036386" pos="146.030453" lane="AB_0"/>
        <vehicle id="f.18" speed="14.923983" pos="77.447919" lane="AB_0"/>
        <vehicle id="f.19" speed="6.585923" pos="18.121112" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="17.201164" pos="113.828497" lane="BC_0"/>
        <vehicle id="f.7" speed="13.814056" pos="75.648866" lane="BC_0"/>
        <vehicle id="f.8" speed="14.500478" pos="51.008117" lane="BC_0"/>
        <vehicle id="f.9" speed="11.956361" pos="25.971959" lane="BC_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="f.10" speed="11.604403" pos="16.845933" lane="BC_0"/>
        <vehicle id="f.11" speed="10.323803" pos="394.652387" lane="AB_0"/>
        <vehicle id="f.12" speed="7.519080" pos="375.916309" lane="AB_0"/>
        <vehicle id="f.13" speed="5.951635" pos="359.256796" lane="AB_0"/>
        <vehicle id="f.14" speed="3.524602" pos="344.201563" lane="AB_0"/>
        <vehicle id="f.15" speed="14.470050" pos="310.182154" lane="AB_0"/>
        <vehicle id="f.16" speed="13.818679" pos="222.187591" lane="AB_0"/>
        <vehicle id="f.17" speed="15.025531" pos="161.055984" lane="AB_0"/>
        <vehicle id="f.18" speed="15.061093" pos="92.509011" lane="AB_0"/>
        <vehicle id="f.19" speed="7.901054" pos="26.022166" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="17.193380" pos="131.021877" lane="BC_0"/>
        <vehicle id="f.7" speed="14.027548" pos="89.676414" lane="BC_0"/>
        <vehicle id="f.8" speed="14.438707" pos="65.446824" lane="BC_0"/>
        <vehicle id="f.9" speed="13.304378" pos="39.276337" lane="BC_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="f.10" speed="12.515561" pos="29.361494" lane="BC_0"/>
        <vehicle id="f.11" speed="12.428561" pos="7.080948" lane="BC_0"/>
        <vehicle id="f.12" speed="10.059381" pos="385.975690" lane="AB_0"/>
        <vehicle id="f.13" speed="7.330142" pos="366.586938" lane="AB_0"/>
        <vehicle id="f.14" speed="5.501947" pos="349.703510" lane="AB_0"/>
        <vehicle id="f.15" speed="12.538722" pos="322.720875" lane="AB_0"/>
        <vehicle id="f.16" speed="13.836724" pos="236.024315" lane="AB_0"/>
        <vehicle id="f.17" speed="15.227259" pos="176.283244" lane="AB_0"/>
        <vehicle id="f.18" speed="15.383091" pos="107.892103" lane="AB_0"/>
        <vehicle id="f.19" speed="9.416036" pos="35.438202" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.746942" pos="147.768820" lane="BC_0"/>
        <vehicle id="f.7" speed="14.768380" pos="104.444794" lane="BC_0"/>
        <vehicle id="f.8" speed="14.502002" pos="79.948826" lane="BC_0"/>
        <vehicle id="f.9" speed="13.529693" pos="52.806030" lane="BC_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="f.10" speed="13.520105" pos="42.881599" lane="BC_0"/>
        <vehicle id="f.11" speed="12.157191" pos="19.238139" lane="BC_0"/>
        <vehicle id="f.12" speed="12.076408" pos="398.052098" lane="AB_0"/>
        <vehicle id="f.13" speed="8.849590" pos="375.436528" lane="AB_0"/>
        <vehicle id="f.14" speed="7.993251" pos="357.696762" lane="AB_0"/>
        <vehicle id="f.15" speed="10.714600" pos="333.435476" lane="AB_0"/>
        <vehicle id="f.16" speed="14.137863" pos="250.162178" lane="AB_0"/>
        <vehicle id="f.17" speed="14.599678" pos="190.882922" lane="AB_0"/>
        <vehicle id="f.18" speed="14.865548" pos="122.757651" lane="AB_0"/>
        <vehicle id="f.19" speed="11.396625" pos="46.834826" lane="AB_0"/>
        <vehicle id="f.20" speed="1.376626" pos="6.476626" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.265540" pos="164.034360" lane="BC_0"/>
        <vehicle id="f.7" speed="13.804387" pos="118.249181" lane="BC_0"/>
        <vehicle id="f.8" speed="14.132949" pos="94.081775" lane="BC_0"/>
        <vehicle id="f.9" speed="13.443835" pos="66.249865" lane="BC_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="f.10" speed="13.663079" pos="56.544679" lane="BC_0"/>
        <vehicle id="f.11" speed="13.860511" pos="33.098650" lane="BC_0"/>
        <vehicle id="f.12" speed="12.580213" pos="10.632311" lane="BC_0"/>
        <vehicle id="f.13" speed="10.867895" pos="386.304423" lane="AB_0"/>
        <vehicle id="f.14" speed="8.355825" pos="366.052587" lane="AB_0"/>
        <vehicle id="f.15" speed="11.015163" pos="344.450639" lane="AB_0"/>
        <vehicle id="f.16" speed="13.958013" pos="264.120191" lane="AB_0"/>
        <vehicle id="f.17" speed="14.476390" pos="205.359312" lane="AB_0"/>
        <vehicle id="f.18" speed="15.384469" pos="138.142119" lane="AB_0"/>
        <vehicle id="f.19" speed="13.894853" pos="60.729679" lane="AB_0"/>
        <vehicle id="f.20" speed="2.909328" pos="9.385955" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.287980" pos="180.322340" lane="BC_0"/>
        <vehicle id="f.7" speed="14.545123" pos="132.794304" lane="BC_0"/>
        <vehicle id="f.8" speed="14.207068" pos="108.288843" lane="BC_0"/>
        <vehicle id="f.9" speed="13.140395" pos="79.390260" lane="BC_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="f.10" speed="12.586717" pos="69.131396" lane="BC_0"/>
        <vehicle id="f.11" speed="12.991459" pos="46.090109" lane="BC_0"/>
        <vehicle id="f.12" speed="13.360716" pos="23.993027" lane="BC_0"/>
        <vehicle id="f.13" speed="12.210280" pos="398.514704" lane="AB_0"/>
        <vehicle id="f.14" speed="10.338966" pos="376.391553" lane="AB_0"/>
        <vehicle id="f.15" speed="10.028770" pos="354.479409" lane="AB_0"/>
        <vehicle id="f.16" speed="14.554661" pos="278.674852" lane="AB_0"/>
        <vehicle id="f.17" speed="15.382030" pos="220.741342" lane="AB_0"/>
        <vehicle id="f.18" speed="15.075007" pos="153.217126" lane="AB_0"/>
        <vehicle id="f.19" speed="15.935207" pos="76.664886" lane="AB_0"/>
        <vehicle id="f.20" speed="5.285517" pos="14.671472" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.735117" pos="197.057457" lane="BC_0"/>
        <vehicle id="f.7" speed="14.194753" pos="146.989057" lane="BC_0"/>
        <vehicle id="f.8" speed="14.730893" pos="123.019736" lane="BC_0"/>
        <vehicle id="f.9" speed="14.035970" pos="93.426230" lane="BC_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="f.10" speed="13.922172" pos="83.053568" lane="BC_0"/>
        <vehicle id="f.11" speed="12.985191" pos="59.075300" lane="BC_0"/>
        <vehicle id="f.12" speed="13.042932" pos="37.035958" lane="BC_0"/>
        <vehicle id="f.13" speed="13.767146" pos="12.281850" lane="BC_0"/>
        <vehicle id="f.14" speed="12.926623" pos="389.318177" lane="AB_0"/>
        <vehicle id="f.15" speed="10.496679" pos="364.976088" lane="AB_0"/>
        <vehicle id="f.16" speed="13.632806" pos="292.307658" lane="AB_0"/>
        <vehicle id="f.17" speed="15.335137" pos="236.076478" lane="AB_0"/>
        <vehicle id="f.18" speed="15.155923" pos="168.373049" lane="AB_0"/>
        <vehicle id="f.19" speed="17.665672" pos="94.330558" lane="AB_0"/>
        <vehicle id="f.20" speed="7.254562" pos="21.926034" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.549066" pos="213.606523" lane="BC_0"/>
        <vehicle id="f.7" speed="14.360312" pos="161.349370" lane="BC_0"/>
        <vehicle id="f.8" speed="14.490004" pos="137.509739" lane="BC_0"/>
        <vehicle id="f.9" speed="13.671190" pos="107.097420" lane="BC_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="f.10" speed="13.900742" pos="96.954310" lane="BC_0"/>
        <vehicle id="f.11" speed="13.919153" pos="72.994453" lane="BC_0"/>
        <vehicle id="f.12" speed="12.659523" pos="49.695481" lane="BC_0"/>
        <vehicle id="f.13" speed="13.608986" pos="25.890836" lane="BC_0"/>
        <vehicle id="f.14" speed="13.635694" pos="2.953871" lane="BC_0"/>
        <vehicle id="f.15" speed="13.029851" pos="378.005939" lane="AB_0"/>
        <vehicle id="f.16" speed="14.323917" pos="306.631574" lane="AB_0"/>
        <vehicle id="f.17" speed="15.544119" pos="251.620597" lane="AB_0"/>
        <vehicle id="f.18" speed="15.243099" pos="183.616148" lane="AB_0"/>
        <vehicle id="f.19" speed="18.078224" pos="112.408782" lane="AB_0"/>
        <vehicle id="f.20" speed="8.700636" pos="30.626670" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.356899" pos="229.963421" lane="BC_0"/>
        <vehicle id="f.7" speed="14.160504" pos="175.509874" lane="BC_0"/>
        <vehicle id="f.8" speed="13.914200" pos="151.423939" lane="BC_0"/>
        <vehicle id="f.9" speed="13.981091" pos="121.078511" lane="BC_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="f.10" speed="14.538349" pos="111.492659" lane="BC_0"/>
        <vehicle id="f.11" speed="13.277508" pos="86.271962" lane="BC_0"/>
        <vehicle id="f.12" speed="13.934678" pos="63.630159" lane="BC_0"/>
        <vehicle id="f.13" speed="13.362539" pos="39.253375" lane="BC_0"/>
        <vehicle id="f.14" speed="13.126958" pos="16.080829" lane="BC_0"/>
        <vehicle id="f.15" speed="13.744290" pos="391.750230" lane="AB_0"/>
        <vehicle id="f.16" speed="14.403534" pos="321.035108" lane="AB_0"/>
        <vehicle id="f.17" speed="14.653341" pos="266.273938" lane="AB_0"/>
        <vehicle id="f.18" speed="14.534896" pos="198.151044" lane="AB_0"/>
        <vehicle id="f.19" speed="18.179428" pos="130.588210" lane="AB_0"/>
        <vehicle id="f.20" speed="10.796750" pos="41.423420" lane="AB_0"/>
        <vehicle id="f.21" speed="1.932883" pos="7.032883" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.656584" pos="246.620005" lane="BC_0"/>
        <vehicle id="f.7" speed="14.762021" pos="190.271895" lane="BC_0"/>
        <vehicle id="f.8" speed="14.166382" pos="165.590321" lane="BC_0"/>
        <vehicle id="f.9" speed="13.791553" pos="134.870064" lane="BC_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="f.10" speed="14.266963" pos="125.759622" lane="BC_0"/>
        <vehicle id="f.11" speed="15.263898" pos="101.535859" lane="BC_0"/>
        <vehicle id="f.12" speed="13.119207" pos="76.749366" lane="BC_0"/>
        <vehicle id="f.13" speed="14.361260" pos="53.614635" lane="BC_0"/>
        <vehicle id="f.14" speed="12.711498" pos="28.792327" lane="BC_0"/>
        <vehicle id="f.15" speed="13.463813" pos="5.214043" lane="BC_0"/>
        <vehicle id="f.16" speed="14.180054" pos="335.215162" lane="AB_0"/>
        <vehicle id="f.17" speed="15.300644" pos="281.574583" lane="AB_0"/>
        <vehicle id="f.18" speed="14.402769" pos="212.553813" lane="AB_0"/>
        <vehicle id="f.19" speed="19.226070" pos="149.814280" lane="AB_0"/>
        <vehicle id="f.20" speed="12.326009" pos="53.749429" lane="AB_0"/>
        <vehicle id="f.21" speed="4.347881" pos="11.380764" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="16.511833" pos="263.131838" lane="BC_0"/>
        <vehicle id="f.7" speed="13.509805" pos="203.781700" lane="BC_0"/>
        <vehicle id="f.8" speed="14.326111" pos="179.916432" lane="BC_0"/>
        <vehicle id="f.9" speed="13.549090" pos="148.419154" lane="BC_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="f.10" speed="12.772618" pos="138.532239" lane="BC_0"/>
        <vehicle id="f.11" speed="13.653204" pos="115.189064" lane="BC_0"/>
        <vehicle id="f.12" speed="15.426881" pos="92.176247" lane="BC_0"/>
        <vehicle id="f.13" speed="12.607655" pos="66.222290" lane="BC_0"/>
        <vehicle id="f.14" speed="14.429854" pos="43.222181" lane="BC_0"/>
        <vehicle id="f.15" speed="13.666098" pos="18.880141" lane="BC_0"/>
        <vehicle id="f.16" speed="14.087746" pos="349.302908" lane="AB_0"/>
        <vehicle id="f.17" speed="14.720513" pos="296.295096" lane="AB_0"/>
        <vehicle id="f.18" speed="14.693861" pos="227.247674" lane="AB_0"/>
        <vehicle id="f.19" speed="18.109511" pos="167.923791" lane="AB_0"/>
        <vehicle id="f.20" speed="14.803741" pos="68.553170" lane="AB_0"/>
        <vehicle id="f.21" speed="6.048204" pos="17.428968" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="12.832865" pos="275.964703" lane="BC_0"/>
        <vehicle id="f.7" speed="13.585284" pos="217.366984" lane="BC_0"/>
        <vehicle id="f.8" speed="13.256423" pos="193.172856" lane="BC_0"/>
        <vehicle id="f.9" speed="13.451674" pos="161.870829" lane="BC_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="f.10" speed="13.283844" pos="151.816084" lane="BC_0"/>
        <vehicle id="f.11" speed="12.526796" pos="127.715860" lane="BC_0"/>
        <vehicle id="f.12" speed="13.993377" pos="106.169625" lane="BC_0"/>
        <vehicle id="f.13" speed="14.790689" pos="81.012979" lane="BC_0"/>
        <vehicle id="f.14" speed="13.033751" pos="56.255933" lane="BC_0"/>
        <vehicle id="f.15" speed="14.130980" pos="33.011121" lane="BC_0"/>
        <vehicle id="f.16" speed="13.967795" pos="363.270703" lane="AB_0"/>
        <vehicle id="f.17" speed="15.127951" pos="311.423047" lane="AB_0"/>
        <vehicle id="f.18" speed="14.571883" pos="241.819557" lane="AB_0"/>
        <vehicle id="f.19" speed="18.916175" pos="186.839966" lane="AB_0"/>
        <vehicle id="f.20" speed="15.808531" pos="84.361701" lane="AB_0"/>
        <vehicle id="f.21" speed="7.618079" pos="25.047047" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="298.998927" lane="BC_0"/>
        <vehicle id="f.6" speed="9.341431" pos="285.306134" lane="BC_0"/>
        <vehicle id="f.7" speed="14.379574" pos="231.746558" lane="BC_0"/>
        <vehicle id="f.8" speed="13.633102" pos="206.805958" lane="BC_0"/>
        <vehicle id="f.9" speed="13.231167" pos="175.101996" lane="BC_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="f.10" speed="12.822849" pos="164.638933" lane="BC_0"/>
        <vehicle id="f.11" speed="13.132675" pos="140.848535" lane="BC_0"/>
        <vehicle id="f.12" speed="12.326634" pos="118.496259" lane="BC_0"/>
        <vehicle id="f.13" speed="14.059364" pos="95.072343" lane="BC_0"/>
        <vehicle id="f.14" speed="14.563194" pos="70.819127" lane="BC_0"/>
        <vehicle id="f.15" speed="13.702661" pos="46.713782" lane="BC_0"/>
        <vehicle id="f.16" speed="14.260402" pos="377.531105" lane="AB_0"/>
        <vehicle id="f.17" speed="14.681681" pos="326.104727" lane="AB_0"/>
        <vehicle id="f.18" speed="14.821203" pos="256.640760" lane="AB_0"/>
        <vehicle id="f.19" speed="18.294688" pos="205.134654" lane="AB_0"/>
        <vehicle id="f.20" speed="16.746818" pos="101.108519" lane="AB_0"/>
        <vehicle id="f.21" speed="9.983749" pos="35.030796" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="1.907681" pos="0.906607" lane="CD_0"/>
        <vehicle id="f.6" speed="4.841431" pos="290.147565" lane="BC_0"/>
        <vehicle id="f.7" speed="13.632975" pos="245.379533" lane="BC_0"/>
        <vehicle id="f.8" speed="13.998966" pos="220.804924" lane="BC_0"/>
        <vehicle id="f.9" speed="14.184288" pos="189.286283" lane="BC_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="f.10" speed="14.320694" pos="178.959626" lane="BC_0"/>
        <vehicle id="f.11" speed="13.178595" pos="154.027130" lane="BC_0"/>
        <vehicle id="f.12" speed="13.646349" pos="132.142608" lane="BC_0"/>
        <vehicle id="f.13" speed="13.491649" pos="108.563992" lane="BC_0"/>
        <vehicle id="f.14" speed="14.315601" pos="85.134727" lane="BC_0"/>
        <vehicle id="f.15" speed="14.283651" pos="60.997432" lane="BC_0"/>
        <vehicle id="f.16" speed="14.428549" pos="391.959653" lane="AB_0"/>
        <vehicle id="f.17" speed="14.935674" pos="341.040401" lane="AB_0"/>
        <vehicle id="f.18" speed="15.147383" pos="271.788143" lane="AB_0"/>
        <vehicle id="f.19" speed="18.708102" pos="223.842756" lane="AB_0"/>
        <vehicle id="f.20" speed="15.911236" pos="117.019756" lane="AB_0"/>
        <vehicle id="f.21" speed="12.511548" pos="47.542343" lane="AB_0"/>
        <vehicle id="f.22" speed="2.234429" pos="7.334429" lane="AB_0"/>
        <vehicle id="f.5" speed="3.908099" pos="4.814707" lane="CD_0"/>
        <vehicle id="f.6" speed="2.565459" pos="292.713024" lane="BC_0"/>
        <vehicle id="f.7" speed="14.213664" pos="259.593198" lane="BC_0"/>
        <vehicle id="f.8" speed="13.503996" pos="234.308920" lane="BC_0"/>
        <vehicle id="f.9" speed="13.784942" pos="203.071225" lane="BC_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="f.10" speed="13.338718" pos="192.298344" lane="BC_0"/>
        <vehicle id="f.11" speed="13.979063" pos="168.006193" lane="BC_0"/>
        <vehicle id="f.12" speed="12.660454" pos="144.803063" lane="BC_0"/>
        <vehicle id="f.13" speed="13.649800" pos="122.213792" lane="BC_0"/>
        <vehicle id="f.14" speed="13.165712" pos="98.300439" lane="BC_0"/>
        <vehicle id="f.15" speed="14.722357" pos="75.719789" lane="BC_0"/>
        <vehicle id="f.16" speed="14.537839" pos="6.497492" lane="BC_0"/>
        <vehicle id="f.17" speed="15.557124" pos="356.597525" lane="AB_0"/>
        <vehicle id="f.18" speed="14.607035" pos="286.395178" lane="AB_0"/>
        <vehicle id="f.19" speed="18.639893" pos="242.482649" lane="AB_0"/>
        <vehicle id="f.20" speed="16.001225" pos="133.020980" lane="AB_0"/>
        <vehicle id="f.21" speed="14.092986" pos="61.635329" lane="AB_0"/>
        <vehicle id="f.22" speed="3.584289" pos="10.918717" lane="AB_0"/>
        <vehicle id="f.5" speed="6.481016" pos="11.295722" lane="CD_0"/>
        <vehicle id="f.6" speed="3.463261" pos="296.176285" lane="BC_0"/>
        <vehicle id="f.7" speed="11.903547" pos="271.496745" lane="BC_0"/>
        <vehicle id="f.8" speed="14.356957" pos="248.665877" lane="BC_0"/>
        <vehicle id="f.9" speed="13.627419" pos="216.698644" lane="BC_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="f.10" speed="14.248560" pos="206.546904" lane="BC_0"/>
        <vehicle id="f.11" speed="13.584437" pos="181.590630" lane="BC_0"/>
        <vehicle id="f.12" speed="13.978391" pos="158.781453" lane="BC_0"/>
        <vehicle id="f.13" speed="12.563326" pos="134.777118" lane="BC_0"/>
        <vehicle id="f.14" speed="14.222752" pos="112.523191" lane="BC_0"/>
        <vehicle id="f.15" speed="12.497825" pos="88.217614" lane="BC_0"/>
        <vehicle id="f.16" speed="14.259054" pos="20.756546" lane="BC_0"/>
        <vehicle id="f.17" speed="14.682421" pos="371.279946" lane="AB_0"/>
        <vehicle id="f.18" speed="15.601412" pos="301.996590" lane="AB_0"/>
        <vehicle id="f.19" speed="19.067668" pos="261.550317" lane="AB_0"/>
        <vehicle id="f.20" speed="16.394863" pos="149.415844" lane="AB_0"/>
        <vehicle id="f.21" speed="16.266160" pos="77.901489" lane="AB_0"/>
        <vehicle id="f.22" speed="6.177052" pos="17.095770" lane="AB_0"/>
        <vehicle id="f.5" speed="8.613292" pos="19.909014" lane="CD_0"/>
        <vehicle id="f.6" speed="4.928742" pos="1.105027" lane="CD_0"/>
        <vehicle id="f.7" speed="9.829858" pos="281.326602" lane="BC_0"/>
        <vehicle id="f.8" speed="12.426655" pos="261.092531" lane="BC_0"/>
        <vehicle id="f.9" speed="14.143361" pos="230.842006" lane="BC_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="f.10" speed="14.600079" pos="221.146983" lane="BC_0"/>
        <vehicle id="f.11" speed="13.764602" pos="195.355233" lane="BC_0"/>
        <vehicle id="f.12" speed="13.978662" pos="172.760115" lane="BC_0"/>
        <vehicle id="f.13" speed="14.371446" pos="149.148564" lane="BC_0"/>
        <vehicle id="f.14" speed="12.879059" pos="125.402250" lane="BC_0"/>
        <vehicle id="f.15" speed="14.492073" pos="102.709687" lane="BC_0"/>
        <vehicle id="f.16" speed="14.119371" pos="34.875917" lane="BC_0"/>
        <vehicle id="f.17" speed="15.081826" pos="386.361773" lane="AB_0"/>
        <vehicle id="f.18" speed="14.720351" pos="316.716941" lane="AB_0"/>
        <vehicle id="f.19" speed="18.193392" pos="279.743710" lane="AB_0"/>
        <vehicle id="f.20" speed="16.385829" pos="165.801672" lane="AB_0"/>
        <vehicle id="f.21" speed="16.621221" pos="94.522710" lane="AB_0"/>
        <vehicle id="f.22" speed="8.152381" pos="25.248151" lane="AB_0"/>
        <vehicle id="f.5" speed="10.379627" pos="30.288641" lane="CD_0"/>
        <vehicle id="f.6" speed="6.753048" pos="7.858076" lane="CD_0"/>
        <vehicle id="f.7" speed="8.200253" pos="289.526855" lane="BC_0"/>
        <vehicle id="f.8" speed="9.599941" pos="270.692472" lane="BC_0"/>
        <vehicle id="f.9" speed="13.925368" pos="244.767374" lane="BC_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="f.10" speed="13.490062" pos="234.637045" lane="BC_0"/>
        <vehicle id="f.11" speed="15.327032" pos="210.682264" lane="BC_0"/>
        <vehicle id="f.12" speed="13.250481" pos="186.010596" lane="BC_0"/>
        <vehicle id="f.13" speed="13.536924" pos="162.685488" lane="BC_0"/>
        <vehicle id="f.14" speed="13.989204" pos="139.391454" lane="BC_0"/>
        <vehicle id="f.15" speed="12.886434" pos="115.596121" lane="BC_0"/>
        <vehicle id="f.16" speed="14.248951" pos="49.124867" lane="BC_0"/>
        <vehicle id="f.17" speed="15.183808" pos="1.545581" lane="BC_0"/>
        <vehicle id="f.18" speed="14.833709" pos="331.550650" lane="AB_0"/>
        <vehicle id="f.19" speed="17.355950" pos="297.099659" lane="AB_0"/>
        <vehicle id="f.20" speed="16.801857" pos="182.603529" lane="AB_0"/>
        <vehicle id="f.21" speed="15.759169" pos="110.281879" lane="AB_0"/>
        <vehicle id="f.22" speed="10.453494" pos="35.701645" lane="AB_0"/>
        <vehicle id="f.23" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="12.466463" pos="42.755104" lane="CD_0"/>
        <vehicle id="f.6" speed="8.424705" pos="16.282780" lane="CD_0"/>
        <vehicle id="f.7" speed="8.043915" pos="297.570770" lane="BC_0"/>
        <vehicle id="f.8" speed="9.484206" pos="280.176678" lane="BC_0"/>
        <vehicle id="f.9" speed="11.780372" pos="256.547746" lane="BC_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="f.10" speed="11.960866" pos="246.597911" lane="BC_0"/>
        <vehicle id="f.11" speed="13.852583" pos="224.534847" lane="BC_0"/>
        <vehicle id="f.12" speed="14.490308" pos="200.500904" lane="BC_0"/>
        <vehicle id="f.13" speed="13.520867" pos="176.206355" lane="BC_0"/>
        <vehicle id="f.14" speed="13.331395" pos="152.722848" lane="BC_0"/>
        <vehicle id="f.15" speed="13.879744" pos="129.475864" lane="BC_0"/>
        <vehicle id="f.16" speed="13.538523" pos="62.663390" lane="BC_0"/>
        <vehicle id="f.17" speed="15.042737" pos="16.588319" lane="BC_0"/>
        <vehicle id="f.18" speed="15.498473" pos="347.049122" lane="AB_0"/>
        <vehicle id="f.19" speed="16.599115" pos="313.698774" lane="AB_0"/>
        <vehicle id="f.20" speed="16.583115" pos="199.186644" lane="AB_0"/>
        <vehicle id="f.21" speed="16.064558" pos="126.346437" lane="AB_0"/>
        <vehicle id="f.22" speed="12.041507" pos="47.743152" lane="AB_0"/>
        <vehicle id="f.23" speed="2.588479" pos="7.688479" lane="AB_0"/>
        <vehicle id="f.5" speed="13.480706" pos="56.235810" lane="CD_0"/>
        <vehicle id="f.6" speed="10.569604" pos="26.852384" lane="CD_0"/>
        <vehicle id="f.7" speed="8.517920" pos="6.088690" lane="CD_0"/>
        <vehicle id="f.8" speed="7.807362" pos="287.984041" lane="BC_0"/>
        <vehicle id="f.9" speed="11.388615" pos="267.936361" lane="BC_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="f.10" speed="11.189766" pos="257.787677" lane="BC_0"/>
        <vehicle id="f.11" speed="12.640980" pos="237.175827" lane="BC_0"/>
        <vehicle id="f.12" speed="13.874511" pos="214.375414" lane="BC_0"/>
        <vehicle id="f.13" speed="13.955247" pos="190.161602" lane="BC_0"/>
        <vehicle id="f.14" speed="13.557511" pos="166.280360" lane="BC_0"/>
        <vehicle id="f.15" speed="13.645898" pos="143.121763" lane="BC_0"/>
        <vehicle id="f.16" speed="14.313449" pos="76.976839" lane="BC_0"/>
        <vehicle id="f.17" speed="14.440774" pos="31.029092" lane="BC_0"/>
        <vehicle id="f.18" speed="15.369620" pos="362.418743" lane="AB_0"/>
        <vehicle id="f.19" speed="17.933774" pos="331.632548" lane="AB_0"/>
        <vehicle id="f.20" speed="16.306799" pos="215.493443" lane="AB_0"/>
        <vehicle id="f.21" speed="16.001252" pos="142.347689" lane="AB_0"/>
        <vehicle id="f.22" speed="13.720815" pos="61.463967" lane="AB_0"/>
        <vehicle id="f.23" speed="4.068295" pos="11.756774" lane="AB_0"/>
        <vehicle id="f.5" speed="12.905067" pos="69.140878" lane="CD_0"/>
        <vehicle id="f.6" speed="12.146020" pos="38.998404" lane="CD_0"/>
        <vehicle id="f.7" speed="11.014466" pos="17.103156" lane="CD_0"/>
        <vehicle id="f.8" speed="8.378693" pos="296.362734" lane="BC_0"/>
        <vehicle id="f.9" speed="8.947531" pos="276.883891" lane="BC_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="f.10" speed="9.166433" pos="266.954110" lane="BC_0"/>
        <vehicle id="f.11" speed="11.623260" pos="248.799086" lane="BC_0"/>
        <vehicle id="f.12" speed="12.266258" pos="226.641673" lane="BC_0"/>
        <vehicle id="f.13" speed="13.477431" pos="203.639032" lane="BC_0"/>
        <vehicle id="f.14" speed="13.596871" pos="179.877230" lane="BC_0"/>
        <vehicle id="f.15" speed="13.738342" pos="156.860105" lane="BC_0"/>
        <vehicle id="f.16" speed="13.678439" pos="90.655278" lane="BC_0"/>
        <vehicle id="f.17" speed="14.878948" pos="45.908040" lane="BC_0"/>
        <vehicle id="f.18" speed="15.005230" pos="377.423973" lane="AB_0"/>
        <vehicle id="f.19" speed="16.166815" pos="347.799363" lane="AB_0"/>
        <vehicle id="f.20" speed="16.966830" pos="232.460273" lane="AB_0"/>
        <vehicle id="f.21" speed="15.920138" pos="158.267828" lane="AB_0"/>
        <vehicle id="f.22" speed="15.244387" pos="76.708354" lane="AB_0"/>
        <vehicle id="f.23" speed="5.895083" pos="17.651857" lane="AB_0"/>
        <vehicle id="f.5" speed="13.557073" pos="82.697951" lane="CD_0"/>
        <vehicle id="f.6" speed="14.446772" pos="53.445176" lane="CD_0"/>
        <vehicle id="f.7" speed="11.679643" pos="28.782799" lane="CD_0"/>
        <vehicle id="f.8" speed="10.798071" pos="7.160805" lane="CD_0"/>
        <vehicle id="f.9" speed="9.133351" pos="286.017242" lane="BC_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="f.10" speed="9.249967" pos="276.204077" lane="BC_0"/>
        <vehicle id="f.11" speed="9.256093" pos="258.055180" lane="BC_0"/>
        <vehicle id="f.12" speed="12.531184" pos="239.172857" lane="BC_0"/>
        <vehicle id="f.13" speed="12.942318" pos="216.581350" lane="BC_0"/>
        <vehicle id="f.14" speed="13.821203" pos="193.698433" lane="BC_0"/>
        <vehicle id="f.15" speed="13.053139" pos="169.913244" lane="BC_0"/>
        <vehicle id="f.16" speed="13.660854" pos="104.316132" lane="BC_0"/>
        <vehicle id="f.17" speed="14.413426" pos="60.321465" lane="BC_0"/>
        <vehicle id="f.18" speed="10.967539" pos="388.391512" lane="AB_0"/>
        <vehicle id="f.19" speed="15.919795" pos="363.719157" lane="AB_0"/>
        <vehicle id="f.20" speed="16.160860" pos="248.621133" lane="AB_0"/>
        <vehicle id="f.21" speed="16.833399" pos="175.101227" lane="AB_0"/>
        <vehicle id="f.22" speed="16.001957" pos="92.710311" lane="AB_0"/>
        <vehicle id="f.23" speed="7.589713" pos="25.241570" lane="AB_0"/>
        <vehicle id="f.5" speed="13.510370" pos="96.208320" lane="CD_0"/>
        <vehicle id="f.6" speed="15.387036" pos="68.832211" lane="CD_0"/>
        <vehicle id="f.7" speed="13.444305" pos="42.227104" lane="CD_0"/>
        <vehicle id="f.8" speed="12.236432" pos="19.397237" lane="CD_0"/>
        <vehicle id="f.9" speed="10.468059" pos="296.485301" lane="BC_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="f.10" speed="11.211467" pos="287.415545" lane="BC_0"/>
        <vehicle id="f.11" speed="8.983233" pos="267.038413" lane="BC_0"/>
        <vehicle id="f.12" speed="9.109407" pos="248.282264" lane="BC_0"/>
        <vehicle id="f.13" speed="13.153984" pos="229.735335" lane="BC_0"/>
        <vehicle id="f.14" speed="12.632234" pos="206.330667" lane="BC_0"/>
        <vehicle id="f.15" speed="13.784032" pos="183.697276" lane="BC_0"/>
        <vehicle id="f.16" speed="14.053713" pos="118.369845" lane="BC_0"/>
        <vehicle id="f.17" speed="15.243203" pos="75.564668" lane="BC_0"/>
        <vehicle id="f.18" speed="6.704683" pos="395.096195" lane="AB_0"/>
        <vehicle id="f.19" speed="12.487807" pos="376.206964" lane="AB_0"/>
        <vehicle id="f.20" speed="15.862690" pos="264.483823" lane="AB_0"/>
        <vehicle id="f.21" speed="15.954895" pos="191.056122" lane="AB_0"/>
        <vehicle id="f.22" speed="15.698922" pos="108.409233" lane="AB_0"/>
        <vehicle id="f.23" speed="9.363156" pos="34.604726" lane="AB_0"/>
        <vehicle id="f.24" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="12.959872" pos="109.168192" lane="CD_0"/>
        <vehicle id="f.6" speed="14.247670" pos="83.079882" lane="CD_0"/>
        <vehicle id="f.7" speed="14.486293" pos="56.713397" lane="CD_0"/>
        <vehicle id="f.8" speed="13.546355" pos="32.943593" lane="CD_0"/>
        <vehicle id="f.9" speed="12.114706" pos="8.600007" lane="CD_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="f.10" speed="12.308457" pos="299.724002" lane="BC_0"/>
        <vehicle id="f.11" speed="11.363360" pos="278.401773" lane="BC_0"/>
        <vehicle id="f.12" speed="8.466927" pos="256.749191" lane="BC_0"/>
        <vehicle id="f.13" speed="8.834152" pos="238.569487" lane="BC_0"/>
        <vehicle id="f.14" speed="12.634592" pos="218.965259" lane="BC_0"/>
        <vehicle id="f.15" speed="12.574272" pos="196.271548" lane="BC_0"/>
        <vehicle id="f.16" speed="13.889089" pos="132.258934" lane="BC_0"/>
        <vehicle id="f.17" speed="15.034408" pos="90.599076" lane="BC_0"/>
        <vehicle id="f.18" speed="3.069265" pos="398.165460" lane="AB_0"/>
        <vehicle id="f.19" speed="8.067335" pos="384.274299" lane="AB_0"/>
        <vehicle id="f.20" speed="16.423877" pos="280.907700" lane="AB_0"/>
        <vehicle id="f.21" speed="16.603514" pos="207.659636" lane="AB_0"/>
        <vehicle id="f.22" speed="15.500970" pos="123.910204" lane="AB_0"/>
        <vehicle id="f.23" speed="11.699218" pos="46.303944" lane="AB_0"/>
        <vehicle id="f.24" speed="1.838639" pos="6.938639" lane="AB_0"/>
        <vehicle id="f.5" speed="13.657004" pos="122.825197" lane="CD_0"/>
        <vehicle id="f.6" speed="13.347464" pos="96.427345" lane="CD_0"/>
        <vehicle id="f.7" speed="14.001791" pos="70.715188" lane="CD_0"/>
        <vehicle id="f.8" speed="14.570626" pos="47.514218" lane="CD_0"/>
        <vehicle id="f.9" speed="13.203775" pos="21.803782" lane="CD_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="f.10" speed="12.501954" pos="12.225956" lane="CD_0"/>
        <vehicle id="f.11" speed="12.403412" pos="290.805185" lane="BC_0"/>
        <vehicle id="f.12" speed="10.287795" pos="267.036986" lane="BC_0"/>
        <vehicle id="f.13" speed="9.071797" pos="247.641283" lane="BC_0"/>
        <vehicle id="f.14" speed="9.035287" pos="228.000546" lane="BC_0"/>
        <vehicle id="f.15" speed="13.049854" pos="209.321402" lane="BC_0"/>
        <vehicle id="f.16" speed="14.478653" pos="146.737587" lane="BC_0"/>
        <vehicle id="f.17" speed="15.506120" pos="106.105196" lane="BC_0"/>
        <vehicle id="f.18" speed="0.704574" pos="398.870035" lane="AB_0"/>
        <vehicle id="f.19" speed="4.893840" pos="389.168138" lane="AB_0"/>
        <vehicle id="f.20" speed="16.423141" pos="297.330841" lane="AB_0"/>
        <vehicle id="f.21" speed="16.461644" pos="224.121280" lane="AB_0"/>
        <vehicle id="f.22" speed="15.470914" pos="139.381117" lane="AB_0"/>
        <vehicle id="f.23" speed="13.033233" pos="59.337177" lane="AB_0"/>
        <vehicle id="f.24" speed="3.924351" pos="10.862990" lane="AB_0"/>
        <vehicle id="f.5" speed="13.515527" pos="136.340724" lane="CD_0"/>
        <vehicle id="f.6" speed="13.690184" pos="110.117529" lane="CD_0"/>
        <vehicle id="f.7" speed="13.466893" pos="84.182082" lane="CD_0"/>
        <vehicle id="f.8" speed="13.398580" pos="60.912798" lane="CD_0"/>
        <vehicle id="f.9" speed="13.235502" pos="35.039284" lane="CD_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="f.10" speed="13.659899" pos="25.885855" lane="CD_0"/>
        <vehicle id="f.11" speed="11.876997" pos="2.682182" lane="CD_0"/>
        <vehicle id="f.12" speed="11.812272" pos="278.849258" lane="BC_0"/>
        <vehicle id="f.13" speed="9.991608" pos="257.632892" lane="BC_0"/>
        <vehicle id="f.14" speed="9.953246" pos="237.953792" lane="BC_0"/>
        <vehicle id="f.15" speed="8.549854" pos="217.871256" lane="BC_0"/>
        <vehicle id="f.16" speed="13.727356" pos="160.464943" lane="BC_0"/>
        <vehicle id="f.17" speed="14.458046" pos="120.563242" lane="BC_0"/>
        <vehicle id="f.18" speed="0.110657" pos="398.980691" lane="AB_0"/>
        <vehicle id="f.19" speed="1.785346" pos="390.953485" lane="AB_0"/>
        <vehicle id="f.20" speed="15.925306" pos="313.256147" lane="AB_0"/>
        <vehicle id="f.21" speed="16.107985" pos="240.229265" lane="AB_0"/>
        <vehicle id="f.22" speed="16.230325" pos="155.611442" lane="AB_0"/>
        <vehicle id="f.23" speed="14.468901" pos="73.806077" lane="AB_0"/>
        <vehicle id="f.24" speed="5.599049" pos="16.462039" lane="AB_0"/>
        <vehicle id="f.5" speed="13.676115" pos="150.016839" lane="CD_0"/>
        <vehicle id="f.6" speed="14.174893" pos="124.292422" lane="CD_0"/>
        <vehicle id="f.7" speed="14.389900" pos="98.571982" lane="CD_0"/>
        <vehicle id="f.8" speed="13.614975" pos="74.527773" lane="CD_0"/>
        <vehicle id="f.9" speed="13.490796" pos="48.530080" lane="CD_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="f.10" speed="13.666220" pos="39.552075" lane="CD_0"/>
        <vehicle id="f.11" speed="13.986576" pos="16.668758" lane="CD_0"/>
        <vehicle id="f.12" speed="12.148901" pos="290.998159" lane="BC_0"/>
        <vehicle id="f.13" speed="11.986106" pos="269.618998" lane="BC_0"/>
        <vehicle id="f.14" speed="9.513992" pos="247.467784" lane="BC_0"/>
        <vehicle id="f.15" speed="9.905710" pos="227.776967" lane="BC_0"/>
        <vehicle id="f.16" speed="13.844600" pos="174.309544" lane="BC_0"/>
        <vehicle id="f.17" speed="15.529394" pos="136.092637" lane="BC_0"/>
        <vehicle id="f.18" speed="0.009601" pos="398.990293" lane="AB_0"/>
        <vehicle id="f.19" speed="0.492143" pos="391.445628" lane="AB_0"/>
        <vehicle id="f.20" speed="16.397128" pos="329.653276" lane="AB_0"/>
        <vehicle id="f.21" speed="15.895045" pos="256.124310" lane="AB_0"/>
        <vehicle id="f.22" speed="15.517938" pos="171.129380" lane="AB_0"/>
        <vehicle id="f.23" speed="14.628572" pos="88.434650" lane="AB_0"/>
        <vehicle id="f.24" speed="7.357557" pos="23.819596" lane="AB_0"/>
        <vehicle id="f.5" speed="13.029948" pos="163.046786" lane="CD_0"/>
        <vehicle id="f.6" speed="14.793918" pos="139.086340" lane="CD_0"/>
        <vehicle id="f.7" speed="14.356244" pos="112.928226" lane="CD_0"/>
        <vehicle id="f.8" speed="13.748829" pos="88.276602" lane="CD_0"/>
        <vehicle id="f.9" speed="13.217503" pos="61.747584" lane="CD_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="f.10" speed="13.204848" pos="52.756923" lane="CD_0"/>
        <vehicle id="f.11" speed="13.469448" pos="30.138206" lane="CD_0"/>
        <vehicle id="f.12" speed="14.603129" pos="5.601288" lane="CD_0"/>
        <vehicle id="f.13" speed="12.015458" pos="281.634456" lane="BC_0"/>
        <vehicle id="f.14" speed="11.547192" pos="259.014975" lane="BC_0"/>
        <vehicle id="f.15" speed="10.087968" pos="237.864935" lane="BC_0"/>
        <vehicle id="f.16" speed="14.172029" pos="188.481572" lane="BC_0"/>
        <vehicle id="f.17" speed="15.444971" pos="151.537608" lane="BC_0"/>
        <vehicle id="f.18" speed="0.008549" pos="398.998842" lane="AB_0"/>
        <vehicle id="f.19" speed="0.022357" pos="391.467985" lane="AB_0"/>
        <vehicle id="f.20" speed="16.557944" pos="346.211219" lane="AB_0"/>
        <vehicle id="f.21" speed="15.648909" pos="271.773219" lane="AB_0"/>
        <vehicle id="f.22" speed="16.169571" pos="187.298951" lane="AB_0"/>
        <vehicle id="f.23" speed="14.337870" pos="102.772519" lane="AB_0"/>
        <vehicle id="f.24" speed="8.976500" pos="32.796096" lane="AB_0"/>
        <vehicle id="f.25" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="13.336140" pos="176.382926" lane="CD_0"/>
        <vehicle id="f.6" speed="13.260536" pos="152.346876" lane="CD_0"/>
        <vehicle id="f.7" speed="13.774279" pos="126.702505" lane="CD_0"/>
        <vehicle id="f.8" speed="14.162815" pos="102.439417" lane="CD_0"/>
        <vehicle id="f.9" speed="13.600475" pos="75.348059" lane="CD_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="f.10" speed="12.907529" pos="65.664452" lane="CD_0"/>
        <vehicle id="f.11" speed="13.510798" pos="43.649003" lane="CD_0"/>
        <vehicle id="f.12" speed="14.103980" pos="19.705268" lane="CD_0"/>
        <vehicle id="f.13" speed="13.447592" pos="295.082048" lane="BC_0"/>
        <vehicle id="f.14" speed="12.644193" pos="271.659168" lane="BC_0"/>
        <vehicle id="f.15" speed="11.372711" pos="249.237646" lane="BC_0"/>
        <vehicle id="f.16" speed="14.207222" pos="202.688794" lane="BC_0"/>
        <vehicle id="f.17" speed="14.986037" pos="166.523645" lane="BC_0"/>
        <vehicle id="f.18" speed="0.000110" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.021197" pos="391.489182" lane="AB_0"/>
        <vehicle id="f.20" speed="16.018885" pos="362.230104" lane="AB_0"/>
        <vehicle id="f.21" speed="16.205891" pos="287.979110" lane="AB_0"/>
        <vehicle id="f.22" speed="15.301710" pos="202.600660" lane="AB_0"/>
        <vehicle id="f.23" speed="14.279222" pos="117.051742" lane="AB_0"/>
        <vehicle id="f.24" speed="10.816728" pos="43.612824" lane="AB_0"/>
        <vehicle id="f.25" speed="2.441831" pos="7.541831" lane="AB_0"/>
        <vehicle id="f.5" speed="12.628574" pos="189.011500" lane="CD_0"/>
        <vehicle id="f.6" speed="13.920231" pos="166.267107" lane="CD_0"/>
        <vehicle id="f.7" speed="14.121305" pos="140.823810" lane="CD_0"/>
        <vehicle id="f.8" speed="13.632573" pos="116.071990" lane="CD_0"/>
        <vehicle id="f.9" speed="13.918405" pos="89.266464" lane="CD_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="f.10" speed="13.588989" pos="79.253441" lane="CD_0"/>
        <vehicle id="f.11" speed="12.682985" pos="56.331988" lane="CD_0"/>
        <vehicle id="f.12" speed="13.934659" pos="33.639928" lane="CD_0"/>
        <vehicle id="f.13" speed="14.138894" pos="9.220942" lane="CD_0"/>
        <vehicle id="f.14" speed="13.140380" pos="284.799549" lane="BC_0"/>
        <vehicle id="f.15" speed="12.390926" pos="261.628571" lane="BC_0"/>
        <vehicle id="f.16" speed="14.130875" pos="216.819669" lane="BC_0"/>
        <vehicle id="f.17" speed="14.416067" pos="180.939712" lane="BC_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.005238" pos="391.494420" lane="AB_0"/>
        <vehicle id="f.20" speed="11.518885" pos="373.748989" lane="AB_0"/>
        <vehicle id="f.21" speed="16.142907" pos="304.122018" lane="AB_0"/>
        <vehicle id="f.22" speed="15.400124" pos="218.000784" lane="AB_0"/>
        <vehicle id="f.23" speed="13.930345" pos="130.982087" lane="AB_0"/>
        <vehicle id="f.24" speed="12.897244" pos="56.510068" lane="AB_0"/>
        <vehicle id="f.25" speed="4.550631" pos="12.092462" lane="AB_0"/>
        <vehicle id="f.5" speed="12.970329" pos="201.981829" lane="CD_0"/>
        <vehicle id="f.6" speed="12.792908" pos="179.060015" lane="CD_0"/>
        <vehicle id="f.7" speed="13.918658" pos="154.742468" lane="CD_0"/>
        <vehicle id="f.8" speed="14.169985" pos="130.241975" lane="CD_0"/>
        <vehicle id="f.9" speed="13.330246" pos="102.596711" lane="CD_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="f.10" speed="13.448368" pos="92.701810" lane="CD_0"/>
        <vehicle id="f.11" speed="13.620416" pos="69.952404" lane="CD_0"/>
        <vehicle id="f.12" speed="12.748949" pos="46.388876" lane="CD_0"/>
        <vehicle id="f.13" speed="13.634251" pos="22.855194" lane="CD_0"/>
        <vehicle id="f.14" speed="14.325384" pos="299.124933" lane="BC_0"/>
        <vehicle id="f.15" speed="12.817670" pos="274.446242" lane="BC_0"/>
        <vehicle id="f.16" speed="13.647660" pos="230.467329" lane="BC_0"/>
        <vehicle id="f.17" speed="14.568263" pos="195.507975" lane="BC_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.003317" pos="391.497737" lane="AB_0"/>
        <vehicle id="f.20" speed="7.018885" pos="380.767873" lane="AB_0"/>
        <vehicle id="f.21" speed="16.683976" pos="320.805994" lane="AB_0"/>
        <vehicle id="f.22" speed="15.756212" pos="233.756997" lane="AB_0"/>
        <vehicle id="f.23" speed="14.562304" pos="145.544391" lane="AB_0"/>
        <vehicle id="f.24" speed="13.206265" pos="69.716333" lane="AB_0"/>
        <vehicle id="f.25" speed="6.986513" pos="19.078975" lane="AB_0"/>
        <vehicle id="f.5" speed="12.846882" pos="214.828712" lane="CD_0"/>
        <vehicle id="f.6" speed="13.705549" pos="192.765564" lane="CD_0"/>
        <vehicle id="f.7" speed="12.752544" pos="167.495011" lane="CD_0"/>
        <vehicle id="f.8" speed="14.389412" pos="144.631387" lane="CD_0"/>
        <vehicle id="f.9" speed="13.325619" pos="115.922329" lane="CD_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="f.10" speed="13.324893" pos="106.026703" lane="CD_0"/>
        <vehicle id="f.11" speed="12.640307" pos="82.592711" lane="CD_0"/>
        <vehicle id="f.12" speed="13.836163" pos="60.225040" lane="CD_0"/>
        <vehicle id="f.13" speed="13.284964" pos="36.140158" lane="CD_0"/>
        <vehicle id="f.14" speed="13.328834" pos="12.453767" lane="CD_0"/>
        <vehicle id="f.15" speed="14.585583" pos="289.031825" lane="BC_0"/>
        <vehicle id="f.16" speed="14.173761" pos="244.641091" lane="BC_0"/>
        <vehicle id="f.17" speed="15.588692" pos="211.096667" lane="BC_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000154" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="2.545223" pos="383.313096" lane="AB_0"/>
        <vehicle id="f.21" speed="16.107291" pos="336.913284" lane="AB_0"/>
        <vehicle id="f.22" speed="14.975908" pos="248.732904" lane="AB_0"/>
        <vehicle id="f.23" speed="14.365438" pos="159.909829" lane="AB_0"/>
        <vehicle id="f.24" speed="13.324123" pos="83.040456" lane="AB_0"/>
        <vehicle id="f.25" speed="9.046423" pos="28.125399" lane="AB_0"/>
        <vehicle id="f.5" speed="13.350178" pos="228.178889" lane="CD_0"/>
        <vehicle id="f.6" speed="13.224252" pos="205.989816" lane="CD_0"/>
        <vehicle id="f.7" speed="14.477021" pos="181.972032" lane="CD_0"/>
        <vehicle id="f.8" speed="12.318154" pos="156.949541" lane="CD_0"/>
        <vehicle id="f.9" speed="13.416906" pos="129.339235" lane="CD_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="f.10" speed="13.597900" pos="119.624603" lane="CD_0"/>
        <vehicle id="f.11" speed="13.699884" pos="96.292595" lane="CD_0"/>
        <vehicle id="f.12" speed="12.691836" pos="72.916876" lane="CD_0"/>
        <vehicle id="f.13" speed="13.396026" pos="49.536184" lane="CD_0"/>
        <vehicle id="f.14" speed="12.839320" pos="25.293087" lane="CD_0"/>
        <vehicle id="f.15" speed="13.552350" pos="2.584175" lane="CD_0"/>
        <vehicle id="f.16" speed="14.498306" pos="259.139397" lane="BC_0"/>
        <vehicle id="f.17" speed="15.510118" pos="226.606785" lane="BC_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.586898" pos="383.899994" lane="AB_0"/>
        <vehicle id="f.21" speed="16.098012" pos="353.011296" lane="AB_0"/>
        <vehicle id="f.22" speed="15.396007" pos="264.128911" lane="AB_0"/>
        <vehicle id="f.23" speed="14.760697" pos="174.670526" lane="AB_0"/>
        <vehicle id="f.24" speed="12.605671" pos="95.646127" lane="AB_0"/>
        <vehicle id="f.25" speed="10.460216" pos="38.585615" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="13.522857" pos="241.701746" lane="CD_0"/>
        <vehicle id="f.6" speed="13.590896" pos="219.580712" lane="CD_0"/>
        <vehicle id="f.7" speed="13.935717" pos="195.907749" lane="CD_0"/>
        <vehicle id="f.8" speed="14.025843" pos="170.975384" lane="CD_0"/>
        <vehicle id="f.9" speed="13.735242" pos="143.074477" lane="CD_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="f.10" speed="13.526280" pos="133.150883" lane="CD_0"/>
        <vehicle id="f.11" speed="13.310268" pos="109.602863" lane="CD_0"/>
        <vehicle id="f.12" speed="13.566285" pos="86.483161" lane="CD_0"/>
        <vehicle id="f.13" speed="13.126553" pos="62.662737" lane="CD_0"/>
        <vehicle id="f.14" speed="13.756907" pos="39.049994" lane="CD_0"/>
        <vehicle id="f.15" speed="13.012696" pos="15.596871" lane="CD_0"/>
        <vehicle id="f.16" speed="14.585311" pos="273.724708" lane="BC_0"/>
        <vehicle id="f.17" speed="15.486939" pos="242.093723" lane="BC_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.086037" pos="383.986030" lane="AB_0"/>
        <vehicle id="f.21" speed="12.200896" pos="365.212193" lane="AB_0"/>
        <vehicle id="f.22" speed="16.146408" pos="280.275319" lane="AB_0"/>
        <vehicle id="f.23" speed="13.802065" pos="188.472592" lane="AB_0"/>
        <vehicle id="f.24" speed="13.610477" pos="109.256604" lane="AB_0"/>
        <vehicle id="f.25" speed="12.875626" pos="51.461242" lane="AB_0"/>
        <vehicle id="f.26" speed="2.183093" pos="7.283093" lane="AB_0"/>
        <vehicle id="f.5" speed="13.778468" pos="255.480214" lane="CD_0"/>
        <vehicle id="f.6" speed="12.893756" pos="232.474469" lane="CD_0"/>
        <vehicle id="f.7" speed="13.934541" pos="209.842290" lane="CD_0"/>
        <vehicle id="f.8" speed="14.654125" pos="185.629509" lane="CD_0"/>
        <vehicle id="f.9" speed="13.732467" pos="156.806944" lane="CD_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="f.10" speed="14.143808" pos="147.294691" lane="CD_0"/>
        <vehicle id="f.11" speed="13.986822" pos="123.589685" lane="CD_0"/>
        <vehicle id="f.12" speed="12.948941" pos="99.432102" lane="CD_0"/>
        <vehicle id="f.13" speed="13.308031" pos="75.970768" lane="CD_0"/>
        <vehicle id="f.14" speed="13.088093" pos="52.138087" lane="CD_0"/>
        <vehicle id="f.15" speed="13.137442" pos="28.734314" lane="CD_0"/>
        <vehicle id="f.16" speed="13.364725" pos="287.089433" lane="BC_0"/>
        <vehicle id="f.17" speed="14.445278" pos="256.539001" lane="BC_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.006997" pos="383.993027" lane="AB_0"/>
        <vehicle id="f.21" speed="7.700896" pos="372.913089" lane="AB_0"/>
        <vehicle id="f.22" speed="15.057424" pos="295.332743" lane="AB_0"/>
        <vehicle id="f.23" speed="14.316883" pos="202.789475" lane="AB_0"/>
        <vehicle id="f.24" speed="12.639413" pos="121.896017" lane="AB_0"/>
        <vehicle id="f.25" speed="13.845255" pos="65.306497" lane="AB_0"/>
        <vehicle id="f.26" speed="4.407682" pos="11.690774" lane="AB_0"/>
        <vehicle id="f.5" speed="13.709180" pos="269.189393" lane="CD_0"/>
        <vehicle id="f.6" speed="14.040222" pos="246.514690" lane="CD_0"/>
        <vehicle id="f.7" speed="13.222012" pos="223.064302" lane="CD_0"/>
        <vehicle id="f.8" speed="13.565533" pos="199.195042" lane="CD_0"/>
        <vehicle id="f.9" speed="12.992798" pos="169.799742" lane="CD_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="f.10" speed="13.122712" pos="160.417403" lane="CD_0"/>
        <vehicle id="f.11" speed="14.545572" pos="138.135256" lane="CD_0"/>
        <vehicle id="f.12" speed="13.790071" pos="113.222172" lane="CD_0"/>
        <vehicle id="f.13" speed="13.049120" pos="89.019888" lane="CD_0"/>
        <vehicle id="f.14" speed="13.892863" pos="66.030949" lane="CD_0"/>
        <vehicle id="f.15" speed="13.803873" pos="42.538186" lane="CD_0"/>
        <vehicle id="f.16" speed="13.351528" pos="0.440960" lane="CD_0"/>
        <vehicle id="f.17" speed="15.490064" pos="272.029066" lane="BC_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.002318" pos="383.995346" lane="AB_0"/>
        <vehicle id="f.21" speed="3.390701" pos="376.303790" lane="AB_0"/>
        <vehicle id="f.22" speed="15.726457" pos="311.059201" lane="AB_0"/>
        <vehicle id="f.23" speed="13.783522" pos="216.572997" lane="AB_0"/>
        <vehicle id="f.24" speed="13.453511" pos="135.349528" lane="AB_0"/>
        <vehicle id="f.25" speed="13.458265" pos="78.764761" lane="AB_0"/>
        <vehicle id="f.26" speed="5.897983" pos="17.588758" lane="AB_0"/>
        <vehicle id="f.5" speed="12.928649" pos="282.118042" lane="CD_0"/>
        <vehicle id="f.6" speed="13.354269" pos="259.868959" lane="CD_0"/>
        <vehicle id="f.7" speed="13.522101" pos="236.586403" lane="CD_0"/>
        <vehicle id="f.8" speed="13.222794" pos="212.417836" lane="CD_0"/>
        <vehicle id="f.9" speed="13.496796" pos="183.296539" lane="CD_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="f.10" speed="12.961310" pos="173.378713" lane="CD_0"/>
        <vehicle id="f.11" speed="13.534131" pos="151.669388" lane="CD_0"/>
        <vehicle id="f.12" speed="14.624319" pos="127.846492" lane="CD_0"/>
        <vehicle id="f.13" speed="14.201629" pos="103.221517" lane="CD_0"/>
        <vehicle id="f.14" speed="12.813573" pos="78.844522" lane="CD_0"/>
        <vehicle id="f.15" speed="13.907427" pos="56.445614" lane="CD_0"/>
        <vehicle id="f.16" speed="13.438220" pos="13.879180" lane="CD_0"/>
        <vehicle id="f.17" speed="14.669705" pos="286.698771" lane="BC_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.001194" pos="383.996539" lane="AB_0"/>
        <vehicle id="f.21" speed="0.120624" pos="376.424414" lane="AB_0"/>
        <vehicle id="f.22" speed="16.225596" pos="327.284797" lane="AB_0"/>
        <vehicle id="f.23" speed="13.555142" pos="230.128139" lane="AB_0"/>
        <vehicle id="f.24" speed="13.590993" pos="148.940522" lane="AB_0"/>
        <vehicle id="f.25" speed="13.723540" pos="92.488302" lane="AB_0"/>
        <vehicle id="f.26" speed="7.746628" pos="25.335386" lane="AB_0"/>
        <vehicle id="f.5" speed="13.303119" pos="295.421161" lane="CD_0"/>
        <vehicle id="f.6" speed="12.533539" pos="272.402498" lane="CD_0"/>
        <vehicle id="f.7" speed="13.376652" pos="249.963056" lane="CD_0"/>
        <vehicle id="f.8" speed="13.582067" pos="225.999903" lane="CD_0"/>
        <vehicle id="f.9" speed="13.412431" pos="196.708970" lane="CD_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="f.10" speed="13.539328" pos="186.918041" lane="CD_0"/>
        <vehicle id="f.11" speed="13.347306" pos="165.016694" lane="CD_0"/>
        <vehicle id="f.12" speed="14.162572" pos="142.009064" lane="CD_0"/>
        <vehicle id="f.13" speed="14.628510" pos="117.850027" lane="CD_0"/>
        <vehicle id="f.14" speed="14.001875" pos="92.846397" lane="CD_0"/>
        <vehicle id="f.15" speed="12.719640" pos="69.165254" lane="CD_0"/>
        <vehicle id="f.16" speed="14.261261" pos="28.140441" lane="CD_0"/>
        <vehicle id="f.17" speed="14.852581" pos="1.551351" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000262" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.053811" pos="376.478226" lane="AB_0"/>
        <vehicle id="f.22" speed="15.701829" pos="342.986625" lane="AB_0"/>
        <vehicle id="f.23" speed="13.987224" pos="244.115363" lane="AB_0"/>
        <vehicle id="f.24" speed="12.747591" pos="161.688113" lane="AB_0"/>
        <vehicle id="f.25" speed="14.487310" pos="106.975612" lane="AB_0"/>
        <vehicle id="f.26" speed="9.728969" pos="35.064355" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.6" speed="12.690168" pos="285.092666" lane="CD_0"/>
        <vehicle id="f.7" speed="12.532167" pos="262.495223" lane="CD_0"/>
        <vehicle id="f.8" speed="13.969180" pos="239.969083" lane="CD_0"/>
        <vehicle id="f.9" speed="13.833802" pos="210.542771" lane="CD_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="f.10" speed="14.097884" pos="201.015926" lane="CD_0"/>
        <vehicle id="f.11" speed="13.355140" pos="178.371834" lane="CD_0"/>
        <vehicle id="f.12" speed="12.691983" pos="154.701047" lane="CD_0"/>
        <vehicle id="f.13" speed="13.963558" pos="131.813585" lane="CD_0"/>
        <vehicle id="f.14" speed="14.684015" pos="107.530412" lane="CD_0"/>
        <vehicle id="f.15" speed="14.356515" pos="83.521769" lane="CD_0"/>
        <vehicle id="f.16" speed="13.634094" pos="41.774535" lane="CD_0"/>
        <vehicle id="f.17" speed="15.160043" pos="16.711394" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.009649" pos="376.487874" lane="AB_0"/>
        <vehicle id="f.22" speed="13.083838" pos="356.070463" lane="AB_0"/>
        <vehicle id="f.23" speed="13.914651" pos="258.030014" lane="AB_0"/>
        <vehicle id="f.24" speed="12.883773" pos="174.571886" lane="AB_0"/>
        <vehicle id="f.25" speed="13.462444" pos="120.438056" lane="AB_0"/>
        <vehicle id="f.26" speed="11.547387" pos="46.611742" lane="AB_0"/>
        <vehicle id="f.27" speed="2.542475" pos="7.642475" lane="AB_0"/>
        <vehicle id="f.6" speed="14.302842" pos="299.395507" lane="CD_0"/>
        <vehicle id="f.7" speed="12.803331" pos="275.298554" lane="CD_0"/>
        <vehicle id="f.8" speed="12.698225" pos="252.667308" lane="CD_0"/>
        <vehicle id="f.9" speed="13.861896" pos="224.404667" lane="CD_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="f.10" speed="13.602713" pos="214.618638" lane="CD_0"/>
        <vehicle id="f.11" speed="13.815772" pos="192.187606" lane="CD_0"/>
        <vehicle id="f.12" speed="13.619423" pos="168.320471" lane="CD_0"/>
        <vehicle id="f.13" speed="12.966606" pos="144.780191" lane="CD_0"/>
        <vehicle id="f.14" speed="14.278739" pos="121.809151" lane="CD_0"/>
        <vehicle id="f.15" speed="14.984172" pos="98.505941" lane="CD_0"/>
        <vehicle id="f.16" speed="13.709892" pos="55.484427" lane="CD_0"/>
        <vehicle id="f.17" speed="13.606221" pos="30.317616" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.007888" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="8.583838" pos="364.654301" lane="AB_0"/>
        <vehicle id="f.23" speed="13.611360" pos="271.641374" lane="AB_0"/>
        <vehicle id="f.24" speed="13.693732" pos="188.265618" lane="AB_0"/>
        <vehicle id="f.25" speed="13.580206" pos="134.018262" lane="AB_0"/>
        <vehicle id="f.26" speed="13.340695" pos="59.952437" lane="AB_0"/>
        <vehicle id="f.27" speed="4.163722" pos="11.806197" lane="AB_0"/>
        <vehicle id="f.7" speed="14.168972" pos="289.467525" lane="CD_0"/>
        <vehicle id="f.8" speed="12.736558" pos="265.403866" lane="CD_0"/>
        <vehicle id="f.9" speed="13.844977" pos="238.249645" lane="CD_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="f.10" speed="14.347989" pos="228.966627" lane="CD_0"/>
        <vehicle id="f.11" speed="13.595163" pos="205.782770" lane="CD_0"/>
        <vehicle id="f.12" speed="13.386280" pos="181.706750" lane="CD_0"/>
        <vehicle id="f.13" speed="14.121217" pos="158.901408" lane="CD_0"/>
        <vehicle id="f.14" speed="12.695304" pos="134.504454" lane="CD_0"/>
        <vehicle id="f.15" speed="14.332636" pos="112.838577" lane="CD_0"/>
        <vehicle id="f.16" speed="13.888132" pos="69.372559" lane="CD_0"/>
        <vehicle id="f.17" speed="14.247335" pos="44.564951" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="4.083838" pos="368.738138" lane="AB_0"/>
        <vehicle id="f.23" speed="14.385447" pos="286.026821" lane="AB_0"/>
        <vehicle id="f.24" speed="13.480241" pos="201.745859" lane="AB_0"/>
        <vehicle id="f.25" speed="13.830345" pos="147.848608" lane="AB_0"/>
        <vehicle id="f.26" speed="15.139134" pos="75.091571" lane="AB_0"/>
        <vehicle id="f.27" speed="6.241382" pos="18.047579" lane="AB_0"/>
        <vehicle id="f.8" speed="14.327915" pos="279.731781" lane="CD_0"/>
        <vehicle id="f.9" speed="13.926108" pos="252.175752" lane="CD_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="f.10" speed="13.310141" pos="242.276768" lane="CD_0"/>
        <vehicle id="f.11" speed="13.560585" pos="219.343355" lane="CD_0"/>
        <vehicle id="f.12" speed="14.144549" pos="195.851299" lane="CD_0"/>
        <vehicle id="f.13" speed="13.620327" pos="172.521734" lane="CD_0"/>
        <vehicle id="f.14" speed="14.663856" pos="149.168310" lane="CD_0"/>
        <vehicle id="f.15" speed="12.419020" pos="125.257597" lane="CD_0"/>
        <vehicle id="f.16" speed="14.451165" pos="83.823724" lane="CD_0"/>
        <vehicle id="f.17" speed="13.943870" pos="58.508822" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.132893" pos="368.871032" lane="AB_0"/>
        <vehicle id="f.23" speed="14.400293" pos="300.427114" lane="AB_0"/>
        <vehicle id="f.24" speed="13.196931" pos="214.942789" lane="AB_0"/>
        <vehicle id="f.25" speed="13.584351" pos="161.432958" lane="AB_0"/>
        <vehicle id="f.26" speed="14.929350" pos="90.020921" lane="AB_0"/>
        <vehicle id="f.27" speed="7.637739" pos="25.685318" lane="AB_0"/>
        <vehicle id="f.8" speed="14.361765" pos="294.093547" lane="CD_0"/>
        <vehicle id="f.9" speed="13.907193" pos="266.082945" lane="CD_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="f.10" speed="13.722079" pos="255.998847" lane="CD_0"/>
        <vehicle id="f.11" speed="12.959949" pos="232.303304" lane="CD_0"/>
        <vehicle id="f.12" speed="13.818015" pos="209.669315" lane="CD_0"/>
        <vehicle id="f.13" speed="13.305093" pos="185.826827" lane="CD_0"/>
        <vehicle id="f.14" speed="13.199620" pos="162.367931" lane="CD_0"/>
        <vehicle id="f.15" speed="14.248474" pos="139.506071" lane="CD_0"/>
        <vehicle id="f.16" speed="14.231463" pos="98.055187" lane="CD_0"/>
        <vehicle id="f.17" speed="14.490474" pos="72.999296" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.093462" pos="368.964494" lane="AB_0"/>
        <vehicle id="f.23" speed="14.553292" pos="314.980406" lane="AB_0"/>
        <vehicle id="f.24" speed="13.136082" pos="228.078871" lane="AB_0"/>
        <vehicle id="f.25" speed="14.290731" pos="175.723689" lane="AB_0"/>
        <vehicle id="f.26" speed="15.085628" pos="105.106549" lane="AB_0"/>
        <vehicle id="f.27" speed="9.879504" pos="35.564822" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.9" speed="13.805083" pos="279.888028" lane="CD_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="f.10" speed="13.218051" pos="269.216897" lane="CD_0"/>
        <vehicle id="f.11" speed="14.053538" pos="246.356842" lane="CD_0"/>
        <vehicle id="f.12" speed="12.635842" pos="222.305156" lane="CD_0"/>
        <vehicle id="f.13" speed="13.780598" pos="199.607426" lane="CD_0"/>
        <vehicle id="f.14" speed="12.922928" pos="175.290858" lane="CD_0"/>
        <vehicle id="f.15" speed="13.600385" pos="153.106456" lane="CD_0"/>
        <vehicle id="f.16" speed="13.784762" pos="111.839949" lane="CD_0"/>
        <vehicle id="f.17" speed="14.286682" pos="87.285978" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.015724" pos="368.980218" lane="AB_0"/>
        <vehicle id="f.23" speed="13.738402" pos="328.718809" lane="AB_0"/>
        <vehicle id="f.24" speed="13.629034" pos="241.707905" lane="AB_0"/>
        <vehicle id="f.25" speed="13.820358" pos="189.544047" lane="AB_0"/>
        <vehicle id="f.26" speed="14.793313" pos="119.899862" lane="AB_0"/>
        <vehicle id="f.27" speed="11.701994" pos="47.266816" lane="AB_0"/>
        <vehicle id="f.28" speed="2.279789" pos="7.379789" lane="AB_0"/>
        <vehicle id="f.9" speed="14.278502" pos="294.166530" lane="CD_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="f.10" speed="14.750402" pos="283.967300" lane="CD_0"/>
        <vehicle id="f.11" speed="12.533044" pos="258.889886" lane="CD_0"/>
        <vehicle id="f.12" speed="13.389009" pos="235.694165" lane="CD_0"/>
        <vehicle id="f.13" speed="12.365589" pos="211.973015" lane="CD_0"/>
        <vehicle id="f.14" speed="13.556774" pos="188.847632" lane="CD_0"/>
        <vehicle id="f.15" speed="12.321310" pos="165.427765" lane="CD_0"/>
        <vehicle id="f.16" speed="13.985425" pos="125.825375" lane="CD_0"/>
        <vehicle id="f.17" speed="14.381619" pos="101.667597" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.009494" pos="368.989712" lane="AB_0"/>
        <vehicle id="f.23" speed="14.207178" pos="342.925987" lane="AB_0"/>
        <vehicle id="f.24" speed="12.470819" pos="254.178724" lane="AB_0"/>
        <vehicle id="f.25" speed="14.468704" pos="204.012751" lane="AB_0"/>
        <vehicle id="f.26" speed="15.023636" pos="134.923498" lane="AB_0"/>
        <vehicle id="f.27" speed="13.986080" pos="61.252896" lane="AB_0"/>
        <vehicle id="f.28" speed="3.730423" pos="11.110212" lane="AB_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="f.11" speed="15.010424" pos="273.900310" lane="CD_0"/>
        <vehicle id="f.12" speed="12.451338" pos="248.145504" lane="CD_0"/>
        <vehicle id="f.13" speed="13.240467" pos="225.213482" lane="CD_0"/>
        <vehicle id="f.14" speed="13.024341" pos="201.871973" lane="CD_0"/>
        <vehicle id="f.15" speed="13.458449" pos="178.886214" lane="CD_0"/>
        <vehicle id="f.16" speed="14.565909" pos="140.391284" lane="CD_0"/>
        <vehicle id="f.17" speed="13.798083" pos="115.465680" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.003657" pos="368.993368" lane="AB_0"/>
        <vehicle id="f.23" speed="9.707178" pos="352.633165" lane="AB_0"/>
        <vehicle id="f.24" speed="12.935327" pos="267.114051" lane="AB_0"/>
        <vehicle id="f.25" speed="13.627179" pos="217.639930" lane="AB_0"/>
        <vehicle id="f.26" speed="14.613929" pos="149.537427" lane="AB_0"/>
        <vehicle id="f.27" speed="14.948082" pos="76.200978" lane="AB_0"/>
        <vehicle id="f.28" speed="5.497253" pos="16.607465" lane="AB_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="f.11" speed="17.014540" pos="290.914849" lane="CD_0"/>
        <vehicle id="f.12" speed="14.238215" pos="262.383718" lane="CD_0"/>
        <vehicle id="f.13" speed="12.415407" pos="237.628890" lane="CD_0"/>
        <vehicle id="f.14" speed="13.435606" pos="215.307579" lane="CD_0"/>
        <vehicle id="f.15" speed="13.150501" pos="192.036715" lane="CD_0"/>
        <vehicle id="f.16" speed="14.359161" pos="154.750445" lane="CD_0"/>
        <vehicle id="f.17" speed="14.462393" pos="129.928073" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000795" pos="368.994163" lane="AB_0"/>
        <vehicle id="f.23" speed="5.491070" pos="358.124235" lane="AB_0"/>
        <vehicle id="f.24" speed="13.637403" pos="280.751454" lane="AB_0"/>
        <vehicle id="f.25" speed="13.439915" pos="231.079845" lane="AB_0"/>
        <vehicle id="f.26" speed="14.522259" pos="164.059686" lane="AB_0"/>
        <vehicle id="f.27" speed="15.152306" pos="91.353284" lane="AB_0"/>
        <vehicle id="f.28" speed="7.180827" pos="23.788291" lane="AB_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="f.12" speed="16.660930" pos="279.044648" lane="CD_0"/>
        <vehicle id="f.13" speed="14.264785" pos="251.893674" lane="CD_0"/>
        <vehicle id="f.14" speed="12.430583" pos="227.738162" lane="CD_0"/>
        <vehicle id="f.15" speed="13.783806" pos="205.820521" lane="CD_0"/>
        <vehicle id="f.16" speed="13.825808" pos="168.576253" lane="CD_0"/>
        <vehicle id="f.17" speed="14.034126" pos="143.962199" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000375" pos="368.994538" lane="AB_0"/>
        <vehicle id="f.23" speed="2.614978" pos="360.739214" lane="AB_0"/>
        <vehicle id="f.24" speed="13.630280" pos="294.381734" lane="AB_0"/>
        <vehicle id="f.25" speed="13.498610" pos="244.578455" lane="AB_0"/>
        <vehicle id="f.26" speed="14.365389" pos="178.425076" lane="AB_0"/>
        <vehicle id="f.27" speed="14.581162" pos="105.934446" lane="AB_0"/>
        <vehicle id="f.28" speed="9.780287" pos="33.568579" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="f.12" speed="17.074000" pos="296.118648" lane="CD_0"/>
        <vehicle id="f.13" speed="15.902807" pos="267.796482" lane="CD_0"/>
        <vehicle id="f.14" speed="14.606672" pos="242.344834" lane="CD_0"/>
        <vehicle id="f.15" speed="12.741571" pos="218.562091" lane="CD_0"/>
        <vehicle id="f.16" speed="14.595561" pos="183.171814" lane="CD_0"/>
        <vehicle id="f.17" speed="13.522186" pos="157.484385" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000220" pos="368.994758" lane="AB_0"/>
        <vehicle id="f.23" speed="0.610452" pos="361.349666" lane="AB_0"/>
        <vehicle id="f.24" speed="13.234090" pos="307.615823" lane="AB_0"/>
        <vehicle id="f.25" speed="14.043812" pos="258.622267" lane="AB_0"/>
        <vehicle id="f.26" speed="14.496573" pos="192.921649" lane="AB_0"/>
        <vehicle id="f.27" speed="15.741978" pos="121.676424" lane="AB_0"/>
        <vehicle id="f.28" speed="11.162977" pos="44.731555" lane="AB_0"/>
        <vehicle id="f.29" speed="1.358618" pos="6.458618" lane="AB_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="f.13" speed="17.557975" pos="285.354457" lane="CD_0"/>
        <vehicle id="f.14" speed="15.972043" pos="258.316877" lane="CD_0"/>
        <vehicle id="f.15" speed="13.770825" pos="232.332917" lane="CD_0"/>
        <vehicle id="f.16" speed="14.178763" pos="197.350577" lane="CD_0"/>
        <vehicle id="f.17" speed="14.545918" pos="172.030303" lane="CD_0"/>
        <vehicle id="f.18" speed="0.000000" pos="398.998952" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000000" pos="368.994758" lane="AB_0"/>
        <vehicle id="f.23" speed="0.138575" pos="361.488240" lane="AB_0"/>
        <vehicle id="f.24" speed="13.263081" pos="320.878905" lane="AB_0"/>
        <vehicle id="f.25" speed="13.427306" pos="272.049572" lane="AB_0"/>
        <vehicle id="f.26" speed="14.883915" pos="207.805565" lane="AB_0"/>
        <vehicle id="f.27" speed="15.145383" pos="136.821807" lane="AB_0"/>
        <vehicle id="f.28" speed="13.110779" pos="57.842335" lane="AB_0"/>
        <vehicle id="f.29" speed="2.963248" pos="9.421866" lane="AB_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="f.14" speed="16.185334" pos="274.502211" lane="CD_0"/>
        <vehicle id="f.15" speed="15.385613" pos="247.718530" lane="CD_0"/>
        <vehicle id="f.16" speed="13.856456" pos="211.207034" lane="CD_0"/>
        <vehicle id="f.17" speed="13.917120" pos="185.947423" lane="CD_0"/>
        <vehicle id="f.18" speed="2.063783" pos="1.062734" lane="BC_0"/>
        <vehicle id="f.19" speed="0.000000" pos="391.497891" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000000" pos="368.994758" lane="AB_0"/>
        <vehicle id="f.23" speed="0.004459" pos="361.492699" lane="AB_0"/>
        <vehicle id="f.24" speed="13.723636" pos="334.602541" lane="AB_0"/>
        <vehicle id="f.25" speed="14.200300" pos="286.249872" lane="AB_0"/>
        <vehicle id="f.26" speed="14.172198" pos="221.977762" lane="AB_0"/>
        <vehicle id="f.27" speed="14.711900" pos="151.533707" lane="AB_0"/>
        <vehicle id="f.28" speed="14.677919" pos="72.520254" lane="AB_0"/>
        <vehicle id="f.29" speed="4.763526" pos="14.185392" lane="AB_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="f.14" speed="15.602127" pos="290.104338" lane="CD_0"/>
        <vehicle id="f.15" speed="14.403170" pos="262.121700" lane="CD_0"/>
        <vehicle id="f.16" speed="14.206964" pos="225.413998" lane="CD_0"/>
        <vehicle id="f.17" speed="14.545712" pos="200.493135" lane="CD_0"/>
        <vehicle id="f.18" speed="4.202848" pos="5.265582" lane="BC_0"/>
        <vehicle id="f.19" speed="1.226773" pos="392.724664" lane="AB_0"/>
        <vehicle id="f.20" speed="0.000000" pos="383.996802" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000000" pos="368.994758" lane="AB_0"/>
        <vehicle id="f.23" speed="0.000571" pos="361.493270" lane="AB_0"/>
        <vehicle id="f.24" speed="9.715275" pos="344.317816" lane="AB_0"/>
        <vehicle id="f.25" speed="13.651078" pos="299.900950" lane="AB_0"/>
        <vehicle id="f.26" speed="15.142671" pos="237.120434" lane="AB_0"/>
        <vehicle id="f.27" speed="15.577684" pos="167.111391" lane="AB_0"/>
        <vehicle id="f.28" speed="17.003239" pos="89.523493" lane="AB_0"/>
        <vehicle id="f.29" speed="6.590401" pos="20.775794" lane="AB_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="f.15" speed="14.462870" pos="276.584570" lane="CD_0"/>
        <vehicle id="f.16" speed="13.798101" pos="239.212098" lane="CD_0"/>
        <vehicle id="f.17" speed="14.424897" pos="214.918033" lane="CD_0"/>
        <vehicle id="f.18" speed="6.689101" pos="11.954683" lane="BC_0"/>
        <vehicle id="f.19" speed="2.843055" pos="395.567719" lane="AB_0"/>
        <vehicle id="f.20" speed="1.174860" pos="385.171661" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="376.495762" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000000" pos="368.994758" lane="AB_0"/>
        <vehicle id="f.23" speed="0.000459" pos="361.493729" lane="AB_0"/>
        <vehicle id="f.24" speed="6.393326" pos="350.711142" lane="AB_0"/>
        <vehicle id="f.25" speed="14.412237" pos="314.313187" lane="AB_0"/>
        <vehicle id="f.26" speed="14.032332" pos="251.152766" lane="AB_0"/>
        <vehicle id="f.27" speed="15.542767" pos="182.654158" lane="AB_0"/>
        <vehicle id="f.28" speed="17.662805" pos="107.186298" lane="AB_0"/>
        <vehicle id="f.29" speed="8.098689" pos="28.874483" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="f.15" speed="15.240683" pos="291.825253" lane="CD_0"/>
        <vehicle id="f.16" speed="13.603100" pos="252.815198" lane="CD_0"/>
        <vehicle id="f.17" speed="14.046407" pos="228.964439" lane="CD_0"/>
        <vehicle id="f.18" speed="8.480893" pos="20.435576" lane="BC_0"/>
        <vehicle id="f.19" speed="4.759962" pos="0.327682" lane="BC_0"/>
        <vehicle id="f.20" speed="1.726735" pos="386.898397" lane="AB_0"/>
        <vehicle id="f.21" speed="1.036332" pos="377.532094" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000000" pos="368.994758" lane="AB_0"/>
        <vehicle id="f.23" speed="0.000000" pos="361.493729" lane="AB_0"/>
        <vehicle id="f.24" speed="2.203253" pos="352.914394" lane="AB_0"/>
        <vehicle id="f.25" speed="14.224680" pos="328.537867" lane="AB_0"/>
        <vehicle id="f.26" speed="15.190200" pos="266.342966" lane="AB_0"/>
        <vehicle id="f.27" speed="14.806802" pos="197.460960" lane="AB_0"/>
        <vehicle id="f.28" speed="17.779941" pos="124.966240" lane="AB_0"/>
        <vehicle id="f.29" speed="10.251476" pos="39.125959" lane="AB_0"/>
        <vehicle id="f.30" speed="2.440707" pos="7.540707" lane="AB_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="f.16" speed="13.944429" pos="266.759627" lane="CD_0"/>
        <vehicle id="f.17" speed="13.920043" pos="242.884483" lane="CD_0"/>
        <vehicle id="f.18" speed="10.148002" pos="30.583578" lane="BC_0"/>
        <vehicle id="f.19" speed="6.060458" pos="6.388140" lane="BC_0"/>
        <vehicle id="f.20" speed="4.112762" pos="391.011159" lane="AB_0"/>
        <vehicle id="f.21" speed="1.013419" pos="378.545513" lane="AB_0"/>
        <vehicle id="f.22" speed="0.587870" pos="369.582628" lane="AB_0"/>
        <vehicle id="f.23" speed="0.000000" pos="361.493729" lane="AB_0"/>
        <vehicle id="f.24" speed="0.692667" pos="353.607061" lane="AB_0"/>
        <vehicle id="f.25" speed="9.724680" pos="338.262547" lane="AB_0"/>
        <vehicle id="f.26" speed="14.021394" pos="280.364361" lane="AB_0"/>
        <vehicle id="f.27" speed="15.492776" pos="212.953736" lane="AB_0"/>
        <vehicle id="f.28" speed="18.052298" pos="143.018537" lane="AB_0"/>
        <vehicle id="f.29" speed="12.232911" pos="51.358870" lane="AB_0"/>
        <vehicle id="f.30" speed="4.373710" pos="11.914416" lane="AB_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="f.16" speed="13.464255" pos="280.223882" lane="CD_0"/>
        <vehicle id="f.17" speed="13.937685" pos="256.822168" lane="CD_0"/>
        <vehicle id="f.18" speed="11.783602" pos="42.367180" lane="BC_0"/>
        <vehicle id="f.19" speed="8.227124" pos="14.615263" lane="BC_0"/>
        <vehicle id="f.20" speed="6.052567" pos="397.063726" lane="AB_0"/>
        <vehicle id="f.21" speed="3.273409" pos="381.818922" lane="AB_0"/>
        <vehicle id="f.22" speed="1.127828" pos="370.710457" lane="AB_0"/>
        <vehicle id="f.23" speed="0.308107" pos="361.801836" lane="AB_0"/>
        <vehicle id="f.24" speed="0.309442" pos="353.916503" lane="AB_0"/>
        <vehicle id="f.25" speed="5.411004" pos="343.673551" lane="AB_0"/>
        <vehicle id="f.26" speed="14.978041" pos="295.342402" lane="AB_0"/>
        <vehicle id="f.27" speed="15.324492" pos="228.278228" lane="AB_0"/>
        <vehicle id="f.28" speed="18.235343" pos="161.253881" lane="AB_0"/>
        <vehicle id="f.29" speed="13.693674" pos="65.052544" lane="AB_0"/>
        <vehicle id="f.30" speed="6.038032" pos="17.952448" lane="AB_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="f.16" speed="14.035053" pos="294.258935" lane="CD_0"/>
        <vehicle id="f.17" speed="13.552234" pos="270.374402" lane="CD_0"/>
        <vehicle id="f.18" speed="14.195710" pos="56.562890" lane="BC_0"/>
        <vehicle id="f.19" speed="10.584504" pos="25.199767" lane="BC_0"/>
        <vehicle id="f.20" speed="8.461102" pos="5.524828" lane="BC_0"/>
        <vehicle id="f.21" speed="5.203004" pos="387.021927" lane="AB_0"/>
        <vehicle id="f.22" speed="2.860088" pos="373.570545" lane="AB_0"/>
        <vehicle id="f.23" speed="1.249462" pos="363.051299" lane="AB_0"/>
        <vehicle id="f.24" speed="0.257172" pos="354.173676" lane="AB_0"/>
        <vehicle id="f.25" speed="1.962357" pos="345.635908" lane="AB_0"/>
        <vehicle id="f.26" speed="15.117539" pos="310.459941" lane="AB_0"/>
        <vehicle id="f.27" speed="15.435185" pos="243.713412" lane="AB_0"/>
        <vehicle id="f.28" speed="18.403692" pos="179.657573" lane="AB_0"/>
        <vehicle id="f.29" speed="14.631444" pos="79.683988" lane="AB_0"/>
        <vehicle id="f.30" speed="8.393610" pos="26.346058" lane="AB_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="f.17" speed="14.152221" pos="284.526623" lane="CD_0"/>
        <vehicle id="f.18" speed="14.413671" pos="70.976561" lane="BC_0"/>
        <vehicle id="f.19" speed="13.176932" pos="38.376698" lane="BC_0"/>
        <vehicle id="f.20" speed="11.021409" pos="16.546237" lane="BC_0"/>
        <vehicle id="f.21" speed="6.823535" pos="393.845462" lane="AB_0"/>
        <vehicle id="f.22" speed="4.333343" pos="377.903888" lane="AB_0"/>
        <vehicle id="f.23" speed="2.447049" pos="365.498347" lane="AB_0"/>
        <vehicle id="f.24" speed="1.003410" pos="355.177086" lane="AB_0"/>
        <vehicle id="f.25" speed="0.760812" pos="346.396720" lane="AB_0"/>
        <vehicle id="f.26" speed="13.282331" pos="323.742272" lane="AB_0"/>
        <vehicle id="f.27" speed="14.696430" pos="258.409842" lane="AB_0"/>
        <vehicle id="f.28" speed="18.624598" pos="198.282171" lane="AB_0"/>
        <vehicle id="f.29" speed="14.411938" pos="94.095926" lane="AB_0"/>
        <vehicle id="f.30" speed="10.003115" pos="36.349174" lane="AB_0"/>
        <vehicle id="f.31" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="f.17" speed="15.210739" pos="299.737361" lane="CD_0"/>
        <vehicle id="f.18" speed="15.176506" pos="86.153067" lane="BC_0"/>
        <vehicle id="f.19" speed="15.639926" pos="54.016624" lane="BC_0"/>
        <vehicle id="f.20" speed="12.546886" pos="29.093124" lane="BC_0"/>
        <vehicle id="f.21" speed="8.236710" pos="2.082171" lane="BC_0"/>
        <vehicle id="f.22" speed="6.055970" pos="383.959858" lane="AB_0"/>
        <vehicle id="f.23" speed="4.008287" pos="369.506635" lane="AB_0"/>
        <vehicle id="f.24" speed="1.781145" pos="356.958232" lane="AB_0"/>
        <vehicle id="f.25" speed="1.274411" pos="347.671132" lane="AB_0"/>
        <vehicle id="f.26" speed="9.338882" pos="333.081154" lane="AB_0"/>
        <vehicle id="f.27" speed="15.211125" pos="273.620967" lane="AB_0"/>
        <vehicle id="f.28" speed="17.809100" pos="216.091271" lane="AB_0"/>
        <vehicle id="f.29" speed="14.733405" pos="108.829331" lane="AB_0"/>
        <vehicle id="f.30" speed="11.389207" pos="47.738381" lane="AB_0"/>
        <vehicle id="f.31" speed="2.076115" pos="7.176115" lane="AB_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="f.18" speed="15.067531" pos="101.220598" lane="BC_0"/>
        <vehicle id="f.19" speed="16.444910" pos="70.461534" lane="BC_0"/>
        <vehicle id="f.20" speed="13.875434" pos="42.968558" lane="BC_0"/>
        <vehicle id="f.21" speed="10.603974" pos="12.686145" lane="BC_0"/>
        <vehicle id="f.22" speed="8.586089" pos="392.545947" lane="AB_0"/>
        <vehicle id="f.23" speed="5.403583" pos="374.910217" lane="AB_0"/>
        <vehicle id="f.24" speed="4.147672" pos="361.105904" lane="AB_0"/>
        <vehicle id="f.25" speed="1.461457" pos="349.132589" lane="AB_0"/>
        <vehicle id="f.26" speed="5.223941" pos="338.305094" lane="AB_0"/>
        <vehicle id="f.27" speed="14.753626" pos="288.374594" lane="AB_0"/>
        <vehicle id="f.28" speed="18.230113" pos="234.321385" lane="AB_0"/>
        <vehicle id="f.29" speed="14.677169" pos="123.506500" lane="AB_0"/>
        <vehicle id="f.30" speed="13.709756" pos="61.448136" lane="AB_0"/>
        <vehicle id="f.31" speed="3.911135" pos="11.087250" lane="AB_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="f.18" speed="14.686896" pos="115.907494" lane="BC_0"/>
        <vehicle id="f.19" speed="16.822013" pos="87.283547" lane="BC_0"/>
        <vehicle id="f.20" speed="15.398488" pos="58.367045" lane="BC_0"/>
        <vehicle id="f.21" speed="12.999696" pos="25.685841" lane="BC_0"/>
        <vehicle id="f.22" speed="11.112114" pos="3.658061" lane="BC_0"/>
        <vehicle id="f.23" speed="7.690335" pos="382.600552" lane="AB_0"/>
        <vehicle id="f.24" speed="5.611973" pos="366.717877" lane="AB_0"/>
        <vehicle id="f.25" speed="4.011821" pos="353.144410" lane="AB_0"/>
        <vehicle id="f.26" speed="2.817684" pos="341.122778" lane="AB_0"/>
        <vehicle id="f.27" speed="14.963794" pos="303.338388" lane="AB_0"/>
        <vehicle id="f.28" speed="17.895265" pos="252.216650" lane="AB_0"/>
        <vehicle id="f.29" speed="15.218985" pos="138.725485" lane="AB_0"/>
        <vehicle id="f.30" speed="15.501854" pos="76.949991" lane="AB_0"/>
        <vehicle id="f.31" speed="6.081700" pos="17.168950" lane="AB_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="f.18" speed="14.600407" pos="130.507901" lane="BC_0"/>
        <vehicle id="f.19" speed="15.464978" pos="102.748525" lane="BC_0"/>
        <vehicle id="f.20" speed="16.207870" pos="74.574915" lane="BC_0"/>
        <vehicle id="f.21" speed="14.314189" pos="40.000030" lane="BC_0"/>
        <vehicle id="f.22" speed="12.638260" pos="16.296322" lane="BC_0"/>
        <vehicle id="f.23" speed="9.819058" pos="392.419610" lane="AB_0"/>
        <vehicle id="f.24" speed="7.457877" pos="374.175755" lane="AB_0"/>
        <vehicle id="f.25" speed="5.364844" pos="358.509253" lane="AB_0"/>
        <vehicle id="f.26" speed="3.864697" pos="344.987475" lane="AB_0"/>
        <vehicle id="f.27" speed="14.098963" pos="317.437350" lane="AB_0"/>
        <vehicle id="f.28" speed="18.782440" pos="270.999090" lane="AB_0"/>
        <vehicle id="f.29" speed="14.479735" pos="153.205220" lane="AB_0"/>
        <vehicle id="f.30" speed="17.592026" pos="94.542016" lane="AB_0"/>
        <vehicle id="f.31" speed="8.399283" pos="25.568233" lane="AB_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="f.18" speed="15.047245" pos="145.555146" lane="BC_0"/>
        <vehicle id="f.19" speed="15.134059" pos="117.882584" lane="BC_0"/>
        <vehicle id="f.20" speed="15.965298" pos="90.540214" lane="BC_0"/>
        <vehicle id="f.21" speed="16.358519" pos="56.358548" lane="BC_0"/>
        <vehicle id="f.22" speed="14.116527" pos="30.412848" lane="BC_0"/>
        <vehicle id="f.23" speed="11.442359" pos="3.861969" lane="BC_0"/>
        <vehicle id="f.24" speed="8.767231" pos="382.942986" lane="AB_0"/>
        <vehicle id="f.25" speed="7.021394" pos="365.530647" lane="AB_0"/>
        <vehicle id="f.26" speed="4.972847" pos="349.960322" lane="AB_0"/>
        <vehicle id="f.27" speed="11.140862" pos="328.578212" lane="AB_0"/>
        <vehicle id="f.28" speed="17.952141" pos="288.951231" lane="AB_0"/>
        <vehicle id="f.29" speed="15.007446" pos="168.212667" lane="AB_0"/>
        <vehicle id="f.30" speed="18.869756" pos="113.411772" lane="AB_0"/>
        <vehicle id="f.31" speed="10.275249" pos="35.843483" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="f.18" speed="14.909174" pos="160.464321" lane="BC_0"/>
        <vehicle id="f.19" speed="15.462982" pos="133.345566" lane="BC_0"/>
        <vehicle id="f.20" speed="15.553482" pos="106.093696" lane="BC_0"/>
        <vehicle id="f.21" speed="15.616456" pos="71.975004" lane="BC_0"/>
        <vehicle id="f.22" speed="15.981799" pos="46.394647" lane="BC_0"/>
        <vehicle id="f.23" speed="13.654742" pos="17.516711" lane="BC_0"/>
        <vehicle id="f.24" speed="10.363025" pos="393.306011" lane="AB_0"/>
        <vehicle id="f.25" speed="8.986241" pos="374.516888" lane="AB_0"/>
        <vehicle id="f.26" speed="6.947329" pos="356.907651" lane="AB_0"/>
        <vehicle id="f.27" speed="9.071928" pos="337.650140" lane="AB_0"/>
        <vehicle id="f.28" speed="15.735730" pos="304.686961" lane="AB_0"/>
        <vehicle id="f.29" speed="15.503004" pos="183.715671" lane="AB_0"/>
        <vehicle id="f.30" speed="19.099204" pos="132.510976" lane="AB_0"/>
        <vehicle id="f.31" speed="11.586564" pos="47.430046" lane="AB_0"/>
        <vehicle id="f.32" speed="1.698179" pos="6.798179" lane="AB_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="f.18" speed="15.362640" pos="175.826961" lane="BC_0"/>
        <vehicle id="f.19" speed="15.309722" pos="148.655288" lane="BC_0"/>
        <vehicle id="f.20" speed="16.135843" pos="122.229538" lane="BC_0"/>
        <vehicle id="f.21" speed="15.737947" pos="87.712951" lane="BC_0"/>
        <vehicle id="f.22" speed="15.486134" pos="61.880781" lane="BC_0"/>
        <vehicle id="f.23" speed="14.281662" pos="31.798372" lane="BC_0"/>
        <vehicle id="f.24" speed="12.722040" pos="6.028051" lane="BC_0"/>
        <vehicle id="f.25" speed="10.213127" pos="384.730015" lane="AB_0"/>
        <vehicle id="f.26" speed="8.514048" pos="365.421699" lane="AB_0"/>
        <vehicle id="f.27" speed="8.417599" pos="346.067739" lane="AB_0"/>
        <vehicle id="f.28" speed="14.066157" pos="318.753118" lane="AB_0"/>
        <vehicle id="f.29" speed="14.917986" pos="198.633657" lane="AB_0"/>
        <vehicle id="f.30" speed="19.161574" pos="151.672550" lane="AB_0"/>
        <vehicle id="f.31" speed="13.297897" pos="60.727944" lane="AB_0"/>
        <vehicle id="f.32" speed="3.161924" pos="9.960103" lane="AB_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="f.18" speed="14.391264" pos="190.218225" lane="BC_0"/>
        <vehicle id="f.19" speed="15.167857" pos="163.823145" lane="BC_0"/>
        <vehicle id="f.20" speed="16.063527" pos="138.293065" lane="BC_0"/>
        <vehicle id="f.21" speed="16.206470" pos="103.919422" lane="BC_0"/>
        <vehicle id="f.22" speed="16.119724" pos="78.000505" lane="BC_0"/>
        <vehicle id="f.23" speed="13.683726" pos="45.482099" lane="BC_0"/>
        <vehicle id="f.24" speed="12.572767" pos="18.600818" lane="BC_0"/>
        <vehicle id="f.25" speed="12.026306" pos="396.756321" lane="AB_0"/>
        <vehicle id="f.26" speed="9.592819" pos="375.014517" lane="AB_0"/>
        <vehicle id="f.27" speed="9.009752" pos="355.077491" lane="AB_0"/>
        <vehicle id="f.28" speed="11.358741" pos="330.111860" lane="AB_0"/>
        <vehicle id="f.29" speed="14.318585" pos="212.952242" lane="AB_0"/>
        <vehicle id="f.30" speed="18.377544" pos="170.050093" lane="AB_0"/>
        <vehicle id="f.31" speed="15.772895" pos="76.500839" lane="AB_0"/>
        <vehicle id="f.32" speed="4.804907" pos="14.765010" lane="AB_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="f.18" speed="14.358589" pos="204.576815" lane="BC_0"/>
        <vehicle id="f.19" speed="14.844308" pos="178.667453" lane="BC_0"/>
        <vehicle id="f.20" speed="15.279899" pos="153.572964" lane="BC_0"/>
        <vehicle id="f.21" speed="15.949702" pos="119.869124" lane="BC_0"/>
        <vehicle id="f.22" speed="15.252726" pos="93.253231" lane="BC_0"/>
        <vehicle id="f.23" speed="14.239197" pos="59.721295" lane="BC_0"/>
        <vehicle id="f.24" speed="13.260254" pos="31.861072" lane="BC_0"/>
        <vehicle id="f.25" speed="12.863367" pos="9.619688" lane="BC_0"/>
        <vehicle id="f.26" speed="11.010853" pos="386.025370" lane="AB_0"/>
        <vehicle id="f.27" speed="10.028092" pos="365.105583" lane="AB_0"/>
        <vehicle id="f.28" speed="11.789671" pos="341.901530" lane="AB_0"/>
        <vehicle id="f.29" speed="15.299964" pos="228.252205" lane="AB_0"/>
        <vehicle id="f.30" speed="18.741941" pos="188.792035" lane="AB_0"/>
        <vehicle id="f.31" speed="18.272699" pos="94.773537" lane="AB_0"/>
        <vehicle id="f.32" speed="6.959235" pos="21.724245" lane="AB_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="f.18" speed="15.445915" pos="220.022730" lane="BC_0"/>
        <vehicle id="f.19" speed="14.439353" pos="193.106806" lane="BC_0"/>
        <vehicle id="f.20" speed="15.105665" pos="168.678630" lane="BC_0"/>
        <vehicle id="f.21" speed="16.723539" pos="136.592663" lane="BC_0"/>
        <vehicle id="f.22" speed="15.839269" pos="109.092500" lane="BC_0"/>
        <vehicle id="f.23" speed="14.399374" pos="74.120670" lane="BC_0"/>
        <vehicle id="f.24" speed="12.680242" pos="44.541314" lane="BC_0"/>
        <vehicle id="f.25" speed="12.968014" pos="22.587702" lane="BC_0"/>
        <vehicle id="f.26" speed="12.865770" pos="398.891140" lane="AB_0"/>
        <vehicle id="f.27" speed="10.743921" pos="375.849504" lane="AB_0"/>
        <vehicle id="f.28" speed="11.108004" pos="353.009534" lane="AB_0"/>
        <vehicle id="f.29" speed="15.293589" pos="243.545795" lane="AB_0"/>
        <vehicle id="f.30" speed="18.215690" pos="207.007725" lane="AB_0"/>
        <vehicle id="f.31" speed="18.931460" pos="113.704997" lane="AB_0"/>
        <vehicle id="f.32" speed="9.544675" pos="31.268920" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="f.18" speed="14.930961" pos="234.953691" lane="BC_0"/>
        <vehicle id="f.19" speed="15.414215" pos="208.521022" lane="BC_0"/>
        <vehicle id="f.20" speed="15.002587" pos="183.681216" lane="BC_0"/>
        <vehicle id="f.21" speed="16.827047" pos="153.419710" lane="BC_0"/>
        <vehicle id="f.22" speed="16.002690" pos="125.095190" lane="BC_0"/>
        <vehicle id="f.23" speed="14.576927" pos="88.697597" lane="BC_0"/>
        <vehicle id="f.24" speed="13.533402" pos="58.074717" lane="BC_0"/>
        <vehicle id="f.25" speed="12.418816" pos="35.006518" lane="BC_0"/>
        <vehicle id="f.26" speed="13.390605" pos="12.281745" lane="BC_0"/>
        <vehicle id="f.27" speed="12.769973" pos="388.619478" lane="AB_0"/>
        <vehicle id="f.28" speed="11.157432" pos="364.166967" lane="AB_0"/>
        <vehicle id="f.29" speed="14.337176" pos="257.882971" lane="AB_0"/>
        <vehicle id="f.30" speed="18.013206" pos="225.020931" lane="AB_0"/>
        <vehicle id="f.31" speed="18.442290" pos="132.147287" lane="AB_0"/>
        <vehicle id="f.32" speed="11.500971" pos="42.769891" lane="AB_0"/>
        <vehicle id="f.33" speed="1.368588" pos="6.468588" lane="AB_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="f.18" speed="15.513664" pos="250.467354" lane="BC_0"/>
        <vehicle id="f.19" speed="14.928987" pos="223.450008" lane="BC_0"/>
        <vehicle id="f.20" speed="14.874437" pos="198.555653" lane="BC_0"/>
        <vehicle id="f.21" speed="16.307813" pos="169.727524" lane="BC_0"/>
        <vehicle id="f.22" speed="15.321432" pos="140.416621" lane="BC_0"/>
        <vehicle id="f.23" speed="14.421212" pos="103.118809" lane="BC_0"/>
        <vehicle id="f.24" speed="13.716755" pos="71.791471" lane="BC_0"/>
        <vehicle id="f.25" speed="12.925256" pos="47.931773" lane="BC_0"/>
        <vehicle id="f.26" speed="13.309383" pos="25.591128" lane="BC_0"/>
        <vehicle id="f.27" speed="13.355705" pos="1.975182" lane="BC_0"/>
        <vehicle id="f.28" speed="12.884608" pos="377.051574" lane="AB_0"/>
        <vehicle id="f.29" speed="15.178271" pos="273.061242" lane="AB_0"/>
        <vehicle id="f.30" speed="16.458133" pos="241.479064" lane="AB_0"/>
        <vehicle id="f.31" speed="18.670298" pos="150.817585" lane="AB_0"/>
        <vehicle id="f.32" speed="12.919239" pos="55.689130" lane="AB_0"/>
        <vehicle id="f.33" speed="3.205850" pos="9.674438" lane="AB_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="f.18" speed="14.440044" pos="264.907398" lane="BC_0"/>
        <vehicle id="f.19" speed="15.853144" pos="239.303152" lane="BC_0"/>
        <vehicle id="f.20" speed="15.242655" pos="213.798309" lane="BC_0"/>
        <vehicle id="f.21" speed="15.189856" pos="184.917380" lane="BC_0"/>
        <vehicle id="f.22" speed="16.214889" pos="156.631510" lane="BC_0"/>
        <vehicle id="f.23" speed="13.920533" pos="117.039342" lane="BC_0"/>
        <vehicle id="f.24" speed="13.161318" pos="84.952789" lane="BC_0"/>
        <vehicle id="f.25" speed="13.116586" pos="61.048359" lane="BC_0"/>
        <vehicle id="f.26" speed="12.780893" pos="38.372021" lane="BC_0"/>
        <vehicle id="f.27" speed="12.798869" pos="14.774052" lane="BC_0"/>
        <vehicle id="f.28" speed="13.251872" pos="390.303447" lane="AB_0"/>
        <vehicle id="f.29" speed="15.208166" pos="288.269408" lane="AB_0"/>
        <vehicle id="f.30" speed="17.190649" pos="258.669714" lane="AB_0"/>
        <vehicle id="f.31" speed="17.982275" pos="168.799860" lane="AB_0"/>
        <vehicle id="f.32" speed="14.633426" pos="70.322556" lane="AB_0"/>
        <vehicle id="f.33" speed="5.290532" pos="14.964970" lane="AB_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="f.18" speed="15.254425" pos="280.161824" lane="BC_0"/>
        <vehicle id="f.19" speed="14.395510" pos="253.698662" lane="BC_0"/>
        <vehicle id="f.20" speed="15.907885" pos="229.706193" lane="BC_0"/>
        <vehicle id="f.21" speed="15.771607" pos="200.688987" lane="BC_0"/>
        <vehicle id="f.22" speed="15.103359" pos="171.734869" lane="BC_0"/>
        <vehicle id="f.23" speed="14.773275" pos="131.812617" lane="BC_0"/>
        <vehicle id="f.24" speed="12.653496" pos="97.606285" lane="BC_0"/>
        <vehicle id="f.25" speed="13.927300" pos="74.975660" lane="BC_0"/>
        <vehicle id="f.26" speed="13.291039" pos="51.663060" lane="BC_0"/>
        <vehicle id="f.27" speed="13.293717" pos="28.067769" lane="BC_0"/>
        <vehicle id="f.28" speed="13.123374" pos="3.426820" lane="BC_0"/>
        <vehicle id="f.29" speed="15.076135" pos="303.345543" lane="AB_0"/>
        <vehicle id="f.30" speed="16.121490" pos="274.791203" lane="AB_0"/>
        <vehicle id="f.31" speed="18.479808" pos="187.279667" lane="AB_0"/>
        <vehicle id="f.32" speed="16.234971" pos="86.557527" lane="AB_0"/>
        <vehicle id="f.33" speed="7.386063" pos="22.351033" lane="AB_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="f.18" speed="15.596154" pos="295.757978" lane="BC_0"/>
        <vehicle id="f.19" speed="15.081743" pos="268.780405" lane="BC_0"/>
        <vehicle id="f.20" speed="13.647458" pos="243.353651" lane="BC_0"/>
        <vehicle id="f.21" speed="15.967836" pos="216.656824" lane="BC_0"/>
        <vehicle id="f.22" speed="15.560815" pos="187.295683" lane="BC_0"/>
        <vehicle id="f.23" speed="14.527663" pos="146.340280" lane="BC_0"/>
        <vehicle id="f.24" speed="12.892561" pos="110.498846" lane="BC_0"/>
        <vehicle id="f.25" speed="12.334480" pos="87.310140" lane="BC_0"/>
        <vehicle id="f.26" speed="13.991278" pos="65.654337" lane="BC_0"/>
        <vehicle id="f.27" speed="12.923996" pos="40.991765" lane="BC_0"/>
        <vehicle id="f.28" speed="14.074499" pos="17.501319" lane="BC_0"/>
        <vehicle id="f.29" speed="14.383456" pos="317.728999" lane="AB_0"/>
        <vehicle id="f.30" speed="15.925493" pos="290.716696" lane="AB_0"/>
        <vehicle id="f.31" speed="19.188443" pos="206.468110" lane="AB_0"/>
        <vehicle id="f.32" speed="16.582663" pos="103.140190" lane="AB_0"/>
        <vehicle id="f.33" speed="9.846589" pos="32.197621" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="f.18" speed="14.809686" pos="10.567664" lane="CD_0"/>
        <vehicle id="f.19" speed="15.697998" pos="284.478403" lane="BC_0"/>
        <vehicle id="f.20" speed="15.553069" pos="258.906720" lane="BC_0"/>
        <vehicle id="f.21" speed="14.525606" pos="231.182430" lane="BC_0"/>
        <vehicle id="f.22" speed="15.518603" pos="202.814286" lane="BC_0"/>
        <vehicle id="f.23" speed="14.407579" pos="160.747859" lane="BC_0"/>
        <vehicle id="f.24" speed="12.985049" pos="123.483895" lane="BC_0"/>
        <vehicle id="f.25" speed="13.062403" pos="100.372543" lane="BC_0"/>
        <vehicle id="f.26" speed="12.448672" pos="78.103009" lane="BC_0"/>
        <vehicle id="f.27" speed="14.484401" pos="55.476166" lane="BC_0"/>
        <vehicle id="f.28" speed="12.982652" pos="30.483971" lane="BC_0"/>
        <vehicle id="f.29" speed="14.655105" pos="332.384104" lane="AB_0"/>
        <vehicle id="f.30" speed="15.538235" pos="306.254931" lane="AB_0"/>
        <vehicle id="f.31" speed="19.026763" pos="225.494872" lane="AB_0"/>
        <vehicle id="f.32" speed="15.796571" pos="118.936761" lane="AB_0"/>
        <vehicle id="f.33" speed="11.837241" pos="44.034863" lane="AB_0"/>
        <vehicle id="f.34" speed="1.790534" pos="6.890534" lane="AB_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="f.18" speed="14.866463" pos="25.434127" lane="CD_0"/>
        <vehicle id="f.19" speed="15.265261" pos="299.743664" lane="BC_0"/>
        <vehicle id="f.20" speed="16.087423" pos="274.994143" lane="BC_0"/>
        <vehicle id="f.21" speed="16.343365" pos="247.525794" lane="BC_0"/>
        <vehicle id="f.22" speed="14.999629" pos="217.813915" lane="BC_0"/>
        <vehicle id="f.23" speed="14.338032" pos="175.085892" lane="BC_0"/>
        <vehicle id="f.24" speed="13.723438" pos="137.207333" lane="BC_0"/>
        <vehicle id="f.25" speed="13.616665" pos="113.989208" lane="BC_0"/>
        <vehicle id="f.26" speed="12.985795" pos="91.088804" lane="BC_0"/>
        <vehicle id="f.27" speed="12.790831" pos="68.266997" lane="BC_0"/>
        <vehicle id="f.28" speed="14.652370" pos="45.136341" lane="BC_0"/>
        <vehicle id="f.29" speed="14.863588" pos="347.247692" lane="AB_0"/>
        <vehicle id="f.30" speed="14.453068" pos="320.707999" lane="AB_0"/>
        <vehicle id="f.31" speed="18.782788" pos="244.277661" lane="AB_0"/>
        <vehicle id="f.32" speed="16.536257" pos="135.473018" lane="AB_0"/>
        <vehicle id="f.33" speed="14.063875" pos="58.098737" lane="AB_0"/>
        <vehicle id="f.34" speed="3.922857" pos="10.813391" lane="AB_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="f.18" speed="15.575221" pos="41.009348" lane="CD_0"/>
        <vehicle id="f.19" speed="15.511205" pos="15.254870" lane="CD_0"/>
        <vehicle id="f.20" speed="15.532182" pos="290.526325" lane="BC_0"/>
        <vehicle id="f.21" speed="16.223292" pos="263.749086" lane="BC_0"/>
        <vehicle id="f.22" speed="16.168085" pos="233.982000" lane="BC_0"/>
        <vehicle id="f.23" speed="14.198305" pos="189.284196" lane="BC_0"/>
        <vehicle id="f.24" speed="13.083201" pos="150.290533" lane="BC_0"/>
        <vehicle id="f.25" speed="13.035530" pos="127.024738" lane="BC_0"/>
        <vehicle id="f.26" speed="13.039080" pos="104.127884" lane="BC_0"/>
        <vehicle id="f.27" speed="12.825900" pos="81.092897" lane="BC_0"/>
        <vehicle id="f.28" speed="13.180198" pos="58.316539" lane="BC_0"/>
        <vehicle id="f.29" speed="14.549932" pos="361.797624" lane="AB_0"/>
        <vehicle id="f.30" speed="15.286662" pos="335.994660" lane="AB_0"/>
        <vehicle id="f.31" speed="18.440211" pos="262.717872" lane="AB_0"/>
        <vehicle id="f.32" speed="15.683218" pos="151.156236" lane="AB_0"/>
        <vehicle id="f.33" speed="16.184531" pos="74.283268" lane="AB_0"/>
        <vehicle id="f.34" speed="6.426845" pos="17.240236" lane="AB_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="f.18" speed="15.174239" pos="56.183587" lane="CD_0"/>
        <vehicle id="f.19" speed="15.494603" pos="30.749472" lane="CD_0"/>
        <vehicle id="f.20" speed="15.399844" pos="5.926169" lane="CD_0"/>
        <vehicle id="f.21" speed="16.338935" pos="280.088021" lane="BC_0"/>
        <vehicle id="f.22" speed="16.037819" pos="250.019819" lane="BC_0"/>
        <vehicle id="f.23" speed="14.600074" pos="203.884270" lane="BC_0"/>
        <vehicle id="f.24" speed="13.368129" pos="163.658663" lane="BC_0"/>
        <vehicle id="f.25" speed="12.843552" pos="139.868289" lane="BC_0"/>
        <vehicle id="f.26" speed="12.457810" pos="116.585694" lane="BC_0"/>
        <vehicle id="f.27" speed="13.637587" pos="94.730484" lane="BC_0"/>
        <vehicle id="f.28" speed="13.401425" pos="71.717964" lane="BC_0"/>
        <vehicle id="f.29" speed="15.485901" pos="377.283525" lane="AB_0"/>
        <vehicle id="f.30" speed="15.475982" pos="351.470643" lane="AB_0"/>
        <vehicle id="f.31" speed="18.401103" pos="281.118975" lane="AB_0"/>
        <vehicle id="f.32" speed="16.028436" pos="167.184672" lane="AB_0"/>
        <vehicle id="f.33" speed="17.633425" pos="91.916693" lane="AB_0"/>
        <vehicle id="f.34" speed="7.850772" pos="25.091008" lane="AB_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="f.18" speed="15.200334" pos="71.383921" lane="CD_0"/>
        <vehicle id="f.19" speed="15.278300" pos="46.027772" lane="CD_0"/>
        <vehicle id="f.20" speed="14.732521" pos="20.658690" lane="CD_0"/>
        <vehicle id="f.21" speed="15.908906" pos="295.996927" lane="BC_0"/>
        <vehicle id="f.22" speed="15.242596" pos="265.262416" lane="BC_0"/>
        <vehicle id="f.23" speed="14.729377" pos="218.613647" lane="BC_0"/>
        <vehicle id="f.24" speed="12.584114" pos="176.242777" lane="BC_0"/>
        <vehicle id="f.25" speed="13.651436" pos="153.519725" lane="BC_0"/>
        <vehicle id="f.26" speed="12.451165" pos="129.036859" lane="BC_0"/>
        <vehicle id="f.27" speed="12.520891" pos="107.251375" lane="BC_0"/>
        <vehicle id="f.28" speed="13.566198" pos="85.284162" lane="BC_0"/>
        <vehicle id="f.29" speed="14.497842" pos="391.781367" lane="AB_0"/>
        <vehicle id="f.30" speed="15.600861" pos="367.071503" lane="AB_0"/>
        <vehicle id="f.31" speed="18.589960" pos="299.708935" lane="AB_0"/>
        <vehicle id="f.32" speed="15.592782" pos="182.777454" lane="AB_0"/>
        <vehicle id="f.33" speed="18.567573" pos="110.484266" lane="AB_0"/>
        <vehicle id="f.34" speed="9.416642" pos="34.507650" lane="AB_0"/>
        <vehicle id="f.35" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="f.18" speed="14.587305" pos="85.971226" lane="CD_0"/>
        <vehicle id="f.19" speed="15.039776" pos="61.067548" lane="CD_0"/>
        <vehicle id="f.20" speed="15.553585" pos="36.212275" lane="CD_0"/>
        <vehicle id="f.21" speed="14.322413" pos="10.319340" lane="CD_0"/>
        <vehicle id="f.22" speed="16.206028" pos="281.468444" lane="BC_0"/>
        <vehicle id="f.23" speed="14.391857" pos="233.005505" lane="BC_0"/>
        <vehicle id="f.24" speed="13.392016" pos="189.634793" lane="BC_0"/>
        <vehicle id="f.25" speed="12.653865" pos="166.173590" lane="BC_0"/>
        <vehicle id="f.26" speed="13.924484" pos="142.961343" lane="BC_0"/>
        <vehicle id="f.27" speed="12.930746" pos="120.182120" lane="BC_0"/>
        <vehicle id="f.28" speed="13.058188" pos="98.342350" lane="BC_0"/>
        <vehicle id="f.29" speed="15.030356" pos="6.811724" lane="BC_0"/>
        <vehicle id="f.30" speed="14.970406" pos="382.041909" lane="AB_0"/>
        <vehicle id="f.31" speed="19.119497" pos="318.828433" lane="AB_0"/>
        <vehicle id="f.32" speed="15.840926" pos="198.618380" lane="AB_0"/>
        <vehicle id="f.33" speed="18.284350" pos="128.768616" lane="AB_0"/>
        <vehicle id="f.34" speed="11.363757" pos="45.871408" lane="AB_0"/>
        <vehicle id="f.35" speed="1.819435" pos="6.919435" lane="AB_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="f.18" speed="15.290354" pos="101.261579" lane="CD_0"/>
        <vehicle id="f.19" speed="14.500703" pos="75.568251" lane="CD_0"/>
        <vehicle id="f.20" speed="14.774942" pos="50.987218" lane="CD_0"/>
        <vehicle id="f.21" speed="15.841931" pos="26.161271" lane="CD_0"/>
        <vehicle id="f.22" speed="15.892370" pos="297.360813" lane="BC_0"/>
        <vehicle id="f.23" speed="14.241638" pos="247.247142" lane="BC_0"/>
        <vehicle id="f.24" speed="13.020601" pos="202.655394" lane="BC_0"/>
        <vehicle id="f.25" speed="13.031073" pos="179.204663" lane="BC_0"/>
        <vehicle id="f.26" speed="12.725043" pos="155.686386" lane="BC_0"/>
        <vehicle id="f.27" speed="13.734792" pos="133.916912" lane="BC_0"/>
        <vehicle id="f.28" speed="13.249291" pos="111.591641" lane="BC_0"/>
        <vehicle id="f.29" speed="14.872419" pos="21.684142" lane="BC_0"/>
        <vehicle id="f.30" speed="15.494578" pos="397.536487" lane="AB_0"/>
        <vehicle id="f.31" speed="19.090290" pos="337.918722" lane="AB_0"/>
        <vehicle id="f.32" speed="16.496293" pos="215.114674" lane="AB_0"/>
        <vehicle id="f.33" speed="19.410315" pos="148.178931" lane="AB_0"/>
        <vehicle id="f.34" speed="13.301529" pos="59.172937" lane="AB_0"/>
        <vehicle id="f.35" speed="3.475150" pos="10.394584" lane="AB_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="f.18" speed="15.212308" pos="116.473887" lane="CD_0"/>
        <vehicle id="f.19" speed="15.853375" pos="91.421626" lane="CD_0"/>
        <vehicle id="f.20" speed="15.035382" pos="66.022600" lane="CD_0"/>
        <vehicle id="f.21" speed="15.203066" pos="41.364337" lane="CD_0"/>
        <vehicle id="f.22" speed="15.353627" pos="12.714440" lane="CD_0"/>
        <vehicle id="f.23" speed="14.295979" pos="261.543122" lane="BC_0"/>
        <vehicle id="f.24" speed="13.204590" pos="215.859984" lane="BC_0"/>
        <vehicle id="f.25" speed="13.101075" pos="192.305738" lane="BC_0"/>
        <vehicle id="f.26" speed="13.536508" pos="169.222894" lane="BC_0"/>
        <vehicle id="f.27" speed="13.004935" pos="146.921848" lane="BC_0"/>
        <vehicle id="f.28" speed="13.460745" pos="125.052386" lane="BC_0"/>
        <vehicle id="f.29" speed="15.241686" pos="36.925829" lane="BC_0"/>
        <vehicle id="f.30" speed="14.610305" pos="12.146792" lane="BC_0"/>
        <vehicle id="f.31" speed="18.459122" pos="356.377844" lane="AB_0"/>
        <vehicle id="f.32" speed="16.042370" pos="231.157043" lane="AB_0"/>
        <vehicle id="f.33" speed="19.065290" pos="167.244221" lane="AB_0"/>
        <vehicle id="f.34" speed="15.034852" pos="74.207788" lane="AB_0"/>
        <vehicle id="f.35" speed="5.750200" pos="16.144784" lane="AB_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="f.18" speed="14.438251" pos="130.912138" lane="CD_0"/>
        <vehicle id="f.19" speed="14.855296" pos="106.276922" lane="CD_0"/>
        <vehicle id="f.20" speed="16.085745" pos="82.108345" lane="CD_0"/>
        <vehicle id="f.21" speed="15.386089" pos="56.750426" lane="CD_0"/>
        <vehicle id="f.22" speed="15.748571" pos="28.463011" lane="CD_0"/>
        <vehicle id="f.23" speed="14.054788" pos="275.597910" lane="BC_0"/>
        <vehicle id="f.24" speed="13.150025" pos="229.010009" lane="BC_0"/>
        <vehicle id="f.25" speed="13.448826" pos="205.754564" lane="BC_0"/>
        <vehicle id="f.26" speed="12.737990" pos="181.960884" lane="BC_0"/>
        <vehicle id="f.27" speed="13.349964" pos="160.271812" lane="BC_0"/>
        <vehicle id="f.28" speed="13.327669" pos="138.380055" lane="BC_0"/>
        <vehicle id="f.29" speed="15.505873" pos="52.431702" lane="BC_0"/>
        <vehicle id="f.30" speed="15.526300" pos="27.673091" lane="BC_0"/>
        <vehicle id="f.31" speed="16.845206" pos="373.223050" lane="AB_0"/>
        <vehicle id="f.32" speed="16.304190" pos="247.461234" lane="AB_0"/>
        <vehicle id="f.33" speed="19.056676" pos="186.300897" lane="AB_0"/>
        <vehicle id="f.34" speed="15.652605" pos="89.860393" lane="AB_0"/>
        <vehicle id="f.35" speed="7.960161" pos="24.104945" lane="AB_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="f.18" speed="15.136680" pos="146.048818" lane="CD_0"/>
        <vehicle id="f.19" speed="14.709711" pos="120.986634" lane="CD_0"/>
        <vehicle id="f.20" speed="15.235321" pos="97.343666" lane="CD_0"/>
        <vehicle id="f.21" speed="16.391116" pos="73.141541" lane="CD_0"/>
        <vehicle id="f.22" speed="15.113646" pos="43.576657" lane="CD_0"/>
        <vehicle id="f.23" speed="13.833217" pos="289.431126" lane="BC_0"/>
        <vehicle id="f.24" speed="13.590916" pos="242.600925" lane="BC_0"/>
        <vehicle id="f.25" speed="13.313150" pos="219.067714" lane="BC_0"/>
        <vehicle id="f.26" speed="13.436213" pos="195.397097" lane="BC_0"/>
        <vehicle id="f.27" speed="12.898076" pos="173.169888" lane="BC_0"/>
        <vehicle id="f.28" speed="13.414275" pos="151.794330" lane="BC_0"/>
        <vehicle id="f.29" speed="14.351322" pos="66.783024" lane="BC_0"/>
        <vehicle id="f.30" speed="15.668664" pos="43.341755" lane="BC_0"/>
        <vehicle id="f.31" speed="12.769305" pos="385.992355" lane="AB_0"/>
        <vehicle id="f.32" speed="16.584659" pos="264.045893" lane="AB_0"/>
        <vehicle id="f.33" speed="19.468812" pos="205.769709" lane="AB_0"/>
        <vehicle id="f.34" speed="15.883992" pos="105.744386" lane="AB_0"/>
        <vehicle id="f.35" speed="10.198788" pos="34.303733" lane="AB_0"/>
        <vehicle id="f.36" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="f.18" speed="14.494241" pos="160.543059" lane="CD_0"/>
        <vehicle id="f.19" speed="15.696368" pos="136.683001" lane="CD_0"/>
        <vehicle id="f.20" speed="14.462269" pos="111.805935" lane="CD_0"/>
        <vehicle id="f.21" speed="15.384693" pos="88.526235" lane="CD_0"/>
        <vehicle id="f.22" speed="16.010890" pos="59.587547" lane="CD_0"/>
        <vehicle id="f.23" speed="14.805790" pos="4.236916" lane="CD_0"/>
        <vehicle id="f.24" speed="13.709537" pos="256.310461" lane="BC_0"/>
        <vehicle id="f.25" speed="13.339264" pos="232.406978" lane="BC_0"/>
        <vehicle id="f.26" speed="13.891823" pos="209.288921" lane="BC_0"/>
        <vehicle id="f.27" speed="13.434500" pos="186.604388" lane="BC_0"/>
        <vehicle id="f.28" speed="12.004384" pos="163.798714" lane="BC_0"/>
        <vehicle id="f.29" speed="14.439655" pos="81.222679" lane="BC_0"/>
        <vehicle id="f.30" speed="13.877443" pos="57.219198" lane="BC_0"/>
        <vehicle id="f.31" speed="8.269305" pos="394.261660" lane="AB_0"/>
        <vehicle id="f.32" speed="15.678540" pos="279.724433" lane="AB_0"/>
        <vehicle id="f.33" speed="19.425552" pos="225.195261" lane="AB_0"/>
        <vehicle id="f.34" speed="16.513418" pos="122.257804" lane="AB_0"/>
        <vehicle id="f.35" speed="12.135275" pos="46.439009" lane="AB_0"/>
        <vehicle id="f.36" speed="1.834179" pos="6.934179" lane="AB_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="f.18" speed="14.577897" pos="175.120957" lane="CD_0"/>
        <vehicle id="f.19" speed="14.777895" pos="151.460897" lane="CD_0"/>
        <vehicle id="f.20" speed="15.942514" pos="127.748448" lane="CD_0"/>
        <vehicle id="f.21" speed="14.093043" pos="102.619277" lane="CD_0"/>
        <vehicle id="f.22" speed="14.972978" pos="74.560525" lane="CD_0"/>
        <vehicle id="f.23" speed="14.782459" pos="19.019375" lane="CD_0"/>
        <vehicle id="f.24" speed="13.167889" pos="269.478350" lane="BC_0"/>
        <vehicle id="f.25" speed="13.824894" pos="246.231873" lane="BC_0"/>
        <vehicle id="f.26" speed="13.767406" pos="223.056327" lane="BC_0"/>
        <vehicle id="f.27" speed="13.546908" pos="200.151297" lane="BC_0"/>
        <vehicle id="f.28" speed="13.844623" pos="177.643337" lane="BC_0"/>
        <vehicle id="f.29" speed="14.226844" pos="95.449523" lane="BC_0"/>
        <vehicle id="f.30" speed="13.673571" pos="70.892769" lane="BC_0"/>
        <vehicle id="f.31" speed="3.769305" pos="398.030965" lane="AB_0"/>
        <vehicle id="f.32" speed="16.353225" pos="296.077658" lane="AB_0"/>
        <vehicle id="f.33" speed="19.285346" pos="244.480607" lane="AB_0"/>
        <vehicle id="f.34" speed="16.541134" pos="138.798938" lane="AB_0"/>
        <vehicle id="f.35" speed="14.380306" pos="60.819314" lane="AB_0"/>
        <vehicle id="f.36" speed="3.602804" pos="10.536983" lane="AB_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="f.18" speed="14.365252" pos="189.486209" lane="CD_0"/>
        <vehicle id="f.19" speed="14.932097" pos="166.392993" lane="CD_0"/>
        <vehicle id="f.20" speed="15.059839" pos="142.808287" lane="CD_0"/>
        <vehicle id="f.21" speed="16.149606" pos="118.768883" lane="CD_0"/>
        <vehicle id="f.22" speed="15.566563" pos="90.127088" lane="CD_0"/>
        <vehicle id="f.23" speed="13.576530" pos="32.595906" lane="CD_0"/>
        <vehicle id="f.24" speed="13.473868" pos="282.952218" lane="BC_0"/>
        <vehicle id="f.25" speed="12.770029" pos="259.001902" lane="BC_0"/>
        <vehicle id="f.26" speed="13.332291" pos="236.388618" lane="BC_0"/>
        <vehicle id="f.27" speed="14.115990" pos="214.267286" lane="BC_0"/>
        <vehicle id="f.28" speed="12.842908" pos="190.486245" lane="BC_0"/>
        <vehicle id="f.29" speed="15.136450" pos="110.585973" lane="BC_0"/>
        <vehicle id="f.30" speed="13.881778" pos="84.774546" lane="BC_0"/>
        <vehicle id="f.31" speed="0.769617" pos="398.800582" lane="AB_0"/>
        <vehicle id="f.32" speed="16.591939" pos="312.669597" lane="AB_0"/>
        <vehicle id="f.33" speed="19.275241" pos="263.755848" lane="AB_0"/>
        <vehicle id="f.34" speed="15.455844" pos="154.254782" lane="AB_0"/>
        <vehicle id="f.35" speed="16.293669" pos="77.112983" lane="AB_0"/>
        <vehicle id="f.36" speed="5.858771" pos="16.395754" lane="AB_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="f.18" speed="14.831080" pos="204.317289" lane="CD_0"/>
        <vehicle id="f.19" speed="13.935026" pos="180.328019" lane="CD_0"/>
        <vehicle id="f.20" speed="14.548141" pos="157.356429" lane="CD_0"/>
        <vehicle id="f.21" speed="14.134936" pos="132.903819" lane="CD_0"/>
        <vehicle id="f.22" speed="15.421711" pos="105.548799" lane="CD_0"/>
        <vehicle id="f.23" speed="14.174950" pos="46.770856" lane="CD_0"/>
        <vehicle id="f.24" speed="13.718086" pos="296.670304" lane="BC_0"/>
        <vehicle id="f.25" speed="14.144612" pos="273.146514" lane="BC_0"/>
        <vehicle id="f.26" speed="12.817607" pos="249.206225" lane="BC_0"/>
        <vehicle id="f.27" speed="13.645906" pos="227.913192" lane="BC_0"/>
        <vehicle id="f.28" speed="14.040970" pos="204.527214" lane="BC_0"/>
        <vehicle id="f.29" speed="15.182961" pos="125.768934" lane="BC_0"/>
        <vehicle id="f.30" speed="15.393450" pos="100.167996" lane="BC_0"/>
        <vehicle id="f.31" speed="0.151860" pos="398.952442" lane="AB_0"/>
        <vehicle id="f.32" speed="16.661561" pos="329.331158" lane="AB_0"/>
        <vehicle id="f.33" speed="18.339690" pos="282.095538" lane="AB_0"/>
        <vehicle id="f.34" speed="16.281664" pos="170.536446" lane="AB_0"/>
        <vehicle id="f.35" speed="16.190315" pos="93.303298" lane="AB_0"/>
        <vehicle id="f.36" speed="8.379883" pos="24.775638" lane="AB_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="f.18" speed="14.377174" pos="218.694463" lane="CD_0"/>
        <vehicle id="f.19" speed="15.065313" pos="195.393332" lane="CD_0"/>
        <vehicle id="f.20" speed="14.056825" pos="171.413254" lane="CD_0"/>
        <vehicle id="f.21" speed="14.504966" pos="147.408785" lane="CD_0"/>
        <vehicle id="f.22" speed="14.782209" pos="120.331009" lane="CD_0"/>
        <vehicle id="f.23" speed="14.457848" pos="61.228703" lane="CD_0"/>
        <vehicle id="f.24" speed="13.062107" pos="9.732411" lane="CD_0"/>
        <vehicle id="f.25" speed="14.261076" pos="287.407591" lane="BC_0"/>
        <vehicle id="f.26" speed="13.561314" pos="262.767539" lane="BC_0"/>
        <vehicle id="f.27" speed="12.068003" pos="239.981196" lane="BC_0"/>
        <vehicle id="f.28" speed="13.285484" pos="217.812699" lane="BC_0"/>
        <vehicle id="f.29" speed="15.239713" pos="141.008647" lane="BC_0"/>
        <vehicle id="f.30" speed="15.474223" pos="115.642219" lane="BC_0"/>
        <vehicle id="f.31" speed="0.036562" pos="398.989003" lane="AB_0"/>
        <vehicle id="f.32" speed="16.674909" pos="346.006067" lane="AB_0"/>
        <vehicle id="f.33" speed="18.699730" pos="300.795269" lane="AB_0"/>
        <vehicle id="f.34" speed="15.993473" pos="186.529918" lane="AB_0"/>
        <vehicle id="f.35" speed="15.709876" pos="109.013175" lane="AB_0"/>
        <vehicle id="f.36" speed="10.235899" pos="35.011537" lane="AB_0"/>
        <vehicle id="f.37" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="f.18" speed="14.376914" pos="233.071377" lane="CD_0"/>
        <vehicle id="f.19" speed="14.078498" pos="209.471830" lane="CD_0"/>
        <vehicle id="f.20" speed="14.918457" pos="186.331711" lane="CD_0"/>
        <vehicle id="f.21" speed="13.702359" pos="161.111145" lane="CD_0"/>
        <vehicle id="f.22" speed="15.479152" pos="135.810161" lane="CD_0"/>
        <vehicle id="f.23" speed="14.612173" pos="75.840876" lane="CD_0"/>
        <vehicle id="f.24" speed="13.710637" pos="23.443048" lane="CD_0"/>
        <vehicle id="f.25" speed="13.384263" pos="0.791854" lane="CD_0"/>
        <vehicle id="f.26" speed="14.504106" pos="277.271645" lane="BC_0"/>
        <vehicle id="f.27" speed="13.135595" pos="253.116791" lane="BC_0"/>
        <vehicle id="f.28" speed="11.895778" pos="229.708477" lane="BC_0"/>
        <vehicle id="f.29" speed="15.481162" pos="156.489809" lane="BC_0"/>
        <vehicle id="f.30" speed="15.876795" pos="131.519014" lane="BC_0"/>
        <vehicle id="f.31" speed="0.008910" pos="398.997913" lane="AB_0"/>
        <vehicle id="f.32" speed="16.720098" pos="362.726165" lane="AB_0"/>
        <vehicle id="f.33" speed="19.445194" pos="320.240463" lane="AB_0"/>
        <vehicle id="f.34" speed="16.216084" pos="202.746002" lane="AB_0"/>
        <vehicle id="f.35" speed="15.928141" pos="124.941315" lane="AB_0"/>
        <vehicle id="f.36" speed="12.789361" pos="47.800897" lane="AB_0"/>
        <vehicle id="f.37" speed="1.961565" pos="7.061565" lane="AB_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="f.18" speed="15.284468" pos="248.355845" lane="CD_0"/>
        <vehicle id="f.19" speed="14.089403" pos="223.561233" lane="CD_0"/>
        <vehicle id="f.20" speed="14.442789" pos="200.774499" lane="CD_0"/>
        <vehicle id="f.21" speed="14.529393" pos="175.640538" lane="CD_0"/>
        <vehicle id="f.22" speed="13.783474" pos="149.593634" lane="CD_0"/>
        <vehicle id="f.23" speed="14.043012" pos="89.883888" lane="CD_0"/>
        <vehicle id="f.24" speed="13.465106" pos="36.908154" lane="CD_0"/>
        <vehicle id="f.25" speed="13.985329" pos="14.777182" lane="CD_0"/>
        <vehicle id="f.26" speed="13.305278" pos="290.576923" lane="BC_0"/>
        <vehicle id="f.27" speed="14.959474" pos="268.076265" lane="BC_0"/>
        <vehicle id="f.28" speed="13.820087" pos="243.528564" lane="BC_0"/>
        <vehicle id="f.29" speed="14.277100" pos="170.766909" lane="BC_0"/>
        <vehicle id="f.30" speed="14.694343" pos="146.213356" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000918" pos="398.998832" lane="AB_0"/>
        <vehicle id="f.32" speed="12.974918" pos="375.701083" lane="AB_0"/>
        <vehicle id="f.33" speed="19.375313" pos="339.615776" lane="AB_0"/>
        <vehicle id="f.34" speed="16.286291" pos="219.032293" lane="AB_0"/>
        <vehicle id="f.35" speed="16.975409" pos="141.916725" lane="AB_0"/>
        <vehicle id="f.36" speed="15.230298" pos="63.031195" lane="AB_0"/>
        <vehicle id="f.37" speed="3.435503" pos="10.497068" lane="AB_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="f.18" speed="15.532915" pos="263.888760" lane="CD_0"/>
        <vehicle id="f.19" speed="15.405704" pos="238.966937" lane="CD_0"/>
        <vehicle id="f.20" speed="13.753992" pos="214.528491" lane="CD_0"/>
        <vehicle id="f.21" speed="14.877457" pos="190.517995" lane="CD_0"/>
        <vehicle id="f.22" speed="14.532422" pos="164.126056" lane="CD_0"/>
        <vehicle id="f.23" speed="14.122527" pos="104.006415" lane="CD_0"/>
        <vehicle id="f.24" speed="13.156145" pos="50.064299" lane="CD_0"/>
        <vehicle id="f.25" speed="13.159127" pos="27.936309" lane="CD_0"/>
        <vehicle id="f.26" speed="14.232834" pos="4.809757" lane="CD_0"/>
        <vehicle id="f.27" speed="12.951980" pos="281.028245" lane="BC_0"/>
        <vehicle id="f.28" speed="14.918463" pos="258.447026" lane="BC_0"/>
        <vehicle id="f.29" speed="14.591712" pos="185.358622" lane="BC_0"/>
        <vehicle id="f.30" speed="14.714956" pos="160.928313" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000145" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="8.947303" pos="384.648386" lane="AB_0"/>
        <vehicle id="f.33" speed="16.481736" pos="356.097512" lane="AB_0"/>
        <vehicle id="f.34" speed="16.264544" pos="235.296837" lane="AB_0"/>
        <vehicle id="f.35" speed="16.445231" pos="158.361956" lane="AB_0"/>
        <vehicle id="f.36" speed="15.453355" pos="78.484550" lane="AB_0"/>
        <vehicle id="f.37" speed="5.777241" pos="16.274310" lane="AB_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="f.18" speed="14.739250" pos="278.628010" lane="CD_0"/>
        <vehicle id="f.19" speed="14.852161" pos="253.819098" lane="CD_0"/>
        <vehicle id="f.20" speed="14.657395" pos="229.185886" lane="CD_0"/>
        <vehicle id="f.21" speed="14.349791" pos="204.867785" lane="CD_0"/>
        <vehicle id="f.22" speed="15.618903" pos="179.744959" lane="CD_0"/>
        <vehicle id="f.23" speed="13.761982" pos="117.768397" lane="CD_0"/>
        <vehicle id="f.24" speed="12.667203" pos="62.731501" lane="CD_0"/>
        <vehicle id="f.25" speed="12.731282" pos="40.667591" lane="CD_0"/>
        <vehicle id="f.26" speed="13.201872" pos="18.011629" lane="CD_0"/>
        <vehicle id="f.27" speed="13.613842" pos="294.642087" lane="BC_0"/>
        <vehicle id="f.28" speed="13.162575" pos="271.609601" lane="BC_0"/>
        <vehicle id="f.29" speed="14.899824" pos="200.258446" lane="BC_0"/>
        <vehicle id="f.30" speed="14.442490" pos="175.370803" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="4.701339" pos="389.349725" lane="AB_0"/>
        <vehicle id="f.33" speed="11.981736" pos="368.079248" lane="AB_0"/>
        <vehicle id="f.34" speed="15.346639" pos="250.643476" lane="AB_0"/>
        <vehicle id="f.35" speed="16.990663" pos="175.352619" lane="AB_0"/>
        <vehicle id="f.36" speed="15.354156" pos="93.838706" lane="AB_0"/>
        <vehicle id="f.37" speed="8.341677" pos="24.615987" lane="AB_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="f.18" speed="14.453408" pos="293.081418" lane="CD_0"/>
        <vehicle id="f.19" speed="14.725640" pos="268.544737" lane="CD_0"/>
        <vehicle id="f.20" speed="14.123906" pos="243.309792" lane="CD_0"/>
        <vehicle id="f.21" speed="13.910868" pos="218.778653" lane="CD_0"/>
        <vehicle id="f.22" speed="14.736706" pos="194.481665" lane="CD_0"/>
        <vehicle id="f.23" speed="13.994041" pos="131.762438" lane="CD_0"/>
        <vehicle id="f.24" speed="13.422940" pos="76.154441" lane="CD_0"/>
        <vehicle id="f.25" speed="12.180822" pos="52.848413" lane="CD_0"/>
        <vehicle id="f.26" speed="13.364299" pos="31.375928" lane="CD_0"/>
        <vehicle id="f.27" speed="13.286105" pos="7.928192" lane="CD_0"/>
        <vehicle id="f.28" speed="13.181388" pos="284.790990" lane="BC_0"/>
        <vehicle id="f.29" speed="14.345920" pos="214.604366" lane="BC_0"/>
        <vehicle id="f.30" speed="14.765494" pos="190.136296" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="1.383859" pos="390.733584" lane="AB_0"/>
        <vehicle id="f.33" speed="8.206372" pos="376.285620" lane="AB_0"/>
        <vehicle id="f.34" speed="15.872644" pos="266.516120" lane="AB_0"/>
        <vehicle id="f.35" speed="16.224736" pos="191.577355" lane="AB_0"/>
        <vehicle id="f.36" speed="15.396712" pos="109.235418" lane="AB_0"/>
        <vehicle id="f.37" speed="10.785133" pos="35.401119" lane="AB_0"/>
        <vehicle id="f.38" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="f.19" speed="14.719478" pos="283.264215" lane="CD_0"/>
        <vehicle id="f.20" speed="14.981508" pos="258.291299" lane="CD_0"/>
        <vehicle id="f.21" speed="14.296569" pos="233.075223" lane="CD_0"/>
        <vehicle id="f.22" speed="13.624710" pos="208.106375" lane="CD_0"/>
        <vehicle id="f.23" speed="14.272547" pos="146.034984" lane="CD_0"/>
        <vehicle id="f.24" speed="12.537061" pos="88.691502" lane="CD_0"/>
        <vehicle id="f.25" speed="13.622496" pos="66.470909" lane="CD_0"/>
        <vehicle id="f.26" speed="12.214792" pos="43.590721" lane="CD_0"/>
        <vehicle id="f.27" speed="13.737354" pos="21.665546" lane="CD_0"/>
        <vehicle id="f.28" speed="13.014531" pos="297.805521" lane="BC_0"/>
        <vehicle id="f.29" speed="14.930182" pos="229.534548" lane="BC_0"/>
        <vehicle id="f.30" speed="15.000384" pos="205.136680" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.400331" pos="391.133915" lane="AB_0"/>
        <vehicle id="f.33" speed="5.352161" pos="381.637781" lane="AB_0"/>
        <vehicle id="f.34" speed="15.791513" pos="282.307632" lane="AB_0"/>
        <vehicle id="f.35" speed="15.776553" pos="207.353908" lane="AB_0"/>
        <vehicle id="f.36" speed="15.972883" pos="125.208301" lane="AB_0"/>
        <vehicle id="f.37" speed="12.490756" pos="47.891876" lane="AB_0"/>
        <vehicle id="f.38" speed="1.303904" pos="6.403904" lane="AB_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="f.19" speed="16.579975" pos="299.844190" lane="CD_0"/>
        <vehicle id="f.20" speed="15.270881" pos="273.562180" lane="CD_0"/>
        <vehicle id="f.21" speed="14.811903" pos="247.887126" lane="CD_0"/>
        <vehicle id="f.22" speed="15.018457" pos="223.124832" lane="CD_0"/>
        <vehicle id="f.23" speed="14.390008" pos="160.424992" lane="CD_0"/>
        <vehicle id="f.24" speed="12.962545" pos="101.654047" lane="CD_0"/>
        <vehicle id="f.25" speed="12.110223" pos="78.581133" lane="CD_0"/>
        <vehicle id="f.26" speed="13.137973" pos="56.728694" lane="CD_0"/>
        <vehicle id="f.27" speed="11.822623" pos="33.488169" lane="CD_0"/>
        <vehicle id="f.28" speed="13.401855" pos="11.207376" lane="CD_0"/>
        <vehicle id="f.29" speed="15.207378" pos="244.741926" lane="BC_0"/>
        <vehicle id="f.30" speed="14.830402" pos="219.967082" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.255898" pos="391.389813" lane="AB_0"/>
        <vehicle id="f.33" speed="1.788102" pos="383.425883" lane="AB_0"/>
        <vehicle id="f.34" speed="15.982616" pos="298.290249" lane="AB_0"/>
        <vehicle id="f.35" speed="16.713921" pos="224.067829" lane="AB_0"/>
        <vehicle id="f.36" speed="15.576308" pos="140.784609" lane="AB_0"/>
        <vehicle id="f.37" speed="13.963357" pos="61.855233" lane="AB_0"/>
        <vehicle id="f.38" speed="3.062888" pos="9.466792" lane="AB_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="f.20" speed="16.805264" pos="290.367444" lane="CD_0"/>
        <vehicle id="f.21" speed="14.897157" pos="262.784283" lane="CD_0"/>
        <vehicle id="f.22" speed="14.429856" pos="237.554688" lane="CD_0"/>
        <vehicle id="f.23" speed="14.682500" pos="175.107492" lane="CD_0"/>
        <vehicle id="f.24" speed="12.600640" pos="114.254686" lane="CD_0"/>
        <vehicle id="f.25" speed="12.991254" pos="91.572387" lane="CD_0"/>
        <vehicle id="f.26" speed="11.640705" pos="68.369399" lane="CD_0"/>
        <vehicle id="f.27" speed="13.327726" pos="46.815895" lane="CD_0"/>
        <vehicle id="f.28" speed="12.490955" pos="23.698330" lane="CD_0"/>
        <vehicle id="f.29" speed="15.454348" pos="260.196274" lane="BC_0"/>
        <vehicle id="f.30" speed="15.049824" pos="235.016906" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.084382" pos="391.474195" lane="AB_0"/>
        <vehicle id="f.33" speed="0.293943" pos="383.719826" lane="AB_0"/>
        <vehicle id="f.34" speed="16.202788" pos="314.493037" lane="AB_0"/>
        <vehicle id="f.35" speed="15.839762" pos="239.907592" lane="AB_0"/>
        <vehicle id="f.36" speed="15.859921" pos="156.644530" lane="AB_0"/>
        <vehicle id="f.37" speed="16.152229" pos="78.007462" lane="AB_0"/>
        <vehicle id="f.38" speed="4.907114" pos="14.373906" lane="AB_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="f.21" speed="15.547505" pos="278.331788" lane="CD_0"/>
        <vehicle id="f.22" speed="15.434458" pos="252.989146" lane="CD_0"/>
        <vehicle id="f.23" speed="14.739319" pos="189.846811" lane="CD_0"/>
        <vehicle id="f.24" speed="12.906022" pos="127.160708" lane="CD_0"/>
        <vehicle id="f.25" speed="12.486716" pos="104.059103" lane="CD_0"/>
        <vehicle id="f.26" speed="12.972295" pos="81.341695" lane="CD_0"/>
        <vehicle id="f.27" speed="11.560128" pos="58.376023" lane="CD_0"/>
        <vehicle id="f.28" speed="13.230038" pos="36.928369" lane="CD_0"/>
        <vehicle id="f.29" speed="15.401540" pos="275.597814" lane="BC_0"/>
        <vehicle id="f.30" speed="14.738479" pos="249.755386" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.021851" pos="391.496046" lane="AB_0"/>
        <vehicle id="f.33" speed="0.135766" pos="383.855592" lane="AB_0"/>
        <vehicle id="f.34" speed="16.266379" pos="330.759415" lane="AB_0"/>
        <vehicle id="f.35" speed="16.287387" pos="256.194979" lane="AB_0"/>
        <vehicle id="f.36" speed="15.181260" pos="171.825790" lane="AB_0"/>
        <vehicle id="f.37" speed="17.518956" pos="95.526419" lane="AB_0"/>
        <vehicle id="f.38" speed="7.155879" pos="21.529786" lane="AB_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="f.21" speed="16.424211" pos="294.755999" lane="CD_0"/>
        <vehicle id="f.22" speed="14.961251" pos="267.950397" lane="CD_0"/>
        <vehicle id="f.23" speed="13.955333" pos="203.802144" lane="CD_0"/>
        <vehicle id="f.24" speed="13.066653" pos="140.227361" lane="CD_0"/>
        <vehicle id="f.25" speed="12.697778" pos="116.756881" lane="CD_0"/>
        <vehicle id="f.26" speed="13.103240" pos="94.444935" lane="CD_0"/>
        <vehicle id="f.27" speed="12.852947" pos="71.228970" lane="CD_0"/>
        <vehicle id="f.28" speed="11.309711" pos="48.238080" lane="CD_0"/>
        <vehicle id="f.29" speed="14.843216" pos="290.441030" lane="BC_0"/>
        <vehicle id="f.30" speed="15.908898" pos="265.664284" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.001222" pos="391.497268" lane="AB_0"/>
        <vehicle id="f.33" speed="0.094668" pos="383.950261" lane="AB_0"/>
        <vehicle id="f.34" speed="15.863884" pos="346.623299" lane="AB_0"/>
        <vehicle id="f.35" speed="15.716896" pos="271.911875" lane="AB_0"/>
        <vehicle id="f.36" speed="15.809458" pos="187.635248" lane="AB_0"/>
        <vehicle id="f.37" speed="19.493407" pos="115.019826" lane="AB_0"/>
        <vehicle id="f.38" speed="9.502502" pos="31.032288" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="f.22" speed="15.749644" pos="283.700041" lane="CD_0"/>
        <vehicle id="f.23" speed="14.300267" pos="218.102411" lane="CD_0"/>
        <vehicle id="f.24" speed="13.045296" pos="153.272657" lane="CD_0"/>
        <vehicle id="f.25" speed="13.530819" pos="130.287700" lane="CD_0"/>
        <vehicle id="f.26" speed="13.241921" pos="107.686856" lane="CD_0"/>
        <vehicle id="f.27" speed="12.765048" pos="83.994018" lane="CD_0"/>
        <vehicle id="f.28" speed="12.910752" pos="61.148831" lane="CD_0"/>
        <vehicle id="f.29" speed="14.976768" pos="5.417799" lane="CD_0"/>
        <vehicle id="f.30" speed="15.354498" pos="281.018782" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000365" pos="391.497633" lane="AB_0"/>
        <vehicle id="f.33" speed="0.042371" pos="383.992631" lane="AB_0"/>
        <vehicle id="f.34" speed="14.161726" pos="360.785025" lane="AB_0"/>
        <vehicle id="f.35" speed="16.690463" pos="288.602338" lane="AB_0"/>
        <vehicle id="f.36" speed="15.719911" pos="203.355160" lane="AB_0"/>
        <vehicle id="f.37" speed="19.322625" pos="134.342451" lane="AB_0"/>
        <vehicle id="f.38" speed="11.055017" pos="42.087305" lane="AB_0"/>
        <vehicle id="f.39" speed="1.854525" pos="6.954525" lane="AB_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="f.22" speed="15.271046" pos="298.971087" lane="CD_0"/>
        <vehicle id="f.23" speed="14.762907" pos="232.865318" lane="CD_0"/>
        <vehicle id="f.24" speed="13.728136" pos="167.000793" lane="CD_0"/>
        <vehicle id="f.25" speed="13.281524" pos="143.569224" lane="CD_0"/>
        <vehicle id="f.26" speed="13.262023" pos="120.948879" lane="CD_0"/>
        <vehicle id="f.27" speed="12.794913" pos="96.788931" lane="CD_0"/>
        <vehicle id="f.28" speed="13.157368" pos="74.306199" lane="CD_0"/>
        <vehicle id="f.29" speed="14.902857" pos="20.320656" lane="CD_0"/>
        <vehicle id="f.30" speed="14.302728" pos="295.321510" lane="BC_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000195" pos="391.497828" lane="AB_0"/>
        <vehicle id="f.33" speed="0.003712" pos="383.996343" lane="AB_0"/>
        <vehicle id="f.34" speed="9.697608" pos="370.482633" lane="AB_0"/>
        <vehicle id="f.35" speed="16.948615" pos="305.550953" lane="AB_0"/>
        <vehicle id="f.36" speed="15.667282" pos="219.022441" lane="AB_0"/>
        <vehicle id="f.37" speed="19.069831" pos="153.412282" lane="AB_0"/>
        <vehicle id="f.38" speed="13.578450" pos="55.665756" lane="AB_0"/>
        <vehicle id="f.39" speed="3.828281" pos="10.782806" lane="AB_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="f.23" speed="14.041372" pos="246.906691" lane="CD_0"/>
        <vehicle id="f.24" speed="13.638749" pos="180.639542" lane="CD_0"/>
        <vehicle id="f.25" speed="13.978163" pos="157.547388" lane="CD_0"/>
        <vehicle id="f.26" speed="12.838077" pos="133.786957" lane="CD_0"/>
        <vehicle id="f.27" speed="13.459253" pos="110.248184" lane="CD_0"/>
        <vehicle id="f.28" speed="12.552903" pos="86.859102" lane="CD_0"/>
        <vehicle id="f.29" speed="14.727597" pos="35.048253" lane="CD_0"/>
        <vehicle id="f.30" speed="15.364082" pos="10.685592" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000141" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000271" pos="383.996614" lane="AB_0"/>
        <vehicle id="f.34" speed="5.197608" pos="375.680241" lane="AB_0"/>
        <vehicle id="f.35" speed="16.285804" pos="321.836757" lane="AB_0"/>
        <vehicle id="f.36" speed="15.762196" pos="234.784637" lane="AB_0"/>
        <vehicle id="f.37" speed="19.582769" pos="172.995051" lane="AB_0"/>
        <vehicle id="f.38" speed="15.853699" pos="71.519455" lane="AB_0"/>
        <vehicle id="f.39" speed="6.142294" pos="16.925100" lane="AB_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="f.23" speed="14.025749" pos="260.932439" lane="CD_0"/>
        <vehicle id="f.24" speed="12.487507" pos="193.127049" lane="CD_0"/>
        <vehicle id="f.25" speed="14.053787" pos="171.601174" lane="CD_0"/>
        <vehicle id="f.26" speed="14.100877" pos="147.887834" lane="CD_0"/>
        <vehicle id="f.27" speed="13.466821" pos="123.715005" lane="CD_0"/>
        <vehicle id="f.28" speed="13.972439" pos="100.831541" lane="CD_0"/>
        <vehicle id="f.29" speed="15.058419" pos="50.106672" lane="CD_0"/>
        <vehicle id="f.30" speed="14.146505" pos="24.832097" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000255" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.697608" pos="376.377849" lane="AB_0"/>
        <vehicle id="f.35" speed="16.626809" pos="338.463567" lane="AB_0"/>
        <vehicle id="f.36" speed="15.409899" pos="250.194536" lane="AB_0"/>
        <vehicle id="f.37" speed="19.288354" pos="192.283404" lane="AB_0"/>
        <vehicle id="f.38" speed="17.538778" pos="89.058233" lane="AB_0"/>
        <vehicle id="f.39" speed="7.937477" pos="24.862577" lane="AB_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="f.23" speed="13.647094" pos="274.579533" lane="CD_0"/>
        <vehicle id="f.24" speed="13.471726" pos="206.598776" lane="CD_0"/>
        <vehicle id="f.25" speed="12.778710" pos="184.379884" lane="CD_0"/>
        <vehicle id="f.26" speed="13.722332" pos="161.610165" lane="CD_0"/>
        <vehicle id="f.27" speed="13.603983" pos="137.318987" lane="CD_0"/>
        <vehicle id="f.28" speed="13.799071" pos="114.630612" lane="CD_0"/>
        <vehicle id="f.29" speed="15.120011" pos="65.226683" lane="CD_0"/>
        <vehicle id="f.30" speed="15.150950" pos="39.983046" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.083308" pos="376.461157" lane="AB_0"/>
        <vehicle id="f.35" speed="13.990423" pos="352.453990" lane="AB_0"/>
        <vehicle id="f.36" speed="15.876791" pos="266.071327" lane="AB_0"/>
        <vehicle id="f.37" speed="18.632504" pos="210.915909" lane="AB_0"/>
        <vehicle id="f.38" speed="17.131806" pos="106.190038" lane="AB_0"/>
        <vehicle id="f.39" speed="9.468525" pos="34.331102" lane="AB_0"/>
        <vehicle id="f.40" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="f.23" speed="14.232236" pos="288.811769" lane="CD_0"/>
        <vehicle id="f.24" speed="13.495277" pos="220.094053" lane="CD_0"/>
        <vehicle id="f.25" speed="13.455715" pos="197.835600" lane="CD_0"/>
        <vehicle id="f.26" speed="12.388301" pos="173.998467" lane="CD_0"/>
        <vehicle id="f.27" speed="13.571184" pos="150.890172" lane="CD_0"/>
        <vehicle id="f.28" speed="12.960043" pos="127.590655" lane="CD_0"/>
        <vehicle id="f.29" speed="15.033293" pos="80.259976" lane="CD_0"/>
        <vehicle id="f.30" speed="14.796368" pos="54.779414" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.031618" pos="376.492775" lane="AB_0"/>
        <vehicle id="f.35" speed="9.495398" pos="361.949387" lane="AB_0"/>
        <vehicle id="f.36" speed="16.207893" pos="282.279220" lane="AB_0"/>
        <vehicle id="f.37" speed="18.898449" pos="229.814358" lane="AB_0"/>
        <vehicle id="f.38" speed="17.201627" pos="123.391665" lane="AB_0"/>
        <vehicle id="f.39" speed="12.032989" pos="46.364091" lane="AB_0"/>
        <vehicle id="f.40" speed="1.809675" pos="6.909675" lane="AB_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="f.24" speed="12.525736" pos="232.619788" lane="CD_0"/>
        <vehicle id="f.25" speed="13.006921" pos="210.842521" lane="CD_0"/>
        <vehicle id="f.26" speed="12.937916" pos="186.936382" lane="CD_0"/>
        <vehicle id="f.27" speed="12.226565" pos="163.116737" lane="CD_0"/>
        <vehicle id="f.28" speed="13.979342" pos="141.569997" lane="CD_0"/>
        <vehicle id="f.29" speed="15.079193" pos="95.339169" lane="CD_0"/>
        <vehicle id="f.30" speed="15.404828" pos="70.184242" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.002307" pos="376.495081" lane="AB_0"/>
        <vehicle id="f.35" speed="5.731460" pos="367.680848" lane="AB_0"/>
        <vehicle id="f.36" speed="15.953634" pos="298.232854" lane="AB_0"/>
        <vehicle id="f.37" speed="19.423289" pos="249.237646" lane="AB_0"/>
        <vehicle id="f.38" speed="18.130592" pos="141.522257" lane="AB_0"/>
        <vehicle id="f.39" speed="14.139565" pos="60.503656" lane="AB_0"/>
        <vehicle id="f.40" speed="3.237201" pos="10.146877" lane="AB_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="f.24" speed="13.164576" pos="245.784365" lane="CD_0"/>
        <vehicle id="f.25" speed="12.748298" pos="223.590819" lane="CD_0"/>
        <vehicle id="f.26" speed="13.407746" pos="200.344129" lane="CD_0"/>
        <vehicle id="f.27" speed="13.251401" pos="176.368138" lane="CD_0"/>
        <vehicle id="f.28" speed="12.067818" pos="153.637815" lane="CD_0"/>
        <vehicle id="f.29" speed="14.829513" pos="110.168681" lane="CD_0"/>
        <vehicle id="f.30" speed="15.269667" pos="85.453909" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000636" pos="376.495717" lane="AB_0"/>
        <vehicle id="f.35" speed="1.301553" pos="368.982401" lane="AB_0"/>
        <vehicle id="f.36" speed="15.390404" pos="313.623257" lane="AB_0"/>
        <vehicle id="f.37" speed="19.278033" pos="268.515679" lane="AB_0"/>
        <vehicle id="f.38" speed="17.120918" pos="158.643175" lane="AB_0"/>
        <vehicle id="f.39" speed="14.954093" pos="75.457749" lane="AB_0"/>
        <vehicle id="f.40" speed="5.545521" pos="15.692397" lane="AB_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="f.24" speed="13.469103" pos="259.253467" lane="CD_0"/>
        <vehicle id="f.25" speed="13.239359" pos="236.830178" lane="CD_0"/>
        <vehicle id="f.26" speed="13.186256" pos="213.530385" lane="CD_0"/>
        <vehicle id="f.27" speed="13.257162" pos="189.625300" lane="CD_0"/>
        <vehicle id="f.28" speed="13.581097" pos="167.218912" lane="CD_0"/>
        <vehicle id="f.29" speed="14.588729" pos="124.757410" lane="CD_0"/>
        <vehicle id="f.30" speed="14.399079" pos="99.852988" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000101" pos="376.495818" lane="AB_0"/>
        <vehicle id="f.35" speed="0.009262" pos="368.991663" lane="AB_0"/>
        <vehicle id="f.36" speed="15.817305" pos="329.440563" lane="AB_0"/>
        <vehicle id="f.37" speed="18.944677" pos="287.460357" lane="AB_0"/>
        <vehicle id="f.38" speed="17.892638" pos="176.535813" lane="AB_0"/>
        <vehicle id="f.39" speed="14.196970" pos="89.654718" lane="AB_0"/>
        <vehicle id="f.40" speed="8.094888" pos="23.787286" lane="AB_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="f.24" speed="13.595271" pos="272.848738" lane="CD_0"/>
        <vehicle id="f.25" speed="13.605126" pos="250.435304" lane="CD_0"/>
        <vehicle id="f.26" speed="13.924455" pos="227.454840" lane="CD_0"/>
        <vehicle id="f.27" speed="13.225973" pos="202.851273" lane="CD_0"/>
        <vehicle id="f.28" speed="12.618997" pos="179.837908" lane="CD_0"/>
        <vehicle id="f.29" speed="14.399009" pos="139.156419" lane="CD_0"/>
        <vehicle id="f.30" speed="15.102898" pos="114.955886" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000000" pos="376.495818" lane="AB_0"/>
        <vehicle id="f.35" speed="0.002381" pos="368.994044" lane="AB_0"/>
        <vehicle id="f.36" speed="14.062682" pos="343.503245" lane="AB_0"/>
        <vehicle id="f.37" speed="18.428282" pos="305.888639" lane="AB_0"/>
        <vehicle id="f.38" speed="17.777997" pos="194.313810" lane="AB_0"/>
        <vehicle id="f.39" speed="13.914341" pos="103.569059" lane="AB_0"/>
        <vehicle id="f.40" speed="9.689095" pos="33.476380" lane="AB_0"/>
        <vehicle id="f.41" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="f.24" speed="13.338894" pos="286.187632" lane="CD_0"/>
        <vehicle id="f.25" speed="13.157869" pos="263.593173" lane="CD_0"/>
        <vehicle id="f.26" speed="13.372294" pos="240.827135" lane="CD_0"/>
        <vehicle id="f.27" speed="14.501883" pos="217.353156" lane="CD_0"/>
        <vehicle id="f.28" speed="13.236629" pos="193.074537" lane="CD_0"/>
        <vehicle id="f.29" speed="14.436904" pos="153.593323" lane="CD_0"/>
        <vehicle id="f.30" speed="14.220300" pos="129.176187" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000000" pos="376.495818" lane="AB_0"/>
        <vehicle id="f.35" speed="0.000542" pos="368.994586" lane="AB_0"/>
        <vehicle id="f.36" speed="9.858890" pos="353.362135" lane="AB_0"/>
        <vehicle id="f.37" speed="17.066697" pos="322.955336" lane="AB_0"/>
        <vehicle id="f.38" speed="18.115067" pos="212.428878" lane="AB_0"/>
        <vehicle id="f.39" speed="14.337750" pos="117.906809" lane="AB_0"/>
        <vehicle id="f.40" speed="11.775818" pos="45.252199" lane="AB_0"/>
        <vehicle id="f.41" speed="1.865461" pos="6.965461" lane="AB_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="f.24" speed="12.874580" pos="299.062212" lane="CD_0"/>
        <vehicle id="f.25" speed="13.034543" pos="276.627716" lane="CD_0"/>
        <vehicle id="f.26" speed="13.385526" pos="254.212661" lane="CD_0"/>
        <vehicle id="f.27" speed="13.556144" pos="230.909300" lane="CD_0"/>
        <vehicle id="f.28" speed="14.184138" pos="207.258675" lane="CD_0"/>
        <vehicle id="f.29" speed="14.286510" pos="167.879833" lane="CD_0"/>
        <vehicle id="f.30" speed="14.201051" pos="143.377238" lane="CD_0"/>
        <vehicle id="f.31" speed="0.000000" pos="398.998977" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000000" pos="376.495818" lane="AB_0"/>
        <vehicle id="f.35" speed="0.000186" pos="368.994772" lane="AB_0"/>
        <vehicle id="f.36" speed="5.358890" pos="358.721024" lane="AB_0"/>
        <vehicle id="f.37" speed="13.886655" pos="336.841991" lane="AB_0"/>
        <vehicle id="f.38" speed="17.450176" pos="229.879054" lane="AB_0"/>
        <vehicle id="f.39" speed="14.108218" pos="132.015027" lane="AB_0"/>
        <vehicle id="f.40" speed="13.341066" pos="58.593265" lane="AB_0"/>
        <vehicle id="f.41" speed="3.173247" pos="10.138708" lane="AB_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="f.25" speed="13.448316" pos="290.076031" lane="CD_0"/>
        <vehicle id="f.26" speed="12.960656" pos="267.173317" lane="CD_0"/>
        <vehicle id="f.27" speed="12.848075" pos="243.757375" lane="CD_0"/>
        <vehicle id="f.28" speed="13.619537" pos="220.878212" lane="CD_0"/>
        <vehicle id="f.29" speed="14.793231" pos="182.673064" lane="CD_0"/>
        <vehicle id="f.30" speed="14.126728" pos="157.503966" lane="CD_0"/>
        <vehicle id="f.31" speed="2.324648" pos="1.323624" lane="BC_0"/>
        <vehicle id="f.32" speed="0.000000" pos="391.497970" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000000" pos="376.495818" lane="AB_0"/>
        <vehicle id="f.35" speed="0.000000" pos="368.994772" lane="AB_0"/>
        <vehicle id="f.36" speed="1.629028" pos="360.350052" lane="AB_0"/>
        <vehicle id="f.37" speed="9.386655" pos="346.228647" lane="AB_0"/>
        <vehicle id="f.38" speed="18.167212" pos="248.046267" lane="AB_0"/>
        <vehicle id="f.39" speed="14.364722" pos="146.379749" lane="AB_0"/>
        <vehicle id="f.40" speed="15.779464" pos="74.372729" lane="AB_0"/>
        <vehicle id="f.41" speed="5.494892" pos="15.633601" lane="AB_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="f.26" speed="13.377627" pos="280.550944" lane="CD_0"/>
        <vehicle id="f.27" speed="12.999429" pos="256.756804" lane="CD_0"/>
        <vehicle id="f.28" speed="12.833619" pos="233.711830" lane="CD_0"/>
        <vehicle id="f.29" speed="15.249651" pos="197.922715" lane="CD_0"/>
        <vehicle id="f.30" speed="14.558803" pos="172.062769" lane="CD_0"/>
        <vehicle id="f.31" speed="4.483429" pos="5.807054" lane="BC_0"/>
        <vehicle id="f.32" speed="1.961597" pos="393.459567" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="383.996868" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000000" pos="376.495818" lane="AB_0"/>
        <vehicle id="f.35" speed="0.000000" pos="368.994772" lane="AB_0"/>
        <vehicle id="f.36" speed="0.690853" pos="361.040906" lane="AB_0"/>
        <vehicle id="f.37" speed="5.494076" pos="351.722723" lane="AB_0"/>
        <vehicle id="f.38" speed="17.655197" pos="265.701464" lane="AB_0"/>
        <vehicle id="f.39" speed="13.802511" pos="160.182260" lane="AB_0"/>
        <vehicle id="f.40" speed="16.128884" pos="90.501613" lane="AB_0"/>
        <vehicle id="f.41" speed="7.781286" pos="23.414887" lane="AB_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="f.26" speed="14.543627" pos="295.094571" lane="CD_0"/>
        <vehicle id="f.27" speed="14.019605" pos="270.776409" lane="CD_0"/>
        <vehicle id="f.28" speed="13.751785" pos="247.463615" lane="CD_0"/>
        <vehicle id="f.29" speed="15.464019" pos="213.386733" lane="CD_0"/>
        <vehicle id="f.30" speed="15.600807" pos="187.663576" lane="CD_0"/>
        <vehicle id="f.31" speed="6.306770" pos="12.113824" lane="BC_0"/>
        <vehicle id="f.32" speed="3.551911" pos="397.011478" lane="AB_0"/>
        <vehicle id="f.33" speed="1.327952" pos="385.324820" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000000" pos="376.495818" lane="AB_0"/>
        <vehicle id="f.35" speed="0.000000" pos="368.994772" lane="AB_0"/>
        <vehicle id="f.36" speed="0.304522" pos="361.345428" lane="AB_0"/>
        <vehicle id="f.37" speed="1.078733" pos="352.801455" lane="AB_0"/>
        <vehicle id="f.38" speed="17.823225" pos="283.524688" lane="AB_0"/>
        <vehicle id="f.39" speed="13.854828" pos="174.037088" lane="AB_0"/>
        <vehicle id="f.40" speed="15.900815" pos="106.402428" lane="AB_0"/>
        <vehicle id="f.41" speed="9.414283" pos="32.829170" lane="AB_0"/>
        <vehicle id="f.42" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="f.27" speed="13.923691" pos="284.700100" lane="CD_0"/>
        <vehicle id="f.28" speed="13.618233" pos="261.081848" lane="CD_0"/>
        <vehicle id="f.29" speed="14.650785" pos="228.037518" lane="CD_0"/>
        <vehicle id="f.30" speed="15.434328" pos="203.097904" lane="CD_0"/>
        <vehicle id="f.31" speed="8.727551" pos="20.841375" lane="BC_0"/>
        <vehicle id="f.32" speed="6.046515" pos="3.057993" lane="BC_0"/>
        <vehicle id="f.33" speed="3.469234" pos="388.794054" lane="AB_0"/>
        <vehicle id="f.34" speed="1.228171" pos="377.723989" lane="AB_0"/>
        <vehicle id="f.35" speed="0.000000" pos="368.994772" lane="AB_0"/>
        <vehicle id="f.36" speed="0.100795" pos="361.446223" lane="AB_0"/>
        <vehicle id="f.37" speed="0.835266" pos="353.636721" lane="AB_0"/>
        <vehicle id="f.38" speed="17.091171" pos="300.615859" lane="AB_0"/>
        <vehicle id="f.39" speed="14.345846" pos="188.382934" lane="AB_0"/>
        <vehicle id="f.40" speed="16.860268" pos="123.262696" lane="AB_0"/>
        <vehicle id="f.41" speed="10.956596" pos="43.785766" lane="AB_0"/>
        <vehicle id="f.42" speed="1.751058" pos="6.851058" lane="AB_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="f.27" speed="14.555670" pos="299.255770" lane="CD_0"/>
        <vehicle id="f.28" speed="13.419344" pos="274.501192" lane="CD_0"/>
        <vehicle id="f.29" speed="15.376609" pos="243.414127" lane="CD_0"/>
        <vehicle id="f.30" speed="14.109273" pos="217.207177" lane="CD_0"/>
        <vehicle id="f.31" speed="10.912219" pos="31.753594" lane="BC_0"/>
        <vehicle id="f.32" speed="8.458401" pos="11.516394" lane="BC_0"/>
        <vehicle id="f.33" speed="5.521542" pos="394.315596" lane="AB_0"/>
        <vehicle id="f.34" speed="2.291670" pos="380.015660" lane="AB_0"/>
        <vehicle id="f.35" speed="0.968752" pos="369.963524" lane="AB_0"/>
        <vehicle id="f.36" speed="0.039102" pos="361.485325" lane="AB_0"/>
        <vehicle id="f.37" speed="0.213901" pos="353.850622" lane="AB_0"/>
        <vehicle id="f.38" speed="17.345815" pos="317.961675" lane="AB_0"/>
        <vehicle id="f.39" speed="13.923213" pos="202.306147" lane="AB_0"/>
        <vehicle id="f.40" speed="15.883088" pos="139.145785" lane="AB_0"/>
        <vehicle id="f.41" speed="12.623020" pos="56.408785" lane="AB_0"/>
        <vehicle id="f.42" speed="4.261615" pos="11.112673" lane="AB_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="f.28" speed="14.748129" pos="289.249321" lane="CD_0"/>
        <vehicle id="f.29" speed="14.956507" pos="258.370634" lane="CD_0"/>
        <vehicle id="f.30" speed="15.597636" pos="232.804813" lane="CD_0"/>
        <vehicle id="f.31" speed="12.633515" pos="44.387110" lane="BC_0"/>
        <vehicle id="f.32" speed="10.011075" pos="21.527469" lane="BC_0"/>
        <vehicle id="f.33" speed="7.279267" pos="1.594863" lane="BC_0"/>
        <vehicle id="f.34" speed="3.679326" pos="383.694986" lane="AB_0"/>
        <vehicle id="f.35" speed="1.811366" pos="371.774889" lane="AB_0"/>
        <vehicle id="f.36" speed="0.676118" pos="362.161443" lane="AB_0"/>
        <vehicle id="f.37" speed="0.125765" pos="353.976388" lane="AB_0"/>
        <vehicle id="f.38" speed="12.845815" pos="330.807490" lane="AB_0"/>
        <vehicle id="f.39" speed="14.065478" pos="216.371625" lane="AB_0"/>
        <vehicle id="f.40" speed="16.237181" pos="155.382966" lane="AB_0"/>
        <vehicle id="f.41" speed="14.094344" pos="70.503130" lane="AB_0"/>
        <vehicle id="f.42" speed="6.427020" pos="17.539693" lane="AB_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="f.29" speed="14.543334" pos="272.913968" lane="CD_0"/>
        <vehicle id="f.30" speed="15.317501" pos="248.122314" lane="CD_0"/>
        <vehicle id="f.31" speed="14.670594" pos="59.057704" lane="BC_0"/>
        <vehicle id="f.32" speed="11.591985" pos="33.119454" lane="BC_0"/>
        <vehicle id="f.33" speed="9.306084" pos="10.900947" lane="BC_0"/>
        <vehicle id="f.34" speed="5.529784" pos="389.224770" lane="AB_0"/>
        <vehicle id="f.35" speed="3.462592" pos="375.237482" lane="AB_0"/>
        <vehicle id="f.36" speed="1.959171" pos="364.120614" lane="AB_0"/>
        <vehicle id="f.37" speed="0.555938" pos="354.532326" lane="AB_0"/>
        <vehicle id="f.38" speed="9.523416" pos="340.330906" lane="AB_0"/>
        <vehicle id="f.39" speed="14.073587" pos="230.445212" lane="AB_0"/>
        <vehicle id="f.40" speed="16.713987" pos="172.096953" lane="AB_0"/>
        <vehicle id="f.41" speed="15.053169" pos="85.556298" lane="AB_0"/>
        <vehicle id="f.42" speed="8.340348" pos="25.880041" lane="AB_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="f.29" speed="15.149485" pos="288.063453" lane="CD_0"/>
        <vehicle id="f.30" speed="15.081881" pos="263.204196" lane="CD_0"/>
        <vehicle id="f.31" speed="16.405600" pos="75.463304" lane="BC_0"/>
        <vehicle id="f.32" speed="13.768613" pos="46.888067" lane="BC_0"/>
        <vehicle id="f.33" speed="11.423254" pos="22.324201" lane="BC_0"/>
        <vehicle id="f.34" speed="7.727003" pos="396.951773" lane="AB_0"/>
        <vehicle id="f.35" speed="4.768465" pos="380.005946" lane="AB_0"/>
        <vehicle id="f.36" speed="3.100983" pos="367.221597" lane="AB_0"/>
        <vehicle id="f.37" speed="1.522864" pos="356.055190" lane="AB_0"/>
        <vehicle id="f.38" speed="5.023416" pos="345.354322" lane="AB_0"/>
        <vehicle id="f.39" speed="14.328488" pos="244.773699" lane="AB_0"/>
        <vehicle id="f.40" speed="16.920311" pos="189.017264" lane="AB_0"/>
        <vehicle id="f.41" speed="14.785466" pos="100.341765" lane="AB_0"/>
        <vehicle id="f.42" speed="9.947606" pos="35.827646" lane="AB_0"/>
        <vehicle id="f.43" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="f.30" speed="15.075998" pos="278.280193" lane="CD_0"/>
        <vehicle id="f.31" speed="18.482097" pos="93.945401" lane="BC_0"/>
        <vehicle id="f.32" speed="15.542940" pos="62.431008" lane="BC_0"/>
        <vehicle id="f.33" speed="12.882981" pos="35.207182" lane="BC_0"/>
        <vehicle id="f.34" speed="9.313591" pos="6.265364" lane="BC_0"/>
        <vehicle id="f.35" speed="6.860809" pos="386.866755" lane="AB_0"/>
        <vehicle id="f.36" speed="4.329236" pos="371.550833" lane="AB_0"/>
        <vehicle id="f.37" speed="3.362436" pos="359.417626" lane="AB_0"/>
        <vehicle id="f.38" speed="3.041373" pos="348.395695" lane="AB_0"/>
        <vehicle id="f.39" speed="13.867373" pos="258.641073" lane="AB_0"/>
        <vehicle id="f.40" speed="17.175306" pos="206.192570" lane="AB_0"/>
        <vehicle id="f.41" speed="15.642929" pos="115.984694" lane="AB_0"/>
        <vehicle id="f.42" speed="11.928269" pos="47.755916" lane="AB_0"/>
        <vehicle id="f.43" speed="1.592190" pos="6.692190" lane="AB_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="f.30" speed="17.381032" pos="295.661225" lane="CD_0"/>
        <vehicle id="f.31" speed="18.311463" pos="112.256864" lane="BC_0"/>
        <vehicle id="f.32" speed="16.668564" pos="79.099572" lane="BC_0"/>
        <vehicle id="f.33" speed="15.212589" pos="50.419771" lane="BC_0"/>
        <vehicle id="f.34" speed="11.692626" pos="17.957990" lane="BC_0"/>
        <vehicle id="f.35" speed="8.236692" pos="395.103447" lane="AB_0"/>
        <vehicle id="f.36" speed="6.453452" pos="378.004286" lane="AB_0"/>
        <vehicle id="f.37" speed="4.326602" pos="363.744228" lane="AB_0"/>
        <vehicle id="f.38" speed="3.351553" pos="351.747247" lane="AB_0"/>
        <vehicle id="f.39" speed="14.930829" pos="273.571902" lane="AB_0"/>
        <vehicle id="f.40" speed="16.454543" pos="222.647112" lane="AB_0"/>
        <vehicle id="f.41" speed="14.723138" pos="130.707832" lane="AB_0"/>
        <vehicle id="f.42" speed="14.014234" pos="61.770150" lane="AB_0"/>
        <vehicle id="f.43" speed="3.298640" pos="9.990830" lane="AB_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="f.31" speed="19.119787" pos="131.376650" lane="BC_0"/>
        <vehicle id="f.32" speed="15.744991" pos="94.844563" lane="BC_0"/>
        <vehicle id="f.33" speed="17.639804" pos="68.059575" lane="BC_0"/>
        <vehicle id="f.34" speed="13.126104" pos="31.084094" lane="BC_0"/>
        <vehicle id="f.35" speed="10.471084" pos="5.574531" lane="BC_0"/>
        <vehicle id="f.36" speed="8.357637" pos="386.361923" lane="AB_0"/>
        <vehicle id="f.37" speed="5.642394" pos="369.386623" lane="AB_0"/>
        <vehicle id="f.38" speed="3.330304" pos="355.077551" lane="AB_0"/>
        <vehicle id="f.39" speed="13.894839" pos="287.466741" lane="AB_0"/>
        <vehicle id="f.40" speed="16.918980" pos="239.566093" lane="AB_0"/>
        <vehicle id="f.41" speed="15.039543" pos="145.747375" lane="AB_0"/>
        <vehicle id="f.42" speed="16.284345" pos="78.054494" lane="AB_0"/>
        <vehicle id="f.43" speed="5.157966" pos="15.148796" lane="AB_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="f.31" speed="18.571834" pos="149.948484" lane="BC_0"/>
        <vehicle id="f.32" speed="16.117263" pos="110.961825" lane="BC_0"/>
        <vehicle id="f.33" speed="15.762093" pos="83.821667" lane="BC_0"/>
        <vehicle id="f.34" speed="15.293362" pos="46.377456" lane="BC_0"/>
        <vehicle id="f.35" speed="12.319498" pos="17.894029" lane="BC_0"/>
        <vehicle id="f.36" speed="10.870929" pos="397.232852" lane="AB_0"/>
        <vehicle id="f.37" speed="7.895155" pos="377.281777" lane="AB_0"/>
        <vehicle id="f.38" speed="4.852720" pos="359.930272" lane="AB_0"/>
        <vehicle id="f.39" speed="13.952140" pos="301.418881" lane="AB_0"/>
        <vehicle id="f.40" speed="17.029128" pos="256.595220" lane="AB_0"/>
        <vehicle id="f.41" speed="14.738080" pos="160.485455" lane="AB_0"/>
        <vehicle id="f.42" speed="17.733270" pos="95.787764" lane="AB_0"/>
        <vehicle id="f.43" speed="7.610381" pos="22.759177" lane="AB_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="f.31" speed="18.426822" pos="168.375306" lane="BC_0"/>
        <vehicle id="f.32" speed="16.052647" pos="127.014472" lane="BC_0"/>
        <vehicle id="f.33" speed="16.333682" pos="100.155349" lane="BC_0"/>
        <vehicle id="f.34" speed="16.272785" pos="62.650240" lane="BC_0"/>
        <vehicle id="f.35" speed="14.885705" pos="32.779734" lane="BC_0"/>
        <vehicle id="f.36" speed="12.416743" pos="9.649595" lane="BC_0"/>
        <vehicle id="f.37" speed="10.228916" pos="387.510693" lane="AB_0"/>
        <vehicle id="f.38" speed="7.265636" pos="367.195907" lane="AB_0"/>
        <vehicle id="f.39" speed="13.746755" pos="315.165635" lane="AB_0"/>
        <vehicle id="f.40" speed="16.699231" pos="273.294452" lane="AB_0"/>
        <vehicle id="f.41" speed="15.405482" pos="175.890936" lane="AB_0"/>
        <vehicle id="f.42" speed="17.142299" pos="112.930063" lane="AB_0"/>
        <vehicle id="f.43" speed="10.004636" pos="32.763813" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="f.31" speed="18.161708" pos="186.537014" lane="BC_0"/>
        <vehicle id="f.32" speed="16.547210" pos="143.561682" lane="BC_0"/>
        <vehicle id="f.33" speed="15.686707" pos="115.842057" lane="BC_0"/>
        <vehicle id="f.34" speed="15.473401" pos="78.123641" lane="BC_0"/>
        <vehicle id="f.35" speed="16.895294" pos="49.675028" lane="BC_0"/>
        <vehicle id="f.36" speed="14.156734" pos="23.806329" lane="BC_0"/>
        <vehicle id="f.37" speed="11.972509" pos="399.483203" lane="AB_0"/>
        <vehicle id="f.38" speed="9.811715" pos="377.007623" lane="AB_0"/>
        <vehicle id="f.39" speed="14.933139" pos="330.098774" lane="AB_0"/>
        <vehicle id="f.40" speed="16.246055" pos="289.540507" lane="AB_0"/>
        <vehicle id="f.41" speed="15.898090" pos="191.789026" lane="AB_0"/>
        <vehicle id="f.42" speed="18.073748" pos="131.003811" lane="AB_0"/>
        <vehicle id="f.43" speed="12.069503" pos="44.833316" lane="AB_0"/>
        <vehicle id="f.44" speed="1.787510" pos="6.887510" lane="AB_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="f.31" speed="18.118691" pos="204.655705" lane="BC_0"/>
        <vehicle id="f.32" speed="16.170675" pos="159.732356" lane="BC_0"/>
        <vehicle id="f.33" speed="16.731292" pos="132.573349" lane="BC_0"/>
        <vehicle id="f.34" speed="15.955072" pos="94.078713" lane="BC_0"/>
        <vehicle id="f.35" speed="16.281753" pos="65.956781" lane="BC_0"/>
        <vehicle id="f.36" speed="16.144551" pos="39.950880" lane="BC_0"/>
        <vehicle id="f.37" speed="14.068489" pos="13.551692" lane="BC_0"/>
        <vehicle id="f.38" speed="11.132714" pos="388.140337" lane="AB_0"/>
        <vehicle id="f.39" speed="14.378031" pos="344.476805" lane="AB_0"/>
        <vehicle id="f.40" speed="16.979008" pos="306.519515" lane="AB_0"/>
        <vehicle id="f.41" speed="15.102936" pos="206.891962" lane="AB_0"/>
        <vehicle id="f.42" speed="17.812455" pos="148.816266" lane="AB_0"/>
        <vehicle id="f.43" speed="13.795837" pos="58.629153" lane="AB_0"/>
        <vehicle id="f.44" speed="4.252439" pos="11.139949" lane="AB_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="f.31" speed="18.876990" pos="223.532696" lane="BC_0"/>
        <vehicle id="f.32" speed="16.639301" pos="176.371657" lane="BC_0"/>
        <vehicle id="f.33" speed="16.383764" pos="148.957113" lane="BC_0"/>
        <vehicle id="f.34" speed="15.314805" pos="109.393518" lane="BC_0"/>
        <vehicle id="f.35" speed="16.535503" pos="82.492284" lane="BC_0"/>
        <vehicle id="f.36" speed="15.135373" pos="55.086253" lane="BC_0"/>
        <vehicle id="f.37" speed="15.799582" pos="29.351274" lane="BC_0"/>
        <vehicle id="f.38" speed="13.339451" pos="1.479788" lane="BC_0"/>
        <vehicle id="f.39" speed="14.144596" pos="358.621401" lane="AB_0"/>
        <vehicle id="f.40" speed="17.113059" pos="323.632574" lane="AB_0"/>
        <vehicle id="f.41" speed="14.847574" pos="221.739536" lane="AB_0"/>
        <vehicle id="f.42" speed="17.821022" pos="166.637288" lane="AB_0"/>
        <vehicle id="f.43" speed="15.654932" pos="74.284086" lane="AB_0"/>
        <vehicle id="f.44" speed="6.568484" pos="17.708432" lane="AB_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="f.31" speed="18.691955" pos="242.224650" lane="BC_0"/>
        <vehicle id="f.32" speed="16.514138" pos="192.885795" lane="BC_0"/>
        <vehicle id="f.33" speed="17.188520" pos="166.145633" lane="BC_0"/>
        <vehicle id="f.34" speed="15.340038" pos="124.733556" lane="BC_0"/>
        <vehicle id="f.35" speed="15.317332" pos="97.809616" lane="BC_0"/>
        <vehicle id="f.36" speed="15.378748" pos="70.465001" lane="BC_0"/>
        <vehicle id="f.37" speed="15.222372" pos="44.573645" lane="BC_0"/>
        <vehicle id="f.38" speed="15.521282" pos="17.001070" lane="BC_0"/>
        <vehicle id="f.39" speed="14.886339" pos="373.507740" lane="AB_0"/>
        <vehicle id="f.40" speed="17.142385" pos="340.774959" lane="AB_0"/>
        <vehicle id="f.41" speed="15.660180" pos="237.399715" lane="AB_0"/>
        <vehicle id="f.42" speed="16.988722" pos="183.626010" lane="AB_0"/>
        <vehicle id="f.43" speed="16.495518" pos="90.779604" lane="AB_0"/>
        <vehicle id="f.44" speed="8.544799" pos="26.253232" lane="AB_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="f.31" speed="18.250760" pos="260.475410" lane="BC_0"/>
        <vehicle id="f.32" speed="15.967896" pos="208.853691" lane="BC_0"/>
        <vehicle id="f.33" speed="16.572304" pos="182.717937" lane="BC_0"/>
        <vehicle id="f.34" speed="15.437500" pos="140.171056" lane="BC_0"/>
        <vehicle id="f.35" speed="15.778216" pos="113.587832" lane="BC_0"/>
        <vehicle id="f.36" speed="15.904472" pos="86.369473" lane="BC_0"/>
        <vehicle id="f.37" speed="15.216139" pos="59.789785" lane="BC_0"/>
        <vehicle id="f.38" speed="15.182740" pos="32.183810" lane="BC_0"/>
        <vehicle id="f.39" speed="14.301595" pos="387.809335" lane="AB_0"/>
        <vehicle id="f.40" speed="16.385977" pos="357.160936" lane="AB_0"/>
        <vehicle id="f.41" speed="15.407397" pos="252.807112" lane="AB_0"/>
        <vehicle id="f.42" speed="16.920993" pos="200.547003" lane="AB_0"/>
        <vehicle id="f.43" speed="17.125090" pos="107.904694" lane="AB_0"/>
        <vehicle id="f.44" speed="9.981813" pos="36.235045" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="f.31" speed="15.888916" pos="276.364327" lane="BC_0"/>
        <vehicle id="f.32" speed="16.283769" pos="225.137460" lane="BC_0"/>
        <vehicle id="f.33" speed="15.527738" pos="198.245675" lane="BC_0"/>
        <vehicle id="f.34" speed="15.295512" pos="155.466568" lane="BC_0"/>
        <vehicle id="f.35" speed="15.660238" pos="129.248070" lane="BC_0"/>
        <vehicle id="f.36" speed="15.042902" pos="101.412374" lane="BC_0"/>
        <vehicle id="f.37" speed="16.436791" pos="76.226576" lane="BC_0"/>
        <vehicle id="f.38" speed="16.395110" pos="48.578920" lane="BC_0"/>
        <vehicle id="f.39" speed="14.675452" pos="2.484787" lane="BC_0"/>
        <vehicle id="f.40" speed="16.472895" pos="373.633831" lane="AB_0"/>
        <vehicle id="f.41" speed="15.864056" pos="268.671168" lane="AB_0"/>
        <vehicle id="f.42" speed="16.939213" pos="217.486216" lane="AB_0"/>
        <vehicle id="f.43" speed="17.216140" pos="125.120833" lane="AB_0"/>
        <vehicle id="f.44" speed="11.965655" pos="48.200701" lane="AB_0"/>
        <vehicle id="f.45" speed="2.588865" pos="7.688865" lane="AB_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="f.31" speed="11.447266" pos="287.811593" lane="BC_0"/>
        <vehicle id="f.32" speed="15.953196" pos="241.090656" lane="BC_0"/>
        <vehicle id="f.33" speed="16.554013" pos="214.799688" lane="BC_0"/>
        <vehicle id="f.34" speed="16.319280" pos="171.785849" lane="BC_0"/>
        <vehicle id="f.35" speed="15.009326" pos="144.257396" lane="BC_0"/>
        <vehicle id="f.36" speed="14.999539" pos="116.411913" lane="BC_0"/>
        <vehicle id="f.37" speed="14.412469" pos="90.639045" lane="BC_0"/>
        <vehicle id="f.38" speed="17.066613" pos="65.645534" lane="BC_0"/>
        <vehicle id="f.39" speed="14.975433" pos="17.460220" lane="BC_0"/>
        <vehicle id="f.40" speed="15.298813" pos="388.932644" lane="AB_0"/>
        <vehicle id="f.41" speed="14.917767" pos="283.588935" lane="AB_0"/>
        <vehicle id="f.42" speed="17.353353" pos="234.839569" lane="AB_0"/>
        <vehicle id="f.43" speed="16.315847" pos="141.436680" lane="AB_0"/>
        <vehicle id="f.44" speed="14.476201" pos="62.676901" lane="AB_0"/>
        <vehicle id="f.45" speed="4.721435" pos="12.410301" lane="AB_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="f.31" speed="7.520379" pos="295.331972" lane="BC_0"/>
        <vehicle id="f.32" speed="16.589073" pos="257.679729" lane="BC_0"/>
        <vehicle id="f.33" speed="16.515842" pos="231.315529" lane="BC_0"/>
        <vehicle id="f.34" speed="15.988090" pos="187.773939" lane="BC_0"/>
        <vehicle id="f.35" speed="16.675306" pos="160.932702" lane="BC_0"/>
        <vehicle id="f.36" speed="16.213105" pos="132.625018" lane="BC_0"/>
        <vehicle id="f.37" speed="14.767680" pos="105.406725" lane="BC_0"/>
        <vehicle id="f.38" speed="14.745386" pos="80.390920" lane="BC_0"/>
        <vehicle id="f.39" speed="14.751653" pos="32.211874" lane="BC_0"/>
        <vehicle id="f.40" speed="15.293999" pos="4.226643" lane="BC_0"/>
        <vehicle id="f.41" speed="15.856526" pos="299.445462" lane="AB_0"/>
        <vehicle id="f.42" speed="17.466805" pos="252.306374" lane="AB_0"/>
        <vehicle id="f.43" speed="16.024648" pos="157.461328" lane="AB_0"/>
        <vehicle id="f.44" speed="17.062476" pos="79.739378" lane="AB_0"/>
        <vehicle id="f.45" speed="6.881085" pos="19.291386" lane="AB_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="f.31" speed="3.020379" pos="298.352351" lane="BC_0"/>
        <vehicle id="f.32" speed="14.732744" pos="272.412473" lane="BC_0"/>
        <vehicle id="f.33" speed="16.779813" pos="248.095343" lane="BC_0"/>
        <vehicle id="f.34" speed="16.560319" pos="204.334258" lane="BC_0"/>
        <vehicle id="f.35" speed="15.809383" pos="176.742085" lane="BC_0"/>
        <vehicle id="f.36" speed="14.959705" pos="147.584724" lane="BC_0"/>
        <vehicle id="f.37" speed="16.048577" pos="121.455302" lane="BC_0"/>
        <vehicle id="f.38" speed="14.490983" pos="94.881903" lane="BC_0"/>
        <vehicle id="f.39" speed="14.067002" pos="46.278875" lane="BC_0"/>
        <vehicle id="f.40" speed="15.240009" pos="19.466651" lane="BC_0"/>
        <vehicle id="f.41" speed="15.076721" pos="314.522183" lane="AB_0"/>
        <vehicle id="f.42" speed="17.207929" pos="269.514303" lane="AB_0"/>
        <vehicle id="f.43" speed="16.258705" pos="173.720033" lane="AB_0"/>
        <vehicle id="f.44" speed="16.711065" pos="96.450442" lane="AB_0"/>
        <vehicle id="f.45" speed="9.069903" pos="28.361289" lane="AB_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="f.31" speed="4.331714" pos="2.684065" lane="CD_0"/>
        <vehicle id="f.32" speed="10.232744" pos="282.645216" lane="BC_0"/>
        <vehicle id="f.33" speed="14.763221" pos="262.858564" lane="BC_0"/>
        <vehicle id="f.34" speed="15.455129" pos="219.789387" lane="BC_0"/>
        <vehicle id="f.35" speed="16.671335" pos="193.413420" lane="BC_0"/>
        <vehicle id="f.36" speed="15.942878" pos="163.527601" lane="BC_0"/>
        <vehicle id="f.37" speed="15.589419" pos="137.044721" lane="BC_0"/>
        <vehicle id="f.38" speed="16.206968" pos="111.088871" lane="BC_0"/>
        <vehicle id="f.39" speed="14.976397" pos="61.255272" lane="BC_0"/>
        <vehicle id="f.40" speed="14.903975" pos="34.370627" lane="BC_0"/>
        <vehicle id="f.41" speed="15.068811" pos="329.590994" lane="AB_0"/>
        <vehicle id="f.42" speed="17.481373" pos="286.995676" lane="AB_0"/>
        <vehicle id="f.43" speed="17.101591" pos="190.821624" lane="AB_0"/>
        <vehicle id="f.44" speed="17.020044" pos="113.470486" lane="AB_0"/>
        <vehicle id="f.45" speed="10.776049" pos="39.137338" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="f.31" speed="6.238989" pos="8.923055" lane="CD_0"/>
        <vehicle id="f.32" speed="7.997314" pos="290.642530" lane="BC_0"/>
        <vehicle id="f.33" speed="10.263221" pos="273.121784" lane="BC_0"/>
        <vehicle id="f.34" speed="16.332973" pos="236.122360" lane="BC_0"/>
        <vehicle id="f.35" speed="16.054692" pos="209.468112" lane="BC_0"/>
        <vehicle id="f.36" speed="15.692688" pos="179.220289" lane="BC_0"/>
        <vehicle id="f.37" speed="15.689682" pos="152.734403" lane="BC_0"/>
        <vehicle id="f.38" speed="16.196477" pos="127.285349" lane="BC_0"/>
        <vehicle id="f.39" speed="14.829758" pos="76.085030" lane="BC_0"/>
        <vehicle id="f.40" speed="14.871568" pos="49.242195" lane="BC_0"/>
        <vehicle id="f.41" speed="15.200186" pos="344.791180" lane="AB_0"/>
        <vehicle id="f.42" speed="17.452859" pos="304.448535" lane="AB_0"/>
        <vehicle id="f.43" speed="16.568309" pos="207.389933" lane="AB_0"/>
        <vehicle id="f.44" speed="16.875430" pos="130.345916" lane="AB_0"/>
        <vehicle id="f.45" speed="12.555500" pos="51.692837" lane="AB_0"/>
        <vehicle id="f.46" speed="2.582398" pos="7.682398" lane="AB_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="f.31" speed="7.600503" pos="16.523558" lane="CD_0"/>
        <vehicle id="f.32" speed="7.665616" pos="298.308146" lane="BC_0"/>
        <vehicle id="f.33" speed="8.120653" pos="281.242437" lane="BC_0"/>
        <vehicle id="f.34" speed="14.607998" pos="250.730358" lane="BC_0"/>
        <vehicle id="f.35" speed="15.852076" pos="225.320188" lane="BC_0"/>
        <vehicle id="f.36" speed="16.029203" pos="195.249491" lane="BC_0"/>
        <vehicle id="f.37" speed="16.455472" pos="169.189875" lane="BC_0"/>
        <vehicle id="f.38" speed="16.231582" pos="143.516930" lane="BC_0"/>
        <vehicle id="f.39" speed="14.330867" pos="90.415897" lane="BC_0"/>
        <vehicle id="f.40" speed="15.377614" pos="64.619809" lane="BC_0"/>
        <vehicle id="f.41" speed="15.833509" pos="360.624689" lane="AB_0"/>
        <vehicle id="f.42" speed="17.077438" pos="321.525973" lane="AB_0"/>
        <vehicle id="f.43" speed="16.443187" pos="223.833121" lane="AB_0"/>
        <vehicle id="f.44" speed="17.291516" pos="147.637432" lane="AB_0"/>
        <vehicle id="f.45" speed="14.778940" pos="66.471778" lane="AB_0"/>
        <vehicle id="f.46" speed="5.117033" pos="12.799430" lane="AB_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="f.31" speed="9.271229" pos="25.794787" lane="CD_0"/>
        <vehicle id="f.32" speed="8.728550" pos="7.036696" lane="CD_0"/>
        <vehicle id="f.33" speed="8.069164" pos="289.311601" lane="BC_0"/>
        <vehicle id="f.34" speed="12.141790" pos="262.872148" lane="BC_0"/>
        <vehicle id="f.35" speed="14.495308" pos="239.815496" lane="BC_0"/>
        <vehicle id="f.36" speed="15.048626" pos="210.298118" lane="BC_0"/>
        <vehicle id="f.37" speed="16.345146" pos="185.535022" lane="BC_0"/>
        <vehicle id="f.38" speed="15.906135" pos="159.423066" lane="BC_0"/>
        <vehicle id="f.39" speed="14.553208" pos="104.969105" lane="BC_0"/>
        <vehicle id="f.40" speed="14.938355" pos="79.558165" lane="BC_0"/>
        <vehicle id="f.41" speed="15.628541" pos="376.253230" lane="AB_0"/>
        <vehicle id="f.42" speed="16.998894" pos="338.524867" lane="AB_0"/>
        <vehicle id="f.43" speed="16.004382" pos="239.837502" lane="AB_0"/>
        <vehicle id="f.44" speed="17.194690" pos="164.832122" lane="AB_0"/>
        <vehicle id="f.45" speed="16.588182" pos="83.059959" lane="AB_0"/>
        <vehicle id="f.46" speed="6.520128" pos="19.319559" lane="AB_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="f.31" speed="11.425841" pos="37.220628" lane="CD_0"/>
        <vehicle id="f.32" speed="8.881827" pos="15.918523" lane="CD_0"/>
        <vehicle id="f.33" speed="8.197572" pos="297.509173" lane="BC_0"/>
        <vehicle id="f.34" speed="10.876958" pos="273.749106" lane="BC_0"/>
        <vehicle id="f.35" speed="12.021127" pos="251.836623" lane="BC_0"/>
        <vehicle id="f.36" speed="15.267934" pos="225.566052" lane="BC_0"/>
        <vehicle id="f.37" speed="15.569393" pos="201.104414" lane="BC_0"/>
        <vehicle id="f.38" speed="15.812260" pos="175.235325" lane="BC_0"/>
        <vehicle id="f.39" speed="13.951061" pos="118.920166" lane="BC_0"/>
        <vehicle id="f.40" speed="14.758348" pos="94.316512" lane="BC_0"/>
        <vehicle id="f.41" speed="14.892209" pos="391.145439" lane="AB_0"/>
        <vehicle id="f.42" speed="17.476043" pos="356.000910" lane="AB_0"/>
        <vehicle id="f.43" speed="16.702137" pos="256.539639" lane="AB_0"/>
        <vehicle id="f.44" speed="17.029565" pos="181.861686" lane="AB_0"/>
        <vehicle id="f.45" speed="17.615846" pos="100.675805" lane="AB_0"/>
        <vehicle id="f.46" speed="8.904265" pos="28.223823" lane="AB_0"/>
    </timestep>
    <timestep time="240.000">
        <vehicle id="f.31" speed="12.732057" pos="49.952685" lane="CD_0"/>
        <vehicle id="f.32" speed="10.871303" pos="26.789827" lane="CD_0"/>
        <vehicle id="f.33" speed="8.971446" pos="6.480619" lane="CD_0"/>
        <vehicle id="f.34" speed="11.010142" pos="284.759248" lane="BC_0"/>
        <vehicle id="f.35" speed="11.443009" pos="263.279632" lane="BC_0"/>
        <vehicle id="f.36" speed="13.436188" pos="239.002239" lane="BC_0"/>
        <vehicle id="f.37" speed="14.714884" pos="215.819299" lane="BC_0"/>
        <vehicle id="f.38" speed="15.032105" pos="190.267431" lane="BC_0"/>
        <vehicle id="f.39" speed="14.209273" pos="133.129439" lane="BC_0"/>
        <vehicle id="f.40" speed="13.886691" pos="108.203203" lane="BC_0"/>
        <vehicle id="f.41" speed="15.552220" pos="6.697658" lane="BC_0"/>
        <vehicle id="f.42" speed="17.734134" pos="373.735044" lane="AB_0"/>
        <vehicle id="f.43" speed="16.187022" pos="272.726661" lane="AB_0"/>
        <vehicle id="f.44" speed="16.570662" pos="198.432349" lane="AB_0"/>
        <vehicle id="f.45" speed="17.934518" pos="118.610324" lane="AB_0"/>
        <vehicle id="f.46" speed="10.994055" pos="39.217879" lane="AB_0"/>
        <vehicle id="f.47" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="241.000">
        <vehicle id="f.31" speed="14.167901" pos="64.120586" lane="CD_0"/>
        <vehicle id="f.32" speed="12.412610" pos="39.202437" lane="CD_0"/>
        <vehicle id="f.33" speed="11.080491" pos="17.561109" lane="CD_0"/>
        <vehicle id="f.34" speed="9.800082" pos="294.559329" lane="BC_0"/>
        <vehicle id="f.35" speed="11.347136" pos="274.626768" lane="BC_0"/>
        <vehicle id="f.36" speed="12.377476" pos="251.379715" lane="BC_0"/>
        <vehicle id="f.37" speed="13.885873" pos="229.705172" lane="BC_0"/>
        <vehicle id="f.38" speed="15.370155" pos="205.637585" lane="BC_0"/>
        <vehicle id="f.39" speed="14.847485" pos="147.976925" lane="BC_0"/>
        <vehicle id="f.40" speed="14.775353" pos="122.978557" lane="BC_0"/>
        <vehicle id="f.41" speed="15.614297" pos="22.311955" lane="BC_0"/>
        <vehicle id="f.42" speed="17.108308" pos="390.843352" lane="AB_0"/>
        <vehicle id="f.43" speed="16.400558" pos="289.127218" lane="AB_0"/>
        <vehicle id="f.44" speed="16.889625" pos="215.321973" lane="AB_0"/>
        <vehicle id="f.45" speed="17.557304" pos="136.167628" lane="AB_0"/>
        <vehicle id="f.46" speed="12.763421" pos="51.981299" lane="AB_0"/>
        <vehicle id="f.47" speed="1.999773" pos="7.099773" lane="AB_0"/>
    </timestep>
    <timestep time="242.000">
        <vehicle id="f.31" speed="15.476420" pos="79.597007" lane="CD_0"/>
        <vehicle id="f.32" speed="14.213470" pos="53.415907" lane="CD_0"/>
        <vehicle id="f.33" speed="12.696316" pos="30.257425" lane="CD_0"/>
        <vehicle id="f.34" speed="11.487176" pos="6.046505" lane="CD_0"/>
        <vehicle id="f.35" speed="9.517571" pos="284.144339" lane="BC_0"/>
        <vehicle id="f.36" speed="12.575434" pos="263.955149" lane="BC_0"/>
        <vehicle id="f.37" speed="11.982815" pos="241.687986" lane="BC_0"/>
        <vehicle id="f.38" speed="13.442655" pos="219.080240" lane="BC_0"/>
        <vehicle id="f.39" speed="13.788026" pos="161.764950" lane="BC_0"/>
        <vehicle id="f.40" speed="15.177955" pos="138.156512" lane="BC_0"/>
        <vehicle id="f.41" speed="15.613634" pos="37.925590" lane="BC_0"/>
        <vehicle id="f.42" speed="17.541465" pos="8.384818" lane="BC_0"/>
        <vehicle id="f.43" speed="16.722669" pos="305.849887" lane="AB_0"/>
        <vehicle id="f.44" speed="16.275670" pos="231.597644" lane="AB_0"/>
        <vehicle id="f.45" speed="17.654273" pos="153.821901" lane="AB_0"/>
        <vehicle id="f.46" speed="15.156738" pos="67.138037" lane="AB_0"/>
        <vehicle id="f.47" speed="4.427251" pos="11.527024" lane="AB_0"/>
    </timestep>
    <timestep time="243.000">
        <vehicle id="f.31" speed="16.992035" pos="96.589041" lane="CD_0"/>
        <vehicle id="f.32" speed="15.749120" pos="69.165027" lane="CD_0"/>
        <vehicle id="f.33" speed="14.329815" pos="44.587240" lane="CD_0"/>
        <vehicle id="f.34" speed="13.141135" pos="19.187640" lane="CD_0"/>
        <vehicle id="f.35" speed="11.088215" pos="295.232554" lane="BC_0"/>
        <vehicle id="f.36" speed="10.426780" pos="274.381929" lane="BC_0"/>
        <vehicle id="f.37" speed="12.790360" pos="254.478346" lane="BC_0"/>
        <vehicle id="f.38" speed="11.809052" pos="230.889292" lane="BC_0"/>
        <vehicle id="f.39" speed="14.831003" pos="176.595953" lane="BC_0"/>
        <vehicle id="f.40" speed="13.803739" pos="151.960251" lane="BC_0"/>
        <vehicle id="f.41" speed="15.898484" pos="53.824074" lane="BC_0"/>
        <vehicle id="f.42" speed="17.114437" pos="25.499254" lane="BC_0"/>
        <vehicle id="f.43" speed="16.441438" pos="322.291325" lane="AB_0"/>
        <vehicle id="f.44" speed="16.445218" pos="248.042862" lane="AB_0"/>
        <vehicle id="f.45" speed="18.058552" pos="171.880453" lane="AB_0"/>
        <vehicle id="f.46" speed="16.053455" pos="83.191492" lane="AB_0"/>
        <vehicle id="f.47" speed="6.460254" pos="17.987278" lane="AB_0"/>
    </timestep>
    <timestep time="244.000">
        <vehicle id="f.31" speed="18.478762" pos="115.067803" lane="CD_0"/>
        <vehicle id="f.32" speed="15.634133" pos="84.799161" lane="CD_0"/>
        <vehicle id="f.33" speed="15.214099" pos="59.801339" lane="CD_0"/>
        <vehicle id="f.34" speed="14.567384" pos="33.755024" lane="CD_0"/>
        <vehicle id="f.35" speed="12.987708" pos="8.220262" lane="CD_0"/>
        <vehicle id="f.36" speed="11.027107" pos="285.409036" lane="BC_0"/>
        <vehicle id="f.37" speed="10.167967" pos="264.646313" lane="BC_0"/>
        <vehicle id="f.38" speed="13.065601" pos="243.954893" lane="BC_0"/>
        <vehicle id="f.39" speed="14.007804" pos="190.603757" lane="BC_0"/>
        <vehicle id="f.40" speed="15.154150" pos="167.114401" lane="BC_0"/>
        <vehicle id="f.41" speed="15.074868" pos="68.898942" lane="BC_0"/>
        <vehicle id="f.42" speed="16.687815" pos="42.187070" lane="BC_0"/>
        <vehicle id="f.43" speed="16.950337" pos="339.241662" lane="AB_0"/>
        <vehicle id="f.44" speed="16.372178" pos="264.415040" lane="AB_0"/>
        <vehicle id="f.45" speed="17.103650" pos="188.984102" lane="AB_0"/>
        <vehicle id="f.46" speed="15.597513" pos="98.789006" lane="AB_0"/>
        <vehicle id="f.47" speed="8.173636" pos="26.160914" lane="AB_0"/>
    </timestep>
    <timestep time="245.000">
        <vehicle id="f.31" speed="17.991147" pos="133.058950" lane="CD_0"/>
        <vehicle id="f.32" speed="15.590187" pos="100.389348" lane="CD_0"/>
        <vehicle id="f.33" speed="16.054323" pos="75.855662" lane="CD_0"/>
        <vehicle id="f.34" speed="15.423706" pos="49.178731" lane="CD_0"/>
        <vehicle id="f.35" speed="14.441350" pos="22.661612" lane="CD_0"/>
        <vehicle id="f.36" speed="12.542698" pos="297.951734" lane="BC_0"/>
        <vehicle id="f.37" speed="10.922556" pos="275.568869" lane="BC_0"/>
        <vehicle id="f.38" speed="9.990221" pos="253.945113" lane="BC_0"/>
        <vehicle id="f.39" speed="14.995209" pos="205.598966" lane="BC_0"/>
        <vehicle id="f.40" speed="13.468519" pos="180.582920" lane="BC_0"/>
        <vehicle id="f.41" speed="15.642433" pos="84.541374" lane="BC_0"/>
        <vehicle id="f.42" speed="15.448034" pos="57.635104" lane="BC_0"/>
        <vehicle id="f.43" speed="17.293664" pos="356.535325" lane="AB_0"/>
        <vehicle id="f.44" speed="16.714866" pos="281.129906" lane="AB_0"/>
        <vehicle id="f.45" speed="17.243574" pos="206.227677" lane="AB_0"/>
        <vehicle id="f.46" speed="15.929810" pos="114.718815" lane="AB_0"/>
        <vehicle id="f.47" speed="9.862392" pos="36.023306" lane="AB_0"/>
        <vehicle id="f.48" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="246.000">
        <vehicle id="f.31" speed="18.134242" pos="151.193192" lane="CD_0"/>
        <vehicle id="f.32" speed="15.984369" pos="116.373717" lane="CD_0"/>
        <vehicle id="f.33" speed="15.719174" pos="91.574836" lane="CD_0"/>
        <vehicle id="f.34" speed="15.334607" pos="64.513338" lane="CD_0"/>
        <vehicle id="f.35" speed="15.214049" pos="37.875661" lane="CD_0"/>
        <vehicle id="f.36" speed="13.989185" pos="11.940919" lane="CD_0"/>
        <vehicle id="f.37" speed="12.258553" pos="287.827421" lane="BC_0"/>
        <vehicle id="f.38" speed="11.752411" pos="265.697525" lane="BC_0"/>
        <vehicle id="f.39" speed="13.928074" pos="219.527040" lane="BC_0"/>
        <vehicle id="f.40" speed="14.767608" pos="195.350528" lane="BC_0"/>
        <vehicle id="f.41" speed="15.800157" pos="100.341531" lane="BC_0"/>
        <vehicle id="f.42" speed="16.570360" pos="74.205464" lane="BC_0"/>
        <vehicle id="f.43" speed="16.360775" pos="372.896100" lane="AB_0"/>
        <vehicle id="f.44" speed="16.729812" pos="297.859718" lane="AB_0"/>
        <vehicle id="f.45" speed="17.904591" pos="224.132267" lane="AB_0"/>
        <vehicle id="f.46" speed="16.541251" pos="131.260067" lane="AB_0"/>
        <vehicle id="f.47" speed="11.871018" pos="47.894324" lane="AB_0"/>
        <vehicle id="f.48" speed="1.312857" pos="6.412857" lane="AB_0"/>
    </timestep>
    <timestep time="247.000">
        <vehicle id="f.31" speed="18.763189" pos="169.956381" lane="CD_0"/>
        <vehicle id="f.32" speed="16.415740" pos="132.789457" lane="CD_0"/>
        <vehicle id="f.33" speed="15.543872" pos="107.118708" lane="CD_0"/>
        <vehicle id="f.34" speed="16.283382" pos="80.796720" lane="CD_0"/>
        <vehicle id="f.35" speed="15.446368" pos="53.322029" lane="CD_0"/>
        <vehicle id="f.36" speed="15.191271" pos="27.132190" lane="CD_0"/>
        <vehicle id="f.37" speed="14.629533" pos="2.456954" lane="CD_0"/>
        <vehicle id="f.38" speed="13.035711" pos="278.733236" lane="BC_0"/>
        <vehicle id="f.39" speed="14.248159" pos="233.775199" lane="BC_0"/>
        <vehicle id="f.40" speed="14.524690" pos="209.875218" lane="BC_0"/>
        <vehicle id="f.41" speed="15.730540" pos="116.072071" lane="BC_0"/>
        <vehicle id="f.42" speed="16.412171" pos="90.617634" lane="BC_0"/>
        <vehicle id="f.43" speed="13.129882" pos="386.025982" lane="AB_0"/>
        <vehicle id="f.44" speed="17.290357" pos="315.150075" lane="AB_0"/>
        <vehicle id="f.45" speed="17.300347" pos="241.432614" lane="AB_0"/>
        <vehicle id="f.46" speed="16.362704" pos="147.622771" lane="AB_0"/>
        <vehicle id="f.47" speed="14.328727" pos="62.223051" lane="AB_0"/>
        <vehicle id="f.48" speed="3.395619" pos="9.808476" lane="AB_0"/>
    </timestep>
    <timestep time="248.000">
        <vehicle id="f.31" speed="18.353842" pos="188.310223" lane="CD_0"/>
        <vehicle id="f.32" speed="15.948376" pos="148.737834" lane="CD_0"/>
        <vehicle id="f.33" speed="15.874120" pos="122.992828" lane="CD_0"/>
        <vehicle id="f.34" speed="16.189230" pos="96.985950" lane="CD_0"/>
        <vehicle id="f.35" speed="16.465041" pos="69.787069" lane="CD_0"/>
        <vehicle id="f.36" speed="16.047862" pos="43.180051" lane="CD_0"/>
        <vehicle id="f.37" speed="14.411582" pos="16.868536" lane="CD_0"/>
        <vehicle id="f.38" speed="14.167223" pos="292.900459" lane="BC_0"/>
        <vehicle id="f.39" speed="14.836907" pos="248.612106" lane="BC_0"/>
        <vehicle id="f.40" speed="13.706547" pos="223.581766" lane="BC_0"/>
        <vehicle id="f.41" speed="15.800626" pos="131.872697" lane="BC_0"/>
        <vehicle id="f.42" speed="15.821886" pos="106.439520" lane="BC_0"/>
        <vehicle id="f.43" speed="8.629882" pos="394.655864" lane="AB_0"/>
        <vehicle id="f.44" speed="16.979808" pos="332.129883" lane="AB_0"/>
        <vehicle id="f.45" speed="18.111796" pos="259.544411" lane="AB_0"/>
        <vehicle id="f.46" speed="15.988738" pos="163.611509" lane="AB_0"/>
        <vehicle id="f.47" speed="15.011171" pos="77.234222" lane="AB_0"/>
        <vehicle id="f.48" speed="5.320154" pos="15.128630" lane="AB_0"/>
    </timestep>
    <timestep time="249.000">
        <vehicle id="f.31" speed="18.925132" pos="207.235355" lane="CD_0"/>
        <vehicle id="f.32" speed="15.815489" pos="164.553322" lane="CD_0"/>
        <vehicle id="f.33" speed="15.301297" pos="138.294125" lane="CD_0"/>
        <vehicle id="f.34" speed="15.311867" pos="112.297817" lane="CD_0"/>
        <vehicle id="f.35" speed="15.814847" pos="85.601917" lane="CD_0"/>
        <vehicle id="f.36" speed="15.127627" pos="58.307678" lane="CD_0"/>
        <vehicle id="f.37" speed="15.498087" pos="32.366623" lane="CD_0"/>
        <vehicle id="f.38" speed="14.823459" pos="7.723918" lane="CD_0"/>
        <vehicle id="f.39" speed="14.141694" pos="262.753800" lane="BC_0"/>
        <vehicle id="f.40" speed="14.669865" pos="238.251630" lane="BC_0"/>
        <vehicle id="f.41" speed="14.717672" pos="146.590369" lane="BC_0"/>
        <vehicle id="f.42" speed="15.204408" pos="121.643929" lane="BC_0"/>
        <vehicle id="f.43" speed="4.227071" pos="398.882935" lane="AB_0"/>
        <vehicle id="f.44" speed="16.777320" pos="348.907203" lane="AB_0"/>
        <vehicle id="f.45" speed="17.048828" pos="276.593238" lane="AB_0"/>
        <vehicle id="f.46" speed="15.578193" pos="179.189702" lane="AB_0"/>
        <vehicle id="f.47" speed="14.629509" pos="91.863731" lane="AB_0"/>
        <vehicle id="f.48" speed="7.436119" pos="22.564749" lane="AB_0"/>
    </timestep>
    <timestep time="250.000">
        <vehicle id="f.31" speed="18.297061" pos="225.532416" lane="CD_0"/>
        <vehicle id="f.32" speed="15.886540" pos="180.439862" lane="CD_0"/>
        <vehicle id="f.33" speed="16.454704" pos="154.748829" lane="CD_0"/>
        <vehicle id="f.34" speed="15.549267" pos="127.847085" lane="CD_0"/>
        <vehicle id="f.35" speed="16.276445" pos="101.878362" lane="CD_0"/>
        <vehicle id="f.36" speed="15.561469" pos="73.869147" lane="CD_0"/>
        <vehicle id="f.37" speed="15.539146" pos="47.905769" lane="CD_0"/>
        <vehicle id="f.38" speed="14.632045" pos="22.355963" lane="CD_0"/>
        <vehicle id="f.39" speed="14.948892" pos="277.702692" lane="BC_0"/>
        <vehicle id="f.40" speed="13.615029" pos="251.866659" lane="BC_0"/>
        <vehicle id="f.41" speed="15.037308" pos="161.627677" lane="BC_0"/>
        <vehicle id="f.42" speed="14.720865" pos="136.364794" lane="BC_0"/>
        <vehicle id="f.43" speed="0.090247" pos="398.973182" lane="AB_0"/>
        <vehicle id="f.44" speed="16.632332" pos="365.539536" lane="AB_0"/>
        <vehicle id="f.45" speed="17.787475" pos="294.380714" lane="AB_0"/>
        <vehicle id="f.46" speed="15.572290" pos="194.761992" lane="AB_0"/>
        <vehicle id="f.47" speed="14.334386" pos="106.198116" lane="AB_0"/>
        <vehicle id="f.48" speed="8.740370" pos="31.305118" lane="AB_0"/>
    </timestep>
    <timestep time="251.000">
        <vehicle id="f.31" speed="18.087361" pos="243.619777" lane="CD_0"/>
        <vehicle id="f.32" speed="16.050522" pos="196.490384" lane="CD_0"/>
        <vehicle id="f.33" speed="16.174571" pos="170.923401" lane="CD_0"/>
        <vehicle id="f.34" speed="16.122918" pos="143.970002" lane="CD_0"/>
        <vehicle id="f.35" speed="15.373889" pos="117.252251" lane="CD_0"/>
        <vehicle id="f.36" speed="15.097327" pos="88.966474" lane="CD_0"/>
        <vehicle id="f.37" speed="15.460169" pos="63.365938" lane="CD_0"/>
        <vehicle id="f.38" speed="15.229984" pos="37.585947" lane="CD_0"/>
        <vehicle id="f.39" speed="14.573890" pos="292.276582" lane="BC_0"/>
        <vehicle id="f.40" speed="15.728571" pos="267.595230" lane="BC_0"/>
        <vehicle id="f.41" speed="15.352669" pos="176.980346" lane="BC_0"/>
        <vehicle id="f.42" speed="14.588235" pos="150.953029" lane="BC_0"/>
        <vehicle id="f.43" speed="0.016647" pos="398.989830" lane="AB_0"/>
        <vehicle id="f.44" speed="12.352245" pos="377.891781" lane="AB_0"/>
        <vehicle id="f.45" speed="16.866092" pos="311.246805" lane="AB_0"/>
        <vehicle id="f.46" speed="15.692041" pos="210.454033" lane="AB_0"/>
        <vehicle id="f.47" speed="14.027832" pos="120.225948" lane="AB_0"/>
        <vehicle id="f.48" speed="10.878634" pos="42.183752" lane="AB_0"/>
    </timestep>
    <timestep time="252.000">
        <vehicle id="f.31" speed="18.942719" pos="262.562496" lane="CD_0"/>
        <vehicle id="f.32" speed="16.264280" pos="212.754664" lane="CD_0"/>
        <vehicle id="f.33" speed="16.282187" pos="187.205588" lane="CD_0"/>
        <vehicle id="f.34" speed="16.359537" pos="160.329540" lane="CD_0"/>
        <vehicle id="f.35" speed="15.949509" pos="133.201760" lane="CD_0"/>
        <vehicle id="f.36" speed="16.155030" pos="105.121505" lane="CD_0"/>
        <vehicle id="f.37" speed="14.694600" pos="78.060539" lane="CD_0"/>
        <vehicle id="f.38" speed="16.117928" pos="53.703875" lane="CD_0"/>
        <vehicle id="f.39" speed="14.253302" pos="6.529885" lane="CD_0"/>
        <vehicle id="f.40" speed="15.198640" pos="282.793870" lane="BC_0"/>
        <vehicle id="f.41" speed="15.599890" pos="192.580236" lane="BC_0"/>
        <vehicle id="f.42" speed="16.085911" pos="167.038940" lane="BC_0"/>
        <vehicle id="f.43" speed="0.008948" pos="398.998777" lane="AB_0"/>
        <vehicle id="f.44" speed="7.997331" pos="385.889112" lane="AB_0"/>
        <vehicle id="f.45" speed="17.470576" pos="328.717382" lane="AB_0"/>
        <vehicle id="f.46" speed="16.318286" pos="226.772319" lane="AB_0"/>
        <vehicle id="f.47" speed="14.908357" pos="135.134305" lane="AB_0"/>
        <vehicle id="f.48" speed="12.549320" pos="54.733073" lane="AB_0"/>
    </timestep>
    <timestep time="253.000">
        <vehicle id="f.31" speed="18.495279" pos="281.057775" lane="CD_0"/>
        <vehicle id="f.32" speed="15.580495" pos="228.335160" lane="CD_0"/>
        <vehicle id="f.33" speed="16.387931" pos="203.593519" lane="CD_0"/>
        <vehicle id="f.34" speed="15.985941" pos="176.315481" lane="CD_0"/>
        <vehicle id="f.35" speed="16.150201" pos="149.351961" lane="CD_0"/>
        <vehicle id="f.36" speed="15.259890" pos="120.381395" lane="CD_0"/>
        <vehicle id="f.37" speed="16.603582" pos="94.664121" lane="CD_0"/>
        <vehicle id="f.38" speed="14.327151" pos="68.031026" lane="CD_0"/>
        <vehicle id="f.39" speed="14.377708" pos="20.907593" lane="CD_0"/>
        <vehicle id="f.40" speed="13.807364" pos="296.601234" lane="BC_0"/>
        <vehicle id="f.41" speed="14.929849" pos="207.510085" lane="BC_0"/>
        <vehicle id="f.42" speed="15.932447" pos="182.971387" lane="BC_0"/>
        <vehicle id="f.43" speed="0.000166" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="4.301399" pos="390.190511" lane="AB_0"/>
        <vehicle id="f.45" speed="17.350546" pos="346.067928" lane="AB_0"/>
        <vehicle id="f.46" speed="16.294406" pos="243.066725" lane="AB_0"/>
        <vehicle id="f.47" speed="14.063116" pos="149.197422" lane="AB_0"/>
        <vehicle id="f.48" speed="13.934432" pos="68.667505" lane="AB_0"/>
    </timestep>
    <timestep time="254.000">
        <vehicle id="f.32" speed="16.360960" pos="244.696119" lane="CD_0"/>
        <vehicle id="f.33" speed="14.967837" pos="218.561357" lane="CD_0"/>
        <vehicle id="f.34" speed="15.317728" pos="191.633209" lane="CD_0"/>
        <vehicle id="f.35" speed="16.835737" pos="166.187698" lane="CD_0"/>
        <vehicle id="f.36" speed="15.202306" pos="135.583701" lane="CD_0"/>
        <vehicle id="f.37" speed="15.560740" pos="110.224861" lane="CD_0"/>
        <vehicle id="f.38" speed="16.894244" pos="84.925270" lane="CD_0"/>
        <vehicle id="f.39" speed="14.250199" pos="35.157792" lane="CD_0"/>
        <vehicle id="f.40" speed="14.263534" pos="10.864769" lane="CD_0"/>
        <vehicle id="f.41" speed="15.335220" pos="222.845305" lane="BC_0"/>
        <vehicle id="f.42" speed="14.702101" pos="197.673487" lane="BC_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.998721" pos="391.189232" lane="AB_0"/>
        <vehicle id="f.45" speed="15.133778" pos="361.201706" lane="AB_0"/>
        <vehicle id="f.46" speed="16.172375" pos="259.239100" lane="AB_0"/>
        <vehicle id="f.47" speed="14.161898" pos="163.359319" lane="AB_0"/>
        <vehicle id="f.48" speed="14.514824" pos="83.182329" lane="AB_0"/>
    </timestep>
    <timestep time="255.000">
        <vehicle id="f.32" speed="16.568944" pos="261.265063" lane="CD_0"/>
        <vehicle id="f.33" speed="16.468497" pos="235.029854" lane="CD_0"/>
        <vehicle id="f.34" speed="15.245205" pos="206.878414" lane="CD_0"/>
        <vehicle id="f.35" speed="15.441385" pos="181.629083" lane="CD_0"/>
        <vehicle id="f.36" speed="16.122935" pos="151.706637" lane="CD_0"/>
        <vehicle id="f.37" speed="15.516310" pos="125.741171" lane="CD_0"/>
        <vehicle id="f.38" speed="15.839309" pos="100.764579" lane="CD_0"/>
        <vehicle id="f.39" speed="14.369424" pos="49.527216" lane="CD_0"/>
        <vehicle id="f.40" speed="14.382713" pos="25.247482" lane="CD_0"/>
        <vehicle id="f.41" speed="15.338501" pos="238.183806" lane="BC_0"/>
        <vehicle id="f.42" speed="14.625106" pos="212.298593" lane="BC_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.162220" pos="391.351453" lane="AB_0"/>
        <vehicle id="f.45" speed="10.940507" pos="372.142213" lane="AB_0"/>
        <vehicle id="f.46" speed="15.895024" pos="275.134125" lane="AB_0"/>
        <vehicle id="f.47" speed="14.592750" pos="177.952069" lane="AB_0"/>
        <vehicle id="f.48" speed="13.693247" pos="96.875576" lane="AB_0"/>
    </timestep>
    <timestep time="256.000">
        <vehicle id="f.32" speed="15.953193" pos="277.218257" lane="CD_0"/>
        <vehicle id="f.33" speed="16.163716" pos="251.193569" lane="CD_0"/>
        <vehicle id="f.34" speed="16.169041" pos="223.047455" lane="CD_0"/>
        <vehicle id="f.35" speed="14.989831" pos="196.618914" lane="CD_0"/>
        <vehicle id="f.36" speed="15.656355" pos="167.362991" lane="CD_0"/>
        <vehicle id="f.37" speed="16.498856" pos="142.240027" lane="CD_0"/>
        <vehicle id="f.38" speed="15.403855" pos="116.168434" lane="CD_0"/>
        <vehicle id="f.39" speed="13.726353" pos="63.253569" lane="CD_0"/>
        <vehicle id="f.40" speed="14.227345" pos="39.474827" lane="CD_0"/>
        <vehicle id="f.41" speed="15.856920" pos="254.040726" lane="BC_0"/>
        <vehicle id="f.42" speed="15.255915" pos="227.554508" lane="BC_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.128361" pos="391.479813" lane="AB_0"/>
        <vehicle id="f.45" speed="7.603703" pos="379.745916" lane="AB_0"/>
        <vehicle id="f.46" speed="15.951585" pos="291.085710" lane="AB_0"/>
        <vehicle id="f.47" speed="14.969916" pos="192.921985" lane="AB_0"/>
        <vehicle id="f.48" speed="14.189662" pos="111.065238" lane="AB_0"/>
    </timestep>
    <timestep time="257.000">
        <vehicle id="f.32" speed="16.350233" pos="293.568490" lane="CD_0"/>
        <vehicle id="f.33" speed="15.344338" pos="266.537908" lane="CD_0"/>
        <vehicle id="f.34" speed="15.369900" pos="238.417355" lane="CD_0"/>
        <vehicle id="f.35" speed="16.613195" pos="213.232109" lane="CD_0"/>
        <vehicle id="f.36" speed="16.153474" pos="183.516465" lane="CD_0"/>
        <vehicle id="f.37" speed="15.737706" pos="157.977733" lane="CD_0"/>
        <vehicle id="f.38" speed="16.519125" pos="132.687560" lane="CD_0"/>
        <vehicle id="f.39" speed="13.759352" pos="77.012921" lane="CD_0"/>
        <vehicle id="f.40" speed="13.780930" pos="53.255757" lane="CD_0"/>
        <vehicle id="f.41" speed="15.303828" pos="269.344554" lane="BC_0"/>
        <vehicle id="f.42" speed="15.424533" pos="242.979041" lane="BC_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.014449" pos="391.494262" lane="AB_0"/>
        <vehicle id="f.45" speed="3.103703" pos="382.849619" lane="AB_0"/>
        <vehicle id="f.46" speed="15.839219" pos="306.924929" lane="AB_0"/>
        <vehicle id="f.47" speed="13.760231" pos="206.682216" lane="AB_0"/>
        <vehicle id="f.48" speed="13.885770" pos="124.951008" lane="AB_0"/>
    </timestep>
    <timestep time="258.000">
        <vehicle id="f.33" speed="16.323030" pos="282.860937" lane="CD_0"/>
        <vehicle id="f.34" speed="15.343562" pos="253.760917" lane="CD_0"/>
        <vehicle id="f.35" speed="15.489948" pos="228.722057" lane="CD_0"/>
        <vehicle id="f.36" speed="15.995360" pos="199.511824" lane="CD_0"/>
        <vehicle id="f.37" speed="16.133278" pos="174.111011" lane="CD_0"/>
        <vehicle id="f.38" speed="15.757365" pos="148.444925" lane="CD_0"/>
        <vehicle id="f.39" speed="14.130272" pos="91.143193" lane="CD_0"/>
        <vehicle id="f.40" speed="13.790362" pos="67.046119" lane="CD_0"/>
        <vehicle id="f.41" speed="15.833320" pos="285.177874" lane="BC_0"/>
        <vehicle id="f.42" speed="16.139575" pos="259.118616" lane="BC_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.003448" pos="391.497709" lane="AB_0"/>
        <vehicle id="f.45" speed="1.087150" pos="383.936769" lane="AB_0"/>
        <vehicle id="f.46" speed="15.918017" pos="322.842945" lane="AB_0"/>
        <vehicle id="f.47" speed="14.870739" pos="221.552955" lane="AB_0"/>
        <vehicle id="f.48" speed="14.512073" pos="139.463080" lane="AB_0"/>
    </timestep>
    <timestep time="259.000">
        <vehicle id="f.34" speed="15.385800" pos="269.146717" lane="CD_0"/>
        <vehicle id="f.35" speed="15.277578" pos="243.999635" lane="CD_0"/>
        <vehicle id="f.36" speed="16.107088" pos="215.618912" lane="CD_0"/>
        <vehicle id="f.37" speed="15.640277" pos="189.751287" lane="CD_0"/>
        <vehicle id="f.38" speed="15.467960" pos="163.912885" lane="CD_0"/>
        <vehicle id="f.39" speed="14.043515" pos="105.186708" lane="CD_0"/>
        <vehicle id="f.40" speed="14.431504" pos="81.477623" lane="CD_0"/>
        <vehicle id="f.41" speed="14.824125" pos="0.001998" lane="CD_0"/>
        <vehicle id="f.42" speed="16.140812" pos="275.259428" lane="BC_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000215" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.031261" pos="383.968030" lane="AB_0"/>
        <vehicle id="f.46" speed="15.951936" pos="338.794881" lane="AB_0"/>
        <vehicle id="f.47" speed="14.347895" pos="235.900850" lane="AB_0"/>
        <vehicle id="f.48" speed="13.781838" pos="153.244919" lane="AB_0"/>
    </timestep>
    <timestep time="260.000">
        <vehicle id="f.34" speed="15.756752" pos="284.903469" lane="CD_0"/>
        <vehicle id="f.35" speed="14.895575" pos="258.895210" lane="CD_0"/>
        <vehicle id="f.36" speed="15.918473" pos="231.537385" lane="CD_0"/>
        <vehicle id="f.37" speed="16.340996" pos="206.092284" lane="CD_0"/>
        <vehicle id="f.38" speed="15.471671" pos="179.384556" lane="CD_0"/>
        <vehicle id="f.39" speed="13.903993" pos="119.090701" lane="CD_0"/>
        <vehicle id="f.40" speed="14.135771" pos="95.613395" lane="CD_0"/>
        <vehicle id="f.41" speed="15.320688" pos="15.322686" lane="CD_0"/>
        <vehicle id="f.42" speed="14.593193" pos="289.852621" lane="BC_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.026272" pos="383.994303" lane="AB_0"/>
        <vehicle id="f.46" speed="14.914599" pos="353.709480" lane="AB_0"/>
        <vehicle id="f.47" speed="14.058720" pos="249.959571" lane="AB_0"/>
        <vehicle id="f.48" speed="13.957505" pos="167.202424" lane="AB_0"/>
    </timestep>
    <timestep time="261.000">
        <vehicle id="f.35" speed="15.602381" pos="274.497591" lane="CD_0"/>
        <vehicle id="f.36" speed="16.077036" pos="247.614421" lane="CD_0"/>
        <vehicle id="f.37" speed="16.009042" pos="222.101326" lane="CD_0"/>
        <vehicle id="f.38" speed="16.627687" pos="196.012243" lane="CD_0"/>
        <vehicle id="f.39" speed="13.991038" pos="133.081739" lane="CD_0"/>
        <vehicle id="f.40" speed="13.418933" pos="109.032328" lane="CD_0"/>
        <vehicle id="f.41" speed="15.197785" pos="30.520471" lane="CD_0"/>
        <vehicle id="f.42" speed="15.044134" pos="4.896755" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.002586" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="11.567163" pos="365.276643" lane="AB_0"/>
        <vehicle id="f.47" speed="14.957781" pos="264.917351" lane="AB_0"/>
        <vehicle id="f.48" speed="14.178882" pos="181.381306" lane="AB_0"/>
    </timestep>
    <timestep time="262.000">
        <vehicle id="f.35" speed="15.958910" pos="290.456501" lane="CD_0"/>
        <vehicle id="f.36" speed="15.187711" pos="262.802132" lane="CD_0"/>
        <vehicle id="f.37" speed="15.596541" pos="237.697867" lane="CD_0"/>
        <vehicle id="f.38" speed="16.207460" pos="212.219703" lane="CD_0"/>
        <vehicle id="f.39" speed="13.929896" pos="147.011635" lane="CD_0"/>
        <vehicle id="f.40" speed="14.207322" pos="123.239651" lane="CD_0"/>
        <vehicle id="f.41" speed="15.715021" pos="46.235492" lane="CD_0"/>
        <vehicle id="f.42" speed="15.264216" pos="20.160971" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="7.067163" pos="372.343805" lane="AB_0"/>
        <vehicle id="f.47" speed="13.854113" pos="278.771465" lane="AB_0"/>
        <vehicle id="f.48" speed="13.425639" pos="194.806945" lane="AB_0"/>
    </timestep>
    <timestep time="263.000">
        <vehicle id="f.36" speed="15.690024" pos="278.492156" lane="CD_0"/>
        <vehicle id="f.37" speed="15.513843" pos="253.211710" lane="CD_0"/>
        <vehicle id="f.38" speed="15.221224" pos="227.440927" lane="CD_0"/>
        <vehicle id="f.39" speed="14.087641" pos="161.099277" lane="CD_0"/>
        <vehicle id="f.40" speed="14.134316" pos="137.373967" lane="CD_0"/>
        <vehicle id="f.41" speed="15.047147" pos="61.282639" lane="CD_0"/>
        <vehicle id="f.42" speed="15.640391" pos="35.801362" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="3.580331" pos="375.924137" lane="AB_0"/>
        <vehicle id="f.47" speed="14.881692" pos="293.653157" lane="AB_0"/>
        <vehicle id="f.48" speed="13.615757" pos="208.422702" lane="AB_0"/>
    </timestep>
    <timestep time="264.000">
        <vehicle id="f.36" speed="14.990011" pos="293.482167" lane="CD_0"/>
        <vehicle id="f.37" speed="15.796697" pos="269.008406" lane="CD_0"/>
        <vehicle id="f.38" speed="15.632308" pos="243.073235" lane="CD_0"/>
        <vehicle id="f.39" speed="14.913975" pos="176.013252" lane="CD_0"/>
        <vehicle id="f.40" speed="14.320861" pos="151.694828" lane="CD_0"/>
        <vehicle id="f.41" speed="15.227795" pos="76.510434" lane="CD_0"/>
        <vehicle id="f.42" speed="14.917391" pos="50.718753" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.435110" pos="376.359247" lane="AB_0"/>
        <vehicle id="f.47" speed="14.987964" pos="308.641120" lane="AB_0"/>
        <vehicle id="f.48" speed="14.239939" pos="222.662641" lane="AB_0"/>
    </timestep>
    <timestep time="265.000">
        <vehicle id="f.37" speed="14.251052" pos="283.259458" lane="CD_0"/>
        <vehicle id="f.38" speed="15.459056" pos="258.532291" lane="CD_0"/>
        <vehicle id="f.39" speed="15.003780" pos="191.017031" lane="CD_0"/>
        <vehicle id="f.40" speed="14.917669" pos="166.612497" lane="CD_0"/>
        <vehicle id="f.41" speed="14.816763" pos="91.327198" lane="CD_0"/>
        <vehicle id="f.42" speed="15.745721" pos="66.464474" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.134732" pos="376.493979" lane="AB_0"/>
        <vehicle id="f.47" speed="14.422656" pos="323.063777" lane="AB_0"/>
        <vehicle id="f.48" speed="14.167775" pos="236.830416" lane="AB_0"/>
    </timestep>
    <timestep time="266.000">
        <vehicle id="f.37" speed="16.323506" pos="299.582963" lane="CD_0"/>
        <vehicle id="f.38" speed="14.422732" pos="272.955024" lane="CD_0"/>
        <vehicle id="f.39" speed="13.803669" pos="204.820701" lane="CD_0"/>
        <vehicle id="f.40" speed="15.309729" pos="181.922226" lane="CD_0"/>
        <vehicle id="f.41" speed="14.772247" pos="106.099445" lane="CD_0"/>
        <vehicle id="f.42" speed="15.327701" pos="81.792175" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000981" pos="376.494960" lane="AB_0"/>
        <vehicle id="f.47" speed="14.686251" pos="337.750027" lane="AB_0"/>
        <vehicle id="f.48" speed="14.446313" pos="251.276729" lane="AB_0"/>
    </timestep>
    <timestep time="267.000">
        <vehicle id="f.38" speed="16.564913" pos="289.519936" lane="CD_0"/>
        <vehicle id="f.39" speed="14.112067" pos="218.932768" lane="CD_0"/>
        <vehicle id="f.40" speed="13.474252" pos="195.396478" lane="CD_0"/>
        <vehicle id="f.41" speed="14.858766" pos="120.958211" lane="CD_0"/>
        <vehicle id="f.42" speed="14.473438" pos="96.265614" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000586" pos="376.495546" lane="AB_0"/>
        <vehicle id="f.47" speed="14.329498" pos="352.079525" lane="AB_0"/>
        <vehicle id="f.48" speed="14.425211" pos="265.701940" lane="AB_0"/>
    </timestep>
    <timestep time="268.000">
        <vehicle id="f.39" speed="14.621604" pos="233.554372" lane="CD_0"/>
        <vehicle id="f.40" speed="13.295347" pos="208.691825" lane="CD_0"/>
        <vehicle id="f.41" speed="14.765809" pos="135.724020" lane="CD_0"/>
        <vehicle id="f.42" speed="15.196630" pos="111.462243" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000307" pos="376.495853" lane="AB_0"/>
        <vehicle id="f.47" speed="9.829498" pos="361.909023" lane="AB_0"/>
        <vehicle id="f.48" speed="13.830911" pos="279.532851" lane="AB_0"/>
    </timestep>
    <timestep time="269.000">
        <vehicle id="f.39" speed="14.292037" pos="247.846409" lane="CD_0"/>
        <vehicle id="f.40" speed="14.408693" pos="223.100518" lane="CD_0"/>
        <vehicle id="f.41" speed="15.839966" pos="151.563986" lane="CD_0"/>
        <vehicle id="f.42" speed="14.019343" pos="125.481587" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000000" pos="376.495853" lane="AB_0"/>
        <vehicle id="f.47" speed="5.329498" pos="367.238520" lane="AB_0"/>
        <vehicle id="f.48" speed="14.050032" pos="293.582882" lane="AB_0"/>
    </timestep>
    <timestep time="270.000">
        <vehicle id="f.39" speed="14.940598" pos="262.787008" lane="CD_0"/>
        <vehicle id="f.40" speed="14.431483" pos="237.532001" lane="CD_0"/>
        <vehicle id="f.41" speed="15.606317" pos="167.170303" lane="CD_0"/>
        <vehicle id="f.42" speed="16.388139" pos="141.869726" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000000" pos="376.495853" lane="AB_0"/>
        <vehicle id="f.47" speed="1.031221" pos="368.269741" lane="AB_0"/>
        <vehicle id="f.48" speed="13.406606" pos="306.989488" lane="AB_0"/>
    </timestep>
    <timestep time="271.000">
        <vehicle id="f.39" speed="15.008877" pos="277.795884" lane="CD_0"/>
        <vehicle id="f.40" speed="15.294892" pos="252.826894" lane="CD_0"/>
        <vehicle id="f.41" speed="15.861523" pos="183.031826" lane="CD_0"/>
        <vehicle id="f.42" speed="15.456906" pos="157.326632" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000000" pos="376.495853" lane="AB_0"/>
        <vehicle id="f.47" speed="0.495757" pos="368.765498" lane="AB_0"/>
        <vehicle id="f.48" speed="13.710665" pos="320.700153" lane="AB_0"/>
    </timestep>
    <timestep time="272.000">
        <vehicle id="f.39" speed="14.163382" pos="291.959266" lane="CD_0"/>
        <vehicle id="f.40" speed="15.299237" pos="268.126131" lane="CD_0"/>
        <vehicle id="f.41" speed="15.512491" pos="198.544316" lane="CD_0"/>
        <vehicle id="f.42" speed="15.908467" pos="173.235099" lane="CD_0"/>
        <vehicle id="f.43" speed="0.000000" pos="398.998943" lane="AB_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000000" pos="376.495853" lane="AB_0"/>
        <vehicle id="f.47" speed="0.150810" pos="368.916308" lane="AB_0"/>
        <vehicle id="f.48" speed="13.416299" pos="334.116452" lane="AB_0"/>
    </timestep>
    <timestep time="273.000">
        <vehicle id="f.40" speed="14.666641" pos="282.792772" lane="CD_0"/>
        <vehicle id="f.41" speed="15.918991" pos="214.463307" lane="CD_0"/>
        <vehicle id="f.42" speed="15.900227" pos="189.135326" lane="CD_0"/>
        <vehicle id="f.43" speed="1.697820" pos="0.696764" lane="BC_0"/>
        <vehicle id="f.44" speed="0.000000" pos="391.497925" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000000" pos="376.495853" lane="AB_0"/>
        <vehicle id="f.47" speed="0.062125" pos="368.978433" lane="AB_0"/>
        <vehicle id="f.48" speed="12.786588" pos="346.903040" lane="AB_0"/>
    </timestep>
    <timestep time="274.000">
        <vehicle id="f.41" speed="15.407108" pos="229.870415" lane="CD_0"/>
        <vehicle id="f.42" speed="15.263988" pos="204.399314" lane="CD_0"/>
        <vehicle id="f.43" speed="3.395964" pos="4.092727" lane="BC_0"/>
        <vehicle id="f.44" speed="0.945172" pos="392.443097" lane="AB_0"/>
        <vehicle id="f.45" speed="0.000000" pos="383.996889" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000000" pos="376.495853" lane="AB_0"/>
        <vehicle id="f.47" speed="0.012025" pos="368.990458" lane="AB_0"/>
        <vehicle id="f.48" speed="9.282666" pos="356.185706" lane="AB_0"/>
    </timestep>
    <timestep time="275.000">
        <vehicle id="f.41" speed="14.935847" pos="244.806261" lane="CD_0"/>
        <vehicle id="f.42" speed="15.534243" pos="219.933557" lane="CD_0"/>
        <vehicle id="f.43" speed="5.480285" pos="9.573012" lane="BC_0"/>
        <vehicle id="f.44" speed="3.416398" pos="395.859494" lane="AB_0"/>
        <vehicle id="f.45" speed="0.590972" pos="384.587861" lane="AB_0"/>
        <vehicle id="f.46" speed="0.000000" pos="376.495853" lane="AB_0"/>
        <vehicle id="f.47" speed="0.002616" pos="368.993074" lane="AB_0"/>
        <vehicle id="f.48" speed="4.853423" pos="361.039129" lane="AB_0"/>
    </timestep>
    <timestep time="276.000">
        <vehicle id="f.41" speed="15.722070" pos="260.528331" lane="CD_0"/>
        <vehicle id="f.42" speed="15.180349" pos="235.113906" lane="CD_0"/>
        <vehicle id="f.43" speed="7.019760" pos="16.592773" lane="BC_0"/>
        <vehicle id="f.44" speed="5.005626" pos="0.865121" lane="BC_0"/>
        <vehicle id="f.45" speed="3.108516" pos="387.696377" lane="AB_0"/>
        <vehicle id="f.46" speed="0.556260" pos="377.052114" lane="AB_0"/>
        <vehicle id="f.47" speed="0.001542" pos="368.994615" lane="AB_0"/>
        <vehicle id="f.48" speed="0.353423" pos="361.392552" lane="AB_0"/>
    </timestep>
    <timestep time="277.000">
        <vehicle id="f.41" speed="15.850754" pos="276.379085" lane="CD_0"/>
        <vehicle id="f.42" speed="15.390597" pos="250.504504" lane="CD_0"/>
        <vehicle id="f.43" speed="9.019077" pos="25.611850" lane="BC_0"/>
        <vehicle id="f.44" speed="7.335527" pos="8.200648" lane="BC_0"/>
        <vehicle id="f.45" speed="4.318932" pos="392.015308" lane="AB_0"/>
        <vehicle id="f.46" speed="2.386456" pos="379.438569" lane="AB_0"/>
        <vehicle id="f.47" speed="0.482075" pos="369.476691" lane="AB_0"/>
        <vehicle id="f.48" speed="0.081480" pos="361.474032" lane="AB_0"/>
    </timestep>
    <timestep time="278.000">
        <vehicle id="f.41" speed="14.921098" pos="291.300183" lane="CD_0"/>
        <vehicle id="f.42" speed="15.693770" pos="266.198273" lane="CD_0"/>
        <vehicle id="f.43" speed="11.191972" pos="36.803822" lane="BC_0"/>
        <vehicle id="f.44" speed="8.026911" pos="16.227559" lane="BC_0"/>
        <vehicle id="f.45" speed="5.884294" pos="397.899603" lane="AB_0"/>
        <vehicle id="f.46" speed="4.106941" pos="383.545510" lane="AB_0"/>
        <vehicle id="f.47" speed="2.388543" pos="371.865234" lane="AB_0"/>
        <vehicle id="f.48" speed="0.494281" pos="361.968313" lane="AB_0"/>
    </timestep>
    <timestep time="279.000">
        <vehicle id="f.42" speed="14.402458" pos="280.600731" lane="CD_0"/>
        <vehicle id="f.43" speed="12.539201" pos="49.343022" lane="BC_0"/>
        <vehicle id="f.44" speed="9.721562" pos="25.949121" lane="BC_0"/>
        <vehicle id="f.45" speed="7.424003" pos="5.323605" lane="BC_0"/>
        <vehicle id="f.46" speed="6.167905" pos="389.713415" lane="AB_0"/>
        <vehicle id="f.47" speed="3.091711" pos="374.956945" lane="AB_0"/>
        <vehicle id="f.48" speed="2.201727" pos="364.170040" lane="AB_0"/>
    </timestep>
    <timestep time="280.000">
        <vehicle id="f.42" speed="16.436756" pos="297.037488" lane="CD_0"/>
        <vehicle id="f.43" speed="14.670506" pos="64.013528" lane="BC_0"/>
        <vehicle id="f.44" speed="11.363446" pos="37.312567" lane="BC_0"/>
        <vehicle id="f.45" speed="9.830442" pos="15.154047" lane="BC_0"/>
        <vehicle id="f.46" speed="7.257147" pos="396.970562" lane="AB_0"/>
        <vehicle id="f.47" speed="5.076114" pos="380.033059" lane="AB_0"/>
        <vehicle id="f.48" speed="2.852584" pos="367.022624" lane="AB_0"/>
    </timestep>
    <timestep time="281.000">
        <vehicle id="f.43" speed="16.181724" pos="80.195251" lane="BC_0"/>
        <vehicle id="f.44" speed="13.467916" pos="50.780483" lane="BC_0"/>
        <vehicle id="f.45" speed="12.378195" pos="27.532243" lane="BC_0"/>
        <vehicle id="f.46" speed="8.641881" pos="5.612444" lane="BC_0"/>
        <vehicle id="f.47" speed="6.915309" pos="386.948368" lane="AB_0"/>
        <vehicle id="f.48" speed="4.904499" pos="371.927123" lane="AB_0"/>
    </timestep>
    <timestep time="282.000">
        <vehicle id="f.43" speed="16.577165" pos="96.772416" lane="BC_0"/>
        <vehicle id="f.44" speed="15.700020" pos="66.480504" lane="BC_0"/>
        <vehicle id="f.45" speed="13.168601" pos="40.700844" lane="BC_0"/>
        <vehicle id="f.46" speed="11.193634" pos="16.806078" lane="BC_0"/>
        <vehicle id="f.47" speed="8.858788" pos="395.807156" lane="AB_0"/>
        <vehicle id="f.48" speed="6.035352" pos="377.962476" lane="AB_0"/>
    </timestep>
    <timestep time="283.000">
        <vehicle id="f.43" speed="17.195981" pos="113.968397" lane="BC_0"/>
        <vehicle id="f.44" speed="16.485888" pos="82.966392" lane="BC_0"/>
        <vehicle id="f.45" speed="14.898143" pos="55.598987" lane="BC_0"/>
        <vehicle id="f.46" speed="13.456577" pos="30.262655" lane="BC_0"/>
        <vehicle id="f.47" speed="10.939147" pos="6.746303" lane="BC_0"/>
        <vehicle id="f.48" speed="8.038862" pos="386.001338" lane="AB_0"/>
    </timestep>
    <timestep time="284.000">
        <vehicle id="f.43" speed="17.093744" pos="131.062141" lane="BC_0"/>
        <vehicle id="f.44" speed="16.348930" pos="99.315322" lane="BC_0"/>
        <vehicle id="f.45" speed="16.941412" pos="72.540399" lane="BC_0"/>
        <vehicle id="f.46" speed="14.354105" pos="44.616759" lane="BC_0"/>
        <vehicle id="f.47" speed="12.394387" pos="19.140689" lane="BC_0"/>
        <vehicle id="f.48" speed="10.367614" pos="396.368952" lane="AB_0"/>
    </timestep>
    <timestep time="285.000">
        <vehicle id="f.43" speed="16.419522" pos="147.481663" lane="BC_0"/>
        <vehicle id="f.44" speed="16.603518" pos="115.918840" lane="BC_0"/>
        <vehicle id="f.45" speed="16.159303" pos="88.699702" lane="BC_0"/>
        <vehicle id="f.46" speed="15.652592" pos="60.269351" lane="BC_0"/>
        <vehicle id="f.47" speed="14.456833" pos="33.597522" lane="BC_0"/>
        <vehicle id="f.48" speed="12.126343" pos="8.495295" lane="BC_0"/>
    </timestep>
    <timestep time="286.000">
        <vehicle id="f.43" speed="16.771797" pos="164.253460" lane="BC_0"/>
        <vehicle id="f.44" speed="16.431566" pos="132.350406" lane="BC_0"/>
        <vehicle id="f.45" speed="16.417323" pos="105.117025" lane="BC_0"/>
        <vehicle id="f.46" speed="15.552530" pos="75.821881" lane="BC_0"/>
        <vehicle id="f.47" speed="14.125892" pos="47.723414" lane="BC_0"/>
        <vehicle id="f.48" speed="13.319927" pos="21.815222" lane="BC_0"/>
    </timestep>
    <timestep time="287.000">
        <vehicle id="f.43" speed="16.766101" pos="181.019561" lane="BC_0"/>
        <vehicle id="f.44" speed="17.329041" pos="149.679447" lane="BC_0"/>
        <vehicle id="f.45" speed="16.122697" pos="121.239722" lane="BC_0"/>
        <vehicle id="f.46" speed="16.620582" pos="92.442463" lane="BC_0"/>
        <vehicle id="f.47" speed="13.967296" pos="61.690710" lane="BC_0"/>
        <vehicle id="f.48" speed="13.883209" pos="35.698432" lane="BC_0"/>
    </timestep>
    <timestep time="288.000">
        <vehicle id="f.43" speed="16.446298" pos="197.465860" lane="BC_0"/>
        <vehicle id="f.44" speed="17.058171" pos="166.737618" lane="BC_0"/>
        <vehicle id="f.45" speed="17.686741" pos="138.926463" lane="BC_0"/>
        <vehicle id="f.46" speed="16.507653" pos="108.950116" lane="BC_0"/>
        <vehicle id="f.47" speed="14.843286" pos="76.533996" lane="BC_0"/>
        <vehicle id="f.48" speed="14.420193" pos="50.118625" lane="BC_0"/>
    </timestep>
    <timestep time="289.000">
        <vehicle id="f.43" speed="16.490162" pos="213.956022" lane="BC_0"/>
        <vehicle id="f.44" speed="16.929846" pos="183.667464" lane="BC_0"/>
        <vehicle id="f.45" speed="16.625482" pos="155.551945" lane="BC_0"/>
        <vehicle id="f.46" speed="16.528107" pos="125.478223" lane="BC_0"/>
        <vehicle id="f.47" speed="13.929234" pos="90.463230" lane="BC_0"/>
        <vehicle id="f.48" speed="14.215309" pos="64.333933" lane="BC_0"/>
    </timestep>
    <timestep time="290.000">
        <vehicle id="f.43" speed="16.312004" pos="230.268026" lane="BC_0"/>
        <vehicle id="f.44" speed="16.798314" pos="200.465777" lane="BC_0"/>
        <vehicle id="f.45" speed="16.766418" pos="172.318363" lane="BC_0"/>
        <vehicle id="f.46" speed="16.539802" pos="142.018025" lane="BC_0"/>
        <vehicle id="f.47" speed="14.863689" pos="105.326919" lane="BC_0"/>
        <vehicle id="f.48" speed="14.234558" pos="78.568491" lane="BC_0"/>
    </timestep>
    <timestep time="291.000">
        <vehicle id="f.43" speed="16.820520" pos="247.088545" lane="BC_0"/>
        <vehicle id="f.44" speed="17.112506" pos="217.578283" lane="BC_0"/>
        <vehicle id="f.45" speed="17.737934" pos="190.056297" lane="BC_0"/>
        <vehicle id="f.46" speed="16.450897" pos="158.468922" lane="BC_0"/>
        <vehicle id="f.47" speed="14.668367" pos="119.995285" lane="BC_0"/>
        <vehicle id="f.48" speed="13.460985" pos="92.029476" lane="BC_0"/>
    </timestep>
    <timestep time="292.000">
        <vehicle id="f.43" speed="17.008284" pos="264.096830" lane="BC_0"/>
        <vehicle id="f.44" speed="17.098712" pos="234.676995" lane="BC_0"/>
        <vehicle id="f.45" speed="17.002417" pos="207.058713" lane="BC_0"/>
        <vehicle id="f.46" speed="15.600017" pos="174.068939" lane="BC_0"/>
        <vehicle id="f.47" speed="13.735864" pos="133.731149" lane="BC_0"/>
        <vehicle id="f.48" speed="13.399959" pos="105.429435" lane="BC_0"/>
    </timestep>
    <timestep time="293.000">
        <vehicle id="f.43" speed="14.479254" pos="278.576084" lane="BC_0"/>
        <vehicle id="f.44" speed="16.495274" pos="251.172269" lane="BC_0"/>
        <vehicle id="f.45" speed="17.034399" pos="224.093112" lane="BC_0"/>
        <vehicle id="f.46" speed="16.624318" pos="190.693257" lane="BC_0"/>
        <vehicle id="f.47" speed="14.081920" pos="147.813070" lane="BC_0"/>
        <vehicle id="f.48" speed="13.553661" pos="118.983096" lane="BC_0"/>
    </timestep>
    <timestep time="294.000">
        <vehicle id="f.43" speed="11.235996" pos="289.812080" lane="BC_0"/>
        <vehicle id="f.44" speed="15.422172" pos="266.594441" lane="BC_0"/>
        <vehicle id="f.45" speed="16.698347" pos="240.791459" lane="BC_0"/>
        <vehicle id="f.46" speed="15.336679" pos="206.029936" lane="BC_0"/>
        <vehicle id="f.47" speed="14.433973" pos="162.247043" lane="BC_0"/>
        <vehicle id="f.48" speed="14.610843" pos="133.593939" lane="BC_0"/>
    </timestep>
    <timestep time="295.000">
        <vehicle id="f.43" speed="13.655058" pos="3.467138" lane="CD_0"/>
        <vehicle id="f.44" speed="12.430892" pos="279.025334" lane="BC_0"/>
        <vehicle id="f.45" speed="15.238125" pos="256.029585" lane="BC_0"/>
        <vehicle id="f.46" speed="15.543974" pos="221.573910" lane="BC_0"/>
        <vehicle id="f.47" speed="14.261019" pos="176.508062" lane="BC_0"/>
        <vehicle id="f.48" speed="13.659964" pos="147.253903" lane="BC_0"/>
    </timestep>
    <timestep time="296.000">
        <vehicle id="f.43" speed="15.194861" pos="18.661999" lane="CD_0"/>
        <vehicle id="f.44" speed="14.194128" pos="293.219462" lane="BC_0"/>
        <vehicle id="f.45" speed="12.702131" pos="268.731715" lane="BC_0"/>
        <vehicle id="f.46" speed="15.709459" pos="237.283370" lane="BC_0"/>
        <vehicle id="f.47" speed="14.483105" pos="190.991168" lane="BC_0"/>
        <vehicle id="f.48" speed="13.574828" pos="160.828732" lane="BC_0"/>
    </timestep>
    <timestep time="297.000">
        <vehicle id="f.43" speed="16.894023" pos="35.556023" lane="CD_0"/>
        <vehicle id="f.44" speed="14.707450" pos="7.926912" lane="CD_0"/>
        <vehicle id="f.45" speed="13.832536" pos="282.564251" lane="BC_0"/>
        <vehicle id="f.46" speed="14.675734" pos="251.959104" lane="BC_0"/>
        <vehicle id="f.47" speed="14.909197" pos="205.900365" lane="BC_0"/>
        <vehicle id="f.48" speed="14.294257" pos="175.122989" lane="BC_0"/>
    </timestep>
    <timestep time="298.000">
        <vehicle id="f.43" speed="16.021977" pos="51.577999" lane="CD_0"/>
        <vehicle id="f.44" speed="17.247044" pos="25.173956" lane="CD_0"/>
        <vehicle id="f.45" speed="14.265454" pos="296.829705" lane="BC_0"/>
        <vehicle id="f.46" speed="15.099180" pos="267.058284" lane="BC_0"/>
        <vehicle id="f.47" speed="14.922857" pos="220.823222" lane="BC_0"/>
        <vehicle id="f.48" speed="14.182741" pos="189.305730" lane="BC_0"/>
    </timestep>
    <timestep time="299.000">
        <vehicle id="f.43" speed="16.396070" pos="67.974069" lane="CD_0"/>
        <vehicle id="f.44" speed="16.259229" pos="41.433185" lane="CD_0"/>
        <vehicle id="f.45" speed="15.947125" pos="12.776830" lane="CD_0"/>
        <vehicle id="f.46" speed="15.866441" pos="282.924725" lane="BC_0"/>
        <vehicle id="f.47" speed="14.896920" pos="235.720142" lane="BC_0"/>
        <vehicle id="f.48" speed="14.299624" pos="203.605355" lane="BC_0"/>
    </timestep>
</fcd-export>
