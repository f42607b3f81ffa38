<additional>
    <!-- red for 420 s: the queue's front vehicle halts longer than the 300 s time-to-teleport -->
    <tlLogic id="J" programID="case" offset="0" type="static">
        <phase duration="420" state="r"/>
        <phase duration="60" state="G"/>
    </tlLogic>
    <tlLogic id="J2" programID="case" offset="0" type="static">
        <phase duration="420" state="r"/>
        <phase duration="60" state="G"/>
    </tlLogic>
    <!-- keeps the 30 m `mid2` full, so that the vehicle teleported from `in2` finds no room there -->
    <tlLogic id="K2" programID="case" offset="0" type="static">
        <phase duration="470" state="r"/>
        <phase duration="10" state="G"/>
    </tlLogic>
</additional>
