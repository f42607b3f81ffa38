<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="pass" speed="0.000000" pos="5.100000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="360.390000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="359.990000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="371.990000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="369.990000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="5.100000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="5.100000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="360.390000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="360.320000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="359.990000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="359.320000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="344.990000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="pass" speed="2.600000" pos="7.700000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="374.280000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="373.880000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="385.880000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="383.880000" lane="R5_in_0"/>
        <vehicle id="red" speed="2.600000" pos="7.700000" lane="R_in_0"/>
        <vehicle id="stop" speed="2.600000" pos="7.700000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="374.280000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="374.210000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="373.880000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="373.210000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="358.880000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="pass" speed="5.200000" pos="12.900000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="388.170000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="387.770000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="399.770000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="397.770000" lane="R5_in_0"/>
        <vehicle id="red" speed="5.200000" pos="12.900000" lane="R_in_0"/>
        <vehicle id="stop" speed="5.200000" pos="12.900000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="388.170000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="388.100000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="387.770000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="387.100000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="372.770000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="pass" speed="7.800000" pos="20.700000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="402.060000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="401.660000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="413.660000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="411.660000" lane="R5_in_0"/>
        <vehicle id="red" speed="7.800000" pos="20.700000" lane="R_in_0"/>
        <vehicle id="stop" speed="7.800000" pos="20.700000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="402.060000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="401.990000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="401.660000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="400.990000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="386.660000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="pass" speed="10.400000" pos="31.100000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="415.950000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="415.550000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="427.550000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="425.550000" lane="R5_in_0"/>
        <vehicle id="red" speed="10.400000" pos="31.100000" lane="R_in_0"/>
        <vehicle id="stop" speed="10.400000" pos="31.100000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="415.950000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="415.880000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="415.550000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="414.880000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="400.550000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="pass" speed="13.000000" pos="44.100000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="429.840000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="429.440000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="441.440000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="439.440000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.000000" pos="44.100000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.000000" pos="44.100000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="429.840000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="429.770000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="429.440000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="428.770000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="414.440000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="pass" speed="13.890000" pos="57.990000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="443.730000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="443.330000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="455.330000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="453.330000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="57.990000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="57.990000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="443.730000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="443.660000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="443.330000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="442.660000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="428.330000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="pass" speed="13.890000" pos="71.880000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="457.620000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="457.220000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="469.220000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="467.220000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="71.880000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="71.880000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="457.620000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="457.550000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="457.220000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="456.550000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="442.220000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="pass" speed="13.890000" pos="85.770000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="471.510000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="471.110000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="483.110000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="481.110000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="85.770000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="85.770000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="471.510000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="471.440000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="471.110000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="470.440000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="456.110000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="pass" speed="13.890000" pos="99.660000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="13.890000" pos="485.400000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="13.890000" pos="485.000000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="13.890000" pos="497.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="13.890000" pos="495.000000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="99.660000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="99.660000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="485.400000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="485.330000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="13.890000" pos="485.000000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="484.330000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="470.000000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="pass" speed="13.890000" pos="113.550000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="9.033000" pos="494.433000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="9.389667" pos="494.389667" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="4.890000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="113.550000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="113.550000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="5.100000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="499.290000" lane="Y14p6_in_0"/>
        <vehicle id="y_14.67" speed="9.356333" pos="494.686333" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="9.389667" pos="494.389667" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="9.389667" pos="493.719667" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="13.890000" pos="483.890000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="pass" speed="13.890000" pos="127.440000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="4.533000" pos="498.966000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="4.889167" pos="499.278833" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="127.440000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="127.440000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="2.600000" pos="7.700000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="13.180000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="4.855833" pos="499.542167" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="4.889167" pos="499.278833" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="4.889667" pos="498.609333" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="9.536333" pos="493.426333" lane="Y30_in_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="pass" speed="13.890000" pos="141.330000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.033000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.388167" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="141.330000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="141.330000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="5.200000" pos="12.900000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="27.070000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.354833" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.388167" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.389667" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="5.036333" pos="498.462667" lane="Y30_in_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="pass" speed="13.890000" pos="155.220000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="155.220000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="155.220000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="7.800000" pos="20.700000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="40.960000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.536333" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="pass" speed="13.890000" pos="169.110000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="169.110000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="169.110000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="10.400000" pos="31.100000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="54.850000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="pass" speed="13.890000" pos="183.000000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="183.000000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="183.000000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.000000" pos="44.100000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="68.740000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="pass" speed="13.890000" pos="196.890000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="196.890000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="196.890000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="57.990000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="82.630000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="pass" speed="13.890000" pos="210.780000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="210.780000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="210.780000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="71.880000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="96.520000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="pass" speed="13.890000" pos="224.670000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="224.670000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="224.670000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="85.770000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="110.410000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="pass" speed="13.890000" pos="238.560000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="238.560000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="238.560000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="99.660000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="124.300000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="pass" speed="13.890000" pos="252.450000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="252.450000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="252.450000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="113.550000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="138.190000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="pass" speed="13.890000" pos="266.340000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="266.340000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="266.340000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="127.440000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="152.080000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="pass" speed="13.890000" pos="280.230000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="280.230000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="280.230000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="141.330000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="165.970000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="pass" speed="13.890000" pos="294.120000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="294.120000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="294.120000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="155.220000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="179.860000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="pass" speed="13.890000" pos="308.010000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="308.010000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="308.010000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="169.110000" lane="S_in_0"/>
        <vehicle id="y_14.6" speed="13.890000" pos="193.750000" lane="Y14p6_out_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="pass" speed="13.890000" pos="321.900000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="321.900000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="321.900000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="183.000000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="pass" speed="13.890000" pos="335.790000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="335.790000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="335.790000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="196.890000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="pass" speed="13.890000" pos="349.680000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="349.680000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="349.680000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="210.780000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="pass" speed="13.890000" pos="363.570000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="363.570000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="363.570000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="224.670000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="pass" speed="13.890000" pos="377.460000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="377.460000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="377.460000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="238.560000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="pass" speed="13.890000" pos="391.350000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="391.350000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="391.350000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="252.450000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="pass" speed="13.890000" pos="405.240000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="405.240000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="405.240000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="266.340000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="pass" speed="13.890000" pos="419.130000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="419.130000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="419.130000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="280.230000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="pass" speed="13.890000" pos="433.020000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="433.020000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="433.020000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="294.120000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="pass" speed="13.890000" pos="446.910000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="446.910000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="446.910000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="308.010000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="pass" speed="13.890000" pos="460.800000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="460.800000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="460.800000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="321.900000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="pass" speed="13.890000" pos="474.690000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="474.690000" lane="R_in_0"/>
        <vehicle id="stop" speed="13.890000" pos="474.690000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="335.790000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="pass" speed="13.890000" pos="488.580000" lane="P_in_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="13.890000" pos="488.580000" lane="R_in_0"/>
        <vehicle id="stop" speed="12.603000" pos="487.293000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="349.680000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="pass" speed="13.890000" pos="2.470000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="7.459500" pos="496.039500" lane="R_in_0"/>
        <vehicle id="stop" speed="8.103000" pos="495.396000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="363.570000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="pass" speed="13.890000" pos="16.360000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="2.959500" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="3.603000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="377.460000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="pass" speed="13.890000" pos="30.250000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="391.350000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="pass" speed="13.890000" pos="44.140000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="405.240000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="pass" speed="13.890000" pos="58.030000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="419.130000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="pass" speed="13.890000" pos="71.920000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="433.020000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="pass" speed="13.890000" pos="85.810000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="446.910000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="pass" speed="13.890000" pos="99.700000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="460.800000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="pass" speed="13.890000" pos="113.590000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="474.690000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="pass" speed="13.890000" pos="127.480000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="10.102667" pos="484.792667" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="pass" speed="13.890000" pos="141.370000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="5.602667" pos="490.395333" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="pass" speed="13.890000" pos="155.260000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="1.102667" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="pass" speed="13.890000" pos="169.150000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="pass" speed="13.890000" pos="183.040000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="pass" speed="13.890000" pos="196.930000" lane="P_out_0"/>
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="r_14.6" speed="0.000000" pos="498.999000" lane="R14p6_in_0"/>
        <vehicle id="r_15" speed="0.000000" pos="499.667000" lane="R15_in_0"/>
        <vehicle id="r_3" speed="0.000000" pos="500.000000" lane="R3_in_0"/>
        <vehicle id="r_5" speed="0.000000" pos="499.890000" lane="R5_in_0"/>
        <vehicle id="red" speed="0.000000" pos="498.999000" lane="R_in_0"/>
        <vehicle id="stop" speed="0.000000" pos="498.999000" lane="S_in_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="0.000000" pos="499.897000" lane="Y14p67_in_0"/>
        <vehicle id="y_15" speed="0.000000" pos="499.667000" lane="Y15_in_0"/>
        <vehicle id="y_15.67" speed="0.000000" pos="498.999000" lane="Y15p67_in_0"/>
        <vehicle id="y_30" speed="0.000000" pos="498.999000" lane="Y30_in_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="r_14.6" speed="2.600000" pos="1.599000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="2.600000" pos="2.267000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="2.600000" pos="2.600000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="2.600000" pos="2.490000" lane="R5_out_0"/>
        <vehicle id="red" speed="2.600000" pos="1.599000" lane="R_out_0"/>
        <vehicle id="stop" speed="2.600000" pos="1.599000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="0.000000" pos="491.498000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="2.600000" pos="2.497000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="2.600000" pos="2.267000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="2.600000" pos="1.599000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="2.600000" pos="1.599000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="r_14.6" speed="5.200000" pos="6.799000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="5.200000" pos="7.467000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="5.200000" pos="7.800000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="5.200000" pos="7.690000" lane="R5_out_0"/>
        <vehicle id="red" speed="5.200000" pos="6.799000" lane="R_out_0"/>
        <vehicle id="stop" speed="5.200000" pos="6.799000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="2.600000" pos="494.098000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="5.200000" pos="7.697000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="5.200000" pos="7.467000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="5.200000" pos="6.799000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="5.200000" pos="6.799000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="r_14.6" speed="7.800000" pos="14.599000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="7.800000" pos="15.267000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="7.800000" pos="15.600000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="7.800000" pos="15.490000" lane="R5_out_0"/>
        <vehicle id="red" speed="7.800000" pos="14.599000" lane="R_out_0"/>
        <vehicle id="stop" speed="7.800000" pos="14.599000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="5.200000" pos="499.298000" lane="S_in_0"/>
        <vehicle id="y_14.67" speed="7.800000" pos="15.497000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="7.800000" pos="15.267000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="7.800000" pos="14.599000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="7.800000" pos="14.599000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="r_14.6" speed="10.400000" pos="24.999000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="10.400000" pos="25.667000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="10.400000" pos="26.000000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="10.400000" pos="25.890000" lane="R5_out_0"/>
        <vehicle id="red" speed="10.400000" pos="24.999000" lane="R_out_0"/>
        <vehicle id="stop" speed="10.400000" pos="24.999000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="7.800000" pos="7.098000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="10.400000" pos="25.897000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="10.400000" pos="25.667000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="10.400000" pos="24.999000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="10.400000" pos="24.999000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="r_14.6" speed="13.000000" pos="37.999000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.000000" pos="38.667000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.000000" pos="39.000000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.000000" pos="38.890000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.000000" pos="37.999000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.000000" pos="37.999000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="10.400000" pos="17.498000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.000000" pos="38.897000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.000000" pos="38.667000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.000000" pos="37.999000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.000000" pos="37.999000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="r_14.6" speed="13.890000" pos="51.889000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="52.557000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="52.890000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="52.780000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="51.889000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="51.889000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.000000" pos="30.498000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="52.787000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="52.557000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="51.889000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="51.889000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="r_14.6" speed="13.890000" pos="65.779000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="66.447000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="66.780000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="66.670000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="65.779000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="65.779000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="44.388000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="66.677000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="66.447000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="65.779000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="65.779000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="r_14.6" speed="13.890000" pos="79.669000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="80.337000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="80.670000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="80.560000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="79.669000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="79.669000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="58.278000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="80.567000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="80.337000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="79.669000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="79.669000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="r_14.6" speed="13.890000" pos="93.559000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="94.227000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="94.560000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="94.450000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="93.559000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="93.559000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="72.168000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="94.457000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="94.227000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="93.559000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="93.559000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="r_14.6" speed="13.890000" pos="107.449000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="108.117000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="108.450000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="108.340000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="107.449000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="107.449000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="86.058000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="108.347000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="108.117000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="107.449000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="107.449000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="r_14.6" speed="13.890000" pos="121.339000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="122.007000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="122.340000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="122.230000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="121.339000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="121.339000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="99.948000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="122.237000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="122.007000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="121.339000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="121.339000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="r_14.6" speed="13.890000" pos="135.229000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="135.897000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="136.230000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="136.120000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="135.229000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="135.229000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="113.838000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="136.127000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="135.897000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="135.229000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="135.229000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="r_14.6" speed="13.890000" pos="149.119000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="149.787000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="150.120000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="150.010000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="149.119000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="149.119000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="127.728000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="150.017000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="149.787000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="149.119000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="149.119000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="r_14.6" speed="13.890000" pos="163.009000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="163.677000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="164.010000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="163.900000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="163.009000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="163.009000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="141.618000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="163.907000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="163.677000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="163.009000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="163.009000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="r_14.6" speed="13.890000" pos="176.899000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="177.567000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="177.900000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="177.790000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="176.899000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="176.899000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="155.508000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="177.797000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="177.567000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="176.899000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="176.899000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="r_14.6" speed="13.890000" pos="190.789000" lane="R14p6_out_0"/>
        <vehicle id="r_15" speed="13.890000" pos="191.457000" lane="R15_out_0"/>
        <vehicle id="r_3" speed="13.890000" pos="191.790000" lane="R3_out_0"/>
        <vehicle id="r_5" speed="13.890000" pos="191.680000" lane="R5_out_0"/>
        <vehicle id="red" speed="13.890000" pos="190.789000" lane="R_out_0"/>
        <vehicle id="stop" speed="13.890000" pos="190.789000" lane="S_out_0"/>
        <vehicle id="stop_follow" speed="13.890000" pos="169.398000" lane="S_out_0"/>
        <vehicle id="y_14.67" speed="13.890000" pos="191.687000" lane="Y14p67_out_0"/>
        <vehicle id="y_15" speed="13.890000" pos="191.457000" lane="Y15_out_0"/>
        <vehicle id="y_15.67" speed="13.890000" pos="190.789000" lane="Y15p67_out_0"/>
        <vehicle id="y_30" speed="13.890000" pos="190.789000" lane="Y30_out_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="stop_follow" speed="13.890000" pos="183.288000" lane="S_out_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="stop_follow" speed="13.890000" pos="197.178000" lane="S_out_0"/>
    </timestep>
    <timestep time="88.000"/>
    <timestep time="89.000"/>
    <timestep time="90.000"/>
    <timestep time="91.000"/>
    <timestep time="92.000"/>
    <timestep time="93.000"/>
    <timestep time="94.000"/>
    <timestep time="95.000"/>
    <timestep time="96.000"/>
    <timestep time="97.000"/>
    <timestep time="98.000"/>
    <timestep time="99.000"/>
    <timestep time="100.000"/>
    <timestep time="101.000"/>
    <timestep time="102.000"/>
    <timestep time="103.000"/>
    <timestep time="104.000"/>
    <timestep time="105.000"/>
    <timestep time="106.000"/>
    <timestep time="107.000"/>
    <timestep time="108.000"/>
    <timestep time="109.000"/>
    <timestep time="110.000"/>
    <timestep time="111.000"/>
    <timestep time="112.000"/>
    <timestep time="113.000"/>
    <timestep time="114.000"/>
    <timestep time="115.000"/>
    <timestep time="116.000"/>
    <timestep time="117.000"/>
    <timestep time="118.000"/>
    <timestep time="119.000"/>
    <timestep time="120.000"/>
    <timestep time="121.000"/>
    <timestep time="122.000"/>
    <timestep time="123.000"/>
    <timestep time="124.000"/>
    <timestep time="125.000"/>
    <timestep time="126.000"/>
    <timestep time="127.000"/>
    <timestep time="128.000"/>
    <timestep time="129.000"/>
    <timestep time="130.000"/>
    <timestep time="131.000"/>
    <timestep time="132.000"/>
    <timestep time="133.000"/>
    <timestep time="134.000"/>
    <timestep time="135.000"/>
    <timestep time="136.000"/>
    <timestep time="137.000"/>
    <timestep time="138.000"/>
    <timestep time="139.000"/>
    <timestep time="140.000"/>
    <timestep time="141.000"/>
    <timestep time="142.000"/>
    <timestep time="143.000"/>
    <timestep time="144.000"/>
    <timestep time="145.000"/>
    <timestep time="146.000"/>
    <timestep time="147.000"/>
    <timestep time="148.000"/>
    <timestep time="149.000"/>
</fcd-export>
