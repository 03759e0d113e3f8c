<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T07:53:50.462255+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="6"/>
        <spider.circle-number value="2"/>
        <spider.space-radius value="90"/>
    </spider_network>

    <output>
        <output-file value="suites/nets/unseen_spider.net.xml"/>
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

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="180.00,155.88" convBoundary="0.00,0.00,360.00,311.77" origBoundary="-180.00,-155.88,180.00,155.88" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.67" length="9.24" shape="183.39,164.94 181.69,162.75 180.00,162.01 178.31,162.75 176.61,164.94"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="10.68" length="15.68" shape="183.39,164.94 180.96,161.68 178.00,159.35 174.50,157.95 170.46,157.48"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="13.89" length="19.09" shape="183.39,164.94 173.84,148.42"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="11.74" length="5.23" shape="183.39,164.94 181.42,160.41 181.38,160.12"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="7.40" length="4.93" shape="183.39,164.94 181.50,160.38"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" speed="11.74" length="13.80" shape="181.38,160.12 180.77,155.88 181.42,151.35 183.39,146.82"/>
    </edge>
    <edge id=":A1_31" function="internal">
        <lane id=":A1_31_0" index="0" speed="7.40" length="11.87" shape="181.50,160.38 181.46,160.28 181.85,156.95 184.54,154.95 189.54,154.28"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="5.67" length="9.24" shape="189.54,157.48 186.79,157.85 185.31,158.95 185.10,160.78 186.16,163.34"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="10.68" length="15.68" shape="189.54,157.48 185.50,157.95 182.00,159.35 179.04,161.68 176.61,164.94"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="19.09" shape="189.54,157.48 170.46,157.48"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="11.73" length="5.23" shape="189.54,157.48 184.64,156.91 184.36,156.80"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="7.40" length="4.93" shape="189.54,157.48 184.65,156.83"/>
    </edge>
    <edge id=":A1_32" function="internal">
        <lane id=":A1_32_0" index="0" speed="11.73" length="13.80" shape="184.36,156.80 180.38,155.21 176.79,152.38 173.84,148.42"/>
    </edge>
    <edge id=":A1_33" function="internal">
        <lane id=":A1_33_0" index="0" speed="7.40" length="11.87" shape="184.65,156.83 184.54,156.81 181.85,154.81 181.46,151.48 183.39,146.82"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="5.67" length="9.24" shape="186.16,148.42 185.10,150.98 185.31,152.81 186.79,153.91 189.54,154.28"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="10.69" length="15.68" shape="186.16,148.42 184.54,152.15 184.00,155.88 184.54,159.61 186.16,163.34"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="13.89" length="19.09" shape="186.16,148.42 176.61,164.94"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="11.73" length="5.23" shape="186.16,148.42 183.21,152.38 182.98,152.56"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="7.40" length="4.93" shape="186.16,148.42 183.15,152.33"/>
    </edge>
    <edge id=":A1_34" function="internal">
        <lane id=":A1_34_0" index="0" speed="11.73" length="13.80" shape="182.98,152.56 179.62,155.21 175.36,156.91 170.46,157.48"/>
    </edge>
    <edge id=":A1_35" function="internal">
        <lane id=":A1_35_0" index="0" speed="7.40" length="11.87" shape="183.15,152.33 183.08,152.41 180.00,153.75 176.92,152.41 173.84,148.42"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="5.67" length="9.24" shape="176.61,146.82 178.31,149.01 180.00,149.75 181.69,149.01 183.39,146.82"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="10.69" length="15.68" shape="176.61,146.82 179.04,150.08 182.00,152.41 185.50,153.81 189.54,154.28"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="13.89" length="19.09" shape="176.61,146.82 186.16,163.34"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="11.74" length="5.23" shape="176.61,146.82 178.58,151.35 178.62,151.64"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="7.40" length="4.94" shape="176.61,146.82 178.50,151.38"/>
    </edge>
    <edge id=":A1_36" function="internal">
        <lane id=":A1_36_0" index="0" speed="11.74" length="13.80" shape="178.62,151.64 179.23,155.88 178.58,160.41 176.61,164.94"/>
    </edge>
    <edge id=":A1_37" function="internal">
        <lane id=":A1_37_0" index="0" speed="7.40" length="11.87" shape="178.50,151.38 178.54,151.48 178.15,154.81 175.46,156.81 170.46,157.48"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="5.67" length="9.24" shape="170.46,154.28 173.21,153.91 174.69,152.81 174.90,150.98 173.84,148.42"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="10.69" length="15.68" shape="170.46,154.28 174.50,153.81 178.00,152.41 180.96,150.08 183.39,146.82"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="13.89" length="19.09" shape="170.46,154.28 189.54,154.28"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="11.73" length="5.23" shape="170.46,154.28 175.36,154.85 175.64,154.96"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="7.40" length="4.93" shape="170.46,154.28 175.35,154.93"/>
    </edge>
    <edge id=":A1_38" function="internal">
        <lane id=":A1_38_0" index="0" speed="11.73" length="13.80" shape="175.64,154.96 179.62,156.55 183.21,159.38 186.16,163.34"/>
    </edge>
    <edge id=":A1_39" function="internal">
        <lane id=":A1_39_0" index="0" speed="7.40" length="11.87" shape="175.35,154.93 175.46,154.95 178.15,156.95 178.54,160.28 176.61,164.94"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="5.67" length="9.24" shape="173.84,163.34 174.90,160.78 174.69,158.95 173.21,157.85 170.46,157.48"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" speed="10.69" length="15.68" shape="173.84,163.34 175.46,159.61 176.00,155.88 175.46,152.15 173.84,148.42"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="13.89" length="19.09" shape="173.84,163.34 183.39,146.82"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" speed="11.73" length="5.23" shape="173.84,163.34 176.79,159.38 177.02,159.20"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" speed="7.40" length="4.94" shape="173.84,163.34 176.85,159.43"/>
    </edge>
    <edge id=":A1_40" function="internal">
        <lane id=":A1_40_0" index="0" speed="11.73" length="13.80" shape="177.02,159.20 180.38,156.55 184.64,154.85 189.54,154.28"/>
    </edge>
    <edge id=":A1_41" function="internal">
        <lane id=":A1_41_0" index="0" speed="7.40" length="11.87" shape="176.85,159.43 176.92,159.35 180.00,158.01 183.08,159.35 186.16,163.34"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="9.55" length="12.39" shape="275.85,157.48 273.42,157.95 271.08,159.35 268.81,161.68 266.61,164.94"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="15.39" shape="275.85,157.48 260.46,157.48"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="10.70" length="3.55" shape="275.85,157.48 272.56,156.91 272.38,156.81"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="10.70" length="12.19" shape="272.38,156.81 269.46,155.21 266.56,152.38 263.84,148.42"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.55" length="12.39" shape="266.61,146.82 268.81,150.08 271.08,152.41 273.42,153.81 275.85,154.28"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="11.73" length="19.04" shape="266.61,146.82 268.58,151.35 269.23,155.88 268.58,160.41 266.61,164.94"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="7.40" length="16.80" shape="266.61,146.82 268.54,151.48 268.15,154.81 265.46,156.81 260.46,157.48"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="5.67" length="9.24" shape="260.46,154.28 263.21,153.91 264.69,152.81 264.90,150.98 263.84,148.42"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="15.39" shape="260.46,154.28 275.85,154.28"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="7.40" length="4.93" shape="260.46,154.28 265.35,154.93"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="7.40" length="11.87" shape="265.35,154.93 265.46,154.95 268.15,156.95 268.54,160.28 266.61,164.94"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="5.67" length="9.24" shape="263.84,163.34 264.90,160.78 264.69,158.95 263.21,157.85 260.46,157.48"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="10.69" length="15.68" shape="263.84,163.34 265.46,159.61 266.00,155.88 265.46,152.15 263.84,148.42"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="10.70" length="15.73" shape="263.84,163.34 266.56,159.38 269.46,156.55 272.56,154.85 275.85,154.28"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="9.55" length="12.39" shape="226.54,239.69 224.92,237.83 222.54,236.50 219.38,235.70 215.46,235.43"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="15.39" shape="226.54,239.69 218.84,226.37"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="10.70" length="3.55" shape="226.54,239.69 225.38,236.56 225.38,236.35"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="10.70" length="12.19" shape="225.38,236.35 225.31,233.03 226.31,229.10 228.39,224.77"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.55" length="12.39" shape="231.16,226.37 229.43,229.90 228.54,233.03 228.50,235.76 229.31,238.09"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="11.73" length="19.04" shape="231.16,226.37 228.21,230.33 224.62,233.16 220.36,234.86 215.46,235.43"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="7.40" length="16.80" shape="231.16,226.37 228.08,230.36 225.00,231.70 221.92,230.36 218.84,226.37"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="5.67" length="9.24" shape="221.61,224.77 223.31,226.96 225.00,227.70 226.69,226.96 228.39,224.77"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="15.39" shape="221.61,224.77 229.31,238.09"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="7.40" length="4.94" shape="221.61,224.77 223.50,229.33"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="7.40" length="11.87" shape="223.50,229.33 223.54,229.43 223.15,232.76 220.46,234.76 215.46,235.43"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="5.67" length="9.24" shape="215.46,232.23 218.21,231.86 219.69,230.76 219.90,228.93 218.84,226.37"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="10.68" length="15.68" shape="215.46,232.23 219.50,231.76 223.00,230.36 225.96,228.03 228.39,224.77"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="10.70" length="15.73" shape="215.46,232.23 220.25,232.60 224.15,233.70 227.17,235.53 229.31,238.09"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="9.55" length="12.39" shape="144.54,235.43 140.62,235.70 137.46,236.50 135.08,237.83 133.46,239.69"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="11.73" length="19.04" shape="144.54,235.43 139.64,234.86 135.38,233.16 131.79,230.33 128.84,226.37"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="7.40" length="16.80" shape="144.54,235.43 139.54,234.76 136.85,232.76 136.46,229.43 138.39,224.77"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.67" length="9.24" shape="141.16,226.37 140.10,228.93 140.31,230.76 141.79,231.86 144.54,232.23"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.89" length="15.39" shape="141.16,226.37 133.46,239.69"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="7.40" length="4.94" shape="141.16,226.37 138.15,230.28"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="7.40" length="11.87" shape="138.15,230.28 138.08,230.36 135.00,231.70 131.92,230.36 128.84,226.37"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="5.67" length="9.24" shape="131.61,224.77 133.31,226.96 135.00,227.70 136.69,226.96 138.39,224.77"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="10.68" length="15.68" shape="131.61,224.77 134.04,228.03 137.00,230.36 140.50,231.76 144.54,232.23"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="10.70" length="15.73" shape="131.61,224.77 133.69,229.10 134.69,233.03 134.62,236.56 133.46,239.69"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="9.55" length="12.39" shape="130.69,238.09 131.50,235.76 131.46,233.03 130.57,229.90 128.84,226.37"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.89" length="15.39" shape="130.69,238.09 138.39,224.77"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="10.70" length="3.54" shape="130.69,238.09 132.83,235.53 133.00,235.42"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="10.70" length="12.19" shape="133.00,235.42 135.85,233.70 139.75,232.60 144.54,232.23"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="9.55" length="12.39" shape="93.39,164.94 91.19,161.68 88.92,159.35 86.58,157.95 84.15,157.48"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="11.73" length="19.04" shape="93.39,164.94 91.42,160.41 90.77,155.88 91.42,151.35 93.39,146.82"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="7.40" length="16.80" shape="93.39,164.94 91.46,160.28 91.85,156.95 94.54,154.95 99.54,154.28"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="5.67" length="9.24" shape="99.54,157.48 96.79,157.85 95.31,158.95 95.10,160.78 96.16,163.34"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="13.89" length="15.39" shape="99.54,157.48 84.15,157.48"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="7.40" length="4.93" shape="99.54,157.48 94.65,156.83"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="7.40" length="11.87" shape="94.65,156.83 94.54,156.81 91.85,154.81 91.46,151.48 93.39,146.82"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="5.67" length="9.24" shape="96.16,148.42 95.10,150.98 95.31,152.81 96.79,153.91 99.54,154.28"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="10.69" length="15.68" shape="96.16,148.42 94.54,152.15 94.00,155.88 94.54,159.61 96.16,163.34"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="10.70" length="15.73" shape="96.16,148.42 93.44,152.38 90.54,155.21 87.44,156.91 84.15,157.48"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="9.55" length="12.39" shape="84.15,154.28 86.58,153.81 88.92,152.41 91.19,150.08 93.39,146.82"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.89" length="15.39" shape="84.15,154.28 99.54,154.28"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="10.70" length="3.55" shape="84.15,154.28 87.44,154.85 87.62,154.95"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="10.70" length="12.19" shape="87.62,154.95 90.54,156.55 93.44,159.38 96.16,163.34"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.67" length="9.24" shape="138.39,87.00 136.69,84.81 135.00,84.07 133.31,84.80 131.61,87.00"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.89" length="15.39" shape="138.39,87.00 130.69,73.68"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="7.40" length="4.93" shape="138.39,87.00 136.50,82.44"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="7.40" length="11.87" shape="136.50,82.44 136.46,82.34 136.85,79.01 139.54,77.01 144.54,76.34"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="5.67" length="9.24" shape="144.54,79.54 141.79,79.91 140.31,81.01 140.10,82.84 141.16,85.40"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="10.69" length="15.68" shape="144.54,79.54 140.50,80.01 137.00,81.41 134.04,83.74 131.61,87.00"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="10.70" length="15.73" shape="144.54,79.54 139.75,79.17 135.85,78.07 132.83,76.24 130.69,73.68"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="9.55" length="12.39" shape="133.46,72.08 135.08,73.94 137.46,75.27 140.62,76.07 144.54,76.34"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="13.89" length="15.39" shape="133.46,72.08 141.16,85.40"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="10.70" length="3.55" shape="133.46,72.08 134.62,75.21 134.62,75.42"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="10.70" length="12.19" shape="134.62,75.42 134.69,78.74 133.69,82.67 131.61,87.00"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="9.55" length="12.39" shape="128.84,85.40 130.57,81.87 131.46,78.74 131.50,76.01 130.69,73.68"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="11.73" length="19.04" shape="128.84,85.40 131.79,81.44 135.38,78.61 139.64,76.91 144.54,76.34"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="7.40" length="16.80" shape="128.84,85.40 131.92,81.40 135.00,80.07 138.08,81.41 141.16,85.40"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="5.67" length="9.24" shape="228.39,87.00 226.69,84.80 225.00,84.07 223.31,84.81 221.61,87.00"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="10.69" length="15.68" shape="228.39,87.00 225.96,83.74 223.00,81.41 219.50,80.01 215.46,79.54"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" speed="10.70" length="15.73" shape="228.39,87.00 226.31,82.67 225.31,78.74 225.38,75.21 226.54,72.08"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="9.55" length="12.39" shape="229.31,73.68 228.50,76.01 228.54,78.74 229.43,81.87 231.16,85.40"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="13.89" length="15.39" shape="229.31,73.68 221.61,87.00"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="10.70" length="3.55" shape="229.31,73.68 227.17,76.24 227.00,76.35"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" speed="10.70" length="12.19" shape="227.00,76.35 224.15,78.07 220.25,79.17 215.46,79.54"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" speed="9.55" length="12.39" shape="215.46,76.34 219.38,76.07 222.54,75.27 224.92,73.94 226.54,72.08"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" speed="11.73" length="19.04" shape="215.46,76.34 220.36,76.91 224.62,78.61 228.21,81.44 231.16,85.40"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="7.40" length="16.80" shape="215.46,76.34 220.46,77.01 223.15,79.01 223.54,82.34 221.61,87.00"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="5.67" length="9.24" shape="218.84,85.40 219.90,82.84 219.69,81.01 218.21,79.91 215.46,79.54"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" speed="13.89" length="15.39" shape="218.84,85.40 226.54,72.08"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="7.40" length="4.93" shape="218.84,85.40 221.85,81.49"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" speed="7.40" length="11.87" shape="221.85,81.49 221.92,81.41 225.00,80.07 228.08,81.40 231.16,85.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="11.73" length="19.04" shape="356.61,146.82 358.58,151.35 359.23,155.88 358.58,160.41 356.61,164.94"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="7.40" length="7.21" shape="356.61,146.82 358.54,151.48 358.29,153.64"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="7.40" length="9.59" shape="358.29,153.64 358.15,154.81 355.46,156.81 350.46,157.48"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="5.67" length="9.24" shape="350.46,154.28 353.21,153.91 354.69,152.81 354.90,150.98 353.84,148.42"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="7.40" length="16.80" shape="350.46,154.28 355.46,154.95 358.15,156.95 358.54,160.28 356.61,164.94"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="5.67" length="9.24" shape="353.84,163.34 354.90,160.78 354.69,158.95 353.21,157.85 350.46,157.48"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="10.69" length="15.68" shape="353.84,163.34 355.46,159.61 356.00,155.88 355.46,152.15 353.84,148.42"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="11.73" length="19.04" shape="276.16,304.31 273.21,308.27 269.62,311.10 265.36,312.80 260.46,313.37"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="7.40" length="7.22" shape="276.16,304.31 273.08,308.30 271.09,309.17"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="7.40" length="9.59" shape="271.09,309.17 270.00,309.64 266.92,308.30 263.84,304.31"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="5.67" length="9.24" shape="266.61,302.71 268.31,304.90 270.00,305.64 271.69,304.90 273.39,302.71"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="7.40" length="16.80" shape="266.61,302.71 268.54,307.37 268.15,310.70 265.46,312.70 260.46,313.37"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="5.67" length="9.24" shape="260.46,310.17 263.21,309.80 264.69,308.70 264.90,306.87 263.84,304.31"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="10.68" length="15.68" shape="260.46,310.17 264.50,309.70 268.00,308.30 270.96,305.97 273.39,302.71"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="11.73" length="19.04" shape="99.54,313.37 94.64,312.80 90.38,311.10 86.79,308.27 83.84,304.31"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="7.40" length="7.22" shape="99.54,313.37 94.54,312.70 92.80,311.41"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="7.40" length="9.59" shape="92.80,311.41 91.85,310.70 91.46,307.37 93.39,302.71"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="5.67" length="9.24" shape="96.16,304.31 95.10,306.87 95.31,308.70 96.79,309.80 99.54,310.17"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="7.40" length="16.80" shape="96.16,304.31 93.08,308.30 90.00,309.64 86.92,308.30 83.84,304.31"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="5.67" length="9.24" shape="86.61,302.71 88.31,304.90 90.00,305.64 91.69,304.90 93.39,302.71"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="10.68" length="15.68" shape="86.61,302.71 89.04,305.97 92.00,308.30 95.50,309.70 99.54,310.17"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="11.73" length="19.04" shape="3.39,164.94 1.42,160.41 0.77,155.88 1.42,151.35 3.39,146.82"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="7.40" length="7.21" shape="3.39,164.94 1.46,160.28 1.71,158.12"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="7.40" length="9.59" shape="1.71,158.12 1.85,156.95 4.54,154.95 9.54,154.28"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="5.67" length="9.24" shape="9.54,157.48 6.79,157.85 5.31,158.95 5.10,160.78 6.16,163.34"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="7.40" length="16.80" shape="9.54,157.48 4.54,156.81 1.85,154.81 1.46,151.48 3.39,146.82"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="5.67" length="9.24" shape="6.16,148.42 5.10,150.98 5.31,152.81 6.79,153.91 9.54,154.28"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="10.69" length="15.68" shape="6.16,148.42 4.54,152.15 4.00,155.88 4.54,159.61 6.16,163.34"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.67" length="9.24" shape="93.39,9.06 91.69,6.87 90.00,6.13 88.31,6.86 86.61,9.06"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="7.40" length="16.80" shape="93.39,9.06 91.46,4.40 91.85,1.07 94.54,-0.93 99.54,-1.60"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="5.67" length="9.24" shape="99.54,1.60 96.79,1.97 95.31,3.07 95.10,4.90 96.16,7.46"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="10.69" length="15.68" shape="99.54,1.60 95.50,2.07 92.00,3.47 89.04,5.80 86.61,9.06"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="11.73" length="19.04" shape="83.84,7.46 86.79,3.50 90.38,0.67 94.64,-1.03 99.54,-1.60"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="7.40" length="7.21" shape="83.84,7.46 86.92,3.46 88.91,2.60"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="7.40" length="9.59" shape="88.91,2.60 90.00,2.13 93.08,3.47 96.16,7.46"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="5.67" length="9.24" shape="273.39,9.06 271.69,6.86 270.00,6.13 268.31,6.87 266.61,9.06"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="10.69" length="15.68" shape="273.39,9.06 270.96,5.80 268.00,3.47 264.50,2.07 260.46,1.60"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" speed="11.73" length="19.04" shape="260.46,-1.60 265.36,-1.03 269.62,0.67 273.21,3.50 276.16,7.46"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="7.40" length="7.21" shape="260.46,-1.60 265.46,-0.93 267.20,0.36"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" speed="7.40" length="9.59" shape="267.20,0.36 268.15,1.07 268.54,4.40 266.61,9.06"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="5.67" length="9.24" shape="263.84,7.46 264.90,4.90 264.69,3.07 263.21,1.97 260.46,1.60"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="7.40" length="16.80" shape="263.84,7.46 266.92,3.47 270.00,2.13 273.08,3.46 276.16,7.46"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="70.91" shape="189.54,154.28 260.46,154.28"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="13.89" length="70.92" shape="186.16,163.34 221.61,224.77"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="13.89" length="70.92" shape="176.61,164.94 141.16,226.37"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="13.89" length="70.91" shape="170.46,157.48 99.54,157.48"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="13.89" length="70.91" shape="173.84,148.42 138.39,87.00"/>
    </edge>
    <edge id="A1B6" from="A1" to="B6" priority="-1">
        <lane id="A1B6_0" index="0" speed="13.89" length="70.91" shape="183.39,146.82 218.84,85.40"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="70.91" shape="260.46,157.48 189.54,157.48"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="70.92" shape="266.61,164.94 231.16,226.37"/>
    </edge>
    <edge id="B1B6" from="B1" to="B6" priority="-1">
        <lane id="B1B6_0" index="0" speed="13.89" length="70.91" shape="263.84,148.42 228.39,87.00"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="74.61" shape="275.85,154.28 350.46,154.28"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="13.89" length="70.92" shape="218.84,226.37 183.39,164.94"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="70.92" shape="228.39,224.77 263.84,163.34"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="70.92" shape="215.46,235.43 144.54,235.43"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="74.61" shape="229.31,238.09 266.61,302.71"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="13.89" length="70.92" shape="138.39,224.77 173.84,163.34"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="70.92" shape="144.54,232.23 215.46,232.23"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="70.92" shape="128.84,226.37 93.39,164.94"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="74.61" shape="133.46,239.69 96.16,304.31"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="13.89" length="70.91" shape="99.54,154.28 170.46,154.28"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="70.92" shape="96.16,163.34 131.61,224.77"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="70.91" shape="93.39,146.82 128.84,85.40"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="74.61" shape="84.15,157.48 9.54,157.48"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="13.89" length="70.91" shape="141.16,85.40 176.61,146.82"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="70.91" shape="131.61,87.00 96.16,148.42"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="70.91" shape="144.54,76.34 215.46,76.34"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="74.61" shape="130.69,73.68 93.39,9.06"/>
    </edge>
    <edge id="B6A1" from="B6" to="A1" priority="-1">
        <lane id="B6A1_0" index="0" speed="13.89" length="70.91" shape="221.61,87.00 186.16,148.42"/>
    </edge>
    <edge id="B6B1" from="B6" to="B1" priority="-1">
        <lane id="B6B1_0" index="0" speed="13.89" length="70.91" shape="231.16,85.40 266.61,146.82"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="70.91" shape="215.46,79.54 144.54,79.54"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="74.61" shape="226.54,72.08 263.84,7.46"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="74.61" shape="350.46,157.48 275.85,157.48"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="160.92" shape="356.61,164.94 276.16,304.31"/>
    </edge>
    <edge id="C1C6" from="C1" to="C6" priority="-1">
        <lane id="C1C6_0" index="0" speed="13.89" length="160.91" shape="353.84,148.42 273.39,9.06"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="74.61" shape="263.84,304.31 226.54,239.69"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="160.92" shape="273.39,302.71 353.84,163.34"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="160.91" shape="260.46,313.37 99.54,313.37"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="74.61" shape="93.39,302.71 130.69,238.09"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="160.91" shape="99.54,310.17 260.46,310.17"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="160.92" shape="83.84,304.31 3.39,164.94"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="74.61" shape="9.54,154.28 84.15,154.28"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="160.92" shape="6.16,163.34 86.61,302.71"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="160.91" shape="3.39,146.82 83.84,7.46"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="74.61" shape="96.16,7.46 133.46,72.08"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="160.91" shape="86.61,9.06 6.16,148.42"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="160.91" shape="99.54,-1.60 260.46,-1.60"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="74.61" shape="266.61,9.06 229.31,73.68"/>
    </edge>
    <edge id="C6C1" from="C6" to="C1" priority="-1">
        <lane id="C6C1_0" index="0" speed="13.89" length="160.91" shape="276.16,7.46 356.61,146.82"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="160.91" shape="260.46,1.60 99.54,1.60"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="27" state="rrrrrGGGggrrrrrrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="rrrrryyyyyrrrrrrrrrryyyyyrrrrr"/>
        <phase duration="27" state="rrrrrrrrrrGGGggrrrrrrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrrrrrrryyyyyrrrrrrrrrryyyyy"/>
        <phase duration="27" state="GGGggrrrrrrrrrrGGGggrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrrrrryyyyyrrrrrrrrrr"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="180.00" y="155.88" incLanes="B2A1_0 B1A1_0 B6A1_0 B5A1_0 B4A1_0 B3A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_30_0 :A1_31_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_32_0 :A1_33_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_34_0 :A1_35_0 :A1_15_0 :A1_16_0 :A1_17_0 :A1_36_0 :A1_37_0 :A1_20_0 :A1_21_0 :A1_22_0 :A1_38_0 :A1_39_0 :A1_25_0 :A1_26_0 :A1_27_0 :A1_40_0 :A1_41_0" shape="182.00,165.74 187.54,162.54 186.88,160.62 187.04,159.95 187.54,159.46 188.38,159.18 189.54,159.08 189.54,152.68 187.54,152.30 187.04,151.81 186.88,151.14 187.04,150.27 187.54,149.22 182.00,146.02 180.67,147.56 180.00,147.75 179.33,147.56 178.67,146.98 178.00,146.02 172.46,149.22 173.12,151.14 172.96,151.81 172.46,152.30 171.62,152.58 170.46,152.68 170.46,159.08 172.46,159.46 172.96,159.95 173.12,160.62 172.96,161.49 172.46,162.54 178.00,165.74 179.33,164.21 180.00,164.01 180.67,164.21 181.33,164.78">
        <request index="0"  response="000001000000000001000001000000" foes="000001000001000001000001000000" cont="0"/>
        <request index="1"  response="111111000000000011000011000000" foes="111111000011000011000011000000" cont="0"/>
        <request index="2"  response="111000111100000110000111000000" foes="111100111111000111000111000000" cont="0"/>
        <request index="3"  response="111000111001111111001111000000" foes="111000111001111111001111000000" cont="1"/>
        <request index="4"  response="110000110000110000111111000000" foes="110000110000110000111111000000" cont="1"/>
        <request index="5"  response="100000000000000000000000000000" foes="100000100000100000100000000000" cont="0"/>
        <request index="6"  response="100000000001000000000000011000" foes="100001100001100001100000011111" cont="0"/>
        <request index="7"  response="010000000011000010000000011000" foes="011111100011100011100000011110" cont="0"/>
        <request index="8"  response="010000111111000110000000011000" foes="011100111111100111100000011100" cont="1"/>
        <request index="9"  response="010000011000000110000000011000" foes="011000011000011111100000011000" cont="1"/>
        <request index="10" response="000000010000000000000000010000" foes="010000010000010000000000010000" cont="0"/>
        <request index="11" response="000000110000100000001111110000" foes="110000110000110000001111110000" cont="0"/>
        <request index="12" response="000001110001000000001111001100" foes="110001110001110000001111001111" cont="0"/>
        <request index="13" response="001111110011100000001110001110" foes="011111110011110000001110001110" cont="1"/>
        <request index="14" response="001100001111100000001100001100" foes="001100001111110000001100001100" cont="1"/>
        <request index="15" response="001000001000000000001000000000" foes="001000001000000000001000001000" cont="0"/>
        <request index="16" response="011000011000000111111000000000" foes="011000011000000111111000011000" cont="0"/>
        <request index="17" response="110000111000000111000111100000" foes="111000111000000111100111111000" cont="0"/>
        <request index="18" response="111001111000000111000111000111" foes="111001111000000111000111001111" cont="1"/>
        <request index="19" response="000111111000000110000110000110" foes="000111111000000110000110000110" cont="1"/>
        <request index="20" response="000000000000000100000000000000" foes="000100000000000100000100000100" cont="0"/>
        <request index="21" response="000000000011000100000000001000" foes="001100000011111100001100001100" cont="0"/>
        <request index="22" response="010000000011000010000000011000" foes="011100000011110011111100011100" cont="0"/>
        <request index="23" response="110000000011000010000011111000" foes="111100000011100011100111111100" cont="1"/>
        <request index="24" response="110000000011000010000011000000" foes="111100000011000011000011000011" cont="1"/>
        <request index="25" response="000000000010000000000010000000" foes="000000000010000010000010000010" cont="0"/>
        <request index="26" response="000001111110000000000110000100" foes="000001111110000110000110000110" cont="0"/>
        <request index="27" response="000001111001100000001110001000" foes="000001111001111110001110001110" cont="0"/>
        <request index="28" response="000001110001110011111110011100" foes="000001110001110011111110011110" cont="1"/>
        <request index="29" response="000001100001100001100001111100" foes="000001100001100001100001111110" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="270.00" y="155.88" incLanes="C1B1_0 B6B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_12_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_13_0 :B1_9_0 :B1_10_0 :B1_11_0" shape="275.85,159.08 275.85,152.68 273.20,151.94 271.89,151.01 270.58,149.72 269.29,148.05 268.00,146.02 262.46,149.22 263.12,151.14 262.96,151.81 262.46,152.30 261.62,152.58 260.46,152.68 260.46,159.08 262.46,159.46 262.96,159.95 263.12,160.62 262.96,161.49 262.46,162.54 268.00,165.74 269.29,163.71 270.58,162.04 271.89,160.75 273.20,159.82 274.52,159.27">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="225.00" y="233.83" incLanes="C2B2_0 B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_12_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_13_0 :B2_9_0 :B2_10_0 :B2_11_0" shape="225.15,240.49 230.70,237.29 230.01,234.63 230.16,233.03 230.63,231.25 231.42,229.30 232.54,227.17 227.00,223.97 225.67,225.50 225.00,225.70 224.33,225.50 223.67,224.93 223.00,223.97 217.46,227.17 218.12,229.09 217.96,229.76 217.46,230.25 216.62,230.53 215.46,230.63 215.46,237.03 217.86,237.13 219.95,237.41 221.73,237.90 223.19,238.57 224.33,239.44">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="135.00" y="233.83" incLanes="B2B3_0 A1B3_0 B4B3_0 C3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_12_0 :B3_6_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_13_0" shape="144.54,237.03 144.54,230.63 142.54,230.25 142.04,229.76 141.88,229.09 142.04,228.22 142.54,227.17 137.00,223.97 135.67,225.50 135.00,225.70 134.33,225.50 133.67,224.93 133.00,223.97 127.46,227.17 128.58,229.30 129.37,231.25 129.84,233.03 129.99,234.63 129.81,236.05 129.30,237.29 134.85,240.49 136.81,238.57 138.27,237.90 140.05,237.41 142.14,237.13">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B4" type="priority" x="90.00" y="155.88" incLanes="B3B4_0 A1B4_0 B5B4_0 C4B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_12_0 :B4_6_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_10_0 :B4_13_0" shape="92.00,165.74 97.54,162.54 96.88,160.62 97.04,159.95 97.54,159.46 98.38,159.18 99.54,159.08 99.54,152.68 97.54,152.30 97.04,151.81 96.88,151.14 97.04,150.27 97.54,149.22 92.00,146.02 90.71,148.05 89.42,149.72 88.11,151.01 86.80,151.94 85.48,152.49 84.15,152.68 84.15,159.08 86.80,159.82 88.11,160.75 89.42,162.04 90.71,163.71">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B5" type="priority" x="135.00" y="77.94" incLanes="A1B5_0 B6B5_0 C5B5_0 B4B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_12_0 :B5_3_0 :B5_4_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_13_0 :B5_9_0 :B5_10_0 :B5_11_0" shape="137.00,87.80 142.54,84.60 141.88,82.68 142.04,82.01 142.54,81.52 143.38,81.24 144.54,81.14 144.54,74.74 142.14,74.64 140.05,74.36 138.27,73.87 136.81,73.20 135.67,72.33 134.85,71.28 129.30,74.48 129.99,77.14 129.84,78.74 129.37,80.52 128.58,82.47 127.46,84.60 133.00,87.80 134.33,86.26 135.00,86.07 135.67,86.26 136.33,86.84">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B6" type="priority" x="225.00" y="77.94" incLanes="B1B6_0 C6B6_0 B5B6_0 A1B6_0" intLanes=":B6_0_0 :B6_1_0 :B6_2_0 :B6_3_0 :B6_4_0 :B6_12_0 :B6_6_0 :B6_7_0 :B6_8_0 :B6_9_0 :B6_10_0 :B6_13_0" shape="227.00,87.80 232.54,84.60 231.42,82.47 230.63,80.52 230.16,78.74 230.01,77.14 230.19,75.72 230.70,74.48 225.15,71.28 223.19,73.20 221.73,73.87 219.95,74.36 217.86,74.64 215.46,74.74 215.46,81.14 217.46,81.52 217.96,82.01 218.12,82.68 217.96,83.55 217.46,84.60 223.00,87.80 224.33,86.26 225.00,86.07 225.67,86.26 226.33,86.84">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="360.00" y="155.88" incLanes="C6C1_0 B1C1_0 C2C1_0" intLanes=":C1_0_0 :C1_6_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_5_0" shape="358.00,146.02 352.46,149.22 353.12,151.14 352.96,151.81 352.46,152.30 351.62,152.58 350.46,152.68 350.46,159.08 352.46,159.46 352.96,159.95 353.12,160.62 352.96,161.49 352.46,162.54 358.00,165.74 359.58,162.46 360.53,159.17 360.85,155.88 360.53,152.59 359.58,149.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="270.00" y="311.77" incLanes="C1C2_0 B2C2_0 C3C2_0" intLanes=":C2_0_0 :C2_6_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_5_0" shape="277.54,305.11 272.00,301.91 270.67,303.45 270.00,303.64 269.33,303.45 268.67,302.87 268.00,301.91 262.46,305.11 263.12,307.03 262.96,307.70 262.46,308.19 261.62,308.47 260.46,308.57 260.46,314.97 264.10,314.70 267.42,313.87 270.42,312.50 273.11,310.59 275.49,308.12">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="90.00" y="311.77" incLanes="C2C3_0 B3C3_0 C4C3_0" intLanes=":C3_0_0 :C3_6_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0" shape="99.54,314.97 99.54,308.57 97.54,308.19 97.04,307.70 96.88,307.03 97.04,306.16 97.54,305.11 92.00,301.91 90.67,303.45 90.00,303.64 89.33,303.45 88.67,302.87 88.00,301.91 82.46,305.11 84.51,308.12 86.89,310.59 89.58,312.50 92.58,313.87 95.90,314.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="0.00" y="155.88" incLanes="C3C4_0 B4C4_0 C5C4_0" intLanes=":C4_0_0 :C4_6_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0" shape="2.00,165.74 7.54,162.54 6.88,160.62 7.04,159.95 7.54,159.46 8.38,159.18 9.54,159.08 9.54,152.68 7.54,152.30 7.04,151.81 6.88,151.14 7.04,150.27 7.54,149.22 2.00,146.02 0.42,149.30 -0.53,152.59 -0.85,155.88 -0.53,159.17 0.42,162.46">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C5" type="priority" x="90.00" y="0.00" incLanes="B5C5_0 C6C5_0 C4C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_2_0 :C5_3_0 :C5_4_0 :C5_6_0" shape="92.00,9.86 97.54,6.66 96.88,4.74 97.04,4.07 97.54,3.58 98.38,3.30 99.54,3.20 99.54,-3.20 95.90,-2.93 92.58,-2.10 89.58,-0.73 86.89,1.18 84.51,3.65 82.46,6.66 88.00,9.86 89.33,8.32 90.00,8.13 90.67,8.32 91.33,8.90">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="C6" type="priority" x="270.00" y="0.00" incLanes="C1C6_0 C5C6_0 B6C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_2_0 :C6_6_0 :C6_4_0 :C6_5_0" shape="272.00,9.86 277.54,6.66 275.49,3.65 273.11,1.18 270.42,-0.73 267.42,-2.10 264.10,-2.93 260.46,-3.20 260.46,3.20 262.46,3.58 262.96,4.07 263.12,4.74 262.96,5.61 262.46,6.66 268.00,9.86 269.33,8.32 270.00,8.13 270.67,8.32 271.33,8.90">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>

    <junction id=":A1_30_0" type="internal" x="181.38" y="160.12" incLanes=":A1_3_0 B5A1_0" intLanes=":A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_27_0 :A1_28_0 :A1_29_0"/>
    <junction id=":A1_31_0" type="internal" x="181.50" y="160.38" incLanes=":A1_4_0 B5A1_0" intLanes=":A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_16_0 :A1_17_0 :A1_22_0 :A1_23_0 :A1_28_0 :A1_29_0"/>
    <junction id=":A1_32_0" type="internal" x="184.36" y="156.80" incLanes=":A1_8_0 :A1_23_0 B4A1_0" intLanes=":A1_38_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_26_0 :A1_27_0 :A1_28_0"/>
    <junction id=":A1_33_0" type="internal" x="184.65" y="156.83" incLanes=":A1_9_0 B4A1_0" intLanes=":A1_3_0 :A1_4_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_21_0 :A1_22_0 :A1_27_0 :A1_28_0"/>
    <junction id=":A1_34_0" type="internal" x="182.98" y="152.56" incLanes=":A1_13_0 B3A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_25_0 :A1_26_0 :A1_27_0 :A1_28_0"/>
    <junction id=":A1_35_0" type="internal" x="183.15" y="152.33" incLanes=":A1_14_0 B3A1_0" intLanes=":A1_2_0 :A1_3_0 :A1_8_0 :A1_9_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_26_0 :A1_27_0"/>
    <junction id=":A1_36_0" type="internal" x="178.62" y="151.64" incLanes=":A1_18_0 B2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_27_0 :A1_28_0 :A1_29_0"/>
    <junction id=":A1_37_0" type="internal" x="178.50" y="151.38" incLanes=":A1_19_0 B2A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_13_0 :A1_14_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_25_0 :A1_26_0"/>
    <junction id=":A1_38_0" type="internal" x="175.64" y="154.96" incLanes=":A1_23_0 B1A1_0" intLanes=":A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_26_0 :A1_27_0 :A1_28_0 :A1_29_0"/>
    <junction id=":A1_39_0" type="internal" x="175.35" y="154.93" incLanes=":A1_24_0 B1A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_6_0 :A1_7_0 :A1_12_0 :A1_13_0 :A1_18_0 :A1_19_0 :A1_26_0 :A1_27_0 :A1_28_0 :A1_29_0"/>
    <junction id=":A1_40_0" type="internal" x="177.02" y="159.20" incLanes=":A1_28_0 B6A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_22_0 :A1_23_0 :A1_24_0"/>
    <junction id=":A1_41_0" type="internal" x="176.85" y="159.43" incLanes=":A1_29_0 B6A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_11_0 :A1_12_0 :A1_17_0 :A1_18_0 :A1_23_0 :A1_24_0"/>
    <junction id=":B1_12_0" type="internal" x="272.38" y="156.81" incLanes=":B1_2_0 A1B1_0" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="265.35" y="154.93" incLanes=":B1_8_0 C1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B2_12_0" type="internal" x="225.38" y="236.35" incLanes=":B2_2_0 A1B2_0" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_13_0" type="internal" x="223.50" y="229.33" incLanes=":B2_8_0 C2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B3_12_0" type="internal" x="138.15" y="230.28" incLanes=":B3_5_0 C3B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0"/>
    <junction id=":B3_13_0" type="internal" x="133.00" y="235.42" incLanes=":B3_11_0 A1B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0"/>
    <junction id=":B4_12_0" type="internal" x="94.65" y="156.83" incLanes=":B4_5_0 C4B4_0" intLanes=":B4_1_0 :B4_2_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_10_0"/>
    <junction id=":B4_13_0" type="internal" x="87.62" y="154.95" incLanes=":B4_11_0 A1B4_0" intLanes=":B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_7_0 :B4_8_0"/>
    <junction id=":B5_12_0" type="internal" x="136.50" y="82.44" incLanes=":B5_2_0 C5B5_0" intLanes=":B5_4_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B5_13_0" type="internal" x="134.62" y="75.42" incLanes=":B5_8_0 A1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_4_0 :B5_5_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B6_12_0" type="internal" x="227.00" y="76.35" incLanes=":B6_5_0 A1B6_0" intLanes=":B6_1_0 :B6_2_0 :B6_7_0 :B6_8_0 :B6_9_0 :B6_10_0"/>
    <junction id=":B6_13_0" type="internal" x="221.85" y="81.49" incLanes=":B6_11_0 C6B6_0" intLanes=":B6_1_0 :B6_2_0 :B6_3_0 :B6_4_0 :B6_7_0 :B6_8_0"/>
    <junction id=":C1_6_0" type="internal" x="358.29" y="153.64" incLanes=":C1_1_0 C2C1_0" intLanes=":C1_3_0 :C1_4_0 :C1_5_0"/>
    <junction id=":C2_6_0" type="internal" x="271.09" y="309.17" incLanes=":C2_1_0 C3C2_0" intLanes=":C2_3_0 :C2_4_0 :C2_5_0"/>
    <junction id=":C3_6_0" type="internal" x="92.80" y="311.41" incLanes=":C3_1_0 C4C3_0" intLanes=":C3_3_0 :C3_4_0 :C3_5_0"/>
    <junction id=":C4_6_0" type="internal" x="1.71" y="158.12" incLanes=":C4_1_0 C5C4_0" intLanes=":C4_3_0 :C4_4_0 :C4_5_0"/>
    <junction id=":C5_6_0" type="internal" x="88.91" y="2.60" incLanes=":C5_5_0 C6C5_0" intLanes=":C5_1_0 :C5_2_0 :C5_3_0"/>
    <junction id=":C6_6_0" type="internal" x="267.20" y="0.36" incLanes=":C6_3_0 C1C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_5_0"/>

    <connection from="A1B1" to="B1B6" fromLane="0" toLane="0" via=":B1_6_0" dir="r" state="M"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_7_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_8_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="r" state="M"/>
    <connection from="A1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_7_0" dir="s" state="M"/>
    <connection from="A1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_8_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="M"/>
    <connection from="A1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" dir="s" state="M"/>
    <connection from="A1B3" to="B3B4" fromLane="0" toLane="0" via=":B3_5_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" dir="r" state="M"/>
    <connection from="A1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_4_0" dir="s" state="M"/>
    <connection from="A1B4" to="B4B5" fromLane="0" toLane="0" via=":B4_5_0" dir="l" state="m"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="A1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_1_0" dir="s" state="M"/>
    <connection from="A1B5" to="B5B6" fromLane="0" toLane="0" via=":B5_2_0" dir="l" state="m"/>
    <connection from="A1B6" to="B6B5" fromLane="0" toLane="0" via=":B6_9_0" dir="r" state="M"/>
    <connection from="A1B6" to="B6C6" fromLane="0" toLane="0" via=":B6_10_0" dir="s" state="M"/>
    <connection from="A1B6" to="B6B1" fromLane="0" toLane="0" via=":B6_11_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="r" state="O"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="R" state="O"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="O"/>
    <connection from="B1A1" to="A1B5" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="L" state="o"/>
    <connection from="B1A1" to="A1B6" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" dir="L" state="m"/>
    <connection from="B1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_5_0" dir="l" state="m"/>
    <connection from="B1B6" to="B6A1" fromLane="0" toLane="0" via=":B6_0_0" dir="r" state="m"/>
    <connection from="B1B6" to="B6B5" fromLane="0" toLane="0" via=":B6_1_0" dir="R" state="m"/>
    <connection from="B1B6" to="B6C6" fromLane="0" toLane="0" via=":B6_2_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C6" fromLane="0" toLane="0" via=":C1_2_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="l" state="m"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2A1" to="A1B6" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="L" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_9_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1B6" fromLane="0" toLane="0" via=":B1_10_0" dir="R" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_11_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_1_0" dir="L" state="m"/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_25_0" tl="A1" linkIndex="25" dir="r" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_26_0" tl="A1" linkIndex="26" dir="R" state="o"/>
    <connection from="B3A1" to="A1B6" fromLane="0" toLane="0" via=":A1_27_0" tl="A1" linkIndex="27" dir="s" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_28_0" tl="A1" linkIndex="28" dir="L" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="0" toLane="0" via=":A1_29_0" tl="A1" linkIndex="29" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_9_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_10_0" dir="R" state="m"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_11_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_1_0" dir="L" state="m"/>
    <connection from="B3B4" to="B4A1" fromLane="0" toLane="0" via=":B4_2_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_2_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_3_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_20_0" tl="A1" linkIndex="20" dir="r" state="O"/>
    <connection from="B4A1" to="A1B6" fromLane="0" toLane="0" via=":A1_21_0" tl="A1" linkIndex="21" dir="R" state="O"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_22_0" tl="A1" linkIndex="22" dir="s" state="O"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_23_0" tl="A1" linkIndex="23" dir="L" state="o"/>
    <connection from="B4A1" to="A1B3" fromLane="0" toLane="0" via=":A1_24_0" tl="A1" linkIndex="24" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_6_0" dir="r" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_7_0" dir="R" state="m"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" dir="l" state="m"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_9_0" dir="r" state="m"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_10_0" dir="L" state="m"/>
    <connection from="B4B5" to="B5A1" fromLane="0" toLane="0" via=":B5_11_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_2_0" dir="r" state="m"/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_3_0" dir="l" state="m"/>
    <connection from="B5A1" to="A1B6" fromLane="0" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="r" state="o"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_16_0" tl="A1" linkIndex="16" dir="R" state="o"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_17_0" tl="A1" linkIndex="17" dir="s" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="L" state="o"/>
    <connection from="B5A1" to="A1B4" fromLane="0" toLane="0" via=":A1_19_0" tl="A1" linkIndex="19" dir="l" state="o"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_6_0" dir="r" state="m"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_7_0" dir="R" state="m"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" dir="l" state="m"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_6_0" dir="r" state="m"/>
    <connection from="B5B6" to="B6B1" fromLane="0" toLane="0" via=":B6_7_0" dir="L" state="m"/>
    <connection from="B5B6" to="B6A1" fromLane="0" toLane="0" via=":B6_8_0" dir="l" state="m"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_0_0" dir="r" state="m"/>
    <connection from="B5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_1_0" dir="l" state="m"/>
    <connection from="B6A1" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="r" state="o"/>
    <connection from="B6A1" to="A1B2" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="R" state="o"/>
    <connection from="B6A1" to="A1B3" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="s" state="o"/>
    <connection from="B6A1" to="A1B4" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="L" state="o"/>
    <connection from="B6A1" to="A1B5" fromLane="0" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="l" state="o"/>
    <connection from="B6B1" to="B1C1" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="m"/>
    <connection from="B6B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" dir="L" state="m"/>
    <connection from="B6B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="l" state="m"/>
    <connection from="B6B5" to="B5A1" fromLane="0" toLane="0" via=":B5_3_0" dir="r" state="m"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_4_0" dir="R" state="m"/>
    <connection from="B6B5" to="B5C5" fromLane="0" toLane="0" via=":B5_5_0" dir="l" state="m"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_4_0" dir="r" state="m"/>
    <connection from="B6C6" to="C6C1" fromLane="0" toLane="0" via=":C6_5_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1B6" fromLane="0" toLane="0" via=":B1_2_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" dir="L" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" dir="l" state="m"/>
    <connection from="C1C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" dir="r" state="M"/>
    <connection from="C1C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" dir="R" state="M"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="C2B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C6" fromLane="0" toLane="0" via=":C1_5_0" dir="R" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_0_0" dir="L" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_1_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" dir="r" state="M"/>
    <connection from="C3B3" to="B3A1" fromLane="0" toLane="0" via=":B3_10_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_11_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_4_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_5_0" dir="R" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_0_0" dir="L" state="M"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_1_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_9_0" dir="r" state="M"/>
    <connection from="C4B4" to="B4A1" fromLane="0" toLane="0" via=":B4_10_0" dir="s" state="M"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_11_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_4_0" dir="r" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_5_0" dir="R" state="M"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_4_0" dir="L" state="M"/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_5_0" dir="l" state="m"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_6_0" dir="r" state="M"/>
    <connection from="C5B5" to="B5A1" fromLane="0" toLane="0" via=":B5_7_0" dir="s" state="M"/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_8_0" dir="l" state="m"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_4_0" dir="r" state="M"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_5_0" dir="R" state="M"/>
    <connection from="C5C6" to="C6C1" fromLane="0" toLane="0" via=":C6_2_0" dir="L" state="M"/>
    <connection from="C5C6" to="C6B6" fromLane="0" toLane="0" via=":C6_3_0" dir="l" state="m"/>
    <connection from="C6B6" to="B6B1" fromLane="0" toLane="0" via=":B6_3_0" dir="r" state="M"/>
    <connection from="C6B6" to="B6A1" fromLane="0" toLane="0" via=":B6_4_0" dir="s" state="M"/>
    <connection from="C6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_5_0" dir="l" state="m"/>
    <connection from="C6C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" dir="L" state="M"/>
    <connection from="C6C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" dir="l" state="m"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_2_0" dir="r" state="M"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_3_0" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B6" fromLane="0" toLane="0" via=":A1_30_0" dir="L" state="m"/>
    <connection from=":A1_30" to="A1B6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="0" via=":A1_31_0" dir="l" state="m"/>
    <connection from=":A1_31" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_7" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1B5" fromLane="0" toLane="0" via=":A1_32_0" dir="L" state="m"/>
    <connection from=":A1_32" to="A1B5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":A1_9" to="A1B6" fromLane="0" toLane="0" via=":A1_33_0" dir="l" state="m"/>
    <connection from=":A1_33" to="A1B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_11" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_12" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B4" fromLane="0" toLane="0" via=":A1_34_0" dir="L" state="m"/>
    <connection from=":A1_34" to="A1B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":A1_14" to="A1B5" fromLane="0" toLane="0" via=":A1_35_0" dir="l" state="m"/>
    <connection from=":A1_35" to="A1B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_15" to="A1B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_17" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_18" to="A1B3" fromLane="0" toLane="0" via=":A1_36_0" dir="L" state="m"/>
    <connection from=":A1_36" to="A1B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":A1_19" to="A1B4" fromLane="0" toLane="0" via=":A1_37_0" dir="l" state="m"/>
    <connection from=":A1_37" to="A1B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_20" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_21" to="A1B6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_22" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_23" to="A1B2" fromLane="0" toLane="0" via=":A1_38_0" dir="L" state="m"/>
    <connection from=":A1_38" to="A1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":A1_24" to="A1B3" fromLane="0" toLane="0" via=":A1_39_0" dir="l" state="m"/>
    <connection from=":A1_39" to="A1B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_25" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_26" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_27" to="A1B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_28" to="A1B1" fromLane="0" toLane="0" via=":A1_40_0" dir="L" state="m"/>
    <connection from=":A1_40" to="A1B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":A1_29" to="A1B2" fromLane="0" toLane="0" via=":A1_41_0" dir="l" state="m"/>
    <connection from=":A1_41" to="A1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1B6" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B2" fromLane="0" toLane="0" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1B6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B1_11" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_5" to="B2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B3" fromLane="0" toLane="0" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_11" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="0" via=":B3_12_0" dir="l" state="m"/>
    <connection from=":B3_12" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B2" fromLane="0" toLane="0" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4B5" fromLane="0" toLane="0" via=":B4_12_0" dir="l" state="m"/>
    <connection from=":B4_12" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_6" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_10" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4B3" fromLane="0" toLane="0" via=":B4_13_0" dir="l" state="m"/>
    <connection from=":B4_13" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_2" to="B5B6" fromLane="0" toLane="0" via=":B5_12_0" dir="l" state="m"/>
    <connection from=":B5_12" to="B5B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_3" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_4" to="B5B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_5" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_6" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_8" to="B5B4" fromLane="0" toLane="0" via=":B5_13_0" dir="l" state="m"/>
    <connection from=":B5_13" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_9" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_10" to="B5B6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B5_11" to="B5A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_0" to="B6A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B6_2" to="B6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_3" to="B6B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_4" to="B6A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_5" to="B6B5" fromLane="0" toLane="0" via=":B6_12_0" dir="l" state="m"/>
    <connection from=":B6_12" to="B6B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_6" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_7" to="B6B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B6_8" to="B6A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_9" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_10" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_11" to="B6B1" fromLane="0" toLane="0" via=":B6_13_0" dir="l" state="m"/>
    <connection from=":B6_13" to="B6B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" dir="l" state="m"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_2" to="C1C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1C6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" via=":C2_6_0" dir="l" state="m"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_0" to="C3C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C3_1" to="C3B3" fromLane="0" toLane="0" via=":C3_6_0" dir="l" state="m"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_2" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_3" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_0" to="C4C5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C4_1" to="C4B4" fromLane="0" toLane="0" via=":C4_6_0" dir="l" state="m"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_2" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_3" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_4" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_0" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_2" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_3" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_4" to="C5C6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C5_5" to="C5B5" fromLane="0" toLane="0" via=":C5_6_0" dir="l" state="m"/>
    <connection from=":C5_6" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C6_2" to="C6C1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C6_3" to="C6B6" fromLane="0" toLane="0" via=":C6_6_0" dir="l" state="m"/>
    <connection from=":C6_6" to="C6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_5" to="C6C1" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
