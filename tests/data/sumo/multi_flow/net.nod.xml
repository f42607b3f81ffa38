<nodes>
    <!-- ids deliberately not in alphabetical order of the route direction -->
    <node id="W" x="0" y="0"/>
    <node id="M" x="300" y="0"/>
    <node id="E" x="500" y="0"/>
    <node id="F" x="700" y="0"/>
</nodes>
