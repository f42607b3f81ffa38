<routes>
    <!-- default passenger vType: sigma 0.5, speedDev 0.1 -->
    <route id="r" edges="e"/>
    <flow id="f3" route="r" begin="0" period="3" number="10"/>
</routes>
