<additional>
    <tlLogic id="S" programID="case" offset="0" type="static">
        <phase duration="37" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="30" state="r"/>
    </tlLogic>
    <tlLogic id="P" programID="case" offset="0" type="static">
        <phase duration="38" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="29" state="r"/>
    </tlLogic>
    <tlLogic id="R" programID="case" offset="0" type="static">
        <phase duration="38" state="G"/>
        <phase duration="32" state="r"/>
    </tlLogic>
    <tlLogic id="Y14p6" programID="case" offset="0" type="static">
        <phase duration="10" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="57" state="r"/>
    </tlLogic>
    <tlLogic id="Y14p67" programID="case" offset="0" type="static">
        <phase duration="10" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="57" state="r"/>
    </tlLogic>
    <tlLogic id="Y15" programID="case" offset="0" type="static">
        <phase duration="10" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="57" state="r"/>
    </tlLogic>
    <tlLogic id="Y15p67" programID="case" offset="0" type="static">
        <phase duration="10" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="57" state="r"/>
    </tlLogic>
    <tlLogic id="Y30" programID="case" offset="0" type="static">
        <phase duration="10" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="57" state="r"/>
    </tlLogic>
    <tlLogic id="R3" programID="case" offset="0" type="static">
        <phase duration="10" state="G"/>
        <phase duration="60" state="r"/>
    </tlLogic>
    <tlLogic id="R5" programID="case" offset="0" type="static">
        <phase duration="10" state="G"/>
        <phase duration="60" state="r"/>
    </tlLogic>
    <tlLogic id="R14p6" programID="case" offset="0" type="static">
        <phase duration="10" state="G"/>
        <phase duration="60" state="r"/>
    </tlLogic>
    <tlLogic id="R15" programID="case" offset="0" type="static">
        <phase duration="10" state="G"/>
        <phase duration="60" state="r"/>
    </tlLogic>
    <timedEvent type="SaveTLSSwitchStates" source="S" dest="run.tls.xml"/>
    <timedEvent type="SaveTLSSwitchStates" source="P" dest="run.tls.xml"/>
    <timedEvent type="SaveTLSSwitchStates" source="R" dest="run.tls.xml"/>
</additional>
