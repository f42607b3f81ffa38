<nodes>
    <!-- A: 2 lanes at 13.89 m/s (50 km/h: congested() holds, overtaking on the right allowed) -->
    <node id="a0" x="0" y="0"/>
    <node id="a1" x="1500" y="0"/>
    <!-- F: 2 lanes at 25 m/s (90 km/h: no overtaking on the right) -->
    <node id="f0" x="0" y="200"/>
    <node id="f1" x="2500" y="200"/>
</nodes>
