<?xml version="1.0" encoding="UTF-8"?>
<!-- junction: lane 0 of every edge is a 2.5 m sidewalk. Approaches: <arm>_in (3 car lanes over the whole arm: 1 = straight+right, 2 = straight, 3 = left-turn only; a long turn lane instead of a pocket, because netconvert shifts a pocket lane sideways within a few metres, a yaw rate beyond NAVSIM comfort bounds).
     Exits: <arm>_out (2 lanes). Urban speed 13.89 m/s (50 km/h). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- north arm -->
    <edge id="north_in" from="N" to="C" priority="3" numLanes="4" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="north_out" from="C" to="N" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <!-- east arm -->
    <edge id="east_in" from="E" to="C" priority="3" numLanes="4" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="east_out" from="C" to="E" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <!-- south arm -->
    <edge id="south_in" from="S" to="C" priority="3" numLanes="4" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="south_out" from="C" to="S" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <!-- west arm -->
    <edge id="west_in" from="W" to="C" priority="3" numLanes="4" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="west_out" from="C" to="W" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
</edges>
