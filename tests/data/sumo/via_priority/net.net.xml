<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,520.00,0.00" origBoundary="0.00,0.00,520.00,0.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="8.00" length="12.50" shape="300.00,-1.60 300.00,-1.60"/>
    </edge>

    <edge id="in" from="W" to="J" priority="-1" length="300.00">
        <lane id="in_0" index="0" speed="13.89" length="300.00" shape="0.00,-1.60 300.00,-1.60"/>
    </edge>
    <edge id="out" from="J" to="E" priority="-1" length="220.00">
        <lane id="out_0" index="0" speed="13.89" length="220.00" shape="300.00,-1.60 520.00,-1.60"/>
    </edge>

    <junction id="E" type="dead_end" x="520.00" y="0.00" incLanes="out_0" intLanes="" shape="520.00,-3.20 520.00,0.00"/>
    <junction id="J" type="priority" x="300.00" y="0.00" incLanes="in_0" intLanes=":J_0_0" shape="300.00,0.00 300.00,-3.20 300.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>

    <connection from="in" to="out" fromLane="0" toLane="0" speed="8.00" length="12.50" via=":J_0_0" dir="s" state="M"/>

    <connection from=":J_0" to="out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
