<routes>
    <!-- default passenger vType: sigma 0.5, speedDev 0.1 -->
    <route id="r" edges="e"/>
    <flow id="f2" route="r" begin="0" period="2" number="12"/>
</routes>
