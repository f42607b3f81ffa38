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
    <tripinfo id="s.0" depart="5.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="100.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="95.000" routeLength="409.900000" waitingTime="59.000" waitingCount="1" stopTime="0.000" timeLoss="65.168" rerouteNo="0" devices="tripinfo_s.0 emissions_s.0 fcd_s.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="11422.401351" CO2_abs="289881.837399" HC_abs="58.207552" PMx_abs="5.935408" NOx_abs="123.150656" fuel_abs="92462.456193" electricity_abs="0"/>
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
    <tripinfo id="s.1" depart="9.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="128.000" routeLength="194.799000" waitingTime="107.000" waitingCount="2" stopTime="0.000" timeLoss="112.976" rerouteNo="0" devices="tripinfo_s.1 emissions_s.1 fcd_s.1" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="18924.354102" CO2_abs="353742.685038" HC_abs="94.250578" PMx_abs="8.299555" NOx_abs="158.153029" fuel_abs="112833.851160" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.2" depart="13.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="124.000" routeLength="187.298000" waitingTime="103.000" waitingCount="2" stopTime="0.000" timeLoss="109.516" rerouteNo="0" devices="tripinfo_s.2 emissions_s.2 fcd_s.2" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="18265.242991" CO2_abs="343243.796149" HC_abs="91.002800" PMx_abs="8.035666" NOx_abs="153.335252" fuel_abs="109484.962272" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.3" depart="17.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="120.000" routeLength="179.797000" waitingTime="100.000" waitingCount="2" stopTime="0.000" timeLoss="106.056" rerouteNo="0" devices="tripinfo_s.3 emissions_s.3 fcd_s.3" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="17770.909658" CO2_abs="333032.617775" HC_abs="88.543107" PMx_abs="7.826202" NOx_abs="149.018934" fuel_abs="106227.884508" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.4" depart="21.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="116.000" routeLength="172.296000" waitingTime="96.000" waitingCount="2" stopTime="0.000" timeLoss="102.596" rerouteNo="0" devices="tripinfo_s.4 emissions_s.4 fcd_s.4" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="17259.237134" CO2_abs="324649.411570" HC_abs="86.015405" PMx_abs="7.612810" NOx_abs="145.154539" fuel_abs="103553.859005" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.5" depart="25.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="112.000" routeLength="164.795000" waitingTime="93.000" waitingCount="2" stopTime="0.000" timeLoss="99.136" rerouteNo="0" devices="tripinfo_s.5 emissions_s.5 fcd_s.5" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="16617.465213" CO2_abs="312322.550512" HC_abs="82.835636" PMx_abs="7.352849" NOx_abs="139.884839" fuel_abs="99621.917855" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.6" depart="29.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="108.000" routeLength="157.294000" waitingTime="89.000" waitingCount="2" stopTime="0.000" timeLoss="95.676" rerouteNo="0" devices="tripinfo_s.6 emissions_s.6 fcd_s.6" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="16118.100001" CO2_abs="303295.052886" HC_abs="80.349289" PMx_abs="7.138898" NOx_abs="135.731036" fuel_abs="96742.399303" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.7" depart="33.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="104.000" routeLength="149.793000" waitingTime="86.000" waitingCount="2" stopTime="0.000" timeLoss="92.216" rerouteNo="0" devices="tripinfo_s.7 emissions_s.7 fcd_s.7" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="15464.020769" CO2_abs="291612.483250" HC_abs="77.128165" PMx_abs="6.879496" NOx_abs="130.750743" fuel_abs="93015.951203" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.8" depart="37.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="100.000" routeLength="142.292000" waitingTime="83.000" waitingCount="2" stopTime="0.000" timeLoss="88.756" rerouteNo="0" devices="tripinfo_s.8 emissions_s.8 fcd_s.8" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="14969.687436" CO2_abs="281401.304876" HC_abs="74.668472" PMx_abs="6.670032" NOx_abs="126.434426" fuel_abs="89758.873439" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.9" depart="41.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="96.000" routeLength="134.791000" waitingTime="79.000" waitingCount="2" stopTime="0.000" timeLoss="85.296" rerouteNo="0" devices="tripinfo_s.9 emissions_s.9 fcd_s.9" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="14310.576324" CO2_abs="270902.415987" HC_abs="71.420694" PMx_abs="6.406143" NOx_abs="121.616648" fuel_abs="86409.984550" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.10" depart="45.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="92.000" routeLength="127.290000" waitingTime="76.000" waitingCount="2" stopTime="0.000" timeLoss="81.836" rerouteNo="0" devices="tripinfo_s.10 emissions_s.10 fcd_s.10" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="13816.242991" CO2_abs="260691.237613" HC_abs="68.961001" PMx_abs="6.196678" NOx_abs="117.300331" fuel_abs="83152.906786" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.11" depart="49.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="88.000" routeLength="119.789000" waitingTime="72.000" waitingCount="2" stopTime="0.000" timeLoss="78.376" rerouteNo="0" devices="tripinfo_s.11 emissions_s.11 fcd_s.11" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="13157.131880" CO2_abs="250192.348724" HC_abs="65.713223" PMx_abs="5.932790" NOx_abs="112.482553" fuel_abs="79804.017897" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.12" depart="53.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="84.000" routeLength="112.288000" waitingTime="69.000" waitingCount="2" stopTime="0.000" timeLoss="74.916" rerouteNo="0" devices="tripinfo_s.12 emissions_s.12 fcd_s.12" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="12662.798547" CO2_abs="239981.170350" HC_abs="63.253530" PMx_abs="5.723325" NOx_abs="108.166235" fuel_abs="76546.940134" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.13" depart="57.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="80.000" routeLength="104.787000" waitingTime="65.000" waitingCount="2" stopTime="0.000" timeLoss="71.456" rerouteNo="0" devices="tripinfo_s.13 emissions_s.13 fcd_s.13" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="12003.687436" CO2_abs="229482.281461" HC_abs="60.005752" PMx_abs="5.459436" NOx_abs="103.348458" fuel_abs="73198.051245" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.14" depart="61.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="76.000" routeLength="97.286000" waitingTime="62.000" waitingCount="2" stopTime="0.000" timeLoss="67.996" rerouteNo="0" devices="tripinfo_s.14 emissions_s.14 fcd_s.14" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="11509.354102" CO2_abs="219271.103087" HC_abs="57.546059" PMx_abs="5.249972" NOx_abs="99.032140" fuel_abs="69940.973481" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.15" depart="65.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="72.000" routeLength="89.785000" waitingTime="58.000" waitingCount="2" stopTime="0.000" timeLoss="64.536" rerouteNo="0" devices="tripinfo_s.15 emissions_s.15 fcd_s.15" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="10850.242991" CO2_abs="208772.214199" HC_abs="54.298281" PMx_abs="4.986083" NOx_abs="94.214362" fuel_abs="66592.084592" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.16" depart="69.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="68.000" routeLength="82.284000" waitingTime="55.000" waitingCount="2" stopTime="0.000" timeLoss="61.076" rerouteNo="0" devices="tripinfo_s.16 emissions_s.16 fcd_s.16" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="10355.909658" CO2_abs="198561.035825" HC_abs="51.838588" PMx_abs="4.776619" NOx_abs="89.898045" fuel_abs="63335.006828" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.17" depart="73.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="64.000" routeLength="74.783000" waitingTime="51.000" waitingCount="2" stopTime="0.000" timeLoss="57.616" rerouteNo="0" devices="tripinfo_s.17 emissions_s.17 fcd_s.17" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="9842.185906" CO2_abs="189997.543284" HC_abs="49.297095" PMx_abs="4.558992" NOx_abs="85.952280" fuel_abs="60603.479983" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.18" depart="77.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="60.000" routeLength="67.282000" waitingTime="48.000" waitingCount="2" stopTime="0.000" timeLoss="54.156" rerouteNo="0" devices="tripinfo_s.18 emissions_s.18 fcd_s.18" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="9142.173649" CO2_abs="174628.581162" HC_abs="45.748922" PMx_abs="4.219135" NOx_abs="79.243411" fuel_abs="55701.268917" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.19" depart="81.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="56.000" routeLength="59.781000" waitingTime="45.000" waitingCount="2" stopTime="0.000" timeLoss="50.696" rerouteNo="0" devices="tripinfo_s.19 emissions_s.19 fcd_s.19" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="8647.840315" CO2_abs="166754.414495" HC_abs="43.313089" PMx_abs="4.021218" NOx_abs="75.630078" fuel_abs="53189.602251" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.20" depart="85.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="52.000" routeLength="52.280000" waitingTime="41.000" waitingCount="2" stopTime="0.000" timeLoss="47.236" rerouteNo="0" devices="tripinfo_s.20 emissions_s.20 fcd_s.20" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="7842.845279" CO2_abs="148326.575598" HC_abs="39.203697" PMx_abs="3.554279" NOx_abs="67.127571" fuel_abs="47311.801529" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.21" depart="89.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="48.000" routeLength="44.779000" waitingTime="38.000" waitingCount="2" stopTime="0.000" timeLoss="43.776" rerouteNo="0" devices="tripinfo_s.21 emissions_s.21 fcd_s.21" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="7314.812538" CO2_abs="137306.203384" HC_abs="36.543306" PMx_abs="3.318609" NOx_abs="62.350514" fuel_abs="43796.628362" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.22" depart="93.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="44.000" routeLength="37.278000" waitingTime="34.000" waitingCount="2" stopTime="0.000" timeLoss="40.316" rerouteNo="0" devices="tripinfo_s.22 emissions_s.22 fcd_s.22" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="6746.478721" CO2_abs="125489.949879" HC_abs="33.672405" PMx_abs="3.019374" NOx_abs="56.900994" fuel_abs="40027.646034" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.7" depart="95.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="42.000" routeLength="569.490000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.7 emissions_m5.7 fcd_m5.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="95817.479996" HC_abs="0.978252" PMx_abs="0.473449" NOx_abs="28.822352" fuel_abs="30561.854979" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.23" depart="97.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="40.000" routeLength="29.777000" waitingTime="31.000" waitingCount="2" stopTime="0.000" timeLoss="36.856" rerouteNo="0" devices="tripinfo_s.23 emissions_s.23 fcd_s.23" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="6000.414049" CO2_abs="109760.342940" HC_abs="29.905883" PMx_abs="2.660918" NOx_abs="49.902729" fuel_abs="35010.398851" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.8" depart="100.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="37.000" routeLength="500.040000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.8 emissions_m5.8 fcd_m5.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="84132.421460" HC_abs="0.858953" PMx_abs="0.415711" NOx_abs="25.307431" fuel_abs="26834.799494" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.24" depart="101.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="36.000" routeLength="22.276000" waitingTime="28.000" waitingCount="2" stopTime="0.000" timeLoss="33.396" rerouteNo="0" devices="tripinfo_s.24 emissions_s.24 fcd_s.24" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="5439.582435" CO2_abs="97452.156625" HC_abs="27.057509" PMx_abs="2.354321" NOx_abs="44.251506" fuel_abs="31084.521323" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.25" depart="105.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="32.000" routeLength="14.775000" waitingTime="26.000" waitingCount="1" stopTime="0.000" timeLoss="29.936" rerouteNo="0" devices="tripinfo_s.25 emissions_s.25 fcd_s.25" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="4857.453898" CO2_abs="83935.042848" HC_abs="24.089816" PMx_abs="2.054689" NOx_abs="38.253371" fuel_abs="26773.020401" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.9" depart="105.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="32.000" routeLength="430.590000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.9 emissions_m5.9 fcd_m5.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="72447.362924" HC_abs="0.739654" PMx_abs="0.357974" NOx_abs="21.792510" fuel_abs="23107.744009" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.26" depart="109.000" departLane="c_in_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="28.000" routeLength="7.274000" waitingTime="25.000" waitingCount="1" stopTime="0.000" timeLoss="26.476" rerouteNo="0" devices="tripinfo_s.26 emissions_s.26 fcd_s.26" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="4400.198974" CO2_abs="74177.860236" HC_abs="21.778550" PMx_abs="1.831166" NOx_abs="33.882910" fuel_abs="23660.794235" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.10" depart="110.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="27.000" routeLength="361.140000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.10 emissions_m5.10 fcd_m5.10" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="60762.304388" HC_abs="0.620355" PMx_abs="0.300236" NOx_abs="18.277589" fuel_abs="19380.688523" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m5.11" depart="115.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="22.000" routeLength="291.690000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m5.11 emissions_m5.11 fcd_m5.11" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="49077.245852" HC_abs="0.501056" PMx_abs="0.242498" NOx_abs="14.762668" fuel_abs="15653.633038" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m7.0" depart="120.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="17.000" routeLength="222.240000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m7.0 emissions_m7.0 fcd_m7.0" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="37392.187316" HC_abs="0.381757" PMx_abs="0.184761" NOx_abs="11.247747" fuel_abs="11926.577553" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m7.1" depart="127.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="10.000" routeLength="125.010000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m7.1 emissions_m7.1 fcd_m7.1" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="21033.105365" HC_abs="0.214738" PMx_abs="0.103928" NOx_abs="6.326858" fuel_abs="6708.699874" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m7.2" depart="134.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="3.000" routeLength="27.780000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m7.2 emissions_m7.2 fcd_m7.2" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="0" CO2_abs="4674.023414" HC_abs="0.047720" PMx_abs="0.023095" NOx_abs="1.405968" fuel_abs="1490.822194" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
