<nodes>
    <node id="S_a" x="0" y="0"/>
    <node id="S" x="500" y="0" type="traffic_light"/>
    <node id="S_c" x="700" y="0"/>
    <node id="P_a" x="0" y="-50"/>
    <node id="P" x="500" y="-50" type="traffic_light"/>
    <node id="P_c" x="700" y="-50"/>
    <node id="R_a" x="0" y="-100"/>
    <node id="R" x="500" y="-100" type="traffic_light"/>
    <node id="R_c" x="700" y="-100"/>
    <node id="Y14p6_a" x="0" y="-150"/>
    <node id="Y14p6" x="500" y="-150" type="traffic_light"/>
    <node id="Y14p6_c" x="700" y="-150"/>
    <node id="Y14p67_a" x="0" y="-200"/>
    <node id="Y14p67" x="500" y="-200" type="traffic_light"/>
    <node id="Y14p67_c" x="700" y="-200"/>
    <node id="Y15_a" x="0" y="-250"/>
    <node id="Y15" x="500" y="-250" type="traffic_light"/>
    <node id="Y15_c" x="700" y="-250"/>
    <node id="Y15p67_a" x="0" y="-300"/>
    <node id="Y15p67" x="500" y="-300" type="traffic_light"/>
    <node id="Y15p67_c" x="700" y="-300"/>
    <node id="Y30_a" x="0" y="-350"/>
    <node id="Y30" x="500" y="-350" type="traffic_light"/>
    <node id="Y30_c" x="700" y="-350"/>
    <node id="R3_a" x="0" y="-400"/>
    <node id="R3" x="500" y="-400" type="traffic_light"/>
    <node id="R3_c" x="700" y="-400"/>
    <node id="R5_a" x="0" y="-450"/>
    <node id="R5" x="500" y="-450" type="traffic_light"/>
    <node id="R5_c" x="700" y="-450"/>
    <node id="R14p6_a" x="0" y="-500"/>
    <node id="R14p6" x="500" y="-500" type="traffic_light"/>
    <node id="R14p6_c" x="700" y="-500"/>
    <node id="R15_a" x="0" y="-550"/>
    <node id="R15" x="500" y="-550" type="traffic_light"/>
    <node id="R15_c" x="700" y="-550"/>
</nodes>
