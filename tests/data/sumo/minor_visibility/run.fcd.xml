<?xml version="1.0" encoding="UTF-8"?>


<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000">
        <vehicle id="s.0" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="1.000">
        <vehicle id="s.0" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="2.000">
        <vehicle id="s.0" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="3.000">
        <vehicle id="s.0" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="4.000">
        <vehicle id="s.0" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="5.000">
        <vehicle id="s.0" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="6.000">
        <vehicle id="s.0" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="7.000">
        <vehicle id="s.0" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="8.000">
        <vehicle id="s.0" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="9.000">
        <vehicle id="s.0" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="10.000">
        <vehicle id="s.0" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="11.000">
        <vehicle id="s.0" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="12.000">
        <vehicle id="s.0" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="13.000">
        <vehicle id="s.0" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="14.000">
        <vehicle id="s.0" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="15.000">
        <vehicle id="s.0" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.1" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="16.000">
        <vehicle id="s.0" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.1" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="17.000">
        <vehicle id="s.0" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="18.000">
        <vehicle id="s.0" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="19.000">
        <vehicle id="s.0" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.1" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="20.000">
        <vehicle id="s.0" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.1" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.2" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="21.000">
        <vehicle id="s.0" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.1" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.2" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="22.000">
        <vehicle id="s.0" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.1" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="23.000">
        <vehicle id="s.0" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.1" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="24.000">
        <vehicle id="s.0" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.2" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="25.000">
        <vehicle id="s.0" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.2" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.3" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="26.000">
        <vehicle id="s.0" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.2" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.3" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="27.000">
        <vehicle id="s.0" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.2" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="28.000">
        <vehicle id="s.0" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.2" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="29.000">
        <vehicle id="s.0" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.3" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="30.000">
        <vehicle id="s.0" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.3" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="31.000">
        <vehicle id="s.0" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.1" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.3" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.4" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="32.000">
        <vehicle id="s.1" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.3" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="33.000">
        <vehicle id="s.1" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.3" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="34.000">
        <vehicle id="s.1" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.4" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="35.000">
        <vehicle id="s.1" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.4" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="36.000">
        <vehicle id="s.1" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.2" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.4" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.5" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="37.000">
        <vehicle id="s.2" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.4" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="38.000">
        <vehicle id="s.2" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.4" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="39.000">
        <vehicle id="s.2" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.5" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="40.000">
        <vehicle id="s.2" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.5" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="41.000">
        <vehicle id="s.2" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.3" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.5" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.6" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="42.000">
        <vehicle id="s.3" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.5" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="43.000">
        <vehicle id="s.3" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.5" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="44.000">
        <vehicle id="s.3" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.6" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="45.000">
        <vehicle id="s.3" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.6" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="46.000">
        <vehicle id="s.3" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.4" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.6" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.7" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="47.000">
        <vehicle id="s.4" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.6" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="48.000">
        <vehicle id="s.4" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.6" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="49.000">
        <vehicle id="s.4" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.7" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="50.000">
        <vehicle id="s.10" speed="13.890000" pos="5.100000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.7" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="74.550000" lane="c_in_0"/>
    </timestep>
    <timestep time="51.000">
        <vehicle id="s.10" speed="13.890000" pos="18.990000" lane="c_in_0"/>
        <vehicle id="s.4" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.5" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.7" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.8" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="88.440000" lane="c_in_0"/>
    </timestep>
    <timestep time="52.000">
        <vehicle id="s.10" speed="13.890000" pos="32.880000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.7" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="102.330000" lane="c_in_0"/>
    </timestep>
    <timestep time="53.000">
        <vehicle id="s.10" speed="13.890000" pos="46.770000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.7" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="116.220000" lane="c_in_0"/>
    </timestep>
    <timestep time="54.000">
        <vehicle id="s.10" speed="13.890000" pos="60.660000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.8" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="130.110000" lane="c_in_0"/>
    </timestep>
    <timestep time="55.000">
        <vehicle id="s.10" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="5.100000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.8" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="144.000000" lane="c_in_0"/>
    </timestep>
    <timestep time="56.000">
        <vehicle id="s.10" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="18.990000" lane="c_in_0"/>
        <vehicle id="s.5" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.6" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.8" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.9" speed="13.890000" pos="157.890000" lane="c_in_0"/>
    </timestep>
    <timestep time="57.000">
        <vehicle id="s.10" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="32.880000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.8" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.890000" pos="171.780000" lane="c_in_0"/>
    </timestep>
    <timestep time="58.000">
        <vehicle id="s.10" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="46.770000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.8" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.779750" pos="185.559750" lane="c_in_0"/>
    </timestep>
    <timestep time="59.000">
        <vehicle id="s.10" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="60.660000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.9" speed="9.279750" pos="194.839500" lane="c_in_0"/>
    </timestep>
    <timestep time="60.000">
        <vehicle id="m.0" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="5.100000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.9" speed="4.779750" pos="199.619250" lane="c_in_0"/>
    </timestep>
    <timestep time="61.000">
        <vehicle id="m.0" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="18.990000" lane="c_in_0"/>
        <vehicle id="s.6" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.7" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.9" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
    </timestep>
    <timestep time="62.000">
        <vehicle id="m.0" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="32.880000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.9" speed="9.979750" pos="1.978750" lane="c_out_0"/>
    </timestep>
    <timestep time="63.000">
        <vehicle id="m.0" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.10" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="46.770000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.9" speed="12.579750" pos="14.558500" lane="c_out_0"/>
    </timestep>
    <timestep time="64.000">
        <vehicle id="m.0" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.10" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="60.660000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.890000" pos="28.448500" lane="c_out_0"/>
    </timestep>
    <timestep time="65.000">
        <vehicle id="m.0" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.10" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="5.100000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.890000" pos="42.338500" lane="c_out_0"/>
    </timestep>
    <timestep time="66.000">
        <vehicle id="m.0" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.10" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.11" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="18.990000" lane="c_in_0"/>
        <vehicle id="s.7" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.8" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.890000" pos="56.228500" lane="c_out_0"/>
    </timestep>
    <timestep time="67.000">
        <vehicle id="m.0" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.10" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="32.880000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.890000" pos="70.118500" lane="c_out_0"/>
    </timestep>
    <timestep time="68.000">
        <vehicle id="m.0" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.10" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="46.770000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.890000" pos="84.008500" lane="c_out_0"/>
    </timestep>
    <timestep time="69.000">
        <vehicle id="m.0" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.11" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="60.660000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.890000" pos="97.898500" lane="c_out_0"/>
    </timestep>
    <timestep time="70.000">
        <vehicle id="m.0" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.11" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="5.100000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.890000" pos="111.788500" lane="c_out_0"/>
    </timestep>
    <timestep time="71.000">
        <vehicle id="m.0" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.11" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.12" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="18.990000" lane="c_in_0"/>
        <vehicle id="s.8" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.9" speed="13.890000" pos="125.678500" lane="c_out_0"/>
    </timestep>
    <timestep time="72.000">
        <vehicle id="m.0" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.11" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="32.880000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="139.568500" lane="c_out_0"/>
    </timestep>
    <timestep time="73.000">
        <vehicle id="m.0" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.11" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="46.770000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="153.458500" lane="c_out_0"/>
    </timestep>
    <timestep time="74.000">
        <vehicle id="m.0" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.12" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="60.660000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="167.348500" lane="c_out_0"/>
    </timestep>
    <timestep time="75.000">
        <vehicle id="m.0" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.12" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="5.100000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="181.238500" lane="c_out_0"/>
    </timestep>
    <timestep time="76.000">
        <vehicle id="m.0" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.12" speed="7.379750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.13" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="18.990000" lane="c_in_0"/>
        <vehicle id="s.9" speed="13.890000" pos="195.128500" lane="c_out_0"/>
    </timestep>
    <timestep time="77.000">
        <vehicle id="m.0" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.12" speed="9.979750" pos="1.978750" lane="c_out_0"/>
        <vehicle id="s.13" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="78.000">
        <vehicle id="m.0" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.12" speed="12.579750" pos="14.558500" lane="c_out_0"/>
        <vehicle id="s.13" speed="13.779750" pos="185.559750" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="79.000">
        <vehicle id="m.0" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.890000" pos="28.448500" lane="c_out_0"/>
        <vehicle id="s.13" speed="9.279750" pos="194.839500" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="80.000">
        <vehicle id="m.0" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.890000" pos="42.338500" lane="c_out_0"/>
        <vehicle id="s.13" speed="4.779750" pos="199.619250" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="81.000">
        <vehicle id="m.0" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="m.1" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.10" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.11" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.890000" pos="56.228500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.279750" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
</fcd-export>
