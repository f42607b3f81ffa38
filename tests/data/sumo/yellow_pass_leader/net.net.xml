<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1000.00,0.00" origBoundary="0.00,0.00,1000.00,0.00" projParameter="!"/>

    <edge id="AB" from="A" to="B" priority="-1">
        <lane id="AB_0" index="0" speed="16.67" length="400.00" shape="0.00,-1.60 400.00,-1.60"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="-1">
        <lane id="BC_0" index="0" speed="16.67" length="300.00" shape="400.00,-1.60 700.00,-1.60"/>
    </edge>
    <edge id="CD" from="C" to="D" priority="-1">
        <lane id="CD_0" index="0" speed="16.67" length="300.00" shape="700.00,-1.60 1000.00,-1.60"/>
    </edge>

    <tlLogic id="B" type="static" programID="0" offset="0">
        <phase duration="81" state="G"/>
        <phase duration="4"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="81" state="G"/>
        <phase duration="4"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="B" type="traffic_light" x="400.00" y="0.00" incLanes="AB_0" intLanes="" shape="400.00,0.00 400.00,-3.20 400.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="C" type="traffic_light" x="700.00" y="0.00" incLanes="BC_0" intLanes="" shape="700.00,0.00 700.00,-3.20 700.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="D" type="dead_end" x="1000.00" y="0.00" incLanes="CD_0" intLanes="" shape="1000.00,-3.20 1000.00,0.00"/>

    <connection from="AB" to="BC" fromLane="0" toLane="0" tl="B" linkIndex="0" dir="s" state="O"/>
    <connection from="BC" to="CD" fromLane="0" toLane="0" tl="C" linkIndex="0" dir="s" state="O"/>

</net>
