<?xml version="1.0" encoding="UTF-8"?>
<!-- t_junction: unsignalised priority T-junction at the origin. Major road west-east
     (2 x 300 m), minor arm 250 m to the south that yields to the major road. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="C" x="0.00" y="0.00" type="priority"/>
    <node id="W" x="-300.00" y="0.00"/>
    <node id="E" x="300.00" y="0.00"/>
    <node id="S" x="0.00" y="-250.00"/>
</nodes>
