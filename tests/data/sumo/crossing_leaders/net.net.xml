<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,200.00" convBoundary="0.00,0.00,600.00,400.00" origBoundary="0.00,-200.00,600.00,200.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="13.89" length="14.40" shape="298.40,207.20 298.40,192.80"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="13.89" length="11.20" shape="304.00,201.60 292.80,201.60"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" speed="13.89" length="11.20" shape="292.80,198.40 304.00,198.40"/>
    </edge>

    <edge id="c_in" from="N" to="J" priority="1" length="200.00">
        <lane id="c_in_0" index="0" speed="13.89" length="200.00" shape="298.40,400.00 298.40,207.20"/>
    </edge>
    <edge id="c_out" from="J" to="S" priority="1" length="200.00">
        <lane id="c_out_0" index="0" speed="13.89" length="200.00" shape="298.40,192.80 298.40,0.00"/>
    </edge>
    <edge id="e_in" from="E" to="J" priority="2" length="300.00">
        <lane id="e_in_0" index="0" speed="13.89" length="300.00" shape="600.00,201.60 304.00,201.60"/>
    </edge>
    <edge id="e_out" from="J" to="E" priority="2" length="300.00">
        <lane id="e_out_0" index="0" speed="13.89" length="300.00" shape="304.00,198.40 600.00,198.40"/>
    </edge>
    <edge id="w_in" from="W" to="J" priority="2" length="300.00">
        <lane id="w_in_0" index="0" speed="13.89" length="300.00" shape="0.00,198.40 292.80,198.40"/>
    </edge>
    <edge id="w_out" from="J" to="W" priority="2" length="300.00">
        <lane id="w_out_0" index="0" speed="13.89" length="300.00" shape="292.80,201.60 0.00,201.60"/>
    </edge>

    <junction id="E" type="dead_end" x="600.00" y="200.00" incLanes="e_out_0" intLanes="" shape="600.00,200.00 600.00,196.80 600.00,200.00"/>
    <junction id="J" type="priority" x="300.00" y="200.00" incLanes="c_in_0 e_in_0 w_in_0" intLanes=":J_0_0 :J_1_0 :J_2_0" shape="296.80,207.20 300.00,207.20 300.44,204.98 301.00,204.20 301.78,203.64 302.78,203.31 304.00,203.20 304.00,196.80 301.78,196.36 301.00,195.80 300.44,195.02 300.11,194.02 300.00,192.80 296.80,192.80 296.36,195.02 295.80,195.80 295.02,196.36 294.02,196.69 292.80,196.80 292.80,203.20 295.02,203.64 295.80,204.20 296.36,204.98 296.69,205.98">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="300.00" y="400.00" incLanes="" intLanes="" shape="300.00,400.00 296.80,400.00"/>
    <junction id="S" type="dead_end" x="300.00" y="0.00" incLanes="c_out_0" intLanes="" shape="296.80,0.00 300.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="200.00" incLanes="w_out_0" intLanes="" shape="0.00,200.00 0.00,203.20 0.00,200.00"/>

    <connection from="c_in" to="c_out" fromLane="0" toLane="0" via=":J_0_0" dir="s" state="m"/>
    <connection from="e_in" to="w_out" fromLane="0" toLane="0" via=":J_1_0" dir="s" state="M"/>
    <connection from="w_in" to="e_out" fromLane="0" toLane="0" via=":J_2_0" dir="s" state="M"/>

    <connection from=":J_0" to="c_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_1" to="w_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_2" to="e_out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
