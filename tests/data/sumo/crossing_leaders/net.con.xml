<connections>
    <!-- straight across only: netconvert's own internal lanes (their shapes place the crossings) -->
    <connection from="w_in" to="e_out" fromLane="0" toLane="0"/>
    <connection from="e_in" to="w_out" fromLane="0" toLane="0"/>
    <connection from="c_in" to="c_out" fromLane="0" toLane="0"/>
</connections>
