<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="f1.0" depart="0.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="243.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="12.080067" duration="243.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="14.822" rerouteNo="0" devices="tripinfo_f1.0 emissions_f1.0 fcd_f1.0" vType="DEFAULT_VEHTYPE" speedFactor="0.948300" vaporized="">
        <emissions CO_abs="4209.120353" CO2_abs="546952.428619" HC_abs="30.946696" PMx_abs="6.509073" NOx_abs="197.449503" fuel_abs="174453.971497" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.1" depart="3.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="2.000" arrival="244.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="13.934378" duration="241.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="39.719" rerouteNo="0" devices="tripinfo_f1.1 emissions_f1.1 fcd_f1.1" vType="DEFAULT_VEHTYPE" speedFactor="1.072100" vaporized="">
        <emissions CO_abs="5750.635306" CO2_abs="609522.330832" HC_abs="39.410899" PMx_abs="8.505173" NOx_abs="229.315060" fuel_abs="194410.188398" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.2" depart="6.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="4.000" arrival="246.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="15.838082" duration="240.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="53.894" rerouteNo="0" devices="tripinfo_f1.2 emissions_f1.2 fcd_f1.2" vType="DEFAULT_VEHTYPE" speedFactor="1.161800" vaporized="">
        <emissions CO_abs="7352.471132" CO2_abs="685848.743180" HC_abs="48.715706" PMx_abs="10.649075" NOx_abs="266.536937" fuel_abs="218754.095134" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.3" depart="9.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="6.000" arrival="270.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="12.042236" duration="261.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="16.270" rerouteNo="0" devices="tripinfo_f1.3 emissions_f1.3 fcd_f1.3" vType="DEFAULT_VEHTYPE" speedFactor="0.881200" vaporized="">
        <emissions CO_abs="5026.969765" CO2_abs="572159.710434" HC_abs="35.446430" PMx_abs="6.590992" NOx_abs="207.244397" fuel_abs="182494.553190" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.4" depart="12.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="8.000" arrival="272.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="12.837349" duration="260.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="28.135" rerouteNo="0" devices="tripinfo_f1.4 emissions_f1.4 fcd_f1.4" vType="DEFAULT_VEHTYPE" speedFactor="0.931200" vaporized="">
        <emissions CO_abs="7279.806125" CO2_abs="650752.162212" HC_abs="47.985650" PMx_abs="9.635690" NOx_abs="251.510916" fuel_abs="207560.617506" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.5" depart="15.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="10.000" arrival="274.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="14.672520" duration="259.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="59.516" rerouteNo="0" devices="tripinfo_f1.5 emissions_f1.5 fcd_f1.5" vType="DEFAULT_VEHTYPE" speedFactor="1.085000" vaporized="">
        <emissions CO_abs="8378.156896" CO2_abs="716052.107967" HC_abs="54.458970" PMx_abs="11.139196" NOx_abs="280.272710" fuel_abs="228387.938306" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.6" depart="18.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="12.000" arrival="275.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="13.272811" duration="257.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="47.592" rerouteNo="0" devices="tripinfo_f1.6 emissions_f1.6 fcd_f1.6" vType="DEFAULT_VEHTYPE" speedFactor="1.029700" vaporized="">
        <emissions CO_abs="9242.606062" CO2_abs="748256.567374" HC_abs="59.293316" PMx_abs="12.287869" NOx_abs="297.972149" fuel_abs="238659.192863" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.7" depart="21.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="14.000" arrival="277.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="14.724773" duration="256.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="65.142" rerouteNo="0" devices="tripinfo_f1.7 emissions_f1.7 fcd_f1.7" vType="DEFAULT_VEHTYPE" speedFactor="1.132100" vaporized="">
        <emissions CO_abs="10236.921454" CO2_abs="809964.683651" HC_abs="65.366661" PMx_abs="13.704913" NOx_abs="325.269345" fuel_abs="258340.923717" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.8" depart="24.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="16.000" arrival="284.000" arrivalLane="e_0" arrivalPos="3000.000000" arrivalSpeed="12.092565" duration="260.000" routeLength="2994.900000" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="15.294" rerouteNo="0" devices="tripinfo_f1.8 emissions_f1.8 fcd_f1.8" vType="DEFAULT_VEHTYPE" speedFactor="0.882500" vaporized="">
        <emissions CO_abs="5107.004530" CO2_abs="573090.722908" HC_abs="35.614620" PMx_abs="6.782998" NOx_abs="208.369165" fuel_abs="182791.372431" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.9" depart="27.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="18.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="273.000" routeLength="2994.690416" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="16.821" rerouteNo="0" devices="tripinfo_f1.9 emissions_f1.9 fcd_f1.9" vType="DEFAULT_VEHTYPE" speedFactor="0.844900" vaporized="">
        <emissions CO_abs="5572.250072" CO2_abs="573664.821882" HC_abs="38.178501" PMx_abs="6.672760" NOx_abs="209.381127" fuel_abs="182974.821702" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.10" depart="29.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="19.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="271.000" routeLength="2974.933221" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="56.057" rerouteNo="0" devices="tripinfo_f1.10 emissions_f1.10 fcd_f1.10" vType="DEFAULT_VEHTYPE" speedFactor="1.001100" vaporized="">
        <emissions CO_abs="7169.850629" CO2_abs="628376.849674" HC_abs="46.875792" PMx_abs="8.738687" NOx_abs="239.582240" fuel_abs="200424.615723" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.11" depart="33.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="22.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="267.000" routeLength="2953.591613" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="52.204" rerouteNo="0" devices="tripinfo_f1.11 emissions_f1.11 fcd_f1.11" vType="DEFAULT_VEHTYPE" speedFactor="0.994600" vaporized="">
        <emissions CO_abs="8407.780469" CO2_abs="690173.362049" HC_abs="54.159931" PMx_abs="10.609604" NOx_abs="270.526751" fuel_abs="220134.096638" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.12" depart="36.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="24.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="264.000" routeLength="2787.636856" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="16.780" rerouteNo="0" devices="tripinfo_f1.12 emissions_f1.12 fcd_f1.12" vType="DEFAULT_VEHTYPE" speedFactor="0.815100" vaporized="">
        <emissions CO_abs="6057.288771" CO2_abs="560115.207643" HC_abs="40.196663" PMx_abs="6.688409" NOx_abs="206.460739" fuel_abs="178653.204078" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f1.13" depart="39.000" departLane="e_0" departPos="5.100000" departSpeed="0.000000" departDelay="26.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="261.000" routeLength="2766.609684" waitingTime="0.000" waitingCount="0" stopTime="0.000" timeLoss="88.795" rerouteNo="0" devices="tripinfo_f1.13 emissions_f1.13 fcd_f1.13" vType="DEFAULT_VEHTYPE" speedFactor="1.163400" vaporized="">
        <emissions CO_abs="7743.039212" CO2_abs="625314.266523" HC_abs="49.644311" PMx_abs="9.063044" NOx_abs="242.123124" fuel_abs="199447.649282" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
