<?xml version="1.0" encoding="UTF-8"?>
<!-- Demand for networks/arterial.net.xml: 480 veh/h through traffic per direction on the
     arterial, turning traffic to/from the six side streets (~1.9k veh/h in all), bicycles and
     pedestrians along the sidewalks and across the arterial. -->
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
    <vTypeDistribution id="mixed" vTypes="car impatient truck" probabilities="0.77 0.15 0.08"/>

    <vType id="bicycle" vClass="bicycle" length="1.60" width="0.65" minGap="0.50" accel="1.2" decel="3.0"
           emergencyDecel="7.0" sigma="0.5" tau="1.0" maxSpeed="6.00" speedFactor="normc(0.85,0.10,0.60,1.10)"
           guiShape="bicycle" color="0.10,0.70,0.20"/>

    <vType id="pedestrian" vClass="pedestrian" length="0.25" width="0.50" minGap="0.25"
           speedFactor="normc(1.00,0.10,0.70,1.30)" color="1.00,0.80,0.00"/>

    <!-- ego route (eastbound along the arterial straight through the signalised junctions J1, J2 and J3); the evaluator inserts the ego vehicle itself -->
    <route id="ego" edges="W_J1 J1_J2 J2_J3 J3_E"/>

    <!-- motor traffic, Poisson arrivals over one hour; rates in veh/h in the comments -->
    <flow id="art_e" type="mixed" begin="0" end="3600" period="exp(0.133333)" from="W_J1" to="J3_E" departLane="best" departSpeed="max"/> <!-- 480 -->
    <flow id="art_w" type="mixed" begin="0" end="3600" period="exp(0.133333)" from="E_J3" to="J1_W" departLane="best" departSpeed="max"/> <!-- 480 -->
    <flow id="e_n1" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="W_J1" to="J1_N1" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="e_s1" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="W_J1" to="J1_S1" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="w_n1" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="E_J3" to="J1_N1" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="w_s1" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="E_J3" to="J1_S1" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="n1_e" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="N1_J1" to="J3_E" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="n1_w" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="N1_J1" to="J1_W" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="n1_s1" type="mixed" begin="0" end="3600" period="exp(0.005556)" from="N1_J1" to="J1_S1" departLane="best" departSpeed="max"/> <!-- 20 -->
    <flow id="s1_e" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="S1_J1" to="J3_E" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="s1_w" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="S1_J1" to="J1_W" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="s1_n1" type="mixed" begin="0" end="3600" period="exp(0.005556)" from="S1_J1" to="J1_N1" departLane="best" departSpeed="max"/> <!-- 20 -->
    <flow id="e_n2" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="W_J1" to="J2_N2" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="e_s2" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="W_J1" to="J2_S2" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="w_n2" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="E_J3" to="J2_N2" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="w_s2" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="E_J3" to="J2_S2" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="n2_e" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="N2_J2" to="J3_E" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="n2_w" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="N2_J2" to="J1_W" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="n2_s2" type="mixed" begin="0" end="3600" period="exp(0.005556)" from="N2_J2" to="J2_S2" departLane="best" departSpeed="max"/> <!-- 20 -->
    <flow id="s2_e" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="S2_J2" to="J3_E" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="s2_w" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="S2_J2" to="J1_W" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="s2_n2" type="mixed" begin="0" end="3600" period="exp(0.005556)" from="S2_J2" to="J2_N2" departLane="best" departSpeed="max"/> <!-- 20 -->
    <flow id="e_n3" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="W_J1" to="J3_N3" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="e_s3" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="W_J1" to="J3_S3" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="w_n3" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="E_J3" to="J3_N3" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="w_s3" type="mixed" begin="0" end="3600" period="exp(0.008333)" from="E_J3" to="J3_S3" departLane="best" departSpeed="max"/> <!-- 30 -->
    <flow id="n3_e" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="N3_J3" to="J3_E" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="n3_w" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="N3_J3" to="J1_W" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="n3_s3" type="mixed" begin="0" end="3600" period="exp(0.005556)" from="N3_J3" to="J3_S3" departLane="best" departSpeed="max"/> <!-- 20 -->
    <flow id="s3_e" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="S3_J3" to="J3_E" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="s3_w" type="mixed" begin="0" end="3600" period="exp(0.011111)" from="S3_J3" to="J1_W" departLane="best" departSpeed="max"/> <!-- 40 -->
    <flow id="s3_n3" type="mixed" begin="0" end="3600" period="exp(0.005556)" from="S3_J3" to="J3_N3" departLane="best" departSpeed="max"/> <!-- 20 -->
    <!-- bicycles (mixed traffic on the vehicle lanes unless the net has bike lanes) -->
    <flow id="bike_e" type="bicycle" begin="0" end="3600" period="exp(0.006944)" from="W_J1" to="J3_E" departLane="best" departSpeed="max"/> <!-- 25 -->
    <flow id="bike_w" type="bicycle" begin="0" end="3600" period="exp(0.006944)" from="E_J3" to="J1_W" departLane="best" departSpeed="max"/> <!-- 25 -->
    <!-- pedestrians on the sidewalks and crossings; rates in persons/h -->
    <personFlow id="ped_e" type="pedestrian" begin="0" end="3600" period="exp(0.013889)"><walk from="W_J1" to="J3_E"/></personFlow> <!-- 50 -->
    <personFlow id="ped_w" type="pedestrian" begin="0" end="3600" period="exp(0.013889)"><walk from="E_J3" to="J1_W"/></personFlow> <!-- 50 -->
    <personFlow id="ped_n1_s1" type="pedestrian" begin="0" end="3600" period="exp(0.006944)"><walk from="N1_J1" to="J1_S1"/></personFlow> <!-- 25 -->
    <personFlow id="ped_s1_n1" type="pedestrian" begin="0" end="3600" period="exp(0.006944)"><walk from="S1_J1" to="J1_N1"/></personFlow> <!-- 25 -->
    <personFlow id="ped_n2_s2" type="pedestrian" begin="0" end="3600" period="exp(0.006944)"><walk from="N2_J2" to="J2_S2"/></personFlow> <!-- 25 -->
    <personFlow id="ped_s2_n2" type="pedestrian" begin="0" end="3600" period="exp(0.006944)"><walk from="S2_J2" to="J2_N2"/></personFlow> <!-- 25 -->
    <personFlow id="ped_n3_s3" type="pedestrian" begin="0" end="3600" period="exp(0.006944)"><walk from="N3_J3" to="J3_S3"/></personFlow> <!-- 25 -->
    <personFlow id="ped_s3_n3" type="pedestrian" begin="0" end="3600" period="exp(0.006944)"><walk from="S3_J3" to="J3_N3"/></personFlow> <!-- 25 -->
</routes>
