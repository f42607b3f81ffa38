<nodes>
    <!-- a main road W-J-E and a side road N-J-S crossing it at the priority junction J: the side
         road's vehicles yield to the main road's (SUMO's gap decision, MSLink::blockedByFoe) -->
    <node id="W" x="0" y="0"/>
    <node id="J" x="300" y="0" type="priority"/>
    <node id="E" x="600" y="0"/>
    <node id="N" x="300" y="200"/>
    <node id="S" x="300" y="-200"/>
</nodes>
