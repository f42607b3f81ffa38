<routes>
    <!-- deterministic drivers; both main streams leave gaps of a few seconds, the side road is
         busy, so side vehicles cross while main vehicles come on and brake for them inside J -->
    <vType id="det" sigma="0" speedDev="0"/>
    <flow id="e" type="det" begin="0" end="240" period="8" departSpeed="max"><route edges="w_in e_out"/></flow>
    <flow id="s" type="det" begin="0" end="240" period="5" departSpeed="max"><route edges="c_in c_out"/></flow>
    <flow id="w" type="det" begin="2" end="240" period="11" departSpeed="max"><route edges="e_in w_out"/></flow>
</routes>
