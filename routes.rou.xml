<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 04:43:27.960703 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/work/main/networks/arterial.net.xml"/>
    <output-trip-file value="/tmp/generated.trips.xml"/>
    <prefix value="bg"/>
    <vehicle-class value="passenger"/>
    <fringe-factor value="5"/>
    <seed value="0"/>
    <min-distance value="100.0"/>
    <end value="180.0"/>
    <insertion-density value="60.0"/>
</configuration>
-->

<!-- generated on 2026-12-12T04:43:27.952737+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/arterial.net.xml"/>
        <route-files value="/tmp/generated.trips.xml"/>
    </input>

    <output>
        <output-file value="routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="bg_passenger" vClass="passenger"/>
    <vehicle id="bg0" type="bg_passenger" depart="0.00">
        <route edges="S3_J3 J3_J2"/>
    </vehicle>
    <vehicle id="bg1" type="bg_passenger" depart="7.60">
        <route edges="N2_J2 J2_J1 J1_W"/>
    </vehicle>
    <vehicle id="bg2" type="bg_passenger" depart="15.21">
        <route edges="S3_J3 J3_J2 J2_J1 J1_W"/>
    </vehicle>
    <vehicle id="bg3" type="bg_passenger" depart="22.81">
        <route edges="N3_J3 J3_J2 J2_S2"/>
    </vehicle>
    <vehicle id="bg4" type="bg_passenger" depart="30.41">
        <route edges="W_J1 J1_J2 J2_N2"/>
    </vehicle>
    <vehicle id="bg5" type="bg_passenger" depart="38.02">
        <route edges="S1_J1 J1_W"/>
    </vehicle>
    <vehicle id="bg6" type="bg_passenger" depart="45.62">
        <route edges="W_J1 J1_J2 J2_J3 J3_S3"/>
    </vehicle>
    <vehicle id="bg7" type="bg_passenger" depart="53.22">
        <route edges="N1_J1 J1_J2 J2_J3 J3_E"/>
    </vehicle>
    <vehicle id="bg8" type="bg_passenger" depart="60.83">
        <route edges="W_J1 J1_J2 J2_J3 J3_E"/>
    </vehicle>
    <vehicle id="bg9" type="bg_passenger" depart="68.43">
        <route edges="N3_J3 J3_J2 J2_J1 J1_N1"/>
    </vehicle>
    <vehicle id="bg10" type="bg_passenger" depart="76.03">
        <route edges="N3_J3 J3_J2 J2_S2"/>
    </vehicle>
    <vehicle id="bg11" type="bg_passenger" depart="83.64">
        <route edges="W_J1 J1_J2 J2_J3 J3_S3"/>
    </vehicle>
    <vehicle id="bg12" type="bg_passenger" depart="91.24">
        <route edges="N1_J1 J1_J2 J2_J3 J3_N3"/>
    </vehicle>
    <vehicle id="bg13" type="bg_passenger" depart="98.84">
        <route edges="S1_J1 J1_J2"/>
    </vehicle>
    <vehicle id="bg14" type="bg_passenger" depart="106.45">
        <route edges="S2_J2 J2_J3"/>
    </vehicle>
    <vehicle id="bg15" type="bg_passenger" depart="114.05">
        <route edges="S3_J3 J3_E"/>
    </vehicle>
    <vehicle id="bg16" type="bg_passenger" depart="121.65">
        <route edges="E_J3 J3_J2 J2_N2"/>
    </vehicle>
    <vehicle id="bg17" type="bg_passenger" depart="129.26">
        <route edges="S3_J3 J3_J2 J2_J1 J1_S1"/>
    </vehicle>
    <vehicle id="bg18" type="bg_passenger" depart="136.86">
        <route edges="N2_J2 J2_J3 J3_N3"/>
    </vehicle>
    <vehicle id="bg19" type="bg_passenger" depart="144.46">
        <route edges="J3_J2 J2_S2"/>
    </vehicle>
    <vehicle id="bg20" type="bg_passenger" depart="152.07">
        <route edges="N1_J1 J1_J2 J2_J3 J3_S3"/>
    </vehicle>
    <vehicle id="bg21" type="bg_passenger" depart="159.67">
        <route edges="S3_J3 J3_J2 J2_N2"/>
    </vehicle>
    <vehicle id="bg22" type="bg_passenger" depart="167.27">
        <route edges="E_J3 J3_J2 J2_J1 J1_W"/>
    </vehicle>
    <vehicle id="bg23" type="bg_passenger" depart="174.88">
        <route edges="N3_J3 J3_S3"/>
    </vehicle>
</routes>
