<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T07:53:50.631818+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <random_network>
        <rand value="true"/>
        <rand.iterations value="45"/>
    </random_network>

    <output>
        <output-file value="suites/nets/unseen_rand.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <random_number>
        <seed value="11"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="643.60,398.45" convBoundary="0.00,0.00,1453.29,1062.61" origBoundary="-643.60,-398.45,809.69,664.17" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="13.89" length="15.09" shape="652.65,404.35 649.15,402.85 645.51,401.66 641.81,401.07 638.13,401.38"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="10.32" length="20.45" shape="652.65,404.35 648.05,401.44 645.14,397.67 643.93,393.06 644.41,387.61"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="7.39" length="18.14" shape="652.65,404.35 647.86,401.40 646.24,398.40 647.78,395.34 652.50,392.21"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="5.54" length="9.51" shape="653.93,395.08 651.45,396.72 650.63,398.32 651.48,399.90 653.99,401.44"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="13.89" length="17.05" shape="653.93,395.08 650.26,396.84 646.18,398.64 642.02,400.23 638.13,401.38"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="7.38" length="5.66" shape="653.93,395.08 648.60,396.98"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="7.38" length="12.50" shape="648.60,396.98 645.23,396.37 643.84,393.24 644.41,387.61"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="5.53" length="9.48" shape="647.53,388.32 647.23,391.26 647.96,392.89 649.72,393.21 652.50,392.21"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="9.19" length="16.03" shape="647.53,388.32 647.15,392.59 648.10,396.21 650.38,399.16 653.99,401.44"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="10.64" length="16.93" shape="647.53,388.32 645.97,393.43 643.88,397.31 641.27,399.96 638.13,401.38"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="9.50" length="13.36" shape="637.39,398.27 639.66,397.17 641.58,395.03 643.17,391.84 644.41,387.61"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" speed="13.89" length="16.31" shape="637.39,398.27 641.18,397.15 645.10,395.65 648.94,393.94 652.50,392.21"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="13.89" length="3.30" shape="637.39,398.27 640.69,398.04"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" speed="13.89" length="13.82" shape="640.69,398.04 641.40,397.99 645.81,398.65 650.16,399.91 653.99,401.44"/>
    </edge>
    <edge id=":100_0" function="internal">
        <lane id=":100_0_0" index="0" speed="7.54" length="12.75" shape="1297.83,4.86 1295.37,4.25 1292.97,5.09 1290.63,7.40 1288.35,11.15"/>
    </edge>
    <edge id=":100_1" function="internal">
        <lane id=":100_1_0" index="0" speed="13.13" length="16.68" shape="1297.83,4.86 1294.63,3.70 1290.85,3.37 1286.49,3.84 1281.56,5.14"/>
    </edge>
    <edge id=":100_2" function="internal">
        <lane id=":100_2_0" index="0" speed="13.89" length="19.26" shape="1280.57,2.10 1286.14,0.66 1291.13,0.17 1295.53,0.63 1299.34,2.04"/>
    </edge>
    <edge id=":100_3" function="internal">
        <lane id=":100_3_0" index="0" speed="7.42" length="6.95" shape="1280.57,2.10 1286.58,0.86 1287.35,1.12"/>
    </edge>
    <edge id=":100_6" function="internal">
        <lane id=":100_6_0" index="0" speed="7.42" length="12.29" shape="1287.35,1.12 1289.88,1.96 1290.47,5.39 1288.35,11.15"/>
    </edge>
    <edge id=":100_4" function="internal">
        <lane id=":100_4_0" index="0" speed="5.48" length="9.72" shape="1285.49,9.71 1286.56,6.80 1286.27,5.07 1284.60,4.51 1281.56,5.14"/>
    </edge>
    <edge id=":100_5" function="internal">
        <lane id=":100_5_0" index="0" speed="8.85" length="17.95" shape="1285.49,9.71 1288.60,4.77 1291.94,1.84 1295.52,0.93 1299.34,2.04"/>
    </edge>
    <edge id=":102_0" function="internal">
        <lane id=":102_0_0" index="0" speed="6.89" length="10.78" shape="1217.93,157.70 1216.58,155.58 1214.60,154.55 1212.00,154.59 1208.77,155.73"/>
    </edge>
    <edge id=":102_1" function="internal">
        <lane id=":102_1_0" index="0" speed="13.89" length="15.51" shape="1217.93,157.70 1216.18,154.32 1213.80,151.21 1210.99,148.45 1207.95,146.09"/>
    </edge>
    <edge id=":102_2" function="internal">
        <lane id=":102_2_0" index="0" speed="12.37" length="3.23" shape="1217.93,157.70 1217.06,154.59"/>
    </edge>
    <edge id=":102_12" function="internal">
        <lane id=":102_12_0" index="0" speed="12.37" length="12.33" shape="1217.06,154.59 1216.87,153.92 1216.65,150.14 1217.27,146.37 1218.74,142.62"/>
    </edge>
    <edge id=":102_3" function="internal">
        <lane id=":102_3_0" index="0" speed="11.28" length="12.88" shape="1221.60,144.06 1220.38,147.17 1219.86,150.29 1220.04,153.41 1220.91,156.54"/>
    </edge>
    <edge id=":102_4" function="internal">
        <lane id=":102_4_0" index="0" speed="13.89" length="17.57" shape="1221.60,144.06 1219.28,147.47 1216.03,150.77 1212.36,153.63 1208.77,155.73"/>
    </edge>
    <edge id=":102_5" function="internal">
        <lane id=":102_5_0" index="0" speed="8.13" length="16.23" shape="1221.60,144.06 1219.14,147.37 1216.05,148.82 1212.32,148.39 1207.95,146.09"/>
    </edge>
    <edge id=":102_6" function="internal">
        <lane id=":102_6_0" index="0" speed="6.67" length="10.55" shape="1209.77,143.46 1212.71,145.05 1215.18,145.44 1217.19,144.63 1218.74,142.62"/>
    </edge>
    <edge id=":102_7" function="internal">
        <lane id=":102_7_0" index="0" speed="13.89" length="17.37" shape="1209.77,143.46 1212.99,146.04 1216.20,149.32 1218.98,152.93 1220.91,156.54"/>
    </edge>
    <edge id=":102_8" function="internal">
        <lane id=":102_8_0" index="0" speed="7.40" length="5.70" shape="1209.77,143.46 1213.51,146.85 1213.72,147.47"/>
    </edge>
    <edge id=":102_13" function="internal">
        <lane id=":102_13_0" index="0" speed="7.40" length="11.11" shape="1213.72,147.47 1214.59,150.03 1213.01,152.99 1208.77,155.73"/>
    </edge>
    <edge id=":102_9" function="internal">
        <lane id=":102_9_0" index="0" speed="5.67" length="9.24" shape="1207.40,152.83 1209.73,151.33 1210.60,149.70 1210.01,147.95 1207.95,146.09"/>
    </edge>
    <edge id=":102_10" function="internal">
        <lane id=":102_10_0" index="0" speed="13.89" length="15.51" shape="1207.40,152.83 1210.76,150.97 1213.92,148.60 1216.65,145.80 1218.74,142.62"/>
    </edge>
    <edge id=":102_11" function="internal">
        <lane id=":102_11_0" index="0" speed="8.31" length="16.18" shape="1207.40,152.83 1212.06,151.26 1215.87,151.35 1218.82,153.11 1220.91,156.54"/>
    </edge>
    <edge id=":106_0" function="internal">
        <lane id=":106_0_0" index="0" speed="13.89" length="14.60" shape="1061.07,225.50 1057.70,227.08 1054.47,228.80 1051.55,230.87 1049.09,233.55"/>
    </edge>
    <edge id=":106_1" function="internal">
        <lane id=":106_1_0" index="0" speed="7.38" length="18.27" shape="1061.07,225.50 1055.66,227.30 1052.30,226.61 1051.00,223.44 1051.77,217.79"/>
    </edge>
    <edge id=":106_2" function="internal">
        <lane id=":106_2_0" index="0" speed="5.52" length="9.51" shape="1054.86,218.59 1054.47,221.54 1055.14,223.19 1056.89,223.54 1059.71,222.60"/>
    </edge>
    <edge id=":106_3" function="internal">
        <lane id=":106_3_0" index="0" speed="13.89" length="16.11" shape="1054.86,218.59 1053.84,222.40 1052.59,226.36 1051.04,230.17 1049.09,233.55"/>
    </edge>
    <edge id=":106_4" function="internal">
        <lane id=":106_4_0" index="0" speed="13.89" length="14.96" shape="1046.48,231.69 1048.35,228.48 1049.74,225.03 1050.82,221.43 1051.77,217.79"/>
    </edge>
    <edge id=":106_5" function="internal">
        <lane id=":106_5_0" index="0" speed="13.89" length="3.13" shape="1046.48,231.69 1048.62,229.40"/>
    </edge>
    <edge id=":106_6" function="internal">
        <lane id=":106_6_0" index="0" speed="13.89" length="13.06" shape="1048.62,229.40 1049.14,228.86 1052.49,226.42 1056.14,224.35 1059.71,222.60"/>
    </edge>
    <edge id=":109_0" function="internal">
        <lane id=":109_0_0" index="0" speed="13.89" length="17.17" shape="1251.04,638.88 1248.36,641.94 1245.87,645.68 1243.71,649.64 1242.02,653.38"/>
    </edge>
    <edge id=":109_1" function="internal">
        <lane id=":109_1_0" index="0" speed="13.89" length="18.53" shape="1251.04,638.88 1247.64,641.47 1243.34,643.94 1238.82,646.03 1234.78,647.52"/>
    </edge>
    <edge id=":109_2" function="internal">
        <lane id=":109_2_0" index="0" speed="8.17" length="2.74" shape="1251.04,638.88 1248.77,640.41"/>
    </edge>
    <edge id=":109_12" function="internal">
        <lane id=":109_12_0" index="0" speed="8.17" length="12.82" shape="1248.77,640.41 1247.73,641.12 1244.40,641.57 1241.06,640.22 1237.71,637.08"/>
    </edge>
    <edge id=":109_3" function="internal">
        <lane id=":109_3_0" index="0" speed="6.71" length="10.16" shape="1240.17,635.04 1242.41,637.17 1244.60,638.14 1246.74,637.94 1248.84,636.56"/>
    </edge>
    <edge id=":109_4" function="internal">
        <lane id=":109_4_0" index="0" speed="11.63" length="19.40" shape="1240.17,635.04 1242.62,638.99 1243.75,643.37 1243.55,648.16 1242.02,653.38"/>
    </edge>
    <edge id=":109_5" function="internal">
        <lane id=":109_5_0" index="0" speed="7.79" length="17.41" shape="1240.17,635.04 1242.51,639.04 1242.40,642.46 1239.82,645.29 1234.78,647.52"/>
    </edge>
    <edge id=":109_6" function="internal">
        <lane id=":109_6_0" index="0" speed="6.21" length="10.58" shape="1233.83,644.47 1237.06,643.08 1238.78,641.39 1239.00,639.39 1237.71,637.08"/>
    </edge>
    <edge id=":109_7" function="internal">
        <lane id=":109_7_0" index="0" speed="13.89" length="17.08" shape="1233.83,644.47 1237.68,643.09 1241.77,641.25 1245.64,639.04 1248.84,636.56"/>
    </edge>
    <edge id=":109_8" function="internal">
        <lane id=":109_8_0" index="0" speed="7.38" length="18.15" shape="1233.83,644.47 1239.40,643.46 1242.62,644.61 1243.49,647.91 1242.02,653.38"/>
    </edge>
    <edge id=":109_9" function="internal">
        <lane id=":109_9_0" index="0" speed="5.53" length="9.48" shape="1239.06,652.18 1239.82,649.32 1239.37,647.60 1237.68,647.00 1234.78,647.52"/>
    </edge>
    <edge id=":109_10" function="internal">
        <lane id=":109_10_0" index="0" speed="10.58" length="15.95" shape="1239.06,652.18 1240.35,647.83 1240.55,643.87 1239.67,640.29 1237.71,637.08"/>
    </edge>
    <edge id=":109_11" function="internal">
        <lane id=":109_11_0" index="0" speed="13.89" length="18.52" shape="1239.06,652.18 1240.86,648.26 1243.29,643.92 1246.04,639.80 1248.84,636.56"/>
    </edge>
    <edge id=":119_0" function="internal">
        <lane id=":119_0_0" index="0" speed="6.29" length="12.44" shape="1237.20,334.84 1240.93,333.96 1243.22,334.63 1244.08,336.86 1243.51,340.64"/>
    </edge>
    <edge id=":119_1" function="internal">
        <lane id=":119_1_0" index="0" speed="4.02" length="4.15" shape="1240.43,339.77 1240.62,338.51 1240.33,337.77 1239.57,337.54 1238.33,337.84"/>
    </edge>
    <edge id=":18_0" function="internal">
        <lane id=":18_0_0" index="0" speed="5.63" length="9.28" shape="701.02,178.19 698.79,176.48 696.98,176.21 695.59,177.40 694.62,180.04"/>
    </edge>
    <edge id=":18_1" function="internal">
        <lane id=":18_1_0" index="0" speed="13.89" length="17.73" shape="701.02,178.19 698.27,175.04 695.58,171.18 693.33,167.07 691.91,163.17"/>
    </edge>
    <edge id=":18_2" function="internal">
        <lane id=":18_2_0" index="0" speed="7.55" length="16.81" shape="701.02,178.19 697.89,174.13 697.22,170.68 699.02,167.85 703.29,165.63"/>
    </edge>
    <edge id=":18_3" function="internal">
        <lane id=":18_3_0" index="0" speed="5.88" length="9.67" shape="704.34,168.65 701.96,169.91 700.98,171.54 701.43,173.55 703.28,175.93"/>
    </edge>
    <edge id=":18_4" function="internal">
        <lane id=":18_4_0" index="0" speed="10.91" length="15.67" shape="704.34,168.65 700.83,170.37 698.03,172.85 695.96,176.07 694.62,180.04"/>
    </edge>
    <edge id=":18_5" function="internal">
        <lane id=":18_5_0" index="0" speed="8.13" length="15.84" shape="704.34,168.65 699.72,169.65 696.10,169.07 693.50,166.91 691.91,163.17"/>
    </edge>
    <edge id=":18_6" function="internal">
        <lane id=":18_6_0" index="0" speed="6.68" length="10.30" shape="695.03,162.42 696.05,164.73 697.76,166.03 700.18,166.33 703.29,165.63"/>
    </edge>
    <edge id=":18_7" function="internal">
        <lane id=":18_7_0" index="0" speed="13.89" length="16.00" shape="695.03,162.42 696.31,166.09 698.26,169.67 700.67,173.01 703.28,175.93"/>
    </edge>
    <edge id=":18_8" function="internal">
        <lane id=":18_8_0" index="0" speed="13.89" length="17.73" shape="695.03,162.42 695.61,166.54 695.67,171.23 695.31,175.92 694.62,180.04"/>
    </edge>
    <edge id=":18_9" function="internal">
        <lane id=":18_9_0" index="0" speed="13.89" length="16.29" shape="691.50,179.34 692.19,175.44 692.55,171.25 692.49,167.06 691.91,163.17"/>
    </edge>
    <edge id=":18_10" function="internal">
        <lane id=":18_10_0" index="0" speed="11.95" length="4.30" shape="691.50,179.34 692.88,175.27"/>
    </edge>
    <edge id=":18_11" function="internal">
        <lane id=":18_11_0" index="0" speed="7.39" length="3.84" shape="691.50,179.34 692.82,175.74"/>
    </edge>
    <edge id=":18_12" function="internal">
        <lane id=":18_12_0" index="0" speed="11.95" length="14.62" shape="692.88,175.27 693.12,174.57 695.62,170.70 699.02,167.71 703.29,165.63"/>
    </edge>
    <edge id=":18_13" function="internal">
        <lane id=":18_13_0" index="0" speed="7.39" length="13.25" shape="692.82,175.74 693.28,174.48 695.85,172.29 699.18,172.77 703.28,175.93"/>
    </edge>
    <edge id=":196_0" function="internal">
        <lane id=":196_0_0" index="0" speed="6.50" length="4.16" shape="1103.31,388.47 1102.28,388.74 1101.26,388.78 1100.27,388.59 1099.29,388.17"/>
    </edge>
    <edge id=":196_1" function="internal">
        <lane id=":196_1_0" index="0" speed="4.13" length="1.39" shape="1100.84,385.37 1101.17,385.51 1101.50,385.58 1101.84,385.56 1102.18,385.47"/>
    </edge>
    <edge id=":199_0" function="internal">
        <lane id=":199_0_0" index="0" speed="6.73" length="11.34" shape="337.92,639.43 335.97,637.77 333.76,637.56 331.30,638.79 328.59,641.46"/>
    </edge>
    <edge id=":199_1" function="internal">
        <lane id=":199_1_0" index="0" speed="11.83" length="16.08" shape="337.92,639.43 335.37,636.93 332.11,635.14 328.15,634.07 323.47,633.71"/>
    </edge>
    <edge id=":199_2" function="internal">
        <lane id=":199_2_0" index="0" speed="11.28" length="14.88" shape="337.92,639.43 335.70,635.94 334.39,632.46 333.99,628.98 334.51,625.49"/>
    </edge>
    <edge id=":199_3" function="internal">
        <lane id=":199_3_0" index="0" speed="10.14" length="11.91" shape="337.59,626.35 337.20,629.08 337.55,631.85 338.64,634.64 340.46,637.47"/>
    </edge>
    <edge id=":199_4" function="internal">
        <lane id=":199_4_0" index="0" speed="13.89" length="17.68" shape="337.59,626.35 336.07,630.21 333.79,634.28 331.16,638.16 328.59,641.46"/>
    </edge>
    <edge id=":199_5" function="internal">
        <lane id=":199_5_0" index="0" speed="9.75" length="4.09" shape="337.59,626.35 335.94,629.58 335.57,629.87"/>
    </edge>
    <edge id=":199_12" function="internal">
        <lane id=":199_12_0" index="0" speed="9.75" length="13.04" shape="335.57,629.87 333.03,631.88 328.88,633.25 323.47,633.71"/>
    </edge>
    <edge id=":199_6" function="internal">
        <lane id=":199_6_0" index="0" speed="8.55" length="12.96" shape="323.48,630.51 327.78,630.20 331.05,629.26 333.29,627.69 334.51,625.49"/>
    </edge>
    <edge id=":199_7" function="internal">
        <lane id=":199_7_0" index="0" speed="12.83" length="19.00" shape="323.48,630.51 328.90,630.95 333.54,632.26 337.39,634.43 340.46,637.47"/>
    </edge>
    <edge id=":199_8" function="internal">
        <lane id=":199_8_0" index="0" speed="7.38" length="18.27" shape="323.48,630.51 329.15,631.20 331.89,633.25 331.70,636.67 328.59,641.46"/>
    </edge>
    <edge id=":199_9" function="internal">
        <lane id=":199_9_0" index="0" speed="5.52" length="9.51" shape="326.13,639.41 327.75,636.92 327.85,635.14 326.42,634.07 323.47,633.71"/>
    </edge>
    <edge id=":199_10" function="internal">
        <lane id=":199_10_0" index="0" speed="13.89" length="16.34" shape="326.13,639.41 328.61,636.29 331.02,632.82 333.08,629.16 334.51,625.49"/>
    </edge>
    <edge id=":199_11" function="internal">
        <lane id=":199_11_0" index="0" speed="8.17" length="4.66" shape="326.13,639.41 329.50,636.19"/>
    </edge>
    <edge id=":199_13" function="internal">
        <lane id=":199_13_0" index="0" speed="8.17" length="12.67" shape="329.50,636.19 330.12,635.59 333.83,634.00 337.28,634.63 340.46,637.47"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="9.29" length="12.17" shape="758.12,460.77 757.60,456.97 756.59,453.95 755.08,451.73 753.08,450.30"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="7.42" length="16.62" shape="758.12,460.77 758.47,455.82 760.28,453.01 763.56,452.34 768.30,453.80"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="5.70" length="9.21" shape="766.96,456.71 764.33,455.89 762.51,456.27 761.51,457.82 761.31,460.57"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="13.89" length="15.29" shape="766.96,456.71 753.08,450.30"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="13.89" length="15.30" shape="754.41,447.39 768.30,453.80"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="10.47" length="3.58" shape="754.41,447.39 757.18,449.29 757.31,449.46"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" speed="10.47" length="12.04" shape="757.31,449.46 759.26,452.12 760.63,455.88 761.31,460.57"/>
    </edge>
    <edge id=":201_0" function="internal">
        <lane id=":201_0_0" index="0" speed="6.07" length="8.68" shape="250.38,734.85 248.57,736.48 246.74,737.03 244.91,736.51 243.07,734.91"/>
    </edge>
    <edge id=":201_1" function="internal">
        <lane id=":201_1_0" index="0" speed="3.90" length="2.89" shape="245.49,732.82 246.10,733.35 246.71,733.53 247.32,733.34 247.93,732.80"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" speed="5.63" length="9.28" shape="438.10,329.72 437.51,326.98 436.30,325.60 434.46,325.60 432.01,326.97"/>
    </edge>
    <edge id=":21_1" function="internal">
        <lane id=":21_1_0" index="0" speed="13.29" length="15.58" shape="438.10,329.72 437.49,325.91 436.25,322.13 434.40,318.66 431.91,315.78"/>
    </edge>
    <edge id=":21_2" function="internal">
        <lane id=":21_2_0" index="0" speed="10.07" length="16.12" shape="438.10,329.72 438.11,324.79 439.05,320.79 440.89,317.72 443.66,315.58"/>
    </edge>
    <edge id=":21_3" function="internal">
        <lane id=":21_3_0" index="0" speed="8.88" length="12.36" shape="445.14,318.42 443.18,320.00 441.89,322.36 441.26,325.52 441.29,329.46"/>
    </edge>
    <edge id=":21_4" function="internal">
        <lane id=":21_4_0" index="0" speed="13.89" length="15.68" shape="445.14,318.42 441.78,320.31 438.41,322.44 435.13,324.70 432.01,326.97"/>
    </edge>
    <edge id=":21_5" function="internal">
        <lane id=":21_5_0" index="0" speed="9.39" length="3.44" shape="445.14,318.42 441.88,319.52"/>
    </edge>
    <edge id=":21_12" function="internal">
        <lane id=":21_12_0" index="0" speed="9.39" length="10.97" shape="441.88,319.52 438.59,319.44 435.27,318.20 431.91,315.78"/>
    </edge>
    <edge id=":21_6" function="internal">
        <lane id=":21_6_0" index="0" speed="8.10" length="10.53" shape="434.05,313.39 436.55,315.23 438.99,316.21 441.36,316.33 443.66,315.58"/>
    </edge>
    <edge id=":21_7" function="internal">
        <lane id=":21_7_0" index="0" speed="13.89" length="17.91" shape="434.05,313.39 436.69,316.60 438.91,320.80 440.51,325.31 441.29,329.46"/>
    </edge>
    <edge id=":21_8" function="internal">
        <lane id=":21_8_0" index="0" speed="8.02" length="16.45" shape="434.05,313.39 436.68,316.71 437.22,320.08 435.67,323.50 432.01,326.97"/>
    </edge>
    <edge id=":21_9" function="internal">
        <lane id=":21_9_0" index="0" speed="6.53" length="10.51" shape="430.10,324.40 432.56,322.12 433.68,319.92 433.47,317.80 431.91,315.78"/>
    </edge>
    <edge id=":21_10" function="internal">
        <lane id=":21_10_0" index="0" speed="13.89" length="16.19" shape="430.10,324.40 433.29,322.09 436.72,319.74 440.24,317.51 443.66,315.58"/>
    </edge>
    <edge id=":21_11" function="internal">
        <lane id=":21_11_0" index="0" speed="7.39" length="5.16" shape="430.10,324.40 434.61,321.89"/>
    </edge>
    <edge id=":21_13" function="internal">
        <lane id=":21_13_0" index="0" speed="7.39" length="11.89" shape="434.61,321.89 437.97,321.89 440.20,324.42 441.29,329.46"/>
    </edge>
    <edge id=":213_0" function="internal">
        <lane id=":213_0_0" index="0" speed="6.12" length="6.73" shape="60.08,505.83 59.21,504.25 58.97,502.71 59.36,501.20 60.39,499.72"/>
    </edge>
    <edge id=":213_1" function="internal">
        <lane id=":213_1_0" index="0" speed="3.92" length="2.24" shape="62.75,501.88 62.41,502.37 62.28,502.88 62.35,503.39 62.65,503.92"/>
    </edge>
    <edge id=":235_0" function="internal">
        <lane id=":235_0_0" index="0" speed="13.89" length="0.96" shape="472.65,814.43 472.44,814.24 472.30,814.10 472.17,813.96 472.00,813.73"/>
    </edge>
    <edge id=":235_1" function="internal">
        <lane id=":235_1_0" index="0" speed="13.89" length="0.32" shape="474.53,811.78 474.59,811.86 474.63,811.91 474.68,811.95 474.75,812.01"/>
    </edge>
    <edge id=":27_0" function="internal">
        <lane id=":27_0_0" index="0" speed="13.89" length="15.03" shape="570.90,634.61 563.23,621.69"/>
    </edge>
    <edge id=":27_1" function="internal">
        <lane id=":27_1_0" index="0" speed="7.42" length="4.46" shape="570.90,634.61 569.26,630.46"/>
    </edge>
    <edge id=":27_6" function="internal">
        <lane id=":27_6_0" index="0" speed="7.42" length="12.18" shape="569.26,630.46 569.07,629.99 569.50,626.67 572.17,624.65 577.09,623.94"/>
    </edge>
    <edge id=":27_2" function="internal">
        <lane id=":27_2_0" index="0" speed="5.69" length="9.22" shape="577.12,627.14 574.40,627.53 572.92,628.65 572.68,630.49 573.70,633.05"/>
    </edge>
    <edge id=":27_3" function="internal">
        <lane id=":27_3_0" index="0" speed="10.95" length="15.55" shape="577.12,627.14 572.40,626.84 568.51,625.83 565.45,624.11 563.23,621.69"/>
    </edge>
    <edge id=":27_4" function="internal">
        <lane id=":27_4_0" index="0" speed="9.81" length="12.35" shape="565.90,619.94 567.60,621.72 570.03,622.98 573.20,623.72 577.09,623.94"/>
    </edge>
    <edge id=":27_5" function="internal">
        <lane id=":27_5_0" index="0" speed="13.89" length="15.25" shape="565.90,619.94 573.70,633.05"/>
    </edge>
    <edge id=":30_0" function="internal">
        <lane id=":30_0_0" index="0" speed="10.57" length="14.36" shape="935.33,89.34 932.95,90.25 930.61,92.28 928.33,95.43 926.09,99.70"/>
    </edge>
    <edge id=":30_1" function="internal">
        <lane id=":30_1_0" index="0" speed="13.89" length="16.89" shape="935.33,89.34 931.37,90.12 927.13,91.26 922.92,92.57 919.09,93.87"/>
    </edge>
    <edge id=":30_2" function="internal">
        <lane id=":30_2_0" index="0" speed="13.89" length="17.50" shape="918.03,90.85 921.96,89.53 926.37,88.16 930.82,86.98 934.88,86.17"/>
    </edge>
    <edge id=":30_3" function="internal">
        <lane id=":30_3_0" index="0" speed="7.41" length="6.05" shape="918.03,90.85 923.94,89.52"/>
    </edge>
    <edge id=":30_6" function="internal">
        <lane id=":30_6_0" index="0" speed="7.41" length="12.99" shape="923.94,89.52 927.25,90.56 927.97,93.95 926.09,99.70"/>
    </edge>
    <edge id=":30_4" function="internal">
        <lane id=":30_4_0" index="0" speed="5.48" length="9.68" shape="923.18,98.37 924.13,95.45 923.77,93.72 922.09,93.20 919.09,93.87"/>
    </edge>
    <edge id=":30_5" function="internal">
        <lane id=":30_5_0" index="0" speed="11.64" length="17.53" shape="923.18,98.37 925.84,93.39 928.68,89.70 931.69,87.29 934.88,86.17"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="13.89" length="16.70" shape="452.54,452.23 450.58,448.73 448.89,444.73 447.63,440.59 446.97,436.63"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" speed="7.52" length="5.15" shape="452.54,452.23 450.61,448.11 450.63,447.52"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" speed="7.52" length="10.58" shape="450.63,447.52 450.73,444.80 452.92,442.33 457.17,440.67"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" speed="5.89" length="9.11" shape="457.90,443.79 455.44,444.74 454.17,446.18 454.10,448.09 455.22,450.48"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" speed="7.92" length="15.45" shape="457.90,443.79 453.41,444.23 450.10,443.19 447.95,440.66 446.97,436.63"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" speed="6.41" length="9.72" shape="450.16,436.37 450.78,438.83 452.15,440.36 454.28,440.98 457.17,440.67"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="13.89" length="15.14" shape="450.16,436.37 450.74,440.09 451.82,443.73 453.34,447.21 455.22,450.48"/>
    </edge>
    <edge id=":47_0" function="internal">
        <lane id=":47_0_0" index="0" speed="13.89" length="16.09" shape="939.09,533.93 935.20,533.92 931.17,534.70 927.25,536.06 923.71,537.81"/>
    </edge>
    <edge id=":47_1" function="internal">
        <lane id=":47_1_0" index="0" speed="13.89" length="18.12" shape="939.09,533.93 934.94,533.11 930.31,531.77 925.76,530.16 921.85,528.52"/>
    </edge>
    <edge id=":47_2" function="internal">
        <lane id=":47_2_0" index="0" speed="7.86" length="4.64" shape="939.09,533.93 935.16,532.81 934.74,532.45"/>
    </edge>
    <edge id=":47_12" function="internal">
        <lane id=":47_12_0" index="0" speed="7.86" length="10.23" shape="934.74,532.45 932.70,530.67 931.68,527.52 932.13,523.34"/>
    </edge>
    <edge id=":47_3" function="internal">
        <lane id=":47_3_0" index="0" speed="6.34" length="9.26" shape="935.23,524.11 934.95,526.74 935.56,528.72 937.08,530.06 939.50,530.76"/>
    </edge>
    <edge id=":47_4" function="internal">
        <lane id=":47_4_0" index="0" speed="13.78" length="18.38" shape="935.23,524.11 933.73,528.08 931.31,531.69 927.97,534.93 923.71,537.81"/>
    </edge>
    <edge id=":47_5" function="internal">
        <lane id=":47_5_0" index="0" speed="8.13" length="16.79" shape="935.23,524.11 933.50,527.96 930.70,529.97 926.81,530.16 921.85,528.52"/>
    </edge>
    <edge id=":47_6" function="internal">
        <lane id=":47_6_0" index="0" speed="6.67" length="10.91" shape="923.19,525.62 926.56,526.78 929.17,526.79 931.03,525.64 932.13,523.34"/>
    </edge>
    <edge id=":47_7" function="internal">
        <lane id=":47_7_0" index="0" speed="13.89" length="17.15" shape="923.19,525.62 926.96,527.22 931.19,528.73 935.50,529.98 939.50,530.76"/>
    </edge>
    <edge id=":47_8" function="internal">
        <lane id=":47_8_0" index="0" speed="7.38" length="4.35" shape="923.19,525.62 926.87,527.93"/>
    </edge>
    <edge id=":47_13" function="internal">
        <lane id=":47_13_0" index="0" speed="7.38" length="13.19" shape="926.87,527.93 927.75,528.48 929.35,531.46 928.01,534.57 923.71,537.81"/>
    </edge>
    <edge id=":47_9" function="internal">
        <lane id=":47_9_0" index="0" speed="5.58" length="9.36" shape="922.12,535.03 924.42,533.30 925.13,531.64 924.28,530.05 921.85,528.52"/>
    </edge>
    <edge id=":47_10" function="internal">
        <lane id=":47_10_0" index="0" speed="12.80" length="15.80" shape="922.12,535.03 925.85,532.53 928.75,529.75 930.85,526.68 932.13,523.34"/>
    </edge>
    <edge id=":47_11" function="internal">
        <lane id=":47_11_0" index="0" speed="13.89" length="18.11" shape="922.12,535.03 925.97,533.22 930.58,531.72 935.31,530.80 939.50,530.76"/>
    </edge>
    <edge id=":53_0" function="internal">
        <lane id=":53_0_0" index="0" speed="13.89" length="16.93" shape="778.82,620.60 775.18,622.39 771.03,623.92 766.75,624.99 762.74,625.41"/>
    </edge>
    <edge id=":53_1" function="internal">
        <lane id=":53_1_0" index="0" speed="7.44" length="5.37" shape="778.82,620.60 774.33,622.41 773.81,622.35"/>
    </edge>
    <edge id=":53_6" function="internal">
        <lane id=":53_6_0" index="0" speed="7.44" length="10.98" shape="773.81,622.35 771.02,622.03 768.88,619.47 767.92,614.73"/>
    </edge>
    <edge id=":53_2" function="internal">
        <lane id=":53_2_0" index="0" speed="5.74" length="9.18" shape="771.12,614.53 771.66,617.19 772.85,618.63 774.71,618.84 777.23,617.82"/>
    </edge>
    <edge id=":53_3" function="internal">
        <lane id=":53_3_0" index="0" speed="8.26" length="15.82" shape="771.12,614.53 770.85,619.26 769.37,622.65 766.66,624.70 762.74,625.41"/>
    </edge>
    <edge id=":53_4" function="internal">
        <lane id=":53_4_0" index="0" speed="6.83" length="10.47" shape="762.71,622.21 765.17,621.72 766.86,620.31 767.77,617.98 767.92,614.73"/>
    </edge>
    <edge id=":53_5" function="internal">
        <lane id=":53_5_0" index="0" speed="13.89" length="15.32" shape="762.71,622.21 766.48,621.85 770.22,620.93 773.84,619.55 777.23,617.82"/>
    </edge>
    <edge id=":55_0" function="internal">
        <lane id=":55_0_0" index="0" speed="13.89" length="13.13" shape="270.56,447.04 267.79,449.14 265.43,451.18 263.35,453.46 261.41,456.31"/>
    </edge>
    <edge id=":55_1" function="internal">
        <lane id=":55_1_0" index="0" speed="7.54" length="4.22" shape="270.56,447.04 266.85,449.06"/>
    </edge>
    <edge id=":55_6" function="internal">
        <lane id=":55_6_0" index="0" speed="7.54" length="11.42" shape="266.85,449.06 266.59,449.20 263.29,449.28 260.66,447.29 258.70,443.21"/>
    </edge>
    <edge id=":55_2" function="internal">
        <lane id=":55_2_0" index="0" speed="5.91" length="9.10" shape="261.75,442.24 262.89,444.61 264.42,445.78 266.34,445.73 268.65,444.47"/>
    </edge>
    <edge id=":55_3" function="internal">
        <lane id=":55_3_0" index="0" speed="11.92" length="14.47" shape="261.75,442.24 262.77,446.41 263.06,450.15 262.60,453.45 261.41,456.31"/>
    </edge>
    <edge id=":55_4" function="internal">
        <lane id=":55_4_0" index="0" speed="10.80" length="11.79" shape="258.66,454.68 259.56,452.44 259.86,449.78 259.58,446.71 258.70,443.21"/>
    </edge>
    <edge id=":55_5" function="internal">
        <lane id=":55_5_0" index="0" speed="13.89" length="14.39" shape="258.66,454.68 260.72,451.69 263.10,449.08 265.75,446.72 268.65,444.47"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="13.89" length="17.38" shape="835.37,298.02 833.27,301.56 830.34,305.07 826.95,308.15 823.50,310.38"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="7.52" length="5.68" shape="835.37,298.02 832.91,301.88 831.95,302.43"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" speed="7.52" length="10.09" shape="831.95,302.43 830.04,303.53 826.78,302.98 823.12,300.23"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" speed="5.87" length="9.11" shape="825.39,297.97 827.50,299.56 829.38,299.87 831.04,298.92 832.46,296.69"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="7.57" length="15.71" shape="825.39,297.97 828.14,301.61 828.74,304.90 827.20,307.82 823.50,310.38"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" speed="5.96" length="9.22" shape="822.07,307.52 824.22,306.02 825.12,304.31 824.75,302.38 823.12,300.23"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="13.89" length="15.27" shape="822.07,307.52 825.29,305.53 828.17,302.97 830.59,299.99 832.46,296.69"/>
    </edge>
    <edge id=":69_0" function="internal">
        <lane id=":69_0_0" index="0" speed="5.79" length="9.15" shape="277.76,178.10 275.53,176.60 273.65,176.41 272.13,177.53 270.97,179.95"/>
    </edge>
    <edge id=":69_1" function="internal">
        <lane id=":69_1_0" index="0" speed="13.89" length="14.82" shape="277.76,178.10 275.01,175.58 272.38,172.99 269.92,170.25 267.65,167.30"/>
    </edge>
    <edge id=":69_2" function="internal">
        <lane id=":69_2_0" index="0" speed="13.89" length="14.09" shape="270.27,165.47 272.46,168.32 274.76,170.87 277.22,173.28 279.89,175.71"/>
    </edge>
    <edge id=":69_3" function="internal">
        <lane id=":69_3_0" index="0" speed="11.37" length="3.32" shape="270.27,165.47 271.69,168.33 271.71,168.45"/>
    </edge>
    <edge id=":69_6" function="internal">
        <lane id=":69_6_0" index="0" speed="11.37" length="11.69" shape="271.71,168.45 272.28,171.70 272.04,175.57 270.97,179.95"/>
    </edge>
    <edge id=":69_4" function="internal">
        <lane id=":69_4_0" index="0" speed="10.24" length="12.06" shape="267.92,178.97 268.83,175.34 269.09,172.18 268.70,169.50 267.65,167.30"/>
    </edge>
    <edge id=":69_5" function="internal">
        <lane id=":69_5_0" index="0" speed="7.47" length="16.13" shape="267.92,178.97 269.97,174.70 272.65,172.73 275.96,173.07 279.89,175.71"/>
    </edge>
    <edge id=":72_0" function="internal">
        <lane id=":72_0_0" index="0" speed="6.43" length="9.03" shape="677.71,813.66 675.23,813.38 673.29,813.98 671.88,815.44 671.01,817.77"/>
    </edge>
    <edge id=":72_1" function="internal">
        <lane id=":72_1_0" index="0" speed="11.76" length="13.29" shape="677.71,813.66 674.13,812.45 671.16,810.84 668.78,808.81 667.00,806.38"/>
    </edge>
    <edge id=":72_2" function="internal">
        <lane id=":72_2_0" index="0" speed="10.59" length="10.71" shape="669.80,804.81 671.20,806.71 673.12,808.29 675.55,809.58 678.50,810.56"/>
    </edge>
    <edge id=":72_3" function="internal">
        <lane id=":72_3_0" index="0" speed="12.74" length="13.34" shape="669.80,804.81 671.17,807.99 671.72,811.10 671.62,814.30 671.01,817.77"/>
    </edge>
    <edge id=":72_4" function="internal">
        <lane id=":72_4_0" index="0" speed="11.66" length="11.12" shape="667.88,817.08 668.54,813.96 668.76,811.53 668.32,809.20 667.00,806.38"/>
    </edge>
    <edge id=":72_5" function="internal">
        <lane id=":72_5_0" index="0" speed="7.94" length="3.70" shape="667.88,817.08 669.19,813.62"/>
    </edge>
    <edge id=":72_6" function="internal">
        <lane id=":72_6_0" index="0" speed="7.94" length="10.63" shape="669.19,813.62 669.27,813.39 671.50,811.07 674.58,810.13 678.50,810.56"/>
    </edge>
    <edge id=":74_0" function="internal">
        <lane id=":74_0_0" index="0" speed="6.31" length="10.70" shape="1100.85,72.15 1097.81,70.51 1095.39,70.25 1093.62,71.35 1092.48,73.83"/>
    </edge>
    <edge id=":74_1" function="internal">
        <lane id=":74_1_0" index="0" speed="13.89" length="17.08" shape="1100.85,72.15 1097.28,70.16 1093.07,68.61 1088.69,67.72 1084.65,67.74"/>
    </edge>
    <edge id=":74_2" function="internal">
        <lane id=":74_2_0" index="0" speed="7.38" length="17.84" shape="1100.85,72.15 1096.73,68.48 1095.65,65.25 1097.61,62.47 1102.60,60.13"/>
    </edge>
    <edge id=":74_3" function="internal">
        <lane id=":74_3_0" index="0" speed="5.55" length="9.42" shape="1103.59,63.17 1100.96,64.41 1099.93,65.88 1100.50,67.58 1102.67,69.52"/>
    </edge>
    <edge id=":74_4" function="internal">
        <lane id=":74_4_0" index="0" speed="11.14" length="16.08" shape="1103.59,63.17 1099.48,64.95 1096.26,67.32 1093.92,70.28 1092.48,73.83"/>
    </edge>
    <edge id=":74_5" function="internal">
        <lane id=":74_5_0" index="0" speed="13.89" length="19.50" shape="1103.59,63.17 1099.32,64.43 1094.20,65.76 1089.03,66.94 1084.65,67.74"/>
    </edge>
    <edge id=":74_6" function="internal">
        <lane id=":74_6_0" index="0" speed="13.89" length="18.95" shape="1084.20,64.57 1088.49,63.79 1093.47,62.66 1098.42,61.37 1102.60,60.13"/>
    </edge>
    <edge id=":74_7" function="internal">
        <lane id=":74_7_0" index="0" speed="13.89" length="3.66" shape="1084.20,64.57 1087.86,64.63"/>
    </edge>
    <edge id=":74_8" function="internal">
        <lane id=":74_8_0" index="0" speed="7.48" length="4.09" shape="1084.20,64.57 1088.28,64.55"/>
    </edge>
    <edge id=":74_12" function="internal">
        <lane id=":74_12_0" index="0" speed="13.89" length="15.73" shape="1087.86,64.63 1088.59,64.64 1093.75,65.71 1098.74,67.45 1102.67,69.52"/>
    </edge>
    <edge id=":74_13" function="internal">
        <lane id=":74_13_0" index="0" speed="7.48" length="11.92" shape="1088.28,64.55 1088.88,64.54 1091.82,66.08 1093.02,69.17 1092.48,73.83"/>
    </edge>
    <edge id=":74_9" function="internal">
        <lane id=":74_9_0" index="0" speed="5.82" length="9.14" shape="1089.38,73.02 1089.69,70.36 1089.01,68.60 1087.33,67.72 1084.65,67.74"/>
    </edge>
    <edge id=":74_10" function="internal">
        <lane id=":74_10_0" index="0" speed="12.16" length="19.29" shape="1089.38,73.02 1091.12,68.70 1093.91,65.11 1097.73,62.25 1102.60,60.13"/>
    </edge>
    <edge id=":74_11" function="internal">
        <lane id=":74_11_0" index="0" speed="7.86" length="17.31" shape="1089.38,73.02 1091.26,68.77 1094.10,66.77 1097.90,67.02 1102.67,69.52"/>
    </edge>
    <edge id=":78_0" function="internal">
        <lane id=":78_0_0" index="0" speed="10.76" length="9.81" shape="1180.81,568.70 1178.88,566.60 1177.21,565.47 1175.24,564.90 1172.37,564.50"/>
    </edge>
    <edge id=":78_1" function="internal">
        <lane id=":78_1_0" index="0" speed="9.90" length="3.11" shape="1180.81,568.70 1179.25,566.26 1179.19,566.05"/>
    </edge>
    <edge id=":78_6" function="internal">
        <lane id=":78_6_0" index="0" speed="9.90" length="8.93" shape="1179.19,566.05 1178.42,563.55 1178.30,560.56 1178.90,557.30"/>
    </edge>
    <edge id=":78_2" function="internal">
        <lane id=":78_2_0" index="0" speed="8.59" length="8.93" shape="1181.98,558.17 1181.51,560.64 1181.57,562.88 1182.16,564.88 1183.27,566.65"/>
    </edge>
    <edge id=":78_3" function="internal">
        <lane id=":78_3_0" index="0" speed="8.04" length="12.74" shape="1181.98,558.17 1180.61,561.31 1178.55,563.41 1175.80,564.47 1172.37,564.50"/>
    </edge>
    <edge id=":78_4" function="internal">
        <lane id=":78_4_0" index="0" speed="6.54" length="8.11" shape="1172.79,561.33 1174.97,561.31 1176.72,560.63 1178.03,559.29 1178.90,557.30"/>
    </edge>
    <edge id=":78_5" function="internal">
        <lane id=":78_5_0" index="0" speed="11.92" length="12.13" shape="1172.79,561.33 1176.07,561.89 1178.69,562.79 1180.98,564.29 1183.27,566.65"/>
    </edge>
    <edge id=":80_0" function="internal">
        <lane id=":80_0_0" index="0" speed="6.01" length="9.08" shape="990.45,327.59 988.04,326.67 986.10,326.85 984.64,328.14 983.66,330.54"/>
    </edge>
    <edge id=":80_1" function="internal">
        <lane id=":80_1_0" index="0" speed="7.93" length="15.10" shape="990.45,327.59 986.99,325.00 985.28,322.05 985.35,318.76 987.17,315.12"/>
    </edge>
    <edge id=":80_2" function="internal">
        <lane id=":80_2_0" index="0" speed="6.43" length="9.52" shape="989.78,316.97 988.66,319.23 988.66,321.29 989.78,323.14 992.01,324.80"/>
    </edge>
    <edge id=":80_3" function="internal">
        <lane id=":80_3_0" index="0" speed="13.89" length="14.96" shape="989.78,316.97 987.77,320.13 986.09,323.47 984.72,326.95 983.66,330.54"/>
    </edge>
    <edge id=":80_4" function="internal">
        <lane id=":80_4_0" index="0" speed="13.89" length="16.15" shape="980.55,329.76 981.69,326.00 983.23,322.15 985.09,318.45 987.17,315.12"/>
    </edge>
    <edge id=":80_5" function="internal">
        <lane id=":80_5_0" index="0" speed="7.61" length="4.80" shape="980.55,329.76 982.20,325.72 982.53,325.43"/>
    </edge>
    <edge id=":80_6" function="internal">
        <lane id=":80_6_0" index="0" speed="7.61" length="10.50" shape="982.53,325.43 984.66,323.54 987.93,323.24 992.01,324.80"/>
    </edge>
    <edge id=":82_0" function="internal">
        <lane id=":82_0_0" index="0" speed="5.67" length="9.24" shape="224.20,334.35 223.02,331.84 221.53,330.76 219.72,331.11 217.59,332.89"/>
    </edge>
    <edge id=":82_1" function="internal">
        <lane id=":82_1_0" index="0" speed="13.89" length="15.13" shape="224.20,334.35 223.14,330.69 222.39,326.93 222.21,323.17 222.86,319.51"/>
    </edge>
    <edge id=":82_2" function="internal">
        <lane id=":82_2_0" index="0" speed="13.89" length="13.22" shape="225.91,320.49 225.26,323.84 225.44,326.93 226.19,330.03 227.26,333.38"/>
    </edge>
    <edge id=":82_3" function="internal">
        <lane id=":82_3_0" index="0" speed="13.89" length="15.04" shape="225.91,320.49 224.44,323.92 222.44,327.09 220.10,330.07 217.59,332.89"/>
    </edge>
    <edge id=":82_4" function="internal">
        <lane id=":82_4_0" index="0" speed="13.89" length="13.69" shape="215.23,330.73 217.63,328.09 219.74,325.52 221.50,322.75 222.86,319.51"/>
    </edge>
    <edge id=":82_5" function="internal">
        <lane id=":82_5_0" index="0" speed="7.41" length="4.55" shape="215.23,330.73 218.72,327.81"/>
    </edge>
    <edge id=":82_6" function="internal">
        <lane id=":82_6_0" index="0" speed="7.41" length="12.25" shape="218.72,327.81 219.10,327.49 222.39,326.86 225.11,328.82 227.26,333.38"/>
    </edge>
    <edge id=":84_0" function="internal">
        <lane id=":84_0_0" index="0" speed="6.92" length="11.67" shape="162.07,641.29 159.23,638.56 156.66,637.26 154.37,637.38 152.35,638.94"/>
    </edge>
    <edge id=":84_1" function="internal">
        <lane id=":84_1_0" index="0" speed="13.89" length="19.93" shape="162.07,641.29 149.53,625.81"/>
    </edge>
    <edge id=":84_2" function="internal">
        <lane id=":84_2_0" index="0" speed="10.79" length="6.14" shape="162.07,641.29 158.93,636.69 158.76,636.15"/>
    </edge>
    <edge id=":84_3" function="internal">
        <lane id=":84_3_0" index="0" speed="7.39" length="5.95" shape="162.07,641.29 158.83,636.49 158.82,636.34"/>
    </edge>
    <edge id=":84_20" function="internal">
        <lane id=":84_20_0" index="0" speed="10.79" length="13.88" shape="158.76,636.15 157.47,632.08 157.68,627.47 159.57,622.84"/>
    </edge>
    <edge id=":84_21" function="internal">
        <lane id=":84_21_0" index="0" speed="7.39" length="12.52" shape="158.82,636.34 158.58,633.06 161.34,631.01 167.09,630.33"/>
    </edge>
    <edge id=":84_4" function="internal">
        <lane id=":84_4_0" index="0" speed="5.51" length="9.55" shape="167.09,633.53 164.11,633.88 162.69,634.94 162.81,636.72 164.49,639.20"/>
    </edge>
    <edge id=":84_5" function="internal">
        <lane id=":84_5_0" index="0" speed="12.18" length="16.19" shape="167.09,633.53 162.32,633.87 158.28,634.88 154.95,636.57 152.35,638.94"/>
    </edge>
    <edge id=":84_6" function="internal">
        <lane id=":84_6_0" index="0" speed="12.98" length="19.90" shape="167.09,633.53 161.56,633.04 156.79,631.59 152.78,629.18 149.53,625.81"/>
    </edge>
    <edge id=":84_7" function="internal">
        <lane id=":84_7_0" index="0" speed="7.60" length="17.84" shape="167.09,633.53 161.44,632.86 158.31,630.85 157.68,627.51 159.57,622.84"/>
    </edge>
    <edge id=":84_8" function="internal">
        <lane id=":84_8_0" index="0" speed="5.92" length="10.25" shape="162.33,624.47 161.33,627.03 161.79,628.86 163.71,629.96 167.09,630.33"/>
    </edge>
    <edge id=":84_9" function="internal">
        <lane id=":84_9_0" index="0" speed="9.69" length="16.01" shape="162.33,624.47 160.86,628.12 160.73,631.79 161.94,635.48 164.49,639.20"/>
    </edge>
    <edge id=":84_10" function="internal">
        <lane id=":84_10_0" index="0" speed="13.89" length="17.59" shape="162.33,624.47 160.15,628.00 157.58,631.87 154.90,635.66 152.35,638.94"/>
    </edge>
    <edge id=":84_11" function="internal">
        <lane id=":84_11_0" index="0" speed="7.60" length="5.19" shape="162.33,624.47 159.24,628.43 159.09,628.50"/>
    </edge>
    <edge id=":84_22" function="internal">
        <lane id=":84_22_0" index="0" speed="7.60" length="11.37" shape="159.09,628.50 156.08,629.97 152.84,629.10 149.53,625.81"/>
    </edge>
    <edge id=":84_12" function="internal">
        <lane id=":84_12_0" index="0" speed="5.97" length="9.70" shape="152.09,623.90 154.00,625.76 155.88,626.20 157.74,625.23 159.57,622.84"/>
    </edge>
    <edge id=":84_13" function="internal">
        <lane id=":84_13_0" index="0" speed="12.00" length="16.93" shape="152.09,623.90 154.83,626.71 158.24,628.72 162.33,629.93 167.09,630.33"/>
    </edge>
    <edge id=":84_14" function="internal">
        <lane id=":84_14_0" index="0" speed="13.89" length="19.70" shape="152.09,623.90 164.49,639.20"/>
    </edge>
    <edge id=":84_15" function="internal">
        <lane id=":84_15_0" index="0" speed="9.41" length="4.43" shape="152.09,623.90 154.30,627.74"/>
    </edge>
    <edge id=":84_23" function="internal">
        <lane id=":84_23_0" index="0" speed="9.41" length="11.95" shape="154.30,627.74 154.37,627.86 155.17,631.69 154.50,635.38 152.35,638.94"/>
    </edge>
    <edge id=":84_16" function="internal">
        <lane id=":84_16_0" index="0" speed="8.15" length="12.08" shape="149.89,636.90 151.42,634.32 151.88,631.61 151.24,628.77 149.53,625.81"/>
    </edge>
    <edge id=":84_17" function="internal">
        <lane id=":84_17_0" index="0" speed="13.89" length="17.08" shape="149.89,636.90 152.39,633.68 154.97,630.04 157.44,626.31 159.57,622.84"/>
    </edge>
    <edge id=":84_18" function="internal">
        <lane id=":84_18_0" index="0" speed="13.16" length="4.24" shape="149.89,636.90 153.00,634.02"/>
    </edge>
    <edge id=":84_19" function="internal">
        <lane id=":84_19_0" index="0" speed="8.33" length="3.26" shape="149.89,636.90 152.41,634.82"/>
    </edge>
    <edge id=":84_24" function="internal">
        <lane id=":84_24_0" index="0" speed="13.16" length="14.77" shape="153.00,634.02 156.91,631.97 161.61,630.74 167.09,630.33"/>
    </edge>
    <edge id=":84_25" function="internal">
        <lane id=":84_25_0" index="0" speed="8.33" length="14.17" shape="152.41,634.82 153.11,634.25 156.62,633.75 160.42,635.40 164.49,639.20"/>
    </edge>
    <edge id=":94_0" function="internal">
        <lane id=":94_0_0" index="0" speed="8.97" length="14.41" shape="884.15,874.31 883.54,870.92 881.83,868.17 879.00,866.06 875.06,864.58"/>
    </edge>
    <edge id=":94_1" function="internal">
        <lane id=":94_1_0" index="0" speed="13.89" length="18.23" shape="884.15,874.31 883.75,870.08 882.80,865.32 881.49,860.63 880.03,856.63"/>
    </edge>
    <edge id=":94_2" function="internal">
        <lane id=":94_2_0" index="0" speed="7.51" length="15.79" shape="884.15,874.31 884.73,869.75 886.61,867.03 889.79,866.14 894.29,867.08"/>
    </edge>
    <edge id=":94_3" function="internal">
        <lane id=":94_3_0" index="0" speed="5.87" length="9.12" shape="893.20,870.09 890.61,869.55 888.77,870.06 887.68,871.63 887.35,874.26"/>
    </edge>
    <edge id=":94_4" function="internal">
        <lane id=":94_4_0" index="0" speed="13.89" length="18.96" shape="893.20,870.09 889.06,868.69 884.18,867.17 879.27,865.73 875.06,864.58"/>
    </edge>
    <edge id=":94_5" function="internal">
        <lane id=":94_5_0" index="0" speed="13.89" length="4.79" shape="893.20,870.09 889.60,868.04 889.11,867.61"/>
    </edge>
    <edge id=":94_12" function="internal">
        <lane id=":94_12_0" index="0" speed="13.89" length="14.37" shape="889.11,867.61 885.80,864.70 882.40,860.68 880.03,856.63"/>
    </edge>
    <edge id=":94_6" function="internal">
        <lane id=":94_6_0" index="0" speed="13.01" length="16.74" shape="882.97,855.37 885.13,859.49 887.73,862.81 890.78,865.34 894.29,867.08"/>
    </edge>
    <edge id=":94_7" function="internal">
        <lane id=":94_7_0" index="0" speed="13.89" length="19.46" shape="882.97,855.37 884.48,859.56 885.87,864.67 886.91,869.85 887.35,874.26"/>
    </edge>
    <edge id=":94_8" function="internal">
        <lane id=":94_8_0" index="0" speed="7.38" length="17.88" shape="882.97,855.37 884.51,860.69 883.70,864.00 880.55,865.30 875.06,864.58"/>
    </edge>
    <edge id=":94_9" function="internal">
        <lane id=":94_9_0" index="0" speed="5.55" length="9.43" shape="875.86,861.49 878.75,861.86 880.41,861.18 880.84,859.43 880.03,856.63"/>
    </edge>
    <edge id=":94_10" function="internal">
        <lane id=":94_10_0" index="0" speed="13.89" length="19.26" shape="875.86,861.49 880.12,862.65 885.12,864.12 890.10,865.67 894.29,867.08"/>
    </edge>
    <edge id=":94_11" function="internal">
        <lane id=":94_11_0" index="0" speed="9.98" length="5.76" shape="875.86,861.49 879.98,863.39 880.90,864.19"/>
    </edge>
    <edge id=":94_13" function="internal">
        <lane id=":94_13_0" index="0" speed="9.98" length="12.30" shape="880.90,864.19 883.66,866.56 886.30,870.39 887.35,874.26"/>
    </edge>
    <edge id=":98_0" function="internal">
        <lane id=":98_0_0" index="0" speed="13.89" length="17.27" shape="639.20,966.64 637.95,962.74 635.94,958.67 633.41,954.90 630.63,951.90"/>
    </edge>
    <edge id=":98_1" function="internal">
        <lane id=":98_1_0" index="0" speed="13.89" length="19.39" shape="639.20,966.64 638.62,962.25 638.42,956.99 638.61,951.73 639.22,947.34"/>
    </edge>
    <edge id=":98_2" function="internal">
        <lane id=":98_2_0" index="0" speed="7.40" length="16.94" shape="639.20,966.64 638.80,961.55 640.21,958.50 643.41,957.48 648.41,958.50"/>
    </edge>
    <edge id=":98_3" function="internal">
        <lane id=":98_3_0" index="0" speed="5.65" length="9.26" shape="647.37,961.53 644.63,960.97 642.88,961.53 642.12,963.19 642.33,965.98"/>
    </edge>
    <edge id=":98_4" function="internal">
        <lane id=":98_4_0" index="0" speed="13.89" length="19.39" shape="647.37,961.53 643.29,959.80 638.64,957.33 634.17,954.56 630.63,951.90"/>
    </edge>
    <edge id=":98_5" function="internal">
        <lane id=":98_5_0" index="0" speed="9.40" length="5.89" shape="647.37,961.53 642.93,959.28 642.32,958.61"/>
    </edge>
    <edge id=":98_12" function="internal">
        <lane id=":98_12_0" index="0" speed="9.40" length="12.33" shape="642.32,958.61 640.09,956.17 638.85,952.19 639.22,947.34"/>
    </edge>
    <edge id=":98_6" function="internal">
        <lane id=":98_6_0" index="0" speed="8.16" length="13.48" shape="642.34,948.03 642.08,951.60 643.00,954.54 645.12,956.84 648.41,958.50"/>
    </edge>
    <edge id=":98_7" function="internal">
        <lane id=":98_7_0" index="0" speed="13.89" length="18.04" shape="642.34,948.03 641.74,952.21 641.54,957.00 641.74,961.80 642.33,965.98"/>
    </edge>
    <edge id=":98_8" function="internal">
        <lane id=":98_8_0" index="0" speed="7.42" length="16.64" shape="642.34,948.03 640.63,952.70 638.11,954.90 634.78,954.64 630.63,951.90"/>
    </edge>
    <edge id=":98_9" function="internal">
        <lane id=":98_9_0" index="0" speed="5.69" length="9.22" shape="632.73,949.49 635.03,951.00 636.87,951.15 638.27,949.93 639.22,947.34"/>
    </edge>
    <edge id=":98_10" function="internal">
        <lane id=":98_10_0" index="0" speed="13.89" length="18.17" shape="632.73,949.49 636.10,952.05 640.21,954.61 644.50,956.87 648.41,958.50"/>
    </edge>
    <edge id=":98_11" function="internal">
        <lane id=":98_11_0" index="0" speed="13.89" length="3.67" shape="632.73,949.49 635.18,952.22"/>
    </edge>
    <edge id=":98_13" function="internal">
        <lane id=":98_13_0" index="0" speed="13.89" length="15.61" shape="635.18,952.22 635.67,952.76 638.55,957.13 640.92,961.80 642.33,965.98"/>
    </edge>

    <edge id="-101" from="100" to="74" priority="-1">
        <lane id="-101_0" index="0" speed="13.89" length="187.18" shape="1281.56,5.14 1103.59,63.17"/>
    </edge>
    <edge id="-103" from="102" to="74" priority="-1">
        <lane id="-103_0" index="0" speed="13.89" length="130.14" shape="1207.95,146.09 1100.85,72.15"/>
    </edge>
    <edge id="-107" from="106" to="74" priority="-1">
        <lane id="-107_0" index="0" speed="13.89" length="149.57" shape="1051.77,217.79 1089.38,73.02"/>
    </edge>
    <edge id="-110" from="109" to="78" priority="-1">
        <lane id="-110_0" index="0" speed="13.89" length="88.96" shape="1237.71,637.08 1180.81,568.70"/>
    </edge>
    <edge id="-120" from="119" to="78" priority="-1">
        <lane id="-120_0" index="0" speed="13.89" length="226.06" shape="1243.51,340.64 1181.98,558.17"/>
    </edge>
    <edge id="-121" from="106" to="80" priority="-1">
        <lane id="-121_0" index="0" speed="13.89" length="102.36" shape="1049.09,233.55 989.78,316.97"/>
    </edge>
    <edge id="-19" from="18" to="1" priority="-1">
        <lane id="-19_0" index="0" speed="13.89" length="213.53" shape="694.62,180.04 647.53,388.32"/>
    </edge>
    <edge id="-197" from="196" to="80" priority="-1">
        <lane id="-197_0" index="0" speed="13.89" length="124.56" shape="1099.29,388.17 990.45,327.59"/>
    </edge>
    <edge id="-200" from="199" to="84" priority="-1">
        <lane id="-200_0" index="0" speed="13.89" length="156.39" shape="323.47,633.71 167.09,633.53"/>
    </edge>
    <edge id="-202" from="201" to="84" priority="-1">
        <lane id="-202_0" index="0" speed="13.89" length="123.79" shape="243.07,734.91 162.07,641.29"/>
    </edge>
    <edge id="-208" from="207" to="84" priority="-1">
        <lane id="-208_0" index="0" speed="13.89" length="237.11" shape="-1.23,819.61 149.89,636.90"/>
    </edge>
    <edge id="-214" from="213" to="84" priority="-1">
        <lane id="-214_0" index="0" speed="13.89" length="149.65" shape="62.65,503.92 152.09,623.90"/>
    </edge>
    <edge id="-218" from="217" to="94" priority="-1">
        <lane id="-218_0" index="0" speed="13.89" length="124.42" shape="834.07,740.96 882.97,855.37"/>
    </edge>
    <edge id="-22" from="21" to="4" priority="-1">
        <lane id="-22_0" index="0" speed="13.89" length="107.28" shape="441.29,329.46 450.16,436.37"/>
    </edge>
    <edge id="-220" from="219" to="94" priority="-1">
        <lane id="-220_0" index="0" speed="13.89" length="154.93" shape="1038.94,922.66 893.20,870.09"/>
    </edge>
    <edge id="-224" from="223" to="94" priority="-1">
        <lane id="-224_0" index="0" speed="13.89" length="138.60" shape="886.07,1012.89 884.15,874.31"/>
    </edge>
    <edge id="-226" from="225" to="98" priority="-1">
        <lane id="-226_0" index="0" speed="13.89" length="98.45" shape="659.65,1062.94 639.20,966.64"/>
    </edge>
    <edge id="-236" from="235" to="98" priority="-1">
        <lane id="-236_0" index="0" speed="13.89" length="209.42" shape="474.75,812.01 632.73,949.49"/>
    </edge>
    <edge id="-244" from="243" to="98" priority="-1">
        <lane id="-244_0" index="0" speed="13.89" length="222.09" shape="857.28,1034.06 647.37,961.53"/>
    </edge>
    <edge id="-245" from="102" to="100" priority="-1">
        <lane id="-245_0" index="0" speed="13.89" length="148.73" shape="1218.74,142.62 1285.49,9.71"/>
    </edge>
    <edge id="-247" from="246" to="100" priority="-1">
        <lane id="-247_0" index="0" speed="13.89" length="175.57" shape="1452.53,87.87 1297.83,4.86"/>
    </edge>
    <edge id="-253" from="252" to="102" priority="-1">
        <lane id="-253_0" index="0" speed="13.89" length="135.25" shape="1267.15,283.68 1217.93,157.70"/>
    </edge>
    <edge id="-254" from="106" to="102" priority="-1">
        <lane id="-254_0" index="0" speed="13.89" length="163.34" shape="1059.71,222.60 1207.40,152.83"/>
    </edge>
    <edge id="-257" from="256" to="109" priority="-1">
        <lane id="-257_0" index="0" speed="13.89" length="233.47" shape="1010.81,713.51 1233.83,644.47"/>
    </edge>
    <edge id="-267" from="266" to="109" priority="-1">
        <lane id="-267_0" index="0" speed="13.89" length="123.02" shape="1340.32,554.25 1251.04,638.88"/>
    </edge>
    <edge id="-269" from="268" to="109" priority="-1">
        <lane id="-269_0" index="0" speed="13.89" length="137.32" shape="1187.65,779.51 1239.06,652.18"/>
    </edge>
    <edge id="-270" from="196" to="119" priority="-1">
        <lane id="-270_0" index="0" speed="13.89" length="144.20" shape="1102.18,385.47 1237.20,334.84"/>
    </edge>
    <edge id="-273" from="213" to="82" priority="-1">
        <lane id="-273_0" index="0" speed="13.89" length="229.20" shape="60.39,499.72 215.23,330.73"/>
    </edge>
    <edge id="-275" from="201" to="199" priority="-1">
        <lane id="-275_0" index="0" speed="13.89" length="121.81" shape="247.93,732.80 326.13,639.41"/>
    </edge>
    <edge id="-276" from="235" to="199" priority="-1">
        <lane id="-276_0" index="0" speed="13.89" length="219.91" shape="472.00,813.73 337.92,639.43"/>
    </edge>
    <edge id="-28" from="27" to="4" priority="-1">
        <lane id="-28_0" index="0" speed="13.89" length="202.40" shape="563.23,621.69 452.54,452.23"/>
    </edge>
    <edge id="-29" from="18" to="6" priority="-1">
        <lane id="-29_0" index="0" speed="13.89" length="172.63" shape="703.28,175.93 825.39,297.97"/>
    </edge>
    <edge id="-292" from="291" to="199" priority="-1">
        <lane id="-292_0" index="0" speed="13.89" length="101.68" shape="364.90,528.41 337.59,626.35"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" speed="13.89" length="110.44" shape="753.08,450.30 652.65,404.35"/>
    </edge>
    <edge id="-31" from="30" to="6" priority="-1">
        <lane id="-31_0" index="0" speed="13.89" length="218.08" shape="926.09,99.70 835.37,298.02"/>
    </edge>
    <edge id="-32" from="30" to="18" priority="-1">
        <lane id="-32_0" index="0" speed="13.89" length="227.39" shape="919.09,93.87 704.34,168.65"/>
    </edge>
    <edge id="-38" from="37" to="18" priority="-1">
        <lane id="-38_0" index="0" speed="13.89" length="115.74" shape="668.17,49.85 695.03,162.42"/>
    </edge>
    <edge id="-48" from="47" to="2" priority="-1">
        <lane id="-48_0" index="0" speed="13.89" length="170.73" shape="921.85,528.52 766.96,456.71"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" speed="13.89" length="185.15" shape="457.17,440.67 637.39,398.27"/>
    </edge>
    <edge id="-54" from="53" to="2" priority="-1">
        <lane id="-54_0" index="0" speed="13.89" length="154.27" shape="767.92,614.73 758.12,460.77"/>
    </edge>
    <edge id="-56" from="55" to="21" priority="-1">
        <lane id="-56_0" index="0" speed="13.89" length="201.21" shape="268.65,444.47 430.10,324.40"/>
    </edge>
    <edge id="-64" from="63" to="21" priority="-1">
        <lane id="-64_0" index="0" speed="13.89" length="137.33" shape="567.05,255.19 445.14,318.42"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" speed="13.89" length="189.54" shape="823.50,310.38 653.93,395.08"/>
    </edge>
    <edge id="-70" from="69" to="21" priority="-1">
        <lane id="-70_0" index="0" speed="13.89" length="206.68" shape="279.89,175.71 434.05,313.39"/>
    </edge>
    <edge id="-71" from="53" to="27" priority="-1">
        <lane id="-71_0" index="0" speed="13.89" length="185.62" shape="762.74,625.41 577.12,627.14"/>
    </edge>
    <edge id="-73" from="72" to="27" priority="-1">
        <lane id="-73_0" index="0" speed="13.89" length="196.82" shape="667.00,806.38 570.90,634.61"/>
    </edge>
    <edge id="-75" from="74" to="30" priority="-1">
        <lane id="-75_0" index="0" speed="13.89" length="150.87" shape="1084.65,67.74 935.33,89.34"/>
    </edge>
    <edge id="-77" from="53" to="47" priority="-1">
        <lane id="-77_0" index="0" speed="13.89" length="166.87" shape="777.23,617.82 922.12,535.03"/>
    </edge>
    <edge id="-79" from="78" to="47" priority="-1">
        <lane id="-79_0" index="0" speed="13.89" length="235.28" shape="1172.37,564.50 939.09,533.93"/>
    </edge>
    <edge id="-81" from="80" to="47" priority="-1">
        <lane id="-81_0" index="0" speed="13.89" length="199.54" shape="983.66,330.54 935.23,524.11"/>
    </edge>
    <edge id="-83" from="82" to="55" priority="-1">
        <lane id="-83_0" index="0" speed="13.89" length="114.19" shape="227.26,333.38 261.75,442.24"/>
    </edge>
    <edge id="-85" from="84" to="55" priority="-1">
        <lane id="-85_0" index="0" speed="13.89" length="195.18" shape="159.57,622.84 258.66,454.68"/>
    </edge>
    <edge id="-87" from="82" to="69" priority="-1">
        <lane id="-87_0" index="0" speed="13.89" length="147.59" shape="222.86,319.51 267.92,178.97"/>
    </edge>
    <edge id="-93" from="92" to="69" priority="-1">
        <lane id="-93_0" index="0" speed="13.89" length="102.57" shape="211.35,81.50 270.27,165.47"/>
    </edge>
    <edge id="-95" from="94" to="72" priority="-1">
        <lane id="-95_0" index="0" speed="13.89" length="203.82" shape="875.06,864.58 677.71,813.66"/>
    </edge>
    <edge id="-99" from="98" to="72" priority="-1">
        <lane id="-99_0" index="0" speed="13.89" length="133.38" shape="639.22,947.34 667.88,817.08"/>
    </edge>
    <edge id="101" from="74" to="100" priority="-1">
        <lane id="101_0" index="0" speed="13.89" length="187.18" shape="1102.60,60.13 1280.57,2.10"/>
    </edge>
    <edge id="103" from="74" to="102" priority="-1">
        <lane id="103_0" index="0" speed="13.89" length="130.14" shape="1102.67,69.52 1209.77,143.46"/>
    </edge>
    <edge id="107" from="74" to="106" priority="-1">
        <lane id="107_0" index="0" speed="13.89" length="149.57" shape="1092.48,73.83 1054.86,218.59"/>
    </edge>
    <edge id="110" from="78" to="109" priority="-1">
        <lane id="110_0" index="0" speed="13.89" length="88.96" shape="1183.27,566.65 1240.17,635.04"/>
    </edge>
    <edge id="120" from="78" to="119" priority="-1">
        <lane id="120_0" index="0" speed="13.89" length="226.06" shape="1178.90,557.30 1240.43,339.77"/>
    </edge>
    <edge id="121" from="80" to="106" priority="-1">
        <lane id="121_0" index="0" speed="13.89" length="102.36" shape="987.17,315.12 1046.48,231.69"/>
    </edge>
    <edge id="19" from="1" to="18" priority="-1">
        <lane id="19_0" index="0" speed="13.89" length="213.53" shape="644.41,387.61 691.50,179.34"/>
    </edge>
    <edge id="197" from="80" to="196" priority="-1">
        <lane id="197_0" index="0" speed="13.89" length="124.56" shape="992.01,324.80 1100.84,385.37"/>
    </edge>
    <edge id="200" from="84" to="199" priority="-1">
        <lane id="200_0" index="0" speed="13.89" length="156.39" shape="167.09,630.33 323.48,630.51"/>
    </edge>
    <edge id="202" from="84" to="201" priority="-1">
        <lane id="202_0" index="0" speed="13.89" length="123.79" shape="164.49,639.20 245.49,732.82"/>
    </edge>
    <edge id="208" from="84" to="207" priority="-1">
        <lane id="208_0" index="0" speed="13.89" length="237.11" shape="152.35,638.94 1.23,821.65"/>
    </edge>
    <edge id="214" from="84" to="213" priority="-1">
        <lane id="214_0" index="0" speed="13.89" length="149.65" shape="149.53,625.81 60.08,505.83"/>
    </edge>
    <edge id="218" from="94" to="217" priority="-1">
        <lane id="218_0" index="0" speed="13.89" length="124.42" shape="880.03,856.63 831.13,742.22"/>
    </edge>
    <edge id="22" from="4" to="21" priority="-1">
        <lane id="22_0" index="0" speed="13.89" length="107.28" shape="446.97,436.63 438.10,329.72"/>
    </edge>
    <edge id="220" from="94" to="219" priority="-1">
        <lane id="220_0" index="0" speed="13.89" length="154.93" shape="894.29,867.08 1040.02,919.64"/>
    </edge>
    <edge id="224" from="94" to="223" priority="-1">
        <lane id="224_0" index="0" speed="13.89" length="138.60" shape="887.35,874.26 889.27,1012.85"/>
    </edge>
    <edge id="226" from="98" to="225" priority="-1">
        <lane id="226_0" index="0" speed="13.89" length="98.45" shape="642.33,965.98 662.79,1062.28"/>
    </edge>
    <edge id="236" from="98" to="235" priority="-1">
        <lane id="236_0" index="0" speed="13.89" length="209.42" shape="630.63,951.90 472.65,814.43"/>
    </edge>
    <edge id="244" from="98" to="243" priority="-1">
        <lane id="244_0" index="0" speed="13.89" length="222.09" shape="648.41,958.50 858.32,1031.04"/>
    </edge>
    <edge id="245" from="100" to="102" priority="-1">
        <lane id="245_0" index="0" speed="13.89" length="148.73" shape="1288.35,11.15 1221.60,144.06"/>
    </edge>
    <edge id="247" from="100" to="246" priority="-1">
        <lane id="247_0" index="0" speed="13.89" length="175.57" shape="1299.34,2.04 1454.05,85.05"/>
    </edge>
    <edge id="253" from="102" to="252" priority="-1">
        <lane id="253_0" index="0" speed="13.89" length="135.25" shape="1220.91,156.54 1270.13,282.52"/>
    </edge>
    <edge id="254" from="102" to="106" priority="-1">
        <lane id="254_0" index="0" speed="13.89" length="163.34" shape="1208.77,155.73 1061.07,225.50"/>
    </edge>
    <edge id="257" from="109" to="256" priority="-1">
        <lane id="257_0" index="0" speed="13.89" length="233.47" shape="1234.78,647.52 1011.75,716.57"/>
    </edge>
    <edge id="267" from="109" to="266" priority="-1">
        <lane id="267_0" index="0" speed="13.89" length="123.02" shape="1248.84,636.56 1338.12,551.93"/>
    </edge>
    <edge id="269" from="109" to="268" priority="-1">
        <lane id="269_0" index="0" speed="13.89" length="137.32" shape="1242.02,653.38 1190.61,780.71"/>
    </edge>
    <edge id="270" from="119" to="196" priority="-1">
        <lane id="270_0" index="0" speed="13.89" length="144.20" shape="1238.33,337.84 1103.31,388.47"/>
    </edge>
    <edge id="273" from="82" to="213" priority="-1">
        <lane id="273_0" index="0" speed="13.89" length="229.20" shape="217.59,332.89 62.75,501.88"/>
    </edge>
    <edge id="275" from="199" to="201" priority="-1">
        <lane id="275_0" index="0" speed="13.89" length="121.81" shape="328.59,641.46 250.38,734.85"/>
    </edge>
    <edge id="276" from="199" to="235" priority="-1">
        <lane id="276_0" index="0" speed="13.89" length="219.91" shape="340.46,637.47 474.53,811.78"/>
    </edge>
    <edge id="28" from="4" to="27" priority="-1">
        <lane id="28_0" index="0" speed="13.89" length="202.40" shape="455.22,450.48 565.90,619.94"/>
    </edge>
    <edge id="29" from="6" to="18" priority="-1">
        <lane id="29_0" index="0" speed="13.89" length="172.63" shape="823.12,300.23 701.02,178.19"/>
    </edge>
    <edge id="292" from="199" to="291" priority="-1">
        <lane id="292_0" index="0" speed="13.89" length="101.68" shape="334.51,625.49 361.82,527.55"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" speed="13.89" length="110.44" shape="653.99,401.44 754.41,447.39"/>
    </edge>
    <edge id="31" from="6" to="30" priority="-1">
        <lane id="31_0" index="0" speed="13.89" length="218.08" shape="832.46,296.69 923.18,98.37"/>
    </edge>
    <edge id="32" from="18" to="30" priority="-1">
        <lane id="32_0" index="0" speed="13.89" length="227.39" shape="703.29,165.63 918.03,90.85"/>
    </edge>
    <edge id="38" from="18" to="37" priority="-1">
        <lane id="38_0" index="0" speed="13.89" length="115.74" shape="691.91,163.17 665.05,50.59"/>
    </edge>
    <edge id="48" from="2" to="47" priority="-1">
        <lane id="48_0" index="0" speed="13.89" length="170.73" shape="768.30,453.80 923.19,525.62"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" speed="13.89" length="185.15" shape="638.13,401.38 457.90,443.79"/>
    </edge>
    <edge id="54" from="2" to="53" priority="-1">
        <lane id="54_0" index="0" speed="13.89" length="154.27" shape="761.31,460.57 771.12,614.53"/>
    </edge>
    <edge id="56" from="21" to="55" priority="-1">
        <lane id="56_0" index="0" speed="13.89" length="201.21" shape="432.01,326.97 270.56,447.04"/>
    </edge>
    <edge id="64" from="21" to="63" priority="-1">
        <lane id="64_0" index="0" speed="13.89" length="137.33" shape="443.66,315.58 565.57,252.35"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" speed="13.89" length="189.54" shape="652.50,392.21 822.07,307.52"/>
    </edge>
    <edge id="70" from="21" to="69" priority="-1">
        <lane id="70_0" index="0" speed="13.89" length="206.68" shape="431.91,315.78 277.76,178.10"/>
    </edge>
    <edge id="71" from="27" to="53" priority="-1">
        <lane id="71_0" index="0" speed="13.89" length="185.62" shape="577.09,623.94 762.71,622.21"/>
    </edge>
    <edge id="73" from="27" to="72" priority="-1">
        <lane id="73_0" index="0" speed="13.89" length="196.82" shape="573.70,633.05 669.80,804.81"/>
    </edge>
    <edge id="75" from="30" to="74" priority="-1">
        <lane id="75_0" index="0" speed="13.89" length="150.87" shape="934.88,86.17 1084.20,64.57"/>
    </edge>
    <edge id="77" from="47" to="53" priority="-1">
        <lane id="77_0" index="0" speed="13.89" length="166.87" shape="923.71,537.81 778.82,620.60"/>
    </edge>
    <edge id="79" from="47" to="78" priority="-1">
        <lane id="79_0" index="0" speed="13.89" length="235.28" shape="939.50,530.76 1172.79,561.33"/>
    </edge>
    <edge id="81" from="47" to="80" priority="-1">
        <lane id="81_0" index="0" speed="13.89" length="199.54" shape="932.13,523.34 980.55,329.76"/>
    </edge>
    <edge id="83" from="55" to="82" priority="-1">
        <lane id="83_0" index="0" speed="13.89" length="114.19" shape="258.70,443.21 224.20,334.35"/>
    </edge>
    <edge id="85" from="55" to="84" priority="-1">
        <lane id="85_0" index="0" speed="13.89" length="195.18" shape="261.41,456.31 162.33,624.47"/>
    </edge>
    <edge id="87" from="69" to="82" priority="-1">
        <lane id="87_0" index="0" speed="13.89" length="147.59" shape="270.97,179.95 225.91,320.49"/>
    </edge>
    <edge id="93" from="69" to="92" priority="-1">
        <lane id="93_0" index="0" speed="13.89" length="102.57" shape="267.65,167.30 208.73,83.34"/>
    </edge>
    <edge id="95" from="72" to="94" priority="-1">
        <lane id="95_0" index="0" speed="13.89" length="203.82" shape="678.50,810.56 875.86,861.49"/>
    </edge>
    <edge id="99" from="72" to="98" priority="-1">
        <lane id="99_0" index="0" speed="13.89" length="133.38" shape="671.01,817.77 642.34,948.03"/>
    </edge>

    <tlLogic id="84" type="static" programID="0" offset="0">
        <phase duration="27" state="GGggrrrrrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrryyyyrrrr"/>
        <phase duration="27" state="rrrrrrrrGGGgrrrrGGgg"/>
        <phase duration="3"  state="rrrrrrrrGyyyrrrryyyy"/>
        <phase duration="27" state="rrrrGGGGGrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="priority" x="643.60" y="398.45" incLanes="-3_0 -7_0 -19_0 -5_0" intLanes=":1_0_0 :1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_12_0 :1_6_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0 :1_13_0" shape="651.99,405.81 654.65,399.99 653.03,398.86 652.83,398.29 653.03,397.70 653.64,397.11 654.65,396.51 651.79,390.78 649.90,391.34 649.33,391.15 649.00,390.64 648.92,389.81 649.09,388.67 642.85,387.26 642.15,389.89 641.34,392.10 640.43,393.89 639.40,395.25 638.27,396.19 637.03,396.71 638.49,402.94 641.39,402.40 643.58,402.34 645.41,402.70 647.19,403.44 649.28,404.49">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="100" type="priority" x="1292.16" y="0.00" incLanes="-247_0 101_0 -245_0" intLanes=":100_0_0 :100_1_0 :100_2_0 :100_6_0 :100_4_0 :100_5_0" shape="1297.07,6.27 1300.09,0.63 1297.42,-0.51 1294.48,-1.20 1291.27,-1.43 1287.80,-1.21 1284.07,-0.55 1280.07,0.58 1282.05,6.66 1283.97,6.37 1284.46,6.62 1284.64,7.15 1284.50,7.94 1284.06,9.00 1289.78,11.87 1291.03,9.63 1292.26,7.92 1293.48,6.72 1294.69,6.05 1295.89,5.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="102" type="priority" x="1216.72" y="150.20" incLanes="-253_0 245_0 103_0 -254_0" intLanes=":102_0_0 :102_1_0 :102_12_0 :102_3_0 :102_4_0 :102_5_0 :102_6_0 :102_7_0 :102_13_0 :102_9_0 :102_10_0 :102_11_0" shape="1216.44,158.28 1222.40,155.95 1221.50,152.23 1221.47,150.36 1221.71,148.50 1222.23,146.64 1223.03,144.78 1217.31,141.90 1215.77,143.52 1214.75,143.75 1213.56,143.60 1212.20,143.06 1210.68,142.14 1207.04,147.41 1208.47,148.86 1208.61,149.54 1208.36,150.19 1207.73,150.80 1206.72,151.39 1209.45,157.17 1212.69,156.13 1213.97,156.14 1215.02,156.50 1215.84,157.22">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="106" type="priority" x="1050.59" y="228.68" incLanes="254_0 107_0 121_0" intLanes=":106_0_0 :106_1_0 :106_2_0 :106_3_0 :106_4_0 :106_6_0" shape="1061.76,226.94 1059.02,221.16 1057.13,221.68 1056.56,221.47 1056.26,220.95 1056.21,220.13 1056.41,218.99 1050.22,217.38 1049.51,220.37 1049.03,222.63 1048.58,224.49 1047.93,226.25 1046.87,228.23 1045.18,230.77 1050.40,234.48 1052.18,232.19 1053.73,230.70 1055.25,229.72 1056.95,228.96 1059.05,228.13">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="109" type="priority" x="1244.56" y="642.82" incLanes="-267_0 110_0 -257_0 -269_0" intLanes=":109_0_0 :109_1_0 :109_12_0 :109_3_0 :109_4_0 :109_5_0 :109_6_0 :109_7_0 :109_8_0 :109_9_0 :109_10_0 :109_11_0" shape="1252.14,640.04 1247.74,635.40 1245.74,636.47 1244.70,636.43 1243.63,636.00 1242.53,635.20 1241.40,634.01 1236.48,638.11 1237.27,640.01 1236.97,640.85 1236.23,641.62 1235.02,642.32 1233.36,642.94 1235.25,649.05 1237.21,648.81 1237.74,649.09 1237.98,649.65 1237.92,650.48 1237.57,651.58 1243.51,653.97 1244.80,650.70 1245.79,648.24 1246.74,646.27 1247.94,644.47 1249.65,642.50">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110000000000" foes="110011110000" cont="1"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100010000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011010000110" foes="011110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000000100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000000000010" foes="000111100110" cont="0"/>
        <request index="11" response="000000000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="119" type="priority" x="1243.69" y="334.12" incLanes="-270_0 120_0" intLanes=":119_0_0 :119_1_0" shape="1236.64,333.35 1238.89,339.34 1245.05,341.08 1245.77,337.48 1245.64,334.81 1244.67,333.06 1242.84,332.23 1240.17,332.33">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="18" type="priority" x="695.22" y="170.13" incLanes="29_0 -32_0 -38_0 19_0" intLanes=":18_0_0 :18_1_0 :18_2_0 :18_3_0 :18_4_0 :18_5_0 :18_6_0 :18_7_0 :18_8_0 :18_9_0 :18_12_0 :18_13_0" shape="699.89,179.32 704.42,174.80 702.99,172.80 702.87,171.98 703.14,171.26 703.81,170.65 704.87,170.16 702.76,164.11 699.74,164.70 698.59,164.51 697.68,164.01 697.01,163.19 696.58,162.05 690.36,163.54 691.07,166.77 691.42,169.21 691.46,171.25 691.20,173.30 690.68,175.75 689.94,178.99 696.18,180.40 696.98,178.54 697.55,178.18 698.22,178.19 699.00,178.57">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="1"/>
        <request index="11" response="000110000000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="196" type="priority" x="1101.36" y="387.49" incLanes="270_0 197_0" intLanes=":196_0_0 :196_1_0" shape="1103.87,389.97 1101.62,383.97 1098.51,389.57 1100.26,390.25 1101.14,390.39 1102.04,390.38 1102.95,390.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="199" type="priority" x="334.32" y="632.12" incLanes="-276_0 -292_0 200_0 -275_0" intLanes=":199_0_0 :199_1_0 :199_2_0 :199_3_0 :199_4_0 :199_12_0 :199_6_0 :199_7_0 :199_8_0 :199_9_0 :199_10_0 :199_13_0" shape="336.65,640.40 341.73,636.50 340.57,634.82 339.71,633.17 339.13,631.54 338.84,629.93 338.84,628.35 339.13,626.78 332.97,625.06 331.43,627.20 330.06,627.95 328.27,628.48 326.08,628.80 323.48,628.91 323.47,635.31 325.41,635.65 325.83,636.08 325.89,636.67 325.58,637.44 324.91,638.38 329.81,642.49 331.22,640.97 332.53,639.92 333.72,639.34 334.81,639.22 335.79,639.58">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="2" type="priority" x="759.12" y="451.31" incLanes="-54_0 -48_0 3_0" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_6_0" shape="756.52,460.88 762.91,460.47 763.17,458.44 763.63,457.90 764.30,457.67 765.18,457.76 766.28,458.16 768.98,452.35 755.07,445.94 752.41,451.76 754.48,453.51 755.26,454.87 755.85,456.55 756.28,458.55">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="201" type="priority" x="246.74" y="736.71" incLanes="275_0 202_0" intLanes=":201_0_0 :201_1_0" shape="251.61,735.88 246.70,731.77 241.86,735.96 243.50,737.54 245.13,738.48 246.76,738.78 248.38,738.45 250.00,737.49">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="207" type="dead_end" x="0.00" y="820.63" incLanes="208_0" intLanes="" shape="-0.00,820.63 2.47,822.67 -0.00,820.63"/>
    <junction id="21" type="priority" x="438.89" y="319.86" incLanes="22_0 -64_0 -70_0 -56_0" intLanes=":21_0_0 :21_1_0 :21_2_0 :21_3_0 :21_4_0 :21_12_0 :21_6_0 :21_7_0 :21_8_0 :21_9_0 :21_10_0 :21_13_0" shape="436.51,329.85 442.89,329.32 442.79,326.95 442.94,324.89 443.32,323.15 443.93,321.73 444.79,320.63 445.87,319.84 442.93,314.16 440.48,314.76 439.20,314.59 437.88,314.11 436.51,313.31 435.11,312.20 430.85,316.97 431.99,318.84 431.92,319.84 431.42,320.89 430.50,321.98 429.15,323.12 432.97,328.25 434.79,327.37 435.46,327.46 435.97,327.90 436.32,328.70">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="213" type="priority" x="59.78" y="502.75" incLanes="214_0 273_0" intLanes=":213_0_0 :213_1_0" shape="58.80,506.79 63.93,502.96 59.21,498.64 57.57,501.28 57.32,502.63 57.44,503.99 57.93,505.38">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="217" type="dead_end" x="832.60" y="741.59" incLanes="218_0" intLanes="" shape="832.60,741.59 829.66,742.85 832.60,741.59"/>
    <junction id="219" type="dead_end" x="1039.48" y="921.15" incLanes="220_0" intLanes="" shape="1039.48,921.15 1040.57,918.14 1039.48,921.15"/>
    <junction id="223" type="dead_end" x="887.67" y="1012.87" incLanes="224_0" intLanes="" shape="887.67,1012.87 890.87,1012.83 887.67,1012.87"/>
    <junction id="225" type="dead_end" x="661.22" y="1062.61" incLanes="226_0" intLanes="" shape="661.22,1062.61 664.35,1061.95 661.22,1062.61"/>
    <junction id="235" type="priority" x="473.46" y="813.01" incLanes="236_0 276_0" intLanes=":235_0_0 :235_1_0" shape="471.60,815.63 475.80,810.81 470.73,814.71 471.02,815.08 471.13,815.20 471.25,815.32 471.40,815.46">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="243" type="dead_end" x="857.80" y="1032.55" incLanes="244_0" intLanes="" shape="857.80,1032.55 858.85,1029.53 857.80,1032.55"/>
    <junction id="246" type="dead_end" x="1453.29" y="86.46" incLanes="247_0" intLanes="" shape="1453.29,86.46 1454.80,83.64 1453.29,86.46"/>
    <junction id="252" type="dead_end" x="1268.64" y="283.10" incLanes="253_0" intLanes="" shape="1268.64,283.10 1271.62,281.94 1268.64,283.10"/>
    <junction id="256" type="dead_end" x="1011.28" y="715.04" incLanes="257_0" intLanes="" shape="1011.28,715.04 1012.23,718.10 1011.28,715.04"/>
    <junction id="266" type="dead_end" x="1339.22" y="553.09" incLanes="267_0" intLanes="" shape="1339.22,553.09 1337.02,550.77 1339.22,553.09"/>
    <junction id="268" type="dead_end" x="1189.13" y="780.11" incLanes="269_0" intLanes="" shape="1189.13,780.11 1192.10,781.31 1189.13,780.11"/>
    <junction id="27" type="priority" x="567.71" y="625.63" incLanes="-73_0 -71_0 28_0" intLanes=":27_0_0 :27_6_0 :27_2_0 :27_3_0 :27_4_0 :27_5_0" shape="569.51,635.40 575.09,632.27 574.45,630.33 574.63,629.64 575.13,629.15 575.97,628.85 577.14,628.74 577.08,622.34 574.68,622.27 572.59,622.01 570.80,621.56 569.31,620.92 568.12,620.09 567.24,619.06 561.89,622.56">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="291" type="dead_end" x="363.36" y="527.98" incLanes="292_0" intLanes="" shape="363.36,527.98 360.28,527.12 363.36,527.98"/>
    <junction id="30" type="priority" x="929.42" y="88.58" incLanes="-75_0 32_0 31_0" intLanes=":30_0_0 :30_1_0 :30_2_0 :30_6_0 :30_4_0 :30_5_0" shape="935.56,90.92 934.65,84.59 930.90,85.18 928.16,85.74 925.93,86.35 923.73,87.09 921.08,88.06 917.51,89.34 919.61,95.38 921.53,95.06 922.03,95.31 922.23,95.83 922.13,96.63 921.73,97.71 927.55,100.37 928.90,97.64 930.24,95.38 931.58,93.57 932.91,92.23 934.24,91.35">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="37" type="dead_end" x="666.61" y="50.22" incLanes="38_0" intLanes="" shape="666.61,50.22 663.50,50.96 666.61,50.22"/>
    <junction id="4" type="priority" x="449.20" y="444.19" incLanes="-28_0 5_0 -22_0" intLanes=":4_0_0 :4_6_0 :4_2_0 :4_3_0 :4_4_0 :4_5_0" shape="451.20,453.11 456.56,449.61 455.78,447.65 455.89,446.87 456.35,446.22 457.14,445.72 458.27,445.34 456.80,439.11 454.14,439.29 453.18,438.95 452.46,438.33 451.98,437.43 451.75,436.24 445.37,436.77 445.72,440.48 446.15,443.23 446.78,445.46 447.74,447.57 449.17,449.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="47" type="priority" x="931.77" y="531.36" incLanes="-79_0 -81_0 48_0 -77_0" intLanes=":47_0_0 :47_1_0 :47_12_0 :47_3_0 :47_4_0 :47_5_0 :47_6_0 :47_7_0 :47_13_0 :47_9_0 :47_10_0 :47_11_0" shape="938.88,535.52 939.71,529.17 937.62,528.42 937.00,527.75 936.65,526.87 936.58,525.78 936.78,524.50 930.58,522.95 929.40,524.81 928.41,525.19 927.16,525.21 925.65,524.87 923.86,524.17 921.17,529.97 922.80,531.13 923.03,531.73 922.85,532.35 922.29,532.99 921.33,533.64 924.50,539.20 927.29,537.58 929.46,536.39 931.35,535.62 933.31,535.23 935.71,535.20">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110000110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="53" type="priority" x="770.10" y="623.74" incLanes="77_0 54_0 71_0" intLanes=":53_0_0 :53_6_0 :53_2_0 :53_3_0 :53_4_0 :53_5_0" shape="779.62,621.99 776.44,616.43 774.48,617.09 773.77,616.92 773.24,616.42 772.89,615.59 772.71,614.42 766.33,614.83 766.08,618.02 765.60,619.15 764.87,619.95 763.90,620.44 762.69,620.61 762.75,627.01 766.53,626.91 769.34,626.64 771.62,626.10 773.80,625.21 776.33,623.87">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="55" type="priority" x="262.79" y="450.82" incLanes="56_0 -83_0 -85_0" intLanes=":55_0_0 :55_6_0 :55_2_0 :55_3_0 :55_4_0 :55_5_0" shape="271.51,448.32 267.69,443.19 265.78,444.09 264.98,444.02 264.30,443.61 263.73,442.86 263.28,441.76 257.17,443.69 257.77,445.85 258.13,447.82 258.27,449.60 258.17,451.21 257.84,452.63 257.28,453.87 262.79,457.12 264.18,454.87 265.35,453.29 266.47,452.11 267.74,451.06">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="6" type="priority" x="830.34" y="305.18" incLanes="-31_0 -29_0 7_0" intLanes=":6_0_0 :6_6_0 :6_2_0 :6_3_0 :6_4_0 :6_5_0" shape="836.83,298.69 831.01,296.02 829.77,297.73 829.05,298.05 828.27,298.00 827.43,297.60 826.52,296.83 821.99,301.36 823.23,303.19 823.30,304.01 823.02,304.77 822.37,305.46 821.36,306.09 824.22,311.82 827.72,310.01 830.26,308.44 832.16,306.83 833.69,304.87 835.15,302.25">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="63" type="dead_end" x="566.31" y="253.77" incLanes="64_0" intLanes="" shape="566.31,253.77 564.84,250.93 566.31,253.77"/>
    <junction id="69" type="priority" x="272.17" y="170.96" incLanes="70_0 -93_0 -87_0" intLanes=":69_0_0 :69_1_0 :69_2_0 :69_6_0 :69_4_0 :69_5_0" shape="276.70,179.29 280.96,174.52 278.76,172.59 277.13,171.15 275.83,169.92 274.62,168.61 273.28,166.91 271.58,164.55 266.34,168.22 267.37,170.82 267.50,172.42 267.39,174.24 267.02,176.26 266.40,178.48 272.49,180.44 273.50,178.62 274.15,178.25 274.90,178.24 275.75,178.58">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="72" type="priority" x="671.02" y="810.28" incLanes="-95_0 73_0 -99_0" intLanes=":72_0_0 :72_1_0 :72_2_0 :72_3_0 :72_4_0 :72_6_0" shape="677.31,815.21 678.90,809.01 675.49,807.80 674.10,807.02 672.92,806.14 671.95,805.14 671.19,804.03 665.61,807.16 666.55,809.00 667.06,810.46 667.23,811.76 667.12,813.10 666.79,814.69 666.32,816.74 672.57,818.11 673.48,816.05 674.19,815.43 675.06,815.09 676.10,815.01">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="74" type="priority" x="1093.15" y="64.89" incLanes="-103_0 -101_0 75_0 -107_0" intLanes=":74_0_0 :74_1_0 :74_2_0 :74_3_0 :74_4_0 :74_5_0 :74_6_0 :74_12_0 :74_13_0 :74_9_0 :74_10_0 :74_11_0" shape="1099.94,73.47 1103.58,68.20 1102.17,66.80 1102.06,66.19 1102.34,65.63 1103.02,65.13 1104.09,64.69 1102.11,58.60 1098.32,59.84 1095.51,60.73 1093.17,61.38 1090.80,61.90 1087.90,62.40 1083.97,62.99 1084.88,69.32 1086.97,69.43 1087.60,69.86 1087.95,70.53 1088.03,71.45 1087.84,72.62 1094.03,74.23 1095.16,72.32 1096.04,71.99 1097.13,72.07 1098.43,72.56">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="000100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="1"/>
        <request index="8"  response="000000110000" foes="110000110011" cont="1"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100010" foes="000111100110" cont="0"/>
        <request index="11" response="000110011010" foes="000110011110" cont="0"/>
    </junction>
    <junction id="78" type="priority" x="1178.75" y="563.72" incLanes="-110_0 -120_0 79_0" intLanes=":78_0_0 :78_6_0 :78_2_0 :78_3_0 :78_4_0 :78_5_0" shape="1179.58,569.72 1184.50,565.63 1183.41,563.67 1183.15,562.54 1183.08,561.32 1183.21,560.01 1183.52,558.60 1177.36,556.86 1176.46,558.66 1175.80,559.24 1175.00,559.62 1174.07,559.78 1173.00,559.74 1172.16,566.08 1175.32,566.56 1176.42,566.91 1177.39,567.49 1178.40,568.39">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="80" type="priority" x="984.09" y="322.22" incLanes="-197_0 -121_0 81_0" intLanes=":80_0_0 :80_1_0 :80_2_0 :80_3_0 :80_4_0 :80_6_0" shape="989.68,328.99 992.79,323.40 990.81,321.79 990.35,320.91 990.25,319.96 990.49,318.96 991.09,317.90 985.87,314.19 983.83,317.11 982.39,319.35 981.38,321.30 980.61,323.35 979.88,325.91 979.00,329.37 985.21,330.93 986.14,328.99 986.81,328.50 987.63,328.34 988.58,328.50">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="82" type="priority" x="222.85" y="324.78" incLanes="83_0 87_0 -273_0" intLanes=":82_0_0 :82_1_0 :82_2_0 :82_3_0 :82_4_0 :82_6_0" shape="222.68,334.83 228.78,332.90 227.92,330.43 227.22,328.54 226.74,326.94 226.56,325.34 226.77,323.45 227.43,320.98 221.34,319.02 220.42,321.61 219.54,323.45 218.59,324.85 217.44,326.15 215.96,327.64 214.05,329.65 218.77,333.97 220.40,332.76 221.10,332.71 221.71,333.04 222.24,333.75">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="84" type="traffic_light" x="156.08" y="631.92" incLanes="-202_0 -200_0 85_0 -214_0 -208_0" intLanes=":84_0_0 :84_1_0 :84_20_0 :84_21_0 :84_4_0 :84_5_0 :84_6_0 :84_7_0 :84_8_0 :84_9_0 :84_10_0 :84_22_0 :84_12_0 :84_13_0 :84_14_0 :84_23_0 :84_16_0 :84_17_0 :84_24_0 :84_25_0" shape="160.86,642.34 165.70,638.15 164.69,636.47 164.74,635.89 165.16,635.47 165.94,635.22 167.09,635.13 167.09,628.73 164.31,628.35 163.54,627.87 163.18,627.20 163.24,626.33 163.71,625.28 158.19,622.03 156.58,623.96 155.78,624.32 154.97,624.26 154.17,623.81 153.38,622.94 148.25,626.77 149.96,630.02 150.23,631.57 150.10,633.06 149.58,634.50 148.65,635.88 153.59,639.96 155.53,638.85 156.68,639.01 157.95,639.65 159.35,640.76">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="11000000100000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="11001111100000000000" foes="11101111110011100000" cont="1"/>
        <request index="3"  response="11000110000000000000" foes="11000110001111100000" cont="1"/>
        <request index="4"  response="10000100000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="10001100010000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="11111100110000001110" foes="11111100111000001110" cont="0"/>
        <request index="7"  response="01100011110000001100" foes="01100011111000001100" cont="0"/>
        <request index="8"  response="00000010000000001000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000110000011111000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00001110000000000111" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00111110000011000110" foes="01111110000011000110" cont="1"/>
        <request index="12" response="00000000000000000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="01000000100000000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="11000000100000000000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="11000000100000000011" foes="11100000110001100111" cont="1"/>
        <request index="16" response="00000000000000000010" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000000000110" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110111100001110" foes="00001110111111001110" cont="1"/>
        <request index="19" response="00001100011000111110" foes="00001100011001111110" cont="1"/>
    </junction>
    <junction id="92" type="dead_end" x="210.04" y="82.42" incLanes="93_0" intLanes="" shape="210.04,82.42 207.42,84.26 210.04,82.42"/>
    <junction id="94" type="priority" x="885.63" y="865.66" incLanes="-224_0 -220_0 -218_0 95_0" intLanes=":94_0_0 :94_1_0 :94_2_0 :94_3_0 :94_4_0 :94_12_0 :94_6_0 :94_7_0 :94_8_0 :94_9_0 :94_10_0 :94_13_0" shape="882.55,874.33 888.95,874.24 889.34,872.17 889.85,871.58 890.57,871.29 891.51,871.29 892.66,871.60 894.83,865.58 892.65,864.59 890.65,863.28 888.83,861.64 887.19,859.67 885.73,857.37 884.44,854.74 878.56,857.26 879.00,859.19 878.77,859.77 878.23,860.08 877.40,860.14 876.26,859.94 874.66,866.13 877.05,866.92 879.00,867.94 880.53,869.19 881.63,870.67 882.31,872.38">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="98" type="priority" x="638.76" y="956.86" incLanes="-226_0 -244_0 99_0 -236_0" intLanes=":98_0_0 :98_1_0 :98_2_0 :98_3_0 :98_4_0 :98_12_0 :98_6_0 :98_7_0 :98_8_0 :98_9_0 :98_10_0 :98_13_0" shape="637.64,966.98 643.90,965.65 643.86,963.62 644.22,963.04 644.84,962.75 645.72,962.75 646.85,963.04 648.94,956.99 647.01,956.13 645.52,955.04 644.46,953.72 643.84,952.17 643.65,950.39 643.90,948.38 637.65,947.00 636.84,948.88 636.25,949.27 635.55,949.31 634.72,948.97 633.78,948.28 629.57,953.11 632.16,955.42 633.98,957.30 635.25,959.07 636.15,961.06 636.88,963.59">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>

    <junction id=":1_12_0" type="internal" x="648.60" y="396.98" incLanes=":1_5_0 -5_0" intLanes=":1_1_0 :1_2_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0"/>
    <junction id=":1_13_0" type="internal" x="640.69" y="398.04" incLanes=":1_11_0 -7_0" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_7_0 :1_8_0"/>
    <junction id=":100_6_0" type="internal" x="1287.35" y="1.12" incLanes=":100_3_0 -247_0" intLanes=":100_0_0 :100_1_0 :100_5_0"/>
    <junction id=":102_12_0" type="internal" x="1217.06" y="154.59" incLanes=":102_2_0 103_0" intLanes=":102_4_0 :102_5_0 :102_6_0 :102_7_0 :102_10_0 :102_11_0"/>
    <junction id=":102_13_0" type="internal" x="1213.72" y="147.47" incLanes=":102_8_0 -253_0" intLanes=":102_0_0 :102_1_0 :102_4_0 :102_5_0 :102_10_0 :102_11_0"/>
    <junction id=":106_6_0" type="internal" x="1048.62" y="229.40" incLanes=":106_5_0 107_0" intLanes=":106_1_0 :106_2_0 :106_3_0"/>
    <junction id=":109_12_0" type="internal" x="1248.77" y="640.41" incLanes=":109_2_0 -269_0" intLanes=":109_4_0 :109_5_0 :109_6_0 :109_7_0 :109_10_0 :109_11_0"/>
    <junction id=":18_12_0" type="internal" x="692.88" y="175.27" incLanes=":18_10_0 -38_0" intLanes=":18_1_0 :18_2_0 :18_5_0 :18_6_0 :18_7_0 :18_8_0"/>
    <junction id=":18_13_0" type="internal" x="692.82" y="175.74" incLanes=":18_11_0 -38_0" intLanes=":18_1_0 :18_2_0 :18_3_0 :18_4_0 :18_7_0 :18_8_0"/>
    <junction id=":199_12_0" type="internal" x="335.57" y="629.87" incLanes=":199_5_0 -275_0" intLanes=":199_1_0 :199_2_0 :199_7_0 :199_8_0 :199_9_0 :199_10_0"/>
    <junction id=":199_13_0" type="internal" x="329.50" y="636.19" incLanes=":199_11_0 -292_0" intLanes=":199_1_0 :199_2_0 :199_3_0 :199_4_0 :199_7_0 :199_8_0"/>
    <junction id=":2_6_0" type="internal" x="757.31" y="449.46" incLanes=":2_5_0 -48_0" intLanes=":2_1_0 :2_2_0 :2_3_0"/>
    <junction id=":21_12_0" type="internal" x="441.88" y="319.52" incLanes=":21_5_0 -56_0" intLanes=":21_1_0 :21_2_0 :21_7_0 :21_8_0 :21_9_0 :21_10_0"/>
    <junction id=":21_13_0" type="internal" x="434.61" y="321.89" incLanes=":21_11_0 -64_0" intLanes=":21_1_0 :21_2_0 :21_3_0 :21_4_0 :21_7_0 :21_8_0"/>
    <junction id=":27_6_0" type="internal" x="569.26" y="630.46" incLanes=":27_1_0 28_0" intLanes=":27_3_0 :27_4_0 :27_5_0"/>
    <junction id=":30_6_0" type="internal" x="923.94" y="89.52" incLanes=":30_3_0 -75_0" intLanes=":30_0_0 :30_1_0 :30_5_0"/>
    <junction id=":4_6_0" type="internal" x="450.63" y="447.52" incLanes=":4_1_0 -22_0" intLanes=":4_3_0 :4_4_0 :4_5_0"/>
    <junction id=":47_12_0" type="internal" x="934.74" y="532.45" incLanes=":47_2_0 48_0" intLanes=":47_4_0 :47_5_0 :47_6_0 :47_7_0 :47_10_0 :47_11_0"/>
    <junction id=":47_13_0" type="internal" x="926.87" y="527.93" incLanes=":47_8_0 -79_0" intLanes=":47_0_0 :47_1_0 :47_4_0 :47_5_0 :47_10_0 :47_11_0"/>
    <junction id=":53_6_0" type="internal" x="773.81" y="622.35" incLanes=":53_1_0 71_0" intLanes=":53_3_0 :53_4_0 :53_5_0"/>
    <junction id=":55_6_0" type="internal" x="266.85" y="449.06" incLanes=":55_1_0 -85_0" intLanes=":55_3_0 :55_4_0 :55_5_0"/>
    <junction id=":6_6_0" type="internal" x="831.95" y="302.43" incLanes=":6_1_0 7_0" intLanes=":6_3_0 :6_4_0 :6_5_0"/>
    <junction id=":69_6_0" type="internal" x="271.71" y="168.45" incLanes=":69_3_0 70_0" intLanes=":69_0_0 :69_1_0 :69_5_0"/>
    <junction id=":72_6_0" type="internal" x="669.19" y="813.62" incLanes=":72_5_0 73_0" intLanes=":72_1_0 :72_2_0 :72_3_0"/>
    <junction id=":74_12_0" type="internal" x="1087.86" y="64.63" incLanes=":74_7_0 -101_0" intLanes=":74_2_0 :74_3_0 :74_4_0 :74_5_0 :74_10_0 :74_11_0"/>
    <junction id=":74_13_0" type="internal" x="1088.28" y="64.55" incLanes=":74_8_0 -101_0" intLanes=":74_0_0 :74_1_0 :74_4_0 :74_5_0 :74_10_0 :74_11_0"/>
    <junction id=":78_6_0" type="internal" x="1179.19" y="566.05" incLanes=":78_1_0 79_0" intLanes=":78_3_0 :78_4_0 :78_5_0"/>
    <junction id=":80_6_0" type="internal" x="982.53" y="325.43" incLanes=":80_5_0 -121_0" intLanes=":80_1_0 :80_2_0 :80_3_0"/>
    <junction id=":82_6_0" type="internal" x="218.72" y="327.81" incLanes=":82_5_0 87_0" intLanes=":82_1_0 :82_2_0 :82_3_0"/>
    <junction id=":84_20_0" type="internal" x="158.76" y="636.15" incLanes=":84_2_0 -214_0" intLanes=":84_5_0 :84_6_0 :84_7_0 :84_10_0 :84_11_0 :84_12_0 :84_13_0 :84_14_0 :84_17_0 :84_18_0 :84_19_0"/>
    <junction id=":84_21_0" type="internal" x="158.82" y="636.34" incLanes=":84_3_0 -214_0" intLanes=":84_5_0 :84_6_0 :84_7_0 :84_8_0 :84_9_0 :84_13_0 :84_14_0 :84_18_0 :84_19_0"/>
    <junction id=":84_22_0" type="internal" x="159.09" y="628.50" incLanes=":84_11_0 -208_0" intLanes=":84_1_0 :84_2_0 :84_6_0 :84_7_0 :84_13_0 :84_14_0 :84_15_0 :84_16_0 :84_17_0"/>
    <junction id=":84_23_0" type="internal" x="154.30" y="627.74" incLanes=":84_15_0 -202_0" intLanes=":84_0_0 :84_1_0 :84_5_0 :84_6_0 :84_10_0 :84_11_0 :84_17_0 :84_18_0 :84_19_0"/>
    <junction id=":84_24_0" type="internal" x="153.00" y="634.02" incLanes=":84_18_0 85_0" intLanes=":84_1_0 :84_2_0 :84_3_0 :84_6_0 :84_7_0 :84_8_0 :84_9_0 :84_10_0 :84_13_0 :84_14_0 :84_15_0"/>
    <junction id=":84_25_0" type="internal" x="152.41" y="634.82" incLanes=":84_19_0 85_0" intLanes=":84_1_0 :84_2_0 :84_3_0 :84_4_0 :84_5_0 :84_9_0 :84_10_0 :84_14_0 :84_15_0"/>
    <junction id=":94_12_0" type="internal" x="889.11" y="867.61" incLanes=":94_5_0 95_0" intLanes=":94_1_0 :94_2_0 :94_7_0 :94_8_0 :94_9_0 :94_10_0"/>
    <junction id=":94_13_0" type="internal" x="880.90" y="864.19" incLanes=":94_11_0 -220_0" intLanes=":94_1_0 :94_2_0 :94_3_0 :94_4_0 :94_7_0 :94_8_0"/>
    <junction id=":98_12_0" type="internal" x="642.32" y="958.61" incLanes=":98_5_0 -236_0" intLanes=":98_1_0 :98_2_0 :98_7_0 :98_8_0 :98_9_0 :98_10_0"/>
    <junction id=":98_13_0" type="internal" x="635.18" y="952.22" incLanes=":98_11_0 -244_0" intLanes=":98_1_0 :98_2_0 :98_3_0 :98_4_0 :98_7_0 :98_8_0"/>

    <connection from="-101" to="103" fromLane="0" toLane="0" via=":74_3_0" dir="r" state="M"/>
    <connection from="-101" to="107" fromLane="0" toLane="0" via=":74_4_0" dir="R" state="M"/>
    <connection from="-101" to="-75" fromLane="0" toLane="0" via=":74_5_0" dir="s" state="M"/>
    <connection from="-103" to="107" fromLane="0" toLane="0" via=":74_0_0" dir="r" state="m"/>
    <connection from="-103" to="-75" fromLane="0" toLane="0" via=":74_1_0" dir="s" state="m"/>
    <connection from="-103" to="101" fromLane="0" toLane="0" via=":74_2_0" dir="l" state="m"/>
    <connection from="-107" to="-75" fromLane="0" toLane="0" via=":74_9_0" dir="r" state="m"/>
    <connection from="-107" to="101" fromLane="0" toLane="0" via=":74_10_0" dir="L" state="m"/>
    <connection from="-107" to="103" fromLane="0" toLane="0" via=":74_11_0" dir="l" state="m"/>
    <connection from="-110" to="-79" fromLane="0" toLane="0" via=":78_0_0" dir="s" state="M"/>
    <connection from="-110" to="120" fromLane="0" toLane="0" via=":78_1_0" dir="l" state="m"/>
    <connection from="-120" to="110" fromLane="0" toLane="0" via=":78_2_0" dir="r" state="m"/>
    <connection from="-120" to="-79" fromLane="0" toLane="0" via=":78_3_0" dir="l" state="m"/>
    <connection from="-121" to="197" fromLane="0" toLane="0" via=":80_2_0" dir="r" state="M"/>
    <connection from="-121" to="-81" fromLane="0" toLane="0" via=":80_3_0" dir="s" state="M"/>
    <connection from="-19" to="7" fromLane="0" toLane="0" via=":1_6_0" dir="r" state="m"/>
    <connection from="-19" to="3" fromLane="0" toLane="0" via=":1_7_0" dir="R" state="m"/>
    <connection from="-19" to="5" fromLane="0" toLane="0" via=":1_8_0" dir="l" state="m"/>
    <connection from="-197" to="-81" fromLane="0" toLane="0" via=":80_0_0" dir="r" state="m"/>
    <connection from="-197" to="121" fromLane="0" toLane="0" via=":80_1_0" dir="l" state="m"/>
    <connection from="-200" to="202" fromLane="0" toLane="0" via=":84_4_0" tl="84" linkIndex="4" dir="r" state="o"/>
    <connection from="-200" to="208" fromLane="0" toLane="0" via=":84_5_0" tl="84" linkIndex="5" dir="R" state="o"/>
    <connection from="-200" to="214" fromLane="0" toLane="0" via=":84_6_0" tl="84" linkIndex="6" dir="L" state="o"/>
    <connection from="-200" to="-85" fromLane="0" toLane="0" via=":84_7_0" tl="84" linkIndex="7" dir="l" state="o"/>
    <connection from="-202" to="208" fromLane="0" toLane="0" via=":84_0_0" tl="84" linkIndex="0" dir="r" state="O"/>
    <connection from="-202" to="214" fromLane="0" toLane="0" via=":84_1_0" tl="84" linkIndex="1" dir="s" state="O"/>
    <connection from="-202" to="-85" fromLane="0" toLane="0" via=":84_2_0" tl="84" linkIndex="2" dir="L" state="o"/>
    <connection from="-202" to="200" fromLane="0" toLane="0" via=":84_3_0" tl="84" linkIndex="3" dir="l" state="o"/>
    <connection from="-208" to="214" fromLane="0" toLane="0" via=":84_16_0" tl="84" linkIndex="16" dir="r" state="o"/>
    <connection from="-208" to="-85" fromLane="0" toLane="0" via=":84_17_0" tl="84" linkIndex="17" dir="s" state="o"/>
    <connection from="-208" to="200" fromLane="0" toLane="0" via=":84_18_0" tl="84" linkIndex="18" dir="L" state="o"/>
    <connection from="-208" to="202" fromLane="0" toLane="0" via=":84_19_0" tl="84" linkIndex="19" dir="l" state="o"/>
    <connection from="-214" to="-85" fromLane="0" toLane="0" via=":84_12_0" tl="84" linkIndex="12" dir="r" state="O"/>
    <connection from="-214" to="200" fromLane="0" toLane="0" via=":84_13_0" tl="84" linkIndex="13" dir="R" state="O"/>
    <connection from="-214" to="202" fromLane="0" toLane="0" via=":84_14_0" tl="84" linkIndex="14" dir="s" state="O"/>
    <connection from="-214" to="208" fromLane="0" toLane="0" via=":84_15_0" tl="84" linkIndex="15" dir="l" state="o"/>
    <connection from="-218" to="220" fromLane="0" toLane="0" via=":94_6_0" dir="r" state="m"/>
    <connection from="-218" to="224" fromLane="0" toLane="0" via=":94_7_0" dir="s" state="m"/>
    <connection from="-218" to="-95" fromLane="0" toLane="0" via=":94_8_0" dir="l" state="m"/>
    <connection from="-22" to="-5" fromLane="0" toLane="0" via=":4_4_0" dir="r" state="M"/>
    <connection from="-22" to="28" fromLane="0" toLane="0" via=":4_5_0" dir="s" state="M"/>
    <connection from="-220" to="224" fromLane="0" toLane="0" via=":94_3_0" dir="r" state="M"/>
    <connection from="-220" to="-95" fromLane="0" toLane="0" via=":94_4_0" dir="s" state="M"/>
    <connection from="-220" to="218" fromLane="0" toLane="0" via=":94_5_0" dir="l" state="m"/>
    <connection from="-224" to="-95" fromLane="0" toLane="0" via=":94_0_0" dir="r" state="m"/>
    <connection from="-224" to="218" fromLane="0" toLane="0" via=":94_1_0" dir="s" state="m"/>
    <connection from="-224" to="220" fromLane="0" toLane="0" via=":94_2_0" dir="l" state="m"/>
    <connection from="-226" to="236" fromLane="0" toLane="0" via=":98_0_0" dir="R" state="m"/>
    <connection from="-226" to="-99" fromLane="0" toLane="0" via=":98_1_0" dir="s" state="m"/>
    <connection from="-226" to="244" fromLane="0" toLane="0" via=":98_2_0" dir="l" state="m"/>
    <connection from="-236" to="-99" fromLane="0" toLane="0" via=":98_9_0" dir="r" state="M"/>
    <connection from="-236" to="244" fromLane="0" toLane="0" via=":98_10_0" dir="s" state="M"/>
    <connection from="-236" to="226" fromLane="0" toLane="0" via=":98_11_0" dir="L" state="m"/>
    <connection from="-244" to="226" fromLane="0" toLane="0" via=":98_3_0" dir="r" state="M"/>
    <connection from="-244" to="236" fromLane="0" toLane="0" via=":98_4_0" dir="s" state="M"/>
    <connection from="-244" to="-99" fromLane="0" toLane="0" via=":98_5_0" dir="l" state="m"/>
    <connection from="-245" to="-101" fromLane="0" toLane="0" via=":100_4_0" dir="r" state="m"/>
    <connection from="-245" to="247" fromLane="0" toLane="0" via=":100_5_0" dir="l" state="m"/>
    <connection from="-247" to="245" fromLane="0" toLane="0" via=":100_0_0" dir="r" state="M"/>
    <connection from="-247" to="-101" fromLane="0" toLane="0" via=":100_1_0" dir="R" state="M"/>
    <connection from="-253" to="254" fromLane="0" toLane="0" via=":102_0_0" dir="r" state="M"/>
    <connection from="-253" to="-103" fromLane="0" toLane="0" via=":102_1_0" dir="s" state="M"/>
    <connection from="-253" to="-245" fromLane="0" toLane="0" via=":102_2_0" dir="l" state="m"/>
    <connection from="-254" to="-103" fromLane="0" toLane="0" via=":102_9_0" dir="r" state="m"/>
    <connection from="-254" to="-245" fromLane="0" toLane="0" via=":102_10_0" dir="s" state="m"/>
    <connection from="-254" to="253" fromLane="0" toLane="0" via=":102_11_0" dir="l" state="m"/>
    <connection from="-257" to="-110" fromLane="0" toLane="0" via=":109_6_0" dir="r" state="m"/>
    <connection from="-257" to="267" fromLane="0" toLane="0" via=":109_7_0" dir="s" state="m"/>
    <connection from="-257" to="269" fromLane="0" toLane="0" via=":109_8_0" dir="l" state="m"/>
    <connection from="-267" to="269" fromLane="0" toLane="0" via=":109_0_0" dir="R" state="M"/>
    <connection from="-267" to="257" fromLane="0" toLane="0" via=":109_1_0" dir="s" state="m"/>
    <connection from="-267" to="-110" fromLane="0" toLane="0" via=":109_2_0" dir="l" state="m"/>
    <connection from="-269" to="257" fromLane="0" toLane="0" via=":109_9_0" dir="r" state="m"/>
    <connection from="-269" to="-110" fromLane="0" toLane="0" via=":109_10_0" dir="R" state="m"/>
    <connection from="-269" to="267" fromLane="0" toLane="0" via=":109_11_0" dir="s" state="M"/>
    <connection from="-270" to="-120" fromLane="0" toLane="0" via=":119_0_0" dir="l" state="M"/>
    <connection from="-273" to="-87" fromLane="0" toLane="0" via=":82_4_0" dir="s" state="M"/>
    <connection from="-273" to="-83" fromLane="0" toLane="0" via=":82_5_0" dir="l" state="m"/>
    <connection from="-275" to="-200" fromLane="0" toLane="0" via=":199_9_0" dir="r" state="M"/>
    <connection from="-275" to="292" fromLane="0" toLane="0" via=":199_10_0" dir="s" state="M"/>
    <connection from="-275" to="276" fromLane="0" toLane="0" via=":199_11_0" dir="l" state="m"/>
    <connection from="-276" to="275" fromLane="0" toLane="0" via=":199_0_0" dir="r" state="m"/>
    <connection from="-276" to="-200" fromLane="0" toLane="0" via=":199_1_0" dir="R" state="m"/>
    <connection from="-276" to="292" fromLane="0" toLane="0" via=":199_2_0" dir="l" state="m"/>
    <connection from="-28" to="22" fromLane="0" toLane="0" via=":4_0_0" dir="s" state="M"/>
    <connection from="-28" to="-5" fromLane="0" toLane="0" via=":4_1_0" dir="l" state="m"/>
    <connection from="-29" to="31" fromLane="0" toLane="0" via=":6_2_0" dir="r" state="m"/>
    <connection from="-29" to="-7" fromLane="0" toLane="0" via=":6_3_0" dir="l" state="m"/>
    <connection from="-292" to="276" fromLane="0" toLane="0" via=":199_3_0" dir="r" state="M"/>
    <connection from="-292" to="275" fromLane="0" toLane="0" via=":199_4_0" dir="s" state="M"/>
    <connection from="-292" to="-200" fromLane="0" toLane="0" via=":199_5_0" dir="l" state="m"/>
    <connection from="-3" to="5" fromLane="0" toLane="0" via=":1_0_0" dir="s" state="m"/>
    <connection from="-3" to="19" fromLane="0" toLane="0" via=":1_1_0" dir="L" state="m"/>
    <connection from="-3" to="7" fromLane="0" toLane="0" via=":1_2_0" dir="l" state="m"/>
    <connection from="-31" to="-7" fromLane="0" toLane="0" via=":6_0_0" dir="s" state="M"/>
    <connection from="-31" to="29" fromLane="0" toLane="0" via=":6_1_0" dir="l" state="m"/>
    <connection from="-32" to="-29" fromLane="0" toLane="0" via=":18_3_0" dir="r" state="m"/>
    <connection from="-32" to="-19" fromLane="0" toLane="0" via=":18_4_0" dir="R" state="m"/>
    <connection from="-32" to="38" fromLane="0" toLane="0" via=":18_5_0" dir="l" state="m"/>
    <connection from="-38" to="32" fromLane="0" toLane="0" via=":18_6_0" dir="r" state="M"/>
    <connection from="-38" to="-29" fromLane="0" toLane="0" via=":18_7_0" dir="R" state="M"/>
    <connection from="-38" to="-19" fromLane="0" toLane="0" via=":18_8_0" dir="s" state="M"/>
    <connection from="-48" to="54" fromLane="0" toLane="0" via=":2_2_0" dir="r" state="M"/>
    <connection from="-48" to="-3" fromLane="0" toLane="0" via=":2_3_0" dir="s" state="M"/>
    <connection from="-5" to="19" fromLane="0" toLane="0" via=":1_9_0" dir="r" state="M"/>
    <connection from="-5" to="7" fromLane="0" toLane="0" via=":1_10_0" dir="s" state="M"/>
    <connection from="-5" to="3" fromLane="0" toLane="0" via=":1_11_0" dir="L" state="m"/>
    <connection from="-54" to="-3" fromLane="0" toLane="0" via=":2_0_0" dir="r" state="m"/>
    <connection from="-54" to="48" fromLane="0" toLane="0" via=":2_1_0" dir="l" state="m"/>
    <connection from="-56" to="70" fromLane="0" toLane="0" via=":21_9_0" dir="r" state="M"/>
    <connection from="-56" to="64" fromLane="0" toLane="0" via=":21_10_0" dir="s" state="M"/>
    <connection from="-56" to="-22" fromLane="0" toLane="0" via=":21_11_0" dir="l" state="m"/>
    <connection from="-64" to="-22" fromLane="0" toLane="0" via=":21_3_0" dir="r" state="M"/>
    <connection from="-64" to="56" fromLane="0" toLane="0" via=":21_4_0" dir="s" state="M"/>
    <connection from="-64" to="70" fromLane="0" toLane="0" via=":21_5_0" dir="l" state="m"/>
    <connection from="-7" to="3" fromLane="0" toLane="0" via=":1_3_0" dir="r" state="M"/>
    <connection from="-7" to="5" fromLane="0" toLane="0" via=":1_4_0" dir="s" state="M"/>
    <connection from="-7" to="19" fromLane="0" toLane="0" via=":1_5_0" dir="l" state="m"/>
    <connection from="-70" to="64" fromLane="0" toLane="0" via=":21_6_0" dir="r" state="m"/>
    <connection from="-70" to="-22" fromLane="0" toLane="0" via=":21_7_0" dir="s" state="m"/>
    <connection from="-70" to="56" fromLane="0" toLane="0" via=":21_8_0" dir="l" state="m"/>
    <connection from="-71" to="73" fromLane="0" toLane="0" via=":27_2_0" dir="r" state="m"/>
    <connection from="-71" to="-28" fromLane="0" toLane="0" via=":27_3_0" dir="l" state="m"/>
    <connection from="-73" to="-28" fromLane="0" toLane="0" via=":27_0_0" dir="s" state="M"/>
    <connection from="-73" to="71" fromLane="0" toLane="0" via=":27_1_0" dir="l" state="m"/>
    <connection from="-75" to="-31" fromLane="0" toLane="0" via=":30_0_0" dir="r" state="M"/>
    <connection from="-75" to="-32" fromLane="0" toLane="0" via=":30_1_0" dir="s" state="M"/>
    <connection from="-77" to="-48" fromLane="0" toLane="0" via=":47_9_0" dir="r" state="m"/>
    <connection from="-77" to="81" fromLane="0" toLane="0" via=":47_10_0" dir="R" state="m"/>
    <connection from="-77" to="79" fromLane="0" toLane="0" via=":47_11_0" dir="s" state="m"/>
    <connection from="-79" to="77" fromLane="0" toLane="0" via=":47_0_0" dir="R" state="M"/>
    <connection from="-79" to="-48" fromLane="0" toLane="0" via=":47_1_0" dir="s" state="M"/>
    <connection from="-79" to="81" fromLane="0" toLane="0" via=":47_2_0" dir="l" state="m"/>
    <connection from="-81" to="79" fromLane="0" toLane="0" via=":47_3_0" dir="r" state="m"/>
    <connection from="-81" to="77" fromLane="0" toLane="0" via=":47_4_0" dir="L" state="m"/>
    <connection from="-81" to="-48" fromLane="0" toLane="0" via=":47_5_0" dir="l" state="m"/>
    <connection from="-83" to="-56" fromLane="0" toLane="0" via=":55_2_0" dir="r" state="m"/>
    <connection from="-83" to="85" fromLane="0" toLane="0" via=":55_3_0" dir="l" state="m"/>
    <connection from="-85" to="83" fromLane="0" toLane="0" via=":55_4_0" dir="r" state="M"/>
    <connection from="-85" to="-56" fromLane="0" toLane="0" via=":55_5_0" dir="s" state="M"/>
    <connection from="-87" to="93" fromLane="0" toLane="0" via=":69_4_0" dir="r" state="m"/>
    <connection from="-87" to="-70" fromLane="0" toLane="0" via=":69_5_0" dir="l" state="m"/>
    <connection from="-93" to="-70" fromLane="0" toLane="0" via=":69_2_0" dir="s" state="M"/>
    <connection from="-93" to="87" fromLane="0" toLane="0" via=":69_3_0" dir="l" state="m"/>
    <connection from="-95" to="99" fromLane="0" toLane="0" via=":72_0_0" dir="r" state="m"/>
    <connection from="-95" to="-73" fromLane="0" toLane="0" via=":72_1_0" dir="l" state="m"/>
    <connection from="-99" to="-73" fromLane="0" toLane="0" via=":72_4_0" dir="s" state="M"/>
    <connection from="-99" to="95" fromLane="0" toLane="0" via=":72_5_0" dir="l" state="m"/>
    <connection from="101" to="247" fromLane="0" toLane="0" via=":100_2_0" dir="L" state="M"/>
    <connection from="101" to="245" fromLane="0" toLane="0" via=":100_3_0" dir="l" state="m"/>
    <connection from="103" to="-245" fromLane="0" toLane="0" via=":102_6_0" dir="r" state="M"/>
    <connection from="103" to="253" fromLane="0" toLane="0" via=":102_7_0" dir="s" state="M"/>
    <connection from="103" to="254" fromLane="0" toLane="0" via=":102_8_0" dir="l" state="m"/>
    <connection from="107" to="-254" fromLane="0" toLane="0" via=":106_2_0" dir="r" state="M"/>
    <connection from="107" to="-121" fromLane="0" toLane="0" via=":106_3_0" dir="s" state="M"/>
    <connection from="110" to="267" fromLane="0" toLane="0" via=":109_3_0" dir="r" state="m"/>
    <connection from="110" to="269" fromLane="0" toLane="0" via=":109_4_0" dir="L" state="m"/>
    <connection from="110" to="257" fromLane="0" toLane="0" via=":109_5_0" dir="l" state="m"/>
    <connection from="120" to="270" fromLane="0" toLane="0" via=":119_1_0" dir="r" state="M"/>
    <connection from="121" to="-107" fromLane="0" toLane="0" via=":106_4_0" dir="s" state="M"/>
    <connection from="121" to="-254" fromLane="0" toLane="0" via=":106_5_0" dir="L" state="m"/>
    <connection from="19" to="38" fromLane="0" toLane="0" via=":18_9_0" dir="s" state="M"/>
    <connection from="19" to="32" fromLane="0" toLane="0" via=":18_10_0" dir="L" state="m"/>
    <connection from="19" to="-29" fromLane="0" toLane="0" via=":18_11_0" dir="l" state="m"/>
    <connection from="197" to="-270" fromLane="0" toLane="0" via=":196_1_0" dir="r" state="M"/>
    <connection from="200" to="292" fromLane="0" toLane="0" via=":199_6_0" dir="r" state="m"/>
    <connection from="200" to="276" fromLane="0" toLane="0" via=":199_7_0" dir="L" state="m"/>
    <connection from="200" to="275" fromLane="0" toLane="0" via=":199_8_0" dir="l" state="m"/>
    <connection from="202" to="-275" fromLane="0" toLane="0" via=":201_1_0" dir="r" state="M"/>
    <connection from="214" to="-273" fromLane="0" toLane="0" via=":213_0_0" dir="l" state="M"/>
    <connection from="22" to="56" fromLane="0" toLane="0" via=":21_0_0" dir="r" state="m"/>
    <connection from="22" to="70" fromLane="0" toLane="0" via=":21_1_0" dir="s" state="m"/>
    <connection from="22" to="64" fromLane="0" toLane="0" via=":21_2_0" dir="l" state="m"/>
    <connection from="236" to="-276" fromLane="0" toLane="0" via=":235_0_0" dir="s" state="M"/>
    <connection from="245" to="253" fromLane="0" toLane="0" via=":102_3_0" dir="r" state="m"/>
    <connection from="245" to="254" fromLane="0" toLane="0" via=":102_4_0" dir="s" state="m"/>
    <connection from="245" to="-103" fromLane="0" toLane="0" via=":102_5_0" dir="l" state="m"/>
    <connection from="254" to="-121" fromLane="0" toLane="0" via=":106_0_0" dir="s" state="m"/>
    <connection from="254" to="-107" fromLane="0" toLane="0" via=":106_1_0" dir="l" state="m"/>
    <connection from="270" to="-197" fromLane="0" toLane="0" via=":196_0_0" dir="l" state="M"/>
    <connection from="273" to="-214" fromLane="0" toLane="0" via=":213_1_0" dir="r" state="M"/>
    <connection from="275" to="-202" fromLane="0" toLane="0" via=":201_0_0" dir="l" state="M"/>
    <connection from="276" to="-236" fromLane="0" toLane="0" via=":235_1_0" dir="s" state="M"/>
    <connection from="28" to="71" fromLane="0" toLane="0" via=":27_4_0" dir="r" state="M"/>
    <connection from="28" to="73" fromLane="0" toLane="0" via=":27_5_0" dir="s" state="M"/>
    <connection from="29" to="-19" fromLane="0" toLane="0" via=":18_0_0" dir="r" state="m"/>
    <connection from="29" to="38" fromLane="0" toLane="0" via=":18_1_0" dir="s" state="m"/>
    <connection from="29" to="32" fromLane="0" toLane="0" via=":18_2_0" dir="l" state="m"/>
    <connection from="3" to="48" fromLane="0" toLane="0" via=":2_4_0" dir="s" state="M"/>
    <connection from="3" to="54" fromLane="0" toLane="0" via=":2_5_0" dir="l" state="m"/>
    <connection from="31" to="-32" fromLane="0" toLane="0" via=":30_4_0" dir="r" state="m"/>
    <connection from="31" to="75" fromLane="0" toLane="0" via=":30_5_0" dir="l" state="m"/>
    <connection from="32" to="75" fromLane="0" toLane="0" via=":30_2_0" dir="s" state="M"/>
    <connection from="32" to="-31" fromLane="0" toLane="0" via=":30_3_0" dir="l" state="m"/>
    <connection from="48" to="81" fromLane="0" toLane="0" via=":47_6_0" dir="r" state="M"/>
    <connection from="48" to="79" fromLane="0" toLane="0" via=":47_7_0" dir="s" state="M"/>
    <connection from="48" to="77" fromLane="0" toLane="0" via=":47_8_0" dir="l" state="m"/>
    <connection from="5" to="28" fromLane="0" toLane="0" via=":4_2_0" dir="r" state="m"/>
    <connection from="5" to="22" fromLane="0" toLane="0" via=":4_3_0" dir="l" state="m"/>
    <connection from="54" to="-77" fromLane="0" toLane="0" via=":53_2_0" dir="r" state="m"/>
    <connection from="54" to="-71" fromLane="0" toLane="0" via=":53_3_0" dir="l" state="m"/>
    <connection from="56" to="85" fromLane="0" toLane="0" via=":55_0_0" dir="s" state="M"/>
    <connection from="56" to="83" fromLane="0" toLane="0" via=":55_1_0" dir="l" state="m"/>
    <connection from="7" to="29" fromLane="0" toLane="0" via=":6_4_0" dir="r" state="M"/>
    <connection from="7" to="31" fromLane="0" toLane="0" via=":6_5_0" dir="s" state="M"/>
    <connection from="70" to="87" fromLane="0" toLane="0" via=":69_0_0" dir="r" state="M"/>
    <connection from="70" to="93" fromLane="0" toLane="0" via=":69_1_0" dir="s" state="M"/>
    <connection from="71" to="-54" fromLane="0" toLane="0" via=":53_4_0" dir="r" state="M"/>
    <connection from="71" to="-77" fromLane="0" toLane="0" via=":53_5_0" dir="s" state="M"/>
    <connection from="73" to="95" fromLane="0" toLane="0" via=":72_2_0" dir="r" state="M"/>
    <connection from="73" to="99" fromLane="0" toLane="0" via=":72_3_0" dir="s" state="M"/>
    <connection from="75" to="101" fromLane="0" toLane="0" via=":74_6_0" dir="s" state="M"/>
    <connection from="75" to="103" fromLane="0" toLane="0" via=":74_7_0" dir="L" state="m"/>
    <connection from="75" to="107" fromLane="0" toLane="0" via=":74_8_0" dir="l" state="m"/>
    <connection from="77" to="-71" fromLane="0" toLane="0" via=":53_0_0" dir="s" state="M"/>
    <connection from="77" to="-54" fromLane="0" toLane="0" via=":53_1_0" dir="l" state="m"/>
    <connection from="79" to="120" fromLane="0" toLane="0" via=":78_4_0" dir="r" state="M"/>
    <connection from="79" to="110" fromLane="0" toLane="0" via=":78_5_0" dir="s" state="M"/>
    <connection from="81" to="121" fromLane="0" toLane="0" via=":80_4_0" dir="s" state="M"/>
    <connection from="81" to="197" fromLane="0" toLane="0" via=":80_5_0" dir="l" state="m"/>
    <connection from="83" to="273" fromLane="0" toLane="0" via=":82_0_0" dir="r" state="m"/>
    <connection from="83" to="-87" fromLane="0" toLane="0" via=":82_1_0" dir="s" state="m"/>
    <connection from="85" to="200" fromLane="0" toLane="0" via=":84_8_0" tl="84" linkIndex="8" dir="r" state="o"/>
    <connection from="85" to="202" fromLane="0" toLane="0" via=":84_9_0" tl="84" linkIndex="9" dir="R" state="o"/>
    <connection from="85" to="208" fromLane="0" toLane="0" via=":84_10_0" tl="84" linkIndex="10" dir="s" state="o"/>
    <connection from="85" to="214" fromLane="0" toLane="0" via=":84_11_0" tl="84" linkIndex="11" dir="l" state="o"/>
    <connection from="87" to="-83" fromLane="0" toLane="0" via=":82_2_0" dir="R" state="M"/>
    <connection from="87" to="273" fromLane="0" toLane="0" via=":82_3_0" dir="s" state="M"/>
    <connection from="95" to="218" fromLane="0" toLane="0" via=":94_9_0" dir="r" state="M"/>
    <connection from="95" to="220" fromLane="0" toLane="0" via=":94_10_0" dir="s" state="M"/>
    <connection from="95" to="224" fromLane="0" toLane="0" via=":94_11_0" dir="l" state="m"/>
    <connection from="99" to="244" fromLane="0" toLane="0" via=":98_6_0" dir="r" state="m"/>
    <connection from="99" to="226" fromLane="0" toLane="0" via=":98_7_0" dir="s" state="m"/>
    <connection from="99" to="236" fromLane="0" toLane="0" via=":98_8_0" dir="l" state="m"/>

    <connection from=":1_0" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_1" to="19" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1_2" to="7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_3" to="3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_4" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="19" fromLane="0" toLane="0" via=":1_12_0" dir="l" state="m"/>
    <connection from=":1_12" to="19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_6" to="7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_7" to="3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1_8" to="5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_9" to="19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_10" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_11" to="3" fromLane="0" toLane="0" via=":1_13_0" dir="L" state="m"/>
    <connection from=":1_13" to="3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":100_0" to="245" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":100_1" to="-101" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":100_2" to="247" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":100_3" to="245" fromLane="0" toLane="0" via=":100_6_0" dir="l" state="m"/>
    <connection from=":100_6" to="245" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":100_4" to="-101" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":100_5" to="247" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_0" to="254" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_1" to="-103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_2" to="-245" fromLane="0" toLane="0" via=":102_12_0" dir="l" state="m"/>
    <connection from=":102_12" to="-245" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_3" to="253" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_4" to="254" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_5" to="-103" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_6" to="-245" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_7" to="253" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_8" to="254" fromLane="0" toLane="0" via=":102_13_0" dir="l" state="m"/>
    <connection from=":102_13" to="254" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_9" to="-103" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_10" to="-245" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_11" to="253" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":106_0" to="-121" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_1" to="-107" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":106_2" to="-254" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":106_3" to="-121" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_4" to="-107" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_5" to="-254" fromLane="0" toLane="0" via=":106_6_0" dir="L" state="m"/>
    <connection from=":106_6" to="-254" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":109_0" to="269" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":109_1" to="257" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":109_2" to="-110" fromLane="0" toLane="0" via=":109_12_0" dir="l" state="m"/>
    <connection from=":109_12" to="-110" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":109_3" to="267" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":109_4" to="269" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":109_5" to="257" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":109_6" to="-110" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":109_7" to="267" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":109_8" to="269" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":109_9" to="257" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":109_10" to="-110" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":109_11" to="267" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_0" to="-120" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_1" to="270" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_0" to="-19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_1" to="38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_2" to="32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_3" to="-29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_4" to="-19" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":18_5" to="38" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_6" to="32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_7" to="-29" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":18_8" to="-19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_9" to="38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_10" to="32" fromLane="0" toLane="0" via=":18_12_0" dir="L" state="m"/>
    <connection from=":18_12" to="32" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":18_11" to="-29" fromLane="0" toLane="0" via=":18_13_0" dir="l" state="m"/>
    <connection from=":18_13" to="-29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":196_0" to="-197" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":196_1" to="-270" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":199_0" to="275" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":199_1" to="-200" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":199_2" to="292" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":199_3" to="276" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":199_4" to="275" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_5" to="-200" fromLane="0" toLane="0" via=":199_12_0" dir="l" state="m"/>
    <connection from=":199_12" to="-200" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":199_6" to="292" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":199_7" to="276" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":199_8" to="275" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":199_9" to="-200" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":199_10" to="292" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_11" to="276" fromLane="0" toLane="0" via=":199_13_0" dir="l" state="m"/>
    <connection from=":199_13" to="276" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="48" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_2" to="54" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_3" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_4" to="48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="54" fromLane="0" toLane="0" via=":2_6_0" dir="l" state="m"/>
    <connection from=":2_6" to="54" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":201_0" to="-202" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":201_1" to="-275" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_0" to="56" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_1" to="70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_2" to="64" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21_3" to="-22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_4" to="56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_5" to="70" fromLane="0" toLane="0" via=":21_12_0" dir="l" state="m"/>
    <connection from=":21_12" to="70" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21_6" to="64" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_7" to="-22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_8" to="56" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21_9" to="70" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_10" to="64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_11" to="-22" fromLane="0" toLane="0" via=":21_13_0" dir="l" state="m"/>
    <connection from=":21_13" to="-22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":213_0" to="-273" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":213_1" to="-214" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":235_0" to="-276" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":235_1" to="-236" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_0" to="-28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_1" to="71" fromLane="0" toLane="0" via=":27_6_0" dir="l" state="m"/>
    <connection from=":27_6" to="71" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_2" to="73" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":27_3" to="-28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_4" to="71" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":27_5" to="73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_0" to="-31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":30_1" to="-32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_2" to="75" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_3" to="-31" fromLane="0" toLane="0" via=":30_6_0" dir="l" state="m"/>
    <connection from=":30_6" to="-31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":30_4" to="-32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":30_5" to="75" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_0" to="22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_1" to="-5" fromLane="0" toLane="0" via=":4_6_0" dir="l" state="m"/>
    <connection from=":4_6" to="-5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_2" to="28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_3" to="22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_4" to="-5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_5" to="28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_0" to="77" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":47_1" to="-48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_2" to="81" fromLane="0" toLane="0" via=":47_12_0" dir="l" state="m"/>
    <connection from=":47_12" to="81" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":47_3" to="79" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":47_4" to="77" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":47_5" to="-48" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":47_6" to="81" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":47_7" to="79" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_8" to="77" fromLane="0" toLane="0" via=":47_13_0" dir="l" state="m"/>
    <connection from=":47_13" to="77" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":47_9" to="-48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":47_10" to="81" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":47_11" to="79" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_0" to="-71" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_1" to="-54" fromLane="0" toLane="0" via=":53_6_0" dir="l" state="m"/>
    <connection from=":53_6" to="-54" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":53_2" to="-77" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":53_3" to="-71" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":53_4" to="-54" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":53_5" to="-77" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_0" to="85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_1" to="83" fromLane="0" toLane="0" via=":55_6_0" dir="l" state="m"/>
    <connection from=":55_6" to="83" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":55_2" to="-56" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":55_3" to="85" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":55_4" to="83" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":55_5" to="-56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_0" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_1" to="29" fromLane="0" toLane="0" via=":6_6_0" dir="l" state="m"/>
    <connection from=":6_6" to="29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_2" to="31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_3" to="-7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_4" to="29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_5" to="31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":69_0" to="87" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":69_1" to="93" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":69_2" to="-70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":69_3" to="87" fromLane="0" toLane="0" via=":69_6_0" dir="l" state="m"/>
    <connection from=":69_6" to="87" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":69_4" to="93" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":69_5" to="-70" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":72_0" to="99" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":72_1" to="-73" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":72_2" to="95" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":72_3" to="99" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_4" to="-73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":72_5" to="95" fromLane="0" toLane="0" via=":72_6_0" dir="l" state="m"/>
    <connection from=":72_6" to="95" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":74_0" to="107" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":74_1" to="-75" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":74_2" to="101" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":74_3" to="103" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":74_4" to="107" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":74_5" to="-75" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":74_6" to="101" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":74_7" to="103" fromLane="0" toLane="0" via=":74_12_0" dir="L" state="m"/>
    <connection from=":74_12" to="103" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":74_8" to="107" fromLane="0" toLane="0" via=":74_13_0" dir="l" state="m"/>
    <connection from=":74_13" to="107" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":74_9" to="-75" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":74_10" to="101" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":74_11" to="103" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":78_0" to="-79" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":78_1" to="120" fromLane="0" toLane="0" via=":78_6_0" dir="l" state="m"/>
    <connection from=":78_6" to="120" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":78_2" to="110" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":78_3" to="-79" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":78_4" to="120" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":78_5" to="110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":80_0" to="-81" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":80_1" to="121" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":80_2" to="197" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":80_3" to="-81" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":80_4" to="121" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":80_5" to="197" fromLane="0" toLane="0" via=":80_6_0" dir="l" state="m"/>
    <connection from=":80_6" to="197" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":82_0" to="273" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":82_1" to="-87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_2" to="-83" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":82_3" to="273" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_4" to="-87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_5" to="-83" fromLane="0" toLane="0" via=":82_6_0" dir="l" state="m"/>
    <connection from=":82_6" to="-83" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":84_0" to="208" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":84_1" to="214" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_2" to="-85" fromLane="0" toLane="0" via=":84_20_0" dir="L" state="m"/>
    <connection from=":84_20" to="-85" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":84_3" to="200" fromLane="0" toLane="0" via=":84_21_0" dir="l" state="m"/>
    <connection from=":84_21" to="200" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":84_4" to="202" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":84_5" to="208" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":84_6" to="214" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":84_7" to="-85" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":84_8" to="200" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":84_9" to="202" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":84_10" to="208" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_11" to="214" fromLane="0" toLane="0" via=":84_22_0" dir="l" state="m"/>
    <connection from=":84_22" to="214" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":84_12" to="-85" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":84_13" to="200" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":84_14" to="202" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_15" to="208" fromLane="0" toLane="0" via=":84_23_0" dir="l" state="m"/>
    <connection from=":84_23" to="208" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":84_16" to="214" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":84_17" to="-85" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_18" to="200" fromLane="0" toLane="0" via=":84_24_0" dir="L" state="m"/>
    <connection from=":84_24" to="200" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":84_19" to="202" fromLane="0" toLane="0" via=":84_25_0" dir="l" state="m"/>
    <connection from=":84_25" to="202" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":94_0" to="-95" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":94_1" to="218" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_2" to="220" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":94_3" to="224" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":94_4" to="-95" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_5" to="218" fromLane="0" toLane="0" via=":94_12_0" dir="l" state="m"/>
    <connection from=":94_12" to="218" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":94_6" to="220" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":94_7" to="224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_8" to="-95" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":94_9" to="218" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":94_10" to="220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":94_11" to="224" fromLane="0" toLane="0" via=":94_13_0" dir="l" state="m"/>
    <connection from=":94_13" to="224" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":98_0" to="236" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":98_1" to="-99" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":98_2" to="244" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":98_3" to="226" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":98_4" to="236" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":98_5" to="-99" fromLane="0" toLane="0" via=":98_12_0" dir="l" state="m"/>
    <connection from=":98_12" to="-99" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":98_6" to="244" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":98_7" to="226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":98_8" to="236" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":98_9" to="-99" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":98_10" to="244" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":98_11" to="226" fromLane="0" toLane="0" via=":98_13_0" dir="L" state="m"/>
    <connection from=":98_13" to="226" fromLane="0" toLane="0" dir="L" state="M"/>

</net>
