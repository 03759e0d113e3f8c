<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 05:07:22.373927 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/tmp/pytest-of-root/pytest-26/nets0/cross.net.xml"/>
    <output-trip-file value="/tmp/pytest-of-root/pytest-26/test_nan_planner_exits_2_and_k0/run/generated.trips.xml"/>
    <prefix value="bg"/>
    <vehicle-class value="passenger"/>
    <fringe-factor value="5"/>
    <seed value="0"/>
    <min-distance value="100.0"/>
    <end value="130.0"/>
    <insertion-density value="60.0"/>
</configuration>
-->

<!-- generated on 2026-12-12T05:07:22.367143+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/tmp/pytest-of-root/pytest-26/nets0/cross.net.xml"/>
        <route-files value="/tmp/pytest-of-root/pytest-26/test_nan_planner_exits_2_and_k0/run/generated.trips.xml"/>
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
        <route edges="s_in c_n"/>
    </vehicle>
    <vehicle id="bg1" type="bg_passenger" depart="12.95">
        <route edges="w_in c_n"/>
    </vehicle>
    <vehicle id="bg2" type="bg_passenger" depart="25.90">
        <route edges="n_in c_s"/>
    </vehicle>
    <vehicle id="bg3" type="bg_passenger" depart="38.85">
        <route edges="w_in c_s"/>
    </vehicle>
    <vehicle id="bg4" type="bg_passenger" depart="51.80">
        <route edges="n_in c_w"/>
    </vehicle>
    <vehicle id="bg5" type="bg_passenger" depart="64.74">
        <route edges="s_in c_n"/>
    </vehicle>
    <vehicle id="bg6" type="bg_passenger" depart="77.69">
        <route edges="n_in c_s"/>
    </vehicle>
    <vehicle id="bg7" type="bg_passenger" depart="90.64">
        <route edges="w_in c_s"/>
    </vehicle>
    <vehicle id="bg8" type="bg_passenger" depart="103.59">
        <route edges="n_in c_e"/>
    </vehicle>
    <vehicle id="bg9" type="bg_passenger" depart="116.54">
        <route edges="n_in c_s"/>
    </vehicle>
    <vehicle id="bg10" type="bg_passenger" depart="129.49">
        <route edges="n_in c_w"/>
    </vehicle>
</routes>
