<edges>
    <edge id="AB" from="A" to="B" numLanes="1" speed="16.67"/>
    <edge id="BC" from="B" to="C" numLanes="1" speed="16.67"/>
    <edge id="CD" from="C" to="D" numLanes="1" speed="16.67"/>
</edges>
