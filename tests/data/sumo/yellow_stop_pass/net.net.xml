<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,550.00" convBoundary="0.00,0.00,700.00,550.00" origBoundary="0.00,-550.00,700.00,0.00" projParameter="!"/>

    <edge id="P_in" from="P_a" to="P" priority="-1">
        <lane id="P_in_0" index="0" speed="13.89" length="500.00" shape="0.00,498.40 500.00,498.40"/>
    </edge>
    <edge id="P_out" from="P" to="P_c" priority="-1">
        <lane id="P_out_0" index="0" speed="13.89" length="200.00" shape="500.00,498.40 700.00,498.40"/>
    </edge>
    <edge id="R14p6_in" from="R14p6_a" to="R14p6" priority="-1">
        <lane id="R14p6_in_0" index="0" speed="13.89" length="500.00" shape="0.00,48.40 500.00,48.40"/>
    </edge>
    <edge id="R14p6_out" from="R14p6" to="R14p6_c" priority="-1">
        <lane id="R14p6_out_0" index="0" speed="13.89" length="200.00" shape="500.00,48.40 700.00,48.40"/>
    </edge>
    <edge id="R15_in" from="R15_a" to="R15" priority="-1">
        <lane id="R15_in_0" index="0" speed="13.89" length="500.00" shape="0.00,-1.60 500.00,-1.60"/>
    </edge>
    <edge id="R15_out" from="R15" to="R15_c" priority="-1">
        <lane id="R15_out_0" index="0" speed="13.89" length="200.00" shape="500.00,-1.60 700.00,-1.60"/>
    </edge>
    <edge id="R3_in" from="R3_a" to="R3" priority="-1">
        <lane id="R3_in_0" index="0" speed="13.89" length="500.00" shape="0.00,148.40 500.00,148.40"/>
    </edge>
    <edge id="R3_out" from="R3" to="R3_c" priority="-1">
        <lane id="R3_out_0" index="0" speed="13.89" length="200.00" shape="500.00,148.40 700.00,148.40"/>
    </edge>
    <edge id="R5_in" from="R5_a" to="R5" priority="-1">
        <lane id="R5_in_0" index="0" speed="13.89" length="500.00" shape="0.00,98.40 500.00,98.40"/>
    </edge>
    <edge id="R5_out" from="R5" to="R5_c" priority="-1">
        <lane id="R5_out_0" index="0" speed="13.89" length="200.00" shape="500.00,98.40 700.00,98.40"/>
    </edge>
    <edge id="R_in" from="R_a" to="R" priority="-1">
        <lane id="R_in_0" index="0" speed="13.89" length="500.00" shape="0.00,448.40 500.00,448.40"/>
    </edge>
    <edge id="R_out" from="R" to="R_c" priority="-1">
        <lane id="R_out_0" index="0" speed="13.89" length="200.00" shape="500.00,448.40 700.00,448.40"/>
    </edge>
    <edge id="S_in" from="S_a" to="S" priority="-1">
        <lane id="S_in_0" index="0" speed="13.89" length="500.00" shape="0.00,548.40 500.00,548.40"/>
    </edge>
    <edge id="S_out" from="S" to="S_c" priority="-1">
        <lane id="S_out_0" index="0" speed="13.89" length="200.00" shape="500.00,548.40 700.00,548.40"/>
    </edge>
    <edge id="Y14p67_in" from="Y14p67_a" to="Y14p67" priority="-1">
        <lane id="Y14p67_in_0" index="0" speed="13.89" length="500.00" shape="0.00,348.40 500.00,348.40"/>
    </edge>
    <edge id="Y14p67_out" from="Y14p67" to="Y14p67_c" priority="-1">
        <lane id="Y14p67_out_0" index="0" speed="13.89" length="200.00" shape="500.00,348.40 700.00,348.40"/>
    </edge>
    <edge id="Y14p6_in" from="Y14p6_a" to="Y14p6" priority="-1">
        <lane id="Y14p6_in_0" index="0" speed="13.89" length="500.00" shape="0.00,398.40 500.00,398.40"/>
    </edge>
    <edge id="Y14p6_out" from="Y14p6" to="Y14p6_c" priority="-1">
        <lane id="Y14p6_out_0" index="0" speed="13.89" length="200.00" shape="500.00,398.40 700.00,398.40"/>
    </edge>
    <edge id="Y15_in" from="Y15_a" to="Y15" priority="-1">
        <lane id="Y15_in_0" index="0" speed="13.89" length="500.00" shape="0.00,298.40 500.00,298.40"/>
    </edge>
    <edge id="Y15_out" from="Y15" to="Y15_c" priority="-1">
        <lane id="Y15_out_0" index="0" speed="13.89" length="200.00" shape="500.00,298.40 700.00,298.40"/>
    </edge>
    <edge id="Y15p67_in" from="Y15p67_a" to="Y15p67" priority="-1">
        <lane id="Y15p67_in_0" index="0" speed="13.89" length="500.00" shape="0.00,248.40 500.00,248.40"/>
    </edge>
    <edge id="Y15p67_out" from="Y15p67" to="Y15p67_c" priority="-1">
        <lane id="Y15p67_out_0" index="0" speed="13.89" length="200.00" shape="500.00,248.40 700.00,248.40"/>
    </edge>
    <edge id="Y30_in" from="Y30_a" to="Y30" priority="-1">
        <lane id="Y30_in_0" index="0" speed="13.89" length="500.00" shape="0.00,198.40 500.00,198.40"/>
    </edge>
    <edge id="Y30_out" from="Y30" to="Y30_c" priority="-1">
        <lane id="Y30_out_0" index="0" speed="13.89" length="200.00" shape="500.00,198.40 700.00,198.40"/>
    </edge>

    <tlLogic id="P" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="R" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="R14p6" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="R15" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="R3" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="R5" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="S" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="Y14p6" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="Y14p67" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="Y15" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="Y15p67" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="Y30" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>

    <junction id="P" type="traffic_light" x="500.00" y="500.00" incLanes="P_in_0" intLanes="" shape="500.00,500.00 500.00,496.80 500.00,500.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="P_a" type="dead_end" x="0.00" y="500.00" incLanes="" intLanes="" shape="0.00,500.00 0.00,496.80"/>
    <junction id="P_c" type="dead_end" x="700.00" y="500.00" incLanes="P_out_0" intLanes="" shape="700.00,496.80 700.00,500.00"/>
    <junction id="R" type="traffic_light" x="500.00" y="450.00" incLanes="R_in_0" intLanes="" shape="500.00,450.00 500.00,446.80 500.00,450.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="R14p6" type="traffic_light" x="500.00" y="50.00" incLanes="R14p6_in_0" intLanes="" shape="500.00,50.00 500.00,46.80 500.00,50.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="R14p6_a" type="dead_end" x="0.00" y="50.00" incLanes="" intLanes="" shape="0.00,50.00 0.00,46.80"/>
    <junction id="R14p6_c" type="dead_end" x="700.00" y="50.00" incLanes="R14p6_out_0" intLanes="" shape="700.00,46.80 700.00,50.00"/>
    <junction id="R15" type="traffic_light" x="500.00" y="0.00" incLanes="R15_in_0" intLanes="" shape="500.00,0.00 500.00,-3.20 500.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="R15_a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="R15_c" type="dead_end" x="700.00" y="0.00" incLanes="R15_out_0" intLanes="" shape="700.00,-3.20 700.00,0.00"/>
    <junction id="R3" type="traffic_light" x="500.00" y="150.00" incLanes="R3_in_0" intLanes="" shape="500.00,150.00 500.00,146.80 500.00,150.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="R3_a" type="dead_end" x="0.00" y="150.00" incLanes="" intLanes="" shape="0.00,150.00 0.00,146.80"/>
    <junction id="R3_c" type="dead_end" x="700.00" y="150.00" incLanes="R3_out_0" intLanes="" shape="700.00,146.80 700.00,150.00"/>
    <junction id="R5" type="traffic_light" x="500.00" y="100.00" incLanes="R5_in_0" intLanes="" shape="500.00,100.00 500.00,96.80 500.00,100.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="R5_a" type="dead_end" x="0.00" y="100.00" incLanes="" intLanes="" shape="0.00,100.00 0.00,96.80"/>
    <junction id="R5_c" type="dead_end" x="700.00" y="100.00" incLanes="R5_out_0" intLanes="" shape="700.00,96.80 700.00,100.00"/>
    <junction id="R_a" type="dead_end" x="0.00" y="450.00" incLanes="" intLanes="" shape="0.00,450.00 0.00,446.80"/>
    <junction id="R_c" type="dead_end" x="700.00" y="450.00" incLanes="R_out_0" intLanes="" shape="700.00,446.80 700.00,450.00"/>
    <junction id="S" type="traffic_light" x="500.00" y="550.00" incLanes="S_in_0" intLanes="" shape="500.00,550.00 500.00,546.80 500.00,550.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="S_a" type="dead_end" x="0.00" y="550.00" incLanes="" intLanes="" shape="0.00,550.00 0.00,546.80"/>
    <junction id="S_c" type="dead_end" x="700.00" y="550.00" incLanes="S_out_0" intLanes="" shape="700.00,546.80 700.00,550.00"/>
    <junction id="Y14p6" type="traffic_light" x="500.00" y="400.00" incLanes="Y14p6_in_0" intLanes="" shape="500.00,400.00 500.00,396.80 500.00,400.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="Y14p67" type="traffic_light" x="500.00" y="350.00" incLanes="Y14p67_in_0" intLanes="" shape="500.00,350.00 500.00,346.80 500.00,350.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="Y14p67_a" type="dead_end" x="0.00" y="350.00" incLanes="" intLanes="" shape="0.00,350.00 0.00,346.80"/>
    <junction id="Y14p67_c" type="dead_end" x="700.00" y="350.00" incLanes="Y14p67_out_0" intLanes="" shape="700.00,346.80 700.00,350.00"/>
    <junction id="Y14p6_a" type="dead_end" x="0.00" y="400.00" incLanes="" intLanes="" shape="0.00,400.00 0.00,396.80"/>
    <junction id="Y14p6_c" type="dead_end" x="700.00" y="400.00" incLanes="Y14p6_out_0" intLanes="" shape="700.00,396.80 700.00,400.00"/>
    <junction id="Y15" type="traffic_light" x="500.00" y="300.00" incLanes="Y15_in_0" intLanes="" shape="500.00,300.00 500.00,296.80 500.00,300.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="Y15_a" type="dead_end" x="0.00" y="300.00" incLanes="" intLanes="" shape="0.00,300.00 0.00,296.80"/>
    <junction id="Y15_c" type="dead_end" x="700.00" y="300.00" incLanes="Y15_out_0" intLanes="" shape="700.00,296.80 700.00,300.00"/>
    <junction id="Y15p67" type="traffic_light" x="500.00" y="250.00" incLanes="Y15p67_in_0" intLanes="" shape="500.00,250.00 500.00,246.80 500.00,250.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="Y15p67_a" type="dead_end" x="0.00" y="250.00" incLanes="" intLanes="" shape="0.00,250.00 0.00,246.80"/>
    <junction id="Y15p67_c" type="dead_end" x="700.00" y="250.00" incLanes="Y15p67_out_0" intLanes="" shape="700.00,246.80 700.00,250.00"/>
    <junction id="Y30" type="traffic_light" x="500.00" y="200.00" incLanes="Y30_in_0" intLanes="" shape="500.00,200.00 500.00,196.80 500.00,200.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="Y30_a" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,196.80"/>
    <junction id="Y30_c" type="dead_end" x="700.00" y="200.00" incLanes="Y30_out_0" intLanes="" shape="700.00,196.80 700.00,200.00"/>

    <connection from="P_in" to="P_out" fromLane="0" toLane="0" tl="P" linkIndex="0" dir="s" state="O"/>
    <connection from="R14p6_in" to="R14p6_out" fromLane="0" toLane="0" tl="R14p6" linkIndex="0" dir="s" state="O"/>
    <connection from="R15_in" to="R15_out" fromLane="0" toLane="0" tl="R15" linkIndex="0" dir="s" state="O"/>
    <connection from="R3_in" to="R3_out" fromLane="0" toLane="0" tl="R3" linkIndex="0" dir="s" state="O"/>
    <connection from="R5_in" to="R5_out" fromLane="0" toLane="0" tl="R5" linkIndex="0" dir="s" state="O"/>
    <connection from="R_in" to="R_out" fromLane="0" toLane="0" tl="R" linkIndex="0" dir="s" state="O"/>
    <connection from="S_in" to="S_out" fromLane="0" toLane="0" tl="S" linkIndex="0" dir="s" state="O"/>
    <connection from="Y14p67_in" to="Y14p67_out" fromLane="0" toLane="0" tl="Y14p67" linkIndex="0" dir="s" state="O"/>
    <connection from="Y14p6_in" to="Y14p6_out" fromLane="0" toLane="0" tl="Y14p6" linkIndex="0" dir="s" state="O"/>
    <connection from="Y15_in" to="Y15_out" fromLane="0" toLane="0" tl="Y15" linkIndex="0" dir="s" state="O"/>
    <connection from="Y15p67_in" to="Y15p67_out" fromLane="0" toLane="0" tl="Y15p67" linkIndex="0" dir="s" state="O"/>
    <connection from="Y30_in" to="Y30_out" fromLane="0" toLane="0" tl="Y30" linkIndex="0" dir="s" state="O"/>

</net>
