<routes>
    <vType id="det" sigma="0" speedDev="0"/>
    <!-- two turning streams merge into XE: right turn from the south, left turn from the north;
         plus the west-east through stream (major road in the priority variant) -->
    <flow id="fs" type="det" begin="0" end="120" period="10"><route edges="SX XE"/></flow>
    <flow id="fn" type="det" begin="0" end="120" period="12"><route edges="NX XE"/></flow>
    <flow id="fw" type="det" begin="0" end="120" period="8"><route edges="WX XE"/></flow>
</routes>
