<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,50.00" convBoundary="0.00,0.00,550.00,50.00" origBoundary="0.00,-50.00,550.00,0.00" projParameter="!"/>

    <edge id="in" from="A" to="J" priority="-1">
        <lane id="in_0" index="0" speed="13.89" length="200.00" shape="0.00,48.40 200.00,48.40"/>
    </edge>
    <edge id="in2" from="A2" to="J2" priority="-1">
        <lane id="in2_0" index="0" speed="13.89" length="200.00" shape="0.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="mid" from="J" to="K" priority="-1">
        <lane id="mid_0" index="0" speed="13.89" length="150.00" shape="200.00,48.40 350.00,48.40"/>
    </edge>
    <edge id="mid2" from="J2" to="K2" priority="-1">
        <lane id="mid2_0" index="0" speed="13.89" length="30.00" shape="200.00,-1.60 230.00,-1.60"/>
    </edge>
    <edge id="out" from="K" to="B" priority="-1">
        <lane id="out_0" index="0" speed="13.89" length="200.00" shape="350.00,48.40 550.00,48.40"/>
    </edge>
    <edge id="out2" from="K2" to="B2" priority="-1">
        <lane id="out2_0" index="0" speed="13.89" length="200.00" shape="230.00,-1.60 430.00,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="J2" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="K2" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>

    <junction id="A" type="dead_end" x="0.00" y="50.00" incLanes="" intLanes="" shape="0.00,50.00 0.00,46.80"/>
    <junction id="A2" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="B" type="dead_end" x="550.00" y="50.00" incLanes="out_0" intLanes="" shape="550.00,46.80 550.00,50.00"/>
    <junction id="B2" type="dead_end" x="430.00" y="0.00" incLanes="out2_0" intLanes="" shape="430.00,-3.20 430.00,0.00"/>
    <junction id="J" type="traffic_light" x="200.00" y="50.00" incLanes="in_0" intLanes="" shape="200.00,50.00 200.00,46.80 200.00,50.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="J2" type="traffic_light" x="200.00" y="0.00" incLanes="in2_0" intLanes="" shape="200.00,0.00 200.00,-3.20 200.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="K" type="priority" x="350.00" y="50.00" incLanes="mid_0" intLanes="" shape="350.00,50.00 350.00,46.80 350.00,50.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="K2" type="traffic_light" x="230.00" y="0.00" incLanes="mid2_0" intLanes="" shape="230.00,0.00 230.00,-3.20 230.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="in" to="mid" fromLane="0" toLane="0" tl="J" linkIndex="0" dir="s" state="O"/>
    <connection from="in2" to="mid2" fromLane="0" toLane="0" tl="J2" linkIndex="0" dir="s" state="O"/>
    <connection from="mid" to="out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid2" to="out2" fromLane="0" toLane="0" tl="K2" linkIndex="0" dir="s" state="O"/>

</net>
