<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="s.0" depart="0.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="32.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.0 emissions_s.0 fcd_s.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.1" depart="5.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="37.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.1 emissions_s.1 fcd_s.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.2" depart="10.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="42.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.2 emissions_s.2 fcd_s.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.3" depart="15.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="47.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.3 emissions_s.3 fcd_s.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.4" depart="20.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="52.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.4 emissions_s.4 fcd_s.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.5" depart="25.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="57.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.5 emissions_s.5 fcd_s.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.6" depart="30.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="62.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.6 emissions_s.6 fcd_s.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.7" depart="35.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="67.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.7 emissions_s.7 fcd_s.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.8" depart="40.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="72.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.8 emissions_s.8 fcd_s.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.9" depart="45.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="77.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.9 emissions_s.9 fcd_s.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.10" depart="50.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="32.000" routeLength="405.028500" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.10 emissions_s.10 fcd_s.10" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="91832.603200" HC_abs="4.006086" PMx_abs="0.985880" NOx_abs="32.040121" fuel_abs="29290.578889" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.11" depart="55.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="27.000" routeLength="335.578500" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.11 emissions_s.11 fcd_s.11" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="80147.544664" HC_abs="3.886787" PMx_abs="0.928142" NOx_abs="28.525200" fuel_abs="25563.523404" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.12" depart="60.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="22.000" routeLength="266.128500" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.12 emissions_s.12 fcd_s.12" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="68462.486128" HC_abs="3.767488" PMx_abs="0.870404" NOx_abs="25.010279" fuel_abs="21836.467919" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.0" depart="60.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="22.000" routeLength="291.690000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.0 emissions_m.0 fcd_m.0" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="49077.245852" HC_abs="0.501056" PMx_abs="0.242498" NOx_abs="14.762668" fuel_abs="15653.633038" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.13" depart="65.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="17.000" routeLength="194.799000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.976" rerouteNo="0" devices="tripinfo_s.13 emissions_s.13 fcd_s.13" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="152.375027" CO2_abs="32236.392906" HC_abs="1.032555" PMx_abs="0.194559" NOx_abs="9.975128" fuel_abs="10282.141165" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.1" depart="66.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="16.000" routeLength="208.350000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.1 emissions_m.1 fcd_m.1" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="35055.175608" HC_abs="0.357897" PMx_abs="0.173213" NOx_abs="10.544763" fuel_abs="11181.166456" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.14" depart="70.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="12.000" routeLength="152.790000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_s.14 emissions_s.14 fcd_s.14" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="25707.128779" HC_abs="0.262458" PMx_abs="0.127023" NOx_abs="7.732826" fuel_abs="8199.522068" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.2" depart="72.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="10.000" routeLength="125.010000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.2 emissions_m.2 fcd_m.2" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="21033.105365" HC_abs="0.214738" PMx_abs="0.103928" NOx_abs="6.326858" fuel_abs="6708.699874" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.15" depart="75.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="7.000" routeLength="83.340000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_s.15 emissions_s.15 fcd_s.15" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="14022.070243" HC_abs="0.143159" PMx_abs="0.069285" NOx_abs="4.217905" fuel_abs="4472.466582" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.3" depart="78.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="4.000" routeLength="41.670000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.3 emissions_m.3 fcd_m.3" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="7011.035122" HC_abs="0.071579" PMx_abs="0.034643" NOx_abs="2.108953" fuel_abs="2236.233291" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.16" depart="80.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="2.000" routeLength="13.890000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_s.16 emissions_s.16 fcd_s.16" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="2337.011707" HC_abs="0.023860" PMx_abs="0.011548" NOx_abs="0.702984" fuel_abs="745.411097" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
