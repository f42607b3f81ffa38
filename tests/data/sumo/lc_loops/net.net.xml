<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2500.00,200.00" origBoundary="0.00,0.00,2500.00,200.00" projParameter="!"/>

    <edge id="A" from="a0" to="a1" priority="-1">
        <lane id="A_0" index="0" speed="13.89" length="1500.00" shape="0.00,-4.80 1500.00,-4.80"/>
        <lane id="A_1" index="1" speed="13.89" length="1500.00" shape="0.00,-1.60 1500.00,-1.60"/>
    </edge>
    <edge id="F" from="f0" to="f1" priority="-1">
        <lane id="F_0" index="0" speed="25.00" length="2500.00" shape="0.00,195.20 2500.00,195.20"/>
        <lane id="F_1" index="1" speed="25.00" length="2500.00" shape="0.00,198.40 2500.00,198.40"/>
    </edge>

    <junction id="a0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>
    <junction id="a1" type="dead_end" x="1500.00" y="0.00" incLanes="A_0 A_1" intLanes="" shape="1500.00,-6.40 1500.00,0.00"/>
    <junction id="f0" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,193.60"/>
    <junction id="f1" type="dead_end" x="2500.00" y="200.00" incLanes="F_0 F_1" intLanes="" shape="2500.00,193.60 2500.00,200.00"/>

</net>
