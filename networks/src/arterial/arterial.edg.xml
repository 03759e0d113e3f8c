<?xml version="1.0" encoding="UTF-8"?>
<!-- arterial: lane 0 of every edge is a 2.5 m sidewalk. Arterial links (2 lanes per direction,
     50 km/h) are named <from>_<to>: W_J1 J1_J2 J2_J3 J3_E eastbound, E_J3 J3_J2 J2_J1 J1_W
     westbound. Side streets (1 lane per direction, 40 km/h): N<i>_J<i>, J<i>_N<i>, S<i>_J<i>,
     J<i>_S<i>. Bicycles share the vehicle lanes. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- arterial, eastbound then westbound -->
    <edge id="W_J1" from="W" to="J1" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_J2" from="J1" to="J2" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_J3" from="J2" to="J3" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_E" from="J3" to="E" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="E_J3" from="E" to="J3" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_J2" from="J3" to="J2" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_J1" from="J2" to="J1" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_W" from="J1" to="W" priority="3" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <!-- side streets -->
    <edge id="N1_J1" from="N1" to="J1" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_N1" from="J1" to="N1" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="S1_J1" from="S1" to="J1" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_S1" from="J1" to="S1" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="N2_J2" from="N2" to="J2" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_N2" from="J2" to="N2" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="S2_J2" from="S2" to="J2" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_S2" from="J2" to="S2" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="N3_J3" from="N3" to="J3" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_N3" from="J3" to="N3" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="S3_J3" from="S3" to="J3" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_S3" from="J3" to="S3" priority="1" numLanes="2" speed="11.11">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
</edges>
