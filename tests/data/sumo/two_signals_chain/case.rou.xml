<routes>
    <!-- default passenger vType: sigma 0.5, speedDev 0.1 -->
    <flow id="f" begin="0" end="200" period="5"><route edges="AB BC CD"/></flow>
</routes>
