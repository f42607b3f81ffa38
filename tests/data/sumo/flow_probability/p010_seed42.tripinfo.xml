<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="f.0" depart="11.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="54.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.946177" duration="43.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.922" rerouteNo="0" devices="tripinfo_f.0 emissions_f.0 fcd_f.0" vType="DEFAULT_VEHTYPE" speedFactor="0.948300" vaporized="">
        <emissions CO_abs="1454.346640" CO2_abs="118429.604249" HC_abs="9.189427" PMx_abs="1.739740" NOx_abs="45.407646" fuel_abs="37773.807680" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.1" depart="14.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="55.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.719651" duration="41.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="7.748" rerouteNo="0" devices="tripinfo_f.1 emissions_f.1 fcd_f.1" vType="DEFAULT_VEHTYPE" speedFactor="1.072100" vaporized="">
        <emissions CO_abs="1715.762765" CO2_abs="132575.815884" HC_abs="10.773130" PMx_abs="2.169752" NOx_abs="52.416211" fuel_abs="42285.615443" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.2" depart="20.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="57.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="15.978688" duration="37.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.840" rerouteNo="0" devices="tripinfo_f.2 emissions_f.2 fcd_f.2" vType="DEFAULT_VEHTYPE" speedFactor="1.161800" vaporized="">
        <emissions CO_abs="1638.803863" CO2_abs="129458.418993" HC_abs="10.259190" PMx_abs="2.223549" NOx_abs="51.512190" fuel_abs="41291.161818" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.3" depart="23.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="68.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.761750" duration="45.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.329" rerouteNo="0" devices="tripinfo_f.3 emissions_f.3 fcd_f.3" vType="DEFAULT_VEHTYPE" speedFactor="0.881200" vaporized="">
        <emissions CO_abs="1486.112369" CO2_abs="118566.691356" HC_abs="9.480727" PMx_abs="1.729904" NOx_abs="45.839570" fuel_abs="37817.546188" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.4" depart="27.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="70.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.818502" duration="43.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.332" rerouteNo="0" devices="tripinfo_f.4 emissions_f.4 fcd_f.4" vType="DEFAULT_VEHTYPE" speedFactor="0.931200" vaporized="">
        <emissions CO_abs="1344.845291" CO2_abs="115436.333282" HC_abs="8.673865" PMx_abs="1.647059" NOx_abs="43.972054" fuel_abs="36819.102169" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.5" depart="35.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="73.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.192253" duration="38.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.889" rerouteNo="0" devices="tripinfo_f.5 emissions_f.5 fcd_f.5" vType="DEFAULT_VEHTYPE" speedFactor="1.085000" vaporized="">
        <emissions CO_abs="1316.633569" CO2_abs="120565.490604" HC_abs="8.426121" PMx_abs="1.741639" NOx_abs="44.887305" fuel_abs="38455.006343" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.6" depart="38.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="1.000" arrival="78.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.189311" duration="40.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.674" rerouteNo="0" devices="tripinfo_f.6 emissions_f.6 fcd_f.6" vType="DEFAULT_VEHTYPE" speedFactor="1.029700" vaporized="">
        <emissions CO_abs="1379.213627" CO2_abs="122668.777884" HC_abs="8.713154" PMx_abs="1.745674" NOx_abs="45.859176" fuel_abs="39125.892372" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.7" depart="43.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="80.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="15.712913" duration="37.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.061" rerouteNo="0" devices="tripinfo_f.7 emissions_f.7 fcd_f.7" vType="DEFAULT_VEHTYPE" speedFactor="1.132100" vaporized="">
        <emissions CO_abs="1465.416429" CO2_abs="126264.570535" HC_abs="9.366382" PMx_abs="2.003905" NOx_abs="48.902972" fuel_abs="40272.595524" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.8" depart="49.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="94.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.151447" duration="45.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.246" rerouteNo="0" devices="tripinfo_f.8 emissions_f.8 fcd_f.8" vType="DEFAULT_VEHTYPE" speedFactor="0.882500" vaporized="">
        <emissions CO_abs="1276.677984" CO2_abs="109700.518286" HC_abs="8.138987" PMx_abs="1.439643" NOx_abs="41.003675" fuel_abs="34989.772344" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.9" depart="58.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="105.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.363157" duration="47.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.361" rerouteNo="0" devices="tripinfo_f.9 emissions_f.9 fcd_f.9" vType="DEFAULT_VEHTYPE" speedFactor="0.844900" vaporized="">
        <emissions CO_abs="1489.713739" CO2_abs="117829.915158" HC_abs="9.473827" PMx_abs="1.607583" NOx_abs="44.867049" fuel_abs="37582.682429" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.10" depart="64.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="107.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.480632" duration="43.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="6.618" rerouteNo="0" devices="tripinfo_f.10 emissions_f.10 fcd_f.10" vType="DEFAULT_VEHTYPE" speedFactor="1.001100" vaporized="">
        <emissions CO_abs="1774.577901" CO2_abs="134160.399235" HC_abs="11.125794" PMx_abs="2.179787" NOx_abs="53.070743" fuel_abs="42791.066939" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.11" depart="67.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="109.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.747808" duration="42.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.244" rerouteNo="0" devices="tripinfo_f.11 emissions_f.11 fcd_f.11" vType="DEFAULT_VEHTYPE" speedFactor="0.994600" vaporized="">
        <emissions CO_abs="1646.832985" CO2_abs="136727.712875" HC_abs="10.431959" PMx_abs="2.124568" NOx_abs="53.171723" fuel_abs="43609.924526" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.12" depart="73.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="123.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="10.048375" duration="50.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.827" rerouteNo="0" devices="tripinfo_f.12 emissions_f.12 fcd_f.12" vType="DEFAULT_VEHTYPE" speedFactor="0.815100" vaporized="">
        <emissions CO_abs="1647.453218" CO2_abs="116548.756105" HC_abs="10.149550" PMx_abs="1.556218" NOx_abs="44.273244" fuel_abs="37174.192154" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.13" depart="76.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="125.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.798568" duration="49.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="17.575" rerouteNo="0" devices="tripinfo_f.13 emissions_f.13 fcd_f.13" vType="DEFAULT_VEHTYPE" speedFactor="1.163400" vaporized="">
        <emissions CO_abs="2138.198709" CO2_abs="139488.601916" HC_abs="12.990371" PMx_abs="2.335547" NOx_abs="56.299987" fuel_abs="44490.589828" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.14" depart="84.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="127.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.845577" duration="43.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.578" rerouteNo="0" devices="tripinfo_f.14 emissions_f.14 fcd_f.14" vType="DEFAULT_VEHTYPE" speedFactor="0.935800" vaporized="">
        <emissions CO_abs="1349.568825" CO2_abs="116477.166613" HC_abs="8.659377" PMx_abs="1.614703" NOx_abs="44.159297" fuel_abs="37151.111969" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.15" depart="99.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="140.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.504906" duration="41.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.641" rerouteNo="0" devices="tripinfo_f.15 emissions_f.15 fcd_f.15" vType="DEFAULT_VEHTYPE" speedFactor="0.990600" vaporized="">
        <emissions CO_abs="1381.896066" CO2_abs="118404.071929" HC_abs="8.852262" PMx_abs="1.752135" NOx_abs="45.340537" fuel_abs="37765.604564" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.16" depart="112.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="149.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.621813" duration="37.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.139" rerouteNo="0" devices="tripinfo_f.16 emissions_f.16 fcd_f.16" vType="DEFAULT_VEHTYPE" speedFactor="1.128200" vaporized="">
        <emissions CO_abs="1318.791273" CO2_abs="116921.147939" HC_abs="8.224505" PMx_abs="1.710189" NOx_abs="43.756084" fuel_abs="37292.599058" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.17" depart="116.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="162.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.104730" duration="46.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.146" rerouteNo="0" devices="tripinfo_f.17 emissions_f.17 fcd_f.17" vType="DEFAULT_VEHTYPE" speedFactor="0.876700" vaporized="">
        <emissions CO_abs="1533.344862" CO2_abs="116560.234200" HC_abs="9.656970" PMx_abs="1.667408" NOx_abs="44.862743" fuel_abs="37177.659754" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.18" depart="136.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="177.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.746793" duration="41.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.896" rerouteNo="0" devices="tripinfo_f.18 emissions_f.18 fcd_f.18" vType="DEFAULT_VEHTYPE" speedFactor="1.001100" vaporized="">
        <emissions CO_abs="1337.348810" CO2_abs="118038.573947" HC_abs="8.593755" PMx_abs="1.690699" NOx_abs="44.783789" fuel_abs="37649.063816" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.19" depart="139.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="178.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="15.511199" duration="39.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="10.183" rerouteNo="0" devices="tripinfo_f.19 emissions_f.19 fcd_f.19" vType="DEFAULT_VEHTYPE" speedFactor="1.240100" vaporized="">
        <emissions CO_abs="1676.401750" CO2_abs="135437.491135" HC_abs="10.713423" PMx_abs="2.263971" NOx_abs="53.665980" fuel_abs="43198.273095" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.20" depart="144.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="183.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.702228" duration="39.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.582" rerouteNo="0" devices="tripinfo_f.20 emissions_f.20 fcd_f.20" vType="DEFAULT_VEHTYPE" speedFactor="1.095400" vaporized="">
        <emissions CO_abs="1481.643295" CO2_abs="126164.675146" HC_abs="9.360171" PMx_abs="1.904253" NOx_abs="48.079289" fuel_abs="40240.845085" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.21" depart="147.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="194.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="11.013977" duration="47.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.398" rerouteNo="0" devices="tripinfo_f.21 emissions_f.21 fcd_f.21" vType="DEFAULT_VEHTYPE" speedFactor="0.874000" vaporized="">
        <emissions CO_abs="1413.753958" CO2_abs="117857.672755" HC_abs="8.986625" PMx_abs="1.506352" NOx_abs="43.849284" fuel_abs="37591.633885" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.22" depart="154.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="195.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.725831" duration="41.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="6.858" rerouteNo="0" devices="tripinfo_f.22 emissions_f.22 fcd_f.22" vType="DEFAULT_VEHTYPE" speedFactor="1.049400" vaporized="">
        <emissions CO_abs="1386.695182" CO2_abs="113499.780672" HC_abs="8.807872" PMx_abs="1.759250" NOx_abs="44.107016" fuel_abs="36201.301066" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.23" depart="165.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="201.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="15.219428" duration="36.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.177" rerouteNo="0" devices="tripinfo_f.23 emissions_f.23 fcd_f.23" vType="DEFAULT_VEHTYPE" speedFactor="1.121300" vaporized="">
        <emissions CO_abs="1473.689093" CO2_abs="125976.566922" HC_abs="9.394559" PMx_abs="2.049691" NOx_abs="48.953441" fuel_abs="40180.687071" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.24" depart="168.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="210.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="13.124026" duration="42.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.826" rerouteNo="0" devices="tripinfo_f.24 emissions_f.24 fcd_f.24" vType="DEFAULT_VEHTYPE" speedFactor="0.970000" vaporized="">
        <emissions CO_abs="1372.775691" CO2_abs="117055.631047" HC_abs="8.759030" PMx_abs="1.685074" NOx_abs="44.552844" fuel_abs="37335.568084" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.25" depart="191.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="230.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.166373" duration="39.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.346" rerouteNo="0" devices="tripinfo_f.25 emissions_f.25 fcd_f.25" vType="DEFAULT_VEHTYPE" speedFactor="1.078000" vaporized="">
        <emissions CO_abs="1451.501447" CO2_abs="115027.503549" HC_abs="9.096242" PMx_abs="1.840286" NOx_abs="44.922085" fuel_abs="36688.531794" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.26" depart="196.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="239.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.378459" duration="43.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.715" rerouteNo="0" devices="tripinfo_f.26 emissions_f.26 fcd_f.26" vType="DEFAULT_VEHTYPE" speedFactor="0.939400" vaporized="">
        <emissions CO_abs="1341.099806" CO2_abs="113672.258527" HC_abs="8.605737" PMx_abs="1.602508" NOx_abs="43.207984" fuel_abs="36256.467734" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.27" depart="200.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="245.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.355615" duration="45.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="5.155" rerouteNo="0" devices="tripinfo_f.27 emissions_f.27 fcd_f.27" vType="DEFAULT_VEHTYPE" speedFactor="0.906100" vaporized="">
        <emissions CO_abs="1364.060355" CO2_abs="114195.541979" HC_abs="8.619672" PMx_abs="1.492444" NOx_abs="42.488118" fuel_abs="36423.529519" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.28" depart="218.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="258.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.970878" duration="40.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.157" rerouteNo="0" devices="tripinfo_f.28 emissions_f.28 fcd_f.28" vType="DEFAULT_VEHTYPE" speedFactor="0.998200" vaporized="">
        <emissions CO_abs="1302.325448" CO2_abs="115301.303364" HC_abs="8.402023" PMx_abs="1.703747" NOx_abs="44.047048" fuel_abs="36775.936963" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.29" depart="251.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="289.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="14.359686" duration="38.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.520" rerouteNo="0" devices="tripinfo_f.29 emissions_f.29 fcd_f.29" vType="DEFAULT_VEHTYPE" speedFactor="1.078700" vaporized="">
        <emissions CO_abs="1399.656075" CO2_abs="117716.799182" HC_abs="8.704053" PMx_abs="1.798035" NOx_abs="44.674596" fuel_abs="37546.336209" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.30" depart="256.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="299.000" arrivalLane="e_0" arrivalPos="500.000000" arrivalSpeed="12.892608" duration="43.000" routeLength="494.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="4.339" rerouteNo="0" devices="tripinfo_f.30 emissions_f.30 fcd_f.30" vType="DEFAULT_VEHTYPE" speedFactor="0.942500" vaporized="">
        <emissions CO_abs="1364.877312" CO2_abs="116399.125909" HC_abs="8.733551" PMx_abs="1.670097" NOx_abs="44.345856" fuel_abs="37126.181345" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.31" depart="277.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="23.000" routeLength="276.587604" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="3.495" rerouteNo="0" devices="tripinfo_f.31 emissions_f.31 fcd_f.31" vType="DEFAULT_VEHTYPE" speedFactor="1.076100" vaporized="">
        <emissions CO_abs="1010.932998" CO2_abs="80319.142414" HC_abs="6.294308" PMx_abs="1.254201" NOx_abs="31.085987" fuel_abs="25618.175299" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.32" depart="290.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="10.000" routeLength="70.892450" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.801" rerouteNo="0" devices="tripinfo_f.32 emissions_f.32 fcd_f.32" vType="DEFAULT_VEHTYPE" speedFactor="0.823400" vaporized="">
        <emissions CO_abs="810.777812" CO2_abs="38363.672221" HC_abs="4.582138" PMx_abs="0.689572" NOx_abs="15.895726" fuel_abs="12236.366826" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.33" depart="296.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="4.000" routeLength="10.738584" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.235" rerouteNo="0" devices="tripinfo_f.33 emissions_f.33 fcd_f.33" vType="DEFAULT_VEHTYPE" speedFactor="1.010000" vaporized="">
        <emissions CO_abs="419.150794" CO2_abs="12476.227168" HC_abs="2.202164" PMx_abs="0.265232" NOx_abs="5.491584" fuel_abs="3979.429010" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.34" depart="299.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="1.000" routeLength="0.000000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_f.34 emissions_f.34 fcd_f.34" vType="DEFAULT_VEHTYPE" speedFactor="1.152600" vaporized="">
        <emissions CO_abs="0" CO2_abs="0" HC_abs="0" PMx_abs="0" NOx_abs="0" fuel_abs="0" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
