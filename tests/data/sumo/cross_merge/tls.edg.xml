<edges>
    <!-- west-east is the major road (priority 2), north-south minor (priority 1) -->
    <edge id="WX" from="W" to="X" numLanes="1" speed="13.89" priority="2"/>
    <edge id="XE" from="X" to="E" numLanes="1" speed="13.89" priority="2"/>
    <edge id="EX" from="E" to="X" numLanes="1" speed="13.89" priority="2"/>
    <edge id="XW" from="X" to="W" numLanes="1" speed="13.89" priority="2"/>
    <edge id="SX" from="S" to="X" numLanes="1" speed="13.89" priority="1"/>
    <edge id="XN" from="X" to="N" numLanes="1" speed="13.89" priority="1"/>
    <edge id="NX" from="N" to="X" numLanes="1" speed="13.89" priority="1"/>
    <edge id="XS" from="X" to="S" numLanes="1" speed="13.89" priority="1"/>
</edges>
