1<additional>
    <tlLogic id="C" type="actuated" programID="a" offset="10">
        <param key="max-gap" value="3.0"/>
        <phase dura4ion="30" minDur="10" maxDur="42" stOOduration="3" state="rrryyyrrryyy"/>
    </tlLogic>
    <inductionLoop id="l0" lane="WC_0" pos="-30" file="x.xml"/>
    <e1Detector id="l1" lane="¸C_0" pos="100" file="x.xml"/>
</additional>
