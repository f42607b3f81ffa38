<additional>
    <!-- static programs, cycle 60 s; a positive offset delays the program: B turns yellow at 3 s,
         C at 25 s (and every 60 s after) -->
    <tlLogic id="B" type="static" programID="case" offset="33">
        <phase duration="30" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="27" state="r"/>
    </tlLogic>
    <tlLogic id="C" type="static" programID="case" offset="55">
        <phase duration="30" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="27" state="r"/>
    </tlLogic>
    <timedEvent type="SaveTLSSwitchStates" source="B" dest="run.tls.xml"/>
    <timedEvent type="SaveTLSSwitchStates" source="C" dest="run.tls.xml"/>
</additional>
