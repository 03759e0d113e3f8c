<?xml version="1.0" encoding="UTF-8"?>
<!-- highway_merge: eastbound 3-lane motorway carriageway along y = 0 (x = 0 .. 1350 m) with an
     on-ramp from the south that joins at B, a 250 m parallel acceleration lane B..C and the
     lane drop at C. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A" x="0.00" y="0.00"/>
    <node id="B" x="800.00" y="0.00" type="priority"/>
    <node id="C" x="1050.00" y="0.00" type="priority"/>
    <node id="D" x="1350.00" y="0.00"/>
    <node id="R" x="500.00" y="-100.00"/>
</nodes>
