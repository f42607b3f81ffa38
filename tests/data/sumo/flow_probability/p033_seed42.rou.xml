<routes>
    <!-- default passenger vType: sigma 0.5, speedDev 0.1 -->
    <route id="r" edges="e"/>
    <flow id="f" route="r" begin="0" end="240" probability="0.33333333"/>
</routes>
