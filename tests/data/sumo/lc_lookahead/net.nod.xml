<nodes>
    <!-- e0 (100 m), nine 25 m edges, e10 (300 m); all 2 lanes; only lane 1 of e9 leads on to e10 -->
    <node id="n0" x="0" y="0" type="priority"/>
    <node id="n1" x="100" y="0" type="priority"/>
    <node id="n2" x="125" y="0" type="priority"/>
    <node id="n3" x="150" y="0" type="priority"/>
    <node id="n4" x="175" y="0" type="priority"/>
    <node id="n5" x="200" y="0" type="priority"/>
    <node id="n6" x="225" y="0" type="priority"/>
    <node id="n7" x="250" y="0" type="priority"/>
    <node id="n8" x="275" y="0" type="priority"/>
    <node id="n9" x="300" y="0" type="priority"/>
    <node id="n10" x="325" y="0" type="priority"/>
    <node id="n11" x="625" y="0"/>
</nodes>
