<?xml version="1.0" encoding="UTF-8"?>


<lanechanges>
    <change id="v" type="car" time="2.000" from="e0_0" to="e0_1" dir="1" speed="13.8900000000" pos="32.8800000000" reason="strategic|urgent" leaderGap="None" leaderSecureGap="None" leaderSpeed="None" followerGap="None" followerSecureGap="None" followerSpeed="None" origLeaderGap="None" origLeaderSecureGap="None" origLeaderSpeed="None"/>
</lanechanges>
