<connections>
    <!-- both roads straight across J on 15 m vias -->
    <connection from="in" to="out" fromLane="0" toLane="0" length="15" speed="13.89"/>
    <connection from="c_in" to="c_out" fromLane="0" toLane="0" length="15" speed="13.89"/>
</connections>
