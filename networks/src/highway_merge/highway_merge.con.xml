<?xml version="1.0" encoding="UTF-8"?>
<!-- highway_merge: the main lanes continue straight (shifted by one index on hw_accel), the ramp
     feeds the acceleration lane, which has no successor at C: ramp traffic must change into the
     main lanes within the 250 m of B..C. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <connection from="hw_up" to="hw_accel" fromLane="0" toLane="1"/>
    <connection from="hw_up" to="hw_accel" fromLane="1" toLane="2"/>
    <connection from="hw_up" to="hw_accel" fromLane="2" toLane="3"/>
    <connection from="ramp" to="hw_accel" fromLane="0" toLane="0"/>
    <connection from="hw_accel" to="hw_down" fromLane="1" toLane="0"/>
    <connection from="hw_accel" to="hw_down" fromLane="2" toLane="1"/>
    <connection from="hw_accel" to="hw_down" fromLane="3" toLane="2"/>
</connections>
