<edges>
    <!-- A: 3 lanes; its rightmost lane ends at n1 (lane drop onto the 2-lane B) -->
    <edge id="A" from="n0" to="n1" numLanes="3" speed="13.89"/>
    <edge id="B" from="n1" to="n2" numLanes="2" speed="13.89"/>
</edges>
