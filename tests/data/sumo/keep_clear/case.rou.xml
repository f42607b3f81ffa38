<routes>
    <!-- default passenger vType (sigma 0.5, speedDev 0.1) -->
    <flow id="a" begin="0" end="240" period="3"><route edges="in mid out"/></flow>
</routes>
