<nodes>
    <!-- two independent corridors: A (3 lanes straight on) and B (3 lanes splitting at MB) -->
    <node id="A0" x="0" y="0"/>
    <node id="MA" x="300" y="0" type="priority"/>
    <node id="A1" x="600" y="0"/>
    <node id="B0" x="0" y="200"/>
    <node id="MB" x="300" y="200" type="priority"/>
    <node id="B1" x="600" y="200"/>
    <node id="BR" x="300" y="0.5"/>
</nodes>
