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
        <vehicle id="f.2" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="f.0" speed="13.754745" pos="59.285399" lane="e_0"/>
        <vehicle id="f.1" speed="7.950121" pos="23.707970" lane="e_0"/>
        <vehicle id="f.2" speed="1.725095" pos="6.825095" lane="e_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="f.0" speed="14.117386" pos="73.402785" lane="e_0"/>
        <vehicle id="f.1" speed="9.962376" pos="33.670346" lane="e_0"/>
        <vehicle id="f.2" speed="3.588937" pos="10.414032" lane="e_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="f.0" speed="14.379530" pos="87.782315" lane="e_0"/>
        <vehicle id="f.1" speed="12.484041" pos="46.154387" lane="e_0"/>
        <vehicle id="f.2" speed="5.050678" pos="15.464709" lane="e_0"/>
        <vehicle id="f.3" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="f.0" speed="14.304847" pos="102.087161" lane="e_0"/>
        <vehicle id="f.1" speed="12.144298" pos="58.298685" lane="e_0"/>
        <vehicle id="f.2" speed="7.590621" pos="23.055330" lane="e_0"/>
        <vehicle id="f.3" speed="1.933144" pos="7.033144" lane="e_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="f.0" speed="14.324217" pos="116.411379" lane="e_0"/>
        <vehicle id="f.1" speed="12.209467" pos="70.508153" lane="e_0"/>
        <vehicle id="f.2" speed="8.969870" pos="32.025200" lane="e_0"/>
        <vehicle id="f.3" speed="3.461544" pos="10.494687" lane="e_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="f.0" speed="13.569487" pos="129.980866" lane="e_0"/>
        <vehicle id="f.1" speed="12.517436" pos="83.025588" lane="e_0"/>
        <vehicle id="f.2" speed="10.862263" pos="42.887463" lane="e_0"/>
        <vehicle id="f.3" speed="5.753811" pos="16.248498" lane="e_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="f.0" speed="14.681257" pos="144.662123" lane="e_0"/>
        <vehicle id="f.1" speed="12.640696" pos="95.666285" lane="e_0"/>
        <vehicle id="f.2" speed="12.468410" pos="55.355873" lane="e_0"/>
        <vehicle id="f.3" speed="8.146972" pos="24.395471" lane="e_0"/>
        <vehicle id="f.4" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="f.0" speed="13.479833" pos="158.141956" lane="e_0"/>
        <vehicle id="f.1" speed="12.994217" pos="108.660502" lane="e_0"/>
        <vehicle id="f.2" speed="13.143864" pos="68.499737" lane="e_0"/>
        <vehicle id="f.3" speed="10.316273" pos="34.711743" lane="e_0"/>
        <vehicle id="f.4" speed="2.431812" pos="7.531812" lane="e_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="f.0" speed="14.560403" pos="172.702359" lane="e_0"/>
        <vehicle id="f.1" speed="12.498238" pos="121.158740" lane="e_0"/>
        <vehicle id="f.2" speed="12.780550" pos="81.280288" lane="e_0"/>
        <vehicle id="f.3" speed="12.572978" pos="47.284722" lane="e_0"/>
        <vehicle id="f.4" speed="4.741741" pos="12.273553" lane="e_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="f.0" speed="14.505063" pos="187.207421" lane="e_0"/>
        <vehicle id="f.1" speed="12.289896" pos="133.448636" lane="e_0"/>
        <vehicle id="f.2" speed="13.720650" pos="95.000938" lane="e_0"/>
        <vehicle id="f.3" speed="13.983493" pos="61.268214" lane="e_0"/>
        <vehicle id="f.4" speed="7.226012" pos="19.499565" lane="e_0"/>
        <vehicle id="f.5" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="f.0" speed="13.854836" pos="201.062258" lane="e_0"/>
        <vehicle id="f.1" speed="12.102759" pos="145.551395" lane="e_0"/>
        <vehicle id="f.2" speed="13.259361" pos="108.260300" lane="e_0"/>
        <vehicle id="f.3" speed="14.139612" pos="75.407826" lane="e_0"/>
        <vehicle id="f.4" speed="8.610443" pos="28.110008" lane="e_0"/>
        <vehicle id="f.5" speed="1.352077" pos="6.452077" lane="e_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="f.0" speed="14.323278" pos="215.385536" lane="e_0"/>
        <vehicle id="f.1" speed="12.392644" pos="157.944039" lane="e_0"/>
        <vehicle id="f.2" speed="13.280367" pos="121.540667" lane="e_0"/>
        <vehicle id="f.3" speed="14.819784" pos="90.227610" lane="e_0"/>
        <vehicle id="f.4" speed="9.969067" pos="38.079075" lane="e_0"/>
        <vehicle id="f.5" speed="3.713713" pos="10.165790" lane="e_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="f.0" speed="13.889269" pos="229.274805" lane="e_0"/>
        <vehicle id="f.1" speed="12.835605" pos="170.779644" lane="e_0"/>
        <vehicle id="f.2" speed="13.998267" pos="135.538933" lane="e_0"/>
        <vehicle id="f.3" speed="14.676209" pos="104.903819" lane="e_0"/>
        <vehicle id="f.4" speed="11.858267" pos="49.937341" lane="e_0"/>
        <vehicle id="f.5" speed="5.107174" pos="15.272964" lane="e_0"/>
        <vehicle id="f.6" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="f.0" speed="14.636334" pos="243.911139" lane="e_0"/>
        <vehicle id="f.1" speed="12.800316" pos="183.579960" lane="e_0"/>
        <vehicle id="f.2" speed="12.744506" pos="148.283439" lane="e_0"/>
        <vehicle id="f.3" speed="14.630684" pos="119.534503" lane="e_0"/>
        <vehicle id="f.4" speed="13.870149" pos="63.807491" lane="e_0"/>
        <vehicle id="f.5" speed="7.595350" pos="22.868314" lane="e_0"/>
        <vehicle id="f.6" speed="1.862709" pos="6.962709" lane="e_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="f.0" speed="14.454079" pos="258.365218" lane="e_0"/>
        <vehicle id="f.1" speed="12.798125" pos="196.378085" lane="e_0"/>
        <vehicle id="f.2" speed="13.973559" pos="162.256998" lane="e_0"/>
        <vehicle id="f.3" speed="14.934704" pos="134.469206" lane="e_0"/>
        <vehicle id="f.4" speed="13.372428" pos="77.179919" lane="e_0"/>
        <vehicle id="f.5" speed="9.737951" pos="32.606265" lane="e_0"/>
        <vehicle id="f.6" speed="4.085660" pos="11.048369" lane="e_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="f.0" speed="14.447323" pos="272.812541" lane="e_0"/>
        <vehicle id="f.1" speed="12.150706" pos="208.528791" lane="e_0"/>
        <vehicle id="f.2" speed="13.484270" pos="175.741267" lane="e_0"/>
        <vehicle id="f.3" speed="14.239053" pos="148.708259" lane="e_0"/>
        <vehicle id="f.4" speed="13.804192" pos="90.984111" lane="e_0"/>
        <vehicle id="f.5" speed="10.875922" pos="43.482186" lane="e_0"/>
        <vehicle id="f.6" speed="5.612469" pos="16.660838" lane="e_0"/>
        <vehicle id="f.7" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="f.0" speed="13.962879" pos="286.775420" lane="e_0"/>
        <vehicle id="f.1" speed="12.490659" pos="221.019451" lane="e_0"/>
        <vehicle id="f.2" speed="13.559728" pos="189.300996" lane="e_0"/>
        <vehicle id="f.3" speed="13.730267" pos="162.438527" lane="e_0"/>
        <vehicle id="f.4" speed="14.279868" pos="105.263979" lane="e_0"/>
        <vehicle id="f.5" speed="11.149030" pos="54.631216" lane="e_0"/>
        <vehicle id="f.6" speed="8.076334" pos="24.737172" lane="e_0"/>
        <vehicle id="f.7" speed="1.461800" pos="6.561800" lane="e_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="f.0" speed="13.910602" pos="300.686022" lane="e_0"/>
        <vehicle id="f.1" speed="11.830610" pos="232.850060" lane="e_0"/>
        <vehicle id="f.2" speed="13.393972" pos="202.694967" lane="e_0"/>
        <vehicle id="f.3" speed="14.457529" pos="176.896056" lane="e_0"/>
        <vehicle id="f.4" speed="13.386894" pos="118.650873" lane="e_0"/>
        <vehicle id="f.5" speed="10.950080" pos="65.581296" lane="e_0"/>
        <vehicle id="f.6" speed="9.540354" pos="34.277526" lane="e_0"/>
        <vehicle id="f.7" speed="3.316051" pos="9.877851" lane="e_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="f.0" speed="13.460468" pos="314.146490" lane="e_0"/>
        <vehicle id="f.1" speed="12.647771" pos="245.497831" lane="e_0"/>
        <vehicle id="f.2" speed="13.500052" pos="216.195019" lane="e_0"/>
        <vehicle id="f.3" speed="14.200730" pos="191.096786" lane="e_0"/>
        <vehicle id="f.4" speed="13.401540" pos="132.052413" lane="e_0"/>
        <vehicle id="f.5" speed="11.410606" pos="76.991903" lane="e_0"/>
        <vehicle id="f.6" speed="11.534131" pos="45.811658" lane="e_0"/>
        <vehicle id="f.7" speed="5.055688" pos="14.933539" lane="e_0"/>
        <vehicle id="f.8" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="f.0" speed="13.708099" pos="327.854588" lane="e_0"/>
        <vehicle id="f.1" speed="12.667418" pos="258.165249" lane="e_0"/>
        <vehicle id="f.2" speed="13.108574" pos="229.303593" lane="e_0"/>
        <vehicle id="f.3" speed="14.362761" pos="205.459546" lane="e_0"/>
        <vehicle id="f.4" speed="13.383608" pos="145.436021" lane="e_0"/>
        <vehicle id="f.5" speed="11.359087" pos="88.350990" lane="e_0"/>
        <vehicle id="f.6" speed="12.987534" pos="58.799191" lane="e_0"/>
        <vehicle id="f.7" speed="7.172593" pos="22.106132" lane="e_0"/>
        <vehicle id="f.8" speed="1.975971" pos="7.075971" lane="e_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="f.0" speed="14.668027" pos="342.522616" lane="e_0"/>
        <vehicle id="f.1" speed="12.525126" pos="270.690376" lane="e_0"/>
        <vehicle id="f.2" speed="13.156525" pos="242.460117" lane="e_0"/>
        <vehicle id="f.3" speed="12.743371" pos="218.202917" lane="e_0"/>
        <vehicle id="f.4" speed="13.211733" pos="158.647755" lane="e_0"/>
        <vehicle id="f.5" speed="11.342959" pos="99.693949" lane="e_0"/>
        <vehicle id="f.6" speed="13.350407" pos="72.149599" lane="e_0"/>
        <vehicle id="f.7" speed="9.324670" pos="31.430802" lane="e_0"/>
        <vehicle id="f.8" speed="3.713678" pos="10.789649" lane="e_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="f.0" speed="14.163284" pos="356.685900" lane="e_0"/>
        <vehicle id="f.1" speed="12.267167" pos="282.957543" lane="e_0"/>
        <vehicle id="f.2" speed="13.673987" pos="256.134104" lane="e_0"/>
        <vehicle id="f.3" speed="13.649020" pos="231.851937" lane="e_0"/>
        <vehicle id="f.4" speed="13.425764" pos="172.073519" lane="e_0"/>
        <vehicle id="f.5" speed="10.772097" pos="110.466047" lane="e_0"/>
        <vehicle id="f.6" speed="13.311978" pos="85.461577" lane="e_0"/>
        <vehicle id="f.7" speed="11.790931" pos="43.221733" lane="e_0"/>
        <vehicle id="f.8" speed="5.200150" pos="15.989799" lane="e_0"/>
        <vehicle id="f.9" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="f.0" speed="13.889940" pos="370.575840" lane="e_0"/>
        <vehicle id="f.1" speed="11.965557" pos="294.923101" lane="e_0"/>
        <vehicle id="f.2" speed="12.806237" pos="268.940341" lane="e_0"/>
        <vehicle id="f.3" speed="13.736772" pos="245.588709" lane="e_0"/>
        <vehicle id="f.4" speed="14.291854" pos="186.365373" lane="e_0"/>
        <vehicle id="f.5" speed="10.267347" pos="120.733394" lane="e_0"/>
        <vehicle id="f.6" speed="11.862517" pos="97.324094" lane="e_0"/>
        <vehicle id="f.7" speed="11.679042" pos="54.900775" lane="e_0"/>
        <vehicle id="f.8" speed="6.625776" pos="22.615576" lane="e_0"/>
        <vehicle id="f.9" speed="2.382245" pos="7.482245" lane="e_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="f.0" speed="14.273818" pos="384.849658" lane="e_0"/>
        <vehicle id="f.1" speed="11.995644" pos="306.918745" lane="e_0"/>
        <vehicle id="f.2" speed="13.366847" pos="282.307188" lane="e_0"/>
        <vehicle id="f.3" speed="13.300264" pos="258.888973" lane="e_0"/>
        <vehicle id="f.4" speed="14.309755" pos="200.675128" lane="e_0"/>
        <vehicle id="f.5" speed="10.686374" pos="131.419768" lane="e_0"/>
        <vehicle id="f.6" speed="10.953447" pos="108.277541" lane="e_0"/>
        <vehicle id="f.7" speed="12.291374" pos="67.192148" lane="e_0"/>
        <vehicle id="f.8" speed="8.593443" pos="31.209019" lane="e_0"/>
        <vehicle id="f.9" speed="3.800351" pos="11.282595" lane="e_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="f.0" speed="14.187983" pos="399.037641" lane="e_0"/>
        <vehicle id="f.1" speed="12.884342" pos="319.803087" lane="e_0"/>
        <vehicle id="f.10" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="12.543777" pos="294.850965" lane="e_0"/>
        <vehicle id="f.3" speed="12.972573" pos="271.861546" lane="e_0"/>
        <vehicle id="f.4" speed="13.799356" pos="214.474484" lane="e_0"/>
        <vehicle id="f.5" speed="10.246818" pos="141.666587" lane="e_0"/>
        <vehicle id="f.6" speed="11.704315" pos="119.981856" lane="e_0"/>
        <vehicle id="f.7" speed="11.089516" pos="78.281665" lane="e_0"/>
        <vehicle id="f.8" speed="10.174197" pos="41.383216" lane="e_0"/>
        <vehicle id="f.9" speed="5.798598" pos="17.081193" lane="e_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="f.0" speed="13.626625" pos="412.664266" lane="e_0"/>
        <vehicle id="f.1" speed="12.600310" pos="332.403397" lane="e_0"/>
        <vehicle id="f.10" speed="2.395100" pos="7.495100" lane="e_0"/>
        <vehicle id="f.2" speed="13.764698" pos="308.615664" lane="e_0"/>
        <vehicle id="f.3" speed="13.319644" pos="285.181190" lane="e_0"/>
        <vehicle id="f.4" speed="13.730378" pos="228.204862" lane="e_0"/>
        <vehicle id="f.5" speed="11.122136" pos="152.788722" lane="e_0"/>
        <vehicle id="f.6" speed="10.619037" pos="130.600893" lane="e_0"/>
        <vehicle id="f.7" speed="11.728561" pos="90.010226" lane="e_0"/>
        <vehicle id="f.8" speed="12.297735" pos="53.680951" lane="e_0"/>
        <vehicle id="f.9" speed="7.356328" pos="24.437521" lane="e_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="f.0" speed="13.969967" pos="426.634233" lane="e_0"/>
        <vehicle id="f.1" speed="12.864641" pos="345.268038" lane="e_0"/>
        <vehicle id="f.10" speed="4.669446" pos="12.164546" lane="e_0"/>
        <vehicle id="f.2" speed="12.720460" pos="321.336123" lane="e_0"/>
        <vehicle id="f.3" speed="14.157828" pos="299.339019" lane="e_0"/>
        <vehicle id="f.4" speed="14.183853" pos="242.388715" lane="e_0"/>
        <vehicle id="f.5" speed="11.248819" pos="164.037541" lane="e_0"/>
        <vehicle id="f.6" speed="12.014296" pos="142.615190" lane="e_0"/>
        <vehicle id="f.7" speed="12.052597" pos="102.062823" lane="e_0"/>
        <vehicle id="f.8" speed="11.832008" pos="65.512959" lane="e_0"/>
        <vehicle id="f.9" speed="9.539240" pos="33.976761" lane="e_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="f.0" speed="13.617401" pos="440.251634" lane="e_0"/>
        <vehicle id="f.1" speed="12.427412" pos="357.695450" lane="e_0"/>
        <vehicle id="f.10" speed="7.159488" pos="19.324034" lane="e_0"/>
        <vehicle id="f.11" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="13.667369" pos="335.003493" lane="e_0"/>
        <vehicle id="f.3" speed="13.002398" pos="312.341416" lane="e_0"/>
        <vehicle id="f.4" speed="13.087950" pos="255.476665" lane="e_0"/>
        <vehicle id="f.5" speed="11.255781" pos="175.293322" lane="e_0"/>
        <vehicle id="f.6" speed="10.946241" pos="153.561430" lane="e_0"/>
        <vehicle id="f.7" speed="11.567371" pos="113.630193" lane="e_0"/>
        <vehicle id="f.8" speed="11.996520" pos="77.509479" lane="e_0"/>
        <vehicle id="f.9" speed="11.378024" pos="45.354785" lane="e_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="f.0" speed="13.982944" pos="454.234578" lane="e_0"/>
        <vehicle id="f.1" speed="12.987967" pos="370.683418" lane="e_0"/>
        <vehicle id="f.10" speed="9.200128" pos="28.524162" lane="e_0"/>
        <vehicle id="f.11" speed="1.569303" pos="6.669303" lane="e_0"/>
        <vehicle id="f.2" speed="12.374155" pos="347.377648" lane="e_0"/>
        <vehicle id="f.3" speed="13.077397" pos="325.418813" lane="e_0"/>
        <vehicle id="f.4" speed="13.444930" pos="268.921594" lane="e_0"/>
        <vehicle id="f.5" speed="11.387332" pos="186.680654" lane="e_0"/>
        <vehicle id="f.6" speed="11.655067" pos="165.216497" lane="e_0"/>
        <vehicle id="f.7" speed="12.297006" pos="125.927200" lane="e_0"/>
        <vehicle id="f.8" speed="12.262434" pos="89.771913" lane="e_0"/>
        <vehicle id="f.9" speed="11.791756" pos="57.146541" lane="e_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="f.0" speed="13.762658" pos="467.997236" lane="e_0"/>
        <vehicle id="f.1" speed="12.247083" pos="382.930500" lane="e_0"/>
        <vehicle id="f.10" speed="11.090722" pos="39.614884" lane="e_0"/>
        <vehicle id="f.11" speed="2.944611" pos="9.613914" lane="e_0"/>
        <vehicle id="f.2" speed="13.572405" pos="360.950053" lane="e_0"/>
        <vehicle id="f.3" speed="11.791734" pos="337.210548" lane="e_0"/>
        <vehicle id="f.4" speed="13.798096" pos="282.719691" lane="e_0"/>
        <vehicle id="f.5" speed="11.400022" pos="198.080677" lane="e_0"/>
        <vehicle id="f.6" speed="11.559120" pos="176.775617" lane="e_0"/>
        <vehicle id="f.7" speed="12.291392" pos="138.218592" lane="e_0"/>
        <vehicle id="f.8" speed="12.274500" pos="102.046413" lane="e_0"/>
        <vehicle id="f.9" speed="11.602891" pos="68.749432" lane="e_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="f.0" speed="13.547086" pos="481.544322" lane="e_0"/>
        <vehicle id="f.1" speed="12.744486" pos="395.674986" lane="e_0"/>
        <vehicle id="f.10" speed="12.614033" pos="52.228917" lane="e_0"/>
        <vehicle id="f.11" speed="5.141770" pos="14.755685" lane="e_0"/>
        <vehicle id="f.12" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="11.800886" pos="372.750938" lane="e_0"/>
        <vehicle id="f.3" speed="13.938643" pos="351.149190" lane="e_0"/>
        <vehicle id="f.4" speed="14.066477" pos="296.786167" lane="e_0"/>
        <vehicle id="f.5" speed="11.091850" pos="209.172527" lane="e_0"/>
        <vehicle id="f.6" speed="11.857789" pos="188.633406" lane="e_0"/>
        <vehicle id="f.7" speed="11.725496" pos="149.944087" lane="e_0"/>
        <vehicle id="f.8" speed="12.634367" pos="114.680781" lane="e_0"/>
        <vehicle id="f.9" speed="10.913026" pos="79.662458" lane="e_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="f.0" speed="13.504664" pos="495.048986" lane="e_0"/>
        <vehicle id="f.1" speed="12.557794" pos="408.232780" lane="e_0"/>
        <vehicle id="f.10" speed="13.368855" pos="65.597772" lane="e_0"/>
        <vehicle id="f.11" speed="7.371598" pos="22.127282" lane="e_0"/>
        <vehicle id="f.12" speed="2.548586" pos="7.648586" lane="e_0"/>
        <vehicle id="f.2" speed="13.585720" pos="386.336658" lane="e_0"/>
        <vehicle id="f.3" speed="12.292288" pos="363.441478" lane="e_0"/>
        <vehicle id="f.4" speed="13.562708" pos="310.348875" lane="e_0"/>
        <vehicle id="f.5" speed="11.478927" pos="220.651453" lane="e_0"/>
        <vehicle id="f.6" speed="11.699610" pos="200.333016" lane="e_0"/>
        <vehicle id="f.7" speed="12.265585" pos="162.209672" lane="e_0"/>
        <vehicle id="f.8" speed="11.833667" pos="126.514448" lane="e_0"/>
        <vehicle id="f.9" speed="11.639808" pos="91.302266" lane="e_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="f.1" speed="12.324928" pos="420.557708" lane="e_0"/>
        <vehicle id="f.10" speed="12.591662" pos="78.189434" lane="e_0"/>
        <vehicle id="f.11" speed="9.590103" pos="31.717385" lane="e_0"/>
        <vehicle id="f.12" speed="4.948931" pos="12.597517" lane="e_0"/>
        <vehicle id="f.2" speed="12.411598" pos="398.748256" lane="e_0"/>
        <vehicle id="f.3" speed="13.378824" pos="376.820303" lane="e_0"/>
        <vehicle id="f.4" speed="13.691738" pos="324.040614" lane="e_0"/>
        <vehicle id="f.5" speed="10.627142" pos="231.278595" lane="e_0"/>
        <vehicle id="f.6" speed="10.889658" pos="211.222674" lane="e_0"/>
        <vehicle id="f.7" speed="11.683838" pos="173.893511" lane="e_0"/>
        <vehicle id="f.8" speed="12.527004" pos="139.041452" lane="e_0"/>
        <vehicle id="f.9" speed="11.458548" pos="102.760814" lane="e_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="f.1" speed="12.752218" pos="433.309926" lane="e_0"/>
        <vehicle id="f.10" speed="12.368013" pos="90.557448" lane="e_0"/>
        <vehicle id="f.11" speed="12.175680" pos="43.893065" lane="e_0"/>
        <vehicle id="f.12" speed="7.084785" pos="19.682302" lane="e_0"/>
        <vehicle id="f.13" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="12.571303" pos="411.319560" lane="e_0"/>
        <vehicle id="f.3" speed="12.234375" pos="389.054678" lane="e_0"/>
        <vehicle id="f.4" speed="13.996915" pos="338.037529" lane="e_0"/>
        <vehicle id="f.5" speed="10.249635" pos="241.528231" lane="e_0"/>
        <vehicle id="f.6" speed="10.108051" pos="221.330725" lane="e_0"/>
        <vehicle id="f.7" speed="11.454395" pos="185.347906" lane="e_0"/>
        <vehicle id="f.8" speed="12.964361" pos="152.005813" lane="e_0"/>
        <vehicle id="f.9" speed="10.710475" pos="113.471289" lane="e_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="f.1" speed="11.838353" pos="445.148279" lane="e_0"/>
        <vehicle id="f.10" speed="11.589636" pos="102.147084" lane="e_0"/>
        <vehicle id="f.11" speed="13.159123" pos="57.052188" lane="e_0"/>
        <vehicle id="f.12" speed="8.839828" pos="28.522131" lane="e_0"/>
        <vehicle id="f.13" speed="1.396433" pos="6.496433" lane="e_0"/>
        <vehicle id="f.2" speed="12.324624" pos="423.644183" lane="e_0"/>
        <vehicle id="f.3" speed="12.339877" pos="401.394555" lane="e_0"/>
        <vehicle id="f.4" speed="13.273263" pos="351.310792" lane="e_0"/>
        <vehicle id="f.5" speed="11.507983" pos="253.036214" lane="e_0"/>
        <vehicle id="f.6" speed="10.315851" pos="231.646576" lane="e_0"/>
        <vehicle id="f.7" speed="11.697518" pos="197.045423" lane="e_0"/>
        <vehicle id="f.8" speed="12.511720" pos="164.517533" lane="e_0"/>
        <vehicle id="f.9" speed="11.663520" pos="125.134809" lane="e_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="f.1" speed="12.720218" pos="457.868497" lane="e_0"/>
        <vehicle id="f.10" speed="12.512129" pos="114.659213" lane="e_0"/>
        <vehicle id="f.11" speed="12.988519" pos="70.040707" lane="e_0"/>
        <vehicle id="f.12" speed="10.260050" pos="38.782181" lane="e_0"/>
        <vehicle id="f.13" speed="2.969449" pos="9.465882" lane="e_0"/>
        <vehicle id="f.2" speed="11.394791" pos="435.038974" lane="e_0"/>
        <vehicle id="f.3" speed="12.474437" pos="413.868992" lane="e_0"/>
        <vehicle id="f.4" speed="13.782015" pos="365.092807" lane="e_0"/>
        <vehicle id="f.5" speed="11.148602" pos="264.184816" lane="e_0"/>
        <vehicle id="f.6" speed="11.130145" pos="242.776721" lane="e_0"/>
        <vehicle id="f.7" speed="11.066178" pos="208.111601" lane="e_0"/>
        <vehicle id="f.8" speed="12.126166" pos="176.643699" lane="e_0"/>
        <vehicle id="f.9" speed="11.160814" pos="136.295623" lane="e_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="f.1" speed="12.247424" pos="470.115920" lane="e_0"/>
        <vehicle id="f.10" speed="12.142163" pos="126.801376" lane="e_0"/>
        <vehicle id="f.11" speed="12.969859" pos="83.010566" lane="e_0"/>
        <vehicle id="f.12" speed="11.748147" pos="50.530328" lane="e_0"/>
        <vehicle id="f.13" speed="5.382344" pos="14.848226" lane="e_0"/>
        <vehicle id="f.14" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="13.545908" pos="448.584883" lane="e_0"/>
        <vehicle id="f.3" speed="11.596786" pos="425.465778" lane="e_0"/>
        <vehicle id="f.4" speed="13.065916" pos="378.158723" lane="e_0"/>
        <vehicle id="f.5" speed="10.384680" pos="274.569496" lane="e_0"/>
        <vehicle id="f.6" speed="11.650095" pos="254.426816" lane="e_0"/>
        <vehicle id="f.7" speed="12.204607" pos="220.316208" lane="e_0"/>
        <vehicle id="f.8" speed="11.919360" pos="188.563058" lane="e_0"/>
        <vehicle id="f.9" speed="11.448748" pos="147.744372" lane="e_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="f.1" speed="12.959094" pos="483.075014" lane="e_0"/>
        <vehicle id="f.10" speed="11.123126" pos="137.924502" lane="e_0"/>
        <vehicle id="f.11" speed="13.085679" pos="96.096245" lane="e_0"/>
        <vehicle id="f.12" speed="13.573308" pos="64.103636" lane="e_0"/>
        <vehicle id="f.13" speed="7.642625" pos="22.490851" lane="e_0"/>
        <vehicle id="f.14" speed="1.717286" pos="6.817286" lane="e_0"/>
        <vehicle id="f.2" speed="12.759608" pos="461.344490" lane="e_0"/>
        <vehicle id="f.3" speed="13.739710" pos="439.205488" lane="e_0"/>
        <vehicle id="f.4" speed="14.254832" pos="392.413555" lane="e_0"/>
        <vehicle id="f.5" speed="10.840112" pos="285.409608" lane="e_0"/>
        <vehicle id="f.6" speed="10.249482" pos="264.676298" lane="e_0"/>
        <vehicle id="f.7" speed="11.390521" pos="231.706729" lane="e_0"/>
        <vehicle id="f.8" speed="11.867361" pos="200.430420" lane="e_0"/>
        <vehicle id="f.9" speed="11.615774" pos="159.360146" lane="e_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="f.1" speed="12.538154" pos="495.613169" lane="e_0"/>
        <vehicle id="f.10" speed="11.300573" pos="149.225075" lane="e_0"/>
        <vehicle id="f.11" speed="13.705606" pos="109.801851" lane="e_0"/>
        <vehicle id="f.12" speed="13.373339" pos="77.476975" lane="e_0"/>
        <vehicle id="f.13" speed="8.975667" pos="31.466519" lane="e_0"/>
        <vehicle id="f.14" speed="4.238943" pos="11.056229" lane="e_0"/>
        <vehicle id="f.2" speed="12.322018" pos="473.666508" lane="e_0"/>
        <vehicle id="f.3" speed="13.191442" pos="452.396929" lane="e_0"/>
        <vehicle id="f.4" speed="13.954319" pos="406.367873" lane="e_0"/>
        <vehicle id="f.5" speed="10.876249" pos="296.285857" lane="e_0"/>
        <vehicle id="f.6" speed="11.491277" pos="276.167575" lane="e_0"/>
        <vehicle id="f.7" speed="12.197658" pos="243.904387" lane="e_0"/>
        <vehicle id="f.8" speed="12.920600" pos="213.351020" lane="e_0"/>
        <vehicle id="f.9" speed="11.638793" pos="170.998938" lane="e_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="f.10" speed="12.220770" pos="161.445846" lane="e_0"/>
        <vehicle id="f.11" speed="13.039363" pos="122.841214" lane="e_0"/>
        <vehicle id="f.12" speed="13.282152" pos="90.759126" lane="e_0"/>
        <vehicle id="f.13" speed="10.791300" pos="42.257819" lane="e_0"/>
        <vehicle id="f.14" speed="5.726006" pos="16.782234" lane="e_0"/>
        <vehicle id="f.15" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="12.484282" pos="486.150790" lane="e_0"/>
        <vehicle id="f.3" speed="12.648770" pos="465.045700" lane="e_0"/>
        <vehicle id="f.4" speed="13.634182" pos="420.002056" lane="e_0"/>
        <vehicle id="f.5" speed="11.076039" pos="307.361896" lane="e_0"/>
        <vehicle id="f.6" speed="10.346110" pos="286.513685" lane="e_0"/>
        <vehicle id="f.7" speed="11.957731" pos="255.862118" lane="e_0"/>
        <vehicle id="f.8" speed="12.468742" pos="225.819762" lane="e_0"/>
        <vehicle id="f.9" speed="11.594114" pos="182.593053" lane="e_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="f.10" speed="11.850306" pos="173.296152" lane="e_0"/>
        <vehicle id="f.11" speed="13.156607" pos="135.997821" lane="e_0"/>
        <vehicle id="f.12" speed="14.353897" pos="105.113024" lane="e_0"/>
        <vehicle id="f.13" speed="12.650055" pos="54.907873" lane="e_0"/>
        <vehicle id="f.14" speed="8.307398" pos="25.089632" lane="e_0"/>
        <vehicle id="f.15" speed="2.444919" pos="7.544919" lane="e_0"/>
        <vehicle id="f.2" speed="12.747039" pos="498.897829" lane="e_0"/>
        <vehicle id="f.3" speed="12.031410" pos="477.077109" lane="e_0"/>
        <vehicle id="f.4" speed="13.638352" pos="433.640408" lane="e_0"/>
        <vehicle id="f.5" speed="10.741759" pos="318.103655" lane="e_0"/>
        <vehicle id="f.6" speed="11.826397" pos="298.340082" lane="e_0"/>
        <vehicle id="f.7" speed="11.604195" pos="267.466313" lane="e_0"/>
        <vehicle id="f.8" speed="11.894824" pos="237.714586" lane="e_0"/>
        <vehicle id="f.9" speed="10.949981" pos="193.543034" lane="e_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="f.10" speed="10.672465" pos="183.968617" lane="e_0"/>
        <vehicle id="f.11" speed="13.279376" pos="149.277197" lane="e_0"/>
        <vehicle id="f.12" speed="13.856976" pos="118.970000" lane="e_0"/>
        <vehicle id="f.13" speed="14.978014" pos="69.885887" lane="e_0"/>
        <vehicle id="f.14" speed="9.882854" pos="34.972486" lane="e_0"/>
        <vehicle id="f.15" speed="3.988109" pos="11.533027" lane="e_0"/>
        <vehicle id="f.3" speed="12.215695" pos="489.292804" lane="e_0"/>
        <vehicle id="f.4" speed="14.258998" pos="447.899405" lane="e_0"/>
        <vehicle id="f.5" speed="11.360940" pos="329.464595" lane="e_0"/>
        <vehicle id="f.6" speed="11.180509" pos="309.520591" lane="e_0"/>
        <vehicle id="f.7" speed="11.043949" pos="278.510262" lane="e_0"/>
        <vehicle id="f.8" speed="11.791617" pos="249.506203" lane="e_0"/>
        <vehicle id="f.9" speed="11.064827" pos="204.607861" lane="e_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="f.10" speed="11.033821" pos="195.002438" lane="e_0"/>
        <vehicle id="f.11" speed="12.965652" pos="162.242849" lane="e_0"/>
        <vehicle id="f.12" speed="14.436968" pos="133.406968" lane="e_0"/>
        <vehicle id="f.13" speed="15.260261" pos="85.146148" lane="e_0"/>
        <vehicle id="f.14" speed="12.327235" pos="47.299721" lane="e_0"/>
        <vehicle id="f.15" speed="5.382542" pos="16.915569" lane="e_0"/>
        <vehicle id="f.16" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.4" speed="13.755253" pos="461.654659" lane="e_0"/>
        <vehicle id="f.5" speed="10.867884" pos="340.332479" lane="e_0"/>
        <vehicle id="f.6" speed="11.041475" pos="320.562066" lane="e_0"/>
        <vehicle id="f.7" speed="11.598964" pos="290.109227" lane="e_0"/>
        <vehicle id="f.8" speed="12.832263" pos="262.338466" lane="e_0"/>
        <vehicle id="f.9" speed="11.349342" pos="215.957203" lane="e_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="f.10" speed="10.996914" pos="205.999352" lane="e_0"/>
        <vehicle id="f.11" speed="14.113468" pos="176.356317" lane="e_0"/>
        <vehicle id="f.12" speed="13.424642" pos="146.831611" lane="e_0"/>
        <vehicle id="f.13" speed="15.227450" pos="100.373598" lane="e_0"/>
        <vehicle id="f.14" speed="13.520345" pos="60.820066" lane="e_0"/>
        <vehicle id="f.15" speed="7.662207" pos="24.577777" lane="e_0"/>
        <vehicle id="f.16" speed="1.357723" pos="6.457723" lane="e_0"/>
        <vehicle id="f.4" speed="13.095831" pos="474.750490" lane="e_0"/>
        <vehicle id="f.5" speed="11.376049" pos="351.708528" lane="e_0"/>
        <vehicle id="f.6" speed="10.538476" pos="331.100541" lane="e_0"/>
        <vehicle id="f.7" speed="12.080120" pos="302.189347" lane="e_0"/>
        <vehicle id="f.8" speed="12.941068" pos="275.279534" lane="e_0"/>
        <vehicle id="f.9" speed="11.518507" pos="227.475710" lane="e_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="f.10" speed="11.202809" pos="217.202161" lane="e_0"/>
        <vehicle id="f.11" speed="13.387001" pos="189.743318" lane="e_0"/>
        <vehicle id="f.12" speed="13.999326" pos="160.830936" lane="e_0"/>
        <vehicle id="f.13" speed="14.398220" pos="114.771818" lane="e_0"/>
        <vehicle id="f.14" speed="13.037330" pos="73.857396" lane="e_0"/>
        <vehicle id="f.15" speed="9.008397" pos="33.586174" lane="e_0"/>
        <vehicle id="f.16" speed="3.850803" pos="10.308527" lane="e_0"/>
        <vehicle id="f.4" speed="13.183698" pos="487.934188" lane="e_0"/>
        <vehicle id="f.5" speed="10.329190" pos="362.037718" lane="e_0"/>
        <vehicle id="f.6" speed="11.447626" pos="342.548167" lane="e_0"/>
        <vehicle id="f.7" speed="11.377533" pos="313.566880" lane="e_0"/>
        <vehicle id="f.8" speed="12.593584" pos="287.873117" lane="e_0"/>
        <vehicle id="f.9" speed="10.700685" pos="238.176395" lane="e_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="f.10" speed="11.413994" pos="228.616155" lane="e_0"/>
        <vehicle id="f.11" speed="13.388505" pos="203.131822" lane="e_0"/>
        <vehicle id="f.12" speed="13.779640" pos="174.610576" lane="e_0"/>
        <vehicle id="f.13" speed="15.196123" pos="129.967940" lane="e_0"/>
        <vehicle id="f.14" speed="13.133663" pos="86.991059" lane="e_0"/>
        <vehicle id="f.15" speed="11.307265" pos="44.893439" lane="e_0"/>
        <vehicle id="f.16" speed="5.400485" pos="15.709012" lane="e_0"/>
        <vehicle id="f.17" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.5" speed="11.165094" pos="373.202812" lane="e_0"/>
        <vehicle id="f.6" speed="9.867989" pos="352.416157" lane="e_0"/>
        <vehicle id="f.7" speed="11.756580" pos="325.323460" lane="e_0"/>
        <vehicle id="f.8" speed="11.747689" pos="299.620806" lane="e_0"/>
        <vehicle id="f.9" speed="11.599477" pos="249.775872" lane="e_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="f.10" speed="11.845416" pos="240.461571" lane="e_0"/>
        <vehicle id="f.11" speed="12.624400" pos="215.756223" lane="e_0"/>
        <vehicle id="f.12" speed="13.882170" pos="188.492747" lane="e_0"/>
        <vehicle id="f.13" speed="15.338979" pos="145.306919" lane="e_0"/>
        <vehicle id="f.14" speed="13.737120" pos="100.728179" lane="e_0"/>
        <vehicle id="f.15" speed="11.790829" pos="56.684269" lane="e_0"/>
        <vehicle id="f.16" speed="7.336164" pos="23.045176" lane="e_0"/>
        <vehicle id="f.17" speed="1.826317" pos="6.926317" lane="e_0"/>
        <vehicle id="f.5" speed="10.770405" pos="383.973217" lane="e_0"/>
        <vehicle id="f.6" speed="11.194150" pos="363.610307" lane="e_0"/>
        <vehicle id="f.7" speed="11.788160" pos="337.111619" lane="e_0"/>
        <vehicle id="f.8" speed="11.902992" pos="311.523798" lane="e_0"/>
        <vehicle id="f.9" speed="10.773092" pos="260.548964" lane="e_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="f.10" speed="10.545493" pos="251.007064" lane="e_0"/>
        <vehicle id="f.11" speed="13.137498" pos="228.893721" lane="e_0"/>
        <vehicle id="f.12" speed="13.645864" pos="202.138611" lane="e_0"/>
        <vehicle id="f.13" speed="15.418012" pos="160.724932" lane="e_0"/>
        <vehicle id="f.14" speed="13.017341" pos="113.745520" lane="e_0"/>
        <vehicle id="f.15" speed="11.951169" pos="68.635438" lane="e_0"/>
        <vehicle id="f.16" speed="9.114954" pos="32.160130" lane="e_0"/>
        <vehicle id="f.17" speed="4.195742" pos="11.122058" lane="e_0"/>
        <vehicle id="f.5" speed="10.952465" pos="394.925682" lane="e_0"/>
        <vehicle id="f.6" speed="10.372275" pos="373.982582" lane="e_0"/>
        <vehicle id="f.7" speed="11.952035" pos="349.063654" lane="e_0"/>
        <vehicle id="f.8" speed="12.783347" pos="324.307145" lane="e_0"/>
        <vehicle id="f.9" speed="11.173187" pos="271.722151" lane="e_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="f.10" speed="10.663706" pos="261.670770" lane="e_0"/>
        <vehicle id="f.11" speed="10.652889" pos="239.546610" lane="e_0"/>
        <vehicle id="f.12" speed="13.481877" pos="215.620488" lane="e_0"/>
        <vehicle id="f.13" speed="14.683173" pos="175.408105" lane="e_0"/>
        <vehicle id="f.14" speed="12.537937" pos="126.283458" lane="e_0"/>
        <vehicle id="f.15" speed="12.849703" pos="81.485141" lane="e_0"/>
        <vehicle id="f.16" speed="10.911668" pos="43.071798" lane="e_0"/>
        <vehicle id="f.17" speed="5.666956" pos="16.789015" lane="e_0"/>
        <vehicle id="f.18" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.5" speed="10.477208" pos="405.402890" lane="e_0"/>
        <vehicle id="f.6" speed="10.643222" pos="384.625804" lane="e_0"/>
        <vehicle id="f.7" speed="12.213147" pos="361.276802" lane="e_0"/>
        <vehicle id="f.8" speed="12.860707" pos="337.167852" lane="e_0"/>
        <vehicle id="f.9" speed="11.027313" pos="282.749464" lane="e_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="f.10" speed="11.837305" pos="273.508075" lane="e_0"/>
        <vehicle id="f.11" speed="11.080238" pos="250.626848" lane="e_0"/>
        <vehicle id="f.12" speed="12.311758" pos="227.932246" lane="e_0"/>
        <vehicle id="f.13" speed="14.320685" pos="189.728790" lane="e_0"/>
        <vehicle id="f.14" speed="13.564546" pos="139.848004" lane="e_0"/>
        <vehicle id="f.15" speed="11.798189" pos="93.283330" lane="e_0"/>
        <vehicle id="f.16" speed="11.337269" pos="54.409067" lane="e_0"/>
        <vehicle id="f.17" speed="7.125371" pos="23.914386" lane="e_0"/>
        <vehicle id="f.18" speed="2.392581" pos="7.492581" lane="e_0"/>
        <vehicle id="f.5" speed="10.480960" pos="415.883850" lane="e_0"/>
        <vehicle id="f.6" speed="10.134923" pos="394.760727" lane="e_0"/>
        <vehicle id="f.7" speed="11.594506" pos="372.871308" lane="e_0"/>
        <vehicle id="f.8" speed="12.537447" pos="349.705299" lane="e_0"/>
        <vehicle id="f.9" speed="10.720467" pos="293.469931" lane="e_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="f.10" speed="11.270272" pos="284.778347" lane="e_0"/>
        <vehicle id="f.11" speed="12.849311" pos="263.476159" lane="e_0"/>
        <vehicle id="f.12" speed="12.278852" pos="240.211097" lane="e_0"/>
        <vehicle id="f.13" speed="14.666005" pos="204.394795" lane="e_0"/>
        <vehicle id="f.14" speed="12.786175" pos="152.634179" lane="e_0"/>
        <vehicle id="f.15" speed="11.583498" pos="104.866828" lane="e_0"/>
        <vehicle id="f.16" speed="11.229840" pos="65.638907" lane="e_0"/>
        <vehicle id="f.17" speed="9.112758" pos="33.027144" lane="e_0"/>
        <vehicle id="f.18" speed="4.192981" pos="11.685562" lane="e_0"/>
        <vehicle id="f.5" speed="10.878756" pos="426.762606" lane="e_0"/>
        <vehicle id="f.6" speed="11.010453" pos="405.771180" lane="e_0"/>
        <vehicle id="f.7" speed="10.708985" pos="383.580294" lane="e_0"/>
        <vehicle id="f.8" speed="11.791096" pos="361.496395" lane="e_0"/>
        <vehicle id="f.9" speed="11.860141" pos="305.330072" lane="e_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="f.10" speed="11.504218" pos="296.282565" lane="e_0"/>
        <vehicle id="f.11" speed="12.097937" pos="275.574096" lane="e_0"/>
        <vehicle id="f.12" speed="12.825618" pos="253.036715" lane="e_0"/>
        <vehicle id="f.13" speed="15.011812" pos="219.406607" lane="e_0"/>
        <vehicle id="f.14" speed="12.769542" pos="165.403720" lane="e_0"/>
        <vehicle id="f.15" speed="12.349420" pos="117.216248" lane="e_0"/>
        <vehicle id="f.16" speed="12.014892" pos="77.653799" lane="e_0"/>
        <vehicle id="f.17" speed="11.123213" pos="44.150357" lane="e_0"/>
        <vehicle id="f.18" speed="6.006755" pos="17.692317" lane="e_0"/>
        <vehicle id="f.19" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.5" speed="11.400913" pos="438.163520" lane="e_0"/>
        <vehicle id="f.6" speed="11.265134" pos="417.036315" lane="e_0"/>
        <vehicle id="f.7" speed="11.313981" pos="394.894275" lane="e_0"/>
        <vehicle id="f.8" speed="11.690753" pos="373.187148" lane="e_0"/>
        <vehicle id="f.9" speed="11.718390" pos="317.048462" lane="e_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="f.10" speed="12.042629" pos="308.325194" lane="e_0"/>
        <vehicle id="f.11" speed="10.819475" pos="286.393571" lane="e_0"/>
        <vehicle id="f.12" speed="12.800693" pos="265.837408" lane="e_0"/>
        <vehicle id="f.13" speed="14.688596" pos="234.095203" lane="e_0"/>
        <vehicle id="f.14" speed="13.492276" pos="178.895996" lane="e_0"/>
        <vehicle id="f.15" speed="12.241932" pos="129.458180" lane="e_0"/>
        <vehicle id="f.16" speed="10.924093" pos="88.577892" lane="e_0"/>
        <vehicle id="f.17" speed="12.768124" pos="56.918480" lane="e_0"/>
        <vehicle id="f.18" speed="7.922040" pos="25.614357" lane="e_0"/>
        <vehicle id="f.19" speed="1.889445" pos="6.989445" lane="e_0"/>
        <vehicle id="f.5" speed="11.191758" pos="449.355278" lane="e_0"/>
        <vehicle id="f.6" speed="11.856567" pos="428.892882" lane="e_0"/>
        <vehicle id="f.7" speed="11.352885" pos="406.247159" lane="e_0"/>
        <vehicle id="f.8" speed="11.338320" pos="384.525468" lane="e_0"/>
        <vehicle id="f.9" speed="11.771515" pos="328.819977" lane="e_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="f.10" speed="11.061486" pos="319.386680" lane="e_0"/>
        <vehicle id="f.11" speed="12.735406" pos="299.128977" lane="e_0"/>
        <vehicle id="f.12" speed="11.016833" pos="276.854241" lane="e_0"/>
        <vehicle id="f.13" speed="14.843972" pos="248.939176" lane="e_0"/>
        <vehicle id="f.14" speed="13.332231" pos="192.228227" lane="e_0"/>
        <vehicle id="f.15" speed="12.638866" pos="142.097046" lane="e_0"/>
        <vehicle id="f.16" speed="11.598611" pos="100.176503" lane="e_0"/>
        <vehicle id="f.17" speed="12.334435" pos="69.252915" lane="e_0"/>
        <vehicle id="f.18" speed="9.705117" pos="35.319474" lane="e_0"/>
        <vehicle id="f.19" speed="4.306408" pos="11.295853" lane="e_0"/>
        <vehicle id="f.5" speed="10.566935" pos="459.922213" lane="e_0"/>
        <vehicle id="f.6" speed="11.555532" pos="440.448414" lane="e_0"/>
        <vehicle id="f.7" speed="11.588932" pos="417.836091" lane="e_0"/>
        <vehicle id="f.8" speed="11.571798" pos="396.097266" lane="e_0"/>
        <vehicle id="f.9" speed="11.009057" pos="339.829034" lane="e_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="f.10" speed="10.467985" pos="329.854665" lane="e_0"/>
        <vehicle id="f.11" speed="10.967467" pos="310.096444" lane="e_0"/>
        <vehicle id="f.12" speed="12.376108" pos="289.230349" lane="e_0"/>
        <vehicle id="f.13" speed="13.372507" pos="262.311683" lane="e_0"/>
        <vehicle id="f.14" speed="13.360075" pos="205.588302" lane="e_0"/>
        <vehicle id="f.15" speed="12.248460" pos="154.345506" lane="e_0"/>
        <vehicle id="f.16" speed="11.706914" pos="111.883417" lane="e_0"/>
        <vehicle id="f.17" speed="12.609257" pos="81.862172" lane="e_0"/>
        <vehicle id="f.18" speed="12.234548" pos="47.554023" lane="e_0"/>
        <vehicle id="f.19" speed="5.919561" pos="17.215414" lane="e_0"/>
        <vehicle id="f.20" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.5" speed="10.585954" pos="470.508167" lane="e_0"/>
        <vehicle id="f.6" speed="10.637195" pos="451.085609" lane="e_0"/>
        <vehicle id="f.7" speed="11.093413" pos="428.929504" lane="e_0"/>
        <vehicle id="f.8" speed="11.947674" pos="408.044940" lane="e_0"/>
        <vehicle id="f.9" speed="10.938738" pos="350.767772" lane="e_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="f.10" speed="11.732172" pos="341.586837" lane="e_0"/>
        <vehicle id="f.11" speed="10.096915" pos="320.193359" lane="e_0"/>
        <vehicle id="f.12" speed="11.104874" pos="300.335223" lane="e_0"/>
        <vehicle id="f.13" speed="13.290665" pos="275.602347" lane="e_0"/>
        <vehicle id="f.14" speed="12.770726" pos="218.359028" lane="e_0"/>
        <vehicle id="f.15" speed="12.483330" pos="166.828835" lane="e_0"/>
        <vehicle id="f.16" speed="11.821344" pos="123.704761" lane="e_0"/>
        <vehicle id="f.17" speed="12.530623" pos="94.392796" lane="e_0"/>
        <vehicle id="f.18" speed="11.969191" pos="59.523213" lane="e_0"/>
        <vehicle id="f.19" speed="8.157993" pos="25.373407" lane="e_0"/>
        <vehicle id="f.20" speed="2.281242" pos="7.381242" lane="e_0"/>
        <vehicle id="f.5" speed="10.291949" pos="480.800116" lane="e_0"/>
        <vehicle id="f.6" speed="10.299087" pos="461.384696" lane="e_0"/>
        <vehicle id="f.7" speed="11.484645" pos="440.414149" lane="e_0"/>
        <vehicle id="f.8" speed="10.578954" pos="418.623894" lane="e_0"/>
        <vehicle id="f.9" speed="11.220076" pos="361.987848" lane="e_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="f.10" speed="10.554157" pos="352.140994" lane="e_0"/>
        <vehicle id="f.11" speed="11.165675" pos="331.359034" lane="e_0"/>
        <vehicle id="f.12" speed="9.672700" pos="310.007923" lane="e_0"/>
        <vehicle id="f.13" speed="12.107710" pos="287.710058" lane="e_0"/>
        <vehicle id="f.14" speed="13.040241" pos="231.399269" lane="e_0"/>
        <vehicle id="f.15" speed="12.435592" pos="179.264427" lane="e_0"/>
        <vehicle id="f.16" speed="10.970268" pos="134.675029" lane="e_0"/>
        <vehicle id="f.17" speed="12.427374" pos="106.820170" lane="e_0"/>
        <vehicle id="f.18" speed="11.752752" pos="71.275965" lane="e_0"/>
        <vehicle id="f.19" speed="10.725361" pos="36.098768" lane="e_0"/>
        <vehicle id="f.20" speed="3.760889" pos="11.142130" lane="e_0"/>
        <vehicle id="f.5" speed="11.393732" pos="492.193848" lane="e_0"/>
        <vehicle id="f.6" speed="9.634636" pos="471.019332" lane="e_0"/>
        <vehicle id="f.7" speed="10.173142" pos="450.587292" lane="e_0"/>
        <vehicle id="f.8" speed="11.131792" pos="429.755686" lane="e_0"/>
        <vehicle id="f.9" speed="10.991622" pos="372.979470" lane="e_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="f.10" speed="11.643941" pos="363.784935" lane="e_0"/>
        <vehicle id="f.11" speed="10.721658" pos="342.080692" lane="e_0"/>
        <vehicle id="f.12" speed="11.599763" pos="321.607686" lane="e_0"/>
        <vehicle id="f.13" speed="11.349241" pos="299.059299" lane="e_0"/>
        <vehicle id="f.14" speed="12.898196" pos="244.297465" lane="e_0"/>
        <vehicle id="f.15" speed="12.389169" pos="191.653597" lane="e_0"/>
        <vehicle id="f.16" speed="11.850824" pos="146.525853" lane="e_0"/>
        <vehicle id="f.17" speed="12.513863" pos="119.334033" lane="e_0"/>
        <vehicle id="f.18" speed="11.981455" pos="83.257420" lane="e_0"/>
        <vehicle id="f.19" speed="12.093129" pos="48.191897" lane="e_0"/>
        <vehicle id="f.20" speed="5.333796" pos="16.475927" lane="e_0"/>
        <vehicle id="f.21" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.6" speed="12.128502" pos="483.147834" lane="e_0"/>
        <vehicle id="f.7" speed="10.565573" pos="461.152865" lane="e_0"/>
        <vehicle id="f.8" speed="9.999001" pos="439.754687" lane="e_0"/>
        <vehicle id="f.9" speed="11.621297" pos="384.600767" lane="e_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="f.10" speed="11.035673" pos="374.820608" lane="e_0"/>
        <vehicle id="f.11" speed="11.711962" pos="353.792654" lane="e_0"/>
        <vehicle id="f.12" speed="10.852724" pos="332.460410" lane="e_0"/>
        <vehicle id="f.13" speed="11.696578" pos="310.755877" lane="e_0"/>
        <vehicle id="f.14" speed="12.921263" pos="257.218728" lane="e_0"/>
        <vehicle id="f.15" speed="11.797814" pos="203.451411" lane="e_0"/>
        <vehicle id="f.16" speed="11.795950" pos="158.321803" lane="e_0"/>
        <vehicle id="f.17" speed="12.585918" pos="131.919952" lane="e_0"/>
        <vehicle id="f.18" speed="11.731202" pos="94.988621" lane="e_0"/>
        <vehicle id="f.19" speed="13.556731" pos="61.748628" lane="e_0"/>
        <vehicle id="f.20" speed="7.650680" pos="24.126606" lane="e_0"/>
        <vehicle id="f.21" speed="1.593585" pos="6.693585" lane="e_0"/>
        <vehicle id="f.6" speed="14.248066" pos="497.395900" lane="e_0"/>
        <vehicle id="f.7" speed="11.419428" pos="472.572293" lane="e_0"/>
        <vehicle id="f.8" speed="11.604256" pos="451.358943" lane="e_0"/>
        <vehicle id="f.9" speed="11.586010" pos="396.186777" lane="e_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="f.10" speed="11.563855" pos="386.384463" lane="e_0"/>
        <vehicle id="f.11" speed="10.723997" pos="364.516652" lane="e_0"/>
        <vehicle id="f.12" speed="11.213744" pos="343.674154" lane="e_0"/>
        <vehicle id="f.13" speed="11.684417" pos="322.440294" lane="e_0"/>
        <vehicle id="f.14" speed="12.822689" pos="270.041417" lane="e_0"/>
        <vehicle id="f.15" speed="12.392790" pos="215.844200" lane="e_0"/>
        <vehicle id="f.16" speed="11.986490" pos="170.308293" lane="e_0"/>
        <vehicle id="f.17" speed="11.804372" pos="143.724323" lane="e_0"/>
        <vehicle id="f.18" speed="12.317068" pos="107.305689" lane="e_0"/>
        <vehicle id="f.19" speed="15.203782" pos="76.952410" lane="e_0"/>
        <vehicle id="f.20" speed="9.819644" pos="33.946251" lane="e_0"/>
        <vehicle id="f.21" speed="3.297574" pos="9.991159" lane="e_0"/>
        <vehicle id="f.7" speed="12.127915" pos="484.700208" lane="e_0"/>
        <vehicle id="f.8" speed="11.123919" pos="462.482861" lane="e_0"/>
        <vehicle id="f.9" speed="10.954196" pos="407.140972" lane="e_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="f.10" speed="10.673134" pos="397.057598" lane="e_0"/>
        <vehicle id="f.11" speed="11.726158" pos="376.242810" lane="e_0"/>
        <vehicle id="f.12" speed="11.148977" pos="354.823130" lane="e_0"/>
        <vehicle id="f.13" speed="10.978435" pos="333.418729" lane="e_0"/>
        <vehicle id="f.14" speed="13.071683" pos="283.113099" lane="e_0"/>
        <vehicle id="f.15" speed="12.664337" pos="228.508537" lane="e_0"/>
        <vehicle id="f.16" speed="12.093450" pos="182.401744" lane="e_0"/>
        <vehicle id="f.17" speed="12.747129" pos="156.471452" lane="e_0"/>
        <vehicle id="f.18" speed="12.484357" pos="119.790046" lane="e_0"/>
        <vehicle id="f.19" speed="15.195455" pos="92.147865" lane="e_0"/>
        <vehicle id="f.20" speed="11.139827" pos="45.086077" lane="e_0"/>
        <vehicle id="f.21" speed="5.363513" pos="15.354671" lane="e_0"/>
        <vehicle id="f.22" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.7" speed="11.368381" pos="496.068588" lane="e_0"/>
        <vehicle id="f.8" speed="12.819009" pos="475.301871" lane="e_0"/>
        <vehicle id="f.9" speed="11.806944" pos="418.947917" lane="e_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="f.10" speed="11.570361" pos="408.627958" lane="e_0"/>
        <vehicle id="f.11" speed="10.430269" pos="386.673079" lane="e_0"/>
        <vehicle id="f.12" speed="11.241061" pos="366.064191" lane="e_0"/>
        <vehicle id="f.13" speed="11.534926" pos="344.953655" lane="e_0"/>
        <vehicle id="f.14" speed="12.654861" pos="295.767961" lane="e_0"/>
        <vehicle id="f.15" speed="11.983701" pos="240.492238" lane="e_0"/>
        <vehicle id="f.16" speed="12.025055" pos="194.426799" lane="e_0"/>
        <vehicle id="f.17" speed="12.069024" pos="168.540476" lane="e_0"/>
        <vehicle id="f.18" speed="12.474774" pos="132.264820" lane="e_0"/>
        <vehicle id="f.19" speed="13.614260" pos="105.762125" lane="e_0"/>
        <vehicle id="f.20" speed="13.291047" pos="58.377124" lane="e_0"/>
        <vehicle id="f.21" speed="7.865039" pos="23.219710" lane="e_0"/>
        <vehicle id="f.22" speed="1.792294" pos="6.892294" lane="e_0"/>
        <vehicle id="f.8" speed="10.875807" pos="486.177678" lane="e_0"/>
        <vehicle id="f.9" speed="11.824211" pos="430.772127" lane="e_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="f.10" speed="12.139462" pos="420.767421" lane="e_0"/>
        <vehicle id="f.11" speed="12.214576" pos="398.887655" lane="e_0"/>
        <vehicle id="f.12" speed="11.233588" pos="377.297779" lane="e_0"/>
        <vehicle id="f.13" speed="11.069709" pos="356.023364" lane="e_0"/>
        <vehicle id="f.14" speed="13.487920" pos="309.255881" lane="e_0"/>
        <vehicle id="f.15" speed="12.405999" pos="252.898238" lane="e_0"/>
        <vehicle id="f.16" speed="11.622254" pos="206.049053" lane="e_0"/>
        <vehicle id="f.17" speed="12.412689" pos="180.953165" lane="e_0"/>
        <vehicle id="f.18" speed="12.845675" pos="145.110496" lane="e_0"/>
        <vehicle id="f.19" speed="13.339466" pos="119.101591" lane="e_0"/>
        <vehicle id="f.20" speed="12.876027" pos="71.253151" lane="e_0"/>
        <vehicle id="f.21" speed="9.232047" pos="32.451757" lane="e_0"/>
        <vehicle id="f.22" speed="3.675529" pos="10.567824" lane="e_0"/>
        <vehicle id="f.8" speed="12.798544" pos="498.976222" lane="e_0"/>
        <vehicle id="f.9" speed="11.139403" pos="441.911530" lane="e_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="f.10" speed="11.675927" pos="432.443348" lane="e_0"/>
        <vehicle id="f.11" speed="12.544137" pos="411.431792" lane="e_0"/>
        <vehicle id="f.12" speed="12.110463" pos="389.408242" lane="e_0"/>
        <vehicle id="f.13" speed="11.570013" pos="367.593377" lane="e_0"/>
        <vehicle id="f.14" speed="13.124360" pos="322.380241" lane="e_0"/>
        <vehicle id="f.15" speed="11.893546" pos="264.791784" lane="e_0"/>
        <vehicle id="f.16" speed="11.376727" pos="217.425780" lane="e_0"/>
        <vehicle id="f.17" speed="12.408439" pos="193.361604" lane="e_0"/>
        <vehicle id="f.18" speed="12.458457" pos="157.568952" lane="e_0"/>
        <vehicle id="f.19" speed="13.139944" pos="132.241536" lane="e_0"/>
        <vehicle id="f.20" speed="13.936186" pos="85.189338" lane="e_0"/>
        <vehicle id="f.21" speed="11.772348" pos="44.224105" lane="e_0"/>
        <vehicle id="f.22" speed="5.266875" pos="15.834699" lane="e_0"/>
        <vehicle id="f.23" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.9" speed="11.219870" pos="453.131400" lane="e_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="f.10" speed="11.074849" pos="443.518197" lane="e_0"/>
        <vehicle id="f.11" speed="11.481266" pos="422.913058" lane="e_0"/>
        <vehicle id="f.12" speed="12.737729" pos="402.145972" lane="e_0"/>
        <vehicle id="f.13" speed="12.621568" pos="380.214945" lane="e_0"/>
        <vehicle id="f.14" speed="12.682750" pos="335.062991" lane="e_0"/>
        <vehicle id="f.15" speed="12.290279" pos="277.082063" lane="e_0"/>
        <vehicle id="f.16" speed="11.120425" pos="228.546205" lane="e_0"/>
        <vehicle id="f.17" speed="12.967350" pos="206.328954" lane="e_0"/>
        <vehicle id="f.18" speed="12.390557" pos="169.959510" lane="e_0"/>
        <vehicle id="f.19" speed="13.555767" pos="145.797303" lane="e_0"/>
        <vehicle id="f.20" speed="13.047949" pos="98.237287" lane="e_0"/>
        <vehicle id="f.21" speed="13.290772" pos="57.514877" lane="e_0"/>
        <vehicle id="f.22" speed="7.247464" pos="23.082163" lane="e_0"/>
        <vehicle id="f.23" speed="1.376626" pos="6.476626" lane="e_0"/>
        <vehicle id="f.9" speed="11.279686" pos="464.411087" lane="e_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="f.10" speed="11.402058" pos="454.920256" lane="e_0"/>
        <vehicle id="f.11" speed="10.744318" pos="433.657377" lane="e_0"/>
        <vehicle id="f.12" speed="11.840191" pos="413.986162" lane="e_0"/>
        <vehicle id="f.13" speed="12.616914" pos="392.831859" lane="e_0"/>
        <vehicle id="f.14" speed="12.551020" pos="347.614011" lane="e_0"/>
        <vehicle id="f.15" speed="12.651267" pos="289.733330" lane="e_0"/>
        <vehicle id="f.16" speed="12.099204" pos="240.645408" lane="e_0"/>
        <vehicle id="f.17" speed="11.251735" pos="217.580689" lane="e_0"/>
        <vehicle id="f.18" speed="11.746204" pos="181.705713" lane="e_0"/>
        <vehicle id="f.19" speed="13.118722" pos="158.916025" lane="e_0"/>
        <vehicle id="f.20" speed="13.684588" pos="111.921875" lane="e_0"/>
        <vehicle id="f.21" speed="13.943411" pos="71.458288" lane="e_0"/>
        <vehicle id="f.22" speed="9.536356" pos="32.618518" lane="e_0"/>
        <vehicle id="f.23" speed="3.445179" pos="9.921806" lane="e_0"/>
        <vehicle id="f.9" speed="11.816079" pos="476.227166" lane="e_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="f.10" speed="12.255544" pos="467.175800" lane="e_0"/>
        <vehicle id="f.11" speed="11.406122" pos="445.063499" lane="e_0"/>
        <vehicle id="f.12" speed="11.207274" pos="425.193436" lane="e_0"/>
        <vehicle id="f.13" speed="11.244882" pos="404.076741" lane="e_0"/>
        <vehicle id="f.14" speed="12.757646" pos="360.371657" lane="e_0"/>
        <vehicle id="f.15" speed="12.515251" pos="302.248580" lane="e_0"/>
        <vehicle id="f.16" speed="11.750445" pos="252.395853" lane="e_0"/>
        <vehicle id="f.17" speed="12.206511" pos="229.787201" lane="e_0"/>
        <vehicle id="f.18" speed="12.372863" pos="194.078577" lane="e_0"/>
        <vehicle id="f.19" speed="12.371698" pos="171.287723" lane="e_0"/>
        <vehicle id="f.20" speed="14.074580" pos="125.996456" lane="e_0"/>
        <vehicle id="f.21" speed="13.712667" pos="85.170954" lane="e_0"/>
        <vehicle id="f.22" speed="11.987337" pos="44.605855" lane="e_0"/>
        <vehicle id="f.23" speed="5.681824" pos="15.603630" lane="e_0"/>
        <vehicle id="f.24" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.9" speed="11.342695" pos="487.569861" lane="e_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="f.10" speed="10.705558" pos="477.881358" lane="e_0"/>
        <vehicle id="f.11" speed="12.196584" pos="457.260083" lane="e_0"/>
        <vehicle id="f.12" speed="11.487708" pos="436.681145" lane="e_0"/>
        <vehicle id="f.13" speed="10.970284" pos="415.047025" lane="e_0"/>
        <vehicle id="f.14" speed="12.696210" pos="373.067867" lane="e_0"/>
        <vehicle id="f.15" speed="11.745486" pos="313.994066" lane="e_0"/>
        <vehicle id="f.16" speed="11.697090" pos="264.092944" lane="e_0"/>
        <vehicle id="f.17" speed="12.202397" pos="241.989598" lane="e_0"/>
        <vehicle id="f.18" speed="12.321752" pos="206.400329" lane="e_0"/>
        <vehicle id="f.19" speed="12.882319" pos="184.170042" lane="e_0"/>
        <vehicle id="f.20" speed="13.748915" pos="139.745371" lane="e_0"/>
        <vehicle id="f.21" speed="12.827993" pos="97.998947" lane="e_0"/>
        <vehicle id="f.22" speed="13.461626" pos="58.067482" lane="e_0"/>
        <vehicle id="f.23" speed="7.211083" pos="22.814712" lane="e_0"/>
        <vehicle id="f.24" speed="2.414997" pos="7.514997" lane="e_0"/>
        <vehicle id="f.9" speed="10.673371" pos="498.243232" lane="e_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="f.10" speed="10.429914" pos="488.311272" lane="e_0"/>
        <vehicle id="f.11" speed="10.597871" pos="467.857953" lane="e_0"/>
        <vehicle id="f.12" speed="11.292685" pos="447.973830" lane="e_0"/>
        <vehicle id="f.13" speed="12.247244" pos="427.294269" lane="e_0"/>
        <vehicle id="f.14" speed="12.868091" pos="385.935959" lane="e_0"/>
        <vehicle id="f.15" speed="12.198119" pos="326.192185" lane="e_0"/>
        <vehicle id="f.16" speed="11.635789" pos="275.728733" lane="e_0"/>
        <vehicle id="f.17" speed="11.630938" pos="253.620536" lane="e_0"/>
        <vehicle id="f.18" speed="12.612799" pos="219.013128" lane="e_0"/>
        <vehicle id="f.19" speed="11.961068" pos="196.131110" lane="e_0"/>
        <vehicle id="f.20" speed="13.111285" pos="152.856655" lane="e_0"/>
        <vehicle id="f.21" speed="13.649152" pos="111.648099" lane="e_0"/>
        <vehicle id="f.22" speed="12.531293" pos="70.598774" lane="e_0"/>
        <vehicle id="f.23" speed="9.025831" pos="31.840543" lane="e_0"/>
        <vehicle id="f.24" speed="4.002492" pos="11.517489" lane="e_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="f.11" speed="11.036385" pos="478.894338" lane="e_0"/>
        <vehicle id="f.12" speed="10.978575" pos="458.952405" lane="e_0"/>
        <vehicle id="f.13" speed="11.163846" pos="438.458115" lane="e_0"/>
        <vehicle id="f.14" speed="13.308697" pos="399.244656" lane="e_0"/>
        <vehicle id="f.15" speed="12.274160" pos="338.466345" lane="e_0"/>
        <vehicle id="f.16" speed="11.140485" pos="286.869218" lane="e_0"/>
        <vehicle id="f.17" speed="12.554057" pos="266.174593" lane="e_0"/>
        <vehicle id="f.18" speed="12.638247" pos="231.651375" lane="e_0"/>
        <vehicle id="f.19" speed="13.421565" pos="209.552675" lane="e_0"/>
        <vehicle id="f.20" speed="14.005395" pos="166.862051" lane="e_0"/>
        <vehicle id="f.21" speed="13.032259" pos="124.680358" lane="e_0"/>
        <vehicle id="f.22" speed="12.875449" pos="83.474223" lane="e_0"/>
        <vehicle id="f.23" speed="10.655329" pos="42.495872" lane="e_0"/>
        <vehicle id="f.24" speed="5.583930" pos="17.101419" lane="e_0"/>
        <vehicle id="f.25" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="f.11" speed="12.386245" pos="491.280583" lane="e_0"/>
        <vehicle id="f.12" speed="10.493850" pos="469.446255" lane="e_0"/>
        <vehicle id="f.13" speed="11.645105" pos="450.103220" lane="e_0"/>
        <vehicle id="f.14" speed="13.528242" pos="412.772898" lane="e_0"/>
        <vehicle id="f.15" speed="12.296388" pos="350.762733" lane="e_0"/>
        <vehicle id="f.16" speed="11.774150" pos="298.643368" lane="e_0"/>
        <vehicle id="f.17" speed="11.817629" pos="277.992222" lane="e_0"/>
        <vehicle id="f.18" speed="12.392506" pos="244.043881" lane="e_0"/>
        <vehicle id="f.19" speed="12.405295" pos="221.957970" lane="e_0"/>
        <vehicle id="f.20" speed="13.027607" pos="179.889658" lane="e_0"/>
        <vehicle id="f.21" speed="13.445780" pos="138.126138" lane="e_0"/>
        <vehicle id="f.22" speed="13.323937" pos="96.798160" lane="e_0"/>
        <vehicle id="f.23" speed="11.731873" pos="54.227745" lane="e_0"/>
        <vehicle id="f.24" speed="7.674601" pos="24.776020" lane="e_0"/>
        <vehicle id="f.25" speed="1.827255" pos="6.927255" lane="e_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="f.12" speed="12.865402" pos="482.311658" lane="e_0"/>
        <vehicle id="f.13" speed="9.862380" pos="459.965600" lane="e_0"/>
        <vehicle id="f.14" speed="13.468880" pos="426.241778" lane="e_0"/>
        <vehicle id="f.15" speed="12.765271" pos="363.528004" lane="e_0"/>
        <vehicle id="f.16" speed="10.937312" pos="309.580680" lane="e_0"/>
        <vehicle id="f.17" speed="11.844204" pos="289.836425" lane="e_0"/>
        <vehicle id="f.18" speed="12.228342" pos="256.272223" lane="e_0"/>
        <vehicle id="f.19" speed="12.111322" pos="234.069291" lane="e_0"/>
        <vehicle id="f.20" speed="14.129888" pos="194.019547" lane="e_0"/>
        <vehicle id="f.21" speed="13.794844" pos="151.920982" lane="e_0"/>
        <vehicle id="f.22" speed="13.407570" pos="110.205730" lane="e_0"/>
        <vehicle id="f.23" speed="11.691616" pos="65.919361" lane="e_0"/>
        <vehicle id="f.24" speed="9.435819" pos="34.211839" lane="e_0"/>
        <vehicle id="f.25" speed="3.506563" pos="10.433817" lane="e_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="f.12" speed="13.424034" pos="495.735692" lane="e_0"/>
        <vehicle id="f.13" speed="11.861156" pos="471.826756" lane="e_0"/>
        <vehicle id="f.14" speed="12.586069" pos="438.827848" lane="e_0"/>
        <vehicle id="f.15" speed="12.868355" pos="376.396358" lane="e_0"/>
        <vehicle id="f.16" speed="11.281080" pos="320.861760" lane="e_0"/>
        <vehicle id="f.17" speed="10.363763" pos="300.200188" lane="e_0"/>
        <vehicle id="f.18" speed="12.230606" pos="268.502829" lane="e_0"/>
        <vehicle id="f.19" speed="12.328735" pos="246.398026" lane="e_0"/>
        <vehicle id="f.20" speed="13.276379" pos="207.295925" lane="e_0"/>
        <vehicle id="f.21" speed="13.220811" pos="165.141794" lane="e_0"/>
        <vehicle id="f.22" speed="13.536115" pos="123.741845" lane="e_0"/>
        <vehicle id="f.23" speed="12.105251" pos="78.024612" lane="e_0"/>
        <vehicle id="f.24" speed="10.563603" pos="44.775442" lane="e_0"/>
        <vehicle id="f.25" speed="5.257502" pos="15.691319" lane="e_0"/>
        <vehicle id="f.26" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="f.13" speed="13.079964" pos="484.906720" lane="e_0"/>
        <vehicle id="f.14" speed="12.882629" pos="451.710477" lane="e_0"/>
        <vehicle id="f.15" speed="12.318924" pos="388.715282" lane="e_0"/>
        <vehicle id="f.16" speed="11.374419" pos="332.236179" lane="e_0"/>
        <vehicle id="f.17" speed="11.074038" pos="311.274226" lane="e_0"/>
        <vehicle id="f.18" speed="12.040181" pos="280.543010" lane="e_0"/>
        <vehicle id="f.19" speed="12.473822" pos="258.871848" lane="e_0"/>
        <vehicle id="f.20" speed="13.904889" pos="221.200814" lane="e_0"/>
        <vehicle id="f.21" speed="13.279398" pos="178.421192" lane="e_0"/>
        <vehicle id="f.22" speed="13.278813" pos="137.020658" lane="e_0"/>
        <vehicle id="f.23" speed="11.595183" pos="89.619795" lane="e_0"/>
        <vehicle id="f.24" speed="11.066700" pos="55.842142" lane="e_0"/>
        <vehicle id="f.25" speed="7.306261" pos="22.997580" lane="e_0"/>
        <vehicle id="f.26" speed="2.051414" pos="7.151414" lane="e_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="f.14" speed="12.985432" pos="464.695908" lane="e_0"/>
        <vehicle id="f.15" speed="11.607266" pos="400.322548" lane="e_0"/>
        <vehicle id="f.16" speed="11.686688" pos="343.922867" lane="e_0"/>
        <vehicle id="f.17" speed="11.700823" pos="322.975049" lane="e_0"/>
        <vehicle id="f.18" speed="12.512914" pos="293.055923" lane="e_0"/>
        <vehicle id="f.19" speed="11.703754" pos="270.575602" lane="e_0"/>
        <vehicle id="f.20" speed="13.409360" pos="234.610174" lane="e_0"/>
        <vehicle id="f.21" speed="14.008753" pos="192.429945" lane="e_0"/>
        <vehicle id="f.22" speed="13.182019" pos="150.202676" lane="e_0"/>
        <vehicle id="f.23" speed="11.431242" pos="101.051037" lane="e_0"/>
        <vehicle id="f.24" speed="10.232461" pos="66.074603" lane="e_0"/>
        <vehicle id="f.25" speed="9.737951" pos="32.735531" lane="e_0"/>
        <vehicle id="f.26" speed="4.076815" pos="11.228229" lane="e_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="f.14" speed="12.822779" pos="477.518688" lane="e_0"/>
        <vehicle id="f.15" speed="12.137940" pos="412.460488" lane="e_0"/>
        <vehicle id="f.16" speed="11.999916" pos="355.922783" lane="e_0"/>
        <vehicle id="f.17" speed="11.431906" pos="334.406955" lane="e_0"/>
        <vehicle id="f.18" speed="12.956643" pos="306.012567" lane="e_0"/>
        <vehicle id="f.19" speed="12.066304" pos="282.641906" lane="e_0"/>
        <vehicle id="f.20" speed="13.727626" pos="248.337800" lane="e_0"/>
        <vehicle id="f.21" speed="12.840553" pos="205.270498" lane="e_0"/>
        <vehicle id="f.22" speed="13.459071" pos="163.661747" lane="e_0"/>
        <vehicle id="f.23" speed="11.864782" pos="112.915819" lane="e_0"/>
        <vehicle id="f.24" speed="10.487916" pos="76.562519" lane="e_0"/>
        <vehicle id="f.25" speed="11.327991" pos="44.063522" lane="e_0"/>
        <vehicle id="f.26" speed="5.922657" pos="17.150886" lane="e_0"/>
        <vehicle id="f.27" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="f.14" speed="13.597711" pos="491.116399" lane="e_0"/>
        <vehicle id="f.15" speed="12.239109" pos="424.699597" lane="e_0"/>
        <vehicle id="f.16" speed="11.249436" pos="367.172218" lane="e_0"/>
        <vehicle id="f.17" speed="12.121144" pos="346.528099" lane="e_0"/>
        <vehicle id="f.18" speed="12.244047" pos="318.256614" lane="e_0"/>
        <vehicle id="f.19" speed="13.662568" pos="296.304474" lane="e_0"/>
        <vehicle id="f.20" speed="13.599262" pos="261.937061" lane="e_0"/>
        <vehicle id="f.21" speed="12.984658" pos="218.255156" lane="e_0"/>
        <vehicle id="f.22" speed="12.580771" pos="176.242519" lane="e_0"/>
        <vehicle id="f.23" speed="11.659417" pos="124.575236" lane="e_0"/>
        <vehicle id="f.24" speed="10.615847" pos="87.178366" lane="e_0"/>
        <vehicle id="f.25" speed="11.221127" pos="55.284649" lane="e_0"/>
        <vehicle id="f.26" speed="8.003172" pos="25.154059" lane="e_0"/>
        <vehicle id="f.27" speed="2.108800" pos="7.208800" lane="e_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="f.15" speed="12.714879" pos="437.414476" lane="e_0"/>
        <vehicle id="f.16" speed="11.064224" pos="378.236442" lane="e_0"/>
        <vehicle id="f.17" speed="11.724605" pos="358.252704" lane="e_0"/>
        <vehicle id="f.18" speed="12.506780" pos="330.763394" lane="e_0"/>
        <vehicle id="f.19" speed="12.712416" pos="309.016891" lane="e_0"/>
        <vehicle id="f.20" speed="13.583255" pos="275.520316" lane="e_0"/>
        <vehicle id="f.21" speed="13.867560" pos="232.122716" lane="e_0"/>
        <vehicle id="f.22" speed="13.479803" pos="189.722321" lane="e_0"/>
        <vehicle id="f.23" speed="11.620483" pos="136.195719" lane="e_0"/>
        <vehicle id="f.24" speed="10.785332" pos="97.963698" lane="e_0"/>
        <vehicle id="f.25" speed="11.387671" pos="66.672320" lane="e_0"/>
        <vehicle id="f.26" speed="9.325830" pos="34.479889" lane="e_0"/>
        <vehicle id="f.27" speed="4.244607" pos="11.453407" lane="e_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="f.15" speed="12.432956" pos="449.847432" lane="e_0"/>
        <vehicle id="f.16" speed="11.660886" pos="389.897329" lane="e_0"/>
        <vehicle id="f.17" speed="10.487902" pos="368.740606" lane="e_0"/>
        <vehicle id="f.18" speed="12.438124" pos="343.201518" lane="e_0"/>
        <vehicle id="f.19" speed="12.717921" pos="321.734812" lane="e_0"/>
        <vehicle id="f.20" speed="13.764718" pos="289.285035" lane="e_0"/>
        <vehicle id="f.21" speed="13.174435" pos="245.297151" lane="e_0"/>
        <vehicle id="f.22" speed="13.473815" pos="203.196136" lane="e_0"/>
        <vehicle id="f.23" speed="11.197796" pos="147.393515" lane="e_0"/>
        <vehicle id="f.24" speed="10.282766" pos="108.246464" lane="e_0"/>
        <vehicle id="f.25" speed="10.863329" pos="77.535649" lane="e_0"/>
        <vehicle id="f.26" speed="11.914136" pos="46.394025" lane="e_0"/>
        <vehicle id="f.27" speed="6.553187" pos="18.006593" lane="e_0"/>
        <vehicle id="f.28" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="f.15" speed="12.778249" pos="462.625682" lane="e_0"/>
        <vehicle id="f.16" speed="12.094134" pos="401.991463" lane="e_0"/>
        <vehicle id="f.17" speed="11.298265" pos="380.038871" lane="e_0"/>
        <vehicle id="f.18" speed="12.849876" pos="356.051394" lane="e_0"/>
        <vehicle id="f.19" speed="12.762728" pos="334.497539" lane="e_0"/>
        <vehicle id="f.20" speed="13.724502" pos="303.009536" lane="e_0"/>
        <vehicle id="f.21" speed="13.297944" pos="258.595095" lane="e_0"/>
        <vehicle id="f.22" speed="13.520092" pos="216.716228" lane="e_0"/>
        <vehicle id="f.23" speed="11.431628" pos="158.825143" lane="e_0"/>
        <vehicle id="f.24" speed="10.374866" pos="118.621330" lane="e_0"/>
        <vehicle id="f.25" speed="10.924588" pos="88.460237" lane="e_0"/>
        <vehicle id="f.26" speed="12.227159" pos="58.621184" lane="e_0"/>
        <vehicle id="f.27" speed="8.028181" pos="26.034774" lane="e_0"/>
        <vehicle id="f.28" speed="1.899013" pos="6.999013" lane="e_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="f.15" speed="12.497841" pos="475.123522" lane="e_0"/>
        <vehicle id="f.16" speed="11.702795" pos="413.694257" lane="e_0"/>
        <vehicle id="f.17" speed="11.711011" pos="391.749882" lane="e_0"/>
        <vehicle id="f.18" speed="11.963901" pos="368.015295" lane="e_0"/>
        <vehicle id="f.19" speed="13.062632" pos="347.560171" lane="e_0"/>
        <vehicle id="f.20" speed="13.614616" pos="316.624153" lane="e_0"/>
        <vehicle id="f.21" speed="12.985568" pos="271.580664" lane="e_0"/>
        <vehicle id="f.22" speed="13.231842" pos="229.948070" lane="e_0"/>
        <vehicle id="f.23" speed="11.268567" pos="170.093709" lane="e_0"/>
        <vehicle id="f.24" speed="10.359275" pos="128.980605" lane="e_0"/>
        <vehicle id="f.25" speed="11.230612" pos="99.690849" lane="e_0"/>
        <vehicle id="f.26" speed="12.479368" pos="71.100552" lane="e_0"/>
        <vehicle id="f.27" speed="10.036588" pos="36.071363" lane="e_0"/>
        <vehicle id="f.28" speed="3.544848" pos="10.543861" lane="e_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="f.15" speed="12.845598" pos="487.969121" lane="e_0"/>
        <vehicle id="f.16" speed="10.926486" pos="424.620744" lane="e_0"/>
        <vehicle id="f.17" speed="12.442896" pos="404.192778" lane="e_0"/>
        <vehicle id="f.18" speed="12.181116" pos="380.196412" lane="e_0"/>
        <vehicle id="f.19" speed="11.542621" pos="359.102792" lane="e_0"/>
        <vehicle id="f.20" speed="13.669991" pos="330.294143" lane="e_0"/>
        <vehicle id="f.21" speed="13.783364" pos="285.364028" lane="e_0"/>
        <vehicle id="f.22" speed="12.881716" pos="242.829786" lane="e_0"/>
        <vehicle id="f.23" speed="11.723635" pos="181.817345" lane="e_0"/>
        <vehicle id="f.24" speed="10.917552" pos="139.898157" lane="e_0"/>
        <vehicle id="f.25" speed="11.278006" pos="110.968855" lane="e_0"/>
        <vehicle id="f.26" speed="11.723080" pos="82.823632" lane="e_0"/>
        <vehicle id="f.27" speed="12.577656" pos="48.649019" lane="e_0"/>
        <vehicle id="f.28" speed="5.527188" pos="16.071049" lane="e_0"/>
        <vehicle id="f.29" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="f.15" speed="11.722677" pos="499.691798" lane="e_0"/>
        <vehicle id="f.16" speed="12.047986" pos="436.668730" lane="e_0"/>
        <vehicle id="f.17" speed="11.479336" pos="415.672114" lane="e_0"/>
        <vehicle id="f.18" speed="11.831120" pos="392.027532" lane="e_0"/>
        <vehicle id="f.19" speed="12.571922" pos="371.674714" lane="e_0"/>
        <vehicle id="f.20" speed="13.226428" pos="343.520571" lane="e_0"/>
        <vehicle id="f.21" speed="13.151032" pos="298.515060" lane="e_0"/>
        <vehicle id="f.22" speed="12.458952" pos="255.288739" lane="e_0"/>
        <vehicle id="f.23" speed="11.574963" pos="193.392307" lane="e_0"/>
        <vehicle id="f.24" speed="11.411448" pos="151.309605" lane="e_0"/>
        <vehicle id="f.25" speed="11.983044" pos="122.951899" lane="e_0"/>
        <vehicle id="f.26" speed="11.540617" pos="94.364250" lane="e_0"/>
        <vehicle id="f.27" speed="13.156926" pos="61.805945" lane="e_0"/>
        <vehicle id="f.28" speed="8.114281" pos="24.185330" lane="e_0"/>
        <vehicle id="f.29" speed="1.822606" pos="6.922606" lane="e_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="f.16" speed="12.130289" pos="448.799019" lane="e_0"/>
        <vehicle id="f.17" speed="11.564494" pos="427.236608" lane="e_0"/>
        <vehicle id="f.18" speed="12.197126" pos="404.224657" lane="e_0"/>
        <vehicle id="f.19" speed="11.192599" pos="382.867313" lane="e_0"/>
        <vehicle id="f.20" speed="14.034771" pos="357.555342" lane="e_0"/>
        <vehicle id="f.21" speed="13.809964" pos="312.325024" lane="e_0"/>
        <vehicle id="f.22" speed="12.262099" pos="267.550837" lane="e_0"/>
        <vehicle id="f.23" speed="11.322727" pos="204.715034" lane="e_0"/>
        <vehicle id="f.24" speed="10.623212" pos="161.932817" lane="e_0"/>
        <vehicle id="f.25" speed="11.676229" pos="134.628128" lane="e_0"/>
        <vehicle id="f.26" speed="12.455730" pos="106.819979" lane="e_0"/>
        <vehicle id="f.27" speed="12.462935" pos="74.268880" lane="e_0"/>
        <vehicle id="f.28" speed="10.563691" pos="34.749021" lane="e_0"/>
        <vehicle id="f.29" speed="3.900266" pos="10.822872" lane="e_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="f.16" speed="11.325646" pos="460.124665" lane="e_0"/>
        <vehicle id="f.17" speed="12.545821" pos="439.782429" lane="e_0"/>
        <vehicle id="f.18" speed="11.901169" pos="416.125826" lane="e_0"/>
        <vehicle id="f.19" speed="12.519846" pos="395.387159" lane="e_0"/>
        <vehicle id="f.20" speed="12.145140" pos="369.700482" lane="e_0"/>
        <vehicle id="f.21" speed="13.602339" pos="325.927363" lane="e_0"/>
        <vehicle id="f.22" speed="12.975262" pos="280.526099" lane="e_0"/>
        <vehicle id="f.23" speed="11.394653" pos="216.109687" lane="e_0"/>
        <vehicle id="f.24" speed="11.108599" pos="173.041416" lane="e_0"/>
        <vehicle id="f.25" speed="10.916771" pos="145.544899" lane="e_0"/>
        <vehicle id="f.26" speed="12.059067" pos="118.879046" lane="e_0"/>
        <vehicle id="f.27" speed="12.846396" pos="87.115277" lane="e_0"/>
        <vehicle id="f.28" speed="12.167114" pos="46.916134" lane="e_0"/>
        <vehicle id="f.29" speed="6.201881" pos="17.024753" lane="e_0"/>
        <vehicle id="f.30" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="f.16" speed="11.564937" pos="471.689602" lane="e_0"/>
        <vehicle id="f.17" speed="11.554503" pos="451.336932" lane="e_0"/>
        <vehicle id="f.18" speed="12.375481" pos="428.501307" lane="e_0"/>
        <vehicle id="f.19" speed="12.091157" pos="407.478316" lane="e_0"/>
        <vehicle id="f.20" speed="13.937313" pos="383.637795" lane="e_0"/>
        <vehicle id="f.21" speed="13.673444" pos="339.600807" lane="e_0"/>
        <vehicle id="f.22" speed="12.751096" pos="293.277195" lane="e_0"/>
        <vehicle id="f.23" speed="11.346154" pos="227.455841" lane="e_0"/>
        <vehicle id="f.24" speed="10.700528" pos="183.741943" lane="e_0"/>
        <vehicle id="f.25" speed="10.905944" pos="156.450843" lane="e_0"/>
        <vehicle id="f.26" speed="11.490583" pos="130.369629" lane="e_0"/>
        <vehicle id="f.27" speed="12.087602" pos="99.202879" lane="e_0"/>
        <vehicle id="f.28" speed="14.631729" pos="61.547863" lane="e_0"/>
        <vehicle id="f.29" speed="8.075997" pos="25.100750" lane="e_0"/>
        <vehicle id="f.30" speed="2.103589" pos="7.203589" lane="e_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="f.16" speed="11.423465" pos="483.113068" lane="e_0"/>
        <vehicle id="f.17" speed="11.673637" pos="463.010569" lane="e_0"/>
        <vehicle id="f.18" speed="12.193999" pos="440.695306" lane="e_0"/>
        <vehicle id="f.19" speed="12.603325" pos="420.081640" lane="e_0"/>
        <vehicle id="f.20" speed="13.081079" pos="396.718874" lane="e_0"/>
        <vehicle id="f.21" speed="13.644121" pos="353.244928" lane="e_0"/>
        <vehicle id="f.22" speed="12.639882" pos="305.917077" lane="e_0"/>
        <vehicle id="f.23" speed="11.734090" pos="239.189931" lane="e_0"/>
        <vehicle id="f.24" speed="10.175373" pos="193.917316" lane="e_0"/>
        <vehicle id="f.25" speed="12.042876" pos="168.493718" lane="e_0"/>
        <vehicle id="f.26" speed="12.473820" pos="142.843449" lane="e_0"/>
        <vehicle id="f.27" speed="12.862918" pos="112.065797" lane="e_0"/>
        <vehicle id="f.28" speed="14.571336" pos="76.119200" lane="e_0"/>
        <vehicle id="f.29" speed="9.783821" pos="34.884571" lane="e_0"/>
        <vehicle id="f.30" speed="3.813880" pos="11.017469" lane="e_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="f.16" speed="11.802054" pos="494.915122" lane="e_0"/>
        <vehicle id="f.17" speed="11.812332" pos="474.822901" lane="e_0"/>
        <vehicle id="f.18" speed="12.002871" pos="452.698176" lane="e_0"/>
        <vehicle id="f.19" speed="11.463927" pos="431.545567" lane="e_0"/>
        <vehicle id="f.20" speed="12.813012" pos="409.531886" lane="e_0"/>
        <vehicle id="f.21" speed="13.112615" pos="366.357543" lane="e_0"/>
        <vehicle id="f.22" speed="12.866955" pos="318.784032" lane="e_0"/>
        <vehicle id="f.23" speed="11.488130" pos="250.678060" lane="e_0"/>
        <vehicle id="f.24" speed="10.635804" pos="204.553120" lane="e_0"/>
        <vehicle id="f.25" speed="11.479556" pos="179.973274" lane="e_0"/>
        <vehicle id="f.26" speed="12.222205" pos="155.065655" lane="e_0"/>
        <vehicle id="f.27" speed="12.289380" pos="124.355177" lane="e_0"/>
        <vehicle id="f.28" speed="14.841982" pos="90.961181" lane="e_0"/>
        <vehicle id="f.29" speed="11.266966" pos="46.151537" lane="e_0"/>
        <vehicle id="f.30" speed="5.225348" pos="16.242817" lane="e_0"/>
        <vehicle id="f.31" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="f.17" speed="10.958783" pos="485.781684" lane="e_0"/>
        <vehicle id="f.18" speed="11.981998" pos="464.680174" lane="e_0"/>
        <vehicle id="f.19" speed="11.888260" pos="443.433827" lane="e_0"/>
        <vehicle id="f.20" speed="11.563752" pos="421.095637" lane="e_0"/>
        <vehicle id="f.21" speed="13.766996" pos="380.124539" lane="e_0"/>
        <vehicle id="f.22" speed="13.080194" pos="331.864226" lane="e_0"/>
        <vehicle id="f.23" speed="11.162863" pos="261.840924" lane="e_0"/>
        <vehicle id="f.24" speed="10.754611" pos="215.307730" lane="e_0"/>
        <vehicle id="f.25" speed="11.147779" pos="191.121054" lane="e_0"/>
        <vehicle id="f.26" speed="11.985958" pos="167.051613" lane="e_0"/>
        <vehicle id="f.27" speed="13.044693" pos="137.399870" lane="e_0"/>
        <vehicle id="f.28" speed="14.673070" pos="105.634251" lane="e_0"/>
        <vehicle id="f.29" speed="12.011422" pos="58.162960" lane="e_0"/>
        <vehicle id="f.30" speed="6.590014" pos="22.832831" lane="e_0"/>
        <vehicle id="f.31" speed="2.599461" pos="7.699461" lane="e_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="f.17" speed="11.931621" pos="497.713305" lane="e_0"/>
        <vehicle id="f.18" speed="11.099340" pos="475.779515" lane="e_0"/>
        <vehicle id="f.19" speed="12.534584" pos="455.968411" lane="e_0"/>
        <vehicle id="f.20" speed="12.244105" pos="433.339742" lane="e_0"/>
        <vehicle id="f.21" speed="13.984188" pos="394.108727" lane="e_0"/>
        <vehicle id="f.22" speed="13.046851" pos="344.911077" lane="e_0"/>
        <vehicle id="f.23" speed="11.826215" pos="273.667138" lane="e_0"/>
        <vehicle id="f.24" speed="10.966543" pos="226.274273" lane="e_0"/>
        <vehicle id="f.25" speed="11.327263" pos="202.448317" lane="e_0"/>
        <vehicle id="f.26" speed="12.665390" pos="179.717003" lane="e_0"/>
        <vehicle id="f.27" speed="11.961521" pos="149.361392" lane="e_0"/>
        <vehicle id="f.28" speed="14.479320" pos="120.113572" lane="e_0"/>
        <vehicle id="f.29" speed="12.288847" pos="70.451807" lane="e_0"/>
        <vehicle id="f.30" speed="8.421036" pos="31.253868" lane="e_0"/>
        <vehicle id="f.31" speed="4.111579" pos="11.811040" lane="e_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="f.18" speed="12.340839" pos="488.120354" lane="e_0"/>
        <vehicle id="f.19" speed="11.403363" pos="467.371773" lane="e_0"/>
        <vehicle id="f.20" speed="12.897608" pos="446.237350" lane="e_0"/>
        <vehicle id="f.21" speed="12.912742" pos="407.021469" lane="e_0"/>
        <vehicle id="f.22" speed="13.136941" pos="358.048018" lane="e_0"/>
        <vehicle id="f.23" speed="11.685431" pos="285.352570" lane="e_0"/>
        <vehicle id="f.24" speed="10.816776" pos="237.091049" lane="e_0"/>
        <vehicle id="f.25" speed="11.125044" pos="213.573361" lane="e_0"/>
        <vehicle id="f.26" speed="12.092063" pos="191.809066" lane="e_0"/>
        <vehicle id="f.27" speed="11.879110" pos="161.240502" lane="e_0"/>
        <vehicle id="f.28" speed="13.496726" pos="133.610298" lane="e_0"/>
        <vehicle id="f.29" speed="11.809192" pos="82.261000" lane="e_0"/>
        <vehicle id="f.30" speed="9.821995" pos="41.075862" lane="e_0"/>
        <vehicle id="f.31" speed="6.212596" pos="18.023636" lane="e_0"/>
        <vehicle id="f.32" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="f.19" speed="12.297144" pos="479.668918" lane="e_0"/>
        <vehicle id="f.20" speed="11.029190" pos="457.266540" lane="e_0"/>
        <vehicle id="f.21" speed="12.927082" pos="419.948550" lane="e_0"/>
        <vehicle id="f.22" speed="12.509890" pos="370.557908" lane="e_0"/>
        <vehicle id="f.23" speed="11.556823" pos="296.909392" lane="e_0"/>
        <vehicle id="f.24" speed="10.414444" pos="247.505493" lane="e_0"/>
        <vehicle id="f.25" speed="11.270982" pos="224.844343" lane="e_0"/>
        <vehicle id="f.26" speed="12.001400" pos="203.810466" lane="e_0"/>
        <vehicle id="f.27" speed="12.779569" pos="174.020071" lane="e_0"/>
        <vehicle id="f.28" speed="13.147732" pos="146.758030" lane="e_0"/>
        <vehicle id="f.29" speed="11.687979" pos="93.948979" lane="e_0"/>
        <vehicle id="f.30" speed="11.526831" pos="52.602693" lane="e_0"/>
        <vehicle id="f.31" speed="8.665544" pos="26.689180" lane="e_0"/>
        <vehicle id="f.32" speed="2.361188" pos="7.461188" lane="e_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="f.19" speed="14.622464" pos="494.291382" lane="e_0"/>
        <vehicle id="f.20" speed="12.392097" pos="469.658637" lane="e_0"/>
        <vehicle id="f.21" speed="13.047960" pos="432.996511" lane="e_0"/>
        <vehicle id="f.22" speed="13.432544" pos="383.990453" lane="e_0"/>
        <vehicle id="f.23" speed="11.166099" pos="308.075491" lane="e_0"/>
        <vehicle id="f.24" speed="11.156502" pos="258.661995" lane="e_0"/>
        <vehicle id="f.25" speed="11.840475" pos="236.684817" lane="e_0"/>
        <vehicle id="f.26" speed="11.331046" pos="215.141512" lane="e_0"/>
        <vehicle id="f.27" speed="13.044827" pos="187.064897" lane="e_0"/>
        <vehicle id="f.28" speed="13.447653" pos="160.205683" lane="e_0"/>
        <vehicle id="f.29" speed="12.662028" pos="106.611007" lane="e_0"/>
        <vehicle id="f.30" speed="12.922530" pos="65.525223" lane="e_0"/>
        <vehicle id="f.31" speed="10.173832" pos="36.863012" lane="e_0"/>
        <vehicle id="f.32" speed="4.278095" pos="11.739283" lane="e_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="f.20" speed="13.834765" pos="483.493402" lane="e_0"/>
        <vehicle id="f.21" speed="13.179503" pos="446.176014" lane="e_0"/>
        <vehicle id="f.22" speed="12.621631" pos="396.612084" lane="e_0"/>
        <vehicle id="f.23" speed="11.278209" pos="319.353700" lane="e_0"/>
        <vehicle id="f.24" speed="11.246083" pos="269.908078" lane="e_0"/>
        <vehicle id="f.25" speed="12.020890" pos="248.705708" lane="e_0"/>
        <vehicle id="f.26" speed="11.564724" pos="226.706236" lane="e_0"/>
        <vehicle id="f.27" speed="12.091667" pos="199.156565" lane="e_0"/>
        <vehicle id="f.28" speed="14.289754" pos="174.495437" lane="e_0"/>
        <vehicle id="f.29" speed="12.776464" pos="119.387470" lane="e_0"/>
        <vehicle id="f.30" speed="15.308557" pos="80.833780" lane="e_0"/>
        <vehicle id="f.31" speed="11.586412" pos="48.449424" lane="e_0"/>
        <vehicle id="f.32" speed="5.752967" pos="17.492251" lane="e_0"/>
        <vehicle id="f.33" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="f.20" speed="14.110390" pos="497.603792" lane="e_0"/>
        <vehicle id="f.21" speed="13.101785" pos="459.277799" lane="e_0"/>
        <vehicle id="f.22" speed="12.302245" pos="408.914329" lane="e_0"/>
        <vehicle id="f.23" speed="11.088214" pos="330.441915" lane="e_0"/>
        <vehicle id="f.24" speed="11.145253" pos="281.053331" lane="e_0"/>
        <vehicle id="f.25" speed="11.249704" pos="259.955411" lane="e_0"/>
        <vehicle id="f.26" speed="12.121343" pos="238.827579" lane="e_0"/>
        <vehicle id="f.27" speed="12.511835" pos="211.668400" lane="e_0"/>
        <vehicle id="f.28" speed="13.050670" pos="187.546107" lane="e_0"/>
        <vehicle id="f.29" speed="12.595747" pos="131.983217" lane="e_0"/>
        <vehicle id="f.30" speed="15.776626" pos="96.610406" lane="e_0"/>
        <vehicle id="f.31" speed="12.949025" pos="61.398448" lane="e_0"/>
        <vehicle id="f.32" speed="7.839090" pos="25.331340" lane="e_0"/>
        <vehicle id="f.33" speed="1.839247" pos="6.939247" lane="e_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="f.21" speed="13.539674" pos="472.817473" lane="e_0"/>
        <vehicle id="f.22" speed="12.910987" pos="421.825316" lane="e_0"/>
        <vehicle id="f.23" speed="11.217307" pos="341.659222" lane="e_0"/>
        <vehicle id="f.24" speed="10.533296" pos="291.586627" lane="e_0"/>
        <vehicle id="f.25" speed="11.771011" pos="271.726423" lane="e_0"/>
        <vehicle id="f.26" speed="11.371675" pos="250.199253" lane="e_0"/>
        <vehicle id="f.27" speed="12.431454" pos="224.099854" lane="e_0"/>
        <vehicle id="f.28" speed="13.494109" pos="201.040216" lane="e_0"/>
        <vehicle id="f.29" speed="12.075521" pos="144.058738" lane="e_0"/>
        <vehicle id="f.30" speed="15.591159" pos="112.201565" lane="e_0"/>
        <vehicle id="f.31" speed="15.376839" pos="76.775287" lane="e_0"/>
        <vehicle id="f.32" speed="10.057778" pos="35.389118" lane="e_0"/>
        <vehicle id="f.33" speed="3.975833" pos="10.915080" lane="e_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="f.21" speed="13.138351" pos="485.955824" lane="e_0"/>
        <vehicle id="f.22" speed="13.298328" pos="435.123643" lane="e_0"/>
        <vehicle id="f.23" speed="11.377075" pos="353.036297" lane="e_0"/>
        <vehicle id="f.24" speed="10.342228" pos="301.928855" lane="e_0"/>
        <vehicle id="f.25" speed="10.570734" pos="282.297157" lane="e_0"/>
        <vehicle id="f.26" speed="11.817852" pos="262.017106" lane="e_0"/>
        <vehicle id="f.27" speed="12.486792" pos="236.586646" lane="e_0"/>
        <vehicle id="f.28" speed="13.087438" pos="214.127654" lane="e_0"/>
        <vehicle id="f.29" speed="11.815691" pos="155.874429" lane="e_0"/>
        <vehicle id="f.30" speed="15.259296" pos="127.460861" lane="e_0"/>
        <vehicle id="f.31" speed="14.921783" pos="91.697070" lane="e_0"/>
        <vehicle id="f.32" speed="11.667283" pos="47.056402" lane="e_0"/>
        <vehicle id="f.33" speed="5.389008" pos="16.304087" lane="e_0"/>
        <vehicle id="f.34" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="f.21" speed="13.154305" pos="499.110129" lane="e_0"/>
        <vehicle id="f.22" speed="12.848767" pos="447.972410" lane="e_0"/>
        <vehicle id="f.23" speed="11.317429" pos="364.353726" lane="e_0"/>
        <vehicle id="f.24" speed="11.458904" pos="313.387759" lane="e_0"/>
        <vehicle id="f.25" speed="10.726117" pos="293.023274" lane="e_0"/>
        <vehicle id="f.26" speed="10.701470" pos="272.718575" lane="e_0"/>
        <vehicle id="f.27" speed="12.120826" pos="248.707473" lane="e_0"/>
        <vehicle id="f.28" speed="12.519160" pos="226.646814" lane="e_0"/>
        <vehicle id="f.29" speed="11.721849" pos="167.596278" lane="e_0"/>
        <vehicle id="f.30" speed="13.987103" pos="141.447963" lane="e_0"/>
        <vehicle id="f.31" speed="15.964735" pos="107.661805" lane="e_0"/>
        <vehicle id="f.32" speed="12.861714" pos="59.918115" lane="e_0"/>
        <vehicle id="f.33" speed="7.755535" pos="24.059622" lane="e_0"/>
        <vehicle id="f.34" speed="2.127422" pos="7.227422" lane="e_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="f.22" speed="12.479880" pos="460.452291" lane="e_0"/>
        <vehicle id="f.23" speed="11.719551" pos="376.073277" lane="e_0"/>
        <vehicle id="f.24" speed="10.621371" pos="324.009130" lane="e_0"/>
        <vehicle id="f.25" speed="11.647646" pos="304.670921" lane="e_0"/>
        <vehicle id="f.26" speed="10.653664" pos="283.372239" lane="e_0"/>
        <vehicle id="f.27" speed="12.563706" pos="261.271178" lane="e_0"/>
        <vehicle id="f.28" speed="12.620522" pos="239.267336" lane="e_0"/>
        <vehicle id="f.29" speed="12.694282" pos="180.290560" lane="e_0"/>
        <vehicle id="f.30" speed="13.848117" pos="155.296080" lane="e_0"/>
        <vehicle id="f.31" speed="15.525806" pos="123.187611" lane="e_0"/>
        <vehicle id="f.32" speed="13.109526" pos="73.027642" lane="e_0"/>
        <vehicle id="f.33" speed="9.383694" pos="33.443316" lane="e_0"/>
        <vehicle id="f.34" speed="4.421636" pos="11.649058" lane="e_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="f.22" speed="12.734849" pos="473.187139" lane="e_0"/>
        <vehicle id="f.23" speed="11.927109" pos="388.000386" lane="e_0"/>
        <vehicle id="f.24" speed="10.997697" pos="335.006827" lane="e_0"/>
        <vehicle id="f.25" speed="10.448523" pos="315.119444" lane="e_0"/>
        <vehicle id="f.26" speed="11.886948" pos="295.259187" lane="e_0"/>
        <vehicle id="f.27" speed="11.323511" pos="272.594689" lane="e_0"/>
        <vehicle id="f.28" speed="12.988199" pos="252.255535" lane="e_0"/>
        <vehicle id="f.29" speed="12.851091" pos="193.141652" lane="e_0"/>
        <vehicle id="f.30" speed="13.050476" pos="168.346556" lane="e_0"/>
        <vehicle id="f.31" speed="15.524787" pos="138.712398" lane="e_0"/>
        <vehicle id="f.32" speed="13.679811" pos="86.707453" lane="e_0"/>
        <vehicle id="f.33" speed="11.006994" pos="44.450310" lane="e_0"/>
        <vehicle id="f.34" speed="5.730990" pos="17.380047" lane="e_0"/>
        <vehicle id="f.35" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="f.22" speed="12.752454" pos="485.939594" lane="e_0"/>
        <vehicle id="f.23" speed="11.636580" pos="399.636966" lane="e_0"/>
        <vehicle id="f.24" speed="11.426793" pos="346.433620" lane="e_0"/>
        <vehicle id="f.25" speed="10.545627" pos="325.665071" lane="e_0"/>
        <vehicle id="f.26" speed="10.568110" pos="305.827297" lane="e_0"/>
        <vehicle id="f.27" speed="12.201625" pos="284.796314" lane="e_0"/>
        <vehicle id="f.28" speed="11.104358" pos="263.359893" lane="e_0"/>
        <vehicle id="f.29" speed="11.931552" pos="205.073203" lane="e_0"/>
        <vehicle id="f.30" speed="13.884121" pos="182.230677" lane="e_0"/>
        <vehicle id="f.31" speed="14.835497" pos="153.547894" lane="e_0"/>
        <vehicle id="f.32" speed="13.749504" pos="100.456957" lane="e_0"/>
        <vehicle id="f.33" speed="12.365798" pos="56.816108" lane="e_0"/>
        <vehicle id="f.34" speed="8.309223" pos="25.689270" lane="e_0"/>
        <vehicle id="f.35" speed="2.051942" pos="7.151942" lane="e_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="f.22" speed="12.254064" pos="498.193658" lane="e_0"/>
        <vehicle id="f.23" speed="11.454723" pos="411.091689" lane="e_0"/>
        <vehicle id="f.24" speed="11.227987" pos="357.661607" lane="e_0"/>
        <vehicle id="f.25" speed="11.582114" pos="337.247186" lane="e_0"/>
        <vehicle id="f.26" speed="10.291898" pos="316.119195" lane="e_0"/>
        <vehicle id="f.27" speed="10.738387" pos="295.534701" lane="e_0"/>
        <vehicle id="f.28" speed="12.569206" pos="275.929099" lane="e_0"/>
        <vehicle id="f.29" speed="12.328972" pos="217.402175" lane="e_0"/>
        <vehicle id="f.30" speed="12.582522" pos="194.813199" lane="e_0"/>
        <vehicle id="f.31" speed="14.819871" pos="168.367765" lane="e_0"/>
        <vehicle id="f.32" speed="12.825973" pos="113.282929" lane="e_0"/>
        <vehicle id="f.33" speed="14.178977" pos="70.995086" lane="e_0"/>
        <vehicle id="f.34" speed="9.757517" pos="35.446788" lane="e_0"/>
        <vehicle id="f.35" speed="3.872691" pos="11.024633" lane="e_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="f.23" speed="11.150358" pos="422.242046" lane="e_0"/>
        <vehicle id="f.24" speed="10.199255" pos="367.860862" lane="e_0"/>
        <vehicle id="f.25" speed="11.664796" pos="348.911982" lane="e_0"/>
        <vehicle id="f.26" speed="11.306723" pos="327.425918" lane="e_0"/>
        <vehicle id="f.27" speed="10.922787" pos="306.457488" lane="e_0"/>
        <vehicle id="f.28" speed="10.011826" pos="285.940924" lane="e_0"/>
        <vehicle id="f.29" speed="12.423295" pos="229.825470" lane="e_0"/>
        <vehicle id="f.30" speed="13.210266" pos="208.023464" lane="e_0"/>
        <vehicle id="f.31" speed="14.177562" pos="182.545327" lane="e_0"/>
        <vehicle id="f.32" speed="13.432789" pos="126.715718" lane="e_0"/>
        <vehicle id="f.33" speed="16.176106" pos="87.171191" lane="e_0"/>
        <vehicle id="f.34" speed="11.911845" pos="47.358633" lane="e_0"/>
        <vehicle id="f.35" speed="5.727609" pos="16.752242" lane="e_0"/>
        <vehicle id="f.36" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="f.23" speed="11.286968" pos="433.529014" lane="e_0"/>
        <vehicle id="f.24" speed="10.657231" pos="378.518093" lane="e_0"/>
        <vehicle id="f.25" speed="10.384282" pos="359.296263" lane="e_0"/>
        <vehicle id="f.26" speed="11.482096" pos="338.908014" lane="e_0"/>
        <vehicle id="f.27" speed="11.714571" pos="318.172058" lane="e_0"/>
        <vehicle id="f.28" speed="11.605820" pos="297.546744" lane="e_0"/>
        <vehicle id="f.29" speed="12.418465" pos="242.243935" lane="e_0"/>
        <vehicle id="f.30" speed="12.475251" pos="220.498715" lane="e_0"/>
        <vehicle id="f.31" speed="13.356246" pos="195.901573" lane="e_0"/>
        <vehicle id="f.32" speed="12.774633" pos="139.490351" lane="e_0"/>
        <vehicle id="f.33" speed="15.705941" pos="102.877132" lane="e_0"/>
        <vehicle id="f.34" speed="13.016214" pos="60.374847" lane="e_0"/>
        <vehicle id="f.35" speed="7.683904" pos="24.436146" lane="e_0"/>
        <vehicle id="f.36" speed="1.368588" pos="6.468588" lane="e_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="f.23" speed="11.601629" pos="445.130643" lane="e_0"/>
        <vehicle id="f.24" speed="10.596148" pos="389.114242" lane="e_0"/>
        <vehicle id="f.25" speed="10.665264" pos="369.961527" lane="e_0"/>
        <vehicle id="f.26" speed="10.583595" pos="349.491610" lane="e_0"/>
        <vehicle id="f.27" speed="11.492833" pos="329.664891" lane="e_0"/>
        <vehicle id="f.28" speed="11.002754" pos="308.549497" lane="e_0"/>
        <vehicle id="f.29" speed="12.173019" pos="254.416954" lane="e_0"/>
        <vehicle id="f.30" speed="11.870418" pos="232.369133" lane="e_0"/>
        <vehicle id="f.31" speed="13.570056" pos="209.471629" lane="e_0"/>
        <vehicle id="f.32" speed="13.748880" pos="153.239231" lane="e_0"/>
        <vehicle id="f.33" speed="15.014729" pos="117.891860" lane="e_0"/>
        <vehicle id="f.34" speed="12.931959" pos="73.306805" lane="e_0"/>
        <vehicle id="f.35" speed="9.768587" pos="34.204733" lane="e_0"/>
        <vehicle id="f.36" speed="3.075126" pos="9.543714" lane="e_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="f.23" speed="11.907908" pos="457.038552" lane="e_0"/>
        <vehicle id="f.24" speed="10.659665" pos="399.773906" lane="e_0"/>
        <vehicle id="f.25" speed="10.183963" pos="380.145491" lane="e_0"/>
        <vehicle id="f.26" speed="10.911435" pos="360.403045" lane="e_0"/>
        <vehicle id="f.27" speed="10.659834" pos="340.324725" lane="e_0"/>
        <vehicle id="f.28" speed="11.058706" pos="319.608203" lane="e_0"/>
        <vehicle id="f.29" speed="12.290814" pos="266.707768" lane="e_0"/>
        <vehicle id="f.30" speed="12.908881" pos="245.278014" lane="e_0"/>
        <vehicle id="f.31" speed="12.871759" pos="222.343388" lane="e_0"/>
        <vehicle id="f.32" speed="13.822754" pos="167.061985" lane="e_0"/>
        <vehicle id="f.33" speed="15.406636" pos="133.298496" lane="e_0"/>
        <vehicle id="f.34" speed="13.690588" pos="86.997394" lane="e_0"/>
        <vehicle id="f.35" speed="12.151501" pos="46.356234" lane="e_0"/>
        <vehicle id="f.36" speed="4.715013" pos="14.258727" lane="e_0"/>
        <vehicle id="f.37" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="f.23" speed="11.747197" pos="468.785748" lane="e_0"/>
        <vehicle id="f.24" speed="10.659507" pos="410.433413" lane="e_0"/>
        <vehicle id="f.25" speed="10.487732" pos="390.633222" lane="e_0"/>
        <vehicle id="f.26" speed="9.674486" pos="370.077531" lane="e_0"/>
        <vehicle id="f.27" speed="11.005670" pos="351.330395" lane="e_0"/>
        <vehicle id="f.28" speed="11.291303" pos="330.899506" lane="e_0"/>
        <vehicle id="f.29" speed="12.562390" pos="279.270158" lane="e_0"/>
        <vehicle id="f.30" speed="12.369118" pos="257.647131" lane="e_0"/>
        <vehicle id="f.31" speed="12.713008" pos="235.056396" lane="e_0"/>
        <vehicle id="f.32" speed="13.341526" pos="180.403510" lane="e_0"/>
        <vehicle id="f.33" speed="15.472665" pos="148.771162" lane="e_0"/>
        <vehicle id="f.34" speed="12.744306" pos="99.741700" lane="e_0"/>
        <vehicle id="f.35" speed="13.684289" pos="60.040523" lane="e_0"/>
        <vehicle id="f.36" speed="7.219001" pos="21.477728" lane="e_0"/>
        <vehicle id="f.37" speed="1.844743" pos="6.944743" lane="e_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="f.23" speed="12.344586" pos="481.130335" lane="e_0"/>
        <vehicle id="f.24" speed="10.626228" pos="421.059641" lane="e_0"/>
        <vehicle id="f.25" speed="10.477820" pos="401.111043" lane="e_0"/>
        <vehicle id="f.26" speed="10.192279" pos="380.269810" lane="e_0"/>
        <vehicle id="f.27" speed="9.022296" pos="360.352692" lane="e_0"/>
        <vehicle id="f.28" speed="10.620148" pos="341.519653" lane="e_0"/>
        <vehicle id="f.29" speed="12.344221" pos="291.614379" lane="e_0"/>
        <vehicle id="f.30" speed="12.428381" pos="270.075513" lane="e_0"/>
        <vehicle id="f.31" speed="12.112088" pos="247.168484" lane="e_0"/>
        <vehicle id="f.32" speed="12.995895" pos="193.399406" lane="e_0"/>
        <vehicle id="f.33" speed="15.044470" pos="163.815631" lane="e_0"/>
        <vehicle id="f.34" speed="13.323357" pos="113.065057" lane="e_0"/>
        <vehicle id="f.35" speed="13.958442" pos="73.998965" lane="e_0"/>
        <vehicle id="f.36" speed="9.694650" pos="31.172378" lane="e_0"/>
        <vehicle id="f.37" speed="3.528985" pos="10.473728" lane="e_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="f.23" speed="11.106988" pos="492.237323" lane="e_0"/>
        <vehicle id="f.24" speed="10.816088" pos="431.875729" lane="e_0"/>
        <vehicle id="f.25" speed="10.452786" pos="411.563829" lane="e_0"/>
        <vehicle id="f.26" speed="11.336565" pos="391.606375" lane="e_0"/>
        <vehicle id="f.27" speed="10.780000" pos="371.132692" lane="e_0"/>
        <vehicle id="f.28" speed="9.531820" pos="351.051473" lane="e_0"/>
        <vehicle id="f.29" speed="12.812166" pos="304.426545" lane="e_0"/>
        <vehicle id="f.30" speed="12.246541" pos="282.322054" lane="e_0"/>
        <vehicle id="f.31" speed="12.476645" pos="259.645129" lane="e_0"/>
        <vehicle id="f.32" speed="13.256555" pos="206.655960" lane="e_0"/>
        <vehicle id="f.33" speed="14.608915" pos="178.424547" lane="e_0"/>
        <vehicle id="f.34" speed="13.103458" pos="126.168514" lane="e_0"/>
        <vehicle id="f.35" speed="13.695017" pos="87.693982" lane="e_0"/>
        <vehicle id="f.36" speed="11.427973" pos="42.600350" lane="e_0"/>
        <vehicle id="f.37" speed="5.804035" pos="16.277763" lane="e_0"/>
        <vehicle id="f.38" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="f.24" speed="11.016479" pos="442.892209" lane="e_0"/>
        <vehicle id="f.25" speed="11.003796" pos="422.567625" lane="e_0"/>
        <vehicle id="f.26" speed="10.189965" pos="401.796340" lane="e_0"/>
        <vehicle id="f.27" speed="11.491899" pos="382.624592" lane="e_0"/>
        <vehicle id="f.28" speed="11.057395" pos="362.108868" lane="e_0"/>
        <vehicle id="f.29" speed="12.763732" pos="317.190277" lane="e_0"/>
        <vehicle id="f.30" speed="13.344180" pos="295.666234" lane="e_0"/>
        <vehicle id="f.31" speed="12.523678" pos="272.168808" lane="e_0"/>
        <vehicle id="f.32" speed="13.600855" pos="220.256815" lane="e_0"/>
        <vehicle id="f.33" speed="14.279379" pos="192.703925" lane="e_0"/>
        <vehicle id="f.34" speed="12.739628" pos="138.908143" lane="e_0"/>
        <vehicle id="f.35" speed="14.055279" pos="101.749261" lane="e_0"/>
        <vehicle id="f.36" speed="13.447850" pos="56.048200" lane="e_0"/>
        <vehicle id="f.37" speed="7.740523" pos="24.018285" lane="e_0"/>
        <vehicle id="f.38" speed="1.834179" pos="6.934179" lane="e_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="f.24" speed="10.526527" pos="453.418736" lane="e_0"/>
        <vehicle id="f.25" speed="11.215389" pos="433.783014" lane="e_0"/>
        <vehicle id="f.26" speed="11.510732" pos="413.307072" lane="e_0"/>
        <vehicle id="f.27" speed="10.641378" pos="393.265969" lane="e_0"/>
        <vehicle id="f.28" speed="11.644537" pos="373.753406" lane="e_0"/>
        <vehicle id="f.29" speed="12.104383" pos="329.294659" lane="e_0"/>
        <vehicle id="f.30" speed="12.650581" pos="308.316815" lane="e_0"/>
        <vehicle id="f.31" speed="13.881452" pos="286.050259" lane="e_0"/>
        <vehicle id="f.32" speed="13.703563" pos="233.960379" lane="e_0"/>
        <vehicle id="f.33" speed="14.086141" pos="206.790066" lane="e_0"/>
        <vehicle id="f.34" speed="13.131135" pos="152.039278" lane="e_0"/>
        <vehicle id="f.35" speed="13.819600" pos="115.568861" lane="e_0"/>
        <vehicle id="f.36" speed="12.907663" pos="68.955864" lane="e_0"/>
        <vehicle id="f.37" speed="10.245400" pos="34.263685" lane="e_0"/>
        <vehicle id="f.38" speed="3.239962" pos="10.174141" lane="e_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="f.24" speed="11.167321" pos="464.586057" lane="e_0"/>
        <vehicle id="f.25" speed="10.254508" pos="444.037522" lane="e_0"/>
        <vehicle id="f.26" speed="11.723018" pos="425.030090" lane="e_0"/>
        <vehicle id="f.27" speed="11.295605" pos="404.561574" lane="e_0"/>
        <vehicle id="f.28" speed="11.016331" pos="384.769736" lane="e_0"/>
        <vehicle id="f.29" speed="12.101581" pos="341.396241" lane="e_0"/>
        <vehicle id="f.30" speed="11.972027" pos="320.288841" lane="e_0"/>
        <vehicle id="f.31" speed="12.067050" pos="298.117309" lane="e_0"/>
        <vehicle id="f.32" speed="13.218244" pos="247.178623" lane="e_0"/>
        <vehicle id="f.33" speed="14.912385" pos="221.702452" lane="e_0"/>
        <vehicle id="f.34" speed="13.781186" pos="165.820464" lane="e_0"/>
        <vehicle id="f.35" speed="14.074921" pos="129.643782" lane="e_0"/>
        <vehicle id="f.36" speed="13.150516" pos="82.106380" lane="e_0"/>
        <vehicle id="f.37" speed="11.775141" pos="46.038826" lane="e_0"/>
        <vehicle id="f.38" speed="5.793424" pos="15.967565" lane="e_0"/>
        <vehicle id="f.39" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="f.24" speed="10.830538" pos="475.416595" lane="e_0"/>
        <vehicle id="f.25" speed="11.391493" pos="455.429015" lane="e_0"/>
        <vehicle id="f.26" speed="9.704047" pos="434.734138" lane="e_0"/>
        <vehicle id="f.27" speed="11.979258" pos="416.540832" lane="e_0"/>
        <vehicle id="f.28" speed="11.330324" pos="396.100060" lane="e_0"/>
        <vehicle id="f.29" speed="12.912767" pos="354.309008" lane="e_0"/>
        <vehicle id="f.30" speed="12.444124" pos="332.732966" lane="e_0"/>
        <vehicle id="f.31" speed="11.745466" pos="309.862775" lane="e_0"/>
        <vehicle id="f.32" speed="13.600910" pos="260.779533" lane="e_0"/>
        <vehicle id="f.33" speed="13.659635" pos="235.362086" lane="e_0"/>
        <vehicle id="f.34" speed="13.290972" pos="179.111436" lane="e_0"/>
        <vehicle id="f.35" speed="13.844861" pos="143.488642" lane="e_0"/>
        <vehicle id="f.36" speed="12.964580" pos="95.070960" lane="e_0"/>
        <vehicle id="f.37" speed="13.605252" pos="59.644079" lane="e_0"/>
        <vehicle id="f.38" speed="8.135162" pos="24.102728" lane="e_0"/>
        <vehicle id="f.39" speed="2.302440" pos="7.402440" lane="e_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="f.24" speed="10.495517" pos="485.912112" lane="e_0"/>
        <vehicle id="f.25" speed="10.140368" pos="465.569383" lane="e_0"/>
        <vehicle id="f.26" speed="10.755611" pos="445.489749" lane="e_0"/>
        <vehicle id="f.27" speed="10.025731" pos="426.566563" lane="e_0"/>
        <vehicle id="f.28" speed="11.430341" pos="407.530401" lane="e_0"/>
        <vehicle id="f.29" speed="12.900193" pos="367.209201" lane="e_0"/>
        <vehicle id="f.30" speed="12.408116" pos="345.141082" lane="e_0"/>
        <vehicle id="f.31" speed="12.494012" pos="322.356787" lane="e_0"/>
        <vehicle id="f.32" speed="13.011661" pos="273.791194" lane="e_0"/>
        <vehicle id="f.33" speed="13.969122" pos="249.331208" lane="e_0"/>
        <vehicle id="f.34" speed="13.044109" pos="192.155545" lane="e_0"/>
        <vehicle id="f.35" speed="13.337101" pos="156.825743" lane="e_0"/>
        <vehicle id="f.36" speed="13.361204" pos="108.432164" lane="e_0"/>
        <vehicle id="f.37" speed="15.037390" pos="74.681468" lane="e_0"/>
        <vehicle id="f.38" speed="9.496847" pos="33.599575" lane="e_0"/>
        <vehicle id="f.39" speed="4.531119" pos="11.933560" lane="e_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="f.24" speed="10.677170" pos="496.589281" lane="e_0"/>
        <vehicle id="f.25" speed="10.055741" pos="475.625125" lane="e_0"/>
        <vehicle id="f.26" speed="10.702763" pos="456.192512" lane="e_0"/>
        <vehicle id="f.27" speed="10.083426" pos="436.649989" lane="e_0"/>
        <vehicle id="f.28" speed="9.232778" pos="416.763180" lane="e_0"/>
        <vehicle id="f.29" speed="12.237018" pos="379.446218" lane="e_0"/>
        <vehicle id="f.30" speed="12.683366" pos="357.824448" lane="e_0"/>
        <vehicle id="f.31" speed="13.096710" pos="335.453497" lane="e_0"/>
        <vehicle id="f.32" speed="13.361528" pos="287.152722" lane="e_0"/>
        <vehicle id="f.33" speed="13.836099" pos="263.167307" lane="e_0"/>
        <vehicle id="f.34" speed="13.170836" pos="205.326381" lane="e_0"/>
        <vehicle id="f.35" speed="13.036234" pos="169.861977" lane="e_0"/>
        <vehicle id="f.36" speed="12.676732" pos="121.108897" lane="e_0"/>
        <vehicle id="f.37" speed="15.867610" pos="90.549078" lane="e_0"/>
        <vehicle id="f.38" speed="11.525198" pos="45.124773" lane="e_0"/>
        <vehicle id="f.39" speed="6.182021" pos="18.115581" lane="e_0"/>
        <vehicle id="f.40" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="f.25" speed="10.447195" pos="486.072320" lane="e_0"/>
        <vehicle id="f.26" speed="10.317709" pos="466.510221" lane="e_0"/>
        <vehicle id="f.27" speed="10.737888" pos="447.387877" lane="e_0"/>
        <vehicle id="f.28" speed="10.095113" pos="426.858292" lane="e_0"/>
        <vehicle id="f.29" speed="12.766379" pos="392.212597" lane="e_0"/>
        <vehicle id="f.30" speed="12.653916" pos="370.478364" lane="e_0"/>
        <vehicle id="f.31" speed="12.205421" pos="347.658918" lane="e_0"/>
        <vehicle id="f.32" speed="13.645291" pos="300.798013" lane="e_0"/>
        <vehicle id="f.33" speed="13.465856" pos="276.633163" lane="e_0"/>
        <vehicle id="f.34" speed="12.775788" pos="218.102169" lane="e_0"/>
        <vehicle id="f.35" speed="12.930360" pos="182.792337" lane="e_0"/>
        <vehicle id="f.36" speed="13.166514" pos="134.275410" lane="e_0"/>
        <vehicle id="f.37" speed="14.550226" pos="105.099304" lane="e_0"/>
        <vehicle id="f.38" speed="13.170683" pos="58.295456" lane="e_0"/>
        <vehicle id="f.39" speed="7.947028" pos="26.062608" lane="e_0"/>
        <vehicle id="f.40" speed="1.880568" pos="6.980568" lane="e_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="f.25" speed="10.838911" pos="496.911231" lane="e_0"/>
        <vehicle id="f.26" speed="10.571378" pos="477.081598" lane="e_0"/>
        <vehicle id="f.27" speed="10.580062" pos="457.967939" lane="e_0"/>
        <vehicle id="f.28" speed="11.248077" pos="438.106369" lane="e_0"/>
        <vehicle id="f.29" speed="11.782093" pos="403.994690" lane="e_0"/>
        <vehicle id="f.30" speed="11.995997" pos="382.474360" lane="e_0"/>
        <vehicle id="f.31" speed="13.326038" pos="360.984956" lane="e_0"/>
        <vehicle id="f.32" speed="13.917463" pos="314.715476" lane="e_0"/>
        <vehicle id="f.33" speed="14.091995" pos="290.725158" lane="e_0"/>
        <vehicle id="f.34" speed="13.314439" pos="231.416608" lane="e_0"/>
        <vehicle id="f.35" speed="13.820659" pos="196.612996" lane="e_0"/>
        <vehicle id="f.36" speed="12.470263" pos="146.745673" lane="e_0"/>
        <vehicle id="f.37" speed="14.631558" pos="119.730862" lane="e_0"/>
        <vehicle id="f.38" speed="14.073566" pos="72.369022" lane="e_0"/>
        <vehicle id="f.39" speed="9.421860" pos="35.484468" lane="e_0"/>
        <vehicle id="f.40" speed="4.291728" pos="11.272296" lane="e_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="f.26" speed="11.285701" pos="488.367299" lane="e_0"/>
        <vehicle id="f.27" speed="10.362509" pos="468.330448" lane="e_0"/>
        <vehicle id="f.28" speed="10.577797" pos="448.684165" lane="e_0"/>
        <vehicle id="f.29" speed="12.859190" pos="416.853880" lane="e_0"/>
        <vehicle id="f.30" speed="11.901595" pos="394.375955" lane="e_0"/>
        <vehicle id="f.31" speed="12.562836" pos="373.547791" lane="e_0"/>
        <vehicle id="f.32" speed="13.839127" pos="328.554604" lane="e_0"/>
        <vehicle id="f.33" speed="13.411247" pos="304.136405" lane="e_0"/>
        <vehicle id="f.34" speed="13.477792" pos="244.894400" lane="e_0"/>
        <vehicle id="f.35" speed="13.451038" pos="210.064034" lane="e_0"/>
        <vehicle id="f.36" speed="13.056700" pos="159.802373" lane="e_0"/>
        <vehicle id="f.37" speed="14.405755" pos="134.136617" lane="e_0"/>
        <vehicle id="f.38" speed="14.986195" pos="87.355218" lane="e_0"/>
        <vehicle id="f.39" speed="11.735872" pos="47.220340" lane="e_0"/>
        <vehicle id="f.40" speed="6.771732" pos="18.044028" lane="e_0"/>
        <vehicle id="f.41" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="f.27" speed="10.963719" pos="479.294168" lane="e_0"/>
        <vehicle id="f.28" speed="10.550879" pos="459.235045" lane="e_0"/>
        <vehicle id="f.29" speed="12.564167" pos="429.418047" lane="e_0"/>
        <vehicle id="f.30" speed="12.735481" pos="407.111436" lane="e_0"/>
        <vehicle id="f.31" speed="11.999539" pos="385.547330" lane="e_0"/>
        <vehicle id="f.32" speed="13.125665" pos="341.680268" lane="e_0"/>
        <vehicle id="f.33" speed="13.803828" pos="317.940233" lane="e_0"/>
        <vehicle id="f.34" speed="13.169699" pos="258.064099" lane="e_0"/>
        <vehicle id="f.35" speed="13.437293" pos="223.501327" lane="e_0"/>
        <vehicle id="f.36" speed="13.252153" pos="173.054526" lane="e_0"/>
        <vehicle id="f.37" speed="13.679833" pos="147.816450" lane="e_0"/>
        <vehicle id="f.38" speed="14.948049" pos="102.303267" lane="e_0"/>
        <vehicle id="f.39" speed="12.162881" pos="59.383221" lane="e_0"/>
        <vehicle id="f.40" speed="8.338638" pos="26.382666" lane="e_0"/>
        <vehicle id="f.41" speed="1.356465" pos="6.456465" lane="e_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="f.27" speed="12.109880" pos="491.404048" lane="e_0"/>
        <vehicle id="f.28" speed="11.303758" pos="470.538803" lane="e_0"/>
        <vehicle id="f.29" speed="12.130632" pos="441.548680" lane="e_0"/>
        <vehicle id="f.30" speed="13.128395" pos="420.239832" lane="e_0"/>
        <vehicle id="f.31" speed="12.946279" pos="398.493610" lane="e_0"/>
        <vehicle id="f.32" speed="13.455570" pos="355.135839" lane="e_0"/>
        <vehicle id="f.33" speed="13.982240" pos="331.922473" lane="e_0"/>
        <vehicle id="f.34" speed="13.050622" pos="271.114721" lane="e_0"/>
        <vehicle id="f.35" speed="12.989919" pos="236.491246" lane="e_0"/>
        <vehicle id="f.36" speed="13.482212" pos="186.536738" lane="e_0"/>
        <vehicle id="f.37" speed="13.645021" pos="161.461471" lane="e_0"/>
        <vehicle id="f.38" speed="14.903915" pos="117.207183" lane="e_0"/>
        <vehicle id="f.39" speed="11.284508" pos="70.667729" lane="e_0"/>
        <vehicle id="f.40" speed="10.865918" pos="37.248584" lane="e_0"/>
        <vehicle id="f.41" speed="3.294978" pos="9.751443" lane="e_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="f.28" speed="12.258392" pos="482.797194" lane="e_0"/>
        <vehicle id="f.29" speed="12.693447" pos="454.242126" lane="e_0"/>
        <vehicle id="f.30" speed="12.444955" pos="432.684787" lane="e_0"/>
        <vehicle id="f.31" speed="13.007079" pos="411.500689" lane="e_0"/>
        <vehicle id="f.32" speed="12.789754" pos="367.925592" lane="e_0"/>
        <vehicle id="f.33" speed="12.735179" pos="344.657652" lane="e_0"/>
        <vehicle id="f.34" speed="12.584370" pos="283.699091" lane="e_0"/>
        <vehicle id="f.35" speed="14.036723" pos="250.527968" lane="e_0"/>
        <vehicle id="f.36" speed="13.018069" pos="199.554806" lane="e_0"/>
        <vehicle id="f.37" speed="14.486548" pos="175.948019" lane="e_0"/>
        <vehicle id="f.38" speed="14.478107" pos="131.685289" lane="e_0"/>
        <vehicle id="f.39" speed="12.121768" pos="82.789498" lane="e_0"/>
        <vehicle id="f.40" speed="12.211495" pos="49.460080" lane="e_0"/>
        <vehicle id="f.41" speed="5.836069" pos="15.587511" lane="e_0"/>
        <vehicle id="f.42" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="f.28" speed="14.566711" pos="497.363906" lane="e_0"/>
        <vehicle id="f.29" speed="11.723909" pos="465.966035" lane="e_0"/>
        <vehicle id="f.30" speed="12.444882" pos="445.129669" lane="e_0"/>
        <vehicle id="f.31" speed="11.867554" pos="423.368243" lane="e_0"/>
        <vehicle id="f.32" speed="13.103616" pos="381.029209" lane="e_0"/>
        <vehicle id="f.33" speed="13.066810" pos="357.724462" lane="e_0"/>
        <vehicle id="f.34" speed="13.411833" pos="297.110925" lane="e_0"/>
        <vehicle id="f.35" speed="13.442711" pos="263.970679" lane="e_0"/>
        <vehicle id="f.36" speed="13.035045" pos="212.589851" lane="e_0"/>
        <vehicle id="f.37" speed="13.094449" pos="189.042468" lane="e_0"/>
        <vehicle id="f.38" speed="15.260314" pos="146.945604" lane="e_0"/>
        <vehicle id="f.39" speed="12.029262" pos="94.818760" lane="e_0"/>
        <vehicle id="f.40" speed="13.264129" pos="62.724209" lane="e_0"/>
        <vehicle id="f.41" speed="7.340251" pos="22.927763" lane="e_0"/>
        <vehicle id="f.42" speed="2.536298" pos="7.636298" lane="e_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="f.29" speed="12.235914" pos="478.201949" lane="e_0"/>
        <vehicle id="f.30" speed="11.023744" pos="456.153414" lane="e_0"/>
        <vehicle id="f.31" speed="12.452720" pos="435.820963" lane="e_0"/>
        <vehicle id="f.32" speed="12.863567" pos="393.892775" lane="e_0"/>
        <vehicle id="f.33" speed="12.871951" pos="370.596413" lane="e_0"/>
        <vehicle id="f.34" speed="13.569200" pos="310.680124" lane="e_0"/>
        <vehicle id="f.35" speed="14.027000" pos="277.997679" lane="e_0"/>
        <vehicle id="f.36" speed="12.347260" pos="224.937111" lane="e_0"/>
        <vehicle id="f.37" speed="13.670854" pos="202.713322" lane="e_0"/>
        <vehicle id="f.38" speed="14.530220" pos="161.475823" lane="e_0"/>
        <vehicle id="f.39" speed="11.871624" pos="106.690384" lane="e_0"/>
        <vehicle id="f.40" speed="13.318623" pos="76.042831" lane="e_0"/>
        <vehicle id="f.41" speed="9.679978" pos="32.607740" lane="e_0"/>
        <vehicle id="f.42" speed="4.461046" pos="12.097344" lane="e_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="f.29" speed="12.422481" pos="490.624430" lane="e_0"/>
        <vehicle id="f.30" speed="12.271915" pos="468.425329" lane="e_0"/>
        <vehicle id="f.31" speed="11.122569" pos="446.943532" lane="e_0"/>
        <vehicle id="f.32" speed="13.339852" pos="407.232627" lane="e_0"/>
        <vehicle id="f.33" speed="13.307040" pos="383.903453" lane="e_0"/>
        <vehicle id="f.34" speed="13.715605" pos="324.395729" lane="e_0"/>
        <vehicle id="f.35" speed="13.644903" pos="291.642582" lane="e_0"/>
        <vehicle id="f.36" speed="12.302006" pos="237.239117" lane="e_0"/>
        <vehicle id="f.37" speed="12.994863" pos="215.708186" lane="e_0"/>
        <vehicle id="f.38" speed="14.385782" pos="175.861606" lane="e_0"/>
        <vehicle id="f.39" speed="11.604550" pos="118.294934" lane="e_0"/>
        <vehicle id="f.40" speed="13.277504" pos="89.320335" lane="e_0"/>
        <vehicle id="f.41" speed="10.987764" pos="43.595504" lane="e_0"/>
        <vehicle id="f.42" speed="6.785694" pos="18.883038" lane="e_0"/>
        <vehicle id="f.43" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="f.30" speed="12.539784" pos="480.965113" lane="e_0"/>
        <vehicle id="f.31" speed="12.723372" pos="459.666904" lane="e_0"/>
        <vehicle id="f.32" speed="13.352792" pos="420.585420" lane="e_0"/>
        <vehicle id="f.33" speed="12.858249" pos="396.761703" lane="e_0"/>
        <vehicle id="f.34" speed="12.934828" pos="337.330557" lane="e_0"/>
        <vehicle id="f.35" speed="13.955504" pos="305.598086" lane="e_0"/>
        <vehicle id="f.36" speed="12.869468" pos="250.108585" lane="e_0"/>
        <vehicle id="f.37" speed="12.716379" pos="228.424565" lane="e_0"/>
        <vehicle id="f.38" speed="15.032592" pos="190.894198" lane="e_0"/>
        <vehicle id="f.39" speed="12.103274" pos="130.398208" lane="e_0"/>
        <vehicle id="f.40" speed="13.763457" pos="103.083792" lane="e_0"/>
        <vehicle id="f.41" speed="12.868858" pos="56.464361" lane="e_0"/>
        <vehicle id="f.42" speed="9.178389" pos="28.061428" lane="e_0"/>
        <vehicle id="f.43" speed="1.570506" pos="6.670506" lane="e_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="f.30" speed="15.073657" pos="496.038771" lane="e_0"/>
        <vehicle id="f.31" speed="12.238782" pos="471.905686" lane="e_0"/>
        <vehicle id="f.32" speed="12.751737" pos="433.337156" lane="e_0"/>
        <vehicle id="f.33" speed="13.084192" pos="409.845894" lane="e_0"/>
        <vehicle id="f.34" speed="13.504166" pos="350.834723" lane="e_0"/>
        <vehicle id="f.35" speed="13.153946" pos="318.752032" lane="e_0"/>
        <vehicle id="f.36" speed="12.677792" pos="262.786377" lane="e_0"/>
        <vehicle id="f.37" speed="13.030198" pos="241.454763" lane="e_0"/>
        <vehicle id="f.38" speed="14.607400" pos="205.501597" lane="e_0"/>
        <vehicle id="f.39" speed="11.657660" pos="142.055868" lane="e_0"/>
        <vehicle id="f.40" speed="13.255692" pos="116.339483" lane="e_0"/>
        <vehicle id="f.41" speed="12.742003" pos="69.206364" lane="e_0"/>
        <vehicle id="f.42" speed="10.620216" pos="38.681643" lane="e_0"/>
        <vehicle id="f.43" speed="2.894553" pos="9.565059" lane="e_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="f.31" speed="14.733387" pos="486.639073" lane="e_0"/>
        <vehicle id="f.32" speed="13.503510" pos="446.840667" lane="e_0"/>
        <vehicle id="f.33" speed="13.552982" pos="423.398877" lane="e_0"/>
        <vehicle id="f.34" speed="12.959124" pos="363.793847" lane="e_0"/>
        <vehicle id="f.35" speed="13.330245" pos="332.082277" lane="e_0"/>
        <vehicle id="f.36" speed="12.999962" pos="275.786338" lane="e_0"/>
        <vehicle id="f.37" speed="11.777895" pos="253.232658" lane="e_0"/>
        <vehicle id="f.38" speed="14.643791" pos="220.145388" lane="e_0"/>
        <vehicle id="f.39" speed="12.192834" pos="154.248702" lane="e_0"/>
        <vehicle id="f.40" speed="12.699989" pos="129.039472" lane="e_0"/>
        <vehicle id="f.41" speed="12.445177" pos="81.651541" lane="e_0"/>
        <vehicle id="f.42" speed="12.672524" pos="51.354167" lane="e_0"/>
        <vehicle id="f.43" speed="4.217159" pos="13.782218" lane="e_0"/>
        <vehicle id="f.44" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="f.32" speed="13.500318" pos="460.340985" lane="e_0"/>
        <vehicle id="f.33" speed="13.315553" pos="436.714430" lane="e_0"/>
        <vehicle id="f.34" speed="13.059615" pos="376.853462" lane="e_0"/>
        <vehicle id="f.35" speed="13.073844" pos="345.156121" lane="e_0"/>
        <vehicle id="f.36" speed="12.224068" pos="288.010407" lane="e_0"/>
        <vehicle id="f.37" speed="12.704575" pos="265.937233" lane="e_0"/>
        <vehicle id="f.38" speed="15.221504" pos="235.366892" lane="e_0"/>
        <vehicle id="f.39" speed="11.667059" pos="165.915761" lane="e_0"/>
        <vehicle id="f.40" speed="12.686130" pos="141.725602" lane="e_0"/>
        <vehicle id="f.41" speed="12.540179" pos="94.191720" lane="e_0"/>
        <vehicle id="f.42" speed="14.365415" pos="65.719582" lane="e_0"/>
        <vehicle id="f.43" speed="6.662817" pos="20.445035" lane="e_0"/>
        <vehicle id="f.44" speed="0.645539" pos="5.745539" lane="e_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="f.32" speed="13.014704" pos="473.355688" lane="e_0"/>
        <vehicle id="f.33" speed="13.217041" pos="449.931470" lane="e_0"/>
        <vehicle id="f.34" speed="12.689097" pos="389.542559" lane="e_0"/>
        <vehicle id="f.35" speed="13.729038" pos="358.885160" lane="e_0"/>
        <vehicle id="f.36" speed="12.768206" pos="300.778613" lane="e_0"/>
        <vehicle id="f.37" speed="12.057997" pos="277.995230" lane="e_0"/>
        <vehicle id="f.38" speed="15.122296" pos="250.489187" lane="e_0"/>
        <vehicle id="f.39" speed="12.022379" pos="177.938140" lane="e_0"/>
        <vehicle id="f.40" speed="13.141876" pos="154.867478" lane="e_0"/>
        <vehicle id="f.41" speed="12.354704" pos="106.546424" lane="e_0"/>
        <vehicle id="f.42" speed="14.425093" pos="80.144675" lane="e_0"/>
        <vehicle id="f.43" speed="8.361129" pos="28.806164" lane="e_0"/>
        <vehicle id="f.44" speed="2.558866" pos="8.304405" lane="e_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="f.32" speed="13.559447" pos="486.915135" lane="e_0"/>
        <vehicle id="f.33" speed="12.623585" pos="462.555055" lane="e_0"/>
        <vehicle id="f.34" speed="13.302888" pos="402.845447" lane="e_0"/>
        <vehicle id="f.35" speed="13.460567" pos="372.345726" lane="e_0"/>
        <vehicle id="f.36" speed="12.820682" pos="313.599296" lane="e_0"/>
        <vehicle id="f.37" speed="12.895184" pos="290.890415" lane="e_0"/>
        <vehicle id="f.38" speed="14.148802" pos="264.637990" lane="e_0"/>
        <vehicle id="f.39" speed="11.339943" pos="189.278084" lane="e_0"/>
        <vehicle id="f.40" speed="12.212065" pos="167.079543" lane="e_0"/>
        <vehicle id="f.41" speed="12.280706" pos="118.827130" lane="e_0"/>
        <vehicle id="f.42" speed="13.769883" pos="93.914558" lane="e_0"/>
        <vehicle id="f.43" speed="10.264458" pos="39.070622" lane="e_0"/>
        <vehicle id="f.44" speed="4.855895" pos="13.160300" lane="e_0"/>
        <vehicle id="f.45" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="f.33" speed="13.238727" pos="475.793781" lane="e_0"/>
        <vehicle id="f.34" speed="13.816310" pos="416.661757" lane="e_0"/>
        <vehicle id="f.35" speed="13.851705" pos="386.197431" lane="e_0"/>
        <vehicle id="f.36" speed="12.898412" pos="326.497707" lane="e_0"/>
        <vehicle id="f.37" speed="12.579501" pos="303.469916" lane="e_0"/>
        <vehicle id="f.38" speed="13.286332" pos="277.924322" lane="e_0"/>
        <vehicle id="f.39" speed="12.033550" pos="201.311634" lane="e_0"/>
        <vehicle id="f.40" speed="12.219641" pos="179.299184" lane="e_0"/>
        <vehicle id="f.41" speed="13.124740" pos="131.951870" lane="e_0"/>
        <vehicle id="f.42" speed="13.786074" pos="107.700632" lane="e_0"/>
        <vehicle id="f.43" speed="12.142233" pos="51.212854" lane="e_0"/>
        <vehicle id="f.44" speed="6.224176" pos="19.384476" lane="e_0"/>
        <vehicle id="f.45" speed="0.734256" pos="5.834256" lane="e_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="f.33" speed="14.945177" pos="490.738958" lane="e_0"/>
        <vehicle id="f.34" speed="13.452163" pos="430.113920" lane="e_0"/>
        <vehicle id="f.35" speed="13.603843" pos="399.801274" lane="e_0"/>
        <vehicle id="f.36" speed="12.553887" pos="339.051595" lane="e_0"/>
        <vehicle id="f.37" speed="12.540227" pos="316.010142" lane="e_0"/>
        <vehicle id="f.38" speed="13.057736" pos="290.982058" lane="e_0"/>
        <vehicle id="f.39" speed="12.251546" pos="213.563180" lane="e_0"/>
        <vehicle id="f.40" speed="11.944203" pos="191.243387" lane="e_0"/>
        <vehicle id="f.41" speed="12.964229" pos="144.916100" lane="e_0"/>
        <vehicle id="f.42" speed="13.384256" pos="121.084888" lane="e_0"/>
        <vehicle id="f.43" speed="14.401379" pos="65.614234" lane="e_0"/>
        <vehicle id="f.44" speed="8.476936" pos="27.861412" lane="e_0"/>
        <vehicle id="f.45" speed="2.256672" pos="8.090928" lane="e_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="f.34" speed="13.670132" pos="443.784052" lane="e_0"/>
        <vehicle id="f.35" speed="12.946856" pos="412.748130" lane="e_0"/>
        <vehicle id="f.36" speed="13.049045" pos="352.100639" lane="e_0"/>
        <vehicle id="f.37" speed="13.389471" pos="329.399614" lane="e_0"/>
        <vehicle id="f.38" speed="13.843903" pos="304.825961" lane="e_0"/>
        <vehicle id="f.39" speed="12.243096" pos="225.806276" lane="e_0"/>
        <vehicle id="f.40" speed="12.920211" pos="204.163598" lane="e_0"/>
        <vehicle id="f.41" speed="12.027872" pos="156.943971" lane="e_0"/>
        <vehicle id="f.42" speed="13.462131" pos="134.547019" lane="e_0"/>
        <vehicle id="f.43" speed="13.865667" pos="79.479900" lane="e_0"/>
        <vehicle id="f.44" speed="10.017262" pos="37.878674" lane="e_0"/>
        <vehicle id="f.45" speed="4.650928" pos="12.741855" lane="e_0"/>
        <vehicle id="f.46" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="f.34" speed="12.961365" pos="456.745417" lane="e_0"/>
        <vehicle id="f.35" speed="14.109712" pos="426.857843" lane="e_0"/>
        <vehicle id="f.36" speed="13.437885" pos="365.538524" lane="e_0"/>
        <vehicle id="f.37" speed="12.768816" pos="342.168430" lane="e_0"/>
        <vehicle id="f.38" speed="14.281132" pos="319.107093" lane="e_0"/>
        <vehicle id="f.39" speed="12.381109" pos="238.187385" lane="e_0"/>
        <vehicle id="f.40" speed="12.340823" pos="216.504421" lane="e_0"/>
        <vehicle id="f.41" speed="12.481629" pos="169.425600" lane="e_0"/>
        <vehicle id="f.42" speed="12.479878" pos="147.026897" lane="e_0"/>
        <vehicle id="f.43" speed="13.136041" pos="92.615941" lane="e_0"/>
        <vehicle id="f.44" speed="11.982291" pos="49.860965" lane="e_0"/>
        <vehicle id="f.45" speed="7.053168" pos="19.795023" lane="e_0"/>
        <vehicle id="f.46" speed="0.196177" pos="5.296177" lane="e_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="f.34" speed="13.428254" pos="470.173672" lane="e_0"/>
        <vehicle id="f.35" speed="13.289967" pos="440.147809" lane="e_0"/>
        <vehicle id="f.36" speed="13.382678" pos="378.921202" lane="e_0"/>
        <vehicle id="f.37" speed="13.667953" pos="355.836383" lane="e_0"/>
        <vehicle id="f.38" speed="12.781086" pos="331.888179" lane="e_0"/>
        <vehicle id="f.39" speed="12.445625" pos="250.633010" lane="e_0"/>
        <vehicle id="f.40" speed="11.874111" pos="228.378531" lane="e_0"/>
        <vehicle id="f.41" speed="12.913168" pos="182.338768" lane="e_0"/>
        <vehicle id="f.42" speed="12.546082" pos="159.572979" lane="e_0"/>
        <vehicle id="f.43" speed="14.131086" pos="106.747028" lane="e_0"/>
        <vehicle id="f.44" speed="14.366163" pos="64.227129" lane="e_0"/>
        <vehicle id="f.45" speed="9.618785" pos="29.413808" lane="e_0"/>
        <vehicle id="f.46" speed="2.501499" pos="7.797676" lane="e_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="f.34" speed="12.604521" pos="482.778192" lane="e_0"/>
        <vehicle id="f.35" speed="13.359025" pos="453.506834" lane="e_0"/>
        <vehicle id="f.36" speed="12.894064" pos="391.815266" lane="e_0"/>
        <vehicle id="f.37" speed="13.250887" pos="369.087269" lane="e_0"/>
        <vehicle id="f.38" speed="13.571975" pos="345.460154" lane="e_0"/>
        <vehicle id="f.39" speed="11.961874" pos="262.594883" lane="e_0"/>
        <vehicle id="f.40" speed="11.933929" pos="240.312460" lane="e_0"/>
        <vehicle id="f.41" speed="13.119083" pos="195.457851" lane="e_0"/>
        <vehicle id="f.42" speed="12.484795" pos="172.057775" lane="e_0"/>
        <vehicle id="f.43" speed="14.077492" pos="120.824520" lane="e_0"/>
        <vehicle id="f.44" speed="14.452675" pos="78.679803" lane="e_0"/>
        <vehicle id="f.45" speed="12.127983" pos="41.541791" lane="e_0"/>
        <vehicle id="f.46" speed="3.838739" pos="11.636415" lane="e_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="f.34" speed="13.733786" pos="496.511978" lane="e_0"/>
        <vehicle id="f.35" speed="13.547475" pos="467.054309" lane="e_0"/>
        <vehicle id="f.36" speed="13.506613" pos="405.321879" lane="e_0"/>
        <vehicle id="f.37" speed="12.583516" pos="381.670785" lane="e_0"/>
        <vehicle id="f.38" speed="12.994882" pos="358.455036" lane="e_0"/>
        <vehicle id="f.39" speed="11.660714" pos="274.255598" lane="e_0"/>
        <vehicle id="f.40" speed="11.917444" pos="252.229905" lane="e_0"/>
        <vehicle id="f.41" speed="13.204664" pos="208.662515" lane="e_0"/>
        <vehicle id="f.42" speed="13.441881" pos="185.499655" lane="e_0"/>
        <vehicle id="f.43" speed="13.220822" pos="134.045341" lane="e_0"/>
        <vehicle id="f.44" speed="14.394495" pos="93.074299" lane="e_0"/>
        <vehicle id="f.45" speed="13.992815" pos="55.534606" lane="e_0"/>
        <vehicle id="f.46" speed="5.163261" pos="16.799677" lane="e_0"/>
        <vehicle id="f.47" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="f.35" speed="13.723283" pos="480.777592" lane="e_0"/>
        <vehicle id="f.36" speed="12.639612" pos="417.961492" lane="e_0"/>
        <vehicle id="f.37" speed="13.173440" pos="394.844225" lane="e_0"/>
        <vehicle id="f.38" speed="12.554025" pos="371.009061" lane="e_0"/>
        <vehicle id="f.39" speed="11.826921" pos="286.082518" lane="e_0"/>
        <vehicle id="f.40" speed="12.204191" pos="264.434096" lane="e_0"/>
        <vehicle id="f.41" speed="12.408073" pos="221.070588" lane="e_0"/>
        <vehicle id="f.42" speed="13.172197" pos="198.671852" lane="e_0"/>
        <vehicle id="f.43" speed="14.216507" pos="148.261848" lane="e_0"/>
        <vehicle id="f.44" speed="14.119392" pos="107.193690" lane="e_0"/>
        <vehicle id="f.45" speed="14.218466" pos="69.753073" lane="e_0"/>
        <vehicle id="f.46" speed="7.008591" pos="23.808267" lane="e_0"/>
        <vehicle id="f.47" speed="1.850886" pos="6.950886" lane="e_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="f.35" speed="13.431816" pos="494.209408" lane="e_0"/>
        <vehicle id="f.36" speed="12.999700" pos="430.961191" lane="e_0"/>
        <vehicle id="f.37" speed="12.778324" pos="407.622549" lane="e_0"/>
        <vehicle id="f.38" speed="14.027658" pos="385.036720" lane="e_0"/>
        <vehicle id="f.39" speed="12.387986" pos="298.470504" lane="e_0"/>
        <vehicle id="f.40" speed="11.475887" pos="275.909983" lane="e_0"/>
        <vehicle id="f.41" speed="12.437180" pos="233.507768" lane="e_0"/>
        <vehicle id="f.42" speed="13.135998" pos="211.807850" lane="e_0"/>
        <vehicle id="f.43" speed="14.038482" pos="162.300331" lane="e_0"/>
        <vehicle id="f.44" speed="14.427461" pos="121.621152" lane="e_0"/>
        <vehicle id="f.45" speed="14.786004" pos="84.539076" lane="e_0"/>
        <vehicle id="f.46" speed="8.405512" pos="32.213779" lane="e_0"/>
        <vehicle id="f.47" speed="3.155141" pos="10.106027" lane="e_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="f.36" speed="12.726989" pos="443.688181" lane="e_0"/>
        <vehicle id="f.37" speed="12.637356" pos="420.259905" lane="e_0"/>
        <vehicle id="f.38" speed="12.472721" pos="397.509440" lane="e_0"/>
        <vehicle id="f.39" speed="11.783404" pos="310.253908" lane="e_0"/>
        <vehicle id="f.40" speed="12.680509" pos="288.590491" lane="e_0"/>
        <vehicle id="f.41" speed="12.930206" pos="246.437974" lane="e_0"/>
        <vehicle id="f.42" speed="12.503312" pos="224.311162" lane="e_0"/>
        <vehicle id="f.43" speed="14.199178" pos="176.499509" lane="e_0"/>
        <vehicle id="f.44" speed="14.090189" pos="135.711340" lane="e_0"/>
        <vehicle id="f.45" speed="14.782423" pos="99.321500" lane="e_0"/>
        <vehicle id="f.46" speed="9.892408" pos="42.106187" lane="e_0"/>
        <vehicle id="f.47" speed="4.932326" pos="15.038353" lane="e_0"/>
        <vehicle id="f.48" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="f.36" speed="13.315306" pos="457.003487" lane="e_0"/>
        <vehicle id="f.37" speed="13.210104" pos="433.470009" lane="e_0"/>
        <vehicle id="f.38" speed="12.590698" pos="410.100138" lane="e_0"/>
        <vehicle id="f.39" speed="11.609766" pos="321.863674" lane="e_0"/>
        <vehicle id="f.40" speed="12.072555" pos="300.663046" lane="e_0"/>
        <vehicle id="f.41" speed="12.714463" pos="259.152437" lane="e_0"/>
        <vehicle id="f.42" speed="12.664773" pos="236.975936" lane="e_0"/>
        <vehicle id="f.43" speed="13.814815" pos="190.314324" lane="e_0"/>
        <vehicle id="f.44" speed="14.331668" pos="150.043008" lane="e_0"/>
        <vehicle id="f.45" speed="14.534863" pos="113.856362" lane="e_0"/>
        <vehicle id="f.46" speed="11.374600" pos="53.480787" lane="e_0"/>
        <vehicle id="f.47" speed="7.049639" pos="22.087991" lane="e_0"/>
        <vehicle id="f.48" speed="2.393317" pos="7.493317" lane="e_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="f.36" speed="13.345226" pos="470.348713" lane="e_0"/>
        <vehicle id="f.37" speed="13.182084" pos="446.652094" lane="e_0"/>
        <vehicle id="f.38" speed="12.999010" pos="423.099148" lane="e_0"/>
        <vehicle id="f.39" speed="12.430926" pos="334.294600" lane="e_0"/>
        <vehicle id="f.40" speed="11.733183" pos="312.396230" lane="e_0"/>
        <vehicle id="f.41" speed="12.727123" pos="271.879560" lane="e_0"/>
        <vehicle id="f.42" speed="13.018353" pos="249.994289" lane="e_0"/>
        <vehicle id="f.43" speed="13.393742" pos="203.708066" lane="e_0"/>
        <vehicle id="f.44" speed="13.459516" pos="163.502523" lane="e_0"/>
        <vehicle id="f.45" speed="14.083175" pos="127.939538" lane="e_0"/>
        <vehicle id="f.46" speed="12.967268" pos="66.448054" lane="e_0"/>
        <vehicle id="f.47" speed="9.643177" pos="31.731168" lane="e_0"/>
        <vehicle id="f.48" speed="4.314705" pos="11.808022" lane="e_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="f.36" speed="12.624362" pos="482.973076" lane="e_0"/>
        <vehicle id="f.37" speed="13.399670" pos="460.051763" lane="e_0"/>
        <vehicle id="f.38" speed="13.067784" pos="436.166932" lane="e_0"/>
        <vehicle id="f.39" speed="11.569983" pos="345.864582" lane="e_0"/>
        <vehicle id="f.40" speed="12.422741" pos="324.818971" lane="e_0"/>
        <vehicle id="f.41" speed="13.061750" pos="284.941309" lane="e_0"/>
        <vehicle id="f.42" speed="13.194099" pos="263.188388" lane="e_0"/>
        <vehicle id="f.43" speed="13.823668" pos="217.531734" lane="e_0"/>
        <vehicle id="f.44" speed="13.205683" pos="176.708207" lane="e_0"/>
        <vehicle id="f.45" speed="15.041236" pos="142.980773" lane="e_0"/>
        <vehicle id="f.46" speed="13.750765" pos="80.198820" lane="e_0"/>
        <vehicle id="f.47" speed="11.406564" pos="43.137732" lane="e_0"/>
        <vehicle id="f.48" speed="6.650751" pos="18.458774" lane="e_0"/>
        <vehicle id="f.49" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="f.36" speed="13.375457" pos="496.348533" lane="e_0"/>
        <vehicle id="f.37" speed="13.025021" pos="473.076784" lane="e_0"/>
        <vehicle id="f.38" speed="13.093941" pos="449.260873" lane="e_0"/>
        <vehicle id="f.39" speed="12.095664" pos="357.960246" lane="e_0"/>
        <vehicle id="f.40" speed="12.203028" pos="337.021999" lane="e_0"/>
        <vehicle id="f.41" speed="12.656199" pos="297.597508" lane="e_0"/>
        <vehicle id="f.42" speed="13.458310" pos="276.646697" lane="e_0"/>
        <vehicle id="f.43" speed="13.739577" pos="231.271311" lane="e_0"/>
        <vehicle id="f.44" speed="14.376761" pos="191.084968" lane="e_0"/>
        <vehicle id="f.45" speed="14.496162" pos="157.476935" lane="e_0"/>
        <vehicle id="f.46" speed="12.765754" pos="92.964574" lane="e_0"/>
        <vehicle id="f.47" speed="11.459480" pos="54.597212" lane="e_0"/>
        <vehicle id="f.48" speed="8.868925" pos="27.327699" lane="e_0"/>
        <vehicle id="f.49" speed="2.115965" pos="7.215965" lane="e_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="f.37" speed="13.269065" pos="486.345849" lane="e_0"/>
        <vehicle id="f.38" speed="13.616753" pos="462.877626" lane="e_0"/>
        <vehicle id="f.39" speed="11.454966" pos="369.415213" lane="e_0"/>
        <vehicle id="f.40" speed="11.865909" pos="348.887908" lane="e_0"/>
        <vehicle id="f.41" speed="11.998370" pos="309.595878" lane="e_0"/>
        <vehicle id="f.42" speed="11.997210" pos="288.643907" lane="e_0"/>
        <vehicle id="f.43" speed="13.623071" pos="244.894382" lane="e_0"/>
        <vehicle id="f.44" speed="13.221958" pos="204.306926" lane="e_0"/>
        <vehicle id="f.45" speed="14.177703" pos="171.654638" lane="e_0"/>
        <vehicle id="f.46" speed="12.870383" pos="105.834956" lane="e_0"/>
        <vehicle id="f.47" speed="12.046209" pos="66.643421" lane="e_0"/>
        <vehicle id="f.48" speed="11.405795" pos="38.733494" lane="e_0"/>
        <vehicle id="f.49" speed="3.680947" pos="10.896911" lane="e_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="f.38" speed="13.692966" pos="476.570592" lane="e_0"/>
        <vehicle id="f.39" speed="12.406356" pos="381.821569" lane="e_0"/>
        <vehicle id="f.40" speed="11.049433" pos="359.937341" lane="e_0"/>
        <vehicle id="f.41" speed="12.634278" pos="322.230156" lane="e_0"/>
        <vehicle id="f.42" speed="11.729637" pos="300.373544" lane="e_0"/>
        <vehicle id="f.43" speed="13.628628" pos="258.523010" lane="e_0"/>
        <vehicle id="f.44" speed="14.160574" pos="218.467500" lane="e_0"/>
        <vehicle id="f.45" speed="14.164101" pos="185.818739" lane="e_0"/>
        <vehicle id="f.46" speed="13.170395" pos="119.005352" lane="e_0"/>
        <vehicle id="f.47" speed="11.377967" pos="78.021388" lane="e_0"/>
        <vehicle id="f.48" speed="11.566229" pos="50.299722" lane="e_0"/>
        <vehicle id="f.49" speed="5.509329" pos="16.406240" lane="e_0"/>
        <vehicle id="f.50" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="f.38" speed="14.856664" pos="491.427257" lane="e_0"/>
        <vehicle id="f.39" speed="11.659897" pos="393.481466" lane="e_0"/>
        <vehicle id="f.40" speed="12.962214" pos="372.899555" lane="e_0"/>
        <vehicle id="f.41" speed="12.228805" pos="334.458961" lane="e_0"/>
        <vehicle id="f.42" speed="11.974293" pos="312.347838" lane="e_0"/>
        <vehicle id="f.43" speed="13.360040" pos="271.883050" lane="e_0"/>
        <vehicle id="f.44" speed="13.761192" pos="232.228693" lane="e_0"/>
        <vehicle id="f.45" speed="14.693735" pos="200.512474" lane="e_0"/>
        <vehicle id="f.46" speed="12.929210" pos="131.934562" lane="e_0"/>
        <vehicle id="f.47" speed="11.603944" pos="89.625332" lane="e_0"/>
        <vehicle id="f.48" speed="11.858354" pos="62.158076" lane="e_0"/>
        <vehicle id="f.49" speed="7.608912" pos="24.015152" lane="e_0"/>
        <vehicle id="f.50" speed="1.924927" pos="7.024927" lane="e_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="f.39" speed="12.081073" pos="405.562539" lane="e_0"/>
        <vehicle id="f.40" speed="11.383891" pos="384.283446" lane="e_0"/>
        <vehicle id="f.41" speed="12.766166" pos="347.225127" lane="e_0"/>
        <vehicle id="f.42" speed="11.722933" pos="324.070770" lane="e_0"/>
        <vehicle id="f.43" speed="13.627603" pos="285.510653" lane="e_0"/>
        <vehicle id="f.44" speed="13.241722" pos="245.470414" lane="e_0"/>
        <vehicle id="f.45" speed="14.380167" pos="214.892640" lane="e_0"/>
        <vehicle id="f.46" speed="13.021117" pos="144.955679" lane="e_0"/>
        <vehicle id="f.47" speed="12.342682" pos="101.968014" lane="e_0"/>
        <vehicle id="f.48" speed="12.051708" pos="74.209784" lane="e_0"/>
        <vehicle id="f.49" speed="9.500271" pos="33.515423" lane="e_0"/>
        <vehicle id="f.50" speed="4.384331" pos="11.409258" lane="e_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="f.39" speed="12.403484" pos="417.966023" lane="e_0"/>
        <vehicle id="f.40" speed="11.527660" pos="395.811106" lane="e_0"/>
        <vehicle id="f.41" speed="13.088137" pos="360.313264" lane="e_0"/>
        <vehicle id="f.42" speed="12.427420" pos="336.498190" lane="e_0"/>
        <vehicle id="f.43" speed="13.740320" pos="299.250973" lane="e_0"/>
        <vehicle id="f.44" speed="13.829386" pos="259.299801" lane="e_0"/>
        <vehicle id="f.45" speed="14.276235" pos="229.168875" lane="e_0"/>
        <vehicle id="f.46" speed="12.683922" pos="157.639601" lane="e_0"/>
        <vehicle id="f.47" speed="12.075663" pos="114.043677" lane="e_0"/>
        <vehicle id="f.48" speed="11.944182" pos="86.153966" lane="e_0"/>
        <vehicle id="f.49" speed="10.558618" pos="44.074040" lane="e_0"/>
        <vehicle id="f.50" speed="6.031716" pos="17.440975" lane="e_0"/>
        <vehicle id="f.51" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="f.39" speed="11.848916" pos="429.814939" lane="e_0"/>
        <vehicle id="f.40" speed="12.224953" pos="408.036059" lane="e_0"/>
        <vehicle id="f.41" speed="12.312911" pos="372.626176" lane="e_0"/>
        <vehicle id="f.42" speed="13.962087" pos="350.460277" lane="e_0"/>
        <vehicle id="f.43" speed="13.887597" pos="313.138570" lane="e_0"/>
        <vehicle id="f.44" speed="14.439272" pos="273.739072" lane="e_0"/>
        <vehicle id="f.45" speed="14.673279" pos="243.842154" lane="e_0"/>
        <vehicle id="f.46" speed="12.824210" pos="170.463811" lane="e_0"/>
        <vehicle id="f.47" speed="11.564967" pos="125.608644" lane="e_0"/>
        <vehicle id="f.48" speed="11.312696" pos="97.466662" lane="e_0"/>
        <vehicle id="f.49" speed="10.658867" pos="54.732907" lane="e_0"/>
        <vehicle id="f.50" speed="7.474495" pos="24.915470" lane="e_0"/>
        <vehicle id="f.51" speed="1.407716" pos="6.507716" lane="e_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="f.39" speed="11.947926" pos="441.762865" lane="e_0"/>
        <vehicle id="f.40" speed="12.249544" pos="420.285603" lane="e_0"/>
        <vehicle id="f.41" speed="12.436457" pos="385.062632" lane="e_0"/>
        <vehicle id="f.42" speed="12.525155" pos="362.985431" lane="e_0"/>
        <vehicle id="f.43" speed="14.285399" pos="327.423969" lane="e_0"/>
        <vehicle id="f.44" speed="13.490660" pos="287.229732" lane="e_0"/>
        <vehicle id="f.45" speed="14.739203" pos="258.581357" lane="e_0"/>
        <vehicle id="f.46" speed="13.133400" pos="183.597210" lane="e_0"/>
        <vehicle id="f.47" speed="11.578719" pos="137.187363" lane="e_0"/>
        <vehicle id="f.48" speed="11.558769" pos="109.025431" lane="e_0"/>
        <vehicle id="f.49" speed="11.788685" pos="66.521591" lane="e_0"/>
        <vehicle id="f.50" speed="9.696511" pos="34.611981" lane="e_0"/>
        <vehicle id="f.51" speed="3.689019" pos="10.196735" lane="e_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="f.39" speed="11.696120" pos="453.458984" lane="e_0"/>
        <vehicle id="f.40" speed="11.598842" pos="431.884446" lane="e_0"/>
        <vehicle id="f.41" speed="13.257768" pos="398.320401" lane="e_0"/>
        <vehicle id="f.42" speed="12.561026" pos="375.546458" lane="e_0"/>
        <vehicle id="f.43" speed="13.964894" pos="341.388864" lane="e_0"/>
        <vehicle id="f.44" speed="14.394827" pos="301.624559" lane="e_0"/>
        <vehicle id="f.45" speed="14.104965" pos="272.686321" lane="e_0"/>
        <vehicle id="f.46" speed="12.996723" pos="196.593934" lane="e_0"/>
        <vehicle id="f.47" speed="11.242975" pos="148.430338" lane="e_0"/>
        <vehicle id="f.48" speed="11.855057" pos="120.880488" lane="e_0"/>
        <vehicle id="f.49" speed="11.640446" pos="78.162037" lane="e_0"/>
        <vehicle id="f.50" speed="11.585685" pos="46.197666" lane="e_0"/>
        <vehicle id="f.51" speed="5.387466" pos="15.584201" lane="e_0"/>
        <vehicle id="f.52" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="f.39" speed="12.048182" pos="465.507166" lane="e_0"/>
        <vehicle id="f.40" speed="11.529059" pos="443.413505" lane="e_0"/>
        <vehicle id="f.41" speed="13.062634" pos="411.383034" lane="e_0"/>
        <vehicle id="f.42" speed="13.629408" pos="389.175866" lane="e_0"/>
        <vehicle id="f.43" speed="13.757186" pos="355.146050" lane="e_0"/>
        <vehicle id="f.44" speed="13.599195" pos="315.223754" lane="e_0"/>
        <vehicle id="f.45" speed="14.974120" pos="287.660441" lane="e_0"/>
        <vehicle id="f.46" speed="13.582238" pos="210.176171" lane="e_0"/>
        <vehicle id="f.47" speed="11.266858" pos="159.697196" lane="e_0"/>
        <vehicle id="f.48" speed="11.393129" pos="132.273617" lane="e_0"/>
        <vehicle id="f.49" speed="11.810464" pos="89.972501" lane="e_0"/>
        <vehicle id="f.50" speed="11.802803" pos="58.000469" lane="e_0"/>
        <vehicle id="f.51" speed="7.600908" pos="23.185109" lane="e_0"/>
        <vehicle id="f.52" speed="1.588166" pos="6.688166" lane="e_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="f.39" speed="11.265811" pos="476.772977" lane="e_0"/>
        <vehicle id="f.40" speed="12.328451" pos="455.741956" lane="e_0"/>
        <vehicle id="f.41" speed="12.482175" pos="423.865210" lane="e_0"/>
        <vehicle id="f.42" speed="13.356590" pos="402.532456" lane="e_0"/>
        <vehicle id="f.43" speed="14.082469" pos="369.228519" lane="e_0"/>
        <vehicle id="f.44" speed="13.291842" pos="328.515596" lane="e_0"/>
        <vehicle id="f.45" speed="14.038895" pos="301.699336" lane="e_0"/>
        <vehicle id="f.46" speed="12.642569" pos="222.818740" lane="e_0"/>
        <vehicle id="f.47" speed="11.601669" pos="171.298866" lane="e_0"/>
        <vehicle id="f.48" speed="11.516304" pos="143.789921" lane="e_0"/>
        <vehicle id="f.49" speed="10.580913" pos="100.553414" lane="e_0"/>
        <vehicle id="f.50" speed="11.808937" pos="69.809406" lane="e_0"/>
        <vehicle id="f.51" speed="9.378518" pos="32.563627" lane="e_0"/>
        <vehicle id="f.52" speed="3.280908" pos="9.969075" lane="e_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="f.39" speed="12.284041" pos="489.057018" lane="e_0"/>
        <vehicle id="f.40" speed="11.087316" pos="466.829271" lane="e_0"/>
        <vehicle id="f.41" speed="12.438930" pos="436.304140" lane="e_0"/>
        <vehicle id="f.42" speed="12.288251" pos="414.820707" lane="e_0"/>
        <vehicle id="f.43" speed="13.524645" pos="382.753164" lane="e_0"/>
        <vehicle id="f.44" speed="13.291202" pos="341.806798" lane="e_0"/>
        <vehicle id="f.45" speed="13.947556" pos="315.646892" lane="e_0"/>
        <vehicle id="f.46" speed="12.616032" pos="235.434772" lane="e_0"/>
        <vehicle id="f.47" speed="11.974486" pos="183.273351" lane="e_0"/>
        <vehicle id="f.48" speed="12.121606" pos="155.911527" lane="e_0"/>
        <vehicle id="f.49" speed="11.268519" pos="111.821933" lane="e_0"/>
        <vehicle id="f.50" speed="11.086435" pos="80.895841" lane="e_0"/>
        <vehicle id="f.51" speed="10.825915" pos="43.389542" lane="e_0"/>
        <vehicle id="f.52" speed="4.922270" pos="14.891345" lane="e_0"/>
        <vehicle id="f.53" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="f.40" speed="12.402299" pos="479.231570" lane="e_0"/>
        <vehicle id="f.41" speed="13.218654" pos="449.522793" lane="e_0"/>
        <vehicle id="f.42" speed="12.824657" pos="427.645364" lane="e_0"/>
        <vehicle id="f.43" speed="13.440639" pos="396.193803" lane="e_0"/>
        <vehicle id="f.44" speed="14.097907" pos="355.904705" lane="e_0"/>
        <vehicle id="f.45" speed="13.632707" pos="329.279599" lane="e_0"/>
        <vehicle id="f.46" speed="13.805433" pos="249.240205" lane="e_0"/>
        <vehicle id="f.47" speed="11.667170" pos="194.940521" lane="e_0"/>
        <vehicle id="f.48" speed="12.097685" pos="168.009212" lane="e_0"/>
        <vehicle id="f.49" speed="11.659193" pos="123.481126" lane="e_0"/>
        <vehicle id="f.50" speed="11.526925" pos="92.422766" lane="e_0"/>
        <vehicle id="f.51" speed="12.533894" pos="55.923437" lane="e_0"/>
        <vehicle id="f.52" speed="6.504517" pos="21.395862" lane="e_0"/>
        <vehicle id="f.53" speed="1.843193" pos="6.943193" lane="e_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="f.40" speed="13.964547" pos="493.196117" lane="e_0"/>
        <vehicle id="f.41" speed="12.790302" pos="462.313096" lane="e_0"/>
        <vehicle id="f.42" speed="12.543797" pos="440.189160" lane="e_0"/>
        <vehicle id="f.43" speed="13.734114" pos="409.927917" lane="e_0"/>
        <vehicle id="f.44" speed="14.416401" pos="370.321106" lane="e_0"/>
        <vehicle id="f.45" speed="15.074082" pos="344.353681" lane="e_0"/>
        <vehicle id="f.46" speed="12.793595" pos="262.033800" lane="e_0"/>
        <vehicle id="f.47" speed="12.307157" pos="207.247678" lane="e_0"/>
        <vehicle id="f.48" speed="11.092576" pos="179.101788" lane="e_0"/>
        <vehicle id="f.49" speed="11.601321" pos="135.082447" lane="e_0"/>
        <vehicle id="f.50" speed="11.365112" pos="103.787878" lane="e_0"/>
        <vehicle id="f.51" speed="14.518297" pos="70.441733" lane="e_0"/>
        <vehicle id="f.52" speed="8.671196" pos="30.067058" lane="e_0"/>
        <vehicle id="f.53" speed="3.227927" pos="10.171119" lane="e_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="f.41" speed="12.905844" pos="475.218940" lane="e_0"/>
        <vehicle id="f.42" speed="12.744660" pos="452.933820" lane="e_0"/>
        <vehicle id="f.43" speed="13.232618" pos="423.160535" lane="e_0"/>
        <vehicle id="f.44" speed="13.973184" pos="384.294291" lane="e_0"/>
        <vehicle id="f.45" speed="14.515830" pos="358.869511" lane="e_0"/>
        <vehicle id="f.46" speed="13.582638" pos="275.616438" lane="e_0"/>
        <vehicle id="f.47" speed="11.666673" pos="218.914351" lane="e_0"/>
        <vehicle id="f.48" speed="11.444054" pos="190.545842" lane="e_0"/>
        <vehicle id="f.49" speed="10.813532" pos="145.895979" lane="e_0"/>
        <vehicle id="f.50" speed="11.309721" pos="115.097599" lane="e_0"/>
        <vehicle id="f.51" speed="14.908367" pos="85.350100" lane="e_0"/>
        <vehicle id="f.52" speed="10.309590" pos="40.376647" lane="e_0"/>
        <vehicle id="f.53" speed="4.669388" pos="14.840507" lane="e_0"/>
        <vehicle id="f.54" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="f.41" speed="13.235059" pos="488.453998" lane="e_0"/>
        <vehicle id="f.42" speed="13.062122" pos="465.995943" lane="e_0"/>
        <vehicle id="f.43" speed="13.826122" pos="436.986657" lane="e_0"/>
        <vehicle id="f.44" speed="14.271308" pos="398.565598" lane="e_0"/>
        <vehicle id="f.45" speed="14.319676" pos="373.189187" lane="e_0"/>
        <vehicle id="f.46" speed="12.652683" pos="288.269121" lane="e_0"/>
        <vehicle id="f.47" speed="12.068448" pos="230.982799" lane="e_0"/>
        <vehicle id="f.48" speed="11.006975" pos="201.552816" lane="e_0"/>
        <vehicle id="f.49" speed="10.790608" pos="156.686587" lane="e_0"/>
        <vehicle id="f.50" speed="11.690205" pos="126.787803" lane="e_0"/>
        <vehicle id="f.51" speed="14.058234" pos="99.408334" lane="e_0"/>
        <vehicle id="f.52" speed="12.844128" pos="53.220775" lane="e_0"/>
        <vehicle id="f.53" speed="7.145432" pos="21.985939" lane="e_0"/>
        <vehicle id="f.54" speed="2.134712" pos="7.234712" lane="e_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="f.42" speed="12.520059" pos="478.516002" lane="e_0"/>
        <vehicle id="f.43" speed="13.794361" pos="450.781018" lane="e_0"/>
        <vehicle id="f.44" speed="13.989721" pos="412.555320" lane="e_0"/>
        <vehicle id="f.45" speed="14.794678" pos="387.983865" lane="e_0"/>
        <vehicle id="f.46" speed="13.428877" pos="301.697997" lane="e_0"/>
        <vehicle id="f.47" speed="11.520437" pos="242.503236" lane="e_0"/>
        <vehicle id="f.48" speed="11.252759" pos="212.805576" lane="e_0"/>
        <vehicle id="f.49" speed="11.767021" pos="168.453608" lane="e_0"/>
        <vehicle id="f.50" speed="11.220999" pos="138.008803" lane="e_0"/>
        <vehicle id="f.51" speed="13.565637" pos="112.973971" lane="e_0"/>
        <vehicle id="f.52" speed="13.570889" pos="66.791664" lane="e_0"/>
        <vehicle id="f.53" speed="9.707254" pos="31.693193" lane="e_0"/>
        <vehicle id="f.54" speed="3.908255" pos="11.142967" lane="e_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="f.42" speed="15.084987" pos="493.600989" lane="e_0"/>
        <vehicle id="f.43" speed="13.252715" pos="464.033733" lane="e_0"/>
        <vehicle id="f.44" speed="13.300057" pos="425.855377" lane="e_0"/>
        <vehicle id="f.45" speed="14.550891" pos="402.534756" lane="e_0"/>
        <vehicle id="f.46" speed="12.923186" pos="314.621183" lane="e_0"/>
        <vehicle id="f.47" speed="11.387435" pos="253.890671" lane="e_0"/>
        <vehicle id="f.48" speed="11.988330" pos="224.793906" lane="e_0"/>
        <vehicle id="f.49" speed="10.787190" pos="179.240798" lane="e_0"/>
        <vehicle id="f.50" speed="11.560906" pos="149.569709" lane="e_0"/>
        <vehicle id="f.51" speed="12.845576" pos="125.819547" lane="e_0"/>
        <vehicle id="f.52" speed="14.114808" pos="80.906471" lane="e_0"/>
        <vehicle id="f.53" speed="12.130139" pos="43.823331" lane="e_0"/>
        <vehicle id="f.54" speed="5.609279" pos="16.752246" lane="e_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="f.43" speed="13.653862" pos="477.687595" lane="e_0"/>
        <vehicle id="f.44" speed="14.086372" pos="439.941749" lane="e_0"/>
        <vehicle id="f.45" speed="13.292464" pos="415.827220" lane="e_0"/>
        <vehicle id="f.46" speed="13.747104" pos="328.368287" lane="e_0"/>
        <vehicle id="f.47" speed="11.540749" pos="265.431419" lane="e_0"/>
        <vehicle id="f.48" speed="11.607490" pos="236.401396" lane="e_0"/>
        <vehicle id="f.49" speed="11.414966" pos="190.655764" lane="e_0"/>
        <vehicle id="f.50" speed="11.856953" pos="161.426662" lane="e_0"/>
        <vehicle id="f.51" speed="12.740516" pos="138.560063" lane="e_0"/>
        <vehicle id="f.52" speed="12.905048" pos="93.811520" lane="e_0"/>
        <vehicle id="f.53" speed="13.883969" pos="57.707300" lane="e_0"/>
        <vehicle id="f.54" speed="7.737671" pos="24.489917" lane="e_0"/>
        <vehicle id="f.55" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="f.43" speed="14.289447" pos="491.977042" lane="e_0"/>
        <vehicle id="f.44" speed="13.777050" pos="453.718799" lane="e_0"/>
        <vehicle id="f.45" speed="14.297715" pos="430.124935" lane="e_0"/>
        <vehicle id="f.46" speed="13.059577" pos="341.427864" lane="e_0"/>
        <vehicle id="f.47" speed="11.520567" pos="276.951986" lane="e_0"/>
        <vehicle id="f.48" speed="11.731314" pos="248.132710" lane="e_0"/>
        <vehicle id="f.49" speed="11.294101" pos="201.949865" lane="e_0"/>
        <vehicle id="f.50" speed="11.387612" pos="172.814274" lane="e_0"/>
        <vehicle id="f.51" speed="12.725863" pos="151.285926" lane="e_0"/>
        <vehicle id="f.52" speed="14.051718" pos="107.863237" lane="e_0"/>
        <vehicle id="f.53" speed="14.306001" pos="72.013301" lane="e_0"/>
        <vehicle id="f.54" speed="9.704057" pos="34.193975" lane="e_0"/>
        <vehicle id="f.55" speed="1.575267" pos="6.675267" lane="e_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="f.44" speed="13.705352" pos="467.424150" lane="e_0"/>
        <vehicle id="f.45" speed="14.146329" pos="444.271264" lane="e_0"/>
        <vehicle id="f.46" speed="12.756716" pos="354.184580" lane="e_0"/>
        <vehicle id="f.47" speed="12.235446" pos="289.187432" lane="e_0"/>
        <vehicle id="f.48" speed="11.301798" pos="259.434508" lane="e_0"/>
        <vehicle id="f.49" speed="11.444230" pos="213.394095" lane="e_0"/>
        <vehicle id="f.50" speed="10.984991" pos="183.799265" lane="e_0"/>
        <vehicle id="f.51" speed="11.925478" pos="163.211404" lane="e_0"/>
        <vehicle id="f.52" speed="13.539896" pos="121.403134" lane="e_0"/>
        <vehicle id="f.53" speed="14.333060" pos="86.346361" lane="e_0"/>
        <vehicle id="f.54" speed="12.201896" pos="46.395870" lane="e_0"/>
        <vehicle id="f.55" speed="3.500560" pos="10.175826" lane="e_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="f.44" speed="13.656396" pos="481.080546" lane="e_0"/>
        <vehicle id="f.45" speed="13.027243" pos="457.298506" lane="e_0"/>
        <vehicle id="f.46" speed="13.331404" pos="367.515984" lane="e_0"/>
        <vehicle id="f.47" speed="12.217844" pos="301.405276" lane="e_0"/>
        <vehicle id="f.48" speed="11.474253" pos="270.908761" lane="e_0"/>
        <vehicle id="f.49" speed="10.972808" pos="224.366904" lane="e_0"/>
        <vehicle id="f.50" speed="10.934240" pos="194.733505" lane="e_0"/>
        <vehicle id="f.51" speed="10.796226" pos="174.007630" lane="e_0"/>
        <vehicle id="f.52" speed="13.077248" pos="134.480382" lane="e_0"/>
        <vehicle id="f.53" speed="14.793084" pos="101.139445" lane="e_0"/>
        <vehicle id="f.54" speed="13.906132" pos="60.302002" lane="e_0"/>
        <vehicle id="f.55" speed="5.775257" pos="15.951083" lane="e_0"/>
        <vehicle id="f.56" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="f.44" speed="13.205261" pos="494.285807" lane="e_0"/>
        <vehicle id="f.45" speed="13.359473" pos="470.657980" lane="e_0"/>
        <vehicle id="f.46" speed="13.420483" pos="380.936467" lane="e_0"/>
        <vehicle id="f.47" speed="12.069669" pos="313.474946" lane="e_0"/>
        <vehicle id="f.48" speed="11.670462" pos="282.579223" lane="e_0"/>
        <vehicle id="f.49" speed="11.067920" pos="235.434823" lane="e_0"/>
        <vehicle id="f.50" speed="11.296560" pos="206.030065" lane="e_0"/>
        <vehicle id="f.51" speed="11.541776" pos="185.549406" lane="e_0"/>
        <vehicle id="f.52" speed="12.924477" pos="147.404859" lane="e_0"/>
        <vehicle id="f.53" speed="13.963963" pos="115.103408" lane="e_0"/>
        <vehicle id="f.54" speed="13.327988" pos="73.629990" lane="e_0"/>
        <vehicle id="f.55" speed="7.182200" pos="23.133283" lane="e_0"/>
        <vehicle id="f.56" speed="1.940924" pos="7.040924" lane="e_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="f.45" speed="12.823964" pos="483.481943" lane="e_0"/>
        <vehicle id="f.46" speed="13.780395" pos="394.716862" lane="e_0"/>
        <vehicle id="f.47" speed="11.935915" pos="325.410860" lane="e_0"/>
        <vehicle id="f.48" speed="10.918331" pos="293.497554" lane="e_0"/>
        <vehicle id="f.49" speed="11.485541" pos="246.920364" lane="e_0"/>
        <vehicle id="f.50" speed="10.614766" pos="216.644831" lane="e_0"/>
        <vehicle id="f.51" speed="11.201673" pos="196.751079" lane="e_0"/>
        <vehicle id="f.52" speed="14.105847" pos="161.510706" lane="e_0"/>
        <vehicle id="f.53" speed="14.080156" pos="129.183564" lane="e_0"/>
        <vehicle id="f.54" speed="13.698878" pos="87.328868" lane="e_0"/>
        <vehicle id="f.55" speed="9.776794" pos="32.910076" lane="e_0"/>
        <vehicle id="f.56" speed="3.646086" pos="10.687010" lane="e_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="f.45" speed="14.564397" pos="498.046341" lane="e_0"/>
        <vehicle id="f.46" speed="13.155446" pos="407.872308" lane="e_0"/>
        <vehicle id="f.47" speed="11.384599" pos="336.795460" lane="e_0"/>
        <vehicle id="f.48" speed="11.156196" pos="304.653749" lane="e_0"/>
        <vehicle id="f.49" speed="11.774661" pos="258.695026" lane="e_0"/>
        <vehicle id="f.50" speed="10.794665" pos="227.439496" lane="e_0"/>
        <vehicle id="f.51" speed="9.980323" pos="206.731402" lane="e_0"/>
        <vehicle id="f.52" speed="13.028444" pos="174.539150" lane="e_0"/>
        <vehicle id="f.53" speed="14.355910" pos="143.539474" lane="e_0"/>
        <vehicle id="f.54" speed="13.176902" pos="100.505770" lane="e_0"/>
        <vehicle id="f.55" speed="11.725497" pos="44.635574" lane="e_0"/>
        <vehicle id="f.56" speed="5.964277" pos="16.651287" lane="e_0"/>
        <vehicle id="f.57" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="f.46" speed="13.037084" pos="420.909392" lane="e_0"/>
        <vehicle id="f.47" speed="11.853837" pos="348.649297" lane="e_0"/>
        <vehicle id="f.48" speed="11.254780" pos="315.908530" lane="e_0"/>
        <vehicle id="f.49" speed="11.117419" pos="269.812444" lane="e_0"/>
        <vehicle id="f.50" speed="10.738933" pos="238.178429" lane="e_0"/>
        <vehicle id="f.51" speed="11.151666" pos="217.883068" lane="e_0"/>
        <vehicle id="f.52" speed="13.500444" pos="188.039593" lane="e_0"/>
        <vehicle id="f.53" speed="14.310437" pos="157.849911" lane="e_0"/>
        <vehicle id="f.54" speed="13.617654" pos="114.123424" lane="e_0"/>
        <vehicle id="f.55" speed="13.645160" pos="58.280734" lane="e_0"/>
        <vehicle id="f.56" speed="7.367017" pos="24.018304" lane="e_0"/>
        <vehicle id="f.57" speed="1.303311" pos="6.403311" lane="e_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="f.46" speed="12.914978" pos="433.824370" lane="e_0"/>
        <vehicle id="f.47" speed="12.490261" pos="361.139558" lane="e_0"/>
        <vehicle id="f.48" speed="11.465949" pos="327.374479" lane="e_0"/>
        <vehicle id="f.49" speed="10.737383" pos="280.549827" lane="e_0"/>
        <vehicle id="f.50" speed="11.486400" pos="249.664829" lane="e_0"/>
        <vehicle id="f.51" speed="10.815142" pos="228.698210" lane="e_0"/>
        <vehicle id="f.52" speed="13.507597" pos="201.547190" lane="e_0"/>
        <vehicle id="f.53" speed="14.174984" pos="172.024895" lane="e_0"/>
        <vehicle id="f.54" speed="12.743232" pos="126.866657" lane="e_0"/>
        <vehicle id="f.55" speed="12.631058" pos="70.911792" lane="e_0"/>
        <vehicle id="f.56" speed="8.890127" pos="32.908431" lane="e_0"/>
        <vehicle id="f.57" speed="2.757685" pos="9.160996" lane="e_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="f.46" speed="12.671407" pos="446.495778" lane="e_0"/>
        <vehicle id="f.47" speed="12.147689" pos="373.287247" lane="e_0"/>
        <vehicle id="f.48" speed="12.128131" pos="339.502610" lane="e_0"/>
        <vehicle id="f.49" speed="11.779871" pos="292.329699" lane="e_0"/>
        <vehicle id="f.50" speed="10.780254" pos="260.445083" lane="e_0"/>
        <vehicle id="f.51" speed="11.983769" pos="240.681979" lane="e_0"/>
        <vehicle id="f.52" speed="13.135876" pos="214.683065" lane="e_0"/>
        <vehicle id="f.53" speed="15.027712" pos="187.052607" lane="e_0"/>
        <vehicle id="f.54" speed="13.703362" pos="140.570019" lane="e_0"/>
        <vehicle id="f.55" speed="12.631943" pos="83.543734" lane="e_0"/>
        <vehicle id="f.56" speed="10.428914" pos="43.337345" lane="e_0"/>
        <vehicle id="f.57" speed="5.109250" pos="14.270246" lane="e_0"/>
        <vehicle id="f.58" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="f.46" speed="13.266014" pos="459.761792" lane="e_0"/>
        <vehicle id="f.47" speed="11.439312" pos="384.726559" lane="e_0"/>
        <vehicle id="f.48" speed="11.292528" pos="350.795138" lane="e_0"/>
        <vehicle id="f.49" speed="11.659496" pos="303.989195" lane="e_0"/>
        <vehicle id="f.50" speed="10.864854" pos="271.309936" lane="e_0"/>
        <vehicle id="f.51" speed="11.180080" pos="251.862059" lane="e_0"/>
        <vehicle id="f.52" speed="12.993925" pos="227.676990" lane="e_0"/>
        <vehicle id="f.53" speed="14.699465" pos="201.752072" lane="e_0"/>
        <vehicle id="f.54" speed="13.827069" pos="154.397088" lane="e_0"/>
        <vehicle id="f.55" speed="13.246475" pos="96.790209" lane="e_0"/>
        <vehicle id="f.56" speed="11.574787" pos="54.912132" lane="e_0"/>
        <vehicle id="f.57" speed="7.570297" pos="21.840543" lane="e_0"/>
        <vehicle id="f.58" speed="1.607505" pos="6.707505" lane="e_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="f.46" speed="12.820182" pos="472.581974" lane="e_0"/>
        <vehicle id="f.47" speed="11.289752" pos="396.016311" lane="e_0"/>
        <vehicle id="f.48" speed="12.136409" pos="362.931547" lane="e_0"/>
        <vehicle id="f.49" speed="11.399165" pos="315.388360" lane="e_0"/>
        <vehicle id="f.50" speed="11.816370" pos="283.126307" lane="e_0"/>
        <vehicle id="f.51" speed="10.837137" pos="262.699196" lane="e_0"/>
        <vehicle id="f.52" speed="12.226903" pos="239.903894" lane="e_0"/>
        <vehicle id="f.53" speed="14.277847" pos="216.029919" lane="e_0"/>
        <vehicle id="f.54" speed="13.060498" pos="167.457586" lane="e_0"/>
        <vehicle id="f.55" speed="13.538139" pos="110.328348" lane="e_0"/>
        <vehicle id="f.56" speed="11.334165" pos="66.246297" lane="e_0"/>
        <vehicle id="f.57" speed="9.999091" pos="31.839634" lane="e_0"/>
        <vehicle id="f.58" speed="3.262813" pos="9.970318" lane="e_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="f.46" speed="13.255719" pos="485.837693" lane="e_0"/>
        <vehicle id="f.47" speed="12.438117" pos="408.454428" lane="e_0"/>
        <vehicle id="f.48" speed="11.019140" pos="373.950687" lane="e_0"/>
        <vehicle id="f.49" speed="11.511796" pos="326.900156" lane="e_0"/>
        <vehicle id="f.50" speed="11.181701" pos="294.308007" lane="e_0"/>
        <vehicle id="f.51" speed="11.663005" pos="274.362201" lane="e_0"/>
        <vehicle id="f.52" speed="11.742531" pos="251.646425" lane="e_0"/>
        <vehicle id="f.53" speed="13.053597" pos="229.083517" lane="e_0"/>
        <vehicle id="f.54" speed="13.043214" pos="180.500800" lane="e_0"/>
        <vehicle id="f.55" speed="13.737667" pos="124.066015" lane="e_0"/>
        <vehicle id="f.56" speed="11.551633" pos="77.797930" lane="e_0"/>
        <vehicle id="f.57" speed="11.462747" pos="43.302381" lane="e_0"/>
        <vehicle id="f.58" speed="4.613336" pos="14.583654" lane="e_0"/>
        <vehicle id="f.59" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="f.46" speed="12.753372" pos="498.591066" lane="e_0"/>
        <vehicle id="f.47" speed="11.542255" pos="419.996683" lane="e_0"/>
        <vehicle id="f.48" speed="12.076356" pos="386.027044" lane="e_0"/>
        <vehicle id="f.49" speed="10.680693" pos="337.580849" lane="e_0"/>
        <vehicle id="f.50" speed="10.657543" pos="304.965551" lane="e_0"/>
        <vehicle id="f.51" speed="10.511003" pos="284.873204" lane="e_0"/>
        <vehicle id="f.52" speed="12.233379" pos="263.879804" lane="e_0"/>
        <vehicle id="f.53" speed="12.735806" pos="241.819322" lane="e_0"/>
        <vehicle id="f.54" speed="13.844576" pos="194.345376" lane="e_0"/>
        <vehicle id="f.55" speed="13.800365" pos="137.866380" lane="e_0"/>
        <vehicle id="f.56" speed="11.535395" pos="89.333325" lane="e_0"/>
        <vehicle id="f.57" speed="14.008364" pos="57.310745" lane="e_0"/>
        <vehicle id="f.58" speed="6.475343" pos="21.058996" lane="e_0"/>
        <vehicle id="f.59" speed="1.650672" pos="6.750672" lane="e_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="f.47" speed="11.963963" pos="431.960646" lane="e_0"/>
        <vehicle id="f.48" speed="11.592731" pos="397.619775" lane="e_0"/>
        <vehicle id="f.49" speed="10.723723" pos="348.304572" lane="e_0"/>
        <vehicle id="f.50" speed="11.336290" pos="316.301840" lane="e_0"/>
        <vehicle id="f.51" speed="10.689870" pos="295.563074" lane="e_0"/>
        <vehicle id="f.52" speed="11.258947" pos="275.138751" lane="e_0"/>
        <vehicle id="f.53" speed="12.506128" pos="254.325451" lane="e_0"/>
        <vehicle id="f.54" speed="13.279567" pos="207.624943" lane="e_0"/>
        <vehicle id="f.55" speed="13.025329" pos="150.891709" lane="e_0"/>
        <vehicle id="f.56" speed="12.399492" pos="101.732817" lane="e_0"/>
        <vehicle id="f.57" speed="14.796650" pos="72.107395" lane="e_0"/>
        <vehicle id="f.58" speed="8.255474" pos="29.314470" lane="e_0"/>
        <vehicle id="f.59" speed="3.001684" pos="9.752356" lane="e_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="f.47" speed="12.038399" pos="443.999045" lane="e_0"/>
        <vehicle id="f.48" speed="11.360480" pos="408.980255" lane="e_0"/>
        <vehicle id="f.49" speed="11.341469" pos="359.646041" lane="e_0"/>
        <vehicle id="f.50" speed="10.599003" pos="326.900843" lane="e_0"/>
        <vehicle id="f.51" speed="10.936852" pos="306.499926" lane="e_0"/>
        <vehicle id="f.52" speed="11.194896" pos="286.333647" lane="e_0"/>
        <vehicle id="f.53" speed="10.814240" pos="265.139691" lane="e_0"/>
        <vehicle id="f.54" speed="13.570023" pos="221.194965" lane="e_0"/>
        <vehicle id="f.55" speed="12.784449" pos="163.676159" lane="e_0"/>
        <vehicle id="f.56" speed="11.678130" pos="113.410947" lane="e_0"/>
        <vehicle id="f.57" speed="14.122916" pos="86.230311" lane="e_0"/>
        <vehicle id="f.58" speed="10.021246" pos="39.335716" lane="e_0"/>
        <vehicle id="f.59" speed="5.429779" pos="15.182135" lane="e_0"/>
        <vehicle id="f.60" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="f.47" speed="12.031499" pos="456.030544" lane="e_0"/>
        <vehicle id="f.48" speed="11.575389" pos="420.555644" lane="e_0"/>
        <vehicle id="f.49" speed="10.542193" pos="370.188234" lane="e_0"/>
        <vehicle id="f.50" speed="10.628447" pos="337.529291" lane="e_0"/>
        <vehicle id="f.51" speed="10.661584" pos="317.161510" lane="e_0"/>
        <vehicle id="f.52" speed="10.957111" pos="297.290758" lane="e_0"/>
        <vehicle id="f.53" speed="11.871272" pos="277.010963" lane="e_0"/>
        <vehicle id="f.54" speed="13.544521" pos="234.739486" lane="e_0"/>
        <vehicle id="f.55" speed="13.679076" pos="177.355235" lane="e_0"/>
        <vehicle id="f.56" speed="11.785046" pos="125.195993" lane="e_0"/>
        <vehicle id="f.57" speed="13.512045" pos="99.742356" lane="e_0"/>
        <vehicle id="f.58" speed="12.175432" pos="51.511147" lane="e_0"/>
        <vehicle id="f.59" speed="6.948183" pos="22.130318" lane="e_0"/>
        <vehicle id="f.60" speed="2.540234" pos="7.640234" lane="e_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="f.47" speed="11.507727" pos="467.538270" lane="e_0"/>
        <vehicle id="f.48" speed="11.813994" pos="432.369638" lane="e_0"/>
        <vehicle id="f.49" speed="11.786879" pos="381.975113" lane="e_0"/>
        <vehicle id="f.50" speed="11.200904" pos="348.730194" lane="e_0"/>
        <vehicle id="f.51" speed="11.072241" pos="328.233750" lane="e_0"/>
        <vehicle id="f.52" speed="10.285204" pos="307.575961" lane="e_0"/>
        <vehicle id="f.53" speed="11.070045" pos="288.081007" lane="e_0"/>
        <vehicle id="f.54" speed="13.829863" pos="248.569350" lane="e_0"/>
        <vehicle id="f.55" speed="13.065320" pos="190.420555" lane="e_0"/>
        <vehicle id="f.56" speed="11.494744" pos="136.690737" lane="e_0"/>
        <vehicle id="f.57" speed="12.559590" pos="112.301947" lane="e_0"/>
        <vehicle id="f.58" speed="13.719137" pos="65.230285" lane="e_0"/>
        <vehicle id="f.59" speed="8.862009" pos="30.992327" lane="e_0"/>
        <vehicle id="f.60" speed="3.966753" pos="11.606987" lane="e_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="f.47" speed="11.568368" pos="479.106639" lane="e_0"/>
        <vehicle id="f.48" speed="11.099194" pos="443.468832" lane="e_0"/>
        <vehicle id="f.49" speed="11.533383" pos="393.508496" lane="e_0"/>
        <vehicle id="f.50" speed="10.900033" pos="359.630227" lane="e_0"/>
        <vehicle id="f.51" speed="11.591571" pos="339.825322" lane="e_0"/>
        <vehicle id="f.52" speed="10.548150" pos="318.124111" lane="e_0"/>
        <vehicle id="f.53" speed="9.713209" pos="297.794217" lane="e_0"/>
        <vehicle id="f.54" speed="13.190164" pos="261.759514" lane="e_0"/>
        <vehicle id="f.55" speed="13.639399" pos="204.059953" lane="e_0"/>
        <vehicle id="f.56" speed="12.041451" pos="148.732188" lane="e_0"/>
        <vehicle id="f.57" speed="12.119927" pos="124.421874" lane="e_0"/>
        <vehicle id="f.58" speed="13.182769" pos="78.413054" lane="e_0"/>
        <vehicle id="f.59" speed="10.497711" pos="41.490038" lane="e_0"/>
        <vehicle id="f.60" speed="5.837129" pos="17.444116" lane="e_0"/>
        <vehicle id="f.61" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="f.47" speed="12.361756" pos="491.468394" lane="e_0"/>
        <vehicle id="f.48" speed="11.850616" pos="455.319448" lane="e_0"/>
        <vehicle id="f.49" speed="11.570592" pos="405.079089" lane="e_0"/>
        <vehicle id="f.50" speed="11.565741" pos="371.195968" lane="e_0"/>
        <vehicle id="f.51" speed="10.525011" pos="350.350332" lane="e_0"/>
        <vehicle id="f.52" speed="12.052219" pos="330.176330" lane="e_0"/>
        <vehicle id="f.53" speed="10.713535" pos="308.507752" lane="e_0"/>
        <vehicle id="f.54" speed="13.837695" pos="275.597209" lane="e_0"/>
        <vehicle id="f.55" speed="12.966861" pos="217.026815" lane="e_0"/>
        <vehicle id="f.56" speed="12.347641" pos="161.079829" lane="e_0"/>
        <vehicle id="f.57" speed="13.571377" pos="137.993250" lane="e_0"/>
        <vehicle id="f.58" speed="13.190890" pos="91.603943" lane="e_0"/>
        <vehicle id="f.59" speed="11.948806" pos="53.438844" lane="e_0"/>
        <vehicle id="f.60" speed="7.865027" pos="25.309143" lane="e_0"/>
        <vehicle id="f.61" speed="1.541747" pos="6.641747" lane="e_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="f.48" speed="12.150588" pos="467.470036" lane="e_0"/>
        <vehicle id="f.49" speed="10.818735" pos="415.897824" lane="e_0"/>
        <vehicle id="f.50" speed="11.673197" pos="382.869165" lane="e_0"/>
        <vehicle id="f.51" speed="11.016963" pos="361.367295" lane="e_0"/>
        <vehicle id="f.52" speed="11.195596" pos="341.371926" lane="e_0"/>
        <vehicle id="f.53" speed="11.554929" pos="320.062681" lane="e_0"/>
        <vehicle id="f.54" speed="12.758993" pos="288.356202" lane="e_0"/>
        <vehicle id="f.55" speed="13.124611" pos="230.151425" lane="e_0"/>
        <vehicle id="f.56" speed="11.547839" pos="172.627669" lane="e_0"/>
        <vehicle id="f.57" speed="12.927630" pos="150.920880" lane="e_0"/>
        <vehicle id="f.58" speed="13.631532" pos="105.235475" lane="e_0"/>
        <vehicle id="f.59" speed="13.005711" pos="66.444555" lane="e_0"/>
        <vehicle id="f.60" speed="9.426686" pos="34.735829" lane="e_0"/>
        <vehicle id="f.61" speed="2.908641" pos="9.550388" lane="e_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="f.48" speed="11.730933" pos="479.200969" lane="e_0"/>
        <vehicle id="f.49" speed="11.756902" pos="427.654726" lane="e_0"/>
        <vehicle id="f.50" speed="10.716743" pos="393.585908" lane="e_0"/>
        <vehicle id="f.51" speed="11.673631" pos="373.040926" lane="e_0"/>
        <vehicle id="f.52" speed="10.929819" pos="352.301746" lane="e_0"/>
        <vehicle id="f.53" speed="11.765198" pos="331.827879" lane="e_0"/>
        <vehicle id="f.54" speed="12.690198" pos="301.046400" lane="e_0"/>
        <vehicle id="f.55" speed="13.471567" pos="243.622992" lane="e_0"/>
        <vehicle id="f.56" speed="12.142949" pos="184.770618" lane="e_0"/>
        <vehicle id="f.57" speed="12.014734" pos="162.935615" lane="e_0"/>
        <vehicle id="f.58" speed="13.830074" pos="119.065549" lane="e_0"/>
        <vehicle id="f.59" speed="12.286966" pos="78.731521" lane="e_0"/>
        <vehicle id="f.60" speed="11.425779" pos="46.161608" lane="e_0"/>
        <vehicle id="f.61" speed="5.242382" pos="14.792769" lane="e_0"/>
        <vehicle id="f.62" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="f.48" speed="11.870570" pos="491.071539" lane="e_0"/>
        <vehicle id="f.49" speed="11.046966" pos="438.701692" lane="e_0"/>
        <vehicle id="f.50" speed="10.621551" pos="404.207458" lane="e_0"/>
        <vehicle id="f.51" speed="10.251370" pos="383.292297" lane="e_0"/>
        <vehicle id="f.52" speed="11.586636" pos="363.888382" lane="e_0"/>
        <vehicle id="f.53" speed="11.512281" pos="343.340160" lane="e_0"/>
        <vehicle id="f.54" speed="12.660743" pos="313.707143" lane="e_0"/>
        <vehicle id="f.55" speed="13.661258" pos="257.284249" lane="e_0"/>
        <vehicle id="f.56" speed="11.300803" pos="196.071421" lane="e_0"/>
        <vehicle id="f.57" speed="12.343434" pos="175.279049" lane="e_0"/>
        <vehicle id="f.58" speed="13.818710" pos="132.884259" lane="e_0"/>
        <vehicle id="f.59" speed="13.067229" pos="91.798750" lane="e_0"/>
        <vehicle id="f.60" speed="13.468833" pos="59.630441" lane="e_0"/>
        <vehicle id="f.61" speed="7.726570" pos="22.519340" lane="e_0"/>
        <vehicle id="f.62" speed="1.926994" pos="7.026994" lane="e_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="f.49" speed="11.597327" pos="450.299019" lane="e_0"/>
        <vehicle id="f.50" speed="11.057564" pos="415.265022" lane="e_0"/>
        <vehicle id="f.51" speed="11.167410" pos="394.459706" lane="e_0"/>
        <vehicle id="f.52" speed="9.700104" pos="373.588486" lane="e_0"/>
        <vehicle id="f.53" speed="10.922728" pos="354.262888" lane="e_0"/>
        <vehicle id="f.54" speed="13.317224" pos="327.024368" lane="e_0"/>
        <vehicle id="f.55" speed="13.408342" pos="270.692591" lane="e_0"/>
        <vehicle id="f.56" speed="11.951570" pos="208.022991" lane="e_0"/>
        <vehicle id="f.57" speed="10.754095" pos="186.033144" lane="e_0"/>
        <vehicle id="f.58" speed="14.014047" pos="146.898307" lane="e_0"/>
        <vehicle id="f.59" speed="12.595874" pos="104.394624" lane="e_0"/>
        <vehicle id="f.60" speed="14.780730" pos="74.411171" lane="e_0"/>
        <vehicle id="f.61" speed="9.095948" pos="31.615288" lane="e_0"/>
        <vehicle id="f.62" speed="4.256499" pos="11.283494" lane="e_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="f.49" speed="10.959309" pos="461.258328" lane="e_0"/>
        <vehicle id="f.50" speed="10.957422" pos="426.222444" lane="e_0"/>
        <vehicle id="f.51" speed="11.382188" pos="405.841895" lane="e_0"/>
        <vehicle id="f.52" speed="11.844639" pos="385.433125" lane="e_0"/>
        <vehicle id="f.53" speed="9.533595" pos="363.796483" lane="e_0"/>
        <vehicle id="f.54" speed="13.574073" pos="340.598441" lane="e_0"/>
        <vehicle id="f.55" speed="12.558368" pos="283.250959" lane="e_0"/>
        <vehicle id="f.56" speed="12.052281" pos="220.075272" lane="e_0"/>
        <vehicle id="f.57" speed="11.609154" pos="197.642298" lane="e_0"/>
        <vehicle id="f.58" speed="13.486041" pos="160.384347" lane="e_0"/>
        <vehicle id="f.59" speed="13.087324" pos="117.481948" lane="e_0"/>
        <vehicle id="f.60" speed="14.558517" pos="88.969688" lane="e_0"/>
        <vehicle id="f.61" speed="10.806764" pos="42.422052" lane="e_0"/>
        <vehicle id="f.62" speed="6.813824" pos="18.097318" lane="e_0"/>
        <vehicle id="f.63" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="f.49" speed="11.187290" pos="472.445617" lane="e_0"/>
        <vehicle id="f.50" speed="10.581774" pos="436.804218" lane="e_0"/>
        <vehicle id="f.51" speed="11.384621" pos="417.226515" lane="e_0"/>
        <vehicle id="f.52" speed="11.459748" pos="396.892874" lane="e_0"/>
        <vehicle id="f.53" speed="11.966397" pos="375.762881" lane="e_0"/>
        <vehicle id="f.54" speed="10.502053" pos="351.100494" lane="e_0"/>
        <vehicle id="f.55" speed="13.764715" pos="297.015674" lane="e_0"/>
        <vehicle id="f.56" speed="11.313130" pos="231.388401" lane="e_0"/>
        <vehicle id="f.57" speed="11.881288" pos="209.523585" lane="e_0"/>
        <vehicle id="f.58" speed="13.928353" pos="174.312701" lane="e_0"/>
        <vehicle id="f.59" speed="13.001404" pos="130.483351" lane="e_0"/>
        <vehicle id="f.60" speed="14.363997" pos="103.333686" lane="e_0"/>
        <vehicle id="f.61" speed="13.376091" pos="55.798143" lane="e_0"/>
        <vehicle id="f.62" speed="8.947553" pos="27.044871" lane="e_0"/>
        <vehicle id="f.63" speed="1.646862" pos="6.746862" lane="e_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="f.49" speed="10.681233" pos="483.126850" lane="e_0"/>
        <vehicle id="f.50" speed="10.669761" pos="447.473979" lane="e_0"/>
        <vehicle id="f.51" speed="10.714900" pos="427.941415" lane="e_0"/>
        <vehicle id="f.52" speed="10.928099" pos="407.820972" lane="e_0"/>
        <vehicle id="f.53" speed="12.173750" pos="387.936631" lane="e_0"/>
        <vehicle id="f.54" speed="12.796765" pos="363.897259" lane="e_0"/>
        <vehicle id="f.55" speed="12.947023" pos="309.962697" lane="e_0"/>
        <vehicle id="f.56" speed="12.392057" pos="243.780458" lane="e_0"/>
        <vehicle id="f.57" speed="11.124904" pos="220.648489" lane="e_0"/>
        <vehicle id="f.58" speed="13.125838" pos="187.438539" lane="e_0"/>
        <vehicle id="f.59" speed="12.942499" pos="143.425851" lane="e_0"/>
        <vehicle id="f.60" speed="13.922573" pos="117.256259" lane="e_0"/>
        <vehicle id="f.61" speed="14.459263" pos="70.257406" lane="e_0"/>
        <vehicle id="f.62" speed="10.742997" pos="37.787868" lane="e_0"/>
        <vehicle id="f.63" speed="3.471515" pos="10.218377" lane="e_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="f.49" speed="10.530069" pos="493.656919" lane="e_0"/>
        <vehicle id="f.50" speed="11.100677" pos="458.574656" lane="e_0"/>
        <vehicle id="f.51" speed="9.839434" pos="437.780849" lane="e_0"/>
        <vehicle id="f.52" speed="10.401566" pos="418.222539" lane="e_0"/>
        <vehicle id="f.53" speed="10.398281" pos="398.334912" lane="e_0"/>
        <vehicle id="f.54" speed="13.007232" pos="376.904491" lane="e_0"/>
        <vehicle id="f.55" speed="13.305474" pos="323.268172" lane="e_0"/>
        <vehicle id="f.56" speed="12.117145" pos="255.897603" lane="e_0"/>
        <vehicle id="f.57" speed="12.233925" pos="232.882414" lane="e_0"/>
        <vehicle id="f.58" speed="13.584084" pos="201.022623" lane="e_0"/>
        <vehicle id="f.59" speed="13.381890" pos="156.807740" lane="e_0"/>
        <vehicle id="f.60" speed="14.166829" pos="131.423088" lane="e_0"/>
        <vehicle id="f.61" speed="14.843327" pos="85.100733" lane="e_0"/>
        <vehicle id="f.62" speed="12.096233" pos="49.884101" lane="e_0"/>
        <vehicle id="f.63" speed="5.880240" pos="16.098616" lane="e_0"/>
        <vehicle id="f.64" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="f.50" speed="11.562543" pos="470.137198" lane="e_0"/>
        <vehicle id="f.51" speed="10.722077" pos="448.502927" lane="e_0"/>
        <vehicle id="f.52" speed="10.042389" pos="428.264928" lane="e_0"/>
        <vehicle id="f.53" speed="10.253314" pos="408.588226" lane="e_0"/>
        <vehicle id="f.54" speed="11.187173" pos="388.091664" lane="e_0"/>
        <vehicle id="f.55" speed="12.691709" pos="335.959881" lane="e_0"/>
        <vehicle id="f.56" speed="12.068966" pos="267.966569" lane="e_0"/>
        <vehicle id="f.57" speed="12.058924" pos="244.941339" lane="e_0"/>
        <vehicle id="f.58" speed="13.259271" pos="214.281893" lane="e_0"/>
        <vehicle id="f.59" speed="12.952658" pos="169.760398" lane="e_0"/>
        <vehicle id="f.60" speed="13.807649" pos="145.230737" lane="e_0"/>
        <vehicle id="f.61" speed="14.380760" pos="99.481494" lane="e_0"/>
        <vehicle id="f.62" speed="13.178532" pos="63.062633" lane="e_0"/>
        <vehicle id="f.63" speed="8.308217" pos="24.406833" lane="e_0"/>
        <vehicle id="f.64" speed="2.118123" pos="7.218123" lane="e_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="f.50" speed="10.793879" pos="480.931077" lane="e_0"/>
        <vehicle id="f.51" speed="11.705360" pos="460.208287" lane="e_0"/>
        <vehicle id="f.52" speed="10.512791" pos="438.777719" lane="e_0"/>
        <vehicle id="f.53" speed="9.927032" pos="418.515258" lane="e_0"/>
        <vehicle id="f.54" speed="10.475997" pos="398.567662" lane="e_0"/>
        <vehicle id="f.55" speed="13.461545" pos="349.421426" lane="e_0"/>
        <vehicle id="f.56" speed="11.908732" pos="279.875301" lane="e_0"/>
        <vehicle id="f.57" speed="12.166461" pos="257.107799" lane="e_0"/>
        <vehicle id="f.58" speed="14.028732" pos="228.310625" lane="e_0"/>
        <vehicle id="f.59" speed="12.307382" pos="182.067781" lane="e_0"/>
        <vehicle id="f.60" speed="14.030092" pos="159.260829" lane="e_0"/>
        <vehicle id="f.61" speed="14.350102" pos="113.831595" lane="e_0"/>
        <vehicle id="f.62" speed="13.950625" pos="77.013258" lane="e_0"/>
        <vehicle id="f.63" speed="10.446916" pos="34.853749" lane="e_0"/>
        <vehicle id="f.64" speed="4.334231" pos="11.552355" lane="e_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="f.50" speed="10.666343" pos="491.597421" lane="e_0"/>
        <vehicle id="f.51" speed="10.349752" pos="470.558039" lane="e_0"/>
        <vehicle id="f.52" speed="11.988748" pos="450.766467" lane="e_0"/>
        <vehicle id="f.53" speed="10.440088" pos="428.955346" lane="e_0"/>
        <vehicle id="f.54" speed="9.997138" pos="408.564800" lane="e_0"/>
        <vehicle id="f.55" speed="12.705150" pos="362.126576" lane="e_0"/>
        <vehicle id="f.56" speed="11.857327" pos="291.732628" lane="e_0"/>
        <vehicle id="f.57" speed="12.078721" pos="269.186520" lane="e_0"/>
        <vehicle id="f.58" speed="14.155448" pos="242.466074" lane="e_0"/>
        <vehicle id="f.59" speed="12.460859" pos="194.528640" lane="e_0"/>
        <vehicle id="f.60" speed="12.376934" pos="171.637763" lane="e_0"/>
        <vehicle id="f.61" speed="14.428242" pos="128.259837" lane="e_0"/>
        <vehicle id="f.62" speed="13.752505" pos="90.765763" lane="e_0"/>
        <vehicle id="f.63" speed="12.949445" pos="47.803194" lane="e_0"/>
        <vehicle id="f.64" speed="6.718806" pos="18.271161" lane="e_0"/>
        <vehicle id="f.65" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="f.51" speed="11.134214" pos="481.692253" lane="e_0"/>
        <vehicle id="f.52" speed="10.170561" pos="460.937028" lane="e_0"/>
        <vehicle id="f.53" speed="12.111021" pos="441.066366" lane="e_0"/>
        <vehicle id="f.54" speed="10.256601" pos="418.821401" lane="e_0"/>
        <vehicle id="f.55" speed="13.135224" pos="375.261800" lane="e_0"/>
        <vehicle id="f.56" speed="11.622783" pos="303.355411" lane="e_0"/>
        <vehicle id="f.57" speed="12.709924" pos="281.896444" lane="e_0"/>
        <vehicle id="f.58" speed="13.459910" pos="255.925984" lane="e_0"/>
        <vehicle id="f.59" speed="12.599816" pos="207.128456" lane="e_0"/>
        <vehicle id="f.60" speed="13.300354" pos="184.938117" lane="e_0"/>
        <vehicle id="f.61" speed="14.403635" pos="142.663473" lane="e_0"/>
        <vehicle id="f.62" speed="12.996376" pos="103.762139" lane="e_0"/>
        <vehicle id="f.63" speed="13.113166" pos="60.916360" lane="e_0"/>
        <vehicle id="f.64" speed="8.671106" pos="26.942267" lane="e_0"/>
        <vehicle id="f.65" speed="2.026554" pos="7.126554" lane="e_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="f.51" speed="12.582448" pos="494.274701" lane="e_0"/>
        <vehicle id="f.52" speed="11.319807" pos="472.256834" lane="e_0"/>
        <vehicle id="f.53" speed="10.703235" pos="451.769601" lane="e_0"/>
        <vehicle id="f.54" speed="11.595341" pos="430.416742" lane="e_0"/>
        <vehicle id="f.55" speed="12.832407" pos="388.094207" lane="e_0"/>
        <vehicle id="f.56" speed="12.177450" pos="315.532861" lane="e_0"/>
        <vehicle id="f.57" speed="11.859950" pos="293.756394" lane="e_0"/>
        <vehicle id="f.58" speed="13.696058" pos="269.622042" lane="e_0"/>
        <vehicle id="f.59" speed="13.276065" pos="220.404521" lane="e_0"/>
        <vehicle id="f.60" speed="13.084060" pos="198.022177" lane="e_0"/>
        <vehicle id="f.61" speed="14.647205" pos="157.310678" lane="e_0"/>
        <vehicle id="f.62" speed="13.618690" pos="117.380829" lane="e_0"/>
        <vehicle id="f.63" speed="12.867815" pos="73.784174" lane="e_0"/>
        <vehicle id="f.64" speed="10.725322" pos="37.667588" lane="e_0"/>
        <vehicle id="f.65" speed="4.321945" pos="11.448498" lane="e_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="f.52" speed="12.860244" pos="485.117078" lane="e_0"/>
        <vehicle id="f.53" speed="11.071668" pos="462.841269" lane="e_0"/>
        <vehicle id="f.54" speed="10.596524" pos="441.013266" lane="e_0"/>
        <vehicle id="f.55" speed="12.700162" pos="400.794369" lane="e_0"/>
        <vehicle id="f.56" speed="11.743617" pos="327.276479" lane="e_0"/>
        <vehicle id="f.57" speed="12.455225" pos="306.211619" lane="e_0"/>
        <vehicle id="f.58" speed="12.576042" pos="282.198084" lane="e_0"/>
        <vehicle id="f.59" speed="13.424368" pos="233.828888" lane="e_0"/>
        <vehicle id="f.60" speed="13.126287" pos="211.148464" lane="e_0"/>
        <vehicle id="f.61" speed="14.644752" pos="171.955430" lane="e_0"/>
        <vehicle id="f.62" speed="13.942190" pos="131.323019" lane="e_0"/>
        <vehicle id="f.63" speed="13.298485" pos="87.082660" lane="e_0"/>
        <vehicle id="f.64" speed="11.750523" pos="49.418111" lane="e_0"/>
        <vehicle id="f.65" speed="6.782791" pos="18.231289" lane="e_0"/>
        <vehicle id="f.66" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="f.52" speed="13.934797" pos="499.051875" lane="e_0"/>
        <vehicle id="f.53" speed="13.140038" pos="475.981307" lane="e_0"/>
        <vehicle id="f.54" speed="11.472156" pos="452.485422" lane="e_0"/>
        <vehicle id="f.55" speed="13.138309" pos="413.932678" lane="e_0"/>
        <vehicle id="f.56" speed="12.196828" pos="339.473307" lane="e_0"/>
        <vehicle id="f.57" speed="11.435629" pos="317.647248" lane="e_0"/>
        <vehicle id="f.58" speed="12.843500" pos="295.041584" lane="e_0"/>
        <vehicle id="f.59" speed="12.803154" pos="246.632042" lane="e_0"/>
        <vehicle id="f.60" speed="12.979793" pos="224.128257" lane="e_0"/>
        <vehicle id="f.61" speed="14.394398" pos="186.349828" lane="e_0"/>
        <vehicle id="f.62" speed="13.148832" pos="144.471850" lane="e_0"/>
        <vehicle id="f.63" speed="12.415876" pos="99.498535" lane="e_0"/>
        <vehicle id="f.64" speed="11.987998" pos="61.406109" lane="e_0"/>
        <vehicle id="f.65" speed="8.217864" pos="26.449153" lane="e_0"/>
        <vehicle id="f.66" speed="1.560816" pos="6.660816" lane="e_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="f.53" speed="14.070129" pos="490.051436" lane="e_0"/>
        <vehicle id="f.54" speed="13.788184" pos="466.273606" lane="e_0"/>
        <vehicle id="f.55" speed="13.080106" pos="427.012784" lane="e_0"/>
        <vehicle id="f.56" speed="11.803557" pos="351.276864" lane="e_0"/>
        <vehicle id="f.57" speed="12.273569" pos="329.920817" lane="e_0"/>
        <vehicle id="f.58" speed="12.473240" pos="307.514824" lane="e_0"/>
        <vehicle id="f.59" speed="12.759979" pos="259.392020" lane="e_0"/>
        <vehicle id="f.60" speed="13.183845" pos="237.312102" lane="e_0"/>
        <vehicle id="f.61" speed="15.252767" pos="201.602595" lane="e_0"/>
        <vehicle id="f.62" speed="13.737635" pos="158.209486" lane="e_0"/>
        <vehicle id="f.63" speed="13.512996" pos="113.011531" lane="e_0"/>
        <vehicle id="f.64" speed="12.519844" pos="73.925953" lane="e_0"/>
        <vehicle id="f.65" speed="10.161605" pos="36.610758" lane="e_0"/>
        <vehicle id="f.66" speed="3.537869" pos="10.198686" lane="e_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="f.54" speed="13.272741" pos="479.546347" lane="e_0"/>
        <vehicle id="f.55" speed="12.957301" pos="439.970086" lane="e_0"/>
        <vehicle id="f.56" speed="12.271096" pos="363.547961" lane="e_0"/>
        <vehicle id="f.57" speed="11.681658" pos="341.602475" lane="e_0"/>
        <vehicle id="f.58" speed="12.373089" pos="319.887913" lane="e_0"/>
        <vehicle id="f.59" speed="12.214273" pos="271.606293" lane="e_0"/>
        <vehicle id="f.60" speed="13.020968" pos="250.333070" lane="e_0"/>
        <vehicle id="f.61" speed="14.928700" pos="216.531295" lane="e_0"/>
        <vehicle id="f.62" speed="13.482478" pos="171.691964" lane="e_0"/>
        <vehicle id="f.63" speed="13.174037" pos="126.185568" lane="e_0"/>
        <vehicle id="f.64" speed="12.107771" pos="86.033724" lane="e_0"/>
        <vehicle id="f.65" speed="11.200148" pos="47.810906" lane="e_0"/>
        <vehicle id="f.66" speed="6.009160" pos="16.207845" lane="e_0"/>
        <vehicle id="f.67" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="f.54" speed="13.079576" pos="492.625923" lane="e_0"/>
        <vehicle id="f.55" speed="13.689732" pos="453.659818" lane="e_0"/>
        <vehicle id="f.56" speed="12.294334" pos="375.842295" lane="e_0"/>
        <vehicle id="f.57" speed="12.678028" pos="354.280503" lane="e_0"/>
        <vehicle id="f.58" speed="11.767816" pos="331.655729" lane="e_0"/>
        <vehicle id="f.59" speed="12.443153" pos="284.049446" lane="e_0"/>
        <vehicle id="f.60" speed="12.284177" pos="262.617247" lane="e_0"/>
        <vehicle id="f.61" speed="15.510812" pos="232.042108" lane="e_0"/>
        <vehicle id="f.62" speed="12.892368" pos="184.584332" lane="e_0"/>
        <vehicle id="f.63" speed="12.459167" pos="138.644735" lane="e_0"/>
        <vehicle id="f.64" speed="12.824137" pos="98.857861" lane="e_0"/>
        <vehicle id="f.65" speed="11.097990" pos="58.908896" lane="e_0"/>
        <vehicle id="f.66" speed="8.006919" pos="24.214764" lane="e_0"/>
        <vehicle id="f.67" speed="2.169712" pos="7.269712" lane="e_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="f.55" speed="13.373965" pos="467.033783" lane="e_0"/>
        <vehicle id="f.56" speed="12.139439" pos="387.981734" lane="e_0"/>
        <vehicle id="f.57" speed="12.508615" pos="366.789118" lane="e_0"/>
        <vehicle id="f.58" speed="12.965373" pos="344.621103" lane="e_0"/>
        <vehicle id="f.59" speed="12.752594" pos="296.802040" lane="e_0"/>
        <vehicle id="f.60" speed="11.917552" pos="274.534799" lane="e_0"/>
        <vehicle id="f.61" speed="14.353113" pos="246.395220" lane="e_0"/>
        <vehicle id="f.62" speed="13.426200" pos="198.010532" lane="e_0"/>
        <vehicle id="f.63" speed="12.994057" pos="151.638792" lane="e_0"/>
        <vehicle id="f.64" speed="11.776367" pos="110.634227" lane="e_0"/>
        <vehicle id="f.65" speed="11.808355" pos="70.717252" lane="e_0"/>
        <vehicle id="f.66" speed="9.905770" pos="34.120534" lane="e_0"/>
        <vehicle id="f.67" speed="4.416215" pos="11.685927" lane="e_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="f.55" speed="13.740030" pos="480.773813" lane="e_0"/>
        <vehicle id="f.56" speed="12.450525" pos="400.432259" lane="e_0"/>
        <vehicle id="f.57" speed="11.684816" pos="378.473934" lane="e_0"/>
        <vehicle id="f.58" speed="12.804767" pos="357.425869" lane="e_0"/>
        <vehicle id="f.59" speed="13.234738" pos="310.036778" lane="e_0"/>
        <vehicle id="f.60" speed="12.848823" pos="287.383622" lane="e_0"/>
        <vehicle id="f.61" speed="13.629531" pos="260.024751" lane="e_0"/>
        <vehicle id="f.62" speed="13.168349" pos="211.178882" lane="e_0"/>
        <vehicle id="f.63" speed="12.646283" pos="164.285074" lane="e_0"/>
        <vehicle id="f.64" speed="11.793126" pos="122.427353" lane="e_0"/>
        <vehicle id="f.65" speed="11.430115" pos="82.147366" lane="e_0"/>
        <vehicle id="f.66" speed="11.835023" pos="45.955556" lane="e_0"/>
        <vehicle id="f.67" speed="5.983168" pos="17.669095" lane="e_0"/>
        <vehicle id="f.68" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="f.55" speed="12.618559" pos="493.392372" lane="e_0"/>
        <vehicle id="f.56" speed="11.529250" pos="411.961509" lane="e_0"/>
        <vehicle id="f.57" speed="13.103529" pos="391.577463" lane="e_0"/>
        <vehicle id="f.58" speed="12.017930" pos="369.443799" lane="e_0"/>
        <vehicle id="f.59" speed="12.285530" pos="322.322308" lane="e_0"/>
        <vehicle id="f.60" speed="12.818994" pos="300.202616" lane="e_0"/>
        <vehicle id="f.61" speed="13.477400" pos="273.502151" lane="e_0"/>
        <vehicle id="f.62" speed="13.737831" pos="224.916713" lane="e_0"/>
        <vehicle id="f.63" speed="13.678584" pos="177.963658" lane="e_0"/>
        <vehicle id="f.64" speed="11.979643" pos="134.406996" lane="e_0"/>
        <vehicle id="f.65" speed="11.367225" pos="93.514592" lane="e_0"/>
        <vehicle id="f.66" speed="11.605485" pos="57.561041" lane="e_0"/>
        <vehicle id="f.67" speed="8.574465" pos="26.243560" lane="e_0"/>
        <vehicle id="f.68" speed="1.702786" pos="6.802786" lane="e_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="f.56" speed="11.579378" pos="423.540886" lane="e_0"/>
        <vehicle id="f.57" speed="11.013826" pos="402.591288" lane="e_0"/>
        <vehicle id="f.58" speed="13.108323" pos="382.552122" lane="e_0"/>
        <vehicle id="f.59" speed="12.451790" pos="334.774098" lane="e_0"/>
        <vehicle id="f.60" speed="12.696622" pos="312.899239" lane="e_0"/>
        <vehicle id="f.61" speed="13.329417" pos="286.831568" lane="e_0"/>
        <vehicle id="f.62" speed="13.431053" pos="238.347766" lane="e_0"/>
        <vehicle id="f.63" speed="12.996650" pos="190.960308" lane="e_0"/>
        <vehicle id="f.64" speed="12.986867" pos="147.393863" lane="e_0"/>
        <vehicle id="f.65" speed="11.809829" pos="105.324421" lane="e_0"/>
        <vehicle id="f.66" speed="12.158523" pos="69.719564" lane="e_0"/>
        <vehicle id="f.67" speed="10.858024" pos="37.101583" lane="e_0"/>
        <vehicle id="f.68" speed="3.130443" pos="9.933228" lane="e_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="f.56" speed="12.156000" pos="435.696886" lane="e_0"/>
        <vehicle id="f.57" speed="11.518244" pos="414.109533" lane="e_0"/>
        <vehicle id="f.58" speed="11.174366" pos="393.726487" lane="e_0"/>
        <vehicle id="f.59" speed="12.342865" pos="347.116962" lane="e_0"/>
        <vehicle id="f.60" speed="12.897740" pos="325.796979" lane="e_0"/>
        <vehicle id="f.61" speed="13.284910" pos="300.116478" lane="e_0"/>
        <vehicle id="f.62" speed="13.318814" pos="251.666580" lane="e_0"/>
        <vehicle id="f.63" speed="13.221355" pos="204.181664" lane="e_0"/>
        <vehicle id="f.64" speed="12.616179" pos="160.010042" lane="e_0"/>
        <vehicle id="f.65" speed="12.243731" pos="117.568152" lane="e_0"/>
        <vehicle id="f.66" speed="11.913301" pos="81.632865" lane="e_0"/>
        <vehicle id="f.67" speed="12.081667" pos="49.183251" lane="e_0"/>
        <vehicle id="f.68" speed="5.479544" pos="15.412772" lane="e_0"/>
        <vehicle id="f.69" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="f.56" speed="11.546784" pos="447.243670" lane="e_0"/>
        <vehicle id="f.57" speed="12.165872" pos="426.275404" lane="e_0"/>
        <vehicle id="f.58" speed="11.741615" pos="405.468102" lane="e_0"/>
        <vehicle id="f.59" speed="13.313134" pos="360.430097" lane="e_0"/>
        <vehicle id="f.60" speed="11.862939" pos="337.659918" lane="e_0"/>
        <vehicle id="f.61" speed="13.297490" pos="313.413967" lane="e_0"/>
        <vehicle id="f.62" speed="13.333999" pos="265.000579" lane="e_0"/>
        <vehicle id="f.63" speed="13.220341" pos="217.402005" lane="e_0"/>
        <vehicle id="f.64" speed="12.893386" pos="172.903428" lane="e_0"/>
        <vehicle id="f.65" speed="11.117302" pos="128.685453" lane="e_0"/>
        <vehicle id="f.66" speed="11.331348" pos="92.964213" lane="e_0"/>
        <vehicle id="f.67" speed="12.391873" pos="61.575123" lane="e_0"/>
        <vehicle id="f.68" speed="7.577170" pos="22.989943" lane="e_0"/>
        <vehicle id="f.69" speed="1.539770" pos="6.639770" lane="e_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="f.56" speed="11.956956" pos="459.200627" lane="e_0"/>
        <vehicle id="f.57" speed="11.551188" pos="437.826592" lane="e_0"/>
        <vehicle id="f.58" speed="12.178407" pos="417.646509" lane="e_0"/>
        <vehicle id="f.59" speed="12.630116" pos="373.060213" lane="e_0"/>
        <vehicle id="f.60" speed="13.612741" pos="351.272659" lane="e_0"/>
        <vehicle id="f.61" speed="12.949009" pos="326.362976" lane="e_0"/>
        <vehicle id="f.62" speed="12.961602" pos="277.962181" lane="e_0"/>
        <vehicle id="f.63" speed="12.956456" pos="230.358461" lane="e_0"/>
        <vehicle id="f.64" speed="12.726607" pos="185.630035" lane="e_0"/>
        <vehicle id="f.65" speed="11.238959" pos="139.924412" lane="e_0"/>
        <vehicle id="f.66" speed="11.376902" pos="104.341115" lane="e_0"/>
        <vehicle id="f.67" speed="11.541930" pos="73.117053" lane="e_0"/>
        <vehicle id="f.68" speed="10.053679" pos="33.043621" lane="e_0"/>
        <vehicle id="f.69" speed="3.785837" pos="10.425607" lane="e_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="f.56" speed="11.932557" pos="471.133184" lane="e_0"/>
        <vehicle id="f.57" speed="11.600260" pos="449.426853" lane="e_0"/>
        <vehicle id="f.58" speed="11.125051" pos="428.771560" lane="e_0"/>
        <vehicle id="f.59" speed="12.875523" pos="385.935736" lane="e_0"/>
        <vehicle id="f.60" speed="12.760024" pos="364.032683" lane="e_0"/>
        <vehicle id="f.61" speed="14.378115" pos="340.741091" lane="e_0"/>
        <vehicle id="f.62" speed="13.483932" pos="291.446113" lane="e_0"/>
        <vehicle id="f.63" speed="12.609373" pos="242.967834" lane="e_0"/>
        <vehicle id="f.64" speed="12.184157" pos="197.814192" lane="e_0"/>
        <vehicle id="f.65" speed="11.602157" pos="151.526569" lane="e_0"/>
        <vehicle id="f.66" speed="12.553780" pos="116.894895" lane="e_0"/>
        <vehicle id="f.67" speed="11.589952" pos="84.707005" lane="e_0"/>
        <vehicle id="f.68" speed="12.141665" pos="45.185287" lane="e_0"/>
        <vehicle id="f.69" speed="6.283027" pos="16.708634" lane="e_0"/>
        <vehicle id="f.70" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="f.56" speed="12.212662" pos="483.345846" lane="e_0"/>
        <vehicle id="f.57" speed="11.978730" pos="461.405583" lane="e_0"/>
        <vehicle id="f.58" speed="11.619527" pos="440.391087" lane="e_0"/>
        <vehicle id="f.59" speed="12.852535" pos="398.788271" lane="e_0"/>
        <vehicle id="f.60" speed="13.201896" pos="377.234579" lane="e_0"/>
        <vehicle id="f.61" speed="13.398402" pos="354.139493" lane="e_0"/>
        <vehicle id="f.62" speed="13.984181" pos="305.430294" lane="e_0"/>
        <vehicle id="f.63" speed="13.121372" pos="256.089206" lane="e_0"/>
        <vehicle id="f.64" speed="12.215752" pos="210.029944" lane="e_0"/>
        <vehicle id="f.65" speed="11.442440" pos="162.969009" lane="e_0"/>
        <vehicle id="f.66" speed="11.382475" pos="128.277370" lane="e_0"/>
        <vehicle id="f.67" speed="12.280602" pos="96.987607" lane="e_0"/>
        <vehicle id="f.68" speed="13.199255" pos="58.384541" lane="e_0"/>
        <vehicle id="f.69" speed="8.322808" pos="25.031442" lane="e_0"/>
        <vehicle id="f.70" speed="1.706295" pos="6.806295" lane="e_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="f.56" speed="12.018585" pos="495.364431" lane="e_0"/>
        <vehicle id="f.57" speed="12.390374" pos="473.795957" lane="e_0"/>
        <vehicle id="f.58" speed="11.599925" pos="451.991012" lane="e_0"/>
        <vehicle id="f.59" speed="13.464705" pos="412.252976" lane="e_0"/>
        <vehicle id="f.60" speed="12.985049" pos="390.219628" lane="e_0"/>
        <vehicle id="f.61" speed="12.640779" pos="366.780272" lane="e_0"/>
        <vehicle id="f.62" speed="13.212037" pos="318.642331" lane="e_0"/>
        <vehicle id="f.63" speed="12.963401" pos="269.052607" lane="e_0"/>
        <vehicle id="f.64" speed="12.284590" pos="222.314534" lane="e_0"/>
        <vehicle id="f.65" speed="11.484350" pos="174.453359" lane="e_0"/>
        <vehicle id="f.66" speed="11.350550" pos="139.627919" lane="e_0"/>
        <vehicle id="f.67" speed="12.252292" pos="109.239899" lane="e_0"/>
        <vehicle id="f.68" speed="13.434002" pos="71.818543" lane="e_0"/>
        <vehicle id="f.69" speed="10.511447" pos="35.542890" lane="e_0"/>
        <vehicle id="f.70" speed="3.163705" pos="9.970001" lane="e_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="f.57" speed="11.487715" pos="485.283672" lane="e_0"/>
        <vehicle id="f.58" speed="12.849715" pos="464.840727" lane="e_0"/>
        <vehicle id="f.59" speed="12.256297" pos="424.509273" lane="e_0"/>
        <vehicle id="f.60" speed="13.066390" pos="403.286017" lane="e_0"/>
        <vehicle id="f.61" speed="13.231814" pos="380.012086" lane="e_0"/>
        <vehicle id="f.62" speed="12.822127" pos="331.464458" lane="e_0"/>
        <vehicle id="f.63" speed="13.465497" pos="282.518104" lane="e_0"/>
        <vehicle id="f.64" speed="12.092921" pos="234.407455" lane="e_0"/>
        <vehicle id="f.65" speed="12.010188" pos="186.463547" lane="e_0"/>
        <vehicle id="f.66" speed="11.704716" pos="151.332636" lane="e_0"/>
        <vehicle id="f.67" speed="11.574034" pos="120.813933" lane="e_0"/>
        <vehicle id="f.68" speed="13.993815" pos="85.812357" lane="e_0"/>
        <vehicle id="f.69" speed="12.786954" pos="48.329844" lane="e_0"/>
        <vehicle id="f.70" speed="5.279892" pos="15.249893" lane="e_0"/>
        <vehicle id="f.71" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="f.57" speed="13.868884" pos="499.152556" lane="e_0"/>
        <vehicle id="f.58" speed="10.946581" pos="475.787308" lane="e_0"/>
        <vehicle id="f.59" speed="13.397714" pos="437.906988" lane="e_0"/>
        <vehicle id="f.60" speed="11.683755" pos="414.969772" lane="e_0"/>
        <vehicle id="f.61" speed="13.403740" pos="393.415825" lane="e_0"/>
        <vehicle id="f.62" speed="13.686676" pos="345.151134" lane="e_0"/>
        <vehicle id="f.63" speed="13.098692" pos="295.616796" lane="e_0"/>
        <vehicle id="f.64" speed="12.551598" pos="246.959053" lane="e_0"/>
        <vehicle id="f.65" speed="11.955321" pos="198.418868" lane="e_0"/>
        <vehicle id="f.66" speed="11.303113" pos="162.635749" lane="e_0"/>
        <vehicle id="f.67" speed="12.075860" pos="132.889794" lane="e_0"/>
        <vehicle id="f.68" speed="13.760093" pos="99.572450" lane="e_0"/>
        <vehicle id="f.69" speed="13.592283" pos="61.922127" lane="e_0"/>
        <vehicle id="f.70" speed="7.147791" pos="22.397684" lane="e_0"/>
        <vehicle id="f.71" speed="2.189682" pos="7.289682" lane="e_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="f.58" speed="13.495973" pos="489.283281" lane="e_0"/>
        <vehicle id="f.59" speed="12.817730" pos="450.724718" lane="e_0"/>
        <vehicle id="f.60" speed="13.634101" pos="428.603873" lane="e_0"/>
        <vehicle id="f.61" speed="11.856394" pos="405.272219" lane="e_0"/>
        <vehicle id="f.62" speed="12.820363" pos="357.971498" lane="e_0"/>
        <vehicle id="f.63" speed="13.497453" pos="309.114249" lane="e_0"/>
        <vehicle id="f.64" speed="12.293250" pos="259.252303" lane="e_0"/>
        <vehicle id="f.65" speed="11.507600" pos="209.926468" lane="e_0"/>
        <vehicle id="f.66" speed="12.049771" pos="174.685520" lane="e_0"/>
        <vehicle id="f.67" speed="11.480316" pos="144.370109" lane="e_0"/>
        <vehicle id="f.68" speed="14.200468" pos="113.772918" lane="e_0"/>
        <vehicle id="f.69" speed="13.596601" pos="75.518728" lane="e_0"/>
        <vehicle id="f.70" speed="8.919099" pos="31.316783" lane="e_0"/>
        <vehicle id="f.71" speed="3.949815" pos="11.239497" lane="e_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="f.59" speed="12.556591" pos="463.281309" lane="e_0"/>
        <vehicle id="f.60" speed="12.268245" pos="440.872118" lane="e_0"/>
        <vehicle id="f.61" speed="14.072769" pos="419.344989" lane="e_0"/>
        <vehicle id="f.62" speed="13.256949" pos="371.228447" lane="e_0"/>
        <vehicle id="f.63" speed="12.447709" pos="321.561958" lane="e_0"/>
        <vehicle id="f.64" speed="12.197634" pos="271.449937" lane="e_0"/>
        <vehicle id="f.65" speed="12.109554" pos="222.036022" lane="e_0"/>
        <vehicle id="f.66" speed="11.775529" pos="186.461049" lane="e_0"/>
        <vehicle id="f.67" speed="11.719646" pos="156.089755" lane="e_0"/>
        <vehicle id="f.68" speed="14.109671" pos="127.882589" lane="e_0"/>
        <vehicle id="f.69" speed="13.426910" pos="88.945638" lane="e_0"/>
        <vehicle id="f.70" speed="10.388170" pos="41.704953" lane="e_0"/>
        <vehicle id="f.71" speed="6.492755" pos="17.732252" lane="e_0"/>
        <vehicle id="f.72" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="f.59" speed="12.500158" pos="475.781468" lane="e_0"/>
        <vehicle id="f.60" speed="12.617261" pos="453.489379" lane="e_0"/>
        <vehicle id="f.61" speed="11.910918" pos="431.255907" lane="e_0"/>
        <vehicle id="f.62" speed="13.487676" pos="384.716123" lane="e_0"/>
        <vehicle id="f.63" speed="13.071407" pos="334.633364" lane="e_0"/>
        <vehicle id="f.64" speed="12.523589" pos="283.973526" lane="e_0"/>
        <vehicle id="f.65" speed="11.463334" pos="233.499356" lane="e_0"/>
        <vehicle id="f.66" speed="11.404370" pos="197.865419" lane="e_0"/>
        <vehicle id="f.67" speed="12.156287" pos="168.246042" lane="e_0"/>
        <vehicle id="f.68" speed="14.212735" pos="142.095325" lane="e_0"/>
        <vehicle id="f.69" speed="12.932068" pos="101.877707" lane="e_0"/>
        <vehicle id="f.70" speed="12.202155" pos="53.907109" lane="e_0"/>
        <vehicle id="f.71" speed="8.844531" pos="26.576783" lane="e_0"/>
        <vehicle id="f.72" speed="2.421919" pos="7.521919" lane="e_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="f.59" speed="12.651703" pos="488.433171" lane="e_0"/>
        <vehicle id="f.60" speed="12.661376" pos="466.150755" lane="e_0"/>
        <vehicle id="f.61" speed="12.328521" pos="443.584428" lane="e_0"/>
        <vehicle id="f.62" speed="13.932529" pos="398.648651" lane="e_0"/>
        <vehicle id="f.63" speed="13.683189" pos="348.316554" lane="e_0"/>
        <vehicle id="f.64" speed="12.796463" pos="296.769989" lane="e_0"/>
        <vehicle id="f.65" speed="11.645534" pos="245.144890" lane="e_0"/>
        <vehicle id="f.66" speed="11.752540" pos="209.617959" lane="e_0"/>
        <vehicle id="f.67" speed="12.587270" pos="180.833312" lane="e_0"/>
        <vehicle id="f.68" speed="13.881007" pos="155.976332" lane="e_0"/>
        <vehicle id="f.69" speed="13.532470" pos="115.410177" lane="e_0"/>
        <vehicle id="f.70" speed="13.448585" pos="67.355694" lane="e_0"/>
        <vehicle id="f.71" speed="11.410849" pos="37.987632" lane="e_0"/>
        <vehicle id="f.72" speed="4.580820" pos="12.102739" lane="e_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="f.60" speed="12.773956" pos="478.924711" lane="e_0"/>
        <vehicle id="f.61" speed="12.772453" pos="456.356880" lane="e_0"/>
        <vehicle id="f.62" speed="13.764440" pos="412.413091" lane="e_0"/>
        <vehicle id="f.63" speed="12.490073" pos="360.806627" lane="e_0"/>
        <vehicle id="f.64" speed="11.778347" pos="308.548336" lane="e_0"/>
        <vehicle id="f.65" speed="11.070215" pos="256.215105" lane="e_0"/>
        <vehicle id="f.66" speed="12.419659" pos="222.037618" lane="e_0"/>
        <vehicle id="f.67" speed="12.278531" pos="193.111843" lane="e_0"/>
        <vehicle id="f.68" speed="13.371233" pos="169.347564" lane="e_0"/>
        <vehicle id="f.69" speed="13.735167" pos="129.145344" lane="e_0"/>
        <vehicle id="f.70" speed="13.496650" pos="80.852344" lane="e_0"/>
        <vehicle id="f.71" speed="12.358445" pos="50.346077" lane="e_0"/>
        <vehicle id="f.72" speed="6.914638" pos="19.017377" lane="e_0"/>
        <vehicle id="f.73" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="f.60" speed="14.937399" pos="493.862110" lane="e_0"/>
        <vehicle id="f.61" speed="13.401771" pos="469.758652" lane="e_0"/>
        <vehicle id="f.62" speed="13.275905" pos="425.688996" lane="e_0"/>
        <vehicle id="f.63" speed="13.395685" pos="374.202311" lane="e_0"/>
        <vehicle id="f.64" speed="12.540046" pos="321.088382" lane="e_0"/>
        <vehicle id="f.65" speed="11.422692" pos="267.637797" lane="e_0"/>
        <vehicle id="f.66" speed="11.416901" pos="233.454519" lane="e_0"/>
        <vehicle id="f.67" speed="12.107635" pos="205.219478" lane="e_0"/>
        <vehicle id="f.68" speed="12.867241" pos="182.214805" lane="e_0"/>
        <vehicle id="f.69" speed="13.335681" pos="142.481025" lane="e_0"/>
        <vehicle id="f.70" speed="13.044460" pos="93.896804" lane="e_0"/>
        <vehicle id="f.71" speed="12.477794" pos="62.823871" lane="e_0"/>
        <vehicle id="f.72" speed="9.281016" pos="28.298393" lane="e_0"/>
        <vehicle id="f.73" speed="2.520498" pos="7.620498" lane="e_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="f.61" speed="14.378034" pos="484.136685" lane="e_0"/>
        <vehicle id="f.62" speed="13.223089" pos="438.912085" lane="e_0"/>
        <vehicle id="f.63" speed="13.379152" pos="387.581463" lane="e_0"/>
        <vehicle id="f.64" speed="11.745053" pos="332.833435" lane="e_0"/>
        <vehicle id="f.65" speed="11.337565" pos="278.975362" lane="e_0"/>
        <vehicle id="f.66" speed="11.668753" pos="245.123272" lane="e_0"/>
        <vehicle id="f.67" speed="12.688100" pos="217.907577" lane="e_0"/>
        <vehicle id="f.68" speed="12.403465" pos="194.618270" lane="e_0"/>
        <vehicle id="f.69" speed="14.187554" pos="156.668579" lane="e_0"/>
        <vehicle id="f.70" speed="13.844622" pos="107.741426" lane="e_0"/>
        <vehicle id="f.71" speed="13.044393" pos="75.868264" lane="e_0"/>
        <vehicle id="f.72" speed="10.769019" pos="39.067411" lane="e_0"/>
        <vehicle id="f.73" speed="4.468622" pos="12.089120" lane="e_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="f.61" speed="15.228017" pos="499.364702" lane="e_0"/>
        <vehicle id="f.62" speed="13.506540" pos="452.418625" lane="e_0"/>
        <vehicle id="f.63" speed="13.571091" pos="401.152553" lane="e_0"/>
        <vehicle id="f.64" speed="12.434772" pos="345.268207" lane="e_0"/>
        <vehicle id="f.65" speed="11.958663" pos="290.934024" lane="e_0"/>
        <vehicle id="f.66" speed="11.849392" pos="256.972664" lane="e_0"/>
        <vehicle id="f.67" speed="12.292164" pos="230.199741" lane="e_0"/>
        <vehicle id="f.68" speed="13.656453" pos="208.274724" lane="e_0"/>
        <vehicle id="f.69" speed="14.023678" pos="170.692257" lane="e_0"/>
        <vehicle id="f.70" speed="14.175164" pos="121.916590" lane="e_0"/>
        <vehicle id="f.71" speed="12.387318" pos="88.255582" lane="e_0"/>
        <vehicle id="f.72" speed="12.812086" pos="51.879498" lane="e_0"/>
        <vehicle id="f.73" speed="6.170741" pos="18.259861" lane="e_0"/>
        <vehicle id="f.74" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="f.62" speed="12.991355" pos="465.409980" lane="e_0"/>
        <vehicle id="f.63" speed="12.481718" pos="413.634272" lane="e_0"/>
        <vehicle id="f.64" speed="12.829493" pos="358.097701" lane="e_0"/>
        <vehicle id="f.65" speed="12.208070" pos="303.142095" lane="e_0"/>
        <vehicle id="f.66" speed="11.640698" pos="268.613362" lane="e_0"/>
        <vehicle id="f.67" speed="12.176074" pos="242.375814" lane="e_0"/>
        <vehicle id="f.68" speed="12.125256" pos="220.399979" lane="e_0"/>
        <vehicle id="f.69" speed="13.744085" pos="184.436343" lane="e_0"/>
        <vehicle id="f.70" speed="13.214884" pos="135.131474" lane="e_0"/>
        <vehicle id="f.71" speed="12.290098" pos="100.545681" lane="e_0"/>
        <vehicle id="f.72" speed="12.127381" pos="64.006878" lane="e_0"/>
        <vehicle id="f.73" speed="8.346779" pos="26.606641" lane="e_0"/>
        <vehicle id="f.74" speed="2.186134" pos="7.286134" lane="e_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="f.62" speed="13.300257" pos="478.710237" lane="e_0"/>
        <vehicle id="f.63" speed="13.059350" pos="426.693621" lane="e_0"/>
        <vehicle id="f.64" speed="12.144584" pos="370.242285" lane="e_0"/>
        <vehicle id="f.65" speed="11.060935" pos="314.203030" lane="e_0"/>
        <vehicle id="f.66" speed="12.279249" pos="280.892611" lane="e_0"/>
        <vehicle id="f.67" speed="12.501315" pos="254.877130" lane="e_0"/>
        <vehicle id="f.68" speed="12.492596" pos="232.892575" lane="e_0"/>
        <vehicle id="f.69" speed="13.698887" pos="198.135230" lane="e_0"/>
        <vehicle id="f.70" speed="13.457840" pos="148.589314" lane="e_0"/>
        <vehicle id="f.71" speed="12.599962" pos="113.145642" lane="e_0"/>
        <vehicle id="f.72" speed="12.371829" pos="76.378708" lane="e_0"/>
        <vehicle id="f.73" speed="10.446572" pos="37.053213" lane="e_0"/>
        <vehicle id="f.74" speed="3.856236" pos="11.142370" lane="e_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="f.62" speed="14.063142" pos="492.773379" lane="e_0"/>
        <vehicle id="f.63" speed="13.219937" pos="439.913558" lane="e_0"/>
        <vehicle id="f.64" speed="12.693215" pos="382.935500" lane="e_0"/>
        <vehicle id="f.65" speed="11.668796" pos="325.871826" lane="e_0"/>
        <vehicle id="f.66" speed="11.842345" pos="292.734956" lane="e_0"/>
        <vehicle id="f.67" speed="11.990170" pos="266.867300" lane="e_0"/>
        <vehicle id="f.68" speed="13.065994" pos="245.958569" lane="e_0"/>
        <vehicle id="f.69" speed="13.635002" pos="211.770232" lane="e_0"/>
        <vehicle id="f.70" speed="13.853229" pos="162.442543" lane="e_0"/>
        <vehicle id="f.71" speed="12.439707" pos="125.585350" lane="e_0"/>
        <vehicle id="f.72" speed="12.155611" pos="88.534319" lane="e_0"/>
        <vehicle id="f.73" speed="12.812826" pos="49.866038" lane="e_0"/>
        <vehicle id="f.74" speed="6.448854" pos="17.591224" lane="e_0"/>
        <vehicle id="f.75" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="f.63" speed="13.432039" pos="453.345597" lane="e_0"/>
        <vehicle id="f.64" speed="11.911558" pos="394.847058" lane="e_0"/>
        <vehicle id="f.65" speed="11.947232" pos="337.819059" lane="e_0"/>
        <vehicle id="f.66" speed="12.078821" pos="304.813778" lane="e_0"/>
        <vehicle id="f.67" speed="11.756133" pos="278.623433" lane="e_0"/>
        <vehicle id="f.68" speed="12.178213" pos="258.136782" lane="e_0"/>
        <vehicle id="f.69" speed="13.607253" pos="225.377485" lane="e_0"/>
        <vehicle id="f.70" speed="13.240271" pos="175.682813" lane="e_0"/>
        <vehicle id="f.71" speed="12.543325" pos="138.128675" lane="e_0"/>
        <vehicle id="f.72" speed="12.291726" pos="100.826045" lane="e_0"/>
        <vehicle id="f.73" speed="13.866864" pos="63.732902" lane="e_0"/>
        <vehicle id="f.74" speed="9.006119" pos="26.597342" lane="e_0"/>
        <vehicle id="f.75" speed="1.792071" pos="6.892071" lane="e_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="f.63" speed="13.313851" pos="466.659449" lane="e_0"/>
        <vehicle id="f.64" speed="12.037087" pos="406.884146" lane="e_0"/>
        <vehicle id="f.65" speed="11.327606" pos="349.146664" lane="e_0"/>
        <vehicle id="f.66" speed="12.170651" pos="316.984429" lane="e_0"/>
        <vehicle id="f.67" speed="12.445846" pos="291.069279" lane="e_0"/>
        <vehicle id="f.68" speed="11.222260" pos="269.359041" lane="e_0"/>
        <vehicle id="f.69" speed="14.062320" pos="239.439805" lane="e_0"/>
        <vehicle id="f.70" speed="13.374506" pos="189.057319" lane="e_0"/>
        <vehicle id="f.71" speed="12.926818" pos="151.055493" lane="e_0"/>
        <vehicle id="f.72" speed="12.299325" pos="113.125370" lane="e_0"/>
        <vehicle id="f.73" speed="14.015336" pos="77.748238" lane="e_0"/>
        <vehicle id="f.74" speed="10.928640" pos="37.525982" lane="e_0"/>
        <vehicle id="f.75" speed="3.353804" pos="10.245875" lane="e_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="f.63" speed="12.927474" pos="479.586922" lane="e_0"/>
        <vehicle id="f.64" speed="12.876197" pos="419.760343" lane="e_0"/>
        <vehicle id="f.65" speed="11.896063" pos="361.042727" lane="e_0"/>
        <vehicle id="f.66" speed="11.939215" pos="328.923643" lane="e_0"/>
        <vehicle id="f.67" speed="12.522813" pos="303.592091" lane="e_0"/>
        <vehicle id="f.68" speed="12.911020" pos="282.270061" lane="e_0"/>
        <vehicle id="f.69" speed="14.033806" pos="253.473611" lane="e_0"/>
        <vehicle id="f.70" speed="14.138752" pos="203.196071" lane="e_0"/>
        <vehicle id="f.71" speed="13.063929" pos="164.119422" lane="e_0"/>
        <vehicle id="f.72" speed="12.672455" pos="125.797825" lane="e_0"/>
        <vehicle id="f.73" speed="14.503420" pos="92.251659" lane="e_0"/>
        <vehicle id="f.74" speed="12.480595" pos="50.006577" lane="e_0"/>
        <vehicle id="f.75" speed="5.550801" pos="15.796676" lane="e_0"/>
        <vehicle id="f.76" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="f.63" speed="13.232682" pos="492.819604" lane="e_0"/>
        <vehicle id="f.64" speed="12.216637" pos="431.976980" lane="e_0"/>
        <vehicle id="f.65" speed="11.420666" pos="372.463393" lane="e_0"/>
        <vehicle id="f.66" speed="11.961835" pos="340.885478" lane="e_0"/>
        <vehicle id="f.67" speed="11.684745" pos="315.276837" lane="e_0"/>
        <vehicle id="f.68" speed="12.669615" pos="294.939676" lane="e_0"/>
        <vehicle id="f.69" speed="13.367927" pos="266.841537" lane="e_0"/>
        <vehicle id="f.70" speed="13.179548" pos="216.375620" lane="e_0"/>
        <vehicle id="f.71" speed="12.920814" pos="177.040236" lane="e_0"/>
        <vehicle id="f.72" speed="12.748152" pos="138.545977" lane="e_0"/>
        <vehicle id="f.73" speed="13.418503" pos="105.670161" lane="e_0"/>
        <vehicle id="f.74" speed="12.656620" pos="62.663197" lane="e_0"/>
        <vehicle id="f.75" speed="8.029982" pos="23.826658" lane="e_0"/>
        <vehicle id="f.76" speed="2.503018" pos="7.603018" lane="e_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="f.64" speed="12.793533" pos="444.770513" lane="e_0"/>
        <vehicle id="f.65" speed="11.877674" pos="384.341067" lane="e_0"/>
        <vehicle id="f.66" speed="11.530278" pos="352.415756" lane="e_0"/>
        <vehicle id="f.67" speed="12.019065" pos="327.295902" lane="e_0"/>
        <vehicle id="f.68" speed="11.020569" pos="305.960246" lane="e_0"/>
        <vehicle id="f.69" speed="13.210652" pos="280.052190" lane="e_0"/>
        <vehicle id="f.70" speed="13.643886" pos="230.019506" lane="e_0"/>
        <vehicle id="f.71" speed="12.623795" pos="189.664031" lane="e_0"/>
        <vehicle id="f.72" speed="12.238340" pos="150.784316" lane="e_0"/>
        <vehicle id="f.73" speed="14.544740" pos="120.214901" lane="e_0"/>
        <vehicle id="f.74" speed="13.048034" pos="75.711231" lane="e_0"/>
        <vehicle id="f.75" speed="10.177235" pos="34.003893" lane="e_0"/>
        <vehicle id="f.76" speed="4.925934" pos="12.528952" lane="e_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="f.64" speed="12.466227" pos="457.236740" lane="e_0"/>
        <vehicle id="f.65" speed="11.438687" pos="395.779754" lane="e_0"/>
        <vehicle id="f.66" speed="11.697896" pos="364.113653" lane="e_0"/>
        <vehicle id="f.67" speed="12.222305" pos="339.518207" lane="e_0"/>
        <vehicle id="f.68" speed="12.506066" pos="318.466312" lane="e_0"/>
        <vehicle id="f.69" speed="13.063224" pos="293.115414" lane="e_0"/>
        <vehicle id="f.70" speed="13.291581" pos="243.311087" lane="e_0"/>
        <vehicle id="f.71" speed="12.260102" pos="201.924133" lane="e_0"/>
        <vehicle id="f.72" speed="12.491735" pos="163.276052" lane="e_0"/>
        <vehicle id="f.73" speed="14.197030" pos="134.411932" lane="e_0"/>
        <vehicle id="f.74" speed="12.916827" pos="88.628057" lane="e_0"/>
        <vehicle id="f.75" speed="11.516584" pos="45.520477" lane="e_0"/>
        <vehicle id="f.76" speed="6.782607" pos="19.311559" lane="e_0"/>
        <vehicle id="f.77" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="f.64" speed="12.358540" pos="469.595280" lane="e_0"/>
        <vehicle id="f.65" speed="11.846189" pos="407.625943" lane="e_0"/>
        <vehicle id="f.66" speed="11.827624" pos="375.941276" lane="e_0"/>
        <vehicle id="f.67" speed="12.701357" pos="352.219564" lane="e_0"/>
        <vehicle id="f.68" speed="12.076920" pos="330.543232" lane="e_0"/>
        <vehicle id="f.69" speed="13.103461" pos="306.218875" lane="e_0"/>
        <vehicle id="f.70" speed="13.139128" pos="256.450214" lane="e_0"/>
        <vehicle id="f.71" speed="13.188118" pos="215.112251" lane="e_0"/>
        <vehicle id="f.72" speed="12.025531" pos="175.301583" lane="e_0"/>
        <vehicle id="f.73" speed="13.423260" pos="147.835191" lane="e_0"/>
        <vehicle id="f.74" speed="12.717111" pos="101.345168" lane="e_0"/>
        <vehicle id="f.75" speed="12.956683" pos="58.477160" lane="e_0"/>
        <vehicle id="f.76" speed="8.844309" pos="28.155868" lane="e_0"/>
        <vehicle id="f.77" speed="1.623434" pos="6.723434" lane="e_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="f.64" speed="12.422268" pos="482.017549" lane="e_0"/>
        <vehicle id="f.65" speed="11.263194" pos="418.889138" lane="e_0"/>
        <vehicle id="f.66" speed="12.203130" pos="388.144407" lane="e_0"/>
        <vehicle id="f.67" speed="12.126759" pos="364.346323" lane="e_0"/>
        <vehicle id="f.68" speed="12.386406" pos="342.929638" lane="e_0"/>
        <vehicle id="f.69" speed="13.273297" pos="319.492171" lane="e_0"/>
        <vehicle id="f.70" speed="13.867308" pos="270.317523" lane="e_0"/>
        <vehicle id="f.71" speed="12.395281" pos="227.507532" lane="e_0"/>
        <vehicle id="f.72" speed="12.824304" pos="188.125886" lane="e_0"/>
        <vehicle id="f.73" speed="13.811198" pos="161.646390" lane="e_0"/>
        <vehicle id="f.74" speed="12.507889" pos="113.853057" lane="e_0"/>
        <vehicle id="f.75" speed="12.624810" pos="71.101970" lane="e_0"/>
        <vehicle id="f.76" speed="10.217339" pos="38.373207" lane="e_0"/>
        <vehicle id="f.77" speed="3.284945" pos="10.008379" lane="e_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="f.64" speed="11.877319" pos="493.894867" lane="e_0"/>
        <vehicle id="f.65" speed="11.485564" pos="430.374702" lane="e_0"/>
        <vehicle id="f.66" speed="12.417323" pos="400.561730" lane="e_0"/>
        <vehicle id="f.67" speed="12.611049" pos="376.957372" lane="e_0"/>
        <vehicle id="f.68" speed="11.765046" pos="354.694684" lane="e_0"/>
        <vehicle id="f.69" speed="13.300938" pos="332.793109" lane="e_0"/>
        <vehicle id="f.70" speed="14.056411" pos="284.373934" lane="e_0"/>
        <vehicle id="f.71" speed="13.390565" pos="240.898097" lane="e_0"/>
        <vehicle id="f.72" speed="12.491769" pos="200.617656" lane="e_0"/>
        <vehicle id="f.73" speed="14.047462" pos="175.693851" lane="e_0"/>
        <vehicle id="f.74" speed="13.195216" pos="127.048273" lane="e_0"/>
        <vehicle id="f.75" speed="13.502776" pos="84.604746" lane="e_0"/>
        <vehicle id="f.76" speed="12.232790" pos="50.605996" lane="e_0"/>
        <vehicle id="f.77" speed="5.731484" pos="15.739863" lane="e_0"/>
        <vehicle id="f.78" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
</fcd-export>
