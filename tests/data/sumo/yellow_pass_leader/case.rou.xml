<routes>
    <!-- Dawdling drivers (sigma 0.5) of fixed speed factors: `follow` (max 18.337 m/s) runs close
         behind the slower `lead` (max 16.67 m/s). At the yellow onset at B (step 3) `lead` is 7.5 m
         past the line and `follow` 18.6 m before it at 15.35 m/s, too close to stop. The flow
         (default passenger type) then meets both lights for 300 s. -->
    <vType id="slow" speedFactor="1" speedDev="0"/>
    <vType id="fast" speedFactor="1.1" speedDev="0"/>
    <vehicle id="lead" type="slow" depart="0" departPos="376" departSpeed="16.5"><route edges="AB BC CD"/></vehicle>
    <vehicle id="follow" type="fast" depart="0" departPos="350" departSpeed="16.5"><route edges="AB BC CD"/></vehicle>
    <vehicle id="third" type="fast" depart="0" departPos="320" departSpeed="16"><route edges="AB BC CD"/></vehicle>
    <flow id="f" begin="5" end="250" period="5"><route edges="AB BC CD"/></flow>
</routes>
