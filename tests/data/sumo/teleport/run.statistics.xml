<?xml version="1.0" encoding="UTF-8"?>


<statistics xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/statistic_file.xsd">
    <vehicles loaded="30" inserted="25" running="13" waiting="5"/>
    <teleports total="3" jam="0" yield="3" wrongLane="0"/>
    <safety collisions="0" emergencyStops="0"/>
    <persons loaded="0" running="0" jammed="0"/>
    <vehicleTripStatistics count="25" routeLength="324.748600" speed="0.805242" duration="411.680000" waitingTime="381.120000" timeLoss="386.419000" departDelay="12.400000" departDelayWaiting="466.000000" totalTravelTime="10292.000" totalDepartDelay="2640.000"/>
    <pedestrianStatistics number="0" routeLength="0.000000" duration="0.000000" timeLoss="0.000000"/>
    <rideStatistics number="0"/>
    <transportStatistics number="0"/>
</statistics>
