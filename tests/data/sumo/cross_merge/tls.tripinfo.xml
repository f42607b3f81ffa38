<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="fs.0" depart="0.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="17.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="17.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.0 emissions_fs.0 fcd_fs.0" vType="det" speedFactor="1.000000" vaporized="teleport">
        <emissions CO_abs="850.256231" CO2_abs="68680.118998" HC_abs="5.163345" PMx_abs="1.027297" NOx_abs="26.395709" fuel_abs="21905.878090" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.0" depart="0.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="17.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="17.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.0 emissions_fn.0 fcd_fn.0" vType="det" speedFactor="1.000000" vaporized="teleport">
        <emissions CO_abs="850.256231" CO2_abs="68680.118998" HC_abs="5.163345" PMx_abs="1.027297" NOx_abs="26.395709" fuel_abs="21905.878090" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.0" depart="0.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="31.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.0 emissions_fw.0 fcd_fw.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.1" depart="8.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="39.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.1 emissions_fw.1 fcd_fw.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.1" depart="10.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="41.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.1 emissions_fs.1 fcd_fs.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.2" depart="24.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="41.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="17.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.2 emissions_fn.2 fcd_fn.2" vType="det" speedFactor="1.000000" vaporized="teleport">
        <emissions CO_abs="850.256231" CO2_abs="68680.118998" HC_abs="5.163345" PMx_abs="1.027297" NOx_abs="26.395709" fuel_abs="21905.878090" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.1" depart="12.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="43.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.1 emissions_fn.1 fcd_fn.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.2" depart="16.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="47.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.2 emissions_fw.2 fcd_fw.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.2" depart="20.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="51.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.2 emissions_fs.2 fcd_fs.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.3" depart="24.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="55.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.3 emissions_fw.3 fcd_fw.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.4" depart="40.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="57.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="17.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.4 emissions_fs.4 fcd_fs.4" vType="det" speedFactor="1.000000" vaporized="teleport">
        <emissions CO_abs="850.256231" CO2_abs="68680.118998" HC_abs="5.163345" PMx_abs="1.027297" NOx_abs="26.395709" fuel_abs="21905.878090" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.3" depart="30.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="61.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.3 emissions_fs.3 fcd_fs.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.4" depart="32.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="63.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.4 emissions_fw.4 fcd_fw.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.4" depart="48.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="65.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="17.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.4 emissions_fn.4 fcd_fn.4" vType="det" speedFactor="1.000000" vaporized="teleport">
        <emissions CO_abs="850.256231" CO2_abs="68680.118998" HC_abs="5.163345" PMx_abs="1.027297" NOx_abs="26.395709" fuel_abs="21905.878090" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.3" depart="36.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="67.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.3 emissions_fn.3 fcd_fn.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.5" depart="40.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="71.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.5 emissions_fw.5 fcd_fw.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.6" depart="60.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="77.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="17.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.6 emissions_fs.6 fcd_fs.6" vType="det" speedFactor="1.000000" vaporized="teleport">
        <emissions CO_abs="850.256231" CO2_abs="68680.118998" HC_abs="5.163345" PMx_abs="1.027297" NOx_abs="26.395709" fuel_abs="21905.878090" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.6" depart="48.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="79.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.6 emissions_fw.6 fcd_fw.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.5" depart="50.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="81.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.5 emissions_fs.5 fcd_fs.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.7" depart="56.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="87.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.7 emissions_fw.7 fcd_fw.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.6" depart="72.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="89.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="17.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.6 emissions_fn.6 fcd_fn.6" vType="det" speedFactor="1.000000" vaporized="teleport">
        <emissions CO_abs="850.256231" CO2_abs="68680.118998" HC_abs="5.163345" PMx_abs="1.027297" NOx_abs="26.395709" fuel_abs="21905.878090" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.5" depart="60.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="91.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.5 emissions_fn.5 fcd_fn.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.8" depart="64.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="95.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.8 emissions_fw.8 fcd_fw.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.8" depart="80.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="97.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="17.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.8 emissions_fs.8 fcd_fs.8" vType="det" speedFactor="1.000000" vaporized="teleport">
        <emissions CO_abs="850.256231" CO2_abs="68680.118998" HC_abs="5.163345" PMx_abs="1.027297" NOx_abs="26.395709" fuel_abs="21905.878090" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.7" depart="70.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="101.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.7 emissions_fs.7 fcd_fs.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.9" depart="72.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="103.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.9 emissions_fw.9 fcd_fw.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.10" depart="80.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="111.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.10 emissions_fw.10 fcd_fw.10" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.8" depart="96.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="113.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="17.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.8 emissions_fn.8 fcd_fn.8" vType="det" speedFactor="1.000000" vaporized="teleport">
        <emissions CO_abs="850.256231" CO2_abs="68680.118998" HC_abs="5.163345" PMx_abs="1.027297" NOx_abs="26.395709" fuel_abs="21905.878090" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.7" depart="84.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="115.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.7 emissions_fn.7 fcd_fn.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.11" depart="88.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="119.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.11 emissions_fw.11 fcd_fw.11" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.9" depart="90.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="121.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.9 emissions_fs.9 fcd_fs.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.12" depart="96.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="127.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.12 emissions_fw.12 fcd_fw.12" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.10" depart="100.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="131.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.10 emissions_fs.10 fcd_fs.10" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.13" depart="104.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="135.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.13 emissions_fw.13 fcd_fw.13" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fn.9" depart="108.000" departLane="NX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="139.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fn.9 emissions_fn.9 fcd_fn.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fs.11" depart="110.000" departLane="SX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="141.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fs.11 emissions_fs.11 fcd_fs.11" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="fw.14" depart="112.000" departLane="WX_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="143.000" arrivalLane="XE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="31.000" routeLength="394.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_fw.14 emissions_fw.14 fcd_fw.14" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="101398.282899" HC_abs="5.497382" PMx_abs="1.188963" NOx_abs="36.237488" fuel_abs="32341.633448" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
