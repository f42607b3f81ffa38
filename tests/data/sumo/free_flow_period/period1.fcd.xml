<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="f1.0" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="f1.0" speed="2.113098" pos="7.213098" lane="e_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="f1.0" speed="3.677592" pos="10.890690" lane="e_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="f1.0" speed="5.041663" pos="15.932353" lane="e_0"/>
        <vehicle id="f1.1" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="f1.0" speed="7.403198" pos="23.335551" lane="e_0"/>
        <vehicle id="f1.1" speed="1.648408" pos="6.748408" lane="e_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="f1.0" speed="8.989600" pos="32.325151" lane="e_0"/>
        <vehicle id="f1.1" speed="3.470152" pos="10.218560" lane="e_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="f1.0" speed="10.813695" pos="43.138846" lane="e_0"/>
        <vehicle id="f1.1" speed="5.867328" pos="16.085887" lane="e_0"/>
        <vehicle id="f1.2" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="f1.0" speed="12.592304" pos="55.731150" lane="e_0"/>
        <vehicle id="f1.1" speed="8.264535" pos="24.350422" lane="e_0"/>
        <vehicle id="f1.2" speed="2.470033" pos="7.570033" lane="e_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="f1.0" speed="13.096378" pos="68.827529" lane="e_0"/>
        <vehicle id="f1.1" speed="10.267511" pos="34.617933" lane="e_0"/>
        <vehicle id="f1.2" speed="3.944004" pos="11.514036" lane="e_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="f1.0" speed="12.738066" pos="81.565594" lane="e_0"/>
        <vehicle id="f1.1" speed="12.086062" pos="46.703995" lane="e_0"/>
        <vehicle id="f1.2" speed="6.358277" pos="17.872313" lane="e_0"/>
        <vehicle id="f1.3" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="f1.0" speed="12.251393" pos="93.816987" lane="e_0"/>
        <vehicle id="f1.1" speed="13.839907" pos="60.543902" lane="e_0"/>
        <vehicle id="f1.2" speed="8.931517" pos="26.803830" lane="e_0"/>
        <vehicle id="f1.3" speed="2.526665" pos="7.626665" lane="e_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="f1.0" speed="11.911004" pos="105.727991" lane="e_0"/>
        <vehicle id="f1.1" speed="13.952871" pos="74.496772" lane="e_0"/>
        <vehicle id="f1.2" speed="10.449341" pos="37.253171" lane="e_0"/>
        <vehicle id="f1.3" speed="3.906546" pos="11.533211" lane="e_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="f1.0" speed="12.895846" pos="118.623837" lane="e_0"/>
        <vehicle id="f1.1" speed="14.890457" pos="89.387229" lane="e_0"/>
        <vehicle id="f1.2" speed="12.812969" pos="50.066140" lane="e_0"/>
        <vehicle id="f1.3" speed="5.216671" pos="16.749883" lane="e_0"/>
        <vehicle id="f1.4" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="f1.0" speed="12.933461" pos="131.557298" lane="e_0"/>
        <vehicle id="f1.1" speed="14.088743" pos="103.475972" lane="e_0"/>
        <vehicle id="f1.2" speed="15.017454" pos="65.083594" lane="e_0"/>
        <vehicle id="f1.3" speed="7.021522" pos="23.771405" lane="e_0"/>
        <vehicle id="f1.4" speed="1.917817" pos="7.017817" lane="e_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="f1.0" speed="13.162701" pos="144.719999" lane="e_0"/>
        <vehicle id="f1.1" speed="14.329940" pos="117.805912" lane="e_0"/>
        <vehicle id="f1.2" speed="16.107421" pos="81.191015" lane="e_0"/>
        <vehicle id="f1.3" speed="9.242924" pos="33.014329" lane="e_0"/>
        <vehicle id="f1.4" speed="3.835610" pos="10.853426" lane="e_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="f1.0" speed="12.376478" pos="157.096478" lane="e_0"/>
        <vehicle id="f1.1" speed="14.289803" pos="132.095715" lane="e_0"/>
        <vehicle id="f1.2" speed="15.956060" pos="97.147075" lane="e_0"/>
        <vehicle id="f1.3" speed="11.782259" pos="44.796588" lane="e_0"/>
        <vehicle id="f1.4" speed="6.055822" pos="16.909248" lane="e_0"/>
        <vehicle id="f1.5" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="f1.0" speed="11.906005" pos="169.002482" lane="e_0"/>
        <vehicle id="f1.1" speed="13.461909" pos="145.557624" lane="e_0"/>
        <vehicle id="f1.2" speed="15.834799" pos="112.981875" lane="e_0"/>
        <vehicle id="f1.3" speed="11.646977" pos="56.443565" lane="e_0"/>
        <vehicle id="f1.4" speed="8.538033" pos="25.447281" lane="e_0"/>
        <vehicle id="f1.5" speed="1.579271" pos="6.679271" lane="e_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="f1.0" speed="12.367985" pos="181.370468" lane="e_0"/>
        <vehicle id="f1.1" speed="12.992380" pos="158.550004" lane="e_0"/>
        <vehicle id="f1.2" speed="15.640201" pos="128.622076" lane="e_0"/>
        <vehicle id="f1.3" speed="11.571363" pos="68.014929" lane="e_0"/>
        <vehicle id="f1.4" speed="9.859833" pos="35.307114" lane="e_0"/>
        <vehicle id="f1.5" speed="3.409132" pos="10.088404" lane="e_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="f1.0" speed="12.565095" pos="193.935563" lane="e_0"/>
        <vehicle id="f1.1" speed="13.291426" pos="171.841430" lane="e_0"/>
        <vehicle id="f1.2" speed="14.360000" pos="142.982076" lane="e_0"/>
        <vehicle id="f1.3" speed="11.450060" pos="79.464988" lane="e_0"/>
        <vehicle id="f1.4" speed="11.575433" pos="46.882547" lane="e_0"/>
        <vehicle id="f1.5" speed="5.787451" pos="15.875855" lane="e_0"/>
        <vehicle id="f1.6" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="f1.0" speed="12.586238" pos="206.521801" lane="e_0"/>
        <vehicle id="f1.1" speed="13.156541" pos="184.997971" lane="e_0"/>
        <vehicle id="f1.2" speed="15.343057" pos="158.325133" lane="e_0"/>
        <vehicle id="f1.3" speed="11.006317" pos="90.471305" lane="e_0"/>
        <vehicle id="f1.4" speed="11.709506" pos="58.592053" lane="e_0"/>
        <vehicle id="f1.5" speed="7.132129" pos="23.007984" lane="e_0"/>
        <vehicle id="f1.6" speed="1.867725" pos="6.967725" lane="e_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="f1.0" speed="12.120970" pos="218.642771" lane="e_0"/>
        <vehicle id="f1.1" speed="12.564061" pos="197.562031" lane="e_0"/>
        <vehicle id="f1.2" speed="14.350232" pos="172.675364" lane="e_0"/>
        <vehicle id="f1.3" speed="12.219112" pos="102.690417" lane="e_0"/>
        <vehicle id="f1.4" speed="12.807394" pos="71.399447" lane="e_0"/>
        <vehicle id="f1.5" speed="9.431967" pos="32.439951" lane="e_0"/>
        <vehicle id="f1.6" speed="3.578222" pos="10.545948" lane="e_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="f1.0" speed="12.858554" pos="231.501325" lane="e_0"/>
        <vehicle id="f1.1" speed="12.035029" pos="209.597060" lane="e_0"/>
        <vehicle id="f1.2" speed="13.115204" pos="185.790569" lane="e_0"/>
        <vehicle id="f1.3" speed="12.081218" pos="114.771635" lane="e_0"/>
        <vehicle id="f1.4" speed="12.141372" pos="83.540819" lane="e_0"/>
        <vehicle id="f1.5" speed="11.388237" pos="43.828188" lane="e_0"/>
        <vehicle id="f1.6" speed="5.095069" pos="15.641017" lane="e_0"/>
        <vehicle id="f1.7" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="f1.0" speed="13.127182" pos="244.628507" lane="e_0"/>
        <vehicle id="f1.1" speed="13.148084" pos="222.745144" lane="e_0"/>
        <vehicle id="f1.2" speed="12.276400" pos="198.066968" lane="e_0"/>
        <vehicle id="f1.3" speed="11.731489" pos="126.503125" lane="e_0"/>
        <vehicle id="f1.4" speed="12.597954" pos="96.138773" lane="e_0"/>
        <vehicle id="f1.5" speed="13.751330" pos="57.579519" lane="e_0"/>
        <vehicle id="f1.6" speed="6.833790" pos="22.474807" lane="e_0"/>
        <vehicle id="f1.7" speed="1.618030" pos="6.718030" lane="e_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="f1.0" speed="12.766663" pos="257.395170" lane="e_0"/>
        <vehicle id="f1.1" speed="12.981479" pos="235.726623" lane="e_0"/>
        <vehicle id="f1.2" speed="13.567247" pos="211.634216" lane="e_0"/>
        <vehicle id="f1.3" speed="11.969544" pos="138.472668" lane="e_0"/>
        <vehicle id="f1.4" speed="12.223645" pos="108.362418" lane="e_0"/>
        <vehicle id="f1.5" speed="14.332640" pos="71.912158" lane="e_0"/>
        <vehicle id="f1.6" speed="9.193479" pos="31.668286" lane="e_0"/>
        <vehicle id="f1.7" speed="4.177323" pos="10.895353" lane="e_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="f1.0" speed="11.911427" pos="269.306597" lane="e_0"/>
        <vehicle id="f1.1" speed="12.138654" pos="247.865277" lane="e_0"/>
        <vehicle id="f1.2" speed="13.005919" pos="224.640134" lane="e_0"/>
        <vehicle id="f1.3" speed="11.655188" pos="150.127856" lane="e_0"/>
        <vehicle id="f1.4" speed="11.713019" pos="120.075437" lane="e_0"/>
        <vehicle id="f1.5" speed="14.556955" pos="86.469113" lane="e_0"/>
        <vehicle id="f1.6" speed="10.630204" pos="42.298490" lane="e_0"/>
        <vehicle id="f1.7" speed="5.572666" pos="16.468019" lane="e_0"/>
        <vehicle id="f1.8" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="f1.0" speed="12.394617" pos="281.701214" lane="e_0"/>
        <vehicle id="f1.1" speed="11.642271" pos="259.507548" lane="e_0"/>
        <vehicle id="f1.2" speed="12.135380" pos="236.775514" lane="e_0"/>
        <vehicle id="f1.3" speed="11.815365" pos="161.943221" lane="e_0"/>
        <vehicle id="f1.4" speed="12.819328" pos="132.894765" lane="e_0"/>
        <vehicle id="f1.5" speed="14.329073" pos="100.798186" lane="e_0"/>
        <vehicle id="f1.6" speed="12.975426" pos="55.273916" lane="e_0"/>
        <vehicle id="f1.7" speed="7.495582" pos="23.963601" lane="e_0"/>
        <vehicle id="f1.8" speed="2.541205" pos="7.641205" lane="e_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="f1.0" speed="11.922363" pos="293.623577" lane="e_0"/>
        <vehicle id="f1.1" speed="12.737704" pos="272.245252" lane="e_0"/>
        <vehicle id="f1.2" speed="11.740631" pos="248.516146" lane="e_0"/>
        <vehicle id="f1.3" speed="11.734588" pos="173.677809" lane="e_0"/>
        <vehicle id="f1.4" speed="11.962852" pos="144.857617" lane="e_0"/>
        <vehicle id="f1.5" speed="14.717896" pos="115.516082" lane="e_0"/>
        <vehicle id="f1.6" speed="13.600933" pos="68.874849" lane="e_0"/>
        <vehicle id="f1.7" speed="9.018223" pos="32.981824" lane="e_0"/>
        <vehicle id="f1.8" speed="4.378428" pos="12.019633" lane="e_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="f1.0" speed="12.708108" pos="306.331685" lane="e_0"/>
        <vehicle id="f1.1" speed="11.319185" pos="283.564437" lane="e_0"/>
        <vehicle id="f1.2" speed="13.435664" pos="261.951809" lane="e_0"/>
        <vehicle id="f1.3" speed="11.450723" pos="185.128532" lane="e_0"/>
        <vehicle id="f1.4" speed="12.228863" pos="157.086480" lane="e_0"/>
        <vehicle id="f1.5" speed="14.457761" pos="129.973843" lane="e_0"/>
        <vehicle id="f1.6" speed="14.119332" pos="82.994180" lane="e_0"/>
        <vehicle id="f1.7" speed="11.233068" pos="44.214892" lane="e_0"/>
        <vehicle id="f1.8" speed="5.935572" pos="17.955204" lane="e_0"/>
        <vehicle id="f1.9" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="f1.0" speed="12.957040" pos="319.288725" lane="e_0"/>
        <vehicle id="f1.1" speed="13.448700" pos="297.013137" lane="e_0"/>
        <vehicle id="f1.2" speed="12.229672" pos="274.181481" lane="e_0"/>
        <vehicle id="f1.3" speed="10.956915" pos="196.085447" lane="e_0"/>
        <vehicle id="f1.4" speed="12.383946" pos="169.470426" lane="e_0"/>
        <vehicle id="f1.5" speed="13.388423" pos="143.362266" lane="e_0"/>
        <vehicle id="f1.6" speed="13.789187" pos="96.783367" lane="e_0"/>
        <vehicle id="f1.7" speed="13.574737" pos="57.789629" lane="e_0"/>
        <vehicle id="f1.8" speed="8.154037" pos="26.109242" lane="e_0"/>
        <vehicle id="f1.9" speed="2.592821" pos="7.692821" lane="e_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="f1.0" speed="13.153583" pos="332.442308" lane="e_0"/>
        <vehicle id="f1.1" speed="12.487067" pos="309.500204" lane="e_0"/>
        <vehicle id="f1.10" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f1.2" speed="13.673519" pos="287.855000" lane="e_0"/>
        <vehicle id="f1.3" speed="11.320953" pos="207.406400" lane="e_0"/>
        <vehicle id="f1.4" speed="12.009623" pos="181.480050" lane="e_0"/>
        <vehicle id="f1.5" speed="13.271054" pos="156.633320" lane="e_0"/>
        <vehicle id="f1.6" speed="13.275305" pos="110.058672" lane="e_0"/>
        <vehicle id="f1.7" speed="14.722218" pos="72.511846" lane="e_0"/>
        <vehicle id="f1.8" speed="9.966289" pos="36.075531" lane="e_0"/>
        <vehicle id="f1.9" speed="5.096563" pos="12.789384" lane="e_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="f1.0" speed="11.967696" pos="344.410004" lane="e_0"/>
        <vehicle id="f1.1" speed="13.346062" pos="322.846266" lane="e_0"/>
        <vehicle id="f1.10" speed="0.747502" pos="5.847502" lane="e_0"/>
        <vehicle id="f1.2" speed="12.193046" pos="300.048046" lane="e_0"/>
        <vehicle id="f1.3" speed="12.089238" pos="219.495639" lane="e_0"/>
        <vehicle id="f1.4" speed="11.744920" pos="193.224970" lane="e_0"/>
        <vehicle id="f1.5" speed="12.594210" pos="169.227529" lane="e_0"/>
        <vehicle id="f1.6" speed="13.197483" pos="123.256155" lane="e_0"/>
        <vehicle id="f1.7" speed="14.914581" pos="87.426428" lane="e_0"/>
        <vehicle id="f1.8" speed="11.673639" pos="47.749170" lane="e_0"/>
        <vehicle id="f1.9" speed="7.266396" pos="20.055780" lane="e_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="f1.0" speed="13.089261" pos="357.499265" lane="e_0"/>
        <vehicle id="f1.1" speed="12.183979" pos="335.030245" lane="e_0"/>
        <vehicle id="f1.10" speed="2.194125" pos="8.041627" lane="e_0"/>
        <vehicle id="f1.2" speed="13.468059" pos="313.516105" lane="e_0"/>
        <vehicle id="f1.3" speed="11.370374" pos="230.866013" lane="e_0"/>
        <vehicle id="f1.4" speed="12.511630" pos="205.736600" lane="e_0"/>
        <vehicle id="f1.5" speed="12.463061" pos="181.690591" lane="e_0"/>
        <vehicle id="f1.6" speed="13.354045" pos="136.610200" lane="e_0"/>
        <vehicle id="f1.7" speed="14.956182" pos="102.382610" lane="e_0"/>
        <vehicle id="f1.8" speed="11.429100" pos="59.178271" lane="e_0"/>
        <vehicle id="f1.9" speed="9.509257" pos="29.565038" lane="e_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="f1.0" speed="12.442271" pos="369.941535" lane="e_0"/>
        <vehicle id="f1.1" speed="13.047756" pos="348.078001" lane="e_0"/>
        <vehicle id="f1.10" speed="4.487345" pos="12.528971" lane="e_0"/>
        <vehicle id="f1.2" speed="12.295895" pos="325.812000" lane="e_0"/>
        <vehicle id="f1.3" speed="12.084395" pos="242.950409" lane="e_0"/>
        <vehicle id="f1.4" speed="11.671142" pos="217.407742" lane="e_0"/>
        <vehicle id="f1.5" speed="12.839849" pos="194.530440" lane="e_0"/>
        <vehicle id="f1.6" speed="13.198945" pos="149.809145" lane="e_0"/>
        <vehicle id="f1.7" speed="14.735848" pos="117.118458" lane="e_0"/>
        <vehicle id="f1.8" speed="11.319677" pos="70.497947" lane="e_0"/>
        <vehicle id="f1.9" speed="11.006001" pos="40.571038" lane="e_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="f1.0" speed="12.169630" pos="382.111165" lane="e_0"/>
        <vehicle id="f1.1" speed="12.749470" pos="360.827471" lane="e_0"/>
        <vehicle id="f1.10" speed="6.947086" pos="19.476057" lane="e_0"/>
        <vehicle id="f1.11" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f1.2" speed="12.948194" pos="338.760194" lane="e_0"/>
        <vehicle id="f1.3" speed="12.187304" pos="255.137713" lane="e_0"/>
        <vehicle id="f1.4" speed="12.254815" pos="229.662557" lane="e_0"/>
        <vehicle id="f1.5" speed="11.982334" pos="206.512774" lane="e_0"/>
        <vehicle id="f1.6" speed="13.746730" pos="163.555875" lane="e_0"/>
        <vehicle id="f1.7" speed="15.580711" pos="132.699169" lane="e_0"/>
        <vehicle id="f1.8" speed="12.224880" pos="82.722827" lane="e_0"/>
        <vehicle id="f1.9" speed="11.164524" pos="51.735562" lane="e_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="f1.0" speed="12.909652" pos="395.020817" lane="e_0"/>
        <vehicle id="f1.1" speed="12.666460" pos="373.493931" lane="e_0"/>
        <vehicle id="f1.10" speed="9.365955" pos="28.842012" lane="e_0"/>
        <vehicle id="f1.11" speed="2.275920" pos="7.375920" lane="e_0"/>
        <vehicle id="f1.2" speed="12.190579" pos="350.950773" lane="e_0"/>
        <vehicle id="f1.3" speed="11.412534" pos="266.550247" lane="e_0"/>
        <vehicle id="f1.4" speed="12.316387" pos="241.978944" lane="e_0"/>
        <vehicle id="f1.5" speed="12.977475" pos="219.490249" lane="e_0"/>
        <vehicle id="f1.6" speed="13.570275" pos="177.126149" lane="e_0"/>
        <vehicle id="f1.7" speed="15.063727" pos="147.762896" lane="e_0"/>
        <vehicle id="f1.8" speed="11.353754" pos="94.076581" lane="e_0"/>
        <vehicle id="f1.9" speed="10.555825" pos="62.291386" lane="e_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="f1.0" speed="12.386144" pos="407.406961" lane="e_0"/>
        <vehicle id="f1.1" speed="12.748232" pos="386.242163" lane="e_0"/>
        <vehicle id="f1.10" speed="11.062735" pos="39.904747" lane="e_0"/>
        <vehicle id="f1.11" speed="4.666332" pos="12.042253" lane="e_0"/>
        <vehicle id="f1.2" speed="12.756566" pos="363.707339" lane="e_0"/>
        <vehicle id="f1.3" speed="11.257652" pos="277.807899" lane="e_0"/>
        <vehicle id="f1.4" speed="12.670388" pos="254.649333" lane="e_0"/>
        <vehicle id="f1.5" speed="12.909385" pos="232.399634" lane="e_0"/>
        <vehicle id="f1.6" speed="13.076823" pos="190.202973" lane="e_0"/>
        <vehicle id="f1.7" speed="15.543195" pos="163.306092" lane="e_0"/>
        <vehicle id="f1.8" speed="11.479400" pos="105.555981" lane="e_0"/>
        <vehicle id="f1.9" speed="11.358984" pos="73.650371" lane="e_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="f1.0" speed="12.027279" pos="419.434240" lane="e_0"/>
        <vehicle id="f1.1" speed="11.603422" pos="397.845585" lane="e_0"/>
        <vehicle id="f1.10" speed="13.378762" pos="53.283509" lane="e_0"/>
        <vehicle id="f1.11" speed="7.023791" pos="19.066044" lane="e_0"/>
        <vehicle id="f1.12" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f1.2" speed="12.695912" pos="376.403251" lane="e_0"/>
        <vehicle id="f1.3" speed="11.189312" pos="288.997210" lane="e_0"/>
        <vehicle id="f1.4" speed="12.339966" pos="266.989299" lane="e_0"/>
        <vehicle id="f1.5" speed="12.539733" pos="244.939368" lane="e_0"/>
        <vehicle id="f1.6" speed="14.165390" pos="204.368363" lane="e_0"/>
        <vehicle id="f1.7" speed="13.629483" pos="176.935575" lane="e_0"/>
        <vehicle id="f1.8" speed="11.664430" pos="117.220411" lane="e_0"/>
        <vehicle id="f1.9" speed="10.690887" pos="84.341258" lane="e_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="f1.0" speed="12.630424" pos="432.064664" lane="e_0"/>
        <vehicle id="f1.1" speed="11.553744" pos="409.399329" lane="e_0"/>
        <vehicle id="f1.10" speed="12.726402" pos="66.009911" lane="e_0"/>
        <vehicle id="f1.11" speed="9.480724" pos="28.546768" lane="e_0"/>
        <vehicle id="f1.12" speed="2.246228" pos="7.346228" lane="e_0"/>
        <vehicle id="f1.2" speed="11.234462" pos="387.637713" lane="e_0"/>
        <vehicle id="f1.3" speed="11.538723" pos="300.535933" lane="e_0"/>
        <vehicle id="f1.4" speed="11.873530" pos="278.862828" lane="e_0"/>
        <vehicle id="f1.5" speed="12.026615" pos="256.965983" lane="e_0"/>
        <vehicle id="f1.6" speed="14.143819" pos="218.512182" lane="e_0"/>
        <vehicle id="f1.7" speed="14.442071" pos="191.377646" lane="e_0"/>
        <vehicle id="f1.8" speed="11.794738" pos="129.015149" lane="e_0"/>
        <vehicle id="f1.9" speed="11.322256" pos="95.663514" lane="e_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="f1.0" speed="12.875571" pos="444.940236" lane="e_0"/>
        <vehicle id="f1.1" speed="12.633064" pos="422.032393" lane="e_0"/>
        <vehicle id="f1.10" speed="13.241308" pos="79.251218" lane="e_0"/>
        <vehicle id="f1.11" speed="11.386408" pos="39.933175" lane="e_0"/>
        <vehicle id="f1.12" speed="4.303594" pos="11.649822" lane="e_0"/>
        <vehicle id="f1.2" speed="11.900795" pos="399.538508" lane="e_0"/>
        <vehicle id="f1.3" speed="12.239192" pos="312.775125" lane="e_0"/>
        <vehicle id="f1.4" speed="11.353098" pos="290.215926" lane="e_0"/>
        <vehicle id="f1.5" speed="12.255962" pos="269.221945" lane="e_0"/>
        <vehicle id="f1.6" speed="13.183583" pos="231.695765" lane="e_0"/>
        <vehicle id="f1.7" speed="15.120032" pos="206.497678" lane="e_0"/>
        <vehicle id="f1.8" speed="12.248887" pos="141.264036" lane="e_0"/>
        <vehicle id="f1.9" speed="11.521608" pos="107.185123" lane="e_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="f1.0" speed="12.541608" pos="457.481844" lane="e_0"/>
        <vehicle id="f1.1" speed="13.375756" pos="435.408149" lane="e_0"/>
        <vehicle id="f1.10" speed="13.620886" pos="92.872104" lane="e_0"/>
        <vehicle id="f1.11" speed="13.140566" pos="53.073742" lane="e_0"/>
        <vehicle id="f1.12" speed="6.178061" pos="17.827883" lane="e_0"/>
        <vehicle id="f1.13" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f1.2" speed="12.519504" pos="412.058012" lane="e_0"/>
        <vehicle id="f1.3" speed="12.084043" pos="324.859168" lane="e_0"/>
        <vehicle id="f1.4" speed="12.584132" pos="302.800058" lane="e_0"/>
        <vehicle id="f1.5" speed="11.627493" pos="280.849438" lane="e_0"/>
        <vehicle id="f1.6" speed="13.985170" pos="245.680935" lane="e_0"/>
        <vehicle id="f1.7" speed="13.165281" pos="219.662959" lane="e_0"/>
        <vehicle id="f1.8" speed="12.039147" pos="153.303183" lane="e_0"/>
        <vehicle id="f1.9" speed="11.315497" pos="118.500620" lane="e_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="f1.0" speed="12.257962" pos="469.739806" lane="e_0"/>
        <vehicle id="f1.1" speed="12.693650" pos="448.101799" lane="e_0"/>
        <vehicle id="f1.10" speed="12.918205" pos="105.790308" lane="e_0"/>
        <vehicle id="f1.11" speed="12.889042" pos="65.962784" lane="e_0"/>
        <vehicle id="f1.12" speed="8.386919" pos="26.214802" lane="e_0"/>
        <vehicle id="f1.13" speed="2.407487" pos="7.507487" lane="e_0"/>
        <vehicle id="f1.2" speed="13.552444" pos="425.610456" lane="e_0"/>
        <vehicle id="f1.3" speed="12.155508" pos="337.014676" lane="e_0"/>
        <vehicle id="f1.4" speed="11.645415" pos="314.445473" lane="e_0"/>
        <vehicle id="f1.5" speed="12.875871" pos="293.725309" lane="e_0"/>
        <vehicle id="f1.6" speed="13.051352" pos="258.732287" lane="e_0"/>
        <vehicle id="f1.7" speed="14.797182" pos="234.460142" lane="e_0"/>
        <vehicle id="f1.8" speed="11.930608" pos="165.233791" lane="e_0"/>
        <vehicle id="f1.9" speed="10.830465" pos="129.331085" lane="e_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="f1.0" speed="12.801594" pos="482.541400" lane="e_0"/>
        <vehicle id="f1.1" speed="11.587248" pos="459.689047" lane="e_0"/>
        <vehicle id="f1.10" speed="12.204662" pos="117.994971" lane="e_0"/>
        <vehicle id="f1.11" speed="13.366401" pos="79.329185" lane="e_0"/>
        <vehicle id="f1.12" speed="9.806174" pos="36.020976" lane="e_0"/>
        <vehicle id="f1.13" speed="4.182830" pos="11.690317" lane="e_0"/>
        <vehicle id="f1.2" speed="13.411261" pos="439.021717" lane="e_0"/>
        <vehicle id="f1.3" speed="11.893053" pos="348.907729" lane="e_0"/>
        <vehicle id="f1.4" speed="12.141934" pos="326.587408" lane="e_0"/>
        <vehicle id="f1.5" speed="10.900399" pos="304.625708" lane="e_0"/>
        <vehicle id="f1.6" speed="13.649050" pos="272.381337" lane="e_0"/>
        <vehicle id="f1.7" speed="13.559114" pos="248.019255" lane="e_0"/>
        <vehicle id="f1.8" speed="12.191003" pos="177.424794" lane="e_0"/>
        <vehicle id="f1.9" speed="11.692695" pos="141.023780" lane="e_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="f1.0" speed="12.860457" pos="495.401857" lane="e_0"/>
        <vehicle id="f1.1" speed="12.728718" pos="472.417765" lane="e_0"/>
        <vehicle id="f1.10" speed="12.097290" pos="130.092261" lane="e_0"/>
        <vehicle id="f1.11" speed="13.709885" pos="93.039070" lane="e_0"/>
        <vehicle id="f1.12" speed="10.331634" pos="46.352610" lane="e_0"/>
        <vehicle id="f1.13" speed="6.302279" pos="17.992597" lane="e_0"/>
        <vehicle id="f1.2" speed="11.925245" pos="450.946962" lane="e_0"/>
        <vehicle id="f1.3" speed="11.549653" pos="360.457382" lane="e_0"/>
        <vehicle id="f1.4" speed="12.232187" pos="338.819595" lane="e_0"/>
        <vehicle id="f1.5" speed="12.332738" pos="316.958446" lane="e_0"/>
        <vehicle id="f1.6" speed="13.021187" pos="285.402524" lane="e_0"/>
        <vehicle id="f1.7" speed="13.733297" pos="261.752552" lane="e_0"/>
        <vehicle id="f1.8" speed="11.943253" pos="189.368047" lane="e_0"/>
        <vehicle id="f1.9" speed="10.965155" pos="151.988936" lane="e_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="f1.0" speed="12.862958" pos="508.264815" lane="e_0"/>
        <vehicle id="f1.1" speed="13.361193" pos="485.778959" lane="e_0"/>
        <vehicle id="f1.10" speed="11.412155" pos="141.504416" lane="e_0"/>
        <vehicle id="f1.11" speed="12.753633" pos="105.792702" lane="e_0"/>
        <vehicle id="f1.12" speed="11.204362" pos="57.556972" lane="e_0"/>
        <vehicle id="f1.13" speed="7.864431" pos="25.857027" lane="e_0"/>
        <vehicle id="f1.2" speed="12.195732" pos="463.142694" lane="e_0"/>
        <vehicle id="f1.3" speed="11.195786" pos="371.653168" lane="e_0"/>
        <vehicle id="f1.4" speed="11.933913" pos="350.753508" lane="e_0"/>
        <vehicle id="f1.5" speed="12.330117" pos="329.288563" lane="e_0"/>
        <vehicle id="f1.6" speed="13.480535" pos="298.883060" lane="e_0"/>
        <vehicle id="f1.7" speed="12.644387" pos="274.396939" lane="e_0"/>
        <vehicle id="f1.8" speed="11.434336" pos="200.802383" lane="e_0"/>
        <vehicle id="f1.9" speed="11.217189" pos="163.206125" lane="e_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="f1.0" speed="12.085994" pos="520.350809" lane="e_0"/>
        <vehicle id="f1.1" speed="13.356760" pos="499.135719" lane="e_0"/>
        <vehicle id="f1.10" speed="11.330862" pos="152.835278" lane="e_0"/>
        <vehicle id="f1.11" speed="13.528681" pos="119.321383" lane="e_0"/>
        <vehicle id="f1.12" speed="11.300175" pos="68.857147" lane="e_0"/>
        <vehicle id="f1.13" speed="9.539936" pos="35.396964" lane="e_0"/>
        <vehicle id="f1.2" speed="13.422399" pos="476.565093" lane="e_0"/>
        <vehicle id="f1.3" speed="11.579210" pos="383.232378" lane="e_0"/>
        <vehicle id="f1.4" speed="11.687604" pos="362.441111" lane="e_0"/>
        <vehicle id="f1.5" speed="11.706034" pos="340.994596" lane="e_0"/>
        <vehicle id="f1.6" speed="14.249525" pos="313.132585" lane="e_0"/>
        <vehicle id="f1.7" speed="13.245681" pos="287.642620" lane="e_0"/>
        <vehicle id="f1.8" speed="11.489764" pos="212.292147" lane="e_0"/>
        <vehicle id="f1.9" speed="11.311914" pos="174.518039" lane="e_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="f1.0" speed="12.506166" pos="532.856975" lane="e_0"/>
        <vehicle id="f1.1" speed="11.576341" pos="510.712060" lane="e_0"/>
        <vehicle id="f1.10" speed="11.765774" pos="164.601052" lane="e_0"/>
        <vehicle id="f1.11" speed="13.141917" pos="132.463300" lane="e_0"/>
        <vehicle id="f1.12" speed="10.103990" pos="78.961137" lane="e_0"/>
        <vehicle id="f1.13" speed="11.050913" pos="46.447877" lane="e_0"/>
        <vehicle id="f1.2" speed="13.526342" pos="490.091435" lane="e_0"/>
        <vehicle id="f1.3" speed="11.786602" pos="395.018980" lane="e_0"/>
        <vehicle id="f1.4" speed="11.310837" pos="373.751949" lane="e_0"/>
        <vehicle id="f1.5" speed="12.315211" pos="353.309808" lane="e_0"/>
        <vehicle id="f1.6" speed="14.075857" pos="327.208442" lane="e_0"/>
        <vehicle id="f1.7" speed="13.961705" pos="301.604325" lane="e_0"/>
        <vehicle id="f1.8" speed="11.359706" pos="223.651853" lane="e_0"/>
        <vehicle id="f1.9" speed="11.218817" pos="185.736857" lane="e_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="f1.0" speed="12.993110" pos="545.850085" lane="e_0"/>
        <vehicle id="f1.1" speed="12.340352" pos="523.052412" lane="e_0"/>
        <vehicle id="f1.10" speed="11.688822" pos="176.289874" lane="e_0"/>
        <vehicle id="f1.11" speed="13.517879" pos="145.981179" lane="e_0"/>
        <vehicle id="f1.12" speed="10.463760" pos="89.424896" lane="e_0"/>
        <vehicle id="f1.13" speed="13.423472" pos="59.871349" lane="e_0"/>
        <vehicle id="f1.2" speed="11.647383" pos="501.738818" lane="e_0"/>
        <vehicle id="f1.3" speed="11.284087" pos="406.303067" lane="e_0"/>
        <vehicle id="f1.4" speed="12.298896" pos="386.050845" lane="e_0"/>
        <vehicle id="f1.5" speed="11.582479" pos="364.892286" lane="e_0"/>
        <vehicle id="f1.6" speed="12.980595" pos="340.189037" lane="e_0"/>
        <vehicle id="f1.7" speed="14.378789" pos="315.983115" lane="e_0"/>
        <vehicle id="f1.8" speed="11.117384" pos="234.769237" lane="e_0"/>
        <vehicle id="f1.9" speed="10.831141" pos="196.567998" lane="e_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="f1.0" speed="12.109498" pos="557.959583" lane="e_0"/>
        <vehicle id="f1.1" speed="12.418904" pos="535.471316" lane="e_0"/>
        <vehicle id="f1.10" speed="10.313422" pos="186.603296" lane="e_0"/>
        <vehicle id="f1.11" speed="13.089213" pos="159.070392" lane="e_0"/>
        <vehicle id="f1.12" speed="10.151196" pos="99.576092" lane="e_0"/>
        <vehicle id="f1.13" speed="12.972589" pos="72.843938" lane="e_0"/>
        <vehicle id="f1.2" speed="12.109338" pos="513.848156" lane="e_0"/>
        <vehicle id="f1.3" speed="11.568241" pos="417.871308" lane="e_0"/>
        <vehicle id="f1.4" speed="11.084586" pos="397.135431" lane="e_0"/>
        <vehicle id="f1.5" speed="12.412706" pos="377.304992" lane="e_0"/>
        <vehicle id="f1.6" speed="13.141328" pos="353.330365" lane="e_0"/>
        <vehicle id="f1.7" speed="12.746399" pos="328.729513" lane="e_0"/>
        <vehicle id="f1.8" speed="12.136891" pos="246.906129" lane="e_0"/>
        <vehicle id="f1.9" speed="10.480616" pos="207.048614" lane="e_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="f1.0" speed="12.348855" pos="570.308438" lane="e_0"/>
        <vehicle id="f1.1" speed="12.823435" pos="548.294751" lane="e_0"/>
        <vehicle id="f1.10" speed="10.148637" pos="196.751933" lane="e_0"/>
        <vehicle id="f1.11" speed="13.013826" pos="172.084218" lane="e_0"/>
        <vehicle id="f1.12" speed="10.307901" pos="109.883993" lane="e_0"/>
        <vehicle id="f1.13" speed="12.023747" pos="84.867686" lane="e_0"/>
        <vehicle id="f1.2" speed="12.545917" pos="526.394074" lane="e_0"/>
        <vehicle id="f1.3" speed="11.877335" pos="429.748644" lane="e_0"/>
        <vehicle id="f1.4" speed="11.669814" pos="408.805245" lane="e_0"/>
        <vehicle id="f1.5" speed="10.589072" pos="387.894064" lane="e_0"/>
        <vehicle id="f1.6" speed="12.756017" pos="366.086382" lane="e_0"/>
        <vehicle id="f1.7" speed="13.119967" pos="341.849480" lane="e_0"/>
        <vehicle id="f1.8" speed="11.091682" pos="257.997810" lane="e_0"/>
        <vehicle id="f1.9" speed="10.622439" pos="217.671053" lane="e_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="f1.0" speed="12.337246" pos="582.645684" lane="e_0"/>
        <vehicle id="f1.1" speed="11.963925" pos="560.258677" lane="e_0"/>
        <vehicle id="f1.10" speed="11.542377" pos="208.294310" lane="e_0"/>
        <vehicle id="f1.11" speed="12.004029" pos="184.088247" lane="e_0"/>
        <vehicle id="f1.12" speed="11.189826" pos="121.073819" lane="e_0"/>
        <vehicle id="f1.13" speed="11.488196" pos="96.355882" lane="e_0"/>
        <vehicle id="f1.2" speed="13.239467" pos="539.633541" lane="e_0"/>
        <vehicle id="f1.3" speed="11.023543" pos="440.772186" lane="e_0"/>
        <vehicle id="f1.4" speed="12.188906" pos="420.994151" lane="e_0"/>
        <vehicle id="f1.5" speed="11.228994" pos="399.123058" lane="e_0"/>
        <vehicle id="f1.6" speed="10.660155" pos="376.746537" lane="e_0"/>
        <vehicle id="f1.7" speed="13.067299" pos="354.916780" lane="e_0"/>
        <vehicle id="f1.8" speed="11.469567" pos="269.467377" lane="e_0"/>
        <vehicle id="f1.9" speed="10.980768" pos="228.651822" lane="e_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="f1.0" speed="12.309335" pos="594.955019" lane="e_0"/>
        <vehicle id="f1.1" speed="11.921070" pos="572.179747" lane="e_0"/>
        <vehicle id="f1.10" speed="10.758466" pos="219.052777" lane="e_0"/>
        <vehicle id="f1.11" speed="11.970477" pos="196.058725" lane="e_0"/>
        <vehicle id="f1.12" speed="11.030189" pos="132.104008" lane="e_0"/>
        <vehicle id="f1.13" speed="12.970160" pos="109.326042" lane="e_0"/>
        <vehicle id="f1.2" speed="12.344082" pos="551.977623" lane="e_0"/>
        <vehicle id="f1.3" speed="11.870771" pos="452.642957" lane="e_0"/>
        <vehicle id="f1.4" speed="11.232323" pos="432.226474" lane="e_0"/>
        <vehicle id="f1.5" speed="12.518995" pos="411.642053" lane="e_0"/>
        <vehicle id="f1.6" speed="11.731149" pos="388.477686" lane="e_0"/>
        <vehicle id="f1.7" speed="11.251725" pos="366.168504" lane="e_0"/>
        <vehicle id="f1.8" speed="11.358461" pos="280.825839" lane="e_0"/>
        <vehicle id="f1.9" speed="11.152710" pos="239.804531" lane="e_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="f1.0" speed="12.246054" pos="607.201073" lane="e_0"/>
        <vehicle id="f1.1" speed="13.274149" pos="585.453896" lane="e_0"/>
        <vehicle id="f1.10" speed="10.748068" pos="229.800844" lane="e_0"/>
        <vehicle id="f1.11" speed="11.399440" pos="207.458164" lane="e_0"/>
        <vehicle id="f1.12" speed="10.466842" pos="142.570850" lane="e_0"/>
        <vehicle id="f1.13" speed="12.045302" pos="121.371344" lane="e_0"/>
        <vehicle id="f1.2" speed="11.872664" pos="563.850287" lane="e_0"/>
        <vehicle id="f1.3" speed="11.597806" pos="464.240763" lane="e_0"/>
        <vehicle id="f1.4" speed="11.795989" pos="444.022462" lane="e_0"/>
        <vehicle id="f1.5" speed="11.616886" pos="423.258939" lane="e_0"/>
        <vehicle id="f1.6" speed="12.579900" pos="401.057586" lane="e_0"/>
        <vehicle id="f1.7" speed="12.280417" pos="378.448921" lane="e_0"/>
        <vehicle id="f1.8" speed="11.413402" pos="292.239241" lane="e_0"/>
        <vehicle id="f1.9" speed="10.768239" pos="250.572771" lane="e_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="f1.0" speed="12.433086" pos="619.634158" lane="e_0"/>
        <vehicle id="f1.1" speed="12.207459" pos="597.661355" lane="e_0"/>
        <vehicle id="f1.10" speed="10.337555" pos="240.138399" lane="e_0"/>
        <vehicle id="f1.11" speed="10.840044" pos="218.298209" lane="e_0"/>
        <vehicle id="f1.12" speed="10.810712" pos="153.381562" lane="e_0"/>
        <vehicle id="f1.13" speed="10.911299" pos="132.282643" lane="e_0"/>
        <vehicle id="f1.2" speed="13.415950" pos="577.266237" lane="e_0"/>
        <vehicle id="f1.3" speed="11.578410" pos="475.819173" lane="e_0"/>
        <vehicle id="f1.4" speed="11.492940" pos="455.515403" lane="e_0"/>
        <vehicle id="f1.5" speed="11.457601" pos="434.716540" lane="e_0"/>
        <vehicle id="f1.6" speed="12.299945" pos="413.357531" lane="e_0"/>
        <vehicle id="f1.7" speed="13.096888" pos="391.545809" lane="e_0"/>
        <vehicle id="f1.8" speed="11.940738" pos="304.179979" lane="e_0"/>
        <vehicle id="f1.9" speed="10.968829" pos="261.541599" lane="e_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="f1.0" speed="12.012226" pos="631.646385" lane="e_0"/>
        <vehicle id="f1.1" speed="11.934730" pos="609.596085" lane="e_0"/>
        <vehicle id="f1.10" speed="11.306346" pos="251.444745" lane="e_0"/>
        <vehicle id="f1.11" speed="10.548015" pos="228.846224" lane="e_0"/>
        <vehicle id="f1.12" speed="11.067923" pos="164.449485" lane="e_0"/>
        <vehicle id="f1.13" speed="11.440540" pos="143.723183" lane="e_0"/>
        <vehicle id="f1.2" speed="11.615865" pos="588.882102" lane="e_0"/>
        <vehicle id="f1.3" speed="11.675155" pos="487.494328" lane="e_0"/>
        <vehicle id="f1.4" speed="10.953275" pos="466.468678" lane="e_0"/>
        <vehicle id="f1.5" speed="11.639479" pos="446.356019" lane="e_0"/>
        <vehicle id="f1.6" speed="11.604309" pos="424.961840" lane="e_0"/>
        <vehicle id="f1.7" speed="12.131570" pos="403.677379" lane="e_0"/>
        <vehicle id="f1.8" speed="11.507950" pos="315.687929" lane="e_0"/>
        <vehicle id="f1.9" speed="10.866060" pos="272.407659" lane="e_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="f1.0" speed="12.232699" pos="643.879084" lane="e_0"/>
        <vehicle id="f1.1" speed="12.208966" pos="621.805051" lane="e_0"/>
        <vehicle id="f1.10" speed="10.508748" pos="261.953494" lane="e_0"/>
        <vehicle id="f1.11" speed="11.959144" pos="240.805367" lane="e_0"/>
        <vehicle id="f1.12" speed="10.081632" pos="174.531117" lane="e_0"/>
        <vehicle id="f1.13" speed="11.423621" pos="155.146804" lane="e_0"/>
        <vehicle id="f1.2" speed="11.995810" pos="600.877912" lane="e_0"/>
        <vehicle id="f1.3" speed="11.496263" pos="498.990591" lane="e_0"/>
        <vehicle id="f1.4" speed="12.260043" pos="478.728721" lane="e_0"/>
        <vehicle id="f1.5" speed="10.506949" pos="456.862969" lane="e_0"/>
        <vehicle id="f1.6" speed="11.551599" pos="436.513439" lane="e_0"/>
        <vehicle id="f1.7" speed="12.274008" pos="415.951387" lane="e_0"/>
        <vehicle id="f1.8" speed="12.027681" pos="327.715610" lane="e_0"/>
        <vehicle id="f1.9" speed="10.442745" pos="282.850404" lane="e_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="f1.0" speed="11.982563" pos="655.861647" lane="e_0"/>
        <vehicle id="f1.1" speed="11.864268" pos="633.669319" lane="e_0"/>
        <vehicle id="f1.10" speed="10.170483" pos="272.123976" lane="e_0"/>
        <vehicle id="f1.11" speed="10.810894" pos="251.616261" lane="e_0"/>
        <vehicle id="f1.12" speed="10.069033" pos="184.600150" lane="e_0"/>
        <vehicle id="f1.13" speed="9.407761" pos="164.554565" lane="e_0"/>
        <vehicle id="f1.2" speed="12.133484" pos="613.011396" lane="e_0"/>
        <vehicle id="f1.3" speed="11.267834" pos="510.258424" lane="e_0"/>
        <vehicle id="f1.4" speed="11.897705" pos="490.626425" lane="e_0"/>
        <vehicle id="f1.5" speed="11.722619" pos="468.585588" lane="e_0"/>
        <vehicle id="f1.6" speed="10.080662" pos="446.594101" lane="e_0"/>
        <vehicle id="f1.7" speed="11.624774" pos="427.576161" lane="e_0"/>
        <vehicle id="f1.8" speed="11.701286" pos="339.416896" lane="e_0"/>
        <vehicle id="f1.9" speed="11.017067" pos="293.867471" lane="e_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="f1.0" speed="12.062975" pos="667.924622" lane="e_0"/>
        <vehicle id="f1.1" speed="12.787535" pos="646.456854" lane="e_0"/>
        <vehicle id="f1.10" speed="11.871869" pos="283.995845" lane="e_0"/>
        <vehicle id="f1.11" speed="10.631400" pos="262.247662" lane="e_0"/>
        <vehicle id="f1.12" speed="10.597897" pos="195.198047" lane="e_0"/>
        <vehicle id="f1.13" speed="10.381118" pos="174.935683" lane="e_0"/>
        <vehicle id="f1.2" speed="11.912370" pos="624.923766" lane="e_0"/>
        <vehicle id="f1.3" speed="11.842462" pos="522.100886" lane="e_0"/>
        <vehicle id="f1.4" speed="11.054928" pos="501.681354" lane="e_0"/>
        <vehicle id="f1.5" speed="12.530231" pos="481.115819" lane="e_0"/>
        <vehicle id="f1.6" speed="11.538764" pos="458.132865" lane="e_0"/>
        <vehicle id="f1.7" speed="10.210404" pos="437.786565" lane="e_0"/>
        <vehicle id="f1.8" speed="11.845926" pos="351.262822" lane="e_0"/>
        <vehicle id="f1.9" speed="11.104797" pos="304.972268" lane="e_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="f1.0" speed="11.954886" pos="679.879508" lane="e_0"/>
        <vehicle id="f1.1" speed="11.600095" pos="658.056949" lane="e_0"/>
        <vehicle id="f1.10" speed="10.607936" pos="294.603781" lane="e_0"/>
        <vehicle id="f1.11" speed="12.197399" pos="274.445061" lane="e_0"/>
        <vehicle id="f1.12" speed="11.139630" pos="206.337677" lane="e_0"/>
        <vehicle id="f1.13" speed="10.988640" pos="185.924323" lane="e_0"/>
        <vehicle id="f1.2" speed="12.297547" pos="637.221313" lane="e_0"/>
        <vehicle id="f1.3" speed="11.030846" pos="533.131732" lane="e_0"/>
        <vehicle id="f1.4" speed="11.460073" pos="513.141426" lane="e_0"/>
        <vehicle id="f1.5" speed="11.633256" pos="492.749075" lane="e_0"/>
        <vehicle id="f1.6" speed="13.384275" pos="471.517140" lane="e_0"/>
        <vehicle id="f1.7" speed="11.702682" pos="449.489247" lane="e_0"/>
        <vehicle id="f1.8" speed="11.458416" pos="362.721238" lane="e_0"/>
        <vehicle id="f1.9" speed="10.863174" pos="315.835443" lane="e_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="f1.0" speed="12.498058" pos="692.377566" lane="e_0"/>
        <vehicle id="f1.1" speed="12.359899" pos="670.416848" lane="e_0"/>
        <vehicle id="f1.10" speed="11.351665" pos="305.955446" lane="e_0"/>
        <vehicle id="f1.11" speed="10.572531" pos="285.017592" lane="e_0"/>
        <vehicle id="f1.12" speed="10.940070" pos="217.277747" lane="e_0"/>
        <vehicle id="f1.13" speed="11.345075" pos="197.269398" lane="e_0"/>
        <vehicle id="f1.2" speed="11.037691" pos="648.259004" lane="e_0"/>
        <vehicle id="f1.3" speed="11.820552" pos="544.952284" lane="e_0"/>
        <vehicle id="f1.4" speed="10.554000" pos="523.695426" lane="e_0"/>
        <vehicle id="f1.5" speed="10.833895" pos="503.582970" lane="e_0"/>
        <vehicle id="f1.6" speed="11.426362" pos="482.943502" lane="e_0"/>
        <vehicle id="f1.7" speed="13.521253" pos="463.010500" lane="e_0"/>
        <vehicle id="f1.8" speed="11.344696" pos="374.065934" lane="e_0"/>
        <vehicle id="f1.9" speed="10.814077" pos="326.649519" lane="e_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="f1.0" speed="12.119717" pos="704.497284" lane="e_0"/>
        <vehicle id="f1.1" speed="12.606230" pos="683.023078" lane="e_0"/>
        <vehicle id="f1.10" speed="10.955104" pos="316.910550" lane="e_0"/>
        <vehicle id="f1.11" speed="11.230465" pos="296.248057" lane="e_0"/>
        <vehicle id="f1.12" speed="10.283955" pos="227.561702" lane="e_0"/>
        <vehicle id="f1.13" speed="11.209940" pos="208.479338" lane="e_0"/>
        <vehicle id="f1.2" speed="12.072400" pos="660.331404" lane="e_0"/>
        <vehicle id="f1.3" speed="11.906799" pos="556.859083" lane="e_0"/>
        <vehicle id="f1.4" speed="11.338460" pos="535.033886" lane="e_0"/>
        <vehicle id="f1.5" speed="10.444851" pos="514.027821" lane="e_0"/>
        <vehicle id="f1.6" speed="10.414873" pos="493.358375" lane="e_0"/>
        <vehicle id="f1.7" speed="11.655503" pos="474.666003" lane="e_0"/>
        <vehicle id="f1.8" speed="11.593180" pos="385.659114" lane="e_0"/>
        <vehicle id="f1.9" speed="11.728921" pos="338.378440" lane="e_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="f1.0" speed="12.326934" pos="716.824218" lane="e_0"/>
        <vehicle id="f1.1" speed="12.645324" pos="695.668402" lane="e_0"/>
        <vehicle id="f1.10" speed="11.986653" pos="328.897203" lane="e_0"/>
        <vehicle id="f1.11" speed="10.938043" pos="307.186100" lane="e_0"/>
        <vehicle id="f1.12" speed="11.199562" pos="238.761264" lane="e_0"/>
        <vehicle id="f1.13" speed="10.146409" pos="218.625746" lane="e_0"/>
        <vehicle id="f1.2" speed="12.555154" pos="672.886558" lane="e_0"/>
        <vehicle id="f1.3" speed="11.724049" pos="568.583132" lane="e_0"/>
        <vehicle id="f1.4" speed="11.678068" pos="546.711954" lane="e_0"/>
        <vehicle id="f1.5" speed="11.994663" pos="526.022484" lane="e_0"/>
        <vehicle id="f1.6" speed="10.195709" pos="503.554084" lane="e_0"/>
        <vehicle id="f1.7" speed="9.521104" pos="484.187106" lane="e_0"/>
        <vehicle id="f1.8" speed="11.818531" pos="397.477645" lane="e_0"/>
        <vehicle id="f1.9" speed="11.699759" pos="350.078199" lane="e_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="f1.0" speed="12.420123" pos="729.244341" lane="e_0"/>
        <vehicle id="f1.1" speed="11.895927" pos="707.564329" lane="e_0"/>
        <vehicle id="f1.10" speed="11.591755" pos="340.488958" lane="e_0"/>
        <vehicle id="f1.11" speed="11.609276" pos="318.795377" lane="e_0"/>
        <vehicle id="f1.12" speed="11.282089" pos="250.043353" lane="e_0"/>
        <vehicle id="f1.13" speed="11.352554" pos="229.978301" lane="e_0"/>
        <vehicle id="f1.2" speed="13.471148" pos="686.357706" lane="e_0"/>
        <vehicle id="f1.3" speed="11.813270" pos="580.396402" lane="e_0"/>
        <vehicle id="f1.4" speed="12.000815" pos="558.712769" lane="e_0"/>
        <vehicle id="f1.5" speed="11.979981" pos="538.002465" lane="e_0"/>
        <vehicle id="f1.6" speed="12.090271" pos="515.644355" lane="e_0"/>
        <vehicle id="f1.7" speed="9.476072" pos="493.663179" lane="e_0"/>
        <vehicle id="f1.8" speed="11.885421" pos="409.363066" lane="e_0"/>
        <vehicle id="f1.9" speed="10.645047" pos="360.723247" lane="e_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="f1.0" speed="13.123334" pos="742.367675" lane="e_0"/>
        <vehicle id="f1.1" speed="12.955934" pos="720.520263" lane="e_0"/>
        <vehicle id="f1.10" speed="10.340136" pos="350.829094" lane="e_0"/>
        <vehicle id="f1.11" speed="12.105691" pos="330.901068" lane="e_0"/>
        <vehicle id="f1.12" speed="11.041172" pos="261.084525" lane="e_0"/>
        <vehicle id="f1.13" speed="10.454583" pos="240.432883" lane="e_0"/>
        <vehicle id="f1.2" speed="11.429778" pos="697.787484" lane="e_0"/>
        <vehicle id="f1.3" speed="11.845623" pos="592.242024" lane="e_0"/>
        <vehicle id="f1.4" speed="12.134810" pos="570.847578" lane="e_0"/>
        <vehicle id="f1.5" speed="11.705437" pos="549.707902" lane="e_0"/>
        <vehicle id="f1.6" speed="12.773845" pos="528.418201" lane="e_0"/>
        <vehicle id="f1.7" speed="11.651426" pos="505.314604" lane="e_0"/>
        <vehicle id="f1.8" speed="11.579009" pos="420.942075" lane="e_0"/>
        <vehicle id="f1.9" speed="10.659431" pos="371.382678" lane="e_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="f1.0" speed="12.362129" pos="754.729804" lane="e_0"/>
        <vehicle id="f1.1" speed="12.928825" pos="733.449088" lane="e_0"/>
        <vehicle id="f1.10" speed="10.628490" pos="361.457584" lane="e_0"/>
        <vehicle id="f1.11" speed="10.855907" pos="341.756975" lane="e_0"/>
        <vehicle id="f1.12" speed="10.377820" pos="271.462345" lane="e_0"/>
        <vehicle id="f1.13" speed="11.571759" pos="252.004642" lane="e_0"/>
        <vehicle id="f1.2" speed="13.549960" pos="711.337444" lane="e_0"/>
        <vehicle id="f1.3" speed="11.145238" pos="603.387262" lane="e_0"/>
        <vehicle id="f1.4" speed="12.461044" pos="583.308623" lane="e_0"/>
        <vehicle id="f1.5" speed="12.383404" pos="562.091306" lane="e_0"/>
        <vehicle id="f1.6" speed="11.709098" pos="540.127298" lane="e_0"/>
        <vehicle id="f1.7" speed="13.127812" pos="518.442416" lane="e_0"/>
        <vehicle id="f1.8" speed="11.555099" pos="432.497174" lane="e_0"/>
        <vehicle id="f1.9" speed="10.826295" pos="382.208973" lane="e_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="f1.0" speed="11.903279" pos="766.633084" lane="e_0"/>
        <vehicle id="f1.1" speed="11.574260" pos="745.023349" lane="e_0"/>
        <vehicle id="f1.10" speed="11.063664" pos="372.521248" lane="e_0"/>
        <vehicle id="f1.11" speed="10.184941" pos="351.941916" lane="e_0"/>
        <vehicle id="f1.12" speed="11.219746" pos="282.682091" lane="e_0"/>
        <vehicle id="f1.13" speed="10.577996" pos="262.582638" lane="e_0"/>
        <vehicle id="f1.2" speed="12.818241" pos="724.155686" lane="e_0"/>
        <vehicle id="f1.3" speed="11.310894" pos="614.698157" lane="e_0"/>
        <vehicle id="f1.4" speed="11.202862" pos="594.511484" lane="e_0"/>
        <vehicle id="f1.5" speed="12.826081" pos="574.917387" lane="e_0"/>
        <vehicle id="f1.6" speed="12.042864" pos="552.170162" lane="e_0"/>
        <vehicle id="f1.7" speed="12.015559" pos="530.457975" lane="e_0"/>
        <vehicle id="f1.8" speed="11.905843" pos="444.403017" lane="e_0"/>
        <vehicle id="f1.9" speed="11.172084" pos="393.381057" lane="e_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="f1.0" speed="13.138931" pos="779.772015" lane="e_0"/>
        <vehicle id="f1.1" speed="12.398797" pos="757.422146" lane="e_0"/>
        <vehicle id="f1.10" speed="11.675710" pos="384.196958" lane="e_0"/>
        <vehicle id="f1.11" speed="10.545442" pos="362.487358" lane="e_0"/>
        <vehicle id="f1.12" speed="11.118371" pos="293.800462" lane="e_0"/>
        <vehicle id="f1.13" speed="11.104257" pos="273.686895" lane="e_0"/>
        <vehicle id="f1.2" speed="10.920285" pos="735.075970" lane="e_0"/>
        <vehicle id="f1.3" speed="12.134733" pos="626.832890" lane="e_0"/>
        <vehicle id="f1.4" speed="10.682380" pos="605.193864" lane="e_0"/>
        <vehicle id="f1.5" speed="10.942798" pos="585.860185" lane="e_0"/>
        <vehicle id="f1.6" speed="12.694830" pos="564.864992" lane="e_0"/>
        <vehicle id="f1.7" speed="11.870588" pos="542.328563" lane="e_0"/>
        <vehicle id="f1.8" speed="11.726286" pos="456.129304" lane="e_0"/>
        <vehicle id="f1.9" speed="11.660009" pos="405.041066" lane="e_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="f1.0" speed="12.846571" pos="792.618586" lane="e_0"/>
        <vehicle id="f1.1" speed="13.344959" pos="770.767105" lane="e_0"/>
        <vehicle id="f1.10" speed="10.979718" pos="395.176675" lane="e_0"/>
        <vehicle id="f1.11" speed="11.848301" pos="374.335659" lane="e_0"/>
        <vehicle id="f1.12" speed="10.362473" pos="304.162935" lane="e_0"/>
        <vehicle id="f1.13" speed="10.762191" pos="284.449086" lane="e_0"/>
        <vehicle id="f1.2" speed="12.500262" pos="747.576233" lane="e_0"/>
        <vehicle id="f1.3" speed="12.117833" pos="638.950723" lane="e_0"/>
        <vehicle id="f1.4" speed="11.873523" pos="617.067387" lane="e_0"/>
        <vehicle id="f1.5" speed="10.828087" pos="596.688272" lane="e_0"/>
        <vehicle id="f1.6" speed="10.935007" pos="575.799999" lane="e_0"/>
        <vehicle id="f1.7" speed="12.260032" pos="554.588594" lane="e_0"/>
        <vehicle id="f1.8" speed="11.894011" pos="468.023315" lane="e_0"/>
        <vehicle id="f1.9" speed="10.905909" pos="415.946976" lane="e_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="f1.0" speed="12.451227" pos="805.069813" lane="e_0"/>
        <vehicle id="f1.1" speed="12.781500" pos="783.548605" lane="e_0"/>
        <vehicle id="f1.10" speed="10.708506" pos="405.885182" lane="e_0"/>
        <vehicle id="f1.11" speed="11.610270" pos="385.945929" lane="e_0"/>
        <vehicle id="f1.12" speed="11.303027" pos="315.465962" lane="e_0"/>
        <vehicle id="f1.13" speed="10.534821" pos="294.983907" lane="e_0"/>
        <vehicle id="f1.2" speed="13.174711" pos="760.750943" lane="e_0"/>
        <vehicle id="f1.3" speed="11.290817" pos="650.241540" lane="e_0"/>
        <vehicle id="f1.4" speed="12.327187" pos="629.394574" lane="e_0"/>
        <vehicle id="f1.5" speed="12.146356" pos="608.834628" lane="e_0"/>
        <vehicle id="f1.6" speed="11.359099" pos="587.159097" lane="e_0"/>
        <vehicle id="f1.7" speed="11.124291" pos="565.712885" lane="e_0"/>
        <vehicle id="f1.8" speed="11.795161" pos="479.818475" lane="e_0"/>
        <vehicle id="f1.9" speed="11.529421" pos="427.476396" lane="e_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="f1.0" speed="13.020993" pos="818.090805" lane="e_0"/>
        <vehicle id="f1.1" speed="12.854882" pos="796.403486" lane="e_0"/>
        <vehicle id="f1.10" speed="11.766593" pos="417.651774" lane="e_0"/>
        <vehicle id="f1.11" speed="11.262779" pos="397.208708" lane="e_0"/>
        <vehicle id="f1.12" speed="11.194555" pos="326.660517" lane="e_0"/>
        <vehicle id="f1.13" speed="10.869996" pos="305.853904" lane="e_0"/>
        <vehicle id="f1.2" speed="13.530112" pos="774.281055" lane="e_0"/>
        <vehicle id="f1.3" speed="12.117464" pos="662.359003" lane="e_0"/>
        <vehicle id="f1.4" speed="11.922919" pos="641.317493" lane="e_0"/>
        <vehicle id="f1.5" speed="12.166269" pos="621.000897" lane="e_0"/>
        <vehicle id="f1.6" speed="11.710315" pos="598.869413" lane="e_0"/>
        <vehicle id="f1.7" speed="10.947773" pos="576.660658" lane="e_0"/>
        <vehicle id="f1.8" speed="11.343170" pos="491.161645" lane="e_0"/>
        <vehicle id="f1.9" speed="11.507732" pos="438.984128" lane="e_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="f1.0" speed="12.532786" pos="830.623591" lane="e_0"/>
        <vehicle id="f1.1" speed="12.360448" pos="808.763934" lane="e_0"/>
        <vehicle id="f1.10" speed="11.481667" pos="429.133441" lane="e_0"/>
        <vehicle id="f1.11" speed="10.924528" pos="408.133236" lane="e_0"/>
        <vehicle id="f1.12" speed="10.496117" pos="337.156634" lane="e_0"/>
        <vehicle id="f1.13" speed="10.745556" pos="316.599460" lane="e_0"/>
        <vehicle id="f1.2" speed="12.828218" pos="787.109273" lane="e_0"/>
        <vehicle id="f1.3" speed="11.789672" pos="674.148676" lane="e_0"/>
        <vehicle id="f1.4" speed="12.366650" pos="653.684143" lane="e_0"/>
        <vehicle id="f1.5" speed="11.616402" pos="632.617299" lane="e_0"/>
        <vehicle id="f1.6" speed="12.423667" pos="611.293080" lane="e_0"/>
        <vehicle id="f1.7" speed="11.864756" pos="588.525414" lane="e_0"/>
        <vehicle id="f1.8" speed="11.739869" pos="502.901514" lane="e_0"/>
        <vehicle id="f1.9" speed="11.673184" pos="450.657312" lane="e_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="f1.0" speed="13.112992" pos="843.736583" lane="e_0"/>
        <vehicle id="f1.1" speed="12.802248" pos="821.566182" lane="e_0"/>
        <vehicle id="f1.10" speed="11.600112" pos="440.733553" lane="e_0"/>
        <vehicle id="f1.11" speed="11.265027" pos="419.398263" lane="e_0"/>
        <vehicle id="f1.12" speed="11.109924" pos="348.266558" lane="e_0"/>
        <vehicle id="f1.13" speed="10.548863" pos="327.148323" lane="e_0"/>
        <vehicle id="f1.2" speed="12.471189" pos="799.580462" lane="e_0"/>
        <vehicle id="f1.3" speed="12.219972" pos="686.368648" lane="e_0"/>
        <vehicle id="f1.4" speed="11.367341" pos="665.051484" lane="e_0"/>
        <vehicle id="f1.5" speed="11.552914" pos="644.170214" lane="e_0"/>
        <vehicle id="f1.6" speed="11.697931" pos="622.991010" lane="e_0"/>
        <vehicle id="f1.7" speed="12.719982" pos="601.245396" lane="e_0"/>
        <vehicle id="f1.8" speed="11.144488" pos="514.046002" lane="e_0"/>
        <vehicle id="f1.9" speed="11.034470" pos="461.691783" lane="e_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="f1.0" speed="13.080148" pos="856.816731" lane="e_0"/>
        <vehicle id="f1.1" speed="12.371787" pos="833.937969" lane="e_0"/>
        <vehicle id="f1.10" speed="11.093940" pos="451.827493" lane="e_0"/>
        <vehicle id="f1.11" speed="11.464519" pos="430.862782" lane="e_0"/>
        <vehicle id="f1.12" speed="10.817118" pos="359.083676" lane="e_0"/>
        <vehicle id="f1.13" speed="11.200317" pos="338.348640" lane="e_0"/>
        <vehicle id="f1.2" speed="12.527927" pos="812.108390" lane="e_0"/>
        <vehicle id="f1.3" speed="11.012341" pos="697.380989" lane="e_0"/>
        <vehicle id="f1.4" speed="12.717571" pos="677.769056" lane="e_0"/>
        <vehicle id="f1.5" speed="10.910959" pos="655.081173" lane="e_0"/>
        <vehicle id="f1.6" speed="11.499836" pos="634.490846" lane="e_0"/>
        <vehicle id="f1.7" speed="11.719501" pos="612.964896" lane="e_0"/>
        <vehicle id="f1.8" speed="11.035626" pos="525.081628" lane="e_0"/>
        <vehicle id="f1.9" speed="10.694427" pos="472.386210" lane="e_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="f1.0" speed="12.335612" pos="869.152343" lane="e_0"/>
        <vehicle id="f1.1" speed="13.592464" pos="847.530433" lane="e_0"/>
        <vehicle id="f1.10" speed="10.232642" pos="462.060136" lane="e_0"/>
        <vehicle id="f1.11" speed="11.036934" pos="441.899716" lane="e_0"/>
        <vehicle id="f1.12" speed="10.144783" pos="369.228459" lane="e_0"/>
        <vehicle id="f1.13" speed="11.354068" pos="349.702708" lane="e_0"/>
        <vehicle id="f1.2" speed="12.428323" pos="824.536712" lane="e_0"/>
        <vehicle id="f1.3" speed="11.185303" pos="708.566291" lane="e_0"/>
        <vehicle id="f1.4" speed="10.669237" pos="688.438292" lane="e_0"/>
        <vehicle id="f1.5" speed="12.444128" pos="667.525301" lane="e_0"/>
        <vehicle id="f1.6" speed="10.413177" pos="644.904024" lane="e_0"/>
        <vehicle id="f1.7" speed="11.527819" pos="624.492715" lane="e_0"/>
        <vehicle id="f1.8" speed="11.755992" pos="536.837619" lane="e_0"/>
        <vehicle id="f1.9" speed="10.669106" pos="483.055316" lane="e_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="f1.0" speed="12.917359" pos="882.069702" lane="e_0"/>
        <vehicle id="f1.1" speed="12.574562" pos="860.104995" lane="e_0"/>
        <vehicle id="f1.10" speed="10.722889" pos="472.783024" lane="e_0"/>
        <vehicle id="f1.11" speed="10.604048" pos="452.503763" lane="e_0"/>
        <vehicle id="f1.12" speed="11.229194" pos="380.457653" lane="e_0"/>
        <vehicle id="f1.13" speed="9.919000" pos="359.621708" lane="e_0"/>
        <vehicle id="f1.2" speed="13.977358" pos="838.514070" lane="e_0"/>
        <vehicle id="f1.3" speed="11.960902" pos="720.527194" lane="e_0"/>
        <vehicle id="f1.4" speed="11.534857" pos="699.973149" lane="e_0"/>
        <vehicle id="f1.5" speed="11.093051" pos="678.618352" lane="e_0"/>
        <vehicle id="f1.6" speed="12.989489" pos="657.893513" lane="e_0"/>
        <vehicle id="f1.7" speed="11.194902" pos="635.687618" lane="e_0"/>
        <vehicle id="f1.8" speed="12.135149" pos="548.972768" lane="e_0"/>
        <vehicle id="f1.9" speed="10.931931" pos="493.987247" lane="e_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="f1.0" speed="12.757219" pos="894.826920" lane="e_0"/>
        <vehicle id="f1.1" speed="12.931792" pos="873.036787" lane="e_0"/>
        <vehicle id="f1.10" speed="11.702080" pos="484.485105" lane="e_0"/>
        <vehicle id="f1.11" speed="10.507255" pos="463.011019" lane="e_0"/>
        <vehicle id="f1.12" speed="10.415981" pos="390.873634" lane="e_0"/>
        <vehicle id="f1.13" speed="11.478273" pos="371.099981" lane="e_0"/>
        <vehicle id="f1.2" speed="11.981345" pos="850.495416" lane="e_0"/>
        <vehicle id="f1.3" speed="11.353770" pos="731.880964" lane="e_0"/>
        <vehicle id="f1.4" speed="12.294696" pos="712.267845" lane="e_0"/>
        <vehicle id="f1.5" speed="11.865025" pos="690.483377" lane="e_0"/>
        <vehicle id="f1.6" speed="10.744505" pos="668.638018" lane="e_0"/>
        <vehicle id="f1.7" speed="13.207065" pos="648.894683" lane="e_0"/>
        <vehicle id="f1.8" speed="11.891514" pos="560.864282" lane="e_0"/>
        <vehicle id="f1.9" speed="11.090812" pos="505.078059" lane="e_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="f1.0" speed="12.354261" pos="907.181182" lane="e_0"/>
        <vehicle id="f1.1" speed="12.050214" pos="885.087002" lane="e_0"/>
        <vehicle id="f1.10" speed="11.527188" pos="496.012293" lane="e_0"/>
        <vehicle id="f1.11" speed="11.908570" pos="474.919589" lane="e_0"/>
        <vehicle id="f1.12" speed="10.345940" pos="401.219574" lane="e_0"/>
        <vehicle id="f1.13" speed="10.295795" pos="381.395776" lane="e_0"/>
        <vehicle id="f1.2" speed="12.460275" pos="862.955691" lane="e_0"/>
        <vehicle id="f1.3" speed="12.188926" pos="744.069890" lane="e_0"/>
        <vehicle id="f1.4" speed="10.650961" pos="722.918806" lane="e_0"/>
        <vehicle id="f1.5" speed="12.414290" pos="702.897667" lane="e_0"/>
        <vehicle id="f1.6" speed="11.646944" pos="680.284962" lane="e_0"/>
        <vehicle id="f1.7" speed="9.985927" pos="658.880610" lane="e_0"/>
        <vehicle id="f1.8" speed="11.891280" pos="572.755562" lane="e_0"/>
        <vehicle id="f1.9" speed="11.023298" pos="516.101357" lane="e_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="f1.0" speed="12.123002" pos="919.304184" lane="e_0"/>
        <vehicle id="f1.1" speed="12.351866" pos="897.438867" lane="e_0"/>
        <vehicle id="f1.10" speed="11.101842" pos="507.114135" lane="e_0"/>
        <vehicle id="f1.11" speed="11.088109" pos="486.007697" lane="e_0"/>
        <vehicle id="f1.12" speed="10.111754" pos="411.331328" lane="e_0"/>
        <vehicle id="f1.13" speed="10.274466" pos="391.670242" lane="e_0"/>
        <vehicle id="f1.2" speed="11.622590" pos="874.578281" lane="e_0"/>
        <vehicle id="f1.3" speed="11.288726" pos="755.358616" lane="e_0"/>
        <vehicle id="f1.4" speed="12.139575" pos="735.058381" lane="e_0"/>
        <vehicle id="f1.5" speed="11.108023" pos="714.005691" lane="e_0"/>
        <vehicle id="f1.6" speed="12.829805" pos="693.114767" lane="e_0"/>
        <vehicle id="f1.7" speed="12.074059" pos="670.954669" lane="e_0"/>
        <vehicle id="f1.8" speed="11.248588" pos="584.004150" lane="e_0"/>
        <vehicle id="f1.9" speed="10.980954" pos="527.082310" lane="e_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="f1.0" speed="12.055950" pos="931.360134" lane="e_0"/>
        <vehicle id="f1.1" speed="12.559931" pos="909.998798" lane="e_0"/>
        <vehicle id="f1.10" speed="10.303042" pos="517.417177" lane="e_0"/>
        <vehicle id="f1.11" speed="11.241748" pos="497.249445" lane="e_0"/>
        <vehicle id="f1.12" speed="10.664911" pos="421.996239" lane="e_0"/>
        <vehicle id="f1.13" speed="10.149002" pos="401.819244" lane="e_0"/>
        <vehicle id="f1.2" speed="12.796747" pos="887.375028" lane="e_0"/>
        <vehicle id="f1.3" speed="11.356070" pos="766.714685" lane="e_0"/>
        <vehicle id="f1.4" speed="10.816096" pos="745.874478" lane="e_0"/>
        <vehicle id="f1.5" speed="11.648399" pos="725.654090" lane="e_0"/>
        <vehicle id="f1.6" speed="10.887751" pos="704.002518" lane="e_0"/>
        <vehicle id="f1.7" speed="13.129862" pos="684.084531" lane="e_0"/>
        <vehicle id="f1.8" speed="12.123864" pos="596.128014" lane="e_0"/>
        <vehicle id="f1.9" speed="11.244613" pos="538.326924" lane="e_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="f1.0" speed="12.097492" pos="943.457626" lane="e_0"/>
        <vehicle id="f1.1" speed="12.150909" pos="922.149707" lane="e_0"/>
        <vehicle id="f1.10" speed="10.788995" pos="528.206172" lane="e_0"/>
        <vehicle id="f1.11" speed="9.989653" pos="507.239098" lane="e_0"/>
        <vehicle id="f1.12" speed="11.203066" pos="433.199305" lane="e_0"/>
        <vehicle id="f1.13" speed="10.873896" pos="412.693140" lane="e_0"/>
        <vehicle id="f1.2" speed="12.998146" pos="900.373174" lane="e_0"/>
        <vehicle id="f1.3" speed="11.852942" pos="778.567628" lane="e_0"/>
        <vehicle id="f1.4" speed="10.852936" pos="756.727413" lane="e_0"/>
        <vehicle id="f1.5" speed="11.320546" pos="736.974636" lane="e_0"/>
        <vehicle id="f1.6" speed="11.976494" pos="715.979013" lane="e_0"/>
        <vehicle id="f1.7" speed="11.327965" pos="695.412497" lane="e_0"/>
        <vehicle id="f1.8" speed="12.243836" pos="608.371850" lane="e_0"/>
        <vehicle id="f1.9" speed="10.489557" pos="548.816481" lane="e_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="f1.0" speed="12.756779" pos="956.214406" lane="e_0"/>
        <vehicle id="f1.1" speed="11.423460" pos="933.573167" lane="e_0"/>
        <vehicle id="f1.10" speed="10.779829" pos="538.986000" lane="e_0"/>
        <vehicle id="f1.11" speed="11.562139" pos="518.801237" lane="e_0"/>
        <vehicle id="f1.12" speed="10.940565" pos="444.139870" lane="e_0"/>
        <vehicle id="f1.13" speed="11.020593" pos="423.713732" lane="e_0"/>
        <vehicle id="f1.2" speed="11.624036" pos="911.997210" lane="e_0"/>
        <vehicle id="f1.3" speed="11.360067" pos="789.927695" lane="e_0"/>
        <vehicle id="f1.4" speed="11.445910" pos="768.173324" lane="e_0"/>
        <vehicle id="f1.5" speed="10.691939" pos="747.666575" lane="e_0"/>
        <vehicle id="f1.6" speed="11.299770" pos="727.278782" lane="e_0"/>
        <vehicle id="f1.7" speed="11.698568" pos="707.111065" lane="e_0"/>
        <vehicle id="f1.8" speed="11.436537" pos="619.808387" lane="e_0"/>
        <vehicle id="f1.9" speed="11.627391" pos="560.443872" lane="e_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="f1.0" speed="12.744623" pos="968.959029" lane="e_0"/>
        <vehicle id="f1.1" speed="12.818635" pos="946.391802" lane="e_0"/>
        <vehicle id="f1.10" speed="12.285317" pos="551.271317" lane="e_0"/>
        <vehicle id="f1.11" speed="10.204266" pos="529.005503" lane="e_0"/>
        <vehicle id="f1.12" speed="10.678993" pos="454.818863" lane="e_0"/>
        <vehicle id="f1.13" speed="10.335567" pos="434.049299" lane="e_0"/>
        <vehicle id="f1.2" speed="11.433018" pos="923.430229" lane="e_0"/>
        <vehicle id="f1.3" speed="11.963322" pos="801.891016" lane="e_0"/>
        <vehicle id="f1.4" speed="11.346415" pos="779.519738" lane="e_0"/>
        <vehicle id="f1.5" speed="10.735804" pos="758.402379" lane="e_0"/>
        <vehicle id="f1.6" speed="10.394504" pos="737.673286" lane="e_0"/>
        <vehicle id="f1.7" speed="10.739734" pos="717.850799" lane="e_0"/>
        <vehicle id="f1.8" speed="11.231421" pos="631.039808" lane="e_0"/>
        <vehicle id="f1.9" speed="11.588157" pos="572.032029" lane="e_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="f1.0" speed="13.097061" pos="982.056089" lane="e_0"/>
        <vehicle id="f1.1" speed="12.219158" pos="958.610960" lane="e_0"/>
        <vehicle id="f1.10" speed="11.993155" pos="563.264472" lane="e_0"/>
        <vehicle id="f1.11" speed="11.545018" pos="540.550521" lane="e_0"/>
        <vehicle id="f1.12" speed="11.135850" pos="465.954713" lane="e_0"/>
        <vehicle id="f1.13" speed="10.647744" pos="444.697043" lane="e_0"/>
        <vehicle id="f1.2" speed="12.935074" pos="936.365302" lane="e_0"/>
        <vehicle id="f1.3" speed="12.167235" pos="814.058252" lane="e_0"/>
        <vehicle id="f1.4" speed="12.358318" pos="791.878056" lane="e_0"/>
        <vehicle id="f1.5" speed="11.144917" pos="769.547296" lane="e_0"/>
        <vehicle id="f1.6" speed="10.412551" pos="748.085837" lane="e_0"/>
        <vehicle id="f1.7" speed="10.327141" pos="728.177940" lane="e_0"/>
        <vehicle id="f1.8" speed="11.801735" pos="642.841544" lane="e_0"/>
        <vehicle id="f1.9" speed="10.818080" pos="582.850109" lane="e_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="f1.0" speed="12.181923" pos="994.238012" lane="e_0"/>
        <vehicle id="f1.1" speed="12.821510" pos="971.432469" lane="e_0"/>
        <vehicle id="f1.10" speed="11.145674" pos="574.410146" lane="e_0"/>
        <vehicle id="f1.11" speed="12.550773" pos="553.101294" lane="e_0"/>
        <vehicle id="f1.12" speed="10.253321" pos="476.208034" lane="e_0"/>
        <vehicle id="f1.13" speed="10.849990" pos="455.547034" lane="e_0"/>
        <vehicle id="f1.2" speed="12.257307" pos="948.622610" lane="e_0"/>
        <vehicle id="f1.3" speed="11.112939" pos="825.171191" lane="e_0"/>
        <vehicle id="f1.4" speed="12.802909" pos="804.680964" lane="e_0"/>
        <vehicle id="f1.5" speed="12.092107" pos="781.639402" lane="e_0"/>
        <vehicle id="f1.6" speed="11.974092" pos="760.059929" lane="e_0"/>
        <vehicle id="f1.7" speed="10.523414" pos="738.701354" lane="e_0"/>
        <vehicle id="f1.8" speed="11.346665" pos="654.188209" lane="e_0"/>
        <vehicle id="f1.9" speed="11.446312" pos="594.296421" lane="e_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="f1.0" speed="12.253772" pos="1006.491785" lane="e_0"/>
        <vehicle id="f1.1" speed="13.032210" pos="984.464680" lane="e_0"/>
        <vehicle id="f1.10" speed="11.277465" pos="585.687610" lane="e_0"/>
        <vehicle id="f1.11" speed="10.888599" pos="563.989893" lane="e_0"/>
        <vehicle id="f1.12" speed="10.265100" pos="486.473133" lane="e_0"/>
        <vehicle id="f1.13" speed="10.914523" pos="466.461557" lane="e_0"/>
        <vehicle id="f1.2" speed="13.507216" pos="962.129826" lane="e_0"/>
        <vehicle id="f1.3" speed="11.572544" pos="836.743735" lane="e_0"/>
        <vehicle id="f1.4" speed="11.628079" pos="816.309043" lane="e_0"/>
        <vehicle id="f1.5" speed="13.358398" pos="794.997801" lane="e_0"/>
        <vehicle id="f1.6" speed="11.471597" pos="771.531527" lane="e_0"/>
        <vehicle id="f1.7" speed="11.846223" pos="750.547577" lane="e_0"/>
        <vehicle id="f1.8" speed="11.771373" pos="665.959582" lane="e_0"/>
        <vehicle id="f1.9" speed="10.613581" pos="604.910002" lane="e_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="f1.0" speed="11.940464" pos="1018.432248" lane="e_0"/>
        <vehicle id="f1.1" speed="11.831215" pos="996.295894" lane="e_0"/>
        <vehicle id="f1.10" speed="9.972560" pos="595.660171" lane="e_0"/>
        <vehicle id="f1.11" speed="11.759165" pos="575.749058" lane="e_0"/>
        <vehicle id="f1.12" speed="10.595813" pos="497.068947" lane="e_0"/>
        <vehicle id="f1.13" speed="10.096982" pos="476.558539" lane="e_0"/>
        <vehicle id="f1.2" speed="12.317767" pos="974.447593" lane="e_0"/>
        <vehicle id="f1.3" speed="11.470413" pos="848.214147" lane="e_0"/>
        <vehicle id="f1.4" speed="11.046868" pos="827.355911" lane="e_0"/>
        <vehicle id="f1.5" speed="11.900183" pos="806.897984" lane="e_0"/>
        <vehicle id="f1.6" speed="13.556380" pos="785.087907" lane="e_0"/>
        <vehicle id="f1.7" speed="11.221413" pos="761.768990" lane="e_0"/>
        <vehicle id="f1.8" speed="12.149374" pos="678.108956" lane="e_0"/>
        <vehicle id="f1.9" speed="11.109494" pos="616.019496" lane="e_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="f1.0" speed="12.620398" pos="1031.052647" lane="e_0"/>
        <vehicle id="f1.1" speed="12.515419" pos="1008.811313" lane="e_0"/>
        <vehicle id="f1.10" speed="11.083179" pos="606.743349" lane="e_0"/>
        <vehicle id="f1.11" speed="10.042163" pos="585.791220" lane="e_0"/>
        <vehicle id="f1.12" speed="11.248545" pos="508.317491" lane="e_0"/>
        <vehicle id="f1.13" speed="10.437079" pos="486.995618" lane="e_0"/>
        <vehicle id="f1.2" speed="11.491649" pos="985.939242" lane="e_0"/>
        <vehicle id="f1.3" speed="11.810540" pos="860.024687" lane="e_0"/>
        <vehicle id="f1.4" speed="11.954797" pos="839.310708" lane="e_0"/>
        <vehicle id="f1.5" speed="11.118767" pos="818.016751" lane="e_0"/>
        <vehicle id="f1.6" speed="12.062735" pos="797.150642" lane="e_0"/>
        <vehicle id="f1.7" speed="13.491626" pos="775.260615" lane="e_0"/>
        <vehicle id="f1.8" speed="12.243165" pos="690.352121" lane="e_0"/>
        <vehicle id="f1.9" speed="11.208898" pos="627.228394" lane="e_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="f1.0" speed="13.017424" pos="1044.070070" lane="e_0"/>
        <vehicle id="f1.1" speed="12.329690" pos="1021.141003" lane="e_0"/>
        <vehicle id="f1.10" speed="10.549789" pos="617.293139" lane="e_0"/>
        <vehicle id="f1.11" speed="11.352206" pos="597.143426" lane="e_0"/>
        <vehicle id="f1.12" speed="10.834407" pos="519.151899" lane="e_0"/>
        <vehicle id="f1.13" speed="11.484958" pos="498.480576" lane="e_0"/>
        <vehicle id="f1.2" speed="13.314519" pos="999.253761" lane="e_0"/>
        <vehicle id="f1.3" speed="11.170241" pos="871.194928" lane="e_0"/>
        <vehicle id="f1.4" speed="11.434046" pos="850.744754" lane="e_0"/>
        <vehicle id="f1.5" speed="11.600042" pos="829.616793" lane="e_0"/>
        <vehicle id="f1.6" speed="10.897690" pos="808.048331" lane="e_0"/>
        <vehicle id="f1.7" speed="11.952814" pos="787.213430" lane="e_0"/>
        <vehicle id="f1.8" speed="11.499546" pos="701.851667" lane="e_0"/>
        <vehicle id="f1.9" speed="11.426903" pos="638.655297" lane="e_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="f1.0" speed="12.800461" pos="1056.870532" lane="e_0"/>
        <vehicle id="f1.1" speed="13.632970" pos="1034.773973" lane="e_0"/>
        <vehicle id="f1.10" speed="10.977479" pos="628.270617" lane="e_0"/>
        <vehicle id="f1.11" speed="10.526624" pos="607.670050" lane="e_0"/>
        <vehicle id="f1.12" speed="11.265631" pos="530.417530" lane="e_0"/>
        <vehicle id="f1.13" speed="11.193553" pos="509.674130" lane="e_0"/>
        <vehicle id="f1.2" speed="11.886029" pos="1011.139790" lane="e_0"/>
        <vehicle id="f1.3" speed="11.552987" pos="882.747914" lane="e_0"/>
        <vehicle id="f1.4" speed="11.472543" pos="862.217298" lane="e_0"/>
        <vehicle id="f1.5" speed="11.597781" pos="841.214574" lane="e_0"/>
        <vehicle id="f1.6" speed="11.170326" pos="819.218657" lane="e_0"/>
        <vehicle id="f1.7" speed="10.667018" pos="797.880448" lane="e_0"/>
        <vehicle id="f1.8" speed="12.242124" pos="714.093791" lane="e_0"/>
        <vehicle id="f1.9" speed="10.464390" pos="649.119687" lane="e_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="f1.0" speed="12.013401" pos="1068.883933" lane="e_0"/>
        <vehicle id="f1.1" speed="13.342406" pos="1048.116379" lane="e_0"/>
        <vehicle id="f1.10" speed="10.165523" pos="638.436141" lane="e_0"/>
        <vehicle id="f1.11" speed="11.586776" pos="619.256827" lane="e_0"/>
        <vehicle id="f1.12" speed="10.641712" pos="541.059242" lane="e_0"/>
        <vehicle id="f1.13" speed="11.708474" pos="521.382604" lane="e_0"/>
        <vehicle id="f1.2" speed="13.572012" pos="1024.711802" lane="e_0"/>
        <vehicle id="f1.3" speed="11.037832" pos="893.785746" lane="e_0"/>
        <vehicle id="f1.4" speed="10.754343" pos="872.971640" lane="e_0"/>
        <vehicle id="f1.5" speed="10.954086" pos="852.168661" lane="e_0"/>
        <vehicle id="f1.6" speed="12.467558" pos="831.686215" lane="e_0"/>
        <vehicle id="f1.7" speed="11.730400" pos="809.610848" lane="e_0"/>
        <vehicle id="f1.8" speed="11.537914" pos="725.631705" lane="e_0"/>
        <vehicle id="f1.9" speed="10.831627" pos="659.951313" lane="e_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="f1.0" speed="12.353669" pos="1081.237601" lane="e_0"/>
        <vehicle id="f1.1" speed="12.149267" pos="1060.265646" lane="e_0"/>
        <vehicle id="f1.10" speed="10.720970" pos="649.157110" lane="e_0"/>
        <vehicle id="f1.11" speed="9.711556" pos="628.968382" lane="e_0"/>
        <vehicle id="f1.12" speed="11.262659" pos="552.321900" lane="e_0"/>
        <vehicle id="f1.13" speed="9.963190" pos="531.345794" lane="e_0"/>
        <vehicle id="f1.2" speed="13.117624" pos="1037.829426" lane="e_0"/>
        <vehicle id="f1.3" speed="11.857026" pos="905.642772" lane="e_0"/>
        <vehicle id="f1.4" speed="11.205353" pos="884.176993" lane="e_0"/>
        <vehicle id="f1.5" speed="10.308974" pos="862.477635" lane="e_0"/>
        <vehicle id="f1.6" speed="10.814047" pos="842.500262" lane="e_0"/>
        <vehicle id="f1.7" speed="12.263825" pos="821.874673" lane="e_0"/>
        <vehicle id="f1.8" speed="11.498316" pos="737.130022" lane="e_0"/>
        <vehicle id="f1.9" speed="11.236199" pos="671.187512" lane="e_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="f1.0" speed="12.806635" pos="1094.044236" lane="e_0"/>
        <vehicle id="f1.1" speed="11.479785" pos="1071.745431" lane="e_0"/>
        <vehicle id="f1.10" speed="11.973337" pos="661.130448" lane="e_0"/>
        <vehicle id="f1.11" speed="11.155972" pos="640.124354" lane="e_0"/>
        <vehicle id="f1.12" speed="11.077181" pos="563.399082" lane="e_0"/>
        <vehicle id="f1.13" speed="11.159239" pos="542.505032" lane="e_0"/>
        <vehicle id="f1.2" speed="11.842383" pos="1049.671809" lane="e_0"/>
        <vehicle id="f1.3" speed="12.164645" pos="917.807417" lane="e_0"/>
        <vehicle id="f1.4" speed="11.402267" pos="895.579260" lane="e_0"/>
        <vehicle id="f1.5" speed="11.690143" pos="874.167778" lane="e_0"/>
        <vehicle id="f1.6" speed="10.439086" pos="852.939349" lane="e_0"/>
        <vehicle id="f1.7" speed="11.445445" pos="833.320118" lane="e_0"/>
        <vehicle id="f1.8" speed="11.451753" pos="748.581774" lane="e_0"/>
        <vehicle id="f1.9" speed="11.299303" pos="682.486815" lane="e_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="f1.0" speed="12.569079" pos="1106.613315" lane="e_0"/>
        <vehicle id="f1.1" speed="12.965610" pos="1084.711040" lane="e_0"/>
        <vehicle id="f1.10" speed="10.869250" pos="671.999698" lane="e_0"/>
        <vehicle id="f1.11" speed="11.894710" pos="652.019064" lane="e_0"/>
        <vehicle id="f1.12" speed="10.414129" pos="573.813211" lane="e_0"/>
        <vehicle id="f1.13" speed="11.807127" pos="554.312159" lane="e_0"/>
        <vehicle id="f1.2" speed="12.051372" pos="1061.723181" lane="e_0"/>
        <vehicle id="f1.3" speed="11.941655" pos="929.749072" lane="e_0"/>
        <vehicle id="f1.4" speed="12.175615" pos="907.754876" lane="e_0"/>
        <vehicle id="f1.5" speed="11.892620" pos="886.060398" lane="e_0"/>
        <vehicle id="f1.6" speed="12.268183" pos="865.207532" lane="e_0"/>
        <vehicle id="f1.7" speed="10.530353" pos="843.850470" lane="e_0"/>
        <vehicle id="f1.8" speed="10.991212" pos="759.572986" lane="e_0"/>
        <vehicle id="f1.9" speed="11.397726" pos="693.884541" lane="e_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="f1.0" speed="12.474962" pos="1119.088277" lane="e_0"/>
        <vehicle id="f1.1" speed="12.816119" pos="1097.527159" lane="e_0"/>
        <vehicle id="f1.10" speed="11.208893" pos="683.208591" lane="e_0"/>
        <vehicle id="f1.11" speed="11.306984" pos="663.326048" lane="e_0"/>
        <vehicle id="f1.12" speed="10.252441" pos="584.065651" lane="e_0"/>
        <vehicle id="f1.13" speed="9.720078" pos="564.032237" lane="e_0"/>
        <vehicle id="f1.2" speed="13.327134" pos="1075.050315" lane="e_0"/>
        <vehicle id="f1.3" speed="11.705299" pos="941.454371" lane="e_0"/>
        <vehicle id="f1.4" speed="11.734235" pos="919.489111" lane="e_0"/>
        <vehicle id="f1.5" speed="12.064620" pos="898.125017" lane="e_0"/>
        <vehicle id="f1.6" speed="11.488884" pos="876.696417" lane="e_0"/>
        <vehicle id="f1.7" speed="12.445231" pos="856.295702" lane="e_0"/>
        <vehicle id="f1.8" speed="12.046523" pos="771.619509" lane="e_0"/>
        <vehicle id="f1.9" speed="11.562520" pos="705.447061" lane="e_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="f1.0" speed="11.937147" pos="1131.025424" lane="e_0"/>
        <vehicle id="f1.1" speed="12.461717" pos="1109.988875" lane="e_0"/>
        <vehicle id="f1.10" speed="11.494954" pos="694.703545" lane="e_0"/>
        <vehicle id="f1.11" speed="10.882712" pos="674.208760" lane="e_0"/>
        <vehicle id="f1.12" speed="11.262955" pos="595.328606" lane="e_0"/>
        <vehicle id="f1.13" speed="10.798147" pos="574.830384" lane="e_0"/>
        <vehicle id="f1.2" speed="12.583585" pos="1087.633900" lane="e_0"/>
        <vehicle id="f1.3" speed="11.484357" pos="952.938728" lane="e_0"/>
        <vehicle id="f1.4" speed="11.827513" pos="931.316624" lane="e_0"/>
        <vehicle id="f1.5" speed="11.248925" pos="909.373942" lane="e_0"/>
        <vehicle id="f1.6" speed="12.141897" pos="888.838314" lane="e_0"/>
        <vehicle id="f1.7" speed="11.851588" pos="868.147290" lane="e_0"/>
        <vehicle id="f1.8" speed="11.045378" pos="782.664887" lane="e_0"/>
        <vehicle id="f1.9" speed="10.596001" pos="716.043062" lane="e_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="f1.0" speed="13.137610" pos="1144.163034" lane="e_0"/>
        <vehicle id="f1.1" speed="11.935316" pos="1121.924191" lane="e_0"/>
        <vehicle id="f1.10" speed="10.904470" pos="705.608015" lane="e_0"/>
        <vehicle id="f1.11" speed="11.020112" pos="685.228873" lane="e_0"/>
        <vehicle id="f1.12" speed="10.826581" pos="606.155187" lane="e_0"/>
        <vehicle id="f1.13" speed="11.330157" pos="586.160542" lane="e_0"/>
        <vehicle id="f1.2" speed="12.769734" pos="1100.403634" lane="e_0"/>
        <vehicle id="f1.3" speed="11.228985" pos="964.167713" lane="e_0"/>
        <vehicle id="f1.4" speed="11.309553" pos="942.626177" lane="e_0"/>
        <vehicle id="f1.5" speed="12.074422" pos="921.448364" lane="e_0"/>
        <vehicle id="f1.6" speed="10.560700" pos="899.399014" lane="e_0"/>
        <vehicle id="f1.7" speed="11.210401" pos="879.357691" lane="e_0"/>
        <vehicle id="f1.8" speed="12.062383" pos="794.727270" lane="e_0"/>
        <vehicle id="f1.9" speed="11.245900" pos="727.288963" lane="e_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="f1.0" speed="11.910998" pos="1156.074032" lane="e_0"/>
        <vehicle id="f1.1" speed="12.550352" pos="1134.474544" lane="e_0"/>
        <vehicle id="f1.10" speed="11.868487" pos="717.476502" lane="e_0"/>
        <vehicle id="f1.11" speed="11.544587" pos="696.773460" lane="e_0"/>
        <vehicle id="f1.12" speed="11.248451" pos="617.403638" lane="e_0"/>
        <vehicle id="f1.13" speed="11.284302" pos="597.444844" lane="e_0"/>
        <vehicle id="f1.2" speed="11.535309" pos="1111.938942" lane="e_0"/>
        <vehicle id="f1.3" speed="11.500062" pos="975.667775" lane="e_0"/>
        <vehicle id="f1.4" speed="11.076341" pos="953.702518" lane="e_0"/>
        <vehicle id="f1.5" speed="12.016074" pos="933.464438" lane="e_0"/>
        <vehicle id="f1.6" speed="12.289763" pos="911.688777" lane="e_0"/>
        <vehicle id="f1.7" speed="11.172706" pos="890.530397" lane="e_0"/>
        <vehicle id="f1.8" speed="11.718660" pos="806.445930" lane="e_0"/>
        <vehicle id="f1.9" speed="11.561653" pos="738.850616" lane="e_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="f1.0" speed="12.047748" pos="1168.121780" lane="e_0"/>
        <vehicle id="f1.1" speed="11.740933" pos="1146.215477" lane="e_0"/>
        <vehicle id="f1.10" speed="11.332457" pos="728.808958" lane="e_0"/>
        <vehicle id="f1.11" speed="11.369048" pos="708.142508" lane="e_0"/>
        <vehicle id="f1.12" speed="10.093544" pos="627.497181" lane="e_0"/>
        <vehicle id="f1.13" speed="10.667360" pos="608.112204" lane="e_0"/>
        <vehicle id="f1.2" speed="12.321664" pos="1124.260606" lane="e_0"/>
        <vehicle id="f1.3" speed="11.545218" pos="987.212992" lane="e_0"/>
        <vehicle id="f1.4" speed="11.188494" pos="964.891012" lane="e_0"/>
        <vehicle id="f1.5" speed="10.655037" pos="944.119475" lane="e_0"/>
        <vehicle id="f1.6" speed="11.473309" pos="923.162086" lane="e_0"/>
        <vehicle id="f1.7" speed="11.558520" pos="902.088917" lane="e_0"/>
        <vehicle id="f1.8" speed="11.535864" pos="817.981794" lane="e_0"/>
        <vehicle id="f1.9" speed="10.974967" pos="749.825583" lane="e_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="f1.0" speed="12.067345" pos="1180.189126" lane="e_0"/>
        <vehicle id="f1.1" speed="12.342394" pos="1158.557871" lane="e_0"/>
        <vehicle id="f1.10" speed="11.033825" pos="739.842784" lane="e_0"/>
        <vehicle id="f1.11" speed="11.674059" pos="719.816567" lane="e_0"/>
        <vehicle id="f1.12" speed="11.024503" pos="638.521685" lane="e_0"/>
        <vehicle id="f1.13" speed="9.548668" pos="617.660872" lane="e_0"/>
        <vehicle id="f1.2" speed="12.323693" pos="1136.584299" lane="e_0"/>
        <vehicle id="f1.3" speed="11.926458" pos="999.139450" lane="e_0"/>
        <vehicle id="f1.4" speed="12.051431" pos="976.942443" lane="e_0"/>
        <vehicle id="f1.5" speed="11.615949" pos="955.735424" lane="e_0"/>
        <vehicle id="f1.6" speed="11.420914" pos="934.583000" lane="e_0"/>
        <vehicle id="f1.7" speed="11.846053" pos="913.934971" lane="e_0"/>
        <vehicle id="f1.8" speed="11.017659" pos="828.999452" lane="e_0"/>
        <vehicle id="f1.9" speed="11.378510" pos="761.204092" lane="e_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="f1.0" speed="12.298676" pos="1192.487802" lane="e_0"/>
        <vehicle id="f1.1" speed="11.770883" pos="1170.328754" lane="e_0"/>
        <vehicle id="f1.10" speed="11.529376" pos="751.372160" lane="e_0"/>
        <vehicle id="f1.11" speed="10.911882" pos="730.728449" lane="e_0"/>
        <vehicle id="f1.12" speed="10.317725" pos="648.839410" lane="e_0"/>
        <vehicle id="f1.13" speed="10.722157" pos="628.383029" lane="e_0"/>
        <vehicle id="f1.2" speed="12.248887" pos="1148.833186" lane="e_0"/>
        <vehicle id="f1.3" speed="12.178903" pos="1011.318353" lane="e_0"/>
        <vehicle id="f1.4" speed="12.384029" pos="989.326473" lane="e_0"/>
        <vehicle id="f1.5" speed="12.253686" pos="967.989111" lane="e_0"/>
        <vehicle id="f1.6" speed="12.146816" pos="946.729816" lane="e_0"/>
        <vehicle id="f1.7" speed="11.967445" pos="925.902416" lane="e_0"/>
        <vehicle id="f1.8" speed="11.384880" pos="840.384332" lane="e_0"/>
        <vehicle id="f1.9" speed="11.088046" pos="772.292138" lane="e_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="f1.0" speed="12.495674" pos="1204.983476" lane="e_0"/>
        <vehicle id="f1.1" speed="12.685023" pos="1183.013777" lane="e_0"/>
        <vehicle id="f1.10" speed="11.340496" pos="762.712656" lane="e_0"/>
        <vehicle id="f1.11" speed="11.300212" pos="742.028660" lane="e_0"/>
        <vehicle id="f1.12" speed="11.147519" pos="659.986929" lane="e_0"/>
        <vehicle id="f1.13" speed="10.572884" pos="638.955913" lane="e_0"/>
        <vehicle id="f1.2" speed="11.404275" pos="1160.237461" lane="e_0"/>
        <vehicle id="f1.3" speed="11.178567" pos="1022.496919" lane="e_0"/>
        <vehicle id="f1.4" speed="12.216889" pos="1001.543362" lane="e_0"/>
        <vehicle id="f1.5" speed="11.609774" pos="979.598885" lane="e_0"/>
        <vehicle id="f1.6" speed="12.026003" pos="958.755819" lane="e_0"/>
        <vehicle id="f1.7" speed="12.425080" pos="938.327496" lane="e_0"/>
        <vehicle id="f1.8" speed="11.118275" pos="851.502607" lane="e_0"/>
        <vehicle id="f1.9" speed="10.706298" pos="782.998436" lane="e_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="f1.0" speed="13.134470" pos="1218.117946" lane="e_0"/>
        <vehicle id="f1.1" speed="12.606653" pos="1195.620430" lane="e_0"/>
        <vehicle id="f1.10" speed="11.221842" pos="773.934498" lane="e_0"/>
        <vehicle id="f1.11" speed="11.152220" pos="753.180880" lane="e_0"/>
        <vehicle id="f1.12" speed="11.302831" pos="671.289760" lane="e_0"/>
        <vehicle id="f1.13" speed="10.667083" pos="649.622996" lane="e_0"/>
        <vehicle id="f1.2" speed="12.554662" pos="1172.792123" lane="e_0"/>
        <vehicle id="f1.3" speed="11.219799" pos="1033.716719" lane="e_0"/>
        <vehicle id="f1.4" speed="11.130161" pos="1012.673523" lane="e_0"/>
        <vehicle id="f1.5" speed="12.127915" pos="991.726800" lane="e_0"/>
        <vehicle id="f1.6" speed="11.271901" pos="970.027720" lane="e_0"/>
        <vehicle id="f1.7" speed="11.279885" pos="949.607381" lane="e_0"/>
        <vehicle id="f1.8" speed="11.981072" pos="863.483679" lane="e_0"/>
        <vehicle id="f1.9" speed="10.561565" pos="793.560001" lane="e_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="f1.0" speed="12.716123" pos="1230.834069" lane="e_0"/>
        <vehicle id="f1.1" speed="12.900850" pos="1208.521279" lane="e_0"/>
        <vehicle id="f1.10" speed="10.629812" pos="784.564310" lane="e_0"/>
        <vehicle id="f1.11" speed="11.187088" pos="764.367967" lane="e_0"/>
        <vehicle id="f1.12" speed="10.653553" pos="681.943312" lane="e_0"/>
        <vehicle id="f1.13" speed="11.670958" pos="661.293954" lane="e_0"/>
        <vehicle id="f1.2" speed="12.743260" pos="1185.535383" lane="e_0"/>
        <vehicle id="f1.3" speed="11.412230" pos="1045.128949" lane="e_0"/>
        <vehicle id="f1.4" speed="11.484014" pos="1024.157537" lane="e_0"/>
        <vehicle id="f1.5" speed="11.180755" pos="1002.907555" lane="e_0"/>
        <vehicle id="f1.6" speed="12.249253" pos="982.276973" lane="e_0"/>
        <vehicle id="f1.7" speed="11.702744" pos="961.310125" lane="e_0"/>
        <vehicle id="f1.8" speed="11.082519" pos="874.566198" lane="e_0"/>
        <vehicle id="f1.9" speed="10.791345" pos="804.351346" lane="e_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="f1.0" speed="12.153138" pos="1242.987207" lane="e_0"/>
        <vehicle id="f1.1" speed="12.231066" pos="1220.752345" lane="e_0"/>
        <vehicle id="f1.10" speed="11.098380" pos="795.662690" lane="e_0"/>
        <vehicle id="f1.11" speed="10.721171" pos="775.089139" lane="e_0"/>
        <vehicle id="f1.12" speed="10.117175" pos="692.060488" lane="e_0"/>
        <vehicle id="f1.13" speed="10.390436" pos="671.684390" lane="e_0"/>
        <vehicle id="f1.2" speed="13.181143" pos="1198.716527" lane="e_0"/>
        <vehicle id="f1.3" speed="11.852521" pos="1056.981470" lane="e_0"/>
        <vehicle id="f1.4" speed="11.289578" pos="1035.447115" lane="e_0"/>
        <vehicle id="f1.5" speed="11.558321" pos="1014.465875" lane="e_0"/>
        <vehicle id="f1.6" speed="10.709291" pos="992.986264" lane="e_0"/>
        <vehicle id="f1.7" speed="11.747850" pos="973.057975" lane="e_0"/>
        <vehicle id="f1.8" speed="11.023548" pos="885.589746" lane="e_0"/>
        <vehicle id="f1.9" speed="10.700248" pos="815.051593" lane="e_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="f1.0" speed="12.532136" pos="1255.519343" lane="e_0"/>
        <vehicle id="f1.1" speed="12.013786" pos="1232.766132" lane="e_0"/>
        <vehicle id="f1.10" speed="10.668756" pos="806.331446" lane="e_0"/>
        <vehicle id="f1.11" speed="11.484567" pos="786.573705" lane="e_0"/>
        <vehicle id="f1.12" speed="10.498318" pos="702.558805" lane="e_0"/>
        <vehicle id="f1.13" speed="10.282938" pos="681.967328" lane="e_0"/>
        <vehicle id="f1.2" speed="12.663266" pos="1211.379792" lane="e_0"/>
        <vehicle id="f1.3" speed="12.153761" pos="1069.135231" lane="e_0"/>
        <vehicle id="f1.4" speed="11.982589" pos="1047.429704" lane="e_0"/>
        <vehicle id="f1.5" speed="11.960179" pos="1026.426055" lane="e_0"/>
        <vehicle id="f1.6" speed="11.091042" pos="1004.077306" lane="e_0"/>
        <vehicle id="f1.7" speed="10.474909" pos="983.532885" lane="e_0"/>
        <vehicle id="f1.8" speed="11.617521" pos="897.207267" lane="e_0"/>
        <vehicle id="f1.9" speed="11.284024" pos="826.335617" lane="e_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="f1.0" speed="12.859698" pos="1268.379041" lane="e_0"/>
        <vehicle id="f1.1" speed="12.994795" pos="1245.760927" lane="e_0"/>
        <vehicle id="f1.10" speed="11.509931" pos="817.841376" lane="e_0"/>
        <vehicle id="f1.11" speed="10.291116" pos="796.864822" lane="e_0"/>
        <vehicle id="f1.12" speed="10.488602" pos="713.047407" lane="e_0"/>
        <vehicle id="f1.13" speed="11.128284" pos="693.095611" lane="e_0"/>
        <vehicle id="f1.2" speed="12.539015" pos="1223.918807" lane="e_0"/>
        <vehicle id="f1.3" speed="11.541426" pos="1080.676656" lane="e_0"/>
        <vehicle id="f1.4" speed="12.669806" pos="1060.099510" lane="e_0"/>
        <vehicle id="f1.5" speed="11.891121" pos="1038.317175" lane="e_0"/>
        <vehicle id="f1.6" speed="12.756243" pos="1016.833548" lane="e_0"/>
        <vehicle id="f1.7" speed="10.981639" pos="994.514524" lane="e_0"/>
        <vehicle id="f1.8" speed="12.060451" pos="909.267719" lane="e_0"/>
        <vehicle id="f1.9" speed="11.215270" pos="837.550887" lane="e_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="f1.0" speed="12.935443" pos="1281.314484" lane="e_0"/>
        <vehicle id="f1.1" speed="12.678675" pos="1258.439602" lane="e_0"/>
        <vehicle id="f1.10" speed="11.322335" pos="829.163711" lane="e_0"/>
        <vehicle id="f1.11" speed="11.382623" pos="808.247444" lane="e_0"/>
        <vehicle id="f1.12" speed="11.071763" pos="724.119171" lane="e_0"/>
        <vehicle id="f1.13" speed="10.851663" pos="703.947274" lane="e_0"/>
        <vehicle id="f1.2" speed="12.994203" pos="1236.913010" lane="e_0"/>
        <vehicle id="f1.3" speed="11.704708" pos="1092.381365" lane="e_0"/>
        <vehicle id="f1.4" speed="10.887174" pos="1070.986684" lane="e_0"/>
        <vehicle id="f1.5" speed="12.070369" pos="1050.387545" lane="e_0"/>
        <vehicle id="f1.6" speed="11.972139" pos="1028.805688" lane="e_0"/>
        <vehicle id="f1.7" speed="12.773697" pos="1007.288220" lane="e_0"/>
        <vehicle id="f1.8" speed="11.390100" pos="920.657819" lane="e_0"/>
        <vehicle id="f1.9" speed="10.470618" pos="848.021505" lane="e_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="f1.0" speed="13.118758" pos="1294.433241" lane="e_0"/>
        <vehicle id="f1.1" speed="12.617864" pos="1271.057466" lane="e_0"/>
        <vehicle id="f1.10" speed="10.609183" pos="839.772894" lane="e_0"/>
        <vehicle id="f1.11" speed="11.325228" pos="819.572673" lane="e_0"/>
        <vehicle id="f1.12" speed="10.722727" pos="734.841897" lane="e_0"/>
        <vehicle id="f1.13" speed="11.142019" pos="715.089293" lane="e_0"/>
        <vehicle id="f1.2" speed="12.908032" pos="1249.821042" lane="e_0"/>
        <vehicle id="f1.3" speed="11.791261" pos="1104.172625" lane="e_0"/>
        <vehicle id="f1.4" speed="12.072198" pos="1083.058883" lane="e_0"/>
        <vehicle id="f1.5" speed="11.172258" pos="1061.559803" lane="e_0"/>
        <vehicle id="f1.6" speed="12.510418" pos="1041.316106" lane="e_0"/>
        <vehicle id="f1.7" speed="12.612236" pos="1019.900456" lane="e_0"/>
        <vehicle id="f1.8" speed="12.142612" pos="932.800431" lane="e_0"/>
        <vehicle id="f1.9" speed="11.022331" pos="859.043836" lane="e_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="f1.0" speed="12.903653" pos="1307.336894" lane="e_0"/>
        <vehicle id="f1.1" speed="12.740590" pos="1283.798057" lane="e_0"/>
        <vehicle id="f1.10" speed="10.232301" pos="850.005195" lane="e_0"/>
        <vehicle id="f1.11" speed="10.680373" pos="830.253046" lane="e_0"/>
        <vehicle id="f1.12" speed="10.505468" pos="745.347366" lane="e_0"/>
        <vehicle id="f1.13" speed="10.338232" pos="725.427525" lane="e_0"/>
        <vehicle id="f1.2" speed="12.516833" pos="1262.337875" lane="e_0"/>
        <vehicle id="f1.3" speed="12.072495" pos="1116.245121" lane="e_0"/>
        <vehicle id="f1.4" speed="11.743979" pos="1094.802862" lane="e_0"/>
        <vehicle id="f1.5" speed="12.285030" pos="1073.844832" lane="e_0"/>
        <vehicle id="f1.6" speed="10.798224" pos="1052.114330" lane="e_0"/>
        <vehicle id="f1.7" speed="12.560438" pos="1032.460894" lane="e_0"/>
        <vehicle id="f1.8" speed="12.206819" pos="945.007250" lane="e_0"/>
        <vehicle id="f1.9" speed="11.615683" pos="870.659519" lane="e_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="f1.0" speed="13.065600" pos="1320.402495" lane="e_0"/>
        <vehicle id="f1.1" speed="13.171132" pos="1296.969188" lane="e_0"/>
        <vehicle id="f1.10" speed="11.080168" pos="861.085364" lane="e_0"/>
        <vehicle id="f1.11" speed="10.795378" pos="841.048425" lane="e_0"/>
        <vehicle id="f1.12" speed="10.349001" pos="755.696367" lane="e_0"/>
        <vehicle id="f1.13" speed="10.366798" pos="735.794323" lane="e_0"/>
        <vehicle id="f1.2" speed="12.011135" pos="1274.349010" lane="e_0"/>
        <vehicle id="f1.3" speed="12.035797" pos="1128.280918" lane="e_0"/>
        <vehicle id="f1.4" speed="11.498282" pos="1106.301144" lane="e_0"/>
        <vehicle id="f1.5" speed="11.824524" pos="1085.669356" lane="e_0"/>
        <vehicle id="f1.6" speed="12.853786" pos="1064.968116" lane="e_0"/>
        <vehicle id="f1.7" speed="11.246254" pos="1043.707149" lane="e_0"/>
        <vehicle id="f1.8" speed="11.897984" pos="956.905234" lane="e_0"/>
        <vehicle id="f1.9" speed="10.606870" pos="881.266389" lane="e_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="f1.0" speed="12.932010" pos="1333.334504" lane="e_0"/>
        <vehicle id="f1.1" speed="12.608743" pos="1309.577931" lane="e_0"/>
        <vehicle id="f1.10" speed="10.818334" pos="871.903697" lane="e_0"/>
        <vehicle id="f1.11" speed="10.874780" pos="851.923204" lane="e_0"/>
        <vehicle id="f1.12" speed="10.720444" pos="766.416811" lane="e_0"/>
        <vehicle id="f1.13" speed="10.096345" pos="745.890668" lane="e_0"/>
        <vehicle id="f1.2" speed="13.468206" pos="1287.817217" lane="e_0"/>
        <vehicle id="f1.3" speed="11.542300" pos="1139.823218" lane="e_0"/>
        <vehicle id="f1.4" speed="12.368509" pos="1118.669653" lane="e_0"/>
        <vehicle id="f1.5" speed="10.841196" pos="1096.510553" lane="e_0"/>
        <vehicle id="f1.6" speed="11.653216" pos="1076.621332" lane="e_0"/>
        <vehicle id="f1.7" speed="12.848895" pos="1056.556043" lane="e_0"/>
        <vehicle id="f1.8" speed="11.454194" pos="968.359428" lane="e_0"/>
        <vehicle id="f1.9" speed="10.747719" pos="892.014108" lane="e_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="f1.0" speed="12.200175" pos="1345.534679" lane="e_0"/>
        <vehicle id="f1.1" speed="13.823854" pos="1323.401785" lane="e_0"/>
        <vehicle id="f1.10" speed="10.703102" pos="882.606800" lane="e_0"/>
        <vehicle id="f1.11" speed="10.397552" pos="862.320757" lane="e_0"/>
        <vehicle id="f1.12" speed="10.629991" pos="777.046802" lane="e_0"/>
        <vehicle id="f1.13" speed="11.449063" pos="757.339731" lane="e_0"/>
        <vehicle id="f1.2" speed="13.111378" pos="1300.928595" lane="e_0"/>
        <vehicle id="f1.3" speed="12.047807" pos="1151.871025" lane="e_0"/>
        <vehicle id="f1.4" speed="11.917554" pos="1130.587206" lane="e_0"/>
        <vehicle id="f1.5" speed="12.958654" pos="1109.469207" lane="e_0"/>
        <vehicle id="f1.6" speed="10.429517" pos="1087.050849" lane="e_0"/>
        <vehicle id="f1.7" speed="11.063592" pos="1067.619635" lane="e_0"/>
        <vehicle id="f1.8" speed="11.094156" pos="979.453584" lane="e_0"/>
        <vehicle id="f1.9" speed="10.637888" pos="902.651996" lane="e_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="f1.0" speed="13.032563" pos="1358.567243" lane="e_0"/>
        <vehicle id="f1.1" speed="11.883368" pos="1335.285154" lane="e_0"/>
        <vehicle id="f1.10" speed="10.782855" pos="893.389654" lane="e_0"/>
        <vehicle id="f1.11" speed="11.160113" pos="873.480870" lane="e_0"/>
        <vehicle id="f1.12" speed="11.295646" pos="788.342449" lane="e_0"/>
        <vehicle id="f1.13" speed="10.422197" pos="767.761928" lane="e_0"/>
        <vehicle id="f1.2" speed="13.529302" pos="1314.457897" lane="e_0"/>
        <vehicle id="f1.3" speed="11.779477" pos="1163.650502" lane="e_0"/>
        <vehicle id="f1.4" speed="11.933742" pos="1142.520948" lane="e_0"/>
        <vehicle id="f1.5" speed="11.967723" pos="1121.436929" lane="e_0"/>
        <vehicle id="f1.6" speed="12.714305" pos="1099.765154" lane="e_0"/>
        <vehicle id="f1.7" speed="10.793419" pos="1078.413054" lane="e_0"/>
        <vehicle id="f1.8" speed="11.907909" pos="991.361493" lane="e_0"/>
        <vehicle id="f1.9" speed="10.777034" pos="913.429030" lane="e_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="f1.0" speed="12.753184" pos="1371.320427" lane="e_0"/>
        <vehicle id="f1.1" speed="12.743631" pos="1348.028785" lane="e_0"/>
        <vehicle id="f1.10" speed="10.592478" pos="903.982132" lane="e_0"/>
        <vehicle id="f1.11" speed="10.708337" pos="884.189207" lane="e_0"/>
        <vehicle id="f1.12" speed="10.438906" pos="798.781355" lane="e_0"/>
        <vehicle id="f1.13" speed="11.428636" pos="779.190563" lane="e_0"/>
        <vehicle id="f1.2" speed="12.089449" pos="1326.547346" lane="e_0"/>
        <vehicle id="f1.3" speed="12.123902" pos="1175.774405" lane="e_0"/>
        <vehicle id="f1.4" speed="11.970090" pos="1154.491038" lane="e_0"/>
        <vehicle id="f1.5" speed="11.787565" pos="1133.224494" lane="e_0"/>
        <vehicle id="f1.6" speed="12.546383" pos="1112.311537" lane="e_0"/>
        <vehicle id="f1.7" speed="12.790055" pos="1091.203109" lane="e_0"/>
        <vehicle id="f1.8" speed="11.100240" pos="1002.461732" lane="e_0"/>
        <vehicle id="f1.9" speed="11.289856" pos="924.718886" lane="e_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="f1.0" speed="12.145964" pos="1383.466391" lane="e_0"/>
        <vehicle id="f1.1" speed="12.855783" pos="1360.884568" lane="e_0"/>
        <vehicle id="f1.10" speed="10.969417" pos="914.951550" lane="e_0"/>
        <vehicle id="f1.11" speed="10.396464" pos="894.585671" lane="e_0"/>
        <vehicle id="f1.12" speed="10.760582" pos="809.541936" lane="e_0"/>
        <vehicle id="f1.13" speed="10.255405" pos="789.445968" lane="e_0"/>
        <vehicle id="f1.2" speed="12.507925" pos="1339.055271" lane="e_0"/>
        <vehicle id="f1.3" speed="11.616411" pos="1187.390816" lane="e_0"/>
        <vehicle id="f1.4" speed="12.563727" pos="1167.054765" lane="e_0"/>
        <vehicle id="f1.5" speed="11.809115" pos="1145.033609" lane="e_0"/>
        <vehicle id="f1.6" speed="11.630790" pos="1123.942327" lane="e_0"/>
        <vehicle id="f1.7" speed="11.942195" pos="1103.145305" lane="e_0"/>
        <vehicle id="f1.8" speed="11.495032" pos="1013.956764" lane="e_0"/>
        <vehicle id="f1.9" speed="11.010596" pos="935.729482" lane="e_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="f1.0" speed="13.006033" pos="1396.472424" lane="e_0"/>
        <vehicle id="f1.1" speed="12.631846" pos="1373.516414" lane="e_0"/>
        <vehicle id="f1.10" speed="11.303116" pos="926.254665" lane="e_0"/>
        <vehicle id="f1.11" speed="10.953516" pos="905.539187" lane="e_0"/>
        <vehicle id="f1.12" speed="10.039269" pos="819.581206" lane="e_0"/>
        <vehicle id="f1.13" speed="10.942591" pos="800.388559" lane="e_0"/>
        <vehicle id="f1.2" speed="12.977712" pos="1352.032983" lane="e_0"/>
        <vehicle id="f1.3" speed="11.801187" pos="1199.192003" lane="e_0"/>
        <vehicle id="f1.4" speed="11.550617" pos="1178.605383" lane="e_0"/>
        <vehicle id="f1.5" speed="12.046329" pos="1157.079938" lane="e_0"/>
        <vehicle id="f1.6" speed="11.563145" pos="1135.505472" lane="e_0"/>
        <vehicle id="f1.7" speed="11.396046" pos="1114.541351" lane="e_0"/>
        <vehicle id="f1.8" speed="11.515913" pos="1025.472677" lane="e_0"/>
        <vehicle id="f1.9" speed="11.418002" pos="947.147484" lane="e_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="f1.0" speed="12.384380" pos="1408.856803" lane="e_0"/>
        <vehicle id="f1.1" speed="12.527969" pos="1386.044383" lane="e_0"/>
        <vehicle id="f1.10" speed="11.867055" pos="938.121721" lane="e_0"/>
        <vehicle id="f1.11" speed="10.834174" pos="916.373361" lane="e_0"/>
        <vehicle id="f1.12" speed="11.079202" pos="830.660407" lane="e_0"/>
        <vehicle id="f1.13" speed="10.475808" pos="810.864367" lane="e_0"/>
        <vehicle id="f1.2" speed="12.773646" pos="1364.806630" lane="e_0"/>
        <vehicle id="f1.3" speed="12.230073" pos="1211.422076" lane="e_0"/>
        <vehicle id="f1.4" speed="12.097014" pos="1190.702397" lane="e_0"/>
        <vehicle id="f1.5" speed="12.082294" pos="1169.162232" lane="e_0"/>
        <vehicle id="f1.6" speed="12.523324" pos="1148.028796" lane="e_0"/>
        <vehicle id="f1.7" speed="11.721507" pos="1126.262857" lane="e_0"/>
        <vehicle id="f1.8" speed="11.938180" pos="1037.410857" lane="e_0"/>
        <vehicle id="f1.9" speed="11.101508" pos="958.248992" lane="e_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="f1.0" speed="12.801263" pos="1421.658067" lane="e_0"/>
        <vehicle id="f1.1" speed="12.312436" pos="1398.356819" lane="e_0"/>
        <vehicle id="f1.10" speed="11.076247" pos="949.197967" lane="e_0"/>
        <vehicle id="f1.11" speed="11.754440" pos="928.127801" lane="e_0"/>
        <vehicle id="f1.12" speed="10.044647" pos="840.705054" lane="e_0"/>
        <vehicle id="f1.13" speed="10.188049" pos="821.052416" lane="e_0"/>
        <vehicle id="f1.2" speed="12.705512" pos="1377.512141" lane="e_0"/>
        <vehicle id="f1.3" speed="12.167518" pos="1223.589595" lane="e_0"/>
        <vehicle id="f1.4" speed="11.393814" pos="1202.096211" lane="e_0"/>
        <vehicle id="f1.5" speed="11.649390" pos="1180.811621" lane="e_0"/>
        <vehicle id="f1.6" speed="12.494704" pos="1160.523500" lane="e_0"/>
        <vehicle id="f1.7" speed="13.036736" pos="1139.299594" lane="e_0"/>
        <vehicle id="f1.8" speed="11.576060" pos="1048.986917" lane="e_0"/>
        <vehicle id="f1.9" speed="11.711946" pos="969.960938" lane="e_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="f1.0" speed="13.026236" pos="1434.684303" lane="e_0"/>
        <vehicle id="f1.1" speed="12.560100" pos="1410.916919" lane="e_0"/>
        <vehicle id="f1.10" speed="11.893347" pos="961.091315" lane="e_0"/>
        <vehicle id="f1.11" speed="11.269247" pos="939.397048" lane="e_0"/>
        <vehicle id="f1.12" speed="11.099585" pos="851.804639" lane="e_0"/>
        <vehicle id="f1.13" speed="9.807212" pos="830.859628" lane="e_0"/>
        <vehicle id="f1.2" speed="12.138971" pos="1389.651112" lane="e_0"/>
        <vehicle id="f1.3" speed="11.491070" pos="1235.080665" lane="e_0"/>
        <vehicle id="f1.4" speed="11.515495" pos="1213.611706" lane="e_0"/>
        <vehicle id="f1.5" speed="10.997791" pos="1191.809413" lane="e_0"/>
        <vehicle id="f1.6" speed="10.903474" pos="1171.426974" lane="e_0"/>
        <vehicle id="f1.7" speed="12.897215" pos="1152.196808" lane="e_0"/>
        <vehicle id="f1.8" speed="11.195731" pos="1060.182648" lane="e_0"/>
        <vehicle id="f1.9" speed="10.468074" pos="980.429012" lane="e_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="f1.0" speed="12.302651" pos="1446.986954" lane="e_0"/>
        <vehicle id="f1.1" speed="12.887594" pos="1423.804513" lane="e_0"/>
        <vehicle id="f1.10" speed="9.923941" pos="971.015255" lane="e_0"/>
        <vehicle id="f1.11" speed="12.393386" pos="951.790434" lane="e_0"/>
        <vehicle id="f1.12" speed="11.078582" pos="862.883222" lane="e_0"/>
        <vehicle id="f1.13" speed="10.622668" pos="841.482297" lane="e_0"/>
        <vehicle id="f1.2" speed="11.753480" pos="1401.404592" lane="e_0"/>
        <vehicle id="f1.3" speed="11.305874" pos="1246.386538" lane="e_0"/>
        <vehicle id="f1.4" speed="11.592908" pos="1225.204614" lane="e_0"/>
        <vehicle id="f1.5" speed="11.748547" pos="1203.557960" lane="e_0"/>
        <vehicle id="f1.6" speed="10.882577" pos="1182.309551" lane="e_0"/>
        <vehicle id="f1.7" speed="10.559100" pos="1162.755908" lane="e_0"/>
        <vehicle id="f1.8" speed="11.893952" pos="1072.076600" lane="e_0"/>
        <vehicle id="f1.9" speed="10.645504" pos="991.074516" lane="e_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="f1.0" speed="12.751104" pos="1459.738058" lane="e_0"/>
        <vehicle id="f1.1" speed="12.504676" pos="1436.309189" lane="e_0"/>
        <vehicle id="f1.10" speed="10.489283" pos="981.504538" lane="e_0"/>
        <vehicle id="f1.11" speed="9.525788" pos="961.316221" lane="e_0"/>
        <vehicle id="f1.12" speed="10.946519" pos="873.829741" lane="e_0"/>
        <vehicle id="f1.13" speed="11.905553" pos="853.387849" lane="e_0"/>
        <vehicle id="f1.2" speed="12.990460" pos="1414.395052" lane="e_0"/>
        <vehicle id="f1.3" speed="11.980509" pos="1258.367047" lane="e_0"/>
        <vehicle id="f1.4" speed="11.437664" pos="1236.642278" lane="e_0"/>
        <vehicle id="f1.5" speed="11.486702" pos="1215.044662" lane="e_0"/>
        <vehicle id="f1.6" speed="12.099701" pos="1194.409253" lane="e_0"/>
        <vehicle id="f1.7" speed="10.583807" pos="1173.339715" lane="e_0"/>
        <vehicle id="f1.8" speed="12.108637" pos="1084.185238" lane="e_0"/>
        <vehicle id="f1.9" speed="10.816262" pos="1001.890777" lane="e_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="f1.0" speed="12.416277" pos="1472.154335" lane="e_0"/>
        <vehicle id="f1.1" speed="13.074584" pos="1449.383773" lane="e_0"/>
        <vehicle id="f1.10" speed="11.068335" pos="992.572874" lane="e_0"/>
        <vehicle id="f1.11" speed="10.631413" pos="971.947634" lane="e_0"/>
        <vehicle id="f1.12" speed="11.147000" pos="884.976741" lane="e_0"/>
        <vehicle id="f1.13" speed="10.898126" pos="864.285975" lane="e_0"/>
        <vehicle id="f1.2" speed="12.940158" pos="1427.335210" lane="e_0"/>
        <vehicle id="f1.3" speed="11.028249" pos="1269.395297" lane="e_0"/>
        <vehicle id="f1.4" speed="12.102780" pos="1248.745058" lane="e_0"/>
        <vehicle id="f1.5" speed="11.907146" pos="1226.951808" lane="e_0"/>
        <vehicle id="f1.6" speed="11.343571" pos="1205.752824" lane="e_0"/>
        <vehicle id="f1.7" speed="11.817266" pos="1185.156981" lane="e_0"/>
        <vehicle id="f1.8" speed="12.190554" pos="1096.375792" lane="e_0"/>
        <vehicle id="f1.9" speed="11.255661" pos="1013.146439" lane="e_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="f1.0" speed="13.089500" pos="1485.243835" lane="e_0"/>
        <vehicle id="f1.1" speed="12.653774" pos="1462.037547" lane="e_0"/>
        <vehicle id="f1.10" speed="10.975342" pos="1003.548216" lane="e_0"/>
        <vehicle id="f1.11" speed="11.750113" pos="983.697747" lane="e_0"/>
        <vehicle id="f1.12" speed="10.333443" pos="895.310183" lane="e_0"/>
        <vehicle id="f1.13" speed="11.676217" pos="875.962192" lane="e_0"/>
        <vehicle id="f1.2" speed="12.262234" pos="1439.597445" lane="e_0"/>
        <vehicle id="f1.3" speed="11.977618" pos="1281.372915" lane="e_0"/>
        <vehicle id="f1.4" speed="11.316186" pos="1260.061244" lane="e_0"/>
        <vehicle id="f1.5" speed="11.942661" pos="1238.894469" lane="e_0"/>
        <vehicle id="f1.6" speed="11.451255" pos="1217.204080" lane="e_0"/>
        <vehicle id="f1.7" speed="11.813100" pos="1196.970081" lane="e_0"/>
        <vehicle id="f1.8" speed="11.926892" pos="1108.302684" lane="e_0"/>
        <vehicle id="f1.9" speed="11.555189" pos="1024.701628" lane="e_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="f1.0" speed="12.397557" pos="1497.641391" lane="e_0"/>
        <vehicle id="f1.1" speed="13.230956" pos="1475.268503" lane="e_0"/>
        <vehicle id="f1.10" speed="11.174458" pos="1014.722674" lane="e_0"/>
        <vehicle id="f1.11" speed="10.463618" pos="994.161365" lane="e_0"/>
        <vehicle id="f1.12" speed="10.067204" pos="905.377387" lane="e_0"/>
        <vehicle id="f1.13" speed="10.306885" pos="886.269077" lane="e_0"/>
        <vehicle id="f1.2" speed="12.802501" pos="1452.399946" lane="e_0"/>
        <vehicle id="f1.3" speed="11.451936" pos="1292.824851" lane="e_0"/>
        <vehicle id="f1.4" speed="12.053243" pos="1272.114487" lane="e_0"/>
        <vehicle id="f1.5" speed="11.066806" pos="1249.961275" lane="e_0"/>
        <vehicle id="f1.6" speed="12.238041" pos="1229.442121" lane="e_0"/>
        <vehicle id="f1.7" speed="11.739794" pos="1208.709875" lane="e_0"/>
        <vehicle id="f1.8" speed="11.049537" pos="1119.352221" lane="e_0"/>
        <vehicle id="f1.9" speed="10.629715" pos="1035.331343" lane="e_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="f1.0" speed="13.010301" pos="1510.651692" lane="e_0"/>
        <vehicle id="f1.1" speed="12.009515" pos="1487.278017" lane="e_0"/>
        <vehicle id="f1.10" speed="10.492243" pos="1025.214917" lane="e_0"/>
        <vehicle id="f1.11" speed="10.864999" pos="1005.026364" lane="e_0"/>
        <vehicle id="f1.12" speed="10.574924" pos="915.952311" lane="e_0"/>
        <vehicle id="f1.13" speed="10.518050" pos="896.787127" lane="e_0"/>
        <vehicle id="f1.2" speed="12.882239" pos="1465.282185" lane="e_0"/>
        <vehicle id="f1.3" speed="10.951660" pos="1303.776510" lane="e_0"/>
        <vehicle id="f1.4" speed="10.817902" pos="1282.932389" lane="e_0"/>
        <vehicle id="f1.5" speed="12.653064" pos="1262.614338" lane="e_0"/>
        <vehicle id="f1.6" speed="11.481652" pos="1240.923773" lane="e_0"/>
        <vehicle id="f1.7" speed="12.076112" pos="1220.785987" lane="e_0"/>
        <vehicle id="f1.8" speed="12.171480" pos="1131.523701" lane="e_0"/>
        <vehicle id="f1.9" speed="10.531277" pos="1045.862620" lane="e_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="f1.0" speed="12.077510" pos="1522.729202" lane="e_0"/>
        <vehicle id="f1.1" speed="12.832350" pos="1500.110367" lane="e_0"/>
        <vehicle id="f1.10" speed="11.189540" pos="1036.404457" lane="e_0"/>
        <vehicle id="f1.11" speed="10.981687" pos="1016.008051" lane="e_0"/>
        <vehicle id="f1.12" speed="10.262792" pos="926.215103" lane="e_0"/>
        <vehicle id="f1.13" speed="10.631612" pos="907.418738" lane="e_0"/>
        <vehicle id="f1.2" speed="12.656250" pos="1477.938435" lane="e_0"/>
        <vehicle id="f1.3" speed="11.163545" pos="1314.940055" lane="e_0"/>
        <vehicle id="f1.4" speed="10.714966" pos="1293.647355" lane="e_0"/>
        <vehicle id="f1.5" speed="10.508633" pos="1273.122971" lane="e_0"/>
        <vehicle id="f1.6" speed="12.903115" pos="1253.826888" lane="e_0"/>
        <vehicle id="f1.7" speed="10.827298" pos="1231.613286" lane="e_0"/>
        <vehicle id="f1.8" speed="12.045172" pos="1143.568873" lane="e_0"/>
        <vehicle id="f1.9" speed="10.662989" pos="1056.525608" lane="e_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="f1.0" speed="12.307131" pos="1535.036332" lane="e_0"/>
        <vehicle id="f1.1" speed="12.267065" pos="1512.377432" lane="e_0"/>
        <vehicle id="f1.10" speed="10.253797" pos="1046.658254" lane="e_0"/>
        <vehicle id="f1.11" speed="11.170629" pos="1027.178679" lane="e_0"/>
        <vehicle id="f1.12" speed="10.750864" pos="936.965967" lane="e_0"/>
        <vehicle id="f1.13" speed="9.679066" pos="917.097804" lane="e_0"/>
        <vehicle id="f1.2" speed="12.765226" pos="1490.703661" lane="e_0"/>
        <vehicle id="f1.3" speed="11.059642" pos="1325.999697" lane="e_0"/>
        <vehicle id="f1.4" speed="11.573117" pos="1305.220472" lane="e_0"/>
        <vehicle id="f1.5" speed="11.073383" pos="1284.196354" lane="e_0"/>
        <vehicle id="f1.6" speed="9.797089" pos="1263.623977" lane="e_0"/>
        <vehicle id="f1.7" speed="12.662500" pos="1244.275786" lane="e_0"/>
        <vehicle id="f1.8" speed="11.747746" pos="1155.316620" lane="e_0"/>
        <vehicle id="f1.9" speed="10.847784" pos="1067.373392" lane="e_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="f1.0" speed="12.681859" pos="1547.718191" lane="e_0"/>
        <vehicle id="f1.1" speed="12.087819" pos="1524.465252" lane="e_0"/>
        <vehicle id="f1.10" speed="11.334693" pos="1057.992946" lane="e_0"/>
        <vehicle id="f1.11" speed="10.366751" pos="1037.545431" lane="e_0"/>
        <vehicle id="f1.12" speed="10.152292" pos="947.118259" lane="e_0"/>
        <vehicle id="f1.13" speed="10.780703" pos="927.878507" lane="e_0"/>
        <vehicle id="f1.2" speed="12.300817" pos="1503.004477" lane="e_0"/>
        <vehicle id="f1.3" speed="11.428536" pos="1337.428233" lane="e_0"/>
        <vehicle id="f1.4" speed="11.407378" pos="1316.627851" lane="e_0"/>
        <vehicle id="f1.5" speed="11.521402" pos="1295.717756" lane="e_0"/>
        <vehicle id="f1.6" speed="10.767489" pos="1274.391466" lane="e_0"/>
        <vehicle id="f1.7" speed="9.910088" pos="1254.185874" lane="e_0"/>
        <vehicle id="f1.8" speed="11.604388" pos="1166.921008" lane="e_0"/>
        <vehicle id="f1.9" speed="10.984929" pos="1078.358321" lane="e_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="f1.0" speed="12.672828" pos="1560.391020" lane="e_0"/>
        <vehicle id="f1.1" speed="12.962500" pos="1537.427752" lane="e_0"/>
        <vehicle id="f1.10" speed="10.389629" pos="1068.382575" lane="e_0"/>
        <vehicle id="f1.11" speed="11.439306" pos="1048.984737" lane="e_0"/>
        <vehicle id="f1.12" speed="10.505719" pos="957.623978" lane="e_0"/>
        <vehicle id="f1.13" speed="9.731398" pos="937.609905" lane="e_0"/>
        <vehicle id="f1.2" speed="12.005186" pos="1515.009663" lane="e_0"/>
        <vehicle id="f1.3" speed="12.153263" pos="1349.581496" lane="e_0"/>
        <vehicle id="f1.4" speed="10.873738" pos="1327.501588" lane="e_0"/>
        <vehicle id="f1.5" speed="11.776884" pos="1307.494640" lane="e_0"/>
        <vehicle id="f1.6" speed="11.477855" pos="1285.869321" lane="e_0"/>
        <vehicle id="f1.7" speed="10.707486" pos="1264.893360" lane="e_0"/>
        <vehicle id="f1.8" speed="12.105958" pos="1179.026966" lane="e_0"/>
        <vehicle id="f1.9" speed="11.174674" pos="1089.532996" lane="e_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="f1.0" speed="12.736510" pos="1573.127530" lane="e_0"/>
        <vehicle id="f1.1" speed="12.675148" pos="1550.102900" lane="e_0"/>
        <vehicle id="f1.10" speed="10.837529" pos="1079.220105" lane="e_0"/>
        <vehicle id="f1.11" speed="10.146936" pos="1059.131673" lane="e_0"/>
        <vehicle id="f1.12" speed="10.296563" pos="967.920540" lane="e_0"/>
        <vehicle id="f1.13" speed="9.877836" pos="947.487741" lane="e_0"/>
        <vehicle id="f1.2" speed="13.404468" pos="1528.414131" lane="e_0"/>
        <vehicle id="f1.3" speed="12.023118" pos="1361.604614" lane="e_0"/>
        <vehicle id="f1.4" speed="11.902135" pos="1339.403724" lane="e_0"/>
        <vehicle id="f1.5" speed="10.275590" pos="1317.770230" lane="e_0"/>
        <vehicle id="f1.6" speed="11.753268" pos="1297.622589" lane="e_0"/>
        <vehicle id="f1.7" speed="11.499507" pos="1276.392866" lane="e_0"/>
        <vehicle id="f1.8" speed="11.564426" pos="1190.591391" lane="e_0"/>
        <vehicle id="f1.9" speed="10.771762" pos="1100.304758" lane="e_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="f1.0" speed="12.974710" pos="1586.102239" lane="e_0"/>
        <vehicle id="f1.1" speed="12.646038" pos="1562.748938" lane="e_0"/>
        <vehicle id="f1.10" speed="10.968202" pos="1090.188307" lane="e_0"/>
        <vehicle id="f1.11" speed="10.492547" pos="1069.624220" lane="e_0"/>
        <vehicle id="f1.12" speed="10.330543" pos="978.251083" lane="e_0"/>
        <vehicle id="f1.13" speed="10.532799" pos="958.020540" lane="e_0"/>
        <vehicle id="f1.2" speed="12.774116" pos="1541.188248" lane="e_0"/>
        <vehicle id="f1.3" speed="11.320793" pos="1372.925408" lane="e_0"/>
        <vehicle id="f1.4" speed="12.592340" pos="1351.996063" lane="e_0"/>
        <vehicle id="f1.5" speed="11.633444" pos="1329.403675" lane="e_0"/>
        <vehicle id="f1.6" speed="10.098810" pos="1307.721399" lane="e_0"/>
        <vehicle id="f1.7" speed="12.225686" pos="1288.618553" lane="e_0"/>
        <vehicle id="f1.8" speed="12.214333" pos="1202.805724" lane="e_0"/>
        <vehicle id="f1.9" speed="11.469753" pos="1111.774511" lane="e_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="f1.0" speed="12.032092" pos="1598.134331" lane="e_0"/>
        <vehicle id="f1.1" speed="12.844404" pos="1575.593342" lane="e_0"/>
        <vehicle id="f1.10" speed="12.175835" pos="1102.364142" lane="e_0"/>
        <vehicle id="f1.11" speed="10.881352" pos="1080.505572" lane="e_0"/>
        <vehicle id="f1.12" speed="10.805266" pos="989.056348" lane="e_0"/>
        <vehicle id="f1.13" speed="10.477235" pos="968.497775" lane="e_0"/>
        <vehicle id="f1.2" speed="12.672549" pos="1553.860797" lane="e_0"/>
        <vehicle id="f1.3" speed="12.106077" pos="1385.031485" lane="e_0"/>
        <vehicle id="f1.4" speed="10.955676" pos="1362.951739" lane="e_0"/>
        <vehicle id="f1.5" speed="12.727930" pos="1342.131605" lane="e_0"/>
        <vehicle id="f1.6" speed="12.338900" pos="1320.060300" lane="e_0"/>
        <vehicle id="f1.7" speed="10.107354" pos="1298.725907" lane="e_0"/>
        <vehicle id="f1.8" speed="11.157537" pos="1213.963261" lane="e_0"/>
        <vehicle id="f1.9" speed="11.141561" pos="1122.916071" lane="e_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="f1.0" speed="12.135403" pos="1610.269734" lane="e_0"/>
        <vehicle id="f1.1" speed="12.332905" pos="1587.926248" lane="e_0"/>
        <vehicle id="f1.10" speed="10.944525" pos="1113.308667" lane="e_0"/>
        <vehicle id="f1.11" speed="12.125104" pos="1092.630676" lane="e_0"/>
        <vehicle id="f1.12" speed="10.419606" pos="999.475954" lane="e_0"/>
        <vehicle id="f1.13" speed="10.820874" pos="979.318649" lane="e_0"/>
        <vehicle id="f1.2" speed="13.111892" pos="1566.972689" lane="e_0"/>
        <vehicle id="f1.3" speed="11.607603" pos="1396.639088" lane="e_0"/>
        <vehicle id="f1.4" speed="12.632273" pos="1375.584013" lane="e_0"/>
        <vehicle id="f1.5" speed="11.211854" pos="1353.343459" lane="e_0"/>
        <vehicle id="f1.6" speed="12.403127" pos="1332.463427" lane="e_0"/>
        <vehicle id="f1.7" speed="11.703908" pos="1310.429815" lane="e_0"/>
        <vehicle id="f1.8" speed="11.321878" pos="1225.285139" lane="e_0"/>
        <vehicle id="f1.9" speed="11.719797" pos="1134.635868" lane="e_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="f1.0" speed="12.466345" pos="1622.736079" lane="e_0"/>
        <vehicle id="f1.1" speed="12.106731" pos="1600.032979" lane="e_0"/>
        <vehicle id="f1.10" speed="11.663523" pos="1124.972189" lane="e_0"/>
        <vehicle id="f1.11" speed="11.393124" pos="1104.023800" lane="e_0"/>
        <vehicle id="f1.12" speed="10.800632" pos="1010.276587" lane="e_0"/>
        <vehicle id="f1.13" speed="10.614497" pos="989.933145" lane="e_0"/>
        <vehicle id="f1.2" speed="12.378784" pos="1579.351473" lane="e_0"/>
        <vehicle id="f1.3" speed="11.461130" pos="1408.100218" lane="e_0"/>
        <vehicle id="f1.4" speed="11.807023" pos="1387.391035" lane="e_0"/>
        <vehicle id="f1.5" speed="12.259862" pos="1365.603320" lane="e_0"/>
        <vehicle id="f1.6" speed="11.698169" pos="1344.161596" lane="e_0"/>
        <vehicle id="f1.7" speed="11.866158" pos="1322.295973" lane="e_0"/>
        <vehicle id="f1.8" speed="11.076939" pos="1236.362078" lane="e_0"/>
        <vehicle id="f1.9" speed="11.290379" pos="1145.926248" lane="e_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="f1.0" speed="12.571279" pos="1635.307359" lane="e_0"/>
        <vehicle id="f1.1" speed="13.003955" pos="1613.036934" lane="e_0"/>
        <vehicle id="f1.10" speed="11.216382" pos="1136.188571" lane="e_0"/>
        <vehicle id="f1.11" speed="11.925325" pos="1115.949125" lane="e_0"/>
        <vehicle id="f1.12" speed="11.298196" pos="1021.574782" lane="e_0"/>
        <vehicle id="f1.13" speed="10.537311" pos="1000.470456" lane="e_0"/>
        <vehicle id="f1.2" speed="11.233188" pos="1590.584661" lane="e_0"/>
        <vehicle id="f1.3" speed="11.440433" pos="1419.540651" lane="e_0"/>
        <vehicle id="f1.4" speed="11.844124" pos="1399.235159" lane="e_0"/>
        <vehicle id="f1.5" speed="11.448179" pos="1377.051499" lane="e_0"/>
        <vehicle id="f1.6" speed="12.058050" pos="1356.219646" lane="e_0"/>
        <vehicle id="f1.7" speed="12.406136" pos="1334.702109" lane="e_0"/>
        <vehicle id="f1.8" speed="11.600270" pos="1247.962348" lane="e_0"/>
        <vehicle id="f1.9" speed="11.604628" pos="1157.530876" lane="e_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="f1.0" speed="12.038126" pos="1647.345485" lane="e_0"/>
        <vehicle id="f1.1" speed="12.533143" pos="1625.570077" lane="e_0"/>
        <vehicle id="f1.10" speed="11.430777" pos="1147.619348" lane="e_0"/>
        <vehicle id="f1.11" speed="10.876959" pos="1126.826084" lane="e_0"/>
        <vehicle id="f1.12" speed="11.123438" pos="1032.698221" lane="e_0"/>
        <vehicle id="f1.13" speed="11.063952" pos="1011.534408" lane="e_0"/>
        <vehicle id="f1.2" speed="12.403042" pos="1602.987703" lane="e_0"/>
        <vehicle id="f1.3" speed="12.106992" pos="1431.647642" lane="e_0"/>
        <vehicle id="f1.4" speed="11.160446" pos="1410.395605" lane="e_0"/>
        <vehicle id="f1.5" speed="11.595927" pos="1388.647426" lane="e_0"/>
        <vehicle id="f1.6" speed="11.170090" pos="1367.389737" lane="e_0"/>
        <vehicle id="f1.7" speed="11.683769" pos="1346.385878" lane="e_0"/>
        <vehicle id="f1.8" speed="11.058676" pos="1259.021024" lane="e_0"/>
        <vehicle id="f1.9" speed="11.705732" pos="1169.236607" lane="e_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="f1.0" speed="12.422712" pos="1659.768197" lane="e_0"/>
        <vehicle id="f1.1" speed="12.296787" pos="1637.866864" lane="e_0"/>
        <vehicle id="f1.10" speed="11.306002" pos="1158.925350" lane="e_0"/>
        <vehicle id="f1.11" speed="10.867380" pos="1137.693464" lane="e_0"/>
        <vehicle id="f1.12" speed="10.735648" pos="1043.433868" lane="e_0"/>
        <vehicle id="f1.13" speed="11.810242" pos="1023.344650" lane="e_0"/>
        <vehicle id="f1.2" speed="12.593824" pos="1615.581527" lane="e_0"/>
        <vehicle id="f1.3" speed="12.150270" pos="1443.797912" lane="e_0"/>
        <vehicle id="f1.4" speed="12.103637" pos="1422.499242" lane="e_0"/>
        <vehicle id="f1.5" speed="12.088840" pos="1400.736265" lane="e_0"/>
        <vehicle id="f1.6" speed="11.358804" pos="1378.748540" lane="e_0"/>
        <vehicle id="f1.7" speed="11.812159" pos="1358.198037" lane="e_0"/>
        <vehicle id="f1.8" speed="11.043248" pos="1270.064271" lane="e_0"/>
        <vehicle id="f1.9" speed="10.643089" pos="1179.879697" lane="e_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="f1.0" speed="13.024678" pos="1672.792874" lane="e_0"/>
        <vehicle id="f1.1" speed="12.775241" pos="1650.642105" lane="e_0"/>
        <vehicle id="f1.10" speed="10.448977" pos="1169.374327" lane="e_0"/>
        <vehicle id="f1.11" speed="11.709419" pos="1149.402883" lane="e_0"/>
        <vehicle id="f1.12" speed="10.647250" pos="1054.081118" lane="e_0"/>
        <vehicle id="f1.13" speed="11.057557" pos="1034.402207" lane="e_0"/>
        <vehicle id="f1.2" speed="11.845677" pos="1627.427204" lane="e_0"/>
        <vehicle id="f1.3" speed="12.024691" pos="1455.822604" lane="e_0"/>
        <vehicle id="f1.4" speed="11.608836" pos="1434.108078" lane="e_0"/>
        <vehicle id="f1.5" speed="12.580866" pos="1413.317132" lane="e_0"/>
        <vehicle id="f1.6" speed="12.726073" pos="1391.474614" lane="e_0"/>
        <vehicle id="f1.7" speed="10.833632" pos="1369.031669" lane="e_0"/>
        <vehicle id="f1.8" speed="11.060831" pos="1281.125102" lane="e_0"/>
        <vehicle id="f1.9" speed="11.303871" pos="1191.183568" lane="e_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="f1.0" speed="12.403229" pos="1685.196103" lane="e_0"/>
        <vehicle id="f1.1" speed="12.759518" pos="1663.401623" lane="e_0"/>
        <vehicle id="f1.10" speed="12.299306" pos="1181.673632" lane="e_0"/>
        <vehicle id="f1.11" speed="10.337961" pos="1159.740844" lane="e_0"/>
        <vehicle id="f1.12" speed="10.888190" pos="1064.969308" lane="e_0"/>
        <vehicle id="f1.13" speed="11.008922" pos="1045.411130" lane="e_0"/>
        <vehicle id="f1.2" speed="13.172392" pos="1640.599596" lane="e_0"/>
        <vehicle id="f1.3" speed="11.746771" pos="1467.569374" lane="e_0"/>
        <vehicle id="f1.4" speed="12.683113" pos="1446.791191" lane="e_0"/>
        <vehicle id="f1.5" speed="11.201681" pos="1424.518813" lane="e_0"/>
        <vehicle id="f1.6" speed="12.731994" pos="1404.206607" lane="e_0"/>
        <vehicle id="f1.7" speed="13.166378" pos="1382.198048" lane="e_0"/>
        <vehicle id="f1.8" speed="11.214216" pos="1292.339317" lane="e_0"/>
        <vehicle id="f1.9" speed="10.711534" pos="1201.895102" lane="e_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="f1.0" speed="12.654268" pos="1697.850371" lane="e_0"/>
        <vehicle id="f1.1" speed="12.494457" pos="1675.896080" lane="e_0"/>
        <vehicle id="f1.10" speed="10.422428" pos="1192.096060" lane="e_0"/>
        <vehicle id="f1.11" speed="11.743970" pos="1171.484814" lane="e_0"/>
        <vehicle id="f1.12" speed="10.733856" pos="1075.703164" lane="e_0"/>
        <vehicle id="f1.13" speed="10.514664" pos="1055.925794" lane="e_0"/>
        <vehicle id="f1.2" speed="12.881402" pos="1653.480998" lane="e_0"/>
        <vehicle id="f1.3" speed="11.117294" pos="1478.686669" lane="e_0"/>
        <vehicle id="f1.4" speed="11.061096" pos="1457.852287" lane="e_0"/>
        <vehicle id="f1.5" speed="12.179353" pos="1436.698166" lane="e_0"/>
        <vehicle id="f1.6" speed="11.287940" pos="1415.494547" lane="e_0"/>
        <vehicle id="f1.7" speed="12.718439" pos="1394.916487" lane="e_0"/>
        <vehicle id="f1.8" speed="11.806886" pos="1304.146203" lane="e_0"/>
        <vehicle id="f1.9" speed="11.110573" pos="1213.005675" lane="e_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="f1.0" speed="12.879901" pos="1710.730272" lane="e_0"/>
        <vehicle id="f1.1" speed="13.211241" pos="1689.107321" lane="e_0"/>
        <vehicle id="f1.10" speed="11.331984" pos="1203.428044" lane="e_0"/>
        <vehicle id="f1.11" speed="11.274324" pos="1182.759138" lane="e_0"/>
        <vehicle id="f1.12" speed="10.132439" pos="1085.835603" lane="e_0"/>
        <vehicle id="f1.13" speed="10.843112" pos="1066.768906" lane="e_0"/>
        <vehicle id="f1.2" speed="12.712827" pos="1666.193825" lane="e_0"/>
        <vehicle id="f1.3" speed="11.053294" pos="1489.739962" lane="e_0"/>
        <vehicle id="f1.4" speed="11.672876" pos="1469.525163" lane="e_0"/>
        <vehicle id="f1.5" speed="11.602410" pos="1448.300576" lane="e_0"/>
        <vehicle id="f1.6" speed="12.457805" pos="1427.952352" lane="e_0"/>
        <vehicle id="f1.7" speed="11.133392" pos="1406.049878" lane="e_0"/>
        <vehicle id="f1.8" speed="11.610047" pos="1315.756250" lane="e_0"/>
        <vehicle id="f1.9" speed="11.520494" pos="1224.526168" lane="e_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="f1.0" speed="12.700775" pos="1723.431047" lane="e_0"/>
        <vehicle id="f1.1" speed="12.279273" pos="1701.386594" lane="e_0"/>
        <vehicle id="f1.10" speed="11.981257" pos="1215.409301" lane="e_0"/>
        <vehicle id="f1.11" speed="10.675754" pos="1193.434892" lane="e_0"/>
        <vehicle id="f1.12" speed="10.072348" pos="1095.907951" lane="e_0"/>
        <vehicle id="f1.13" speed="10.013506" pos="1076.782412" lane="e_0"/>
        <vehicle id="f1.2" speed="13.078980" pos="1679.272805" lane="e_0"/>
        <vehicle id="f1.3" speed="11.879005" pos="1501.618967" lane="e_0"/>
        <vehicle id="f1.4" speed="10.784852" pos="1480.310015" lane="e_0"/>
        <vehicle id="f1.5" speed="12.070320" pos="1460.370896" lane="e_0"/>
        <vehicle id="f1.6" speed="12.000325" pos="1439.952677" lane="e_0"/>
        <vehicle id="f1.7" speed="12.829209" pos="1418.879088" lane="e_0"/>
        <vehicle id="f1.8" speed="11.395326" pos="1327.151577" lane="e_0"/>
        <vehicle id="f1.9" speed="11.065935" pos="1235.592104" lane="e_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="f1.0" speed="12.978625" pos="1736.409672" lane="e_0"/>
        <vehicle id="f1.1" speed="12.590504" pos="1713.977098" lane="e_0"/>
        <vehicle id="f1.10" speed="10.830557" pos="1226.239858" lane="e_0"/>
        <vehicle id="f1.11" speed="12.409056" pos="1205.843949" lane="e_0"/>
        <vehicle id="f1.12" speed="11.234540" pos="1107.142490" lane="e_0"/>
        <vehicle id="f1.13" speed="10.073231" pos="1086.855643" lane="e_0"/>
        <vehicle id="f1.2" speed="12.518100" pos="1691.790905" lane="e_0"/>
        <vehicle id="f1.3" speed="11.121046" pos="1512.740013" lane="e_0"/>
        <vehicle id="f1.4" speed="12.411033" pos="1492.721047" lane="e_0"/>
        <vehicle id="f1.5" speed="10.640350" pos="1471.011246" lane="e_0"/>
        <vehicle id="f1.6" speed="11.056683" pos="1451.009360" lane="e_0"/>
        <vehicle id="f1.7" speed="12.284611" pos="1431.163699" lane="e_0"/>
        <vehicle id="f1.8" speed="11.605071" pos="1338.756648" lane="e_0"/>
        <vehicle id="f1.9" speed="11.346186" pos="1246.938290" lane="e_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="f1.0" speed="12.196938" pos="1748.606610" lane="e_0"/>
        <vehicle id="f1.1" speed="13.042381" pos="1727.019479" lane="e_0"/>
        <vehicle id="f1.10" speed="11.915754" pos="1238.155612" lane="e_0"/>
        <vehicle id="f1.11" speed="11.027631" pos="1216.871579" lane="e_0"/>
        <vehicle id="f1.12" speed="10.708052" pos="1117.850542" lane="e_0"/>
        <vehicle id="f1.13" speed="10.664108" pos="1097.519751" lane="e_0"/>
        <vehicle id="f1.2" speed="13.015856" pos="1704.806761" lane="e_0"/>
        <vehicle id="f1.3" speed="11.200151" pos="1523.940165" lane="e_0"/>
        <vehicle id="f1.4" speed="10.419216" pos="1503.140263" lane="e_0"/>
        <vehicle id="f1.5" speed="12.556086" pos="1483.567332" lane="e_0"/>
        <vehicle id="f1.6" speed="10.993847" pos="1462.003208" lane="e_0"/>
        <vehicle id="f1.7" speed="10.877308" pos="1442.041007" lane="e_0"/>
        <vehicle id="f1.8" speed="12.010031" pos="1350.766679" lane="e_0"/>
        <vehicle id="f1.9" speed="10.923192" pos="1257.861482" lane="e_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="f1.0" speed="12.437594" pos="1761.044204" lane="e_0"/>
        <vehicle id="f1.1" speed="12.062980" pos="1739.082458" lane="e_0"/>
        <vehicle id="f1.10" speed="10.777427" pos="1248.933038" lane="e_0"/>
        <vehicle id="f1.11" speed="11.912765" pos="1228.784345" lane="e_0"/>
        <vehicle id="f1.12" speed="10.800747" pos="1128.651289" lane="e_0"/>
        <vehicle id="f1.13" speed="10.769183" pos="1108.288934" lane="e_0"/>
        <vehicle id="f1.2" speed="13.488698" pos="1718.295460" lane="e_0"/>
        <vehicle id="f1.3" speed="11.857610" pos="1535.797775" lane="e_0"/>
        <vehicle id="f1.4" speed="10.891549" pos="1514.031812" lane="e_0"/>
        <vehicle id="f1.5" speed="10.041844" pos="1493.609176" lane="e_0"/>
        <vehicle id="f1.6" speed="12.469156" pos="1474.472364" lane="e_0"/>
        <vehicle id="f1.7" speed="10.797023" pos="1452.838030" lane="e_0"/>
        <vehicle id="f1.8" speed="11.576218" pos="1362.342897" lane="e_0"/>
        <vehicle id="f1.9" speed="11.040868" pos="1268.902350" lane="e_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="f1.0" speed="12.444355" pos="1773.488558" lane="e_0"/>
        <vehicle id="f1.1" speed="12.117014" pos="1751.199473" lane="e_0"/>
        <vehicle id="f1.10" speed="11.031381" pos="1259.964419" lane="e_0"/>
        <vehicle id="f1.11" speed="11.046857" pos="1239.831201" lane="e_0"/>
        <vehicle id="f1.12" speed="10.969771" pos="1139.621060" lane="e_0"/>
        <vehicle id="f1.13" speed="10.320957" pos="1118.609891" lane="e_0"/>
        <vehicle id="f1.2" speed="12.268840" pos="1730.564300" lane="e_0"/>
        <vehicle id="f1.3" speed="12.105992" pos="1547.903767" lane="e_0"/>
        <vehicle id="f1.4" speed="12.423554" pos="1526.455366" lane="e_0"/>
        <vehicle id="f1.5" speed="11.133573" pos="1504.742749" lane="e_0"/>
        <vehicle id="f1.6" speed="9.452845" pos="1483.925209" lane="e_0"/>
        <vehicle id="f1.7" speed="12.925728" pos="1465.763758" lane="e_0"/>
        <vehicle id="f1.8" speed="11.027975" pos="1373.370872" lane="e_0"/>
        <vehicle id="f1.9" speed="10.756441" pos="1279.658791" lane="e_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="f1.0" speed="12.334688" pos="1785.823246" lane="e_0"/>
        <vehicle id="f1.1" speed="12.541046" pos="1763.740519" lane="e_0"/>
        <vehicle id="f1.10" speed="10.378817" pos="1270.343236" lane="e_0"/>
        <vehicle id="f1.11" speed="11.034613" pos="1250.865815" lane="e_0"/>
        <vehicle id="f1.12" speed="11.286514" pos="1150.907574" lane="e_0"/>
        <vehicle id="f1.13" speed="11.099331" pos="1129.709222" lane="e_0"/>
        <vehicle id="f1.2" speed="11.924713" pos="1742.489013" lane="e_0"/>
        <vehicle id="f1.3" speed="11.198893" pos="1559.102660" lane="e_0"/>
        <vehicle id="f1.4" speed="12.686793" pos="1539.142159" lane="e_0"/>
        <vehicle id="f1.5" speed="11.746964" pos="1516.489713" lane="e_0"/>
        <vehicle id="f1.6" speed="11.658230" pos="1495.583439" lane="e_0"/>
        <vehicle id="f1.7" speed="8.763655" pos="1474.527413" lane="e_0"/>
        <vehicle id="f1.8" speed="11.327161" pos="1384.698033" lane="e_0"/>
        <vehicle id="f1.9" speed="10.608569" pos="1290.267360" lane="e_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="f1.0" speed="12.883323" pos="1798.706569" lane="e_0"/>
        <vehicle id="f1.1" speed="12.753646" pos="1776.494165" lane="e_0"/>
        <vehicle id="f1.10" speed="10.173530" pos="1280.516766" lane="e_0"/>
        <vehicle id="f1.11" speed="10.171075" pos="1261.036890" lane="e_0"/>
        <vehicle id="f1.12" speed="11.089631" pos="1161.997205" lane="e_0"/>
        <vehicle id="f1.13" speed="10.936428" pos="1140.645650" lane="e_0"/>
        <vehicle id="f1.2" speed="12.643802" pos="1755.132815" lane="e_0"/>
        <vehicle id="f1.3" speed="11.984921" pos="1571.087581" lane="e_0"/>
        <vehicle id="f1.4" speed="10.745635" pos="1549.887794" lane="e_0"/>
        <vehicle id="f1.5" speed="12.849097" pos="1529.338811" lane="e_0"/>
        <vehicle id="f1.6" speed="12.274111" pos="1507.857550" lane="e_0"/>
        <vehicle id="f1.7" speed="10.590091" pos="1485.117504" lane="e_0"/>
        <vehicle id="f1.8" speed="12.122584" pos="1396.820617" lane="e_0"/>
        <vehicle id="f1.9" speed="11.294608" pos="1301.561969" lane="e_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="f1.0" speed="12.323317" pos="1811.029886" lane="e_0"/>
        <vehicle id="f1.1" speed="12.768946" pos="1789.263110" lane="e_0"/>
        <vehicle id="f1.10" speed="10.932068" pos="1291.448834" lane="e_0"/>
        <vehicle id="f1.11" speed="9.726407" pos="1270.763297" lane="e_0"/>
        <vehicle id="f1.12" speed="10.242453" pos="1172.239658" lane="e_0"/>
        <vehicle id="f1.13" speed="10.758495" pos="1151.404145" lane="e_0"/>
        <vehicle id="f1.2" speed="12.812909" pos="1767.945724" lane="e_0"/>
        <vehicle id="f1.3" speed="11.302811" pos="1582.390392" lane="e_0"/>
        <vehicle id="f1.4" speed="12.426936" pos="1562.314730" lane="e_0"/>
        <vehicle id="f1.5" speed="10.466175" pos="1539.804986" lane="e_0"/>
        <vehicle id="f1.6" speed="12.910028" pos="1520.767578" lane="e_0"/>
        <vehicle id="f1.7" speed="11.904744" pos="1497.022248" lane="e_0"/>
        <vehicle id="f1.8" speed="11.318978" pos="1408.139595" lane="e_0"/>
        <vehicle id="f1.9" speed="10.951504" pos="1312.513473" lane="e_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="f1.0" speed="12.655548" pos="1823.685435" lane="e_0"/>
        <vehicle id="f1.1" speed="11.743071" pos="1801.006181" lane="e_0"/>
        <vehicle id="f1.10" speed="11.805314" pos="1303.254147" lane="e_0"/>
        <vehicle id="f1.11" speed="10.859678" pos="1281.622975" lane="e_0"/>
        <vehicle id="f1.12" speed="11.210578" pos="1183.450236" lane="e_0"/>
        <vehicle id="f1.13" speed="10.316464" pos="1161.720609" lane="e_0"/>
        <vehicle id="f1.2" speed="12.249582" pos="1780.195306" lane="e_0"/>
        <vehicle id="f1.3" speed="12.056462" pos="1594.446854" lane="e_0"/>
        <vehicle id="f1.4" speed="11.460282" pos="1573.775012" lane="e_0"/>
        <vehicle id="f1.5" speed="12.537865" pos="1552.342851" lane="e_0"/>
        <vehicle id="f1.6" speed="10.441827" pos="1531.209405" lane="e_0"/>
        <vehicle id="f1.7" speed="13.469909" pos="1510.492158" lane="e_0"/>
        <vehicle id="f1.8" speed="11.092688" pos="1419.232283" lane="e_0"/>
        <vehicle id="f1.9" speed="11.622658" pos="1324.136132" lane="e_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="f1.0" speed="12.901635" pos="1836.587070" lane="e_0"/>
        <vehicle id="f1.1" speed="12.393884" pos="1813.400065" lane="e_0"/>
        <vehicle id="f1.10" speed="11.048294" pos="1314.302441" lane="e_0"/>
        <vehicle id="f1.11" speed="11.396455" pos="1293.019430" lane="e_0"/>
        <vehicle id="f1.12" speed="10.259062" pos="1193.709299" lane="e_0"/>
        <vehicle id="f1.13" speed="11.404405" pos="1173.125014" lane="e_0"/>
        <vehicle id="f1.2" speed="12.230847" pos="1792.426153" lane="e_0"/>
        <vehicle id="f1.3" speed="12.080258" pos="1606.527112" lane="e_0"/>
        <vehicle id="f1.4" speed="12.192056" pos="1585.967067" lane="e_0"/>
        <vehicle id="f1.5" speed="11.144531" pos="1563.487382" lane="e_0"/>
        <vehicle id="f1.6" speed="12.144771" pos="1543.354177" lane="e_0"/>
        <vehicle id="f1.7" speed="10.530831" pos="1521.022989" lane="e_0"/>
        <vehicle id="f1.8" speed="11.710073" pos="1430.942356" lane="e_0"/>
        <vehicle id="f1.9" speed="10.820531" pos="1334.956663" lane="e_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="f1.0" speed="12.727524" pos="1849.314594" lane="e_0"/>
        <vehicle id="f1.1" speed="13.310693" pos="1826.710758" lane="e_0"/>
        <vehicle id="f1.10" speed="10.786701" pos="1325.089142" lane="e_0"/>
        <vehicle id="f1.11" speed="11.510783" pos="1304.530213" lane="e_0"/>
        <vehicle id="f1.12" speed="10.789504" pos="1204.498803" lane="e_0"/>
        <vehicle id="f1.13" speed="10.194485" pos="1183.319499" lane="e_0"/>
        <vehicle id="f1.2" speed="12.416309" pos="1804.842462" lane="e_0"/>
        <vehicle id="f1.3" speed="11.167228" pos="1617.694340" lane="e_0"/>
        <vehicle id="f1.4" speed="11.912920" pos="1597.879987" lane="e_0"/>
        <vehicle id="f1.5" speed="12.648955" pos="1576.136337" lane="e_0"/>
        <vehicle id="f1.6" speed="10.873039" pos="1554.227216" lane="e_0"/>
        <vehicle id="f1.7" speed="12.995414" pos="1534.018402" lane="e_0"/>
        <vehicle id="f1.8" speed="11.909442" pos="1442.851798" lane="e_0"/>
        <vehicle id="f1.9" speed="10.655810" pos="1345.612473" lane="e_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="f1.0" speed="12.454226" pos="1861.768820" lane="e_0"/>
        <vehicle id="f1.1" speed="13.042886" pos="1839.753644" lane="e_0"/>
        <vehicle id="f1.10" speed="11.262503" pos="1336.351645" lane="e_0"/>
        <vehicle id="f1.11" speed="11.395268" pos="1315.925481" lane="e_0"/>
        <vehicle id="f1.12" speed="10.192731" pos="1214.691533" lane="e_0"/>
        <vehicle id="f1.13" speed="11.016928" pos="1194.336426" lane="e_0"/>
        <vehicle id="f1.2" speed="13.055206" pos="1817.897668" lane="e_0"/>
        <vehicle id="f1.3" speed="11.120480" pos="1628.814820" lane="e_0"/>
        <vehicle id="f1.4" speed="11.166464" pos="1609.046452" lane="e_0"/>
        <vehicle id="f1.5" speed="12.404133" pos="1588.540470" lane="e_0"/>
        <vehicle id="f1.6" speed="12.002355" pos="1566.229570" lane="e_0"/>
        <vehicle id="f1.7" speed="10.217719" pos="1544.236121" lane="e_0"/>
        <vehicle id="f1.8" speed="11.265237" pos="1454.117036" lane="e_0"/>
        <vehicle id="f1.9" speed="10.721975" pos="1356.334447" lane="e_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="f1.0" speed="12.538226" pos="1874.307046" lane="e_0"/>
        <vehicle id="f1.1" speed="11.859898" pos="1851.613542" lane="e_0"/>
        <vehicle id="f1.10" speed="10.959303" pos="1347.310949" lane="e_0"/>
        <vehicle id="f1.11" speed="10.852531" pos="1326.778011" lane="e_0"/>
        <vehicle id="f1.12" speed="10.617615" pos="1225.309148" lane="e_0"/>
        <vehicle id="f1.13" speed="10.171356" pos="1204.507783" lane="e_0"/>
        <vehicle id="f1.2" speed="12.317331" pos="1830.214999" lane="e_0"/>
        <vehicle id="f1.3" speed="11.627483" pos="1640.442303" lane="e_0"/>
        <vehicle id="f1.4" speed="10.462964" pos="1619.509416" lane="e_0"/>
        <vehicle id="f1.5" speed="11.542564" pos="1600.083034" lane="e_0"/>
        <vehicle id="f1.6" speed="12.653278" pos="1578.882848" lane="e_0"/>
        <vehicle id="f1.7" speed="12.187507" pos="1556.423628" lane="e_0"/>
        <vehicle id="f1.8" speed="12.228715" pos="1466.345751" lane="e_0"/>
        <vehicle id="f1.9" speed="11.069466" pos="1367.403913" lane="e_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="f1.0" speed="12.348365" pos="1886.655411" lane="e_0"/>
        <vehicle id="f1.1" speed="12.899671" pos="1864.513213" lane="e_0"/>
        <vehicle id="f1.10" speed="10.893568" pos="1358.204517" lane="e_0"/>
        <vehicle id="f1.11" speed="10.479437" pos="1337.257449" lane="e_0"/>
        <vehicle id="f1.12" speed="11.098556" pos="1236.407704" lane="e_0"/>
        <vehicle id="f1.13" speed="10.613276" pos="1215.121059" lane="e_0"/>
        <vehicle id="f1.2" speed="12.203859" pos="1842.418859" lane="e_0"/>
        <vehicle id="f1.3" speed="11.956438" pos="1652.398741" lane="e_0"/>
        <vehicle id="f1.4" speed="12.047788" pos="1631.557204" lane="e_0"/>
        <vehicle id="f1.5" speed="10.111866" pos="1610.194900" lane="e_0"/>
        <vehicle id="f1.6" speed="11.176029" pos="1590.058877" lane="e_0"/>
        <vehicle id="f1.7" speed="12.873377" pos="1569.297005" lane="e_0"/>
        <vehicle id="f1.8" speed="10.978202" pos="1477.323953" lane="e_0"/>
        <vehicle id="f1.9" speed="11.563702" pos="1378.967615" lane="e_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="f1.0" speed="12.817887" pos="1899.473299" lane="e_0"/>
        <vehicle id="f1.1" speed="12.224504" pos="1876.737717" lane="e_0"/>
        <vehicle id="f1.10" speed="11.773562" pos="1369.978079" lane="e_0"/>
        <vehicle id="f1.11" speed="11.657074" pos="1348.914522" lane="e_0"/>
        <vehicle id="f1.12" speed="10.601308" pos="1247.009011" lane="e_0"/>
        <vehicle id="f1.13" speed="11.467430" pos="1226.588489" lane="e_0"/>
        <vehicle id="f1.2" speed="13.440324" pos="1855.859182" lane="e_0"/>
        <vehicle id="f1.3" speed="11.170509" pos="1663.569249" lane="e_0"/>
        <vehicle id="f1.4" speed="11.229216" pos="1642.786419" lane="e_0"/>
        <vehicle id="f1.5" speed="11.963733" pos="1622.158633" lane="e_0"/>
        <vehicle id="f1.6" speed="10.799842" pos="1600.858719" lane="e_0"/>
        <vehicle id="f1.7" speed="10.811406" pos="1580.108411" lane="e_0"/>
        <vehicle id="f1.8" speed="11.508454" pos="1488.832406" lane="e_0"/>
        <vehicle id="f1.9" speed="11.088143" pos="1390.055758" lane="e_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="f1.0" speed="12.325040" pos="1911.798339" lane="e_0"/>
        <vehicle id="f1.1" speed="12.945885" pos="1889.683602" lane="e_0"/>
        <vehicle id="f1.10" speed="10.414297" pos="1380.392377" lane="e_0"/>
        <vehicle id="f1.11" speed="12.023446" pos="1360.937968" lane="e_0"/>
        <vehicle id="f1.12" speed="10.185682" pos="1257.194693" lane="e_0"/>
        <vehicle id="f1.13" speed="10.422206" pos="1237.010695" lane="e_0"/>
        <vehicle id="f1.2" speed="11.530183" pos="1867.389366" lane="e_0"/>
        <vehicle id="f1.3" speed="11.303605" pos="1674.872854" lane="e_0"/>
        <vehicle id="f1.4" speed="11.605935" pos="1654.392354" lane="e_0"/>
        <vehicle id="f1.5" speed="11.723187" pos="1633.881820" lane="e_0"/>
        <vehicle id="f1.6" speed="12.561165" pos="1613.419884" lane="e_0"/>
        <vehicle id="f1.7" speed="11.434307" pos="1591.542717" lane="e_0"/>
        <vehicle id="f1.8" speed="12.079974" pos="1500.912380" lane="e_0"/>
        <vehicle id="f1.9" speed="11.392872" pos="1401.448630" lane="e_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="f1.0" speed="12.395250" pos="1924.193589" lane="e_0"/>
        <vehicle id="f1.1" speed="12.761990" pos="1902.445591" lane="e_0"/>
        <vehicle id="f1.10" speed="11.569264" pos="1391.961641" lane="e_0"/>
        <vehicle id="f1.11" speed="10.401639" pos="1371.339607" lane="e_0"/>
        <vehicle id="f1.12" speed="10.823659" pos="1268.018352" lane="e_0"/>
        <vehicle id="f1.13" speed="10.015936" pos="1247.026631" lane="e_0"/>
        <vehicle id="f1.2" speed="12.765580" pos="1880.154945" lane="e_0"/>
        <vehicle id="f1.3" speed="11.416841" pos="1686.289695" lane="e_0"/>
        <vehicle id="f1.4" speed="10.997689" pos="1665.390043" lane="e_0"/>
        <vehicle id="f1.5" speed="11.431245" pos="1645.313066" lane="e_0"/>
        <vehicle id="f1.6" speed="11.907787" pos="1625.327672" lane="e_0"/>
        <vehicle id="f1.7" speed="12.420883" pos="1603.963601" lane="e_0"/>
        <vehicle id="f1.8" speed="11.069189" pos="1511.981570" lane="e_0"/>
        <vehicle id="f1.9" speed="10.646122" pos="1412.094752" lane="e_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="f1.0" speed="12.497294" pos="1936.690883" lane="e_0"/>
        <vehicle id="f1.1" speed="12.463852" pos="1914.909444" lane="e_0"/>
        <vehicle id="f1.10" speed="10.524021" pos="1402.485662" lane="e_0"/>
        <vehicle id="f1.11" speed="11.084239" pos="1382.423846" lane="e_0"/>
        <vehicle id="f1.12" speed="11.002785" pos="1279.021137" lane="e_0"/>
        <vehicle id="f1.13" speed="11.623955" pos="1258.650586" lane="e_0"/>
        <vehicle id="f1.2" speed="13.376819" pos="1893.531765" lane="e_0"/>
        <vehicle id="f1.3" speed="11.779835" pos="1698.069530" lane="e_0"/>
        <vehicle id="f1.4" speed="11.861276" pos="1677.251319" lane="e_0"/>
        <vehicle id="f1.5" speed="10.277570" pos="1655.590635" lane="e_0"/>
        <vehicle id="f1.6" speed="10.822851" pos="1636.150523" lane="e_0"/>
        <vehicle id="f1.7" speed="12.319866" pos="1616.283467" lane="e_0"/>
        <vehicle id="f1.8" speed="12.150287" pos="1524.131856" lane="e_0"/>
        <vehicle id="f1.9" speed="11.618223" pos="1423.712975" lane="e_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="f1.0" speed="12.665803" pos="1949.356686" lane="e_0"/>
        <vehicle id="f1.1" speed="12.003473" pos="1926.912917" lane="e_0"/>
        <vehicle id="f1.10" speed="11.584594" pos="1414.070256" lane="e_0"/>
        <vehicle id="f1.11" speed="9.968854" pos="1392.392700" lane="e_0"/>
        <vehicle id="f1.12" speed="10.702873" pos="1289.724011" lane="e_0"/>
        <vehicle id="f1.13" speed="11.109396" pos="1269.759982" lane="e_0"/>
        <vehicle id="f1.2" speed="12.559493" pos="1906.091257" lane="e_0"/>
        <vehicle id="f1.3" speed="11.671517" pos="1709.741046" lane="e_0"/>
        <vehicle id="f1.4" speed="11.829919" pos="1689.081238" lane="e_0"/>
        <vehicle id="f1.5" speed="11.437244" pos="1667.027879" lane="e_0"/>
        <vehicle id="f1.6" speed="9.896658" pos="1646.047180" lane="e_0"/>
        <vehicle id="f1.7" speed="10.399260" pos="1626.682727" lane="e_0"/>
        <vehicle id="f1.8" speed="11.871667" pos="1536.003523" lane="e_0"/>
        <vehicle id="f1.9" speed="10.942135" pos="1434.655110" lane="e_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="f1.0" speed="12.309114" pos="1961.665801" lane="e_0"/>
        <vehicle id="f1.1" speed="12.184478" pos="1939.097395" lane="e_0"/>
        <vehicle id="f1.10" speed="11.315098" pos="1425.385354" lane="e_0"/>
        <vehicle id="f1.11" speed="12.237963" pos="1404.630663" lane="e_0"/>
        <vehicle id="f1.12" speed="10.548138" pos="1300.272148" lane="e_0"/>
        <vehicle id="f1.13" speed="10.195603" pos="1279.955585" lane="e_0"/>
        <vehicle id="f1.2" speed="11.224657" pos="1917.315914" lane="e_0"/>
        <vehicle id="f1.3" speed="12.064366" pos="1721.805413" lane="e_0"/>
        <vehicle id="f1.4" speed="11.214937" pos="1700.296175" lane="e_0"/>
        <vehicle id="f1.5" speed="12.108518" pos="1679.136397" lane="e_0"/>
        <vehicle id="f1.6" speed="11.838640" pos="1657.885820" lane="e_0"/>
        <vehicle id="f1.7" speed="10.201372" pos="1636.884099" lane="e_0"/>
        <vehicle id="f1.8" speed="12.217387" pos="1548.220910" lane="e_0"/>
        <vehicle id="f1.9" speed="11.033865" pos="1445.688976" lane="e_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="f1.0" speed="13.105033" pos="1974.770834" lane="e_0"/>
        <vehicle id="f1.1" speed="12.128214" pos="1951.225610" lane="e_0"/>
        <vehicle id="f1.10" speed="11.484873" pos="1436.870227" lane="e_0"/>
        <vehicle id="f1.11" speed="11.513597" pos="1416.144260" lane="e_0"/>
        <vehicle id="f1.12" speed="11.224060" pos="1311.496208" lane="e_0"/>
        <vehicle id="f1.13" speed="10.846944" pos="1290.802529" lane="e_0"/>
        <vehicle id="f1.2" speed="12.237870" pos="1929.553784" lane="e_0"/>
        <vehicle id="f1.3" speed="10.998061" pos="1732.803474" lane="e_0"/>
        <vehicle id="f1.4" speed="11.936428" pos="1712.232603" lane="e_0"/>
        <vehicle id="f1.5" speed="11.828477" pos="1690.964874" lane="e_0"/>
        <vehicle id="f1.6" speed="12.221020" pos="1670.106841" lane="e_0"/>
        <vehicle id="f1.7" speed="11.582335" pos="1648.466433" lane="e_0"/>
        <vehicle id="f1.8" speed="11.255739" pos="1559.476649" lane="e_0"/>
        <vehicle id="f1.9" speed="11.119152" pos="1456.808128" lane="e_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="f1.0" speed="12.225242" pos="1986.996076" lane="e_0"/>
        <vehicle id="f1.1" speed="13.401941" pos="1964.627551" lane="e_0"/>
        <vehicle id="f1.10" speed="10.493569" pos="1447.363796" lane="e_0"/>
        <vehicle id="f1.11" speed="11.963810" pos="1428.108069" lane="e_0"/>
        <vehicle id="f1.12" speed="10.282498" pos="1321.778707" lane="e_0"/>
        <vehicle id="f1.13" speed="11.877225" pos="1302.679754" lane="e_0"/>
        <vehicle id="f1.2" speed="12.164946" pos="1941.718730" lane="e_0"/>
        <vehicle id="f1.3" speed="11.323465" pos="1744.126938" lane="e_0"/>
        <vehicle id="f1.4" speed="10.793741" pos="1723.026344" lane="e_0"/>
        <vehicle id="f1.5" speed="11.768756" pos="1702.733630" lane="e_0"/>
        <vehicle id="f1.6" speed="11.772720" pos="1681.879561" lane="e_0"/>
        <vehicle id="f1.7" speed="12.262897" pos="1660.729330" lane="e_0"/>
        <vehicle id="f1.8" speed="11.937602" pos="1571.414252" lane="e_0"/>
        <vehicle id="f1.9" speed="11.636948" pos="1468.445076" lane="e_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="f1.0" speed="12.268782" pos="1999.264857" lane="e_0"/>
        <vehicle id="f1.1" speed="11.847993" pos="1976.475544" lane="e_0"/>
        <vehicle id="f1.10" speed="11.092217" pos="1458.456013" lane="e_0"/>
        <vehicle id="f1.11" speed="9.663227" pos="1437.771296" lane="e_0"/>
        <vehicle id="f1.12" speed="11.143875" pos="1332.922581" lane="e_0"/>
        <vehicle id="f1.13" speed="9.693965" pos="1312.373720" lane="e_0"/>
        <vehicle id="f1.2" speed="13.574137" pos="1955.292867" lane="e_0"/>
        <vehicle id="f1.3" speed="12.233038" pos="1756.359976" lane="e_0"/>
        <vehicle id="f1.4" speed="11.314875" pos="1734.341219" lane="e_0"/>
        <vehicle id="f1.5" speed="11.325710" pos="1714.059340" lane="e_0"/>
        <vehicle id="f1.6" speed="11.827595" pos="1693.707155" lane="e_0"/>
        <vehicle id="f1.7" speed="11.989248" pos="1672.718578" lane="e_0"/>
        <vehicle id="f1.8" speed="12.138868" pos="1583.553120" lane="e_0"/>
        <vehicle id="f1.9" speed="10.686002" pos="1479.131077" lane="e_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="f1.0" speed="11.936578" pos="2011.201436" lane="e_0"/>
        <vehicle id="f1.1" speed="12.377564" pos="1988.853108" lane="e_0"/>
        <vehicle id="f1.10" speed="10.563463" pos="1469.019477" lane="e_0"/>
        <vehicle id="f1.11" speed="10.958750" pos="1448.730046" lane="e_0"/>
        <vehicle id="f1.12" speed="10.273210" pos="1343.195791" lane="e_0"/>
        <vehicle id="f1.13" speed="10.791790" pos="1323.165510" lane="e_0"/>
        <vehicle id="f1.2" speed="11.879414" pos="1967.172281" lane="e_0"/>
        <vehicle id="f1.3" speed="11.562177" pos="1767.922154" lane="e_0"/>
        <vehicle id="f1.4" speed="12.693695" pos="1747.034914" lane="e_0"/>
        <vehicle id="f1.5" speed="11.690826" pos="1725.750166" lane="e_0"/>
        <vehicle id="f1.6" speed="11.129730" pos="1704.836886" lane="e_0"/>
        <vehicle id="f1.7" speed="11.135300" pos="1683.853878" lane="e_0"/>
        <vehicle id="f1.8" speed="11.123095" pos="1594.676215" lane="e_0"/>
        <vehicle id="f1.9" speed="10.749751" pos="1489.880828" lane="e_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="f1.0" speed="12.315469" pos="2023.516904" lane="e_0"/>
        <vehicle id="f1.1" speed="11.965494" pos="2000.818602" lane="e_0"/>
        <vehicle id="f1.10" speed="11.332379" pos="1480.351856" lane="e_0"/>
        <vehicle id="f1.11" speed="10.403992" pos="1459.134037" lane="e_0"/>
        <vehicle id="f1.12" speed="10.037771" pos="1353.233562" lane="e_0"/>
        <vehicle id="f1.13" speed="10.958159" pos="1334.123669" lane="e_0"/>
        <vehicle id="f1.2" speed="12.078359" pos="1979.250640" lane="e_0"/>
        <vehicle id="f1.3" speed="11.411467" pos="1779.333620" lane="e_0"/>
        <vehicle id="f1.4" speed="11.066244" pos="1758.101157" lane="e_0"/>
        <vehicle id="f1.5" speed="11.782296" pos="1737.532462" lane="e_0"/>
        <vehicle id="f1.6" speed="11.940076" pos="1716.776961" lane="e_0"/>
        <vehicle id="f1.7" speed="10.739450" pos="1694.593328" lane="e_0"/>
        <vehicle id="f1.8" speed="11.621673" pos="1606.297888" lane="e_0"/>
        <vehicle id="f1.9" speed="10.894997" pos="1500.775825" lane="e_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="f1.0" speed="11.944610" pos="2035.461514" lane="e_0"/>
        <vehicle id="f1.1" speed="12.405187" pos="2013.223789" lane="e_0"/>
        <vehicle id="f1.10" speed="10.832659" pos="1491.184514" lane="e_0"/>
        <vehicle id="f1.11" speed="11.512019" pos="1470.646056" lane="e_0"/>
        <vehicle id="f1.12" speed="10.131604" pos="1363.365166" lane="e_0"/>
        <vehicle id="f1.13" speed="10.154767" pos="1344.278436" lane="e_0"/>
        <vehicle id="f1.2" speed="12.614728" pos="1991.865368" lane="e_0"/>
        <vehicle id="f1.3" speed="12.182453" pos="1791.516073" lane="e_0"/>
        <vehicle id="f1.4" speed="11.267551" pos="1769.368709" lane="e_0"/>
        <vehicle id="f1.5" speed="10.968651" pos="1748.501114" lane="e_0"/>
        <vehicle id="f1.6" speed="11.070208" pos="1727.847170" lane="e_0"/>
        <vehicle id="f1.7" speed="11.555102" pos="1706.148430" lane="e_0"/>
        <vehicle id="f1.8" speed="12.023177" pos="1618.321065" lane="e_0"/>
        <vehicle id="f1.9" speed="11.013112" pos="1511.788937" lane="e_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="f1.0" speed="13.127757" pos="2048.589271" lane="e_0"/>
        <vehicle id="f1.1" speed="12.718636" pos="2025.942425" lane="e_0"/>
        <vehicle id="f1.10" speed="10.482336" pos="1501.666851" lane="e_0"/>
        <vehicle id="f1.11" speed="10.533647" pos="1481.179704" lane="e_0"/>
        <vehicle id="f1.12" speed="10.705261" pos="1374.070426" lane="e_0"/>
        <vehicle id="f1.13" speed="9.647729" pos="1353.926164" lane="e_0"/>
        <vehicle id="f1.2" speed="11.982619" pos="2003.847987" lane="e_0"/>
        <vehicle id="f1.3" speed="11.289537" pos="1802.805611" lane="e_0"/>
        <vehicle id="f1.4" speed="12.547814" pos="1781.916523" lane="e_0"/>
        <vehicle id="f1.5" speed="11.716854" pos="1760.217967" lane="e_0"/>
        <vehicle id="f1.6" speed="10.495034" pos="1738.342203" lane="e_0"/>
        <vehicle id="f1.7" speed="11.962852" pos="1718.111282" lane="e_0"/>
        <vehicle id="f1.8" speed="10.995549" pos="1629.316614" lane="e_0"/>
        <vehicle id="f1.9" speed="11.187370" pos="1522.976307" lane="e_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="f1.0" speed="12.051232" pos="2060.640503" lane="e_0"/>
        <vehicle id="f1.1" speed="13.653993" pos="2039.596418" lane="e_0"/>
        <vehicle id="f1.10" speed="11.285914" pos="1512.952765" lane="e_0"/>
        <vehicle id="f1.11" speed="10.842833" pos="1492.022537" lane="e_0"/>
        <vehicle id="f1.12" speed="11.022728" pos="1385.093154" lane="e_0"/>
        <vehicle id="f1.13" speed="10.622381" pos="1364.548545" lane="e_0"/>
        <vehicle id="f1.2" speed="12.245655" pos="2016.093642" lane="e_0"/>
        <vehicle id="f1.3" speed="11.648181" pos="1814.453792" lane="e_0"/>
        <vehicle id="f1.4" speed="11.574223" pos="1793.490746" lane="e_0"/>
        <vehicle id="f1.5" speed="12.418563" pos="1772.636530" lane="e_0"/>
        <vehicle id="f1.6" speed="11.525234" pos="1749.867437" lane="e_0"/>
        <vehicle id="f1.7" speed="10.402086" pos="1728.513368" lane="e_0"/>
        <vehicle id="f1.8" speed="12.209815" pos="1641.526429" lane="e_0"/>
        <vehicle id="f1.9" speed="10.890443" pos="1533.866750" lane="e_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="f1.0" speed="13.015150" pos="2073.655653" lane="e_0"/>
        <vehicle id="f1.1" speed="11.923136" pos="2051.519553" lane="e_0"/>
        <vehicle id="f1.10" speed="11.646328" pos="1524.599092" lane="e_0"/>
        <vehicle id="f1.11" speed="11.256196" pos="1503.278733" lane="e_0"/>
        <vehicle id="f1.12" speed="10.911862" pos="1396.005015" lane="e_0"/>
        <vehicle id="f1.13" speed="10.651185" pos="1375.199730" lane="e_0"/>
        <vehicle id="f1.2" speed="14.140899" pos="2030.234542" lane="e_0"/>
        <vehicle id="f1.3" speed="11.089370" pos="1825.543162" lane="e_0"/>
        <vehicle id="f1.4" speed="11.347627" pos="1804.838374" lane="e_0"/>
        <vehicle id="f1.5" speed="11.477876" pos="1784.114407" lane="e_0"/>
        <vehicle id="f1.6" speed="12.926569" pos="1762.794006" lane="e_0"/>
        <vehicle id="f1.7" speed="11.727837" pos="1740.241205" lane="e_0"/>
        <vehicle id="f1.8" speed="11.315728" pos="1652.842157" lane="e_0"/>
        <vehicle id="f1.9" speed="11.209830" pos="1545.076580" lane="e_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="f1.0" speed="12.470548" pos="2086.126201" lane="e_0"/>
        <vehicle id="f1.1" speed="12.841428" pos="2064.360981" lane="e_0"/>
        <vehicle id="f1.10" speed="10.998094" pos="1535.597186" lane="e_0"/>
        <vehicle id="f1.11" speed="11.231007" pos="1514.509740" lane="e_0"/>
        <vehicle id="f1.12" speed="11.018892" pos="1407.023907" lane="e_0"/>
        <vehicle id="f1.13" speed="11.166578" pos="1386.366308" lane="e_0"/>
        <vehicle id="f1.2" speed="11.515488" pos="2041.750029" lane="e_0"/>
        <vehicle id="f1.3" speed="11.379716" pos="1836.922878" lane="e_0"/>
        <vehicle id="f1.4" speed="11.379798" pos="1816.218172" lane="e_0"/>
        <vehicle id="f1.5" speed="11.013528" pos="1795.127935" lane="e_0"/>
        <vehicle id="f1.6" speed="11.444726" pos="1774.238732" lane="e_0"/>
        <vehicle id="f1.7" speed="12.925016" pos="1753.166221" lane="e_0"/>
        <vehicle id="f1.8" speed="11.106154" pos="1663.948311" lane="e_0"/>
        <vehicle id="f1.9" speed="11.180799" pos="1556.257379" lane="e_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="f1.0" speed="13.140166" pos="2099.266367" lane="e_0"/>
        <vehicle id="f1.1" speed="12.467913" pos="2076.828894" lane="e_0"/>
        <vehicle id="f1.10" speed="10.619476" pos="1546.216662" lane="e_0"/>
        <vehicle id="f1.11" speed="10.648511" pos="1525.158251" lane="e_0"/>
        <vehicle id="f1.12" speed="10.283321" pos="1417.307228" lane="e_0"/>
        <vehicle id="f1.13" speed="11.640422" pos="1398.006730" lane="e_0"/>
        <vehicle id="f1.2" speed="12.442073" pos="2054.192103" lane="e_0"/>
        <vehicle id="f1.3" speed="10.952424" pos="1847.875303" lane="e_0"/>
        <vehicle id="f1.4" speed="11.960063" pos="1828.178234" lane="e_0"/>
        <vehicle id="f1.5" speed="12.115969" pos="1807.243904" lane="e_0"/>
        <vehicle id="f1.6" speed="10.667974" pos="1784.906706" lane="e_0"/>
        <vehicle id="f1.7" speed="11.912539" pos="1765.078760" lane="e_0"/>
        <vehicle id="f1.8" speed="11.570307" pos="1675.518618" lane="e_0"/>
        <vehicle id="f1.9" speed="11.236508" pos="1567.493887" lane="e_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="f1.0" speed="11.874573" pos="2111.140940" lane="e_0"/>
        <vehicle id="f1.1" speed="13.666870" pos="2090.495765" lane="e_0"/>
        <vehicle id="f1.10" speed="11.267323" pos="1557.483985" lane="e_0"/>
        <vehicle id="f1.11" speed="10.843803" pos="1536.002054" lane="e_0"/>
        <vehicle id="f1.12" speed="10.185959" pos="1427.493187" lane="e_0"/>
        <vehicle id="f1.13" speed="10.435520" pos="1408.442250" lane="e_0"/>
        <vehicle id="f1.2" speed="12.901281" pos="2067.093383" lane="e_0"/>
        <vehicle id="f1.3" speed="12.171379" pos="1860.046682" lane="e_0"/>
        <vehicle id="f1.4" speed="10.369627" pos="1838.547862" lane="e_0"/>
        <vehicle id="f1.5" speed="12.336046" pos="1819.579949" lane="e_0"/>
        <vehicle id="f1.6" speed="12.500202" pos="1797.406907" lane="e_0"/>
        <vehicle id="f1.7" speed="11.172089" pos="1776.250849" lane="e_0"/>
        <vehicle id="f1.8" speed="11.634087" pos="1687.152705" lane="e_0"/>
        <vehicle id="f1.9" speed="11.111945" pos="1578.605832" lane="e_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="f1.0" speed="11.892578" pos="2123.033518" lane="e_0"/>
        <vehicle id="f1.1" speed="11.780000" pos="2102.275765" lane="e_0"/>
        <vehicle id="f1.10" speed="11.637836" pos="1569.121821" lane="e_0"/>
        <vehicle id="f1.11" speed="12.167509" pos="1548.169563" lane="e_0"/>
        <vehicle id="f1.12" speed="11.178123" pos="1438.671309" lane="e_0"/>
        <vehicle id="f1.13" speed="10.033114" pos="1418.475364" lane="e_0"/>
        <vehicle id="f1.2" speed="13.226742" pos="2080.320126" lane="e_0"/>
        <vehicle id="f1.3" speed="12.120659" pos="1872.167340" lane="e_0"/>
        <vehicle id="f1.4" speed="12.237096" pos="1850.784958" lane="e_0"/>
        <vehicle id="f1.5" speed="10.298108" pos="1829.878057" lane="e_0"/>
        <vehicle id="f1.6" speed="12.566947" pos="1809.973854" lane="e_0"/>
        <vehicle id="f1.7" speed="12.205879" pos="1788.456728" lane="e_0"/>
        <vehicle id="f1.8" speed="11.299068" pos="1698.451773" lane="e_0"/>
        <vehicle id="f1.9" speed="10.783708" pos="1589.389540" lane="e_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="f1.0" speed="12.710878" pos="2135.744397" lane="e_0"/>
        <vehicle id="f1.1" speed="11.961200" pos="2114.236964" lane="e_0"/>
        <vehicle id="f1.10" speed="11.421475" pos="1580.543296" lane="e_0"/>
        <vehicle id="f1.11" speed="11.058869" pos="1559.228432" lane="e_0"/>
        <vehicle id="f1.12" speed="10.037700" pos="1448.709009" lane="e_0"/>
        <vehicle id="f1.13" speed="11.625099" pos="1430.100463" lane="e_0"/>
        <vehicle id="f1.2" speed="12.298136" pos="2092.618261" lane="e_0"/>
        <vehicle id="f1.3" speed="11.131200" pos="1883.298540" lane="e_0"/>
        <vehicle id="f1.4" speed="12.322366" pos="1863.107324" lane="e_0"/>
        <vehicle id="f1.5" speed="11.696478" pos="1841.574535" lane="e_0"/>
        <vehicle id="f1.6" speed="10.696116" pos="1820.669970" lane="e_0"/>
        <vehicle id="f1.7" speed="12.284166" pos="1800.740894" lane="e_0"/>
        <vehicle id="f1.8" speed="12.203204" pos="1710.654977" lane="e_0"/>
        <vehicle id="f1.9" speed="11.375216" pos="1600.764756" lane="e_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="f1.0" speed="12.615782" pos="2148.360179" lane="e_0"/>
        <vehicle id="f1.1" speed="13.000422" pos="2127.237386" lane="e_0"/>
        <vehicle id="f1.10" speed="10.801382" pos="1591.344678" lane="e_0"/>
        <vehicle id="f1.11" speed="11.882261" pos="1571.110693" lane="e_0"/>
        <vehicle id="f1.12" speed="11.205505" pos="1459.914514" lane="e_0"/>
        <vehicle id="f1.13" speed="9.629195" pos="1439.729658" lane="e_0"/>
        <vehicle id="f1.2" speed="12.180410" pos="2104.798671" lane="e_0"/>
        <vehicle id="f1.3" speed="11.730749" pos="1895.029289" lane="e_0"/>
        <vehicle id="f1.4" speed="10.767330" pos="1873.874654" lane="e_0"/>
        <vehicle id="f1.5" speed="12.730405" pos="1854.304940" lane="e_0"/>
        <vehicle id="f1.6" speed="11.981777" pos="1832.651747" lane="e_0"/>
        <vehicle id="f1.7" speed="10.030096" pos="1810.770989" lane="e_0"/>
        <vehicle id="f1.8" speed="11.022975" pos="1721.677952" lane="e_0"/>
        <vehicle id="f1.9" speed="10.698275" pos="1611.463031" lane="e_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="f1.0" speed="12.629032" pos="2160.989211" lane="e_0"/>
        <vehicle id="f1.1" speed="11.674089" pos="2138.911475" lane="e_0"/>
        <vehicle id="f1.10" speed="11.120823" pos="1602.465501" lane="e_0"/>
        <vehicle id="f1.11" speed="10.478891" pos="1581.589584" lane="e_0"/>
        <vehicle id="f1.12" speed="10.033220" pos="1469.947734" lane="e_0"/>
        <vehicle id="f1.13" speed="11.613806" pos="1451.343464" lane="e_0"/>
        <vehicle id="f1.2" speed="12.466786" pos="2117.265457" lane="e_0"/>
        <vehicle id="f1.3" speed="11.090409" pos="1906.119698" lane="e_0"/>
        <vehicle id="f1.4" speed="11.143559" pos="1885.018213" lane="e_0"/>
        <vehicle id="f1.5" speed="10.420087" pos="1864.725027" lane="e_0"/>
        <vehicle id="f1.6" speed="12.596712" pos="1845.248459" lane="e_0"/>
        <vehicle id="f1.7" speed="11.455254" pos="1822.226244" lane="e_0"/>
        <vehicle id="f1.8" speed="11.460490" pos="1733.138442" lane="e_0"/>
        <vehicle id="f1.9" speed="10.449721" pos="1621.912751" lane="e_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="f1.0" speed="12.870714" pos="2173.859924" lane="e_0"/>
        <vehicle id="f1.1" speed="12.756212" pos="2151.667687" lane="e_0"/>
        <vehicle id="f1.10" speed="10.648693" pos="1613.114194" lane="e_0"/>
        <vehicle id="f1.11" speed="11.811159" pos="1593.400743" lane="e_0"/>
        <vehicle id="f1.12" speed="11.092253" pos="1481.039986" lane="e_0"/>
        <vehicle id="f1.13" speed="9.890585" pos="1461.234049" lane="e_0"/>
        <vehicle id="f1.2" speed="11.272181" pos="2128.537638" lane="e_0"/>
        <vehicle id="f1.3" speed="11.150695" pos="1917.270393" lane="e_0"/>
        <vehicle id="f1.4" speed="11.082561" pos="1896.100774" lane="e_0"/>
        <vehicle id="f1.5" speed="11.393362" pos="1876.118389" lane="e_0"/>
        <vehicle id="f1.6" speed="10.148523" pos="1855.396982" lane="e_0"/>
        <vehicle id="f1.7" speed="12.473825" pos="1834.700069" lane="e_0"/>
        <vehicle id="f1.8" speed="11.591430" pos="1744.729872" lane="e_0"/>
        <vehicle id="f1.9" speed="11.579221" pos="1633.491972" lane="e_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="f1.0" speed="12.885255" pos="2186.745179" lane="e_0"/>
        <vehicle id="f1.1" speed="13.429803" pos="2165.097491" lane="e_0"/>
        <vehicle id="f1.10" speed="10.751906" pos="1623.866100" lane="e_0"/>
        <vehicle id="f1.11" speed="10.888725" pos="1604.289467" lane="e_0"/>
        <vehicle id="f1.12" speed="10.172817" pos="1491.212803" lane="e_0"/>
        <vehicle id="f1.13" speed="10.822742" pos="1472.056791" lane="e_0"/>
        <vehicle id="f1.2" speed="13.417999" pos="2141.955636" lane="e_0"/>
        <vehicle id="f1.3" speed="10.995417" pos="1928.265809" lane="e_0"/>
        <vehicle id="f1.4" speed="10.976543" pos="1907.077317" lane="e_0"/>
        <vehicle id="f1.5" speed="10.474768" pos="1886.593157" lane="e_0"/>
        <vehicle id="f1.6" speed="11.547214" pos="1866.944196" lane="e_0"/>
        <vehicle id="f1.7" speed="10.123319" pos="1844.823388" lane="e_0"/>
        <vehicle id="f1.8" speed="12.182730" pos="1756.912602" lane="e_0"/>
        <vehicle id="f1.9" speed="10.916950" pos="1644.408921" lane="e_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="f1.0" speed="11.965809" pos="2198.710988" lane="e_0"/>
        <vehicle id="f1.1" speed="12.529277" pos="2177.626767" lane="e_0"/>
        <vehicle id="f1.10" speed="10.720413" pos="1634.586514" lane="e_0"/>
        <vehicle id="f1.11" speed="9.897912" pos="1614.187379" lane="e_0"/>
        <vehicle id="f1.12" speed="11.121674" pos="1502.334478" lane="e_0"/>
        <vehicle id="f1.13" speed="9.500215" pos="1481.557007" lane="e_0"/>
        <vehicle id="f1.2" speed="12.706735" pos="2154.662371" lane="e_0"/>
        <vehicle id="f1.3" speed="11.557327" pos="1939.823136" lane="e_0"/>
        <vehicle id="f1.4" speed="11.666712" pos="1918.744028" lane="e_0"/>
        <vehicle id="f1.5" speed="11.307112" pos="1897.900268" lane="e_0"/>
        <vehicle id="f1.6" speed="10.517384" pos="1877.461580" lane="e_0"/>
        <vehicle id="f1.7" speed="11.901590" pos="1856.724977" lane="e_0"/>
        <vehicle id="f1.8" speed="11.272215" pos="1768.184817" lane="e_0"/>
        <vehicle id="f1.9" speed="11.097119" pos="1655.506040" lane="e_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="f1.0" speed="12.111304" pos="2210.822292" lane="e_0"/>
        <vehicle id="f1.1" speed="11.902551" pos="2189.529319" lane="e_0"/>
        <vehicle id="f1.10" speed="11.116809" pos="1645.703323" lane="e_0"/>
        <vehicle id="f1.11" speed="10.328156" pos="1624.515535" lane="e_0"/>
        <vehicle id="f1.12" speed="11.202806" pos="1513.537284" lane="e_0"/>
        <vehicle id="f1.13" speed="11.245278" pos="1492.802285" lane="e_0"/>
        <vehicle id="f1.2" speed="13.213714" pos="2167.876086" lane="e_0"/>
        <vehicle id="f1.3" speed="11.430049" pos="1951.253186" lane="e_0"/>
        <vehicle id="f1.4" speed="11.939958" pos="1930.683986" lane="e_0"/>
        <vehicle id="f1.5" speed="11.253161" pos="1909.153430" lane="e_0"/>
        <vehicle id="f1.6" speed="11.152571" pos="1888.614151" lane="e_0"/>
        <vehicle id="f1.7" speed="11.378132" pos="1868.103110" lane="e_0"/>
        <vehicle id="f1.8" speed="11.487103" pos="1779.671920" lane="e_0"/>
        <vehicle id="f1.9" speed="10.572263" pos="1666.078303" lane="e_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="f1.0" speed="12.031188" pos="2222.853480" lane="e_0"/>
        <vehicle id="f1.1" speed="12.163006" pos="2201.692325" lane="e_0"/>
        <vehicle id="f1.10" speed="10.218736" pos="1655.922059" lane="e_0"/>
        <vehicle id="f1.11" speed="11.927420" pos="1636.442955" lane="e_0"/>
        <vehicle id="f1.12" speed="10.269368" pos="1523.806652" lane="e_0"/>
        <vehicle id="f1.13" speed="11.452104" pos="1504.254389" lane="e_0"/>
        <vehicle id="f1.2" speed="12.307165" pos="2180.183251" lane="e_0"/>
        <vehicle id="f1.3" speed="11.885021" pos="1963.138207" lane="e_0"/>
        <vehicle id="f1.4" speed="11.807730" pos="1942.491716" lane="e_0"/>
        <vehicle id="f1.5" speed="12.016811" pos="1921.170241" lane="e_0"/>
        <vehicle id="f1.6" speed="10.692828" pos="1899.306979" lane="e_0"/>
        <vehicle id="f1.7" speed="11.714038" pos="1879.817147" lane="e_0"/>
        <vehicle id="f1.8" speed="11.015578" pos="1790.687498" lane="e_0"/>
        <vehicle id="f1.9" speed="10.627809" pos="1676.706113" lane="e_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="f1.0" speed="12.320072" pos="2235.173553" lane="e_0"/>
        <vehicle id="f1.1" speed="11.363111" pos="2213.055436" lane="e_0"/>
        <vehicle id="f1.10" speed="11.175211" pos="1667.097270" lane="e_0"/>
        <vehicle id="f1.11" speed="9.900764" pos="1646.343718" lane="e_0"/>
        <vehicle id="f1.12" speed="10.381293" pos="1534.187945" lane="e_0"/>
        <vehicle id="f1.13" speed="10.799915" pos="1515.054303" lane="e_0"/>
        <vehicle id="f1.2" speed="12.061914" pos="2192.245165" lane="e_0"/>
        <vehicle id="f1.3" speed="11.284092" pos="1974.422298" lane="e_0"/>
        <vehicle id="f1.4" speed="12.192095" pos="1954.683811" lane="e_0"/>
        <vehicle id="f1.5" speed="12.112837" pos="1933.283078" lane="e_0"/>
        <vehicle id="f1.6" speed="12.267639" pos="1911.574617" lane="e_0"/>
        <vehicle id="f1.7" speed="10.796385" pos="1890.613533" lane="e_0"/>
        <vehicle id="f1.8" speed="11.773430" pos="1802.460928" lane="e_0"/>
        <vehicle id="f1.9" speed="11.729054" pos="1688.435167" lane="e_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="f1.0" speed="12.527249" pos="2247.700801" lane="e_0"/>
        <vehicle id="f1.1" speed="12.393371" pos="2225.448806" lane="e_0"/>
        <vehicle id="f1.10" speed="11.325099" pos="1678.422370" lane="e_0"/>
        <vehicle id="f1.11" speed="11.787686" pos="1658.131404" lane="e_0"/>
        <vehicle id="f1.12" speed="10.678049" pos="1544.865993" lane="e_0"/>
        <vehicle id="f1.13" speed="9.650631" pos="1524.704934" lane="e_0"/>
        <vehicle id="f1.2" speed="11.906470" pos="2204.151636" lane="e_0"/>
        <vehicle id="f1.3" speed="10.989109" pos="1985.411408" lane="e_0"/>
        <vehicle id="f1.4" speed="11.315652" pos="1965.999463" lane="e_0"/>
        <vehicle id="f1.5" speed="12.618998" pos="1945.902075" lane="e_0"/>
        <vehicle id="f1.6" speed="11.922808" pos="1923.497426" lane="e_0"/>
        <vehicle id="f1.7" speed="11.502297" pos="1902.115829" lane="e_0"/>
        <vehicle id="f1.8" speed="12.158955" pos="1814.619883" lane="e_0"/>
        <vehicle id="f1.9" speed="10.446743" pos="1698.881910" lane="e_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="f1.0" speed="12.547124" pos="2260.247926" lane="e_0"/>
        <vehicle id="f1.1" speed="12.597595" pos="2238.046401" lane="e_0"/>
        <vehicle id="f1.10" speed="10.548557" pos="1688.970927" lane="e_0"/>
        <vehicle id="f1.11" speed="10.689547" pos="1668.820951" lane="e_0"/>
        <vehicle id="f1.12" speed="10.974602" pos="1555.840596" lane="e_0"/>
        <vehicle id="f1.13" speed="10.384636" pos="1535.089570" lane="e_0"/>
        <vehicle id="f1.2" speed="12.090840" pos="2216.242476" lane="e_0"/>
        <vehicle id="f1.3" speed="11.061400" pos="1996.472808" lane="e_0"/>
        <vehicle id="f1.4" speed="10.224303" pos="1976.223765" lane="e_0"/>
        <vehicle id="f1.5" speed="10.999849" pos="1956.901925" lane="e_0"/>
        <vehicle id="f1.6" speed="12.928397" pos="1936.425822" lane="e_0"/>
        <vehicle id="f1.7" speed="11.714659" pos="1913.830488" lane="e_0"/>
        <vehicle id="f1.8" speed="11.376504" pos="1825.996387" lane="e_0"/>
        <vehicle id="f1.9" speed="11.028748" pos="1709.910658" lane="e_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="f1.0" speed="12.029668" pos="2272.277594" lane="e_0"/>
        <vehicle id="f1.1" speed="12.587286" pos="2250.633687" lane="e_0"/>
        <vehicle id="f1.10" speed="10.911204" pos="1699.882131" lane="e_0"/>
        <vehicle id="f1.11" speed="10.814485" pos="1679.635437" lane="e_0"/>
        <vehicle id="f1.12" speed="10.233622" pos="1566.074217" lane="e_0"/>
        <vehicle id="f1.13" speed="11.422780" pos="1546.512350" lane="e_0"/>
        <vehicle id="f1.2" speed="12.129384" pos="2228.371860" lane="e_0"/>
        <vehicle id="f1.3" speed="11.111259" pos="2007.584067" lane="e_0"/>
        <vehicle id="f1.4" speed="10.767627" pos="1986.991392" lane="e_0"/>
        <vehicle id="f1.5" speed="10.437611" pos="1967.339535" lane="e_0"/>
        <vehicle id="f1.6" speed="10.552511" pos="1946.978333" lane="e_0"/>
        <vehicle id="f1.7" speed="13.408239" pos="1927.238727" lane="e_0"/>
        <vehicle id="f1.8" speed="11.130443" pos="1837.126829" lane="e_0"/>
        <vehicle id="f1.9" speed="11.527141" pos="1721.437799" lane="e_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="f1.0" speed="12.265174" pos="2284.542768" lane="e_0"/>
        <vehicle id="f1.1" speed="11.524963" pos="2262.158650" lane="e_0"/>
        <vehicle id="f1.10" speed="11.224518" pos="1711.106649" lane="e_0"/>
        <vehicle id="f1.11" speed="10.272991" pos="1689.908428" lane="e_0"/>
        <vehicle id="f1.12" speed="10.188342" pos="1576.262560" lane="e_0"/>
        <vehicle id="f1.13" speed="10.237593" pos="1556.749942" lane="e_0"/>
        <vehicle id="f1.2" speed="12.427617" pos="2240.799477" lane="e_0"/>
        <vehicle id="f1.3" speed="12.102284" pos="2019.686350" lane="e_0"/>
        <vehicle id="f1.4" speed="10.967203" pos="1997.958595" lane="e_0"/>
        <vehicle id="f1.5" speed="10.320016" pos="1977.659551" lane="e_0"/>
        <vehicle id="f1.6" speed="10.266610" pos="1957.244943" lane="e_0"/>
        <vehicle id="f1.7" speed="10.868554" pos="1938.107281" lane="e_0"/>
        <vehicle id="f1.8" speed="12.051738" pos="1849.178568" lane="e_0"/>
        <vehicle id="f1.9" speed="10.589533" pos="1732.027332" lane="e_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="f1.0" speed="13.133866" pos="2297.676633" lane="e_0"/>
        <vehicle id="f1.1" speed="11.995029" pos="2274.153679" lane="e_0"/>
        <vehicle id="f1.10" speed="11.323928" pos="1722.430577" lane="e_0"/>
        <vehicle id="f1.11" speed="12.047296" pos="1701.955724" lane="e_0"/>
        <vehicle id="f1.12" speed="10.258382" pos="1586.520942" lane="e_0"/>
        <vehicle id="f1.13" speed="10.073064" pos="1566.823007" lane="e_0"/>
        <vehicle id="f1.2" speed="11.229138" pos="2252.028615" lane="e_0"/>
        <vehicle id="f1.3" speed="12.233179" pos="2031.919530" lane="e_0"/>
        <vehicle id="f1.4" speed="12.642910" pos="2010.601505" lane="e_0"/>
        <vehicle id="f1.5" speed="10.511552" pos="1988.171103" lane="e_0"/>
        <vehicle id="f1.6" speed="10.748892" pos="1967.993835" lane="e_0"/>
        <vehicle id="f1.7" speed="10.426081" pos="1948.533362" lane="e_0"/>
        <vehicle id="f1.8" speed="11.291364" pos="1860.469932" lane="e_0"/>
        <vehicle id="f1.9" speed="10.554349" pos="1742.581681" lane="e_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="f1.0" speed="12.090113" pos="2309.766746" lane="e_0"/>
        <vehicle id="f1.1" speed="12.963795" pos="2287.117474" lane="e_0"/>
        <vehicle id="f1.10" speed="9.977392" pos="1732.407970" lane="e_0"/>
        <vehicle id="f1.11" speed="11.146106" pos="1713.101830" lane="e_0"/>
        <vehicle id="f1.12" speed="10.500381" pos="1597.021323" lane="e_0"/>
        <vehicle id="f1.13" speed="10.753969" pos="1577.576976" lane="e_0"/>
        <vehicle id="f1.2" speed="12.211666" pos="2264.240281" lane="e_0"/>
        <vehicle id="f1.3" speed="11.903573" pos="2043.823103" lane="e_0"/>
        <vehicle id="f1.4" speed="12.752826" pos="2023.354331" lane="e_0"/>
        <vehicle id="f1.5" speed="12.860479" pos="2001.031582" lane="e_0"/>
        <vehicle id="f1.6" speed="10.859975" pos="1978.853809" lane="e_0"/>
        <vehicle id="f1.7" speed="11.043091" pos="1959.576453" lane="e_0"/>
        <vehicle id="f1.8" speed="11.455920" pos="1871.925852" lane="e_0"/>
        <vehicle id="f1.9" speed="11.311297" pos="1753.892979" lane="e_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="f1.0" speed="12.834142" pos="2322.600888" lane="e_0"/>
        <vehicle id="f1.1" speed="12.619795" pos="2299.737269" lane="e_0"/>
        <vehicle id="f1.10" speed="11.212865" pos="1743.620835" lane="e_0"/>
        <vehicle id="f1.11" speed="10.562685" pos="1723.664515" lane="e_0"/>
        <vehicle id="f1.12" speed="10.618092" pos="1607.639415" lane="e_0"/>
        <vehicle id="f1.13" speed="10.419457" pos="1587.996433" lane="e_0"/>
        <vehicle id="f1.2" speed="12.876738" pos="2277.117019" lane="e_0"/>
        <vehicle id="f1.3" speed="12.228074" pos="2056.051177" lane="e_0"/>
        <vehicle id="f1.4" speed="11.556325" pos="2034.910656" lane="e_0"/>
        <vehicle id="f1.5" speed="12.378184" pos="2013.409766" lane="e_0"/>
        <vehicle id="f1.6" speed="12.446176" pos="1991.299985" lane="e_0"/>
        <vehicle id="f1.7" speed="10.998452" pos="1970.574905" lane="e_0"/>
        <vehicle id="f1.8" speed="12.118850" pos="1884.044702" lane="e_0"/>
        <vehicle id="f1.9" speed="11.367315" pos="1765.260294" lane="e_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="f1.0" speed="11.919997" pos="2334.520885" lane="e_0"/>
        <vehicle id="f1.1" speed="12.540568" pos="2312.277837" lane="e_0"/>
        <vehicle id="f1.10" speed="11.072633" pos="1754.693467" lane="e_0"/>
        <vehicle id="f1.11" speed="11.401137" pos="1735.065652" lane="e_0"/>
        <vehicle id="f1.12" speed="10.427488" pos="1618.066903" lane="e_0"/>
        <vehicle id="f1.13" speed="10.123945" pos="1598.120378" lane="e_0"/>
        <vehicle id="f1.2" speed="13.008513" pos="2290.125532" lane="e_0"/>
        <vehicle id="f1.3" speed="11.730071" pos="2067.781248" lane="e_0"/>
        <vehicle id="f1.4" speed="11.876148" pos="2046.786804" lane="e_0"/>
        <vehicle id="f1.5" speed="12.137500" pos="2025.547266" lane="e_0"/>
        <vehicle id="f1.6" speed="11.910080" pos="2003.210065" lane="e_0"/>
        <vehicle id="f1.7" speed="11.725669" pos="1982.300574" lane="e_0"/>
        <vehicle id="f1.8" speed="12.124662" pos="1896.169364" lane="e_0"/>
        <vehicle id="f1.9" speed="10.710212" pos="1775.970506" lane="e_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="f1.0" speed="13.083699" pos="2347.604584" lane="e_0"/>
        <vehicle id="f1.1" speed="11.629194" pos="2323.907031" lane="e_0"/>
        <vehicle id="f1.10" speed="11.282506" pos="1765.975974" lane="e_0"/>
        <vehicle id="f1.11" speed="11.348730" pos="1746.414382" lane="e_0"/>
        <vehicle id="f1.12" speed="10.514549" pos="1628.581452" lane="e_0"/>
        <vehicle id="f1.13" speed="11.003064" pos="1609.123442" lane="e_0"/>
        <vehicle id="f1.2" speed="12.852894" pos="2302.978426" lane="e_0"/>
        <vehicle id="f1.3" speed="12.023577" pos="2079.804825" lane="e_0"/>
        <vehicle id="f1.4" speed="11.397239" pos="2058.184043" lane="e_0"/>
        <vehicle id="f1.5" speed="11.494665" pos="2037.041931" lane="e_0"/>
        <vehicle id="f1.6" speed="12.949512" pos="2016.159576" lane="e_0"/>
        <vehicle id="f1.7" speed="11.488407" pos="1993.788980" lane="e_0"/>
        <vehicle id="f1.8" speed="11.501103" pos="1907.670468" lane="e_0"/>
        <vehicle id="f1.9" speed="11.120015" pos="1787.090521" lane="e_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="f1.0" speed="13.112422" pos="2360.717007" lane="e_0"/>
        <vehicle id="f1.1" speed="12.857849" pos="2336.764880" lane="e_0"/>
        <vehicle id="f1.10" speed="11.782080" pos="1777.758054" lane="e_0"/>
        <vehicle id="f1.11" speed="10.769153" pos="1757.183536" lane="e_0"/>
        <vehicle id="f1.12" speed="10.335997" pos="1638.917449" lane="e_0"/>
        <vehicle id="f1.13" speed="10.496673" pos="1619.620115" lane="e_0"/>
        <vehicle id="f1.2" speed="11.095666" pos="2314.074093" lane="e_0"/>
        <vehicle id="f1.3" speed="10.952675" pos="2090.757500" lane="e_0"/>
        <vehicle id="f1.4" speed="11.456777" pos="2069.640819" lane="e_0"/>
        <vehicle id="f1.5" speed="11.266328" pos="2048.308259" lane="e_0"/>
        <vehicle id="f1.6" speed="10.864020" pos="2027.023596" lane="e_0"/>
        <vehicle id="f1.7" speed="12.987409" pos="2006.776389" lane="e_0"/>
        <vehicle id="f1.8" speed="11.283378" pos="1918.953845" lane="e_0"/>
        <vehicle id="f1.9" speed="10.893815" pos="1797.984336" lane="e_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="f1.0" speed="13.139924" pos="2373.856931" lane="e_0"/>
        <vehicle id="f1.1" speed="13.958679" pos="2350.723559" lane="e_0"/>
        <vehicle id="f1.10" speed="10.616020" pos="1788.374074" lane="e_0"/>
        <vehicle id="f1.11" speed="12.211221" pos="1769.394757" lane="e_0"/>
        <vehicle id="f1.12" speed="10.742065" pos="1649.659514" lane="e_0"/>
        <vehicle id="f1.13" speed="10.616156" pos="1630.236271" lane="e_0"/>
        <vehicle id="f1.2" speed="13.572610" pos="2327.646703" lane="e_0"/>
        <vehicle id="f1.3" speed="11.171901" pos="2101.929402" lane="e_0"/>
        <vehicle id="f1.4" speed="11.419651" pos="2081.060470" lane="e_0"/>
        <vehicle id="f1.5" speed="11.764987" pos="2060.073247" lane="e_0"/>
        <vehicle id="f1.6" speed="11.470204" pos="2038.493800" lane="e_0"/>
        <vehicle id="f1.7" speed="10.426995" pos="2017.203384" lane="e_0"/>
        <vehicle id="f1.8" speed="11.256395" pos="1930.210241" lane="e_0"/>
        <vehicle id="f1.9" speed="11.407400" pos="1809.391736" lane="e_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="f1.0" speed="12.816172" pos="2386.673103" lane="e_0"/>
        <vehicle id="f1.1" speed="13.243954" pos="2363.967512" lane="e_0"/>
        <vehicle id="f1.10" speed="11.077235" pos="1799.451309" lane="e_0"/>
        <vehicle id="f1.11" speed="9.829756" pos="1779.224512" lane="e_0"/>
        <vehicle id="f1.12" speed="10.419952" pos="1660.079466" lane="e_0"/>
        <vehicle id="f1.13" speed="10.747571" pos="1640.983842" lane="e_0"/>
        <vehicle id="f1.2" speed="13.066711" pos="2340.713414" lane="e_0"/>
        <vehicle id="f1.3" speed="11.012273" pos="2112.941675" lane="e_0"/>
        <vehicle id="f1.4" speed="11.349876" pos="2092.410345" lane="e_0"/>
        <vehicle id="f1.5" speed="11.975656" pos="2072.048903" lane="e_0"/>
        <vehicle id="f1.6" speed="11.949337" pos="2050.443138" lane="e_0"/>
        <vehicle id="f1.7" speed="11.132802" pos="2028.336186" lane="e_0"/>
        <vehicle id="f1.8" speed="12.045214" pos="1942.255455" lane="e_0"/>
        <vehicle id="f1.9" speed="11.050530" pos="1820.442265" lane="e_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="f1.0" speed="12.884887" pos="2399.557990" lane="e_0"/>
        <vehicle id="f1.1" speed="12.492303" pos="2376.459815" lane="e_0"/>
        <vehicle id="f1.10" speed="10.627549" pos="1810.078858" lane="e_0"/>
        <vehicle id="f1.11" speed="10.374547" pos="1789.599060" lane="e_0"/>
        <vehicle id="f1.12" speed="11.125364" pos="1671.204830" lane="e_0"/>
        <vehicle id="f1.13" speed="10.770816" pos="1651.754659" lane="e_0"/>
        <vehicle id="f1.2" speed="13.828156" pos="2354.541570" lane="e_0"/>
        <vehicle id="f1.3" speed="11.235198" pos="2124.176873" lane="e_0"/>
        <vehicle id="f1.4" speed="10.800310" pos="2103.210655" lane="e_0"/>
        <vehicle id="f1.5" speed="11.554328" pos="2083.603231" lane="e_0"/>
        <vehicle id="f1.6" speed="11.834495" pos="2062.277632" lane="e_0"/>
        <vehicle id="f1.7" speed="12.664140" pos="2041.000326" lane="e_0"/>
        <vehicle id="f1.8" speed="11.902688" pos="1954.158142" lane="e_0"/>
        <vehicle id="f1.9" speed="10.607190" pos="1831.049456" lane="e_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="f1.0" speed="12.609852" pos="2412.167841" lane="e_0"/>
        <vehicle id="f1.1" speed="12.766086" pos="2389.225901" lane="e_0"/>
        <vehicle id="f1.10" speed="11.204846" pos="1821.283704" lane="e_0"/>
        <vehicle id="f1.11" speed="10.836311" pos="1800.435370" lane="e_0"/>
        <vehicle id="f1.12" speed="10.042568" pos="1681.247398" lane="e_0"/>
        <vehicle id="f1.13" speed="10.994429" pos="1662.749087" lane="e_0"/>
        <vehicle id="f1.2" speed="11.907249" pos="2366.448819" lane="e_0"/>
        <vehicle id="f1.3" speed="11.057486" pos="2135.234359" lane="e_0"/>
        <vehicle id="f1.4" speed="11.432893" pos="2114.643548" lane="e_0"/>
        <vehicle id="f1.5" speed="10.121113" pos="2093.724344" lane="e_0"/>
        <vehicle id="f1.6" speed="11.481001" pos="2073.758634" lane="e_0"/>
        <vehicle id="f1.7" speed="11.227889" pos="2052.228214" lane="e_0"/>
        <vehicle id="f1.8" speed="11.741052" pos="1965.899195" lane="e_0"/>
        <vehicle id="f1.9" speed="10.747539" pos="1841.796994" lane="e_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="f1.0" speed="12.639753" pos="2424.807594" lane="e_0"/>
        <vehicle id="f1.1" speed="13.123195" pos="2402.349096" lane="e_0"/>
        <vehicle id="f1.10" speed="10.655289" pos="1831.938993" lane="e_0"/>
        <vehicle id="f1.11" speed="10.989608" pos="1811.424978" lane="e_0"/>
        <vehicle id="f1.12" speed="10.842655" pos="1692.090053" lane="e_0"/>
        <vehicle id="f1.13" speed="9.629240" pos="1672.378328" lane="e_0"/>
        <vehicle id="f1.2" speed="12.414734" pos="2378.863554" lane="e_0"/>
        <vehicle id="f1.3" speed="11.298119" pos="2146.532478" lane="e_0"/>
        <vehicle id="f1.4" speed="11.435987" pos="2126.079535" lane="e_0"/>
        <vehicle id="f1.5" speed="11.125075" pos="2104.849419" lane="e_0"/>
        <vehicle id="f1.6" speed="10.625276" pos="2084.383910" lane="e_0"/>
        <vehicle id="f1.7" speed="12.070007" pos="2064.298221" lane="e_0"/>
        <vehicle id="f1.8" speed="12.217451" pos="1978.116645" lane="e_0"/>
        <vehicle id="f1.9" speed="10.607101" pos="1852.404096" lane="e_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="f1.0" speed="12.048221" pos="2436.855815" lane="e_0"/>
        <vehicle id="f1.1" speed="12.799342" pos="2415.148438" lane="e_0"/>
        <vehicle id="f1.10" speed="10.383192" pos="1842.322186" lane="e_0"/>
        <vehicle id="f1.11" speed="11.241442" pos="1822.666420" lane="e_0"/>
        <vehicle id="f1.12" speed="10.319541" pos="1702.409593" lane="e_0"/>
        <vehicle id="f1.13" speed="10.708877" pos="1683.087204" lane="e_0"/>
        <vehicle id="f1.2" speed="13.317560" pos="2392.181114" lane="e_0"/>
        <vehicle id="f1.3" speed="11.533665" pos="2158.066143" lane="e_0"/>
        <vehicle id="f1.4" speed="10.590742" pos="2136.670277" lane="e_0"/>
        <vehicle id="f1.5" speed="11.993344" pos="2116.842763" lane="e_0"/>
        <vehicle id="f1.6" speed="11.497037" pos="2095.880946" lane="e_0"/>
        <vehicle id="f1.7" speed="11.013602" pos="2075.311823" lane="e_0"/>
        <vehicle id="f1.8" speed="11.128715" pos="1989.245360" lane="e_0"/>
        <vehicle id="f1.9" speed="11.617147" pos="1864.021243" lane="e_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="f1.0" speed="12.073669" pos="2448.929484" lane="e_0"/>
        <vehicle id="f1.1" speed="12.078146" pos="2427.226584" lane="e_0"/>
        <vehicle id="f1.10" speed="11.280348" pos="1853.602534" lane="e_0"/>
        <vehicle id="f1.11" speed="9.715952" pos="1832.382372" lane="e_0"/>
        <vehicle id="f1.12" speed="10.520094" pos="1712.929687" lane="e_0"/>
        <vehicle id="f1.13" speed="10.579060" pos="1693.666264" lane="e_0"/>
        <vehicle id="f1.2" speed="12.651921" pos="2404.833035" lane="e_0"/>
        <vehicle id="f1.3" speed="12.216648" pos="2170.282791" lane="e_0"/>
        <vehicle id="f1.4" speed="11.506646" pos="2148.176923" lane="e_0"/>
        <vehicle id="f1.5" speed="10.133495" pos="2126.976258" lane="e_0"/>
        <vehicle id="f1.6" speed="12.311883" pos="2108.192829" lane="e_0"/>
        <vehicle id="f1.7" speed="11.638314" pos="2086.950137" lane="e_0"/>
        <vehicle id="f1.8" speed="12.215641" pos="2001.461001" lane="e_0"/>
        <vehicle id="f1.9" speed="10.550274" pos="1874.571517" lane="e_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="f1.0" speed="12.136389" pos="2461.065873" lane="e_0"/>
        <vehicle id="f1.1" speed="12.182353" pos="2439.408937" lane="e_0"/>
        <vehicle id="f1.10" speed="10.963446" pos="1864.565980" lane="e_0"/>
        <vehicle id="f1.11" speed="11.367350" pos="1843.749722" lane="e_0"/>
        <vehicle id="f1.12" speed="11.061057" pos="1723.990744" lane="e_0"/>
        <vehicle id="f1.13" speed="10.641001" pos="1704.307266" lane="e_0"/>
        <vehicle id="f1.2" speed="12.390301" pos="2417.223336" lane="e_0"/>
        <vehicle id="f1.3" speed="12.238267" pos="2182.521057" lane="e_0"/>
        <vehicle id="f1.4" speed="12.781867" pos="2160.958790" lane="e_0"/>
        <vehicle id="f1.5" speed="11.459827" pos="2138.436085" lane="e_0"/>
        <vehicle id="f1.6" speed="10.353732" pos="2118.546561" lane="e_0"/>
        <vehicle id="f1.7" speed="11.998988" pos="2098.949125" lane="e_0"/>
        <vehicle id="f1.8" speed="11.366690" pos="2012.827691" lane="e_0"/>
        <vehicle id="f1.9" speed="11.413859" pos="1885.985376" lane="e_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="f1.0" speed="12.532814" pos="2473.598687" lane="e_0"/>
        <vehicle id="f1.1" speed="12.600498" pos="2452.009435" lane="e_0"/>
        <vehicle id="f1.10" speed="11.845234" pos="1876.411214" lane="e_0"/>
        <vehicle id="f1.11" speed="10.467727" pos="1854.217449" lane="e_0"/>
        <vehicle id="f1.12" speed="10.729953" pos="1734.720697" lane="e_0"/>
        <vehicle id="f1.13" speed="11.240409" pos="1715.547675" lane="e_0"/>
        <vehicle id="f1.2" speed="12.932964" pos="2430.156300" lane="e_0"/>
        <vehicle id="f1.3" speed="11.392893" pos="2193.913950" lane="e_0"/>
        <vehicle id="f1.4" speed="12.089371" pos="2173.048161" lane="e_0"/>
        <vehicle id="f1.5" speed="13.097657" pos="2151.533742" lane="e_0"/>
        <vehicle id="f1.6" speed="11.419701" pos="2129.966262" lane="e_0"/>
        <vehicle id="f1.7" speed="10.167290" pos="2109.116415" lane="e_0"/>
        <vehicle id="f1.8" speed="11.221098" pos="2024.048790" lane="e_0"/>
        <vehicle id="f1.9" speed="11.172440" pos="1897.157816" lane="e_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="f1.0" speed="13.156780" pos="2486.755467" lane="e_0"/>
        <vehicle id="f1.1" speed="12.447315" pos="2464.456750" lane="e_0"/>
        <vehicle id="f1.10" speed="11.484333" pos="1887.895547" lane="e_0"/>
        <vehicle id="f1.11" speed="11.940332" pos="1866.157781" lane="e_0"/>
        <vehicle id="f1.12" speed="10.418263" pos="1745.138959" lane="e_0"/>
        <vehicle id="f1.13" speed="10.059799" pos="1725.607474" lane="e_0"/>
        <vehicle id="f1.2" speed="13.090196" pos="2443.246496" lane="e_0"/>
        <vehicle id="f1.3" speed="11.355274" pos="2205.269225" lane="e_0"/>
        <vehicle id="f1.4" speed="11.539950" pos="2184.588111" lane="e_0"/>
        <vehicle id="f1.5" speed="12.216512" pos="2163.750253" lane="e_0"/>
        <vehicle id="f1.6" speed="12.796677" pos="2142.762939" lane="e_0"/>
        <vehicle id="f1.7" speed="10.795640" pos="2119.912055" lane="e_0"/>
        <vehicle id="f1.8" speed="11.477898" pos="2035.526688" lane="e_0"/>
        <vehicle id="f1.9" speed="10.797207" pos="1907.955023" lane="e_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="f1.0" speed="12.053728" pos="2498.809195" lane="e_0"/>
        <vehicle id="f1.1" speed="12.414376" pos="2476.871126" lane="e_0"/>
        <vehicle id="f1.10" speed="11.069638" pos="1898.965185" lane="e_0"/>
        <vehicle id="f1.11" speed="12.268180" pos="1878.425961" lane="e_0"/>
        <vehicle id="f1.12" speed="10.039078" pos="1755.178037" lane="e_0"/>
        <vehicle id="f1.13" speed="10.213494" pos="1735.820968" lane="e_0"/>
        <vehicle id="f1.2" speed="11.854155" pos="2455.100651" lane="e_0"/>
        <vehicle id="f1.3" speed="11.059704" pos="2216.328928" lane="e_0"/>
        <vehicle id="f1.4" speed="11.912050" pos="2196.500160" lane="e_0"/>
        <vehicle id="f1.5" speed="11.197348" pos="2174.947602" lane="e_0"/>
        <vehicle id="f1.6" speed="12.015120" pos="2154.778059" lane="e_0"/>
        <vehicle id="f1.7" speed="12.421730" pos="2132.333785" lane="e_0"/>
        <vehicle id="f1.8" speed="12.121516" pos="2047.648204" lane="e_0"/>
        <vehicle id="f1.9" speed="11.545962" pos="1919.500986" lane="e_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="f1.0" speed="12.986643" pos="2511.795838" lane="e_0"/>
        <vehicle id="f1.1" speed="12.824297" pos="2489.695423" lane="e_0"/>
        <vehicle id="f1.10" speed="12.029540" pos="1910.994725" lane="e_0"/>
        <vehicle id="f1.11" speed="10.502225" pos="1888.928186" lane="e_0"/>
        <vehicle id="f1.12" speed="10.897339" pos="1766.075376" lane="e_0"/>
        <vehicle id="f1.13" speed="10.550600" pos="1746.371568" lane="e_0"/>
        <vehicle id="f1.2" speed="12.384188" pos="2467.484839" lane="e_0"/>
        <vehicle id="f1.3" speed="11.612805" pos="2227.941733" lane="e_0"/>
        <vehicle id="f1.4" speed="10.678789" pos="2207.178950" lane="e_0"/>
        <vehicle id="f1.5" speed="12.351765" pos="2187.299367" lane="e_0"/>
        <vehicle id="f1.6" speed="10.774542" pos="2165.552601" lane="e_0"/>
        <vehicle id="f1.7" speed="12.541350" pos="2144.875135" lane="e_0"/>
        <vehicle id="f1.8" speed="11.530382" pos="2059.178585" lane="e_0"/>
        <vehicle id="f1.9" speed="10.727115" pos="1930.228101" lane="e_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="f1.0" speed="12.498862" pos="2524.294700" lane="e_0"/>
        <vehicle id="f1.1" speed="12.823660" pos="2502.519083" lane="e_0"/>
        <vehicle id="f1.10" speed="10.546202" pos="1921.540926" lane="e_0"/>
        <vehicle id="f1.11" speed="12.456149" pos="1901.384336" lane="e_0"/>
        <vehicle id="f1.12" speed="11.149209" pos="1777.224585" lane="e_0"/>
        <vehicle id="f1.13" speed="10.061789" pos="1756.433357" lane="e_0"/>
        <vehicle id="f1.2" speed="13.338500" pos="2480.823339" lane="e_0"/>
        <vehicle id="f1.3" speed="11.092574" pos="2239.034307" lane="e_0"/>
        <vehicle id="f1.4" speed="11.706649" pos="2218.885599" lane="e_0"/>
        <vehicle id="f1.5" speed="11.138126" pos="2198.437493" lane="e_0"/>
        <vehicle id="f1.6" speed="12.939934" pos="2178.492536" lane="e_0"/>
        <vehicle id="f1.7" speed="10.503315" pos="2155.378450" lane="e_0"/>
        <vehicle id="f1.8" speed="12.155773" pos="2071.334358" lane="e_0"/>
        <vehicle id="f1.9" speed="11.270519" pos="1941.498620" lane="e_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="f1.0" speed="12.434084" pos="2536.728783" lane="e_0"/>
        <vehicle id="f1.1" speed="12.829663" pos="2515.348746" lane="e_0"/>
        <vehicle id="f1.10" speed="11.529972" pos="1933.070899" lane="e_0"/>
        <vehicle id="f1.11" speed="10.012316" pos="1911.396652" lane="e_0"/>
        <vehicle id="f1.12" speed="10.494380" pos="1787.718964" lane="e_0"/>
        <vehicle id="f1.13" speed="11.701395" pos="1768.134753" lane="e_0"/>
        <vehicle id="f1.2" speed="12.384384" pos="2493.207722" lane="e_0"/>
        <vehicle id="f1.3" speed="11.338716" pos="2250.373023" lane="e_0"/>
        <vehicle id="f1.4" speed="10.570190" pos="2229.455789" lane="e_0"/>
        <vehicle id="f1.5" speed="11.052262" pos="2209.489755" lane="e_0"/>
        <vehicle id="f1.6" speed="11.313208" pos="2189.805743" lane="e_0"/>
        <vehicle id="f1.7" speed="13.049776" pos="2168.428226" lane="e_0"/>
        <vehicle id="f1.8" speed="12.040198" pos="2083.374556" lane="e_0"/>
        <vehicle id="f1.9" speed="10.864160" pos="1952.362780" lane="e_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="f1.0" speed="12.253469" pos="2548.982252" lane="e_0"/>
        <vehicle id="f1.1" speed="11.750647" pos="2527.099394" lane="e_0"/>
        <vehicle id="f1.10" speed="10.251288" pos="1943.322187" lane="e_0"/>
        <vehicle id="f1.11" speed="11.195302" pos="1922.591954" lane="e_0"/>
        <vehicle id="f1.12" speed="10.189479" pos="1797.908443" lane="e_0"/>
        <vehicle id="f1.13" speed="9.792435" pos="1777.927188" lane="e_0"/>
        <vehicle id="f1.2" speed="13.392055" pos="2506.599777" lane="e_0"/>
        <vehicle id="f1.3" speed="11.466658" pos="2261.839682" lane="e_0"/>
        <vehicle id="f1.4" speed="10.814146" pos="2240.269935" lane="e_0"/>
        <vehicle id="f1.5" speed="10.400219" pos="2219.889973" lane="e_0"/>
        <vehicle id="f1.6" speed="11.361616" pos="2201.167359" lane="e_0"/>
        <vehicle id="f1.7" speed="11.370817" pos="2179.799043" lane="e_0"/>
        <vehicle id="f1.8" speed="11.554240" pos="2094.928796" lane="e_0"/>
        <vehicle id="f1.9" speed="11.347174" pos="1963.709954" lane="e_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="f1.0" speed="12.243574" pos="2561.225826" lane="e_0"/>
        <vehicle id="f1.1" speed="12.150036" pos="2539.249429" lane="e_0"/>
        <vehicle id="f1.10" speed="10.697110" pos="1954.019297" lane="e_0"/>
        <vehicle id="f1.11" speed="10.525035" pos="1933.116988" lane="e_0"/>
        <vehicle id="f1.12" speed="10.609869" pos="1808.518312" lane="e_0"/>
        <vehicle id="f1.13" speed="10.176353" pos="1788.103540" lane="e_0"/>
        <vehicle id="f1.2" speed="11.124390" pos="2517.724168" lane="e_0"/>
        <vehicle id="f1.3" speed="11.221418" pos="2273.061100" lane="e_0"/>
        <vehicle id="f1.4" speed="11.892736" pos="2252.162671" lane="e_0"/>
        <vehicle id="f1.5" speed="10.706483" pos="2230.596456" lane="e_0"/>
        <vehicle id="f1.6" speed="9.614744" pos="2210.782104" lane="e_0"/>
        <vehicle id="f1.7" speed="11.567131" pos="2191.366174" lane="e_0"/>
        <vehicle id="f1.8" speed="12.153776" pos="2107.082571" lane="e_0"/>
        <vehicle id="f1.9" speed="10.876595" pos="1974.586549" lane="e_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="f1.0" speed="12.109400" pos="2573.335226" lane="e_0"/>
        <vehicle id="f1.1" speed="11.968533" pos="2551.217962" lane="e_0"/>
        <vehicle id="f1.10" speed="11.500361" pos="1965.519659" lane="e_0"/>
        <vehicle id="f1.11" speed="10.656235" pos="1943.773224" lane="e_0"/>
        <vehicle id="f1.12" speed="11.243281" pos="1819.761594" lane="e_0"/>
        <vehicle id="f1.13" speed="10.606574" pos="1798.710115" lane="e_0"/>
        <vehicle id="f1.2" speed="12.186764" pos="2529.910932" lane="e_0"/>
        <vehicle id="f1.3" speed="11.614693" pos="2284.675793" lane="e_0"/>
        <vehicle id="f1.4" speed="11.110104" pos="2263.272775" lane="e_0"/>
        <vehicle id="f1.5" speed="12.563915" pos="2243.160371" lane="e_0"/>
        <vehicle id="f1.6" speed="10.557782" pos="2221.339886" lane="e_0"/>
        <vehicle id="f1.7" speed="10.168273" pos="2201.534448" lane="e_0"/>
        <vehicle id="f1.8" speed="11.306859" pos="2118.389430" lane="e_0"/>
        <vehicle id="f1.9" speed="11.165472" pos="1985.752021" lane="e_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="f1.0" speed="12.850653" pos="2586.185879" lane="e_0"/>
        <vehicle id="f1.1" speed="12.099639" pos="2563.317601" lane="e_0"/>
        <vehicle id="f1.10" speed="11.249470" pos="1976.769129" lane="e_0"/>
        <vehicle id="f1.11" speed="11.447823" pos="1955.221047" lane="e_0"/>
        <vehicle id="f1.12" speed="11.084986" pos="1830.846579" lane="e_0"/>
        <vehicle id="f1.13" speed="10.878965" pos="1809.589079" lane="e_0"/>
        <vehicle id="f1.2" speed="12.373624" pos="2542.284555" lane="e_0"/>
        <vehicle id="f1.3" speed="11.616805" pos="2296.292599" lane="e_0"/>
        <vehicle id="f1.4" speed="11.243816" pos="2274.516591" lane="e_0"/>
        <vehicle id="f1.5" speed="10.810073" pos="2253.970444" lane="e_0"/>
        <vehicle id="f1.6" speed="12.864127" pos="2234.204013" lane="e_0"/>
        <vehicle id="f1.7" speed="10.712278" pos="2212.246726" lane="e_0"/>
        <vehicle id="f1.8" speed="10.989300" pos="2129.378730" lane="e_0"/>
        <vehicle id="f1.9" speed="11.124424" pos="1996.876444" lane="e_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="f1.0" speed="12.145279" pos="2598.331158" lane="e_0"/>
        <vehicle id="f1.1" speed="13.078394" pos="2576.395995" lane="e_0"/>
        <vehicle id="f1.10" speed="11.321396" pos="1988.090525" lane="e_0"/>
        <vehicle id="f1.11" speed="11.749999" pos="1966.971046" lane="e_0"/>
        <vehicle id="f1.12" speed="10.026505" pos="1840.873084" lane="e_0"/>
        <vehicle id="f1.13" speed="11.270268" pos="1820.859348" lane="e_0"/>
        <vehicle id="f1.2" speed="11.720788" pos="2554.005343" lane="e_0"/>
        <vehicle id="f1.3" speed="12.183108" pos="2308.475706" lane="e_0"/>
        <vehicle id="f1.4" speed="11.855218" pos="2286.371810" lane="e_0"/>
        <vehicle id="f1.5" speed="11.634085" pos="2265.604530" lane="e_0"/>
        <vehicle id="f1.6" speed="10.573220" pos="2244.777233" lane="e_0"/>
        <vehicle id="f1.7" speed="13.285159" pos="2225.531885" lane="e_0"/>
        <vehicle id="f1.8" speed="11.322963" pos="2140.701693" lane="e_0"/>
        <vehicle id="f1.9" speed="10.886419" pos="2007.762863" lane="e_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="f1.0" speed="11.904656" pos="2610.235814" lane="e_0"/>
        <vehicle id="f1.1" speed="12.266980" pos="2588.662975" lane="e_0"/>
        <vehicle id="f1.10" speed="11.274877" pos="1999.365403" lane="e_0"/>
        <vehicle id="f1.11" speed="11.822439" pos="1978.793485" lane="e_0"/>
        <vehicle id="f1.12" speed="10.986751" pos="1851.859836" lane="e_0"/>
        <vehicle id="f1.13" speed="9.762661" pos="1830.622008" lane="e_0"/>
        <vehicle id="f1.2" speed="12.791187" pos="2566.796529" lane="e_0"/>
        <vehicle id="f1.3" speed="12.133884" pos="2320.609590" lane="e_0"/>
        <vehicle id="f1.4" speed="12.674963" pos="2299.046772" lane="e_0"/>
        <vehicle id="f1.5" speed="11.801332" pos="2277.405862" lane="e_0"/>
        <vehicle id="f1.6" speed="11.313859" pos="2256.091092" lane="e_0"/>
        <vehicle id="f1.7" speed="10.676866" pos="2236.208751" lane="e_0"/>
        <vehicle id="f1.8" speed="12.164067" pos="2152.865760" lane="e_0"/>
        <vehicle id="f1.9" speed="11.191741" pos="2018.954605" lane="e_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="f1.0" speed="12.570477" pos="2622.806291" lane="e_0"/>
        <vehicle id="f1.1" speed="12.400599" pos="2601.063574" lane="e_0"/>
        <vehicle id="f1.10" speed="11.040846" pos="2010.406249" lane="e_0"/>
        <vehicle id="f1.11" speed="10.917602" pos="1989.711087" lane="e_0"/>
        <vehicle id="f1.12" speed="10.839389" pos="1862.699224" lane="e_0"/>
        <vehicle id="f1.13" speed="10.905402" pos="1841.527411" lane="e_0"/>
        <vehicle id="f1.2" speed="11.837715" pos="2578.634244" lane="e_0"/>
        <vehicle id="f1.3" speed="10.990853" pos="2331.600443" lane="e_0"/>
        <vehicle id="f1.4" speed="11.831208" pos="2310.877981" lane="e_0"/>
        <vehicle id="f1.5" speed="12.622599" pos="2290.028461" lane="e_0"/>
        <vehicle id="f1.6" speed="11.506626" pos="2267.597718" lane="e_0"/>
        <vehicle id="f1.7" speed="10.569567" pos="2246.778319" lane="e_0"/>
        <vehicle id="f1.8" speed="11.704784" pos="2164.570544" lane="e_0"/>
        <vehicle id="f1.9" speed="10.918267" pos="2029.872871" lane="e_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="f1.0" speed="11.887943" pos="2634.694233" lane="e_0"/>
        <vehicle id="f1.1" speed="12.471259" pos="2613.534833" lane="e_0"/>
        <vehicle id="f1.10" speed="10.324550" pos="2020.730799" lane="e_0"/>
        <vehicle id="f1.11" speed="11.244448" pos="2000.955535" lane="e_0"/>
        <vehicle id="f1.12" speed="10.689069" pos="1873.388294" lane="e_0"/>
        <vehicle id="f1.13" speed="10.995152" pos="1852.522562" lane="e_0"/>
        <vehicle id="f1.2" speed="13.191034" pos="2591.825278" lane="e_0"/>
        <vehicle id="f1.3" speed="11.533577" pos="2343.134021" lane="e_0"/>
        <vehicle id="f1.4" speed="10.607249" pos="2321.485230" lane="e_0"/>
        <vehicle id="f1.5" speed="11.668784" pos="2301.697245" lane="e_0"/>
        <vehicle id="f1.6" speed="12.639369" pos="2280.237087" lane="e_0"/>
        <vehicle id="f1.7" speed="11.346075" pos="2258.124394" lane="e_0"/>
        <vehicle id="f1.8" speed="11.687725" pos="2176.258269" lane="e_0"/>
        <vehicle id="f1.9" speed="11.697448" pos="2041.570319" lane="e_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="f1.0" speed="12.036437" pos="2646.730670" lane="e_0"/>
        <vehicle id="f1.1" speed="11.701055" pos="2625.235887" lane="e_0"/>
        <vehicle id="f1.10" speed="11.058400" pos="2031.789199" lane="e_0"/>
        <vehicle id="f1.11" speed="10.507559" pos="2011.463094" lane="e_0"/>
        <vehicle id="f1.12" speed="11.047878" pos="1884.436172" lane="e_0"/>
        <vehicle id="f1.13" speed="11.081955" pos="1863.604518" lane="e_0"/>
        <vehicle id="f1.2" speed="11.879445" pos="2603.704723" lane="e_0"/>
        <vehicle id="f1.3" speed="11.209025" pos="2354.343046" lane="e_0"/>
        <vehicle id="f1.4" speed="11.856745" pos="2333.341974" lane="e_0"/>
        <vehicle id="f1.5" speed="10.315648" pos="2312.012894" lane="e_0"/>
        <vehicle id="f1.6" speed="12.072366" pos="2292.309453" lane="e_0"/>
        <vehicle id="f1.7" speed="12.007037" pos="2270.131431" lane="e_0"/>
        <vehicle id="f1.8" speed="11.487870" pos="2187.746138" lane="e_0"/>
        <vehicle id="f1.9" speed="11.366650" pos="2052.936970" lane="e_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="f1.0" speed="12.362030" pos="2659.092701" lane="e_0"/>
        <vehicle id="f1.1" speed="12.083329" pos="2637.319216" lane="e_0"/>
        <vehicle id="f1.10" speed="10.944948" pos="2042.734147" lane="e_0"/>
        <vehicle id="f1.11" speed="10.864890" pos="2022.327983" lane="e_0"/>
        <vehicle id="f1.12" speed="11.088151" pos="1895.524323" lane="e_0"/>
        <vehicle id="f1.13" speed="10.986501" pos="1874.591018" lane="e_0"/>
        <vehicle id="f1.2" speed="11.656396" pos="2615.361119" lane="e_0"/>
        <vehicle id="f1.3" speed="11.153071" pos="2365.496116" lane="e_0"/>
        <vehicle id="f1.4" speed="11.019660" pos="2344.361634" lane="e_0"/>
        <vehicle id="f1.5" speed="12.207327" pos="2324.220221" lane="e_0"/>
        <vehicle id="f1.6" speed="10.773541" pos="2303.082994" lane="e_0"/>
        <vehicle id="f1.7" speed="11.931785" pos="2282.063215" lane="e_0"/>
        <vehicle id="f1.8" speed="11.327353" pos="2199.073491" lane="e_0"/>
        <vehicle id="f1.9" speed="11.208758" pos="2064.145727" lane="e_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="f1.0" speed="12.863081" pos="2671.955781" lane="e_0"/>
        <vehicle id="f1.1" speed="12.514145" pos="2649.833361" lane="e_0"/>
        <vehicle id="f1.10" speed="11.787965" pos="2054.522112" lane="e_0"/>
        <vehicle id="f1.11" speed="11.471742" pos="2033.799725" lane="e_0"/>
        <vehicle id="f1.12" speed="10.189764" pos="1905.714087" lane="e_0"/>
        <vehicle id="f1.13" speed="11.343008" pos="1885.934027" lane="e_0"/>
        <vehicle id="f1.2" speed="11.611771" pos="2626.972890" lane="e_0"/>
        <vehicle id="f1.3" speed="11.573468" pos="2377.069584" lane="e_0"/>
        <vehicle id="f1.4" speed="11.744604" pos="2356.106239" lane="e_0"/>
        <vehicle id="f1.5" speed="11.022971" pos="2335.243192" lane="e_0"/>
        <vehicle id="f1.6" speed="11.572926" pos="2314.655920" lane="e_0"/>
        <vehicle id="f1.7" speed="11.598748" pos="2293.661963" lane="e_0"/>
        <vehicle id="f1.8" speed="11.617964" pos="2210.691454" lane="e_0"/>
        <vehicle id="f1.9" speed="11.167346" pos="2075.313073" lane="e_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="f1.0" speed="12.592990" pos="2684.548771" lane="e_0"/>
        <vehicle id="f1.1" speed="12.678400" pos="2662.511761" lane="e_0"/>
        <vehicle id="f1.10" speed="11.366478" pos="2065.888590" lane="e_0"/>
        <vehicle id="f1.11" speed="11.859980" pos="2045.659705" lane="e_0"/>
        <vehicle id="f1.12" speed="10.061503" pos="1915.775590" lane="e_0"/>
        <vehicle id="f1.13" speed="10.367436" pos="1896.301463" lane="e_0"/>
        <vehicle id="f1.2" speed="12.793325" pos="2639.766215" lane="e_0"/>
        <vehicle id="f1.3" speed="11.486629" pos="2388.556213" lane="e_0"/>
        <vehicle id="f1.4" speed="11.736091" pos="2367.842329" lane="e_0"/>
        <vehicle id="f1.5" speed="11.422344" pos="2346.665536" lane="e_0"/>
        <vehicle id="f1.6" speed="10.939902" pos="2325.595822" lane="e_0"/>
        <vehicle id="f1.7" speed="12.089096" pos="2305.751060" lane="e_0"/>
        <vehicle id="f1.8" speed="12.045344" pos="2222.736798" lane="e_0"/>
        <vehicle id="f1.9" speed="10.887901" pos="2086.200974" lane="e_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="f1.0" speed="12.836314" pos="2697.385085" lane="e_0"/>
        <vehicle id="f1.1" speed="12.125281" pos="2674.637043" lane="e_0"/>
        <vehicle id="f1.10" speed="10.268294" pos="2076.156885" lane="e_0"/>
        <vehicle id="f1.11" speed="11.512145" pos="2057.171849" lane="e_0"/>
        <vehicle id="f1.12" speed="10.731813" pos="1926.507402" lane="e_0"/>
        <vehicle id="f1.13" speed="10.393635" pos="1906.695098" lane="e_0"/>
        <vehicle id="f1.2" speed="12.671579" pos="2652.437794" lane="e_0"/>
        <vehicle id="f1.3" speed="12.228128" pos="2400.784342" lane="e_0"/>
        <vehicle id="f1.4" speed="11.639300" pos="2379.481629" lane="e_0"/>
        <vehicle id="f1.5" speed="11.617722" pos="2358.283258" lane="e_0"/>
        <vehicle id="f1.6" speed="11.132286" pos="2336.728108" lane="e_0"/>
        <vehicle id="f1.7" speed="10.629527" pos="2316.380587" lane="e_0"/>
        <vehicle id="f1.8" speed="12.087789" pos="2234.824588" lane="e_0"/>
        <vehicle id="f1.9" speed="11.220003" pos="2097.420977" lane="e_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="f1.0" speed="12.865021" pos="2710.250106" lane="e_0"/>
        <vehicle id="f1.1" speed="12.456095" pos="2687.093137" lane="e_0"/>
        <vehicle id="f1.10" speed="10.990151" pos="2087.147036" lane="e_0"/>
        <vehicle id="f1.11" speed="10.484058" pos="2067.655907" lane="e_0"/>
        <vehicle id="f1.12" speed="10.761585" pos="1937.268988" lane="e_0"/>
        <vehicle id="f1.13" speed="10.674046" pos="1917.369144" lane="e_0"/>
        <vehicle id="f1.2" speed="12.887391" pos="2665.325185" lane="e_0"/>
        <vehicle id="f1.3" speed="11.665236" pos="2412.449578" lane="e_0"/>
        <vehicle id="f1.4" speed="12.531971" pos="2392.013600" lane="e_0"/>
        <vehicle id="f1.5" speed="11.895168" pos="2370.178425" lane="e_0"/>
        <vehicle id="f1.6" speed="11.754158" pos="2348.482266" lane="e_0"/>
        <vehicle id="f1.7" speed="11.120287" pos="2327.500873" lane="e_0"/>
        <vehicle id="f1.8" speed="11.819821" pos="2246.644409" lane="e_0"/>
        <vehicle id="f1.9" speed="10.865453" pos="2108.286431" lane="e_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="f1.0" speed="12.848558" pos="2723.098665" lane="e_0"/>
        <vehicle id="f1.1" speed="12.957253" pos="2700.050391" lane="e_0"/>
        <vehicle id="f1.10" speed="11.742094" pos="2098.889131" lane="e_0"/>
        <vehicle id="f1.11" speed="10.536278" pos="2078.192185" lane="e_0"/>
        <vehicle id="f1.12" speed="10.364416" pos="1947.633404" lane="e_0"/>
        <vehicle id="f1.13" speed="10.843586" pos="1928.212730" lane="e_0"/>
        <vehicle id="f1.2" speed="12.257425" pos="2677.582611" lane="e_0"/>
        <vehicle id="f1.3" speed="11.006710" pos="2423.456287" lane="e_0"/>
        <vehicle id="f1.4" speed="11.169673" pos="2403.183273" lane="e_0"/>
        <vehicle id="f1.5" speed="12.804420" pos="2382.982845" lane="e_0"/>
        <vehicle id="f1.6" speed="12.444677" pos="2360.926943" lane="e_0"/>
        <vehicle id="f1.7" speed="11.862544" pos="2339.363417" lane="e_0"/>
        <vehicle id="f1.8" speed="12.040020" pos="2258.684429" lane="e_0"/>
        <vehicle id="f1.9" speed="11.242495" pos="2119.528926" lane="e_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="f1.0" speed="12.308941" pos="2735.407606" lane="e_0"/>
        <vehicle id="f1.1" speed="12.992532" pos="2713.042923" lane="e_0"/>
        <vehicle id="f1.10" speed="10.745842" pos="2109.634973" lane="e_0"/>
        <vehicle id="f1.11" speed="11.501129" pos="2089.693314" lane="e_0"/>
        <vehicle id="f1.12" speed="11.054145" pos="1958.687549" lane="e_0"/>
        <vehicle id="f1.13" speed="10.180958" pos="1938.393688" lane="e_0"/>
        <vehicle id="f1.2" speed="12.978302" pos="2690.560912" lane="e_0"/>
        <vehicle id="f1.3" speed="11.223541" pos="2434.679828" lane="e_0"/>
        <vehicle id="f1.4" speed="10.497723" pos="2413.680996" lane="e_0"/>
        <vehicle id="f1.5" speed="10.762590" pos="2393.745435" lane="e_0"/>
        <vehicle id="f1.6" speed="12.340543" pos="2373.267486" lane="e_0"/>
        <vehicle id="f1.7" speed="12.403681" pos="2351.767098" lane="e_0"/>
        <vehicle id="f1.8" speed="11.496964" pos="2270.181393" lane="e_0"/>
        <vehicle id="f1.9" speed="10.612180" pos="2130.141106" lane="e_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="f1.0" speed="13.026391" pos="2748.433997" lane="e_0"/>
        <vehicle id="f1.1" speed="13.116078" pos="2726.159001" lane="e_0"/>
        <vehicle id="f1.10" speed="11.358684" pos="2120.993657" lane="e_0"/>
        <vehicle id="f1.11" speed="10.478777" pos="2100.172091" lane="e_0"/>
        <vehicle id="f1.12" speed="11.162996" pos="1969.850546" lane="e_0"/>
        <vehicle id="f1.13" speed="11.341606" pos="1949.735294" lane="e_0"/>
        <vehicle id="f1.2" speed="13.265844" pos="2703.826756" lane="e_0"/>
        <vehicle id="f1.3" speed="10.957167" pos="2445.636995" lane="e_0"/>
        <vehicle id="f1.4" speed="11.907425" pos="2425.588421" lane="e_0"/>
        <vehicle id="f1.5" speed="10.983474" pos="2404.728909" lane="e_0"/>
        <vehicle id="f1.6" speed="10.810190" pos="2384.077675" lane="e_0"/>
        <vehicle id="f1.7" speed="12.593021" pos="2364.360119" lane="e_0"/>
        <vehicle id="f1.8" speed="11.040338" pos="2281.221730" lane="e_0"/>
        <vehicle id="f1.9" speed="11.668455" pos="2141.809561" lane="e_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="f1.0" speed="12.584028" pos="2761.018026" lane="e_0"/>
        <vehicle id="f1.1" speed="13.347681" pos="2739.506682" lane="e_0"/>
        <vehicle id="f1.10" speed="12.024425" pos="2133.018082" lane="e_0"/>
        <vehicle id="f1.11" speed="11.496052" pos="2111.668143" lane="e_0"/>
        <vehicle id="f1.12" speed="10.039120" pos="1979.889665" lane="e_0"/>
        <vehicle id="f1.13" speed="11.022882" pos="1960.758176" lane="e_0"/>
        <vehicle id="f1.2" speed="12.426812" pos="2716.253569" lane="e_0"/>
        <vehicle id="f1.3" speed="12.124746" pos="2457.761741" lane="e_0"/>
        <vehicle id="f1.4" speed="11.076300" pos="2436.664721" lane="e_0"/>
        <vehicle id="f1.5" speed="12.256819" pos="2416.985728" lane="e_0"/>
        <vehicle id="f1.6" speed="11.046322" pos="2395.123997" lane="e_0"/>
        <vehicle id="f1.7" speed="10.518907" pos="2374.879025" lane="e_0"/>
        <vehicle id="f1.8" speed="12.203880" pos="2293.425611" lane="e_0"/>
        <vehicle id="f1.9" speed="10.840991" pos="2152.650552" lane="e_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="f1.0" speed="11.917233" pos="2772.935258" lane="e_0"/>
        <vehicle id="f1.1" speed="12.167709" pos="2751.674391" lane="e_0"/>
        <vehicle id="f1.10" speed="10.679988" pos="2143.698071" lane="e_0"/>
        <vehicle id="f1.11" speed="12.302104" pos="2123.970248" lane="e_0"/>
        <vehicle id="f1.12" speed="10.651464" pos="1990.541130" lane="e_0"/>
        <vehicle id="f1.13" speed="9.891327" pos="1970.649503" lane="e_0"/>
        <vehicle id="f1.2" speed="13.980447" pos="2730.234016" lane="e_0"/>
        <vehicle id="f1.3" speed="12.217274" pos="2469.979015" lane="e_0"/>
        <vehicle id="f1.4" speed="11.377815" pos="2448.042536" lane="e_0"/>
        <vehicle id="f1.5" speed="11.023461" pos="2428.009189" lane="e_0"/>
        <vehicle id="f1.6" speed="12.127267" pos="2407.251264" lane="e_0"/>
        <vehicle id="f1.7" speed="10.347178" pos="2385.226203" lane="e_0"/>
        <vehicle id="f1.8" speed="11.129631" pos="2304.555242" lane="e_0"/>
        <vehicle id="f1.9" speed="10.981515" pos="2163.632067" lane="e_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="f1.0" speed="12.536386" pos="2785.471645" lane="e_0"/>
        <vehicle id="f1.1" speed="12.085995" pos="2763.760385" lane="e_0"/>
        <vehicle id="f1.10" speed="10.549257" pos="2154.247328" lane="e_0"/>
        <vehicle id="f1.11" speed="9.973834" pos="2133.944082" lane="e_0"/>
        <vehicle id="f1.12" speed="11.059330" pos="2001.600459" lane="e_0"/>
        <vehicle id="f1.13" speed="10.278416" pos="1980.927919" lane="e_0"/>
        <vehicle id="f1.2" speed="11.891341" pos="2742.125356" lane="e_0"/>
        <vehicle id="f1.3" speed="11.547950" pos="2481.526965" lane="e_0"/>
        <vehicle id="f1.4" speed="12.752821" pos="2460.795357" lane="e_0"/>
        <vehicle id="f1.5" speed="11.599195" pos="2439.608384" lane="e_0"/>
        <vehicle id="f1.6" speed="11.728983" pos="2418.980247" lane="e_0"/>
        <vehicle id="f1.7" speed="12.753669" pos="2397.979872" lane="e_0"/>
        <vehicle id="f1.8" speed="11.857616" pos="2316.412858" lane="e_0"/>
        <vehicle id="f1.9" speed="11.549056" pos="2175.181123" lane="e_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="f1.0" speed="12.296425" pos="2797.768070" lane="e_0"/>
        <vehicle id="f1.1" speed="12.883248" pos="2776.643633" lane="e_0"/>
        <vehicle id="f1.10" speed="11.048384" pos="2165.295712" lane="e_0"/>
        <vehicle id="f1.11" speed="10.047902" pos="2143.991984" lane="e_0"/>
        <vehicle id="f1.12" speed="11.091444" pos="2012.691903" lane="e_0"/>
        <vehicle id="f1.13" speed="11.431501" pos="1992.359420" lane="e_0"/>
        <vehicle id="f1.2" speed="11.507787" pos="2753.633144" lane="e_0"/>
        <vehicle id="f1.3" speed="11.995014" pos="2493.521979" lane="e_0"/>
        <vehicle id="f1.4" speed="11.986765" pos="2472.782122" lane="e_0"/>
        <vehicle id="f1.5" speed="12.113794" pos="2451.722178" lane="e_0"/>
        <vehicle id="f1.6" speed="11.234126" pos="2430.214374" lane="e_0"/>
        <vehicle id="f1.7" speed="12.116101" pos="2410.095973" lane="e_0"/>
        <vehicle id="f1.8" speed="11.681050" pos="2328.093908" lane="e_0"/>
        <vehicle id="f1.9" speed="11.430731" pos="2186.611854" lane="e_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="f1.0" speed="12.271473" pos="2810.039543" lane="e_0"/>
        <vehicle id="f1.1" speed="11.878640" pos="2788.522273" lane="e_0"/>
        <vehicle id="f1.10" speed="11.422334" pos="2176.718045" lane="e_0"/>
        <vehicle id="f1.11" speed="10.886358" pos="2154.878343" lane="e_0"/>
        <vehicle id="f1.12" speed="10.192163" pos="2022.884066" lane="e_0"/>
        <vehicle id="f1.13" speed="10.547466" pos="2002.906886" lane="e_0"/>
        <vehicle id="f1.2" speed="12.604446" pos="2766.237590" lane="e_0"/>
        <vehicle id="f1.3" speed="10.967647" pos="2504.489626" lane="e_0"/>
        <vehicle id="f1.4" speed="11.181630" pos="2483.963752" lane="e_0"/>
        <vehicle id="f1.5" speed="12.024239" pos="2463.746416" lane="e_0"/>
        <vehicle id="f1.6" speed="11.856575" pos="2442.070948" lane="e_0"/>
        <vehicle id="f1.7" speed="11.672447" pos="2421.768420" lane="e_0"/>
        <vehicle id="f1.8" speed="11.611598" pos="2339.705506" lane="e_0"/>
        <vehicle id="f1.9" speed="11.418270" pos="2198.030123" lane="e_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="f1.0" speed="12.430094" pos="2822.469637" lane="e_0"/>
        <vehicle id="f1.1" speed="11.853997" pos="2800.376270" lane="e_0"/>
        <vehicle id="f1.10" speed="11.935495" pos="2188.653540" lane="e_0"/>
        <vehicle id="f1.11" speed="11.171319" pos="2166.049661" lane="e_0"/>
        <vehicle id="f1.12" speed="10.465188" pos="2033.349254" lane="e_0"/>
        <vehicle id="f1.13" speed="9.878611" pos="2012.785497" lane="e_0"/>
        <vehicle id="f1.2" speed="12.807485" pos="2779.045074" lane="e_0"/>
        <vehicle id="f1.3" speed="12.092825" pos="2516.582451" lane="e_0"/>
        <vehicle id="f1.4" speed="10.443156" pos="2494.406908" lane="e_0"/>
        <vehicle id="f1.5" speed="10.659035" pos="2474.405451" lane="e_0"/>
        <vehicle id="f1.6" speed="11.844597" pos="2453.915545" lane="e_0"/>
        <vehicle id="f1.7" speed="10.977278" pos="2432.745698" lane="e_0"/>
        <vehicle id="f1.8" speed="11.378458" pos="2351.083963" lane="e_0"/>
        <vehicle id="f1.9" speed="10.954869" pos="2208.984992" lane="e_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="f1.0" speed="12.659863" pos="2835.129500" lane="e_0"/>
        <vehicle id="f1.1" speed="12.283789" pos="2812.660059" lane="e_0"/>
        <vehicle id="f1.10" speed="11.517387" pos="2200.170927" lane="e_0"/>
        <vehicle id="f1.11" speed="12.577744" pos="2178.627406" lane="e_0"/>
        <vehicle id="f1.12" speed="10.051413" pos="2043.400666" lane="e_0"/>
        <vehicle id="f1.13" speed="10.204674" pos="2022.990171" lane="e_0"/>
        <vehicle id="f1.2" speed="11.666127" pos="2790.711201" lane="e_0"/>
        <vehicle id="f1.3" speed="11.489527" pos="2528.071979" lane="e_0"/>
        <vehicle id="f1.4" speed="12.795797" pos="2507.202705" lane="e_0"/>
        <vehicle id="f1.5" speed="10.675777" pos="2485.081229" lane="e_0"/>
        <vehicle id="f1.6" speed="10.580460" pos="2464.496005" lane="e_0"/>
        <vehicle id="f1.7" speed="12.245607" pos="2444.991305" lane="e_0"/>
        <vehicle id="f1.8" speed="10.958687" pos="2362.042650" lane="e_0"/>
        <vehicle id="f1.9" speed="10.949221" pos="2219.934213" lane="e_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="f1.0" speed="12.642907" pos="2847.772407" lane="e_0"/>
        <vehicle id="f1.1" speed="12.138051" pos="2824.798110" lane="e_0"/>
        <vehicle id="f1.10" speed="10.244839" pos="2210.415766" lane="e_0"/>
        <vehicle id="f1.11" speed="11.513434" pos="2190.140839" lane="e_0"/>
        <vehicle id="f1.12" speed="10.796357" pos="2054.197023" lane="e_0"/>
        <vehicle id="f1.13" speed="10.009359" pos="2032.999530" lane="e_0"/>
        <vehicle id="f1.2" speed="11.873166" pos="2802.584367" lane="e_0"/>
        <vehicle id="f1.3" speed="11.261712" pos="2539.333691" lane="e_0"/>
        <vehicle id="f1.4" speed="11.098675" pos="2518.301380" lane="e_0"/>
        <vehicle id="f1.5" speed="13.158151" pos="2498.239380" lane="e_0"/>
        <vehicle id="f1.6" speed="10.741472" pos="2475.237477" lane="e_0"/>
        <vehicle id="f1.7" speed="10.679582" pos="2455.670887" lane="e_0"/>
        <vehicle id="f1.8" speed="11.297941" pos="2373.340591" lane="e_0"/>
        <vehicle id="f1.9" speed="11.593818" pos="2231.528031" lane="e_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="f1.0" speed="12.746744" pos="2860.519151" lane="e_0"/>
        <vehicle id="f1.1" speed="12.361400" pos="2837.159511" lane="e_0"/>
        <vehicle id="f1.10" speed="11.700042" pos="2222.115809" lane="e_0"/>
        <vehicle id="f1.11" speed="9.958297" pos="2200.099137" lane="e_0"/>
        <vehicle id="f1.12" speed="10.258555" pos="2064.455577" lane="e_0"/>
        <vehicle id="f1.13" speed="11.274695" pos="2044.274225" lane="e_0"/>
        <vehicle id="f1.2" speed="12.128411" pos="2814.712778" lane="e_0"/>
        <vehicle id="f1.3" speed="11.670244" pos="2551.003934" lane="e_0"/>
        <vehicle id="f1.4" speed="10.968045" pos="2529.269425" lane="e_0"/>
        <vehicle id="f1.5" speed="10.414328" pos="2508.653708" lane="e_0"/>
        <vehicle id="f1.6" speed="12.350501" pos="2487.587978" lane="e_0"/>
        <vehicle id="f1.7" speed="10.041586" pos="2465.712473" lane="e_0"/>
        <vehicle id="f1.8" speed="11.220767" pos="2384.561359" lane="e_0"/>
        <vehicle id="f1.9" speed="11.323307" pos="2242.851338" lane="e_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="f1.0" speed="13.015615" pos="2873.534766" lane="e_0"/>
        <vehicle id="f1.1" speed="13.327102" pos="2850.486613" lane="e_0"/>
        <vehicle id="f1.10" speed="11.445356" pos="2233.561165" lane="e_0"/>
        <vehicle id="f1.11" speed="11.825827" pos="2211.924964" lane="e_0"/>
        <vehicle id="f1.12" speed="10.417632" pos="2074.873209" lane="e_0"/>
        <vehicle id="f1.13" speed="10.571275" pos="2054.845500" lane="e_0"/>
        <vehicle id="f1.2" speed="12.515009" pos="2827.227786" lane="e_0"/>
        <vehicle id="f1.3" speed="11.396071" pos="2562.400005" lane="e_0"/>
        <vehicle id="f1.4" speed="12.517179" pos="2541.786605" lane="e_0"/>
        <vehicle id="f1.5" speed="11.256707" pos="2519.910415" lane="e_0"/>
        <vehicle id="f1.6" speed="11.042501" pos="2498.630479" lane="e_0"/>
        <vehicle id="f1.7" speed="11.822315" pos="2477.534787" lane="e_0"/>
        <vehicle id="f1.8" speed="11.781525" pos="2396.342884" lane="e_0"/>
        <vehicle id="f1.9" speed="10.942880" pos="2253.794218" lane="e_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="f1.0" speed="12.666761" pos="2886.201528" lane="e_0"/>
        <vehicle id="f1.1" speed="13.056546" pos="2863.543159" lane="e_0"/>
        <vehicle id="f1.10" speed="11.444116" pos="2245.005281" lane="e_0"/>
        <vehicle id="f1.11" speed="11.578791" pos="2223.503755" lane="e_0"/>
        <vehicle id="f1.12" speed="10.537256" pos="2085.410465" lane="e_0"/>
        <vehicle id="f1.13" speed="10.901680" pos="2065.747179" lane="e_0"/>
        <vehicle id="f1.2" speed="13.394706" pos="2840.622492" lane="e_0"/>
        <vehicle id="f1.3" speed="11.464437" pos="2573.864442" lane="e_0"/>
        <vehicle id="f1.4" speed="11.659374" pos="2553.445978" lane="e_0"/>
        <vehicle id="f1.5" speed="12.427123" pos="2532.337538" lane="e_0"/>
        <vehicle id="f1.6" speed="11.612223" pos="2510.242701" lane="e_0"/>
        <vehicle id="f1.7" speed="11.315486" pos="2488.850273" lane="e_0"/>
        <vehicle id="f1.8" speed="11.962474" pos="2408.305358" lane="e_0"/>
        <vehicle id="f1.9" speed="11.716594" pos="2265.510811" lane="e_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="f1.0" speed="12.303210" pos="2898.504738" lane="e_0"/>
        <vehicle id="f1.1" speed="12.661615" pos="2876.204774" lane="e_0"/>
        <vehicle id="f1.10" speed="11.471100" pos="2256.476381" lane="e_0"/>
        <vehicle id="f1.11" speed="11.194935" pos="2234.698690" lane="e_0"/>
        <vehicle id="f1.12" speed="10.698803" pos="2096.109267" lane="e_0"/>
        <vehicle id="f1.13" speed="9.890425" pos="2075.637604" lane="e_0"/>
        <vehicle id="f1.2" speed="12.952852" pos="2853.575345" lane="e_0"/>
        <vehicle id="f1.3" speed="11.252720" pos="2585.117163" lane="e_0"/>
        <vehicle id="f1.4" speed="11.346237" pos="2564.792215" lane="e_0"/>
        <vehicle id="f1.5" speed="11.658150" pos="2543.995688" lane="e_0"/>
        <vehicle id="f1.6" speed="12.655640" pos="2522.898341" lane="e_0"/>
        <vehicle id="f1.7" speed="11.666885" pos="2500.517158" lane="e_0"/>
        <vehicle id="f1.8" speed="11.135591" pos="2419.440949" lane="e_0"/>
        <vehicle id="f1.9" speed="10.498739" pos="2276.009550" lane="e_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="f1.0" speed="13.138552" pos="2911.643290" lane="e_0"/>
        <vehicle id="f1.1" speed="12.077232" pos="2888.282006" lane="e_0"/>
        <vehicle id="f1.10" speed="10.316199" pos="2266.792580" lane="e_0"/>
        <vehicle id="f1.11" speed="11.786593" pos="2246.485283" lane="e_0"/>
        <vehicle id="f1.12" speed="10.531462" pos="2106.640730" lane="e_0"/>
        <vehicle id="f1.13" speed="10.943414" pos="2086.581019" lane="e_0"/>
        <vehicle id="f1.2" speed="13.040264" pos="2866.615609" lane="e_0"/>
        <vehicle id="f1.3" speed="12.098274" pos="2597.215437" lane="e_0"/>
        <vehicle id="f1.4" speed="11.282208" pos="2576.074424" lane="e_0"/>
        <vehicle id="f1.5" speed="11.802311" pos="2555.797999" lane="e_0"/>
        <vehicle id="f1.6" speed="11.785746" pos="2534.684087" lane="e_0"/>
        <vehicle id="f1.7" speed="12.712543" pos="2513.229701" lane="e_0"/>
        <vehicle id="f1.8" speed="11.503701" pos="2430.944650" lane="e_0"/>
        <vehicle id="f1.9" speed="11.415770" pos="2287.425321" lane="e_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="f1.0" speed="12.177539" pos="2923.820829" lane="e_0"/>
        <vehicle id="f1.1" speed="13.195109" pos="2901.477115" lane="e_0"/>
        <vehicle id="f1.10" speed="11.733249" pos="2278.525829" lane="e_0"/>
        <vehicle id="f1.11" speed="10.586111" pos="2257.071394" lane="e_0"/>
        <vehicle id="f1.12" speed="11.311907" pos="2117.952637" lane="e_0"/>
        <vehicle id="f1.13" speed="10.041483" pos="2096.622502" lane="e_0"/>
        <vehicle id="f1.2" speed="11.716406" pos="2878.332015" lane="e_0"/>
        <vehicle id="f1.3" speed="11.268930" pos="2608.484366" lane="e_0"/>
        <vehicle id="f1.4" speed="11.678627" pos="2587.753051" lane="e_0"/>
        <vehicle id="f1.5" speed="10.849809" pos="2566.647808" lane="e_0"/>
        <vehicle id="f1.6" speed="11.163664" pos="2545.847751" lane="e_0"/>
        <vehicle id="f1.7" speed="11.830688" pos="2525.060390" lane="e_0"/>
        <vehicle id="f1.8" speed="12.234223" pos="2443.178873" lane="e_0"/>
        <vehicle id="f1.9" speed="10.666550" pos="2298.091870" lane="e_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="f1.0" speed="12.330170" pos="2936.150999" lane="e_0"/>
        <vehicle id="f1.1" speed="12.973266" pos="2914.450381" lane="e_0"/>
        <vehicle id="f1.10" speed="9.917947" pos="2288.443776" lane="e_0"/>
        <vehicle id="f1.11" speed="11.850373" pos="2268.921767" lane="e_0"/>
        <vehicle id="f1.12" speed="10.864630" pos="2128.817267" lane="e_0"/>
        <vehicle id="f1.13" speed="11.898057" pos="2108.520559" lane="e_0"/>
        <vehicle id="f1.2" speed="12.716140" pos="2891.048154" lane="e_0"/>
        <vehicle id="f1.3" speed="10.998810" pos="2619.483176" lane="e_0"/>
        <vehicle id="f1.4" speed="11.606198" pos="2599.359249" lane="e_0"/>
        <vehicle id="f1.5" speed="11.469398" pos="2578.117206" lane="e_0"/>
        <vehicle id="f1.6" speed="10.461080" pos="2556.308831" lane="e_0"/>
        <vehicle id="f1.7" speed="11.377133" pos="2536.437522" lane="e_0"/>
        <vehicle id="f1.8" speed="12.179577" pos="2455.358450" lane="e_0"/>
        <vehicle id="f1.9" speed="11.479361" pos="2309.571231" lane="e_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="f1.0" speed="13.040040" pos="2949.191039" lane="e_0"/>
        <vehicle id="f1.1" speed="12.737088" pos="2927.187469" lane="e_0"/>
        <vehicle id="f1.10" speed="11.151125" pos="2299.594901" lane="e_0"/>
        <vehicle id="f1.11" speed="9.927029" pos="2278.848796" lane="e_0"/>
        <vehicle id="f1.12" speed="10.620829" pos="2139.438096" lane="e_0"/>
        <vehicle id="f1.13" speed="10.753110" pos="2119.273670" lane="e_0"/>
        <vehicle id="f1.2" speed="13.205307" pos="2904.253461" lane="e_0"/>
        <vehicle id="f1.3" speed="11.437311" pos="2630.920487" lane="e_0"/>
        <vehicle id="f1.4" speed="11.206373" pos="2610.565622" lane="e_0"/>
        <vehicle id="f1.5" speed="11.637803" pos="2589.755009" lane="e_0"/>
        <vehicle id="f1.6" speed="12.045056" pos="2568.353887" lane="e_0"/>
        <vehicle id="f1.7" speed="10.226365" pos="2546.663887" lane="e_0"/>
        <vehicle id="f1.8" speed="11.858448" pos="2467.216898" lane="e_0"/>
        <vehicle id="f1.9" speed="10.527173" pos="2320.098404" lane="e_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="f1.0" speed="12.767187" pos="2961.958226" lane="e_0"/>
        <vehicle id="f1.1" speed="13.404148" pos="2940.591617" lane="e_0"/>
        <vehicle id="f1.10" speed="11.193831" pos="2310.788732" lane="e_0"/>
        <vehicle id="f1.11" speed="11.169893" pos="2290.018689" lane="e_0"/>
        <vehicle id="f1.12" speed="11.086245" pos="2150.524341" lane="e_0"/>
        <vehicle id="f1.13" speed="11.141505" pos="2130.415175" lane="e_0"/>
        <vehicle id="f1.2" speed="12.808362" pos="2917.061823" lane="e_0"/>
        <vehicle id="f1.3" speed="11.306941" pos="2642.227429" lane="e_0"/>
        <vehicle id="f1.4" speed="10.978500" pos="2621.544121" lane="e_0"/>
        <vehicle id="f1.5" speed="11.387576" pos="2601.142585" lane="e_0"/>
        <vehicle id="f1.6" speed="12.037498" pos="2580.391385" lane="e_0"/>
        <vehicle id="f1.7" speed="11.489961" pos="2558.153848" lane="e_0"/>
        <vehicle id="f1.8" speed="11.720311" pos="2478.937210" lane="e_0"/>
        <vehicle id="f1.9" speed="10.665535" pos="2330.763939" lane="e_0"/>
    </timestep>
    <timestep time="240.000">
        <vehicle id="f1.0" speed="12.286434" pos="2974.244660" lane="e_0"/>
        <vehicle id="f1.1" speed="12.016087" pos="2952.607704" lane="e_0"/>
        <vehicle id="f1.10" speed="10.530920" pos="2321.319652" lane="e_0"/>
        <vehicle id="f1.11" speed="11.644772" pos="2301.663461" lane="e_0"/>
        <vehicle id="f1.12" speed="10.988207" pos="2161.512548" lane="e_0"/>
        <vehicle id="f1.13" speed="10.400473" pos="2140.815649" lane="e_0"/>
        <vehicle id="f1.2" speed="13.848403" pos="2930.910226" lane="e_0"/>
        <vehicle id="f1.3" speed="11.200153" pos="2653.427581" lane="e_0"/>
        <vehicle id="f1.4" speed="11.249351" pos="2632.793472" lane="e_0"/>
        <vehicle id="f1.5" speed="11.379218" pos="2612.521803" lane="e_0"/>
        <vehicle id="f1.6" speed="11.086691" pos="2591.478075" lane="e_0"/>
        <vehicle id="f1.7" speed="12.553316" pos="2570.707164" lane="e_0"/>
        <vehicle id="f1.8" speed="12.118985" pos="2491.056195" lane="e_0"/>
        <vehicle id="f1.9" speed="10.704232" pos="2341.468171" lane="e_0"/>
    </timestep>
    <timestep time="241.000">
        <vehicle id="f1.0" speed="11.920082" pos="2986.164742" lane="e_0"/>
        <vehicle id="f1.1" speed="12.351055" pos="2964.958760" lane="e_0"/>
        <vehicle id="f1.10" speed="10.528897" pos="2331.848549" lane="e_0"/>
        <vehicle id="f1.11" speed="10.926348" pos="2312.589809" lane="e_0"/>
        <vehicle id="f1.12" speed="10.084915" pos="2171.597463" lane="e_0"/>
        <vehicle id="f1.13" speed="11.720745" pos="2152.536394" lane="e_0"/>
        <vehicle id="f1.2" speed="12.114275" pos="2943.024501" lane="e_0"/>
        <vehicle id="f1.3" speed="12.126717" pos="2665.554298" lane="e_0"/>
        <vehicle id="f1.4" speed="10.796681" pos="2643.590153" lane="e_0"/>
        <vehicle id="f1.5" speed="10.695984" pos="2623.217787" lane="e_0"/>
        <vehicle id="f1.6" speed="11.385093" pos="2602.863169" lane="e_0"/>
        <vehicle id="f1.7" speed="11.328868" pos="2582.036032" lane="e_0"/>
        <vehicle id="f1.8" speed="12.201489" pos="2503.257683" lane="e_0"/>
        <vehicle id="f1.9" speed="11.051212" pos="2352.519383" lane="e_0"/>
    </timestep>
    <timestep time="242.000">
        <vehicle id="f1.0" speed="12.389792" pos="2998.554533" lane="e_0"/>
        <vehicle id="f1.1" speed="11.685668" pos="2976.644428" lane="e_0"/>
        <vehicle id="f1.10" speed="10.963144" pos="2342.811693" lane="e_0"/>
        <vehicle id="f1.11" speed="10.711306" pos="2323.301115" lane="e_0"/>
        <vehicle id="f1.12" speed="10.787402" pos="2182.384865" lane="e_0"/>
        <vehicle id="f1.13" speed="10.107628" pos="2162.644023" lane="e_0"/>
        <vehicle id="f1.2" speed="11.980178" pos="2955.004678" lane="e_0"/>
        <vehicle id="f1.3" speed="11.570140" pos="2677.124439" lane="e_0"/>
        <vehicle id="f1.4" speed="11.756058" pos="2655.346212" lane="e_0"/>
        <vehicle id="f1.5" speed="10.716643" pos="2633.934430" lane="e_0"/>
        <vehicle id="f1.6" speed="11.118692" pos="2613.981860" lane="e_0"/>
        <vehicle id="f1.7" speed="11.000241" pos="2593.036273" lane="e_0"/>
        <vehicle id="f1.8" speed="11.982267" pos="2515.239950" lane="e_0"/>
        <vehicle id="f1.9" speed="10.895073" pos="2363.414456" lane="e_0"/>
    </timestep>
    <timestep time="243.000">
        <vehicle id="f1.1" speed="11.885238" pos="2988.529666" lane="e_0"/>
        <vehicle id="f1.10" speed="11.273389" pos="2354.085082" lane="e_0"/>
        <vehicle id="f1.11" speed="10.360410" pos="2333.661525" lane="e_0"/>
        <vehicle id="f1.12" speed="10.252340" pos="2192.637205" lane="e_0"/>
        <vehicle id="f1.13" speed="10.165022" pos="2172.809045" lane="e_0"/>
        <vehicle id="f1.2" speed="11.333332" pos="2966.338010" lane="e_0"/>
        <vehicle id="f1.3" speed="11.238940" pos="2688.363379" lane="e_0"/>
        <vehicle id="f1.4" speed="12.013055" pos="2667.359266" lane="e_0"/>
        <vehicle id="f1.5" speed="11.750671" pos="2645.685101" lane="e_0"/>
        <vehicle id="f1.6" speed="10.987020" pos="2624.968880" lane="e_0"/>
        <vehicle id="f1.7" speed="11.561652" pos="2604.597925" lane="e_0"/>
        <vehicle id="f1.8" speed="11.243242" pos="2526.483192" lane="e_0"/>
        <vehicle id="f1.9" speed="11.342982" pos="2374.757438" lane="e_0"/>
    </timestep>
    <timestep time="244.000">
        <vehicle id="f1.10" speed="11.401312" pos="2365.486394" lane="e_0"/>
        <vehicle id="f1.11" speed="11.060520" pos="2344.722045" lane="e_0"/>
        <vehicle id="f1.12" speed="11.122860" pos="2203.760065" lane="e_0"/>
        <vehicle id="f1.13" speed="10.725529" pos="2183.534573" lane="e_0"/>
        <vehicle id="f1.2" speed="11.947525" pos="2978.285535" lane="e_0"/>
        <vehicle id="f1.3" speed="11.372053" pos="2699.735432" lane="e_0"/>
        <vehicle id="f1.4" speed="10.941275" pos="2678.300541" lane="e_0"/>
        <vehicle id="f1.5" speed="12.608896" pos="2658.293997" lane="e_0"/>
        <vehicle id="f1.6" speed="11.242201" pos="2636.211082" lane="e_0"/>
        <vehicle id="f1.7" speed="10.803648" pos="2615.401573" lane="e_0"/>
        <vehicle id="f1.8" speed="12.063310" pos="2538.546502" lane="e_0"/>
        <vehicle id="f1.9" speed="11.148363" pos="2385.905801" lane="e_0"/>
    </timestep>
    <timestep time="245.000">
        <vehicle id="f1.10" speed="11.506398" pos="2376.992792" lane="e_0"/>
        <vehicle id="f1.11" speed="11.991261" pos="2356.713306" lane="e_0"/>
        <vehicle id="f1.12" speed="10.915786" pos="2214.675851" lane="e_0"/>
        <vehicle id="f1.13" speed="10.822174" pos="2194.356748" lane="e_0"/>
        <vehicle id="f1.2" speed="14.241719" pos="2992.527254" lane="e_0"/>
        <vehicle id="f1.3" speed="11.281932" pos="2711.017364" lane="e_0"/>
        <vehicle id="f1.4" speed="11.095961" pos="2689.396503" lane="e_0"/>
        <vehicle id="f1.5" speed="10.341062" pos="2668.635059" lane="e_0"/>
        <vehicle id="f1.6" speed="12.651809" pos="2648.862891" lane="e_0"/>
        <vehicle id="f1.7" speed="11.649209" pos="2627.050781" lane="e_0"/>
        <vehicle id="f1.8" speed="11.561959" pos="2550.108461" lane="e_0"/>
        <vehicle id="f1.9" speed="11.611232" pos="2397.517034" lane="e_0"/>
    </timestep>
    <timestep time="246.000">
        <vehicle id="f1.10" speed="11.260282" pos="2388.253074" lane="e_0"/>
        <vehicle id="f1.11" speed="11.157608" pos="2367.870914" lane="e_0"/>
        <vehicle id="f1.12" speed="11.245748" pos="2225.921599" lane="e_0"/>
        <vehicle id="f1.13" speed="10.904095" pos="2205.260842" lane="e_0"/>
        <vehicle id="f1.3" speed="11.450646" pos="2722.468010" lane="e_0"/>
        <vehicle id="f1.4" speed="11.959866" pos="2701.356369" lane="e_0"/>
        <vehicle id="f1.5" speed="11.106749" pos="2679.741808" lane="e_0"/>
        <vehicle id="f1.6" speed="10.155082" pos="2659.017973" lane="e_0"/>
        <vehicle id="f1.7" speed="12.903378" pos="2639.954160" lane="e_0"/>
        <vehicle id="f1.8" speed="11.923976" pos="2562.032437" lane="e_0"/>
        <vehicle id="f1.9" speed="11.227483" pos="2408.744517" lane="e_0"/>
    </timestep>
    <timestep time="247.000">
        <vehicle id="f1.10" speed="11.289522" pos="2399.542596" lane="e_0"/>
        <vehicle id="f1.11" speed="11.225042" pos="2379.095956" lane="e_0"/>
        <vehicle id="f1.12" speed="10.765079" pos="2236.686678" lane="e_0"/>
        <vehicle id="f1.13" speed="11.304223" pos="2216.565065" lane="e_0"/>
        <vehicle id="f1.3" speed="12.055561" pos="2734.523571" lane="e_0"/>
        <vehicle id="f1.4" speed="10.886523" pos="2712.242892" lane="e_0"/>
        <vehicle id="f1.5" speed="12.320862" pos="2692.062670" lane="e_0"/>
        <vehicle id="f1.6" speed="11.634739" pos="2670.652712" lane="e_0"/>
        <vehicle id="f1.7" speed="9.848164" pos="2649.802324" lane="e_0"/>
        <vehicle id="f1.8" speed="11.354237" pos="2573.386674" lane="e_0"/>
        <vehicle id="f1.9" speed="10.857067" pos="2419.601584" lane="e_0"/>
    </timestep>
    <timestep time="248.000">
        <vehicle id="f1.10" speed="10.359722" pos="2409.902318" lane="e_0"/>
        <vehicle id="f1.11" speed="11.706219" pos="2390.802175" lane="e_0"/>
        <vehicle id="f1.12" speed="10.537554" pos="2247.224232" lane="e_0"/>
        <vehicle id="f1.13" speed="10.441950" pos="2227.007015" lane="e_0"/>
        <vehicle id="f1.3" speed="11.306991" pos="2745.830562" lane="e_0"/>
        <vehicle id="f1.4" speed="11.992496" pos="2724.235388" lane="e_0"/>
        <vehicle id="f1.5" speed="10.583922" pos="2702.646592" lane="e_0"/>
        <vehicle id="f1.6" speed="12.829660" pos="2683.482372" lane="e_0"/>
        <vehicle id="f1.7" speed="10.917656" pos="2660.719980" lane="e_0"/>
        <vehicle id="f1.8" speed="11.814508" pos="2585.201182" lane="e_0"/>
        <vehicle id="f1.9" speed="11.568748" pos="2431.170333" lane="e_0"/>
    </timestep>
    <timestep time="249.000">
        <vehicle id="f1.10" speed="12.190148" pos="2422.092466" lane="e_0"/>
        <vehicle id="f1.11" speed="9.933985" pos="2400.736160" lane="e_0"/>
        <vehicle id="f1.12" speed="10.159291" pos="2257.383523" lane="e_0"/>
        <vehicle id="f1.13" speed="10.489299" pos="2237.496314" lane="e_0"/>
        <vehicle id="f1.3" speed="11.801473" pos="2757.632035" lane="e_0"/>
        <vehicle id="f1.4" speed="11.484149" pos="2735.719537" lane="e_0"/>
        <vehicle id="f1.5" speed="11.513747" pos="2714.160339" lane="e_0"/>
        <vehicle id="f1.6" speed="10.587279" pos="2694.069652" lane="e_0"/>
        <vehicle id="f1.7" speed="12.513247" pos="2673.233227" lane="e_0"/>
        <vehicle id="f1.8" speed="12.154680" pos="2597.355862" lane="e_0"/>
        <vehicle id="f1.9" speed="11.391297" pos="2442.561629" lane="e_0"/>
    </timestep>
    <timestep time="250.000">
        <vehicle id="f1.10" speed="11.114617" pos="2433.207082" lane="e_0"/>
        <vehicle id="f1.11" speed="12.443734" pos="2413.179895" lane="e_0"/>
        <vehicle id="f1.12" speed="10.746606" pos="2268.130129" lane="e_0"/>
        <vehicle id="f1.13" speed="10.226819" pos="2247.723133" lane="e_0"/>
        <vehicle id="f1.3" speed="11.990440" pos="2769.622475" lane="e_0"/>
        <vehicle id="f1.4" speed="12.149937" pos="2747.869474" lane="e_0"/>
        <vehicle id="f1.5" speed="11.921782" pos="2726.082122" lane="e_0"/>
        <vehicle id="f1.6" speed="11.395351" pos="2705.465003" lane="e_0"/>
        <vehicle id="f1.7" speed="11.208674" pos="2684.441901" lane="e_0"/>
        <vehicle id="f1.8" speed="11.811296" pos="2609.167158" lane="e_0"/>
        <vehicle id="f1.9" speed="11.274166" pos="2453.835795" lane="e_0"/>
    </timestep>
    <timestep time="251.000">
        <vehicle id="f1.10" speed="11.189999" pos="2444.397082" lane="e_0"/>
        <vehicle id="f1.11" speed="11.232649" pos="2424.412543" lane="e_0"/>
        <vehicle id="f1.12" speed="10.177636" pos="2278.307765" lane="e_0"/>
        <vehicle id="f1.13" speed="10.695747" pos="2258.418880" lane="e_0"/>
        <vehicle id="f1.3" speed="11.158446" pos="2780.780921" lane="e_0"/>
        <vehicle id="f1.4" speed="12.656398" pos="2760.525872" lane="e_0"/>
        <vehicle id="f1.5" speed="11.991592" pos="2738.073713" lane="e_0"/>
        <vehicle id="f1.6" speed="11.279431" pos="2716.744434" lane="e_0"/>
        <vehicle id="f1.7" speed="12.013357" pos="2696.455258" lane="e_0"/>
        <vehicle id="f1.8" speed="11.954099" pos="2621.121258" lane="e_0"/>
        <vehicle id="f1.9" speed="10.903442" pos="2464.739238" lane="e_0"/>
    </timestep>
    <timestep time="252.000">
        <vehicle id="f1.10" speed="11.301924" pos="2455.699006" lane="e_0"/>
        <vehicle id="f1.11" speed="10.750846" pos="2435.163389" lane="e_0"/>
        <vehicle id="f1.12" speed="11.253698" pos="2289.561464" lane="e_0"/>
        <vehicle id="f1.13" speed="9.622005" pos="2268.040885" lane="e_0"/>
        <vehicle id="f1.3" speed="11.393727" pos="2792.174648" lane="e_0"/>
        <vehicle id="f1.4" speed="10.806142" pos="2771.332014" lane="e_0"/>
        <vehicle id="f1.5" speed="12.728473" pos="2750.802186" lane="e_0"/>
        <vehicle id="f1.6" speed="12.303743" pos="2729.048177" lane="e_0"/>
        <vehicle id="f1.7" speed="11.360712" pos="2707.815970" lane="e_0"/>
        <vehicle id="f1.8" speed="11.664009" pos="2632.785266" lane="e_0"/>
        <vehicle id="f1.9" speed="11.302759" pos="2476.041996" lane="e_0"/>
    </timestep>
    <timestep time="253.000">
        <vehicle id="f1.10" speed="11.211068" pos="2466.910075" lane="e_0"/>
        <vehicle id="f1.11" speed="11.445848" pos="2446.609238" lane="e_0"/>
        <vehicle id="f1.12" speed="11.243554" pos="2300.805018" lane="e_0"/>
        <vehicle id="f1.13" speed="11.421041" pos="2279.461926" lane="e_0"/>
        <vehicle id="f1.3" speed="11.747849" pos="2803.922497" lane="e_0"/>
        <vehicle id="f1.4" speed="11.182639" pos="2782.514653" lane="e_0"/>
        <vehicle id="f1.5" speed="11.075210" pos="2761.877396" lane="e_0"/>
        <vehicle id="f1.6" speed="12.511533" pos="2741.559710" lane="e_0"/>
        <vehicle id="f1.7" speed="11.485440" pos="2719.301410" lane="e_0"/>
        <vehicle id="f1.8" speed="11.308079" pos="2644.093346" lane="e_0"/>
        <vehicle id="f1.9" speed="11.155403" pos="2487.197399" lane="e_0"/>
    </timestep>
    <timestep time="254.000">
        <vehicle id="f1.10" speed="10.717754" pos="2477.627829" lane="e_0"/>
        <vehicle id="f1.11" speed="11.479444" pos="2458.088682" lane="e_0"/>
        <vehicle id="f1.12" speed="11.100118" pos="2311.905135" lane="e_0"/>
        <vehicle id="f1.13" speed="11.413157" pos="2290.875083" lane="e_0"/>
        <vehicle id="f1.3" speed="11.508882" pos="2815.431379" lane="e_0"/>
        <vehicle id="f1.4" speed="12.352116" pos="2794.866769" lane="e_0"/>
        <vehicle id="f1.5" speed="10.588932" pos="2772.466328" lane="e_0"/>
        <vehicle id="f1.6" speed="10.405536" pos="2751.965246" lane="e_0"/>
        <vehicle id="f1.7" speed="13.032228" pos="2732.333638" lane="e_0"/>
        <vehicle id="f1.8" speed="11.432477" pos="2655.525823" lane="e_0"/>
        <vehicle id="f1.9" speed="10.838655" pos="2498.036054" lane="e_0"/>
    </timestep>
    <timestep time="255.000">
        <vehicle id="f1.10" speed="11.076335" pos="2488.704164" lane="e_0"/>
        <vehicle id="f1.11" speed="10.766776" pos="2468.855458" lane="e_0"/>
        <vehicle id="f1.12" speed="10.457354" pos="2322.362489" lane="e_0"/>
        <vehicle id="f1.13" speed="10.634155" pos="2301.509238" lane="e_0"/>
        <vehicle id="f1.3" speed="11.707547" pos="2827.138926" lane="e_0"/>
        <vehicle id="f1.4" speed="11.901445" pos="2806.768214" lane="e_0"/>
        <vehicle id="f1.5" speed="12.639436" pos="2785.105764" lane="e_0"/>
        <vehicle id="f1.6" speed="10.807166" pos="2762.772413" lane="e_0"/>
        <vehicle id="f1.7" speed="9.912212" pos="2742.245850" lane="e_0"/>
        <vehicle id="f1.8" speed="11.274913" pos="2666.800735" lane="e_0"/>
        <vehicle id="f1.9" speed="11.734053" pos="2509.770107" lane="e_0"/>
    </timestep>
    <timestep time="256.000">
        <vehicle id="f1.10" speed="11.077936" pos="2499.782100" lane="e_0"/>
        <vehicle id="f1.11" speed="11.301985" pos="2480.157442" lane="e_0"/>
        <vehicle id="f1.12" speed="11.295705" pos="2333.658194" lane="e_0"/>
        <vehicle id="f1.13" speed="10.132091" pos="2311.641329" lane="e_0"/>
        <vehicle id="f1.3" speed="11.205783" pos="2838.344709" lane="e_0"/>
        <vehicle id="f1.4" speed="11.477583" pos="2818.245797" lane="e_0"/>
        <vehicle id="f1.5" speed="11.449449" pos="2796.555213" lane="e_0"/>
        <vehicle id="f1.6" speed="12.873124" pos="2775.645536" lane="e_0"/>
        <vehicle id="f1.7" speed="11.241597" pos="2753.487447" lane="e_0"/>
        <vehicle id="f1.8" speed="12.102147" pos="2678.902883" lane="e_0"/>
        <vehicle id="f1.9" speed="11.216550" pos="2520.986657" lane="e_0"/>
    </timestep>
    <timestep time="257.000">
        <vehicle id="f1.10" speed="11.368307" pos="2511.150407" lane="e_0"/>
        <vehicle id="f1.11" speed="11.305702" pos="2491.463144" lane="e_0"/>
        <vehicle id="f1.12" speed="10.511078" pos="2344.169272" lane="e_0"/>
        <vehicle id="f1.13" speed="12.034930" pos="2323.676259" lane="e_0"/>
        <vehicle id="f1.3" speed="11.281534" pos="2849.626243" lane="e_0"/>
        <vehicle id="f1.4" speed="10.464725" pos="2828.710522" lane="e_0"/>
        <vehicle id="f1.5" speed="11.382403" pos="2807.937617" lane="e_0"/>
        <vehicle id="f1.6" speed="11.400581" pos="2787.046117" lane="e_0"/>
        <vehicle id="f1.7" speed="13.151025" pos="2766.638472" lane="e_0"/>
        <vehicle id="f1.8" speed="11.163282" pos="2690.066164" lane="e_0"/>
        <vehicle id="f1.9" speed="10.862635" pos="2531.849292" lane="e_0"/>
    </timestep>
    <timestep time="258.000">
        <vehicle id="f1.10" speed="10.982162" pos="2522.132569" lane="e_0"/>
        <vehicle id="f1.11" speed="10.624323" pos="2502.087467" lane="e_0"/>
        <vehicle id="f1.12" speed="11.114644" pos="2355.283915" lane="e_0"/>
        <vehicle id="f1.13" speed="10.416688" pos="2334.092947" lane="e_0"/>
        <vehicle id="f1.3" speed="12.124006" pos="2861.750249" lane="e_0"/>
        <vehicle id="f1.4" speed="10.968324" pos="2839.678845" lane="e_0"/>
        <vehicle id="f1.5" speed="10.418600" pos="2818.356217" lane="e_0"/>
        <vehicle id="f1.6" speed="10.927676" pos="2797.973794" lane="e_0"/>
        <vehicle id="f1.7" speed="11.736575" pos="2778.375047" lane="e_0"/>
        <vehicle id="f1.8" speed="11.466893" pos="2701.533057" lane="e_0"/>
        <vehicle id="f1.9" speed="10.661773" pos="2542.511065" lane="e_0"/>
    </timestep>
    <timestep time="259.000">
        <vehicle id="f1.10" speed="10.932170" pos="2533.064739" lane="e_0"/>
        <vehicle id="f1.11" speed="11.007626" pos="2513.095093" lane="e_0"/>
        <vehicle id="f1.12" speed="11.207803" pos="2366.491719" lane="e_0"/>
        <vehicle id="f1.13" speed="11.522867" pos="2345.615814" lane="e_0"/>
        <vehicle id="f1.3" speed="12.157826" pos="2873.908075" lane="e_0"/>
        <vehicle id="f1.4" speed="12.887360" pos="2852.566205" lane="e_0"/>
        <vehicle id="f1.5" speed="11.766482" pos="2830.122698" lane="e_0"/>
        <vehicle id="f1.6" speed="10.845474" pos="2808.819268" lane="e_0"/>
        <vehicle id="f1.7" speed="11.022135" pos="2789.397182" lane="e_0"/>
        <vehicle id="f1.8" speed="11.915879" pos="2713.448936" lane="e_0"/>
        <vehicle id="f1.9" speed="11.291484" pos="2553.802550" lane="e_0"/>
    </timestep>
    <timestep time="260.000">
        <vehicle id="f1.10" speed="11.576312" pos="2544.641051" lane="e_0"/>
        <vehicle id="f1.11" speed="10.862966" pos="2523.958059" lane="e_0"/>
        <vehicle id="f1.12" speed="10.096636" pos="2376.588355" lane="e_0"/>
        <vehicle id="f1.13" speed="11.149398" pos="2356.765212" lane="e_0"/>
        <vehicle id="f1.3" speed="11.021823" pos="2884.929898" lane="e_0"/>
        <vehicle id="f1.4" speed="12.408069" pos="2864.974274" lane="e_0"/>
        <vehicle id="f1.5" speed="12.834364" pos="2842.957062" lane="e_0"/>
        <vehicle id="f1.6" speed="11.782490" pos="2820.601758" lane="e_0"/>
        <vehicle id="f1.7" speed="10.806830" pos="2800.204012" lane="e_0"/>
        <vehicle id="f1.8" speed="11.185053" pos="2724.633989" lane="e_0"/>
        <vehicle id="f1.9" speed="11.219585" pos="2565.022135" lane="e_0"/>
    </timestep>
    <timestep time="261.000">
        <vehicle id="f1.10" speed="10.483279" pos="2555.124330" lane="e_0"/>
        <vehicle id="f1.11" speed="11.374991" pos="2535.333049" lane="e_0"/>
        <vehicle id="f1.12" speed="10.214887" pos="2386.803241" lane="e_0"/>
        <vehicle id="f1.13" speed="10.330116" pos="2367.095328" lane="e_0"/>
        <vehicle id="f1.3" speed="11.104530" pos="2896.034428" lane="e_0"/>
        <vehicle id="f1.4" speed="10.829040" pos="2875.803314" lane="e_0"/>
        <vehicle id="f1.5" speed="12.900490" pos="2855.857552" lane="e_0"/>
        <vehicle id="f1.6" speed="12.310548" pos="2832.912306" lane="e_0"/>
        <vehicle id="f1.7" speed="11.131749" pos="2811.335762" lane="e_0"/>
        <vehicle id="f1.8" speed="11.611872" pos="2736.245861" lane="e_0"/>
        <vehicle id="f1.9" speed="10.988697" pos="2576.010832" lane="e_0"/>
    </timestep>
    <timestep time="262.000">
        <vehicle id="f1.10" speed="10.971297" pos="2566.095627" lane="e_0"/>
        <vehicle id="f1.11" speed="10.590803" pos="2545.923852" lane="e_0"/>
        <vehicle id="f1.12" speed="10.445144" pos="2397.248385" lane="e_0"/>
        <vehicle id="f1.13" speed="9.737529" pos="2376.832857" lane="e_0"/>
        <vehicle id="f1.3" speed="11.968804" pos="2908.003233" lane="e_0"/>
        <vehicle id="f1.4" speed="10.994893" pos="2886.798207" lane="e_0"/>
        <vehicle id="f1.5" speed="10.157840" pos="2866.015392" lane="e_0"/>
        <vehicle id="f1.6" speed="13.169974" pos="2846.082280" lane="e_0"/>
        <vehicle id="f1.7" speed="12.747604" pos="2824.083365" lane="e_0"/>
        <vehicle id="f1.8" speed="11.556273" pos="2747.802134" lane="e_0"/>
        <vehicle id="f1.9" speed="10.672976" pos="2586.683808" lane="e_0"/>
    </timestep>
    <timestep time="263.000">
        <vehicle id="f1.10" speed="11.081628" pos="2577.177256" lane="e_0"/>
        <vehicle id="f1.11" speed="10.473434" pos="2556.397286" lane="e_0"/>
        <vehicle id="f1.12" speed="11.216544" pos="2408.464929" lane="e_0"/>
        <vehicle id="f1.13" speed="10.848986" pos="2387.681843" lane="e_0"/>
        <vehicle id="f1.3" speed="11.547642" pos="2919.550875" lane="e_0"/>
        <vehicle id="f1.4" speed="11.418738" pos="2898.216945" lane="e_0"/>
        <vehicle id="f1.5" speed="10.819351" pos="2876.834743" lane="e_0"/>
        <vehicle id="f1.6" speed="9.868228" pos="2855.950508" lane="e_0"/>
        <vehicle id="f1.7" speed="13.400804" pos="2837.484170" lane="e_0"/>
        <vehicle id="f1.8" speed="11.230885" pos="2759.033019" lane="e_0"/>
        <vehicle id="f1.9" speed="11.460084" pos="2598.143892" lane="e_0"/>
    </timestep>
    <timestep time="264.000">
        <vehicle id="f1.10" speed="10.884082" pos="2588.061337" lane="e_0"/>
        <vehicle id="f1.11" speed="10.545782" pos="2566.943068" lane="e_0"/>
        <vehicle id="f1.12" speed="10.576785" pos="2419.041714" lane="e_0"/>
        <vehicle id="f1.13" speed="11.071794" pos="2398.753637" lane="e_0"/>
        <vehicle id="f1.3" speed="11.715994" pos="2931.266869" lane="e_0"/>
        <vehicle id="f1.4" speed="12.279643" pos="2910.496588" lane="e_0"/>
        <vehicle id="f1.5" speed="12.013977" pos="2888.848721" lane="e_0"/>
        <vehicle id="f1.6" speed="11.474051" pos="2867.424559" lane="e_0"/>
        <vehicle id="f1.7" speed="9.330495" pos="2846.814665" lane="e_0"/>
        <vehicle id="f1.8" speed="11.967226" pos="2771.000245" lane="e_0"/>
        <vehicle id="f1.9" speed="11.285731" pos="2609.429623" lane="e_0"/>
    </timestep>
    <timestep time="265.000">
        <vehicle id="f1.10" speed="10.946665" pos="2599.008002" lane="e_0"/>
        <vehicle id="f1.11" speed="11.006862" pos="2577.949930" lane="e_0"/>
        <vehicle id="f1.12" speed="10.688559" pos="2429.730273" lane="e_0"/>
        <vehicle id="f1.13" speed="11.132592" pos="2409.886229" lane="e_0"/>
        <vehicle id="f1.3" speed="11.027318" pos="2942.294187" lane="e_0"/>
        <vehicle id="f1.4" speed="11.164531" pos="2921.661119" lane="e_0"/>
        <vehicle id="f1.5" speed="12.154339" pos="2901.003059" lane="e_0"/>
        <vehicle id="f1.6" speed="12.478090" pos="2879.902649" lane="e_0"/>
        <vehicle id="f1.7" speed="11.307334" pos="2858.121999" lane="e_0"/>
        <vehicle id="f1.8" speed="11.137306" pos="2782.137552" lane="e_0"/>
        <vehicle id="f1.9" speed="11.327815" pos="2620.757438" lane="e_0"/>
    </timestep>
    <timestep time="266.000">
        <vehicle id="f1.10" speed="11.062719" pos="2610.070721" lane="e_0"/>
        <vehicle id="f1.11" speed="11.298539" pos="2589.248469" lane="e_0"/>
        <vehicle id="f1.12" speed="10.248978" pos="2439.979251" lane="e_0"/>
        <vehicle id="f1.13" speed="11.049767" pos="2420.935996" lane="e_0"/>
        <vehicle id="f1.3" speed="11.451739" pos="2953.745926" lane="e_0"/>
        <vehicle id="f1.4" speed="10.561161" pos="2932.222280" lane="e_0"/>
        <vehicle id="f1.5" speed="10.834455" pos="2911.837514" lane="e_0"/>
        <vehicle id="f1.6" speed="11.557897" pos="2891.460546" lane="e_0"/>
        <vehicle id="f1.7" speed="12.851320" pos="2870.973318" lane="e_0"/>
        <vehicle id="f1.8" speed="11.845134" pos="2793.982686" lane="e_0"/>
        <vehicle id="f1.9" speed="11.082325" pos="2631.839764" lane="e_0"/>
    </timestep>
    <timestep time="267.000">
        <vehicle id="f1.10" speed="11.968515" pos="2622.039236" lane="e_0"/>
        <vehicle id="f1.11" speed="11.513246" pos="2600.761715" lane="e_0"/>
        <vehicle id="f1.12" speed="10.069689" pos="2450.048940" lane="e_0"/>
        <vehicle id="f1.13" speed="10.576115" pos="2431.512111" lane="e_0"/>
        <vehicle id="f1.3" speed="11.373669" pos="2965.119595" lane="e_0"/>
        <vehicle id="f1.4" speed="11.830913" pos="2944.053194" lane="e_0"/>
        <vehicle id="f1.5" speed="11.177072" pos="2923.014587" lane="e_0"/>
        <vehicle id="f1.6" speed="11.426335" pos="2902.886881" lane="e_0"/>
        <vehicle id="f1.7" speed="11.412303" pos="2882.385622" lane="e_0"/>
        <vehicle id="f1.8" speed="12.224370" pos="2806.207055" lane="e_0"/>
        <vehicle id="f1.9" speed="11.077721" pos="2642.917485" lane="e_0"/>
    </timestep>
    <timestep time="268.000">
        <vehicle id="f1.10" speed="10.626847" pos="2632.666082" lane="e_0"/>
        <vehicle id="f1.11" speed="11.913199" pos="2612.674914" lane="e_0"/>
        <vehicle id="f1.12" speed="10.182802" pos="2460.231742" lane="e_0"/>
        <vehicle id="f1.13" speed="9.820371" pos="2441.332482" lane="e_0"/>
        <vehicle id="f1.3" speed="11.525480" pos="2976.645075" lane="e_0"/>
        <vehicle id="f1.4" speed="11.094506" pos="2955.147700" lane="e_0"/>
        <vehicle id="f1.5" speed="11.144242" pos="2934.158829" lane="e_0"/>
        <vehicle id="f1.6" speed="11.501638" pos="2914.388519" lane="e_0"/>
        <vehicle id="f1.7" speed="11.388730" pos="2893.774351" lane="e_0"/>
        <vehicle id="f1.8" speed="11.485347" pos="2817.692402" lane="e_0"/>
        <vehicle id="f1.9" speed="11.330300" pos="2654.247785" lane="e_0"/>
    </timestep>
    <timestep time="269.000">
        <vehicle id="f1.10" speed="11.441637" pos="2644.107719" lane="e_0"/>
        <vehicle id="f1.11" speed="10.464635" pos="2623.139549" lane="e_0"/>
        <vehicle id="f1.12" speed="10.476478" pos="2470.708220" lane="e_0"/>
        <vehicle id="f1.13" speed="10.113717" pos="2451.446199" lane="e_0"/>
        <vehicle id="f1.3" speed="11.878790" pos="2988.523864" lane="e_0"/>
        <vehicle id="f1.4" speed="12.211747" pos="2967.359447" lane="e_0"/>
        <vehicle id="f1.5" speed="10.785411" pos="2944.944240" lane="e_0"/>
        <vehicle id="f1.6" speed="10.686191" pos="2925.074710" lane="e_0"/>
        <vehicle id="f1.7" speed="12.038382" pos="2905.812733" lane="e_0"/>
        <vehicle id="f1.8" speed="11.977075" pos="2829.669478" lane="e_0"/>
        <vehicle id="f1.9" speed="11.712667" pos="2665.960452" lane="e_0"/>
    </timestep>
    <timestep time="270.000">
        <vehicle id="f1.10" speed="12.317074" pos="2656.424792" lane="e_0"/>
        <vehicle id="f1.11" speed="12.041201" pos="2635.180750" lane="e_0"/>
        <vehicle id="f1.12" speed="10.691757" pos="2481.399977" lane="e_0"/>
        <vehicle id="f1.13" speed="9.611332" pos="2461.057532" lane="e_0"/>
        <vehicle id="f1.4" speed="11.971266" pos="2979.330713" lane="e_0"/>
        <vehicle id="f1.5" speed="13.032813" pos="2957.977053" lane="e_0"/>
        <vehicle id="f1.6" speed="10.579344" pos="2935.654054" lane="e_0"/>
        <vehicle id="f1.7" speed="10.029463" pos="2915.842196" lane="e_0"/>
        <vehicle id="f1.8" speed="12.008608" pos="2841.678085" lane="e_0"/>
        <vehicle id="f1.9" speed="11.137920" pos="2677.098372" lane="e_0"/>
    </timestep>
    <timestep time="271.000">
        <vehicle id="f1.10" speed="11.256702" pos="2667.681494" lane="e_0"/>
        <vehicle id="f1.11" speed="12.481462" pos="2647.662213" lane="e_0"/>
        <vehicle id="f1.12" speed="11.099875" pos="2492.499852" lane="e_0"/>
        <vehicle id="f1.13" speed="11.223396" pos="2472.280927" lane="e_0"/>
        <vehicle id="f1.4" speed="11.953838" pos="2991.284552" lane="e_0"/>
        <vehicle id="f1.5" speed="12.523283" pos="2970.500336" lane="e_0"/>
        <vehicle id="f1.6" speed="12.373997" pos="2948.028050" lane="e_0"/>
        <vehicle id="f1.7" speed="10.252969" pos="2926.095165" lane="e_0"/>
        <vehicle id="f1.8" speed="11.871363" pos="2853.549449" lane="e_0"/>
        <vehicle id="f1.9" speed="10.456878" pos="2687.555250" lane="e_0"/>
    </timestep>
    <timestep time="272.000">
        <vehicle id="f1.10" speed="10.864408" pos="2678.545902" lane="e_0"/>
        <vehicle id="f1.11" speed="10.777419" pos="2658.439631" lane="e_0"/>
        <vehicle id="f1.12" speed="10.422636" pos="2502.922487" lane="e_0"/>
        <vehicle id="f1.13" speed="11.558245" pos="2483.839173" lane="e_0"/>
        <vehicle id="f1.5" speed="12.239164" pos="2982.739500" lane="e_0"/>
        <vehicle id="f1.6" speed="12.321779" pos="2960.349829" lane="e_0"/>
        <vehicle id="f1.7" speed="12.458712" pos="2938.553877" lane="e_0"/>
        <vehicle id="f1.8" speed="11.912921" pos="2865.462370" lane="e_0"/>
        <vehicle id="f1.9" speed="11.604301" pos="2699.159552" lane="e_0"/>
    </timestep>
    <timestep time="273.000">
        <vehicle id="f1.10" speed="11.048923" pos="2689.594825" lane="e_0"/>
        <vehicle id="f1.11" speed="11.142257" pos="2669.581888" lane="e_0"/>
        <vehicle id="f1.12" speed="10.521954" pos="2513.444441" lane="e_0"/>
        <vehicle id="f1.13" speed="10.522152" pos="2494.361324" lane="e_0"/>
        <vehicle id="f1.5" speed="14.035697" pos="2996.775196" lane="e_0"/>
        <vehicle id="f1.6" speed="12.460084" pos="2972.809913" lane="e_0"/>
        <vehicle id="f1.7" speed="12.156357" pos="2950.710234" lane="e_0"/>
        <vehicle id="f1.8" speed="10.962219" pos="2876.424589" lane="e_0"/>
        <vehicle id="f1.9" speed="11.438098" pos="2710.597650" lane="e_0"/>
    </timestep>
    <timestep time="274.000">
        <vehicle id="f1.10" speed="11.023586" pos="2700.618411" lane="e_0"/>
        <vehicle id="f1.11" speed="10.982686" pos="2680.564574" lane="e_0"/>
        <vehicle id="f1.12" speed="10.380126" pos="2523.824567" lane="e_0"/>
        <vehicle id="f1.13" speed="10.705418" pos="2505.066742" lane="e_0"/>
        <vehicle id="f1.6" speed="14.076655" pos="2986.886568" lane="e_0"/>
        <vehicle id="f1.7" speed="12.361884" pos="2963.072118" lane="e_0"/>
        <vehicle id="f1.8" speed="11.405484" pos="2887.830074" lane="e_0"/>
        <vehicle id="f1.9" speed="11.050507" pos="2721.648157" lane="e_0"/>
    </timestep>
    <timestep time="275.000">
        <vehicle id="f1.10" speed="11.026288" pos="2711.644699" lane="e_0"/>
        <vehicle id="f1.11" speed="11.280328" pos="2691.844901" lane="e_0"/>
        <vehicle id="f1.12" speed="10.861232" pos="2534.685799" lane="e_0"/>
        <vehicle id="f1.13" speed="10.194272" pos="2515.261014" lane="e_0"/>
        <vehicle id="f1.7" speed="13.483268" pos="2976.555386" lane="e_0"/>
        <vehicle id="f1.8" speed="11.731687" pos="2899.561761" lane="e_0"/>
        <vehicle id="f1.9" speed="11.150941" pos="2732.799098" lane="e_0"/>
    </timestep>
    <timestep time="276.000">
        <vehicle id="f1.10" speed="10.909294" pos="2722.553994" lane="e_0"/>
        <vehicle id="f1.11" speed="11.220505" pos="2703.065406" lane="e_0"/>
        <vehicle id="f1.12" speed="10.368040" pos="2545.053839" lane="e_0"/>
        <vehicle id="f1.13" speed="10.712214" pos="2525.973228" lane="e_0"/>
        <vehicle id="f1.7" speed="15.041713" pos="2991.597099" lane="e_0"/>
        <vehicle id="f1.8" speed="11.719556" pos="2911.281317" lane="e_0"/>
        <vehicle id="f1.9" speed="11.109536" pos="2743.908634" lane="e_0"/>
    </timestep>
    <timestep time="277.000">
        <vehicle id="f1.10" speed="11.701083" pos="2734.255076" lane="e_0"/>
        <vehicle id="f1.11" speed="10.727725" pos="2713.793131" lane="e_0"/>
        <vehicle id="f1.12" speed="11.147794" pos="2556.201634" lane="e_0"/>
        <vehicle id="f1.13" speed="10.146150" pos="2536.119378" lane="e_0"/>
        <vehicle id="f1.8" speed="11.004956" pos="2922.286273" lane="e_0"/>
        <vehicle id="f1.9" speed="11.721320" pos="2755.629954" lane="e_0"/>
    </timestep>
    <timestep time="278.000">
        <vehicle id="f1.10" speed="11.411400" pos="2745.666477" lane="e_0"/>
        <vehicle id="f1.11" speed="11.783280" pos="2725.576411" lane="e_0"/>
        <vehicle id="f1.12" speed="10.564946" pos="2566.766580" lane="e_0"/>
        <vehicle id="f1.13" speed="10.637238" pos="2546.756616" lane="e_0"/>
        <vehicle id="f1.8" speed="11.713770" pos="2934.000043" lane="e_0"/>
        <vehicle id="f1.9" speed="11.710711" pos="2767.340665" lane="e_0"/>
    </timestep>
    <timestep time="279.000">
        <vehicle id="f1.10" speed="12.284933" pos="2757.951410" lane="e_0"/>
        <vehicle id="f1.11" speed="11.108052" pos="2736.684463" lane="e_0"/>
        <vehicle id="f1.12" speed="10.517106" pos="2577.283686" lane="e_0"/>
        <vehicle id="f1.13" speed="10.933190" pos="2557.689806" lane="e_0"/>
        <vehicle id="f1.8" speed="11.372658" pos="2945.372701" lane="e_0"/>
        <vehicle id="f1.9" speed="11.557418" pos="2778.898083" lane="e_0"/>
    </timestep>
    <timestep time="280.000">
        <vehicle id="f1.10" speed="11.102242" pos="2769.053653" lane="e_0"/>
        <vehicle id="f1.11" speed="12.465043" pos="2749.149506" lane="e_0"/>
        <vehicle id="f1.12" speed="10.503651" pos="2587.787337" lane="e_0"/>
        <vehicle id="f1.13" speed="9.773729" pos="2567.463534" lane="e_0"/>
        <vehicle id="f1.8" speed="11.837374" pos="2957.210075" lane="e_0"/>
        <vehicle id="f1.9" speed="11.719904" pos="2790.617987" lane="e_0"/>
    </timestep>
    <timestep time="281.000">
        <vehicle id="f1.10" speed="12.417046" pos="2781.470699" lane="e_0"/>
        <vehicle id="f1.11" speed="10.288427" pos="2759.437933" lane="e_0"/>
        <vehicle id="f1.12" speed="11.266316" pos="2599.053653" lane="e_0"/>
        <vehicle id="f1.13" speed="10.642491" pos="2578.106025" lane="e_0"/>
        <vehicle id="f1.8" speed="11.999412" pos="2969.209487" lane="e_0"/>
        <vehicle id="f1.9" speed="10.693663" pos="2801.311650" lane="e_0"/>
    </timestep>
    <timestep time="282.000">
        <vehicle id="f1.10" speed="10.896819" pos="2792.367518" lane="e_0"/>
        <vehicle id="f1.11" speed="12.176080" pos="2771.614013" lane="e_0"/>
        <vehicle id="f1.12" speed="10.481822" pos="2609.535474" lane="e_0"/>
        <vehicle id="f1.13" speed="11.402396" pos="2589.508421" lane="e_0"/>
        <vehicle id="f1.8" speed="11.775094" pos="2980.984581" lane="e_0"/>
        <vehicle id="f1.9" speed="11.593004" pos="2812.904654" lane="e_0"/>
    </timestep>
    <timestep time="283.000">
        <vehicle id="f1.10" speed="11.728223" pos="2804.095741" lane="e_0"/>
        <vehicle id="f1.11" speed="11.554540" pos="2783.168554" lane="e_0"/>
        <vehicle id="f1.12" speed="11.127730" pos="2620.663204" lane="e_0"/>
        <vehicle id="f1.13" speed="10.528519" pos="2600.036940" lane="e_0"/>
        <vehicle id="f1.8" speed="11.608791" pos="2992.593372" lane="e_0"/>
        <vehicle id="f1.9" speed="10.637997" pos="2823.542651" lane="e_0"/>
    </timestep>
    <timestep time="284.000">
        <vehicle id="f1.10" speed="9.949909" pos="2814.045650" lane="e_0"/>
        <vehicle id="f1.11" speed="11.872132" pos="2795.040686" lane="e_0"/>
        <vehicle id="f1.12" speed="11.005218" pos="2631.668422" lane="e_0"/>
        <vehicle id="f1.13" speed="10.835011" pos="2610.871950" lane="e_0"/>
        <vehicle id="f1.9" speed="11.540598" pos="2835.083249" lane="e_0"/>
    </timestep>
    <timestep time="285.000">
        <vehicle id="f1.10" speed="11.587108" pos="2825.632758" lane="e_0"/>
        <vehicle id="f1.11" speed="9.414036" pos="2804.454722" lane="e_0"/>
        <vehicle id="f1.12" speed="10.833084" pos="2642.501506" lane="e_0"/>
        <vehicle id="f1.13" speed="10.970330" pos="2621.842280" lane="e_0"/>
        <vehicle id="f1.9" speed="10.888437" pos="2845.971686" lane="e_0"/>
    </timestep>
    <timestep time="286.000">
        <vehicle id="f1.10" speed="10.420833" pos="2836.053591" lane="e_0"/>
        <vehicle id="f1.11" speed="11.416755" pos="2815.871477" lane="e_0"/>
        <vehicle id="f1.12" speed="10.811627" pos="2653.313133" lane="e_0"/>
        <vehicle id="f1.13" speed="10.587610" pos="2632.429890" lane="e_0"/>
        <vehicle id="f1.9" speed="11.222842" pos="2857.194528" lane="e_0"/>
    </timestep>
    <timestep time="287.000">
        <vehicle id="f1.10" speed="10.868830" pos="2846.922421" lane="e_0"/>
        <vehicle id="f1.11" speed="11.001171" pos="2826.872648" lane="e_0"/>
        <vehicle id="f1.12" speed="10.079804" pos="2663.392937" lane="e_0"/>
        <vehicle id="f1.13" speed="11.535705" pos="2643.965595" lane="e_0"/>
        <vehicle id="f1.9" speed="10.492572" pos="2867.687100" lane="e_0"/>
    </timestep>
    <timestep time="288.000">
        <vehicle id="f1.10" speed="10.559975" pos="2857.482395" lane="e_0"/>
        <vehicle id="f1.11" speed="11.018782" pos="2837.891430" lane="e_0"/>
        <vehicle id="f1.12" speed="10.096059" pos="2673.488996" lane="e_0"/>
        <vehicle id="f1.13" speed="9.800742" pos="2653.766337" lane="e_0"/>
        <vehicle id="f1.9" speed="10.712687" pos="2878.399786" lane="e_0"/>
    </timestep>
    <timestep time="289.000">
        <vehicle id="f1.10" speed="11.045037" pos="2868.527433" lane="e_0"/>
        <vehicle id="f1.11" speed="10.970630" pos="2848.862060" lane="e_0"/>
        <vehicle id="f1.12" speed="10.990667" pos="2684.479663" lane="e_0"/>
        <vehicle id="f1.13" speed="10.441414" pos="2664.207751" lane="e_0"/>
        <vehicle id="f1.9" speed="10.684113" pos="2889.083899" lane="e_0"/>
    </timestep>
    <timestep time="290.000">
        <vehicle id="f1.10" speed="10.265149" pos="2878.792582" lane="e_0"/>
        <vehicle id="f1.11" speed="11.368195" pos="2860.230255" lane="e_0"/>
        <vehicle id="f1.12" speed="10.992763" pos="2695.472426" lane="e_0"/>
        <vehicle id="f1.13" speed="10.411792" pos="2674.619542" lane="e_0"/>
        <vehicle id="f1.9" speed="10.642528" pos="2899.726427" lane="e_0"/>
    </timestep>
    <timestep time="291.000">
        <vehicle id="f1.10" speed="10.972713" pos="2889.765295" lane="e_0"/>
        <vehicle id="f1.11" speed="9.457870" pos="2869.688125" lane="e_0"/>
        <vehicle id="f1.12" speed="10.493377" pos="2705.965803" lane="e_0"/>
        <vehicle id="f1.13" speed="11.135049" pos="2685.754591" lane="e_0"/>
        <vehicle id="f1.9" speed="10.720139" pos="2910.446566" lane="e_0"/>
    </timestep>
    <timestep time="292.000">
        <vehicle id="f1.10" speed="11.037930" pos="2900.803225" lane="e_0"/>
        <vehicle id="f1.11" speed="10.343546" pos="2880.031670" lane="e_0"/>
        <vehicle id="f1.12" speed="10.736577" pos="2716.702380" lane="e_0"/>
        <vehicle id="f1.13" speed="10.404651" pos="2696.159243" lane="e_0"/>
        <vehicle id="f1.9" speed="10.878501" pos="2921.325067" lane="e_0"/>
    </timestep>
    <timestep time="293.000">
        <vehicle id="f1.10" speed="10.794501" pos="2911.597726" lane="e_0"/>
        <vehicle id="f1.11" speed="10.625930" pos="2890.657600" lane="e_0"/>
        <vehicle id="f1.12" speed="11.235091" pos="2727.937472" lane="e_0"/>
        <vehicle id="f1.13" speed="10.919292" pos="2707.078534" lane="e_0"/>
        <vehicle id="f1.9" speed="11.440607" pos="2932.765674" lane="e_0"/>
    </timestep>
    <timestep time="294.000">
        <vehicle id="f1.10" speed="11.035523" pos="2922.633249" lane="e_0"/>
        <vehicle id="f1.11" speed="11.480823" pos="2902.138423" lane="e_0"/>
        <vehicle id="f1.12" speed="11.184337" pos="2739.121809" lane="e_0"/>
        <vehicle id="f1.13" speed="10.984043" pos="2718.062577" lane="e_0"/>
        <vehicle id="f1.9" speed="11.061731" pos="2943.827405" lane="e_0"/>
    </timestep>
    <timestep time="295.000">
        <vehicle id="f1.10" speed="11.272984" pos="2933.906233" lane="e_0"/>
        <vehicle id="f1.11" speed="11.112036" pos="2913.250459" lane="e_0"/>
        <vehicle id="f1.12" speed="10.437443" pos="2749.559252" lane="e_0"/>
        <vehicle id="f1.13" speed="11.913456" pos="2729.976033" lane="e_0"/>
        <vehicle id="f1.9" speed="10.450903" pos="2954.278308" lane="e_0"/>
    </timestep>
    <timestep time="296.000">
        <vehicle id="f1.10" speed="11.208199" pos="2945.114432" lane="e_0"/>
        <vehicle id="f1.11" speed="11.790017" pos="2925.040477" lane="e_0"/>
        <vehicle id="f1.12" speed="10.351670" pos="2759.910922" lane="e_0"/>
        <vehicle id="f1.13" speed="10.054481" pos="2740.030514" lane="e_0"/>
        <vehicle id="f1.9" speed="11.681486" pos="2965.959794" lane="e_0"/>
    </timestep>
    <timestep time="297.000">
        <vehicle id="f1.10" speed="12.142069" pos="2957.256500" lane="e_0"/>
        <vehicle id="f1.11" speed="10.620348" pos="2935.660824" lane="e_0"/>
        <vehicle id="f1.12" speed="11.229105" pos="2771.140027" lane="e_0"/>
        <vehicle id="f1.13" speed="10.890604" pos="2750.921119" lane="e_0"/>
        <vehicle id="f1.9" speed="10.878915" pos="2976.838709" lane="e_0"/>
    </timestep>
    <timestep time="298.000">
        <vehicle id="f1.10" speed="11.233437" pos="2968.489938" lane="e_0"/>
        <vehicle id="f1.11" speed="11.549486" pos="2947.210310" lane="e_0"/>
        <vehicle id="f1.12" speed="10.660586" pos="2781.800613" lane="e_0"/>
        <vehicle id="f1.13" speed="10.766612" pos="2761.687731" lane="e_0"/>
        <vehicle id="f1.9" speed="11.719920" pos="2988.558629" lane="e_0"/>
    </timestep>
    <timestep time="299.000">
        <vehicle id="f1.10" speed="11.543284" pos="2980.033221" lane="e_0"/>
        <vehicle id="f1.11" speed="11.481303" pos="2958.691613" lane="e_0"/>
        <vehicle id="f1.12" speed="10.936243" pos="2792.736856" lane="e_0"/>
        <vehicle id="f1.13" speed="10.021953" pos="2771.709684" lane="e_0"/>
        <vehicle id="f1.9" speed="11.231787" pos="2999.790416" lane="e_0"/>
    </timestep>
</fcd-export>
