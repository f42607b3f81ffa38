<routes>
    <!-- default passenger vType (sigma 0.5, speedDev 0.1) -->
    <flow id="a" begin="0" end="200" probability="0.3"><route edges="in out"/></flow>
    <flow id="b" begin="0" end="200" period="11"><route edges="out"/></flow>
</routes>
