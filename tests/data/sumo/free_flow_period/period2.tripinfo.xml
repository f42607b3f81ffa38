<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="f2.0" depart="0.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="243.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="12.657717" duration="243.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="14.814" rerouteNo="0" devices="tripinfo_f2.0 emissions_f2.0 fcd_f2.0" vType="DEFAULT_VEHTYPE" speedFactor="0.948300" vaporized="">
        <emissions CO_abs="4251.323699" CO2_abs="544656.675462" HC_abs="30.787832" PMx_abs="6.494855" NOx_abs="196.396183" fuel_abs="173721.749545" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.1" depart="3.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="1.000" arrival="244.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="14.522458" duration="241.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="39.714" rerouteNo="0" devices="tripinfo_f2.1 emissions_f2.1 fcd_f2.1" vType="DEFAULT_VEHTYPE" speedFactor="1.072100" vaporized="">
        <emissions CO_abs="5983.091729" CO2_abs="609225.145567" HC_abs="40.480121" PMx_abs="8.751078" NOx_abs="231.311109" fuel_abs="194315.219343" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.2" depart="6.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="246.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="14.874588" duration="240.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="53.967" rerouteNo="0" devices="tripinfo_f2.2 emissions_f2.2 fcd_f2.2" vType="DEFAULT_VEHTYPE" speedFactor="1.161800" vaporized="">
        <emissions CO_abs="7319.781893" CO2_abs="663912.087789" HC_abs="48.233707" PMx_abs="10.553919" NOx_abs="259.769540" fuel_abs="211757.156788" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.3" depart="9.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="3.000" arrival="270.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="11.827514" duration="261.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="15.842" rerouteNo="0" devices="tripinfo_f2.3 emissions_f2.3 fcd_f2.3" vType="DEFAULT_VEHTYPE" speedFactor="0.881200" vaporized="">
        <emissions CO_abs="5156.666245" CO2_abs="558394.927145" HC_abs="35.781994" PMx_abs="6.759488" NOx_abs="204.727512" fuel_abs="178103.927182" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.4" depart="12.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="4.000" arrival="272.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="12.030261" duration="260.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="27.756" rerouteNo="0" devices="tripinfo_f2.4 emissions_f2.4 fcd_f2.4" vType="DEFAULT_VEHTYPE" speedFactor="0.931200" vaporized="">
        <emissions CO_abs="6692.265107" CO2_abs="630033.223568" HC_abs="44.698488" PMx_abs="8.899358" NOx_abs="240.297242" fuel_abs="200952.490963" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.5" depart="15.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="5.000" arrival="273.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="14.585423" duration="258.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="59.140" rerouteNo="0" devices="tripinfo_f2.5 emissions_f2.5 fcd_f2.5" vType="DEFAULT_VEHTYPE" speedFactor="1.085000" vaporized="">
        <emissions CO_abs="7976.917340" CO2_abs="686038.684964" HC_abs="51.838383" PMx_abs="10.589202" NOx_abs="267.901676" fuel_abs="218815.090145" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.6" depart="18.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="6.000" arrival="275.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="13.651954" duration="257.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="47.199" rerouteNo="0" devices="tripinfo_f2.6 emissions_f2.6 fcd_f2.6" vType="DEFAULT_VEHTYPE" speedFactor="1.029700" vaporized="">
        <emissions CO_abs="8462.153613" CO2_abs="695643.440672" HC_abs="54.551335" PMx_abs="11.283339" NOx_abs="275.968042" fuel_abs="221878.139766" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.7" depart="21.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="7.000" arrival="277.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="15.281247" duration="256.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="64.754" rerouteNo="0" devices="tripinfo_f2.7 emissions_f2.7 fcd_f2.7" vType="DEFAULT_VEHTYPE" speedFactor="1.132100" vaporized="">
        <emissions CO_abs="9443.776278" CO2_abs="749881.578131" HC_abs="60.264128" PMx_abs="12.661033" NOx_abs="300.705469" fuel_abs="239177.242177" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.8" depart="24.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="8.000" arrival="285.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="11.763828" duration="261.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="15.929" rerouteNo="0" devices="tripinfo_f2.8 emissions_f2.8 fcd_f2.8" vType="DEFAULT_VEHTYPE" speedFactor="0.882500" vaporized="">
        <emissions CO_abs="4682.055282" CO2_abs="559102.430356" HC_abs="33.478252" PMx_abs="6.203998" NOx_abs="200.588077" fuel_abs="178329.986409" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.9" depart="27.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="9.000" arrival="299.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="11.596721" duration="272.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="15.938" rerouteNo="0" devices="tripinfo_f2.9 emissions_f2.9 fcd_f2.9" vType="DEFAULT_VEHTYPE" speedFactor="0.844900" vaporized="">
        <emissions CO_abs="5429.742963" CO2_abs="572317.967947" HC_abs="37.516924" PMx_abs="6.561357" NOx_abs="208.185530" fuel_abs="182545.260606" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.10" depart="29.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="9.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="271.000" routeLength="2983.212930" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="55.462" rerouteNo="0" devices="tripinfo_f2.10 emissions_f2.10 fcd_f2.10" vType="DEFAULT_VEHTYPE" speedFactor="1.001100" vaporized="">
        <emissions CO_abs="7700.425802" CO2_abs="643384.491305" HC_abs="49.807547" PMx_abs="9.530486" NOx_abs="249.639309" fuel_abs="205210.910729" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f2.11" depart="33.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="11.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="267.000" routeLength="2962.421210" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="51.565" rerouteNo="0" devices="tripinfo_f2.11 emissions_f2.11 fcd_f2.11" vType="DEFAULT_VEHTYPE" speedFactor="0.994600" vaporized="">
        <emissions CO_abs="7887.808285" CO2_abs="659627.793055" HC_abs="51.032871" PMx_abs="10.007408" NOx_abs="257.369418" fuel_abs="210391.538947" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
