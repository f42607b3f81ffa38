<nodes>
    <node id="W" x="0" y="0"/>
    <node id="J" x="500" y="0" type="traffic_light"/>
    <node id="E" x="700" y="0"/>
</nodes>
