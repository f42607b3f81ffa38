<?xml version="1.0" encoding="UTF-8"?>


<instantE1 xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/instant_e1_file.xsd">
    <instantOut id="inst" time="12.707919" state="enter" vehID="v0" speed="13.890000" length="5.000000" type="det"/>
    <instantOut id="inst" time="13.000000" state="stay" vehID="v0" speed="13.890000" length="5.000000" type="det"/>
    <instantOut id="inst" time="13.088603" state="leave" vehID="v0" speed="10.643000" length="5.000000" type="det" occupancy="0.380683"/>
    <instantOut id="inst" time="38.758315" state="enter" vehID="v1" speed="13.890000" length="5.000000" type="det" gap="25.669712"/>
    <instantOut id="inst" time="39.000000" state="stay" vehID="v1" speed="13.890000" length="5.000000" type="det"/>
    <instantOut id="inst" time="39.118287" state="leave" vehID="v1" speed="13.890000" length="5.000000" type="det" occupancy="0.359971"/>
    <instantOut id="inst" time="56.144648" state="enter" vehID="v2" speed="12.603000" length="5.000000" type="det" gap="17.026362"/>
    <instantOut id="inst" time="56.541379" state="leave" vehID="v2" speed="12.603000" length="5.000000" type="det" occupancy="0.396731"/>
    <instantOut id="inst" time="60.180447" state="enter" vehID="v3" speed="10.102667" length="5.000000" type="det" gap="3.639068"/>
    <instantOut id="inst" time="60.675366" state="leave" vehID="v3" speed="10.102667" length="5.000000" type="det" occupancy="0.494919"/>
    <instantOut id="inst" time="64.450144" state="enter" vehID="v4" speed="7.732333" length="5.000000" type="det" gap="3.774778"/>
    <instantOut id="inst" time="65.000000" state="stay" vehID="v4" speed="7.732333" length="5.000000" type="det"/>
    <instantOut id="inst" time="65.231515" state="leave" vehID="v4" speed="3.232333" length="5.000000" type="det" occupancy="0.781370"/>
    <instantOut id="inst" time="77.006538" state="enter" vehID="v5" speed="2.600000" length="5.000000" type="det" gap="11.775024"/>
    <instantOut id="inst" time="78.000000" state="stay" vehID="v5" speed="2.600000" length="5.000000" type="det"/>
    <instantOut id="inst" time="78.464808" state="leave" vehID="v5" speed="5.200000" length="5.000000" type="det" occupancy="1.458269"/>
</instantE1>
