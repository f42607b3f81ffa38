<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1100.00,0.00" origBoundary="0.00,0.00,1100.00,0.00" projParameter="!"/>

    <edge id="A" from="n0" to="n1" priority="-1">
        <lane id="A_0" index="0" speed="13.89" length="600.00" shape="0.00,-8.00 596.00,-8.00"/>
        <lane id="A_1" index="1" speed="13.89" length="600.00" shape="0.00,-4.80 596.00,-4.80"/>
        <lane id="A_2" index="2" speed="13.89" length="600.00" shape="0.00,-1.60 596.00,-1.60"/>
    </edge>
    <edge id="B" from="n1" to="n2" priority="-1">
        <lane id="B_0" index="0" speed="13.89" length="500.00" shape="604.00,-4.80 1100.00,-4.80"/>
        <lane id="B_1" index="1" speed="13.89" length="500.00" shape="604.00,-1.60 1100.00,-1.60"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>
    <junction id="n1" type="priority" x="600.00" y="0.00" incLanes="A_0 A_1 A_2" intLanes="" shape="604.00,0.00 604.00,-6.40 600.97,-7.23 599.03,-8.77 597.79,-9.36 596.00,-9.60 596.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n2" type="dead_end" x="1100.00" y="0.00" incLanes="B_0 B_1" intLanes="" shape="1100.00,-6.40 1100.00,0.00"/>

    <connection from="A" to="B" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from="A" to="B" fromLane="2" toLane="1" dir="s" state="M"/>

</net>
