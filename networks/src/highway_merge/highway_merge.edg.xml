<?xml version="1.0" encoding="UTF-8"?>
<!-- highway_merge: 3.5 m lanes, motor vehicles only. Main carriageway 110 km/h (30.56 m/s):
     hw_up (A-B, 3 lanes), hw_accel (B-C, 4 lanes: lane 0 is the acceleration lane that ends at
     C), hw_down (C-D, 3 lanes). The 1-lane on-ramp (80 km/h) is an S-curve whose end is aligned
     with the acceleration lane (centre y = -12.25) and tangential to the carriageway. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="hw_up" from="A" to="B" priority="10" numLanes="3" speed="30.56" width="3.50" disallow="pedestrian bicycle moped"/>
    <edge id="hw_accel" from="B" to="C" priority="10" numLanes="4" speed="30.56" width="3.50" disallow="pedestrian bicycle moped"/>
    <edge id="hw_down" from="C" to="D" priority="10" numLanes="3" speed="30.56" width="3.50" disallow="pedestrian bicycle moped"/>
    <edge id="ramp" from="R" to="B" priority="5" numLanes="1" speed="22.22" width="3.50" spreadType="center" disallow="pedestrian bicycle moped"
          shape="500.00,-100.00 514.70,-99.56 528.82,-98.27 542.42,-96.23 555.56,-93.50 568.27,-90.16 580.62,-86.29 592.66,-81.96 604.44,-77.25 616.02,-72.24 627.43,-66.99 638.74,-61.60 650.00,-56.12 661.26,-50.65 672.57,-45.26 683.98,-40.01 695.56,-35.00 707.34,-30.29 719.38,-25.96 731.73,-22.09 744.44,-18.75 757.58,-16.02 771.18,-13.98 785.30,-12.69 800.00,-12.25"/>
</edges>
