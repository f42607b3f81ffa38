<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="f3.0" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="f3.0" speed="2.113098" pos="7.213098" lane="e_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="f3.0" speed="3.677592" pos="10.890690" lane="e_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="f3.0" speed="5.041663" pos="15.932353" lane="e_0"/>
        <vehicle id="f3.1" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="f3.0" speed="7.403198" pos="23.335551" lane="e_0"/>
        <vehicle id="f3.1" speed="1.648408" pos="6.748408" lane="e_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="f3.0" speed="8.989600" pos="32.325151" lane="e_0"/>
        <vehicle id="f3.1" speed="3.470152" pos="10.218560" lane="e_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="f3.0" speed="10.813695" pos="43.138846" lane="e_0"/>
        <vehicle id="f3.1" speed="5.867328" pos="16.085887" lane="e_0"/>
        <vehicle id="f3.2" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="f3.0" speed="12.592304" pos="55.731150" lane="e_0"/>
        <vehicle id="f3.1" speed="8.264535" pos="24.350422" lane="e_0"/>
        <vehicle id="f3.2" speed="2.470033" pos="7.570033" lane="e_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="f3.0" speed="13.096378" pos="68.827529" lane="e_0"/>
        <vehicle id="f3.1" speed="10.267511" pos="34.617933" lane="e_0"/>
        <vehicle id="f3.2" speed="3.944004" pos="11.514036" lane="e_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="f3.0" speed="12.738066" pos="81.565594" lane="e_0"/>
        <vehicle id="f3.1" speed="12.086062" pos="46.703995" lane="e_0"/>
        <vehicle id="f3.2" speed="6.358277" pos="17.872313" lane="e_0"/>
        <vehicle id="f3.3" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="f3.0" speed="12.251393" pos="93.816987" lane="e_0"/>
        <vehicle id="f3.1" speed="13.839907" pos="60.543902" lane="e_0"/>
        <vehicle id="f3.2" speed="8.931517" pos="26.803830" lane="e_0"/>
        <vehicle id="f3.3" speed="2.526665" pos="7.626665" lane="e_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="f3.0" speed="11.911004" pos="105.727991" lane="e_0"/>
        <vehicle id="f3.1" speed="13.952871" pos="74.496772" lane="e_0"/>
        <vehicle id="f3.2" speed="10.449341" pos="37.253171" lane="e_0"/>
        <vehicle id="f3.3" speed="3.906546" pos="11.533211" lane="e_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="f3.0" speed="12.895846" pos="118.623837" lane="e_0"/>
        <vehicle id="f3.1" speed="14.890457" pos="89.387229" lane="e_0"/>
        <vehicle id="f3.2" speed="12.812969" pos="50.066140" lane="e_0"/>
        <vehicle id="f3.3" speed="5.216671" pos="16.749883" lane="e_0"/>
        <vehicle id="f3.4" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="f3.0" speed="12.933461" pos="131.557298" lane="e_0"/>
        <vehicle id="f3.1" speed="14.088743" pos="103.475972" lane="e_0"/>
        <vehicle id="f3.2" speed="15.017454" pos="65.083594" lane="e_0"/>
        <vehicle id="f3.3" speed="7.021522" pos="23.771405" lane="e_0"/>
        <vehicle id="f3.4" speed="1.917817" pos="7.017817" lane="e_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="f3.0" speed="13.162701" pos="144.719999" lane="e_0"/>
        <vehicle id="f3.1" speed="14.329940" pos="117.805912" lane="e_0"/>
        <vehicle id="f3.2" speed="16.107421" pos="81.191015" lane="e_0"/>
        <vehicle id="f3.3" speed="9.242924" pos="33.014329" lane="e_0"/>
        <vehicle id="f3.4" speed="3.835610" pos="10.853426" lane="e_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="f3.0" speed="12.376478" pos="157.096478" lane="e_0"/>
        <vehicle id="f3.1" speed="14.289803" pos="132.095715" lane="e_0"/>
        <vehicle id="f3.2" speed="15.956060" pos="97.147075" lane="e_0"/>
        <vehicle id="f3.3" speed="11.782259" pos="44.796588" lane="e_0"/>
        <vehicle id="f3.4" speed="6.055822" pos="16.909248" lane="e_0"/>
        <vehicle id="f3.5" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="f3.0" speed="11.906005" pos="169.002482" lane="e_0"/>
        <vehicle id="f3.1" speed="13.461909" pos="145.557624" lane="e_0"/>
        <vehicle id="f3.2" speed="15.834799" pos="112.981875" lane="e_0"/>
        <vehicle id="f3.3" speed="11.646977" pos="56.443565" lane="e_0"/>
        <vehicle id="f3.4" speed="8.538033" pos="25.447281" lane="e_0"/>
        <vehicle id="f3.5" speed="1.579271" pos="6.679271" lane="e_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="f3.0" speed="12.367985" pos="181.370468" lane="e_0"/>
        <vehicle id="f3.1" speed="12.992380" pos="158.550004" lane="e_0"/>
        <vehicle id="f3.2" speed="15.640201" pos="128.622076" lane="e_0"/>
        <vehicle id="f3.3" speed="11.571363" pos="68.014929" lane="e_0"/>
        <vehicle id="f3.4" speed="9.859833" pos="35.307114" lane="e_0"/>
        <vehicle id="f3.5" speed="3.409132" pos="10.088404" lane="e_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="f3.0" speed="12.565095" pos="193.935563" lane="e_0"/>
        <vehicle id="f3.1" speed="13.291426" pos="171.841430" lane="e_0"/>
        <vehicle id="f3.2" speed="14.360000" pos="142.982076" lane="e_0"/>
        <vehicle id="f3.3" speed="11.450060" pos="79.464988" lane="e_0"/>
        <vehicle id="f3.4" speed="11.575433" pos="46.882547" lane="e_0"/>
        <vehicle id="f3.5" speed="5.787451" pos="15.875855" lane="e_0"/>
        <vehicle id="f3.6" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="f3.0" speed="12.586238" pos="206.521801" lane="e_0"/>
        <vehicle id="f3.1" speed="13.156541" pos="184.997971" lane="e_0"/>
        <vehicle id="f3.2" speed="15.343057" pos="158.325133" lane="e_0"/>
        <vehicle id="f3.3" speed="11.006317" pos="90.471305" lane="e_0"/>
        <vehicle id="f3.4" speed="11.709506" pos="58.592053" lane="e_0"/>
        <vehicle id="f3.5" speed="7.132129" pos="23.007984" lane="e_0"/>
        <vehicle id="f3.6" speed="1.867725" pos="6.967725" lane="e_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="f3.0" speed="12.120970" pos="218.642771" lane="e_0"/>
        <vehicle id="f3.1" speed="12.564061" pos="197.562031" lane="e_0"/>
        <vehicle id="f3.2" speed="14.350232" pos="172.675364" lane="e_0"/>
        <vehicle id="f3.3" speed="12.219112" pos="102.690417" lane="e_0"/>
        <vehicle id="f3.4" speed="12.807394" pos="71.399447" lane="e_0"/>
        <vehicle id="f3.5" speed="9.431967" pos="32.439951" lane="e_0"/>
        <vehicle id="f3.6" speed="3.578222" pos="10.545948" lane="e_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="f3.0" speed="12.858554" pos="231.501325" lane="e_0"/>
        <vehicle id="f3.1" speed="12.035029" pos="209.597060" lane="e_0"/>
        <vehicle id="f3.2" speed="13.115204" pos="185.790569" lane="e_0"/>
        <vehicle id="f3.3" speed="12.081218" pos="114.771635" lane="e_0"/>
        <vehicle id="f3.4" speed="12.141372" pos="83.540819" lane="e_0"/>
        <vehicle id="f3.5" speed="11.388237" pos="43.828188" lane="e_0"/>
        <vehicle id="f3.6" speed="5.095069" pos="15.641017" lane="e_0"/>
        <vehicle id="f3.7" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="f3.0" speed="13.127182" pos="244.628507" lane="e_0"/>
        <vehicle id="f3.1" speed="13.148084" pos="222.745144" lane="e_0"/>
        <vehicle id="f3.2" speed="12.276400" pos="198.066968" lane="e_0"/>
        <vehicle id="f3.3" speed="11.731489" pos="126.503125" lane="e_0"/>
        <vehicle id="f3.4" speed="12.597954" pos="96.138773" lane="e_0"/>
        <vehicle id="f3.5" speed="13.751330" pos="57.579519" lane="e_0"/>
        <vehicle id="f3.6" speed="6.833790" pos="22.474807" lane="e_0"/>
        <vehicle id="f3.7" speed="1.618030" pos="6.718030" lane="e_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="f3.0" speed="12.766663" pos="257.395170" lane="e_0"/>
        <vehicle id="f3.1" speed="12.981479" pos="235.726623" lane="e_0"/>
        <vehicle id="f3.2" speed="13.567247" pos="211.634216" lane="e_0"/>
        <vehicle id="f3.3" speed="11.969544" pos="138.472668" lane="e_0"/>
        <vehicle id="f3.4" speed="12.223645" pos="108.362418" lane="e_0"/>
        <vehicle id="f3.5" speed="14.332640" pos="71.912158" lane="e_0"/>
        <vehicle id="f3.6" speed="9.193479" pos="31.668286" lane="e_0"/>
        <vehicle id="f3.7" speed="4.177323" pos="10.895353" lane="e_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="f3.0" speed="11.911427" pos="269.306597" lane="e_0"/>
        <vehicle id="f3.1" speed="12.138654" pos="247.865277" lane="e_0"/>
        <vehicle id="f3.2" speed="13.005919" pos="224.640134" lane="e_0"/>
        <vehicle id="f3.3" speed="11.655188" pos="150.127856" lane="e_0"/>
        <vehicle id="f3.4" speed="11.713019" pos="120.075437" lane="e_0"/>
        <vehicle id="f3.5" speed="14.556955" pos="86.469113" lane="e_0"/>
        <vehicle id="f3.6" speed="10.630204" pos="42.298490" lane="e_0"/>
        <vehicle id="f3.7" speed="5.572666" pos="16.468019" lane="e_0"/>
        <vehicle id="f3.8" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="f3.0" speed="12.394617" pos="281.701214" lane="e_0"/>
        <vehicle id="f3.1" speed="11.642271" pos="259.507548" lane="e_0"/>
        <vehicle id="f3.2" speed="12.135380" pos="236.775514" lane="e_0"/>
        <vehicle id="f3.3" speed="11.815365" pos="161.943221" lane="e_0"/>
        <vehicle id="f3.4" speed="12.819328" pos="132.894765" lane="e_0"/>
        <vehicle id="f3.5" speed="14.329073" pos="100.798186" lane="e_0"/>
        <vehicle id="f3.6" speed="12.975426" pos="55.273916" lane="e_0"/>
        <vehicle id="f3.7" speed="7.495582" pos="23.963601" lane="e_0"/>
        <vehicle id="f3.8" speed="2.541205" pos="7.641205" lane="e_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="f3.0" speed="11.922363" pos="293.623577" lane="e_0"/>
        <vehicle id="f3.1" speed="12.737704" pos="272.245252" lane="e_0"/>
        <vehicle id="f3.2" speed="11.740631" pos="248.516146" lane="e_0"/>
        <vehicle id="f3.3" speed="11.734588" pos="173.677809" lane="e_0"/>
        <vehicle id="f3.4" speed="11.962852" pos="144.857617" lane="e_0"/>
        <vehicle id="f3.5" speed="14.717896" pos="115.516082" lane="e_0"/>
        <vehicle id="f3.6" speed="13.600933" pos="68.874849" lane="e_0"/>
        <vehicle id="f3.7" speed="9.018223" pos="32.981824" lane="e_0"/>
        <vehicle id="f3.8" speed="4.378428" pos="12.019633" lane="e_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="f3.0" speed="12.708108" pos="306.331685" lane="e_0"/>
        <vehicle id="f3.1" speed="11.319185" pos="283.564437" lane="e_0"/>
        <vehicle id="f3.2" speed="13.435664" pos="261.951809" lane="e_0"/>
        <vehicle id="f3.3" speed="11.450723" pos="185.128532" lane="e_0"/>
        <vehicle id="f3.4" speed="12.228863" pos="157.086480" lane="e_0"/>
        <vehicle id="f3.5" speed="14.457761" pos="129.973843" lane="e_0"/>
        <vehicle id="f3.6" speed="14.119332" pos="82.994180" lane="e_0"/>
        <vehicle id="f3.7" speed="11.233068" pos="44.214892" lane="e_0"/>
        <vehicle id="f3.8" speed="5.935572" pos="17.955204" lane="e_0"/>
        <vehicle id="f3.9" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="f3.0" speed="12.957040" pos="319.288725" lane="e_0"/>
        <vehicle id="f3.1" speed="13.448700" pos="297.013137" lane="e_0"/>
        <vehicle id="f3.2" speed="12.229672" pos="274.181481" lane="e_0"/>
        <vehicle id="f3.3" speed="10.956915" pos="196.085447" lane="e_0"/>
        <vehicle id="f3.4" speed="12.383946" pos="169.470426" lane="e_0"/>
        <vehicle id="f3.5" speed="13.388423" pos="143.362266" lane="e_0"/>
        <vehicle id="f3.6" speed="13.789187" pos="96.783367" lane="e_0"/>
        <vehicle id="f3.7" speed="13.574737" pos="57.789629" lane="e_0"/>
        <vehicle id="f3.8" speed="8.154037" pos="26.109242" lane="e_0"/>
        <vehicle id="f3.9" speed="2.592821" pos="7.692821" lane="e_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="f3.0" speed="13.153583" pos="332.442308" lane="e_0"/>
        <vehicle id="f3.1" speed="12.487067" pos="309.500204" lane="e_0"/>
        <vehicle id="f3.2" speed="13.673519" pos="287.855000" lane="e_0"/>
        <vehicle id="f3.3" speed="11.320953" pos="207.406400" lane="e_0"/>
        <vehicle id="f3.4" speed="12.009623" pos="181.480050" lane="e_0"/>
        <vehicle id="f3.5" speed="13.271054" pos="156.633320" lane="e_0"/>
        <vehicle id="f3.6" speed="13.275305" pos="110.058672" lane="e_0"/>
        <vehicle id="f3.7" speed="14.722218" pos="72.511846" lane="e_0"/>
        <vehicle id="f3.8" speed="9.966289" pos="36.075531" lane="e_0"/>
        <vehicle id="f3.9" speed="5.096563" pos="12.789384" lane="e_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="f3.0" speed="11.967696" pos="344.410004" lane="e_0"/>
        <vehicle id="f3.1" speed="13.346062" pos="322.846266" lane="e_0"/>
        <vehicle id="f3.2" speed="12.193046" pos="300.048046" lane="e_0"/>
        <vehicle id="f3.3" speed="12.089238" pos="219.495639" lane="e_0"/>
        <vehicle id="f3.4" speed="11.744920" pos="193.224970" lane="e_0"/>
        <vehicle id="f3.5" speed="12.594210" pos="169.227529" lane="e_0"/>
        <vehicle id="f3.6" speed="13.197483" pos="123.256155" lane="e_0"/>
        <vehicle id="f3.7" speed="14.914581" pos="87.426428" lane="e_0"/>
        <vehicle id="f3.8" speed="11.673639" pos="47.749170" lane="e_0"/>
        <vehicle id="f3.9" speed="7.266396" pos="20.055780" lane="e_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="f3.0" speed="13.047854" pos="357.457858" lane="e_0"/>
        <vehicle id="f3.1" speed="12.583417" pos="335.429683" lane="e_0"/>
        <vehicle id="f3.2" speed="13.390272" pos="313.438318" lane="e_0"/>
        <vehicle id="f3.3" speed="11.835591" pos="231.331230" lane="e_0"/>
        <vehicle id="f3.4" speed="12.064874" pos="205.289845" lane="e_0"/>
        <vehicle id="f3.5" speed="12.906022" pos="182.133552" lane="e_0"/>
        <vehicle id="f3.6" speed="13.436834" pos="136.692989" lane="e_0"/>
        <vehicle id="f3.7" speed="14.776381" pos="102.202809" lane="e_0"/>
        <vehicle id="f3.8" speed="11.489238" pos="59.238408" lane="e_0"/>
        <vehicle id="f3.9" speed="9.037571" pos="29.093351" lane="e_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="f3.0" speed="12.814749" pos="370.272606" lane="e_0"/>
        <vehicle id="f3.1" speed="12.377344" pos="347.807027" lane="e_0"/>
        <vehicle id="f3.2" speed="12.489450" pos="325.927768" lane="e_0"/>
        <vehicle id="f3.3" speed="11.625989" pos="242.957218" lane="e_0"/>
        <vehicle id="f3.4" speed="12.436563" pos="217.726408" lane="e_0"/>
        <vehicle id="f3.5" speed="13.106208" pos="195.239760" lane="e_0"/>
        <vehicle id="f3.6" speed="13.039307" pos="149.732296" lane="e_0"/>
        <vehicle id="f3.7" speed="14.797651" pos="117.000460" lane="e_0"/>
        <vehicle id="f3.8" speed="11.154337" pos="70.392745" lane="e_0"/>
        <vehicle id="f3.9" speed="10.648551" pos="39.741902" lane="e_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="f3.0" speed="12.233639" pos="382.506245" lane="e_0"/>
        <vehicle id="f3.1" speed="12.793859" pos="360.600886" lane="e_0"/>
        <vehicle id="f3.2" speed="12.737535" pos="338.665304" lane="e_0"/>
        <vehicle id="f3.3" speed="11.237611" pos="254.194829" lane="e_0"/>
        <vehicle id="f3.4" speed="12.601479" pos="230.327887" lane="e_0"/>
        <vehicle id="f3.5" speed="12.644324" pos="207.884083" lane="e_0"/>
        <vehicle id="f3.6" speed="14.249969" pos="163.982266" lane="e_0"/>
        <vehicle id="f3.7" speed="15.045316" pos="132.045776" lane="e_0"/>
        <vehicle id="f3.8" speed="11.334063" pos="81.726808" lane="e_0"/>
        <vehicle id="f3.9" speed="11.179858" pos="50.921759" lane="e_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="f3.0" speed="13.027729" pos="395.533974" lane="e_0"/>
        <vehicle id="f3.1" speed="12.924167" pos="373.525053" lane="e_0"/>
        <vehicle id="f3.2" speed="12.769629" pos="351.434933" lane="e_0"/>
        <vehicle id="f3.3" speed="12.099609" pos="266.294438" lane="e_0"/>
        <vehicle id="f3.4" speed="12.672133" pos="243.000020" lane="e_0"/>
        <vehicle id="f3.5" speed="13.341063" pos="221.225146" lane="e_0"/>
        <vehicle id="f3.6" speed="13.138040" pos="177.120306" lane="e_0"/>
        <vehicle id="f3.7" speed="14.897535" pos="146.943311" lane="e_0"/>
        <vehicle id="f3.8" speed="11.639944" pos="93.366752" lane="e_0"/>
        <vehicle id="f3.9" speed="11.326998" pos="62.248758" lane="e_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="f3.0" speed="12.439629" pos="407.973603" lane="e_0"/>
        <vehicle id="f3.1" speed="12.854703" pos="386.379756" lane="e_0"/>
        <vehicle id="f3.2" speed="12.574981" pos="364.009913" lane="e_0"/>
        <vehicle id="f3.3" speed="11.060032" pos="277.354470" lane="e_0"/>
        <vehicle id="f3.4" speed="12.753237" pos="255.753257" lane="e_0"/>
        <vehicle id="f3.5" speed="12.881967" pos="234.107113" lane="e_0"/>
        <vehicle id="f3.6" speed="13.516790" pos="190.637096" lane="e_0"/>
        <vehicle id="f3.7" speed="15.079521" pos="162.022832" lane="e_0"/>
        <vehicle id="f3.8" speed="11.556132" pos="104.922884" lane="e_0"/>
        <vehicle id="f3.9" speed="10.753445" pos="73.002202" lane="e_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="f3.0" speed="12.907907" pos="420.881510" lane="e_0"/>
        <vehicle id="f3.1" speed="12.693264" pos="399.073020" lane="e_0"/>
        <vehicle id="f3.2" speed="12.293852" pos="376.303766" lane="e_0"/>
        <vehicle id="f3.3" speed="12.139794" pos="289.494264" lane="e_0"/>
        <vehicle id="f3.4" speed="11.294900" pos="267.048157" lane="e_0"/>
        <vehicle id="f3.5" speed="12.840529" pos="246.947642" lane="e_0"/>
        <vehicle id="f3.6" speed="13.399313" pos="204.036409" lane="e_0"/>
        <vehicle id="f3.7" speed="15.206321" pos="177.229154" lane="e_0"/>
        <vehicle id="f3.8" speed="11.113317" pos="116.036200" lane="e_0"/>
        <vehicle id="f3.9" speed="10.527054" pos="83.529256" lane="e_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="f3.0" speed="12.360227" pos="433.241737" lane="e_0"/>
        <vehicle id="f3.1" speed="12.323879" pos="411.396898" lane="e_0"/>
        <vehicle id="f3.2" speed="13.154372" pos="389.458137" lane="e_0"/>
        <vehicle id="f3.3" speed="11.416443" pos="300.910707" lane="e_0"/>
        <vehicle id="f3.4" speed="12.797225" pos="279.845383" lane="e_0"/>
        <vehicle id="f3.5" speed="10.596873" pos="257.544515" lane="e_0"/>
        <vehicle id="f3.6" speed="13.709038" pos="217.745447" lane="e_0"/>
        <vehicle id="f3.7" speed="13.856446" pos="191.085600" lane="e_0"/>
        <vehicle id="f3.8" speed="11.973952" pos="128.010153" lane="e_0"/>
        <vehicle id="f3.9" speed="11.493120" pos="95.022376" lane="e_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="f3.0" speed="12.630424" pos="445.872161" lane="e_0"/>
        <vehicle id="f3.1" speed="11.861104" pos="423.258002" lane="e_0"/>
        <vehicle id="f3.2" speed="11.880242" pos="401.338379" lane="e_0"/>
        <vehicle id="f3.3" speed="11.538723" pos="312.449430" lane="e_0"/>
        <vehicle id="f3.4" speed="11.710755" pos="291.556138" lane="e_0"/>
        <vehicle id="f3.5" speed="12.147201" pos="269.691716" lane="e_0"/>
        <vehicle id="f3.6" speed="14.143819" pos="231.889266" lane="e_0"/>
        <vehicle id="f3.7" speed="13.906572" pos="204.992172" lane="e_0"/>
        <vehicle id="f3.8" speed="11.794738" pos="139.804891" lane="e_0"/>
        <vehicle id="f3.9" speed="11.322256" pos="106.344633" lane="e_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="f3.0" speed="11.993010" pos="457.865171" lane="e_0"/>
        <vehicle id="f3.1" speed="13.314935" pos="436.572937" lane="e_0"/>
        <vehicle id="f3.2" speed="12.359838" pos="413.698217" lane="e_0"/>
        <vehicle id="f3.3" speed="11.943552" pos="324.392982" lane="e_0"/>
        <vehicle id="f3.4" speed="11.314582" pos="302.870720" lane="e_0"/>
        <vehicle id="f3.5" speed="12.039737" pos="281.731453" lane="e_0"/>
        <vehicle id="f3.6" speed="14.301857" pos="246.191122" lane="e_0"/>
        <vehicle id="f3.7" speed="14.393468" pos="219.385640" lane="e_0"/>
        <vehicle id="f3.8" speed="11.799585" pos="151.604476" lane="e_0"/>
        <vehicle id="f3.9" speed="10.616711" pos="116.961344" lane="e_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="f3.0" speed="12.775671" pos="470.640842" lane="e_0"/>
        <vehicle id="f3.1" speed="12.583380" pos="449.156317" lane="e_0"/>
        <vehicle id="f3.2" speed="13.661845" pos="427.360062" lane="e_0"/>
        <vehicle id="f3.3" speed="11.575897" pos="335.968879" lane="e_0"/>
        <vehicle id="f3.4" speed="11.941806" pos="314.812526" lane="e_0"/>
        <vehicle id="f3.5" speed="11.546510" pos="293.277963" lane="e_0"/>
        <vehicle id="f3.6" speed="13.672254" pos="259.863376" lane="e_0"/>
        <vehicle id="f3.7" speed="15.263773" pos="234.649413" lane="e_0"/>
        <vehicle id="f3.8" speed="11.357758" pos="162.962234" lane="e_0"/>
        <vehicle id="f3.9" speed="11.579836" pos="128.541180" lane="e_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="f3.0" speed="12.821651" pos="483.462493" lane="e_0"/>
        <vehicle id="f3.1" speed="12.739390" pos="461.895707" lane="e_0"/>
        <vehicle id="f3.2" speed="12.836642" pos="440.196704" lane="e_0"/>
        <vehicle id="f3.3" speed="11.014085" pos="346.982964" lane="e_0"/>
        <vehicle id="f3.4" speed="12.050270" pos="326.862796" lane="e_0"/>
        <vehicle id="f3.5" speed="12.218895" pos="305.496857" lane="e_0"/>
        <vehicle id="f3.6" speed="14.018140" pos="273.881516" lane="e_0"/>
        <vehicle id="f3.7" speed="14.008004" pos="248.657416" lane="e_0"/>
        <vehicle id="f3.8" speed="11.532392" pos="174.494627" lane="e_0"/>
        <vehicle id="f3.9" speed="10.821736" pos="139.362916" lane="e_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="f3.0" speed="12.646900" pos="496.109393" lane="e_0"/>
        <vehicle id="f3.1" speed="12.763644" pos="474.659351" lane="e_0"/>
        <vehicle id="f3.2" speed="13.141234" pos="453.337938" lane="e_0"/>
        <vehicle id="f3.3" speed="10.976551" pos="357.959515" lane="e_0"/>
        <vehicle id="f3.4" speed="11.219023" pos="338.081819" lane="e_0"/>
        <vehicle id="f3.5" speed="11.403978" pos="316.900836" lane="e_0"/>
        <vehicle id="f3.6" speed="13.981594" pos="287.863110" lane="e_0"/>
        <vehicle id="f3.7" speed="14.617062" pos="263.274479" lane="e_0"/>
        <vehicle id="f3.8" speed="11.352729" pos="185.847356" lane="e_0"/>
        <vehicle id="f3.9" speed="11.089238" pos="150.452154" lane="e_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="f3.0" speed="12.245935" pos="508.355328" lane="e_0"/>
        <vehicle id="f3.1" speed="12.689806" pos="487.349156" lane="e_0"/>
        <vehicle id="f3.2" speed="12.923388" pos="466.261325" lane="e_0"/>
        <vehicle id="f3.3" speed="11.869575" pos="369.829091" lane="e_0"/>
        <vehicle id="f3.4" speed="10.146204" pos="348.228023" lane="e_0"/>
        <vehicle id="f3.5" speed="11.991390" pos="328.892226" lane="e_0"/>
        <vehicle id="f3.6" speed="13.955718" pos="301.818827" lane="e_0"/>
        <vehicle id="f3.7" speed="13.965670" pos="277.240148" lane="e_0"/>
        <vehicle id="f3.8" speed="10.988326" pos="196.835682" lane="e_0"/>
        <vehicle id="f3.9" speed="11.082178" pos="161.534332" lane="e_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="f3.0" speed="12.637539" pos="520.992867" lane="e_0"/>
        <vehicle id="f3.1" speed="12.598758" pos="499.947915" lane="e_0"/>
        <vehicle id="f3.2" speed="12.945848" pos="479.207174" lane="e_0"/>
        <vehicle id="f3.3" speed="11.877628" pos="381.706718" lane="e_0"/>
        <vehicle id="f3.4" speed="12.164480" pos="360.392503" lane="e_0"/>
        <vehicle id="f3.5" speed="9.528323" pos="338.420548" lane="e_0"/>
        <vehicle id="f3.6" speed="13.439138" pos="315.257965" lane="e_0"/>
        <vehicle id="f3.7" speed="14.424778" pos="291.664926" lane="e_0"/>
        <vehicle id="f3.8" speed="11.373008" pos="208.208690" lane="e_0"/>
        <vehicle id="f3.9" speed="11.547298" pos="173.081630" lane="e_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="f3.0" speed="12.481672" pos="533.474539" lane="e_0"/>
        <vehicle id="f3.1" speed="12.303388" pos="512.251303" lane="e_0"/>
        <vehicle id="f3.2" speed="12.230301" pos="491.437475" lane="e_0"/>
        <vehicle id="f3.3" speed="10.958522" pos="392.665241" lane="e_0"/>
        <vehicle id="f3.4" speed="11.804062" pos="372.196566" lane="e_0"/>
        <vehicle id="f3.5" speed="11.813651" pos="350.234199" lane="e_0"/>
        <vehicle id="f3.6" speed="10.802237" pos="326.060202" lane="e_0"/>
        <vehicle id="f3.7" speed="13.243803" pos="304.908729" lane="e_0"/>
        <vehicle id="f3.8" speed="12.152816" pos="220.361505" lane="e_0"/>
        <vehicle id="f3.9" speed="10.745556" pos="183.827186" lane="e_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="f3.0" speed="12.691336" pos="546.165875" lane="e_0"/>
        <vehicle id="f3.1" speed="12.586265" pos="524.837568" lane="e_0"/>
        <vehicle id="f3.2" speed="12.325060" pos="503.762535" lane="e_0"/>
        <vehicle id="f3.3" speed="11.293187" pos="403.958428" lane="e_0"/>
        <vehicle id="f3.4" speed="10.584158" pos="382.780724" lane="e_0"/>
        <vehicle id="f3.5" speed="12.211713" pos="362.445911" lane="e_0"/>
        <vehicle id="f3.6" speed="12.790846" pos="338.851048" lane="e_0"/>
        <vehicle id="f3.7" speed="10.929652" pos="315.838380" lane="e_0"/>
        <vehicle id="f3.8" speed="10.979475" pos="231.340980" lane="e_0"/>
        <vehicle id="f3.9" speed="10.912072" pos="194.739258" lane="e_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="f3.0" speed="12.653415" pos="558.819291" lane="e_0"/>
        <vehicle id="f3.1" speed="12.373486" pos="537.211054" lane="e_0"/>
        <vehicle id="f3.2" speed="11.854159" pos="515.616694" lane="e_0"/>
        <vehicle id="f3.3" speed="12.122491" pos="416.080919" lane="e_0"/>
        <vehicle id="f3.4" speed="11.049844" pos="393.830568" lane="e_0"/>
        <vehicle id="f3.5" speed="10.248150" pos="372.694061" lane="e_0"/>
        <vehicle id="f3.6" speed="13.308389" pos="352.159437" lane="e_0"/>
        <vehicle id="f3.7" speed="13.112637" pos="328.951018" lane="e_0"/>
        <vehicle id="f3.8" speed="11.597267" pos="242.938247" lane="e_0"/>
        <vehicle id="f3.9" speed="11.493187" pos="206.232445" lane="e_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="f3.0" speed="12.267330" pos="571.086621" lane="e_0"/>
        <vehicle id="f3.1" speed="13.085015" pos="550.296069" lane="e_0"/>
        <vehicle id="f3.2" speed="11.830911" pos="527.447605" lane="e_0"/>
        <vehicle id="f3.3" speed="11.471707" pos="427.552626" lane="e_0"/>
        <vehicle id="f3.4" speed="12.510621" pos="406.341189" lane="e_0"/>
        <vehicle id="f3.5" speed="11.030898" pos="383.724959" lane="e_0"/>
        <vehicle id="f3.6" speed="10.890328" pos="363.049765" lane="e_0"/>
        <vehicle id="f3.7" speed="13.934485" pos="342.885503" lane="e_0"/>
        <vehicle id="f3.8" speed="11.333431" pos="254.271677" lane="e_0"/>
        <vehicle id="f3.9" speed="11.069940" pos="217.302385" lane="e_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="f3.0" speed="12.119536" pos="583.206157" lane="e_0"/>
        <vehicle id="f3.1" speed="12.313627" pos="562.609695" lane="e_0"/>
        <vehicle id="f3.2" speed="13.301107" pos="540.748713" lane="e_0"/>
        <vehicle id="f3.3" speed="11.401143" pos="438.953769" lane="e_0"/>
        <vehicle id="f3.4" speed="12.092921" pos="418.434110" lane="e_0"/>
        <vehicle id="f3.5" speed="13.152148" pos="396.877107" lane="e_0"/>
        <vehicle id="f3.6" speed="10.522649" pos="373.572415" lane="e_0"/>
        <vehicle id="f3.7" speed="10.583087" pos="353.468590" lane="e_0"/>
        <vehicle id="f3.8" speed="11.741081" pos="266.012759" lane="e_0"/>
        <vehicle id="f3.9" speed="11.232905" pos="228.535290" lane="e_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="f3.0" speed="12.498810" pos="595.704967" lane="e_0"/>
        <vehicle id="f3.1" speed="11.227095" pos="573.836790" lane="e_0"/>
        <vehicle id="f3.2" speed="11.906722" pos="552.655435" lane="e_0"/>
        <vehicle id="f3.3" speed="12.061091" pos="451.014860" lane="e_0"/>
        <vehicle id="f3.4" speed="11.061918" pos="429.496028" lane="e_0"/>
        <vehicle id="f3.5" speed="12.303895" pos="409.181002" lane="e_0"/>
        <vehicle id="f3.6" speed="12.166868" pos="385.739283" lane="e_0"/>
        <vehicle id="f3.7" speed="11.068526" pos="364.537115" lane="e_0"/>
        <vehicle id="f3.8" speed="11.986132" pos="277.998891" lane="e_0"/>
        <vehicle id="f3.9" speed="10.533559" pos="239.068849" lane="e_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="f3.0" speed="12.468005" pos="608.172972" lane="e_0"/>
        <vehicle id="f3.1" speed="11.981058" pos="585.817848" lane="e_0"/>
        <vehicle id="f3.2" speed="11.140329" pos="563.795764" lane="e_0"/>
        <vehicle id="f3.3" speed="11.904544" pos="462.919404" lane="e_0"/>
        <vehicle id="f3.4" speed="12.416223" pos="441.912251" lane="e_0"/>
        <vehicle id="f3.5" speed="10.787975" pos="419.968977" lane="e_0"/>
        <vehicle id="f3.6" speed="13.284686" pos="399.023969" lane="e_0"/>
        <vehicle id="f3.7" speed="11.615913" pos="376.153028" lane="e_0"/>
        <vehicle id="f3.8" speed="10.981106" pos="288.979997" lane="e_0"/>
        <vehicle id="f3.9" speed="11.013900" pos="250.082749" lane="e_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="f3.0" speed="12.500260" pos="620.673232" lane="e_0"/>
        <vehicle id="f3.1" speed="12.574832" pos="598.392680" lane="e_0"/>
        <vehicle id="f3.2" speed="12.488655" pos="576.284419" lane="e_0"/>
        <vehicle id="f3.3" speed="11.925460" pos="474.844864" lane="e_0"/>
        <vehicle id="f3.4" speed="11.143284" pos="453.055535" lane="e_0"/>
        <vehicle id="f3.5" speed="12.970540" pos="432.939517" lane="e_0"/>
        <vehicle id="f3.6" speed="10.418274" pos="409.442243" lane="e_0"/>
        <vehicle id="f3.7" speed="12.693448" pos="388.846476" lane="e_0"/>
        <vehicle id="f3.8" speed="11.532144" pos="300.512140" lane="e_0"/>
        <vehicle id="f3.9" speed="10.565118" pos="260.647867" lane="e_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="f3.0" speed="12.024460" pos="632.697692" lane="e_0"/>
        <vehicle id="f3.1" speed="12.436992" pos="610.829672" lane="e_0"/>
        <vehicle id="f3.2" speed="13.006989" pos="589.291408" lane="e_0"/>
        <vehicle id="f3.3" speed="11.799129" pos="486.643993" lane="e_0"/>
        <vehicle id="f3.4" speed="12.350550" pos="465.406085" lane="e_0"/>
        <vehicle id="f3.5" speed="11.179889" pos="444.119406" lane="e_0"/>
        <vehicle id="f3.6" speed="12.107809" pos="421.550052" lane="e_0"/>
        <vehicle id="f3.7" speed="10.366696" pos="399.213172" lane="e_0"/>
        <vehicle id="f3.8" speed="11.157266" pos="311.669406" lane="e_0"/>
        <vehicle id="f3.9" speed="10.569418" pos="271.217285" lane="e_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="f3.0" speed="12.058665" pos="644.756357" lane="e_0"/>
        <vehicle id="f3.1" speed="11.652101" pos="622.481773" lane="e_0"/>
        <vehicle id="f3.2" speed="12.444556" pos="601.735964" lane="e_0"/>
        <vehicle id="f3.3" speed="11.226030" pos="497.870023" lane="e_0"/>
        <vehicle id="f3.4" speed="11.290954" pos="476.697040" lane="e_0"/>
        <vehicle id="f3.5" speed="11.994285" pos="456.113692" lane="e_0"/>
        <vehicle id="f3.6" speed="11.369837" pos="432.919889" lane="e_0"/>
        <vehicle id="f3.7" speed="12.857314" pos="412.070486" lane="e_0"/>
        <vehicle id="f3.8" speed="11.041600" pos="322.711005" lane="e_0"/>
        <vehicle id="f3.9" speed="11.525544" pos="282.742828" lane="e_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="f3.0" speed="12.150944" pos="656.907301" lane="e_0"/>
        <vehicle id="f3.1" speed="11.795518" pos="634.277291" lane="e_0"/>
        <vehicle id="f3.2" speed="11.313319" pos="613.049282" lane="e_0"/>
        <vehicle id="f3.3" speed="11.451510" pos="509.321533" lane="e_0"/>
        <vehicle id="f3.4" speed="11.286455" pos="487.983495" lane="e_0"/>
        <vehicle id="f3.5" speed="11.876129" pos="467.989821" lane="e_0"/>
        <vehicle id="f3.6" speed="12.743157" pos="445.663046" lane="e_0"/>
        <vehicle id="f3.7" speed="11.897446" pos="423.967933" lane="e_0"/>
        <vehicle id="f3.8" speed="11.035752" pos="333.746757" lane="e_0"/>
        <vehicle id="f3.9" speed="10.873109" pos="293.615937" lane="e_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="f3.0" speed="11.906124" pos="668.813425" lane="e_0"/>
        <vehicle id="f3.1" speed="13.137053" pos="647.414344" lane="e_0"/>
        <vehicle id="f3.2" speed="12.070251" pos="625.119533" lane="e_0"/>
        <vehicle id="f3.3" speed="12.030818" pos="521.352351" lane="e_0"/>
        <vehicle id="f3.4" speed="11.849713" pos="499.833208" lane="e_0"/>
        <vehicle id="f3.5" speed="10.975174" pos="478.964995" lane="e_0"/>
        <vehicle id="f3.6" speed="12.228047" pos="457.891093" lane="e_0"/>
        <vehicle id="f3.7" speed="12.327345" pos="436.295278" lane="e_0"/>
        <vehicle id="f3.8" speed="11.674974" pos="345.421731" lane="e_0"/>
        <vehicle id="f3.9" speed="10.888111" pos="304.504048" lane="e_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="f3.0" speed="11.879092" pos="680.692517" lane="e_0"/>
        <vehicle id="f3.1" speed="12.278560" pos="659.692903" lane="e_0"/>
        <vehicle id="f3.2" speed="13.413276" pos="638.532809" lane="e_0"/>
        <vehicle id="f3.3" speed="11.314035" pos="532.666386" lane="e_0"/>
        <vehicle id="f3.4" speed="12.669761" pos="512.502969" lane="e_0"/>
        <vehicle id="f3.5" speed="12.047123" pos="491.012118" lane="e_0"/>
        <vehicle id="f3.6" speed="11.199022" pos="469.090115" lane="e_0"/>
        <vehicle id="f3.7" speed="12.427283" pos="448.722561" lane="e_0"/>
        <vehicle id="f3.8" speed="12.025455" pos="357.447186" lane="e_0"/>
        <vehicle id="f3.9" speed="10.765222" pos="315.269270" lane="e_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="f3.0" speed="12.695478" pos="693.387995" lane="e_0"/>
        <vehicle id="f3.1" speed="11.574410" pos="671.267313" lane="e_0"/>
        <vehicle id="f3.2" speed="11.771316" pos="650.304126" lane="e_0"/>
        <vehicle id="f3.3" speed="11.135878" pos="543.802264" lane="e_0"/>
        <vehicle id="f3.4" speed="10.826274" pos="523.329243" lane="e_0"/>
        <vehicle id="f3.5" speed="12.254895" pos="503.267012" lane="e_0"/>
        <vehicle id="f3.6" speed="12.437937" pos="481.528052" lane="e_0"/>
        <vehicle id="f3.7" speed="11.016064" pos="459.738625" lane="e_0"/>
        <vehicle id="f3.8" speed="11.552623" pos="368.999809" lane="e_0"/>
        <vehicle id="f3.9" speed="11.613884" pos="326.883154" lane="e_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="f3.0" speed="12.510429" pos="705.898424" lane="e_0"/>
        <vehicle id="f3.1" speed="12.858848" pos="684.126162" lane="e_0"/>
        <vehicle id="f3.2" speed="11.376437" pos="661.680563" lane="e_0"/>
        <vehicle id="f3.3" speed="11.895105" pos="555.697368" lane="e_0"/>
        <vehicle id="f3.4" speed="11.422325" pos="534.751568" lane="e_0"/>
        <vehicle id="f3.5" speed="11.087406" pos="514.354419" lane="e_0"/>
        <vehicle id="f3.6" speed="12.149085" pos="493.677136" lane="e_0"/>
        <vehicle id="f3.7" speed="11.789853" pos="471.528479" lane="e_0"/>
        <vehicle id="f3.8" speed="10.985364" pos="379.985173" lane="e_0"/>
        <vehicle id="f3.9" speed="11.224634" pos="338.107788" lane="e_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="f3.0" speed="12.539122" pos="718.437546" lane="e_0"/>
        <vehicle id="f3.1" speed="11.937713" pos="696.063874" lane="e_0"/>
        <vehicle id="f3.2" speed="12.362646" pos="674.043208" lane="e_0"/>
        <vehicle id="f3.3" speed="11.419388" pos="567.116756" lane="e_0"/>
        <vehicle id="f3.4" speed="11.846957" pos="546.598525" lane="e_0"/>
        <vehicle id="f3.5" speed="10.880345" pos="525.234764" lane="e_0"/>
        <vehicle id="f3.6" speed="11.328596" pos="505.005733" lane="e_0"/>
        <vehicle id="f3.7" speed="12.328514" pos="483.856993" lane="e_0"/>
        <vehicle id="f3.8" speed="11.419291" pos="391.404464" lane="e_0"/>
        <vehicle id="f3.9" speed="10.985686" pos="349.093474" lane="e_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="f3.0" speed="12.302286" pos="730.739832" lane="e_0"/>
        <vehicle id="f3.1" speed="12.676699" pos="708.740573" lane="e_0"/>
        <vehicle id="f3.2" speed="11.674946" pos="685.718154" lane="e_0"/>
        <vehicle id="f3.3" speed="11.986052" pos="579.102808" lane="e_0"/>
        <vehicle id="f3.4" speed="11.652761" pos="558.251287" lane="e_0"/>
        <vehicle id="f3.5" speed="11.579704" pos="536.814468" lane="e_0"/>
        <vehicle id="f3.6" speed="10.847289" pos="515.853021" lane="e_0"/>
        <vehicle id="f3.7" speed="11.736640" pos="495.593633" lane="e_0"/>
        <vehicle id="f3.8" speed="11.514320" pos="402.918783" lane="e_0"/>
        <vehicle id="f3.9" speed="11.704050" pos="360.797524" lane="e_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="f3.0" speed="12.172767" pos="742.912598" lane="e_0"/>
        <vehicle id="f3.1" speed="12.195163" pos="720.935736" lane="e_0"/>
        <vehicle id="f3.2" speed="13.537019" pos="699.255174" lane="e_0"/>
        <vehicle id="f3.3" speed="12.009624" pos="591.112432" lane="e_0"/>
        <vehicle id="f3.4" speed="11.147960" pos="569.399246" lane="e_0"/>
        <vehicle id="f3.5" speed="11.191184" pos="548.005652" lane="e_0"/>
        <vehicle id="f3.6" speed="11.595691" pos="527.448712" lane="e_0"/>
        <vehicle id="f3.7" speed="10.244215" pos="505.837848" lane="e_0"/>
        <vehicle id="f3.8" speed="11.894497" pos="414.813280" lane="e_0"/>
        <vehicle id="f3.9" speed="10.546337" pos="371.343862" lane="e_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="f3.0" speed="12.023345" pos="754.935943" lane="e_0"/>
        <vehicle id="f3.1" speed="12.459259" pos="733.394995" lane="e_0"/>
        <vehicle id="f3.2" speed="11.884595" pos="711.139768" lane="e_0"/>
        <vehicle id="f3.3" speed="12.219774" pos="603.332207" lane="e_0"/>
        <vehicle id="f3.4" speed="11.504818" pos="580.904064" lane="e_0"/>
        <vehicle id="f3.5" speed="10.856024" pos="558.861676" lane="e_0"/>
        <vehicle id="f3.6" speed="11.382794" pos="538.831506" lane="e_0"/>
        <vehicle id="f3.7" speed="11.877109" pos="517.714957" lane="e_0"/>
        <vehicle id="f3.8" speed="11.539331" pos="426.352610" lane="e_0"/>
        <vehicle id="f3.9" speed="10.479010" pos="381.822871" lane="e_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="f3.0" speed="12.427907" pos="767.363850" lane="e_0"/>
        <vehicle id="f3.1" speed="11.442840" pos="744.837835" lane="e_0"/>
        <vehicle id="f3.2" speed="11.949817" pos="723.089586" lane="e_0"/>
        <vehicle id="f3.3" speed="11.130956" pos="614.463163" lane="e_0"/>
        <vehicle id="f3.4" speed="12.836418" pos="593.740482" lane="e_0"/>
        <vehicle id="f3.5" speed="12.134225" pos="570.995901" lane="e_0"/>
        <vehicle id="f3.6" speed="11.016333" pos="549.847839" lane="e_0"/>
        <vehicle id="f3.7" speed="11.626419" pos="529.341376" lane="e_0"/>
        <vehicle id="f3.8" speed="12.009741" pos="438.362351" lane="e_0"/>
        <vehicle id="f3.9" speed="10.629183" pos="392.452055" lane="e_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="f3.0" speed="12.822870" pos="780.186720" lane="e_0"/>
        <vehicle id="f3.1" speed="12.881611" pos="757.719446" lane="e_0"/>
        <vehicle id="f3.2" speed="11.746779" pos="734.836365" lane="e_0"/>
        <vehicle id="f3.3" speed="12.019527" pos="626.482690" lane="e_0"/>
        <vehicle id="f3.4" speed="11.343371" pos="605.083853" lane="e_0"/>
        <vehicle id="f3.5" speed="12.880263" pos="583.876163" lane="e_0"/>
        <vehicle id="f3.6" speed="12.125405" pos="561.973244" lane="e_0"/>
        <vehicle id="f3.7" speed="10.462375" pos="539.803751" lane="e_0"/>
        <vehicle id="f3.8" speed="11.160448" pos="449.522799" lane="e_0"/>
        <vehicle id="f3.9" speed="10.830822" pos="403.282877" lane="e_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="f3.0" speed="11.962865" pos="792.149585" lane="e_0"/>
        <vehicle id="f3.1" speed="12.786924" pos="770.506370" lane="e_0"/>
        <vehicle id="f3.2" speed="13.569785" pos="748.406150" lane="e_0"/>
        <vehicle id="f3.3" speed="12.113539" pos="638.596229" lane="e_0"/>
        <vehicle id="f3.4" speed="12.374036" pos="617.457889" lane="e_0"/>
        <vehicle id="f3.5" speed="11.331635" pos="595.207798" lane="e_0"/>
        <vehicle id="f3.6" speed="12.514995" pos="574.488239" lane="e_0"/>
        <vehicle id="f3.7" speed="11.686031" pos="551.489782" lane="e_0"/>
        <vehicle id="f3.8" speed="11.791684" pos="461.314483" lane="e_0"/>
        <vehicle id="f3.9" speed="11.553552" pos="414.836429" lane="e_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="f3.0" speed="12.841474" pos="804.991059" lane="e_0"/>
        <vehicle id="f3.1" speed="12.015487" pos="782.521856" lane="e_0"/>
        <vehicle id="f3.2" speed="13.007145" pos="761.413294" lane="e_0"/>
        <vehicle id="f3.3" speed="11.099283" pos="649.695512" lane="e_0"/>
        <vehicle id="f3.4" speed="12.202156" pos="629.660045" lane="e_0"/>
        <vehicle id="f3.5" speed="12.202722" pos="607.410520" lane="e_0"/>
        <vehicle id="f3.6" speed="10.857339" pos="585.345577" lane="e_0"/>
        <vehicle id="f3.7" speed="12.600741" pos="564.090523" lane="e_0"/>
        <vehicle id="f3.8" speed="12.080317" pos="473.394800" lane="e_0"/>
        <vehicle id="f3.9" speed="10.822432" pos="425.658860" lane="e_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="f3.0" speed="12.250303" pos="817.241362" lane="e_0"/>
        <vehicle id="f3.1" speed="13.070449" pos="795.592306" lane="e_0"/>
        <vehicle id="f3.2" speed="11.827512" pos="773.240807" lane="e_0"/>
        <vehicle id="f3.3" speed="11.858199" pos="661.553710" lane="e_0"/>
        <vehicle id="f3.4" speed="11.192214" pos="640.852260" lane="e_0"/>
        <vehicle id="f3.5" speed="11.998776" pos="619.409296" lane="e_0"/>
        <vehicle id="f3.6" speed="12.444080" pos="597.789658" lane="e_0"/>
        <vehicle id="f3.7" speed="10.769763" pos="574.860286" lane="e_0"/>
        <vehicle id="f3.8" speed="11.924856" pos="485.319656" lane="e_0"/>
        <vehicle id="f3.9" speed="10.608467" pos="436.267327" lane="e_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="f3.0" speed="12.376919" pos="829.618281" lane="e_0"/>
        <vehicle id="f3.1" speed="11.695674" pos="807.287980" lane="e_0"/>
        <vehicle id="f3.2" speed="13.516777" pos="786.757584" lane="e_0"/>
        <vehicle id="f3.3" speed="11.575123" pos="673.128833" lane="e_0"/>
        <vehicle id="f3.4" speed="12.298876" pos="653.151135" lane="e_0"/>
        <vehicle id="f3.5" speed="11.456826" pos="630.866122" lane="e_0"/>
        <vehicle id="f3.6" speed="11.889134" pos="609.678792" lane="e_0"/>
        <vehicle id="f3.7" speed="12.331979" pos="587.192266" lane="e_0"/>
        <vehicle id="f3.8" speed="12.005369" pos="497.325025" lane="e_0"/>
        <vehicle id="f3.9" speed="10.890708" pos="447.158035" lane="e_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="f3.0" speed="13.079664" pos="842.697945" lane="e_0"/>
        <vehicle id="f3.1" speed="12.281823" pos="819.569803" lane="e_0"/>
        <vehicle id="f3.2" speed="11.624429" pos="798.382013" lane="e_0"/>
        <vehicle id="f3.3" speed="11.205338" pos="684.334171" lane="e_0"/>
        <vehicle id="f3.4" speed="11.809649" pos="664.960784" lane="e_0"/>
        <vehicle id="f3.5" speed="11.970248" pos="642.836370" lane="e_0"/>
        <vehicle id="f3.6" speed="11.047392" pos="620.726184" lane="e_0"/>
        <vehicle id="f3.7" speed="12.481871" pos="599.674137" lane="e_0"/>
        <vehicle id="f3.8" speed="12.222023" pos="509.547048" lane="e_0"/>
        <vehicle id="f3.9" speed="11.247403" pos="458.405439" lane="e_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="f3.0" speed="12.419363" pos="855.117307" lane="e_0"/>
        <vehicle id="f3.1" speed="13.699441" pos="833.269244" lane="e_0"/>
        <vehicle id="f3.2" speed="12.180129" pos="810.562142" lane="e_0"/>
        <vehicle id="f3.3" speed="11.488104" pos="695.822274" lane="e_0"/>
        <vehicle id="f3.4" speed="10.554053" pos="675.514837" lane="e_0"/>
        <vehicle id="f3.5" speed="12.700846" pos="655.537216" lane="e_0"/>
        <vehicle id="f3.6" speed="12.423295" pos="633.149479" lane="e_0"/>
        <vehicle id="f3.7" speed="11.276666" pos="610.950803" lane="e_0"/>
        <vehicle id="f3.8" speed="12.056371" pos="521.603419" lane="e_0"/>
        <vehicle id="f3.9" speed="11.030223" pos="469.435661" lane="e_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="f3.0" speed="11.895494" pos="867.012801" lane="e_0"/>
        <vehicle id="f3.1" speed="12.689426" pos="845.958670" lane="e_0"/>
        <vehicle id="f3.2" speed="12.985493" pos="823.547634" lane="e_0"/>
        <vehicle id="f3.3" speed="11.471785" pos="707.294059" lane="e_0"/>
        <vehicle id="f3.4" speed="10.809022" pos="686.323859" lane="e_0"/>
        <vehicle id="f3.5" speed="11.155259" pos="666.692475" lane="e_0"/>
        <vehicle id="f3.6" speed="13.104149" pos="646.253628" lane="e_0"/>
        <vehicle id="f3.7" speed="13.132870" pos="624.083673" lane="e_0"/>
        <vehicle id="f3.8" speed="12.207440" pos="533.810859" lane="e_0"/>
        <vehicle id="f3.9" speed="10.666280" pos="480.101942" lane="e_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="f3.0" speed="12.777642" pos="879.790443" lane="e_0"/>
        <vehicle id="f3.1" speed="11.979792" pos="857.938462" lane="e_0"/>
        <vehicle id="f3.2" speed="12.731422" pos="836.279056" lane="e_0"/>
        <vehicle id="f3.3" speed="12.074689" pos="719.368748" lane="e_0"/>
        <vehicle id="f3.4" speed="11.712943" pos="698.036803" lane="e_0"/>
        <vehicle id="f3.5" speed="10.570560" pos="677.263035" lane="e_0"/>
        <vehicle id="f3.6" speed="10.673225" pos="656.926853" lane="e_0"/>
        <vehicle id="f3.7" speed="12.593322" pos="636.676995" lane="e_0"/>
        <vehicle id="f3.8" speed="11.904919" pos="545.715778" lane="e_0"/>
        <vehicle id="f3.9" speed="11.455094" pos="491.557035" lane="e_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="f3.0" speed="11.917060" pos="891.707503" lane="e_0"/>
        <vehicle id="f3.1" speed="12.492331" pos="870.430792" lane="e_0"/>
        <vehicle id="f3.2" speed="12.111552" pos="848.390608" lane="e_0"/>
        <vehicle id="f3.3" speed="12.128916" pos="731.497665" lane="e_0"/>
        <vehicle id="f3.4" speed="11.565478" pos="709.602281" lane="e_0"/>
        <vehicle id="f3.5" speed="12.165698" pos="689.428733" lane="e_0"/>
        <vehicle id="f3.6" speed="11.072740" pos="667.999593" lane="e_0"/>
        <vehicle id="f3.7" speed="10.674342" pos="647.351337" lane="e_0"/>
        <vehicle id="f3.8" speed="11.723165" pos="557.438943" lane="e_0"/>
        <vehicle id="f3.9" speed="11.032835" pos="502.589871" lane="e_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="f3.0" speed="12.262521" pos="903.970024" lane="e_0"/>
        <vehicle id="f3.1" speed="11.707951" pos="882.138743" lane="e_0"/>
        <vehicle id="f3.2" speed="12.994756" pos="861.385364" lane="e_0"/>
        <vehicle id="f3.3" speed="11.295949" pos="742.793614" lane="e_0"/>
        <vehicle id="f3.4" speed="12.711503" pos="722.313784" lane="e_0"/>
        <vehicle id="f3.5" speed="10.665894" pos="700.094627" lane="e_0"/>
        <vehicle id="f3.6" speed="11.492781" pos="679.492374" lane="e_0"/>
        <vehicle id="f3.7" speed="11.093055" pos="658.444392" lane="e_0"/>
        <vehicle id="f3.8" speed="11.328951" pos="568.767895" lane="e_0"/>
        <vehicle id="f3.9" speed="11.315818" pos="513.905688" lane="e_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="f3.0" speed="13.118499" pos="917.088523" lane="e_0"/>
        <vehicle id="f3.1" speed="11.918032" pos="894.056776" lane="e_0"/>
        <vehicle id="f3.2" speed="11.704293" pos="873.089657" lane="e_0"/>
        <vehicle id="f3.3" speed="11.887786" pos="754.681400" lane="e_0"/>
        <vehicle id="f3.4" speed="11.293333" pos="733.607116" lane="e_0"/>
        <vehicle id="f3.5" speed="12.695231" pos="712.789858" lane="e_0"/>
        <vehicle id="f3.6" speed="10.510424" pos="690.002799" lane="e_0"/>
        <vehicle id="f3.7" speed="12.075522" pos="670.519913" lane="e_0"/>
        <vehicle id="f3.8" speed="11.931806" pos="580.699701" lane="e_0"/>
        <vehicle id="f3.9" speed="11.702705" pos="525.608393" lane="e_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="f3.0" speed="12.932253" pos="930.020776" lane="e_0"/>
        <vehicle id="f3.1" speed="12.565494" pos="906.622269" lane="e_0"/>
        <vehicle id="f3.2" speed="12.328926" pos="885.418583" lane="e_0"/>
        <vehicle id="f3.3" speed="11.153094" pos="765.834494" lane="e_0"/>
        <vehicle id="f3.4" speed="11.892810" pos="745.499926" lane="e_0"/>
        <vehicle id="f3.5" speed="11.062875" pos="723.852732" lane="e_0"/>
        <vehicle id="f3.6" speed="12.215375" pos="702.218173" lane="e_0"/>
        <vehicle id="f3.7" speed="10.469273" pos="680.989186" lane="e_0"/>
        <vehicle id="f3.8" speed="12.182273" pos="592.881974" lane="e_0"/>
        <vehicle id="f3.9" speed="11.510378" pos="537.118772" lane="e_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="f3.0" speed="11.982109" pos="942.002885" lane="e_0"/>
        <vehicle id="f3.1" speed="13.612135" pos="920.234404" lane="e_0"/>
        <vehicle id="f3.2" speed="12.369500" pos="897.788083" lane="e_0"/>
        <vehicle id="f3.3" speed="11.914552" pos="777.749046" lane="e_0"/>
        <vehicle id="f3.4" speed="11.401528" pos="756.901454" lane="e_0"/>
        <vehicle id="f3.5" speed="11.929943" pos="735.782676" lane="e_0"/>
        <vehicle id="f3.6" speed="11.964401" pos="714.182574" lane="e_0"/>
        <vehicle id="f3.7" speed="11.790604" pos="692.779790" lane="e_0"/>
        <vehicle id="f3.8" speed="12.020199" pos="604.902173" lane="e_0"/>
        <vehicle id="f3.9" speed="10.877404" pos="547.996176" lane="e_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="f3.0" speed="11.956889" pos="953.959774" lane="e_0"/>
        <vehicle id="f3.1" speed="12.379986" pos="932.614390" lane="e_0"/>
        <vehicle id="f3.2" speed="13.115680" pos="910.903763" lane="e_0"/>
        <vehicle id="f3.3" speed="10.998543" pos="788.747589" lane="e_0"/>
        <vehicle id="f3.4" speed="11.720194" pos="768.621648" lane="e_0"/>
        <vehicle id="f3.5" speed="11.181012" pos="746.963688" lane="e_0"/>
        <vehicle id="f3.6" speed="11.798751" pos="725.981325" lane="e_0"/>
        <vehicle id="f3.7" speed="11.889535" pos="704.669325" lane="e_0"/>
        <vehicle id="f3.8" speed="11.691550" pos="616.593724" lane="e_0"/>
        <vehicle id="f3.9" speed="10.940424" pos="558.936600" lane="e_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="f3.0" speed="12.222836" pos="966.182610" lane="e_0"/>
        <vehicle id="f3.1" speed="12.040574" pos="944.654964" lane="e_0"/>
        <vehicle id="f3.2" speed="12.927835" pos="923.831598" lane="e_0"/>
        <vehicle id="f3.3" speed="11.917818" pos="800.665407" lane="e_0"/>
        <vehicle id="f3.4" speed="10.804827" pos="779.426476" lane="e_0"/>
        <vehicle id="f3.5" speed="12.069685" pos="759.033373" lane="e_0"/>
        <vehicle id="f3.6" speed="11.741555" pos="737.722881" lane="e_0"/>
        <vehicle id="f3.7" speed="11.484301" pos="716.153626" lane="e_0"/>
        <vehicle id="f3.8" speed="12.101711" pos="628.695435" lane="e_0"/>
        <vehicle id="f3.9" speed="11.716949" pos="570.653550" lane="e_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="f3.0" speed="12.727443" pos="978.910054" lane="e_0"/>
        <vehicle id="f3.1" speed="12.673212" pos="957.328175" lane="e_0"/>
        <vehicle id="f3.2" speed="12.348499" pos="936.180097" lane="e_0"/>
        <vehicle id="f3.3" speed="12.180065" pos="812.845472" lane="e_0"/>
        <vehicle id="f3.4" speed="12.402118" pos="791.828594" lane="e_0"/>
        <vehicle id="f3.5" speed="11.447638" pos="770.481011" lane="e_0"/>
        <vehicle id="f3.6" speed="12.244783" pos="749.967664" lane="e_0"/>
        <vehicle id="f3.7" speed="11.405023" pos="727.558649" lane="e_0"/>
        <vehicle id="f3.8" speed="10.984561" pos="639.679996" lane="e_0"/>
        <vehicle id="f3.9" speed="10.820906" pos="581.474455" lane="e_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="f3.0" speed="12.943958" pos="991.854011" lane="e_0"/>
        <vehicle id="f3.1" speed="12.562162" pos="969.890338" lane="e_0"/>
        <vehicle id="f3.2" speed="12.975524" pos="949.155622" lane="e_0"/>
        <vehicle id="f3.3" speed="12.112684" pos="824.958155" lane="e_0"/>
        <vehicle id="f3.4" speed="11.632962" pos="803.461556" lane="e_0"/>
        <vehicle id="f3.5" speed="12.244506" pos="782.725517" lane="e_0"/>
        <vehicle id="f3.6" speed="10.920221" pos="760.887885" lane="e_0"/>
        <vehicle id="f3.7" speed="12.517014" pos="740.075663" lane="e_0"/>
        <vehicle id="f3.8" speed="11.807729" pos="651.487725" lane="e_0"/>
        <vehicle id="f3.9" speed="11.510499" pos="592.984954" lane="e_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="f3.0" speed="12.567811" pos="1004.421822" lane="e_0"/>
        <vehicle id="f3.1" speed="12.886189" pos="982.776527" lane="e_0"/>
        <vehicle id="f3.2" speed="11.941308" pos="961.096929" lane="e_0"/>
        <vehicle id="f3.3" speed="11.721812" pos="836.679967" lane="e_0"/>
        <vehicle id="f3.4" speed="12.677846" pos="816.139401" lane="e_0"/>
        <vehicle id="f3.5" speed="11.366382" pos="794.091899" lane="e_0"/>
        <vehicle id="f3.6" speed="11.707992" pos="772.595877" lane="e_0"/>
        <vehicle id="f3.7" speed="10.891600" pos="750.967263" lane="e_0"/>
        <vehicle id="f3.8" speed="11.105240" pos="662.592966" lane="e_0"/>
        <vehicle id="f3.9" speed="11.676766" pos="604.661720" lane="e_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="f3.0" speed="12.832725" pos="1017.254548" lane="e_0"/>
        <vehicle id="f3.1" speed="12.606309" pos="995.382836" lane="e_0"/>
        <vehicle id="f3.2" speed="13.297096" pos="974.394025" lane="e_0"/>
        <vehicle id="f3.3" speed="11.426250" pos="848.106217" lane="e_0"/>
        <vehicle id="f3.4" speed="10.947596" pos="827.086997" lane="e_0"/>
        <vehicle id="f3.5" speed="12.646654" pos="806.738553" lane="e_0"/>
        <vehicle id="f3.6" speed="11.591244" pos="784.187121" lane="e_0"/>
        <vehicle id="f3.7" speed="11.401096" pos="762.368358" lane="e_0"/>
        <vehicle id="f3.8" speed="11.556734" pos="674.149700" lane="e_0"/>
        <vehicle id="f3.9" speed="10.879359" pos="615.541079" lane="e_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="f3.0" speed="12.282734" pos="1029.537282" lane="e_0"/>
        <vehicle id="f3.1" speed="13.133573" pos="1008.516409" lane="e_0"/>
        <vehicle id="f3.2" speed="12.099537" pos="986.493562" lane="e_0"/>
        <vehicle id="f3.3" speed="12.148129" pos="860.254346" lane="e_0"/>
        <vehicle id="f3.4" speed="10.896514" pos="837.983511" lane="e_0"/>
        <vehicle id="f3.5" speed="10.745734" pos="817.484287" lane="e_0"/>
        <vehicle id="f3.6" speed="12.220386" pos="796.407507" lane="e_0"/>
        <vehicle id="f3.7" speed="12.465619" pos="774.833977" lane="e_0"/>
        <vehicle id="f3.8" speed="11.130566" pos="685.280267" lane="e_0"/>
        <vehicle id="f3.9" speed="10.974153" pos="626.515232" lane="e_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="f3.0" speed="12.344562" pos="1041.881844" lane="e_0"/>
        <vehicle id="f3.1" speed="11.472814" pos="1019.989223" lane="e_0"/>
        <vehicle id="f3.2" speed="12.531014" pos="999.024576" lane="e_0"/>
        <vehicle id="f3.3" speed="11.491752" pos="871.746097" lane="e_0"/>
        <vehicle id="f3.4" speed="12.054049" pos="850.037561" lane="e_0"/>
        <vehicle id="f3.5" speed="11.092464" pos="828.576750" lane="e_0"/>
        <vehicle id="f3.6" speed="10.943705" pos="807.351212" lane="e_0"/>
        <vehicle id="f3.7" speed="12.001493" pos="786.835470" lane="e_0"/>
        <vehicle id="f3.8" speed="12.090875" pos="697.371141" lane="e_0"/>
        <vehicle id="f3.9" speed="11.139932" pos="637.655164" lane="e_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="f3.0" speed="12.117322" pos="1053.999166" lane="e_0"/>
        <vehicle id="f3.1" speed="12.317613" pos="1032.306836" lane="e_0"/>
        <vehicle id="f3.2" speed="11.069594" pos="1010.094170" lane="e_0"/>
        <vehicle id="f3.3" speed="11.015964" pos="882.762061" lane="e_0"/>
        <vehicle id="f3.4" speed="11.583292" pos="861.620852" lane="e_0"/>
        <vehicle id="f3.5" speed="12.187369" pos="840.764120" lane="e_0"/>
        <vehicle id="f3.6" speed="10.903267" pos="818.254479" lane="e_0"/>
        <vehicle id="f3.7" speed="10.384503" pos="797.219973" lane="e_0"/>
        <vehicle id="f3.8" speed="11.410995" pos="708.782136" lane="e_0"/>
        <vehicle id="f3.9" speed="10.558705" pos="648.213869" lane="e_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="f3.0" speed="12.903197" pos="1066.902363" lane="e_0"/>
        <vehicle id="f3.1" speed="12.554129" pos="1044.860965" lane="e_0"/>
        <vehicle id="f3.2" speed="12.759482" pos="1022.853652" lane="e_0"/>
        <vehicle id="f3.3" speed="12.149698" pos="894.911759" lane="e_0"/>
        <vehicle id="f3.4" speed="11.611746" pos="873.232599" lane="e_0"/>
        <vehicle id="f3.5" speed="12.043094" pos="852.807214" lane="e_0"/>
        <vehicle id="f3.6" speed="12.637356" pos="830.891835" lane="e_0"/>
        <vehicle id="f3.7" speed="11.756325" pos="808.976298" lane="e_0"/>
        <vehicle id="f3.8" speed="12.207273" pos="720.989409" lane="e_0"/>
        <vehicle id="f3.9" speed="11.612885" pos="659.826754" lane="e_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="f3.0" speed="12.368157" pos="1079.270520" lane="e_0"/>
        <vehicle id="f3.1" speed="12.561022" pos="1057.421987" lane="e_0"/>
        <vehicle id="f3.2" speed="12.767337" pos="1035.620988" lane="e_0"/>
        <vehicle id="f3.3" speed="12.147323" pos="907.059082" lane="e_0"/>
        <vehicle id="f3.4" speed="11.973413" pos="885.206012" lane="e_0"/>
        <vehicle id="f3.5" speed="11.634624" pos="864.441838" lane="e_0"/>
        <vehicle id="f3.6" speed="12.332506" pos="843.224342" lane="e_0"/>
        <vehicle id="f3.7" speed="12.131412" pos="821.107710" lane="e_0"/>
        <vehicle id="f3.8" speed="11.371827" pos="732.361236" lane="e_0"/>
        <vehicle id="f3.9" speed="11.705407" pos="671.532162" lane="e_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="f3.0" speed="12.729075" pos="1091.999595" lane="e_0"/>
        <vehicle id="f3.1" speed="11.969140" pos="1069.391127" lane="e_0"/>
        <vehicle id="f3.2" speed="12.801778" pos="1048.422766" lane="e_0"/>
        <vehicle id="f3.3" speed="11.873457" pos="918.932539" lane="e_0"/>
        <vehicle id="f3.4" speed="12.237390" pos="897.443402" lane="e_0"/>
        <vehicle id="f3.5" speed="12.249719" pos="876.691557" lane="e_0"/>
        <vehicle id="f3.6" speed="11.427824" pos="854.652166" lane="e_0"/>
        <vehicle id="f3.7" speed="12.187790" pos="833.295500" lane="e_0"/>
        <vehicle id="f3.8" speed="11.805087" pos="744.166323" lane="e_0"/>
        <vehicle id="f3.9" speed="10.918035" pos="682.450197" lane="e_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="f3.0" speed="11.954244" pos="1103.953839" lane="e_0"/>
        <vehicle id="f3.1" speed="12.375691" pos="1081.766818" lane="e_0"/>
        <vehicle id="f3.2" speed="12.417605" pos="1060.840371" lane="e_0"/>
        <vehicle id="f3.3" speed="11.284276" pos="930.216815" lane="e_0"/>
        <vehicle id="f3.4" speed="12.035020" pos="909.478422" lane="e_0"/>
        <vehicle id="f3.5" speed="11.530683" pos="888.222240" lane="e_0"/>
        <vehicle id="f3.6" speed="11.754755" pos="866.406921" lane="e_0"/>
        <vehicle id="f3.7" speed="11.870460" pos="845.165960" lane="e_0"/>
        <vehicle id="f3.8" speed="11.545562" pos="755.711885" lane="e_0"/>
        <vehicle id="f3.9" speed="11.504990" pos="693.955187" lane="e_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="f3.0" speed="12.621375" pos="1116.575214" lane="e_0"/>
        <vehicle id="f3.1" speed="11.889038" pos="1093.655855" lane="e_0"/>
        <vehicle id="f3.2" speed="11.986533" pos="1072.826904" lane="e_0"/>
        <vehicle id="f3.3" speed="11.190983" pos="941.407797" lane="e_0"/>
        <vehicle id="f3.4" speed="11.186613" pos="920.665035" lane="e_0"/>
        <vehicle id="f3.5" speed="11.320751" pos="899.542991" lane="e_0"/>
        <vehicle id="f3.6" speed="11.507420" pos="877.914340" lane="e_0"/>
        <vehicle id="f3.7" speed="11.880087" pos="857.046047" lane="e_0"/>
        <vehicle id="f3.8" speed="12.091928" pos="767.803813" lane="e_0"/>
        <vehicle id="f3.9" speed="11.252037" pos="705.207224" lane="e_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="f3.0" speed="12.846866" pos="1129.422080" lane="e_0"/>
        <vehicle id="f3.1" speed="12.530940" pos="1106.186796" lane="e_0"/>
        <vehicle id="f3.2" speed="11.613968" pos="1084.440872" lane="e_0"/>
        <vehicle id="f3.3" speed="11.796823" pos="953.204621" lane="e_0"/>
        <vehicle id="f3.4" speed="10.747325" pos="931.412359" lane="e_0"/>
        <vehicle id="f3.5" speed="10.788105" pos="910.331096" lane="e_0"/>
        <vehicle id="f3.6" speed="11.525957" pos="889.440298" lane="e_0"/>
        <vehicle id="f3.7" speed="11.011441" pos="868.057488" lane="e_0"/>
        <vehicle id="f3.8" speed="11.947749" pos="779.751562" lane="e_0"/>
        <vehicle id="f3.9" speed="11.177969" pos="716.385193" lane="e_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="f3.0" speed="12.288089" pos="1141.710168" lane="e_0"/>
        <vehicle id="f3.1" speed="12.755871" pos="1118.942667" lane="e_0"/>
        <vehicle id="f3.2" speed="12.140387" pos="1096.581259" lane="e_0"/>
        <vehicle id="f3.3" speed="11.258962" pos="964.463583" lane="e_0"/>
        <vehicle id="f3.4" speed="12.318596" pos="943.730955" lane="e_0"/>
        <vehicle id="f3.5" speed="11.557576" pos="921.888672" lane="e_0"/>
        <vehicle id="f3.6" speed="11.164289" pos="900.604587" lane="e_0"/>
        <vehicle id="f3.7" speed="11.137923" pos="879.195411" lane="e_0"/>
        <vehicle id="f3.8" speed="11.563299" pos="791.314862" lane="e_0"/>
        <vehicle id="f3.9" speed="11.078833" pos="727.464026" lane="e_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="f3.0" speed="12.526357" pos="1154.236526" lane="e_0"/>
        <vehicle id="f3.1" speed="12.206498" pos="1131.149165" lane="e_0"/>
        <vehicle id="f3.2" speed="12.950880" pos="1109.532139" lane="e_0"/>
        <vehicle id="f3.3" speed="11.823804" pos="976.287387" lane="e_0"/>
        <vehicle id="f3.4" speed="11.529592" pos="955.260547" lane="e_0"/>
        <vehicle id="f3.5" speed="11.828645" pos="933.717317" lane="e_0"/>
        <vehicle id="f3.6" speed="12.169433" pos="912.774019" lane="e_0"/>
        <vehicle id="f3.7" speed="11.572955" pos="890.768366" lane="e_0"/>
        <vehicle id="f3.8" speed="12.188394" pos="803.503256" lane="e_0"/>
        <vehicle id="f3.9" speed="11.721572" pos="739.185598" lane="e_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="f3.0" speed="11.925783" pos="1166.162309" lane="e_0"/>
        <vehicle id="f3.1" speed="12.357772" pos="1143.506938" lane="e_0"/>
        <vehicle id="f3.2" speed="11.741722" pos="1121.273861" lane="e_0"/>
        <vehicle id="f3.3" speed="12.121195" pos="988.408582" lane="e_0"/>
        <vehicle id="f3.4" speed="11.929772" pos="967.190319" lane="e_0"/>
        <vehicle id="f3.5" speed="11.952030" pos="945.669347" lane="e_0"/>
        <vehicle id="f3.6" speed="11.122688" pos="923.896707" lane="e_0"/>
        <vehicle id="f3.7" speed="11.712759" pos="902.481125" lane="e_0"/>
        <vehicle id="f3.8" speed="11.378124" pos="814.881380" lane="e_0"/>
        <vehicle id="f3.9" speed="10.499872" pos="749.685470" lane="e_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="f3.0" speed="12.544610" pos="1178.706919" lane="e_0"/>
        <vehicle id="f3.1" speed="12.256510" pos="1155.763448" lane="e_0"/>
        <vehicle id="f3.2" speed="12.508274" pos="1133.782134" lane="e_0"/>
        <vehicle id="f3.3" speed="11.418480" pos="999.827062" lane="e_0"/>
        <vehicle id="f3.4" speed="12.544948" pos="979.735267" lane="e_0"/>
        <vehicle id="f3.5" speed="12.043526" pos="957.712873" lane="e_0"/>
        <vehicle id="f3.6" speed="12.606018" pos="936.502725" lane="e_0"/>
        <vehicle id="f3.7" speed="11.672145" pos="914.153270" lane="e_0"/>
        <vehicle id="f3.8" speed="11.474752" pos="826.356132" lane="e_0"/>
        <vehicle id="f3.9" speed="11.308397" pos="760.993867" lane="e_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="f3.0" speed="12.452073" pos="1191.158992" lane="e_0"/>
        <vehicle id="f3.1" speed="12.633649" pos="1168.397096" lane="e_0"/>
        <vehicle id="f3.2" speed="12.721231" pos="1146.503366" lane="e_0"/>
        <vehicle id="f3.3" speed="11.261781" pos="1011.088843" lane="e_0"/>
        <vehicle id="f3.4" speed="10.579198" pos="990.314465" lane="e_0"/>
        <vehicle id="f3.5" speed="12.174711" pos="969.887584" lane="e_0"/>
        <vehicle id="f3.6" speed="11.583049" pos="948.085774" lane="e_0"/>
        <vehicle id="f3.7" speed="12.326993" pos="926.480264" lane="e_0"/>
        <vehicle id="f3.8" speed="12.110421" pos="838.466553" lane="e_0"/>
        <vehicle id="f3.9" speed="11.617093" pos="772.610960" lane="e_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="f3.0" speed="11.961679" pos="1203.120671" lane="e_0"/>
        <vehicle id="f3.1" speed="12.745601" pos="1181.142697" lane="e_0"/>
        <vehicle id="f3.2" speed="11.953487" pos="1158.456852" lane="e_0"/>
        <vehicle id="f3.3" speed="12.165042" pos="1023.253884" lane="e_0"/>
        <vehicle id="f3.4" speed="10.637603" pos="1000.952068" lane="e_0"/>
        <vehicle id="f3.5" speed="10.647038" pos="980.534622" lane="e_0"/>
        <vehicle id="f3.6" speed="12.810778" pos="960.896552" lane="e_0"/>
        <vehicle id="f3.7" speed="11.849546" pos="938.329810" lane="e_0"/>
        <vehicle id="f3.8" speed="11.299779" pos="849.766332" lane="e_0"/>
        <vehicle id="f3.9" speed="10.581646" pos="783.192605" lane="e_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="f3.0" speed="12.462196" pos="1215.582867" lane="e_0"/>
        <vehicle id="f3.1" speed="12.343921" pos="1193.486618" lane="e_0"/>
        <vehicle id="f3.2" speed="12.626431" pos="1171.083283" lane="e_0"/>
        <vehicle id="f3.3" speed="12.087681" pos="1035.341565" lane="e_0"/>
        <vehicle id="f3.4" speed="11.675120" pos="1012.627188" lane="e_0"/>
        <vehicle id="f3.5" speed="11.211328" pos="991.745950" lane="e_0"/>
        <vehicle id="f3.6" speed="10.249277" pos="971.145829" lane="e_0"/>
        <vehicle id="f3.7" speed="12.556861" pos="950.886670" lane="e_0"/>
        <vehicle id="f3.8" speed="11.169872" pos="860.936204" lane="e_0"/>
        <vehicle id="f3.9" speed="10.931978" pos="794.124583" lane="e_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="f3.0" speed="12.044958" pos="1227.627825" lane="e_0"/>
        <vehicle id="f3.1" speed="13.041755" pos="1206.528373" lane="e_0"/>
        <vehicle id="f3.2" speed="12.106701" pos="1183.189984" lane="e_0"/>
        <vehicle id="f3.3" speed="12.130529" pos="1047.472094" lane="e_0"/>
        <vehicle id="f3.4" speed="12.380449" pos="1025.007638" lane="e_0"/>
        <vehicle id="f3.5" speed="11.332233" pos="1003.078183" lane="e_0"/>
        <vehicle id="f3.6" speed="11.551243" pos="982.697072" lane="e_0"/>
        <vehicle id="f3.7" speed="10.990979" pos="961.877649" lane="e_0"/>
        <vehicle id="f3.8" speed="11.742278" pos="872.678481" lane="e_0"/>
        <vehicle id="f3.9" speed="10.667243" pos="804.791826" lane="e_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="f3.0" speed="12.012421" pos="1239.640246" lane="e_0"/>
        <vehicle id="f3.1" speed="11.644674" pos="1218.173047" lane="e_0"/>
        <vehicle id="f3.2" speed="13.664638" pos="1196.854622" lane="e_0"/>
        <vehicle id="f3.3" speed="12.134115" pos="1059.606209" lane="e_0"/>
        <vehicle id="f3.4" speed="12.267044" pos="1037.274681" lane="e_0"/>
        <vehicle id="f3.5" speed="12.952828" pos="1016.031012" lane="e_0"/>
        <vehicle id="f3.6" speed="11.544996" pos="994.242068" lane="e_0"/>
        <vehicle id="f3.7" speed="10.857671" pos="972.735320" lane="e_0"/>
        <vehicle id="f3.8" speed="11.502228" pos="884.180709" lane="e_0"/>
        <vehicle id="f3.9" speed="11.249109" pos="816.040935" lane="e_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="f3.0" speed="12.049807" pos="1251.690053" lane="e_0"/>
        <vehicle id="f3.1" speed="12.181846" pos="1230.354893" lane="e_0"/>
        <vehicle id="f3.2" speed="11.224457" pos="1208.079079" lane="e_0"/>
        <vehicle id="f3.3" speed="11.183229" pos="1070.789437" lane="e_0"/>
        <vehicle id="f3.4" speed="12.626677" pos="1049.901359" lane="e_0"/>
        <vehicle id="f3.5" speed="11.527496" pos="1027.558508" lane="e_0"/>
        <vehicle id="f3.6" speed="12.217865" pos="1006.459933" lane="e_0"/>
        <vehicle id="f3.7" speed="11.083445" pos="983.818766" lane="e_0"/>
        <vehicle id="f3.8" speed="11.488470" pos="895.669179" lane="e_0"/>
        <vehicle id="f3.9" speed="10.756269" pos="826.797204" lane="e_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="f3.0" speed="12.716603" pos="1264.406656" lane="e_0"/>
        <vehicle id="f3.1" speed="12.155454" pos="1242.510347" lane="e_0"/>
        <vehicle id="f3.2" speed="12.125533" pos="1220.204612" lane="e_0"/>
        <vehicle id="f3.3" speed="12.131317" pos="1082.920755" lane="e_0"/>
        <vehicle id="f3.4" speed="11.291678" pos="1061.193037" lane="e_0"/>
        <vehicle id="f3.5" speed="12.354777" pos="1039.913285" lane="e_0"/>
        <vehicle id="f3.6" speed="11.726138" pos="1018.186071" lane="e_0"/>
        <vehicle id="f3.7" speed="12.466040" pos="996.284806" lane="e_0"/>
        <vehicle id="f3.8" speed="11.341315" pos="907.010494" lane="e_0"/>
        <vehicle id="f3.9" speed="11.184172" pos="837.981377" lane="e_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="f3.0" speed="12.848546" pos="1277.255202" lane="e_0"/>
        <vehicle id="f3.1" speed="12.097911" pos="1254.608258" lane="e_0"/>
        <vehicle id="f3.2" speed="12.609219" pos="1232.813831" lane="e_0"/>
        <vehicle id="f3.3" speed="12.095311" pos="1095.016066" lane="e_0"/>
        <vehicle id="f3.4" speed="12.264996" pos="1073.458033" lane="e_0"/>
        <vehicle id="f3.5" speed="11.480290" pos="1051.393575" lane="e_0"/>
        <vehicle id="f3.6" speed="12.648803" pos="1030.834874" lane="e_0"/>
        <vehicle id="f3.7" speed="12.602754" pos="1008.887560" lane="e_0"/>
        <vehicle id="f3.8" speed="11.731162" pos="918.741657" lane="e_0"/>
        <vehicle id="f3.9" speed="11.126402" pos="849.107779" lane="e_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="f3.0" speed="12.428972" pos="1289.684174" lane="e_0"/>
        <vehicle id="f3.1" speed="13.512565" pos="1268.120823" lane="e_0"/>
        <vehicle id="f3.2" speed="11.866484" pos="1244.680315" lane="e_0"/>
        <vehicle id="f3.3" speed="12.085405" pos="1107.101470" lane="e_0"/>
        <vehicle id="f3.4" speed="11.751865" pos="1085.209898" lane="e_0"/>
        <vehicle id="f3.5" speed="12.878366" pos="1064.271942" lane="e_0"/>
        <vehicle id="f3.6" speed="10.936466" pos="1041.771340" lane="e_0"/>
        <vehicle id="f3.7" speed="12.404000" pos="1021.291560" lane="e_0"/>
        <vehicle id="f3.8" speed="11.290450" pos="930.032107" lane="e_0"/>
        <vehicle id="f3.9" speed="10.765803" pos="859.873581" lane="e_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="f3.0" speed="12.286536" pos="1301.970710" lane="e_0"/>
        <vehicle id="f3.1" speed="12.215052" pos="1280.335875" lane="e_0"/>
        <vehicle id="f3.2" speed="13.810542" pos="1258.490857" lane="e_0"/>
        <vehicle id="f3.3" speed="10.989044" pos="1118.090514" lane="e_0"/>
        <vehicle id="f3.4" speed="12.333504" pos="1097.543402" lane="e_0"/>
        <vehicle id="f3.5" speed="11.826231" pos="1076.098172" lane="e_0"/>
        <vehicle id="f3.6" speed="12.915437" pos="1054.686777" lane="e_0"/>
        <vehicle id="f3.7" speed="11.245812" pos="1032.537372" lane="e_0"/>
        <vehicle id="f3.8" speed="12.150166" pos="942.182273" lane="e_0"/>
        <vehicle id="f3.9" speed="10.606482" pos="870.480064" lane="e_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="f3.0" speed="12.485006" pos="1314.455716" lane="e_0"/>
        <vehicle id="f3.1" speed="12.611627" pos="1292.947502" lane="e_0"/>
        <vehicle id="f3.2" speed="12.357471" pos="1270.848328" lane="e_0"/>
        <vehicle id="f3.3" speed="10.987679" pos="1129.078193" lane="e_0"/>
        <vehicle id="f3.4" speed="10.631991" pos="1108.175393" lane="e_0"/>
        <vehicle id="f3.5" speed="12.854612" pos="1088.952784" lane="e_0"/>
        <vehicle id="f3.6" speed="11.249681" pos="1065.936458" lane="e_0"/>
        <vehicle id="f3.7" speed="12.232251" pos="1044.769623" lane="e_0"/>
        <vehicle id="f3.8" speed="11.535118" pos="953.717391" lane="e_0"/>
        <vehicle id="f3.9" speed="11.679553" pos="882.159617" lane="e_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="f3.0" speed="12.752395" pos="1327.208110" lane="e_0"/>
        <vehicle id="f3.1" speed="11.833922" pos="1304.781425" lane="e_0"/>
        <vehicle id="f3.2" speed="13.217389" pos="1284.065717" lane="e_0"/>
        <vehicle id="f3.3" speed="11.553857" pos="1140.632049" lane="e_0"/>
        <vehicle id="f3.4" speed="10.590349" pos="1118.765743" lane="e_0"/>
        <vehicle id="f3.5" speed="9.704343" pos="1098.657127" lane="e_0"/>
        <vehicle id="f3.6" speed="12.486287" pos="1078.422745" lane="e_0"/>
        <vehicle id="f3.7" speed="11.959130" pos="1056.728753" lane="e_0"/>
        <vehicle id="f3.8" speed="11.929038" pos="965.646429" lane="e_0"/>
        <vehicle id="f3.9" speed="11.015650" pos="893.175267" lane="e_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="f3.0" speed="12.267853" pos="1339.475963" lane="e_0"/>
        <vehicle id="f3.1" speed="12.216732" pos="1316.998156" lane="e_0"/>
        <vehicle id="f3.2" speed="12.196119" pos="1296.261836" lane="e_0"/>
        <vehicle id="f3.3" speed="11.559841" pos="1152.191890" lane="e_0"/>
        <vehicle id="f3.4" speed="12.274927" pos="1131.040669" lane="e_0"/>
        <vehicle id="f3.5" speed="10.444553" pos="1109.101680" lane="e_0"/>
        <vehicle id="f3.6" speed="10.432171" pos="1088.854916" lane="e_0"/>
        <vehicle id="f3.7" speed="12.150715" pos="1068.879469" lane="e_0"/>
        <vehicle id="f3.8" speed="11.875083" pos="977.521512" lane="e_0"/>
        <vehicle id="f3.9" speed="11.144758" pos="904.320025" lane="e_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="f3.0" speed="11.877306" pos="1351.353269" lane="e_0"/>
        <vehicle id="f3.1" speed="12.355012" pos="1329.353168" lane="e_0"/>
        <vehicle id="f3.2" speed="11.650259" pos="1307.912095" lane="e_0"/>
        <vehicle id="f3.3" speed="11.480259" pos="1163.672150" lane="e_0"/>
        <vehicle id="f3.4" speed="11.757172" pos="1142.797841" lane="e_0"/>
        <vehicle id="f3.5" speed="11.824442" pos="1120.926122" lane="e_0"/>
        <vehicle id="f3.6" speed="10.253393" pos="1099.108309" lane="e_0"/>
        <vehicle id="f3.7" speed="11.053849" pos="1079.933318" lane="e_0"/>
        <vehicle id="f3.8" speed="11.068094" pos="988.589606" lane="e_0"/>
        <vehicle id="f3.9" speed="11.370409" pos="915.690434" lane="e_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="f3.0" speed="11.925574" pos="1363.278843" lane="e_0"/>
        <vehicle id="f3.1" speed="11.515703" pos="1340.868871" lane="e_0"/>
        <vehicle id="f3.2" speed="12.808143" pos="1320.720237" lane="e_0"/>
        <vehicle id="f3.3" speed="11.082525" pos="1174.754675" lane="e_0"/>
        <vehicle id="f3.4" speed="11.598397" pos="1154.396239" lane="e_0"/>
        <vehicle id="f3.5" speed="12.036000" pos="1132.962123" lane="e_0"/>
        <vehicle id="f3.6" speed="12.516450" pos="1111.624758" lane="e_0"/>
        <vehicle id="f3.7" speed="9.920753" pos="1089.854071" lane="e_0"/>
        <vehicle id="f3.8" speed="11.821567" pos="1000.411173" lane="e_0"/>
        <vehicle id="f3.9" speed="11.375065" pos="927.065499" lane="e_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="f3.0" speed="12.951303" pos="1376.230146" lane="e_0"/>
        <vehicle id="f3.1" speed="12.675482" pos="1353.544353" lane="e_0"/>
        <vehicle id="f3.2" speed="11.052110" pos="1331.772347" lane="e_0"/>
        <vehicle id="f3.3" speed="11.637060" pos="1186.391735" lane="e_0"/>
        <vehicle id="f3.4" speed="11.169413" pos="1165.565652" lane="e_0"/>
        <vehicle id="f3.5" speed="11.917279" pos="1144.879402" lane="e_0"/>
        <vehicle id="f3.6" speed="12.337909" pos="1123.962667" lane="e_0"/>
        <vehicle id="f3.7" speed="11.762000" pos="1101.616071" lane="e_0"/>
        <vehicle id="f3.8" speed="11.912206" pos="1012.323379" lane="e_0"/>
        <vehicle id="f3.9" speed="11.634606" pos="938.700105" lane="e_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="f3.0" speed="12.703438" pos="1388.933584" lane="e_0"/>
        <vehicle id="f3.1" speed="12.380136" pos="1365.924490" lane="e_0"/>
        <vehicle id="f3.2" speed="12.869389" pos="1344.641736" lane="e_0"/>
        <vehicle id="f3.3" speed="10.957794" pos="1197.349529" lane="e_0"/>
        <vehicle id="f3.4" speed="11.610521" pos="1177.176173" lane="e_0"/>
        <vehicle id="f3.5" speed="10.933749" pos="1155.813150" lane="e_0"/>
        <vehicle id="f3.6" speed="12.374754" pos="1136.337420" lane="e_0"/>
        <vehicle id="f3.7" speed="12.476879" pos="1114.092950" lane="e_0"/>
        <vehicle id="f3.8" speed="11.894232" pos="1024.217611" lane="e_0"/>
        <vehicle id="f3.9" speed="11.333275" pos="950.033380" lane="e_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="f3.0" speed="12.637318" pos="1401.570903" lane="e_0"/>
        <vehicle id="f3.1" speed="12.545809" pos="1378.470299" lane="e_0"/>
        <vehicle id="f3.2" speed="12.063726" pos="1356.705462" lane="e_0"/>
        <vehicle id="f3.3" speed="11.349717" pos="1208.699246" lane="e_0"/>
        <vehicle id="f3.4" speed="11.177070" pos="1188.353243" lane="e_0"/>
        <vehicle id="f3.5" speed="12.149620" pos="1167.962770" lane="e_0"/>
        <vehicle id="f3.6" speed="11.107602" pos="1147.445022" lane="e_0"/>
        <vehicle id="f3.7" speed="11.980121" pos="1126.073070" lane="e_0"/>
        <vehicle id="f3.8" speed="12.158865" pos="1036.376476" lane="e_0"/>
        <vehicle id="f3.9" speed="10.666363" pos="960.699743" lane="e_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="f3.0" speed="11.949196" pos="1413.520098" lane="e_0"/>
        <vehicle id="f3.1" speed="12.358820" pos="1390.829119" lane="e_0"/>
        <vehicle id="f3.2" speed="12.576854" pos="1369.282316" lane="e_0"/>
        <vehicle id="f3.3" speed="11.296433" pos="1219.995679" lane="e_0"/>
        <vehicle id="f3.4" speed="11.092635" pos="1199.445877" lane="e_0"/>
        <vehicle id="f3.5" speed="10.950431" pos="1178.913201" lane="e_0"/>
        <vehicle id="f3.6" speed="11.243733" pos="1158.688755" lane="e_0"/>
        <vehicle id="f3.7" speed="11.485002" pos="1137.558073" lane="e_0"/>
        <vehicle id="f3.8" speed="12.150352" pos="1048.526828" lane="e_0"/>
        <vehicle id="f3.9" speed="10.523114" pos="971.222857" lane="e_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="f3.0" speed="12.032227" pos="1425.552325" lane="e_0"/>
        <vehicle id="f3.1" speed="11.903574" pos="1402.732693" lane="e_0"/>
        <vehicle id="f3.2" speed="12.204083" pos="1381.486400" lane="e_0"/>
        <vehicle id="f3.3" speed="12.181084" pos="1232.176763" lane="e_0"/>
        <vehicle id="f3.4" speed="11.666271" pos="1211.112149" lane="e_0"/>
        <vehicle id="f3.5" speed="11.704705" pos="1190.617906" lane="e_0"/>
        <vehicle id="f3.6" speed="11.006804" pos="1169.695559" lane="e_0"/>
        <vehicle id="f3.7" speed="11.549647" pos="1149.107720" lane="e_0"/>
        <vehicle id="f3.8" speed="11.247042" pos="1059.773870" lane="e_0"/>
        <vehicle id="f3.9" speed="10.681942" pos="981.904798" lane="e_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="f3.0" speed="12.547406" pos="1438.099731" lane="e_0"/>
        <vehicle id="f3.1" speed="11.844237" pos="1414.576930" lane="e_0"/>
        <vehicle id="f3.2" speed="11.236608" pos="1392.723008" lane="e_0"/>
        <vehicle id="f3.3" speed="12.044326" pos="1244.221089" lane="e_0"/>
        <vehicle id="f3.4" speed="12.152167" pos="1223.264315" lane="e_0"/>
        <vehicle id="f3.5" speed="11.336225" pos="1201.954131" lane="e_0"/>
        <vehicle id="f3.6" speed="11.302467" pos="1180.998026" lane="e_0"/>
        <vehicle id="f3.7" speed="11.204991" pos="1160.312711" lane="e_0"/>
        <vehicle id="f3.8" speed="11.747039" pos="1071.520909" lane="e_0"/>
        <vehicle id="f3.9" speed="10.474772" pos="992.379571" lane="e_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="f3.0" speed="12.093974" pos="1450.193705" lane="e_0"/>
        <vehicle id="f3.1" speed="12.559399" pos="1427.136328" lane="e_0"/>
        <vehicle id="f3.2" speed="11.940659" pos="1404.663667" lane="e_0"/>
        <vehicle id="f3.3" speed="11.150041" pos="1255.371129" lane="e_0"/>
        <vehicle id="f3.4" speed="12.432243" pos="1235.696558" lane="e_0"/>
        <vehicle id="f3.5" speed="12.095205" pos="1214.049336" lane="e_0"/>
        <vehicle id="f3.6" speed="11.994650" pos="1192.992676" lane="e_0"/>
        <vehicle id="f3.7" speed="11.390484" pos="1171.703195" lane="e_0"/>
        <vehicle id="f3.8" speed="12.083917" pos="1083.604826" lane="e_0"/>
        <vehicle id="f3.9" speed="11.380232" pos="1003.759802" lane="e_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="f3.0" speed="13.154113" pos="1463.347818" lane="e_0"/>
        <vehicle id="f3.1" speed="13.174820" pos="1440.311148" lane="e_0"/>
        <vehicle id="f3.2" speed="13.265519" pos="1417.929187" lane="e_0"/>
        <vehicle id="f3.3" speed="11.115729" pos="1266.486858" lane="e_0"/>
        <vehicle id="f3.4" speed="10.591989" pos="1246.288547" lane="e_0"/>
        <vehicle id="f3.5" speed="11.946798" pos="1225.996134" lane="e_0"/>
        <vehicle id="f3.6" speed="11.887373" pos="1204.880049" lane="e_0"/>
        <vehicle id="f3.7" speed="11.292960" pos="1182.996156" lane="e_0"/>
        <vehicle id="f3.8" speed="11.283041" pos="1094.887867" lane="e_0"/>
        <vehicle id="f3.9" speed="10.440033" pos="1014.199836" lane="e_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="f3.0" speed="11.984772" pos="1475.332590" lane="e_0"/>
        <vehicle id="f3.1" speed="13.113913" pos="1453.425061" lane="e_0"/>
        <vehicle id="f3.2" speed="12.921956" pos="1430.851142" lane="e_0"/>
        <vehicle id="f3.3" speed="11.240184" pos="1277.727043" lane="e_0"/>
        <vehicle id="f3.4" speed="10.698966" pos="1256.987513" lane="e_0"/>
        <vehicle id="f3.5" speed="10.096935" pos="1236.093069" lane="e_0"/>
        <vehicle id="f3.6" speed="11.518688" pos="1216.398737" lane="e_0"/>
        <vehicle id="f3.7" speed="11.614671" pos="1194.610827" lane="e_0"/>
        <vehicle id="f3.8" speed="11.766719" pos="1106.654586" lane="e_0"/>
        <vehicle id="f3.9" speed="11.414108" pos="1025.613944" lane="e_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="f3.0" speed="12.858477" pos="1488.191066" lane="e_0"/>
        <vehicle id="f3.1" speed="12.206317" pos="1465.631378" lane="e_0"/>
        <vehicle id="f3.2" speed="13.433627" pos="1444.284770" lane="e_0"/>
        <vehicle id="f3.3" speed="12.071961" pos="1289.799003" lane="e_0"/>
        <vehicle id="f3.4" speed="11.579424" pos="1268.566937" lane="e_0"/>
        <vehicle id="f3.5" speed="10.356859" pos="1246.449928" lane="e_0"/>
        <vehicle id="f3.6" speed="10.438582" pos="1226.837320" lane="e_0"/>
        <vehicle id="f3.7" speed="11.653402" pos="1206.264229" lane="e_0"/>
        <vehicle id="f3.8" speed="11.988529" pos="1118.643115" lane="e_0"/>
        <vehicle id="f3.9" speed="11.438425" pos="1037.052369" lane="e_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="f3.0" speed="12.030200" pos="1500.221267" lane="e_0"/>
        <vehicle id="f3.1" speed="12.695700" pos="1478.327077" lane="e_0"/>
        <vehicle id="f3.2" speed="11.768648" pos="1456.053418" lane="e_0"/>
        <vehicle id="f3.3" speed="11.436301" pos="1301.235305" lane="e_0"/>
        <vehicle id="f3.4" speed="12.564030" pos="1281.130968" lane="e_0"/>
        <vehicle id="f3.5" speed="12.126008" pos="1258.575936" lane="e_0"/>
        <vehicle id="f3.6" speed="10.592501" pos="1237.429821" lane="e_0"/>
        <vehicle id="f3.7" speed="11.168794" pos="1217.433023" lane="e_0"/>
        <vehicle id="f3.8" speed="12.229085" pos="1130.872200" lane="e_0"/>
        <vehicle id="f3.9" speed="10.862616" pos="1047.914985" lane="e_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="f3.0" speed="12.524272" pos="1512.745539" lane="e_0"/>
        <vehicle id="f3.1" speed="12.141463" pos="1490.468540" lane="e_0"/>
        <vehicle id="f3.2" speed="12.768946" pos="1468.822364" lane="e_0"/>
        <vehicle id="f3.3" speed="11.235854" pos="1312.471159" lane="e_0"/>
        <vehicle id="f3.4" speed="10.744530" pos="1291.875498" lane="e_0"/>
        <vehicle id="f3.5" speed="12.717818" pos="1271.293754" lane="e_0"/>
        <vehicle id="f3.6" speed="12.232266" pos="1249.662087" lane="e_0"/>
        <vehicle id="f3.7" speed="10.119098" pos="1227.552120" lane="e_0"/>
        <vehicle id="f3.8" speed="11.196624" pos="1142.068824" lane="e_0"/>
        <vehicle id="f3.9" speed="11.018182" pos="1058.933167" lane="e_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="f3.0" speed="11.913521" pos="1524.659060" lane="e_0"/>
        <vehicle id="f3.1" speed="12.545628" pos="1503.014169" lane="e_0"/>
        <vehicle id="f3.2" speed="12.694437" pos="1481.516801" lane="e_0"/>
        <vehicle id="f3.3" speed="11.100218" pos="1323.571377" lane="e_0"/>
        <vehicle id="f3.4" speed="10.826093" pos="1302.701591" lane="e_0"/>
        <vehicle id="f3.5" speed="10.998740" pos="1282.292494" lane="e_0"/>
        <vehicle id="f3.6" speed="12.421825" pos="1262.083912" lane="e_0"/>
        <vehicle id="f3.7" speed="12.544878" pos="1240.096998" lane="e_0"/>
        <vehicle id="f3.8" speed="11.633865" pos="1153.702689" lane="e_0"/>
        <vehicle id="f3.9" speed="11.698244" pos="1070.631411" lane="e_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="f3.0" speed="12.625190" pos="1537.284250" lane="e_0"/>
        <vehicle id="f3.1" speed="11.675299" pos="1514.689468" lane="e_0"/>
        <vehicle id="f3.2" speed="12.009139" pos="1493.525940" lane="e_0"/>
        <vehicle id="f3.3" speed="11.433466" pos="1335.004843" lane="e_0"/>
        <vehicle id="f3.4" speed="11.025238" pos="1313.726829" lane="e_0"/>
        <vehicle id="f3.5" speed="10.604791" pos="1292.897285" lane="e_0"/>
        <vehicle id="f3.6" speed="10.521796" pos="1272.605709" lane="e_0"/>
        <vehicle id="f3.7" speed="12.833002" pos="1252.930000" lane="e_0"/>
        <vehicle id="f3.8" speed="11.083829" pos="1164.786517" lane="e_0"/>
        <vehicle id="f3.9" speed="11.558378" pos="1082.189789" lane="e_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="f3.0" speed="12.369444" pos="1549.653695" lane="e_0"/>
        <vehicle id="f3.1" speed="13.429146" pos="1528.118615" lane="e_0"/>
        <vehicle id="f3.2" speed="11.063107" pos="1504.589047" lane="e_0"/>
        <vehicle id="f3.3" speed="11.784104" pos="1346.788947" lane="e_0"/>
        <vehicle id="f3.4" speed="11.424134" pos="1325.150963" lane="e_0"/>
        <vehicle id="f3.5" speed="11.026113" pos="1303.923399" lane="e_0"/>
        <vehicle id="f3.6" speed="10.505748" pos="1283.111457" lane="e_0"/>
        <vehicle id="f3.7" speed="10.562850" pos="1263.492849" lane="e_0"/>
        <vehicle id="f3.8" speed="11.536665" pos="1176.323182" lane="e_0"/>
        <vehicle id="f3.9" speed="11.166944" pos="1093.356733" lane="e_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="f3.0" speed="13.053584" pos="1562.707279" lane="e_0"/>
        <vehicle id="f3.1" speed="11.748917" pos="1539.867531" lane="e_0"/>
        <vehicle id="f3.2" speed="12.718791" pos="1517.307839" lane="e_0"/>
        <vehicle id="f3.3" speed="11.787136" pos="1358.576083" lane="e_0"/>
        <vehicle id="f3.4" speed="11.856717" pos="1337.007680" lane="e_0"/>
        <vehicle id="f3.5" speed="11.523425" pos="1315.446823" lane="e_0"/>
        <vehicle id="f3.6" speed="11.201539" pos="1294.312996" lane="e_0"/>
        <vehicle id="f3.7" speed="10.024286" pos="1273.517135" lane="e_0"/>
        <vehicle id="f3.8" speed="11.074312" pos="1187.397495" lane="e_0"/>
        <vehicle id="f3.9" speed="11.220155" pos="1104.576888" lane="e_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="f3.0" speed="12.784540" pos="1575.491819" lane="e_0"/>
        <vehicle id="f3.1" speed="12.927766" pos="1552.795297" lane="e_0"/>
        <vehicle id="f3.2" speed="12.171492" pos="1529.479331" lane="e_0"/>
        <vehicle id="f3.3" speed="11.118795" pos="1369.694878" lane="e_0"/>
        <vehicle id="f3.4" speed="11.640290" pos="1348.647971" lane="e_0"/>
        <vehicle id="f3.5" speed="11.356720" pos="1326.803543" lane="e_0"/>
        <vehicle id="f3.6" speed="11.191145" pos="1305.504142" lane="e_0"/>
        <vehicle id="f3.7" speed="11.708118" pos="1285.225253" lane="e_0"/>
        <vehicle id="f3.8" speed="11.660774" pos="1199.058269" lane="e_0"/>
        <vehicle id="f3.9" speed="10.531097" pos="1115.107985" lane="e_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="f3.0" speed="12.077168" pos="1587.568987" lane="e_0"/>
        <vehicle id="f3.1" speed="12.926399" pos="1565.721696" lane="e_0"/>
        <vehicle id="f3.2" speed="12.793032" pos="1542.272363" lane="e_0"/>
        <vehicle id="f3.3" speed="11.904150" pos="1381.599028" lane="e_0"/>
        <vehicle id="f3.4" speed="11.841726" pos="1360.489696" lane="e_0"/>
        <vehicle id="f3.5" speed="11.944459" pos="1338.748003" lane="e_0"/>
        <vehicle id="f3.6" speed="12.110995" pos="1317.615136" lane="e_0"/>
        <vehicle id="f3.7" speed="10.446017" pos="1295.671270" lane="e_0"/>
        <vehicle id="f3.8" speed="11.450878" pos="1210.509146" lane="e_0"/>
        <vehicle id="f3.9" speed="11.095257" pos="1126.203242" lane="e_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="f3.0" speed="12.720250" pos="1600.289236" lane="e_0"/>
        <vehicle id="f3.1" speed="12.406165" pos="1578.127862" lane="e_0"/>
        <vehicle id="f3.2" speed="13.553413" pos="1555.825776" lane="e_0"/>
        <vehicle id="f3.3" speed="11.416447" pos="1393.015475" lane="e_0"/>
        <vehicle id="f3.4" speed="11.718666" pos="1372.208362" lane="e_0"/>
        <vehicle id="f3.5" speed="12.329192" pos="1351.077195" lane="e_0"/>
        <vehicle id="f3.6" speed="12.062896" pos="1329.678033" lane="e_0"/>
        <vehicle id="f3.7" speed="12.789663" pos="1308.460933" lane="e_0"/>
        <vehicle id="f3.8" speed="11.559483" pos="1222.068629" lane="e_0"/>
        <vehicle id="f3.9" speed="11.568117" pos="1137.771360" lane="e_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="f3.0" speed="12.573732" pos="1612.862968" lane="e_0"/>
        <vehicle id="f3.1" speed="13.200498" pos="1591.328360" lane="e_0"/>
        <vehicle id="f3.2" speed="12.444276" pos="1568.270052" lane="e_0"/>
        <vehicle id="f3.3" speed="12.042394" pos="1405.057870" lane="e_0"/>
        <vehicle id="f3.4" speed="11.525945" pos="1383.734307" lane="e_0"/>
        <vehicle id="f3.5" speed="12.175358" pos="1363.252553" lane="e_0"/>
        <vehicle id="f3.6" speed="11.945215" pos="1341.623247" lane="e_0"/>
        <vehicle id="f3.7" speed="11.780827" pos="1320.241760" lane="e_0"/>
        <vehicle id="f3.8" speed="12.023838" pos="1234.092466" lane="e_0"/>
        <vehicle id="f3.9" speed="11.499217" pos="1149.270577" lane="e_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="f3.0" speed="12.266435" pos="1625.129404" lane="e_0"/>
        <vehicle id="f3.1" speed="12.610990" pos="1603.939350" lane="e_0"/>
        <vehicle id="f3.2" speed="13.329417" pos="1581.599468" lane="e_0"/>
        <vehicle id="f3.3" speed="11.074043" pos="1416.131913" lane="e_0"/>
        <vehicle id="f3.4" speed="11.499171" pos="1395.233478" lane="e_0"/>
        <vehicle id="f3.5" speed="11.394731" pos="1374.647284" lane="e_0"/>
        <vehicle id="f3.6" speed="12.156533" pos="1353.779781" lane="e_0"/>
        <vehicle id="f3.7" speed="11.722480" pos="1331.964240" lane="e_0"/>
        <vehicle id="f3.8" speed="10.992882" pos="1245.085348" lane="e_0"/>
        <vehicle id="f3.9" speed="11.511645" pos="1160.782222" lane="e_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="f3.0" speed="12.389371" pos="1637.518775" lane="e_0"/>
        <vehicle id="f3.1" speed="12.490666" pos="1616.430016" lane="e_0"/>
        <vehicle id="f3.2" speed="13.062617" pos="1594.662085" lane="e_0"/>
        <vehicle id="f3.3" speed="12.186739" pos="1428.318651" lane="e_0"/>
        <vehicle id="f3.4" speed="10.780179" pos="1406.013657" lane="e_0"/>
        <vehicle id="f3.5" speed="11.808230" pos="1386.455514" lane="e_0"/>
        <vehicle id="f3.6" speed="11.603381" pos="1365.383162" lane="e_0"/>
        <vehicle id="f3.7" speed="12.513702" pos="1344.477942" lane="e_0"/>
        <vehicle id="f3.8" speed="11.806020" pos="1256.891368" lane="e_0"/>
        <vehicle id="f3.9" speed="11.505547" pos="1172.287769" lane="e_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="f3.0" speed="13.130541" pos="1650.649315" lane="e_0"/>
        <vehicle id="f3.1" speed="12.673520" pos="1629.103536" lane="e_0"/>
        <vehicle id="f3.2" speed="12.369424" pos="1607.031509" lane="e_0"/>
        <vehicle id="f3.3" speed="12.083041" pos="1440.401693" lane="e_0"/>
        <vehicle id="f3.4" speed="12.239617" pos="1418.253275" lane="e_0"/>
        <vehicle id="f3.5" speed="10.606821" pos="1397.062335" lane="e_0"/>
        <vehicle id="f3.6" speed="11.933148" pos="1377.316310" lane="e_0"/>
        <vehicle id="f3.7" speed="11.935427" pos="1356.413369" lane="e_0"/>
        <vehicle id="f3.8" speed="11.095443" pos="1267.986811" lane="e_0"/>
        <vehicle id="f3.9" speed="11.262110" pos="1183.549879" lane="e_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="f3.0" speed="13.004514" pos="1663.653830" lane="e_0"/>
        <vehicle id="f3.1" speed="12.780845" pos="1641.884381" lane="e_0"/>
        <vehicle id="f3.2" speed="12.876893" pos="1619.908402" lane="e_0"/>
        <vehicle id="f3.3" speed="11.342355" pos="1451.744048" lane="e_0"/>
        <vehicle id="f3.4" speed="12.516310" pos="1430.769585" lane="e_0"/>
        <vehicle id="f3.5" speed="12.671952" pos="1409.734288" lane="e_0"/>
        <vehicle id="f3.6" speed="11.032912" pos="1388.349222" lane="e_0"/>
        <vehicle id="f3.7" speed="11.383512" pos="1367.796881" lane="e_0"/>
        <vehicle id="f3.8" speed="11.632436" pos="1279.619247" lane="e_0"/>
        <vehicle id="f3.9" speed="10.919390" pos="1194.469270" lane="e_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="f3.0" speed="12.277767" pos="1675.931596" lane="e_0"/>
        <vehicle id="f3.1" speed="13.319539" pos="1655.203920" lane="e_0"/>
        <vehicle id="f3.2" speed="12.680402" pos="1632.588804" lane="e_0"/>
        <vehicle id="f3.3" speed="11.104216" pos="1462.848263" lane="e_0"/>
        <vehicle id="f3.4" speed="11.848653" pos="1442.618238" lane="e_0"/>
        <vehicle id="f3.5" speed="11.658505" pos="1421.392793" lane="e_0"/>
        <vehicle id="f3.6" speed="12.585518" pos="1400.934740" lane="e_0"/>
        <vehicle id="f3.7" speed="11.626320" pos="1379.423201" lane="e_0"/>
        <vehicle id="f3.8" speed="12.254551" pos="1291.873798" lane="e_0"/>
        <vehicle id="f3.9" speed="11.375720" pos="1205.844990" lane="e_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="f3.0" speed="12.043096" pos="1687.974692" lane="e_0"/>
        <vehicle id="f3.1" speed="11.546009" pos="1666.749928" lane="e_0"/>
        <vehicle id="f3.2" speed="13.703426" pos="1646.292230" lane="e_0"/>
        <vehicle id="f3.3" speed="11.267130" pos="1474.115394" lane="e_0"/>
        <vehicle id="f3.4" speed="10.869357" pos="1453.487595" lane="e_0"/>
        <vehicle id="f3.5" speed="12.234040" pos="1433.626833" lane="e_0"/>
        <vehicle id="f3.6" speed="10.809220" pos="1411.743960" lane="e_0"/>
        <vehicle id="f3.7" speed="12.788371" pos="1392.211572" lane="e_0"/>
        <vehicle id="f3.8" speed="11.560357" pos="1303.434155" lane="e_0"/>
        <vehicle id="f3.9" speed="11.254047" pos="1217.099037" lane="e_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="f3.0" speed="11.970633" pos="1699.945325" lane="e_0"/>
        <vehicle id="f3.1" speed="11.973438" pos="1678.723367" lane="e_0"/>
        <vehicle id="f3.2" speed="11.709287" pos="1658.001517" lane="e_0"/>
        <vehicle id="f3.3" speed="11.436137" pos="1485.551531" lane="e_0"/>
        <vehicle id="f3.4" speed="10.899078" pos="1464.386673" lane="e_0"/>
        <vehicle id="f3.5" speed="10.886572" pos="1444.513404" lane="e_0"/>
        <vehicle id="f3.6" speed="12.259338" pos="1424.003299" lane="e_0"/>
        <vehicle id="f3.7" speed="10.615315" pos="1402.826887" lane="e_0"/>
        <vehicle id="f3.8" speed="11.321254" pos="1314.755409" lane="e_0"/>
        <vehicle id="f3.9" speed="10.763949" pos="1227.862986" lane="e_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="f3.0" speed="13.090843" pos="1713.036168" lane="e_0"/>
        <vehicle id="f3.1" speed="12.506386" pos="1691.229753" lane="e_0"/>
        <vehicle id="f3.2" speed="12.197181" pos="1670.198698" lane="e_0"/>
        <vehicle id="f3.3" speed="11.911700" pos="1497.463231" lane="e_0"/>
        <vehicle id="f3.4" speed="12.005658" pos="1476.392331" lane="e_0"/>
        <vehicle id="f3.5" speed="10.462787" pos="1454.976191" lane="e_0"/>
        <vehicle id="f3.6" speed="10.700768" pos="1434.704066" lane="e_0"/>
        <vehicle id="f3.7" speed="11.567594" pos="1414.394481" lane="e_0"/>
        <vehicle id="f3.8" speed="11.160152" pos="1325.915561" lane="e_0"/>
        <vehicle id="f3.9" speed="11.070480" pos="1238.933466" lane="e_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="f3.0" speed="12.197386" pos="1725.233554" lane="e_0"/>
        <vehicle id="f3.1" speed="12.803953" pos="1704.033706" lane="e_0"/>
        <vehicle id="f3.2" speed="12.807995" pos="1683.006694" lane="e_0"/>
        <vehicle id="f3.3" speed="12.100544" pos="1509.563775" lane="e_0"/>
        <vehicle id="f3.4" speed="11.337054" pos="1487.729385" lane="e_0"/>
        <vehicle id="f3.5" speed="12.060516" pos="1467.036707" lane="e_0"/>
        <vehicle id="f3.6" speed="10.771842" pos="1445.475909" lane="e_0"/>
        <vehicle id="f3.7" speed="10.710971" pos="1425.105452" lane="e_0"/>
        <vehicle id="f3.8" speed="11.741612" pos="1337.657173" lane="e_0"/>
        <vehicle id="f3.9" speed="11.420449" pos="1250.353916" lane="e_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="f3.0" speed="13.035557" pos="1738.269111" lane="e_0"/>
        <vehicle id="f3.1" speed="12.347857" pos="1716.381563" lane="e_0"/>
        <vehicle id="f3.2" speed="12.086013" pos="1695.092706" lane="e_0"/>
        <vehicle id="f3.3" speed="11.749399" pos="1521.313173" lane="e_0"/>
        <vehicle id="f3.4" speed="12.607857" pos="1500.337242" lane="e_0"/>
        <vehicle id="f3.5" speed="11.929169" pos="1478.965876" lane="e_0"/>
        <vehicle id="f3.6" speed="11.993789" pos="1457.469698" lane="e_0"/>
        <vehicle id="f3.7" speed="11.052344" pos="1436.157796" lane="e_0"/>
        <vehicle id="f3.8" speed="11.165002" pos="1348.822175" lane="e_0"/>
        <vehicle id="f3.9" speed="11.460779" pos="1261.814694" lane="e_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="f3.0" speed="13.055921" pos="1751.325032" lane="e_0"/>
        <vehicle id="f3.1" speed="13.060141" pos="1729.441704" lane="e_0"/>
        <vehicle id="f3.2" speed="12.131921" pos="1707.224627" lane="e_0"/>
        <vehicle id="f3.3" speed="12.084177" pos="1533.397351" lane="e_0"/>
        <vehicle id="f3.4" speed="12.021395" pos="1512.358637" lane="e_0"/>
        <vehicle id="f3.5" speed="11.871008" pos="1490.836884" lane="e_0"/>
        <vehicle id="f3.6" speed="12.172034" pos="1469.641732" lane="e_0"/>
        <vehicle id="f3.7" speed="11.827823" pos="1447.985619" lane="e_0"/>
        <vehicle id="f3.8" speed="11.641764" pos="1360.463939" lane="e_0"/>
        <vehicle id="f3.9" speed="10.852828" pos="1272.667522" lane="e_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="f3.0" speed="12.710251" pos="1764.035284" lane="e_0"/>
        <vehicle id="f3.1" speed="12.472134" pos="1741.913838" lane="e_0"/>
        <vehicle id="f3.2" speed="12.740620" pos="1719.965247" lane="e_0"/>
        <vehicle id="f3.3" speed="11.591893" pos="1544.989244" lane="e_0"/>
        <vehicle id="f3.4" speed="11.945233" pos="1524.303870" lane="e_0"/>
        <vehicle id="f3.5" speed="12.574851" pos="1503.411735" lane="e_0"/>
        <vehicle id="f3.6" speed="11.719263" pos="1481.360995" lane="e_0"/>
        <vehicle id="f3.7" speed="12.134822" pos="1460.120441" lane="e_0"/>
        <vehicle id="f3.8" speed="11.300056" pos="1371.763995" lane="e_0"/>
        <vehicle id="f3.9" speed="10.972768" pos="1283.640290" lane="e_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="f3.0" speed="12.446822" pos="1776.482106" lane="e_0"/>
        <vehicle id="f3.1" speed="12.377911" pos="1754.291750" lane="e_0"/>
        <vehicle id="f3.2" speed="12.368124" pos="1732.333371" lane="e_0"/>
        <vehicle id="f3.3" speed="11.678711" pos="1556.667954" lane="e_0"/>
        <vehicle id="f3.4" speed="11.388924" pos="1535.692794" lane="e_0"/>
        <vehicle id="f3.5" speed="12.261345" pos="1515.673081" lane="e_0"/>
        <vehicle id="f3.6" speed="12.740743" pos="1494.101738" lane="e_0"/>
        <vehicle id="f3.7" speed="12.023785" pos="1472.144226" lane="e_0"/>
        <vehicle id="f3.8" speed="11.819244" pos="1383.583239" lane="e_0"/>
        <vehicle id="f3.9" speed="11.263654" pos="1294.903944" lane="e_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="f3.0" speed="12.002345" pos="1788.484451" lane="e_0"/>
        <vehicle id="f3.1" speed="12.354641" pos="1766.646391" lane="e_0"/>
        <vehicle id="f3.2" speed="12.281245" pos="1744.614616" lane="e_0"/>
        <vehicle id="f3.3" speed="11.497856" pos="1568.165811" lane="e_0"/>
        <vehicle id="f3.4" speed="11.959535" pos="1547.652329" lane="e_0"/>
        <vehicle id="f3.5" speed="11.302595" pos="1526.975675" lane="e_0"/>
        <vehicle id="f3.6" speed="12.216623" pos="1506.318361" lane="e_0"/>
        <vehicle id="f3.7" speed="12.030196" pos="1484.174422" lane="e_0"/>
        <vehicle id="f3.8" speed="11.828472" pos="1395.411711" lane="e_0"/>
        <vehicle id="f3.9" speed="10.948154" pos="1305.852098" lane="e_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="f3.0" speed="11.958088" pos="1800.442539" lane="e_0"/>
        <vehicle id="f3.1" speed="12.472189" pos="1779.118580" lane="e_0"/>
        <vehicle id="f3.2" speed="13.070224" pos="1757.684840" lane="e_0"/>
        <vehicle id="f3.3" speed="12.107551" pos="1580.273361" lane="e_0"/>
        <vehicle id="f3.4" speed="11.709799" pos="1559.362127" lane="e_0"/>
        <vehicle id="f3.5" speed="12.166191" pos="1539.141866" lane="e_0"/>
        <vehicle id="f3.6" speed="11.445537" pos="1517.763898" lane="e_0"/>
        <vehicle id="f3.7" speed="12.705649" pos="1496.880072" lane="e_0"/>
        <vehicle id="f3.8" speed="11.623772" pos="1407.035484" lane="e_0"/>
        <vehicle id="f3.9" speed="11.526775" pos="1317.378873" lane="e_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="f3.0" speed="12.065824" pos="1812.508363" lane="e_0"/>
        <vehicle id="f3.1" speed="12.337174" pos="1791.455754" lane="e_0"/>
        <vehicle id="f3.2" speed="12.844785" pos="1770.529625" lane="e_0"/>
        <vehicle id="f3.3" speed="11.869244" pos="1592.142606" lane="e_0"/>
        <vehicle id="f3.4" speed="11.494154" pos="1570.856282" lane="e_0"/>
        <vehicle id="f3.5" speed="11.820901" pos="1550.962767" lane="e_0"/>
        <vehicle id="f3.6" speed="12.664100" pos="1530.427998" lane="e_0"/>
        <vehicle id="f3.7" speed="10.925505" pos="1507.805577" lane="e_0"/>
        <vehicle id="f3.8" speed="11.162917" pos="1418.198400" lane="e_0"/>
        <vehicle id="f3.9" speed="11.631357" pos="1329.010230" lane="e_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="f3.0" speed="13.104761" pos="1825.613124" lane="e_0"/>
        <vehicle id="f3.1" speed="11.879221" pos="1803.334975" lane="e_0"/>
        <vehicle id="f3.2" speed="12.676110" pos="1783.205736" lane="e_0"/>
        <vehicle id="f3.3" speed="11.706352" pos="1603.848958" lane="e_0"/>
        <vehicle id="f3.4" speed="11.601888" pos="1582.458169" lane="e_0"/>
        <vehicle id="f3.5" speed="10.516516" pos="1561.479282" lane="e_0"/>
        <vehicle id="f3.6" speed="10.928758" pos="1541.356756" lane="e_0"/>
        <vehicle id="f3.7" speed="13.337557" pos="1521.143134" lane="e_0"/>
        <vehicle id="f3.8" speed="11.092332" pos="1429.290732" lane="e_0"/>
        <vehicle id="f3.9" speed="11.218449" pos="1340.228679" lane="e_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="f3.0" speed="12.423089" pos="1838.036213" lane="e_0"/>
        <vehicle id="f3.1" speed="12.361356" pos="1815.696331" lane="e_0"/>
        <vehicle id="f3.2" speed="10.936279" pos="1794.142015" lane="e_0"/>
        <vehicle id="f3.3" speed="11.114709" pos="1614.963667" lane="e_0"/>
        <vehicle id="f3.4" speed="12.427274" pos="1594.885444" lane="e_0"/>
        <vehicle id="f3.5" speed="11.165027" pos="1572.644309" lane="e_0"/>
        <vehicle id="f3.6" speed="9.950598" pos="1551.307355" lane="e_0"/>
        <vehicle id="f3.7" speed="11.188106" pos="1532.331239" lane="e_0"/>
        <vehicle id="f3.8" speed="11.619952" pos="1440.910684" lane="e_0"/>
        <vehicle id="f3.9" speed="11.513507" pos="1351.742186" lane="e_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="f3.0" speed="12.232122" pos="1850.268335" lane="e_0"/>
        <vehicle id="f3.1" speed="12.359117" pos="1828.055448" lane="e_0"/>
        <vehicle id="f3.2" speed="11.858223" pos="1806.000238" lane="e_0"/>
        <vehicle id="f3.3" speed="11.031679" pos="1625.995346" lane="e_0"/>
        <vehicle id="f3.4" speed="10.668219" pos="1605.553663" lane="e_0"/>
        <vehicle id="f3.5" speed="12.474436" pos="1585.118745" lane="e_0"/>
        <vehicle id="f3.6" speed="11.359789" pos="1562.667143" lane="e_0"/>
        <vehicle id="f3.7" speed="9.715674" pos="1542.046914" lane="e_0"/>
        <vehicle id="f3.8" speed="11.638320" pos="1452.549003" lane="e_0"/>
        <vehicle id="f3.9" speed="11.371688" pos="1363.113874" lane="e_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="f3.0" speed="12.081730" pos="1862.350065" lane="e_0"/>
        <vehicle id="f3.1" speed="12.058370" pos="1840.113818" lane="e_0"/>
        <vehicle id="f3.2" speed="12.824214" pos="1818.824452" lane="e_0"/>
        <vehicle id="f3.3" speed="11.996711" pos="1637.992057" lane="e_0"/>
        <vehicle id="f3.4" speed="10.409622" pos="1615.963284" lane="e_0"/>
        <vehicle id="f3.5" speed="11.002669" pos="1596.121414" lane="e_0"/>
        <vehicle id="f3.6" speed="12.375586" pos="1575.042729" lane="e_0"/>
        <vehicle id="f3.7" speed="11.393202" pos="1553.440115" lane="e_0"/>
        <vehicle id="f3.8" speed="11.998566" pos="1464.547569" lane="e_0"/>
        <vehicle id="f3.9" speed="11.075768" pos="1374.189642" lane="e_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="f3.0" speed="12.214766" pos="1874.564830" lane="e_0"/>
        <vehicle id="f3.1" speed="12.651103" pos="1852.764920" lane="e_0"/>
        <vehicle id="f3.2" speed="11.946243" pos="1830.770695" lane="e_0"/>
        <vehicle id="f3.3" speed="12.090580" pos="1650.082637" lane="e_0"/>
        <vehicle id="f3.4" speed="11.920999" pos="1627.884283" lane="e_0"/>
        <vehicle id="f3.5" speed="10.259565" pos="1606.380979" lane="e_0"/>
        <vehicle id="f3.6" speed="10.862894" pos="1585.905624" lane="e_0"/>
        <vehicle id="f3.7" speed="12.575709" pos="1566.015824" lane="e_0"/>
        <vehicle id="f3.8" speed="12.144448" pos="1476.692017" lane="e_0"/>
        <vehicle id="f3.9" speed="10.980051" pos="1385.169693" lane="e_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="f3.0" speed="12.513952" pos="1887.078782" lane="e_0"/>
        <vehicle id="f3.1" speed="12.708809" pos="1865.473729" lane="e_0"/>
        <vehicle id="f3.2" speed="12.053525" pos="1842.824220" lane="e_0"/>
        <vehicle id="f3.3" speed="11.614386" pos="1661.697023" lane="e_0"/>
        <vehicle id="f3.4" speed="12.517533" pos="1640.401817" lane="e_0"/>
        <vehicle id="f3.5" speed="11.922401" pos="1618.303380" lane="e_0"/>
        <vehicle id="f3.6" speed="10.392447" pos="1596.298071" lane="e_0"/>
        <vehicle id="f3.7" speed="11.304158" pos="1577.319983" lane="e_0"/>
        <vehicle id="f3.8" speed="11.777925" pos="1488.469942" lane="e_0"/>
        <vehicle id="f3.9" speed="11.298075" pos="1396.467768" lane="e_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="f3.0" speed="12.581339" pos="1899.660121" lane="e_0"/>
        <vehicle id="f3.1" speed="12.869246" pos="1878.342976" lane="e_0"/>
        <vehicle id="f3.2" speed="12.803348" pos="1855.627568" lane="e_0"/>
        <vehicle id="f3.3" speed="12.157481" pos="1673.854503" lane="e_0"/>
        <vehicle id="f3.4" speed="11.627394" pos="1652.029211" lane="e_0"/>
        <vehicle id="f3.5" speed="11.923886" pos="1630.227266" lane="e_0"/>
        <vehicle id="f3.6" speed="12.520788" pos="1608.818859" lane="e_0"/>
        <vehicle id="f3.7" speed="10.334934" pos="1587.654917" lane="e_0"/>
        <vehicle id="f3.8" speed="11.367982" pos="1499.837924" lane="e_0"/>
        <vehicle id="f3.9" speed="10.682824" pos="1407.150592" lane="e_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="f3.0" speed="13.057658" pos="1912.717779" lane="e_0"/>
        <vehicle id="f3.1" speed="12.661908" pos="1891.004884" lane="e_0"/>
        <vehicle id="f3.2" speed="13.432753" pos="1869.060321" lane="e_0"/>
        <vehicle id="f3.3" speed="11.353914" pos="1685.208418" lane="e_0"/>
        <vehicle id="f3.4" speed="12.876227" pos="1664.905438" lane="e_0"/>
        <vehicle id="f3.5" speed="11.530281" pos="1641.757548" lane="e_0"/>
        <vehicle id="f3.6" speed="12.433355" pos="1621.252213" lane="e_0"/>
        <vehicle id="f3.7" speed="12.127175" pos="1599.782092" lane="e_0"/>
        <vehicle id="f3.8" speed="11.642809" pos="1511.480733" lane="e_0"/>
        <vehicle id="f3.9" speed="11.122612" pos="1418.273204" lane="e_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="f3.0" speed="12.383955" pos="1925.101734" lane="e_0"/>
        <vehicle id="f3.1" speed="12.907011" pos="1903.911895" lane="e_0"/>
        <vehicle id="f3.2" speed="12.223217" pos="1881.283537" lane="e_0"/>
        <vehicle id="f3.3" speed="11.786339" pos="1696.994757" lane="e_0"/>
        <vehicle id="f3.4" speed="11.697894" pos="1676.603332" lane="e_0"/>
        <vehicle id="f3.5" speed="12.516448" pos="1654.273996" lane="e_0"/>
        <vehicle id="f3.6" speed="10.915687" pos="1632.167900" lane="e_0"/>
        <vehicle id="f3.7" speed="11.865472" pos="1611.647564" lane="e_0"/>
        <vehicle id="f3.8" speed="11.288158" pos="1522.768891" lane="e_0"/>
        <vehicle id="f3.9" speed="10.481126" pos="1428.754330" lane="e_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="f3.0" speed="12.640813" pos="1937.742547" lane="e_0"/>
        <vehicle id="f3.1" speed="12.657330" pos="1916.569224" lane="e_0"/>
        <vehicle id="f3.2" speed="12.397525" pos="1893.681063" lane="e_0"/>
        <vehicle id="f3.3" speed="11.289740" pos="1708.284497" lane="e_0"/>
        <vehicle id="f3.4" speed="10.866160" pos="1687.469491" lane="e_0"/>
        <vehicle id="f3.5" speed="11.521532" pos="1665.795528" lane="e_0"/>
        <vehicle id="f3.6" speed="12.946162" pos="1645.114062" lane="e_0"/>
        <vehicle id="f3.7" speed="11.381300" pos="1623.028864" lane="e_0"/>
        <vehicle id="f3.8" speed="11.764928" pos="1534.533819" lane="e_0"/>
        <vehicle id="f3.9" speed="11.649216" pos="1440.403546" lane="e_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="f3.0" speed="11.967503" pos="1949.710050" lane="e_0"/>
        <vehicle id="f3.1" speed="12.021193" pos="1928.590417" lane="e_0"/>
        <vehicle id="f3.2" speed="12.612380" pos="1906.293442" lane="e_0"/>
        <vehicle id="f3.3" speed="11.493053" pos="1719.777550" lane="e_0"/>
        <vehicle id="f3.4" speed="11.901972" pos="1699.371464" lane="e_0"/>
        <vehicle id="f3.5" speed="10.874050" pos="1676.669578" lane="e_0"/>
        <vehicle id="f3.6" speed="11.058541" pos="1656.172603" lane="e_0"/>
        <vehicle id="f3.7" speed="13.310470" pos="1636.339334" lane="e_0"/>
        <vehicle id="f3.8" speed="11.181602" pos="1545.715421" lane="e_0"/>
        <vehicle id="f3.9" speed="10.701813" pos="1451.105360" lane="e_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="f3.0" speed="12.196234" pos="1961.906284" lane="e_0"/>
        <vehicle id="f3.1" speed="12.255764" pos="1940.846181" lane="e_0"/>
        <vehicle id="f3.2" speed="11.906722" pos="1918.200164" lane="e_0"/>
        <vehicle id="f3.3" speed="12.027115" pos="1731.804666" lane="e_0"/>
        <vehicle id="f3.4" speed="10.891058" pos="1710.262522" lane="e_0"/>
        <vehicle id="f3.5" speed="12.788065" pos="1689.457643" lane="e_0"/>
        <vehicle id="f3.6" speed="11.339032" pos="1667.511635" lane="e_0"/>
        <vehicle id="f3.7" speed="10.424170" pos="1646.763504" lane="e_0"/>
        <vehicle id="f3.8" speed="11.951526" pos="1557.666947" lane="e_0"/>
        <vehicle id="f3.9" speed="10.870905" pos="1461.976264" lane="e_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="f3.0" speed="12.348001" pos="1974.254285" lane="e_0"/>
        <vehicle id="f3.1" speed="11.970539" pos="1952.816720" lane="e_0"/>
        <vehicle id="f3.2" speed="12.038622" pos="1930.238786" lane="e_0"/>
        <vehicle id="f3.3" speed="11.773388" pos="1743.578054" lane="e_0"/>
        <vehicle id="f3.4" speed="12.287402" pos="1722.549925" lane="e_0"/>
        <vehicle id="f3.5" speed="10.554971" pos="1700.012614" lane="e_0"/>
        <vehicle id="f3.6" speed="12.575580" pos="1680.087215" lane="e_0"/>
        <vehicle id="f3.7" speed="11.464886" pos="1658.228390" lane="e_0"/>
        <vehicle id="f3.8" speed="11.370048" pos="1569.036995" lane="e_0"/>
        <vehicle id="f3.9" speed="10.674082" pos="1472.650346" lane="e_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="f3.0" speed="12.584354" pos="1986.838639" lane="e_0"/>
        <vehicle id="f3.1" speed="12.306647" pos="1965.123367" lane="e_0"/>
        <vehicle id="f3.2" speed="12.078087" pos="1942.316873" lane="e_0"/>
        <vehicle id="f3.3" speed="11.749840" pos="1755.327894" lane="e_0"/>
        <vehicle id="f3.4" speed="11.188401" pos="1733.738326" lane="e_0"/>
        <vehicle id="f3.5" speed="12.553488" pos="1712.566102" lane="e_0"/>
        <vehicle id="f3.6" speed="10.366782" pos="1690.453997" lane="e_0"/>
        <vehicle id="f3.7" speed="12.777871" pos="1671.006261" lane="e_0"/>
        <vehicle id="f3.8" speed="11.556210" pos="1580.593205" lane="e_0"/>
        <vehicle id="f3.9" speed="10.763769" pos="1483.414115" lane="e_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="f3.0" speed="12.601519" pos="1999.440158" lane="e_0"/>
        <vehicle id="f3.1" speed="12.474123" pos="1977.597490" lane="e_0"/>
        <vehicle id="f3.2" speed="12.555530" pos="1954.872404" lane="e_0"/>
        <vehicle id="f3.3" speed="11.937991" pos="1767.265886" lane="e_0"/>
        <vehicle id="f3.4" speed="12.067445" pos="1745.805771" lane="e_0"/>
        <vehicle id="f3.5" speed="10.846562" pos="1723.412663" lane="e_0"/>
        <vehicle id="f3.6" speed="12.457855" pos="1702.911852" lane="e_0"/>
        <vehicle id="f3.7" speed="10.394375" pos="1681.400636" lane="e_0"/>
        <vehicle id="f3.8" speed="11.566510" pos="1592.159715" lane="e_0"/>
        <vehicle id="f3.9" speed="11.029042" pos="1494.443157" lane="e_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="f3.0" speed="13.085282" pos="2012.525440" lane="e_0"/>
        <vehicle id="f3.1" speed="12.003155" pos="1989.600645" lane="e_0"/>
        <vehicle id="f3.2" speed="13.093045" pos="1967.965448" lane="e_0"/>
        <vehicle id="f3.3" speed="11.428359" pos="1778.694244" lane="e_0"/>
        <vehicle id="f3.4" speed="11.905995" pos="1757.711766" lane="e_0"/>
        <vehicle id="f3.5" speed="12.857032" pos="1736.269695" lane="e_0"/>
        <vehicle id="f3.6" speed="11.003325" pos="1713.915177" lane="e_0"/>
        <vehicle id="f3.7" speed="11.753527" pos="1693.154163" lane="e_0"/>
        <vehicle id="f3.8" speed="11.825264" pos="1603.984980" lane="e_0"/>
        <vehicle id="f3.9" speed="10.919641" pos="1505.362798" lane="e_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="f3.0" speed="12.222173" pos="2024.747613" lane="e_0"/>
        <vehicle id="f3.1" speed="13.338213" pos="2002.938858" lane="e_0"/>
        <vehicle id="f3.2" speed="11.811669" pos="1979.777117" lane="e_0"/>
        <vehicle id="f3.3" speed="12.058814" pos="1790.753059" lane="e_0"/>
        <vehicle id="f3.4" speed="11.895982" pos="1769.607748" lane="e_0"/>
        <vehicle id="f3.5" speed="11.552121" pos="1747.821816" lane="e_0"/>
        <vehicle id="f3.6" speed="12.374678" pos="1726.289855" lane="e_0"/>
        <vehicle id="f3.7" speed="10.949460" pos="1704.103623" lane="e_0"/>
        <vehicle id="f3.8" speed="11.613874" pos="1615.598854" lane="e_0"/>
        <vehicle id="f3.9" speed="11.042162" pos="1516.404959" lane="e_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="f3.0" speed="12.207988" pos="2036.955601" lane="e_0"/>
        <vehicle id="f3.1" speed="11.755307" pos="2014.694164" lane="e_0"/>
        <vehicle id="f3.2" speed="13.214195" pos="1992.991313" lane="e_0"/>
        <vehicle id="f3.3" speed="11.214692" pos="1801.967750" lane="e_0"/>
        <vehicle id="f3.4" speed="11.290313" pos="1780.898061" lane="e_0"/>
        <vehicle id="f3.5" speed="12.495121" pos="1760.316937" lane="e_0"/>
        <vehicle id="f3.6" speed="11.400277" pos="1737.690132" lane="e_0"/>
        <vehicle id="f3.7" speed="12.739624" pos="1716.843247" lane="e_0"/>
        <vehicle id="f3.8" speed="11.338850" pos="1626.937704" lane="e_0"/>
        <vehicle id="f3.9" speed="11.412625" pos="1527.817584" lane="e_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="f3.0" speed="12.159743" pos="2049.115344" lane="e_0"/>
        <vehicle id="f3.1" speed="12.091674" pos="2026.785838" lane="e_0"/>
        <vehicle id="f3.2" speed="12.384755" pos="2005.376068" lane="e_0"/>
        <vehicle id="f3.3" speed="12.196276" pos="1814.164026" lane="e_0"/>
        <vehicle id="f3.4" speed="11.733450" pos="1792.631510" lane="e_0"/>
        <vehicle id="f3.5" speed="11.146060" pos="1771.462997" lane="e_0"/>
        <vehicle id="f3.6" speed="12.443733" pos="1750.133864" lane="e_0"/>
        <vehicle id="f3.7" speed="11.057617" pos="1727.900863" lane="e_0"/>
        <vehicle id="f3.8" speed="11.615749" pos="1638.553453" lane="e_0"/>
        <vehicle id="f3.9" speed="10.595866" pos="1538.413450" lane="e_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="f3.0" speed="12.190861" pos="2061.306206" lane="e_0"/>
        <vehicle id="f3.1" speed="12.604625" pos="2039.390463" lane="e_0"/>
        <vehicle id="f3.2" speed="12.563582" pos="2017.939650" lane="e_0"/>
        <vehicle id="f3.3" speed="11.172234" pos="1825.336260" lane="e_0"/>
        <vehicle id="f3.4" speed="12.110597" pos="1804.742107" lane="e_0"/>
        <vehicle id="f3.5" speed="12.234316" pos="1783.697313" lane="e_0"/>
        <vehicle id="f3.6" speed="11.547616" pos="1761.681480" lane="e_0"/>
        <vehicle id="f3.7" speed="12.106101" pos="1740.006964" lane="e_0"/>
        <vehicle id="f3.8" speed="11.663825" pos="1650.217278" lane="e_0"/>
        <vehicle id="f3.9" speed="11.569926" pos="1549.983376" lane="e_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="f3.0" speed="12.386742" pos="2073.692947" lane="e_0"/>
        <vehicle id="f3.1" speed="12.415681" pos="2051.806144" lane="e_0"/>
        <vehicle id="f3.2" speed="12.400046" pos="2030.339696" lane="e_0"/>
        <vehicle id="f3.3" speed="11.203384" pos="1836.539644" lane="e_0"/>
        <vehicle id="f3.4" speed="11.110721" pos="1815.852828" lane="e_0"/>
        <vehicle id="f3.5" speed="12.393436" pos="1796.090750" lane="e_0"/>
        <vehicle id="f3.6" speed="12.362224" pos="1774.043704" lane="e_0"/>
        <vehicle id="f3.7" speed="12.124889" pos="1752.131853" lane="e_0"/>
        <vehicle id="f3.8" speed="11.726283" pos="1661.943561" lane="e_0"/>
        <vehicle id="f3.9" speed="10.796733" pos="1560.780109" lane="e_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="f3.0" speed="12.168440" pos="2085.861388" lane="e_0"/>
        <vehicle id="f3.1" speed="12.117048" pos="2063.923192" lane="e_0"/>
        <vehicle id="f3.2" speed="12.916406" pos="2043.256102" lane="e_0"/>
        <vehicle id="f3.3" speed="11.406376" pos="1847.946020" lane="e_0"/>
        <vehicle id="f3.4" speed="11.086219" pos="1826.939047" lane="e_0"/>
        <vehicle id="f3.5" speed="10.592041" pos="1806.682790" lane="e_0"/>
        <vehicle id="f3.6" speed="12.375812" pos="1786.419516" lane="e_0"/>
        <vehicle id="f3.7" speed="12.339558" pos="1764.471411" lane="e_0"/>
        <vehicle id="f3.8" speed="11.326892" pos="1673.270454" lane="e_0"/>
        <vehicle id="f3.9" speed="11.408322" pos="1572.188431" lane="e_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="f3.0" speed="12.393149" pos="2098.254537" lane="e_0"/>
        <vehicle id="f3.1" speed="12.475287" pos="2076.398480" lane="e_0"/>
        <vehicle id="f3.2" speed="11.391890" pos="2054.647993" lane="e_0"/>
        <vehicle id="f3.3" speed="12.003791" pos="1859.949811" lane="e_0"/>
        <vehicle id="f3.4" speed="10.859444" pos="1837.798491" lane="e_0"/>
        <vehicle id="f3.5" speed="10.461579" pos="1817.144370" lane="e_0"/>
        <vehicle id="f3.6" speed="10.870170" pos="1797.289686" lane="e_0"/>
        <vehicle id="f3.7" speed="12.307834" pos="1776.779245" lane="e_0"/>
        <vehicle id="f3.8" speed="11.962369" pos="1685.232822" lane="e_0"/>
        <vehicle id="f3.9" speed="11.214554" pos="1583.402985" lane="e_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="f3.0" speed="12.621211" pos="2110.875748" lane="e_0"/>
        <vehicle id="f3.1" speed="12.446511" pos="2088.844990" lane="e_0"/>
        <vehicle id="f3.2" speed="12.692379" pos="2067.340371" lane="e_0"/>
        <vehicle id="f3.3" speed="11.008400" pos="1870.958210" lane="e_0"/>
        <vehicle id="f3.4" speed="12.086532" pos="1849.885023" lane="e_0"/>
        <vehicle id="f3.5" speed="11.424647" pos="1828.569016" lane="e_0"/>
        <vehicle id="f3.6" speed="9.906872" pos="1807.196559" lane="e_0"/>
        <vehicle id="f3.7" speed="10.821162" pos="1787.600407" lane="e_0"/>
        <vehicle id="f3.8" speed="12.077074" pos="1697.309896" lane="e_0"/>
        <vehicle id="f3.9" speed="11.078006" pos="1594.480991" lane="e_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="f3.0" speed="13.040854" pos="2123.916602" lane="e_0"/>
        <vehicle id="f3.1" speed="12.462503" pos="2101.307493" lane="e_0"/>
        <vehicle id="f3.2" speed="12.632727" pos="2079.973098" lane="e_0"/>
        <vehicle id="f3.3" speed="12.216325" pos="1883.174535" lane="e_0"/>
        <vehicle id="f3.4" speed="10.919071" pos="1860.804094" lane="e_0"/>
        <vehicle id="f3.5" speed="11.528929" pos="1840.097945" lane="e_0"/>
        <vehicle id="f3.6" speed="11.469399" pos="1818.665957" lane="e_0"/>
        <vehicle id="f3.7" speed="9.424545" pos="1797.024952" lane="e_0"/>
        <vehicle id="f3.8" speed="12.125049" pos="1709.434945" lane="e_0"/>
        <vehicle id="f3.9" speed="11.000988" pos="1605.481979" lane="e_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="f3.0" speed="11.977511" pos="2135.894113" lane="e_0"/>
        <vehicle id="f3.1" speed="12.766808" pos="2114.074301" lane="e_0"/>
        <vehicle id="f3.2" speed="11.892357" pos="2091.865455" lane="e_0"/>
        <vehicle id="f3.3" speed="11.040619" pos="1894.215154" lane="e_0"/>
        <vehicle id="f3.4" speed="12.904439" pos="1873.708533" lane="e_0"/>
        <vehicle id="f3.5" speed="10.761687" pos="1850.859632" lane="e_0"/>
        <vehicle id="f3.6" speed="11.482838" pos="1830.148795" lane="e_0"/>
        <vehicle id="f3.7" speed="11.826244" pos="1808.851196" lane="e_0"/>
        <vehicle id="f3.8" speed="11.255304" pos="1720.690249" lane="e_0"/>
        <vehicle id="f3.9" speed="10.986486" pos="1616.468465" lane="e_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="f3.0" speed="12.685121" pos="2148.579234" lane="e_0"/>
        <vehicle id="f3.1" speed="11.969215" pos="2126.043516" lane="e_0"/>
        <vehicle id="f3.2" speed="13.324223" pos="2105.189678" lane="e_0"/>
        <vehicle id="f3.3" speed="11.688498" pos="1905.903652" lane="e_0"/>
        <vehicle id="f3.4" speed="11.595102" pos="1885.303635" lane="e_0"/>
        <vehicle id="f3.5" speed="12.404309" pos="1863.263942" lane="e_0"/>
        <vehicle id="f3.6" speed="11.442216" pos="1841.591011" lane="e_0"/>
        <vehicle id="f3.7" speed="11.039415" pos="1819.890611" lane="e_0"/>
        <vehicle id="f3.8" speed="11.165353" pos="1731.855603" lane="e_0"/>
        <vehicle id="f3.9" speed="10.532422" pos="1627.000887" lane="e_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="f3.0" speed="11.987995" pos="2160.567229" lane="e_0"/>
        <vehicle id="f3.1" speed="12.882229" pos="2138.925745" lane="e_0"/>
        <vehicle id="f3.2" speed="12.270769" pos="2117.460447" lane="e_0"/>
        <vehicle id="f3.3" speed="12.092659" pos="1917.996311" lane="e_0"/>
        <vehicle id="f3.4" speed="11.851993" pos="1897.155628" lane="e_0"/>
        <vehicle id="f3.5" speed="11.296006" pos="1874.559947" lane="e_0"/>
        <vehicle id="f3.6" speed="12.778340" pos="1854.369351" lane="e_0"/>
        <vehicle id="f3.7" speed="11.270710" pos="1831.161321" lane="e_0"/>
        <vehicle id="f3.8" speed="12.015708" pos="1743.871310" lane="e_0"/>
        <vehicle id="f3.9" speed="11.573600" pos="1638.574486" lane="e_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="f3.0" speed="12.083149" pos="2172.650378" lane="e_0"/>
        <vehicle id="f3.1" speed="11.508397" pos="2150.434142" lane="e_0"/>
        <vehicle id="f3.2" speed="12.811128" pos="2130.271575" lane="e_0"/>
        <vehicle id="f3.3" speed="11.109003" pos="1929.105313" lane="e_0"/>
        <vehicle id="f3.4" speed="12.103456" pos="1909.259084" lane="e_0"/>
        <vehicle id="f3.5" speed="12.258400" pos="1886.818347" lane="e_0"/>
        <vehicle id="f3.6" speed="11.464922" pos="1865.834273" lane="e_0"/>
        <vehicle id="f3.7" speed="12.922269" pos="1844.083590" lane="e_0"/>
        <vehicle id="f3.8" speed="11.467662" pos="1755.338973" lane="e_0"/>
        <vehicle id="f3.9" speed="11.216957" pos="1649.791444" lane="e_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="f3.0" speed="12.678790" pos="2185.329167" lane="e_0"/>
        <vehicle id="f3.1" speed="12.889321" pos="2163.323463" lane="e_0"/>
        <vehicle id="f3.2" speed="10.925262" pos="2141.196837" lane="e_0"/>
        <vehicle id="f3.3" speed="11.804112" pos="1940.909425" lane="e_0"/>
        <vehicle id="f3.4" speed="11.253825" pos="1920.512908" lane="e_0"/>
        <vehicle id="f3.5" speed="12.005173" pos="1898.823520" lane="e_0"/>
        <vehicle id="f3.6" speed="11.642498" pos="1877.476770" lane="e_0"/>
        <vehicle id="f3.7" speed="12.387154" pos="1856.470744" lane="e_0"/>
        <vehicle id="f3.8" speed="11.473087" pos="1766.812060" lane="e_0"/>
        <vehicle id="f3.9" speed="11.302112" pos="1661.093556" lane="e_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="f3.0" speed="13.023340" pos="2198.352507" lane="e_0"/>
        <vehicle id="f3.1" speed="12.769809" pos="2176.093272" lane="e_0"/>
        <vehicle id="f3.2" speed="12.929233" pos="2154.126071" lane="e_0"/>
        <vehicle id="f3.3" speed="11.541254" pos="1952.450679" lane="e_0"/>
        <vehicle id="f3.4" speed="11.045340" pos="1931.558248" lane="e_0"/>
        <vehicle id="f3.5" speed="11.036200" pos="1909.859720" lane="e_0"/>
        <vehicle id="f3.6" speed="11.418850" pos="1888.895621" lane="e_0"/>
        <vehicle id="f3.7" speed="11.813091" pos="1868.283835" lane="e_0"/>
        <vehicle id="f3.8" speed="11.652515" pos="1778.464575" lane="e_0"/>
        <vehicle id="f3.9" speed="11.284622" pos="1672.378177" lane="e_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="f3.0" speed="12.546799" pos="2210.899306" lane="e_0"/>
        <vehicle id="f3.1" speed="12.617477" pos="2188.710749" lane="e_0"/>
        <vehicle id="f3.2" speed="12.141282" pos="2166.267352" lane="e_0"/>
        <vehicle id="f3.3" speed="11.651985" pos="1964.102663" lane="e_0"/>
        <vehicle id="f3.4" speed="11.394791" pos="1942.953039" lane="e_0"/>
        <vehicle id="f3.5" speed="11.804083" pos="1921.663803" lane="e_0"/>
        <vehicle id="f3.6" speed="11.802466" pos="1900.698087" lane="e_0"/>
        <vehicle id="f3.7" speed="11.394658" pos="1879.678492" lane="e_0"/>
        <vehicle id="f3.8" speed="11.071351" pos="1789.535925" lane="e_0"/>
        <vehicle id="f3.9" speed="11.552547" pos="1683.930724" lane="e_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="f3.0" speed="12.849193" pos="2223.748499" lane="e_0"/>
        <vehicle id="f3.1" speed="13.031082" pos="2201.741831" lane="e_0"/>
        <vehicle id="f3.2" speed="12.641529" pos="2178.908881" lane="e_0"/>
        <vehicle id="f3.3" speed="11.591990" pos="1975.694653" lane="e_0"/>
        <vehicle id="f3.4" speed="12.102364" pos="1955.055403" lane="e_0"/>
        <vehicle id="f3.5" speed="11.648003" pos="1933.311806" lane="e_0"/>
        <vehicle id="f3.6" speed="12.313584" pos="1913.011671" lane="e_0"/>
        <vehicle id="f3.7" speed="11.185209" pos="1890.863701" lane="e_0"/>
        <vehicle id="f3.8" speed="11.853010" pos="1801.388935" lane="e_0"/>
        <vehicle id="f3.9" speed="11.264549" pos="1695.195273" lane="e_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="f3.0" speed="12.157243" pos="2235.905741" lane="e_0"/>
        <vehicle id="f3.1" speed="12.646586" pos="2214.388417" lane="e_0"/>
        <vehicle id="f3.2" speed="13.362665" pos="2192.271546" lane="e_0"/>
        <vehicle id="f3.3" speed="11.417924" pos="1987.112578" lane="e_0"/>
        <vehicle id="f3.4" speed="11.821284" pos="1966.876686" lane="e_0"/>
        <vehicle id="f3.5" speed="12.798752" pos="1946.110558" lane="e_0"/>
        <vehicle id="f3.6" speed="11.755228" pos="1924.766899" lane="e_0"/>
        <vehicle id="f3.7" speed="12.228781" pos="1903.092482" lane="e_0"/>
        <vehicle id="f3.8" speed="11.588199" pos="1812.977134" lane="e_0"/>
        <vehicle id="f3.9" speed="11.504214" pos="1706.699488" lane="e_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="f3.0" speed="11.903683" pos="2247.809424" lane="e_0"/>
        <vehicle id="f3.1" speed="11.527545" pos="2225.915962" lane="e_0"/>
        <vehicle id="f3.2" speed="12.706329" pos="2204.977875" lane="e_0"/>
        <vehicle id="f3.3" speed="12.046606" pos="1999.159184" lane="e_0"/>
        <vehicle id="f3.4" speed="11.132416" pos="1978.009103" lane="e_0"/>
        <vehicle id="f3.5" speed="11.763554" pos="1957.874112" lane="e_0"/>
        <vehicle id="f3.6" speed="12.027899" pos="1936.794799" lane="e_0"/>
        <vehicle id="f3.7" speed="12.450337" pos="1915.542819" lane="e_0"/>
        <vehicle id="f3.8" speed="11.562334" pos="1824.539469" lane="e_0"/>
        <vehicle id="f3.9" speed="10.439724" pos="1717.139212" lane="e_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="f3.0" speed="12.932085" pos="2260.741510" lane="e_0"/>
        <vehicle id="f3.1" speed="12.080423" pos="2237.996385" lane="e_0"/>
        <vehicle id="f3.2" speed="11.774584" pos="2216.752459" lane="e_0"/>
        <vehicle id="f3.3" speed="11.465867" pos="2010.625052" lane="e_0"/>
        <vehicle id="f3.4" speed="12.177847" pos="1990.186950" lane="e_0"/>
        <vehicle id="f3.5" speed="11.545742" pos="1969.419854" lane="e_0"/>
        <vehicle id="f3.6" speed="11.851960" pos="1948.646759" lane="e_0"/>
        <vehicle id="f3.7" speed="11.627311" pos="1927.170130" lane="e_0"/>
        <vehicle id="f3.8" speed="11.703099" pos="1836.242568" lane="e_0"/>
        <vehicle id="f3.9" speed="11.462784" pos="1728.601996" lane="e_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="f3.0" speed="12.132170" pos="2272.873680" lane="e_0"/>
        <vehicle id="f3.1" speed="12.484603" pos="2250.480988" lane="e_0"/>
        <vehicle id="f3.2" speed="12.180387" pos="2228.932846" lane="e_0"/>
        <vehicle id="f3.3" speed="11.973186" pos="2022.598238" lane="e_0"/>
        <vehicle id="f3.4" speed="11.347578" pos="2001.534527" lane="e_0"/>
        <vehicle id="f3.5" speed="12.292702" pos="1981.712556" lane="e_0"/>
        <vehicle id="f3.6" speed="11.308724" pos="1959.955483" lane="e_0"/>
        <vehicle id="f3.7" speed="12.512335" pos="1939.682465" lane="e_0"/>
        <vehicle id="f3.8" speed="11.766881" pos="1848.009449" lane="e_0"/>
        <vehicle id="f3.9" speed="11.121974" pos="1739.723970" lane="e_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="f3.0" speed="12.084353" pos="2284.958033" lane="e_0"/>
        <vehicle id="f3.1" speed="12.317717" pos="2262.798705" lane="e_0"/>
        <vehicle id="f3.2" speed="12.241760" pos="2241.174606" lane="e_0"/>
        <vehicle id="f3.3" speed="12.154447" pos="2034.752685" lane="e_0"/>
        <vehicle id="f3.4" speed="12.120770" pos="2013.655297" lane="e_0"/>
        <vehicle id="f3.5" speed="10.663856" pos="1992.376412" lane="e_0"/>
        <vehicle id="f3.6" speed="12.018882" pos="1971.974365" lane="e_0"/>
        <vehicle id="f3.7" speed="11.207213" pos="1950.889678" lane="e_0"/>
        <vehicle id="f3.8" speed="11.571983" pos="1859.581432" lane="e_0"/>
        <vehicle id="f3.9" speed="11.053954" pos="1750.777923" lane="e_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="f3.0" speed="12.477094" pos="2297.435127" lane="e_0"/>
        <vehicle id="f3.1" speed="12.369353" pos="2275.168058" lane="e_0"/>
        <vehicle id="f3.2" speed="12.294097" pos="2253.468703" lane="e_0"/>
        <vehicle id="f3.3" speed="11.718876" pos="2046.471561" lane="e_0"/>
        <vehicle id="f3.4" speed="11.988978" pos="2025.644275" lane="e_0"/>
        <vehicle id="f3.5" speed="11.945609" pos="2004.322021" lane="e_0"/>
        <vehicle id="f3.6" speed="10.414623" pos="1982.388989" lane="e_0"/>
        <vehicle id="f3.7" speed="12.338672" pos="1963.228350" lane="e_0"/>
        <vehicle id="f3.8" speed="12.124049" pos="1871.705481" lane="e_0"/>
        <vehicle id="f3.9" speed="11.499154" pos="1762.277078" lane="e_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="f3.0" speed="12.737215" pos="2310.172342" lane="e_0"/>
        <vehicle id="f3.1" speed="12.119765" pos="2287.287823" lane="e_0"/>
        <vehicle id="f3.2" speed="12.880866" pos="2266.349569" lane="e_0"/>
        <vehicle id="f3.3" speed="11.009918" pos="2057.481479" lane="e_0"/>
        <vehicle id="f3.4" speed="11.275459" pos="2036.919734" lane="e_0"/>
        <vehicle id="f3.5" speed="12.114435" pos="2016.436456" lane="e_0"/>
        <vehicle id="f3.6" speed="12.420425" pos="1994.809413" lane="e_0"/>
        <vehicle id="f3.7" speed="10.477660" pos="1973.706010" lane="e_0"/>
        <vehicle id="f3.8" speed="11.091265" pos="1882.796747" lane="e_0"/>
        <vehicle id="f3.9" speed="10.898462" pos="1773.175539" lane="e_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="f3.0" speed="12.487335" pos="2322.659677" lane="e_0"/>
        <vehicle id="f3.1" speed="13.058133" pos="2300.345956" lane="e_0"/>
        <vehicle id="f3.2" speed="11.517953" pos="2277.867522" lane="e_0"/>
        <vehicle id="f3.3" speed="12.206866" pos="2069.688344" lane="e_0"/>
        <vehicle id="f3.4" speed="10.420916" pos="2047.340650" lane="e_0"/>
        <vehicle id="f3.5" speed="11.641400" pos="2028.077857" lane="e_0"/>
        <vehicle id="f3.6" speed="11.693245" pos="2006.502658" lane="e_0"/>
        <vehicle id="f3.7" speed="11.883653" pos="1985.589664" lane="e_0"/>
        <vehicle id="f3.8" speed="11.130833" pos="1893.927580" lane="e_0"/>
        <vehicle id="f3.9" speed="10.879060" pos="1784.054599" lane="e_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="f3.0" speed="12.641507" pos="2335.301185" lane="e_0"/>
        <vehicle id="f3.1" speed="13.227239" pos="2313.573195" lane="e_0"/>
        <vehicle id="f3.2" speed="12.931186" pos="2290.798708" lane="e_0"/>
        <vehicle id="f3.3" speed="11.951304" pos="2081.639649" lane="e_0"/>
        <vehicle id="f3.4" speed="12.604313" pos="2059.944963" lane="e_0"/>
        <vehicle id="f3.5" speed="10.567478" pos="2038.645334" lane="e_0"/>
        <vehicle id="f3.6" speed="12.197386" pos="2018.700044" lane="e_0"/>
        <vehicle id="f3.7" speed="11.392701" pos="1996.982365" lane="e_0"/>
        <vehicle id="f3.8" speed="11.600765" pos="1905.528345" lane="e_0"/>
        <vehicle id="f3.9" speed="11.710037" pos="1795.764637" lane="e_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="f3.0" speed="12.398323" pos="2347.699508" lane="e_0"/>
        <vehicle id="f3.1" speed="13.034660" pos="2326.607855" lane="e_0"/>
        <vehicle id="f3.2" speed="13.365939" pos="2304.164646" lane="e_0"/>
        <vehicle id="f3.3" speed="11.199977" pos="2092.839626" lane="e_0"/>
        <vehicle id="f3.4" speed="11.958488" pos="2071.903451" lane="e_0"/>
        <vehicle id="f3.5" speed="12.770310" pos="2051.415644" lane="e_0"/>
        <vehicle id="f3.6" speed="10.039383" pos="2028.739428" lane="e_0"/>
        <vehicle id="f3.7" speed="12.021914" pos="2009.004279" lane="e_0"/>
        <vehicle id="f3.8" speed="11.534187" pos="1917.062532" lane="e_0"/>
        <vehicle id="f3.9" speed="11.426023" pos="1807.190660" lane="e_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="f3.0" speed="12.234830" pos="2359.934338" lane="e_0"/>
        <vehicle id="f3.1" speed="12.666493" pos="2339.274348" lane="e_0"/>
        <vehicle id="f3.2" speed="12.580973" pos="2316.745619" lane="e_0"/>
        <vehicle id="f3.3" speed="11.923744" pos="2104.763370" lane="e_0"/>
        <vehicle id="f3.4" speed="10.659696" pos="2082.563147" lane="e_0"/>
        <vehicle id="f3.5" speed="11.362314" pos="2062.777958" lane="e_0"/>
        <vehicle id="f3.6" speed="11.855227" pos="2040.594654" lane="e_0"/>
        <vehicle id="f3.7" speed="9.658566" pos="2018.662845" lane="e_0"/>
        <vehicle id="f3.8" speed="11.209020" pos="1928.271552" lane="e_0"/>
        <vehicle id="f3.9" speed="10.656375" pos="1817.847035" lane="e_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="f3.0" speed="11.920443" pos="2371.854781" lane="e_0"/>
        <vehicle id="f3.1" speed="12.026545" pos="2351.300893" lane="e_0"/>
        <vehicle id="f3.2" speed="12.225839" pos="2328.971458" lane="e_0"/>
        <vehicle id="f3.3" speed="11.371357" pos="2116.134727" lane="e_0"/>
        <vehicle id="f3.4" speed="12.665497" pos="2095.228644" lane="e_0"/>
        <vehicle id="f3.5" speed="10.934713" pos="2073.712672" lane="e_0"/>
        <vehicle id="f3.6" speed="11.940667" pos="2052.535322" lane="e_0"/>
        <vehicle id="f3.7" speed="11.877474" pos="2030.540320" lane="e_0"/>
        <vehicle id="f3.8" speed="11.836738" pos="1940.108289" lane="e_0"/>
        <vehicle id="f3.9" speed="10.570424" pos="1828.417460" lane="e_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="f3.0" speed="13.058884" pos="2384.913665" lane="e_0"/>
        <vehicle id="f3.1" speed="12.281022" pos="2363.581915" lane="e_0"/>
        <vehicle id="f3.2" speed="12.137295" pos="2341.108753" lane="e_0"/>
        <vehicle id="f3.3" speed="12.128707" pos="2128.263434" lane="e_0"/>
        <vehicle id="f3.4" speed="11.092590" pos="2106.321234" lane="e_0"/>
        <vehicle id="f3.5" speed="12.845070" pos="2086.557742" lane="e_0"/>
        <vehicle id="f3.6" speed="10.746026" pos="2063.281348" lane="e_0"/>
        <vehicle id="f3.7" speed="12.757287" pos="2043.297607" lane="e_0"/>
        <vehicle id="f3.8" speed="12.098315" pos="1952.206604" lane="e_0"/>
        <vehicle id="f3.9" speed="11.499795" pos="1839.917255" lane="e_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="f3.0" speed="12.032510" pos="2396.946175" lane="e_0"/>
        <vehicle id="f3.1" speed="12.558219" pos="2376.140134" lane="e_0"/>
        <vehicle id="f3.2" speed="12.342265" pos="2353.451018" lane="e_0"/>
        <vehicle id="f3.3" speed="11.692016" pos="2139.955450" lane="e_0"/>
        <vehicle id="f3.4" speed="11.984408" pos="2118.305642" lane="e_0"/>
        <vehicle id="f3.5" speed="10.322084" pos="2096.879826" lane="e_0"/>
        <vehicle id="f3.6" speed="12.162215" pos="2075.443562" lane="e_0"/>
        <vehicle id="f3.7" speed="10.262254" pos="2053.559861" lane="e_0"/>
        <vehicle id="f3.8" speed="11.445735" pos="1963.652340" lane="e_0"/>
        <vehicle id="f3.9" speed="11.291298" pos="1851.208553" lane="e_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="f3.0" speed="12.735261" pos="2409.681436" lane="e_0"/>
        <vehicle id="f3.1" speed="12.119436" pos="2388.259570" lane="e_0"/>
        <vehicle id="f3.2" speed="12.362212" pos="2365.813230" lane="e_0"/>
        <vehicle id="f3.3" speed="11.746268" pos="2151.701718" lane="e_0"/>
        <vehicle id="f3.4" speed="12.038970" pos="2130.344612" lane="e_0"/>
        <vehicle id="f3.5" speed="11.863827" pos="2108.743653" lane="e_0"/>
        <vehicle id="f3.6" speed="11.481981" pos="2086.925543" lane="e_0"/>
        <vehicle id="f3.7" speed="12.513772" pos="2066.073632" lane="e_0"/>
        <vehicle id="f3.8" speed="11.178074" pos="1974.830414" lane="e_0"/>
        <vehicle id="f3.9" speed="10.924267" pos="1862.132820" lane="e_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="f3.0" speed="12.723137" pos="2422.404574" lane="e_0"/>
        <vehicle id="f3.1" speed="12.598228" pos="2400.857798" lane="e_0"/>
        <vehicle id="f3.2" speed="12.055419" pos="2377.868650" lane="e_0"/>
        <vehicle id="f3.3" speed="11.522207" pos="2163.223925" lane="e_0"/>
        <vehicle id="f3.4" speed="11.977962" pos="2142.322574" lane="e_0"/>
        <vehicle id="f3.5" speed="12.159002" pos="2120.902655" lane="e_0"/>
        <vehicle id="f3.6" speed="11.562200" pos="2098.487743" lane="e_0"/>
        <vehicle id="f3.7" speed="11.722152" pos="2077.795784" lane="e_0"/>
        <vehicle id="f3.8" speed="11.972561" pos="1986.802975" lane="e_0"/>
        <vehicle id="f3.9" speed="10.502672" pos="1872.635492" lane="e_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="f3.0" speed="11.904976" pos="2434.309549" lane="e_0"/>
        <vehicle id="f3.1" speed="12.171329" pos="2413.029127" lane="e_0"/>
        <vehicle id="f3.2" speed="12.532465" pos="2390.401114" lane="e_0"/>
        <vehicle id="f3.3" speed="12.057721" pos="2175.281646" lane="e_0"/>
        <vehicle id="f3.4" speed="11.999745" pos="2154.322319" lane="e_0"/>
        <vehicle id="f3.5" speed="11.495939" pos="2132.398594" lane="e_0"/>
        <vehicle id="f3.6" speed="12.341795" pos="2110.829538" lane="e_0"/>
        <vehicle id="f3.7" speed="11.471459" pos="2089.267243" lane="e_0"/>
        <vehicle id="f3.8" speed="10.976947" pos="1997.779923" lane="e_0"/>
        <vehicle id="f3.9" speed="10.572743" pos="1883.208235" lane="e_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="f3.0" speed="12.559502" pos="2446.869051" lane="e_0"/>
        <vehicle id="f3.1" speed="11.489979" pos="2424.519106" lane="e_0"/>
        <vehicle id="f3.2" speed="12.919818" pos="2403.320932" lane="e_0"/>
        <vehicle id="f3.3" speed="11.687090" pos="2186.968736" lane="e_0"/>
        <vehicle id="f3.4" speed="11.894377" pos="2166.216697" lane="e_0"/>
        <vehicle id="f3.5" speed="12.778195" pos="2145.176789" lane="e_0"/>
        <vehicle id="f3.6" speed="11.687117" pos="2122.516655" lane="e_0"/>
        <vehicle id="f3.7" speed="12.565681" pos="2101.832925" lane="e_0"/>
        <vehicle id="f3.8" speed="11.293732" pos="2009.073655" lane="e_0"/>
        <vehicle id="f3.9" speed="11.031537" pos="1894.239772" lane="e_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="f3.0" speed="12.263387" pos="2459.132438" lane="e_0"/>
        <vehicle id="f3.1" speed="12.499128" pos="2437.018234" lane="e_0"/>
        <vehicle id="f3.2" speed="11.702396" pos="2415.023328" lane="e_0"/>
        <vehicle id="f3.3" speed="11.904614" pos="2198.873350" lane="e_0"/>
        <vehicle id="f3.4" speed="11.924977" pos="2178.141673" lane="e_0"/>
        <vehicle id="f3.5" speed="12.261391" pos="2157.438181" lane="e_0"/>
        <vehicle id="f3.6" speed="12.715311" pos="2135.231966" lane="e_0"/>
        <vehicle id="f3.7" speed="11.100245" pos="2112.933170" lane="e_0"/>
        <vehicle id="f3.8" speed="11.709710" pos="2020.783365" lane="e_0"/>
        <vehicle id="f3.9" speed="10.455938" pos="1904.695710" lane="e_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="f3.0" speed="12.999928" pos="2472.132366" lane="e_0"/>
        <vehicle id="f3.1" speed="12.363262" pos="2449.381497" lane="e_0"/>
        <vehicle id="f3.2" speed="11.993310" pos="2427.016638" lane="e_0"/>
        <vehicle id="f3.3" speed="12.016685" pos="2210.890035" lane="e_0"/>
        <vehicle id="f3.4" speed="11.448046" pos="2189.589720" lane="e_0"/>
        <vehicle id="f3.5" speed="11.996816" pos="2169.434997" lane="e_0"/>
        <vehicle id="f3.6" speed="12.187860" pos="2147.419826" lane="e_0"/>
        <vehicle id="f3.7" speed="13.385565" pos="2126.318734" lane="e_0"/>
        <vehicle id="f3.8" speed="11.188566" pos="2031.971931" lane="e_0"/>
        <vehicle id="f3.9" speed="10.547073" pos="1915.242782" lane="e_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="f3.0" speed="12.483327" pos="2484.615693" lane="e_0"/>
        <vehicle id="f3.1" speed="13.534355" pos="2462.915852" lane="e_0"/>
        <vehicle id="f3.2" speed="12.137224" pos="2439.153862" lane="e_0"/>
        <vehicle id="f3.3" speed="11.490397" pos="2222.380432" lane="e_0"/>
        <vehicle id="f3.4" speed="11.963377" pos="2201.553097" lane="e_0"/>
        <vehicle id="f3.5" speed="11.493667" pos="2180.928664" lane="e_0"/>
        <vehicle id="f3.6" speed="12.748606" pos="2160.168432" lane="e_0"/>
        <vehicle id="f3.7" speed="11.938172" pos="2138.256907" lane="e_0"/>
        <vehicle id="f3.8" speed="11.731102" pos="2043.703033" lane="e_0"/>
        <vehicle id="f3.9" speed="10.888814" pos="1926.131597" lane="e_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="f3.0" speed="12.525183" pos="2497.140876" lane="e_0"/>
        <vehicle id="f3.1" speed="11.976501" pos="2474.892352" lane="e_0"/>
        <vehicle id="f3.2" speed="13.279750" pos="2452.433612" lane="e_0"/>
        <vehicle id="f3.3" speed="11.971520" pos="2234.351952" lane="e_0"/>
        <vehicle id="f3.4" speed="11.963824" pos="2213.516921" lane="e_0"/>
        <vehicle id="f3.5" speed="12.335768" pos="2193.264431" lane="e_0"/>
        <vehicle id="f3.6" speed="11.900164" pos="2172.068596" lane="e_0"/>
        <vehicle id="f3.7" speed="13.124628" pos="2151.381535" lane="e_0"/>
        <vehicle id="f3.8" speed="11.915136" pos="2055.618169" lane="e_0"/>
        <vehicle id="f3.9" speed="10.565637" pos="1936.697234" lane="e_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="f3.0" speed="12.825439" pos="2509.966315" lane="e_0"/>
        <vehicle id="f3.1" speed="12.129906" pos="2487.022258" lane="e_0"/>
        <vehicle id="f3.2" speed="12.018407" pos="2464.452019" lane="e_0"/>
        <vehicle id="f3.3" speed="11.463231" pos="2245.815183" lane="e_0"/>
        <vehicle id="f3.4" speed="12.099741" pos="2225.616661" lane="e_0"/>
        <vehicle id="f3.5" speed="11.445707" pos="2204.710138" lane="e_0"/>
        <vehicle id="f3.6" speed="11.965763" pos="2184.034359" lane="e_0"/>
        <vehicle id="f3.7" speed="11.464249" pos="2162.845784" lane="e_0"/>
        <vehicle id="f3.8" speed="11.615369" pos="2067.233538" lane="e_0"/>
        <vehicle id="f3.9" speed="11.507678" pos="1948.204912" lane="e_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="f3.0" speed="12.426604" pos="2522.392919" lane="e_0"/>
        <vehicle id="f3.1" speed="12.459748" pos="2499.482006" lane="e_0"/>
        <vehicle id="f3.2" speed="12.020144" pos="2476.472164" lane="e_0"/>
        <vehicle id="f3.3" speed="11.695466" pos="2257.510649" lane="e_0"/>
        <vehicle id="f3.4" speed="11.348965" pos="2236.965627" lane="e_0"/>
        <vehicle id="f3.5" speed="12.036922" pos="2216.747060" lane="e_0"/>
        <vehicle id="f3.6" speed="11.019879" pos="2195.054239" lane="e_0"/>
        <vehicle id="f3.7" speed="11.865107" pos="2174.710891" lane="e_0"/>
        <vehicle id="f3.8" speed="11.709278" pos="2078.942816" lane="e_0"/>
        <vehicle id="f3.9" speed="11.674605" pos="1959.879517" lane="e_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="f3.0" speed="12.711854" pos="2535.104773" lane="e_0"/>
        <vehicle id="f3.1" speed="13.204872" pos="2512.686879" lane="e_0"/>
        <vehicle id="f3.2" speed="12.229898" pos="2488.702061" lane="e_0"/>
        <vehicle id="f3.3" speed="11.280424" pos="2268.791074" lane="e_0"/>
        <vehicle id="f3.4" speed="11.905303" pos="2248.870929" lane="e_0"/>
        <vehicle id="f3.5" speed="11.697527" pos="2228.444587" lane="e_0"/>
        <vehicle id="f3.6" speed="12.637783" pos="2207.692022" lane="e_0"/>
        <vehicle id="f3.7" speed="10.843271" pos="2185.554162" lane="e_0"/>
        <vehicle id="f3.8" speed="11.255643" pos="2090.198460" lane="e_0"/>
        <vehicle id="f3.9" speed="11.416707" pos="1971.296224" lane="e_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="f3.0" speed="13.083162" pos="2548.187936" lane="e_0"/>
        <vehicle id="f3.1" speed="12.940783" pos="2525.627662" lane="e_0"/>
        <vehicle id="f3.2" speed="13.010188" pos="2501.712249" lane="e_0"/>
        <vehicle id="f3.3" speed="11.864566" pos="2280.655640" lane="e_0"/>
        <vehicle id="f3.4" speed="11.091646" pos="2259.962576" lane="e_0"/>
        <vehicle id="f3.5" speed="11.782941" pos="2240.227529" lane="e_0"/>
        <vehicle id="f3.6" speed="11.025372" pos="2218.717394" lane="e_0"/>
        <vehicle id="f3.7" speed="12.369382" pos="2197.923545" lane="e_0"/>
        <vehicle id="f3.8" speed="11.319932" pos="2101.518392" lane="e_0"/>
        <vehicle id="f3.9" speed="11.349403" pos="1982.645627" lane="e_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="f3.0" speed="12.378361" pos="2560.566297" lane="e_0"/>
        <vehicle id="f3.1" speed="12.945074" pos="2538.572736" lane="e_0"/>
        <vehicle id="f3.2" speed="12.714896" pos="2514.427145" lane="e_0"/>
        <vehicle id="f3.3" speed="11.621002" pos="2292.276642" lane="e_0"/>
        <vehicle id="f3.4" speed="11.791421" pos="2271.753997" lane="e_0"/>
        <vehicle id="f3.5" speed="10.609674" pos="2250.837203" lane="e_0"/>
        <vehicle id="f3.6" speed="11.284693" pos="2230.002087" lane="e_0"/>
        <vehicle id="f3.7" speed="10.563319" pos="2208.486864" lane="e_0"/>
        <vehicle id="f3.8" speed="12.082423" pos="2113.600815" lane="e_0"/>
        <vehicle id="f3.9" speed="10.783317" pos="1993.428944" lane="e_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="f3.0" speed="12.543006" pos="2573.109302" lane="e_0"/>
        <vehicle id="f3.1" speed="12.803672" pos="2551.376407" lane="e_0"/>
        <vehicle id="f3.2" speed="13.657800" pos="2528.084945" lane="e_0"/>
        <vehicle id="f3.3" speed="12.199330" pos="2304.475972" lane="e_0"/>
        <vehicle id="f3.4" speed="11.386088" pos="2283.140085" lane="e_0"/>
        <vehicle id="f3.5" speed="11.991936" pos="2262.829138" lane="e_0"/>
        <vehicle id="f3.6" speed="11.307203" pos="2241.309290" lane="e_0"/>
        <vehicle id="f3.7" speed="11.420935" pos="2219.907799" lane="e_0"/>
        <vehicle id="f3.8" speed="11.163936" pos="2124.764752" lane="e_0"/>
        <vehicle id="f3.9" speed="11.668807" pos="2005.097752" lane="e_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="f3.0" speed="12.071557" pos="2585.180859" lane="e_0"/>
        <vehicle id="f3.1" speed="12.460693" pos="2563.837100" lane="e_0"/>
        <vehicle id="f3.2" speed="12.482644" pos="2540.567589" lane="e_0"/>
        <vehicle id="f3.3" speed="11.463972" pos="2315.939944" lane="e_0"/>
        <vehicle id="f3.4" speed="12.543442" pos="2295.683527" lane="e_0"/>
        <vehicle id="f3.5" speed="11.426190" pos="2274.255329" lane="e_0"/>
        <vehicle id="f3.6" speed="11.857241" pos="2253.166531" lane="e_0"/>
        <vehicle id="f3.7" speed="11.169447" pos="2231.077245" lane="e_0"/>
        <vehicle id="f3.8" speed="11.641416" pos="2136.406168" lane="e_0"/>
        <vehicle id="f3.9" speed="11.597083" pos="2016.694835" lane="e_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="f3.0" speed="12.724188" pos="2597.905047" lane="e_0"/>
        <vehicle id="f3.1" speed="12.564278" pos="2576.401378" lane="e_0"/>
        <vehicle id="f3.2" speed="13.090472" pos="2553.658061" lane="e_0"/>
        <vehicle id="f3.3" speed="11.293223" pos="2327.233167" lane="e_0"/>
        <vehicle id="f3.4" speed="11.357822" pos="2307.041349" lane="e_0"/>
        <vehicle id="f3.5" speed="12.360555" pos="2286.615884" lane="e_0"/>
        <vehicle id="f3.6" speed="11.230323" pos="2264.396854" lane="e_0"/>
        <vehicle id="f3.7" speed="11.872666" pos="2242.949911" lane="e_0"/>
        <vehicle id="f3.8" speed="11.480153" pos="2147.886321" lane="e_0"/>
        <vehicle id="f3.9" speed="11.170385" pos="2027.865221" lane="e_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="f3.0" speed="12.574301" pos="2610.479348" lane="e_0"/>
        <vehicle id="f3.1" speed="12.830026" pos="2589.231404" lane="e_0"/>
        <vehicle id="f3.2" speed="13.358245" pos="2567.016306" lane="e_0"/>
        <vehicle id="f3.3" speed="11.175035" pos="2338.408202" lane="e_0"/>
        <vehicle id="f3.4" speed="11.657993" pos="2318.699342" lane="e_0"/>
        <vehicle id="f3.5" speed="10.840796" pos="2297.456680" lane="e_0"/>
        <vehicle id="f3.6" speed="13.143339" pos="2277.540193" lane="e_0"/>
        <vehicle id="f3.7" speed="11.232424" pos="2254.182335" lane="e_0"/>
        <vehicle id="f3.8" speed="10.999916" pos="2158.886237" lane="e_0"/>
        <vehicle id="f3.9" speed="11.381872" pos="2039.247093" lane="e_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="f3.0" speed="13.165057" pos="2623.644405" lane="e_0"/>
        <vehicle id="f3.1" speed="12.197882" pos="2601.429286" lane="e_0"/>
        <vehicle id="f3.2" speed="13.324028" pos="2580.340334" lane="e_0"/>
        <vehicle id="f3.3" speed="11.770602" pos="2350.178804" lane="e_0"/>
        <vehicle id="f3.4" speed="11.110334" pos="2329.809676" lane="e_0"/>
        <vehicle id="f3.5" speed="12.233492" pos="2309.690172" lane="e_0"/>
        <vehicle id="f3.6" speed="10.316034" pos="2287.856227" lane="e_0"/>
        <vehicle id="f3.7" speed="12.639916" pos="2266.822252" lane="e_0"/>
        <vehicle id="f3.8" speed="11.007197" pos="2169.893434" lane="e_0"/>
        <vehicle id="f3.9" speed="11.557797" pos="2050.804890" lane="e_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="f3.0" speed="12.144869" pos="2635.789275" lane="e_0"/>
        <vehicle id="f3.1" speed="12.400750" pos="2613.830036" lane="e_0"/>
        <vehicle id="f3.2" speed="11.763511" pos="2592.103845" lane="e_0"/>
        <vehicle id="f3.3" speed="11.660060" pos="2361.838864" lane="e_0"/>
        <vehicle id="f3.4" speed="11.458753" pos="2341.268429" lane="e_0"/>
        <vehicle id="f3.5" speed="11.372385" pos="2321.062557" lane="e_0"/>
        <vehicle id="f3.6" speed="12.803317" pos="2300.659544" lane="e_0"/>
        <vehicle id="f3.7" speed="10.683876" pos="2277.506128" lane="e_0"/>
        <vehicle id="f3.8" speed="11.012303" pos="2180.905737" lane="e_0"/>
        <vehicle id="f3.9" speed="10.600831" pos="2061.405721" lane="e_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="f3.0" speed="12.185977" pos="2647.975252" lane="e_0"/>
        <vehicle id="f3.1" speed="11.964100" pos="2625.794136" lane="e_0"/>
        <vehicle id="f3.2" speed="12.178263" pos="2604.282107" lane="e_0"/>
        <vehicle id="f3.3" speed="11.191339" pos="2373.030203" lane="e_0"/>
        <vehicle id="f3.4" speed="11.143105" pos="2352.411535" lane="e_0"/>
        <vehicle id="f3.5" speed="11.017708" pos="2332.080265" lane="e_0"/>
        <vehicle id="f3.6" speed="10.940927" pos="2311.600470" lane="e_0"/>
        <vehicle id="f3.7" speed="12.383917" pos="2289.890045" lane="e_0"/>
        <vehicle id="f3.8" speed="11.429524" pos="2192.335261" lane="e_0"/>
        <vehicle id="f3.9" speed="10.631707" pos="2072.037428" lane="e_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="f3.0" speed="11.897137" pos="2659.872389" lane="e_0"/>
        <vehicle id="f3.1" speed="12.692788" pos="2638.486924" lane="e_0"/>
        <vehicle id="f3.2" speed="11.472037" pos="2615.754144" lane="e_0"/>
        <vehicle id="f3.3" speed="11.603616" pos="2384.633818" lane="e_0"/>
        <vehicle id="f3.4" speed="10.992784" pos="2363.404319" lane="e_0"/>
        <vehicle id="f3.5" speed="11.417921" pos="2343.498186" lane="e_0"/>
        <vehicle id="f3.6" speed="10.770275" pos="2322.370746" lane="e_0"/>
        <vehicle id="f3.7" speed="10.746458" pos="2300.636503" lane="e_0"/>
        <vehicle id="f3.8" speed="12.190850" pos="2204.526111" lane="e_0"/>
        <vehicle id="f3.9" speed="10.508384" pos="2082.545812" lane="e_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="f3.0" speed="12.300994" pos="2672.173383" lane="e_0"/>
        <vehicle id="f3.1" speed="12.508325" pos="2650.995249" lane="e_0"/>
        <vehicle id="f3.2" speed="13.471924" pos="2629.226068" lane="e_0"/>
        <vehicle id="f3.3" speed="11.322620" pos="2395.956439" lane="e_0"/>
        <vehicle id="f3.4" speed="11.547167" pos="2374.951486" lane="e_0"/>
        <vehicle id="f3.5" speed="10.260744" pos="2353.758930" lane="e_0"/>
        <vehicle id="f3.6" speed="10.854935" pos="2333.225681" lane="e_0"/>
        <vehicle id="f3.7" speed="11.689850" pos="2312.326353" lane="e_0"/>
        <vehicle id="f3.8" speed="11.535376" pos="2216.061487" lane="e_0"/>
        <vehicle id="f3.9" speed="10.997332" pos="2093.543144" lane="e_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="f3.0" speed="12.556714" pos="2684.730097" lane="e_0"/>
        <vehicle id="f3.1" speed="11.569573" pos="2662.564822" lane="e_0"/>
        <vehicle id="f3.2" speed="12.688232" pos="2641.914300" lane="e_0"/>
        <vehicle id="f3.3" speed="12.195738" pos="2408.152177" lane="e_0"/>
        <vehicle id="f3.4" speed="11.893052" pos="2386.844538" lane="e_0"/>
        <vehicle id="f3.5" speed="11.355317" pos="2365.114247" lane="e_0"/>
        <vehicle id="f3.6" speed="10.234248" pos="2343.459929" lane="e_0"/>
        <vehicle id="f3.7" speed="11.316179" pos="2323.642531" lane="e_0"/>
        <vehicle id="f3.8" speed="12.007546" pos="2228.069034" lane="e_0"/>
        <vehicle id="f3.9" speed="10.533946" pos="2104.077090" lane="e_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="f3.0" speed="13.022020" pos="2697.752117" lane="e_0"/>
        <vehicle id="f3.1" speed="11.996859" pos="2674.561680" lane="e_0"/>
        <vehicle id="f3.2" speed="11.547931" pos="2653.462231" lane="e_0"/>
        <vehicle id="f3.3" speed="11.012322" pos="2419.164499" lane="e_0"/>
        <vehicle id="f3.4" speed="11.698761" pos="2398.543299" lane="e_0"/>
        <vehicle id="f3.5" speed="12.055319" pos="2377.169567" lane="e_0"/>
        <vehicle id="f3.6" speed="11.319400" pos="2354.779329" lane="e_0"/>
        <vehicle id="f3.7" speed="9.807643" pos="2333.450174" lane="e_0"/>
        <vehicle id="f3.8" speed="12.186578" pos="2240.255611" lane="e_0"/>
        <vehicle id="f3.9" speed="10.637747" pos="2114.714837" lane="e_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="f3.0" speed="12.580200" pos="2710.332317" lane="e_0"/>
        <vehicle id="f3.1" speed="13.393539" pos="2687.955219" lane="e_0"/>
        <vehicle id="f3.2" speed="11.851557" pos="2665.313788" lane="e_0"/>
        <vehicle id="f3.3" speed="11.162278" pos="2430.326776" lane="e_0"/>
        <vehicle id="f3.4" speed="10.877037" pos="2409.420336" lane="e_0"/>
        <vehicle id="f3.5" speed="12.375308" pos="2389.544875" lane="e_0"/>
        <vehicle id="f3.6" speed="12.154741" pos="2366.934071" lane="e_0"/>
        <vehicle id="f3.7" speed="11.380501" pos="2344.830675" lane="e_0"/>
        <vehicle id="f3.8" speed="11.783819" pos="2252.039430" lane="e_0"/>
        <vehicle id="f3.9" speed="11.436650" pos="2126.151486" lane="e_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="f3.0" speed="12.443007" pos="2722.775324" lane="e_0"/>
        <vehicle id="f3.1" speed="13.188763" pos="2701.143982" lane="e_0"/>
        <vehicle id="f3.2" speed="13.231497" pos="2678.545285" lane="e_0"/>
        <vehicle id="f3.3" speed="12.139829" pos="2442.466605" lane="e_0"/>
        <vehicle id="f3.4" speed="10.759501" pos="2420.179837" lane="e_0"/>
        <vehicle id="f3.5" speed="10.471003" pos="2400.015878" lane="e_0"/>
        <vehicle id="f3.6" speed="12.597462" pos="2379.531533" lane="e_0"/>
        <vehicle id="f3.7" speed="12.528788" pos="2357.359464" lane="e_0"/>
        <vehicle id="f3.8" speed="11.684583" pos="2263.724013" lane="e_0"/>
        <vehicle id="f3.9" speed="10.793464" pos="2136.944950" lane="e_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="f3.0" speed="12.646056" pos="2735.421380" lane="e_0"/>
        <vehicle id="f3.1" speed="12.920489" pos="2714.064470" lane="e_0"/>
        <vehicle id="f3.2" speed="12.999649" pos="2691.544934" lane="e_0"/>
        <vehicle id="f3.3" speed="11.829991" pos="2454.296596" lane="e_0"/>
        <vehicle id="f3.4" speed="11.889198" pos="2432.069035" lane="e_0"/>
        <vehicle id="f3.5" speed="10.692648" pos="2410.708526" lane="e_0"/>
        <vehicle id="f3.6" speed="10.608528" pos="2390.140061" lane="e_0"/>
        <vehicle id="f3.7" speed="12.260724" pos="2369.620188" lane="e_0"/>
        <vehicle id="f3.8" speed="11.397773" pos="2275.121786" lane="e_0"/>
        <vehicle id="f3.9" speed="11.321283" pos="2148.266233" lane="e_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="f3.0" speed="12.212675" pos="2747.634055" lane="e_0"/>
        <vehicle id="f3.1" speed="12.235682" pos="2726.300152" lane="e_0"/>
        <vehicle id="f3.2" speed="12.913660" pos="2704.458594" lane="e_0"/>
        <vehicle id="f3.3" speed="11.088097" pos="2465.384693" lane="e_0"/>
        <vehicle id="f3.4" speed="12.240652" pos="2444.309687" lane="e_0"/>
        <vehicle id="f3.5" speed="11.745346" pos="2422.453872" lane="e_0"/>
        <vehicle id="f3.6" speed="10.344589" pos="2400.484650" lane="e_0"/>
        <vehicle id="f3.7" speed="11.109129" pos="2380.729317" lane="e_0"/>
        <vehicle id="f3.8" speed="11.715167" pos="2286.836953" lane="e_0"/>
        <vehicle id="f3.9" speed="11.703940" pos="2159.970173" lane="e_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="f3.0" speed="12.571361" pos="2760.205416" lane="e_0"/>
        <vehicle id="f3.1" speed="11.621622" pos="2737.921774" lane="e_0"/>
        <vehicle id="f3.2" speed="11.649863" pos="2716.108458" lane="e_0"/>
        <vehicle id="f3.3" speed="12.212218" pos="2477.596910" lane="e_0"/>
        <vehicle id="f3.4" speed="11.916425" pos="2456.226111" lane="e_0"/>
        <vehicle id="f3.5" speed="11.808261" pos="2434.262133" lane="e_0"/>
        <vehicle id="f3.6" speed="12.411857" pos="2412.896506" lane="e_0"/>
        <vehicle id="f3.7" speed="10.293552" pos="2391.022869" lane="e_0"/>
        <vehicle id="f3.8" speed="11.758772" pos="2298.595725" lane="e_0"/>
        <vehicle id="f3.9" speed="10.514873" pos="2170.485046" lane="e_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="f3.0" speed="11.959520" pos="2772.164936" lane="e_0"/>
        <vehicle id="f3.1" speed="12.270037" pos="2750.191811" lane="e_0"/>
        <vehicle id="f3.2" speed="12.427482" pos="2728.535939" lane="e_0"/>
        <vehicle id="f3.3" speed="10.942554" pos="2488.539464" lane="e_0"/>
        <vehicle id="f3.4" speed="12.752414" pos="2468.978525" lane="e_0"/>
        <vehicle id="f3.5" speed="12.309351" pos="2446.571483" lane="e_0"/>
        <vehicle id="f3.6" speed="12.425227" pos="2425.321733" lane="e_0"/>
        <vehicle id="f3.7" speed="11.896207" pos="2402.919076" lane="e_0"/>
        <vehicle id="f3.8" speed="12.142819" pos="2310.738544" lane="e_0"/>
        <vehicle id="f3.9" speed="11.213151" pos="2181.698197" lane="e_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="f3.0" speed="13.123011" pos="2785.287947" lane="e_0"/>
        <vehicle id="f3.1" speed="12.173217" pos="2762.365028" lane="e_0"/>
        <vehicle id="f3.2" speed="12.274599" pos="2740.810538" lane="e_0"/>
        <vehicle id="f3.3" speed="11.424111" pos="2499.963575" lane="e_0"/>
        <vehicle id="f3.4" speed="10.560031" pos="2479.538556" lane="e_0"/>
        <vehicle id="f3.5" speed="12.334510" pos="2458.905993" lane="e_0"/>
        <vehicle id="f3.6" speed="12.435957" pos="2437.757691" lane="e_0"/>
        <vehicle id="f3.7" speed="11.971395" pos="2414.890471" lane="e_0"/>
        <vehicle id="f3.8" speed="11.740151" pos="2322.478695" lane="e_0"/>
        <vehicle id="f3.9" speed="10.736906" pos="2192.435102" lane="e_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="f3.0" speed="13.052678" pos="2798.340625" lane="e_0"/>
        <vehicle id="f3.1" speed="13.248889" pos="2775.613916" lane="e_0"/>
        <vehicle id="f3.2" speed="12.362693" pos="2753.173231" lane="e_0"/>
        <vehicle id="f3.3" speed="11.692104" pos="2511.655679" lane="e_0"/>
        <vehicle id="f3.4" speed="11.244805" pos="2490.783361" lane="e_0"/>
        <vehicle id="f3.5" speed="10.458352" pos="2469.364344" lane="e_0"/>
        <vehicle id="f3.6" speed="11.820154" pos="2449.577844" lane="e_0"/>
        <vehicle id="f3.7" speed="13.102301" pos="2427.992772" lane="e_0"/>
        <vehicle id="f3.8" speed="12.253575" pos="2334.732270" lane="e_0"/>
        <vehicle id="f3.9" speed="11.592045" pos="2204.027147" lane="e_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="f3.0" speed="12.564383" pos="2810.905008" lane="e_0"/>
        <vehicle id="f3.1" speed="13.246757" pos="2788.860674" lane="e_0"/>
        <vehicle id="f3.2" speed="13.348262" pos="2766.521493" lane="e_0"/>
        <vehicle id="f3.3" speed="11.866457" pos="2523.522136" lane="e_0"/>
        <vehicle id="f3.4" speed="11.143173" pos="2501.926535" lane="e_0"/>
        <vehicle id="f3.5" speed="11.750675" pos="2481.115020" lane="e_0"/>
        <vehicle id="f3.6" speed="10.137182" pos="2459.715026" lane="e_0"/>
        <vehicle id="f3.7" speed="12.271103" pos="2440.263875" lane="e_0"/>
        <vehicle id="f3.8" speed="11.492084" pos="2346.224354" lane="e_0"/>
        <vehicle id="f3.9" speed="11.680940" pos="2215.708087" lane="e_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="f3.0" speed="12.811442" pos="2823.716450" lane="e_0"/>
        <vehicle id="f3.1" speed="13.200797" pos="2802.061471" lane="e_0"/>
        <vehicle id="f3.2" speed="12.524483" pos="2779.045976" lane="e_0"/>
        <vehicle id="f3.3" speed="10.955829" pos="2534.477965" lane="e_0"/>
        <vehicle id="f3.4" speed="12.550541" pos="2514.477076" lane="e_0"/>
        <vehicle id="f3.5" speed="11.309516" pos="2492.424535" lane="e_0"/>
        <vehicle id="f3.6" speed="12.324474" pos="2472.039500" lane="e_0"/>
        <vehicle id="f3.7" speed="10.241880" pos="2450.505755" lane="e_0"/>
        <vehicle id="f3.8" speed="11.748806" pos="2357.973160" lane="e_0"/>
        <vehicle id="f3.9" speed="10.852120" pos="2226.560206" lane="e_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="f3.0" speed="13.010118" pos="2836.726568" lane="e_0"/>
        <vehicle id="f3.1" speed="12.975224" pos="2815.036695" lane="e_0"/>
        <vehicle id="f3.2" speed="12.610682" pos="2791.656658" lane="e_0"/>
        <vehicle id="f3.3" speed="11.004918" pos="2545.482884" lane="e_0"/>
        <vehicle id="f3.4" speed="10.433130" pos="2524.910205" lane="e_0"/>
        <vehicle id="f3.5" speed="12.195292" pos="2504.619828" lane="e_0"/>
        <vehicle id="f3.6" speed="11.497678" pos="2483.537178" lane="e_0"/>
        <vehicle id="f3.7" speed="12.725646" pos="2463.231401" lane="e_0"/>
        <vehicle id="f3.8" speed="11.492804" pos="2369.465964" lane="e_0"/>
        <vehicle id="f3.9" speed="11.192806" pos="2237.753012" lane="e_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="f3.0" speed="11.894857" pos="2848.621425" lane="e_0"/>
        <vehicle id="f3.1" speed="12.260183" pos="2827.296878" lane="e_0"/>
        <vehicle id="f3.2" speed="12.682913" pos="2804.339571" lane="e_0"/>
        <vehicle id="f3.3" speed="11.011716" pos="2556.494600" lane="e_0"/>
        <vehicle id="f3.4" speed="10.912800" pos="2535.823006" lane="e_0"/>
        <vehicle id="f3.5" speed="10.610924" pos="2515.230751" lane="e_0"/>
        <vehicle id="f3.6" speed="11.482570" pos="2495.019748" lane="e_0"/>
        <vehicle id="f3.7" speed="11.135943" pos="2474.367344" lane="e_0"/>
        <vehicle id="f3.8" speed="10.971985" pos="2380.437949" lane="e_0"/>
        <vehicle id="f3.9" speed="11.518517" pos="2249.271529" lane="e_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="f3.0" speed="12.205528" pos="2860.826954" lane="e_0"/>
        <vehicle id="f3.1" speed="11.249235" pos="2838.546112" lane="e_0"/>
        <vehicle id="f3.2" speed="13.241075" pos="2817.580646" lane="e_0"/>
        <vehicle id="f3.3" speed="11.938695" pos="2568.433295" lane="e_0"/>
        <vehicle id="f3.4" speed="11.209288" pos="2547.032294" lane="e_0"/>
        <vehicle id="f3.5" speed="10.413400" pos="2525.644152" lane="e_0"/>
        <vehicle id="f3.6" speed="10.221443" pos="2505.241192" lane="e_0"/>
        <vehicle id="f3.7" speed="11.194308" pos="2485.561652" lane="e_0"/>
        <vehicle id="f3.8" speed="11.958185" pos="2392.396134" lane="e_0"/>
        <vehicle id="f3.9" speed="10.945603" pos="2260.217132" lane="e_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="f3.0" speed="12.092052" pos="2872.919005" lane="e_0"/>
        <vehicle id="f3.1" speed="12.397138" pos="2850.943250" lane="e_0"/>
        <vehicle id="f3.2" speed="11.831205" pos="2829.411851" lane="e_0"/>
        <vehicle id="f3.3" speed="11.939997" pos="2580.373292" lane="e_0"/>
        <vehicle id="f3.4" speed="12.531435" pos="2559.563728" lane="e_0"/>
        <vehicle id="f3.5" speed="11.872420" pos="2537.516571" lane="e_0"/>
        <vehicle id="f3.6" speed="10.743603" pos="2515.984794" lane="e_0"/>
        <vehicle id="f3.7" speed="10.587177" pos="2496.148829" lane="e_0"/>
        <vehicle id="f3.8" speed="12.210173" pos="2404.606307" lane="e_0"/>
        <vehicle id="f3.9" speed="11.493291" pos="2271.710424" lane="e_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="f3.0" speed="11.927436" pos="2884.846441" lane="e_0"/>
        <vehicle id="f3.1" speed="11.872826" pos="2862.816076" lane="e_0"/>
        <vehicle id="f3.2" speed="11.867491" pos="2841.279341" lane="e_0"/>
        <vehicle id="f3.3" speed="11.784705" pos="2592.157997" lane="e_0"/>
        <vehicle id="f3.4" speed="11.355185" pos="2570.918914" lane="e_0"/>
        <vehicle id="f3.5" speed="13.127813" pos="2550.644385" lane="e_0"/>
        <vehicle id="f3.6" speed="11.773161" pos="2527.757955" lane="e_0"/>
        <vehicle id="f3.7" speed="10.014223" pos="2506.163052" lane="e_0"/>
        <vehicle id="f3.8" speed="11.976704" pos="2416.583011" lane="e_0"/>
        <vehicle id="f3.9" speed="10.586739" pos="2282.297163" lane="e_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="f3.0" speed="12.498149" pos="2897.344589" lane="e_0"/>
        <vehicle id="f3.1" speed="11.588667" pos="2874.404744" lane="e_0"/>
        <vehicle id="f3.2" speed="11.817340" pos="2853.096681" lane="e_0"/>
        <vehicle id="f3.3" speed="10.946488" pos="2603.104485" lane="e_0"/>
        <vehicle id="f3.4" speed="11.753290" pos="2582.672204" lane="e_0"/>
        <vehicle id="f3.5" speed="11.601903" pos="2562.246287" lane="e_0"/>
        <vehicle id="f3.6" speed="13.446961" pos="2541.204916" lane="e_0"/>
        <vehicle id="f3.7" speed="12.031627" pos="2518.194679" lane="e_0"/>
        <vehicle id="f3.8" speed="11.588103" pos="2428.171114" lane="e_0"/>
        <vehicle id="f3.9" speed="10.749951" pos="2293.047114" lane="e_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="f3.0" speed="12.533345" pos="2909.877934" lane="e_0"/>
        <vehicle id="f3.1" speed="12.573554" pos="2886.978298" lane="e_0"/>
        <vehicle id="f3.2" speed="11.032896" pos="2864.129577" lane="e_0"/>
        <vehicle id="f3.3" speed="12.039803" pos="2615.144288" lane="e_0"/>
        <vehicle id="f3.4" speed="10.441419" pos="2593.113623" lane="e_0"/>
        <vehicle id="f3.5" speed="11.083249" pos="2573.329537" lane="e_0"/>
        <vehicle id="f3.6" speed="11.645664" pos="2552.850580" lane="e_0"/>
        <vehicle id="f3.7" speed="13.684017" pos="2531.878696" lane="e_0"/>
        <vehicle id="f3.8" speed="11.448106" pos="2439.619220" lane="e_0"/>
        <vehicle id="f3.9" speed="11.444698" pos="2304.491812" lane="e_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="f3.0" speed="12.199654" pos="2922.077588" lane="e_0"/>
        <vehicle id="f3.1" speed="12.790375" pos="2899.768673" lane="e_0"/>
        <vehicle id="f3.2" speed="13.452952" pos="2877.582529" lane="e_0"/>
        <vehicle id="f3.3" speed="11.469046" pos="2626.613334" lane="e_0"/>
        <vehicle id="f3.4" speed="11.706360" pos="2604.819982" lane="e_0"/>
        <vehicle id="f3.5" speed="10.301196" pos="2583.630732" lane="e_0"/>
        <vehicle id="f3.6" speed="10.596654" pos="2563.447234" lane="e_0"/>
        <vehicle id="f3.7" speed="12.135138" pos="2544.013834" lane="e_0"/>
        <vehicle id="f3.8" speed="11.663263" pos="2451.282484" lane="e_0"/>
        <vehicle id="f3.9" speed="10.594962" pos="2315.086774" lane="e_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="f3.0" speed="12.663366" pos="2934.740954" lane="e_0"/>
        <vehicle id="f3.1" speed="12.723794" pos="2912.492467" lane="e_0"/>
        <vehicle id="f3.2" speed="13.067118" pos="2890.649646" lane="e_0"/>
        <vehicle id="f3.3" speed="12.071499" pos="2638.684833" lane="e_0"/>
        <vehicle id="f3.4" speed="11.790468" pos="2616.610450" lane="e_0"/>
        <vehicle id="f3.5" speed="11.211617" pos="2594.842350" lane="e_0"/>
        <vehicle id="f3.6" speed="11.037274" pos="2574.484507" lane="e_0"/>
        <vehicle id="f3.7" speed="9.799555" pos="2553.813389" lane="e_0"/>
        <vehicle id="f3.8" speed="11.150073" pos="2462.432557" lane="e_0"/>
        <vehicle id="f3.9" speed="10.614895" pos="2325.701669" lane="e_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="f3.0" speed="13.125838" pos="2947.866792" lane="e_0"/>
        <vehicle id="f3.1" speed="12.305702" pos="2924.798170" lane="e_0"/>
        <vehicle id="f3.2" speed="12.835370" pos="2903.485016" lane="e_0"/>
        <vehicle id="f3.3" speed="11.388053" pos="2650.072886" lane="e_0"/>
        <vehicle id="f3.4" speed="11.694394" pos="2628.304844" lane="e_0"/>
        <vehicle id="f3.5" speed="11.899898" pos="2606.742247" lane="e_0"/>
        <vehicle id="f3.6" speed="10.804249" pos="2585.288756" lane="e_0"/>
        <vehicle id="f3.7" speed="11.635139" pos="2565.448528" lane="e_0"/>
        <vehicle id="f3.8" speed="11.892117" pos="2474.324674" lane="e_0"/>
        <vehicle id="f3.9" speed="11.204672" pos="2336.906341" lane="e_0"/>
    </timestep>
    <timestep time="240.000">
        <vehicle id="f3.0" speed="12.843443" pos="2960.710236" lane="e_0"/>
        <vehicle id="f3.1" speed="13.345330" pos="2938.143499" lane="e_0"/>
        <vehicle id="f3.2" speed="12.801246" pos="2916.286262" lane="e_0"/>
        <vehicle id="f3.3" speed="11.902188" pos="2661.975075" lane="e_0"/>
        <vehicle id="f3.4" speed="11.443288" pos="2639.748132" lane="e_0"/>
        <vehicle id="f3.5" speed="11.543015" pos="2618.285263" lane="e_0"/>
        <vehicle id="f3.6" speed="12.520677" pos="2597.809433" lane="e_0"/>
        <vehicle id="f3.7" speed="10.671270" pos="2576.119798" lane="e_0"/>
        <vehicle id="f3.8" speed="11.565542" pos="2485.890215" lane="e_0"/>
        <vehicle id="f3.9" speed="11.630301" pos="2348.536642" lane="e_0"/>
    </timestep>
    <timestep time="241.000">
        <vehicle id="f3.0" speed="11.921128" pos="2972.631364" lane="e_0"/>
        <vehicle id="f3.1" speed="13.276917" pos="2951.420417" lane="e_0"/>
        <vehicle id="f3.2" speed="13.494415" pos="2929.780677" lane="e_0"/>
        <vehicle id="f3.3" speed="11.351632" pos="2673.326706" lane="e_0"/>
        <vehicle id="f3.4" speed="11.680616" pos="2651.428748" lane="e_0"/>
        <vehicle id="f3.5" speed="12.183845" pos="2630.469107" lane="e_0"/>
        <vehicle id="f3.6" speed="10.731369" pos="2608.540802" lane="e_0"/>
        <vehicle id="f3.7" speed="11.970094" pos="2588.089892" lane="e_0"/>
        <vehicle id="f3.8" speed="12.177953" pos="2498.068168" lane="e_0"/>
        <vehicle id="f3.9" speed="11.091971" pos="2359.628612" lane="e_0"/>
    </timestep>
    <timestep time="242.000">
        <vehicle id="f3.0" speed="12.024109" pos="2984.655473" lane="e_0"/>
        <vehicle id="f3.1" speed="11.892639" pos="2963.313056" lane="e_0"/>
        <vehicle id="f3.2" speed="12.877241" pos="2942.657918" lane="e_0"/>
        <vehicle id="f3.3" speed="11.469738" pos="2684.796444" lane="e_0"/>
        <vehicle id="f3.4" speed="11.188273" pos="2662.617020" lane="e_0"/>
        <vehicle id="f3.5" speed="11.201205" pos="2641.670313" lane="e_0"/>
        <vehicle id="f3.6" speed="12.188951" pos="2620.729752" lane="e_0"/>
        <vehicle id="f3.7" speed="11.018730" pos="2599.108623" lane="e_0"/>
        <vehicle id="f3.8" speed="11.397179" pos="2509.465348" lane="e_0"/>
        <vehicle id="f3.9" speed="10.854240" pos="2370.482852" lane="e_0"/>
    </timestep>
    <timestep time="243.000">
        <vehicle id="f3.0" speed="12.464974" pos="2997.120447" lane="e_0"/>
        <vehicle id="f3.1" speed="11.894427" pos="2975.207482" lane="e_0"/>
        <vehicle id="f3.2" speed="11.189298" pos="2953.847215" lane="e_0"/>
        <vehicle id="f3.3" speed="11.892731" pos="2696.689175" lane="e_0"/>
        <vehicle id="f3.4" speed="11.585217" pos="2674.202237" lane="e_0"/>
        <vehicle id="f3.5" speed="10.798532" pos="2652.468845" lane="e_0"/>
        <vehicle id="f3.6" speed="11.269685" pos="2631.999438" lane="e_0"/>
        <vehicle id="f3.7" speed="11.796023" pos="2610.904646" lane="e_0"/>
        <vehicle id="f3.8" speed="11.129316" pos="2520.594664" lane="e_0"/>
        <vehicle id="f3.9" speed="10.879674" pos="2381.362526" lane="e_0"/>
    </timestep>
    <timestep time="244.000">
        <vehicle id="f3.1" speed="12.008215" pos="2987.215697" lane="e_0"/>
        <vehicle id="f3.2" speed="12.344831" pos="2966.192046" lane="e_0"/>
        <vehicle id="f3.3" speed="11.112386" pos="2707.801561" lane="e_0"/>
        <vehicle id="f3.4" speed="12.715280" pos="2686.917517" lane="e_0"/>
        <vehicle id="f3.5" speed="11.546737" pos="2664.015582" lane="e_0"/>
        <vehicle id="f3.6" speed="11.087612" pos="2643.087050" lane="e_0"/>
        <vehicle id="f3.7" speed="10.956270" pos="2621.860916" lane="e_0"/>
        <vehicle id="f3.8" speed="11.947628" pos="2532.542292" lane="e_0"/>
        <vehicle id="f3.9" speed="10.828948" pos="2392.191474" lane="e_0"/>
    </timestep>
    <timestep time="245.000">
        <vehicle id="f3.2" speed="11.628844" pos="2977.820890" lane="e_0"/>
        <vehicle id="f3.3" speed="12.102284" pos="2719.903844" lane="e_0"/>
        <vehicle id="f3.4" speed="11.065077" pos="2697.982594" lane="e_0"/>
        <vehicle id="f3.5" speed="12.674186" pos="2676.689768" lane="e_0"/>
        <vehicle id="f3.6" speed="11.195137" pos="2654.282187" lane="e_0"/>
        <vehicle id="f3.7" speed="11.720798" pos="2633.581714" lane="e_0"/>
        <vehicle id="f3.8" speed="12.051738" pos="2544.594030" lane="e_0"/>
        <vehicle id="f3.9" speed="10.589533" pos="2402.781007" lane="e_0"/>
    </timestep>
    <timestep time="246.000">
        <vehicle id="f3.2" speed="13.083712" pos="2990.904602" lane="e_0"/>
        <vehicle id="f3.3" speed="10.990158" pos="2730.894003" lane="e_0"/>
        <vehicle id="f3.4" speed="11.741543" pos="2709.724137" lane="e_0"/>
        <vehicle id="f3.5" speed="11.368882" pos="2688.058650" lane="e_0"/>
        <vehicle id="f3.6" speed="13.380296" pos="2667.662483" lane="e_0"/>
        <vehicle id="f3.7" speed="10.720456" pos="2644.302170" lane="e_0"/>
        <vehicle id="f3.8" speed="11.184363" pos="2555.778393" lane="e_0"/>
        <vehicle id="f3.9" speed="11.728972" pos="2414.509979" lane="e_0"/>
    </timestep>
    <timestep time="247.000">
        <vehicle id="f3.3" speed="11.173937" pos="2742.067940" lane="e_0"/>
        <vehicle id="f3.4" speed="11.447406" pos="2721.171543" lane="e_0"/>
        <vehicle id="f3.5" speed="12.251978" pos="2700.310628" lane="e_0"/>
        <vehicle id="f3.6" speed="10.911083" pos="2678.573566" lane="e_0"/>
        <vehicle id="f3.7" speed="12.139144" pos="2656.441314" lane="e_0"/>
        <vehicle id="f3.8" speed="12.048937" pos="2567.827330" lane="e_0"/>
        <vehicle id="f3.9" speed="11.734205" pos="2426.244184" lane="e_0"/>
    </timestep>
    <timestep time="248.000">
        <vehicle id="f3.3" speed="11.176511" pos="2753.244450" lane="e_0"/>
        <vehicle id="f3.4" speed="11.191387" pos="2732.362930" lane="e_0"/>
        <vehicle id="f3.5" speed="11.003135" pos="2711.313763" lane="e_0"/>
        <vehicle id="f3.6" speed="11.929713" pos="2690.503279" lane="e_0"/>
        <vehicle id="f3.7" speed="11.491431" pos="2667.932745" lane="e_0"/>
        <vehicle id="f3.8" speed="11.921630" pos="2579.748961" lane="e_0"/>
        <vehicle id="f3.9" speed="11.727359" pos="2437.971543" lane="e_0"/>
    </timestep>
    <timestep time="249.000">
        <vehicle id="f3.3" speed="11.988795" pos="2765.233246" lane="e_0"/>
        <vehicle id="f3.4" speed="11.538031" pos="2743.900961" lane="e_0"/>
        <vehicle id="f3.5" speed="11.867653" pos="2723.181416" lane="e_0"/>
        <vehicle id="f3.6" speed="10.969913" pos="2701.473192" lane="e_0"/>
        <vehicle id="f3.7" speed="12.551956" pos="2680.484701" lane="e_0"/>
        <vehicle id="f3.8" speed="10.982383" pos="2590.731344" lane="e_0"/>
        <vehicle id="f3.9" speed="11.007863" pos="2448.979407" lane="e_0"/>
    </timestep>
    <timestep time="250.000">
        <vehicle id="f3.3" speed="11.418510" pos="2776.651756" lane="e_0"/>
        <vehicle id="f3.4" speed="12.452361" pos="2756.353323" lane="e_0"/>
        <vehicle id="f3.5" speed="11.760458" pos="2734.941874" lane="e_0"/>
        <vehicle id="f3.6" speed="12.157806" pos="2713.630998" lane="e_0"/>
        <vehicle id="f3.7" speed="10.984898" pos="2691.469599" lane="e_0"/>
        <vehicle id="f3.8" speed="12.246131" pos="2602.977474" lane="e_0"/>
        <vehicle id="f3.9" speed="11.033680" pos="2460.013087" lane="e_0"/>
    </timestep>
    <timestep time="251.000">
        <vehicle id="f3.3" speed="11.175585" pos="2787.827341" lane="e_0"/>
        <vehicle id="f3.4" speed="10.864352" pos="2767.217675" lane="e_0"/>
        <vehicle id="f3.5" speed="12.771407" pos="2747.713281" lane="e_0"/>
        <vehicle id="f3.6" speed="12.304522" pos="2725.935520" lane="e_0"/>
        <vehicle id="f3.7" speed="12.623658" pos="2704.093257" lane="e_0"/>
        <vehicle id="f3.8" speed="11.268589" pos="2614.246063" lane="e_0"/>
        <vehicle id="f3.9" speed="11.711705" pos="2471.724792" lane="e_0"/>
    </timestep>
    <timestep time="252.000">
        <vehicle id="f3.3" speed="11.536221" pos="2799.363562" lane="e_0"/>
        <vehicle id="f3.4" speed="11.258032" pos="2778.475707" lane="e_0"/>
        <vehicle id="f3.5" speed="9.992143" pos="2757.705424" lane="e_0"/>
        <vehicle id="f3.6" speed="12.181034" pos="2738.116554" lane="e_0"/>
        <vehicle id="f3.7" speed="12.539002" pos="2716.632259" lane="e_0"/>
        <vehicle id="f3.8" speed="11.748128" pos="2625.994192" lane="e_0"/>
        <vehicle id="f3.9" speed="10.913253" pos="2482.638044" lane="e_0"/>
    </timestep>
    <timestep time="253.000">
        <vehicle id="f3.3" speed="12.006521" pos="2811.370084" lane="e_0"/>
        <vehicle id="f3.4" speed="10.941463" pos="2789.417170" lane="e_0"/>
        <vehicle id="f3.5" speed="10.948641" pos="2768.654065" lane="e_0"/>
        <vehicle id="f3.6" speed="10.557456" pos="2748.674010" lane="e_0"/>
        <vehicle id="f3.7" speed="11.756338" pos="2728.388598" lane="e_0"/>
        <vehicle id="f3.8" speed="11.039528" pos="2637.033719" lane="e_0"/>
        <vehicle id="f3.9" speed="11.509781" pos="2494.147826" lane="e_0"/>
    </timestep>
    <timestep time="254.000">
        <vehicle id="f3.3" speed="11.345617" pos="2822.715700" lane="e_0"/>
        <vehicle id="f3.4" speed="11.819542" pos="2801.236712" lane="e_0"/>
        <vehicle id="f3.5" speed="11.626822" pos="2780.280887" lane="e_0"/>
        <vehicle id="f3.6" speed="10.227291" pos="2758.901302" lane="e_0"/>
        <vehicle id="f3.7" speed="10.908523" pos="2739.297120" lane="e_0"/>
        <vehicle id="f3.8" speed="12.041634" pos="2649.075354" lane="e_0"/>
        <vehicle id="f3.9" speed="10.815037" pos="2504.962863" lane="e_0"/>
    </timestep>
    <timestep time="255.000">
        <vehicle id="f3.3" speed="11.237588" pos="2833.953289" lane="e_0"/>
        <vehicle id="f3.4" speed="12.135518" pos="2813.372230" lane="e_0"/>
        <vehicle id="f3.5" speed="11.443493" pos="2791.724380" lane="e_0"/>
        <vehicle id="f3.6" speed="11.620588" pos="2770.521890" lane="e_0"/>
        <vehicle id="f3.7" speed="10.236942" pos="2749.534062" lane="e_0"/>
        <vehicle id="f3.8" speed="11.808277" pos="2660.883631" lane="e_0"/>
        <vehicle id="f3.9" speed="11.660364" pos="2516.623227" lane="e_0"/>
    </timestep>
    <timestep time="256.000">
        <vehicle id="f3.3" speed="11.432678" pos="2845.385967" lane="e_0"/>
        <vehicle id="f3.4" speed="11.754642" pos="2825.126873" lane="e_0"/>
        <vehicle id="f3.5" speed="12.746498" pos="2804.470877" lane="e_0"/>
        <vehicle id="f3.6" speed="11.088019" pos="2781.609909" lane="e_0"/>
        <vehicle id="f3.7" speed="11.109670" pos="2760.643732" lane="e_0"/>
        <vehicle id="f3.8" speed="10.970732" pos="2671.854363" lane="e_0"/>
        <vehicle id="f3.9" speed="10.470125" pos="2527.093353" lane="e_0"/>
    </timestep>
    <timestep time="257.000">
        <vehicle id="f3.3" speed="11.361000" pos="2856.746967" lane="e_0"/>
        <vehicle id="f3.4" speed="10.614942" pos="2835.741815" lane="e_0"/>
        <vehicle id="f3.5" speed="11.641681" pos="2816.112558" lane="e_0"/>
        <vehicle id="f3.6" speed="12.613693" pos="2794.223603" lane="e_0"/>
        <vehicle id="f3.7" speed="11.038559" pos="2771.682292" lane="e_0"/>
        <vehicle id="f3.8" speed="12.088813" pos="2683.943176" lane="e_0"/>
        <vehicle id="f3.9" speed="10.962946" pos="2538.056299" lane="e_0"/>
    </timestep>
    <timestep time="258.000">
        <vehicle id="f3.3" speed="11.254126" pos="2868.001093" lane="e_0"/>
        <vehicle id="f3.4" speed="11.576688" pos="2847.318503" lane="e_0"/>
        <vehicle id="f3.5" speed="11.087417" pos="2827.199975" lane="e_0"/>
        <vehicle id="f3.6" speed="12.471792" pos="2806.695394" lane="e_0"/>
        <vehicle id="f3.7" speed="13.393805" pos="2785.076097" lane="e_0"/>
        <vehicle id="f3.8" speed="11.189958" pos="2695.133134" lane="e_0"/>
        <vehicle id="f3.9" speed="11.314968" pos="2549.371267" lane="e_0"/>
    </timestep>
    <timestep time="259.000">
        <vehicle id="f3.3" speed="11.756484" pos="2879.757577" lane="e_0"/>
        <vehicle id="f3.4" speed="11.261378" pos="2858.579880" lane="e_0"/>
        <vehicle id="f3.5" speed="10.859213" pos="2838.059189" lane="e_0"/>
        <vehicle id="f3.6" speed="10.724609" pos="2817.420003" lane="e_0"/>
        <vehicle id="f3.7" speed="12.692366" pos="2797.768463" lane="e_0"/>
        <vehicle id="f3.8" speed="11.369641" pos="2706.502775" lane="e_0"/>
        <vehicle id="f3.9" speed="11.734323" pos="2561.105590" lane="e_0"/>
    </timestep>
    <timestep time="260.000">
        <vehicle id="f3.3" speed="11.660194" pos="2891.417771" lane="e_0"/>
        <vehicle id="f3.4" speed="12.189935" pos="2870.769816" lane="e_0"/>
        <vehicle id="f3.5" speed="11.491768" pos="2849.550956" lane="e_0"/>
        <vehicle id="f3.6" speed="11.009769" pos="2828.429773" lane="e_0"/>
        <vehicle id="f3.7" speed="9.903658" pos="2807.672120" lane="e_0"/>
        <vehicle id="f3.8" speed="11.030330" pos="2717.533105" lane="e_0"/>
        <vehicle id="f3.9" speed="11.181625" pos="2572.287215" lane="e_0"/>
    </timestep>
    <timestep time="261.000">
        <vehicle id="f3.3" speed="12.107016" pos="2903.524788" lane="e_0"/>
        <vehicle id="f3.4" speed="11.568978" pos="2882.338794" lane="e_0"/>
        <vehicle id="f3.5" speed="11.588771" pos="2861.139727" lane="e_0"/>
        <vehicle id="f3.6" speed="11.988529" pos="2840.418301" lane="e_0"/>
        <vehicle id="f3.7" speed="11.073599" pos="2818.745719" lane="e_0"/>
        <vehicle id="f3.8" speed="11.224673" pos="2728.757778" lane="e_0"/>
        <vehicle id="f3.9" speed="10.661964" pos="2582.949179" lane="e_0"/>
    </timestep>
    <timestep time="262.000">
        <vehicle id="f3.3" speed="11.338081" pos="2914.862869" lane="e_0"/>
        <vehicle id="f3.4" speed="12.245122" pos="2894.583916" lane="e_0"/>
        <vehicle id="f3.5" speed="11.991674" pos="2873.131401" lane="e_0"/>
        <vehicle id="f3.6" speed="11.040724" pos="2851.459026" lane="e_0"/>
        <vehicle id="f3.7" speed="12.609118" pos="2831.354837" lane="e_0"/>
        <vehicle id="f3.8" speed="11.253255" pos="2740.011033" lane="e_0"/>
        <vehicle id="f3.9" speed="10.851012" pos="2593.800191" lane="e_0"/>
    </timestep>
    <timestep time="263.000">
        <vehicle id="f3.3" speed="11.940798" pos="2926.803667" lane="e_0"/>
        <vehicle id="f3.4" speed="10.967174" pos="2905.551090" lane="e_0"/>
        <vehicle id="f3.5" speed="12.643184" pos="2885.774585" lane="e_0"/>
        <vehicle id="f3.6" speed="12.363004" pos="2863.822030" lane="e_0"/>
        <vehicle id="f3.7" speed="10.433075" pos="2841.787912" lane="e_0"/>
        <vehicle id="f3.8" speed="11.021802" pos="2751.032835" lane="e_0"/>
        <vehicle id="f3.9" speed="10.483453" pos="2604.283644" lane="e_0"/>
    </timestep>
    <timestep time="264.000">
        <vehicle id="f3.3" speed="12.043493" pos="2938.847160" lane="e_0"/>
        <vehicle id="f3.4" speed="12.503698" pos="2918.054788" lane="e_0"/>
        <vehicle id="f3.5" speed="10.841249" pos="2896.615834" lane="e_0"/>
        <vehicle id="f3.6" speed="12.295323" pos="2876.117353" lane="e_0"/>
        <vehicle id="f3.7" speed="11.806374" pos="2853.594287" lane="e_0"/>
        <vehicle id="f3.8" speed="11.075543" pos="2762.108379" lane="e_0"/>
        <vehicle id="f3.9" speed="11.190015" pos="2615.473660" lane="e_0"/>
    </timestep>
    <timestep time="265.000">
        <vehicle id="f3.3" speed="11.125300" pos="2949.972460" lane="e_0"/>
        <vehicle id="f3.4" speed="11.629369" pos="2929.684157" lane="e_0"/>
        <vehicle id="f3.5" speed="11.727907" pos="2908.343741" lane="e_0"/>
        <vehicle id="f3.6" speed="11.043120" pos="2887.160473" lane="e_0"/>
        <vehicle id="f3.7" speed="12.216115" pos="2865.810402" lane="e_0"/>
        <vehicle id="f3.8" speed="11.901445" pos="2774.009824" lane="e_0"/>
        <vehicle id="f3.9" speed="11.160673" pos="2626.634332" lane="e_0"/>
    </timestep>
    <timestep time="266.000">
        <vehicle id="f3.3" speed="10.960697" pos="2960.933157" lane="e_0"/>
        <vehicle id="f3.4" speed="11.273763" pos="2940.957920" lane="e_0"/>
        <vehicle id="f3.5" speed="11.833917" pos="2920.177658" lane="e_0"/>
        <vehicle id="f3.6" speed="11.962395" pos="2899.122868" lane="e_0"/>
        <vehicle id="f3.7" speed="10.816108" pos="2876.626510" lane="e_0"/>
        <vehicle id="f3.8" speed="11.316176" pos="2785.325999" lane="e_0"/>
        <vehicle id="f3.9" speed="11.436720" pos="2638.071052" lane="e_0"/>
    </timestep>
    <timestep time="267.000">
        <vehicle id="f3.3" speed="11.270280" pos="2972.203437" lane="e_0"/>
        <vehicle id="f3.4" speed="11.188174" pos="2952.146094" lane="e_0"/>
        <vehicle id="f3.5" speed="11.681796" pos="2931.859454" lane="e_0"/>
        <vehicle id="f3.6" speed="12.366733" pos="2911.489602" lane="e_0"/>
        <vehicle id="f3.7" speed="11.844823" pos="2888.471333" lane="e_0"/>
        <vehicle id="f3.8" speed="11.410758" pos="2796.736757" lane="e_0"/>
        <vehicle id="f3.9" speed="10.806260" pos="2648.877312" lane="e_0"/>
    </timestep>
    <timestep time="268.000">
        <vehicle id="f3.3" speed="11.760784" pos="2983.964220" lane="e_0"/>
        <vehicle id="f3.4" speed="10.967392" pos="2963.113486" lane="e_0"/>
        <vehicle id="f3.5" speed="10.596997" pos="2942.456451" lane="e_0"/>
        <vehicle id="f3.6" speed="11.464489" pos="2922.954091" lane="e_0"/>
        <vehicle id="f3.7" speed="12.801739" pos="2901.273072" lane="e_0"/>
        <vehicle id="f3.8" speed="11.551722" pos="2808.288480" lane="e_0"/>
        <vehicle id="f3.9" speed="10.477010" pos="2659.354322" lane="e_0"/>
    </timestep>
    <timestep time="269.000">
        <vehicle id="f3.3" speed="12.032849" pos="2995.997069" lane="e_0"/>
        <vehicle id="f3.4" speed="12.049251" pos="2975.162737" lane="e_0"/>
        <vehicle id="f3.5" speed="11.432128" pos="2953.888579" lane="e_0"/>
        <vehicle id="f3.6" speed="9.935908" pos="2932.889999" lane="e_0"/>
        <vehicle id="f3.7" speed="12.251152" pos="2913.524224" lane="e_0"/>
        <vehicle id="f3.8" speed="11.248349" pos="2819.536829" lane="e_0"/>
        <vehicle id="f3.9" speed="11.535906" pos="2670.890227" lane="e_0"/>
    </timestep>
    <timestep time="270.000">
        <vehicle id="f3.4" speed="11.876541" pos="2987.039278" lane="e_0"/>
        <vehicle id="f3.5" speed="11.525668" pos="2965.414247" lane="e_0"/>
        <vehicle id="f3.6" speed="11.431151" pos="2944.321150" lane="e_0"/>
        <vehicle id="f3.7" speed="9.589532" pos="2923.113756" lane="e_0"/>
        <vehicle id="f3.8" speed="12.234705" pos="2831.771533" lane="e_0"/>
        <vehicle id="f3.9" speed="10.921575" pos="2681.811802" lane="e_0"/>
    </timestep>
    <timestep time="271.000">
        <vehicle id="f3.4" speed="11.898531" pos="2998.937809" lane="e_0"/>
        <vehicle id="f3.5" speed="12.455086" pos="2977.869334" lane="e_0"/>
        <vehicle id="f3.6" speed="11.832059" pos="2956.153210" lane="e_0"/>
        <vehicle id="f3.7" speed="12.147248" pos="2935.261005" lane="e_0"/>
        <vehicle id="f3.8" speed="11.072538" pos="2842.844072" lane="e_0"/>
        <vehicle id="f3.9" speed="10.538559" pos="2692.350360" lane="e_0"/>
    </timestep>
    <timestep time="272.000">
        <vehicle id="f3.5" speed="11.653200" pos="2989.522534" lane="e_0"/>
        <vehicle id="f3.6" speed="12.800669" pos="2968.953879" lane="e_0"/>
        <vehicle id="f3.7" speed="11.316276" pos="2946.577281" lane="e_0"/>
        <vehicle id="f3.8" speed="11.657199" pos="2854.501270" lane="e_0"/>
        <vehicle id="f3.9" speed="11.109682" pos="2703.460042" lane="e_0"/>
    </timestep>
    <timestep time="273.000">
        <vehicle id="f3.6" speed="11.972185" pos="2980.926063" lane="e_0"/>
        <vehicle id="f3.7" speed="12.714486" pos="2959.291767" lane="e_0"/>
        <vehicle id="f3.8" speed="12.095183" pos="2866.596454" lane="e_0"/>
        <vehicle id="f3.9" speed="10.946163" pos="2714.406205" lane="e_0"/>
    </timestep>
    <timestep time="274.000">
        <vehicle id="f3.6" speed="13.411298" pos="2994.337361" lane="e_0"/>
        <vehicle id="f3.7" speed="12.370753" pos="2971.662520" lane="e_0"/>
        <vehicle id="f3.8" speed="11.698527" pos="2878.294981" lane="e_0"/>
        <vehicle id="f3.9" speed="11.009725" pos="2725.415930" lane="e_0"/>
    </timestep>
    <timestep time="275.000">
        <vehicle id="f3.7" speed="13.580907" pos="2985.243428" lane="e_0"/>
        <vehicle id="f3.8" speed="11.618852" pos="2889.913833" lane="e_0"/>
        <vehicle id="f3.9" speed="11.526588" pos="2736.942517" lane="e_0"/>
    </timestep>
    <timestep time="276.000">
        <vehicle id="f3.8" speed="11.410950" pos="2901.324783" lane="e_0"/>
        <vehicle id="f3.9" speed="10.979098" pos="2747.921616" lane="e_0"/>
    </timestep>
    <timestep time="277.000">
        <vehicle id="f3.8" speed="11.834222" pos="2913.159005" lane="e_0"/>
        <vehicle id="f3.9" speed="11.385970" pos="2759.307585" lane="e_0"/>
    </timestep>
    <timestep time="278.000">
        <vehicle id="f3.8" speed="11.490582" pos="2924.649587" lane="e_0"/>
        <vehicle id="f3.9" speed="10.698834" pos="2770.006419" lane="e_0"/>
    </timestep>
    <timestep time="279.000">
        <vehicle id="f3.8" speed="11.694704" pos="2936.344291" lane="e_0"/>
        <vehicle id="f3.9" speed="11.332190" pos="2781.338610" lane="e_0"/>
    </timestep>
    <timestep time="280.000">
        <vehicle id="f3.8" speed="10.978268" pos="2947.322559" lane="e_0"/>
        <vehicle id="f3.9" speed="11.143875" pos="2792.482485" lane="e_0"/>
    </timestep>
    <timestep time="281.000">
        <vehicle id="f3.8" speed="12.063470" pos="2959.386029" lane="e_0"/>
        <vehicle id="f3.9" speed="11.720554" pos="2804.203039" lane="e_0"/>
    </timestep>
    <timestep time="282.000">
        <vehicle id="f3.8" speed="11.653947" pos="2971.039976" lane="e_0"/>
        <vehicle id="f3.9" speed="11.641480" pos="2815.844519" lane="e_0"/>
    </timestep>
    <timestep time="283.000">
        <vehicle id="f3.8" speed="11.373331" pos="2982.413307" lane="e_0"/>
        <vehicle id="f3.9" speed="11.225419" pos="2827.069938" lane="e_0"/>
    </timestep>
    <timestep time="284.000">
        <vehicle id="f3.8" speed="11.743716" pos="2994.157024" lane="e_0"/>
        <vehicle id="f3.9" speed="11.111741" pos="2838.181679" lane="e_0"/>
    </timestep>
    <timestep time="285.000">
        <vehicle id="f3.9" speed="10.955634" pos="2849.137313" lane="e_0"/>
    </timestep>
    <timestep time="286.000">
        <vehicle id="f3.9" speed="10.797207" pos="2859.934520" lane="e_0"/>
    </timestep>
    <timestep time="287.000">
        <vehicle id="f3.9" speed="11.356500" pos="2871.291020" lane="e_0"/>
    </timestep>
    <timestep time="288.000">
        <vehicle id="f3.9" speed="10.881582" pos="2882.172602" lane="e_0"/>
    </timestep>
    <timestep time="289.000">
        <vehicle id="f3.9" speed="10.832185" pos="2893.004786" lane="e_0"/>
    </timestep>
    <timestep time="290.000">
        <vehicle id="f3.9" speed="10.751484" pos="2903.756270" lane="e_0"/>
    </timestep>
    <timestep time="291.000">
        <vehicle id="f3.9" speed="10.617502" pos="2914.373772" lane="e_0"/>
    </timestep>
    <timestep time="292.000">
        <vehicle id="f3.9" speed="10.497218" pos="2924.870990" lane="e_0"/>
    </timestep>
    <timestep time="293.000">
        <vehicle id="f3.9" speed="10.721855" pos="2935.592845" lane="e_0"/>
    </timestep>
    <timestep time="294.000">
        <vehicle id="f3.9" speed="10.555497" pos="2946.148341" lane="e_0"/>
    </timestep>
    <timestep time="295.000">
        <vehicle id="f3.9" speed="11.684157" pos="2957.832498" lane="e_0"/>
    </timestep>
    <timestep time="296.000">
        <vehicle id="f3.9" speed="10.794090" pos="2968.626588" lane="e_0"/>
    </timestep>
    <timestep time="297.000">
        <vehicle id="f3.9" speed="11.111002" pos="2979.737590" lane="e_0"/>
    </timestep>
    <timestep time="298.000">
        <vehicle id="f3.9" speed="10.761751" pos="2990.499341" lane="e_0"/>
    </timestep>
    <timestep time="299.000"/>
</fcd-export>
