<?xml version="1.0" encoding="UTF-8"?>
<!-- Demand for networks/highway_merge.net.xml: 2700 veh/h on the 3-lane main carriageway and
     450 veh/h from the on-ramp (motor vehicles only, 12 % trucks). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <!-- passenger cars: Krauss car-following, normal drivers -->
    <vType id="car" vClass="passenger" length="4.60" width="1.80" minGap="2.50" accel="2.6" decel="4.5"
           emergencyDecel="9.0" sigma="0.5" tau="1.0" speedFactor="normc(1.00,0.10,0.80,1.20)"
           color="0.75,0.75,0.75"/>
    <!-- heavy goods vehicles: long, sluggish, limited to 90 km/h -->
    <vType id="truck" vClass="truck" length="12.00" width="2.50" height="3.60" minGap="3.00" accel="1.2"
           decel="4.0" emergencyDecel="7.0" sigma="0.5" tau="1.5" maxSpeed="25.00"
           speedFactor="normc(1.00,0.05,0.90,1.10)" guiShape="truck" color="0.20,0.40,0.80"/>
    <!-- impatient drivers: speeding, short headways, assertive lane changes, accept short gaps
         at junctions (impatience = 1) -->
    <vType id="impatient" vClass="passenger" length="4.60" width="1.80" minGap="1.50" accel="3.2" decel="5.0"
           emergencyDecel="9.0" sigma="0.6" tau="0.6" speedFactor="normc(1.20,0.05,1.10,1.30)"
           impatience="1.0" lcAssertive="2.0" lcSpeedGain="3.0" lcCooperative="0.3" lcKeepRight="0.5"
           jmTimegapMinor="0.5" color="0.90,0.20,0.10"/>
    <vTypeDistribution id="mixed" vTypes="car impatient truck" probabilities="0.73 0.15 0.12"/>

    <!-- ego route (on-ramp, acceleration lane, merge into the right-hand main lane before the lane drop at C); the evaluator inserts the ego vehicle itself -->
    <route id="ego" edges="ramp hw_accel hw_down"/>

    <!-- motor traffic, Poisson arrivals over one hour; rates in veh/h in the comments -->
    <flow id="main" type="mixed" begin="0" end="3600" period="exp(0.750000)" from="hw_up" to="hw_down" departLane="best" departSpeed="max"/> <!-- 2700 -->
    <flow id="onramp" type="mixed" begin="0" end="3600" period="exp(0.125000)" from="ramp" to="hw_down" departLane="best" departSpeed="max"/> <!-- 450 -->
</routes>
