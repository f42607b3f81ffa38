<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,200.00" convBoundary="0.00,0.00,600.00,400.00" origBoundary="0.00,-200.00,600.00,200.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="13.89" length="15.00" shape="298.40,204.00 298.40,192.80"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="13.89" length="15.00" shape="292.80,198.40 304.00,198.40"/>
    </edge>

    <edge id="c_in" from="N" to="J" priority="1" length="200.00">
        <lane id="c_in_0" index="0" speed="13.89" length="200.00" shape="298.40,400.00 298.40,204.00"/>
    </edge>
    <edge id="c_out" from="J" to="S" priority="1" length="200.00">
        <lane id="c_out_0" index="0" speed="13.89" length="200.00" shape="298.40,192.80 298.40,0.00"/>
    </edge>
    <edge id="in" from="W" to="J" priority="2" length="300.00">
        <lane id="in_0" index="0" speed="13.89" length="300.00" shape="0.00,198.40 292.80,198.40"/>
    </edge>
    <edge id="out" from="J" to="E" priority="2" length="300.00">
        <lane id="out_0" index="0" speed="13.89" length="300.00" shape="304.00,198.40 600.00,198.40"/>
    </edge>

    <junction id="E" type="dead_end" x="600.00" y="200.00" incLanes="out_0" intLanes="" shape="600.00,196.80 600.00,200.00"/>
    <junction id="J" type="priority" x="300.00" y="200.00" incLanes="c_in_0 in_0" intLanes=":J_0_0 :J_1_0" shape="296.80,204.00 300.00,204.00 300.44,201.78 301.00,201.00 301.78,200.44 302.78,200.11 304.00,200.00 304.00,196.80 301.78,196.36 301.00,195.80 300.44,195.02 300.11,194.02 300.00,192.80 296.80,192.80 296.36,195.02 295.80,195.80 295.02,196.36 294.02,196.69 292.80,196.80 292.80,200.00 295.02,200.44 295.80,201.00 296.36,201.78 296.69,202.78">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="300.00" y="400.00" incLanes="" intLanes="" shape="300.00,400.00 296.80,400.00"/>
    <junction id="S" type="dead_end" x="300.00" y="0.00" incLanes="c_out_0" intLanes="" shape="296.80,0.00 300.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,196.80"/>

    <connection from="c_in" to="c_out" fromLane="0" toLane="0" speed="13.89" length="15.00" via=":J_0_0" dir="s" state="m"/>
    <connection from="in" to="out" fromLane="0" toLane="0" speed="13.89" length="15.00" via=":J_1_0" dir="s" state="M"/>

    <connection from=":J_0" to="c_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_1" to="out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
