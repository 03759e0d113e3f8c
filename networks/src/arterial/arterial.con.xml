<?xml version="1.0" encoding="UTF-8"?>
<!-- arterial: explicit lane use (lane 0 = sidewalk). Arterial approaches: lane 1 straight +
     right, lane 2 straight + left. Side-street approaches: one lane for all movements.
     Crossings over all four arms of every junction. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <!-- J1 -->
    <connection from="W_J1" to="J1_S1" fromLane="1" toLane="1"/>
    <connection from="W_J1" to="J1_J2" fromLane="1" toLane="1"/>
    <connection from="W_J1" to="J1_J2" fromLane="2" toLane="2"/>
    <connection from="W_J1" to="J1_N1" fromLane="2" toLane="1"/>
    <connection from="J2_J1" to="J1_N1" fromLane="1" toLane="1"/>
    <connection from="J2_J1" to="J1_W" fromLane="1" toLane="1"/>
    <connection from="J2_J1" to="J1_W" fromLane="2" toLane="2"/>
    <connection from="J2_J1" to="J1_S1" fromLane="2" toLane="1"/>
    <connection from="N1_J1" to="J1_W" fromLane="1" toLane="1"/>
    <connection from="N1_J1" to="J1_S1" fromLane="1" toLane="1"/>
    <connection from="N1_J1" to="J1_J2" fromLane="1" toLane="2"/>
    <connection from="S1_J1" to="J1_J2" fromLane="1" toLane="1"/>
    <connection from="S1_J1" to="J1_N1" fromLane="1" toLane="1"/>
    <connection from="S1_J1" to="J1_W" fromLane="1" toLane="2"/>
    <crossing node="J1" edges="N1_J1 J1_N1" width="4.00"/>
    <crossing node="J1" edges="J2_J1 J1_J2" width="4.00"/>
    <crossing node="J1" edges="S1_J1 J1_S1" width="4.00"/>
    <crossing node="J1" edges="W_J1 J1_W" width="4.00"/>
    <!-- J2 -->
    <connection from="J1_J2" to="J2_S2" fromLane="1" toLane="1"/>
    <connection from="J1_J2" to="J2_J3" fromLane="1" toLane="1"/>
    <connection from="J1_J2" to="J2_J3" fromLane="2" toLane="2"/>
    <connection from="J1_J2" to="J2_N2" fromLane="2" toLane="1"/>
    <connection from="J3_J2" to="J2_N2" fromLane="1" toLane="1"/>
    <connection from="J3_J2" to="J2_J1" fromLane="1" toLane="1"/>
    <connection from="J3_J2" to="J2_J1" fromLane="2" toLane="2"/>
    <connection from="J3_J2" to="J2_S2" fromLane="2" toLane="1"/>
    <connection from="N2_J2" to="J2_J1" fromLane="1" toLane="1"/>
    <connection from="N2_J2" to="J2_S2" fromLane="1" toLane="1"/>
    <connection from="N2_J2" to="J2_J3" fromLane="1" toLane="2"/>
    <connection from="S2_J2" to="J2_J3" fromLane="1" toLane="1"/>
    <connection from="S2_J2" to="J2_N2" fromLane="1" toLane="1"/>
    <connection from="S2_J2" to="J2_J1" fromLane="1" toLane="2"/>
    <crossing node="J2" edges="N2_J2 J2_N2" width="4.00"/>
    <crossing node="J2" edges="J3_J2 J2_J3" width="4.00"/>
    <crossing node="J2" edges="S2_J2 J2_S2" width="4.00"/>
    <crossing node="J2" edges="J1_J2 J2_J1" width="4.00"/>
    <!-- J3 -->
    <connection from="J2_J3" to="J3_S3" fromLane="1" toLane="1"/>
    <connection from="J2_J3" to="J3_E" fromLane="1" toLane="1"/>
    <connection from="J2_J3" to="J3_E" fromLane="2" toLane="2"/>
    <connection from="J2_J3" to="J3_N3" fromLane="2" toLane="1"/>
    <connection from="E_J3" to="J3_N3" fromLane="1" toLane="1"/>
    <connection from="E_J3" to="J3_J2" fromLane="1" toLane="1"/>
    <connection from="E_J3" to="J3_J2" fromLane="2" toLane="2"/>
    <connection from="E_J3" to="J3_S3" fromLane="2" toLane="1"/>
    <connection from="N3_J3" to="J3_J2" fromLane="1" toLane="1"/>
    <connection from="N3_J3" to="J3_S3" fromLane="1" toLane="1"/>
    <connection from="N3_J3" to="J3_E" fromLane="1" toLane="2"/>
    <connection from="S3_J3" to="J3_E" fromLane="1" toLane="1"/>
    <connection from="S3_J3" to="J3_N3" fromLane="1" toLane="1"/>
    <connection from="S3_J3" to="J3_J2" fromLane="1" toLane="2"/>
    <crossing node="J3" edges="N3_J3 J3_N3" width="4.00"/>
    <crossing node="J3" edges="E_J3 J3_E" width="4.00"/>
    <crossing node="J3" edges="S3_J3 J3_S3" width="4.00"/>
    <crossing node="J3" edges="J2_J3 J3_J2" width="4.00"/>
</connections>
