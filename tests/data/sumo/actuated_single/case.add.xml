<additional>
    <!-- actuated program; default params: max-gap 3, detector-gap 2, passing-time 1.9 => the
         automatic detector J_a_D0.0 sits at 476.513 on WJ_0 -->
    <tlLogic id="J" type="actuated" programID="a" offset="0">
        <phase duration="20" minDur="5" maxDur="40" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="28" state="r"/>
    </tlLogic>
    <!-- an instant loop at the automatic detector's position, to expose its enter/leave times -->
    <instantInductionLoop id="inst" lane="WJ_0" pos="476.513" file="run.inst.xml"/>
    <timedEvent type="SaveTLSSwitchTimes" source="J" dest="run.switches.xml"/>
    <timedEvent type="SaveTLSStates" source="J" dest="run.states.xml"/>
</additional>
