<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="f.0" depart="2.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="41.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.658246" duration="39.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.593" rerouteNo="0" devices="tripinfo_f.0 emissions_f.0 fcd_f.0" vType="DEFAULT_VEHTYPE" speedFactor="1.060000" vaporized="">
        <emissions CO_abs="1361.958629" CO2_abs="125624.780671" HC_abs="8.866115" PMx_abs="1.855235" NOx_abs="47.750440" fuel_abs="40068.631773" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.1" depart="5.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="48.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.069588" duration="43.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.658" rerouteNo="0" devices="tripinfo_f.1 emissions_f.1 fcd_f.1" vType="DEFAULT_VEHTYPE" speedFactor="0.938300" vaporized="">
        <emissions CO_abs="1344.174726" CO2_abs="115097.945022" HC_abs="8.608745" PMx_abs="1.608221" NOx_abs="43.494115" fuel_abs="36711.214510" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.2" depart="10.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="50.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.757476" duration="40.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.616" rerouteNo="0" devices="tripinfo_f.2 emissions_f.2 fcd_f.2" vType="DEFAULT_VEHTYPE" speedFactor="1.010400" vaporized="">
        <emissions CO_abs="1413.624964" CO2_abs="116261.176182" HC_abs="8.922651" PMx_abs="1.790839" NOx_abs="44.905043" fuel_abs="37082.062888" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.3" depart="16.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="54.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.819967" duration="38.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.607" rerouteNo="0" devices="tripinfo_f.3 emissions_f.3 fcd_f.3" vType="DEFAULT_VEHTYPE" speedFactor="1.082700" vaporized="">
        <emissions CO_abs="1360.060063" CO2_abs="121104.541187" HC_abs="8.656850" PMx_abs="1.804767" NOx_abs="45.839261" fuel_abs="38626.874732" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.4" depart="20.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="60.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.111213" duration="40.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.707" rerouteNo="0" devices="tripinfo_f.4 emissions_f.4 fcd_f.4" vType="DEFAULT_VEHTYPE" speedFactor="1.030300" vaporized="">
        <emissions CO_abs="1377.220914" CO2_abs="119519.113331" HC_abs="8.763537" PMx_abs="1.765148" NOx_abs="45.560131" fuel_abs="38121.232075" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.5" depart="30.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="78.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="10.432107" duration="48.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.006" rerouteNo="0" devices="tripinfo_f.5 emissions_f.5 fcd_f.5" vType="DEFAULT_VEHTYPE" speedFactor="0.831000" vaporized="">
        <emissions CO_abs="1601.570462" CO2_abs="120203.781340" HC_abs="10.003757" PMx_abs="1.633624" NOx_abs="45.642451" fuel_abs="38339.919181" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.6" depart="35.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="80.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.519462" duration="45.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="10.314" rerouteNo="0" devices="tripinfo_f.6 emissions_f.6 fcd_f.6" vType="DEFAULT_VEHTYPE" speedFactor="1.045800" vaporized="">
        <emissions CO_abs="1940.561133" CO2_abs="136553.170703" HC_abs="11.892273" PMx_abs="2.241488" NOx_abs="54.248466" fuel_abs="43554.294683" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.7" depart="48.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="94.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.224117" duration="46.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.143" rerouteNo="0" devices="tripinfo_f.7 emissions_f.7 fcd_f.7" vType="DEFAULT_VEHTYPE" speedFactor="0.886000" vaporized="">
        <emissions CO_abs="1393.793009" CO2_abs="112859.035958" HC_abs="8.908112" PMx_abs="1.555764" NOx_abs="42.985764" fuel_abs="35997.153155" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.8" depart="63.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="107.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.118946" duration="44.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.131" rerouteNo="0" devices="tripinfo_f.8 emissions_f.8 fcd_f.8" vType="DEFAULT_VEHTYPE" speedFactor="0.937900" vaporized="">
        <emissions CO_abs="1480.181167" CO2_abs="120881.335098" HC_abs="9.428110" PMx_abs="1.752265" NOx_abs="46.344892" fuel_abs="38555.821520" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.9" depart="67.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="114.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="10.915494" duration="47.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.879" rerouteNo="0" devices="tripinfo_f.9 emissions_f.9 fcd_f.9" vType="DEFAULT_VEHTYPE" speedFactor="0.856900" vaporized="">
        <emissions CO_abs="1515.062847" CO2_abs="113911.347608" HC_abs="9.500160" PMx_abs="1.608561" NOx_abs="43.732303" fuel_abs="36332.812926" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.10" depart="72.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="116.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.023017" duration="44.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="10.530" rerouteNo="0" devices="tripinfo_f.10 emissions_f.10 fcd_f.10" vType="DEFAULT_VEHTYPE" speedFactor="1.090700" vaporized="">
        <emissions CO_abs="1745.598112" CO2_abs="130175.362762" HC_abs="10.792098" PMx_abs="2.044040" NOx_abs="50.606172" fuel_abs="41520.124889" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.11" depart="76.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="117.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.709884" duration="41.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="6.125" rerouteNo="0" devices="tripinfo_f.11 emissions_f.11 fcd_f.11" vType="DEFAULT_VEHTYPE" speedFactor="1.026300" vaporized="">
        <emissions CO_abs="1499.340334" CO2_abs="125209.994502" HC_abs="9.528211" PMx_abs="1.860606" NOx_abs="47.870614" fuel_abs="39936.405616" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.12" depart="79.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="119.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.346083" duration="40.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.545" rerouteNo="0" devices="tripinfo_f.12 emissions_f.12 fcd_f.12" vType="DEFAULT_VEHTYPE" speedFactor="1.047100" vaporized="">
        <emissions CO_abs="1537.169486" CO2_abs="131500.427775" HC_abs="9.731669" PMx_abs="2.006899" NOx_abs="50.781507" fuel_abs="41942.652767" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.13" depart="92.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="129.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.370452" duration="37.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.438" rerouteNo="0" devices="tripinfo_f.13 emissions_f.13 fcd_f.13" vType="DEFAULT_VEHTYPE" speedFactor="1.122900" vaporized="">
        <emissions CO_abs="1319.010249" CO2_abs="125460.627235" HC_abs="8.553394" PMx_abs="1.905902" NOx_abs="47.912549" fuel_abs="40016.180609" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.14" depart="121.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="162.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.551830" duration="41.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.851" rerouteNo="0" devices="tripinfo_f.14 emissions_f.14 fcd_f.14" vType="DEFAULT_VEHTYPE" speedFactor="0.991200" vaporized="">
        <emissions CO_abs="1382.009947" CO2_abs="117889.097671" HC_abs="8.756535" PMx_abs="1.693837" NOx_abs="44.429914" fuel_abs="37601.427663" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.15" depart="143.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="187.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.422721" duration="44.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.268" rerouteNo="0" devices="tripinfo_f.15 emissions_f.15 fcd_f.15" vType="DEFAULT_VEHTYPE" speedFactor="0.926800" vaporized="">
        <emissions CO_abs="1448.032563" CO2_abs="113320.969305" HC_abs="9.122058" PMx_abs="1.660758" NOx_abs="43.638582" fuel_abs="36144.414155" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.16" depart="153.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="199.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.189519" duration="46.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.652" rerouteNo="0" devices="tripinfo_f.16 emissions_f.16 fcd_f.16" vType="DEFAULT_VEHTYPE" speedFactor="0.878400" vaporized="">
        <emissions CO_abs="1372.737725" CO2_abs="112906.090945" HC_abs="8.751321" PMx_abs="1.521035" NOx_abs="42.652686" fuel_abs="36012.194711" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.17" depart="156.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="200.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.851137" duration="44.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="6.068" rerouteNo="0" devices="tripinfo_f.17 emissions_f.17 fcd_f.17" vType="DEFAULT_VEHTYPE" speedFactor="0.941400" vaporized="">
        <emissions CO_abs="1712.437664" CO2_abs="129618.463543" HC_abs="10.684498" PMx_abs="2.002340" NOx_abs="50.618027" fuel_abs="41342.514279" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.18" depart="184.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="227.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.150692" duration="43.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.481" rerouteNo="0" devices="tripinfo_f.18 emissions_f.18 fcd_f.18" vType="DEFAULT_VEHTYPE" speedFactor="0.936200" vaporized="">
        <emissions CO_abs="1359.074342" CO2_abs="116943.707290" HC_abs="8.819804" PMx_abs="1.670513" NOx_abs="44.673493" fuel_abs="37299.877673" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.19" depart="201.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="237.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="15.041288" duration="36.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.749" rerouteNo="0" devices="tripinfo_f.19 emissions_f.19 fcd_f.19" vType="DEFAULT_VEHTYPE" speedFactor="1.158200" vaporized="">
        <emissions CO_abs="1489.236125" CO2_abs="121587.050052" HC_abs="9.452177" PMx_abs="2.038598" NOx_abs="47.701407" fuel_abs="38780.616437" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.20" depart="204.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="1.000" arrival="244.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.004039" duration="40.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.605" rerouteNo="0" devices="tripinfo_f.20 emissions_f.20 fcd_f.20" vType="DEFAULT_VEHTYPE" speedFactor="1.018100" vaporized="">
        <emissions CO_abs="1404.362259" CO2_abs="121359.836060" HC_abs="9.110179" PMx_abs="1.850511" NOx_abs="46.895080" fuel_abs="38708.300130" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.21" depart="209.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="249.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.671304" duration="40.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.444" rerouteNo="0" devices="tripinfo_f.21 emissions_f.21 fcd_f.21" vType="DEFAULT_VEHTYPE" speedFactor="1.010200" vaporized="">
        <emissions CO_abs="1340.352783" CO2_abs="117999.121241" HC_abs="8.551727" PMx_abs="1.721575" NOx_abs="44.927402" fuel_abs="37636.432944" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.22" depart="212.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="1.000" arrival="254.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.276662" duration="42.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.809" rerouteNo="0" devices="tripinfo_f.22 emissions_f.22 fcd_f.22" vType="DEFAULT_VEHTYPE" speedFactor="0.975000" vaporized="">
        <emissions CO_abs="1382.704598" CO2_abs="120498.728602" HC_abs="8.867312" PMx_abs="1.722183" NOx_abs="45.753423" fuel_abs="38433.758726" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.23" depart="221.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="266.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.507112" duration="45.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.319" rerouteNo="0" devices="tripinfo_f.23 emissions_f.23 fcd_f.23" vType="DEFAULT_VEHTYPE" speedFactor="0.889600" vaporized="">
        <emissions CO_abs="1444.788769" CO2_abs="114577.401144" HC_abs="9.125536" PMx_abs="1.689225" NOx_abs="44.238707" fuel_abs="36545.137812" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.24" depart="240.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="288.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="10.262787" duration="48.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.481" rerouteNo="0" devices="tripinfo_f.24 emissions_f.24 fcd_f.24" vType="DEFAULT_VEHTYPE" speedFactor="0.825700" vaporized="">
        <emissions CO_abs="1391.516699" CO2_abs="112791.056652" HC_abs="8.875270" PMx_abs="1.413703" NOx_abs="42.061283" fuel_abs="35975.634849" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.25" depart="243.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="290.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.889232" duration="47.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.557" rerouteNo="0" devices="tripinfo_f.25 emissions_f.25 fcd_f.25" vType="DEFAULT_VEHTYPE" speedFactor="0.872600" vaporized="">
        <emissions CO_abs="1646.124667" CO2_abs="125465.806760" HC_abs="10.379026" PMx_abs="1.807260" NOx_abs="48.436256" fuel_abs="40018.129591" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.26" depart="246.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="292.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.867083" duration="46.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="6.425" rerouteNo="0" devices="tripinfo_f.26 emissions_f.26 fcd_f.26" vType="DEFAULT_VEHTYPE" speedFactor="0.917200" vaporized="">
        <emissions CO_abs="1701.358620" CO2_abs="128253.352059" HC_abs="10.638863" PMx_abs="1.964047" NOx_abs="50.140981" fuel_abs="40907.119614" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.27" depart="249.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="4.000" arrival="293.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.022200" duration="44.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="6.413" rerouteNo="0" devices="tripinfo_f.27 emissions_f.27 fcd_f.27" vType="DEFAULT_VEHTYPE" speedFactor="0.948800" vaporized="">
        <emissions CO_abs="1640.058560" CO2_abs="120996.203725" HC_abs="10.123332" PMx_abs="1.912429" NOx_abs="47.526838" fuel_abs="38592.367698" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.28" depart="252.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="295.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.956662" duration="43.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="10.977" rerouteNo="0" devices="tripinfo_f.28 emissions_f.28 fcd_f.28" vType="DEFAULT_VEHTYPE" speedFactor="1.131800" vaporized="">
        <emissions CO_abs="1940.745048" CO2_abs="144784.041651" HC_abs="12.180594" PMx_abs="2.435683" NOx_abs="58.075802" fuel_abs="46179.434928" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.29" depart="271.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="29.000" routeLength="317.393442" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="3.464" rerouteNo="0" devices="tripinfo_f.29 emissions_f.29 fcd_f.29" vType="DEFAULT_VEHTYPE" speedFactor="0.931300" vaporized="">
        <emissions CO_abs="1029.874851" CO2_abs="81709.107627" HC_abs="6.455758" PMx_abs="1.172241" NOx_abs="31.297925" fuel_abs="26061.626759" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.30" depart="274.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="26.000" routeLength="295.579296" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="6.945" rerouteNo="0" devices="tripinfo_f.30 emissions_f.30 fcd_f.30" vType="DEFAULT_VEHTYPE" speedFactor="1.178600" vaporized="">
        <emissions CO_abs="1282.890233" CO2_abs="86128.570238" HC_abs="7.758992" PMx_abs="1.488874" NOx_abs="34.575335" fuel_abs="27471.070921" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.31" depart="280.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="20.000" routeLength="245.698270" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="3.677" rerouteNo="0" devices="tripinfo_f.31 emissions_f.31 fcd_f.31" vType="DEFAULT_VEHTYPE" speedFactor="1.154400" vaporized="">
        <emissions CO_abs="1144.731550" CO2_abs="76410.301690" HC_abs="6.870888" PMx_abs="1.383500" NOx_abs="31.091990" fuel_abs="24371.318635" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
