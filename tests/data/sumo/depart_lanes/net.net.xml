<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,600.00,200.00" origBoundary="0.00,0.00,600.00,200.00" projParameter="!"/>

    <edge id="a_in" from="A0" to="MA" priority="-1">
        <lane id="a_in_0" index="0" speed="13.89" length="300.00" shape="0.00,-8.00 300.00,-8.00"/>
        <lane id="a_in_1" index="1" speed="13.89" length="300.00" shape="0.00,-4.80 300.00,-4.80"/>
        <lane id="a_in_2" index="2" speed="13.89" length="300.00" shape="0.00,-1.60 300.00,-1.60"/>
    </edge>
    <edge id="a_out" from="MA" to="A1" priority="-1">
        <lane id="a_out_0" index="0" speed="13.89" length="300.00" shape="300.00,-8.00 600.00,-8.00"/>
        <lane id="a_out_1" index="1" speed="13.89" length="300.00" shape="300.00,-4.80 600.00,-4.80"/>
        <lane id="a_out_2" index="2" speed="13.89" length="300.00" shape="300.00,-1.60 600.00,-1.60"/>
    </edge>
    <edge id="b_in" from="B0" to="MB" priority="-1">
        <lane id="b_in_0" index="0" speed="13.89" length="300.00" shape="0.00,192.00 292.80,192.00"/>
        <lane id="b_in_1" index="1" speed="13.89" length="300.00" shape="0.00,195.20 292.80,195.20"/>
        <lane id="b_in_2" index="2" speed="13.89" length="300.00" shape="0.00,198.40 292.80,198.40"/>
    </edge>
    <edge id="b_out" from="MB" to="B1" priority="-1">
        <lane id="b_out_0" index="0" speed="13.89" length="300.00" shape="304.00,195.20 600.00,195.20"/>
        <lane id="b_out_1" index="1" speed="13.89" length="300.00" shape="304.00,198.40 600.00,198.40"/>
    </edge>
    <edge id="b_right" from="MB" to="BR" priority="-1">
        <lane id="b_right_0" index="0" speed="13.89" length="199.50" shape="298.40,186.40 298.40,0.50"/>
    </edge>

    <junction id="A0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>
    <junction id="A1" type="dead_end" x="600.00" y="0.00" incLanes="a_out_0 a_out_1 a_out_2" intLanes="" shape="600.00,-9.60 600.00,0.00"/>
    <junction id="B0" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,190.40"/>
    <junction id="B1" type="dead_end" x="600.00" y="200.00" incLanes="b_out_0 b_out_1" intLanes="" shape="600.00,193.60 600.00,200.00"/>
    <junction id="BR" type="dead_end" x="300.00" y="0.50" incLanes="b_right_0" intLanes="" shape="296.80,0.50 300.00,0.50"/>
    <junction id="MA" type="priority" x="300.00" y="0.00" incLanes="a_in_0 a_in_1 a_in_2" intLanes="" shape="300.00,0.00 300.00,-9.60 300.00,0.00">
        <request index="0" response="000" foes="000"/>
        <request index="1" response="000" foes="000"/>
        <request index="2" response="000" foes="000"/>
    </junction>
    <junction id="MB" type="priority" x="300.00" y="200.00" incLanes="b_in_0 b_in_1 b_in_2" intLanes="" shape="304.00,200.00 304.00,193.60 301.78,192.80 301.00,191.80 300.44,190.40 300.11,188.60 300.00,186.40 296.80,186.40 296.36,188.62 295.80,189.40 295.02,189.96 294.02,190.29 292.80,190.40 292.80,200.00">
        <request index="0" response="000" foes="000"/>
        <request index="1" response="000" foes="000"/>
        <request index="2" response="000" foes="000"/>
    </junction>

    <connection from="a_in" to="a_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a_in" to="a_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="a_in" to="a_out" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from="b_in" to="b_right" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="b_in" to="b_out" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from="b_in" to="b_out" fromLane="2" toLane="1" dir="s" state="M"/>

</net>
