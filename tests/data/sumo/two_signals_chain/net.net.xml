<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,650.00,0.00" origBoundary="0.00,0.00,650.00,0.00" projParameter="!"/>

    <edge id="AB" from="A" to="B" priority="-1">
        <lane id="AB_0" index="0" speed="13.89" length="300.00" shape="0.00,-1.60 300.00,-1.60"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="-1">
        <lane id="BC_0" index="0" speed="13.89" length="150.00" shape="300.00,-1.60 450.00,-1.60"/>
    </edge>
    <edge id="CD" from="C" to="D" priority="-1">
        <lane id="CD_0" index="0" speed="13.89" length="200.00" shape="450.00,-1.60 650.00,-1.60"/>
    </edge>

    <tlLogic id="B" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="B" type="traffic_light" x="300.00" y="0.00" incLanes="AB_0" intLanes="" shape="300.00,0.00 300.00,-3.20 300.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="C" type="traffic_light" x="450.00" y="0.00" incLanes="BC_0" intLanes="" shape="450.00,0.00 450.00,-3.20 450.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="D" type="dead_end" x="650.00" y="0.00" incLanes="CD_0" intLanes="" shape="650.00,-3.20 650.00,0.00"/>

    <connection from="AB" to="BC" fromLane="0" toLane="0" tl="B" linkIndex="0" dir="s" state="O"/>
    <connection from="BC" to="CD" fromLane="0" toLane="0" tl="C" linkIndex="0" dir="s" state="O"/>

</net>
