<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,700.00,0.00" origBoundary="0.00,0.00,700.00,0.00" projParameter="!"/>

    <edge id="JE" from="J" to="E" priority="-1">
        <lane id="JE_0" index="0" speed="13.89" length="200.00" shape="500.00,-1.60 700.00,-1.60"/>
    </edge>
    <edge id="WJ" from="W" to="J" priority="-1">
        <lane id="WJ_0" index="0" speed="13.89" length="500.00" shape="0.00,-1.60 500.00,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="700.00" y="0.00" incLanes="JE_0" intLanes="" shape="700.00,-3.20 700.00,0.00"/>
    <junction id="J" type="traffic_light" x="500.00" y="0.00" incLanes="WJ_0" intLanes="" shape="500.00,0.00 500.00,-3.20 500.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>

    <connection from="WJ" to="JE" fromLane="0" toLane="0" tl="J" linkIndex="0" dir="s" state="O"/>

</net>
