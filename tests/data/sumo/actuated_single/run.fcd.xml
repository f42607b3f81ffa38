<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="v0" speed="13.890000" pos="300.000000" lane="WJ_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="v0" speed="13.890000" pos="313.890000" lane="WJ_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="v0" speed="13.890000" pos="327.780000" lane="WJ_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="v0" speed="13.890000" pos="341.670000" lane="WJ_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="v0" speed="13.890000" pos="355.560000" lane="WJ_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="v0" speed="13.890000" pos="369.450000" lane="WJ_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="v0" speed="13.890000" pos="383.340000" lane="WJ_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="v0" speed="13.890000" pos="397.230000" lane="WJ_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="v0" speed="13.890000" pos="411.120000" lane="WJ_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="v0" speed="13.890000" pos="425.010000" lane="WJ_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="v0" speed="13.890000" pos="438.900000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="77.060000" lane="WJ_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="v0" speed="13.890000" pos="452.790000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="90.950000" lane="WJ_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="v0" speed="13.890000" pos="466.680000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="104.840000" lane="WJ_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="v0" speed="13.890000" pos="480.570000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="118.730000" lane="WJ_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="v0" speed="10.643000" pos="491.213000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="132.620000" lane="WJ_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="v0" speed="6.143000" pos="497.356000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="146.510000" lane="WJ_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="v0" speed="1.643000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="160.400000" lane="WJ_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="174.290000" lane="WJ_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="188.180000" lane="WJ_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="202.070000" lane="WJ_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="215.960000" lane="WJ_0"/>
        <vehicle id="v2" speed="0.000000" pos="5.100000" lane="WJ_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="229.850000" lane="WJ_0"/>
        <vehicle id="v2" speed="2.600000" pos="7.700000" lane="WJ_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="243.740000" lane="WJ_0"/>
        <vehicle id="v2" speed="5.200000" pos="12.900000" lane="WJ_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="257.630000" lane="WJ_0"/>
        <vehicle id="v2" speed="7.800000" pos="20.700000" lane="WJ_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="271.520000" lane="WJ_0"/>
        <vehicle id="v2" speed="10.400000" pos="31.100000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="5.100000" lane="WJ_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="285.410000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.000000" pos="44.100000" lane="WJ_0"/>
        <vehicle id="v3" speed="2.600000" pos="7.700000" lane="WJ_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="299.300000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="57.990000" lane="WJ_0"/>
        <vehicle id="v3" speed="5.200000" pos="12.900000" lane="WJ_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="313.190000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="71.880000" lane="WJ_0"/>
        <vehicle id="v3" speed="7.800000" pos="20.700000" lane="WJ_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="327.080000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="85.770000" lane="WJ_0"/>
        <vehicle id="v3" speed="10.400000" pos="31.100000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="5.100000" lane="WJ_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="340.970000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="99.660000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.000000" pos="44.100000" lane="WJ_0"/>
        <vehicle id="v4" speed="2.600000" pos="7.700000" lane="WJ_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="354.860000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="113.550000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="57.990000" lane="WJ_0"/>
        <vehicle id="v4" speed="5.200000" pos="12.900000" lane="WJ_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="368.750000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="127.440000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="71.880000" lane="WJ_0"/>
        <vehicle id="v4" speed="7.800000" pos="20.700000" lane="WJ_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="382.640000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="141.330000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="85.770000" lane="WJ_0"/>
        <vehicle id="v4" speed="10.400000" pos="31.100000" lane="WJ_0"/>
        <vehicle id="v5" speed="0.000000" pos="5.100000" lane="WJ_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="396.530000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="155.220000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="99.660000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.000000" pos="44.100000" lane="WJ_0"/>
        <vehicle id="v5" speed="2.600000" pos="7.700000" lane="WJ_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="410.420000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="169.110000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="113.550000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="57.990000" lane="WJ_0"/>
        <vehicle id="v5" speed="5.200000" pos="12.900000" lane="WJ_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="v0" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v1" speed="13.890000" pos="424.310000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="183.000000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="127.440000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="71.880000" lane="WJ_0"/>
        <vehicle id="v5" speed="7.800000" pos="20.700000" lane="WJ_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="v0" speed="2.600000" pos="1.599000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="438.200000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="196.890000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="141.330000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="85.770000" lane="WJ_0"/>
        <vehicle id="v5" speed="10.400000" pos="31.100000" lane="WJ_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="v0" speed="5.200000" pos="6.799000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="452.090000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="210.780000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="155.220000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="99.660000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.000000" pos="44.100000" lane="WJ_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="v0" speed="7.800000" pos="14.599000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="465.980000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="224.670000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="169.110000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="113.550000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="57.990000" lane="WJ_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="v0" speed="10.400000" pos="24.999000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="479.870000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="238.560000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="183.000000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="127.440000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="71.880000" lane="WJ_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="v0" speed="13.000000" pos="37.999000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="493.760000" lane="WJ_0"/>
        <vehicle id="v2" speed="13.890000" pos="252.450000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="196.890000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="141.330000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="85.770000" lane="WJ_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="v0" speed="13.890000" pos="51.889000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="7.650000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="266.340000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="210.780000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="155.220000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="99.660000" lane="WJ_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="v0" speed="13.890000" pos="65.779000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="21.540000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="280.230000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="224.670000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="169.110000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="113.550000" lane="WJ_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="v0" speed="13.890000" pos="79.669000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="35.430000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="294.120000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="238.560000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="183.000000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="127.440000" lane="WJ_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="v0" speed="13.890000" pos="93.559000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="49.320000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="308.010000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="252.450000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="196.890000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="141.330000" lane="WJ_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="v0" speed="13.890000" pos="107.449000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="63.210000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="321.900000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="266.340000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="210.780000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="155.220000" lane="WJ_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="v0" speed="13.890000" pos="121.339000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="77.100000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="335.790000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="280.230000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="224.670000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="169.110000" lane="WJ_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="v0" speed="13.890000" pos="135.229000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="90.990000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="349.680000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="294.120000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="238.560000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="183.000000" lane="WJ_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="v0" speed="13.890000" pos="149.119000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="104.880000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="363.570000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="308.010000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="252.450000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="196.890000" lane="WJ_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="v0" speed="13.890000" pos="163.009000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="118.770000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="377.460000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="321.900000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="266.340000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="210.780000" lane="WJ_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="v0" speed="13.890000" pos="176.899000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="132.660000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="391.350000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="335.790000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="280.230000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="224.670000" lane="WJ_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="v0" speed="13.890000" pos="190.789000" lane="JE_0"/>
        <vehicle id="v1" speed="13.890000" pos="146.550000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="405.240000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="349.680000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="294.120000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="238.560000" lane="WJ_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="v1" speed="13.890000" pos="160.440000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="419.130000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="363.570000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="308.010000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="252.450000" lane="WJ_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="v1" speed="13.890000" pos="174.330000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="433.020000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="377.460000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="321.900000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="266.340000" lane="WJ_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="v1" speed="13.890000" pos="188.220000" lane="JE_0"/>
        <vehicle id="v2" speed="13.890000" pos="446.910000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="391.350000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="335.790000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="280.230000" lane="WJ_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="v2" speed="13.890000" pos="460.800000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="405.240000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="349.680000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="294.120000" lane="WJ_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="v2" speed="13.890000" pos="474.690000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="419.130000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="363.570000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="308.010000" lane="WJ_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="v2" speed="12.603000" pos="487.293000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="433.020000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="377.460000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="321.900000" lane="WJ_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="v2" speed="8.103000" pos="495.396000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="446.910000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="391.350000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="335.790000" lane="WJ_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="v2" speed="3.603000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="460.800000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="405.240000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="349.680000" lane="WJ_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="13.890000" pos="474.690000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="419.130000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="363.570000" lane="WJ_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="10.102667" pos="484.792667" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="433.020000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="377.460000" lane="WJ_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="5.602667" pos="490.395333" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="446.910000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="391.350000" lane="WJ_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="1.102667" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="13.890000" pos="460.800000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="405.240000" lane="WJ_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="12.232333" pos="473.032333" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="419.130000" lane="WJ_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="7.732333" pos="480.764667" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="433.020000" lane="WJ_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="3.232333" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="446.910000" lane="WJ_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="13.890000" pos="460.800000" lane="WJ_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="9.732000" pos="470.532000" lane="WJ_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="5.232000" pos="475.764000" lane="WJ_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="0.732000" pos="476.496000" lane="WJ_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="0.000000" pos="476.496000" lane="WJ_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="0.000000" pos="476.496000" lane="WJ_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="0.000000" pos="476.496000" lane="WJ_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="v2" speed="0.000000" pos="498.999000" lane="WJ_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="0.000000" pos="476.496000" lane="WJ_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="v2" speed="2.600000" pos="1.599000" lane="JE_0"/>
        <vehicle id="v3" speed="0.000000" pos="491.498000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="0.000000" pos="476.496000" lane="WJ_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="v2" speed="5.200000" pos="6.799000" lane="JE_0"/>
        <vehicle id="v3" speed="2.600000" pos="494.098000" lane="WJ_0"/>
        <vehicle id="v4" speed="0.000000" pos="483.997000" lane="WJ_0"/>
        <vehicle id="v5" speed="0.000000" pos="476.496000" lane="WJ_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="v2" speed="7.800000" pos="14.599000" lane="JE_0"/>
        <vehicle id="v3" speed="5.200000" pos="499.298000" lane="WJ_0"/>
        <vehicle id="v4" speed="2.600000" pos="486.597000" lane="WJ_0"/>
        <vehicle id="v5" speed="0.000000" pos="476.496000" lane="WJ_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="v2" speed="10.400000" pos="24.999000" lane="JE_0"/>
        <vehicle id="v3" speed="7.800000" pos="7.098000" lane="JE_0"/>
        <vehicle id="v4" speed="5.200000" pos="491.797000" lane="WJ_0"/>
        <vehicle id="v5" speed="2.600000" pos="479.096000" lane="WJ_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="v2" speed="13.000000" pos="37.999000" lane="JE_0"/>
        <vehicle id="v3" speed="10.400000" pos="17.498000" lane="JE_0"/>
        <vehicle id="v4" speed="7.800000" pos="499.597000" lane="WJ_0"/>
        <vehicle id="v5" speed="5.200000" pos="484.296000" lane="WJ_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="v2" speed="13.890000" pos="51.889000" lane="JE_0"/>
        <vehicle id="v3" speed="13.000000" pos="30.498000" lane="JE_0"/>
        <vehicle id="v4" speed="10.400000" pos="9.997000" lane="JE_0"/>
        <vehicle id="v5" speed="7.800000" pos="492.096000" lane="WJ_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="v2" speed="13.890000" pos="65.779000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="44.388000" lane="JE_0"/>
        <vehicle id="v4" speed="13.000000" pos="22.997000" lane="JE_0"/>
        <vehicle id="v5" speed="10.400000" pos="2.496000" lane="JE_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="v2" speed="13.890000" pos="79.669000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="58.278000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="36.887000" lane="JE_0"/>
        <vehicle id="v5" speed="13.000000" pos="15.496000" lane="JE_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="v2" speed="13.890000" pos="93.559000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="72.168000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="50.777000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="29.386000" lane="JE_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="v2" speed="13.890000" pos="107.449000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="86.058000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="64.667000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="43.276000" lane="JE_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="v2" speed="13.890000" pos="121.339000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="99.948000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="78.557000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="57.166000" lane="JE_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="v2" speed="13.890000" pos="135.229000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="113.838000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="92.447000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="71.056000" lane="JE_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="v2" speed="13.890000" pos="149.119000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="127.728000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="106.337000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="84.946000" lane="JE_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="v2" speed="13.890000" pos="163.009000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="141.618000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="120.227000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="98.836000" lane="JE_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="v2" speed="13.890000" pos="176.899000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="155.508000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="134.117000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="112.726000" lane="JE_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="v2" speed="13.890000" pos="190.789000" lane="JE_0"/>
        <vehicle id="v3" speed="13.890000" pos="169.398000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="148.007000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="126.616000" lane="JE_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="v3" speed="13.890000" pos="183.288000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="161.897000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="140.506000" lane="JE_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="v3" speed="13.890000" pos="197.178000" lane="JE_0"/>
        <vehicle id="v4" speed="13.890000" pos="175.787000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="154.396000" lane="JE_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="v4" speed="13.890000" pos="189.677000" lane="JE_0"/>
        <vehicle id="v5" speed="13.890000" pos="168.286000" lane="JE_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="v5" speed="13.890000" pos="182.176000" lane="JE_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="v5" speed="13.890000" pos="196.066000" lane="JE_0"/>
    </timestep>
    <timestep time="96.000"/>
    <timestep time="97.000"/>
    <timestep time="98.000"/>
    <timestep time="99.000"/>
    <timestep time="100.000"/>
    <timestep time="101.000"/>
    <timestep time="102.000"/>
    <timestep time="103.000"/>
    <timestep time="104.000"/>
    <timestep time="105.000"/>
    <timestep time="106.000"/>
    <timestep time="107.000"/>
    <timestep time="108.000"/>
    <timestep time="109.000"/>
    <timestep time="110.000"/>
    <timestep time="111.000"/>
    <timestep time="112.000"/>
    <timestep time="113.000"/>
    <timestep time="114.000"/>
    <timestep time="115.000"/>
    <timestep time="116.000"/>
    <timestep time="117.000"/>
    <timestep time="118.000"/>
    <timestep time="119.000"/>
    <timestep time="120.000"/>
    <timestep time="121.000"/>
    <timestep time="122.000"/>
    <timestep time="123.000"/>
    <timestep time="124.000"/>
    <timestep time="125.000"/>
    <timestep time="126.000"/>
    <timestep time="127.000"/>
    <timestep time="128.000"/>
    <timestep time="129.000"/>
    <timestep time="130.000"/>
    <timestep time="131.000"/>
    <timestep time="132.000"/>
    <timestep time="133.000"/>
    <timestep time="134.000"/>
    <timestep time="135.000"/>
    <timestep time="136.000"/>
    <timestep time="137.000"/>
    <timestep time="138.000"/>
    <timestep time="139.000"/>
    <timestep time="140.000"/>
    <timestep time="141.000"/>
    <timestep time="142.000"/>
    <timestep time="143.000"/>
    <timestep time="144.000"/>
    <timestep time="145.000"/>
    <timestep time="146.000"/>
    <timestep time="147.000"/>
    <timestep time="148.000"/>
    <timestep time="149.000"/>
</fcd-export>
