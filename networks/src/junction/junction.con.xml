<?xml version="1.0" encoding="UTF-8"?>
<!-- junction: explicit lane-to-lane connections (lane 0 = sidewalk) and the four crossings. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <!-- north approach: pocket start, then stop line -->
    <connection from="north_in" to="north_pocket" fromLane="1" toLane="1"/>
    <connection from="north_in" to="north_pocket" fromLane="2" toLane="2"/>
    <connection from="north_in" to="north_pocket" fromLane="2" toLane="3"/>
    <connection from="north_pocket" to="west_out" fromLane="1" toLane="1"/>
    <connection from="north_pocket" to="south_out" fromLane="1" toLane="1"/>
    <connection from="north_pocket" to="south_out" fromLane="2" toLane="2"/>
    <connection from="north_pocket" to="east_out" fromLane="3" toLane="2"/>
    <!-- east approach: pocket start, then stop line -->
    <connection from="east_in" to="east_pocket" fromLane="1" toLane="1"/>
    <connection from="east_in" to="east_pocket" fromLane="2" toLane="2"/>
    <connection from="east_in" to="east_pocket" fromLane="2" toLane="3"/>
    <connection from="east_pocket" to="north_out" fromLane="1" toLane="1"/>
    <connection from="east_pocket" to="west_out" fromLane="1" toLane="1"/>
    <connection from="east_pocket" to="west_out" fromLane="2" toLane="2"/>
    <connection from="east_pocket" to="south_out" fromLane="3" toLane="2"/>
    <!-- south approach: pocket start, then stop line -->
    <connection from="south_in" to="south_pocket" fromLane="1" toLane="1"/>
    <connection from="south_in" to="south_pocket" fromLane="2" toLane="2"/>
    <connection from="south_in" to="south_pocket" fromLane="2" toLane="3"/>
    <connection from="south_pocket" to="east_out" fromLane="1" toLane="1"/>
    <connection from="south_pocket" to="north_out" fromLane="1" toLane="1"/>
    <connection from="south_pocket" to="north_out" fromLane="2" toLane="2"/>
    <connection from="south_pocket" to="west_out" fromLane="3" toLane="2"/>
    <!-- west approach: pocket start, then stop line -->
    <connection from="west_in" to="west_pocket" fromLane="1" toLane="1"/>
    <connection from="west_in" to="west_pocket" fromLane="2" toLane="2"/>
    <connection from="west_in" to="west_pocket" fromLane="2" toLane="3"/>
    <connection from="west_pocket" to="south_out" fromLane="1" toLane="1"/>
    <connection from="west_pocket" to="east_out" fromLane="1" toLane="1"/>
    <connection from="west_pocket" to="east_out" fromLane="2" toLane="2"/>
    <connection from="west_pocket" to="north_out" fromLane="3" toLane="2"/>
    <!-- zebra crossings over every arm, controlled by the signal -->
    <crossing node="C" edges="north_pocket north_out" width="4.00"/>
    <crossing node="C" edges="east_pocket east_out" width="4.00"/>
    <crossing node="C" edges="south_pocket south_out" width="4.00"/>
    <crossing node="C" edges="west_pocket west_out" width="4.00"/>
</connections>
