<?xml version="1.0" encoding="UTF-8"?>


<tripinfos xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tripinfo_file.xsd">
    <tripinfo id="h.0" depart="0.000" departLane="mid2_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="321.000" arrivalLane="out2_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="321.000" routeLength="224.900000" waitingTime="301.000" waitingCount="1" stopTime="0.000" timeLoss="304.279" rerouteNo="0" devices="tripinfo_h.0 emissions_h.0 fcd_h.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="50047.538400" CO2_abs="842262.195164" HC_abs="247.208023" PMx_abs="20.398758" NOx_abs="380.656775" fuel_abs="268660.136722" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.0" depart="0.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="341.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="341.000" routeLength="544.900000" waitingTime="301.000" waitingCount="1" stopTime="0.000" timeLoss="302.040" rerouteNo="0" devices="tripinfo_f.0 emissions_f.0 fcd_f.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="49595.676625" CO2_abs="876439.520024" HC_abs="245.265195" PMx_abs="20.282728" NOx_abs="388.513027" fuel_abs="279561.357600" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.0" depart="0.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="362.000" arrivalLane="out2_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="362.000" routeLength="424.900000" waitingTime="301.000" waitingCount="1" stopTime="0.000" timeLoss="302.040" rerouteNo="0" devices="tripinfo_g.0 emissions_g.0 fcd_g.0" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="49595.676625" CO2_abs="850732.391245" HC_abs="245.002738" PMx_abs="20.155705" NOx_abs="380.780201" fuel_abs="271361.835532" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.1" depart="8.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="447.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="439.000" routeLength="544.900000" waitingTime="393.000" waitingCount="2" stopTime="0.000" timeLoss="399.233" rerouteNo="0" devices="tripinfo_f.1 emissions_f.1 fcd_f.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="66050.798547" CO2_abs="1165175.544981" HC_abs="327.087044" PMx_abs="27.467847" NOx_abs="520.901729" fuel_abs="371660.095239" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.2" depart="16.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="448.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="432.000" routeLength="544.900000" waitingTime="387.000" waitingCount="2" stopTime="0.000" timeLoss="392.773" rerouteNo="0" devices="tripinfo_f.2 emissions_f.2 fcd_f.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="65062.131880" CO2_abs="1147090.199941" HC_abs="322.191517" PMx_abs="27.060466" NOx_abs="512.972079" fuel_abs="365891.350809" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.3" depart="24.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="450.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="426.000" routeLength="544.900000" waitingTime="380.000" waitingCount="2" stopTime="0.000" timeLoss="386.313" rerouteNo="0" devices="tripinfo_f.3 emissions_f.3 fcd_f.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="63908.687436" CO2_abs="1131054.156092" HC_abs="316.531766" PMx_abs="26.610208" NOx_abs="505.243952" fuel_abs="360776.206351" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.4" depart="32.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="452.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="420.000" routeLength="544.900000" waitingTime="374.000" waitingCount="2" stopTime="0.000" timeLoss="379.853" rerouteNo="0" devices="tripinfo_f.4 emissions_f.4 fcd_f.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="62920.020769" CO2_abs="1115305.822759" HC_abs="311.660099" PMx_abs="26.214374" NOx_abs="498.017285" fuel_abs="355752.873017" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.5" depart="40.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="453.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="413.000" routeLength="544.900000" waitingTime="367.000" waitingCount="2" stopTime="0.000" timeLoss="373.393" rerouteNo="0" devices="tripinfo_f.5 emissions_f.5 fcd_f.5" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="61766.576324" CO2_abs="1096932.767204" HC_abs="305.976488" PMx_abs="25.752569" NOx_abs="489.586174" fuel_abs="349892.317462" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.6" depart="48.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="455.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="407.000" routeLength="544.900000" waitingTime="361.000" waitingCount="2" stopTime="0.000" timeLoss="366.933" rerouteNo="0" devices="tripinfo_f.6 emissions_f.6 fcd_f.6" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="60777.909658" CO2_abs="1081184.433870" HC_abs="301.104821" PMx_abs="25.356735" NOx_abs="482.359507" fuel_abs="344868.984128" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.7" depart="56.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="456.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="400.000" routeLength="544.900000" waitingTime="354.000" waitingCount="2" stopTime="0.000" timeLoss="360.473" rerouteNo="0" devices="tripinfo_f.7 emissions_f.7 fcd_f.7" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="59624.465213" CO2_abs="1062811.378315" HC_abs="295.421210" PMx_abs="24.894930" NOx_abs="473.928396" fuel_abs="339008.428573" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.8" depart="64.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="458.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="394.000" routeLength="544.900000" waitingTime="348.000" waitingCount="2" stopTime="0.000" timeLoss="354.013" rerouteNo="0" devices="tripinfo_f.8 emissions_f.8 fcd_f.8" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="58635.798547" CO2_abs="1047063.044981" HC_abs="290.549544" PMx_abs="24.499097" NOx_abs="466.701729" fuel_abs="333985.095239" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="f.9" depart="72.000" departLane="in_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="459.000" arrivalLane="out_0" arrivalPos="200.000000" arrivalSpeed="13.890000" duration="387.000" routeLength="544.900000" waitingTime="341.000" waitingCount="2" stopTime="0.000" timeLoss="347.553" rerouteNo="0" devices="tripinfo_f.9 emissions_f.9 fcd_f.9" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="57482.354102" CO2_abs="1028689.989426" HC_abs="284.865933" PMx_abs="24.037291" NOx_abs="458.270618" fuel_abs="328124.539684" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="h.1" depart="2.000" departLane="mid2_0" departPos="5.100000" departSpeed="0.000000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="478.000" routeLength="132.349000" waitingTime="459.000" waitingCount="2" stopTime="0.000" timeLoss="467.472" rerouteNo="0" devices="tripinfo_h.1 emissions_h.1 fcd_h.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="77373.197328" CO2_abs="1282081.863606" HC_abs="382.321508" PMx_abs="31.775441" NOx_abs="585.413566" fuel_abs="408951.288790" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="h.2" depart="5.000" departLane="mid2_0" departPos="5.100000" departSpeed="0.000000" departDelay="1.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="475.000" routeLength="110.958000" waitingTime="459.000" waitingCount="2" stopTime="0.000" timeLoss="466.012" rerouteNo="0" devices="tripinfo_h.2 emissions_h.2 fcd_h.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="77225.400324" CO2_abs="1275748.893169" HC_abs="381.530362" PMx_abs="31.676003" NOx_abs="582.940403" fuel_abs="406931.317120" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="h.3" depart="7.000" departLane="mid2_0" departPos="5.100000" departSpeed="0.000000" departDelay="1.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="473.000" routeLength="89.567000" waitingTime="459.000" waitingCount="2" stopTime="0.000" timeLoss="465.552" rerouteNo="0" devices="tripinfo_h.3 emissions_h.3 fcd_h.3" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="77232.025663" CO2_abs="1268898.069824" HC_abs="381.427739" PMx_abs="31.577421" NOx_abs="580.281972" fuel_abs="404746.268874" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.1" depart="8.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="472.000" routeLength="246.769000" waitingTime="447.000" waitingCount="2" stopTime="0.000" timeLoss="453.234" rerouteNo="0" devices="tripinfo_g.1 emissions_g.1 fcd_g.1" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="74948.988129" CO2_abs="1255494.655061" HC_abs="370.407954" PMx_abs="30.776320" NOx_abs="570.475830" fuel_abs="400470.530529" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="h.4" depart="316.000" departLane="mid2_0" departPos="5.100000" departSpeed="0.000000" departDelay="308.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="164.000" routeLength="68.176000" waitingTime="155.000" waitingCount="1" stopTime="0.000" timeLoss="158.092" rerouteNo="0" devices="tripinfo_h.4 emissions_h.4 fcd_h.4" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="26538.772719" CO2_abs="455108.827168" HC_abs="131.519126" PMx_abs="11.204862" NOx_abs="207.382083" fuel_abs="145167.556913" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.2" depart="16.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="464.000" routeLength="225.378000" waitingTime="441.000" waitingCount="2" stopTime="0.000" timeLoss="446.774" rerouteNo="0" devices="tripinfo_g.2 emissions_g.2 fcd_g.2" vType="det" speedFactor="1.000000" vaporized="">
        <emissions CO_abs="73899.731725" CO2_abs="1231835.428273" HC_abs="365.104655" PMx_abs="30.272883" NOx_abs="560.315823" fuel_abs="392923.984547" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.3" depart="24.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="456.000" routeLength="204.881000" waitingTime="434.000" waitingCount="2" stopTime="0.000" timeLoss="440.250" rerouteNo="0" devices="tripinfo_g.3 emissions_g.3 fcd_g.3" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="72566.738625" CO2_abs="1202390.225370" HC_abs="358.335105" PMx_abs="29.570346" NOx_abs="547.037578" fuel_abs="383531.970111" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.4" depart="32.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="448.000" routeLength="186.984000" waitingTime="428.000" waitingCount="2" stopTime="0.000" timeLoss="433.538" rerouteNo="0" devices="tripinfo_g.4 emissions_g.4 fcd_g.4" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="71417.140539" CO2_abs="1175134.920368" HC_abs="352.485940" PMx_abs="28.967145" NOx_abs="535.092493" fuel_abs="374838.459098" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.5" depart="40.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="440.000" routeLength="171.687000" waitingTime="421.000" waitingCount="2" stopTime="0.000" timeLoss="426.640" rerouteNo="0" devices="tripinfo_g.5 emissions_g.5 fcd_g.5" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="70113.547822" CO2_abs="1149387.960238" HC_abs="345.942234" PMx_abs="28.349454" NOx_abs="523.426160" fuel_abs="366625.976678" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.6" depart="48.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="432.000" routeLength="158.990000" waitingTime="415.000" waitingCount="2" stopTime="0.000" timeLoss="419.554" rerouteNo="0" devices="tripinfo_g.6 emissions_g.6 fcd_g.6" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="68977.681942" CO2_abs="1125618.634010" HC_abs="340.241399" PMx_abs="27.821146" NOx_abs="512.990009" fuel_abs="359044.292525" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.7" depart="56.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="424.000" routeLength="148.893000" waitingTime="408.000" waitingCount="2" stopTime="0.000" timeLoss="412.281" rerouteNo="0" devices="tripinfo_g.7 emissions_g.7 fcd_g.7" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="67672.208982" CO2_abs="1103148.095416" HC_abs="333.768828" PMx_abs="27.268467" NOx_abs="502.730908" fuel_abs="351876.795124" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.8" depart="64.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="416.000" routeLength="141.392000" waitingTime="401.000" waitingCount="2" stopTime="0.000" timeLoss="404.821" rerouteNo="0" devices="tripinfo_g.8 emissions_g.8 fcd_g.8" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="66518.764538" CO2_abs="1082438.028153" HC_abs="328.061357" PMx_abs="26.795114" NOx_abs="493.596813" fuel_abs="345270.828472" electricity_abs="0"/>
    </tripinfo>
    <tripinfo id="g.9" depart="72.000" departLane="in2_0" departPos="5.100000" departSpeed="13.890000" departDelay="0.000" arrival="-1.000" arrivalLane="" arrivalPos="-1.000000" arrivalSpeed="-1.000000" duration="408.000" routeLength="133.891000" waitingTime="393.000" waitingCount="2" stopTime="0.000" timeLoss="397.361" rerouteNo="0" devices="tripinfo_g.9 emissions_g.9 fcd_g.9" vType="det" speedFactor="1.000000" vaporized="end">
        <emissions CO_abs="65200.542315" CO2_abs="1061440.250375" HC_abs="321.565802" PMx_abs="26.267336" NOx_abs="483.961257" fuel_abs="338573.050694" electricity_abs="0"/>
    </tripinfo>
</tripinfos>
