<?xml version="1.0" encoding="UTF-8"?>
<!-- arterial: coordinated fixed-time programs, cycle 66 s, identical phase plans at J1..J3.
     Link indices: 0-2 north side street (right, straight, left), 3-6 arterial from the east
     (right, straight lane 1, straight lane 2, left), 7-9 south side street, 10-13 arterial from
     the west, 14-17 crossings over the N, E, S, W arms. Arterial left turns are permissive.
     Offsets step by 20 s (250 m at ~12.5 m/s): a green wave for eastbound traffic. -->
<tlLogics xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tllogic_file.xsd">
    <tlLogic id="J1" type="static" programID="0" offset="0">
        <phase duration="30" state="rrrgGGgrrrgGGgGrGr" name="arterial green, walk along the arterial"/>
        <phase duration="6" state="rrrgGGgrrrgGGgrrrr" name="arterial green, pedestrian clearance"/>
        <phase duration="3" state="rrryyyyrrryyyyrrrr" name="arterial yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="16" state="gGgrrrrgGgrrrrrGrG" name="side streets green, walk across the arterial"/>
        <phase duration="4" state="gGgrrrrgGgrrrrrrrr" name="side streets green, pedestrian clearance"/>
        <phase duration="3" state="yyyrrrryyyrrrrrrrr" name="side streets yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
    <tlLogic id="J2" type="static" programID="0" offset="20">
        <phase duration="30" state="rrrgGGgrrrgGGgGrGr" name="arterial green, walk along the arterial"/>
        <phase duration="6" state="rrrgGGgrrrgGGgrrrr" name="arterial green, pedestrian clearance"/>
        <phase duration="3" state="rrryyyyrrryyyyrrrr" name="arterial yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="16" state="gGgrrrrgGgrrrrrGrG" name="side streets green, walk across the arterial"/>
        <phase duration="4" state="gGgrrrrgGgrrrrrrrr" name="side streets green, pedestrian clearance"/>
        <phase duration="3" state="yyyrrrryyyrrrrrrrr" name="side streets yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
    <tlLogic id="J3" type="static" programID="0" offset="40">
        <phase duration="30" state="rrrgGGgrrrgGGgGrGr" name="arterial green, walk along the arterial"/>
        <phase duration="6" state="rrrgGGgrrrgGGgrrrr" name="arterial green, pedestrian clearance"/>
        <phase duration="3" state="rrryyyyrrryyyyrrrr" name="arterial yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="16" state="gGgrrrrgGgrrrrrGrG" name="side streets green, walk across the arterial"/>
        <phase duration="4" state="gGgrrrrgGgrrrrrrrr" name="side streets green, pedestrian clearance"/>
        <phase duration="3" state="yyyrrrryyyrrrrrrrr" name="side streets yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
