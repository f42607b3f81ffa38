<nodes>
    <!-- a two-way main road W-J-E and a one-way side road N-J-S crossing it at the priority
         junction J: the side road's vehicles yield to both main streams, and every vehicle meets
         the ones inside the junction where the internal lanes cross (MSLink::getLeaderInfo) -->
    <node id="W" x="0" y="0"/>
    <node id="J" x="300" y="0" type="priority"/>
    <node id="E" x="600" y="0"/>
    <node id="N" x="300" y="200"/>
    <node id="S" x="300" y="-200"/>
</nodes>
