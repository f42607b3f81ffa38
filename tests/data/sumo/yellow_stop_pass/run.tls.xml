<?xml version="1.0" encoding="UTF-8"?>


<tlsStates xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tlsstates_file.xsd">
    <tlsState time="0.000" id="S" programID="case" phase="0" state="G"/>
    <tlsState time="0.000" id="P" programID="case" phase="0" state="G"/>
    <tlsState time="0.000" id="R" programID="case" phase="0" state="G"/>
    <tlsState time="37.000" id="S" programID="case" phase="1" state="y"/>
    <tlsState time="38.000" id="P" programID="case" phase="1" state="y"/>
    <tlsState time="38.000" id="R" programID="case" phase="1" state="r"/>
    <tlsState time="40.000" id="S" programID="case" phase="2" state="r"/>
    <tlsState time="41.000" id="P" programID="case" phase="2" state="r"/>
    <tlsState time="70.000" id="S" programID="case" phase="0" state="G"/>
    <tlsState time="70.000" id="P" programID="case" phase="0" state="G"/>
    <tlsState time="70.000" id="R" programID="case" phase="0" state="G"/>
    <tlsState time="107.000" id="S" programID="case" phase="1" state="y"/>
    <tlsState time="108.000" id="P" programID="case" phase="1" state="y"/>
    <tlsState time="108.000" id="R" programID="case" phase="1" state="r"/>
    <tlsState time="110.000" id="S" programID="case" phase="2" state="r"/>
    <tlsState time="111.000" id="P" programID="case" phase="2" state="r"/>
    <tlsState time="140.000" id="S" programID="case" phase="0" state="G"/>
    <tlsState time="140.000" id="P" programID="case" phase="0" state="G"/>
    <tlsState time="140.000" id="R" programID="case" phase="0" state="G"/>
</tlsStates>
