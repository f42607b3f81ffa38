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
        <vehicle id="fn.0" speed="10.133000" pos="193.133000" lane="NX_0"/>
        <vehicle id="fn.1" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="10.133000" pos="193.133000" lane="SX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.2" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="fn.0" speed="5.633000" pos="198.766000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="5.633000" pos="198.766000" lane="SX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.2" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="fn.0" speed="1.133000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.0" speed="8.233000" pos="6.999000" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.2" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.0" speed="10.833000" pos="17.832000" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.2" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.433000" pos="31.265000" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.2" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.2" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.838500" pos="45.103500" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.2" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.2" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.851375" pos="58.954875" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.2" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.861031" pos="72.815906" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.2" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.868273" pos="86.684180" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.2" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.3" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.2" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.873705" pos="100.557885" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.2" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.3" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.2" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.877779" pos="114.435664" lane="XE_0"/>
        <vehicle id="fs.1" speed="10.133000" pos="193.133000" lane="SX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.3" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="12.262667" pos="181.372667" lane="NX_0"/>
        <vehicle id="fn.2" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.880834" pos="128.316498" lane="XE_0"/>
        <vehicle id="fs.1" speed="5.633000" pos="198.766000" lane="SX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.3" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="7.762667" pos="189.135333" lane="NX_0"/>
        <vehicle id="fn.2" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.883126" pos="142.199623" lane="XE_0"/>
        <vehicle id="fs.1" speed="8.233000" pos="6.999000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.3" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="3.262667" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.884844" pos="156.084467" lane="XE_0"/>
        <vehicle id="fs.1" speed="10.833000" pos="17.832000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.3" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.886133" pos="169.970601" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.433000" pos="31.265000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.0" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.887100" pos="183.857700" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="45.155000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.3" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.0" speed="13.890000" pos="197.747700" lane="XE_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="59.045000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.3" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.4" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="72.935000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.3" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.4" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="86.825000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.3" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.4" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="100.715000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.3" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.4" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="114.605000" lane="XE_0"/>
        <vehicle id="fs.2" speed="10.133000" pos="193.133000" lane="SX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.4" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.3" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="128.495000" lane="XE_0"/>
        <vehicle id="fs.2" speed="5.633000" pos="198.766000" lane="SX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.4" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="169.110000" lane="NX_0"/>
        <vehicle id="fn.3" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="142.385000" lane="XE_0"/>
        <vehicle id="fs.2" speed="8.233000" pos="6.999000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.1" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="9.762333" pos="178.872333" lane="NX_0"/>
        <vehicle id="fn.3" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="156.275000" lane="XE_0"/>
        <vehicle id="fs.2" speed="10.833000" pos="17.832000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="5.262333" pos="184.134667" lane="NX_0"/>
        <vehicle id="fn.3" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="170.165000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.433000" pos="31.265000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.5" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.762333" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="184.055000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="45.155000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.4" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.5" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.1" speed="13.890000" pos="197.945000" lane="XE_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="59.045000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.4" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.5" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="72.935000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.4" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.5" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="86.825000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.4" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.5" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="100.715000" lane="XE_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="183.000000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.5" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="114.605000" lane="XE_0"/>
        <vehicle id="fs.3" speed="10.133000" pos="193.133000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.2" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="128.495000" lane="XE_0"/>
        <vehicle id="fs.3" speed="5.633000" pos="198.766000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="142.385000" lane="XE_0"/>
        <vehicle id="fs.3" speed="1.133000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.6" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.4" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="156.275000" lane="XE_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.6" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="11.892000" pos="167.112000" lane="NX_0"/>
        <vehicle id="fn.4" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="170.165000" lane="XE_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.6" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="7.392000" pos="174.504000" lane="NX_0"/>
        <vehicle id="fn.4" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="184.055000" lane="XE_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.5" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.6" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="2.892000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.2" speed="13.890000" pos="197.945000" lane="XE_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.5" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.6" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.5" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.6" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.5" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.3" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="12.262667" pos="181.372667" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="7.762667" pos="189.135333" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.7" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="3.262667" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.7" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.7" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.7" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.7" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="155.220000" lane="NX_0"/>
        <vehicle id="fn.5" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.6" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="9.391667" pos="164.611667" lane="NX_0"/>
        <vehicle id="fn.5" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.6" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.4" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="4.891667" pos="169.503333" lane="NX_0"/>
        <vehicle id="fn.5" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.6" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.391667" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="169.110000" lane="SX_0"/>
        <vehicle id="fs.6" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.8" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="9.762333" pos="178.872333" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.8" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="5.262333" pos="184.134667" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.8" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.762333" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.8" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.8" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.5" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.7" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="141.330000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.7" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.9" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="11.521333" pos="152.851333" lane="NX_0"/>
        <vehicle id="fn.6" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.7" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.9" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="7.021333" pos="159.872667" lane="NX_0"/>
        <vehicle id="fn.6" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="11.892000" pos="167.112000" lane="SX_0"/>
        <vehicle id="fs.7" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.9" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="2.521333" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="7.392000" pos="174.504000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.9" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="2.892000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.9" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.6" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="0.000000" pos="5.100000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="85.770000" lane="WX_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.3" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.8" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.10" speed="2.600000" pos="7.700000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="99.660000" lane="WX_0"/>
    </timestep>
    <timestep time="82.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.3" speed="2.600000" pos="2.499000" lane="XE_0"/>
        <vehicle id="fs.4" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.8" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.10" speed="5.200000" pos="12.900000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="113.550000" lane="WX_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.3" speed="5.200000" pos="7.699000" lane="XE_0"/>
        <vehicle id="fs.4" speed="2.600000" pos="194.998000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.8" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.10" speed="7.800000" pos="20.700000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="127.440000" lane="WX_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="13.613250" pos="141.053250" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="7.800000" pos="15.499000" lane="XE_0"/>
        <vehicle id="fs.4" speed="4.700500" pos="199.698500" lane="SX_0"/>
        <vehicle id="fs.5" speed="2.600000" pos="187.497000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.7" speed="9.391667" pos="164.611667" lane="SX_0"/>
        <vehicle id="fs.8" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="10.400000" pos="31.100000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="141.330000" lane="WX_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="9.113250" pos="150.166500" lane="NX_0"/>
        <vehicle id="fn.7" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.3" speed="10.400000" pos="25.899000" lane="XE_0"/>
        <vehicle id="fs.4" speed="7.300500" pos="6.999000" lane="XE_0"/>
        <vehicle id="fs.5" speed="4.700500" pos="192.197500" lane="SX_0"/>
        <vehicle id="fs.6" speed="2.600000" pos="179.996000" lane="SX_0"/>
        <vehicle id="fs.7" speed="4.891667" pos="169.503333" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.000000" pos="44.100000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="155.220000" lane="WX_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="4.613250" pos="154.779750" lane="NX_0"/>
        <vehicle id="fn.7" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.000000" pos="38.899000" lane="XE_0"/>
        <vehicle id="fs.4" speed="9.900500" pos="16.899500" lane="XE_0"/>
        <vehicle id="fs.5" speed="6.100750" pos="198.298250" lane="SX_0"/>
        <vehicle id="fs.6" speed="4.700500" pos="184.696500" lane="SX_0"/>
        <vehicle id="fs.7" speed="2.991667" pos="172.495000" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="57.990000" lane="WX_0"/>
        <vehicle id="fw.7" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="169.110000" lane="WX_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.113250" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="52.789000" lane="XE_0"/>
        <vehicle id="fs.4" speed="12.500500" pos="29.400000" lane="XE_0"/>
        <vehicle id="fs.5" speed="1.600750" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="6.100750" pos="190.797250" lane="SX_0"/>
        <vehicle id="fs.7" speed="4.700500" pos="177.195500" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="71.880000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="183.000000" lane="WX_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="66.679000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="43.290000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="1.600750" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="6.100750" pos="183.296250" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.11" speed="0.000000" pos="5.100000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="196.890000" lane="WX_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="80.569000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="57.180000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="1.600750" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.11" speed="2.600000" pos="7.700000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="10.780000" lane="XE_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="94.459000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="71.070000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.11" speed="5.200000" pos="12.900000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="24.670000" lane="XE_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="108.349000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="84.960000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.9" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.11" speed="7.800000" pos="20.700000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="38.560000" lane="XE_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="122.239000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="98.850000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.9" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.11" speed="10.400000" pos="31.100000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="52.450000" lane="XE_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="136.129000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="112.740000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fs.9" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.11" speed="13.000000" pos="44.100000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="66.340000" lane="XE_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="150.019000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="126.630000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="11.892000" pos="167.112000" lane="SX_0"/>
        <vehicle id="fs.9" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="57.990000" lane="WX_0"/>
        <vehicle id="fw.8" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="80.230000" lane="XE_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="127.440000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="163.909000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="140.520000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="7.392000" pos="174.504000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="71.880000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="94.120000" lane="XE_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="11.150667" pos="138.590667" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="177.799000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="154.410000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="2.892000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.12" speed="0.000000" pos="5.100000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="108.010000" lane="XE_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="6.650667" pos="145.241333" lane="NX_0"/>
        <vehicle id="fn.8" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.3" speed="13.890000" pos="191.689000" lane="XE_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="168.300000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.12" speed="2.600000" pos="7.700000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="121.900000" lane="XE_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="2.150667" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="182.190000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.12" speed="5.200000" pos="12.900000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="135.790000" lane="XE_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.4" speed="13.890000" pos="196.080000" lane="XE_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.12" speed="7.800000" pos="20.700000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="149.680000" lane="XE_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.12" speed="10.400000" pos="31.100000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="163.570000" lane="XE_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.12" speed="13.000000" pos="44.100000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="177.460000" lane="XE_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.10" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="57.990000" lane="WX_0"/>
        <vehicle id="fw.9" speed="13.890000" pos="191.350000" lane="XE_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.10" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="155.220000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.10" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="9.391667" pos="164.611667" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.13" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="4.891667" pos="169.503333" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.13" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.391667" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.13" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="13.280333" pos="126.830333" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.13" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="8.780333" pos="135.610667" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="5.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.13" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="4.280333" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="2.600000" pos="7.700000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.13" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="5.200000" pos="12.900000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.11" speed="0.000000" pos="5.100000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.10" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="7.800000" pos="20.700000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.11" speed="2.600000" pos="7.700000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="10.400000" pos="31.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="141.330000" lane="SX_0"/>
        <vehicle id="fs.11" speed="5.200000" pos="12.900000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="85.770000" lane="WX_0"/>
        <vehicle id="fw.14" speed="0.000000" pos="5.100000" lane="WX_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="13.000000" pos="44.100000" lane="NX_0"/>
        <vehicle id="fs.10" speed="11.521333" pos="152.851333" lane="SX_0"/>
        <vehicle id="fs.11" speed="7.800000" pos="20.700000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="99.660000" lane="WX_0"/>
        <vehicle id="fw.14" speed="2.600000" pos="7.700000" lane="WX_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="57.990000" lane="NX_0"/>
        <vehicle id="fs.10" speed="7.021333" pos="159.872667" lane="SX_0"/>
        <vehicle id="fs.11" speed="10.400000" pos="31.100000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="113.550000" lane="WX_0"/>
        <vehicle id="fw.14" speed="5.200000" pos="12.900000" lane="WX_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="71.880000" lane="NX_0"/>
        <vehicle id="fs.10" speed="2.521333" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.000000" pos="44.100000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="127.440000" lane="WX_0"/>
        <vehicle id="fw.14" speed="7.800000" pos="20.700000" lane="WX_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="85.770000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="57.990000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="141.330000" lane="WX_0"/>
        <vehicle id="fw.14" speed="10.400000" pos="31.100000" lane="WX_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="99.660000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="71.880000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="155.220000" lane="WX_0"/>
        <vehicle id="fw.14" speed="13.000000" pos="44.100000" lane="WX_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="113.550000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="85.770000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.11" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="169.110000" lane="WX_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="57.990000" lane="WX_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="10.780000" pos="124.330000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="99.660000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="183.000000" lane="WX_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="71.880000" lane="WX_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="6.280000" pos="130.610000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="113.550000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="196.890000" lane="WX_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="85.770000" lane="WX_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="1.780000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="127.440000" lane="SX_0"/>
        <vehicle id="fs.5" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="10.780000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="99.660000" lane="WX_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="13.613250" pos="141.053250" lane="SX_0"/>
        <vehicle id="fs.5" speed="2.600000" pos="2.499000" lane="XE_0"/>
        <vehicle id="fs.6" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="24.670000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="113.550000" lane="WX_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="9.113250" pos="150.166500" lane="SX_0"/>
        <vehicle id="fs.5" speed="5.200000" pos="7.699000" lane="XE_0"/>
        <vehicle id="fs.6" speed="2.600000" pos="194.998000" lane="SX_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="38.560000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="127.440000" lane="WX_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="4.613250" pos="154.779750" lane="SX_0"/>
        <vehicle id="fs.5" speed="7.800000" pos="15.499000" lane="XE_0"/>
        <vehicle id="fs.6" speed="4.700500" pos="199.698500" lane="SX_0"/>
        <vehicle id="fs.7" speed="2.600000" pos="187.497000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="52.450000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="141.330000" lane="WX_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="0.113250" pos="154.893000" lane="SX_0"/>
        <vehicle id="fs.5" speed="10.400000" pos="25.899000" lane="XE_0"/>
        <vehicle id="fs.6" speed="7.300500" pos="6.999000" lane="XE_0"/>
        <vehicle id="fs.7" speed="4.700500" pos="192.197500" lane="SX_0"/>
        <vehicle id="fs.8" speed="2.600000" pos="179.996000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="66.340000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="155.220000" lane="WX_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="162.394000" lane="SX_0"/>
        <vehicle id="fs.11" speed="0.000000" pos="154.893000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.000000" pos="38.899000" lane="XE_0"/>
        <vehicle id="fs.6" speed="9.900500" pos="16.899500" lane="XE_0"/>
        <vehicle id="fs.7" speed="6.100750" pos="198.298250" lane="SX_0"/>
        <vehicle id="fs.8" speed="4.700500" pos="184.696500" lane="SX_0"/>
        <vehicle id="fs.9" speed="2.600000" pos="172.495000" lane="SX_0"/>
        <vehicle id="fw.12" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="80.230000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="169.110000" lane="WX_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="2.600000" pos="164.994000" lane="SX_0"/>
        <vehicle id="fs.11" speed="0.000000" pos="154.893000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="52.789000" lane="XE_0"/>
        <vehicle id="fs.6" speed="12.500500" pos="29.400000" lane="XE_0"/>
        <vehicle id="fs.7" speed="1.600750" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.8" speed="6.100750" pos="190.797250" lane="SX_0"/>
        <vehicle id="fs.9" speed="4.700500" pos="177.195500" lane="SX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="94.120000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="183.000000" lane="WX_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="4.700500" pos="169.694500" lane="SX_0"/>
        <vehicle id="fs.11" speed="2.600000" pos="157.493000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="66.679000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="43.290000" lane="XE_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.8" speed="1.600750" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.9" speed="6.100750" pos="183.296250" lane="SX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="108.010000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="196.890000" lane="WX_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="6.100750" pos="175.795250" lane="SX_0"/>
        <vehicle id="fs.11" speed="4.700500" pos="162.193500" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="80.569000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="57.180000" lane="XE_0"/>
        <vehicle id="fs.7" speed="0.000000" pos="199.899000" lane="SX_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.9" speed="1.600750" pos="184.897000" lane="SX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="121.900000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="10.780000" lane="XE_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="1.600750" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.11" speed="6.100750" pos="168.294250" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="94.459000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="71.070000" lane="XE_0"/>
        <vehicle id="fs.7" speed="2.600000" pos="2.499000" lane="XE_0"/>
        <vehicle id="fs.8" speed="0.000000" pos="192.398000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="135.790000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="24.670000" lane="XE_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.11" speed="1.600750" pos="169.895000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="108.349000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="84.960000" lane="XE_0"/>
        <vehicle id="fs.7" speed="5.200000" pos="7.699000" lane="XE_0"/>
        <vehicle id="fs.8" speed="2.600000" pos="194.998000" lane="SX_0"/>
        <vehicle id="fs.9" speed="0.000000" pos="184.897000" lane="SX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="149.680000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="38.560000" lane="XE_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="0.000000" pos="177.396000" lane="SX_0"/>
        <vehicle id="fs.11" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="122.239000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="98.850000" lane="XE_0"/>
        <vehicle id="fs.7" speed="7.800000" pos="15.499000" lane="XE_0"/>
        <vehicle id="fs.8" speed="4.700500" pos="199.698500" lane="SX_0"/>
        <vehicle id="fs.9" speed="2.600000" pos="187.497000" lane="SX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="163.570000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="52.450000" lane="XE_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="2.600000" pos="179.996000" lane="SX_0"/>
        <vehicle id="fs.11" speed="0.000000" pos="169.895000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="136.129000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="112.740000" lane="XE_0"/>
        <vehicle id="fs.7" speed="10.400000" pos="25.899000" lane="XE_0"/>
        <vehicle id="fs.8" speed="7.300500" pos="6.999000" lane="XE_0"/>
        <vehicle id="fs.9" speed="4.700500" pos="192.197500" lane="SX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="177.460000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="66.340000" lane="XE_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="4.700500" pos="184.696500" lane="SX_0"/>
        <vehicle id="fs.11" speed="2.600000" pos="172.495000" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="150.019000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="126.630000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.000000" pos="38.899000" lane="XE_0"/>
        <vehicle id="fs.8" speed="9.900500" pos="16.899500" lane="XE_0"/>
        <vehicle id="fs.9" speed="6.100750" pos="198.298250" lane="SX_0"/>
        <vehicle id="fw.13" speed="13.890000" pos="191.350000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="80.230000" lane="XE_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="6.100750" pos="190.797250" lane="SX_0"/>
        <vehicle id="fs.11" speed="4.700500" pos="177.195500" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="163.909000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="140.520000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="52.789000" lane="XE_0"/>
        <vehicle id="fs.8" speed="12.500500" pos="29.400000" lane="XE_0"/>
        <vehicle id="fs.9" speed="8.700750" pos="6.999000" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="94.120000" lane="XE_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="6.800875" pos="197.598125" lane="SX_0"/>
        <vehicle id="fs.11" speed="6.100750" pos="183.296250" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="177.799000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="154.410000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="66.679000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="43.290000" lane="XE_0"/>
        <vehicle id="fs.9" speed="11.300750" pos="18.299750" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="108.010000" lane="XE_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="9.400875" pos="6.999000" lane="XE_0"/>
        <vehicle id="fs.11" speed="6.800875" pos="190.097125" lane="SX_0"/>
        <vehicle id="fs.5" speed="13.890000" pos="191.689000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="168.300000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="80.569000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="57.180000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="32.189750" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="121.900000" lane="XE_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="12.000875" pos="18.999875" lane="XE_0"/>
        <vehicle id="fs.11" speed="7.150938" pos="197.248063" lane="SX_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="182.190000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="94.459000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="71.070000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="46.079750" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="135.790000" lane="XE_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="32.889875" lane="XE_0"/>
        <vehicle id="fs.11" speed="9.750938" pos="6.999000" lane="XE_0"/>
        <vehicle id="fs.6" speed="13.890000" pos="196.080000" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="108.349000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="84.960000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="59.969750" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="149.680000" lane="XE_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="fn.0" speed="0.000000" pos="199.899000" lane="NX_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="46.779875" lane="XE_0"/>
        <vehicle id="fs.11" speed="12.350938" pos="19.349938" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="122.239000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="98.850000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="73.859750" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="163.570000" lane="XE_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="fn.0" speed="2.600000" pos="2.499000" lane="XE_0"/>
        <vehicle id="fn.1" speed="0.000000" pos="192.398000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="60.669875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="33.239938" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="136.129000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="112.740000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="87.749750" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="177.460000" lane="XE_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="fn.0" speed="5.200000" pos="7.699000" lane="XE_0"/>
        <vehicle id="fn.1" speed="2.600000" pos="194.998000" lane="NX_0"/>
        <vehicle id="fn.2" speed="0.000000" pos="184.897000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="74.559875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="47.129938" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="150.019000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="126.630000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="101.639750" lane="XE_0"/>
        <vehicle id="fw.14" speed="13.890000" pos="191.350000" lane="XE_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="fn.0" speed="7.800000" pos="15.499000" lane="XE_0"/>
        <vehicle id="fn.1" speed="4.700500" pos="199.698500" lane="NX_0"/>
        <vehicle id="fn.2" speed="2.600000" pos="187.497000" lane="NX_0"/>
        <vehicle id="fn.3" speed="0.000000" pos="177.396000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="88.449875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="61.019938" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="163.909000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="140.520000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="115.529750" lane="XE_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="fn.0" speed="10.400000" pos="25.899000" lane="XE_0"/>
        <vehicle id="fn.1" speed="7.300500" pos="6.999000" lane="XE_0"/>
        <vehicle id="fn.2" speed="4.700500" pos="192.197500" lane="NX_0"/>
        <vehicle id="fn.3" speed="2.600000" pos="179.996000" lane="NX_0"/>
        <vehicle id="fn.4" speed="0.000000" pos="169.895000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="102.339875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="74.909938" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="177.799000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="154.410000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="129.419750" lane="XE_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="fn.0" speed="13.000000" pos="38.899000" lane="XE_0"/>
        <vehicle id="fn.1" speed="9.900500" pos="16.899500" lane="XE_0"/>
        <vehicle id="fn.2" speed="6.100750" pos="198.298250" lane="NX_0"/>
        <vehicle id="fn.3" speed="4.700500" pos="184.696500" lane="NX_0"/>
        <vehicle id="fn.4" speed="2.600000" pos="172.495000" lane="NX_0"/>
        <vehicle id="fn.5" speed="0.000000" pos="162.394000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="116.229875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="88.799938" lane="XE_0"/>
        <vehicle id="fs.7" speed="13.890000" pos="191.689000" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="168.300000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="143.309750" lane="XE_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="fn.0" speed="13.890000" pos="52.789000" lane="XE_0"/>
        <vehicle id="fn.1" speed="12.500500" pos="29.400000" lane="XE_0"/>
        <vehicle id="fn.2" speed="8.700750" pos="6.999000" lane="XE_0"/>
        <vehicle id="fn.3" speed="6.100750" pos="190.797250" lane="NX_0"/>
        <vehicle id="fn.4" speed="4.700500" pos="177.195500" lane="NX_0"/>
        <vehicle id="fn.5" speed="2.600000" pos="164.994000" lane="NX_0"/>
        <vehicle id="fn.6" speed="0.000000" pos="154.893000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="130.119875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="102.689938" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="182.190000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="157.199750" lane="XE_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="fn.0" speed="13.890000" pos="66.679000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="43.290000" lane="XE_0"/>
        <vehicle id="fn.2" speed="11.300750" pos="18.299750" lane="XE_0"/>
        <vehicle id="fn.3" speed="6.800875" pos="197.598125" lane="NX_0"/>
        <vehicle id="fn.4" speed="6.100750" pos="183.296250" lane="NX_0"/>
        <vehicle id="fn.5" speed="4.700500" pos="169.694500" lane="NX_0"/>
        <vehicle id="fn.6" speed="2.600000" pos="157.493000" lane="NX_0"/>
        <vehicle id="fn.7" speed="0.000000" pos="147.392000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="144.009875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="116.579938" lane="XE_0"/>
        <vehicle id="fs.8" speed="13.890000" pos="196.080000" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="171.089750" lane="XE_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="fn.0" speed="13.890000" pos="80.569000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="57.180000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="32.189750" lane="XE_0"/>
        <vehicle id="fn.3" speed="9.400875" pos="6.999000" lane="XE_0"/>
        <vehicle id="fn.4" speed="6.800875" pos="190.097125" lane="NX_0"/>
        <vehicle id="fn.5" speed="6.100750" pos="175.795250" lane="NX_0"/>
        <vehicle id="fn.6" speed="4.700500" pos="162.193500" lane="NX_0"/>
        <vehicle id="fn.7" speed="2.600000" pos="149.992000" lane="NX_0"/>
        <vehicle id="fn.8" speed="0.000000" pos="139.891000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="157.899875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="130.469938" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="184.979750" lane="XE_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="fn.0" speed="13.890000" pos="94.459000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="71.070000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="46.079750" lane="XE_0"/>
        <vehicle id="fn.3" speed="12.000875" pos="18.999875" lane="XE_0"/>
        <vehicle id="fn.4" speed="7.150938" pos="197.248063" lane="NX_0"/>
        <vehicle id="fn.5" speed="6.800875" pos="182.596125" lane="NX_0"/>
        <vehicle id="fn.6" speed="6.100750" pos="168.294250" lane="NX_0"/>
        <vehicle id="fn.7" speed="4.700500" pos="154.692500" lane="NX_0"/>
        <vehicle id="fn.8" speed="2.600000" pos="142.491000" lane="NX_0"/>
        <vehicle id="fn.9" speed="0.000000" pos="132.390000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="171.789875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="144.359938" lane="XE_0"/>
        <vehicle id="fs.9" speed="13.890000" pos="198.869750" lane="XE_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="fn.0" speed="13.890000" pos="108.349000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="84.960000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="59.969750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="32.889875" lane="XE_0"/>
        <vehicle id="fn.4" speed="9.750938" pos="6.999000" lane="XE_0"/>
        <vehicle id="fn.5" speed="7.150938" pos="189.747062" lane="NX_0"/>
        <vehicle id="fn.6" speed="6.800875" pos="175.095125" lane="NX_0"/>
        <vehicle id="fn.7" speed="6.100750" pos="160.793250" lane="NX_0"/>
        <vehicle id="fn.8" speed="4.700500" pos="147.191500" lane="NX_0"/>
        <vehicle id="fn.9" speed="2.600000" pos="134.990000" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="185.679875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="158.249938" lane="XE_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="fn.0" speed="13.890000" pos="122.239000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="98.850000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="73.859750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="46.779875" lane="XE_0"/>
        <vehicle id="fn.4" speed="12.350938" pos="19.349938" lane="XE_0"/>
        <vehicle id="fn.5" speed="7.325969" pos="197.073031" lane="NX_0"/>
        <vehicle id="fn.6" speed="7.150938" pos="182.246062" lane="NX_0"/>
        <vehicle id="fn.7" speed="6.800875" pos="167.594125" lane="NX_0"/>
        <vehicle id="fn.8" speed="6.100750" pos="153.292250" lane="NX_0"/>
        <vehicle id="fn.9" speed="4.700500" pos="139.690500" lane="NX_0"/>
        <vehicle id="fs.10" speed="13.890000" pos="199.569875" lane="XE_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="172.139938" lane="XE_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="fn.0" speed="13.890000" pos="136.129000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="112.740000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="87.749750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="60.669875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="33.239938" lane="XE_0"/>
        <vehicle id="fn.5" speed="9.925969" pos="6.999000" lane="XE_0"/>
        <vehicle id="fn.6" speed="7.325969" pos="189.572031" lane="NX_0"/>
        <vehicle id="fn.7" speed="7.150938" pos="174.745062" lane="NX_0"/>
        <vehicle id="fn.8" speed="6.800875" pos="160.093125" lane="NX_0"/>
        <vehicle id="fn.9" speed="6.100750" pos="145.791250" lane="NX_0"/>
        <vehicle id="fs.11" speed="13.890000" pos="186.029938" lane="XE_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="fn.0" speed="13.890000" pos="150.019000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="126.630000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="101.639750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="74.559875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="47.129938" lane="XE_0"/>
        <vehicle id="fn.5" speed="12.525969" pos="19.524969" lane="XE_0"/>
        <vehicle id="fn.6" speed="7.413484" pos="196.985516" lane="NX_0"/>
        <vehicle id="fn.7" speed="7.325969" pos="182.071031" lane="NX_0"/>
        <vehicle id="fn.8" speed="7.150938" pos="167.244062" lane="NX_0"/>
        <vehicle id="fn.9" speed="6.800875" pos="152.592125" lane="NX_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="fn.0" speed="13.890000" pos="163.909000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="140.520000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="115.529750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="88.449875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="61.019938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="33.414969" lane="XE_0"/>
        <vehicle id="fn.6" speed="10.013484" pos="6.999000" lane="XE_0"/>
        <vehicle id="fn.7" speed="7.413484" pos="189.484516" lane="NX_0"/>
        <vehicle id="fn.8" speed="7.325969" pos="174.570031" lane="NX_0"/>
        <vehicle id="fn.9" speed="7.150938" pos="159.743062" lane="NX_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="fn.0" speed="13.890000" pos="177.799000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="154.410000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="129.419750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="102.339875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="74.909938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="47.304969" lane="XE_0"/>
        <vehicle id="fn.6" speed="12.613484" pos="19.612484" lane="XE_0"/>
        <vehicle id="fn.7" speed="7.457242" pos="196.941758" lane="NX_0"/>
        <vehicle id="fn.8" speed="7.413484" pos="181.983516" lane="NX_0"/>
        <vehicle id="fn.9" speed="7.325969" pos="167.069031" lane="NX_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="fn.0" speed="13.890000" pos="191.689000" lane="XE_0"/>
        <vehicle id="fn.1" speed="13.890000" pos="168.300000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="143.309750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="116.229875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="88.799938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="61.194969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="33.502484" lane="XE_0"/>
        <vehicle id="fn.7" speed="10.057242" pos="6.999000" lane="XE_0"/>
        <vehicle id="fn.8" speed="7.457242" pos="189.440758" lane="NX_0"/>
        <vehicle id="fn.9" speed="7.413484" pos="174.482516" lane="NX_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="fn.1" speed="13.890000" pos="182.190000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="157.199750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="130.119875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="102.689938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="75.084969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="47.392484" lane="XE_0"/>
        <vehicle id="fn.7" speed="12.657242" pos="19.656242" lane="XE_0"/>
        <vehicle id="fn.8" speed="7.479121" pos="196.919879" lane="NX_0"/>
        <vehicle id="fn.9" speed="7.457242" pos="181.939758" lane="NX_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="fn.1" speed="13.890000" pos="196.080000" lane="XE_0"/>
        <vehicle id="fn.2" speed="13.890000" pos="171.089750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="144.009875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="116.579938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="88.974969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="61.282484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="33.546242" lane="XE_0"/>
        <vehicle id="fn.8" speed="10.079121" pos="6.999000" lane="XE_0"/>
        <vehicle id="fn.9" speed="7.479121" pos="189.418879" lane="NX_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="fn.2" speed="13.890000" pos="184.979750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="157.899875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="130.469938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="102.864969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="75.172484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="47.436242" lane="XE_0"/>
        <vehicle id="fn.8" speed="12.679121" pos="19.678121" lane="XE_0"/>
        <vehicle id="fn.9" speed="7.490061" pos="196.908939" lane="NX_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="fn.2" speed="13.890000" pos="198.869750" lane="XE_0"/>
        <vehicle id="fn.3" speed="13.890000" pos="171.789875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="144.359938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="116.754969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="89.062484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="61.326242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="33.568121" lane="XE_0"/>
        <vehicle id="fn.9" speed="10.090061" pos="6.999000" lane="XE_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="fn.3" speed="13.890000" pos="185.679875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="158.249938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="130.644969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="102.952484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="75.216242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="47.458121" lane="XE_0"/>
        <vehicle id="fn.9" speed="12.690061" pos="19.689061" lane="XE_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="fn.3" speed="13.890000" pos="199.569875" lane="XE_0"/>
        <vehicle id="fn.4" speed="13.890000" pos="172.139938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="144.534969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="116.842484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="89.106242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="61.348121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="33.579061" lane="XE_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="fn.4" speed="13.890000" pos="186.029938" lane="XE_0"/>
        <vehicle id="fn.5" speed="13.890000" pos="158.424969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="130.732484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="102.996242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="75.238121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="47.469061" lane="XE_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="fn.5" speed="13.890000" pos="172.314969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="144.622484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="116.886242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="89.128121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="61.359061" lane="XE_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="fn.5" speed="13.890000" pos="186.204969" lane="XE_0"/>
        <vehicle id="fn.6" speed="13.890000" pos="158.512484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="130.776242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="103.018121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="75.249061" lane="XE_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="fn.6" speed="13.890000" pos="172.402484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="144.666242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="116.908121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="89.139061" lane="XE_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="fn.6" speed="13.890000" pos="186.292484" lane="XE_0"/>
        <vehicle id="fn.7" speed="13.890000" pos="158.556242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="130.798121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="103.029061" lane="XE_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="fn.7" speed="13.890000" pos="172.446242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="144.688121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="116.919061" lane="XE_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="fn.7" speed="13.890000" pos="186.336242" lane="XE_0"/>
        <vehicle id="fn.8" speed="13.890000" pos="158.578121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="130.809061" lane="XE_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="fn.8" speed="13.890000" pos="172.468121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="144.699061" lane="XE_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="fn.8" speed="13.890000" pos="186.358121" lane="XE_0"/>
        <vehicle id="fn.9" speed="13.890000" pos="158.589061" lane="XE_0"/>
    </timestep>
    <timestep time="172.000">
        <vehicle id="fn.9" speed="13.890000" pos="172.479061" lane="XE_0"/>
    </timestep>
    <timestep time="173.000">
        <vehicle id="fn.9" speed="13.890000" pos="186.369061" lane="XE_0"/>
    </timestep>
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
