<?xml version="1.0" encoding="UTF-8"?>
<!-- roundabout: arms <A>_in / <A>_out (1 lane, 50 km/h, mixed traffic incl. bicycles), ring
     edges (1 lane 5 m wide — room for the swept path of a 5.2 m car entering the ring —, 30 km/h, counter-clockwise): ring_<A> crosses the mouth of arm A
     (exit node to entry node), ring_<A><B> runs from the entry of arm A to the exit of the next
     arm B. The ring has the higher priority; entering traffic yields. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- east arm -->
    <edge id="east_in" from="E" to="E_n" priority="1" numLanes="1" speed="13.89" disallow="pedestrian"/>
    <edge id="east_out" from="E_x" to="E" priority="1" numLanes="1" speed="13.89" disallow="pedestrian"/>
    <edge id="ring_E" from="E_x" to="E_n" priority="2" numLanes="1" speed="8.33" width="5.00" spreadType="center" disallow="pedestrian" shape="23.48,-4.99 23.87,-2.51 24.00,0.00 23.87,2.51 23.48,4.99"/>
    <edge id="ring_EN" from="E_n" to="N_x" priority="2" numLanes="1" speed="8.33" width="5.00" spreadType="center" disallow="pedestrian" shape="23.48,4.99 22.83,7.42 21.93,9.76 20.78,12.00 19.42,14.11 17.84,16.06 16.06,17.84 14.11,19.42 12.00,20.78 9.76,21.93 7.42,22.83 4.99,23.48"/>
    <!-- north arm -->
    <edge id="north_in" from="N" to="N_n" priority="1" numLanes="1" speed="13.89" disallow="pedestrian"/>
    <edge id="north_out" from="N_x" to="N" priority="1" numLanes="1" speed="13.89" disallow="pedestrian"/>
    <edge id="ring_N" from="N_x" to="N_n" priority="2" numLanes="1" speed="8.33" width="5.00" spreadType="center" disallow="pedestrian" shape="4.99,23.48 2.51,23.87 0.00,24.00 -2.51,23.87 -4.99,23.48"/>
    <edge id="ring_NW" from="N_n" to="W_x" priority="2" numLanes="1" speed="8.33" width="5.00" spreadType="center" disallow="pedestrian" shape="-4.99,23.48 -7.42,22.83 -9.76,21.93 -12.00,20.78 -14.11,19.42 -16.06,17.84 -17.84,16.06 -19.42,14.11 -20.78,12.00 -21.93,9.76 -22.83,7.42 -23.48,4.99"/>
    <!-- west arm -->
    <edge id="west_in" from="W" to="W_n" priority="1" numLanes="1" speed="13.89" disallow="pedestrian"/>
    <edge id="west_out" from="W_x" to="W" priority="1" numLanes="1" speed="13.89" disallow="pedestrian"/>
    <edge id="ring_W" from="W_x" to="W_n" priority="2" numLanes="1" speed="8.33" width="5.00" spreadType="center" disallow="pedestrian" shape="-23.48,4.99 -23.87,2.51 -24.00,0.00 -23.87,-2.51 -23.48,-4.99"/>
    <edge id="ring_WS" from="W_n" to="S_x" priority="2" numLanes="1" speed="8.33" width="5.00" spreadType="center" disallow="pedestrian" shape="-23.48,-4.99 -22.83,-7.42 -21.93,-9.76 -20.78,-12.00 -19.42,-14.11 -17.84,-16.06 -16.06,-17.84 -14.11,-19.42 -12.00,-20.78 -9.76,-21.93 -7.42,-22.83 -4.99,-23.48"/>
    <!-- south arm -->
    <edge id="south_in" from="S" to="S_n" priority="1" numLanes="1" speed="13.89" disallow="pedestrian"/>
    <edge id="south_out" from="S_x" to="S" priority="1" numLanes="1" speed="13.89" disallow="pedestrian"/>
    <edge id="ring_S" from="S_x" to="S_n" priority="2" numLanes="1" speed="8.33" width="5.00" spreadType="center" disallow="pedestrian" shape="-4.99,-23.48 -2.51,-23.87 0.00,-24.00 2.51,-23.87 4.99,-23.48"/>
    <edge id="ring_SE" from="S_n" to="E_x" priority="2" numLanes="1" speed="8.33" width="5.00" spreadType="center" disallow="pedestrian" shape="4.99,-23.48 7.42,-22.83 9.76,-21.93 12.00,-20.78 14.11,-19.42 16.06,-17.84 17.84,-16.06 19.42,-14.11 20.78,-12.00 21.93,-9.76 22.83,-7.42 23.48,-4.99"/>
    <roundabout nodes="E_x E_n N_x N_n W_x W_n S_x S_n" edges="ring_E ring_EN ring_N ring_NW ring_W ring_WS ring_S ring_SE"/>
</edges>
