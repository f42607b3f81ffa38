<routes>
    <!-- SUMO's default vType: sigma 0.5, speedDev 0.1 -->
    <route id="r" edges="A"/>
    <flow id="f" route="r" begin="0" end="240" vehsPerHour="1400" departLane="first" departSpeed="max"/>
</routes>
