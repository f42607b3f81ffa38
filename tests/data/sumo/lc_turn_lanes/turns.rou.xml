<routes>
    <vType id="car" sigma="0" speedDev="0"/>
    <route id="toS" edges="U W S"/>
    <route id="toE" edges="U W E"/>
    <route id="toN" edges="U W N"/>
    <!-- insertion on the freest lane of U, whatever the route: many start on the wrong side -->
    <flow id="fS" type="car" route="toS" begin="0" end="240" period="7" departLane="free" departSpeed="max"/>
    <flow id="fE" type="car" route="toE" begin="1" end="240" period="5" departLane="free" departSpeed="max"/>
    <flow id="fN" type="car" route="toN" begin="2" end="240" period="6" departLane="free" departSpeed="max"/>
</routes>
