<?xml version="1.0" encoding="UTF-8"?>


<collisions xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/collision_file.xsd">
    <collision time="17.000" type="collision" lane="XE_0" pos="10.780000" collider="fn.0" victim="fw.0" colliderType="det" victimType="det" colliderSpeed="13.890000" victimSpeed="13.890000"/>
    <collision time="17.000" type="collision" lane="XE_0" pos="10.780000" collider="fs.0" victim="fn.0" colliderType="det" victimType="det" colliderSpeed="13.890000" victimSpeed="13.890000"/>
    <collision time="41.000" type="collision" lane="XE_0" pos="10.780000" collider="fn.2" victim="fw.3" colliderType="det" victimType="det" colliderSpeed="13.890000" victimSpeed="13.890000"/>
    <collision time="57.000" type="collision" lane="XE_0" pos="10.780000" collider="fs.4" victim="fw.5" colliderType="det" victimType="det" colliderSpeed="13.890000" victimSpeed="13.890000"/>
    <collision time="65.000" type="collision" lane="XE_0" pos="10.780000" collider="fn.4" victim="fw.6" colliderType="det" victimType="det" colliderSpeed="13.890000" victimSpeed="13.890000"/>
    <collision time="77.000" type="collision" lane="XE_0" pos="10.780000" collider="fs.6" victim="fn.5" colliderType="det" victimType="det" colliderSpeed="13.890000" victimSpeed="13.890000"/>
    <collision time="89.000" type="collision" lane="XE_0" pos="10.780000" collider="fn.6" victim="fw.9" colliderType="det" victimType="det" colliderSpeed="13.890000" victimSpeed="13.890000"/>
    <collision time="97.000" type="collision" lane="XE_0" pos="10.780000" collider="fs.8" victim="fw.10" colliderType="det" victimType="det" colliderSpeed="13.890000" victimSpeed="13.890000"/>
    <collision time="113.000" type="collision" lane="XE_0" pos="10.780000" collider="fn.8" victim="fw.12" colliderType="det" victimType="det" colliderSpeed="13.890000" victimSpeed="13.890000"/>
</collisions>
