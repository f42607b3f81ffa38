<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="stuck" speed="13.8900000000" pos="5.1000000000" lane="A_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="stuck" speed="13.8900000000" pos="18.9900000000" lane="A_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="stuck" speed="13.8900000000" pos="32.8800000000" lane="A_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="stuck" speed="13.8900000000" pos="46.7700000000" lane="A_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="stuck" speed="13.8900000000" pos="60.6600000000" lane="A_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="stuck" speed="13.8900000000" pos="74.5500000000" lane="A_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="stuck" speed="13.8900000000" pos="88.4400000000" lane="A_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="stuck" speed="13.8900000000" pos="102.3300000000" lane="A_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="stuck" speed="13.8900000000" pos="116.2200000000" lane="A_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="stuck" speed="13.8900000000" pos="130.1100000000" lane="A_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="stuck" speed="13.8900000000" pos="144.0000000000" lane="A_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="stuck" speed="13.8900000000" pos="157.8900000000" lane="A_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="stuck" speed="13.8900000000" pos="171.7800000000" lane="A_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="stuck" speed="13.8900000000" pos="185.6700000000" lane="A_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="stuck" speed="13.8900000000" pos="199.5600000000" lane="A_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="stuck" speed="13.8900000000" pos="213.4500000000" lane="A_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="stuck" speed="13.8900000000" pos="227.3400000000" lane="A_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="stuck" speed="13.8900000000" pos="241.2300000000" lane="A_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="stuck" speed="13.8900000000" pos="255.1200000000" lane="A_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="stuck" speed="13.8900000000" pos="269.0100000000" lane="A_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="stuck" speed="13.8900000000" pos="282.9000000000" lane="A_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="stuck" speed="13.8900000000" pos="296.7900000000" lane="A_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="stuck" speed="13.8900000000" pos="310.6800000000" lane="A_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="stuck" speed="13.8900000000" pos="324.5700000000" lane="A_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="stuck" speed="13.8900000000" pos="338.4600000000" lane="A_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="stuck" speed="13.8900000000" pos="352.3500000000" lane="A_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="stuck" speed="13.8900000000" pos="366.2400000000" lane="A_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="stuck" speed="13.8900000000" pos="380.1300000000" lane="A_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="stuck" speed="13.8900000000" pos="394.0200000000" lane="A_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="stuck" speed="13.8900000000" pos="407.9100000000" lane="A_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="stuck" speed="13.8900000000" pos="421.8000000000" lane="A_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="stuck" speed="13.8900000000" pos="435.6900000000" lane="A_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="stuck" speed="13.8900000000" pos="449.5800000000" lane="A_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="stuck" speed="13.8900000000" pos="463.4700000000" lane="A_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="stuck" speed="13.8900000000" pos="477.3600000000" lane="A_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="stuck" speed="13.8900000000" pos="491.2500000000" lane="A_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="stuck" speed="13.8900000000" pos="505.1400000000" lane="A_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="stuck" speed="13.8900000000" pos="519.0300000000" lane="A_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="stuck" speed="13.8900000000" pos="532.9200000000" lane="A_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="stuck" speed="13.8900000000" pos="546.8100000000" lane="A_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="stuck" speed="13.8900000000" pos="560.7000000000" lane="A_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="stuck" speed="13.8900000000" pos="574.5900000000" lane="A_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="stuck" speed="12.9696666667" pos="587.5596666667" lane="A_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="stuck" speed="8.4696666667" pos="596.0293333333" lane="A_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="stuck" speed="3.9696666667" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="stuck" speed="0.0000000000" pos="599.9990000000" lane="A_0"/>
    </timestep>
</fcd-export>
