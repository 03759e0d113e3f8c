<?xml version="1.0" encoding="UTF-8"?>
<!-- t_junction: one lane per direction (3.5 m on the major road, 3.2 m on the minor arm),
     mixed traffic incl. bicycles, no sidewalks. The major road has the higher priority, so
     netconvert gives it right of way at C (minor arm: yield). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- major road, 50 km/h -->
    <edge id="west_in" from="W" to="C" priority="3" numLanes="1" speed="13.89" width="3.50" disallow="pedestrian"/>
    <edge id="west_out" from="C" to="W" priority="3" numLanes="1" speed="13.89" width="3.50" disallow="pedestrian"/>
    <edge id="east_in" from="E" to="C" priority="3" numLanes="1" speed="13.89" width="3.50" disallow="pedestrian"/>
    <edge id="east_out" from="C" to="E" priority="3" numLanes="1" speed="13.89" width="3.50" disallow="pedestrian"/>
    <!-- minor arm, 40 km/h -->
    <edge id="south_in" from="S" to="C" priority="1" numLanes="1" speed="11.11" disallow="pedestrian"/>
    <edge id="south_out" from="C" to="S" priority="1" numLanes="1" speed="11.11" disallow="pedestrian"/>
</edges>
