<nodes>
    <node id="n0" x="0" y="0"/>
    <node id="n1" x="600" y="0"/>
    <node id="n2" x="1100" y="0"/>
</nodes>
