<nodes>
    <node id="A" x="0" y="0"/>
    <node id="J" x="200" y="0" type="traffic_light"/>
    <node id="K" x="350" y="0"/>
    <node id="B" x="550" y="0"/>
    <node id="A2" x="0" y="-50"/>
    <node id="J2" x="200" y="-50" type="traffic_light"/>
    <node id="K2" x="230" y="-50" type="traffic_light"/>
    <node id="B2" x="430" y="-50"/>
</nodes>
