<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000"/>
    <timestep time="1.000"/>
    <timestep time="2.000"/>
    <timestep time="3.000">
        <vehicle id="f.0" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="f.0" speed="2.113098" pos="7.213098" lane="e_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="f.0" speed="3.677592" pos="10.890690" lane="e_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="f.0" speed="5.041663" pos="15.932353" lane="e_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="f.0" speed="7.403198" pos="23.335551" lane="e_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="f.0" speed="9.051606" pos="32.387157" lane="e_0"/>
        <vehicle id="f.1" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="f.0" speed="10.638008" pos="43.025165" lane="e_0"/>
        <vehicle id="f.1" speed="1.821744" pos="6.921744" lane="e_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="f.0" speed="12.395982" pos="55.421147" lane="e_0"/>
        <vehicle id="f.1" speed="4.218920" pos="11.140664" lane="e_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="f.0" speed="12.592304" pos="68.013451" lane="e_0"/>
        <vehicle id="f.1" speed="6.616127" pos="17.756791" lane="e_0"/>
        <vehicle id="f.2" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="f.0" speed="13.041920" pos="81.055371" lane="e_0"/>
        <vehicle id="f.1" speed="9.140618" pos="26.897409" lane="e_0"/>
        <vehicle id="f.2" speed="2.002976" pos="7.102976" lane="e_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="f.0" speed="12.045858" pos="93.101229" lane="e_0"/>
        <vehicle id="f.1" speed="11.306797" pos="38.204206" lane="e_0"/>
        <vehicle id="f.2" speed="3.821527" pos="10.924503" lane="e_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="f.0" speed="12.986160" pos="106.087389" lane="e_0"/>
        <vehicle id="f.1" speed="12.986303" pos="51.190508" lane="e_0"/>
        <vehicle id="f.2" speed="5.575372" pos="16.499875" lane="e_0"/>
        <vehicle id="f.3" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="f.0" speed="13.145127" pos="119.232516" lane="e_0"/>
        <vehicle id="f.1" speed="14.818134" pos="66.008642" lane="e_0"/>
        <vehicle id="f.2" speed="6.914489" pos="23.414364" lane="e_0"/>
        <vehicle id="f.3" speed="1.661402" pos="6.761402" lane="e_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="f.0" speed="12.089712" pos="131.322228" lane="e_0"/>
        <vehicle id="f.1" speed="13.671350" pos="79.679993" lane="e_0"/>
        <vehicle id="f.2" speed="9.238448" pos="32.652813" lane="e_0"/>
        <vehicle id="f.3" speed="4.260389" pos="11.021791" lane="e_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="f.0" speed="12.935515" pos="144.257742" lane="e_0"/>
        <vehicle id="f.1" speed="13.601594" pos="93.281587" lane="e_0"/>
        <vehicle id="f.2" speed="11.600022" pos="44.252835" lane="e_0"/>
        <vehicle id="f.3" speed="6.057663" pos="17.079454" lane="e_0"/>
        <vehicle id="f.4" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="f.0" speed="12.776372" pos="157.034114" lane="e_0"/>
        <vehicle id="f.1" speed="14.096320" pos="107.377907" lane="e_0"/>
        <vehicle id="f.2" speed="13.517839" pos="57.770674" lane="e_0"/>
        <vehicle id="f.3" speed="8.648477" pos="25.727931" lane="e_0"/>
        <vehicle id="f.4" speed="2.038471" pos="7.138471" lane="e_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="f.0" speed="13.141906" pos="170.176020" lane="e_0"/>
        <vehicle id="f.1" speed="14.512871" pos="121.890778" lane="e_0"/>
        <vehicle id="f.2" speed="15.435632" pos="73.206306" lane="e_0"/>
        <vehicle id="f.3" speed="10.453068" pos="36.180999" lane="e_0"/>
        <vehicle id="f.4" speed="4.118652" pos="11.257124" lane="e_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="f.0" speed="12.990545" pos="183.166565" lane="e_0"/>
        <vehicle id="f.1" speed="14.830804" pos="136.721581" lane="e_0"/>
        <vehicle id="f.2" speed="15.757614" pos="88.963920" lane="e_0"/>
        <vehicle id="f.3" speed="10.973986" pos="47.154985" lane="e_0"/>
        <vehicle id="f.4" speed="6.242382" pos="17.499505" lane="e_0"/>
        <vehicle id="f.5" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="f.0" speed="12.869284" pos="196.035849" lane="e_0"/>
        <vehicle id="f.1" speed="14.298578" pos="151.020159" lane="e_0"/>
        <vehicle id="f.2" speed="16.019614" pos="104.983534" lane="e_0"/>
        <vehicle id="f.3" speed="11.219139" pos="58.374124" lane="e_0"/>
        <vehicle id="f.4" speed="8.038480" pos="25.537985" lane="e_0"/>
        <vehicle id="f.5" speed="2.340424" pos="7.440424" lane="e_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="f.0" speed="12.674686" pos="208.710536" lane="e_0"/>
        <vehicle id="f.1" speed="14.222964" pos="165.243124" lane="e_0"/>
        <vehicle id="f.2" speed="14.859202" pos="119.842736" lane="e_0"/>
        <vehicle id="f.3" speed="11.469729" pos="69.843853" lane="e_0"/>
        <vehicle id="f.4" speed="10.031688" pos="35.569674" lane="e_0"/>
        <vehicle id="f.5" speed="4.880039" pos="12.320463" lane="e_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="f.0" speed="12.053964" pos="220.764500" lane="e_0"/>
        <vehicle id="f.1" speed="14.101661" pos="179.344784" lane="e_0"/>
        <vehicle id="f.2" speed="15.253002" pos="135.095738" lane="e_0"/>
        <vehicle id="f.3" speed="12.018187" pos="81.862040" lane="e_0"/>
        <vehicle id="f.4" speed="12.046039" pos="47.615713" lane="e_0"/>
        <vehicle id="f.5" speed="7.395471" pos="19.715934" lane="e_0"/>
        <vehicle id="f.6" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="f.0" speed="13.154643" pos="233.919143" lane="e_0"/>
        <vehicle id="f.1" speed="13.657918" pos="193.002702" lane="e_0"/>
        <vehicle id="f.2" speed="14.912540" pos="150.008277" lane="e_0"/>
        <vehicle id="f.3" speed="10.984546" pos="92.846586" lane="e_0"/>
        <vehicle id="f.4" speed="12.202093" pos="59.817806" lane="e_0"/>
        <vehicle id="f.5" speed="8.944555" pos="28.660489" lane="e_0"/>
        <vehicle id="f.6" speed="2.098959" pos="7.198959" lane="e_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="f.0" speed="12.775889" pos="246.695032" lane="e_0"/>
        <vehicle id="f.1" speed="14.870713" pos="207.873415" lane="e_0"/>
        <vehicle id="f.2" speed="16.010428" pos="166.018706" lane="e_0"/>
        <vehicle id="f.3" speed="11.939706" pos="104.786293" lane="e_0"/>
        <vehicle id="f.4" speed="12.044865" pos="71.862671" lane="e_0"/>
        <vehicle id="f.5" speed="11.231222" pos="39.891711" lane="e_0"/>
        <vehicle id="f.6" speed="4.126760" pos="11.325719" lane="e_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="f.0" speed="12.283644" pos="258.978676" lane="e_0"/>
        <vehicle id="f.1" speed="14.732819" pos="222.606234" lane="e_0"/>
        <vehicle id="f.2" speed="15.344406" pos="181.363112" lane="e_0"/>
        <vehicle id="f.3" speed="11.596138" pos="116.382431" lane="e_0"/>
        <vehicle id="f.4" speed="11.851215" pos="83.713886" lane="e_0"/>
        <vehicle id="f.5" speed="13.786517" pos="53.678228" lane="e_0"/>
        <vehicle id="f.6" speed="6.501386" pos="17.827105" lane="e_0"/>
        <vehicle id="f.7" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="f.0" speed="11.989770" pos="270.968447" lane="e_0"/>
        <vehicle id="f.1" speed="14.383090" pos="236.989324" lane="e_0"/>
        <vehicle id="f.2" speed="15.800988" pos="197.164100" lane="e_0"/>
        <vehicle id="f.3" speed="12.002961" pos="128.385392" lane="e_0"/>
        <vehicle id="f.4" speed="12.073089" pos="95.786975" lane="e_0"/>
        <vehicle id="f.5" speed="13.952302" pos="67.630530" lane="e_0"/>
        <vehicle id="f.6" speed="8.696162" pos="26.523267" lane="e_0"/>
        <vehicle id="f.7" speed="2.047297" pos="7.147297" lane="e_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="f.0" speed="12.495799" pos="283.464245" lane="e_0"/>
        <vehicle id="f.1" speed="14.621145" pos="251.610469" lane="e_0"/>
        <vehicle id="f.2" speed="15.426679" pos="212.590779" lane="e_0"/>
        <vehicle id="f.3" speed="11.501858" pos="139.887249" lane="e_0"/>
        <vehicle id="f.4" speed="12.694057" pos="108.481032" lane="e_0"/>
        <vehicle id="f.5" speed="14.534699" pos="82.165228" lane="e_0"/>
        <vehicle id="f.6" speed="10.035702" pos="36.558969" lane="e_0"/>
        <vehicle id="f.7" speed="3.552327" pos="10.699625" lane="e_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="f.0" speed="12.164214" pos="295.628460" lane="e_0"/>
        <vehicle id="f.1" speed="14.306789" pos="265.917258" lane="e_0"/>
        <vehicle id="f.2" speed="14.916053" pos="227.506832" lane="e_0"/>
        <vehicle id="f.3" speed="11.726173" pos="151.613422" lane="e_0"/>
        <vehicle id="f.4" speed="11.771092" pos="120.252125" lane="e_0"/>
        <vehicle id="f.5" speed="13.221073" pos="95.386301" lane="e_0"/>
        <vehicle id="f.6" speed="11.858432" pos="48.417401" lane="e_0"/>
        <vehicle id="f.7" speed="5.206874" pos="15.906498" lane="e_0"/>
        <vehicle id="f.8" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="f.0" speed="11.973450" pos="307.601910" lane="e_0"/>
        <vehicle id="f.1" speed="14.466966" pos="280.384224" lane="e_0"/>
        <vehicle id="f.2" speed="16.022362" pos="243.529194" lane="e_0"/>
        <vehicle id="f.3" speed="11.498291" pos="163.111713" lane="e_0"/>
        <vehicle id="f.4" speed="12.679590" pos="132.931715" lane="e_0"/>
        <vehicle id="f.5" speed="12.924668" pos="108.310969" lane="e_0"/>
        <vehicle id="f.6" speed="14.243738" pos="62.661138" lane="e_0"/>
        <vehicle id="f.7" speed="6.557350" pos="22.463848" lane="e_0"/>
        <vehicle id="f.8" speed="2.177071" pos="7.277071" lane="e_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="f.0" speed="12.073993" pos="319.675903" lane="e_0"/>
        <vehicle id="f.1" speed="13.785616" pos="294.169840" lane="e_0"/>
        <vehicle id="f.2" speed="15.165886" pos="258.695080" lane="e_0"/>
        <vehicle id="f.3" speed="11.887114" pos="174.998827" lane="e_0"/>
        <vehicle id="f.4" speed="12.232768" pos="145.164483" lane="e_0"/>
        <vehicle id="f.5" speed="12.917373" pos="121.228342" lane="e_0"/>
        <vehicle id="f.6" speed="13.539756" pos="76.200895" lane="e_0"/>
        <vehicle id="f.7" speed="8.693571" pos="31.157419" lane="e_0"/>
        <vehicle id="f.8" speed="3.522239" pos="10.799309" lane="e_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="f.0" speed="12.806672" pos="332.482575" lane="e_0"/>
        <vehicle id="f.1" speed="13.124118" pos="307.293958" lane="e_0"/>
        <vehicle id="f.2" speed="15.431897" pos="274.126977" lane="e_0"/>
        <vehicle id="f.3" speed="11.881069" pos="186.879896" lane="e_0"/>
        <vehicle id="f.4" speed="12.751167" pos="157.915650" lane="e_0"/>
        <vehicle id="f.5" speed="13.215014" pos="134.443356" lane="e_0"/>
        <vehicle id="f.6" speed="13.259677" pos="89.460572" lane="e_0"/>
        <vehicle id="f.7" speed="11.078724" pos="42.236142" lane="e_0"/>
        <vehicle id="f.8" speed="6.025323" pos="16.824632" lane="e_0"/>
        <vehicle id="f.9" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="f.0" speed="13.151560" pos="345.634135" lane="e_0"/>
        <vehicle id="f.1" speed="12.917287" pos="320.211245" lane="e_0"/>
        <vehicle id="f.2" speed="15.586980" pos="289.713957" lane="e_0"/>
        <vehicle id="f.3" speed="11.235950" pos="198.115846" lane="e_0"/>
        <vehicle id="f.4" speed="12.421022" pos="170.336672" lane="e_0"/>
        <vehicle id="f.5" speed="13.485076" pos="147.928432" lane="e_0"/>
        <vehicle id="f.6" speed="13.920998" pos="103.381570" lane="e_0"/>
        <vehicle id="f.7" speed="13.671545" pos="55.907687" lane="e_0"/>
        <vehicle id="f.8" speed="8.607019" pos="25.431651" lane="e_0"/>
        <vehicle id="f.9" speed="1.539900" pos="6.639900" lane="e_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="f.0" speed="12.913392" pos="358.547527" lane="e_0"/>
        <vehicle id="f.1" speed="13.512338" pos="333.723583" lane="e_0"/>
        <vehicle id="f.2" speed="14.657971" pos="304.371928" lane="e_0"/>
        <vehicle id="f.3" speed="11.292159" pos="209.408005" lane="e_0"/>
        <vehicle id="f.4" speed="11.907140" pos="182.243811" lane="e_0"/>
        <vehicle id="f.5" speed="12.247110" pos="160.175542" lane="e_0"/>
        <vehicle id="f.6" speed="13.514785" pos="116.896355" lane="e_0"/>
        <vehicle id="f.7" speed="15.628611" pos="71.536298" lane="e_0"/>
        <vehicle id="f.8" speed="10.002828" pos="35.434479" lane="e_0"/>
        <vehicle id="f.9" speed="3.673895" pos="10.313795" lane="e_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="f.0" speed="12.325487" pos="370.873014" lane="e_0"/>
        <vehicle id="f.1" speed="14.011802" pos="347.735385" lane="e_0"/>
        <vehicle id="f.10" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="14.407469" pos="318.779398" lane="e_0"/>
        <vehicle id="f.3" speed="11.117834" pos="220.525838" lane="e_0"/>
        <vehicle id="f.4" speed="11.829318" pos="194.073129" lane="e_0"/>
        <vehicle id="f.5" speed="11.983562" pos="172.159104" lane="e_0"/>
        <vehicle id="f.6" speed="13.718247" pos="130.614602" lane="e_0"/>
        <vehicle id="f.7" speed="15.294702" pos="86.831000" lane="e_0"/>
        <vehicle id="f.8" speed="12.133892" pos="47.568371" lane="e_0"/>
        <vehicle id="f.9" speed="6.191269" pos="16.505064" lane="e_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="f.0" speed="12.689823" pos="383.562837" lane="e_0"/>
        <vehicle id="f.1" speed="13.024924" pos="360.760309" lane="e_0"/>
        <vehicle id="f.10" speed="1.870384" pos="6.970384" lane="e_0"/>
        <vehicle id="f.2" speed="15.003105" pos="333.782502" lane="e_0"/>
        <vehicle id="f.3" speed="11.817130" pos="232.342968" lane="e_0"/>
        <vehicle id="f.4" speed="12.068669" pos="206.141798" lane="e_0"/>
        <vehicle id="f.5" speed="11.742066" pos="183.901170" lane="e_0"/>
        <vehicle id="f.6" speed="13.533846" pos="144.148448" lane="e_0"/>
        <vehicle id="f.7" speed="14.896044" pos="101.727044" lane="e_0"/>
        <vehicle id="f.8" speed="11.900787" pos="59.469158" lane="e_0"/>
        <vehicle id="f.9" speed="7.637892" pos="24.142956" lane="e_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="f.0" speed="12.558008" pos="396.120845" lane="e_0"/>
        <vehicle id="f.1" speed="13.047489" pos="373.807798" lane="e_0"/>
        <vehicle id="f.10" speed="3.468126" pos="10.438510" lane="e_0"/>
        <vehicle id="f.2" speed="14.601191" pos="348.383693" lane="e_0"/>
        <vehicle id="f.3" speed="10.976642" pos="243.319610" lane="e_0"/>
        <vehicle id="f.4" speed="12.007150" pos="218.148948" lane="e_0"/>
        <vehicle id="f.5" speed="11.855401" pos="195.756570" lane="e_0"/>
        <vehicle id="f.6" speed="13.313512" pos="157.461960" lane="e_0"/>
        <vehicle id="f.7" speed="14.786621" pos="116.513664" lane="e_0"/>
        <vehicle id="f.8" speed="11.528265" pos="70.997422" lane="e_0"/>
        <vehicle id="f.9" speed="9.931112" pos="34.074068" lane="e_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="f.0" speed="12.838998" pos="408.959843" lane="e_0"/>
        <vehicle id="f.1" speed="12.667420" pos="386.475218" lane="e_0"/>
        <vehicle id="f.10" speed="5.805891" pos="16.244401" lane="e_0"/>
        <vehicle id="f.11" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="14.326957" pos="362.710650" lane="e_0"/>
        <vehicle id="f.3" speed="11.560315" pos="254.879925" lane="e_0"/>
        <vehicle id="f.4" speed="12.010506" pos="230.159454" lane="e_0"/>
        <vehicle id="f.5" speed="12.412756" pos="208.169326" lane="e_0"/>
        <vehicle id="f.6" speed="14.158375" pos="171.620335" lane="e_0"/>
        <vehicle id="f.7" speed="15.691824" pos="132.205489" lane="e_0"/>
        <vehicle id="f.8" speed="11.686788" pos="82.684210" lane="e_0"/>
        <vehicle id="f.9" speed="11.595402" pos="45.669470" lane="e_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="f.0" speed="13.131029" pos="422.090872" lane="e_0"/>
        <vehicle id="f.1" speed="12.375913" pos="398.851130" lane="e_0"/>
        <vehicle id="f.10" speed="8.081811" pos="24.326212" lane="e_0"/>
        <vehicle id="f.11" speed="1.814257" pos="6.914257" lane="e_0"/>
        <vehicle id="f.2" speed="12.947268" pos="375.657918" lane="e_0"/>
        <vehicle id="f.3" speed="11.621887" pos="266.501812" lane="e_0"/>
        <vehicle id="f.4" speed="12.525705" pos="242.685159" lane="e_0"/>
        <vehicle id="f.5" speed="12.104455" pos="220.273781" lane="e_0"/>
        <vehicle id="f.6" speed="13.641391" pos="185.261726" lane="e_0"/>
        <vehicle id="f.7" speed="14.820698" pos="147.026187" lane="e_0"/>
        <vehicle id="f.8" speed="11.078089" pos="93.762298" lane="e_0"/>
        <vehicle id="f.9" speed="11.554530" pos="57.224000" lane="e_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="f.0" speed="12.638389" pos="434.729261" lane="e_0"/>
        <vehicle id="f.1" speed="13.173407" pos="412.024537" lane="e_0"/>
        <vehicle id="f.10" speed="10.472224" pos="34.798436" lane="e_0"/>
        <vehicle id="f.11" speed="3.269649" pos="10.183907" lane="e_0"/>
        <vehicle id="f.2" speed="12.499129" pos="388.157048" lane="e_0"/>
        <vehicle id="f.3" speed="11.975888" pos="278.477700" lane="e_0"/>
        <vehicle id="f.4" speed="12.636930" pos="255.322090" lane="e_0"/>
        <vehicle id="f.5" speed="12.094887" pos="232.368668" lane="e_0"/>
        <vehicle id="f.6" speed="14.202459" pos="199.464186" lane="e_0"/>
        <vehicle id="f.7" speed="14.946344" pos="161.972531" lane="e_0"/>
        <vehicle id="f.8" speed="11.881248" pos="105.643546" lane="e_0"/>
        <vehicle id="f.9" speed="10.832441" pos="68.056441" lane="e_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="f.0" speed="11.963280" pos="446.692541" lane="e_0"/>
        <vehicle id="f.1" speed="12.681841" pos="424.706377" lane="e_0"/>
        <vehicle id="f.10" speed="12.829683" pos="47.628119" lane="e_0"/>
        <vehicle id="f.11" speed="5.328186" pos="15.512093" lane="e_0"/>
        <vehicle id="f.12" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="13.002769" pos="401.159817" lane="e_0"/>
        <vehicle id="f.3" speed="11.855544" pos="290.333245" lane="e_0"/>
        <vehicle id="f.4" speed="12.110943" pos="267.433033" lane="e_0"/>
        <vehicle id="f.5" speed="13.419428" pos="245.788096" lane="e_0"/>
        <vehicle id="f.6" speed="13.169634" pos="212.633820" lane="e_0"/>
        <vehicle id="f.7" speed="15.131374" pos="177.103905" lane="e_0"/>
        <vehicle id="f.8" speed="11.213151" pos="116.856698" lane="e_0"/>
        <vehicle id="f.9" speed="11.451688" pos="79.508129" lane="e_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="f.0" speed="12.011560" pos="458.704102" lane="e_0"/>
        <vehicle id="f.1" speed="11.655644" pos="436.362021" lane="e_0"/>
        <vehicle id="f.10" speed="13.762212" pos="61.390330" lane="e_0"/>
        <vehicle id="f.11" speed="7.574414" pos="23.086507" lane="e_0"/>
        <vehicle id="f.12" speed="2.303684" pos="7.403684" lane="e_0"/>
        <vehicle id="f.2" speed="13.026166" pos="414.185982" lane="e_0"/>
        <vehicle id="f.3" speed="11.818219" pos="302.151464" lane="e_0"/>
        <vehicle id="f.4" speed="11.884696" pos="279.317729" lane="e_0"/>
        <vehicle id="f.5" speed="12.629893" pos="258.417989" lane="e_0"/>
        <vehicle id="f.6" speed="13.137614" pos="225.771434" lane="e_0"/>
        <vehicle id="f.7" speed="15.261682" pos="192.365586" lane="e_0"/>
        <vehicle id="f.8" speed="11.844520" pos="128.701218" lane="e_0"/>
        <vehicle id="f.9" speed="10.556784" pos="90.064913" lane="e_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="f.0" speed="12.329890" pos="471.033991" lane="e_0"/>
        <vehicle id="f.1" speed="12.399494" pos="448.761515" lane="e_0"/>
        <vehicle id="f.10" speed="13.210963" pos="74.601293" lane="e_0"/>
        <vehicle id="f.11" speed="9.631780" pos="32.718287" lane="e_0"/>
        <vehicle id="f.12" speed="4.273405" pos="11.677090" lane="e_0"/>
        <vehicle id="f.2" speed="12.661432" pos="426.847415" lane="e_0"/>
        <vehicle id="f.3" speed="11.176449" pos="313.327913" lane="e_0"/>
        <vehicle id="f.4" speed="12.476028" pos="291.793757" lane="e_0"/>
        <vehicle id="f.5" speed="11.270427" pos="269.688417" lane="e_0"/>
        <vehicle id="f.6" speed="13.906317" pos="239.677752" lane="e_0"/>
        <vehicle id="f.7" speed="15.715831" pos="208.081418" lane="e_0"/>
        <vehicle id="f.8" speed="12.043872" pos="140.745091" lane="e_0"/>
        <vehicle id="f.9" speed="11.071690" pos="101.136603" lane="e_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="f.0" speed="12.883147" pos="483.917138" lane="e_0"/>
        <vehicle id="f.1" speed="12.243585" pos="461.005100" lane="e_0"/>
        <vehicle id="f.10" speed="12.994994" pos="87.596287" lane="e_0"/>
        <vehicle id="f.11" speed="11.506247" pos="44.224535" lane="e_0"/>
        <vehicle id="f.12" speed="5.959481" pos="17.636570" lane="e_0"/>
        <vehicle id="f.13" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="12.914871" pos="439.762285" lane="e_0"/>
        <vehicle id="f.3" speed="11.889632" pos="325.217545" lane="e_0"/>
        <vehicle id="f.4" speed="11.689785" pos="303.483542" lane="e_0"/>
        <vehicle id="f.5" speed="12.868103" pos="282.556519" lane="e_0"/>
        <vehicle id="f.6" speed="13.076750" pos="252.754502" lane="e_0"/>
        <vehicle id="f.7" speed="15.506091" pos="223.587508" lane="e_0"/>
        <vehicle id="f.8" speed="11.837761" pos="152.582852" lane="e_0"/>
        <vehicle id="f.9" speed="11.451268" pos="112.587870" lane="e_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="f.0" speed="12.646900" pos="496.564038" lane="e_0"/>
        <vehicle id="f.1" speed="13.196615" pos="474.201714" lane="e_0"/>
        <vehicle id="f.10" speed="12.538421" pos="100.134708" lane="e_0"/>
        <vehicle id="f.11" speed="13.423852" pos="57.648387" lane="e_0"/>
        <vehicle id="f.12" speed="8.366968" pos="26.003538" lane="e_0"/>
        <vehicle id="f.13" speed="2.229707" pos="7.329707" lane="e_0"/>
        <vehicle id="f.2" speed="12.658635" pos="452.420920" lane="e_0"/>
        <vehicle id="f.3" speed="10.976551" pos="336.194096" lane="e_0"/>
        <vehicle id="f.4" speed="12.340666" pos="315.824208" lane="e_0"/>
        <vehicle id="f.5" speed="11.017349" pos="293.573869" lane="e_0"/>
        <vehicle id="f.6" speed="13.981594" pos="266.736096" lane="e_0"/>
        <vehicle id="f.7" speed="15.002557" pos="238.590065" lane="e_0"/>
        <vehicle id="f.8" speed="11.352729" pos="163.935581" lane="e_0"/>
        <vehicle id="f.9" speed="11.089238" pos="123.677108" lane="e_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="f.1" speed="13.337088" pos="487.538803" lane="e_0"/>
        <vehicle id="f.10" speed="12.291366" pos="112.426074" lane="e_0"/>
        <vehicle id="f.11" speed="12.634248" pos="70.282635" lane="e_0"/>
        <vehicle id="f.12" speed="10.142311" pos="36.145849" lane="e_0"/>
        <vehicle id="f.13" speed="4.518277" pos="11.847984" lane="e_0"/>
        <vehicle id="f.2" speed="13.196440" pos="465.617361" lane="e_0"/>
        <vehicle id="f.3" speed="11.447434" pos="347.641531" lane="e_0"/>
        <vehicle id="f.4" speed="10.337731" pos="326.161939" lane="e_0"/>
        <vehicle id="f.5" speed="12.490074" pos="306.063943" lane="e_0"/>
        <vehicle id="f.6" speed="13.183520" pos="279.919616" lane="e_0"/>
        <vehicle id="f.7" speed="15.580531" pos="254.170596" lane="e_0"/>
        <vehicle id="f.8" speed="12.214959" pos="176.150540" lane="e_0"/>
        <vehicle id="f.9" speed="11.373421" pos="135.050529" lane="e_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="f.10" speed="11.749656" pos="124.175730" lane="e_0"/>
        <vehicle id="f.11" speed="13.709885" pos="83.992520" lane="e_0"/>
        <vehicle id="f.12" speed="10.331634" pos="46.477482" lane="e_0"/>
        <vehicle id="f.13" speed="6.637726" pos="18.485710" lane="e_0"/>
        <vehicle id="f.14" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.2" speed="13.460291" pos="479.077652" lane="e_0"/>
        <vehicle id="f.3" speed="11.549653" pos="359.191184" lane="e_0"/>
        <vehicle id="f.4" speed="11.654865" pos="337.816804" lane="e_0"/>
        <vehicle id="f.5" speed="10.508701" pos="316.572644" lane="e_0"/>
        <vehicle id="f.6" speed="12.999523" pos="292.919139" lane="e_0"/>
        <vehicle id="f.7" speed="13.810004" pos="267.980600" lane="e_0"/>
        <vehicle id="f.8" speed="11.943253" pos="188.093793" lane="e_0"/>
        <vehicle id="f.9" speed="10.965155" pos="146.015684" lane="e_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="f.10" speed="11.266166" pos="135.441896" lane="e_0"/>
        <vehicle id="f.11" speed="13.296522" pos="97.289042" lane="e_0"/>
        <vehicle id="f.12" speed="10.625232" pos="57.102714" lane="e_0"/>
        <vehicle id="f.13" speed="8.176365" pos="26.662075" lane="e_0"/>
        <vehicle id="f.14" speed="2.482623" pos="7.582623" lane="e_0"/>
        <vehicle id="f.2" speed="15.751362" pos="494.829014" lane="e_0"/>
        <vehicle id="f.3" speed="11.925060" pos="371.116244" lane="e_0"/>
        <vehicle id="f.4" speed="11.377547" pos="349.194351" lane="e_0"/>
        <vehicle id="f.5" speed="11.306882" pos="327.879525" lane="e_0"/>
        <vehicle id="f.6" speed="11.911851" pos="304.830990" lane="e_0"/>
        <vehicle id="f.7" speed="13.622756" pos="281.603355" lane="e_0"/>
        <vehicle id="f.8" speed="11.435927" pos="199.529721" lane="e_0"/>
        <vehicle id="f.9" speed="10.457211" pos="156.472895" lane="e_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="f.10" speed="10.365607" pos="145.807503" lane="e_0"/>
        <vehicle id="f.11" speed="13.046833" pos="110.335875" lane="e_0"/>
        <vehicle id="f.12" speed="10.897992" pos="68.000707" lane="e_0"/>
        <vehicle id="f.13" speed="9.895531" pos="36.557606" lane="e_0"/>
        <vehicle id="f.14" speed="4.796310" pos="12.378933" lane="e_0"/>
        <vehicle id="f.3" speed="11.153975" pos="382.270218" lane="e_0"/>
        <vehicle id="f.4" speed="12.561071" pos="361.755422" lane="e_0"/>
        <vehicle id="f.5" speed="11.772626" pos="339.652151" lane="e_0"/>
        <vehicle id="f.6" speed="12.059774" pos="316.890764" lane="e_0"/>
        <vehicle id="f.7" speed="12.940972" pos="294.544327" lane="e_0"/>
        <vehicle id="f.8" speed="11.353368" pos="210.883089" lane="e_0"/>
        <vehicle id="f.9" speed="11.682653" pos="168.155548" lane="e_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="f.10" speed="12.612421" pos="158.419924" lane="e_0"/>
        <vehicle id="f.11" speed="13.588318" pos="123.924193" lane="e_0"/>
        <vehicle id="f.12" speed="10.099059" pos="78.099765" lane="e_0"/>
        <vehicle id="f.13" speed="11.597312" pos="48.154918" lane="e_0"/>
        <vehicle id="f.14" speed="6.879466" pos="19.258400" lane="e_0"/>
        <vehicle id="f.15" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.3" speed="12.218304" pos="394.488522" lane="e_0"/>
        <vehicle id="f.4" speed="10.849421" pos="372.604843" lane="e_0"/>
        <vehicle id="f.5" speed="12.575750" pos="352.227902" lane="e_0"/>
        <vehicle id="f.6" speed="11.882862" pos="328.773626" lane="e_0"/>
        <vehicle id="f.7" speed="12.693884" pos="307.238211" lane="e_0"/>
        <vehicle id="f.8" speed="11.804659" pos="222.687748" lane="e_0"/>
        <vehicle id="f.9" speed="10.896936" pos="179.052485" lane="e_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="f.10" speed="10.686030" pos="169.105954" lane="e_0"/>
        <vehicle id="f.11" speed="13.667478" pos="137.591671" lane="e_0"/>
        <vehicle id="f.12" speed="11.049946" pos="89.149711" lane="e_0"/>
        <vehicle id="f.13" speed="12.833390" pos="60.988308" lane="e_0"/>
        <vehicle id="f.14" speed="8.775584" pos="28.033984" lane="e_0"/>
        <vehicle id="f.15" speed="1.459459" pos="6.559459" lane="e_0"/>
        <vehicle id="f.3" speed="11.737112" pos="406.225634" lane="e_0"/>
        <vehicle id="f.4" speed="12.261291" pos="384.866135" lane="e_0"/>
        <vehicle id="f.5" speed="10.307179" pos="362.535080" lane="e_0"/>
        <vehicle id="f.6" speed="12.562171" pos="341.335797" lane="e_0"/>
        <vehicle id="f.7" speed="12.421269" pos="319.659480" lane="e_0"/>
        <vehicle id="f.8" speed="11.379528" pos="234.067276" lane="e_0"/>
        <vehicle id="f.9" speed="11.292275" pos="190.344759" lane="e_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="f.10" speed="11.385690" pos="180.491645" lane="e_0"/>
        <vehicle id="f.11" speed="13.143367" pos="150.735039" lane="e_0"/>
        <vehicle id="f.12" speed="10.633193" pos="99.782905" lane="e_0"/>
        <vehicle id="f.13" speed="13.725996" pos="74.714303" lane="e_0"/>
        <vehicle id="f.14" speed="11.061176" pos="39.095159" lane="e_0"/>
        <vehicle id="f.15" speed="2.764329" pos="9.323788" lane="e_0"/>
        <vehicle id="f.3" speed="11.335348" pos="417.560983" lane="e_0"/>
        <vehicle id="f.4" speed="12.108917" pos="396.975052" lane="e_0"/>
        <vehicle id="f.5" speed="12.610064" pos="375.145144" lane="e_0"/>
        <vehicle id="f.6" speed="10.579568" pos="351.915365" lane="e_0"/>
        <vehicle id="f.7" speed="12.872445" pos="332.531925" lane="e_0"/>
        <vehicle id="f.8" speed="11.195536" pos="245.262812" lane="e_0"/>
        <vehicle id="f.9" speed="10.458842" pos="200.803601" lane="e_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="f.10" speed="10.997561" pos="191.489206" lane="e_0"/>
        <vehicle id="f.11" speed="13.374255" pos="164.109294" lane="e_0"/>
        <vehicle id="f.12" speed="10.959206" pos="110.742111" lane="e_0"/>
        <vehicle id="f.13" speed="12.490690" pos="87.204994" lane="e_0"/>
        <vehicle id="f.14" speed="12.087797" pos="51.182956" lane="e_0"/>
        <vehicle id="f.15" speed="4.420587" pos="13.744375" lane="e_0"/>
        <vehicle id="f.16" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.3" speed="12.118834" pos="429.679817" lane="e_0"/>
        <vehicle id="f.4" speed="10.663497" pos="407.638549" lane="e_0"/>
        <vehicle id="f.5" speed="11.682533" pos="386.827678" lane="e_0"/>
        <vehicle id="f.6" speed="12.453786" pos="364.369151" lane="e_0"/>
        <vehicle id="f.7" speed="9.843315" pos="342.375240" lane="e_0"/>
        <vehicle id="f.8" speed="11.110498" pos="256.373310" lane="e_0"/>
        <vehicle id="f.9" speed="10.912629" pos="211.716231" lane="e_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="f.10" speed="10.682453" pos="202.171659" lane="e_0"/>
        <vehicle id="f.11" speed="12.708787" pos="176.818081" lane="e_0"/>
        <vehicle id="f.12" speed="11.212357" pos="121.954468" lane="e_0"/>
        <vehicle id="f.13" speed="11.435184" pos="98.640178" lane="e_0"/>
        <vehicle id="f.14" speed="12.788145" pos="63.971101" lane="e_0"/>
        <vehicle id="f.15" speed="5.999644" pos="19.744018" lane="e_0"/>
        <vehicle id="f.16" speed="0.629683" pos="5.729683" lane="e_0"/>
        <vehicle id="f.3" speed="11.139209" pos="440.819026" lane="e_0"/>
        <vehicle id="f.4" speed="11.759736" pos="419.398285" lane="e_0"/>
        <vehicle id="f.5" speed="10.432400" pos="397.260078" lane="e_0"/>
        <vehicle id="f.6" speed="11.620986" pos="375.990136" lane="e_0"/>
        <vehicle id="f.7" speed="11.917454" pos="354.292694" lane="e_0"/>
        <vehicle id="f.8" speed="11.244087" pos="267.617397" lane="e_0"/>
        <vehicle id="f.9" speed="10.581560" pos="222.297790" lane="e_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="f.10" speed="10.400198" pos="212.571857" lane="e_0"/>
        <vehicle id="f.11" speed="11.806732" pos="188.624813" lane="e_0"/>
        <vehicle id="f.12" speed="11.315159" pos="133.269627" lane="e_0"/>
        <vehicle id="f.13" speed="12.376904" pos="111.017082" lane="e_0"/>
        <vehicle id="f.14" speed="12.789212" pos="76.760313" lane="e_0"/>
        <vehicle id="f.15" speed="8.202671" pos="27.946689" lane="e_0"/>
        <vehicle id="f.16" speed="2.516329" pos="8.246011" lane="e_0"/>
        <vehicle id="f.3" speed="11.370183" pos="452.189209" lane="e_0"/>
        <vehicle id="f.4" speed="11.277695" pos="430.675980" lane="e_0"/>
        <vehicle id="f.5" speed="11.964000" pos="409.224078" lane="e_0"/>
        <vehicle id="f.6" speed="11.532625" pos="387.522761" lane="e_0"/>
        <vehicle id="f.7" speed="11.995504" pos="366.288198" lane="e_0"/>
        <vehicle id="f.8" speed="12.126012" pos="279.743409" lane="e_0"/>
        <vehicle id="f.9" speed="10.513488" pos="232.811278" lane="e_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="f.10" speed="10.329299" pos="222.901156" lane="e_0"/>
        <vehicle id="f.11" speed="12.391982" pos="201.016795" lane="e_0"/>
        <vehicle id="f.12" speed="11.013315" pos="144.282942" lane="e_0"/>
        <vehicle id="f.13" speed="11.818559" pos="122.835641" lane="e_0"/>
        <vehicle id="f.14" speed="12.575242" pos="89.335555" lane="e_0"/>
        <vehicle id="f.15" speed="10.570201" pos="38.516890" lane="e_0"/>
        <vehicle id="f.16" speed="4.145890" pos="12.391901" lane="e_0"/>
        <vehicle id="f.3" speed="11.608570" pos="463.797779" lane="e_0"/>
        <vehicle id="f.4" speed="11.351402" pos="442.027381" lane="e_0"/>
        <vehicle id="f.5" speed="11.585812" pos="420.809890" lane="e_0"/>
        <vehicle id="f.6" speed="11.861889" pos="399.384650" lane="e_0"/>
        <vehicle id="f.7" speed="10.973476" pos="377.261674" lane="e_0"/>
        <vehicle id="f.8" speed="11.966375" pos="291.709784" lane="e_0"/>
        <vehicle id="f.9" speed="11.506958" pos="244.318236" lane="e_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="f.10" speed="11.571198" pos="234.472354" lane="e_0"/>
        <vehicle id="f.11" speed="10.975351" pos="211.992146" lane="e_0"/>
        <vehicle id="f.12" speed="11.199962" pos="155.482904" lane="e_0"/>
        <vehicle id="f.13" speed="11.329519" pos="134.165160" lane="e_0"/>
        <vehicle id="f.14" speed="12.520231" pos="101.855786" lane="e_0"/>
        <vehicle id="f.15" speed="12.342969" pos="50.859859" lane="e_0"/>
        <vehicle id="f.16" speed="6.401127" pos="18.793028" lane="e_0"/>
        <vehicle id="f.17" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.3" speed="11.763459" pos="475.561238" lane="e_0"/>
        <vehicle id="f.4" speed="11.650990" pos="453.678371" lane="e_0"/>
        <vehicle id="f.5" speed="11.172343" pos="431.982233" lane="e_0"/>
        <vehicle id="f.6" speed="11.261298" pos="410.645948" lane="e_0"/>
        <vehicle id="f.7" speed="11.844696" pos="389.106370" lane="e_0"/>
        <vehicle id="f.8" speed="11.403028" pos="303.112812" lane="e_0"/>
        <vehicle id="f.9" speed="11.335182" pos="255.653418" lane="e_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="f.10" speed="10.957149" pos="245.429503" lane="e_0"/>
        <vehicle id="f.11" speed="11.529273" pos="223.521418" lane="e_0"/>
        <vehicle id="f.12" speed="10.501259" pos="165.984163" lane="e_0"/>
        <vehicle id="f.13" speed="11.507510" pos="145.672670" lane="e_0"/>
        <vehicle id="f.14" speed="11.965007" pos="113.820794" lane="e_0"/>
        <vehicle id="f.15" speed="13.304332" pos="64.164191" lane="e_0"/>
        <vehicle id="f.16" speed="8.347698" pos="27.140726" lane="e_0"/>
        <vehicle id="f.17" speed="1.761366" pos="6.861366" lane="e_0"/>
        <vehicle id="f.3" speed="11.914268" pos="487.475505" lane="e_0"/>
        <vehicle id="f.4" speed="12.319075" pos="465.997446" lane="e_0"/>
        <vehicle id="f.5" speed="11.732207" pos="443.714440" lane="e_0"/>
        <vehicle id="f.6" speed="10.795077" pos="421.441025" lane="e_0"/>
        <vehicle id="f.7" speed="10.914497" pos="400.020868" lane="e_0"/>
        <vehicle id="f.8" speed="11.746898" pos="314.859710" lane="e_0"/>
        <vehicle id="f.9" speed="11.102896" pos="266.756314" lane="e_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="f.10" speed="11.361583" pos="256.791086" lane="e_0"/>
        <vehicle id="f.11" speed="11.742123" pos="235.263542" lane="e_0"/>
        <vehicle id="f.12" speed="10.578134" pos="176.562296" lane="e_0"/>
        <vehicle id="f.13" speed="11.239393" pos="156.912062" lane="e_0"/>
        <vehicle id="f.14" speed="11.999142" pos="125.819935" lane="e_0"/>
        <vehicle id="f.15" speed="12.920320" pos="77.084511" lane="e_0"/>
        <vehicle id="f.16" speed="10.891014" pos="38.031740" lane="e_0"/>
        <vehicle id="f.17" speed="4.131122" pos="10.992487" lane="e_0"/>
        <vehicle id="f.3" speed="11.489893" pos="498.965398" lane="e_0"/>
        <vehicle id="f.4" speed="11.732264" pos="477.729709" lane="e_0"/>
        <vehicle id="f.5" speed="12.499779" pos="456.214219" lane="e_0"/>
        <vehicle id="f.6" speed="11.622192" pos="433.063217" lane="e_0"/>
        <vehicle id="f.7" speed="11.582621" pos="411.603488" lane="e_0"/>
        <vehicle id="f.8" speed="11.958684" pos="326.818394" lane="e_0"/>
        <vehicle id="f.9" speed="10.796473" pos="277.552788" lane="e_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="f.10" speed="11.136676" pos="267.927762" lane="e_0"/>
        <vehicle id="f.11" speed="11.277869" pos="246.541411" lane="e_0"/>
        <vehicle id="f.12" speed="11.301645" pos="187.863942" lane="e_0"/>
        <vehicle id="f.13" speed="9.862840" pos="166.774903" lane="e_0"/>
        <vehicle id="f.14" speed="11.791448" pos="137.611383" lane="e_0"/>
        <vehicle id="f.15" speed="13.329459" pos="90.413970" lane="e_0"/>
        <vehicle id="f.16" speed="12.934374" pos="50.966114" lane="e_0"/>
        <vehicle id="f.17" speed="6.012527" pos="17.005015" lane="e_0"/>
        <vehicle id="f.18" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.4" speed="11.015562" pos="488.745271" lane="e_0"/>
        <vehicle id="f.5" speed="11.882078" pos="468.096297" lane="e_0"/>
        <vehicle id="f.6" speed="12.297283" pos="445.360500" lane="e_0"/>
        <vehicle id="f.7" speed="12.037609" pos="423.641098" lane="e_0"/>
        <vehicle id="f.8" speed="11.068601" pos="337.886996" lane="e_0"/>
        <vehicle id="f.9" speed="10.587119" pos="288.139906" lane="e_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="f.10" speed="10.912344" pos="278.840106" lane="e_0"/>
        <vehicle id="f.11" speed="11.655495" pos="258.196906" lane="e_0"/>
        <vehicle id="f.12" speed="10.821112" pos="198.685054" lane="e_0"/>
        <vehicle id="f.13" speed="11.815592" pos="178.590495" lane="e_0"/>
        <vehicle id="f.14" speed="11.891784" pos="149.503168" lane="e_0"/>
        <vehicle id="f.15" speed="13.410417" pos="103.824387" lane="e_0"/>
        <vehicle id="f.16" speed="15.122376" pos="66.088489" lane="e_0"/>
        <vehicle id="f.17" speed="7.981663" pos="24.986678" lane="e_0"/>
        <vehicle id="f.18" speed="2.379659" pos="7.479659" lane="e_0"/>
        <vehicle id="f.5" speed="10.982386" pos="479.078683" lane="e_0"/>
        <vehicle id="f.6" speed="11.746945" pos="457.107445" lane="e_0"/>
        <vehicle id="f.7" speed="11.663225" pos="435.304322" lane="e_0"/>
        <vehicle id="f.8" speed="11.149013" pos="349.036008" lane="e_0"/>
        <vehicle id="f.9" speed="11.637711" pos="299.777617" lane="e_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="f.10" speed="11.332472" pos="290.172578" lane="e_0"/>
        <vehicle id="f.11" speed="10.446607" pos="268.643513" lane="e_0"/>
        <vehicle id="f.12" speed="10.580659" pos="209.265713" lane="e_0"/>
        <vehicle id="f.13" speed="11.320387" pos="189.910881" lane="e_0"/>
        <vehicle id="f.14" speed="12.871933" pos="162.375100" lane="e_0"/>
        <vehicle id="f.15" speed="13.487840" pos="117.312226" lane="e_0"/>
        <vehicle id="f.16" speed="14.871189" pos="80.959678" lane="e_0"/>
        <vehicle id="f.17" speed="9.709177" pos="34.695855" lane="e_0"/>
        <vehicle id="f.18" speed="3.692589" pos="11.172249" lane="e_0"/>
        <vehicle id="f.5" speed="13.097893" pos="492.176576" lane="e_0"/>
        <vehicle id="f.6" speed="11.421162" pos="468.528606" lane="e_0"/>
        <vehicle id="f.7" speed="12.085572" pos="447.389894" lane="e_0"/>
        <vehicle id="f.8" speed="11.040924" pos="360.076932" lane="e_0"/>
        <vehicle id="f.9" speed="10.638184" pos="310.415801" lane="e_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="f.10" speed="10.198945" pos="300.371523" lane="e_0"/>
        <vehicle id="f.11" speed="11.811687" pos="280.455200" lane="e_0"/>
        <vehicle id="f.12" speed="10.358740" pos="219.624453" lane="e_0"/>
        <vehicle id="f.13" speed="9.901779" pos="199.812661" lane="e_0"/>
        <vehicle id="f.14" speed="12.092142" pos="174.467242" lane="e_0"/>
        <vehicle id="f.15" speed="13.581826" pos="130.894053" lane="e_0"/>
        <vehicle id="f.16" speed="14.757469" pos="95.717147" lane="e_0"/>
        <vehicle id="f.17" speed="11.255779" pos="45.951634" lane="e_0"/>
        <vehicle id="f.18" speed="5.825251" pos="16.997500" lane="e_0"/>
        <vehicle id="f.19" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.6" speed="13.778580" pos="482.307186" lane="e_0"/>
        <vehicle id="f.7" speed="11.829599" pos="459.219493" lane="e_0"/>
        <vehicle id="f.8" speed="11.584096" pos="371.661028" lane="e_0"/>
        <vehicle id="f.9" speed="11.351783" pos="321.767584" lane="e_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="f.10" speed="11.653827" pos="312.025351" lane="e_0"/>
        <vehicle id="f.11" speed="9.884590" pos="290.339791" lane="e_0"/>
        <vehicle id="f.12" speed="10.988670" pos="230.613123" lane="e_0"/>
        <vehicle id="f.13" speed="9.882230" pos="209.694891" lane="e_0"/>
        <vehicle id="f.14" speed="11.754358" pos="186.221600" lane="e_0"/>
        <vehicle id="f.15" speed="12.572221" pos="143.466274" lane="e_0"/>
        <vehicle id="f.16" speed="15.564626" pos="111.281772" lane="e_0"/>
        <vehicle id="f.17" speed="11.512618" pos="57.464252" lane="e_0"/>
        <vehicle id="f.18" speed="8.418511" pos="25.416010" lane="e_0"/>
        <vehicle id="f.19" speed="1.948029" pos="7.048029" lane="e_0"/>
        <vehicle id="f.6" speed="13.583867" pos="495.891053" lane="e_0"/>
        <vehicle id="f.7" speed="13.848939" pos="473.068432" lane="e_0"/>
        <vehicle id="f.8" speed="11.872462" pos="383.533490" lane="e_0"/>
        <vehicle id="f.9" speed="10.683491" pos="332.451076" lane="e_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="f.10" speed="11.338346" pos="323.363697" lane="e_0"/>
        <vehicle id="f.11" speed="11.572033" pos="301.911824" lane="e_0"/>
        <vehicle id="f.12" speed="10.805920" pos="241.419043" lane="e_0"/>
        <vehicle id="f.13" speed="10.763660" pos="220.458551" lane="e_0"/>
        <vehicle id="f.14" speed="11.846251" pos="198.067851" lane="e_0"/>
        <vehicle id="f.15" speed="12.602427" pos="156.068701" lane="e_0"/>
        <vehicle id="f.16" speed="14.518096" pos="125.799868" lane="e_0"/>
        <vehicle id="f.17" speed="11.737969" pos="69.202221" lane="e_0"/>
        <vehicle id="f.18" speed="10.982609" pos="36.398619" lane="e_0"/>
        <vehicle id="f.19" speed="4.059771" pos="11.107800" lane="e_0"/>
        <vehicle id="f.7" speed="12.980522" pos="486.048954" lane="e_0"/>
        <vehicle id="f.8" speed="12.005369" pos="395.538859" lane="e_0"/>
        <vehicle id="f.9" speed="10.890708" pos="343.341784" lane="e_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="f.10" speed="10.667737" pos="334.031434" lane="e_0"/>
        <vehicle id="f.11" speed="11.335554" pos="313.247379" lane="e_0"/>
        <vehicle id="f.12" speed="11.275014" pos="252.694057" lane="e_0"/>
        <vehicle id="f.13" speed="11.263846" pos="231.722396" lane="e_0"/>
        <vehicle id="f.14" speed="11.533729" pos="209.601580" lane="e_0"/>
        <vehicle id="f.15" speed="13.557880" pos="169.626581" lane="e_0"/>
        <vehicle id="f.16" speed="14.662734" pos="140.462602" lane="e_0"/>
        <vehicle id="f.17" speed="10.900970" pos="80.103191" lane="e_0"/>
        <vehicle id="f.18" speed="13.210105" pos="49.608724" lane="e_0"/>
        <vehicle id="f.19" speed="5.569157" pos="16.676957" lane="e_0"/>
        <vehicle id="f.20" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.8" speed="12.135748" pos="407.674608" lane="e_0"/>
        <vehicle id="f.9" speed="11.165645" pos="354.507428" lane="e_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="f.10" speed="11.729111" pos="345.760545" lane="e_0"/>
        <vehicle id="f.11" speed="11.214183" pos="324.461561" lane="e_0"/>
        <vehicle id="f.12" speed="11.273186" pos="263.967243" lane="e_0"/>
        <vehicle id="f.13" speed="11.956411" pos="243.678807" lane="e_0"/>
        <vehicle id="f.14" speed="11.313122" pos="220.914702" lane="e_0"/>
        <vehicle id="f.15" speed="13.365189" pos="182.991770" lane="e_0"/>
        <vehicle id="f.16" speed="15.115907" pos="155.578509" lane="e_0"/>
        <vehicle id="f.17" speed="11.479156" pos="91.582347" lane="e_0"/>
        <vehicle id="f.18" speed="13.740100" pos="63.348825" lane="e_0"/>
        <vehicle id="f.19" speed="7.744511" pos="24.421468" lane="e_0"/>
        <vehicle id="f.20" speed="1.921084" pos="7.021084" lane="e_0"/>
        <vehicle id="f.8" speed="11.489842" pos="419.164449" lane="e_0"/>
        <vehicle id="f.9" speed="10.617135" pos="365.124563" lane="e_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="f.10" speed="10.679424" pos="356.439968" lane="e_0"/>
        <vehicle id="f.11" speed="12.138168" pos="336.599729" lane="e_0"/>
        <vehicle id="f.12" speed="10.066912" pos="274.034155" lane="e_0"/>
        <vehicle id="f.13" speed="10.968179" pos="254.646986" lane="e_0"/>
        <vehicle id="f.14" speed="12.403817" pos="233.318519" lane="e_0"/>
        <vehicle id="f.15" speed="13.648482" pos="196.640252" lane="e_0"/>
        <vehicle id="f.16" speed="13.941030" pos="169.519538" lane="e_0"/>
        <vehicle id="f.17" speed="12.110177" pos="103.692523" lane="e_0"/>
        <vehicle id="f.18" speed="13.652585" pos="77.001410" lane="e_0"/>
        <vehicle id="f.19" speed="9.653750" pos="34.075218" lane="e_0"/>
        <vehicle id="f.20" speed="3.986324" pos="11.007407" lane="e_0"/>
        <vehicle id="f.8" speed="11.181695" pos="430.346145" lane="e_0"/>
        <vehicle id="f.9" speed="10.734669" pos="375.859233" lane="e_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="f.10" speed="10.300542" pos="366.740511" lane="e_0"/>
        <vehicle id="f.11" speed="11.052837" pos="347.652566" lane="e_0"/>
        <vehicle id="f.12" speed="10.377820" pos="284.411975" lane="e_0"/>
        <vehicle id="f.13" speed="10.500762" pos="265.147748" lane="e_0"/>
        <vehicle id="f.14" speed="10.652667" pos="243.971186" lane="e_0"/>
        <vehicle id="f.15" speed="12.499036" pos="209.139288" lane="e_0"/>
        <vehicle id="f.16" speed="14.470100" pos="183.989638" lane="e_0"/>
        <vehicle id="f.17" speed="11.248389" pos="114.940913" lane="e_0"/>
        <vehicle id="f.18" speed="13.485436" pos="90.486845" lane="e_0"/>
        <vehicle id="f.19" speed="12.200362" pos="46.275580" lane="e_0"/>
        <vehicle id="f.20" speed="5.552582" pos="16.559989" lane="e_0"/>
        <vehicle id="f.21" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.8" speed="11.555099" pos="441.901244" lane="e_0"/>
        <vehicle id="f.9" speed="10.826295" pos="386.685528" lane="e_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="f.10" speed="10.801959" pos="377.542469" lane="e_0"/>
        <vehicle id="f.11" speed="10.158680" pos="357.811246" lane="e_0"/>
        <vehicle id="f.12" speed="10.354484" pos="294.766459" lane="e_0"/>
        <vehicle id="f.13" speed="10.737629" pos="275.885377" lane="e_0"/>
        <vehicle id="f.14" speed="11.232910" pos="255.204096" lane="e_0"/>
        <vehicle id="f.15" speed="13.726478" pos="222.865766" lane="e_0"/>
        <vehicle id="f.16" speed="13.797047" pos="197.786685" lane="e_0"/>
        <vehicle id="f.17" speed="10.925920" pos="125.866833" lane="e_0"/>
        <vehicle id="f.18" speed="13.044814" pos="103.531659" lane="e_0"/>
        <vehicle id="f.19" speed="13.713588" pos="59.989168" lane="e_0"/>
        <vehicle id="f.20" speed="7.595773" pos="24.155762" lane="e_0"/>
        <vehicle id="f.21" speed="1.695234" pos="6.795234" lane="e_0"/>
        <vehicle id="f.8" speed="11.739458" pos="453.640702" lane="e_0"/>
        <vehicle id="f.9" speed="11.383579" pos="398.069107" lane="e_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="f.10" speed="11.855280" pos="389.397750" lane="e_0"/>
        <vehicle id="f.11" speed="11.052764" pos="368.864010" lane="e_0"/>
        <vehicle id="f.12" speed="10.131961" pos="304.898420" lane="e_0"/>
        <vehicle id="f.13" speed="10.492981" pos="286.378358" lane="e_0"/>
        <vehicle id="f.14" speed="10.976789" pos="266.180884" lane="e_0"/>
        <vehicle id="f.15" speed="13.434118" pos="236.299884" lane="e_0"/>
        <vehicle id="f.16" speed="14.377655" pos="212.164340" lane="e_0"/>
        <vehicle id="f.17" speed="11.463368" pos="137.330201" lane="e_0"/>
        <vehicle id="f.18" speed="12.106636" pos="115.638295" lane="e_0"/>
        <vehicle id="f.19" speed="15.384613" pos="75.373781" lane="e_0"/>
        <vehicle id="f.20" speed="9.958047" pos="34.113809" lane="e_0"/>
        <vehicle id="f.21" speed="3.436977" pos="10.232210" lane="e_0"/>
        <vehicle id="f.8" speed="11.362875" pos="465.003577" lane="e_0"/>
        <vehicle id="f.9" speed="11.204022" pos="409.273129" lane="e_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="f.10" speed="10.764389" pos="400.162139" lane="e_0"/>
        <vehicle id="f.11" speed="11.006442" pos="379.870452" lane="e_0"/>
        <vehicle id="f.12" speed="10.650034" pos="315.548454" lane="e_0"/>
        <vehicle id="f.13" speed="9.468395" pos="295.846754" lane="e_0"/>
        <vehicle id="f.14" speed="10.373234" pos="276.554119" lane="e_0"/>
        <vehicle id="f.15" speed="13.038774" pos="249.338658" lane="e_0"/>
        <vehicle id="f.16" speed="13.684320" pos="225.848660" lane="e_0"/>
        <vehicle id="f.17" speed="11.382126" pos="148.712327" lane="e_0"/>
        <vehicle id="f.18" speed="11.423496" pos="127.061792" lane="e_0"/>
        <vehicle id="f.19" speed="16.679509" pos="92.053290" lane="e_0"/>
        <vehicle id="f.20" speed="12.496016" pos="46.609825" lane="e_0"/>
        <vehicle id="f.21" speed="5.714927" pos="15.947137" lane="e_0"/>
        <vehicle id="f.22" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.8" speed="11.042927" pos="476.046504" lane="e_0"/>
        <vehicle id="f.9" speed="11.371747" pos="420.644876" lane="e_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="f.10" speed="11.702170" pos="411.864309" lane="e_0"/>
        <vehicle id="f.11" speed="10.454622" pos="390.325074" lane="e_0"/>
        <vehicle id="f.12" speed="11.165525" pos="326.713979" lane="e_0"/>
        <vehicle id="f.13" speed="11.148211" pos="306.994965" lane="e_0"/>
        <vehicle id="f.14" speed="9.798365" pos="286.352484" lane="e_0"/>
        <vehicle id="f.15" speed="13.336082" pos="262.674740" lane="e_0"/>
        <vehicle id="f.16" speed="13.772297" pos="239.620958" lane="e_0"/>
        <vehicle id="f.17" speed="12.117560" pos="160.829887" lane="e_0"/>
        <vehicle id="f.18" speed="12.182192" pos="139.243983" lane="e_0"/>
        <vehicle id="f.19" speed="15.910676" pos="107.963966" lane="e_0"/>
        <vehicle id="f.20" speed="14.691179" pos="61.301004" lane="e_0"/>
        <vehicle id="f.21" speed="7.202828" pos="23.149965" lane="e_0"/>
        <vehicle id="f.22" speed="1.326636" pos="6.426636" lane="e_0"/>
        <vehicle id="f.8" speed="11.522077" pos="487.568580" lane="e_0"/>
        <vehicle id="f.9" speed="11.272897" pos="431.917773" lane="e_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="f.10" speed="11.082993" pos="422.947302" lane="e_0"/>
        <vehicle id="f.11" speed="12.458549" pos="402.783623" lane="e_0"/>
        <vehicle id="f.12" speed="11.194555" pos="337.908533" lane="e_0"/>
        <vehicle id="f.13" speed="10.523981" pos="317.518946" lane="e_0"/>
        <vehicle id="f.14" speed="11.173534" pos="297.526017" lane="e_0"/>
        <vehicle id="f.15" speed="10.875504" pos="273.550244" lane="e_0"/>
        <vehicle id="f.16" speed="13.315723" pos="252.936681" lane="e_0"/>
        <vehicle id="f.17" speed="11.727167" pos="172.557054" lane="e_0"/>
        <vehicle id="f.18" speed="12.548178" pos="151.792162" lane="e_0"/>
        <vehicle id="f.19" speed="14.806774" pos="122.770740" lane="e_0"/>
        <vehicle id="f.20" speed="14.651099" pos="75.952103" lane="e_0"/>
        <vehicle id="f.21" speed="8.958122" pos="32.108087" lane="e_0"/>
        <vehicle id="f.22" speed="3.408580" pos="9.835216" lane="e_0"/>
        <vehicle id="f.8" speed="11.343170" pos="498.911750" lane="e_0"/>
        <vehicle id="f.9" speed="11.507732" pos="443.425504" lane="e_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="f.10" speed="10.763666" pos="433.710968" lane="e_0"/>
        <vehicle id="f.11" speed="10.783933" pos="413.567556" lane="e_0"/>
        <vehicle id="f.12" speed="10.169054" pos="348.077588" lane="e_0"/>
        <vehicle id="f.13" speed="11.700337" pos="329.219283" lane="e_0"/>
        <vehicle id="f.14" speed="10.840802" pos="308.366819" lane="e_0"/>
        <vehicle id="f.15" speed="12.453617" pos="286.003861" lane="e_0"/>
        <vehicle id="f.16" speed="11.601295" pos="264.537976" lane="e_0"/>
        <vehicle id="f.17" speed="11.363745" pos="183.920799" lane="e_0"/>
        <vehicle id="f.18" speed="11.025942" pos="162.818104" lane="e_0"/>
        <vehicle id="f.19" speed="14.375117" pos="137.145858" lane="e_0"/>
        <vehicle id="f.20" speed="14.563754" pos="90.515857" lane="e_0"/>
        <vehicle id="f.21" speed="10.444685" pos="42.552773" lane="e_0"/>
        <vehicle id="f.22" speed="5.307389" pos="15.142606" lane="e_0"/>
        <vehicle id="f.23" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.9" speed="10.935056" pos="454.360560" lane="e_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="f.10" speed="10.783748" pos="444.494716" lane="e_0"/>
        <vehicle id="f.11" speed="11.178100" pos="424.745656" lane="e_0"/>
        <vehicle id="f.12" speed="10.521132" pos="358.598720" lane="e_0"/>
        <vehicle id="f.13" speed="10.473399" pos="339.692681" lane="e_0"/>
        <vehicle id="f.14" speed="11.023654" pos="319.390472" lane="e_0"/>
        <vehicle id="f.15" speed="11.346042" pos="297.349903" lane="e_0"/>
        <vehicle id="f.16" speed="11.729846" pos="276.267822" lane="e_0"/>
        <vehicle id="f.17" speed="12.142898" pos="196.063698" lane="e_0"/>
        <vehicle id="f.18" speed="10.982370" pos="173.800474" lane="e_0"/>
        <vehicle id="f.19" speed="12.646202" pos="149.792059" lane="e_0"/>
        <vehicle id="f.20" speed="14.387781" pos="104.903638" lane="e_0"/>
        <vehicle id="f.21" speed="10.917561" pos="53.470333" lane="e_0"/>
        <vehicle id="f.22" speed="6.866155" pos="22.008761" lane="e_0"/>
        <vehicle id="f.23" speed="1.851884" pos="6.951884" lane="e_0"/>
        <vehicle id="f.9" speed="10.879359" pos="465.239919" lane="e_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="f.10" speed="11.163020" pos="455.657736" lane="e_0"/>
        <vehicle id="f.11" speed="10.526475" pos="435.272131" lane="e_0"/>
        <vehicle id="f.12" speed="10.485464" pos="369.084184" lane="e_0"/>
        <vehicle id="f.13" speed="10.648718" pos="350.341399" lane="e_0"/>
        <vehicle id="f.14" speed="10.653607" pos="330.044079" lane="e_0"/>
        <vehicle id="f.15" speed="11.141060" pos="308.490963" lane="e_0"/>
        <vehicle id="f.16" speed="11.381753" pos="287.649575" lane="e_0"/>
        <vehicle id="f.17" speed="11.110532" pos="207.174229" lane="e_0"/>
        <vehicle id="f.18" speed="11.792103" pos="185.592576" lane="e_0"/>
        <vehicle id="f.19" speed="12.010330" pos="161.802389" lane="e_0"/>
        <vehicle id="f.20" speed="14.713173" pos="119.616811" lane="e_0"/>
        <vehicle id="f.21" speed="11.073305" pos="64.543638" lane="e_0"/>
        <vehicle id="f.22" speed="8.216608" pos="30.225369" lane="e_0"/>
        <vehicle id="f.23" speed="3.604953" pos="10.556837" lane="e_0"/>
        <vehicle id="f.9" speed="10.855342" pos="476.095262" lane="e_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="f.10" speed="11.280380" pos="466.938116" lane="e_0"/>
        <vehicle id="f.11" speed="11.482353" pos="446.754484" lane="e_0"/>
        <vehicle id="f.12" speed="10.965590" pos="380.049774" lane="e_0"/>
        <vehicle id="f.13" speed="10.647402" pos="360.988800" lane="e_0"/>
        <vehicle id="f.14" speed="11.085619" pos="341.129698" lane="e_0"/>
        <vehicle id="f.15" speed="11.655432" pos="320.146395" lane="e_0"/>
        <vehicle id="f.16" speed="11.383733" pos="299.033308" lane="e_0"/>
        <vehicle id="f.17" speed="12.153675" pos="219.327904" lane="e_0"/>
        <vehicle id="f.18" speed="12.049920" pos="197.642496" lane="e_0"/>
        <vehicle id="f.19" speed="13.168355" pos="174.970744" lane="e_0"/>
        <vehicle id="f.20" speed="14.411376" pos="134.028187" lane="e_0"/>
        <vehicle id="f.21" speed="11.251951" pos="75.795590" lane="e_0"/>
        <vehicle id="f.22" speed="10.379087" pos="40.604456" lane="e_0"/>
        <vehicle id="f.23" speed="6.112408" pos="16.669245" lane="e_0"/>
        <vehicle id="f.24" speed="0.000000" pos="5.100000" lane="e_0"/>
        <vehicle id="f.9" speed="10.558705" pos="486.653967" lane="e_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="f.10" speed="10.696085" pos="477.634201" lane="e_0"/>
        <vehicle id="f.11" speed="11.246782" pos="458.001266" lane="e_0"/>
        <vehicle id="f.12" speed="10.223401" pos="390.273175" lane="e_0"/>
        <vehicle id="f.13" speed="10.277620" pos="371.266420" lane="e_0"/>
        <vehicle id="f.14" speed="11.187382" pos="352.317080" lane="e_0"/>
        <vehicle id="f.15" speed="11.441702" pos="331.588097" lane="e_0"/>
        <vehicle id="f.16" speed="11.248841" pos="310.282149" lane="e_0"/>
        <vehicle id="f.17" speed="11.838460" pos="231.166364" lane="e_0"/>
        <vehicle id="f.18" speed="12.464174" pos="210.106671" lane="e_0"/>
        <vehicle id="f.19" speed="12.445349" pos="187.416093" lane="e_0"/>
        <vehicle id="f.20" speed="15.061492" pos="149.089678" lane="e_0"/>
        <vehicle id="f.21" speed="11.239103" pos="87.034692" lane="e_0"/>
        <vehicle id="f.22" speed="12.073329" pos="52.677785" lane="e_0"/>
        <vehicle id="f.23" speed="8.259571" pos="24.928816" lane="e_0"/>
        <vehicle id="f.24" speed="1.782374" pos="6.882374" lane="e_0"/>
        <vehicle id="f.9" speed="10.883222" pos="497.537188" lane="e_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="f.10" speed="10.248763" pos="487.882964" lane="e_0"/>
        <vehicle id="f.11" speed="11.123760" pos="469.125026" lane="e_0"/>
        <vehicle id="f.12" speed="10.366147" pos="400.639322" lane="e_0"/>
        <vehicle id="f.13" speed="10.107523" pos="381.373943" lane="e_0"/>
        <vehicle id="f.14" speed="9.623335" pos="361.940415" lane="e_0"/>
        <vehicle id="f.15" speed="10.609728" pos="342.197824" lane="e_0"/>
        <vehicle id="f.16" speed="11.862806" pos="322.144954" lane="e_0"/>
        <vehicle id="f.17" speed="11.465000" pos="242.631363" lane="e_0"/>
        <vehicle id="f.18" speed="12.181200" pos="222.287870" lane="e_0"/>
        <vehicle id="f.19" speed="12.822130" pos="200.238223" lane="e_0"/>
        <vehicle id="f.20" speed="14.239307" pos="163.328985" lane="e_0"/>
        <vehicle id="f.21" speed="11.400784" pos="98.435476" lane="e_0"/>
        <vehicle id="f.22" speed="13.527281" pos="66.205066" lane="e_0"/>
        <vehicle id="f.23" speed="10.110869" pos="35.039684" lane="e_0"/>
        <vehicle id="f.24" speed="3.094718" pos="9.977092" lane="e_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="f.10" speed="11.897621" pos="499.780585" lane="e_0"/>
        <vehicle id="f.11" speed="10.048419" pos="479.173444" lane="e_0"/>
        <vehicle id="f.12" speed="11.155742" pos="411.795064" lane="e_0"/>
        <vehicle id="f.13" speed="10.348601" pos="391.722543" lane="e_0"/>
        <vehicle id="f.14" speed="10.390836" pos="372.331251" lane="e_0"/>
        <vehicle id="f.15" speed="9.486750" pos="351.684574" lane="e_0"/>
        <vehicle id="f.16" speed="10.502401" pos="332.647355" lane="e_0"/>
        <vehicle id="f.17" speed="11.734318" pos="254.365682" lane="e_0"/>
        <vehicle id="f.18" speed="10.796912" pos="233.084783" lane="e_0"/>
        <vehicle id="f.19" speed="11.760365" pos="211.998587" lane="e_0"/>
        <vehicle id="f.20" speed="14.484679" pos="177.813664" lane="e_0"/>
        <vehicle id="f.21" speed="11.023923" pos="109.459399" lane="e_0"/>
        <vehicle id="f.22" speed="14.265990" pos="80.471056" lane="e_0"/>
        <vehicle id="f.23" speed="12.153176" pos="47.192861" lane="e_0"/>
        <vehicle id="f.24" speed="4.810919" pos="14.788011" lane="e_0"/>
        <vehicle id="f.25" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="f.11" speed="11.338580" pos="490.512024" lane="e_0"/>
        <vehicle id="f.12" speed="10.340833" pos="422.135897" lane="e_0"/>
        <vehicle id="f.13" speed="11.317961" pos="403.040505" lane="e_0"/>
        <vehicle id="f.14" speed="10.728437" pos="383.059688" lane="e_0"/>
        <vehicle id="f.15" speed="10.818069" pos="362.502643" lane="e_0"/>
        <vehicle id="f.16" speed="8.996587" pos="341.643943" lane="e_0"/>
        <vehicle id="f.17" speed="11.482737" pos="265.848419" lane="e_0"/>
        <vehicle id="f.18" speed="11.759351" pos="244.844133" lane="e_0"/>
        <vehicle id="f.19" speed="11.080811" pos="223.079398" lane="e_0"/>
        <vehicle id="f.20" speed="14.140711" pos="191.954376" lane="e_0"/>
        <vehicle id="f.21" speed="11.633356" pos="121.092756" lane="e_0"/>
        <vehicle id="f.22" speed="13.842733" pos="94.313789" lane="e_0"/>
        <vehicle id="f.23" speed="14.366251" pos="61.559111" lane="e_0"/>
        <vehicle id="f.24" speed="6.246739" pos="21.034751" lane="e_0"/>
        <vehicle id="f.25" speed="2.373053" pos="7.473053" lane="e_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="f.12" speed="11.252208" pos="433.388105" lane="e_0"/>
        <vehicle id="f.13" speed="10.744597" pos="413.785102" lane="e_0"/>
        <vehicle id="f.14" speed="10.459143" pos="393.518830" lane="e_0"/>
        <vehicle id="f.15" speed="10.327310" pos="372.829953" lane="e_0"/>
        <vehicle id="f.16" speed="10.495301" pos="352.139244" lane="e_0"/>
        <vehicle id="f.17" speed="12.058690" pos="277.907109" lane="e_0"/>
        <vehicle id="f.18" speed="11.694877" pos="256.539010" lane="e_0"/>
        <vehicle id="f.19" speed="12.179038" pos="235.258436" lane="e_0"/>
        <vehicle id="f.20" speed="13.577570" pos="205.531945" lane="e_0"/>
        <vehicle id="f.21" speed="10.904779" pos="131.997535" lane="e_0"/>
        <vehicle id="f.22" speed="13.131369" pos="107.445158" lane="e_0"/>
        <vehicle id="f.23" speed="14.339068" pos="75.898179" lane="e_0"/>
        <vehicle id="f.24" speed="8.219462" pos="29.254213" lane="e_0"/>
        <vehicle id="f.25" speed="4.227584" pos="11.700637" lane="e_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="f.12" speed="10.680806" pos="444.068911" lane="e_0"/>
        <vehicle id="f.13" speed="10.714085" pos="424.499187" lane="e_0"/>
        <vehicle id="f.14" speed="11.309886" pos="404.828716" lane="e_0"/>
        <vehicle id="f.15" speed="10.785742" pos="383.615695" lane="e_0"/>
        <vehicle id="f.16" speed="11.162227" pos="363.301471" lane="e_0"/>
        <vehicle id="f.17" speed="11.796189" pos="289.703298" lane="e_0"/>
        <vehicle id="f.18" speed="11.878320" pos="268.417330" lane="e_0"/>
        <vehicle id="f.19" speed="11.962512" pos="247.220948" lane="e_0"/>
        <vehicle id="f.20" speed="14.301077" pos="219.833023" lane="e_0"/>
        <vehicle id="f.21" speed="11.265586" pos="143.263121" lane="e_0"/>
        <vehicle id="f.22" speed="12.677099" pos="120.122257" lane="e_0"/>
        <vehicle id="f.23" speed="14.596770" pos="90.494949" lane="e_0"/>
        <vehicle id="f.24" speed="9.589409" pos="38.843622" lane="e_0"/>
        <vehicle id="f.25" speed="5.798531" pos="17.499168" lane="e_0"/>
        <vehicle id="f.26" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="f.12" speed="10.306054" pos="454.374965" lane="e_0"/>
        <vehicle id="f.13" speed="10.116942" pos="434.616129" lane="e_0"/>
        <vehicle id="f.14" speed="11.051709" pos="415.880426" lane="e_0"/>
        <vehicle id="f.15" speed="11.992030" pos="395.607724" lane="e_0"/>
        <vehicle id="f.16" speed="10.251361" pos="373.552832" lane="e_0"/>
        <vehicle id="f.17" speed="11.534617" pos="301.237915" lane="e_0"/>
        <vehicle id="f.18" speed="11.192593" pos="279.609923" lane="e_0"/>
        <vehicle id="f.19" speed="12.409181" pos="259.630129" lane="e_0"/>
        <vehicle id="f.20" speed="13.033277" pos="232.866300" lane="e_0"/>
        <vehicle id="f.21" speed="11.425472" pos="154.688594" lane="e_0"/>
        <vehicle id="f.22" speed="12.651046" pos="132.773303" lane="e_0"/>
        <vehicle id="f.23" speed="14.671137" pos="105.166086" lane="e_0"/>
        <vehicle id="f.24" speed="11.231263" pos="50.074884" lane="e_0"/>
        <vehicle id="f.25" speed="7.244516" pos="24.743684" lane="e_0"/>
        <vehicle id="f.26" speed="1.890309" pos="6.990309" lane="e_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="f.12" speed="10.865549" pos="465.240515" lane="e_0"/>
        <vehicle id="f.13" speed="10.039067" pos="444.655196" lane="e_0"/>
        <vehicle id="f.14" speed="10.337342" pos="426.217767" lane="e_0"/>
        <vehicle id="f.15" speed="10.365793" pos="405.973517" lane="e_0"/>
        <vehicle id="f.16" speed="12.660095" pos="386.212927" lane="e_0"/>
        <vehicle id="f.17" speed="11.282924" pos="312.520839" lane="e_0"/>
        <vehicle id="f.18" speed="11.408778" pos="291.018701" lane="e_0"/>
        <vehicle id="f.19" speed="10.533273" pos="270.163402" lane="e_0"/>
        <vehicle id="f.20" speed="13.591614" pos="246.457914" lane="e_0"/>
        <vehicle id="f.21" speed="11.012931" pos="165.701524" lane="e_0"/>
        <vehicle id="f.22" speed="12.290286" pos="145.063589" lane="e_0"/>
        <vehicle id="f.23" speed="13.637052" pos="118.803138" lane="e_0"/>
        <vehicle id="f.24" speed="13.363961" pos="63.438846" lane="e_0"/>
        <vehicle id="f.25" speed="9.290597" pos="34.034280" lane="e_0"/>
        <vehicle id="f.26" speed="3.579050" pos="10.569359" lane="e_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="f.12" speed="11.032390" pos="476.272904" lane="e_0"/>
        <vehicle id="f.13" speed="11.510547" pos="456.165743" lane="e_0"/>
        <vehicle id="f.14" speed="9.822541" pos="436.040308" lane="e_0"/>
        <vehicle id="f.15" speed="10.070893" pos="416.044410" lane="e_0"/>
        <vehicle id="f.16" speed="9.837592" pos="396.050519" lane="e_0"/>
        <vehicle id="f.17" speed="11.259248" pos="323.780087" lane="e_0"/>
        <vehicle id="f.18" speed="11.998409" pos="303.017110" lane="e_0"/>
        <vehicle id="f.19" speed="11.951531" pos="282.114934" lane="e_0"/>
        <vehicle id="f.20" speed="11.756354" pos="258.214268" lane="e_0"/>
        <vehicle id="f.21" speed="12.029571" pos="177.731095" lane="e_0"/>
        <vehicle id="f.22" speed="11.417736" pos="156.481325" lane="e_0"/>
        <vehicle id="f.23" speed="12.927374" pos="131.730512" lane="e_0"/>
        <vehicle id="f.24" speed="12.717603" pos="76.156449" lane="e_0"/>
        <vehicle id="f.25" speed="11.404045" pos="45.438325" lane="e_0"/>
        <vehicle id="f.26" speed="5.056970" pos="15.626329" lane="e_0"/>
        <vehicle id="f.27" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="f.12" speed="10.839904" pos="487.112809" lane="e_0"/>
        <vehicle id="f.13" speed="10.412512" pos="466.578255" lane="e_0"/>
        <vehicle id="f.14" speed="10.825204" pos="446.865512" lane="e_0"/>
        <vehicle id="f.15" speed="10.405636" pos="426.450046" lane="e_0"/>
        <vehicle id="f.16" speed="9.646802" pos="405.697322" lane="e_0"/>
        <vehicle id="f.17" speed="10.997361" pos="334.777448" lane="e_0"/>
        <vehicle id="f.18" speed="10.645023" pos="313.662133" lane="e_0"/>
        <vehicle id="f.19" speed="11.696543" pos="293.811477" lane="e_0"/>
        <vehicle id="f.20" speed="12.454851" pos="270.669120" lane="e_0"/>
        <vehicle id="f.21" speed="11.684576" pos="189.415671" lane="e_0"/>
        <vehicle id="f.22" speed="12.113500" pos="168.594825" lane="e_0"/>
        <vehicle id="f.23" speed="12.441126" pos="144.171638" lane="e_0"/>
        <vehicle id="f.24" speed="13.364749" pos="89.521198" lane="e_0"/>
        <vehicle id="f.25" speed="13.377878" pos="58.816203" lane="e_0"/>
        <vehicle id="f.26" speed="6.646679" pos="22.273007" lane="e_0"/>
        <vehicle id="f.27" speed="2.108616" pos="7.208616" lane="e_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="f.12" speed="10.595813" pos="497.708622" lane="e_0"/>
        <vehicle id="f.13" speed="10.654511" pos="477.232766" lane="e_0"/>
        <vehicle id="f.14" speed="10.460767" pos="457.326279" lane="e_0"/>
        <vehicle id="f.15" speed="11.198283" pos="437.648329" lane="e_0"/>
        <vehicle id="f.16" speed="10.176071" pos="415.873393" lane="e_0"/>
        <vehicle id="f.17" speed="11.748035" pos="346.525483" lane="e_0"/>
        <vehicle id="f.18" speed="11.725122" pos="325.387256" lane="e_0"/>
        <vehicle id="f.19" speed="10.648447" pos="304.459923" lane="e_0"/>
        <vehicle id="f.20" speed="12.371068" pos="283.040188" lane="e_0"/>
        <vehicle id="f.21" speed="11.810073" pos="201.225745" lane="e_0"/>
        <vehicle id="f.22" speed="12.214907" pos="180.809731" lane="e_0"/>
        <vehicle id="f.23" speed="13.135534" pos="157.307172" lane="e_0"/>
        <vehicle id="f.24" speed="12.864041" pos="102.385239" lane="e_0"/>
        <vehicle id="f.25" speed="14.230505" pos="73.046708" lane="e_0"/>
        <vehicle id="f.26" speed="9.173484" pos="31.446491" lane="e_0"/>
        <vehicle id="f.27" speed="3.745350" pos="10.953966" lane="e_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="f.13" speed="10.391474" pos="487.624241" lane="e_0"/>
        <vehicle id="f.14" speed="11.085385" pos="468.411665" lane="e_0"/>
        <vehicle id="f.15" speed="9.963201" pos="447.611530" lane="e_0"/>
        <vehicle id="f.16" speed="11.379527" pos="427.252920" lane="e_0"/>
        <vehicle id="f.17" speed="11.209888" pos="357.735371" lane="e_0"/>
        <vehicle id="f.18" speed="11.407907" pos="336.795163" lane="e_0"/>
        <vehicle id="f.19" speed="11.406841" pos="315.866765" lane="e_0"/>
        <vehicle id="f.20" speed="10.980164" pos="294.020351" lane="e_0"/>
        <vehicle id="f.21" speed="11.831102" pos="213.056846" lane="e_0"/>
        <vehicle id="f.22" speed="10.927562" pos="191.737294" lane="e_0"/>
        <vehicle id="f.23" speed="12.956835" pos="170.264006" lane="e_0"/>
        <vehicle id="f.24" speed="12.985968" pos="115.371207" lane="e_0"/>
        <vehicle id="f.25" speed="14.352391" pos="87.399098" lane="e_0"/>
        <vehicle id="f.26" speed="11.402059" pos="42.848550" lane="e_0"/>
        <vehicle id="f.27" speed="6.237591" pos="17.191558" lane="e_0"/>
        <vehicle id="f.28" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="f.13" speed="11.862295" pos="499.486536" lane="e_0"/>
        <vehicle id="f.14" speed="10.144627" pos="478.556292" lane="e_0"/>
        <vehicle id="f.15" speed="11.532627" pos="459.144157" lane="e_0"/>
        <vehicle id="f.16" speed="10.360767" pos="437.613688" lane="e_0"/>
        <vehicle id="f.17" speed="10.925174" pos="368.660545" lane="e_0"/>
        <vehicle id="f.18" speed="10.910253" pos="347.705415" lane="e_0"/>
        <vehicle id="f.19" speed="12.065270" pos="327.932035" lane="e_0"/>
        <vehicle id="f.20" speed="11.115094" pos="305.135446" lane="e_0"/>
        <vehicle id="f.21" speed="10.879018" pos="223.935864" lane="e_0"/>
        <vehicle id="f.22" speed="11.770779" pos="203.508072" lane="e_0"/>
        <vehicle id="f.23" speed="11.886363" pos="182.150369" lane="e_0"/>
        <vehicle id="f.24" speed="13.053808" pos="128.425015" lane="e_0"/>
        <vehicle id="f.25" speed="13.814934" pos="101.214032" lane="e_0"/>
        <vehicle id="f.26" speed="12.991845" pos="55.840395" lane="e_0"/>
        <vehicle id="f.27" speed="8.151580" pos="25.343138" lane="e_0"/>
        <vehicle id="f.28" speed="1.397964" pos="6.497964" lane="e_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="f.14" speed="11.189761" pos="489.746053" lane="e_0"/>
        <vehicle id="f.15" speed="10.637527" pos="469.781684" lane="e_0"/>
        <vehicle id="f.16" speed="12.036021" pos="449.649708" lane="e_0"/>
        <vehicle id="f.17" speed="11.457352" pos="380.117897" lane="e_0"/>
        <vehicle id="f.18" speed="10.864124" pos="358.569540" lane="e_0"/>
        <vehicle id="f.19" speed="10.104202" pos="338.036237" lane="e_0"/>
        <vehicle id="f.20" speed="13.043978" pos="318.179424" lane="e_0"/>
        <vehicle id="f.21" speed="11.459833" pos="235.395697" lane="e_0"/>
        <vehicle id="f.22" speed="11.345529" pos="214.853601" lane="e_0"/>
        <vehicle id="f.23" speed="11.647869" pos="193.798238" lane="e_0"/>
        <vehicle id="f.24" speed="13.191448" pos="141.616463" lane="e_0"/>
        <vehicle id="f.25" speed="13.924926" pos="115.138958" lane="e_0"/>
        <vehicle id="f.26" speed="12.665424" pos="68.505819" lane="e_0"/>
        <vehicle id="f.27" speed="10.160677" pos="35.503814" lane="e_0"/>
        <vehicle id="f.28" speed="2.703383" pos="9.201347" lane="e_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="f.15" speed="10.708294" pos="480.489979" lane="e_0"/>
        <vehicle id="f.16" speed="10.542402" pos="460.192110" lane="e_0"/>
        <vehicle id="f.17" speed="11.677901" pos="391.795798" lane="e_0"/>
        <vehicle id="f.18" speed="11.149182" pos="369.718722" lane="e_0"/>
        <vehicle id="f.19" speed="10.628620" pos="348.664856" lane="e_0"/>
        <vehicle id="f.20" speed="10.795659" pos="328.975083" lane="e_0"/>
        <vehicle id="f.21" speed="10.950029" pos="246.345726" lane="e_0"/>
        <vehicle id="f.22" speed="11.621668" pos="226.475269" lane="e_0"/>
        <vehicle id="f.23" speed="10.835494" pos="204.633732" lane="e_0"/>
        <vehicle id="f.24" speed="12.237765" pos="153.854228" lane="e_0"/>
        <vehicle id="f.25" speed="14.639627" pos="129.778586" lane="e_0"/>
        <vehicle id="f.26" speed="11.890923" pos="80.396742" lane="e_0"/>
        <vehicle id="f.27" speed="12.072851" pos="47.576665" lane="e_0"/>
        <vehicle id="f.28" speed="4.711029" pos="13.912376" lane="e_0"/>
        <vehicle id="f.29" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="f.15" speed="13.169512" pos="493.659490" lane="e_0"/>
        <vehicle id="f.16" speed="10.598314" pos="470.790424" lane="e_0"/>
        <vehicle id="f.17" speed="11.741005" pos="403.536803" lane="e_0"/>
        <vehicle id="f.18" speed="12.283364" pos="382.002085" lane="e_0"/>
        <vehicle id="f.19" speed="11.729826" pos="360.394682" lane="e_0"/>
        <vehicle id="f.20" speed="10.904114" pos="339.879196" lane="e_0"/>
        <vehicle id="f.21" speed="11.298957" pos="257.644683" lane="e_0"/>
        <vehicle id="f.22" speed="10.820364" pos="237.295633" lane="e_0"/>
        <vehicle id="f.23" speed="12.023209" pos="216.656941" lane="e_0"/>
        <vehicle id="f.24" speed="13.013942" pos="166.868170" lane="e_0"/>
        <vehicle id="f.25" speed="13.339330" pos="143.117916" lane="e_0"/>
        <vehicle id="f.26" speed="12.289513" pos="92.686255" lane="e_0"/>
        <vehicle id="f.27" speed="12.240010" pos="59.816675" lane="e_0"/>
        <vehicle id="f.28" speed="7.209974" pos="21.122350" lane="e_0"/>
        <vehicle id="f.29" speed="1.248109" pos="6.348109" lane="e_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="f.16" speed="12.860379" pos="483.650802" lane="e_0"/>
        <vehicle id="f.17" speed="10.895289" pos="414.432092" lane="e_0"/>
        <vehicle id="f.18" speed="11.916029" pos="393.918115" lane="e_0"/>
        <vehicle id="f.19" speed="11.983433" pos="372.378115" lane="e_0"/>
        <vehicle id="f.20" speed="12.116035" pos="351.995231" lane="e_0"/>
        <vehicle id="f.21" speed="11.442935" pos="269.087618" lane="e_0"/>
        <vehicle id="f.22" speed="11.451629" pos="248.747262" lane="e_0"/>
        <vehicle id="f.23" speed="11.190421" pos="227.847362" lane="e_0"/>
        <vehicle id="f.24" speed="12.938731" pos="179.806901" lane="e_0"/>
        <vehicle id="f.25" speed="12.886351" pos="156.004267" lane="e_0"/>
        <vehicle id="f.26" speed="12.264650" pos="104.950905" lane="e_0"/>
        <vehicle id="f.27" speed="11.695578" pos="71.512253" lane="e_0"/>
        <vehicle id="f.28" speed="9.457729" pos="30.580079" lane="e_0"/>
        <vehicle id="f.29" speed="3.636707" pos="9.984816" lane="e_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="f.16" speed="15.287238" pos="498.938040" lane="e_0"/>
        <vehicle id="f.17" speed="10.993158" pos="425.425249" lane="e_0"/>
        <vehicle id="f.18" speed="11.502125" pos="405.420239" lane="e_0"/>
        <vehicle id="f.19" speed="11.554387" pos="383.932503" lane="e_0"/>
        <vehicle id="f.20" speed="11.060225" pos="363.055457" lane="e_0"/>
        <vehicle id="f.21" speed="10.905120" pos="279.992738" lane="e_0"/>
        <vehicle id="f.22" speed="11.366778" pos="260.114040" lane="e_0"/>
        <vehicle id="f.23" speed="11.157284" pos="239.004646" lane="e_0"/>
        <vehicle id="f.24" speed="12.717789" pos="192.524690" lane="e_0"/>
        <vehicle id="f.25" speed="13.122335" pos="169.126601" lane="e_0"/>
        <vehicle id="f.26" speed="11.853336" pos="116.804241" lane="e_0"/>
        <vehicle id="f.27" speed="12.042013" pos="83.554266" lane="e_0"/>
        <vehicle id="f.28" speed="11.950156" pos="42.530235" lane="e_0"/>
        <vehicle id="f.29" speed="5.024160" pos="15.008977" lane="e_0"/>
        <vehicle id="f.30" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="f.17" speed="11.051480" pos="436.476729" lane="e_0"/>
        <vehicle id="f.18" speed="10.779711" pos="416.199950" lane="e_0"/>
        <vehicle id="f.19" speed="12.271544" pos="396.204047" lane="e_0"/>
        <vehicle id="f.20" speed="11.947322" pos="375.002779" lane="e_0"/>
        <vehicle id="f.21" speed="12.105583" pos="292.098321" lane="e_0"/>
        <vehicle id="f.22" speed="10.861348" pos="270.975387" lane="e_0"/>
        <vehicle id="f.23" speed="11.624581" pos="250.629226" lane="e_0"/>
        <vehicle id="f.24" speed="12.462417" pos="204.987107" lane="e_0"/>
        <vehicle id="f.25" speed="12.654447" pos="181.781048" lane="e_0"/>
        <vehicle id="f.26" speed="12.423785" pos="129.228026" lane="e_0"/>
        <vehicle id="f.27" speed="11.302270" pos="94.856536" lane="e_0"/>
        <vehicle id="f.28" speed="12.584126" pos="55.114361" lane="e_0"/>
        <vehicle id="f.29" speed="7.428618" pos="22.437595" lane="e_0"/>
        <vehicle id="f.30" speed="2.110239" pos="7.210239" lane="e_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="f.17" speed="11.404993" pos="447.881722" lane="e_0"/>
        <vehicle id="f.18" speed="10.651795" pos="426.851745" lane="e_0"/>
        <vehicle id="f.19" speed="10.856283" pos="407.060331" lane="e_0"/>
        <vehicle id="f.20" speed="12.236899" pos="387.239678" lane="e_0"/>
        <vehicle id="f.21" speed="10.878971" pos="302.977292" lane="e_0"/>
        <vehicle id="f.22" speed="11.533120" pos="282.508507" lane="e_0"/>
        <vehicle id="f.23" speed="10.427864" pos="261.057091" lane="e_0"/>
        <vehicle id="f.24" speed="12.733494" pos="217.720601" lane="e_0"/>
        <vehicle id="f.25" speed="12.442646" pos="194.223694" lane="e_0"/>
        <vehicle id="f.26" speed="12.965701" pos="142.193727" lane="e_0"/>
        <vehicle id="f.27" speed="11.976428" pos="106.832964" lane="e_0"/>
        <vehicle id="f.28" speed="13.817130" pos="68.931491" lane="e_0"/>
        <vehicle id="f.29" speed="9.489353" pos="31.926948" lane="e_0"/>
        <vehicle id="f.30" speed="4.536232" pos="11.746471" lane="e_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="f.17" speed="11.821934" pos="459.703656" lane="e_0"/>
        <vehicle id="f.18" speed="12.095214" pos="438.946959" lane="e_0"/>
        <vehicle id="f.19" speed="11.124713" pos="418.185043" lane="e_0"/>
        <vehicle id="f.20" speed="11.246106" pos="398.485785" lane="e_0"/>
        <vehicle id="f.21" speed="11.015721" pos="313.993013" lane="e_0"/>
        <vehicle id="f.22" speed="10.676014" pos="293.184521" lane="e_0"/>
        <vehicle id="f.23" speed="11.282114" pos="272.339204" lane="e_0"/>
        <vehicle id="f.24" speed="12.778650" pos="230.499251" lane="e_0"/>
        <vehicle id="f.25" speed="12.441091" pos="206.664785" lane="e_0"/>
        <vehicle id="f.26" speed="12.073382" pos="154.267109" lane="e_0"/>
        <vehicle id="f.27" speed="11.290101" pos="118.123065" lane="e_0"/>
        <vehicle id="f.28" speed="12.677883" pos="81.609373" lane="e_0"/>
        <vehicle id="f.29" speed="11.367292" pos="43.294239" lane="e_0"/>
        <vehicle id="f.30" speed="6.375537" pos="18.122008" lane="e_0"/>
        <vehicle id="f.31" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="f.17" speed="11.177679" pos="470.881336" lane="e_0"/>
        <vehicle id="f.18" speed="11.355898" pos="450.302857" lane="e_0"/>
        <vehicle id="f.19" speed="11.255586" pos="429.440629" lane="e_0"/>
        <vehicle id="f.20" speed="10.498356" pos="408.984141" lane="e_0"/>
        <vehicle id="f.21" speed="11.035318" pos="325.028331" lane="e_0"/>
        <vehicle id="f.22" speed="11.288439" pos="304.472960" lane="e_0"/>
        <vehicle id="f.23" speed="11.243895" pos="283.583100" lane="e_0"/>
        <vehicle id="f.24" speed="13.159890" pos="243.659141" lane="e_0"/>
        <vehicle id="f.25" speed="13.261984" pos="219.926769" lane="e_0"/>
        <vehicle id="f.26" speed="12.781707" pos="167.048816" lane="e_0"/>
        <vehicle id="f.27" speed="12.417822" pos="130.540887" lane="e_0"/>
        <vehicle id="f.28" speed="13.538123" pos="95.147496" lane="e_0"/>
        <vehicle id="f.29" speed="12.727025" pos="56.021265" lane="e_0"/>
        <vehicle id="f.30" speed="8.618386" pos="26.740394" lane="e_0"/>
        <vehicle id="f.31" speed="1.811973" pos="6.911973" lane="e_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="f.17" speed="11.907967" pos="482.789303" lane="e_0"/>
        <vehicle id="f.18" speed="11.513710" pos="461.816567" lane="e_0"/>
        <vehicle id="f.19" speed="10.882654" pos="440.323284" lane="e_0"/>
        <vehicle id="f.20" speed="10.949009" pos="419.933150" lane="e_0"/>
        <vehicle id="f.21" speed="11.155761" pos="336.184092" lane="e_0"/>
        <vehicle id="f.22" speed="10.904769" pos="315.377729" lane="e_0"/>
        <vehicle id="f.23" speed="11.927614" pos="295.510714" lane="e_0"/>
        <vehicle id="f.24" speed="13.007688" pos="256.666829" lane="e_0"/>
        <vehicle id="f.25" speed="13.663514" pos="233.590283" lane="e_0"/>
        <vehicle id="f.26" speed="12.900641" pos="179.949457" lane="e_0"/>
        <vehicle id="f.27" speed="12.556889" pos="143.097776" lane="e_0"/>
        <vehicle id="f.28" speed="12.991953" pos="108.139449" lane="e_0"/>
        <vehicle id="f.29" speed="14.335528" pos="70.356793" lane="e_0"/>
        <vehicle id="f.30" speed="10.541986" pos="37.282380" lane="e_0"/>
        <vehicle id="f.31" speed="3.792899" pos="10.704872" lane="e_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="f.17" speed="11.173349" pos="493.962652" lane="e_0"/>
        <vehicle id="f.18" speed="11.348440" pos="473.165007" lane="e_0"/>
        <vehicle id="f.19" speed="11.663689" pos="451.986972" lane="e_0"/>
        <vehicle id="f.20" speed="11.151370" pos="431.084520" lane="e_0"/>
        <vehicle id="f.21" speed="11.032024" pos="347.216117" lane="e_0"/>
        <vehicle id="f.22" speed="10.810994" pos="326.188723" lane="e_0"/>
        <vehicle id="f.23" speed="10.674373" pos="306.185086" lane="e_0"/>
        <vehicle id="f.24" speed="12.214934" pos="268.881763" lane="e_0"/>
        <vehicle id="f.25" speed="13.043512" pos="246.633794" lane="e_0"/>
        <vehicle id="f.26" speed="12.933335" pos="192.882792" lane="e_0"/>
        <vehicle id="f.27" speed="11.446079" pos="154.543855" lane="e_0"/>
        <vehicle id="f.28" speed="12.835635" pos="120.975084" lane="e_0"/>
        <vehicle id="f.29" speed="14.458615" pos="84.815408" lane="e_0"/>
        <vehicle id="f.30" speed="12.324382" pos="49.606762" lane="e_0"/>
        <vehicle id="f.31" speed="6.218679" pos="16.923551" lane="e_0"/>
        <vehicle id="f.32" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="f.18" speed="11.843697" pos="485.008704" lane="e_0"/>
        <vehicle id="f.19" speed="11.577942" pos="463.564914" lane="e_0"/>
        <vehicle id="f.20" speed="11.261265" pos="442.345785" lane="e_0"/>
        <vehicle id="f.21" speed="11.119791" pos="358.335908" lane="e_0"/>
        <vehicle id="f.22" speed="11.057078" pos="337.245801" lane="e_0"/>
        <vehicle id="f.23" speed="10.543705" pos="316.728791" lane="e_0"/>
        <vehicle id="f.24" speed="12.557996" pos="281.439759" lane="e_0"/>
        <vehicle id="f.25" speed="12.012388" pos="258.646182" lane="e_0"/>
        <vehicle id="f.26" speed="12.771413" pos="205.654205" lane="e_0"/>
        <vehicle id="f.27" speed="11.411633" pos="165.955488" lane="e_0"/>
        <vehicle id="f.28" speed="13.687715" pos="134.662799" lane="e_0"/>
        <vehicle id="f.29" speed="14.180700" pos="98.996108" lane="e_0"/>
        <vehicle id="f.30" speed="13.072417" pos="62.679179" lane="e_0"/>
        <vehicle id="f.31" speed="7.544078" pos="24.467629" lane="e_0"/>
        <vehicle id="f.32" speed="2.144236" pos="7.244236" lane="e_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="f.18" speed="13.114765" pos="498.123469" lane="e_0"/>
        <vehicle id="f.19" speed="11.776501" pos="475.341416" lane="e_0"/>
        <vehicle id="f.20" speed="11.463700" pos="453.809485" lane="e_0"/>
        <vehicle id="f.21" speed="11.629943" pos="369.965851" lane="e_0"/>
        <vehicle id="f.22" speed="11.221636" pos="348.467437" lane="e_0"/>
        <vehicle id="f.23" speed="11.141338" pos="327.870129" lane="e_0"/>
        <vehicle id="f.24" speed="13.354997" pos="294.794757" lane="e_0"/>
        <vehicle id="f.25" speed="12.294117" pos="270.940299" lane="e_0"/>
        <vehicle id="f.26" speed="12.103950" pos="217.758155" lane="e_0"/>
        <vehicle id="f.27" speed="12.132997" pos="178.088485" lane="e_0"/>
        <vehicle id="f.28" speed="13.153318" pos="147.816117" lane="e_0"/>
        <vehicle id="f.29" speed="14.314957" pos="113.311065" lane="e_0"/>
        <vehicle id="f.30" speed="12.505141" pos="75.184321" lane="e_0"/>
        <vehicle id="f.31" speed="9.125329" pos="33.592958" lane="e_0"/>
        <vehicle id="f.32" speed="3.560624" pos="10.804860" lane="e_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="f.19" speed="13.365298" pos="488.706714" lane="e_0"/>
        <vehicle id="f.20" speed="11.719265" pos="465.528750" lane="e_0"/>
        <vehicle id="f.21" speed="11.459177" pos="381.425028" lane="e_0"/>
        <vehicle id="f.22" speed="11.298027" pos="359.765464" lane="e_0"/>
        <vehicle id="f.23" speed="10.939592" pos="338.809722" lane="e_0"/>
        <vehicle id="f.24" speed="12.238923" pos="307.033680" lane="e_0"/>
        <vehicle id="f.25" speed="13.105450" pos="284.045749" lane="e_0"/>
        <vehicle id="f.26" speed="12.857070" pos="230.615225" lane="e_0"/>
        <vehicle id="f.27" speed="11.988578" pos="190.077063" lane="e_0"/>
        <vehicle id="f.28" speed="12.660434" pos="160.476551" lane="e_0"/>
        <vehicle id="f.29" speed="13.888424" pos="127.199489" lane="e_0"/>
        <vehicle id="f.30" speed="12.451574" pos="87.635894" lane="e_0"/>
        <vehicle id="f.31" speed="10.725736" pos="44.318694" lane="e_0"/>
        <vehicle id="f.32" speed="5.824906" pos="16.629765" lane="e_0"/>
        <vehicle id="f.33" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="f.20" speed="13.380014" pos="478.908764" lane="e_0"/>
        <vehicle id="f.21" speed="12.080240" pos="393.505268" lane="e_0"/>
        <vehicle id="f.22" speed="11.084930" pos="370.850394" lane="e_0"/>
        <vehicle id="f.23" speed="11.209885" pos="350.019606" lane="e_0"/>
        <vehicle id="f.24" speed="12.832896" pos="319.866576" lane="e_0"/>
        <vehicle id="f.25" speed="12.869955" pos="296.915704" lane="e_0"/>
        <vehicle id="f.26" speed="12.620889" pos="243.236114" lane="e_0"/>
        <vehicle id="f.27" speed="12.313859" pos="202.390922" lane="e_0"/>
        <vehicle id="f.28" speed="13.041577" pos="173.518128" lane="e_0"/>
        <vehicle id="f.29" speed="14.229598" pos="141.429087" lane="e_0"/>
        <vehicle id="f.30" speed="12.779136" pos="100.415030" lane="e_0"/>
        <vehicle id="f.31" speed="12.881704" pos="57.200397" lane="e_0"/>
        <vehicle id="f.32" speed="8.326283" pos="24.956049" lane="e_0"/>
        <vehicle id="f.33" speed="1.901558" pos="7.001558" lane="e_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="f.20" speed="15.047562" pos="493.956326" lane="e_0"/>
        <vehicle id="f.21" speed="11.541705" pos="405.046973" lane="e_0"/>
        <vehicle id="f.22" speed="12.938325" pos="383.788719" lane="e_0"/>
        <vehicle id="f.23" speed="11.073020" pos="361.092626" lane="e_0"/>
        <vehicle id="f.24" speed="13.275826" pos="333.142403" lane="e_0"/>
        <vehicle id="f.25" speed="13.133526" pos="310.049230" lane="e_0"/>
        <vehicle id="f.26" speed="12.867791" pos="256.103905" lane="e_0"/>
        <vehicle id="f.27" speed="11.678761" pos="214.069683" lane="e_0"/>
        <vehicle id="f.28" speed="13.031861" pos="186.549989" lane="e_0"/>
        <vehicle id="f.29" speed="14.749056" pos="156.178143" lane="e_0"/>
        <vehicle id="f.30" speed="12.854881" pos="113.269911" lane="e_0"/>
        <vehicle id="f.31" speed="14.041577" pos="71.241974" lane="e_0"/>
        <vehicle id="f.32" speed="10.476916" pos="35.432965" lane="e_0"/>
        <vehicle id="f.33" speed="3.966398" pos="10.967956" lane="e_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="f.21" speed="11.003247" pos="416.050220" lane="e_0"/>
        <vehicle id="f.22" speed="11.664071" pos="395.452791" lane="e_0"/>
        <vehicle id="f.23" speed="12.973129" pos="374.065755" lane="e_0"/>
        <vehicle id="f.24" speed="12.605475" pos="345.747878" lane="e_0"/>
        <vehicle id="f.25" speed="12.645913" pos="322.695143" lane="e_0"/>
        <vehicle id="f.26" speed="12.824250" pos="268.928155" lane="e_0"/>
        <vehicle id="f.27" speed="11.803213" pos="225.872896" lane="e_0"/>
        <vehicle id="f.28" speed="13.615022" pos="200.165011" lane="e_0"/>
        <vehicle id="f.29" speed="14.692139" pos="170.870282" lane="e_0"/>
        <vehicle id="f.30" speed="13.038196" pos="126.308107" lane="e_0"/>
        <vehicle id="f.31" speed="13.878701" pos="85.120675" lane="e_0"/>
        <vehicle id="f.32" speed="11.217410" pos="46.650375" lane="e_0"/>
        <vehicle id="f.33" speed="6.117791" pos="17.085746" lane="e_0"/>
        <vehicle id="f.34" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="f.21" speed="11.777693" pos="427.827913" lane="e_0"/>
        <vehicle id="f.22" speed="11.249070" pos="406.701860" lane="e_0"/>
        <vehicle id="f.23" speed="12.174612" pos="386.240368" lane="e_0"/>
        <vehicle id="f.24" speed="13.431954" pos="359.179832" lane="e_0"/>
        <vehicle id="f.25" speed="13.450358" pos="336.145501" lane="e_0"/>
        <vehicle id="f.26" speed="12.334936" pos="281.263091" lane="e_0"/>
        <vehicle id="f.27" speed="12.428902" pos="238.301798" lane="e_0"/>
        <vehicle id="f.28" speed="13.133577" pos="213.298588" lane="e_0"/>
        <vehicle id="f.29" speed="14.384131" pos="185.254413" lane="e_0"/>
        <vehicle id="f.30" speed="12.628536" pos="138.936643" lane="e_0"/>
        <vehicle id="f.31" speed="14.678795" pos="99.799471" lane="e_0"/>
        <vehicle id="f.32" speed="10.274544" pos="56.924919" lane="e_0"/>
        <vehicle id="f.33" speed="8.244240" pos="25.329986" lane="e_0"/>
        <vehicle id="f.34" speed="2.432627" pos="7.532627" lane="e_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="f.21" speed="11.485418" pos="439.313330" lane="e_0"/>
        <vehicle id="f.22" speed="11.964350" pos="418.666210" lane="e_0"/>
        <vehicle id="f.23" speed="10.922031" pos="397.162398" lane="e_0"/>
        <vehicle id="f.24" speed="13.055242" pos="372.235074" lane="e_0"/>
        <vehicle id="f.25" speed="13.923204" pos="350.068705" lane="e_0"/>
        <vehicle id="f.26" speed="12.928288" pos="294.191379" lane="e_0"/>
        <vehicle id="f.27" speed="11.546495" pos="249.848294" lane="e_0"/>
        <vehicle id="f.28" speed="13.239509" pos="226.538097" lane="e_0"/>
        <vehicle id="f.29" speed="14.166872" pos="199.421285" lane="e_0"/>
        <vehicle id="f.30" speed="12.197205" pos="151.133848" lane="e_0"/>
        <vehicle id="f.31" speed="14.840742" pos="114.640213" lane="e_0"/>
        <vehicle id="f.32" speed="10.771872" pos="67.696791" lane="e_0"/>
        <vehicle id="f.33" speed="9.708588" pos="35.038573" lane="e_0"/>
        <vehicle id="f.34" speed="4.828556" pos="12.361183" lane="e_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="f.21" speed="10.942726" pos="450.256056" lane="e_0"/>
        <vehicle id="f.22" speed="11.548513" pos="430.214723" lane="e_0"/>
        <vehicle id="f.23" speed="12.564436" pos="409.726834" lane="e_0"/>
        <vehicle id="f.24" speed="13.086755" pos="385.321829" lane="e_0"/>
        <vehicle id="f.25" speed="13.209023" pos="363.277727" lane="e_0"/>
        <vehicle id="f.26" speed="11.919475" pos="306.110854" lane="e_0"/>
        <vehicle id="f.27" speed="11.537667" pos="261.385961" lane="e_0"/>
        <vehicle id="f.28" speed="12.857524" pos="239.395621" lane="e_0"/>
        <vehicle id="f.29" speed="13.925970" pos="213.347255" lane="e_0"/>
        <vehicle id="f.30" speed="12.314863" pos="163.448711" lane="e_0"/>
        <vehicle id="f.31" speed="14.707152" pos="129.347365" lane="e_0"/>
        <vehicle id="f.32" speed="10.154892" pos="77.851683" lane="e_0"/>
        <vehicle id="f.33" speed="12.036433" pos="47.075007" lane="e_0"/>
        <vehicle id="f.34" speed="6.730988" pos="19.092171" lane="e_0"/>
        <vehicle id="f.35" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="f.21" speed="11.658246" pos="461.914302" lane="e_0"/>
        <vehicle id="f.22" speed="10.274007" pos="440.488731" lane="e_0"/>
        <vehicle id="f.23" speed="11.398092" pos="421.124926" lane="e_0"/>
        <vehicle id="f.24" speed="13.166349" pos="398.488178" lane="e_0"/>
        <vehicle id="f.25" speed="12.750422" pos="376.028149" lane="e_0"/>
        <vehicle id="f.26" speed="12.060324" pos="318.171178" lane="e_0"/>
        <vehicle id="f.27" speed="12.106141" pos="273.492102" lane="e_0"/>
        <vehicle id="f.28" speed="11.830913" pos="251.226534" lane="e_0"/>
        <vehicle id="f.29" speed="13.839308" pos="227.186563" lane="e_0"/>
        <vehicle id="f.30" speed="12.154654" pos="175.603365" lane="e_0"/>
        <vehicle id="f.31" speed="13.975317" pos="143.322681" lane="e_0"/>
        <vehicle id="f.32" speed="11.355982" pos="89.207665" lane="e_0"/>
        <vehicle id="f.33" speed="13.981212" pos="61.056219" lane="e_0"/>
        <vehicle id="f.34" speed="9.138927" pos="28.231099" lane="e_0"/>
        <vehicle id="f.35" speed="2.271832" pos="7.371832" lane="e_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="f.21" speed="11.966808" pos="473.881110" lane="e_0"/>
        <vehicle id="f.22" speed="11.486334" pos="451.975064" lane="e_0"/>
        <vehicle id="f.23" speed="9.910291" pos="431.035217" lane="e_0"/>
        <vehicle id="f.24" speed="11.480209" pos="409.968386" lane="e_0"/>
        <vehicle id="f.25" speed="12.600159" pos="388.628308" lane="e_0"/>
        <vehicle id="f.26" speed="12.383085" pos="330.554263" lane="e_0"/>
        <vehicle id="f.27" speed="11.611228" pos="285.103330" lane="e_0"/>
        <vehicle id="f.28" speed="12.300536" pos="263.527070" lane="e_0"/>
        <vehicle id="f.29" speed="13.360652" pos="240.547215" lane="e_0"/>
        <vehicle id="f.30" speed="12.952001" pos="188.555367" lane="e_0"/>
        <vehicle id="f.31" speed="13.819650" pos="157.142331" lane="e_0"/>
        <vehicle id="f.32" speed="10.855390" pos="100.063055" lane="e_0"/>
        <vehicle id="f.33" speed="13.568509" pos="74.624728" lane="e_0"/>
        <vehicle id="f.34" speed="11.046525" pos="39.277624" lane="e_0"/>
        <vehicle id="f.35" speed="4.355519" pos="11.727351" lane="e_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="f.21" speed="11.824648" pos="485.705759" lane="e_0"/>
        <vehicle id="f.22" speed="12.643224" pos="464.618288" lane="e_0"/>
        <vehicle id="f.23" speed="11.787155" pos="442.822373" lane="e_0"/>
        <vehicle id="f.24" speed="10.170178" pos="420.138564" lane="e_0"/>
        <vehicle id="f.25" speed="11.776029" pos="400.404337" lane="e_0"/>
        <vehicle id="f.26" speed="12.811297" pos="343.365560" lane="e_0"/>
        <vehicle id="f.27" speed="12.559636" pos="297.662967" lane="e_0"/>
        <vehicle id="f.28" speed="11.699417" pos="275.226487" lane="e_0"/>
        <vehicle id="f.29" speed="12.941273" pos="253.488488" lane="e_0"/>
        <vehicle id="f.30" speed="11.998402" pos="200.553769" lane="e_0"/>
        <vehicle id="f.31" speed="14.672147" pos="171.814477" lane="e_0"/>
        <vehicle id="f.32" speed="11.321060" pos="111.384115" lane="e_0"/>
        <vehicle id="f.33" speed="12.790289" pos="87.415017" lane="e_0"/>
        <vehicle id="f.34" speed="12.950589" pos="52.228213" lane="e_0"/>
        <vehicle id="f.35" speed="6.799828" pos="18.527179" lane="e_0"/>
        <vehicle id="f.36" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="f.21" speed="11.836679" pos="497.542437" lane="e_0"/>
        <vehicle id="f.22" speed="11.254237" pos="475.872525" lane="e_0"/>
        <vehicle id="f.23" speed="12.747983" pos="455.570356" lane="e_0"/>
        <vehicle id="f.24" speed="11.998507" pos="432.137071" lane="e_0"/>
        <vehicle id="f.25" speed="10.241700" pos="410.646037" lane="e_0"/>
        <vehicle id="f.26" speed="12.165433" pos="355.530993" lane="e_0"/>
        <vehicle id="f.27" speed="12.124093" pos="309.787060" lane="e_0"/>
        <vehicle id="f.28" speed="12.325661" pos="287.552149" lane="e_0"/>
        <vehicle id="f.29" speed="11.701808" pos="265.190296" lane="e_0"/>
        <vehicle id="f.30" speed="12.443350" pos="212.997119" lane="e_0"/>
        <vehicle id="f.31" speed="14.060317" pos="185.874795" lane="e_0"/>
        <vehicle id="f.32" speed="11.324030" pos="122.708145" lane="e_0"/>
        <vehicle id="f.33" speed="12.277280" pos="99.692297" lane="e_0"/>
        <vehicle id="f.34" speed="14.852350" pos="67.080563" lane="e_0"/>
        <vehicle id="f.35" speed="8.441959" pos="26.969138" lane="e_0"/>
        <vehicle id="f.36" speed="1.837107" pos="6.937107" lane="e_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="f.22" speed="11.645019" pos="487.517544" lane="e_0"/>
        <vehicle id="f.23" speed="11.007385" pos="466.577741" lane="e_0"/>
        <vehicle id="f.24" speed="12.912143" pos="445.049214" lane="e_0"/>
        <vehicle id="f.25" speed="11.928554" pos="422.574590" lane="e_0"/>
        <vehicle id="f.26" speed="12.882412" pos="368.413405" lane="e_0"/>
        <vehicle id="f.27" speed="12.093325" pos="321.880385" lane="e_0"/>
        <vehicle id="f.28" speed="12.625124" pos="300.177273" lane="e_0"/>
        <vehicle id="f.29" speed="12.732044" pos="277.922340" lane="e_0"/>
        <vehicle id="f.30" speed="12.619318" pos="225.616437" lane="e_0"/>
        <vehicle id="f.31" speed="13.332465" pos="199.207259" lane="e_0"/>
        <vehicle id="f.32" speed="10.597334" pos="133.305478" lane="e_0"/>
        <vehicle id="f.33" speed="11.931147" pos="111.623444" lane="e_0"/>
        <vehicle id="f.34" speed="15.049312" pos="82.129875" lane="e_0"/>
        <vehicle id="f.35" speed="10.724300" pos="37.693438" lane="e_0"/>
        <vehicle id="f.36" speed="3.974181" pos="10.911287" lane="e_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="f.23" speed="10.960477" pos="477.538218" lane="e_0"/>
        <vehicle id="f.24" speed="11.584646" pos="456.633860" lane="e_0"/>
        <vehicle id="f.25" speed="12.786970" pos="435.361560" lane="e_0"/>
        <vehicle id="f.26" speed="11.834467" pos="380.247871" lane="e_0"/>
        <vehicle id="f.27" speed="12.277334" pos="334.157719" lane="e_0"/>
        <vehicle id="f.28" speed="12.786459" pos="312.963732" lane="e_0"/>
        <vehicle id="f.29" speed="13.202410" pos="291.124750" lane="e_0"/>
        <vehicle id="f.30" speed="12.798392" pos="238.414829" lane="e_0"/>
        <vehicle id="f.31" speed="14.212987" pos="213.420246" lane="e_0"/>
        <vehicle id="f.32" speed="10.962062" pos="144.267541" lane="e_0"/>
        <vehicle id="f.33" speed="11.472155" pos="123.095600" lane="e_0"/>
        <vehicle id="f.34" speed="14.204563" pos="96.334438" lane="e_0"/>
        <vehicle id="f.35" speed="13.115414" pos="50.808852" lane="e_0"/>
        <vehicle id="f.36" speed="5.468118" pos="16.379405" lane="e_0"/>
        <vehicle id="f.37" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="f.23" speed="13.317940" pos="490.856157" lane="e_0"/>
        <vehicle id="f.24" speed="11.660517" pos="468.294376" lane="e_0"/>
        <vehicle id="f.25" speed="11.942907" pos="447.304467" lane="e_0"/>
        <vehicle id="f.26" speed="12.000642" pos="392.248513" lane="e_0"/>
        <vehicle id="f.27" speed="12.360343" pos="346.518062" lane="e_0"/>
        <vehicle id="f.28" speed="12.676869" pos="325.640601" lane="e_0"/>
        <vehicle id="f.29" speed="12.137838" pos="303.262588" lane="e_0"/>
        <vehicle id="f.30" speed="11.996317" pos="250.411146" lane="e_0"/>
        <vehicle id="f.31" speed="14.043288" pos="227.463534" lane="e_0"/>
        <vehicle id="f.32" speed="11.369900" pos="155.637440" lane="e_0"/>
        <vehicle id="f.33" speed="11.183157" pos="134.278757" lane="e_0"/>
        <vehicle id="f.34" speed="13.902403" pos="110.236841" lane="e_0"/>
        <vehicle id="f.35" speed="15.181898" pos="65.990750" lane="e_0"/>
        <vehicle id="f.36" speed="7.162068" pos="23.541474" lane="e_0"/>
        <vehicle id="f.37" speed="1.322908" pos="6.422908" lane="e_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="f.24" speed="13.327649" pos="481.622026" lane="e_0"/>
        <vehicle id="f.25" speed="11.104387" pos="458.408855" lane="e_0"/>
        <vehicle id="f.26" speed="12.531054" pos="404.779567" lane="e_0"/>
        <vehicle id="f.27" speed="11.836931" pos="358.354993" lane="e_0"/>
        <vehicle id="f.28" speed="11.438738" pos="337.079338" lane="e_0"/>
        <vehicle id="f.29" speed="12.217636" pos="315.480224" lane="e_0"/>
        <vehicle id="f.30" speed="11.966166" pos="262.377312" lane="e_0"/>
        <vehicle id="f.31" speed="13.139525" pos="240.603059" lane="e_0"/>
        <vehicle id="f.32" speed="10.374832" pos="166.012273" lane="e_0"/>
        <vehicle id="f.33" speed="10.931574" pos="145.210331" lane="e_0"/>
        <vehicle id="f.34" speed="12.633803" pos="122.870644" lane="e_0"/>
        <vehicle id="f.35" speed="15.335527" pos="81.326277" lane="e_0"/>
        <vehicle id="f.36" speed="9.539914" pos="33.081388" lane="e_0"/>
        <vehicle id="f.37" speed="2.983143" pos="9.406051" lane="e_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="f.24" speed="12.604064" pos="494.226090" lane="e_0"/>
        <vehicle id="f.25" speed="12.637268" pos="471.046122" lane="e_0"/>
        <vehicle id="f.26" speed="11.840077" pos="416.619644" lane="e_0"/>
        <vehicle id="f.27" speed="11.651735" pos="370.006728" lane="e_0"/>
        <vehicle id="f.28" speed="11.759047" pos="348.838386" lane="e_0"/>
        <vehicle id="f.29" speed="11.629649" pos="327.109873" lane="e_0"/>
        <vehicle id="f.30" speed="12.348229" pos="274.725540" lane="e_0"/>
        <vehicle id="f.31" speed="12.115589" pos="252.718648" lane="e_0"/>
        <vehicle id="f.32" speed="11.073053" pos="177.085326" lane="e_0"/>
        <vehicle id="f.33" speed="10.260045" pos="155.470376" lane="e_0"/>
        <vehicle id="f.34" speed="11.233604" pos="134.104248" lane="e_0"/>
        <vehicle id="f.35" speed="15.706899" pos="97.033176" lane="e_0"/>
        <vehicle id="f.36" speed="11.896757" pos="44.978145" lane="e_0"/>
        <vehicle id="f.37" speed="4.324751" pos="13.730801" lane="e_0"/>
        <vehicle id="f.38" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="f.25" speed="12.672536" pos="483.718658" lane="e_0"/>
        <vehicle id="f.26" speed="12.495199" pos="429.114842" lane="e_0"/>
        <vehicle id="f.27" speed="12.326370" pos="382.333098" lane="e_0"/>
        <vehicle id="f.28" speed="11.663710" pos="360.502096" lane="e_0"/>
        <vehicle id="f.29" speed="11.624748" pos="338.734621" lane="e_0"/>
        <vehicle id="f.30" speed="12.776192" pos="287.501733" lane="e_0"/>
        <vehicle id="f.31" speed="12.378658" pos="265.097306" lane="e_0"/>
        <vehicle id="f.32" speed="11.287738" pos="188.373064" lane="e_0"/>
        <vehicle id="f.33" speed="11.167286" pos="166.637662" lane="e_0"/>
        <vehicle id="f.34" speed="10.667933" pos="144.772181" lane="e_0"/>
        <vehicle id="f.35" speed="14.975387" pos="112.008563" lane="e_0"/>
        <vehicle id="f.36" speed="14.121538" pos="59.099683" lane="e_0"/>
        <vehicle id="f.37" speed="6.811273" pos="20.542075" lane="e_0"/>
        <vehicle id="f.38" speed="0.801459" pos="5.901459" lane="e_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="f.25" speed="14.315485" pos="498.034143" lane="e_0"/>
        <vehicle id="f.26" speed="12.847594" pos="441.962437" lane="e_0"/>
        <vehicle id="f.27" speed="11.374110" pos="393.707208" lane="e_0"/>
        <vehicle id="f.28" speed="12.368765" pos="372.870861" lane="e_0"/>
        <vehicle id="f.29" speed="12.114464" pos="350.849084" lane="e_0"/>
        <vehicle id="f.30" speed="12.398959" pos="299.900691" lane="e_0"/>
        <vehicle id="f.31" speed="12.713222" pos="277.810528" lane="e_0"/>
        <vehicle id="f.32" speed="11.369655" pos="199.742720" lane="e_0"/>
        <vehicle id="f.33" speed="11.789960" pos="178.427622" lane="e_0"/>
        <vehicle id="f.34" speed="11.795432" pos="156.567613" lane="e_0"/>
        <vehicle id="f.35" speed="14.434073" pos="126.442636" lane="e_0"/>
        <vehicle id="f.36" speed="14.575052" pos="73.674735" lane="e_0"/>
        <vehicle id="f.37" speed="8.698089" pos="29.240164" lane="e_0"/>
        <vehicle id="f.38" speed="3.319072" pos="9.220531" lane="e_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="f.26" speed="11.761318" pos="453.723755" lane="e_0"/>
        <vehicle id="f.27" speed="12.323479" pos="406.030687" lane="e_0"/>
        <vehicle id="f.28" speed="11.608796" pos="384.479657" lane="e_0"/>
        <vehicle id="f.29" speed="12.196159" pos="363.045244" lane="e_0"/>
        <vehicle id="f.30" speed="12.038488" pos="311.939180" lane="e_0"/>
        <vehicle id="f.31" speed="13.014798" pos="290.825327" lane="e_0"/>
        <vehicle id="f.32" speed="11.105993" pos="210.848713" lane="e_0"/>
        <vehicle id="f.33" speed="12.003997" pos="190.431619" lane="e_0"/>
        <vehicle id="f.34" speed="11.760356" pos="168.327969" lane="e_0"/>
        <vehicle id="f.35" speed="14.925187" pos="141.367822" lane="e_0"/>
        <vehicle id="f.36" speed="13.761495" pos="87.436230" lane="e_0"/>
        <vehicle id="f.37" speed="11.146384" pos="40.386548" lane="e_0"/>
        <vehicle id="f.38" speed="5.144742" pos="14.365273" lane="e_0"/>
        <vehicle id="f.39" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="f.26" speed="12.433150" pos="466.156905" lane="e_0"/>
        <vehicle id="f.27" speed="11.972680" pos="418.003367" lane="e_0"/>
        <vehicle id="f.28" speed="12.111064" pos="396.590721" lane="e_0"/>
        <vehicle id="f.29" speed="11.848275" pos="374.893519" lane="e_0"/>
        <vehicle id="f.30" speed="12.058749" pos="323.997928" lane="e_0"/>
        <vehicle id="f.31" speed="12.109748" pos="302.935074" lane="e_0"/>
        <vehicle id="f.32" speed="11.298317" pos="222.147030" lane="e_0"/>
        <vehicle id="f.33" speed="10.500972" pos="200.932591" lane="e_0"/>
        <vehicle id="f.34" speed="11.764269" pos="180.092238" lane="e_0"/>
        <vehicle id="f.35" speed="13.040159" pos="154.407982" lane="e_0"/>
        <vehicle id="f.36" speed="13.780024" pos="101.216254" lane="e_0"/>
        <vehicle id="f.37" speed="12.491849" pos="52.878398" lane="e_0"/>
        <vehicle id="f.38" speed="7.213668" pos="21.578941" lane="e_0"/>
        <vehicle id="f.39" speed="2.259298" pos="7.359298" lane="e_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="f.26" speed="11.835447" pos="477.992351" lane="e_0"/>
        <vehicle id="f.27" speed="11.635601" pos="429.638969" lane="e_0"/>
        <vehicle id="f.28" speed="11.330794" pos="407.921515" lane="e_0"/>
        <vehicle id="f.29" speed="11.586267" pos="386.479786" lane="e_0"/>
        <vehicle id="f.30" speed="12.824823" pos="336.822751" lane="e_0"/>
        <vehicle id="f.31" speed="12.324181" pos="315.259255" lane="e_0"/>
        <vehicle id="f.32" speed="10.944029" pos="233.091058" lane="e_0"/>
        <vehicle id="f.33" speed="12.016912" pos="212.949504" lane="e_0"/>
        <vehicle id="f.34" speed="10.242715" pos="190.334953" lane="e_0"/>
        <vehicle id="f.35" speed="12.839492" pos="167.247473" lane="e_0"/>
        <vehicle id="f.36" speed="13.811715" pos="115.027969" lane="e_0"/>
        <vehicle id="f.37" speed="14.065481" pos="66.943879" lane="e_0"/>
        <vehicle id="f.38" speed="9.751145" pos="31.330086" lane="e_0"/>
        <vehicle id="f.39" speed="3.764920" pos="11.124218" lane="e_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="f.26" speed="12.032297" pos="490.024648" lane="e_0"/>
        <vehicle id="f.27" speed="12.404025" pos="442.042994" lane="e_0"/>
        <vehicle id="f.28" speed="11.419562" pos="419.341077" lane="e_0"/>
        <vehicle id="f.29" speed="11.166925" pos="397.646711" lane="e_0"/>
        <vehicle id="f.30" speed="12.115672" pos="348.938423" lane="e_0"/>
        <vehicle id="f.31" speed="12.975265" pos="328.234520" lane="e_0"/>
        <vehicle id="f.32" speed="10.397628" pos="243.488686" lane="e_0"/>
        <vehicle id="f.33" speed="11.296785" pos="224.246288" lane="e_0"/>
        <vehicle id="f.34" speed="11.770042" pos="202.104995" lane="e_0"/>
        <vehicle id="f.35" speed="11.810424" pos="179.057898" lane="e_0"/>
        <vehicle id="f.36" speed="14.507465" pos="129.535434" lane="e_0"/>
        <vehicle id="f.37" speed="13.753349" pos="80.697228" lane="e_0"/>
        <vehicle id="f.38" speed="12.044746" pos="43.374831" lane="e_0"/>
        <vehicle id="f.39" speed="5.500164" pos="16.624382" lane="e_0"/>
        <vehicle id="f.40" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="f.27" speed="11.905744" pos="453.948738" lane="e_0"/>
        <vehicle id="f.28" speed="12.156096" pos="431.497173" lane="e_0"/>
        <vehicle id="f.29" speed="11.877684" pos="409.524395" lane="e_0"/>
        <vehicle id="f.30" speed="12.680269" pos="361.618693" lane="e_0"/>
        <vehicle id="f.31" speed="11.337722" pos="339.572242" lane="e_0"/>
        <vehicle id="f.32" speed="10.672227" pos="254.160914" lane="e_0"/>
        <vehicle id="f.33" speed="10.335372" pos="234.581661" lane="e_0"/>
        <vehicle id="f.34" speed="11.523411" pos="213.628406" lane="e_0"/>
        <vehicle id="f.35" speed="11.967148" pos="191.025046" lane="e_0"/>
        <vehicle id="f.36" speed="14.162258" pos="143.697692" lane="e_0"/>
        <vehicle id="f.37" speed="14.241421" pos="94.938648" lane="e_0"/>
        <vehicle id="f.38" speed="13.716828" pos="57.091660" lane="e_0"/>
        <vehicle id="f.39" speed="7.610136" pos="24.234518" lane="e_0"/>
        <vehicle id="f.40" speed="1.430432" pos="6.530432" lane="e_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="f.27" speed="11.984245" pos="465.932983" lane="e_0"/>
        <vehicle id="f.28" speed="12.109352" pos="443.606525" lane="e_0"/>
        <vehicle id="f.29" speed="12.536199" pos="422.060594" lane="e_0"/>
        <vehicle id="f.30" speed="12.389610" pos="374.008302" lane="e_0"/>
        <vehicle id="f.31" speed="12.330104" pos="351.902346" lane="e_0"/>
        <vehicle id="f.32" speed="10.866658" pos="265.027571" lane="e_0"/>
        <vehicle id="f.33" speed="10.487366" pos="245.069027" lane="e_0"/>
        <vehicle id="f.34" speed="10.623601" pos="224.252007" lane="e_0"/>
        <vehicle id="f.35" speed="12.414518" pos="203.439563" lane="e_0"/>
        <vehicle id="f.36" speed="14.287820" pos="157.985511" lane="e_0"/>
        <vehicle id="f.37" speed="13.642849" pos="108.581497" lane="e_0"/>
        <vehicle id="f.38" speed="14.158913" pos="71.250573" lane="e_0"/>
        <vehicle id="f.39" speed="9.711078" pos="33.945596" lane="e_0"/>
        <vehicle id="f.40" speed="3.339018" pos="9.869450" lane="e_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="f.27" speed="11.879110" pos="477.812093" lane="e_0"/>
        <vehicle id="f.28" speed="12.844711" pos="456.451236" lane="e_0"/>
        <vehicle id="f.29" speed="11.576131" pos="433.636725" lane="e_0"/>
        <vehicle id="f.30" speed="12.793592" pos="386.801894" lane="e_0"/>
        <vehicle id="f.31" speed="12.316549" pos="364.218895" lane="e_0"/>
        <vehicle id="f.32" speed="10.731322" pos="275.758893" lane="e_0"/>
        <vehicle id="f.33" speed="11.244986" pos="256.314013" lane="e_0"/>
        <vehicle id="f.34" speed="10.869264" pos="235.121271" lane="e_0"/>
        <vehicle id="f.35" speed="10.297767" pos="213.737330" lane="e_0"/>
        <vehicle id="f.36" speed="14.317130" pos="172.302642" lane="e_0"/>
        <vehicle id="f.37" speed="13.996276" pos="122.577773" lane="e_0"/>
        <vehicle id="f.38" speed="13.718126" pos="84.968699" lane="e_0"/>
        <vehicle id="f.39" speed="11.875700" pos="45.821296" lane="e_0"/>
        <vehicle id="f.40" speed="5.037185" pos="14.906635" lane="e_0"/>
        <vehicle id="f.41" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="f.27" speed="12.404675" pos="490.216768" lane="e_0"/>
        <vehicle id="f.28" speed="12.322609" pos="468.773846" lane="e_0"/>
        <vehicle id="f.29" speed="12.593501" pos="446.230226" lane="e_0"/>
        <vehicle id="f.30" speed="11.949107" pos="398.751002" lane="e_0"/>
        <vehicle id="f.31" speed="12.736201" pos="376.955097" lane="e_0"/>
        <vehicle id="f.32" speed="10.792975" pos="286.551869" lane="e_0"/>
        <vehicle id="f.33" speed="10.442009" pos="266.756021" lane="e_0"/>
        <vehicle id="f.34" speed="11.096672" pos="246.217943" lane="e_0"/>
        <vehicle id="f.35" speed="10.711763" pos="224.449093" lane="e_0"/>
        <vehicle id="f.36" speed="14.004695" pos="186.307337" lane="e_0"/>
        <vehicle id="f.37" speed="13.787120" pos="136.364893" lane="e_0"/>
        <vehicle id="f.38" speed="13.370840" pos="98.339539" lane="e_0"/>
        <vehicle id="f.39" speed="12.530230" pos="58.351526" lane="e_0"/>
        <vehicle id="f.40" speed="6.659061" pos="21.565695" lane="e_0"/>
        <vehicle id="f.41" speed="2.194761" pos="7.294761" lane="e_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="f.28" speed="12.594055" pos="481.367901" lane="e_0"/>
        <vehicle id="f.29" speed="12.217136" pos="458.447362" lane="e_0"/>
        <vehicle id="f.30" speed="12.124195" pos="410.875196" lane="e_0"/>
        <vehicle id="f.31" speed="12.544973" pos="389.500070" lane="e_0"/>
        <vehicle id="f.32" speed="11.393434" pos="297.945302" lane="e_0"/>
        <vehicle id="f.33" speed="11.027691" pos="277.783713" lane="e_0"/>
        <vehicle id="f.34" speed="10.566175" pos="256.784119" lane="e_0"/>
        <vehicle id="f.35" speed="11.225448" pos="235.674541" lane="e_0"/>
        <vehicle id="f.36" speed="13.758595" pos="200.065931" lane="e_0"/>
        <vehicle id="f.37" speed="14.170120" pos="150.535013" lane="e_0"/>
        <vehicle id="f.38" speed="13.528045" pos="111.867583" lane="e_0"/>
        <vehicle id="f.39" speed="11.746381" pos="70.097907" lane="e_0"/>
        <vehicle id="f.40" speed="8.814354" pos="30.380050" lane="e_0"/>
        <vehicle id="f.41" speed="4.660970" pos="11.955732" lane="e_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="f.28" speed="12.797364" pos="494.165264" lane="e_0"/>
        <vehicle id="f.29" speed="12.829487" pos="471.276848" lane="e_0"/>
        <vehicle id="f.30" speed="12.947504" pos="423.822700" lane="e_0"/>
        <vehicle id="f.31" speed="12.215037" pos="401.715107" lane="e_0"/>
        <vehicle id="f.32" speed="10.336638" pos="308.281940" lane="e_0"/>
        <vehicle id="f.33" speed="11.221719" pos="289.005432" lane="e_0"/>
        <vehicle id="f.34" speed="11.685590" pos="268.469709" lane="e_0"/>
        <vehicle id="f.35" speed="10.795164" pos="246.469705" lane="e_0"/>
        <vehicle id="f.36" speed="14.233318" pos="214.299249" lane="e_0"/>
        <vehicle id="f.37" speed="14.159321" pos="164.694334" lane="e_0"/>
        <vehicle id="f.38" speed="13.631356" pos="125.498939" lane="e_0"/>
        <vehicle id="f.39" speed="12.025588" pos="82.123495" lane="e_0"/>
        <vehicle id="f.40" speed="11.219462" pos="41.599511" lane="e_0"/>
        <vehicle id="f.41" speed="6.628706" pos="18.584438" lane="e_0"/>
        <vehicle id="f.42" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="f.29" speed="13.088894" pos="484.365742" lane="e_0"/>
        <vehicle id="f.30" speed="12.152397" pos="435.975097" lane="e_0"/>
        <vehicle id="f.31" speed="12.496954" pos="414.212061" lane="e_0"/>
        <vehicle id="f.32" speed="10.500979" pos="318.782919" lane="e_0"/>
        <vehicle id="f.33" speed="10.800398" pos="299.805829" lane="e_0"/>
        <vehicle id="f.34" speed="10.992562" pos="279.462270" lane="e_0"/>
        <vehicle id="f.35" speed="11.845419" pos="258.315124" lane="e_0"/>
        <vehicle id="f.36" speed="13.847658" pos="228.146907" lane="e_0"/>
        <vehicle id="f.37" speed="14.077135" pos="178.771469" lane="e_0"/>
        <vehicle id="f.38" speed="13.962298" pos="139.461237" lane="e_0"/>
        <vehicle id="f.39" speed="11.796374" pos="93.919869" lane="e_0"/>
        <vehicle id="f.40" speed="11.612505" pos="53.212017" lane="e_0"/>
        <vehicle id="f.41" speed="8.449968" pos="27.034405" lane="e_0"/>
        <vehicle id="f.42" speed="2.150595" pos="7.250595" lane="e_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="f.29" speed="13.908305" pos="498.274047" lane="e_0"/>
        <vehicle id="f.30" speed="12.855248" pos="448.830345" lane="e_0"/>
        <vehicle id="f.31" speed="11.608813" pos="425.820873" lane="e_0"/>
        <vehicle id="f.32" speed="10.256040" pos="329.038959" lane="e_0"/>
        <vehicle id="f.33" speed="10.380734" pos="310.186563" lane="e_0"/>
        <vehicle id="f.34" speed="10.722709" pos="290.184979" lane="e_0"/>
        <vehicle id="f.35" speed="11.581533" pos="269.896658" lane="e_0"/>
        <vehicle id="f.36" speed="14.228684" pos="242.375591" lane="e_0"/>
        <vehicle id="f.37" speed="14.261620" pos="193.033089" lane="e_0"/>
        <vehicle id="f.38" speed="14.067232" pos="153.528470" lane="e_0"/>
        <vehicle id="f.39" speed="12.353099" pos="106.272968" lane="e_0"/>
        <vehicle id="f.40" speed="10.708376" pos="63.920392" lane="e_0"/>
        <vehicle id="f.41" speed="10.250532" pos="37.284937" lane="e_0"/>
        <vehicle id="f.42" speed="4.551238" pos="11.801834" lane="e_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="f.30" speed="12.329226" pos="461.159571" lane="e_0"/>
        <vehicle id="f.31" speed="13.498891" pos="439.319764" lane="e_0"/>
        <vehicle id="f.32" speed="10.779371" pos="339.818330" lane="e_0"/>
        <vehicle id="f.33" speed="10.490126" pos="320.676689" lane="e_0"/>
        <vehicle id="f.34" speed="10.292460" pos="300.477439" lane="e_0"/>
        <vehicle id="f.35" speed="11.078093" pos="280.974751" lane="e_0"/>
        <vehicle id="f.36" speed="14.147240" pos="256.522831" lane="e_0"/>
        <vehicle id="f.37" speed="13.868372" pos="206.901461" lane="e_0"/>
        <vehicle id="f.38" speed="13.534079" pos="167.062549" lane="e_0"/>
        <vehicle id="f.39" speed="11.956555" pos="118.229523" lane="e_0"/>
        <vehicle id="f.40" speed="10.728090" pos="74.648482" lane="e_0"/>
        <vehicle id="f.41" speed="12.717656" pos="50.002593" lane="e_0"/>
        <vehicle id="f.42" speed="6.416565" pos="18.218399" lane="e_0"/>
        <vehicle id="f.43" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="f.30" speed="11.896949" pos="473.056520" lane="e_0"/>
        <vehicle id="f.31" speed="12.093440" pos="451.413205" lane="e_0"/>
        <vehicle id="f.32" speed="10.409916" pos="350.228246" lane="e_0"/>
        <vehicle id="f.33" speed="9.867212" pos="330.543901" lane="e_0"/>
        <vehicle id="f.34" speed="11.196238" pos="311.673677" lane="e_0"/>
        <vehicle id="f.35" speed="9.942793" pos="290.917543" lane="e_0"/>
        <vehicle id="f.36" speed="12.188924" pos="268.711755" lane="e_0"/>
        <vehicle id="f.37" speed="14.613995" pos="221.515456" lane="e_0"/>
        <vehicle id="f.38" speed="13.665219" pos="180.727768" lane="e_0"/>
        <vehicle id="f.39" speed="11.978232" pos="130.207755" lane="e_0"/>
        <vehicle id="f.40" speed="11.453078" pos="86.101560" lane="e_0"/>
        <vehicle id="f.41" speed="12.078294" pos="62.080887" lane="e_0"/>
        <vehicle id="f.42" speed="8.926967" pos="27.145366" lane="e_0"/>
        <vehicle id="f.43" speed="2.048630" pos="7.148630" lane="e_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="f.30" speed="12.990808" pos="486.047328" lane="e_0"/>
        <vehicle id="f.31" speed="11.688027" pos="463.101232" lane="e_0"/>
        <vehicle id="f.32" speed="11.301505" pos="361.529751" lane="e_0"/>
        <vehicle id="f.33" speed="9.786382" pos="340.330283" lane="e_0"/>
        <vehicle id="f.34" speed="9.275311" pos="320.948988" lane="e_0"/>
        <vehicle id="f.35" speed="10.679297" pos="301.596841" lane="e_0"/>
        <vehicle id="f.36" speed="10.346233" pos="279.057988" lane="e_0"/>
        <vehicle id="f.37" speed="14.226205" pos="235.741661" lane="e_0"/>
        <vehicle id="f.38" speed="14.508186" pos="195.235954" lane="e_0"/>
        <vehicle id="f.39" speed="12.580198" pos="142.787953" lane="e_0"/>
        <vehicle id="f.40" speed="11.633166" pos="97.734727" lane="e_0"/>
        <vehicle id="f.41" speed="11.861650" pos="73.942536" lane="e_0"/>
        <vehicle id="f.42" speed="11.311791" pos="38.457157" lane="e_0"/>
        <vehicle id="f.43" speed="3.558063" pos="10.706693" lane="e_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="f.30" speed="12.849108" pos="498.896436" lane="e_0"/>
        <vehicle id="f.31" speed="13.569616" pos="476.670848" lane="e_0"/>
        <vehicle id="f.32" speed="10.348288" pos="371.878039" lane="e_0"/>
        <vehicle id="f.33" speed="10.903398" pos="351.233681" lane="e_0"/>
        <vehicle id="f.34" speed="10.052563" pos="331.001550" lane="e_0"/>
        <vehicle id="f.35" speed="9.003058" pos="310.599898" lane="e_0"/>
        <vehicle id="f.36" speed="11.727272" pos="290.785260" lane="e_0"/>
        <vehicle id="f.37" speed="14.137807" pos="249.879467" lane="e_0"/>
        <vehicle id="f.38" speed="14.372226" pos="209.608180" lane="e_0"/>
        <vehicle id="f.39" speed="11.958749" pos="154.746702" lane="e_0"/>
        <vehicle id="f.40" speed="11.149581" pos="108.884308" lane="e_0"/>
        <vehicle id="f.41" speed="12.667137" pos="86.609674" lane="e_0"/>
        <vehicle id="f.42" speed="12.505165" pos="50.962321" lane="e_0"/>
        <vehicle id="f.43" speed="6.086872" pos="16.793565" lane="e_0"/>
        <vehicle id="f.44" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="f.31" speed="13.038511" pos="489.709360" lane="e_0"/>
        <vehicle id="f.32" speed="11.169772" pos="383.047811" lane="e_0"/>
        <vehicle id="f.33" speed="10.236268" pos="361.469949" lane="e_0"/>
        <vehicle id="f.34" speed="10.488515" pos="341.490066" lane="e_0"/>
        <vehicle id="f.35" speed="10.995904" pos="321.595802" lane="e_0"/>
        <vehicle id="f.36" speed="9.321747" pos="300.107006" lane="e_0"/>
        <vehicle id="f.37" speed="14.378747" pos="264.258214" lane="e_0"/>
        <vehicle id="f.38" speed="14.519293" pos="224.127472" lane="e_0"/>
        <vehicle id="f.39" speed="12.209788" pos="166.956489" lane="e_0"/>
        <vehicle id="f.40" speed="11.400988" pos="120.285296" lane="e_0"/>
        <vehicle id="f.41" speed="11.658985" pos="98.268658" lane="e_0"/>
        <vehicle id="f.42" speed="11.875688" pos="62.838010" lane="e_0"/>
        <vehicle id="f.43" speed="7.491060" pos="24.284625" lane="e_0"/>
        <vehicle id="f.44" speed="1.400152" pos="6.500152" lane="e_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="f.32" speed="10.831616" pos="393.879427" lane="e_0"/>
        <vehicle id="f.33" speed="11.687763" pos="373.157712" lane="e_0"/>
        <vehicle id="f.34" speed="10.358719" pos="351.848785" lane="e_0"/>
        <vehicle id="f.35" speed="10.164680" pos="331.760482" lane="e_0"/>
        <vehicle id="f.36" speed="10.727755" pos="310.834762" lane="e_0"/>
        <vehicle id="f.37" speed="14.224413" pos="278.482627" lane="e_0"/>
        <vehicle id="f.38" speed="13.904651" pos="238.032124" lane="e_0"/>
        <vehicle id="f.39" speed="12.435421" pos="179.391910" lane="e_0"/>
        <vehicle id="f.40" speed="11.897143" pos="132.182439" lane="e_0"/>
        <vehicle id="f.41" speed="11.851033" pos="110.119692" lane="e_0"/>
        <vehicle id="f.42" speed="11.811688" pos="74.649697" lane="e_0"/>
        <vehicle id="f.43" speed="9.907946" pos="34.192571" lane="e_0"/>
        <vehicle id="f.44" speed="3.677457" pos="10.177609" lane="e_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="f.32" speed="11.207723" pos="405.087150" lane="e_0"/>
        <vehicle id="f.33" speed="10.877061" pos="384.034773" lane="e_0"/>
        <vehicle id="f.34" speed="11.746606" pos="363.595391" lane="e_0"/>
        <vehicle id="f.35" speed="10.886413" pos="342.646895" lane="e_0"/>
        <vehicle id="f.36" speed="10.706757" pos="321.541519" lane="e_0"/>
        <vehicle id="f.37" speed="14.768253" pos="293.250880" lane="e_0"/>
        <vehicle id="f.38" speed="13.478540" pos="251.510664" lane="e_0"/>
        <vehicle id="f.39" speed="12.322492" pos="191.714402" lane="e_0"/>
        <vehicle id="f.40" speed="11.468732" pos="143.651171" lane="e_0"/>
        <vehicle id="f.41" speed="11.770700" pos="121.890392" lane="e_0"/>
        <vehicle id="f.42" speed="12.243497" pos="86.893195" lane="e_0"/>
        <vehicle id="f.43" speed="11.131723" pos="45.324294" lane="e_0"/>
        <vehicle id="f.44" speed="5.455514" pos="15.633123" lane="e_0"/>
        <vehicle id="f.45" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="f.32" speed="11.150900" pos="416.238049" lane="e_0"/>
        <vehicle id="f.33" speed="11.971918" pos="396.006691" lane="e_0"/>
        <vehicle id="f.34" speed="11.287683" pos="374.883074" lane="e_0"/>
        <vehicle id="f.35" speed="11.450971" pos="354.097866" lane="e_0"/>
        <vehicle id="f.36" speed="11.122675" pos="332.664193" lane="e_0"/>
        <vehicle id="f.37" speed="13.694341" pos="306.945222" lane="e_0"/>
        <vehicle id="f.38" speed="13.399636" pos="264.910300" lane="e_0"/>
        <vehicle id="f.39" speed="11.478016" pos="203.192418" lane="e_0"/>
        <vehicle id="f.40" speed="11.343158" pos="154.994330" lane="e_0"/>
        <vehicle id="f.41" speed="12.205820" pos="134.096211" lane="e_0"/>
        <vehicle id="f.42" speed="12.273765" pos="99.166960" lane="e_0"/>
        <vehicle id="f.43" speed="10.953575" pos="56.277869" lane="e_0"/>
        <vehicle id="f.44" speed="6.936692" pos="22.569815" lane="e_0"/>
        <vehicle id="f.45" speed="2.489045" pos="7.589045" lane="e_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="f.32" speed="10.741435" pos="426.979485" lane="e_0"/>
        <vehicle id="f.33" speed="10.381449" pos="406.388140" lane="e_0"/>
        <vehicle id="f.34" speed="12.282349" pos="387.165423" lane="e_0"/>
        <vehicle id="f.35" speed="11.300337" pos="365.398203" lane="e_0"/>
        <vehicle id="f.36" speed="11.888730" pos="344.552924" lane="e_0"/>
        <vehicle id="f.37" speed="12.713773" pos="319.658995" lane="e_0"/>
        <vehicle id="f.38" speed="14.264922" pos="279.175222" lane="e_0"/>
        <vehicle id="f.39" speed="12.640208" pos="215.832625" lane="e_0"/>
        <vehicle id="f.40" speed="11.423330" pos="166.417660" lane="e_0"/>
        <vehicle id="f.41" speed="11.052863" pos="145.149074" lane="e_0"/>
        <vehicle id="f.42" speed="12.443436" pos="111.610396" lane="e_0"/>
        <vehicle id="f.43" speed="11.219709" pos="67.497578" lane="e_0"/>
        <vehicle id="f.44" speed="8.496975" pos="31.066790" lane="e_0"/>
        <vehicle id="f.45" speed="3.921575" pos="11.510620" lane="e_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="f.32" speed="10.982823" pos="437.962308" lane="e_0"/>
        <vehicle id="f.33" speed="11.257724" pos="417.645864" lane="e_0"/>
        <vehicle id="f.34" speed="10.219504" pos="397.384927" lane="e_0"/>
        <vehicle id="f.35" speed="12.695746" pos="378.093949" lane="e_0"/>
        <vehicle id="f.36" speed="11.169183" pos="355.722106" lane="e_0"/>
        <vehicle id="f.37" speed="13.620083" pos="333.279078" lane="e_0"/>
        <vehicle id="f.38" speed="14.176796" pos="293.352019" lane="e_0"/>
        <vehicle id="f.39" speed="12.113720" pos="227.946345" lane="e_0"/>
        <vehicle id="f.40" speed="10.852310" pos="177.269970" lane="e_0"/>
        <vehicle id="f.41" speed="11.470455" pos="156.619530" lane="e_0"/>
        <vehicle id="f.42" speed="12.234572" pos="123.844968" lane="e_0"/>
        <vehicle id="f.43" speed="11.407165" pos="78.904742" lane="e_0"/>
        <vehicle id="f.44" speed="10.714717" pos="41.781508" lane="e_0"/>
        <vehicle id="f.45" speed="5.513389" pos="17.024009" lane="e_0"/>
        <vehicle id="f.46" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="f.32" speed="10.508749" pos="448.471057" lane="e_0"/>
        <vehicle id="f.33" speed="11.004421" pos="428.650285" lane="e_0"/>
        <vehicle id="f.34" speed="11.072519" pos="408.457446" lane="e_0"/>
        <vehicle id="f.35" speed="10.061288" pos="388.155237" lane="e_0"/>
        <vehicle id="f.36" speed="12.725985" pos="368.448092" lane="e_0"/>
        <vehicle id="f.37" speed="11.853807" pos="345.132884" lane="e_0"/>
        <vehicle id="f.38" speed="14.042426" pos="307.394444" lane="e_0"/>
        <vehicle id="f.39" speed="12.206415" pos="240.152760" lane="e_0"/>
        <vehicle id="f.40" speed="11.293728" pos="188.563698" lane="e_0"/>
        <vehicle id="f.41" speed="10.890487" pos="167.510017" lane="e_0"/>
        <vehicle id="f.42" speed="12.003299" pos="135.848267" lane="e_0"/>
        <vehicle id="f.43" speed="11.290774" pos="90.195516" lane="e_0"/>
        <vehicle id="f.44" speed="13.180841" pos="54.962349" lane="e_0"/>
        <vehicle id="f.45" speed="7.876882" pos="24.900892" lane="e_0"/>
        <vehicle id="f.46" speed="2.165328" pos="7.265328" lane="e_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="f.32" speed="10.316705" pos="458.787761" lane="e_0"/>
        <vehicle id="f.33" speed="11.014269" pos="439.664554" lane="e_0"/>
        <vehicle id="f.34" speed="10.336943" pos="418.794390" lane="e_0"/>
        <vehicle id="f.35" speed="10.669529" pos="398.824766" lane="e_0"/>
        <vehicle id="f.36" speed="10.290938" pos="378.739030" lane="e_0"/>
        <vehicle id="f.37" speed="13.337552" pos="358.470436" lane="e_0"/>
        <vehicle id="f.38" speed="14.315872" pos="321.710316" lane="e_0"/>
        <vehicle id="f.39" speed="11.560747" pos="251.713508" lane="e_0"/>
        <vehicle id="f.40" speed="11.102645" pos="199.666343" lane="e_0"/>
        <vehicle id="f.41" speed="11.362161" pos="178.872178" lane="e_0"/>
        <vehicle id="f.42" speed="12.466908" pos="148.315175" lane="e_0"/>
        <vehicle id="f.43" speed="10.451611" pos="100.647127" lane="e_0"/>
        <vehicle id="f.44" speed="15.525187" pos="70.487536" lane="e_0"/>
        <vehicle id="f.45" speed="9.204272" pos="34.105163" lane="e_0"/>
        <vehicle id="f.46" speed="4.562330" pos="11.827658" lane="e_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="f.32" speed="10.345300" pos="469.133062" lane="e_0"/>
        <vehicle id="f.33" speed="9.821108" pos="449.485662" lane="e_0"/>
        <vehicle id="f.34" speed="10.672142" pos="429.466532" lane="e_0"/>
        <vehicle id="f.35" speed="10.190902" pos="409.015669" lane="e_0"/>
        <vehicle id="f.36" speed="10.777552" pos="389.516582" lane="e_0"/>
        <vehicle id="f.37" speed="11.081265" pos="369.551702" lane="e_0"/>
        <vehicle id="f.38" speed="13.950601" pos="335.660917" lane="e_0"/>
        <vehicle id="f.39" speed="12.438843" pos="264.152351" lane="e_0"/>
        <vehicle id="f.40" speed="11.609789" pos="211.276132" lane="e_0"/>
        <vehicle id="f.41" speed="11.532421" pos="190.404599" lane="e_0"/>
        <vehicle id="f.42" speed="12.743315" pos="161.058490" lane="e_0"/>
        <vehicle id="f.43" speed="10.619125" pos="111.266253" lane="e_0"/>
        <vehicle id="f.44" speed="13.608293" pos="84.095829" lane="e_0"/>
        <vehicle id="f.45" speed="11.778648" pos="45.883811" lane="e_0"/>
        <vehicle id="f.46" speed="6.388766" pos="18.216425" lane="e_0"/>
        <vehicle id="f.47" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="f.32" speed="11.301685" pos="480.434747" lane="e_0"/>
        <vehicle id="f.33" speed="10.504614" pos="459.990277" lane="e_0"/>
        <vehicle id="f.34" speed="9.680225" pos="439.146757" lane="e_0"/>
        <vehicle id="f.35" speed="10.691106" pos="419.706775" lane="e_0"/>
        <vehicle id="f.36" speed="10.561189" pos="400.077771" lane="e_0"/>
        <vehicle id="f.37" speed="10.185963" pos="379.737664" lane="e_0"/>
        <vehicle id="f.38" speed="13.819270" pos="349.480187" lane="e_0"/>
        <vehicle id="f.39" speed="12.003669" pos="276.156020" lane="e_0"/>
        <vehicle id="f.40" speed="11.630206" pos="222.906338" lane="e_0"/>
        <vehicle id="f.41" speed="11.259647" pos="201.664245" lane="e_0"/>
        <vehicle id="f.42" speed="12.868988" pos="173.927478" lane="e_0"/>
        <vehicle id="f.43" speed="10.445677" pos="121.711929" lane="e_0"/>
        <vehicle id="f.44" speed="13.285795" pos="97.381624" lane="e_0"/>
        <vehicle id="f.45" speed="12.471309" pos="58.355120" lane="e_0"/>
        <vehicle id="f.46" speed="8.049819" pos="26.266244" lane="e_0"/>
        <vehicle id="f.47" speed="1.815843" pos="6.915843" lane="e_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="f.32" speed="10.324621" pos="490.759367" lane="e_0"/>
        <vehicle id="f.33" speed="10.800041" pos="470.790318" lane="e_0"/>
        <vehicle id="f.34" speed="10.371297" pos="449.518054" lane="e_0"/>
        <vehicle id="f.35" speed="9.181700" pos="428.888474" lane="e_0"/>
        <vehicle id="f.36" speed="10.653733" pos="410.731504" lane="e_0"/>
        <vehicle id="f.37" speed="10.092762" pos="389.830426" lane="e_0"/>
        <vehicle id="f.38" speed="13.288590" pos="362.768777" lane="e_0"/>
        <vehicle id="f.39" speed="12.544001" pos="288.700020" lane="e_0"/>
        <vehicle id="f.40" speed="11.673364" pos="234.579702" lane="e_0"/>
        <vehicle id="f.41" speed="11.805525" pos="213.469770" lane="e_0"/>
        <vehicle id="f.42" speed="12.617170" pos="186.544648" lane="e_0"/>
        <vehicle id="f.43" speed="11.071399" pos="132.783328" lane="e_0"/>
        <vehicle id="f.44" speed="11.408316" pos="108.789940" lane="e_0"/>
        <vehicle id="f.45" speed="13.643653" pos="71.998773" lane="e_0"/>
        <vehicle id="f.46" speed="10.632917" pos="36.899161" lane="e_0"/>
        <vehicle id="f.47" speed="3.592630" pos="10.508474" lane="e_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="f.33" speed="10.082421" pos="480.872739" lane="e_0"/>
        <vehicle id="f.34" speed="11.520197" pos="461.038251" lane="e_0"/>
        <vehicle id="f.35" speed="10.187825" pos="439.076299" lane="e_0"/>
        <vehicle id="f.36" speed="9.638631" pos="420.370136" lane="e_0"/>
        <vehicle id="f.37" speed="11.409571" pos="401.239998" lane="e_0"/>
        <vehicle id="f.38" speed="13.012859" pos="375.781636" lane="e_0"/>
        <vehicle id="f.39" speed="11.588030" pos="300.288050" lane="e_0"/>
        <vehicle id="f.40" speed="11.181890" pos="245.761592" lane="e_0"/>
        <vehicle id="f.41" speed="11.482750" pos="224.952521" lane="e_0"/>
        <vehicle id="f.42" speed="12.450410" pos="198.995058" lane="e_0"/>
        <vehicle id="f.43" speed="10.577456" pos="143.360784" lane="e_0"/>
        <vehicle id="f.44" speed="11.717922" pos="120.507862" lane="e_0"/>
        <vehicle id="f.45" speed="12.572845" pos="84.571618" lane="e_0"/>
        <vehicle id="f.46" speed="10.711876" pos="47.611037" lane="e_0"/>
        <vehicle id="f.47" speed="5.380441" pos="15.888914" lane="e_0"/>
        <vehicle id="f.48" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="f.33" speed="12.238058" pos="493.110797" lane="e_0"/>
        <vehicle id="f.34" speed="10.396151" pos="471.434402" lane="e_0"/>
        <vehicle id="f.35" speed="12.163198" pos="451.239497" lane="e_0"/>
        <vehicle id="f.36" speed="9.454298" pos="429.824434" lane="e_0"/>
        <vehicle id="f.37" speed="9.808533" pos="411.048531" lane="e_0"/>
        <vehicle id="f.38" speed="13.097149" pos="388.878785" lane="e_0"/>
        <vehicle id="f.39" speed="11.960024" pos="312.248074" lane="e_0"/>
        <vehicle id="f.40" speed="11.895347" pos="257.656940" lane="e_0"/>
        <vehicle id="f.41" speed="11.542134" pos="236.494655" lane="e_0"/>
        <vehicle id="f.42" speed="11.918411" pos="210.913469" lane="e_0"/>
        <vehicle id="f.43" speed="10.681192" pos="154.041977" lane="e_0"/>
        <vehicle id="f.44" speed="11.720195" pos="132.228057" lane="e_0"/>
        <vehicle id="f.45" speed="13.224421" pos="97.796039" lane="e_0"/>
        <vehicle id="f.46" speed="10.768568" pos="58.379605" lane="e_0"/>
        <vehicle id="f.47" speed="7.262779" pos="23.151694" lane="e_0"/>
        <vehicle id="f.48" speed="2.128415" pos="7.228415" lane="e_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="f.34" speed="11.764449" pos="483.198851" lane="e_0"/>
        <vehicle id="f.35" speed="10.779263" pos="462.018760" lane="e_0"/>
        <vehicle id="f.36" speed="11.768934" pos="441.593368" lane="e_0"/>
        <vehicle id="f.37" speed="8.828177" pos="419.876708" lane="e_0"/>
        <vehicle id="f.38" speed="10.161693" pos="399.040478" lane="e_0"/>
        <vehicle id="f.39" speed="11.734719" pos="323.982793" lane="e_0"/>
        <vehicle id="f.40" speed="10.926158" pos="268.583097" lane="e_0"/>
        <vehicle id="f.41" speed="12.301846" pos="248.796501" lane="e_0"/>
        <vehicle id="f.42" speed="12.849753" pos="223.763222" lane="e_0"/>
        <vehicle id="f.43" speed="10.363578" pos="164.405554" lane="e_0"/>
        <vehicle id="f.44" speed="11.156259" pos="143.384316" lane="e_0"/>
        <vehicle id="f.45" speed="13.122995" pos="110.919034" lane="e_0"/>
        <vehicle id="f.46" speed="10.493575" pos="68.873181" lane="e_0"/>
        <vehicle id="f.47" speed="8.699861" pos="31.851555" lane="e_0"/>
        <vehicle id="f.48" speed="4.116030" pos="11.344444" lane="e_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="f.34" speed="13.324637" pos="496.523488" lane="e_0"/>
        <vehicle id="f.35" speed="12.165923" pos="474.184684" lane="e_0"/>
        <vehicle id="f.36" speed="10.941529" pos="452.534897" lane="e_0"/>
        <vehicle id="f.37" speed="10.797965" pos="430.674673" lane="e_0"/>
        <vehicle id="f.38" speed="10.358592" pos="409.399070" lane="e_0"/>
        <vehicle id="f.39" speed="12.061212" pos="336.044005" lane="e_0"/>
        <vehicle id="f.40" speed="11.590563" pos="280.173661" lane="e_0"/>
        <vehicle id="f.41" speed="10.415111" pos="259.211612" lane="e_0"/>
        <vehicle id="f.42" speed="12.294138" pos="236.057359" lane="e_0"/>
        <vehicle id="f.43" speed="10.584086" pos="174.989641" lane="e_0"/>
        <vehicle id="f.44" speed="10.592276" pos="153.976592" lane="e_0"/>
        <vehicle id="f.45" speed="13.233341" pos="124.152375" lane="e_0"/>
        <vehicle id="f.46" speed="11.439299" pos="80.312480" lane="e_0"/>
        <vehicle id="f.47" speed="11.016431" pos="42.867987" lane="e_0"/>
        <vehicle id="f.48" speed="6.534867" pos="17.879311" lane="e_0"/>
        <vehicle id="f.49" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="f.35" speed="12.661360" pos="486.846044" lane="e_0"/>
        <vehicle id="f.36" speed="12.278663" pos="464.813560" lane="e_0"/>
        <vehicle id="f.37" speed="10.801038" pos="441.475711" lane="e_0"/>
        <vehicle id="f.38" speed="11.618218" pos="421.017288" lane="e_0"/>
        <vehicle id="f.39" speed="12.044010" pos="348.088015" lane="e_0"/>
        <vehicle id="f.40" speed="10.769100" pos="290.942761" lane="e_0"/>
        <vehicle id="f.41" speed="11.990876" pos="271.202488" lane="e_0"/>
        <vehicle id="f.42" speed="11.262570" pos="247.319929" lane="e_0"/>
        <vehicle id="f.43" speed="11.138586" pos="186.128227" lane="e_0"/>
        <vehicle id="f.44" speed="10.671935" pos="164.648527" lane="e_0"/>
        <vehicle id="f.45" speed="13.732748" pos="137.885123" lane="e_0"/>
        <vehicle id="f.46" speed="10.705194" pos="91.017674" lane="e_0"/>
        <vehicle id="f.47" speed="12.427843" pos="55.295830" lane="e_0"/>
        <vehicle id="f.48" speed="8.446307" pos="26.325618" lane="e_0"/>
        <vehicle id="f.49" speed="2.446924" pos="7.546924" lane="e_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="f.36" speed="12.535264" pos="477.348823" lane="e_0"/>
        <vehicle id="f.37" speed="12.753520" pos="454.229230" lane="e_0"/>
        <vehicle id="f.38" speed="11.163561" pos="432.180849" lane="e_0"/>
        <vehicle id="f.39" speed="12.640079" pos="360.728094" lane="e_0"/>
        <vehicle id="f.40" speed="11.219413" pos="302.162174" lane="e_0"/>
        <vehicle id="f.41" speed="10.732335" pos="281.934823" lane="e_0"/>
        <vehicle id="f.42" speed="12.151415" pos="259.471344" lane="e_0"/>
        <vehicle id="f.43" speed="10.845882" pos="196.974109" lane="e_0"/>
        <vehicle id="f.44" speed="11.006627" pos="175.655153" lane="e_0"/>
        <vehicle id="f.45" speed="12.590305" pos="150.475428" lane="e_0"/>
        <vehicle id="f.46" speed="11.506205" pos="102.523879" lane="e_0"/>
        <vehicle id="f.47" speed="14.212596" pos="69.508425" lane="e_0"/>
        <vehicle id="f.48" speed="11.032012" pos="37.357630" lane="e_0"/>
        <vehicle id="f.49" speed="4.864899" pos="12.411823" lane="e_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="f.36" speed="14.571840" pos="491.920663" lane="e_0"/>
        <vehicle id="f.37" speed="13.204491" pos="467.433721" lane="e_0"/>
        <vehicle id="f.38" speed="12.181449" pos="444.362299" lane="e_0"/>
        <vehicle id="f.39" speed="12.380959" pos="373.109053" lane="e_0"/>
        <vehicle id="f.40" speed="10.803787" pos="312.965960" lane="e_0"/>
        <vehicle id="f.41" speed="10.769885" pos="292.704708" lane="e_0"/>
        <vehicle id="f.42" speed="11.365746" pos="270.837090" lane="e_0"/>
        <vehicle id="f.43" speed="11.166636" pos="208.140745" lane="e_0"/>
        <vehicle id="f.44" speed="11.055901" pos="186.711054" lane="e_0"/>
        <vehicle id="f.45" speed="12.407632" pos="162.883060" lane="e_0"/>
        <vehicle id="f.46" speed="10.910005" pos="113.433884" lane="e_0"/>
        <vehicle id="f.47" speed="13.708592" pos="83.217017" lane="e_0"/>
        <vehicle id="f.48" speed="12.604988" pos="49.962618" lane="e_0"/>
        <vehicle id="f.49" speed="6.719617" pos="19.131440" lane="e_0"/>
        <vehicle id="f.50" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="f.37" speed="13.722757" pos="481.156478" lane="e_0"/>
        <vehicle id="f.38" speed="13.325450" pos="457.687748" lane="e_0"/>
        <vehicle id="f.39" speed="12.201711" pos="385.310764" lane="e_0"/>
        <vehicle id="f.40" speed="11.441764" pos="324.407724" lane="e_0"/>
        <vehicle id="f.41" speed="10.453757" pos="303.158465" lane="e_0"/>
        <vehicle id="f.42" speed="11.294203" pos="282.131294" lane="e_0"/>
        <vehicle id="f.43" speed="10.943939" pos="219.084684" lane="e_0"/>
        <vehicle id="f.44" speed="12.026265" pos="198.737320" lane="e_0"/>
        <vehicle id="f.45" speed="12.352899" pos="175.235959" lane="e_0"/>
        <vehicle id="f.46" speed="11.558385" pos="124.992269" lane="e_0"/>
        <vehicle id="f.47" speed="13.104933" pos="96.321950" lane="e_0"/>
        <vehicle id="f.48" speed="11.873527" pos="61.836145" lane="e_0"/>
        <vehicle id="f.49" speed="9.079935" pos="28.211374" lane="e_0"/>
        <vehicle id="f.50" speed="2.492362" pos="7.592362" lane="e_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="f.37" speed="14.694858" pos="495.851336" lane="e_0"/>
        <vehicle id="f.38" speed="13.499903" pos="471.187651" lane="e_0"/>
        <vehicle id="f.39" speed="11.725125" pos="397.035889" lane="e_0"/>
        <vehicle id="f.40" speed="11.620890" pos="336.028615" lane="e_0"/>
        <vehicle id="f.41" speed="12.121871" pos="315.280336" lane="e_0"/>
        <vehicle id="f.42" speed="10.971811" pos="293.103105" lane="e_0"/>
        <vehicle id="f.43" speed="10.404383" pos="229.489067" lane="e_0"/>
        <vehicle id="f.44" speed="11.202779" pos="209.940099" lane="e_0"/>
        <vehicle id="f.45" speed="12.782612" pos="188.018572" lane="e_0"/>
        <vehicle id="f.46" speed="11.312178" pos="136.304447" lane="e_0"/>
        <vehicle id="f.47" speed="13.160980" pos="109.482930" lane="e_0"/>
        <vehicle id="f.48" speed="11.898211" pos="73.734357" lane="e_0"/>
        <vehicle id="f.49" speed="10.741942" pos="38.953316" lane="e_0"/>
        <vehicle id="f.50" speed="4.706104" pos="12.298465" lane="e_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="f.38" speed="13.931514" pos="485.119165" lane="e_0"/>
        <vehicle id="f.39" speed="11.493308" pos="408.529197" lane="e_0"/>
        <vehicle id="f.40" speed="11.320978" pos="347.349593" lane="e_0"/>
        <vehicle id="f.41" speed="11.647375" pos="326.927712" lane="e_0"/>
        <vehicle id="f.42" speed="12.110552" pos="305.213657" lane="e_0"/>
        <vehicle id="f.43" speed="10.252273" pos="239.741340" lane="e_0"/>
        <vehicle id="f.44" speed="9.734366" pos="219.674465" lane="e_0"/>
        <vehicle id="f.45" speed="12.099860" pos="200.118432" lane="e_0"/>
        <vehicle id="f.46" speed="10.822209" pos="147.126657" lane="e_0"/>
        <vehicle id="f.47" speed="13.232337" pos="122.715267" lane="e_0"/>
        <vehicle id="f.48" speed="12.553549" pos="86.287905" lane="e_0"/>
        <vehicle id="f.49" speed="12.991057" pos="51.944374" lane="e_0"/>
        <vehicle id="f.50" speed="7.265565" pos="19.564031" lane="e_0"/>
        <vehicle id="f.51" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="f.38" speed="13.966044" pos="499.085209" lane="e_0"/>
        <vehicle id="f.39" speed="12.386464" pos="420.915661" lane="e_0"/>
        <vehicle id="f.40" speed="11.729226" pos="359.078819" lane="e_0"/>
        <vehicle id="f.41" speed="11.080678" pos="338.008390" lane="e_0"/>
        <vehicle id="f.42" speed="11.408613" pos="316.622270" lane="e_0"/>
        <vehicle id="f.43" speed="11.425732" pos="251.167073" lane="e_0"/>
        <vehicle id="f.44" speed="9.923144" pos="229.597609" lane="e_0"/>
        <vehicle id="f.45" speed="9.862646" pos="209.981078" lane="e_0"/>
        <vehicle id="f.46" speed="10.532746" pos="157.659402" lane="e_0"/>
        <vehicle id="f.47" speed="12.075707" pos="134.790974" lane="e_0"/>
        <vehicle id="f.48" speed="12.631897" pos="98.919802" lane="e_0"/>
        <vehicle id="f.49" speed="14.054142" pos="65.998516" lane="e_0"/>
        <vehicle id="f.50" speed="9.055233" pos="28.619264" lane="e_0"/>
        <vehicle id="f.51" speed="1.597814" pos="6.697814" lane="e_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="f.39" speed="12.588829" pos="433.504490" lane="e_0"/>
        <vehicle id="f.40" speed="11.492145" pos="370.570964" lane="e_0"/>
        <vehicle id="f.41" speed="12.244948" pos="350.253338" lane="e_0"/>
        <vehicle id="f.42" speed="11.558490" pos="328.180760" lane="e_0"/>
        <vehicle id="f.43" speed="10.545941" pos="261.713013" lane="e_0"/>
        <vehicle id="f.44" speed="11.770011" pos="241.367620" lane="e_0"/>
        <vehicle id="f.45" speed="10.009801" pos="219.990878" lane="e_0"/>
        <vehicle id="f.46" speed="10.858150" pos="168.517552" lane="e_0"/>
        <vehicle id="f.47" speed="11.249383" pos="146.040358" lane="e_0"/>
        <vehicle id="f.48" speed="12.055199" pos="110.975002" lane="e_0"/>
        <vehicle id="f.49" speed="13.923383" pos="79.921899" lane="e_0"/>
        <vehicle id="f.50" speed="11.057647" pos="39.676911" lane="e_0"/>
        <vehicle id="f.51" speed="3.877491" pos="10.575306" lane="e_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="f.39" speed="12.628694" pos="446.133184" lane="e_0"/>
        <vehicle id="f.40" speed="10.875011" pos="381.445975" lane="e_0"/>
        <vehicle id="f.41" speed="11.832544" pos="362.085882" lane="e_0"/>
        <vehicle id="f.42" speed="11.959021" pos="340.139781" lane="e_0"/>
        <vehicle id="f.43" speed="11.489545" pos="273.202558" lane="e_0"/>
        <vehicle id="f.44" speed="10.408986" pos="251.776606" lane="e_0"/>
        <vehicle id="f.45" speed="11.213912" pos="231.204791" lane="e_0"/>
        <vehicle id="f.46" speed="11.420764" pos="179.938317" lane="e_0"/>
        <vehicle id="f.47" speed="12.224001" pos="158.264359" lane="e_0"/>
        <vehicle id="f.48" speed="12.065671" pos="123.040673" lane="e_0"/>
        <vehicle id="f.49" speed="14.354637" pos="94.276536" lane="e_0"/>
        <vehicle id="f.50" speed="13.188381" pos="52.865292" lane="e_0"/>
        <vehicle id="f.51" speed="6.068516" pos="16.643822" lane="e_0"/>
        <vehicle id="f.52" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="f.39" speed="12.608350" pos="458.741534" lane="e_0"/>
        <vehicle id="f.40" speed="10.890185" pos="392.336160" lane="e_0"/>
        <vehicle id="f.41" speed="10.010531" pos="372.096412" lane="e_0"/>
        <vehicle id="f.42" speed="11.452668" pos="351.592449" lane="e_0"/>
        <vehicle id="f.43" speed="11.314722" pos="284.517280" lane="e_0"/>
        <vehicle id="f.44" speed="11.274330" pos="263.050936" lane="e_0"/>
        <vehicle id="f.45" speed="10.060954" pos="241.265745" lane="e_0"/>
        <vehicle id="f.46" speed="10.876825" pos="190.815141" lane="e_0"/>
        <vehicle id="f.47" speed="11.758355" pos="170.022714" lane="e_0"/>
        <vehicle id="f.48" speed="12.155280" pos="135.195953" lane="e_0"/>
        <vehicle id="f.49" speed="14.247986" pos="108.524522" lane="e_0"/>
        <vehicle id="f.50" speed="14.106476" pos="66.971768" lane="e_0"/>
        <vehicle id="f.51" speed="7.964045" pos="24.607866" lane="e_0"/>
        <vehicle id="f.52" speed="1.354378" pos="6.454378" lane="e_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="f.39" speed="11.592577" pos="470.334112" lane="e_0"/>
        <vehicle id="f.40" speed="10.953934" pos="403.290094" lane="e_0"/>
        <vehicle id="f.41" speed="10.554480" pos="382.650892" lane="e_0"/>
        <vehicle id="f.42" speed="10.177374" pos="361.769823" lane="e_0"/>
        <vehicle id="f.43" speed="10.444057" pos="294.961336" lane="e_0"/>
        <vehicle id="f.44" speed="11.211516" pos="274.262452" lane="e_0"/>
        <vehicle id="f.45" speed="11.421198" pos="252.686943" lane="e_0"/>
        <vehicle id="f.46" speed="10.833219" pos="201.648360" lane="e_0"/>
        <vehicle id="f.47" speed="10.781733" pos="180.804446" lane="e_0"/>
        <vehicle id="f.48" speed="12.004570" pos="147.200523" lane="e_0"/>
        <vehicle id="f.49" speed="13.141293" pos="121.665816" lane="e_0"/>
        <vehicle id="f.50" speed="12.944443" pos="79.916211" lane="e_0"/>
        <vehicle id="f.51" speed="10.239476" pos="34.847343" lane="e_0"/>
        <vehicle id="f.52" speed="2.780005" pos="9.234383" lane="e_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="f.39" speed="12.091155" pos="482.425266" lane="e_0"/>
        <vehicle id="f.40" speed="11.099180" pos="414.389273" lane="e_0"/>
        <vehicle id="f.41" speed="11.394451" pos="394.045343" lane="e_0"/>
        <vehicle id="f.42" speed="10.595215" pos="372.365038" lane="e_0"/>
        <vehicle id="f.43" speed="10.208618" pos="305.169954" lane="e_0"/>
        <vehicle id="f.44" speed="11.294925" pos="285.557376" lane="e_0"/>
        <vehicle id="f.45" speed="10.938570" pos="263.625513" lane="e_0"/>
        <vehicle id="f.46" speed="10.903660" pos="212.552020" lane="e_0"/>
        <vehicle id="f.47" speed="11.618529" pos="192.422975" lane="e_0"/>
        <vehicle id="f.48" speed="12.775556" pos="159.976079" lane="e_0"/>
        <vehicle id="f.49" speed="12.968464" pos="134.634280" lane="e_0"/>
        <vehicle id="f.50" speed="13.454450" pos="93.370662" lane="e_0"/>
        <vehicle id="f.51" speed="11.636654" pos="46.483996" lane="e_0"/>
        <vehicle id="f.52" speed="4.080845" pos="13.315228" lane="e_0"/>
        <vehicle id="f.53" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="f.39" speed="12.492659" pos="494.917925" lane="e_0"/>
        <vehicle id="f.40" speed="11.217295" pos="425.606569" lane="e_0"/>
        <vehicle id="f.41" speed="10.942101" pos="404.987444" lane="e_0"/>
        <vehicle id="f.42" speed="11.707562" pos="384.072601" lane="e_0"/>
        <vehicle id="f.43" speed="10.302451" pos="315.472405" lane="e_0"/>
        <vehicle id="f.44" speed="10.436226" pos="295.993603" lane="e_0"/>
        <vehicle id="f.45" speed="12.296108" pos="275.921621" lane="e_0"/>
        <vehicle id="f.46" speed="11.617874" pos="224.169894" lane="e_0"/>
        <vehicle id="f.47" speed="10.571809" pos="202.994784" lane="e_0"/>
        <vehicle id="f.48" speed="11.882640" pos="171.858719" lane="e_0"/>
        <vehicle id="f.49" speed="13.836424" pos="148.470704" lane="e_0"/>
        <vehicle id="f.50" speed="13.968814" pos="107.339476" lane="e_0"/>
        <vehicle id="f.51" speed="13.034938" pos="59.518935" lane="e_0"/>
        <vehicle id="f.52" speed="6.530979" pos="19.846207" lane="e_0"/>
        <vehicle id="f.53" speed="0.367450" pos="5.467450" lane="e_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="f.40" speed="10.712298" pos="436.318866" lane="e_0"/>
        <vehicle id="f.41" speed="10.816961" pos="415.804405" lane="e_0"/>
        <vehicle id="f.42" speed="11.149537" pos="395.222137" lane="e_0"/>
        <vehicle id="f.43" speed="10.524002" pos="325.996407" lane="e_0"/>
        <vehicle id="f.44" speed="9.740246" pos="305.733849" lane="e_0"/>
        <vehicle id="f.45" speed="11.076464" pos="286.998085" lane="e_0"/>
        <vehicle id="f.46" speed="10.676639" pos="234.846533" lane="e_0"/>
        <vehicle id="f.47" speed="11.711599" pos="214.706383" lane="e_0"/>
        <vehicle id="f.48" speed="12.418140" pos="184.276859" lane="e_0"/>
        <vehicle id="f.49" speed="12.538267" pos="161.008971" lane="e_0"/>
        <vehicle id="f.50" speed="13.141603" pos="120.481079" lane="e_0"/>
        <vehicle id="f.51" speed="14.797028" pos="74.315962" lane="e_0"/>
        <vehicle id="f.52" speed="9.082869" pos="28.929076" lane="e_0"/>
        <vehicle id="f.53" speed="2.122232" pos="7.589682" lane="e_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="f.40" speed="11.164693" pos="447.483559" lane="e_0"/>
        <vehicle id="f.41" speed="11.005246" pos="426.809651" lane="e_0"/>
        <vehicle id="f.42" speed="11.272718" pos="406.494855" lane="e_0"/>
        <vehicle id="f.43" speed="10.763706" pos="336.760113" lane="e_0"/>
        <vehicle id="f.44" speed="11.113117" pos="316.846966" lane="e_0"/>
        <vehicle id="f.45" speed="9.613038" pos="296.611123" lane="e_0"/>
        <vehicle id="f.46" speed="11.674514" pos="246.521047" lane="e_0"/>
        <vehicle id="f.47" speed="10.180311" pos="224.886694" lane="e_0"/>
        <vehicle id="f.48" speed="11.927796" pos="196.204655" lane="e_0"/>
        <vehicle id="f.49" speed="12.836448" pos="173.845418" lane="e_0"/>
        <vehicle id="f.50" speed="13.777356" pos="134.258434" lane="e_0"/>
        <vehicle id="f.51" speed="15.218199" pos="89.534162" lane="e_0"/>
        <vehicle id="f.52" speed="10.740672" pos="39.669748" lane="e_0"/>
        <vehicle id="f.53" speed="4.196401" pos="11.786083" lane="e_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="f.40" speed="11.854881" pos="459.338440" lane="e_0"/>
        <vehicle id="f.41" speed="11.089942" pos="437.899593" lane="e_0"/>
        <vehicle id="f.42" speed="11.198218" pos="417.693074" lane="e_0"/>
        <vehicle id="f.43" speed="10.447416" pos="347.207529" lane="e_0"/>
        <vehicle id="f.44" speed="10.611847" pos="327.458813" lane="e_0"/>
        <vehicle id="f.45" speed="10.953771" pos="307.564894" lane="e_0"/>
        <vehicle id="f.46" speed="10.746613" pos="257.267659" lane="e_0"/>
        <vehicle id="f.47" speed="11.633975" pos="236.520669" lane="e_0"/>
        <vehicle id="f.48" speed="12.418593" pos="208.623248" lane="e_0"/>
        <vehicle id="f.49" speed="11.945397" pos="185.790815" lane="e_0"/>
        <vehicle id="f.50" speed="13.405534" pos="147.663968" lane="e_0"/>
        <vehicle id="f.51" speed="15.115322" pos="104.649484" lane="e_0"/>
        <vehicle id="f.52" speed="11.454793" pos="51.124541" lane="e_0"/>
        <vehicle id="f.53" speed="6.241539" pos="18.027622" lane="e_0"/>
        <vehicle id="f.54" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="f.40" speed="11.139222" pos="470.477662" lane="e_0"/>
        <vehicle id="f.41" speed="11.409538" pos="449.309131" lane="e_0"/>
        <vehicle id="f.42" speed="11.325621" pos="429.018694" lane="e_0"/>
        <vehicle id="f.43" speed="10.949828" pos="358.157357" lane="e_0"/>
        <vehicle id="f.44" speed="11.015795" pos="338.474608" lane="e_0"/>
        <vehicle id="f.45" speed="10.605012" pos="318.169906" lane="e_0"/>
        <vehicle id="f.46" speed="10.643424" pos="267.911084" lane="e_0"/>
        <vehicle id="f.47" speed="10.292295" pos="246.812964" lane="e_0"/>
        <vehicle id="f.48" speed="12.805321" pos="221.428568" lane="e_0"/>
        <vehicle id="f.49" speed="13.389231" pos="199.180046" lane="e_0"/>
        <vehicle id="f.50" speed="13.082081" pos="160.746049" lane="e_0"/>
        <vehicle id="f.51" speed="15.550426" pos="120.199910" lane="e_0"/>
        <vehicle id="f.52" speed="11.918946" pos="63.043487" lane="e_0"/>
        <vehicle id="f.53" speed="8.342386" pos="26.370008" lane="e_0"/>
        <vehicle id="f.54" speed="1.379212" pos="6.479212" lane="e_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="f.40" speed="10.727477" pos="481.205139" lane="e_0"/>
        <vehicle id="f.41" speed="10.943573" pos="460.252704" lane="e_0"/>
        <vehicle id="f.42" speed="11.778466" pos="440.797160" lane="e_0"/>
        <vehicle id="f.43" speed="10.195272" pos="368.352629" lane="e_0"/>
        <vehicle id="f.44" speed="11.348137" pos="349.822745" lane="e_0"/>
        <vehicle id="f.45" speed="11.155838" pos="329.325745" lane="e_0"/>
        <vehicle id="f.46" speed="11.706064" pos="279.617148" lane="e_0"/>
        <vehicle id="f.47" speed="10.630645" pos="257.443609" lane="e_0"/>
        <vehicle id="f.48" speed="12.707555" pos="234.136124" lane="e_0"/>
        <vehicle id="f.49" speed="12.930211" pos="212.110257" lane="e_0"/>
        <vehicle id="f.50" speed="14.170317" pos="174.916366" lane="e_0"/>
        <vehicle id="f.51" speed="15.167703" pos="135.367613" lane="e_0"/>
        <vehicle id="f.52" speed="11.982848" pos="75.026335" lane="e_0"/>
        <vehicle id="f.53" speed="10.126629" pos="36.496637" lane="e_0"/>
        <vehicle id="f.54" speed="3.224228" pos="9.703440" lane="e_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="f.40" speed="10.804064" pos="492.009203" lane="e_0"/>
        <vehicle id="f.41" speed="11.282270" pos="471.534974" lane="e_0"/>
        <vehicle id="f.42" speed="10.001255" pos="450.798415" lane="e_0"/>
        <vehicle id="f.43" speed="10.974812" pos="379.327441" lane="e_0"/>
        <vehicle id="f.44" speed="9.474387" pos="359.297132" lane="e_0"/>
        <vehicle id="f.45" speed="11.778216" pos="341.103961" lane="e_0"/>
        <vehicle id="f.46" speed="11.231456" pos="290.848604" lane="e_0"/>
        <vehicle id="f.47" speed="12.257607" pos="269.701216" lane="e_0"/>
        <vehicle id="f.48" speed="11.808161" pos="245.944285" lane="e_0"/>
        <vehicle id="f.49" speed="12.634051" pos="224.744308" lane="e_0"/>
        <vehicle id="f.50" speed="13.260336" pos="188.176702" lane="e_0"/>
        <vehicle id="f.51" speed="14.839588" pos="150.207201" lane="e_0"/>
        <vehicle id="f.52" speed="12.296154" pos="87.322489" lane="e_0"/>
        <vehicle id="f.53" speed="12.722278" pos="49.218915" lane="e_0"/>
        <vehicle id="f.54" speed="5.680611" pos="15.384051" lane="e_0"/>
        <vehicle id="f.55" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="f.41" speed="11.066110" pos="482.601084" lane="e_0"/>
        <vehicle id="f.42" speed="11.547263" pos="462.345678" lane="e_0"/>
        <vehicle id="f.43" speed="11.119175" pos="390.446616" lane="e_0"/>
        <vehicle id="f.44" speed="10.384310" pos="369.681442" lane="e_0"/>
        <vehicle id="f.45" speed="9.495114" pos="350.599075" lane="e_0"/>
        <vehicle id="f.46" speed="10.844334" pos="301.692938" lane="e_0"/>
        <vehicle id="f.47" speed="11.732743" pos="281.433960" lane="e_0"/>
        <vehicle id="f.48" speed="12.067130" pos="258.011415" lane="e_0"/>
        <vehicle id="f.49" speed="12.383712" pos="237.128019" lane="e_0"/>
        <vehicle id="f.50" speed="13.858748" pos="202.035450" lane="e_0"/>
        <vehicle id="f.51" speed="15.768305" pos="165.975506" lane="e_0"/>
        <vehicle id="f.52" speed="11.423123" pos="98.745612" lane="e_0"/>
        <vehicle id="f.53" speed="13.349076" pos="62.567991" lane="e_0"/>
        <vehicle id="f.54" speed="8.221980" pos="23.606031" lane="e_0"/>
        <vehicle id="f.55" speed="2.043895" pos="7.143895" lane="e_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="f.41" speed="13.110141" pos="495.711225" lane="e_0"/>
        <vehicle id="f.42" speed="11.129251" pos="473.474928" lane="e_0"/>
        <vehicle id="f.43" speed="10.983467" pos="401.430083" lane="e_0"/>
        <vehicle id="f.44" speed="10.950634" pos="380.632075" lane="e_0"/>
        <vehicle id="f.45" speed="10.621560" pos="361.220635" lane="e_0"/>
        <vehicle id="f.46" speed="11.490823" pos="313.183761" lane="e_0"/>
        <vehicle id="f.47" speed="10.238875" pos="291.672834" lane="e_0"/>
        <vehicle id="f.48" speed="11.598021" pos="269.609436" lane="e_0"/>
        <vehicle id="f.49" speed="11.468165" pos="248.596185" lane="e_0"/>
        <vehicle id="f.50" speed="13.196944" pos="215.232395" lane="e_0"/>
        <vehicle id="f.51" speed="15.454864" pos="181.430369" lane="e_0"/>
        <vehicle id="f.52" speed="12.490330" pos="111.235942" lane="e_0"/>
        <vehicle id="f.53" speed="13.867994" pos="76.435985" lane="e_0"/>
        <vehicle id="f.54" speed="10.279125" pos="33.885157" lane="e_0"/>
        <vehicle id="f.55" speed="3.366865" pos="10.510760" lane="e_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="f.42" speed="11.848803" pos="485.323732" lane="e_0"/>
        <vehicle id="f.43" speed="10.264434" pos="411.694518" lane="e_0"/>
        <vehicle id="f.44" speed="10.973609" pos="391.605684" lane="e_0"/>
        <vehicle id="f.45" speed="10.662947" pos="371.883582" lane="e_0"/>
        <vehicle id="f.46" speed="10.599712" pos="323.783473" lane="e_0"/>
        <vehicle id="f.47" speed="11.533089" pos="303.205924" lane="e_0"/>
        <vehicle id="f.48" speed="10.394109" pos="280.003545" lane="e_0"/>
        <vehicle id="f.49" speed="12.018954" pos="260.615139" lane="e_0"/>
        <vehicle id="f.50" speed="13.252834" pos="228.485229" lane="e_0"/>
        <vehicle id="f.51" speed="14.503022" pos="195.933391" lane="e_0"/>
        <vehicle id="f.52" speed="12.522082" pos="123.758024" lane="e_0"/>
        <vehicle id="f.53" speed="14.331942" pos="90.767927" lane="e_0"/>
        <vehicle id="f.54" speed="12.357071" pos="46.242228" lane="e_0"/>
        <vehicle id="f.55" speed="4.741314" pos="15.252074" lane="e_0"/>
        <vehicle id="f.56" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="f.42" speed="11.909089" pos="497.232820" lane="e_0"/>
        <vehicle id="f.43" speed="10.648045" pos="422.342563" lane="e_0"/>
        <vehicle id="f.44" speed="10.739161" pos="402.344845" lane="e_0"/>
        <vehicle id="f.45" speed="10.599382" pos="382.482965" lane="e_0"/>
        <vehicle id="f.46" speed="10.694718" pos="334.478190" lane="e_0"/>
        <vehicle id="f.47" speed="10.758829" pos="313.964753" lane="e_0"/>
        <vehicle id="f.48" speed="12.676531" pos="292.680076" lane="e_0"/>
        <vehicle id="f.49" speed="10.592004" pos="271.207143" lane="e_0"/>
        <vehicle id="f.50" speed="14.158164" pos="242.643393" lane="e_0"/>
        <vehicle id="f.51" speed="15.562055" pos="211.495445" lane="e_0"/>
        <vehicle id="f.52" speed="12.107246" pos="135.865270" lane="e_0"/>
        <vehicle id="f.53" speed="14.346483" pos="105.114410" lane="e_0"/>
        <vehicle id="f.54" speed="14.909320" pos="61.151547" lane="e_0"/>
        <vehicle id="f.55" speed="7.098944" pos="22.351018" lane="e_0"/>
        <vehicle id="f.56" speed="1.355549" pos="6.455549" lane="e_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="f.43" speed="10.418519" pos="432.761081" lane="e_0"/>
        <vehicle id="f.44" speed="10.809107" pos="413.153952" lane="e_0"/>
        <vehicle id="f.45" speed="10.238733" pos="392.721698" lane="e_0"/>
        <vehicle id="f.46" speed="11.699358" pos="346.177548" lane="e_0"/>
        <vehicle id="f.47" speed="10.648580" pos="324.613332" lane="e_0"/>
        <vehicle id="f.48" speed="10.507278" pos="303.187354" lane="e_0"/>
        <vehicle id="f.49" speed="12.827110" pos="284.034253" lane="e_0"/>
        <vehicle id="f.50" speed="12.787768" pos="255.431161" lane="e_0"/>
        <vehicle id="f.51" speed="15.117803" pos="226.613248" lane="e_0"/>
        <vehicle id="f.52" speed="11.400486" pos="147.265756" lane="e_0"/>
        <vehicle id="f.53" speed="13.856659" pos="118.971069" lane="e_0"/>
        <vehicle id="f.54" speed="14.005066" pos="75.156613" lane="e_0"/>
        <vehicle id="f.55" speed="9.016403" pos="31.367422" lane="e_0"/>
        <vehicle id="f.56" speed="3.729485" pos="10.185033" lane="e_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="f.43" speed="11.154283" pos="443.915364" lane="e_0"/>
        <vehicle id="f.44" speed="10.465941" pos="423.619893" lane="e_0"/>
        <vehicle id="f.45" speed="10.846667" pos="403.568365" lane="e_0"/>
        <vehicle id="f.46" speed="10.788843" pos="356.966391" lane="e_0"/>
        <vehicle id="f.47" speed="11.848768" pos="336.462100" lane="e_0"/>
        <vehicle id="f.48" speed="10.835886" pos="314.023240" lane="e_0"/>
        <vehicle id="f.49" speed="9.593649" pos="293.627902" lane="e_0"/>
        <vehicle id="f.50" speed="14.019128" pos="269.450289" lane="e_0"/>
        <vehicle id="f.51" speed="13.931445" pos="240.544693" lane="e_0"/>
        <vehicle id="f.52" speed="11.545981" pos="158.811737" lane="e_0"/>
        <vehicle id="f.53" speed="13.671270" pos="132.642339" lane="e_0"/>
        <vehicle id="f.54" speed="15.006673" pos="90.163286" lane="e_0"/>
        <vehicle id="f.55" speed="10.806585" pos="42.174006" lane="e_0"/>
        <vehicle id="f.56" speed="6.038522" pos="16.223555" lane="e_0"/>
        <vehicle id="f.57" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="f.43" speed="10.520353" pos="454.435717" lane="e_0"/>
        <vehicle id="f.44" speed="11.002945" pos="434.622838" lane="e_0"/>
        <vehicle id="f.45" speed="11.115479" pos="414.683843" lane="e_0"/>
        <vehicle id="f.46" speed="11.003731" pos="367.970122" lane="e_0"/>
        <vehicle id="f.47" speed="10.363594" pos="346.825695" lane="e_0"/>
        <vehicle id="f.48" speed="12.078859" pos="326.102099" lane="e_0"/>
        <vehicle id="f.49" speed="10.403872" pos="304.031774" lane="e_0"/>
        <vehicle id="f.50" speed="11.835705" pos="281.285994" lane="e_0"/>
        <vehicle id="f.51" speed="15.196879" pos="255.741572" lane="e_0"/>
        <vehicle id="f.52" speed="11.465865" pos="170.277602" lane="e_0"/>
        <vehicle id="f.53" speed="13.306569" pos="145.948908" lane="e_0"/>
        <vehicle id="f.54" speed="14.953166" pos="105.116452" lane="e_0"/>
        <vehicle id="f.55" speed="13.051737" pos="55.225744" lane="e_0"/>
        <vehicle id="f.56" speed="8.470153" pos="24.693708" lane="e_0"/>
        <vehicle id="f.57" speed="1.980320" pos="7.080320" lane="e_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="f.43" speed="10.337213" pos="464.772931" lane="e_0"/>
        <vehicle id="f.44" speed="11.059839" pos="445.682677" lane="e_0"/>
        <vehicle id="f.45" speed="10.238948" pos="424.922792" lane="e_0"/>
        <vehicle id="f.46" speed="10.666701" pos="378.636823" lane="e_0"/>
        <vehicle id="f.47" speed="10.762864" pos="357.588559" lane="e_0"/>
        <vehicle id="f.48" speed="11.270546" pos="337.372644" lane="e_0"/>
        <vehicle id="f.49" speed="11.856643" pos="315.888417" lane="e_0"/>
        <vehicle id="f.50" speed="11.589741" pos="292.875735" lane="e_0"/>
        <vehicle id="f.51" speed="12.951893" pos="268.693465" lane="e_0"/>
        <vehicle id="f.52" speed="11.395498" pos="181.673099" lane="e_0"/>
        <vehicle id="f.53" speed="12.537027" pos="158.485934" lane="e_0"/>
        <vehicle id="f.54" speed="14.342670" pos="119.459122" lane="e_0"/>
        <vehicle id="f.55" speed="14.722826" pos="69.948570" lane="e_0"/>
        <vehicle id="f.56" speed="10.704344" pos="35.398052" lane="e_0"/>
        <vehicle id="f.57" speed="4.049331" pos="11.129651" lane="e_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="f.43" speed="11.164142" pos="475.937073" lane="e_0"/>
        <vehicle id="f.44" speed="10.270065" pos="455.952742" lane="e_0"/>
        <vehicle id="f.45" speed="11.786247" pos="436.709039" lane="e_0"/>
        <vehicle id="f.46" speed="11.436873" pos="390.073696" lane="e_0"/>
        <vehicle id="f.47" speed="10.722461" pos="368.311019" lane="e_0"/>
        <vehicle id="f.48" speed="10.473101" pos="347.845746" lane="e_0"/>
        <vehicle id="f.49" speed="12.111354" pos="327.999771" lane="e_0"/>
        <vehicle id="f.50" speed="12.430351" pos="305.306086" lane="e_0"/>
        <vehicle id="f.51" speed="12.594534" pos="281.287999" lane="e_0"/>
        <vehicle id="f.52" speed="12.501204" pos="194.174303" lane="e_0"/>
        <vehicle id="f.53" speed="11.574961" pos="170.060896" lane="e_0"/>
        <vehicle id="f.54" speed="15.012208" pos="134.471330" lane="e_0"/>
        <vehicle id="f.55" speed="14.693599" pos="84.642169" lane="e_0"/>
        <vehicle id="f.56" speed="12.416108" pos="47.814160" lane="e_0"/>
        <vehicle id="f.57" speed="5.486507" pos="16.616158" lane="e_0"/>
        <vehicle id="f.58" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="f.43" speed="11.393616" pos="487.330689" lane="e_0"/>
        <vehicle id="f.44" speed="10.314954" pos="466.267696" lane="e_0"/>
        <vehicle id="f.45" speed="9.654375" pos="446.363414" lane="e_0"/>
        <vehicle id="f.46" speed="11.694581" pos="401.768277" lane="e_0"/>
        <vehicle id="f.47" speed="11.734784" pos="380.045803" lane="e_0"/>
        <vehicle id="f.48" speed="10.321953" pos="358.167699" lane="e_0"/>
        <vehicle id="f.49" speed="10.472296" pos="338.472068" lane="e_0"/>
        <vehicle id="f.50" speed="12.467562" pos="317.773648" lane="e_0"/>
        <vehicle id="f.51" speed="12.949317" pos="294.237316" lane="e_0"/>
        <vehicle id="f.52" speed="11.428096" pos="205.602399" lane="e_0"/>
        <vehicle id="f.53" speed="12.706619" pos="182.767514" lane="e_0"/>
        <vehicle id="f.54" speed="14.555731" pos="149.027061" lane="e_0"/>
        <vehicle id="f.55" speed="14.383757" pos="99.025926" lane="e_0"/>
        <vehicle id="f.56" speed="14.155362" pos="61.969522" lane="e_0"/>
        <vehicle id="f.57" speed="7.205086" pos="23.821244" lane="e_0"/>
        <vehicle id="f.58" speed="1.893087" pos="6.993087" lane="e_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="f.43" speed="10.757134" pos="498.087823" lane="e_0"/>
        <vehicle id="f.44" speed="10.992567" pos="477.260263" lane="e_0"/>
        <vehicle id="f.45" speed="10.663926" pos="457.027341" lane="e_0"/>
        <vehicle id="f.46" speed="10.820470" pos="412.588747" lane="e_0"/>
        <vehicle id="f.47" speed="11.394660" pos="391.440463" lane="e_0"/>
        <vehicle id="f.48" speed="11.937919" pos="370.105618" lane="e_0"/>
        <vehicle id="f.49" speed="9.909526" pos="348.381593" lane="e_0"/>
        <vehicle id="f.50" speed="10.252062" pos="328.025710" lane="e_0"/>
        <vehicle id="f.51" speed="12.761626" pos="306.998943" lane="e_0"/>
        <vehicle id="f.52" speed="12.287693" pos="217.890092" lane="e_0"/>
        <vehicle id="f.53" speed="11.624269" pos="194.391784" lane="e_0"/>
        <vehicle id="f.54" speed="15.093903" pos="164.120964" lane="e_0"/>
        <vehicle id="f.55" speed="13.708427" pos="112.734353" lane="e_0"/>
        <vehicle id="f.56" speed="15.584410" pos="77.553932" lane="e_0"/>
        <vehicle id="f.57" speed="8.884214" pos="32.705458" lane="e_0"/>
        <vehicle id="f.58" speed="4.058876" pos="11.051963" lane="e_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="f.44" speed="11.303313" pos="488.563576" lane="e_0"/>
        <vehicle id="f.45" speed="10.665640" pos="467.692980" lane="e_0"/>
        <vehicle id="f.46" speed="10.565436" pos="423.154183" lane="e_0"/>
        <vehicle id="f.47" speed="10.878559" pos="402.319021" lane="e_0"/>
        <vehicle id="f.48" speed="12.070137" pos="382.175755" lane="e_0"/>
        <vehicle id="f.49" speed="11.705331" pos="360.086924" lane="e_0"/>
        <vehicle id="f.50" speed="9.982624" pos="338.008333" lane="e_0"/>
        <vehicle id="f.51" speed="10.364765" pos="317.363708" lane="e_0"/>
        <vehicle id="f.52" speed="12.360576" pos="230.250668" lane="e_0"/>
        <vehicle id="f.53" speed="13.311987" pos="207.703771" lane="e_0"/>
        <vehicle id="f.54" speed="13.733461" pos="177.854426" lane="e_0"/>
        <vehicle id="f.55" speed="13.690777" pos="126.425130" lane="e_0"/>
        <vehicle id="f.56" speed="14.543220" pos="92.097152" lane="e_0"/>
        <vehicle id="f.57" speed="10.350818" pos="43.056276" lane="e_0"/>
        <vehicle id="f.58" speed="6.053765" pos="17.105728" lane="e_0"/>
        <vehicle id="f.59" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="f.45" speed="10.849281" pos="478.542261" lane="e_0"/>
        <vehicle id="f.46" speed="10.700991" pos="433.855174" lane="e_0"/>
        <vehicle id="f.47" speed="11.481655" pos="413.800677" lane="e_0"/>
        <vehicle id="f.48" speed="11.298930" pos="393.474685" lane="e_0"/>
        <vehicle id="f.49" speed="11.843437" pos="371.930361" lane="e_0"/>
        <vehicle id="f.50" speed="12.146969" pos="350.155302" lane="e_0"/>
        <vehicle id="f.51" speed="10.739078" pos="328.102786" lane="e_0"/>
        <vehicle id="f.52" speed="11.640003" pos="241.890671" lane="e_0"/>
        <vehicle id="f.53" speed="12.074371" pos="219.778142" lane="e_0"/>
        <vehicle id="f.54" speed="15.089458" pos="192.943884" lane="e_0"/>
        <vehicle id="f.55" speed="14.834453" pos="141.259583" lane="e_0"/>
        <vehicle id="f.56" speed="14.729573" pos="106.826725" lane="e_0"/>
        <vehicle id="f.57" speed="11.383488" pos="54.439764" lane="e_0"/>
        <vehicle id="f.58" speed="7.571990" pos="24.677719" lane="e_0"/>
        <vehicle id="f.59" speed="1.616373" pos="6.716373" lane="e_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="f.45" speed="12.789573" pos="491.331833" lane="e_0"/>
        <vehicle id="f.46" speed="11.438258" pos="445.293432" lane="e_0"/>
        <vehicle id="f.47" speed="11.310192" pos="425.110868" lane="e_0"/>
        <vehicle id="f.48" speed="11.678361" pos="405.153047" lane="e_0"/>
        <vehicle id="f.49" speed="11.840579" pos="383.770940" lane="e_0"/>
        <vehicle id="f.50" speed="12.544317" pos="362.699619" lane="e_0"/>
        <vehicle id="f.51" speed="12.146480" pos="340.249266" lane="e_0"/>
        <vehicle id="f.52" speed="12.182200" pos="254.072872" lane="e_0"/>
        <vehicle id="f.53" speed="11.354970" pos="231.133112" lane="e_0"/>
        <vehicle id="f.54" speed="13.517703" pos="206.461587" lane="e_0"/>
        <vehicle id="f.55" speed="14.014551" pos="155.274134" lane="e_0"/>
        <vehicle id="f.56" speed="15.642333" pos="122.469058" lane="e_0"/>
        <vehicle id="f.57" speed="11.768779" pos="66.208543" lane="e_0"/>
        <vehicle id="f.58" speed="9.682286" pos="34.360005" lane="e_0"/>
        <vehicle id="f.59" speed="3.392166" pos="10.108539" lane="e_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="f.46" speed="11.072572" pos="456.366004" lane="e_0"/>
        <vehicle id="f.47" speed="10.788410" pos="435.899279" lane="e_0"/>
        <vehicle id="f.48" speed="10.678603" pos="415.831649" lane="e_0"/>
        <vehicle id="f.49" speed="12.245627" pos="396.016567" lane="e_0"/>
        <vehicle id="f.50" speed="12.278085" pos="374.977704" lane="e_0"/>
        <vehicle id="f.51" speed="12.977650" pos="353.226916" lane="e_0"/>
        <vehicle id="f.52" speed="11.617228" pos="265.690099" lane="e_0"/>
        <vehicle id="f.53" speed="13.243764" pos="244.376876" lane="e_0"/>
        <vehicle id="f.54" speed="12.589842" pos="219.051428" lane="e_0"/>
        <vehicle id="f.55" speed="14.273996" pos="169.548130" lane="e_0"/>
        <vehicle id="f.56" speed="14.541040" pos="137.010099" lane="e_0"/>
        <vehicle id="f.57" speed="11.014366" pos="77.222909" lane="e_0"/>
        <vehicle id="f.58" speed="11.837853" pos="46.197858" lane="e_0"/>
        <vehicle id="f.59" speed="5.482369" pos="15.590909" lane="e_0"/>
        <vehicle id="f.60" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="f.46" speed="10.952145" pos="467.318149" lane="e_0"/>
        <vehicle id="f.47" speed="11.470277" pos="447.369555" lane="e_0"/>
        <vehicle id="f.48" speed="10.169513" pos="426.001163" lane="e_0"/>
        <vehicle id="f.49" speed="10.243954" pos="406.260521" lane="e_0"/>
        <vehicle id="f.50" speed="12.543109" pos="387.520813" lane="e_0"/>
        <vehicle id="f.51" speed="11.909870" pos="365.136786" lane="e_0"/>
        <vehicle id="f.52" speed="11.388167" pos="277.078266" lane="e_0"/>
        <vehicle id="f.53" speed="12.123013" pos="256.499890" lane="e_0"/>
        <vehicle id="f.54" speed="13.558743" pos="232.610171" lane="e_0"/>
        <vehicle id="f.55" speed="13.833799" pos="183.381929" lane="e_0"/>
        <vehicle id="f.56" speed="15.704742" pos="152.714840" lane="e_0"/>
        <vehicle id="f.57" speed="10.875037" pos="88.097946" lane="e_0"/>
        <vehicle id="f.58" speed="14.046600" pos="60.244458" lane="e_0"/>
        <vehicle id="f.59" speed="7.866079" pos="23.456988" lane="e_0"/>
        <vehicle id="f.60" speed="1.679376" pos="6.779376" lane="e_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="f.46" speed="10.772273" pos="478.090422" lane="e_0"/>
        <vehicle id="f.47" speed="11.363072" pos="458.732627" lane="e_0"/>
        <vehicle id="f.48" speed="11.348172" pos="437.349334" lane="e_0"/>
        <vehicle id="f.49" speed="10.102735" pos="416.363255" lane="e_0"/>
        <vehicle id="f.50" speed="9.959893" pos="397.480706" lane="e_0"/>
        <vehicle id="f.51" speed="12.873434" pos="378.010220" lane="e_0"/>
        <vehicle id="f.52" speed="12.531267" pos="289.609534" lane="e_0"/>
        <vehicle id="f.53" speed="11.144047" pos="267.643936" lane="e_0"/>
        <vehicle id="f.54" speed="13.436584" pos="246.046755" lane="e_0"/>
        <vehicle id="f.55" speed="14.776444" pos="198.158373" lane="e_0"/>
        <vehicle id="f.56" speed="14.684791" pos="167.399631" lane="e_0"/>
        <vehicle id="f.57" speed="10.973526" pos="99.071472" lane="e_0"/>
        <vehicle id="f.58" speed="12.613447" pos="72.857905" lane="e_0"/>
        <vehicle id="f.59" speed="9.200543" pos="32.657530" lane="e_0"/>
        <vehicle id="f.60" speed="3.400508" pos="10.179885" lane="e_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="f.46" speed="10.515012" pos="488.605434" lane="e_0"/>
        <vehicle id="f.47" speed="10.554035" pos="469.286662" lane="e_0"/>
        <vehicle id="f.48" speed="11.228265" pos="448.577599" lane="e_0"/>
        <vehicle id="f.49" speed="11.218628" pos="427.581884" lane="e_0"/>
        <vehicle id="f.50" speed="10.359894" pos="407.840600" lane="e_0"/>
        <vehicle id="f.51" speed="9.857042" pos="387.867262" lane="e_0"/>
        <vehicle id="f.52" speed="11.620822" pos="301.230356" lane="e_0"/>
        <vehicle id="f.53" speed="12.677015" pos="280.320951" lane="e_0"/>
        <vehicle id="f.54" speed="12.096129" pos="258.142883" lane="e_0"/>
        <vehicle id="f.55" speed="14.750595" pos="212.908968" lane="e_0"/>
        <vehicle id="f.56" speed="15.764169" pos="183.163801" lane="e_0"/>
        <vehicle id="f.57" speed="11.038557" pos="110.110029" lane="e_0"/>
        <vehicle id="f.58" speed="13.119211" pos="85.977117" lane="e_0"/>
        <vehicle id="f.59" speed="11.317159" pos="43.974690" lane="e_0"/>
        <vehicle id="f.60" speed="5.365272" pos="15.545157" lane="e_0"/>
        <vehicle id="f.61" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="f.46" speed="10.710132" pos="499.315566" lane="e_0"/>
        <vehicle id="f.47" speed="9.947736" pos="479.234398" lane="e_0"/>
        <vehicle id="f.48" speed="11.110449" pos="459.688049" lane="e_0"/>
        <vehicle id="f.49" speed="11.095464" pos="438.677348" lane="e_0"/>
        <vehicle id="f.50" speed="11.557842" pos="419.398442" lane="e_0"/>
        <vehicle id="f.51" speed="10.484368" pos="398.351631" lane="e_0"/>
        <vehicle id="f.52" speed="12.399944" pos="313.630300" lane="e_0"/>
        <vehicle id="f.53" speed="11.860968" pos="292.181919" lane="e_0"/>
        <vehicle id="f.54" speed="12.734598" pos="270.877481" lane="e_0"/>
        <vehicle id="f.55" speed="13.539647" pos="226.448615" lane="e_0"/>
        <vehicle id="f.56" speed="14.565335" pos="197.729136" lane="e_0"/>
        <vehicle id="f.57" speed="11.552488" pos="121.662517" lane="e_0"/>
        <vehicle id="f.58" speed="12.770157" pos="98.747274" lane="e_0"/>
        <vehicle id="f.59" speed="12.915666" pos="56.890356" lane="e_0"/>
        <vehicle id="f.60" speed="6.854800" pos="22.399956" lane="e_0"/>
        <vehicle id="f.61" speed="2.387289" pos="7.487289" lane="e_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="f.47" speed="10.300225" pos="489.534622" lane="e_0"/>
        <vehicle id="f.48" speed="9.573243" pos="469.261292" lane="e_0"/>
        <vehicle id="f.49" speed="11.008413" pos="449.685761" lane="e_0"/>
        <vehicle id="f.50" speed="10.935058" pos="430.333500" lane="e_0"/>
        <vehicle id="f.51" speed="11.933498" pos="410.285129" lane="e_0"/>
        <vehicle id="f.52" speed="11.514633" pos="325.144933" lane="e_0"/>
        <vehicle id="f.53" speed="12.808661" pos="304.990580" lane="e_0"/>
        <vehicle id="f.54" speed="11.503788" pos="282.381270" lane="e_0"/>
        <vehicle id="f.55" speed="13.951260" pos="240.399875" lane="e_0"/>
        <vehicle id="f.56" speed="15.160285" pos="212.889422" lane="e_0"/>
        <vehicle id="f.57" speed="11.255659" pos="132.918177" lane="e_0"/>
        <vehicle id="f.58" speed="12.669004" pos="111.416278" lane="e_0"/>
        <vehicle id="f.59" speed="13.147232" pos="70.037587" lane="e_0"/>
        <vehicle id="f.60" speed="8.326329" pos="30.726285" lane="e_0"/>
        <vehicle id="f.61" speed="3.751166" pos="11.238455" lane="e_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="f.48" speed="10.927885" pos="480.189176" lane="e_0"/>
        <vehicle id="f.49" speed="10.366313" pos="460.052074" lane="e_0"/>
        <vehicle id="f.50" speed="10.727327" pos="441.060827" lane="e_0"/>
        <vehicle id="f.51" speed="10.521845" pos="420.806973" lane="e_0"/>
        <vehicle id="f.52" speed="11.379863" pos="336.524796" lane="e_0"/>
        <vehicle id="f.53" speed="10.711824" pos="315.702404" lane="e_0"/>
        <vehicle id="f.54" speed="13.010763" pos="295.392032" lane="e_0"/>
        <vehicle id="f.55" speed="13.721341" pos="254.121216" lane="e_0"/>
        <vehicle id="f.56" speed="14.635725" pos="227.525146" lane="e_0"/>
        <vehicle id="f.57" speed="10.852647" pos="143.770824" lane="e_0"/>
        <vehicle id="f.58" speed="11.653866" pos="123.070145" lane="e_0"/>
        <vehicle id="f.59" speed="12.514347" pos="82.551934" lane="e_0"/>
        <vehicle id="f.60" speed="10.569849" pos="41.296134" lane="e_0"/>
        <vehicle id="f.61" speed="5.776178" pos="17.014633" lane="e_0"/>
        <vehicle id="f.62" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="f.48" speed="11.553800" pos="491.742976" lane="e_0"/>
        <vehicle id="f.49" speed="11.091753" pos="471.143827" lane="e_0"/>
        <vehicle id="f.50" speed="10.208823" pos="451.269650" lane="e_0"/>
        <vehicle id="f.51" speed="10.985537" pos="431.792510" lane="e_0"/>
        <vehicle id="f.52" speed="11.444235" pos="347.969031" lane="e_0"/>
        <vehicle id="f.53" speed="11.085290" pos="326.787694" lane="e_0"/>
        <vehicle id="f.54" speed="11.112066" pos="306.504098" lane="e_0"/>
        <vehicle id="f.55" speed="13.866321" pos="267.987537" lane="e_0"/>
        <vehicle id="f.56" speed="14.787737" pos="242.312883" lane="e_0"/>
        <vehicle id="f.57" speed="11.846057" pos="155.616881" lane="e_0"/>
        <vehicle id="f.58" speed="11.594517" pos="134.664662" lane="e_0"/>
        <vehicle id="f.59" speed="12.373909" pos="94.925843" lane="e_0"/>
        <vehicle id="f.60" speed="12.226101" pos="53.522236" lane="e_0"/>
        <vehicle id="f.61" speed="7.446777" pos="24.461410" lane="e_0"/>
        <vehicle id="f.62" speed="2.120916" pos="7.220916" lane="e_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="f.49" speed="10.944918" pos="482.088744" lane="e_0"/>
        <vehicle id="f.50" speed="10.905902" pos="462.175552" lane="e_0"/>
        <vehicle id="f.51" speed="10.182756" pos="441.975266" lane="e_0"/>
        <vehicle id="f.52" speed="11.900361" pos="359.869392" lane="e_0"/>
        <vehicle id="f.53" speed="10.930951" pos="337.718645" lane="e_0"/>
        <vehicle id="f.54" speed="11.444039" pos="317.948137" lane="e_0"/>
        <vehicle id="f.55" speed="14.594726" pos="282.582263" lane="e_0"/>
        <vehicle id="f.56" speed="14.678343" pos="256.991226" lane="e_0"/>
        <vehicle id="f.57" speed="10.977314" pos="166.594195" lane="e_0"/>
        <vehicle id="f.58" speed="12.262597" pos="146.927259" lane="e_0"/>
        <vehicle id="f.59" speed="12.492893" pos="107.418736" lane="e_0"/>
        <vehicle id="f.60" speed="12.873513" pos="66.395748" lane="e_0"/>
        <vehicle id="f.61" speed="9.044578" pos="33.505989" lane="e_0"/>
        <vehicle id="f.62" speed="4.131114" pos="11.352030" lane="e_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="f.49" speed="12.446699" pos="494.535444" lane="e_0"/>
        <vehicle id="f.50" speed="10.744548" pos="472.920101" lane="e_0"/>
        <vehicle id="f.51" speed="10.514366" pos="452.489632" lane="e_0"/>
        <vehicle id="f.52" speed="12.583344" pos="372.452736" lane="e_0"/>
        <vehicle id="f.53" speed="12.002737" pos="349.721382" lane="e_0"/>
        <vehicle id="f.54" speed="10.341299" pos="328.289436" lane="e_0"/>
        <vehicle id="f.55" speed="14.665291" pos="297.247554" lane="e_0"/>
        <vehicle id="f.56" speed="15.086135" pos="272.077361" lane="e_0"/>
        <vehicle id="f.57" speed="12.064240" pos="178.658435" lane="e_0"/>
        <vehicle id="f.58" speed="10.188134" pos="157.115394" lane="e_0"/>
        <vehicle id="f.59" speed="12.305367" pos="119.724103" lane="e_0"/>
        <vehicle id="f.60" speed="11.815503" pos="78.211251" lane="e_0"/>
        <vehicle id="f.61" speed="10.842933" pos="44.348922" lane="e_0"/>
        <vehicle id="f.62" speed="6.490017" pos="17.842047" lane="e_0"/>
        <vehicle id="f.63" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="f.50" speed="12.401854" pos="485.321955" lane="e_0"/>
        <vehicle id="f.51" speed="10.846876" pos="463.336508" lane="e_0"/>
        <vehicle id="f.52" speed="12.604963" pos="385.057698" lane="e_0"/>
        <vehicle id="f.53" speed="13.313180" pos="363.034562" lane="e_0"/>
        <vehicle id="f.54" speed="11.867648" pos="340.157084" lane="e_0"/>
        <vehicle id="f.55" speed="14.268129" pos="311.515682" lane="e_0"/>
        <vehicle id="f.56" speed="14.626768" pos="286.704129" lane="e_0"/>
        <vehicle id="f.57" speed="11.215289" pos="189.873724" lane="e_0"/>
        <vehicle id="f.58" speed="12.401705" pos="169.517099" lane="e_0"/>
        <vehicle id="f.59" speed="12.943071" pos="132.667175" lane="e_0"/>
        <vehicle id="f.60" speed="12.347332" pos="90.558583" lane="e_0"/>
        <vehicle id="f.61" speed="11.922237" pos="56.271158" lane="e_0"/>
        <vehicle id="f.62" speed="8.796815" pos="26.638863" lane="e_0"/>
        <vehicle id="f.63" speed="1.960927" pos="7.060927" lane="e_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="f.50" speed="14.010120" pos="499.332075" lane="e_0"/>
        <vehicle id="f.51" speed="13.012580" pos="476.349088" lane="e_0"/>
        <vehicle id="f.52" speed="11.759589" pos="396.817287" lane="e_0"/>
        <vehicle id="f.53" speed="12.487458" pos="375.522019" lane="e_0"/>
        <vehicle id="f.54" speed="13.452006" pos="353.609090" lane="e_0"/>
        <vehicle id="f.55" speed="14.244233" pos="325.759915" lane="e_0"/>
        <vehicle id="f.56" speed="14.261392" pos="300.965521" lane="e_0"/>
        <vehicle id="f.57" speed="11.069697" pos="200.943421" lane="e_0"/>
        <vehicle id="f.58" speed="11.198847" pos="180.715946" lane="e_0"/>
        <vehicle id="f.59" speed="13.098998" pos="145.766173" lane="e_0"/>
        <vehicle id="f.60" speed="11.793611" pos="102.352194" lane="e_0"/>
        <vehicle id="f.61" speed="11.591133" pos="67.862291" lane="e_0"/>
        <vehicle id="f.62" speed="11.202360" pos="37.841223" lane="e_0"/>
        <vehicle id="f.63" speed="4.545820" pos="11.606747" lane="e_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="f.51" speed="14.283906" pos="490.632994" lane="e_0"/>
        <vehicle id="f.52" speed="11.721970" pos="408.539257" lane="e_0"/>
        <vehicle id="f.53" speed="11.927573" pos="387.449593" lane="e_0"/>
        <vehicle id="f.54" speed="12.614740" pos="366.223830" lane="e_0"/>
        <vehicle id="f.55" speed="14.211989" pos="339.971904" lane="e_0"/>
        <vehicle id="f.56" speed="13.739413" pos="314.704934" lane="e_0"/>
        <vehicle id="f.57" speed="11.326497" pos="212.269919" lane="e_0"/>
        <vehicle id="f.58" speed="10.683503" pos="191.399449" lane="e_0"/>
        <vehicle id="f.59" speed="13.123308" pos="158.889481" lane="e_0"/>
        <vehicle id="f.60" speed="12.219189" pos="114.571383" lane="e_0"/>
        <vehicle id="f.61" speed="11.279443" pos="79.141734" lane="e_0"/>
        <vehicle id="f.62" speed="11.184852" pos="49.026075" lane="e_0"/>
        <vehicle id="f.63" speed="6.027661" pos="17.634409" lane="e_0"/>
        <vehicle id="f.64" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="f.52" speed="11.592758" pos="420.132015" lane="e_0"/>
        <vehicle id="f.53" speed="11.164038" pos="398.613630" lane="e_0"/>
        <vehicle id="f.54" speed="12.475132" pos="378.698962" lane="e_0"/>
        <vehicle id="f.55" speed="13.428530" pos="353.400434" lane="e_0"/>
        <vehicle id="f.56" speed="14.475825" pos="329.180759" lane="e_0"/>
        <vehicle id="f.57" speed="11.132614" pos="223.402533" lane="e_0"/>
        <vehicle id="f.58" speed="11.871079" pos="203.270528" lane="e_0"/>
        <vehicle id="f.59" speed="13.312770" pos="172.202251" lane="e_0"/>
        <vehicle id="f.60" speed="12.758609" pos="127.329993" lane="e_0"/>
        <vehicle id="f.61" speed="12.049289" pos="91.191023" lane="e_0"/>
        <vehicle id="f.62" speed="10.886368" pos="59.912443" lane="e_0"/>
        <vehicle id="f.63" speed="7.885485" pos="25.519894" lane="e_0"/>
        <vehicle id="f.64" speed="2.414756" pos="7.514756" lane="e_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="f.52" speed="12.582686" pos="432.714701" lane="e_0"/>
        <vehicle id="f.53" speed="11.752412" pos="410.366043" lane="e_0"/>
        <vehicle id="f.54" speed="10.953518" pos="389.652480" lane="e_0"/>
        <vehicle id="f.55" speed="13.258346" pos="366.658780" lane="e_0"/>
        <vehicle id="f.56" speed="13.995480" pos="343.176239" lane="e_0"/>
        <vehicle id="f.57" speed="11.193320" pos="234.595852" lane="e_0"/>
        <vehicle id="f.58" speed="11.182256" pos="214.452784" lane="e_0"/>
        <vehicle id="f.59" speed="12.774926" pos="184.977177" lane="e_0"/>
        <vehicle id="f.60" speed="12.064722" pos="139.394714" lane="e_0"/>
        <vehicle id="f.61" speed="12.170217" pos="103.361240" lane="e_0"/>
        <vehicle id="f.62" speed="10.945420" pos="70.857863" lane="e_0"/>
        <vehicle id="f.63" speed="10.061086" pos="35.580980" lane="e_0"/>
        <vehicle id="f.64" speed="4.920615" pos="12.435370" lane="e_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="f.52" speed="11.933539" pos="444.648240" lane="e_0"/>
        <vehicle id="f.53" speed="12.643162" pos="423.009205" lane="e_0"/>
        <vehicle id="f.54" speed="12.124903" pos="401.777382" lane="e_0"/>
        <vehicle id="f.55" speed="11.319285" pos="377.978065" lane="e_0"/>
        <vehicle id="f.56" speed="13.543743" pos="356.719982" lane="e_0"/>
        <vehicle id="f.57" speed="11.999263" pos="246.595115" lane="e_0"/>
        <vehicle id="f.58" speed="11.633072" pos="226.085855" lane="e_0"/>
        <vehicle id="f.59" speed="12.430601" pos="197.407777" lane="e_0"/>
        <vehicle id="f.60" speed="12.971116" pos="152.365830" lane="e_0"/>
        <vehicle id="f.61" speed="11.717777" pos="115.079017" lane="e_0"/>
        <vehicle id="f.62" speed="11.653029" pos="82.510892" lane="e_0"/>
        <vehicle id="f.63" speed="12.242363" pos="47.823342" lane="e_0"/>
        <vehicle id="f.64" speed="7.348084" pos="19.783455" lane="e_0"/>
        <vehicle id="f.65" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="f.52" speed="11.335858" pos="455.984098" lane="e_0"/>
        <vehicle id="f.53" speed="11.930568" pos="434.939773" lane="e_0"/>
        <vehicle id="f.54" speed="12.744599" pos="414.521981" lane="e_0"/>
        <vehicle id="f.55" speed="12.615726" pos="390.593791" lane="e_0"/>
        <vehicle id="f.56" speed="11.230732" pos="367.950714" lane="e_0"/>
        <vehicle id="f.57" speed="11.065761" pos="257.660876" lane="e_0"/>
        <vehicle id="f.58" speed="11.267722" pos="237.353578" lane="e_0"/>
        <vehicle id="f.59" speed="13.242274" pos="210.650051" lane="e_0"/>
        <vehicle id="f.60" speed="13.019729" pos="165.385560" lane="e_0"/>
        <vehicle id="f.61" speed="11.965192" pos="127.044208" lane="e_0"/>
        <vehicle id="f.62" speed="11.297528" pos="93.808420" lane="e_0"/>
        <vehicle id="f.63" speed="14.706424" pos="62.529767" lane="e_0"/>
        <vehicle id="f.64" speed="8.711069" pos="28.494524" lane="e_0"/>
        <vehicle id="f.65" speed="1.772641" pos="6.872641" lane="e_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="f.52" speed="12.445078" pos="468.429176" lane="e_0"/>
        <vehicle id="f.53" speed="11.153262" pos="446.093034" lane="e_0"/>
        <vehicle id="f.54" speed="11.094221" pos="425.616203" lane="e_0"/>
        <vehicle id="f.55" speed="13.813035" pos="404.406826" lane="e_0"/>
        <vehicle id="f.56" speed="12.684634" pos="380.635348" lane="e_0"/>
        <vehicle id="f.57" speed="10.889448" pos="268.550324" lane="e_0"/>
        <vehicle id="f.58" speed="10.844354" pos="248.197932" lane="e_0"/>
        <vehicle id="f.59" speed="13.434906" pos="224.084957" lane="e_0"/>
        <vehicle id="f.60" speed="12.276441" pos="177.662000" lane="e_0"/>
        <vehicle id="f.61" speed="11.479234" pos="138.523442" lane="e_0"/>
        <vehicle id="f.62" speed="11.780542" pos="105.588962" lane="e_0"/>
        <vehicle id="f.63" speed="14.046398" pos="76.576165" lane="e_0"/>
        <vehicle id="f.64" speed="10.095307" pos="38.589831" lane="e_0"/>
        <vehicle id="f.65" speed="3.240381" pos="10.113021" lane="e_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="f.52" speed="11.375008" pos="479.804184" lane="e_0"/>
        <vehicle id="f.53" speed="12.313453" pos="458.406487" lane="e_0"/>
        <vehicle id="f.54" speed="10.947889" pos="436.564092" lane="e_0"/>
        <vehicle id="f.55" speed="10.923360" pos="415.330186" lane="e_0"/>
        <vehicle id="f.56" speed="13.408946" pos="394.044294" lane="e_0"/>
        <vehicle id="f.57" speed="11.665239" pos="280.215563" lane="e_0"/>
        <vehicle id="f.58" speed="10.747494" pos="258.945426" lane="e_0"/>
        <vehicle id="f.59" speed="11.707622" pos="235.792579" lane="e_0"/>
        <vehicle id="f.60" speed="12.443550" pos="190.105550" lane="e_0"/>
        <vehicle id="f.61" speed="12.078770" pos="150.602212" lane="e_0"/>
        <vehicle id="f.62" speed="11.309963" pos="116.898925" lane="e_0"/>
        <vehicle id="f.63" speed="13.479959" pos="90.056124" lane="e_0"/>
        <vehicle id="f.64" speed="11.976405" pos="50.566236" lane="e_0"/>
        <vehicle id="f.65" speed="5.128511" pos="15.241532" lane="e_0"/>
        <vehicle id="f.66" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="f.52" speed="11.829845" pos="491.634030" lane="e_0"/>
        <vehicle id="f.53" speed="11.153084" pos="469.559571" lane="e_0"/>
        <vehicle id="f.54" speed="11.970451" pos="448.534543" lane="e_0"/>
        <vehicle id="f.55" speed="11.288214" pos="426.618400" lane="e_0"/>
        <vehicle id="f.56" speed="11.252029" pos="405.296323" lane="e_0"/>
        <vehicle id="f.57" speed="11.269873" pos="291.485436" lane="e_0"/>
        <vehicle id="f.58" speed="12.313558" pos="271.258984" lane="e_0"/>
        <vehicle id="f.59" speed="11.697955" pos="247.490534" lane="e_0"/>
        <vehicle id="f.60" speed="12.860069" pos="202.965619" lane="e_0"/>
        <vehicle id="f.61" speed="11.231853" pos="161.834065" lane="e_0"/>
        <vehicle id="f.62" speed="11.598840" pos="128.497764" lane="e_0"/>
        <vehicle id="f.63" speed="13.759313" pos="103.815437" lane="e_0"/>
        <vehicle id="f.64" speed="13.634130" pos="64.200366" lane="e_0"/>
        <vehicle id="f.65" speed="7.650053" pos="22.891585" lane="e_0"/>
        <vehicle id="f.66" speed="1.828738" pos="6.928738" lane="e_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="f.53" speed="11.899001" pos="481.458572" lane="e_0"/>
        <vehicle id="f.54" speed="11.735991" pos="460.270534" lane="e_0"/>
        <vehicle id="f.55" speed="12.162286" pos="438.780686" lane="e_0"/>
        <vehicle id="f.56" speed="10.999183" pos="416.295506" lane="e_0"/>
        <vehicle id="f.57" speed="11.306059" pos="302.791495" lane="e_0"/>
        <vehicle id="f.58" speed="11.470088" pos="282.729072" lane="e_0"/>
        <vehicle id="f.59" speed="13.074746" pos="260.565281" lane="e_0"/>
        <vehicle id="f.60" speed="11.804643" pos="214.770262" lane="e_0"/>
        <vehicle id="f.61" speed="11.571682" pos="173.405746" lane="e_0"/>
        <vehicle id="f.62" speed="11.731064" pos="140.228829" lane="e_0"/>
        <vehicle id="f.63" speed="12.492106" pos="116.307543" lane="e_0"/>
        <vehicle id="f.64" speed="14.810284" pos="79.010650" lane="e_0"/>
        <vehicle id="f.65" speed="9.116670" pos="32.008256" lane="e_0"/>
        <vehicle id="f.66" speed="3.402130" pos="10.330867" lane="e_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="f.53" speed="13.935249" pos="495.393821" lane="e_0"/>
        <vehicle id="f.54" speed="11.638693" pos="471.909227" lane="e_0"/>
        <vehicle id="f.55" speed="12.430183" pos="451.210869" lane="e_0"/>
        <vehicle id="f.56" speed="12.455263" pos="428.750769" lane="e_0"/>
        <vehicle id="f.57" speed="11.896350" pos="314.687845" lane="e_0"/>
        <vehicle id="f.58" speed="11.002542" pos="293.731613" lane="e_0"/>
        <vehicle id="f.59" speed="12.507203" pos="273.072483" lane="e_0"/>
        <vehicle id="f.60" speed="12.138306" pos="226.908568" lane="e_0"/>
        <vehicle id="f.61" speed="11.333677" pos="184.739423" lane="e_0"/>
        <vehicle id="f.62" speed="11.872038" pos="152.100867" lane="e_0"/>
        <vehicle id="f.63" speed="12.862129" pos="129.169672" lane="e_0"/>
        <vehicle id="f.64" speed="13.751803" pos="92.762453" lane="e_0"/>
        <vehicle id="f.65" speed="11.011448" pos="43.019704" lane="e_0"/>
        <vehicle id="f.66" speed="4.734899" pos="15.065766" lane="e_0"/>
        <vehicle id="f.67" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="f.54" speed="13.393270" pos="485.302496" lane="e_0"/>
        <vehicle id="f.55" speed="12.052263" pos="463.263133" lane="e_0"/>
        <vehicle id="f.56" speed="13.013750" pos="441.764519" lane="e_0"/>
        <vehicle id="f.57" speed="11.582284" pos="326.270129" lane="e_0"/>
        <vehicle id="f.58" speed="11.531680" pos="305.263294" lane="e_0"/>
        <vehicle id="f.59" speed="11.434342" pos="284.506825" lane="e_0"/>
        <vehicle id="f.60" speed="12.979410" pos="239.887978" lane="e_0"/>
        <vehicle id="f.61" speed="11.638999" pos="196.378423" lane="e_0"/>
        <vehicle id="f.62" speed="12.129181" pos="164.230047" lane="e_0"/>
        <vehicle id="f.63" speed="12.793438" pos="141.963110" lane="e_0"/>
        <vehicle id="f.64" speed="14.712049" pos="107.474502" lane="e_0"/>
        <vehicle id="f.65" speed="12.518860" pos="55.538564" lane="e_0"/>
        <vehicle id="f.66" speed="6.733489" pos="21.799255" lane="e_0"/>
        <vehicle id="f.67" speed="2.373549" pos="7.473549" lane="e_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="f.54" speed="14.169692" pos="499.472188" lane="e_0"/>
        <vehicle id="f.55" speed="12.457211" pos="475.720344" lane="e_0"/>
        <vehicle id="f.56" speed="11.755394" pos="453.519913" lane="e_0"/>
        <vehicle id="f.57" speed="11.565844" pos="337.835974" lane="e_0"/>
        <vehicle id="f.58" speed="11.257950" pos="316.521243" lane="e_0"/>
        <vehicle id="f.59" speed="11.006158" pos="295.512983" lane="e_0"/>
        <vehicle id="f.60" speed="12.520127" pos="252.408105" lane="e_0"/>
        <vehicle id="f.61" speed="11.365525" pos="207.743947" lane="e_0"/>
        <vehicle id="f.62" speed="11.719314" pos="175.949361" lane="e_0"/>
        <vehicle id="f.63" speed="12.052144" pos="154.015255" lane="e_0"/>
        <vehicle id="f.64" speed="14.564687" pos="122.039189" lane="e_0"/>
        <vehicle id="f.65" speed="14.120819" pos="69.659383" lane="e_0"/>
        <vehicle id="f.66" speed="8.049544" pos="29.848799" lane="e_0"/>
        <vehicle id="f.67" speed="4.317250" pos="11.790799" lane="e_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="f.55" speed="13.983689" pos="489.704033" lane="e_0"/>
        <vehicle id="f.56" speed="12.077477" pos="465.597389" lane="e_0"/>
        <vehicle id="f.57" speed="11.438329" pos="349.274303" lane="e_0"/>
        <vehicle id="f.58" speed="11.562862" pos="328.084105" lane="e_0"/>
        <vehicle id="f.59" speed="11.243244" pos="306.756227" lane="e_0"/>
        <vehicle id="f.60" speed="12.503068" pos="264.911173" lane="e_0"/>
        <vehicle id="f.61" speed="12.144706" pos="219.888653" lane="e_0"/>
        <vehicle id="f.62" speed="11.226194" pos="187.175555" lane="e_0"/>
        <vehicle id="f.63" speed="12.109741" pos="166.124996" lane="e_0"/>
        <vehicle id="f.64" speed="14.414367" pos="136.453556" lane="e_0"/>
        <vehicle id="f.65" speed="14.454841" pos="84.114224" lane="e_0"/>
        <vehicle id="f.66" speed="9.514094" pos="39.362893" lane="e_0"/>
        <vehicle id="f.67" speed="6.140210" pos="17.931009" lane="e_0"/>
        <vehicle id="f.68" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="f.56" speed="13.608335" pos="479.205724" lane="e_0"/>
        <vehicle id="f.57" speed="11.558287" pos="360.832590" lane="e_0"/>
        <vehicle id="f.58" speed="11.337107" pos="339.421212" lane="e_0"/>
        <vehicle id="f.59" speed="11.957658" pos="318.713884" lane="e_0"/>
        <vehicle id="f.60" speed="11.783495" pos="276.694667" lane="e_0"/>
        <vehicle id="f.61" speed="11.412864" pos="231.301517" lane="e_0"/>
        <vehicle id="f.62" speed="11.800018" pos="198.975573" lane="e_0"/>
        <vehicle id="f.63" speed="10.814577" pos="176.939573" lane="e_0"/>
        <vehicle id="f.64" speed="14.505584" pos="150.959140" lane="e_0"/>
        <vehicle id="f.65" speed="14.969025" pos="99.083249" lane="e_0"/>
        <vehicle id="f.66" speed="11.615093" pos="50.977986" lane="e_0"/>
        <vehicle id="f.67" speed="7.930353" pos="25.861362" lane="e_0"/>
        <vehicle id="f.68" speed="1.994443" pos="7.094443" lane="e_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="f.56" speed="14.971902" pos="494.177626" lane="e_0"/>
        <vehicle id="f.57" speed="11.019727" pos="371.852317" lane="e_0"/>
        <vehicle id="f.58" speed="11.389270" pos="350.810482" lane="e_0"/>
        <vehicle id="f.59" speed="11.653651" pos="330.367535" lane="e_0"/>
        <vehicle id="f.60" speed="12.902230" pos="289.596897" lane="e_0"/>
        <vehicle id="f.61" speed="11.174119" pos="242.475636" lane="e_0"/>
        <vehicle id="f.62" speed="11.238457" pos="210.214030" lane="e_0"/>
        <vehicle id="f.63" speed="12.184776" pos="189.124348" lane="e_0"/>
        <vehicle id="f.64" speed="12.187786" pos="163.146927" lane="e_0"/>
        <vehicle id="f.65" speed="14.460474" pos="113.543723" lane="e_0"/>
        <vehicle id="f.66" speed="12.891073" pos="63.869059" lane="e_0"/>
        <vehicle id="f.67" speed="9.708050" pos="35.569412" lane="e_0"/>
        <vehicle id="f.68" speed="4.285637" pos="11.380080" lane="e_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="f.57" speed="10.843710" pos="382.696027" lane="e_0"/>
        <vehicle id="f.58" speed="11.193696" pos="362.004178" lane="e_0"/>
        <vehicle id="f.59" speed="11.671559" pos="342.039094" lane="e_0"/>
        <vehicle id="f.60" speed="12.536327" pos="302.133225" lane="e_0"/>
        <vehicle id="f.61" speed="11.072218" pos="253.547854" lane="e_0"/>
        <vehicle id="f.62" speed="12.079156" pos="222.293186" lane="e_0"/>
        <vehicle id="f.63" speed="11.381904" pos="200.506252" lane="e_0"/>
        <vehicle id="f.64" speed="13.518178" pos="176.665105" lane="e_0"/>
        <vehicle id="f.65" speed="14.921486" pos="128.465208" lane="e_0"/>
        <vehicle id="f.66" speed="12.998050" pos="76.867109" lane="e_0"/>
        <vehicle id="f.67" speed="11.176076" pos="46.745488" lane="e_0"/>
        <vehicle id="f.68" speed="6.359110" pos="17.739190" lane="e_0"/>
        <vehicle id="f.69" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="f.57" speed="11.527627" pos="394.223654" lane="e_0"/>
        <vehicle id="f.58" speed="10.855296" pos="372.859474" lane="e_0"/>
        <vehicle id="f.59" speed="10.947896" pos="352.986990" lane="e_0"/>
        <vehicle id="f.60" speed="12.320029" pos="314.453253" lane="e_0"/>
        <vehicle id="f.61" speed="11.715916" pos="265.263770" lane="e_0"/>
        <vehicle id="f.62" speed="11.307621" pos="233.600807" lane="e_0"/>
        <vehicle id="f.63" speed="12.043913" pos="212.550165" lane="e_0"/>
        <vehicle id="f.64" speed="12.910811" pos="189.575916" lane="e_0"/>
        <vehicle id="f.65" speed="15.030305" pos="143.495513" lane="e_0"/>
        <vehicle id="f.66" speed="12.276901" pos="89.144009" lane="e_0"/>
        <vehicle id="f.67" speed="13.267670" pos="60.013157" lane="e_0"/>
        <vehicle id="f.68" speed="8.553318" pos="26.292508" lane="e_0"/>
        <vehicle id="f.69" speed="1.339764" pos="6.439764" lane="e_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="f.57" speed="11.587764" pos="405.811418" lane="e_0"/>
        <vehicle id="f.58" speed="11.970571" pos="384.830045" lane="e_0"/>
        <vehicle id="f.59" speed="10.245310" pos="363.232300" lane="e_0"/>
        <vehicle id="f.60" speed="12.219510" pos="326.672764" lane="e_0"/>
        <vehicle id="f.61" speed="12.171179" pos="277.434949" lane="e_0"/>
        <vehicle id="f.62" speed="11.746282" pos="245.347089" lane="e_0"/>
        <vehicle id="f.63" speed="11.290025" pos="223.840190" lane="e_0"/>
        <vehicle id="f.64" speed="12.181510" pos="201.757426" lane="e_0"/>
        <vehicle id="f.65" speed="14.464558" pos="157.960071" lane="e_0"/>
        <vehicle id="f.66" speed="12.954525" pos="102.098535" lane="e_0"/>
        <vehicle id="f.67" speed="14.024394" pos="74.037552" lane="e_0"/>
        <vehicle id="f.68" speed="9.892550" pos="36.185058" lane="e_0"/>
        <vehicle id="f.69" speed="3.631628" pos="10.071392" lane="e_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="f.57" speed="11.516598" pos="417.328016" lane="e_0"/>
        <vehicle id="f.58" speed="11.913558" pos="396.743603" lane="e_0"/>
        <vehicle id="f.59" speed="12.372430" pos="375.604731" lane="e_0"/>
        <vehicle id="f.60" speed="11.924445" pos="338.597209" lane="e_0"/>
        <vehicle id="f.61" speed="12.087373" pos="289.522322" lane="e_0"/>
        <vehicle id="f.62" speed="11.594397" pos="256.941487" lane="e_0"/>
        <vehicle id="f.63" speed="12.278802" pos="236.118992" lane="e_0"/>
        <vehicle id="f.64" speed="11.957115" pos="213.714541" lane="e_0"/>
        <vehicle id="f.65" speed="14.567180" pos="172.527251" lane="e_0"/>
        <vehicle id="f.66" speed="12.541250" pos="114.639785" lane="e_0"/>
        <vehicle id="f.67" speed="14.101948" pos="88.139499" lane="e_0"/>
        <vehicle id="f.68" speed="11.622343" pos="47.807401" lane="e_0"/>
        <vehicle id="f.69" speed="5.154079" pos="15.225471" lane="e_0"/>
        <vehicle id="f.70" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="f.57" speed="11.917040" pos="429.245056" lane="e_0"/>
        <vehicle id="f.58" speed="11.478716" pos="408.222319" lane="e_0"/>
        <vehicle id="f.59" speed="11.904065" pos="387.508796" lane="e_0"/>
        <vehicle id="f.60" speed="12.749939" pos="351.347149" lane="e_0"/>
        <vehicle id="f.61" speed="11.418669" pos="300.940992" lane="e_0"/>
        <vehicle id="f.62" speed="11.366741" pos="268.308227" lane="e_0"/>
        <vehicle id="f.63" speed="10.936938" pos="247.055930" lane="e_0"/>
        <vehicle id="f.64" speed="12.234875" pos="225.949416" lane="e_0"/>
        <vehicle id="f.65" speed="14.914600" pos="187.441851" lane="e_0"/>
        <vehicle id="f.66" speed="12.907507" pos="127.547291" lane="e_0"/>
        <vehicle id="f.67" speed="13.928420" pos="102.067920" lane="e_0"/>
        <vehicle id="f.68" speed="14.004438" pos="61.811838" lane="e_0"/>
        <vehicle id="f.69" speed="7.260913" pos="22.486384" lane="e_0"/>
        <vehicle id="f.70" speed="2.552327" pos="7.652327" lane="e_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="f.57" speed="11.319324" pos="440.564381" lane="e_0"/>
        <vehicle id="f.58" speed="11.494617" pos="419.716936" lane="e_0"/>
        <vehicle id="f.59" speed="11.592900" pos="399.101695" lane="e_0"/>
        <vehicle id="f.60" speed="12.210322" pos="363.557471" lane="e_0"/>
        <vehicle id="f.61" speed="11.489353" pos="312.430345" lane="e_0"/>
        <vehicle id="f.62" speed="11.552009" pos="279.860236" lane="e_0"/>
        <vehicle id="f.63" speed="11.145265" pos="258.201196" lane="e_0"/>
        <vehicle id="f.64" speed="10.729042" pos="236.678458" lane="e_0"/>
        <vehicle id="f.65" speed="14.325885" pos="201.767736" lane="e_0"/>
        <vehicle id="f.66" speed="12.077290" pos="139.624581" lane="e_0"/>
        <vehicle id="f.67" speed="13.743067" pos="115.810987" lane="e_0"/>
        <vehicle id="f.68" speed="14.431921" pos="76.243760" lane="e_0"/>
        <vehicle id="f.69" speed="8.737432" pos="31.223816" lane="e_0"/>
        <vehicle id="f.70" speed="4.023574" pos="11.675902" lane="e_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="f.57" speed="11.380942" pos="451.945322" lane="e_0"/>
        <vehicle id="f.58" speed="11.727438" pos="431.444373" lane="e_0"/>
        <vehicle id="f.59" speed="11.332614" pos="410.434309" lane="e_0"/>
        <vehicle id="f.60" speed="12.927772" pos="376.485243" lane="e_0"/>
        <vehicle id="f.61" speed="12.138475" pos="324.568820" lane="e_0"/>
        <vehicle id="f.62" speed="11.818355" pos="291.678590" lane="e_0"/>
        <vehicle id="f.63" speed="11.137985" pos="269.339181" lane="e_0"/>
        <vehicle id="f.64" speed="12.029876" pos="248.708334" lane="e_0"/>
        <vehicle id="f.65" speed="15.083024" pos="216.850760" lane="e_0"/>
        <vehicle id="f.66" speed="12.434141" pos="152.058722" lane="e_0"/>
        <vehicle id="f.67" speed="13.188588" pos="128.999575" lane="e_0"/>
        <vehicle id="f.68" speed="13.975295" pos="90.219054" lane="e_0"/>
        <vehicle id="f.69" speed="11.270226" pos="42.494043" lane="e_0"/>
        <vehicle id="f.70" speed="6.572428" pos="18.248329" lane="e_0"/>
        <vehicle id="f.71" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="f.57" speed="11.274520" pos="463.219843" lane="e_0"/>
        <vehicle id="f.58" speed="11.761868" pos="443.206241" lane="e_0"/>
        <vehicle id="f.59" speed="12.029202" pos="422.463511" lane="e_0"/>
        <vehicle id="f.60" speed="12.485409" pos="388.970653" lane="e_0"/>
        <vehicle id="f.61" speed="11.948905" pos="336.517726" lane="e_0"/>
        <vehicle id="f.62" speed="10.954991" pos="302.633582" lane="e_0"/>
        <vehicle id="f.63" speed="12.709917" pos="282.049098" lane="e_0"/>
        <vehicle id="f.64" speed="11.390936" pos="260.099270" lane="e_0"/>
        <vehicle id="f.65" speed="15.108584" pos="231.959344" lane="e_0"/>
        <vehicle id="f.66" speed="12.465256" pos="164.523977" lane="e_0"/>
        <vehicle id="f.67" speed="12.715404" pos="141.714979" lane="e_0"/>
        <vehicle id="f.68" speed="15.138837" pos="105.357892" lane="e_0"/>
        <vehicle id="f.69" speed="12.975556" pos="55.469599" lane="e_0"/>
        <vehicle id="f.70" speed="8.979582" pos="27.227911" lane="e_0"/>
        <vehicle id="f.71" speed="2.083407" pos="7.183407" lane="e_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="f.57" speed="10.823905" pos="474.043747" lane="e_0"/>
        <vehicle id="f.58" speed="11.063348" pos="454.269589" lane="e_0"/>
        <vehicle id="f.59" speed="11.000501" pos="433.464012" lane="e_0"/>
        <vehicle id="f.60" speed="12.181510" pos="401.152162" lane="e_0"/>
        <vehicle id="f.61" speed="12.176497" pos="348.694223" lane="e_0"/>
        <vehicle id="f.62" speed="12.146435" pos="314.780017" lane="e_0"/>
        <vehicle id="f.63" speed="10.427134" pos="292.476232" lane="e_0"/>
        <vehicle id="f.64" speed="12.869484" pos="272.968755" lane="e_0"/>
        <vehicle id="f.65" speed="13.399344" pos="245.358688" lane="e_0"/>
        <vehicle id="f.66" speed="11.859634" pos="176.383611" lane="e_0"/>
        <vehicle id="f.67" speed="12.284543" pos="153.999522" lane="e_0"/>
        <vehicle id="f.68" speed="14.438736" pos="119.796628" lane="e_0"/>
        <vehicle id="f.69" speed="13.790544" pos="69.260143" lane="e_0"/>
        <vehicle id="f.70" speed="11.249090" pos="38.477001" lane="e_0"/>
        <vehicle id="f.71" speed="4.013132" pos="11.196540" lane="e_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="f.57" speed="11.428275" pos="485.472022" lane="e_0"/>
        <vehicle id="f.58" speed="10.671489" pos="464.941078" lane="e_0"/>
        <vehicle id="f.59" speed="11.364975" pos="444.828987" lane="e_0"/>
        <vehicle id="f.60" speed="12.206344" pos="413.358507" lane="e_0"/>
        <vehicle id="f.61" speed="11.491001" pos="360.185223" lane="e_0"/>
        <vehicle id="f.62" speed="11.987482" pos="326.767500" lane="e_0"/>
        <vehicle id="f.63" speed="12.863670" pos="305.339901" lane="e_0"/>
        <vehicle id="f.64" speed="10.914616" pos="283.883370" lane="e_0"/>
        <vehicle id="f.65" speed="14.664480" pos="260.023167" lane="e_0"/>
        <vehicle id="f.66" speed="12.724352" pos="189.107963" lane="e_0"/>
        <vehicle id="f.67" speed="12.680847" pos="166.680369" lane="e_0"/>
        <vehicle id="f.68" speed="14.276797" pos="134.073425" lane="e_0"/>
        <vehicle id="f.69" speed="13.159940" pos="82.420083" lane="e_0"/>
        <vehicle id="f.70" speed="13.586680" pos="52.063681" lane="e_0"/>
        <vehicle id="f.71" speed="5.660364" pos="16.856904" lane="e_0"/>
        <vehicle id="f.72" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="f.57" speed="11.231062" pos="496.703084" lane="e_0"/>
        <vehicle id="f.58" speed="11.751068" pos="476.692146" lane="e_0"/>
        <vehicle id="f.59" speed="10.057137" pos="454.886124" lane="e_0"/>
        <vehicle id="f.60" speed="12.828414" pos="426.186921" lane="e_0"/>
        <vehicle id="f.61" speed="12.060848" pos="372.246071" lane="e_0"/>
        <vehicle id="f.62" speed="11.218951" pos="337.986450" lane="e_0"/>
        <vehicle id="f.63" speed="11.759472" pos="317.099373" lane="e_0"/>
        <vehicle id="f.64" speed="13.024610" pos="296.907981" lane="e_0"/>
        <vehicle id="f.65" speed="12.152603" pos="272.175770" lane="e_0"/>
        <vehicle id="f.66" speed="12.819731" pos="201.927695" lane="e_0"/>
        <vehicle id="f.67" speed="12.329848" pos="179.010217" lane="e_0"/>
        <vehicle id="f.68" speed="13.940531" pos="148.013956" lane="e_0"/>
        <vehicle id="f.69" speed="14.151411" pos="96.571495" lane="e_0"/>
        <vehicle id="f.70" speed="14.717917" pos="66.781598" lane="e_0"/>
        <vehicle id="f.71" speed="7.359950" pos="24.216854" lane="e_0"/>
        <vehicle id="f.72" speed="1.739878" pos="6.839878" lane="e_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="f.58" speed="10.385133" pos="487.077279" lane="e_0"/>
        <vehicle id="f.59" speed="11.374388" pos="466.260512" lane="e_0"/>
        <vehicle id="f.60" speed="12.586682" pos="438.773603" lane="e_0"/>
        <vehicle id="f.61" speed="11.294697" pos="383.540768" lane="e_0"/>
        <vehicle id="f.62" speed="12.146258" pos="350.132708" lane="e_0"/>
        <vehicle id="f.63" speed="11.294999" pos="328.394372" lane="e_0"/>
        <vehicle id="f.64" speed="11.752387" pos="308.660368" lane="e_0"/>
        <vehicle id="f.65" speed="13.391906" pos="285.567677" lane="e_0"/>
        <vehicle id="f.66" speed="12.044521" pos="213.972215" lane="e_0"/>
        <vehicle id="f.67" speed="12.509409" pos="191.519626" lane="e_0"/>
        <vehicle id="f.68" speed="14.068891" pos="162.082846" lane="e_0"/>
        <vehicle id="f.69" speed="13.639913" pos="110.211408" lane="e_0"/>
        <vehicle id="f.70" speed="14.050740" pos="80.832338" lane="e_0"/>
        <vehicle id="f.71" speed="9.920447" pos="34.137301" lane="e_0"/>
        <vehicle id="f.72" speed="4.192835" pos="11.032713" lane="e_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="f.58" speed="11.774900" pos="498.852179" lane="e_0"/>
        <vehicle id="f.59" speed="10.327848" pos="476.588360" lane="e_0"/>
        <vehicle id="f.60" speed="12.176883" pos="450.950487" lane="e_0"/>
        <vehicle id="f.61" speed="10.988638" pos="394.529406" lane="e_0"/>
        <vehicle id="f.62" speed="11.289562" pos="361.422270" lane="e_0"/>
        <vehicle id="f.63" speed="12.062492" pos="340.456864" lane="e_0"/>
        <vehicle id="f.64" speed="11.327290" pos="319.987657" lane="e_0"/>
        <vehicle id="f.65" speed="11.809017" pos="297.376694" lane="e_0"/>
        <vehicle id="f.66" speed="12.268110" pos="226.240325" lane="e_0"/>
        <vehicle id="f.67" speed="11.938653" pos="203.458279" lane="e_0"/>
        <vehicle id="f.68" speed="14.601625" pos="176.684472" lane="e_0"/>
        <vehicle id="f.69" speed="13.514643" pos="123.726051" lane="e_0"/>
        <vehicle id="f.70" speed="14.203212" pos="95.035550" lane="e_0"/>
        <vehicle id="f.71" speed="11.770106" pos="45.907407" lane="e_0"/>
        <vehicle id="f.72" speed="6.654264" pos="17.686977" lane="e_0"/>
        <vehicle id="f.73" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="f.59" speed="11.915674" pos="488.504034" lane="e_0"/>
        <vehicle id="f.60" speed="12.723783" pos="463.674269" lane="e_0"/>
        <vehicle id="f.61" speed="10.883681" pos="405.413087" lane="e_0"/>
        <vehicle id="f.62" speed="11.382589" pos="372.804859" lane="e_0"/>
        <vehicle id="f.63" speed="11.951834" pos="352.408698" lane="e_0"/>
        <vehicle id="f.64" speed="11.950852" pos="331.938509" lane="e_0"/>
        <vehicle id="f.65" speed="11.317855" pos="308.694548" lane="e_0"/>
        <vehicle id="f.66" speed="11.998291" pos="238.238616" lane="e_0"/>
        <vehicle id="f.67" speed="12.743442" pos="216.201721" lane="e_0"/>
        <vehicle id="f.68" speed="12.871190" pos="189.555662" lane="e_0"/>
        <vehicle id="f.69" speed="13.249727" pos="136.975777" lane="e_0"/>
        <vehicle id="f.70" speed="14.071659" pos="109.107209" lane="e_0"/>
        <vehicle id="f.71" speed="12.861787" pos="58.769194" lane="e_0"/>
        <vehicle id="f.72" speed="9.136638" pos="26.823615" lane="e_0"/>
        <vehicle id="f.73" speed="1.862879" pos="6.962879" lane="e_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="f.60" speed="12.113284" pos="475.787553" lane="e_0"/>
        <vehicle id="f.61" speed="12.041076" pos="417.454163" lane="e_0"/>
        <vehicle id="f.62" speed="11.026959" pos="383.831818" lane="e_0"/>
        <vehicle id="f.63" speed="11.041114" pos="363.449812" lane="e_0"/>
        <vehicle id="f.64" speed="11.765570" pos="343.704079" lane="e_0"/>
        <vehicle id="f.65" speed="12.220140" pos="320.914688" lane="e_0"/>
        <vehicle id="f.66" speed="12.699518" pos="250.938134" lane="e_0"/>
        <vehicle id="f.67" speed="11.640782" pos="227.842502" lane="e_0"/>
        <vehicle id="f.68" speed="13.665114" pos="203.220776" lane="e_0"/>
        <vehicle id="f.69" speed="13.812082" pos="150.787859" lane="e_0"/>
        <vehicle id="f.70" speed="13.999615" pos="123.106824" lane="e_0"/>
        <vehicle id="f.71" speed="12.707100" pos="71.476294" lane="e_0"/>
        <vehicle id="f.72" speed="10.745667" pos="37.569283" lane="e_0"/>
        <vehicle id="f.73" speed="3.321620" pos="10.284499" lane="e_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="f.60" speed="12.036110" pos="487.823663" lane="e_0"/>
        <vehicle id="f.61" speed="11.770565" pos="429.224728" lane="e_0"/>
        <vehicle id="f.62" speed="11.602771" pos="395.434588" lane="e_0"/>
        <vehicle id="f.63" speed="10.515403" pos="373.965216" lane="e_0"/>
        <vehicle id="f.64" speed="10.379136" pos="354.083215" lane="e_0"/>
        <vehicle id="f.65" speed="12.451470" pos="333.366158" lane="e_0"/>
        <vehicle id="f.66" speed="12.968389" pos="263.906523" lane="e_0"/>
        <vehicle id="f.67" speed="13.237487" pos="241.079989" lane="e_0"/>
        <vehicle id="f.68" speed="12.759594" pos="215.980370" lane="e_0"/>
        <vehicle id="f.69" speed="13.537909" pos="164.325768" lane="e_0"/>
        <vehicle id="f.70" speed="15.042329" pos="138.149153" lane="e_0"/>
        <vehicle id="f.71" speed="13.451992" pos="84.928286" lane="e_0"/>
        <vehicle id="f.72" speed="12.923706" pos="50.492989" lane="e_0"/>
        <vehicle id="f.73" speed="5.102349" pos="15.386848" lane="e_0"/>
        <vehicle id="f.74" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="f.61" speed="11.390138" pos="440.614866" lane="e_0"/>
        <vehicle id="f.62" speed="11.654005" pos="407.088593" lane="e_0"/>
        <vehicle id="f.63" speed="11.658834" pos="385.624050" lane="e_0"/>
        <vehicle id="f.64" speed="10.233162" pos="364.316377" lane="e_0"/>
        <vehicle id="f.65" speed="10.830231" pos="344.196389" lane="e_0"/>
        <vehicle id="f.66" speed="12.619535" pos="276.526059" lane="e_0"/>
        <vehicle id="f.67" speed="12.977528" pos="254.057518" lane="e_0"/>
        <vehicle id="f.68" speed="13.810096" pos="229.790467" lane="e_0"/>
        <vehicle id="f.69" speed="13.606275" pos="177.932043" lane="e_0"/>
        <vehicle id="f.70" speed="14.513528" pos="152.662681" lane="e_0"/>
        <vehicle id="f.71" speed="13.169495" pos="98.097781" lane="e_0"/>
        <vehicle id="f.72" speed="13.681184" pos="64.174172" lane="e_0"/>
        <vehicle id="f.73" speed="7.124604" pos="22.511452" lane="e_0"/>
        <vehicle id="f.74" speed="2.304549" pos="7.404549" lane="e_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="f.61" speed="12.163852" pos="452.778717" lane="e_0"/>
        <vehicle id="f.62" speed="12.073874" pos="419.162467" lane="e_0"/>
        <vehicle id="f.63" speed="11.660670" pos="397.284720" lane="e_0"/>
        <vehicle id="f.64" speed="11.590297" pos="375.906674" lane="e_0"/>
        <vehicle id="f.65" speed="10.809460" pos="355.005849" lane="e_0"/>
        <vehicle id="f.66" speed="12.255984" pos="288.782043" lane="e_0"/>
        <vehicle id="f.67" speed="12.566855" pos="266.624373" lane="e_0"/>
        <vehicle id="f.68" speed="13.249940" pos="243.040406" lane="e_0"/>
        <vehicle id="f.69" speed="13.394558" pos="191.326602" lane="e_0"/>
        <vehicle id="f.70" speed="14.044254" pos="166.706935" lane="e_0"/>
        <vehicle id="f.71" speed="13.228309" pos="111.326090" lane="e_0"/>
        <vehicle id="f.72" speed="13.672689" pos="77.846862" lane="e_0"/>
        <vehicle id="f.73" speed="9.019531" pos="31.530983" lane="e_0"/>
        <vehicle id="f.74" speed="3.782216" pos="11.186765" lane="e_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="f.61" speed="10.945997" pos="463.724714" lane="e_0"/>
        <vehicle id="f.62" speed="11.494223" pos="430.656690" lane="e_0"/>
        <vehicle id="f.63" speed="11.740181" pos="409.024901" lane="e_0"/>
        <vehicle id="f.64" speed="11.776526" pos="387.683200" lane="e_0"/>
        <vehicle id="f.65" speed="11.004966" pos="366.010814" lane="e_0"/>
        <vehicle id="f.66" speed="13.091326" pos="301.873369" lane="e_0"/>
        <vehicle id="f.67" speed="11.998317" pos="278.622690" lane="e_0"/>
        <vehicle id="f.68" speed="13.235547" pos="256.275953" lane="e_0"/>
        <vehicle id="f.69" speed="14.240112" pos="205.566714" lane="e_0"/>
        <vehicle id="f.70" speed="13.857691" pos="180.564627" lane="e_0"/>
        <vehicle id="f.71" speed="13.685199" pos="125.011289" lane="e_0"/>
        <vehicle id="f.72" speed="13.647941" pos="91.494803" lane="e_0"/>
        <vehicle id="f.73" speed="10.934920" pos="42.465903" lane="e_0"/>
        <vehicle id="f.74" speed="5.627992" pos="16.814757" lane="e_0"/>
        <vehicle id="f.75" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="f.61" speed="11.863028" pos="475.587743" lane="e_0"/>
        <vehicle id="f.62" speed="11.475346" pos="442.132036" lane="e_0"/>
        <vehicle id="f.63" speed="11.753374" pos="420.778275" lane="e_0"/>
        <vehicle id="f.64" speed="11.650078" pos="399.333278" lane="e_0"/>
        <vehicle id="f.65" speed="12.062138" pos="378.072952" lane="e_0"/>
        <vehicle id="f.66" speed="12.130313" pos="314.003682" lane="e_0"/>
        <vehicle id="f.67" speed="13.143845" pos="291.766534" lane="e_0"/>
        <vehicle id="f.68" speed="11.890575" pos="268.166528" lane="e_0"/>
        <vehicle id="f.69" speed="13.410768" pos="218.977481" lane="e_0"/>
        <vehicle id="f.70" speed="14.116255" pos="194.680882" lane="e_0"/>
        <vehicle id="f.71" speed="12.948750" pos="137.960038" lane="e_0"/>
        <vehicle id="f.72" speed="12.924230" pos="104.419033" lane="e_0"/>
        <vehicle id="f.73" speed="12.857316" pos="55.323218" lane="e_0"/>
        <vehicle id="f.74" speed="8.204289" pos="25.019046" lane="e_0"/>
        <vehicle id="f.75" speed="1.530889" pos="6.630889" lane="e_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="f.61" speed="11.928408" pos="487.516150" lane="e_0"/>
        <vehicle id="f.62" speed="11.608908" pos="453.740944" lane="e_0"/>
        <vehicle id="f.63" speed="12.257986" pos="433.036261" lane="e_0"/>
        <vehicle id="f.64" speed="11.317853" pos="410.651131" lane="e_0"/>
        <vehicle id="f.65" speed="11.511443" pos="389.584395" lane="e_0"/>
        <vehicle id="f.66" speed="13.031997" pos="327.035679" lane="e_0"/>
        <vehicle id="f.67" speed="11.831485" pos="303.598019" lane="e_0"/>
        <vehicle id="f.68" speed="12.730616" pos="280.897144" lane="e_0"/>
        <vehicle id="f.69" speed="14.065179" pos="233.042660" lane="e_0"/>
        <vehicle id="f.70" speed="13.428183" pos="208.109064" lane="e_0"/>
        <vehicle id="f.71" speed="12.673743" pos="150.633782" lane="e_0"/>
        <vehicle id="f.72" speed="13.672314" pos="118.091347" lane="e_0"/>
        <vehicle id="f.73" speed="13.565799" pos="68.889018" lane="e_0"/>
        <vehicle id="f.74" speed="10.547989" pos="35.567035" lane="e_0"/>
        <vehicle id="f.75" speed="2.916122" pos="9.547010" lane="e_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="f.61" speed="11.559981" pos="499.076131" lane="e_0"/>
        <vehicle id="f.62" speed="11.711920" pos="465.452863" lane="e_0"/>
        <vehicle id="f.63" speed="11.887574" pos="444.923835" lane="e_0"/>
        <vehicle id="f.64" speed="13.001520" pos="423.652651" lane="e_0"/>
        <vehicle id="f.65" speed="11.850916" pos="401.435312" lane="e_0"/>
        <vehicle id="f.66" speed="12.493028" pos="339.528706" lane="e_0"/>
        <vehicle id="f.67" speed="13.072606" pos="316.670625" lane="e_0"/>
        <vehicle id="f.68" speed="12.620472" pos="293.517616" lane="e_0"/>
        <vehicle id="f.69" speed="13.701696" pos="246.744356" lane="e_0"/>
        <vehicle id="f.70" speed="14.536698" pos="222.645763" lane="e_0"/>
        <vehicle id="f.71" speed="13.007763" pos="163.641545" lane="e_0"/>
        <vehicle id="f.72" speed="13.766934" pos="131.858282" lane="e_0"/>
        <vehicle id="f.73" speed="12.435659" pos="81.324677" lane="e_0"/>
        <vehicle id="f.74" speed="12.104055" pos="47.671090" lane="e_0"/>
        <vehicle id="f.75" speed="4.824183" pos="14.371194" lane="e_0"/>
        <vehicle id="f.76" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="f.62" speed="11.413817" pos="476.866681" lane="e_0"/>
        <vehicle id="f.63" speed="11.745923" pos="456.669757" lane="e_0"/>
        <vehicle id="f.64" speed="12.398596" pos="436.051247" lane="e_0"/>
        <vehicle id="f.65" speed="12.761411" pos="414.196722" lane="e_0"/>
        <vehicle id="f.66" speed="12.191734" pos="351.720441" lane="e_0"/>
        <vehicle id="f.67" speed="12.516716" pos="329.187341" lane="e_0"/>
        <vehicle id="f.68" speed="13.304428" pos="306.822044" lane="e_0"/>
        <vehicle id="f.69" speed="14.027295" pos="260.771651" lane="e_0"/>
        <vehicle id="f.70" speed="13.155927" pos="235.801690" lane="e_0"/>
        <vehicle id="f.71" speed="13.341274" pos="176.982819" lane="e_0"/>
        <vehicle id="f.72" speed="13.096285" pos="144.954566" lane="e_0"/>
        <vehicle id="f.73" speed="13.485695" pos="94.810372" lane="e_0"/>
        <vehicle id="f.74" speed="12.632951" pos="60.304041" lane="e_0"/>
        <vehicle id="f.75" speed="7.188689" pos="21.559883" lane="e_0"/>
        <vehicle id="f.76" speed="1.965340" pos="7.065340" lane="e_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="f.62" speed="11.283576" pos="488.150256" lane="e_0"/>
        <vehicle id="f.63" speed="10.723945" pos="467.393703" lane="e_0"/>
        <vehicle id="f.64" speed="11.967248" pos="448.018496" lane="e_0"/>
        <vehicle id="f.65" speed="12.010524" pos="426.207246" lane="e_0"/>
        <vehicle id="f.66" speed="12.441949" pos="364.162389" lane="e_0"/>
        <vehicle id="f.67" speed="12.898562" pos="342.085903" lane="e_0"/>
        <vehicle id="f.68" speed="12.377483" pos="319.199528" lane="e_0"/>
        <vehicle id="f.69" speed="13.997844" pos="274.769495" lane="e_0"/>
        <vehicle id="f.70" speed="14.748771" pos="250.550462" lane="e_0"/>
        <vehicle id="f.71" speed="12.847459" pos="189.830277" lane="e_0"/>
        <vehicle id="f.72" speed="13.428905" pos="158.383471" lane="e_0"/>
        <vehicle id="f.73" speed="13.403350" pos="108.213722" lane="e_0"/>
        <vehicle id="f.74" speed="12.978644" pos="73.282685" lane="e_0"/>
        <vehicle id="f.75" speed="8.595611" pos="30.155494" lane="e_0"/>
        <vehicle id="f.76" speed="3.313535" pos="10.378875" lane="e_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="f.62" speed="11.617143" pos="499.767400" lane="e_0"/>
        <vehicle id="f.63" speed="11.312292" pos="478.705995" lane="e_0"/>
        <vehicle id="f.64" speed="10.994215" pos="459.012711" lane="e_0"/>
        <vehicle id="f.65" speed="11.700459" pos="437.907705" lane="e_0"/>
        <vehicle id="f.66" speed="12.064188" pos="376.226577" lane="e_0"/>
        <vehicle id="f.67" speed="12.437833" pos="354.523737" lane="e_0"/>
        <vehicle id="f.68" speed="13.185062" pos="332.384590" lane="e_0"/>
        <vehicle id="f.69" speed="14.325270" pos="289.094765" lane="e_0"/>
        <vehicle id="f.70" speed="13.993443" pos="264.543904" lane="e_0"/>
        <vehicle id="f.71" speed="13.055791" pos="202.886069" lane="e_0"/>
        <vehicle id="f.72" speed="14.020415" pos="172.403887" lane="e_0"/>
        <vehicle id="f.73" speed="12.407323" pos="120.621045" lane="e_0"/>
        <vehicle id="f.74" speed="13.308817" pos="86.591502" lane="e_0"/>
        <vehicle id="f.75" speed="10.413516" pos="40.569010" lane="e_0"/>
        <vehicle id="f.76" speed="5.084154" pos="15.463029" lane="e_0"/>
        <vehicle id="f.77" speed="0.000000" pos="5.100000" lane="e_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="f.63" speed="11.595169" pos="490.301165" lane="e_0"/>
        <vehicle id="f.64" speed="10.456155" pos="469.468866" lane="e_0"/>
        <vehicle id="f.65" speed="11.092546" pos="449.000250" lane="e_0"/>
        <vehicle id="f.66" speed="12.828157" pos="389.054735" lane="e_0"/>
        <vehicle id="f.67" speed="11.744872" pos="366.268608" lane="e_0"/>
        <vehicle id="f.68" speed="12.895613" pos="345.280203" lane="e_0"/>
        <vehicle id="f.69" speed="13.541118" pos="302.635883" lane="e_0"/>
        <vehicle id="f.70" speed="14.212142" pos="278.756046" lane="e_0"/>
        <vehicle id="f.71" speed="13.651683" pos="216.537751" lane="e_0"/>
        <vehicle id="f.72" speed="13.632074" pos="186.035961" lane="e_0"/>
        <vehicle id="f.73" speed="13.175143" pos="133.796188" lane="e_0"/>
        <vehicle id="f.74" speed="12.220356" pos="98.811859" lane="e_0"/>
        <vehicle id="f.75" speed="11.835857" pos="52.404867" lane="e_0"/>
        <vehicle id="f.76" speed="6.514124" pos="21.977153" lane="e_0"/>
        <vehicle id="f.77" speed="1.599072" pos="6.699072" lane="e_0"/>
    </timestep>
</fcd-export>
