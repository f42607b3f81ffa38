<nodes>
    <node id="X" x="0" y="0" type="traffic_light"/>
    <node id="W" x="-200" y="0"/>
    <node id="E" x="200" y="0"/>
    <node id="S" x="0" y="-200"/>
    <node id="N" x="0" y="200"/>
</nodes>
