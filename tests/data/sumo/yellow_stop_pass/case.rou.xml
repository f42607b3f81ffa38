<routes>
    <vType id="det" sigma="0" speedDev="0"/>
    <vehicle id="stop" type="det" depart="0" departPos="base" departSpeed="0"><route edges="S_in S_out"/></vehicle>
    <vehicle id="pass" type="det" depart="0" departPos="base" departSpeed="0"><route edges="P_in P_out"/></vehicle>
    <vehicle id="red" type="det" depart="0" departPos="base" departSpeed="0"><route edges="R_in R_out"/></vehicle>
    <vehicle id="y_14.6" type="det" depart="0" departPos="360.390000" departSpeed="13.89"><route edges="Y14p6_in Y14p6_out"/></vehicle>
    <vehicle id="y_14.67" type="det" depart="0" departPos="360.320000" departSpeed="13.89"><route edges="Y14p67_in Y14p67_out"/></vehicle>
    <vehicle id="y_15" type="det" depart="0" departPos="359.990000" departSpeed="13.89"><route edges="Y15_in Y15_out"/></vehicle>
    <vehicle id="y_15.67" type="det" depart="0" departPos="359.320000" departSpeed="13.89"><route edges="Y15p67_in Y15p67_out"/></vehicle>
    <vehicle id="y_30" type="det" depart="0" departPos="344.990000" departSpeed="13.89"><route edges="Y30_in Y30_out"/></vehicle>
    <vehicle id="r_3" type="det" depart="0" departPos="371.990000" departSpeed="13.89"><route edges="R3_in R3_out"/></vehicle>
    <vehicle id="r_5" type="det" depart="0" departPos="369.990000" departSpeed="13.89"><route edges="R5_in R5_out"/></vehicle>
    <vehicle id="r_14.6" type="det" depart="0" departPos="360.390000" departSpeed="13.89"><route edges="R14p6_in R14p6_out"/></vehicle>
    <vehicle id="r_15" type="det" depart="0" departPos="359.990000" departSpeed="13.89"><route edges="R15_in R15_out"/></vehicle>
    <vehicle id="stop_follow" type="det" depart="10" departPos="base" departSpeed="0"><route edges="S_in S_out"/></vehicle>
</routes>
