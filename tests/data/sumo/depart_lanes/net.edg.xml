<edges>
    <edge id="a_in" from="A0" to="MA" numLanes="3" speed="13.89"/>
    <edge id="a_out" from="MA" to="A1" numLanes="3" speed="13.89"/>
    <edge id="b_in" from="B0" to="MB" numLanes="3" speed="13.89"/>
    <edge id="b_out" from="MB" to="B1" numLanes="2" speed="13.89"/>
    <edge id="b_right" from="MB" to="BR" numLanes="1" speed="13.89"/>
</edges>
