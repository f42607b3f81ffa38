<edges>
    <!-- lengths given explicitly: the junction shape does not shorten them -->
    <edge id="in" from="W" to="J" numLanes="1" speed="13.89" length="300"/>
    <edge id="out" from="J" to="E" numLanes="1" speed="13.89" length="220"/>
</edges>
