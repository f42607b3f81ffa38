<connections>
    <!-- A: each lane straight on to the same lane; B: lane 0 turns right, lanes 1 and 2 go on -->
    <connection from="a_in" to="a_out" fromLane="0" toLane="0"/>
    <connection from="a_in" to="a_out" fromLane="1" toLane="1"/>
    <connection from="a_in" to="a_out" fromLane="2" toLane="2"/>
    <connection from="b_in" to="b_right" fromLane="0" toLane="0"/>
    <connection from="b_in" to="b_out" fromLane="1" toLane="0"/>
    <connection from="b_in" to="b_out" fromLane="2" toLane="1"/>
</connections>
