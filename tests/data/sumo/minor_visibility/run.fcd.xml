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
    <timestep time="82.000">
        <vehicle id="m.0" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="m.1" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.890000" pos="70.118500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="13.890000" pos="171.780000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="83.000">
        <vehicle id="m.0" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.890000" pos="84.008500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="11.372667" pos="183.152667" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="84.000">
        <vehicle id="m.0" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.890000" pos="97.898500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="6.872667" pos="190.025333" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="85.000">
        <vehicle id="m.0" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.890000" pos="111.788500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="2.372667" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="86.000">
        <vehicle id="m.0" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.11" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.12" speed="13.890000" pos="125.678500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="87.000">
        <vehicle id="m.0" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="m.2" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="139.568500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="13.501750" pos="171.391750" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="88.000">
        <vehicle id="m.0" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="m.2" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="153.458500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="9.001750" pos="180.393500" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="89.000">
        <vehicle id="m.0" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="167.348500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="4.501750" pos="184.895250" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="90.000">
        <vehicle id="m.0" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="181.238500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.001750" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="91.000">
        <vehicle id="m.0" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.12" speed="13.890000" pos="195.128500" lane="c_out_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="13.890000" pos="157.890000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="92.000">
        <vehicle id="m.0" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="11.002000" pos="168.892000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="93.000">
        <vehicle id="m.0" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="m.3" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="6.502000" pos="175.394000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="94.000">
        <vehicle id="m.0" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="m.3" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="2.002000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="95.000">
        <vehicle id="m.0" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="96.000">
        <vehicle id="m.0" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="13.131667" pos="157.131667" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="97.000">
        <vehicle id="m.0" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="8.631667" pos="165.763333" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="98.000">
        <vehicle id="m.0" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="4.131667" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="99.000">
        <vehicle id="m.0" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="m.4" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="100.000">
        <vehicle id="m.0" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="m.4" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="13.890000" pos="144.000000" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="101.000">
        <vehicle id="m.0" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="10.631333" pos="154.631333" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="102.000">
        <vehicle id="m.0" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="6.131333" pos="160.762667" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="103.000">
        <vehicle id="m.0" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="m.1" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="1.631333" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="104.000">
        <vehicle id="m.1" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="105.000">
        <vehicle id="m.1" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="m.5" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="12.761000" pos="142.871000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.21" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="106.000">
        <vehicle id="m.1" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="m.5" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="8.261000" pos="151.132000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.21" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="107.000">
        <vehicle id="m.1" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="3.761000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.21" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="108.000">
        <vehicle id="m.1" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.21" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="109.000">
        <vehicle id="m.1" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="m.2" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="13.890000" pos="130.110000" lane="c_in_0"/>
        <vehicle id="s.21" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="110.000">
        <vehicle id="m.2" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="10.260667" pos="140.370667" lane="c_in_0"/>
        <vehicle id="s.21" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.22" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="111.000">
        <vehicle id="m.2" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="m.6" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="5.760667" pos="146.131333" lane="c_in_0"/>
        <vehicle id="s.21" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.22" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="112.000">
        <vehicle id="m.2" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="m.6" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="1.260667" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.22" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="113.000">
        <vehicle id="m.2" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.22" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="114.000">
        <vehicle id="m.2" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="5.100000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="12.390333" pos="128.610333" lane="c_in_0"/>
        <vehicle id="s.22" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="115.000">
        <vehicle id="m.2" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="m.3" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="18.990000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="7.890333" pos="136.500667" lane="c_in_0"/>
        <vehicle id="s.22" speed="13.890000" pos="74.550000" lane="c_in_0"/>
        <vehicle id="s.23" speed="13.890000" pos="5.100000" lane="c_in_0"/>
    </timestep>
    <timestep time="116.000">
        <vehicle id="m.3" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="32.880000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="3.390333" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="13.890000" pos="88.440000" lane="c_in_0"/>
        <vehicle id="s.23" speed="13.890000" pos="18.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="117.000">
        <vehicle id="m.3" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="m.7" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="46.770000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="13.890000" pos="102.330000" lane="c_in_0"/>
        <vehicle id="s.23" speed="13.890000" pos="32.880000" lane="c_in_0"/>
    </timestep>
    <timestep time="118.000">
        <vehicle id="m.3" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="m.7" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="60.660000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="13.890000" pos="116.220000" lane="c_in_0"/>
        <vehicle id="s.23" speed="13.890000" pos="46.770000" lane="c_in_0"/>
    </timestep>
    <timestep time="119.000">
        <vehicle id="m.3" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="74.550000" lane="in_0"/>
        <vehicle id="s.13" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="9.890000" pos="126.110000" lane="c_in_0"/>
        <vehicle id="s.23" speed="13.890000" pos="60.660000" lane="c_in_0"/>
    </timestep>
    <timestep time="120.000">
        <vehicle id="m.3" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="88.440000" lane="in_0"/>
        <vehicle id="s.13" speed="2.600000" pos="2.499000" lane=":J_0_0"/>
        <vehicle id="s.14" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="5.390000" pos="131.500000" lane="c_in_0"/>
        <vehicle id="s.23" speed="13.890000" pos="74.550000" lane="c_in_0"/>
    </timestep>
    <timestep time="121.000">
        <vehicle id="m.3" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="m.4" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="102.330000" lane="in_0"/>
        <vehicle id="s.13" speed="5.200000" pos="7.699000" lane=":J_0_0"/>
        <vehicle id="s.14" speed="2.600000" pos="194.998000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.890000" pos="132.390000" lane="c_in_0"/>
        <vehicle id="s.23" speed="13.890000" pos="88.440000" lane="c_in_0"/>
    </timestep>
    <timestep time="122.000">
        <vehicle id="m.4" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="116.220000" lane="in_0"/>
        <vehicle id="s.13" speed="7.800000" pos="0.499000" lane="c_out_0"/>
        <vehicle id="s.14" speed="4.700500" pos="199.698500" lane="c_in_0"/>
        <vehicle id="s.15" speed="2.600000" pos="187.497000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="132.390000" lane="c_in_0"/>
        <vehicle id="s.23" speed="13.890000" pos="102.330000" lane="c_in_0"/>
    </timestep>
    <timestep time="123.000">
        <vehicle id="m.4" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="m.8" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="130.110000" lane="in_0"/>
        <vehicle id="s.13" speed="10.400000" pos="10.899000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.200500" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="4.700500" pos="192.197500" lane="c_in_0"/>
        <vehicle id="s.16" speed="2.600000" pos="179.996000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="132.390000" lane="c_in_0"/>
        <vehicle id="s.23" speed="12.019667" pos="114.349667" lane="c_in_0"/>
    </timestep>
    <timestep time="124.000">
        <vehicle id="m.4" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="m.8" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="144.000000" lane="in_0"/>
        <vehicle id="s.13" speed="13.000000" pos="23.899000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.200500" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="4.700500" pos="184.696500" lane="c_in_0"/>
        <vehicle id="s.17" speed="2.600000" pos="172.495000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="132.390000" lane="c_in_0"/>
        <vehicle id="s.23" speed="7.519667" pos="121.869333" lane="c_in_0"/>
    </timestep>
    <timestep time="125.000">
        <vehicle id="m.4" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="157.890000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="37.789000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.200500" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="4.700500" pos="177.195500" lane="c_in_0"/>
        <vehicle id="s.18" speed="2.600000" pos="164.994000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="132.390000" lane="c_in_0"/>
        <vehicle id="s.23" speed="3.019667" pos="124.889000" lane="c_in_0"/>
    </timestep>
    <timestep time="126.000">
        <vehicle id="m.4" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="171.780000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="51.679000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.200500" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="4.700500" pos="169.694500" lane="c_in_0"/>
        <vehicle id="s.19" speed="2.600000" pos="157.493000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="132.390000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="124.889000" lane="c_in_0"/>
    </timestep>
    <timestep time="127.000">
        <vehicle id="m.4" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="m.5" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="185.670000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="65.569000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.200500" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="4.700500" pos="162.193500" lane="c_in_0"/>
        <vehicle id="s.20" speed="2.600000" pos="149.992000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="132.390000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="124.889000" lane="c_in_0"/>
    </timestep>
    <timestep time="128.000">
        <vehicle id="m.5" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="199.560000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="79.459000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.200500" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="4.700500" pos="154.692500" lane="c_in_0"/>
        <vehicle id="s.21" speed="2.600000" pos="142.491000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="132.390000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="124.889000" lane="c_in_0"/>
    </timestep>
    <timestep time="129.000">
        <vehicle id="m.5" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="m.9" speed="13.890000" pos="213.450000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="93.349000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.200500" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="4.700500" pos="147.191500" lane="c_in_0"/>
        <vehicle id="s.22" speed="2.600000" pos="134.990000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="124.889000" lane="c_in_0"/>
    </timestep>
    <timestep time="130.000">
        <vehicle id="m.5" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="m.9" speed="13.890000" pos="227.340000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="107.239000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.200500" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="4.700500" pos="139.690500" lane="c_in_0"/>
        <vehicle id="s.23" speed="2.600000" pos="127.489000" lane="c_in_0"/>
    </timestep>
    <timestep time="131.000">
        <vehicle id="m.5" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="241.230000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="121.129000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.200500" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="4.700500" pos="132.189500" lane="c_in_0"/>
    </timestep>
    <timestep time="132.000">
        <vehicle id="m.5" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="255.120000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="135.019000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.200500" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="133.000">
        <vehicle id="m.5" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="m.6" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="269.010000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="148.909000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="134.000">
        <vehicle id="m.6" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="282.900000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="162.799000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="135.000">
        <vehicle id="m.6" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="296.790000" lane="in_0"/>
        <vehicle id="s.13" speed="13.890000" pos="176.689000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="136.000">
        <vehicle id="m.6" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="10.680000" lane=":J_1_0"/>
        <vehicle id="s.13" speed="13.890000" pos="190.579000" lane="c_out_0"/>
        <vehicle id="s.14" speed="0.000000" pos="199.899000" lane="c_in_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="137.000">
        <vehicle id="m.6" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="9.570000" lane="out_0"/>
        <vehicle id="s.14" speed="2.600000" pos="2.499000" lane=":J_0_0"/>
        <vehicle id="s.15" speed="0.000000" pos="192.398000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="138.000">
        <vehicle id="m.6" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="23.460000" lane="out_0"/>
        <vehicle id="s.14" speed="5.200000" pos="7.699000" lane=":J_0_0"/>
        <vehicle id="s.15" speed="2.600000" pos="194.998000" lane="c_in_0"/>
        <vehicle id="s.16" speed="0.000000" pos="184.897000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="139.000">
        <vehicle id="m.6" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="m.7" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="37.350000" lane="out_0"/>
        <vehicle id="s.14" speed="7.800000" pos="0.499000" lane="c_out_0"/>
        <vehicle id="s.15" speed="4.700500" pos="199.698500" lane="c_in_0"/>
        <vehicle id="s.16" speed="2.600000" pos="187.497000" lane="c_in_0"/>
        <vehicle id="s.17" speed="0.000000" pos="177.396000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="140.000">
        <vehicle id="m.7" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="51.240000" lane="out_0"/>
        <vehicle id="s.14" speed="10.400000" pos="10.899000" lane="c_out_0"/>
        <vehicle id="s.15" speed="7.300500" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.16" speed="4.700500" pos="192.197500" lane="c_in_0"/>
        <vehicle id="s.17" speed="2.600000" pos="179.996000" lane="c_in_0"/>
        <vehicle id="s.18" speed="0.000000" pos="169.895000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="141.000">
        <vehicle id="m.7" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="65.130000" lane="out_0"/>
        <vehicle id="s.14" speed="13.000000" pos="23.899000" lane="c_out_0"/>
        <vehicle id="s.15" speed="9.900500" pos="1.899500" lane="c_out_0"/>
        <vehicle id="s.16" speed="6.100750" pos="198.298250" lane="c_in_0"/>
        <vehicle id="s.17" speed="4.700500" pos="184.696500" lane="c_in_0"/>
        <vehicle id="s.18" speed="2.600000" pos="172.495000" lane="c_in_0"/>
        <vehicle id="s.19" speed="0.000000" pos="162.394000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="142.000">
        <vehicle id="m.7" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="79.020000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="37.789000" lane="c_out_0"/>
        <vehicle id="s.15" speed="12.500500" pos="14.400000" lane="c_out_0"/>
        <vehicle id="s.16" speed="8.700750" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.17" speed="6.100750" pos="190.797250" lane="c_in_0"/>
        <vehicle id="s.18" speed="4.700500" pos="177.195500" lane="c_in_0"/>
        <vehicle id="s.19" speed="2.600000" pos="164.994000" lane="c_in_0"/>
        <vehicle id="s.20" speed="0.000000" pos="154.893000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="143.000">
        <vehicle id="m.7" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="92.910000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="51.679000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="28.290000" lane="c_out_0"/>
        <vehicle id="s.16" speed="11.300750" pos="3.299750" lane="c_out_0"/>
        <vehicle id="s.17" speed="6.800875" pos="197.598125" lane="c_in_0"/>
        <vehicle id="s.18" speed="6.100750" pos="183.296250" lane="c_in_0"/>
        <vehicle id="s.19" speed="4.700500" pos="169.694500" lane="c_in_0"/>
        <vehicle id="s.20" speed="2.600000" pos="157.493000" lane="c_in_0"/>
        <vehicle id="s.21" speed="0.000000" pos="147.392000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="144.000">
        <vehicle id="m.7" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="106.800000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="65.569000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="42.180000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="17.189750" lane="c_out_0"/>
        <vehicle id="s.17" speed="9.400875" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.18" speed="6.800875" pos="190.097125" lane="c_in_0"/>
        <vehicle id="s.19" speed="6.100750" pos="175.795250" lane="c_in_0"/>
        <vehicle id="s.20" speed="4.700500" pos="162.193500" lane="c_in_0"/>
        <vehicle id="s.21" speed="2.600000" pos="149.992000" lane="c_in_0"/>
        <vehicle id="s.22" speed="0.000000" pos="139.891000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="145.000">
        <vehicle id="m.7" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="m.8" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="120.690000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="79.459000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="56.070000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="31.079750" lane="c_out_0"/>
        <vehicle id="s.17" speed="12.000875" pos="3.999875" lane="c_out_0"/>
        <vehicle id="s.18" speed="7.150938" pos="197.248063" lane="c_in_0"/>
        <vehicle id="s.19" speed="6.800875" pos="182.596125" lane="c_in_0"/>
        <vehicle id="s.20" speed="6.100750" pos="168.294250" lane="c_in_0"/>
        <vehicle id="s.21" speed="4.700500" pos="154.692500" lane="c_in_0"/>
        <vehicle id="s.22" speed="2.600000" pos="142.491000" lane="c_in_0"/>
        <vehicle id="s.23" speed="0.000000" pos="132.390000" lane="c_in_0"/>
    </timestep>
    <timestep time="146.000">
        <vehicle id="m.8" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="134.580000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="93.349000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="69.960000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="44.969750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="17.889875" lane="c_out_0"/>
        <vehicle id="s.18" speed="9.750938" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.19" speed="7.150938" pos="189.747062" lane="c_in_0"/>
        <vehicle id="s.20" speed="6.800875" pos="175.095125" lane="c_in_0"/>
        <vehicle id="s.21" speed="6.100750" pos="160.793250" lane="c_in_0"/>
        <vehicle id="s.22" speed="4.700500" pos="147.191500" lane="c_in_0"/>
        <vehicle id="s.23" speed="2.600000" pos="134.990000" lane="c_in_0"/>
    </timestep>
    <timestep time="147.000">
        <vehicle id="m.8" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="148.470000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="107.239000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="83.850000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="58.859750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="31.779875" lane="c_out_0"/>
        <vehicle id="s.18" speed="12.350938" pos="4.349938" lane="c_out_0"/>
        <vehicle id="s.19" speed="7.325969" pos="197.073031" lane="c_in_0"/>
        <vehicle id="s.20" speed="7.150938" pos="182.246062" lane="c_in_0"/>
        <vehicle id="s.21" speed="6.800875" pos="167.594125" lane="c_in_0"/>
        <vehicle id="s.22" speed="6.100750" pos="153.292250" lane="c_in_0"/>
        <vehicle id="s.23" speed="4.700500" pos="139.690500" lane="c_in_0"/>
    </timestep>
    <timestep time="148.000">
        <vehicle id="m.8" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="162.360000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="121.129000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="97.740000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="72.749750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="45.669875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="18.239938" lane="c_out_0"/>
        <vehicle id="s.19" speed="9.925969" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.20" speed="7.325969" pos="189.572031" lane="c_in_0"/>
        <vehicle id="s.21" speed="7.150938" pos="174.745062" lane="c_in_0"/>
        <vehicle id="s.22" speed="6.800875" pos="160.093125" lane="c_in_0"/>
        <vehicle id="s.23" speed="6.100750" pos="145.791250" lane="c_in_0"/>
    </timestep>
    <timestep time="149.000">
        <vehicle id="m.8" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="176.250000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="135.019000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="111.630000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="86.639750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="59.559875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="32.129938" lane="c_out_0"/>
        <vehicle id="s.19" speed="12.525969" pos="4.524969" lane="c_out_0"/>
        <vehicle id="s.20" speed="7.413484" pos="196.985516" lane="c_in_0"/>
        <vehicle id="s.21" speed="7.325969" pos="182.071031" lane="c_in_0"/>
        <vehicle id="s.22" speed="7.150938" pos="167.244062" lane="c_in_0"/>
        <vehicle id="s.23" speed="6.800875" pos="152.592125" lane="c_in_0"/>
    </timestep>
    <timestep time="150.000">
        <vehicle id="m.8" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="190.140000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="148.909000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="125.520000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="100.529750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="73.449875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="46.019938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="18.414969" lane="c_out_0"/>
        <vehicle id="s.20" speed="10.013484" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.21" speed="7.413484" pos="189.484516" lane="c_in_0"/>
        <vehicle id="s.22" speed="7.325969" pos="174.570031" lane="c_in_0"/>
        <vehicle id="s.23" speed="7.150938" pos="159.743062" lane="c_in_0"/>
    </timestep>
    <timestep time="151.000">
        <vehicle id="m.8" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="m.9" speed="13.890000" pos="204.030000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="162.799000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="139.410000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="114.419750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="87.339875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="59.909938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="32.304969" lane="c_out_0"/>
        <vehicle id="s.20" speed="12.613484" pos="4.612484" lane="c_out_0"/>
        <vehicle id="s.21" speed="7.457242" pos="196.941758" lane="c_in_0"/>
        <vehicle id="s.22" speed="7.413484" pos="181.983516" lane="c_in_0"/>
        <vehicle id="s.23" speed="7.325969" pos="167.069031" lane="c_in_0"/>
    </timestep>
    <timestep time="152.000">
        <vehicle id="m.9" speed="13.890000" pos="217.920000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="176.689000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="153.300000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="128.309750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="101.229875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="73.799938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="46.194969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="18.502484" lane="c_out_0"/>
        <vehicle id="s.21" speed="10.057242" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.22" speed="7.457242" pos="189.440758" lane="c_in_0"/>
        <vehicle id="s.23" speed="7.413484" pos="174.482516" lane="c_in_0"/>
    </timestep>
    <timestep time="153.000">
        <vehicle id="m.9" speed="13.890000" pos="231.810000" lane="out_0"/>
        <vehicle id="s.14" speed="13.890000" pos="190.579000" lane="c_out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="167.190000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="142.199750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="115.119875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="87.689938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="60.084969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="32.392484" lane="c_out_0"/>
        <vehicle id="s.21" speed="12.657242" pos="4.656242" lane="c_out_0"/>
        <vehicle id="s.22" speed="7.479121" pos="196.919879" lane="c_in_0"/>
        <vehicle id="s.23" speed="7.457242" pos="181.939758" lane="c_in_0"/>
    </timestep>
    <timestep time="154.000">
        <vehicle id="m.9" speed="13.890000" pos="245.700000" lane="out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="181.080000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="156.089750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="129.009875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="101.579938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="73.974969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="46.282484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="18.546242" lane="c_out_0"/>
        <vehicle id="s.22" speed="10.079121" pos="6.999000" lane=":J_0_0"/>
        <vehicle id="s.23" speed="7.479121" pos="189.418879" lane="c_in_0"/>
    </timestep>
    <timestep time="155.000">
        <vehicle id="m.9" speed="13.890000" pos="259.590000" lane="out_0"/>
        <vehicle id="s.15" speed="13.890000" pos="194.970000" lane="c_out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="169.979750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="142.899875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="115.469938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="87.864969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="60.172484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="32.436242" lane="c_out_0"/>
        <vehicle id="s.22" speed="12.679121" pos="4.678121" lane="c_out_0"/>
        <vehicle id="s.23" speed="7.490061" pos="196.908939" lane="c_in_0"/>
    </timestep>
    <timestep time="156.000">
        <vehicle id="m.9" speed="13.890000" pos="273.480000" lane="out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="183.869750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="156.789875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="129.359938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="101.754969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="74.062484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="46.326242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="18.568121" lane="c_out_0"/>
        <vehicle id="s.23" speed="10.090061" pos="6.999000" lane=":J_0_0"/>
    </timestep>
    <timestep time="157.000">
        <vehicle id="m.9" speed="13.890000" pos="287.370000" lane="out_0"/>
        <vehicle id="s.16" speed="13.890000" pos="197.759750" lane="c_out_0"/>
        <vehicle id="s.17" speed="13.890000" pos="170.679875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="143.249938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="115.644969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="87.952484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="60.216242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="32.458121" lane="c_out_0"/>
        <vehicle id="s.23" speed="12.690061" pos="4.689061" lane="c_out_0"/>
    </timestep>
    <timestep time="158.000">
        <vehicle id="s.17" speed="13.890000" pos="184.569875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="157.139938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="129.534969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="101.842484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="74.106242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="46.348121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="18.579061" lane="c_out_0"/>
    </timestep>
    <timestep time="159.000">
        <vehicle id="s.17" speed="13.890000" pos="198.459875" lane="c_out_0"/>
        <vehicle id="s.18" speed="13.890000" pos="171.029938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="143.424969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="115.732484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="87.996242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="60.238121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="32.469061" lane="c_out_0"/>
    </timestep>
    <timestep time="160.000">
        <vehicle id="s.18" speed="13.890000" pos="184.919938" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="157.314969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="129.622484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="101.886242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="74.128121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="46.359061" lane="c_out_0"/>
    </timestep>
    <timestep time="161.000">
        <vehicle id="s.18" speed="13.890000" pos="198.809937" lane="c_out_0"/>
        <vehicle id="s.19" speed="13.890000" pos="171.204969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="143.512484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="115.776242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="88.018121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="60.249061" lane="c_out_0"/>
    </timestep>
    <timestep time="162.000">
        <vehicle id="s.19" speed="13.890000" pos="185.094969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="157.402484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="129.666242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="101.908121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="74.139061" lane="c_out_0"/>
    </timestep>
    <timestep time="163.000">
        <vehicle id="s.19" speed="13.890000" pos="198.984969" lane="c_out_0"/>
        <vehicle id="s.20" speed="13.890000" pos="171.292484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="143.556242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="115.798121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="88.029061" lane="c_out_0"/>
    </timestep>
    <timestep time="164.000">
        <vehicle id="s.20" speed="13.890000" pos="185.182484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="157.446242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="129.688121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="101.919061" lane="c_out_0"/>
    </timestep>
    <timestep time="165.000">
        <vehicle id="s.20" speed="13.890000" pos="199.072484" lane="c_out_0"/>
        <vehicle id="s.21" speed="13.890000" pos="171.336242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="143.578121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="115.809061" lane="c_out_0"/>
    </timestep>
    <timestep time="166.000">
        <vehicle id="s.21" speed="13.890000" pos="185.226242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="157.468121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="129.699061" lane="c_out_0"/>
    </timestep>
    <timestep time="167.000">
        <vehicle id="s.21" speed="13.890000" pos="199.116242" lane="c_out_0"/>
        <vehicle id="s.22" speed="13.890000" pos="171.358121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="143.589061" lane="c_out_0"/>
    </timestep>
    <timestep time="168.000">
        <vehicle id="s.22" speed="13.890000" pos="185.248121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="157.479061" lane="c_out_0"/>
    </timestep>
    <timestep time="169.000">
        <vehicle id="s.22" speed="13.890000" pos="199.138121" lane="c_out_0"/>
        <vehicle id="s.23" speed="13.890000" pos="171.369061" lane="c_out_0"/>
    </timestep>
    <timestep time="170.000">
        <vehicle id="s.23" speed="13.890000" pos="185.259061" lane="c_out_0"/>
    </timestep>
    <timestep time="171.000">
        <vehicle id="s.23" speed="13.890000" pos="199.149061" lane="c_out_0"/>
    </timestep>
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
    <timestep time="200.000"/>
    <timestep time="201.000"/>
    <timestep time="202.000"/>
    <timestep time="203.000"/>
    <timestep time="204.000"/>
    <timestep time="205.000"/>
    <timestep time="206.000"/>
    <timestep time="207.000"/>
    <timestep time="208.000"/>
    <timestep time="209.000"/>
    <timestep time="210.000"/>
    <timestep time="211.000"/>
    <timestep time="212.000"/>
    <timestep time="213.000"/>
    <timestep time="214.000"/>
    <timestep time="215.000"/>
    <timestep time="216.000"/>
    <timestep time="217.000"/>
    <timestep time="218.000"/>
    <timestep time="219.000"/>
    <timestep time="220.000"/>
    <timestep time="221.000"/>
    <timestep time="222.000"/>
    <timestep time="223.000"/>
    <timestep time="224.000"/>
    <timestep time="225.000"/>
    <timestep time="226.000"/>
    <timestep time="227.000"/>
    <timestep time="228.000"/>
    <timestep time="229.000"/>
    <timestep time="230.000"/>
    <timestep time="231.000"/>
    <timestep time="232.000"/>
    <timestep time="233.000"/>
    <timestep time="234.000"/>
    <timestep time="235.000"/>
    <timestep time="236.000"/>
    <timestep time="237.000"/>
    <timestep time="238.000"/>
    <timestep time="239.000"/>
    <timestep time="240.000"/>
    <timestep time="241.000"/>
    <timestep time="242.000"/>
    <timestep time="243.000"/>
    <timestep time="244.000"/>
    <timestep time="245.000"/>
    <timestep time="246.000"/>
    <timestep time="247.000"/>
    <timestep time="248.000"/>
    <timestep time="249.000"/>
    <timestep time="250.000"/>
    <timestep time="251.000"/>
    <timestep time="252.000"/>
    <timestep time="253.000"/>
    <timestep time="254.000"/>
    <timestep time="255.000"/>
    <timestep time="256.000"/>
    <timestep time="257.000"/>
    <timestep time="258.000"/>
    <timestep time="259.000"/>
    <timestep time="260.000"/>
    <timestep time="261.000"/>
    <timestep time="262.000"/>
    <timestep time="263.000"/>
    <timestep time="264.000"/>
    <timestep time="265.000"/>
    <timestep time="266.000"/>
    <timestep time="267.000"/>
    <timestep time="268.000"/>
    <timestep time="269.000"/>
    <timestep time="270.000"/>
    <timestep time="271.000"/>
    <timestep time="272.000"/>
    <timestep time="273.000"/>
    <timestep time="274.000"/>
    <timestep time="275.000"/>
    <timestep time="276.000"/>
    <timestep time="277.000"/>
    <timestep time="278.000"/>
    <timestep time="279.000"/>
    <timestep time="280.000"/>
    <timestep time="281.000"/>
    <timestep time="282.000"/>
    <timestep time="283.000"/>
    <timestep time="284.000"/>
    <timestep time="285.000"/>
    <timestep time="286.000"/>
    <timestep time="287.000"/>
    <timestep time="288.000"/>
    <timestep time="289.000"/>
    <timestep time="290.000"/>
    <timestep time="291.000"/>
    <timestep time="292.000"/>
    <timestep time="293.000"/>
    <timestep time="294.000"/>
    <timestep time="295.000"/>
    <timestep time="296.000"/>
    <timestep time="297.000"/>
    <timestep time="298.000"/>
    <timestep time="299.000"/>
</fcd-export>
