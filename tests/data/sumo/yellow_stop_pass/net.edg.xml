<edges>
    <edge id="S_in" from="S_a" to="S" numLanes="1" speed="13.89"/>
    <edge id="S_out" from="S" to="S_c" numLanes="1" speed="13.89"/>
    <edge id="P_in" from="P_a" to="P" numLanes="1" speed="13.89"/>
    <edge id="P_out" from="P" to="P_c" numLanes="1" speed="13.89"/>
    <edge id="R_in" from="R_a" to="R" numLanes="1" speed="13.89"/>
    <edge id="R_out" from="R" to="R_c" numLanes="1" speed="13.89"/>
    <edge id="Y14p6_in" from="Y14p6_a" to="Y14p6" numLanes="1" speed="13.89"/>
    <edge id="Y14p6_out" from="Y14p6" to="Y14p6_c" numLanes="1" speed="13.89"/>
    <edge id="Y14p67_in" from="Y14p67_a" to="Y14p67" numLanes="1" speed="13.89"/>
    <edge id="Y14p67_out" from="Y14p67" to="Y14p67_c" numLanes="1" speed="13.89"/>
    <edge id="Y15_in" from="Y15_a" to="Y15" numLanes="1" speed="13.89"/>
    <edge id="Y15_out" from="Y15" to="Y15_c" numLanes="1" speed="13.89"/>
    <edge id="Y15p67_in" from="Y15p67_a" to="Y15p67" numLanes="1" speed="13.89"/>
    <edge id="Y15p67_out" from="Y15p67" to="Y15p67_c" numLanes="1" speed="13.89"/>
    <edge id="Y30_in" from="Y30_a" to="Y30" numLanes="1" speed="13.89"/>
    <edge id="Y30_out" from="Y30" to="Y30_c" numLanes="1" speed="13.89"/>
    <edge id="R3_in" from="R3_a" to="R3" numLanes="1" speed="13.89"/>
    <edge id="R3_out" from="R3" to="R3_c" numLanes="1" speed="13.89"/>
    <edge id="R5_in" from="R5_a" to="R5" numLanes="1" speed="13.89"/>
    <edge id="R5_out" from="R5" to="R5_c" numLanes="1" speed="13.89"/>
    <edge id="R14p6_in" from="R14p6_a" to="R14p6" numLanes="1" speed="13.89"/>
    <edge id="R14p6_out" from="R14p6" to="R14p6_c" numLanes="1" speed="13.89"/>
    <edge id="R15_in" from="R15_a" to="R15" numLanes="1" speed="13.89"/>
    <edge id="R15_out" from="R15" to="R15_c" numLanes="1" speed="13.89"/>
</edges>
