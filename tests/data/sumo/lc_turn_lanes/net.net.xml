<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="300.00,200.00" convBoundary="0.00,0.00,900.00,400.00" origBoundary="-300.00,-200.00,600.00,200.00" projParameter="!"/>

    <edge id="E" from="J" to="e1" priority="-1">
        <lane id="E_0" index="0" speed="13.89" length="200.00" shape="707.20,198.40 900.00,198.40"/>
    </edge>
    <edge id="N" from="J" to="n1" priority="-1">
        <lane id="N_0" index="0" speed="13.89" length="200.00" shape="701.60,204.00 701.60,400.00"/>
    </edge>
    <edge id="S" from="J" to="s1" priority="-1">
        <lane id="S_0" index="0" speed="13.89" length="200.00" shape="698.40,186.40 698.40,0.00"/>
    </edge>
    <edge id="U" from="u0" to="w0" priority="-1">
        <lane id="U_0" index="0" speed="13.89" length="300.00" shape="0.00,195.20 296.00,195.20"/>
        <lane id="U_1" index="1" speed="13.89" length="300.00" shape="0.00,198.40 296.00,198.40"/>
    </edge>
    <edge id="W" from="w0" to="J" priority="-1">
        <lane id="W_0" index="0" speed="13.89" length="400.00" shape="304.00,192.00 692.80,192.00"/>
        <lane id="W_1" index="1" speed="13.89" length="400.00" shape="304.00,195.20 692.80,195.20"/>
        <lane id="W_2" index="2" speed="13.89" length="400.00" shape="304.00,198.40 692.80,198.40"/>
    </edge>

    <junction id="J" type="priority" x="700.00" y="200.00" incLanes="W_0 W_1 W_2" intLanes="" shape="700.00,204.00 703.20,204.00 703.64,201.78 704.20,201.00 704.98,200.44 705.98,200.11 707.20,200.00 707.20,196.80 705.00,196.51 703.20,195.64 701.80,194.20 700.80,192.18 700.20,189.58 700.00,186.40 696.80,186.40 696.36,188.62 695.80,189.40 695.02,189.96 694.02,190.29 692.80,190.40 692.80,200.00 695.00,200.11 696.80,200.44 698.20,201.00 699.20,201.78 699.80,202.78">
        <request index="0" response="000" foes="000"/>
        <request index="1" response="000" foes="000"/>
        <request index="2" response="000" foes="000"/>
    </junction>
    <junction id="e1" type="dead_end" x="900.00" y="200.00" incLanes="E_0" intLanes="" shape="900.00,196.80 900.00,200.00"/>
    <junction id="n1" type="dead_end" x="700.00" y="400.00" incLanes="N_0" intLanes="" shape="703.20,400.00 700.00,400.00"/>
    <junction id="s1" type="dead_end" x="700.00" y="0.00" incLanes="S_0" intLanes="" shape="696.80,0.00 700.00,0.00"/>
    <junction id="u0" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,193.60"/>
    <junction id="w0" type="priority" x="300.00" y="200.00" incLanes="U_0 U_1" intLanes="" shape="304.00,200.00 304.00,190.40 300.97,191.23 299.03,192.77 297.79,193.36 296.00,193.60 296.00,200.00">
        <request index="0" response="000" foes="000"/>
        <request index="1" response="000" foes="000"/>
        <request index="2" response="000" foes="000"/>
    </junction>

    <connection from="U" to="W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="U" to="W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from="U" to="W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from="W" to="S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="W" to="E" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from="W" to="N" fromLane="2" toLane="0" dir="l" state="M"/>

</net>
