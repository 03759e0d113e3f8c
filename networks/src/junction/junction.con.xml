<?xml version="1.0" encoding="UTF-8"?>
<!-- junction: explicit lane-to-lane connections (lane 0 = sidewalk) and the four crossings. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <!-- north approach: stop line -->
    <connection from="north_in" to="west_out" fromLane="1" toLane="1"/>
    <connection from="north_in" to="south_out" fromLane="1" toLane="1"/>
    <connection from="north_in" to="south_out" fromLane="2" toLane="2"/>
    <connection from="north_in" to="east_out" fromLane="3" toLane="2"/>
    <!-- east approach: stop line -->
    <connection from="east_in" to="north_out" fromLane="1" toLane="1"/>
    <connection from="east_in" to="west_out" fromLane="1" toLane="1"/>
    <connection from="east_in" to="west_out" fromLane="2" toLane="2"/>
    <connection from="east_in" to="south_out" fromLane="3" toLane="2"/>
    <!-- south approach: stop line -->
    <connection from="south_in" to="east_out" fromLane="1" toLane="1"/>
    <connection from="south_in" to="north_out" fromLane="1" toLane="1"/>
    <connection from="south_in" to="north_out" fromLane="2" toLane="2"/>
    <connection from="south_in" to="west_out" fromLane="3" toLane="2"/>
    <!-- west approach: stop line -->
    <connection from="west_in" to="south_out" fromLane="1" toLane="1"/>
    <connection from="west_in" to="east_out" fromLane="1" toLane="1"/>
    <connection from="west_in" to="east_out" fromLane="2" toLane="2"/>
    <connection from="west_in" to="north_out" fromLane="3" toLane="2"/>
    <!-- zebra crossings over every arm, controlled by the signal -->
    <crossing node="C" edges="north_in north_out" width="4.00"/>
    <crossing node="C" edges="east_in east_out" width="4.00"/>
    <crossing node="C" edges="south_in south_out" width="4.00"/>
    <crossing node="C" edges="west_in west_out" width="4.00"/>
</connections>
