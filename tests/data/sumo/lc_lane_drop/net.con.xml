<connections>
    <connection from="A" to="B" fromLane="1" toLane="0"/>
    <connection from="A" to="B" fromLane="2" toLane="1"/>
</connections>
