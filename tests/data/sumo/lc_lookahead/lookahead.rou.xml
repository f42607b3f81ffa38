<routes>
    <vType id="car" sigma="0" speedDev="0"/>
    <route id="r" edges="e0 e1 e2 e3 e4 e5 e6 e7 e8 e9 e10"/>
    <!-- on lane 0, which ends after the ninth short edge: does bestLanes see that far from e0? -->
    <vehicle id="v" type="car" route="r" depart="0" departLane="0" departSpeed="max"/>
</routes>
