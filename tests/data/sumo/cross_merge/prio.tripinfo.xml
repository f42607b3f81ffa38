<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="fw.0" depart="0.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="31.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.0 emissions_fw.0 fcd_fw.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.0" depart="0.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="33.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="33.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="3.732" rerouteNo="0" devices="tripinfo_fs.0 emissions_fs.0 fcd_fs.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="1372.912668" CO2_abs="124571.664993" HC_abs="8.582981" PMx_abs="1.811176" NOx_abs="47.409667" fuel_abs="39732.735347" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.1" depart="8.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="39.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.1 emissions_fw.1 fcd_fw.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.1" depart="10.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="43.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="33.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="3.717" rerouteNo="0" devices="tripinfo_fs.1 emissions_fs.1 fcd_fs.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="1376.643281" CO2_abs="124594.782500" HC_abs="8.580306" PMx_abs="1.811559" NOx_abs="47.415665" fuel_abs="39740.108367" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.2" depart="16.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="47.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.2 emissions_fw.2 fcd_fw.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.2" depart="20.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="53.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="33.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="3.717" rerouteNo="0" devices="tripinfo_fs.2 emissions_fs.2 fcd_fs.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="1376.643281" CO2_abs="124594.782500" HC_abs="8.580306" PMx_abs="1.811559" NOx_abs="47.415665" fuel_abs="39740.108367" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.3" depart="24.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="55.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.3 emissions_fw.3 fcd_fw.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.4" depart="32.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="63.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.4 emissions_fw.4 fcd_fw.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.5" depart="40.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="71.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.5 emissions_fw.5 fcd_fw.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.6" depart="48.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="79.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.6 emissions_fw.6 fcd_fw.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.7" depart="56.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="87.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.7 emissions_fw.7 fcd_fw.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.8" depart="64.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="95.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.8 emissions_fw.8 fcd_fw.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.3" depart="30.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="98.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="68.000" routeLength="394.900000" waitingTime="33.000" waitingCount="1" stopTime="0.000" timeLoss="39.168" rerouteNo="0" devices="tripinfo_fs.3 emissions_fs.3 fcd_fs.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="7138.179129" CO2_abs="219302.047914" HC_abs="37.073137" PMx_abs="4.208583" NOx_abs="91.132117" fuel_abs="69949.267319" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.4" depart="40.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="100.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="60.000" routeLength="394.900000" waitingTime="25.000" waitingCount="1" stopTime="0.000" timeLoss="30.852" rerouteNo="0" devices="tripinfo_fs.4 emissions_fs.4 fcd_fs.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="5836.873330" CO2_abs="198128.279953" HC_abs="30.650424" PMx_abs="3.681717" NOx_abs="81.465328" fuel_abs="63195.363518" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.9" depart="72.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="103.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.9 emissions_fw.9 fcd_fw.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.10" depart="80.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="111.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.10 emissions_fw.10 fcd_fw.10" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.11" depart="88.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="119.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.11 emissions_fw.11 fcd_fw.11" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.12" depart="96.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="127.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.12 emissions_fw.12 fcd_fw.12" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.13" depart="104.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="135.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.13 emissions_fw.13 fcd_fw.13" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.5" depart="50.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="138.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="88.000" routeLength="394.900000" waitingTime="50.000" waitingCount="2" stopTime="0.000" timeLoss="59.168" rerouteNo="0" devices="tripinfo_fs.5 emissions_fs.5 fcd_fs.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10334.453667" CO2_abs="274801.885790" HC_abs="52.961969" PMx_abs="5.591114" NOx_abs="116.673586" fuel_abs="87652.182024" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.6" depart="60.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="140.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="80.000" routeLength="394.900000" waitingTime="42.000" waitingCount="2" stopTime="0.000" timeLoss="50.852" rerouteNo="0" devices="tripinfo_fs.6 emissions_fs.6 fcd_fs.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="9033.147868" CO2_abs="253628.117829" HC_abs="46.539257" PMx_abs="5.064248" NOx_abs="107.006797" fuel_abs="80898.278223" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.14" depart="112.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="143.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.14 emissions_fw.14 fcd_fw.14" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.7" depart="70.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="146.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="76.000" routeLength="394.900000" waitingTime="36.000" waitingCount="2" stopTime="0.000" timeLoss="47.168" rerouteNo="0" devices="tripinfo_fs.7 emissions_fs.7 fcd_fs.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="8260.666193" CO2_abs="244352.894953" HC_abs="42.834331" PMx_abs="4.824991" NOx_abs="102.820563" fuel_abs="77939.590433" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.8" depart="80.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="148.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="68.000" routeLength="394.900000" waitingTime="30.000" waitingCount="2" stopTime="0.000" timeLoss="38.852" rerouteNo="0" devices="tripinfo_fs.8 emissions_fs.8 fcd_fs.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="7055.814535" CO2_abs="222131.451162" HC_abs="36.795924" PMx_abs="4.272581" NOx_abs="92.553464" fuel_abs="70851.611557" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.9" depart="90.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="150.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="60.000" routeLength="394.900000" waitingTime="21.000" waitingCount="2" stopTime="0.000" timeLoss="30.651" rerouteNo="0" devices="tripinfo_fs.9 emissions_fs.9 fcd_fs.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="5754.624522" CO2_abs="202899.724531" HC_abs="30.387563" PMx_abs="3.748650" NOx_abs="83.433608" fuel_abs="64717.145994" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.10" depart="100.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="152.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="52.000" routeLength="394.900000" waitingTime="13.000" waitingCount="2" stopTime="0.000" timeLoss="22.600" rerouteNo="0" devices="tripinfo_fs.10 emissions_fs.10 fcd_fs.10" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="4323.370322" CO2_abs="179255.743627" HC_abs="23.342947" PMx_abs="3.169430" NOx_abs="72.740084" fuel_abs="57175.310019" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.11" depart="110.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="153.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="43.000" routeLength="394.900000" waitingTime="4.000" waitingCount="2" stopTime="0.000" timeLoss="14.575" rerouteNo="0" devices="tripinfo_fs.11 emissions_fs.11 fcd_fs.11" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="3040.710066" CO2_abs="156754.195594" HC_abs="17.000488" PMx_abs="2.629903" NOx_abs="62.553246" fuel_abs="49997.922472" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.0" depart="0.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="157.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="157.000" routeLength="394.900000" waitingTime="122.000" waitingCount="1" stopTime="0.000" timeLoss="128.168" rerouteNo="0" devices="tripinfo_fn.0 emissions_fn.0 fcd_fn.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="21803.401351" CO2_abs="452902.325692" HC_abs="109.336192" PMx_abs="10.080111" NOx_abs="198.327672" fuel_abs="144462.045096" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.1" depart="12.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="159.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="147.000" routeLength="394.900000" waitingTime="112.000" waitingCount="1" stopTime="0.000" timeLoss="117.852" rerouteNo="0" devices="tripinfo_fn.1 emissions_fn.1 fcd_fn.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="20172.539997" CO2_abs="426479.113286" HC_abs="101.289591" PMx_abs="9.421300" NOx_abs="186.251994" fuel_abs="136033.696851" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.2" depart="24.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="161.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="137.000" routeLength="394.900000" waitingTime="101.000" waitingCount="1" stopTime="0.000" timeLoss="107.651" rerouteNo="0" devices="tripinfo_fn.2 emissions_fn.2 fcd_fn.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="18394.355842" CO2_abs="399882.259527" HC_abs="92.537265" PMx_abs="8.714927" NOx_abs="173.769867" fuel_abs="127549.923458" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.3" depart="36.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="163.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="127.000" routeLength="394.900000" waitingTime="91.000" waitingCount="1" stopTime="0.000" timeLoss="97.600" rerouteNo="0" devices="tripinfo_fn.3 emissions_fn.3 fcd_fn.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="16780.984673" CO2_abs="373104.516862" HC_abs="84.588837" PMx_abs="8.054260" NOx_abs="161.620836" fuel_abs="119008.506425" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.4" depart="48.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="164.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="116.000" routeLength="394.900000" waitingTime="80.000" waitingCount="1" stopTime="0.000" timeLoss="87.575" rerouteNo="0" devices="tripinfo_fn.4 emissions_fn.4 fcd_fn.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="15156.461550" CO2_abs="345997.815806" HC_abs="76.581134" PMx_abs="7.383347" NOx_abs="149.314517" fuel_abs="110362.167483" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.5" depart="60.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="166.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="106.000" routeLength="394.900000" waitingTime="70.000" waitingCount="1" stopTime="0.000" timeLoss="77.563" rerouteNo="0" devices="tripinfo_fn.5 emissions_fn.5 fcd_fn.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="13404.173133" CO2_abs="317346.947492" HC_abs="67.957362" PMx_abs="6.679232" NOx_abs="136.339708" fuel_abs="101223.250705" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.6" depart="72.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="168.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="96.000" routeLength="394.900000" waitingTime="59.000" waitingCount="1" stopTime="0.000" timeLoss="67.556" rerouteNo="0" devices="tripinfo_fn.6 emissions_fn.6 fcd_fn.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="11795.268596" CO2_abs="292019.789382" HC_abs="60.032041" PMx_abs="6.021840" NOx_abs="124.494450" fuel_abs="93144.521946" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.7" depart="84.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="170.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="394.900000" waitingTime="49.000" waitingCount="1" stopTime="0.000" timeLoss="57.553" rerouteNo="0" devices="tripinfo_fn.7 emissions_fn.7 fcd_fn.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10032.091155" CO2_abs="264048.009855" HC_abs="51.374199" PMx_abs="5.319302" NOx_abs="111.828711" fuel_abs="84222.196865" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.8" depart="96.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="172.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="76.000" routeLength="394.900000" waitingTime="39.000" waitingCount="1" stopTime="0.000" timeLoss="47.552" rerouteNo="0" devices="tripinfo_fn.8 emissions_fn.8 fcd_fn.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="8428.868305" CO2_abs="237552.416189" HC_abs="43.478850" PMx_abs="4.666842" NOx_abs="99.829748" fuel_abs="75770.771362" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.9" depart="108.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="174.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="66.000" routeLength="394.900000" waitingTime="28.000" waitingCount="1" stopTime="0.000" timeLoss="37.551" rerouteNo="0" devices="tripinfo_fn.9 emissions_fn.9 fcd_fn.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="6660.969055" CO2_abs="210771.401633" HC_abs="34.795931" PMx_abs="3.960025" NOx_abs="87.330675" fuel_abs="67228.265012" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
