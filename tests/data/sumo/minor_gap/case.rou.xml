<routes>
    <!-- deterministic drivers; the main road's headways grow from 3 s to 9 s (the runs end at
         400 s, every flow through: see validation/sumo_cases/README.md) and the side road's
         vehicles reject the 3 s and 5 s gaps -->
    <vType id="det" sigma="0" speedDev="0"/>
    <flow id="m3" type="det" begin="0" end="60" period="3" departSpeed="max"><route edges="in out"/></flow>
    <flow id="s" type="det" begin="5" end="280" period="4"><route edges="c_in c_out"/></flow>
    <flow id="m5" type="det" begin="60" end="120" period="5" departSpeed="max"><route edges="in out"/></flow>
    <flow id="m7" type="det" begin="120" end="190" period="7" departSpeed="max"><route edges="in out"/></flow>
    <flow id="m9" type="det" begin="190" end="280" period="9" departSpeed="max"><route edges="in out"/></flow>
</routes>
