<nodes>
    <!-- one signalised junction J (netconvert's default program)
         with a single straight movement; its internal lane has the
         length and speed limit given in sig.con.xml -->
    <node id="W" x="0" y="0"/>
    <node id="J" x="300" y="0" type="traffic_light"/>
    <node id="E" x="520" y="0"/>
</nodes>
