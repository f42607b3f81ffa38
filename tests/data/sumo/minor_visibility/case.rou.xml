<routes>
    <!-- deterministic drivers; the side road's vehicles find the main road empty until t = 60 and
         still slow down to stop at their line until they are within 4.5 m of it (see
         validation/sumo_cases/README.md); then a main flow every 6 s -->
    <vType id="det" sigma="0" speedDev="0"/>
    <flow id="s" type="det" begin="0" end="120" period="5" departSpeed="max"><route edges="c_in c_out"/></flow>
    <flow id="m" type="det" begin="60" end="120" period="6" departSpeed="max"><route edges="in out"/></flow>
</routes>
