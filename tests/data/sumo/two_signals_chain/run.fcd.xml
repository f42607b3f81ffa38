<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="f.0" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="f.0" speed="1.441689" pos="6.541689" lane="AB_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="f.0" speed="3.115447" pos="9.657136" lane="AB_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="f.0" speed="5.656324" pos="15.313460" lane="AB_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="f.0" speed="7.617445" pos="22.930905" lane="AB_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="f.0" speed="9.450504" pos="32.381409" lane="AB_0"/>
        <vehicle id="f.1" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="f.0" speed="11.993809" pos="44.375218" lane="AB_0"/>
        <vehicle id="f.1" speed="1.633765" pos="6.733765" lane="AB_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="f.0" speed="14.272058" pos="58.647276" lane="AB_0"/>
        <vehicle id="f.1" speed="3.524908" pos="10.258673" lane="AB_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="f.0" speed="13.754745" pos="72.402021" lane="AB_0"/>
        <vehicle id="f.1" speed="6.117062" pos="16.375735" lane="AB_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="f.0" speed="13.848495" pos="86.250516" lane="AB_0"/>
        <vehicle id="f.1" speed="8.111048" pos="24.486783" lane="AB_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="f.0" speed="14.135655" pos="100.386171" lane="AB_0"/>
        <vehicle id="f.1" speed="9.974889" pos="34.461672" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="f.0" speed="14.379530" pos="114.765700" lane="AB_0"/>
        <vehicle id="f.1" speed="12.496555" pos="46.958227" lane="AB_0"/>
        <vehicle id="f.2" speed="1.461741" pos="6.561741" lane="AB_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="f.0" speed="14.304847" pos="129.070547" lane="AB_0"/>
        <vehicle id="f.1" speed="12.144298" pos="59.102525" lane="AB_0"/>
        <vehicle id="f.2" speed="4.001684" pos="10.563425" lane="AB_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="f.0" speed="14.056544" pos="143.127091" lane="AB_0"/>
        <vehicle id="f.1" speed="12.633804" pos="71.736329" lane="AB_0"/>
        <vehicle id="f.2" speed="5.778165" pos="16.341590" lane="AB_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="f.0" speed="13.502649" pos="156.629740" lane="AB_0"/>
        <vehicle id="f.1" speed="11.961387" pos="83.697716" lane="AB_0"/>
        <vehicle id="f.2" speed="7.224252" pos="23.565842" lane="AB_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="f.0" speed="14.207849" pos="170.837589" lane="AB_0"/>
        <vehicle id="f.1" speed="12.325380" pos="96.023096" lane="AB_0"/>
        <vehicle id="f.2" speed="9.516519" pos="33.082362" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="f.0" speed="14.681257" pos="185.518846" lane="AB_0"/>
        <vehicle id="f.1" speed="12.640696" pos="108.663792" lane="AB_0"/>
        <vehicle id="f.2" speed="11.122667" pos="44.205028" lane="AB_0"/>
        <vehicle id="f.3" speed="2.393161" pos="7.493161" lane="AB_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="f.0" speed="13.479833" pos="198.998679" lane="AB_0"/>
        <vehicle id="f.1" speed="12.994217" pos="121.658009" lane="AB_0"/>
        <vehicle id="f.2" speed="12.832075" pos="57.037103" lane="AB_0"/>
        <vehicle id="f.3" speed="4.562462" pos="12.055623" lane="AB_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="f.0" speed="14.555212" pos="213.553890" lane="AB_0"/>
        <vehicle id="f.1" speed="12.869990" pos="134.528000" lane="AB_0"/>
        <vehicle id="f.2" speed="13.499707" pos="70.536810" lane="AB_0"/>
        <vehicle id="f.3" speed="5.908556" pos="17.964179" lane="AB_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="f.0" speed="14.380106" pos="227.933996" lane="AB_0"/>
        <vehicle id="f.1" speed="12.742916" pos="147.270916" lane="AB_0"/>
        <vehicle id="f.2" speed="13.816119" pos="84.352929" lane="AB_0"/>
        <vehicle id="f.3" speed="7.765465" pos="25.729644" lane="AB_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="f.0" speed="14.409594" pos="242.343591" lane="AB_0"/>
        <vehicle id="f.1" speed="11.977777" pos="159.248693" lane="AB_0"/>
        <vehicle id="f.2" speed="13.918727" pos="98.271655" lane="AB_0"/>
        <vehicle id="f.3" speed="9.496901" pos="35.226545" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="f.0" speed="13.793172" pos="256.136763" lane="AB_0"/>
        <vehicle id="f.1" speed="12.257892" pos="171.506585" lane="AB_0"/>
        <vehicle id="f.2" speed="13.135365" pos="111.407020" lane="AB_0"/>
        <vehicle id="f.3" speed="10.881332" pos="46.107878" lane="AB_0"/>
        <vehicle id="f.4" speed="1.352077" pos="6.452077" lane="AB_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="f.0" speed="14.323278" pos="270.460041" lane="AB_0"/>
        <vehicle id="f.1" speed="12.392644" pos="183.899229" lane="AB_0"/>
        <vehicle id="f.2" speed="13.280367" pos="124.687387" lane="AB_0"/>
        <vehicle id="f.3" speed="13.262414" pos="59.370291" lane="AB_0"/>
        <vehicle id="f.4" speed="2.710701" pos="9.162778" lane="AB_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="f.0" speed="14.485035" pos="284.945077" lane="AB_0"/>
        <vehicle id="f.1" speed="12.198856" pos="196.098084" lane="AB_0"/>
        <vehicle id="f.2" speed="13.837074" pos="138.524461" lane="AB_0"/>
        <vehicle id="f.3" speed="15.002514" pos="74.372805" lane="AB_0"/>
        <vehicle id="f.4" speed="4.948206" pos="14.110985" lane="AB_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="f.0" speed="14.012600" pos="298.957677" lane="AB_0"/>
        <vehicle id="f.1" speed="11.826448" pos="207.924532" lane="AB_0"/>
        <vehicle id="f.2" speed="13.947390" pos="152.471852" lane="AB_0"/>
        <vehicle id="f.3" speed="14.806032" pos="89.178836" lane="AB_0"/>
        <vehicle id="f.4" speed="6.258256" pos="20.369241" lane="AB_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="f.0" speed="14.315381" pos="13.273057" lane="BC_0"/>
        <vehicle id="f.1" speed="12.592269" pos="220.516802" lane="AB_0"/>
        <vehicle id="f.2" speed="13.922633" pos="166.394485" lane="AB_0"/>
        <vehicle id="f.3" speed="14.301412" pos="103.480248" lane="AB_0"/>
        <vehicle id="f.4" speed="8.588935" pos="28.958176" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="f.0" speed="14.719756" pos="27.992814" lane="BC_0"/>
        <vehicle id="f.1" speed="12.798125" pos="233.314927" lane="AB_0"/>
        <vehicle id="f.2" speed="13.973559" pos="180.368043" lane="AB_0"/>
        <vehicle id="f.3" speed="14.934704" pos="118.414952" lane="AB_0"/>
        <vehicle id="f.4" speed="10.250496" pos="39.208672" lane="AB_0"/>
        <vehicle id="f.5" speed="2.142600" pos="7.242600" lane="AB_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="f.0" speed="14.318598" pos="42.311412" lane="BC_0"/>
        <vehicle id="f.1" speed="12.655938" pos="245.970866" lane="AB_0"/>
        <vehicle id="f.2" speed="13.758379" pos="194.126422" lane="AB_0"/>
        <vehicle id="f.3" speed="14.156422" pos="132.571374" lane="AB_0"/>
        <vehicle id="f.4" speed="12.300310" pos="51.508982" lane="AB_0"/>
        <vehicle id="f.5" speed="3.942950" pos="11.185551" lane="AB_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="f.0" speed="13.805980" pos="56.117392" lane="BC_0"/>
        <vehicle id="f.1" speed="12.526312" pos="258.497177" lane="AB_0"/>
        <vehicle id="f.2" speed="13.367788" pos="207.494210" lane="AB_0"/>
        <vehicle id="f.3" speed="13.965511" pos="146.536885" lane="AB_0"/>
        <vehicle id="f.4" speed="13.550346" pos="65.059327" lane="AB_0"/>
        <vehicle id="f.5" speed="6.000623" pos="17.186174" lane="AB_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="f.0" speed="13.868866" pos="69.986258" lane="BC_0"/>
        <vehicle id="f.1" speed="12.558259" pos="271.055437" lane="AB_0"/>
        <vehicle id="f.2" speed="12.764586" pos="220.258797" lane="AB_0"/>
        <vehicle id="f.3" speed="15.007704" pos="161.544589" lane="AB_0"/>
        <vehicle id="f.4" speed="13.917307" pos="78.976634" lane="AB_0"/>
        <vehicle id="f.5" speed="8.464489" pos="25.650662" lane="AB_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="f.0" speed="13.835851" pos="83.822109" lane="BC_0"/>
        <vehicle id="f.1" speed="11.894787" pos="282.950224" lane="AB_0"/>
        <vehicle id="f.2" speed="13.221658" pos="233.480455" lane="AB_0"/>
        <vehicle id="f.3" speed="13.836326" pos="175.380915" lane="AB_0"/>
        <vehicle id="f.4" speed="13.670383" pos="92.647017" lane="AB_0"/>
        <vehicle id="f.5" speed="10.511855" pos="36.162517" lane="AB_0"/>
        <vehicle id="f.6" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="f.0" speed="13.492259" pos="97.314368" lane="BC_0"/>
        <vehicle id="f.1" speed="8.925619" pos="291.875843" lane="AB_0"/>
        <vehicle id="f.2" speed="13.441946" pos="246.922401" lane="AB_0"/>
        <vehicle id="f.3" speed="13.902723" pos="189.283637" lane="AB_0"/>
        <vehicle id="f.4" speed="13.565118" pos="106.212135" lane="AB_0"/>
        <vehicle id="f.5" speed="10.279658" pos="46.442175" lane="AB_0"/>
        <vehicle id="f.6" speed="2.214784" pos="7.314784" lane="AB_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="f.0" speed="14.333872" pos="111.648240" lane="BC_0"/>
        <vehicle id="f.1" speed="5.277174" pos="297.153018" lane="AB_0"/>
        <vehicle id="f.2" speed="13.588722" pos="260.511123" lane="AB_0"/>
        <vehicle id="f.3" speed="14.129376" pos="203.413013" lane="AB_0"/>
        <vehicle id="f.4" speed="14.178883" pos="120.391019" lane="AB_0"/>
        <vehicle id="f.5" speed="10.936367" pos="57.378542" lane="AB_0"/>
        <vehicle id="f.6" speed="3.954420" pos="11.269204" lane="AB_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="f.0" speed="13.712258" pos="125.360498" lane="BC_0"/>
        <vehicle id="f.1" speed="1.125125" pos="298.278143" lane="AB_0"/>
        <vehicle id="f.2" speed="13.668887" pos="274.180010" lane="AB_0"/>
        <vehicle id="f.3" speed="14.112821" pos="217.525834" lane="AB_0"/>
        <vehicle id="f.4" speed="14.149280" pos="134.540299" lane="AB_0"/>
        <vehicle id="f.5" speed="10.615331" pos="67.993873" lane="AB_0"/>
        <vehicle id="f.6" speed="6.370918" pos="17.640122" lane="AB_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="f.0" speed="14.623650" pos="139.984148" lane="BC_0"/>
        <vehicle id="f.1" speed="0.402960" pos="298.681103" lane="AB_0"/>
        <vehicle id="f.2" speed="9.549283" pos="283.729293" lane="AB_0"/>
        <vehicle id="f.3" speed="14.414674" pos="231.940508" lane="AB_0"/>
        <vehicle id="f.4" speed="14.255494" pos="148.795793" lane="AB_0"/>
        <vehicle id="f.5" speed="11.034729" pos="79.028603" lane="AB_0"/>
        <vehicle id="f.6" speed="8.092986" pos="25.733108" lane="AB_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="f.0" speed="13.844305" pos="3.828454" lane="CD_0"/>
        <vehicle id="f.1" speed="0.162412" pos="298.843514" lane="AB_0"/>
        <vehicle id="f.2" speed="5.049283" pos="288.778576" lane="AB_0"/>
        <vehicle id="f.3" speed="14.839072" pos="246.779580" lane="AB_0"/>
        <vehicle id="f.4" speed="13.135112" pos="161.930905" lane="AB_0"/>
        <vehicle id="f.5" speed="11.094667" pos="90.123269" lane="AB_0"/>
        <vehicle id="f.6" speed="9.830694" pos="35.563802" lane="AB_0"/>
        <vehicle id="f.7" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="f.0" speed="13.874053" pos="17.702506" lane="CD_0"/>
        <vehicle id="f.1" speed="0.121990" pos="298.965504" lane="AB_0"/>
        <vehicle id="f.2" speed="1.808740" pos="290.587317" lane="AB_0"/>
        <vehicle id="f.3" speed="14.678234" pos="261.457814" lane="AB_0"/>
        <vehicle id="f.4" speed="13.817575" pos="175.748480" lane="AB_0"/>
        <vehicle id="f.5" speed="10.657487" pos="100.780757" lane="AB_0"/>
        <vehicle id="f.6" speed="11.660201" pos="47.224003" lane="AB_0"/>
        <vehicle id="f.7" speed="1.854661" pos="6.954661" lane="AB_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="f.0" speed="14.029588" pos="31.732094" lane="CD_0"/>
        <vehicle id="f.1" speed="0.031773" pos="298.997277" lane="AB_0"/>
        <vehicle id="f.2" speed="0.501505" pos="291.088822" lane="AB_0"/>
        <vehicle id="f.3" speed="10.876041" pos="272.333855" lane="AB_0"/>
        <vehicle id="f.4" speed="13.243437" pos="188.991918" lane="AB_0"/>
        <vehicle id="f.5" speed="10.314371" pos="111.095128" lane="AB_0"/>
        <vehicle id="f.6" speed="13.546191" pos="60.770194" lane="AB_0"/>
        <vehicle id="f.7" speed="4.435648" pos="11.390309" lane="AB_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="f.0" speed="14.213120" pos="45.945214" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000878" pos="298.998155" lane="AB_0"/>
        <vehicle id="f.2" speed="0.226706" pos="291.315528" lane="AB_0"/>
        <vehicle id="f.3" speed="7.249485" pos="279.583340" lane="AB_0"/>
        <vehicle id="f.4" speed="13.136494" pos="202.128411" lane="AB_0"/>
        <vehicle id="f.5" speed="11.324835" pos="122.419962" lane="AB_0"/>
        <vehicle id="f.6" speed="14.076580" pos="74.846774" lane="AB_0"/>
        <vehicle id="f.7" speed="5.998305" pos="17.388614" lane="AB_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="f.0" speed="13.706599" pos="59.651814" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000646" pos="298.998801" lane="AB_0"/>
        <vehicle id="f.2" speed="0.150854" pos="291.466382" lane="AB_0"/>
        <vehicle id="f.3" speed="4.230076" pos="283.813416" lane="AB_0"/>
        <vehicle id="f.4" speed="13.454651" pos="215.583063" lane="AB_0"/>
        <vehicle id="f.5" speed="10.348373" pos="132.768335" lane="AB_0"/>
        <vehicle id="f.6" speed="14.510996" pos="89.357770" lane="AB_0"/>
        <vehicle id="f.7" speed="7.965972" pos="25.354585" lane="AB_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="f.0" speed="13.716161" pos="73.367975" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000108" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.024949" pos="291.491331" lane="AB_0"/>
        <vehicle id="f.3" speed="0.143278" pos="283.956694" lane="AB_0"/>
        <vehicle id="f.4" speed="13.204183" pos="228.787246" lane="AB_0"/>
        <vehicle id="f.5" speed="10.477436" pos="143.245771" lane="AB_0"/>
        <vehicle id="f.6" speed="14.014651" pos="103.372420" lane="AB_0"/>
        <vehicle id="f.7" speed="9.270200" pos="34.624785" lane="AB_0"/>
        <vehicle id="f.8" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="f.0" speed="14.211062" pos="87.579037" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.003499" pos="291.494830" lane="AB_0"/>
        <vehicle id="f.3" speed="0.020451" pos="283.977145" lane="AB_0"/>
        <vehicle id="f.4" speed="13.709114" pos="242.496360" lane="AB_0"/>
        <vehicle id="f.5" speed="10.445815" pos="153.691586" lane="AB_0"/>
        <vehicle id="f.6" speed="14.093485" pos="117.465905" lane="AB_0"/>
        <vehicle id="f.7" speed="11.600442" pos="46.225228" lane="AB_0"/>
        <vehicle id="f.8" speed="2.400651" pos="7.500651" lane="AB_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="f.0" speed="13.864004" pos="101.443041" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.002581" pos="291.497412" lane="AB_0"/>
        <vehicle id="f.3" speed="0.010652" pos="283.987797" lane="AB_0"/>
        <vehicle id="f.4" speed="13.732888" pos="256.229248" lane="AB_0"/>
        <vehicle id="f.5" speed="11.066128" pos="164.757713" lane="AB_0"/>
        <vehicle id="f.6" speed="13.483892" pos="130.949797" lane="AB_0"/>
        <vehicle id="f.7" speed="12.101640" pos="58.326868" lane="AB_0"/>
        <vehicle id="f.8" speed="4.247218" pos="11.747869" lane="AB_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="f.0" speed="14.209585" pos="115.652625" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000301" pos="291.497713" lane="AB_0"/>
        <vehicle id="f.3" speed="0.008120" pos="283.995918" lane="AB_0"/>
        <vehicle id="f.4" speed="11.125502" pos="267.354750" lane="AB_0"/>
        <vehicle id="f.5" speed="11.248819" pos="176.006532" lane="AB_0"/>
        <vehicle id="f.6" speed="14.230091" pos="145.179888" lane="AB_0"/>
        <vehicle id="f.7" speed="12.052597" pos="70.379465" lane="AB_0"/>
        <vehicle id="f.8" speed="5.651795" pos="17.399664" lane="AB_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="f.0" speed="14.287227" pos="129.939852" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000172" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000457" pos="283.996375" lane="AB_0"/>
        <vehicle id="f.4" speed="6.625502" pos="273.980253" lane="AB_0"/>
        <vehicle id="f.5" speed="11.294910" pos="187.301442" lane="AB_0"/>
        <vehicle id="f.6" speed="14.216218" pos="159.396107" lane="AB_0"/>
        <vehicle id="f.7" speed="11.083623" pos="81.463087" lane="AB_0"/>
        <vehicle id="f.8" speed="7.964986" pos="25.364650" lane="AB_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="f.0" speed="14.090602" pos="144.030455" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000308" pos="283.996683" lane="AB_0"/>
        <vehicle id="f.4" speed="2.125502" pos="276.105755" lane="AB_0"/>
        <vehicle id="f.5" speed="11.432631" pos="198.734073" lane="AB_0"/>
        <vehicle id="f.6" speed="13.383083" pos="172.779189" lane="AB_0"/>
        <vehicle id="f.7" speed="12.261520" pos="93.724608" lane="AB_0"/>
        <vehicle id="f.8" speed="9.590547" pos="34.955197" lane="AB_0"/>
        <vehicle id="f.9" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="f.0" speed="14.047213" pos="158.077668" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000190" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.301082" pos="276.406836" lane="AB_0"/>
        <vehicle id="f.5" speed="11.533056" pos="210.267129" lane="AB_0"/>
        <vehicle id="f.6" speed="12.939790" pos="185.718979" lane="AB_0"/>
        <vehicle id="f.7" speed="12.195955" pos="105.920563" lane="AB_0"/>
        <vehicle id="f.8" speed="11.631187" pos="46.586384" lane="AB_0"/>
        <vehicle id="f.9" speed="1.569303" pos="6.669303" lane="AB_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="f.0" speed="14.105566" pos="172.183234" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.045307" pos="276.452143" lane="AB_0"/>
        <vehicle id="f.5" speed="11.029819" pos="221.296949" lane="AB_0"/>
        <vehicle id="f.6" speed="13.228520" pos="198.947499" lane="AB_0"/>
        <vehicle id="f.7" speed="11.619719" pos="117.540283" lane="AB_0"/>
        <vehicle id="f.8" speed="13.012283" pos="59.598667" lane="AB_0"/>
        <vehicle id="f.9" speed="3.416373" pos="10.085676" lane="AB_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="f.0" speed="13.529121" pos="185.712355" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.023945" pos="276.476088" lane="AB_0"/>
        <vehicle id="f.5" speed="11.254089" pos="232.551038" lane="AB_0"/>
        <vehicle id="f.6" speed="11.112377" pos="210.059876" lane="AB_0"/>
        <vehicle id="f.7" speed="12.006253" pos="129.546535" lane="AB_0"/>
        <vehicle id="f.8" speed="12.783041" pos="72.381708" lane="AB_0"/>
        <vehicle id="f.9" speed="5.565633" pos="15.651308" lane="AB_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="f.0" speed="13.452168" pos="199.164523" lane="CD_0"/>
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.012256" pos="276.488345" lane="AB_0"/>
        <vehicle id="f.5" speed="10.465901" pos="243.016939" lane="AB_0"/>
        <vehicle id="f.6" speed="12.096605" pos="222.156482" lane="AB_0"/>
        <vehicle id="f.7" speed="11.087804" pos="140.634339" lane="AB_0"/>
        <vehicle id="f.8" speed="12.552238" pos="84.933945" lane="AB_0"/>
        <vehicle id="f.9" speed="8.148347" pos="23.799656" lane="AB_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.007409" pos="276.495754" lane="AB_0"/>
        <vehicle id="f.5" speed="11.501635" pos="254.518574" lane="AB_0"/>
        <vehicle id="f.6" speed="10.236656" pos="232.393138" lane="AB_0"/>
        <vehicle id="f.7" speed="12.044007" pos="152.678346" lane="AB_0"/>
        <vehicle id="f.8" speed="12.581638" pos="97.515583" lane="AB_0"/>
        <vehicle id="f.9" speed="10.378175" pos="34.177831" lane="AB_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="2.099573" pos="7.199573" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495754" lane="AB_0"/>
        <vehicle id="f.5" speed="8.666383" pos="263.184957" lane="AB_0"/>
        <vehicle id="f.6" speed="11.923440" pos="244.316578" lane="AB_0"/>
        <vehicle id="f.7" speed="11.391092" pos="164.069438" lane="AB_0"/>
        <vehicle id="f.8" speed="11.991992" pos="109.507575" lane="AB_0"/>
        <vehicle id="f.9" speed="11.279639" pos="45.457470" lane="AB_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="3.537889" pos="10.737462" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000110" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="4.874129" pos="268.059087" lane="AB_0"/>
        <vehicle id="f.6" speed="9.263122" pos="253.579699" lane="AB_0"/>
        <vehicle id="f.7" speed="11.457532" pos="175.526970" lane="AB_0"/>
        <vehicle id="f.8" speed="12.713479" pos="122.221054" lane="AB_0"/>
        <vehicle id="f.9" speed="10.609386" pos="56.066856" lane="AB_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="5.100284" pos="15.837746" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.930586" pos="268.989673" lane="AB_0"/>
        <vehicle id="f.6" speed="5.462112" pos="259.041811" lane="AB_0"/>
        <vehicle id="f.7" speed="11.111906" pos="186.638876" lane="AB_0"/>
        <vehicle id="f.8" speed="12.020787" pos="134.241842" lane="AB_0"/>
        <vehicle id="f.9" speed="10.940056" pos="67.006912" lane="AB_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="7.387515" pos="23.225261" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.004714" pos="268.994387" lane="AB_0"/>
        <vehicle id="f.6" speed="1.799107" pos="260.840919" lane="AB_0"/>
        <vehicle id="f.7" speed="11.210356" pos="197.849232" lane="AB_0"/>
        <vehicle id="f.8" speed="12.182474" pos="146.424316" lane="AB_0"/>
        <vehicle id="f.9" speed="10.698774" pos="77.705686" lane="AB_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="8.720727" pos="31.945988" lane="AB_0"/>
        <vehicle id="f.11" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000262" pos="268.994649" lane="AB_0"/>
        <vehicle id="f.6" speed="0.341200" pos="261.182119" lane="AB_0"/>
        <vehicle id="f.7" speed="11.405275" pos="209.254507" lane="AB_0"/>
        <vehicle id="f.8" speed="12.285904" pos="158.710221" lane="AB_0"/>
        <vehicle id="f.9" speed="11.476548" pos="89.182234" lane="AB_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="10.212656" pos="42.158644" lane="AB_0"/>
        <vehicle id="f.11" speed="2.146407" pos="7.246407" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000169" pos="268.994818" lane="AB_0"/>
        <vehicle id="f.6" speed="0.162361" pos="261.344480" lane="AB_0"/>
        <vehicle id="f.7" speed="11.148630" pos="220.403137" lane="AB_0"/>
        <vehicle id="f.8" speed="12.609426" pos="171.319647" lane="AB_0"/>
        <vehicle id="f.9" speed="11.800408" pos="100.982643" lane="AB_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="11.925124" pos="54.083768" lane="AB_0"/>
        <vehicle id="f.11" speed="3.830389" pos="11.076796" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="268.994818" lane="AB_0"/>
        <vehicle id="f.6" speed="0.144627" pos="261.489107" lane="AB_0"/>
        <vehicle id="f.7" speed="11.982292" pos="232.385429" lane="AB_0"/>
        <vehicle id="f.8" speed="12.971396" pos="184.291043" lane="AB_0"/>
        <vehicle id="f.9" speed="11.199863" pos="112.182505" lane="AB_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="14.330827" pos="68.414595" lane="AB_0"/>
        <vehicle id="f.11" speed="6.073840" pos="17.150636" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="268.994818" lane="AB_0"/>
        <vehicle id="f.6" speed="0.004096" pos="261.493202" lane="AB_0"/>
        <vehicle id="f.7" speed="10.818179" pos="243.203608" lane="AB_0"/>
        <vehicle id="f.8" speed="12.532598" pos="196.823641" lane="AB_0"/>
        <vehicle id="f.9" speed="10.841788" pos="123.024294" lane="AB_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="f.1" speed="0.000000" pos="298.998910" lane="AB_0"/>
        <vehicle id="f.10" speed="15.071479" pos="83.486074" lane="AB_0"/>
        <vehicle id="f.11" speed="7.527992" pos="24.678628" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="268.994818" lane="AB_0"/>
        <vehicle id="f.6" speed="0.000358" pos="261.493560" lane="AB_0"/>
        <vehicle id="f.7" speed="7.094596" pos="250.298204" lane="AB_0"/>
        <vehicle id="f.8" speed="11.856551" pos="208.680192" lane="AB_0"/>
        <vehicle id="f.9" speed="10.635383" pos="133.659677" lane="AB_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="f.1" speed="1.910292" pos="0.909202" lane="BC_0"/>
        <vehicle id="f.10" speed="13.933879" pos="97.419953" lane="AB_0"/>
        <vehicle id="f.11" speed="8.865924" pos="33.544552" lane="AB_0"/>
        <vehicle id="f.12" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="0.000000" pos="291.497885" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="268.994818" lane="AB_0"/>
        <vehicle id="f.6" speed="0.000223" pos="261.493783" lane="AB_0"/>
        <vehicle id="f.7" speed="3.135667" pos="253.433871" lane="AB_0"/>
        <vehicle id="f.8" speed="12.719204" pos="221.399396" lane="AB_0"/>
        <vehicle id="f.9" speed="11.606295" pos="145.265972" lane="AB_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="f.1" speed="3.924557" pos="4.833759" lane="BC_0"/>
        <vehicle id="f.10" speed="14.017216" pos="111.437170" lane="AB_0"/>
        <vehicle id="f.11" speed="10.513565" pos="44.058117" lane="AB_0"/>
        <vehicle id="f.12" speed="2.172161" pos="7.272161" lane="AB_0"/>
        <vehicle id="f.2" speed="1.334013" pos="292.831898" lane="AB_0"/>
        <vehicle id="f.3" speed="0.000000" pos="283.996873" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="268.994818" lane="AB_0"/>
        <vehicle id="f.6" speed="0.000000" pos="261.493783" lane="AB_0"/>
        <vehicle id="f.7" speed="0.386761" pos="253.820632" lane="AB_0"/>
        <vehicle id="f.8" speed="12.671125" pos="234.070521" lane="AB_0"/>
        <vehicle id="f.9" speed="11.199996" pos="156.465968" lane="AB_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="f.1" speed="5.517538" pos="10.351297" lane="BC_0"/>
        <vehicle id="f.10" speed="14.968173" pos="126.405343" lane="AB_0"/>
        <vehicle id="f.11" speed="13.045377" pos="57.103494" lane="AB_0"/>
        <vehicle id="f.12" speed="3.509570" pos="10.781732" lane="AB_0"/>
        <vehicle id="f.2" speed="2.835313" pos="295.667211" lane="AB_0"/>
        <vehicle id="f.3" speed="1.236373" pos="285.233246" lane="AB_0"/>
        <vehicle id="f.4" speed="0.000000" pos="276.495864" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="268.994818" lane="AB_0"/>
        <vehicle id="f.6" speed="0.000000" pos="261.493783" lane="AB_0"/>
        <vehicle id="f.7" speed="0.106619" pos="253.927251" lane="AB_0"/>
        <vehicle id="f.8" speed="8.171125" pos="242.241647" lane="AB_0"/>
        <vehicle id="f.9" speed="11.850472" pos="168.316440" lane="AB_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="f.1" speed="7.742897" pos="18.094194" lane="BC_0"/>
        <vehicle id="f.10" speed="14.598342" pos="141.003685" lane="AB_0"/>
        <vehicle id="f.11" speed="13.699693" pos="70.803187" lane="AB_0"/>
        <vehicle id="f.12" speed="5.434864" pos="16.216596" lane="AB_0"/>
        <vehicle id="f.2" speed="4.199499" pos="299.866710" lane="AB_0"/>
        <vehicle id="f.3" speed="2.095450" pos="287.328696" lane="AB_0"/>
        <vehicle id="f.4" speed="0.819746" pos="277.315609" lane="AB_0"/>
        <vehicle id="f.5" speed="0.000000" pos="268.994818" lane="AB_0"/>
        <vehicle id="f.6" speed="0.000000" pos="261.493783" lane="AB_0"/>
        <vehicle id="f.7" speed="0.058675" pos="253.985927" lane="AB_0"/>
        <vehicle id="f.8" speed="3.671125" pos="245.912772" lane="AB_0"/>
        <vehicle id="f.9" speed="10.845531" pos="179.161971" lane="AB_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="f.1" speed="9.273351" pos="27.367545" lane="BC_0"/>
        <vehicle id="f.10" speed="14.994204" pos="155.997889" lane="AB_0"/>
        <vehicle id="f.11" speed="13.049740" pos="83.852927" lane="AB_0"/>
        <vehicle id="f.12" speed="6.819829" pos="23.036425" lane="AB_0"/>
        <vehicle id="f.2" speed="6.119345" pos="5.986055" lane="BC_0"/>
        <vehicle id="f.3" speed="3.987874" pos="291.316571" lane="AB_0"/>
        <vehicle id="f.4" speed="2.323518" pos="279.639127" lane="AB_0"/>
        <vehicle id="f.5" speed="0.645429" pos="269.640247" lane="AB_0"/>
        <vehicle id="f.6" speed="0.000000" pos="261.493783" lane="AB_0"/>
        <vehicle id="f.7" speed="0.003456" pos="253.989382" lane="AB_0"/>
        <vehicle id="f.8" speed="0.548553" pos="246.461325" lane="AB_0"/>
        <vehicle id="f.9" speed="11.565521" pos="190.727492" lane="AB_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="f.1" speed="11.268669" pos="38.636214" lane="BC_0"/>
        <vehicle id="f.10" speed="14.030246" pos="170.028135" lane="AB_0"/>
        <vehicle id="f.11" speed="13.885676" pos="97.738603" lane="AB_0"/>
        <vehicle id="f.12" speed="9.172406" pos="32.208830" lane="AB_0"/>
        <vehicle id="f.13" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="7.831446" pos="13.817501" lane="BC_0"/>
        <vehicle id="f.3" speed="6.421333" pos="297.737904" lane="AB_0"/>
        <vehicle id="f.4" speed="3.379859" pos="283.018986" lane="AB_0"/>
        <vehicle id="f.5" speed="2.280354" pos="271.920600" lane="AB_0"/>
        <vehicle id="f.6" speed="0.624023" pos="262.117806" lane="AB_0"/>
        <vehicle id="f.7" speed="0.002899" pos="253.992281" lane="AB_0"/>
        <vehicle id="f.8" speed="0.016090" pos="246.477415" lane="AB_0"/>
        <vehicle id="f.9" speed="11.760502" pos="202.487994" lane="AB_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="f.1" speed="12.582580" pos="51.218795" lane="BC_0"/>
        <vehicle id="f.10" speed="13.948167" pos="183.976302" lane="AB_0"/>
        <vehicle id="f.11" speed="13.120659" pos="110.859262" lane="AB_0"/>
        <vehicle id="f.12" speed="10.904100" pos="43.112930" lane="AB_0"/>
        <vehicle id="f.13" speed="2.055107" pos="7.155107" lane="AB_0"/>
        <vehicle id="f.2" speed="9.744331" pos="23.561832" lane="BC_0"/>
        <vehicle id="f.3" speed="7.884686" pos="5.622590" lane="BC_0"/>
        <vehicle id="f.4" speed="4.737582" pos="287.756568" lane="AB_0"/>
        <vehicle id="f.5" speed="2.470217" pos="274.390817" lane="AB_0"/>
        <vehicle id="f.6" speed="1.227564" pos="263.345371" lane="AB_0"/>
        <vehicle id="f.7" speed="0.503127" pos="254.495408" lane="AB_0"/>
        <vehicle id="f.8" speed="0.008912" pos="246.486327" lane="AB_0"/>
        <vehicle id="f.9" speed="11.468494" pos="213.956487" lane="AB_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="f.1" speed="11.972259" pos="63.191054" lane="BC_0"/>
        <vehicle id="f.10" speed="13.714722" pos="197.691025" lane="AB_0"/>
        <vehicle id="f.11" speed="13.705347" pos="124.564608" lane="AB_0"/>
        <vehicle id="f.12" speed="12.224358" pos="55.337288" lane="AB_0"/>
        <vehicle id="f.13" speed="4.352243" pos="11.507349" lane="AB_0"/>
        <vehicle id="f.2" speed="11.664623" pos="35.226455" lane="BC_0"/>
        <vehicle id="f.3" speed="9.856278" pos="15.478869" lane="BC_0"/>
        <vehicle id="f.4" speed="6.138721" pos="293.895289" lane="AB_0"/>
        <vehicle id="f.5" speed="4.339779" pos="278.730596" lane="AB_0"/>
        <vehicle id="f.6" speed="2.290637" pos="265.636007" lane="AB_0"/>
        <vehicle id="f.7" speed="1.293489" pos="255.788897" lane="AB_0"/>
        <vehicle id="f.8" speed="0.458704" pos="246.945031" lane="AB_0"/>
        <vehicle id="f.9" speed="11.524845" pos="225.481333" lane="AB_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="f.1" speed="12.124975" pos="75.316029" lane="BC_0"/>
        <vehicle id="f.10" speed="13.159431" pos="210.850456" lane="AB_0"/>
        <vehicle id="f.11" speed="13.483122" pos="138.047730" lane="AB_0"/>
        <vehicle id="f.12" speed="13.866421" pos="69.203709" lane="AB_0"/>
        <vehicle id="f.13" speed="6.433862" pos="17.941212" lane="AB_0"/>
        <vehicle id="f.2" speed="13.746088" pos="48.972543" lane="BC_0"/>
        <vehicle id="f.3" speed="10.618213" pos="26.097082" lane="BC_0"/>
        <vehicle id="f.4" speed="8.527847" pos="2.423136" lane="BC_0"/>
        <vehicle id="f.5" speed="6.323846" pos="285.054442" lane="AB_0"/>
        <vehicle id="f.6" speed="4.126058" pos="269.762065" lane="AB_0"/>
        <vehicle id="f.7" speed="1.984305" pos="257.773202" lane="AB_0"/>
        <vehicle id="f.8" speed="1.015359" pos="247.960390" lane="AB_0"/>
        <vehicle id="f.9" speed="8.853101" pos="234.334433" lane="AB_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="f.1" speed="12.790978" pos="88.107007" lane="BC_0"/>
        <vehicle id="f.10" speed="11.020591" pos="221.871047" lane="AB_0"/>
        <vehicle id="f.11" speed="14.224659" pos="152.272389" lane="AB_0"/>
        <vehicle id="f.12" speed="13.461796" pos="82.665505" lane="AB_0"/>
        <vehicle id="f.13" speed="8.369542" pos="26.310753" lane="AB_0"/>
        <vehicle id="f.2" speed="13.849637" pos="62.822180" lane="BC_0"/>
        <vehicle id="f.3" speed="12.928402" pos="39.025484" lane="BC_0"/>
        <vehicle id="f.4" speed="10.921479" pos="13.344615" lane="BC_0"/>
        <vehicle id="f.5" speed="7.799407" pos="292.853849" lane="AB_0"/>
        <vehicle id="f.6" speed="5.596809" pos="275.358874" lane="AB_0"/>
        <vehicle id="f.7" speed="4.047388" pos="261.820591" lane="AB_0"/>
        <vehicle id="f.8" speed="1.464062" pos="249.424452" lane="AB_0"/>
        <vehicle id="f.9" speed="4.650429" pos="238.984863" lane="AB_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="f.1" speed="12.580336" pos="100.687343" lane="BC_0"/>
        <vehicle id="f.10" speed="6.520591" pos="228.391638" lane="AB_0"/>
        <vehicle id="f.11" speed="13.423273" pos="165.695663" lane="AB_0"/>
        <vehicle id="f.12" speed="14.082922" pos="96.748428" lane="AB_0"/>
        <vehicle id="f.13" speed="10.071187" pos="36.381941" lane="AB_0"/>
        <vehicle id="f.14" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="13.299260" pos="76.121440" lane="BC_0"/>
        <vehicle id="f.3" speed="14.303128" pos="53.328612" lane="BC_0"/>
        <vehicle id="f.4" speed="12.470942" pos="25.815557" lane="BC_0"/>
        <vehicle id="f.5" speed="9.625724" pos="2.479573" lane="BC_0"/>
        <vehicle id="f.6" speed="7.606684" pos="282.965558" lane="AB_0"/>
        <vehicle id="f.7" speed="4.721748" pos="266.542339" lane="AB_0"/>
        <vehicle id="f.8" speed="3.709557" pos="253.134009" lane="AB_0"/>
        <vehicle id="f.9" speed="2.694505" pos="241.679368" lane="AB_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="f.1" speed="12.536029" pos="113.223372" lane="BC_0"/>
        <vehicle id="f.10" speed="4.912790" pos="233.304428" lane="AB_0"/>
        <vehicle id="f.11" speed="13.189925" pos="178.885588" lane="AB_0"/>
        <vehicle id="f.12" speed="13.405098" pos="110.153525" lane="AB_0"/>
        <vehicle id="f.13" speed="12.577795" pos="48.959735" lane="AB_0"/>
        <vehicle id="f.14" speed="2.433276" pos="7.533276" lane="AB_0"/>
        <vehicle id="f.2" speed="12.844868" pos="88.966309" lane="BC_0"/>
        <vehicle id="f.3" speed="12.594678" pos="65.923290" lane="BC_0"/>
        <vehicle id="f.4" speed="13.653243" pos="39.468800" lane="BC_0"/>
        <vehicle id="f.5" speed="11.437643" pos="13.917216" lane="BC_0"/>
        <vehicle id="f.6" speed="10.027616" pos="292.993174" lane="AB_0"/>
        <vehicle id="f.7" speed="6.571321" pos="273.113660" lane="AB_0"/>
        <vehicle id="f.8" speed="4.392456" pos="257.526465" lane="AB_0"/>
        <vehicle id="f.9" speed="3.132430" pos="244.811798" lane="AB_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="f.1" speed="12.784302" pos="126.007675" lane="BC_0"/>
        <vehicle id="f.10" speed="3.092463" pos="236.396890" lane="AB_0"/>
        <vehicle id="f.11" speed="13.025476" pos="191.911064" lane="AB_0"/>
        <vehicle id="f.12" speed="14.520670" pos="124.674196" lane="AB_0"/>
        <vehicle id="f.13" speed="14.374509" pos="63.334244" lane="AB_0"/>
        <vehicle id="f.14" speed="3.904491" pos="11.437766" lane="AB_0"/>
        <vehicle id="f.2" speed="12.876554" pos="101.842862" lane="BC_0"/>
        <vehicle id="f.3" speed="12.579812" pos="78.503102" lane="BC_0"/>
        <vehicle id="f.4" speed="13.464114" pos="52.932914" lane="BC_0"/>
        <vehicle id="f.5" speed="10.302866" pos="24.220083" lane="BC_0"/>
        <vehicle id="f.6" speed="11.224415" pos="4.217588" lane="BC_0"/>
        <vehicle id="f.7" speed="7.981541" pos="281.095200" lane="AB_0"/>
        <vehicle id="f.8" speed="5.744235" pos="263.270700" lane="AB_0"/>
        <vehicle id="f.9" speed="3.794491" pos="248.606289" lane="AB_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="f.1" speed="11.247267" pos="137.254941" lane="BC_0"/>
        <vehicle id="f.10" speed="4.114215" pos="240.511105" lane="AB_0"/>
        <vehicle id="f.11" speed="13.073433" pos="204.984498" lane="AB_0"/>
        <vehicle id="f.12" speed="14.504085" pos="139.178281" lane="AB_0"/>
        <vehicle id="f.13" speed="14.693795" pos="78.028038" lane="AB_0"/>
        <vehicle id="f.14" speed="6.239282" pos="17.677049" lane="AB_0"/>
        <vehicle id="f.2" speed="13.123449" pos="114.966311" lane="BC_0"/>
        <vehicle id="f.3" speed="13.575442" pos="92.078543" lane="BC_0"/>
        <vehicle id="f.4" speed="13.396923" pos="66.329837" lane="BC_0"/>
        <vehicle id="f.5" speed="10.888068" pos="35.108151" lane="BC_0"/>
        <vehicle id="f.6" speed="10.066340" pos="14.283928" lane="BC_0"/>
        <vehicle id="f.7" speed="9.519910" pos="290.615111" lane="AB_0"/>
        <vehicle id="f.8" speed="7.068991" pos="270.339691" lane="AB_0"/>
        <vehicle id="f.9" speed="5.682457" pos="254.288746" lane="AB_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="f.1" speed="7.926728" pos="145.181669" lane="BC_0"/>
        <vehicle id="f.10" speed="5.115842" pos="245.626948" lane="AB_0"/>
        <vehicle id="f.11" speed="12.614817" pos="217.599314" lane="AB_0"/>
        <vehicle id="f.12" speed="14.336800" pos="153.515080" lane="AB_0"/>
        <vehicle id="f.13" speed="14.933247" pos="92.961286" lane="AB_0"/>
        <vehicle id="f.14" speed="8.321721" pos="25.998770" lane="AB_0"/>
        <vehicle id="f.2" speed="11.767979" pos="126.734290" lane="BC_0"/>
        <vehicle id="f.3" speed="12.974199" pos="105.052742" lane="BC_0"/>
        <vehicle id="f.4" speed="13.886985" pos="80.216823" lane="BC_0"/>
        <vehicle id="f.5" speed="10.835877" pos="45.944028" lane="BC_0"/>
        <vehicle id="f.6" speed="10.981576" pos="25.265504" lane="BC_0"/>
        <vehicle id="f.7" speed="10.823770" pos="1.438880" lane="BC_0"/>
        <vehicle id="f.8" speed="9.465768" pos="279.805459" lane="AB_0"/>
        <vehicle id="f.9" speed="6.734405" pos="261.023151" lane="AB_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="f.1" speed="3.426728" pos="148.608397" lane="BC_0"/>
        <vehicle id="f.10" speed="7.272604" pos="252.899551" lane="AB_0"/>
        <vehicle id="f.11" speed="11.517166" pos="229.116481" lane="AB_0"/>
        <vehicle id="f.12" speed="14.375251" pos="167.890331" lane="AB_0"/>
        <vehicle id="f.13" speed="15.424574" pos="108.385859" lane="AB_0"/>
        <vehicle id="f.14" speed="9.990646" pos="35.989415" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="8.419078" pos="135.153368" lane="BC_0"/>
        <vehicle id="f.3" speed="11.959398" pos="117.012140" lane="BC_0"/>
        <vehicle id="f.4" speed="13.047515" pos="93.264338" lane="BC_0"/>
        <vehicle id="f.5" speed="10.939230" pos="56.883258" lane="BC_0"/>
        <vehicle id="f.6" speed="11.522347" pos="36.787851" lane="BC_0"/>
        <vehicle id="f.7" speed="11.945803" pos="13.384683" lane="BC_0"/>
        <vehicle id="f.8" speed="11.082884" pos="290.888343" lane="AB_0"/>
        <vehicle id="f.9" speed="8.174160" pos="269.197311" lane="AB_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="f.1" speed="0.294510" pos="148.902907" lane="BC_0"/>
        <vehicle id="f.10" speed="7.514324" pos="260.413875" lane="AB_0"/>
        <vehicle id="f.11" speed="10.238944" pos="239.355425" lane="AB_0"/>
        <vehicle id="f.12" speed="13.744619" pos="181.634950" lane="AB_0"/>
        <vehicle id="f.13" speed="15.455404" pos="123.841263" lane="AB_0"/>
        <vehicle id="f.14" speed="12.106467" pos="48.095882" lane="AB_0"/>
        <vehicle id="f.15" speed="1.677050" pos="6.777050" lane="AB_0"/>
        <vehicle id="f.2" speed="5.026239" pos="140.179607" lane="BC_0"/>
        <vehicle id="f.3" speed="8.290236" pos="125.302375" lane="BC_0"/>
        <vehicle id="f.4" speed="12.707219" pos="105.971557" lane="BC_0"/>
        <vehicle id="f.5" speed="11.288007" pos="68.171265" lane="BC_0"/>
        <vehicle id="f.6" speed="10.519504" pos="47.307355" lane="BC_0"/>
        <vehicle id="f.7" speed="11.651582" pos="25.036266" lane="BC_0"/>
        <vehicle id="f.8" speed="11.980723" pos="2.869066" lane="BC_0"/>
        <vehicle id="f.9" speed="9.484406" pos="278.681717" lane="AB_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="f.1" speed="0.056599" pos="148.959506" lane="BC_0"/>
        <vehicle id="f.10" speed="9.727934" pos="270.141809" lane="AB_0"/>
        <vehicle id="f.11" speed="9.271141" pos="248.626566" lane="AB_0"/>
        <vehicle id="f.12" speed="14.528245" pos="196.163196" lane="AB_0"/>
        <vehicle id="f.13" speed="14.682028" pos="138.523292" lane="AB_0"/>
        <vehicle id="f.14" speed="13.182499" pos="61.278381" lane="AB_0"/>
        <vehicle id="f.15" speed="3.278824" pos="10.055874" lane="AB_0"/>
        <vehicle id="f.2" speed="1.197411" pos="141.377017" lane="BC_0"/>
        <vehicle id="f.3" speed="5.632665" pos="130.935041" lane="BC_0"/>
        <vehicle id="f.4" speed="8.629179" pos="114.600737" lane="BC_0"/>
        <vehicle id="f.5" speed="10.370561" pos="78.541827" lane="BC_0"/>
        <vehicle id="f.6" speed="10.906194" pos="58.213549" lane="BC_0"/>
        <vehicle id="f.7" speed="10.866299" pos="35.902564" lane="BC_0"/>
        <vehicle id="f.8" speed="11.769774" pos="14.638840" lane="BC_0"/>
        <vehicle id="f.9" speed="11.592804" pos="290.274521" lane="AB_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="f.1" speed="0.033897" pos="148.993403" lane="BC_0"/>
        <vehicle id="f.10" speed="11.753023" pos="281.894832" lane="AB_0"/>
        <vehicle id="f.11" speed="10.567159" pos="259.193725" lane="AB_0"/>
        <vehicle id="f.12" speed="13.757993" pos="209.921189" lane="AB_0"/>
        <vehicle id="f.13" speed="15.246249" pos="153.769541" lane="AB_0"/>
        <vehicle id="f.14" speed="13.481658" pos="74.760039" lane="AB_0"/>
        <vehicle id="f.15" speed="4.925168" pos="14.981042" lane="AB_0"/>
        <vehicle id="f.2" speed="0.055111" pos="141.432128" lane="BC_0"/>
        <vehicle id="f.3" speed="2.786887" pos="133.721928" lane="BC_0"/>
        <vehicle id="f.4" speed="6.609789" pos="121.210526" lane="BC_0"/>
        <vehicle id="f.5" speed="10.829155" pos="89.370981" lane="BC_0"/>
        <vehicle id="f.6" speed="10.531857" pos="68.745406" lane="BC_0"/>
        <vehicle id="f.7" speed="11.655097" pos="47.557662" lane="BC_0"/>
        <vehicle id="f.8" speed="11.091042" pos="25.729882" lane="BC_0"/>
        <vehicle id="f.9" speed="11.378509" pos="1.653030" lane="BC_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="f.1" speed="0.004506" pos="148.997909" lane="BC_0"/>
        <vehicle id="f.10" speed="10.731696" pos="292.626528" lane="AB_0"/>
        <vehicle id="f.11" speed="12.771226" pos="271.964950" lane="AB_0"/>
        <vehicle id="f.12" speed="14.352955" pos="224.274144" lane="AB_0"/>
        <vehicle id="f.13" speed="14.344587" pos="168.114128" lane="AB_0"/>
        <vehicle id="f.14" speed="13.491043" pos="88.251082" lane="AB_0"/>
        <vehicle id="f.15" speed="6.616684" pos="21.597726" lane="AB_0"/>
        <vehicle id="f.2" speed="0.040897" pos="141.473025" lane="BC_0"/>
        <vehicle id="f.3" speed="0.113621" pos="133.835549" lane="BC_0"/>
        <vehicle id="f.4" speed="4.253025" pos="125.463551" lane="BC_0"/>
        <vehicle id="f.5" speed="11.086005" pos="100.456987" lane="BC_0"/>
        <vehicle id="f.6" speed="10.329337" pos="79.074743" lane="BC_0"/>
        <vehicle id="f.7" speed="10.505598" pos="58.063260" lane="BC_0"/>
        <vehicle id="f.8" speed="11.841910" pos="37.571792" lane="BC_0"/>
        <vehicle id="f.9" speed="11.593587" pos="13.246618" lane="BC_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="f.1" speed="1.950141" pos="0.948050" lane="CD_0"/>
        <vehicle id="f.10" speed="11.826596" pos="4.453124" lane="BC_0"/>
        <vehicle id="f.11" speed="10.910004" pos="282.874954" lane="AB_0"/>
        <vehicle id="f.12" speed="13.267336" pos="237.541480" lane="AB_0"/>
        <vehicle id="f.13" speed="15.289159" pos="183.403287" lane="AB_0"/>
        <vehicle id="f.14" speed="13.083053" pos="101.334135" lane="AB_0"/>
        <vehicle id="f.15" speed="8.506129" pos="30.103854" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="0.015818" pos="141.488843" lane="BC_0"/>
        <vehicle id="f.3" speed="0.071806" pos="133.907355" lane="BC_0"/>
        <vehicle id="f.4" speed="0.555408" pos="126.018959" lane="BC_0"/>
        <vehicle id="f.5" speed="9.859440" pos="110.316427" lane="BC_0"/>
        <vehicle id="f.6" speed="11.848956" pos="90.923700" lane="BC_0"/>
        <vehicle id="f.7" speed="11.152364" pos="69.215624" lane="BC_0"/>
        <vehicle id="f.8" speed="10.754108" pos="48.325900" lane="BC_0"/>
        <vehicle id="f.9" speed="11.480057" pos="24.726674" lane="BC_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="f.1" speed="3.277393" pos="4.225443" lane="CD_0"/>
        <vehicle id="f.10" speed="11.485699" pos="15.938823" lane="BC_0"/>
        <vehicle id="f.11" speed="11.601133" pos="294.476086" lane="AB_0"/>
        <vehicle id="f.12" speed="14.318113" pos="251.859593" lane="AB_0"/>
        <vehicle id="f.13" speed="14.879473" pos="198.282760" lane="AB_0"/>
        <vehicle id="f.14" speed="13.030746" pos="114.364880" lane="AB_0"/>
        <vehicle id="f.15" speed="10.212844" pos="40.316699" lane="AB_0"/>
        <vehicle id="f.16" speed="1.482548" pos="6.582548" lane="AB_0"/>
        <vehicle id="f.2" speed="1.863091" pos="143.351934" lane="BC_0"/>
        <vehicle id="f.3" speed="0.044739" pos="133.952094" lane="BC_0"/>
        <vehicle id="f.4" speed="0.272161" pos="126.291120" lane="BC_0"/>
        <vehicle id="f.5" speed="5.482052" pos="115.798479" lane="BC_0"/>
        <vehicle id="f.6" speed="10.199179" pos="101.122878" lane="BC_0"/>
        <vehicle id="f.7" speed="11.317799" pos="80.533423" lane="BC_0"/>
        <vehicle id="f.8" speed="11.873523" pos="60.199423" lane="BC_0"/>
        <vehicle id="f.9" speed="11.836583" pos="36.563258" lane="BC_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="f.1" speed="5.176139" pos="9.401583" lane="CD_0"/>
        <vehicle id="f.10" speed="12.050129" pos="27.988952" lane="BC_0"/>
        <vehicle id="f.11" speed="12.207825" pos="6.683911" lane="BC_0"/>
        <vehicle id="f.12" speed="13.996348" pos="265.855941" lane="AB_0"/>
        <vehicle id="f.13" speed="14.843972" pos="213.126733" lane="AB_0"/>
        <vehicle id="f.14" speed="13.332231" pos="127.697112" lane="AB_0"/>
        <vehicle id="f.15" speed="12.578458" pos="52.895157" lane="AB_0"/>
        <vehicle id="f.16" speed="3.480183" pos="10.062731" lane="AB_0"/>
        <vehicle id="f.2" speed="2.759414" pos="146.111348" lane="BC_0"/>
        <vehicle id="f.3" speed="1.315481" pos="135.267576" lane="BC_0"/>
        <vehicle id="f.4" speed="0.145512" pos="126.436633" lane="BC_0"/>
        <vehicle id="f.5" speed="2.473729" pos="118.272207" lane="BC_0"/>
        <vehicle id="f.6" speed="5.890006" pos="107.012884" lane="BC_0"/>
        <vehicle id="f.7" speed="10.874689" pos="91.408111" lane="BC_0"/>
        <vehicle id="f.8" speed="11.402257" pos="71.601680" lane="BC_0"/>
        <vehicle id="f.9" speed="11.460873" pos="48.024131" lane="BC_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="f.1" speed="7.304117" pos="16.705699" lane="CD_0"/>
        <vehicle id="f.10" speed="11.010186" pos="38.999138" lane="BC_0"/>
        <vehicle id="f.11" speed="11.672743" pos="18.356654" lane="BC_0"/>
        <vehicle id="f.12" speed="13.802608" pos="279.658549" lane="AB_0"/>
        <vehicle id="f.13" speed="14.780158" pos="227.906890" lane="AB_0"/>
        <vehicle id="f.14" speed="13.584731" pos="141.281843" lane="AB_0"/>
        <vehicle id="f.15" speed="11.916616" pos="64.811773" lane="AB_0"/>
        <vehicle id="f.16" speed="5.681822" pos="15.744552" lane="AB_0"/>
        <vehicle id="f.2" speed="5.271965" pos="1.383313" lane="CD_0"/>
        <vehicle id="f.3" speed="3.288902" pos="138.556478" lane="BC_0"/>
        <vehicle id="f.4" speed="1.169853" pos="127.606486" lane="BC_0"/>
        <vehicle id="f.5" speed="0.612307" pos="118.884514" lane="BC_0"/>
        <vehicle id="f.6" speed="2.791761" pos="109.804645" lane="BC_0"/>
        <vehicle id="f.7" speed="6.784833" pos="98.192945" lane="BC_0"/>
        <vehicle id="f.8" speed="10.661570" pos="82.263250" lane="BC_0"/>
        <vehicle id="f.9" speed="10.648261" pos="58.672392" lane="BC_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="f.1" speed="8.987274" pos="25.692973" lane="CD_0"/>
        <vehicle id="f.10" speed="10.707506" pos="49.706644" lane="BC_0"/>
        <vehicle id="f.11" speed="11.259756" pos="29.616410" lane="BC_0"/>
        <vehicle id="f.12" speed="13.331092" pos="292.989641" lane="AB_0"/>
        <vehicle id="f.13" speed="15.072859" pos="242.979749" lane="AB_0"/>
        <vehicle id="f.14" speed="12.804165" pos="154.086008" lane="AB_0"/>
        <vehicle id="f.15" speed="11.688081" pos="76.499854" lane="AB_0"/>
        <vehicle id="f.16" speed="7.622730" pos="23.367283" lane="AB_0"/>
        <vehicle id="f.2" speed="7.442807" pos="8.826120" lane="CD_0"/>
        <vehicle id="f.3" speed="5.096738" pos="143.653216" lane="BC_0"/>
        <vehicle id="f.4" speed="2.499150" pos="130.105636" lane="BC_0"/>
        <vehicle id="f.5" speed="0.716197" pos="119.600712" lane="BC_0"/>
        <vehicle id="f.6" speed="1.331539" pos="111.136184" lane="BC_0"/>
        <vehicle id="f.7" speed="3.456787" pos="101.649731" lane="BC_0"/>
        <vehicle id="f.8" speed="6.827292" pos="89.090542" lane="BC_0"/>
        <vehicle id="f.9" speed="11.770838" pos="70.443230" lane="BC_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="f.1" speed="11.044812" pos="36.737785" lane="CD_0"/>
        <vehicle id="f.10" speed="11.916132" pos="61.622777" lane="BC_0"/>
        <vehicle id="f.11" speed="11.133001" pos="40.749412" lane="BC_0"/>
        <vehicle id="f.12" speed="13.505477" pos="6.495118" lane="BC_0"/>
        <vehicle id="f.13" speed="14.982655" pos="257.962404" lane="AB_0"/>
        <vehicle id="f.14" speed="13.360075" pos="167.446082" lane="AB_0"/>
        <vehicle id="f.15" speed="12.248460" pos="88.748314" lane="AB_0"/>
        <vehicle id="f.16" speed="9.728668" pos="33.095950" lane="AB_0"/>
        <vehicle id="f.17" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="8.278927" pos="17.105047" lane="CD_0"/>
        <vehicle id="f.3" speed="7.368545" pos="1.021761" lane="CD_0"/>
        <vehicle id="f.4" speed="4.535676" pos="134.641311" lane="BC_0"/>
        <vehicle id="f.5" speed="1.980445" pos="121.581157" lane="BC_0"/>
        <vehicle id="f.6" speed="0.843643" pos="111.979828" lane="BC_0"/>
        <vehicle id="f.7" speed="1.222691" pos="102.872423" lane="BC_0"/>
        <vehicle id="f.8" speed="4.438441" pos="93.528983" lane="BC_0"/>
        <vehicle id="f.9" speed="8.362905" pos="78.806135" lane="BC_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="f.1" speed="11.784249" pos="48.522035" lane="CD_0"/>
        <vehicle id="f.10" speed="8.857382" pos="70.480159" lane="BC_0"/>
        <vehicle id="f.11" speed="11.571062" pos="52.320473" lane="BC_0"/>
        <vehicle id="f.12" speed="13.935860" pos="20.430978" lane="BC_0"/>
        <vehicle id="f.13" speed="15.130292" pos="273.092696" lane="AB_0"/>
        <vehicle id="f.14" speed="13.697200" pos="181.143282" lane="AB_0"/>
        <vehicle id="f.15" speed="11.886405" pos="100.634719" lane="AB_0"/>
        <vehicle id="f.16" speed="10.950335" pos="44.046285" lane="AB_0"/>
        <vehicle id="f.17" speed="1.867931" pos="6.967931" lane="AB_0"/>
        <vehicle id="f.2" speed="10.799653" pos="27.904700" lane="CD_0"/>
        <vehicle id="f.3" speed="7.491889" pos="8.513650" lane="CD_0"/>
        <vehicle id="f.4" speed="7.010111" pos="141.651423" lane="BC_0"/>
        <vehicle id="f.5" speed="4.519017" pos="126.100174" lane="BC_0"/>
        <vehicle id="f.6" speed="1.629991" pos="113.609819" lane="BC_0"/>
        <vehicle id="f.7" speed="1.169929" pos="104.042352" lane="BC_0"/>
        <vehicle id="f.8" speed="1.727164" pos="95.256148" lane="BC_0"/>
        <vehicle id="f.9" speed="4.808486" pos="83.614621" lane="BC_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="f.1" speed="13.029545" pos="61.551580" lane="CD_0"/>
        <vehicle id="f.10" speed="4.384419" pos="74.864578" lane="BC_0"/>
        <vehicle id="f.11" speed="9.005079" pos="61.325552" lane="BC_0"/>
        <vehicle id="f.12" speed="13.303667" pos="33.734645" lane="BC_0"/>
        <vehicle id="f.13" speed="15.105228" pos="288.197924" lane="AB_0"/>
        <vehicle id="f.14" speed="12.489925" pos="193.633207" lane="AB_0"/>
        <vehicle id="f.15" speed="12.190987" pos="112.825706" lane="AB_0"/>
        <vehicle id="f.16" speed="12.169954" pos="56.216239" lane="AB_0"/>
        <vehicle id="f.17" speed="3.500450" pos="10.468381" lane="AB_0"/>
        <vehicle id="f.2" speed="11.660256" pos="39.564956" lane="CD_0"/>
        <vehicle id="f.3" speed="10.026992" pos="18.540642" lane="CD_0"/>
        <vehicle id="f.4" speed="7.649908" pos="149.301331" lane="BC_0"/>
        <vehicle id="f.5" speed="6.398892" pos="132.499066" lane="BC_0"/>
        <vehicle id="f.6" speed="4.170894" pos="117.780713" lane="BC_0"/>
        <vehicle id="f.7" speed="1.841012" pos="105.883364" lane="BC_0"/>
        <vehicle id="f.8" speed="0.664864" pos="95.921012" lane="BC_0"/>
        <vehicle id="f.9" speed="3.476792" pos="87.091412" lane="BC_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="f.1" speed="12.630799" pos="74.182379" lane="CD_0"/>
        <vehicle id="f.10" speed="3.421707" pos="78.286285" lane="BC_0"/>
        <vehicle id="f.11" speed="4.523790" pos="65.849342" lane="BC_0"/>
        <vehicle id="f.12" speed="11.842059" pos="45.576703" lane="BC_0"/>
        <vehicle id="f.13" speed="14.935279" pos="3.133203" lane="BC_0"/>
        <vehicle id="f.14" speed="12.640962" pos="206.274169" lane="AB_0"/>
        <vehicle id="f.15" speed="11.876210" pos="124.701916" lane="AB_0"/>
        <vehicle id="f.16" speed="11.811054" pos="68.027292" lane="AB_0"/>
        <vehicle id="f.17" speed="5.720818" pos="16.189199" lane="AB_0"/>
        <vehicle id="f.2" speed="12.508398" pos="52.073354" lane="CD_0"/>
        <vehicle id="f.3" speed="11.925883" pos="30.466525" lane="CD_0"/>
        <vehicle id="f.4" speed="9.864996" pos="9.166327" lane="CD_0"/>
        <vehicle id="f.5" speed="7.573209" pos="140.072275" lane="BC_0"/>
        <vehicle id="f.6" speed="5.915162" pos="123.695875" lane="BC_0"/>
        <vehicle id="f.7" speed="3.339385" pos="109.222749" lane="BC_0"/>
        <vehicle id="f.8" speed="1.828811" pos="97.749823" lane="BC_0"/>
        <vehicle id="f.9" speed="0.754979" pos="87.846392" lane="BC_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="f.1" speed="11.802014" pos="85.984394" lane="CD_0"/>
        <vehicle id="f.10" speed="1.245482" pos="79.531767" lane="BC_0"/>
        <vehicle id="f.11" speed="3.723364" pos="69.572706" lane="BC_0"/>
        <vehicle id="f.12" speed="7.974396" pos="53.551100" lane="BC_0"/>
        <vehicle id="f.13" speed="15.003445" pos="18.136648" lane="BC_0"/>
        <vehicle id="f.14" speed="13.222345" pos="219.496514" lane="AB_0"/>
        <vehicle id="f.15" speed="11.838625" pos="136.540540" lane="AB_0"/>
        <vehicle id="f.16" speed="11.839408" pos="79.866700" lane="AB_0"/>
        <vehicle id="f.17" speed="8.002060" pos="24.191259" lane="AB_0"/>
        <vehicle id="f.2" speed="13.104255" pos="65.177608" lane="CD_0"/>
        <vehicle id="f.3" speed="12.282690" pos="42.749215" lane="CD_0"/>
        <vehicle id="f.4" speed="12.376240" pos="21.542566" lane="CD_0"/>
        <vehicle id="f.5" speed="9.020500" pos="149.092775" lane="BC_0"/>
        <vehicle id="f.6" speed="7.696771" pos="131.392646" lane="BC_0"/>
        <vehicle id="f.7" speed="4.936755" pos="114.159504" lane="BC_0"/>
        <vehicle id="f.8" speed="3.443480" pos="101.193303" lane="BC_0"/>
        <vehicle id="f.9" speed="1.668630" pos="89.515022" lane="BC_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="f.1" speed="12.148980" pos="98.133374" lane="CD_0"/>
        <vehicle id="f.10" speed="2.477309" pos="82.009076" lane="BC_0"/>
        <vehicle id="f.11" speed="1.690957" pos="71.263662" lane="BC_0"/>
        <vehicle id="f.12" speed="6.219824" pos="59.770923" lane="BC_0"/>
        <vehicle id="f.13" speed="13.680666" pos="31.817314" lane="BC_0"/>
        <vehicle id="f.14" speed="13.618910" pos="233.115424" lane="AB_0"/>
        <vehicle id="f.15" speed="11.675116" pos="148.215656" lane="AB_0"/>
        <vehicle id="f.16" speed="11.018211" pos="90.884912" lane="AB_0"/>
        <vehicle id="f.17" speed="9.314337" pos="33.505596" lane="AB_0"/>
        <vehicle id="f.18" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="12.234221" pos="77.411829" lane="CD_0"/>
        <vehicle id="f.3" speed="12.910124" pos="55.659339" lane="CD_0"/>
        <vehicle id="f.4" speed="12.267367" pos="33.809934" lane="CD_0"/>
        <vehicle id="f.5" speed="11.031997" pos="10.124772" lane="CD_0"/>
        <vehicle id="f.6" speed="8.824565" pos="140.217211" lane="BC_0"/>
        <vehicle id="f.7" speed="6.902747" pos="121.062251" lane="BC_0"/>
        <vehicle id="f.8" speed="4.435015" pos="105.628318" lane="BC_0"/>
        <vehicle id="f.9" speed="3.134967" pos="92.649988" lane="BC_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="f.1" speed="11.756194" pos="109.889568" lane="CD_0"/>
        <vehicle id="f.10" speed="1.994647" pos="84.003722" lane="BC_0"/>
        <vehicle id="f.11" speed="2.354288" pos="73.617951" lane="BC_0"/>
        <vehicle id="f.12" speed="3.157744" pos="62.928668" lane="BC_0"/>
        <vehicle id="f.13" speed="11.319917" pos="43.137231" lane="BC_0"/>
        <vehicle id="f.14" speed="12.857049" pos="245.972473" lane="AB_0"/>
        <vehicle id="f.15" speed="11.647354" pos="159.863010" lane="AB_0"/>
        <vehicle id="f.16" speed="10.914376" pos="101.799288" lane="AB_0"/>
        <vehicle id="f.17" speed="10.736714" pos="44.242310" lane="AB_0"/>
        <vehicle id="f.18" speed="1.560502" pos="6.660502" lane="AB_0"/>
        <vehicle id="f.2" speed="12.079929" pos="89.491758" lane="CD_0"/>
        <vehicle id="f.3" speed="12.576722" pos="68.236061" lane="CD_0"/>
        <vehicle id="f.4" speed="13.010374" pos="46.820308" lane="CD_0"/>
        <vehicle id="f.5" speed="10.959299" pos="21.084071" lane="CD_0"/>
        <vehicle id="f.6" speed="10.174802" pos="0.392013" lane="CD_0"/>
        <vehicle id="f.7" speed="9.459307" pos="130.521557" lane="BC_0"/>
        <vehicle id="f.8" speed="7.030902" pos="112.659219" lane="BC_0"/>
        <vehicle id="f.9" speed="3.924943" pos="96.574931" lane="BC_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="f.1" speed="12.618748" pos="122.508315" lane="CD_0"/>
        <vehicle id="f.10" speed="3.759885" pos="87.763607" lane="BC_0"/>
        <vehicle id="f.11" speed="2.222761" pos="75.840712" lane="BC_0"/>
        <vehicle id="f.12" speed="1.913389" pos="64.842057" lane="BC_0"/>
        <vehicle id="f.13" speed="8.315170" pos="51.452401" lane="BC_0"/>
        <vehicle id="f.14" speed="13.040241" pos="259.012714" lane="AB_0"/>
        <vehicle id="f.15" speed="12.435592" pos="172.298602" lane="AB_0"/>
        <vehicle id="f.16" speed="10.970268" pos="112.769556" lane="AB_0"/>
        <vehicle id="f.17" speed="12.427374" pos="56.669684" lane="AB_0"/>
        <vehicle id="f.18" speed="2.909436" pos="9.569938" lane="AB_0"/>
        <vehicle id="f.2" speed="11.712860" pos="101.204618" lane="CD_0"/>
        <vehicle id="f.3" speed="12.160093" pos="80.396154" lane="CD_0"/>
        <vehicle id="f.4" speed="11.856779" pos="58.677087" lane="CD_0"/>
        <vehicle id="f.5" speed="10.584873" pos="31.668943" lane="CD_0"/>
        <vehicle id="f.6" speed="10.865766" pos="11.257778" lane="CD_0"/>
        <vehicle id="f.7" speed="9.890664" pos="140.412221" lane="BC_0"/>
        <vehicle id="f.8" speed="8.564236" pos="121.223455" lane="BC_0"/>
        <vehicle id="f.9" speed="5.414878" pos="101.989808" lane="BC_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="f.1" speed="12.191146" pos="134.699462" lane="CD_0"/>
        <vehicle id="f.10" speed="5.837717" pos="93.601325" lane="BC_0"/>
        <vehicle id="f.11" speed="3.466332" pos="79.307043" lane="BC_0"/>
        <vehicle id="f.12" speed="2.651696" pos="67.493753" lane="BC_0"/>
        <vehicle id="f.13" speed="4.085402" pos="55.537803" lane="BC_0"/>
        <vehicle id="f.14" speed="13.735137" pos="272.747851" lane="AB_0"/>
        <vehicle id="f.15" speed="11.752899" pos="184.051501" lane="AB_0"/>
        <vehicle id="f.16" speed="12.114330" pos="124.883886" lane="AB_0"/>
        <vehicle id="f.17" speed="13.050888" pos="69.720572" lane="AB_0"/>
        <vehicle id="f.18" speed="5.341571" pos="14.911509" lane="AB_0"/>
        <vehicle id="f.2" speed="12.901836" pos="114.106454" lane="CD_0"/>
        <vehicle id="f.3" speed="11.040558" pos="91.436712" lane="CD_0"/>
        <vehicle id="f.4" speed="12.814821" pos="71.491908" lane="CD_0"/>
        <vehicle id="f.5" speed="10.615409" pos="42.284352" lane="CD_0"/>
        <vehicle id="f.6" speed="10.874284" pos="22.132062" lane="CD_0"/>
        <vehicle id="f.7" speed="10.754607" pos="1.166828" lane="CD_0"/>
        <vehicle id="f.8" speed="9.846539" pos="131.069994" lane="BC_0"/>
        <vehicle id="f.9" speed="7.695192" pos="109.685000" lane="BC_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="f.1" speed="11.826850" pos="146.526312" lane="CD_0"/>
        <vehicle id="f.10" speed="7.396862" pos="100.998187" lane="BC_0"/>
        <vehicle id="f.11" speed="5.859559" pos="85.166603" lane="BC_0"/>
        <vehicle id="f.12" speed="3.332145" pos="70.825898" lane="BC_0"/>
        <vehicle id="f.13" speed="3.678637" pos="59.216439" lane="BC_0"/>
        <vehicle id="f.14" speed="12.023754" pos="284.771605" lane="AB_0"/>
        <vehicle id="f.15" speed="12.592208" pos="196.643709" lane="AB_0"/>
        <vehicle id="f.16" speed="12.071344" pos="136.955230" lane="AB_0"/>
        <vehicle id="f.17" speed="12.334613" pos="82.055185" lane="AB_0"/>
        <vehicle id="f.18" speed="7.480847" pos="22.392356" lane="AB_0"/>
        <vehicle id="f.2" speed="12.369762" pos="126.476216" lane="CD_0"/>
        <vehicle id="f.3" speed="13.424932" pos="104.861644" lane="CD_0"/>
        <vehicle id="f.4" speed="10.515522" pos="82.007430" lane="CD_0"/>
        <vehicle id="f.5" speed="10.417146" pos="52.701498" lane="CD_0"/>
        <vehicle id="f.6" speed="10.271321" pos="32.403384" lane="CD_0"/>
        <vehicle id="f.7" speed="10.848070" pos="12.014897" lane="CD_0"/>
        <vehicle id="f.8" speed="10.357823" pos="141.427817" lane="BC_0"/>
        <vehicle id="f.9" speed="10.055086" pos="119.740087" lane="BC_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="f.1" speed="11.933852" pos="158.460164" lane="CD_0"/>
        <vehicle id="f.10" speed="9.995621" pos="110.993808" lane="BC_0"/>
        <vehicle id="f.11" speed="7.662916" pos="92.829519" lane="BC_0"/>
        <vehicle id="f.12" speed="5.177315" pos="76.003214" lane="BC_0"/>
        <vehicle id="f.13" speed="2.864480" pos="62.080920" lane="BC_0"/>
        <vehicle id="f.14" speed="9.210951" pos="293.982556" lane="AB_0"/>
        <vehicle id="f.15" speed="12.003680" pos="208.647389" lane="AB_0"/>
        <vehicle id="f.16" speed="11.716893" pos="148.672123" lane="AB_0"/>
        <vehicle id="f.17" speed="12.725894" pos="94.781079" lane="AB_0"/>
        <vehicle id="f.18" speed="9.518665" pos="31.911021" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.2" speed="11.950554" pos="138.426770" lane="CD_0"/>
        <vehicle id="f.3" speed="12.219705" pos="117.081350" lane="CD_0"/>
        <vehicle id="f.4" speed="12.050051" pos="94.057481" lane="CD_0"/>
        <vehicle id="f.5" speed="10.901921" pos="63.603419" lane="CD_0"/>
        <vehicle id="f.6" speed="10.103747" pos="42.507131" lane="CD_0"/>
        <vehicle id="f.7" speed="10.284186" pos="22.299083" lane="CD_0"/>
        <vehicle id="f.8" speed="10.622773" pos="2.050590" lane="CD_0"/>
        <vehicle id="f.9" speed="10.947581" pos="130.687668" lane="BC_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="f.1" speed="11.880629" pos="170.340793" lane="CD_0"/>
        <vehicle id="f.10" speed="10.194728" pos="121.188536" lane="BC_0"/>
        <vehicle id="f.11" speed="9.252945" pos="102.082463" lane="BC_0"/>
        <vehicle id="f.12" speed="6.585238" pos="82.588451" lane="BC_0"/>
        <vehicle id="f.13" speed="4.623792" pos="66.704712" lane="BC_0"/>
        <vehicle id="f.14" speed="4.710951" pos="298.693507" lane="AB_0"/>
        <vehicle id="f.15" speed="11.641020" pos="220.288409" lane="AB_0"/>
        <vehicle id="f.16" speed="11.173884" pos="159.846007" lane="AB_0"/>
        <vehicle id="f.17" speed="12.797950" pos="107.579029" lane="AB_0"/>
        <vehicle id="f.18" speed="11.231553" pos="43.142574" lane="AB_0"/>
        <vehicle id="f.19" speed="2.528148" pos="7.628148" lane="AB_0"/>
        <vehicle id="f.2" speed="10.845703" pos="149.272473" lane="CD_0"/>
        <vehicle id="f.3" speed="12.100822" pos="129.182171" lane="CD_0"/>
        <vehicle id="f.4" speed="12.666756" pos="106.724237" lane="CD_0"/>
        <vehicle id="f.5" speed="11.427667" pos="75.031086" lane="CD_0"/>
        <vehicle id="f.6" speed="11.350668" pos="53.857799" lane="CD_0"/>
        <vehicle id="f.7" speed="10.085863" pos="32.384946" lane="CD_0"/>
        <vehicle id="f.8" speed="10.504620" pos="12.555210" lane="CD_0"/>
        <vehicle id="f.9" speed="10.793537" pos="141.481205" lane="BC_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="f.1" speed="12.447655" pos="182.788447" lane="CD_0"/>
        <vehicle id="f.10" speed="10.346549" pos="131.535085" lane="BC_0"/>
        <vehicle id="f.11" speed="10.239937" pos="112.322401" lane="BC_0"/>
        <vehicle id="f.12" speed="8.039732" pos="90.628184" lane="BC_0"/>
        <vehicle id="f.13" speed="6.999295" pos="73.704007" lane="BC_0"/>
        <vehicle id="f.14" speed="0.268325" pos="298.961832" lane="AB_0"/>
        <vehicle id="f.15" speed="11.723117" pos="232.011526" lane="AB_0"/>
        <vehicle id="f.16" speed="11.415896" pos="171.261904" lane="AB_0"/>
        <vehicle id="f.17" speed="12.456996" pos="120.036025" lane="AB_0"/>
        <vehicle id="f.18" speed="11.951425" pos="55.093999" lane="AB_0"/>
        <vehicle id="f.19" speed="4.281643" pos="11.909791" lane="AB_0"/>
        <vehicle id="f.2" speed="11.336984" pos="160.609456" lane="CD_0"/>
        <vehicle id="f.3" speed="11.192332" pos="140.374504" lane="CD_0"/>
        <vehicle id="f.4" speed="12.310814" pos="119.035050" lane="CD_0"/>
        <vehicle id="f.5" speed="10.660201" pos="85.691287" lane="CD_0"/>
        <vehicle id="f.6" speed="11.863392" pos="65.721191" lane="CD_0"/>
        <vehicle id="f.7" speed="11.976073" pos="44.361019" lane="CD_0"/>
        <vehicle id="f.8" speed="9.970383" pos="22.525593" lane="CD_0"/>
        <vehicle id="f.9" speed="10.914366" pos="2.395571" lane="CD_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="f.1" speed="12.021884" pos="194.810331" lane="CD_0"/>
        <vehicle id="f.10" speed="11.416582" pos="142.951668" lane="BC_0"/>
        <vehicle id="f.11" speed="9.657466" pos="121.979867" lane="BC_0"/>
        <vehicle id="f.12" speed="10.239077" pos="100.867261" lane="BC_0"/>
        <vehicle id="f.13" speed="8.416272" pos="82.120278" lane="BC_0"/>
        <vehicle id="f.14" speed="0.021794" pos="298.983626" lane="AB_0"/>
        <vehicle id="f.15" speed="12.468226" pos="244.479752" lane="AB_0"/>
        <vehicle id="f.16" speed="11.710848" pos="182.972752" lane="AB_0"/>
        <vehicle id="f.17" speed="11.803430" pos="131.839455" lane="AB_0"/>
        <vehicle id="f.18" speed="11.867420" pos="66.961419" lane="AB_0"/>
        <vehicle id="f.19" speed="6.598526" pos="18.508317" lane="AB_0"/>
        <vehicle id="f.2" speed="12.026584" pos="172.636040" lane="CD_0"/>
        <vehicle id="f.3" speed="10.670367" pos="151.044871" lane="CD_0"/>
        <vehicle id="f.4" speed="11.380705" pos="130.415756" lane="CD_0"/>
        <vehicle id="f.5" speed="10.318386" pos="96.009673" lane="CD_0"/>
        <vehicle id="f.6" speed="9.997995" pos="75.719186" lane="CD_0"/>
        <vehicle id="f.7" speed="11.121244" pos="55.482263" lane="CD_0"/>
        <vehicle id="f.8" speed="11.456905" pos="33.982498" lane="CD_0"/>
        <vehicle id="f.9" speed="10.442774" pos="12.838345" lane="CD_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="f.10" speed="11.054195" pos="4.005862" lane="CD_0"/>
        <vehicle id="f.11" speed="11.402953" pos="133.382820" lane="BC_0"/>
        <vehicle id="f.12" speed="10.400646" pos="111.267907" lane="BC_0"/>
        <vehicle id="f.13" speed="10.145648" pos="92.265926" lane="BC_0"/>
        <vehicle id="f.14" speed="0.009423" pos="298.993049" lane="AB_0"/>
        <vehicle id="f.15" speed="12.339379" pos="256.819130" lane="AB_0"/>
        <vehicle id="f.16" speed="12.022351" pos="194.995103" lane="AB_0"/>
        <vehicle id="f.17" speed="12.016229" pos="143.855684" lane="AB_0"/>
        <vehicle id="f.18" speed="12.055673" pos="79.017092" lane="AB_0"/>
        <vehicle id="f.19" speed="8.416652" pos="26.924968" lane="AB_0"/>
        <vehicle id="f.2" speed="12.402581" pos="185.038621" lane="CD_0"/>
        <vehicle id="f.3" speed="12.043686" pos="163.088557" lane="CD_0"/>
        <vehicle id="f.4" speed="10.215709" pos="140.631464" lane="CD_0"/>
        <vehicle id="f.5" speed="11.460188" pos="107.469861" lane="CD_0"/>
        <vehicle id="f.6" speed="10.142898" pos="85.862084" lane="CD_0"/>
        <vehicle id="f.7" speed="10.049157" pos="65.531420" lane="CD_0"/>
        <vehicle id="f.8" speed="11.306238" pos="45.288736" lane="CD_0"/>
        <vehicle id="f.9" speed="10.811648" pos="23.649993" lane="CD_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="f.10" speed="10.296066" pos="14.301928" lane="CD_0"/>
        <vehicle id="f.11" speed="11.494924" pos="144.877744" lane="BC_0"/>
        <vehicle id="f.12" speed="11.278647" pos="122.546554" lane="BC_0"/>
        <vehicle id="f.13" speed="9.525317" pos="101.791243" lane="BC_0"/>
        <vehicle id="f.14" speed="0.003337" pos="298.996386" lane="AB_0"/>
        <vehicle id="f.15" speed="11.668606" pos="268.487737" lane="AB_0"/>
        <vehicle id="f.16" speed="11.915733" pos="206.910836" lane="AB_0"/>
        <vehicle id="f.17" speed="12.130967" pos="155.986650" lane="AB_0"/>
        <vehicle id="f.18" speed="12.523356" pos="91.540447" lane="AB_0"/>
        <vehicle id="f.19" speed="10.802166" pos="37.727135" lane="AB_0"/>
        <vehicle id="f.2" speed="13.924663" pos="198.963285" lane="CD_0"/>
        <vehicle id="f.20" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.3" speed="12.738676" pos="175.827233" lane="CD_0"/>
        <vehicle id="f.4" speed="12.716396" pos="153.347860" lane="CD_0"/>
        <vehicle id="f.5" speed="11.126967" pos="118.596828" lane="CD_0"/>
        <vehicle id="f.6" speed="11.919327" pos="97.781411" lane="CD_0"/>
        <vehicle id="f.7" speed="10.892213" pos="76.423633" lane="CD_0"/>
        <vehicle id="f.8" speed="10.762023" pos="56.050758" lane="CD_0"/>
        <vehicle id="f.9" speed="11.749656" pos="35.399650" lane="CD_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="f.10" speed="11.490404" pos="25.792332" lane="CD_0"/>
        <vehicle id="f.11" speed="10.062437" pos="4.940181" lane="CD_0"/>
        <vehicle id="f.12" speed="12.508373" pos="135.054927" lane="BC_0"/>
        <vehicle id="f.13" speed="11.052781" pos="112.844024" lane="BC_0"/>
        <vehicle id="f.14" speed="0.001336" pos="298.997721" lane="AB_0"/>
        <vehicle id="f.15" speed="11.482466" pos="279.970203" lane="AB_0"/>
        <vehicle id="f.16" speed="11.729409" pos="218.640245" lane="AB_0"/>
        <vehicle id="f.17" speed="12.645010" pos="168.631661" lane="AB_0"/>
        <vehicle id="f.18" speed="12.107807" pos="103.648254" lane="AB_0"/>
        <vehicle id="f.19" speed="12.464007" pos="50.191142" lane="AB_0"/>
        <vehicle id="f.20" speed="2.428284" pos="7.528284" lane="AB_0"/>
        <vehicle id="f.3" speed="14.115379" pos="189.942612" lane="CD_0"/>
        <vehicle id="f.4" speed="12.541389" pos="165.889249" lane="CD_0"/>
        <vehicle id="f.5" speed="11.460616" pos="130.057445" lane="CD_0"/>
        <vehicle id="f.6" speed="11.159208" pos="108.940620" lane="CD_0"/>
        <vehicle id="f.7" speed="12.155328" pos="88.578960" lane="CD_0"/>
        <vehicle id="f.8" speed="10.587946" pos="66.638704" lane="CD_0"/>
        <vehicle id="f.9" speed="11.551987" pos="46.951637" lane="CD_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="f.10" speed="12.066578" pos="37.858909" lane="CD_0"/>
        <vehicle id="f.11" speed="11.809405" pos="16.749586" lane="CD_0"/>
        <vehicle id="f.12" speed="10.427068" pos="145.481995" lane="BC_0"/>
        <vehicle id="f.13" speed="12.969075" pos="125.813099" lane="BC_0"/>
        <vehicle id="f.14" speed="0.001232" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="6.982466" pos="286.952670" lane="AB_0"/>
        <vehicle id="f.16" speed="11.428961" pos="230.069205" lane="AB_0"/>
        <vehicle id="f.17" speed="12.628525" pos="181.260186" lane="AB_0"/>
        <vehicle id="f.18" speed="11.928804" pos="115.577058" lane="AB_0"/>
        <vehicle id="f.19" speed="14.367922" pos="64.559063" lane="AB_0"/>
        <vehicle id="f.20" speed="4.819369" pos="12.347653" lane="AB_0"/>
        <vehicle id="f.4" speed="13.667260" pos="179.556509" lane="CD_0"/>
        <vehicle id="f.5" speed="10.618432" pos="140.675877" lane="CD_0"/>
        <vehicle id="f.6" speed="11.828102" pos="120.768721" lane="CD_0"/>
        <vehicle id="f.7" speed="11.309931" pos="99.888891" lane="CD_0"/>
        <vehicle id="f.8" speed="11.736387" pos="78.375092" lane="CD_0"/>
        <vehicle id="f.9" speed="10.374029" pos="57.325666" lane="CD_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="f.10" speed="10.029984" pos="47.888893" lane="CD_0"/>
        <vehicle id="f.11" speed="12.563456" pos="29.313042" lane="CD_0"/>
        <vehicle id="f.12" speed="11.848467" pos="7.330463" lane="CD_0"/>
        <vehicle id="f.13" speed="10.204081" pos="136.017180" lane="BC_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="4.193725" pos="291.146395" lane="AB_0"/>
        <vehicle id="f.16" speed="11.681515" pos="241.750720" lane="AB_0"/>
        <vehicle id="f.17" speed="13.024897" pos="194.285083" lane="AB_0"/>
        <vehicle id="f.18" speed="11.724000" pos="127.301058" lane="AB_0"/>
        <vehicle id="f.19" speed="15.553337" pos="80.112400" lane="AB_0"/>
        <vehicle id="f.20" speed="6.723371" pos="19.071024" lane="AB_0"/>
        <vehicle id="f.4" speed="13.064251" pos="192.620760" lane="CD_0"/>
        <vehicle id="f.5" speed="10.467826" pos="151.143703" lane="CD_0"/>
        <vehicle id="f.6" speed="10.519645" pos="131.288367" lane="CD_0"/>
        <vehicle id="f.7" speed="12.238898" pos="112.127789" lane="CD_0"/>
        <vehicle id="f.8" speed="12.096441" pos="90.471533" lane="CD_0"/>
        <vehicle id="f.9" speed="10.964860" pos="68.290526" lane="CD_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="f.10" speed="11.398593" pos="59.287487" lane="CD_0"/>
        <vehicle id="f.11" speed="9.250236" pos="38.563278" lane="CD_0"/>
        <vehicle id="f.12" speed="12.954773" pos="20.285236" lane="CD_0"/>
        <vehicle id="f.13" speed="11.934833" pos="147.952013" lane="BC_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.340994" pos="291.487389" lane="AB_0"/>
        <vehicle id="f.16" speed="11.103601" pos="252.854321" lane="AB_0"/>
        <vehicle id="f.17" speed="11.952963" pos="206.238045" lane="AB_0"/>
        <vehicle id="f.18" speed="11.787880" pos="139.088939" lane="AB_0"/>
        <vehicle id="f.19" speed="15.555206" pos="95.667606" lane="AB_0"/>
        <vehicle id="f.20" speed="8.210464" pos="27.281488" lane="AB_0"/>
        <vehicle id="f.5" speed="10.876386" pos="162.020089" lane="CD_0"/>
        <vehicle id="f.6" speed="10.618715" pos="141.907082" lane="CD_0"/>
        <vehicle id="f.7" speed="10.874324" pos="123.002113" lane="CD_0"/>
        <vehicle id="f.8" speed="12.742646" pos="103.214180" lane="CD_0"/>
        <vehicle id="f.9" speed="11.682365" pos="79.972891" lane="CD_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="f.10" speed="11.715321" pos="71.002808" lane="CD_0"/>
        <vehicle id="f.11" speed="11.016571" pos="49.579849" lane="CD_0"/>
        <vehicle id="f.12" speed="8.983477" pos="29.268713" lane="CD_0"/>
        <vehicle id="f.13" speed="13.083624" pos="11.035637" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.009850" pos="291.497238" lane="AB_0"/>
        <vehicle id="f.16" speed="11.193954" pos="264.048275" lane="AB_0"/>
        <vehicle id="f.17" speed="12.547002" pos="218.785047" lane="AB_0"/>
        <vehicle id="f.18" speed="11.965604" pos="151.054543" lane="AB_0"/>
        <vehicle id="f.19" speed="15.638619" pos="111.306225" lane="AB_0"/>
        <vehicle id="f.20" speed="10.711991" pos="37.993480" lane="AB_0"/>
        <vehicle id="f.21" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.5" speed="11.392027" pos="173.412116" lane="CD_0"/>
        <vehicle id="f.6" speed="11.371096" pos="153.278178" lane="CD_0"/>
        <vehicle id="f.7" speed="10.769760" pos="133.771873" lane="CD_0"/>
        <vehicle id="f.8" speed="10.745612" pos="113.959792" lane="CD_0"/>
        <vehicle id="f.9" speed="11.875257" pos="91.848149" lane="CD_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="f.10" speed="11.341368" pos="82.344176" lane="CD_0"/>
        <vehicle id="f.11" speed="12.347413" pos="61.927262" lane="CD_0"/>
        <vehicle id="f.12" speed="11.287780" pos="40.556493" lane="CD_0"/>
        <vehicle id="f.13" speed="9.272603" pos="20.308240" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000652" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="10.386383" pos="274.434658" lane="AB_0"/>
        <vehicle id="f.17" speed="12.451645" pos="231.236692" lane="AB_0"/>
        <vehicle id="f.18" speed="12.686860" pos="163.741403" lane="AB_0"/>
        <vehicle id="f.19" speed="15.998177" pos="127.304402" lane="AB_0"/>
        <vehicle id="f.20" speed="12.351147" pos="50.344627" lane="AB_0"/>
        <vehicle id="f.21" speed="2.320152" pos="7.420152" lane="AB_0"/>
        <vehicle id="f.5" speed="11.029426" pos="184.441542" lane="CD_0"/>
        <vehicle id="f.6" speed="10.877320" pos="164.155498" lane="CD_0"/>
        <vehicle id="f.7" speed="11.210435" pos="144.982308" lane="CD_0"/>
        <vehicle id="f.8" speed="10.828433" pos="124.788225" lane="CD_0"/>
        <vehicle id="f.9" speed="10.954638" pos="102.802787" lane="CD_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="f.10" speed="10.729398" pos="93.073574" lane="CD_0"/>
        <vehicle id="f.11" speed="11.012332" pos="72.939594" lane="CD_0"/>
        <vehicle id="f.12" speed="12.571538" pos="53.128031" lane="CD_0"/>
        <vehicle id="f.13" speed="11.391257" pos="31.699497" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="6.367759" pos="280.802417" lane="AB_0"/>
        <vehicle id="f.17" speed="12.917903" pos="244.154596" lane="AB_0"/>
        <vehicle id="f.18" speed="11.980474" pos="175.721876" lane="AB_0"/>
        <vehicle id="f.19" speed="14.822016" pos="142.126418" lane="AB_0"/>
        <vehicle id="f.20" speed="12.908416" pos="63.253043" lane="AB_0"/>
        <vehicle id="f.21" speed="4.203387" pos="11.623539" lane="AB_0"/>
        <vehicle id="f.5" speed="10.326804" pos="194.768346" lane="CD_0"/>
        <vehicle id="f.6" speed="11.272232" pos="175.427730" lane="CD_0"/>
        <vehicle id="f.7" speed="10.923564" pos="155.905872" lane="CD_0"/>
        <vehicle id="f.8" speed="10.869314" pos="135.657538" lane="CD_0"/>
        <vehicle id="f.9" speed="11.645347" pos="114.448134" lane="CD_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="f.10" speed="12.050841" pos="105.124415" lane="CD_0"/>
        <vehicle id="f.11" speed="10.087143" pos="83.026737" lane="CD_0"/>
        <vehicle id="f.12" speed="10.310448" pos="63.438479" lane="CD_0"/>
        <vehicle id="f.13" speed="11.995781" pos="43.695278" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="2.896429" pos="283.698846" lane="AB_0"/>
        <vehicle id="f.17" speed="12.734286" pos="256.888882" lane="AB_0"/>
        <vehicle id="f.18" speed="12.274939" pos="187.996815" lane="AB_0"/>
        <vehicle id="f.19" speed="15.378668" pos="157.505086" lane="AB_0"/>
        <vehicle id="f.20" speed="13.498001" pos="76.751044" lane="AB_0"/>
        <vehicle id="f.21" speed="5.823682" pos="17.447221" lane="AB_0"/>
        <vehicle id="f.6" speed="9.676775" pos="185.104505" lane="CD_0"/>
        <vehicle id="f.7" speed="10.753945" pos="166.659817" lane="CD_0"/>
        <vehicle id="f.8" speed="11.170191" pos="146.827730" lane="CD_0"/>
        <vehicle id="f.9" speed="10.734929" pos="125.183063" lane="CD_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="f.10" speed="10.906959" pos="116.031374" lane="CD_0"/>
        <vehicle id="f.11" speed="11.893416" pos="94.920153" lane="CD_0"/>
        <vehicle id="f.12" speed="10.592913" pos="74.031393" lane="CD_0"/>
        <vehicle id="f.13" speed="10.131544" pos="53.826821" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.235528" pos="283.934374" lane="AB_0"/>
        <vehicle id="f.17" speed="9.651452" pos="266.540333" lane="AB_0"/>
        <vehicle id="f.18" speed="12.798595" pos="200.795411" lane="AB_0"/>
        <vehicle id="f.19" speed="15.200453" pos="172.705539" lane="AB_0"/>
        <vehicle id="f.20" speed="13.132755" pos="89.883799" lane="AB_0"/>
        <vehicle id="f.21" speed="7.801027" pos="25.248247" lane="AB_0"/>
        <vehicle id="f.6" speed="11.227754" pos="196.332259" lane="CD_0"/>
        <vehicle id="f.7" speed="9.922424" pos="176.582241" lane="CD_0"/>
        <vehicle id="f.8" speed="10.637358" pos="157.465088" lane="CD_0"/>
        <vehicle id="f.9" speed="11.522621" pos="136.705684" lane="CD_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="f.10" speed="11.832866" pos="127.864240" lane="CD_0"/>
        <vehicle id="f.11" speed="11.624030" pos="106.544183" lane="CD_0"/>
        <vehicle id="f.12" speed="11.874901" pos="85.906293" lane="CD_0"/>
        <vehicle id="f.13" speed="10.552167" pos="64.378988" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.051314" pos="283.985688" lane="AB_0"/>
        <vehicle id="f.17" speed="6.973158" pos="273.513491" lane="AB_0"/>
        <vehicle id="f.18" speed="11.918800" pos="212.714211" lane="AB_0"/>
        <vehicle id="f.19" speed="14.338543" pos="187.044082" lane="AB_0"/>
        <vehicle id="f.20" speed="13.060858" pos="102.944656" lane="AB_0"/>
        <vehicle id="f.21" speed="10.292331" pos="35.540578" lane="AB_0"/>
        <vehicle id="f.22" speed="0.000000" pos="5.100000" lane="AB_0"/>
        <vehicle id="f.7" speed="11.154800" pos="187.737041" lane="CD_0"/>
        <vehicle id="f.8" speed="9.307602" pos="166.772690" lane="CD_0"/>
        <vehicle id="f.9" speed="10.444020" pos="147.149704" lane="CD_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="f.10" speed="10.438304" pos="138.302544" lane="CD_0"/>
        <vehicle id="f.11" speed="11.869133" pos="118.413316" lane="CD_0"/>
        <vehicle id="f.12" speed="10.904120" pos="96.810414" lane="CD_0"/>
        <vehicle id="f.13" speed="12.335433" pos="76.714422" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.006491" pos="283.992179" lane="AB_0"/>
        <vehicle id="f.17" speed="2.473158" pos="275.986649" lane="AB_0"/>
        <vehicle id="f.18" speed="12.384407" pos="225.098618" lane="AB_0"/>
        <vehicle id="f.19" speed="12.653309" pos="199.697390" lane="AB_0"/>
        <vehicle id="f.20" speed="14.055147" pos="116.999803" lane="AB_0"/>
        <vehicle id="f.21" speed="12.310635" pos="47.851213" lane="AB_0"/>
        <vehicle id="f.22" speed="1.593039" pos="6.693039" lane="AB_0"/>
        <vehicle id="f.7" speed="11.311199" pos="199.048240" lane="CD_0"/>
        <vehicle id="f.8" speed="11.015578" pos="177.788268" lane="CD_0"/>
        <vehicle id="f.9" speed="9.561682" pos="156.711386" lane="CD_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="f.10" speed="8.945041" pos="147.247585" lane="CD_0"/>
        <vehicle id="f.11" speed="10.842223" pos="129.255539" lane="CD_0"/>
        <vehicle id="f.12" speed="12.348666" pos="109.159080" lane="CD_0"/>
        <vehicle id="f.13" speed="10.585303" pos="87.299725" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.002506" pos="283.994685" lane="AB_0"/>
        <vehicle id="f.17" speed="0.461454" pos="276.448103" lane="AB_0"/>
        <vehicle id="f.18" speed="12.902046" pos="238.000663" lane="AB_0"/>
        <vehicle id="f.19" speed="12.974963" pos="212.672353" lane="AB_0"/>
        <vehicle id="f.20" speed="12.883795" pos="129.883598" lane="AB_0"/>
        <vehicle id="f.21" speed="13.414820" pos="61.266033" lane="AB_0"/>
        <vehicle id="f.22" speed="3.736219" pos="10.429258" lane="AB_0"/>
        <vehicle id="f.8" speed="11.238465" pos="189.026733" lane="CD_0"/>
        <vehicle id="f.9" speed="11.502895" pos="168.214281" lane="CD_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="f.10" speed="10.811343" pos="158.058928" lane="CD_0"/>
        <vehicle id="f.11" speed="8.524419" pos="137.779958" lane="CD_0"/>
        <vehicle id="f.12" speed="10.551567" pos="119.710647" lane="CD_0"/>
        <vehicle id="f.13" speed="12.258378" pos="99.558103" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.001754" pos="283.996440" lane="AB_0"/>
        <vehicle id="f.17" speed="0.035771" pos="276.483874" lane="AB_0"/>
        <vehicle id="f.18" speed="12.780006" pos="250.780670" lane="AB_0"/>
        <vehicle id="f.19" speed="13.500308" pos="226.172661" lane="AB_0"/>
        <vehicle id="f.20" speed="14.129066" pos="144.012664" lane="AB_0"/>
        <vehicle id="f.21" speed="12.831998" pos="74.098031" lane="AB_0"/>
        <vehicle id="f.22" speed="5.326097" pos="15.755354" lane="AB_0"/>
        <vehicle id="f.9" speed="11.051379" pos="179.265660" lane="CD_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="f.10" speed="10.930276" pos="168.989204" lane="CD_0"/>
        <vehicle id="f.11" speed="11.114600" pos="148.894558" lane="CD_0"/>
        <vehicle id="f.12" speed="8.141196" pos="127.851844" lane="CD_0"/>
        <vehicle id="f.13" speed="10.952105" pos="110.510208" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000300" pos="283.996739" lane="AB_0"/>
        <vehicle id="f.17" speed="0.008759" pos="276.492633" lane="AB_0"/>
        <vehicle id="f.18" speed="10.012068" pos="260.792737" lane="AB_0"/>
        <vehicle id="f.19" speed="13.974927" pos="240.147587" lane="AB_0"/>
        <vehicle id="f.20" speed="13.822398" pos="157.835062" lane="AB_0"/>
        <vehicle id="f.21" speed="13.882659" pos="87.980690" lane="AB_0"/>
        <vehicle id="f.22" speed="7.562741" pos="23.318096" lane="AB_0"/>
        <vehicle id="f.9" speed="11.593219" pos="190.858879" lane="CD_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="f.10" speed="11.966049" pos="180.955253" lane="CD_0"/>
        <vehicle id="f.11" speed="11.058293" pos="159.952852" lane="CD_0"/>
        <vehicle id="f.12" speed="9.975888" pos="137.827731" lane="CD_0"/>
        <vehicle id="f.13" speed="7.944676" pos="118.454884" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000102" pos="283.996841" lane="AB_0"/>
        <vehicle id="f.17" speed="0.002821" pos="276.495453" lane="AB_0"/>
        <vehicle id="f.18" speed="5.512068" pos="266.304805" lane="AB_0"/>
        <vehicle id="f.19" speed="9.984538" pos="250.132125" lane="AB_0"/>
        <vehicle id="f.20" speed="13.013643" pos="170.848704" lane="AB_0"/>
        <vehicle id="f.21" speed="13.527792" pos="101.508483" lane="AB_0"/>
        <vehicle id="f.22" speed="9.495624" pos="32.813720" lane="AB_0"/>
        <vehicle id="f.23" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="f.10" speed="14.063456" pos="195.018709" lane="CD_0"/>
        <vehicle id="f.11" speed="12.283448" pos="172.236299" lane="CD_0"/>
        <vehicle id="f.12" speed="12.002373" pos="149.830104" lane="CD_0"/>
        <vehicle id="f.13" speed="9.270902" pos="127.725786" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000000" pos="283.996841" lane="AB_0"/>
        <vehicle id="f.17" speed="0.000208" pos="276.495662" lane="AB_0"/>
        <vehicle id="f.18" speed="2.608525" pos="268.913330" lane="AB_0"/>
        <vehicle id="f.19" speed="6.021133" pos="256.153258" lane="AB_0"/>
        <vehicle id="f.20" speed="13.956406" pos="184.805111" lane="AB_0"/>
        <vehicle id="f.21" speed="13.476496" pos="114.984979" lane="AB_0"/>
        <vehicle id="f.22" speed="11.123000" pos="43.936720" lane="AB_0"/>
        <vehicle id="f.23" speed="1.687407" pos="6.787407" lane="AB_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="f.11" speed="13.612511" pos="185.848810" lane="CD_0"/>
        <vehicle id="f.12" speed="11.886385" pos="161.716489" lane="CD_0"/>
        <vehicle id="f.13" speed="11.476121" pos="139.201908" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000000" pos="283.996841" lane="AB_0"/>
        <vehicle id="f.17" speed="0.000133" pos="276.495795" lane="AB_0"/>
        <vehicle id="f.18" speed="0.063652" pos="268.976982" lane="AB_0"/>
        <vehicle id="f.19" speed="3.844965" pos="259.998222" lane="AB_0"/>
        <vehicle id="f.20" speed="13.750390" pos="198.555501" lane="AB_0"/>
        <vehicle id="f.21" speed="12.868482" pos="127.853462" lane="AB_0"/>
        <vehicle id="f.22" speed="12.512626" pos="56.449345" lane="AB_0"/>
        <vehicle id="f.23" speed="3.904881" pos="10.692288" lane="AB_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="f.11" speed="13.782626" pos="199.631436" lane="CD_0"/>
        <vehicle id="f.12" speed="14.037300" pos="175.753789" lane="CD_0"/>
        <vehicle id="f.13" speed="12.797573" pos="151.999481" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000000" pos="283.996841" lane="AB_0"/>
        <vehicle id="f.17" speed="0.000000" pos="276.495795" lane="AB_0"/>
        <vehicle id="f.18" speed="0.016207" pos="268.993189" lane="AB_0"/>
        <vehicle id="f.19" speed="1.355913" pos="261.354135" lane="AB_0"/>
        <vehicle id="f.20" speed="13.383945" pos="211.939446" lane="AB_0"/>
        <vehicle id="f.21" speed="13.572607" pos="141.426069" lane="AB_0"/>
        <vehicle id="f.22" speed="12.943658" pos="69.393003" lane="AB_0"/>
        <vehicle id="f.23" speed="5.444390" pos="16.136678" lane="AB_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="f.12" speed="13.538821" pos="189.292610" lane="CD_0"/>
        <vehicle id="f.13" speed="14.042021" pos="166.041502" lane="CD_0"/>
        <vehicle id="f.14" speed="0.000000" pos="298.998953" lane="AB_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000000" pos="283.996841" lane="AB_0"/>
        <vehicle id="f.17" speed="0.000000" pos="276.495795" lane="AB_0"/>
        <vehicle id="f.18" speed="0.000988" pos="268.994177" lane="AB_0"/>
        <vehicle id="f.19" speed="0.102622" pos="261.456757" lane="AB_0"/>
        <vehicle id="f.20" speed="13.170907" pos="225.110352" lane="AB_0"/>
        <vehicle id="f.21" speed="13.013116" pos="154.439185" lane="AB_0"/>
        <vehicle id="f.22" speed="12.292610" pos="81.685613" lane="AB_0"/>
        <vehicle id="f.23" speed="7.033673" pos="23.170351" lane="AB_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="f.13" speed="13.770832" pos="179.812334" lane="CD_0"/>
        <vehicle id="f.14" speed="2.594958" pos="1.593911" lane="BC_0"/>
        <vehicle id="f.15" speed="0.000000" pos="291.497890" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000000" pos="283.996841" lane="AB_0"/>
        <vehicle id="f.17" speed="0.000000" pos="276.495795" lane="AB_0"/>
        <vehicle id="f.18" speed="0.000615" pos="268.994793" lane="AB_0"/>
        <vehicle id="f.19" speed="0.027857" pos="261.484614" lane="AB_0"/>
        <vehicle id="f.20" speed="13.075248" pos="238.185600" lane="AB_0"/>
        <vehicle id="f.21" speed="12.917876" pos="167.357062" lane="AB_0"/>
        <vehicle id="f.22" speed="12.956852" pos="94.642465" lane="AB_0"/>
        <vehicle id="f.23" speed="9.414860" pos="32.585212" lane="AB_0"/>
        <vehicle id="f.24" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="f.13" speed="14.906489" pos="194.718823" lane="CD_0"/>
        <vehicle id="f.14" speed="5.139932" pos="6.733843" lane="BC_0"/>
        <vehicle id="f.15" speed="1.971546" pos="293.469436" lane="AB_0"/>
        <vehicle id="f.16" speed="0.000000" pos="283.996841" lane="AB_0"/>
        <vehicle id="f.17" speed="0.000000" pos="276.495795" lane="AB_0"/>
        <vehicle id="f.18" speed="0.000000" pos="268.994793" lane="AB_0"/>
        <vehicle id="f.19" speed="0.008579" pos="261.493193" lane="AB_0"/>
        <vehicle id="f.20" speed="8.685139" pos="246.870740" lane="AB_0"/>
        <vehicle id="f.21" speed="13.732790" pos="181.089852" lane="AB_0"/>
        <vehicle id="f.22" speed="13.434769" pos="108.077234" lane="AB_0"/>
        <vehicle id="f.23" speed="10.751196" pos="43.336407" lane="AB_0"/>
        <vehicle id="f.24" speed="2.211388" pos="7.311388" lane="AB_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="f.14" speed="6.663345" pos="13.397189" lane="BC_0"/>
        <vehicle id="f.15" speed="3.796070" pos="297.265506" lane="AB_0"/>
        <vehicle id="f.16" speed="1.204200" pos="285.201041" lane="AB_0"/>
        <vehicle id="f.17" speed="0.000000" pos="276.495795" lane="AB_0"/>
        <vehicle id="f.18" speed="0.000000" pos="268.994793" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000569" pos="261.493762" lane="AB_0"/>
        <vehicle id="f.20" speed="5.145799" pos="252.016538" lane="AB_0"/>
        <vehicle id="f.21" speed="13.192896" pos="194.282749" lane="AB_0"/>
        <vehicle id="f.22" speed="12.622058" pos="120.699291" lane="AB_0"/>
        <vehicle id="f.23" speed="11.236359" pos="54.572766" lane="AB_0"/>
        <vehicle id="f.24" speed="4.210164" pos="11.521552" lane="AB_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="f.14" speed="8.654230" pos="22.051418" lane="BC_0"/>
        <vehicle id="f.15" speed="5.214371" pos="2.479878" lane="BC_0"/>
        <vehicle id="f.16" speed="3.799303" pos="289.000344" lane="AB_0"/>
        <vehicle id="f.17" speed="0.778177" pos="277.273972" lane="AB_0"/>
        <vehicle id="f.18" speed="0.000000" pos="268.994793" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="261.493762" lane="AB_0"/>
        <vehicle id="f.20" speed="1.425817" pos="253.442356" lane="AB_0"/>
        <vehicle id="f.21" speed="13.166648" pos="207.449396" lane="AB_0"/>
        <vehicle id="f.22" speed="12.731883" pos="133.431175" lane="AB_0"/>
        <vehicle id="f.23" speed="12.349909" pos="66.922675" lane="AB_0"/>
        <vehicle id="f.24" speed="6.558871" pos="18.080423" lane="AB_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="f.14" speed="10.313537" pos="32.364956" lane="BC_0"/>
        <vehicle id="f.15" speed="7.510939" pos="9.990817" lane="BC_0"/>
        <vehicle id="f.16" speed="4.691083" pos="293.691427" lane="AB_0"/>
        <vehicle id="f.17" speed="2.529116" pos="279.803088" lane="AB_0"/>
        <vehicle id="f.18" speed="0.614261" pos="269.609054" lane="AB_0"/>
        <vehicle id="f.19" speed="0.000000" pos="261.493762" lane="AB_0"/>
        <vehicle id="f.20" speed="0.363027" pos="253.805383" lane="AB_0"/>
        <vehicle id="f.21" speed="13.477350" pos="220.926746" lane="AB_0"/>
        <vehicle id="f.22" speed="12.716193" pos="146.147367" lane="AB_0"/>
        <vehicle id="f.23" speed="11.523004" pos="78.445679" lane="AB_0"/>
        <vehicle id="f.24" speed="8.195234" pos="26.275657" lane="AB_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="f.14" speed="12.425174" pos="44.790129" lane="BC_0"/>
        <vehicle id="f.15" speed="9.469146" pos="19.459963" lane="BC_0"/>
        <vehicle id="f.16" speed="6.743233" pos="0.434660" lane="BC_0"/>
        <vehicle id="f.17" speed="4.892597" pos="284.695684" lane="AB_0"/>
        <vehicle id="f.18" speed="1.940755" pos="271.549808" lane="AB_0"/>
        <vehicle id="f.19" speed="0.551933" pos="262.045694" lane="AB_0"/>
        <vehicle id="f.20" speed="0.132509" pos="253.937891" lane="AB_0"/>
        <vehicle id="f.21" speed="12.556940" pos="233.483686" lane="AB_0"/>
        <vehicle id="f.22" speed="12.991509" pos="159.138876" lane="AB_0"/>
        <vehicle id="f.23" speed="11.807958" pos="90.253638" lane="AB_0"/>
        <vehicle id="f.24" speed="10.416844" pos="36.692501" lane="AB_0"/>
        <vehicle id="f.25" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="f.14" speed="12.925110" pos="57.715239" lane="BC_0"/>
        <vehicle id="f.15" speed="11.468390" pos="30.928352" lane="BC_0"/>
        <vehicle id="f.16" speed="8.149746" pos="8.584406" lane="BC_0"/>
        <vehicle id="f.17" speed="6.708268" pos="291.403952" lane="AB_0"/>
        <vehicle id="f.18" speed="3.274769" pos="274.824577" lane="AB_0"/>
        <vehicle id="f.19" speed="1.606892" pos="263.652586" lane="AB_0"/>
        <vehicle id="f.20" speed="0.520659" pos="254.458550" lane="AB_0"/>
        <vehicle id="f.21" speed="8.235698" pos="241.719384" lane="AB_0"/>
        <vehicle id="f.22" speed="12.496329" pos="171.635205" lane="AB_0"/>
        <vehicle id="f.23" speed="11.624495" pos="101.878132" lane="AB_0"/>
        <vehicle id="f.24" speed="11.446048" pos="48.138549" lane="AB_0"/>
        <vehicle id="f.25" speed="2.239269" pos="7.339269" lane="AB_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="f.14" speed="12.990866" pos="70.706105" lane="BC_0"/>
        <vehicle id="f.15" speed="12.865653" pos="43.794006" lane="BC_0"/>
        <vehicle id="f.16" speed="10.149516" pos="18.733922" lane="BC_0"/>
        <vehicle id="f.17" speed="7.989298" pos="299.393250" lane="AB_0"/>
        <vehicle id="f.18" speed="4.638256" pos="279.462833" lane="AB_0"/>
        <vehicle id="f.19" speed="3.502681" pos="267.155267" lane="AB_0"/>
        <vehicle id="f.20" speed="1.318876" pos="255.777426" lane="AB_0"/>
        <vehicle id="f.21" speed="3.924094" pos="245.643478" lane="AB_0"/>
        <vehicle id="f.22" speed="12.807438" pos="184.442643" lane="AB_0"/>
        <vehicle id="f.23" speed="12.155484" pos="114.033616" lane="AB_0"/>
        <vehicle id="f.24" speed="10.627482" pos="58.766031" lane="AB_0"/>
        <vehicle id="f.25" speed="4.792094" pos="12.131363" lane="AB_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="f.14" speed="13.274798" pos="83.980903" lane="BC_0"/>
        <vehicle id="f.15" speed="12.769982" pos="56.563988" lane="BC_0"/>
        <vehicle id="f.16" speed="10.938214" pos="29.672136" lane="BC_0"/>
        <vehicle id="f.17" speed="9.320552" pos="8.713802" lane="BC_0"/>
        <vehicle id="f.18" speed="6.824473" pos="286.287306" lane="AB_0"/>
        <vehicle id="f.19" speed="3.531286" pos="270.686553" lane="AB_0"/>
        <vehicle id="f.20" speed="3.793162" pos="259.570588" lane="AB_0"/>
        <vehicle id="f.21" speed="2.141185" pos="247.784664" lane="AB_0"/>
        <vehicle id="f.22" speed="12.561693" pos="197.004336" lane="AB_0"/>
        <vehicle id="f.23" speed="11.564121" pos="125.597738" lane="AB_0"/>
        <vehicle id="f.24" speed="10.714814" pos="69.480845" lane="AB_0"/>
        <vehicle id="f.25" speed="7.222037" pos="19.353400" lane="AB_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="f.14" speed="13.313588" pos="97.294491" lane="BC_0"/>
        <vehicle id="f.15" speed="12.455118" pos="69.019107" lane="BC_0"/>
        <vehicle id="f.16" speed="11.262203" pos="40.934339" lane="BC_0"/>
        <vehicle id="f.17" speed="11.525528" pos="20.239330" lane="BC_0"/>
        <vehicle id="f.18" speed="8.790330" pos="295.077636" lane="AB_0"/>
        <vehicle id="f.19" speed="5.179746" pos="275.866299" lane="AB_0"/>
        <vehicle id="f.20" speed="3.064556" pos="262.635143" lane="AB_0"/>
        <vehicle id="f.21" speed="3.525153" pos="251.309816" lane="AB_0"/>
        <vehicle id="f.22" speed="13.384581" pos="210.388917" lane="AB_0"/>
        <vehicle id="f.23" speed="11.814397" pos="137.412134" lane="AB_0"/>
        <vehicle id="f.24" speed="10.421953" pos="79.902798" lane="AB_0"/>
        <vehicle id="f.25" speed="8.860058" pos="28.213458" lane="AB_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="f.14" speed="12.846115" pos="110.140606" lane="BC_0"/>
        <vehicle id="f.15" speed="11.613437" pos="80.632543" lane="BC_0"/>
        <vehicle id="f.16" speed="11.160428" pos="52.094767" lane="BC_0"/>
        <vehicle id="f.17" speed="11.170706" pos="31.410036" lane="BC_0"/>
        <vehicle id="f.18" speed="10.693203" pos="5.770839" lane="BC_0"/>
        <vehicle id="f.19" speed="6.926620" pos="282.792919" lane="AB_0"/>
        <vehicle id="f.20" speed="4.555664" pos="267.190807" lane="AB_0"/>
        <vehicle id="f.21" speed="3.304843" pos="254.614659" lane="AB_0"/>
        <vehicle id="f.22" speed="13.051550" pos="223.440467" lane="AB_0"/>
        <vehicle id="f.23" speed="11.709122" pos="149.121256" lane="AB_0"/>
        <vehicle id="f.24" speed="11.310600" pos="91.213398" lane="AB_0"/>
        <vehicle id="f.25" speed="10.323307" pos="38.536765" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="f.14" speed="13.721965" pos="123.862571" lane="BC_0"/>
        <vehicle id="f.15" speed="12.803464" pos="93.436007" lane="BC_0"/>
        <vehicle id="f.16" speed="11.521229" pos="63.615995" lane="BC_0"/>
        <vehicle id="f.17" speed="11.526167" pos="42.936203" lane="BC_0"/>
        <vehicle id="f.18" speed="11.741160" pos="17.511999" lane="BC_0"/>
        <vehicle id="f.19" speed="9.370562" pos="292.163481" lane="AB_0"/>
        <vehicle id="f.20" speed="6.658626" pos="273.849433" lane="AB_0"/>
        <vehicle id="f.21" speed="4.548078" pos="259.162737" lane="AB_0"/>
        <vehicle id="f.22" speed="11.832910" pos="235.273377" lane="AB_0"/>
        <vehicle id="f.23" speed="12.192426" pos="161.313682" lane="AB_0"/>
        <vehicle id="f.24" speed="11.406026" pos="102.619424" lane="AB_0"/>
        <vehicle id="f.25" speed="11.384353" pos="49.921117" lane="AB_0"/>
        <vehicle id="f.26" speed="1.916359" pos="7.016359" lane="AB_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="f.14" speed="12.364033" pos="136.226604" lane="BC_0"/>
        <vehicle id="f.15" speed="11.864595" pos="105.300602" lane="BC_0"/>
        <vehicle id="f.16" speed="11.016640" pos="74.632635" lane="BC_0"/>
        <vehicle id="f.17" speed="11.106753" pos="54.042956" lane="BC_0"/>
        <vehicle id="f.18" speed="12.170969" pos="29.682968" lane="BC_0"/>
        <vehicle id="f.19" speed="11.237818" pos="3.401299" lane="BC_0"/>
        <vehicle id="f.20" speed="7.981284" pos="281.830717" lane="AB_0"/>
        <vehicle id="f.21" speed="6.457967" pos="265.620704" lane="AB_0"/>
        <vehicle id="f.22" speed="9.538517" pos="244.811894" lane="AB_0"/>
        <vehicle id="f.23" speed="11.816454" pos="173.130136" lane="AB_0"/>
        <vehicle id="f.24" speed="10.419813" pos="113.039237" lane="AB_0"/>
        <vehicle id="f.25" speed="11.554720" pos="61.475837" lane="AB_0"/>
        <vehicle id="f.26" speed="4.147926" pos="11.164285" lane="AB_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="f.14" speed="7.864033" pos="144.090636" lane="BC_0"/>
        <vehicle id="f.15" speed="11.645544" pos="116.946146" lane="BC_0"/>
        <vehicle id="f.16" speed="11.908650" pos="86.541285" lane="BC_0"/>
        <vehicle id="f.17" speed="10.471938" pos="64.514894" lane="BC_0"/>
        <vehicle id="f.18" speed="12.332401" pos="42.015368" lane="BC_0"/>
        <vehicle id="f.19" speed="13.753846" pos="17.155146" lane="BC_0"/>
        <vehicle id="f.20" speed="10.204593" pos="292.035310" lane="AB_0"/>
        <vehicle id="f.21" speed="7.487905" pos="273.108609" lane="AB_0"/>
        <vehicle id="f.22" speed="9.519658" pos="254.331551" lane="AB_0"/>
        <vehicle id="f.23" speed="11.197796" pos="184.327933" lane="AB_0"/>
        <vehicle id="f.24" speed="10.282766" pos="123.322003" lane="AB_0"/>
        <vehicle id="f.25" speed="10.863329" pos="72.339166" lane="AB_0"/>
        <vehicle id="f.26" speed="6.736232" pos="17.900518" lane="AB_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="f.14" speed="4.578550" pos="148.669186" lane="BC_0"/>
        <vehicle id="f.15" speed="11.832864" pos="128.779010" lane="BC_0"/>
        <vehicle id="f.16" speed="11.810930" pos="98.352215" lane="BC_0"/>
        <vehicle id="f.17" speed="12.051755" pos="76.566649" lane="BC_0"/>
        <vehicle id="f.18" speed="10.927445" pos="52.942813" lane="BC_0"/>
        <vehicle id="f.19" speed="13.104616" pos="30.259761" lane="BC_0"/>
        <vehicle id="f.20" speed="12.513173" pos="4.548483" lane="BC_0"/>
        <vehicle id="f.21" speed="9.992902" pos="283.101512" lane="AB_0"/>
        <vehicle id="f.22" speed="9.147812" pos="263.479364" lane="AB_0"/>
        <vehicle id="f.23" speed="11.328977" pos="195.656910" lane="AB_0"/>
        <vehicle id="f.24" speed="11.315031" pos="134.637034" lane="AB_0"/>
        <vehicle id="f.25" speed="11.935824" pos="84.274990" lane="AB_0"/>
        <vehicle id="f.26" speed="8.919325" pos="26.819843" lane="AB_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="f.14" speed="0.178219" pos="148.847405" lane="BC_0"/>
        <vehicle id="f.15" speed="8.359383" pos="137.138393" lane="BC_0"/>
        <vehicle id="f.16" speed="11.784010" pos="110.136225" lane="BC_0"/>
        <vehicle id="f.17" speed="12.115623" pos="88.682271" lane="BC_0"/>
        <vehicle id="f.18" speed="12.102147" pos="65.044960" lane="BC_0"/>
        <vehicle id="f.19" speed="11.653327" pos="41.913089" lane="BC_0"/>
        <vehicle id="f.20" speed="13.172609" pos="17.721092" lane="BC_0"/>
        <vehicle id="f.21" speed="11.859169" pos="294.960681" lane="AB_0"/>
        <vehicle id="f.22" speed="10.679660" pos="274.159023" lane="AB_0"/>
        <vehicle id="f.23" speed="11.431628" pos="207.088538" lane="AB_0"/>
        <vehicle id="f.24" speed="10.374866" pos="145.011900" lane="AB_0"/>
        <vehicle id="f.25" speed="10.924588" pos="95.199578" lane="AB_0"/>
        <vehicle id="f.26" speed="11.006576" pos="37.826418" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="f.14" speed="0.085322" pos="148.932727" lane="BC_0"/>
        <vehicle id="f.15" speed="3.859383" pos="140.997776" lane="BC_0"/>
        <vehicle id="f.16" speed="12.100741" pos="122.236966" lane="BC_0"/>
        <vehicle id="f.17" speed="11.393029" pos="100.075300" lane="BC_0"/>
        <vehicle id="f.18" speed="11.969765" pos="77.014725" lane="BC_0"/>
        <vehicle id="f.19" speed="12.572080" pos="54.485169" lane="BC_0"/>
        <vehicle id="f.20" speed="12.482970" pos="30.204062" lane="BC_0"/>
        <vehicle id="f.21" speed="12.651152" pos="7.611832" lane="BC_0"/>
        <vehicle id="f.22" speed="11.638678" pos="285.797701" lane="AB_0"/>
        <vehicle id="f.23" speed="11.981133" pos="219.069671" lane="AB_0"/>
        <vehicle id="f.24" speed="10.970792" pos="155.982692" lane="AB_0"/>
        <vehicle id="f.25" speed="10.951472" pos="106.151050" lane="AB_0"/>
        <vehicle id="f.26" speed="11.699991" pos="49.526410" lane="AB_0"/>
        <vehicle id="f.27" speed="2.411763" pos="7.511763" lane="AB_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="f.14" speed="0.044764" pos="148.977491" lane="BC_0"/>
        <vehicle id="f.15" speed="0.413060" pos="141.410836" lane="BC_0"/>
        <vehicle id="f.16" speed="7.600741" pos="129.837706" lane="BC_0"/>
        <vehicle id="f.17" speed="12.398093" pos="112.473393" lane="BC_0"/>
        <vehicle id="f.18" speed="11.792739" pos="88.807464" lane="BC_0"/>
        <vehicle id="f.19" speed="12.489780" pos="66.974950" lane="BC_0"/>
        <vehicle id="f.20" speed="13.251957" pos="43.456019" lane="BC_0"/>
        <vehicle id="f.21" speed="12.672211" pos="20.284044" lane="BC_0"/>
        <vehicle id="f.22" speed="12.678352" pos="298.476054" lane="AB_0"/>
        <vehicle id="f.23" speed="11.310434" pos="230.380105" lane="AB_0"/>
        <vehicle id="f.24" speed="11.158065" pos="167.140756" lane="AB_0"/>
        <vehicle id="f.25" speed="11.032437" pos="117.183486" lane="AB_0"/>
        <vehicle id="f.26" speed="11.630210" pos="61.156620" lane="AB_0"/>
        <vehicle id="f.27" speed="4.121961" pos="11.633724" lane="AB_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="f.14" speed="0.021444" pos="148.998935" lane="BC_0"/>
        <vehicle id="f.15" speed="0.064963" pos="141.475799" lane="BC_0"/>
        <vehicle id="f.16" speed="3.655153" pos="133.492859" lane="BC_0"/>
        <vehicle id="f.17" speed="7.942195" pos="120.415589" lane="BC_0"/>
        <vehicle id="f.18" speed="11.916738" pos="100.724202" lane="BC_0"/>
        <vehicle id="f.19" speed="11.502936" pos="78.477886" lane="BC_0"/>
        <vehicle id="f.20" speed="12.875262" pos="56.331281" lane="BC_0"/>
        <vehicle id="f.21" speed="13.261619" pos="33.545663" lane="BC_0"/>
        <vehicle id="f.22" speed="12.956598" pos="11.432652" lane="BC_0"/>
        <vehicle id="f.23" speed="11.764951" pos="242.145056" lane="AB_0"/>
        <vehicle id="f.24" speed="10.514807" pos="177.655564" lane="AB_0"/>
        <vehicle id="f.25" speed="12.092760" pos="129.276247" lane="AB_0"/>
        <vehicle id="f.26" speed="11.465418" pos="72.622038" lane="AB_0"/>
        <vehicle id="f.27" speed="6.548536" pos="18.182260" lane="AB_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="f.14" speed="0.000000" pos="148.998935" lane="BC_0"/>
        <vehicle id="f.15" speed="0.012606" pos="141.488406" lane="BC_0"/>
        <vehicle id="f.16" speed="0.315166" pos="133.808025" lane="BC_0"/>
        <vehicle id="f.17" speed="4.433770" pos="124.849358" lane="BC_0"/>
        <vehicle id="f.18" speed="8.773682" pos="109.497884" lane="BC_0"/>
        <vehicle id="f.19" speed="12.686180" pos="91.164066" lane="BC_0"/>
        <vehicle id="f.20" speed="11.415974" pos="67.747255" lane="BC_0"/>
        <vehicle id="f.21" speed="13.237463" pos="46.783126" lane="BC_0"/>
        <vehicle id="f.22" speed="12.923750" pos="24.356402" lane="BC_0"/>
        <vehicle id="f.23" speed="11.533842" pos="253.678899" lane="AB_0"/>
        <vehicle id="f.24" speed="10.717618" pos="188.373182" lane="AB_0"/>
        <vehicle id="f.25" speed="11.648996" pos="140.925242" lane="AB_0"/>
        <vehicle id="f.26" speed="12.491594" pos="85.113632" lane="AB_0"/>
        <vehicle id="f.27" speed="8.487502" pos="26.669762" lane="AB_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="f.14" speed="2.458838" pos="1.457774" lane="CD_0"/>
        <vehicle id="f.15" speed="0.008808" pos="141.497214" lane="BC_0"/>
        <vehicle id="f.16" speed="0.134003" pos="133.942028" lane="BC_0"/>
        <vehicle id="f.17" speed="1.215784" pos="126.065142" lane="BC_0"/>
        <vehicle id="f.18" speed="5.268837" pos="114.766721" lane="BC_0"/>
        <vehicle id="f.19" speed="9.417813" pos="100.581879" lane="BC_0"/>
        <vehicle id="f.20" speed="12.467099" pos="80.214354" lane="BC_0"/>
        <vehicle id="f.21" speed="11.714485" pos="58.497611" lane="BC_0"/>
        <vehicle id="f.22" speed="13.139919" pos="37.496321" lane="BC_0"/>
        <vehicle id="f.23" speed="11.723635" pos="265.402534" lane="AB_0"/>
        <vehicle id="f.24" speed="10.917552" pos="199.290733" lane="AB_0"/>
        <vehicle id="f.25" speed="11.278006" pos="152.203248" lane="AB_0"/>
        <vehicle id="f.26" speed="11.723080" pos="96.836712" lane="AB_0"/>
        <vehicle id="f.27" speed="11.028570" pos="37.698332" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="f.14" speed="3.834329" pos="5.292102" lane="CD_0"/>
        <vehicle id="f.15" speed="1.326597" pos="142.823811" lane="BC_0"/>
        <vehicle id="f.16" speed="0.046700" pos="133.988729" lane="BC_0"/>
        <vehicle id="f.17" speed="0.346109" pos="126.411251" lane="BC_0"/>
        <vehicle id="f.18" speed="2.511785" pos="117.278506" lane="BC_0"/>
        <vehicle id="f.19" speed="5.939629" pos="106.521508" lane="BC_0"/>
        <vehicle id="f.20" speed="10.329203" pos="90.543557" lane="BC_0"/>
        <vehicle id="f.21" speed="12.635846" pos="71.133457" lane="BC_0"/>
        <vehicle id="f.22" speed="11.933618" pos="49.429939" lane="BC_0"/>
        <vehicle id="f.23" speed="11.738884" pos="277.141419" lane="AB_0"/>
        <vehicle id="f.24" speed="10.318398" pos="209.609132" lane="AB_0"/>
        <vehicle id="f.25" speed="11.967424" pos="164.170672" lane="AB_0"/>
        <vehicle id="f.26" speed="12.625931" pos="109.462643" lane="AB_0"/>
        <vehicle id="f.27" speed="12.006134" pos="49.704466" lane="AB_0"/>
        <vehicle id="f.28" speed="2.520304" pos="7.620304" lane="AB_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="f.14" speed="6.360026" pos="11.652129" lane="CD_0"/>
        <vehicle id="f.15" speed="3.403040" pos="146.226850" lane="BC_0"/>
        <vehicle id="f.16" speed="0.950421" pos="134.939150" lane="BC_0"/>
        <vehicle id="f.17" speed="0.075683" pos="126.486935" lane="BC_0"/>
        <vehicle id="f.18" speed="1.154174" pos="118.432681" lane="BC_0"/>
        <vehicle id="f.19" speed="2.272186" pos="108.793694" lane="BC_0"/>
        <vehicle id="f.20" speed="7.012575" pos="97.556132" lane="BC_0"/>
        <vehicle id="f.21" speed="10.009336" pos="81.142792" lane="BC_0"/>
        <vehicle id="f.22" speed="12.183360" pos="61.613299" lane="BC_0"/>
        <vehicle id="f.23" speed="11.441563" pos="288.582981" lane="AB_0"/>
        <vehicle id="f.24" speed="10.588327" pos="220.197459" lane="AB_0"/>
        <vehicle id="f.25" speed="11.036616" pos="175.207289" lane="AB_0"/>
        <vehicle id="f.26" speed="11.958327" pos="121.420970" lane="AB_0"/>
        <vehicle id="f.27" speed="13.121307" pos="62.825774" lane="AB_0"/>
        <vehicle id="f.28" speed="4.982934" pos="12.603238" lane="AB_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="f.14" speed="8.056632" pos="19.708760" lane="CD_0"/>
        <vehicle id="f.15" speed="5.152330" pos="1.379181" lane="CD_0"/>
        <vehicle id="f.16" speed="2.824434" pos="137.763584" lane="BC_0"/>
        <vehicle id="f.17" speed="0.807078" pos="127.294012" lane="BC_0"/>
        <vehicle id="f.18" speed="0.334651" pos="118.767332" lane="BC_0"/>
        <vehicle id="f.19" speed="1.183177" pos="109.976872" lane="BC_0"/>
        <vehicle id="f.20" speed="3.426395" pos="100.982527" lane="BC_0"/>
        <vehicle id="f.21" speed="7.266509" pos="88.409301" lane="BC_0"/>
        <vehicle id="f.22" speed="10.301495" pos="71.914794" lane="BC_0"/>
        <vehicle id="f.23" speed="11.157253" pos="299.740235" lane="AB_0"/>
        <vehicle id="f.24" speed="11.447067" pos="231.644525" lane="AB_0"/>
        <vehicle id="f.25" speed="12.107507" pos="187.314796" lane="AB_0"/>
        <vehicle id="f.26" speed="11.962514" pos="133.383484" lane="AB_0"/>
        <vehicle id="f.27" speed="11.960560" pos="74.786334" lane="AB_0"/>
        <vehicle id="f.28" speed="7.512247" pos="20.115485" lane="AB_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="f.14" speed="10.355010" pos="30.063770" lane="CD_0"/>
        <vehicle id="f.15" speed="7.596826" pos="8.976007" lane="CD_0"/>
        <vehicle id="f.16" speed="4.126801" pos="141.890385" lane="BC_0"/>
        <vehicle id="f.17" speed="2.533171" pos="129.827183" lane="BC_0"/>
        <vehicle id="f.18" speed="0.722096" pos="119.489428" lane="BC_0"/>
        <vehicle id="f.19" speed="0.949369" pos="110.926240" lane="BC_0"/>
        <vehicle id="f.20" speed="0.859015" pos="101.841542" lane="BC_0"/>
        <vehicle id="f.21" speed="4.135712" pos="92.545013" lane="BC_0"/>
        <vehicle id="f.22" speed="7.134845" pos="79.049639" lane="BC_0"/>
        <vehicle id="f.23" speed="11.390508" pos="11.130743" lane="BC_0"/>
        <vehicle id="f.24" speed="10.662281" pos="242.306806" lane="AB_0"/>
        <vehicle id="f.25" speed="11.141660" pos="198.456456" lane="AB_0"/>
        <vehicle id="f.26" speed="12.633270" pos="146.016754" lane="AB_0"/>
        <vehicle id="f.27" speed="12.957118" pos="87.743452" lane="AB_0"/>
        <vehicle id="f.28" speed="8.831596" pos="28.947081" lane="AB_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="f.14" speed="12.402954" pos="42.466725" lane="CD_0"/>
        <vehicle id="f.15" speed="9.434457" pos="18.410464" lane="CD_0"/>
        <vehicle id="f.16" speed="5.889651" pos="147.780036" lane="BC_0"/>
        <vehicle id="f.17" speed="3.515974" pos="133.343157" lane="BC_0"/>
        <vehicle id="f.18" speed="2.649803" pos="122.139231" lane="BC_0"/>
        <vehicle id="f.19" speed="0.797391" pos="111.723632" lane="BC_0"/>
        <vehicle id="f.20" speed="0.907050" pos="102.748592" lane="BC_0"/>
        <vehicle id="f.21" speed="1.395840" pos="93.940854" lane="BC_0"/>
        <vehicle id="f.22" speed="4.915892" pos="83.965531" lane="BC_0"/>
        <vehicle id="f.23" speed="12.027065" pos="23.157808" lane="BC_0"/>
        <vehicle id="f.24" speed="10.435156" pos="252.741962" lane="AB_0"/>
        <vehicle id="f.25" speed="11.274653" pos="209.731109" lane="AB_0"/>
        <vehicle id="f.26" speed="12.295723" pos="158.312476" lane="AB_0"/>
        <vehicle id="f.27" speed="12.894654" pos="100.638106" lane="AB_0"/>
        <vehicle id="f.28" speed="10.715699" pos="39.662780" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="f.14" speed="12.921859" pos="55.388584" lane="CD_0"/>
        <vehicle id="f.15" speed="11.357149" pos="29.767613" lane="CD_0"/>
        <vehicle id="f.16" speed="7.237287" pos="5.017323" lane="CD_0"/>
        <vehicle id="f.17" speed="5.935352" pos="139.278509" lane="BC_0"/>
        <vehicle id="f.18" speed="3.050765" pos="125.189996" lane="BC_0"/>
        <vehicle id="f.19" speed="2.233451" pos="113.957083" lane="BC_0"/>
        <vehicle id="f.20" speed="1.356758" pos="104.105351" lane="BC_0"/>
        <vehicle id="f.21" speed="0.676446" pos="94.617300" lane="BC_0"/>
        <vehicle id="f.22" speed="1.421161" pos="85.386691" lane="BC_0"/>
        <vehicle id="f.23" speed="11.391919" pos="34.549727" lane="BC_0"/>
        <vehicle id="f.24" speed="11.318383" pos="264.060345" lane="AB_0"/>
        <vehicle id="f.25" speed="11.598074" pos="221.329183" lane="AB_0"/>
        <vehicle id="f.26" speed="11.864578" pos="170.177055" lane="AB_0"/>
        <vehicle id="f.27" speed="12.950657" pos="113.588763" lane="AB_0"/>
        <vehicle id="f.28" speed="12.336888" pos="51.999668" lane="AB_0"/>
        <vehicle id="f.29" speed="2.369647" pos="7.469647" lane="AB_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="f.14" speed="13.203480" pos="68.592063" lane="CD_0"/>
        <vehicle id="f.15" speed="12.371622" pos="42.139235" lane="CD_0"/>
        <vehicle id="f.16" speed="9.253345" pos="14.270668" lane="CD_0"/>
        <vehicle id="f.17" speed="7.393360" pos="146.671869" lane="BC_0"/>
        <vehicle id="f.18" speed="4.686276" pos="129.876272" lane="BC_0"/>
        <vehicle id="f.19" speed="2.917723" pos="116.874806" lane="BC_0"/>
        <vehicle id="f.20" speed="1.206747" pos="105.312097" lane="BC_0"/>
        <vehicle id="f.21" speed="1.457442" pos="96.074742" lane="BC_0"/>
        <vehicle id="f.22" speed="1.459388" pos="86.846079" lane="BC_0"/>
        <vehicle id="f.23" speed="12.253417" pos="46.803144" lane="BC_0"/>
        <vehicle id="f.24" speed="10.215390" pos="274.275736" lane="AB_0"/>
        <vehicle id="f.25" speed="11.691075" pos="233.020258" lane="AB_0"/>
        <vehicle id="f.26" speed="12.172420" pos="182.349474" lane="AB_0"/>
        <vehicle id="f.27" speed="12.216941" pos="125.805704" lane="AB_0"/>
        <vehicle id="f.28" speed="14.576514" pos="66.576183" lane="AB_0"/>
        <vehicle id="f.29" speed="3.766004" pos="11.235651" lane="AB_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="f.14" speed="13.624178" pos="82.216241" lane="CD_0"/>
        <vehicle id="f.15" speed="12.703437" pos="54.842671" lane="CD_0"/>
        <vehicle id="f.16" speed="11.470684" pos="25.741353" lane="CD_0"/>
        <vehicle id="f.17" speed="9.132429" pos="5.804298" lane="CD_0"/>
        <vehicle id="f.18" speed="6.928563" pos="136.804836" lane="BC_0"/>
        <vehicle id="f.19" speed="4.069826" pos="120.944632" lane="BC_0"/>
        <vehicle id="f.20" speed="2.824673" pos="108.136770" lane="BC_0"/>
        <vehicle id="f.21" speed="0.881726" pos="96.956468" lane="BC_0"/>
        <vehicle id="f.22" speed="1.094173" pos="87.940253" lane="BC_0"/>
        <vehicle id="f.23" speed="12.329231" pos="59.132375" lane="BC_0"/>
        <vehicle id="f.24" speed="10.788132" pos="285.063868" lane="AB_0"/>
        <vehicle id="f.25" speed="11.787978" pos="244.808236" lane="AB_0"/>
        <vehicle id="f.26" speed="11.743330" pos="194.092804" lane="AB_0"/>
        <vehicle id="f.27" speed="12.880447" pos="138.686150" lane="AB_0"/>
        <vehicle id="f.28" speed="15.084663" pos="81.660846" lane="AB_0"/>
        <vehicle id="f.29" speed="6.089664" pos="17.325316" lane="AB_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="f.14" speed="12.704450" pos="94.920691" lane="CD_0"/>
        <vehicle id="f.15" speed="11.581527" pos="66.424198" lane="CD_0"/>
        <vehicle id="f.16" speed="12.006668" pos="37.748021" lane="CD_0"/>
        <vehicle id="f.17" speed="11.562785" pos="17.367083" lane="CD_0"/>
        <vehicle id="f.18" speed="8.795852" pos="145.600688" lane="BC_0"/>
        <vehicle id="f.19" speed="5.814729" pos="126.759361" lane="BC_0"/>
        <vehicle id="f.20" speed="4.673124" pos="112.809894" lane="BC_0"/>
        <vehicle id="f.21" speed="2.422321" pos="99.378790" lane="BC_0"/>
        <vehicle id="f.22" speed="1.134712" pos="89.074964" lane="BC_0"/>
        <vehicle id="f.23" speed="11.013077" pos="70.145452" lane="BC_0"/>
        <vehicle id="f.24" speed="10.840636" pos="295.904503" lane="AB_0"/>
        <vehicle id="f.25" speed="11.864903" pos="256.673139" lane="AB_0"/>
        <vehicle id="f.26" speed="12.535812" pos="206.628616" lane="AB_0"/>
        <vehicle id="f.27" speed="12.820598" pos="151.506748" lane="AB_0"/>
        <vehicle id="f.28" speed="14.929048" pos="96.589894" lane="AB_0"/>
        <vehicle id="f.29" speed="7.679274" pos="25.004590" lane="AB_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="f.14" speed="12.781899" pos="107.702591" lane="CD_0"/>
        <vehicle id="f.15" speed="11.926713" pos="78.350911" lane="CD_0"/>
        <vehicle id="f.16" speed="11.322857" pos="49.070878" lane="CD_0"/>
        <vehicle id="f.17" speed="11.129490" pos="28.496572" lane="CD_0"/>
        <vehicle id="f.18" speed="10.945917" pos="6.546605" lane="CD_0"/>
        <vehicle id="f.19" speed="8.085562" pos="134.844923" lane="BC_0"/>
        <vehicle id="f.20" speed="5.911726" pos="118.721620" lane="BC_0"/>
        <vehicle id="f.21" speed="3.743121" pos="103.121911" lane="BC_0"/>
        <vehicle id="f.22" speed="1.882063" pos="90.957027" lane="BC_0"/>
        <vehicle id="f.23" speed="6.670939" pos="76.816391" lane="BC_0"/>
        <vehicle id="f.24" speed="10.700528" pos="6.605031" lane="BC_0"/>
        <vehicle id="f.25" speed="10.905944" pos="267.579083" lane="AB_0"/>
        <vehicle id="f.26" speed="11.490583" pos="218.119200" lane="AB_0"/>
        <vehicle id="f.27" speed="12.087602" pos="163.594350" lane="AB_0"/>
        <vehicle id="f.28" speed="15.585317" pos="112.175211" lane="AB_0"/>
        <vehicle id="f.29" speed="9.553390" pos="34.557980" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="f.14" speed="12.843647" pos="120.546237" lane="CD_0"/>
        <vehicle id="f.15" speed="12.152211" pos="90.503122" lane="CD_0"/>
        <vehicle id="f.16" speed="11.205564" pos="60.276441" lane="CD_0"/>
        <vehicle id="f.17" speed="11.051062" pos="39.547635" lane="CD_0"/>
        <vehicle id="f.18" speed="11.448256" pos="17.994861" lane="CD_0"/>
        <vehicle id="f.19" speed="9.794215" pos="144.639138" lane="BC_0"/>
        <vehicle id="f.20" speed="7.600094" pos="126.321713" lane="BC_0"/>
        <vehicle id="f.21" speed="5.684391" pos="108.806302" lane="BC_0"/>
        <vehicle id="f.22" speed="3.362435" pos="94.319462" lane="BC_0"/>
        <vehicle id="f.23" speed="5.160515" pos="81.976906" lane="BC_0"/>
        <vehicle id="f.24" speed="10.689841" pos="17.294872" lane="BC_0"/>
        <vehicle id="f.25" speed="11.624003" pos="279.203086" lane="AB_0"/>
        <vehicle id="f.26" speed="11.962397" pos="230.081597" lane="AB_0"/>
        <vehicle id="f.27" speed="12.858621" pos="176.452971" lane="AB_0"/>
        <vehicle id="f.28" speed="15.100157" pos="127.275368" lane="AB_0"/>
        <vehicle id="f.29" speed="11.999064" pos="46.557045" lane="AB_0"/>
        <vehicle id="f.30" speed="2.175620" pos="7.275620" lane="AB_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="f.14" speed="13.268068" pos="133.814306" lane="CD_0"/>
        <vehicle id="f.15" speed="12.759966" pos="103.263088" lane="CD_0"/>
        <vehicle id="f.16" speed="11.336785" pos="71.613226" lane="CD_0"/>
        <vehicle id="f.17" speed="11.089211" pos="50.636845" lane="CD_0"/>
        <vehicle id="f.18" speed="11.832226" pos="29.827087" lane="CD_0"/>
        <vehicle id="f.19" speed="12.084135" pos="6.723273" lane="CD_0"/>
        <vehicle id="f.20" speed="9.191112" pos="135.512825" lane="BC_0"/>
        <vehicle id="f.21" speed="7.846947" pos="116.653249" lane="BC_0"/>
        <vehicle id="f.22" speed="5.798160" pos="100.117622" lane="BC_0"/>
        <vehicle id="f.23" speed="4.483760" pos="86.460666" lane="BC_0"/>
        <vehicle id="f.24" speed="10.371410" pos="27.666282" lane="BC_0"/>
        <vehicle id="f.25" speed="10.711081" pos="289.914167" lane="AB_0"/>
        <vehicle id="f.26" speed="11.837040" pos="241.918637" lane="AB_0"/>
        <vehicle id="f.27" speed="12.556378" pos="189.009349" lane="AB_0"/>
        <vehicle id="f.28" speed="14.427102" pos="141.702470" lane="AB_0"/>
        <vehicle id="f.29" speed="12.858219" pos="59.415263" lane="AB_0"/>
        <vehicle id="f.30" speed="4.509532" pos="11.785153" lane="AB_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="f.14" speed="13.676901" pos="147.491207" lane="CD_0"/>
        <vehicle id="f.15" speed="12.323601" pos="115.586689" lane="CD_0"/>
        <vehicle id="f.16" speed="11.208170" pos="82.821396" lane="CD_0"/>
        <vehicle id="f.17" speed="11.428779" pos="62.065624" lane="CD_0"/>
        <vehicle id="f.18" speed="11.102659" pos="40.929746" lane="CD_0"/>
        <vehicle id="f.19" speed="12.216997" pos="18.940270" lane="CD_0"/>
        <vehicle id="f.20" speed="10.715589" pos="146.228414" lane="BC_0"/>
        <vehicle id="f.21" speed="9.081777" pos="125.735027" lane="BC_0"/>
        <vehicle id="f.22" speed="8.256962" pos="108.374585" lane="BC_0"/>
        <vehicle id="f.23" speed="4.728384" pos="91.189050" lane="BC_0"/>
        <vehicle id="f.24" speed="10.553401" pos="38.219684" lane="BC_0"/>
        <vehicle id="f.25" speed="6.476503" pos="296.390670" lane="AB_0"/>
        <vehicle id="f.26" speed="11.590542" pos="253.509179" lane="AB_0"/>
        <vehicle id="f.27" speed="12.286656" pos="201.296005" lane="AB_0"/>
        <vehicle id="f.28" speed="14.830992" pos="156.533463" lane="AB_0"/>
        <vehicle id="f.29" speed="12.536835" pos="71.952098" lane="AB_0"/>
        <vehicle id="f.30" speed="7.105721" pos="18.890874" lane="AB_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="f.14" speed="12.761146" pos="160.252353" lane="CD_0"/>
        <vehicle id="f.15" speed="12.775741" pos="128.362430" lane="CD_0"/>
        <vehicle id="f.16" speed="11.563095" pos="94.384491" lane="CD_0"/>
        <vehicle id="f.17" speed="11.574125" pos="73.639749" lane="CD_0"/>
        <vehicle id="f.18" speed="11.206173" pos="52.135919" lane="CD_0"/>
        <vehicle id="f.19" speed="11.721104" pos="30.661374" lane="CD_0"/>
        <vehicle id="f.20" speed="11.979858" pos="8.208272" lane="CD_0"/>
        <vehicle id="f.21" speed="10.261451" pos="135.996477" lane="BC_0"/>
        <vehicle id="f.22" speed="8.880468" pos="117.255053" lane="BC_0"/>
        <vehicle id="f.23" speed="6.121937" pos="97.310987" lane="BC_0"/>
        <vehicle id="f.24" speed="10.545341" pos="48.765024" lane="BC_0"/>
        <vehicle id="f.25" speed="1.976503" pos="298.367173" lane="AB_0"/>
        <vehicle id="f.26" speed="11.703614" pos="265.212793" lane="AB_0"/>
        <vehicle id="f.27" speed="12.349740" pos="213.645745" lane="AB_0"/>
        <vehicle id="f.28" speed="14.801639" pos="171.335102" lane="AB_0"/>
        <vehicle id="f.29" speed="12.259962" pos="84.212061" lane="AB_0"/>
        <vehicle id="f.30" speed="8.837307" pos="27.728181" lane="AB_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="f.14" speed="12.563060" pos="172.815412" lane="CD_0"/>
        <vehicle id="f.15" speed="12.726321" pos="141.088751" lane="CD_0"/>
        <vehicle id="f.16" speed="10.985168" pos="105.369659" lane="CD_0"/>
        <vehicle id="f.17" speed="11.320305" pos="84.960055" lane="CD_0"/>
        <vehicle id="f.18" speed="12.174009" pos="64.309929" lane="CD_0"/>
        <vehicle id="f.19" speed="11.677909" pos="42.339283" lane="CD_0"/>
        <vehicle id="f.20" speed="12.298902" pos="20.507174" lane="CD_0"/>
        <vehicle id="f.21" speed="12.063123" pos="148.059600" lane="BC_0"/>
        <vehicle id="f.22" speed="10.424032" pos="127.679084" lane="BC_0"/>
        <vehicle id="f.23" speed="8.576165" pos="105.887152" lane="BC_0"/>
        <vehicle id="f.24" speed="10.759110" pos="59.524134" lane="BC_0"/>
        <vehicle id="f.25" speed="0.429358" pos="298.796531" lane="AB_0"/>
        <vehicle id="f.26" speed="12.099050" pos="277.311843" lane="AB_0"/>
        <vehicle id="f.27" speed="12.661129" pos="226.306874" lane="AB_0"/>
        <vehicle id="f.28" speed="14.831250" pos="186.166352" lane="AB_0"/>
        <vehicle id="f.29" speed="12.057037" pos="96.269097" lane="AB_0"/>
        <vehicle id="f.30" speed="10.320452" pos="38.048632" lane="AB_0"/>
        <vehicle id="f.31" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="f.14" speed="13.738092" pos="186.553505" lane="CD_0"/>
        <vehicle id="f.15" speed="12.804752" pos="153.893503" lane="CD_0"/>
        <vehicle id="f.16" speed="11.580253" pos="116.949912" lane="CD_0"/>
        <vehicle id="f.17" speed="10.757968" pos="95.718022" lane="CD_0"/>
        <vehicle id="f.18" speed="11.143289" pos="75.453217" lane="CD_0"/>
        <vehicle id="f.19" speed="12.557554" pos="54.896838" lane="CD_0"/>
        <vehicle id="f.20" speed="11.574983" pos="32.082157" lane="CD_0"/>
        <vehicle id="f.21" speed="12.614659" pos="10.674259" lane="CD_0"/>
        <vehicle id="f.22" speed="12.017288" pos="139.696373" lane="BC_0"/>
        <vehicle id="f.23" speed="10.705265" pos="116.592418" lane="BC_0"/>
        <vehicle id="f.24" speed="11.220806" pos="70.744940" lane="BC_0"/>
        <vehicle id="f.25" speed="0.109915" pos="298.906446" lane="AB_0"/>
        <vehicle id="f.26" speed="9.034213" pos="286.346056" lane="AB_0"/>
        <vehicle id="f.27" speed="12.072505" pos="238.379379" lane="AB_0"/>
        <vehicle id="f.28" speed="14.953237" pos="201.119589" lane="AB_0"/>
        <vehicle id="f.29" speed="12.271567" pos="108.540664" lane="AB_0"/>
        <vehicle id="f.30" speed="12.004025" pos="50.052657" lane="AB_0"/>
        <vehicle id="f.31" speed="2.335318" pos="7.435318" lane="AB_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="f.14" speed="13.078840" pos="199.632344" lane="CD_0"/>
        <vehicle id="f.15" speed="12.208319" pos="166.101822" lane="CD_0"/>
        <vehicle id="f.16" speed="11.778349" pos="128.728261" lane="CD_0"/>
        <vehicle id="f.17" speed="11.988733" pos="107.706755" lane="CD_0"/>
        <vehicle id="f.18" speed="11.027137" pos="86.480355" lane="CD_0"/>
        <vehicle id="f.19" speed="10.547325" pos="65.444163" lane="CD_0"/>
        <vehicle id="f.20" speed="12.653382" pos="44.735540" lane="CD_0"/>
        <vehicle id="f.21" speed="11.689263" pos="22.363522" lane="CD_0"/>
        <vehicle id="f.22" speed="11.734201" pos="1.430574" lane="CD_0"/>
        <vehicle id="f.23" speed="11.950938" pos="128.543355" lane="BC_0"/>
        <vehicle id="f.24" speed="10.593876" pos="81.338816" lane="BC_0"/>
        <vehicle id="f.25" speed="0.076088" pos="298.982534" lane="AB_0"/>
        <vehicle id="f.26" speed="4.534213" pos="290.880270" lane="AB_0"/>
        <vehicle id="f.27" speed="12.464470" pos="250.843849" lane="AB_0"/>
        <vehicle id="f.28" speed="14.748067" pos="215.867656" lane="AB_0"/>
        <vehicle id="f.29" speed="12.181807" pos="120.722471" lane="AB_0"/>
        <vehicle id="f.30" speed="14.469886" pos="64.522543" lane="AB_0"/>
        <vehicle id="f.31" speed="3.887686" pos="11.323003" lane="AB_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="f.15" speed="11.864418" pos="177.966241" lane="CD_0"/>
        <vehicle id="f.16" speed="11.893051" pos="140.621312" lane="CD_0"/>
        <vehicle id="f.17" speed="12.097733" pos="119.804488" lane="CD_0"/>
        <vehicle id="f.18" speed="11.966973" pos="98.447328" lane="CD_0"/>
        <vehicle id="f.19" speed="11.040487" pos="76.484650" lane="CD_0"/>
        <vehicle id="f.20" speed="10.994545" pos="55.730085" lane="CD_0"/>
        <vehicle id="f.21" speed="12.626950" pos="34.990472" lane="CD_0"/>
        <vehicle id="f.22" speed="11.726745" pos="13.157318" lane="CD_0"/>
        <vehicle id="f.23" speed="11.920838" pos="140.464193" lane="BC_0"/>
        <vehicle id="f.24" speed="10.761872" pos="92.100689" lane="BC_0"/>
        <vehicle id="f.25" speed="0.010612" pos="298.993146" lane="AB_0"/>
        <vehicle id="f.26" speed="0.315587" pos="291.195856" lane="AB_0"/>
        <vehicle id="f.27" speed="13.178293" pos="264.022141" lane="AB_0"/>
        <vehicle id="f.28" speed="14.576277" pos="230.443934" lane="AB_0"/>
        <vehicle id="f.29" speed="12.195739" pos="132.918210" lane="AB_0"/>
        <vehicle id="f.30" speed="16.335557" pos="80.858100" lane="AB_0"/>
        <vehicle id="f.31" speed="5.860554" pos="17.183558" lane="AB_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="f.15" speed="12.397659" pos="190.363899" lane="CD_0"/>
        <vehicle id="f.16" speed="11.599975" pos="152.221287" lane="CD_0"/>
        <vehicle id="f.17" speed="11.977836" pos="131.782323" lane="CD_0"/>
        <vehicle id="f.18" speed="12.528125" pos="110.975453" lane="CD_0"/>
        <vehicle id="f.19" speed="11.865505" pos="88.350155" lane="CD_0"/>
        <vehicle id="f.20" speed="10.768295" pos="66.498380" lane="CD_0"/>
        <vehicle id="f.21" speed="10.882983" pos="45.873455" lane="CD_0"/>
        <vehicle id="f.22" speed="12.755872" pos="25.913191" lane="CD_0"/>
        <vehicle id="f.23" speed="11.636898" pos="2.101092" lane="CD_0"/>
        <vehicle id="f.24" speed="10.530088" pos="102.630776" lane="BC_0"/>
        <vehicle id="f.25" speed="0.005747" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.239778" pos="291.435635" lane="AB_0"/>
        <vehicle id="f.27" speed="10.527242" pos="274.549384" lane="AB_0"/>
        <vehicle id="f.28" speed="15.218272" pos="245.662206" lane="AB_0"/>
        <vehicle id="f.29" speed="12.142606" pos="145.060817" lane="AB_0"/>
        <vehicle id="f.30" speed="16.296236" pos="97.154336" lane="AB_0"/>
        <vehicle id="f.31" speed="7.243244" pos="24.426801" lane="AB_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="f.16" speed="12.132730" pos="164.354017" lane="CD_0"/>
        <vehicle id="f.17" speed="11.706592" pos="143.488915" lane="CD_0"/>
        <vehicle id="f.18" speed="11.353430" pos="122.328884" lane="CD_0"/>
        <vehicle id="f.19" speed="13.290345" pos="101.640501" lane="CD_0"/>
        <vehicle id="f.20" speed="11.663419" pos="78.161799" lane="CD_0"/>
        <vehicle id="f.21" speed="11.226535" pos="57.099989" lane="CD_0"/>
        <vehicle id="f.22" speed="10.653614" pos="36.566805" lane="CD_0"/>
        <vehicle id="f.23" speed="11.905008" pos="14.006099" lane="CD_0"/>
        <vehicle id="f.24" speed="10.456929" pos="113.087706" lane="BC_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.046768" pos="291.482402" lane="AB_0"/>
        <vehicle id="f.27" speed="6.173648" pos="280.723031" lane="AB_0"/>
        <vehicle id="f.28" speed="12.897285" pos="258.559490" lane="AB_0"/>
        <vehicle id="f.29" speed="12.105384" pos="157.166201" lane="AB_0"/>
        <vehicle id="f.30" speed="15.946248" pos="113.100584" lane="AB_0"/>
        <vehicle id="f.31" speed="9.743678" pos="34.170479" lane="AB_0"/>
        <vehicle id="f.32" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="f.16" speed="10.927948" pos="175.281966" lane="CD_0"/>
        <vehicle id="f.17" speed="12.165857" pos="155.654772" lane="CD_0"/>
        <vehicle id="f.18" speed="11.295934" pos="133.624818" lane="CD_0"/>
        <vehicle id="f.19" speed="10.843627" pos="112.484128" lane="CD_0"/>
        <vehicle id="f.20" speed="13.819020" pos="91.980819" lane="CD_0"/>
        <vehicle id="f.21" speed="12.021984" pos="69.121973" lane="CD_0"/>
        <vehicle id="f.22" speed="11.677373" pos="48.244178" lane="CD_0"/>
        <vehicle id="f.23" speed="11.356169" pos="25.362268" lane="CD_0"/>
        <vehicle id="f.24" speed="10.956920" pos="124.044626" lane="BC_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.008824" pos="291.491227" lane="AB_0"/>
        <vehicle id="f.27" speed="2.852562" pos="283.575594" lane="AB_0"/>
        <vehicle id="f.28" speed="9.274284" pos="267.833774" lane="AB_0"/>
        <vehicle id="f.29" speed="12.283560" pos="169.449761" lane="AB_0"/>
        <vehicle id="f.30" speed="15.375384" pos="128.475968" lane="AB_0"/>
        <vehicle id="f.31" speed="11.807461" pos="45.977940" lane="AB_0"/>
        <vehicle id="f.32" speed="1.300278" pos="6.400278" lane="AB_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="f.16" speed="12.009213" pos="187.291179" lane="CD_0"/>
        <vehicle id="f.17" speed="10.528483" pos="166.183255" lane="CD_0"/>
        <vehicle id="f.18" speed="12.047482" pos="145.672300" lane="CD_0"/>
        <vehicle id="f.19" speed="11.597746" pos="124.081874" lane="CD_0"/>
        <vehicle id="f.20" speed="10.778578" pos="102.759397" lane="CD_0"/>
        <vehicle id="f.21" speed="13.103453" pos="82.225426" lane="CD_0"/>
        <vehicle id="f.22" speed="12.123400" pos="60.367578" lane="CD_0"/>
        <vehicle id="f.23" speed="11.096084" pos="36.458352" lane="CD_0"/>
        <vehicle id="f.24" speed="10.191902" pos="134.236528" lane="BC_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.003778" pos="291.495005" lane="AB_0"/>
        <vehicle id="f.27" speed="0.223417" pos="283.799010" lane="AB_0"/>
        <vehicle id="f.28" speed="5.871427" pos="273.705201" lane="AB_0"/>
        <vehicle id="f.29" speed="12.894974" pos="182.344735" lane="AB_0"/>
        <vehicle id="f.30" speed="16.024812" pos="144.500780" lane="AB_0"/>
        <vehicle id="f.31" speed="13.289934" pos="59.267874" lane="AB_0"/>
        <vehicle id="f.32" speed="2.795682" pos="9.195960" lane="AB_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="f.16" speed="11.222245" pos="198.513424" lane="CD_0"/>
        <vehicle id="f.17" speed="11.771238" pos="177.954493" lane="CD_0"/>
        <vehicle id="f.18" speed="10.944175" pos="156.616475" lane="CD_0"/>
        <vehicle id="f.19" speed="11.926755" pos="136.008629" lane="CD_0"/>
        <vehicle id="f.20" speed="12.332969" pos="115.092366" lane="CD_0"/>
        <vehicle id="f.21" speed="10.297235" pos="92.522661" lane="CD_0"/>
        <vehicle id="f.22" speed="13.229282" pos="73.596860" lane="CD_0"/>
        <vehicle id="f.23" speed="11.354164" pos="47.812516" lane="CD_0"/>
        <vehicle id="f.24" speed="10.960088" pos="145.196616" lane="BC_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.002000" pos="291.497005" lane="AB_0"/>
        <vehicle id="f.27" speed="0.115907" pos="283.914917" lane="AB_0"/>
        <vehicle id="f.28" speed="1.745727" pos="275.450927" lane="AB_0"/>
        <vehicle id="f.29" speed="12.766030" pos="195.110764" lane="AB_0"/>
        <vehicle id="f.30" speed="15.971491" pos="160.472271" lane="AB_0"/>
        <vehicle id="f.31" speed="14.690810" pos="73.958685" lane="AB_0"/>
        <vehicle id="f.32" speed="4.147904" pos="13.343865" lane="AB_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="f.17" speed="10.740048" pos="188.694541" lane="CD_0"/>
        <vehicle id="f.18" speed="12.245191" pos="168.861666" lane="CD_0"/>
        <vehicle id="f.19" speed="10.806899" pos="146.815528" lane="CD_0"/>
        <vehicle id="f.20" speed="11.647286" pos="126.739652" lane="CD_0"/>
        <vehicle id="f.21" speed="11.996028" pos="104.518689" lane="CD_0"/>
        <vehicle id="f.22" speed="10.352458" pos="83.949318" lane="CD_0"/>
        <vehicle id="f.23" speed="11.065799" pos="58.878315" lane="CD_0"/>
        <vehicle id="f.24" speed="10.423959" pos="5.620575" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000838" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.073639" pos="283.988557" lane="AB_0"/>
        <vehicle id="f.28" speed="0.861254" pos="276.312181" lane="AB_0"/>
        <vehicle id="f.29" speed="12.162632" pos="207.273396" lane="AB_0"/>
        <vehicle id="f.30" speed="15.387036" pos="175.859307" lane="AB_0"/>
        <vehicle id="f.31" speed="15.924410" pos="89.883095" lane="AB_0"/>
        <vehicle id="f.32" speed="5.557459" pos="18.901323" lane="AB_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="f.18" speed="10.146775" pos="179.008441" lane="CD_0"/>
        <vehicle id="f.19" speed="12.029273" pos="158.844801" lane="CD_0"/>
        <vehicle id="f.20" speed="10.210220" pos="136.949873" lane="CD_0"/>
        <vehicle id="f.21" speed="12.014009" pos="116.532699" lane="CD_0"/>
        <vehicle id="f.22" speed="12.133281" pos="96.082598" lane="CD_0"/>
        <vehicle id="f.23" speed="11.982755" pos="70.861070" lane="CD_0"/>
        <vehicle id="f.24" speed="11.346353" pos="16.966928" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.006075" pos="283.994631" lane="AB_0"/>
        <vehicle id="f.28" speed="0.166337" pos="276.478518" lane="AB_0"/>
        <vehicle id="f.29" speed="11.678365" pos="218.951761" lane="AB_0"/>
        <vehicle id="f.30" speed="15.160859" pos="191.020166" lane="AB_0"/>
        <vehicle id="f.31" speed="14.830315" pos="104.713410" lane="AB_0"/>
        <vehicle id="f.32" speed="7.065747" pos="25.967070" lane="AB_0"/>
        <vehicle id="f.33" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="f.18" speed="11.632911" pos="190.641352" lane="CD_0"/>
        <vehicle id="f.19" speed="10.101322" pos="168.946123" lane="CD_0"/>
        <vehicle id="f.20" speed="12.382708" pos="149.332580" lane="CD_0"/>
        <vehicle id="f.21" speed="10.423357" pos="126.956055" lane="CD_0"/>
        <vehicle id="f.22" speed="12.248688" pos="108.331286" lane="CD_0"/>
        <vehicle id="f.23" speed="11.501363" pos="82.362433" lane="CD_0"/>
        <vehicle id="f.24" speed="11.375092" pos="28.342020" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.001951" pos="283.996582" lane="AB_0"/>
        <vehicle id="f.28" speed="0.010160" pos="276.488678" lane="AB_0"/>
        <vehicle id="f.29" speed="12.014638" pos="230.966399" lane="AB_0"/>
        <vehicle id="f.30" speed="13.243497" pos="204.263663" lane="AB_0"/>
        <vehicle id="f.31" speed="15.811726" pos="120.525136" lane="AB_0"/>
        <vehicle id="f.32" speed="9.566223" pos="35.533293" lane="AB_0"/>
        <vehicle id="f.33" speed="1.590306" pos="6.690306" lane="AB_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="f.19" speed="11.457525" pos="180.403648" lane="CD_0"/>
        <vehicle id="f.20" speed="10.251974" pos="159.584554" lane="CD_0"/>
        <vehicle id="f.21" speed="12.415497" pos="139.371553" lane="CD_0"/>
        <vehicle id="f.22" speed="10.373061" pos="118.704347" lane="CD_0"/>
        <vehicle id="f.23" speed="11.538354" pos="93.900787" lane="CD_0"/>
        <vehicle id="f.24" speed="10.386221" pos="38.728241" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000245" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.006336" pos="276.495014" lane="AB_0"/>
        <vehicle id="f.29" speed="11.748337" pos="242.714737" lane="AB_0"/>
        <vehicle id="f.30" speed="13.057625" pos="217.321288" lane="AB_0"/>
        <vehicle id="f.31" speed="16.003597" pos="136.528733" lane="AB_0"/>
        <vehicle id="f.32" speed="11.236330" pos="46.769624" lane="AB_0"/>
        <vehicle id="f.33" speed="2.949801" pos="9.640107" lane="AB_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="f.19" speed="13.880240" pos="194.283888" lane="CD_0"/>
        <vehicle id="f.20" speed="11.350381" pos="170.934935" lane="CD_0"/>
        <vehicle id="f.21" speed="10.285524" pos="149.657077" lane="CD_0"/>
        <vehicle id="f.22" speed="12.414270" pos="131.118617" lane="CD_0"/>
        <vehicle id="f.23" speed="11.539424" pos="105.440212" lane="CD_0"/>
        <vehicle id="f.24" speed="10.403385" pos="49.131626" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000620" pos="276.495633" lane="AB_0"/>
        <vehicle id="f.29" speed="12.268760" pos="254.983497" lane="AB_0"/>
        <vehicle id="f.30" speed="13.062085" pos="230.383373" lane="AB_0"/>
        <vehicle id="f.31" speed="15.694606" pos="152.223339" lane="AB_0"/>
        <vehicle id="f.32" speed="13.242202" pos="60.011826" lane="AB_0"/>
        <vehicle id="f.33" speed="4.312414" pos="13.952520" lane="AB_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="f.20" speed="12.988403" pos="183.923339" lane="CD_0"/>
        <vehicle id="f.21" speed="11.903662" pos="161.560739" lane="CD_0"/>
        <vehicle id="f.22" speed="10.185138" pos="141.303754" lane="CD_0"/>
        <vehicle id="f.23" speed="12.309177" pos="117.749388" lane="CD_0"/>
        <vehicle id="f.24" speed="10.343539" pos="59.475166" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000157" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="8.538616" pos="263.522113" lane="AB_0"/>
        <vehicle id="f.30" speed="12.644924" pos="243.028297" lane="AB_0"/>
        <vehicle id="f.31" speed="15.098939" pos="167.322278" lane="AB_0"/>
        <vehicle id="f.32" speed="13.770764" pos="73.782589" lane="AB_0"/>
        <vehicle id="f.33" speed="6.242008" pos="20.194528" lane="AB_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="f.20" speed="13.647847" pos="197.571185" lane="CD_0"/>
        <vehicle id="f.21" speed="13.133943" pos="174.694682" lane="CD_0"/>
        <vehicle id="f.22" speed="11.745045" pos="153.048800" lane="CD_0"/>
        <vehicle id="f.23" speed="10.886600" pos="128.635989" lane="CD_0"/>
        <vehicle id="f.24" speed="11.004808" pos="70.479974" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="4.814153" pos="268.336266" lane="AB_0"/>
        <vehicle id="f.30" speed="9.795833" pos="252.824130" lane="AB_0"/>
        <vehicle id="f.31" speed="15.571202" pos="182.893480" lane="AB_0"/>
        <vehicle id="f.32" speed="13.068901" pos="86.851491" lane="AB_0"/>
        <vehicle id="f.33" speed="8.597586" pos="28.792114" lane="AB_0"/>
        <vehicle id="f.34" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="f.21" speed="13.691883" pos="188.386565" lane="CD_0"/>
        <vehicle id="f.22" speed="13.132953" pos="166.181752" lane="CD_0"/>
        <vehicle id="f.23" speed="12.292401" pos="140.928389" lane="CD_0"/>
        <vehicle id="f.24" speed="10.682501" pos="81.162476" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.483245" pos="268.819512" lane="AB_0"/>
        <vehicle id="f.30" speed="6.026234" pos="258.850364" lane="AB_0"/>
        <vehicle id="f.31" speed="14.914550" pos="197.808030" lane="AB_0"/>
        <vehicle id="f.32" speed="13.719720" pos="100.571211" lane="AB_0"/>
        <vehicle id="f.33" speed="10.084753" pos="38.876867" lane="AB_0"/>
        <vehicle id="f.34" speed="1.609505" pos="6.709505" lane="AB_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="f.22" speed="12.621573" pos="178.803325" lane="CD_0"/>
        <vehicle id="f.23" speed="11.309958" pos="152.238348" lane="CD_0"/>
        <vehicle id="f.24" speed="11.033009" pos="92.195485" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.174600" pos="268.994111" lane="AB_0"/>
        <vehicle id="f.30" speed="2.266645" pos="261.117008" lane="AB_0"/>
        <vehicle id="f.31" speed="15.429245" pos="213.237275" lane="AB_0"/>
        <vehicle id="f.32" speed="12.904222" pos="113.475433" lane="AB_0"/>
        <vehicle id="f.33" speed="11.893387" pos="50.770253" lane="AB_0"/>
        <vehicle id="f.34" speed="2.995597" pos="9.705102" lane="AB_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="f.22" speed="13.256467" pos="192.059793" lane="CD_0"/>
        <vehicle id="f.23" speed="12.297914" pos="164.536261" lane="CD_0"/>
        <vehicle id="f.24" speed="10.482087" pos="102.677572" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000555" pos="268.994667" lane="AB_0"/>
        <vehicle id="f.30" speed="0.293570" pos="261.410579" lane="AB_0"/>
        <vehicle id="f.31" speed="14.971746" pos="228.209021" lane="AB_0"/>
        <vehicle id="f.32" speed="13.325235" pos="126.800668" lane="AB_0"/>
        <vehicle id="f.33" speed="13.645784" pos="64.416038" lane="AB_0"/>
        <vehicle id="f.34" speed="5.316146" pos="15.021248" lane="AB_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="f.23" speed="11.771253" pos="176.307514" lane="CD_0"/>
        <vehicle id="f.24" speed="11.259900" pos="113.937472" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000121" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.066828" pos="261.477407" lane="AB_0"/>
        <vehicle id="f.31" speed="12.214150" pos="240.423172" lane="AB_0"/>
        <vehicle id="f.32" speed="12.990387" pos="139.791055" lane="AB_0"/>
        <vehicle id="f.33" speed="15.939999" pos="80.356036" lane="AB_0"/>
        <vehicle id="f.34" speed="7.108245" pos="22.129493" lane="AB_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="f.23" speed="11.316716" pos="187.624230" lane="CD_0"/>
        <vehicle id="f.24" speed="10.968538" pos="124.906010" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.014983" pos="261.492390" lane="AB_0"/>
        <vehicle id="f.31" speed="8.933079" pos="249.356251" lane="AB_0"/>
        <vehicle id="f.32" speed="12.917192" pos="152.708248" lane="AB_0"/>
        <vehicle id="f.33" speed="15.766473" pos="96.122509" lane="AB_0"/>
        <vehicle id="f.34" speed="9.425828" pos="31.555321" lane="AB_0"/>
        <vehicle id="f.35" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="f.23" speed="11.999624" pos="199.623854" lane="CD_0"/>
        <vehicle id="f.24" speed="10.770474" pos="135.676483" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000906" pos="261.493296" lane="AB_0"/>
        <vehicle id="f.31" speed="4.433079" pos="253.789331" lane="AB_0"/>
        <vehicle id="f.32" speed="13.184722" pos="165.892969" lane="AB_0"/>
        <vehicle id="f.33" speed="15.552268" pos="111.674777" lane="AB_0"/>
        <vehicle id="f.34" speed="11.021623" pos="42.576944" lane="AB_0"/>
        <vehicle id="f.35" speed="2.360052" pos="7.460052" lane="AB_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="f.24" speed="10.290300" pos="145.966784" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000248" pos="261.493544" lane="AB_0"/>
        <vehicle id="f.31" speed="0.132566" pos="253.921897" lane="AB_0"/>
        <vehicle id="f.32" speed="13.721242" pos="179.614212" lane="AB_0"/>
        <vehicle id="f.33" speed="15.818038" pos="127.492815" lane="AB_0"/>
        <vehicle id="f.34" speed="12.770844" pos="55.347788" lane="AB_0"/>
        <vehicle id="f.35" speed="4.143037" pos="11.603089" lane="AB_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="f.24" speed="10.854801" pos="156.821584" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000000" pos="298.998893" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000170" pos="261.493714" lane="AB_0"/>
        <vehicle id="f.31" speed="0.039353" pos="253.961250" lane="AB_0"/>
        <vehicle id="f.32" speed="13.182978" pos="192.797189" lane="AB_0"/>
        <vehicle id="f.33" speed="15.224637" pos="142.717452" lane="AB_0"/>
        <vehicle id="f.34" speed="12.611586" pos="67.959374" lane="AB_0"/>
        <vehicle id="f.35" speed="5.473319" pos="17.076408" lane="AB_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="f.24" speed="10.861098" pos="167.682682" lane="CD_0"/>
        <vehicle id="f.25" speed="0.000102" pos="298.998995" lane="AB_0"/>
        <vehicle id="f.26" speed="0.000000" pos="291.497843" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000000" pos="261.493714" lane="AB_0"/>
        <vehicle id="f.31" speed="0.028744" pos="253.989994" lane="AB_0"/>
        <vehicle id="f.32" speed="13.432789" pos="206.229978" lane="AB_0"/>
        <vehicle id="f.33" speed="16.176106" pos="158.893557" lane="AB_0"/>
        <vehicle id="f.34" speed="13.372100" pos="81.331474" lane="AB_0"/>
        <vehicle id="f.35" speed="7.328237" pos="24.404645" lane="AB_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="f.24" speed="10.938901" pos="178.621583" lane="CD_0"/>
        <vehicle id="f.25" speed="1.530525" pos="0.529520" lane="BC_0"/>
        <vehicle id="f.26" speed="0.000105" pos="291.497947" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000000" pos="261.493714" lane="AB_0"/>
        <vehicle id="f.31" speed="0.002179" pos="253.992173" lane="AB_0"/>
        <vehicle id="f.32" speed="13.388281" pos="219.618259" lane="AB_0"/>
        <vehicle id="f.33" speed="15.158131" pos="174.051688" lane="AB_0"/>
        <vehicle id="f.34" speed="12.630177" pos="93.961651" lane="AB_0"/>
        <vehicle id="f.35" speed="9.357875" pos="33.762520" lane="AB_0"/>
        <vehicle id="f.36" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="f.24" speed="10.706413" pos="189.327997" lane="CD_0"/>
        <vehicle id="f.25" speed="3.135258" pos="3.664778" lane="BC_0"/>
        <vehicle id="f.26" speed="1.058710" pos="292.556657" lane="AB_0"/>
        <vehicle id="f.27" speed="0.000000" pos="283.996827" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000000" pos="261.493714" lane="AB_0"/>
        <vehicle id="f.31" speed="0.000469" pos="253.992642" lane="AB_0"/>
        <vehicle id="f.32" speed="12.822629" pos="232.440888" lane="AB_0"/>
        <vehicle id="f.33" speed="15.702752" pos="189.754440" lane="AB_0"/>
        <vehicle id="f.34" speed="12.636040" pos="106.597691" lane="AB_0"/>
        <vehicle id="f.35" speed="11.195137" pos="44.957657" lane="AB_0"/>
        <vehicle id="f.36" speed="1.443368" pos="6.543368" lane="AB_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="f.25" speed="4.610383" pos="8.275161" lane="BC_0"/>
        <vehicle id="f.26" speed="3.290515" pos="295.847173" lane="AB_0"/>
        <vehicle id="f.27" speed="0.971946" pos="284.968773" lane="AB_0"/>
        <vehicle id="f.28" speed="0.000000" pos="276.495790" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000000" pos="261.493714" lane="AB_0"/>
        <vehicle id="f.31" speed="0.000000" pos="253.992642" lane="AB_0"/>
        <vehicle id="f.32" speed="8.734949" pos="241.175837" lane="AB_0"/>
        <vehicle id="f.33" speed="15.466994" pos="205.221434" lane="AB_0"/>
        <vehicle id="f.34" speed="13.053732" pos="119.651423" lane="AB_0"/>
        <vehicle id="f.35" speed="13.273424" pos="58.231081" lane="AB_0"/>
        <vehicle id="f.36" speed="3.538899" pos="10.082267" lane="AB_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="f.25" speed="6.256213" pos="14.531374" lane="BC_0"/>
        <vehicle id="f.26" speed="3.627371" pos="299.474544" lane="AB_0"/>
        <vehicle id="f.27" speed="2.732457" pos="287.701230" lane="AB_0"/>
        <vehicle id="f.28" speed="0.951270" pos="277.447060" lane="AB_0"/>
        <vehicle id="f.29" speed="0.000000" pos="268.994788" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000000" pos="261.493714" lane="AB_0"/>
        <vehicle id="f.31" speed="0.000000" pos="253.992642" lane="AB_0"/>
        <vehicle id="f.32" speed="4.780719" pos="245.956556" lane="AB_0"/>
        <vehicle id="f.33" speed="14.705003" pos="219.926436" lane="AB_0"/>
        <vehicle id="f.34" speed="12.857659" pos="132.509081" lane="AB_0"/>
        <vehicle id="f.35" speed="13.554286" pos="71.785367" lane="AB_0"/>
        <vehicle id="f.36" speed="5.329432" pos="15.411699" lane="AB_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="f.25" speed="8.403335" pos="22.934708" lane="BC_0"/>
        <vehicle id="f.26" speed="5.566187" pos="5.040731" lane="BC_0"/>
        <vehicle id="f.27" speed="3.077010" pos="290.778239" lane="AB_0"/>
        <vehicle id="f.28" speed="2.292110" pos="279.739170" lane="AB_0"/>
        <vehicle id="f.29" speed="0.870624" pos="269.865412" lane="AB_0"/>
        <vehicle id="f.30" speed="0.000000" pos="261.493714" lane="AB_0"/>
        <vehicle id="f.31" speed="0.000000" pos="253.992642" lane="AB_0"/>
        <vehicle id="f.32" speed="0.334462" pos="246.291018" lane="AB_0"/>
        <vehicle id="f.33" speed="10.205003" pos="230.131439" lane="AB_0"/>
        <vehicle id="f.34" speed="13.014135" pos="145.523217" lane="AB_0"/>
        <vehicle id="f.35" speed="13.090167" pos="84.875534" lane="AB_0"/>
        <vehicle id="f.36" speed="7.450088" pos="22.861787" lane="AB_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="f.25" speed="10.534168" pos="33.468876" lane="BC_0"/>
        <vehicle id="f.26" speed="8.061741" pos="13.102472" lane="BC_0"/>
        <vehicle id="f.27" speed="5.580997" pos="296.359237" lane="AB_0"/>
        <vehicle id="f.28" speed="3.499200" pos="283.238370" lane="AB_0"/>
        <vehicle id="f.29" speed="2.361845" pos="272.227257" lane="AB_0"/>
        <vehicle id="f.30" speed="0.588476" pos="262.082190" lane="AB_0"/>
        <vehicle id="f.31" speed="0.000000" pos="253.992642" lane="AB_0"/>
        <vehicle id="f.32" speed="0.111801" pos="246.402819" lane="AB_0"/>
        <vehicle id="f.33" speed="5.705003" pos="235.836441" lane="AB_0"/>
        <vehicle id="f.34" speed="12.790843" pos="158.314059" lane="AB_0"/>
        <vehicle id="f.35" speed="13.572097" pos="98.447631" lane="AB_0"/>
        <vehicle id="f.36" speed="9.396201" pos="32.257988" lane="AB_0"/>
        <vehicle id="f.37" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="f.25" speed="11.653112" pos="45.121988" lane="BC_0"/>
        <vehicle id="f.26" speed="10.517119" pos="23.619591" lane="BC_0"/>
        <vehicle id="f.27" speed="7.017095" pos="3.376332" lane="BC_0"/>
        <vehicle id="f.28" speed="4.634099" pos="287.872469" lane="AB_0"/>
        <vehicle id="f.29" speed="2.475982" pos="274.703240" lane="AB_0"/>
        <vehicle id="f.30" speed="2.149652" pos="264.231843" lane="AB_0"/>
        <vehicle id="f.31" speed="0.542100" pos="254.534742" lane="AB_0"/>
        <vehicle id="f.32" speed="0.084575" pos="246.487394" lane="AB_0"/>
        <vehicle id="f.33" speed="2.149620" pos="237.986061" lane="AB_0"/>
        <vehicle id="f.34" speed="12.568216" pos="170.882275" lane="AB_0"/>
        <vehicle id="f.35" speed="13.510748" pos="111.958379" lane="AB_0"/>
        <vehicle id="f.36" speed="11.215635" pos="43.473624" lane="AB_0"/>
        <vehicle id="f.37" speed="2.504607" pos="7.604607" lane="AB_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="f.25" speed="11.937394" pos="57.059382" lane="BC_0"/>
        <vehicle id="f.26" speed="12.378256" pos="35.997847" lane="BC_0"/>
        <vehicle id="f.27" speed="9.410896" pos="12.787228" lane="BC_0"/>
        <vehicle id="f.28" speed="7.080541" pos="294.953010" lane="AB_0"/>
        <vehicle id="f.29" speed="4.815591" pos="279.518831" lane="AB_0"/>
        <vehicle id="f.30" speed="2.846806" pos="267.078648" lane="AB_0"/>
        <vehicle id="f.31" speed="1.636747" pos="256.171489" lane="AB_0"/>
        <vehicle id="f.32" speed="0.347922" pos="246.835316" lane="AB_0"/>
        <vehicle id="f.33" speed="0.728829" pos="238.714891" lane="AB_0"/>
        <vehicle id="f.34" speed="13.033046" pos="183.915321" lane="AB_0"/>
        <vehicle id="f.35" speed="13.449319" pos="125.407698" lane="AB_0"/>
        <vehicle id="f.36" speed="13.049132" pos="56.522756" lane="AB_0"/>
        <vehicle id="f.37" speed="4.237930" pos="11.842538" lane="AB_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="f.25" speed="10.842211" pos="67.901593" lane="BC_0"/>
        <vehicle id="f.26" speed="11.230580" pos="47.228428" lane="BC_0"/>
        <vehicle id="f.27" speed="10.719496" pos="23.506724" lane="BC_0"/>
        <vehicle id="f.28" speed="9.355591" pos="4.308601" lane="BC_0"/>
        <vehicle id="f.29" speed="6.855508" pos="286.374339" lane="AB_0"/>
        <vehicle id="f.30" speed="4.424893" pos="271.503542" lane="AB_0"/>
        <vehicle id="f.31" speed="2.928930" pos="259.100419" lane="AB_0"/>
        <vehicle id="f.32" speed="1.178244" pos="248.013560" lane="AB_0"/>
        <vehicle id="f.33" speed="0.526502" pos="239.241393" lane="AB_0"/>
        <vehicle id="f.34" speed="13.495094" pos="197.410415" lane="AB_0"/>
        <vehicle id="f.35" speed="13.991608" pos="139.399306" lane="AB_0"/>
        <vehicle id="f.36" speed="13.452654" pos="69.975410" lane="AB_0"/>
        <vehicle id="f.37" speed="6.138606" pos="17.981144" lane="AB_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="f.25" speed="11.917340" pos="79.818933" lane="BC_0"/>
        <vehicle id="f.26" speed="11.010080" pos="58.238508" lane="BC_0"/>
        <vehicle id="f.27" speed="12.732573" pos="36.239297" lane="BC_0"/>
        <vehicle id="f.28" speed="10.584436" pos="14.893038" lane="BC_0"/>
        <vehicle id="f.29" speed="9.094135" pos="295.468474" lane="AB_0"/>
        <vehicle id="f.30" speed="6.118391" pos="277.621933" lane="AB_0"/>
        <vehicle id="f.31" speed="3.622918" pos="262.723336" lane="AB_0"/>
        <vehicle id="f.32" speed="3.477505" pos="251.491065" lane="AB_0"/>
        <vehicle id="f.33" speed="1.236993" pos="240.478386" lane="AB_0"/>
        <vehicle id="f.34" speed="13.154259" pos="210.564674" lane="AB_0"/>
        <vehicle id="f.35" speed="13.397812" pos="152.797118" lane="AB_0"/>
        <vehicle id="f.36" speed="12.575302" pos="82.550712" lane="AB_0"/>
        <vehicle id="f.37" speed="8.335148" pos="26.316292" lane="AB_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="f.25" speed="12.006668" pos="91.825601" lane="BC_0"/>
        <vehicle id="f.26" speed="11.829827" pos="70.068335" lane="BC_0"/>
        <vehicle id="f.27" speed="11.239900" pos="47.479197" lane="BC_0"/>
        <vehicle id="f.28" speed="11.803964" pos="26.697002" lane="BC_0"/>
        <vehicle id="f.29" speed="10.782252" pos="6.250726" lane="BC_0"/>
        <vehicle id="f.30" speed="8.676209" pos="286.298142" lane="AB_0"/>
        <vehicle id="f.31" speed="5.867948" pos="268.591284" lane="AB_0"/>
        <vehicle id="f.32" speed="2.899897" pos="254.390962" lane="AB_0"/>
        <vehicle id="f.33" speed="2.978757" pos="243.457143" lane="AB_0"/>
        <vehicle id="f.34" speed="11.806159" pos="222.370834" lane="AB_0"/>
        <vehicle id="f.35" speed="13.904968" pos="166.702086" lane="AB_0"/>
        <vehicle id="f.36" speed="12.390276" pos="94.940987" lane="AB_0"/>
        <vehicle id="f.37" speed="10.248511" pos="36.564802" lane="AB_0"/>
        <vehicle id="f.38" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="f.25" speed="11.156014" pos="102.981615" lane="BC_0"/>
        <vehicle id="f.26" speed="12.306574" pos="82.374908" lane="BC_0"/>
        <vehicle id="f.27" speed="12.728038" pos="60.207235" lane="BC_0"/>
        <vehicle id="f.28" speed="11.677711" pos="38.374713" lane="BC_0"/>
        <vehicle id="f.29" speed="10.991618" pos="17.242345" lane="BC_0"/>
        <vehicle id="f.30" speed="10.932176" pos="297.230319" lane="AB_0"/>
        <vehicle id="f.31" speed="7.857863" pos="276.449147" lane="AB_0"/>
        <vehicle id="f.32" speed="5.404774" pos="259.795736" lane="AB_0"/>
        <vehicle id="f.33" speed="2.238602" pos="245.695746" lane="AB_0"/>
        <vehicle id="f.34" speed="8.726784" pos="231.097618" lane="AB_0"/>
        <vehicle id="f.35" speed="13.355549" pos="180.057635" lane="AB_0"/>
        <vehicle id="f.36" speed="13.438860" pos="108.379847" lane="AB_0"/>
        <vehicle id="f.37" speed="12.290260" pos="48.855062" lane="AB_0"/>
        <vehicle id="f.38" speed="2.518225" pos="7.618225" lane="AB_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="f.25" speed="12.112842" pos="115.094457" lane="BC_0"/>
        <vehicle id="f.26" speed="11.766219" pos="94.141127" lane="BC_0"/>
        <vehicle id="f.27" speed="12.663325" pos="72.870560" lane="BC_0"/>
        <vehicle id="f.28" speed="13.125527" pos="51.500240" lane="BC_0"/>
        <vehicle id="f.29" speed="11.329986" pos="28.572331" lane="BC_0"/>
        <vehicle id="f.30" speed="10.663912" pos="7.894231" lane="BC_0"/>
        <vehicle id="f.31" speed="9.868020" pos="286.317167" lane="AB_0"/>
        <vehicle id="f.32" speed="6.716251" pos="266.511988" lane="AB_0"/>
        <vehicle id="f.33" speed="4.094618" pos="249.790364" lane="AB_0"/>
        <vehicle id="f.34" speed="5.515949" pos="236.613566" lane="AB_0"/>
        <vehicle id="f.35" speed="14.127047" pos="194.184682" lane="AB_0"/>
        <vehicle id="f.36" speed="13.429036" pos="121.808883" lane="AB_0"/>
        <vehicle id="f.37" speed="14.523028" pos="63.378091" lane="AB_0"/>
        <vehicle id="f.38" speed="4.047966" pos="11.666191" lane="AB_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="f.25" speed="11.581491" pos="126.675948" lane="BC_0"/>
        <vehicle id="f.26" speed="11.463008" pos="105.604135" lane="BC_0"/>
        <vehicle id="f.27" speed="11.162548" pos="84.033109" lane="BC_0"/>
        <vehicle id="f.28" speed="12.832588" pos="64.332828" lane="BC_0"/>
        <vehicle id="f.29" speed="12.016199" pos="40.588530" lane="BC_0"/>
        <vehicle id="f.30" speed="11.652539" pos="19.546770" lane="BC_0"/>
        <vehicle id="f.31" speed="11.754757" pos="298.071925" lane="AB_0"/>
        <vehicle id="f.32" speed="8.677817" pos="275.189804" lane="AB_0"/>
        <vehicle id="f.33" speed="6.292053" pos="256.082417" lane="AB_0"/>
        <vehicle id="f.34" speed="4.120130" pos="240.733696" lane="AB_0"/>
        <vehicle id="f.35" speed="14.005040" pos="208.189722" lane="AB_0"/>
        <vehicle id="f.36" speed="13.220723" pos="135.029606" lane="AB_0"/>
        <vehicle id="f.37" speed="16.363043" pos="79.741134" lane="AB_0"/>
        <vehicle id="f.38" speed="6.488903" pos="18.155094" lane="AB_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="f.25" speed="10.864071" pos="137.540019" lane="BC_0"/>
        <vehicle id="f.26" speed="12.040321" pos="117.644456" lane="BC_0"/>
        <vehicle id="f.27" speed="11.325967" pos="95.359076" lane="BC_0"/>
        <vehicle id="f.28" speed="10.677195" pos="75.010023" lane="BC_0"/>
        <vehicle id="f.29" speed="12.171900" pos="52.760430" lane="BC_0"/>
        <vehicle id="f.30" speed="11.238879" pos="30.785648" lane="BC_0"/>
        <vehicle id="f.31" speed="11.300245" pos="9.372170" lane="BC_0"/>
        <vehicle id="f.32" speed="10.916499" pos="286.106303" lane="AB_0"/>
        <vehicle id="f.33" speed="8.073773" pos="264.156190" lane="AB_0"/>
        <vehicle id="f.34" speed="6.193330" pos="246.927026" lane="AB_0"/>
        <vehicle id="f.35" speed="12.528886" pos="220.718608" lane="AB_0"/>
        <vehicle id="f.36" speed="12.964580" pos="147.994186" lane="AB_0"/>
        <vehicle id="f.37" speed="15.616144" pos="95.357278" lane="AB_0"/>
        <vehicle id="f.38" speed="8.830642" pos="26.985736" lane="AB_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="f.25" speed="7.111208" pos="144.651227" lane="BC_0"/>
        <vehicle id="f.26" speed="10.815027" pos="128.459482" lane="BC_0"/>
        <vehicle id="f.27" speed="12.074167" pos="107.433243" lane="BC_0"/>
        <vehicle id="f.28" speed="11.031741" pos="86.041764" lane="BC_0"/>
        <vehicle id="f.29" speed="11.552813" pos="64.313242" lane="BC_0"/>
        <vehicle id="f.30" speed="12.269402" pos="43.055051" lane="BC_0"/>
        <vehicle id="f.31" speed="11.432799" pos="20.804969" lane="BC_0"/>
        <vehicle id="f.32" speed="12.490893" pos="298.597196" lane="AB_0"/>
        <vehicle id="f.33" speed="9.700317" pos="273.856507" lane="AB_0"/>
        <vehicle id="f.34" speed="7.551146" pos="254.478172" lane="AB_0"/>
        <vehicle id="f.35" speed="10.063573" pos="230.782180" lane="AB_0"/>
        <vehicle id="f.36" speed="13.510012" pos="161.504199" lane="AB_0"/>
        <vehicle id="f.37" speed="15.516945" pos="110.874222" lane="AB_0"/>
        <vehicle id="f.38" speed="11.395077" pos="38.380814" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="5.100000" lane="AB_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="f.25" speed="3.482430" pos="148.133657" lane="BC_0"/>
        <vehicle id="f.26" speed="7.143572" pos="135.603054" lane="BC_0"/>
        <vehicle id="f.27" speed="10.494853" pos="117.928096" lane="BC_0"/>
        <vehicle id="f.28" speed="12.408154" pos="98.449917" lane="BC_0"/>
        <vehicle id="f.29" speed="11.709384" pos="76.022627" lane="BC_0"/>
        <vehicle id="f.30" speed="12.043792" pos="55.098843" lane="BC_0"/>
        <vehicle id="f.31" speed="12.319365" pos="33.124334" lane="BC_0"/>
        <vehicle id="f.32" speed="11.632047" pos="10.229243" lane="BC_0"/>
        <vehicle id="f.33" speed="11.375183" pos="285.231690" lane="AB_0"/>
        <vehicle id="f.34" speed="9.200579" pos="263.678752" lane="AB_0"/>
        <vehicle id="f.35" speed="10.204707" pos="240.986887" lane="AB_0"/>
        <vehicle id="f.36" speed="12.744085" pos="174.248284" lane="AB_0"/>
        <vehicle id="f.37" speed="15.559501" pos="126.433723" lane="AB_0"/>
        <vehicle id="f.38" speed="13.838533" pos="52.219347" lane="AB_0"/>
        <vehicle id="f.39" speed="1.432138" pos="6.532138" lane="AB_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="f.25" speed="0.732509" pos="148.866166" lane="BC_0"/>
        <vehicle id="f.26" speed="3.662715" pos="139.265768" lane="BC_0"/>
        <vehicle id="f.27" speed="7.912717" pos="125.840813" lane="BC_0"/>
        <vehicle id="f.28" speed="10.440991" pos="108.890909" lane="BC_0"/>
        <vehicle id="f.29" speed="11.720567" pos="87.743194" lane="BC_0"/>
        <vehicle id="f.30" speed="11.008726" pos="66.107569" lane="BC_0"/>
        <vehicle id="f.31" speed="12.703746" pos="45.828079" lane="BC_0"/>
        <vehicle id="f.32" speed="12.710710" pos="22.939953" lane="BC_0"/>
        <vehicle id="f.33" speed="12.326846" pos="297.558536" lane="AB_0"/>
        <vehicle id="f.34" speed="11.429258" pos="275.108010" lane="AB_0"/>
        <vehicle id="f.35" speed="10.405538" pos="251.392425" lane="AB_0"/>
        <vehicle id="f.36" speed="12.295902" pos="186.544186" lane="AB_0"/>
        <vehicle id="f.37" speed="16.135672" pos="142.569395" lane="AB_0"/>
        <vehicle id="f.38" speed="14.416570" pos="66.635918" lane="AB_0"/>
        <vehicle id="f.39" speed="2.736041" pos="9.268179" lane="AB_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="f.25" speed="0.126012" pos="148.992178" lane="BC_0"/>
        <vehicle id="f.26" speed="1.174124" pos="140.439893" lane="BC_0"/>
        <vehicle id="f.27" speed="4.020326" pos="129.861139" lane="BC_0"/>
        <vehicle id="f.28" speed="7.432946" pos="116.323855" lane="BC_0"/>
        <vehicle id="f.29" speed="10.836905" pos="98.580099" lane="BC_0"/>
        <vehicle id="f.30" speed="11.921990" pos="78.029558" lane="BC_0"/>
        <vehicle id="f.31" speed="10.708315" pos="56.536395" lane="BC_0"/>
        <vehicle id="f.32" speed="12.573130" pos="35.513083" lane="BC_0"/>
        <vehicle id="f.33" speed="13.501720" pos="11.060256" lane="BC_0"/>
        <vehicle id="f.34" speed="12.428605" pos="287.536614" lane="AB_0"/>
        <vehicle id="f.35" speed="12.735739" pos="264.128164" lane="AB_0"/>
        <vehicle id="f.36" speed="12.917048" pos="199.461234" lane="AB_0"/>
        <vehicle id="f.37" speed="16.101555" pos="158.670951" lane="AB_0"/>
        <vehicle id="f.38" speed="14.664011" pos="81.299929" lane="AB_0"/>
        <vehicle id="f.39" speed="4.208643" pos="13.476821" lane="AB_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="f.25" speed="0.005273" pos="148.997451" lane="BC_0"/>
        <vehicle id="f.26" speed="0.847431" pos="141.287324" lane="BC_0"/>
        <vehicle id="f.27" speed="2.917215" pos="132.778354" lane="BC_0"/>
        <vehicle id="f.28" speed="4.336463" pos="120.660318" lane="BC_0"/>
        <vehicle id="f.29" speed="8.411913" pos="106.992012" lane="BC_0"/>
        <vehicle id="f.30" speed="11.457956" pos="89.487514" lane="BC_0"/>
        <vehicle id="f.31" speed="12.198066" pos="68.734461" lane="BC_0"/>
        <vehicle id="f.32" speed="11.216056" pos="46.729139" lane="BC_0"/>
        <vehicle id="f.33" speed="12.815345" pos="23.875600" lane="BC_0"/>
        <vehicle id="f.34" speed="12.976756" pos="0.513371" lane="BC_0"/>
        <vehicle id="f.35" speed="13.047742" pos="277.175906" lane="AB_0"/>
        <vehicle id="f.36" speed="12.946099" pos="212.407333" lane="AB_0"/>
        <vehicle id="f.37" speed="15.436935" pos="174.107885" lane="AB_0"/>
        <vehicle id="f.38" speed="14.930419" pos="96.230348" lane="AB_0"/>
        <vehicle id="f.39" speed="5.650006" pos="19.126827" lane="AB_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="f.25" speed="1.883063" pos="0.880514" lane="CD_0"/>
        <vehicle id="f.26" speed="0.154795" pos="141.442119" lane="BC_0"/>
        <vehicle id="f.27" speed="0.611003" pos="133.389357" lane="BC_0"/>
        <vehicle id="f.28" speed="4.499796" pos="125.160113" lane="BC_0"/>
        <vehicle id="f.29" speed="5.320666" pos="112.312678" lane="BC_0"/>
        <vehicle id="f.30" speed="8.887910" pos="98.375424" lane="BC_0"/>
        <vehicle id="f.31" speed="11.803284" pos="80.537745" lane="BC_0"/>
        <vehicle id="f.32" speed="12.735802" pos="59.464941" lane="BC_0"/>
        <vehicle id="f.33" speed="11.742668" pos="35.618268" lane="BC_0"/>
        <vehicle id="f.34" speed="13.655189" pos="14.168560" lane="BC_0"/>
        <vehicle id="f.35" speed="13.459171" pos="290.635077" lane="AB_0"/>
        <vehicle id="f.36" speed="13.106620" pos="225.513953" lane="AB_0"/>
        <vehicle id="f.37" speed="15.630258" pos="189.738144" lane="AB_0"/>
        <vehicle id="f.38" speed="15.141569" pos="111.371917" lane="AB_0"/>
        <vehicle id="f.39" speed="8.038986" pos="27.165814" lane="AB_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="f.25" speed="4.000664" pos="4.881178" lane="CD_0"/>
        <vehicle id="f.26" speed="1.190640" pos="142.632759" lane="BC_0"/>
        <vehicle id="f.27" speed="0.335105" pos="133.724462" lane="BC_0"/>
        <vehicle id="f.28" speed="0.579172" pos="125.739286" lane="BC_0"/>
        <vehicle id="f.29" speed="3.991399" pos="116.304077" lane="BC_0"/>
        <vehicle id="f.30" speed="5.470040" pos="103.845464" lane="BC_0"/>
        <vehicle id="f.31" speed="9.360532" pos="89.898277" lane="BC_0"/>
        <vehicle id="f.32" speed="11.276194" pos="70.741135" lane="BC_0"/>
        <vehicle id="f.33" speed="13.784901" pos="49.403169" lane="BC_0"/>
        <vehicle id="f.34" speed="11.311605" pos="25.480165" lane="BC_0"/>
        <vehicle id="f.35" speed="12.956826" pos="3.591903" lane="BC_0"/>
        <vehicle id="f.36" speed="13.200811" pos="238.714764" lane="AB_0"/>
        <vehicle id="f.37" speed="15.675021" pos="205.413165" lane="AB_0"/>
        <vehicle id="f.38" speed="14.268963" pos="125.640879" lane="AB_0"/>
        <vehicle id="f.39" speed="9.405713" pos="36.571526" lane="AB_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="f.25" speed="5.454110" pos="10.335288" lane="CD_0"/>
        <vehicle id="f.26" speed="3.129450" pos="145.762209" lane="BC_0"/>
        <vehicle id="f.27" speed="1.243605" pos="134.968067" lane="BC_0"/>
        <vehicle id="f.28" speed="0.242506" pos="125.981792" lane="BC_0"/>
        <vehicle id="f.29" speed="1.905670" pos="118.209747" lane="BC_0"/>
        <vehicle id="f.30" speed="3.819707" pos="107.665172" lane="BC_0"/>
        <vehicle id="f.31" speed="5.355012" pos="95.253289" lane="BC_0"/>
        <vehicle id="f.32" speed="8.865081" pos="79.606216" lane="BC_0"/>
        <vehicle id="f.33" speed="11.363139" pos="60.766308" lane="BC_0"/>
        <vehicle id="f.34" speed="12.558213" pos="38.038378" lane="BC_0"/>
        <vehicle id="f.35" speed="12.318348" pos="15.910252" lane="BC_0"/>
        <vehicle id="f.36" speed="13.166514" pos="251.881278" lane="AB_0"/>
        <vehicle id="f.37" speed="15.458188" pos="220.871353" lane="AB_0"/>
        <vehicle id="f.38" speed="14.356432" pos="139.997312" lane="AB_0"/>
        <vehicle id="f.39" speed="11.170720" pos="47.742246" lane="AB_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="f.25" speed="7.314120" pos="17.649407" lane="CD_0"/>
        <vehicle id="f.26" speed="4.769116" pos="0.531325" lane="CD_0"/>
        <vehicle id="f.27" speed="2.810208" pos="137.778275" lane="BC_0"/>
        <vehicle id="f.28" speed="0.910950" pos="126.892742" lane="BC_0"/>
        <vehicle id="f.29" speed="0.151171" pos="118.360918" lane="BC_0"/>
        <vehicle id="f.30" speed="2.987219" pos="110.652390" lane="BC_0"/>
        <vehicle id="f.31" speed="3.594518" pos="98.847807" lane="BC_0"/>
        <vehicle id="f.32" speed="6.621327" pos="86.227543" lane="BC_0"/>
        <vehicle id="f.33" speed="9.298574" pos="70.064882" lane="BC_0"/>
        <vehicle id="f.34" speed="12.155098" pos="50.193476" lane="BC_0"/>
        <vehicle id="f.35" speed="13.237551" pos="29.147803" lane="BC_0"/>
        <vehicle id="f.36" speed="12.798316" pos="264.679594" lane="AB_0"/>
        <vehicle id="f.37" speed="14.553985" pos="235.425337" lane="AB_0"/>
        <vehicle id="f.38" speed="14.897161" pos="154.894473" lane="AB_0"/>
        <vehicle id="f.39" speed="12.337142" pos="60.079388" lane="AB_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="f.25" speed="9.882886" pos="27.532293" lane="CD_0"/>
        <vehicle id="f.26" speed="6.936900" pos="7.468225" lane="CD_0"/>
        <vehicle id="f.27" speed="3.910967" pos="141.689242" lane="BC_0"/>
        <vehicle id="f.28" speed="2.112492" pos="129.005233" lane="BC_0"/>
        <vehicle id="f.29" speed="0.685023" pos="119.045941" lane="BC_0"/>
        <vehicle id="f.30" speed="0.152259" pos="110.804649" lane="BC_0"/>
        <vehicle id="f.31" speed="4.001614" pos="102.849421" lane="BC_0"/>
        <vehicle id="f.32" speed="3.937774" pos="90.165318" lane="BC_0"/>
        <vehicle id="f.33" speed="6.497102" pos="76.561984" lane="BC_0"/>
        <vehicle id="f.34" speed="9.915420" pos="60.108896" lane="BC_0"/>
        <vehicle id="f.35" speed="11.498194" pos="40.645996" lane="BC_0"/>
        <vehicle id="f.36" speed="13.264371" pos="277.943964" lane="AB_0"/>
        <vehicle id="f.37" speed="14.058808" pos="249.484145" lane="AB_0"/>
        <vehicle id="f.38" speed="14.051613" pos="168.946087" lane="AB_0"/>
        <vehicle id="f.39" speed="12.303803" pos="72.383191" lane="AB_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="f.25" speed="11.370231" pos="38.902525" lane="CD_0"/>
        <vehicle id="f.26" speed="9.130781" pos="16.599006" lane="CD_0"/>
        <vehicle id="f.27" speed="6.278619" pos="147.967861" lane="BC_0"/>
        <vehicle id="f.28" speed="3.915724" pos="132.920957" lane="BC_0"/>
        <vehicle id="f.29" speed="1.637354" pos="120.683295" lane="BC_0"/>
        <vehicle id="f.30" speed="0.672049" pos="111.476698" lane="BC_0"/>
        <vehicle id="f.31" speed="0.365314" pos="103.214735" lane="BC_0"/>
        <vehicle id="f.32" speed="4.106905" pos="94.272222" lane="BC_0"/>
        <vehicle id="f.33" speed="4.879114" pos="81.441098" lane="BC_0"/>
        <vehicle id="f.34" speed="6.945225" pos="67.054121" lane="BC_0"/>
        <vehicle id="f.35" speed="9.916776" pos="50.562772" lane="BC_0"/>
        <vehicle id="f.36" speed="13.472983" pos="291.416948" lane="AB_0"/>
        <vehicle id="f.37" speed="14.938955" pos="264.423100" lane="AB_0"/>
        <vehicle id="f.38" speed="14.807614" pos="183.753701" lane="AB_0"/>
        <vehicle id="f.39" speed="12.166360" pos="84.549551" lane="AB_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="f.25" speed="11.534756" pos="50.437281" lane="CD_0"/>
        <vehicle id="f.26" speed="10.511774" pos="27.110780" lane="CD_0"/>
        <vehicle id="f.27" speed="8.386037" pos="6.353899" lane="CD_0"/>
        <vehicle id="f.28" speed="6.216273" pos="139.137230" lane="BC_0"/>
        <vehicle id="f.29" speed="3.385646" pos="124.068941" lane="BC_0"/>
        <vehicle id="f.30" speed="1.384768" pos="112.861467" lane="BC_0"/>
        <vehicle id="f.31" speed="0.701331" pos="103.916066" lane="BC_0"/>
        <vehicle id="f.32" speed="1.232349" pos="95.504572" lane="BC_0"/>
        <vehicle id="f.33" speed="3.803700" pos="85.244798" lane="BC_0"/>
        <vehicle id="f.34" speed="5.390946" pos="72.445067" lane="BC_0"/>
        <vehicle id="f.35" speed="7.926805" pos="58.489577" lane="BC_0"/>
        <vehicle id="f.36" speed="12.470263" pos="3.887211" lane="BC_0"/>
        <vehicle id="f.37" speed="14.239228" pos="278.662328" lane="AB_0"/>
        <vehicle id="f.38" speed="14.073566" pos="197.827267" lane="AB_0"/>
        <vehicle id="f.39" speed="11.384166" pos="95.933717" lane="AB_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="f.25" speed="11.101265" pos="61.538546" lane="CD_0"/>
        <vehicle id="f.26" speed="11.915646" pos="39.026426" lane="CD_0"/>
        <vehicle id="f.27" speed="10.613877" pos="16.967776" lane="CD_0"/>
        <vehicle id="f.28" speed="8.662826" pos="147.800056" lane="BC_0"/>
        <vehicle id="f.29" speed="5.373106" pos="129.442047" lane="BC_0"/>
        <vehicle id="f.30" speed="3.156243" pos="116.017710" lane="BC_0"/>
        <vehicle id="f.31" speed="1.120116" pos="105.036183" lane="BC_0"/>
        <vehicle id="f.32" speed="0.845357" pos="96.349928" lane="BC_0"/>
        <vehicle id="f.33" speed="2.529879" pos="87.774677" lane="BC_0"/>
        <vehicle id="f.34" speed="4.282623" pos="76.727690" lane="BC_0"/>
        <vehicle id="f.35" speed="5.837553" pos="64.327131" lane="BC_0"/>
        <vehicle id="f.36" speed="12.886421" pos="16.773631" lane="BC_0"/>
        <vehicle id="f.37" speed="13.852262" pos="292.514590" lane="AB_0"/>
        <vehicle id="f.38" speed="15.273020" pos="213.100287" lane="AB_0"/>
        <vehicle id="f.39" speed="12.459550" pos="108.393267" lane="AB_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="f.25" speed="11.804314" pos="73.342860" lane="CD_0"/>
        <vehicle id="f.26" speed="11.614105" pos="50.640531" lane="CD_0"/>
        <vehicle id="f.27" speed="11.952856" pos="28.920632" lane="CD_0"/>
        <vehicle id="f.28" speed="10.283606" pos="8.083663" lane="CD_0"/>
        <vehicle id="f.29" speed="6.786776" pos="136.228823" lane="BC_0"/>
        <vehicle id="f.30" speed="4.624951" pos="120.642661" lane="BC_0"/>
        <vehicle id="f.31" speed="2.608328" pos="107.644511" lane="BC_0"/>
        <vehicle id="f.32" speed="0.958400" pos="97.308329" lane="BC_0"/>
        <vehicle id="f.33" speed="0.850953" pos="88.625630" lane="BC_0"/>
        <vehicle id="f.34" speed="3.416726" pos="80.144416" lane="BC_0"/>
        <vehicle id="f.35" speed="4.484349" pos="68.811480" lane="BC_0"/>
        <vehicle id="f.36" speed="13.288190" pos="30.061821" lane="BC_0"/>
        <vehicle id="f.37" speed="13.451758" pos="5.966348" lane="BC_0"/>
        <vehicle id="f.38" speed="14.715179" pos="227.815466" lane="AB_0"/>
        <vehicle id="f.39" speed="12.432767" pos="120.826034" lane="AB_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="f.25" speed="11.699172" pos="85.042032" lane="CD_0"/>
        <vehicle id="f.26" speed="12.345762" pos="62.986292" lane="CD_0"/>
        <vehicle id="f.27" speed="12.319897" pos="41.240529" lane="CD_0"/>
        <vehicle id="f.28" speed="12.303741" pos="20.387403" lane="CD_0"/>
        <vehicle id="f.29" speed="8.990486" pos="145.219310" lane="BC_0"/>
        <vehicle id="f.30" speed="6.210704" pos="126.853365" lane="BC_0"/>
        <vehicle id="f.31" speed="3.777133" pos="111.421644" lane="BC_0"/>
        <vehicle id="f.32" speed="2.694733" pos="100.003062" lane="BC_0"/>
        <vehicle id="f.33" speed="1.088361" pos="89.713991" lane="BC_0"/>
        <vehicle id="f.34" speed="0.895289" pos="81.039705" lane="BC_0"/>
        <vehicle id="f.35" speed="2.821282" pos="71.632762" lane="BC_0"/>
        <vehicle id="f.36" speed="13.417493" pos="43.479314" lane="BC_0"/>
        <vehicle id="f.37" speed="12.987409" pos="18.953757" lane="BC_0"/>
        <vehicle id="f.38" speed="14.684703" pos="242.500169" lane="AB_0"/>
        <vehicle id="f.39" speed="12.412037" pos="133.238071" lane="AB_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="f.25" speed="11.911036" pos="96.953068" lane="CD_0"/>
        <vehicle id="f.26" speed="11.482825" pos="74.469117" lane="CD_0"/>
        <vehicle id="f.27" speed="12.037012" pos="53.277542" lane="CD_0"/>
        <vehicle id="f.28" speed="12.385181" pos="32.772584" lane="CD_0"/>
        <vehicle id="f.29" speed="11.110514" pos="6.329824" lane="CD_0"/>
        <vehicle id="f.30" speed="7.519694" pos="134.373058" lane="BC_0"/>
        <vehicle id="f.31" speed="5.808080" pos="117.229723" lane="BC_0"/>
        <vehicle id="f.32" speed="3.377710" pos="103.380771" lane="BC_0"/>
        <vehicle id="f.33" speed="1.770902" pos="91.484893" lane="BC_0"/>
        <vehicle id="f.34" speed="1.151977" pos="82.191681" lane="BC_0"/>
        <vehicle id="f.35" speed="1.585030" pos="73.217792" lane="BC_0"/>
        <vehicle id="f.36" speed="11.011746" pos="54.491061" lane="BC_0"/>
        <vehicle id="f.37" speed="13.530324" pos="32.484081" lane="BC_0"/>
        <vehicle id="f.38" speed="15.187846" pos="257.688016" lane="AB_0"/>
        <vehicle id="f.39" speed="11.360154" pos="144.598225" lane="AB_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="f.25" speed="11.940651" pos="108.893719" lane="CD_0"/>
        <vehicle id="f.26" speed="12.235229" pos="86.704346" lane="CD_0"/>
        <vehicle id="f.27" speed="11.748968" pos="65.026509" lane="CD_0"/>
        <vehicle id="f.28" speed="11.956796" pos="44.729380" lane="CD_0"/>
        <vehicle id="f.29" speed="12.862711" pos="19.192535" lane="CD_0"/>
        <vehicle id="f.30" speed="9.560134" pos="143.933193" lane="BC_0"/>
        <vehicle id="f.31" speed="8.276554" pos="125.506278" lane="BC_0"/>
        <vehicle id="f.32" speed="5.866566" pos="109.247337" lane="BC_0"/>
        <vehicle id="f.33" speed="4.183988" pos="95.668881" lane="BC_0"/>
        <vehicle id="f.34" speed="1.386900" pos="83.578581" lane="BC_0"/>
        <vehicle id="f.35" speed="1.051520" pos="74.269312" lane="BC_0"/>
        <vehicle id="f.36" speed="6.832880" pos="61.323940" lane="BC_0"/>
        <vehicle id="f.37" speed="11.271789" pos="43.755870" lane="BC_0"/>
        <vehicle id="f.38" speed="14.970967" pos="272.658983" lane="AB_0"/>
        <vehicle id="f.39" speed="11.796739" pos="156.394964" lane="AB_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="f.25" speed="11.982991" pos="120.876709" lane="CD_0"/>
        <vehicle id="f.26" speed="11.600304" pos="98.304650" lane="CD_0"/>
        <vehicle id="f.27" speed="11.770218" pos="76.796728" lane="CD_0"/>
        <vehicle id="f.28" speed="12.051583" pos="56.780964" lane="CD_0"/>
        <vehicle id="f.29" speed="12.330251" pos="31.522786" lane="CD_0"/>
        <vehicle id="f.30" speed="11.632007" pos="5.565200" lane="CD_0"/>
        <vehicle id="f.31" speed="9.864599" pos="135.370876" lane="BC_0"/>
        <vehicle id="f.32" speed="7.814214" pos="117.061551" lane="BC_0"/>
        <vehicle id="f.33" speed="5.072388" pos="100.741269" lane="BC_0"/>
        <vehicle id="f.34" speed="3.453247" pos="87.031829" lane="BC_0"/>
        <vehicle id="f.35" speed="1.418915" pos="75.688227" lane="BC_0"/>
        <vehicle id="f.36" speed="4.200527" pos="65.524468" lane="BC_0"/>
        <vehicle id="f.37" speed="8.091628" pos="51.847498" lane="BC_0"/>
        <vehicle id="f.38" speed="12.818958" pos="285.477941" lane="AB_0"/>
        <vehicle id="f.39" speed="12.426504" pos="168.821468" lane="AB_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="f.25" speed="11.903336" pos="132.780045" lane="CD_0"/>
        <vehicle id="f.26" speed="12.497548" pos="110.802199" lane="CD_0"/>
        <vehicle id="f.27" speed="11.373954" pos="88.170681" lane="CD_0"/>
        <vehicle id="f.28" speed="11.835850" pos="68.616814" lane="CD_0"/>
        <vehicle id="f.29" speed="12.761978" pos="44.284764" lane="CD_0"/>
        <vehicle id="f.30" speed="13.455938" pos="19.021138" lane="CD_0"/>
        <vehicle id="f.31" speed="11.751195" pos="147.122071" lane="BC_0"/>
        <vehicle id="f.32" speed="9.632758" pos="126.694309" lane="BC_0"/>
        <vehicle id="f.33" speed="7.389303" pos="108.130572" lane="BC_0"/>
        <vehicle id="f.34" speed="4.865570" pos="91.897399" lane="BC_0"/>
        <vehicle id="f.35" speed="3.228208" pos="78.916435" lane="BC_0"/>
        <vehicle id="f.36" speed="2.120979" pos="67.645447" lane="BC_0"/>
        <vehicle id="f.37" speed="4.254976" pos="56.102474" lane="BC_0"/>
        <vehicle id="f.38" speed="8.682268" pos="294.160209" lane="AB_0"/>
        <vehicle id="f.39" speed="12.223347" pos="181.044815" lane="AB_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="f.25" speed="10.840142" pos="143.620187" lane="CD_0"/>
        <vehicle id="f.26" speed="12.692735" pos="123.494933" lane="CD_0"/>
        <vehicle id="f.27" speed="11.937630" pos="100.108311" lane="CD_0"/>
        <vehicle id="f.28" speed="11.559167" pos="80.175981" lane="CD_0"/>
        <vehicle id="f.29" speed="12.859312" pos="57.144077" lane="CD_0"/>
        <vehicle id="f.30" speed="13.982323" pos="33.003461" lane="CD_0"/>
        <vehicle id="f.31" speed="13.200057" pos="10.322128" lane="CD_0"/>
        <vehicle id="f.32" speed="12.011276" pos="138.705584" lane="BC_0"/>
        <vehicle id="f.33" speed="9.970405" pos="118.100977" lane="BC_0"/>
        <vehicle id="f.34" speed="7.241095" pos="99.138494" lane="BC_0"/>
        <vehicle id="f.35" speed="4.176352" pos="83.092786" lane="BC_0"/>
        <vehicle id="f.36" speed="3.596485" pos="71.241932" lane="BC_0"/>
        <vehicle id="f.37" speed="3.466499" pos="59.568973" lane="BC_0"/>
        <vehicle id="f.38" speed="4.549400" pos="298.709609" lane="AB_0"/>
        <vehicle id="f.39" speed="12.364748" pos="193.409563" lane="AB_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="f.25" speed="11.977757" pos="155.597944" lane="CD_0"/>
        <vehicle id="f.26" speed="10.181744" pos="133.676678" lane="CD_0"/>
        <vehicle id="f.27" speed="12.403458" pos="112.511770" lane="CD_0"/>
        <vehicle id="f.28" speed="11.365230" pos="91.541211" lane="CD_0"/>
        <vehicle id="f.29" speed="12.211222" pos="69.355298" lane="CD_0"/>
        <vehicle id="f.30" speed="12.670016" pos="45.673477" lane="CD_0"/>
        <vehicle id="f.31" speed="13.450287" pos="23.772415" lane="CD_0"/>
        <vehicle id="f.32" speed="12.767545" pos="1.473129" lane="CD_0"/>
        <vehicle id="f.33" speed="12.052111" pos="130.153089" lane="BC_0"/>
        <vehicle id="f.34" speed="9.607699" pos="108.746193" lane="BC_0"/>
        <vehicle id="f.35" speed="5.602902" pos="88.695689" lane="BC_0"/>
        <vehicle id="f.36" speed="4.074711" pos="75.316642" lane="BC_0"/>
        <vehicle id="f.37" speed="4.148116" pos="63.717089" lane="BC_0"/>
        <vehicle id="f.38" speed="0.207171" pos="298.916780" lane="AB_0"/>
        <vehicle id="f.39" speed="12.103446" pos="205.513009" lane="AB_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="f.25" speed="11.465732" pos="167.063676" lane="CD_0"/>
        <vehicle id="f.26" speed="11.510628" pos="145.187305" lane="CD_0"/>
        <vehicle id="f.27" speed="11.162400" pos="123.674170" lane="CD_0"/>
        <vehicle id="f.28" speed="12.496734" pos="104.037944" lane="CD_0"/>
        <vehicle id="f.29" speed="11.827748" pos="81.183047" lane="CD_0"/>
        <vehicle id="f.30" speed="12.743318" pos="58.416795" lane="CD_0"/>
        <vehicle id="f.31" speed="12.874914" pos="36.647329" lane="CD_0"/>
        <vehicle id="f.32" speed="12.570175" pos="14.043304" lane="CD_0"/>
        <vehicle id="f.33" speed="13.063161" pos="143.216249" lane="BC_0"/>
        <vehicle id="f.34" speed="11.345724" pos="120.091917" lane="BC_0"/>
        <vehicle id="f.35" speed="8.020746" pos="96.716435" lane="BC_0"/>
        <vehicle id="f.36" speed="5.400316" pos="80.716958" lane="BC_0"/>
        <vehicle id="f.37" speed="2.879367" pos="66.596456" lane="BC_0"/>
        <vehicle id="f.38" speed="0.070469" pos="298.987249" lane="AB_0"/>
        <vehicle id="f.39" speed="11.695989" pos="217.208998" lane="AB_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="f.25" speed="11.465999" pos="178.529675" lane="CD_0"/>
        <vehicle id="f.26" speed="11.935314" pos="157.122620" lane="CD_0"/>
        <vehicle id="f.27" speed="11.378337" pos="135.052507" lane="CD_0"/>
        <vehicle id="f.28" speed="11.192909" pos="115.230853" lane="CD_0"/>
        <vehicle id="f.29" speed="12.718298" pos="93.901345" lane="CD_0"/>
        <vehicle id="f.30" speed="12.919800" pos="71.336596" lane="CD_0"/>
        <vehicle id="f.31" speed="12.929715" pos="49.577044" lane="CD_0"/>
        <vehicle id="f.32" speed="12.870293" pos="26.913598" lane="CD_0"/>
        <vehicle id="f.33" speed="11.737019" pos="4.953269" lane="CD_0"/>
        <vehicle id="f.34" speed="12.941298" pos="133.033215" lane="BC_0"/>
        <vehicle id="f.35" speed="10.024217" pos="106.740651" lane="BC_0"/>
        <vehicle id="f.36" speed="7.442437" pos="88.159395" lane="BC_0"/>
        <vehicle id="f.37" speed="5.297877" pos="71.894333" lane="BC_0"/>
        <vehicle id="f.38" speed="0.010046" pos="298.997295" lane="AB_0"/>
        <vehicle id="f.39" speed="11.672771" pos="228.881769" lane="AB_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="f.25" speed="12.094549" pos="190.624225" lane="CD_0"/>
        <vehicle id="f.26" speed="11.190010" pos="168.312630" lane="CD_0"/>
        <vehicle id="f.27" speed="11.869955" pos="146.922462" lane="CD_0"/>
        <vehicle id="f.28" speed="10.905822" pos="126.136675" lane="CD_0"/>
        <vehicle id="f.29" speed="11.772129" pos="105.673473" lane="CD_0"/>
        <vehicle id="f.30" speed="13.414889" pos="84.751485" lane="CD_0"/>
        <vehicle id="f.31" speed="13.292511" pos="62.869556" lane="CD_0"/>
        <vehicle id="f.32" speed="13.249419" pos="40.163017" lane="CD_0"/>
        <vehicle id="f.33" speed="12.765478" pos="17.718747" lane="CD_0"/>
        <vehicle id="f.34" speed="11.963189" pos="144.996403" lane="BC_0"/>
        <vehicle id="f.35" speed="12.550421" pos="119.291072" lane="BC_0"/>
        <vehicle id="f.36" speed="8.744509" pos="96.903904" lane="BC_0"/>
        <vehicle id="f.37" speed="6.616086" pos="78.510419" lane="BC_0"/>
        <vehicle id="f.38" speed="0.001177" pos="298.998472" lane="AB_0"/>
        <vehicle id="f.39" speed="11.861261" pos="240.743030" lane="AB_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="f.26" speed="11.738809" pos="180.051439" lane="CD_0"/>
        <vehicle id="f.27" speed="11.382624" pos="158.305087" lane="CD_0"/>
        <vehicle id="f.28" speed="11.733292" pos="137.869967" lane="CD_0"/>
        <vehicle id="f.29" speed="10.985364" pos="116.658837" lane="CD_0"/>
        <vehicle id="f.30" speed="11.454545" pos="96.206029" lane="CD_0"/>
        <vehicle id="f.31" speed="12.524946" pos="75.394501" lane="CD_0"/>
        <vehicle id="f.32" speed="12.691396" pos="52.854412" lane="CD_0"/>
        <vehicle id="f.33" speed="13.642450" pos="31.361197" lane="CD_0"/>
        <vehicle id="f.34" speed="13.272524" pos="8.268927" lane="CD_0"/>
        <vehicle id="f.35" speed="12.782392" pos="132.073464" lane="BC_0"/>
        <vehicle id="f.36" speed="10.389493" pos="107.293397" lane="BC_0"/>
        <vehicle id="f.37" speed="9.155513" pos="87.665932" lane="BC_0"/>
        <vehicle id="f.38" speed="0.000380" pos="298.998853" lane="AB_0"/>
        <vehicle id="f.39" speed="12.243739" pos="252.986768" lane="AB_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="f.26" speed="12.477984" pos="192.529423" lane="CD_0"/>
        <vehicle id="f.27" speed="11.506673" pos="169.811760" lane="CD_0"/>
        <vehicle id="f.28" speed="10.802573" pos="148.672540" lane="CD_0"/>
        <vehicle id="f.29" speed="11.513700" pos="128.172537" lane="CD_0"/>
        <vehicle id="f.30" speed="10.981765" pos="107.187795" lane="CD_0"/>
        <vehicle id="f.31" speed="10.920160" pos="86.314661" lane="CD_0"/>
        <vehicle id="f.32" speed="12.707218" pos="65.561630" lane="CD_0"/>
        <vehicle id="f.33" speed="11.826735" pos="43.187931" lane="CD_0"/>
        <vehicle id="f.34" speed="12.531319" pos="20.800246" lane="CD_0"/>
        <vehicle id="f.35" speed="13.094620" pos="145.168084" lane="BC_0"/>
        <vehicle id="f.36" speed="12.601172" pos="119.894570" lane="BC_0"/>
        <vehicle id="f.37" speed="9.916190" pos="97.582123" lane="BC_0"/>
        <vehicle id="f.38" speed="0.000104" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="12.146436" pos="265.133205" lane="AB_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="f.27" speed="12.343241" pos="182.155001" lane="CD_0"/>
        <vehicle id="f.28" speed="11.875710" pos="160.548250" lane="CD_0"/>
        <vehicle id="f.29" speed="10.416434" pos="138.588970" lane="CD_0"/>
        <vehicle id="f.30" speed="12.005299" pos="119.193093" lane="CD_0"/>
        <vehicle id="f.31" speed="11.204237" pos="97.518898" lane="CD_0"/>
        <vehicle id="f.32" speed="11.317952" pos="76.879582" lane="CD_0"/>
        <vehicle id="f.33" speed="12.932836" pos="56.120768" lane="CD_0"/>
        <vehicle id="f.34" speed="12.292824" pos="33.093069" lane="CD_0"/>
        <vehicle id="f.35" speed="14.117300" pos="9.285384" lane="CD_0"/>
        <vehicle id="f.36" speed="13.438097" pos="133.332667" lane="BC_0"/>
        <vehicle id="f.37" speed="11.795712" pos="109.377834" lane="BC_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="11.476239" pos="276.609444" lane="AB_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="f.27" speed="12.171394" pos="194.326395" lane="CD_0"/>
        <vehicle id="f.28" speed="12.373659" pos="172.921909" lane="CD_0"/>
        <vehicle id="f.29" speed="11.509209" pos="150.098179" lane="CD_0"/>
        <vehicle id="f.30" speed="10.494017" pos="129.687111" lane="CD_0"/>
        <vehicle id="f.31" speed="12.165013" pos="109.683912" lane="CD_0"/>
        <vehicle id="f.32" speed="11.542451" pos="88.422033" lane="CD_0"/>
        <vehicle id="f.33" speed="11.225070" pos="67.345837" lane="CD_0"/>
        <vehicle id="f.34" speed="13.586386" pos="46.679456" lane="CD_0"/>
        <vehicle id="f.35" speed="12.745086" pos="22.030470" lane="CD_0"/>
        <vehicle id="f.36" speed="13.467426" pos="146.800093" lane="BC_0"/>
        <vehicle id="f.37" speed="13.591474" pos="122.969308" lane="BC_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="8.393886" pos="285.003330" lane="AB_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="f.28" speed="12.309134" pos="185.231042" lane="CD_0"/>
        <vehicle id="f.29" speed="12.133883" pos="162.232062" lane="CD_0"/>
        <vehicle id="f.30" speed="10.821814" pos="140.508924" lane="CD_0"/>
        <vehicle id="f.31" speed="10.239715" pos="119.923627" lane="CD_0"/>
        <vehicle id="f.32" speed="11.568338" pos="99.990371" lane="CD_0"/>
        <vehicle id="f.33" speed="11.840759" pos="79.186596" lane="CD_0"/>
        <vehicle id="f.34" speed="11.705377" pos="58.384833" lane="CD_0"/>
        <vehicle id="f.35" speed="13.064116" pos="35.094587" lane="CD_0"/>
        <vehicle id="f.36" speed="13.175938" pos="9.976031" lane="CD_0"/>
        <vehicle id="f.37" speed="13.654665" pos="136.623973" lane="BC_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="4.692188" pos="289.695519" lane="AB_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="f.28" speed="13.914739" pos="199.145781" lane="CD_0"/>
        <vehicle id="f.29" speed="12.788625" pos="175.020686" lane="CD_0"/>
        <vehicle id="f.30" speed="11.666188" pos="152.175112" lane="CD_0"/>
        <vehicle id="f.31" speed="10.817978" pos="130.741605" lane="CD_0"/>
        <vehicle id="f.32" speed="9.753972" pos="109.744343" lane="CD_0"/>
        <vehicle id="f.33" speed="11.595342" pos="90.781938" lane="CD_0"/>
        <vehicle id="f.34" speed="12.010035" pos="70.394869" lane="CD_0"/>
        <vehicle id="f.35" speed="12.680194" pos="47.774781" lane="CD_0"/>
        <vehicle id="f.36" speed="12.225219" pos="22.201250" lane="CD_0"/>
        <vehicle id="f.37" speed="13.223422" pos="149.847395" lane="BC_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="1.641783" pos="291.337302" lane="AB_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="f.29" speed="12.845444" pos="187.866130" lane="CD_0"/>
        <vehicle id="f.30" speed="12.747059" pos="164.922171" lane="CD_0"/>
        <vehicle id="f.31" speed="11.447484" pos="142.189089" lane="CD_0"/>
        <vehicle id="f.32" speed="10.886911" pos="120.631254" lane="CD_0"/>
        <vehicle id="f.33" speed="9.438606" pos="100.220544" lane="CD_0"/>
        <vehicle id="f.34" speed="11.312619" pos="81.707487" lane="CD_0"/>
        <vehicle id="f.35" speed="12.630563" pos="60.405344" lane="CD_0"/>
        <vehicle id="f.36" speed="12.357960" pos="34.559210" lane="CD_0"/>
        <vehicle id="f.37" speed="13.067912" pos="12.915307" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.159707" pos="291.497008" lane="AB_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="f.30" speed="12.960696" pos="177.882867" lane="CD_0"/>
        <vehicle id="f.31" speed="12.526166" pos="154.715255" lane="CD_0"/>
        <vehicle id="f.32" speed="12.023895" pos="132.655149" lane="CD_0"/>
        <vehicle id="f.33" speed="10.686809" pos="110.907353" lane="CD_0"/>
        <vehicle id="f.34" speed="8.917164" pos="90.624651" lane="CD_0"/>
        <vehicle id="f.35" speed="11.174832" pos="71.580175" lane="CD_0"/>
        <vehicle id="f.36" speed="13.014142" pos="47.573352" lane="CD_0"/>
        <vehicle id="f.37" speed="12.423576" pos="25.338883" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000520" pos="291.497528" lane="AB_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="f.30" speed="14.841573" pos="192.724439" lane="CD_0"/>
        <vehicle id="f.31" speed="13.402123" pos="168.117378" lane="CD_0"/>
        <vehicle id="f.32" speed="13.043566" pos="145.698715" lane="CD_0"/>
        <vehicle id="f.33" speed="11.674549" pos="122.581901" lane="CD_0"/>
        <vehicle id="f.34" speed="10.621912" pos="101.246563" lane="CD_0"/>
        <vehicle id="f.35" speed="8.838009" pos="80.418184" lane="CD_0"/>
        <vehicle id="f.36" speed="12.885104" pos="60.458456" lane="CD_0"/>
        <vehicle id="f.37" speed="13.529155" pos="38.868038" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000298" pos="291.497826" lane="AB_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="f.31" speed="14.746642" pos="182.864021" lane="CD_0"/>
        <vehicle id="f.32" speed="12.556470" pos="158.255185" lane="CD_0"/>
        <vehicle id="f.33" speed="13.364534" pos="135.946435" lane="CD_0"/>
        <vehicle id="f.34" speed="11.772565" pos="113.019127" lane="CD_0"/>
        <vehicle id="f.35" speed="10.346168" pos="90.764352" lane="CD_0"/>
        <vehicle id="f.36" speed="9.310653" pos="69.769109" lane="CD_0"/>
        <vehicle id="f.37" speed="13.160872" pos="52.028911" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497826" lane="AB_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="f.31" speed="15.734035" pos="198.598056" lane="CD_0"/>
        <vehicle id="f.32" speed="13.004707" pos="171.259892" lane="CD_0"/>
        <vehicle id="f.33" speed="12.595401" pos="148.541836" lane="CD_0"/>
        <vehicle id="f.34" speed="12.852785" pos="125.871913" lane="CD_0"/>
        <vehicle id="f.35" speed="11.969128" pos="102.733480" lane="CD_0"/>
        <vehicle id="f.36" speed="10.591643" pos="80.360752" lane="CD_0"/>
        <vehicle id="f.37" speed="8.660872" pos="60.689783" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497826" lane="AB_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="f.32" speed="13.514625" pos="184.774517" lane="CD_0"/>
        <vehicle id="f.33" speed="13.344956" pos="161.886792" lane="CD_0"/>
        <vehicle id="f.34" speed="13.349034" pos="139.220947" lane="CD_0"/>
        <vehicle id="f.35" speed="13.244399" pos="115.977879" lane="CD_0"/>
        <vehicle id="f.36" speed="11.822053" pos="92.182805" lane="CD_0"/>
        <vehicle id="f.37" speed="9.935214" pos="70.624997" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000117" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="f.32" speed="13.669535" pos="198.444052" lane="CD_0"/>
        <vehicle id="f.33" speed="13.761397" pos="175.648190" lane="CD_0"/>
        <vehicle id="f.34" speed="12.946679" pos="152.167626" lane="CD_0"/>
        <vehicle id="f.35" speed="12.845402" pos="128.823281" lane="CD_0"/>
        <vehicle id="f.36" speed="13.362793" pos="105.545597" lane="CD_0"/>
        <vehicle id="f.37" speed="12.130454" pos="82.755450" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="f.33" speed="13.478471" pos="189.126661" lane="CD_0"/>
        <vehicle id="f.34" speed="13.548630" pos="165.716256" lane="CD_0"/>
        <vehicle id="f.35" speed="13.474555" pos="142.297836" lane="CD_0"/>
        <vehicle id="f.36" speed="12.324515" pos="117.870112" lane="CD_0"/>
        <vehicle id="f.37" speed="12.960574" pos="95.716024" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="f.34" speed="13.326294" pos="179.042550" lane="CD_0"/>
        <vehicle id="f.35" speed="13.161528" pos="155.459364" lane="CD_0"/>
        <vehicle id="f.36" speed="13.156721" pos="131.026833" lane="CD_0"/>
        <vehicle id="f.37" speed="11.862022" pos="107.578047" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="f.34" speed="13.012691" pos="192.055242" lane="CD_0"/>
        <vehicle id="f.35" speed="12.809719" pos="168.269082" lane="CD_0"/>
        <vehicle id="f.36" speed="12.283014" pos="143.309846" lane="CD_0"/>
        <vehicle id="f.37" speed="13.791632" pos="121.369679" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="f.35" speed="13.587603" pos="181.856685" lane="CD_0"/>
        <vehicle id="f.36" speed="12.917905" pos="156.227751" lane="CD_0"/>
        <vehicle id="f.37" speed="12.640783" pos="134.010462" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="f.35" speed="13.591634" pos="195.448319" lane="CD_0"/>
        <vehicle id="f.36" speed="12.845530" pos="169.073281" lane="CD_0"/>
        <vehicle id="f.37" speed="12.747886" pos="146.758348" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="f.36" speed="13.064539" pos="182.137820" lane="CD_0"/>
        <vehicle id="f.37" speed="13.205932" pos="159.964280" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="f.36" speed="13.126683" pos="195.264502" lane="CD_0"/>
        <vehicle id="f.37" speed="13.076089" pos="173.040369" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="f.37" speed="13.392190" pos="186.432559" lane="CD_0"/>
        <vehicle id="f.38" speed="0.000000" pos="298.998957" lane="AB_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="240.000">
        <vehicle id="f.38" speed="1.955198" pos="0.954155" lane="BC_0"/>
        <vehicle id="f.39" speed="0.000000" pos="291.497943" lane="AB_0"/>
    </timestep>
    <timestep time="241.000">
        <vehicle id="f.38" speed="3.398230" pos="4.352385" lane="BC_0"/>
        <vehicle id="f.39" speed="1.413075" pos="292.911018" lane="AB_0"/>
    </timestep>
    <timestep time="242.000">
        <vehicle id="f.38" speed="4.923818" pos="9.276203" lane="BC_0"/>
        <vehicle id="f.39" speed="3.457663" pos="296.368682" lane="AB_0"/>
    </timestep>
    <timestep time="243.000">
        <vehicle id="f.38" speed="6.603628" pos="15.879831" lane="BC_0"/>
        <vehicle id="f.39" speed="4.349137" pos="0.717819" lane="BC_0"/>
    </timestep>
    <timestep time="244.000">
        <vehicle id="f.38" speed="8.918570" pos="24.798400" lane="BC_0"/>
        <vehicle id="f.39" speed="6.511154" pos="7.228973" lane="BC_0"/>
    </timestep>
    <timestep time="245.000">
        <vehicle id="f.38" speed="11.290824" pos="36.089224" lane="BC_0"/>
        <vehicle id="f.39" speed="8.634691" pos="15.863664" lane="BC_0"/>
    </timestep>
    <timestep time="246.000">
        <vehicle id="f.38" speed="13.034098" pos="49.123323" lane="BC_0"/>
        <vehicle id="f.39" speed="10.195968" pos="26.059632" lane="BC_0"/>
    </timestep>
    <timestep time="247.000">
        <vehicle id="f.38" speed="15.267338" pos="64.390661" lane="BC_0"/>
        <vehicle id="f.39" speed="12.489987" pos="38.549619" lane="BC_0"/>
    </timestep>
    <timestep time="248.000">
        <vehicle id="f.38" speed="14.544292" pos="78.934952" lane="BC_0"/>
        <vehicle id="f.39" speed="12.427265" pos="50.976884" lane="BC_0"/>
    </timestep>
    <timestep time="249.000">
        <vehicle id="f.38" speed="15.211408" pos="94.146360" lane="BC_0"/>
        <vehicle id="f.39" speed="11.261663" pos="62.238547" lane="BC_0"/>
    </timestep>
    <timestep time="250.000">
        <vehicle id="f.38" speed="14.026970" pos="108.173330" lane="BC_0"/>
        <vehicle id="f.39" speed="12.078357" pos="74.316904" lane="BC_0"/>
    </timestep>
    <timestep time="251.000">
        <vehicle id="f.38" speed="14.485373" pos="122.658703" lane="BC_0"/>
        <vehicle id="f.39" speed="11.946516" pos="86.263419" lane="BC_0"/>
    </timestep>
    <timestep time="252.000">
        <vehicle id="f.38" speed="12.347041" pos="135.005743" lane="BC_0"/>
        <vehicle id="f.39" speed="12.253327" pos="98.516746" lane="BC_0"/>
    </timestep>
    <timestep time="253.000">
        <vehicle id="f.38" speed="8.033507" pos="143.039251" lane="BC_0"/>
        <vehicle id="f.39" speed="12.050864" pos="110.567610" lane="BC_0"/>
    </timestep>
    <timestep time="254.000">
        <vehicle id="f.38" speed="4.604928" pos="147.644178" lane="BC_0"/>
        <vehicle id="f.39" speed="11.775712" pos="122.343323" lane="BC_0"/>
    </timestep>
    <timestep time="255.000">
        <vehicle id="f.38" speed="1.012486" pos="148.656664" lane="BC_0"/>
        <vehicle id="f.39" speed="9.556397" pos="131.899719" lane="BC_0"/>
    </timestep>
    <timestep time="256.000">
        <vehicle id="f.38" speed="0.187119" pos="148.843784" lane="BC_0"/>
        <vehicle id="f.39" speed="6.121937" pos="138.021657" lane="BC_0"/>
    </timestep>
    <timestep time="257.000">
        <vehicle id="f.38" speed="0.100737" pos="148.944521" lane="BC_0"/>
        <vehicle id="f.39" speed="2.726538" pos="140.748195" lane="BC_0"/>
    </timestep>
    <timestep time="258.000">
        <vehicle id="f.38" speed="0.054462" pos="148.998983" lane="BC_0"/>
        <vehicle id="f.39" speed="0.430322" pos="141.178517" lane="BC_0"/>
    </timestep>
    <timestep time="259.000">
        <vehicle id="f.38" speed="0.000000" pos="148.998983" lane="BC_0"/>
        <vehicle id="f.39" speed="0.246793" pos="141.425310" lane="BC_0"/>
    </timestep>
    <timestep time="260.000">
        <vehicle id="f.38" speed="2.529577" pos="1.528560" lane="CD_0"/>
        <vehicle id="f.39" speed="0.053829" pos="141.479139" lane="BC_0"/>
    </timestep>
    <timestep time="261.000">
        <vehicle id="f.38" speed="4.103079" pos="5.631638" lane="CD_0"/>
        <vehicle id="f.39" speed="2.427634" pos="143.906773" lane="BC_0"/>
    </timestep>
    <timestep time="262.000">
        <vehicle id="f.38" speed="6.533931" pos="12.165569" lane="CD_0"/>
        <vehicle id="f.39" speed="2.951991" pos="146.858765" lane="BC_0"/>
    </timestep>
    <timestep time="263.000">
        <vehicle id="f.38" speed="8.898933" pos="21.064503" lane="CD_0"/>
        <vehicle id="f.39" speed="4.870437" pos="1.729202" lane="CD_0"/>
    </timestep>
    <timestep time="264.000">
        <vehicle id="f.38" speed="11.479011" pos="32.543514" lane="CD_0"/>
        <vehicle id="f.39" speed="6.627260" pos="8.356462" lane="CD_0"/>
    </timestep>
    <timestep time="265.000">
        <vehicle id="f.38" speed="12.968080" pos="45.511593" lane="CD_0"/>
        <vehicle id="f.39" speed="8.101499" pos="16.457961" lane="CD_0"/>
    </timestep>
    <timestep time="266.000">
        <vehicle id="f.38" speed="15.121443" pos="60.633036" lane="CD_0"/>
        <vehicle id="f.39" speed="10.275974" pos="26.733934" lane="CD_0"/>
    </timestep>
    <timestep time="267.000">
        <vehicle id="f.38" speed="14.544254" pos="75.177290" lane="CD_0"/>
        <vehicle id="f.39" speed="11.807918" pos="38.541852" lane="CD_0"/>
    </timestep>
    <timestep time="268.000">
        <vehicle id="f.38" speed="15.093847" pos="90.271137" lane="CD_0"/>
        <vehicle id="f.39" speed="11.879885" pos="50.421737" lane="CD_0"/>
    </timestep>
    <timestep time="269.000">
        <vehicle id="f.38" speed="14.223080" pos="104.494217" lane="CD_0"/>
        <vehicle id="f.39" speed="11.755494" pos="62.177231" lane="CD_0"/>
    </timestep>
    <timestep time="270.000">
        <vehicle id="f.38" speed="14.421108" pos="118.915325" lane="CD_0"/>
        <vehicle id="f.39" speed="11.726065" pos="73.903296" lane="CD_0"/>
    </timestep>
    <timestep time="271.000">
        <vehicle id="f.38" speed="14.926279" pos="133.841605" lane="CD_0"/>
        <vehicle id="f.39" speed="12.011086" pos="85.914382" lane="CD_0"/>
    </timestep>
    <timestep time="272.000">
        <vehicle id="f.38" speed="14.424268" pos="148.265872" lane="CD_0"/>
        <vehicle id="f.39" speed="11.271073" pos="97.185455" lane="CD_0"/>
    </timestep>
    <timestep time="273.000">
        <vehicle id="f.38" speed="14.455287" pos="162.721159" lane="CD_0"/>
        <vehicle id="f.39" speed="12.186003" pos="109.371458" lane="CD_0"/>
    </timestep>
    <timestep time="274.000">
        <vehicle id="f.38" speed="15.213598" pos="177.934757" lane="CD_0"/>
        <vehicle id="f.39" speed="11.849205" pos="121.220663" lane="CD_0"/>
    </timestep>
    <timestep time="275.000">
        <vehicle id="f.38" speed="14.140668" pos="192.075425" lane="CD_0"/>
        <vehicle id="f.39" speed="11.924357" pos="133.145019" lane="CD_0"/>
    </timestep>
    <timestep time="276.000">
        <vehicle id="f.39" speed="11.670781" pos="144.815800" lane="CD_0"/>
    </timestep>
    <timestep time="277.000">
        <vehicle id="f.39" speed="12.419254" pos="157.235054" lane="CD_0"/>
    </timestep>
    <timestep time="278.000">
        <vehicle id="f.39" speed="11.937375" pos="169.172428" lane="CD_0"/>
    </timestep>
    <timestep time="279.000">
        <vehicle id="f.39" speed="11.674700" pos="180.847128" lane="CD_0"/>
    </timestep>
    <timestep time="280.000">
        <vehicle id="f.39" speed="11.699374" pos="192.546503" lane="CD_0"/>
    </timestep>
    <timestep time="281.000"/>
    <timestep time="282.000"/>
    <timestep time="283.000"/>
    <timestep time="284.000"/>
    <timestep time="285.000"/>
    <timestep time="286.000"/>
    <timestep time="287.000"/>
    <timestep time="288.000"/>
    <timestep time="289.000"/>
    <timestep time="290.000"/>
    <timestep time="291.000"/>
    <timestep time="292.000"/>
    <timestep time="293.000"/>
    <timestep time="294.000"/>
    <timestep time="295.000"/>
    <timestep time="296.000"/>
    <timestep time="297.000"/>
    <timestep time="298.000"/>
    <timestep time="299.000"/>
</fcd-export>
