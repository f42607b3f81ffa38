<nodes>
    <!-- a main road W-J-K-E with a priority junction J, crossed by a side road N-J-S (c_in, c_out; named to come first, as at J) that has
         no traffic (it only gives J foes, so the main road's via must be kept clear), and a
         signal K whose long red makes the queue on mid spill back over J onto in -->
    <node id="W" x="0" y="0"/>
    <node id="J" x="300" y="0" type="priority"/>
    <node id="K" x="400" y="0" type="traffic_light"/>
    <node id="E" x="700" y="0"/>
    <node id="N" x="300" y="200"/>
    <node id="S" x="300" y="-200"/>
</nodes>
