<?xml version="1.0" encoding="UTF-8"?>
<!-- junction: 4-arm signalised intersection at the origin. Arms 280 m long; the last
     70 m of every approach is a 3-lane section (left-turn pocket added on the left). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="C" x="0.00" y="0.00" type="traffic_light" tl="C" tlType="static"/>

    <!-- arm ends (fringe) -->
    <node id="N" x="0.00" y="280.00"/>
    <node id="E" x="280.00" y="0.00"/>
    <node id="S" x="0.00" y="-280.00"/>
    <node id="W" x="-280.00" y="0.00"/>

    <!-- start of the left-turn pockets, 70 m before the stop lines -->
    <node id="Np" x="0.00" y="70.00" type="priority"/>
    <node id="Ep" x="70.00" y="0.00" type="priority"/>
    <node id="Sp" x="0.00" y="-70.00" type="priority"/>
    <node id="Wp" x="-70.00" y="0.00" type="priority"/>
</nodes>
