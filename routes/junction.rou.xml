<?xml version="1.0" encoding="UTF-8"?>
<!-- Demand for networks/junction.net.xml: ~1.7k veh/h over the four approaches (E/W busier),
     turning shares ~20 % left / ~20 % right, plus bicycles and pedestrians. -->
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
    <vTypeDistribution id="mixed" vTypes="car impatient truck" probabilities="0.75 0.15 0.10"/>

    <vType id="bicycle" vClass="bicycle" length="1.60" width="0.65" minGap="0.50" accel="1.2" decel="3.0"
           emergencyDecel="7.0" sigma="0.5" tau="1.0" maxSpeed="6.00" speedFactor="normc(0.85,0.10,0.60,1.10)"
           guiShape="bicycle" color="0.10,0.70,0.20"/>

    <vType id="pedestrian" vClass="pedestrian" length="0.25" width="0.50" minGap="0.25"
           speedFactor="normc(1.00,0.10,0.70,1.30)" color="1.00,0.80,0.00"/>

    <!-- ego route (northbound from the south arm, left-turn lane, protected/permissive left turn, exit west); the evaluator inserts the ego vehicle itself -->
    <route id="ego" edges="south_in west_out"/>

    <!-- motor traffic, Poisson arrivals over one hour; rates in veh/h in the comments -->
    <flow id="n_s" type="mixed" begin="0" end="3600" period="exp(0.066667)" from="north_in" to="south_out" departLane="best" departSpeed="max"/> <!-- 240 -->
    <flow id="n_w" type="mixed" begin="0" end="3600" period="exp(0.022222)" from="north_in" to="west_out" departLane="best" departSpeed="max"/> <!-- 80 -->
    <flow id="n_e" type="mixed" begin="0" end="3600" period="exp(0.019444)" from="north_in" to="east_out" departLane="best" departSpeed="max"/> <!-- 70 -->
    <flow id="e_w" type="mixed" begin="0" end="3600" period="exp(0.083333)" from="east_in" to="west_out" departLane="best" departSpeed="max"/> <!-- 300 -->
    <flow id="e_n" type="mixed" begin="0" end="3600" period="exp(0.022222)" from="east_in" to="north_out" departLane="best" departSpeed="max"/> <!-- 80 -->
    <flow id="e_s" type="mixed" begin="0" end="3600" period="exp(0.025000)" from="east_in" to="south_out" departLane="best" departSpeed="max"/> <!-- 90 -->
    <flow id="s_n" type="mixed" begin="0" end="3600" period="exp(0.066667)" from="south_in" to="north_out" departLane="best" departSpeed="max"/> <!-- 240 -->
    <flow id="s_e" type="mixed" begin="0" end="3600" period="exp(0.022222)" from="south_in" to="east_out" departLane="best" departSpeed="max"/> <!-- 80 -->
    <flow id="s_w" type="mixed" begin="0" end="3600" period="exp(0.019444)" from="south_in" to="west_out" departLane="best" departSpeed="max"/> <!-- 70 -->
    <flow id="w_e" type="mixed" begin="0" end="3600" period="exp(0.083333)" from="west_in" to="east_out" departLane="best" departSpeed="max"/> <!-- 300 -->
    <flow id="w_s" type="mixed" begin="0" end="3600" period="exp(0.022222)" from="west_in" to="south_out" departLane="best" departSpeed="max"/> <!-- 80 -->
    <flow id="w_n" type="mixed" begin="0" end="3600" period="exp(0.025000)" from="west_in" to="north_out" departLane="best" departSpeed="max"/> <!-- 90 -->
    <!-- bicycles (mixed traffic on the vehicle lanes unless the net has bike lanes) -->
    <flow id="bike_n_s" type="bicycle" begin="0" end="3600" period="exp(0.005556)" from="north_in" to="south_out" departLane="best" departSpeed="max"/> <!-- 20 -->
    <flow id="bike_e_w" type="bicycle" begin="0" end="3600" period="exp(0.005556)" from="east_in" to="west_out" departLane="best" departSpeed="max"/> <!-- 20 -->
    <flow id="bike_s_n" type="bicycle" begin="0" end="3600" period="exp(0.005556)" from="south_in" to="north_out" departLane="best" departSpeed="max"/> <!-- 20 -->
    <flow id="bike_w_e" type="bicycle" begin="0" end="3600" period="exp(0.005556)" from="west_in" to="east_out" departLane="best" departSpeed="max"/> <!-- 20 -->
    <!-- pedestrians on the sidewalks and crossings; rates in persons/h -->
    <personFlow id="ped_n_s" type="pedestrian" begin="0" end="3600" period="exp(0.011111)"><walk from="north_in" to="south_out"/></personFlow> <!-- 40 -->
    <personFlow id="ped_e_w" type="pedestrian" begin="0" end="3600" period="exp(0.011111)"><walk from="east_in" to="west_out"/></personFlow> <!-- 40 -->
    <personFlow id="ped_s_n" type="pedestrian" begin="0" end="3600" period="exp(0.011111)"><walk from="south_in" to="north_out"/></personFlow> <!-- 40 -->
    <personFlow id="ped_w_e" type="pedestrian" begin="0" end="3600" period="exp(0.011111)"><walk from="west_in" to="east_out"/></personFlow> <!-- 40 -->
    <personFlow id="ped_n_w" type="pedestrian" begin="0" end="3600" period="exp(0.005556)"><walk from="north_in" to="west_out"/></personFlow> <!-- 20 -->
    <personFlow id="ped_e_n" type="pedestrian" begin="0" end="3600" period="exp(0.005556)"><walk from="east_in" to="north_out"/></personFlow> <!-- 20 -->
    <personFlow id="ped_s_e" type="pedestrian" begin="0" end="3600" period="exp(0.005556)"><walk from="south_in" to="east_out"/></personFlow> <!-- 20 -->
    <personFlow id="ped_w_s" type="pedestrian" begin="0" end="3600" period="exp(0.005556)"><walk from="west_in" to="south_out"/></personFlow> <!-- 20 -->
</routes>
