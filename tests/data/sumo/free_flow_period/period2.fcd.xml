<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="f2.0" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="f2.0" speed="2.113098" pos="7.213098" lane="e_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="f2.0" speed="3.677592" pos="10.890690" lane="e_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="f2.0" speed="5.041663" pos="15.932353" lane="e_0"/>
        <vehicle id="f2.1" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="f2.0" speed="7.403198" pos="23.335551" lane="e_0"/>
        <vehicle id="f2.1" speed="1.648408" pos="6.748408" lane="e_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="f2.0" speed="8.989600" pos="32.325151" lane="e_0"/>
        <vehicle id="f2.1" speed="3.470152" pos="10.218560" lane="e_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="f2.0" speed="10.813695" pos="43.138846" lane="e_0"/>
        <vehicle id="f2.1" speed="5.867328" pos="16.085887" lane="e_0"/>
        <vehicle id="f2.2" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="f2.0" speed="12.592304" pos="55.731150" lane="e_0"/>
        <vehicle id="f2.1" speed="8.264535" pos="24.350422" lane="e_0"/>
        <vehicle id="f2.2" speed="2.470033" pos="7.570033" lane="e_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="f2.0" speed="13.096378" pos="68.827529" lane="e_0"/>
        <vehicle id="f2.1" speed="10.267511" pos="34.617933" lane="e_0"/>
        <vehicle id="f2.2" speed="3.944004" pos="11.514036" lane="e_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="f2.0" speed="12.738066" pos="81.565594" lane="e_0"/>
        <vehicle id="f2.1" speed="12.086062" pos="46.703995" lane="e_0"/>
        <vehicle id="f2.2" speed="6.358277" pos="17.872313" lane="e_0"/>
        <vehicle id="f2.3" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="f2.0" speed="12.251393" pos="93.816987" lane="e_0"/>
        <vehicle id="f2.1" speed="13.839907" pos="60.543902" lane="e_0"/>
        <vehicle id="f2.2" speed="8.931517" pos="26.803830" lane="e_0"/>
        <vehicle id="f2.3" speed="2.526665" pos="7.626665" lane="e_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="f2.0" speed="11.911004" pos="105.727991" lane="e_0"/>
        <vehicle id="f2.1" speed="13.952871" pos="74.496772" lane="e_0"/>
        <vehicle id="f2.2" speed="10.449341" pos="37.253171" lane="e_0"/>
        <vehicle id="f2.3" speed="3.906546" pos="11.533211" lane="e_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="f2.0" speed="12.895846" pos="118.623837" lane="e_0"/>
        <vehicle id="f2.1" speed="14.890457" pos="89.387229" lane="e_0"/>
        <vehicle id="f2.2" speed="12.812969" pos="50.066140" lane="e_0"/>
        <vehicle id="f2.3" speed="5.216671" pos="16.749883" lane="e_0"/>
        <vehicle id="f2.4" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="f2.0" speed="12.933461" pos="131.557298" lane="e_0"/>
        <vehicle id="f2.1" speed="14.088743" pos="103.475972" lane="e_0"/>
        <vehicle id="f2.2" speed="15.017454" pos="65.083594" lane="e_0"/>
        <vehicle id="f2.3" speed="7.021522" pos="23.771405" lane="e_0"/>
        <vehicle id="f2.4" speed="1.917817" pos="7.017817" lane="e_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="f2.0" speed="13.162701" pos="144.719999" lane="e_0"/>
        <vehicle id="f2.1" speed="14.329940" pos="117.805912" lane="e_0"/>
        <vehicle id="f2.2" speed="16.107421" pos="81.191015" lane="e_0"/>
        <vehicle id="f2.3" speed="9.242924" pos="33.014329" lane="e_0"/>
        <vehicle id="f2.4" speed="3.835610" pos="10.853426" lane="e_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="f2.0" speed="12.376478" pos="157.096478" lane="e_0"/>
        <vehicle id="f2.1" speed="14.289803" pos="132.095715" lane="e_0"/>
        <vehicle id="f2.2" speed="15.956060" pos="97.147075" lane="e_0"/>
        <vehicle id="f2.3" speed="11.782259" pos="44.796588" lane="e_0"/>
        <vehicle id="f2.4" speed="6.055822" pos="16.909248" lane="e_0"/>
        <vehicle id="f2.5" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="f2.0" speed="11.906005" pos="169.002482" lane="e_0"/>
        <vehicle id="f2.1" speed="13.461909" pos="145.557624" lane="e_0"/>
        <vehicle id="f2.2" speed="15.834799" pos="112.981875" lane="e_0"/>
        <vehicle id="f2.3" speed="11.646977" pos="56.443565" lane="e_0"/>
        <vehicle id="f2.4" speed="8.538033" pos="25.447281" lane="e_0"/>
        <vehicle id="f2.5" speed="1.579271" pos="6.679271" lane="e_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="f2.0" speed="12.367985" pos="181.370468" lane="e_0"/>
        <vehicle id="f2.1" speed="12.992380" pos="158.550004" lane="e_0"/>
        <vehicle id="f2.2" speed="15.640201" pos="128.622076" lane="e_0"/>
        <vehicle id="f2.3" speed="11.571363" pos="68.014929" lane="e_0"/>
        <vehicle id="f2.4" speed="9.859833" pos="35.307114" lane="e_0"/>
        <vehicle id="f2.5" speed="3.409132" pos="10.088404" lane="e_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="f2.0" speed="12.565095" pos="193.935563" lane="e_0"/>
        <vehicle id="f2.1" speed="13.291426" pos="171.841430" lane="e_0"/>
        <vehicle id="f2.2" speed="14.360000" pos="142.982076" lane="e_0"/>
        <vehicle id="f2.3" speed="11.450060" pos="79.464988" lane="e_0"/>
        <vehicle id="f2.4" speed="11.575433" pos="46.882547" lane="e_0"/>
        <vehicle id="f2.5" speed="5.787451" pos="15.875855" lane="e_0"/>
        <vehicle id="f2.6" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="f2.0" speed="12.586238" pos="206.521801" lane="e_0"/>
        <vehicle id="f2.1" speed="13.156541" pos="184.997971" lane="e_0"/>
        <vehicle id="f2.2" speed="15.343057" pos="158.325133" lane="e_0"/>
        <vehicle id="f2.3" speed="11.006317" pos="90.471305" lane="e_0"/>
        <vehicle id="f2.4" speed="11.709506" pos="58.592053" lane="e_0"/>
        <vehicle id="f2.5" speed="7.132129" pos="23.007984" lane="e_0"/>
        <vehicle id="f2.6" speed="1.867725" pos="6.967725" lane="e_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="f2.0" speed="12.120970" pos="218.642771" lane="e_0"/>
        <vehicle id="f2.1" speed="12.564061" pos="197.562031" lane="e_0"/>
        <vehicle id="f2.2" speed="14.350232" pos="172.675364" lane="e_0"/>
        <vehicle id="f2.3" speed="12.219112" pos="102.690417" lane="e_0"/>
        <vehicle id="f2.4" speed="12.807394" pos="71.399447" lane="e_0"/>
        <vehicle id="f2.5" speed="9.431967" pos="32.439951" lane="e_0"/>
        <vehicle id="f2.6" speed="3.578222" pos="10.545948" lane="e_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="f2.0" speed="12.858554" pos="231.501325" lane="e_0"/>
        <vehicle id="f2.1" speed="12.035029" pos="209.597060" lane="e_0"/>
        <vehicle id="f2.2" speed="13.115204" pos="185.790569" lane="e_0"/>
        <vehicle id="f2.3" speed="12.081218" pos="114.771635" lane="e_0"/>
        <vehicle id="f2.4" speed="12.141372" pos="83.540819" lane="e_0"/>
        <vehicle id="f2.5" speed="11.388237" pos="43.828188" lane="e_0"/>
        <vehicle id="f2.6" speed="5.095069" pos="15.641017" lane="e_0"/>
        <vehicle id="f2.7" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="f2.0" speed="13.127182" pos="244.628507" lane="e_0"/>
        <vehicle id="f2.1" speed="13.148084" pos="222.745144" lane="e_0"/>
        <vehicle id="f2.2" speed="12.276400" pos="198.066968" lane="e_0"/>
        <vehicle id="f2.3" speed="11.731489" pos="126.503125" lane="e_0"/>
        <vehicle id="f2.4" speed="12.597954" pos="96.138773" lane="e_0"/>
        <vehicle id="f2.5" speed="13.751330" pos="57.579519" lane="e_0"/>
        <vehicle id="f2.6" speed="6.833790" pos="22.474807" lane="e_0"/>
        <vehicle id="f2.7" speed="1.618030" pos="6.718030" lane="e_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="f2.0" speed="12.766663" pos="257.395170" lane="e_0"/>
        <vehicle id="f2.1" speed="12.981479" pos="235.726623" lane="e_0"/>
        <vehicle id="f2.2" speed="13.567247" pos="211.634216" lane="e_0"/>
        <vehicle id="f2.3" speed="11.969544" pos="138.472668" lane="e_0"/>
        <vehicle id="f2.4" speed="12.223645" pos="108.362418" lane="e_0"/>
        <vehicle id="f2.5" speed="14.332640" pos="71.912158" lane="e_0"/>
        <vehicle id="f2.6" speed="9.193479" pos="31.668286" lane="e_0"/>
        <vehicle id="f2.7" speed="4.177323" pos="10.895353" lane="e_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="f2.0" speed="11.911427" pos="269.306597" lane="e_0"/>
        <vehicle id="f2.1" speed="12.138654" pos="247.865277" lane="e_0"/>
        <vehicle id="f2.2" speed="13.005919" pos="224.640134" lane="e_0"/>
        <vehicle id="f2.3" speed="11.655188" pos="150.127856" lane="e_0"/>
        <vehicle id="f2.4" speed="11.713019" pos="120.075437" lane="e_0"/>
        <vehicle id="f2.5" speed="14.556955" pos="86.469113" lane="e_0"/>
        <vehicle id="f2.6" speed="10.630204" pos="42.298490" lane="e_0"/>
        <vehicle id="f2.7" speed="5.572666" pos="16.468019" lane="e_0"/>
        <vehicle id="f2.8" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="f2.0" speed="12.394617" pos="281.701214" lane="e_0"/>
        <vehicle id="f2.1" speed="11.642271" pos="259.507548" lane="e_0"/>
        <vehicle id="f2.2" speed="12.135380" pos="236.775514" lane="e_0"/>
        <vehicle id="f2.3" speed="11.815365" pos="161.943221" lane="e_0"/>
        <vehicle id="f2.4" speed="12.819328" pos="132.894765" lane="e_0"/>
        <vehicle id="f2.5" speed="14.329073" pos="100.798186" lane="e_0"/>
        <vehicle id="f2.6" speed="12.975426" pos="55.273916" lane="e_0"/>
        <vehicle id="f2.7" speed="7.495582" pos="23.963601" lane="e_0"/>
        <vehicle id="f2.8" speed="2.541205" pos="7.641205" lane="e_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="f2.0" speed="11.922363" pos="293.623577" lane="e_0"/>
        <vehicle id="f2.1" speed="12.737704" pos="272.245252" lane="e_0"/>
        <vehicle id="f2.2" speed="11.740631" pos="248.516146" lane="e_0"/>
        <vehicle id="f2.3" speed="11.734588" pos="173.677809" lane="e_0"/>
        <vehicle id="f2.4" speed="11.962852" pos="144.857617" lane="e_0"/>
        <vehicle id="f2.5" speed="14.717896" pos="115.516082" lane="e_0"/>
        <vehicle id="f2.6" speed="13.600933" pos="68.874849" lane="e_0"/>
        <vehicle id="f2.7" speed="9.018223" pos="32.981824" lane="e_0"/>
        <vehicle id="f2.8" speed="4.378428" pos="12.019633" lane="e_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="f2.0" speed="12.708108" pos="306.331685" lane="e_0"/>
        <vehicle id="f2.1" speed="11.319185" pos="283.564437" lane="e_0"/>
        <vehicle id="f2.2" speed="13.435664" pos="261.951809" lane="e_0"/>
        <vehicle id="f2.3" speed="11.450723" pos="185.128532" lane="e_0"/>
        <vehicle id="f2.4" speed="12.228863" pos="157.086480" lane="e_0"/>
        <vehicle id="f2.5" speed="14.457761" pos="129.973843" lane="e_0"/>
        <vehicle id="f2.6" speed="14.119332" pos="82.994180" lane="e_0"/>
        <vehicle id="f2.7" speed="11.233068" pos="44.214892" lane="e_0"/>
        <vehicle id="f2.8" speed="5.935572" pos="17.955204" lane="e_0"/>
        <vehicle id="f2.9" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="f2.0" speed="12.957040" pos="319.288725" lane="e_0"/>
        <vehicle id="f2.1" speed="13.448700" pos="297.013137" lane="e_0"/>
        <vehicle id="f2.2" speed="12.229672" pos="274.181481" lane="e_0"/>
        <vehicle id="f2.3" speed="10.956915" pos="196.085447" lane="e_0"/>
        <vehicle id="f2.4" speed="12.383946" pos="169.470426" lane="e_0"/>
        <vehicle id="f2.5" speed="13.388423" pos="143.362266" lane="e_0"/>
        <vehicle id="f2.6" speed="13.789187" pos="96.783367" lane="e_0"/>
        <vehicle id="f2.7" speed="13.574737" pos="57.789629" lane="e_0"/>
        <vehicle id="f2.8" speed="8.154037" pos="26.109242" lane="e_0"/>
        <vehicle id="f2.9" speed="2.592821" pos="7.692821" lane="e_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="f2.0" speed="13.153583" pos="332.442308" lane="e_0"/>
        <vehicle id="f2.1" speed="12.487067" pos="309.500204" lane="e_0"/>
        <vehicle id="f2.10" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f2.2" speed="13.673519" pos="287.855000" lane="e_0"/>
        <vehicle id="f2.3" speed="11.320953" pos="207.406400" lane="e_0"/>
        <vehicle id="f2.4" speed="12.009623" pos="181.480050" lane="e_0"/>
        <vehicle id="f2.5" speed="13.271054" pos="156.633320" lane="e_0"/>
        <vehicle id="f2.6" speed="13.275305" pos="110.058672" lane="e_0"/>
        <vehicle id="f2.7" speed="14.722218" pos="72.511846" lane="e_0"/>
        <vehicle id="f2.8" speed="9.966289" pos="36.075531" lane="e_0"/>
        <vehicle id="f2.9" speed="5.096563" pos="12.789384" lane="e_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="f2.0" speed="11.967696" pos="344.410004" lane="e_0"/>
        <vehicle id="f2.1" speed="13.346062" pos="322.846266" lane="e_0"/>
        <vehicle id="f2.10" speed="0.747502" pos="5.847502" lane="e_0"/>
        <vehicle id="f2.2" speed="12.193046" pos="300.048046" lane="e_0"/>
        <vehicle id="f2.3" speed="12.089238" pos="219.495639" lane="e_0"/>
        <vehicle id="f2.4" speed="11.744920" pos="193.224970" lane="e_0"/>
        <vehicle id="f2.5" speed="12.594210" pos="169.227529" lane="e_0"/>
        <vehicle id="f2.6" speed="13.197483" pos="123.256155" lane="e_0"/>
        <vehicle id="f2.7" speed="14.914581" pos="87.426428" lane="e_0"/>
        <vehicle id="f2.8" speed="11.673639" pos="47.749170" lane="e_0"/>
        <vehicle id="f2.9" speed="7.266396" pos="20.055780" lane="e_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="f2.0" speed="13.089261" pos="357.499265" lane="e_0"/>
        <vehicle id="f2.1" speed="12.183979" pos="335.030245" lane="e_0"/>
        <vehicle id="f2.10" speed="2.194125" pos="8.041627" lane="e_0"/>
        <vehicle id="f2.2" speed="13.468059" pos="313.516105" lane="e_0"/>
        <vehicle id="f2.3" speed="11.370374" pos="230.866013" lane="e_0"/>
        <vehicle id="f2.4" speed="12.511630" pos="205.736600" lane="e_0"/>
        <vehicle id="f2.5" speed="12.463061" pos="181.690591" lane="e_0"/>
        <vehicle id="f2.6" speed="13.354045" pos="136.610200" lane="e_0"/>
        <vehicle id="f2.7" speed="14.956182" pos="102.382610" lane="e_0"/>
        <vehicle id="f2.8" speed="11.429100" pos="59.178271" lane="e_0"/>
        <vehicle id="f2.9" speed="9.509257" pos="29.565038" lane="e_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="f2.0" speed="12.442271" pos="369.941535" lane="e_0"/>
        <vehicle id="f2.1" speed="13.047756" pos="348.078001" lane="e_0"/>
        <vehicle id="f2.10" speed="4.487345" pos="12.528971" lane="e_0"/>
        <vehicle id="f2.2" speed="12.295895" pos="325.812000" lane="e_0"/>
        <vehicle id="f2.3" speed="12.084395" pos="242.950409" lane="e_0"/>
        <vehicle id="f2.4" speed="11.671142" pos="217.407742" lane="e_0"/>
        <vehicle id="f2.5" speed="12.839849" pos="194.530440" lane="e_0"/>
        <vehicle id="f2.6" speed="13.198945" pos="149.809145" lane="e_0"/>
        <vehicle id="f2.7" speed="14.735848" pos="117.118458" lane="e_0"/>
        <vehicle id="f2.8" speed="11.319677" pos="70.497947" lane="e_0"/>
        <vehicle id="f2.9" speed="11.006001" pos="40.571038" lane="e_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="f2.0" speed="12.169630" pos="382.111165" lane="e_0"/>
        <vehicle id="f2.1" speed="12.749470" pos="360.827471" lane="e_0"/>
        <vehicle id="f2.10" speed="6.947086" pos="19.476057" lane="e_0"/>
        <vehicle id="f2.11" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f2.2" speed="12.948194" pos="338.760194" lane="e_0"/>
        <vehicle id="f2.3" speed="12.187304" pos="255.137713" lane="e_0"/>
        <vehicle id="f2.4" speed="12.254815" pos="229.662557" lane="e_0"/>
        <vehicle id="f2.5" speed="11.982334" pos="206.512774" lane="e_0"/>
        <vehicle id="f2.6" speed="13.746730" pos="163.555875" lane="e_0"/>
        <vehicle id="f2.7" speed="15.580711" pos="132.699169" lane="e_0"/>
        <vehicle id="f2.8" speed="12.224880" pos="82.722827" lane="e_0"/>
        <vehicle id="f2.9" speed="11.164524" pos="51.735562" lane="e_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="f2.0" speed="12.909652" pos="395.020817" lane="e_0"/>
        <vehicle id="f2.1" speed="12.666460" pos="373.493931" lane="e_0"/>
        <vehicle id="f2.10" speed="9.365955" pos="28.842012" lane="e_0"/>
        <vehicle id="f2.11" speed="2.275920" pos="7.375920" lane="e_0"/>
        <vehicle id="f2.2" speed="12.190579" pos="350.950773" lane="e_0"/>
        <vehicle id="f2.3" speed="11.412534" pos="266.550247" lane="e_0"/>
        <vehicle id="f2.4" speed="12.316387" pos="241.978944" lane="e_0"/>
        <vehicle id="f2.5" speed="12.977475" pos="219.490249" lane="e_0"/>
        <vehicle id="f2.6" speed="13.570275" pos="177.126149" lane="e_0"/>
        <vehicle id="f2.7" speed="15.063727" pos="147.762896" lane="e_0"/>
        <vehicle id="f2.8" speed="11.353754" pos="94.076581" lane="e_0"/>
        <vehicle id="f2.9" speed="10.555825" pos="62.291386" lane="e_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="f2.0" speed="12.386144" pos="407.406961" lane="e_0"/>
        <vehicle id="f2.1" speed="12.748232" pos="386.242163" lane="e_0"/>
        <vehicle id="f2.10" speed="11.062735" pos="39.904747" lane="e_0"/>
        <vehicle id="f2.11" speed="4.666332" pos="12.042253" lane="e_0"/>
        <vehicle id="f2.2" speed="12.756566" pos="363.707339" lane="e_0"/>
        <vehicle id="f2.3" speed="11.257652" pos="277.807899" lane="e_0"/>
        <vehicle id="f2.4" speed="12.670388" pos="254.649333" lane="e_0"/>
        <vehicle id="f2.5" speed="12.909385" pos="232.399634" lane="e_0"/>
        <vehicle id="f2.6" speed="13.076823" pos="190.202973" lane="e_0"/>
        <vehicle id="f2.7" speed="15.543195" pos="163.306092" lane="e_0"/>
        <vehicle id="f2.8" speed="11.479400" pos="105.555981" lane="e_0"/>
        <vehicle id="f2.9" speed="11.358984" pos="73.650371" lane="e_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="f2.0" speed="12.027279" pos="419.434240" lane="e_0"/>
        <vehicle id="f2.1" speed="11.603422" pos="397.845585" lane="e_0"/>
        <vehicle id="f2.10" speed="13.378762" pos="53.283509" lane="e_0"/>
        <vehicle id="f2.11" speed="7.023791" pos="19.066044" lane="e_0"/>
        <vehicle id="f2.2" speed="12.695912" pos="376.403251" lane="e_0"/>
        <vehicle id="f2.3" speed="11.189312" pos="288.997210" lane="e_0"/>
        <vehicle id="f2.4" speed="12.339966" pos="266.989299" lane="e_0"/>
        <vehicle id="f2.5" speed="12.539733" pos="244.939368" lane="e_0"/>
        <vehicle id="f2.6" speed="14.165390" pos="204.368363" lane="e_0"/>
        <vehicle id="f2.7" speed="13.629483" pos="176.935575" lane="e_0"/>
        <vehicle id="f2.8" speed="11.664430" pos="117.220411" lane="e_0"/>
        <vehicle id="f2.9" speed="10.690887" pos="84.341258" lane="e_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="f2.0" speed="12.630424" pos="432.064664" lane="e_0"/>
        <vehicle id="f2.1" speed="11.553744" pos="409.399329" lane="e_0"/>
        <vehicle id="f2.10" speed="12.726402" pos="66.009911" lane="e_0"/>
        <vehicle id="f2.11" speed="9.480724" pos="28.546768" lane="e_0"/>
        <vehicle id="f2.2" speed="11.234462" pos="387.637713" lane="e_0"/>
        <vehicle id="f2.3" speed="11.538723" pos="300.535933" lane="e_0"/>
        <vehicle id="f2.4" speed="11.873530" pos="278.862828" lane="e_0"/>
        <vehicle id="f2.5" speed="12.026615" pos="256.965983" lane="e_0"/>
        <vehicle id="f2.6" speed="14.143819" pos="218.512182" lane="e_0"/>
        <vehicle id="f2.7" speed="14.442071" pos="191.377646" lane="e_0"/>
        <vehicle id="f2.8" speed="11.794738" pos="129.015149" lane="e_0"/>
        <vehicle id="f2.9" speed="11.322256" pos="95.663514" lane="e_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="f2.0" speed="12.818115" pos="444.882779" lane="e_0"/>
        <vehicle id="f2.1" speed="13.178745" pos="422.578075" lane="e_0"/>
        <vehicle id="f2.10" speed="13.691226" pos="79.701137" lane="e_0"/>
        <vehicle id="f2.11" speed="11.416752" pos="39.963520" lane="e_0"/>
        <vehicle id="f2.2" speed="11.614038" pos="399.251751" lane="e_0"/>
        <vehicle id="f2.3" speed="11.684628" pos="312.220561" lane="e_0"/>
        <vehicle id="f2.4" speed="12.415841" pos="291.278669" lane="e_0"/>
        <vehicle id="f2.5" speed="11.650882" pos="268.616865" lane="e_0"/>
        <vehicle id="f2.6" speed="13.844193" pos="232.356375" lane="e_0"/>
        <vehicle id="f2.7" speed="14.397298" pos="205.774944" lane="e_0"/>
        <vehicle id="f2.8" speed="11.861709" pos="140.876858" lane="e_0"/>
        <vehicle id="f2.9" speed="11.726623" pos="107.390138" lane="e_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="f2.0" speed="12.477571" pos="457.360350" lane="e_0"/>
        <vehicle id="f2.1" speed="12.937344" pos="435.515419" lane="e_0"/>
        <vehicle id="f2.10" speed="13.686501" pos="93.387638" lane="e_0"/>
        <vehicle id="f2.11" speed="13.394830" pos="53.358350" lane="e_0"/>
        <vehicle id="f2.2" speed="13.290425" pos="412.542175" lane="e_0"/>
        <vehicle id="f2.3" speed="11.951128" pos="324.171689" lane="e_0"/>
        <vehicle id="f2.4" speed="11.369883" pos="302.648551" lane="e_0"/>
        <vehicle id="f2.5" speed="13.175003" pos="281.791869" lane="e_0"/>
        <vehicle id="f2.6" speed="13.952297" pos="246.308672" lane="e_0"/>
        <vehicle id="f2.7" speed="14.714353" pos="220.489298" lane="e_0"/>
        <vehicle id="f2.8" speed="11.940562" pos="152.817420" lane="e_0"/>
        <vehicle id="f2.9" speed="10.509878" pos="117.900016" lane="e_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="f2.0" speed="12.887494" pos="470.247844" lane="e_0"/>
        <vehicle id="f2.1" speed="12.425263" pos="447.940682" lane="e_0"/>
        <vehicle id="f2.10" speed="12.356106" pos="105.743744" lane="e_0"/>
        <vehicle id="f2.11" speed="13.487677" pos="66.846027" lane="e_0"/>
        <vehicle id="f2.2" speed="12.986200" pos="425.528376" lane="e_0"/>
        <vehicle id="f2.3" speed="11.325943" pos="335.497633" lane="e_0"/>
        <vehicle id="f2.4" speed="12.116477" pos="314.765029" lane="e_0"/>
        <vehicle id="f2.5" speed="11.559097" pos="293.350966" lane="e_0"/>
        <vehicle id="f2.6" speed="14.218173" pos="260.526845" lane="e_0"/>
        <vehicle id="f2.7" speed="13.780500" pos="234.269797" lane="e_0"/>
        <vehicle id="f2.8" speed="11.927835" pos="164.745255" lane="e_0"/>
        <vehicle id="f2.9" speed="10.484480" pos="128.384495" lane="e_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="f2.0" speed="12.266691" pos="482.514535" lane="e_0"/>
        <vehicle id="f2.1" speed="12.873864" pos="460.814546" lane="e_0"/>
        <vehicle id="f2.10" speed="10.766637" pos="116.510381" lane="e_0"/>
        <vehicle id="f2.11" speed="13.161511" pos="80.007539" lane="e_0"/>
        <vehicle id="f2.2" speed="12.327992" pos="437.856368" lane="e_0"/>
        <vehicle id="f2.3" speed="11.848726" pos="347.346359" lane="e_0"/>
        <vehicle id="f2.4" speed="11.768650" pos="326.533679" lane="e_0"/>
        <vehicle id="f2.5" speed="12.345047" pos="305.696013" lane="e_0"/>
        <vehicle id="f2.6" speed="13.005470" pos="273.532316" lane="e_0"/>
        <vehicle id="f2.7" speed="15.304689" pos="249.574486" lane="e_0"/>
        <vehicle id="f2.8" speed="11.911110" pos="176.656365" lane="e_0"/>
        <vehicle id="f2.9" speed="10.943227" pos="139.327723" lane="e_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="f2.0" speed="12.637539" pos="495.152074" lane="e_0"/>
        <vehicle id="f2.1" speed="12.843868" pos="473.658414" lane="e_0"/>
        <vehicle id="f2.10" speed="11.710717" pos="128.221098" lane="e_0"/>
        <vehicle id="f2.11" speed="13.178705" pos="93.186244" lane="e_0"/>
        <vehicle id="f2.2" speed="13.633261" pos="451.489629" lane="e_0"/>
        <vehicle id="f2.3" speed="11.877628" pos="359.223986" lane="e_0"/>
        <vehicle id="f2.4" speed="11.887785" pos="338.421464" lane="e_0"/>
        <vehicle id="f2.5" speed="11.110577" pos="316.806590" lane="e_0"/>
        <vehicle id="f2.6" speed="13.477876" pos="287.010192" lane="e_0"/>
        <vehicle id="f2.7" speed="13.680512" pos="263.254998" lane="e_0"/>
        <vehicle id="f2.8" speed="11.373008" pos="188.029373" lane="e_0"/>
        <vehicle id="f2.9" speed="11.547298" pos="150.875020" lane="e_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="f2.0" speed="12.589769" pos="507.741843" lane="e_0"/>
        <vehicle id="f2.1" speed="11.807900" pos="485.466315" lane="e_0"/>
        <vehicle id="f2.10" speed="12.434365" pos="140.655463" lane="e_0"/>
        <vehicle id="f2.11" speed="12.868313" pos="106.054557" lane="e_0"/>
        <vehicle id="f2.2" speed="12.733080" pos="464.222708" lane="e_0"/>
        <vehicle id="f2.3" speed="11.925196" pos="371.149182" lane="e_0"/>
        <vehicle id="f2.4" speed="11.581753" pos="350.003217" lane="e_0"/>
        <vehicle id="f2.5" speed="11.756038" pos="328.562628" lane="e_0"/>
        <vehicle id="f2.6" speed="14.197424" pos="301.207616" lane="e_0"/>
        <vehicle id="f2.7" speed="13.187381" pos="276.442379" lane="e_0"/>
        <vehicle id="f2.8" speed="11.777374" pos="199.806747" lane="e_0"/>
        <vehicle id="f2.9" speed="11.426732" pos="162.301753" lane="e_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="f2.0" speed="12.127805" pos="519.869648" lane="e_0"/>
        <vehicle id="f2.1" speed="12.839904" pos="498.306219" lane="e_0"/>
        <vehicle id="f2.10" speed="11.295069" pos="151.950532" lane="e_0"/>
        <vehicle id="f2.11" speed="12.729101" pos="118.783657" lane="e_0"/>
        <vehicle id="f2.2" speed="11.841411" pos="476.064120" lane="e_0"/>
        <vehicle id="f2.3" speed="11.417870" pos="382.567053" lane="e_0"/>
        <vehicle id="f2.4" speed="11.220002" pos="361.223220" lane="e_0"/>
        <vehicle id="f2.5" speed="11.544110" pos="340.106738" lane="e_0"/>
        <vehicle id="f2.6" speed="13.698050" pos="314.905666" lane="e_0"/>
        <vehicle id="f2.7" speed="14.267620" pos="290.709999" lane="e_0"/>
        <vehicle id="f2.8" speed="11.196564" pos="211.003311" lane="e_0"/>
        <vehicle id="f2.9" speed="11.618284" pos="173.920037" lane="e_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="f2.0" speed="12.975954" pos="532.845602" lane="e_0"/>
        <vehicle id="f2.1" speed="12.355666" pos="510.661885" lane="e_0"/>
        <vehicle id="f2.10" speed="12.282044" pos="164.232577" lane="e_0"/>
        <vehicle id="f2.11" speed="13.793430" pos="132.577087" lane="e_0"/>
        <vehicle id="f2.2" speed="12.812977" pos="488.877097" lane="e_0"/>
        <vehicle id="f2.3" speed="11.997394" pos="394.564447" lane="e_0"/>
        <vehicle id="f2.4" speed="11.321635" pos="372.544854" lane="e_0"/>
        <vehicle id="f2.5" speed="11.965488" pos="352.072226" lane="e_0"/>
        <vehicle id="f2.6" speed="12.456207" pos="327.361873" lane="e_0"/>
        <vehicle id="f2.7" speed="13.679044" pos="304.389043" lane="e_0"/>
        <vehicle id="f2.8" speed="11.834178" pos="222.837489" lane="e_0"/>
        <vehicle id="f2.9" speed="10.854827" pos="184.774864" lane="e_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="f2.0" speed="12.247393" pos="545.092995" lane="e_0"/>
        <vehicle id="f2.1" speed="12.867936" pos="523.529820" lane="e_0"/>
        <vehicle id="f2.10" speed="11.066804" pos="175.299380" lane="e_0"/>
        <vehicle id="f2.11" speed="13.312238" pos="145.889325" lane="e_0"/>
        <vehicle id="f2.2" speed="11.946022" pos="500.823119" lane="e_0"/>
        <vehicle id="f2.3" speed="11.945423" pos="406.509870" lane="e_0"/>
        <vehicle id="f2.4" speed="12.384528" pos="384.929382" lane="e_0"/>
        <vehicle id="f2.5" speed="11.032908" pos="363.105134" lane="e_0"/>
        <vehicle id="f2.6" speed="13.535053" pos="340.896925" lane="e_0"/>
        <vehicle id="f2.7" speed="13.234738" pos="317.623781" lane="e_0"/>
        <vehicle id="f2.8" speed="11.035245" pos="233.872734" lane="e_0"/>
        <vehicle id="f2.9" speed="10.837442" pos="195.612306" lane="e_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="f2.0" speed="12.498810" pos="557.591805" lane="e_0"/>
        <vehicle id="f2.1" speed="11.634571" pos="535.164391" lane="e_0"/>
        <vehicle id="f2.10" speed="10.791721" pos="186.091101" lane="e_0"/>
        <vehicle id="f2.11" speed="12.674453" pos="158.563778" lane="e_0"/>
        <vehicle id="f2.2" speed="12.521370" pos="513.344489" lane="e_0"/>
        <vehicle id="f2.3" speed="12.061091" pos="418.570961" lane="e_0"/>
        <vehicle id="f2.4" speed="11.778381" pos="396.707763" lane="e_0"/>
        <vehicle id="f2.5" speed="12.587382" pos="375.692515" lane="e_0"/>
        <vehicle id="f2.6" speed="11.301894" pos="352.198819" lane="e_0"/>
        <vehicle id="f2.7" speed="13.946810" pos="331.570591" lane="e_0"/>
        <vehicle id="f2.8" speed="11.986132" pos="245.858866" lane="e_0"/>
        <vehicle id="f2.9" speed="10.533559" pos="206.145866" lane="e_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="f2.0" speed="12.267367" pos="569.859173" lane="e_0"/>
        <vehicle id="f2.1" speed="12.972687" pos="548.137079" lane="e_0"/>
        <vehicle id="f2.10" speed="10.867883" pos="196.958984" lane="e_0"/>
        <vehicle id="f2.11" speed="13.463033" pos="172.026811" lane="e_0"/>
        <vehicle id="f2.2" speed="12.232233" pos="525.576722" lane="e_0"/>
        <vehicle id="f2.3" speed="11.381889" pos="429.952850" lane="e_0"/>
        <vehicle id="f2.4" speed="12.600685" pos="409.308448" lane="e_0"/>
        <vehicle id="f2.5" speed="11.294615" pos="386.987130" lane="e_0"/>
        <vehicle id="f2.6" speed="12.390046" pos="364.588865" lane="e_0"/>
        <vehicle id="f2.7" speed="11.188578" pos="342.759169" lane="e_0"/>
        <vehicle id="f2.8" speed="11.586298" pos="257.445164" lane="e_0"/>
        <vehicle id="f2.9" speed="11.047115" pos="217.192981" lane="e_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="f2.0" speed="11.876757" pos="581.735930" lane="e_0"/>
        <vehicle id="f2.1" speed="12.797576" pos="560.934655" lane="e_0"/>
        <vehicle id="f2.10" speed="11.246543" pos="208.205527" lane="e_0"/>
        <vehicle id="f2.11" speed="12.601674" pos="184.628485" lane="e_0"/>
        <vehicle id="f2.2" speed="12.371138" pos="537.947860" lane="e_0"/>
        <vehicle id="f2.3" speed="11.073488" pos="441.026337" lane="e_0"/>
        <vehicle id="f2.4" speed="11.243278" pos="420.551727" lane="e_0"/>
        <vehicle id="f2.5" speed="12.170019" pos="399.157149" lane="e_0"/>
        <vehicle id="f2.6" speed="11.348071" pos="375.936936" lane="e_0"/>
        <vehicle id="f2.7" speed="12.213231" pos="354.972400" lane="e_0"/>
        <vehicle id="f2.8" speed="12.012606" pos="269.457770" lane="e_0"/>
        <vehicle id="f2.9" speed="11.294922" pos="228.487903" lane="e_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="f2.0" speed="12.261422" pos="593.997352" lane="e_0"/>
        <vehicle id="f2.1" speed="11.407521" pos="572.342175" lane="e_0"/>
        <vehicle id="f2.10" speed="10.684200" pos="218.889727" lane="e_0"/>
        <vehicle id="f2.11" speed="12.746994" pos="197.375479" lane="e_0"/>
        <vehicle id="f2.2" speed="12.544577" pos="550.492437" lane="e_0"/>
        <vehicle id="f2.3" speed="11.073625" pos="452.099962" lane="e_0"/>
        <vehicle id="f2.4" speed="10.593640" pos="431.145367" lane="e_0"/>
        <vehicle id="f2.5" speed="10.973499" pos="410.130648" lane="e_0"/>
        <vehicle id="f2.6" speed="12.827223" pos="388.764159" lane="e_0"/>
        <vehicle id="f2.7" speed="11.039388" pos="366.011787" lane="e_0"/>
        <vehicle id="f2.8" speed="11.103824" pos="280.561594" lane="e_0"/>
        <vehicle id="f2.9" speed="10.901020" pos="239.388923" lane="e_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="f2.0" speed="11.955562" pos="605.952913" lane="e_0"/>
        <vehicle id="f2.1" speed="12.682223" pos="585.024398" lane="e_0"/>
        <vehicle id="f2.10" speed="10.377905" pos="229.267632" lane="e_0"/>
        <vehicle id="f2.11" speed="10.931330" pos="208.306809" lane="e_0"/>
        <vehicle id="f2.2" speed="11.366984" pos="561.859421" lane="e_0"/>
        <vehicle id="f2.3" speed="11.071748" pos="463.171710" lane="e_0"/>
        <vehicle id="f2.4" speed="10.997263" pos="442.142630" lane="e_0"/>
        <vehicle id="f2.5" speed="10.778642" pos="420.909290" lane="e_0"/>
        <vehicle id="f2.6" speed="11.182603" pos="399.946762" lane="e_0"/>
        <vehicle id="f2.7" speed="13.589499" pos="379.601286" lane="e_0"/>
        <vehicle id="f2.8" speed="11.773957" pos="292.335551" lane="e_0"/>
        <vehicle id="f2.9" speed="11.603748" pos="250.992671" lane="e_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="f2.0" speed="11.906124" pos="617.859037" lane="e_0"/>
        <vehicle id="f2.1" speed="12.439633" pos="597.464031" lane="e_0"/>
        <vehicle id="f2.10" speed="11.184384" pos="240.452016" lane="e_0"/>
        <vehicle id="f2.11" speed="11.113661" pos="219.420470" lane="e_0"/>
        <vehicle id="f2.2" speed="13.263008" pos="575.122429" lane="e_0"/>
        <vehicle id="f2.3" speed="12.030818" pos="475.202527" lane="e_0"/>
        <vehicle id="f2.4" speed="11.493552" pos="453.636182" lane="e_0"/>
        <vehicle id="f2.5" speed="11.195602" pos="432.104892" lane="e_0"/>
        <vehicle id="f2.6" speed="11.041639" pos="410.988402" lane="e_0"/>
        <vehicle id="f2.7" speed="10.837097" pos="390.438383" lane="e_0"/>
        <vehicle id="f2.8" speed="11.674974" pos="304.010525" lane="e_0"/>
        <vehicle id="f2.9" speed="10.888111" pos="261.880782" lane="e_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="f2.0" speed="12.943184" pos="630.802221" lane="e_0"/>
        <vehicle id="f2.1" speed="11.309585" pos="608.773616" lane="e_0"/>
        <vehicle id="f2.10" speed="10.933908" pos="251.385924" lane="e_0"/>
        <vehicle id="f2.11" speed="10.862447" pos="230.282917" lane="e_0"/>
        <vehicle id="f2.2" speed="13.216458" pos="588.338887" lane="e_0"/>
        <vehicle id="f2.3" speed="11.931444" pos="487.133971" lane="e_0"/>
        <vehicle id="f2.4" speed="12.066932" pos="465.703114" lane="e_0"/>
        <vehicle id="f2.5" speed="11.916112" pos="444.021004" lane="e_0"/>
        <vehicle id="f2.6" speed="11.769762" pos="422.758163" lane="e_0"/>
        <vehicle id="f2.7" speed="10.740327" pos="401.178710" lane="e_0"/>
        <vehicle id="f2.8" speed="11.781516" pos="315.792040" lane="e_0"/>
        <vehicle id="f2.9" speed="10.891138" pos="272.771920" lane="e_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="f2.0" speed="12.234665" pos="643.036886" lane="e_0"/>
        <vehicle id="f2.1" speed="12.616428" pos="621.390044" lane="e_0"/>
        <vehicle id="f2.10" speed="11.563491" pos="262.949414" lane="e_0"/>
        <vehicle id="f2.11" speed="11.506088" pos="241.789005" lane="e_0"/>
        <vehicle id="f2.2" speed="11.450487" pos="599.789374" lane="e_0"/>
        <vehicle id="f2.3" speed="11.501067" pos="498.635038" lane="e_0"/>
        <vehicle id="f2.4" speed="11.892280" pos="477.595393" lane="e_0"/>
        <vehicle id="f2.5" speed="12.649881" pos="456.670884" lane="e_0"/>
        <vehicle id="f2.6" speed="11.869896" pos="434.628060" lane="e_0"/>
        <vehicle id="f2.7" speed="12.061295" pos="413.240005" lane="e_0"/>
        <vehicle id="f2.8" speed="11.430693" pos="327.222733" lane="e_0"/>
        <vehicle id="f2.9" speed="11.390898" pos="284.162818" lane="e_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="f2.0" speed="12.405055" pos="655.441941" lane="e_0"/>
        <vehicle id="f2.1" speed="11.606811" pos="632.996854" lane="e_0"/>
        <vehicle id="f2.10" speed="11.709631" pos="274.659046" lane="e_0"/>
        <vehicle id="f2.11" speed="11.608702" pos="253.397707" lane="e_0"/>
        <vehicle id="f2.2" speed="11.838281" pos="611.627655" lane="e_0"/>
        <vehicle id="f2.3" speed="11.728841" pos="510.363879" lane="e_0"/>
        <vehicle id="f2.4" speed="11.547495" pos="489.142888" lane="e_0"/>
        <vehicle id="f2.5" speed="11.243029" pos="467.913913" lane="e_0"/>
        <vehicle id="f2.6" speed="12.102600" pos="446.730660" lane="e_0"/>
        <vehicle id="f2.7" speed="11.721802" pos="424.961807" lane="e_0"/>
        <vehicle id="f2.8" speed="11.693212" pos="338.915945" lane="e_0"/>
        <vehicle id="f2.9" speed="10.702406" pos="294.865225" lane="e_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="f2.0" speed="12.333253" pos="667.775194" lane="e_0"/>
        <vehicle id="f2.1" speed="12.501424" pos="645.498278" lane="e_0"/>
        <vehicle id="f2.10" speed="10.626392" pos="285.285438" lane="e_0"/>
        <vehicle id="f2.11" speed="12.361590" pos="265.759297" lane="e_0"/>
        <vehicle id="f2.2" speed="11.491005" pos="623.118661" lane="e_0"/>
        <vehicle id="f2.3" speed="11.599595" pos="521.963474" lane="e_0"/>
        <vehicle id="f2.4" speed="11.269140" pos="500.412028" lane="e_0"/>
        <vehicle id="f2.5" speed="12.020506" pos="479.934419" lane="e_0"/>
        <vehicle id="f2.6" speed="11.756863" pos="458.487523" lane="e_0"/>
        <vehicle id="f2.7" speed="11.885163" pos="436.846970" lane="e_0"/>
        <vehicle id="f2.8" speed="11.608974" pos="350.524919" lane="e_0"/>
        <vehicle id="f2.9" speed="11.370657" pos="306.235882" lane="e_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="f2.0" speed="12.172767" pos="679.947961" lane="e_0"/>
        <vehicle id="f2.1" speed="12.308360" pos="657.806638" lane="e_0"/>
        <vehicle id="f2.10" speed="10.915044" pos="296.200481" lane="e_0"/>
        <vehicle id="f2.11" speed="10.611435" pos="276.370732" lane="e_0"/>
        <vehicle id="f2.2" speed="13.237137" pos="636.355797" lane="e_0"/>
        <vehicle id="f2.3" speed="12.009624" pos="533.973098" lane="e_0"/>
        <vehicle id="f2.4" speed="11.123630" pos="511.535658" lane="e_0"/>
        <vehicle id="f2.5" speed="10.615700" pos="490.550119" lane="e_0"/>
        <vehicle id="f2.6" speed="12.051374" pos="470.538897" lane="e_0"/>
        <vehicle id="f2.7" speed="11.310986" pos="448.157956" lane="e_0"/>
        <vehicle id="f2.8" speed="11.894497" pos="362.419415" lane="e_0"/>
        <vehicle id="f2.9" speed="10.546337" pos="316.782219" lane="e_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="f2.0" speed="12.199853" pos="692.147813" lane="e_0"/>
        <vehicle id="f2.1" speed="12.975192" pos="670.781830" lane="e_0"/>
        <vehicle id="f2.10" speed="10.116706" pos="306.317188" lane="e_0"/>
        <vehicle id="f2.11" speed="10.277367" pos="286.648099" lane="e_0"/>
        <vehicle id="f2.2" speed="11.616527" pos="647.972324" lane="e_0"/>
        <vehicle id="f2.3" speed="11.033054" pos="545.006152" lane="e_0"/>
        <vehicle id="f2.4" speed="12.504393" pos="524.040050" lane="e_0"/>
        <vehicle id="f2.5" speed="11.353960" pos="501.904079" lane="e_0"/>
        <vehicle id="f2.6" speed="10.528613" pos="481.067510" lane="e_0"/>
        <vehicle id="f2.7" speed="11.737579" pos="459.895535" lane="e_0"/>
        <vehicle id="f2.8" speed="11.513945" pos="373.933360" lane="e_0"/>
        <vehicle id="f2.9" speed="10.482955" pos="327.265174" lane="e_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="f2.0" speed="13.073937" pos="705.221750" lane="e_0"/>
        <vehicle id="f2.1" speed="12.372113" pos="683.153942" lane="e_0"/>
        <vehicle id="f2.10" speed="10.986473" pos="317.303660" lane="e_0"/>
        <vehicle id="f2.11" speed="10.076659" pos="296.724758" lane="e_0"/>
        <vehicle id="f2.2" speed="13.292316" pos="661.264640" lane="e_0"/>
        <vehicle id="f2.3" speed="11.739241" pos="556.745393" lane="e_0"/>
        <vehicle id="f2.4" speed="11.595552" pos="535.635602" lane="e_0"/>
        <vehicle id="f2.5" speed="12.108108" pos="514.012187" lane="e_0"/>
        <vehicle id="f2.6" speed="11.665479" pos="492.732989" lane="e_0"/>
        <vehicle id="f2.7" speed="11.164068" pos="471.059603" lane="e_0"/>
        <vehicle id="f2.8" speed="11.627061" pos="385.560421" lane="e_0"/>
        <vehicle id="f2.9" speed="11.515320" pos="338.780494" lane="e_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="f2.0" speed="12.658788" pos="717.880538" lane="e_0"/>
        <vehicle id="f2.1" speed="12.336669" pos="695.490612" lane="e_0"/>
        <vehicle id="f2.10" speed="11.463005" pos="328.766665" lane="e_0"/>
        <vehicle id="f2.11" speed="10.396546" pos="307.121303" lane="e_0"/>
        <vehicle id="f2.2" speed="11.946699" pos="673.211339" lane="e_0"/>
        <vehicle id="f2.3" speed="11.335029" pos="568.080422" lane="e_0"/>
        <vehicle id="f2.4" speed="11.153402" pos="546.789005" lane="e_0"/>
        <vehicle id="f2.5" speed="11.696761" pos="525.708947" lane="e_0"/>
        <vehicle id="f2.6" speed="12.573263" pos="505.306252" lane="e_0"/>
        <vehicle id="f2.7" speed="12.374785" pos="483.434388" lane="e_0"/>
        <vehicle id="f2.8" speed="11.986331" pos="397.546752" lane="e_0"/>
        <vehicle id="f2.9" speed="10.936152" pos="349.716646" lane="e_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="f2.0" speed="12.705646" pos="730.586184" lane="e_0"/>
        <vehicle id="f2.1" speed="13.220058" pos="708.710670" lane="e_0"/>
        <vehicle id="f2.10" speed="11.596154" pos="340.362819" lane="e_0"/>
        <vehicle id="f2.11" speed="11.443561" pos="318.564865" lane="e_0"/>
        <vehicle id="f2.2" speed="12.820124" pos="686.031463" lane="e_0"/>
        <vehicle id="f2.3" speed="11.566039" pos="579.646462" lane="e_0"/>
        <vehicle id="f2.4" speed="11.769614" pos="558.558619" lane="e_0"/>
        <vehicle id="f2.5" speed="10.821369" pos="536.530316" lane="e_0"/>
        <vehicle id="f2.6" speed="11.679089" pos="516.985342" lane="e_0"/>
        <vehicle id="f2.7" speed="12.209465" pos="495.643853" lane="e_0"/>
        <vehicle id="f2.8" speed="11.154654" pos="408.701406" lane="e_0"/>
        <vehicle id="f2.9" speed="10.829541" pos="360.546187" lane="e_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="f2.0" speed="12.250303" pos="742.836487" lane="e_0"/>
        <vehicle id="f2.1" speed="12.794597" pos="721.505267" lane="e_0"/>
        <vehicle id="f2.10" speed="10.652182" pos="351.015001" lane="e_0"/>
        <vehicle id="f2.11" speed="11.309208" pos="329.874073" lane="e_0"/>
        <vehicle id="f2.2" speed="13.060915" pos="699.092378" lane="e_0"/>
        <vehicle id="f2.3" speed="11.858199" pos="591.504660" lane="e_0"/>
        <vehicle id="f2.4" speed="11.854177" pos="570.412796" lane="e_0"/>
        <vehicle id="f2.5" speed="11.636674" pos="548.166991" lane="e_0"/>
        <vehicle id="f2.6" speed="10.683189" pos="527.668531" lane="e_0"/>
        <vehicle id="f2.7" speed="11.346408" pos="506.990261" lane="e_0"/>
        <vehicle id="f2.8" speed="11.924856" pos="420.626262" lane="e_0"/>
        <vehicle id="f2.9" speed="10.608467" pos="371.154654" lane="e_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="f2.0" speed="13.065815" pos="755.902302" lane="e_0"/>
        <vehicle id="f2.1" speed="12.112197" pos="733.617464" lane="e_0"/>
        <vehicle id="f2.10" speed="10.769377" pos="361.784377" lane="e_0"/>
        <vehicle id="f2.11" speed="10.613567" pos="340.487639" lane="e_0"/>
        <vehicle id="f2.2" speed="13.493530" pos="712.585909" lane="e_0"/>
        <vehicle id="f2.3" speed="11.587897" pos="603.092557" lane="e_0"/>
        <vehicle id="f2.4" speed="11.619491" pos="582.032287" lane="e_0"/>
        <vehicle id="f2.5" speed="11.779936" pos="559.946927" lane="e_0"/>
        <vehicle id="f2.6" speed="11.837713" pos="539.506244" lane="e_0"/>
        <vehicle id="f2.7" speed="10.669596" pos="517.659857" lane="e_0"/>
        <vehicle id="f2.8" speed="12.165702" pos="432.791964" lane="e_0"/>
        <vehicle id="f2.9" speed="10.823104" pos="381.977758" lane="e_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="f2.0" speed="13.105888" pos="769.008190" lane="e_0"/>
        <vehicle id="f2.1" speed="12.446860" pos="746.064324" lane="e_0"/>
        <vehicle id="f2.10" speed="10.572562" pos="372.356939" lane="e_0"/>
        <vehicle id="f2.11" speed="11.731439" pos="352.219078" lane="e_0"/>
        <vehicle id="f2.2" speed="11.432381" pos="724.018289" lane="e_0"/>
        <vehicle id="f2.3" speed="11.800474" pos="614.893031" lane="e_0"/>
        <vehicle id="f2.4" speed="12.209119" pos="594.241407" lane="e_0"/>
        <vehicle id="f2.5" speed="12.119523" pos="572.066450" lane="e_0"/>
        <vehicle id="f2.6" speed="11.413994" pos="550.920238" lane="e_0"/>
        <vehicle id="f2.7" speed="12.551428" pos="530.211285" lane="e_0"/>
        <vehicle id="f2.8" speed="11.687909" pos="444.479873" lane="e_0"/>
        <vehicle id="f2.9" speed="10.983897" pos="392.961654" lane="e_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="f2.0" speed="12.745289" pos="781.753478" lane="e_0"/>
        <vehicle id="f2.1" speed="13.183383" pos="759.247707" lane="e_0"/>
        <vehicle id="f2.10" speed="11.365176" pos="383.722116" lane="e_0"/>
        <vehicle id="f2.11" speed="11.212109" pos="363.431187" lane="e_0"/>
        <vehicle id="f2.2" speed="12.944697" pos="736.962986" lane="e_0"/>
        <vehicle id="f2.3" speed="11.534430" pos="626.427461" lane="e_0"/>
        <vehicle id="f2.4" speed="10.974131" pos="605.215538" lane="e_0"/>
        <vehicle id="f2.5" speed="12.658228" pos="584.724678" lane="e_0"/>
        <vehicle id="f2.6" speed="11.537472" pos="562.457711" lane="e_0"/>
        <vehicle id="f2.7" speed="11.243897" pos="541.455183" lane="e_0"/>
        <vehicle id="f2.8" speed="11.139399" pos="455.619272" lane="e_0"/>
        <vehicle id="f2.9" speed="11.696011" pos="404.657665" lane="e_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="f2.0" speed="13.121402" pos="794.874880" lane="e_0"/>
        <vehicle id="f2.1" speed="12.429069" pos="771.676775" lane="e_0"/>
        <vehicle id="f2.10" speed="11.922518" pos="395.644633" lane="e_0"/>
        <vehicle id="f2.11" speed="11.559526" pos="374.990713" lane="e_0"/>
        <vehicle id="f2.2" speed="13.268376" pos="750.231363" lane="e_0"/>
        <vehicle id="f2.3" speed="11.771620" pos="638.199082" lane="e_0"/>
        <vehicle id="f2.4" speed="11.561721" pos="616.777259" lane="e_0"/>
        <vehicle id="f2.5" speed="11.480862" pos="596.205540" lane="e_0"/>
        <vehicle id="f2.6" speed="12.936161" pos="575.393872" lane="e_0"/>
        <vehicle id="f2.7" speed="11.513241" pos="552.968424" lane="e_0"/>
        <vehicle id="f2.8" speed="11.181695" pos="466.800967" lane="e_0"/>
        <vehicle id="f2.9" speed="10.734669" pos="415.392334" lane="e_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="f2.0" speed="11.917060" pos="806.791940" lane="e_0"/>
        <vehicle id="f2.1" speed="13.050219" pos="784.726995" lane="e_0"/>
        <vehicle id="f2.10" speed="10.329314" pos="405.973947" lane="e_0"/>
        <vehicle id="f2.11" speed="11.503993" pos="386.494706" lane="e_0"/>
        <vehicle id="f2.2" speed="12.339739" pos="762.571101" lane="e_0"/>
        <vehicle id="f2.3" speed="12.128916" pos="650.327998" lane="e_0"/>
        <vehicle id="f2.4" speed="11.393391" pos="628.170650" lane="e_0"/>
        <vehicle id="f2.5" speed="11.997534" pos="608.203074" lane="e_0"/>
        <vehicle id="f2.6" speed="11.838103" pos="587.231975" lane="e_0"/>
        <vehicle id="f2.7" speed="12.883432" pos="565.851856" lane="e_0"/>
        <vehicle id="f2.8" speed="11.723165" pos="478.524132" lane="e_0"/>
        <vehicle id="f2.9" speed="11.032835" pos="426.425170" lane="e_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="f2.0" speed="12.992028" pos="819.783968" lane="e_0"/>
        <vehicle id="f2.1" speed="11.855436" pos="796.582431" lane="e_0"/>
        <vehicle id="f2.10" speed="11.153497" pos="417.127445" lane="e_0"/>
        <vehicle id="f2.11" speed="10.526874" pos="397.021581" lane="e_0"/>
        <vehicle id="f2.2" speed="13.391264" pos="775.962366" lane="e_0"/>
        <vehicle id="f2.3" speed="10.971260" pos="661.299258" lane="e_0"/>
        <vehicle id="f2.4" speed="11.673970" pos="639.844620" lane="e_0"/>
        <vehicle id="f2.5" speed="11.079929" pos="619.283003" lane="e_0"/>
        <vehicle id="f2.6" speed="11.559415" pos="598.791390" lane="e_0"/>
        <vehicle id="f2.7" speed="12.098599" pos="577.950454" lane="e_0"/>
        <vehicle id="f2.8" speed="12.204537" pos="490.728669" lane="e_0"/>
        <vehicle id="f2.9" speed="10.701919" pos="437.127089" lane="e_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="f2.0" speed="12.608310" pos="832.392278" lane="e_0"/>
        <vehicle id="f2.1" speed="13.225485" pos="809.807916" lane="e_0"/>
        <vehicle id="f2.10" speed="10.744019" pos="427.871463" lane="e_0"/>
        <vehicle id="f2.11" speed="10.732520" pos="407.754100" lane="e_0"/>
        <vehicle id="f2.2" speed="11.309390" pos="787.271756" lane="e_0"/>
        <vehicle id="f2.3" speed="12.137875" pos="673.437133" lane="e_0"/>
        <vehicle id="f2.4" speed="11.639268" pos="651.483887" lane="e_0"/>
        <vehicle id="f2.5" speed="12.103230" pos="631.386233" lane="e_0"/>
        <vehicle id="f2.6" speed="11.477190" pos="610.268580" lane="e_0"/>
        <vehicle id="f2.7" speed="10.901479" pos="588.851933" lane="e_0"/>
        <vehicle id="f2.8" speed="12.152790" pos="502.881459" lane="e_0"/>
        <vehicle id="f2.9" speed="10.648887" pos="447.775976" lane="e_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="f2.0" speed="12.276837" pos="844.669115" lane="e_0"/>
        <vehicle id="f2.1" speed="12.901688" pos="822.709604" lane="e_0"/>
        <vehicle id="f2.10" speed="11.111727" pos="438.983190" lane="e_0"/>
        <vehicle id="f2.11" speed="10.439159" pos="418.193259" lane="e_0"/>
        <vehicle id="f2.2" speed="13.670881" pos="800.942637" lane="e_0"/>
        <vehicle id="f2.3" speed="12.014585" pos="685.451718" lane="e_0"/>
        <vehicle id="f2.4" speed="11.719554" pos="663.203441" lane="e_0"/>
        <vehicle id="f2.5" speed="11.755029" pos="643.141261" lane="e_0"/>
        <vehicle id="f2.6" speed="12.032646" pos="622.301226" lane="e_0"/>
        <vehicle id="f2.7" speed="11.964693" pos="600.816626" lane="e_0"/>
        <vehicle id="f2.8" speed="11.946201" pos="514.827661" lane="e_0"/>
        <vehicle id="f2.9" speed="11.021666" pos="458.797642" lane="e_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="f2.0" speed="12.934161" pos="857.603276" lane="e_0"/>
        <vehicle id="f2.1" speed="12.145805" pos="834.855409" lane="e_0"/>
        <vehicle id="f2.10" speed="10.885887" pos="449.869077" lane="e_0"/>
        <vehicle id="f2.11" speed="11.042225" pos="429.235483" lane="e_0"/>
        <vehicle id="f2.2" speed="12.141450" pos="813.084087" lane="e_0"/>
        <vehicle id="f2.3" speed="11.875954" pos="697.327672" lane="e_0"/>
        <vehicle id="f2.4" speed="12.095731" pos="675.299172" lane="e_0"/>
        <vehicle id="f2.5" speed="10.758771" pos="653.900032" lane="e_0"/>
        <vehicle id="f2.6" speed="11.611326" pos="633.912552" lane="e_0"/>
        <vehicle id="f2.7" speed="11.723698" pos="612.540324" lane="e_0"/>
        <vehicle id="f2.8" speed="11.403680" pos="526.231341" lane="e_0"/>
        <vehicle id="f2.9" speed="11.015001" pos="469.812643" lane="e_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="f2.0" speed="12.222836" pos="869.826112" lane="e_0"/>
        <vehicle id="f2.1" speed="13.108317" pos="847.963727" lane="e_0"/>
        <vehicle id="f2.10" speed="11.046412" pos="460.915489" lane="e_0"/>
        <vehicle id="f2.11" speed="11.483894" pos="440.719378" lane="e_0"/>
        <vehicle id="f2.2" speed="12.791947" pos="825.876033" lane="e_0"/>
        <vehicle id="f2.3" speed="11.917818" pos="709.245490" lane="e_0"/>
        <vehicle id="f2.4" speed="12.023954" pos="687.323126" lane="e_0"/>
        <vehicle id="f2.5" speed="12.233769" pos="666.133802" lane="e_0"/>
        <vehicle id="f2.6" speed="11.128434" pos="645.040985" lane="e_0"/>
        <vehicle id="f2.7" speed="11.379426" pos="623.919751" lane="e_0"/>
        <vehicle id="f2.8" speed="12.101711" pos="538.333052" lane="e_0"/>
        <vehicle id="f2.9" speed="11.716949" pos="481.529592" lane="e_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="f2.0" speed="13.052548" pos="882.878660" lane="e_0"/>
        <vehicle id="f2.1" speed="12.875882" pos="860.839609" lane="e_0"/>
        <vehicle id="f2.10" speed="12.160025" pos="473.075514" lane="e_0"/>
        <vehicle id="f2.11" speed="11.468794" pos="452.188172" lane="e_0"/>
        <vehicle id="f2.2" speed="13.453428" pos="839.329461" lane="e_0"/>
        <vehicle id="f2.3" speed="12.186921" pos="721.432410" lane="e_0"/>
        <vehicle id="f2.4" speed="12.347496" pos="699.670622" lane="e_0"/>
        <vehicle id="f2.5" speed="11.466646" pos="677.600447" lane="e_0"/>
        <vehicle id="f2.6" speed="11.413088" pos="656.454073" lane="e_0"/>
        <vehicle id="f2.7" speed="11.044279" pos="634.964029" lane="e_0"/>
        <vehicle id="f2.8" speed="12.029996" pos="550.363048" lane="e_0"/>
        <vehicle id="f2.9" speed="11.119235" pos="492.648827" lane="e_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="f2.0" speed="12.179513" pos="895.058173" lane="e_0"/>
        <vehicle id="f2.1" speed="12.896686" pos="873.736295" lane="e_0"/>
        <vehicle id="f2.10" speed="11.374451" pos="484.449965" lane="e_0"/>
        <vehicle id="f2.11" speed="11.768192" pos="463.956364" lane="e_0"/>
        <vehicle id="f2.2" speed="12.204651" pos="851.534112" lane="e_0"/>
        <vehicle id="f2.3" speed="11.624355" pos="733.056765" lane="e_0"/>
        <vehicle id="f2.4" speed="12.428014" pos="712.098636" lane="e_0"/>
        <vehicle id="f2.5" speed="12.862893" pos="690.463340" lane="e_0"/>
        <vehicle id="f2.6" speed="11.588812" pos="668.042886" lane="e_0"/>
        <vehicle id="f2.7" speed="11.707733" pos="646.671762" lane="e_0"/>
        <vehicle id="f2.8" speed="11.413219" pos="561.776267" lane="e_0"/>
        <vehicle id="f2.9" speed="11.217605" pos="503.866432" lane="e_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="f2.0" speed="11.937998" pos="906.996171" lane="e_0"/>
        <vehicle id="f2.1" speed="11.901013" pos="885.637308" lane="e_0"/>
        <vehicle id="f2.10" speed="10.798874" pos="495.248839" lane="e_0"/>
        <vehicle id="f2.11" speed="10.800398" pos="474.756762" lane="e_0"/>
        <vehicle id="f2.2" speed="12.345501" pos="863.879612" lane="e_0"/>
        <vehicle id="f2.3" speed="12.180973" pos="745.237738" lane="e_0"/>
        <vehicle id="f2.4" speed="11.896118" pos="723.994754" lane="e_0"/>
        <vehicle id="f2.5" speed="12.509778" pos="702.973119" lane="e_0"/>
        <vehicle id="f2.6" speed="13.516414" pos="681.559300" lane="e_0"/>
        <vehicle id="f2.7" speed="11.535632" pos="658.207394" lane="e_0"/>
        <vehicle id="f2.8" speed="11.044458" pos="572.820725" lane="e_0"/>
        <vehicle id="f2.9" speed="11.081584" pos="514.948016" lane="e_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="f2.0" speed="12.470696" pos="919.466867" lane="e_0"/>
        <vehicle id="f2.1" speed="11.721651" pos="897.358959" lane="e_0"/>
        <vehicle id="f2.10" speed="10.326423" pos="505.575262" lane="e_0"/>
        <vehicle id="f2.11" speed="10.768100" pos="485.524861" lane="e_0"/>
        <vehicle id="f2.2" speed="11.797088" pos="875.676700" lane="e_0"/>
        <vehicle id="f2.3" speed="12.028053" pos="757.265791" lane="e_0"/>
        <vehicle id="f2.4" speed="11.900703" pos="735.895457" lane="e_0"/>
        <vehicle id="f2.5" speed="12.345884" pos="715.319003" lane="e_0"/>
        <vehicle id="f2.6" speed="11.750399" pos="693.309699" lane="e_0"/>
        <vehicle id="f2.7" speed="13.264892" pos="671.472286" lane="e_0"/>
        <vehicle id="f2.8" speed="11.030398" pos="583.851122" lane="e_0"/>
        <vehicle id="f2.9" speed="11.701196" pos="526.649212" lane="e_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="f2.0" speed="12.344562" pos="931.811429" lane="e_0"/>
        <vehicle id="f2.1" speed="11.960468" pos="909.319427" lane="e_0"/>
        <vehicle id="f2.10" speed="11.270549" pos="516.845811" lane="e_0"/>
        <vehicle id="f2.11" speed="10.358114" pos="495.882975" lane="e_0"/>
        <vehicle id="f2.2" speed="11.500286" pos="887.176986" lane="e_0"/>
        <vehicle id="f2.3" speed="11.491752" pos="768.757543" lane="e_0"/>
        <vehicle id="f2.4" speed="11.761495" pos="747.656952" lane="e_0"/>
        <vehicle id="f2.5" speed="11.787666" pos="727.106669" lane="e_0"/>
        <vehicle id="f2.6" speed="12.321313" pos="705.631013" lane="e_0"/>
        <vehicle id="f2.7" speed="11.776129" pos="683.248415" lane="e_0"/>
        <vehicle id="f2.8" speed="12.090875" pos="595.941997" lane="e_0"/>
        <vehicle id="f2.9" speed="11.139932" pos="537.789144" lane="e_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="f2.0" speed="12.105056" pos="943.916485" lane="e_0"/>
        <vehicle id="f2.1" speed="12.002805" pos="921.322232" lane="e_0"/>
        <vehicle id="f2.10" speed="11.551250" pos="528.397061" lane="e_0"/>
        <vehicle id="f2.11" speed="11.910808" pos="507.793783" lane="e_0"/>
        <vehicle id="f2.2" speed="12.040404" pos="899.217390" lane="e_0"/>
        <vehicle id="f2.3" speed="11.737935" pos="780.495477" lane="e_0"/>
        <vehicle id="f2.4" speed="11.127810" pos="758.784762" lane="e_0"/>
        <vehicle id="f2.5" speed="10.941210" pos="738.047879" lane="e_0"/>
        <vehicle id="f2.6" speed="11.669733" pos="717.300746" lane="e_0"/>
        <vehicle id="f2.7" speed="11.997786" pos="695.246201" lane="e_0"/>
        <vehicle id="f2.8" speed="11.989235" pos="607.931232" lane="e_0"/>
        <vehicle id="f2.9" speed="11.481133" pos="549.270277" lane="e_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="f2.0" speed="12.892921" pos="956.809406" lane="e_0"/>
        <vehicle id="f2.1" speed="12.970110" pos="934.292342" lane="e_0"/>
        <vehicle id="f2.10" speed="11.259054" pos="539.656115" lane="e_0"/>
        <vehicle id="f2.11" speed="11.653591" pos="519.447374" lane="e_0"/>
        <vehicle id="f2.2" speed="12.379380" pos="911.596770" lane="e_0"/>
        <vehicle id="f2.3" speed="12.216180" pos="792.711657" lane="e_0"/>
        <vehicle id="f2.4" speed="12.511210" pos="771.295971" lane="e_0"/>
        <vehicle id="f2.5" speed="11.707725" pos="749.755604" lane="e_0"/>
        <vehicle id="f2.6" speed="10.905787" pos="728.206533" lane="e_0"/>
        <vehicle id="f2.7" speed="11.743094" pos="706.989295" lane="e_0"/>
        <vehicle id="f2.8" speed="11.820405" pos="619.751637" lane="e_0"/>
        <vehicle id="f2.9" speed="11.643116" pos="560.913393" lane="e_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="f2.0" speed="12.670871" pos="969.480278" lane="e_0"/>
        <vehicle id="f2.1" speed="12.477139" pos="946.769481" lane="e_0"/>
        <vehicle id="f2.10" speed="11.446746" pos="551.102861" lane="e_0"/>
        <vehicle id="f2.11" speed="10.836192" pos="530.283566" lane="e_0"/>
        <vehicle id="f2.2" speed="12.772600" pos="924.369371" lane="e_0"/>
        <vehicle id="f2.3" speed="12.209614" pos="804.921271" lane="e_0"/>
        <vehicle id="f2.4" speed="12.339536" pos="783.635508" lane="e_0"/>
        <vehicle id="f2.5" speed="11.961787" pos="761.717390" lane="e_0"/>
        <vehicle id="f2.6" speed="12.148937" pos="740.355470" lane="e_0"/>
        <vehicle id="f2.7" speed="11.476193" pos="718.465488" lane="e_0"/>
        <vehicle id="f2.8" speed="11.613076" pos="631.364713" lane="e_0"/>
        <vehicle id="f2.9" speed="11.582047" pos="572.495439" lane="e_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="f2.0" speed="12.719049" pos="982.199327" lane="e_0"/>
        <vehicle id="f2.1" speed="12.695259" pos="959.464740" lane="e_0"/>
        <vehicle id="f2.10" speed="11.639527" pos="562.742388" lane="e_0"/>
        <vehicle id="f2.11" speed="11.839924" pos="542.123490" lane="e_0"/>
        <vehicle id="f2.2" speed="12.066820" pos="936.436190" lane="e_0"/>
        <vehicle id="f2.3" speed="11.099154" pos="816.020426" lane="e_0"/>
        <vehicle id="f2.4" speed="12.683722" pos="796.319230" lane="e_0"/>
        <vehicle id="f2.5" speed="12.076471" pos="773.793861" lane="e_0"/>
        <vehicle id="f2.6" speed="12.051501" pos="752.406971" lane="e_0"/>
        <vehicle id="f2.7" speed="11.851094" pos="730.316582" lane="e_0"/>
        <vehicle id="f2.8" speed="11.000070" pos="642.364783" lane="e_0"/>
        <vehicle id="f2.9" speed="11.369016" pos="583.864455" lane="e_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="f2.0" speed="12.621375" pos="994.820702" lane="e_0"/>
        <vehicle id="f2.1" speed="12.567122" pos="972.031862" lane="e_0"/>
        <vehicle id="f2.10" speed="11.794679" pos="574.537066" lane="e_0"/>
        <vehicle id="f2.11" speed="11.122981" pos="553.246470" lane="e_0"/>
        <vehicle id="f2.2" speed="12.865441" pos="949.301631" lane="e_0"/>
        <vehicle id="f2.3" speed="11.190983" pos="827.211409" lane="e_0"/>
        <vehicle id="f2.4" speed="10.717466" pos="807.036696" lane="e_0"/>
        <vehicle id="f2.5" speed="12.176281" pos="785.970142" lane="e_0"/>
        <vehicle id="f2.6" speed="11.728469" pos="764.135440" lane="e_0"/>
        <vehicle id="f2.7" speed="12.361061" pos="742.677643" lane="e_0"/>
        <vehicle id="f2.8" speed="12.091928" pos="654.456712" lane="e_0"/>
        <vehicle id="f2.9" speed="11.252037" pos="595.116493" lane="e_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="f2.0" speed="12.417180" pos="1007.237882" lane="e_0"/>
        <vehicle id="f2.1" speed="13.064603" pos="985.096465" lane="e_0"/>
        <vehicle id="f2.10" speed="10.898952" pos="585.436019" lane="e_0"/>
        <vehicle id="f2.11" speed="11.478745" pos="564.725216" lane="e_0"/>
        <vehicle id="f2.2" speed="12.327240" pos="961.628871" lane="e_0"/>
        <vehicle id="f2.3" speed="11.029883" pos="838.241292" lane="e_0"/>
        <vehicle id="f2.4" speed="10.954799" pos="817.991495" lane="e_0"/>
        <vehicle id="f2.5" speed="10.550892" pos="796.521034" lane="e_0"/>
        <vehicle id="f2.6" speed="12.585245" pos="776.720685" lane="e_0"/>
        <vehicle id="f2.7" speed="11.913552" pos="754.591195" lane="e_0"/>
        <vehicle id="f2.8" speed="11.374127" pos="665.830839" lane="e_0"/>
        <vehicle id="f2.9" speed="10.759529" pos="605.876022" lane="e_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="f2.0" speed="12.862180" pos="1020.100062" lane="e_0"/>
        <vehicle id="f2.1" speed="13.024198" pos="998.120663" lane="e_0"/>
        <vehicle id="f2.10" speed="11.099094" pos="596.535113" lane="e_0"/>
        <vehicle id="f2.11" speed="10.505056" pos="575.230271" lane="e_0"/>
        <vehicle id="f2.2" speed="13.407902" pos="975.036774" lane="e_0"/>
        <vehicle id="f2.3" speed="11.066549" pos="849.307841" lane="e_0"/>
        <vehicle id="f2.4" speed="10.908229" pos="828.899724" lane="e_0"/>
        <vehicle id="f2.5" speed="11.302859" pos="807.823893" lane="e_0"/>
        <vehicle id="f2.6" speed="10.488182" pos="787.208867" lane="e_0"/>
        <vehicle id="f2.7" speed="12.191932" pos="766.783128" lane="e_0"/>
        <vehicle id="f2.8" speed="11.751421" pos="677.582260" lane="e_0"/>
        <vehicle id="f2.9" speed="11.319597" pos="617.195618" lane="e_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="f2.0" speed="13.041907" pos="1033.141968" lane="e_0"/>
        <vehicle id="f2.1" speed="12.894957" pos="1011.015620" lane="e_0"/>
        <vehicle id="f2.10" speed="10.689058" pos="607.224171" lane="e_0"/>
        <vehicle id="f2.11" speed="10.765596" pos="585.995868" lane="e_0"/>
        <vehicle id="f2.2" speed="13.713290" pos="988.750064" lane="e_0"/>
        <vehicle id="f2.3" speed="12.225779" pos="861.533620" lane="e_0"/>
        <vehicle id="f2.4" speed="10.433968" pos="839.333692" lane="e_0"/>
        <vehicle id="f2.5" speed="10.620100" pos="818.443993" lane="e_0"/>
        <vehicle id="f2.6" speed="10.805295" pos="798.014162" lane="e_0"/>
        <vehicle id="f2.7" speed="11.181695" pos="777.964823" lane="e_0"/>
        <vehicle id="f2.8" speed="11.796548" pos="689.378808" lane="e_0"/>
        <vehicle id="f2.9" speed="11.320553" pos="628.516171" lane="e_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="f2.0" speed="12.292086" pos="1045.434054" lane="e_0"/>
        <vehicle id="f2.1" speed="12.316501" pos="1023.332121" lane="e_0"/>
        <vehicle id="f2.10" speed="11.360862" pos="618.585034" lane="e_0"/>
        <vehicle id="f2.11" speed="11.274543" pos="597.270410" lane="e_0"/>
        <vehicle id="f2.2" speed="12.886341" pos="1001.636404" lane="e_0"/>
        <vehicle id="f2.3" speed="11.494399" pos="873.028019" lane="e_0"/>
        <vehicle id="f2.4" speed="12.293435" pos="851.627127" lane="e_0"/>
        <vehicle id="f2.5" speed="10.597490" pos="829.041483" lane="e_0"/>
        <vehicle id="f2.6" speed="11.281407" pos="809.295569" lane="e_0"/>
        <vehicle id="f2.7" speed="10.803331" pos="788.768153" lane="e_0"/>
        <vehicle id="f2.8" speed="12.138710" pos="701.517518" lane="e_0"/>
        <vehicle id="f2.9" speed="11.354487" pos="639.870658" lane="e_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="f2.0" speed="12.452073" pos="1057.886127" lane="e_0"/>
        <vehicle id="f2.1" speed="12.187428" pos="1035.519549" lane="e_0"/>
        <vehicle id="f2.10" speed="10.954325" pos="629.539359" lane="e_0"/>
        <vehicle id="f2.11" speed="11.535703" pos="608.806113" lane="e_0"/>
        <vehicle id="f2.2" speed="12.666027" pos="1014.302431" lane="e_0"/>
        <vehicle id="f2.3" speed="11.261781" pos="884.289800" lane="e_0"/>
        <vehicle id="f2.4" speed="11.066177" pos="862.693304" lane="e_0"/>
        <vehicle id="f2.5" speed="12.168437" pos="841.209920" lane="e_0"/>
        <vehicle id="f2.6" speed="10.130946" pos="819.426515" lane="e_0"/>
        <vehicle id="f2.7" speed="10.836573" pos="799.604726" lane="e_0"/>
        <vehicle id="f2.8" speed="12.110421" pos="713.627939" lane="e_0"/>
        <vehicle id="f2.9" speed="11.617093" pos="651.487751" lane="e_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="f2.0" speed="11.905364" pos="1069.791492" lane="e_0"/>
        <vehicle id="f2.1" speed="13.181748" pos="1048.701298" lane="e_0"/>
        <vehicle id="f2.10" speed="11.642945" pos="641.182304" lane="e_0"/>
        <vehicle id="f2.11" speed="11.561445" pos="620.367558" lane="e_0"/>
        <vehicle id="f2.2" speed="11.402281" pos="1025.704712" lane="e_0"/>
        <vehicle id="f2.3" speed="11.525480" pos="895.815281" lane="e_0"/>
        <vehicle id="f2.4" speed="12.133720" pos="874.827024" lane="e_0"/>
        <vehicle id="f2.5" speed="11.464256" pos="852.674176" lane="e_0"/>
        <vehicle id="f2.6" speed="11.772800" pos="831.199316" lane="e_0"/>
        <vehicle id="f2.7" speed="9.706879" pos="809.311605" lane="e_0"/>
        <vehicle id="f2.8" speed="11.548234" pos="725.176173" lane="e_0"/>
        <vehicle id="f2.9" speed="11.279471" pos="662.767223" lane="e_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="f2.0" speed="11.912639" pos="1081.704131" lane="e_0"/>
        <vehicle id="f2.1" speed="12.280752" pos="1060.982049" lane="e_0"/>
        <vehicle id="f2.10" speed="11.660368" pos="652.842672" lane="e_0"/>
        <vehicle id="f2.11" speed="11.288619" pos="631.656177" lane="e_0"/>
        <vehicle id="f2.2" speed="12.945332" pos="1038.650043" lane="e_0"/>
        <vehicle id="f2.3" speed="11.249904" pos="907.065185" lane="e_0"/>
        <vehicle id="f2.4" speed="11.091353" pos="885.918377" lane="e_0"/>
        <vehicle id="f2.5" speed="12.169413" pos="864.843589" lane="e_0"/>
        <vehicle id="f2.6" speed="11.173862" pos="842.373177" lane="e_0"/>
        <vehicle id="f2.7" speed="12.175419" pos="821.487024" lane="e_0"/>
        <vehicle id="f2.8" speed="11.167900" pos="736.344073" lane="e_0"/>
        <vehicle id="f2.9" speed="11.626322" pos="674.393545" lane="e_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="f2.0" speed="12.882538" pos="1094.586669" lane="e_0"/>
        <vehicle id="f2.1" speed="12.254195" pos="1073.236244" lane="e_0"/>
        <vehicle id="f2.10" speed="12.130976" pos="664.973648" lane="e_0"/>
        <vehicle id="f2.11" speed="11.052779" pos="642.708956" lane="e_0"/>
        <vehicle id="f2.2" speed="12.615189" pos="1051.265233" lane="e_0"/>
        <vehicle id="f2.3" speed="11.171450" pos="918.236635" lane="e_0"/>
        <vehicle id="f2.4" speed="10.889073" pos="896.807450" lane="e_0"/>
        <vehicle id="f2.5" speed="11.000716" pos="875.844305" lane="e_0"/>
        <vehicle id="f2.6" speed="12.912159" pos="855.285337" lane="e_0"/>
        <vehicle id="f2.7" speed="11.805206" pos="833.292230" lane="e_0"/>
        <vehicle id="f2.8" speed="11.590601" pos="747.934674" lane="e_0"/>
        <vehicle id="f2.9" speed="11.625372" pos="686.018917" lane="e_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="f2.0" speed="12.416190" pos="1107.002859" lane="e_0"/>
        <vehicle id="f2.1" speed="12.718281" pos="1085.954526" lane="e_0"/>
        <vehicle id="f2.10" speed="11.495549" pos="676.469197" lane="e_0"/>
        <vehicle id="f2.11" speed="12.029156" pos="654.738113" lane="e_0"/>
        <vehicle id="f2.2" speed="11.870720" pos="1063.135953" lane="e_0"/>
        <vehicle id="f2.3" speed="11.758033" pos="929.994668" lane="e_0"/>
        <vehicle id="f2.4" speed="10.945894" pos="907.753343" lane="e_0"/>
        <vehicle id="f2.5" speed="10.690124" pos="886.534429" lane="e_0"/>
        <vehicle id="f2.6" speed="11.378776" pos="866.664113" lane="e_0"/>
        <vehicle id="f2.7" speed="12.207386" pos="845.499615" lane="e_0"/>
        <vehicle id="f2.8" speed="11.077923" pos="759.012598" lane="e_0"/>
        <vehicle id="f2.9" speed="10.453860" pos="696.472777" lane="e_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="f2.0" speed="12.716603" pos="1119.719462" lane="e_0"/>
        <vehicle id="f2.1" speed="12.304100" pos="1098.258626" lane="e_0"/>
        <vehicle id="f2.10" speed="10.813425" pos="687.282622" lane="e_0"/>
        <vehicle id="f2.11" speed="11.228800" pos="665.966913" lane="e_0"/>
        <vehicle id="f2.2" speed="12.642898" pos="1075.778851" lane="e_0"/>
        <vehicle id="f2.3" speed="12.131317" pos="942.125985" lane="e_0"/>
        <vehicle id="f2.4" speed="12.125963" pos="919.879307" lane="e_0"/>
        <vehicle id="f2.5" speed="10.859610" pos="897.394039" lane="e_0"/>
        <vehicle id="f2.6" speed="10.758471" pos="877.422584" lane="e_0"/>
        <vehicle id="f2.7" speed="11.414425" pos="856.914040" lane="e_0"/>
        <vehicle id="f2.8" speed="11.341315" pos="770.353913" lane="e_0"/>
        <vehicle id="f2.9" speed="11.184172" pos="707.656949" lane="e_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="f2.0" speed="12.742559" pos="1132.462021" lane="e_0"/>
        <vehicle id="f2.1" speed="12.986458" pos="1111.245083" lane="e_0"/>
        <vehicle id="f2.10" speed="10.783958" pos="698.066580" lane="e_0"/>
        <vehicle id="f2.11" speed="11.659390" pos="677.626302" lane="e_0"/>
        <vehicle id="f2.2" speed="12.630871" pos="1088.409722" lane="e_0"/>
        <vehicle id="f2.3" speed="11.599455" pos="953.725441" lane="e_0"/>
        <vehicle id="f2.4" speed="12.604581" pos="932.483888" lane="e_0"/>
        <vehicle id="f2.5" speed="13.063972" pos="910.458011" lane="e_0"/>
        <vehicle id="f2.6" speed="10.869795" pos="888.292379" lane="e_0"/>
        <vehicle id="f2.7" speed="10.898903" pos="867.812943" lane="e_0"/>
        <vehicle id="f2.8" speed="11.515010" pos="781.868923" lane="e_0"/>
        <vehicle id="f2.9" speed="11.662467" pos="719.319416" lane="e_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="f2.0" speed="12.174534" pos="1144.636555" lane="e_0"/>
        <vehicle id="f2.1" speed="12.914234" pos="1124.159318" lane="e_0"/>
        <vehicle id="f2.10" speed="11.838633" pos="709.905213" lane="e_0"/>
        <vehicle id="f2.11" speed="11.015066" pos="688.641368" lane="e_0"/>
        <vehicle id="f2.2" speed="12.632192" pos="1101.041914" lane="e_0"/>
        <vehicle id="f2.3" speed="11.395895" pos="965.121335" lane="e_0"/>
        <vehicle id="f2.4" speed="11.345679" pos="943.829567" lane="e_0"/>
        <vehicle id="f2.5" speed="12.274822" pos="922.732832" lane="e_0"/>
        <vehicle id="f2.6" speed="12.584444" pos="900.876823" lane="e_0"/>
        <vehicle id="f2.7" speed="10.814296" pos="878.627239" lane="e_0"/>
        <vehicle id="f2.8" speed="11.949167" pos="793.818090" lane="e_0"/>
        <vehicle id="f2.9" speed="10.484837" pos="729.804252" lane="e_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="f2.0" speed="12.550858" pos="1157.187412" lane="e_0"/>
        <vehicle id="f2.1" speed="12.070342" pos="1136.229660" lane="e_0"/>
        <vehicle id="f2.10" speed="9.851300" pos="719.756513" lane="e_0"/>
        <vehicle id="f2.11" speed="11.219195" pos="699.860563" lane="e_0"/>
        <vehicle id="f2.2" speed="13.628459" pos="1114.670373" lane="e_0"/>
        <vehicle id="f2.3" speed="11.110689" pos="976.232024" lane="e_0"/>
        <vehicle id="f2.4" speed="11.507305" pos="955.336872" lane="e_0"/>
        <vehicle id="f2.5" speed="11.805023" pos="934.537855" lane="e_0"/>
        <vehicle id="f2.6" speed="12.400981" pos="913.277804" lane="e_0"/>
        <vehicle id="f2.7" speed="12.053635" pos="890.680874" lane="e_0"/>
        <vehicle id="f2.8" speed="11.215183" pos="805.033273" lane="e_0"/>
        <vehicle id="f2.9" speed="11.719860" pos="741.524113" lane="e_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="f2.0" speed="12.449080" pos="1169.636493" lane="e_0"/>
        <vehicle id="f2.1" speed="12.796715" pos="1149.026375" lane="e_0"/>
        <vehicle id="f2.10" speed="12.122413" pos="731.878926" lane="e_0"/>
        <vehicle id="f2.11" speed="9.979173" pos="709.839736" lane="e_0"/>
        <vehicle id="f2.2" speed="12.313498" pos="1126.983871" lane="e_0"/>
        <vehicle id="f2.3" speed="11.081382" pos="987.313406" lane="e_0"/>
        <vehicle id="f2.4" speed="11.815423" pos="967.152294" lane="e_0"/>
        <vehicle id="f2.5" speed="11.418197" pos="945.956052" lane="e_0"/>
        <vehicle id="f2.6" speed="11.254330" pos="924.532134" lane="e_0"/>
        <vehicle id="f2.7" speed="12.008443" pos="902.689317" lane="e_0"/>
        <vehicle id="f2.8" speed="11.063075" pos="816.096347" lane="e_0"/>
        <vehicle id="f2.9" speed="11.639725" pos="753.163838" lane="e_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="f2.0" speed="12.267853" pos="1181.904345" lane="e_0"/>
        <vehicle id="f2.1" speed="11.409000" pos="1160.435374" lane="e_0"/>
        <vehicle id="f2.10" speed="11.059874" pos="742.938800" lane="e_0"/>
        <vehicle id="f2.11" speed="11.763347" pos="721.603083" lane="e_0"/>
        <vehicle id="f2.2" speed="13.280246" pos="1140.264117" lane="e_0"/>
        <vehicle id="f2.3" speed="11.559841" pos="998.873247" lane="e_0"/>
        <vehicle id="f2.4" speed="11.391545" pos="978.543840" lane="e_0"/>
        <vehicle id="f2.5" speed="11.623811" pos="957.579863" lane="e_0"/>
        <vehicle id="f2.6" speed="11.971252" pos="936.503386" lane="e_0"/>
        <vehicle id="f2.7" speed="11.379019" pos="914.068336" lane="e_0"/>
        <vehicle id="f2.8" speed="11.875083" pos="827.971430" lane="e_0"/>
        <vehicle id="f2.9" speed="11.144758" pos="764.308596" lane="e_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="f2.0" speed="12.265884" pos="1194.170230" lane="e_0"/>
        <vehicle id="f2.1" speed="12.074950" pos="1172.510324" lane="e_0"/>
        <vehicle id="f2.10" speed="11.977547" pos="754.916347" lane="e_0"/>
        <vehicle id="f2.11" speed="10.827478" pos="732.430561" lane="e_0"/>
        <vehicle id="f2.2" speed="11.329956" pos="1151.594074" lane="e_0"/>
        <vehicle id="f2.3" speed="11.068363" pos="1009.941610" lane="e_0"/>
        <vehicle id="f2.4" speed="11.024465" pos="989.568305" lane="e_0"/>
        <vehicle id="f2.5" speed="12.022942" pos="969.602805" lane="e_0"/>
        <vehicle id="f2.6" speed="11.084536" pos="947.587922" lane="e_0"/>
        <vehicle id="f2.7" speed="12.593600" pos="926.661935" lane="e_0"/>
        <vehicle id="f2.8" speed="11.011612" pos="838.983042" lane="e_0"/>
        <vehicle id="f2.9" speed="10.500126" pos="774.808722" lane="e_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="f2.0" speed="12.659009" pos="1206.829238" lane="e_0"/>
        <vehicle id="f2.1" speed="12.304538" pos="1184.814862" lane="e_0"/>
        <vehicle id="f2.10" speed="10.625793" pos="765.542140" lane="e_0"/>
        <vehicle id="f2.11" speed="12.520602" pos="744.951164" lane="e_0"/>
        <vehicle id="f2.2" speed="12.382934" pos="1163.977008" lane="e_0"/>
        <vehicle id="f2.3" speed="11.433696" pos="1021.375305" lane="e_0"/>
        <vehicle id="f2.4" speed="11.233319" pos="1000.801623" lane="e_0"/>
        <vehicle id="f2.5" speed="11.143881" pos="980.746687" lane="e_0"/>
        <vehicle id="f2.6" speed="12.632672" pos="960.220594" lane="e_0"/>
        <vehicle id="f2.7" speed="11.620128" pos="938.282064" lane="e_0"/>
        <vehicle id="f2.8" speed="11.417022" pos="850.400064" lane="e_0"/>
        <vehicle id="f2.9" speed="11.132853" pos="785.941575" lane="e_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="f2.0" speed="12.873674" pos="1219.702912" lane="e_0"/>
        <vehicle id="f2.1" speed="12.518378" pos="1197.333240" lane="e_0"/>
        <vehicle id="f2.10" speed="11.679369" pos="777.221510" lane="e_0"/>
        <vehicle id="f2.11" speed="10.750263" pos="755.701426" lane="e_0"/>
        <vehicle id="f2.2" speed="12.302924" pos="1176.279932" lane="e_0"/>
        <vehicle id="f2.3" speed="12.138813" pos="1033.514118" lane="e_0"/>
        <vehicle id="f2.4" speed="11.511576" pos="1012.313199" lane="e_0"/>
        <vehicle id="f2.5" speed="10.406811" pos="991.153498" lane="e_0"/>
        <vehicle id="f2.6" speed="11.433017" pos="971.653611" lane="e_0"/>
        <vehicle id="f2.7" speed="11.952217" pos="950.234281" lane="e_0"/>
        <vehicle id="f2.8" speed="11.668712" pos="862.068776" lane="e_0"/>
        <vehicle id="f2.9" speed="10.828051" pos="796.769626" lane="e_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="f2.0" speed="12.808194" pos="1232.511107" lane="e_0"/>
        <vehicle id="f2.1" speed="13.126619" pos="1210.459859" lane="e_0"/>
        <vehicle id="f2.10" speed="11.135345" pos="788.356855" lane="e_0"/>
        <vehicle id="f2.11" speed="11.389976" pos="767.091402" lane="e_0"/>
        <vehicle id="f2.2" speed="12.328453" pos="1188.608385" lane="e_0"/>
        <vehicle id="f2.3" speed="11.181934" pos="1044.696053" lane="e_0"/>
        <vehicle id="f2.4" speed="11.875565" pos="1024.188764" lane="e_0"/>
        <vehicle id="f2.5" speed="11.337134" pos="1002.490632" lane="e_0"/>
        <vehicle id="f2.6" speed="10.585258" pos="982.238869" lane="e_0"/>
        <vehicle id="f2.7" speed="12.050053" pos="962.284333" lane="e_0"/>
        <vehicle id="f2.8" speed="12.084784" pos="874.153560" lane="e_0"/>
        <vehicle id="f2.9" speed="10.551456" pos="807.321081" lane="e_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="f2.0" speed="11.949196" pos="1244.460302" lane="e_0"/>
        <vehicle id="f2.1" speed="12.154139" pos="1222.613998" lane="e_0"/>
        <vehicle id="f2.10" speed="9.715719" pos="798.072574" lane="e_0"/>
        <vehicle id="f2.11" speed="10.885832" pos="777.977233" lane="e_0"/>
        <vehicle id="f2.2" speed="12.984297" pos="1201.592682" lane="e_0"/>
        <vehicle id="f2.3" speed="11.296433" pos="1055.992485" lane="e_0"/>
        <vehicle id="f2.4" speed="11.034541" pos="1035.223305" lane="e_0"/>
        <vehicle id="f2.5" speed="11.851981" pos="1014.342613" lane="e_0"/>
        <vehicle id="f2.6" speed="10.613414" pos="992.852283" lane="e_0"/>
        <vehicle id="f2.7" speed="10.664302" pos="972.948635" lane="e_0"/>
        <vehicle id="f2.8" speed="12.150352" pos="886.303912" lane="e_0"/>
        <vehicle id="f2.9" speed="10.523114" pos="817.844195" lane="e_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="f2.0" speed="12.454823" pos="1256.915125" lane="e_0"/>
        <vehicle id="f2.1" speed="12.689114" pos="1235.303112" lane="e_0"/>
        <vehicle id="f2.10" speed="9.824744" pos="807.897319" lane="e_0"/>
        <vehicle id="f2.11" speed="10.479718" pos="788.456951" lane="e_0"/>
        <vehicle id="f2.2" speed="12.395247" pos="1213.987929" lane="e_0"/>
        <vehicle id="f2.3" speed="12.205591" pos="1068.198076" lane="e_0"/>
        <vehicle id="f2.4" speed="11.419050" pos="1046.642355" lane="e_0"/>
        <vehicle id="f2.5" speed="11.326856" pos="1025.669469" lane="e_0"/>
        <vehicle id="f2.6" speed="11.553548" pos="1004.405831" lane="e_0"/>
        <vehicle id="f2.7" speed="10.156106" pos="983.104741" lane="e_0"/>
        <vehicle id="f2.8" speed="11.633444" pos="897.937356" lane="e_0"/>
        <vehicle id="f2.9" speed="10.452202" pos="828.296397" lane="e_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="f2.0" speed="12.682126" pos="1269.597251" lane="e_0"/>
        <vehicle id="f2.1" speed="12.234516" pos="1247.537628" lane="e_0"/>
        <vehicle id="f2.10" speed="11.184929" pos="819.082248" lane="e_0"/>
        <vehicle id="f2.11" speed="9.920318" pos="798.377269" lane="e_0"/>
        <vehicle id="f2.2" speed="12.089686" pos="1226.077614" lane="e_0"/>
        <vehicle id="f2.3" speed="11.744710" pos="1079.942786" lane="e_0"/>
        <vehicle id="f2.4" speed="12.311081" pos="1058.953437" lane="e_0"/>
        <vehicle id="f2.5" speed="10.842440" pos="1036.511909" lane="e_0"/>
        <vehicle id="f2.6" speed="11.060870" pos="1015.466700" lane="e_0"/>
        <vehicle id="f2.7" speed="11.207641" pos="994.312382" lane="e_0"/>
        <vehicle id="f2.8" speed="11.518119" pos="909.455475" lane="e_0"/>
        <vehicle id="f2.9" speed="10.645834" pos="838.942231" lane="e_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="f2.0" speed="13.124019" pos="1282.721270" lane="e_0"/>
        <vehicle id="f2.1" speed="12.768360" pos="1260.305988" lane="e_0"/>
        <vehicle id="f2.10" speed="10.522233" pos="829.604481" lane="e_0"/>
        <vehicle id="f2.11" speed="10.558312" pos="808.935581" lane="e_0"/>
        <vehicle id="f2.2" speed="12.635341" pos="1238.712955" lane="e_0"/>
        <vehicle id="f2.3" speed="11.884439" pos="1091.827225" lane="e_0"/>
        <vehicle id="f2.4" speed="12.308149" pos="1071.261586" lane="e_0"/>
        <vehicle id="f2.5" speed="13.114275" pos="1049.626184" lane="e_0"/>
        <vehicle id="f2.6" speed="11.645063" pos="1027.111763" lane="e_0"/>
        <vehicle id="f2.7" speed="10.800880" pos="1005.113262" lane="e_0"/>
        <vehicle id="f2.8" speed="11.358696" pos="920.814172" lane="e_0"/>
        <vehicle id="f2.9" speed="10.678890" pos="849.621121" lane="e_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="f2.0" speed="12.197003" pos="1294.918273" lane="e_0"/>
        <vehicle id="f2.1" speed="12.369952" pos="1272.675940" lane="e_0"/>
        <vehicle id="f2.10" speed="10.799934" pos="840.404415" lane="e_0"/>
        <vehicle id="f2.11" speed="11.082570" pos="820.018151" lane="e_0"/>
        <vehicle id="f2.2" speed="12.022469" pos="1250.735424" lane="e_0"/>
        <vehicle id="f2.3" speed="11.517807" pos="1103.345032" lane="e_0"/>
        <vehicle id="f2.4" speed="11.517144" pos="1082.778731" lane="e_0"/>
        <vehicle id="f2.5" speed="11.917217" pos="1061.543401" lane="e_0"/>
        <vehicle id="f2.6" speed="12.741536" pos="1039.853299" lane="e_0"/>
        <vehicle id="f2.7" speed="11.367680" pos="1016.480942" lane="e_0"/>
        <vehicle id="f2.8" speed="11.273719" pos="932.087891" lane="e_0"/>
        <vehicle id="f2.9" speed="10.631119" pos="860.252240" lane="e_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="f2.0" speed="12.858477" pos="1307.776750" lane="e_0"/>
        <vehicle id="f2.1" speed="12.459406" pos="1285.135346" lane="e_0"/>
        <vehicle id="f2.10" speed="10.061334" pos="850.465749" lane="e_0"/>
        <vehicle id="f2.11" speed="10.621833" pos="830.639984" lane="e_0"/>
        <vehicle id="f2.2" speed="12.793248" pos="1263.528672" lane="e_0"/>
        <vehicle id="f2.3" speed="12.071961" pos="1115.416992" lane="e_0"/>
        <vehicle id="f2.4" speed="11.706763" pos="1094.485494" lane="e_0"/>
        <vehicle id="f2.5" speed="11.015940" pos="1072.559341" lane="e_0"/>
        <vehicle id="f2.6" speed="12.317360" pos="1052.170659" lane="e_0"/>
        <vehicle id="f2.7" speed="12.925580" pos="1029.406522" lane="e_0"/>
        <vehicle id="f2.8" speed="11.988529" pos="944.076420" lane="e_0"/>
        <vehicle id="f2.9" speed="11.438425" pos="871.690665" lane="e_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="f2.0" speed="12.187788" pos="1319.964538" lane="e_0"/>
        <vehicle id="f2.1" speed="12.785773" pos="1297.921118" lane="e_0"/>
        <vehicle id="f2.10" speed="11.581182" pos="862.046931" lane="e_0"/>
        <vehicle id="f2.11" speed="9.811797" pos="840.451782" lane="e_0"/>
        <vehicle id="f2.2" speed="12.947196" pos="1276.475868" lane="e_0"/>
        <vehicle id="f2.3" speed="11.774256" pos="1127.191249" lane="e_0"/>
        <vehicle id="f2.4" speed="12.175533" pos="1106.661026" lane="e_0"/>
        <vehicle id="f2.5" speed="12.465268" pos="1085.024609" lane="e_0"/>
        <vehicle id="f2.6" speed="11.611013" pos="1063.781673" lane="e_0"/>
        <vehicle id="f2.7" speed="12.426241" pos="1041.832763" lane="e_0"/>
        <vehicle id="f2.8" speed="11.610310" pos="955.686730" lane="e_0"/>
        <vehicle id="f2.9" speed="11.059261" pos="882.749926" lane="e_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="f2.0" speed="12.091104" pos="1332.055642" lane="e_0"/>
        <vehicle id="f2.1" speed="12.296453" pos="1310.217571" lane="e_0"/>
        <vehicle id="f2.10" speed="10.744143" pos="872.791074" lane="e_0"/>
        <vehicle id="f2.11" speed="11.887270" pos="852.339051" lane="e_0"/>
        <vehicle id="f2.2" speed="12.771821" pos="1289.247689" lane="e_0"/>
        <vehicle id="f2.3" speed="11.132032" pos="1138.323281" lane="e_0"/>
        <vehicle id="f2.4" speed="11.131277" pos="1117.792303" lane="e_0"/>
        <vehicle id="f2.5" speed="12.111349" pos="1097.135957" lane="e_0"/>
        <vehicle id="f2.6" speed="11.632458" pos="1075.414131" lane="e_0"/>
        <vehicle id="f2.7" speed="11.827426" pos="1053.660189" lane="e_0"/>
        <vehicle id="f2.8" speed="12.142994" pos="967.829725" lane="e_0"/>
        <vehicle id="f2.9" speed="10.596011" pos="893.345938" lane="e_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="f2.0" speed="12.404944" pos="1344.460586" lane="e_0"/>
        <vehicle id="f2.1" speed="12.665540" pos="1322.883111" lane="e_0"/>
        <vehicle id="f2.10" speed="10.368737" pos="883.159811" lane="e_0"/>
        <vehicle id="f2.11" speed="11.202916" pos="863.541967" lane="e_0"/>
        <vehicle id="f2.2" speed="12.063203" pos="1301.310892" lane="e_0"/>
        <vehicle id="f2.3" speed="12.202451" pos="1150.525731" lane="e_0"/>
        <vehicle id="f2.4" speed="11.217984" pos="1129.010287" lane="e_0"/>
        <vehicle id="f2.5" speed="10.824288" pos="1107.960246" lane="e_0"/>
        <vehicle id="f2.6" speed="11.794439" pos="1087.208570" lane="e_0"/>
        <vehicle id="f2.7" speed="11.699550" pos="1065.359740" lane="e_0"/>
        <vehicle id="f2.8" speed="11.426755" pos="979.256480" lane="e_0"/>
        <vehicle id="f2.9" speed="10.820357" pos="904.166295" lane="e_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="f2.0" speed="11.997791" pos="1356.458377" lane="e_0"/>
        <vehicle id="f2.1" speed="12.784838" pos="1335.667949" lane="e_0"/>
        <vehicle id="f2.10" speed="10.994139" pos="894.153950" lane="e_0"/>
        <vehicle id="f2.11" speed="10.382722" pos="873.924689" lane="e_0"/>
        <vehicle id="f2.2" speed="12.331657" pos="1313.642549" lane="e_0"/>
        <vehicle id="f2.3" speed="12.220960" pos="1162.746691" lane="e_0"/>
        <vehicle id="f2.4" speed="11.531847" pos="1140.542134" lane="e_0"/>
        <vehicle id="f2.5" speed="11.539239" pos="1119.499485" lane="e_0"/>
        <vehicle id="f2.6" speed="10.842570" pos="1098.051140" lane="e_0"/>
        <vehicle id="f2.7" speed="11.878677" pos="1077.238416" lane="e_0"/>
        <vehicle id="f2.8" speed="11.430287" pos="990.686767" lane="e_0"/>
        <vehicle id="f2.9" speed="11.225744" pos="915.392039" lane="e_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="f2.0" speed="13.053584" pos="1369.511961" lane="e_0"/>
        <vehicle id="f2.1" speed="11.252930" pos="1346.920879" lane="e_0"/>
        <vehicle id="f2.10" speed="11.675511" pos="905.829462" lane="e_0"/>
        <vehicle id="f2.11" speed="10.763467" pos="884.688156" lane="e_0"/>
        <vehicle id="f2.2" speed="12.420376" pos="1326.062925" lane="e_0"/>
        <vehicle id="f2.3" speed="11.787136" pos="1174.533827" lane="e_0"/>
        <vehicle id="f2.4" speed="12.222688" pos="1152.764822" lane="e_0"/>
        <vehicle id="f2.5" speed="11.533595" pos="1131.033080" lane="e_0"/>
        <vehicle id="f2.6" speed="11.755758" pos="1109.806898" lane="e_0"/>
        <vehicle id="f2.7" speed="10.646872" pos="1087.885288" lane="e_0"/>
        <vehicle id="f2.8" speed="11.074312" pos="1001.761080" lane="e_0"/>
        <vehicle id="f2.9" speed="11.220155" pos="926.612194" lane="e_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="f2.0" speed="12.491204" pos="1382.003165" lane="e_0"/>
        <vehicle id="f2.1" speed="12.553240" pos="1359.474119" lane="e_0"/>
        <vehicle id="f2.10" speed="10.907755" pos="916.737216" lane="e_0"/>
        <vehicle id="f2.11" speed="11.994725" pos="896.682881" lane="e_0"/>
        <vehicle id="f2.2" speed="11.047337" pos="1337.110262" lane="e_0"/>
        <vehicle id="f2.3" speed="11.005491" pos="1185.539319" lane="e_0"/>
        <vehicle id="f2.4" speed="11.578679" pos="1164.343501" lane="e_0"/>
        <vehicle id="f2.5" speed="12.700844" pos="1143.733924" lane="e_0"/>
        <vehicle id="f2.6" speed="11.666973" pos="1121.473871" lane="e_0"/>
        <vehicle id="f2.7" speed="11.439478" pos="1099.324766" lane="e_0"/>
        <vehicle id="f2.8" speed="11.163206" pos="1012.924286" lane="e_0"/>
        <vehicle id="f2.9" speed="11.095910" pos="937.708104" lane="e_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="f2.0" speed="13.085780" pos="1395.088945" lane="e_0"/>
        <vehicle id="f2.1" speed="12.739942" pos="1372.214061" lane="e_0"/>
        <vehicle id="f2.10" speed="11.133691" pos="927.870907" lane="e_0"/>
        <vehicle id="f2.11" speed="11.144092" pos="907.826973" lane="e_0"/>
        <vehicle id="f2.2" speed="13.263493" pos="1350.373754" lane="e_0"/>
        <vehicle id="f2.3" speed="10.965826" pos="1196.505144" lane="e_0"/>
        <vehicle id="f2.4" speed="11.094886" pos="1175.438387" lane="e_0"/>
        <vehicle id="f2.5" speed="11.448242" pos="1155.182165" lane="e_0"/>
        <vehicle id="f2.6" speed="12.935276" pos="1134.409147" lane="e_0"/>
        <vehicle id="f2.7" speed="12.233306" pos="1111.558072" lane="e_0"/>
        <vehicle id="f2.8" speed="11.986055" pos="1024.910341" lane="e_0"/>
        <vehicle id="f2.9" speed="10.912240" pos="948.620344" lane="e_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="f2.0" speed="12.727855" pos="1407.816800" lane="e_0"/>
        <vehicle id="f2.1" speed="13.662739" pos="1385.876800" lane="e_0"/>
        <vehicle id="f2.10" speed="10.784004" pos="938.654911" lane="e_0"/>
        <vehicle id="f2.11" speed="10.770301" pos="918.597275" lane="e_0"/>
        <vehicle id="f2.2" speed="12.574621" pos="1362.948375" lane="e_0"/>
        <vehicle id="f2.3" speed="12.072324" pos="1208.577469" lane="e_0"/>
        <vehicle id="f2.4" speed="11.234315" pos="1186.672702" lane="e_0"/>
        <vehicle id="f2.5" speed="11.481872" pos="1166.664037" lane="e_0"/>
        <vehicle id="f2.6" speed="11.295971" pos="1145.705118" lane="e_0"/>
        <vehicle id="f2.7" speed="13.482683" pos="1125.040756" lane="e_0"/>
        <vehicle id="f2.8" speed="11.737534" pos="1036.647875" lane="e_0"/>
        <vehicle id="f2.9" speed="11.555186" pos="960.175530" lane="e_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="f2.0" speed="12.937800" pos="1420.754600" lane="e_0"/>
        <vehicle id="f2.1" speed="13.061793" pos="1398.938592" lane="e_0"/>
        <vehicle id="f2.10" speed="11.111620" pos="949.766531" lane="e_0"/>
        <vehicle id="f2.11" speed="11.150866" pos="929.748141" lane="e_0"/>
        <vehicle id="f2.2" speed="13.198458" pos="1376.146834" lane="e_0"/>
        <vehicle id="f2.3" speed="11.790501" pos="1220.367969" lane="e_0"/>
        <vehicle id="f2.4" speed="12.314312" pos="1198.987014" lane="e_0"/>
        <vehicle id="f2.5" speed="10.492940" pos="1177.156977" lane="e_0"/>
        <vehicle id="f2.6" speed="11.003941" pos="1156.709059" lane="e_0"/>
        <vehicle id="f2.7" speed="11.302285" pos="1136.343040" lane="e_0"/>
        <vehicle id="f2.8" speed="11.588118" pos="1048.235993" lane="e_0"/>
        <vehicle id="f2.9" speed="10.867836" pos="971.043365" lane="e_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="f2.0" speed="12.389371" pos="1433.143971" lane="e_0"/>
        <vehicle id="f2.1" speed="13.146893" pos="1412.085485" lane="e_0"/>
        <vehicle id="f2.10" speed="11.795823" pos="961.562354" lane="e_0"/>
        <vehicle id="f2.11" speed="11.464897" pos="941.213037" lane="e_0"/>
        <vehicle id="f2.2" speed="13.437582" pos="1389.584416" lane="e_0"/>
        <vehicle id="f2.3" speed="12.186739" pos="1232.554708" lane="e_0"/>
        <vehicle id="f2.4" speed="11.418658" pos="1210.405671" lane="e_0"/>
        <vehicle id="f2.5" speed="12.766272" pos="1189.923248" lane="e_0"/>
        <vehicle id="f2.6" speed="10.862325" pos="1167.571384" lane="e_0"/>
        <vehicle id="f2.7" speed="11.262133" pos="1147.605173" lane="e_0"/>
        <vehicle id="f2.8" speed="11.806020" pos="1060.042013" lane="e_0"/>
        <vehicle id="f2.9" speed="11.505547" pos="982.548913" lane="e_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="f2.0" speed="12.458557" pos="1445.602528" lane="e_0"/>
        <vehicle id="f2.1" speed="12.621916" pos="1424.707401" lane="e_0"/>
        <vehicle id="f2.10" speed="11.736422" pos="973.298776" lane="e_0"/>
        <vehicle id="f2.11" speed="11.249141" pos="952.462178" lane="e_0"/>
        <vehicle id="f2.2" speed="13.003713" pos="1402.588129" lane="e_0"/>
        <vehicle id="f2.3" speed="11.640856" pos="1244.195563" lane="e_0"/>
        <vehicle id="f2.4" speed="12.471579" pos="1222.877251" lane="e_0"/>
        <vehicle id="f2.5" speed="11.671346" pos="1201.594594" lane="e_0"/>
        <vehicle id="f2.6" speed="12.298653" pos="1179.870037" lane="e_0"/>
        <vehicle id="f2.7" speed="10.923069" pos="1158.528243" lane="e_0"/>
        <vehicle id="f2.8" speed="12.090552" pos="1072.132565" lane="e_0"/>
        <vehicle id="f2.9" speed="11.081219" pos="993.630131" lane="e_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="f2.0" speed="12.753829" pos="1458.356357" lane="e_0"/>
        <vehicle id="f2.1" speed="12.719308" pos="1437.426709" lane="e_0"/>
        <vehicle id="f2.10" speed="11.460193" pos="984.758969" lane="e_0"/>
        <vehicle id="f2.11" speed="11.072346" pos="963.534524" lane="e_0"/>
        <vehicle id="f2.2" speed="13.167390" pos="1415.755519" lane="e_0"/>
        <vehicle id="f2.3" speed="11.200634" pos="1255.396198" lane="e_0"/>
        <vehicle id="f2.4" speed="11.740852" pos="1234.618103" lane="e_0"/>
        <vehicle id="f2.5" speed="12.092001" pos="1213.686595" lane="e_0"/>
        <vehicle id="f2.6" speed="11.627962" pos="1191.498000" lane="e_0"/>
        <vehicle id="f2.7" speed="12.706414" pos="1171.234656" lane="e_0"/>
        <vehicle id="f2.8" speed="11.592771" pos="1083.725336" lane="e_0"/>
        <vehicle id="f2.9" speed="10.600009" pos="1004.230140" lane="e_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="f2.0" speed="12.681415" pos="1471.037772" lane="e_0"/>
        <vehicle id="f2.1" speed="12.899368" pos="1450.326077" lane="e_0"/>
        <vehicle id="f2.10" speed="9.774595" pos="994.533564" lane="e_0"/>
        <vehicle id="f2.11" speed="11.942456" pos="975.476981" lane="e_0"/>
        <vehicle id="f2.2" speed="13.199562" pos="1428.955081" lane="e_0"/>
        <vehicle id="f2.3" speed="11.879927" pos="1267.276125" lane="e_0"/>
        <vehicle id="f2.4" speed="10.763997" pos="1245.382099" lane="e_0"/>
        <vehicle id="f2.5" speed="11.256009" pos="1224.942604" lane="e_0"/>
        <vehicle id="f2.6" speed="12.847327" pos="1204.345327" lane="e_0"/>
        <vehicle id="f2.7" speed="11.033352" pos="1182.268008" lane="e_0"/>
        <vehicle id="f2.8" speed="11.481463" pos="1095.206800" lane="e_0"/>
        <vehicle id="f2.9" speed="11.495784" pos="1015.725924" lane="e_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="f2.0" speed="12.474319" pos="1483.512092" lane="e_0"/>
        <vehicle id="f2.1" speed="12.376228" pos="1462.702305" lane="e_0"/>
        <vehicle id="f2.10" speed="11.290971" pos="1005.824536" lane="e_0"/>
        <vehicle id="f2.11" speed="9.396546" pos="984.873527" lane="e_0"/>
        <vehicle id="f2.2" speed="12.021656" pos="1440.976737" lane="e_0"/>
        <vehicle id="f2.3" speed="11.609988" pos="1278.886113" lane="e_0"/>
        <vehicle id="f2.4" speed="12.410675" pos="1257.792775" lane="e_0"/>
        <vehicle id="f2.5" speed="10.685098" pos="1235.627702" lane="e_0"/>
        <vehicle id="f2.6" speed="10.881490" pos="1215.226817" lane="e_0"/>
        <vehicle id="f2.7" speed="12.944070" pos="1195.212078" lane="e_0"/>
        <vehicle id="f2.8" speed="11.567280" pos="1106.774079" lane="e_0"/>
        <vehicle id="f2.9" speed="11.134366" pos="1026.860290" lane="e_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="f2.0" speed="13.090843" pos="1496.602935" lane="e_0"/>
        <vehicle id="f2.1" speed="12.704787" pos="1475.407092" lane="e_0"/>
        <vehicle id="f2.10" speed="10.959994" pos="1016.784530" lane="e_0"/>
        <vehicle id="f2.11" speed="11.304799" pos="996.178325" lane="e_0"/>
        <vehicle id="f2.2" speed="12.800281" pos="1453.777018" lane="e_0"/>
        <vehicle id="f2.3" speed="11.911700" pos="1290.797813" lane="e_0"/>
        <vehicle id="f2.4" speed="12.097720" pos="1269.890494" lane="e_0"/>
        <vehicle id="f2.5" speed="12.234453" pos="1247.862155" lane="e_0"/>
        <vehicle id="f2.6" speed="10.530046" pos="1225.756862" lane="e_0"/>
        <vehicle id="f2.7" speed="10.261804" pos="1205.473882" lane="e_0"/>
        <vehicle id="f2.8" speed="11.160152" pos="1117.934231" lane="e_0"/>
        <vehicle id="f2.9" speed="11.070480" pos="1037.930770" lane="e_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="f2.0" speed="13.132273" pos="1509.735208" lane="e_0"/>
        <vehicle id="f2.1" speed="13.152853" pos="1488.559945" lane="e_0"/>
        <vehicle id="f2.10" speed="10.970107" pos="1027.754637" lane="e_0"/>
        <vehicle id="f2.11" speed="11.184595" pos="1007.362920" lane="e_0"/>
        <vehicle id="f2.2" speed="12.052170" pos="1465.829187" lane="e_0"/>
        <vehicle id="f2.3" speed="11.658232" pos="1302.456045" lane="e_0"/>
        <vehicle id="f2.4" speed="11.949516" pos="1281.840010" lane="e_0"/>
        <vehicle id="f2.5" speed="12.215190" pos="1260.077346" lane="e_0"/>
        <vehicle id="f2.6" speed="12.508087" pos="1238.264949" lane="e_0"/>
        <vehicle id="f2.7" speed="10.965479" pos="1216.439361" lane="e_0"/>
        <vehicle id="f2.8" speed="12.121595" pos="1130.055826" lane="e_0"/>
        <vehicle id="f2.9" speed="11.385645" pos="1049.316415" lane="e_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="f2.0" speed="12.934918" pos="1522.670126" lane="e_0"/>
        <vehicle id="f2.1" speed="13.286844" pos="1501.846789" lane="e_0"/>
        <vehicle id="f2.10" speed="11.974175" pos="1039.728811" lane="e_0"/>
        <vehicle id="f2.11" speed="10.452625" pos="1017.815545" lane="e_0"/>
        <vehicle id="f2.2" speed="13.025711" pos="1478.854899" lane="e_0"/>
        <vehicle id="f2.3" speed="11.821165" pos="1314.277210" lane="e_0"/>
        <vehicle id="f2.4" speed="11.050910" pos="1292.890920" lane="e_0"/>
        <vehicle id="f2.5" speed="12.445349" pos="1272.522695" lane="e_0"/>
        <vehicle id="f2.6" speed="12.797960" pos="1251.062909" lane="e_0"/>
        <vehicle id="f2.7" speed="12.687841" pos="1229.127201" lane="e_0"/>
        <vehicle id="f2.8" speed="11.561989" pos="1141.617815" lane="e_0"/>
        <vehicle id="f2.9" speed="11.579970" pos="1060.896385" lane="e_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="f2.0" speed="12.726082" pos="1535.396208" lane="e_0"/>
        <vehicle id="f2.1" speed="12.292388" pos="1514.139176" lane="e_0"/>
        <vehicle id="f2.10" speed="11.516045" pos="1051.244857" lane="e_0"/>
        <vehicle id="f2.11" speed="12.088633" pos="1029.904178" lane="e_0"/>
        <vehicle id="f2.2" speed="13.274984" pos="1492.129882" lane="e_0"/>
        <vehicle id="f2.3" speed="11.357035" pos="1325.634245" lane="e_0"/>
        <vehicle id="f2.4" speed="12.047571" pos="1304.938491" lane="e_0"/>
        <vehicle id="f2.5" speed="10.630426" pos="1283.153121" lane="e_0"/>
        <vehicle id="f2.6" speed="12.106359" pos="1263.169268" lane="e_0"/>
        <vehicle id="f2.7" speed="12.695568" pos="1241.822769" lane="e_0"/>
        <vehicle id="f2.8" speed="11.634468" pos="1153.252283" lane="e_0"/>
        <vehicle id="f2.9" speed="11.622665" pos="1072.519050" lane="e_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="f2.0" speed="12.214018" pos="1547.610226" lane="e_0"/>
        <vehicle id="f2.1" speed="12.306505" pos="1526.445681" lane="e_0"/>
        <vehicle id="f2.10" speed="11.900827" pos="1063.145683" lane="e_0"/>
        <vehicle id="f2.11" speed="11.818583" pos="1041.722761" lane="e_0"/>
        <vehicle id="f2.2" speed="12.305958" pos="1504.435840" lane="e_0"/>
        <vehicle id="f2.3" speed="11.270797" pos="1336.905042" lane="e_0"/>
        <vehicle id="f2.4" speed="11.207112" pos="1316.145603" lane="e_0"/>
        <vehicle id="f2.5" speed="12.232014" pos="1295.385134" lane="e_0"/>
        <vehicle id="f2.6" speed="10.514105" pos="1273.683373" lane="e_0"/>
        <vehicle id="f2.7" speed="12.520217" pos="1254.342987" lane="e_0"/>
        <vehicle id="f2.8" speed="11.765521" pos="1165.017804" lane="e_0"/>
        <vehicle id="f2.9" speed="11.366752" pos="1083.885802" lane="e_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="f2.0" speed="12.002345" pos="1559.612571" lane="e_0"/>
        <vehicle id="f2.1" speed="11.857501" pos="1538.303182" lane="e_0"/>
        <vehicle id="f2.10" speed="10.777075" pos="1073.922758" lane="e_0"/>
        <vehicle id="f2.11" speed="12.266130" pos="1053.988891" lane="e_0"/>
        <vehicle id="f2.2" speed="12.250795" pos="1516.686636" lane="e_0"/>
        <vehicle id="f2.3" speed="11.497856" pos="1348.402898" lane="e_0"/>
        <vehicle id="f2.4" speed="11.615685" pos="1327.761288" lane="e_0"/>
        <vehicle id="f2.5" speed="11.428305" pos="1306.813439" lane="e_0"/>
        <vehicle id="f2.6" speed="12.240541" pos="1285.923914" lane="e_0"/>
        <vehicle id="f2.7" speed="9.673396" pos="1264.016382" lane="e_0"/>
        <vehicle id="f2.8" speed="11.828472" pos="1176.846276" lane="e_0"/>
        <vehicle id="f2.9" speed="10.948154" pos="1094.833956" lane="e_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="f2.0" speed="13.162092" pos="1572.774664" lane="e_0"/>
        <vehicle id="f2.1" speed="12.472043" pos="1550.775225" lane="e_0"/>
        <vehicle id="f2.10" speed="11.654581" pos="1085.577339" lane="e_0"/>
        <vehicle id="f2.11" speed="10.958382" pos="1064.947273" lane="e_0"/>
        <vehicle id="f2.2" speed="12.317250" pos="1529.003886" lane="e_0"/>
        <vehicle id="f2.3" speed="12.041151" pos="1360.444049" lane="e_0"/>
        <vehicle id="f2.4" speed="11.570477" pos="1339.331765" lane="e_0"/>
        <vehicle id="f2.5" speed="11.906328" pos="1318.719767" lane="e_0"/>
        <vehicle id="f2.6" speed="11.447559" pos="1297.371473" lane="e_0"/>
        <vehicle id="f2.7" speed="12.064510" pos="1276.080893" lane="e_0"/>
        <vehicle id="f2.8" speed="11.151862" pos="1187.998138" lane="e_0"/>
        <vehicle id="f2.9" speed="11.493124" pos="1106.327080" lane="e_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="f2.0" speed="12.124263" pos="1584.898926" lane="e_0"/>
        <vehicle id="f2.1" speed="13.355270" pos="1564.130495" lane="e_0"/>
        <vehicle id="f2.10" speed="11.172279" pos="1096.749619" lane="e_0"/>
        <vehicle id="f2.11" speed="10.868984" pos="1075.816257" lane="e_0"/>
        <vehicle id="f2.2" speed="12.999125" pos="1542.003011" lane="e_0"/>
        <vehicle id="f2.3" speed="11.074073" pos="1371.518122" lane="e_0"/>
        <vehicle id="f2.4" speed="11.469521" pos="1350.801285" lane="e_0"/>
        <vehicle id="f2.5" speed="11.979680" pos="1330.699447" lane="e_0"/>
        <vehicle id="f2.6" speed="12.486190" pos="1309.857663" lane="e_0"/>
        <vehicle id="f2.7" speed="11.546368" pos="1287.627261" lane="e_0"/>
        <vehicle id="f2.8" speed="12.234210" pos="1200.232348" lane="e_0"/>
        <vehicle id="f2.9" speed="11.202145" pos="1117.529225" lane="e_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="f2.0" speed="11.875455" pos="1596.774381" lane="e_0"/>
        <vehicle id="f2.1" speed="12.359668" pos="1576.490163" lane="e_0"/>
        <vehicle id="f2.10" speed="10.626711" pos="1107.376330" lane="e_0"/>
        <vehicle id="f2.11" speed="11.590366" pos="1087.406624" lane="e_0"/>
        <vehicle id="f2.2" speed="12.543663" pos="1554.546674" lane="e_0"/>
        <vehicle id="f2.3" speed="11.722656" pos="1383.240778" lane="e_0"/>
        <vehicle id="f2.4" speed="11.039196" pos="1361.840482" lane="e_0"/>
        <vehicle id="f2.5" speed="10.586315" pos="1341.285762" lane="e_0"/>
        <vehicle id="f2.6" speed="11.240767" pos="1321.098430" lane="e_0"/>
        <vehicle id="f2.7" speed="12.108769" pos="1299.736029" lane="e_0"/>
        <vehicle id="f2.8" speed="12.251035" pos="1212.483383" lane="e_0"/>
        <vehicle id="f2.9" speed="10.673467" pos="1128.202692" lane="e_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="f2.0" speed="12.533914" pos="1609.308295" lane="e_0"/>
        <vehicle id="f2.1" speed="11.955889" pos="1588.446052" lane="e_0"/>
        <vehicle id="f2.10" speed="10.937827" pos="1118.314157" lane="e_0"/>
        <vehicle id="f2.11" speed="10.876737" pos="1098.283361" lane="e_0"/>
        <vehicle id="f2.2" speed="12.114177" pos="1566.660851" lane="e_0"/>
        <vehicle id="f2.3" speed="11.370632" pos="1394.611410" lane="e_0"/>
        <vehicle id="f2.4" speed="11.381083" pos="1373.221564" lane="e_0"/>
        <vehicle id="f2.5" speed="10.502515" pos="1351.788277" lane="e_0"/>
        <vehicle id="f2.6" speed="10.352326" pos="1331.450756" lane="e_0"/>
        <vehicle id="f2.7" speed="11.390520" pos="1311.126549" lane="e_0"/>
        <vehicle id="f2.8" speed="11.562377" pos="1224.045760" lane="e_0"/>
        <vehicle id="f2.9" speed="10.992565" pos="1139.195257" lane="e_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="f2.0" speed="12.081730" pos="1621.390024" lane="e_0"/>
        <vehicle id="f2.1" speed="11.809349" pos="1600.255401" lane="e_0"/>
        <vehicle id="f2.10" speed="10.831288" pos="1129.145445" lane="e_0"/>
        <vehicle id="f2.11" speed="11.153351" pos="1109.436711" lane="e_0"/>
        <vehicle id="f2.2" speed="12.465392" pos="1579.126243" lane="e_0"/>
        <vehicle id="f2.3" speed="11.996711" pos="1406.608121" lane="e_0"/>
        <vehicle id="f2.4" speed="10.951644" pos="1384.173208" lane="e_0"/>
        <vehicle id="f2.5" speed="11.810701" pos="1363.598978" lane="e_0"/>
        <vehicle id="f2.6" speed="10.356279" pos="1341.807035" lane="e_0"/>
        <vehicle id="f2.7" speed="10.622886" pos="1321.749435" lane="e_0"/>
        <vehicle id="f2.8" speed="11.998566" pos="1236.044326" lane="e_0"/>
        <vehicle id="f2.9" speed="11.075768" pos="1150.271024" lane="e_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="f2.0" speed="12.483095" pos="1633.873119" lane="e_0"/>
        <vehicle id="f2.1" speed="12.449740" pos="1612.705141" lane="e_0"/>
        <vehicle id="f2.10" speed="10.713753" pos="1139.859198" lane="e_0"/>
        <vehicle id="f2.11" speed="10.664621" pos="1120.101333" lane="e_0"/>
        <vehicle id="f2.2" speed="11.496220" pos="1590.622462" lane="e_0"/>
        <vehicle id="f2.3" speed="11.446062" pos="1418.054183" lane="e_0"/>
        <vehicle id="f2.4" speed="11.936255" pos="1396.109463" lane="e_0"/>
        <vehicle id="f2.5" speed="11.283620" pos="1374.882598" lane="e_0"/>
        <vehicle id="f2.6" speed="12.523971" pos="1354.331006" lane="e_0"/>
        <vehicle id="f2.7" speed="10.334110" pos="1332.083545" lane="e_0"/>
        <vehicle id="f2.8" speed="11.599990" pos="1247.644316" lane="e_0"/>
        <vehicle id="f2.9" speed="11.534989" pos="1161.806014" lane="e_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="f2.0" speed="12.755052" pos="1646.628171" lane="e_0"/>
        <vehicle id="f2.1" speed="12.185357" pos="1624.890497" lane="e_0"/>
        <vehicle id="f2.10" speed="11.791666" pos="1151.650864" lane="e_0"/>
        <vehicle id="f2.11" speed="9.941175" pos="1130.042508" lane="e_0"/>
        <vehicle id="f2.2" speed="12.388338" pos="1603.010800" lane="e_0"/>
        <vehicle id="f2.3" speed="12.172497" pos="1430.226680" lane="e_0"/>
        <vehicle id="f2.4" speed="11.965282" pos="1408.074745" lane="e_0"/>
        <vehicle id="f2.5" speed="12.095206" pos="1386.977804" lane="e_0"/>
        <vehicle id="f2.6" speed="11.282062" pos="1365.613068" lane="e_0"/>
        <vehicle id="f2.7" speed="12.759371" pos="1344.842915" lane="e_0"/>
        <vehicle id="f2.8" speed="11.544741" pos="1259.189057" lane="e_0"/>
        <vehicle id="f2.9" speed="11.653274" pos="1173.459287" lane="e_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="f2.0" speed="12.909637" pos="1659.537809" lane="e_0"/>
        <vehicle id="f2.1" speed="12.829866" pos="1637.720363" lane="e_0"/>
        <vehicle id="f2.10" speed="12.386285" pos="1164.037149" lane="e_0"/>
        <vehicle id="f2.11" speed="11.766845" pos="1141.809353" lane="e_0"/>
        <vehicle id="f2.2" speed="12.026527" pos="1615.037327" lane="e_0"/>
        <vehicle id="f2.3" speed="11.187031" pos="1441.413711" lane="e_0"/>
        <vehicle id="f2.4" speed="12.820139" pos="1420.894884" lane="e_0"/>
        <vehicle id="f2.5" speed="12.177802" pos="1399.155606" lane="e_0"/>
        <vehicle id="f2.6" speed="12.504244" pos="1378.117312" lane="e_0"/>
        <vehicle id="f2.7" speed="11.058472" pos="1355.901387" lane="e_0"/>
        <vehicle id="f2.8" speed="12.254401" pos="1271.443458" lane="e_0"/>
        <vehicle id="f2.9" speed="10.747365" pos="1184.206652" lane="e_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="f2.0" speed="12.556771" pos="1672.094580" lane="e_0"/>
        <vehicle id="f2.1" speed="12.765524" pos="1650.485888" lane="e_0"/>
        <vehicle id="f2.10" speed="10.417977" pos="1174.455126" lane="e_0"/>
        <vehicle id="f2.11" speed="11.911921" pos="1153.721273" lane="e_0"/>
        <vehicle id="f2.2" speed="12.797510" pos="1627.834837" lane="e_0"/>
        <vehicle id="f2.3" speed="11.704475" pos="1453.118186" lane="e_0"/>
        <vehicle id="f2.4" speed="10.764720" pos="1431.659604" lane="e_0"/>
        <vehicle id="f2.5" speed="12.839324" pos="1411.994929" lane="e_0"/>
        <vehicle id="f2.6" speed="12.492257" pos="1390.609569" lane="e_0"/>
        <vehicle id="f2.7" speed="12.032749" pos="1367.934137" lane="e_0"/>
        <vehicle id="f2.8" speed="11.151979" pos="1282.595437" lane="e_0"/>
        <vehicle id="f2.9" speed="10.655856" pos="1194.862508" lane="e_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="f2.0" speed="12.640813" pos="1684.735393" lane="e_0"/>
        <vehicle id="f2.1" speed="12.912158" pos="1663.398046" lane="e_0"/>
        <vehicle id="f2.10" speed="10.201647" pos="1184.656773" lane="e_0"/>
        <vehicle id="f2.11" speed="10.392812" pos="1164.114086" lane="e_0"/>
        <vehicle id="f2.2" speed="12.332455" pos="1640.167292" lane="e_0"/>
        <vehicle id="f2.3" speed="11.289740" pos="1464.407926" lane="e_0"/>
        <vehicle id="f2.4" speed="11.167302" pos="1442.826906" lane="e_0"/>
        <vehicle id="f2.5" speed="10.011196" pos="1422.006125" lane="e_0"/>
        <vehicle id="f2.6" speed="12.921167" pos="1403.530736" lane="e_0"/>
        <vehicle id="f2.7" speed="13.150712" pos="1381.084849" lane="e_0"/>
        <vehicle id="f2.8" speed="11.764928" pos="1294.360365" lane="e_0"/>
        <vehicle id="f2.9" speed="11.649216" pos="1206.511723" lane="e_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="f2.0" speed="12.233811" pos="1696.969204" lane="e_0"/>
        <vehicle id="f2.1" speed="12.292509" pos="1675.690555" lane="e_0"/>
        <vehicle id="f2.10" speed="11.511396" pos="1196.168169" lane="e_0"/>
        <vehicle id="f2.11" speed="10.935574" pos="1175.049660" lane="e_0"/>
        <vehicle id="f2.2" speed="13.700994" pos="1653.868287" lane="e_0"/>
        <vehicle id="f2.3" speed="11.145491" pos="1475.553417" lane="e_0"/>
        <vehicle id="f2.4" speed="11.203865" pos="1454.030771" lane="e_0"/>
        <vehicle id="f2.5" speed="11.703091" pos="1433.709216" lane="e_0"/>
        <vehicle id="f2.6" speed="9.255937" pos="1412.786673" lane="e_0"/>
        <vehicle id="f2.7" speed="12.537958" pos="1393.622806" lane="e_0"/>
        <vehicle id="f2.8" speed="11.282272" pos="1305.642638" lane="e_0"/>
        <vehicle id="f2.9" speed="11.473545" pos="1217.985269" lane="e_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="f2.0" speed="12.099215" pos="1709.068419" lane="e_0"/>
        <vehicle id="f2.1" speed="12.534878" pos="1688.225434" lane="e_0"/>
        <vehicle id="f2.10" speed="12.010008" pos="1208.178177" lane="e_0"/>
        <vehicle id="f2.11" speed="11.073073" pos="1186.122733" lane="e_0"/>
        <vehicle id="f2.2" speed="12.726436" pos="1666.594723" lane="e_0"/>
        <vehicle id="f2.3" speed="11.180921" pos="1486.734338" lane="e_0"/>
        <vehicle id="f2.4" speed="11.797810" pos="1465.828581" lane="e_0"/>
        <vehicle id="f2.5" speed="10.878005" pos="1444.587221" lane="e_0"/>
        <vehicle id="f2.6" speed="11.032051" pos="1423.818724" lane="e_0"/>
        <vehicle id="f2.7" speed="9.378262" pos="1403.001068" lane="e_0"/>
        <vehicle id="f2.8" speed="11.077699" pos="1316.720337" lane="e_0"/>
        <vehicle id="f2.9" speed="11.269181" pos="1229.254450" lane="e_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="f2.0" speed="12.407088" pos="1721.475507" lane="e_0"/>
        <vehicle id="f2.1" speed="12.003293" pos="1700.228727" lane="e_0"/>
        <vehicle id="f2.10" speed="11.226547" pos="1219.404724" lane="e_0"/>
        <vehicle id="f2.11" speed="12.466362" pos="1198.589095" lane="e_0"/>
        <vehicle id="f2.2" speed="12.178613" pos="1678.773335" lane="e_0"/>
        <vehicle id="f2.3" speed="11.178289" pos="1497.912627" lane="e_0"/>
        <vehicle id="f2.4" speed="11.334666" pos="1477.163247" lane="e_0"/>
        <vehicle id="f2.5" speed="11.874451" pos="1456.461672" lane="e_0"/>
        <vehicle id="f2.6" speed="10.746585" pos="1434.565309" lane="e_0"/>
        <vehicle id="f2.7" speed="11.303558" pos="1414.304627" lane="e_0"/>
        <vehicle id="f2.8" speed="11.088357" pos="1327.808694" lane="e_0"/>
        <vehicle id="f2.9" speed="11.134177" pos="1240.388628" lane="e_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="f2.0" speed="12.470172" pos="1733.945679" lane="e_0"/>
        <vehicle id="f2.1" speed="11.881427" pos="1712.110153" lane="e_0"/>
        <vehicle id="f2.10" speed="11.225671" pos="1230.630395" lane="e_0"/>
        <vehicle id="f2.11" speed="11.215955" pos="1209.805050" lane="e_0"/>
        <vehicle id="f2.2" speed="12.083291" pos="1690.856626" lane="e_0"/>
        <vehicle id="f2.3" speed="11.586331" pos="1509.498958" lane="e_0"/>
        <vehicle id="f2.4" speed="11.117587" pos="1488.280834" lane="e_0"/>
        <vehicle id="f2.5" speed="11.654759" pos="1468.116432" lane="e_0"/>
        <vehicle id="f2.6" speed="12.252784" pos="1446.818093" lane="e_0"/>
        <vehicle id="f2.7" speed="10.248171" pos="1424.552797" lane="e_0"/>
        <vehicle id="f2.8" speed="11.748998" pos="1339.557692" lane="e_0"/>
        <vehicle id="f2.9" speed="11.236602" pos="1251.625230" lane="e_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="f2.0" speed="13.085282" pos="1747.030961" lane="e_0"/>
        <vehicle id="f2.1" speed="11.913209" pos="1724.023363" lane="e_0"/>
        <vehicle id="f2.10" speed="11.039299" pos="1241.669694" lane="e_0"/>
        <vehicle id="f2.11" speed="11.489852" pos="1221.294902" lane="e_0"/>
        <vehicle id="f2.2" speed="12.207394" pos="1703.064020" lane="e_0"/>
        <vehicle id="f2.3" speed="11.428359" pos="1520.927317" lane="e_0"/>
        <vehicle id="f2.4" speed="11.590892" pos="1499.871726" lane="e_0"/>
        <vehicle id="f2.5" speed="11.480891" pos="1479.597323" lane="e_0"/>
        <vehicle id="f2.6" speed="11.807966" pos="1458.626059" lane="e_0"/>
        <vehicle id="f2.7" speed="11.626389" pos="1436.179186" lane="e_0"/>
        <vehicle id="f2.8" speed="11.825264" pos="1351.382957" lane="e_0"/>
        <vehicle id="f2.9" speed="10.919641" pos="1262.544871" lane="e_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="f2.0" speed="12.270054" pos="1759.301015" lane="e_0"/>
        <vehicle id="f2.1" speed="13.613237" pos="1737.636600" lane="e_0"/>
        <vehicle id="f2.10" speed="10.992723" pos="1252.662417" lane="e_0"/>
        <vehicle id="f2.11" speed="10.625621" pos="1231.920523" lane="e_0"/>
        <vehicle id="f2.2" speed="12.211504" pos="1715.275524" lane="e_0"/>
        <vehicle id="f2.3" speed="11.207635" pos="1532.134952" lane="e_0"/>
        <vehicle id="f2.4" speed="10.994885" pos="1510.866610" lane="e_0"/>
        <vehicle id="f2.5" speed="11.178967" pos="1490.776290" lane="e_0"/>
        <vehicle id="f2.6" speed="11.499965" pos="1470.126024" lane="e_0"/>
        <vehicle id="f2.7" speed="12.160435" pos="1448.339622" lane="e_0"/>
        <vehicle id="f2.8" speed="11.294026" pos="1362.676982" lane="e_0"/>
        <vehicle id="f2.9" speed="10.573601" pos="1273.118471" lane="e_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="f2.0" speed="11.874887" pos="1771.175902" lane="e_0"/>
        <vehicle id="f2.1" speed="12.703997" pos="1750.340597" lane="e_0"/>
        <vehicle id="f2.10" speed="11.101510" pos="1263.763928" lane="e_0"/>
        <vehicle id="f2.11" speed="11.001257" pos="1242.921780" lane="e_0"/>
        <vehicle id="f2.2" speed="12.946823" pos="1728.222346" lane="e_0"/>
        <vehicle id="f2.3" speed="11.834629" pos="1543.969581" lane="e_0"/>
        <vehicle id="f2.4" speed="11.141796" pos="1522.008407" lane="e_0"/>
        <vehicle id="f2.5" speed="11.203327" pos="1501.979618" lane="e_0"/>
        <vehicle id="f2.6" speed="10.823590" pos="1480.949614" lane="e_0"/>
        <vehicle id="f2.7" speed="11.461314" pos="1459.800935" lane="e_0"/>
        <vehicle id="f2.8" speed="12.071859" pos="1374.748841" lane="e_0"/>
        <vehicle id="f2.9" speed="11.692069" pos="1284.810540" lane="e_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="f2.0" speed="12.243604" pos="1783.419505" lane="e_0"/>
        <vehicle id="f2.1" speed="11.370163" pos="1761.710760" lane="e_0"/>
        <vehicle id="f2.10" speed="11.817449" pos="1275.581376" lane="e_0"/>
        <vehicle id="f2.11" speed="10.747668" pos="1253.669448" lane="e_0"/>
        <vehicle id="f2.2" speed="12.699572" pos="1740.921919" lane="e_0"/>
        <vehicle id="f2.3" speed="11.100073" pos="1555.069654" lane="e_0"/>
        <vehicle id="f2.4" speed="11.728785" pos="1533.737192" lane="e_0"/>
        <vehicle id="f2.5" speed="11.159087" pos="1513.138705" lane="e_0"/>
        <vehicle id="f2.6" speed="11.844762" pos="1492.794376" lane="e_0"/>
        <vehicle id="f2.7" speed="10.697319" pos="1470.498254" lane="e_0"/>
        <vehicle id="f2.8" speed="11.560499" pos="1386.309340" lane="e_0"/>
        <vehicle id="f2.9" speed="11.591840" pos="1296.402380" lane="e_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="f2.0" speed="12.577787" pos="1795.997292" lane="e_0"/>
        <vehicle id="f2.1" speed="12.732582" pos="1774.443342" lane="e_0"/>
        <vehicle id="f2.10" speed="11.636253" pos="1287.217629" lane="e_0"/>
        <vehicle id="f2.11" speed="11.743014" pos="1265.412462" lane="e_0"/>
        <vehicle id="f2.2" speed="11.224244" pos="1752.146163" lane="e_0"/>
        <vehicle id="f2.3" speed="11.723395" pos="1566.793048" lane="e_0"/>
        <vehicle id="f2.4" speed="11.357561" pos="1545.094753" lane="e_0"/>
        <vehicle id="f2.5" speed="11.148535" pos="1524.287240" lane="e_0"/>
        <vehicle id="f2.6" speed="11.018682" pos="1503.813058" lane="e_0"/>
        <vehicle id="f2.7" speed="12.633323" pos="1483.131577" lane="e_0"/>
        <vehicle id="f2.8" speed="11.625660" pos="1397.935001" lane="e_0"/>
        <vehicle id="f2.9" speed="11.437634" pos="1307.840014" lane="e_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="f2.0" speed="12.168440" pos="1808.165733" lane="e_0"/>
        <vehicle id="f2.1" speed="12.133460" pos="1786.576803" lane="e_0"/>
        <vehicle id="f2.10" speed="11.220146" pos="1298.437775" lane="e_0"/>
        <vehicle id="f2.11" speed="12.076153" pos="1277.488614" lane="e_0"/>
        <vehicle id="f2.2" speed="13.404584" pos="1765.550747" lane="e_0"/>
        <vehicle id="f2.3" speed="11.406376" pos="1578.199424" lane="e_0"/>
        <vehicle id="f2.4" speed="11.770053" pos="1556.864805" lane="e_0"/>
        <vehicle id="f2.5" speed="11.105079" pos="1535.392319" lane="e_0"/>
        <vehicle id="f2.6" speed="11.021590" pos="1514.834648" lane="e_0"/>
        <vehicle id="f2.7" speed="11.033740" pos="1494.165317" lane="e_0"/>
        <vehicle id="f2.8" speed="11.326892" pos="1409.261893" lane="e_0"/>
        <vehicle id="f2.9" speed="11.408322" pos="1319.248336" lane="e_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="f2.0" speed="12.097049" pos="1820.262781" lane="e_0"/>
        <vehicle id="f2.1" speed="12.572193" pos="1799.148996" lane="e_0"/>
        <vehicle id="f2.10" speed="11.667760" pos="1310.105535" lane="e_0"/>
        <vehicle id="f2.11" speed="10.731349" pos="1288.219964" lane="e_0"/>
        <vehicle id="f2.2" speed="11.350528" pos="1776.901275" lane="e_0"/>
        <vehicle id="f2.3" speed="11.058882" pos="1589.258307" lane="e_0"/>
        <vehicle id="f2.4" speed="11.770176" pos="1568.634981" lane="e_0"/>
        <vehicle id="f2.5" speed="11.745455" pos="1547.137773" lane="e_0"/>
        <vehicle id="f2.6" speed="11.460053" pos="1526.294701" lane="e_0"/>
        <vehicle id="f2.7" speed="11.216063" pos="1505.381380" lane="e_0"/>
        <vehicle id="f2.8" speed="11.707249" pos="1420.969142" lane="e_0"/>
        <vehicle id="f2.9" speed="11.135053" pos="1330.383390" lane="e_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="f2.0" speed="12.372452" pos="1832.635233" lane="e_0"/>
        <vehicle id="f2.1" speed="12.402937" pos="1811.551933" lane="e_0"/>
        <vehicle id="f2.10" speed="10.738396" pos="1320.843931" lane="e_0"/>
        <vehicle id="f2.11" speed="11.439603" pos="1299.659566" lane="e_0"/>
        <vehicle id="f2.2" speed="12.111628" pos="1789.012903" lane="e_0"/>
        <vehicle id="f2.3" speed="11.477769" pos="1600.736076" lane="e_0"/>
        <vehicle id="f2.4" speed="11.565846" pos="1580.200827" lane="e_0"/>
        <vehicle id="f2.5" speed="11.854531" pos="1558.992304" lane="e_0"/>
        <vehicle id="f2.6" speed="12.146628" pos="1538.441329" lane="e_0"/>
        <vehicle id="f2.7" speed="11.315918" pos="1516.697299" lane="e_0"/>
        <vehicle id="f2.8" speed="11.925105" pos="1432.894247" lane="e_0"/>
        <vehicle id="f2.9" speed="11.712118" pos="1342.095507" lane="e_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="f2.0" speed="12.401035" pos="1845.036268" lane="e_0"/>
        <vehicle id="f2.1" speed="11.563981" pos="1823.115914" lane="e_0"/>
        <vehicle id="f2.10" speed="11.544826" pos="1332.388758" lane="e_0"/>
        <vehicle id="f2.11" speed="11.521752" pos="1311.181318" lane="e_0"/>
        <vehicle id="f2.2" speed="13.148425" pos="1802.161328" lane="e_0"/>
        <vehicle id="f2.3" speed="11.505195" pos="1612.241271" lane="e_0"/>
        <vehicle id="f2.4" speed="10.802220" pos="1591.003047" lane="e_0"/>
        <vehicle id="f2.5" speed="11.374092" pos="1570.366396" lane="e_0"/>
        <vehicle id="f2.6" speed="11.225902" pos="1549.667231" lane="e_0"/>
        <vehicle id="f2.7" speed="11.646179" pos="1528.343478" lane="e_0"/>
        <vehicle id="f2.8" speed="12.227996" pos="1445.122242" lane="e_0"/>
        <vehicle id="f2.9" speed="10.816251" pos="1352.911758" lane="e_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="f2.0" speed="12.169266" pos="1857.205534" lane="e_0"/>
        <vehicle id="f2.1" speed="12.324633" pos="1835.440547" lane="e_0"/>
        <vehicle id="f2.10" speed="10.458929" pos="1342.847687" lane="e_0"/>
        <vehicle id="f2.11" speed="11.062125" pos="1322.243443" lane="e_0"/>
        <vehicle id="f2.2" speed="11.707083" pos="1813.868411" lane="e_0"/>
        <vehicle id="f2.3" speed="11.451138" pos="1623.692409" lane="e_0"/>
        <vehicle id="f2.4" speed="12.159607" pos="1603.162653" lane="e_0"/>
        <vehicle id="f2.5" speed="11.028661" pos="1581.395057" lane="e_0"/>
        <vehicle id="f2.6" speed="11.881599" pos="1561.548830" lane="e_0"/>
        <vehicle id="f2.7" speed="11.134142" pos="1539.477620" lane="e_0"/>
        <vehicle id="f2.8" speed="12.122404" pos="1457.244646" lane="e_0"/>
        <vehicle id="f2.9" speed="10.520984" pos="1363.432742" lane="e_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="f2.0" speed="11.987995" pos="1869.193529" lane="e_0"/>
        <vehicle id="f2.1" speed="12.281415" pos="1847.721962" lane="e_0"/>
        <vehicle id="f2.10" speed="10.286603" pos="1353.134290" lane="e_0"/>
        <vehicle id="f2.11" speed="10.143273" pos="1332.386716" lane="e_0"/>
        <vehicle id="f2.2" speed="12.747147" pos="1826.615558" lane="e_0"/>
        <vehicle id="f2.3" speed="12.092659" pos="1635.785068" lane="e_0"/>
        <vehicle id="f2.4" speed="11.670333" pos="1614.832987" lane="e_0"/>
        <vehicle id="f2.5" speed="11.581643" pos="1592.976700" lane="e_0"/>
        <vehicle id="f2.6" speed="11.252339" pos="1572.801169" lane="e_0"/>
        <vehicle id="f2.7" speed="11.687235" pos="1551.164855" lane="e_0"/>
        <vehicle id="f2.8" speed="12.015708" pos="1469.260354" lane="e_0"/>
        <vehicle id="f2.9" speed="11.573600" pos="1375.006342" lane="e_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="f2.0" speed="12.740097" pos="1881.933626" lane="e_0"/>
        <vehicle id="f2.1" speed="11.517987" pos="1859.239949" lane="e_0"/>
        <vehicle id="f2.10" speed="11.538559" pos="1364.672849" lane="e_0"/>
        <vehicle id="f2.11" speed="10.837503" pos="1343.224220" lane="e_0"/>
        <vehicle id="f2.2" speed="12.317868" pos="1838.933425" lane="e_0"/>
        <vehicle id="f2.3" speed="11.565379" pos="1647.350446" lane="e_0"/>
        <vehicle id="f2.4" speed="12.249852" pos="1627.082838" lane="e_0"/>
        <vehicle id="f2.5" speed="11.796660" pos="1604.773359" lane="e_0"/>
        <vehicle id="f2.6" speed="11.155676" pos="1583.956845" lane="e_0"/>
        <vehicle id="f2.7" speed="11.694627" pos="1562.859482" lane="e_0"/>
        <vehicle id="f2.8" speed="11.764828" pos="1481.025182" lane="e_0"/>
        <vehicle id="f2.9" speed="11.664471" pos="1386.670812" lane="e_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="f2.0" speed="12.904633" pos="1894.838259" lane="e_0"/>
        <vehicle id="f2.1" speed="12.499508" pos="1871.739457" lane="e_0"/>
        <vehicle id="f2.10" speed="11.486062" pos="1376.158910" lane="e_0"/>
        <vehicle id="f2.11" speed="11.145770" pos="1354.369990" lane="e_0"/>
        <vehicle id="f2.2" speed="10.923039" pos="1849.856465" lane="e_0"/>
        <vehicle id="f2.3" speed="12.233846" pos="1659.584293" lane="e_0"/>
        <vehicle id="f2.4" speed="11.180950" pos="1638.263789" lane="e_0"/>
        <vehicle id="f2.5" speed="12.669179" pos="1617.442538" lane="e_0"/>
        <vehicle id="f2.6" speed="12.154397" pos="1596.111242" lane="e_0"/>
        <vehicle id="f2.7" speed="11.451619" pos="1574.311102" lane="e_0"/>
        <vehicle id="f2.8" speed="11.719069" pos="1492.744251" lane="e_0"/>
        <vehicle id="f2.9" speed="11.037047" pos="1397.707859" lane="e_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="f2.0" speed="11.972039" pos="1906.810298" lane="e_0"/>
        <vehicle id="f2.1" speed="13.276517" pos="1885.015975" lane="e_0"/>
        <vehicle id="f2.10" speed="11.997980" pos="1388.156890" lane="e_0"/>
        <vehicle id="f2.11" speed="11.831843" pos="1366.201833" lane="e_0"/>
        <vehicle id="f2.2" speed="12.521593" pos="1862.378057" lane="e_0"/>
        <vehicle id="f2.3" speed="11.788829" pos="1671.373122" lane="e_0"/>
        <vehicle id="f2.4" speed="12.137311" pos="1650.401100" lane="e_0"/>
        <vehicle id="f2.5" speed="10.935299" pos="1628.377837" lane="e_0"/>
        <vehicle id="f2.6" speed="11.862226" pos="1607.973469" lane="e_0"/>
        <vehicle id="f2.7" speed="12.281428" pos="1586.592530" lane="e_0"/>
        <vehicle id="f2.8" speed="11.494736" pos="1504.238987" lane="e_0"/>
        <vehicle id="f2.9" speed="11.443675" pos="1409.151534" lane="e_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="f2.0" speed="11.985313" pos="1918.795611" lane="e_0"/>
        <vehicle id="f2.1" speed="12.562686" pos="1897.578661" lane="e_0"/>
        <vehicle id="f2.10" speed="11.722083" pos="1399.878973" lane="e_0"/>
        <vehicle id="f2.11" speed="12.345560" pos="1378.547393" lane="e_0"/>
        <vehicle id="f2.2" speed="13.474794" pos="1875.852851" lane="e_0"/>
        <vehicle id="f2.3" speed="12.010565" pos="1683.383686" lane="e_0"/>
        <vehicle id="f2.4" speed="11.598638" pos="1661.999738" lane="e_0"/>
        <vehicle id="f2.5" speed="12.284417" pos="1640.662254" lane="e_0"/>
        <vehicle id="f2.6" speed="11.376155" pos="1619.349623" lane="e_0"/>
        <vehicle id="f2.7" speed="11.990194" pos="1598.582724" lane="e_0"/>
        <vehicle id="f2.8" speed="12.213882" pos="1516.452869" lane="e_0"/>
        <vehicle id="f2.9" speed="10.546361" pos="1419.697895" lane="e_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="f2.0" speed="12.157243" pos="1930.952853" lane="e_0"/>
        <vehicle id="f2.1" speed="11.807427" pos="1909.386088" lane="e_0"/>
        <vehicle id="f2.10" speed="9.868678" pos="1409.747651" lane="e_0"/>
        <vehicle id="f2.11" speed="11.175523" pos="1389.722917" lane="e_0"/>
        <vehicle id="f2.2" speed="12.755864" pos="1888.608715" lane="e_0"/>
        <vehicle id="f2.3" speed="11.417924" pos="1694.801611" lane="e_0"/>
        <vehicle id="f2.4" speed="12.348566" pos="1674.348304" lane="e_0"/>
        <vehicle id="f2.5" speed="12.327564" pos="1652.989818" lane="e_0"/>
        <vehicle id="f2.6" speed="12.517003" pos="1631.866626" lane="e_0"/>
        <vehicle id="f2.7" speed="11.143471" pos="1609.726195" lane="e_0"/>
        <vehicle id="f2.8" speed="11.588199" pos="1528.041068" lane="e_0"/>
        <vehicle id="f2.9" speed="11.504214" pos="1431.202109" lane="e_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="f2.0" speed="12.575201" pos="1943.528054" lane="e_0"/>
        <vehicle id="f2.1" speed="12.600155" pos="1921.986243" lane="e_0"/>
        <vehicle id="f2.10" speed="11.931154" pos="1421.678805" lane="e_0"/>
        <vehicle id="f2.11" speed="9.979696" pos="1399.702613" lane="e_0"/>
        <vehicle id="f2.2" speed="11.572578" pos="1900.181293" lane="e_0"/>
        <vehicle id="f2.3" speed="11.700857" pos="1706.502468" lane="e_0"/>
        <vehicle id="f2.4" speed="10.810564" pos="1685.158868" lane="e_0"/>
        <vehicle id="f2.5" speed="12.740585" pos="1665.730403" lane="e_0"/>
        <vehicle id="f2.6" speed="12.063516" pos="1643.930142" lane="e_0"/>
        <vehicle id="f2.7" speed="11.928542" pos="1621.654737" lane="e_0"/>
        <vehicle id="f2.8" speed="12.018123" pos="1540.059192" lane="e_0"/>
        <vehicle id="f2.9" speed="11.082807" pos="1442.284917" lane="e_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="f2.0" speed="12.768969" pos="1956.297023" lane="e_0"/>
        <vehicle id="f2.1" speed="12.976539" pos="1934.962782" lane="e_0"/>
        <vehicle id="f2.10" speed="11.148208" pos="1432.827013" lane="e_0"/>
        <vehicle id="f2.11" speed="12.331802" pos="1412.034415" lane="e_0"/>
        <vehicle id="f2.2" speed="12.651573" pos="1912.832867" lane="e_0"/>
        <vehicle id="f2.3" speed="11.264919" pos="1717.767387" lane="e_0"/>
        <vehicle id="f2.4" speed="11.859945" pos="1697.018813" lane="e_0"/>
        <vehicle id="f2.5" speed="10.909987" pos="1676.640390" lane="e_0"/>
        <vehicle id="f2.6" speed="12.220427" pos="1656.150569" lane="e_0"/>
        <vehicle id="f2.7" speed="11.799675" pos="1633.454412" lane="e_0"/>
        <vehicle id="f2.8" speed="11.803722" pos="1551.862913" lane="e_0"/>
        <vehicle id="f2.9" speed="11.468979" pos="1453.753896" lane="e_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="f2.0" speed="12.359418" pos="1968.656442" lane="e_0"/>
        <vehicle id="f2.1" speed="13.076212" pos="1948.038994" lane="e_0"/>
        <vehicle id="f2.10" speed="11.193004" pos="1444.020017" lane="e_0"/>
        <vehicle id="f2.11" speed="11.273395" pos="1423.307810" lane="e_0"/>
        <vehicle id="f2.2" speed="13.029454" pos="1925.862321" lane="e_0"/>
        <vehicle id="f2.3" speed="11.626181" pos="1729.393568" lane="e_0"/>
        <vehicle id="f2.4" speed="10.838270" pos="1707.857083" lane="e_0"/>
        <vehicle id="f2.5" speed="11.464811" pos="1688.105201" lane="e_0"/>
        <vehicle id="f2.6" speed="10.839242" pos="1666.989811" lane="e_0"/>
        <vehicle id="f2.7" speed="13.126582" pos="1646.580995" lane="e_0"/>
        <vehicle id="f2.8" speed="11.875667" pos="1563.738580" lane="e_0"/>
        <vehicle id="f2.9" speed="10.727475" pos="1464.481372" lane="e_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="f2.0" speed="12.485945" pos="1981.142387" lane="e_0"/>
        <vehicle id="f2.1" speed="11.930054" pos="1959.969048" lane="e_0"/>
        <vehicle id="f2.10" speed="11.337892" pos="1455.357909" lane="e_0"/>
        <vehicle id="f2.11" speed="11.629231" pos="1434.937042" lane="e_0"/>
        <vehicle id="f2.2" speed="12.887232" pos="1938.749552" lane="e_0"/>
        <vehicle id="f2.3" speed="11.666876" pos="1741.060444" lane="e_0"/>
        <vehicle id="f2.4" speed="11.803868" pos="1719.660951" lane="e_0"/>
        <vehicle id="f2.5" speed="10.788149" pos="1698.893350" lane="e_0"/>
        <vehicle id="f2.6" speed="11.535222" pos="1678.525033" lane="e_0"/>
        <vehicle id="f2.7" speed="10.801234" pos="1657.382229" lane="e_0"/>
        <vehicle id="f2.8" speed="11.262962" pos="1575.001542" lane="e_0"/>
        <vehicle id="f2.9" speed="11.533849" pos="1476.015220" lane="e_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="f2.0" speed="12.737215" pos="1993.879602" lane="e_0"/>
        <vehicle id="f2.1" speed="11.761088" pos="1971.730136" lane="e_0"/>
        <vehicle id="f2.10" speed="11.390117" pos="1466.748027" lane="e_0"/>
        <vehicle id="f2.11" speed="11.333863" pos="1446.270905" lane="e_0"/>
        <vehicle id="f2.2" speed="12.428047" pos="1951.177599" lane="e_0"/>
        <vehicle id="f2.3" speed="11.009918" pos="1752.070362" lane="e_0"/>
        <vehicle id="f2.4" speed="11.431529" pos="1731.092480" lane="e_0"/>
        <vehicle id="f2.5" speed="11.806144" pos="1710.699493" lane="e_0"/>
        <vehicle id="f2.6" speed="11.127212" pos="1689.652245" lane="e_0"/>
        <vehicle id="f2.7" speed="11.885448" pos="1669.267677" lane="e_0"/>
        <vehicle id="f2.8" speed="11.091265" pos="1586.092808" lane="e_0"/>
        <vehicle id="f2.9" speed="10.898462" pos="1486.913682" lane="e_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="f2.0" speed="12.130912" pos="2006.010514" lane="e_0"/>
        <vehicle id="f2.1" speed="13.341297" pos="1985.071433" lane="e_0"/>
        <vehicle id="f2.10" speed="10.769953" pos="1477.517980" lane="e_0"/>
        <vehicle id="f2.11" speed="11.630222" pos="1457.901127" lane="e_0"/>
        <vehicle id="f2.2" speed="10.918627" pos="1962.096226" lane="e_0"/>
        <vehicle id="f2.3" speed="12.036870" pos="1764.107232" lane="e_0"/>
        <vehicle id="f2.4" speed="10.740514" pos="1741.832994" lane="e_0"/>
        <vehicle id="f2.5" speed="10.987584" pos="1721.687077" lane="e_0"/>
        <vehicle id="f2.6" speed="11.259087" pos="1700.911332" lane="e_0"/>
        <vehicle id="f2.7" speed="10.856063" pos="1680.123740" lane="e_0"/>
        <vehicle id="f2.8" speed="11.727545" pos="1597.820353" lane="e_0"/>
        <vehicle id="f2.9" speed="11.700436" pos="1498.614118" lane="e_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="f2.0" speed="12.841832" pos="2018.852346" lane="e_0"/>
        <vehicle id="f2.1" speed="12.266238" pos="1997.337671" lane="e_0"/>
        <vehicle id="f2.10" speed="11.591727" pos="1489.109707" lane="e_0"/>
        <vehicle id="f2.11" speed="10.986479" pos="1468.887605" lane="e_0"/>
        <vehicle id="f2.2" speed="13.263680" pos="1975.359906" lane="e_0"/>
        <vehicle id="f2.3" speed="11.366407" pos="1775.473639" lane="e_0"/>
        <vehicle id="f2.4" speed="12.277208" pos="1754.110201" lane="e_0"/>
        <vehicle id="f2.5" speed="11.349691" pos="1733.036768" lane="e_0"/>
        <vehicle id="f2.6" speed="10.976407" pos="1711.887739" lane="e_0"/>
        <vehicle id="f2.7" speed="11.799580" pos="1691.923320" lane="e_0"/>
        <vehicle id="f2.8" speed="11.816872" pos="1609.637225" lane="e_0"/>
        <vehicle id="f2.9" speed="10.695770" pos="1509.309888" lane="e_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="f2.0" speed="12.018188" pos="2030.870534" lane="e_0"/>
        <vehicle id="f2.1" speed="12.383876" pos="2009.721547" lane="e_0"/>
        <vehicle id="f2.10" speed="10.579417" pos="1499.689124" lane="e_0"/>
        <vehicle id="f2.11" speed="10.855780" pos="1479.743385" lane="e_0"/>
        <vehicle id="f2.2" speed="12.279342" pos="1987.639248" lane="e_0"/>
        <vehicle id="f2.3" speed="11.930230" pos="1787.403870" lane="e_0"/>
        <vehicle id="f2.4" speed="11.261361" pos="1765.371562" lane="e_0"/>
        <vehicle id="f2.5" speed="12.579676" pos="1745.616444" lane="e_0"/>
        <vehicle id="f2.6" speed="11.068894" pos="1722.956633" lane="e_0"/>
        <vehicle id="f2.7" speed="11.155954" pos="1703.079275" lane="e_0"/>
        <vehicle id="f2.8" speed="10.972578" pos="1620.609803" lane="e_0"/>
        <vehicle id="f2.9" speed="10.796714" pos="1520.106602" lane="e_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="f2.0" speed="12.122982" pos="2042.993516" lane="e_0"/>
        <vehicle id="f2.1" speed="11.482169" pos="2021.203716" lane="e_0"/>
        <vehicle id="f2.10" speed="11.082115" pos="1510.771239" lane="e_0"/>
        <vehicle id="f2.11" speed="10.035955" pos="1489.779340" lane="e_0"/>
        <vehicle id="f2.2" speed="11.864906" pos="1999.504155" lane="e_0"/>
        <vehicle id="f2.3" speed="11.723529" pos="1799.127399" lane="e_0"/>
        <vehicle id="f2.4" speed="11.569524" pos="1776.941085" lane="e_0"/>
        <vehicle id="f2.5" speed="10.723769" pos="1756.340213" lane="e_0"/>
        <vehicle id="f2.6" speed="13.255981" pos="1736.212614" lane="e_0"/>
        <vehicle id="f2.7" speed="11.238236" pos="1714.317511" lane="e_0"/>
        <vehicle id="f2.8" speed="11.729615" pos="1632.339418" lane="e_0"/>
        <vehicle id="f2.9" speed="11.354569" pos="1531.461171" lane="e_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="f2.0" speed="13.058884" pos="2056.052401" lane="e_0"/>
        <vehicle id="f2.1" speed="12.828019" pos="2034.031735" lane="e_0"/>
        <vehicle id="f2.10" speed="10.826646" pos="1521.597885" lane="e_0"/>
        <vehicle id="f2.11" speed="11.127089" pos="1500.906429" lane="e_0"/>
        <vehicle id="f2.2" speed="11.564420" pos="2011.068575" lane="e_0"/>
        <vehicle id="f2.3" speed="12.128707" pos="1811.256106" lane="e_0"/>
        <vehicle id="f2.4" speed="11.754115" pos="1788.695200" lane="e_0"/>
        <vehicle id="f2.5" speed="11.809388" pos="1768.149601" lane="e_0"/>
        <vehicle id="f2.6" speed="10.255479" pos="1746.468093" lane="e_0"/>
        <vehicle id="f2.7" speed="13.567024" pos="1727.884535" lane="e_0"/>
        <vehicle id="f2.8" speed="12.098315" pos="1644.437733" lane="e_0"/>
        <vehicle id="f2.9" speed="11.499795" pos="1542.960966" lane="e_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="f2.0" speed="12.336084" pos="2068.388485" lane="e_0"/>
        <vehicle id="f2.1" speed="12.986507" pos="2047.018242" lane="e_0"/>
        <vehicle id="f2.10" speed="11.214584" pos="1532.812469" lane="e_0"/>
        <vehicle id="f2.11" speed="11.120983" pos="1512.027411" lane="e_0"/>
        <vehicle id="f2.2" speed="12.739419" pos="2023.807994" lane="e_0"/>
        <vehicle id="f2.3" speed="11.079395" pos="1822.335501" lane="e_0"/>
        <vehicle id="f2.4" speed="11.750557" pos="1800.445757" lane="e_0"/>
        <vehicle id="f2.5" speed="11.121600" pos="1779.271200" lane="e_0"/>
        <vehicle id="f2.6" speed="11.787571" pos="1758.255665" lane="e_0"/>
        <vehicle id="f2.7" speed="10.086809" pos="1737.971345" lane="e_0"/>
        <vehicle id="f2.8" speed="11.821299" pos="1656.259032" lane="e_0"/>
        <vehicle id="f2.9" speed="11.398411" pos="1554.359377" lane="e_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="f2.0" speed="12.699910" pos="2081.088395" lane="e_0"/>
        <vehicle id="f2.1" speed="12.079753" pos="2059.097995" lane="e_0"/>
        <vehicle id="f2.10" speed="11.809324" pos="1544.621793" lane="e_0"/>
        <vehicle id="f2.11" speed="11.337444" pos="1523.364855" lane="e_0"/>
        <vehicle id="f2.2" speed="13.751069" pos="2037.559063" lane="e_0"/>
        <vehicle id="f2.3" speed="11.891385" pos="1834.226886" lane="e_0"/>
        <vehicle id="f2.4" speed="11.102660" pos="1811.548417" lane="e_0"/>
        <vehicle id="f2.5" speed="11.580163" pos="1790.851364" lane="e_0"/>
        <vehicle id="f2.6" speed="11.470495" pos="1769.726160" lane="e_0"/>
        <vehicle id="f2.7" speed="11.587252" pos="1749.558597" lane="e_0"/>
        <vehicle id="f2.8" speed="11.251940" pos="1667.510972" lane="e_0"/>
        <vehicle id="f2.9" speed="11.018000" pos="1565.377376" lane="e_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="f2.0" speed="12.052499" pos="2093.140893" lane="e_0"/>
        <vehicle id="f2.1" speed="12.913601" pos="2072.011596" lane="e_0"/>
        <vehicle id="f2.10" speed="11.028018" pos="1555.649811" lane="e_0"/>
        <vehicle id="f2.11" speed="11.824535" pos="1535.189390" lane="e_0"/>
        <vehicle id="f2.2" speed="12.447116" pos="2050.006179" lane="e_0"/>
        <vehicle id="f2.3" speed="11.006879" pos="1845.233765" lane="e_0"/>
        <vehicle id="f2.4" speed="11.667457" pos="1823.215874" lane="e_0"/>
        <vehicle id="f2.5" speed="10.807771" pos="1801.659134" lane="e_0"/>
        <vehicle id="f2.6" speed="11.247824" pos="1780.973984" lane="e_0"/>
        <vehicle id="f2.7" speed="11.687037" pos="1761.245634" lane="e_0"/>
        <vehicle id="f2.8" speed="12.109416" pos="1679.620388" lane="e_0"/>
        <vehicle id="f2.9" speed="10.606653" pos="1575.984029" lane="e_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="f2.0" speed="11.890909" pos="2105.031803" lane="e_0"/>
        <vehicle id="f2.1" speed="11.414847" pos="2083.426443" lane="e_0"/>
        <vehicle id="f2.10" speed="10.384648" pos="1566.034459" lane="e_0"/>
        <vehicle id="f2.11" speed="10.967694" pos="1546.157085" lane="e_0"/>
        <vehicle id="f2.2" speed="12.831488" pos="2062.837667" lane="e_0"/>
        <vehicle id="f2.3" speed="11.200056" pos="1856.433821" lane="e_0"/>
        <vehicle id="f2.4" speed="11.940143" pos="1835.156017" lane="e_0"/>
        <vehicle id="f2.5" speed="11.910773" pos="1813.569908" lane="e_0"/>
        <vehicle id="f2.6" speed="10.969685" pos="1791.943669" lane="e_0"/>
        <vehicle id="f2.7" speed="11.545122" pos="1772.790756" lane="e_0"/>
        <vehicle id="f2.8" speed="11.591730" pos="1691.212118" lane="e_0"/>
        <vehicle id="f2.9" speed="11.386380" pos="1587.370409" lane="e_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="f2.0" speed="12.263387" pos="2117.295190" lane="e_0"/>
        <vehicle id="f2.1" speed="11.805205" pos="2095.231647" lane="e_0"/>
        <vehicle id="f2.10" speed="12.030611" pos="1578.065070" lane="e_0"/>
        <vehicle id="f2.11" speed="10.365160" pos="1556.522244" lane="e_0"/>
        <vehicle id="f2.2" speed="11.449175" pos="2074.286842" lane="e_0"/>
        <vehicle id="f2.3" speed="11.904614" pos="1868.338435" lane="e_0"/>
        <vehicle id="f2.4" speed="11.775542" pos="1846.931559" lane="e_0"/>
        <vehicle id="f2.5" speed="12.473969" pos="1826.043877" lane="e_0"/>
        <vehicle id="f2.6" speed="11.810358" pos="1803.754027" lane="e_0"/>
        <vehicle id="f2.7" speed="10.111685" pos="1782.902442" lane="e_0"/>
        <vehicle id="f2.8" speed="11.709710" pos="1702.921828" lane="e_0"/>
        <vehicle id="f2.9" speed="10.455938" pos="1597.826347" lane="e_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="f2.0" speed="12.001143" pos="2129.296333" lane="e_0"/>
        <vehicle id="f2.1" speed="12.806589" pos="2108.038237" lane="e_0"/>
        <vehicle id="f2.10" speed="9.997814" pos="1588.062884" lane="e_0"/>
        <vehicle id="f2.11" speed="11.951545" pos="1568.473789" lane="e_0"/>
        <vehicle id="f2.2" speed="11.452817" pos="2085.739658" lane="e_0"/>
        <vehicle id="f2.3" speed="11.885868" pos="1880.224303" lane="e_0"/>
        <vehicle id="f2.4" speed="11.683562" pos="1858.615121" lane="e_0"/>
        <vehicle id="f2.5" speed="12.288681" pos="1838.332558" lane="e_0"/>
        <vehicle id="f2.6" speed="12.176237" pos="1815.930264" lane="e_0"/>
        <vehicle id="f2.7" speed="11.135179" pos="1794.037620" lane="e_0"/>
        <vehicle id="f2.8" speed="11.569365" pos="1714.491193" lane="e_0"/>
        <vehicle id="f2.9" speed="11.582585" pos="1609.408932" lane="e_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="f2.0" speed="12.524369" pos="2141.820702" lane="e_0"/>
        <vehicle id="f2.1" speed="12.230189" pos="2120.268426" lane="e_0"/>
        <vehicle id="f2.10" speed="12.198187" pos="1600.261071" lane="e_0"/>
        <vehicle id="f2.11" speed="10.680280" pos="1579.154069" lane="e_0"/>
        <vehicle id="f2.2" speed="13.382924" pos="2099.122583" lane="e_0"/>
        <vehicle id="f2.3" speed="11.519437" pos="1891.743740" lane="e_0"/>
        <vehicle id="f2.4" speed="12.099817" pos="1870.714939" lane="e_0"/>
        <vehicle id="f2.5" speed="11.202716" pos="1849.535274" lane="e_0"/>
        <vehicle id="f2.6" speed="12.512847" pos="1828.443112" lane="e_0"/>
        <vehicle id="f2.7" speed="11.836042" pos="1805.873662" lane="e_0"/>
        <vehicle id="f2.8" speed="11.321662" pos="1725.812854" lane="e_0"/>
        <vehicle id="f2.9" speed="11.467313" pos="1620.876245" lane="e_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="f2.0" speed="12.989863" pos="2154.810565" lane="e_0"/>
        <vehicle id="f2.1" speed="12.855387" pos="2133.123813" lane="e_0"/>
        <vehicle id="f2.10" speed="11.193240" pos="1611.454310" lane="e_0"/>
        <vehicle id="f2.11" speed="11.802911" pos="1590.956979" lane="e_0"/>
        <vehicle id="f2.2" speed="12.358951" pos="2111.481534" lane="e_0"/>
        <vehicle id="f2.3" speed="11.069844" pos="1902.813584" lane="e_0"/>
        <vehicle id="f2.4" speed="11.842444" pos="1882.557382" lane="e_0"/>
        <vehicle id="f2.5" speed="11.490043" pos="1861.025316" lane="e_0"/>
        <vehicle id="f2.6" speed="11.047025" pos="1839.490137" lane="e_0"/>
        <vehicle id="f2.7" speed="12.588078" pos="1818.461740" lane="e_0"/>
        <vehicle id="f2.8" speed="11.931975" pos="1737.744830" lane="e_0"/>
        <vehicle id="f2.9" speed="10.954989" pos="1631.831234" lane="e_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="f2.0" speed="12.529331" pos="2167.339896" lane="e_0"/>
        <vehicle id="f2.1" speed="13.160510" pos="2146.284323" lane="e_0"/>
        <vehicle id="f2.10" speed="11.046654" pos="1622.500964" lane="e_0"/>
        <vehicle id="f2.11" speed="11.733214" pos="1602.690194" lane="e_0"/>
        <vehicle id="f2.2" speed="12.538735" pos="2124.020269" lane="e_0"/>
        <vehicle id="f2.3" speed="11.051132" pos="1913.864716" lane="e_0"/>
        <vehicle id="f2.4" speed="10.542091" pos="1893.099473" lane="e_0"/>
        <vehicle id="f2.5" speed="12.027583" pos="1873.052899" lane="e_0"/>
        <vehicle id="f2.6" speed="11.812392" pos="1851.302529" lane="e_0"/>
        <vehicle id="f2.7" speed="11.375735" pos="1829.837475" lane="e_0"/>
        <vehicle id="f2.8" speed="11.255740" pos="1749.000570" lane="e_0"/>
        <vehicle id="f2.9" speed="11.061068" pos="1642.892302" lane="e_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="f2.0" speed="12.711854" pos="2180.051750" lane="e_0"/>
        <vehicle id="f2.1" speed="12.654910" pos="2158.939233" lane="e_0"/>
        <vehicle id="f2.10" speed="11.582100" pos="1634.083064" lane="e_0"/>
        <vehicle id="f2.11" speed="10.961608" pos="1613.651802" lane="e_0"/>
        <vehicle id="f2.2" speed="12.399803" pos="2136.420072" lane="e_0"/>
        <vehicle id="f2.3" speed="11.280424" pos="1925.145141" lane="e_0"/>
        <vehicle id="f2.4" speed="11.549154" pos="1904.648627" lane="e_0"/>
        <vehicle id="f2.5" speed="11.102280" pos="1884.155179" lane="e_0"/>
        <vehicle id="f2.6" speed="12.650740" pos="1863.953269" lane="e_0"/>
        <vehicle id="f2.7" speed="11.745515" pos="1841.582990" lane="e_0"/>
        <vehicle id="f2.8" speed="11.255643" pos="1760.256213" lane="e_0"/>
        <vehicle id="f2.9" speed="11.416707" pos="1654.309010" lane="e_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="f2.0" speed="12.083684" pos="2192.135434" lane="e_0"/>
        <vehicle id="f2.1" speed="12.636440" pos="2171.575673" lane="e_0"/>
        <vehicle id="f2.10" speed="10.618688" pos="1644.701752" lane="e_0"/>
        <vehicle id="f2.11" speed="11.412622" pos="1625.064424" lane="e_0"/>
        <vehicle id="f2.2" speed="12.874309" pos="2149.294381" lane="e_0"/>
        <vehicle id="f2.3" speed="11.777493" pos="1936.922634" lane="e_0"/>
        <vehicle id="f2.4" speed="10.661953" pos="1915.310580" lane="e_0"/>
        <vehicle id="f2.5" speed="11.095492" pos="1895.250671" lane="e_0"/>
        <vehicle id="f2.6" speed="10.697164" pos="1874.650433" lane="e_0"/>
        <vehicle id="f2.7" speed="13.003995" pos="1854.586985" lane="e_0"/>
        <vehicle id="f2.8" speed="11.464399" pos="1771.720612" lane="e_0"/>
        <vehicle id="f2.9" speed="10.999335" pos="1665.308345" lane="e_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="f2.0" speed="12.656243" pos="2204.791677" lane="e_0"/>
        <vehicle id="f2.1" speed="11.545938" pos="2183.121610" lane="e_0"/>
        <vehicle id="f2.10" speed="10.999625" pos="1655.701377" lane="e_0"/>
        <vehicle id="f2.11" speed="10.783624" pos="1635.848049" lane="e_0"/>
        <vehicle id="f2.2" speed="12.110744" pos="2161.405125" lane="e_0"/>
        <vehicle id="f2.3" speed="11.021989" pos="1947.944623" lane="e_0"/>
        <vehicle id="f2.4" speed="12.379845" pos="1927.690425" lane="e_0"/>
        <vehicle id="f2.5" speed="10.341928" pos="1905.592599" lane="e_0"/>
        <vehicle id="f2.6" speed="11.134526" pos="1885.784959" lane="e_0"/>
        <vehicle id="f2.7" speed="11.039503" pos="1865.626488" lane="e_0"/>
        <vehicle id="f2.8" speed="11.907040" pos="1783.627652" lane="e_0"/>
        <vehicle id="f2.9" speed="11.695123" pos="1677.003467" lane="e_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="f2.0" speed="12.961269" pos="2217.752946" lane="e_0"/>
        <vehicle id="f2.1" speed="12.386916" pos="2195.508527" lane="e_0"/>
        <vehicle id="f2.10" speed="11.586780" pos="1667.288157" lane="e_0"/>
        <vehicle id="f2.11" speed="10.448340" pos="1646.296389" lane="e_0"/>
        <vehicle id="f2.2" speed="11.341798" pos="2172.746923" lane="e_0"/>
        <vehicle id="f2.3" speed="12.173014" pos="1960.117638" lane="e_0"/>
        <vehicle id="f2.4" speed="10.498729" pos="1938.189154" lane="e_0"/>
        <vehicle id="f2.5" speed="12.296652" pos="1917.889251" lane="e_0"/>
        <vehicle id="f2.6" speed="9.755025" pos="1895.539984" lane="e_0"/>
        <vehicle id="f2.7" speed="10.866279" pos="1876.492767" lane="e_0"/>
        <vehicle id="f2.8" speed="12.056851" pos="1795.684504" lane="e_0"/>
        <vehicle id="f2.9" speed="11.301144" pos="1688.304611" lane="e_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="f2.0" speed="12.555378" pos="2230.308325" lane="e_0"/>
        <vehicle id="f2.1" speed="13.402912" pos="2208.911438" lane="e_0"/>
        <vehicle id="f2.10" speed="11.261476" pos="1678.549633" lane="e_0"/>
        <vehicle id="f2.11" speed="11.656167" pos="1657.952556" lane="e_0"/>
        <vehicle id="f2.2" speed="12.897113" pos="2185.644036" lane="e_0"/>
        <vehicle id="f2.3" speed="12.142189" pos="1972.259827" lane="e_0"/>
        <vehicle id="f2.4" speed="12.467502" pos="1950.656656" lane="e_0"/>
        <vehicle id="f2.5" speed="10.318808" pos="1928.208059" lane="e_0"/>
        <vehicle id="f2.6" speed="11.818393" pos="1907.358377" lane="e_0"/>
        <vehicle id="f2.7" speed="9.707950" pos="1886.200717" lane="e_0"/>
        <vehicle id="f2.8" speed="11.341522" pos="1807.026025" lane="e_0"/>
        <vehicle id="f2.9" speed="10.840738" pos="1699.145349" lane="e_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="f2.0" speed="12.574301" pos="2242.882626" lane="e_0"/>
        <vehicle id="f2.1" speed="12.681892" pos="2221.593330" lane="e_0"/>
        <vehicle id="f2.10" speed="11.585234" pos="1690.134867" lane="e_0"/>
        <vehicle id="f2.11" speed="11.105709" pos="1669.058265" lane="e_0"/>
        <vehicle id="f2.2" speed="13.919343" pos="2199.563379" lane="e_0"/>
        <vehicle id="f2.3" speed="11.175035" pos="1983.434862" lane="e_0"/>
        <vehicle id="f2.4" speed="12.694421" pos="1963.351077" lane="e_0"/>
        <vehicle id="f2.5" speed="11.879568" pos="1940.087626" lane="e_0"/>
        <vehicle id="f2.6" speed="11.325725" pos="1918.684102" lane="e_0"/>
        <vehicle id="f2.7" speed="11.404845" pos="1897.605561" lane="e_0"/>
        <vehicle id="f2.8" speed="10.999916" pos="1818.025941" lane="e_0"/>
        <vehicle id="f2.9" speed="11.381872" pos="1710.527222" lane="e_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="f2.0" speed="13.037865" pos="2255.920491" lane="e_0"/>
        <vehicle id="f2.1" speed="12.509700" pos="2234.103030" lane="e_0"/>
        <vehicle id="f2.10" speed="10.987305" pos="1701.122172" lane="e_0"/>
        <vehicle id="f2.11" speed="11.668882" pos="1680.727148" lane="e_0"/>
        <vehicle id="f2.2" speed="12.888603" pos="2212.451982" lane="e_0"/>
        <vehicle id="f2.3" speed="12.120811" pos="1995.555673" lane="e_0"/>
        <vehicle id="f2.4" speed="10.594625" pos="1973.945703" lane="e_0"/>
        <vehicle id="f2.5" speed="12.470316" pos="1952.557942" lane="e_0"/>
        <vehicle id="f2.6" speed="11.303158" pos="1929.987260" lane="e_0"/>
        <vehicle id="f2.7" speed="11.898466" pos="1909.504027" lane="e_0"/>
        <vehicle id="f2.8" speed="11.230907" pos="1829.256849" lane="e_0"/>
        <vehicle id="f2.9" speed="10.500352" pos="1721.027574" lane="e_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="f2.0" speed="12.494196" pos="2268.414687" lane="e_0"/>
        <vehicle id="f2.1" speed="13.223391" pos="2247.326421" lane="e_0"/>
        <vehicle id="f2.10" speed="10.148289" pos="1711.270461" lane="e_0"/>
        <vehicle id="f2.11" speed="10.766459" pos="1691.493607" lane="e_0"/>
        <vehicle id="f2.2" speed="12.943766" pos="2225.395748" lane="e_0"/>
        <vehicle id="f2.3" speed="11.535397" pos="2007.091070" lane="e_0"/>
        <vehicle id="f2.4" speed="11.537909" pos="1985.483612" lane="e_0"/>
        <vehicle id="f2.5" speed="10.557174" pos="1963.115116" lane="e_0"/>
        <vehicle id="f2.6" speed="12.350861" pos="1942.338121" lane="e_0"/>
        <vehicle id="f2.7" speed="10.910957" pos="1920.414985" lane="e_0"/>
        <vehicle id="f2.8" speed="11.427291" pos="1840.684139" lane="e_0"/>
        <vehicle id="f2.9" speed="10.687132" pos="1731.714706" lane="e_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="f2.0" speed="12.230553" pos="2280.645240" lane="e_0"/>
        <vehicle id="f2.1" speed="11.958593" pos="2259.285014" lane="e_0"/>
        <vehicle id="f2.10" speed="10.538041" pos="1721.808502" lane="e_0"/>
        <vehicle id="f2.11" speed="9.573509" pos="1701.067116" lane="e_0"/>
        <vehicle id="f2.2" speed="12.765713" pos="2238.161460" lane="e_0"/>
        <vehicle id="f2.3" speed="11.135914" pos="2018.226983" lane="e_0"/>
        <vehicle id="f2.4" speed="11.117667" pos="1996.601279" lane="e_0"/>
        <vehicle id="f2.5" speed="12.323203" pos="1975.438319" lane="e_0"/>
        <vehicle id="f2.6" speed="10.289075" pos="1952.627196" lane="e_0"/>
        <vehicle id="f2.7" speed="12.405034" pos="1932.820018" lane="e_0"/>
        <vehicle id="f2.8" speed="11.417261" pos="1852.101400" lane="e_0"/>
        <vehicle id="f2.9" speed="11.448089" pos="1743.162794" lane="e_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="f2.0" speed="13.104812" pos="2293.750052" lane="e_0"/>
        <vehicle id="f2.1" speed="11.546167" pos="2270.831181" lane="e_0"/>
        <vehicle id="f2.10" speed="11.527275" pos="1733.335777" lane="e_0"/>
        <vehicle id="f2.11" speed="10.700494" pos="1711.767610" lane="e_0"/>
        <vehicle id="f2.2" speed="11.642354" pos="2249.803814" lane="e_0"/>
        <vehicle id="f2.3" speed="12.188613" pos="2030.415597" lane="e_0"/>
        <vehicle id="f2.4" speed="12.074762" pos="2008.676041" lane="e_0"/>
        <vehicle id="f2.5" speed="11.048517" pos="1986.486836" lane="e_0"/>
        <vehicle id="f2.6" speed="12.124332" pos="1964.751528" lane="e_0"/>
        <vehicle id="f2.7" speed="9.758620" pos="1942.578638" lane="e_0"/>
        <vehicle id="f2.8" speed="10.958765" pos="1863.060165" lane="e_0"/>
        <vehicle id="f2.9" speed="11.500913" pos="1754.663707" lane="e_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="f2.0" speed="12.556714" pos="2306.306766" lane="e_0"/>
        <vehicle id="f2.1" speed="12.591739" pos="2283.422920" lane="e_0"/>
        <vehicle id="f2.10" speed="12.126386" pos="1745.462162" lane="e_0"/>
        <vehicle id="f2.11" speed="11.111530" pos="1722.879140" lane="e_0"/>
        <vehicle id="f2.2" speed="11.799522" pos="2261.603336" lane="e_0"/>
        <vehicle id="f2.3" speed="12.195738" pos="2042.611335" lane="e_0"/>
        <vehicle id="f2.4" speed="12.715248" pos="2021.391289" lane="e_0"/>
        <vehicle id="f2.5" speed="12.039263" pos="1998.526100" lane="e_0"/>
        <vehicle id="f2.6" speed="11.160117" pos="1975.911645" lane="e_0"/>
        <vehicle id="f2.7" speed="11.972066" pos="1954.550704" lane="e_0"/>
        <vehicle id="f2.8" speed="12.007546" pos="1875.067712" lane="e_0"/>
        <vehicle id="f2.9" speed="10.533946" pos="1765.197653" lane="e_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="f2.0" speed="12.623596" pos="2318.930362" lane="e_0"/>
        <vehicle id="f2.1" speed="12.271211" pos="2295.694131" lane="e_0"/>
        <vehicle id="f2.10" speed="10.421629" pos="1755.883792" lane="e_0"/>
        <vehicle id="f2.11" speed="12.034008" pos="1734.913148" lane="e_0"/>
        <vehicle id="f2.2" speed="12.133410" pos="2273.736746" lane="e_0"/>
        <vehicle id="f2.3" speed="11.623390" pos="2054.234724" lane="e_0"/>
        <vehicle id="f2.4" speed="11.734923" pos="2033.126213" lane="e_0"/>
        <vehicle id="f2.5" speed="12.453016" pos="2010.979115" lane="e_0"/>
        <vehicle id="f2.6" speed="12.992646" pos="1988.904291" lane="e_0"/>
        <vehicle id="f2.7" speed="10.962144" pos="1965.512848" lane="e_0"/>
        <vehicle id="f2.8" speed="11.666238" pos="1886.733950" lane="e_0"/>
        <vehicle id="f2.9" speed="11.320830" pos="1776.518484" lane="e_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="f2.0" speed="12.333976" pos="2331.264338" lane="e_0"/>
        <vehicle id="f2.1" speed="13.572495" pos="2309.266627" lane="e_0"/>
        <vehicle id="f2.10" speed="10.774620" pos="1766.658411" lane="e_0"/>
        <vehicle id="f2.11" speed="10.532459" pos="1745.445606" lane="e_0"/>
        <vehicle id="f2.2" speed="12.154385" pos="2285.891131" lane="e_0"/>
        <vehicle id="f2.3" speed="11.464717" pos="2065.699441" lane="e_0"/>
        <vehicle id="f2.4" speed="11.810657" pos="2044.936870" lane="e_0"/>
        <vehicle id="f2.5" speed="12.406303" pos="2023.385419" lane="e_0"/>
        <vehicle id="f2.6" speed="12.431072" pos="2001.335363" lane="e_0"/>
        <vehicle id="f2.7" speed="13.405407" pos="1978.918255" lane="e_0"/>
        <vehicle id="f2.8" speed="11.632545" pos="1898.366494" lane="e_0"/>
        <vehicle id="f2.9" speed="11.635622" pos="1788.154106" lane="e_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="f2.0" speed="12.482542" pos="2343.746880" lane="e_0"/>
        <vehicle id="f2.1" speed="12.613050" pos="2321.879677" lane="e_0"/>
        <vehicle id="f2.10" speed="11.722057" pos="1778.380469" lane="e_0"/>
        <vehicle id="f2.11" speed="10.725741" pos="1756.171348" lane="e_0"/>
        <vehicle id="f2.2" speed="13.574654" pos="2299.465785" lane="e_0"/>
        <vehicle id="f2.3" speed="11.297671" pos="2076.997113" lane="e_0"/>
        <vehicle id="f2.4" speed="11.537838" pos="2056.474707" lane="e_0"/>
        <vehicle id="f2.5" speed="12.472292" pos="2035.857711" lane="e_0"/>
        <vehicle id="f2.6" speed="12.376398" pos="2013.711761" lane="e_0"/>
        <vehicle id="f2.7" speed="12.849540" pos="1991.767794" lane="e_0"/>
        <vehicle id="f2.8" speed="11.212755" pos="1909.579249" lane="e_0"/>
        <vehicle id="f2.9" speed="11.034322" pos="1799.188428" lane="e_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="f2.0" speed="12.311735" pos="2356.058615" lane="e_0"/>
        <vehicle id="f2.1" speed="12.696051" pos="2334.575728" lane="e_0"/>
        <vehicle id="f2.10" speed="11.249110" pos="1789.629579" lane="e_0"/>
        <vehicle id="f2.11" speed="12.685691" pos="1768.857039" lane="e_0"/>
        <vehicle id="f2.2" speed="12.420452" pos="2311.886237" lane="e_0"/>
        <vehicle id="f2.3" speed="11.426209" pos="2088.423322" lane="e_0"/>
        <vehicle id="f2.4" speed="11.196031" pos="2067.670738" lane="e_0"/>
        <vehicle id="f2.5" speed="10.912120" pos="2046.769830" lane="e_0"/>
        <vehicle id="f2.6" speed="12.641649" pos="2026.353410" lane="e_0"/>
        <vehicle id="f2.7" speed="12.264632" pos="2004.032426" lane="e_0"/>
        <vehicle id="f2.8" speed="11.118260" pos="1920.697509" lane="e_0"/>
        <vehicle id="f2.9" speed="11.432814" pos="1810.621242" lane="e_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="f2.0" speed="12.571361" pos="2368.629977" lane="e_0"/>
        <vehicle id="f2.1" speed="11.737324" pos="2346.313052" lane="e_0"/>
        <vehicle id="f2.10" speed="10.906396" pos="1800.535975" lane="e_0"/>
        <vehicle id="f2.11" speed="10.884835" pos="1779.741874" lane="e_0"/>
        <vehicle id="f2.2" speed="12.232705" pos="2324.118941" lane="e_0"/>
        <vehicle id="f2.3" speed="12.212218" pos="2100.635540" lane="e_0"/>
        <vehicle id="f2.4" speed="12.034359" pos="2079.705097" lane="e_0"/>
        <vehicle id="f2.5" speed="10.793544" pos="2057.563374" lane="e_0"/>
        <vehicle id="f2.6" speed="11.338772" pos="2037.692182" lane="e_0"/>
        <vehicle id="f2.7" speed="12.680142" pos="2016.712569" lane="e_0"/>
        <vehicle id="f2.8" speed="11.758772" pos="1932.456281" lane="e_0"/>
        <vehicle id="f2.9" speed="10.514873" pos="1821.136115" lane="e_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="f2.0" speed="13.080848" pos="2381.710825" lane="e_0"/>
        <vehicle id="f2.1" speed="12.022235" pos="2358.335287" lane="e_0"/>
        <vehicle id="f2.10" speed="10.752579" pos="1811.288555" lane="e_0"/>
        <vehicle id="f2.11" speed="10.886208" pos="1790.628082" lane="e_0"/>
        <vehicle id="f2.2" speed="12.710255" pos="2336.829197" lane="e_0"/>
        <vehicle id="f2.3" speed="11.783943" pos="2112.419482" lane="e_0"/>
        <vehicle id="f2.4" speed="12.549471" pos="2092.254567" lane="e_0"/>
        <vehicle id="f2.5" speed="11.905802" pos="2069.469176" lane="e_0"/>
        <vehicle id="f2.6" speed="11.203987" pos="2048.896169" lane="e_0"/>
        <vehicle id="f2.7" speed="11.529542" pos="2028.242111" lane="e_0"/>
        <vehicle id="f2.8" speed="12.209049" pos="1944.665331" lane="e_0"/>
        <vehicle id="f2.9" speed="11.111823" pos="1832.247937" lane="e_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="f2.0" speed="12.416903" pos="2394.127728" lane="e_0"/>
        <vehicle id="f2.1" speed="12.748278" pos="2371.083565" lane="e_0"/>
        <vehicle id="f2.10" speed="11.214734" pos="1822.503289" lane="e_0"/>
        <vehicle id="f2.11" speed="10.596020" pos="1801.224102" lane="e_0"/>
        <vehicle id="f2.2" speed="12.329993" pos="2349.159190" lane="e_0"/>
        <vehicle id="f2.3" speed="10.960559" pos="2123.380042" lane="e_0"/>
        <vehicle id="f2.4" speed="11.559493" pos="2103.814060" lane="e_0"/>
        <vehicle id="f2.5" speed="12.462355" pos="2081.931531" lane="e_0"/>
        <vehicle id="f2.6" speed="12.175328" pos="2061.071497" lane="e_0"/>
        <vehicle id="f2.7" speed="11.310581" pos="2039.552691" lane="e_0"/>
        <vehicle id="f2.8" speed="11.820643" pos="1956.485974" lane="e_0"/>
        <vehicle id="f2.9" speed="11.187897" pos="1843.435834" lane="e_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="f2.0" speed="12.219934" pos="2406.347661" lane="e_0"/>
        <vehicle id="f2.1" speed="13.148579" pos="2384.232144" lane="e_0"/>
        <vehicle id="f2.10" speed="11.005560" pos="1833.508849" lane="e_0"/>
        <vehicle id="f2.11" speed="11.765529" pos="1812.989630" lane="e_0"/>
        <vehicle id="f2.2" speed="13.302294" pos="2362.461484" lane="e_0"/>
        <vehicle id="f2.3" speed="12.096252" pos="2135.476293" lane="e_0"/>
        <vehicle id="f2.4" speed="10.721196" pos="2114.535256" lane="e_0"/>
        <vehicle id="f2.5" speed="12.039163" pos="2093.970694" lane="e_0"/>
        <vehicle id="f2.6" speed="12.375145" pos="2073.446641" lane="e_0"/>
        <vehicle id="f2.7" speed="12.416076" pos="2051.968768" lane="e_0"/>
        <vehicle id="f2.8" speed="11.149257" pos="1967.635231" lane="e_0"/>
        <vehicle id="f2.9" speed="11.350460" pos="1854.786295" lane="e_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="f2.0" speed="12.406046" pos="2418.753707" lane="e_0"/>
        <vehicle id="f2.1" speed="12.963407" pos="2397.195551" lane="e_0"/>
        <vehicle id="f2.10" speed="11.650003" pos="1845.158852" lane="e_0"/>
        <vehicle id="f2.11" speed="10.792905" pos="1823.782535" lane="e_0"/>
        <vehicle id="f2.2" speed="13.156259" pos="2375.617743" lane="e_0"/>
        <vehicle id="f2.3" speed="12.216632" pos="2147.692925" lane="e_0"/>
        <vehicle id="f2.4" speed="11.360739" pos="2125.895996" lane="e_0"/>
        <vehicle id="f2.5" speed="10.217946" pos="2104.188640" lane="e_0"/>
        <vehicle id="f2.6" speed="12.308495" pos="2085.755137" lane="e_0"/>
        <vehicle id="f2.7" speed="12.352949" pos="2064.321717" lane="e_0"/>
        <vehicle id="f2.8" speed="12.115617" pos="1979.750848" lane="e_0"/>
        <vehicle id="f2.9" speed="11.236036" pos="1866.022331" lane="e_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="f2.0" speed="13.010118" pos="2431.763826" lane="e_0"/>
        <vehicle id="f2.1" speed="12.672686" pos="2409.868237" lane="e_0"/>
        <vehicle id="f2.10" speed="10.667821" pos="1855.826673" lane="e_0"/>
        <vehicle id="f2.11" speed="11.248920" pos="1835.031456" lane="e_0"/>
        <vehicle id="f2.2" speed="12.091200" pos="2387.708943" lane="e_0"/>
        <vehicle id="f2.3" speed="11.004918" pos="2158.697844" lane="e_0"/>
        <vehicle id="f2.4" speed="11.872345" pos="2137.768341" lane="e_0"/>
        <vehicle id="f2.5" speed="11.287030" pos="2115.475670" lane="e_0"/>
        <vehicle id="f2.6" speed="10.119454" pos="2095.874591" lane="e_0"/>
        <vehicle id="f2.7" speed="12.733569" pos="2077.055286" lane="e_0"/>
        <vehicle id="f2.8" speed="11.492804" pos="1991.243652" lane="e_0"/>
        <vehicle id="f2.9" speed="11.192806" pos="1877.215137" lane="e_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="f2.0" speed="12.022428" pos="2443.786254" lane="e_0"/>
        <vehicle id="f2.1" speed="12.243457" pos="2422.111694" lane="e_0"/>
        <vehicle id="f2.10" speed="12.006543" pos="1867.833216" lane="e_0"/>
        <vehicle id="f2.11" speed="11.242113" pos="1846.273569" lane="e_0"/>
        <vehicle id="f2.2" speed="12.553517" pos="2400.262461" lane="e_0"/>
        <vehicle id="f2.3" speed="11.632246" pos="2170.330090" lane="e_0"/>
        <vehicle id="f2.4" speed="10.637939" pos="2148.406280" lane="e_0"/>
        <vehicle id="f2.5" speed="12.048019" pos="2127.523688" lane="e_0"/>
        <vehicle id="f2.6" speed="10.272106" pos="2106.146696" lane="e_0"/>
        <vehicle id="f2.7" speed="10.301927" pos="2087.357213" lane="e_0"/>
        <vehicle id="f2.8" speed="11.291566" pos="2002.535219" lane="e_0"/>
        <vehicle id="f2.9" speed="10.447142" pos="1887.662279" lane="e_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="f2.0" speed="12.649833" pos="2456.436087" lane="e_0"/>
        <vehicle id="f2.1" speed="11.513921" pos="2433.625615" lane="e_0"/>
        <vehicle id="f2.10" speed="11.013086" pos="1878.846302" lane="e_0"/>
        <vehicle id="f2.11" speed="12.461091" pos="1858.734660" lane="e_0"/>
        <vehicle id="f2.2" speed="11.855875" pos="2412.118336" lane="e_0"/>
        <vehicle id="f2.3" speed="11.395327" pos="2181.725417" lane="e_0"/>
        <vehicle id="f2.4" speed="12.262694" pos="2160.668974" lane="e_0"/>
        <vehicle id="f2.5" speed="10.762432" pos="2138.286120" lane="e_0"/>
        <vehicle id="f2.6" speed="11.577508" pos="2117.724204" lane="e_0"/>
        <vehicle id="f2.7" speed="9.944403" pos="2097.301616" lane="e_0"/>
        <vehicle id="f2.8" speed="12.101485" pos="2014.636703" lane="e_0"/>
        <vehicle id="f2.9" speed="11.435790" pos="1899.098069" lane="e_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="f2.0" speed="12.672569" pos="2469.108656" lane="e_0"/>
        <vehicle id="f2.1" speed="13.240652" pos="2446.866267" lane="e_0"/>
        <vehicle id="f2.10" speed="11.055404" pos="1889.901707" lane="e_0"/>
        <vehicle id="f2.11" speed="10.285772" pos="1869.020432" lane="e_0"/>
        <vehicle id="f2.2" speed="12.296955" pos="2424.415291" lane="e_0"/>
        <vehicle id="f2.3" speed="11.997498" pos="2193.722915" lane="e_0"/>
        <vehicle id="f2.4" speed="10.870915" pos="2171.539888" lane="e_0"/>
        <vehicle id="f2.5" speed="12.122287" pos="2150.408408" lane="e_0"/>
        <vehicle id="f2.6" speed="10.454526" pos="2128.178730" lane="e_0"/>
        <vehicle id="f2.7" speed="11.570372" pos="2108.871988" lane="e_0"/>
        <vehicle id="f2.8" speed="11.216924" pos="2025.853628" lane="e_0"/>
        <vehicle id="f2.9" speed="11.660466" pos="1910.758534" lane="e_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="f2.0" speed="12.890666" pos="2481.999322" lane="e_0"/>
        <vehicle id="f2.1" speed="12.213254" pos="2459.079521" lane="e_0"/>
        <vehicle id="f2.10" speed="11.555764" pos="1901.457471" lane="e_0"/>
        <vehicle id="f2.11" speed="10.844651" pos="1879.865083" lane="e_0"/>
        <vehicle id="f2.2" speed="13.059082" pos="2437.474373" lane="e_0"/>
        <vehicle id="f2.3" speed="11.033790" pos="2204.756705" lane="e_0"/>
        <vehicle id="f2.4" speed="12.115885" pos="2183.655773" lane="e_0"/>
        <vehicle id="f2.5" speed="10.497390" pos="2160.905798" lane="e_0"/>
        <vehicle id="f2.6" speed="12.308543" pos="2140.487273" lane="e_0"/>
        <vehicle id="f2.7" speed="10.678867" pos="2119.550855" lane="e_0"/>
        <vehicle id="f2.8" speed="11.919622" pos="2037.773249" lane="e_0"/>
        <vehicle id="f2.9" speed="11.220546" pos="1921.979081" lane="e_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="f2.0" speed="12.533345" pos="2494.532666" lane="e_0"/>
        <vehicle id="f2.1" speed="12.770206" pos="2471.849727" lane="e_0"/>
        <vehicle id="f2.10" speed="10.848335" pos="1912.305805" lane="e_0"/>
        <vehicle id="f2.11" speed="11.702905" pos="1891.567988" lane="e_0"/>
        <vehicle id="f2.2" speed="11.548316" pos="2449.022688" lane="e_0"/>
        <vehicle id="f2.3" speed="12.039803" pos="2216.796509" lane="e_0"/>
        <vehicle id="f2.4" speed="10.722504" pos="2194.378277" lane="e_0"/>
        <vehicle id="f2.5" speed="12.036807" pos="2172.942604" lane="e_0"/>
        <vehicle id="f2.6" speed="10.701706" pos="2151.188980" lane="e_0"/>
        <vehicle id="f2.7" speed="12.392395" pos="2131.943251" lane="e_0"/>
        <vehicle id="f2.8" speed="11.448106" pos="2049.221356" lane="e_0"/>
        <vehicle id="f2.9" speed="11.444698" pos="1933.423779" lane="e_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="f2.0" speed="13.126562" pos="2507.659229" lane="e_0"/>
        <vehicle id="f2.1" speed="12.645388" pos="2484.495115" lane="e_0"/>
        <vehicle id="f2.10" speed="11.813943" pos="1924.119748" lane="e_0"/>
        <vehicle id="f2.11" speed="11.476126" pos="1903.044114" lane="e_0"/>
        <vehicle id="f2.2" speed="12.428215" pos="2461.450903" lane="e_0"/>
        <vehicle id="f2.3" speed="11.485756" pos="2228.282265" lane="e_0"/>
        <vehicle id="f2.4" speed="11.816203" pos="2206.194480" lane="e_0"/>
        <vehicle id="f2.5" speed="11.674294" pos="2184.616898" lane="e_0"/>
        <vehicle id="f2.6" speed="12.180751" pos="2163.369731" lane="e_0"/>
        <vehicle id="f2.7" speed="9.908681" pos="2141.851932" lane="e_0"/>
        <vehicle id="f2.8" speed="11.749404" pos="2060.970760" lane="e_0"/>
        <vehicle id="f2.9" speed="11.390381" pos="1944.814160" lane="e_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="f2.0" speed="12.552207" pos="2520.211436" lane="e_0"/>
        <vehicle id="f2.1" speed="12.698687" pos="2497.193802" lane="e_0"/>
        <vehicle id="f2.10" speed="10.780325" pos="1934.900073" lane="e_0"/>
        <vehicle id="f2.11" speed="11.684725" pos="1914.728839" lane="e_0"/>
        <vehicle id="f2.2" speed="13.525807" pos="2474.976710" lane="e_0"/>
        <vehicle id="f2.3" speed="10.997521" pos="2239.279786" lane="e_0"/>
        <vehicle id="f2.4" speed="11.411581" pos="2217.606061" lane="e_0"/>
        <vehicle id="f2.5" speed="11.448897" pos="2196.065795" lane="e_0"/>
        <vehicle id="f2.6" speed="12.318869" pos="2175.688600" lane="e_0"/>
        <vehicle id="f2.7" speed="11.456311" pos="2153.308243" lane="e_0"/>
        <vehicle id="f2.8" speed="11.830158" pos="2072.800918" lane="e_0"/>
        <vehicle id="f2.9" speed="10.883846" pos="1955.698006" lane="e_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="f2.0" speed="12.216111" pos="2532.427546" lane="e_0"/>
        <vehicle id="f2.1" speed="13.417179" pos="2510.610981" lane="e_0"/>
        <vehicle id="f2.10" speed="11.624790" pos="1946.524863" lane="e_0"/>
        <vehicle id="f2.11" speed="10.765656" pos="1925.494495" lane="e_0"/>
        <vehicle id="f2.2" speed="13.005347" pos="2487.982057" lane="e_0"/>
        <vehicle id="f2.3" speed="11.708879" pos="2250.988665" lane="e_0"/>
        <vehicle id="f2.4" speed="11.727479" pos="2229.333539" lane="e_0"/>
        <vehicle id="f2.5" speed="11.802981" pos="2207.868776" lane="e_0"/>
        <vehicle id="f2.6" speed="11.918056" pos="2187.606656" lane="e_0"/>
        <vehicle id="f2.7" speed="12.834685" pos="2166.142928" lane="e_0"/>
        <vehicle id="f2.8" speed="11.353496" pos="2084.154414" lane="e_0"/>
        <vehicle id="f2.9" speed="10.795215" pos="1966.493221" lane="e_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="f2.0" speed="12.479504" pos="2544.907050" lane="e_0"/>
        <vehicle id="f2.1" speed="12.810569" pos="2523.421550" lane="e_0"/>
        <vehicle id="f2.10" speed="11.272624" pos="1957.797487" lane="e_0"/>
        <vehicle id="f2.11" speed="11.615959" pos="1937.110454" lane="e_0"/>
        <vehicle id="f2.2" speed="12.614812" pos="2500.596869" lane="e_0"/>
        <vehicle id="f2.3" speed="11.953630" pos="2262.942294" lane="e_0"/>
        <vehicle id="f2.4" speed="12.381651" pos="2241.715191" lane="e_0"/>
        <vehicle id="f2.5" speed="11.584671" pos="2219.453446" lane="e_0"/>
        <vehicle id="f2.6" speed="10.959536" pos="2198.566192" lane="e_0"/>
        <vehicle id="f2.7" speed="12.500643" pos="2178.643571" lane="e_0"/>
        <vehicle id="f2.8" speed="10.969007" pos="2095.123422" lane="e_0"/>
        <vehicle id="f2.9" speed="10.629092" pos="1977.122313" lane="e_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="f2.0" speed="12.024109" pos="2556.931159" lane="e_0"/>
        <vehicle id="f2.1" speed="12.356407" pos="2535.777956" lane="e_0"/>
        <vehicle id="f2.10" speed="10.320424" pos="1968.117911" lane="e_0"/>
        <vehicle id="f2.11" speed="11.174975" pos="1948.285429" lane="e_0"/>
        <vehicle id="f2.2" speed="12.940302" pos="2513.537171" lane="e_0"/>
        <vehicle id="f2.3" speed="11.469738" pos="2274.412032" lane="e_0"/>
        <vehicle id="f2.4" speed="11.365987" pos="2253.081177" lane="e_0"/>
        <vehicle id="f2.5" speed="12.102597" pos="2231.556043" lane="e_0"/>
        <vehicle id="f2.6" speed="11.442484" pos="2210.008676" lane="e_0"/>
        <vehicle id="f2.7" speed="10.994746" pos="2189.638317" lane="e_0"/>
        <vehicle id="f2.8" speed="11.397179" pos="2106.520601" lane="e_0"/>
        <vehicle id="f2.9" speed="10.854240" pos="1987.976553" lane="e_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="f2.0" speed="12.048046" pos="2568.979205" lane="e_0"/>
        <vehicle id="f2.1" speed="12.219670" pos="2547.997626" lane="e_0"/>
        <vehicle id="f2.10" speed="11.150831" pos="1979.268742" lane="e_0"/>
        <vehicle id="f2.11" speed="9.863294" pos="1958.148724" lane="e_0"/>
        <vehicle id="f2.2" speed="12.196783" pos="2525.733954" lane="e_0"/>
        <vehicle id="f2.3" speed="11.097649" pos="2285.509681" lane="e_0"/>
        <vehicle id="f2.4" speed="11.578805" pos="2264.659982" lane="e_0"/>
        <vehicle id="f2.5" speed="11.215382" pos="2242.771425" lane="e_0"/>
        <vehicle id="f2.6" speed="11.621912" pos="2221.630588" lane="e_0"/>
        <vehicle id="f2.7" speed="11.062121" pos="2200.700439" lane="e_0"/>
        <vehicle id="f2.8" speed="11.939054" pos="2118.459655" lane="e_0"/>
        <vehicle id="f2.9" speed="10.629905" pos="1998.606458" lane="e_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="f2.0" speed="12.963367" pos="2581.942572" lane="e_0"/>
        <vehicle id="f2.1" speed="11.604685" pos="2559.602312" lane="e_0"/>
        <vehicle id="f2.10" speed="10.123487" pos="1989.392229" lane="e_0"/>
        <vehicle id="f2.11" speed="10.995029" pos="1969.143752" lane="e_0"/>
        <vehicle id="f2.2" speed="12.633126" pos="2538.367080" lane="e_0"/>
        <vehicle id="f2.3" speed="11.151751" pos="2296.661432" lane="e_0"/>
        <vehicle id="f2.4" speed="11.537702" pos="2276.197684" lane="e_0"/>
        <vehicle id="f2.5" speed="11.608343" pos="2254.379768" lane="e_0"/>
        <vehicle id="f2.6" speed="10.814416" pos="2232.445004" lane="e_0"/>
        <vehicle id="f2.7" speed="11.340141" pos="2212.040580" lane="e_0"/>
        <vehicle id="f2.8" speed="12.120341" pos="2130.579995" lane="e_0"/>
        <vehicle id="f2.9" speed="10.931466" pos="2009.537924" lane="e_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="f2.0" speed="12.925899" pos="2594.868471" lane="e_0"/>
        <vehicle id="f2.1" speed="13.360312" pos="2572.962623" lane="e_0"/>
        <vehicle id="f2.10" speed="11.495854" pos="2000.888083" lane="e_0"/>
        <vehicle id="f2.11" speed="10.830620" pos="1979.974372" lane="e_0"/>
        <vehicle id="f2.2" speed="11.168406" pos="2549.535486" lane="e_0"/>
        <vehicle id="f2.3" speed="11.094736" pos="2307.756168" lane="e_0"/>
        <vehicle id="f2.4" speed="10.505706" pos="2286.703391" lane="e_0"/>
        <vehicle id="f2.5" speed="11.330710" pos="2265.710478" lane="e_0"/>
        <vehicle id="f2.6" speed="11.945039" pos="2244.390043" lane="e_0"/>
        <vehicle id="f2.7" speed="11.472731" pos="2223.513311" lane="e_0"/>
        <vehicle id="f2.8" speed="11.115132" pos="2141.695128" lane="e_0"/>
        <vehicle id="f2.9" speed="10.662099" pos="2020.200023" lane="e_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="f2.0" speed="12.105956" pos="2606.974427" lane="e_0"/>
        <vehicle id="f2.1" speed="12.983227" pos="2585.945851" lane="e_0"/>
        <vehicle id="f2.10" speed="10.061420" pos="2010.949503" lane="e_0"/>
        <vehicle id="f2.11" speed="11.475098" pos="1991.449470" lane="e_0"/>
        <vehicle id="f2.2" speed="13.471193" pos="2563.006679" lane="e_0"/>
        <vehicle id="f2.3" speed="11.273307" pos="2319.029475" lane="e_0"/>
        <vehicle id="f2.4" speed="10.732438" pos="2297.435829" lane="e_0"/>
        <vehicle id="f2.5" speed="11.292121" pos="2277.002599" lane="e_0"/>
        <vehicle id="f2.6" speed="12.158829" pos="2256.548872" lane="e_0"/>
        <vehicle id="f2.7" speed="11.358580" pos="2234.871890" lane="e_0"/>
        <vehicle id="f2.8" speed="11.534889" pos="2153.230016" lane="e_0"/>
        <vehicle id="f2.9" speed="10.653887" pos="2030.853910" lane="e_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="f2.0" speed="12.835592" pos="2619.810019" lane="e_0"/>
        <vehicle id="f2.1" speed="12.571528" pos="2598.517379" lane="e_0"/>
        <vehicle id="f2.10" speed="11.086463" pos="2022.035966" lane="e_0"/>
        <vehicle id="f2.11" speed="10.369546" pos="2001.819016" lane="e_0"/>
        <vehicle id="f2.2" speed="13.475084" pos="2576.481763" lane="e_0"/>
        <vehicle id="f2.3" speed="11.866718" pos="2330.896194" lane="e_0"/>
        <vehicle id="f2.4" speed="12.103759" pos="2309.539588" lane="e_0"/>
        <vehicle id="f2.5" speed="10.663697" pos="2287.666296" lane="e_0"/>
        <vehicle id="f2.6" speed="11.421292" pos="2267.970164" lane="e_0"/>
        <vehicle id="f2.7" speed="11.555671" pos="2246.427561" lane="e_0"/>
        <vehicle id="f2.8" speed="11.530127" pos="2164.760144" lane="e_0"/>
        <vehicle id="f2.9" speed="10.914303" pos="2041.768213" lane="e_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="f2.0" speed="12.682183" pos="2632.492202" lane="e_0"/>
        <vehicle id="f2.1" speed="12.330068" pos="2610.847446" lane="e_0"/>
        <vehicle id="f2.10" speed="11.329329" pos="2033.365295" lane="e_0"/>
        <vehicle id="f2.11" speed="10.925979" pos="2012.744995" lane="e_0"/>
        <vehicle id="f2.2" speed="13.214096" pos="2589.695859" lane="e_0"/>
        <vehicle id="f2.3" speed="11.537887" pos="2342.434081" lane="e_0"/>
        <vehicle id="f2.4" speed="11.465398" pos="2321.004986" lane="e_0"/>
        <vehicle id="f2.5" speed="11.846138" pos="2299.512434" lane="e_0"/>
        <vehicle id="f2.6" speed="11.007192" pos="2278.977356" lane="e_0"/>
        <vehicle id="f2.7" speed="12.155654" pos="2258.583216" lane="e_0"/>
        <vehicle id="f2.8" speed="11.889579" pos="2176.649723" lane="e_0"/>
        <vehicle id="f2.9" speed="10.746325" pos="2052.514538" lane="e_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="f2.0" speed="12.609974" pos="2645.102176" lane="e_0"/>
        <vehicle id="f2.1" speed="11.917484" pos="2622.764931" lane="e_0"/>
        <vehicle id="f2.10" speed="10.021515" pos="2043.386810" lane="e_0"/>
        <vehicle id="f2.11" speed="10.707589" pos="2023.452584" lane="e_0"/>
        <vehicle id="f2.2" speed="11.678083" pos="2601.373942" lane="e_0"/>
        <vehicle id="f2.3" speed="11.795434" pos="2354.229515" lane="e_0"/>
        <vehicle id="f2.4" speed="11.824826" pos="2332.829812" lane="e_0"/>
        <vehicle id="f2.5" speed="11.485041" pos="2310.997474" lane="e_0"/>
        <vehicle id="f2.6" speed="12.008771" pos="2290.986128" lane="e_0"/>
        <vehicle id="f2.7" speed="10.424205" pos="2269.007421" lane="e_0"/>
        <vehicle id="f2.8" speed="11.278117" pos="2187.927839" lane="e_0"/>
        <vehicle id="f2.9" speed="11.602398" pos="2064.116936" lane="e_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="f2.0" speed="12.946007" pos="2658.048184" lane="e_0"/>
        <vehicle id="f2.1" speed="12.457813" pos="2635.222744" lane="e_0"/>
        <vehicle id="f2.10" speed="11.223497" pos="2054.610307" lane="e_0"/>
        <vehicle id="f2.11" speed="10.068597" pos="2033.521181" lane="e_0"/>
        <vehicle id="f2.2" speed="11.572876" pos="2612.946817" lane="e_0"/>
        <vehicle id="f2.3" speed="12.151680" pos="2366.381195" lane="e_0"/>
        <vehicle id="f2.4" speed="11.265036" pos="2344.094849" lane="e_0"/>
        <vehicle id="f2.5" speed="12.269078" pos="2323.266552" lane="e_0"/>
        <vehicle id="f2.6" speed="11.610518" pos="2302.596646" lane="e_0"/>
        <vehicle id="f2.7" speed="11.911126" pos="2280.918547" lane="e_0"/>
        <vehicle id="f2.8" speed="11.255645" pos="2199.183485" lane="e_0"/>
        <vehicle id="f2.9" speed="11.648105" pos="2075.765042" lane="e_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="f2.0" speed="12.556241" pos="2670.604425" lane="e_0"/>
        <vehicle id="f2.1" speed="13.229466" pos="2648.452209" lane="e_0"/>
        <vehicle id="f2.10" speed="11.437780" pos="2066.048088" lane="e_0"/>
        <vehicle id="f2.11" speed="10.752166" pos="2044.273347" lane="e_0"/>
        <vehicle id="f2.2" speed="13.154888" pos="2626.101705" lane="e_0"/>
        <vehicle id="f2.3" speed="11.432678" pos="2377.813872" lane="e_0"/>
        <vehicle id="f2.4" speed="12.837265" pos="2356.932114" lane="e_0"/>
        <vehicle id="f2.5" speed="11.892992" pos="2335.159544" lane="e_0"/>
        <vehicle id="f2.6" speed="11.460881" pos="2314.057527" lane="e_0"/>
        <vehicle id="f2.7" speed="11.333047" pos="2292.251594" lane="e_0"/>
        <vehicle id="f2.8" speed="10.970732" pos="2210.154217" lane="e_0"/>
        <vehicle id="f2.9" speed="10.470125" pos="2086.235167" lane="e_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="f2.0" speed="12.592141" pos="2683.196566" lane="e_0"/>
        <vehicle id="f2.1" speed="12.280018" pos="2660.732228" lane="e_0"/>
        <vehicle id="f2.10" speed="10.140810" pos="2076.188897" lane="e_0"/>
        <vehicle id="f2.11" speed="11.962407" pos="2056.235754" lane="e_0"/>
        <vehicle id="f2.2" speed="12.860263" pos="2638.961968" lane="e_0"/>
        <vehicle id="f2.3" speed="12.070756" pos="2389.884628" lane="e_0"/>
        <vehicle id="f2.4" speed="11.309323" pos="2368.241437" lane="e_0"/>
        <vehicle id="f2.5" speed="12.329625" pos="2347.489168" lane="e_0"/>
        <vehicle id="f2.6" speed="11.963637" pos="2326.021165" lane="e_0"/>
        <vehicle id="f2.7" speed="12.376936" pos="2304.628530" lane="e_0"/>
        <vehicle id="f2.8" speed="12.172611" pos="2222.326828" lane="e_0"/>
        <vehicle id="f2.9" speed="11.706900" pos="2097.942067" lane="e_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="f2.0" speed="12.688503" pos="2695.885069" lane="e_0"/>
        <vehicle id="f2.1" speed="12.747304" pos="2673.479532" lane="e_0"/>
        <vehicle id="f2.10" speed="11.946222" pos="2088.135120" lane="e_0"/>
        <vehicle id="f2.11" speed="9.614993" pos="2065.850747" lane="e_0"/>
        <vehicle id="f2.2" speed="11.878677" pos="2650.840646" lane="e_0"/>
        <vehicle id="f2.3" speed="11.238338" pos="2401.122967" lane="e_0"/>
        <vehicle id="f2.4" speed="12.432973" pos="2380.674410" lane="e_0"/>
        <vehicle id="f2.5" speed="11.068355" pos="2358.557523" lane="e_0"/>
        <vehicle id="f2.6" speed="12.874079" pos="2338.895244" lane="e_0"/>
        <vehicle id="f2.7" speed="12.026630" pos="2316.655160" lane="e_0"/>
        <vehicle id="f2.8" speed="12.051305" pos="2234.378133" lane="e_0"/>
        <vehicle id="f2.9" speed="11.379946" pos="2109.322014" lane="e_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="f2.0" speed="11.944292" pos="2707.829361" lane="e_0"/>
        <vehicle id="f2.1" speed="12.873146" pos="2686.352677" lane="e_0"/>
        <vehicle id="f2.10" speed="11.760709" pos="2099.895829" lane="e_0"/>
        <vehicle id="f2.11" speed="11.927992" pos="2077.778739" lane="e_0"/>
        <vehicle id="f2.2" speed="13.400272" pos="2664.240917" lane="e_0"/>
        <vehicle id="f2.3" speed="11.653065" pos="2412.776032" lane="e_0"/>
        <vehicle id="f2.4" speed="10.697605" pos="2391.372015" lane="e_0"/>
        <vehicle id="f2.5" speed="12.947900" pos="2371.505423" lane="e_0"/>
        <vehicle id="f2.6" speed="10.747531" pos="2349.642776" lane="e_0"/>
        <vehicle id="f2.7" speed="12.462495" pos="2329.117655" lane="e_0"/>
        <vehicle id="f2.8" speed="11.184228" pos="2245.562361" lane="e_0"/>
        <vehicle id="f2.9" speed="10.833874" pos="2120.155888" lane="e_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="f2.0" speed="12.079956" pos="2719.909317" lane="e_0"/>
        <vehicle id="f2.1" speed="12.514328" pos="2698.867005" lane="e_0"/>
        <vehicle id="f2.10" speed="10.223395" pos="2110.119223" lane="e_0"/>
        <vehicle id="f2.11" speed="12.516127" pos="2090.294866" lane="e_0"/>
        <vehicle id="f2.2" speed="12.447681" pos="2676.688598" lane="e_0"/>
        <vehicle id="f2.3" speed="11.355219" pos="2424.131251" lane="e_0"/>
        <vehicle id="f2.4" speed="12.103979" pos="2403.475994" lane="e_0"/>
        <vehicle id="f2.5" speed="10.402736" pos="2381.908159" lane="e_0"/>
        <vehicle id="f2.6" speed="13.176796" pos="2362.819571" lane="e_0"/>
        <vehicle id="f2.7" speed="11.151157" pos="2340.268812" lane="e_0"/>
        <vehicle id="f2.8" speed="11.129454" pos="2256.691816" lane="e_0"/>
        <vehicle id="f2.9" speed="10.499538" pos="2130.655426" lane="e_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="f2.0" speed="13.131194" pos="2733.040511" lane="e_0"/>
        <vehicle id="f2.1" speed="12.005039" pos="2710.872044" lane="e_0"/>
        <vehicle id="f2.10" speed="10.356638" pos="2120.475861" lane="e_0"/>
        <vehicle id="f2.11" speed="10.566903" pos="2100.861768" lane="e_0"/>
        <vehicle id="f2.2" speed="12.284703" pos="2688.973301" lane="e_0"/>
        <vehicle id="f2.3" speed="11.013167" pos="2435.144418" lane="e_0"/>
        <vehicle id="f2.4" speed="10.772516" pos="2414.248510" lane="e_0"/>
        <vehicle id="f2.5" speed="12.212619" pos="2394.120778" lane="e_0"/>
        <vehicle id="f2.6" speed="9.683119" pos="2372.502690" lane="e_0"/>
        <vehicle id="f2.7" speed="12.895754" pos="2353.164566" lane="e_0"/>
        <vehicle id="f2.8" speed="11.004048" pos="2267.695864" lane="e_0"/>
        <vehicle id="f2.9" speed="11.218788" pos="2141.874214" lane="e_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="f2.0" speed="12.596899" pos="2745.637410" lane="e_0"/>
        <vehicle id="f2.1" speed="12.328293" pos="2723.200337" lane="e_0"/>
        <vehicle id="f2.10" speed="11.851176" pos="2132.327037" lane="e_0"/>
        <vehicle id="f2.11" speed="10.901648" pos="2111.763417" lane="e_0"/>
        <vehicle id="f2.2" speed="12.397070" pos="2701.370371" lane="e_0"/>
        <vehicle id="f2.3" speed="11.707734" pos="2446.852152" lane="e_0"/>
        <vehicle id="f2.4" speed="11.390115" pos="2425.638625" lane="e_0"/>
        <vehicle id="f2.5" speed="10.228259" pos="2404.349037" lane="e_0"/>
        <vehicle id="f2.6" speed="11.341369" pos="2383.844059" lane="e_0"/>
        <vehicle id="f2.7" speed="10.102179" pos="2363.266745" lane="e_0"/>
        <vehicle id="f2.8" speed="11.288337" pos="2278.984201" lane="e_0"/>
        <vehicle id="f2.9" speed="11.458625" pos="2153.332839" lane="e_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="f2.0" speed="12.043327" pos="2757.680737" lane="e_0"/>
        <vehicle id="f2.1" speed="12.529456" pos="2735.729793" lane="e_0"/>
        <vehicle id="f2.10" speed="11.933664" pos="2144.260702" lane="e_0"/>
        <vehicle id="f2.11" speed="12.013808" pos="2123.777225" lane="e_0"/>
        <vehicle id="f2.2" speed="12.065783" pos="2713.436153" lane="e_0"/>
        <vehicle id="f2.3" speed="11.760784" pos="2458.612935" lane="e_0"/>
        <vehicle id="f2.4" speed="11.644423" pos="2437.283048" lane="e_0"/>
        <vehicle id="f2.5" speed="11.065940" pos="2415.414978" lane="e_0"/>
        <vehicle id="f2.6" speed="10.540507" pos="2394.384566" lane="e_0"/>
        <vehicle id="f2.7" speed="11.304511" pos="2374.571257" lane="e_0"/>
        <vehicle id="f2.8" speed="11.551722" pos="2290.535923" lane="e_0"/>
        <vehicle id="f2.9" speed="10.477010" pos="2163.809849" lane="e_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="f2.0" speed="12.907075" pos="2770.587812" lane="e_0"/>
        <vehicle id="f2.1" speed="11.716323" pos="2747.446116" lane="e_0"/>
        <vehicle id="f2.10" speed="10.977502" pos="2155.238203" lane="e_0"/>
        <vehicle id="f2.11" speed="11.469182" pos="2135.246407" lane="e_0"/>
        <vehicle id="f2.2" speed="13.165337" pos="2726.601491" lane="e_0"/>
        <vehicle id="f2.3" speed="11.230292" pos="2469.843227" lane="e_0"/>
        <vehicle id="f2.4" speed="12.250396" pos="2449.533444" lane="e_0"/>
        <vehicle id="f2.5" speed="11.549773" pos="2426.964751" lane="e_0"/>
        <vehicle id="f2.6" speed="11.297296" pos="2405.681862" lane="e_0"/>
        <vehicle id="f2.7" speed="10.032889" pos="2384.604146" lane="e_0"/>
        <vehicle id="f2.8" speed="11.568464" pos="2302.104387" lane="e_0"/>
        <vehicle id="f2.9" speed="10.746330" pos="2174.556179" lane="e_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="f2.0" speed="12.136050" pos="2782.723862" lane="e_0"/>
        <vehicle id="f2.1" speed="13.568093" pos="2761.014210" lane="e_0"/>
        <vehicle id="f2.10" speed="10.502485" pos="2165.740689" lane="e_0"/>
        <vehicle id="f2.11" speed="10.855954" pos="2146.102361" lane="e_0"/>
        <vehicle id="f2.2" speed="11.876339" pos="2738.477829" lane="e_0"/>
        <vehicle id="f2.3" speed="12.197584" pos="2482.040811" lane="e_0"/>
        <vehicle id="f2.4" speed="10.571069" pos="2460.104513" lane="e_0"/>
        <vehicle id="f2.5" speed="11.992393" pos="2438.957144" lane="e_0"/>
        <vehicle id="f2.6" speed="11.036047" pos="2416.717909" lane="e_0"/>
        <vehicle id="f2.7" speed="11.255457" pos="2395.859603" lane="e_0"/>
        <vehicle id="f2.8" speed="12.016828" pos="2314.121216" lane="e_0"/>
        <vehicle id="f2.9" speed="10.700163" pos="2185.256341" lane="e_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="f2.0" speed="13.170286" pos="2795.894148" lane="e_0"/>
        <vehicle id="f2.1" speed="12.674417" pos="2773.688626" lane="e_0"/>
        <vehicle id="f2.10" speed="10.845124" pos="2176.585812" lane="e_0"/>
        <vehicle id="f2.11" speed="10.408360" pos="2156.510721" lane="e_0"/>
        <vehicle id="f2.2" speed="13.157090" pos="2751.634919" lane="e_0"/>
        <vehicle id="f2.3" speed="12.077126" pos="2494.117938" lane="e_0"/>
        <vehicle id="f2.4" speed="12.144870" pos="2472.249383" lane="e_0"/>
        <vehicle id="f2.5" speed="10.704934" pos="2449.662078" lane="e_0"/>
        <vehicle id="f2.6" speed="12.585872" pos="2429.303781" lane="e_0"/>
        <vehicle id="f2.7" speed="11.250403" pos="2407.110006" lane="e_0"/>
        <vehicle id="f2.8" speed="11.531989" pos="2325.653204" lane="e_0"/>
        <vehicle id="f2.9" speed="11.474979" pos="2196.731320" lane="e_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="f2.0" speed="12.962814" pos="2808.856962" lane="e_0"/>
        <vehicle id="f2.1" speed="13.552802" pos="2787.241428" lane="e_0"/>
        <vehicle id="f2.10" speed="10.585165" pos="2187.170977" lane="e_0"/>
        <vehicle id="f2.11" speed="10.829660" pos="2167.340381" lane="e_0"/>
        <vehicle id="f2.2" speed="12.453538" pos="2764.088457" lane="e_0"/>
        <vehicle id="f2.3" speed="11.483305" pos="2505.601243" lane="e_0"/>
        <vehicle id="f2.4" speed="12.416900" pos="2484.666282" lane="e_0"/>
        <vehicle id="f2.5" speed="12.775657" pos="2462.437735" lane="e_0"/>
        <vehicle id="f2.6" speed="10.655045" pos="2439.958826" lane="e_0"/>
        <vehicle id="f2.7" speed="12.251346" pos="2419.361352" lane="e_0"/>
        <vehicle id="f2.8" speed="11.694704" pos="2337.347909" lane="e_0"/>
        <vehicle id="f2.9" speed="11.332190" pos="2208.063511" lane="e_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="f2.0" speed="12.977432" pos="2821.834394" lane="e_0"/>
        <vehicle id="f2.1" speed="13.331614" pos="2800.573042" lane="e_0"/>
        <vehicle id="f2.10" speed="11.080184" pos="2198.251161" lane="e_0"/>
        <vehicle id="f2.11" speed="10.787481" pos="2178.127862" lane="e_0"/>
        <vehicle id="f2.2" speed="13.473616" pos="2777.562073" lane="e_0"/>
        <vehicle id="f2.3" speed="12.145687" pos="2517.746930" lane="e_0"/>
        <vehicle id="f2.4" speed="11.248930" pos="2495.915212" lane="e_0"/>
        <vehicle id="f2.5" speed="12.676874" pos="2475.114609" lane="e_0"/>
        <vehicle id="f2.6" speed="12.740837" pos="2452.699663" lane="e_0"/>
        <vehicle id="f2.7" speed="10.844935" pos="2430.206286" lane="e_0"/>
        <vehicle id="f2.8" speed="10.990815" pos="2348.338724" lane="e_0"/>
        <vehicle id="f2.9" speed="10.955634" pos="2219.019145" lane="e_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="f2.0" speed="12.317808" pos="2834.152202" lane="e_0"/>
        <vehicle id="f2.1" speed="12.334929" pos="2812.907971" lane="e_0"/>
        <vehicle id="f2.10" speed="10.752174" pos="2209.003335" lane="e_0"/>
        <vehicle id="f2.11" speed="11.457813" pos="2189.585675" lane="e_0"/>
        <vehicle id="f2.2" speed="12.934122" pos="2790.496195" lane="e_0"/>
        <vehicle id="f2.3" speed="11.121709" pos="2528.868639" lane="e_0"/>
        <vehicle id="f2.4" speed="11.635587" pos="2507.550800" lane="e_0"/>
        <vehicle id="f2.5" speed="10.918682" pos="2486.033290" lane="e_0"/>
        <vehicle id="f2.6" speed="12.242400" pos="2464.942063" lane="e_0"/>
        <vehicle id="f2.7" speed="13.393430" pos="2443.599717" lane="e_0"/>
        <vehicle id="f2.8" speed="11.316354" pos="2359.655078" lane="e_0"/>
        <vehicle id="f2.9" speed="11.111002" pos="2230.130147" lane="e_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="f2.0" speed="12.982188" pos="2847.134390" lane="e_0"/>
        <vehicle id="f2.1" speed="12.478291" pos="2825.386261" lane="e_0"/>
        <vehicle id="f2.10" speed="11.675817" pos="2220.679153" lane="e_0"/>
        <vehicle id="f2.11" speed="10.227131" pos="2199.812807" lane="e_0"/>
        <vehicle id="f2.2" speed="13.059915" pos="2803.556109" lane="e_0"/>
        <vehicle id="f2.3" speed="10.957207" pos="2539.825846" lane="e_0"/>
        <vehicle id="f2.4" speed="11.277910" pos="2518.828710" lane="e_0"/>
        <vehicle id="f2.5" speed="12.243984" pos="2498.277274" lane="e_0"/>
        <vehicle id="f2.6" speed="11.785319" pos="2476.727382" lane="e_0"/>
        <vehicle id="f2.7" speed="12.126828" pos="2455.726544" lane="e_0"/>
        <vehicle id="f2.8" speed="11.630862" pos="2371.285940" lane="e_0"/>
        <vehicle id="f2.9" speed="10.932059" pos="2241.062205" lane="e_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="f2.0" speed="12.722065" pos="2859.856456" lane="e_0"/>
        <vehicle id="f2.1" speed="12.676292" pos="2838.062553" lane="e_0"/>
        <vehicle id="f2.10" speed="10.434763" pos="2231.113916" lane="e_0"/>
        <vehicle id="f2.11" speed="11.783179" pos="2211.595985" lane="e_0"/>
        <vehicle id="f2.2" speed="12.086698" pos="2815.642808" lane="e_0"/>
        <vehicle id="f2.3" speed="12.227166" pos="2552.053012" lane="e_0"/>
        <vehicle id="f2.4" speed="10.579908" pos="2529.408617" lane="e_0"/>
        <vehicle id="f2.5" speed="11.444352" pos="2509.721626" lane="e_0"/>
        <vehicle id="f2.6" speed="12.751479" pos="2489.478861" lane="e_0"/>
        <vehicle id="f2.7" speed="11.683800" pos="2467.410344" lane="e_0"/>
        <vehicle id="f2.8" speed="11.563410" pos="2382.849350" lane="e_0"/>
        <vehicle id="f2.9" speed="11.621435" pos="2252.683640" lane="e_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="f2.0" speed="13.064626" pos="2872.921082" lane="e_0"/>
        <vehicle id="f2.1" speed="13.202514" pos="2851.265067" lane="e_0"/>
        <vehicle id="f2.10" speed="12.176081" pos="2243.289997" lane="e_0"/>
        <vehicle id="f2.11" speed="10.065848" pos="2221.661833" lane="e_0"/>
        <vehicle id="f2.2" speed="12.351908" pos="2827.994716" lane="e_0"/>
        <vehicle id="f2.3" speed="12.137716" pos="2564.190727" lane="e_0"/>
        <vehicle id="f2.4" speed="12.469226" pos="2541.877844" lane="e_0"/>
        <vehicle id="f2.5" speed="10.599269" pos="2520.320895" lane="e_0"/>
        <vehicle id="f2.6" speed="11.458100" pos="2500.936961" lane="e_0"/>
        <vehicle id="f2.7" speed="13.184294" pos="2480.594639" lane="e_0"/>
        <vehicle id="f2.8" speed="10.987219" pos="2393.836568" lane="e_0"/>
        <vehicle id="f2.9" speed="10.997858" pos="2263.681498" lane="e_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="f2.0" speed="12.270735" pos="2885.191816" lane="e_0"/>
        <vehicle id="f2.1" speed="12.387326" pos="2863.652393" lane="e_0"/>
        <vehicle id="f2.10" speed="11.467253" pos="2254.757250" lane="e_0"/>
        <vehicle id="f2.11" speed="11.747429" pos="2233.409262" lane="e_0"/>
        <vehicle id="f2.2" speed="12.850722" pos="2840.845438" lane="e_0"/>
        <vehicle id="f2.3" speed="11.979673" pos="2576.170400" lane="e_0"/>
        <vehicle id="f2.4" speed="12.880829" pos="2554.758673" lane="e_0"/>
        <vehicle id="f2.5" speed="12.780406" pos="2533.101301" lane="e_0"/>
        <vehicle id="f2.6" speed="10.155656" pos="2511.092617" lane="e_0"/>
        <vehicle id="f2.7" speed="11.783236" pos="2492.377874" lane="e_0"/>
        <vehicle id="f2.8" speed="11.020910" pos="2404.857479" lane="e_0"/>
        <vehicle id="f2.9" speed="10.908302" pos="2274.589799" lane="e_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="f2.0" speed="12.006799" pos="2897.198616" lane="e_0"/>
        <vehicle id="f2.1" speed="12.818902" pos="2876.471295" lane="e_0"/>
        <vehicle id="f2.10" speed="10.166955" pos="2264.924205" lane="e_0"/>
        <vehicle id="f2.11" speed="11.128238" pos="2244.537500" lane="e_0"/>
        <vehicle id="f2.2" speed="12.586993" pos="2853.432430" lane="e_0"/>
        <vehicle id="f2.3" speed="11.022792" pos="2587.193192" lane="e_0"/>
        <vehicle id="f2.4" speed="11.821772" pos="2566.580445" lane="e_0"/>
        <vehicle id="f2.5" speed="13.238448" pos="2546.339749" lane="e_0"/>
        <vehicle id="f2.6" speed="11.958828" pos="2523.051445" lane="e_0"/>
        <vehicle id="f2.7" speed="9.804666" pos="2502.182541" lane="e_0"/>
        <vehicle id="f2.8" speed="11.869438" pos="2416.726917" lane="e_0"/>
        <vehicle id="f2.9" speed="10.813882" pos="2285.403682" lane="e_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="f2.0" speed="11.940331" pos="2909.138947" lane="e_0"/>
        <vehicle id="f2.1" speed="11.484993" pos="2887.956289" lane="e_0"/>
        <vehicle id="f2.10" speed="10.676348" pos="2275.600553" lane="e_0"/>
        <vehicle id="f2.11" speed="9.909944" pos="2254.447444" lane="e_0"/>
        <vehicle id="f2.2" speed="12.856021" pos="2866.288452" lane="e_0"/>
        <vehicle id="f2.3" speed="11.197621" pos="2598.390814" lane="e_0"/>
        <vehicle id="f2.4" speed="10.700661" pos="2577.281106" lane="e_0"/>
        <vehicle id="f2.5" speed="11.686461" pos="2558.026210" lane="e_0"/>
        <vehicle id="f2.6" speed="13.145114" pos="2536.196560" lane="e_0"/>
        <vehicle id="f2.7" speed="11.345393" pos="2513.527934" lane="e_0"/>
        <vehicle id="f2.8" speed="11.628207" pos="2428.355124" lane="e_0"/>
        <vehicle id="f2.9" speed="11.631512" pos="2297.035193" lane="e_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="f2.0" speed="12.452985" pos="2921.591932" lane="e_0"/>
        <vehicle id="f2.1" speed="11.808904" pos="2899.765192" lane="e_0"/>
        <vehicle id="f2.10" speed="12.185689" pos="2287.786241" lane="e_0"/>
        <vehicle id="f2.11" speed="10.717202" pos="2265.164645" lane="e_0"/>
        <vehicle id="f2.2" speed="11.602223" pos="2877.890674" lane="e_0"/>
        <vehicle id="f2.3" speed="11.177381" pos="2609.568195" lane="e_0"/>
        <vehicle id="f2.4" speed="10.982335" pos="2588.263440" lane="e_0"/>
        <vehicle id="f2.5" speed="10.463726" pos="2568.489935" lane="e_0"/>
        <vehicle id="f2.6" speed="11.942016" pos="2548.138575" lane="e_0"/>
        <vehicle id="f2.7" speed="12.902813" pos="2526.430747" lane="e_0"/>
        <vehicle id="f2.8" speed="12.204945" pos="2440.560069" lane="e_0"/>
        <vehicle id="f2.9" speed="11.051338" pos="2308.086531" lane="e_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="f2.0" speed="12.601698" pos="2934.193630" lane="e_0"/>
        <vehicle id="f2.1" speed="12.971118" pos="2912.736310" lane="e_0"/>
        <vehicle id="f2.10" speed="10.833524" pos="2298.619765" lane="e_0"/>
        <vehicle id="f2.11" speed="12.879013" pos="2278.043658" lane="e_0"/>
        <vehicle id="f2.2" speed="11.721501" pos="2889.612175" lane="e_0"/>
        <vehicle id="f2.3" speed="12.161410" pos="2621.729605" lane="e_0"/>
        <vehicle id="f2.4" speed="11.281576" pos="2599.545017" lane="e_0"/>
        <vehicle id="f2.5" speed="11.091157" pos="2579.581093" lane="e_0"/>
        <vehicle id="f2.6" speed="10.413888" pos="2558.552463" lane="e_0"/>
        <vehicle id="f2.7" speed="12.489545" pos="2538.920292" lane="e_0"/>
        <vehicle id="f2.8" speed="11.634862" pos="2452.194931" lane="e_0"/>
        <vehicle id="f2.9" speed="10.602342" pos="2318.688873" lane="e_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="f2.0" speed="12.744164" pos="2946.937794" lane="e_0"/>
        <vehicle id="f2.1" speed="11.784613" pos="2924.520924" lane="e_0"/>
        <vehicle id="f2.10" speed="11.200838" pos="2309.820603" lane="e_0"/>
        <vehicle id="f2.11" speed="10.933063" pos="2288.976722" lane="e_0"/>
        <vehicle id="f2.2" speed="13.155105" pos="2902.767280" lane="e_0"/>
        <vehicle id="f2.3" speed="11.801903" pos="2633.531508" lane="e_0"/>
        <vehicle id="f2.4" speed="11.966805" pos="2611.511822" lane="e_0"/>
        <vehicle id="f2.5" speed="11.438606" pos="2591.019698" lane="e_0"/>
        <vehicle id="f2.6" speed="10.769932" pos="2569.322395" lane="e_0"/>
        <vehicle id="f2.7" speed="9.959708" pos="2548.880000" lane="e_0"/>
        <vehicle id="f2.8" speed="11.694173" pos="2463.889104" lane="e_0"/>
        <vehicle id="f2.9" speed="10.879341" pos="2329.568214" lane="e_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="f2.0" speed="12.961713" pos="2959.899507" lane="e_0"/>
        <vehicle id="f2.1" speed="12.746094" pos="2937.267017" lane="e_0"/>
        <vehicle id="f2.10" speed="10.693838" pos="2320.514440" lane="e_0"/>
        <vehicle id="f2.11" speed="11.069429" pos="2300.046150" lane="e_0"/>
        <vehicle id="f2.2" speed="12.580171" pos="2915.347451" lane="e_0"/>
        <vehicle id="f2.3" speed="11.304906" pos="2644.836414" lane="e_0"/>
        <vehicle id="f2.4" speed="11.858256" pos="2623.370078" lane="e_0"/>
        <vehicle id="f2.5" speed="12.011254" pos="2603.030952" lane="e_0"/>
        <vehicle id="f2.6" speed="11.925829" pos="2581.248224" lane="e_0"/>
        <vehicle id="f2.7" speed="10.198519" pos="2559.078519" lane="e_0"/>
        <vehicle id="f2.8" speed="11.552703" pos="2475.441807" lane="e_0"/>
        <vehicle id="f2.9" speed="10.468430" pos="2340.036644" lane="e_0"/>
    </timestep>
    <timestep time="240.000">
        <vehicle id="f2.0" speed="13.065903" pos="2972.965409" lane="e_0"/>
        <vehicle id="f2.1" speed="13.379324" pos="2950.646341" lane="e_0"/>
        <vehicle id="f2.10" speed="9.893433" pos="2330.407874" lane="e_0"/>
        <vehicle id="f2.11" speed="10.850245" pos="2310.896396" lane="e_0"/>
        <vehicle id="f2.2" speed="12.779345" pos="2928.126796" lane="e_0"/>
        <vehicle id="f2.3" speed="11.355571" pos="2656.191985" lane="e_0"/>
        <vehicle id="f2.4" speed="11.904986" pos="2635.275064" lane="e_0"/>
        <vehicle id="f2.5" speed="12.091021" pos="2615.121973" lane="e_0"/>
        <vehicle id="f2.6" speed="12.224158" pos="2593.472383" lane="e_0"/>
        <vehicle id="f2.7" speed="12.758671" pos="2571.837190" lane="e_0"/>
        <vehicle id="f2.8" speed="11.993273" pos="2487.435080" lane="e_0"/>
        <vehicle id="f2.9" speed="11.400673" pos="2351.437317" lane="e_0"/>
    </timestep>
    <timestep time="241.000">
        <vehicle id="f2.0" speed="12.945436" pos="2985.910845" lane="e_0"/>
        <vehicle id="f2.1" speed="12.483714" pos="2963.130055" lane="e_0"/>
        <vehicle id="f2.10" speed="11.153975" pos="2341.561848" lane="e_0"/>
        <vehicle id="f2.11" speed="10.116764" pos="2321.013160" lane="e_0"/>
        <vehicle id="f2.2" speed="12.570283" pos="2940.697079" lane="e_0"/>
        <vehicle id="f2.3" speed="11.294548" pos="2667.486534" lane="e_0"/>
        <vehicle id="f2.4" speed="11.501675" pos="2646.776739" lane="e_0"/>
        <vehicle id="f2.5" speed="11.188503" pos="2626.310476" lane="e_0"/>
        <vehicle id="f2.6" speed="11.676759" pos="2605.149142" lane="e_0"/>
        <vehicle id="f2.7" speed="12.307695" pos="2584.144885" lane="e_0"/>
        <vehicle id="f2.8" speed="11.440531" pos="2498.875611" lane="e_0"/>
        <vehicle id="f2.9" speed="11.285946" pos="2362.723263" lane="e_0"/>
    </timestep>
    <timestep time="242.000">
        <vehicle id="f2.0" speed="12.173846" pos="2998.084691" lane="e_0"/>
        <vehicle id="f2.1" speed="12.383721" pos="2975.513776" lane="e_0"/>
        <vehicle id="f2.10" speed="12.039222" pos="2353.601071" lane="e_0"/>
        <vehicle id="f2.11" speed="10.842378" pos="2331.855538" lane="e_0"/>
        <vehicle id="f2.2" speed="12.643503" pos="2953.340582" lane="e_0"/>
        <vehicle id="f2.3" speed="12.187726" pos="2679.674260" lane="e_0"/>
        <vehicle id="f2.4" speed="11.226340" pos="2658.003079" lane="e_0"/>
        <vehicle id="f2.5" speed="10.862397" pos="2637.172873" lane="e_0"/>
        <vehicle id="f2.6" speed="11.344252" pos="2616.493394" lane="e_0"/>
        <vehicle id="f2.7" speed="11.533313" pos="2595.678198" lane="e_0"/>
        <vehicle id="f2.8" speed="11.493449" pos="2510.369060" lane="e_0"/>
        <vehicle id="f2.9" speed="11.165461" pos="2373.888724" lane="e_0"/>
    </timestep>
    <timestep time="243.000">
        <vehicle id="f2.1" speed="12.506533" pos="2988.020309" lane="e_0"/>
        <vehicle id="f2.10" speed="10.416085" pos="2364.017156" lane="e_0"/>
        <vehicle id="f2.11" speed="12.004271" pos="2343.859808" lane="e_0"/>
        <vehicle id="f2.2" speed="12.358500" pos="2965.699082" lane="e_0"/>
        <vehicle id="f2.3" speed="11.104418" pos="2690.778677" lane="e_0"/>
        <vehicle id="f2.4" speed="12.071504" pos="2670.074583" lane="e_0"/>
        <vehicle id="f2.5" speed="10.756383" pos="2647.929255" lane="e_0"/>
        <vehicle id="f2.6" speed="10.603581" pos="2627.096975" lane="e_0"/>
        <vehicle id="f2.7" speed="11.452663" pos="2607.130861" lane="e_0"/>
        <vehicle id="f2.8" speed="11.406413" pos="2521.775473" lane="e_0"/>
        <vehicle id="f2.9" speed="11.375785" pos="2385.264509" lane="e_0"/>
    </timestep>
    <timestep time="244.000">
        <vehicle id="f2.10" speed="11.212927" pos="2375.230083" lane="e_0"/>
        <vehicle id="f2.11" speed="10.856309" pos="2354.716118" lane="e_0"/>
        <vehicle id="f2.2" speed="12.091692" pos="2977.790774" lane="e_0"/>
        <vehicle id="f2.3" speed="11.772972" pos="2702.551649" lane="e_0"/>
        <vehicle id="f2.4" speed="11.530116" pos="2681.604699" lane="e_0"/>
        <vehicle id="f2.5" speed="12.430110" pos="2660.359366" lane="e_0"/>
        <vehicle id="f2.6" speed="10.804825" pos="2637.901800" lane="e_0"/>
        <vehicle id="f2.7" speed="10.618536" pos="2617.749397" lane="e_0"/>
        <vehicle id="f2.8" speed="11.436897" pos="2533.212369" lane="e_0"/>
        <vehicle id="f2.9" speed="10.648864" pos="2395.913372" lane="e_0"/>
    </timestep>
    <timestep time="245.000">
        <vehicle id="f2.10" speed="11.184532" pos="2386.414615" lane="e_0"/>
        <vehicle id="f2.11" speed="11.328237" pos="2366.044354" lane="e_0"/>
        <vehicle id="f2.2" speed="14.520654" pos="2992.311427" lane="e_0"/>
        <vehicle id="f2.3" speed="11.231068" pos="2713.782717" lane="e_0"/>
        <vehicle id="f2.4" speed="11.400059" pos="2693.004757" lane="e_0"/>
        <vehicle id="f2.5" speed="11.741285" pos="2672.100651" lane="e_0"/>
        <vehicle id="f2.6" speed="12.090520" pos="2649.992320" lane="e_0"/>
        <vehicle id="f2.7" speed="10.637940" pos="2628.387336" lane="e_0"/>
        <vehicle id="f2.8" speed="12.024337" pos="2545.236706" lane="e_0"/>
        <vehicle id="f2.9" speed="10.913358" pos="2406.826731" lane="e_0"/>
    </timestep>
    <timestep time="246.000">
        <vehicle id="f2.10" speed="11.257877" pos="2397.672492" lane="e_0"/>
        <vehicle id="f2.11" speed="11.619497" pos="2377.663852" lane="e_0"/>
        <vehicle id="f2.3" speed="11.573468" pos="2725.356185" lane="e_0"/>
        <vehicle id="f2.4" speed="11.677762" pos="2704.682519" lane="e_0"/>
        <vehicle id="f2.5" speed="11.530801" pos="2683.631452" lane="e_0"/>
        <vehicle id="f2.6" speed="11.585933" pos="2661.578253" lane="e_0"/>
        <vehicle id="f2.7" speed="12.671802" pos="2641.059138" lane="e_0"/>
        <vehicle id="f2.8" speed="11.617964" pos="2556.854670" lane="e_0"/>
        <vehicle id="f2.9" speed="11.167346" pos="2417.994077" lane="e_0"/>
    </timestep>
    <timestep time="247.000">
        <vehicle id="f2.10" speed="10.857018" pos="2408.529510" lane="e_0"/>
        <vehicle id="f2.11" speed="10.903629" pos="2388.567480" lane="e_0"/>
        <vehicle id="f2.3" speed="11.107893" pos="2736.464078" lane="e_0"/>
        <vehicle id="f2.4" speed="11.580007" pos="2716.262526" lane="e_0"/>
        <vehicle id="f2.5" speed="11.722967" pos="2695.354418" lane="e_0"/>
        <vehicle id="f2.6" speed="11.767140" pos="2673.345393" lane="e_0"/>
        <vehicle id="f2.7" speed="11.394064" pos="2652.453202" lane="e_0"/>
        <vehicle id="f2.8" speed="11.504686" pos="2568.359356" lane="e_0"/>
        <vehicle id="f2.9" speed="11.268658" pos="2429.262734" lane="e_0"/>
    </timestep>
    <timestep time="248.000">
        <vehicle id="f2.10" speed="11.587606" pos="2420.117116" lane="e_0"/>
        <vehicle id="f2.11" speed="10.276306" pos="2398.843787" lane="e_0"/>
        <vehicle id="f2.3" speed="12.116028" pos="2748.580106" lane="e_0"/>
        <vehicle id="f2.4" speed="11.426198" pos="2727.688725" lane="e_0"/>
        <vehicle id="f2.5" speed="11.341280" pos="2706.695699" lane="e_0"/>
        <vehicle id="f2.6" speed="12.142914" pos="2685.488306" lane="e_0"/>
        <vehicle id="f2.7" speed="11.902697" pos="2664.355900" lane="e_0"/>
        <vehicle id="f2.8" speed="10.997689" pos="2579.357045" lane="e_0"/>
        <vehicle id="f2.9" speed="11.216901" pos="2440.479635" lane="e_0"/>
    </timestep>
    <timestep time="249.000">
        <vehicle id="f2.10" speed="11.249449" pos="2431.366566" lane="e_0"/>
        <vehicle id="f2.11" speed="11.055080" pos="2409.898867" lane="e_0"/>
        <vehicle id="f2.3" speed="11.386110" pos="2759.966217" lane="e_0"/>
        <vehicle id="f2.4" speed="12.529073" pos="2740.217798" lane="e_0"/>
        <vehicle id="f2.5" speed="11.692060" pos="2718.387759" lane="e_0"/>
        <vehicle id="f2.6" speed="11.364715" pos="2696.853021" lane="e_0"/>
        <vehicle id="f2.7" speed="11.633563" pos="2675.989463" lane="e_0"/>
        <vehicle id="f2.8" speed="11.479597" pos="2590.836642" lane="e_0"/>
        <vehicle id="f2.9" speed="11.565525" pos="2452.045161" lane="e_0"/>
    </timestep>
    <timestep time="250.000">
        <vehicle id="f2.10" speed="11.882196" pos="2443.248762" lane="e_0"/>
        <vehicle id="f2.11" speed="11.725043" pos="2421.623910" lane="e_0"/>
        <vehicle id="f2.3" speed="11.931732" pos="2771.897948" lane="e_0"/>
        <vehicle id="f2.4" speed="11.083287" pos="2751.301084" lane="e_0"/>
        <vehicle id="f2.5" speed="12.823985" pos="2731.211744" lane="e_0"/>
        <vehicle id="f2.6" speed="12.165754" pos="2709.018775" lane="e_0"/>
        <vehicle id="f2.7" speed="10.881840" pos="2686.871303" lane="e_0"/>
        <vehicle id="f2.8" speed="12.162379" pos="2602.999021" lane="e_0"/>
        <vehicle id="f2.9" speed="11.161029" pos="2463.206190" lane="e_0"/>
    </timestep>
    <timestep time="251.000">
        <vehicle id="f2.10" speed="11.008565" pos="2454.257327" lane="e_0"/>
        <vehicle id="f2.11" speed="12.306087" pos="2433.929997" lane="e_0"/>
        <vehicle id="f2.3" speed="11.564162" pos="2783.462110" lane="e_0"/>
        <vehicle id="f2.4" speed="11.736365" pos="2763.037449" lane="e_0"/>
        <vehicle id="f2.5" speed="11.146867" pos="2742.358612" lane="e_0"/>
        <vehicle id="f2.6" speed="12.576439" pos="2721.595214" lane="e_0"/>
        <vehicle id="f2.7" speed="11.915112" pos="2698.786414" lane="e_0"/>
        <vehicle id="f2.8" speed="12.068441" pos="2615.067462" lane="e_0"/>
        <vehicle id="f2.9" speed="11.175507" pos="2474.381697" lane="e_0"/>
    </timestep>
    <timestep time="252.000">
        <vehicle id="f2.10" speed="11.440223" pos="2465.697550" lane="e_0"/>
        <vehicle id="f2.11" speed="11.121321" pos="2445.051317" lane="e_0"/>
        <vehicle id="f2.3" speed="11.475618" pos="2794.937729" lane="e_0"/>
        <vehicle id="f2.4" speed="11.215040" pos="2774.252489" lane="e_0"/>
        <vehicle id="f2.5" speed="10.983698" pos="2753.342309" lane="e_0"/>
        <vehicle id="f2.6" speed="10.933233" pos="2732.528448" lane="e_0"/>
        <vehicle id="f2.7" speed="13.158607" pos="2711.945021" lane="e_0"/>
        <vehicle id="f2.8" speed="12.040771" pos="2627.108233" lane="e_0"/>
        <vehicle id="f2.9" speed="11.268635" pos="2485.650332" lane="e_0"/>
    </timestep>
    <timestep time="253.000">
        <vehicle id="f2.10" speed="10.646690" pos="2476.344240" lane="e_0"/>
        <vehicle id="f2.11" speed="10.911138" pos="2455.962455" lane="e_0"/>
        <vehicle id="f2.3" speed="12.192195" pos="2807.129924" lane="e_0"/>
        <vehicle id="f2.4" speed="11.257959" pos="2785.510448" lane="e_0"/>
        <vehicle id="f2.5" speed="10.989097" pos="2764.331406" lane="e_0"/>
        <vehicle id="f2.6" speed="11.296334" pos="2743.824782" lane="e_0"/>
        <vehicle id="f2.7" speed="10.786685" pos="2722.731706" lane="e_0"/>
        <vehicle id="f2.8" speed="11.564359" pos="2638.672592" lane="e_0"/>
        <vehicle id="f2.9" speed="11.118641" pos="2496.768973" lane="e_0"/>
    </timestep>
    <timestep time="254.000">
        <vehicle id="f2.10" speed="11.452745" pos="2487.796985" lane="e_0"/>
        <vehicle id="f2.11" speed="10.689511" pos="2466.651966" lane="e_0"/>
        <vehicle id="f2.3" speed="11.322867" pos="2818.452790" lane="e_0"/>
        <vehicle id="f2.4" speed="11.786917" pos="2797.297366" lane="e_0"/>
        <vehicle id="f2.5" speed="11.484374" pos="2775.815780" lane="e_0"/>
        <vehicle id="f2.6" speed="10.900312" pos="2754.725094" lane="e_0"/>
        <vehicle id="f2.7" speed="10.938100" pos="2733.669806" lane="e_0"/>
        <vehicle id="f2.8" speed="11.129172" pos="2649.801765" lane="e_0"/>
        <vehicle id="f2.9" speed="11.010079" pos="2507.779052" lane="e_0"/>
    </timestep>
    <timestep time="255.000">
        <vehicle id="f2.10" speed="11.199938" pos="2498.996923" lane="e_0"/>
        <vehicle id="f2.11" speed="10.965582" pos="2477.617548" lane="e_0"/>
        <vehicle id="f2.3" speed="12.094372" pos="2830.547163" lane="e_0"/>
        <vehicle id="f2.4" speed="12.055609" pos="2809.352974" lane="e_0"/>
        <vehicle id="f2.5" speed="12.167465" pos="2787.983246" lane="e_0"/>
        <vehicle id="f2.6" speed="10.903444" pos="2765.628538" lane="e_0"/>
        <vehicle id="f2.7" speed="11.710758" pos="2745.380564" lane="e_0"/>
        <vehicle id="f2.8" speed="12.098063" pos="2661.899828" lane="e_0"/>
        <vehicle id="f2.9" speed="11.045141" pos="2518.824192" lane="e_0"/>
    </timestep>
    <timestep time="256.000">
        <vehicle id="f2.10" speed="10.258146" pos="2509.255069" lane="e_0"/>
        <vehicle id="f2.11" speed="11.977628" pos="2489.595176" lane="e_0"/>
        <vehicle id="f2.3" speed="12.172662" pos="2842.719825" lane="e_0"/>
        <vehicle id="f2.4" speed="12.576165" pos="2821.929139" lane="e_0"/>
        <vehicle id="f2.5" speed="11.827978" pos="2799.811224" lane="e_0"/>
        <vehicle id="f2.6" speed="12.904137" pos="2778.532675" lane="e_0"/>
        <vehicle id="f2.7" speed="11.225842" pos="2756.606407" lane="e_0"/>
        <vehicle id="f2.8" speed="11.670066" pos="2673.569894" lane="e_0"/>
        <vehicle id="f2.9" speed="11.501647" pos="2530.325840" lane="e_0"/>
    </timestep>
    <timestep time="257.000">
        <vehicle id="f2.10" speed="11.674429" pos="2520.929498" lane="e_0"/>
        <vehicle id="f2.11" speed="9.609109" pos="2499.204285" lane="e_0"/>
        <vehicle id="f2.3" speed="11.828865" pos="2854.548690" lane="e_0"/>
        <vehicle id="f2.4" speed="12.410702" pos="2834.339841" lane="e_0"/>
        <vehicle id="f2.5" speed="12.597009" pos="2812.408233" lane="e_0"/>
        <vehicle id="f2.6" speed="11.717763" pos="2790.250438" lane="e_0"/>
        <vehicle id="f2.7" speed="13.357136" pos="2769.963542" lane="e_0"/>
        <vehicle id="f2.8" speed="11.363255" pos="2684.933149" lane="e_0"/>
        <vehicle id="f2.9" speed="11.542815" pos="2541.868655" lane="e_0"/>
    </timestep>
    <timestep time="258.000">
        <vehicle id="f2.10" speed="11.343739" pos="2532.273238" lane="e_0"/>
        <vehicle id="f2.11" speed="10.944082" pos="2510.148367" lane="e_0"/>
        <vehicle id="f2.3" speed="11.616002" pos="2866.164692" lane="e_0"/>
        <vehicle id="f2.4" speed="10.867206" pos="2845.207046" lane="e_0"/>
        <vehicle id="f2.5" speed="12.192246" pos="2824.600479" lane="e_0"/>
        <vehicle id="f2.6" speed="13.277183" pos="2803.527621" lane="e_0"/>
        <vehicle id="f2.7" speed="12.051214" pos="2782.014756" lane="e_0"/>
        <vehicle id="f2.8" speed="11.020570" pos="2695.953718" lane="e_0"/>
        <vehicle id="f2.9" speed="11.315591" pos="2553.184246" lane="e_0"/>
    </timestep>
    <timestep time="259.000">
        <vehicle id="f2.10" speed="11.568281" pos="2543.841518" lane="e_0"/>
        <vehicle id="f2.11" speed="11.570193" pos="2521.718560" lane="e_0"/>
        <vehicle id="f2.3" speed="11.111574" pos="2877.276266" lane="e_0"/>
        <vehicle id="f2.4" speed="11.475404" pos="2856.682450" lane="e_0"/>
        <vehicle id="f2.5" speed="11.022164" pos="2835.622643" lane="e_0"/>
        <vehicle id="f2.6" speed="12.321625" pos="2815.849245" lane="e_0"/>
        <vehicle id="f2.7" speed="12.846283" pos="2794.861039" lane="e_0"/>
        <vehicle id="f2.8" speed="11.579676" pos="2707.533394" lane="e_0"/>
        <vehicle id="f2.9" speed="11.100160" pos="2564.284406" lane="e_0"/>
    </timestep>
    <timestep time="260.000">
        <vehicle id="f2.10" speed="10.797985" pos="2554.639503" lane="e_0"/>
        <vehicle id="f2.11" speed="11.364407" pos="2533.082968" lane="e_0"/>
        <vehicle id="f2.3" speed="11.547950" pos="2888.824216" lane="e_0"/>
        <vehicle id="f2.4" speed="11.590442" pos="2868.272892" lane="e_0"/>
        <vehicle id="f2.5" speed="12.006408" pos="2847.629051" lane="e_0"/>
        <vehicle id="f2.6" speed="11.399943" pos="2827.249188" lane="e_0"/>
        <vehicle id="f2.7" speed="12.537623" pos="2807.398662" lane="e_0"/>
        <vehicle id="f2.8" speed="11.857616" pos="2719.391010" lane="e_0"/>
        <vehicle id="f2.9" speed="11.549056" pos="2575.833462" lane="e_0"/>
    </timestep>
    <timestep time="261.000">
        <vehicle id="f2.10" speed="11.313612" pos="2565.953115" lane="e_0"/>
        <vehicle id="f2.11" speed="11.009452" pos="2544.092420" lane="e_0"/>
        <vehicle id="f2.3" speed="11.977459" pos="2900.801674" lane="e_0"/>
        <vehicle id="f2.4" speed="11.095972" pos="2879.368864" lane="e_0"/>
        <vehicle id="f2.5" speed="11.232446" pos="2858.861497" lane="e_0"/>
        <vehicle id="f2.6" speed="12.086129" pos="2839.335318" lane="e_0"/>
        <vehicle id="f2.7" speed="10.455585" pos="2817.854247" lane="e_0"/>
        <vehicle id="f2.8" speed="12.013071" pos="2731.404082" lane="e_0"/>
        <vehicle id="f2.9" speed="11.613590" pos="2587.447052" lane="e_0"/>
    </timestep>
    <timestep time="262.000">
        <vehicle id="f2.10" speed="11.506292" pos="2577.459407" lane="e_0"/>
        <vehicle id="f2.11" speed="11.468851" pos="2555.561271" lane="e_0"/>
        <vehicle id="f2.3" speed="12.036855" pos="2912.838529" lane="e_0"/>
        <vehicle id="f2.4" speed="12.052034" pos="2891.420898" lane="e_0"/>
        <vehicle id="f2.5" speed="11.427841" pos="2870.289338" lane="e_0"/>
        <vehicle id="f2.6" speed="10.368105" pos="2849.703423" lane="e_0"/>
        <vehicle id="f2.7" speed="11.465092" pos="2829.319339" lane="e_0"/>
        <vehicle id="f2.8" speed="12.027630" pos="2743.431712" lane="e_0"/>
        <vehicle id="f2.9" speed="11.403763" pos="2598.850815" lane="e_0"/>
    </timestep>
    <timestep time="263.000">
        <vehicle id="f2.10" speed="11.915253" pos="2589.374660" lane="e_0"/>
        <vehicle id="f2.11" speed="11.666705" pos="2567.227976" lane="e_0"/>
        <vehicle id="f2.3" speed="11.150318" pos="2923.988847" lane="e_0"/>
        <vehicle id="f2.4" speed="11.391226" pos="2902.812124" lane="e_0"/>
        <vehicle id="f2.5" speed="11.350211" pos="2881.639548" lane="e_0"/>
        <vehicle id="f2.6" speed="11.493613" pos="2861.197036" lane="e_0"/>
        <vehicle id="f2.7" speed="10.318209" pos="2839.637548" lane="e_0"/>
        <vehicle id="f2.8" speed="12.235154" pos="2755.666866" lane="e_0"/>
        <vehicle id="f2.9" speed="11.089334" pos="2609.940149" lane="e_0"/>
    </timestep>
    <timestep time="264.000">
        <vehicle id="f2.10" speed="10.537485" pos="2599.912145" lane="e_0"/>
        <vehicle id="f2.11" speed="11.791233" pos="2579.019209" lane="e_0"/>
        <vehicle id="f2.3" speed="11.159728" pos="2935.148575" lane="e_0"/>
        <vehicle id="f2.4" speed="10.862543" pos="2913.674667" lane="e_0"/>
        <vehicle id="f2.5" speed="11.027351" pos="2892.666900" lane="e_0"/>
        <vehicle id="f2.6" speed="11.138852" pos="2872.335888" lane="e_0"/>
        <vehicle id="f2.7" speed="11.349496" pos="2850.987044" lane="e_0"/>
        <vehicle id="f2.8" speed="12.218422" pos="2767.885288" lane="e_0"/>
        <vehicle id="f2.9" speed="11.588618" pos="2621.528767" lane="e_0"/>
    </timestep>
    <timestep time="265.000">
        <vehicle id="f2.10" speed="11.356062" pos="2611.268207" lane="e_0"/>
        <vehicle id="f2.11" speed="10.976945" pos="2589.996154" lane="e_0"/>
        <vehicle id="f2.3" speed="11.343483" pos="2946.492058" lane="e_0"/>
        <vehicle id="f2.4" speed="10.903173" pos="2924.577841" lane="e_0"/>
        <vehicle id="f2.5" speed="10.864484" pos="2903.531384" lane="e_0"/>
        <vehicle id="f2.6" speed="10.847446" pos="2883.183334" lane="e_0"/>
        <vehicle id="f2.7" speed="11.761471" pos="2862.748516" lane="e_0"/>
        <vehicle id="f2.8" speed="11.034787" pos="2778.920075" lane="e_0"/>
        <vehicle id="f2.9" speed="10.879110" pos="2632.407877" lane="e_0"/>
    </timestep>
    <timestep time="266.000">
        <vehicle id="f2.10" speed="10.499725" pos="2621.767933" lane="e_0"/>
        <vehicle id="f2.11" speed="11.374619" pos="2601.370773" lane="e_0"/>
        <vehicle id="f2.3" speed="11.372805" pos="2957.864863" lane="e_0"/>
        <vehicle id="f2.4" speed="11.520125" pos="2936.097966" lane="e_0"/>
        <vehicle id="f2.5" speed="11.033594" pos="2914.564977" lane="e_0"/>
        <vehicle id="f2.6" speed="11.386768" pos="2894.570102" lane="e_0"/>
        <vehicle id="f2.7" speed="11.089757" pos="2873.838273" lane="e_0"/>
        <vehicle id="f2.8" speed="11.402726" pos="2790.322801" lane="e_0"/>
        <vehicle id="f2.9" speed="11.528587" pos="2643.936464" lane="e_0"/>
    </timestep>
    <timestep time="267.000">
        <vehicle id="f2.10" speed="11.596746" pos="2633.364679" lane="e_0"/>
        <vehicle id="f2.11" speed="10.281435" pos="2611.652209" lane="e_0"/>
        <vehicle id="f2.3" speed="12.177192" pos="2970.042055" lane="e_0"/>
        <vehicle id="f2.4" speed="11.923624" pos="2948.021590" lane="e_0"/>
        <vehicle id="f2.5" speed="11.087086" pos="2925.652064" lane="e_0"/>
        <vehicle id="f2.6" speed="10.393984" pos="2904.964086" lane="e_0"/>
        <vehicle id="f2.7" speed="11.472475" pos="2885.310748" lane="e_0"/>
        <vehicle id="f2.8" speed="10.966587" pos="2801.289388" lane="e_0"/>
        <vehicle id="f2.9" speed="10.603682" pos="2654.540146" lane="e_0"/>
    </timestep>
    <timestep time="268.000">
        <vehicle id="f2.10" speed="11.101894" pos="2644.466573" lane="e_0"/>
        <vehicle id="f2.11" speed="11.473572" pos="2623.125781" lane="e_0"/>
        <vehicle id="f2.3" speed="12.122242" pos="2982.164297" lane="e_0"/>
        <vehicle id="f2.4" speed="12.197247" pos="2960.218837" lane="e_0"/>
        <vehicle id="f2.5" speed="12.529967" pos="2938.182031" lane="e_0"/>
        <vehicle id="f2.6" speed="10.827066" pos="2915.791152" lane="e_0"/>
        <vehicle id="f2.7" speed="10.838259" pos="2896.149007" lane="e_0"/>
        <vehicle id="f2.8" speed="11.115855" pos="2812.405243" lane="e_0"/>
        <vehicle id="f2.9" speed="10.889996" pos="2665.430141" lane="e_0"/>
    </timestep>
    <timestep time="269.000">
        <vehicle id="f2.10" speed="10.606262" pos="2655.072834" lane="e_0"/>
        <vehicle id="f2.11" speed="10.977369" pos="2634.103150" lane="e_0"/>
        <vehicle id="f2.3" speed="11.814725" pos="2993.979022" lane="e_0"/>
        <vehicle id="f2.4" speed="11.692937" pos="2971.911774" lane="e_0"/>
        <vehicle id="f2.5" speed="12.108895" pos="2950.290926" lane="e_0"/>
        <vehicle id="f2.6" speed="12.746980" pos="2928.538132" lane="e_0"/>
        <vehicle id="f2.7" speed="10.214893" pos="2906.363900" lane="e_0"/>
        <vehicle id="f2.8" speed="11.086137" pos="2823.491379" lane="e_0"/>
        <vehicle id="f2.9" speed="10.744690" pos="2676.174832" lane="e_0"/>
    </timestep>
    <timestep time="270.000">
        <vehicle id="f2.10" speed="10.988957" pos="2666.061791" lane="e_0"/>
        <vehicle id="f2.11" speed="10.716605" pos="2644.819756" lane="e_0"/>
        <vehicle id="f2.4" speed="12.165641" pos="2984.077415" lane="e_0"/>
        <vehicle id="f2.5" speed="11.372337" pos="2961.663263" lane="e_0"/>
        <vehicle id="f2.6" speed="11.760010" pos="2940.298142" lane="e_0"/>
        <vehicle id="f2.7" speed="12.326519" pos="2918.690419" lane="e_0"/>
        <vehicle id="f2.8" speed="12.101653" pos="2835.593033" lane="e_0"/>
        <vehicle id="f2.9" speed="11.349731" pos="2687.524563" lane="e_0"/>
    </timestep>
    <timestep time="271.000">
        <vehicle id="f2.10" speed="11.705387" pos="2677.767178" lane="e_0"/>
        <vehicle id="f2.11" speed="11.173846" pos="2655.993601" lane="e_0"/>
        <vehicle id="f2.4" speed="12.926882" pos="2997.004297" lane="e_0"/>
        <vehicle id="f2.5" speed="12.654582" pos="2974.317845" lane="e_0"/>
        <vehicle id="f2.6" speed="11.780970" pos="2952.079112" lane="e_0"/>
        <vehicle id="f2.7" speed="11.722977" pos="2930.413396" lane="e_0"/>
        <vehicle id="f2.8" speed="11.781525" pos="2847.374558" lane="e_0"/>
        <vehicle id="f2.9" speed="10.942880" pos="2698.467442" lane="e_0"/>
    </timestep>
    <timestep time="272.000">
        <vehicle id="f2.10" speed="11.386201" pos="2689.153378" lane="e_0"/>
        <vehicle id="f2.11" speed="11.851724" pos="2667.845325" lane="e_0"/>
        <vehicle id="f2.5" speed="13.140258" pos="2987.458103" lane="e_0"/>
        <vehicle id="f2.6" speed="12.843840" pos="2964.922953" lane="e_0"/>
        <vehicle id="f2.7" speed="11.862502" pos="2942.275898" lane="e_0"/>
        <vehicle id="f2.8" speed="11.674623" pos="2859.049181" lane="e_0"/>
        <vehicle id="f2.9" speed="10.960230" pos="2709.427672" lane="e_0"/>
    </timestep>
    <timestep time="273.000">
        <vehicle id="f2.10" speed="10.801404" pos="2699.954783" lane="e_0"/>
        <vehicle id="f2.11" speed="11.408668" pos="2679.253993" lane="e_0"/>
        <vehicle id="f2.6" speed="13.125921" pos="2978.048874" lane="e_0"/>
        <vehicle id="f2.7" speed="13.287983" pos="2955.563881" lane="e_0"/>
        <vehicle id="f2.8" speed="12.238858" pos="2871.288039" lane="e_0"/>
        <vehicle id="f2.9" speed="11.640506" pos="2721.068179" lane="e_0"/>
    </timestep>
    <timestep time="274.000">
        <vehicle id="f2.10" speed="11.310655" pos="2711.265438" lane="e_0"/>
        <vehicle id="f2.11" speed="10.998324" pos="2690.252317" lane="e_0"/>
        <vehicle id="f2.6" speed="14.083555" pos="2992.132429" lane="e_0"/>
        <vehicle id="f2.7" speed="12.815282" pos="2968.379164" lane="e_0"/>
        <vehicle id="f2.8" speed="11.422576" pos="2882.710615" lane="e_0"/>
        <vehicle id="f2.9" speed="10.930324" pos="2731.998502" lane="e_0"/>
    </timestep>
    <timestep time="275.000">
        <vehicle id="f2.10" speed="10.460648" pos="2721.726086" lane="e_0"/>
        <vehicle id="f2.11" speed="11.369671" pos="2701.621988" lane="e_0"/>
        <vehicle id="f2.7" speed="14.132011" pos="2982.511175" lane="e_0"/>
        <vehicle id="f2.8" speed="11.552852" pos="2894.263467" lane="e_0"/>
        <vehicle id="f2.9" speed="10.613327" pos="2742.611829" lane="e_0"/>
    </timestep>
    <timestep time="276.000">
        <vehicle id="f2.10" speed="11.503798" pos="2733.229884" lane="e_0"/>
        <vehicle id="f2.11" speed="10.116902" pos="2711.738890" lane="e_0"/>
        <vehicle id="f2.7" speed="14.623551" pos="2997.134727" lane="e_0"/>
        <vehicle id="f2.8" speed="11.634989" pos="2905.898456" lane="e_0"/>
        <vehicle id="f2.9" speed="10.547154" pos="2753.158983" lane="e_0"/>
    </timestep>
    <timestep time="277.000">
        <vehicle id="f2.10" speed="10.980446" pos="2744.210330" lane="e_0"/>
        <vehicle id="f2.11" speed="11.814060" pos="2723.552950" lane="e_0"/>
        <vehicle id="f2.8" speed="12.116331" pos="2918.014787" lane="e_0"/>
        <vehicle id="f2.9" speed="11.241407" pos="2764.400390" lane="e_0"/>
    </timestep>
    <timestep time="278.000">
        <vehicle id="f2.10" speed="11.404067" pos="2755.614397" lane="e_0"/>
        <vehicle id="f2.11" speed="11.012074" pos="2734.565024" lane="e_0"/>
        <vehicle id="f2.8" speed="11.573314" pos="2929.588101" lane="e_0"/>
        <vehicle id="f2.9" speed="10.981437" pos="2775.381826" lane="e_0"/>
    </timestep>
    <timestep time="279.000">
        <vehicle id="f2.10" speed="10.897093" pos="2766.511490" lane="e_0"/>
        <vehicle id="f2.11" speed="11.124487" pos="2745.689512" lane="e_0"/>
        <vehicle id="f2.8" speed="11.638221" pos="2941.226322" lane="e_0"/>
        <vehicle id="f2.9" speed="10.945384" pos="2786.327211" lane="e_0"/>
    </timestep>
    <timestep time="280.000">
        <vehicle id="f2.10" speed="10.430891" pos="2776.942381" lane="e_0"/>
        <vehicle id="f2.11" speed="10.771495" pos="2756.461006" lane="e_0"/>
        <vehicle id="f2.8" speed="11.543686" pos="2952.770008" lane="e_0"/>
        <vehicle id="f2.9" speed="10.678780" pos="2797.005990" lane="e_0"/>
    </timestep>
    <timestep time="281.000">
        <vehicle id="f2.10" speed="10.629118" pos="2787.571500" lane="e_0"/>
        <vehicle id="f2.11" speed="11.257017" pos="2767.718023" lane="e_0"/>
        <vehicle id="f2.8" speed="11.327787" pos="2964.097795" lane="e_0"/>
        <vehicle id="f2.9" speed="10.493480" pos="2807.499471" lane="e_0"/>
    </timestep>
    <timestep time="282.000">
        <vehicle id="f2.10" speed="10.577856" pos="2798.149356" lane="e_0"/>
        <vehicle id="f2.11" speed="11.193739" pos="2778.911763" lane="e_0"/>
        <vehicle id="f2.8" speed="11.188814" pos="2975.286609" lane="e_0"/>
        <vehicle id="f2.9" speed="11.481150" pos="2818.980620" lane="e_0"/>
    </timestep>
    <timestep time="283.000">
        <vehicle id="f2.10" speed="12.004857" pos="2810.154213" lane="e_0"/>
        <vehicle id="f2.11" speed="9.796662" pos="2788.708425" lane="e_0"/>
        <vehicle id="f2.8" speed="11.092196" pos="2986.378805" lane="e_0"/>
        <vehicle id="f2.9" speed="10.893944" pos="2829.874564" lane="e_0"/>
    </timestep>
    <timestep time="284.000">
        <vehicle id="f2.10" speed="10.484645" pos="2820.638858" lane="e_0"/>
        <vehicle id="f2.11" speed="11.191517" pos="2799.899942" lane="e_0"/>
        <vehicle id="f2.8" speed="11.016867" pos="2997.395672" lane="e_0"/>
        <vehicle id="f2.9" speed="11.419134" pos="2841.293698" lane="e_0"/>
    </timestep>
    <timestep time="285.000">
        <vehicle id="f2.10" speed="11.741069" pos="2832.379927" lane="e_0"/>
        <vehicle id="f2.11" speed="10.187635" pos="2810.087578" lane="e_0"/>
        <vehicle id="f2.9" speed="11.657313" pos="2852.951011" lane="e_0"/>
    </timestep>
    <timestep time="286.000">
        <vehicle id="f2.10" speed="11.671128" pos="2844.051055" lane="e_0"/>
        <vehicle id="f2.11" speed="12.504903" pos="2822.592481" lane="e_0"/>
        <vehicle id="f2.9" speed="11.112723" pos="2864.063734" lane="e_0"/>
    </timestep>
    <timestep time="287.000">
        <vehicle id="f2.10" speed="11.362811" pos="2855.413865" lane="e_0"/>
        <vehicle id="f2.11" speed="11.801643" pos="2834.394124" lane="e_0"/>
        <vehicle id="f2.9" speed="11.603814" pos="2875.667548" lane="e_0"/>
    </timestep>
    <timestep time="288.000">
        <vehicle id="f2.10" speed="11.652961" pos="2867.066826" lane="e_0"/>
        <vehicle id="f2.11" speed="11.401444" pos="2845.795568" lane="e_0"/>
        <vehicle id="f2.9" speed="10.933104" pos="2886.600652" lane="e_0"/>
    </timestep>
    <timestep time="289.000">
        <vehicle id="f2.10" speed="10.428553" pos="2877.495379" lane="e_0"/>
        <vehicle id="f2.11" speed="11.959250" pos="2857.754818" lane="e_0"/>
        <vehicle id="f2.9" speed="11.365326" pos="2897.965978" lane="e_0"/>
    </timestep>
    <timestep time="290.000">
        <vehicle id="f2.10" speed="10.856150" pos="2888.351529" lane="e_0"/>
        <vehicle id="f2.11" speed="10.340284" pos="2868.095102" lane="e_0"/>
        <vehicle id="f2.9" speed="10.527173" pos="2908.493152" lane="e_0"/>
    </timestep>
    <timestep time="291.000">
        <vehicle id="f2.10" speed="10.476445" pos="2898.827974" lane="e_0"/>
        <vehicle id="f2.11" speed="11.084543" pos="2879.179644" lane="e_0"/>
        <vehicle id="f2.9" speed="11.034751" pos="2919.527903" lane="e_0"/>
    </timestep>
    <timestep time="292.000">
        <vehicle id="f2.10" speed="10.962710" pos="2909.790684" lane="e_0"/>
        <vehicle id="f2.11" speed="10.100480" pos="2889.280124" lane="e_0"/>
        <vehicle id="f2.9" speed="11.619147" pos="2931.147050" lane="e_0"/>
    </timestep>
    <timestep time="293.000">
        <vehicle id="f2.10" speed="11.844676" pos="2921.635360" lane="e_0"/>
        <vehicle id="f2.11" speed="11.290582" pos="2900.570706" lane="e_0"/>
        <vehicle id="f2.9" speed="10.804665" pos="2941.951715" lane="e_0"/>
    </timestep>
    <timestep time="294.000">
        <vehicle id="f2.10" speed="10.937281" pos="2932.572641" lane="e_0"/>
        <vehicle id="f2.11" speed="11.347543" pos="2911.918249" lane="e_0"/>
        <vehicle id="f2.9" speed="10.465918" pos="2952.417633" lane="e_0"/>
    </timestep>
    <timestep time="295.000">
        <vehicle id="f2.10" speed="10.412717" pos="2942.985359" lane="e_0"/>
        <vehicle id="f2.11" speed="11.440491" pos="2923.358740" lane="e_0"/>
        <vehicle id="f2.9" speed="11.577209" pos="2963.994842" lane="e_0"/>
    </timestep>
    <timestep time="296.000">
        <vehicle id="f2.10" speed="11.335514" pos="2954.320873" lane="e_0"/>
        <vehicle id="f2.11" speed="9.866444" pos="2933.225184" lane="e_0"/>
        <vehicle id="f2.9" speed="11.575472" pos="2975.570314" lane="e_0"/>
    </timestep>
    <timestep time="297.000">
        <vehicle id="f2.10" speed="11.260079" pos="2965.580952" lane="e_0"/>
        <vehicle id="f2.11" speed="11.405860" pos="2944.631044" lane="e_0"/>
        <vehicle id="f2.9" speed="11.499791" pos="2987.070105" lane="e_0"/>
    </timestep>
    <timestep time="298.000">
        <vehicle id="f2.10" speed="11.407485" pos="2976.988437" lane="e_0"/>
        <vehicle id="f2.11" speed="11.605827" pos="2956.236871" lane="e_0"/>
        <vehicle id="f2.9" speed="11.495700" pos="2998.565805" lane="e_0"/>
    </timestep>
    <timestep time="299.000">
        <vehicle id="f2.10" speed="11.324494" pos="2988.312930" lane="e_0"/>
        <vehicle id="f2.11" speed="11.284339" pos="2967.521210" lane="e_0"/>
    </timestep>
</fcd-export>
