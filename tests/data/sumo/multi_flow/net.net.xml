<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,700.00,0.00" origBoundary="0.00,0.00,700.00,0.00" projParameter="!"/>

    <edge id="east" from="E" to="F" priority="-1">
        <lane id="east_0" index="0" speed="13.89" length="200.00" shape="500.00,-1.60 700.00,-1.60"/>
    </edge>
    <edge id="mid" from="M" to="E" priority="-1">
        <lane id="mid_0" index="0" speed="13.89" length="200.00" shape="300.00,-1.60 500.00,-1.60"/>
    </edge>
    <edge id="west" from="W" to="M" priority="-1">
        <lane id="west_0" index="0" speed="13.89" length="300.00" shape="0.00,-1.60 300.00,-1.60"/>
    </edge>

    <junction id="E" type="priority" x="500.00" y="0.00" incLanes="mid_0" intLanes="" shape="500.00,0.00 500.00,-3.20 500.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="F" type="dead_end" x="700.00" y="0.00" incLanes="east_0" intLanes="" shape="700.00,-3.20 700.00,0.00"/>
    <junction id="M" type="priority" x="300.00" y="0.00" incLanes="west_0" intLanes="" shape="300.00,0.00 300.00,-3.20 300.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>

    <connection from="mid" to="east" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="west" to="mid" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
