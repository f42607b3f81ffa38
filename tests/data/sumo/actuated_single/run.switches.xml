<?xml version="1.0" encoding="UTF-8"?>


<tlsSwitches xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tlsswitches_file.xsd">
   <tlsSwitch id="J" programID="a" fromLane="WJ_0" toLane="JE_0" begin="0.000" end="5.000" duration="5.000"/>
   <tlsSwitch id="J" programID="a" fromLane="WJ_0" toLane="JE_0" begin="36.000" end="44.000" duration="8.000"/>
   <tlsSwitch id="J" programID="a" fromLane="WJ_0" toLane="JE_0" begin="75.000" end="83.000" duration="8.000"/>
   <tlsSwitch id="J" programID="a" fromLane="WJ_0" toLane="JE_0" begin="114.000" end="119.000" duration="5.000"/>
</tlsSwitches>
