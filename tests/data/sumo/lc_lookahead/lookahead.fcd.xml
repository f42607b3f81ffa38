<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="v" speed="13.8900000000" pos="5.1000000000" lane="e0_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="v" speed="13.8900000000" pos="18.9900000000" lane="e0_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="v" speed="13.8900000000" pos="32.8800000000" lane="e0_1"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="v" speed="13.8900000000" pos="46.7700000000" lane="e0_1"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="v" speed="13.8900000000" pos="60.6600000000" lane="e0_1"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="v" speed="13.8900000000" pos="74.5500000000" lane="e0_1"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="v" speed="13.8900000000" pos="88.4400000000" lane="e0_1"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="v" speed="13.8900000000" pos="2.3300000000" lane="e1_1"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="v" speed="13.8900000000" pos="16.2200000000" lane="e1_1"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="v" speed="13.8900000000" pos="5.1100000000" lane="e2_1"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="v" speed="13.8900000000" pos="19.0000000000" lane="e2_1"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="v" speed="13.8900000000" pos="7.8900000000" lane="e3_1"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="v" speed="13.8900000000" pos="21.7800000000" lane="e3_1"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="v" speed="13.8900000000" pos="10.6700000000" lane="e4_1"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="v" speed="13.8900000000" pos="24.5600000000" lane="e4_1"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="v" speed="13.8900000000" pos="13.4500000000" lane="e5_1"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="v" speed="13.8900000000" pos="2.3400000000" lane="e6_1"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="v" speed="13.8900000000" pos="16.2300000000" lane="e6_1"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="v" speed="13.8900000000" pos="5.1200000000" lane="e7_1"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="v" speed="13.8900000000" pos="19.0100000000" lane="e7_1"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="v" speed="13.8900000000" pos="7.9000000000" lane="e8_1"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="v" speed="13.8900000000" pos="21.7900000000" lane="e8_1"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="v" speed="13.8900000000" pos="10.6800000000" lane="e9_1"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="v" speed="13.8900000000" pos="24.5700000000" lane="e9_1"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="v" speed="13.8900000000" pos="13.4600000000" lane="e10_1"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="v" speed="13.8900000000" pos="27.3500000000" lane="e10_1"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="v" speed="13.8900000000" pos="41.2400000000" lane="e10_1"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="v" speed="13.8900000000" pos="55.1300000000" lane="e10_1"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="v" speed="13.8900000000" pos="69.0200000000" lane="e10_1"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="v" speed="13.8900000000" pos="82.9100000000" lane="e10_1"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="v" speed="13.8900000000" pos="96.8000000000" lane="e10_1"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="v" speed="13.8900000000" pos="110.6900000000" lane="e10_1"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="v" speed="13.8900000000" pos="124.5800000000" lane="e10_1"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="v" speed="13.8900000000" pos="138.4700000000" lane="e10_1"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="v" speed="13.8900000000" pos="152.3600000000" lane="e10_1"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="v" speed="13.8900000000" pos="166.2500000000" lane="e10_1"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="v" speed="13.8900000000" pos="180.1400000000" lane="e10_1"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="v" speed="13.8900000000" pos="194.0300000000" lane="e10_1"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="v" speed="13.8900000000" pos="207.9200000000" lane="e10_1"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="v" speed="13.8900000000" pos="221.8100000000" lane="e10_1"/>
    </timestep>
</fcd-export>
