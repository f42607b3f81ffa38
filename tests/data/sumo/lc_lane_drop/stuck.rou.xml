<routes>
    <!-- never changes lanes: it must stop at the end of A_0, which does not lead on -->
    <vType id="stubborn" sigma="0" speedDev="0" lcStrategic="-1" lcSpeedGain="0" lcKeepRight="0" lcCooperative="-1"/>
    <route id="r" edges="A B"/>
    <vehicle id="stuck" type="stubborn" route="r" depart="0" departLane="0" departSpeed="max"/>
</routes>
