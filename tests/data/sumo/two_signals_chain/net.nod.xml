<nodes>
    <node id="A" x="0" y="0"/>
    <node id="B" x="300" y="0" type="traffic_light"/>
    <node id="C" x="450" y="0" type="traffic_light"/>
    <node id="D" x="650" y="0"/>
</nodes>
