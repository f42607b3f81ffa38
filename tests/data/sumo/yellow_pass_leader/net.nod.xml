<nodes>
    <node id="A" x="0" y="0"/>
    <node id="B" x="400" y="0" type="traffic_light"/>
    <node id="C" x="700" y="0" type="traffic_light"/>
    <node id="D" x="1000" y="0"/>
</nodes>
