1<additional>
    <tlLogic id="C" type="actuated" programID="a" offset="10">
        <param key="max-gap" value="3.0"/>
        <phase duration="30" minDur="10" maxDur="42" state="GGgrrrGGgrrr"/>
        <phase duration="3" state="yyyrrryyyrrr"/>
        <phase duration="30" minDur="10" maxDur="42" state="rrrGGgrrrGGg"/>
        <phase duration="3" state="rrryyyrrryyy"/>
    </tlLogic>
    <inductionLoop id="l0" lane="WC_0" pos="-30" file="x.xml"/>
    <e1Detector id="l1" lane="NC_0" pos="100" file="x.xml"/>
</additional>
