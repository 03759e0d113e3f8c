<?xml version="1.0" encoding="UTF-8"?>
<!-- arterial: west-east arterial along y = 0 from W (x = -150) to E (x = 650) with three
     signalised 4-arm junctions J1..J3 250 m apart; side streets run 150 m north (N<i>) and
     south (S<i>) of every junction. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="W" x="-150.00" y="0.00"/>
    <node id="E" x="650.00" y="0.00"/>
    <node id="J1" x="0.00" y="0.00" type="traffic_light" tl="J1" tlType="static"/>
    <node id="N1" x="0.00" y="150.00"/>
    <node id="S1" x="0.00" y="-150.00"/>
    <node id="J2" x="250.00" y="0.00" type="traffic_light" tl="J2" tlType="static"/>
    <node id="N2" x="250.00" y="150.00"/>
    <node id="S2" x="250.00" y="-150.00"/>
    <node id="J3" x="500.00" y="0.00" type="traffic_light" tl="J3" tlType="static"/>
    <node id="N3" x="500.00" y="150.00"/>
    <node id="S3" x="500.00" y="-150.00"/>
</nodes>
