<routes>
    <!-- no dawdling, no speed spread: every difference comes from lane changing -->
    <vType id="car" sigma="0" speedDev="0"/>
    <vType id="slow" sigma="0" speedDev="0" maxSpeed="8"/>
    <vType id="mid" sigma="0" speedDev="0" maxSpeed="20"/>
    <vType id="truck" sigma="0" speedDev="0" maxSpeed="15"/>
    <route id="rA" edges="A"/>
    <route id="rF" edges="F"/>
    <!-- sorted by departure time, as SUMO requires -->
    <vehicle id="slowA0" type="slow" route="rA" depart="0" departLane="0" departSpeed="max"/>
    <vehicle id="truckF0" type="truck" route="rF" depart="0" departLane="0" departSpeed="max"/>
    <flow id="carF" type="car" route="rF" begin="2" end="200" period="5" departLane="first" departSpeed="max"/>
    <flow id="carA" type="car" route="rA" begin="3" end="240" period="6" departLane="first" departSpeed="max"/>
    <vehicle id="midF20" type="mid" route="rF" depart="20" departLane="0" departSpeed="max"/>
    <vehicle id="truckF50" type="truck" route="rF" depart="50" departLane="0" departSpeed="max"/>
    <vehicle id="slowA60" type="slow" route="rA" depart="60" departLane="0" departSpeed="max"/>
    <vehicle id="midF90" type="mid" route="rF" depart="90" departLane="0" departSpeed="max"/>
    <vehicle id="slowA120" type="slow" route="rA" depart="120" departLane="0" departSpeed="max"/>
    <vehicle id="truckF130" type="truck" route="rF" depart="130" departLane="0" departSpeed="max"/>
</routes>
