<nodes>
    <!-- one priority junction J with a single straight movement; its internal lane has the
         length and speed limit given in net.con.xml -->
    <node id="W" x="0" y="0"/>
    <node id="J" x="300" y="0" type="priority"/>
    <node id="E" x="520" y="0"/>
</nodes>
