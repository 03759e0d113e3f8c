<?xml version="1.0" encoding="UTF-8"?>
<!-- junction: 4-arm signalised intersection at the origin. Arms 280 m long; every approach
     has 3 car lanes (straight+right, straight, left-turn only) over its whole length. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="C" x="0.00" y="0.00" type="traffic_light" tl="C" tlType="static"/>

    <!-- arm ends (fringe) -->
    <node id="N" x="0.00" y="280.00"/>
    <node id="E" x="280.00" y="0.00"/>
    <node id="S" x="0.00" y="-280.00"/>
    <node id="W" x="-280.00" y="0.00"/>

</nodes>
