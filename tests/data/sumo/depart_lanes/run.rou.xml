<routes>
    <!-- default passenger car (sigma 0.5, speedDev 0.1) that never changes lanes, so the insertion
         lane is kept to the end of the route. Listed vehicles depart at 0 only: SUMO draws their
         speed factors when it reads them, sasim when they are due -->
    <vType id="car" lcStrategic="-1" lcCooperative="-1" lcSpeedGain="0" lcKeepRight="0"/>
    <!-- short cars fit behind a leader that refuses a car: they show SUMO's refused-lane memory -->
    <vType id="short" length="3" minGap="1" lcStrategic="-1" lcCooperative="-1" lcSpeedGain="0" lcKeepRight="0"/>
    <route id="ra" edges="a_in a_out"/>
    <route id="rb" edges="b_in b_out"/>
    <route id="rr" edges="b_in b_right"/>
    <vehicle id="a_given2" type="car" route="ra" depart="0" departLane="2"/>
    <vehicle id="b_given0" type="car" route="rr" depart="0" departLane="0"/>
    <vehicle id="a_freePos" type="car" route="ra" depart="0" departPos="60" departLane="free"/>
    <flow id="a_free" type="car" route="ra" begin="0" end="120" period="2" departLane="free"/>
    <flow id="a_random" type="car" route="ra" begin="0" end="120" probability="0.4" departLane="random"/>
    <flow id="b_best" type="car" route="rb" begin="0" end="120" period="2" departLane="best"/>
    <flow id="b_bestRight" type="car" route="rr" begin="0" end="120" period="4" departLane="best"/>
    <flow id="a_first" type="car" route="ra" begin="1" end="120" period="5" departLane="first"/>
    <flow id="b_allowed" type="car" route="rb" begin="1" end="120" probability="0.3" departLane="allowed"/>
    <flow id="a_short" type="short" route="ra" begin="2" end="120" period="3" departLane="first"/>
    <flow id="b_short" type="short" route="rb" begin="2" end="120" period="3" departLane="best"/>
    <flow id="b_given0s" type="car" route="rr" begin="3" end="120" period="7" departLane="0"/>
</routes>
