<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="fn.0" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="fn.0" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.0" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.0" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="fn.0" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.0" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.0" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="fn.0" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.0" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.0" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="fn.0" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="fn.0" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="fn.0" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="fn.0" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="fn.0" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.1" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="fn.0" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.1" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="fn.0" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.1" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.1" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="fn.0" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.1" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.1" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="fn.0" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.1" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.1" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="fn.0" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.1" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.1" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.1" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="fn.0" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.1" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.1" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="fn.0" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fn.1" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.1" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="fn.0" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fn.1" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.2" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="fn.1" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.2" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="fn.1" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.2" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="fn.1" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.2" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="fn.1" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.2" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.2" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="fn.1" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.2" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.2" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="fn.1" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.2" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="fn.1" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.2" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="fn.1" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.2" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.3" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="fn.1" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.2" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.2" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.3" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="fn.1" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.2" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.3" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="fn.1" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fn.2" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.3" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="fn.1" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fn.2" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.3" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="fn.1" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.3" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="fn.1" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="fn.1" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.3" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="fn.1" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.3" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.4" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="fn.1" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.3" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.4" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="fn.1" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.3" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.4" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="fn.1" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.3" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.4" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="fn.1" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.4" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="fn.1" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.3" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.4" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="fn.1" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.3" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="fn.1" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fn.3" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="fn.1" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fn.3" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.5" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="fn.1" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.4" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.5" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="fn.1" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.4" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.5" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="fn.3" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.4" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.5" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="fn.3" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.4" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.5" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="fn.3" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.5" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="fn.3" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="fn.3" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="fn.3" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.6" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="fn.3" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.4" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.6" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="fn.3" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.4" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.6" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="fn.3" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fn.4" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.5" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.6" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="fn.3" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fn.4" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.5" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.6" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="fn.3" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.5" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.6" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="fn.3" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.5" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="fn.3" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="fn.3" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.7" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="fn.3" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.7" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="fn.3" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.7" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="fn.3" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.7" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="fn.3" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.7" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="fn.3" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.5" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.6" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="fn.3" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.5" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.6" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="fn.3" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fn.5" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.6" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="fn.3" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fn.5" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.6" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.8" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="fn.3" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.8" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="fn.3" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.8" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="fn.5" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.8" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="fn.5" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.8" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="fn.5" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="fn.5" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="fn.5" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.7" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="fn.5" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.7" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.9" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="fn.5" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.6" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.7" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.9" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="fn.5" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.6" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.7" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.9" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="fn.5" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fn.6" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.9" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="fn.5" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fn.6" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.9" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="fn.5" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="fn.5" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="fn.5" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="fn.5" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="0.000000" pos="5.100000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="85.770000" lane="WX_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="fn.5" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.8" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.10" speed="2.600000" pos="7.700000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="99.660000" lane="WX_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="fn.5" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.8" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.10" speed="5.200000" pos="12.900000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="113.550000" lane="WX_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="fn.5" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.8" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.10" speed="7.800000" pos="20.700000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="127.440000" lane="WX_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="fn.5" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.8" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="10.400000" pos="31.100000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="141.330000" lane="WX_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="fn.5" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.7" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.000000" pos="44.100000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="155.220000" lane="WX_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="fn.5" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.7" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="57.990000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="169.110000" lane="WX_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="fn.5" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fn.7" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="71.880000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="183.000000" lane="WX_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="fn.5" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fn.7" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.11" speed="0.000000" pos="5.100000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="196.890000" lane="WX_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="fn.5" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.11" speed="2.600000" pos="7.700000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="10.780000" lane="XE_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="fn.5" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.11" speed="5.200000" pos="12.900000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="24.670000" lane="XE_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="fn.7" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.9" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.11" speed="7.800000" pos="20.700000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="38.560000" lane="XE_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="fn.7" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.9" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.11" speed="10.400000" pos="31.100000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="52.450000" lane="XE_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="fn.7" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.9" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.11" speed="13.000000" pos="44.100000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="66.340000" lane="XE_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="fn.7" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.9" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="57.990000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="80.230000" lane="XE_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="fn.7" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="71.880000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="94.120000" lane="XE_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="fn.7" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.12" speed="0.000000" pos="5.100000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="108.010000" lane="XE_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="fn.7" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.8" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.12" speed="2.600000" pos="7.700000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="121.900000" lane="XE_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="fn.7" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.8" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.12" speed="5.200000" pos="12.900000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="135.790000" lane="XE_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="fn.7" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fn.8" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.12" speed="7.800000" pos="20.700000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="149.680000" lane="XE_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="fn.7" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fn.8" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.12" speed="10.400000" pos="31.100000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="163.570000" lane="XE_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="fn.7" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.12" speed="13.000000" pos="44.100000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="177.460000" lane="XE_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="fn.7" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.10" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="57.990000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="191.350000" lane="XE_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="fn.7" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.10" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="fn.7" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.10" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.13" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="fn.7" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.13" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="fn.7" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.13" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="fn.7" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.13" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="fn.7" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.13" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="fn.7" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.9" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.13" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="fn.7" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.9" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.11" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="fn.7" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fn.9" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.11" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="fn.7" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fn.9" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.11" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.14" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="fn.7" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.11" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.14" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="fn.7" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.11" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.14" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="fn.9" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.14" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="fn.9" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.14" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="fn.9" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.14" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="fn.9" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="fn.9" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="fn.9" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="85.770000" lane="WX_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="fn.9" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="99.660000" lane="WX_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="fn.9" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="113.550000" lane="WX_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="fn.9" speed="13.890000" pos="183.000000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="127.440000" lane="WX_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="fn.9" speed="13.890000" pos="196.890000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="141.330000" lane="WX_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="fn.9" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="155.220000" lane="WX_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="fn.9" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="196.890000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="169.110000" lane="WX_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="fn.9" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="183.000000" lane="WX_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="fn.9" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="196.890000" lane="WX_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="fn.9" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="10.780000" lane="XE_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="fn.9" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="24.670000" lane="XE_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="fn.9" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="38.560000" lane="XE_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="fn.9" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="52.450000" lane="XE_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="fn.9" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="66.340000" lane="XE_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="fn.9" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="80.230000" lane="XE_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="fn.9" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="94.120000" lane="XE_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="fn.9" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="108.010000" lane="XE_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="fn.9" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="121.900000" lane="XE_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="fn.9" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="135.790000" lane="XE_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="fs.11" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="149.680000" lane="XE_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="fs.11" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="163.570000" lane="XE_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="fw.14" speed="13.890000" pos="177.460000" lane="XE_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="fw.14" speed="13.890000" pos="191.350000" lane="XE_0"/>
    </timestep>
    <timestep time="143.000"/>
    <timestep time="144.000"/>
    <timestep time="145.000"/>
    <timestep time="146.000"/>
    <timestep time="147.000"/>
    <timestep time="148.000"/>
    <timestep time="149.000"/>
    <timestep time="150.000"/>
    <timestep time="151.000"/>
    <timestep time="152.000"/>
    <timestep time="153.000"/>
    <timestep time="154.000"/>
    <timestep time="155.000"/>
    <timestep time="156.000"/>
    <timestep time="157.000"/>
    <timestep time="158.000"/>
    <timestep time="159.000"/>
    <timestep time="160.000"/>
    <timestep time="161.000"/>
    <timestep time="162.000"/>
    <timestep time="163.000"/>
    <timestep time="164.000"/>
    <timestep time="165.000"/>
    <timestep time="166.000"/>
    <timestep time="167.000"/>
    <timestep time="168.000"/>
    <timestep time="169.000"/>
    <timestep time="170.000"/>
    <timestep time="171.000"/>
    <timestep time="172.000"/>
    <timestep time="173.000"/>
    <timestep time="174.000"/>
    <timestep time="175.000"/>
    <timestep time="176.000"/>
    <timestep time="177.000"/>
    <timestep time="178.000"/>
    <timestep time="179.000"/>
    <timestep time="180.000"/>
    <timestep time="181.000"/>
    <timestep time="182.000"/>
    <timestep time="183.000"/>
    <timestep time="184.000"/>
    <timestep time="185.000"/>
    <timestep time="186.000"/>
    <timestep time="187.000"/>
    <timestep time="188.000"/>
    <timestep time="189.000"/>
    <timestep time="190.000"/>
    <timestep time="191.000"/>
    <timestep time="192.000"/>
    <timestep time="193.000"/>
    <timestep time="194.000"/>
    <timestep time="195.000"/>
    <timestep time="196.000"/>
    <timestep time="197.000"/>
    <timestep time="198.000"/>
    <timestep time="199.000"/>
</fcd-export>
