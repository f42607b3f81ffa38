<edges>
    <!-- lengths given explicitly: the junction shapes do not shorten them -->
    <edge id="w_in" from="W" to="J" numLanes="1" speed="13.89" length="300" priority="2"/>
    <edge id="e_out" from="J" to="E" numLanes="1" speed="13.89" length="300" priority="2"/>
    <edge id="e_in" from="E" to="J" numLanes="1" speed="13.89" length="300" priority="2"/>
    <edge id="w_out" from="J" to="W" numLanes="1" speed="13.89" length="300" priority="2"/>
    <edge id="c_in" from="N" to="J" numLanes="1" speed="13.89" length="200" priority="1"/>
    <edge id="c_out" from="J" to="S" numLanes="1" speed="13.89" length="200" priority="1"/>
</edges>
