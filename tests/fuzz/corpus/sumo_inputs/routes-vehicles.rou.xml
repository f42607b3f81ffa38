0<routes>
    <vType id="t" speedFactor="1.1"/>
    <vehicle id="v0" type="t" depart="3" departPos="20" departSpeed="max"><route edges="WC CE"/></vehicle>
    <vehicle id="v1" depart="5.5" departSpeed="2"><route edges="NC CS"/></vehicle>
</routes>
