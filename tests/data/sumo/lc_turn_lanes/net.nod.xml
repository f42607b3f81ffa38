<nodes>
    <!-- U (2 lanes, 300 m) feeds the approach W (3 lanes, 400 m) to a priority junction J -->
    <node id="u0" x="-300" y="0"/>
    <node id="w0" x="0" y="0" type="priority"/>
    <node id="J" x="400" y="0" type="priority"/>
    <node id="e1" x="600" y="0"/>
    <node id="n1" x="400" y="200"/>
    <node id="s1" x="400" y="-200"/>
</nodes>
