<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="y_14.6" depart="0.000" departLane="Y14p6_in_0" departPos="360.390000" departSpeed="13.890000" departDelay="0.000" arrival="25.000" arrivalLane="Y14p6_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="25.000" routeLength="339.610000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_y_14.6 emissions_y_14.6 fcd_y_14.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="58425.292681" HC_abs="0.596495" PMx_abs="0.288688" NOx_abs="17.574605" fuel_abs="18635.277426" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="pass" depart="0.000" departLane="P_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="53.000" arrivalLane="P_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="53.000" routeLength="694.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="2.192" rerouteNo="0" devices="tripinfo_pass emissions_pass fcd_pass" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="850.256231" CO2_abs="152812.540458" HC_abs="6.022297" PMx_abs="1.443009" NOx_abs="51.703140" fuel_abs="48740.677584" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="stop" depart="0.000" departLane="S_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="86.000" arrivalLane="S_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="694.900000" waitingTime="30.000" waitingCount="1" stopTime="0.000" timeLoss="35.634" rerouteNo="0" devices="tripinfo_stop emissions_stop fcd_stop" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="6643.845796" CO2_abs="260505.127099" HC_abs="35.138359" PMx_abs="4.253164" NOx_abs="102.281451" fuel_abs="83091.233690" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="red" depart="0.000" departLane="R_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="86.000" arrivalLane="R_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="694.900000" waitingTime="30.000" waitingCount="1" stopTime="0.000" timeLoss="35.634" rerouteNo="0" devices="tripinfo_red emissions_red fcd_red" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="6643.845796" CO2_abs="262842.138807" HC_abs="35.162219" PMx_abs="4.264712" NOx_abs="102.984435" fuel_abs="83836.644787" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="y_14.67" depart="0.000" departLane="Y14p67_in_0" departPos="360.320000" departSpeed="13.890000" departDelay="0.000" arrival="86.000" arrivalLane="Y14p67_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="339.680000" waitingTime="57.000" waitingCount="1" stopTime="0.000" timeLoss="61.143" rerouteNo="0" devices="tripinfo_y_14.67 emissions_y_14.67 fcd_y_14.67" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10391.649296" CO2_abs="241485.750001" HC_abs="52.387583" PMx_abs="4.943587" NOx_abs="102.352800" fuel_abs="77026.314430" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="y_15" depart="0.000" departLane="Y15_in_0" departPos="359.990000" departSpeed="13.890000" departDelay="0.000" arrival="86.000" arrivalLane="Y15_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="340.010000" waitingTime="57.000" waitingCount="1" stopTime="0.000" timeLoss="61.136" rerouteNo="0" devices="tripinfo_y_15 emissions_y_15 fcd_y_15" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10390.180228" CO2_abs="241442.510730" HC_abs="52.379797" PMx_abs="4.942274" NOx_abs="102.331474" fuel_abs="77012.523208" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="y_15.67" depart="0.000" departLane="Y15p67_in_0" departPos="359.320000" departSpeed="13.890000" departDelay="0.000" arrival="86.000" arrivalLane="Y15p67_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="340.680000" waitingTime="57.000" waitingCount="1" stopTime="0.000" timeLoss="61.136" rerouteNo="0" devices="tripinfo_y_15.67 emissions_y_15.67 fcd_y_15.67" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10390.116241" CO2_abs="241440.666947" HC_abs="52.379459" PMx_abs="4.942217" NOx_abs="102.330562" fuel_abs="77011.935131" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="y_30" depart="0.000" departLane="Y30_in_0" departPos="344.990000" departSpeed="13.890000" departDelay="0.000" arrival="86.000" arrivalLane="Y30_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="355.010000" waitingTime="56.000" waitingCount="1" stopTime="0.000" timeLoss="60.104" rerouteNo="0" devices="tripinfo_y_30 emissions_y_30 fcd_y_30" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10077.811787" CO2_abs="239034.680514" HC_abs="50.870832" PMx_abs="4.837217" NOx_abs="100.874440" fuel_abs="76244.433505" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="r_3" depart="0.000" departLane="R3_in_0" departPos="371.990000" departSpeed="13.890000" departDelay="0.000" arrival="86.000" arrivalLane="R3_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="328.010000" waitingTime="60.000" waitingCount="1" stopTime="0.000" timeLoss="61.840" rerouteNo="0" devices="tripinfo_r_3 emissions_r_3 fcd_r_3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10736.922898" CO2_abs="247196.557696" HC_abs="54.094750" PMx_abs="5.089558" NOx_abs="104.989234" fuel_abs="78847.911296" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="r_5" depart="0.000" departLane="R5_in_0" departPos="369.990000" departSpeed="13.890000" departDelay="0.000" arrival="86.000" arrivalLane="R5_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="330.010000" waitingTime="59.000" waitingCount="1" stopTime="0.000" timeLoss="61.840" rerouteNo="0" devices="tripinfo_r_5 emissions_r_5 fcd_r_5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10572.145120" CO2_abs="244571.835474" HC_abs="53.282805" PMx_abs="5.023586" NOx_abs="103.784789" fuel_abs="78010.689074" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="r_14.6" depart="0.000" departLane="R14p6_in_0" departPos="360.390000" departSpeed="13.890000" departDelay="0.000" arrival="86.000" arrivalLane="R14p6_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="339.610000" waitingTime="58.000" waitingCount="1" stopTime="0.000" timeLoss="61.213" rerouteNo="0" devices="tripinfo_r_14.6 emissions_r_14.6 fcd_r_14.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10405.899565" CO2_abs="241904.131050" HC_abs="52.463086" PMx_abs="4.956306" NOx_abs="102.559146" fuel_abs="77159.757620" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="r_15" depart="0.000" departLane="R15_in_0" departPos="359.990000" departSpeed="13.890000" departDelay="0.000" arrival="86.000" arrivalLane="R15_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="86.000" routeLength="340.010000" waitingTime="57.000" waitingCount="1" stopTime="0.000" timeLoss="61.136" rerouteNo="0" devices="tripinfo_r_15 emissions_r_15 fcd_r_15" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="10390.180228" CO2_abs="241442.510730" HC_abs="52.379797" PMx_abs="4.942274" NOx_abs="102.331474" fuel_abs="77012.523208" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="stop_follow" depart="10.000" departLane="S_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="88.000" arrivalLane="S_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="78.000" routeLength="694.900000" waitingTime="21.000" waitingCount="1" stopTime="0.000" timeLoss="27.174" rerouteNo="0" devices="tripinfo_stop_follow emissions_stop_follow fcd_stop_follow" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="5160.845796" CO2_abs="239219.638807" HC_abs="27.854719" PMx_abs="3.670962" NOx_abs="92.144435" fuel_abs="76301.644787" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
