<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="200.00,200.00" convBoundary="0.00,0.00,400.00,400.00" origBoundary="-200.00,-200.00,200.00,200.00" projParameter="!"/>

    <edge id="EX" from="E" to="X" priority="2">
        <lane id="EX_0" index="0" speed="13.89" length="200.00" shape="400.00,201.60 207.20,201.60"/>
    </edge>
    <edge id="NX" from="N" to="X" priority="1">
        <lane id="NX_0" index="0" speed="13.89" length="200.00" shape="198.40,400.00 198.40,207.20"/>
    </edge>
    <edge id="SX" from="S" to="X" priority="1">
        <lane id="SX_0" index="0" speed="13.89" length="200.00" shape="201.60,0.00 201.60,192.80"/>
    </edge>
    <edge id="WX" from="W" to="X" priority="2">
        <lane id="WX_0" index="0" speed="13.89" length="200.00" shape="0.00,198.40 192.80,198.40"/>
    </edge>
    <edge id="XE" from="X" to="E" priority="2">
        <lane id="XE_0" index="0" speed="13.89" length="200.00" shape="207.20,198.40 400.00,198.40"/>
    </edge>
    <edge id="XN" from="X" to="N" priority="1">
        <lane id="XN_0" index="0" speed="13.89" length="200.00" shape="201.60,207.20 201.60,400.00"/>
    </edge>
    <edge id="XS" from="X" to="S" priority="1">
        <lane id="XS_0" index="0" speed="13.89" length="200.00" shape="198.40,192.80 198.40,0.00"/>
    </edge>
    <edge id="XW" from="X" to="W" priority="2">
        <lane id="XW_0" index="0" speed="13.89" length="200.00" shape="192.80,201.60 0.00,201.60"/>
    </edge>

    <junction id="E" type="priority" x="400.00" y="200.00" incLanes="XE_0" intLanes="" shape="400.00,200.00 400.00,196.80 400.00,200.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="N" type="priority" x="200.00" y="400.00" incLanes="XN_0" intLanes="" shape="200.00,400.00 203.20,400.00 200.00,400.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="S" type="priority" x="200.00" y="0.00" incLanes="XS_0" intLanes="" shape="200.00,0.00 196.80,0.00 200.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="W" type="priority" x="0.00" y="200.00" incLanes="XW_0" intLanes="" shape="0.00,200.00 0.00,203.20 0.00,200.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="X" type="priority" x="200.00" y="200.00" incLanes="NX_0 EX_0 SX_0 WX_0" intLanes="" shape="196.80,207.20 203.20,207.20 203.64,204.98 204.20,204.20 204.98,203.64 205.98,203.31 207.20,203.20 207.20,196.80 204.98,196.36 204.20,195.80 203.64,195.02 203.31,194.02 203.20,192.80 196.80,192.80 196.36,195.02 195.80,195.80 195.02,196.36 194.02,196.69 192.80,196.80 192.80,203.20 195.02,203.64 195.80,204.20 196.36,204.98 196.69,205.98">
        <request index="0"  response="0000000000100000" foes="1000010000100000"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000"/>
        <request index="2"  response="0110001101100000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111"/>
        <request index="6"  response="0011000000000000" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100"/>
        <request index="10" response="0110000001100011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000000" foes="0000100001000010"/>
        <request index="13" response="0000000000000000" foes="0000011111000110"/>
        <request index="14" response="0000000000110000" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>

    <connection from="EX" to="XN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="EX" to="XW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EX" to="XS" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="EX" to="XE" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="NX" to="XW" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="NX" to="XS" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="NX" to="XE" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="NX" to="XN" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="SX" to="XE" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="SX" to="XN" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="SX" to="XW" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="SX" to="XS" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="WX" to="XS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="WX" to="XE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="WX" to="XN" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="WX" to="XW" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="XE" to="EX" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from="XN" to="NX" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from="XS" to="SX" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from="XW" to="WX" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
