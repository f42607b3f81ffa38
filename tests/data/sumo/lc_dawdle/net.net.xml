<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.00,0.00" origBoundary="0.00,0.00,2000.00,0.00" projParameter="!"/>

    <edge id="A" from="a0" to="a1" priority="-1">
        <lane id="A_0" index="0" speed="13.89" length="2000.00" shape="0.00,-4.80 2000.00,-4.80"/>
        <lane id="A_1" index="1" speed="13.89" length="2000.00" shape="0.00,-1.60 2000.00,-1.60"/>
    </edge>

    <junction id="a0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>
    <junction id="a1" type="dead_end" x="2000.00" y="0.00" incLanes="A_0 A_1" intLanes="" shape="2000.00,-6.40 2000.00,0.00"/>

</net>
