<connections>
    <!-- the main road through J (a 15 m via) and K (10 m); the side road straight across J -->
    <connection from="in" to="mid" fromLane="0" toLane="0" length="15" speed="13.89"/>
    <connection from="mid" to="out" fromLane="0" toLane="0" length="10" speed="13.89"/>
    <connection from="c_in" to="c_out" fromLane="0" toLane="0" length="15" speed="13.89"/>
</connections>
