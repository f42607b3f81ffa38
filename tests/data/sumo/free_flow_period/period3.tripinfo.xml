<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="f3.0" depart="0.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="244.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="12.853016" duration="244.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="15.872" rerouteNo="0" devices="tripinfo_f3.0 emissions_f3.0 fcd_f3.0" vType="DEFAULT_VEHTYPE" speedFactor="0.948300" vaporized="">
        <emissions CO_abs="4348.220725" CO2_abs="555620.602486" HC_abs="31.411932" PMx_abs="6.571783" NOx_abs="199.985362" fuel_abs="177218.827729" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f3.1" depart="3.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="245.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="13.399098" duration="242.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="40.844" rerouteNo="0" devices="tripinfo_f3.1 emissions_f3.1 fcd_f3.1" vType="DEFAULT_VEHTYPE" speedFactor="1.072100" vaporized="">
        <emissions CO_abs="5373.094595" CO2_abs="593259.135618" HC_abs="36.909455" PMx_abs="7.898136" NOx_abs="220.372185" fuel_abs="189223.219508" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f3.2" depart="6.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="247.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="15.516181" duration="241.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="55.015" rerouteNo="0" devices="tripinfo_f3.2 emissions_f3.2 fcd_f3.2" vType="DEFAULT_VEHTYPE" speedFactor="1.161800" vaporized="">
        <emissions CO_abs="7346.170921" CO2_abs="675835.199798" HC_abs="48.539541" PMx_abs="10.565840" NOx_abs="263.068744" fuel_abs="215560.222687" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f3.3" depart="9.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="270.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="11.237670" duration="261.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="15.725" rerouteNo="0" devices="tripinfo_f3.3 emissions_f3.3 fcd_f3.3" vType="DEFAULT_VEHTYPE" speedFactor="0.881200" vaporized="">
        <emissions CO_abs="5313.021582" CO2_abs="578238.965559" HC_abs="36.857109" PMx_abs="6.988785" NOx_abs="211.628676" fuel_abs="184433.341911" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f3.4" depart="12.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="272.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="11.676603" duration="260.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="27.633" rerouteNo="0" devices="tripinfo_f3.4 emissions_f3.4 fcd_f3.4" vType="DEFAULT_VEHTYPE" speedFactor="0.931200" vaporized="">
        <emissions CO_abs="7122.416255" CO2_abs="653422.179574" HC_abs="47.061042" PMx_abs="9.450061" NOx_abs="250.604886" fuel_abs="208412.392730" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f3.5" depart="15.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="273.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="14.251599" duration="258.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="59.026" rerouteNo="0" devices="tripinfo_f3.5 emissions_f3.5 fcd_f3.5" vType="DEFAULT_VEHTYPE" speedFactor="1.085000" vaporized="">
        <emissions CO_abs="8747.457281" CO2_abs="724541.925067" HC_abs="56.308893" PMx_abs="11.630964" NOx_abs="286.203596" fuel_abs="231095.541675" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f3.6" depart="18.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="275.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="14.041851" duration="257.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="47.018" rerouteNo="0" devices="tripinfo_f3.6 emissions_f3.6 fcd_f3.6" vType="DEFAULT_VEHTYPE" speedFactor="1.029700" vaporized="">
        <emissions CO_abs="8888.878046" CO2_abs="741431.389480" HC_abs="57.298106" PMx_abs="11.903350" NOx_abs="292.898106" fuel_abs="236482.468334" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f3.7" depart="21.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="276.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="15.641397" duration="255.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="64.487" rerouteNo="0" devices="tripinfo_f3.7 emissions_f3.7 fcd_f3.7" vType="DEFAULT_VEHTYPE" speedFactor="1.132100" vaporized="">
        <emissions CO_abs="9858.292843" CO2_abs="780703.753424" HC_abs="62.921778" PMx_abs="13.299131" NOx_abs="313.884489" fuel_abs="249007.955351" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f3.8" depart="24.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="285.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="10.990815" duration="261.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="16.256" rerouteNo="0" devices="tripinfo_f3.8 emissions_f3.8 fcd_f3.8" vType="DEFAULT_VEHTYPE" speedFactor="0.882500" vaporized="">
        <emissions CO_abs="5013.271242" CO2_abs="557024.829053" HC_abs="34.942700" PMx_abs="6.615724" NOx_abs="202.979544" fuel_abs="177667.022180" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f3.9" depart="27.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="299.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="11.599252" duration="272.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="16.625" rerouteNo="0" devices="tripinfo_f3.9 emissions_f3.9 fcd_f3.9" vType="DEFAULT_VEHTYPE" speedFactor="0.844900" vaporized="">
        <emissions CO_abs="5590.212494" CO2_abs="579631.995470" HC_abs="38.376144" PMx_abs="6.705618" NOx_abs="211.185074" fuel_abs="184878.131108" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
