<edges>
    <edge id="WJ" from="W" to="J" numLanes="1" speed="13.89"/>
    <edge id="JE" from="J" to="E" numLanes="1" speed="13.89"/>
</edges>
