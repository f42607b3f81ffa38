<nodes>
    <node id="a0" x="0" y="0"/>
    <node id="a1" x="2000" y="0"/>
</nodes>
