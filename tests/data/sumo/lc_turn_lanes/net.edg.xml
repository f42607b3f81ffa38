<edges>
    <edge id="U" from="u0" to="w0" numLanes="2" speed="13.89"/>
    <edge id="W" from="w0" to="J" numLanes="3" speed="13.89"/>
    <edge id="E" from="J" to="e1" numLanes="1" speed="13.89"/>
    <edge id="N" from="J" to="n1" numLanes="1" speed="13.89"/>
    <edge id="S" from="J" to="s1" numLanes="1" speed="13.89"/>
</edges>
