<edges>
    <edge id="e" from="A" to="B" numLanes="1" speed="13.89"/>
</edges>
