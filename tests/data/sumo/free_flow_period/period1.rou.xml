<routes>
    <!-- default passenger vType: sigma 0.5, speedDev 0.1 -->
    <route id="r" edges="e"/>
    <flow id="f1" route="r" begin="0" period="1" number="14"/>
</routes>
