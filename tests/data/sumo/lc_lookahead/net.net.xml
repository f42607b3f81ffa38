<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,625.00,0.00" origBoundary="0.00,0.00,625.00,0.00" projParameter="!"/>

    <edge id="e0" from="n0" to="n1" priority="-1">
        <lane id="e0_0" index="0" speed="13.89" length="100.00" shape="0.00,-4.80 100.00,-4.80"/>
        <lane id="e0_1" index="1" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
    </edge>
    <edge id="e1" from="n1" to="n2" priority="-1">
        <lane id="e1_0" index="0" speed="13.89" length="25.00" shape="100.00,-4.80 125.00,-4.80"/>
        <lane id="e1_1" index="1" speed="13.89" length="25.00" shape="100.00,-1.60 125.00,-1.60"/>
    </edge>
    <edge id="e10" from="n10" to="n11" priority="-1">
        <lane id="e10_0" index="0" speed="13.89" length="300.00" shape="325.00,-4.80 625.00,-4.80"/>
        <lane id="e10_1" index="1" speed="13.89" length="300.00" shape="325.00,-1.60 625.00,-1.60"/>
    </edge>
    <edge id="e2" from="n2" to="n3" priority="-1">
        <lane id="e2_0" index="0" speed="13.89" length="25.00" shape="125.00,-4.80 150.00,-4.80"/>
        <lane id="e2_1" index="1" speed="13.89" length="25.00" shape="125.00,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="e3" from="n3" to="n4" priority="-1">
        <lane id="e3_0" index="0" speed="13.89" length="25.00" shape="150.00,-4.80 175.00,-4.80"/>
        <lane id="e3_1" index="1" speed="13.89" length="25.00" shape="150.00,-1.60 175.00,-1.60"/>
    </edge>
    <edge id="e4" from="n4" to="n5" priority="-1">
        <lane id="e4_0" index="0" speed="13.89" length="25.00" shape="175.00,-4.80 200.00,-4.80"/>
        <lane id="e4_1" index="1" speed="13.89" length="25.00" shape="175.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="e5" from="n5" to="n6" priority="-1">
        <lane id="e5_0" index="0" speed="13.89" length="25.00" shape="200.00,-4.80 225.00,-4.80"/>
        <lane id="e5_1" index="1" speed="13.89" length="25.00" shape="200.00,-1.60 225.00,-1.60"/>
    </edge>
    <edge id="e6" from="n6" to="n7" priority="-1">
        <lane id="e6_0" index="0" speed="13.89" length="25.00" shape="225.00,-4.80 250.00,-4.80"/>
        <lane id="e6_1" index="1" speed="13.89" length="25.00" shape="225.00,-1.60 250.00,-1.60"/>
    </edge>
    <edge id="e7" from="n7" to="n8" priority="-1">
        <lane id="e7_0" index="0" speed="13.89" length="25.00" shape="250.00,-4.80 275.00,-4.80"/>
        <lane id="e7_1" index="1" speed="13.89" length="25.00" shape="250.00,-1.60 275.00,-1.60"/>
    </edge>
    <edge id="e8" from="n8" to="n9" priority="-1">
        <lane id="e8_0" index="0" speed="13.89" length="25.00" shape="275.00,-4.80 300.00,-4.80"/>
        <lane id="e8_1" index="1" speed="13.89" length="25.00" shape="275.00,-1.60 300.00,-1.60"/>
    </edge>
    <edge id="e9" from="n9" to="n10" priority="-1">
        <lane id="e9_0" index="0" speed="13.89" length="25.00" shape="300.00,-4.80 325.00,-4.80"/>
        <lane id="e9_1" index="1" speed="13.89" length="25.00" shape="300.00,-1.60 325.00,-1.60"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>
    <junction id="n1" type="priority" x="100.00" y="0.00" incLanes="e0_0 e0_1" intLanes="" shape="100.00,0.00 100.00,-6.40 100.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n10" type="priority" x="325.00" y="0.00" incLanes="e9_0 e9_1" intLanes="" shape="325.00,0.00 325.00,-6.40 325.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="n11" type="dead_end" x="625.00" y="0.00" incLanes="e10_0 e10_1" intLanes="" shape="625.00,-6.40 625.00,0.00"/>
    <junction id="n2" type="priority" x="125.00" y="0.00" incLanes="e1_0 e1_1" intLanes="" shape="125.00,0.00 125.00,-6.40 125.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n3" type="priority" x="150.00" y="0.00" incLanes="e2_0 e2_1" intLanes="" shape="150.00,0.00 150.00,-6.40 150.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n4" type="priority" x="175.00" y="0.00" incLanes="e3_0 e3_1" intLanes="" shape="175.00,0.00 175.00,-6.40 175.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n5" type="priority" x="200.00" y="0.00" incLanes="e4_0 e4_1" intLanes="" shape="200.00,0.00 200.00,-6.40 200.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n6" type="priority" x="225.00" y="0.00" incLanes="e5_0 e5_1" intLanes="" shape="225.00,0.00 225.00,-6.40 225.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n7" type="priority" x="250.00" y="0.00" incLanes="e6_0 e6_1" intLanes="" shape="250.00,0.00 250.00,-6.40 250.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n8" type="priority" x="275.00" y="0.00" incLanes="e7_0 e7_1" intLanes="" shape="275.00,0.00 275.00,-6.40 275.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="n9" type="priority" x="300.00" y="0.00" incLanes="e8_0 e8_1" intLanes="" shape="300.00,0.00 300.00,-6.40 300.00,0.00">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>

    <connection from="e0" to="e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e0" to="e1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="e1" to="e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1" to="e2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="e2" to="e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e2" to="e3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="e3" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e3" to="e4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="e4" to="e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e4" to="e5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="e5" to="e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e5" to="e6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="e6" to="e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e6" to="e7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="e7" to="e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e7" to="e8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="e8" to="e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e8" to="e9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="e9" to="e10" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
