<edges>
    <!-- input order west, mid, east; netconvert writes them sorted by id: east, mid, west -->
    <edge id="west" from="W" to="M" numLanes="1" speed="13.89"/>
    <edge id="mid" from="M" to="E" numLanes="1" speed="13.89"/>
    <edge id="east" from="E" to="F" numLanes="1" speed="13.89"/>
</edges>
