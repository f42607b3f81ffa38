<?xml version="1.0" encoding="UTF-8"?>


<tlsStates xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tlsstates_file.xsd">
    <tlsState time="0.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="0.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="20.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="30.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="33.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="45.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="48.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="60.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="80.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="90.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="93.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="105.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="108.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="120.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="140.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="150.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="153.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="165.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="168.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="180.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="200.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="210.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="213.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="225.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="228.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="240.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="260.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="270.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="273.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="285.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="288.000" id="C" programID="case" phase="2" state="r"/>
</tlsStates>
