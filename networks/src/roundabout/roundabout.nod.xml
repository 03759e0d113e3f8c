<?xml version="1.0" encoding="UTF-8"?>
<!-- roundabout: single-lane roundabout centred at the origin (circulating lane centre
     radius 24 m, 4 m wide) with 4 arms of ~250 m. Every arm meets the ring at two nodes: the
     exit <A>_x (12 deg before the arm axis, counter-clockwise travel) and the entry <A>_n
     (12 deg after it), so a splitter island separates the arm's two directions. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <!-- east arm -->
    <node id="E" x="275.00" y="0.00"/>
    <node id="E_x" x="23.48" y="-4.99" type="priority"/>
    <node id="E_n" x="23.48" y="4.99" type="priority"/>
    <!-- north arm -->
    <node id="N" x="0.00" y="275.00"/>
    <node id="N_x" x="4.99" y="23.48" type="priority"/>
    <node id="N_n" x="-4.99" y="23.48" type="priority"/>
    <!-- west arm -->
    <node id="W" x="-275.00" y="0.00"/>
    <node id="W_x" x="-23.48" y="4.99" type="priority"/>
    <node id="W_n" x="-23.48" y="-4.99" type="priority"/>
    <!-- south arm -->
    <node id="S" x="-0.00" y="-275.00"/>
    <node id="S_x" x="-4.99" y="-23.48" type="priority"/>
    <node id="S_n" x="4.99" y="-23.48" type="priority"/>
</nodes>
