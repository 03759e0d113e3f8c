<?xml version="1.0" encoding="UTF-8"?>
<!-- junction: fixed-time program, cycle 88 s. Link indices 0-15 are the vehicle links of the
     approaches N, E, S, W (each: right, straight from lane 1, straight from lane 2, left),
     16-19 the crossings over the N, E, S, W arms. Protected leading lefts, permissive lefts
     during the through phase, 3 s yellow, all-red clearance. -->
<tlLogics xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tllogic_file.xsd">
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="10" state="rrrGrrrrrrrGrrrrrrrr" name="N/S protected left"/>
        <phase duration="3" state="rrryrrrrrrryrrrrrrrr" name="N/S left yellow"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="20" state="gGGgrrrrgGGgrrrrrGrG" name="N/S through, permissive left, walk over E/W arms"/>
        <phase duration="5" state="gGGgrrrrgGGgrrrrrrrr" name="N/S through, pedestrian clearance"/>
        <phase duration="3" state="yyyyrrrryyyyrrrrrrrr" name="N/S yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="10" state="rrrrrrrGrrrrrrrGrrrr" name="E/W protected left"/>
        <phase duration="3" state="rrrrrrryrrrrrrryrrrr" name="E/W left yellow"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="20" state="rrrrgGGgrrrrgGGgGrGr" name="E/W through, permissive left, walk over N/S arms"/>
        <phase duration="5" state="rrrrgGGgrrrrgGGgrrrr" name="E/W through, pedestrian clearance"/>
        <phase duration="3" state="rrrryyyyrrrryyyyrrrr" name="E/W yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
