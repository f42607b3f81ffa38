<routes>
    <vType id="car" sigma="0" speedDev="0"/>
    <route id="r" edges="A B"/>
    <!-- one flow per lane of A; the lane-0 vehicles must leave their lane before it ends -->
    <flow id="f0" type="car" route="r" begin="0" end="240" period="6" departLane="0" departSpeed="max"/>
    <flow id="f1" type="car" route="r" begin="1" end="240" period="4" departLane="1" departSpeed="max"/>
    <flow id="f2" type="car" route="r" begin="2" end="240" period="7" departLane="2" departSpeed="max"/>
</routes>
