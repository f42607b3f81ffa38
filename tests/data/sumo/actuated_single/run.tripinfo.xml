<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="v0" depart="0.000" departLane="WJ_0" departPos="300.000000" departSpeed="13.890000" departDelay="0.000" arrival="52.000" arrivalLane="JE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="52.000" routeLength="400.000000" waitingTime="19.000" waitingCount="1" stopTime="0.000" timeLoss="22.865" rerouteNo="0" devices="tripinfo_v0 emissions_v0 fcd_v0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="3981.034009" CO2_abs="148930.993414" HC_abs="20.900467" PMx_abs="2.430887" NOx_abs="58.418948" fuel_abs="47503.444574" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="v1" depart="10.000" departLane="WJ_0" departPos="77.060000" departSpeed="13.890000" departDelay="0.000" arrival="55.000" arrivalLane="JE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="45.000" routeLength="622.940000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_v1 emissions_v1 fcd_v1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="105165.526825" HC_abs="1.073691" PMx_abs="0.519639" NOx_abs="31.634289" fuel_abs="33543.499368" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="v2" depart="20.000" departLane="WJ_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="91.000" arrivalLane="JE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="71.000" routeLength="694.900000" waitingTime="15.000" waitingCount="1" stopTime="0.000" timeLoss="20.634" rerouteNo="0" devices="tripinfo_v2 emissions_v2 fcd_v2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="4172.179129" CO2_abs="221134.293766" HC_abs="22.959192" PMx_abs="3.263581" NOx_abs="84.214785" fuel_abs="70532.900357" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="v3" depart="24.000" departLane="WJ_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="93.000" arrivalLane="JE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="69.000" routeLength="694.900000" waitingTime="12.000" waitingCount="1" stopTime="0.000" timeLoss="18.174" rerouteNo="0" devices="tripinfo_v3 emissions_v3 fcd_v3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="3677.845796" CO2_abs="215597.138807" HC_abs="20.547219" PMx_abs="3.077212" NOx_abs="81.304435" fuel_abs="68766.644787" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="v4" depart="28.000" departLane="WJ_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="94.000" arrivalLane="JE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="66.000" routeLength="694.900000" waitingTime="10.000" waitingCount="1" stopTime="0.000" timeLoss="15.714" rerouteNo="0" devices="tripinfo_v4 emissions_v4 fcd_v4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="3348.290240" CO2_abs="208010.682655" HC_abs="18.899470" PMx_abs="2.933720" NOx_abs="78.192562" fuel_abs="66346.789246" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="v5" depart="32.000" departLane="WJ_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="96.000" arrivalLane="JE_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="64.000" routeLength="694.900000" waitingTime="7.000" waitingCount="1" stopTime="0.000" timeLoss="13.254" rerouteNo="0" devices="tripinfo_v5 emissions_v5 fcd_v5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="2853.956907" CO2_abs="202473.527696" HC_abs="16.487497" PMx_abs="2.747351" NOx_abs="75.282213" fuel_abs="64580.533676" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
