<routes>
    <vType id="det" sigma="0" speedDev="0"/>
    <route id="r" edges="WJ JE"/>
    <!-- v0 waits at the first red (front 498.999, never on the loop while waiting) -->
    <vehicle id="v0" type="det" route="r" depart="0" departPos="300" departSpeed="13.89"/>
    <!-- v1 crosses the loop during the green that starts at 36: leaves it at 40.1183 -->
    <vehicle id="v1" type="det" route="r" depart="10" departPos="77.06" departSpeed="13.89"/>
    <!-- v2..v5 queue at the second red; v5's front stops 0.017 m before the loop -->
    <vehicle id="v2" type="det" route="r" depart="20"/>
    <vehicle id="v3" type="det" route="r" depart="24"/>
    <vehicle id="v4" type="det" route="r" depart="28"/>
    <vehicle id="v5" type="det" route="r" depart="32"/>
</routes>
