<?xml version="1.0" encoding="UTF-8"?>


<tlsStates xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tlsstates_file.xsd">
    <tlsState time="0.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="0.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="3.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="6.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="25.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="28.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="33.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="55.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="63.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="66.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="85.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="88.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="93.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="115.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="123.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="126.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="145.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="148.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="153.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="175.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="183.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="186.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="205.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="208.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="213.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="235.000" id="C" programID="case" phase="0" state="G"/>
    <tlsState time="243.000" id="B" programID="case" phase="1" state="y"/>
    <tlsState time="246.000" id="B" programID="case" phase="2" state="r"/>
    <tlsState time="265.000" id="C" programID="case" phase="1" state="y"/>
    <tlsState time="268.000" id="C" programID="case" phase="2" state="r"/>
    <tlsState time="273.000" id="B" programID="case" phase="0" state="G"/>
    <tlsState time="295.000" id="C" programID="case" phase="0" state="G"/>
</tlsStates>
