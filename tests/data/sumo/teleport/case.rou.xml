<routes>
    <!-- deterministic drivers queue at long red lights; after 300 s of halting the front one is
         taken off: on `in` it is put back on `mid`; on `in2` it finds `mid2` full and goes on to
         `out2` once its time on `mid2` is up (see validation/sumo_cases/README.md) -->
    <vType id="det" sigma="0" speedDev="0"/>
    <flow id="f" type="det" begin="0" end="80" period="8" departSpeed="max"><route edges="in mid out"/></flow>
    <flow id="g" type="det" begin="0" end="80" period="8" departSpeed="max"><route edges="in2 mid2 out2"/></flow>
    <flow id="h" type="det" begin="0" end="20" period="2"><route edges="mid2 out2"/></flow>
</routes>
