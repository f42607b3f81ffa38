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
    <tripinfo id="s.10" depart="50.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="82.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.10 emissions_s.10 fcd_s.10" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.11" depart="55.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="87.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.11 emissions_s.11 fcd_s.11" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.12" depart="60.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="92.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="32.000" routeLength="409.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="1.840" rerouteNo="0" devices="tripinfo_s.12 emissions_s.12 fcd_s.12" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="575.487466" CO2_abs="94169.614907" HC_abs="4.029946" PMx_abs="0.997427" NOx_abs="32.743105" fuel_abs="30035.989986" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.0" depart="60.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="104.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.0 emissions_m.0 fcd_m.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.1" depart="66.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="110.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.1 emissions_m.1 fcd_m.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.2" depart="72.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="116.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.2 emissions_m.2 fcd_m.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.3" depart="78.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="122.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.3 emissions_m.3 fcd_m.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.4" depart="84.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="128.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.4 emissions_m.4 fcd_m.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.5" depart="90.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="134.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.5 emissions_m.5 fcd_m.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.13" depart="65.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="137.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="72.000" routeLength="409.900000" waitingTime="38.000" waitingCount="1" stopTime="0.000" timeLoss="42.168" rerouteNo="0" devices="tripinfo_s.13 emissions_s.13 fcd_s.13" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="7264.186814" CO2_abs="202992.968056" HC_abs="37.073648" PMx_abs="3.740348" NOx_abs="82.842711" fuel_abs="64747.874796" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.6" depart="96.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="140.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.6 emissions_m.6 fcd_m.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.7" depart="102.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="146.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.7 emissions_m.7 fcd_m.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.8" depart="108.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="152.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.8 emissions_m.8 fcd_m.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.14" depart="70.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="154.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="84.000" routeLength="409.900000" waitingTime="48.000" waitingCount="2" stopTime="0.000" timeLoss="54.168" rerouteNo="0" devices="tripinfo_s.14 emissions_s.14 fcd_s.14" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="9202.465213" CO2_abs="236276.261242" HC_abs="46.727612" PMx_abs="4.591954" NOx_abs="98.338554" fuel_abs="75364.317602" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.15" depart="75.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="156.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="81.000" routeLength="409.900000" waitingTime="45.000" waitingCount="2" stopTime="0.000" timeLoss="50.852" rerouteNo="0" devices="tripinfo_s.15 emissions_s.15 fcd_s.15" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="8724.970435" CO2_abs="228223.824604" HC_abs="44.364210" PMx_abs="4.394880" NOx_abs="94.692863" fuel_abs="72795.797771" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.16" depart="80.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="158.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="78.000" routeLength="409.900000" waitingTime="41.000" waitingCount="2" stopTime="0.000" timeLoss="47.651" rerouteNo="0" devices="tripinfo_s.16 emissions_s.16 fcd_s.16" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="8100.308592" CO2_abs="220002.306188" HC_abs="41.295908" PMx_abs="4.150382" NOx_abs="90.642971" fuel_abs="70173.307075" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="m.9" depart="114.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="158.000" arrivalLane="out_0" arrivalPos="300.000000" arrivalSpeed="13.890000" duration="44.000" routeLength="609.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="0.000" rerouteNo="0" devices="tripinfo_m.9 emissions_m.9 fcd_m.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="0" CO2_abs="102828.515118" HC_abs="1.049831" PMx_abs="0.508092" NOx_abs="30.931304" fuel_abs="32798.088270" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.17" depart="85.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="160.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="75.000" routeLength="409.900000" waitingTime="38.000" waitingCount="2" stopTime="0.000" timeLoss="44.600" rerouteNo="0" devices="tripinfo_s.17 emissions_s.17 fcd_s.17" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="7640.381868" CO2_abs="211597.619079" HC_abs="39.031090" PMx_abs="3.951520" NOx_abs="86.925051" fuel_abs="67492.445597" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.18" depart="90.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="162.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="72.000" routeLength="409.900000" waitingTime="34.000" waitingCount="2" stopTime="0.000" timeLoss="41.575" rerouteNo="0" devices="tripinfo_s.18 emissions_s.18 fcd_s.18" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="7021.864602" CO2_abs="203085.302602" HC_abs="36.010782" PMx_abs="3.703464" NOx_abs="82.799445" fuel_abs="64777.209922" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.19" depart="95.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="164.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="69.000" routeLength="409.900000" waitingTime="31.000" waitingCount="2" stopTime="0.000" timeLoss="38.563" rerouteNo="0" devices="tripinfo_s.19 emissions_s.19 fcd_s.19" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="6570.459217" CO2_abs="194923.172527" HC_abs="33.790697" PMx_abs="3.511652" NOx_abs="79.209130" fuel_abs="62173.712086" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.20" depart="100.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="166.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="66.000" routeLength="409.900000" waitingTime="27.000" waitingCount="2" stopTime="0.000" timeLoss="35.556" rerouteNo="0" devices="tripinfo_s.20 emissions_s.20 fcd_s.20" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="5955.253225" CO2_abs="186497.678710" HC_abs="30.787557" PMx_abs="3.266126" NOx_abs="75.131007" fuel_abs="59486.168546" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.21" depart="105.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="168.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="63.000" routeLength="409.900000" waitingTime="24.000" waitingCount="2" stopTime="0.000" timeLoss="32.553" rerouteNo="0" devices="tripinfo_s.21 emissions_s.21 fcd_s.21" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="5505.266128" CO2_abs="178370.346001" HC_abs="28.574757" PMx_abs="3.075332" NOx_abs="71.560355" fuel_abs="56893.769357" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.22" depart="110.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="170.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="60.000" routeLength="409.900000" waitingTime="20.000" waitingCount="2" stopTime="0.000" timeLoss="29.552" rerouteNo="0" devices="tripinfo_s.22 emissions_s.22 fcd_s.22" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="4890.709944" CO2_abs="169960.097376" HC_abs="25.574934" PMx_abs="2.830253" NOx_abs="67.491043" fuel_abs="54211.088284" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="s.23" depart="115.000" departLane="c_in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="172.000" arrivalLane="c_out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="57.000" routeLength="409.900000" waitingTime="17.000" waitingCount="2" stopTime="0.000" timeLoss="26.551" rerouteNo="0" devices="tripinfo_s.23 emissions_s.23 fcd_s.23" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="4441.032917" CO2_abs="161839.848891" HC_abs="23.363711" PMx_abs="2.639667" NOx_abs="63.924541" fuel_abs="51620.948615" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
