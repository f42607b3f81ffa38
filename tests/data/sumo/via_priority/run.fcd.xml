<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="b.0" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="b.0" speed="1.514705" pos="6.614705" lane="out_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="b.0" speed="3.552401" pos="10.167106" lane="out_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="a.0" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.0" speed="6.016166" pos="16.183272" lane="out_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="a.0" speed="2.450429" pos="7.550429" lane="in_0"/>
        <vehicle id="b.0" speed="8.574859" pos="24.758131" lane="out_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="a.0" speed="4.404509" pos="11.954938" lane="in_0"/>
        <vehicle id="b.0" speed="10.206826" pos="34.964957" lane="out_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="a.0" speed="6.212723" pos="18.167661" lane="in_0"/>
        <vehicle id="b.0" speed="11.990621" pos="46.955578" lane="out_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="a.0" speed="8.678934" pos="26.846595" lane="in_0"/>
        <vehicle id="b.0" speed="12.703236" pos="59.658814" lane="out_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="a.0" speed="11.105525" pos="37.952120" lane="in_0"/>
        <vehicle id="a.1" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.0" speed="12.932143" pos="72.590956" lane="out_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="a.0" speed="13.512121" pos="51.464241" lane="in_0"/>
        <vehicle id="a.1" speed="2.287233" pos="7.387233" lane="in_0"/>
        <vehicle id="b.0" speed="12.704783" pos="85.295739" lane="out_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="a.0" speed="14.667697" pos="66.131938" lane="in_0"/>
        <vehicle id="a.1" speed="4.461953" pos="11.849186" lane="in_0"/>
        <vehicle id="b.0" speed="12.786598" pos="98.082338" lane="out_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="a.0" speed="13.837122" pos="79.969060" lane="in_0"/>
        <vehicle id="a.1" speed="5.945074" pos="17.794260" lane="in_0"/>
        <vehicle id="a.2" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.0" speed="12.379877" pos="110.462215" lane="out_0"/>
        <vehicle id="b.1" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="a.0" speed="14.794305" pos="94.763365" lane="in_0"/>
        <vehicle id="a.1" speed="7.679157" pos="25.473417" lane="in_0"/>
        <vehicle id="a.2" speed="2.541431" pos="7.641431" lane="in_0"/>
        <vehicle id="b.0" speed="12.837829" pos="123.300044" lane="out_0"/>
        <vehicle id="b.1" speed="2.088087" pos="7.188087" lane="out_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="a.0" speed="14.187958" pos="108.951323" lane="in_0"/>
        <vehicle id="a.1" speed="9.483385" pos="34.956802" lane="in_0"/>
        <vehicle id="a.2" speed="5.103713" pos="12.745145" lane="in_0"/>
        <vehicle id="a.3" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.0" speed="12.287984" pos="135.588028" lane="out_0"/>
        <vehicle id="b.1" speed="4.156292" pos="11.344379" lane="out_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="a.0" speed="14.118192" pos="123.069515" lane="in_0"/>
        <vehicle id="a.1" speed="11.129512" pos="46.086314" lane="in_0"/>
        <vehicle id="a.2" speed="7.377920" pos="20.123064" lane="in_0"/>
        <vehicle id="a.3" speed="0.600175" pos="5.700175" lane="in_0"/>
        <vehicle id="b.0" speed="12.804559" pos="148.392587" lane="out_0"/>
        <vehicle id="b.1" speed="6.093419" pos="17.437798" lane="out_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="a.0" speed="14.699891" pos="137.769406" lane="in_0"/>
        <vehicle id="a.1" speed="12.686851" pos="58.773165" lane="in_0"/>
        <vehicle id="a.2" speed="9.963248" pos="30.086312" lane="in_0"/>
        <vehicle id="a.3" speed="2.869427" pos="8.569602" lane="in_0"/>
        <vehicle id="b.0" speed="11.979992" pos="160.372579" lane="out_0"/>
        <vehicle id="b.1" speed="7.770227" pos="25.208025" lane="out_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="a.0" speed="14.282919" pos="152.052325" lane="in_0"/>
        <vehicle id="a.1" speed="15.212900" pos="73.986065" lane="in_0"/>
        <vehicle id="a.2" speed="10.998704" pos="41.085016" lane="in_0"/>
        <vehicle id="a.3" speed="4.342784" pos="12.912386" lane="in_0"/>
        <vehicle id="a.4" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.0" speed="12.901332" pos="173.273911" lane="out_0"/>
        <vehicle id="b.1" speed="9.121543" pos="34.329567" lane="out_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="a.0" speed="14.168957" pos="166.221282" lane="in_0"/>
        <vehicle id="a.1" speed="15.850064" pos="89.836130" lane="in_0"/>
        <vehicle id="a.2" speed="11.395230" pos="52.480246" lane="in_0"/>
        <vehicle id="a.3" speed="6.416298" pos="19.328683" lane="in_0"/>
        <vehicle id="a.4" speed="0.220947" pos="5.320947" lane="in_0"/>
        <vehicle id="b.0" speed="12.350910" pos="185.624821" lane="out_0"/>
        <vehicle id="b.1" speed="11.127935" pos="45.457502" lane="out_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="a.0" speed="14.480544" pos="180.701826" lane="in_0"/>
        <vehicle id="a.1" speed="15.917856" pos="105.753985" lane="in_0"/>
        <vehicle id="a.2" speed="12.140206" pos="64.620452" lane="in_0"/>
        <vehicle id="a.3" speed="8.475668" pos="27.804352" lane="in_0"/>
        <vehicle id="a.4" speed="1.724755" pos="7.045703" lane="in_0"/>
        <vehicle id="b.0" speed="12.133675" pos="197.758496" lane="out_0"/>
        <vehicle id="b.1" speed="13.171988" pos="58.629490" lane="out_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="a.0" speed="14.042562" pos="194.744387" lane="in_0"/>
        <vehicle id="a.1" speed="15.033781" pos="120.787766" lane="in_0"/>
        <vehicle id="a.2" speed="11.433125" pos="76.053577" lane="in_0"/>
        <vehicle id="a.3" speed="9.812764" pos="37.617115" lane="in_0"/>
        <vehicle id="a.4" speed="3.799854" pos="10.845557" lane="in_0"/>
        <vehicle id="b.0" speed="12.479464" pos="210.237960" lane="out_0"/>
        <vehicle id="b.1" speed="14.923147" pos="73.552638" lane="out_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="a.0" speed="14.390479" pos="209.134866" lane="in_0"/>
        <vehicle id="a.1" speed="15.001506" pos="135.789273" lane="in_0"/>
        <vehicle id="a.2" speed="10.999033" pos="87.052611" lane="in_0"/>
        <vehicle id="a.3" speed="11.691179" pos="49.308295" lane="in_0"/>
        <vehicle id="a.4" speed="5.820368" pos="16.665925" lane="in_0"/>
        <vehicle id="a.5" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.1" speed="14.787381" pos="88.340019" lane="out_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="a.0" speed="14.333884" pos="223.468751" lane="in_0"/>
        <vehicle id="a.1" speed="15.266760" pos="151.056032" lane="in_0"/>
        <vehicle id="a.2" speed="12.058268" pos="99.110879" lane="in_0"/>
        <vehicle id="a.3" speed="12.827118" pos="62.135413" lane="in_0"/>
        <vehicle id="a.4" speed="8.121057" pos="24.786982" lane="in_0"/>
        <vehicle id="a.5" speed="1.433772" pos="6.533772" lane="in_0"/>
        <vehicle id="b.1" speed="14.839953" pos="103.179972" lane="out_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="a.0" speed="14.635177" pos="238.103928" lane="in_0"/>
        <vehicle id="a.1" speed="15.749997" pos="166.806030" lane="in_0"/>
        <vehicle id="a.2" speed="11.201828" pos="110.312707" lane="in_0"/>
        <vehicle id="a.3" speed="12.593372" pos="74.728785" lane="in_0"/>
        <vehicle id="a.4" speed="10.289029" pos="35.076011" lane="in_0"/>
        <vehicle id="a.5" speed="4.027103" pos="10.560875" lane="in_0"/>
        <vehicle id="b.1" speed="13.825936" pos="117.005908" lane="out_0"/>
        <vehicle id="b.2" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="a.0" speed="14.344044" pos="252.447972" lane="in_0"/>
        <vehicle id="a.1" speed="15.431239" pos="182.237269" lane="in_0"/>
        <vehicle id="a.2" speed="11.661600" pos="121.974307" lane="in_0"/>
        <vehicle id="a.3" speed="12.316093" pos="87.044877" lane="in_0"/>
        <vehicle id="a.4" speed="11.816831" pos="46.892842" lane="in_0"/>
        <vehicle id="a.5" speed="5.799818" pos="16.360693" lane="in_0"/>
        <vehicle id="a.6" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.1" speed="14.116769" pos="131.122677" lane="out_0"/>
        <vehicle id="b.2" speed="1.373644" pos="6.473644" lane="out_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="a.0" speed="14.680018" pos="267.127990" lane="in_0"/>
        <vehicle id="a.1" speed="14.865737" pos="197.103005" lane="in_0"/>
        <vehicle id="a.2" speed="11.724165" pos="133.698473" lane="in_0"/>
        <vehicle id="a.3" speed="11.753106" pos="98.797984" lane="in_0"/>
        <vehicle id="a.4" speed="13.165939" pos="60.058782" lane="in_0"/>
        <vehicle id="a.5" speed="7.216619" pos="23.577312" lane="in_0"/>
        <vehicle id="a.6" speed="1.347548" pos="6.447548" lane="in_0"/>
        <vehicle id="b.1" speed="14.550857" pos="145.673533" lane="out_0"/>
        <vehicle id="b.2" speed="2.827273" pos="9.300917" lane="out_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="a.0" speed="14.208637" pos="281.336627" lane="in_0"/>
        <vehicle id="a.1" speed="15.103751" pos="212.206756" lane="in_0"/>
        <vehicle id="a.2" speed="12.104643" pos="145.803116" lane="in_0"/>
        <vehicle id="a.3" speed="12.780380" pos="111.578364" lane="in_0"/>
        <vehicle id="a.4" speed="14.067344" pos="74.126126" lane="in_0"/>
        <vehicle id="a.5" speed="8.597797" pos="32.175109" lane="in_0"/>
        <vehicle id="a.6" speed="2.708596" pos="9.156144" lane="in_0"/>
        <vehicle id="b.1" speed="14.404974" pos="160.078507" lane="out_0"/>
        <vehicle id="b.2" speed="4.586939" pos="13.887855" lane="out_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="a.0" speed="12.877304" pos="294.213931" lane="in_0"/>
        <vehicle id="a.1" speed="15.601863" pos="227.808619" lane="in_0"/>
        <vehicle id="a.2" speed="11.625048" pos="157.428164" lane="in_0"/>
        <vehicle id="a.3" speed="11.809846" pos="123.388210" lane="in_0"/>
        <vehicle id="a.4" speed="13.510836" pos="87.636962" lane="in_0"/>
        <vehicle id="a.5" speed="10.323967" pos="42.499075" lane="in_0"/>
        <vehicle id="a.6" speed="4.964729" pos="14.120873" lane="in_0"/>
        <vehicle id="a.7" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.1" speed="15.017369" pos="175.095876" lane="out_0"/>
        <vehicle id="b.2" speed="6.908967" pos="20.796822" lane="out_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="a.0" speed="8.377304" pos="2.591235" lane=":J_0_0"/>
        <vehicle id="a.1" speed="14.938834" pos="242.747453" lane="in_0"/>
        <vehicle id="a.2" speed="11.881642" pos="169.309805" lane="in_0"/>
        <vehicle id="a.3" speed="11.722402" pos="135.110611" lane="in_0"/>
        <vehicle id="a.4" speed="13.136762" pos="100.773723" lane="in_0"/>
        <vehicle id="a.5" speed="12.748698" pos="55.247774" lane="in_0"/>
        <vehicle id="a.6" speed="7.295770" pos="21.416642" lane="in_0"/>
        <vehicle id="a.7" speed="1.186285" pos="6.286285" lane="in_0"/>
        <vehicle id="b.1" speed="14.454194" pos="189.550070" lane="out_0"/>
        <vehicle id="b.2" speed="8.681085" pos="29.477907" lane="out_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="a.0" speed="8.089898" pos="10.681133" lane=":J_0_0"/>
        <vehicle id="a.1" speed="15.611675" pos="258.359128" lane="in_0"/>
        <vehicle id="a.2" speed="11.047938" pos="180.357743" lane="in_0"/>
        <vehicle id="a.3" speed="11.642724" pos="146.753335" lane="in_0"/>
        <vehicle id="a.4" speed="13.610369" pos="114.384092" lane="in_0"/>
        <vehicle id="a.5" speed="14.392253" pos="69.640027" lane="in_0"/>
        <vehicle id="a.6" speed="9.495426" pos="30.912069" lane="in_0"/>
        <vehicle id="a.7" speed="3.207705" pos="9.493989" lane="in_0"/>
        <vehicle id="b.1" speed="15.056586" pos="204.606656" lane="out_0"/>
        <vehicle id="b.2" speed="11.100195" pos="40.578101" lane="out_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="a.0" speed="7.541294" pos="5.722427" lane="out_0"/>
        <vehicle id="a.1" speed="15.351115" pos="273.710243" lane="in_0"/>
        <vehicle id="a.2" speed="11.511006" pos="191.868749" lane="in_0"/>
        <vehicle id="a.3" speed="11.925546" pos="158.678881" lane="in_0"/>
        <vehicle id="a.4" speed="13.767901" pos="128.151993" lane="in_0"/>
        <vehicle id="a.5" speed="15.240311" pos="84.880338" lane="in_0"/>
        <vehicle id="a.6" speed="11.150342" pos="42.062410" lane="in_0"/>
        <vehicle id="a.7" speed="5.072911" pos="14.566901" lane="in_0"/>
        <vehicle id="a.8" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.1" speed="14.029182" pos="218.635838" lane="out_0"/>
        <vehicle id="b.2" speed="13.103879" pos="53.681981" lane="out_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="a.0" speed="9.758412" pos="15.480840" lane="out_0"/>
        <vehicle id="a.1" speed="14.875922" pos="288.586166" lane="in_0"/>
        <vehicle id="a.2" speed="12.173932" pos="204.042681" lane="in_0"/>
        <vehicle id="a.3" speed="12.063179" pos="170.742060" lane="in_0"/>
        <vehicle id="a.4" speed="13.735032" pos="141.887025" lane="in_0"/>
        <vehicle id="a.5" speed="14.808739" pos="99.689076" lane="in_0"/>
        <vehicle id="a.6" speed="11.249300" pos="53.311711" lane="in_0"/>
        <vehicle id="a.7" speed="6.880484" pos="21.447385" lane="in_0"/>
        <vehicle id="a.8" speed="2.538353" pos="7.638353" lane="in_0"/>
        <vehicle id="b.2" speed="12.769257" pos="66.451238" lane="out_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="a.0" speed="11.247714" pos="26.728553" lane="out_0"/>
        <vehicle id="a.1" speed="10.711789" pos="299.297955" lane="in_0"/>
        <vehicle id="a.2" speed="11.168461" pos="215.211142" lane="in_0"/>
        <vehicle id="a.3" speed="12.666462" pos="183.408522" lane="in_0"/>
        <vehicle id="a.4" speed="13.247429" pos="155.134454" lane="in_0"/>
        <vehicle id="a.5" speed="15.465959" pos="115.155035" lane="in_0"/>
        <vehicle id="a.6" speed="11.091274" pos="64.402984" lane="in_0"/>
        <vehicle id="a.7" speed="8.446023" pos="29.893408" lane="in_0"/>
        <vehicle id="a.8" speed="4.466372" pos="12.104725" lane="in_0"/>
        <vehicle id="b.2" speed="13.569294" pos="80.020531" lane="out_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="a.0" speed="12.807723" pos="39.536276" lane="out_0"/>
        <vehicle id="a.1" speed="8.916967" pos="8.214923" lane=":J_0_0"/>
        <vehicle id="a.2" speed="11.204652" pos="226.415794" lane="in_0"/>
        <vehicle id="a.3" speed="12.081616" pos="195.490138" lane="in_0"/>
        <vehicle id="a.4" speed="13.778668" pos="168.913122" lane="in_0"/>
        <vehicle id="a.5" speed="15.335367" pos="130.490403" lane="in_0"/>
        <vehicle id="a.6" speed="11.062569" pos="75.465554" lane="in_0"/>
        <vehicle id="a.7" speed="10.858201" pos="40.751609" lane="in_0"/>
        <vehicle id="a.8" speed="6.160225" pos="18.264950" lane="in_0"/>
        <vehicle id="a.9" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.2" speed="13.040973" pos="93.061504" lane="out_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="a.0" speed="14.388643" pos="53.924919" lane="out_0"/>
        <vehicle id="a.1" speed="8.058471" pos="3.773394" lane="out_0"/>
        <vehicle id="a.2" speed="11.714724" pos="238.130519" lane="in_0"/>
        <vehicle id="a.3" speed="12.866025" pos="208.356163" lane="in_0"/>
        <vehicle id="a.4" speed="13.781462" pos="182.694584" lane="in_0"/>
        <vehicle id="a.5" speed="14.475938" pos="144.966341" lane="in_0"/>
        <vehicle id="a.6" speed="11.941508" pos="87.407061" lane="in_0"/>
        <vehicle id="a.7" speed="10.767242" pos="51.518851" lane="in_0"/>
        <vehicle id="a.8" speed="7.995690" pos="26.260640" lane="in_0"/>
        <vehicle id="a.9" speed="2.036811" pos="7.136811" lane="in_0"/>
        <vehicle id="b.2" speed="12.783802" pos="105.845306" lane="out_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="a.0" speed="13.800774" pos="67.725693" lane="out_0"/>
        <vehicle id="a.1" speed="9.926636" pos="13.700030" lane="out_0"/>
        <vehicle id="a.2" speed="11.920922" pos="250.051440" lane="in_0"/>
        <vehicle id="a.3" speed="11.643635" pos="219.999798" lane="in_0"/>
        <vehicle id="a.4" speed="13.330431" pos="196.025015" lane="in_0"/>
        <vehicle id="a.5" speed="14.970858" pos="159.937200" lane="in_0"/>
        <vehicle id="a.6" speed="11.321734" pos="98.728796" lane="in_0"/>
        <vehicle id="a.7" speed="10.563308" pos="62.082159" lane="in_0"/>
        <vehicle id="a.8" speed="9.691851" pos="35.952491" lane="in_0"/>
        <vehicle id="a.9" speed="3.427781" pos="10.564592" lane="in_0"/>
        <vehicle id="b.2" speed="13.711777" pos="119.557083" lane="out_0"/>
        <vehicle id="b.3" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="a.0" speed="14.684567" pos="82.410261" lane="out_0"/>
        <vehicle id="a.1" speed="11.345923" pos="25.045953" lane="out_0"/>
        <vehicle id="a.10" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.2" speed="12.106302" pos="262.157743" lane="in_0"/>
        <vehicle id="a.3" speed="12.533313" pos="232.533112" lane="in_0"/>
        <vehicle id="a.4" speed="12.026949" pos="208.051965" lane="in_0"/>
        <vehicle id="a.5" speed="14.742981" pos="174.680180" lane="in_0"/>
        <vehicle id="a.6" speed="11.603583" pos="110.332379" lane="in_0"/>
        <vehicle id="a.7" speed="10.514671" pos="72.596830" lane="in_0"/>
        <vehicle id="a.8" speed="11.122275" pos="47.074766" lane="in_0"/>
        <vehicle id="a.9" speed="5.854841" pos="16.419433" lane="in_0"/>
        <vehicle id="b.2" speed="13.434949" pos="132.992032" lane="out_0"/>
        <vehicle id="b.3" speed="2.375237" pos="7.475237" lane="out_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="a.0" speed="14.756239" pos="97.166500" lane="out_0"/>
        <vehicle id="a.1" speed="13.316799" pos="38.362752" lane="out_0"/>
        <vehicle id="a.10" speed="2.568581" pos="7.668581" lane="in_0"/>
        <vehicle id="a.2" speed="11.981714" pos="274.139457" lane="in_0"/>
        <vehicle id="a.3" speed="11.744160" pos="244.277272" lane="in_0"/>
        <vehicle id="a.4" speed="13.113910" pos="221.165874" lane="in_0"/>
        <vehicle id="a.5" speed="15.378786" pos="190.058967" lane="in_0"/>
        <vehicle id="a.6" speed="11.002894" pos="121.335273" lane="in_0"/>
        <vehicle id="a.7" speed="11.183909" pos="83.780739" lane="in_0"/>
        <vehicle id="a.8" speed="11.718494" pos="58.793260" lane="in_0"/>
        <vehicle id="a.9" speed="7.776451" pos="24.195884" lane="in_0"/>
        <vehicle id="b.2" speed="13.608095" pos="146.600127" lane="out_0"/>
        <vehicle id="b.3" speed="4.711418" pos="12.186654" lane="out_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="a.0" speed="14.299723" pos="111.466223" lane="out_0"/>
        <vehicle id="a.1" speed="15.635916" pos="53.998668" lane="out_0"/>
        <vehicle id="a.10" speed="4.337227" pos="12.005808" lane="in_0"/>
        <vehicle id="a.2" speed="11.025963" pos="285.165420" lane="in_0"/>
        <vehicle id="a.3" speed="12.308674" pos="256.585945" lane="in_0"/>
        <vehicle id="a.4" speed="11.869147" pos="233.035021" lane="in_0"/>
        <vehicle id="a.5" speed="15.346020" pos="205.404986" lane="in_0"/>
        <vehicle id="a.6" speed="11.873592" pos="133.208865" lane="in_0"/>
        <vehicle id="a.7" speed="11.652824" pos="95.433563" lane="in_0"/>
        <vehicle id="a.8" speed="12.106421" pos="70.899681" lane="in_0"/>
        <vehicle id="a.9" speed="9.635939" pos="33.831823" lane="in_0"/>
        <vehicle id="b.2" speed="13.049527" pos="159.649653" lane="out_0"/>
        <vehicle id="b.3" speed="6.278470" pos="18.465125" lane="out_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="a.0" speed="13.603400" pos="125.069622" lane="out_0"/>
        <vehicle id="a.1" speed="16.017660" pos="70.016328" lane="out_0"/>
        <vehicle id="a.10" speed="5.696612" pos="17.702419" lane="in_0"/>
        <vehicle id="a.11" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.2" speed="11.542992" pos="296.708412" lane="in_0"/>
        <vehicle id="a.3" speed="11.734331" pos="268.320276" lane="in_0"/>
        <vehicle id="a.4" speed="12.747157" pos="245.782178" lane="in_0"/>
        <vehicle id="a.5" speed="14.000158" pos="219.405144" lane="in_0"/>
        <vehicle id="a.6" speed="11.126689" pos="144.335554" lane="in_0"/>
        <vehicle id="a.7" speed="10.701814" pos="106.135377" lane="in_0"/>
        <vehicle id="a.8" speed="12.297495" pos="83.197176" lane="in_0"/>
        <vehicle id="a.9" speed="11.209592" pos="45.041415" lane="in_0"/>
        <vehicle id="b.2" speed="12.628755" pos="172.278408" lane="out_0"/>
        <vehicle id="b.3" speed="7.831948" pos="26.297073" lane="out_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="a.0" speed="14.400829" pos="139.470451" lane="out_0"/>
        <vehicle id="a.1" speed="15.789709" pos="85.806036" lane="out_0"/>
        <vehicle id="a.10" speed="7.609195" pos="25.311615" lane="in_0"/>
        <vehicle id="a.11" speed="2.268440" pos="7.368440" lane="in_0"/>
        <vehicle id="a.2" speed="7.042992" pos="3.751404" lane=":J_0_0"/>
        <vehicle id="a.3" speed="11.972545" pos="280.292821" lane="in_0"/>
        <vehicle id="a.4" speed="11.634802" pos="257.416980" lane="in_0"/>
        <vehicle id="a.5" speed="14.227460" pos="233.632604" lane="in_0"/>
        <vehicle id="a.6" speed="11.615206" pos="155.950760" lane="in_0"/>
        <vehicle id="a.7" speed="11.170579" pos="117.305956" lane="in_0"/>
        <vehicle id="a.8" speed="11.413013" pos="94.610189" lane="in_0"/>
        <vehicle id="a.9" speed="10.170070" pos="55.211485" lane="in_0"/>
        <vehicle id="b.2" speed="13.043602" pos="185.322010" lane="out_0"/>
        <vehicle id="b.3" speed="9.761489" pos="36.058562" lane="out_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="a.0" speed="14.814900" pos="154.285352" lane="out_0"/>
        <vehicle id="a.1" speed="15.606728" pos="101.412764" lane="out_0"/>
        <vehicle id="a.10" speed="9.572053" pos="34.883668" lane="in_0"/>
        <vehicle id="a.11" speed="4.635038" pos="12.003478" lane="in_0"/>
        <vehicle id="a.2" speed="6.811135" pos="10.562539" lane=":J_0_0"/>
        <vehicle id="a.3" speed="10.301054" pos="290.593876" lane="in_0"/>
        <vehicle id="a.4" speed="12.530337" pos="269.947317" lane="in_0"/>
        <vehicle id="a.5" speed="12.300220" pos="245.932825" lane="in_0"/>
        <vehicle id="a.6" speed="11.455907" pos="167.406667" lane="in_0"/>
        <vehicle id="a.7" speed="11.457628" pos="128.763584" lane="in_0"/>
        <vehicle id="a.8" speed="12.377617" pos="106.987806" lane="in_0"/>
        <vehicle id="a.9" speed="11.070629" pos="66.282114" lane="in_0"/>
        <vehicle id="b.2" speed="13.240287" pos="198.562297" lane="out_0"/>
        <vehicle id="b.3" speed="11.437065" pos="47.495627" lane="out_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="a.0" speed="14.797209" pos="169.082560" lane="out_0"/>
        <vehicle id="a.1" speed="14.867980" pos="116.280744" lane="out_0"/>
        <vehicle id="a.10" speed="11.158219" pos="46.041886" lane="in_0"/>
        <vehicle id="a.11" speed="6.011018" pos="18.014496" lane="in_0"/>
        <vehicle id="a.12" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.2" speed="6.098008" pos="4.160547" lane="out_0"/>
        <vehicle id="a.3" speed="9.348009" pos="299.941884" lane="in_0"/>
        <vehicle id="a.4" speed="10.824742" pos="280.772059" lane="in_0"/>
        <vehicle id="a.5" speed="13.363426" pos="259.296251" lane="in_0"/>
        <vehicle id="a.6" speed="11.070942" pos="178.477609" lane="in_0"/>
        <vehicle id="a.7" speed="10.758009" pos="139.521594" lane="in_0"/>
        <vehicle id="a.8" speed="12.305834" pos="119.293640" lane="in_0"/>
        <vehicle id="a.9" speed="10.391590" pos="76.673704" lane="in_0"/>
        <vehicle id="b.2" speed="13.394676" pos="211.956973" lane="out_0"/>
        <vehicle id="b.3" speed="12.612039" pos="60.107666" lane="out_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="a.0" speed="13.947594" pos="183.030154" lane="out_0"/>
        <vehicle id="a.1" speed="15.091370" pos="131.372114" lane="out_0"/>
        <vehicle id="a.10" speed="13.040275" pos="59.082162" lane="in_0"/>
        <vehicle id="a.11" speed="8.522971" pos="26.537467" lane="in_0"/>
        <vehicle id="a.12" speed="1.501633" pos="6.601633" lane="in_0"/>
        <vehicle id="a.2" speed="7.884341" pos="12.044887" lane="out_0"/>
        <vehicle id="a.3" speed="6.947801" pos="6.889685" lane=":J_0_0"/>
        <vehicle id="a.4" speed="9.111650" pos="289.883709" lane="in_0"/>
        <vehicle id="a.5" speed="11.857373" pos="271.153623" lane="in_0"/>
        <vehicle id="a.6" speed="11.978128" pos="190.455737" lane="in_0"/>
        <vehicle id="a.7" speed="11.368549" pos="150.890142" lane="in_0"/>
        <vehicle id="a.8" speed="10.237862" pos="129.531501" lane="in_0"/>
        <vehicle id="a.9" speed="10.320645" pos="86.994349" lane="in_0"/>
        <vehicle id="b.3" speed="12.676058" pos="72.783724" lane="out_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="a.0" speed="13.968169" pos="196.998323" lane="out_0"/>
        <vehicle id="a.1" speed="15.176055" pos="146.548169" lane="out_0"/>
        <vehicle id="a.10" speed="12.769325" pos="71.851487" lane="in_0"/>
        <vehicle id="a.11" speed="10.345326" pos="36.882793" lane="in_0"/>
        <vehicle id="a.12" speed="3.310444" pos="9.912077" lane="in_0"/>
        <vehicle id="a.2" speed="10.405570" pos="22.450458" lane="out_0"/>
        <vehicle id="a.3" speed="6.436002" pos="0.825687" lane="out_0"/>
        <vehicle id="a.4" speed="7.105054" pos="296.988763" lane="in_0"/>
        <vehicle id="a.5" speed="8.618226" pos="279.771849" lane="in_0"/>
        <vehicle id="a.6" speed="11.457242" pos="201.912979" lane="in_0"/>
        <vehicle id="a.7" speed="10.658011" pos="161.548154" lane="in_0"/>
        <vehicle id="a.8" speed="11.601304" pos="141.132806" lane="in_0"/>
        <vehicle id="a.9" speed="10.809282" pos="97.803631" lane="in_0"/>
        <vehicle id="b.3" speed="12.852775" pos="85.636499" lane="out_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="a.0" speed="13.682335" pos="210.680659" lane="out_0"/>
        <vehicle id="a.1" speed="16.033564" pos="162.581733" lane="out_0"/>
        <vehicle id="a.10" speed="13.189831" pos="85.041318" lane="in_0"/>
        <vehicle id="a.11" speed="12.114828" pos="48.997621" lane="in_0"/>
        <vehicle id="a.12" speed="5.072762" pos="14.984839" lane="in_0"/>
        <vehicle id="a.13" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.2" speed="11.991387" pos="34.441845" lane="out_0"/>
        <vehicle id="a.3" speed="8.912538" pos="9.738225" lane="out_0"/>
        <vehicle id="a.4" speed="7.073455" pos="4.062218" lane=":J_0_0"/>
        <vehicle id="a.5" speed="8.216797" pos="287.988646" lane="in_0"/>
        <vehicle id="a.6" speed="11.355534" pos="213.268512" lane="in_0"/>
        <vehicle id="a.7" speed="11.140699" pos="172.688852" lane="in_0"/>
        <vehicle id="a.8" speed="10.780031" pos="151.912837" lane="in_0"/>
        <vehicle id="a.9" speed="10.766776" pos="108.570407" lane="in_0"/>
        <vehicle id="b.3" speed="12.613259" pos="98.249758" lane="out_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="a.1" speed="15.543957" pos="178.125690" lane="out_0"/>
        <vehicle id="a.10" speed="12.383245" pos="97.424563" lane="in_0"/>
        <vehicle id="a.11" speed="12.372882" pos="61.370503" lane="in_0"/>
        <vehicle id="a.12" speed="7.663260" pos="22.648099" lane="in_0"/>
        <vehicle id="a.13" speed="1.767408" pos="6.867408" lane="in_0"/>
        <vehicle id="a.2" speed="11.599327" pos="46.041172" lane="out_0"/>
        <vehicle id="a.3" speed="10.720545" pos="20.458770" lane="out_0"/>
        <vehicle id="a.4" speed="7.459344" pos="11.521562" lane=":J_0_0"/>
        <vehicle id="a.5" speed="7.763554" pos="295.752201" lane="in_0"/>
        <vehicle id="a.6" speed="11.991807" pos="225.260319" lane="in_0"/>
        <vehicle id="a.7" speed="11.421188" pos="184.110040" lane="in_0"/>
        <vehicle id="a.8" speed="10.883693" pos="162.796530" lane="in_0"/>
        <vehicle id="a.9" speed="10.221488" pos="118.791895" lane="in_0"/>
        <vehicle id="b.3" speed="12.509167" pos="110.758925" lane="out_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="a.1" speed="15.995736" pos="194.121426" lane="out_0"/>
        <vehicle id="a.10" speed="10.891773" pos="108.316336" lane="in_0"/>
        <vehicle id="a.11" speed="12.460471" pos="73.830973" lane="in_0"/>
        <vehicle id="a.12" speed="9.511374" pos="32.159474" lane="in_0"/>
        <vehicle id="a.13" speed="4.210430" pos="11.077838" lane="in_0"/>
        <vehicle id="a.2" speed="12.040013" pos="58.081186" lane="out_0"/>
        <vehicle id="a.3" speed="12.866548" pos="33.325318" lane="out_0"/>
        <vehicle id="a.4" speed="7.461695" pos="6.483257" lane="out_0"/>
        <vehicle id="a.5" speed="7.429017" pos="3.181218" lane=":J_0_0"/>
        <vehicle id="a.6" speed="11.624505" pos="236.884825" lane="in_0"/>
        <vehicle id="a.7" speed="10.475629" pos="194.585669" lane="in_0"/>
        <vehicle id="a.8" speed="11.469886" pos="174.266416" lane="in_0"/>
        <vehicle id="a.9" speed="10.410471" pos="129.202366" lane="in_0"/>
        <vehicle id="b.3" speed="13.615828" pos="124.374752" lane="out_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="a.1" speed="14.857833" pos="208.979259" lane="out_0"/>
        <vehicle id="a.10" speed="10.232967" pos="118.549303" lane="in_0"/>
        <vehicle id="a.11" speed="11.821176" pos="85.652149" lane="in_0"/>
        <vehicle id="a.12" speed="10.902481" pos="43.061955" lane="in_0"/>
        <vehicle id="a.13" speed="6.789596" pos="17.867434" lane="in_0"/>
        <vehicle id="a.14" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.2" speed="11.886840" pos="69.968025" lane="out_0"/>
        <vehicle id="a.3" speed="11.833855" pos="45.159173" lane="out_0"/>
        <vehicle id="a.4" speed="8.895397" pos="15.378654" lane="out_0"/>
        <vehicle id="a.5" speed="7.678543" pos="10.859760" lane=":J_0_0"/>
        <vehicle id="a.6" speed="10.986918" pos="247.871743" lane="in_0"/>
        <vehicle id="a.7" speed="11.657188" pos="206.242858" lane="in_0"/>
        <vehicle id="a.8" speed="10.246543" pos="184.512959" lane="in_0"/>
        <vehicle id="a.9" speed="10.377664" pos="139.580030" lane="in_0"/>
        <vehicle id="b.3" speed="12.905235" pos="137.279987" lane="out_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="a.10" speed="11.128585" pos="129.677888" lane="in_0"/>
        <vehicle id="a.11" speed="12.618405" pos="98.270554" lane="in_0"/>
        <vehicle id="a.12" speed="12.826604" pos="55.888559" lane="in_0"/>
        <vehicle id="a.13" speed="8.709959" pos="26.577394" lane="in_0"/>
        <vehicle id="a.14" speed="2.252564" pos="7.352564" lane="in_0"/>
        <vehicle id="a.2" speed="10.964402" pos="80.932427" lane="out_0"/>
        <vehicle id="a.3" speed="12.762302" pos="57.921476" lane="out_0"/>
        <vehicle id="a.4" speed="10.713109" pos="26.091764" lane="out_0"/>
        <vehicle id="a.5" speed="8.477217" pos="6.836978" lane="out_0"/>
        <vehicle id="a.6" speed="11.875772" pos="259.747515" lane="in_0"/>
        <vehicle id="a.7" speed="10.976278" pos="217.219136" lane="in_0"/>
        <vehicle id="a.8" speed="12.344892" pos="196.857851" lane="in_0"/>
        <vehicle id="a.9" speed="10.374554" pos="149.954583" lane="in_0"/>
        <vehicle id="b.3" speed="13.545929" pos="150.825916" lane="out_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="a.10" speed="10.682812" pos="140.360700" lane="in_0"/>
        <vehicle id="a.11" speed="12.239766" pos="110.510320" lane="in_0"/>
        <vehicle id="a.12" speed="15.325779" pos="71.214338" lane="in_0"/>
        <vehicle id="a.13" speed="10.735098" pos="37.312492" lane="in_0"/>
        <vehicle id="a.14" speed="4.219586" pos="11.572150" lane="in_0"/>
        <vehicle id="a.2" speed="11.356719" pos="92.289146" lane="out_0"/>
        <vehicle id="a.3" speed="12.079935" pos="70.001411" lane="out_0"/>
        <vehicle id="a.4" speed="12.817132" pos="38.908895" lane="out_0"/>
        <vehicle id="a.5" speed="10.511330" pos="17.348308" lane="out_0"/>
        <vehicle id="a.6" speed="11.198618" pos="270.946133" lane="in_0"/>
        <vehicle id="a.7" speed="10.657867" pos="227.877003" lane="in_0"/>
        <vehicle id="a.8" speed="10.829055" pos="207.686906" lane="in_0"/>
        <vehicle id="a.9" speed="10.769967" pos="160.724551" lane="in_0"/>
        <vehicle id="b.3" speed="13.346875" pos="164.172791" lane="out_0"/>
        <vehicle id="b.4" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="a.10" speed="10.685975" pos="151.046675" lane="in_0"/>
        <vehicle id="a.11" speed="12.907085" pos="123.417406" lane="in_0"/>
        <vehicle id="a.12" speed="14.663442" pos="85.877779" lane="in_0"/>
        <vehicle id="a.13" speed="11.516442" pos="48.828934" lane="in_0"/>
        <vehicle id="a.14" speed="6.786081" pos="18.358232" lane="in_0"/>
        <vehicle id="a.15" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.2" speed="11.809573" pos="104.098719" lane="out_0"/>
        <vehicle id="a.3" speed="11.785735" pos="81.787146" lane="out_0"/>
        <vehicle id="a.4" speed="13.564035" pos="52.472930" lane="out_0"/>
        <vehicle id="a.5" speed="11.959215" pos="29.307522" lane="out_0"/>
        <vehicle id="a.6" speed="11.317975" pos="282.264108" lane="in_0"/>
        <vehicle id="a.7" speed="11.127009" pos="239.004011" lane="in_0"/>
        <vehicle id="a.8" speed="10.897947" pos="218.584854" lane="in_0"/>
        <vehicle id="a.9" speed="11.085744" pos="171.810294" lane="in_0"/>
        <vehicle id="b.3" speed="13.425605" pos="177.598396" lane="out_0"/>
        <vehicle id="b.4" speed="2.476130" pos="7.576130" lane="out_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="a.10" speed="11.688315" pos="162.734990" lane="in_0"/>
        <vehicle id="a.11" speed="12.632965" pos="136.050370" lane="in_0"/>
        <vehicle id="a.12" speed="14.581388" pos="100.459168" lane="in_0"/>
        <vehicle id="a.13" speed="11.163508" pos="59.992442" lane="in_0"/>
        <vehicle id="a.14" speed="8.924435" pos="27.282667" lane="in_0"/>
        <vehicle id="a.15" speed="1.349845" pos="6.449845" lane="in_0"/>
        <vehicle id="a.2" speed="11.202497" pos="115.301216" lane="out_0"/>
        <vehicle id="a.3" speed="12.794461" pos="94.581607" lane="out_0"/>
        <vehicle id="a.4" speed="13.953280" pos="66.426210" lane="out_0"/>
        <vehicle id="a.5" speed="13.233372" pos="42.540895" lane="out_0"/>
        <vehicle id="a.6" speed="11.128593" pos="293.392701" lane="in_0"/>
        <vehicle id="a.7" speed="10.589175" pos="249.593186" lane="in_0"/>
        <vehicle id="a.8" speed="11.445211" pos="230.030065" lane="in_0"/>
        <vehicle id="a.9" speed="11.181449" pos="182.991744" lane="in_0"/>
        <vehicle id="b.3" speed="12.735052" pos="190.333448" lane="out_0"/>
        <vehicle id="b.4" speed="3.891291" pos="11.467420" lane="out_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="a.10" speed="11.703306" pos="174.438296" lane="in_0"/>
        <vehicle id="a.11" speed="11.753897" pos="147.804267" lane="in_0"/>
        <vehicle id="a.12" speed="14.468955" pos="114.928123" lane="in_0"/>
        <vehicle id="a.13" speed="11.781795" pos="71.774237" lane="in_0"/>
        <vehicle id="a.14" speed="10.648322" pos="37.930989" lane="in_0"/>
        <vehicle id="a.15" speed="2.943779" pos="9.393624" lane="in_0"/>
        <vehicle id="a.2" speed="11.067601" pos="126.368817" lane="out_0"/>
        <vehicle id="a.3" speed="11.629576" pos="106.211183" lane="out_0"/>
        <vehicle id="a.4" speed="14.281918" pos="80.708128" lane="out_0"/>
        <vehicle id="a.5" speed="13.346547" pos="55.887442" lane="out_0"/>
        <vehicle id="a.6" speed="6.628593" pos="0.021294" lane=":J_0_0"/>
        <vehicle id="a.7" speed="10.516250" pos="260.109436" lane="in_0"/>
        <vehicle id="a.8" speed="11.046406" pos="241.076471" lane="in_0"/>
        <vehicle id="a.9" speed="10.294692" pos="193.286436" lane="in_0"/>
        <vehicle id="b.3" speed="12.618350" pos="202.951797" lane="out_0"/>
        <vehicle id="b.4" speed="5.381504" pos="16.848924" lane="out_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="a.10" speed="9.940443" pos="184.378739" lane="in_0"/>
        <vehicle id="a.11" speed="12.791383" pos="160.595651" lane="in_0"/>
        <vehicle id="a.12" speed="15.300527" pos="130.228649" lane="in_0"/>
        <vehicle id="a.13" speed="10.939395" pos="82.713632" lane="in_0"/>
        <vehicle id="a.14" speed="12.264455" pos="50.195444" lane="in_0"/>
        <vehicle id="a.15" speed="5.327888" pos="14.721512" lane="in_0"/>
        <vehicle id="a.16" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.2" speed="11.361580" pos="137.730397" lane="out_0"/>
        <vehicle id="a.3" speed="10.748680" pos="116.959863" lane="out_0"/>
        <vehicle id="a.4" speed="13.641317" pos="94.349445" lane="out_0"/>
        <vehicle id="a.5" speed="14.746552" pos="70.633994" lane="out_0"/>
        <vehicle id="a.6" speed="6.857207" pos="6.878501" lane=":J_0_0"/>
        <vehicle id="a.7" speed="10.442402" pos="270.551838" lane="in_0"/>
        <vehicle id="a.8" speed="9.914754" pos="250.991225" lane="in_0"/>
        <vehicle id="a.9" speed="10.698382" pos="203.984819" lane="in_0"/>
        <vehicle id="b.3" speed="13.122855" pos="216.074653" lane="out_0"/>
        <vehicle id="b.4" speed="7.579871" pos="24.428796" lane="out_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="a.10" speed="9.952353" pos="194.331093" lane="in_0"/>
        <vehicle id="a.11" speed="11.125105" pos="171.720755" lane="in_0"/>
        <vehicle id="a.12" speed="15.381059" pos="145.609708" lane="in_0"/>
        <vehicle id="a.13" speed="11.117242" pos="93.830874" lane="in_0"/>
        <vehicle id="a.14" speed="13.315128" pos="63.510573" lane="in_0"/>
        <vehicle id="a.15" speed="7.119872" pos="21.841383" lane="in_0"/>
        <vehicle id="a.16" speed="1.446522" pos="6.546522" lane="in_0"/>
        <vehicle id="a.2" speed="11.506344" pos="149.236741" lane="out_0"/>
        <vehicle id="a.3" speed="10.901628" pos="127.861491" lane="out_0"/>
        <vehicle id="a.4" speed="11.429958" pos="105.779403" lane="out_0"/>
        <vehicle id="a.5" speed="13.399587" pos="84.033581" lane="out_0"/>
        <vehicle id="a.6" speed="6.930033" pos="1.308533" lane="out_0"/>
        <vehicle id="a.7" speed="11.239440" pos="281.791279" lane="in_0"/>
        <vehicle id="a.8" speed="10.501402" pos="261.492626" lane="in_0"/>
        <vehicle id="a.9" speed="10.158108" pos="214.142926" lane="in_0"/>
        <vehicle id="b.4" speed="9.294814" pos="33.723610" lane="out_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="a.10" speed="9.624228" pos="203.955320" lane="in_0"/>
        <vehicle id="a.11" speed="11.357569" pos="183.078325" lane="in_0"/>
        <vehicle id="a.12" speed="12.293480" pos="157.903187" lane="in_0"/>
        <vehicle id="a.13" speed="11.672669" pos="105.503543" lane="in_0"/>
        <vehicle id="a.14" speed="13.273459" pos="76.784031" lane="in_0"/>
        <vehicle id="a.15" speed="9.184213" pos="31.025596" lane="in_0"/>
        <vehicle id="a.16" speed="3.628843" pos="10.175365" lane="in_0"/>
        <vehicle id="a.2" speed="11.218036" pos="160.454777" lane="out_0"/>
        <vehicle id="a.3" speed="11.473484" pos="139.334975" lane="out_0"/>
        <vehicle id="a.4" speed="11.261424" pos="117.040827" lane="out_0"/>
        <vehicle id="a.5" speed="11.147933" pos="95.181514" lane="out_0"/>
        <vehicle id="a.6" speed="8.571777" pos="9.880310" lane="out_0"/>
        <vehicle id="a.7" speed="10.979377" pos="292.770656" lane="in_0"/>
        <vehicle id="a.8" speed="11.343618" pos="272.836244" lane="in_0"/>
        <vehicle id="a.9" speed="10.667525" pos="224.810451" lane="in_0"/>
        <vehicle id="b.4" speed="11.356250" pos="45.079860" lane="out_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="a.10" speed="10.264727" pos="214.220047" lane="in_0"/>
        <vehicle id="a.11" speed="9.763494" pos="192.841818" lane="in_0"/>
        <vehicle id="a.12" speed="12.884315" pos="170.787502" lane="in_0"/>
        <vehicle id="a.13" speed="11.169101" pos="116.672644" lane="in_0"/>
        <vehicle id="a.14" speed="13.847110" pos="90.631141" lane="in_0"/>
        <vehicle id="a.15" speed="11.030236" pos="42.055832" lane="in_0"/>
        <vehicle id="a.16" speed="5.647664" pos="15.823029" lane="in_0"/>
        <vehicle id="a.17" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.2" speed="12.237294" pos="172.692071" lane="out_0"/>
        <vehicle id="a.3" speed="11.049979" pos="150.384955" lane="out_0"/>
        <vehicle id="a.4" speed="12.256113" pos="129.296941" lane="out_0"/>
        <vehicle id="a.5" speed="12.152169" pos="107.333683" lane="out_0"/>
        <vehicle id="a.6" speed="10.530051" pos="20.410362" lane="out_0"/>
        <vehicle id="a.7" speed="7.196682" pos="299.967338" lane="in_0"/>
        <vehicle id="a.8" speed="10.198585" pos="283.034829" lane="in_0"/>
        <vehicle id="a.9" speed="10.451855" pos="235.262307" lane="in_0"/>
        <vehicle id="b.4" speed="13.680896" pos="58.760756" lane="out_0"/>
        <vehicle id="b.5" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="a.10" speed="10.667764" pos="224.887811" lane="in_0"/>
        <vehicle id="a.11" speed="11.260312" pos="204.102130" lane="in_0"/>
        <vehicle id="a.12" speed="10.488256" pos="181.275759" lane="in_0"/>
        <vehicle id="a.13" speed="11.603444" pos="128.276088" lane="in_0"/>
        <vehicle id="a.14" speed="12.331182" pos="102.962323" lane="in_0"/>
        <vehicle id="a.15" speed="13.410571" pos="55.466403" lane="in_0"/>
        <vehicle id="a.16" speed="7.387101" pos="23.210130" lane="in_0"/>
        <vehicle id="a.17" speed="1.361051" pos="6.461051" lane="in_0"/>
        <vehicle id="a.2" speed="11.266175" pos="183.958246" lane="out_0"/>
        <vehicle id="a.3" speed="11.807592" pos="162.192546" lane="out_0"/>
        <vehicle id="a.4" speed="10.851428" pos="140.148369" lane="out_0"/>
        <vehicle id="a.5" speed="12.967763" pos="120.301446" lane="out_0"/>
        <vehicle id="a.6" speed="12.020150" pos="32.430512" lane="out_0"/>
        <vehicle id="a.7" speed="6.404365" pos="6.371703" lane=":J_0_0"/>
        <vehicle id="a.8" speed="7.390868" pos="290.425698" lane="in_0"/>
        <vehicle id="a.9" speed="11.176639" pos="246.438945" lane="in_0"/>
        <vehicle id="b.4" speed="14.475285" pos="73.236040" lane="out_0"/>
        <vehicle id="b.5" speed="1.507291" pos="6.607291" lane="out_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="a.10" speed="11.367820" pos="236.255631" lane="in_0"/>
        <vehicle id="a.11" speed="11.122144" pos="215.224274" lane="in_0"/>
        <vehicle id="a.12" speed="12.340276" pos="193.616035" lane="in_0"/>
        <vehicle id="a.13" speed="10.919220" pos="139.195307" lane="in_0"/>
        <vehicle id="a.14" speed="12.596315" pos="115.558637" lane="in_0"/>
        <vehicle id="a.15" speed="15.597432" pos="71.063836" lane="in_0"/>
        <vehicle id="a.16" speed="9.531703" pos="32.741833" lane="in_0"/>
        <vehicle id="a.17" speed="3.909791" pos="10.370842" lane="in_0"/>
        <vehicle id="a.2" speed="12.093384" pos="196.051630" lane="out_0"/>
        <vehicle id="a.3" speed="11.969390" pos="174.161936" lane="out_0"/>
        <vehicle id="a.4" speed="11.610167" pos="151.758535" lane="out_0"/>
        <vehicle id="a.5" speed="11.184326" pos="131.485772" lane="out_0"/>
        <vehicle id="a.6" speed="11.264194" pos="43.694706" lane="out_0"/>
        <vehicle id="a.7" speed="4.791785" pos="11.163488" lane=":J_0_0"/>
        <vehicle id="a.8" speed="7.305800" pos="297.731497" lane="in_0"/>
        <vehicle id="a.9" speed="10.820477" pos="257.259423" lane="in_0"/>
        <vehicle id="b.4" speed="14.513176" pos="87.749216" lane="out_0"/>
        <vehicle id="b.5" speed="3.458034" pos="10.065325" lane="out_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="a.10" speed="10.799981" pos="247.055612" lane="in_0"/>
        <vehicle id="a.11" speed="11.109971" pos="226.334245" lane="in_0"/>
        <vehicle id="a.12" speed="11.894060" pos="205.510095" lane="in_0"/>
        <vehicle id="a.13" speed="11.236649" pos="150.431956" lane="in_0"/>
        <vehicle id="a.14" speed="11.876659" pos="127.435296" lane="in_0"/>
        <vehicle id="a.15" speed="16.468763" pos="87.532599" lane="in_0"/>
        <vehicle id="a.16" speed="11.923658" pos="44.665492" lane="in_0"/>
        <vehicle id="a.17" speed="5.398602" pos="15.769444" lane="in_0"/>
        <vehicle id="a.18" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.2" speed="11.452118" pos="207.503748" lane="out_0"/>
        <vehicle id="a.3" speed="12.204470" pos="186.366407" lane="out_0"/>
        <vehicle id="a.4" speed="12.692383" pos="164.450918" lane="out_0"/>
        <vehicle id="a.5" speed="11.003220" pos="142.488992" lane="out_0"/>
        <vehicle id="a.6" speed="11.806202" pos="55.500908" lane="out_0"/>
        <vehicle id="a.7" speed="3.303813" pos="1.967301" lane="out_0"/>
        <vehicle id="a.8" speed="4.708221" pos="2.439718" lane=":J_0_0"/>
        <vehicle id="a.9" speed="10.680076" pos="267.939498" lane="in_0"/>
        <vehicle id="b.4" speed="13.786874" pos="101.536090" lane="out_0"/>
        <vehicle id="b.5" speed="5.079454" pos="15.144779" lane="out_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="a.10" speed="11.525792" pos="258.581404" lane="in_0"/>
        <vehicle id="a.11" speed="11.174265" pos="237.508509" lane="in_0"/>
        <vehicle id="a.12" speed="10.966082" pos="216.476176" lane="in_0"/>
        <vehicle id="a.13" speed="11.466657" pos="161.898613" lane="in_0"/>
        <vehicle id="a.14" speed="12.277147" pos="139.712443" lane="in_0"/>
        <vehicle id="a.15" speed="16.145065" pos="103.677664" lane="in_0"/>
        <vehicle id="a.16" speed="13.248877" pos="57.914369" lane="in_0"/>
        <vehicle id="a.17" speed="6.738815" pos="22.508259" lane="in_0"/>
        <vehicle id="a.18" speed="2.131954" pos="7.231954" lane="in_0"/>
        <vehicle id="a.2" speed="11.029023" pos="218.532771" lane="out_0"/>
        <vehicle id="a.3" speed="11.066527" pos="197.432934" lane="out_0"/>
        <vehicle id="a.4" speed="12.552175" pos="177.003094" lane="out_0"/>
        <vehicle id="a.5" speed="12.988368" pos="155.477361" lane="out_0"/>
        <vehicle id="a.6" speed="12.067729" pos="67.568637" lane="out_0"/>
        <vehicle id="a.7" speed="5.147047" pos="7.114349" lane="out_0"/>
        <vehicle id="a.8" speed="3.387263" pos="5.826981" lane=":J_0_0"/>
        <vehicle id="a.9" speed="10.247187" pos="278.186685" lane="in_0"/>
        <vehicle id="b.4" speed="13.859698" pos="115.395788" lane="out_0"/>
        <vehicle id="b.5" speed="7.604632" pos="22.749411" lane="out_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="a.10" speed="10.154783" pos="268.736187" lane="in_0"/>
        <vehicle id="a.11" speed="12.092940" pos="249.601449" lane="in_0"/>
        <vehicle id="a.12" speed="11.592100" pos="228.068276" lane="in_0"/>
        <vehicle id="a.13" speed="10.924827" pos="172.823440" lane="in_0"/>
        <vehicle id="a.14" speed="12.349166" pos="152.061610" lane="in_0"/>
        <vehicle id="a.15" speed="15.360924" pos="119.038588" lane="in_0"/>
        <vehicle id="a.16" speed="14.546856" pos="72.461225" lane="in_0"/>
        <vehicle id="a.17" speed="8.144015" pos="30.652274" lane="in_0"/>
        <vehicle id="a.18" speed="4.105986" pos="11.337940" lane="in_0"/>
        <vehicle id="a.3" speed="11.260141" pos="208.693075" lane="out_0"/>
        <vehicle id="a.4" speed="10.851341" pos="187.854435" lane="out_0"/>
        <vehicle id="a.5" speed="11.806792" pos="167.284153" lane="out_0"/>
        <vehicle id="a.6" speed="12.179414" pos="79.748051" lane="out_0"/>
        <vehicle id="a.7" speed="7.475861" pos="14.590210" lane="out_0"/>
        <vehicle id="a.8" speed="5.282887" pos="11.109867" lane=":J_0_0"/>
        <vehicle id="a.9" speed="10.787303" pos="288.973988" lane="in_0"/>
        <vehicle id="b.4" speed="13.612614" pos="129.008401" lane="out_0"/>
        <vehicle id="b.5" speed="10.076046" pos="32.825457" lane="out_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="a.10" speed="11.417024" pos="280.153211" lane="in_0"/>
        <vehicle id="a.11" speed="10.005968" pos="259.607417" lane="in_0"/>
        <vehicle id="a.12" speed="12.437426" pos="240.505702" lane="in_0"/>
        <vehicle id="a.13" speed="11.568161" pos="184.391602" lane="in_0"/>
        <vehicle id="a.14" speed="10.747911" pos="162.809521" lane="in_0"/>
        <vehicle id="a.15" speed="15.203450" pos="134.242038" lane="in_0"/>
        <vehicle id="a.16" speed="14.312844" pos="86.774070" lane="in_0"/>
        <vehicle id="a.17" speed="10.605042" pos="41.257316" lane="in_0"/>
        <vehicle id="a.18" speed="6.631565" pos="17.969505" lane="in_0"/>
        <vehicle id="a.19" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.4" speed="10.925266" pos="198.779701" lane="out_0"/>
        <vehicle id="a.5" speed="10.694624" pos="177.978777" lane="out_0"/>
        <vehicle id="a.6" speed="12.021114" pos="91.769166" lane="out_0"/>
        <vehicle id="a.7" speed="10.072557" pos="24.662767" lane="out_0"/>
        <vehicle id="a.8" speed="7.101437" pos="5.711304" lane="out_0"/>
        <vehicle id="a.9" speed="8.533624" pos="297.507612" lane="in_0"/>
        <vehicle id="b.4" speed="13.562514" pos="142.570916" lane="out_0"/>
        <vehicle id="b.5" speed="12.174977" pos="45.000434" lane="out_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="a.10" speed="8.515551" pos="288.668763" lane="in_0"/>
        <vehicle id="a.11" speed="11.159923" pos="270.767340" lane="in_0"/>
        <vehicle id="a.12" speed="9.790491" pos="250.296193" lane="in_0"/>
        <vehicle id="a.13" speed="10.887703" pos="195.279305" lane="in_0"/>
        <vehicle id="a.14" speed="12.039325" pos="174.848846" lane="in_0"/>
        <vehicle id="a.15" speed="13.115227" pos="147.357265" lane="in_0"/>
        <vehicle id="a.16" speed="14.517112" pos="101.291181" lane="in_0"/>
        <vehicle id="a.17" speed="11.678705" pos="52.936021" lane="in_0"/>
        <vehicle id="a.18" speed="8.125840" pos="26.095345" lane="in_0"/>
        <vehicle id="a.19" speed="2.374498" pos="7.474498" lane="in_0"/>
        <vehicle id="a.4" speed="12.453776" pos="211.233477" lane="out_0"/>
        <vehicle id="a.5" speed="11.368998" pos="189.347776" lane="out_0"/>
        <vehicle id="a.6" speed="11.349059" pos="103.118225" lane="out_0"/>
        <vehicle id="a.7" speed="11.191046" pos="35.853813" lane="out_0"/>
        <vehicle id="a.8" speed="8.526512" pos="14.237816" lane="out_0"/>
        <vehicle id="a.9" speed="5.352442" pos="2.860054" lane=":J_0_0"/>
        <vehicle id="b.4" speed="14.527149" pos="157.098065" lane="out_0"/>
        <vehicle id="b.5" speed="12.984804" pos="57.985239" lane="out_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="a.10" speed="5.970821" pos="294.639584" lane="in_0"/>
        <vehicle id="a.11" speed="9.245306" pos="280.012646" lane="in_0"/>
        <vehicle id="a.12" speed="10.707968" pos="261.004161" lane="in_0"/>
        <vehicle id="a.13" speed="11.752536" pos="207.031841" lane="in_0"/>
        <vehicle id="a.14" speed="10.603407" pos="185.452254" lane="in_0"/>
        <vehicle id="a.15" speed="13.929775" pos="161.287040" lane="in_0"/>
        <vehicle id="a.16" speed="14.519962" pos="115.811143" lane="in_0"/>
        <vehicle id="a.17" speed="11.516657" pos="64.452677" lane="in_0"/>
        <vehicle id="a.18" speed="10.503826" pos="36.599172" lane="in_0"/>
        <vehicle id="a.19" speed="4.117826" pos="11.592324" lane="in_0"/>
        <vehicle id="a.5" speed="12.175785" pos="201.523561" lane="out_0"/>
        <vehicle id="a.6" speed="11.981609" pos="115.099834" lane="out_0"/>
        <vehicle id="a.7" speed="11.389242" pos="47.243055" lane="out_0"/>
        <vehicle id="a.8" speed="10.644940" pos="24.882756" lane="out_0"/>
        <vehicle id="a.9" speed="6.335073" pos="9.195127" lane=":J_0_0"/>
        <vehicle id="b.4" speed="14.300313" pos="171.398378" lane="out_0"/>
        <vehicle id="b.5" speed="12.641333" pos="70.626572" lane="out_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="a.10" speed="5.768242" pos="0.407825" lane=":J_0_0"/>
        <vehicle id="a.11" speed="6.436654" pos="286.449300" lane="in_0"/>
        <vehicle id="a.12" speed="9.478861" pos="270.483022" lane="in_0"/>
        <vehicle id="a.13" speed="11.791984" pos="218.823825" lane="in_0"/>
        <vehicle id="a.14" speed="11.880109" pos="197.332362" lane="in_0"/>
        <vehicle id="a.15" speed="12.359226" pos="173.646266" lane="in_0"/>
        <vehicle id="a.16" speed="15.068698" pos="130.879842" lane="in_0"/>
        <vehicle id="a.17" speed="11.292052" pos="75.744729" lane="in_0"/>
        <vehicle id="a.18" speed="12.808506" pos="49.407678" lane="in_0"/>
        <vehicle id="a.19" speed="5.967523" pos="17.559846" lane="in_0"/>
        <vehicle id="a.20" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.5" speed="14.505757" pos="216.029318" lane="out_0"/>
        <vehicle id="a.6" speed="12.119065" pos="127.218899" lane="out_0"/>
        <vehicle id="a.7" speed="11.102139" pos="58.345195" lane="out_0"/>
        <vehicle id="a.8" speed="11.883179" pos="36.765935" lane="out_0"/>
        <vehicle id="a.9" speed="5.600306" pos="2.295433" lane="out_0"/>
        <vehicle id="b.4" speed="14.404459" pos="185.802836" lane="out_0"/>
        <vehicle id="b.5" speed="12.167777" pos="82.794349" lane="out_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="a.10" speed="5.397301" pos="5.805127" lane=":J_0_0"/>
        <vehicle id="a.11" speed="5.325729" pos="291.775029" lane="in_0"/>
        <vehicle id="a.12" speed="6.564623" pos="277.047646" lane="in_0"/>
        <vehicle id="a.13" speed="11.273612" pos="230.097437" lane="in_0"/>
        <vehicle id="a.14" speed="12.242801" pos="209.575163" lane="in_0"/>
        <vehicle id="a.15" speed="12.180848" pos="185.827114" lane="in_0"/>
        <vehicle id="a.16" speed="15.186155" pos="146.065997" lane="in_0"/>
        <vehicle id="a.17" speed="12.106894" pos="87.851624" lane="in_0"/>
        <vehicle id="a.18" speed="13.679373" pos="63.087051" lane="in_0"/>
        <vehicle id="a.19" speed="8.471952" pos="26.031799" lane="in_0"/>
        <vehicle id="a.20" speed="2.006272" pos="7.106272" lane="in_0"/>
        <vehicle id="a.6" speed="12.186076" pos="139.404975" lane="out_0"/>
        <vehicle id="a.7" speed="11.635713" pos="69.980908" lane="out_0"/>
        <vehicle id="a.8" speed="11.081291" pos="47.847226" lane="out_0"/>
        <vehicle id="a.9" speed="7.513727" pos="9.809159" lane="out_0"/>
        <vehicle id="b.4" speed="13.461512" pos="199.264349" lane="out_0"/>
        <vehicle id="b.5" speed="13.047793" pos="95.842142" lane="out_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="a.10" speed="7.970542" pos="1.275668" lane="out_0"/>
        <vehicle id="a.11" speed="5.716182" pos="297.491211" lane="in_0"/>
        <vehicle id="a.12" speed="5.135163" pos="282.182809" lane="in_0"/>
        <vehicle id="a.13" speed="11.703555" pos="241.800992" lane="in_0"/>
        <vehicle id="a.14" speed="11.155261" pos="220.730425" lane="in_0"/>
        <vehicle id="a.15" speed="12.876757" pos="198.703872" lane="in_0"/>
        <vehicle id="a.16" speed="14.531965" pos="160.597962" lane="in_0"/>
        <vehicle id="a.17" speed="11.430141" pos="99.281765" lane="in_0"/>
        <vehicle id="a.18" speed="13.036846" pos="76.123897" lane="in_0"/>
        <vehicle id="a.19" speed="10.755340" pos="36.787138" lane="in_0"/>
        <vehicle id="a.20" speed="3.934927" pos="11.041199" lane="in_0"/>
        <vehicle id="a.6" speed="11.370525" pos="150.775500" lane="out_0"/>
        <vehicle id="a.7" speed="10.734905" pos="80.715813" lane="out_0"/>
        <vehicle id="a.8" speed="12.075678" pos="59.922904" lane="out_0"/>
        <vehicle id="a.9" speed="9.072772" pos="18.881931" lane="out_0"/>
        <vehicle id="b.4" speed="13.546182" pos="212.810531" lane="out_0"/>
        <vehicle id="b.5" speed="12.964884" pos="108.807026" lane="out_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="a.10" speed="9.080521" pos="10.356190" lane="out_0"/>
        <vehicle id="a.11" speed="6.324679" pos="3.815890" lane=":J_0_0"/>
        <vehicle id="a.12" speed="5.609534" pos="287.792343" lane="in_0"/>
        <vehicle id="a.13" speed="11.003847" pos="252.804839" lane="in_0"/>
        <vehicle id="a.14" speed="11.792306" pos="232.522731" lane="in_0"/>
        <vehicle id="a.15" speed="12.000592" pos="210.704464" lane="in_0"/>
        <vehicle id="a.16" speed="14.149728" pos="174.747689" lane="in_0"/>
        <vehicle id="a.17" speed="10.879893" pos="110.161657" lane="in_0"/>
        <vehicle id="a.18" speed="11.757168" pos="87.881065" lane="in_0"/>
        <vehicle id="a.19" speed="12.668208" pos="49.455346" lane="in_0"/>
        <vehicle id="a.20" speed="5.762492" pos="16.803692" lane="in_0"/>
        <vehicle id="a.21" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.6" speed="12.238437" pos="163.013937" lane="out_0"/>
        <vehicle id="a.7" speed="10.768112" pos="91.483925" lane="out_0"/>
        <vehicle id="a.8" speed="10.957878" pos="70.880781" lane="out_0"/>
        <vehicle id="a.9" speed="10.654661" pos="29.536593" lane="out_0"/>
        <vehicle id="b.5" speed="11.954088" pos="120.761114" lane="out_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="a.10" speed="10.538993" pos="20.895183" lane="out_0"/>
        <vehicle id="a.11" speed="7.413065" pos="11.228955" lane=":J_0_0"/>
        <vehicle id="a.12" speed="6.489306" pos="294.281648" lane="in_0"/>
        <vehicle id="a.13" speed="11.919421" pos="264.724260" lane="in_0"/>
        <vehicle id="a.14" speed="10.533887" pos="243.056618" lane="in_0"/>
        <vehicle id="a.15" speed="11.626064" pos="222.330528" lane="in_0"/>
        <vehicle id="a.16" speed="14.108612" pos="188.856301" lane="in_0"/>
        <vehicle id="a.17" speed="12.132799" pos="122.294456" lane="in_0"/>
        <vehicle id="a.18" speed="11.394011" pos="99.275076" lane="in_0"/>
        <vehicle id="a.19" speed="13.404730" pos="62.860076" lane="in_0"/>
        <vehicle id="a.20" speed="7.856320" pos="24.660012" lane="in_0"/>
        <vehicle id="a.21" speed="1.844505" pos="6.944505" lane="in_0"/>
        <vehicle id="a.6" speed="10.973285" pos="173.987222" lane="out_0"/>
        <vehicle id="a.7" speed="11.591357" pos="103.075281" lane="out_0"/>
        <vehicle id="a.8" speed="10.745136" pos="81.625917" lane="out_0"/>
        <vehicle id="a.9" speed="10.902891" pos="40.439483" lane="out_0"/>
        <vehicle id="b.5" speed="12.896263" pos="133.657377" lane="out_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="a.10" speed="10.008149" pos="30.903332" lane="out_0"/>
        <vehicle id="a.11" speed="6.225517" pos="4.954473" lane="out_0"/>
        <vehicle id="a.12" speed="7.581960" pos="1.863609" lane=":J_0_0"/>
        <vehicle id="a.13" speed="11.849798" pos="276.574058" lane="in_0"/>
        <vehicle id="a.14" speed="11.601546" pos="254.658165" lane="in_0"/>
        <vehicle id="a.15" speed="11.087531" pos="233.418059" lane="in_0"/>
        <vehicle id="a.16" speed="14.906942" pos="203.763243" lane="in_0"/>
        <vehicle id="a.17" speed="12.082643" pos="134.377099" lane="in_0"/>
        <vehicle id="a.18" speed="13.184219" pos="112.459295" lane="in_0"/>
        <vehicle id="a.19" speed="12.307433" pos="75.167509" lane="in_0"/>
        <vehicle id="a.20" speed="10.241094" pos="34.901105" lane="in_0"/>
        <vehicle id="a.21" speed="3.719822" pos="10.664327" lane="in_0"/>
        <vehicle id="a.6" speed="11.110570" pos="185.097792" lane="out_0"/>
        <vehicle id="a.7" speed="11.710895" pos="114.786176" lane="out_0"/>
        <vehicle id="a.8" speed="11.905734" pos="93.531651" lane="out_0"/>
        <vehicle id="a.9" speed="10.409742" pos="50.849226" lane="out_0"/>
        <vehicle id="b.5" speed="12.380771" pos="146.038148" lane="out_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="a.10" speed="10.208260" pos="41.111591" lane="out_0"/>
        <vehicle id="a.11" speed="8.353732" pos="13.308204" lane="out_0"/>
        <vehicle id="a.12" speed="6.219092" pos="8.082701" lane=":J_0_0"/>
        <vehicle id="a.13" speed="10.563940" pos="287.137998" lane="in_0"/>
        <vehicle id="a.14" speed="12.674147" pos="267.332311" lane="in_0"/>
        <vehicle id="a.15" speed="11.345536" pos="244.763595" lane="in_0"/>
        <vehicle id="a.16" speed="13.712769" pos="217.476012" lane="in_0"/>
        <vehicle id="a.17" speed="11.510989" pos="145.888088" lane="in_0"/>
        <vehicle id="a.18" speed="11.946783" pos="124.406077" lane="in_0"/>
        <vehicle id="a.19" speed="12.580537" pos="87.748046" lane="in_0"/>
        <vehicle id="a.20" speed="11.911911" pos="46.813017" lane="in_0"/>
        <vehicle id="a.21" speed="5.448011" pos="16.112338" lane="in_0"/>
        <vehicle id="a.22" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.6" speed="11.289629" pos="196.387420" lane="out_0"/>
        <vehicle id="a.7" speed="10.763022" pos="125.549199" lane="out_0"/>
        <vehicle id="a.8" speed="11.347360" pos="104.879011" lane="out_0"/>
        <vehicle id="a.9" speed="11.176019" pos="62.025244" lane="out_0"/>
        <vehicle id="b.5" speed="12.520874" pos="158.559022" lane="out_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="a.10" speed="11.782476" pos="52.894067" lane="out_0"/>
        <vehicle id="a.11" speed="10.007007" pos="23.315211" lane="out_0"/>
        <vehicle id="a.12" speed="7.736917" pos="3.319618" lane="out_0"/>
        <vehicle id="a.13" speed="8.974423" pos="296.112421" lane="in_0"/>
        <vehicle id="a.14" speed="10.263753" pos="277.596065" lane="in_0"/>
        <vehicle id="a.15" speed="12.919413" pos="257.683008" lane="in_0"/>
        <vehicle id="a.16" speed="12.871064" pos="230.347076" lane="in_0"/>
        <vehicle id="a.17" speed="11.780159" pos="157.668248" lane="in_0"/>
        <vehicle id="a.18" speed="12.178079" pos="136.584156" lane="in_0"/>
        <vehicle id="a.19" speed="12.245555" pos="99.993600" lane="in_0"/>
        <vehicle id="a.20" speed="14.167582" pos="60.980598" lane="in_0"/>
        <vehicle id="a.21" speed="7.021716" pos="23.134054" lane="in_0"/>
        <vehicle id="a.22" speed="1.622801" pos="6.722801" lane="in_0"/>
        <vehicle id="a.6" speed="11.909322" pos="208.296742" lane="out_0"/>
        <vehicle id="a.7" speed="11.084468" pos="136.633666" lane="out_0"/>
        <vehicle id="a.8" speed="11.023782" pos="115.902792" lane="out_0"/>
        <vehicle id="a.9" speed="10.795348" pos="72.820593" lane="out_0"/>
        <vehicle id="b.5" speed="12.385468" pos="170.944491" lane="out_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="a.10" speed="10.739824" pos="63.633891" lane="out_0"/>
        <vehicle id="a.11" speed="12.415780" pos="35.730992" lane="out_0"/>
        <vehicle id="a.12" speed="9.120355" pos="12.439972" lane="out_0"/>
        <vehicle id="a.13" speed="5.724132" pos="1.836553" lane=":J_0_0"/>
        <vehicle id="a.14" speed="9.439972" pos="287.036036" lane="in_0"/>
        <vehicle id="a.15" speed="9.799574" pos="267.482583" lane="in_0"/>
        <vehicle id="a.16" speed="13.951159" pos="244.298235" lane="in_0"/>
        <vehicle id="a.17" speed="11.610203" pos="169.278450" lane="in_0"/>
        <vehicle id="a.18" speed="12.063644" pos="148.647800" lane="in_0"/>
        <vehicle id="a.19" speed="12.905506" pos="112.899107" lane="in_0"/>
        <vehicle id="a.20" speed="14.271660" pos="75.252258" lane="in_0"/>
        <vehicle id="a.21" speed="8.811081" pos="31.945135" lane="in_0"/>
        <vehicle id="a.22" speed="3.566623" pos="10.289424" lane="in_0"/>
        <vehicle id="a.7" speed="11.218450" pos="147.852117" lane="out_0"/>
        <vehicle id="a.8" speed="10.658463" pos="126.561256" lane="out_0"/>
        <vehicle id="a.9" speed="10.295647" pos="83.116240" lane="out_0"/>
        <vehicle id="b.5" speed="12.576093" pos="183.520584" lane="out_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="a.10" speed="9.885103" pos="73.518994" lane="out_0"/>
        <vehicle id="a.11" speed="12.367214" pos="48.098206" lane="out_0"/>
        <vehicle id="a.12" speed="10.860241" pos="23.300214" lane="out_0"/>
        <vehicle id="a.13" speed="5.793481" pos="7.630035" lane=":J_0_0"/>
        <vehicle id="a.14" speed="6.090251" pos="293.126287" lane="in_0"/>
        <vehicle id="a.15" speed="9.654013" pos="277.136595" lane="in_0"/>
        <vehicle id="a.16" speed="11.718470" pos="256.016705" lane="in_0"/>
        <vehicle id="a.17" speed="11.502118" pos="180.780569" lane="in_0"/>
        <vehicle id="a.18" speed="11.902943" pos="160.550743" lane="in_0"/>
        <vehicle id="a.19" speed="12.533697" pos="125.432804" lane="in_0"/>
        <vehicle id="a.20" speed="14.250228" pos="89.502486" lane="in_0"/>
        <vehicle id="a.21" speed="10.528856" pos="42.473991" lane="in_0"/>
        <vehicle id="a.22" speed="5.468464" pos="15.757888" lane="in_0"/>
        <vehicle id="a.23" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.7" speed="10.630414" pos="158.482531" lane="out_0"/>
        <vehicle id="a.8" speed="11.815301" pos="138.376556" lane="out_0"/>
        <vehicle id="a.9" speed="10.912316" pos="94.028556" lane="out_0"/>
        <vehicle id="b.5" speed="12.812312" pos="196.332896" lane="out_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="a.10" speed="11.003217" pos="84.522211" lane="out_0"/>
        <vehicle id="a.11" speed="11.645435" pos="59.743641" lane="out_0"/>
        <vehicle id="a.12" speed="13.020811" pos="36.321024" lane="out_0"/>
        <vehicle id="a.13" speed="6.737559" pos="1.867594" lane="out_0"/>
        <vehicle id="a.14" speed="5.266061" pos="298.392347" lane="in_0"/>
        <vehicle id="a.15" speed="6.026118" pos="283.162714" lane="in_0"/>
        <vehicle id="a.16" speed="10.472038" pos="266.488743" lane="in_0"/>
        <vehicle id="a.17" speed="11.448770" pos="192.229339" lane="in_0"/>
        <vehicle id="a.18" speed="11.359020" pos="171.909763" lane="in_0"/>
        <vehicle id="a.19" speed="12.605588" pos="138.038391" lane="in_0"/>
        <vehicle id="a.20" speed="14.880182" pos="104.382668" lane="in_0"/>
        <vehicle id="a.21" speed="12.233085" pos="54.707076" lane="in_0"/>
        <vehicle id="a.22" speed="7.925738" pos="23.683626" lane="in_0"/>
        <vehicle id="a.23" speed="2.089135" pos="7.189135" lane="in_0"/>
        <vehicle id="a.7" speed="11.285632" pos="169.768163" lane="out_0"/>
        <vehicle id="a.8" speed="10.006123" pos="148.382679" lane="out_0"/>
        <vehicle id="a.9" speed="10.641121" pos="104.669678" lane="out_0"/>
        <vehicle id="b.5" speed="12.522290" pos="208.855186" lane="out_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="a.10" speed="10.756580" pos="95.278791" lane="out_0"/>
        <vehicle id="a.11" speed="12.253242" pos="71.996883" lane="out_0"/>
        <vehicle id="a.12" speed="11.924777" pos="48.245802" lane="out_0"/>
        <vehicle id="a.13" speed="8.404098" pos="10.271692" lane="out_0"/>
        <vehicle id="a.14" speed="7.467049" pos="5.859396" lane=":J_0_0"/>
        <vehicle id="a.15" speed="6.406050" pos="289.568763" lane="in_0"/>
        <vehicle id="a.16" speed="6.514522" pos="273.003264" lane="in_0"/>
        <vehicle id="a.17" speed="11.562857" pos="203.792196" lane="in_0"/>
        <vehicle id="a.18" speed="10.988483" pos="182.898246" lane="in_0"/>
        <vehicle id="a.19" speed="13.214844" pos="151.253235" lane="in_0"/>
        <vehicle id="a.20" speed="14.390206" pos="118.772874" lane="in_0"/>
        <vehicle id="a.21" speed="12.504355" pos="67.211430" lane="in_0"/>
        <vehicle id="a.22" speed="9.970186" pos="33.653813" lane="in_0"/>
        <vehicle id="a.23" speed="3.657826" pos="10.846961" lane="in_0"/>
        <vehicle id="a.7" speed="11.152651" pos="180.920815" lane="out_0"/>
        <vehicle id="a.8" speed="11.167888" pos="159.550567" lane="out_0"/>
        <vehicle id="a.9" speed="11.096363" pos="115.766041" lane="out_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="a.10" speed="10.700742" pos="105.979533" lane="out_0"/>
        <vehicle id="a.11" speed="12.047444" pos="84.044327" lane="out_0"/>
        <vehicle id="a.12" speed="12.934156" pos="61.179958" lane="out_0"/>
        <vehicle id="a.13" speed="10.317230" pos="20.588923" lane="out_0"/>
        <vehicle id="a.14" speed="8.007788" pos="1.367184" lane="out_0"/>
        <vehicle id="a.15" speed="7.680642" pos="297.249406" lane="in_0"/>
        <vehicle id="a.16" speed="7.552650" pos="280.555914" lane="in_0"/>
        <vehicle id="a.17" speed="11.104619" pos="214.896815" lane="in_0"/>
        <vehicle id="a.18" speed="11.011779" pos="193.910025" lane="in_0"/>
        <vehicle id="a.19" speed="13.207998" pos="164.461234" lane="in_0"/>
        <vehicle id="a.20" speed="14.736124" pos="133.508998" lane="in_0"/>
        <vehicle id="a.21" speed="11.383682" pos="78.595113" lane="in_0"/>
        <vehicle id="a.22" speed="11.516013" pos="45.169826" lane="in_0"/>
        <vehicle id="a.23" speed="5.045866" pos="15.892827" lane="in_0"/>
        <vehicle id="a.24" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.7" speed="11.321706" pos="192.242520" lane="out_0"/>
        <vehicle id="a.8" speed="10.897900" pos="170.448467" lane="out_0"/>
        <vehicle id="a.9" speed="11.034567" pos="126.800608" lane="out_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="a.10" speed="11.645789" pos="117.625323" lane="out_0"/>
        <vehicle id="a.11" speed="11.191808" pos="95.236135" lane="out_0"/>
        <vehicle id="a.12" speed="12.982613" pos="74.162570" lane="out_0"/>
        <vehicle id="a.13" speed="11.670970" pos="32.259892" lane="out_0"/>
        <vehicle id="a.14" speed="9.915296" pos="11.282480" lane="out_0"/>
        <vehicle id="a.15" speed="7.422403" pos="4.671809" lane=":J_0_0"/>
        <vehicle id="a.16" speed="7.944322" pos="288.500235" lane="in_0"/>
        <vehicle id="a.17" speed="12.128334" pos="227.025150" lane="in_0"/>
        <vehicle id="a.18" speed="11.559412" pos="205.469437" lane="in_0"/>
        <vehicle id="a.19" speed="12.670614" pos="177.131847" lane="in_0"/>
        <vehicle id="a.20" speed="14.186107" pos="147.695104" lane="in_0"/>
        <vehicle id="a.21" speed="11.532971" pos="90.128084" lane="in_0"/>
        <vehicle id="a.22" speed="13.604827" pos="58.774653" lane="in_0"/>
        <vehicle id="a.23" speed="6.439514" pos="22.332341" lane="in_0"/>
        <vehicle id="a.24" speed="2.503185" pos="7.603185" lane="in_0"/>
        <vehicle id="a.7" speed="11.329882" pos="203.572402" lane="out_0"/>
        <vehicle id="a.8" speed="12.102866" pos="182.551333" lane="out_0"/>
        <vehicle id="a.9" speed="10.417742" pos="137.218350" lane="out_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="a.10" speed="10.351614" pos="127.976936" lane="out_0"/>
        <vehicle id="a.11" speed="12.559019" pos="107.795154" lane="out_0"/>
        <vehicle id="a.12" speed="11.672467" pos="85.835037" lane="out_0"/>
        <vehicle id="a.13" speed="11.411039" pos="43.670932" lane="out_0"/>
        <vehicle id="a.14" speed="11.164303" pos="22.446783" lane="out_0"/>
        <vehicle id="a.15" speed="9.684428" pos="1.856237" lane="out_0"/>
        <vehicle id="a.16" speed="7.288497" pos="295.788732" lane="in_0"/>
        <vehicle id="a.17" speed="12.126081" pos="239.151230" lane="in_0"/>
        <vehicle id="a.18" speed="11.751909" pos="217.221346" lane="in_0"/>
        <vehicle id="a.19" speed="13.229091" pos="190.360938" lane="in_0"/>
        <vehicle id="a.20" speed="14.317337" pos="162.012442" lane="in_0"/>
        <vehicle id="a.21" speed="11.436551" pos="101.564636" lane="in_0"/>
        <vehicle id="a.22" speed="13.112693" pos="71.887346" lane="in_0"/>
        <vehicle id="a.23" speed="8.181092" pos="30.513434" lane="in_0"/>
        <vehicle id="a.24" speed="4.796835" pos="12.400020" lane="in_0"/>
        <vehicle id="a.7" speed="11.138078" pos="214.710480" lane="out_0"/>
        <vehicle id="a.8" speed="11.440751" pos="193.992084" lane="out_0"/>
        <vehicle id="a.9" speed="10.521738" pos="147.740088" lane="out_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="a.10" speed="10.421809" pos="138.398745" lane="out_0"/>
        <vehicle id="a.11" speed="10.413755" pos="118.208909" lane="out_0"/>
        <vehicle id="a.12" speed="11.922287" pos="97.757324" lane="out_0"/>
        <vehicle id="a.13" speed="10.904676" pos="54.575608" lane="out_0"/>
        <vehicle id="a.14" speed="12.038443" pos="34.485226" lane="out_0"/>
        <vehicle id="a.15" speed="11.583606" pos="13.439843" lane="out_0"/>
        <vehicle id="a.16" speed="8.597153" pos="4.385885" lane=":J_0_0"/>
        <vehicle id="a.17" speed="11.583261" pos="250.734491" lane="in_0"/>
        <vehicle id="a.18" speed="12.441305" pos="229.662651" lane="in_0"/>
        <vehicle id="a.19" speed="12.628171" pos="202.989110" lane="in_0"/>
        <vehicle id="a.20" speed="14.812753" pos="176.825194" lane="in_0"/>
        <vehicle id="a.21" speed="12.218556" pos="113.783192" lane="in_0"/>
        <vehicle id="a.22" speed="13.326661" pos="85.214007" lane="in_0"/>
        <vehicle id="a.23" speed="10.211038" pos="40.724472" lane="in_0"/>
        <vehicle id="a.24" speed="6.332686" pos="18.732705" lane="in_0"/>
        <vehicle id="a.25" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.8" speed="11.657251" pos="205.649335" lane="out_0"/>
        <vehicle id="a.9" speed="10.688483" pos="158.428570" lane="out_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="a.10" speed="11.220373" pos="149.619118" lane="out_0"/>
        <vehicle id="a.11" speed="10.259287" pos="128.468197" lane="out_0"/>
        <vehicle id="a.12" speed="11.142280" pos="108.899604" lane="out_0"/>
        <vehicle id="a.13" speed="11.477293" pos="66.052901" lane="out_0"/>
        <vehicle id="a.14" speed="10.962273" pos="45.447499" lane="out_0"/>
        <vehicle id="a.15" speed="12.013182" pos="25.453025" lane="out_0"/>
        <vehicle id="a.16" speed="7.473325" pos="11.859210" lane=":J_0_0"/>
        <vehicle id="a.17" speed="10.911487" pos="261.645978" lane="in_0"/>
        <vehicle id="a.18" speed="11.683848" pos="241.346498" lane="in_0"/>
        <vehicle id="a.19" speed="13.334343" pos="216.323452" lane="in_0"/>
        <vehicle id="a.20" speed="13.465062" pos="190.290257" lane="in_0"/>
        <vehicle id="a.21" speed="12.064916" pos="125.848108" lane="in_0"/>
        <vehicle id="a.22" speed="12.637351" pos="97.851358" lane="in_0"/>
        <vehicle id="a.23" speed="11.777762" pos="52.502233" lane="in_0"/>
        <vehicle id="a.24" speed="8.917305" pos="27.650010" lane="in_0"/>
        <vehicle id="a.25" speed="2.466360" pos="7.566360" lane="in_0"/>
        <vehicle id="a.8" speed="13.484000" pos="219.133336" lane="out_0"/>
        <vehicle id="a.9" speed="10.635954" pos="169.064524" lane="out_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="a.10" speed="10.941629" pos="160.560747" lane="out_0"/>
        <vehicle id="a.11" speed="11.103836" pos="139.572033" lane="out_0"/>
        <vehicle id="a.12" speed="9.582089" pos="118.481693" lane="out_0"/>
        <vehicle id="a.13" speed="11.913862" pos="77.966764" lane="out_0"/>
        <vehicle id="a.14" speed="11.419894" pos="56.867393" lane="out_0"/>
        <vehicle id="a.15" speed="10.195160" pos="35.648185" lane="out_0"/>
        <vehicle id="a.16" speed="8.524774" pos="7.883984" lane="out_0"/>
        <vehicle id="a.17" speed="11.720053" pos="273.366031" lane="in_0"/>
        <vehicle id="a.18" speed="10.820818" pos="252.167316" lane="in_0"/>
        <vehicle id="a.19" speed="12.876559" pos="229.200011" lane="in_0"/>
        <vehicle id="a.20" speed="14.219051" pos="204.509308" lane="in_0"/>
        <vehicle id="a.21" speed="12.040184" pos="137.888292" lane="in_0"/>
        <vehicle id="a.22" speed="13.177917" pos="111.029275" lane="in_0"/>
        <vehicle id="a.23" speed="14.342556" pos="66.844790" lane="in_0"/>
        <vehicle id="a.24" speed="11.090384" pos="38.740394" lane="in_0"/>
        <vehicle id="a.25" speed="3.924742" pos="11.491102" lane="in_0"/>
        <vehicle id="a.9" speed="10.334848" pos="179.399373" lane="out_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="a.10" speed="9.646318" pos="170.207064" lane="out_0"/>
        <vehicle id="a.11" speed="10.957134" pos="150.529167" lane="out_0"/>
        <vehicle id="a.12" speed="11.924690" pos="130.406382" lane="out_0"/>
        <vehicle id="a.13" speed="11.137537" pos="89.104300" lane="out_0"/>
        <vehicle id="a.14" speed="11.748594" pos="68.615987" lane="out_0"/>
        <vehicle id="a.15" speed="11.290764" pos="46.938949" lane="out_0"/>
        <vehicle id="a.16" speed="10.133561" pos="18.017545" lane="out_0"/>
        <vehicle id="a.17" speed="12.040268" pos="285.406299" lane="in_0"/>
        <vehicle id="a.18" speed="11.594695" pos="263.762011" lane="in_0"/>
        <vehicle id="a.19" speed="11.206172" pos="240.406183" lane="in_0"/>
        <vehicle id="a.20" speed="14.034630" pos="218.543937" lane="in_0"/>
        <vehicle id="a.21" speed="11.307081" pos="149.195374" lane="in_0"/>
        <vehicle id="a.22" speed="13.683662" pos="124.712937" lane="in_0"/>
        <vehicle id="a.23" speed="14.429350" pos="81.274139" lane="in_0"/>
        <vehicle id="a.24" speed="12.382471" pos="51.122865" lane="in_0"/>
        <vehicle id="a.25" speed="5.607955" pos="17.099057" lane="in_0"/>
        <vehicle id="a.26" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.9" speed="10.408793" pos="189.808165" lane="out_0"/>
        <vehicle id="b.6" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="a.10" speed="10.655565" pos="180.862629" lane="out_0"/>
        <vehicle id="a.11" speed="10.436745" pos="160.965911" lane="out_0"/>
        <vehicle id="a.12" speed="10.533240" pos="140.939622" lane="out_0"/>
        <vehicle id="a.13" speed="12.103084" pos="101.207384" lane="out_0"/>
        <vehicle id="a.14" speed="11.717021" pos="80.333008" lane="out_0"/>
        <vehicle id="a.15" speed="11.936083" pos="58.875032" lane="out_0"/>
        <vehicle id="a.16" speed="12.630891" pos="30.648435" lane="out_0"/>
        <vehicle id="a.17" speed="11.068770" pos="296.475069" lane="in_0"/>
        <vehicle id="a.18" speed="12.193438" pos="275.955449" lane="in_0"/>
        <vehicle id="a.19" speed="12.305623" pos="252.711806" lane="in_0"/>
        <vehicle id="a.20" speed="11.265574" pos="229.809512" lane="in_0"/>
        <vehicle id="a.21" speed="11.355253" pos="160.550627" lane="in_0"/>
        <vehicle id="a.22" speed="12.161708" pos="136.874644" lane="in_0"/>
        <vehicle id="a.23" speed="14.657002" pos="95.931142" lane="in_0"/>
        <vehicle id="a.24" speed="12.690952" pos="63.813817" lane="in_0"/>
        <vehicle id="a.25" speed="7.809678" pos="24.908735" lane="in_0"/>
        <vehicle id="a.26" speed="2.543549" pos="7.643549" lane="in_0"/>
        <vehicle id="a.9" speed="11.222892" pos="201.031058" lane="out_0"/>
        <vehicle id="b.6" speed="2.423069" pos="7.523069" lane="out_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="a.10" speed="11.087061" pos="191.949691" lane="out_0"/>
        <vehicle id="a.11" speed="9.959363" pos="170.925274" lane="out_0"/>
        <vehicle id="a.12" speed="10.142381" pos="151.082003" lane="out_0"/>
        <vehicle id="a.13" speed="11.515176" pos="112.722560" lane="out_0"/>
        <vehicle id="a.14" speed="12.310393" pos="92.643401" lane="out_0"/>
        <vehicle id="a.15" speed="12.084079" pos="70.959111" lane="out_0"/>
        <vehicle id="a.16" speed="13.531215" pos="44.179650" lane="out_0"/>
        <vehicle id="a.17" speed="6.683453" pos="3.158522" lane=":J_0_0"/>
        <vehicle id="a.18" speed="10.424757" pos="286.380206" lane="in_0"/>
        <vehicle id="a.19" speed="12.144551" pos="264.856358" lane="in_0"/>
        <vehicle id="a.20" speed="12.422596" pos="242.232108" lane="in_0"/>
        <vehicle id="a.21" speed="11.769662" pos="172.320289" lane="in_0"/>
        <vehicle id="a.22" speed="12.022729" pos="148.897373" lane="in_0"/>
        <vehicle id="a.23" speed="14.785536" pos="110.716677" lane="in_0"/>
        <vehicle id="a.24" speed="12.244705" pos="76.058521" lane="in_0"/>
        <vehicle id="a.25" speed="9.183440" pos="34.092174" lane="in_0"/>
        <vehicle id="a.26" speed="5.058410" pos="12.701959" lane="in_0"/>
        <vehicle id="a.27" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="a.9" speed="10.322656" pos="211.353714" lane="out_0"/>
        <vehicle id="b.6" speed="4.630159" pos="12.153228" lane="out_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="a.10" speed="10.578268" pos="202.527958" lane="out_0"/>
        <vehicle id="a.11" speed="10.772861" pos="181.698135" lane="out_0"/>
        <vehicle id="a.12" speed="10.684873" pos="161.766876" lane="out_0"/>
        <vehicle id="a.13" speed="11.051076" pos="123.773636" lane="out_0"/>
        <vehicle id="a.14" speed="10.608771" pos="103.252171" lane="out_0"/>
        <vehicle id="a.15" speed="12.323939" pos="83.283051" lane="out_0"/>
        <vehicle id="a.16" speed="14.141115" pos="58.320766" lane="out_0"/>
        <vehicle id="a.17" speed="6.189274" pos="9.347796" lane=":J_0_0"/>
        <vehicle id="a.18" speed="7.646263" pos="294.026468" lane="in_0"/>
        <vehicle id="a.19" speed="11.556487" pos="276.412845" lane="in_0"/>
        <vehicle id="a.20" speed="12.422559" pos="254.654667" lane="in_0"/>
        <vehicle id="a.21" speed="11.948906" pos="184.269194" lane="in_0"/>
        <vehicle id="a.22" speed="13.061833" pos="161.959206" lane="in_0"/>
        <vehicle id="a.23" speed="13.935417" pos="124.652094" lane="in_0"/>
        <vehicle id="a.24" speed="12.949871" pos="89.008392" lane="in_0"/>
        <vehicle id="a.25" speed="10.164173" pos="44.256347" lane="in_0"/>
        <vehicle id="a.26" speed="6.402268" pos="19.104227" lane="in_0"/>
        <vehicle id="a.27" speed="0.467475" pos="5.567475" lane="in_0"/>
        <vehicle id="b.6" speed="6.331757" pos="18.484985" lane="out_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="a.10" speed="12.514035" pos="215.041993" lane="out_0"/>
        <vehicle id="a.11" speed="10.284954" pos="191.983089" lane="out_0"/>
        <vehicle id="a.12" speed="10.795620" pos="172.562496" lane="out_0"/>
        <vehicle id="a.13" speed="11.793827" pos="135.567463" lane="out_0"/>
        <vehicle id="a.14" speed="10.960515" pos="114.212686" lane="out_0"/>
        <vehicle id="a.15" speed="10.135001" pos="93.418052" lane="out_0"/>
        <vehicle id="a.16" speed="13.071611" pos="71.392377" lane="out_0"/>
        <vehicle id="a.17" speed="6.596485" pos="3.444281" lane="out_0"/>
        <vehicle id="a.18" speed="5.820931" pos="299.847399" lane="in_0"/>
        <vehicle id="a.19" speed="8.758037" pos="285.170881" lane="in_0"/>
        <vehicle id="a.20" speed="11.848320" pos="266.502987" lane="in_0"/>
        <vehicle id="a.21" speed="12.130826" pos="196.400020" lane="in_0"/>
        <vehicle id="a.22" speed="12.806330" pos="174.765536" lane="in_0"/>
        <vehicle id="a.23" speed="13.757359" pos="138.409454" lane="in_0"/>
        <vehicle id="a.24" speed="12.634043" pos="101.642436" lane="in_0"/>
        <vehicle id="a.25" speed="10.584533" pos="54.840880" lane="in_0"/>
        <vehicle id="a.26" speed="8.783552" pos="27.887779" lane="in_0"/>
        <vehicle id="a.27" speed="2.503994" pos="8.071469" lane="in_0"/>
        <vehicle id="b.6" speed="8.794480" pos="27.279464" lane="out_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="a.11" speed="12.011162" pos="203.994251" lane="out_0"/>
        <vehicle id="a.12" speed="10.197382" pos="182.759878" lane="out_0"/>
        <vehicle id="a.13" speed="11.276526" pos="146.843989" lane="out_0"/>
        <vehicle id="a.14" speed="12.311562" pos="126.524248" lane="out_0"/>
        <vehicle id="a.15" speed="11.005830" pos="104.423882" lane="out_0"/>
        <vehicle id="a.16" speed="11.232263" pos="82.624640" lane="out_0"/>
        <vehicle id="a.17" speed="8.967256" pos="12.411538" lane="out_0"/>
        <vehicle id="a.18" speed="7.333695" pos="7.181094" lane=":J_0_0"/>
        <vehicle id="a.19" speed="5.248371" pos="290.419253" lane="in_0"/>
        <vehicle id="a.20" speed="8.736745" pos="275.239732" lane="in_0"/>
        <vehicle id="a.21" speed="11.604456" pos="208.004477" lane="in_0"/>
        <vehicle id="a.22" speed="12.486683" pos="187.252219" lane="in_0"/>
        <vehicle id="a.23" speed="14.769765" pos="153.179218" lane="in_0"/>
        <vehicle id="a.24" speed="12.737381" pos="114.379817" lane="in_0"/>
        <vehicle id="a.25" speed="11.250373" pos="66.091254" lane="in_0"/>
        <vehicle id="a.26" speed="10.822944" pos="38.710723" lane="in_0"/>
        <vehicle id="a.27" speed="4.251826" pos="12.323295" lane="in_0"/>
        <vehicle id="b.6" speed="10.284334" pos="37.563799" lane="out_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="a.11" speed="12.411829" pos="216.406080" lane="out_0"/>
        <vehicle id="a.12" speed="11.480004" pos="194.239882" lane="out_0"/>
        <vehicle id="a.13" speed="12.132604" pos="158.976593" lane="out_0"/>
        <vehicle id="a.14" speed="11.578266" pos="138.102515" lane="out_0"/>
        <vehicle id="a.15" speed="12.641794" pos="117.065675" lane="out_0"/>
        <vehicle id="a.16" speed="11.052451" pos="93.677091" lane="out_0"/>
        <vehicle id="a.17" speed="10.764423" pos="23.175961" lane="out_0"/>
        <vehicle id="a.18" speed="8.175251" pos="2.856345" lane="out_0"/>
        <vehicle id="a.19" speed="6.700498" pos="297.119750" lane="in_0"/>
        <vehicle id="a.20" speed="5.189783" pos="280.429515" lane="in_0"/>
        <vehicle id="a.21" speed="12.461227" pos="220.465703" lane="in_0"/>
        <vehicle id="a.22" speed="11.099722" pos="198.351941" lane="in_0"/>
        <vehicle id="a.23" speed="13.997175" pos="167.176394" lane="in_0"/>
        <vehicle id="a.24" speed="12.160511" pos="126.540328" lane="in_0"/>
        <vehicle id="a.25" speed="10.306641" pos="76.397895" lane="in_0"/>
        <vehicle id="a.26" speed="12.422281" pos="51.133004" lane="in_0"/>
        <vehicle id="a.27" speed="6.200834" pos="18.524129" lane="in_0"/>
        <vehicle id="a.28" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="12.077396" pos="49.641195" lane="out_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="a.12" speed="12.639814" pos="206.879696" lane="out_0"/>
        <vehicle id="a.13" speed="11.236466" pos="170.213058" lane="out_0"/>
        <vehicle id="a.14" speed="11.667411" pos="149.769926" lane="out_0"/>
        <vehicle id="a.15" speed="11.488490" pos="128.554166" lane="out_0"/>
        <vehicle id="a.16" speed="13.623452" pos="107.300543" lane="out_0"/>
        <vehicle id="a.17" speed="11.672169" pos="34.848130" lane="out_0"/>
        <vehicle id="a.18" speed="9.844647" pos="12.700992" lane="out_0"/>
        <vehicle id="a.19" speed="7.548209" pos="4.667960" lane=":J_0_0"/>
        <vehicle id="a.20" speed="7.568571" pos="287.998087" lane="in_0"/>
        <vehicle id="a.21" speed="11.950357" pos="232.416060" lane="in_0"/>
        <vehicle id="a.22" speed="12.000541" pos="210.352482" lane="in_0"/>
        <vehicle id="a.23" speed="14.048993" pos="181.225387" lane="in_0"/>
        <vehicle id="a.24" speed="12.119063" pos="138.659392" lane="in_0"/>
        <vehicle id="a.25" speed="11.190863" pos="87.588758" lane="in_0"/>
        <vehicle id="a.26" speed="12.446436" pos="63.579440" lane="in_0"/>
        <vehicle id="a.27" speed="8.730673" pos="27.254802" lane="in_0"/>
        <vehicle id="a.28" speed="2.209738" pos="7.309738" lane="in_0"/>
        <vehicle id="b.6" speed="14.507865" pos="64.149060" lane="out_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="a.13" speed="11.862431" pos="182.075489" lane="out_0"/>
        <vehicle id="a.14" speed="11.465999" pos="161.235926" lane="out_0"/>
        <vehicle id="a.15" speed="11.708854" pos="140.263020" lane="out_0"/>
        <vehicle id="a.16" speed="11.999998" pos="119.300541" lane="out_0"/>
        <vehicle id="a.17" speed="11.254735" pos="46.102866" lane="out_0"/>
        <vehicle id="a.18" speed="12.110350" pos="24.811342" lane="out_0"/>
        <vehicle id="a.19" speed="7.077817" pos="11.745776" lane=":J_0_0"/>
        <vehicle id="a.20" speed="8.018523" pos="296.016610" lane="in_0"/>
        <vehicle id="a.21" speed="11.360654" pos="243.776714" lane="in_0"/>
        <vehicle id="a.22" speed="11.667194" pos="222.019676" lane="in_0"/>
        <vehicle id="a.23" speed="14.584024" pos="195.809411" lane="in_0"/>
        <vehicle id="a.24" speed="13.037685" pos="151.697076" lane="in_0"/>
        <vehicle id="a.25" speed="10.849017" pos="98.437775" lane="in_0"/>
        <vehicle id="a.26" speed="12.588710" pos="76.168150" lane="in_0"/>
        <vehicle id="a.27" speed="10.636589" pos="37.891392" lane="in_0"/>
        <vehicle id="a.28" speed="4.687591" pos="11.997328" lane="in_0"/>
        <vehicle id="b.6" speed="13.771034" pos="77.920094" lane="out_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="a.13" speed="11.035111" pos="193.110600" lane="out_0"/>
        <vehicle id="a.14" speed="11.400497" pos="172.636423" lane="out_0"/>
        <vehicle id="a.15" speed="11.083249" pos="151.346269" lane="out_0"/>
        <vehicle id="a.16" speed="11.376206" pos="130.676747" lane="out_0"/>
        <vehicle id="a.17" speed="11.562943" pos="57.665809" lane="out_0"/>
        <vehicle id="a.18" speed="11.419383" pos="36.230725" lane="out_0"/>
        <vehicle id="a.19" speed="7.750814" pos="6.996590" lane="out_0"/>
        <vehicle id="a.20" speed="6.381169" pos="2.397778" lane=":J_0_0"/>
        <vehicle id="a.21" speed="11.700634" pos="255.477348" lane="in_0"/>
        <vehicle id="a.22" speed="11.423612" pos="233.443288" lane="in_0"/>
        <vehicle id="a.23" speed="13.558285" pos="209.367695" lane="in_0"/>
        <vehicle id="a.24" speed="11.930624" pos="163.627701" lane="in_0"/>
        <vehicle id="a.25" speed="10.793715" pos="109.231489" lane="in_0"/>
        <vehicle id="a.26" speed="11.912537" pos="88.080687" lane="in_0"/>
        <vehicle id="a.27" speed="12.852025" pos="50.743416" lane="in_0"/>
        <vehicle id="a.28" speed="6.441285" pos="18.438613" lane="in_0"/>
        <vehicle id="a.29" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="14.712890" pos="92.632984" lane="out_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="a.13" speed="11.526876" pos="204.637476" lane="out_0"/>
        <vehicle id="a.14" speed="10.847097" pos="183.483519" lane="out_0"/>
        <vehicle id="a.15" speed="11.554288" pos="162.900557" lane="out_0"/>
        <vehicle id="a.16" speed="10.585655" pos="141.262402" lane="out_0"/>
        <vehicle id="a.17" speed="11.324895" pos="68.990704" lane="out_0"/>
        <vehicle id="a.18" speed="12.170369" pos="48.401094" lane="out_0"/>
        <vehicle id="a.19" speed="9.138221" pos="16.134811" lane="out_0"/>
        <vehicle id="a.20" speed="8.062471" pos="10.460250" lane=":J_0_0"/>
        <vehicle id="a.21" speed="11.439701" pos="266.917049" lane="in_0"/>
        <vehicle id="a.22" speed="12.291897" pos="245.735185" lane="in_0"/>
        <vehicle id="a.23" speed="12.202689" pos="221.570384" lane="in_0"/>
        <vehicle id="a.24" speed="11.909490" pos="175.537191" lane="in_0"/>
        <vehicle id="a.25" speed="11.180247" pos="120.411736" lane="in_0"/>
        <vehicle id="a.26" speed="11.151686" pos="99.232374" lane="in_0"/>
        <vehicle id="a.27" speed="14.646529" pos="65.389945" lane="in_0"/>
        <vehicle id="a.28" speed="8.064129" pos="26.502742" lane="in_0"/>
        <vehicle id="a.29" speed="2.424378" pos="7.524378" lane="in_0"/>
        <vehicle id="b.6" speed="14.051946" pos="106.684931" lane="out_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="a.13" speed="11.687858" pos="216.325335" lane="out_0"/>
        <vehicle id="a.14" speed="12.020206" pos="195.503726" lane="out_0"/>
        <vehicle id="a.15" speed="10.662328" pos="173.562885" lane="out_0"/>
        <vehicle id="a.16" speed="11.693770" pos="152.956172" lane="out_0"/>
        <vehicle id="a.17" speed="11.512971" pos="80.503675" lane="out_0"/>
        <vehicle id="a.18" speed="11.146675" pos="59.547769" lane="out_0"/>
        <vehicle id="a.19" speed="11.207030" pos="27.341841" lane="out_0"/>
        <vehicle id="a.20" speed="8.594019" pos="6.554269" lane="out_0"/>
        <vehicle id="a.21" speed="11.875385" pos="278.792435" lane="in_0"/>
        <vehicle id="a.22" speed="11.799575" pos="257.534760" lane="in_0"/>
        <vehicle id="a.23" speed="12.433558" pos="234.003942" lane="in_0"/>
        <vehicle id="a.24" speed="12.618190" pos="188.155381" lane="in_0"/>
        <vehicle id="a.25" speed="11.203137" pos="131.614873" lane="in_0"/>
        <vehicle id="a.26" speed="11.480719" pos="110.713093" lane="in_0"/>
        <vehicle id="a.27" speed="15.309016" pos="80.698961" lane="in_0"/>
        <vehicle id="a.28" speed="9.448332" pos="35.951075" lane="in_0"/>
        <vehicle id="a.29" speed="4.048033" pos="11.572412" lane="in_0"/>
        <vehicle id="b.6" speed="14.753583" pos="121.438513" lane="out_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="a.14" speed="11.266713" pos="206.770439" lane="out_0"/>
        <vehicle id="a.15" speed="11.694420" pos="185.257305" lane="out_0"/>
        <vehicle id="a.16" speed="11.019905" pos="163.976076" lane="out_0"/>
        <vehicle id="a.17" speed="11.438404" pos="91.942079" lane="out_0"/>
        <vehicle id="a.18" speed="10.941593" pos="70.489363" lane="out_0"/>
        <vehicle id="a.19" speed="12.819234" pos="40.161075" lane="out_0"/>
        <vehicle id="a.20" speed="10.042088" pos="16.596356" lane="out_0"/>
        <vehicle id="a.21" speed="12.520140" pos="291.312575" lane="in_0"/>
        <vehicle id="a.22" speed="12.361007" pos="269.895767" lane="in_0"/>
        <vehicle id="a.23" speed="12.157972" pos="246.161914" lane="in_0"/>
        <vehicle id="a.24" speed="12.949773" pos="201.105154" lane="in_0"/>
        <vehicle id="a.25" speed="10.624056" pos="142.238929" lane="in_0"/>
        <vehicle id="a.26" speed="11.732931" pos="122.446024" lane="in_0"/>
        <vehicle id="a.27" speed="13.678970" pos="94.377931" lane="in_0"/>
        <vehicle id="a.28" speed="10.930866" pos="46.881940" lane="in_0"/>
        <vehicle id="a.29" speed="6.307135" pos="17.879547" lane="in_0"/>
        <vehicle id="a.30" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="14.650985" pos="136.089498" lane="out_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="a.14" speed="12.583800" pos="219.354239" lane="out_0"/>
        <vehicle id="a.15" speed="11.444402" pos="196.701707" lane="out_0"/>
        <vehicle id="a.16" speed="12.225588" pos="176.201664" lane="out_0"/>
        <vehicle id="a.17" speed="11.204569" pos="103.146648" lane="out_0"/>
        <vehicle id="a.18" speed="11.592113" pos="82.081475" lane="out_0"/>
        <vehicle id="a.19" speed="13.077358" pos="53.238433" lane="out_0"/>
        <vehicle id="a.20" speed="11.901254" pos="28.497611" lane="out_0"/>
        <vehicle id="a.21" speed="8.020140" pos="299.332716" lane="in_0"/>
        <vehicle id="a.22" speed="12.962096" pos="282.857863" lane="in_0"/>
        <vehicle id="a.23" speed="13.030769" pos="259.192683" lane="in_0"/>
        <vehicle id="a.24" speed="12.987962" pos="214.093116" lane="in_0"/>
        <vehicle id="a.25" speed="10.408606" pos="152.647535" lane="in_0"/>
        <vehicle id="a.26" speed="11.075535" pos="133.521559" lane="in_0"/>
        <vehicle id="a.27" speed="13.610022" pos="107.987953" lane="in_0"/>
        <vehicle id="a.28" speed="13.310764" pos="60.192704" lane="in_0"/>
        <vehicle id="a.29" speed="8.109040" pos="25.988587" lane="in_0"/>
        <vehicle id="a.30" speed="2.373995" pos="7.473995" lane="in_0"/>
        <vehicle id="b.6" speed="13.253501" pos="149.342999" lane="out_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="a.15" speed="12.198670" pos="208.900377" lane="out_0"/>
        <vehicle id="a.16" speed="11.455464" pos="187.657128" lane="out_0"/>
        <vehicle id="a.17" speed="11.078580" pos="114.225228" lane="out_0"/>
        <vehicle id="a.18" speed="11.301171" pos="93.382647" lane="out_0"/>
        <vehicle id="a.19" speed="12.890425" pos="66.128859" lane="out_0"/>
        <vehicle id="a.20" speed="13.460509" pos="41.958120" lane="out_0"/>
        <vehicle id="a.21" speed="6.648947" pos="5.981663" lane=":J_0_0"/>
        <vehicle id="a.22" speed="8.462096" pos="291.319959" lane="in_0"/>
        <vehicle id="a.23" speed="13.078993" pos="272.271676" lane="in_0"/>
        <vehicle id="a.24" speed="12.220363" pos="226.313480" lane="in_0"/>
        <vehicle id="a.25" speed="10.643262" pos="163.290797" lane="in_0"/>
        <vehicle id="a.26" speed="10.772794" pos="144.294353" lane="in_0"/>
        <vehicle id="a.27" speed="13.053566" pos="121.041519" lane="in_0"/>
        <vehicle id="a.28" speed="15.177762" pos="75.370466" lane="in_0"/>
        <vehicle id="a.29" speed="10.702494" pos="36.691081" lane="in_0"/>
        <vehicle id="a.30" speed="3.764811" pos="11.238806" lane="in_0"/>
        <vehicle id="b.6" speed="13.600324" pos="162.943323" lane="out_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="a.16" speed="11.709840" pos="199.366968" lane="out_0"/>
        <vehicle id="a.17" speed="11.662275" pos="125.887503" lane="out_0"/>
        <vehicle id="a.18" speed="11.072472" pos="104.455119" lane="out_0"/>
        <vehicle id="a.19" speed="13.346753" pos="79.475612" lane="out_0"/>
        <vehicle id="a.20" speed="13.203148" pos="55.161268" lane="out_0"/>
        <vehicle id="a.21" speed="6.870202" pos="0.351865" lane="out_0"/>
        <vehicle id="a.22" speed="6.823563" pos="298.143523" lane="in_0"/>
        <vehicle id="a.23" speed="8.924503" pos="281.196179" lane="in_0"/>
        <vehicle id="a.24" speed="12.337469" pos="238.650948" lane="in_0"/>
        <vehicle id="a.25" speed="10.877738" pos="174.168535" lane="in_0"/>
        <vehicle id="a.26" speed="10.828438" pos="155.122791" lane="in_0"/>
        <vehicle id="a.27" speed="12.237701" pos="133.279220" lane="in_0"/>
        <vehicle id="a.28" speed="15.547604" pos="90.918070" lane="in_0"/>
        <vehicle id="a.29" speed="12.474377" pos="49.165458" lane="in_0"/>
        <vehicle id="a.30" speed="5.650457" pos="16.889263" lane="in_0"/>
        <vehicle id="a.31" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="12.825842" pos="175.769164" lane="out_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="a.16" speed="13.056899" pos="212.423866" lane="out_0"/>
        <vehicle id="a.17" speed="11.027121" pos="136.914624" lane="out_0"/>
        <vehicle id="a.18" speed="11.967657" pos="116.422776" lane="out_0"/>
        <vehicle id="a.19" speed="12.715536" pos="92.191148" lane="out_0"/>
        <vehicle id="a.20" speed="14.038641" pos="69.199909" lane="out_0"/>
        <vehicle id="a.21" speed="9.165928" pos="9.517793" lane="out_0"/>
        <vehicle id="a.22" speed="6.535605" pos="4.679128" lane=":J_0_0"/>
        <vehicle id="a.23" speed="6.885156" pos="288.081335" lane="in_0"/>
        <vehicle id="a.24" speed="12.700343" pos="251.351292" lane="in_0"/>
        <vehicle id="a.25" speed="10.206871" pos="184.375406" lane="in_0"/>
        <vehicle id="a.26" speed="10.949179" pos="166.071970" lane="in_0"/>
        <vehicle id="a.27" speed="11.442481" pos="144.721701" lane="in_0"/>
        <vehicle id="a.28" speed="15.581129" pos="106.499200" lane="in_0"/>
        <vehicle id="a.29" speed="13.807516" pos="62.972974" lane="in_0"/>
        <vehicle id="a.30" speed="8.029827" pos="24.919089" lane="in_0"/>
        <vehicle id="a.31" speed="2.103899" pos="7.203899" lane="in_0"/>
        <vehicle id="b.6" speed="12.976328" pos="188.745492" lane="out_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="a.17" speed="11.882777" pos="148.797401" lane="out_0"/>
        <vehicle id="a.18" speed="11.340212" pos="127.762988" lane="out_0"/>
        <vehicle id="a.19" speed="12.386806" pos="104.577954" lane="out_0"/>
        <vehicle id="a.20" speed="12.372798" pos="81.572707" lane="out_0"/>
        <vehicle id="a.21" speed="11.210722" pos="20.728515" lane="out_0"/>
        <vehicle id="a.22" speed="7.303393" pos="11.982521" lane=":J_0_0"/>
        <vehicle id="a.23" speed="7.366378" pos="295.447713" lane="in_0"/>
        <vehicle id="a.24" speed="12.985352" pos="264.336643" lane="in_0"/>
        <vehicle id="a.25" speed="11.190996" pos="195.566402" lane="in_0"/>
        <vehicle id="a.26" speed="9.514913" pos="175.586882" lane="in_0"/>
        <vehicle id="a.27" speed="11.051839" pos="155.773540" lane="in_0"/>
        <vehicle id="a.28" speed="14.789607" pos="121.288806" lane="in_0"/>
        <vehicle id="a.29" speed="13.740372" pos="76.713346" lane="in_0"/>
        <vehicle id="a.30" speed="9.446936" pos="34.366025" lane="in_0"/>
        <vehicle id="a.31" speed="3.718953" pos="10.922852" lane="in_0"/>
        <vehicle id="b.6" speed="12.803496" pos="201.548988" lane="out_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="a.17" speed="11.358755" pos="160.156156" lane="out_0"/>
        <vehicle id="a.18" speed="11.380005" pos="139.142993" lane="out_0"/>
        <vehicle id="a.19" speed="12.288491" pos="116.866445" lane="out_0"/>
        <vehicle id="a.20" speed="12.626227" pos="94.198934" lane="out_0"/>
        <vehicle id="a.21" speed="11.813763" pos="32.542278" lane="out_0"/>
        <vehicle id="a.22" speed="7.190191" pos="6.672712" lane="out_0"/>
        <vehicle id="a.23" speed="6.883845" pos="2.331557" lane=":J_0_0"/>
        <vehicle id="a.24" speed="12.546014" pos="276.882657" lane="in_0"/>
        <vehicle id="a.25" speed="10.789085" pos="206.355487" lane="in_0"/>
        <vehicle id="a.26" speed="11.303407" pos="186.890289" lane="in_0"/>
        <vehicle id="a.27" speed="9.467009" pos="165.240549" lane="in_0"/>
        <vehicle id="a.28" speed="14.907010" pos="136.195816" lane="in_0"/>
        <vehicle id="a.29" speed="13.721281" pos="90.434627" lane="in_0"/>
        <vehicle id="a.30" speed="10.879333" pos="45.245358" lane="in_0"/>
        <vehicle id="a.31" speed="5.088231" pos="16.011084" lane="in_0"/>
        <vehicle id="a.32" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="13.835337" pos="215.384325" lane="out_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="a.17" speed="10.946783" pos="171.102940" lane="out_0"/>
        <vehicle id="a.18" speed="10.810396" pos="149.953388" lane="out_0"/>
        <vehicle id="a.19" speed="12.331341" pos="129.197786" lane="out_0"/>
        <vehicle id="a.20" speed="12.337285" pos="106.536219" lane="out_0"/>
        <vehicle id="a.21" speed="11.582570" pos="44.124848" lane="out_0"/>
        <vehicle id="a.22" speed="8.893270" pos="15.565981" lane="out_0"/>
        <vehicle id="a.23" speed="7.745354" pos="10.076911" lane=":J_0_0"/>
        <vehicle id="a.24" speed="10.313471" pos="287.196128" lane="in_0"/>
        <vehicle id="a.25" speed="11.186022" pos="217.541509" lane="in_0"/>
        <vehicle id="a.26" speed="10.279955" pos="197.170244" lane="in_0"/>
        <vehicle id="a.27" speed="11.298147" pos="176.538697" lane="in_0"/>
        <vehicle id="a.28" speed="13.005464" pos="149.201280" lane="in_0"/>
        <vehicle id="a.29" speed="14.242105" pos="104.676732" lane="in_0"/>
        <vehicle id="a.30" speed="13.250108" pos="58.495466" lane="in_0"/>
        <vehicle id="a.31" speed="6.724750" pos="22.735833" lane="in_0"/>
        <vehicle id="a.32" speed="2.378109" pos="7.478109" lane="in_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="a.17" speed="11.275086" pos="182.378025" lane="out_0"/>
        <vehicle id="a.18" speed="10.634843" pos="160.588232" lane="out_0"/>
        <vehicle id="a.19" speed="11.097563" pos="140.295349" lane="out_0"/>
        <vehicle id="a.20" speed="12.877907" pos="119.414126" lane="out_0"/>
        <vehicle id="a.21" speed="11.323300" pos="55.448149" lane="out_0"/>
        <vehicle id="a.22" speed="11.131504" pos="26.697485" lane="out_0"/>
        <vehicle id="a.23" speed="8.448258" pos="6.025169" lane="out_0"/>
        <vehicle id="a.24" speed="9.923035" pos="297.119164" lane="in_0"/>
        <vehicle id="a.25" speed="10.145797" pos="227.687306" lane="in_0"/>
        <vehicle id="a.26" speed="11.008647" pos="208.178890" lane="in_0"/>
        <vehicle id="a.27" speed="11.016911" pos="187.555608" lane="in_0"/>
        <vehicle id="a.28" speed="13.940819" pos="163.142099" lane="in_0"/>
        <vehicle id="a.29" speed="13.716822" pos="118.393554" lane="in_0"/>
        <vehicle id="a.30" speed="13.895929" pos="72.391395" lane="in_0"/>
        <vehicle id="a.31" speed="8.313215" pos="31.049048" lane="in_0"/>
        <vehicle id="a.32" speed="4.807781" pos="12.285890" lane="in_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="a.17" speed="11.109885" pos="193.487911" lane="out_0"/>
        <vehicle id="a.18" speed="11.619816" pos="172.208048" lane="out_0"/>
        <vehicle id="a.19" speed="11.153896" pos="151.449245" lane="out_0"/>
        <vehicle id="a.20" speed="11.820870" pos="131.234996" lane="out_0"/>
        <vehicle id="a.21" speed="11.989608" pos="67.437756" lane="out_0"/>
        <vehicle id="a.22" speed="13.651740" pos="40.349225" lane="out_0"/>
        <vehicle id="a.23" speed="10.122828" pos="16.147997" lane="out_0"/>
        <vehicle id="a.24" speed="6.808360" pos="3.927524" lane=":J_0_0"/>
        <vehicle id="a.25" speed="10.890086" pos="238.577392" lane="in_0"/>
        <vehicle id="a.26" speed="9.579656" pos="217.758547" lane="in_0"/>
        <vehicle id="a.27" speed="10.951227" pos="198.506835" lane="in_0"/>
        <vehicle id="a.28" speed="11.791611" pos="174.933710" lane="in_0"/>
        <vehicle id="a.29" speed="13.610419" pos="132.003973" lane="in_0"/>
        <vehicle id="a.30" speed="13.559894" pos="85.951289" lane="in_0"/>
        <vehicle id="a.31" speed="10.052293" pos="41.101341" lane="in_0"/>
        <vehicle id="a.32" speed="7.199048" pos="19.484937" lane="in_0"/>
        <vehicle id="a.33" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="a.17" speed="11.248784" pos="204.736695" lane="out_0"/>
        <vehicle id="a.18" speed="10.799614" pos="183.007662" lane="out_0"/>
        <vehicle id="a.19" speed="12.081577" pos="163.530822" lane="out_0"/>
        <vehicle id="a.20" speed="10.577737" pos="141.812734" lane="out_0"/>
        <vehicle id="a.21" speed="12.581354" pos="80.019110" lane="out_0"/>
        <vehicle id="a.22" speed="12.621525" pos="52.970751" lane="out_0"/>
        <vehicle id="a.23" speed="12.280990" pos="28.428988" lane="out_0"/>
        <vehicle id="a.24" speed="7.479335" pos="11.406858" lane=":J_0_0"/>
        <vehicle id="a.25" speed="11.436878" pos="250.014270" lane="in_0"/>
        <vehicle id="a.26" speed="11.271949" pos="229.030496" lane="in_0"/>
        <vehicle id="a.27" speed="9.422949" pos="207.929784" lane="in_0"/>
        <vehicle id="a.28" speed="12.022579" pos="186.956289" lane="in_0"/>
        <vehicle id="a.29" speed="13.810723" pos="145.814696" lane="in_0"/>
        <vehicle id="a.30" speed="14.154442" pos="100.105731" lane="in_0"/>
        <vehicle id="a.31" speed="11.663864" pos="52.765205" lane="in_0"/>
        <vehicle id="a.32" speed="9.668167" pos="29.153105" lane="in_0"/>
        <vehicle id="a.33" speed="1.319199" pos="6.419199" lane="in_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="a.17" speed="11.766102" pos="216.502797" lane="out_0"/>
        <vehicle id="a.18" speed="11.998163" pos="195.005825" lane="out_0"/>
        <vehicle id="a.19" speed="10.098329" pos="173.629150" lane="out_0"/>
        <vehicle id="a.20" speed="12.558839" pos="154.371573" lane="out_0"/>
        <vehicle id="a.21" speed="12.231376" pos="92.250486" lane="out_0"/>
        <vehicle id="a.22" speed="12.947985" pos="65.918735" lane="out_0"/>
        <vehicle id="a.23" speed="13.538743" pos="41.967731" lane="out_0"/>
        <vehicle id="a.24" speed="7.160212" pos="6.067070" lane="out_0"/>
        <vehicle id="a.25" speed="10.334639" pos="260.348909" lane="in_0"/>
        <vehicle id="a.26" speed="11.785155" pos="240.815651" lane="in_0"/>
        <vehicle id="a.27" speed="11.644303" pos="219.574087" lane="in_0"/>
        <vehicle id="a.28" speed="9.614776" pos="196.571065" lane="in_0"/>
        <vehicle id="a.29" speed="14.399777" pos="160.214473" lane="in_0"/>
        <vehicle id="a.30" speed="14.105521" pos="114.211252" lane="in_0"/>
        <vehicle id="a.31" speed="11.717515" pos="64.482720" lane="in_0"/>
        <vehicle id="a.32" speed="11.509564" pos="40.662669" lane="in_0"/>
        <vehicle id="a.33" speed="3.476794" pos="9.895992" lane="in_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="a.18" speed="11.637527" pos="206.643353" lane="out_0"/>
        <vehicle id="a.19" speed="11.535587" pos="185.164738" lane="out_0"/>
        <vehicle id="a.20" speed="10.371170" pos="164.742743" lane="out_0"/>
        <vehicle id="a.21" speed="11.751334" pos="104.001820" lane="out_0"/>
        <vehicle id="a.22" speed="13.365300" pos="79.284036" lane="out_0"/>
        <vehicle id="a.23" speed="13.957277" pos="55.925007" lane="out_0"/>
        <vehicle id="a.24" speed="8.464139" pos="14.531209" lane="out_0"/>
        <vehicle id="a.25" speed="10.741645" pos="271.090554" lane="in_0"/>
        <vehicle id="a.26" speed="9.842490" pos="250.658142" lane="in_0"/>
        <vehicle id="a.27" speed="11.442745" pos="231.016832" lane="in_0"/>
        <vehicle id="a.28" speed="12.062275" pos="208.633341" lane="in_0"/>
        <vehicle id="a.29" speed="13.875699" pos="174.090172" lane="in_0"/>
        <vehicle id="a.30" speed="13.664078" pos="127.875331" lane="in_0"/>
        <vehicle id="a.31" speed="12.048233" pos="76.530953" lane="in_0"/>
        <vehicle id="a.32" speed="11.466151" pos="52.128820" lane="in_0"/>
        <vehicle id="a.33" speed="4.779060" pos="14.675052" lane="in_0"/>
        <vehicle id="a.34" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.7" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="a.18" speed="12.996255" pos="219.639607" lane="out_0"/>
        <vehicle id="a.19" speed="11.310230" pos="196.474968" lane="out_0"/>
        <vehicle id="a.20" speed="11.840512" pos="176.583255" lane="out_0"/>
        <vehicle id="a.21" speed="11.690492" pos="115.692312" lane="out_0"/>
        <vehicle id="a.22" speed="12.635705" pos="91.919740" lane="out_0"/>
        <vehicle id="a.23" speed="13.821238" pos="69.746245" lane="out_0"/>
        <vehicle id="a.24" speed="10.663836" pos="25.195045" lane="out_0"/>
        <vehicle id="a.25" speed="11.088518" pos="282.179072" lane="in_0"/>
        <vehicle id="a.26" speed="11.250088" pos="261.908229" lane="in_0"/>
        <vehicle id="a.27" speed="9.838673" pos="240.855505" lane="in_0"/>
        <vehicle id="a.28" speed="12.082767" pos="220.716108" lane="in_0"/>
        <vehicle id="a.29" speed="14.412455" pos="188.502627" lane="in_0"/>
        <vehicle id="a.30" speed="13.827559" pos="141.702890" lane="in_0"/>
        <vehicle id="a.31" speed="11.890328" pos="88.421281" lane="in_0"/>
        <vehicle id="a.32" speed="10.740886" pos="62.869705" lane="in_0"/>
        <vehicle id="a.33" speed="6.448203" pos="21.123256" lane="in_0"/>
        <vehicle id="a.34" speed="1.358904" pos="6.458904" lane="in_0"/>
        <vehicle id="b.7" speed="1.591724" pos="6.691724" lane="out_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="a.19" speed="12.837184" pos="209.312152" lane="out_0"/>
        <vehicle id="a.20" speed="10.860835" pos="187.444090" lane="out_0"/>
        <vehicle id="a.21" speed="11.770118" pos="127.462430" lane="out_0"/>
        <vehicle id="a.22" speed="12.972198" pos="104.891938" lane="out_0"/>
        <vehicle id="a.23" speed="12.559070" pos="82.305315" lane="out_0"/>
        <vehicle id="a.24" speed="12.266766" pos="37.461811" lane="out_0"/>
        <vehicle id="a.25" speed="9.999626" pos="292.178698" lane="in_0"/>
        <vehicle id="a.26" speed="10.513817" pos="272.422047" lane="in_0"/>
        <vehicle id="a.27" speed="11.601695" pos="252.457200" lane="in_0"/>
        <vehicle id="a.28" speed="9.645817" pos="230.361925" lane="in_0"/>
        <vehicle id="a.29" speed="13.600851" pos="202.103478" lane="in_0"/>
        <vehicle id="a.30" speed="14.237246" pos="155.940136" lane="in_0"/>
        <vehicle id="a.31" speed="11.445832" pos="99.867113" lane="in_0"/>
        <vehicle id="a.32" speed="11.303280" pos="74.172986" lane="in_0"/>
        <vehicle id="a.33" speed="8.309602" pos="29.432858" lane="in_0"/>
        <vehicle id="a.34" speed="3.673629" pos="10.132533" lane="in_0"/>
        <vehicle id="b.7" speed="3.770283" pos="10.462007" lane="out_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="a.20" speed="13.064072" pos="200.508162" lane="out_0"/>
        <vehicle id="a.21" speed="12.142166" pos="139.604596" lane="out_0"/>
        <vehicle id="a.22" speed="12.709087" pos="117.601025" lane="out_0"/>
        <vehicle id="a.23" speed="13.157751" pos="95.463066" lane="out_0"/>
        <vehicle id="a.24" speed="11.939919" pos="49.401730" lane="out_0"/>
        <vehicle id="a.25" speed="7.341066" pos="299.519764" lane="in_0"/>
        <vehicle id="a.26" speed="10.386373" pos="282.808420" lane="in_0"/>
        <vehicle id="a.27" speed="9.916004" pos="262.373204" lane="in_0"/>
        <vehicle id="a.28" speed="11.740305" pos="242.102230" lane="in_0"/>
        <vehicle id="a.29" speed="12.301739" pos="214.405216" lane="in_0"/>
        <vehicle id="a.30" speed="14.421434" pos="170.361570" lane="in_0"/>
        <vehicle id="a.31" speed="11.993846" pos="111.860959" lane="in_0"/>
        <vehicle id="a.32" speed="11.314372" pos="85.487358" lane="in_0"/>
        <vehicle id="a.33" speed="10.026696" pos="39.459554" lane="in_0"/>
        <vehicle id="a.34" speed="5.926250" pos="16.058782" lane="in_0"/>
        <vehicle id="a.35" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.7" speed="5.657026" pos="16.119033" lane="out_0"/>
        <vehicle id="b.8" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="a.20" speed="14.693403" pos="215.201566" lane="out_0"/>
        <vehicle id="a.21" speed="11.754710" pos="151.359306" lane="out_0"/>
        <vehicle id="a.22" speed="12.430329" pos="130.031355" lane="out_0"/>
        <vehicle id="a.23" speed="12.894363" pos="108.357429" lane="out_0"/>
        <vehicle id="a.24" speed="12.848601" pos="62.250331" lane="out_0"/>
        <vehicle id="a.25" speed="5.500795" pos="5.020559" lane=":J_0_0"/>
        <vehicle id="a.26" speed="8.046802" pos="290.855222" lane="in_0"/>
        <vehicle id="a.27" speed="10.853491" pos="273.226695" lane="in_0"/>
        <vehicle id="a.28" speed="9.629476" pos="251.731706" lane="in_0"/>
        <vehicle id="a.29" speed="14.138246" pos="228.543463" lane="in_0"/>
        <vehicle id="a.30" speed="14.467694" pos="184.829264" lane="in_0"/>
        <vehicle id="a.31" speed="12.051603" pos="123.912562" lane="in_0"/>
        <vehicle id="a.32" speed="10.945826" pos="96.433184" lane="in_0"/>
        <vehicle id="a.33" speed="12.044988" pos="51.504541" lane="in_0"/>
        <vehicle id="a.34" speed="7.459347" pos="23.518129" lane="in_0"/>
        <vehicle id="a.35" speed="2.347768" pos="7.447768" lane="in_0"/>
        <vehicle id="b.7" speed="7.485580" pos="23.604613" lane="out_0"/>
        <vehicle id="b.8" speed="1.522815" pos="6.622815" lane="out_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="a.21" speed="11.936677" pos="163.295983" lane="out_0"/>
        <vehicle id="a.22" speed="12.088108" pos="142.119463" lane="out_0"/>
        <vehicle id="a.23" speed="12.642840" pos="121.000269" lane="out_0"/>
        <vehicle id="a.24" speed="12.973867" pos="75.224198" lane="out_0"/>
        <vehicle id="a.25" speed="4.284746" pos="9.305305" lane=":J_0_0"/>
        <vehicle id="a.26" speed="4.967403" pos="295.822625" lane="in_0"/>
        <vehicle id="a.27" speed="8.531029" pos="281.757724" lane="in_0"/>
        <vehicle id="a.28" speed="11.234403" pos="262.966109" lane="in_0"/>
        <vehicle id="a.29" speed="10.997728" pos="239.541190" lane="in_0"/>
        <vehicle id="a.30" speed="13.425021" pos="198.254286" lane="in_0"/>
        <vehicle id="a.31" speed="12.088684" pos="136.001246" lane="in_0"/>
        <vehicle id="a.32" speed="10.879217" pos="107.312401" lane="in_0"/>
        <vehicle id="a.33" speed="12.274603" pos="63.779145" lane="in_0"/>
        <vehicle id="a.34" speed="9.442393" pos="32.960523" lane="in_0"/>
        <vehicle id="a.35" speed="4.289675" pos="11.737443" lane="in_0"/>
        <vehicle id="b.7" speed="9.839761" pos="33.444374" lane="out_0"/>
        <vehicle id="b.8" speed="3.611915" pos="10.234729" lane="out_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="a.21" speed="11.744675" pos="175.040658" lane="out_0"/>
        <vehicle id="a.22" speed="11.542201" pos="153.661663" lane="out_0"/>
        <vehicle id="a.23" speed="11.570843" pos="132.571111" lane="out_0"/>
        <vehicle id="a.24" speed="11.822706" pos="87.046904" lane="out_0"/>
        <vehicle id="a.25" speed="4.737942" pos="1.543247" lane="out_0"/>
        <vehicle id="a.26" speed="3.974008" pos="299.796633" lane="in_0"/>
        <vehicle id="a.27" speed="4.688588" pos="286.446312" lane="in_0"/>
        <vehicle id="a.28" speed="8.549369" pos="271.515478" lane="in_0"/>
        <vehicle id="a.29" speed="12.728096" pos="252.269286" lane="in_0"/>
        <vehicle id="a.30" speed="13.918155" pos="212.172441" lane="in_0"/>
        <vehicle id="a.31" speed="11.485361" pos="147.486607" lane="in_0"/>
        <vehicle id="a.32" speed="10.776883" pos="118.089283" lane="in_0"/>
        <vehicle id="a.33" speed="12.847812" pos="76.626957" lane="in_0"/>
        <vehicle id="a.34" speed="10.889419" pos="43.849942" lane="in_0"/>
        <vehicle id="a.35" speed="6.842633" pos="18.580076" lane="in_0"/>
        <vehicle id="a.36" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.7" speed="11.345031" pos="44.789406" lane="out_0"/>
        <vehicle id="b.8" speed="5.728703" pos="15.963432" lane="out_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="a.21" speed="11.429859" pos="186.470517" lane="out_0"/>
        <vehicle id="a.22" speed="12.307449" pos="165.969112" lane="out_0"/>
        <vehicle id="a.23" speed="12.123764" pos="144.694875" lane="out_0"/>
        <vehicle id="a.24" speed="13.045143" pos="100.092047" lane="out_0"/>
        <vehicle id="a.25" speed="6.151528" pos="7.694775" lane="out_0"/>
        <vehicle id="a.26" speed="4.918219" pos="4.714852" lane=":J_0_0"/>
        <vehicle id="a.27" speed="3.926045" pos="290.372357" lane="in_0"/>
        <vehicle id="a.28" speed="5.523632" pos="277.039110" lane="in_0"/>
        <vehicle id="a.29" speed="8.645386" pos="260.914671" lane="in_0"/>
        <vehicle id="a.30" speed="14.152360" pos="226.324801" lane="in_0"/>
        <vehicle id="a.31" speed="11.480244" pos="158.966851" lane="in_0"/>
        <vehicle id="a.32" speed="10.850353" pos="128.939636" lane="in_0"/>
        <vehicle id="a.33" speed="11.704944" pos="88.331901" lane="in_0"/>
        <vehicle id="a.34" speed="11.176578" pos="55.026519" lane="in_0"/>
        <vehicle id="a.35" speed="8.681952" pos="27.262028" lane="in_0"/>
        <vehicle id="a.36" speed="1.627613" pos="6.727613" lane="in_0"/>
        <vehicle id="b.7" speed="13.177069" pos="57.966475" lane="out_0"/>
        <vehicle id="b.8" speed="7.857768" pos="23.821200" lane="out_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="a.21" speed="11.404340" pos="197.874857" lane="out_0"/>
        <vehicle id="a.22" speed="11.904887" pos="177.873999" lane="out_0"/>
        <vehicle id="a.23" speed="12.502140" pos="157.197015" lane="out_0"/>
        <vehicle id="a.24" speed="12.461944" pos="112.553991" lane="out_0"/>
        <vehicle id="a.25" speed="7.231918" pos="14.926693" lane="out_0"/>
        <vehicle id="a.26" speed="6.762623" pos="11.477475" lane=":J_0_0"/>
        <vehicle id="a.27" speed="5.166569" pos="295.538926" lane="in_0"/>
        <vehicle id="a.28" speed="4.247425" pos="281.286535" lane="in_0"/>
        <vehicle id="a.29" speed="6.735108" pos="267.649779" lane="in_0"/>
        <vehicle id="a.30" speed="13.729884" pos="240.054685" lane="in_0"/>
        <vehicle id="a.31" speed="12.572854" pos="171.539705" lane="in_0"/>
        <vehicle id="a.32" speed="11.171492" pos="140.111128" lane="in_0"/>
        <vehicle id="a.33" speed="11.947629" pos="100.279530" lane="in_0"/>
        <vehicle id="a.34" speed="10.410456" pos="65.436976" lane="in_0"/>
        <vehicle id="a.35" speed="10.388899" pos="37.650927" lane="in_0"/>
        <vehicle id="a.36" speed="3.158096" pos="9.885709" lane="in_0"/>
        <vehicle id="b.7" speed="14.227685" pos="72.194160" lane="out_0"/>
        <vehicle id="b.8" speed="9.312473" pos="33.133673" lane="out_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="a.21" speed="11.527835" pos="209.402692" lane="out_0"/>
        <vehicle id="a.22" speed="10.813874" pos="188.687873" lane="out_0"/>
        <vehicle id="a.23" speed="11.064242" pos="168.261258" lane="out_0"/>
        <vehicle id="a.24" speed="12.549998" pos="125.103989" lane="out_0"/>
        <vehicle id="a.25" speed="8.582201" pos="23.508894" lane="out_0"/>
        <vehicle id="a.26" speed="7.247177" pos="6.224652" lane="out_0"/>
        <vehicle id="a.27" speed="7.337720" pos="2.876647" lane=":J_0_0"/>
        <vehicle id="a.28" speed="5.025859" pos="286.312394" lane="in_0"/>
        <vehicle id="a.29" speed="4.160962" pos="271.810741" lane="in_0"/>
        <vehicle id="a.30" speed="10.682968" pos="250.737652" lane="in_0"/>
        <vehicle id="a.31" speed="12.052662" pos="183.592367" lane="in_0"/>
        <vehicle id="a.32" speed="10.911684" pos="151.022812" lane="in_0"/>
        <vehicle id="a.33" speed="12.744609" pos="113.024139" lane="in_0"/>
        <vehicle id="a.34" speed="10.239595" pos="75.676571" lane="in_0"/>
        <vehicle id="a.35" speed="12.338012" pos="49.988939" lane="in_0"/>
        <vehicle id="a.36" speed="5.596541" pos="15.482250" lane="in_0"/>
        <vehicle id="a.37" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.7" speed="13.508224" pos="85.702384" lane="out_0"/>
        <vehicle id="b.8" speed="11.655993" pos="44.789666" lane="out_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="a.22" speed="10.962963" pos="199.650835" lane="out_0"/>
        <vehicle id="a.23" speed="11.465024" pos="179.726282" lane="out_0"/>
        <vehicle id="a.24" speed="12.002279" pos="137.106268" lane="out_0"/>
        <vehicle id="a.25" speed="9.936350" pos="33.445244" lane="out_0"/>
        <vehicle id="a.26" speed="8.931301" pos="15.155953" lane="out_0"/>
        <vehicle id="a.27" speed="7.679303" pos="10.555949" lane=":J_0_0"/>
        <vehicle id="a.28" speed="7.474418" pos="293.786812" lane="in_0"/>
        <vehicle id="a.29" speed="5.168587" pos="276.979328" lane="in_0"/>
        <vehicle id="a.30" speed="8.243002" pos="258.980655" lane="in_0"/>
        <vehicle id="a.31" speed="11.825308" pos="195.417674" lane="in_0"/>
        <vehicle id="a.32" speed="10.876114" pos="161.898926" lane="in_0"/>
        <vehicle id="a.33" speed="12.875499" pos="125.899639" lane="in_0"/>
        <vehicle id="a.34" speed="11.179585" pos="86.856156" lane="in_0"/>
        <vehicle id="a.35" speed="11.801173" pos="61.790112" lane="in_0"/>
        <vehicle id="a.36" speed="7.470863" pos="22.953113" lane="in_0"/>
        <vehicle id="a.37" speed="1.316175" pos="6.416175" lane="in_0"/>
        <vehicle id="b.7" speed="14.308459" pos="100.010842" lane="out_0"/>
        <vehicle id="b.8" speed="13.083947" pos="57.873613" lane="out_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="a.22" speed="12.638982" pos="212.289818" lane="out_0"/>
        <vehicle id="a.23" speed="10.257314" pos="189.983596" lane="out_0"/>
        <vehicle id="a.24" speed="12.441510" pos="149.547779" lane="out_0"/>
        <vehicle id="a.25" speed="10.948203" pos="44.393448" lane="out_0"/>
        <vehicle id="a.26" speed="9.190296" pos="24.346249" lane="out_0"/>
        <vehicle id="a.27" speed="8.156040" pos="6.211989" lane="out_0"/>
        <vehicle id="a.28" speed="8.249669" pos="2.036481" lane=":J_0_0"/>
        <vehicle id="a.29" speed="6.836285" pos="283.815613" lane="in_0"/>
        <vehicle id="a.30" speed="6.802705" pos="265.783360" lane="in_0"/>
        <vehicle id="a.31" speed="11.758530" pos="207.176205" lane="in_0"/>
        <vehicle id="a.32" speed="11.552923" pos="173.451850" lane="in_0"/>
        <vehicle id="a.33" speed="11.748003" pos="137.647642" lane="in_0"/>
        <vehicle id="a.34" speed="10.231886" pos="97.088042" lane="in_0"/>
        <vehicle id="a.35" speed="13.245340" pos="75.035452" lane="in_0"/>
        <vehicle id="a.36" speed="9.329334" pos="32.282447" lane="in_0"/>
        <vehicle id="a.37" speed="3.068256" pos="9.484432" lane="in_0"/>
        <vehicle id="b.7" speed="14.041024" pos="114.051867" lane="out_0"/>
        <vehicle id="b.8" speed="12.921982" pos="70.795595" lane="out_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="a.23" speed="11.984618" pos="201.968214" lane="out_0"/>
        <vehicle id="a.24" speed="12.553251" pos="162.101030" lane="out_0"/>
        <vehicle id="a.25" speed="10.345734" pos="54.739182" lane="out_0"/>
        <vehicle id="a.26" speed="11.394327" pos="35.740576" lane="out_0"/>
        <vehicle id="a.27" speed="9.589597" pos="15.801586" lane="out_0"/>
        <vehicle id="a.28" speed="7.861372" pos="9.897853" lane=":J_0_0"/>
        <vehicle id="a.29" speed="8.807855" pos="292.623468" lane="in_0"/>
        <vehicle id="a.30" speed="7.611581" pos="273.394941" lane="in_0"/>
        <vehicle id="a.31" speed="11.979562" pos="219.155767" lane="in_0"/>
        <vehicle id="a.32" speed="10.935122" pos="184.386971" lane="in_0"/>
        <vehicle id="a.33" speed="12.979982" pos="150.627623" lane="in_0"/>
        <vehicle id="a.34" speed="11.463489" pos="108.551531" lane="in_0"/>
        <vehicle id="a.35" speed="10.634342" pos="85.669794" lane="in_0"/>
        <vehicle id="a.36" speed="11.493370" pos="43.775817" lane="in_0"/>
        <vehicle id="a.37" speed="4.872972" pos="14.357404" lane="in_0"/>
        <vehicle id="a.38" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.7" speed="14.042592" pos="128.094459" lane="out_0"/>
        <vehicle id="b.8" speed="13.220744" pos="84.016339" lane="out_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="a.23" speed="13.854404" pos="215.822618" lane="out_0"/>
        <vehicle id="a.24" speed="11.861663" pos="173.962693" lane="out_0"/>
        <vehicle id="a.25" speed="11.145950" pos="65.885132" lane="out_0"/>
        <vehicle id="a.26" speed="10.425578" pos="46.166155" lane="out_0"/>
        <vehicle id="a.27" speed="11.347552" pos="27.149138" lane="out_0"/>
        <vehicle id="a.28" speed="8.940424" pos="6.338277" lane="out_0"/>
        <vehicle id="a.29" speed="7.837904" pos="0.461372" lane=":J_0_0"/>
        <vehicle id="a.30" speed="8.661399" pos="282.056340" lane="in_0"/>
        <vehicle id="a.31" speed="11.444822" pos="230.600589" lane="in_0"/>
        <vehicle id="a.32" speed="10.706777" pos="195.093748" lane="in_0"/>
        <vehicle id="a.33" speed="12.082809" pos="162.710432" lane="in_0"/>
        <vehicle id="a.34" speed="10.438364" pos="118.989895" lane="in_0"/>
        <vehicle id="a.35" speed="12.680140" pos="98.349934" lane="in_0"/>
        <vehicle id="a.36" speed="13.653280" pos="57.429097" lane="in_0"/>
        <vehicle id="a.37" speed="6.683329" pos="21.040734" lane="in_0"/>
        <vehicle id="a.38" speed="1.085635" pos="6.185635" lane="in_0"/>
        <vehicle id="b.7" speed="13.964189" pos="142.058648" lane="out_0"/>
        <vehicle id="b.8" speed="12.688135" pos="96.704474" lane="out_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="a.24" speed="12.329308" pos="186.292001" lane="out_0"/>
        <vehicle id="a.25" speed="10.665346" pos="76.550479" lane="out_0"/>
        <vehicle id="a.26" speed="10.213661" pos="56.379816" lane="out_0"/>
        <vehicle id="a.27" speed="9.598590" pos="36.747728" lane="out_0"/>
        <vehicle id="a.28" speed="11.393149" pos="17.731426" lane="out_0"/>
        <vehicle id="a.29" speed="8.033999" pos="8.495371" lane=":J_0_0"/>
        <vehicle id="a.30" speed="8.439904" pos="290.496244" lane="in_0"/>
        <vehicle id="a.31" speed="11.763752" pos="242.364341" lane="in_0"/>
        <vehicle id="a.32" speed="11.230406" pos="206.324154" lane="in_0"/>
        <vehicle id="a.33" speed="12.054066" pos="174.764498" lane="in_0"/>
        <vehicle id="a.34" speed="10.505090" pos="129.494985" lane="in_0"/>
        <vehicle id="a.35" speed="10.840883" pos="109.190817" lane="in_0"/>
        <vehicle id="a.36" speed="13.192910" pos="70.622007" lane="in_0"/>
        <vehicle id="a.37" speed="9.185039" pos="30.225772" lane="in_0"/>
        <vehicle id="a.38" speed="3.545329" pos="9.730964" lane="in_0"/>
        <vehicle id="b.7" speed="14.257213" pos="156.315861" lane="out_0"/>
        <vehicle id="b.8" speed="12.091339" pos="108.795813" lane="out_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="a.24" speed="12.472593" pos="198.764594" lane="out_0"/>
        <vehicle id="a.25" speed="11.283757" pos="87.834236" lane="out_0"/>
        <vehicle id="a.26" speed="10.837544" pos="67.217360" lane="out_0"/>
        <vehicle id="a.27" speed="9.843061" pos="46.590788" lane="out_0"/>
        <vehicle id="a.28" speed="10.206657" pos="27.938083" lane="out_0"/>
        <vehicle id="a.29" speed="7.862695" pos="3.858066" lane="out_0"/>
        <vehicle id="a.30" speed="8.558212" pos="299.054456" lane="in_0"/>
        <vehicle id="a.31" speed="12.227710" pos="254.592051" lane="in_0"/>
        <vehicle id="a.32" speed="11.866932" pos="218.191086" lane="in_0"/>
        <vehicle id="a.33" speed="12.093817" pos="186.858315" lane="in_0"/>
        <vehicle id="a.34" speed="10.743420" pos="140.238405" lane="in_0"/>
        <vehicle id="a.35" speed="10.073284" pos="119.264101" lane="in_0"/>
        <vehicle id="a.36" speed="12.739504" pos="83.361511" lane="in_0"/>
        <vehicle id="a.37" speed="11.103645" pos="41.329418" lane="in_0"/>
        <vehicle id="a.38" speed="5.520463" pos="15.251427" lane="in_0"/>
        <vehicle id="a.39" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.7" speed="14.298757" pos="170.614618" lane="out_0"/>
        <vehicle id="b.8" speed="13.006820" pos="121.802633" lane="out_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="a.24" speed="12.284068" pos="211.048662" lane="out_0"/>
        <vehicle id="a.25" speed="11.344285" pos="99.178521" lane="out_0"/>
        <vehicle id="a.26" speed="11.836131" pos="79.053491" lane="out_0"/>
        <vehicle id="a.27" speed="10.508776" pos="57.099565" lane="out_0"/>
        <vehicle id="a.28" speed="9.934474" pos="37.872557" lane="out_0"/>
        <vehicle id="a.29" speed="10.365004" pos="14.223070" lane="out_0"/>
        <vehicle id="a.30" speed="7.469104" pos="6.523559" lane=":J_0_0"/>
        <vehicle id="a.31" speed="12.068206" pos="266.660257" lane="in_0"/>
        <vehicle id="a.32" speed="11.552537" pos="229.743623" lane="in_0"/>
        <vehicle id="a.33" speed="12.613640" pos="199.471955" lane="in_0"/>
        <vehicle id="a.34" speed="10.965474" pos="151.203879" lane="in_0"/>
        <vehicle id="a.35" speed="11.636433" pos="130.900534" lane="in_0"/>
        <vehicle id="a.36" speed="12.825216" pos="96.186728" lane="in_0"/>
        <vehicle id="a.37" speed="12.217116" pos="53.546533" lane="in_0"/>
        <vehicle id="a.38" speed="6.870453" pos="22.121880" lane="in_0"/>
        <vehicle id="a.39" speed="1.640983" pos="6.740983" lane="in_0"/>
        <vehicle id="b.7" speed="13.873995" pos="184.488613" lane="out_0"/>
        <vehicle id="b.8" speed="12.812428" pos="134.615061" lane="out_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="a.25" speed="10.194099" pos="109.372620" lane="out_0"/>
        <vehicle id="a.26" speed="11.552148" pos="90.605639" lane="out_0"/>
        <vehicle id="a.27" speed="12.102542" pos="69.202107" lane="out_0"/>
        <vehicle id="a.28" speed="9.858945" pos="47.731502" lane="out_0"/>
        <vehicle id="a.29" speed="11.481723" pos="25.704793" lane="out_0"/>
        <vehicle id="a.30" speed="7.169800" pos="1.193359" lane="out_0"/>
        <vehicle id="a.31" speed="12.666587" pos="279.326844" lane="in_0"/>
        <vehicle id="a.32" speed="11.864549" pos="241.608172" lane="in_0"/>
        <vehicle id="a.33" speed="11.981533" pos="211.453488" lane="in_0"/>
        <vehicle id="a.34" speed="10.390222" pos="161.594101" lane="in_0"/>
        <vehicle id="a.35" speed="10.437604" pos="141.338138" lane="in_0"/>
        <vehicle id="a.36" speed="13.416572" pos="109.603300" lane="in_0"/>
        <vehicle id="a.37" speed="12.291400" pos="65.837933" lane="in_0"/>
        <vehicle id="a.38" speed="8.891897" pos="31.013777" lane="in_0"/>
        <vehicle id="a.39" speed="4.208727" pos="10.949710" lane="in_0"/>
        <vehicle id="b.7" speed="13.628544" pos="198.117157" lane="out_0"/>
        <vehicle id="b.8" speed="12.096492" pos="146.711553" lane="out_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="a.25" speed="11.014437" pos="120.387056" lane="out_0"/>
        <vehicle id="a.26" speed="9.701677" pos="100.307316" lane="out_0"/>
        <vehicle id="a.27" speed="11.935264" pos="81.137371" lane="out_0"/>
        <vehicle id="a.28" speed="12.142093" pos="59.873594" lane="out_0"/>
        <vehicle id="a.29" speed="10.798679" pos="36.503472" lane="out_0"/>
        <vehicle id="a.30" speed="8.909742" pos="10.103101" lane="out_0"/>
        <vehicle id="a.31" speed="11.951537" pos="291.278381" lane="in_0"/>
        <vehicle id="a.32" speed="10.822179" pos="252.430351" lane="in_0"/>
        <vehicle id="a.33" speed="12.749445" pos="224.202934" lane="in_0"/>
        <vehicle id="a.34" speed="11.010541" pos="172.604642" lane="in_0"/>
        <vehicle id="a.35" speed="11.129216" pos="152.467354" lane="in_0"/>
        <vehicle id="a.36" speed="13.473886" pos="123.077185" lane="in_0"/>
        <vehicle id="a.37" speed="12.255150" pos="78.093083" lane="in_0"/>
        <vehicle id="a.38" speed="10.970480" pos="41.984257" lane="in_0"/>
        <vehicle id="a.39" speed="6.510343" pos="17.460053" lane="in_0"/>
        <vehicle id="a.40" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.7" speed="14.361239" pos="212.478396" lane="out_0"/>
        <vehicle id="b.8" speed="13.128137" pos="159.839691" lane="out_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="a.25" speed="10.532306" pos="130.919362" lane="out_0"/>
        <vehicle id="a.26" speed="10.700519" pos="111.007835" lane="out_0"/>
        <vehicle id="a.27" speed="10.319688" pos="91.457059" lane="out_0"/>
        <vehicle id="a.28" speed="11.343897" pos="71.217492" lane="out_0"/>
        <vehicle id="a.29" speed="12.834631" pos="49.338103" lane="out_0"/>
        <vehicle id="a.30" speed="10.412281" pos="20.515382" lane="out_0"/>
        <vehicle id="a.31" speed="8.048298" pos="299.326680" lane="in_0"/>
        <vehicle id="a.32" speed="10.652840" pos="263.083191" lane="in_0"/>
        <vehicle id="a.33" speed="11.717969" pos="235.920903" lane="in_0"/>
        <vehicle id="a.34" speed="11.382069" pos="183.986711" lane="in_0"/>
        <vehicle id="a.35" speed="10.983375" pos="163.450729" lane="in_0"/>
        <vehicle id="a.36" speed="12.850614" pos="135.927799" lane="in_0"/>
        <vehicle id="a.37" speed="12.682854" pos="90.775937" lane="in_0"/>
        <vehicle id="a.38" speed="12.502210" pos="54.486467" lane="in_0"/>
        <vehicle id="a.39" speed="8.583854" pos="26.043907" lane="in_0"/>
        <vehicle id="a.40" speed="1.903344" pos="7.003344" lane="in_0"/>
        <vehicle id="b.8" speed="12.885454" pos="172.725145" lane="out_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="a.25" speed="10.667905" pos="141.587268" lane="out_0"/>
        <vehicle id="a.26" speed="9.892634" pos="120.900469" lane="out_0"/>
        <vehicle id="a.27" speed="10.106073" pos="101.563132" lane="out_0"/>
        <vehicle id="a.28" speed="9.964137" pos="81.181629" lane="out_0"/>
        <vehicle id="a.29" speed="11.570450" pos="60.908553" lane="out_0"/>
        <vehicle id="a.30" speed="12.247634" pos="32.763016" lane="out_0"/>
        <vehicle id="a.31" speed="6.368451" pos="5.695131" lane=":J_0_0"/>
        <vehicle id="a.32" speed="11.471761" pos="274.554952" lane="in_0"/>
        <vehicle id="a.33" speed="11.858433" pos="247.779336" lane="in_0"/>
        <vehicle id="a.34" speed="11.434926" pos="195.421637" lane="in_0"/>
        <vehicle id="a.35" speed="10.809636" pos="174.260365" lane="in_0"/>
        <vehicle id="a.36" speed="12.985954" pos="148.913754" lane="in_0"/>
        <vehicle id="a.37" speed="12.326387" pos="103.102324" lane="in_0"/>
        <vehicle id="a.38" speed="13.417131" pos="67.903598" lane="in_0"/>
        <vehicle id="a.39" speed="11.044211" pos="37.088118" lane="in_0"/>
        <vehicle id="a.40" speed="4.220457" pos="11.223802" lane="in_0"/>
        <vehicle id="b.8" speed="13.234121" pos="185.959266" lane="out_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="a.25" speed="10.762196" pos="152.349463" lane="out_0"/>
        <vehicle id="a.26" speed="11.007556" pos="131.908025" lane="out_0"/>
        <vehicle id="a.27" speed="9.985593" pos="111.548726" lane="out_0"/>
        <vehicle id="a.28" speed="10.859070" pos="92.040699" lane="out_0"/>
        <vehicle id="a.29" speed="9.770264" pos="70.678818" lane="out_0"/>
        <vehicle id="a.30" speed="14.240934" pos="47.003950" lane="out_0"/>
        <vehicle id="a.31" speed="6.560261" pos="12.255392" lane=":J_0_0"/>
        <vehicle id="a.32" speed="10.676983" pos="285.231935" lane="in_0"/>
        <vehicle id="a.33" speed="12.821916" pos="260.601253" lane="in_0"/>
        <vehicle id="a.34" speed="11.221408" pos="206.643045" lane="in_0"/>
        <vehicle id="a.35" speed="11.390106" pos="185.650471" lane="in_0"/>
        <vehicle id="a.36" speed="12.293849" pos="161.207602" lane="in_0"/>
        <vehicle id="a.37" speed="12.134319" pos="115.236643" lane="in_0"/>
        <vehicle id="a.38" speed="13.757120" pos="81.660718" lane="in_0"/>
        <vehicle id="a.39" speed="13.473514" pos="50.561631" lane="in_0"/>
        <vehicle id="a.40" speed="5.562388" pos="16.786189" lane="in_0"/>
        <vehicle id="a.41" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.8" speed="12.604082" pos="198.563348" lane="out_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="a.25" speed="10.437370" pos="162.786834" lane="out_0"/>
        <vehicle id="a.26" speed="11.168085" pos="143.076110" lane="out_0"/>
        <vehicle id="a.27" speed="10.488298" pos="122.037024" lane="out_0"/>
        <vehicle id="a.28" speed="9.924693" pos="101.965391" lane="out_0"/>
        <vehicle id="a.29" speed="11.841687" pos="82.520504" lane="out_0"/>
        <vehicle id="a.30" speed="11.037912" pos="58.041862" lane="out_0"/>
        <vehicle id="a.31" speed="6.723608" pos="6.479000" lane="out_0"/>
        <vehicle id="a.32" speed="10.623613" pos="295.855548" lane="in_0"/>
        <vehicle id="a.33" speed="12.256941" pos="272.858194" lane="in_0"/>
        <vehicle id="a.34" speed="10.660581" pos="217.303626" lane="in_0"/>
        <vehicle id="a.35" speed="11.783073" pos="197.433545" lane="in_0"/>
        <vehicle id="a.36" speed="12.981758" pos="174.189360" lane="in_0"/>
        <vehicle id="a.37" speed="12.610695" pos="127.847338" lane="in_0"/>
        <vehicle id="a.38" speed="13.620969" pos="95.281687" lane="in_0"/>
        <vehicle id="a.39" speed="14.057180" pos="64.618811" lane="in_0"/>
        <vehicle id="a.40" speed="7.201395" pos="23.987584" lane="in_0"/>
        <vehicle id="a.41" speed="2.592548" pos="7.692548" lane="in_0"/>
        <vehicle id="b.8" speed="12.660009" pos="211.223357" lane="out_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="a.25" speed="11.009538" pos="173.796372" lane="out_0"/>
        <vehicle id="a.26" speed="10.400227" pos="153.476337" lane="out_0"/>
        <vehicle id="a.27" speed="11.482345" pos="133.519369" lane="out_0"/>
        <vehicle id="a.28" speed="10.127839" pos="112.093230" lane="out_0"/>
        <vehicle id="a.29" speed="9.437501" pos="91.958005" lane="out_0"/>
        <vehicle id="a.30" speed="13.503279" pos="71.545141" lane="out_0"/>
        <vehicle id="a.31" speed="8.208518" pos="14.687518" lane="out_0"/>
        <vehicle id="a.32" speed="6.610128" pos="2.465676" lane=":J_0_0"/>
        <vehicle id="a.33" speed="11.746488" pos="284.604682" lane="in_0"/>
        <vehicle id="a.34" speed="11.177068" pos="228.480694" lane="in_0"/>
        <vehicle id="a.35" speed="10.493965" pos="207.927510" lane="in_0"/>
        <vehicle id="a.36" speed="12.122445" pos="186.311806" lane="in_0"/>
        <vehicle id="a.37" speed="11.690354" pos="139.537692" lane="in_0"/>
        <vehicle id="a.38" speed="14.369519" pos="109.651205" lane="in_0"/>
        <vehicle id="a.39" speed="13.554420" pos="78.173232" lane="in_0"/>
        <vehicle id="a.40" speed="9.257808" pos="33.245392" lane="in_0"/>
        <vehicle id="a.41" speed="4.588433" pos="12.280980" lane="in_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="a.25" speed="10.664220" pos="184.460592" lane="out_0"/>
        <vehicle id="a.26" speed="10.356794" pos="163.833130" lane="out_0"/>
        <vehicle id="a.27" speed="10.893569" pos="144.412938" lane="out_0"/>
        <vehicle id="a.28" speed="12.008949" pos="124.102180" lane="out_0"/>
        <vehicle id="a.29" speed="10.322927" pos="102.280932" lane="out_0"/>
        <vehicle id="a.30" speed="9.557815" pos="81.102955" lane="out_0"/>
        <vehicle id="a.31" speed="10.295423" pos="24.982941" lane="out_0"/>
        <vehicle id="a.32" speed="6.816414" pos="9.282090" lane=":J_0_0"/>
        <vehicle id="a.33" speed="7.433070" pos="292.037751" lane="in_0"/>
        <vehicle id="a.34" speed="11.316963" pos="239.797657" lane="in_0"/>
        <vehicle id="a.35" speed="11.384010" pos="219.311520" lane="in_0"/>
        <vehicle id="a.36" speed="10.526617" pos="196.838423" lane="in_0"/>
        <vehicle id="a.37" speed="12.673944" pos="152.211636" lane="in_0"/>
        <vehicle id="a.38" speed="13.580170" pos="123.231376" lane="in_0"/>
        <vehicle id="a.39" speed="13.718902" pos="91.892133" lane="in_0"/>
        <vehicle id="a.40" speed="11.464531" pos="44.709924" lane="in_0"/>
        <vehicle id="a.41" speed="6.575125" pos="18.856105" lane="in_0"/>
        <vehicle id="a.42" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="a.25" speed="10.924438" pos="195.385030" lane="out_0"/>
        <vehicle id="a.26" speed="10.385710" pos="174.218841" lane="out_0"/>
        <vehicle id="a.27" speed="9.746902" pos="154.159840" lane="out_0"/>
        <vehicle id="a.28" speed="11.429734" pos="135.531913" lane="out_0"/>
        <vehicle id="a.29" speed="11.497567" pos="113.778498" lane="out_0"/>
        <vehicle id="a.30" speed="10.264721" pos="91.367677" lane="out_0"/>
        <vehicle id="a.31" speed="12.377259" pos="37.360200" lane="out_0"/>
        <vehicle id="a.32" speed="5.758877" pos="2.540968" lane="out_0"/>
        <vehicle id="a.33" speed="6.743027" pos="298.780779" lane="in_0"/>
        <vehicle id="a.34" speed="11.213274" pos="251.010931" lane="in_0"/>
        <vehicle id="a.35" speed="11.074386" pos="230.385906" lane="in_0"/>
        <vehicle id="a.36" speed="12.567767" pos="209.406190" lane="in_0"/>
        <vehicle id="a.37" speed="11.774962" pos="163.986597" lane="in_0"/>
        <vehicle id="a.38" speed="14.014853" pos="137.246228" lane="in_0"/>
        <vehicle id="a.39" speed="13.802239" pos="105.694372" lane="in_0"/>
        <vehicle id="a.40" speed="12.438001" pos="57.147925" lane="in_0"/>
        <vehicle id="a.41" speed="8.982642" pos="27.838747" lane="in_0"/>
        <vehicle id="a.42" speed="2.390487" pos="7.490487" lane="in_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="a.25" speed="11.250898" pos="206.635928" lane="out_0"/>
        <vehicle id="a.26" speed="11.073926" pos="185.292767" lane="out_0"/>
        <vehicle id="a.27" speed="10.882452" pos="165.042292" lane="out_0"/>
        <vehicle id="a.28" speed="10.098621" pos="145.630534" lane="out_0"/>
        <vehicle id="a.29" speed="11.223671" pos="125.002170" lane="out_0"/>
        <vehicle id="a.30" speed="11.445467" pos="102.813144" lane="out_0"/>
        <vehicle id="a.31" speed="12.639906" pos="50.000107" lane="out_0"/>
        <vehicle id="a.32" speed="7.974895" pos="10.515862" lane="out_0"/>
        <vehicle id="a.33" speed="7.174903" pos="5.955681" lane=":J_0_0"/>
        <vehicle id="a.34" speed="10.474353" pos="261.485283" lane="in_0"/>
        <vehicle id="a.35" speed="11.351046" pos="241.736951" lane="in_0"/>
        <vehicle id="a.36" speed="11.304800" pos="220.710990" lane="in_0"/>
        <vehicle id="a.37" speed="12.552244" pos="176.538842" lane="in_0"/>
        <vehicle id="a.38" speed="13.744126" pos="150.990354" lane="in_0"/>
        <vehicle id="a.39" speed="13.640426" pos="119.334797" lane="in_0"/>
        <vehicle id="a.40" speed="12.243100" pos="69.391025" lane="in_0"/>
        <vehicle id="a.41" speed="11.442096" pos="39.280843" lane="in_0"/>
        <vehicle id="a.42" speed="4.149219" pos="11.639706" lane="in_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="a.25" speed="10.648505" pos="217.284433" lane="out_0"/>
        <vehicle id="a.26" speed="11.602453" pos="196.895219" lane="out_0"/>
        <vehicle id="a.27" speed="10.443622" pos="175.485914" lane="out_0"/>
        <vehicle id="a.28" speed="11.177363" pos="156.807897" lane="out_0"/>
        <vehicle id="a.29" speed="11.049312" pos="136.051482" lane="out_0"/>
        <vehicle id="a.30" speed="11.690288" pos="114.503432" lane="out_0"/>
        <vehicle id="a.31" speed="11.538283" pos="61.538389" lane="out_0"/>
        <vehicle id="a.32" speed="9.823519" pos="20.339381" lane="out_0"/>
        <vehicle id="a.33" speed="6.696592" pos="0.152273" lane="out_0"/>
        <vehicle id="a.34" speed="11.455002" pos="272.940285" lane="in_0"/>
        <vehicle id="a.35" speed="9.865390" pos="251.602342" lane="in_0"/>
        <vehicle id="a.36" speed="12.055408" pos="232.766398" lane="in_0"/>
        <vehicle id="a.37" speed="11.537615" pos="188.076456" lane="in_0"/>
        <vehicle id="a.38" speed="13.182392" pos="164.172746" lane="in_0"/>
        <vehicle id="a.39" speed="13.592999" pos="132.927796" lane="in_0"/>
        <vehicle id="a.40" speed="12.111964" pos="81.502989" lane="in_0"/>
        <vehicle id="a.41" speed="13.292029" pos="52.572872" lane="in_0"/>
        <vehicle id="a.42" speed="6.606456" pos="18.246162" lane="in_0"/>
        <vehicle id="a.43" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="a.26" speed="10.424580" pos="207.319799" lane="out_0"/>
        <vehicle id="a.27" speed="11.626783" pos="187.112697" lane="out_0"/>
        <vehicle id="a.28" speed="10.581842" pos="167.389739" lane="out_0"/>
        <vehicle id="a.29" speed="10.570189" pos="146.621671" lane="out_0"/>
        <vehicle id="a.30" speed="11.183188" pos="125.686620" lane="out_0"/>
        <vehicle id="a.31" speed="12.453141" pos="73.991531" lane="out_0"/>
        <vehicle id="a.32" speed="11.453867" pos="31.793248" lane="out_0"/>
        <vehicle id="a.33" speed="8.051236" pos="8.203509" lane="out_0"/>
        <vehicle id="a.34" speed="11.449730" pos="284.390015" lane="in_0"/>
        <vehicle id="a.35" speed="11.921370" pos="263.523712" lane="in_0"/>
        <vehicle id="a.36" speed="9.075116" pos="241.841514" lane="in_0"/>
        <vehicle id="a.37" speed="12.371531" pos="200.447988" lane="in_0"/>
        <vehicle id="a.38" speed="11.870442" pos="176.043188" lane="in_0"/>
        <vehicle id="a.39" speed="12.923353" pos="145.851150" lane="in_0"/>
        <vehicle id="a.40" speed="12.295750" pos="93.798739" lane="in_0"/>
        <vehicle id="a.41" speed="14.395299" pos="66.968171" lane="in_0"/>
        <vehicle id="a.42" speed="8.325671" pos="26.571833" lane="in_0"/>
        <vehicle id="a.43" speed="1.932035" pos="7.032035" lane="in_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="a.26" speed="11.891853" pos="219.211652" lane="out_0"/>
        <vehicle id="a.27" speed="10.755381" pos="197.868078" lane="out_0"/>
        <vehicle id="a.28" speed="11.251726" pos="178.641465" lane="out_0"/>
        <vehicle id="a.29" speed="10.399827" pos="157.021499" lane="out_0"/>
        <vehicle id="a.30" speed="10.595773" pos="136.282393" lane="out_0"/>
        <vehicle id="a.31" speed="12.290979" pos="86.282510" lane="out_0"/>
        <vehicle id="a.32" speed="10.967993" pos="42.761241" lane="out_0"/>
        <vehicle id="a.33" speed="10.635886" pos="18.839396" lane="out_0"/>
        <vehicle id="a.34" speed="10.160441" pos="294.550456" lane="in_0"/>
        <vehicle id="a.35" speed="11.614447" pos="275.138159" lane="in_0"/>
        <vehicle id="a.36" speed="10.768675" pos="252.610189" lane="in_0"/>
        <vehicle id="a.37" speed="12.534302" pos="212.982290" lane="in_0"/>
        <vehicle id="a.38" speed="13.063335" pos="189.106523" lane="in_0"/>
        <vehicle id="a.39" speed="13.078099" pos="158.929248" lane="in_0"/>
        <vehicle id="a.40" speed="11.969731" pos="105.768469" lane="in_0"/>
        <vehicle id="a.41" speed="14.191724" pos="81.159895" lane="in_0"/>
        <vehicle id="a.42" speed="10.362275" pos="36.934108" lane="in_0"/>
        <vehicle id="a.43" speed="4.383753" pos="11.415789" lane="in_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="a.27" speed="11.352377" pos="209.220455" lane="out_0"/>
        <vehicle id="a.28" speed="10.152231" pos="188.793696" lane="out_0"/>
        <vehicle id="a.29" speed="12.146932" pos="169.168431" lane="out_0"/>
        <vehicle id="a.30" speed="10.648596" pos="146.930989" lane="out_0"/>
        <vehicle id="a.31" speed="12.466675" pos="98.749186" lane="out_0"/>
        <vehicle id="a.32" speed="11.068838" pos="53.830079" lane="out_0"/>
        <vehicle id="a.33" speed="12.401919" pos="31.241315" lane="out_0"/>
        <vehicle id="a.34" speed="5.873265" pos="0.423721" lane=":J_0_0"/>
        <vehicle id="a.35" speed="10.095633" pos="285.233792" lane="in_0"/>
        <vehicle id="a.36" speed="11.843668" pos="264.453857" lane="in_0"/>
        <vehicle id="a.37" speed="11.825722" pos="224.808012" lane="in_0"/>
        <vehicle id="a.38" speed="12.735682" pos="201.842205" lane="in_0"/>
        <vehicle id="a.39" speed="13.045772" pos="171.975021" lane="in_0"/>
        <vehicle id="a.40" speed="11.761561" pos="117.530030" lane="in_0"/>
        <vehicle id="a.41" speed="13.322226" pos="94.482121" lane="in_0"/>
        <vehicle id="a.42" speed="12.722128" pos="49.656237" lane="in_0"/>
        <vehicle id="a.43" speed="5.926293" pos="17.342081" lane="in_0"/>
        <vehicle id="a.44" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="a.28" speed="11.616053" pos="200.409750" lane="out_0"/>
        <vehicle id="a.29" speed="10.102918" pos="179.271349" lane="out_0"/>
        <vehicle id="a.30" speed="12.333301" pos="159.264290" lane="out_0"/>
        <vehicle id="a.31" speed="12.447199" pos="111.196385" lane="out_0"/>
        <vehicle id="a.32" speed="10.805496" pos="64.635575" lane="out_0"/>
        <vehicle id="a.33" speed="11.942755" pos="43.184069" lane="out_0"/>
        <vehicle id="a.34" speed="5.734800" pos="6.158521" lane=":J_0_0"/>
        <vehicle id="a.35" speed="5.685603" pos="290.919395" lane="in_0"/>
        <vehicle id="a.36" speed="10.922229" pos="275.376086" lane="in_0"/>
        <vehicle id="a.37" speed="12.416963" pos="237.224974" lane="in_0"/>
        <vehicle id="a.38" speed="12.220749" pos="214.062954" lane="in_0"/>
        <vehicle id="a.39" speed="13.856076" pos="185.831097" lane="in_0"/>
        <vehicle id="a.40" speed="12.335422" pos="129.865452" lane="in_0"/>
        <vehicle id="a.41" speed="12.654881" pos="107.137002" lane="in_0"/>
        <vehicle id="a.42" speed="14.012238" pos="63.668474" lane="in_0"/>
        <vehicle id="a.43" speed="7.870809" pos="25.212890" lane="in_0"/>
        <vehicle id="a.44" speed="1.749683" pos="6.849683" lane="in_0"/>
        <vehicle id="b.9" speed="2.472442" pos="7.572442" lane="out_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="a.28" speed="12.955646" pos="213.365395" lane="out_0"/>
        <vehicle id="a.29" speed="11.255013" pos="190.526362" lane="out_0"/>
        <vehicle id="a.30" speed="9.922141" pos="169.186431" lane="out_0"/>
        <vehicle id="a.31" speed="12.355899" pos="123.552284" lane="out_0"/>
        <vehicle id="a.32" speed="11.711544" pos="76.347120" lane="out_0"/>
        <vehicle id="a.33" speed="11.393623" pos="54.577692" lane="out_0"/>
        <vehicle id="a.34" speed="5.234779" pos="11.393300" lane=":J_0_0"/>
        <vehicle id="a.35" speed="5.819968" pos="296.739363" lane="in_0"/>
        <vehicle id="a.36" speed="6.580692" pos="281.956778" lane="in_0"/>
        <vehicle id="a.37" speed="11.838472" pos="249.063446" lane="in_0"/>
        <vehicle id="a.38" speed="12.252861" pos="226.315815" lane="in_0"/>
        <vehicle id="a.39" speed="13.298657" pos="199.129754" lane="in_0"/>
        <vehicle id="a.40" speed="11.961624" pos="141.827076" lane="in_0"/>
        <vehicle id="a.41" speed="13.240251" pos="120.377253" lane="in_0"/>
        <vehicle id="a.42" speed="14.803435" pos="78.471909" lane="in_0"/>
        <vehicle id="a.43" speed="10.007419" pos="35.220310" lane="in_0"/>
        <vehicle id="a.44" speed="3.095222" pos="9.944905" lane="in_0"/>
        <vehicle id="b.9" speed="4.975147" pos="12.547588" lane="out_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="a.29" speed="12.525126" pos="203.051489" lane="out_0"/>
        <vehicle id="a.30" speed="11.467564" pos="180.653995" lane="out_0"/>
        <vehicle id="a.31" speed="11.857216" pos="135.409501" lane="out_0"/>
        <vehicle id="a.32" speed="10.939442" pos="87.286562" lane="out_0"/>
        <vehicle id="a.33" speed="12.527273" pos="67.104964" lane="out_0"/>
        <vehicle id="a.34" speed="4.978568" pos="3.871869" lane="out_0"/>
        <vehicle id="a.35" speed="5.280771" pos="2.020133" lane=":J_0_0"/>
        <vehicle id="a.36" speed="5.532634" pos="287.489412" lane="in_0"/>
        <vehicle id="a.37" speed="12.107772" pos="261.171218" lane="in_0"/>
        <vehicle id="a.38" speed="12.276260" pos="238.592075" lane="in_0"/>
        <vehicle id="a.39" speed="12.990621" pos="212.120375" lane="in_0"/>
        <vehicle id="a.40" speed="12.264111" pos="154.091187" lane="in_0"/>
        <vehicle id="a.41" speed="11.759838" pos="132.137091" lane="in_0"/>
        <vehicle id="a.42" speed="15.254502" pos="93.726411" lane="in_0"/>
        <vehicle id="a.43" speed="11.403282" pos="46.623592" lane="in_0"/>
        <vehicle id="a.44" speed="4.606706" pos="14.551611" lane="in_0"/>
        <vehicle id="a.45" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="7.441428" pos="19.989017" lane="out_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="a.29" speed="13.734416" pos="216.785904" lane="out_0"/>
        <vehicle id="a.30" speed="12.086521" pos="192.740516" lane="out_0"/>
        <vehicle id="a.31" speed="12.587160" pos="147.996661" lane="out_0"/>
        <vehicle id="a.32" speed="11.575428" pos="98.861990" lane="out_0"/>
        <vehicle id="a.33" speed="10.417546" pos="77.522511" lane="out_0"/>
        <vehicle id="a.34" speed="7.278694" pos="11.150562" lane="out_0"/>
        <vehicle id="a.35" speed="5.830085" pos="7.850218" lane=":J_0_0"/>
        <vehicle id="a.36" speed="5.795139" pos="293.284551" lane="in_0"/>
        <vehicle id="a.37" speed="10.922275" pos="272.093494" lane="in_0"/>
        <vehicle id="a.38" speed="12.095104" pos="250.687179" lane="in_0"/>
        <vehicle id="a.39" speed="13.435249" pos="225.555624" lane="in_0"/>
        <vehicle id="a.40" speed="12.429996" pos="166.521183" lane="in_0"/>
        <vehicle id="a.41" speed="11.697973" pos="143.835064" lane="in_0"/>
        <vehicle id="a.42" speed="14.399536" pos="108.125947" lane="in_0"/>
        <vehicle id="a.43" speed="12.799282" pos="59.422874" lane="in_0"/>
        <vehicle id="a.44" speed="6.385411" pos="20.937022" lane="in_0"/>
        <vehicle id="a.45" speed="1.693449" pos="6.793449" lane="in_0"/>
        <vehicle id="b.9" speed="8.742914" pos="28.731931" lane="out_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="a.30" speed="13.640996" pos="206.381511" lane="out_0"/>
        <vehicle id="a.31" speed="11.459779" pos="159.456439" lane="out_0"/>
        <vehicle id="a.32" speed="11.897671" pos="110.759660" lane="out_0"/>
        <vehicle id="a.33" speed="11.834041" pos="89.356552" lane="out_0"/>
        <vehicle id="a.34" speed="9.223240" pos="20.373802" lane="out_0"/>
        <vehicle id="a.35" speed="7.771774" pos="3.121992" lane="out_0"/>
        <vehicle id="a.36" speed="5.580062" pos="298.864613" lane="in_0"/>
        <vehicle id="a.37" speed="9.046826" pos="281.140320" lane="in_0"/>
        <vehicle id="a.38" speed="10.825312" pos="261.512491" lane="in_0"/>
        <vehicle id="a.39" speed="12.644635" pos="238.200259" lane="in_0"/>
        <vehicle id="a.40" speed="11.963206" pos="178.484389" lane="in_0"/>
        <vehicle id="a.41" speed="13.104685" pos="156.939749" lane="in_0"/>
        <vehicle id="a.42" speed="14.405547" pos="122.531494" lane="in_0"/>
        <vehicle id="a.43" speed="14.095455" pos="73.518330" lane="in_0"/>
        <vehicle id="a.44" speed="8.615823" pos="29.552845" lane="in_0"/>
        <vehicle id="a.45" speed="3.865037" pos="10.658487" lane="in_0"/>
        <vehicle id="b.9" speed="10.987459" pos="39.719390" lane="out_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="a.31" speed="11.937395" pos="171.393834" lane="out_0"/>
        <vehicle id="a.32" speed="10.929345" pos="121.689006" lane="out_0"/>
        <vehicle id="a.33" speed="12.262747" pos="101.619299" lane="out_0"/>
        <vehicle id="a.34" speed="10.217067" pos="30.590869" lane="out_0"/>
        <vehicle id="a.35" speed="8.751107" pos="11.873100" lane="out_0"/>
        <vehicle id="a.36" speed="7.299388" pos="6.164001" lane=":J_0_0"/>
        <vehicle id="a.37" speed="7.110537" pos="288.250857" lane="in_0"/>
        <vehicle id="a.38" speed="8.917517" pos="270.430009" lane="in_0"/>
        <vehicle id="a.39" speed="12.174330" pos="250.374589" lane="in_0"/>
        <vehicle id="a.40" speed="11.709803" pos="190.194192" lane="in_0"/>
        <vehicle id="a.41" speed="11.688919" pos="168.628667" lane="in_0"/>
        <vehicle id="a.42" speed="15.173224" pos="137.704718" lane="in_0"/>
        <vehicle id="a.43" speed="14.683543" pos="88.201872" lane="in_0"/>
        <vehicle id="a.44" speed="11.084107" pos="40.636952" lane="in_0"/>
        <vehicle id="a.45" speed="6.451343" pos="17.109830" lane="in_0"/>
        <vehicle id="a.46" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="11.594604" pos="51.313994" lane="out_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="a.31" speed="12.211462" pos="183.605296" lane="out_0"/>
        <vehicle id="a.32" speed="11.897317" pos="133.586323" lane="out_0"/>
        <vehicle id="a.33" speed="10.280611" pos="111.899910" lane="out_0"/>
        <vehicle id="a.34" speed="10.877737" pos="41.468606" lane="out_0"/>
        <vehicle id="a.35" speed="9.311782" pos="21.184882" lane="out_0"/>
        <vehicle id="a.36" speed="6.689649" pos="0.353650" lane="out_0"/>
        <vehicle id="a.37" speed="8.248551" pos="296.499408" lane="in_0"/>
        <vehicle id="a.38" speed="8.598996" pos="279.029004" lane="in_0"/>
        <vehicle id="a.39" speed="9.037306" pos="259.411896" lane="in_0"/>
        <vehicle id="a.40" speed="11.849110" pos="202.043302" lane="in_0"/>
        <vehicle id="a.41" speed="11.795868" pos="180.424535" lane="in_0"/>
        <vehicle id="a.42" speed="14.758705" pos="152.463423" lane="in_0"/>
        <vehicle id="a.43" speed="14.058514" pos="102.260387" lane="in_0"/>
        <vehicle id="a.44" speed="11.478576" pos="52.115527" lane="in_0"/>
        <vehicle id="a.45" speed="8.232966" pos="25.342796" lane="in_0"/>
        <vehicle id="a.46" speed="2.574299" pos="7.674299" lane="in_0"/>
        <vehicle id="b.9" speed="11.769293" pos="63.083288" lane="out_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="a.31" speed="12.398420" pos="196.003716" lane="out_0"/>
        <vehicle id="a.32" speed="11.128580" pos="144.714903" lane="out_0"/>
        <vehicle id="a.33" speed="12.350490" pos="124.250400" lane="out_0"/>
        <vehicle id="a.34" speed="11.262386" pos="52.730993" lane="out_0"/>
        <vehicle id="a.35" speed="10.529297" pos="31.714179" lane="out_0"/>
        <vehicle id="a.36" speed="8.206133" pos="8.559783" lane="out_0"/>
        <vehicle id="a.37" speed="7.182462" pos="3.681871" lane=":J_0_0"/>
        <vehicle id="a.38" speed="8.782103" pos="287.811107" lane="in_0"/>
        <vehicle id="a.39" speed="8.841635" pos="268.253531" lane="in_0"/>
        <vehicle id="a.40" speed="12.051596" pos="214.094898" lane="in_0"/>
        <vehicle id="a.41" speed="11.956839" pos="192.381374" lane="in_0"/>
        <vehicle id="a.42" speed="13.606335" pos="166.069759" lane="in_0"/>
        <vehicle id="a.43" speed="14.732599" pos="116.992986" lane="in_0"/>
        <vehicle id="a.44" speed="11.576661" pos="63.692189" lane="in_0"/>
        <vehicle id="a.45" speed="10.145761" pos="35.488558" lane="in_0"/>
        <vehicle id="a.46" speed="3.916666" pos="11.590965" lane="in_0"/>
        <vehicle id="b.9" speed="11.359547" pos="74.442835" lane="out_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="a.31" speed="12.566326" pos="208.570042" lane="out_0"/>
        <vehicle id="a.32" speed="11.105963" pos="155.820865" lane="out_0"/>
        <vehicle id="a.33" speed="11.322568" pos="135.572969" lane="out_0"/>
        <vehicle id="a.34" speed="11.071837" pos="63.802830" lane="out_0"/>
        <vehicle id="a.35" speed="10.782738" pos="42.496916" lane="out_0"/>
        <vehicle id="a.36" speed="9.571599" pos="18.131383" lane="out_0"/>
        <vehicle id="a.37" speed="6.166338" pos="9.848208" lane=":J_0_0"/>
        <vehicle id="a.38" speed="7.629144" pos="295.440251" lane="in_0"/>
        <vehicle id="a.39" speed="9.348095" pos="277.601627" lane="in_0"/>
        <vehicle id="a.40" speed="11.649247" pos="225.744145" lane="in_0"/>
        <vehicle id="a.41" speed="11.963308" pos="204.344682" lane="in_0"/>
        <vehicle id="a.42" speed="13.516524" pos="179.586283" lane="in_0"/>
        <vehicle id="a.43" speed="14.550408" pos="131.543394" lane="in_0"/>
        <vehicle id="a.44" speed="11.686706" pos="75.378895" lane="in_0"/>
        <vehicle id="a.45" speed="11.584989" pos="47.073547" lane="in_0"/>
        <vehicle id="a.46" speed="6.331692" pos="17.922658" lane="in_0"/>
        <vehicle id="a.47" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="10.724042" pos="85.166877" lane="out_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="a.32" speed="11.875995" pos="167.696860" lane="out_0"/>
        <vehicle id="a.33" speed="10.406140" pos="145.979109" lane="out_0"/>
        <vehicle id="a.34" speed="10.457804" pos="74.260634" lane="out_0"/>
        <vehicle id="a.35" speed="11.025389" pos="53.522305" lane="out_0"/>
        <vehicle id="a.36" speed="11.321538" pos="29.452920" lane="out_0"/>
        <vehicle id="a.37" speed="6.135878" pos="3.484087" lane="out_0"/>
        <vehicle id="a.38" speed="5.465155" pos="0.905406" lane=":J_0_0"/>
        <vehicle id="a.39" speed="7.850707" pos="285.452334" lane="in_0"/>
        <vehicle id="a.40" speed="12.415331" pos="238.159476" lane="in_0"/>
        <vehicle id="a.41" speed="12.325000" pos="216.669682" lane="in_0"/>
        <vehicle id="a.42" speed="12.797012" pos="192.383295" lane="in_0"/>
        <vehicle id="a.43" speed="14.015132" pos="145.558526" lane="in_0"/>
        <vehicle id="a.44" speed="12.083062" pos="87.461957" lane="in_0"/>
        <vehicle id="a.45" speed="13.290395" pos="60.363941" lane="in_0"/>
        <vehicle id="a.46" speed="8.572278" pos="26.494935" lane="in_0"/>
        <vehicle id="a.47" speed="1.342393" pos="6.442393" lane="in_0"/>
        <vehicle id="b.9" speed="11.179113" pos="96.345991" lane="out_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="a.32" speed="11.005742" pos="178.702603" lane="out_0"/>
        <vehicle id="a.33" speed="12.237952" pos="158.217061" lane="out_0"/>
        <vehicle id="a.34" speed="11.316760" pos="85.577394" lane="out_0"/>
        <vehicle id="a.35" speed="10.606705" pos="64.129010" lane="out_0"/>
        <vehicle id="a.36" speed="12.079414" pos="41.532335" lane="out_0"/>
        <vehicle id="a.37" speed="7.592199" pos="11.076286" lane="out_0"/>
        <vehicle id="a.38" speed="6.124505" pos="7.029911" lane=":J_0_0"/>
        <vehicle id="a.39" speed="6.246464" pos="291.698797" lane="in_0"/>
        <vehicle id="a.40" speed="12.150963" pos="250.310439" lane="in_0"/>
        <vehicle id="a.41" speed="12.777357" pos="229.447039" lane="in_0"/>
        <vehicle id="a.42" speed="12.890041" pos="205.273335" lane="in_0"/>
        <vehicle id="a.43" speed="14.414729" pos="159.973255" lane="in_0"/>
        <vehicle id="a.44" speed="11.803326" pos="99.265282" lane="in_0"/>
        <vehicle id="a.45" speed="14.116487" pos="74.480429" lane="in_0"/>
        <vehicle id="a.46" speed="10.789843" pos="37.284778" lane="in_0"/>
        <vehicle id="a.47" speed="3.062996" pos="9.505389" lane="in_0"/>
        <vehicle id="b.9" speed="11.388657" pos="107.734648" lane="out_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="a.32" speed="11.251458" pos="189.954061" lane="out_0"/>
        <vehicle id="a.33" speed="10.754072" pos="168.971134" lane="out_0"/>
        <vehicle id="a.34" speed="10.231795" pos="95.809189" lane="out_0"/>
        <vehicle id="a.35" speed="11.058965" pos="75.187974" lane="out_0"/>
        <vehicle id="a.36" speed="11.380469" pos="52.912804" lane="out_0"/>
        <vehicle id="a.37" speed="9.701905" pos="20.778191" lane="out_0"/>
        <vehicle id="a.38" speed="7.267870" pos="1.797781" lane="out_0"/>
        <vehicle id="a.39" speed="5.931336" pos="297.630134" lane="in_0"/>
        <vehicle id="a.40" speed="12.463513" pos="262.773952" lane="in_0"/>
        <vehicle id="a.41" speed="11.855834" pos="241.302873" lane="in_0"/>
        <vehicle id="a.42" speed="13.906777" pos="219.180112" lane="in_0"/>
        <vehicle id="a.43" speed="14.825293" pos="174.798548" lane="in_0"/>
        <vehicle id="a.44" speed="11.957580" pos="111.222863" lane="in_0"/>
        <vehicle id="a.45" speed="12.871235" pos="87.351664" lane="in_0"/>
        <vehicle id="a.46" speed="13.263040" pos="50.547818" lane="in_0"/>
        <vehicle id="a.47" speed="4.912641" pos="14.418030" lane="in_0"/>
        <vehicle id="a.48" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="10.940383" pos="118.675031" lane="out_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="a.32" speed="11.079444" pos="201.033505" lane="out_0"/>
        <vehicle id="a.33" speed="11.325894" pos="180.297028" lane="out_0"/>
        <vehicle id="a.34" speed="10.540701" pos="106.349890" lane="out_0"/>
        <vehicle id="a.35" speed="10.359019" pos="85.546993" lane="out_0"/>
        <vehicle id="a.36" speed="12.153306" pos="65.066110" lane="out_0"/>
        <vehicle id="a.37" speed="11.535433" pos="32.313624" lane="out_0"/>
        <vehicle id="a.38" speed="9.100652" pos="10.898434" lane="out_0"/>
        <vehicle id="a.39" speed="7.330332" pos="4.960466" lane=":J_0_0"/>
        <vehicle id="a.40" speed="11.902181" pos="274.676133" lane="in_0"/>
        <vehicle id="a.41" speed="12.480846" pos="253.783719" lane="in_0"/>
        <vehicle id="a.42" speed="12.484878" pos="231.664990" lane="in_0"/>
        <vehicle id="a.43" speed="14.786145" pos="189.584692" lane="in_0"/>
        <vehicle id="a.44" speed="12.022427" pos="123.245289" lane="in_0"/>
        <vehicle id="a.45" speed="13.151635" pos="100.503299" lane="in_0"/>
        <vehicle id="a.46" speed="13.093234" pos="63.641052" lane="in_0"/>
        <vehicle id="a.47" speed="7.453139" pos="21.871169" lane="in_0"/>
        <vehicle id="a.48" speed="1.629534" pos="6.729534" lane="in_0"/>
        <vehicle id="b.9" speed="10.773755" pos="129.448785" lane="out_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="a.32" speed="11.123181" pos="212.156686" lane="out_0"/>
        <vehicle id="a.33" speed="11.761580" pos="192.058607" lane="out_0"/>
        <vehicle id="a.34" speed="11.273061" pos="117.622951" lane="out_0"/>
        <vehicle id="a.35" speed="10.447816" pos="95.994810" lane="out_0"/>
        <vehicle id="a.36" speed="11.086863" pos="76.152972" lane="out_0"/>
        <vehicle id="a.37" speed="11.705256" pos="44.018881" lane="out_0"/>
        <vehicle id="a.38" speed="10.804451" pos="21.702885" lane="out_0"/>
        <vehicle id="a.39" speed="7.688559" pos="0.149024" lane="out_0"/>
        <vehicle id="a.40" speed="11.437706" pos="286.113840" lane="in_0"/>
        <vehicle id="a.41" speed="11.585195" pos="265.368914" lane="in_0"/>
        <vehicle id="a.42" speed="12.480162" pos="244.145152" lane="in_0"/>
        <vehicle id="a.43" speed="14.558507" pos="204.143200" lane="in_0"/>
        <vehicle id="a.44" speed="11.844156" pos="135.089446" lane="in_0"/>
        <vehicle id="a.45" speed="12.170250" pos="112.673550" lane="in_0"/>
        <vehicle id="a.46" speed="12.607392" pos="76.248444" lane="in_0"/>
        <vehicle id="a.47" speed="9.993476" pos="31.864645" lane="in_0"/>
        <vehicle id="a.48" speed="3.598542" pos="10.328076" lane="in_0"/>
        <vehicle id="b.9" speed="10.707200" pos="140.155985" lane="out_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="a.33" speed="11.152956" pos="203.211564" lane="out_0"/>
        <vehicle id="a.34" speed="10.757367" pos="128.380318" lane="out_0"/>
        <vehicle id="a.35" speed="11.064520" pos="107.059329" lane="out_0"/>
        <vehicle id="a.36" speed="10.387196" pos="86.540168" lane="out_0"/>
        <vehicle id="a.37" speed="11.556713" pos="55.575594" lane="out_0"/>
        <vehicle id="a.38" speed="11.740217" pos="33.443102" lane="out_0"/>
        <vehicle id="a.39" speed="9.771706" pos="9.920731" lane="out_0"/>
        <vehicle id="a.40" speed="11.309401" pos="297.423241" lane="in_0"/>
        <vehicle id="a.41" speed="10.934297" pos="276.303211" lane="in_0"/>
        <vehicle id="a.42" speed="11.612283" pos="255.757435" lane="in_0"/>
        <vehicle id="a.43" speed="14.741319" pos="218.884519" lane="in_0"/>
        <vehicle id="a.44" speed="11.029941" pos="146.119387" lane="in_0"/>
        <vehicle id="a.45" speed="12.320414" pos="124.993964" lane="in_0"/>
        <vehicle id="a.46" speed="12.509104" pos="88.757548" lane="in_0"/>
        <vehicle id="a.47" speed="12.157430" pos="44.022075" lane="in_0"/>
        <vehicle id="a.48" speed="5.384709" pos="15.712785" lane="in_0"/>
        <vehicle id="a.49" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="10.623041" pos="150.779026" lane="out_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="a.33" speed="11.926097" pos="215.137661" lane="out_0"/>
        <vehicle id="a.34" speed="11.034503" pos="139.414821" lane="out_0"/>
        <vehicle id="a.35" speed="11.696948" pos="118.756277" lane="out_0"/>
        <vehicle id="a.36" speed="10.767198" pos="97.307367" lane="out_0"/>
        <vehicle id="a.37" speed="11.709365" pos="67.284958" lane="out_0"/>
        <vehicle id="a.38" speed="11.612005" pos="45.055107" lane="out_0"/>
        <vehicle id="a.39" speed="11.169762" pos="21.090493" lane="out_0"/>
        <vehicle id="a.40" speed="6.809401" pos="4.232642" lane=":J_0_0"/>
        <vehicle id="a.41" speed="11.563341" pos="287.866552" lane="in_0"/>
        <vehicle id="a.42" speed="11.212718" pos="266.970153" lane="in_0"/>
        <vehicle id="a.43" speed="13.604468" pos="232.488987" lane="in_0"/>
        <vehicle id="a.44" speed="10.866106" pos="156.985493" lane="in_0"/>
        <vehicle id="a.45" speed="11.736524" pos="136.730488" lane="in_0"/>
        <vehicle id="a.46" speed="12.974497" pos="101.732045" lane="in_0"/>
        <vehicle id="a.47" speed="11.855180" pos="55.877255" lane="in_0"/>
        <vehicle id="a.48" speed="6.973818" pos="22.686602" lane="in_0"/>
        <vehicle id="a.49" speed="1.770990" pos="6.870990" lane="in_0"/>
        <vehicle id="b.9" speed="10.563128" pos="161.342154" lane="out_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="a.34" speed="11.356704" pos="150.771525" lane="out_0"/>
        <vehicle id="a.35" speed="11.627301" pos="130.383578" lane="out_0"/>
        <vehicle id="a.36" speed="11.755202" pos="109.062569" lane="out_0"/>
        <vehicle id="a.37" speed="12.388105" pos="79.673064" lane="out_0"/>
        <vehicle id="a.38" speed="12.409277" pos="57.464384" lane="out_0"/>
        <vehicle id="a.39" speed="11.970742" pos="33.061235" lane="out_0"/>
        <vehicle id="a.40" speed="6.864802" pos="11.097444" lane=":J_0_0"/>
        <vehicle id="a.41" speed="7.063341" pos="294.929892" lane="in_0"/>
        <vehicle id="a.42" speed="11.247955" pos="278.218108" lane="in_0"/>
        <vehicle id="a.43" speed="14.413809" pos="246.902796" lane="in_0"/>
        <vehicle id="a.44" speed="11.543746" pos="168.529240" lane="in_0"/>
        <vehicle id="a.45" speed="10.871727" pos="147.602215" lane="in_0"/>
        <vehicle id="a.46" speed="12.838758" pos="114.570803" lane="in_0"/>
        <vehicle id="a.47" speed="12.138608" pos="68.015863" lane="in_0"/>
        <vehicle id="a.48" speed="8.764276" pos="31.450879" lane="in_0"/>
        <vehicle id="a.49" speed="3.145549" pos="10.016539" lane="in_0"/>
        <vehicle id="b.9" speed="11.301657" pos="172.643811" lane="out_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="a.34" speed="10.965534" pos="161.737059" lane="out_0"/>
        <vehicle id="a.35" speed="11.137667" pos="141.521245" lane="out_0"/>
        <vehicle id="a.36" speed="11.417628" pos="120.480197" lane="out_0"/>
        <vehicle id="a.37" speed="11.710995" pos="91.384059" lane="out_0"/>
        <vehicle id="a.38" speed="12.593985" pos="70.058369" lane="out_0"/>
        <vehicle id="a.39" speed="13.240291" pos="46.301526" lane="out_0"/>
        <vehicle id="a.40" speed="7.240044" pos="5.837488" lane="out_0"/>
        <vehicle id="a.41" speed="7.271224" pos="2.201117" lane=":J_0_0"/>
        <vehicle id="a.42" speed="6.955886" pos="285.173994" lane="in_0"/>
        <vehicle id="a.43" speed="13.968122" pos="260.870919" lane="in_0"/>
        <vehicle id="a.44" speed="12.028608" pos="180.557848" lane="in_0"/>
        <vehicle id="a.45" speed="12.045601" pos="159.647816" lane="in_0"/>
        <vehicle id="a.46" speed="13.084606" pos="127.655409" lane="in_0"/>
        <vehicle id="a.47" speed="12.379394" pos="80.395256" lane="in_0"/>
        <vehicle id="a.48" speed="10.421794" pos="41.872672" lane="in_0"/>
        <vehicle id="a.49" speed="5.617914" pos="15.634454" lane="in_0"/>
        <vehicle id="a.50" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="11.613279" pos="184.257090" lane="out_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="a.34" speed="10.498776" pos="172.235835" lane="out_0"/>
        <vehicle id="a.35" speed="10.908122" pos="152.429367" lane="out_0"/>
        <vehicle id="a.36" speed="11.519955" pos="132.000152" lane="out_0"/>
        <vehicle id="a.37" speed="12.193532" pos="103.577591" lane="out_0"/>
        <vehicle id="a.38" speed="12.043796" pos="82.102165" lane="out_0"/>
        <vehicle id="a.39" speed="12.988807" pos="59.290333" lane="out_0"/>
        <vehicle id="a.40" speed="9.294629" pos="15.132117" lane="out_0"/>
        <vehicle id="a.41" speed="7.810734" pos="10.011850" lane=":J_0_0"/>
        <vehicle id="a.42" speed="8.326381" pos="293.500375" lane="in_0"/>
        <vehicle id="a.43" speed="10.355819" pos="271.226738" lane="in_0"/>
        <vehicle id="a.44" speed="11.790716" pos="192.348563" lane="in_0"/>
        <vehicle id="a.45" speed="11.232037" pos="170.879853" lane="in_0"/>
        <vehicle id="a.46" speed="12.855423" pos="140.510832" lane="in_0"/>
        <vehicle id="a.47" speed="12.901816" pos="93.297072" lane="in_0"/>
        <vehicle id="a.48" speed="11.336608" pos="53.209280" lane="in_0"/>
        <vehicle id="a.49" speed="7.039905" pos="22.674358" lane="in_0"/>
        <vehicle id="a.50" speed="2.587187" pos="7.687187" lane="in_0"/>
        <vehicle id="b.9" speed="11.649733" pos="195.906823" lane="out_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="a.34" speed="11.277948" pos="183.513783" lane="out_0"/>
        <vehicle id="a.35" speed="10.230834" pos="162.660202" lane="out_0"/>
        <vehicle id="a.36" speed="11.406083" pos="143.406234" lane="out_0"/>
        <vehicle id="a.37" speed="11.776901" pos="115.354492" lane="out_0"/>
        <vehicle id="a.38" speed="12.484930" pos="94.587095" lane="out_0"/>
        <vehicle id="a.39" speed="11.862142" pos="71.152475" lane="out_0"/>
        <vehicle id="a.40" speed="11.613315" pos="26.745432" lane="out_0"/>
        <vehicle id="a.41" speed="8.127838" pos="5.639689" lane="out_0"/>
        <vehicle id="a.42" speed="7.969979" pos="1.470354" lane=":J_0_0"/>
        <vehicle id="a.43" speed="10.036357" pos="281.263095" lane="in_0"/>
        <vehicle id="a.44" speed="11.597285" pos="203.945849" lane="in_0"/>
        <vehicle id="a.45" speed="11.786555" pos="182.666408" lane="in_0"/>
        <vehicle id="a.46" speed="13.036994" pos="153.547826" lane="in_0"/>
        <vehicle id="a.47" speed="12.259138" pos="105.556210" lane="in_0"/>
        <vehicle id="a.48" speed="11.048278" pos="64.257559" lane="in_0"/>
        <vehicle id="a.49" speed="9.386851" pos="32.061209" lane="in_0"/>
        <vehicle id="a.50" speed="4.829782" pos="12.516969" lane="in_0"/>
        <vehicle id="b.9" speed="11.040962" pos="206.947785" lane="out_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="a.34" speed="11.023005" pos="194.536788" lane="out_0"/>
        <vehicle id="a.35" speed="10.992260" pos="173.652462" lane="out_0"/>
        <vehicle id="a.36" speed="10.300463" pos="153.706698" lane="out_0"/>
        <vehicle id="a.37" speed="12.725957" pos="128.080450" lane="out_0"/>
        <vehicle id="a.38" speed="12.173453" pos="106.760548" lane="out_0"/>
        <vehicle id="a.39" speed="12.814632" pos="83.967107" lane="out_0"/>
        <vehicle id="a.40" speed="12.294548" pos="39.039979" lane="out_0"/>
        <vehicle id="a.41" speed="10.147477" pos="15.787165" lane="out_0"/>
        <vehicle id="a.42" speed="7.758583" pos="9.228937" lane=":J_0_0"/>
        <vehicle id="a.43" speed="9.621337" pos="290.884431" lane="in_0"/>
        <vehicle id="a.44" speed="11.513478" pos="215.459327" lane="in_0"/>
        <vehicle id="a.45" speed="12.229837" pos="194.896246" lane="in_0"/>
        <vehicle id="a.46" speed="12.571653" pos="166.119479" lane="in_0"/>
        <vehicle id="a.47" speed="12.035735" pos="117.591946" lane="in_0"/>
        <vehicle id="a.48" speed="12.148612" pos="76.406170" lane="in_0"/>
        <vehicle id="a.49" speed="10.962772" pos="43.023981" lane="in_0"/>
        <vehicle id="a.50" speed="6.834604" pos="19.351573" lane="in_0"/>
        <vehicle id="a.51" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="11.565008" pos="218.512793" lane="out_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="a.34" speed="10.288977" pos="204.825765" lane="out_0"/>
        <vehicle id="a.35" speed="11.775342" pos="185.427804" lane="out_0"/>
        <vehicle id="a.36" speed="10.644957" pos="164.351655" lane="out_0"/>
        <vehicle id="a.37" speed="12.375999" pos="140.456449" lane="out_0"/>
        <vehicle id="a.38" speed="12.435154" pos="119.195702" lane="out_0"/>
        <vehicle id="a.39" speed="12.946313" pos="96.913420" lane="out_0"/>
        <vehicle id="a.40" speed="12.235619" pos="51.275598" lane="out_0"/>
        <vehicle id="a.41" speed="12.077751" pos="27.864916" lane="out_0"/>
        <vehicle id="a.42" speed="8.497867" pos="5.226804" lane="out_0"/>
        <vehicle id="a.43" speed="8.591777" pos="299.476208" lane="in_0"/>
        <vehicle id="a.44" speed="11.305011" pos="226.764338" lane="in_0"/>
        <vehicle id="a.45" speed="10.766308" pos="205.662554" lane="in_0"/>
        <vehicle id="a.46" speed="13.424987" pos="179.544466" lane="in_0"/>
        <vehicle id="a.47" speed="12.653717" pos="130.245663" lane="in_0"/>
        <vehicle id="a.48" speed="11.077251" pos="87.483421" lane="in_0"/>
        <vehicle id="a.49" speed="10.991547" pos="54.015528" lane="in_0"/>
        <vehicle id="a.50" speed="9.045060" pos="28.396633" lane="in_0"/>
        <vehicle id="a.51" speed="1.306613" pos="6.406613" lane="in_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="a.34" speed="11.065262" pos="215.891028" lane="out_0"/>
        <vehicle id="a.35" speed="10.685086" pos="196.112890" lane="out_0"/>
        <vehicle id="a.36" speed="11.262098" pos="175.613753" lane="out_0"/>
        <vehicle id="a.37" speed="11.515130" pos="151.971580" lane="out_0"/>
        <vehicle id="a.38" speed="12.511047" pos="131.706749" lane="out_0"/>
        <vehicle id="a.39" speed="12.761927" pos="109.675347" lane="out_0"/>
        <vehicle id="a.40" speed="12.024463" pos="63.300061" lane="out_0"/>
        <vehicle id="a.41" speed="13.369536" pos="41.234452" lane="out_0"/>
        <vehicle id="a.42" speed="10.156553" pos="15.383357" lane="out_0"/>
        <vehicle id="a.43" speed="7.336217" pos="6.812425" lane=":J_0_0"/>
        <vehicle id="a.44" speed="11.284289" pos="238.048627" lane="in_0"/>
        <vehicle id="a.45" speed="11.592412" pos="217.254966" lane="in_0"/>
        <vehicle id="a.46" speed="12.172773" pos="191.717239" lane="in_0"/>
        <vehicle id="a.47" speed="12.184757" pos="142.430419" lane="in_0"/>
        <vehicle id="a.48" speed="11.407741" pos="98.891161" lane="in_0"/>
        <vehicle id="a.49" speed="11.175119" pos="65.190647" lane="in_0"/>
        <vehicle id="a.50" speed="11.491596" pos="39.888229" lane="in_0"/>
        <vehicle id="a.51" speed="2.970500" pos="9.377113" lane="in_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="a.35" speed="11.089414" pos="207.202304" lane="out_0"/>
        <vehicle id="a.36" speed="10.188622" pos="185.802375" lane="out_0"/>
        <vehicle id="a.37" speed="11.801579" pos="163.773159" lane="out_0"/>
        <vehicle id="a.38" speed="11.599823" pos="143.306572" lane="out_0"/>
        <vehicle id="a.39" speed="12.819063" pos="122.494410" lane="out_0"/>
        <vehicle id="a.40" speed="12.555063" pos="75.855124" lane="out_0"/>
        <vehicle id="a.41" speed="12.219107" pos="53.453560" lane="out_0"/>
        <vehicle id="a.42" speed="12.413693" pos="27.797050" lane="out_0"/>
        <vehicle id="a.43" speed="7.972602" pos="2.285027" lane="out_0"/>
        <vehicle id="a.44" speed="11.137922" pos="249.186549" lane="in_0"/>
        <vehicle id="a.45" speed="11.761210" pos="229.016176" lane="in_0"/>
        <vehicle id="a.46" speed="12.223622" pos="203.940861" lane="in_0"/>
        <vehicle id="a.47" speed="12.563913" pos="154.994332" lane="in_0"/>
        <vehicle id="a.48" speed="11.161261" pos="110.052422" lane="in_0"/>
        <vehicle id="a.49" speed="10.970291" pos="76.160939" lane="in_0"/>
        <vehicle id="a.50" speed="12.424111" pos="52.312340" lane="in_0"/>
        <vehicle id="a.51" speed="5.185765" pos="14.562878" lane="in_0"/>
        <vehicle id="a.52" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="a.36" speed="11.954486" pos="197.756861" lane="out_0"/>
        <vehicle id="a.37" speed="11.252788" pos="175.025947" lane="out_0"/>
        <vehicle id="a.38" speed="11.586150" pos="154.892722" lane="out_0"/>
        <vehicle id="a.39" speed="11.270933" pos="133.765343" lane="out_0"/>
        <vehicle id="a.40" speed="11.617077" pos="87.472202" lane="out_0"/>
        <vehicle id="a.41" speed="12.411067" pos="65.864627" lane="out_0"/>
        <vehicle id="a.42" speed="12.909437" pos="40.706487" lane="out_0"/>
        <vehicle id="a.43" speed="10.021685" pos="12.306711" lane="out_0"/>
        <vehicle id="a.44" speed="11.815196" pos="261.001744" lane="in_0"/>
        <vehicle id="a.45" speed="10.353222" pos="239.369398" lane="in_0"/>
        <vehicle id="a.46" speed="12.284499" pos="216.225360" lane="in_0"/>
        <vehicle id="a.47" speed="12.019457" pos="167.013790" lane="in_0"/>
        <vehicle id="a.48" speed="11.185677" pos="121.238099" lane="in_0"/>
        <vehicle id="a.49" speed="10.994091" pos="87.155030" lane="in_0"/>
        <vehicle id="a.50" speed="11.690399" pos="64.002738" lane="in_0"/>
        <vehicle id="a.51" speed="7.169153" pos="21.732031" lane="in_0"/>
        <vehicle id="a.52" speed="2.491085" pos="7.591085" lane="in_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="a.36" speed="13.039029" pos="210.795890" lane="out_0"/>
        <vehicle id="a.37" speed="12.165806" pos="187.191752" lane="out_0"/>
        <vehicle id="a.38" speed="11.210980" pos="166.103702" lane="out_0"/>
        <vehicle id="a.39" speed="12.103311" pos="145.868654" lane="out_0"/>
        <vehicle id="a.40" speed="12.041986" pos="99.514188" lane="out_0"/>
        <vehicle id="a.41" speed="12.261127" pos="78.125754" lane="out_0"/>
        <vehicle id="a.42" speed="13.498334" pos="54.204822" lane="out_0"/>
        <vehicle id="a.43" speed="11.615025" pos="23.921736" lane="out_0"/>
        <vehicle id="a.44" speed="11.089735" pos="272.091479" lane="in_0"/>
        <vehicle id="a.45" speed="12.491220" pos="251.860619" lane="in_0"/>
        <vehicle id="a.46" speed="11.892195" pos="228.117554" lane="in_0"/>
        <vehicle id="a.47" speed="11.790495" pos="178.804285" lane="in_0"/>
        <vehicle id="a.48" speed="11.889689" pos="133.127788" lane="in_0"/>
        <vehicle id="a.49" speed="11.698741" pos="98.853771" lane="in_0"/>
        <vehicle id="a.50" speed="11.381609" pos="75.384347" lane="in_0"/>
        <vehicle id="a.51" speed="8.856722" pos="30.588753" lane="in_0"/>
        <vehicle id="a.52" speed="4.234678" pos="11.825764" lane="in_0"/>
        <vehicle id="b.10" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="a.37" speed="12.734375" pos="199.926127" lane="out_0"/>
        <vehicle id="a.38" speed="11.906920" pos="178.010622" lane="out_0"/>
        <vehicle id="a.39" speed="11.378428" pos="157.247082" lane="out_0"/>
        <vehicle id="a.40" speed="11.455670" pos="110.969858" lane="out_0"/>
        <vehicle id="a.41" speed="12.155040" pos="90.280794" lane="out_0"/>
        <vehicle id="a.42" speed="12.566536" pos="66.771358" lane="out_0"/>
        <vehicle id="a.43" speed="14.103902" pos="38.025638" lane="out_0"/>
        <vehicle id="a.44" speed="11.788867" pos="283.880346" lane="in_0"/>
        <vehicle id="a.45" speed="10.659861" pos="262.520480" lane="in_0"/>
        <vehicle id="a.46" speed="12.765665" pos="240.883219" lane="in_0"/>
        <vehicle id="a.47" speed="11.774421" pos="190.578706" lane="in_0"/>
        <vehicle id="a.48" speed="11.788479" pos="144.916268" lane="in_0"/>
        <vehicle id="a.49" speed="11.038777" pos="109.892548" lane="in_0"/>
        <vehicle id="a.50" speed="12.040960" pos="87.425307" lane="in_0"/>
        <vehicle id="a.51" speed="10.893945" pos="41.482698" lane="in_0"/>
        <vehicle id="a.52" speed="6.382417" pos="18.208181" lane="in_0"/>
        <vehicle id="a.53" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="2.279627" pos="7.379627" lane="out_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="a.37" speed="12.783968" pos="212.710095" lane="out_0"/>
        <vehicle id="a.38" speed="12.374895" pos="190.385517" lane="out_0"/>
        <vehicle id="a.39" speed="12.343602" pos="169.590684" lane="out_0"/>
        <vehicle id="a.40" speed="12.495146" pos="123.465004" lane="out_0"/>
        <vehicle id="a.41" speed="11.282060" pos="101.562854" lane="out_0"/>
        <vehicle id="a.42" speed="12.248753" pos="79.020111" lane="out_0"/>
        <vehicle id="a.43" speed="13.540198" pos="51.565836" lane="out_0"/>
        <vehicle id="a.44" speed="10.902937" pos="294.783284" lane="in_0"/>
        <vehicle id="a.45" speed="11.592925" pos="274.113405" lane="in_0"/>
        <vehicle id="a.46" speed="10.972472" pos="251.855691" lane="in_0"/>
        <vehicle id="a.47" speed="12.425960" pos="203.004666" lane="in_0"/>
        <vehicle id="a.48" speed="11.223997" pos="156.140265" lane="in_0"/>
        <vehicle id="a.49" speed="11.913831" pos="121.806379" lane="in_0"/>
        <vehicle id="a.50" speed="11.546449" pos="98.971756" lane="in_0"/>
        <vehicle id="a.51" speed="13.313057" pos="54.795755" lane="in_0"/>
        <vehicle id="a.52" speed="8.712766" pos="26.920947" lane="in_0"/>
        <vehicle id="a.53" speed="1.308528" pos="6.408528" lane="in_0"/>
        <vehicle id="b.10" speed="4.037493" pos="11.417120" lane="out_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="a.38" speed="13.220872" pos="203.606389" lane="out_0"/>
        <vehicle id="a.39" speed="11.801916" pos="181.392600" lane="out_0"/>
        <vehicle id="a.40" speed="11.778137" pos="135.243141" lane="out_0"/>
        <vehicle id="a.41" speed="12.342789" pos="113.905642" lane="out_0"/>
        <vehicle id="a.42" speed="11.243739" pos="90.263850" lane="out_0"/>
        <vehicle id="a.43" speed="13.687892" pos="65.253728" lane="out_0"/>
        <vehicle id="a.44" speed="6.490219" pos="1.273503" lane=":J_0_0"/>
        <vehicle id="a.45" speed="10.735381" pos="284.848787" lane="in_0"/>
        <vehicle id="a.46" speed="11.474679" pos="263.330370" lane="in_0"/>
        <vehicle id="a.47" speed="12.544695" pos="215.549361" lane="in_0"/>
        <vehicle id="a.48" speed="11.932191" pos="168.072455" lane="in_0"/>
        <vehicle id="a.49" speed="12.139585" pos="133.945964" lane="in_0"/>
        <vehicle id="a.50" speed="12.078865" pos="111.050621" lane="in_0"/>
        <vehicle id="a.51" speed="14.971347" pos="69.767102" lane="in_0"/>
        <vehicle id="a.52" speed="10.199049" pos="37.119996" lane="in_0"/>
        <vehicle id="a.53" speed="3.041792" pos="9.450320" lane="in_0"/>
        <vehicle id="b.10" speed="6.249489" pos="17.666609" lane="out_0"/>
        <vehicle id="b.11" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="a.38" speed="13.416632" pos="217.023021" lane="out_0"/>
        <vehicle id="a.39" speed="13.521092" pos="194.913692" lane="out_0"/>
        <vehicle id="a.40" speed="12.012660" pos="147.255801" lane="out_0"/>
        <vehicle id="a.41" speed="11.450135" pos="125.355777" lane="out_0"/>
        <vehicle id="a.42" speed="12.624792" pos="102.888642" lane="out_0"/>
        <vehicle id="a.43" speed="12.886408" pos="78.140136" lane="out_0"/>
        <vehicle id="a.44" speed="5.774506" pos="7.048009" lane=":J_0_0"/>
        <vehicle id="a.45" speed="6.709104" pos="291.557891" lane="in_0"/>
        <vehicle id="a.46" speed="11.331289" pos="274.661659" lane="in_0"/>
        <vehicle id="a.47" speed="12.838958" pos="228.388319" lane="in_0"/>
        <vehicle id="a.48" speed="11.998519" pos="180.070974" lane="in_0"/>
        <vehicle id="a.49" speed="11.756641" pos="145.702605" lane="in_0"/>
        <vehicle id="a.50" speed="12.879793" pos="123.930414" lane="in_0"/>
        <vehicle id="a.51" speed="14.014359" pos="83.781461" lane="in_0"/>
        <vehicle id="a.52" speed="12.478703" pos="49.598699" lane="in_0"/>
        <vehicle id="a.53" speed="5.225811" pos="14.676131" lane="in_0"/>
        <vehicle id="a.54" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="8.425925" pos="26.092534" lane="out_0"/>
        <vehicle id="b.11" speed="2.198929" pos="7.298929" lane="out_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="a.39" speed="12.755077" pos="207.668769" lane="out_0"/>
        <vehicle id="a.40" speed="11.506434" pos="158.762235" lane="out_0"/>
        <vehicle id="a.41" speed="12.800431" pos="138.156209" lane="out_0"/>
        <vehicle id="a.42" speed="11.816902" pos="114.705544" lane="out_0"/>
        <vehicle id="a.43" speed="13.754009" pos="91.894144" lane="out_0"/>
        <vehicle id="a.44" speed="4.716310" pos="11.764319" lane=":J_0_0"/>
        <vehicle id="a.45" speed="6.429804" pos="297.987695" lane="in_0"/>
        <vehicle id="a.46" speed="6.868405" pos="281.530063" lane="in_0"/>
        <vehicle id="a.47" speed="12.030883" pos="240.419202" lane="in_0"/>
        <vehicle id="a.48" speed="11.187230" pos="191.258204" lane="in_0"/>
        <vehicle id="a.49" speed="12.162181" pos="157.864787" lane="in_0"/>
        <vehicle id="a.50" speed="11.361225" pos="135.291638" lane="in_0"/>
        <vehicle id="a.51" speed="14.865726" pos="98.647187" lane="in_0"/>
        <vehicle id="a.52" speed="12.597416" pos="62.196116" lane="in_0"/>
        <vehicle id="a.53" speed="6.692402" pos="21.368533" lane="in_0"/>
        <vehicle id="a.54" speed="1.921426" pos="7.021426" lane="in_0"/>
        <vehicle id="b.10" speed="10.840595" pos="36.933129" lane="out_0"/>
        <vehicle id="b.11" speed="3.941042" pos="11.239971" lane="out_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="a.40" speed="11.335242" pos="170.097477" lane="out_0"/>
        <vehicle id="a.41" speed="10.902976" pos="149.059185" lane="out_0"/>
        <vehicle id="a.42" speed="13.674739" pos="128.380283" lane="out_0"/>
        <vehicle id="a.43" speed="12.227090" pos="104.121234" lane="out_0"/>
        <vehicle id="a.44" speed="3.681656" pos="2.945975" lane="out_0"/>
        <vehicle id="a.45" speed="4.463205" pos="2.450900" lane=":J_0_0"/>
        <vehicle id="a.46" speed="7.651421" pos="289.181484" lane="in_0"/>
        <vehicle id="a.47" speed="13.052278" pos="253.471479" lane="in_0"/>
        <vehicle id="a.48" speed="11.989763" pos="203.247967" lane="in_0"/>
        <vehicle id="a.49" speed="11.393874" pos="169.258661" lane="in_0"/>
        <vehicle id="a.50" speed="12.380098" pos="147.671736" lane="in_0"/>
        <vehicle id="a.51" speed="14.234222" pos="112.881408" lane="in_0"/>
        <vehicle id="a.52" speed="13.084492" pos="75.280607" lane="in_0"/>
        <vehicle id="a.53" speed="9.181295" pos="30.549828" lane="in_0"/>
        <vehicle id="a.54" speed="4.474108" pos="11.495534" lane="in_0"/>
        <vehicle id="b.10" speed="12.947614" pos="49.880742" lane="out_0"/>
        <vehicle id="b.11" speed="5.808701" pos="17.048672" lane="out_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="a.40" speed="12.403958" pos="182.501435" lane="out_0"/>
        <vehicle id="a.41" speed="11.389360" pos="160.448545" lane="out_0"/>
        <vehicle id="a.42" speed="11.403095" pos="139.783378" lane="out_0"/>
        <vehicle id="a.43" speed="13.503325" pos="117.624559" lane="out_0"/>
        <vehicle id="a.44" speed="6.043388" pos="8.989363" lane="out_0"/>
        <vehicle id="a.45" speed="4.353308" pos="6.804207" lane=":J_0_0"/>
        <vehicle id="a.46" speed="4.020522" pos="293.202006" lane="in_0"/>
        <vehicle id="a.47" speed="12.814365" pos="266.285844" lane="in_0"/>
        <vehicle id="a.48" speed="11.304305" pos="214.552272" lane="in_0"/>
        <vehicle id="a.49" speed="11.616834" pos="180.875494" lane="in_0"/>
        <vehicle id="a.50" speed="11.331866" pos="159.003602" lane="in_0"/>
        <vehicle id="a.51" speed="15.046433" pos="127.927842" lane="in_0"/>
        <vehicle id="a.52" speed="11.980399" pos="87.261006" lane="in_0"/>
        <vehicle id="a.53" speed="11.082370" pos="41.632198" lane="in_0"/>
        <vehicle id="a.54" speed="6.494880" pos="17.990414" lane="in_0"/>
        <vehicle id="a.55" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="13.589546" pos="63.470288" lane="out_0"/>
        <vehicle id="b.11" speed="7.311431" pos="24.360103" lane="out_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="a.40" speed="12.031188" pos="194.532624" lane="out_0"/>
        <vehicle id="a.41" speed="11.941952" pos="172.390497" lane="out_0"/>
        <vehicle id="a.42" speed="11.665134" pos="151.448511" lane="out_0"/>
        <vehicle id="a.43" speed="11.733523" pos="129.358082" lane="out_0"/>
        <vehicle id="a.44" speed="6.400453" pos="15.389816" lane="out_0"/>
        <vehicle id="a.45" speed="5.530619" pos="12.334826" lane=":J_0_0"/>
        <vehicle id="a.46" speed="5.241752" pos="298.443758" lane="in_0"/>
        <vehicle id="a.47" speed="10.178330" pos="276.464174" lane="in_0"/>
        <vehicle id="a.48" speed="11.730195" pos="226.282467" lane="in_0"/>
        <vehicle id="a.49" speed="11.453458" pos="192.328953" lane="in_0"/>
        <vehicle id="a.50" speed="12.080088" pos="171.083690" lane="in_0"/>
        <vehicle id="a.51" speed="14.820695" pos="142.748536" lane="in_0"/>
        <vehicle id="a.52" speed="12.721301" pos="99.982307" lane="in_0"/>
        <vehicle id="a.53" speed="13.216219" pos="54.848417" lane="in_0"/>
        <vehicle id="a.54" speed="8.719331" pos="26.709745" lane="in_0"/>
        <vehicle id="a.55" speed="2.591472" pos="7.691472" lane="in_0"/>
        <vehicle id="b.10" speed="13.303209" pos="76.773498" lane="out_0"/>
        <vehicle id="b.11" speed="8.612681" pos="32.972784" lane="out_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="a.40" speed="11.590614" pos="206.123238" lane="out_0"/>
        <vehicle id="a.41" speed="12.471089" pos="184.861586" lane="out_0"/>
        <vehicle id="a.42" speed="11.334566" pos="162.783077" lane="out_0"/>
        <vehicle id="a.43" speed="12.615604" pos="141.973686" lane="out_0"/>
        <vehicle id="a.44" speed="8.759473" pos="24.149289" lane="out_0"/>
        <vehicle id="a.45" speed="7.182516" pos="7.017342" lane="out_0"/>
        <vehicle id="a.46" speed="5.344488" pos="3.788246" lane=":J_0_0"/>
        <vehicle id="a.47" speed="8.817343" pos="285.281517" lane="in_0"/>
        <vehicle id="a.48" speed="12.000937" pos="238.283404" lane="in_0"/>
        <vehicle id="a.49" speed="11.725434" pos="204.054387" lane="in_0"/>
        <vehicle id="a.50" speed="11.473126" pos="182.556816" lane="in_0"/>
        <vehicle id="a.51" speed="14.440949" pos="157.189485" lane="in_0"/>
        <vehicle id="a.52" speed="12.269610" pos="112.251917" lane="in_0"/>
        <vehicle id="a.53" speed="13.535451" pos="68.383868" lane="in_0"/>
        <vehicle id="a.54" speed="10.528035" pos="37.237779" lane="in_0"/>
        <vehicle id="a.55" speed="4.277294" pos="11.968766" lane="in_0"/>
        <vehicle id="b.10" speed="13.162310" pos="89.935808" lane="out_0"/>
        <vehicle id="b.11" speed="11.102167" pos="44.074951" lane="out_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="a.40" speed="11.402207" pos="217.525444" lane="out_0"/>
        <vehicle id="a.41" speed="11.808736" pos="196.670322" lane="out_0"/>
        <vehicle id="a.42" speed="12.334040" pos="175.117117" lane="out_0"/>
        <vehicle id="a.43" speed="10.840232" pos="152.813918" lane="out_0"/>
        <vehicle id="a.44" speed="11.150946" pos="35.300236" lane="out_0"/>
        <vehicle id="a.45" speed="8.383874" pos="15.401216" lane="out_0"/>
        <vehicle id="a.46" speed="7.479932" pos="11.268178" lane=":J_0_0"/>
        <vehicle id="a.47" speed="7.705288" pos="292.986805" lane="in_0"/>
        <vehicle id="a.48" speed="10.971076" pos="249.254480" lane="in_0"/>
        <vehicle id="a.49" speed="11.618119" pos="215.672506" lane="in_0"/>
        <vehicle id="a.50" speed="11.334741" pos="193.891557" lane="in_0"/>
        <vehicle id="a.51" speed="12.356497" pos="169.545982" lane="in_0"/>
        <vehicle id="a.52" speed="11.881756" pos="124.133673" lane="in_0"/>
        <vehicle id="a.53" speed="13.685399" pos="82.069267" lane="in_0"/>
        <vehicle id="a.54" speed="12.388940" pos="49.626720" lane="in_0"/>
        <vehicle id="a.55" speed="6.368519" pos="18.337285" lane="in_0"/>
        <vehicle id="a.56" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="13.828868" pos="103.764676" lane="out_0"/>
        <vehicle id="b.11" speed="12.802334" pos="56.877285" lane="out_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="a.41" speed="10.823225" pos="207.493547" lane="out_0"/>
        <vehicle id="a.42" speed="11.630070" pos="186.747187" lane="out_0"/>
        <vehicle id="a.43" speed="12.780267" pos="165.594185" lane="out_0"/>
        <vehicle id="a.44" speed="11.146054" pos="46.446289" lane="out_0"/>
        <vehicle id="a.45" speed="9.974250" pos="25.375466" lane="out_0"/>
        <vehicle id="a.46" speed="6.594683" pos="5.362862" lane="out_0"/>
        <vehicle id="a.47" speed="7.093563" pos="0.080369" lane=":J_0_0"/>
        <vehicle id="a.48" speed="11.695151" pos="260.949631" lane="in_0"/>
        <vehicle id="a.49" speed="10.896058" pos="226.568564" lane="in_0"/>
        <vehicle id="a.50" speed="12.327972" pos="206.219530" lane="in_0"/>
        <vehicle id="a.51" speed="12.922425" pos="182.468407" lane="in_0"/>
        <vehicle id="a.52" speed="12.006431" pos="136.140105" lane="in_0"/>
        <vehicle id="a.53" speed="14.524822" pos="96.594089" lane="in_0"/>
        <vehicle id="a.54" speed="13.208306" pos="62.835026" lane="in_0"/>
        <vehicle id="a.55" speed="8.158796" pos="26.496081" lane="in_0"/>
        <vehicle id="a.56" speed="1.891629" pos="6.991629" lane="in_0"/>
        <vehicle id="b.10" speed="13.117097" pos="116.881773" lane="out_0"/>
        <vehicle id="b.11" speed="14.368315" pos="71.245601" lane="out_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="a.41" speed="12.325842" pos="219.819388" lane="out_0"/>
        <vehicle id="a.42" speed="11.319604" pos="198.066791" lane="out_0"/>
        <vehicle id="a.43" speed="11.670314" pos="177.264499" lane="out_0"/>
        <vehicle id="a.44" speed="11.865954" pos="58.312243" lane="out_0"/>
        <vehicle id="a.45" speed="11.598559" pos="36.974025" lane="out_0"/>
        <vehicle id="a.46" speed="8.309671" pos="13.672533" lane="out_0"/>
        <vehicle id="a.47" speed="7.021221" pos="7.101590" lane=":J_0_0"/>
        <vehicle id="a.48" speed="11.618656" pos="272.568287" lane="in_0"/>
        <vehicle id="a.49" speed="11.211579" pos="237.780143" lane="in_0"/>
        <vehicle id="a.50" speed="11.050230" pos="217.269760" lane="in_0"/>
        <vehicle id="a.51" speed="12.560423" pos="195.028830" lane="in_0"/>
        <vehicle id="a.52" speed="12.489616" pos="148.629720" lane="in_0"/>
        <vehicle id="a.53" speed="13.351512" pos="109.945601" lane="in_0"/>
        <vehicle id="a.54" speed="13.482004" pos="76.317030" lane="in_0"/>
        <vehicle id="a.55" speed="10.107583" pos="36.603664" lane="in_0"/>
        <vehicle id="a.56" speed="4.189545" pos="11.181173" lane="in_0"/>
        <vehicle id="b.10" speed="13.136400" pos="130.018172" lane="out_0"/>
        <vehicle id="b.11" speed="14.553995" pos="85.799596" lane="out_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="a.42" speed="12.030512" pos="210.097303" lane="out_0"/>
        <vehicle id="a.43" speed="11.383450" pos="188.647949" lane="out_0"/>
        <vehicle id="a.44" speed="11.936235" pos="70.248479" lane="out_0"/>
        <vehicle id="a.45" speed="12.249996" pos="49.224021" lane="out_0"/>
        <vehicle id="a.46" speed="9.691653" pos="23.364186" lane="out_0"/>
        <vehicle id="a.47" speed="7.193186" pos="1.794776" lane="out_0"/>
        <vehicle id="a.48" speed="10.963568" pos="283.531854" lane="in_0"/>
        <vehicle id="a.49" speed="11.087568" pos="248.867711" lane="in_0"/>
        <vehicle id="a.50" speed="10.745731" pos="228.015491" lane="in_0"/>
        <vehicle id="a.51" speed="11.532664" pos="206.561494" lane="in_0"/>
        <vehicle id="a.52" speed="12.966356" pos="161.596076" lane="in_0"/>
        <vehicle id="a.53" speed="13.691993" pos="123.637594" lane="in_0"/>
        <vehicle id="a.54" speed="13.718781" pos="90.035812" lane="in_0"/>
        <vehicle id="a.55" speed="11.631507" pos="48.235171" lane="in_0"/>
        <vehicle id="a.56" speed="5.725411" pos="16.906585" lane="in_0"/>
        <vehicle id="a.57" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="14.325230" pos="144.343403" lane="out_0"/>
        <vehicle id="b.11" speed="15.484688" pos="101.284284" lane="out_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="a.43" speed="12.345692" pos="200.993641" lane="out_0"/>
        <vehicle id="a.44" speed="12.082821" pos="82.331300" lane="out_0"/>
        <vehicle id="a.45" speed="11.839334" pos="61.063355" lane="out_0"/>
        <vehicle id="a.46" speed="11.595862" pos="34.960048" lane="out_0"/>
        <vehicle id="a.47" speed="8.841846" pos="10.636622" lane="out_0"/>
        <vehicle id="a.48" speed="11.074964" pos="294.606818" lane="in_0"/>
        <vehicle id="a.49" speed="10.870791" pos="259.738502" lane="in_0"/>
        <vehicle id="a.50" speed="11.487483" pos="239.502974" lane="in_0"/>
        <vehicle id="a.51" speed="11.373198" pos="217.934692" lane="in_0"/>
        <vehicle id="a.52" speed="12.167269" pos="173.763345" lane="in_0"/>
        <vehicle id="a.53" speed="14.233168" pos="137.870762" lane="in_0"/>
        <vehicle id="a.54" speed="13.402857" pos="103.438669" lane="in_0"/>
        <vehicle id="a.55" speed="13.402623" pos="61.637794" lane="in_0"/>
        <vehicle id="a.56" speed="8.180780" pos="25.087365" lane="in_0"/>
        <vehicle id="a.57" speed="2.566207" pos="7.666207" lane="in_0"/>
        <vehicle id="b.10" speed="14.242098" pos="158.585501" lane="out_0"/>
        <vehicle id="b.11" speed="15.154486" pos="116.438770" lane="out_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="a.43" speed="13.734173" pos="214.727814" lane="out_0"/>
        <vehicle id="a.44" speed="12.004482" pos="94.335782" lane="out_0"/>
        <vehicle id="a.45" speed="12.456524" pos="73.519879" lane="out_0"/>
        <vehicle id="a.46" speed="12.516852" pos="47.476900" lane="out_0"/>
        <vehicle id="a.47" speed="11.335357" pos="21.971979" lane="out_0"/>
        <vehicle id="a.48" speed="6.574964" pos="1.181782" lane=":J_0_0"/>
        <vehicle id="a.49" speed="12.071974" pos="271.810476" lane="in_0"/>
        <vehicle id="a.50" speed="11.261783" pos="250.764757" lane="in_0"/>
        <vehicle id="a.51" speed="11.364791" pos="229.299483" lane="in_0"/>
        <vehicle id="a.52" speed="12.110975" pos="185.874320" lane="in_0"/>
        <vehicle id="a.53" speed="13.408116" pos="151.278878" lane="in_0"/>
        <vehicle id="a.54" speed="13.578304" pos="117.016973" lane="in_0"/>
        <vehicle id="a.55" speed="13.953107" pos="75.590901" lane="in_0"/>
        <vehicle id="a.56" speed="9.694906" pos="34.782271" lane="in_0"/>
        <vehicle id="a.57" speed="4.465847" pos="12.132055" lane="in_0"/>
        <vehicle id="b.10" speed="13.180822" pos="171.766323" lane="out_0"/>
        <vehicle id="b.11" speed="14.749155" pos="131.187926" lane="out_0"/>
        <vehicle id="b.12" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="a.44" speed="11.702673" pos="106.038455" lane="out_0"/>
        <vehicle id="a.45" speed="11.546150" pos="85.066029" lane="out_0"/>
        <vehicle id="a.46" speed="12.733030" pos="60.209930" lane="out_0"/>
        <vehicle id="a.47" speed="12.321501" pos="34.293480" lane="out_0"/>
        <vehicle id="a.48" speed="6.471702" pos="7.653484" lane=":J_0_0"/>
        <vehicle id="a.49" speed="11.016478" pos="282.826954" lane="in_0"/>
        <vehicle id="a.50" speed="11.385703" pos="262.150460" lane="in_0"/>
        <vehicle id="a.51" speed="12.083955" pos="241.383439" lane="in_0"/>
        <vehicle id="a.52" speed="11.871673" pos="197.745992" lane="in_0"/>
        <vehicle id="a.53" speed="14.108133" pos="165.387010" lane="in_0"/>
        <vehicle id="a.54" speed="13.573123" pos="130.590096" lane="in_0"/>
        <vehicle id="a.55" speed="14.820482" pos="90.411383" lane="in_0"/>
        <vehicle id="a.56" speed="11.419573" pos="46.201844" lane="in_0"/>
        <vehicle id="a.57" speed="6.198782" pos="18.330836" lane="in_0"/>
        <vehicle id="b.10" speed="14.281143" pos="186.047466" lane="out_0"/>
        <vehicle id="b.11" speed="14.742860" pos="145.930785" lane="out_0"/>
        <vehicle id="b.12" speed="1.795550" pos="6.895550" lane="out_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="a.44" speed="11.414463" pos="117.452918" lane="out_0"/>
        <vehicle id="a.45" speed="11.281349" pos="96.347378" lane="out_0"/>
        <vehicle id="a.46" speed="13.429306" pos="73.639236" lane="out_0"/>
        <vehicle id="a.47" speed="12.069542" pos="46.363022" lane="out_0"/>
        <vehicle id="a.48" speed="3.379787" pos="11.033271" lane=":J_0_0"/>
        <vehicle id="a.49" speed="9.757715" pos="292.584669" lane="in_0"/>
        <vehicle id="a.50" speed="11.095468" pos="273.245928" lane="in_0"/>
        <vehicle id="a.51" speed="11.004477" pos="252.387915" lane="in_0"/>
        <vehicle id="a.52" speed="12.109806" pos="209.855798" lane="in_0"/>
        <vehicle id="a.53" speed="13.395737" pos="178.782748" lane="in_0"/>
        <vehicle id="a.54" speed="13.139611" pos="143.729708" lane="in_0"/>
        <vehicle id="a.55" speed="14.270895" pos="104.682278" lane="in_0"/>
        <vehicle id="a.56" speed="13.987740" pos="60.189584" lane="in_0"/>
        <vehicle id="a.57" speed="8.376097" pos="26.706933" lane="in_0"/>
        <vehicle id="a.58" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="14.096304" pos="200.143770" lane="out_0"/>
        <vehicle id="b.11" speed="14.622370" pos="160.553155" lane="out_0"/>
        <vehicle id="b.12" speed="3.439490" pos="10.335040" lane="out_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="a.44" speed="11.670019" pos="129.122937" lane="out_0"/>
        <vehicle id="a.45" speed="11.386969" pos="107.734347" lane="out_0"/>
        <vehicle id="a.46" speed="11.414495" pos="85.053731" lane="out_0"/>
        <vehicle id="a.47" speed="12.552231" pos="58.915253" lane="out_0"/>
        <vehicle id="a.48" speed="3.318799" pos="1.852070" lane="out_0"/>
        <vehicle id="a.49" speed="7.011000" pos="299.595670" lane="in_0"/>
        <vehicle id="a.50" speed="9.940481" pos="283.186409" lane="in_0"/>
        <vehicle id="a.51" speed="11.033381" pos="263.421296" lane="in_0"/>
        <vehicle id="a.52" speed="12.830097" pos="222.685896" lane="in_0"/>
        <vehicle id="a.53" speed="13.560445" pos="192.343193" lane="in_0"/>
        <vehicle id="a.54" speed="14.367476" pos="158.097184" lane="in_0"/>
        <vehicle id="a.55" speed="14.386125" pos="119.068402" lane="in_0"/>
        <vehicle id="a.56" speed="14.147469" pos="74.337053" lane="in_0"/>
        <vehicle id="a.57" speed="10.611013" pos="37.317947" lane="in_0"/>
        <vehicle id="a.58" speed="1.521267" pos="6.621267" lane="in_0"/>
        <vehicle id="b.10" speed="13.447010" pos="213.590780" lane="out_0"/>
        <vehicle id="b.11" speed="15.744455" pos="176.297610" lane="out_0"/>
        <vehicle id="b.12" speed="4.868855" pos="15.203895" lane="out_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="a.44" speed="11.352140" pos="140.475077" lane="out_0"/>
        <vehicle id="a.45" speed="11.157638" pos="118.891985" lane="out_0"/>
        <vehicle id="a.46" speed="11.698892" pos="96.752622" lane="out_0"/>
        <vehicle id="a.47" speed="12.173503" pos="71.088756" lane="out_0"/>
        <vehicle id="a.48" speed="4.542021" pos="6.394091" lane="out_0"/>
        <vehicle id="a.49" speed="4.747632" pos="4.343301" lane=":J_0_0"/>
        <vehicle id="a.50" speed="7.522575" pos="290.708984" lane="in_0"/>
        <vehicle id="a.51" speed="9.637229" pos="273.058525" lane="in_0"/>
        <vehicle id="a.52" speed="12.312225" pos="234.998121" lane="in_0"/>
        <vehicle id="a.53" speed="14.280947" pos="206.624140" lane="in_0"/>
        <vehicle id="a.54" speed="13.655763" pos="171.752947" lane="in_0"/>
        <vehicle id="a.55" speed="14.527342" pos="133.595744" lane="in_0"/>
        <vehicle id="a.56" speed="13.621271" pos="87.958325" lane="in_0"/>
        <vehicle id="a.57" speed="13.114249" pos="50.432196" lane="in_0"/>
        <vehicle id="a.58" speed="3.744208" pos="10.365475" lane="in_0"/>
        <vehicle id="b.11" speed="14.732088" pos="191.029697" lane="out_0"/>
        <vehicle id="b.12" speed="6.454969" pos="21.658864" lane="out_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="a.44" speed="11.201200" pos="151.676277" lane="out_0"/>
        <vehicle id="a.45" speed="12.161753" pos="131.053738" lane="out_0"/>
        <vehicle id="a.46" speed="12.070032" pos="108.822654" lane="out_0"/>
        <vehicle id="a.47" speed="12.259309" pos="83.348065" lane="out_0"/>
        <vehicle id="a.48" speed="6.266480" pos="12.660571" lane="out_0"/>
        <vehicle id="a.49" speed="5.390681" pos="9.733982" lane=":J_0_0"/>
        <vehicle id="a.50" speed="4.350229" pos="295.059213" lane="in_0"/>
        <vehicle id="a.51" speed="8.283071" pos="281.341596" lane="in_0"/>
        <vehicle id="a.52" speed="13.083023" pos="248.081144" lane="in_0"/>
        <vehicle id="a.53" speed="13.916096" pos="220.540236" lane="in_0"/>
        <vehicle id="a.54" speed="13.551317" pos="185.304264" lane="in_0"/>
        <vehicle id="a.55" speed="13.919624" pos="147.515368" lane="in_0"/>
        <vehicle id="a.56" speed="13.325767" pos="101.284092" lane="in_0"/>
        <vehicle id="a.57" speed="13.319682" pos="63.751878" lane="in_0"/>
        <vehicle id="a.58" speed="6.289376" pos="16.654851" lane="in_0"/>
        <vehicle id="b.11" speed="14.750983" pos="205.780681" lane="out_0"/>
        <vehicle id="b.12" speed="8.954799" pos="30.613663" lane="out_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="a.44" speed="11.434055" pos="163.110332" lane="out_0"/>
        <vehicle id="a.45" speed="11.533172" pos="142.586910" lane="out_0"/>
        <vehicle id="a.46" speed="11.864024" pos="120.686678" lane="out_0"/>
        <vehicle id="a.47" speed="12.670686" pos="96.018751" lane="out_0"/>
        <vehicle id="a.48" speed="8.378723" pos="21.039294" lane="out_0"/>
        <vehicle id="a.49" speed="6.456097" pos="3.690079" lane="out_0"/>
        <vehicle id="a.50" speed="6.168078" pos="1.227291" lane=":J_0_0"/>
        <vehicle id="a.51" speed="4.291644" pos="285.633240" lane="in_0"/>
        <vehicle id="a.52" speed="11.846886" pos="259.928029" lane="in_0"/>
        <vehicle id="a.53" speed="13.555809" pos="234.096044" lane="in_0"/>
        <vehicle id="a.54" speed="13.784944" pos="199.089208" lane="in_0"/>
        <vehicle id="a.55" speed="14.641728" pos="162.157096" lane="in_0"/>
        <vehicle id="a.56" speed="13.204907" pos="114.488998" lane="in_0"/>
        <vehicle id="a.57" speed="12.816044" pos="76.567922" lane="in_0"/>
        <vehicle id="a.58" speed="8.856495" pos="25.511345" lane="in_0"/>
        <vehicle id="b.12" speed="10.485639" pos="41.099302" lane="out_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="a.44" speed="11.097938" pos="174.208270" lane="out_0"/>
        <vehicle id="a.45" speed="10.973127" pos="153.560037" lane="out_0"/>
        <vehicle id="a.46" speed="11.326931" pos="132.013609" lane="out_0"/>
        <vehicle id="a.47" speed="12.570456" pos="108.589207" lane="out_0"/>
        <vehicle id="a.48" speed="9.739608" pos="30.778902" lane="out_0"/>
        <vehicle id="a.49" speed="8.078766" pos="11.768845" lane="out_0"/>
        <vehicle id="a.50" speed="6.282854" pos="7.510145" lane=":J_0_0"/>
        <vehicle id="a.51" speed="5.694082" pos="291.327321" lane="in_0"/>
        <vehicle id="a.52" speed="9.710081" pos="269.638110" lane="in_0"/>
        <vehicle id="a.53" speed="13.567169" pos="247.663214" lane="in_0"/>
        <vehicle id="a.54" speed="14.288216" pos="213.377423" lane="in_0"/>
        <vehicle id="a.55" speed="14.268490" pos="176.425586" lane="in_0"/>
        <vehicle id="a.56" speed="13.669074" pos="128.158072" lane="in_0"/>
        <vehicle id="a.57" speed="12.571920" pos="89.139842" lane="in_0"/>
        <vehicle id="a.58" speed="10.806850" pos="36.318195" lane="in_0"/>
        <vehicle id="b.12" speed="12.164800" pos="53.264103" lane="out_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="a.44" speed="10.891581" pos="185.099851" lane="out_0"/>
        <vehicle id="a.45" speed="11.080337" pos="164.640374" lane="out_0"/>
        <vehicle id="a.46" speed="10.717891" pos="142.731500" lane="out_0"/>
        <vehicle id="a.47" speed="12.359298" pos="120.948505" lane="out_0"/>
        <vehicle id="a.48" speed="11.055478" pos="41.834380" lane="out_0"/>
        <vehicle id="a.49" speed="9.227584" pos="20.996429" lane="out_0"/>
        <vehicle id="a.50" speed="8.396076" pos="3.406221" lane="out_0"/>
        <vehicle id="a.51" speed="6.472624" pos="297.799946" lane="in_0"/>
        <vehicle id="a.52" speed="9.146642" pos="278.784753" lane="in_0"/>
        <vehicle id="a.53" speed="11.193415" pos="258.856629" lane="in_0"/>
        <vehicle id="a.54" speed="13.972196" pos="227.349620" lane="in_0"/>
        <vehicle id="a.55" speed="14.662180" pos="191.087766" lane="in_0"/>
        <vehicle id="a.56" speed="12.978015" pos="141.136087" lane="in_0"/>
        <vehicle id="a.57" speed="12.514620" pos="101.654462" lane="in_0"/>
        <vehicle id="a.58" speed="13.052139" pos="49.370334" lane="in_0"/>
        <vehicle id="b.12" speed="14.302280" pos="67.566383" lane="out_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="a.44" speed="11.602813" pos="196.702664" lane="out_0"/>
        <vehicle id="a.45" speed="10.476063" pos="175.116437" lane="out_0"/>
        <vehicle id="a.46" speed="11.258720" pos="153.990220" lane="out_0"/>
        <vehicle id="a.47" speed="11.016913" pos="131.965417" lane="out_0"/>
        <vehicle id="a.48" speed="11.537278" pos="53.371658" lane="out_0"/>
        <vehicle id="a.49" speed="11.570789" pos="32.567218" lane="out_0"/>
        <vehicle id="a.50" speed="8.949290" pos="12.355511" lane="out_0"/>
        <vehicle id="a.51" speed="8.367870" pos="6.167816" lane=":J_0_0"/>
        <vehicle id="a.52" speed="8.711030" pos="287.495783" lane="in_0"/>
        <vehicle id="a.53" speed="9.692852" pos="268.549481" lane="in_0"/>
        <vehicle id="a.54" speed="13.108642" pos="240.458262" lane="in_0"/>
        <vehicle id="a.55" speed="14.647203" pos="205.734970" lane="in_0"/>
        <vehicle id="a.56" speed="13.624341" pos="154.760428" lane="in_0"/>
        <vehicle id="a.57" speed="13.623627" pos="115.278089" lane="in_0"/>
        <vehicle id="a.58" speed="12.812075" pos="62.182409" lane="in_0"/>
        <vehicle id="a.59" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.12" speed="15.761180" pos="83.327563" lane="out_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="a.44" speed="11.914613" pos="208.617278" lane="out_0"/>
        <vehicle id="a.45" speed="11.596069" pos="186.712506" lane="out_0"/>
        <vehicle id="a.46" speed="11.406486" pos="165.396706" lane="out_0"/>
        <vehicle id="a.47" speed="11.838049" pos="143.803466" lane="out_0"/>
        <vehicle id="a.48" speed="12.172247" pos="65.543905" lane="out_0"/>
        <vehicle id="a.49" speed="11.427969" pos="43.995187" lane="out_0"/>
        <vehicle id="a.50" speed="10.580431" pos="22.935943" lane="out_0"/>
        <vehicle id="a.51" speed="8.068477" pos="1.736292" lane="out_0"/>
        <vehicle id="a.52" speed="9.456422" pos="296.952205" lane="in_0"/>
        <vehicle id="a.53" speed="8.537228" pos="277.086708" lane="in_0"/>
        <vehicle id="a.54" speed="12.521160" pos="252.979422" lane="in_0"/>
        <vehicle id="a.55" speed="14.128086" pos="219.863056" lane="in_0"/>
        <vehicle id="a.56" speed="13.961588" pos="168.722016" lane="in_0"/>
        <vehicle id="a.57" speed="13.097734" pos="128.375823" lane="in_0"/>
        <vehicle id="a.58" speed="13.438656" pos="75.621065" lane="in_0"/>
        <vehicle id="a.59" speed="1.461825" pos="6.561825" lane="in_0"/>
        <vehicle id="b.12" speed="15.637599" pos="98.965162" lane="out_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="a.45" speed="12.627038" pos="199.339544" lane="out_0"/>
        <vehicle id="a.46" speed="11.983307" pos="177.380014" lane="out_0"/>
        <vehicle id="a.47" speed="11.003845" pos="154.807311" lane="out_0"/>
        <vehicle id="a.48" speed="11.457415" pos="77.001320" lane="out_0"/>
        <vehicle id="a.49" speed="11.828779" pos="55.823966" lane="out_0"/>
        <vehicle id="a.50" speed="10.944409" pos="33.880352" lane="out_0"/>
        <vehicle id="a.51" speed="10.664950" pos="12.401242" lane="out_0"/>
        <vehicle id="a.52" speed="7.263926" pos="4.216131" lane=":J_0_0"/>
        <vehicle id="a.53" speed="9.397988" pos="286.484697" lane="in_0"/>
        <vehicle id="a.54" speed="10.536955" pos="263.516378" lane="in_0"/>
        <vehicle id="a.55" speed="13.902472" pos="233.765528" lane="in_0"/>
        <vehicle id="a.56" speed="13.008810" pos="181.730826" lane="in_0"/>
        <vehicle id="a.57" speed="12.632592" pos="141.008415" lane="in_0"/>
        <vehicle id="a.58" speed="12.518011" pos="88.139077" lane="in_0"/>
        <vehicle id="a.59" speed="3.005829" pos="9.567653" lane="in_0"/>
        <vehicle id="b.12" speed="14.861021" pos="113.826183" lane="out_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="a.45" speed="14.370858" pos="213.710402" lane="out_0"/>
        <vehicle id="a.46" speed="12.681577" pos="190.061591" lane="out_0"/>
        <vehicle id="a.47" speed="11.894616" pos="166.701927" lane="out_0"/>
        <vehicle id="a.48" speed="11.235553" pos="88.236873" lane="out_0"/>
        <vehicle id="a.49" speed="11.771895" pos="67.595861" lane="out_0"/>
        <vehicle id="a.50" speed="12.167190" pos="46.047542" lane="out_0"/>
        <vehicle id="a.51" speed="11.395608" pos="23.796850" lane="out_0"/>
        <vehicle id="a.52" speed="6.821190" pos="11.037321" lane=":J_0_0"/>
        <vehicle id="a.53" speed="8.611812" pos="295.096509" lane="in_0"/>
        <vehicle id="a.54" speed="10.203200" pos="273.719578" lane="in_0"/>
        <vehicle id="a.55" speed="13.757137" pos="247.522665" lane="in_0"/>
        <vehicle id="a.56" speed="13.871311" pos="195.602137" lane="in_0"/>
        <vehicle id="a.57" speed="13.595194" pos="154.603610" lane="in_0"/>
        <vehicle id="a.58" speed="12.978675" pos="101.117752" lane="in_0"/>
        <vehicle id="a.59" speed="5.299930" pos="14.867583" lane="in_0"/>
        <vehicle id="a.60" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.12" speed="14.622423" pos="128.448606" lane="out_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="a.46" speed="12.471093" pos="202.532684" lane="out_0"/>
        <vehicle id="a.47" speed="12.946607" pos="179.648535" lane="out_0"/>
        <vehicle id="a.48" speed="11.931608" pos="100.168482" lane="out_0"/>
        <vehicle id="a.49" speed="10.985446" pos="78.581307" lane="out_0"/>
        <vehicle id="a.50" speed="11.253510" pos="57.301052" lane="out_0"/>
        <vehicle id="a.51" speed="11.967286" pos="35.764135" lane="out_0"/>
        <vehicle id="a.52" speed="7.318889" pos="5.856210" lane="out_0"/>
        <vehicle id="a.53" speed="7.051350" pos="2.147859" lane=":J_0_0"/>
        <vehicle id="a.54" speed="10.147283" pos="283.866861" lane="in_0"/>
        <vehicle id="a.55" speed="12.704609" pos="260.227274" lane="in_0"/>
        <vehicle id="a.56" speed="13.986819" pos="209.588956" lane="in_0"/>
        <vehicle id="a.57" speed="12.941830" pos="167.545440" lane="in_0"/>
        <vehicle id="a.58" speed="12.391249" pos="113.509001" lane="in_0"/>
        <vehicle id="a.59" speed="7.348498" pos="22.216081" lane="in_0"/>
        <vehicle id="a.60" speed="2.002329" pos="7.102329" lane="in_0"/>
        <vehicle id="b.12" speed="14.686739" pos="143.135345" lane="out_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="a.46" speed="12.748692" pos="215.281376" lane="out_0"/>
        <vehicle id="a.47" speed="12.167147" pos="191.815682" lane="out_0"/>
        <vehicle id="a.48" speed="11.803723" pos="111.972205" lane="out_0"/>
        <vehicle id="a.49" speed="11.907854" pos="90.489161" lane="out_0"/>
        <vehicle id="a.50" speed="11.373105" pos="68.674158" lane="out_0"/>
        <vehicle id="a.51" speed="12.085747" pos="47.849883" lane="out_0"/>
        <vehicle id="a.52" speed="9.298341" pos="15.154551" lane="out_0"/>
        <vehicle id="a.53" speed="7.972413" pos="10.120272" lane=":J_0_0"/>
        <vehicle id="a.54" speed="7.910174" pos="291.777035" lane="in_0"/>
        <vehicle id="a.55" speed="10.960739" pos="271.188012" lane="in_0"/>
        <vehicle id="a.56" speed="13.763569" pos="223.352525" lane="in_0"/>
        <vehicle id="a.57" speed="12.352850" pos="179.898290" lane="in_0"/>
        <vehicle id="a.58" speed="12.719900" pos="126.228901" lane="in_0"/>
        <vehicle id="a.59" speed="9.268891" pos="31.484973" lane="in_0"/>
        <vehicle id="a.60" speed="3.690123" pos="10.792452" lane="in_0"/>
        <vehicle id="b.12" speed="14.959339" pos="158.094684" lane="out_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="a.47" speed="12.114464" pos="203.930147" lane="out_0"/>
        <vehicle id="a.48" speed="11.066071" pos="123.038276" lane="out_0"/>
        <vehicle id="a.49" speed="11.055608" pos="101.544768" lane="out_0"/>
        <vehicle id="a.50" speed="11.556816" pos="80.230973" lane="out_0"/>
        <vehicle id="a.51" speed="11.572146" pos="59.422029" lane="out_0"/>
        <vehicle id="a.52" speed="10.999145" pos="26.153695" lane="out_0"/>
        <vehicle id="a.53" speed="7.113940" pos="4.734212" lane="out_0"/>
        <vehicle id="a.54" speed="8.162019" pos="299.939054" lane="in_0"/>
        <vehicle id="a.55" speed="9.941130" pos="281.129143" lane="in_0"/>
        <vehicle id="a.56" speed="13.945388" pos="237.297913" lane="in_0"/>
        <vehicle id="a.57" speed="13.425794" pos="193.324085" lane="in_0"/>
        <vehicle id="a.58" speed="12.898872" pos="139.127773" lane="in_0"/>
        <vehicle id="a.59" speed="11.496302" pos="42.981275" lane="in_0"/>
        <vehicle id="a.60" speed="5.951810" pos="16.744262" lane="in_0"/>
        <vehicle id="a.61" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.12" speed="14.656114" pos="172.750799" lane="out_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="a.47" speed="12.446019" pos="216.376165" lane="out_0"/>
        <vehicle id="a.48" speed="12.121520" pos="135.159795" lane="out_0"/>
        <vehicle id="a.49" speed="10.865584" pos="112.410352" lane="out_0"/>
        <vehicle id="a.50" speed="11.808912" pos="92.039885" lane="out_0"/>
        <vehicle id="a.51" speed="10.879667" pos="70.301696" lane="out_0"/>
        <vehicle id="a.52" speed="12.622114" pos="38.775809" lane="out_0"/>
        <vehicle id="a.53" speed="9.042043" pos="13.776255" lane="out_0"/>
        <vehicle id="a.54" speed="7.335374" pos="7.274428" lane=":J_0_0"/>
        <vehicle id="a.55" speed="9.083945" pos="290.213088" lane="in_0"/>
        <vehicle id="a.56" speed="12.986225" pos="250.284138" lane="in_0"/>
        <vehicle id="a.57" speed="12.984619" pos="206.308704" lane="in_0"/>
        <vehicle id="a.58" speed="12.512988" pos="151.640761" lane="in_0"/>
        <vehicle id="a.59" speed="12.943826" pos="55.925101" lane="in_0"/>
        <vehicle id="a.60" speed="8.047202" pos="24.791464" lane="in_0"/>
        <vehicle id="a.61" speed="1.866957" pos="6.966957" lane="in_0"/>
        <vehicle id="b.12" speed="14.417199" pos="187.167998" lane="out_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="a.48" speed="11.914585" pos="147.074380" lane="out_0"/>
        <vehicle id="a.49" speed="11.822769" pos="124.233121" lane="out_0"/>
        <vehicle id="a.50" speed="10.553035" pos="102.592920" lane="out_0"/>
        <vehicle id="a.51" speed="11.771339" pos="82.073035" lane="out_0"/>
        <vehicle id="a.52" speed="11.895440" pos="50.671249" lane="out_0"/>
        <vehicle id="a.53" speed="11.358712" pos="25.134967" lane="out_0"/>
        <vehicle id="a.54" speed="7.188230" pos="1.962658" lane="out_0"/>
        <vehicle id="a.55" speed="8.168965" pos="298.382053" lane="in_0"/>
        <vehicle id="a.56" speed="13.786399" pos="264.070537" lane="in_0"/>
        <vehicle id="a.57" speed="12.529078" pos="218.837782" lane="in_0"/>
        <vehicle id="a.58" speed="12.326433" pos="163.967194" lane="in_0"/>
        <vehicle id="a.59" speed="14.730250" pos="70.655352" lane="in_0"/>
        <vehicle id="a.60" speed="10.511188" pos="35.302653" lane="in_0"/>
        <vehicle id="a.61" speed="4.061538" pos="11.028495" lane="in_0"/>
        <vehicle id="b.12" speed="13.861754" pos="201.029752" lane="out_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="a.48" speed="11.929169" pos="159.003549" lane="out_0"/>
        <vehicle id="a.49" speed="10.927170" pos="135.160291" lane="out_0"/>
        <vehicle id="a.50" speed="11.723467" pos="114.316388" lane="out_0"/>
        <vehicle id="a.51" speed="10.408589" pos="92.481624" lane="out_0"/>
        <vehicle id="a.52" speed="12.356061" pos="63.027309" lane="out_0"/>
        <vehicle id="a.53" speed="13.202383" pos="38.337350" lane="out_0"/>
        <vehicle id="a.54" speed="8.494466" pos="10.457124" lane="out_0"/>
        <vehicle id="a.55" speed="7.314735" pos="5.696788" lane=":J_0_0"/>
        <vehicle id="a.56" speed="14.044741" pos="278.115278" lane="in_0"/>
        <vehicle id="a.57" speed="13.399944" pos="232.237726" lane="in_0"/>
        <vehicle id="a.58" speed="12.931728" pos="176.898922" lane="in_0"/>
        <vehicle id="a.59" speed="15.744270" pos="86.399622" lane="in_0"/>
        <vehicle id="a.60" speed="12.139736" pos="47.442388" lane="in_0"/>
        <vehicle id="a.61" speed="6.246107" pos="17.274602" lane="in_0"/>
        <vehicle id="a.62" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.12" speed="15.198376" pos="216.228128" lane="out_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="a.48" speed="11.455691" pos="170.459241" lane="out_0"/>
        <vehicle id="a.49" speed="11.734298" pos="146.894589" lane="out_0"/>
        <vehicle id="a.50" speed="11.220696" pos="125.537084" lane="out_0"/>
        <vehicle id="a.51" speed="11.667087" pos="104.148711" lane="out_0"/>
        <vehicle id="a.52" speed="12.189550" pos="75.216860" lane="out_0"/>
        <vehicle id="a.53" speed="13.671358" pos="52.008707" lane="out_0"/>
        <vehicle id="a.54" speed="10.279310" pos="20.736434" lane="out_0"/>
        <vehicle id="a.55" speed="7.660327" pos="0.857115" lane="out_0"/>
        <vehicle id="a.56" speed="10.883973" pos="288.999251" lane="in_0"/>
        <vehicle id="a.57" speed="13.530363" pos="245.768089" lane="in_0"/>
        <vehicle id="a.58" speed="12.859096" pos="189.758018" lane="in_0"/>
        <vehicle id="a.59" speed="16.104523" pos="102.504145" lane="in_0"/>
        <vehicle id="a.60" speed="13.478046" pos="60.920434" lane="in_0"/>
        <vehicle id="a.61" speed="8.544505" pos="25.819107" lane="in_0"/>
        <vehicle id="a.62" speed="2.482923" pos="7.582923" lane="in_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="a.48" speed="10.943047" pos="181.402288" lane="out_0"/>
        <vehicle id="a.49" speed="12.121403" pos="159.015992" lane="out_0"/>
        <vehicle id="a.50" speed="11.474867" pos="137.011951" lane="out_0"/>
        <vehicle id="a.51" speed="11.400628" pos="115.549339" lane="out_0"/>
        <vehicle id="a.52" speed="12.428212" pos="87.645072" lane="out_0"/>
        <vehicle id="a.53" speed="13.095775" pos="65.104483" lane="out_0"/>
        <vehicle id="a.54" speed="11.815176" pos="32.551610" lane="out_0"/>
        <vehicle id="a.55" speed="9.412009" pos="10.269124" lane="out_0"/>
        <vehicle id="a.56" speed="10.426510" pos="299.425761" lane="in_0"/>
        <vehicle id="a.57" speed="12.876997" pos="258.645086" lane="in_0"/>
        <vehicle id="a.58" speed="12.751531" pos="202.509549" lane="in_0"/>
        <vehicle id="a.59" speed="16.592831" pos="119.096976" lane="in_0"/>
        <vehicle id="a.60" speed="13.974617" pos="74.895051" lane="in_0"/>
        <vehicle id="a.61" speed="10.530096" pos="36.349203" lane="in_0"/>
        <vehicle id="a.62" speed="5.024953" pos="12.607875" lane="in_0"/>
        <vehicle id="a.63" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="a.48" speed="10.884524" pos="192.286812" lane="out_0"/>
        <vehicle id="a.49" speed="11.932468" pos="170.948460" lane="out_0"/>
        <vehicle id="a.50" speed="11.618777" pos="148.630728" lane="out_0"/>
        <vehicle id="a.51" speed="12.079550" pos="127.628889" lane="out_0"/>
        <vehicle id="a.52" speed="12.671499" pos="100.316571" lane="out_0"/>
        <vehicle id="a.53" speed="12.128122" pos="77.232605" lane="out_0"/>
        <vehicle id="a.54" speed="13.849086" pos="46.400696" lane="out_0"/>
        <vehicle id="a.55" speed="11.627224" pos="21.896348" lane="out_0"/>
        <vehicle id="a.56" speed="7.413799" pos="6.839560" lane=":J_0_0"/>
        <vehicle id="a.57" speed="13.252062" pos="271.897147" lane="in_0"/>
        <vehicle id="a.58" speed="12.473178" pos="214.982727" lane="in_0"/>
        <vehicle id="a.59" speed="16.016880" pos="135.113856" lane="in_0"/>
        <vehicle id="a.60" speed="12.733840" pos="87.628891" lane="in_0"/>
        <vehicle id="a.61" speed="11.161721" pos="47.510924" lane="in_0"/>
        <vehicle id="a.62" speed="6.765773" pos="19.373648" lane="in_0"/>
        <vehicle id="a.63" speed="0.510492" pos="5.610492" lane="in_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="a.48" speed="11.172267" pos="203.459079" lane="out_0"/>
        <vehicle id="a.49" speed="10.970119" pos="181.918579" lane="out_0"/>
        <vehicle id="a.50" speed="12.340115" pos="160.970843" lane="out_0"/>
        <vehicle id="a.51" speed="11.085971" pos="138.714860" lane="out_0"/>
        <vehicle id="a.52" speed="11.882380" pos="112.198950" lane="out_0"/>
        <vehicle id="a.53" speed="12.627709" pos="89.860314" lane="out_0"/>
        <vehicle id="a.54" speed="13.407566" pos="59.808263" lane="out_0"/>
        <vehicle id="a.55" speed="13.134573" pos="35.030921" lane="out_0"/>
        <vehicle id="a.56" speed="7.574520" pos="1.914079" lane="out_0"/>
        <vehicle id="a.57" speed="12.602450" pos="284.499597" lane="in_0"/>
        <vehicle id="a.58" speed="13.493899" pos="228.476626" lane="in_0"/>
        <vehicle id="a.59" speed="16.966010" pos="152.079866" lane="in_0"/>
        <vehicle id="a.60" speed="13.449791" pos="101.078682" lane="in_0"/>
        <vehicle id="a.61" speed="11.468305" pos="58.979230" lane="in_0"/>
        <vehicle id="a.62" speed="8.662347" pos="28.035995" lane="in_0"/>
        <vehicle id="a.63" speed="2.350481" pos="7.960973" lane="in_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="a.48" speed="12.012645" pos="215.471723" lane="out_0"/>
        <vehicle id="a.49" speed="10.831856" pos="192.750435" lane="out_0"/>
        <vehicle id="a.50" speed="10.948621" pos="171.919464" lane="out_0"/>
        <vehicle id="a.51" speed="12.373457" pos="151.088318" lane="out_0"/>
        <vehicle id="a.52" speed="13.001593" pos="125.200543" lane="out_0"/>
        <vehicle id="a.53" speed="12.739314" pos="102.599628" lane="out_0"/>
        <vehicle id="a.54" speed="13.518408" pos="73.326671" lane="out_0"/>
        <vehicle id="a.55" speed="13.796762" pos="48.827683" lane="out_0"/>
        <vehicle id="a.56" speed="9.004126" pos="10.918205" lane="out_0"/>
        <vehicle id="a.57" speed="11.854635" pos="296.354232" lane="in_0"/>
        <vehicle id="a.58" speed="13.432614" pos="241.909240" lane="in_0"/>
        <vehicle id="a.59" speed="16.262668" pos="168.342534" lane="in_0"/>
        <vehicle id="a.60" speed="12.957635" pos="114.036318" lane="in_0"/>
        <vehicle id="a.61" speed="11.126601" pos="70.105831" lane="in_0"/>
        <vehicle id="a.62" speed="9.905159" pos="37.941154" lane="in_0"/>
        <vehicle id="a.63" speed="4.656834" pos="12.617807" lane="in_0"/>
        <vehicle id="a.64" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="a.49" speed="11.672263" pos="204.422698" lane="out_0"/>
        <vehicle id="a.50" speed="11.112386" pos="183.031851" lane="out_0"/>
        <vehicle id="a.51" speed="10.882634" pos="161.970952" lane="out_0"/>
        <vehicle id="a.52" speed="12.419426" pos="137.619968" lane="out_0"/>
        <vehicle id="a.53" speed="12.540538" pos="115.140166" lane="out_0"/>
        <vehicle id="a.54" speed="14.173469" pos="87.500140" lane="out_0"/>
        <vehicle id="a.55" speed="13.426071" pos="62.253754" lane="out_0"/>
        <vehicle id="a.56" speed="11.518443" pos="22.436648" lane="out_0"/>
        <vehicle id="a.57" speed="7.354635" pos="3.708867" lane=":J_0_0"/>
        <vehicle id="a.58" speed="13.543431" pos="255.452671" lane="in_0"/>
        <vehicle id="a.59" speed="15.734782" pos="184.077316" lane="in_0"/>
        <vehicle id="a.60" speed="12.963120" pos="126.999438" lane="in_0"/>
        <vehicle id="a.61" speed="10.876797" pos="80.982628" lane="in_0"/>
        <vehicle id="a.62" speed="9.384662" pos="47.325816" lane="in_0"/>
        <vehicle id="a.63" speed="7.121998" pos="19.739805" lane="in_0"/>
        <vehicle id="a.64" speed="0.110517" pos="5.210517" lane="in_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="a.49" speed="11.929922" pos="216.352621" lane="out_0"/>
        <vehicle id="a.50" speed="12.099102" pos="195.130953" lane="out_0"/>
        <vehicle id="a.51" speed="11.846434" pos="173.817386" lane="out_0"/>
        <vehicle id="a.52" speed="12.144889" pos="149.764857" lane="out_0"/>
        <vehicle id="a.53" speed="12.678021" pos="127.818186" lane="out_0"/>
        <vehicle id="a.54" speed="13.390913" pos="100.891053" lane="out_0"/>
        <vehicle id="a.55" speed="15.043466" pos="77.297220" lane="out_0"/>
        <vehicle id="a.56" speed="13.390708" pos="35.827356" lane="out_0"/>
        <vehicle id="a.57" speed="6.637051" pos="10.345919" lane=":J_0_0"/>
        <vehicle id="a.58" speed="13.458589" pos="268.911260" lane="in_0"/>
        <vehicle id="a.59" speed="16.786162" pos="200.863478" lane="in_0"/>
        <vehicle id="a.60" speed="14.000747" pos="141.000184" lane="in_0"/>
        <vehicle id="a.61" speed="10.880964" pos="91.863592" lane="in_0"/>
        <vehicle id="a.62" speed="9.652744" pos="56.978561" lane="in_0"/>
        <vehicle id="a.63" speed="8.562473" pos="28.302278" lane="in_0"/>
        <vehicle id="a.64" speed="2.551194" pos="7.761711" lane="in_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="a.50" speed="11.248219" pos="206.379172" lane="out_0"/>
        <vehicle id="a.51" speed="12.436830" pos="186.254215" lane="out_0"/>
        <vehicle id="a.52" speed="12.956382" pos="162.721239" lane="out_0"/>
        <vehicle id="a.53" speed="11.708002" pos="139.526188" lane="out_0"/>
        <vehicle id="a.54" speed="13.635353" pos="114.526407" lane="out_0"/>
        <vehicle id="a.55" speed="13.592683" pos="90.889903" lane="out_0"/>
        <vehicle id="a.56" speed="13.995193" pos="49.822549" lane="out_0"/>
        <vehicle id="a.57" speed="7.344705" pos="5.190623" lane="out_0"/>
        <vehicle id="a.58" speed="12.959327" pos="281.870587" lane="in_0"/>
        <vehicle id="a.59" speed="16.525740" pos="217.389219" lane="in_0"/>
        <vehicle id="a.60" speed="13.880750" pos="154.880934" lane="in_0"/>
        <vehicle id="a.61" speed="11.595798" pos="103.459389" lane="in_0"/>
        <vehicle id="a.62" speed="10.207364" pos="67.185925" lane="in_0"/>
        <vehicle id="a.63" speed="10.645889" pos="38.948168" lane="in_0"/>
        <vehicle id="a.64" speed="4.890888" pos="12.652599" lane="in_0"/>
        <vehicle id="a.65" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="a.51" speed="10.529825" pos="196.784040" lane="out_0"/>
        <vehicle id="a.52" speed="12.782434" pos="175.503673" lane="out_0"/>
        <vehicle id="a.53" speed="13.256380" pos="152.782568" lane="out_0"/>
        <vehicle id="a.54" speed="12.384756" pos="126.911162" lane="out_0"/>
        <vehicle id="a.55" speed="14.081097" pos="104.971000" lane="out_0"/>
        <vehicle id="a.56" speed="13.524283" pos="63.346832" lane="out_0"/>
        <vehicle id="a.57" speed="8.904321" pos="14.094944" lane="out_0"/>
        <vehicle id="a.58" speed="11.168279" pos="293.038866" lane="in_0"/>
        <vehicle id="a.59" speed="15.936132" pos="233.325350" lane="in_0"/>
        <vehicle id="a.60" speed="12.867945" pos="167.748879" lane="in_0"/>
        <vehicle id="a.61" speed="11.347761" pos="114.807151" lane="in_0"/>
        <vehicle id="a.62" speed="9.752945" pos="76.938870" lane="in_0"/>
        <vehicle id="a.63" speed="12.709288" pos="51.657456" lane="in_0"/>
        <vehicle id="a.64" speed="6.862049" pos="19.514648" lane="in_0"/>
        <vehicle id="a.65" speed="0.383782" pos="5.483782" lane="in_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="a.51" speed="12.543948" pos="209.327988" lane="out_0"/>
        <vehicle id="a.52" speed="10.702061" pos="186.205734" lane="out_0"/>
        <vehicle id="a.53" speed="13.023044" pos="165.805612" lane="out_0"/>
        <vehicle id="a.54" speed="13.526369" pos="140.437531" lane="out_0"/>
        <vehicle id="a.55" speed="12.269937" pos="117.240937" lane="out_0"/>
        <vehicle id="a.56" speed="13.679972" pos="77.026804" lane="out_0"/>
        <vehicle id="a.57" speed="10.599431" pos="24.694375" lane="out_0"/>
        <vehicle id="a.58" speed="6.878720" pos="299.917586" lane="in_0"/>
        <vehicle id="a.59" speed="15.716293" pos="249.041643" lane="in_0"/>
        <vehicle id="a.60" speed="13.070762" pos="180.819641" lane="in_0"/>
        <vehicle id="a.61" speed="10.745766" pos="125.552917" lane="in_0"/>
        <vehicle id="a.62" speed="9.495020" pos="86.433891" lane="in_0"/>
        <vehicle id="a.63" speed="12.010980" pos="63.668436" lane="in_0"/>
        <vehicle id="a.64" speed="8.551084" pos="28.065733" lane="in_0"/>
        <vehicle id="a.65" speed="2.726680" pos="8.210462" lane="in_0"/>
        <vehicle id="b.13" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="a.52" speed="12.139871" pos="198.345605" lane="out_0"/>
        <vehicle id="a.53" speed="10.526182" pos="176.331794" lane="out_0"/>
        <vehicle id="a.54" speed="14.143395" pos="154.580926" lane="out_0"/>
        <vehicle id="a.55" speed="13.348160" pos="130.589097" lane="out_0"/>
        <vehicle id="a.56" speed="12.999072" pos="90.025877" lane="out_0"/>
        <vehicle id="a.57" speed="12.065647" pos="36.760022" lane="out_0"/>
        <vehicle id="a.58" speed="7.191137" pos="7.108723" lane=":J_0_0"/>
        <vehicle id="a.59" speed="16.837412" pos="265.879055" lane="in_0"/>
        <vehicle id="a.60" speed="13.380462" pos="194.200103" lane="in_0"/>
        <vehicle id="a.61" speed="11.523771" pos="137.076688" lane="in_0"/>
        <vehicle id="a.62" speed="9.393468" pos="95.827359" lane="in_0"/>
        <vehicle id="a.63" speed="10.540706" pos="74.209142" lane="in_0"/>
        <vehicle id="a.64" speed="10.902125" pos="38.967858" lane="in_0"/>
        <vehicle id="a.65" speed="4.326087" pos="12.536549" lane="in_0"/>
        <vehicle id="b.13" speed="1.614420" pos="6.714420" lane="out_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="a.52" speed="11.855543" pos="210.201149" lane="out_0"/>
        <vehicle id="a.53" speed="12.236805" pos="188.568598" lane="out_0"/>
        <vehicle id="a.54" speed="10.807744" pos="165.388670" lane="out_0"/>
        <vehicle id="a.55" speed="14.077873" pos="144.666970" lane="out_0"/>
        <vehicle id="a.56" speed="13.526205" pos="103.552081" lane="out_0"/>
        <vehicle id="a.57" speed="13.550677" pos="50.310700" lane="out_0"/>
        <vehicle id="a.58" speed="3.389073" pos="10.497796" lane=":J_0_0"/>
        <vehicle id="a.59" speed="14.896136" pos="280.775191" lane="in_0"/>
        <vehicle id="a.60" speed="13.424730" pos="207.624833" lane="in_0"/>
        <vehicle id="a.61" speed="11.487661" pos="148.564349" lane="in_0"/>
        <vehicle id="a.62" speed="9.638294" pos="105.465653" lane="in_0"/>
        <vehicle id="a.63" speed="10.771867" pos="84.981009" lane="in_0"/>
        <vehicle id="a.64" speed="11.634388" pos="50.602246" lane="in_0"/>
        <vehicle id="a.65" speed="5.693291" pos="18.229839" lane="in_0"/>
        <vehicle id="b.13" speed="4.091435" pos="10.805856" lane="out_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="a.53" speed="12.504805" pos="201.073403" lane="out_0"/>
        <vehicle id="a.54" speed="12.780433" pos="178.169103" lane="out_0"/>
        <vehicle id="a.55" speed="11.233150" pos="155.900120" lane="out_0"/>
        <vehicle id="a.56" speed="12.872293" pos="116.424375" lane="out_0"/>
        <vehicle id="a.57" speed="12.489544" pos="62.800243" lane="out_0"/>
        <vehicle id="a.58" speed="3.698873" pos="1.696669" lane="out_0"/>
        <vehicle id="a.59" speed="11.839955" pos="292.615146" lane="in_0"/>
        <vehicle id="a.60" speed="13.407542" pos="221.032375" lane="in_0"/>
        <vehicle id="a.61" speed="11.671126" pos="160.235475" lane="in_0"/>
        <vehicle id="a.62" speed="10.591201" pos="116.056854" lane="in_0"/>
        <vehicle id="a.63" speed="9.874765" pos="94.855775" lane="in_0"/>
        <vehicle id="a.64" speed="12.460449" pos="63.062695" lane="in_0"/>
        <vehicle id="a.65" speed="8.127860" pos="26.357699" lane="in_0"/>
        <vehicle id="b.13" speed="6.672005" pos="17.477861" lane="out_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="a.53" speed="13.475856" pos="214.549258" lane="out_0"/>
        <vehicle id="a.54" speed="12.772055" pos="190.941158" lane="out_0"/>
        <vehicle id="a.55" speed="13.401548" pos="169.301669" lane="out_0"/>
        <vehicle id="a.56" speed="13.501712" pos="129.926086" lane="out_0"/>
        <vehicle id="a.57" speed="12.999149" pos="75.799393" lane="out_0"/>
        <vehicle id="a.58" speed="5.895559" pos="7.592229" lane="out_0"/>
        <vehicle id="a.59" speed="8.072574" pos="0.687720" lane=":J_0_0"/>
        <vehicle id="a.60" speed="12.831271" pos="233.863646" lane="in_0"/>
        <vehicle id="a.61" speed="11.633484" pos="171.868959" lane="in_0"/>
        <vehicle id="a.62" speed="10.610686" pos="126.667540" lane="in_0"/>
        <vehicle id="a.63" speed="11.563204" pos="106.418979" lane="in_0"/>
        <vehicle id="a.64" speed="11.659307" pos="74.722002" lane="in_0"/>
        <vehicle id="a.65" speed="10.506991" pos="36.864690" lane="in_0"/>
        <vehicle id="b.13" speed="8.105856" pos="25.583716" lane="out_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="a.54" speed="13.233913" pos="204.175071" lane="out_0"/>
        <vehicle id="a.55" speed="12.551483" pos="181.853152" lane="out_0"/>
        <vehicle id="a.56" speed="13.090322" pos="143.016408" lane="out_0"/>
        <vehicle id="a.57" speed="12.680348" pos="88.479741" lane="out_0"/>
        <vehicle id="a.58" speed="7.512645" pos="15.104874" lane="out_0"/>
        <vehicle id="a.59" speed="8.122264" pos="8.809984" lane=":J_0_0"/>
        <vehicle id="a.60" speed="13.513409" pos="247.377055" lane="in_0"/>
        <vehicle id="a.61" speed="11.049194" pos="182.918153" lane="in_0"/>
        <vehicle id="a.62" speed="9.702926" pos="136.370467" lane="in_0"/>
        <vehicle id="a.63" speed="10.035557" pos="116.454535" lane="in_0"/>
        <vehicle id="a.64" speed="12.860699" pos="87.582700" lane="in_0"/>
        <vehicle id="a.65" speed="12.926930" pos="49.791620" lane="in_0"/>
        <vehicle id="b.13" speed="10.004584" pos="35.588301" lane="out_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="a.54" speed="13.246544" pos="217.421615" lane="out_0"/>
        <vehicle id="a.55" speed="13.008314" pos="194.861466" lane="out_0"/>
        <vehicle id="a.56" speed="13.514306" pos="156.530714" lane="out_0"/>
        <vehicle id="a.57" speed="12.723075" pos="101.202816" lane="out_0"/>
        <vehicle id="a.58" speed="9.730334" pos="24.835208" lane="out_0"/>
        <vehicle id="a.59" speed="8.323391" pos="4.633376" lane="out_0"/>
        <vehicle id="a.60" speed="12.923545" pos="260.300601" lane="in_0"/>
        <vehicle id="a.61" speed="11.734506" pos="194.652659" lane="in_0"/>
        <vehicle id="a.62" speed="9.824975" pos="146.195442" lane="in_0"/>
        <vehicle id="a.63" speed="10.263227" pos="126.717762" lane="in_0"/>
        <vehicle id="a.64" speed="12.709684" pos="100.292385" lane="in_0"/>
        <vehicle id="a.65" speed="14.602235" pos="64.393854" lane="in_0"/>
        <vehicle id="b.13" speed="12.512280" pos="48.100581" lane="out_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="a.55" speed="13.098031" pos="207.959497" lane="out_0"/>
        <vehicle id="a.56" speed="13.320617" pos="169.851332" lane="out_0"/>
        <vehicle id="a.57" speed="13.580429" pos="114.783245" lane="out_0"/>
        <vehicle id="a.58" speed="11.355442" pos="36.190649" lane="out_0"/>
        <vehicle id="a.59" speed="9.903333" pos="14.536709" lane="out_0"/>
        <vehicle id="a.60" speed="13.044041" pos="273.344641" lane="in_0"/>
        <vehicle id="a.61" speed="10.774395" pos="205.427054" lane="in_0"/>
        <vehicle id="a.62" speed="10.347289" pos="156.542731" lane="in_0"/>
        <vehicle id="a.63" speed="9.537885" pos="136.255648" lane="in_0"/>
        <vehicle id="a.64" speed="11.817150" pos="112.109535" lane="in_0"/>
        <vehicle id="a.65" speed="13.717050" pos="78.110904" lane="in_0"/>
        <vehicle id="b.13" speed="14.100054" pos="62.200634" lane="out_0"/>
        <vehicle id="b.14" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="a.56" speed="14.102598" pos="183.953930" lane="out_0"/>
        <vehicle id="a.57" speed="13.171563" pos="127.954808" lane="out_0"/>
        <vehicle id="a.58" speed="13.052408" pos="49.243057" lane="out_0"/>
        <vehicle id="a.59" speed="11.757494" pos="26.294202" lane="out_0"/>
        <vehicle id="a.60" speed="13.785669" pos="287.130310" lane="in_0"/>
        <vehicle id="a.61" speed="11.304053" pos="216.731108" lane="in_0"/>
        <vehicle id="a.62" speed="9.506192" pos="166.048923" lane="in_0"/>
        <vehicle id="a.63" speed="9.904683" pos="146.160331" lane="in_0"/>
        <vehicle id="a.64" speed="11.032311" pos="123.141846" lane="in_0"/>
        <vehicle id="a.65" speed="13.753984" pos="91.864889" lane="in_0"/>
        <vehicle id="b.13" speed="15.957492" pos="78.158126" lane="out_0"/>
        <vehicle id="b.14" speed="2.534676" pos="7.634676" lane="out_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="a.56" speed="13.764283" pos="197.718213" lane="out_0"/>
        <vehicle id="a.57" speed="13.472924" pos="141.427733" lane="out_0"/>
        <vehicle id="a.58" speed="13.432967" pos="62.676024" lane="out_0"/>
        <vehicle id="a.59" speed="12.779888" pos="39.074090" lane="out_0"/>
        <vehicle id="a.60" speed="12.236020" pos="299.366331" lane="in_0"/>
        <vehicle id="a.61" speed="10.654147" pos="227.385255" lane="in_0"/>
        <vehicle id="a.62" speed="9.362422" pos="175.411345" lane="in_0"/>
        <vehicle id="a.63" speed="10.254396" pos="156.414727" lane="in_0"/>
        <vehicle id="a.64" speed="10.532461" pos="133.674307" lane="in_0"/>
        <vehicle id="a.65" speed="13.795902" pos="105.660791" lane="in_0"/>
        <vehicle id="b.13" speed="15.620708" pos="93.778834" lane="out_0"/>
        <vehicle id="b.14" speed="4.649887" pos="12.284563" lane="out_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="a.56" speed="13.335809" pos="211.054022" lane="out_0"/>
        <vehicle id="a.57" speed="12.516923" pos="153.944655" lane="out_0"/>
        <vehicle id="a.58" speed="12.450876" pos="75.126900" lane="out_0"/>
        <vehicle id="a.59" speed="13.105871" pos="52.179961" lane="out_0"/>
        <vehicle id="a.60" speed="7.736020" pos="7.102351" lane=":J_0_0"/>
        <vehicle id="a.61" speed="10.766785" pos="238.152040" lane="in_0"/>
        <vehicle id="a.62" speed="10.121996" pos="185.533341" lane="in_0"/>
        <vehicle id="a.63" speed="9.710862" pos="166.125589" lane="in_0"/>
        <vehicle id="a.64" speed="11.551230" pos="145.225537" lane="in_0"/>
        <vehicle id="a.65" speed="13.655393" pos="119.316184" lane="in_0"/>
        <vehicle id="b.13" speed="15.827439" pos="109.606274" lane="out_0"/>
        <vehicle id="b.14" speed="6.101753" pos="18.386316" lane="out_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="a.57" speed="12.825487" pos="166.770142" lane="out_0"/>
        <vehicle id="a.58" speed="13.337310" pos="88.464210" lane="out_0"/>
        <vehicle id="a.59" speed="12.917127" pos="65.097088" lane="out_0"/>
        <vehicle id="a.60" speed="6.869563" pos="1.471914" lane="out_0"/>
        <vehicle id="a.61" speed="10.660122" pos="248.812162" lane="in_0"/>
        <vehicle id="a.62" speed="10.076268" pos="195.609609" lane="in_0"/>
        <vehicle id="a.63" speed="10.440036" pos="176.565625" lane="in_0"/>
        <vehicle id="a.64" speed="9.894033" pos="155.119570" lane="in_0"/>
        <vehicle id="a.65" speed="13.667841" pos="132.984025" lane="in_0"/>
        <vehicle id="b.13" speed="15.559968" pos="125.166242" lane="out_0"/>
        <vehicle id="b.14" speed="7.864694" pos="26.251010" lane="out_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="a.57" speed="13.216889" pos="179.987031" lane="out_0"/>
        <vehicle id="a.58" speed="13.263587" pos="101.727797" lane="out_0"/>
        <vehicle id="a.59" speed="13.894957" pos="78.992045" lane="out_0"/>
        <vehicle id="a.60" speed="8.677095" pos="10.149009" lane="out_0"/>
        <vehicle id="a.61" speed="11.238304" pos="260.050466" lane="in_0"/>
        <vehicle id="a.62" speed="10.589748" pos="206.199357" lane="in_0"/>
        <vehicle id="a.63" speed="9.440482" pos="186.006106" lane="in_0"/>
        <vehicle id="a.64" speed="10.914165" pos="166.033735" lane="in_0"/>
        <vehicle id="a.65" speed="10.295994" pos="143.280019" lane="in_0"/>
        <vehicle id="b.13" speed="14.947830" pos="140.114072" lane="out_0"/>
        <vehicle id="b.14" speed="10.218534" pos="36.469544" lane="out_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="a.57" speed="12.846066" pos="192.833096" lane="out_0"/>
        <vehicle id="a.58" speed="12.375957" pos="114.103754" lane="out_0"/>
        <vehicle id="a.59" speed="13.404685" pos="92.396731" lane="out_0"/>
        <vehicle id="a.60" speed="10.801795" pos="20.950804" lane="out_0"/>
        <vehicle id="a.61" speed="11.813682" pos="271.864148" lane="in_0"/>
        <vehicle id="a.62" speed="9.960515" pos="216.159872" lane="in_0"/>
        <vehicle id="a.63" speed="11.037360" pos="197.043466" lane="in_0"/>
        <vehicle id="a.64" speed="10.438991" pos="176.472726" lane="in_0"/>
        <vehicle id="a.65" speed="11.923401" pos="155.203420" lane="in_0"/>
        <vehicle id="b.13" speed="15.733706" pos="155.847778" lane="out_0"/>
        <vehicle id="b.14" speed="12.697201" pos="49.166745" lane="out_0"/>
        <vehicle id="b.15" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="a.57" speed="13.514535" pos="206.347631" lane="out_0"/>
        <vehicle id="a.58" speed="12.558663" pos="126.662416" lane="out_0"/>
        <vehicle id="a.59" speed="12.017127" pos="104.413857" lane="out_0"/>
        <vehicle id="a.60" speed="12.277506" pos="33.228310" lane="out_0"/>
        <vehicle id="a.61" speed="10.898064" pos="282.762212" lane="in_0"/>
        <vehicle id="a.62" speed="10.328390" pos="226.488262" lane="in_0"/>
        <vehicle id="a.63" speed="9.634448" pos="206.677915" lane="in_0"/>
        <vehicle id="a.64" speed="11.251258" pos="187.723983" lane="in_0"/>
        <vehicle id="a.65" speed="11.313246" pos="166.516667" lane="in_0"/>
        <vehicle id="b.13" speed="15.454619" pos="171.302397" lane="out_0"/>
        <vehicle id="b.14" speed="14.345753" pos="63.512498" lane="out_0"/>
        <vehicle id="b.15" speed="2.247513" pos="7.347513" lane="out_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="a.57" speed="12.616601" pos="218.964232" lane="out_0"/>
        <vehicle id="a.58" speed="12.352298" pos="139.014714" lane="out_0"/>
        <vehicle id="a.59" speed="12.917267" pos="117.331125" lane="out_0"/>
        <vehicle id="a.60" speed="13.554363" pos="46.782674" lane="out_0"/>
        <vehicle id="a.61" speed="11.282376" pos="294.044588" lane="in_0"/>
        <vehicle id="a.62" speed="9.559958" pos="236.048219" lane="in_0"/>
        <vehicle id="a.63" speed="10.734109" pos="217.412024" lane="in_0"/>
        <vehicle id="a.64" speed="9.882025" pos="197.606009" lane="in_0"/>
        <vehicle id="a.65" speed="11.805966" pos="178.322633" lane="in_0"/>
        <vehicle id="b.13" speed="15.028286" pos="186.330683" lane="out_0"/>
        <vehicle id="b.14" speed="14.802189" pos="78.314687" lane="out_0"/>
        <vehicle id="b.15" speed="3.798387" pos="11.145900" lane="out_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="a.58" speed="12.956825" pos="151.971539" lane="out_0"/>
        <vehicle id="a.59" speed="12.954288" pos="130.285413" lane="out_0"/>
        <vehicle id="a.60" speed="13.619334" pos="60.402008" lane="out_0"/>
        <vehicle id="a.61" speed="6.782376" pos="0.826964" lane=":J_0_0"/>
        <vehicle id="a.62" speed="9.753476" pos="245.801695" lane="in_0"/>
        <vehicle id="a.63" speed="9.500755" pos="226.912779" lane="in_0"/>
        <vehicle id="a.64" speed="11.107599" pos="208.713608" lane="in_0"/>
        <vehicle id="a.65" speed="9.691380" pos="188.014013" lane="in_0"/>
        <vehicle id="b.13" speed="14.817972" pos="201.148655" lane="out_0"/>
        <vehicle id="b.14" speed="13.980315" pos="92.295002" lane="out_0"/>
        <vehicle id="b.15" speed="5.852454" pos="16.998353" lane="out_0"/>
        <vehicle id="b.16" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="a.58" speed="13.292974" pos="165.264513" lane="out_0"/>
        <vehicle id="a.59" speed="12.379724" pos="142.665136" lane="out_0"/>
        <vehicle id="a.60" speed="13.914010" pos="74.316018" lane="out_0"/>
        <vehicle id="a.61" speed="6.421897" pos="7.248861" lane=":J_0_0"/>
        <vehicle id="a.62" speed="10.425260" pos="256.226956" lane="in_0"/>
        <vehicle id="a.63" speed="10.251695" pos="237.164474" lane="in_0"/>
        <vehicle id="a.64" speed="9.209644" pos="217.923252" lane="in_0"/>
        <vehicle id="a.65" speed="11.639648" pos="199.653661" lane="in_0"/>
        <vehicle id="b.13" speed="15.869411" pos="217.018066" lane="out_0"/>
        <vehicle id="b.14" speed="14.845782" pos="107.140784" lane="out_0"/>
        <vehicle id="b.15" speed="8.309342" pos="25.307695" lane="out_0"/>
        <vehicle id="b.16" speed="1.753310" pos="6.853310" lane="out_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="a.58" speed="12.907235" pos="178.171747" lane="out_0"/>
        <vehicle id="a.59" speed="12.702949" pos="155.368086" lane="out_0"/>
        <vehicle id="a.60" speed="13.276071" pos="87.592088" lane="out_0"/>
        <vehicle id="a.61" speed="4.436685" pos="11.685545" lane=":J_0_0"/>
        <vehicle id="a.62" speed="10.263904" pos="266.490860" lane="in_0"/>
        <vehicle id="a.63" speed="10.489431" pos="247.653905" lane="in_0"/>
        <vehicle id="a.64" speed="9.594224" pos="227.517476" lane="in_0"/>
        <vehicle id="a.65" speed="8.770386" pos="208.424048" lane="in_0"/>
        <vehicle id="b.14" speed="14.002660" pos="121.143444" lane="out_0"/>
        <vehicle id="b.15" speed="9.676457" pos="34.984152" lane="out_0"/>
        <vehicle id="b.16" speed="3.128097" pos="9.981407" lane="out_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="a.58" speed="13.495835" pos="191.667583" lane="out_0"/>
        <vehicle id="a.59" speed="13.637758" pos="169.005844" lane="out_0"/>
        <vehicle id="a.60" speed="13.632952" pos="101.225040" lane="out_0"/>
        <vehicle id="a.61" speed="2.553285" pos="1.738830" lane="out_0"/>
        <vehicle id="a.62" speed="9.588422" pos="276.079282" lane="in_0"/>
        <vehicle id="a.63" speed="10.059089" pos="257.712994" lane="in_0"/>
        <vehicle id="a.64" speed="10.308164" pos="237.825640" lane="in_0"/>
        <vehicle id="a.65" speed="9.562469" pos="217.986517" lane="in_0"/>
        <vehicle id="b.14" speed="13.925940" pos="135.069384" lane="out_0"/>
        <vehicle id="b.15" speed="11.569587" pos="46.553739" lane="out_0"/>
        <vehicle id="b.16" speed="5.466146" pos="15.447553" lane="out_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="a.58" speed="12.741497" pos="204.409080" lane="out_0"/>
        <vehicle id="a.59" speed="13.827927" pos="182.833771" lane="out_0"/>
        <vehicle id="a.60" speed="13.705532" pos="114.930572" lane="out_0"/>
        <vehicle id="a.61" speed="3.923581" pos="5.662410" lane="out_0"/>
        <vehicle id="a.62" speed="10.111582" pos="286.190864" lane="in_0"/>
        <vehicle id="a.63" speed="9.594710" pos="267.307704" lane="in_0"/>
        <vehicle id="a.64" speed="9.538785" pos="247.364425" lane="in_0"/>
        <vehicle id="a.65" speed="10.428724" pos="228.415240" lane="in_0"/>
        <vehicle id="b.14" speed="14.274494" pos="149.343879" lane="out_0"/>
        <vehicle id="b.15" speed="13.818251" pos="60.371990" lane="out_0"/>
        <vehicle id="b.16" speed="6.969180" pos="22.416734" lane="out_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="a.58" speed="12.584771" pos="216.993850" lane="out_0"/>
        <vehicle id="a.59" speed="13.161098" pos="195.994869" lane="out_0"/>
        <vehicle id="a.60" speed="13.612401" pos="128.542974" lane="out_0"/>
        <vehicle id="a.61" speed="5.444321" pos="11.106732" lane="out_0"/>
        <vehicle id="a.62" speed="9.853927" pos="296.044791" lane="in_0"/>
        <vehicle id="a.63" speed="9.711757" pos="277.019462" lane="in_0"/>
        <vehicle id="a.64" speed="9.431228" pos="256.795653" lane="in_0"/>
        <vehicle id="a.65" speed="9.935880" pos="238.351120" lane="in_0"/>
        <vehicle id="b.14" speed="14.301796" pos="163.645675" lane="out_0"/>
        <vehicle id="b.15" speed="13.202327" pos="73.574318" lane="out_0"/>
        <vehicle id="b.16" speed="9.123921" pos="31.540654" lane="out_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="a.59" speed="12.348050" pos="208.342919" lane="out_0"/>
        <vehicle id="a.60" speed="13.695567" pos="142.238541" lane="out_0"/>
        <vehicle id="a.61" speed="6.972475" pos="18.079206" lane="out_0"/>
        <vehicle id="a.62" speed="5.624409" pos="1.669200" lane=":J_0_0"/>
        <vehicle id="a.63" speed="9.865338" pos="286.884800" lane="in_0"/>
        <vehicle id="a.64" speed="9.768742" pos="266.564394" lane="in_0"/>
        <vehicle id="a.65" speed="9.054823" pos="247.405943" lane="in_0"/>
        <vehicle id="b.14" speed="14.695583" pos="178.341258" lane="out_0"/>
        <vehicle id="b.15" speed="12.935584" pos="86.509902" lane="out_0"/>
        <vehicle id="b.16" speed="10.747968" pos="42.288622" lane="out_0"/>
        <vehicle id="b.17" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="a.60" speed="12.928313" pos="155.166854" lane="out_0"/>
        <vehicle id="a.61" speed="8.305832" pos="26.385038" lane="out_0"/>
        <vehicle id="a.62" speed="5.879622" pos="7.548822" lane=":J_0_0"/>
        <vehicle id="a.63" speed="5.853620" pos="292.738420" lane="in_0"/>
        <vehicle id="a.64" speed="9.746893" pos="276.311287" lane="in_0"/>
        <vehicle id="a.65" speed="10.164533" pos="257.570477" lane="in_0"/>
        <vehicle id="b.14" speed="15.062515" pos="193.403773" lane="out_0"/>
        <vehicle id="b.15" speed="13.806683" pos="100.316585" lane="out_0"/>
        <vehicle id="b.16" speed="12.814785" pos="55.103407" lane="out_0"/>
        <vehicle id="b.17" speed="2.495419" pos="7.595419" lane="out_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="a.60" speed="13.417208" pos="168.584062" lane="out_0"/>
        <vehicle id="a.61" speed="9.975375" pos="36.360413" lane="out_0"/>
        <vehicle id="a.62" speed="4.095714" pos="11.644536" lane=":J_0_0"/>
        <vehicle id="a.63" speed="6.052774" pos="298.791194" lane="in_0"/>
        <vehicle id="a.64" speed="6.324163" pos="282.635450" lane="in_0"/>
        <vehicle id="a.65" speed="9.283606" pos="266.854082" lane="in_0"/>
        <vehicle id="b.14" speed="14.272652" pos="207.676425" lane="out_0"/>
        <vehicle id="b.15" speed="13.327188" pos="113.643773" lane="out_0"/>
        <vehicle id="b.16" speed="13.235675" pos="68.339082" lane="out_0"/>
        <vehicle id="b.17" speed="4.097741" pos="11.693160" lane="out_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="a.60" speed="12.930049" pos="181.514111" lane="out_0"/>
        <vehicle id="a.61" speed="10.632427" pos="46.992840" lane="out_0"/>
        <vehicle id="a.62" speed="4.715017" pos="3.859553" lane="out_0"/>
        <vehicle id="a.63" speed="3.902527" pos="2.693721" lane=":J_0_0"/>
        <vehicle id="a.64" speed="7.257686" pos="289.893136" lane="in_0"/>
        <vehicle id="a.65" speed="7.163602" pos="274.017685" lane="in_0"/>
        <vehicle id="b.15" speed="13.398361" pos="127.042135" lane="out_0"/>
        <vehicle id="b.16" speed="13.187295" pos="81.526377" lane="out_0"/>
        <vehicle id="b.17" speed="5.421506" pos="17.114667" lane="out_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="a.60" speed="13.743807" pos="195.257918" lane="out_0"/>
        <vehicle id="a.61" speed="10.772766" pos="57.765606" lane="out_0"/>
        <vehicle id="a.62" speed="5.374002" pos="9.233554" lane="out_0"/>
        <vehicle id="a.63" speed="4.190401" pos="6.884121" lane=":J_0_0"/>
        <vehicle id="a.64" speed="4.192932" pos="294.086068" lane="in_0"/>
        <vehicle id="a.65" speed="6.574340" pos="280.592025" lane="in_0"/>
        <vehicle id="b.15" speed="13.545057" pos="140.587192" lane="out_0"/>
        <vehicle id="b.16" speed="13.119295" pos="94.645672" lane="out_0"/>
        <vehicle id="b.17" speed="7.663963" pos="24.778629" lane="out_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="a.60" speed="13.574908" pos="208.832827" lane="out_0"/>
        <vehicle id="a.61" speed="10.629814" pos="68.395420" lane="out_0"/>
        <vehicle id="a.62" speed="6.660626" pos="15.894180" lane="out_0"/>
        <vehicle id="a.63" speed="5.938288" pos="0.322409" lane="out_0"/>
        <vehicle id="a.64" speed="4.457697" pos="298.543765" lane="in_0"/>
        <vehicle id="a.65" speed="5.046370" pos="285.638395" lane="in_0"/>
        <vehicle id="b.15" speed="13.817459" pos="154.404651" lane="out_0"/>
        <vehicle id="b.16" speed="12.667921" pos="107.313593" lane="out_0"/>
        <vehicle id="b.17" speed="9.900508" pos="34.679137" lane="out_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="a.61" speed="10.790709" pos="79.186129" lane="out_0"/>
        <vehicle id="a.62" speed="8.502017" pos="24.396198" lane="out_0"/>
        <vehicle id="a.63" speed="6.182152" pos="6.504562" lane="out_0"/>
        <vehicle id="a.64" speed="5.776741" pos="4.320506" lane=":J_0_0"/>
        <vehicle id="a.65" speed="4.513513" pos="290.151908" lane="in_0"/>
        <vehicle id="b.15" speed="13.872486" pos="168.277137" lane="out_0"/>
        <vehicle id="b.16" speed="12.514213" pos="119.827806" lane="out_0"/>
        <vehicle id="b.17" speed="10.396446" pos="45.075583" lane="out_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="a.61" speed="11.478449" pos="90.664578" lane="out_0"/>
        <vehicle id="a.62" speed="10.605291" pos="35.001489" lane="out_0"/>
        <vehicle id="a.63" speed="7.861889" pos="14.366451" lane="out_0"/>
        <vehicle id="a.64" speed="5.584710" pos="9.905216" lane=":J_0_0"/>
        <vehicle id="a.65" speed="6.016811" pos="296.168720" lane="in_0"/>
        <vehicle id="b.15" speed="12.641224" pos="180.918361" lane="out_0"/>
        <vehicle id="b.16" speed="12.407242" pos="132.235048" lane="out_0"/>
        <vehicle id="b.17" speed="10.383816" pos="55.459399" lane="out_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="a.61" speed="10.791076" pos="101.455654" lane="out_0"/>
        <vehicle id="a.62" speed="10.075431" pos="45.076920" lane="out_0"/>
        <vehicle id="a.63" speed="9.478339" pos="23.844790" lane="out_0"/>
        <vehicle id="a.64" speed="6.910720" pos="4.315936" lane="out_0"/>
        <vehicle id="a.65" speed="4.877273" pos="1.045992" lane=":J_0_0"/>
        <vehicle id="b.15" speed="12.943330" pos="193.861691" lane="out_0"/>
        <vehicle id="b.16" speed="12.044150" pos="144.279198" lane="out_0"/>
        <vehicle id="b.17" speed="11.071019" pos="66.530417" lane="out_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="a.61" speed="10.762685" pos="112.218339" lane="out_0"/>
        <vehicle id="a.62" speed="9.631345" pos="54.708265" lane="out_0"/>
        <vehicle id="a.63" speed="11.200271" pos="35.045061" lane="out_0"/>
        <vehicle id="a.64" speed="8.940457" pos="13.256392" lane="out_0"/>
        <vehicle id="a.65" speed="6.505756" pos="7.551749" lane=":J_0_0"/>
        <vehicle id="b.15" speed="13.263289" pos="207.124980" lane="out_0"/>
        <vehicle id="b.16" speed="13.261093" pos="157.540291" lane="out_0"/>
        <vehicle id="b.17" speed="11.130182" pos="77.660600" lane="out_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="a.61" speed="11.043497" pos="123.261836" lane="out_0"/>
        <vehicle id="a.62" speed="10.412272" pos="65.120537" lane="out_0"/>
        <vehicle id="a.63" speed="10.314275" pos="45.359337" lane="out_0"/>
        <vehicle id="a.64" speed="10.299309" pos="23.555702" lane="out_0"/>
        <vehicle id="a.65" speed="8.160046" pos="3.211795" lane="out_0"/>
        <vehicle id="b.16" speed="12.062302" pos="169.602593" lane="out_0"/>
        <vehicle id="b.17" speed="10.779169" pos="88.439769" lane="out_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="a.61" speed="10.643456" pos="133.905292" lane="out_0"/>
        <vehicle id="a.62" speed="9.659070" pos="74.779607" lane="out_0"/>
        <vehicle id="a.63" speed="10.447813" pos="55.807149" lane="out_0"/>
        <vehicle id="a.64" speed="11.263285" pos="34.818987" lane="out_0"/>
        <vehicle id="a.65" speed="9.887809" pos="13.099604" lane="out_0"/>
        <vehicle id="b.16" speed="12.588482" pos="182.191075" lane="out_0"/>
        <vehicle id="b.17" speed="10.355226" pos="98.794995" lane="out_0"/>
        <vehicle id="b.18" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="240.000">
        <vehicle id="a.61" speed="10.976180" pos="144.881473" lane="out_0"/>
        <vehicle id="a.62" speed="10.568425" pos="85.348032" lane="out_0"/>
        <vehicle id="a.63" speed="9.540902" pos="65.348051" lane="out_0"/>
        <vehicle id="a.64" speed="11.434216" pos="46.253202" lane="out_0"/>
        <vehicle id="a.65" speed="11.167766" pos="24.267370" lane="out_0"/>
        <vehicle id="b.16" speed="13.035329" pos="195.226404" lane="out_0"/>
        <vehicle id="b.17" speed="10.551785" pos="109.346780" lane="out_0"/>
        <vehicle id="b.18" speed="1.355886" pos="6.455886" lane="out_0"/>
    </timestep>
    <timestep time="241.000">
        <vehicle id="a.61" speed="11.639120" pos="156.520592" lane="out_0"/>
        <vehicle id="a.62" speed="10.531673" pos="95.879705" lane="out_0"/>
        <vehicle id="a.63" speed="10.946379" pos="76.294430" lane="out_0"/>
        <vehicle id="a.64" speed="10.217995" pos="56.471197" lane="out_0"/>
        <vehicle id="a.65" speed="12.116224" pos="36.383594" lane="out_0"/>
        <vehicle id="b.16" speed="12.798653" pos="208.025057" lane="out_0"/>
        <vehicle id="b.17" speed="10.690766" pos="120.037546" lane="out_0"/>
        <vehicle id="b.18" speed="3.771350" pos="10.227236" lane="out_0"/>
    </timestep>
    <timestep time="242.000">
        <vehicle id="a.61" speed="11.391487" pos="167.912080" lane="out_0"/>
        <vehicle id="a.62" speed="10.232792" pos="106.112496" lane="out_0"/>
        <vehicle id="a.63" speed="10.199708" pos="86.494137" lane="out_0"/>
        <vehicle id="a.64" speed="11.389321" pos="67.860518" lane="out_0"/>
        <vehicle id="a.65" speed="10.558832" pos="46.942426" lane="out_0"/>
        <vehicle id="b.17" speed="10.929582" pos="130.967128" lane="out_0"/>
        <vehicle id="b.18" speed="5.185266" pos="15.412502" lane="out_0"/>
    </timestep>
    <timestep time="243.000">
        <vehicle id="a.61" speed="11.402385" pos="179.314464" lane="out_0"/>
        <vehicle id="a.62" speed="10.048091" pos="116.160588" lane="out_0"/>
        <vehicle id="a.63" speed="10.681117" pos="97.175254" lane="out_0"/>
        <vehicle id="a.64" speed="10.179533" pos="78.040052" lane="out_0"/>
        <vehicle id="a.65" speed="10.983027" pos="57.925453" lane="out_0"/>
        <vehicle id="b.17" speed="10.326043" pos="141.293171" lane="out_0"/>
        <vehicle id="b.18" speed="7.472341" pos="22.884843" lane="out_0"/>
    </timestep>
    <timestep time="244.000">
        <vehicle id="a.61" speed="11.286519" pos="190.600983" lane="out_0"/>
        <vehicle id="a.62" speed="9.588682" pos="125.749270" lane="out_0"/>
        <vehicle id="a.63" speed="10.451640" pos="107.626894" lane="out_0"/>
        <vehicle id="a.64" speed="10.156849" pos="88.196901" lane="out_0"/>
        <vehicle id="a.65" speed="10.917577" pos="68.843030" lane="out_0"/>
        <vehicle id="b.17" speed="10.945617" pos="152.238788" lane="out_0"/>
        <vehicle id="b.18" speed="9.287031" pos="32.171874" lane="out_0"/>
    </timestep>
    <timestep time="245.000">
        <vehicle id="a.61" speed="11.124961" pos="201.725945" lane="out_0"/>
        <vehicle id="a.62" speed="9.932001" pos="135.681270" lane="out_0"/>
        <vehicle id="a.63" speed="9.377582" pos="117.004476" lane="out_0"/>
        <vehicle id="a.64" speed="10.292871" pos="98.489772" lane="out_0"/>
        <vehicle id="a.65" speed="10.694957" pos="79.537986" lane="out_0"/>
        <vehicle id="b.17" speed="11.254189" pos="163.492977" lane="out_0"/>
        <vehicle id="b.18" speed="11.480483" pos="43.652357" lane="out_0"/>
    </timestep>
    <timestep time="246.000">
        <vehicle id="a.61" speed="10.722575" pos="212.448519" lane="out_0"/>
        <vehicle id="a.62" speed="10.417091" pos="146.098362" lane="out_0"/>
        <vehicle id="a.63" speed="10.293686" pos="127.298162" lane="out_0"/>
        <vehicle id="a.64" speed="9.066818" pos="107.556589" lane="out_0"/>
        <vehicle id="a.65" speed="10.519359" pos="90.057345" lane="out_0"/>
        <vehicle id="b.17" speed="10.819847" pos="174.312824" lane="out_0"/>
        <vehicle id="b.18" speed="11.987778" pos="55.640135" lane="out_0"/>
    </timestep>
    <timestep time="247.000">
        <vehicle id="a.62" speed="9.546037" pos="155.644399" lane="out_0"/>
        <vehicle id="a.63" speed="10.663916" pos="137.962078" lane="out_0"/>
        <vehicle id="a.64" speed="10.597356" pos="118.153946" lane="out_0"/>
        <vehicle id="a.65" speed="8.776148" pos="98.833493" lane="out_0"/>
        <vehicle id="b.17" speed="10.741110" pos="185.053934" lane="out_0"/>
        <vehicle id="b.18" speed="11.916959" pos="67.557094" lane="out_0"/>
    </timestep>
    <timestep time="248.000">
        <vehicle id="a.62" speed="10.600340" pos="166.244739" lane="out_0"/>
        <vehicle id="a.63" speed="9.400984" pos="147.363061" lane="out_0"/>
        <vehicle id="a.64" speed="11.036753" pos="129.190698" lane="out_0"/>
        <vehicle id="a.65" speed="10.392686" pos="109.226179" lane="out_0"/>
        <vehicle id="b.17" speed="10.311215" pos="195.365149" lane="out_0"/>
        <vehicle id="b.18" speed="11.951885" pos="79.508979" lane="out_0"/>
    </timestep>
    <timestep time="249.000">
        <vehicle id="a.62" speed="9.740576" pos="175.985315" lane="out_0"/>
        <vehicle id="a.63" speed="10.035396" pos="157.398458" lane="out_0"/>
        <vehicle id="a.64" speed="9.089203" pos="138.279901" lane="out_0"/>
        <vehicle id="a.65" speed="10.492634" pos="119.718813" lane="out_0"/>
        <vehicle id="b.17" speed="10.578343" pos="205.943492" lane="out_0"/>
        <vehicle id="b.18" speed="11.620337" pos="91.129316" lane="out_0"/>
    </timestep>
    <timestep time="250.000">
        <vehicle id="a.62" speed="10.646841" pos="186.632156" lane="out_0"/>
        <vehicle id="a.63" speed="8.963677" pos="166.362135" lane="out_0"/>
        <vehicle id="a.64" speed="9.525255" pos="147.805156" lane="out_0"/>
        <vehicle id="a.65" speed="9.631099" pos="129.349912" lane="out_0"/>
        <vehicle id="b.17" speed="11.130575" pos="217.074067" lane="out_0"/>
        <vehicle id="b.18" speed="11.899592" pos="103.028908" lane="out_0"/>
    </timestep>
    <timestep time="251.000">
        <vehicle id="a.62" speed="9.552508" pos="196.184664" lane="out_0"/>
        <vehicle id="a.63" speed="11.217208" pos="177.579343" lane="out_0"/>
        <vehicle id="a.64" speed="9.396742" pos="157.201898" lane="out_0"/>
        <vehicle id="a.65" speed="9.683833" pos="139.033745" lane="out_0"/>
        <vehicle id="b.18" speed="11.137581" pos="114.166489" lane="out_0"/>
    </timestep>
    <timestep time="252.000">
        <vehicle id="a.62" speed="9.495847" pos="205.680511" lane="out_0"/>
        <vehicle id="a.63" speed="9.440674" pos="187.020017" lane="out_0"/>
        <vehicle id="a.64" speed="11.425200" pos="168.627098" lane="out_0"/>
        <vehicle id="a.65" speed="9.122415" pos="148.156160" lane="out_0"/>
        <vehicle id="b.18" speed="11.875583" pos="126.042071" lane="out_0"/>
    </timestep>
    <timestep time="253.000">
        <vehicle id="a.62" speed="9.364655" pos="215.045166" lane="out_0"/>
        <vehicle id="a.63" speed="8.791163" pos="195.811180" lane="out_0"/>
        <vehicle id="a.64" speed="9.646173" pos="178.273272" lane="out_0"/>
        <vehicle id="a.65" speed="11.530606" pos="159.686766" lane="out_0"/>
        <vehicle id="b.18" speed="10.777779" pos="136.819850" lane="out_0"/>
    </timestep>
    <timestep time="254.000">
        <vehicle id="a.63" speed="9.504839" pos="205.316019" lane="out_0"/>
        <vehicle id="a.64" speed="8.063064" pos="186.336336" lane="out_0"/>
        <vehicle id="a.65" speed="9.025226" pos="168.711992" lane="out_0"/>
        <vehicle id="b.18" speed="11.521191" pos="148.341041" lane="out_0"/>
    </timestep>
    <timestep time="255.000">
        <vehicle id="a.63" speed="11.023306" pos="216.339325" lane="out_0"/>
        <vehicle id="a.64" speed="9.617189" pos="195.953525" lane="out_0"/>
        <vehicle id="a.65" speed="8.547789" pos="177.259781" lane="out_0"/>
        <vehicle id="b.18" speed="9.225478" pos="157.566518" lane="out_0"/>
    </timestep>
    <timestep time="256.000">
        <vehicle id="a.64" speed="10.572635" pos="206.526160" lane="out_0"/>
        <vehicle id="a.65" speed="9.737090" pos="186.996871" lane="out_0"/>
        <vehicle id="b.18" speed="9.744959" pos="167.311478" lane="out_0"/>
    </timestep>
    <timestep time="257.000">
        <vehicle id="a.64" speed="11.715693" pos="218.241853" lane="out_0"/>
        <vehicle id="a.65" speed="10.140233" pos="197.137104" lane="out_0"/>
        <vehicle id="b.18" speed="10.414356" pos="177.725833" lane="out_0"/>
    </timestep>
    <timestep time="258.000">
        <vehicle id="a.65" speed="11.513113" pos="208.650217" lane="out_0"/>
        <vehicle id="b.18" speed="10.479555" pos="188.205388" lane="out_0"/>
    </timestep>
    <timestep time="259.000">
        <vehicle id="b.18" speed="11.057344" pos="199.262732" lane="out_0"/>
    </timestep>
    <timestep time="260.000">
        <vehicle id="b.18" speed="11.082851" pos="210.345583" lane="out_0"/>
    </timestep>
    <timestep time="261.000"/>
    <timestep time="262.000"/>
    <timestep time="263.000"/>
    <timestep time="264.000"/>
    <timestep time="265.000"/>
    <timestep time="266.000"/>
    <timestep time="267.000"/>
    <timestep time="268.000"/>
    <timestep time="269.000"/>
    <timestep time="270.000"/>
    <timestep time="271.000"/>
    <timestep time="272.000"/>
    <timestep time="273.000"/>
    <timestep time="274.000"/>
    <timestep time="275.000"/>
    <timestep time="276.000"/>
    <timestep time="277.000"/>
    <timestep time="278.000"/>
    <timestep time="279.000"/>
    <timestep time="280.000"/>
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
