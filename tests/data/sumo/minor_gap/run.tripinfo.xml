<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="m3.0" depart="0.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="44.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.0 emissions_m3.0 fcd_m3.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.1" depart="3.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="47.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.1 emissions_m3.1 fcd_m3.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.2" depart="6.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="50.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.2 emissions_m3.2 fcd_m3.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.3" depart="9.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="53.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.3 emissions_m3.3 fcd_m3.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.4" depart="12.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="56.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.4 emissions_m3.4 fcd_m3.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.5" depart="15.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="59.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.5 emissions_m3.5 fcd_m3.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.6" depart="18.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="62.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.6 emissions_m3.6 fcd_m3.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.7" depart="21.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="65.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.7 emissions_m3.7 fcd_m3.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.8" depart="24.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="68.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.8 emissions_m3.8 fcd_m3.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.9" depart="27.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="71.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.9 emissions_m3.9 fcd_m3.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.10" depart="30.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="74.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.10 emissions_m3.10 fcd_m3.10" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.11" depart="33.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="77.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.11 emissions_m3.11 fcd_m3.11" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.12" depart="36.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="80.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.12 emissions_m3.12 fcd_m3.12" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.13" depart="39.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="83.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.13 emissions_m3.13 fcd_m3.13" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.14" depart="42.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="86.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.14 emissions_m3.14 fcd_m3.14" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.15" depart="45.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="89.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.15 emissions_m3.15 fcd_m3.15" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.16" depart="48.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="92.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.16 emissions_m3.16 fcd_m3.16" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.17" depart="51.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="95.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.17 emissions_m3.17 fcd_m3.17" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.18" depart="54.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="98.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.18 emissions_m3.18 fcd_m3.18" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m3.19" depart="57.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="101.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m3.19 emissions_m3.19 fcd_m3.19" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.0" depart="60.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="104.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.0 emissions_m5.0 fcd_m5.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.1" depart="65.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="109.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.1 emissions_m5.1 fcd_m5.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.2" depart="70.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="114.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.2 emissions_m5.2 fcd_m5.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.3" depart="75.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="119.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.3 emissions_m5.3 fcd_m5.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.4" depart="80.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="124.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.4 emissions_m5.4 fcd_m5.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.5" depart="85.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="129.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.5 emissions_m5.5 fcd_m5.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.6" depart="90.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="134.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.6 emissions_m5.6 fcd_m5.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.7" depart="95.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="139.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.7 emissions_m5.7 fcd_m5.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.0" depart="5.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="135.000" routeLength="194.799000" waitingTime="116.000" waitingCount="1" stopTime="0.000" timeLoss="119.976" rerouteNo="0" devices="tripinfo_s.0 emissions_s.0 fcd_s.0" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="19964.478453" CO2_abs="368473.873361" HC_abs="99.301181" PMx_abs="8.656980" NOx_abs="164.705296" fuel_abs="117532.833673" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.1" depart="9.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="131.000" routeLength="187.298000" waitingTime="113.000" waitingCount="1" stopTime="0.000" timeLoss="116.516" rerouteNo="0" devices="tripinfo_s.1 emissions_s.1 fcd_s.1" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="19470.145120" CO2_abs="358262.694987" HC_abs="96.841488" PMx_abs="8.447516" NOx_abs="160.388979" fuel_abs="114275.755910" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.2" depart="13.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="127.000" routeLength="179.797000" waitingTime="109.000" waitingCount="1" stopTime="0.000" timeLoss="113.056" rerouteNo="0" devices="tripinfo_s.2 emissions_s.2 fcd_s.2" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="18811.034009" CO2_abs="347763.806098" HC_abs="93.593710" PMx_abs="8.183627" NOx_abs="155.571201" fuel_abs="110926.867021" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.3" depart="17.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="123.000" routeLength="172.296000" waitingTime="106.000" waitingCount="1" stopTime="0.000" timeLoss="109.596" rerouteNo="0" devices="tripinfo_s.3 emissions_s.3 fcd_s.3" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="18316.700676" CO2_abs="337552.627724" HC_abs="91.134017" PMx_abs="7.974163" NOx_abs="151.254884" fuel_abs="107669.789257" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.4" depart="21.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="119.000" routeLength="164.795000" waitingTime="102.000" waitingCount="1" stopTime="0.000" timeLoss="106.136" rerouteNo="0" devices="tripinfo_s.4 emissions_s.4 fcd_s.4" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="17805.028152" CO2_abs="329169.421520" HC_abs="88.606315" PMx_abs="7.760771" NOx_abs="147.390489" fuel_abs="104995.763754" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.5" depart="25.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="115.000" routeLength="157.294000" waitingTime="99.000" waitingCount="1" stopTime="0.000" timeLoss="102.676" rerouteNo="0" devices="tripinfo_s.5 emissions_s.5 fcd_s.5" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="17163.256231" CO2_abs="316842.560462" HC_abs="85.426546" PMx_abs="7.500810" NOx_abs="142.120788" fuel_abs="101063.822604" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.6" depart="29.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="111.000" routeLength="149.793000" waitingTime="95.000" waitingCount="1" stopTime="0.000" timeLoss="99.216" rerouteNo="0" devices="tripinfo_s.6 emissions_s.6 fcd_s.6" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="16663.891019" CO2_abs="307815.062835" HC_abs="82.940199" PMx_abs="7.286859" NOx_abs="137.966986" fuel_abs="98184.304052" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.7" depart="33.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="107.000" routeLength="142.292000" waitingTime="92.000" waitingCount="1" stopTime="0.000" timeLoss="95.756" rerouteNo="0" devices="tripinfo_s.7 emissions_s.7 fcd_s.7" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="16009.811787" CO2_abs="296132.493199" HC_abs="79.719075" PMx_abs="7.027456" NOx_abs="132.986693" fuel_abs="94457.855952" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.8" depart="37.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="103.000" routeLength="134.791000" waitingTime="89.000" waitingCount="1" stopTime="0.000" timeLoss="92.296" rerouteNo="0" devices="tripinfo_s.8 emissions_s.8 fcd_s.8" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="15515.478453" CO2_abs="285921.314825" HC_abs="77.259382" PMx_abs="6.817992" NOx_abs="128.670375" fuel_abs="91200.778188" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.9" depart="41.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="99.000" routeLength="127.290000" waitingTime="85.000" waitingCount="1" stopTime="0.000" timeLoss="88.836" rerouteNo="0" devices="tripinfo_s.9 emissions_s.9 fcd_s.9" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="14856.367342" CO2_abs="275422.425936" HC_abs="74.011604" PMx_abs="6.554103" NOx_abs="123.852598" fuel_abs="87851.889299" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.10" depart="45.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="95.000" routeLength="119.789000" waitingTime="82.000" waitingCount="1" stopTime="0.000" timeLoss="85.376" rerouteNo="0" devices="tripinfo_s.10 emissions_s.10 fcd_s.10" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="14362.034009" CO2_abs="265211.247562" HC_abs="71.551911" PMx_abs="6.344639" NOx_abs="119.536280" fuel_abs="84594.811535" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.11" depart="49.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="91.000" routeLength="112.288000" waitingTime="78.000" waitingCount="1" stopTime="0.000" timeLoss="81.916" rerouteNo="0" devices="tripinfo_s.11 emissions_s.11 fcd_s.11" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="13702.922898" CO2_abs="254712.358673" HC_abs="68.304133" PMx_abs="6.080750" NOx_abs="114.718502" fuel_abs="81245.922647" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.12" depart="53.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="87.000" routeLength="104.787000" waitingTime="75.000" waitingCount="1" stopTime="0.000" timeLoss="78.456" rerouteNo="0" devices="tripinfo_s.12 emissions_s.12 fcd_s.12" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="13208.589565" CO2_abs="244501.180299" HC_abs="65.844440" PMx_abs="5.871286" NOx_abs="110.402185" fuel_abs="77988.844883" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.13" depart="57.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="83.000" routeLength="97.286000" waitingTime="71.000" waitingCount="1" stopTime="0.000" timeLoss="74.996" rerouteNo="0" devices="tripinfo_s.13 emissions_s.13 fcd_s.13" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="12549.478453" CO2_abs="234002.291411" HC_abs="62.596662" PMx_abs="5.607397" NOx_abs="105.584407" fuel_abs="74639.955994" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.14" depart="61.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="79.000" routeLength="89.785000" waitingTime="68.000" waitingCount="1" stopTime="0.000" timeLoss="71.536" rerouteNo="0" devices="tripinfo_s.14 emissions_s.14 fcd_s.14" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="12055.145120" CO2_abs="223791.113037" HC_abs="60.136969" PMx_abs="5.397933" NOx_abs="101.268089" fuel_abs="71382.878230" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.15" depart="65.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="75.000" routeLength="82.284000" waitingTime="64.000" waitingCount="1" stopTime="0.000" timeLoss="68.076" rerouteNo="0" devices="tripinfo_s.15 emissions_s.15 fcd_s.15" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="11396.034009" CO2_abs="213292.224148" HC_abs="56.889191" PMx_abs="5.134044" NOx_abs="96.450312" fuel_abs="68033.989341" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.16" depart="69.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="71.000" routeLength="74.783000" waitingTime="61.000" waitingCount="1" stopTime="0.000" timeLoss="64.616" rerouteNo="0" devices="tripinfo_s.16 emissions_s.16 fcd_s.16" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="10901.700676" CO2_abs="203081.045774" HC_abs="54.429498" PMx_abs="4.924580" NOx_abs="92.133994" fuel_abs="64776.911578" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.17" depart="73.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="67.000" routeLength="67.282000" waitingTime="57.000" waitingCount="1" stopTime="0.000" timeLoss="61.156" rerouteNo="0" devices="tripinfo_s.17 emissions_s.17 fcd_s.17" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="10387.976924" CO2_abs="194517.553234" HC_abs="51.888005" PMx_abs="4.706952" NOx_abs="88.188229" fuel_abs="62045.384732" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.18" depart="77.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="63.000" routeLength="59.781000" waitingTime="54.000" waitingCount="1" stopTime="0.000" timeLoss="57.696" rerouteNo="0" devices="tripinfo_s.18 emissions_s.18 fcd_s.18" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="9687.964667" CO2_abs="179148.591111" HC_abs="48.339832" PMx_abs="4.367096" NOx_abs="81.479361" fuel_abs="57143.173667" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.19" depart="81.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="59.000" routeLength="52.280000" waitingTime="51.000" waitingCount="1" stopTime="0.000" timeLoss="54.236" rerouteNo="0" devices="tripinfo_s.19 emissions_s.19 fcd_s.19" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="9193.631333" CO2_abs="171274.424444" HC_abs="45.903999" PMx_abs="4.169179" NOx_abs="77.866027" fuel_abs="54631.507000" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.20" depart="85.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="55.000" routeLength="44.779000" waitingTime="47.000" waitingCount="1" stopTime="0.000" timeLoss="50.776" rerouteNo="0" devices="tripinfo_s.20 emissions_s.20 fcd_s.20" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="8388.636297" CO2_abs="152846.585547" HC_abs="41.794607" PMx_abs="3.702239" NOx_abs="69.363520" fuel_abs="48753.706278" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.21" depart="89.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="51.000" routeLength="37.278000" waitingTime="44.000" waitingCount="1" stopTime="0.000" timeLoss="47.316" rerouteNo="0" devices="tripinfo_s.21 emissions_s.21 fcd_s.21" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="7860.603556" CO2_abs="141826.213333" HC_abs="39.134216" PMx_abs="3.466569" NOx_abs="64.586463" fuel_abs="45238.533111" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.22" depart="93.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="47.000" routeLength="29.777000" waitingTime="40.000" waitingCount="1" stopTime="0.000" timeLoss="43.856" rerouteNo="0" devices="tripinfo_s.22 emissions_s.22 fcd_s.22" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="7292.269739" CO2_abs="130009.959829" HC_abs="36.263315" PMx_abs="3.167334" NOx_abs="59.136943" fuel_abs="41469.550784" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.23" depart="97.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="43.000" routeLength="22.276000" waitingTime="37.000" waitingCount="1" stopTime="0.000" timeLoss="40.396" rerouteNo="0" devices="tripinfo_s.23 emissions_s.23 fcd_s.23" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="6546.205067" CO2_abs="114280.352889" HC_abs="32.496792" PMx_abs="2.808878" NOx_abs="52.138678" fuel_abs="36452.303600" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.8" depart="100.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="40.000" routeLength="541.710000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.8 emissions_m5.8 fcd_m5.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="91143.456582" HC_abs="0.930532" PMx_abs="0.450354" NOx_abs="27.416383" fuel_abs="29071.032785" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.24" depart="101.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="39.000" routeLength="14.775000" waitingTime="34.000" waitingCount="1" stopTime="0.000" timeLoss="36.936" rerouteNo="0" devices="tripinfo_s.24 emissions_s.24 fcd_s.24" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="5985.373453" CO2_abs="101972.166574" HC_abs="29.648419" PMx_abs="2.502282" NOx_abs="46.487455" fuel_abs="32526.426073" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.25" depart="105.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="35.000" routeLength="7.274000" waitingTime="32.000" waitingCount="1" stopTime="0.000" timeLoss="33.476" rerouteNo="0" devices="tripinfo_s.25 emissions_s.25 fcd_s.25" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="5553.643418" CO2_abs="92550.915792" HC_abs="27.462161" PMx_abs="2.292972" NOx_abs="42.314021" fuel_abs="29521.349791" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.9" depart="105.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="35.000" routeLength="472.260000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.9 emissions_m5.9 fcd_m5.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="79458.398046" HC_abs="0.811233" PMx_abs="0.392616" NOx_abs="23.901463" fuel_abs="25343.977300" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.10" depart="110.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="30.000" routeLength="402.810000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.10 emissions_m5.10 fcd_m5.10" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="67773.339509" HC_abs="0.691934" PMx_abs="0.334879" NOx_abs="20.386542" fuel_abs="21616.921815" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.11" depart="115.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="25.000" routeLength="333.360000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.11 emissions_m5.11 fcd_m5.11" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="56088.280973" HC_abs="0.572635" PMx_abs="0.277141" NOx_abs="16.871621" fuel_abs="17889.866329" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m7.0" depart="120.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="20.000" routeLength="263.910000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m7.0 emissions_m7.0 fcd_m7.0" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="44403.222437" HC_abs="0.453336" PMx_abs="0.219403" NOx_abs="13.356700" fuel_abs="14162.810844" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m7.1" depart="127.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="13.000" routeLength="166.680000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m7.1 emissions_m7.1 fcd_m7.1" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="28044.140487" HC_abs="0.286318" PMx_abs="0.138570" NOx_abs="8.435810" fuel_abs="8944.933165" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m7.2" depart="134.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="6.000" routeLength="69.450000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m7.2 emissions_m7.2 fcd_m7.2" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="11685.058536" HC_abs="0.119299" PMx_abs="0.057738" NOx_abs="3.514921" fuel_abs="3727.055485" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
