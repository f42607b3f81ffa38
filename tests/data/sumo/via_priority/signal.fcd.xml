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
        <vehicle id="a.17" speed="8.607671" pos="294.013969" lane="in_0"/>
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
        <vehicle id="a.17" speed="4.433969" pos="298.447938" lane="in_0"/>
        <vehicle id="a.18" speed="8.094434" pos="284.049883" lane="in_0"/>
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
        <vehicle id="a.17" speed="0.480246" pos="298.928184" lane="in_0"/>
        <vehicle id="a.18" speed="5.630894" pos="289.680777" lane="in_0"/>
        <vehicle id="a.19" speed="8.880762" pos="273.737119" lane="in_0"/>
        <vehicle id="a.20" speed="12.500627" pos="254.732735" lane="in_0"/>
        <vehicle id="a.21" speed="12.493816" pos="184.814104" lane="in_0"/>
        <vehicle id="a.22" speed="12.106020" pos="161.003393" lane="in_0"/>
        <vehicle id="a.23" speed="14.841689" pos="125.558366" lane="in_0"/>
        <vehicle id="a.24" speed="11.818472" pos="87.876993" lane="in_0"/>
        <vehicle id="a.25" speed="10.180884" pos="44.273058" lane="in_0"/>
        <vehicle id="a.26" speed="6.901739" pos="19.603698" lane="in_0"/>
        <vehicle id="a.27" speed="0.359136" pos="5.459136" lane="in_0"/>
        <vehicle id="b.6" speed="6.331757" pos="18.484985" lane="out_0"/>
        <vehicle id="b.7" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="a.10" speed="12.514035" pos="215.041993" lane="out_0"/>
        <vehicle id="a.11" speed="10.284954" pos="191.983089" lane="out_0"/>
        <vehicle id="a.12" speed="10.795620" pos="172.562496" lane="out_0"/>
        <vehicle id="a.13" speed="11.793827" pos="135.567463" lane="out_0"/>
        <vehicle id="a.14" speed="10.960515" pos="114.212686" lane="out_0"/>
        <vehicle id="a.15" speed="10.135001" pos="93.418052" lane="out_0"/>
        <vehicle id="a.16" speed="13.071611" pos="71.392377" lane="out_0"/>
        <vehicle id="a.17" speed="0.067509" pos="298.995693" lane="in_0"/>
        <vehicle id="a.18" speed="1.337750" pos="291.018526" lane="in_0"/>
        <vehicle id="a.19" speed="6.581873" pos="280.318992" lane="in_0"/>
        <vehicle id="a.20" speed="9.698779" pos="264.431514" lane="in_0"/>
        <vehicle id="a.21" speed="11.359945" pos="196.174050" lane="in_0"/>
        <vehicle id="a.22" speed="13.242054" pos="174.245447" lane="in_0"/>
        <vehicle id="a.23" speed="14.130650" pos="139.689016" lane="in_0"/>
        <vehicle id="a.24" speed="12.872609" pos="100.749602" lane="in_0"/>
        <vehicle id="a.25" speed="10.873545" pos="55.146603" lane="in_0"/>
        <vehicle id="a.26" speed="9.239251" pos="28.842949" lane="in_0"/>
        <vehicle id="a.27" speed="1.709283" pos="7.168418" lane="in_0"/>
        <vehicle id="b.6" speed="8.794480" pos="27.279464" lane="out_0"/>
        <vehicle id="b.7" speed="2.414418" pos="7.514418" lane="out_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="a.11" speed="12.252502" pos="204.235591" lane="out_0"/>
        <vehicle id="a.12" speed="9.928997" pos="182.491492" lane="out_0"/>
        <vehicle id="a.13" speed="12.008448" pos="147.575911" lane="out_0"/>
        <vehicle id="a.14" speed="11.748085" pos="125.960771" lane="out_0"/>
        <vehicle id="a.15" speed="11.372259" pos="104.790311" lane="out_0"/>
        <vehicle id="a.16" speed="10.488080" pos="81.880457" lane="out_0"/>
        <vehicle id="a.17" speed="0.002156" pos="298.997849" lane="in_0"/>
        <vehicle id="a.18" speed="0.296455" pos="291.314982" lane="in_0"/>
        <vehicle id="a.19" speed="2.886838" pos="283.205830" lane="in_0"/>
        <vehicle id="a.20" speed="7.270797" pos="271.702312" lane="in_0"/>
        <vehicle id="a.21" speed="12.231785" pos="208.405835" lane="in_0"/>
        <vehicle id="a.22" speed="12.195845" pos="186.441292" lane="in_0"/>
        <vehicle id="a.23" speed="14.422535" pos="154.111551" lane="in_0"/>
        <vehicle id="a.24" speed="12.239158" pos="112.988760" lane="in_0"/>
        <vehicle id="a.25" speed="10.289153" pos="65.435756" lane="in_0"/>
        <vehicle id="a.26" speed="10.565588" pos="39.408537" lane="in_0"/>
        <vehicle id="a.27" speed="4.184780" pos="11.353198" lane="in_0"/>
        <vehicle id="b.6" speed="11.165251" pos="38.444715" lane="out_0"/>
        <vehicle id="b.7" speed="4.427985" pos="11.942403" lane="out_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="a.11" speed="11.893034" pos="216.128625" lane="out_0"/>
        <vehicle id="a.12" speed="12.484237" pos="194.975730" lane="out_0"/>
        <vehicle id="a.13" speed="11.965032" pos="159.540943" lane="out_0"/>
        <vehicle id="a.14" speed="12.277976" pos="138.238747" lane="out_0"/>
        <vehicle id="a.15" speed="11.337694" pos="116.128005" lane="out_0"/>
        <vehicle id="a.16" speed="11.910852" pos="93.791309" lane="out_0"/>
        <vehicle id="a.17" speed="0.000684" pos="298.998534" lane="in_0"/>
        <vehicle id="a.18" speed="0.112900" pos="291.427882" lane="in_0"/>
        <vehicle id="a.19" speed="0.390430" pos="283.596260" lane="in_0"/>
        <vehicle id="a.20" speed="2.872134" pos="274.574446" lane="in_0"/>
        <vehicle id="a.21" speed="11.585066" pos="219.990901" lane="in_0"/>
        <vehicle id="a.22" speed="12.324712" pos="198.766004" lane="in_0"/>
        <vehicle id="a.23" speed="14.771352" pos="168.882904" lane="in_0"/>
        <vehicle id="a.24" speed="12.870113" pos="125.858873" lane="in_0"/>
        <vehicle id="a.25" speed="10.801654" pos="76.237409" lane="in_0"/>
        <vehicle id="a.26" speed="11.856977" pos="51.265514" lane="in_0"/>
        <vehicle id="a.27" speed="5.990276" pos="17.343474" lane="in_0"/>
        <vehicle id="a.28" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="12.962418" pos="51.407133" lane="out_0"/>
        <vehicle id="b.7" speed="5.788033" pos="17.730436" lane="out_0"/>
        <vehicle id="b.8" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="a.12" speed="11.538424" pos="206.514154" lane="out_0"/>
        <vehicle id="a.13" speed="11.298679" pos="170.839622" lane="out_0"/>
        <vehicle id="a.14" speed="11.834786" pos="150.073533" lane="out_0"/>
        <vehicle id="a.15" speed="13.026231" pos="129.154237" lane="out_0"/>
        <vehicle id="a.16" speed="12.334165" pos="106.125474" lane="out_0"/>
        <vehicle id="a.17" speed="1.628423" pos="0.626957" lane=":J_0_0"/>
        <vehicle id="a.18" speed="0.063057" pos="291.490939" lane="in_0"/>
        <vehicle id="a.19" speed="0.286629" pos="283.882889" lane="in_0"/>
        <vehicle id="a.20" speed="1.479776" pos="276.054221" lane="in_0"/>
        <vehicle id="a.21" speed="12.195467" pos="232.186368" lane="in_0"/>
        <vehicle id="a.22" speed="11.957991" pos="210.723995" lane="in_0"/>
        <vehicle id="a.23" speed="13.758068" pos="182.640971" lane="in_0"/>
        <vehicle id="a.24" speed="11.937422" pos="137.796295" lane="in_0"/>
        <vehicle id="a.25" speed="11.239255" pos="87.476665" lane="in_0"/>
        <vehicle id="a.26" speed="12.971094" pos="64.236608" lane="in_0"/>
        <vehicle id="a.27" speed="8.002267" pos="25.345741" lane="in_0"/>
        <vehicle id="a.28" speed="2.225363" pos="7.325363" lane="in_0"/>
        <vehicle id="b.6" speed="14.479338" pos="65.886471" lane="out_0"/>
        <vehicle id="b.7" speed="7.457429" pos="25.187864" lane="out_0"/>
        <vehicle id="b.8" speed="2.147141" pos="7.247141" lane="out_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="a.13" speed="11.838341" pos="182.677964" lane="out_0"/>
        <vehicle id="a.14" speed="11.313143" pos="161.386676" lane="out_0"/>
        <vehicle id="a.15" speed="12.119420" pos="141.273657" lane="out_0"/>
        <vehicle id="a.16" speed="12.594061" pos="118.719535" lane="out_0"/>
        <vehicle id="a.17" speed="3.425697" pos="4.052654" lane=":J_0_0"/>
        <vehicle id="a.18" speed="1.198541" pos="292.689480" lane="in_0"/>
        <vehicle id="a.19" speed="0.102021" pos="283.984910" lane="in_0"/>
        <vehicle id="a.20" speed="0.167385" pos="276.221606" lane="in_0"/>
        <vehicle id="a.21" speed="11.700634" pos="243.887002" lane="in_0"/>
        <vehicle id="a.22" speed="11.881933" pos="222.605928" lane="in_0"/>
        <vehicle id="a.23" speed="14.171873" pos="196.812844" lane="in_0"/>
        <vehicle id="a.24" speed="11.930624" pos="149.726919" lane="in_0"/>
        <vehicle id="a.25" speed="10.793715" pos="98.270379" lane="in_0"/>
        <vehicle id="a.26" speed="12.496173" pos="76.732781" lane="in_0"/>
        <vehicle id="a.27" speed="10.217702" pos="35.563443" lane="in_0"/>
        <vehicle id="a.28" speed="3.979057" pos="11.304420" lane="in_0"/>
        <vehicle id="b.6" speed="14.061904" pos="79.948376" lane="out_0"/>
        <vehicle id="b.7" speed="9.723132" pos="34.910996" lane="out_0"/>
        <vehicle id="b.8" speed="3.604889" pos="10.852029" lane="out_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="a.13" speed="11.223385" pos="193.901348" lane="out_0"/>
        <vehicle id="a.14" speed="11.437604" pos="172.824280" lane="out_0"/>
        <vehicle id="a.15" speed="10.829245" pos="152.102901" lane="out_0"/>
        <vehicle id="a.16" speed="12.863182" pos="131.582717" lane="out_0"/>
        <vehicle id="a.17" speed="5.630182" pos="9.682836" lane=":J_0_0"/>
        <vehicle id="a.18" speed="2.652513" pos="295.341993" lane="in_0"/>
        <vehicle id="a.19" speed="1.040218" pos="285.025128" lane="in_0"/>
        <vehicle id="a.20" speed="0.167681" pos="276.389287" lane="in_0"/>
        <vehicle id="a.21" speed="11.403894" pos="255.290897" lane="in_0"/>
        <vehicle id="a.22" speed="12.137002" pos="234.742930" lane="in_0"/>
        <vehicle id="a.23" speed="13.294930" pos="210.107774" lane="in_0"/>
        <vehicle id="a.24" speed="12.285829" pos="162.012749" lane="in_0"/>
        <vehicle id="a.25" speed="10.459870" pos="108.730249" lane="in_0"/>
        <vehicle id="a.26" speed="11.699054" pos="88.431835" lane="in_0"/>
        <vehicle id="a.27" speed="12.107358" pos="47.670801" lane="in_0"/>
        <vehicle id="a.28" speed="6.191876" pos="17.496296" lane="in_0"/>
        <vehicle id="a.29" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="14.370112" pos="94.318488" lane="out_0"/>
        <vehicle id="b.7" speed="11.642517" pos="46.553513" lane="out_0"/>
        <vehicle id="b.8" speed="5.554402" pos="16.406431" lane="out_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="a.13" speed="11.343326" pos="205.244675" lane="out_0"/>
        <vehicle id="a.14" speed="11.365185" pos="184.189464" lane="out_0"/>
        <vehicle id="a.15" speed="10.839178" pos="162.942079" lane="out_0"/>
        <vehicle id="a.16" speed="10.664142" pos="142.246859" lane="out_0"/>
        <vehicle id="a.17" speed="6.196851" pos="3.379687" lane="out_0"/>
        <vehicle id="a.18" speed="3.999173" pos="299.341166" lane="in_0"/>
        <vehicle id="a.19" speed="2.342730" pos="287.367858" lane="in_0"/>
        <vehicle id="a.20" speed="1.032754" pos="277.422041" lane="in_0"/>
        <vehicle id="a.21" speed="8.500231" pos="263.791127" lane="in_0"/>
        <vehicle id="a.22" speed="11.724400" pos="246.467330" lane="in_0"/>
        <vehicle id="a.23" speed="12.511243" pos="222.619017" lane="in_0"/>
        <vehicle id="a.24" speed="12.114980" pos="174.127729" lane="in_0"/>
        <vehicle id="a.25" speed="11.371437" pos="120.101687" lane="in_0"/>
        <vehicle id="a.26" speed="11.097577" pos="99.529412" lane="in_0"/>
        <vehicle id="a.27" speed="13.655675" pos="61.326476" lane="in_0"/>
        <vehicle id="a.28" speed="8.650324" pos="26.146620" lane="in_0"/>
        <vehicle id="a.29" speed="1.787030" pos="6.887030" lane="in_0"/>
        <vehicle id="b.6" speed="14.132064" pos="108.450552" lane="out_0"/>
        <vehicle id="b.7" speed="14.059563" pos="60.613076" lane="out_0"/>
        <vehicle id="b.8" speed="6.941808" pos="23.348239" lane="out_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="a.13" speed="11.687858" pos="216.932533" lane="out_0"/>
        <vehicle id="a.14" speed="11.864925" pos="196.054389" lane="out_0"/>
        <vehicle id="a.15" speed="11.229195" pos="174.171273" lane="out_0"/>
        <vehicle id="a.16" speed="10.902718" pos="153.149576" lane="out_0"/>
        <vehicle id="a.17" speed="8.265660" pos="11.645347" lane="out_0"/>
        <vehicle id="a.18" speed="6.396419" pos="5.737585" lane=":J_0_0"/>
        <vehicle id="a.19" speed="3.407635" pos="290.775493" lane="in_0"/>
        <vehicle id="a.20" speed="1.394048" pos="278.816088" lane="in_0"/>
        <vehicle id="a.21" speed="4.974058" pos="268.765186" lane="in_0"/>
        <vehicle id="a.22" speed="8.435893" pos="254.903223" lane="in_0"/>
        <vehicle id="a.23" speed="13.242104" pos="235.861122" lane="in_0"/>
        <vehicle id="a.24" speed="12.508377" pos="186.636105" lane="in_0"/>
        <vehicle id="a.25" speed="11.333663" pos="131.435350" lane="in_0"/>
        <vehicle id="a.26" speed="10.909629" pos="110.439042" lane="in_0"/>
        <vehicle id="a.27" speed="15.905143" pos="77.231619" lane="in_0"/>
        <vehicle id="a.28" speed="10.477108" pos="36.623728" lane="in_0"/>
        <vehicle id="a.29" speed="4.166929" pos="11.053959" lane="in_0"/>
        <vehicle id="b.6" speed="14.753583" pos="123.204135" lane="out_0"/>
        <vehicle id="b.7" speed="14.122902" pos="74.735977" lane="out_0"/>
        <vehicle id="b.8" speed="8.775683" pos="32.123923" lane="out_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="a.14" speed="11.285558" pos="207.339947" lane="out_0"/>
        <vehicle id="a.15" speed="11.571657" pos="185.742931" lane="out_0"/>
        <vehicle id="a.16" speed="11.536143" pos="164.685720" lane="out_0"/>
        <vehicle id="a.17" speed="9.597020" pos="21.242367" lane="out_0"/>
        <vehicle id="a.18" speed="8.288217" pos="1.525802" lane="out_0"/>
        <vehicle id="a.19" speed="5.209540" pos="295.985033" lane="in_0"/>
        <vehicle id="a.20" speed="3.768042" pos="282.584131" lane="in_0"/>
        <vehicle id="a.21" speed="1.961608" pos="270.726794" lane="in_0"/>
        <vehicle id="a.22" speed="4.765883" pos="259.669107" lane="in_0"/>
        <vehicle id="a.23" speed="8.840898" pos="244.702020" lane="in_0"/>
        <vehicle id="a.24" speed="12.220363" pos="198.856469" lane="in_0"/>
        <vehicle id="a.25" speed="10.643262" pos="142.078612" lane="in_0"/>
        <vehicle id="a.26" speed="12.012943" pos="122.451984" lane="in_0"/>
        <vehicle id="a.27" speed="14.915428" pos="92.147047" lane="in_0"/>
        <vehicle id="a.28" speed="12.344107" pos="48.967835" lane="in_0"/>
        <vehicle id="a.29" speed="6.760382" pos="17.814341" lane="in_0"/>
        <vehicle id="a.30" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="14.141425" pos="137.345560" lane="out_0"/>
        <vehicle id="b.7" speed="14.048335" pos="88.784312" lane="out_0"/>
        <vehicle id="b.8" speed="10.156994" pos="42.280917" lane="out_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="a.15" speed="10.939465" pos="196.682395" lane="out_0"/>
        <vehicle id="a.16" speed="11.495724" pos="176.181444" lane="out_0"/>
        <vehicle id="a.17" speed="10.599784" pos="31.842152" lane="out_0"/>
        <vehicle id="a.18" speed="10.073927" pos="11.599729" lane="out_0"/>
        <vehicle id="a.19" speed="6.550816" pos="2.535849" lane=":J_0_0"/>
        <vehicle id="a.20" speed="5.473459" pos="288.057590" lane="in_0"/>
        <vehicle id="a.21" speed="3.611046" pos="274.337840" lane="in_0"/>
        <vehicle id="a.22" speed="2.802831" pos="262.471937" lane="in_0"/>
        <vehicle id="a.23" speed="5.556697" pos="250.258717" lane="in_0"/>
        <vehicle id="a.24" speed="12.992440" pos="211.848909" lane="in_0"/>
        <vehicle id="a.25" speed="11.242253" pos="153.320865" lane="in_0"/>
        <vehicle id="a.26" speed="10.711488" pos="133.163472" lane="in_0"/>
        <vehicle id="a.27" speed="14.254339" pos="106.401386" lane="in_0"/>
        <vehicle id="a.28" speed="14.229752" pos="63.197586" lane="in_0"/>
        <vehicle id="a.29" speed="8.857215" pos="26.671556" lane="in_0"/>
        <vehicle id="a.30" speed="1.350203" pos="6.450203" lane="in_0"/>
        <vehicle id="b.6" speed="13.938760" pos="151.284319" lane="out_0"/>
        <vehicle id="b.7" speed="14.021945" pos="102.806257" lane="out_0"/>
        <vehicle id="b.8" speed="11.821704" pos="54.102621" lane="out_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="a.15" speed="12.798632" pos="209.481027" lane="out_0"/>
        <vehicle id="a.16" speed="10.683923" pos="186.865367" lane="out_0"/>
        <vehicle id="a.17" speed="11.078580" pos="42.920732" lane="out_0"/>
        <vehicle id="a.18" speed="10.623731" pos="22.223460" lane="out_0"/>
        <vehicle id="a.19" speed="7.750814" pos="10.286663" lane=":J_0_0"/>
        <vehicle id="a.20" speed="6.373056" pos="294.430646" lane="in_0"/>
        <vehicle id="a.21" speed="4.615949" pos="278.953789" lane="in_0"/>
        <vehicle id="a.22" speed="4.214008" pos="266.685946" lane="in_0"/>
        <vehicle id="a.23" speed="4.048775" pos="254.307492" lane="in_0"/>
        <vehicle id="a.24" speed="12.698954" pos="224.547863" lane="in_0"/>
        <vehicle id="a.25" speed="10.432246" pos="163.753112" lane="in_0"/>
        <vehicle id="a.26" speed="11.493003" pos="144.656476" lane="in_0"/>
        <vehicle id="a.27" speed="13.049915" pos="119.451301" lane="in_0"/>
        <vehicle id="a.28" speed="15.523679" pos="78.721265" lane="in_0"/>
        <vehicle id="a.29" speed="11.351242" pos="38.022798" lane="in_0"/>
        <vehicle id="a.30" speed="3.704172" pos="10.154375" lane="in_0"/>
        <vehicle id="b.6" speed="12.221484" pos="163.505803" lane="out_0"/>
        <vehicle id="b.7" speed="14.242639" pos="117.048896" lane="out_0"/>
        <vehicle id="b.8" speed="12.525563" pos="66.628184" lane="out_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="a.16" speed="12.520797" pos="199.386163" lane="out_0"/>
        <vehicle id="a.17" speed="11.662275" pos="54.583007" lane="out_0"/>
        <vehicle id="a.18" speed="11.024036" pos="33.247496" lane="out_0"/>
        <vehicle id="a.19" speed="7.198471" pos="4.985135" lane="out_0"/>
        <vehicle id="a.20" speed="7.162435" pos="1.593081" lane=":J_0_0"/>
        <vehicle id="a.21" speed="6.310420" pos="285.264210" lane="in_0"/>
        <vehicle id="a.22" speed="3.507503" pos="270.193449" lane="in_0"/>
        <vehicle id="a.23" speed="3.616803" pos="257.924294" lane="in_0"/>
        <vehicle id="a.24" speed="10.736652" pos="235.284515" lane="in_0"/>
        <vehicle id="a.25" speed="10.452080" pos="174.205192" lane="in_0"/>
        <vehicle id="a.26" speed="9.535287" pos="154.191763" lane="in_0"/>
        <vehicle id="a.27" speed="13.002234" pos="132.453535" lane="in_0"/>
        <vehicle id="a.28" speed="15.325559" pos="94.046824" lane="in_0"/>
        <vehicle id="a.29" speed="13.634478" pos="51.657276" lane="in_0"/>
        <vehicle id="a.30" speed="5.323793" pos="15.478168" lane="in_0"/>
        <vehicle id="a.31" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="12.007882" pos="175.513685" lane="out_0"/>
        <vehicle id="b.7" speed="13.746435" pos="130.795331" lane="out_0"/>
        <vehicle id="b.8" speed="12.703713" pos="79.331897" lane="out_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="a.16" speed="14.994250" pos="214.380414" lane="out_0"/>
        <vehicle id="a.17" speed="11.027121" pos="65.610128" lane="out_0"/>
        <vehicle id="a.18" speed="11.935366" pos="45.182862" lane="out_0"/>
        <vehicle id="a.19" speed="9.306190" pos="14.291325" lane="out_0"/>
        <vehicle id="a.20" speed="7.764781" pos="9.357862" lane=":J_0_0"/>
        <vehicle id="a.21" speed="7.255310" pos="292.519520" lane="in_0"/>
        <vehicle id="a.22" speed="5.016488" pos="275.209937" lane="in_0"/>
        <vehicle id="a.23" speed="3.466475" pos="261.390769" lane="in_0"/>
        <vehicle id="a.24" speed="8.315538" pos="243.600053" lane="in_0"/>
        <vehicle id="a.25" speed="10.473249" pos="184.678440" lane="in_0"/>
        <vehicle id="a.26" speed="10.887859" pos="165.079622" lane="in_0"/>
        <vehicle id="a.27" speed="10.201766" pos="142.655301" lane="in_0"/>
        <vehicle id="a.28" speed="15.204638" pos="109.251462" lane="in_0"/>
        <vehicle id="a.29" speed="14.325176" pos="65.982452" lane="in_0"/>
        <vehicle id="a.30" speed="7.353601" pos="22.831769" lane="in_0"/>
        <vehicle id="a.31" speed="2.370775" pos="7.470775" lane="in_0"/>
        <vehicle id="b.6" speed="12.943769" pos="188.457454" lane="out_0"/>
        <vehicle id="b.7" speed="13.496850" pos="144.292180" lane="out_0"/>
        <vehicle id="b.8" speed="13.056616" pos="92.388512" lane="out_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="a.17" speed="11.882777" pos="77.492905" lane="out_0"/>
        <vehicle id="a.18" speed="11.318684" pos="56.501547" lane="out_0"/>
        <vehicle id="a.19" speed="10.819696" pos="25.111020" lane="out_0"/>
        <vehicle id="a.20" speed="8.245402" pos="5.103264" lane="out_0"/>
        <vehicle id="a.21" speed="6.516999" pos="299.036518" lane="in_0"/>
        <vehicle id="a.22" speed="7.394597" pos="282.604534" lane="in_0"/>
        <vehicle id="a.23" speed="4.881985" pos="266.272754" lane="in_0"/>
        <vehicle id="a.24" speed="6.103629" pos="249.703683" lane="in_0"/>
        <vehicle id="a.25" speed="10.698236" pos="195.376677" lane="in_0"/>
        <vehicle id="a.26" speed="10.801531" pos="175.881153" lane="in_0"/>
        <vehicle id="a.27" speed="12.190654" pos="154.845955" lane="in_0"/>
        <vehicle id="a.28" speed="13.856119" pos="123.107582" lane="in_0"/>
        <vehicle id="a.29" speed="14.040385" pos="80.022837" lane="in_0"/>
        <vehicle id="a.30" speed="8.942066" pos="31.773835" lane="in_0"/>
        <vehicle id="a.31" speed="4.800446" pos="12.271221" lane="in_0"/>
        <vehicle id="b.6" speed="14.642754" pos="203.100209" lane="out_0"/>
        <vehicle id="b.7" speed="13.792443" pos="158.084623" lane="out_0"/>
        <vehicle id="b.8" speed="12.108152" pos="104.496664" lane="out_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="a.17" speed="11.358755" pos="88.851660" lane="out_0"/>
        <vehicle id="a.18" speed="11.365653" pos="67.867200" lane="out_0"/>
        <vehicle id="a.19" speed="12.920034" pos="38.031055" lane="out_0"/>
        <vehicle id="a.20" speed="10.045677" pos="15.148941" lane="out_0"/>
        <vehicle id="a.21" speed="6.517160" pos="5.553678" lane=":J_0_0"/>
        <vehicle id="a.22" speed="7.177051" pos="289.781585" lane="in_0"/>
        <vehicle id="a.23" speed="6.295304" pos="272.568058" lane="in_0"/>
        <vehicle id="a.24" speed="6.213063" pos="255.916746" lane="in_0"/>
        <vehicle id="a.25" speed="10.246527" pos="205.623204" lane="in_0"/>
        <vehicle id="a.26" speed="9.928455" pos="185.809608" lane="in_0"/>
        <vehicle id="a.27" speed="10.604474" pos="165.450429" lane="in_0"/>
        <vehicle id="a.28" speed="14.668748" pos="137.776330" lane="in_0"/>
        <vehicle id="a.29" speed="14.603563" pos="94.626400" lane="in_0"/>
        <vehicle id="a.30" speed="11.541918" pos="43.315754" lane="in_0"/>
        <vehicle id="a.31" speed="6.973057" pos="19.244278" lane="in_0"/>
        <vehicle id="a.32" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.6" speed="13.714500" pos="216.814708" lane="out_0"/>
        <vehicle id="b.7" speed="14.194586" pos="172.279209" lane="out_0"/>
        <vehicle id="b.8" speed="12.140757" pos="116.637421" lane="out_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="a.17" speed="10.873697" pos="99.725358" lane="out_0"/>
        <vehicle id="a.18" speed="11.886479" pos="79.753678" lane="out_0"/>
        <vehicle id="a.19" speed="12.562754" pos="50.593808" lane="out_0"/>
        <vehicle id="a.20" speed="11.642518" pos="26.791459" lane="out_0"/>
        <vehicle id="a.21" speed="6.566593" pos="12.120271" lane=":J_0_0"/>
        <vehicle id="a.22" speed="6.513734" pos="296.295319" lane="in_0"/>
        <vehicle id="a.23" speed="7.809175" pos="280.377233" lane="in_0"/>
        <vehicle id="a.24" speed="6.721235" pos="262.637981" lane="in_0"/>
        <vehicle id="a.25" speed="10.923628" pos="216.546831" lane="in_0"/>
        <vehicle id="a.26" speed="9.946788" pos="195.756396" lane="in_0"/>
        <vehicle id="a.27" speed="10.774150" pos="176.224579" lane="in_0"/>
        <vehicle id="a.28" speed="12.439711" pos="150.216040" lane="in_0"/>
        <vehicle id="a.29" speed="13.709909" pos="108.336309" lane="in_0"/>
        <vehicle id="a.30" speed="13.808230" pos="57.123984" lane="in_0"/>
        <vehicle id="a.31" speed="9.194411" pos="28.438689" lane="in_0"/>
        <vehicle id="a.32" speed="1.441979" pos="6.541979" lane="in_0"/>
        <vehicle id="b.7" speed="14.539978" pos="186.819187" lane="out_0"/>
        <vehicle id="b.8" speed="12.059372" pos="128.696793" lane="out_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="a.17" speed="10.927331" pos="110.652688" lane="out_0"/>
        <vehicle id="a.18" speed="10.878457" pos="90.632135" lane="out_0"/>
        <vehicle id="a.19" speed="13.076791" pos="63.670600" lane="out_0"/>
        <vehicle id="a.20" speed="12.469285" pos="39.260744" lane="out_0"/>
        <vehicle id="a.21" speed="6.453391" pos="6.073662" lane="out_0"/>
        <vehicle id="a.22" speed="7.032753" pos="3.328072" lane=":J_0_0"/>
        <vehicle id="a.23" speed="6.903091" pos="287.280324" lane="in_0"/>
        <vehicle id="a.24" speed="8.005918" pos="270.643898" lane="in_0"/>
        <vehicle id="a.25" speed="11.006746" pos="227.553577" lane="in_0"/>
        <vehicle id="a.26" speed="11.269825" pos="207.026221" lane="in_0"/>
        <vehicle id="a.27" speed="9.946084" pos="186.170663" lane="in_0"/>
        <vehicle id="a.28" speed="12.293924" pos="162.509965" lane="in_0"/>
        <vehicle id="a.29" speed="13.818083" pos="122.154393" lane="in_0"/>
        <vehicle id="a.30" speed="14.515339" pos="71.639323" lane="in_0"/>
        <vehicle id="a.31" speed="10.857814" pos="39.296502" lane="in_0"/>
        <vehicle id="a.32" speed="3.038217" pos="9.580196" lane="in_0"/>
        <vehicle id="b.7" speed="13.852869" pos="200.672056" lane="out_0"/>
        <vehicle id="b.8" speed="12.387675" pos="141.084468" lane="out_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="a.17" speed="11.480021" pos="122.132710" lane="out_0"/>
        <vehicle id="a.18" speed="11.258111" pos="101.890246" lane="out_0"/>
        <vehicle id="a.19" speed="13.435721" pos="77.106320" lane="out_0"/>
        <vehicle id="a.20" speed="13.544488" pos="52.805232" lane="out_0"/>
        <vehicle id="a.21" speed="8.973627" pos="15.047290" lane="out_0"/>
        <vehicle id="a.22" speed="6.579171" pos="9.907244" lane=":J_0_0"/>
        <vehicle id="a.23" speed="7.110577" pos="294.390900" lane="in_0"/>
        <vehicle id="a.24" speed="7.545565" pos="278.189463" lane="in_0"/>
        <vehicle id="a.25" speed="10.139293" pos="237.692870" lane="in_0"/>
        <vehicle id="a.26" speed="11.331441" pos="218.357662" lane="in_0"/>
        <vehicle id="a.27" speed="11.743256" pos="197.913919" lane="in_0"/>
        <vehicle id="a.28" speed="11.247531" pos="173.757496" lane="in_0"/>
        <vehicle id="a.29" speed="14.305736" pos="136.460129" lane="in_0"/>
        <vehicle id="a.30" speed="14.267999" pos="85.907322" lane="in_0"/>
        <vehicle id="a.31" speed="11.887126" pos="51.183628" lane="in_0"/>
        <vehicle id="a.32" speed="4.801138" pos="14.381334" lane="in_0"/>
        <vehicle id="a.33" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.7" speed="14.388025" pos="215.060081" lane="out_0"/>
        <vehicle id="b.8" speed="12.222474" pos="153.306942" lane="out_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="a.17" speed="10.939930" pos="133.072640" lane="out_0"/>
        <vehicle id="a.18" speed="11.816267" pos="113.706513" lane="out_0"/>
        <vehicle id="a.19" speed="12.170440" pos="89.276760" lane="out_0"/>
        <vehicle id="a.20" speed="14.288508" pos="67.093740" lane="out_0"/>
        <vehicle id="a.21" speed="10.330155" pos="25.377444" lane="out_0"/>
        <vehicle id="a.22" speed="7.804258" pos="5.211502" lane="out_0"/>
        <vehicle id="a.23" speed="6.098299" pos="0.489199" lane=":J_0_0"/>
        <vehicle id="a.24" speed="6.974650" pos="285.164113" lane="in_0"/>
        <vehicle id="a.25" speed="10.338505" pos="248.031375" lane="in_0"/>
        <vehicle id="a.26" speed="9.543426" pos="227.901088" lane="in_0"/>
        <vehicle id="a.27" speed="10.733400" pos="208.647319" lane="in_0"/>
        <vehicle id="a.28" speed="12.965040" pos="186.722536" lane="in_0"/>
        <vehicle id="a.29" speed="13.686198" pos="150.146327" lane="in_0"/>
        <vehicle id="a.30" speed="13.456395" pos="99.363717" lane="in_0"/>
        <vehicle id="a.31" speed="12.296813" pos="63.480442" lane="in_0"/>
        <vehicle id="a.32" speed="6.119563" pos="20.500897" lane="in_0"/>
        <vehicle id="a.33" speed="1.571860" pos="6.671860" lane="in_0"/>
        <vehicle id="b.8" speed="12.361373" pos="165.668315" lane="out_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="a.17" speed="11.766102" pos="144.838741" lane="out_0"/>
        <vehicle id="a.18" speed="11.004625" pos="124.711138" lane="out_0"/>
        <vehicle id="a.19" speed="12.379939" pos="101.656699" lane="out_0"/>
        <vehicle id="a.20" speed="12.773059" pos="79.866798" lane="out_0"/>
        <vehicle id="a.21" speed="12.231376" pos="37.608820" lane="out_0"/>
        <vehicle id="a.22" speed="9.487244" pos="14.698746" lane="out_0"/>
        <vehicle id="a.23" speed="8.568935" pos="9.058134" lane=":J_0_0"/>
        <vehicle id="a.24" speed="6.222591" pos="291.386705" lane="in_0"/>
        <vehicle id="a.25" speed="11.151751" pos="259.183126" lane="in_0"/>
        <vehicle id="a.26" speed="10.621863" pos="238.522951" lane="in_0"/>
        <vehicle id="a.27" speed="9.914613" pos="218.561932" lane="in_0"/>
        <vehicle id="a.28" speed="10.715704" pos="197.438240" lane="in_0"/>
        <vehicle id="a.29" speed="14.306784" pos="164.453112" lane="in_0"/>
        <vehicle id="a.30" speed="13.619885" pos="112.983602" lane="in_0"/>
        <vehicle id="a.31" speed="12.481001" pos="75.961443" lane="in_0"/>
        <vehicle id="a.32" speed="7.986003" pos="28.486900" lane="in_0"/>
        <vehicle id="a.33" speed="3.546389" pos="10.218249" lane="in_0"/>
        <vehicle id="b.8" speed="12.810611" pos="178.478926" lane="out_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="a.17" speed="11.279240" pos="156.117981" lane="out_0"/>
        <vehicle id="a.18" speed="11.181071" pos="135.892209" lane="out_0"/>
        <vehicle id="a.19" speed="11.432483" pos="113.089182" lane="out_0"/>
        <vehicle id="a.20" speed="12.736351" pos="92.603150" lane="out_0"/>
        <vehicle id="a.21" speed="11.751334" pos="49.360154" lane="out_0"/>
        <vehicle id="a.22" speed="11.587547" pos="26.286293" lane="out_0"/>
        <vehicle id="a.23" speed="8.249812" pos="4.807946" lane="out_0"/>
        <vehicle id="a.24" speed="7.730390" pos="299.117094" lane="in_0"/>
        <vehicle id="a.25" speed="11.089647" pos="270.272773" lane="in_0"/>
        <vehicle id="a.26" speed="10.734487" pos="249.257438" lane="in_0"/>
        <vehicle id="a.27" speed="11.005679" pos="229.567611" lane="in_0"/>
        <vehicle id="a.28" speed="10.768476" pos="208.206716" lane="in_0"/>
        <vehicle id="a.29" speed="13.574445" pos="178.027556" lane="in_0"/>
        <vehicle id="a.30" speed="14.511930" pos="127.495532" lane="in_0"/>
        <vehicle id="a.31" speed="12.527261" pos="88.488704" lane="in_0"/>
        <vehicle id="a.32" speed="9.910199" pos="38.397098" lane="in_0"/>
        <vehicle id="a.33" speed="5.152371" pos="15.370620" lane="in_0"/>
        <vehicle id="a.34" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.8" speed="12.845238" pos="191.324165" lane="out_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="a.17" speed="10.843787" pos="166.961768" lane="out_0"/>
        <vehicle id="a.18" speed="10.519812" pos="146.412021" lane="out_0"/>
        <vehicle id="a.19" speed="11.447397" pos="124.536579" lane="out_0"/>
        <vehicle id="a.20" speed="11.793121" pos="104.396271" lane="out_0"/>
        <vehicle id="a.21" speed="11.690492" pos="61.050646" lane="out_0"/>
        <vehicle id="a.22" speed="12.106018" pos="38.392311" lane="out_0"/>
        <vehicle id="a.23" speed="10.648893" pos="15.456839" lane="out_0"/>
        <vehicle id="a.24" speed="6.958291" pos="6.075386" lane=":J_0_0"/>
        <vehicle id="a.25" speed="10.370123" pos="280.642896" lane="in_0"/>
        <vehicle id="a.26" speed="11.645644" pos="260.903083" lane="in_0"/>
        <vehicle id="a.27" speed="10.104104" pos="239.671715" lane="in_0"/>
        <vehicle id="a.28" speed="11.430004" pos="219.636720" lane="in_0"/>
        <vehicle id="a.29" speed="13.762857" pos="191.790414" lane="in_0"/>
        <vehicle id="a.30" speed="14.016836" pos="141.512368" lane="in_0"/>
        <vehicle id="a.31" speed="11.484588" pos="99.973292" lane="in_0"/>
        <vehicle id="a.32" speed="11.301121" pos="49.698219" lane="in_0"/>
        <vehicle id="a.33" speed="6.691743" pos="22.062363" lane="in_0"/>
        <vehicle id="a.34" speed="1.876341" pos="6.976341" lane="in_0"/>
        <vehicle id="b.8" speed="13.248232" pos="204.572397" lane="out_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="a.17" speed="11.131584" pos="178.093352" lane="out_0"/>
        <vehicle id="a.18" speed="10.500702" pos="156.912722" lane="out_0"/>
        <vehicle id="a.19" speed="11.168573" pos="135.705151" lane="out_0"/>
        <vehicle id="a.20" speed="11.035145" pos="115.431416" lane="out_0"/>
        <vehicle id="a.21" speed="11.770118" pos="72.820764" lane="out_0"/>
        <vehicle id="a.22" speed="12.600786" pos="50.993097" lane="out_0"/>
        <vehicle id="a.23" speed="12.459938" pos="27.916777" lane="out_0"/>
        <vehicle id="a.24" speed="6.274118" pos="12.349503" lane=":J_0_0"/>
        <vehicle id="a.25" speed="10.679640" pos="291.322536" lane="in_0"/>
        <vehicle id="a.26" speed="10.334927" pos="271.238009" lane="in_0"/>
        <vehicle id="a.27" speed="11.073720" pos="250.745436" lane="in_0"/>
        <vehicle id="a.28" speed="9.837004" pos="229.473724" lane="in_0"/>
        <vehicle id="a.29" speed="13.118483" pos="204.908896" lane="in_0"/>
        <vehicle id="a.30" speed="14.598361" pos="156.110729" lane="in_0"/>
        <vehicle id="a.31" speed="11.977722" pos="111.951015" lane="in_0"/>
        <vehicle id="a.32" speed="10.697798" pos="60.396017" lane="in_0"/>
        <vehicle id="a.33" speed="8.128782" pos="30.191145" lane="in_0"/>
        <vehicle id="a.34" speed="4.325891" pos="11.302233" lane="in_0"/>
        <vehicle id="b.8" speed="12.852146" pos="217.424543" lane="out_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="a.17" speed="11.718419" pos="189.811771" lane="out_0"/>
        <vehicle id="a.18" speed="11.372757" pos="168.285479" lane="out_0"/>
        <vehicle id="a.19" speed="11.286253" pos="146.991405" lane="out_0"/>
        <vehicle id="a.20" speed="11.259731" pos="126.691147" lane="out_0"/>
        <vehicle id="a.21" speed="12.424907" pos="85.245671" lane="out_0"/>
        <vehicle id="a.22" speed="12.147547" pos="63.140643" lane="out_0"/>
        <vehicle id="a.23" speed="12.417817" pos="40.334594" lane="out_0"/>
        <vehicle id="a.24" speed="7.063730" pos="6.913233" lane="out_0"/>
        <vehicle id="a.25" speed="8.074297" pos="299.396833" lane="in_0"/>
        <vehicle id="a.26" speed="11.267228" pos="282.505237" lane="in_0"/>
        <vehicle id="a.27" speed="10.396917" pos="261.142352" lane="in_0"/>
        <vehicle id="a.28" speed="10.724102" pos="240.197826" lane="in_0"/>
        <vehicle id="a.29" speed="11.710366" pos="216.619262" lane="in_0"/>
        <vehicle id="a.30" speed="13.548372" pos="169.659101" lane="in_0"/>
        <vehicle id="a.31" speed="12.211927" pos="124.162942" lane="in_0"/>
        <vehicle id="a.32" speed="10.692681" pos="71.088698" lane="in_0"/>
        <vehicle id="a.33" speed="9.639290" pos="39.830435" lane="in_0"/>
        <vehicle id="a.34" speed="5.632573" pos="16.934806" lane="in_0"/>
        <vehicle id="a.35" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="a.17" speed="11.426603" pos="201.238374" lane="out_0"/>
        <vehicle id="a.18" speed="12.207360" pos="180.492839" lane="out_0"/>
        <vehicle id="a.19" speed="11.348510" pos="158.339915" lane="out_0"/>
        <vehicle id="a.20" speed="11.291950" pos="137.983097" lane="out_0"/>
        <vehicle id="a.21" speed="12.128381" pos="97.374051" lane="out_0"/>
        <vehicle id="a.22" speed="12.908557" pos="76.049200" lane="out_0"/>
        <vehicle id="a.23" speed="12.428602" pos="52.763195" lane="out_0"/>
        <vehicle id="a.24" speed="8.586544" pos="15.499777" lane="out_0"/>
        <vehicle id="a.25" speed="6.271192" pos="5.668025" lane=":J_0_0"/>
        <vehicle id="a.26" speed="7.971765" pos="290.477002" lane="in_0"/>
        <vehicle id="a.27" speed="11.159726" pos="272.302079" lane="in_0"/>
        <vehicle id="a.28" speed="10.699166" pos="250.896991" lane="in_0"/>
        <vehicle id="a.29" speed="11.589891" pos="228.209153" lane="in_0"/>
        <vehicle id="a.30" speed="14.329412" pos="183.988513" lane="in_0"/>
        <vehicle id="a.31" speed="11.898727" pos="136.061669" lane="in_0"/>
        <vehicle id="a.32" speed="11.785291" pos="82.873989" lane="in_0"/>
        <vehicle id="a.33" speed="11.470939" pos="51.301374" lane="in_0"/>
        <vehicle id="a.34" speed="7.181941" pos="24.116747" lane="in_0"/>
        <vehicle id="a.35" speed="1.517870" pos="6.617870" lane="in_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="a.17" speed="11.790771" pos="213.029146" lane="out_0"/>
        <vehicle id="a.18" speed="11.383528" pos="191.876367" lane="out_0"/>
        <vehicle id="a.19" speed="12.664865" pos="171.004781" lane="out_0"/>
        <vehicle id="a.20" speed="11.482592" pos="149.465688" lane="out_0"/>
        <vehicle id="a.21" speed="12.468271" pos="109.842322" lane="out_0"/>
        <vehicle id="a.22" speed="12.447719" pos="88.496919" lane="out_0"/>
        <vehicle id="a.23" speed="13.264629" pos="66.027825" lane="out_0"/>
        <vehicle id="a.24" speed="10.345490" pos="25.845268" lane="out_0"/>
        <vehicle id="a.25" speed="6.284597" pos="11.952622" lane=":J_0_0"/>
        <vehicle id="a.26" speed="6.087555" pos="296.564556" lane="in_0"/>
        <vehicle id="a.27" speed="8.145712" pos="280.447791" lane="in_0"/>
        <vehicle id="a.28" speed="11.812148" pos="262.709140" lane="in_0"/>
        <vehicle id="a.29" speed="11.261935" pos="239.471088" lane="in_0"/>
        <vehicle id="a.30" speed="13.510924" pos="197.499437" lane="in_0"/>
        <vehicle id="a.31" speed="11.467307" pos="147.528976" lane="in_0"/>
        <vehicle id="a.32" speed="11.265099" pos="94.139088" lane="in_0"/>
        <vehicle id="a.33" speed="11.970102" pos="63.271476" lane="in_0"/>
        <vehicle id="a.34" speed="9.528288" pos="33.645035" lane="in_0"/>
        <vehicle id="a.35" speed="2.864880" pos="9.482750" lane="in_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="a.18" speed="11.383813" pos="203.260180" lane="out_0"/>
        <vehicle id="a.19" speed="10.777261" pos="181.782042" lane="out_0"/>
        <vehicle id="a.20" speed="12.027878" pos="161.493567" lane="out_0"/>
        <vehicle id="a.21" speed="12.102517" pos="121.944840" lane="out_0"/>
        <vehicle id="a.22" speed="11.771112" pos="100.268031" lane="out_0"/>
        <vehicle id="a.23" speed="13.139511" pos="79.167336" lane="out_0"/>
        <vehicle id="a.24" speed="12.844603" pos="38.689870" lane="out_0"/>
        <vehicle id="a.25" speed="5.994309" pos="5.446931" lane="out_0"/>
        <vehicle id="a.26" speed="6.434944" pos="2.999500" lane=":J_0_0"/>
        <vehicle id="a.27" speed="7.190105" pos="287.637896" lane="in_0"/>
        <vehicle id="a.28" speed="8.976347" pos="271.685487" lane="in_0"/>
        <vehicle id="a.29" speed="12.275780" pos="251.746869" lane="in_0"/>
        <vehicle id="a.30" speed="13.886813" pos="211.386250" lane="in_0"/>
        <vehicle id="a.31" speed="11.825308" pos="159.354284" lane="in_0"/>
        <vehicle id="a.32" speed="10.876114" pos="105.015202" lane="in_0"/>
        <vehicle id="a.33" speed="12.875499" pos="76.146975" lane="in_0"/>
        <vehicle id="a.34" speed="11.179585" pos="44.824620" lane="in_0"/>
        <vehicle id="a.35" speed="4.377445" pos="13.860195" lane="in_0"/>
        <vehicle id="a.36" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="a.18" speed="13.937631" pos="217.197811" lane="out_0"/>
        <vehicle id="a.19" speed="11.480293" pos="193.262334" lane="out_0"/>
        <vehicle id="a.20" speed="10.976397" pos="172.469964" lane="out_0"/>
        <vehicle id="a.21" speed="12.413313" pos="134.358152" lane="out_0"/>
        <vehicle id="a.22" speed="11.612225" pos="111.880256" lane="out_0"/>
        <vehicle id="a.23" speed="12.332152" pos="91.499488" lane="out_0"/>
        <vehicle id="a.24" speed="12.797420" pos="51.487291" lane="out_0"/>
        <vehicle id="a.25" speed="7.964928" pos="13.411859" lane="out_0"/>
        <vehicle id="a.26" speed="6.602581" pos="9.602082" lane=":J_0_0"/>
        <vehicle id="a.27" speed="6.422097" pos="294.059992" lane="in_0"/>
        <vehicle id="a.28" speed="6.536932" pos="278.222419" lane="in_0"/>
        <vehicle id="a.29" speed="9.913937" pos="261.660806" lane="in_0"/>
        <vehicle id="a.30" speed="13.735538" pos="225.121788" lane="in_0"/>
        <vehicle id="a.31" speed="11.696982" pos="171.051266" lane="in_0"/>
        <vehicle id="a.32" speed="10.970967" pos="115.986169" lane="in_0"/>
        <vehicle id="a.33" speed="12.611341" pos="88.758317" lane="in_0"/>
        <vehicle id="a.34" speed="10.242327" pos="55.066947" lane="in_0"/>
        <vehicle id="a.35" speed="5.716745" pos="19.576940" lane="in_0"/>
        <vehicle id="a.36" speed="1.228814" pos="6.328814" lane="in_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="a.19" speed="12.328005" pos="205.590340" lane="out_0"/>
        <vehicle id="a.20" speed="11.074307" pos="183.544271" lane="out_0"/>
        <vehicle id="a.21" speed="11.527835" pos="145.885988" lane="out_0"/>
        <vehicle id="a.22" speed="12.312202" pos="124.192458" lane="out_0"/>
        <vehicle id="a.23" speed="10.770396" pos="102.269884" lane="out_0"/>
        <vehicle id="a.24" speed="12.549998" pos="64.037289" lane="out_0"/>
        <vehicle id="a.25" speed="9.323361" pos="22.735220" lane="out_0"/>
        <vehicle id="a.26" speed="7.059271" pos="4.161353" lane="out_0"/>
        <vehicle id="a.27" speed="6.580306" pos="0.640299" lane=":J_0_0"/>
        <vehicle id="a.28" speed="6.531416" pos="284.753835" lane="in_0"/>
        <vehicle id="a.29" speed="7.283449" pos="268.944255" lane="in_0"/>
        <vehicle id="a.30" speed="13.595652" pos="238.717440" lane="in_0"/>
        <vehicle id="a.31" speed="11.979562" pos="183.030828" lane="in_0"/>
        <vehicle id="a.32" speed="10.935122" pos="126.921291" lane="in_0"/>
        <vehicle id="a.33" speed="12.979982" pos="101.738298" lane="in_0"/>
        <vehicle id="a.34" speed="11.463489" pos="66.530436" lane="in_0"/>
        <vehicle id="a.35" speed="7.279300" pos="26.856240" lane="in_0"/>
        <vehicle id="a.36" speed="3.392850" pos="9.721664" lane="in_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="a.19" speed="13.216821" pos="218.807160" lane="out_0"/>
        <vehicle id="a.20" speed="11.872253" pos="195.416523" lane="out_0"/>
        <vehicle id="a.21" speed="11.715438" pos="157.601426" lane="out_0"/>
        <vehicle id="a.22" speed="11.289199" pos="135.481657" lane="out_0"/>
        <vehicle id="a.23" speed="12.962562" pos="115.232446" lane="out_0"/>
        <vehicle id="a.24" speed="12.002279" pos="76.039568" lane="out_0"/>
        <vehicle id="a.25" speed="10.995694" pos="33.730914" lane="out_0"/>
        <vehicle id="a.26" speed="9.490769" pos="13.652122" lane="out_0"/>
        <vehicle id="a.27" speed="6.985761" pos="7.626060" lane=":J_0_0"/>
        <vehicle id="a.28" speed="6.687601" pos="291.441436" lane="in_0"/>
        <vehicle id="a.29" speed="6.726702" pos="275.670957" lane="in_0"/>
        <vehicle id="a.30" speed="11.819359" pos="250.536799" lane="in_0"/>
        <vehicle id="a.31" speed="11.444822" pos="194.475650" lane="in_0"/>
        <vehicle id="a.32" speed="10.706777" pos="137.628067" lane="in_0"/>
        <vehicle id="a.33" speed="12.082809" pos="113.821107" lane="in_0"/>
        <vehicle id="a.34" speed="10.438364" pos="76.968800" lane="in_0"/>
        <vehicle id="a.35" speed="9.790202" pos="36.646442" lane="in_0"/>
        <vehicle id="a.36" speed="5.889474" pos="15.611138" lane="in_0"/>
        <vehicle id="a.37" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="a.20" speed="13.765306" pos="209.181830" lane="out_0"/>
        <vehicle id="a.21" speed="11.661749" pos="169.263175" lane="out_0"/>
        <vehicle id="a.22" speed="11.490703" pos="146.972360" lane="out_0"/>
        <vehicle id="a.23" speed="11.125722" pos="126.358168" lane="out_0"/>
        <vehicle id="a.24" speed="12.382558" pos="88.422127" lane="out_0"/>
        <vehicle id="a.25" speed="11.106559" pos="44.837473" lane="out_0"/>
        <vehicle id="a.26" speed="11.034237" pos="24.686359" lane="out_0"/>
        <vehicle id="a.27" speed="8.961224" pos="4.087284" lane="out_0"/>
        <vehicle id="a.28" speed="7.045049" pos="298.486485" lane="in_0"/>
        <vehicle id="a.29" speed="6.204116" pos="281.875073" lane="in_0"/>
        <vehicle id="a.30" speed="10.312545" pos="260.849345" lane="in_0"/>
        <vehicle id="a.31" speed="11.763752" pos="206.239402" lane="in_0"/>
        <vehicle id="a.32" speed="11.230406" pos="148.858473" lane="in_0"/>
        <vehicle id="a.33" speed="11.628975" pos="125.450082" lane="in_0"/>
        <vehicle id="a.34" speed="10.505090" pos="87.473889" lane="in_0"/>
        <vehicle id="a.35" speed="11.892521" pos="48.538964" lane="in_0"/>
        <vehicle id="a.36" speed="7.925729" pos="23.536867" lane="in_0"/>
        <vehicle id="a.37" speed="2.501709" pos="7.601709" lane="in_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="a.21" speed="11.957047" pos="181.220222" lane="out_0"/>
        <vehicle id="a.22" speed="11.831742" pos="158.804102" lane="out_0"/>
        <vehicle id="a.23" speed="11.493459" pos="137.851627" lane="out_0"/>
        <vehicle id="a.24" speed="12.384126" pos="100.806253" lane="out_0"/>
        <vehicle id="a.25" speed="11.405321" pos="56.242794" lane="out_0"/>
        <vehicle id="a.26" speed="10.529785" pos="35.216144" lane="out_0"/>
        <vehicle id="a.27" speed="11.474683" pos="15.561967" lane="out_0"/>
        <vehicle id="a.28" speed="9.059695" pos="7.546180" lane=":J_0_0"/>
        <vehicle id="a.29" speed="7.458567" pos="289.333640" lane="in_0"/>
        <vehicle id="a.30" speed="9.076584" pos="269.925929" lane="in_0"/>
        <vehicle id="a.31" speed="12.654495" pos="218.893897" lane="in_0"/>
        <vehicle id="a.32" speed="11.035399" pos="159.893872" lane="in_0"/>
        <vehicle id="a.33" speed="12.040235" pos="137.490318" lane="in_0"/>
        <vehicle id="a.34" speed="10.294755" pos="97.768644" lane="in_0"/>
        <vehicle id="a.35" speed="13.475370" pos="62.014333" lane="in_0"/>
        <vehicle id="a.36" speed="9.844335" pos="33.381202" lane="in_0"/>
        <vehicle id="a.37" speed="4.476843" pos="12.078552" lane="in_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="a.21" speed="12.504042" pos="193.724263" lane="out_0"/>
        <vehicle id="a.22" speed="12.212857" pos="171.016959" lane="out_0"/>
        <vehicle id="a.23" speed="11.141991" pos="148.993618" lane="out_0"/>
        <vehicle id="a.24" speed="12.305723" pos="113.111976" lane="out_0"/>
        <vehicle id="a.25" speed="10.872712" pos="67.115506" lane="out_0"/>
        <vehicle id="a.26" speed="11.821022" pos="47.037166" lane="out_0"/>
        <vehicle id="a.27" speed="10.766803" pos="26.328770" lane="out_0"/>
        <vehicle id="a.28" speed="8.702799" pos="3.748980" lane="out_0"/>
        <vehicle id="a.29" speed="8.631414" pos="297.965054" lane="in_0"/>
        <vehicle id="a.30" speed="8.795892" pos="278.721821" lane="in_0"/>
        <vehicle id="a.31" speed="12.340100" pos="231.233998" lane="in_0"/>
        <vehicle id="a.32" speed="11.555222" pos="171.449094" lane="in_0"/>
        <vehicle id="a.33" speed="11.797339" pos="149.287657" lane="in_0"/>
        <vehicle id="a.34" speed="11.475637" pos="109.244281" lane="in_0"/>
        <vehicle id="a.35" speed="14.626749" pos="76.641083" lane="in_0"/>
        <vehicle id="a.36" speed="11.828480" pos="45.209682" lane="in_0"/>
        <vehicle id="a.37" speed="5.826833" pos="17.905385" lane="in_0"/>
        <vehicle id="a.38" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="a.21" speed="12.191066" pos="205.915329" lane="out_0"/>
        <vehicle id="a.22" speed="12.308144" pos="183.325103" lane="out_0"/>
        <vehicle id="a.23" speed="12.220668" pos="161.214286" lane="out_0"/>
        <vehicle id="a.24" speed="12.598747" pos="125.710723" lane="out_0"/>
        <vehicle id="a.25" speed="10.275916" pos="77.391422" lane="out_0"/>
        <vehicle id="a.26" speed="10.669242" pos="57.706408" lane="out_0"/>
        <vehicle id="a.27" speed="10.993515" pos="37.322285" lane="out_0"/>
        <vehicle id="a.28" speed="10.112331" pos="13.861311" lane="out_0"/>
        <vehicle id="a.29" speed="7.572183" pos="5.537236" lane=":J_0_0"/>
        <vehicle id="a.30" speed="9.730396" pos="288.452217" lane="in_0"/>
        <vehicle id="a.31" speed="12.652112" pos="243.886110" lane="in_0"/>
        <vehicle id="a.32" speed="10.923115" pos="182.372210" lane="in_0"/>
        <vehicle id="a.33" speed="11.487930" pos="160.775586" lane="in_0"/>
        <vehicle id="a.34" speed="10.352425" pos="119.596706" lane="in_0"/>
        <vehicle id="a.35" speed="15.048284" pos="91.689367" lane="in_0"/>
        <vehicle id="a.36" speed="13.215085" pos="58.424767" lane="in_0"/>
        <vehicle id="a.37" speed="7.848276" pos="25.753662" lane="in_0"/>
        <vehicle id="a.38" speed="2.567745" pos="7.667745" lane="in_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="a.21" speed="12.438454" pos="218.353784" lane="out_0"/>
        <vehicle id="a.22" speed="12.538387" pos="195.863490" lane="out_0"/>
        <vehicle id="a.23" speed="12.624334" pos="173.838621" lane="out_0"/>
        <vehicle id="a.24" speed="12.845696" pos="138.556419" lane="out_0"/>
        <vehicle id="a.25" speed="11.283757" pos="88.675179" lane="out_0"/>
        <vehicle id="a.26" speed="10.416040" pos="68.122448" lane="out_0"/>
        <vehicle id="a.27" speed="10.397459" pos="47.719744" lane="out_0"/>
        <vehicle id="a.28" speed="12.618165" pos="26.479475" lane="out_0"/>
        <vehicle id="a.29" speed="7.862695" pos="0.899931" lane="out_0"/>
        <vehicle id="a.30" speed="7.943060" pos="296.395277" lane="in_0"/>
        <vehicle id="a.31" speed="11.609742" pos="255.495852" lane="in_0"/>
        <vehicle id="a.32" speed="11.691027" pos="194.063237" lane="in_0"/>
        <vehicle id="a.33" speed="11.498573" pos="172.274159" lane="in_0"/>
        <vehicle id="a.34" speed="11.443333" pos="131.040040" lane="in_0"/>
        <vehicle id="a.35" speed="13.370027" pos="105.059394" lane="in_0"/>
        <vehicle id="a.36" speed="13.178835" pos="71.603602" lane="in_0"/>
        <vehicle id="a.37" speed="9.926860" pos="35.680522" lane="in_0"/>
        <vehicle id="a.38" speed="4.869360" pos="12.537105" lane="in_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="a.22" speed="12.412938" pos="208.276428" lane="out_0"/>
        <vehicle id="a.23" speed="12.760194" pos="186.598814" lane="out_0"/>
        <vehicle id="a.24" speed="12.998584" pos="151.555003" lane="out_0"/>
        <vehicle id="a.25" speed="11.378694" pos="100.053872" lane="out_0"/>
        <vehicle id="a.26" speed="10.781638" pos="78.904087" lane="out_0"/>
        <vehicle id="a.27" speed="10.899793" pos="58.619537" lane="out_0"/>
        <vehicle id="a.28" speed="11.413704" pos="37.893180" lane="out_0"/>
        <vehicle id="a.29" speed="10.452923" pos="11.352855" lane="out_0"/>
        <vehicle id="a.30" speed="7.774680" pos="4.169956" lane=":J_0_0"/>
        <vehicle id="a.31" speed="11.440403" pos="266.936255" lane="in_0"/>
        <vehicle id="a.32" speed="10.659551" pos="204.722788" lane="in_0"/>
        <vehicle id="a.33" speed="12.446194" pos="184.720353" lane="in_0"/>
        <vehicle id="a.34" speed="10.923505" pos="141.963544" lane="in_0"/>
        <vehicle id="a.35" speed="12.810536" pos="117.869930" lane="in_0"/>
        <vehicle id="a.36" speed="13.606539" pos="85.210141" lane="in_0"/>
        <vehicle id="a.37" speed="11.458590" pos="47.139112" lane="in_0"/>
        <vehicle id="a.38" speed="6.942871" pos="19.479976" lane="in_0"/>
        <vehicle id="a.39" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="a.23" speed="11.844873" pos="198.443687" lane="out_0"/>
        <vehicle id="a.24" speed="11.848398" pos="163.403401" lane="out_0"/>
        <vehicle id="a.25" speed="11.218308" pos="111.272180" lane="out_0"/>
        <vehicle id="a.26" speed="11.529537" pos="90.433624" lane="out_0"/>
        <vehicle id="a.27" speed="10.393367" pos="69.012904" lane="out_0"/>
        <vehicle id="a.28" speed="11.150893" pos="49.044072" lane="out_0"/>
        <vehicle id="a.29" speed="12.664371" pos="24.017225" lane="out_0"/>
        <vehicle id="a.30" speed="7.169800" pos="11.339756" lane=":J_0_0"/>
        <vehicle id="a.31" speed="12.030751" pos="278.967006" lane="in_0"/>
        <vehicle id="a.32" speed="10.977895" pos="215.700683" lane="in_0"/>
        <vehicle id="a.33" speed="10.805429" pos="195.525782" lane="in_0"/>
        <vehicle id="a.34" speed="10.352757" pos="152.316302" lane="in_0"/>
        <vehicle id="a.35" speed="12.755548" pos="130.625478" lane="in_0"/>
        <vehicle id="a.36" speed="12.633252" pos="97.843393" lane="in_0"/>
        <vehicle id="a.37" speed="12.062269" pos="59.201381" lane="in_0"/>
        <vehicle id="a.38" speed="9.036288" pos="28.516264" lane="in_0"/>
        <vehicle id="a.39" speed="1.528472" pos="6.628472" lane="in_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="a.23" speed="14.320561" pos="212.764248" lane="out_0"/>
        <vehicle id="a.24" speed="12.668736" pos="176.072137" lane="out_0"/>
        <vehicle id="a.25" speed="10.587310" pos="121.859490" lane="out_0"/>
        <vehicle id="a.26" speed="11.524378" pos="101.958002" lane="out_0"/>
        <vehicle id="a.27" speed="12.009413" pos="81.022316" lane="out_0"/>
        <vehicle id="a.28" speed="10.469001" pos="59.513074" lane="out_0"/>
        <vehicle id="a.29" speed="12.415819" pos="36.433045" lane="out_0"/>
        <vehicle id="a.30" speed="7.677861" pos="6.517617" lane="out_0"/>
        <vehicle id="a.31" speed="12.587764" pos="291.554770" lane="in_0"/>
        <vehicle id="a.32" speed="11.656957" pos="227.357640" lane="in_0"/>
        <vehicle id="a.33" speed="10.280369" pos="205.806151" lane="in_0"/>
        <vehicle id="a.34" speed="11.316240" pos="163.632542" lane="in_0"/>
        <vehicle id="a.35" speed="11.360602" pos="141.986080" lane="in_0"/>
        <vehicle id="a.36" speed="12.970054" pos="110.813447" lane="in_0"/>
        <vehicle id="a.37" speed="11.971859" pos="71.173240" lane="in_0"/>
        <vehicle id="a.38" speed="10.937635" pos="39.453899" lane="in_0"/>
        <vehicle id="a.39" speed="3.396933" pos="10.025405" lane="in_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="a.24" speed="12.724330" pos="188.796467" lane="out_0"/>
        <vehicle id="a.25" speed="10.532306" pos="132.391796" lane="out_0"/>
        <vehicle id="a.26" speed="10.356350" pos="112.314352" lane="out_0"/>
        <vehicle id="a.27" speed="12.123403" pos="93.145719" lane="out_0"/>
        <vehicle id="a.28" speed="11.475152" pos="70.988225" lane="out_0"/>
        <vehicle id="a.29" speed="11.622539" pos="48.055583" lane="out_0"/>
        <vehicle id="a.30" speed="9.180400" pos="15.698017" lane="out_0"/>
        <vehicle id="a.31" speed="8.274533" pos="299.829303" lane="in_0"/>
        <vehicle id="a.32" speed="10.681774" pos="238.039414" lane="in_0"/>
        <vehicle id="a.33" speed="11.701614" pos="217.507765" lane="in_0"/>
        <vehicle id="a.34" speed="10.921645" pos="174.554187" lane="in_0"/>
        <vehicle id="a.35" speed="11.427309" pos="153.413389" lane="in_0"/>
        <vehicle id="a.36" speed="13.561599" pos="124.375046" lane="in_0"/>
        <vehicle id="a.37" speed="12.574035" pos="83.747275" lane="in_0"/>
        <vehicle id="a.38" speed="13.315360" pos="52.769259" lane="in_0"/>
        <vehicle id="a.39" speed="5.129243" pos="15.154647" lane="in_0"/>
        <vehicle id="a.40" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="a.24" speed="13.072997" pos="201.869464" lane="out_0"/>
        <vehicle id="a.25" speed="10.667905" pos="143.059701" lane="out_0"/>
        <vehicle id="a.26" speed="9.947940" pos="122.262292" lane="out_0"/>
        <vehicle id="a.27" speed="9.749247" pos="102.894966" lane="out_0"/>
        <vehicle id="a.28" speed="11.805923" pos="82.794148" lane="out_0"/>
        <vehicle id="a.29" speed="12.009037" pos="60.064621" lane="out_0"/>
        <vehicle id="a.30" speed="11.015754" pos="26.713771" lane="out_0"/>
        <vehicle id="a.31" speed="7.168387" pos="6.997689" lane=":J_0_0"/>
        <vehicle id="a.32" speed="10.978851" pos="249.018266" lane="in_0"/>
        <vehicle id="a.33" speed="11.457280" pos="228.965045" lane="in_0"/>
        <vehicle id="a.34" speed="11.225914" pos="185.780101" lane="in_0"/>
        <vehicle id="a.35" speed="11.326323" pos="164.739712" lane="in_0"/>
        <vehicle id="a.36" speed="13.441138" pos="137.816183" lane="in_0"/>
        <vehicle id="a.37" speed="12.096855" pos="95.844131" lane="in_0"/>
        <vehicle id="a.38" speed="13.507994" pos="66.277253" lane="in_0"/>
        <vehicle id="a.39" speed="6.586626" pos="21.741273" lane="in_0"/>
        <vehicle id="a.40" speed="2.480860" pos="7.580860" lane="in_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="a.24" speed="12.442958" pos="214.312422" lane="out_0"/>
        <vehicle id="a.25" speed="10.762196" pos="153.821897" lane="out_0"/>
        <vehicle id="a.26" speed="11.044426" pos="133.306718" lane="out_0"/>
        <vehicle id="a.27" speed="10.032460" pos="112.927426" lane="out_0"/>
        <vehicle id="a.28" speed="10.527624" pos="93.321771" lane="out_0"/>
        <vehicle id="a.29" speed="11.816939" pos="71.881559" lane="out_0"/>
        <vehicle id="a.30" speed="13.535328" pos="40.249099" lane="out_0"/>
        <vehicle id="a.31" speed="6.723608" pos="1.221298" lane="out_0"/>
        <vehicle id="a.32" speed="11.275071" pos="260.293337" lane="in_0"/>
        <vehicle id="a.33" speed="10.959721" pos="239.924766" lane="in_0"/>
        <vehicle id="a.34" speed="10.888471" pos="196.668572" lane="in_0"/>
        <vehicle id="a.35" speed="10.945081" pos="175.684793" lane="in_0"/>
        <vehicle id="a.36" speed="13.581033" pos="151.397217" lane="in_0"/>
        <vehicle id="a.37" speed="12.414875" pos="108.259005" lane="in_0"/>
        <vehicle id="a.38" speed="13.314398" pos="79.591651" lane="in_0"/>
        <vehicle id="a.39" speed="9.027598" pos="30.768871" lane="in_0"/>
        <vehicle id="a.40" speed="4.172371" pos="11.753230" lane="in_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="a.25" speed="10.437370" pos="164.259267" lane="out_0"/>
        <vehicle id="a.26" speed="11.192665" pos="144.499383" lane="out_0"/>
        <vehicle id="a.27" speed="10.519543" pos="123.446969" lane="out_0"/>
        <vehicle id="a.28" speed="9.988480" pos="103.310251" lane="out_0"/>
        <vehicle id="a.29" speed="11.646833" pos="83.528392" lane="out_0"/>
        <vehicle id="a.30" speed="13.800953" pos="54.050053" lane="out_0"/>
        <vehicle id="a.31" speed="8.548680" pos="9.769978" lane="out_0"/>
        <vehicle id="a.32" speed="11.439553" pos="271.732889" lane="in_0"/>
        <vehicle id="a.33" speed="11.412628" pos="251.337394" lane="in_0"/>
        <vehicle id="a.34" speed="10.879278" pos="207.547850" lane="in_0"/>
        <vehicle id="a.35" speed="10.534019" pos="186.218812" lane="in_0"/>
        <vehicle id="a.36" speed="12.612934" pos="164.010151" lane="in_0"/>
        <vehicle id="a.37" speed="12.034336" pos="120.293341" lane="in_0"/>
        <vehicle id="a.38" speed="14.476387" pos="94.068038" lane="in_0"/>
        <vehicle id="a.39" speed="10.569589" pos="41.338460" lane="in_0"/>
        <vehicle id="a.40" speed="6.298565" pos="18.051795" lane="in_0"/>
        <vehicle id="a.41" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="a.25" speed="11.009538" pos="175.268805" lane="out_0"/>
        <vehicle id="a.26" speed="10.416613" pos="154.915997" lane="out_0"/>
        <vehicle id="a.27" speed="11.503174" pos="134.950143" lane="out_0"/>
        <vehicle id="a.28" speed="10.170363" pos="113.480615" lane="out_0"/>
        <vehicle id="a.29" speed="9.592349" pos="93.120742" lane="out_0"/>
        <vehicle id="a.30" speed="14.630865" pos="68.680917" lane="out_0"/>
        <vehicle id="a.31" speed="10.033590" pos="19.803568" lane="out_0"/>
        <vehicle id="a.32" speed="11.522890" pos="283.255779" lane="in_0"/>
        <vehicle id="a.33" speed="11.755971" pos="263.093365" lane="in_0"/>
        <vehicle id="a.34" speed="11.300103" pos="218.847953" lane="in_0"/>
        <vehicle id="a.35" speed="11.652685" pos="197.871497" lane="in_0"/>
        <vehicle id="a.36" speed="11.841102" pos="175.851253" lane="in_0"/>
        <vehicle id="a.37" speed="11.814738" pos="132.108078" lane="in_0"/>
        <vehicle id="a.38" speed="13.574098" pos="107.642137" lane="in_0"/>
        <vehicle id="a.39" speed="12.598560" pos="53.937019" lane="in_0"/>
        <vehicle id="a.40" speed="8.617838" pos="26.669633" lane="in_0"/>
        <vehicle id="a.41" speed="2.271803" pos="7.371803" lane="in_0"/>
        <vehicle id="b.9" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="a.25" speed="10.664220" pos="185.933025" lane="out_0"/>
        <vehicle id="a.26" speed="10.367718" pos="165.283715" lane="out_0"/>
        <vehicle id="a.27" speed="10.907456" pos="145.857599" lane="out_0"/>
        <vehicle id="a.28" speed="12.037299" pos="125.517914" lane="out_0"/>
        <vehicle id="a.29" speed="10.426159" pos="103.546901" lane="out_0"/>
        <vehicle id="a.30" speed="11.003367" pos="79.684284" lane="out_0"/>
        <vehicle id="a.31" speed="12.120495" pos="31.924063" lane="out_0"/>
        <vehicle id="a.32" speed="10.798033" pos="294.053812" lane="in_0"/>
        <vehicle id="a.33" speed="11.538934" pos="274.632299" lane="in_0"/>
        <vehicle id="a.34" speed="11.352040" pos="230.199993" lane="in_0"/>
        <vehicle id="a.35" speed="11.183954" pos="209.055450" lane="in_0"/>
        <vehicle id="a.36" speed="12.570620" pos="188.421873" lane="in_0"/>
        <vehicle id="a.37" speed="11.633015" pos="143.741094" lane="in_0"/>
        <vehicle id="a.38" speed="13.503328" pos="121.145465" lane="in_0"/>
        <vehicle id="a.39" speed="12.923837" pos="66.860856" lane="in_0"/>
        <vehicle id="a.40" speed="10.237236" pos="36.906868" lane="in_0"/>
        <vehicle id="a.41" speed="4.245608" pos="11.617411" lane="in_0"/>
        <vehicle id="b.9" speed="2.087412" pos="7.187412" lane="out_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="a.25" speed="10.337769" pos="196.270795" lane="out_0"/>
        <vehicle id="a.26" speed="10.361559" pos="175.645274" lane="out_0"/>
        <vehicle id="a.27" speed="10.784286" pos="156.641885" lane="out_0"/>
        <vehicle id="a.28" speed="10.269383" pos="135.787297" lane="out_0"/>
        <vehicle id="a.29" speed="11.671981" pos="115.218882" lane="out_0"/>
        <vehicle id="a.30" speed="12.054497" pos="91.738781" lane="out_0"/>
        <vehicle id="a.31" speed="12.541279" pos="44.465342" lane="out_0"/>
        <vehicle id="a.32" speed="6.382200" pos="0.436012" lane=":J_0_0"/>
        <vehicle id="a.33" speed="10.422126" pos="285.054425" lane="in_0"/>
        <vehicle id="a.34" speed="11.349822" pos="241.549815" lane="in_0"/>
        <vehicle id="a.35" speed="12.073018" pos="221.128468" lane="in_0"/>
        <vehicle id="a.36" speed="11.505882" pos="199.927756" lane="in_0"/>
        <vehicle id="a.37" speed="11.552846" pos="155.293940" lane="in_0"/>
        <vehicle id="a.38" speed="12.325447" pos="133.470912" lane="in_0"/>
        <vehicle id="a.39" speed="12.930322" pos="79.791178" lane="in_0"/>
        <vehicle id="a.40" speed="11.310724" pos="48.217593" lane="in_0"/>
        <vehicle id="a.41" speed="6.534794" pos="18.152205" lane="in_0"/>
        <vehicle id="a.42" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="3.923316" pos="11.110728" lane="out_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="a.25" speed="11.209671" pos="207.480466" lane="out_0"/>
        <vehicle id="a.26" speed="11.158398" pos="186.803671" lane="out_0"/>
        <vehicle id="a.27" speed="9.594879" pos="166.236764" lane="out_0"/>
        <vehicle id="a.28" speed="10.451202" pos="146.238499" lane="out_0"/>
        <vehicle id="a.29" speed="11.114560" pos="126.333442" lane="out_0"/>
        <vehicle id="a.30" speed="12.723705" pos="104.462487" lane="out_0"/>
        <vehicle id="a.31" speed="11.938886" pos="56.404228" lane="out_0"/>
        <vehicle id="a.32" speed="6.816414" pos="7.252426" lane=":J_0_0"/>
        <vehicle id="a.33" speed="6.893577" pos="291.948002" lane="in_0"/>
        <vehicle id="a.34" speed="10.611802" pos="252.161617" lane="in_0"/>
        <vehicle id="a.35" speed="11.205366" pos="232.333834" lane="in_0"/>
        <vehicle id="a.36" speed="11.656491" pos="211.584246" lane="in_0"/>
        <vehicle id="a.37" speed="12.359164" pos="167.653104" lane="in_0"/>
        <vehicle id="a.38" speed="11.569465" pos="145.040377" lane="in_0"/>
        <vehicle id="a.39" speed="13.920524" pos="93.711702" lane="in_0"/>
        <vehicle id="a.40" speed="11.883183" pos="60.100776" lane="in_0"/>
        <vehicle id="a.41" speed="7.993700" pos="26.145905" lane="in_0"/>
        <vehicle id="a.42" speed="1.963167" pos="7.063167" lane="in_0"/>
        <vehicle id="b.9" speed="6.011117" pos="17.121845" lane="out_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="a.25" speed="10.248206" pos="217.728672" lane="out_0"/>
        <vehicle id="a.26" speed="11.817188" pos="198.620859" lane="out_0"/>
        <vehicle id="a.27" speed="11.735344" pos="177.972108" lane="out_0"/>
        <vehicle id="a.28" speed="9.874173" pos="156.112672" lane="out_0"/>
        <vehicle id="a.29" speed="9.913030" pos="136.246471" lane="out_0"/>
        <vehicle id="a.30" speed="11.448316" pos="115.910802" lane="out_0"/>
        <vehicle id="a.31" speed="12.206687" pos="68.610915" lane="out_0"/>
        <vehicle id="a.32" speed="5.758877" pos="0.511304" lane="out_0"/>
        <vehicle id="a.33" speed="7.146377" pos="299.094378" lane="in_0"/>
        <vehicle id="a.34" speed="10.929190" pos="263.090807" lane="in_0"/>
        <vehicle id="a.35" speed="11.035180" pos="243.369014" lane="in_0"/>
        <vehicle id="a.36" speed="11.140505" pos="222.724752" lane="in_0"/>
        <vehicle id="a.37" speed="12.184544" pos="179.837648" lane="in_0"/>
        <vehicle id="a.38" speed="12.368398" pos="157.408775" lane="in_0"/>
        <vehicle id="a.39" speed="13.211944" pos="106.923646" lane="in_0"/>
        <vehicle id="a.40" speed="11.606403" pos="71.707179" lane="in_0"/>
        <vehicle id="a.41" speed="9.420279" pos="35.566184" lane="in_0"/>
        <vehicle id="a.42" speed="3.718163" pos="10.781330" lane="in_0"/>
        <vehicle id="b.9" speed="7.640622" pos="24.762466" lane="out_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="a.26" speed="10.594830" pos="209.215689" lane="out_0"/>
        <vehicle id="a.27" speed="10.960851" pos="188.932959" lane="out_0"/>
        <vehicle id="a.28" speed="11.608803" pos="167.721475" lane="out_0"/>
        <vehicle id="a.29" speed="10.430250" pos="146.676722" lane="out_0"/>
        <vehicle id="a.30" speed="10.400932" pos="126.311735" lane="out_0"/>
        <vehicle id="a.31" speed="11.482051" pos="80.092966" lane="out_0"/>
        <vehicle id="a.32" speed="7.929171" pos="8.440475" lane="out_0"/>
        <vehicle id="a.33" speed="5.772869" pos="4.867247" lane=":J_0_0"/>
        <vehicle id="a.34" speed="11.252439" pos="274.343246" lane="in_0"/>
        <vehicle id="a.35" speed="10.302264" pos="253.671278" lane="in_0"/>
        <vehicle id="a.36" speed="10.642380" pos="233.367132" lane="in_0"/>
        <vehicle id="a.37" speed="12.598466" pos="192.436114" lane="in_0"/>
        <vehicle id="a.38" speed="12.682979" pos="170.091754" lane="in_0"/>
        <vehicle id="a.39" speed="13.401192" pos="120.324838" lane="in_0"/>
        <vehicle id="a.40" speed="12.243447" pos="83.950627" lane="in_0"/>
        <vehicle id="a.41" speed="11.749137" pos="47.315322" lane="in_0"/>
        <vehicle id="a.42" speed="5.949700" pos="16.731030" lane="in_0"/>
        <vehicle id="a.43" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="9.107895" pos="33.870361" lane="out_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="a.27" speed="10.246707" pos="199.179665" lane="out_0"/>
        <vehicle id="a.28" speed="10.948359" pos="178.669834" lane="out_0"/>
        <vehicle id="a.29" speed="11.817359" pos="158.494081" lane="out_0"/>
        <vehicle id="a.30" speed="10.269645" pos="136.581380" lane="out_0"/>
        <vehicle id="a.31" speed="12.712057" pos="92.805023" lane="out_0"/>
        <vehicle id="a.32" speed="9.339455" pos="17.779930" lane="out_0"/>
        <vehicle id="a.33" speed="6.696592" pos="11.563839" lane=":J_0_0"/>
        <vehicle id="a.34" speed="10.206378" pos="284.549624" lane="in_0"/>
        <vehicle id="a.35" speed="11.236465" pos="264.907743" lane="in_0"/>
        <vehicle id="a.36" speed="10.285575" pos="243.652706" lane="in_0"/>
        <vehicle id="a.37" speed="11.916475" pos="204.352590" lane="in_0"/>
        <vehicle id="a.38" speed="13.063500" pos="183.155254" lane="in_0"/>
        <vehicle id="a.39" speed="13.224694" pos="133.549532" lane="in_0"/>
        <vehicle id="a.40" speed="11.361110" pos="95.311736" lane="in_0"/>
        <vehicle id="a.41" speed="13.428601" pos="60.743923" lane="in_0"/>
        <vehicle id="a.42" speed="7.904760" pos="24.635790" lane="in_0"/>
        <vehicle id="a.43" speed="2.540819" pos="7.640819" lane="in_0"/>
        <vehicle id="b.9" speed="10.734937" pos="44.605298" lane="out_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="a.27" speed="11.920146" pos="211.099812" lane="out_0"/>
        <vehicle id="a.28" speed="11.106874" pos="189.776708" lane="out_0"/>
        <vehicle id="a.29" speed="10.826499" pos="169.320580" lane="out_0"/>
        <vehicle id="a.30" speed="12.421408" pos="149.002788" lane="out_0"/>
        <vehicle id="a.31" speed="11.856401" pos="104.661424" lane="out_0"/>
        <vehicle id="a.32" speed="11.514218" pos="29.294148" lane="out_0"/>
        <vehicle id="a.33" speed="6.602000" pos="5.665839" lane="out_0"/>
        <vehicle id="a.34" speed="10.624189" pos="295.173812" lane="in_0"/>
        <vehicle id="a.35" speed="10.387822" pos="275.295565" lane="in_0"/>
        <vehicle id="a.36" speed="10.821194" pos="254.473900" lane="in_0"/>
        <vehicle id="a.37" speed="11.919883" pos="216.272473" lane="in_0"/>
        <vehicle id="a.38" speed="11.491620" pos="194.646874" lane="in_0"/>
        <vehicle id="a.39" speed="13.493994" pos="147.043526" lane="in_0"/>
        <vehicle id="a.40" speed="11.908299" pos="107.220035" lane="in_0"/>
        <vehicle id="a.41" speed="13.404543" pos="74.148466" lane="in_0"/>
        <vehicle id="a.42" speed="10.162307" pos="34.798097" lane="in_0"/>
        <vehicle id="a.43" speed="4.276634" pos="11.917453" lane="in_0"/>
        <vehicle id="b.9" speed="11.390861" pos="55.996159" lane="out_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="a.28" speed="11.847474" pos="201.624182" lane="out_0"/>
        <vehicle id="a.29" speed="11.046158" pos="180.366738" lane="out_0"/>
        <vehicle id="a.30" speed="11.209723" pos="160.212510" lane="out_0"/>
        <vehicle id="a.31" speed="11.593059" pos="116.254483" lane="out_0"/>
        <vehicle id="a.32" speed="11.812286" pos="41.106434" lane="out_0"/>
        <vehicle id="a.33" speed="7.941592" pos="13.607431" lane="out_0"/>
        <vehicle id="a.34" speed="6.575256" pos="1.749069" lane=":J_0_0"/>
        <vehicle id="a.35" speed="10.004404" pos="285.299970" lane="in_0"/>
        <vehicle id="a.36" speed="10.276921" pos="264.750821" lane="in_0"/>
        <vehicle id="a.37" speed="12.472864" pos="228.745338" lane="in_0"/>
        <vehicle id="a.38" speed="12.460455" pos="207.107329" lane="in_0"/>
        <vehicle id="a.39" speed="13.216401" pos="160.259927" lane="in_0"/>
        <vehicle id="a.40" speed="11.822620" pos="119.042656" lane="in_0"/>
        <vehicle id="a.41" speed="14.456547" pos="88.605013" lane="in_0"/>
        <vehicle id="a.42" speed="11.466507" pos="46.264604" lane="in_0"/>
        <vehicle id="a.43" speed="5.977724" pos="17.895177" lane="in_0"/>
        <vehicle id="a.44" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="11.308828" pos="67.304987" lane="out_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="a.28" speed="13.412652" pos="215.036834" lane="out_0"/>
        <vehicle id="a.29" speed="11.501974" pos="191.868712" lane="out_0"/>
        <vehicle id="a.30" speed="11.210340" pos="171.422850" lane="out_0"/>
        <vehicle id="a.31" speed="12.499107" pos="128.753591" lane="out_0"/>
        <vehicle id="a.32" speed="11.842549" pos="52.948983" lane="out_0"/>
        <vehicle id="a.33" speed="10.018139" pos="23.625570" lane="out_0"/>
        <vehicle id="a.34" speed="6.397519" pos="8.146587" lane=":J_0_0"/>
        <vehicle id="a.35" speed="6.557678" pos="291.857648" lane="in_0"/>
        <vehicle id="a.36" speed="10.197691" pos="274.948512" lane="in_0"/>
        <vehicle id="a.37" speed="12.373121" pos="241.118459" lane="in_0"/>
        <vehicle id="a.38" speed="12.160265" pos="219.267594" lane="in_0"/>
        <vehicle id="a.39" speed="13.770953" pos="174.030880" lane="in_0"/>
        <vehicle id="a.40" speed="11.515255" pos="130.557910" lane="in_0"/>
        <vehicle id="a.41" speed="13.447559" pos="102.052572" lane="in_0"/>
        <vehicle id="a.42" speed="13.423149" pos="59.687754" lane="in_0"/>
        <vehicle id="a.43" speed="8.334038" pos="26.229216" lane="in_0"/>
        <vehicle id="a.44" speed="1.707101" pos="6.807101" lane="in_0"/>
        <vehicle id="b.9" speed="11.314343" pos="78.619330" lane="out_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="a.29" speed="13.349351" pos="205.218063" lane="out_0"/>
        <vehicle id="a.30" speed="11.112746" pos="182.535596" lane="out_0"/>
        <vehicle id="a.31" speed="11.727005" pos="140.480596" lane="out_0"/>
        <vehicle id="a.32" speed="11.806126" pos="64.755108" lane="out_0"/>
        <vehicle id="a.33" speed="11.540258" pos="35.165828" lane="out_0"/>
        <vehicle id="a.34" speed="6.033551" pos="1.680138" lane="out_0"/>
        <vehicle id="a.35" speed="6.852275" pos="298.709923" lane="in_0"/>
        <vehicle id="a.36" speed="7.613318" pos="282.561830" lane="in_0"/>
        <vehicle id="a.37" speed="12.404559" pos="253.523018" lane="in_0"/>
        <vehicle id="a.38" speed="12.408224" pos="231.675818" lane="in_0"/>
        <vehicle id="a.39" speed="13.428053" pos="187.458933" lane="in_0"/>
        <vehicle id="a.40" speed="11.450588" pos="142.008498" lane="in_0"/>
        <vehicle id="a.41" speed="14.070757" pos="116.123329" lane="in_0"/>
        <vehicle id="a.42" speed="14.401685" pos="74.089439" lane="in_0"/>
        <vehicle id="a.43" speed="9.966273" pos="36.195488" lane="in_0"/>
        <vehicle id="a.44" speed="4.181879" pos="10.988980" lane="in_0"/>
        <vehicle id="b.9" speed="11.737987" pos="90.357316" lane="out_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="a.29" speed="13.583235" pos="218.801297" lane="out_0"/>
        <vehicle id="a.30" speed="13.572499" pos="196.108095" lane="out_0"/>
        <vehicle id="a.31" speed="12.362991" pos="152.843587" lane="out_0"/>
        <vehicle id="a.32" speed="10.641330" pos="75.396438" lane="out_0"/>
        <vehicle id="a.33" speed="12.698387" pos="47.864216" lane="out_0"/>
        <vehicle id="a.34" speed="7.610675" pos="9.290813" lane="out_0"/>
        <vehicle id="a.35" speed="6.849017" pos="5.558940" lane=":J_0_0"/>
        <vehicle id="a.36" speed="7.617968" pos="290.179798" lane="in_0"/>
        <vehicle id="a.37" speed="12.703349" pos="266.226367" lane="in_0"/>
        <vehicle id="a.38" speed="12.444558" pos="244.120376" lane="in_0"/>
        <vehicle id="a.39" speed="14.102996" pos="201.561929" lane="in_0"/>
        <vehicle id="a.40" speed="11.486558" pos="153.495056" lane="in_0"/>
        <vehicle id="a.41" speed="12.938882" pos="129.062211" lane="in_0"/>
        <vehicle id="a.42" speed="14.599604" pos="88.689042" lane="in_0"/>
        <vehicle id="a.43" speed="12.249781" pos="48.445269" lane="in_0"/>
        <vehicle id="a.44" speed="6.004485" pos="16.993465" lane="in_0"/>
        <vehicle id="a.45" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="10.672273" pos="101.029589" lane="out_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="a.30" speed="12.717848" pos="208.825943" lane="out_0"/>
        <vehicle id="a.31" speed="12.685234" pos="165.528820" lane="out_0"/>
        <vehicle id="a.32" speed="11.584389" pos="86.980827" lane="out_0"/>
        <vehicle id="a.33" speed="12.947075" pos="60.811290" lane="out_0"/>
        <vehicle id="a.34" speed="9.380303" pos="18.671116" lane="out_0"/>
        <vehicle id="a.35" speed="8.086207" pos="1.145147" lane="out_0"/>
        <vehicle id="a.36" speed="6.735631" pos="296.915429" lane="in_0"/>
        <vehicle id="a.37" speed="10.205090" pos="276.431457" lane="in_0"/>
        <vehicle id="a.38" speed="13.311529" pos="257.431905" lane="in_0"/>
        <vehicle id="a.39" speed="14.010455" pos="215.572384" lane="in_0"/>
        <vehicle id="a.40" speed="12.316015" pos="165.811071" lane="in_0"/>
        <vehicle id="a.41" speed="12.238255" pos="141.300465" lane="in_0"/>
        <vehicle id="a.42" speed="14.743478" pos="103.432521" lane="in_0"/>
        <vehicle id="a.43" speed="14.187419" pos="62.632688" lane="in_0"/>
        <vehicle id="a.44" speed="7.822858" pos="24.816323" lane="in_0"/>
        <vehicle id="a.45" speed="2.496690" pos="7.596690" lane="in_0"/>
        <vehicle id="b.9" speed="11.278815" pos="112.308404" lane="out_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="a.31" speed="11.716908" pos="177.245729" lane="out_0"/>
        <vehicle id="a.32" speed="11.759895" pos="98.740722" lane="out_0"/>
        <vehicle id="a.33" speed="11.942160" pos="72.753450" lane="out_0"/>
        <vehicle id="a.34" speed="10.844596" pos="29.515713" lane="out_0"/>
        <vehicle id="a.35" speed="9.079247" pos="10.224394" lane="out_0"/>
        <vehicle id="a.36" speed="7.393337" pos="4.308767" lane=":J_0_0"/>
        <vehicle id="a.37" speed="8.885663" pos="285.317120" lane="in_0"/>
        <vehicle id="a.38" speed="9.378611" pos="266.810516" lane="in_0"/>
        <vehicle id="a.39" speed="14.072224" pos="229.644608" lane="in_0"/>
        <vehicle id="a.40" speed="12.008433" pos="177.819505" lane="in_0"/>
        <vehicle id="a.41" speed="12.828092" pos="154.128557" lane="in_0"/>
        <vehicle id="a.42" speed="14.489848" pos="117.922369" lane="in_0"/>
        <vehicle id="a.43" speed="14.296360" pos="76.929048" lane="in_0"/>
        <vehicle id="a.44" speed="10.137357" pos="34.953680" lane="in_0"/>
        <vehicle id="a.45" speed="4.676872" pos="12.273562" lane="in_0"/>
        <vehicle id="b.9" speed="11.471484" pos="123.779887" lane="out_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="a.31" speed="12.684880" pos="189.930609" lane="out_0"/>
        <vehicle id="a.32" speed="11.934584" pos="110.675307" lane="out_0"/>
        <vehicle id="a.33" speed="12.383413" pos="85.136863" lane="out_0"/>
        <vehicle id="a.34" speed="10.254067" pos="39.769780" lane="out_0"/>
        <vehicle id="a.35" speed="10.830850" pos="21.055244" lane="out_0"/>
        <vehicle id="a.36" speed="7.905956" pos="12.214722" lane=":J_0_0"/>
        <vehicle id="a.37" speed="8.133889" pos="293.451009" lane="in_0"/>
        <vehicle id="a.38" speed="9.445449" pos="276.255964" lane="in_0"/>
        <vehicle id="a.39" speed="13.147701" pos="242.792309" lane="in_0"/>
        <vehicle id="a.40" speed="11.473887" pos="189.293391" lane="in_0"/>
        <vehicle id="a.41" speed="13.211039" pos="167.339596" lane="in_0"/>
        <vehicle id="a.42" speed="15.224461" pos="133.146830" lane="in_0"/>
        <vehicle id="a.43" speed="13.961917" pos="90.890965" lane="in_0"/>
        <vehicle id="a.44" speed="11.285747" pos="46.239427" lane="in_0"/>
        <vehicle id="a.45" speed="7.253410" pos="19.526971" lane="in_0"/>
        <vehicle id="a.46" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="10.579365" pos="134.359253" lane="out_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="a.31" speed="11.916143" pos="201.846752" lane="out_0"/>
        <vehicle id="a.32" speed="11.524838" pos="122.200145" lane="out_0"/>
        <vehicle id="a.33" speed="12.768062" pos="97.904926" lane="out_0"/>
        <vehicle id="a.34" speed="10.509150" pos="50.278930" lane="out_0"/>
        <vehicle id="a.35" speed="9.490375" pos="30.545618" lane="out_0"/>
        <vehicle id="a.36" speed="6.689649" pos="6.404371" lane="out_0"/>
        <vehicle id="a.37" speed="6.496606" pos="299.947615" lane="in_0"/>
        <vehicle id="a.38" speed="8.554552" pos="284.810517" lane="in_0"/>
        <vehicle id="a.39" speed="12.961586" pos="255.753895" lane="in_0"/>
        <vehicle id="a.40" speed="12.144414" pos="201.437805" lane="in_0"/>
        <vehicle id="a.41" speed="12.011255" pos="179.350851" lane="in_0"/>
        <vehicle id="a.42" speed="15.135983" pos="148.282813" lane="in_0"/>
        <vehicle id="a.43" speed="13.992103" pos="104.883068" lane="in_0"/>
        <vehicle id="a.44" speed="11.685344" pos="57.924771" lane="in_0"/>
        <vehicle id="a.45" speed="9.550211" pos="29.077183" lane="in_0"/>
        <vehicle id="a.46" speed="2.400702" pos="7.500702" lane="in_0"/>
        <vehicle id="b.9" speed="11.465028" pos="145.824280" lane="out_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="a.31" speed="12.566326" pos="214.413078" lane="out_0"/>
        <vehicle id="a.32" speed="11.522192" pos="133.722336" lane="out_0"/>
        <vehicle id="a.33" speed="11.947751" pos="109.852677" lane="out_0"/>
        <vehicle id="a.34" speed="11.071837" pos="61.350767" lane="out_0"/>
        <vehicle id="a.35" speed="9.852746" pos="40.398364" lane="out_0"/>
        <vehicle id="a.36" speed="8.055115" pos="14.459486" lane="out_0"/>
        <vehicle id="a.37" speed="7.008765" pos="6.956380" lane=":J_0_0"/>
        <vehicle id="a.38" speed="6.186956" pos="290.997472" lane="in_0"/>
        <vehicle id="a.39" speed="11.990752" pos="267.744647" lane="in_0"/>
        <vehicle id="a.40" speed="12.463513" pos="213.901318" lane="in_0"/>
        <vehicle id="a.41" speed="12.259320" pos="191.610171" lane="in_0"/>
        <vehicle id="a.42" speed="15.247310" pos="163.530123" lane="in_0"/>
        <vehicle id="a.43" speed="14.825293" pos="119.708361" lane="in_0"/>
        <vehicle id="a.44" speed="11.957580" pos="69.882351" lane="in_0"/>
        <vehicle id="a.45" speed="11.423820" pos="40.501003" lane="in_0"/>
        <vehicle id="a.46" speed="4.873900" pos="12.374603" lane="in_0"/>
        <vehicle id="b.9" speed="10.940672" pos="156.764952" lane="out_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="a.32" speed="10.693043" pos="144.415380" lane="out_0"/>
        <vehicle id="a.33" speed="12.402822" pos="122.255499" lane="out_0"/>
        <vehicle id="a.34" speed="10.457804" pos="71.808571" lane="out_0"/>
        <vehicle id="a.35" speed="10.907552" pos="51.305916" lane="out_0"/>
        <vehicle id="a.36" speed="9.805053" pos="24.264539" lane="out_0"/>
        <vehicle id="a.37" speed="6.166338" pos="0.622717" lane="out_0"/>
        <vehicle id="a.38" speed="6.982981" pos="297.980454" lane="in_0"/>
        <vehicle id="a.39" speed="9.453659" pos="277.198306" lane="in_0"/>
        <vehicle id="a.40" speed="11.902181" pos="225.803499" lane="in_0"/>
        <vehicle id="a.41" speed="12.754202" pos="204.364373" lane="in_0"/>
        <vehicle id="a.42" speed="14.356490" pos="177.886612" lane="in_0"/>
        <vehicle id="a.43" speed="14.786145" pos="134.494506" lane="in_0"/>
        <vehicle id="a.44" speed="12.022427" pos="81.904778" lane="in_0"/>
        <vehicle id="a.45" speed="13.747002" pos="54.248005" lane="in_0"/>
        <vehicle id="a.46" speed="7.064665" pos="19.439268" lane="in_0"/>
        <vehicle id="a.47" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="11.710704" pos="168.475656" lane="out_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="a.32" speed="11.521549" pos="155.936929" lane="out_0"/>
        <vehicle id="a.33" speed="11.629093" pos="133.884593" lane="out_0"/>
        <vehicle id="a.34" speed="11.316760" pos="83.125331" lane="out_0"/>
        <vehicle id="a.35" speed="10.528147" pos="61.834063" lane="out_0"/>
        <vehicle id="a.36" speed="11.611413" pos="35.875952" lane="out_0"/>
        <vehicle id="a.37" speed="7.622659" pos="8.245376" lane="out_0"/>
        <vehicle id="a.38" speed="6.844298" pos="4.824752" lane=":J_0_0"/>
        <vehicle id="a.39" speed="9.054895" pos="286.253200" lane="in_0"/>
        <vehicle id="a.40" speed="11.437706" pos="237.241206" lane="in_0"/>
        <vehicle id="a.41" speed="11.767432" pos="216.131805" lane="in_0"/>
        <vehicle id="a.42" speed="13.783313" pos="191.669925" lane="in_0"/>
        <vehicle id="a.43" speed="14.558507" pos="149.053014" lane="in_0"/>
        <vehicle id="a.44" speed="11.844156" pos="93.748934" lane="in_0"/>
        <vehicle id="a.45" speed="13.500126" pos="67.748131" lane="in_0"/>
        <vehicle id="a.46" speed="8.769588" pos="28.208855" lane="in_0"/>
        <vehicle id="a.47" speed="2.540337" pos="7.640337" lane="in_0"/>
        <vehicle id="b.9" speed="10.840451" pos="179.316107" lane="out_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="a.32" speed="11.028574" pos="166.965503" lane="out_0"/>
        <vehicle id="a.33" speed="11.697308" pos="145.581901" lane="out_0"/>
        <vehicle id="a.34" speed="10.231795" pos="93.357127" lane="out_0"/>
        <vehicle id="a.35" speed="11.006593" pos="72.840656" lane="out_0"/>
        <vehicle id="a.36" speed="12.448576" pos="48.324528" lane="out_0"/>
        <vehicle id="a.37" speed="9.732365" pos="17.977741" lane="out_0"/>
        <vehicle id="a.38" speed="6.765820" pos="11.590572" lane=":J_0_0"/>
        <vehicle id="a.39" speed="8.326433" pos="294.579633" lane="in_0"/>
        <vehicle id="a.40" speed="12.155165" pos="249.396371" lane="in_0"/>
        <vehicle id="a.41" speed="11.055788" pos="227.187594" lane="in_0"/>
        <vehicle id="a.42" speed="12.813147" pos="204.483072" lane="in_0"/>
        <vehicle id="a.43" speed="14.741319" pos="163.794333" lane="in_0"/>
        <vehicle id="a.44" speed="11.029941" pos="104.778876" lane="in_0"/>
        <vehicle id="a.45" speed="13.374707" pos="81.122838" lane="in_0"/>
        <vehicle id="a.46" speed="10.376223" pos="38.585078" lane="in_0"/>
        <vehicle id="a.47" speed="4.704291" pos="12.344628" lane="in_0"/>
        <vehicle id="b.9" speed="11.086167" pos="190.402275" lane="out_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="a.32" speed="11.270790" pos="178.236293" lane="out_0"/>
        <vehicle id="a.33" speed="10.979119" pos="156.561019" lane="out_0"/>
        <vehicle id="a.34" speed="10.540701" pos="103.897828" lane="out_0"/>
        <vehicle id="a.35" speed="10.324104" pos="83.164760" lane="out_0"/>
        <vehicle id="a.36" speed="12.865377" pos="61.189905" lane="out_0"/>
        <vehicle id="a.37" speed="11.565893" pos="29.543633" lane="out_0"/>
        <vehicle id="a.38" speed="7.612525" pos="6.703097" lane="out_0"/>
        <vehicle id="a.39" speed="7.324046" pos="1.903679" lane=":J_0_0"/>
        <vehicle id="a.40" speed="11.325588" pos="260.721959" lane="in_0"/>
        <vehicle id="a.41" speed="12.490099" pos="239.677693" lane="in_0"/>
        <vehicle id="a.42" speed="12.013294" pos="216.496367" lane="in_0"/>
        <vehicle id="a.43" speed="13.604468" pos="177.398801" lane="in_0"/>
        <vehicle id="a.44" speed="10.866106" pos="115.644982" lane="in_0"/>
        <vehicle id="a.45" speed="12.580063" pos="93.702901" lane="in_0"/>
        <vehicle id="a.46" speed="12.448250" pos="51.033328" lane="in_0"/>
        <vehicle id="a.47" speed="6.086202" pos="18.430830" lane="in_0"/>
        <vehicle id="a.48" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.9" speed="10.914153" pos="201.316428" lane="out_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="a.32" speed="11.123181" pos="189.359474" lane="out_0"/>
        <vehicle id="a.33" speed="12.202075" pos="168.763095" lane="out_0"/>
        <vehicle id="a.34" speed="10.425233" pos="114.323060" lane="out_0"/>
        <vehicle id="a.35" speed="11.218298" pos="94.383058" lane="out_0"/>
        <vehicle id="a.36" speed="10.694071" pos="71.883976" lane="out_0"/>
        <vehicle id="a.37" speed="12.687193" pos="42.230826" lane="out_0"/>
        <vehicle id="a.38" speed="9.084811" pos="15.787907" lane="out_0"/>
        <vehicle id="a.39" speed="7.138683" pos="9.042363" lane=":J_0_0"/>
        <vehicle id="a.40" speed="11.595673" pos="272.317632" lane="in_0"/>
        <vehicle id="a.41" speed="11.235804" pos="250.913497" lane="in_0"/>
        <vehicle id="a.42" speed="12.536353" pos="229.032720" lane="in_0"/>
        <vehicle id="a.43" speed="13.909837" pos="191.308638" lane="in_0"/>
        <vehicle id="a.44" speed="11.684424" pos="127.329406" lane="in_0"/>
        <vehicle id="a.45" speed="11.494987" pos="105.197887" lane="in_0"/>
        <vehicle id="a.46" speed="12.878790" pos="63.912118" lane="in_0"/>
        <vehicle id="a.47" speed="8.022491" pos="26.453321" lane="in_0"/>
        <vehicle id="a.48" speed="1.665340" pos="6.765340" lane="in_0"/>
        <vehicle id="b.9" speed="11.007335" pos="212.323763" lane="out_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="a.32" speed="11.123062" pos="200.482536" lane="out_0"/>
        <vehicle id="a.33" speed="11.319056" pos="180.082151" lane="out_0"/>
        <vehicle id="a.34" speed="10.341074" pos="124.664135" lane="out_0"/>
        <vehicle id="a.35" speed="10.361269" pos="104.744328" lane="out_0"/>
        <vehicle id="a.36" speed="11.318325" pos="83.202301" lane="out_0"/>
        <vehicle id="a.37" speed="12.141344" pos="54.372170" lane="out_0"/>
        <vehicle id="a.38" speed="10.408553" pos="26.196460" lane="out_0"/>
        <vehicle id="a.39" speed="7.688559" pos="4.230921" lane="out_0"/>
        <vehicle id="a.40" speed="11.797023" pos="284.114655" lane="in_0"/>
        <vehicle id="a.41" speed="11.139386" pos="262.052883" lane="in_0"/>
        <vehicle id="a.42" speed="11.789343" pos="240.822063" lane="in_0"/>
        <vehicle id="a.43" speed="13.654732" pos="204.963371" lane="in_0"/>
        <vehicle id="a.44" speed="11.238737" pos="138.568143" lane="in_0"/>
        <vehicle id="a.45" speed="12.588540" pos="117.786427" lane="in_0"/>
        <vehicle id="a.46" speed="13.376898" pos="77.289016" lane="in_0"/>
        <vehicle id="a.47" speed="10.204629" pos="36.657950" lane="in_0"/>
        <vehicle id="a.48" speed="3.571466" pos="10.336806" lane="in_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="a.32" speed="10.938225" pos="211.420761" lane="out_0"/>
        <vehicle id="a.33" speed="11.198317" pos="191.280469" lane="out_0"/>
        <vehicle id="a.34" speed="10.420421" pos="135.084556" lane="out_0"/>
        <vehicle id="a.35" speed="9.822227" pos="114.566555" lane="out_0"/>
        <vehicle id="a.36" speed="11.129772" pos="94.332073" lane="out_0"/>
        <vehicle id="a.37" speed="12.751678" pos="67.123849" lane="out_0"/>
        <vehicle id="a.38" speed="12.060017" pos="38.256477" lane="out_0"/>
        <vehicle id="a.39" speed="9.164952" pos="13.395874" lane="out_0"/>
        <vehicle id="a.40" speed="10.818317" pos="294.932972" lane="in_0"/>
        <vehicle id="a.41" speed="12.590638" pos="274.643521" lane="in_0"/>
        <vehicle id="a.42" speed="11.930571" pos="252.752634" lane="in_0"/>
        <vehicle id="a.43" speed="14.272408" pos="219.235778" lane="in_0"/>
        <vehicle id="a.44" speed="11.790716" pos="150.358859" lane="in_0"/>
        <vehicle id="a.45" speed="10.662685" pos="128.449112" lane="in_0"/>
        <vehicle id="a.46" speed="12.855423" pos="90.144439" lane="in_0"/>
        <vehicle id="a.47" speed="12.633177" pos="49.291127" lane="in_0"/>
        <vehicle id="a.48" speed="5.325155" pos="15.661960" lane="in_0"/>
        <vehicle id="a.49" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="a.33" speed="10.303303" pos="201.583772" lane="out_0"/>
        <vehicle id="a.34" speed="10.995038" pos="146.079594" lane="out_0"/>
        <vehicle id="a.35" speed="10.813051" pos="125.379606" lane="out_0"/>
        <vehicle id="a.36" speed="10.656764" pos="104.988837" lane="out_0"/>
        <vehicle id="a.37" speed="12.718089" pos="79.841938" lane="out_0"/>
        <vehicle id="a.38" speed="13.796592" pos="52.053069" lane="out_0"/>
        <vehicle id="a.39" speed="11.320087" pos="24.715960" lane="out_0"/>
        <vehicle id="a.40" speed="6.318317" pos="1.251289" lane=":J_0_0"/>
        <vehicle id="a.41" speed="11.462216" pos="286.105736" lane="in_0"/>
        <vehicle id="a.42" speed="12.749762" pos="265.502396" lane="in_0"/>
        <vehicle id="a.43" speed="14.172593" pos="233.408372" lane="in_0"/>
        <vehicle id="a.44" speed="11.597285" pos="161.956144" lane="in_0"/>
        <vehicle id="a.45" speed="11.933567" pos="140.382679" lane="in_0"/>
        <vehicle id="a.46" speed="13.036994" pos="103.181433" lane="in_0"/>
        <vehicle id="a.47" speed="12.259138" pos="61.550265" lane="in_0"/>
        <vehicle id="a.48" speed="6.790514" pos="22.452474" lane="in_0"/>
        <vehicle id="a.49" speed="2.346946" pos="7.446946" lane="in_0"/>
        <vehicle id="b.10" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="a.33" speed="12.596720" pos="214.180492" lane="out_0"/>
        <vehicle id="a.34" speed="10.234120" pos="156.313715" lane="out_0"/>
        <vehicle id="a.35" speed="11.568414" pos="136.948020" lane="out_0"/>
        <vehicle id="a.36" speed="10.978239" pos="115.967076" lane="out_0"/>
        <vehicle id="a.37" speed="12.103853" pos="91.945790" lane="out_0"/>
        <vehicle id="a.38" speed="13.548084" pos="65.601153" lane="out_0"/>
        <vehicle id="a.39" speed="12.798111" pos="37.514071" lane="out_0"/>
        <vehicle id="a.40" speed="6.277858" pos="7.529147" lane=":J_0_0"/>
        <vehicle id="a.41" speed="6.962216" pos="293.067952" lane="in_0"/>
        <vehicle id="a.42" speed="11.738181" pos="277.240576" lane="in_0"/>
        <vehicle id="a.43" speed="14.242863" pos="247.651235" lane="in_0"/>
        <vehicle id="a.44" speed="12.012024" pos="173.968169" lane="in_0"/>
        <vehicle id="a.45" speed="11.491530" pos="151.874209" lane="in_0"/>
        <vehicle id="a.46" speed="12.464936" pos="115.646369" lane="in_0"/>
        <vehicle id="a.47" speed="13.038961" pos="74.589226" lane="in_0"/>
        <vehicle id="a.48" speed="8.366435" pos="30.818909" lane="in_0"/>
        <vehicle id="a.49" speed="4.351768" pos="11.798714" lane="in_0"/>
        <vehicle id="b.10" speed="2.032688" pos="7.132688" lane="out_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="a.34" speed="11.367766" pos="167.681481" lane="out_0"/>
        <vehicle id="a.35" speed="9.783835" pos="146.731855" lane="out_0"/>
        <vehicle id="a.36" speed="11.565085" pos="127.532161" lane="out_0"/>
        <vehicle id="a.37" speed="12.407082" pos="104.352872" lane="out_0"/>
        <vehicle id="a.38" speed="13.498397" pos="79.099550" lane="out_0"/>
        <vehicle id="a.39" speed="13.847429" pos="51.361500" lane="out_0"/>
        <vehicle id="a.40" speed="4.530515" pos="12.059661" lane=":J_0_0"/>
        <vehicle id="a.41" speed="6.095235" pos="299.163186" lane="in_0"/>
        <vehicle id="a.42" speed="7.238181" pos="284.478757" lane="in_0"/>
        <vehicle id="a.43" speed="13.502805" pos="261.154040" lane="in_0"/>
        <vehicle id="a.44" speed="12.029042" pos="185.997210" lane="in_0"/>
        <vehicle id="a.45" speed="12.452785" pos="164.326994" lane="in_0"/>
        <vehicle id="a.46" speed="12.396801" pos="128.043169" lane="in_0"/>
        <vehicle id="a.47" speed="11.895786" pos="86.485011" lane="in_0"/>
        <vehicle id="a.48" speed="10.576891" pos="41.395800" lane="in_0"/>
        <vehicle id="a.49" speed="5.658381" pos="17.457095" lane="in_0"/>
        <vehicle id="a.50" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="3.885542" pos="11.018230" lane="out_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="a.34" speed="10.947171" pos="178.628652" lane="out_0"/>
        <vehicle id="a.35" speed="11.327795" pos="158.059651" lane="out_0"/>
        <vehicle id="a.36" speed="10.207484" pos="137.739644" lane="out_0"/>
        <vehicle id="a.37" speed="11.962799" pos="116.315671" lane="out_0"/>
        <vehicle id="a.38" speed="13.841217" pos="92.940767" lane="out_0"/>
        <vehicle id="a.39" speed="13.163123" pos="64.524623" lane="out_0"/>
        <vehicle id="a.40" speed="3.830595" pos="3.390256" lane="out_0"/>
        <vehicle id="a.41" speed="3.754411" pos="2.917598" lane=":J_0_0"/>
        <vehicle id="a.42" speed="5.817097" pos="290.295854" lane="in_0"/>
        <vehicle id="a.43" speed="10.209443" pos="271.363483" lane="in_0"/>
        <vehicle id="a.44" speed="10.896062" pos="196.893272" lane="in_0"/>
        <vehicle id="a.45" speed="11.853922" pos="176.180916" lane="in_0"/>
        <vehicle id="a.46" speed="12.727291" pos="140.770460" lane="in_0"/>
        <vehicle id="a.47" speed="12.079358" pos="98.564370" lane="in_0"/>
        <vehicle id="a.48" speed="12.029455" pos="53.425255" lane="in_0"/>
        <vehicle id="a.49" speed="7.322268" pos="24.779363" lane="in_0"/>
        <vehicle id="a.50" speed="1.631398" pos="6.731398" lane="in_0"/>
        <vehicle id="b.10" speed="6.183309" pos="17.201538" lane="out_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="a.34" speed="10.221920" pos="188.850572" lane="out_0"/>
        <vehicle id="a.35" speed="11.372800" pos="169.432451" lane="out_0"/>
        <vehicle id="a.36" speed="11.615321" pos="149.354965" lane="out_0"/>
        <vehicle id="a.37" speed="10.976399" pos="127.292070" lane="out_0"/>
        <vehicle id="a.38" speed="12.289268" pos="105.230035" lane="out_0"/>
        <vehicle id="a.39" speed="13.781444" pos="78.306068" lane="out_0"/>
        <vehicle id="a.40" speed="6.146849" pos="9.537104" lane="out_0"/>
        <vehicle id="a.41" speed="4.685667" pos="7.603265" lane=":J_0_0"/>
        <vehicle id="a.42" speed="4.617836" pos="294.913690" lane="in_0"/>
        <vehicle id="a.43" speed="7.345387" pos="278.708870" lane="in_0"/>
        <vehicle id="a.44" speed="11.597169" pos="208.490441" lane="in_0"/>
        <vehicle id="a.45" speed="10.646168" pos="186.827084" lane="in_0"/>
        <vehicle id="a.46" speed="12.303731" pos="153.074191" lane="in_0"/>
        <vehicle id="a.47" speed="12.113493" pos="110.677863" lane="in_0"/>
        <vehicle id="a.48" speed="11.798185" pos="65.223440" lane="in_0"/>
        <vehicle id="a.49" speed="9.630939" pos="34.410302" lane="in_0"/>
        <vehicle id="a.50" speed="2.936215" pos="9.667612" lane="in_0"/>
        <vehicle id="b.10" speed="8.676295" pos="25.877833" lane="out_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="a.34" speed="10.706348" pos="199.556920" lane="out_0"/>
        <vehicle id="a.35" speed="10.474971" pos="179.907422" lane="out_0"/>
        <vehicle id="a.36" speed="11.193667" pos="160.548633" lane="out_0"/>
        <vehicle id="a.37" speed="12.450779" pos="139.742849" lane="out_0"/>
        <vehicle id="a.38" speed="10.967669" pos="116.197704" lane="out_0"/>
        <vehicle id="a.39" speed="14.184756" pos="92.490824" lane="out_0"/>
        <vehicle id="a.40" speed="8.289877" pos="17.826981" lane="out_0"/>
        <vehicle id="a.41" speed="5.650341" pos="0.753606" lane="out_0"/>
        <vehicle id="a.42" speed="3.719150" pos="298.632841" lane="in_0"/>
        <vehicle id="a.43" speed="5.607017" pos="284.315887" lane="in_0"/>
        <vehicle id="a.44" speed="11.109282" pos="219.599723" lane="in_0"/>
        <vehicle id="a.45" speed="11.277294" pos="198.104378" lane="in_0"/>
        <vehicle id="a.46" speed="12.430141" pos="165.504332" lane="in_0"/>
        <vehicle id="a.47" speed="12.456655" pos="123.134518" lane="in_0"/>
        <vehicle id="a.48" speed="12.074004" pos="77.297444" lane="in_0"/>
        <vehicle id="a.49" speed="11.152240" pos="45.562542" lane="in_0"/>
        <vehicle id="a.50" speed="5.440189" pos="15.107802" lane="in_0"/>
        <vehicle id="a.51" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="10.444824" pos="36.322657" lane="out_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="a.34" speed="10.837468" pos="210.394387" lane="out_0"/>
        <vehicle id="a.35" speed="10.920262" pos="190.827684" lane="out_0"/>
        <vehicle id="a.36" speed="10.564965" pos="171.113598" lane="out_0"/>
        <vehicle id="a.37" speed="11.227647" pos="150.970496" lane="out_0"/>
        <vehicle id="a.38" speed="13.140345" pos="129.338050" lane="out_0"/>
        <vehicle id="a.39" speed="12.573853" pos="105.064677" lane="out_0"/>
        <vehicle id="a.40" speed="9.581865" pos="27.408846" lane="out_0"/>
        <vehicle id="a.41" speed="7.924139" pos="8.677745" lane="out_0"/>
        <vehicle id="a.42" speed="6.094851" pos="4.727692" lane=":J_0_0"/>
        <vehicle id="a.43" speed="4.375204" pos="288.691091" lane="in_0"/>
        <vehicle id="a.44" speed="11.813294" pos="231.413018" lane="in_0"/>
        <vehicle id="a.45" speed="11.600682" pos="209.705060" lane="in_0"/>
        <vehicle id="a.46" speed="12.337586" pos="177.841918" lane="in_0"/>
        <vehicle id="a.47" speed="12.160837" pos="135.295355" lane="in_0"/>
        <vehicle id="a.48" speed="11.326512" pos="88.623956" lane="in_0"/>
        <vehicle id="a.49" speed="11.851372" pos="57.413914" lane="in_0"/>
        <vehicle id="a.50" speed="7.063607" pos="22.171409" lane="in_0"/>
        <vehicle id="a.51" speed="1.863196" pos="6.963196" lane="in_0"/>
        <vehicle id="b.10" speed="11.931644" pos="48.254301" lane="out_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="a.35" speed="10.664778" pos="201.492462" lane="out_0"/>
        <vehicle id="a.36" speed="11.260433" pos="182.374031" lane="out_0"/>
        <vehicle id="a.37" speed="10.316030" pos="161.286526" lane="out_0"/>
        <vehicle id="a.38" speed="12.026310" pos="141.364360" lane="out_0"/>
        <vehicle id="a.39" speed="13.758459" pos="118.823136" lane="out_0"/>
        <vehicle id="a.40" speed="11.150473" pos="38.559319" lane="out_0"/>
        <vehicle id="a.41" speed="9.799736" pos="18.477482" lane="out_0"/>
        <vehicle id="a.42" speed="8.123263" pos="0.350955" lane="out_0"/>
        <vehicle id="a.43" speed="5.676357" pos="294.367449" lane="in_0"/>
        <vehicle id="a.44" speed="11.712084" pos="243.125102" lane="in_0"/>
        <vehicle id="a.45" speed="11.480930" pos="221.185990" lane="in_0"/>
        <vehicle id="a.46" speed="12.421460" pos="190.263378" lane="in_0"/>
        <vehicle id="a.47" speed="12.510491" pos="147.805847" lane="in_0"/>
        <vehicle id="a.48" speed="11.730658" pos="100.354614" lane="in_0"/>
        <vehicle id="a.49" speed="11.599166" pos="69.013080" lane="in_0"/>
        <vehicle id="a.50" speed="8.777666" pos="30.949075" lane="in_0"/>
        <vehicle id="a.51" speed="3.617006" pos="10.580202" lane="in_0"/>
        <vehicle id="b.10" speed="13.083668" pos="61.337969" lane="out_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="a.35" speed="12.899676" pos="214.392139" lane="out_0"/>
        <vehicle id="a.36" speed="10.930829" pos="193.304859" lane="out_0"/>
        <vehicle id="a.37" speed="11.383719" pos="172.670245" lane="out_0"/>
        <vehicle id="a.38" speed="10.674882" pos="152.039242" lane="out_0"/>
        <vehicle id="a.39" speed="12.198210" pos="131.021346" lane="out_0"/>
        <vehicle id="a.40" speed="12.224198" pos="50.783518" lane="out_0"/>
        <vehicle id="a.41" speed="11.023829" pos="29.501311" lane="out_0"/>
        <vehicle id="a.42" speed="9.175663" pos="9.526618" lane="out_0"/>
        <vehicle id="a.43" speed="7.629049" pos="1.996497" lane=":J_0_0"/>
        <vehicle id="a.44" speed="11.147602" pos="254.272704" lane="in_0"/>
        <vehicle id="a.45" speed="12.365562" pos="233.551552" lane="in_0"/>
        <vehicle id="a.46" speed="12.700986" pos="202.964364" lane="in_0"/>
        <vehicle id="a.47" speed="12.892380" pos="160.698226" lane="in_0"/>
        <vehicle id="a.48" speed="11.913268" pos="112.267882" lane="in_0"/>
        <vehicle id="a.49" speed="10.877557" pos="79.890637" lane="in_0"/>
        <vehicle id="a.50" speed="10.895085" pos="41.844160" lane="in_0"/>
        <vehicle id="a.51" speed="5.294137" pos="15.874338" lane="in_0"/>
        <vehicle id="a.52" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="14.279715" pos="75.617684" lane="out_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="a.36" speed="12.202714" pos="205.507574" lane="out_0"/>
        <vehicle id="a.37" speed="10.551096" pos="183.221342" lane="out_0"/>
        <vehicle id="a.38" speed="11.414897" pos="163.454139" lane="out_0"/>
        <vehicle id="a.39" speed="10.904593" pos="141.925939" lane="out_0"/>
        <vehicle id="a.40" speed="12.104944" pos="62.888462" lane="out_0"/>
        <vehicle id="a.41" speed="12.580286" pos="42.081597" lane="out_0"/>
        <vehicle id="a.42" speed="10.942539" pos="20.469157" lane="out_0"/>
        <vehicle id="a.43" speed="7.972602" pos="9.969099" lane=":J_0_0"/>
        <vehicle id="a.44" speed="10.933681" pos="265.206385" lane="in_0"/>
        <vehicle id="a.45" speed="11.309878" pos="244.861431" lane="in_0"/>
        <vehicle id="a.46" speed="13.251741" pos="216.216105" lane="in_0"/>
        <vehicle id="a.47" speed="13.043824" pos="173.742051" lane="in_0"/>
        <vehicle id="a.48" speed="11.208023" pos="123.475904" lane="in_0"/>
        <vehicle id="a.49" speed="11.897490" pos="91.788127" lane="in_0"/>
        <vehicle id="a.50" speed="12.381367" pos="54.225527" lane="in_0"/>
        <vehicle id="a.51" speed="7.027401" pos="22.901740" lane="in_0"/>
        <vehicle id="a.52" speed="1.602137" pos="6.702137" lane="in_0"/>
        <vehicle id="b.10" speed="13.683983" pos="89.301666" lane="out_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="a.36" speed="13.570873" pos="219.078446" lane="out_0"/>
        <vehicle id="a.37" speed="12.336487" pos="195.557829" lane="out_0"/>
        <vehicle id="a.38" speed="10.116138" pos="173.570277" lane="out_0"/>
        <vehicle id="a.39" speed="11.682735" pos="153.608674" lane="out_0"/>
        <vehicle id="a.40" speed="11.873930" pos="74.762392" lane="out_0"/>
        <vehicle id="a.41" speed="12.165010" pos="54.246606" lane="out_0"/>
        <vehicle id="a.42" speed="11.939776" pos="32.408934" lane="out_0"/>
        <vehicle id="a.43" speed="7.656557" pos="5.125656" lane="out_0"/>
        <vehicle id="a.44" speed="11.608420" pos="276.814805" lane="in_0"/>
        <vehicle id="a.45" speed="11.336129" pos="256.197560" lane="in_0"/>
        <vehicle id="a.46" speed="13.318069" pos="229.534174" lane="in_0"/>
        <vehicle id="a.47" speed="12.660880" pos="186.402931" lane="in_0"/>
        <vehicle id="a.48" speed="11.838207" pos="135.314112" lane="in_0"/>
        <vehicle id="a.49" speed="10.940502" pos="102.728629" lane="in_0"/>
        <vehicle id="a.50" speed="14.661022" pos="68.886549" lane="in_0"/>
        <vehicle id="a.51" speed="9.211420" pos="32.113160" lane="in_0"/>
        <vehicle id="a.52" speed="3.750129" pos="10.452266" lane="in_0"/>
        <vehicle id="b.10" speed="14.252552" pos="103.554218" lane="out_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="a.37" speed="11.788961" pos="207.346790" lane="out_0"/>
        <vehicle id="a.38" speed="12.605016" pos="186.175293" lane="out_0"/>
        <vehicle id="a.39" speed="10.577254" pos="164.185928" lane="out_0"/>
        <vehicle id="a.40" speed="11.687041" pos="86.449433" lane="out_0"/>
        <vehicle id="a.41" speed="12.239024" pos="66.485630" lane="out_0"/>
        <vehicle id="a.42" speed="12.777480" pos="45.186413" lane="out_0"/>
        <vehicle id="a.43" speed="9.505482" pos="14.631139" lane="out_0"/>
        <vehicle id="a.44" speed="10.922760" pos="287.737565" lane="in_0"/>
        <vehicle id="a.45" speed="11.068643" pos="267.266203" lane="in_0"/>
        <vehicle id="a.46" speed="12.506780" pos="242.040954" lane="in_0"/>
        <vehicle id="a.47" speed="13.066420" pos="199.469351" lane="in_0"/>
        <vehicle id="a.48" speed="10.949319" pos="146.263431" lane="in_0"/>
        <vehicle id="a.49" speed="11.791869" pos="114.520498" lane="in_0"/>
        <vehicle id="a.50" speed="14.519792" pos="83.406342" lane="in_0"/>
        <vehicle id="a.51" speed="10.678011" pos="42.791171" lane="in_0"/>
        <vehicle id="a.52" speed="5.671555" pos="16.123821" lane="in_0"/>
        <vehicle id="a.53" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="14.302145" pos="117.856363" lane="out_0"/>
        <vehicle id="b.11" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="a.37" speed="11.642219" pos="218.989009" lane="out_0"/>
        <vehicle id="a.38" speed="11.120429" pos="197.295722" lane="out_0"/>
        <vehicle id="a.39" speed="12.335120" pos="176.521048" lane="out_0"/>
        <vehicle id="a.40" speed="12.363599" pos="98.813031" lane="out_0"/>
        <vehicle id="a.41" speed="11.066336" pos="77.551966" lane="out_0"/>
        <vehicle id="a.42" speed="11.930328" pos="57.116741" lane="out_0"/>
        <vehicle id="a.43" speed="11.317790" pos="25.948929" lane="out_0"/>
        <vehicle id="a.44" speed="10.440037" pos="298.177602" lane="in_0"/>
        <vehicle id="a.45" speed="11.563497" pos="278.829700" lane="in_0"/>
        <vehicle id="a.46" speed="13.266188" pos="255.307142" lane="in_0"/>
        <vehicle id="a.47" speed="12.880112" pos="212.349462" lane="in_0"/>
        <vehicle id="a.48" speed="11.407764" pos="157.671195" lane="in_0"/>
        <vehicle id="a.49" speed="11.416956" pos="125.937454" lane="in_0"/>
        <vehicle id="a.50" speed="14.038373" pos="97.444714" lane="in_0"/>
        <vehicle id="a.51" speed="13.237841" pos="56.029012" lane="in_0"/>
        <vehicle id="a.52" speed="8.160448" pos="24.284269" lane="in_0"/>
        <vehicle id="a.53" speed="2.552682" pos="7.652682" lane="in_0"/>
        <vehicle id="b.10" speed="14.156179" pos="132.012542" lane="out_0"/>
        <vehicle id="b.11" speed="1.308451" pos="6.408451" lane="out_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="a.38" speed="12.104237" pos="209.399959" lane="out_0"/>
        <vehicle id="a.39" speed="10.766150" pos="187.287198" lane="out_0"/>
        <vehicle id="a.40" speed="12.012660" pos="110.825692" lane="out_0"/>
        <vehicle id="a.41" speed="11.814965" pos="89.366931" lane="out_0"/>
        <vehicle id="a.42" speed="10.732165" pos="67.848906" lane="out_0"/>
        <vehicle id="a.43" speed="13.471998" pos="39.420927" lane="out_0"/>
        <vehicle id="a.44" speed="5.940037" pos="4.117640" lane=":J_0_0"/>
        <vehicle id="a.45" speed="10.650089" pos="289.479789" lane="in_0"/>
        <vehicle id="a.46" speed="12.170904" pos="267.478046" lane="in_0"/>
        <vehicle id="a.47" speed="12.521073" pos="224.870535" lane="in_0"/>
        <vehicle id="a.48" speed="11.223560" pos="168.894756" lane="in_0"/>
        <vehicle id="a.49" speed="11.972576" pos="137.910030" lane="in_0"/>
        <vehicle id="a.50" speed="13.187151" pos="110.631865" lane="in_0"/>
        <vehicle id="a.51" speed="14.543962" pos="70.572974" lane="in_0"/>
        <vehicle id="a.52" speed="10.181219" pos="34.465489" lane="in_0"/>
        <vehicle id="a.53" speed="5.093833" pos="12.746515" lane="in_0"/>
        <vehicle id="a.54" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="14.208607" pos="146.221148" lane="out_0"/>
        <vehicle id="b.11" speed="3.484887" pos="9.893338" lane="out_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="a.39" speed="11.895628" pos="199.182825" lane="out_0"/>
        <vehicle id="a.40" speed="11.506434" pos="122.332126" lane="out_0"/>
        <vehicle id="a.41" speed="12.653344" pos="102.020275" lane="out_0"/>
        <vehicle id="a.42" speed="11.743752" pos="79.592658" lane="out_0"/>
        <vehicle id="a.43" speed="13.727564" pos="53.148491" lane="out_0"/>
        <vehicle id="a.44" speed="6.814150" pos="10.931790" lane=":J_0_0"/>
        <vehicle id="a.45" speed="6.150089" pos="295.629878" lane="in_0"/>
        <vehicle id="a.46" speed="11.480917" pos="278.958963" lane="in_0"/>
        <vehicle id="a.47" speed="12.357697" pos="237.228232" lane="in_0"/>
        <vehicle id="a.48" speed="11.728154" pos="180.622909" lane="in_0"/>
        <vehicle id="a.49" speed="12.055101" pos="149.965131" lane="in_0"/>
        <vehicle id="a.50" speed="13.902219" pos="124.534084" lane="in_0"/>
        <vehicle id="a.51" speed="14.776735" pos="85.349709" lane="in_0"/>
        <vehicle id="a.52" speed="12.405671" pos="46.871159" lane="in_0"/>
        <vehicle id="a.53" speed="7.685305" pos="20.431820" lane="in_0"/>
        <vehicle id="a.54" speed="0.564220" pos="5.664220" lane="in_0"/>
        <vehicle id="b.10" speed="13.370827" pos="159.591976" lane="out_0"/>
        <vehicle id="b.11" speed="5.899557" pos="15.792896" lane="out_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="a.39" speed="13.361306" pos="212.544132" lane="out_0"/>
        <vehicle id="a.40" speed="11.335242" pos="133.667367" lane="out_0"/>
        <vehicle id="a.41" speed="10.804917" pos="112.825192" lane="out_0"/>
        <vehicle id="a.42" speed="13.323208" pos="92.915867" lane="out_0"/>
        <vehicle id="a.43" speed="13.228356" pos="66.376847" lane="out_0"/>
        <vehicle id="a.44" speed="6.179804" pos="4.611594" lane="out_0"/>
        <vehicle id="a.45" speed="6.551429" pos="2.181307" lane=":J_0_0"/>
        <vehicle id="a.46" speed="7.478020" pos="286.436982" lane="in_0"/>
        <vehicle id="a.47" speed="12.629673" pos="249.857905" lane="in_0"/>
        <vehicle id="a.48" speed="11.438985" pos="192.061895" lane="in_0"/>
        <vehicle id="a.49" speed="11.986395" pos="161.951526" lane="in_0"/>
        <vehicle id="a.50" speed="13.030011" pos="137.564095" lane="in_0"/>
        <vehicle id="a.51" speed="14.238285" pos="99.587993" lane="in_0"/>
        <vehicle id="a.52" speed="12.333365" pos="59.204524" lane="in_0"/>
        <vehicle id="a.53" speed="9.371126" pos="29.802946" lane="in_0"/>
        <vehicle id="a.54" speed="2.694400" pos="8.358620" lane="in_0"/>
        <vehicle id="b.10" speed="13.412703" pos="173.004679" lane="out_0"/>
        <vehicle id="b.11" speed="8.006576" pos="23.799472" lane="out_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="a.40" speed="11.926666" pos="145.594033" lane="out_0"/>
        <vehicle id="a.41" speed="11.745696" pos="124.570888" lane="out_0"/>
        <vehicle id="a.42" speed="10.397145" pos="103.313012" lane="out_0"/>
        <vehicle id="a.43" speed="14.034507" pos="80.411354" lane="out_0"/>
        <vehicle id="a.44" speed="8.617993" pos="13.229588" lane="out_0"/>
        <vehicle id="a.45" speed="6.160816" pos="8.342123" lane=":J_0_0"/>
        <vehicle id="a.46" speed="6.185534" pos="292.622517" lane="in_0"/>
        <vehicle id="a.47" speed="12.522358" pos="262.380263" lane="in_0"/>
        <vehicle id="a.48" speed="11.035180" pos="203.097075" lane="in_0"/>
        <vehicle id="a.49" speed="10.947380" pos="172.898906" lane="in_0"/>
        <vehicle id="a.50" speed="12.346901" pos="149.910996" lane="in_0"/>
        <vehicle id="a.51" speed="14.388233" pos="113.976227" lane="in_0"/>
        <vehicle id="a.52" speed="12.385567" pos="71.590091" lane="in_0"/>
        <vehicle id="a.53" speed="11.462352" pos="41.265298" lane="in_0"/>
        <vehicle id="a.54" speed="4.858364" pos="13.216984" lane="in_0"/>
        <vehicle id="a.55" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.10" speed="14.148542" pos="187.153221" lane="out_0"/>
        <vehicle id="b.11" speed="9.509306" pos="33.308778" lane="out_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="a.40" speed="11.428580" pos="157.022613" lane="out_0"/>
        <vehicle id="a.41" speed="12.142663" pos="136.713551" lane="out_0"/>
        <vehicle id="a.42" speed="11.661610" pos="114.974621" lane="out_0"/>
        <vehicle id="a.43" speed="11.017044" pos="91.428398" lane="out_0"/>
        <vehicle id="a.44" speed="9.342135" pos="22.571722" lane="out_0"/>
        <vehicle id="a.45" speed="7.677662" pos="3.519785" lane="out_0"/>
        <vehicle id="a.46" speed="6.701943" pos="299.324460" lane="in_0"/>
        <vehicle id="a.47" speed="11.369292" pos="273.749555" lane="in_0"/>
        <vehicle id="a.48" speed="12.005496" pos="215.102571" lane="in_0"/>
        <vehicle id="a.49" speed="11.920102" pos="184.819008" lane="in_0"/>
        <vehicle id="a.50" speed="11.342327" pos="161.253323" lane="in_0"/>
        <vehicle id="a.51" speed="15.227656" pos="129.203883" lane="in_0"/>
        <vehicle id="a.52" speed="11.951261" pos="83.541352" lane="in_0"/>
        <vehicle id="a.53" speed="13.252629" pos="54.517927" lane="in_0"/>
        <vehicle id="a.54" speed="6.749992" pos="19.966976" lane="in_0"/>
        <vehicle id="a.55" speed="0.762890" pos="5.862890" lane="in_0"/>
        <vehicle id="b.10" speed="13.775772" pos="200.928993" lane="out_0"/>
        <vehicle id="b.11" speed="10.810556" pos="44.119334" lane="out_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="a.40" speed="12.176485" pos="169.199099" lane="out_0"/>
        <vehicle id="a.41" speed="10.781344" pos="147.494895" lane="out_0"/>
        <vehicle id="a.42" speed="12.816791" pos="127.791412" lane="out_0"/>
        <vehicle id="a.43" speed="11.933976" pos="103.362375" lane="out_0"/>
        <vehicle id="a.44" speed="11.648262" pos="34.219984" lane="out_0"/>
        <vehicle id="a.45" speed="8.874045" pos="12.393830" lane="out_0"/>
        <vehicle id="a.46" speed="6.819350" pos="6.143810" lane=":J_0_0"/>
        <vehicle id="a.47" speed="10.762129" pos="284.511684" lane="in_0"/>
        <vehicle id="a.48" speed="11.141825" pos="226.244397" lane="in_0"/>
        <vehicle id="a.49" speed="11.533984" pos="196.352992" lane="in_0"/>
        <vehicle id="a.50" speed="12.113090" pos="173.366413" lane="in_0"/>
        <vehicle id="a.51" speed="14.283572" pos="143.487455" lane="in_0"/>
        <vehicle id="a.52" speed="12.473448" pos="96.014800" lane="in_0"/>
        <vehicle id="a.53" speed="14.237968" pos="68.755895" lane="in_0"/>
        <vehicle id="a.54" speed="8.130641" pos="28.097617" lane="in_0"/>
        <vehicle id="a.55" speed="2.281430" pos="8.144320" lane="in_0"/>
        <vehicle id="b.10" speed="13.335198" pos="214.264191" lane="out_0"/>
        <vehicle id="b.11" speed="13.300042" pos="57.419377" lane="out_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="a.40" speed="11.767375" pos="180.966474" lane="out_0"/>
        <vehicle id="a.41" speed="11.699782" pos="159.194677" lane="out_0"/>
        <vehicle id="a.42" speed="10.732777" pos="138.524189" lane="out_0"/>
        <vehicle id="a.43" speed="13.115572" pos="116.477946" lane="out_0"/>
        <vehicle id="a.44" speed="11.360257" pos="45.580242" lane="out_0"/>
        <vehicle id="a.45" speed="10.877120" pos="23.270950" lane="out_0"/>
        <vehicle id="a.46" speed="7.732095" pos="1.375905" lane="out_0"/>
        <vehicle id="a.47" speed="8.263989" pos="292.775674" lane="in_0"/>
        <vehicle id="a.48" speed="11.435453" pos="237.679850" lane="in_0"/>
        <vehicle id="a.49" speed="12.010724" pos="208.363715" lane="in_0"/>
        <vehicle id="a.50" speed="12.003123" pos="185.369536" lane="in_0"/>
        <vehicle id="a.51" speed="14.363110" pos="157.850565" lane="in_0"/>
        <vehicle id="a.52" speed="12.048584" pos="108.063384" lane="in_0"/>
        <vehicle id="a.53" speed="13.475919" pos="82.231814" lane="in_0"/>
        <vehicle id="a.54" speed="10.288805" pos="38.386421" lane="in_0"/>
        <vehicle id="a.55" speed="3.583191" pos="11.727511" lane="in_0"/>
        <vehicle id="b.11" speed="15.583014" pos="73.002391" lane="out_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="a.40" speed="11.376944" pos="192.343417" lane="out_0"/>
        <vehicle id="a.41" speed="11.675359" pos="170.870037" lane="out_0"/>
        <vehicle id="a.42" speed="11.813191" pos="150.337380" lane="out_0"/>
        <vehicle id="a.43" speed="10.769548" pos="127.247494" lane="out_0"/>
        <vehicle id="a.44" speed="11.146054" pos="56.726295" lane="out_0"/>
        <vehicle id="a.45" speed="11.499979" pos="34.770929" lane="out_0"/>
        <vehicle id="a.46" speed="9.234712" pos="10.610617" lane="out_0"/>
        <vehicle id="a.47" speed="5.007027" pos="297.782700" lane="in_0"/>
        <vehicle id="a.48" speed="11.741297" pos="249.421147" lane="in_0"/>
        <vehicle id="a.49" speed="11.211637" pos="219.575353" lane="in_0"/>
        <vehicle id="a.50" speed="12.864659" pos="198.234195" lane="in_0"/>
        <vehicle id="a.51" speed="13.402206" pos="171.252770" lane="in_0"/>
        <vehicle id="a.52" speed="12.295777" pos="120.359161" lane="in_0"/>
        <vehicle id="a.53" speed="13.837303" pos="96.069117" lane="in_0"/>
        <vehicle id="a.54" speed="12.855012" pos="51.241433" lane="in_0"/>
        <vehicle id="a.55" speed="5.548822" pos="17.276333" lane="in_0"/>
        <vehicle id="a.56" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.11" speed="14.757522" pos="87.759913" lane="out_0"/>
    </timestep>
    <timestep time="174.000">
        <vehicle id="a.40" speed="12.295565" pos="204.638983" lane="out_0"/>
        <vehicle id="a.41" speed="11.608356" pos="182.478393" lane="out_0"/>
        <vehicle id="a.42" speed="10.912710" pos="161.250090" lane="out_0"/>
        <vehicle id="a.43" speed="11.834211" pos="139.081705" lane="out_0"/>
        <vehicle id="a.44" speed="11.751107" pos="68.477402" lane="out_0"/>
        <vehicle id="a.45" speed="11.363812" pos="46.134741" lane="out_0"/>
        <vehicle id="a.46" speed="11.122934" pos="21.733551" lane="out_0"/>
        <vehicle id="a.47" speed="1.170896" pos="298.953597" lane="in_0"/>
        <vehicle id="a.48" speed="11.952666" pos="261.373812" lane="in_0"/>
        <vehicle id="a.49" speed="11.186404" pos="230.761757" lane="in_0"/>
        <vehicle id="a.50" speed="11.074124" pos="209.308319" lane="in_0"/>
        <vehicle id="a.51" speed="13.545499" pos="184.798269" lane="in_0"/>
        <vehicle id="a.52" speed="12.321259" pos="132.680420" lane="in_0"/>
        <vehicle id="a.53" speed="12.623441" pos="108.692559" lane="in_0"/>
        <vehicle id="a.54" speed="13.295832" pos="64.537265" lane="in_0"/>
        <vehicle id="a.55" speed="7.448462" pos="24.724796" lane="in_0"/>
        <vehicle id="a.56" speed="1.447449" pos="6.547449" lane="in_0"/>
        <vehicle id="b.11" speed="15.550971" pos="103.310884" lane="out_0"/>
        <vehicle id="b.12" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="175.000">
        <vehicle id="a.40" speed="11.669316" pos="216.308298" lane="out_0"/>
        <vehicle id="a.41" speed="12.486857" pos="194.965249" lane="out_0"/>
        <vehicle id="a.42" speed="12.288754" pos="173.538844" lane="out_0"/>
        <vehicle id="a.43" speed="11.857416" pos="150.939120" lane="out_0"/>
        <vehicle id="a.44" speed="11.833478" pos="80.310880" lane="out_0"/>
        <vehicle id="a.45" speed="11.563273" pos="57.698014" lane="out_0"/>
        <vehicle id="a.46" speed="12.631270" pos="34.364821" lane="out_0"/>
        <vehicle id="a.47" speed="0.024846" pos="298.978443" lane="in_0"/>
        <vehicle id="a.48" speed="12.104261" pos="273.478074" lane="in_0"/>
        <vehicle id="a.49" speed="10.916041" pos="241.677798" lane="in_0"/>
        <vehicle id="a.50" speed="11.676496" pos="220.984815" lane="in_0"/>
        <vehicle id="a.51" speed="12.243850" pos="197.042119" lane="in_0"/>
        <vehicle id="a.52" speed="12.895328" pos="145.575748" lane="in_0"/>
        <vehicle id="a.53" speed="12.782012" pos="121.474571" lane="in_0"/>
        <vehicle id="a.54" speed="13.514640" pos="78.051905" lane="in_0"/>
        <vehicle id="a.55" speed="8.873767" pos="33.598563" lane="in_0"/>
        <vehicle id="a.56" speed="3.406767" pos="9.954217" lane="in_0"/>
        <vehicle id="b.11" speed="15.621252" pos="118.932137" lane="out_0"/>
        <vehicle id="b.12" speed="2.275900" pos="7.375900" lane="out_0"/>
    </timestep>
    <timestep time="176.000">
        <vehicle id="a.41" speed="11.756506" pos="206.721755" lane="out_0"/>
        <vehicle id="a.42" speed="12.942670" pos="186.481514" lane="out_0"/>
        <vehicle id="a.43" speed="12.599435" pos="163.538555" lane="out_0"/>
        <vehicle id="a.44" speed="11.155184" pos="91.466064" lane="out_0"/>
        <vehicle id="a.45" speed="11.824538" pos="69.522552" lane="out_0"/>
        <vehicle id="a.46" speed="11.815921" pos="46.180742" lane="out_0"/>
        <vehicle id="a.47" speed="0.012587" pos="298.991030" lane="in_0"/>
        <vehicle id="a.48" speed="9.484935" pos="282.963008" lane="in_0"/>
        <vehicle id="a.49" speed="11.024714" pos="252.702512" lane="in_0"/>
        <vehicle id="a.50" speed="10.432593" pos="231.417408" lane="in_0"/>
        <vehicle id="a.51" speed="12.485976" pos="209.528095" lane="in_0"/>
        <vehicle id="a.52" speed="13.092828" pos="158.668576" lane="in_0"/>
        <vehicle id="a.53" speed="13.550023" pos="135.024595" lane="in_0"/>
        <vehicle id="a.54" speed="13.977376" pos="92.029281" lane="in_0"/>
        <vehicle id="a.55" speed="10.963190" pos="44.561753" lane="in_0"/>
        <vehicle id="a.56" speed="5.190832" pos="15.145049" lane="in_0"/>
        <vehicle id="a.57" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.11" speed="14.734412" pos="133.666549" lane="out_0"/>
        <vehicle id="b.12" speed="3.833514" pos="11.209413" lane="out_0"/>
    </timestep>
    <timestep time="177.000">
        <vehicle id="a.42" speed="11.896412" pos="198.377926" lane="out_0"/>
        <vehicle id="a.43" speed="12.721207" pos="176.259762" lane="out_0"/>
        <vehicle id="a.44" speed="11.255574" pos="102.721638" lane="out_0"/>
        <vehicle id="a.45" speed="12.180955" pos="81.703507" lane="out_0"/>
        <vehicle id="a.46" speed="12.114614" pos="58.295356" lane="out_0"/>
        <vehicle id="a.47" speed="0.007067" pos="298.998097" lane="in_0"/>
        <vehicle id="a.48" speed="5.533904" pos="288.496912" lane="in_0"/>
        <vehicle id="a.49" speed="12.154799" pos="264.857311" lane="in_0"/>
        <vehicle id="a.50" speed="11.280820" pos="242.698229" lane="in_0"/>
        <vehicle id="a.51" speed="11.732225" pos="221.260320" lane="in_0"/>
        <vehicle id="a.52" speed="12.759577" pos="171.428153" lane="in_0"/>
        <vehicle id="a.53" speed="12.878426" pos="147.903021" lane="in_0"/>
        <vehicle id="a.54" speed="13.251638" pos="105.280918" lane="in_0"/>
        <vehicle id="a.55" speed="13.126135" pos="57.687888" lane="in_0"/>
        <vehicle id="a.56" speed="6.713036" pos="21.858084" lane="in_0"/>
        <vehicle id="a.57" speed="1.787564" pos="6.887564" lane="in_0"/>
        <vehicle id="b.11" speed="15.160979" pos="148.827528" lane="out_0"/>
        <vehicle id="b.12" speed="6.029662" pos="17.239076" lane="out_0"/>
        <vehicle id="b.13" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="178.000">
        <vehicle id="a.42" speed="13.601274" pos="211.979200" lane="out_0"/>
        <vehicle id="a.43" speed="12.033891" pos="188.293653" lane="out_0"/>
        <vehicle id="a.44" speed="11.302074" pos="114.023712" lane="out_0"/>
        <vehicle id="a.45" speed="11.754583" pos="93.458090" lane="out_0"/>
        <vehicle id="a.46" speed="12.253849" pos="70.549205" lane="out_0"/>
        <vehicle id="a.47" speed="0.000813" pos="298.998910" lane="in_0"/>
        <vehicle id="a.48" speed="2.274242" pos="290.771154" lane="in_0"/>
        <vehicle id="a.49" speed="9.701696" pos="274.559007" lane="in_0"/>
        <vehicle id="a.50" speed="12.444087" pos="255.142316" lane="in_0"/>
        <vehicle id="a.51" speed="12.069419" pos="233.329739" lane="in_0"/>
        <vehicle id="a.52" speed="12.747602" pos="184.175755" lane="in_0"/>
        <vehicle id="a.53" speed="12.670576" pos="160.573597" lane="in_0"/>
        <vehicle id="a.54" speed="13.828760" pos="119.109678" lane="in_0"/>
        <vehicle id="a.55" speed="15.008177" pos="72.696064" lane="in_0"/>
        <vehicle id="a.56" speed="8.689080" pos="30.547164" lane="in_0"/>
        <vehicle id="a.57" speed="3.557175" pos="10.444740" lane="in_0"/>
        <vehicle id="b.11" speed="13.966646" pos="162.794173" lane="out_0"/>
        <vehicle id="b.12" speed="7.937602" pos="25.176677" lane="out_0"/>
        <vehicle id="b.13" speed="1.589092" pos="6.689092" lane="out_0"/>
    </timestep>
    <timestep time="179.000">
        <vehicle id="a.43" speed="13.243366" pos="201.537019" lane="out_0"/>
        <vehicle id="a.44" speed="11.202386" pos="125.226099" lane="out_0"/>
        <vehicle id="a.45" speed="11.842504" pos="105.300594" lane="out_0"/>
        <vehicle id="a.46" speed="12.535845" pos="83.085050" lane="out_0"/>
        <vehicle id="a.47" speed="0.000000" pos="298.998910" lane="in_0"/>
        <vehicle id="a.48" speed="0.491778" pos="291.262932" lane="in_0"/>
        <vehicle id="a.49" speed="6.281109" pos="280.840116" lane="in_0"/>
        <vehicle id="a.50" speed="10.384862" pos="265.527178" lane="in_0"/>
        <vehicle id="a.51" speed="12.952437" pos="246.282176" lane="in_0"/>
        <vehicle id="a.52" speed="12.057996" pos="196.233752" lane="in_0"/>
        <vehicle id="a.53" speed="12.496315" pos="173.069912" lane="in_0"/>
        <vehicle id="a.54" speed="13.397463" pos="132.507141" lane="in_0"/>
        <vehicle id="a.55" speed="14.453053" pos="87.149117" lane="in_0"/>
        <vehicle id="a.56" speed="10.880993" pos="41.428157" lane="in_0"/>
        <vehicle id="a.57" speed="5.195671" pos="15.640411" lane="in_0"/>
        <vehicle id="b.11" speed="12.935505" pos="175.729678" lane="out_0"/>
        <vehicle id="b.12" speed="9.780081" pos="34.956759" lane="out_0"/>
        <vehicle id="b.13" speed="3.013640" pos="9.702732" lane="out_0"/>
    </timestep>
    <timestep time="180.000">
        <vehicle id="a.43" speed="14.314872" pos="215.851891" lane="out_0"/>
        <vehicle id="a.44" speed="11.148414" pos="136.374513" lane="out_0"/>
        <vehicle id="a.45" speed="10.550306" pos="115.850900" lane="out_0"/>
        <vehicle id="a.46" speed="12.045466" pos="95.130517" lane="out_0"/>
        <vehicle id="a.47" speed="1.771897" pos="0.770807" lane=":J_0_0"/>
        <vehicle id="a.48" speed="0.232006" pos="291.494938" lane="in_0"/>
        <vehicle id="a.49" speed="1.781109" pos="282.621225" lane="in_0"/>
        <vehicle id="a.50" speed="6.188534" pos="271.715712" lane="in_0"/>
        <vehicle id="a.51" speed="10.523889" pos="256.806064" lane="in_0"/>
        <vehicle id="a.52" speed="13.031171" pos="209.264922" lane="in_0"/>
        <vehicle id="a.53" speed="12.478286" pos="185.548198" lane="in_0"/>
        <vehicle id="a.54" speed="13.884369" pos="146.391510" lane="in_0"/>
        <vehicle id="a.55" speed="13.977588" pos="101.126705" lane="in_0"/>
        <vehicle id="a.56" speed="12.831349" pos="54.259506" lane="in_0"/>
        <vehicle id="a.57" speed="6.785956" pos="22.426367" lane="in_0"/>
        <vehicle id="a.58" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.11" speed="13.402634" pos="189.132311" lane="out_0"/>
        <vehicle id="b.12" speed="11.128510" pos="46.085269" lane="out_0"/>
        <vehicle id="b.13" speed="4.661347" pos="14.364079" lane="out_0"/>
        <vehicle id="b.14" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="181.000">
        <vehicle id="a.44" speed="11.288705" pos="147.663218" lane="out_0"/>
        <vehicle id="a.45" speed="10.732590" pos="126.583489" lane="out_0"/>
        <vehicle id="a.46" speed="10.534674" pos="105.665190" lane="out_0"/>
        <vehicle id="a.47" speed="4.146523" pos="4.917330" lane=":J_0_0"/>
        <vehicle id="a.48" speed="1.446662" pos="292.941601" lane="in_0"/>
        <vehicle id="a.49" speed="1.317486" pos="283.938711" lane="in_0"/>
        <vehicle id="a.50" speed="2.995003" pos="274.710715" lane="in_0"/>
        <vehicle id="a.51" speed="6.410956" pos="263.217021" lane="in_0"/>
        <vehicle id="a.52" speed="11.936265" pos="221.201187" lane="in_0"/>
        <vehicle id="a.53" speed="12.814990" pos="198.363188" lane="in_0"/>
        <vehicle id="a.54" speed="14.026994" pos="160.418504" lane="in_0"/>
        <vehicle id="a.55" speed="14.638485" pos="115.765191" lane="in_0"/>
        <vehicle id="a.56" speed="13.884032" pos="68.143538" lane="in_0"/>
        <vehicle id="a.57" speed="8.838671" pos="31.265038" lane="in_0"/>
        <vehicle id="a.58" speed="1.326936" pos="6.426936" lane="in_0"/>
        <vehicle id="b.11" speed="14.526913" pos="203.659225" lane="out_0"/>
        <vehicle id="b.12" speed="13.628140" pos="59.713408" lane="out_0"/>
        <vehicle id="b.13" speed="7.013499" pos="21.377579" lane="out_0"/>
        <vehicle id="b.14" speed="1.321964" pos="6.421964" lane="out_0"/>
    </timestep>
    <timestep time="182.000">
        <vehicle id="a.44" speed="11.263633" pos="158.926851" lane="out_0"/>
        <vehicle id="a.45" speed="11.786977" pos="138.370466" lane="out_0"/>
        <vehicle id="a.46" speed="10.955024" pos="116.620214" lane="out_0"/>
        <vehicle id="a.47" speed="4.319700" pos="9.237030" lane=":J_0_0"/>
        <vehicle id="a.48" speed="3.644051" pos="296.585652" lane="in_0"/>
        <vehicle id="a.49" speed="1.188763" pos="285.127474" lane="in_0"/>
        <vehicle id="a.50" speed="1.713366" pos="276.424081" lane="in_0"/>
        <vehicle id="a.51" speed="3.182846" pos="266.399867" lane="in_0"/>
        <vehicle id="a.52" speed="13.068116" pos="234.269303" lane="in_0"/>
        <vehicle id="a.53" speed="11.888294" pos="210.251481" lane="in_0"/>
        <vehicle id="a.54" speed="13.577559" pos="173.996063" lane="in_0"/>
        <vehicle id="a.55" speed="14.128086" pos="129.893276" lane="in_0"/>
        <vehicle id="a.56" speed="13.961588" pos="82.105126" lane="in_0"/>
        <vehicle id="a.57" speed="10.892258" pos="42.157297" lane="in_0"/>
        <vehicle id="a.58" speed="3.743670" pos="10.170606" lane="in_0"/>
        <vehicle id="b.11" speed="15.691371" pos="219.350596" lane="out_0"/>
        <vehicle id="b.12" speed="15.484789" pos="75.198198" lane="out_0"/>
        <vehicle id="b.13" speed="8.459660" pos="29.837239" lane="out_0"/>
        <vehicle id="b.14" speed="3.519381" pos="9.941345" lane="out_0"/>
    </timestep>
    <timestep time="183.000">
        <vehicle id="a.44" speed="11.618767" pos="170.545618" lane="out_0"/>
        <vehicle id="a.45" speed="10.852298" pos="149.222764" lane="out_0"/>
        <vehicle id="a.46" speed="11.617351" pos="128.237566" lane="out_0"/>
        <vehicle id="a.47" speed="4.593279" pos="1.330309" lane="out_0"/>
        <vehicle id="a.48" speed="3.687014" pos="0.272666" lane=":J_0_0"/>
        <vehicle id="a.49" speed="3.493489" pos="288.620963" lane="in_0"/>
        <vehicle id="a.50" speed="0.727082" pos="277.151162" lane="in_0"/>
        <vehicle id="a.51" speed="1.703930" pos="268.103797" lane="in_0"/>
        <vehicle id="a.52" speed="11.562512" pos="245.831815" lane="in_0"/>
        <vehicle id="a.53" speed="12.880663" pos="223.132144" lane="in_0"/>
        <vehicle id="a.54" speed="13.370151" pos="187.366215" lane="in_0"/>
        <vehicle id="a.55" speed="13.945903" pos="143.839180" lane="in_0"/>
        <vehicle id="a.56" speed="13.110415" pos="95.215541" lane="in_0"/>
        <vehicle id="a.57" speed="13.356890" pos="55.514187" lane="in_0"/>
        <vehicle id="a.58" speed="5.125771" pos="15.296377" lane="in_0"/>
        <vehicle id="b.12" speed="14.631336" pos="89.829534" lane="out_0"/>
        <vehicle id="b.13" speed="10.556848" pos="40.394087" lane="out_0"/>
        <vehicle id="b.14" speed="5.198543" pos="15.139888" lane="out_0"/>
    </timestep>
    <timestep time="184.000">
        <vehicle id="a.44" speed="10.867409" pos="181.413027" lane="out_0"/>
        <vehicle id="a.45" speed="11.375798" pos="160.598561" lane="out_0"/>
        <vehicle id="a.46" speed="10.514655" pos="138.752221" lane="out_0"/>
        <vehicle id="a.47" speed="5.291041" pos="6.621350" lane="out_0"/>
        <vehicle id="a.48" speed="4.988547" pos="5.261213" lane=":J_0_0"/>
        <vehicle id="a.49" speed="3.701900" pos="292.322863" lane="in_0"/>
        <vehicle id="a.50" speed="3.031981" pos="280.183144" lane="in_0"/>
        <vehicle id="a.51" speed="1.517250" pos="269.621047" lane="in_0"/>
        <vehicle id="a.52" speed="8.780413" pos="254.612228" lane="in_0"/>
        <vehicle id="a.53" speed="12.468666" pos="235.600810" lane="in_0"/>
        <vehicle id="a.54" speed="13.802556" pos="201.168770" lane="in_0"/>
        <vehicle id="a.55" speed="14.701184" pos="158.540363" lane="in_0"/>
        <vehicle id="a.56" speed="13.836915" pos="109.052456" lane="in_0"/>
        <vehicle id="a.57" speed="13.464555" pos="68.978742" lane="in_0"/>
        <vehicle id="a.58" speed="7.023455" pos="22.319832" lane="in_0"/>
        <vehicle id="b.12" speed="15.092230" pos="104.921764" lane="out_0"/>
        <vehicle id="b.13" speed="11.877511" pos="52.271598" lane="out_0"/>
        <vehicle id="b.14" speed="7.298752" pos="22.438640" lane="out_0"/>
    </timestep>
    <timestep time="185.000">
        <vehicle id="a.44" speed="10.979083" pos="192.392110" lane="out_0"/>
        <vehicle id="a.45" speed="10.580920" pos="171.179482" lane="out_0"/>
        <vehicle id="a.46" speed="11.861935" pos="150.614155" lane="out_0"/>
        <vehicle id="a.47" speed="7.775771" pos="14.397121" lane="out_0"/>
        <vehicle id="a.48" speed="5.588182" pos="10.849395" lane=":J_0_0"/>
        <vehicle id="a.49" speed="3.982275" pos="296.305138" lane="in_0"/>
        <vehicle id="a.50" speed="4.017928" pos="284.201072" lane="in_0"/>
        <vehicle id="a.51" speed="2.463425" pos="272.084473" lane="in_0"/>
        <vehicle id="a.52" speed="4.998409" pos="259.610637" lane="in_0"/>
        <vehicle id="a.53" speed="8.579965" pos="244.180774" lane="in_0"/>
        <vehicle id="a.54" speed="13.978864" pos="215.147634" lane="in_0"/>
        <vehicle id="a.55" speed="13.758518" pos="172.298882" lane="in_0"/>
        <vehicle id="a.56" speed="13.264388" pos="122.316844" lane="in_0"/>
        <vehicle id="a.57" speed="12.964540" pos="81.943282" lane="in_0"/>
        <vehicle id="a.58" speed="8.711249" pos="31.031081" lane="in_0"/>
        <vehicle id="b.12" speed="14.110208" pos="119.031973" lane="out_0"/>
        <vehicle id="b.13" speed="13.546715" pos="65.818313" lane="out_0"/>
        <vehicle id="b.14" speed="9.009739" pos="31.448380" lane="out_0"/>
    </timestep>
    <timestep time="186.000">
        <vehicle id="a.44" speed="11.460883" pos="203.852993" lane="out_0"/>
        <vehicle id="a.45" speed="11.644751" pos="182.824233" lane="out_0"/>
        <vehicle id="a.46" speed="10.843221" pos="161.457376" lane="out_0"/>
        <vehicle id="a.47" speed="8.680880" pos="23.078002" lane="out_0"/>
        <vehicle id="a.48" speed="6.155521" pos="4.504916" lane="out_0"/>
        <vehicle id="a.49" speed="6.194539" pos="2.499676" lane=":J_0_0"/>
        <vehicle id="a.50" speed="4.493264" pos="288.694336" lane="in_0"/>
        <vehicle id="a.51" speed="4.336777" pos="276.421249" lane="in_0"/>
        <vehicle id="a.52" speed="4.518065" pos="264.128702" lane="in_0"/>
        <vehicle id="a.53" speed="5.740586" pos="249.921360" lane="in_0"/>
        <vehicle id="a.54" speed="12.664779" pos="227.812413" lane="in_0"/>
        <vehicle id="a.55" speed="14.711501" pos="187.010383" lane="in_0"/>
        <vehicle id="a.56" speed="13.218585" pos="135.535429" lane="in_0"/>
        <vehicle id="a.57" speed="13.237782" pos="95.181064" lane="in_0"/>
        <vehicle id="a.58" speed="10.131063" pos="41.162144" lane="in_0"/>
        <vehicle id="b.12" speed="15.134353" pos="134.166325" lane="out_0"/>
        <vehicle id="b.13" speed="15.222624" pos="81.040937" lane="out_0"/>
        <vehicle id="b.14" speed="11.490444" pos="42.938824" lane="out_0"/>
    </timestep>
    <timestep time="187.000">
        <vehicle id="a.44" speed="11.951193" pos="215.804186" lane="out_0"/>
        <vehicle id="a.45" speed="12.139170" pos="194.963403" lane="out_0"/>
        <vehicle id="a.46" speed="11.687089" pos="173.144466" lane="out_0"/>
        <vehicle id="a.47" speed="10.928542" pos="34.006543" lane="out_0"/>
        <vehicle id="a.48" speed="7.457628" pos="11.962544" lane="out_0"/>
        <vehicle id="a.49" speed="5.597910" pos="8.097587" lane=":J_0_0"/>
        <vehicle id="a.50" speed="5.589912" pos="294.284248" lane="in_0"/>
        <vehicle id="a.51" speed="3.527108" pos="279.948358" lane="in_0"/>
        <vehicle id="a.52" speed="3.493297" pos="267.622000" lane="in_0"/>
        <vehicle id="a.53" speed="5.107596" pos="255.028956" lane="in_0"/>
        <vehicle id="a.54" speed="9.049801" pos="236.862214" lane="in_0"/>
        <vehicle id="a.55" speed="14.770923" pos="201.781306" lane="in_0"/>
        <vehicle id="a.56" speed="13.786399" pos="149.321827" lane="in_0"/>
        <vehicle id="a.57" speed="12.529078" pos="107.710143" lane="in_0"/>
        <vehicle id="a.58" speed="11.435572" pos="52.597716" lane="in_0"/>
        <vehicle id="a.59" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.12" speed="12.775265" pos="146.941590" lane="out_0"/>
        <vehicle id="b.13" speed="15.546429" pos="96.587366" lane="out_0"/>
        <vehicle id="b.14" speed="13.973149" pos="56.911973" lane="out_0"/>
    </timestep>
    <timestep time="188.000">
        <vehicle id="a.45" speed="11.688552" pos="206.651955" lane="out_0"/>
        <vehicle id="a.46" speed="12.525176" pos="185.669642" lane="out_0"/>
        <vehicle id="a.47" speed="12.517310" pos="46.523853" lane="out_0"/>
        <vehicle id="a.48" speed="8.939473" pos="20.902017" lane="out_0"/>
        <vehicle id="a.49" speed="6.603576" pos="2.201162" lane="out_0"/>
        <vehicle id="a.50" speed="5.141549" pos="299.425797" lane="in_0"/>
        <vehicle id="a.51" speed="5.991094" pos="285.939452" lane="in_0"/>
        <vehicle id="a.52" speed="4.257260" pos="271.879260" lane="in_0"/>
        <vehicle id="a.53" speed="4.226839" pos="259.255795" lane="in_0"/>
        <vehicle id="a.54" speed="7.764999" pos="244.627214" lane="in_0"/>
        <vehicle id="a.55" speed="14.550674" pos="216.331980" lane="in_0"/>
        <vehicle id="a.56" speed="13.476216" pos="162.798044" lane="in_0"/>
        <vehicle id="a.57" speed="12.402336" pos="120.112479" lane="in_0"/>
        <vehicle id="a.58" speed="12.650470" pos="65.248186" lane="in_0"/>
        <vehicle id="a.59" speed="2.184569" pos="7.284569" lane="in_0"/>
        <vehicle id="b.12" speed="12.700362" pos="159.641952" lane="out_0"/>
        <vehicle id="b.13" speed="16.053313" pos="112.640679" lane="out_0"/>
        <vehicle id="b.14" speed="14.336702" pos="71.248675" lane="out_0"/>
    </timestep>
    <timestep time="189.000">
        <vehicle id="a.45" speed="13.118045" pos="219.770001" lane="out_0"/>
        <vehicle id="a.46" speed="11.338774" pos="197.008416" lane="out_0"/>
        <vehicle id="a.47" speed="12.985759" pos="59.509612" lane="out_0"/>
        <vehicle id="a.48" speed="10.508097" pos="31.410114" lane="out_0"/>
        <vehicle id="a.49" speed="9.076915" pos="11.278077" lane="out_0"/>
        <vehicle id="a.50" speed="5.941196" pos="5.366993" lane=":J_0_0"/>
        <vehicle id="a.51" speed="5.449663" pos="291.389115" lane="in_0"/>
        <vehicle id="a.52" speed="5.512316" pos="277.391576" lane="in_0"/>
        <vehicle id="a.53" speed="3.929675" pos="263.185470" lane="in_0"/>
        <vehicle id="a.54" speed="5.283772" pos="249.910985" lane="in_0"/>
        <vehicle id="a.55" speed="12.218142" pos="228.550123" lane="in_0"/>
        <vehicle id="a.56" speed="14.049334" pos="176.847378" lane="in_0"/>
        <vehicle id="a.57" speed="13.069908" pos="133.182386" lane="in_0"/>
        <vehicle id="a.58" speed="12.854773" pos="78.102959" lane="in_0"/>
        <vehicle id="a.59" speed="3.914177" pos="11.198747" lane="in_0"/>
        <vehicle id="b.12" speed="13.872126" pos="173.514078" lane="out_0"/>
        <vehicle id="b.13" speed="15.523973" pos="128.164652" lane="out_0"/>
        <vehicle id="b.14" speed="14.632847" pos="85.881522" lane="out_0"/>
    </timestep>
    <timestep time="190.000">
        <vehicle id="a.46" speed="13.251158" pos="210.259574" lane="out_0"/>
        <vehicle id="a.47" speed="12.319491" pos="71.829103" lane="out_0"/>
        <vehicle id="a.48" speed="11.276798" pos="42.686912" lane="out_0"/>
        <vehicle id="a.49" speed="10.382153" pos="21.660230" lane="out_0"/>
        <vehicle id="a.50" speed="7.988493" pos="0.855486" lane="out_0"/>
        <vehicle id="a.51" speed="5.815786" pos="297.204901" lane="in_0"/>
        <vehicle id="a.52" speed="5.939652" pos="283.331228" lane="in_0"/>
        <vehicle id="a.53" speed="5.494302" pos="268.679772" lane="in_0"/>
        <vehicle id="a.54" speed="5.078772" pos="254.989758" lane="in_0"/>
        <vehicle id="a.55" speed="8.635810" pos="237.185933" lane="in_0"/>
        <vehicle id="a.56" speed="13.774326" pos="190.621703" lane="in_0"/>
        <vehicle id="a.57" speed="12.495402" pos="145.677788" lane="in_0"/>
        <vehicle id="a.58" speed="12.652722" pos="90.755681" lane="in_0"/>
        <vehicle id="a.59" speed="5.239952" pos="16.438699" lane="in_0"/>
        <vehicle id="a.60" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.12" speed="12.005368" pos="185.519446" lane="out_0"/>
        <vehicle id="b.13" speed="14.779981" pos="142.944633" lane="out_0"/>
        <vehicle id="b.14" speed="14.132144" pos="100.013666" lane="out_0"/>
    </timestep>
    <timestep time="191.000">
        <vehicle id="a.47" speed="12.452719" pos="84.281822" lane="out_0"/>
        <vehicle id="a.48" speed="11.506200" pos="54.193113" lane="out_0"/>
        <vehicle id="a.49" speed="11.067623" pos="32.727853" lane="out_0"/>
        <vehicle id="a.50" speed="9.451677" pos="10.307163" lane="out_0"/>
        <vehicle id="a.51" speed="7.593698" pos="4.798599" lane=":J_0_0"/>
        <vehicle id="a.52" speed="5.235050" pos="288.566278" lane="in_0"/>
        <vehicle id="a.53" speed="6.440747" pos="275.120519" lane="in_0"/>
        <vehicle id="a.54" speed="4.799961" pos="259.789718" lane="in_0"/>
        <vehicle id="a.55" speed="7.562775" pos="244.748708" lane="in_0"/>
        <vehicle id="a.56" speed="14.146340" pos="204.768044" lane="in_0"/>
        <vehicle id="a.57" speed="13.085873" pos="158.763662" lane="in_0"/>
        <vehicle id="a.58" speed="13.203166" pos="103.958848" lane="in_0"/>
        <vehicle id="a.59" speed="7.136527" pos="23.575226" lane="in_0"/>
        <vehicle id="a.60" speed="1.839989" pos="6.939989" lane="in_0"/>
        <vehicle id="b.12" speed="14.049186" pos="199.568632" lane="out_0"/>
        <vehicle id="b.13" speed="15.513230" pos="158.457862" lane="out_0"/>
        <vehicle id="b.14" speed="15.097650" pos="115.111316" lane="out_0"/>
    </timestep>
    <timestep time="192.000">
        <vehicle id="a.47" speed="12.622252" pos="96.904075" lane="out_0"/>
        <vehicle id="a.48" speed="11.283723" pos="65.476836" lane="out_0"/>
        <vehicle id="a.49" speed="11.541780" pos="44.269633" lane="out_0"/>
        <vehicle id="a.50" speed="11.117057" pos="21.424220" lane="out_0"/>
        <vehicle id="a.51" speed="8.103112" pos="0.401710" lane="out_0"/>
        <vehicle id="a.52" speed="7.331285" pos="295.897563" lane="in_0"/>
        <vehicle id="a.53" speed="5.400595" pos="280.521114" lane="in_0"/>
        <vehicle id="a.54" speed="6.411861" pos="266.201579" lane="in_0"/>
        <vehicle id="a.55" speed="5.119556" pos="249.868264" lane="in_0"/>
        <vehicle id="a.56" speed="13.405950" pos="218.173994" lane="in_0"/>
        <vehicle id="a.57" speed="12.898454" pos="171.662116" lane="in_0"/>
        <vehicle id="a.58" speed="13.328276" pos="117.287124" lane="in_0"/>
        <vehicle id="a.59" speed="8.491038" pos="32.066264" lane="in_0"/>
        <vehicle id="a.60" speed="4.361498" pos="11.301487" lane="in_0"/>
        <vehicle id="b.12" speed="14.676082" pos="214.244714" lane="out_0"/>
        <vehicle id="b.13" speed="14.943419" pos="173.401281" lane="out_0"/>
        <vehicle id="b.14" speed="14.039794" pos="129.151110" lane="out_0"/>
    </timestep>
    <timestep time="193.000">
        <vehicle id="a.47" speed="11.812409" pos="108.716484" lane="out_0"/>
        <vehicle id="a.48" speed="11.680372" pos="77.157208" lane="out_0"/>
        <vehicle id="a.49" speed="11.419319" pos="55.688951" lane="out_0"/>
        <vehicle id="a.50" speed="11.570517" pos="32.994737" lane="out_0"/>
        <vehicle id="a.51" speed="9.540065" pos="9.941775" lane="out_0"/>
        <vehicle id="a.52" speed="6.307901" pos="2.205464" lane=":J_0_0"/>
        <vehicle id="a.53" speed="6.558422" pos="287.079536" lane="in_0"/>
        <vehicle id="a.54" speed="5.099300" pos="271.300879" lane="in_0"/>
        <vehicle id="a.55" speed="6.355898" pos="256.224161" lane="in_0"/>
        <vehicle id="a.56" speed="12.636106" pos="230.810099" lane="in_0"/>
        <vehicle id="a.57" speed="12.698961" pos="184.361077" lane="in_0"/>
        <vehicle id="a.58" speed="13.458589" pos="130.745713" lane="in_0"/>
        <vehicle id="a.59" speed="10.891119" pos="42.957383" lane="in_0"/>
        <vehicle id="a.60" speed="6.954179" pos="18.255666" lane="in_0"/>
        <vehicle id="a.61" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.13" speed="14.880874" pos="188.282155" lane="out_0"/>
        <vehicle id="b.14" speed="15.027123" pos="144.178234" lane="out_0"/>
    </timestep>
    <timestep time="194.000">
        <vehicle id="a.47" speed="12.092759" pos="120.809243" lane="out_0"/>
        <vehicle id="a.48" speed="11.335921" pos="88.493128" lane="out_0"/>
        <vehicle id="a.49" speed="10.939808" pos="66.628759" lane="out_0"/>
        <vehicle id="a.50" speed="12.393953" pos="45.388691" lane="out_0"/>
        <vehicle id="a.51" speed="11.545510" pos="21.487286" lane="out_0"/>
        <vehicle id="a.52" speed="7.288876" pos="9.494340" lane=":J_0_0"/>
        <vehicle id="a.53" speed="5.960316" pos="293.039852" lane="in_0"/>
        <vehicle id="a.54" speed="6.419932" pos="277.720811" lane="in_0"/>
        <vehicle id="a.55" speed="5.177984" pos="261.402145" lane="in_0"/>
        <vehicle id="a.56" speed="10.930329" pos="241.740429" lane="in_0"/>
        <vehicle id="a.57" speed="12.981551" pos="197.342628" lane="in_0"/>
        <vehicle id="a.58" speed="13.161582" pos="143.907295" lane="in_0"/>
        <vehicle id="a.59" speed="13.363804" pos="56.321187" lane="in_0"/>
        <vehicle id="a.60" speed="9.262915" pos="27.518581" lane="in_0"/>
        <vehicle id="a.61" speed="2.156512" pos="7.256512" lane="in_0"/>
        <vehicle id="b.13" speed="15.788506" pos="204.070661" lane="out_0"/>
        <vehicle id="b.14" speed="14.846622" pos="159.024856" lane="out_0"/>
    </timestep>
    <timestep time="195.000">
        <vehicle id="a.47" speed="12.201822" pos="133.011065" lane="out_0"/>
        <vehicle id="a.48" speed="11.216523" pos="99.709651" lane="out_0"/>
        <vehicle id="a.49" speed="11.400429" pos="78.029188" lane="out_0"/>
        <vehicle id="a.50" speed="11.243737" pos="56.632428" lane="out_0"/>
        <vehicle id="a.51" speed="12.378314" pos="33.865600" lane="out_0"/>
        <vehicle id="a.52" speed="6.848477" pos="3.842817" lane="out_0"/>
        <vehicle id="a.53" speed="7.604599" pos="0.644451" lane=":J_0_0"/>
        <vehicle id="a.54" speed="6.628874" pos="284.349685" lane="in_0"/>
        <vehicle id="a.55" speed="6.441478" pos="267.843623" lane="in_0"/>
        <vehicle id="a.56" speed="7.619401" pos="249.359830" lane="in_0"/>
        <vehicle id="a.57" speed="12.504027" pos="209.846655" lane="in_0"/>
        <vehicle id="a.58" speed="13.082622" pos="156.989917" lane="in_0"/>
        <vehicle id="a.59" speed="15.065897" pos="71.387085" lane="in_0"/>
        <vehicle id="a.60" speed="11.326314" pos="38.844895" lane="in_0"/>
        <vehicle id="a.61" speed="4.127673" pos="11.384186" lane="in_0"/>
        <vehicle id="b.13" speed="15.803090" pos="219.873751" lane="out_0"/>
        <vehicle id="b.14" speed="13.951023" pos="172.975879" lane="out_0"/>
    </timestep>
    <timestep time="196.000">
        <vehicle id="a.47" speed="12.638537" pos="145.649602" lane="out_0"/>
        <vehicle id="a.48" speed="11.671201" pos="111.380852" lane="out_0"/>
        <vehicle id="a.49" speed="11.242550" pos="89.271737" lane="out_0"/>
        <vehicle id="a.50" speed="11.297095" pos="67.929523" lane="out_0"/>
        <vehicle id="a.51" speed="12.405522" pos="46.271122" lane="out_0"/>
        <vehicle id="a.52" speed="8.633320" pos="12.476137" lane="out_0"/>
        <vehicle id="a.53" speed="6.784911" pos="7.429362" lane=":J_0_0"/>
        <vehicle id="a.54" speed="7.854236" pos="292.203921" lane="in_0"/>
        <vehicle id="a.55" speed="6.850088" pos="274.693711" lane="in_0"/>
        <vehicle id="a.56" speed="7.442347" pos="256.802177" lane="in_0"/>
        <vehicle id="a.57" speed="12.706844" pos="222.553499" lane="in_0"/>
        <vehicle id="a.58" speed="12.480627" pos="169.470544" lane="in_0"/>
        <vehicle id="a.59" speed="15.830249" pos="87.217334" lane="in_0"/>
        <vehicle id="a.60" speed="13.508525" pos="52.353420" lane="in_0"/>
        <vehicle id="a.61" speed="5.816708" pos="17.200894" lane="in_0"/>
        <vehicle id="a.62" speed="0.000000" pos="5.100000" lane="in_0"/>
        <vehicle id="b.14" speed="14.465654" pos="187.441533" lane="out_0"/>
    </timestep>
    <timestep time="197.000">
        <vehicle id="a.47" speed="13.025642" pos="158.675244" lane="out_0"/>
        <vehicle id="a.48" speed="11.216086" pos="122.596938" lane="out_0"/>
        <vehicle id="a.49" speed="11.460068" pos="100.731806" lane="out_0"/>
        <vehicle id="a.50" speed="11.412323" pos="79.341846" lane="out_0"/>
        <vehicle id="a.51" speed="11.984221" pos="58.255343" lane="out_0"/>
        <vehicle id="a.52" speed="10.169187" pos="22.645324" lane="out_0"/>
        <vehicle id="a.53" speed="8.134089" pos="3.063451" lane="out_0"/>
        <vehicle id="a.54" speed="6.997574" pos="299.201495" lane="in_0"/>
        <vehicle id="a.55" speed="8.782153" pos="283.475864" lane="in_0"/>
        <vehicle id="a.56" speed="8.471641" pos="265.273819" lane="in_0"/>
        <vehicle id="a.57" speed="13.016544" pos="235.570043" lane="in_0"/>
        <vehicle id="a.58" speed="13.258632" pos="182.729177" lane="in_0"/>
        <vehicle id="a.59" speed="15.728697" pos="102.946032" lane="in_0"/>
        <vehicle id="a.60" speed="13.130606" pos="65.484026" lane="in_0"/>
        <vehicle id="a.61" speed="8.167749" pos="25.368643" lane="in_0"/>
        <vehicle id="a.62" speed="1.599407" pos="6.699407" lane="in_0"/>
        <vehicle id="b.14" speed="13.953010" pos="201.394543" lane="out_0"/>
    </timestep>
    <timestep time="198.000">
        <vehicle id="a.47" speed="11.774873" pos="170.450116" lane="out_0"/>
        <vehicle id="a.48" speed="11.946358" pos="134.543296" lane="out_0"/>
        <vehicle id="a.49" speed="10.872524" pos="111.604330" lane="out_0"/>
        <vehicle id="a.50" speed="12.045467" pos="91.387313" lane="out_0"/>
        <vehicle id="a.51" speed="11.683554" pos="69.938897" lane="out_0"/>
        <vehicle id="a.52" speed="11.598637" pos="34.243962" lane="out_0"/>
        <vehicle id="a.53" speed="10.201470" pos="13.264921" lane="out_0"/>
        <vehicle id="a.54" speed="7.324385" pos="6.525879" lane=":J_0_0"/>
        <vehicle id="a.55" speed="7.027767" pos="290.503631" lane="in_0"/>
        <vehicle id="a.56" speed="9.094998" pos="274.368817" lane="in_0"/>
        <vehicle id="a.57" speed="12.212248" pos="247.782291" lane="in_0"/>
        <vehicle id="a.58" speed="13.425739" pos="196.154916" lane="in_0"/>
        <vehicle id="a.59" speed="15.744439" pos="118.690471" lane="in_0"/>
        <vehicle id="a.60" speed="12.775269" pos="78.259295" lane="in_0"/>
        <vehicle id="a.61" speed="10.700503" pos="36.069146" lane="in_0"/>
        <vehicle id="a.62" speed="3.598884" pos="10.298291" lane="in_0"/>
        <vehicle id="b.14" speed="14.344564" pos="215.739107" lane="out_0"/>
    </timestep>
    <timestep time="199.000">
        <vehicle id="a.47" speed="12.062616" pos="182.512732" lane="out_0"/>
        <vehicle id="a.48" speed="11.284238" pos="145.827535" lane="out_0"/>
        <vehicle id="a.49" speed="11.615254" pos="123.219584" lane="out_0"/>
        <vehicle id="a.50" speed="10.326862" pos="101.714175" lane="out_0"/>
        <vehicle id="a.51" speed="11.437168" pos="81.376065" lane="out_0"/>
        <vehicle id="a.52" speed="12.145879" pos="46.389840" lane="out_0"/>
        <vehicle id="a.53" speed="11.250966" pos="24.515886" lane="out_0"/>
        <vehicle id="a.54" speed="8.242493" pos="2.268372" lane="out_0"/>
        <vehicle id="a.55" speed="7.706881" pos="298.210512" lane="in_0"/>
        <vehicle id="a.56" speed="7.771140" pos="282.139956" lane="in_0"/>
        <vehicle id="a.57" speed="11.546529" pos="259.328819" lane="in_0"/>
        <vehicle id="a.58" speed="13.206342" pos="209.361258" lane="in_0"/>
        <vehicle id="a.59" speed="16.820650" pos="135.511121" lane="in_0"/>
        <vehicle id="a.60" speed="12.887131" pos="91.146426" lane="in_0"/>
        <vehicle id="a.61" speed="10.710268" pos="46.779414" lane="in_0"/>
        <vehicle id="a.62" speed="5.945306" pos="16.243597" lane="in_0"/>
        <vehicle id="a.63" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="200.000">
        <vehicle id="a.47" speed="11.980617" pos="194.493349" lane="out_0"/>
        <vehicle id="a.48" speed="12.012645" pos="157.840179" lane="out_0"/>
        <vehicle id="a.49" speed="10.872874" pos="134.092458" lane="out_0"/>
        <vehicle id="a.50" speed="11.564602" pos="113.278777" lane="out_0"/>
        <vehicle id="a.51" speed="10.391998" pos="91.768063" lane="out_0"/>
        <vehicle id="a.52" speed="13.001593" pos="59.391433" lane="out_0"/>
        <vehicle id="a.53" speed="12.760086" pos="37.275973" lane="out_0"/>
        <vehicle id="a.54" speed="9.979195" pos="12.247567" lane="out_0"/>
        <vehicle id="a.55" speed="8.609511" pos="6.820023" lane=":J_0_0"/>
        <vehicle id="a.56" speed="8.073928" pos="290.213885" lane="in_0"/>
        <vehicle id="a.57" speed="9.477035" pos="268.805855" lane="in_0"/>
        <vehicle id="a.58" speed="13.401053" pos="222.762311" lane="in_0"/>
        <vehicle id="a.59" speed="16.491425" pos="152.002547" lane="in_0"/>
        <vehicle id="a.60" speed="13.170197" pos="104.316624" lane="in_0"/>
        <vehicle id="a.61" speed="10.939136" pos="57.718550" lane="in_0"/>
        <vehicle id="a.62" speed="7.257884" pos="23.501481" lane="in_0"/>
        <vehicle id="a.63" speed="2.584669" pos="7.684669" lane="in_0"/>
    </timestep>
    <timestep time="201.000">
        <vehicle id="a.47" speed="12.472161" pos="206.965511" lane="out_0"/>
        <vehicle id="a.48" speed="11.012525" pos="168.852704" lane="out_0"/>
        <vehicle id="a.49" speed="11.011521" pos="145.103979" lane="out_0"/>
        <vehicle id="a.50" speed="11.189377" pos="124.468154" lane="out_0"/>
        <vehicle id="a.51" speed="11.827465" pos="103.595528" lane="out_0"/>
        <vehicle id="a.52" speed="12.264833" pos="71.656265" lane="out_0"/>
        <vehicle id="a.53" speed="12.824176" pos="50.100149" lane="out_0"/>
        <vehicle id="a.54" speed="11.468958" pos="23.716525" lane="out_0"/>
        <vehicle id="a.55" speed="7.407540" pos="1.727563" lane="out_0"/>
        <vehicle id="a.56" speed="8.677264" pos="298.891149" lane="in_0"/>
        <vehicle id="a.57" speed="9.242466" pos="278.048321" lane="in_0"/>
        <vehicle id="a.58" speed="13.469367" pos="236.231679" lane="in_0"/>
        <vehicle id="a.59" speed="16.160204" pos="168.162751" lane="in_0"/>
        <vehicle id="a.60" speed="13.664364" pos="117.980987" lane="in_0"/>
        <vehicle id="a.61" speed="11.720716" pos="69.439267" lane="in_0"/>
        <vehicle id="a.62" speed="9.679770" pos="33.181251" lane="in_0"/>
        <vehicle id="a.63" speed="4.220644" pos="11.905313" lane="in_0"/>
    </timestep>
    <timestep time="202.000">
        <vehicle id="a.47" speed="12.865031" pos="219.830542" lane="out_0"/>
        <vehicle id="a.48" speed="11.220687" pos="180.073391" lane="out_0"/>
        <vehicle id="a.49" speed="12.083346" pos="157.187325" lane="out_0"/>
        <vehicle id="a.50" speed="11.480182" pos="135.948336" lane="out_0"/>
        <vehicle id="a.51" speed="11.604438" pos="115.199966" lane="out_0"/>
        <vehicle id="a.52" speed="13.042871" pos="84.699136" lane="out_0"/>
        <vehicle id="a.53" speed="12.134732" pos="62.234880" lane="out_0"/>
        <vehicle id="a.54" speed="13.474427" pos="37.190952" lane="out_0"/>
        <vehicle id="a.55" speed="9.016747" pos="10.744309" lane="out_0"/>
        <vehicle id="a.56" speed="6.508810" pos="5.399959" lane=":J_0_0"/>
        <vehicle id="a.57" speed="10.036134" pos="288.084455" lane="in_0"/>
        <vehicle id="a.58" speed="12.617598" pos="248.849277" lane="in_0"/>
        <vehicle id="a.59" speed="15.927201" pos="184.089952" lane="in_0"/>
        <vehicle id="a.60" speed="12.944766" pos="130.925753" lane="in_0"/>
        <vehicle id="a.61" speed="11.664666" pos="81.103933" lane="in_0"/>
        <vehicle id="a.62" speed="10.067843" pos="43.249094" lane="in_0"/>
        <vehicle id="a.63" speed="5.675984" pos="17.581297" lane="in_0"/>
        <vehicle id="a.64" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="203.000">
        <vehicle id="a.48" speed="11.455184" pos="191.528576" lane="out_0"/>
        <vehicle id="a.49" speed="11.727743" pos="168.915068" lane="out_0"/>
        <vehicle id="a.50" speed="11.356275" pos="147.304611" lane="out_0"/>
        <vehicle id="a.51" speed="11.835817" pos="127.035783" lane="out_0"/>
        <vehicle id="a.52" speed="12.956382" pos="97.655518" lane="out_0"/>
        <vehicle id="a.53" speed="12.433435" pos="74.668316" lane="out_0"/>
        <vehicle id="a.54" speed="13.081745" pos="50.272698" lane="out_0"/>
        <vehicle id="a.55" speed="11.115765" pos="21.860075" lane="out_0"/>
        <vehicle id="a.56" speed="7.064230" pos="12.464189" lane=":J_0_0"/>
        <vehicle id="a.57" speed="6.906120" pos="294.990575" lane="in_0"/>
        <vehicle id="a.58" speed="12.747273" pos="261.596550" lane="in_0"/>
        <vehicle id="a.59" speed="15.959716" pos="200.049669" lane="in_0"/>
        <vehicle id="a.60" speed="13.676085" pos="144.601838" lane="in_0"/>
        <vehicle id="a.61" speed="10.654147" pos="91.758080" lane="in_0"/>
        <vehicle id="a.62" speed="9.362422" pos="52.611516" lane="in_0"/>
        <vehicle id="a.63" speed="8.063722" pos="25.645019" lane="in_0"/>
        <vehicle id="a.64" speed="1.356844" pos="6.456844" lane="in_0"/>
    </timestep>
    <timestep time="204.000">
        <vehicle id="a.48" speed="12.011701" pos="203.540276" lane="out_0"/>
        <vehicle id="a.49" speed="11.992120" pos="180.907188" lane="out_0"/>
        <vehicle id="a.50" speed="11.344675" pos="158.649286" lane="out_0"/>
        <vehicle id="a.51" speed="11.484566" pos="138.520349" lane="out_0"/>
        <vehicle id="a.52" speed="12.604337" pos="110.259856" lane="out_0"/>
        <vehicle id="a.53" speed="12.505801" pos="87.174117" lane="out_0"/>
        <vehicle id="a.54" speed="13.636078" pos="63.908775" lane="out_0"/>
        <vehicle id="a.55" speed="13.073637" pos="34.933712" lane="out_0"/>
        <vehicle id="a.56" speed="7.151527" pos="7.115716" lane="out_0"/>
        <vehicle id="a.57" speed="6.873953" pos="1.864528" lane=":J_0_0"/>
        <vehicle id="a.58" speed="12.613249" pos="274.209799" lane="in_0"/>
        <vehicle id="a.59" speed="15.865804" pos="215.915473" lane="in_0"/>
        <vehicle id="a.60" speed="13.479209" pos="158.081047" lane="in_0"/>
        <vehicle id="a.61" speed="11.524437" pos="103.282516" lane="in_0"/>
        <vehicle id="a.62" speed="10.286011" pos="62.897527" lane="in_0"/>
        <vehicle id="a.63" speed="10.549755" pos="36.194774" lane="in_0"/>
        <vehicle id="a.64" speed="2.729905" pos="9.186749" lane="in_0"/>
    </timestep>
    <timestep time="205.000">
        <vehicle id="a.48" speed="11.142535" pos="214.682811" lane="out_0"/>
        <vehicle id="a.49" speed="11.583152" pos="192.490340" lane="out_0"/>
        <vehicle id="a.50" speed="12.002769" pos="170.652055" lane="out_0"/>
        <vehicle id="a.51" speed="11.224229" pos="149.744578" lane="out_0"/>
        <vehicle id="a.52" speed="12.269324" pos="122.529179" lane="out_0"/>
        <vehicle id="a.53" speed="12.773733" pos="99.947849" lane="out_0"/>
        <vehicle id="a.54" speed="13.082547" pos="76.991322" lane="out_0"/>
        <vehicle id="a.55" speed="14.144926" pos="49.078638" lane="out_0"/>
        <vehicle id="a.56" speed="8.622130" pos="15.737846" lane="out_0"/>
        <vehicle id="a.57" speed="7.273720" pos="9.138248" lane=":J_0_0"/>
        <vehicle id="a.58" speed="11.434644" pos="285.644442" lane="in_0"/>
        <vehicle id="a.59" speed="16.709202" pos="232.624675" lane="in_0"/>
        <vehicle id="a.60" speed="12.961840" pos="171.042887" lane="in_0"/>
        <vehicle id="a.61" speed="11.802200" pos="115.084716" lane="in_0"/>
        <vehicle id="a.62" speed="10.002094" pos="72.899621" lane="in_0"/>
        <vehicle id="a.63" speed="13.088650" pos="49.283424" lane="in_0"/>
        <vehicle id="a.64" speed="4.205213" pos="13.391962" lane="in_0"/>
        <vehicle id="a.65" speed="0.000000" pos="5.100000" lane="in_0"/>
    </timestep>
    <timestep time="206.000">
        <vehicle id="a.49" speed="11.260796" pos="203.751136" lane="out_0"/>
        <vehicle id="a.50" speed="12.291299" pos="182.943355" lane="out_0"/>
        <vehicle id="a.51" speed="11.750157" pos="161.494735" lane="out_0"/>
        <vehicle id="a.52" speed="11.957322" pos="134.486502" lane="out_0"/>
        <vehicle id="a.53" speed="12.072541" pos="112.020391" lane="out_0"/>
        <vehicle id="a.54" speed="12.640168" pos="89.631491" lane="out_0"/>
        <vehicle id="a.55" speed="13.750077" pos="62.828715" lane="out_0"/>
        <vehicle id="a.56" speed="10.528083" pos="26.265928" lane="out_0"/>
        <vehicle id="a.57" speed="6.637051" pos="3.275299" lane="out_0"/>
        <vehicle id="a.58" speed="10.061298" pos="295.705740" lane="in_0"/>
        <vehicle id="a.59" speed="15.807871" pos="248.432546" lane="in_0"/>
        <vehicle id="a.60" speed="13.934685" pos="184.977572" lane="in_0"/>
        <vehicle id="a.61" speed="11.196725" pos="126.281441" lane="in_0"/>
        <vehicle id="a.62" speed="10.397630" pos="83.297251" lane="in_0"/>
        <vehicle id="a.63" speed="12.028007" pos="61.311432" lane="in_0"/>
        <vehicle id="a.64" speed="6.368266" pos="19.760228" lane="in_0"/>
        <vehicle id="a.65" speed="0.490093" pos="5.590093" lane="in_0"/>
    </timestep>
    <timestep time="207.000">
        <vehicle id="a.49" speed="11.209362" pos="214.960499" lane="out_0"/>
        <vehicle id="a.50" speed="11.290411" pos="194.233766" lane="out_0"/>
        <vehicle id="a.51" speed="12.203200" pos="173.697935" lane="out_0"/>
        <vehicle id="a.52" speed="13.031191" pos="147.517693" lane="out_0"/>
        <vehicle id="a.53" speed="12.836933" pos="124.857324" lane="out_0"/>
        <vehicle id="a.54" speed="11.796166" pos="101.427657" lane="out_0"/>
        <vehicle id="a.55" speed="14.411120" pos="77.239835" lane="out_0"/>
        <vehicle id="a.56" speed="12.524337" pos="38.790265" lane="out_0"/>
        <vehicle id="a.57" speed="8.858139" pos="12.133438" lane="out_0"/>
        <vehicle id="a.58" speed="7.523138" pos="3.228878" lane=":J_0_0"/>
        <vehicle id="a.59" speed="16.108384" pos="264.540930" lane="in_0"/>
        <vehicle id="a.60" speed="13.544502" pos="198.522074" lane="in_0"/>
        <vehicle id="a.61" speed="11.651546" pos="137.932987" lane="in_0"/>
        <vehicle id="a.62" speed="10.586828" pos="93.884079" lane="in_0"/>
        <vehicle id="a.63" speed="10.669132" pos="71.980564" lane="in_0"/>
        <vehicle id="a.64" speed="8.713666" pos="28.473894" lane="in_0"/>
        <vehicle id="a.65" speed="2.731509" pos="8.321602" lane="in_0"/>
    </timestep>
    <timestep time="208.000">
        <vehicle id="a.50" speed="10.726883" pos="204.960648" lane="out_0"/>
        <vehicle id="a.51" speed="11.852454" pos="185.550389" lane="out_0"/>
        <vehicle id="a.52" speed="12.060465" pos="159.578158" lane="out_0"/>
        <vehicle id="a.53" speed="12.981524" pos="137.838848" lane="out_0"/>
        <vehicle id="a.54" speed="13.734232" pos="115.161889" lane="out_0"/>
        <vehicle id="a.55" speed="12.761686" pos="90.001521" lane="out_0"/>
        <vehicle id="a.56" speed="13.521413" pos="52.311679" lane="out_0"/>
        <vehicle id="a.57" speed="10.291990" pos="22.425428" lane="out_0"/>
        <vehicle id="a.58" speed="7.331905" pos="10.560782" lane=":J_0_0"/>
        <vehicle id="a.59" speed="15.038877" pos="279.579807" lane="in_0"/>
        <vehicle id="a.60" speed="12.968050" pos="211.490124" lane="in_0"/>
        <vehicle id="a.61" speed="10.989686" pos="148.922673" lane="in_0"/>
        <vehicle id="a.62" speed="10.066570" pos="103.950649" lane="in_0"/>
        <vehicle id="a.63" speed="11.708578" pos="83.689142" lane="in_0"/>
        <vehicle id="a.64" speed="10.489570" pos="38.963464" lane="in_0"/>
        <vehicle id="a.65" speed="5.105917" pos="13.427519" lane="in_0"/>
    </timestep>
    <timestep time="209.000">
        <vehicle id="a.50" speed="12.923569" pos="217.884217" lane="out_0"/>
        <vehicle id="a.51" speed="10.550026" pos="196.100415" lane="out_0"/>
        <vehicle id="a.52" speed="12.218871" pos="171.797029" lane="out_0"/>
        <vehicle id="a.53" speed="12.110363" pos="149.949210" lane="out_0"/>
        <vehicle id="a.54" speed="12.583662" pos="127.745551" lane="out_0"/>
        <vehicle id="a.55" speed="13.751718" pos="103.753238" lane="out_0"/>
        <vehicle id="a.56" speed="13.465140" pos="65.776818" lane="out_0"/>
        <vehicle id="a.57" speed="11.909076" pos="34.334505" lane="out_0"/>
        <vehicle id="a.58" speed="6.682324" pos="4.743107" lane="out_0"/>
        <vehicle id="a.59" speed="13.224032" pos="292.803839" lane="in_0"/>
        <vehicle id="a.60" speed="13.317815" pos="224.807939" lane="in_0"/>
        <vehicle id="a.61" speed="11.722113" pos="160.644786" lane="in_0"/>
        <vehicle id="a.62" speed="10.263904" pos="114.214553" lane="in_0"/>
        <vehicle id="a.63" speed="10.649980" pos="94.339121" lane="in_0"/>
        <vehicle id="a.64" speed="11.722384" pos="50.685848" lane="in_0"/>
        <vehicle id="a.65" speed="6.747011" pos="20.174530" lane="in_0"/>
    </timestep>
    <timestep time="210.000">
        <vehicle id="a.51" speed="12.461154" pos="208.561568" lane="out_0"/>
        <vehicle id="a.52" speed="11.982041" pos="183.779070" lane="out_0"/>
        <vehicle id="a.53" speed="12.007115" pos="161.956325" lane="out_0"/>
        <vehicle id="a.54" speed="12.882157" pos="140.627708" lane="out_0"/>
        <vehicle id="a.55" speed="13.407348" pos="117.160587" lane="out_0"/>
        <vehicle id="a.56" speed="13.725456" pos="79.502275" lane="out_0"/>
        <vehicle id="a.57" speed="12.979119" pos="47.313624" lane="out_0"/>
        <vehicle id="a.58" speed="8.436531" pos="13.179638" lane="out_0"/>
        <vehicle id="a.59" speed="8.724032" pos="1.527871" lane=":J_0_0"/>
        <vehicle id="a.60" speed="13.445900" pos="238.253839" lane="in_0"/>
        <vehicle id="a.61" speed="10.990462" pos="171.635248" lane="in_0"/>
        <vehicle id="a.62" speed="9.953029" pos="124.167582" lane="in_0"/>
        <vehicle id="a.63" speed="10.428144" pos="104.767265" lane="in_0"/>
        <vehicle id="a.64" speed="12.456696" pos="63.142544" lane="in_0"/>
        <vehicle id="a.65" speed="8.050951" pos="28.225481" lane="in_0"/>
    </timestep>
    <timestep time="211.000">
        <vehicle id="a.52" speed="12.112435" pos="195.891505" lane="out_0"/>
        <vehicle id="a.53" speed="11.787050" pos="173.743375" lane="out_0"/>
        <vehicle id="a.54" speed="11.796782" pos="152.424490" lane="out_0"/>
        <vehicle id="a.55" speed="13.173398" pos="130.333984" lane="out_0"/>
        <vehicle id="a.56" speed="14.102598" pos="93.604873" lane="out_0"/>
        <vehicle id="a.57" speed="13.171563" pos="60.485187" lane="out_0"/>
        <vehicle id="a.58" speed="10.937183" pos="24.116821" lane="out_0"/>
        <vehicle id="a.59" speed="8.578543" pos="10.106414" lane=":J_0_0"/>
        <vehicle id="a.60" speed="13.451972" pos="251.705811" lane="in_0"/>
        <vehicle id="a.61" speed="11.106589" pos="182.741836" lane="in_0"/>
        <vehicle id="a.62" speed="9.827501" pos="133.995084" lane="in_0"/>
        <vehicle id="a.63" speed="9.489119" pos="114.256385" lane="in_0"/>
        <vehicle id="a.64" speed="12.636658" pos="75.779202" lane="in_0"/>
        <vehicle id="a.65" speed="10.140961" pos="38.366442" lane="in_0"/>
    </timestep>
    <timestep time="212.000">
        <vehicle id="a.52" speed="12.555146" pos="208.446650" lane="out_0"/>
        <vehicle id="a.53" speed="12.426885" pos="186.170260" lane="out_0"/>
        <vehicle id="a.54" speed="12.398671" pos="164.823161" lane="out_0"/>
        <vehicle id="a.55" speed="12.325561" pos="142.659546" lane="out_0"/>
        <vehicle id="a.56" speed="13.995188" pos="107.600061" lane="out_0"/>
        <vehicle id="a.57" speed="13.208015" pos="73.693202" lane="out_0"/>
        <vehicle id="a.58" speed="13.348227" pos="37.465048" lane="out_0"/>
        <vehicle id="a.59" speed="9.005930" pos="6.612344" lane="out_0"/>
        <vehicle id="a.60" speed="13.462676" pos="265.168487" lane="in_0"/>
        <vehicle id="a.61" speed="10.940362" pos="193.682198" lane="in_0"/>
        <vehicle id="a.62" speed="9.770346" pos="143.765429" lane="in_0"/>
        <vehicle id="a.63" speed="10.030616" pos="124.287000" lane="in_0"/>
        <vehicle id="a.64" speed="11.772896" pos="87.552098" lane="in_0"/>
        <vehicle id="a.65" speed="12.507183" pos="50.873625" lane="in_0"/>
    </timestep>
    <timestep time="213.000">
        <vehicle id="a.53" speed="12.810439" pos="198.980699" lane="out_0"/>
        <vehicle id="a.54" speed="12.069355" pos="176.892516" lane="out_0"/>
        <vehicle id="a.55" speed="12.026095" pos="154.685640" lane="out_0"/>
        <vehicle id="a.56" speed="13.937010" pos="121.537071" lane="out_0"/>
        <vehicle id="a.57" speed="12.473100" pos="86.166302" lane="out_0"/>
        <vehicle id="a.58" speed="12.611077" pos="50.076125" lane="out_0"/>
        <vehicle id="a.59" speed="10.457795" pos="17.070140" lane="out_0"/>
        <vehicle id="a.60" speed="13.466327" pos="278.634814" lane="in_0"/>
        <vehicle id="a.61" speed="10.821348" pos="204.503547" lane="in_0"/>
        <vehicle id="a.62" speed="9.689926" pos="153.455355" lane="in_0"/>
        <vehicle id="a.63" speed="9.482396" pos="133.769396" lane="in_0"/>
        <vehicle id="a.64" speed="12.779957" pos="100.332055" lane="in_0"/>
        <vehicle id="a.65" speed="14.641686" pos="65.515311" lane="in_0"/>
        <vehicle id="b.15" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="214.000">
        <vehicle id="a.53" speed="13.713875" pos="212.694574" lane="out_0"/>
        <vehicle id="a.54" speed="12.584026" pos="189.476542" lane="out_0"/>
        <vehicle id="a.55" speed="12.451323" pos="167.136964" lane="out_0"/>
        <vehicle id="a.56" speed="13.881798" pos="135.418869" lane="out_0"/>
        <vehicle id="a.57" speed="13.112044" pos="99.278346" lane="out_0"/>
        <vehicle id="a.58" speed="12.784864" pos="62.860989" lane="out_0"/>
        <vehicle id="a.59" speed="12.630537" pos="29.700677" lane="out_0"/>
        <vehicle id="a.60" speed="12.225732" pos="290.860546" lane="in_0"/>
        <vehicle id="a.61" speed="10.645334" pos="215.148880" lane="in_0"/>
        <vehicle id="a.62" speed="10.210023" pos="163.665378" lane="in_0"/>
        <vehicle id="a.63" speed="10.321452" pos="144.090848" lane="in_0"/>
        <vehicle id="a.64" speed="12.294805" pos="112.626860" lane="in_0"/>
        <vehicle id="a.65" speed="14.341677" pos="79.856989" lane="in_0"/>
        <vehicle id="b.15" speed="1.490990" pos="6.590990" lane="out_0"/>
    </timestep>
    <timestep time="215.000">
        <vehicle id="a.54" speed="14.099436" pos="203.575978" lane="out_0"/>
        <vehicle id="a.55" speed="13.089384" pos="180.226348" lane="out_0"/>
        <vehicle id="a.56" speed="13.373942" pos="148.792812" lane="out_0"/>
        <vehicle id="a.57" speed="12.846066" pos="112.124411" lane="out_0"/>
        <vehicle id="a.58" speed="13.298789" pos="76.159778" lane="out_0"/>
        <vehicle id="a.59" speed="13.984571" pos="43.685247" lane="out_0"/>
        <vehicle id="a.60" speed="8.934096" pos="299.794642" lane="in_0"/>
        <vehicle id="a.61" speed="10.854231" pos="226.003112" lane="in_0"/>
        <vehicle id="a.62" speed="10.451148" pos="174.116526" lane="in_0"/>
        <vehicle id="a.63" speed="10.373358" pos="154.464207" lane="in_0"/>
        <vehicle id="a.64" speed="12.241352" pos="124.868212" lane="in_0"/>
        <vehicle id="a.65" speed="14.678498" pos="94.535486" lane="in_0"/>
        <vehicle id="b.15" speed="3.680195" pos="10.271185" lane="out_0"/>
    </timestep>
    <timestep time="216.000">
        <vehicle id="a.54" speed="14.260373" pos="217.836352" lane="out_0"/>
        <vehicle id="a.55" speed="14.061435" pos="194.287783" lane="out_0"/>
        <vehicle id="a.56" speed="14.036799" pos="162.829610" lane="out_0"/>
        <vehicle id="a.57" speed="13.041926" pos="125.166337" lane="out_0"/>
        <vehicle id="a.58" speed="12.558663" pos="88.718440" lane="out_0"/>
        <vehicle id="a.59" speed="15.298925" pos="58.984172" lane="out_0"/>
        <vehicle id="a.60" speed="7.237034" pos="7.031676" lane=":J_0_0"/>
        <vehicle id="a.61" speed="11.832299" pos="237.835411" lane="in_0"/>
        <vehicle id="a.62" speed="9.541305" pos="183.657831" lane="in_0"/>
        <vehicle id="a.63" speed="10.250421" pos="164.714627" lane="in_0"/>
        <vehicle id="a.64" speed="11.675153" pos="136.543365" lane="in_0"/>
        <vehicle id="a.65" speed="13.798235" pos="108.333722" lane="in_0"/>
        <vehicle id="b.15" speed="5.433066" pos="15.704251" lane="out_0"/>
    </timestep>
    <timestep time="217.000">
        <vehicle id="a.55" speed="14.354685" pos="208.642467" lane="out_0"/>
        <vehicle id="a.56" speed="13.138865" pos="175.968475" lane="out_0"/>
        <vehicle id="a.57" speed="12.615593" pos="137.781930" lane="out_0"/>
        <vehicle id="a.58" speed="12.352298" pos="101.070738" lane="out_0"/>
        <vehicle id="a.59" speed="14.841621" pos="73.825793" lane="out_0"/>
        <vehicle id="a.60" speed="7.122546" pos="1.654223" lane="out_0"/>
        <vehicle id="a.61" speed="10.944136" pos="248.779546" lane="in_0"/>
        <vehicle id="a.62" speed="9.540846" pos="193.198677" lane="in_0"/>
        <vehicle id="a.63" speed="9.734572" pos="174.449200" lane="in_0"/>
        <vehicle id="a.64" speed="11.788377" pos="148.331742" lane="in_0"/>
        <vehicle id="a.65" speed="13.855271" pos="122.188993" lane="in_0"/>
        <vehicle id="b.15" speed="7.642372" pos="23.346623" lane="out_0"/>
    </timestep>
    <timestep time="218.000">
        <vehicle id="a.56" speed="13.117285" pos="189.085760" lane="out_0"/>
        <vehicle id="a.57" speed="12.434058" pos="150.215988" lane="out_0"/>
        <vehicle id="a.58" speed="12.473457" pos="113.544195" lane="out_0"/>
        <vehicle id="a.59" speed="13.822037" pos="87.647830" lane="out_0"/>
        <vehicle id="a.60" speed="8.509979" pos="10.164202" lane="out_0"/>
        <vehicle id="a.61" speed="11.426249" pos="260.205795" lane="in_0"/>
        <vehicle id="a.62" speed="9.851972" pos="203.050648" lane="in_0"/>
        <vehicle id="a.63" speed="9.631378" pos="184.080578" lane="in_0"/>
        <vehicle id="a.64" speed="11.724757" pos="160.056499" lane="in_0"/>
        <vehicle id="a.65" speed="12.686164" pos="134.875157" lane="in_0"/>
        <vehicle id="b.15" speed="10.234265" pos="33.580887" lane="out_0"/>
    </timestep>
    <timestep time="219.000">
        <vehicle id="a.56" speed="13.777680" pos="202.863440" lane="out_0"/>
        <vehicle id="a.57" speed="13.098214" pos="163.314202" lane="out_0"/>
        <vehicle id="a.58" speed="13.434494" pos="126.978690" lane="out_0"/>
        <vehicle id="a.59" speed="13.881620" pos="101.529451" lane="out_0"/>
        <vehicle id="a.60" speed="10.762880" pos="20.927082" lane="out_0"/>
        <vehicle id="a.61" speed="11.255165" pos="271.460960" lane="in_0"/>
        <vehicle id="a.62" speed="9.943028" pos="212.993677" lane="in_0"/>
        <vehicle id="a.63" speed="9.515759" pos="193.596336" lane="in_0"/>
        <vehicle id="a.64" speed="11.382162" pos="171.438662" lane="in_0"/>
        <vehicle id="a.65" speed="13.260796" pos="148.135953" lane="in_0"/>
        <vehicle id="b.15" speed="11.847730" pos="45.428617" lane="out_0"/>
        <vehicle id="b.16" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="220.000">
        <vehicle id="a.56" speed="14.072356" pos="216.935797" lane="out_0"/>
        <vehicle id="a.57" speed="13.501035" pos="176.815237" lane="out_0"/>
        <vehicle id="a.58" speed="12.775233" pos="139.753923" lane="out_0"/>
        <vehicle id="a.59" speed="13.313573" pos="114.843024" lane="out_0"/>
        <vehicle id="a.60" speed="12.269748" pos="33.196830" lane="out_0"/>
        <vehicle id="a.61" speed="11.613771" pos="283.074731" lane="in_0"/>
        <vehicle id="a.62" speed="10.452897" pos="223.446574" lane="in_0"/>
        <vehicle id="a.63" speed="9.727908" pos="203.324244" lane="in_0"/>
        <vehicle id="a.64" speed="10.690309" pos="182.128971" lane="in_0"/>
        <vehicle id="a.65" speed="11.979521" pos="160.115474" lane="in_0"/>
        <vehicle id="b.15" speed="13.164200" pos="58.592817" lane="out_0"/>
        <vehicle id="b.16" speed="1.409778" pos="6.509778" lane="out_0"/>
    </timestep>
    <timestep time="221.000">
        <vehicle id="a.57" speed="12.411262" pos="189.226499" lane="out_0"/>
        <vehicle id="a.58" speed="12.396709" pos="152.150632" lane="out_0"/>
        <vehicle id="a.59" speed="13.989004" pos="128.832028" lane="out_0"/>
        <vehicle id="a.60" speed="12.741123" pos="45.937953" lane="out_0"/>
        <vehicle id="a.61" speed="11.283706" pos="294.358437" lane="in_0"/>
        <vehicle id="a.62" speed="10.348622" pos="233.795196" lane="in_0"/>
        <vehicle id="a.63" speed="10.708113" pos="214.032357" lane="in_0"/>
        <vehicle id="a.64" speed="10.518178" pos="192.647149" lane="in_0"/>
        <vehicle id="a.65" speed="11.479621" pos="171.595096" lane="in_0"/>
        <vehicle id="b.15" speed="13.862363" pos="72.455180" lane="out_0"/>
        <vehicle id="b.16" speed="3.634665" pos="10.144443" lane="out_0"/>
    </timestep>
    <timestep time="222.000">
        <vehicle id="a.57" speed="12.937277" pos="202.163776" lane="out_0"/>
        <vehicle id="a.58" speed="13.359972" pos="165.510605" lane="out_0"/>
        <vehicle id="a.59" speed="12.647329" pos="141.479357" lane="out_0"/>
        <vehicle id="a.60" speed="13.089677" pos="59.027630" lane="out_0"/>
        <vehicle id="a.61" speed="6.783706" pos="1.142143" lane=":J_0_0"/>
        <vehicle id="a.62" speed="9.426644" pos="243.221840" lane="in_0"/>
        <vehicle id="a.63" speed="10.732672" pos="224.765029" lane="in_0"/>
        <vehicle id="a.64" speed="11.351938" pos="203.999087" lane="in_0"/>
        <vehicle id="a.65" speed="10.728959" pos="182.324055" lane="in_0"/>
        <vehicle id="b.15" speed="13.793713" pos="86.248893" lane="out_0"/>
        <vehicle id="b.16" speed="5.932132" pos="16.076576" lane="out_0"/>
    </timestep>
    <timestep time="223.000">
        <vehicle id="a.57" speed="13.583510" pos="215.747286" lane="out_0"/>
        <vehicle id="a.58" speed="12.524957" pos="178.035562" lane="out_0"/>
        <vehicle id="a.59" speed="12.957844" pos="154.437201" lane="out_0"/>
        <vehicle id="a.60" speed="13.983396" pos="73.011026" lane="out_0"/>
        <vehicle id="a.61" speed="5.647963" pos="6.790106" lane=":J_0_0"/>
        <vehicle id="a.62" speed="9.540509" pos="252.762349" lane="in_0"/>
        <vehicle id="a.63" speed="9.835723" pos="234.600752" lane="in_0"/>
        <vehicle id="a.64" speed="11.046434" pos="215.045521" lane="in_0"/>
        <vehicle id="a.65" speed="11.464420" pos="193.788475" lane="in_0"/>
        <vehicle id="b.15" speed="12.841736" pos="99.090628" lane="out_0"/>
        <vehicle id="b.16" speed="7.641046" pos="23.717622" lane="out_0"/>
    </timestep>
    <timestep time="224.000">
        <vehicle id="a.58" speed="12.945362" pos="190.980924" lane="out_0"/>
        <vehicle id="a.59" speed="13.216559" pos="167.653761" lane="out_0"/>
        <vehicle id="a.60" speed="12.808317" pos="85.819342" lane="out_0"/>
        <vehicle id="a.61" speed="6.421897" pos="0.712003" lane="out_0"/>
        <vehicle id="a.62" speed="9.504892" pos="262.267241" lane="in_0"/>
        <vehicle id="a.63" speed="8.838721" pos="243.439472" lane="in_0"/>
        <vehicle id="a.64" speed="9.380951" pos="224.426472" lane="in_0"/>
        <vehicle id="a.65" speed="10.775976" pos="204.564450" lane="in_0"/>
        <vehicle id="b.15" speed="12.799629" pos="111.890257" lane="out_0"/>
        <vehicle id="b.16" speed="9.699923" pos="33.417545" lane="out_0"/>
    </timestep>
    <timestep time="225.000">
        <vehicle id="a.58" speed="13.124624" pos="204.105549" lane="out_0"/>
        <vehicle id="a.59" speed="13.491724" pos="181.145484" lane="out_0"/>
        <vehicle id="a.60" speed="13.032112" pos="98.851454" lane="out_0"/>
        <vehicle id="a.61" speed="7.937690" pos="8.649693" lane="out_0"/>
        <vehicle id="a.62" speed="10.610593" pos="272.877833" lane="in_0"/>
        <vehicle id="a.63" speed="8.924464" pos="252.363936" lane="in_0"/>
        <vehicle id="a.64" speed="9.045961" pos="233.472433" lane="in_0"/>
        <vehicle id="a.65" speed="9.499978" pos="214.064429" lane="in_0"/>
        <vehicle id="b.15" speed="12.935584" pos="124.825841" lane="out_0"/>
        <vehicle id="b.16" speed="11.228076" pos="44.645621" lane="out_0"/>
    </timestep>
    <timestep time="226.000">
        <vehicle id="a.58" speed="13.510248" pos="217.615796" lane="out_0"/>
        <vehicle id="a.59" speed="12.722326" pos="193.867811" lane="out_0"/>
        <vehicle id="a.60" speed="13.510674" pos="112.362128" lane="out_0"/>
        <vehicle id="a.61" speed="10.433109" pos="19.082803" lane="out_0"/>
        <vehicle id="a.62" speed="9.500311" pos="282.378145" lane="in_0"/>
        <vehicle id="a.63" speed="10.541460" pos="262.905396" lane="in_0"/>
        <vehicle id="a.64" speed="8.738134" pos="242.210566" lane="in_0"/>
        <vehicle id="a.65" speed="8.990262" pos="223.054691" lane="in_0"/>
        <vehicle id="b.15" speed="13.806683" pos="138.632525" lane="out_0"/>
        <vehicle id="b.16" speed="12.045533" pos="56.691154" lane="out_0"/>
        <vehicle id="b.17" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="227.000">
        <vehicle id="a.59" speed="13.603576" pos="207.471386" lane="out_0"/>
        <vehicle id="a.60" speed="13.931564" pos="126.293692" lane="out_0"/>
        <vehicle id="a.61" speed="10.889384" pos="29.972187" lane="out_0"/>
        <vehicle id="a.62" speed="10.133087" pos="292.511232" lane="in_0"/>
        <vehicle id="a.63" speed="9.915009" pos="272.820405" lane="in_0"/>
        <vehicle id="a.64" speed="10.528889" pos="252.739456" lane="in_0"/>
        <vehicle id="a.65" speed="9.061972" pos="232.116663" lane="in_0"/>
        <vehicle id="b.15" speed="13.327188" pos="151.959713" lane="out_0"/>
        <vehicle id="b.16" speed="12.381719" pos="69.072874" lane="out_0"/>
        <vehicle id="b.17" speed="2.365985" pos="7.465985" lane="out_0"/>
    </timestep>
    <timestep time="228.000">
        <vehicle id="a.60" speed="13.883184" pos="140.176875" lane="out_0"/>
        <vehicle id="a.61" speed="10.610827" pos="40.583014" lane="out_0"/>
        <vehicle id="a.62" speed="7.091153" pos="299.602385" lane="in_0"/>
        <vehicle id="a.63" speed="10.194559" pos="283.014965" lane="in_0"/>
        <vehicle id="a.64" speed="10.030416" pos="262.769871" lane="in_0"/>
        <vehicle id="a.65" speed="10.480791" pos="242.597454" lane="in_0"/>
        <vehicle id="b.15" speed="13.398361" pos="165.358074" lane="out_0"/>
        <vehicle id="b.16" speed="12.057541" pos="81.130414" lane="out_0"/>
        <vehicle id="b.17" speed="4.701727" pos="12.167712" lane="out_0"/>
    </timestep>
    <timestep time="229.000">
        <vehicle id="a.60" speed="13.815184" pos="153.992060" lane="out_0"/>
        <vehicle id="a.61" speed="11.529518" pos="52.112533" lane="out_0"/>
        <vehicle id="a.62" speed="5.543545" pos="5.145930" lane=":J_0_0"/>
        <vehicle id="a.63" speed="6.902853" pos="289.917818" lane="in_0"/>
        <vehicle id="a.64" speed="10.475000" pos="273.244871" lane="in_0"/>
        <vehicle id="a.65" speed="10.088796" pos="252.686251" lane="in_0"/>
        <vehicle id="b.15" speed="13.545057" pos="178.903132" lane="out_0"/>
        <vehicle id="b.16" speed="12.197880" pos="93.328294" lane="out_0"/>
        <vehicle id="b.17" speed="7.087919" pos="19.255631" lane="out_0"/>
    </timestep>
    <timestep time="230.000">
        <vehicle id="a.60" speed="13.946636" pos="167.938696" lane="out_0"/>
        <vehicle id="a.61" speed="10.629814" pos="62.742347" lane="out_0"/>
        <vehicle id="a.62" speed="6.019360" pos="11.165289" lane=":J_0_0"/>
        <vehicle id="a.63" speed="5.543211" pos="295.461029" lane="in_0"/>
        <vehicle id="a.64" speed="7.582485" pos="280.827356" lane="in_0"/>
        <vehicle id="a.65" speed="10.332763" pos="263.019013" lane="in_0"/>
        <vehicle id="b.15" speed="13.445731" pos="192.348863" lane="out_0"/>
        <vehicle id="b.16" speed="12.667921" pos="105.996215" lane="out_0"/>
        <vehicle id="b.17" speed="9.324464" pos="28.580095" lane="out_0"/>
    </timestep>
    <timestep time="231.000">
        <vehicle id="a.60" speed="13.547944" pos="181.486640" lane="out_0"/>
        <vehicle id="a.61" speed="11.089099" pos="73.831446" lane="out_0"/>
        <vehicle id="a.62" speed="5.392823" pos="4.058112" lane="out_0"/>
        <vehicle id="a.63" speed="5.967016" pos="1.428046" lane=":J_0_0"/>
        <vehicle id="a.64" speed="5.118438" pos="285.945793" lane="in_0"/>
        <vehicle id="a.65" speed="7.957237" pos="270.976250" lane="in_0"/>
        <vehicle id="b.15" speed="12.685495" pos="205.034358" lane="out_0"/>
        <vehicle id="b.16" speed="13.305774" pos="119.301989" lane="out_0"/>
        <vehicle id="b.17" speed="10.250388" pos="38.830483" lane="out_0"/>
    </timestep>
    <timestep time="232.000">
        <vehicle id="a.60" speed="12.970818" pos="194.457458" lane="out_0"/>
        <vehicle id="a.61" speed="10.649398" pos="84.480843" lane="out_0"/>
        <vehicle id="a.62" speed="7.584210" pos="11.642322" lane="out_0"/>
        <vehicle id="a.63" speed="6.256167" pos="7.684213" lane=":J_0_0"/>
        <vehicle id="a.64" speed="6.935035" pos="292.880828" lane="in_0"/>
        <vehicle id="a.65" speed="5.246040" pos="276.222290" lane="in_0"/>
        <vehicle id="b.15" speed="12.928593" pos="217.962951" lane="out_0"/>
        <vehicle id="b.16" speed="12.128630" pos="131.430619" lane="out_0"/>
        <vehicle id="b.17" speed="10.441807" pos="49.272290" lane="out_0"/>
    </timestep>
    <timestep time="233.000">
        <vehicle id="a.60" speed="13.794859" pos="208.252317" lane="out_0"/>
        <vehicle id="a.61" speed="10.951504" pos="95.432348" lane="out_0"/>
        <vehicle id="a.62" speed="9.088223" pos="20.730545" lane="out_0"/>
        <vehicle id="a.63" speed="7.593575" pos="2.777788" lane="out_0"/>
        <vehicle id="a.64" speed="6.303217" pos="299.184045" lane="in_0"/>
        <vehicle id="a.65" speed="7.389672" pos="283.611962" lane="in_0"/>
        <vehicle id="b.16" speed="12.391913" pos="143.822531" lane="out_0"/>
        <vehicle id="b.17" speed="10.078715" pos="59.351005" lane="out_0"/>
    </timestep>
    <timestep time="234.000">
        <vehicle id="a.61" speed="10.903512" pos="106.335860" lane="out_0"/>
        <vehicle id="a.62" speed="10.599769" pos="31.330314" lane="out_0"/>
        <vehicle id="a.63" speed="8.418358" pos="11.196146" lane="out_0"/>
        <vehicle id="a.64" speed="6.667410" pos="5.851456" lane=":J_0_0"/>
        <vehicle id="a.65" speed="7.117648" pos="290.729610" lane="in_0"/>
        <vehicle id="b.16" speed="12.736755" pos="156.559287" lane="out_0"/>
        <vehicle id="b.17" speed="10.731142" pos="70.082146" lane="out_0"/>
    </timestep>
    <timestep time="235.000">
        <vehicle id="a.61" speed="10.867555" pos="117.203414" lane="out_0"/>
        <vehicle id="a.62" speed="10.080589" pos="41.410904" lane="out_0"/>
        <vehicle id="a.63" speed="10.058935" pos="21.255081" lane="out_0"/>
        <vehicle id="a.64" speed="7.357205" pos="0.708660" lane="out_0"/>
        <vehicle id="a.65" speed="6.793137" pos="297.522746" lane="in_0"/>
        <vehicle id="b.16" speed="13.095617" pos="169.654904" lane="out_0"/>
        <vehicle id="b.17" speed="11.253014" pos="81.335161" lane="out_0"/>
    </timestep>
    <timestep time="236.000">
        <vehicle id="a.61" speed="11.043497" pos="128.246911" lane="out_0"/>
        <vehicle id="a.62" speed="10.412272" pos="51.823176" lane="out_0"/>
        <vehicle id="a.63" speed="10.777978" pos="32.033059" lane="out_0"/>
        <vehicle id="a.64" speed="8.716057" pos="9.424717" lane="out_0"/>
        <vehicle id="a.65" speed="7.694455" pos="5.217201" lane=":J_0_0"/>
        <vehicle id="b.16" speed="12.062302" pos="181.717207" lane="out_0"/>
        <vehicle id="b.17" speed="10.779169" pos="92.114330" lane="out_0"/>
    </timestep>
    <timestep time="237.000">
        <vehicle id="a.61" speed="10.643456" pos="138.890367" lane="out_0"/>
        <vehicle id="a.62" speed="9.659070" pos="61.482246" lane="out_0"/>
        <vehicle id="a.63" speed="10.457451" pos="42.490511" lane="out_0"/>
        <vehicle id="a.64" speed="10.935613" pos="20.360330" lane="out_0"/>
        <vehicle id="a.65" speed="7.263276" pos="12.480478" lane=":J_0_0"/>
        <vehicle id="b.16" speed="12.588482" pos="194.305688" lane="out_0"/>
        <vehicle id="b.17" speed="10.355226" pos="102.469556" lane="out_0"/>
    </timestep>
    <timestep time="238.000">
        <vehicle id="a.61" speed="11.610215" pos="150.500582" lane="out_0"/>
        <vehicle id="a.62" speed="9.855896" pos="71.338142" lane="out_0"/>
        <vehicle id="a.63" speed="10.187198" pos="52.677709" lane="out_0"/>
        <vehicle id="a.64" speed="11.125730" pos="31.486060" lane="out_0"/>
        <vehicle id="a.65" speed="8.089871" pos="8.070348" lane="out_0"/>
        <vehicle id="b.16" speed="12.439938" pos="206.745627" lane="out_0"/>
        <vehicle id="b.17" speed="10.435859" pos="112.905416" lane="out_0"/>
    </timestep>
    <timestep time="239.000">
        <vehicle id="a.61" speed="10.806510" pos="161.307092" lane="out_0"/>
        <vehicle id="a.62" speed="10.137329" pos="81.475471" lane="out_0"/>
        <vehicle id="a.63" speed="10.042466" pos="62.720175" lane="out_0"/>
        <vehicle id="a.64" speed="10.699040" pos="42.185100" lane="out_0"/>
        <vehicle id="a.65" speed="10.570691" pos="18.641040" lane="out_0"/>
        <vehicle id="b.17" speed="10.102627" pos="123.008042" lane="out_0"/>
        <vehicle id="b.18" speed="0.000000" pos="5.100000" lane="out_0"/>
    </timestep>
    <timestep time="240.000">
        <vehicle id="a.61" speed="11.621497" pos="172.928590" lane="out_0"/>
        <vehicle id="a.62" speed="10.315988" pos="91.791459" lane="out_0"/>
        <vehicle id="a.63" speed="10.325116" pos="73.045290" lane="out_0"/>
        <vehicle id="a.64" speed="10.721710" pos="52.906810" lane="out_0"/>
        <vehicle id="a.65" speed="11.984805" pos="30.625845" lane="out_0"/>
        <vehicle id="b.17" speed="11.339519" pos="134.347561" lane="out_0"/>
        <vehicle id="b.18" speed="2.182841" pos="7.282841" lane="out_0"/>
    </timestep>
    <timestep time="241.000">
        <vehicle id="a.61" speed="11.469002" pos="184.397591" lane="out_0"/>
        <vehicle id="a.62" speed="10.635176" pos="102.426635" lane="out_0"/>
        <vehicle id="a.63" speed="10.177016" pos="83.222306" lane="out_0"/>
        <vehicle id="a.64" speed="9.909820" pos="62.816630" lane="out_0"/>
        <vehicle id="a.65" speed="11.589784" pos="42.215629" lane="out_0"/>
        <vehicle id="b.17" speed="10.497242" pos="144.844803" lane="out_0"/>
        <vehicle id="b.18" speed="3.762143" pos="11.044984" lane="out_0"/>
    </timestep>
    <timestep time="242.000">
        <vehicle id="a.61" speed="11.284301" pos="195.681893" lane="out_0"/>
        <vehicle id="a.62" speed="10.319707" pos="112.746342" lane="out_0"/>
        <vehicle id="a.63" speed="9.909009" pos="93.131315" lane="out_0"/>
        <vehicle id="a.64" speed="10.773311" pos="73.589941" lane="out_0"/>
        <vehicle id="a.65" speed="10.372671" pos="52.588300" lane="out_0"/>
        <vehicle id="b.17" speed="11.166877" pos="156.011680" lane="out_0"/>
        <vehicle id="b.18" speed="5.961019" pos="17.006003" lane="out_0"/>
    </timestep>
    <timestep time="243.000">
        <vehicle id="a.61" speed="10.824892" pos="206.506785" lane="out_0"/>
        <vehicle id="a.62" speed="9.808890" pos="122.555232" lane="out_0"/>
        <vehicle id="a.63" speed="10.844502" pos="103.975818" lane="out_0"/>
        <vehicle id="a.64" speed="9.834154" pos="83.424095" lane="out_0"/>
        <vehicle id="a.65" speed="10.920320" pos="63.508620" lane="out_0"/>
        <vehicle id="b.17" speed="11.271542" pos="167.283222" lane="out_0"/>
        <vehicle id="b.18" speed="8.468467" pos="25.474470" lane="out_0"/>
    </timestep>
    <timestep time="244.000">
        <vehicle id="a.61" speed="11.168211" pos="217.674995" lane="out_0"/>
        <vehicle id="a.62" speed="9.999632" pos="132.554864" lane="out_0"/>
        <vehicle id="a.63" speed="10.204831" pos="114.180649" lane="out_0"/>
        <vehicle id="a.64" speed="11.173361" pos="94.597456" lane="out_0"/>
        <vehicle id="a.65" speed="9.529774" pos="73.038394" lane="out_0"/>
        <vehicle id="b.17" speed="10.791410" pos="178.074631" lane="out_0"/>
        <vehicle id="b.18" speed="10.541573" pos="36.016043" lane="out_0"/>
    </timestep>
    <timestep time="245.000">
        <vehicle id="a.62" speed="9.794714" pos="142.349577" lane="out_0"/>
        <vehicle id="a.63" speed="10.131343" pos="124.311992" lane="out_0"/>
        <vehicle id="a.64" speed="10.447962" pos="105.045418" lane="out_0"/>
        <vehicle id="a.65" speed="11.667307" pos="84.705701" lane="out_0"/>
        <vehicle id="b.17" speed="11.293828" pos="189.368460" lane="out_0"/>
        <vehicle id="b.18" speed="11.764803" pos="47.780846" lane="out_0"/>
    </timestep>
    <timestep time="246.000">
        <vehicle id="a.62" speed="10.603640" pos="152.953218" lane="out_0"/>
        <vehicle id="a.63" speed="9.696712" pos="134.008704" lane="out_0"/>
        <vehicle id="a.64" speed="10.074941" pos="115.120360" lane="out_0"/>
        <vehicle id="a.65" speed="10.791405" pos="95.497106" lane="out_0"/>
        <vehicle id="b.17" speed="10.241926" pos="199.610386" lane="out_0"/>
        <vehicle id="b.18" speed="11.334908" pos="59.115754" lane="out_0"/>
    </timestep>
    <timestep time="247.000">
        <vehicle id="a.62" speed="10.294037" pos="163.247255" lane="out_0"/>
        <vehicle id="a.63" speed="10.708696" pos="144.717400" lane="out_0"/>
        <vehicle id="a.64" speed="9.648221" pos="124.768581" lane="out_0"/>
        <vehicle id="a.65" speed="10.338830" pos="105.835936" lane="out_0"/>
        <vehicle id="b.17" speed="11.296229" pos="210.906615" lane="out_0"/>
        <vehicle id="b.18" speed="11.602036" pos="70.717789" lane="out_0"/>
    </timestep>
    <timestep time="248.000">
        <vehicle id="a.62" speed="9.825796" pos="173.073051" lane="out_0"/>
        <vehicle id="a.63" speed="9.803736" pos="154.521136" lane="out_0"/>
        <vehicle id="a.64" speed="10.268696" pos="135.037277" lane="out_0"/>
        <vehicle id="a.65" speed="9.492599" pos="115.328535" lane="out_0"/>
        <vehicle id="b.18" speed="12.154268" pos="82.872058" lane="out_0"/>
    </timestep>
    <timestep time="249.000">
        <vehicle id="a.62" speed="10.646841" pos="183.719892" lane="out_0"/>
        <vehicle id="a.63" speed="9.008843" pos="163.529979" lane="out_0"/>
        <vehicle id="a.64" speed="9.492582" pos="144.529859" lane="out_0"/>
        <vehicle id="a.65" speed="10.799979" pos="126.128514" lane="out_0"/>
        <vehicle id="b.18" speed="11.899592" pos="94.771649" lane="out_0"/>
    </timestep>
    <timestep time="250.000">
        <vehicle id="a.62" speed="9.365143" pos="193.085035" lane="out_0"/>
        <vehicle id="a.63" speed="10.229188" pos="173.759167" lane="out_0"/>
        <vehicle id="a.64" speed="9.701908" pos="154.231767" lane="out_0"/>
        <vehicle id="a.65" speed="9.685359" pos="135.813873" lane="out_0"/>
        <vehicle id="b.18" speed="12.052682" pos="106.824332" lane="out_0"/>
    </timestep>
    <timestep time="251.000">
        <vehicle id="a.62" speed="9.417999" pos="202.503034" lane="out_0"/>
        <vehicle id="a.63" speed="9.030046" pos="182.789213" lane="out_0"/>
        <vehicle id="a.64" speed="10.199154" pos="164.430921" lane="out_0"/>
        <vehicle id="a.65" speed="9.761817" pos="145.575691" lane="out_0"/>
        <vehicle id="b.18" speed="11.672637" pos="118.496969" lane="out_0"/>
    </timestep>
    <timestep time="252.000">
        <vehicle id="a.62" speed="10.281794" pos="212.784828" lane="out_0"/>
        <vehicle id="a.63" speed="9.063409" pos="191.852622" lane="out_0"/>
        <vehicle id="a.64" speed="8.379895" pos="172.810816" lane="out_0"/>
        <vehicle id="a.65" speed="10.305930" pos="155.881621" lane="out_0"/>
        <vehicle id="b.18" speed="12.178625" pos="130.675593" lane="out_0"/>
    </timestep>
    <timestep time="253.000">
        <vehicle id="a.63" speed="11.213105" pos="203.065727" lane="out_0"/>
        <vehicle id="a.64" speed="9.239949" pos="182.050765" lane="out_0"/>
        <vehicle id="a.65" speed="7.691086" pos="163.572707" lane="out_0"/>
        <vehicle id="b.18" speed="11.269709" pos="141.945303" lane="out_0"/>
    </timestep>
    <timestep time="254.000">
        <vehicle id="a.63" speed="12.963861" pos="216.029589" lane="out_0"/>
        <vehicle id="a.64" speed="10.758416" pos="192.809181" lane="out_0"/>
        <vehicle id="a.65" speed="9.273387" pos="172.846094" lane="out_0"/>
        <vehicle id="b.18" speed="9.758149" pos="151.703452" lane="out_0"/>
    </timestep>
    <timestep time="255.000">
        <vehicle id="a.64" speed="11.697510" pos="204.506691" lane="out_0"/>
        <vehicle id="a.65" speed="10.255137" pos="183.101231" lane="out_0"/>
        <vehicle id="b.18" speed="10.324188" pos="162.027640" lane="out_0"/>
    </timestep>
    <timestep time="256.000">
        <vehicle id="a.64" speed="12.707639" pos="217.214330" lane="out_0"/>
        <vehicle id="a.65" speed="11.272823" pos="194.374054" lane="out_0"/>
        <vehicle id="b.18" speed="10.443335" pos="172.470975" lane="out_0"/>
    </timestep>
    <timestep time="257.000">
        <vehicle id="a.65" speed="12.945020" pos="207.319074" lane="out_0"/>
        <vehicle id="b.18" speed="11.483977" pos="183.954951" lane="out_0"/>
    </timestep>
    <timestep time="258.000">
        <vehicle id="b.18" speed="11.427509" pos="195.382460" lane="out_0"/>
    </timestep>
    <timestep time="259.000">
        <vehicle id="b.18" speed="11.437759" pos="206.820219" lane="out_0"/>
    </timestep>
    <timestep time="260.000">
        <vehicle id="b.18" speed="11.082851" pos="217.903071" lane="out_0"/>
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
