<connections>
    <!-- U_1 feeds both W_1 and W_2 -->
    <connection from="U" to="W" fromLane="0" toLane="0"/>
    <connection from="U" to="W" fromLane="1" toLane="1"/>
    <connection from="U" to="W" fromLane="1" toLane="2"/>
    <!-- W: lane 0 turns right, lane 1 goes straight, lane 2 turns left -->
    <connection from="W" to="S" fromLane="0" toLane="0"/>
    <connection from="W" to="E" fromLane="1" toLane="0"/>
    <connection from="W" to="N" fromLane="2" toLane="0"/>
</connections>
