0<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0.5" length="5" minGap="2.5" maxSpeed="55.56" speedFactor="normc(1,0.1,0.2,2)"/>
    <route id="WE" edges="WC CE"/>
    <route id="EW" edges="EC CW"/>
    <route id="WN" edges="WC CN"/>
    <route id="NS" edges="NC CS"/>
    <route id="SN" edges="SC CN"/>
    <flow id="fWE" type="car" route="WE" begin="0" end="3600" probability="0.1"/>
    <flow id="fEW" type="car" route="EW" begin="0" end="3600" probability="0.1"/>
    <flow id="fWN" type="car" route="WN" begin="0" end="3600" probability="0.02"/>
    <flow id="fNS" type="car" route="NS" begin="0" end="3600" probability="0.05"/>
    <flow id="fSN" type="car" route="SN" begin="0" end="3600" probability="0.05"/>
</routes>
