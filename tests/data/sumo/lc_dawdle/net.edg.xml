<edges>
    <!-- the spec's test A: one 2000 m edge with 2 lanes at 13.89 m/s -->
    <edge id="A" from="a0" to="a1" numLanes="2" speed="13.89"/>
</edges>
