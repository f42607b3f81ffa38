<edges>
    <edge id="in" from="A" to="J" numLanes="1" speed="13.89"/>
    <edge id="mid" from="J" to="K" numLanes="1" speed="13.89"/>
    <edge id="out" from="K" to="B" numLanes="1" speed="13.89"/>
    <edge id="in2" from="A2" to="J2" numLanes="1" speed="13.89"/>
    <edge id="mid2" from="J2" to="K2" numLanes="1" speed="13.89"/>
    <edge id="out2" from="K2" to="B2" numLanes="1" speed="13.89"/>
</edges>
