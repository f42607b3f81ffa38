<edges>
    <edge id="A" from="a0" to="a1" numLanes="2" speed="13.89"/>
    <edge id="F" from="f0" to="f1" numLanes="2" speed="25"/>
</edges>
