<routes>
    <!-- default passenger vType (sigma 0.5, speedDev 0.1); flows listed in this (file) order -->
    <flow id="zp" begin="0" end="150" probability="0.15"><route edges="west mid east"/></flow>
    <flow id="ap" begin="0" end="150" probability="0.1"><route edges="west mid east"/></flow>
    <flow id="mper" begin="0" end="150" period="9"><route edges="mid east"/></flow>
    <flow id="bp" begin="0" end="150" probability="0.05"><route edges="east"/></flow>
</routes>
