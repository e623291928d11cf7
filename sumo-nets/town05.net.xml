<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by tat-sumo (src/net/build.rs) from sumo-nets/town05/town05.netccfg with Eclipse SUMO netconvert 1.28.0.
     Do not edit: edit the sources (see sumo-nets/gen_towns.py) and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,850.00,850.00" origBoundary="0.00,0.00,850.00,850.00" projParameter="!"/>

    <type id="avenue2" priority="5" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.50"/>
    <type id="ring3" priority="7" numLanes="3" speed="16.67" width="3.50" sidewalkWidth="2.50"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="145.20,158.90 146.06,152.91 148.62,148.62 152.91,146.06 158.90,145.20"/>
        <lane id=":A0_0_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="148.40,158.90 149.06,154.31 151.03,151.03 154.31,149.06 158.90,148.40"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" disallow="pedestrian" speed="5.67" length="0.71" width="3.20" shape="158.90,154.80 158.20,154.90"/>
        <lane id=":A0_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.61" width="3.20" shape="158.90,151.60 155.71,152.06 153.42,153.42 152.54,154.90"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian" speed="5.67" length="5.91" width="3.20" shape="158.20,154.90 157.11,155.06 155.82,155.82 155.06,157.11 154.80,158.90"/>
        <lane id=":A0_4_1" index="1" disallow="pedestrian" speed="7.34" length="4.17" width="3.20" shape="152.54,154.90 152.06,155.71 151.60,158.90"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="156.40,156.90 143.60,156.90" outlineShape="156.50,158.90 143.50,158.90 143.96,154.90 143.60,154.90 156.40,154.90 158.54,156.43 158.14,156.47 157.51,156.68 157.03,157.03 156.68,157.51 156.47,158.14"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="158.90,143.60 158.90,141.10 153.46,141.59 149.01,143.08 145.55,145.55 143.08,149.01 141.59,153.46 141.10,158.90 143.60,158.90 144.03,154.22 145.30,150.40 147.42,147.42 150.40,145.30 154.22,144.03"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="156.40,158.90 158.90,158.90 158.90,156.40 158.14,156.47 157.51,156.68 157.03,157.03 156.68,157.51 156.47,158.14"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="145.20,270.40 144.85,267.95 143.80,266.20 143.60,266.08"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="145.20,270.40 145.20,249.60"/>
        <lane id=":A1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="148.40,270.40 148.40,249.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="148.40,270.40 149.11,265.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="143.60,266.08 142.05,265.15 139.60,264.80"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="149.11,265.44 149.15,265.15 151.40,261.40 155.15,259.15 160.40,258.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="160.40,264.80 157.95,265.15 156.20,266.20 156.08,266.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="160.40,264.80 139.60,264.80"/>
        <lane id=":A1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="160.40,261.60 139.60,261.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="160.40,261.60 155.44,260.89"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="156.08,266.40 155.15,267.95 154.80,270.40"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="155.44,260.89 155.15,260.85 151.40,258.60 149.15,254.85 148.40,249.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="154.80,249.60 155.15,252.05 156.20,253.80 156.40,253.92"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="154.80,249.60 154.80,270.40"/>
        <lane id=":A1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="151.60,249.60 151.60,270.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="151.60,249.60 150.89,254.56"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="156.40,253.92 157.95,254.85 160.40,255.20"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="150.89,254.56 150.85,254.85 148.60,258.60 144.85,260.85 139.60,261.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="139.60,255.20 142.05,254.85 143.80,253.80 143.92,253.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="139.60,255.20 160.40,255.20"/>
        <lane id=":A1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="139.60,258.40 160.40,258.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="139.60,258.40 144.56,259.11"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="143.92,253.60 144.85,252.05 145.20,249.60"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="144.56,259.11 144.85,259.15 148.60,261.40 150.85,265.15 151.60,270.40"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="156.40,268.40 143.60,268.40" outlineShape="156.50,270.40 143.50,270.40 139.60,266.40 139.60,268.90 141.10,270.40 143.60,270.40 139.60,266.40 160.40,266.40 159.18,266.51 158.18,266.84 157.40,267.40 156.84,268.18 156.51,269.18"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="158.40,253.60 158.40,266.40" outlineShape="160.40,253.50 160.40,266.40 156.40,270.40 158.90,270.40 160.40,268.90 160.40,266.40 156.40,270.40 156.40,249.60 156.51,250.82 156.84,251.82 157.40,252.60 158.18,253.16 159.18,253.49"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="143.60,251.60 156.40,251.60" outlineShape="143.50,249.60 156.50,249.60 160.40,253.60 160.40,251.10 158.90,249.60 156.40,249.60 160.40,253.60 139.60,253.60 140.82,253.49 141.82,253.16 142.60,252.60 143.16,251.82 143.49,250.82"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1RW1 RW1A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="141.60,266.40 141.60,253.60" outlineShape="139.60,266.40 139.60,253.50 143.60,249.60 141.10,249.60 139.60,251.10 139.60,253.60 143.60,249.60 143.60,270.40 143.49,269.18 143.16,268.18 142.60,267.40 141.82,266.84 140.82,266.51"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="139.60,266.40 139.60,268.90 141.10,270.40 143.60,270.40 143.49,269.18 143.16,268.18 142.60,267.40 141.82,266.84 140.82,266.51"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="156.40,270.40 158.90,270.40 160.40,268.90 160.40,266.40 159.18,266.51 158.18,266.84 157.40,267.40 156.84,268.18 156.51,269.18"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="160.40,253.60 160.40,251.10 158.90,249.60 156.40,249.60 156.51,250.82 156.84,251.82 157.40,252.60 158.18,253.16 159.18,253.49"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="143.60,249.60 141.10,249.60 139.60,251.10 139.60,253.60 140.82,253.49 141.82,253.16 142.60,252.60 143.16,251.82 143.49,250.82"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="145.20,380.40 145.20,359.60"/>
        <lane id=":A2_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="148.40,380.40 148.40,359.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="148.40,380.40 149.11,375.44"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="149.11,375.44 149.15,375.15 151.40,371.40 155.15,369.15 160.40,368.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="160.40,374.80 157.95,375.15 156.20,376.20 156.08,376.40"/>
        <lane id=":A2_3_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="160.40,371.60 156.55,372.15 153.80,373.80 152.24,376.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="160.40,371.60 155.15,370.85 151.40,368.60 149.15,364.85 148.97,363.60"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="156.08,376.40 155.15,377.95 154.80,380.40"/>
        <lane id=":A2_10_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="152.24,376.40 152.15,376.55 151.60,380.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="148.97,363.60 148.40,359.60"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="154.80,359.60 155.15,362.05 156.20,363.80 156.40,363.92"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="154.80,359.60 154.80,380.40"/>
        <lane id=":A2_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="151.60,359.60 151.60,380.40"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="156.40,363.92 157.95,364.85 160.40,365.20"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="156.40,378.40 143.60,378.40" outlineShape="156.50,380.40 143.50,380.40 143.60,376.40 160.40,376.40 159.18,376.51 158.18,376.84 157.40,377.40 156.84,378.18 156.51,379.18"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="158.40,363.60 158.40,376.40" outlineShape="160.40,363.60 160.40,376.40 156.40,380.40 158.90,380.40 160.40,378.90 160.40,376.40 156.40,380.40 156.40,359.60 156.51,360.82 156.84,361.82 157.40,362.60 158.18,363.16 159.18,363.49"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="143.60,361.60 156.40,361.60" outlineShape="143.50,359.60 156.50,359.60 160.40,363.60 160.40,361.10 158.90,359.60 156.40,359.60 160.40,363.60 143.60,363.60"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="143.60,363.60 143.60,359.60 141.10,359.60 141.10,380.40 143.60,380.40 143.60,376.40"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="156.40,380.40 158.90,380.40 160.40,378.90 160.40,376.40 159.18,376.51 158.18,376.84 157.40,377.40 156.84,378.18 156.51,379.18"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="160.40,363.60 160.40,361.10 158.90,359.60 156.40,359.60 156.51,360.82 156.84,361.82 157.40,362.60 158.18,363.16 159.18,363.49"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="145.20,490.40 145.20,469.60"/>
        <lane id=":A3_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="148.40,490.40 148.40,469.60"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="148.40,490.40 149.11,485.44"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="149.11,485.44 149.15,485.15 151.40,481.40 155.15,479.15 160.40,478.40"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="160.40,484.80 157.95,485.15 156.20,486.20 156.08,486.40"/>
        <lane id=":A3_3_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="160.40,481.60 156.55,482.15 153.80,483.80 152.24,486.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="160.40,481.60 155.15,480.85 151.40,478.60 149.15,474.85 148.97,473.60"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="156.08,486.40 155.15,487.95 154.80,490.40"/>
        <lane id=":A3_10_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="152.24,486.40 152.15,486.55 151.60,490.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="148.97,473.60 148.40,469.60"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="154.80,469.60 155.15,472.05 156.20,473.80 156.40,473.92"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="154.80,469.60 154.80,490.40"/>
        <lane id=":A3_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="151.60,469.60 151.60,490.40"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="156.40,473.92 157.95,474.85 160.40,475.20"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3A4 A4A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="156.40,488.40 143.60,488.40" outlineShape="156.50,490.40 143.50,490.40 143.60,486.40 160.40,486.40 159.18,486.51 158.18,486.84 157.40,487.40 156.84,488.18 156.51,489.18"/>
    </edge>
    <edge id=":A3_c1" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="158.40,473.60 158.40,486.40" outlineShape="160.40,473.60 160.40,486.40 156.40,490.40 158.90,490.40 160.40,488.90 160.40,486.40 156.40,490.40 156.40,469.60 156.51,470.82 156.84,471.82 157.40,472.60 158.18,473.16 159.18,473.49"/>
    </edge>
    <edge id=":A3_c2" function="crossing" crossingEdges="A3A2 A2A3">
        <lane id=":A3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="143.60,471.60 156.40,471.60" outlineShape="143.50,469.60 156.50,469.60 160.40,473.60 160.40,471.10 158.90,469.60 156.40,469.60 160.40,473.60 143.60,473.60"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="143.60,473.60 143.60,469.60 141.10,469.60 141.10,490.40 143.60,490.40 143.60,486.40"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="156.40,490.40 158.90,490.40 160.40,488.90 160.40,486.40 159.18,486.51 158.18,486.84 157.40,487.40 156.84,488.18 156.51,489.18"/>
    </edge>
    <edge id=":A3_w2" function="walkingarea">
        <lane id=":A3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="160.40,473.60 160.40,471.10 158.90,469.60 156.40,469.60 156.51,470.82 156.84,471.82 157.40,472.60 158.18,473.16 159.18,473.49"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="145.20,600.40 144.85,597.95 143.80,596.20 143.60,596.08"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="145.20,600.40 145.20,579.60"/>
        <lane id=":A4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="148.40,600.40 148.40,579.60"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="148.40,600.40 149.11,595.44"/>
    </edge>
    <edge id=":A4_16" function="internal">
        <lane id=":A4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="143.60,596.08 142.05,595.15 139.60,594.80"/>
    </edge>
    <edge id=":A4_17" function="internal">
        <lane id=":A4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="149.11,595.44 149.15,595.15 151.40,591.40 155.15,589.15 160.40,588.40"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="160.40,594.80 157.95,595.15 156.20,596.20 156.08,596.40"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="160.40,594.80 139.60,594.80"/>
        <lane id=":A4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="160.40,591.60 139.60,591.60"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="160.40,591.60 155.44,590.89"/>
    </edge>
    <edge id=":A4_18" function="internal">
        <lane id=":A4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="156.08,596.40 155.15,597.95 154.80,600.40"/>
    </edge>
    <edge id=":A4_19" function="internal">
        <lane id=":A4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="155.44,590.89 155.15,590.85 151.40,588.60 149.15,584.85 148.40,579.60"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="154.80,579.60 155.15,582.05 156.20,583.80 156.40,583.92"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="154.80,579.60 154.80,600.40"/>
        <lane id=":A4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="151.60,579.60 151.60,600.40"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="151.60,579.60 150.89,584.56"/>
    </edge>
    <edge id=":A4_20" function="internal">
        <lane id=":A4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="156.40,583.92 157.95,584.85 160.40,585.20"/>
    </edge>
    <edge id=":A4_21" function="internal">
        <lane id=":A4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="150.89,584.56 150.85,584.85 148.60,588.60 144.85,590.85 139.60,591.60"/>
    </edge>
    <edge id=":A4_12" function="internal">
        <lane id=":A4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="139.60,585.20 142.05,584.85 143.80,583.80 143.92,583.60"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="139.60,585.20 160.40,585.20"/>
        <lane id=":A4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="139.60,588.40 160.40,588.40"/>
    </edge>
    <edge id=":A4_15" function="internal">
        <lane id=":A4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="139.60,588.40 144.56,589.11"/>
    </edge>
    <edge id=":A4_22" function="internal">
        <lane id=":A4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="143.92,583.60 144.85,582.05 145.20,579.60"/>
    </edge>
    <edge id=":A4_23" function="internal">
        <lane id=":A4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="144.56,589.11 144.85,589.15 148.60,591.40 150.85,595.15 151.60,600.40"/>
    </edge>
    <edge id=":A4_c0" function="crossing" crossingEdges="A4A5 A5A4">
        <lane id=":A4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="156.40,598.40 143.60,598.40" outlineShape="156.50,600.40 143.50,600.40 139.60,596.40 139.60,598.90 141.10,600.40 143.60,600.40 139.60,596.40 160.40,596.40 159.18,596.51 158.18,596.84 157.40,597.40 156.84,598.18 156.51,599.18"/>
    </edge>
    <edge id=":A4_c1" function="crossing" crossingEdges="A4B4 B4A4">
        <lane id=":A4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="158.40,583.60 158.40,596.40" outlineShape="160.40,583.60 160.40,596.40 156.40,600.40 158.90,600.40 160.40,598.90 160.40,596.40 156.40,600.40 156.40,579.60 156.51,580.82 156.84,581.82 157.40,582.60 158.18,583.16 159.18,583.49"/>
    </edge>
    <edge id=":A4_c2" function="crossing" crossingEdges="A4A3 A3A4">
        <lane id=":A4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="143.60,581.60 156.40,581.60" outlineShape="143.50,579.60 156.50,579.60 160.40,583.60 160.40,581.10 158.90,579.60 156.40,579.60 160.40,583.60 139.60,583.60 140.82,583.49 141.82,583.16 142.60,582.60 143.16,581.82 143.49,580.82"/>
    </edge>
    <edge id=":A4_c3" function="crossing" crossingEdges="A4RW4 RW4A4">
        <lane id=":A4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="141.60,596.40 141.60,583.60" outlineShape="139.60,596.40 139.60,583.60 143.60,579.60 141.10,579.60 139.60,581.10 139.60,583.60 143.60,579.60 143.60,600.40 143.49,599.18 143.16,598.18 142.60,597.40 141.82,596.84 140.82,596.51"/>
    </edge>
    <edge id=":A4_w0" function="walkingarea">
        <lane id=":A4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="139.60,596.40 139.60,598.90 141.10,600.40 143.60,600.40 143.49,599.18 143.16,598.18 142.60,597.40 141.82,596.84 140.82,596.51"/>
    </edge>
    <edge id=":A4_w1" function="walkingarea">
        <lane id=":A4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="156.40,600.40 158.90,600.40 160.40,598.90 160.40,596.40 159.18,596.51 158.18,596.84 157.40,597.40 156.84,598.18 156.51,599.18"/>
    </edge>
    <edge id=":A4_w2" function="walkingarea">
        <lane id=":A4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="160.40,583.60 160.40,581.10 158.90,579.60 156.40,579.60 156.51,580.82 156.84,581.82 157.40,582.60 158.18,583.16 159.18,583.49"/>
    </edge>
    <edge id=":A4_w3" function="walkingarea">
        <lane id=":A4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="143.60,579.60 141.10,579.60 139.60,581.10 139.60,583.60 140.82,583.49 141.82,583.16 142.60,582.60 143.16,581.82 143.49,580.82"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="158.90,704.80 152.91,703.94 148.62,701.37 146.06,697.09 145.20,691.10"/>
        <lane id=":A5_0_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="158.90,701.60 154.31,700.94 151.02,698.98 149.06,695.69 148.40,691.10"/>
    </edge>
    <edge id=":A5_2" function="internal">
        <lane id=":A5_2_0" index="0" disallow="pedestrian" speed="5.67" length="0.71" width="3.20" shape="154.80,691.10 154.90,691.80"/>
        <lane id=":A5_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.61" width="3.20" shape="151.60,691.10 152.06,694.29 153.42,696.58 154.90,697.46"/>
    </edge>
    <edge id=":A5_4" function="internal">
        <lane id=":A5_4_0" index="0" disallow="pedestrian" speed="5.67" length="5.91" width="3.20" shape="154.90,691.80 155.06,692.89 155.82,694.17 157.11,694.94 158.90,695.20"/>
        <lane id=":A5_4_1" index="1" disallow="pedestrian" speed="7.34" length="4.17" width="3.20" shape="154.90,697.46 155.71,697.94 158.90,698.40"/>
    </edge>
    <edge id=":A5_c0" function="crossing" crossingEdges="A5B5 B5A5">
        <lane id=":A5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="156.90,693.60 156.90,706.40" outlineShape="158.90,693.60 158.90,706.40 154.90,706.04 154.90,706.40 154.90,693.60 156.43,691.46 156.47,691.86 156.68,692.49 157.03,692.98 157.51,693.32 158.14,693.53"/>
    </edge>
    <edge id=":A5_w0" function="walkingarea">
        <lane id=":A5_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="143.60,691.10 141.10,691.10 141.59,696.54 143.08,700.99 145.55,704.45 149.01,706.92 153.46,708.41 158.90,708.90 158.90,706.40 154.22,705.98 150.40,704.70 147.42,702.57 145.30,699.60 144.03,695.78"/>
    </edge>
    <edge id=":A5_w1" function="walkingarea">
        <lane id=":A5_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="158.90,693.60 158.90,691.10 156.40,691.10 156.47,691.86 156.68,692.49 157.03,692.98 157.51,693.32 158.14,693.53"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="255.20,160.40 254.85,157.95 253.80,156.20 253.60,156.08"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="255.20,160.40 255.20,139.60"/>
        <lane id=":B0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="258.40,160.40 258.40,139.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="258.40,160.40 259.11,155.44"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.60,156.08 252.05,155.15 249.60,154.80"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="259.11,155.44 259.15,155.15 261.40,151.40 265.15,149.15 270.40,148.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="270.40,154.80 267.95,155.15 266.20,156.20 266.08,156.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,154.80 249.60,154.80"/>
        <lane id=":B0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,151.60 249.60,151.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="270.40,151.60 265.44,150.89"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.08,156.40 265.15,157.95 264.80,160.40"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="265.44,150.89 265.15,150.85 261.40,148.60 259.15,144.85 258.40,139.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="264.80,139.60 265.15,142.05 266.20,143.80 266.40,143.92"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="264.80,139.60 264.80,160.40"/>
        <lane id=":B0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="261.60,139.60 261.60,160.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="261.60,139.60 260.89,144.56"/>
    </edge>
    <edge id=":B0_20" function="internal">
        <lane id=":B0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.40,143.92 267.95,144.85 270.40,145.20"/>
    </edge>
    <edge id=":B0_21" function="internal">
        <lane id=":B0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="260.89,144.56 260.85,144.85 258.60,148.60 254.85,150.85 249.60,151.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="249.60,145.20 252.05,144.85 253.80,143.80 253.92,143.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,145.20 270.40,145.20"/>
        <lane id=":B0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,148.40 270.40,148.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="249.60,148.40 254.56,149.11"/>
    </edge>
    <edge id=":B0_22" function="internal">
        <lane id=":B0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.92,143.60 254.85,142.05 255.20,139.60"/>
    </edge>
    <edge id=":B0_23" function="internal">
        <lane id=":B0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="254.56,149.11 254.85,149.15 258.60,151.40 260.85,155.15 261.60,160.40"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="266.40,158.40 253.60,158.40" outlineShape="266.40,160.40 253.50,160.40 249.60,156.40 249.60,158.90 251.10,160.40 253.60,160.40 249.60,156.40 270.40,156.40 269.18,156.51 268.18,156.84 267.40,157.40 266.84,158.18 266.51,159.18"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="268.40,143.60 268.40,156.40" outlineShape="270.40,143.50 270.40,156.50 266.40,160.40 268.90,160.40 270.40,158.90 270.40,156.40 266.40,160.40 266.40,139.60 266.51,140.82 266.84,141.82 267.40,142.60 268.18,143.16 269.18,143.49"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0RS1 RS1B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="253.60,141.60 266.40,141.60" outlineShape="253.50,139.60 266.40,139.60 270.40,143.60 270.40,141.10 268.90,139.60 266.40,139.60 270.40,143.60 249.60,143.60 250.82,143.49 251.82,143.16 252.60,142.60 253.16,141.82 253.49,140.82"/>
    </edge>
    <edge id=":B0_c3" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.60,156.40 251.60,143.60" outlineShape="249.60,156.50 249.60,143.50 253.60,139.60 251.10,139.60 249.60,141.10 249.60,143.60 253.60,139.60 253.60,160.40 253.49,159.18 253.16,158.18 252.60,157.40 251.82,156.84 250.82,156.51"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="249.60,156.40 249.60,158.90 251.10,160.40 253.60,160.40 253.49,159.18 253.16,158.18 252.60,157.40 251.82,156.84 250.82,156.51"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="266.40,160.40 268.90,160.40 270.40,158.90 270.40,156.40 269.18,156.51 268.18,156.84 267.40,157.40 266.84,158.18 266.51,159.18"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="270.40,143.60 270.40,141.10 268.90,139.60 266.40,139.60 266.51,140.82 266.84,141.82 267.40,142.60 268.18,143.16 269.18,143.49"/>
    </edge>
    <edge id=":B0_w3" function="walkingarea">
        <lane id=":B0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="253.60,139.60 251.10,139.60 249.60,141.10 249.60,143.60 250.82,143.49 251.82,143.16 252.60,142.60 253.16,141.82 253.49,140.82"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="255.20,270.40 254.85,267.95 253.80,266.20 253.60,266.08"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="255.20,270.40 255.20,249.60"/>
        <lane id=":B1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="258.40,270.40 258.40,249.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="258.40,270.40 259.11,265.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.60,266.08 252.05,265.15 249.60,264.80"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="259.11,265.44 259.15,265.15 261.40,261.40 265.15,259.15 270.40,258.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="270.40,264.80 267.95,265.15 266.20,266.20 266.08,266.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,264.80 249.60,264.80"/>
        <lane id=":B1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,261.60 249.60,261.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="270.40,261.60 265.44,260.89"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.08,266.40 265.15,267.95 264.80,270.40"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="265.44,260.89 265.15,260.85 261.40,258.60 259.15,254.85 258.40,249.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="264.80,249.60 265.15,252.05 266.20,253.80 266.40,253.92"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="264.80,249.60 264.80,270.40"/>
        <lane id=":B1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="261.60,249.60 261.60,270.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="261.60,249.60 260.89,254.56"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.40,253.92 267.95,254.85 270.40,255.20"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="260.89,254.56 260.85,254.85 258.60,258.60 254.85,260.85 249.60,261.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="249.60,255.20 252.05,254.85 253.80,253.80 253.92,253.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,255.20 270.40,255.20"/>
        <lane id=":B1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,258.40 270.40,258.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="249.60,258.40 254.56,259.11"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.92,253.60 254.85,252.05 255.20,249.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="254.56,259.11 254.85,259.15 258.60,261.40 260.85,265.15 261.60,270.40"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="266.40,268.40 253.60,268.40" outlineShape="266.40,270.40 253.50,270.40 249.60,266.40 249.60,268.90 251.10,270.40 253.60,270.40 249.60,266.40 270.40,266.40 269.18,266.51 268.18,266.84 267.40,267.40 266.84,268.18 266.51,269.18"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="268.40,253.60 268.40,266.40" outlineShape="270.40,253.50 270.40,266.40 266.40,270.40 268.90,270.40 270.40,268.90 270.40,266.40 266.40,270.40 266.40,249.60 266.51,250.82 266.84,251.82 267.40,252.60 268.18,253.16 269.18,253.49"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="253.60,251.60 266.40,251.60" outlineShape="253.50,249.60 266.40,249.60 270.40,253.60 270.40,251.10 268.90,249.60 266.40,249.60 270.40,253.60 249.60,253.60 250.82,253.49 251.82,253.16 252.60,252.60 253.16,251.82 253.49,250.82"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.60,266.40 251.60,253.60" outlineShape="249.60,266.40 249.60,253.50 253.60,249.60 251.10,249.60 249.60,251.10 249.60,253.60 253.60,249.60 253.60,270.40 253.49,269.18 253.16,268.18 252.60,267.40 251.82,266.84 250.82,266.51"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="249.60,266.40 249.60,268.90 251.10,270.40 253.60,270.40 253.49,269.18 253.16,268.18 252.60,267.40 251.82,266.84 250.82,266.51"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="266.40,270.40 268.90,270.40 270.40,268.90 270.40,266.40 269.18,266.51 268.18,266.84 267.40,267.40 266.84,268.18 266.51,269.18"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="270.40,253.60 270.40,251.10 268.90,249.60 266.40,249.60 266.51,250.82 266.84,251.82 267.40,252.60 268.18,253.16 269.18,253.49"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="253.60,249.60 251.10,249.60 249.60,251.10 249.60,253.60 250.82,253.49 251.82,253.16 252.60,252.60 253.16,251.82 253.49,250.82"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="255.20,380.40 254.85,377.95 253.80,376.20 253.60,376.08"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="255.20,380.40 255.20,359.60"/>
        <lane id=":B2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="258.40,380.40 258.40,359.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="258.40,380.40 259.11,375.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.60,376.08 252.05,375.15 249.60,374.80"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="259.11,375.44 259.15,375.15 261.40,371.40 265.15,369.15 270.40,368.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="270.40,374.80 267.95,375.15 266.20,376.20 266.08,376.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,374.80 249.60,374.80"/>
        <lane id=":B2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,371.60 249.60,371.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="270.40,371.60 265.44,370.89"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.08,376.40 265.15,377.95 264.80,380.40"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="265.44,370.89 265.15,370.85 261.40,368.60 259.15,364.85 258.40,359.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="264.80,359.60 265.15,362.05 266.20,363.80 266.40,363.92"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="264.80,359.60 264.80,380.40"/>
        <lane id=":B2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="261.60,359.60 261.60,380.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="261.60,359.60 260.89,364.56"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.40,363.92 267.95,364.85 270.40,365.20"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="260.89,364.56 260.85,364.85 258.60,368.60 254.85,370.85 249.60,371.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="249.60,365.20 252.05,364.85 253.80,363.80 253.92,363.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,365.20 270.40,365.20"/>
        <lane id=":B2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,368.40 270.40,368.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="249.60,368.40 254.56,369.11"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.92,363.60 254.85,362.05 255.20,359.60"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="254.56,369.11 254.85,369.15 258.60,371.40 260.85,375.15 261.60,380.40"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="266.40,378.40 253.60,378.40" outlineShape="266.40,380.40 253.50,380.40 249.60,376.40 249.60,378.90 251.10,380.40 253.60,380.40 249.60,376.40 270.40,376.40 269.18,376.51 268.18,376.84 267.40,377.40 266.84,378.18 266.51,379.18"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="268.40,363.60 268.40,376.40" outlineShape="270.40,363.60 270.40,376.40 266.40,380.40 268.90,380.40 270.40,378.90 270.40,376.40 266.40,380.40 266.40,359.60 266.51,360.82 266.84,361.82 267.40,362.60 268.18,363.16 269.18,363.49"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="253.60,361.60 266.40,361.60" outlineShape="253.50,359.60 266.40,359.60 270.40,363.60 270.40,361.10 268.90,359.60 266.40,359.60 270.40,363.60 249.60,363.60 250.82,363.49 251.82,363.16 252.60,362.60 253.16,361.82 253.49,360.82"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.60,376.40 251.60,363.60" outlineShape="249.60,376.40 249.60,363.60 253.60,359.60 251.10,359.60 249.60,361.10 249.60,363.60 253.60,359.60 253.60,380.40 253.49,379.18 253.16,378.18 252.60,377.40 251.82,376.84 250.82,376.51"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="249.60,376.40 249.60,378.90 251.10,380.40 253.60,380.40 253.49,379.18 253.16,378.18 252.60,377.40 251.82,376.84 250.82,376.51"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="266.40,380.40 268.90,380.40 270.40,378.90 270.40,376.40 269.18,376.51 268.18,376.84 267.40,377.40 266.84,378.18 266.51,379.18"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="270.40,363.60 270.40,361.10 268.90,359.60 266.40,359.60 266.51,360.82 266.84,361.82 267.40,362.60 268.18,363.16 269.18,363.49"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="253.60,359.60 251.10,359.60 249.60,361.10 249.60,363.60 250.82,363.49 251.82,363.16 252.60,362.60 253.16,361.82 253.49,360.82"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="255.20,490.40 254.85,487.95 253.80,486.20 253.60,486.08"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="255.20,490.40 255.20,469.60"/>
        <lane id=":B3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="258.40,490.40 258.40,469.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="258.40,490.40 259.11,485.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.60,486.08 252.05,485.15 249.60,484.80"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="259.11,485.44 259.15,485.15 261.40,481.40 265.15,479.15 270.40,478.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="270.40,484.80 267.95,485.15 266.20,486.20 266.08,486.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,484.80 249.60,484.80"/>
        <lane id=":B3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,481.60 249.60,481.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="270.40,481.60 265.44,480.89"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.08,486.40 265.15,487.95 264.80,490.40"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="265.44,480.89 265.15,480.85 261.40,478.60 259.15,474.85 258.40,469.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="264.80,469.60 265.15,472.05 266.20,473.80 266.40,473.92"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="264.80,469.60 264.80,490.40"/>
        <lane id=":B3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="261.60,469.60 261.60,490.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="261.60,469.60 260.89,474.56"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.40,473.92 267.95,474.85 270.40,475.20"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="260.89,474.56 260.85,474.85 258.60,478.60 254.85,480.85 249.60,481.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="249.60,475.20 252.05,474.85 253.80,473.80 253.92,473.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,475.20 270.40,475.20"/>
        <lane id=":B3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,478.40 270.40,478.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="249.60,478.40 254.56,479.11"/>
    </edge>
    <edge id=":B3_22" function="internal">
        <lane id=":B3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.92,473.60 254.85,472.05 255.20,469.60"/>
    </edge>
    <edge id=":B3_23" function="internal">
        <lane id=":B3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="254.56,479.11 254.85,479.15 258.60,481.40 260.85,485.15 261.60,490.40"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3B4 B4B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="266.40,488.40 253.60,488.40" outlineShape="266.40,490.40 253.50,490.40 249.60,486.40 249.60,488.90 251.10,490.40 253.60,490.40 249.60,486.40 270.40,486.40 269.18,486.51 268.18,486.84 267.40,487.40 266.84,488.18 266.51,489.18"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="268.40,473.60 268.40,486.40" outlineShape="270.40,473.60 270.40,486.40 266.40,490.40 268.90,490.40 270.40,488.90 270.40,486.40 266.40,490.40 266.40,469.60 266.51,470.82 266.84,471.82 267.40,472.60 268.18,473.16 269.18,473.49"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="253.60,471.60 266.40,471.60" outlineShape="253.50,469.60 266.40,469.60 270.40,473.60 270.40,471.10 268.90,469.60 266.40,469.60 270.40,473.60 249.60,473.60 250.82,473.49 251.82,473.16 252.60,472.60 253.16,471.82 253.49,470.82"/>
    </edge>
    <edge id=":B3_c3" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.60,486.40 251.60,473.60" outlineShape="249.60,486.40 249.60,473.60 253.60,469.60 251.10,469.60 249.60,471.10 249.60,473.60 253.60,469.60 253.60,490.40 253.49,489.18 253.16,488.18 252.60,487.40 251.82,486.84 250.82,486.51"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="249.60,486.40 249.60,488.90 251.10,490.40 253.60,490.40 253.49,489.18 253.16,488.18 252.60,487.40 251.82,486.84 250.82,486.51"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="266.40,490.40 268.90,490.40 270.40,488.90 270.40,486.40 269.18,486.51 268.18,486.84 267.40,487.40 266.84,488.18 266.51,489.18"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="270.40,473.60 270.40,471.10 268.90,469.60 266.40,469.60 266.51,470.82 266.84,471.82 267.40,472.60 268.18,473.16 269.18,473.49"/>
    </edge>
    <edge id=":B3_w3" function="walkingarea">
        <lane id=":B3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="253.60,469.60 251.10,469.60 249.60,471.10 249.60,473.60 250.82,473.49 251.82,473.16 252.60,472.60 253.16,471.82 253.49,470.82"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="255.20,600.40 254.85,597.95 253.80,596.20 253.60,596.08"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="255.20,600.40 255.20,579.60"/>
        <lane id=":B4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="258.40,600.40 258.40,579.60"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="258.40,600.40 259.11,595.44"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.60,596.08 252.05,595.15 249.60,594.80"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="259.11,595.44 259.15,595.15 261.40,591.40 265.15,589.15 270.40,588.40"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="270.40,594.80 267.95,595.15 266.20,596.20 266.08,596.40"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,594.80 249.60,594.80"/>
        <lane id=":B4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,591.60 249.60,591.60"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="270.40,591.60 265.44,590.89"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.08,596.40 265.15,597.95 264.80,600.40"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="265.44,590.89 265.15,590.85 261.40,588.60 259.15,584.85 258.40,579.60"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="264.80,579.60 265.15,582.05 266.20,583.80 266.40,583.92"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="264.80,579.60 264.80,600.40"/>
        <lane id=":B4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="261.60,579.60 261.60,600.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="261.60,579.60 260.89,584.56"/>
    </edge>
    <edge id=":B4_20" function="internal">
        <lane id=":B4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.40,583.92 267.95,584.85 270.40,585.20"/>
    </edge>
    <edge id=":B4_21" function="internal">
        <lane id=":B4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="260.89,584.56 260.85,584.85 258.60,588.60 254.85,590.85 249.60,591.60"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="249.60,585.20 252.05,584.85 253.80,583.80 253.92,583.60"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,585.20 270.40,585.20"/>
        <lane id=":B4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,588.40 270.40,588.40"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="249.60,588.40 254.56,589.11"/>
    </edge>
    <edge id=":B4_22" function="internal">
        <lane id=":B4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.92,583.60 254.85,582.05 255.20,579.60"/>
    </edge>
    <edge id=":B4_23" function="internal">
        <lane id=":B4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="254.56,589.11 254.85,589.15 258.60,591.40 260.85,595.15 261.60,600.40"/>
    </edge>
    <edge id=":B4_c0" function="crossing" crossingEdges="B4B5 B5B4">
        <lane id=":B4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="266.40,598.40 253.60,598.40" outlineShape="266.40,600.40 253.50,600.40 249.60,596.40 249.60,598.90 251.10,600.40 253.60,600.40 249.60,596.40 270.40,596.40 269.18,596.51 268.18,596.84 267.40,597.40 266.84,598.18 266.51,599.18"/>
    </edge>
    <edge id=":B4_c1" function="crossing" crossingEdges="B4C4 C4B4">
        <lane id=":B4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="268.40,583.60 268.40,596.40" outlineShape="270.40,583.60 270.40,596.40 266.40,600.40 268.90,600.40 270.40,598.90 270.40,596.40 266.40,600.40 266.40,579.60 266.51,580.82 266.84,581.82 267.40,582.60 268.18,583.16 269.18,583.49"/>
    </edge>
    <edge id=":B4_c2" function="crossing" crossingEdges="B4B3 B3B4">
        <lane id=":B4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="253.60,581.60 266.40,581.60" outlineShape="253.50,579.60 266.40,579.60 270.40,583.60 270.40,581.10 268.90,579.60 266.40,579.60 270.40,583.60 249.60,583.60 250.82,583.49 251.82,583.16 252.60,582.60 253.16,581.82 253.49,580.82"/>
    </edge>
    <edge id=":B4_c3" function="crossing" crossingEdges="B4A4 A4B4">
        <lane id=":B4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.60,596.40 251.60,583.60" outlineShape="249.60,596.40 249.60,583.60 253.60,579.60 251.10,579.60 249.60,581.10 249.60,583.60 253.60,579.60 253.60,600.40 253.49,599.18 253.16,598.18 252.60,597.40 251.82,596.84 250.82,596.51"/>
    </edge>
    <edge id=":B4_w0" function="walkingarea">
        <lane id=":B4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="249.60,596.40 249.60,598.90 251.10,600.40 253.60,600.40 253.49,599.18 253.16,598.18 252.60,597.40 251.82,596.84 250.82,596.51"/>
    </edge>
    <edge id=":B4_w1" function="walkingarea">
        <lane id=":B4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="266.40,600.40 268.90,600.40 270.40,598.90 270.40,596.40 269.18,596.51 268.18,596.84 267.40,597.40 266.84,598.18 266.51,599.18"/>
    </edge>
    <edge id=":B4_w2" function="walkingarea">
        <lane id=":B4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="270.40,583.60 270.40,581.10 268.90,579.60 266.40,579.60 266.51,580.82 266.84,581.82 267.40,582.60 268.18,583.16 269.18,583.49"/>
    </edge>
    <edge id=":B4_w3" function="walkingarea">
        <lane id=":B4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="253.60,579.60 251.10,579.60 249.60,581.10 249.60,583.60 250.82,583.49 251.82,583.16 252.60,582.60 253.16,581.82 253.49,580.82"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="255.20,710.40 254.85,707.95 253.80,706.20 253.60,706.08"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="255.20,710.40 255.20,689.60"/>
        <lane id=":B5_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="258.40,710.40 258.40,689.60"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="258.40,710.40 259.11,705.44"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.60,706.08 252.05,705.15 249.60,704.80"/>
    </edge>
    <edge id=":B5_17" function="internal">
        <lane id=":B5_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="259.11,705.44 259.15,705.15 261.40,701.40 265.15,699.15 270.40,698.40"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="270.40,704.80 267.95,705.15 266.20,706.20 266.08,706.40"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,704.80 249.60,704.80"/>
        <lane id=":B5_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="270.40,701.60 249.60,701.60"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="270.40,701.60 265.44,700.89"/>
    </edge>
    <edge id=":B5_18" function="internal">
        <lane id=":B5_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.08,706.40 265.15,707.95 264.80,710.40"/>
    </edge>
    <edge id=":B5_19" function="internal">
        <lane id=":B5_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="265.44,700.89 265.15,700.85 261.40,698.60 259.15,694.85 258.40,689.60"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="264.80,689.60 265.15,692.05 266.20,693.80 266.40,693.92"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="264.80,689.60 264.80,710.40"/>
        <lane id=":B5_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="261.60,689.60 261.60,710.40"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="261.60,689.60 260.89,694.56"/>
    </edge>
    <edge id=":B5_20" function="internal">
        <lane id=":B5_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="266.40,693.92 267.95,694.85 270.40,695.20"/>
    </edge>
    <edge id=":B5_21" function="internal">
        <lane id=":B5_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="260.89,694.56 260.85,694.85 258.60,698.60 254.85,700.85 249.60,701.60"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="249.60,695.20 252.05,694.85 253.80,693.80 253.92,693.60"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,695.20 270.40,695.20"/>
        <lane id=":B5_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="249.60,698.40 270.40,698.40"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="249.60,698.40 254.56,699.11"/>
    </edge>
    <edge id=":B5_22" function="internal">
        <lane id=":B5_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="253.92,693.60 254.85,692.05 255.20,689.60"/>
    </edge>
    <edge id=":B5_23" function="internal">
        <lane id=":B5_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="254.56,699.11 254.85,699.15 258.60,701.40 260.85,705.15 261.60,710.40"/>
    </edge>
    <edge id=":B5_c0" function="crossing" crossingEdges="B5RN1 RN1B5">
        <lane id=":B5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="266.40,708.40 253.60,708.40" outlineShape="266.40,710.40 253.50,710.40 249.60,706.40 249.60,708.90 251.10,710.40 253.60,710.40 249.60,706.40 270.40,706.40 269.18,706.51 268.18,706.84 267.40,707.40 266.84,708.18 266.51,709.18"/>
    </edge>
    <edge id=":B5_c1" function="crossing" crossingEdges="B5C5 C5B5">
        <lane id=":B5_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="268.40,693.60 268.40,706.40" outlineShape="270.40,693.60 270.40,706.40 266.40,710.40 268.90,710.40 270.40,708.90 270.40,706.40 266.40,710.40 266.40,689.60 266.51,690.82 266.84,691.82 267.40,692.60 268.18,693.16 269.18,693.49"/>
    </edge>
    <edge id=":B5_c2" function="crossing" crossingEdges="B5B4 B4B5">
        <lane id=":B5_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="253.60,691.60 266.40,691.60" outlineShape="253.50,689.60 266.40,689.60 270.40,693.60 270.40,691.10 268.90,689.60 266.40,689.60 270.40,693.60 249.60,693.60 250.82,693.49 251.82,693.16 252.60,692.60 253.16,691.82 253.49,690.82"/>
    </edge>
    <edge id=":B5_c3" function="crossing" crossingEdges="B5A5 A5B5">
        <lane id=":B5_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.60,706.40 251.60,693.60" outlineShape="249.60,706.40 249.60,693.60 253.60,689.60 251.10,689.60 249.60,691.10 249.60,693.60 253.60,689.60 253.60,710.40 253.49,709.18 253.16,708.18 252.60,707.40 251.82,706.84 250.82,706.51"/>
    </edge>
    <edge id=":B5_w0" function="walkingarea">
        <lane id=":B5_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="249.60,706.40 249.60,708.90 251.10,710.40 253.60,710.40 253.49,709.18 253.16,708.18 252.60,707.40 251.82,706.84 250.82,706.51"/>
    </edge>
    <edge id=":B5_w1" function="walkingarea">
        <lane id=":B5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="266.40,710.40 268.90,710.40 270.40,708.90 270.40,706.40 269.18,706.51 268.18,706.84 267.40,707.40 266.84,708.18 266.51,709.18"/>
    </edge>
    <edge id=":B5_w2" function="walkingarea">
        <lane id=":B5_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="270.40,693.60 270.40,691.10 268.90,689.60 266.40,689.60 266.51,690.82 266.84,691.82 267.40,692.60 268.18,693.16 269.18,693.49"/>
    </edge>
    <edge id=":B5_w3" function="walkingarea">
        <lane id=":B5_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="253.60,689.60 251.10,689.60 249.60,691.10 249.60,693.60 250.82,693.49 251.82,693.16 252.60,692.60 253.16,691.82 253.49,690.82"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="365.20,160.40 364.85,157.95 363.80,156.20 363.60,156.08"/>
        <lane id=":C0_0_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="368.40,160.40 367.85,156.55 366.20,153.80 363.60,152.24"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="368.40,160.40 369.15,155.15 371.40,151.40 375.15,149.15 376.40,148.97"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.60,156.08 362.05,155.15 359.60,154.80"/>
        <lane id=":C0_9_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="363.60,152.24 363.45,152.15 359.60,151.60"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="376.40,148.97 380.40,148.40"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="380.40,154.80 377.95,155.15 376.20,156.20 376.08,156.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,154.80 359.60,154.80"/>
        <lane id=":C0_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,151.60 359.60,151.60"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.08,156.40 375.15,157.95 374.80,160.40"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,145.20 380.40,145.20"/>
        <lane id=":C0_6_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,148.40 380.40,148.40"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="359.60,148.40 364.56,149.11"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="364.56,149.11 364.85,149.15 368.60,151.40 370.85,155.15 371.60,160.40"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="376.40,158.40 363.60,158.40" outlineShape="376.40,160.40 363.60,160.40 359.60,156.40 359.60,158.90 361.10,160.40 363.60,160.40 359.60,156.40 380.40,156.40 379.18,156.51 378.18,156.84 377.40,157.40 376.84,158.18 376.51,159.18"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="378.40,143.60 378.40,156.40" outlineShape="380.40,143.50 380.40,156.50 376.40,160.40 378.90,160.40 380.40,158.90 380.40,156.40 376.40,160.40 376.40,143.60"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="361.60,156.40 361.60,143.60" outlineShape="359.60,156.50 359.60,143.50 363.60,143.60 363.60,160.40 363.49,159.18 363.16,158.18 362.60,157.40 361.82,156.84 360.82,156.51"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="359.60,156.40 359.60,158.90 361.10,160.40 363.60,160.40 363.49,159.18 363.16,158.18 362.60,157.40 361.82,156.84 360.82,156.51"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="376.40,160.40 378.90,160.40 380.40,158.90 380.40,156.40 379.18,156.51 378.18,156.84 377.40,157.40 376.84,158.18 376.51,159.18"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="376.40,143.60 380.40,143.60 380.40,141.10 359.60,141.10 359.60,143.60 363.60,143.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="365.20,270.40 364.85,267.95 363.80,266.20 363.60,266.08"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="365.20,270.40 365.20,249.60"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="368.40,270.40 368.40,249.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="368.40,270.40 369.11,265.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.60,266.08 362.05,265.15 359.60,264.80"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="369.11,265.44 369.15,265.15 371.40,261.40 375.15,259.15 380.40,258.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="380.40,264.80 377.95,265.15 376.20,266.20 376.08,266.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,264.80 359.60,264.80"/>
        <lane id=":C1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,261.60 359.60,261.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="380.40,261.60 375.44,260.89"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.08,266.40 375.15,267.95 374.80,270.40"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="375.44,260.89 375.15,260.85 371.40,258.60 369.15,254.85 368.40,249.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="374.80,249.60 375.15,252.05 376.20,253.80 376.40,253.92"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="374.80,249.60 374.80,270.40"/>
        <lane id=":C1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="371.60,249.60 371.60,270.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="371.60,249.60 370.89,254.56"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.40,253.92 377.95,254.85 380.40,255.20"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="370.89,254.56 370.85,254.85 368.60,258.60 364.85,260.85 359.60,261.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="359.60,255.20 362.05,254.85 363.80,253.80 363.92,253.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,255.20 380.40,255.20"/>
        <lane id=":C1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,258.40 380.40,258.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="359.60,258.40 364.56,259.11"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.92,253.60 364.85,252.05 365.20,249.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="364.56,259.11 364.85,259.15 368.60,261.40 370.85,265.15 371.60,270.40"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="376.40,268.40 363.60,268.40" outlineShape="376.40,270.40 363.60,270.40 359.60,266.40 359.60,268.90 361.10,270.40 363.60,270.40 359.60,266.40 380.40,266.40 379.18,266.51 378.18,266.84 377.40,267.40 376.84,268.18 376.51,269.18"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="378.40,253.60 378.40,266.40" outlineShape="380.40,253.50 380.40,266.40 376.40,270.40 378.90,270.40 380.40,268.90 380.40,266.40 376.40,270.40 376.40,249.60 376.51,250.82 376.84,251.82 377.40,252.60 378.18,253.16 379.18,253.49"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="363.60,251.60 376.40,251.60" outlineShape="363.60,249.60 376.40,249.60 380.40,253.60 380.40,251.10 378.90,249.60 376.40,249.60 380.40,253.60 359.60,253.60 360.82,253.49 361.82,253.16 362.60,252.60 363.16,251.82 363.49,250.82"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="361.60,266.40 361.60,253.60" outlineShape="359.60,266.40 359.60,253.50 363.60,249.60 361.10,249.60 359.60,251.10 359.60,253.60 363.60,249.60 363.60,270.40 363.49,269.18 363.16,268.18 362.60,267.40 361.82,266.84 360.82,266.51"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="359.60,266.40 359.60,268.90 361.10,270.40 363.60,270.40 363.49,269.18 363.16,268.18 362.60,267.40 361.82,266.84 360.82,266.51"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="376.40,270.40 378.90,270.40 380.40,268.90 380.40,266.40 379.18,266.51 378.18,266.84 377.40,267.40 376.84,268.18 376.51,269.18"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="380.40,253.60 380.40,251.10 378.90,249.60 376.40,249.60 376.51,250.82 376.84,251.82 377.40,252.60 378.18,253.16 379.18,253.49"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="363.60,249.60 361.10,249.60 359.60,251.10 359.60,253.60 360.82,253.49 361.82,253.16 362.60,252.60 363.16,251.82 363.49,250.82"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="365.20,380.40 364.85,377.95 363.80,376.20 363.60,376.08"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="365.20,380.40 365.20,359.60"/>
        <lane id=":C2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="368.40,380.40 368.40,359.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="368.40,380.40 369.11,375.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.60,376.08 362.05,375.15 359.60,374.80"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="369.11,375.44 369.15,375.15 371.40,371.40 375.15,369.15 380.40,368.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="380.40,374.80 377.95,375.15 376.20,376.20 376.08,376.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,374.80 359.60,374.80"/>
        <lane id=":C2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,371.60 359.60,371.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="380.40,371.60 375.44,370.89"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.08,376.40 375.15,377.95 374.80,380.40"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="375.44,370.89 375.15,370.85 371.40,368.60 369.15,364.85 368.40,359.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="374.80,359.60 375.15,362.05 376.20,363.80 376.40,363.92"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="374.80,359.60 374.80,380.40"/>
        <lane id=":C2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="371.60,359.60 371.60,380.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="371.60,359.60 370.89,364.56"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.40,363.92 377.95,364.85 380.40,365.20"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="370.89,364.56 370.85,364.85 368.60,368.60 364.85,370.85 359.60,371.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="359.60,365.20 362.05,364.85 363.80,363.80 363.92,363.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,365.20 380.40,365.20"/>
        <lane id=":C2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,368.40 380.40,368.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="359.60,368.40 364.56,369.11"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.92,363.60 364.85,362.05 365.20,359.60"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="364.56,369.11 364.85,369.15 368.60,371.40 370.85,375.15 371.60,380.40"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="376.40,378.40 363.60,378.40" outlineShape="376.40,380.40 363.60,380.40 359.60,376.40 359.60,378.90 361.10,380.40 363.60,380.40 359.60,376.40 380.40,376.40 379.18,376.51 378.18,376.84 377.40,377.40 376.84,378.18 376.51,379.18"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="378.40,363.60 378.40,376.40" outlineShape="380.40,363.60 380.40,376.40 376.40,380.40 378.90,380.40 380.40,378.90 380.40,376.40 376.40,380.40 376.40,359.60 376.51,360.82 376.84,361.82 377.40,362.60 378.18,363.16 379.18,363.49"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="363.60,361.60 376.40,361.60" outlineShape="363.60,359.60 376.40,359.60 380.40,363.60 380.40,361.10 378.90,359.60 376.40,359.60 380.40,363.60 359.60,363.60 360.82,363.49 361.82,363.16 362.60,362.60 363.16,361.82 363.49,360.82"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="361.60,376.40 361.60,363.60" outlineShape="359.60,376.40 359.60,363.60 363.60,359.60 361.10,359.60 359.60,361.10 359.60,363.60 363.60,359.60 363.60,380.40 363.49,379.18 363.16,378.18 362.60,377.40 361.82,376.84 360.82,376.51"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="359.60,376.40 359.60,378.90 361.10,380.40 363.60,380.40 363.49,379.18 363.16,378.18 362.60,377.40 361.82,376.84 360.82,376.51"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="376.40,380.40 378.90,380.40 380.40,378.90 380.40,376.40 379.18,376.51 378.18,376.84 377.40,377.40 376.84,378.18 376.51,379.18"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="380.40,363.60 380.40,361.10 378.90,359.60 376.40,359.60 376.51,360.82 376.84,361.82 377.40,362.60 378.18,363.16 379.18,363.49"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="363.60,359.60 361.10,359.60 359.60,361.10 359.60,363.60 360.82,363.49 361.82,363.16 362.60,362.60 363.16,361.82 363.49,360.82"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="365.20,490.40 364.85,487.95 363.80,486.20 363.60,486.08"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="365.20,490.40 365.20,469.60"/>
        <lane id=":C3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="368.40,490.40 368.40,469.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="368.40,490.40 369.11,485.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.60,486.08 362.05,485.15 359.60,484.80"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="369.11,485.44 369.15,485.15 371.40,481.40 375.15,479.15 380.40,478.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="380.40,484.80 377.95,485.15 376.20,486.20 376.08,486.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,484.80 359.60,484.80"/>
        <lane id=":C3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,481.60 359.60,481.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="380.40,481.60 375.44,480.89"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.08,486.40 375.15,487.95 374.80,490.40"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="375.44,480.89 375.15,480.85 371.40,478.60 369.15,474.85 368.40,469.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="374.80,469.60 375.15,472.05 376.20,473.80 376.40,473.92"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="374.80,469.60 374.80,490.40"/>
        <lane id=":C3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="371.60,469.60 371.60,490.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="371.60,469.60 370.89,474.56"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.40,473.92 377.95,474.85 380.40,475.20"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="370.89,474.56 370.85,474.85 368.60,478.60 364.85,480.85 359.60,481.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="359.60,475.20 362.05,474.85 363.80,473.80 363.92,473.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,475.20 380.40,475.20"/>
        <lane id=":C3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,478.40 380.40,478.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="359.60,478.40 364.56,479.11"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.92,473.60 364.85,472.05 365.20,469.60"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="364.56,479.11 364.85,479.15 368.60,481.40 370.85,485.15 371.60,490.40"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3C4 C4C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="376.40,488.40 363.60,488.40" outlineShape="376.40,490.40 363.60,490.40 359.60,486.40 359.60,488.90 361.10,490.40 363.60,490.40 359.60,486.40 380.40,486.40 379.18,486.51 378.18,486.84 377.40,487.40 376.84,488.18 376.51,489.18"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="378.40,473.60 378.40,486.40" outlineShape="380.40,473.60 380.40,486.40 376.40,490.40 378.90,490.40 380.40,488.90 380.40,486.40 376.40,490.40 376.40,469.60 376.51,470.82 376.84,471.82 377.40,472.60 378.18,473.16 379.18,473.49"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="363.60,471.60 376.40,471.60" outlineShape="363.60,469.60 376.40,469.60 380.40,473.60 380.40,471.10 378.90,469.60 376.40,469.60 380.40,473.60 359.60,473.60 360.82,473.49 361.82,473.16 362.60,472.60 363.16,471.82 363.49,470.82"/>
    </edge>
    <edge id=":C3_c3" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="361.60,486.40 361.60,473.60" outlineShape="359.60,486.40 359.60,473.60 363.60,469.60 361.10,469.60 359.60,471.10 359.60,473.60 363.60,469.60 363.60,490.40 363.49,489.18 363.16,488.18 362.60,487.40 361.82,486.84 360.82,486.51"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="359.60,486.40 359.60,488.90 361.10,490.40 363.60,490.40 363.49,489.18 363.16,488.18 362.60,487.40 361.82,486.84 360.82,486.51"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="376.40,490.40 378.90,490.40 380.40,488.90 380.40,486.40 379.18,486.51 378.18,486.84 377.40,487.40 376.84,488.18 376.51,489.18"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="380.40,473.60 380.40,471.10 378.90,469.60 376.40,469.60 376.51,470.82 376.84,471.82 377.40,472.60 378.18,473.16 379.18,473.49"/>
    </edge>
    <edge id=":C3_w3" function="walkingarea">
        <lane id=":C3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="363.60,469.60 361.10,469.60 359.60,471.10 359.60,473.60 360.82,473.49 361.82,473.16 362.60,472.60 363.16,471.82 363.49,470.82"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="365.20,600.40 364.85,597.95 363.80,596.20 363.60,596.08"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="365.20,600.40 365.20,579.60"/>
        <lane id=":C4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="368.40,600.40 368.40,579.60"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="368.40,600.40 369.11,595.44"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.60,596.08 362.05,595.15 359.60,594.80"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="369.11,595.44 369.15,595.15 371.40,591.40 375.15,589.15 380.40,588.40"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="380.40,594.80 377.95,595.15 376.20,596.20 376.08,596.40"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,594.80 359.60,594.80"/>
        <lane id=":C4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,591.60 359.60,591.60"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="380.40,591.60 375.44,590.89"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.08,596.40 375.15,597.95 374.80,600.40"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="375.44,590.89 375.15,590.85 371.40,588.60 369.15,584.85 368.40,579.60"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="374.80,579.60 375.15,582.05 376.20,583.80 376.40,583.92"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="374.80,579.60 374.80,600.40"/>
        <lane id=":C4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="371.60,579.60 371.60,600.40"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="371.60,579.60 370.89,584.56"/>
    </edge>
    <edge id=":C4_20" function="internal">
        <lane id=":C4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.40,583.92 377.95,584.85 380.40,585.20"/>
    </edge>
    <edge id=":C4_21" function="internal">
        <lane id=":C4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="370.89,584.56 370.85,584.85 368.60,588.60 364.85,590.85 359.60,591.60"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="359.60,585.20 362.05,584.85 363.80,583.80 363.92,583.60"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,585.20 380.40,585.20"/>
        <lane id=":C4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,588.40 380.40,588.40"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="359.60,588.40 364.56,589.11"/>
    </edge>
    <edge id=":C4_22" function="internal">
        <lane id=":C4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.92,583.60 364.85,582.05 365.20,579.60"/>
    </edge>
    <edge id=":C4_23" function="internal">
        <lane id=":C4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="364.56,589.11 364.85,589.15 368.60,591.40 370.85,595.15 371.60,600.40"/>
    </edge>
    <edge id=":C4_c0" function="crossing" crossingEdges="C4C5 C5C4">
        <lane id=":C4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="376.40,598.40 363.60,598.40" outlineShape="376.40,600.40 363.60,600.40 359.60,596.40 359.60,598.90 361.10,600.40 363.60,600.40 359.60,596.40 380.40,596.40 379.18,596.51 378.18,596.84 377.40,597.40 376.84,598.18 376.51,599.18"/>
    </edge>
    <edge id=":C4_c1" function="crossing" crossingEdges="C4D4 D4C4">
        <lane id=":C4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="378.40,583.60 378.40,596.40" outlineShape="380.40,583.60 380.40,596.40 376.40,600.40 378.90,600.40 380.40,598.90 380.40,596.40 376.40,600.40 376.40,579.60 376.51,580.82 376.84,581.82 377.40,582.60 378.18,583.16 379.18,583.49"/>
    </edge>
    <edge id=":C4_c2" function="crossing" crossingEdges="C4C3 C3C4">
        <lane id=":C4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="363.60,581.60 376.40,581.60" outlineShape="363.60,579.60 376.40,579.60 380.40,583.60 380.40,581.10 378.90,579.60 376.40,579.60 380.40,583.60 359.60,583.60 360.82,583.49 361.82,583.16 362.60,582.60 363.16,581.82 363.49,580.82"/>
    </edge>
    <edge id=":C4_c3" function="crossing" crossingEdges="C4B4 B4C4">
        <lane id=":C4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="361.60,596.40 361.60,583.60" outlineShape="359.60,596.40 359.60,583.60 363.60,579.60 361.10,579.60 359.60,581.10 359.60,583.60 363.60,579.60 363.60,600.40 363.49,599.18 363.16,598.18 362.60,597.40 361.82,596.84 360.82,596.51"/>
    </edge>
    <edge id=":C4_w0" function="walkingarea">
        <lane id=":C4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="359.60,596.40 359.60,598.90 361.10,600.40 363.60,600.40 363.49,599.18 363.16,598.18 362.60,597.40 361.82,596.84 360.82,596.51"/>
    </edge>
    <edge id=":C4_w1" function="walkingarea">
        <lane id=":C4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="376.40,600.40 378.90,600.40 380.40,598.90 380.40,596.40 379.18,596.51 378.18,596.84 377.40,597.40 376.84,598.18 376.51,599.18"/>
    </edge>
    <edge id=":C4_w2" function="walkingarea">
        <lane id=":C4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="380.40,583.60 380.40,581.10 378.90,579.60 376.40,579.60 376.51,580.82 376.84,581.82 377.40,582.60 378.18,583.16 379.18,583.49"/>
    </edge>
    <edge id=":C4_w3" function="walkingarea">
        <lane id=":C4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="363.60,579.60 361.10,579.60 359.60,581.10 359.60,583.60 360.82,583.49 361.82,583.16 362.60,582.60 363.16,581.82 363.49,580.82"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,704.80 359.60,704.80"/>
        <lane id=":C5_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="380.40,701.60 359.60,701.60"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="380.40,701.60 375.44,700.89"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="375.44,700.89 375.15,700.85 371.40,698.60 369.15,694.85 368.40,689.60"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="374.80,689.60 375.15,692.05 376.20,693.80 376.40,693.92"/>
        <lane id=":C5_3_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="371.60,689.60 372.15,693.45 373.80,696.20 376.40,697.76"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="371.60,689.60 370.85,694.85 368.60,698.60 364.85,700.85 363.60,701.03"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="376.40,693.92 377.95,694.85 380.40,695.20"/>
        <lane id=":C5_10_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="376.40,697.76 376.55,697.85 380.40,698.40"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="363.60,701.03 359.60,701.60"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="359.60,695.20 362.05,694.85 363.80,693.80 363.92,693.60"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,695.20 380.40,695.20"/>
        <lane id=":C5_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="359.60,698.40 380.40,698.40"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="363.92,693.60 364.85,692.05 365.20,689.60"/>
    </edge>
    <edge id=":C5_c0" function="crossing" crossingEdges="C5D5 D5C5">
        <lane id=":C5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="378.40,693.60 378.40,706.40" outlineShape="380.40,693.60 380.40,706.40 376.40,706.40 376.40,689.60 376.51,690.82 376.84,691.82 377.40,692.60 378.18,693.16 379.18,693.49"/>
    </edge>
    <edge id=":C5_c1" function="crossing" crossingEdges="C5C4 C4C5">
        <lane id=":C5_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="363.60,691.60 376.40,691.60" outlineShape="363.60,689.60 376.40,689.60 380.40,693.60 380.40,691.10 378.90,689.60 376.40,689.60 380.40,693.60 359.60,693.60 360.82,693.49 361.82,693.16 362.60,692.60 363.16,691.82 363.49,690.82"/>
    </edge>
    <edge id=":C5_c2" function="crossing" crossingEdges="C5B5 B5C5">
        <lane id=":C5_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="361.60,706.40 361.60,693.60" outlineShape="359.60,706.40 359.60,693.60 363.60,689.60 361.10,689.60 359.60,691.10 359.60,693.60 363.60,689.60 363.60,706.40"/>
    </edge>
    <edge id=":C5_w0" function="walkingarea">
        <lane id=":C5_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="363.60,706.40 359.60,706.40 359.60,708.90 380.40,708.90 380.40,706.40 376.40,706.40"/>
    </edge>
    <edge id=":C5_w1" function="walkingarea">
        <lane id=":C5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="380.40,693.60 380.40,691.10 378.90,689.60 376.40,689.60 376.51,690.82 376.84,691.82 377.40,692.60 378.18,693.16 379.18,693.49"/>
    </edge>
    <edge id=":C5_w2" function="walkingarea">
        <lane id=":C5_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="363.60,689.60 361.10,689.60 359.60,691.10 359.60,693.60 360.82,693.49 361.82,693.16 362.60,692.60 363.16,691.82 363.49,690.82"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="475.20,160.40 474.85,157.95 473.80,156.20 473.60,156.08"/>
        <lane id=":D0_0_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="478.40,160.40 477.85,156.55 476.20,153.80 473.60,152.24"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="478.40,160.40 479.15,155.15 481.40,151.40 485.15,149.15 486.40,148.97"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.60,156.08 472.05,155.15 469.60,154.80"/>
        <lane id=":D0_9_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="473.60,152.24 473.45,152.15 469.60,151.60"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="486.40,148.97 490.40,148.40"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="490.40,154.80 487.95,155.15 486.20,156.20 486.08,156.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,154.80 469.60,154.80"/>
        <lane id=":D0_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,151.60 469.60,151.60"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.08,156.40 485.15,157.95 484.80,160.40"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,145.20 490.40,145.20"/>
        <lane id=":D0_6_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,148.40 490.40,148.40"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="469.60,148.40 474.56,149.11"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="474.56,149.11 474.85,149.15 478.60,151.40 480.85,155.15 481.60,160.40"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="486.40,158.40 473.60,158.40" outlineShape="486.40,160.40 473.60,160.40 469.60,156.40 469.60,158.90 471.10,160.40 473.60,160.40 469.60,156.40 490.40,156.40 489.18,156.51 488.18,156.84 487.40,157.40 486.84,158.18 486.51,159.18"/>
    </edge>
    <edge id=":D0_c1" function="crossing" crossingEdges="D0E0 E0D0">
        <lane id=":D0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="488.40,143.60 488.40,156.40" outlineShape="490.40,143.50 490.40,156.50 486.40,160.40 488.90,160.40 490.40,158.90 490.40,156.40 486.40,160.40 486.40,143.60"/>
    </edge>
    <edge id=":D0_c2" function="crossing" crossingEdges="D0C0 C0D0">
        <lane id=":D0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="471.60,156.40 471.60,143.60" outlineShape="469.60,156.50 469.60,143.50 473.60,143.60 473.60,160.40 473.49,159.18 473.16,158.18 472.60,157.40 471.82,156.84 470.82,156.51"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="469.60,156.40 469.60,158.90 471.10,160.40 473.60,160.40 473.49,159.18 473.16,158.18 472.60,157.40 471.82,156.84 470.82,156.51"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="486.40,160.40 488.90,160.40 490.40,158.90 490.40,156.40 489.18,156.51 488.18,156.84 487.40,157.40 486.84,158.18 486.51,159.18"/>
    </edge>
    <edge id=":D0_w2" function="walkingarea">
        <lane id=":D0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="486.40,143.60 490.40,143.60 490.40,141.10 469.60,141.10 469.60,143.60 473.60,143.60"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="475.20,270.40 474.85,267.95 473.80,266.20 473.60,266.08"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="475.20,270.40 475.20,249.60"/>
        <lane id=":D1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="478.40,270.40 478.40,249.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="478.40,270.40 479.11,265.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.60,266.08 472.05,265.15 469.60,264.80"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="479.11,265.44 479.15,265.15 481.40,261.40 485.15,259.15 490.40,258.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="490.40,264.80 487.95,265.15 486.20,266.20 486.08,266.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,264.80 469.60,264.80"/>
        <lane id=":D1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,261.60 469.60,261.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="490.40,261.60 485.44,260.89"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.08,266.40 485.15,267.95 484.80,270.40"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="485.44,260.89 485.15,260.85 481.40,258.60 479.15,254.85 478.40,249.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="484.80,249.60 485.15,252.05 486.20,253.80 486.40,253.92"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="484.80,249.60 484.80,270.40"/>
        <lane id=":D1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="481.60,249.60 481.60,270.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="481.60,249.60 480.89,254.56"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.40,253.92 487.95,254.85 490.40,255.20"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="480.89,254.56 480.85,254.85 478.60,258.60 474.85,260.85 469.60,261.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="469.60,255.20 472.05,254.85 473.80,253.80 473.92,253.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,255.20 490.40,255.20"/>
        <lane id=":D1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,258.40 490.40,258.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="469.60,258.40 474.56,259.11"/>
    </edge>
    <edge id=":D1_22" function="internal">
        <lane id=":D1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.92,253.60 474.85,252.05 475.20,249.60"/>
    </edge>
    <edge id=":D1_23" function="internal">
        <lane id=":D1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="474.56,259.11 474.85,259.15 478.60,261.40 480.85,265.15 481.60,270.40"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="486.40,268.40 473.60,268.40" outlineShape="486.40,270.40 473.60,270.40 469.60,266.40 469.60,268.90 471.10,270.40 473.60,270.40 469.60,266.40 490.40,266.40 489.18,266.51 488.18,266.84 487.40,267.40 486.84,268.18 486.51,269.18"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1E1 E1D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="488.40,253.60 488.40,266.40" outlineShape="490.40,253.50 490.40,266.40 486.40,270.40 488.90,270.40 490.40,268.90 490.40,266.40 486.40,270.40 486.40,249.60 486.51,250.82 486.84,251.82 487.40,252.60 488.18,253.16 489.18,253.49"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="473.60,251.60 486.40,251.60" outlineShape="473.60,249.60 486.40,249.60 490.40,253.60 490.40,251.10 488.90,249.60 486.40,249.60 490.40,253.60 469.60,253.60 470.82,253.49 471.82,253.16 472.60,252.60 473.16,251.82 473.49,250.82"/>
    </edge>
    <edge id=":D1_c3" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="471.60,266.40 471.60,253.60" outlineShape="469.60,266.40 469.60,253.50 473.60,249.60 471.10,249.60 469.60,251.10 469.60,253.60 473.60,249.60 473.60,270.40 473.49,269.18 473.16,268.18 472.60,267.40 471.82,266.84 470.82,266.51"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="469.60,266.40 469.60,268.90 471.10,270.40 473.60,270.40 473.49,269.18 473.16,268.18 472.60,267.40 471.82,266.84 470.82,266.51"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="486.40,270.40 488.90,270.40 490.40,268.90 490.40,266.40 489.18,266.51 488.18,266.84 487.40,267.40 486.84,268.18 486.51,269.18"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="490.40,253.60 490.40,251.10 488.90,249.60 486.40,249.60 486.51,250.82 486.84,251.82 487.40,252.60 488.18,253.16 489.18,253.49"/>
    </edge>
    <edge id=":D1_w3" function="walkingarea">
        <lane id=":D1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="473.60,249.60 471.10,249.60 469.60,251.10 469.60,253.60 470.82,253.49 471.82,253.16 472.60,252.60 473.16,251.82 473.49,250.82"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="475.20,380.40 474.85,377.95 473.80,376.20 473.60,376.08"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="475.20,380.40 475.20,359.60"/>
        <lane id=":D2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="478.40,380.40 478.40,359.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="478.40,380.40 479.11,375.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.60,376.08 472.05,375.15 469.60,374.80"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="479.11,375.44 479.15,375.15 481.40,371.40 485.15,369.15 490.40,368.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="490.40,374.80 487.95,375.15 486.20,376.20 486.08,376.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,374.80 469.60,374.80"/>
        <lane id=":D2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,371.60 469.60,371.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="490.40,371.60 485.44,370.89"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.08,376.40 485.15,377.95 484.80,380.40"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="485.44,370.89 485.15,370.85 481.40,368.60 479.15,364.85 478.40,359.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="484.80,359.60 485.15,362.05 486.20,363.80 486.40,363.92"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="484.80,359.60 484.80,380.40"/>
        <lane id=":D2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="481.60,359.60 481.60,380.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="481.60,359.60 480.89,364.56"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.40,363.92 487.95,364.85 490.40,365.20"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="480.89,364.56 480.85,364.85 478.60,368.60 474.85,370.85 469.60,371.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="469.60,365.20 472.05,364.85 473.80,363.80 473.92,363.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,365.20 490.40,365.20"/>
        <lane id=":D2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,368.40 490.40,368.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="469.60,368.40 474.56,369.11"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.92,363.60 474.85,362.05 475.20,359.60"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="474.56,369.11 474.85,369.15 478.60,371.40 480.85,375.15 481.60,380.40"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="486.40,378.40 473.60,378.40" outlineShape="486.40,380.40 473.60,380.40 469.60,376.40 469.60,378.90 471.10,380.40 473.60,380.40 469.60,376.40 490.40,376.40 489.18,376.51 488.18,376.84 487.40,377.40 486.84,378.18 486.51,379.18"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2E2 E2D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="488.40,363.60 488.40,376.40" outlineShape="490.40,363.60 490.40,376.40 486.40,380.40 488.90,380.40 490.40,378.90 490.40,376.40 486.40,380.40 486.40,359.60 486.51,360.82 486.84,361.82 487.40,362.60 488.18,363.16 489.18,363.49"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="473.60,361.60 486.40,361.60" outlineShape="473.60,359.60 486.40,359.60 490.40,363.60 490.40,361.10 488.90,359.60 486.40,359.60 490.40,363.60 469.60,363.60 470.82,363.49 471.82,363.16 472.60,362.60 473.16,361.82 473.49,360.82"/>
    </edge>
    <edge id=":D2_c3" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="471.60,376.40 471.60,363.60" outlineShape="469.60,376.40 469.60,363.60 473.60,359.60 471.10,359.60 469.60,361.10 469.60,363.60 473.60,359.60 473.60,380.40 473.49,379.18 473.16,378.18 472.60,377.40 471.82,376.84 470.82,376.51"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="469.60,376.40 469.60,378.90 471.10,380.40 473.60,380.40 473.49,379.18 473.16,378.18 472.60,377.40 471.82,376.84 470.82,376.51"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="486.40,380.40 488.90,380.40 490.40,378.90 490.40,376.40 489.18,376.51 488.18,376.84 487.40,377.40 486.84,378.18 486.51,379.18"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="490.40,363.60 490.40,361.10 488.90,359.60 486.40,359.60 486.51,360.82 486.84,361.82 487.40,362.60 488.18,363.16 489.18,363.49"/>
    </edge>
    <edge id=":D2_w3" function="walkingarea">
        <lane id=":D2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="473.60,359.60 471.10,359.60 469.60,361.10 469.60,363.60 470.82,363.49 471.82,363.16 472.60,362.60 473.16,361.82 473.49,360.82"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="475.20,490.40 474.85,487.95 473.80,486.20 473.60,486.08"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="475.20,490.40 475.20,469.60"/>
        <lane id=":D3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="478.40,490.40 478.40,469.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="478.40,490.40 479.11,485.44"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.60,486.08 472.05,485.15 469.60,484.80"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="479.11,485.44 479.15,485.15 481.40,481.40 485.15,479.15 490.40,478.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="490.40,484.80 487.95,485.15 486.20,486.20 486.08,486.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,484.80 469.60,484.80"/>
        <lane id=":D3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,481.60 469.60,481.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="490.40,481.60 485.44,480.89"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.08,486.40 485.15,487.95 484.80,490.40"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="485.44,480.89 485.15,480.85 481.40,478.60 479.15,474.85 478.40,469.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="484.80,469.60 485.15,472.05 486.20,473.80 486.40,473.92"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="484.80,469.60 484.80,490.40"/>
        <lane id=":D3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="481.60,469.60 481.60,490.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="481.60,469.60 480.89,474.56"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.40,473.92 487.95,474.85 490.40,475.20"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="480.89,474.56 480.85,474.85 478.60,478.60 474.85,480.85 469.60,481.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="469.60,475.20 472.05,474.85 473.80,473.80 473.92,473.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,475.20 490.40,475.20"/>
        <lane id=":D3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,478.40 490.40,478.40"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="469.60,478.40 474.56,479.11"/>
    </edge>
    <edge id=":D3_22" function="internal">
        <lane id=":D3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.92,473.60 474.85,472.05 475.20,469.60"/>
    </edge>
    <edge id=":D3_23" function="internal">
        <lane id=":D3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="474.56,479.11 474.85,479.15 478.60,481.40 480.85,485.15 481.60,490.40"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3D4 D4D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="486.40,488.40 473.60,488.40" outlineShape="486.40,490.40 473.60,490.40 469.60,486.40 469.60,488.90 471.10,490.40 473.60,490.40 469.60,486.40 490.40,486.40 489.18,486.51 488.18,486.84 487.40,487.40 486.84,488.18 486.51,489.18"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3E3 E3D3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="488.40,473.60 488.40,486.40" outlineShape="490.40,473.60 490.40,486.40 486.40,490.40 488.90,490.40 490.40,488.90 490.40,486.40 486.40,490.40 486.40,469.60 486.51,470.82 486.84,471.82 487.40,472.60 488.18,473.16 489.18,473.49"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="473.60,471.60 486.40,471.60" outlineShape="473.60,469.60 486.40,469.60 490.40,473.60 490.40,471.10 488.90,469.60 486.40,469.60 490.40,473.60 469.60,473.60 470.82,473.49 471.82,473.16 472.60,472.60 473.16,471.82 473.49,470.82"/>
    </edge>
    <edge id=":D3_c3" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="471.60,486.40 471.60,473.60" outlineShape="469.60,486.40 469.60,473.60 473.60,469.60 471.10,469.60 469.60,471.10 469.60,473.60 473.60,469.60 473.60,490.40 473.49,489.18 473.16,488.18 472.60,487.40 471.82,486.84 470.82,486.51"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="469.60,486.40 469.60,488.90 471.10,490.40 473.60,490.40 473.49,489.18 473.16,488.18 472.60,487.40 471.82,486.84 470.82,486.51"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="486.40,490.40 488.90,490.40 490.40,488.90 490.40,486.40 489.18,486.51 488.18,486.84 487.40,487.40 486.84,488.18 486.51,489.18"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="490.40,473.60 490.40,471.10 488.90,469.60 486.40,469.60 486.51,470.82 486.84,471.82 487.40,472.60 488.18,473.16 489.18,473.49"/>
    </edge>
    <edge id=":D3_w3" function="walkingarea">
        <lane id=":D3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="473.60,469.60 471.10,469.60 469.60,471.10 469.60,473.60 470.82,473.49 471.82,473.16 472.60,472.60 473.16,471.82 473.49,470.82"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="475.20,600.40 474.85,597.95 473.80,596.20 473.60,596.08"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="475.20,600.40 475.20,579.60"/>
        <lane id=":D4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="478.40,600.40 478.40,579.60"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="478.40,600.40 479.11,595.44"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.60,596.08 472.05,595.15 469.60,594.80"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="479.11,595.44 479.15,595.15 481.40,591.40 485.15,589.15 490.40,588.40"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="490.40,594.80 487.95,595.15 486.20,596.20 486.08,596.40"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,594.80 469.60,594.80"/>
        <lane id=":D4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,591.60 469.60,591.60"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="490.40,591.60 485.44,590.89"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.08,596.40 485.15,597.95 484.80,600.40"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="485.44,590.89 485.15,590.85 481.40,588.60 479.15,584.85 478.40,579.60"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="484.80,579.60 485.15,582.05 486.20,583.80 486.40,583.92"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="484.80,579.60 484.80,600.40"/>
        <lane id=":D4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="481.60,579.60 481.60,600.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="481.60,579.60 480.89,584.56"/>
    </edge>
    <edge id=":D4_20" function="internal">
        <lane id=":D4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.40,583.92 487.95,584.85 490.40,585.20"/>
    </edge>
    <edge id=":D4_21" function="internal">
        <lane id=":D4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="480.89,584.56 480.85,584.85 478.60,588.60 474.85,590.85 469.60,591.60"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="469.60,585.20 472.05,584.85 473.80,583.80 473.92,583.60"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,585.20 490.40,585.20"/>
        <lane id=":D4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,588.40 490.40,588.40"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="469.60,588.40 474.56,589.11"/>
    </edge>
    <edge id=":D4_22" function="internal">
        <lane id=":D4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.92,583.60 474.85,582.05 475.20,579.60"/>
    </edge>
    <edge id=":D4_23" function="internal">
        <lane id=":D4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="474.56,589.11 474.85,589.15 478.60,591.40 480.85,595.15 481.60,600.40"/>
    </edge>
    <edge id=":D4_c0" function="crossing" crossingEdges="D4D5 D5D4">
        <lane id=":D4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="486.40,598.40 473.60,598.40" outlineShape="486.40,600.40 473.60,600.40 469.60,596.40 469.60,598.90 471.10,600.40 473.60,600.40 469.60,596.40 490.40,596.40 489.18,596.51 488.18,596.84 487.40,597.40 486.84,598.18 486.51,599.18"/>
    </edge>
    <edge id=":D4_c1" function="crossing" crossingEdges="D4E4 E4D4">
        <lane id=":D4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="488.40,583.60 488.40,596.40" outlineShape="490.40,583.60 490.40,596.40 486.40,600.40 488.90,600.40 490.40,598.90 490.40,596.40 486.40,600.40 486.40,579.60 486.51,580.82 486.84,581.82 487.40,582.60 488.18,583.16 489.18,583.49"/>
    </edge>
    <edge id=":D4_c2" function="crossing" crossingEdges="D4D3 D3D4">
        <lane id=":D4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="473.60,581.60 486.40,581.60" outlineShape="473.60,579.60 486.40,579.60 490.40,583.60 490.40,581.10 488.90,579.60 486.40,579.60 490.40,583.60 469.60,583.60 470.82,583.49 471.82,583.16 472.60,582.60 473.16,581.82 473.49,580.82"/>
    </edge>
    <edge id=":D4_c3" function="crossing" crossingEdges="D4C4 C4D4">
        <lane id=":D4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="471.60,596.40 471.60,583.60" outlineShape="469.60,596.40 469.60,583.60 473.60,579.60 471.10,579.60 469.60,581.10 469.60,583.60 473.60,579.60 473.60,600.40 473.49,599.18 473.16,598.18 472.60,597.40 471.82,596.84 470.82,596.51"/>
    </edge>
    <edge id=":D4_w0" function="walkingarea">
        <lane id=":D4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="469.60,596.40 469.60,598.90 471.10,600.40 473.60,600.40 473.49,599.18 473.16,598.18 472.60,597.40 471.82,596.84 470.82,596.51"/>
    </edge>
    <edge id=":D4_w1" function="walkingarea">
        <lane id=":D4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="486.40,600.40 488.90,600.40 490.40,598.90 490.40,596.40 489.18,596.51 488.18,596.84 487.40,597.40 486.84,598.18 486.51,599.18"/>
    </edge>
    <edge id=":D4_w2" function="walkingarea">
        <lane id=":D4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="490.40,583.60 490.40,581.10 488.90,579.60 486.40,579.60 486.51,580.82 486.84,581.82 487.40,582.60 488.18,583.16 489.18,583.49"/>
    </edge>
    <edge id=":D4_w3" function="walkingarea">
        <lane id=":D4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="473.60,579.60 471.10,579.60 469.60,581.10 469.60,583.60 470.82,583.49 471.82,583.16 472.60,582.60 473.16,581.82 473.49,580.82"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,704.80 469.60,704.80"/>
        <lane id=":D5_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="490.40,701.60 469.60,701.60"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="490.40,701.60 485.44,700.89"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="485.44,700.89 485.15,700.85 481.40,698.60 479.15,694.85 478.40,689.60"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="484.80,689.60 485.15,692.05 486.20,693.80 486.40,693.92"/>
        <lane id=":D5_3_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="481.60,689.60 482.15,693.45 483.80,696.20 486.40,697.76"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="481.60,689.60 480.85,694.85 478.60,698.60 474.85,700.85 473.60,701.03"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="486.40,693.92 487.95,694.85 490.40,695.20"/>
        <lane id=":D5_10_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="486.40,697.76 486.55,697.85 490.40,698.40"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="473.60,701.03 469.60,701.60"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="469.60,695.20 472.05,694.85 473.80,693.80 473.92,693.60"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,695.20 490.40,695.20"/>
        <lane id=":D5_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="469.60,698.40 490.40,698.40"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="473.92,693.60 474.85,692.05 475.20,689.60"/>
    </edge>
    <edge id=":D5_c0" function="crossing" crossingEdges="D5E5 E5D5">
        <lane id=":D5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="488.40,693.60 488.40,706.40" outlineShape="490.40,693.60 490.40,706.40 486.40,706.40 486.40,689.60 486.51,690.82 486.84,691.82 487.40,692.60 488.18,693.16 489.18,693.49"/>
    </edge>
    <edge id=":D5_c1" function="crossing" crossingEdges="D5D4 D4D5">
        <lane id=":D5_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="473.60,691.60 486.40,691.60" outlineShape="473.60,689.60 486.40,689.60 490.40,693.60 490.40,691.10 488.90,689.60 486.40,689.60 490.40,693.60 469.60,693.60 470.82,693.49 471.82,693.16 472.60,692.60 473.16,691.82 473.49,690.82"/>
    </edge>
    <edge id=":D5_c2" function="crossing" crossingEdges="D5C5 C5D5">
        <lane id=":D5_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="471.60,706.40 471.60,693.60" outlineShape="469.60,706.40 469.60,693.60 473.60,689.60 471.10,689.60 469.60,691.10 469.60,693.60 473.60,689.60 473.60,706.40"/>
    </edge>
    <edge id=":D5_w0" function="walkingarea">
        <lane id=":D5_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="473.60,706.40 469.60,706.40 469.60,708.90 490.40,708.90 490.40,706.40 486.40,706.40"/>
    </edge>
    <edge id=":D5_w1" function="walkingarea">
        <lane id=":D5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="490.40,693.60 490.40,691.10 488.90,689.60 486.40,689.60 486.51,690.82 486.84,691.82 487.40,692.60 488.18,693.16 489.18,693.49"/>
    </edge>
    <edge id=":D5_w2" function="walkingarea">
        <lane id=":D5_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="473.60,689.60 471.10,689.60 469.60,691.10 469.60,693.60 470.82,693.49 471.82,693.16 472.60,692.60 473.16,691.82 473.49,690.82"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="585.20,160.40 584.85,157.95 583.80,156.20 583.60,156.08"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="585.20,160.40 585.20,139.60"/>
        <lane id=":E0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="588.40,160.40 588.40,139.60"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="588.40,160.40 589.11,155.44"/>
    </edge>
    <edge id=":E0_16" function="internal">
        <lane id=":E0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.60,156.08 582.05,155.15 579.60,154.80"/>
    </edge>
    <edge id=":E0_17" function="internal">
        <lane id=":E0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="589.11,155.44 589.15,155.15 591.40,151.40 595.15,149.15 600.40,148.40"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="600.40,154.80 597.95,155.15 596.20,156.20 596.08,156.40"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,154.80 579.60,154.80"/>
        <lane id=":E0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,151.60 579.60,151.60"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="600.40,151.60 595.44,150.89"/>
    </edge>
    <edge id=":E0_18" function="internal">
        <lane id=":E0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.08,156.40 595.15,157.95 594.80,160.40"/>
    </edge>
    <edge id=":E0_19" function="internal">
        <lane id=":E0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="595.44,150.89 595.15,150.85 591.40,148.60 589.15,144.85 588.40,139.60"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="594.80,139.60 595.15,142.05 596.20,143.80 596.40,143.92"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="594.80,139.60 594.80,160.40"/>
        <lane id=":E0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="591.60,139.60 591.60,160.40"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="591.60,139.60 590.89,144.56"/>
    </edge>
    <edge id=":E0_20" function="internal">
        <lane id=":E0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.40,143.92 597.95,144.85 600.40,145.20"/>
    </edge>
    <edge id=":E0_21" function="internal">
        <lane id=":E0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="590.89,144.56 590.85,144.85 588.60,148.60 584.85,150.85 579.60,151.60"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="579.60,145.20 582.05,144.85 583.80,143.80 583.92,143.60"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,145.20 600.40,145.20"/>
        <lane id=":E0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,148.40 600.40,148.40"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="579.60,148.40 584.56,149.11"/>
    </edge>
    <edge id=":E0_22" function="internal">
        <lane id=":E0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.92,143.60 584.85,142.05 585.20,139.60"/>
    </edge>
    <edge id=":E0_23" function="internal">
        <lane id=":E0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="584.56,149.11 584.85,149.15 588.60,151.40 590.85,155.15 591.60,160.40"/>
    </edge>
    <edge id=":E0_c0" function="crossing" crossingEdges="E0E1 E1E0">
        <lane id=":E0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="596.40,158.40 583.60,158.40" outlineShape="596.40,160.40 583.60,160.40 579.60,156.40 579.60,158.90 581.10,160.40 583.60,160.40 579.60,156.40 600.40,156.40 599.18,156.51 598.18,156.84 597.40,157.40 596.84,158.18 596.51,159.18"/>
    </edge>
    <edge id=":E0_c1" function="crossing" crossingEdges="E0F0 F0E0">
        <lane id=":E0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="598.40,143.60 598.40,156.40" outlineShape="600.40,143.50 600.40,156.50 596.40,160.40 598.90,160.40 600.40,158.90 600.40,156.40 596.40,160.40 596.40,139.60 596.51,140.82 596.84,141.82 597.40,142.60 598.18,143.16 599.18,143.49"/>
    </edge>
    <edge id=":E0_c2" function="crossing" crossingEdges="E0RS4 RS4E0">
        <lane id=":E0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="583.60,141.60 596.40,141.60" outlineShape="583.60,139.60 596.40,139.60 600.40,143.60 600.40,141.10 598.90,139.60 596.40,139.60 600.40,143.60 579.60,143.60 580.82,143.49 581.82,143.16 582.60,142.60 583.16,141.82 583.49,140.82"/>
    </edge>
    <edge id=":E0_c3" function="crossing" crossingEdges="E0D0 D0E0">
        <lane id=":E0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="581.60,156.40 581.60,143.60" outlineShape="579.60,156.50 579.60,143.50 583.60,139.60 581.10,139.60 579.60,141.10 579.60,143.60 583.60,139.60 583.60,160.40 583.49,159.18 583.16,158.18 582.60,157.40 581.82,156.84 580.82,156.51"/>
    </edge>
    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="579.60,156.40 579.60,158.90 581.10,160.40 583.60,160.40 583.49,159.18 583.16,158.18 582.60,157.40 581.82,156.84 580.82,156.51"/>
    </edge>
    <edge id=":E0_w1" function="walkingarea">
        <lane id=":E0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="596.40,160.40 598.90,160.40 600.40,158.90 600.40,156.40 599.18,156.51 598.18,156.84 597.40,157.40 596.84,158.18 596.51,159.18"/>
    </edge>
    <edge id=":E0_w2" function="walkingarea">
        <lane id=":E0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="600.40,143.60 600.40,141.10 598.90,139.60 596.40,139.60 596.51,140.82 596.84,141.82 597.40,142.60 598.18,143.16 599.18,143.49"/>
    </edge>
    <edge id=":E0_w3" function="walkingarea">
        <lane id=":E0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="583.60,139.60 581.10,139.60 579.60,141.10 579.60,143.60 580.82,143.49 581.82,143.16 582.60,142.60 583.16,141.82 583.49,140.82"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="585.20,270.40 584.85,267.95 583.80,266.20 583.60,266.08"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="585.20,270.40 585.20,249.60"/>
        <lane id=":E1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="588.40,270.40 588.40,249.60"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="588.40,270.40 589.11,265.44"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.60,266.08 582.05,265.15 579.60,264.80"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="589.11,265.44 589.15,265.15 591.40,261.40 595.15,259.15 600.40,258.40"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="600.40,264.80 597.95,265.15 596.20,266.20 596.08,266.40"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,264.80 579.60,264.80"/>
        <lane id=":E1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,261.60 579.60,261.60"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="600.40,261.60 595.44,260.89"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.08,266.40 595.15,267.95 594.80,270.40"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="595.44,260.89 595.15,260.85 591.40,258.60 589.15,254.85 588.40,249.60"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="594.80,249.60 595.15,252.05 596.20,253.80 596.40,253.92"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="594.80,249.60 594.80,270.40"/>
        <lane id=":E1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="591.60,249.60 591.60,270.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="591.60,249.60 590.89,254.56"/>
    </edge>
    <edge id=":E1_20" function="internal">
        <lane id=":E1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.40,253.92 597.95,254.85 600.40,255.20"/>
    </edge>
    <edge id=":E1_21" function="internal">
        <lane id=":E1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="590.89,254.56 590.85,254.85 588.60,258.60 584.85,260.85 579.60,261.60"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="579.60,255.20 582.05,254.85 583.80,253.80 583.92,253.60"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,255.20 600.40,255.20"/>
        <lane id=":E1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,258.40 600.40,258.40"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="579.60,258.40 584.56,259.11"/>
    </edge>
    <edge id=":E1_22" function="internal">
        <lane id=":E1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.92,253.60 584.85,252.05 585.20,249.60"/>
    </edge>
    <edge id=":E1_23" function="internal">
        <lane id=":E1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="584.56,259.11 584.85,259.15 588.60,261.40 590.85,265.15 591.60,270.40"/>
    </edge>
    <edge id=":E1_c0" function="crossing" crossingEdges="E1E2 E2E1">
        <lane id=":E1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="596.40,268.40 583.60,268.40" outlineShape="596.40,270.40 583.60,270.40 579.60,266.40 579.60,268.90 581.10,270.40 583.60,270.40 579.60,266.40 600.40,266.40 599.18,266.51 598.18,266.84 597.40,267.40 596.84,268.18 596.51,269.18"/>
    </edge>
    <edge id=":E1_c1" function="crossing" crossingEdges="E1F1 F1E1">
        <lane id=":E1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="598.40,253.60 598.40,266.40" outlineShape="600.40,253.50 600.40,266.40 596.40,270.40 598.90,270.40 600.40,268.90 600.40,266.40 596.40,270.40 596.40,249.60 596.51,250.82 596.84,251.82 597.40,252.60 598.18,253.16 599.18,253.49"/>
    </edge>
    <edge id=":E1_c2" function="crossing" crossingEdges="E1E0 E0E1">
        <lane id=":E1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="583.60,251.60 596.40,251.60" outlineShape="583.60,249.60 596.40,249.60 600.40,253.60 600.40,251.10 598.90,249.60 596.40,249.60 600.40,253.60 579.60,253.60 580.82,253.49 581.82,253.16 582.60,252.60 583.16,251.82 583.49,250.82"/>
    </edge>
    <edge id=":E1_c3" function="crossing" crossingEdges="E1D1 D1E1">
        <lane id=":E1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="581.60,266.40 581.60,253.60" outlineShape="579.60,266.40 579.60,253.50 583.60,249.60 581.10,249.60 579.60,251.10 579.60,253.60 583.60,249.60 583.60,270.40 583.49,269.18 583.16,268.18 582.60,267.40 581.82,266.84 580.82,266.51"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="579.60,266.40 579.60,268.90 581.10,270.40 583.60,270.40 583.49,269.18 583.16,268.18 582.60,267.40 581.82,266.84 580.82,266.51"/>
    </edge>
    <edge id=":E1_w1" function="walkingarea">
        <lane id=":E1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="596.40,270.40 598.90,270.40 600.40,268.90 600.40,266.40 599.18,266.51 598.18,266.84 597.40,267.40 596.84,268.18 596.51,269.18"/>
    </edge>
    <edge id=":E1_w2" function="walkingarea">
        <lane id=":E1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="600.40,253.60 600.40,251.10 598.90,249.60 596.40,249.60 596.51,250.82 596.84,251.82 597.40,252.60 598.18,253.16 599.18,253.49"/>
    </edge>
    <edge id=":E1_w3" function="walkingarea">
        <lane id=":E1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="583.60,249.60 581.10,249.60 579.60,251.10 579.60,253.60 580.82,253.49 581.82,253.16 582.60,252.60 583.16,251.82 583.49,250.82"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="585.20,380.40 584.85,377.95 583.80,376.20 583.60,376.08"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="585.20,380.40 585.20,359.60"/>
        <lane id=":E2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="588.40,380.40 588.40,359.60"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="588.40,380.40 589.11,375.44"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.60,376.08 582.05,375.15 579.60,374.80"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="589.11,375.44 589.15,375.15 591.40,371.40 595.15,369.15 600.40,368.40"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="600.40,374.80 597.95,375.15 596.20,376.20 596.08,376.40"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,374.80 579.60,374.80"/>
        <lane id=":E2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,371.60 579.60,371.60"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="600.40,371.60 595.44,370.89"/>
    </edge>
    <edge id=":E2_18" function="internal">
        <lane id=":E2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.08,376.40 595.15,377.95 594.80,380.40"/>
    </edge>
    <edge id=":E2_19" function="internal">
        <lane id=":E2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="595.44,370.89 595.15,370.85 591.40,368.60 589.15,364.85 588.40,359.60"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="594.80,359.60 595.15,362.05 596.20,363.80 596.40,363.92"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="594.80,359.60 594.80,380.40"/>
        <lane id=":E2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="591.60,359.60 591.60,380.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="591.60,359.60 590.89,364.56"/>
    </edge>
    <edge id=":E2_20" function="internal">
        <lane id=":E2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.40,363.92 597.95,364.85 600.40,365.20"/>
    </edge>
    <edge id=":E2_21" function="internal">
        <lane id=":E2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="590.89,364.56 590.85,364.85 588.60,368.60 584.85,370.85 579.60,371.60"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="579.60,365.20 582.05,364.85 583.80,363.80 583.92,363.60"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,365.20 600.40,365.20"/>
        <lane id=":E2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,368.40 600.40,368.40"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="579.60,368.40 584.56,369.11"/>
    </edge>
    <edge id=":E2_22" function="internal">
        <lane id=":E2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.92,363.60 584.85,362.05 585.20,359.60"/>
    </edge>
    <edge id=":E2_23" function="internal">
        <lane id=":E2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="584.56,369.11 584.85,369.15 588.60,371.40 590.85,375.15 591.60,380.40"/>
    </edge>
    <edge id=":E2_c0" function="crossing" crossingEdges="E2E3 E3E2">
        <lane id=":E2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="596.40,378.40 583.60,378.40" outlineShape="596.40,380.40 583.60,380.40 579.60,376.40 579.60,378.90 581.10,380.40 583.60,380.40 579.60,376.40 600.40,376.40 599.18,376.51 598.18,376.84 597.40,377.40 596.84,378.18 596.51,379.18"/>
    </edge>
    <edge id=":E2_c1" function="crossing" crossingEdges="E2F2 F2E2">
        <lane id=":E2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="598.40,363.60 598.40,376.40" outlineShape="600.40,363.60 600.40,376.40 596.40,380.40 598.90,380.40 600.40,378.90 600.40,376.40 596.40,380.40 596.40,359.60 596.51,360.82 596.84,361.82 597.40,362.60 598.18,363.16 599.18,363.49"/>
    </edge>
    <edge id=":E2_c2" function="crossing" crossingEdges="E2E1 E1E2">
        <lane id=":E2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="583.60,361.60 596.40,361.60" outlineShape="583.60,359.60 596.40,359.60 600.40,363.60 600.40,361.10 598.90,359.60 596.40,359.60 600.40,363.60 579.60,363.60 580.82,363.49 581.82,363.16 582.60,362.60 583.16,361.82 583.49,360.82"/>
    </edge>
    <edge id=":E2_c3" function="crossing" crossingEdges="E2D2 D2E2">
        <lane id=":E2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="581.60,376.40 581.60,363.60" outlineShape="579.60,376.40 579.60,363.60 583.60,359.60 581.10,359.60 579.60,361.10 579.60,363.60 583.60,359.60 583.60,380.40 583.49,379.18 583.16,378.18 582.60,377.40 581.82,376.84 580.82,376.51"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="579.60,376.40 579.60,378.90 581.10,380.40 583.60,380.40 583.49,379.18 583.16,378.18 582.60,377.40 581.82,376.84 580.82,376.51"/>
    </edge>
    <edge id=":E2_w1" function="walkingarea">
        <lane id=":E2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="596.40,380.40 598.90,380.40 600.40,378.90 600.40,376.40 599.18,376.51 598.18,376.84 597.40,377.40 596.84,378.18 596.51,379.18"/>
    </edge>
    <edge id=":E2_w2" function="walkingarea">
        <lane id=":E2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="600.40,363.60 600.40,361.10 598.90,359.60 596.40,359.60 596.51,360.82 596.84,361.82 597.40,362.60 598.18,363.16 599.18,363.49"/>
    </edge>
    <edge id=":E2_w3" function="walkingarea">
        <lane id=":E2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="583.60,359.60 581.10,359.60 579.60,361.10 579.60,363.60 580.82,363.49 581.82,363.16 582.60,362.60 583.16,361.82 583.49,360.82"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="585.20,490.40 584.85,487.95 583.80,486.20 583.60,486.08"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="585.20,490.40 585.20,469.60"/>
        <lane id=":E3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="588.40,490.40 588.40,469.60"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="588.40,490.40 589.11,485.44"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.60,486.08 582.05,485.15 579.60,484.80"/>
    </edge>
    <edge id=":E3_17" function="internal">
        <lane id=":E3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="589.11,485.44 589.15,485.15 591.40,481.40 595.15,479.15 600.40,478.40"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="600.40,484.80 597.95,485.15 596.20,486.20 596.08,486.40"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,484.80 579.60,484.80"/>
        <lane id=":E3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,481.60 579.60,481.60"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="600.40,481.60 595.44,480.89"/>
    </edge>
    <edge id=":E3_18" function="internal">
        <lane id=":E3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.08,486.40 595.15,487.95 594.80,490.40"/>
    </edge>
    <edge id=":E3_19" function="internal">
        <lane id=":E3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="595.44,480.89 595.15,480.85 591.40,478.60 589.15,474.85 588.40,469.60"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="594.80,469.60 595.15,472.05 596.20,473.80 596.40,473.92"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="594.80,469.60 594.80,490.40"/>
        <lane id=":E3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="591.60,469.60 591.60,490.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="591.60,469.60 590.89,474.56"/>
    </edge>
    <edge id=":E3_20" function="internal">
        <lane id=":E3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.40,473.92 597.95,474.85 600.40,475.20"/>
    </edge>
    <edge id=":E3_21" function="internal">
        <lane id=":E3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="590.89,474.56 590.85,474.85 588.60,478.60 584.85,480.85 579.60,481.60"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="579.60,475.20 582.05,474.85 583.80,473.80 583.92,473.60"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,475.20 600.40,475.20"/>
        <lane id=":E3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,478.40 600.40,478.40"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="579.60,478.40 584.56,479.11"/>
    </edge>
    <edge id=":E3_22" function="internal">
        <lane id=":E3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.92,473.60 584.85,472.05 585.20,469.60"/>
    </edge>
    <edge id=":E3_23" function="internal">
        <lane id=":E3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="584.56,479.11 584.85,479.15 588.60,481.40 590.85,485.15 591.60,490.40"/>
    </edge>
    <edge id=":E3_c0" function="crossing" crossingEdges="E3E4 E4E3">
        <lane id=":E3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="596.40,488.40 583.60,488.40" outlineShape="596.40,490.40 583.60,490.40 579.60,486.40 579.60,488.90 581.10,490.40 583.60,490.40 579.60,486.40 600.40,486.40 599.18,486.51 598.18,486.84 597.40,487.40 596.84,488.18 596.51,489.18"/>
    </edge>
    <edge id=":E3_c1" function="crossing" crossingEdges="E3F3 F3E3">
        <lane id=":E3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="598.40,473.60 598.40,486.40" outlineShape="600.40,473.60 600.40,486.40 596.40,490.40 598.90,490.40 600.40,488.90 600.40,486.40 596.40,490.40 596.40,469.60 596.51,470.82 596.84,471.82 597.40,472.60 598.18,473.16 599.18,473.49"/>
    </edge>
    <edge id=":E3_c2" function="crossing" crossingEdges="E3E2 E2E3">
        <lane id=":E3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="583.60,471.60 596.40,471.60" outlineShape="583.60,469.60 596.40,469.60 600.40,473.60 600.40,471.10 598.90,469.60 596.40,469.60 600.40,473.60 579.60,473.60 580.82,473.49 581.82,473.16 582.60,472.60 583.16,471.82 583.49,470.82"/>
    </edge>
    <edge id=":E3_c3" function="crossing" crossingEdges="E3D3 D3E3">
        <lane id=":E3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="581.60,486.40 581.60,473.60" outlineShape="579.60,486.40 579.60,473.60 583.60,469.60 581.10,469.60 579.60,471.10 579.60,473.60 583.60,469.60 583.60,490.40 583.49,489.18 583.16,488.18 582.60,487.40 581.82,486.84 580.82,486.51"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="579.60,486.40 579.60,488.90 581.10,490.40 583.60,490.40 583.49,489.18 583.16,488.18 582.60,487.40 581.82,486.84 580.82,486.51"/>
    </edge>
    <edge id=":E3_w1" function="walkingarea">
        <lane id=":E3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="596.40,490.40 598.90,490.40 600.40,488.90 600.40,486.40 599.18,486.51 598.18,486.84 597.40,487.40 596.84,488.18 596.51,489.18"/>
    </edge>
    <edge id=":E3_w2" function="walkingarea">
        <lane id=":E3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="600.40,473.60 600.40,471.10 598.90,469.60 596.40,469.60 596.51,470.82 596.84,471.82 597.40,472.60 598.18,473.16 599.18,473.49"/>
    </edge>
    <edge id=":E3_w3" function="walkingarea">
        <lane id=":E3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="583.60,469.60 581.10,469.60 579.60,471.10 579.60,473.60 580.82,473.49 581.82,473.16 582.60,472.60 583.16,471.82 583.49,470.82"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="585.20,600.40 584.85,597.95 583.80,596.20 583.60,596.08"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="585.20,600.40 585.20,579.60"/>
        <lane id=":E4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="588.40,600.40 588.40,579.60"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="588.40,600.40 589.11,595.44"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.60,596.08 582.05,595.15 579.60,594.80"/>
    </edge>
    <edge id=":E4_17" function="internal">
        <lane id=":E4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="589.11,595.44 589.15,595.15 591.40,591.40 595.15,589.15 600.40,588.40"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="600.40,594.80 597.95,595.15 596.20,596.20 596.08,596.40"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,594.80 579.60,594.80"/>
        <lane id=":E4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,591.60 579.60,591.60"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="600.40,591.60 595.44,590.89"/>
    </edge>
    <edge id=":E4_18" function="internal">
        <lane id=":E4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.08,596.40 595.15,597.95 594.80,600.40"/>
    </edge>
    <edge id=":E4_19" function="internal">
        <lane id=":E4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="595.44,590.89 595.15,590.85 591.40,588.60 589.15,584.85 588.40,579.60"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="594.80,579.60 595.15,582.05 596.20,583.80 596.40,583.92"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="594.80,579.60 594.80,600.40"/>
        <lane id=":E4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="591.60,579.60 591.60,600.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="591.60,579.60 590.89,584.56"/>
    </edge>
    <edge id=":E4_20" function="internal">
        <lane id=":E4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.40,583.92 597.95,584.85 600.40,585.20"/>
    </edge>
    <edge id=":E4_21" function="internal">
        <lane id=":E4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="590.89,584.56 590.85,584.85 588.60,588.60 584.85,590.85 579.60,591.60"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="579.60,585.20 582.05,584.85 583.80,583.80 583.92,583.60"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,585.20 600.40,585.20"/>
        <lane id=":E4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,588.40 600.40,588.40"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="579.60,588.40 584.56,589.11"/>
    </edge>
    <edge id=":E4_22" function="internal">
        <lane id=":E4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.92,583.60 584.85,582.05 585.20,579.60"/>
    </edge>
    <edge id=":E4_23" function="internal">
        <lane id=":E4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="584.56,589.11 584.85,589.15 588.60,591.40 590.85,595.15 591.60,600.40"/>
    </edge>
    <edge id=":E4_c0" function="crossing" crossingEdges="E4E5 E5E4">
        <lane id=":E4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="596.40,598.40 583.60,598.40" outlineShape="596.40,600.40 583.60,600.40 579.60,596.40 579.60,598.90 581.10,600.40 583.60,600.40 579.60,596.40 600.40,596.40 599.18,596.51 598.18,596.84 597.40,597.40 596.84,598.18 596.51,599.18"/>
    </edge>
    <edge id=":E4_c1" function="crossing" crossingEdges="E4F4 F4E4">
        <lane id=":E4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="598.40,583.60 598.40,596.40" outlineShape="600.40,583.60 600.40,596.40 596.40,600.40 598.90,600.40 600.40,598.90 600.40,596.40 596.40,600.40 596.40,579.60 596.51,580.82 596.84,581.82 597.40,582.60 598.18,583.16 599.18,583.49"/>
    </edge>
    <edge id=":E4_c2" function="crossing" crossingEdges="E4E3 E3E4">
        <lane id=":E4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="583.60,581.60 596.40,581.60" outlineShape="583.60,579.60 596.40,579.60 600.40,583.60 600.40,581.10 598.90,579.60 596.40,579.60 600.40,583.60 579.60,583.60 580.82,583.49 581.82,583.16 582.60,582.60 583.16,581.82 583.49,580.82"/>
    </edge>
    <edge id=":E4_c3" function="crossing" crossingEdges="E4D4 D4E4">
        <lane id=":E4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="581.60,596.40 581.60,583.60" outlineShape="579.60,596.40 579.60,583.60 583.60,579.60 581.10,579.60 579.60,581.10 579.60,583.60 583.60,579.60 583.60,600.40 583.49,599.18 583.16,598.18 582.60,597.40 581.82,596.84 580.82,596.51"/>
    </edge>
    <edge id=":E4_w0" function="walkingarea">
        <lane id=":E4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="579.60,596.40 579.60,598.90 581.10,600.40 583.60,600.40 583.49,599.18 583.16,598.18 582.60,597.40 581.82,596.84 580.82,596.51"/>
    </edge>
    <edge id=":E4_w1" function="walkingarea">
        <lane id=":E4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="596.40,600.40 598.90,600.40 600.40,598.90 600.40,596.40 599.18,596.51 598.18,596.84 597.40,597.40 596.84,598.18 596.51,599.18"/>
    </edge>
    <edge id=":E4_w2" function="walkingarea">
        <lane id=":E4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="600.40,583.60 600.40,581.10 598.90,579.60 596.40,579.60 596.51,580.82 596.84,581.82 597.40,582.60 598.18,583.16 599.18,583.49"/>
    </edge>
    <edge id=":E4_w3" function="walkingarea">
        <lane id=":E4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="583.60,579.60 581.10,579.60 579.60,581.10 579.60,583.60 580.82,583.49 581.82,583.16 582.60,582.60 583.16,581.82 583.49,580.82"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="585.20,710.40 584.85,707.95 583.80,706.20 583.60,706.08"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="585.20,710.40 585.20,689.60"/>
        <lane id=":E5_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="588.40,710.40 588.40,689.60"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="588.40,710.40 589.11,705.44"/>
    </edge>
    <edge id=":E5_16" function="internal">
        <lane id=":E5_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.60,706.08 582.05,705.15 579.60,704.80"/>
    </edge>
    <edge id=":E5_17" function="internal">
        <lane id=":E5_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="589.11,705.44 589.15,705.15 591.40,701.40 595.15,699.15 600.40,698.40"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="600.40,704.80 597.95,705.15 596.20,706.20 596.08,706.40"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,704.80 579.60,704.80"/>
        <lane id=":E5_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="600.40,701.60 579.60,701.60"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="600.40,701.60 595.44,700.89"/>
    </edge>
    <edge id=":E5_18" function="internal">
        <lane id=":E5_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.08,706.40 595.15,707.95 594.80,710.40"/>
    </edge>
    <edge id=":E5_19" function="internal">
        <lane id=":E5_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="595.44,700.89 595.15,700.85 591.40,698.60 589.15,694.85 588.40,689.60"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="594.80,689.60 595.15,692.05 596.20,693.80 596.40,693.92"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="594.80,689.60 594.80,710.40"/>
        <lane id=":E5_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="591.60,689.60 591.60,710.40"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="591.60,689.60 590.89,694.56"/>
    </edge>
    <edge id=":E5_20" function="internal">
        <lane id=":E5_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.40,693.92 597.95,694.85 600.40,695.20"/>
    </edge>
    <edge id=":E5_21" function="internal">
        <lane id=":E5_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="590.89,694.56 590.85,694.85 588.60,698.60 584.85,700.85 579.60,701.60"/>
    </edge>
    <edge id=":E5_12" function="internal">
        <lane id=":E5_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="579.60,695.20 582.05,694.85 583.80,693.80 583.92,693.60"/>
    </edge>
    <edge id=":E5_13" function="internal">
        <lane id=":E5_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,695.20 600.40,695.20"/>
        <lane id=":E5_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="579.60,698.40 600.40,698.40"/>
    </edge>
    <edge id=":E5_15" function="internal">
        <lane id=":E5_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="579.60,698.40 584.56,699.11"/>
    </edge>
    <edge id=":E5_22" function="internal">
        <lane id=":E5_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="583.92,693.60 584.85,692.05 585.20,689.60"/>
    </edge>
    <edge id=":E5_23" function="internal">
        <lane id=":E5_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="584.56,699.11 584.85,699.15 588.60,701.40 590.85,705.15 591.60,710.40"/>
    </edge>
    <edge id=":E5_c0" function="crossing" crossingEdges="E5RN4 RN4E5">
        <lane id=":E5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="596.40,708.40 583.60,708.40" outlineShape="596.40,710.40 583.60,710.40 579.60,706.40 579.60,708.90 581.10,710.40 583.60,710.40 579.60,706.40 600.40,706.40 599.18,706.51 598.18,706.84 597.40,707.40 596.84,708.18 596.51,709.18"/>
    </edge>
    <edge id=":E5_c1" function="crossing" crossingEdges="E5F5 F5E5">
        <lane id=":E5_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="598.40,693.60 598.40,706.40" outlineShape="600.40,693.60 600.40,706.40 596.40,710.40 598.90,710.40 600.40,708.90 600.40,706.40 596.40,710.40 596.40,689.60 596.51,690.82 596.84,691.82 597.40,692.60 598.18,693.16 599.18,693.49"/>
    </edge>
    <edge id=":E5_c2" function="crossing" crossingEdges="E5E4 E4E5">
        <lane id=":E5_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="583.60,691.60 596.40,691.60" outlineShape="583.60,689.60 596.40,689.60 600.40,693.60 600.40,691.10 598.90,689.60 596.40,689.60 600.40,693.60 579.60,693.60 580.82,693.49 581.82,693.16 582.60,692.60 583.16,691.82 583.49,690.82"/>
    </edge>
    <edge id=":E5_c3" function="crossing" crossingEdges="E5D5 D5E5">
        <lane id=":E5_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="581.60,706.40 581.60,693.60" outlineShape="579.60,706.40 579.60,693.60 583.60,689.60 581.10,689.60 579.60,691.10 579.60,693.60 583.60,689.60 583.60,710.40 583.49,709.18 583.16,708.18 582.60,707.40 581.82,706.84 580.82,706.51"/>
    </edge>
    <edge id=":E5_w0" function="walkingarea">
        <lane id=":E5_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="579.60,706.40 579.60,708.90 581.10,710.40 583.60,710.40 583.49,709.18 583.16,708.18 582.60,707.40 581.82,706.84 580.82,706.51"/>
    </edge>
    <edge id=":E5_w1" function="walkingarea">
        <lane id=":E5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="596.40,710.40 598.90,710.40 600.40,708.90 600.40,706.40 599.18,706.51 598.18,706.84 597.40,707.40 596.84,708.18 596.51,709.18"/>
    </edge>
    <edge id=":E5_w2" function="walkingarea">
        <lane id=":E5_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="600.40,693.60 600.40,691.10 598.90,689.60 596.40,689.60 596.51,690.82 596.84,691.82 597.40,692.60 598.18,693.16 599.18,693.49"/>
    </edge>
    <edge id=":E5_w3" function="walkingarea">
        <lane id=":E5_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="583.60,689.60 581.10,689.60 579.60,691.10 579.60,693.60 580.82,693.49 581.82,693.16 582.60,692.60 583.16,691.82 583.49,690.82"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" disallow="pedestrian" speed="5.67" length="6.61" width="3.20" shape="695.20,158.90 694.94,157.11 694.18,155.82 692.89,155.06 691.10,154.80"/>
        <lane id=":F0_0_1" index="1" disallow="pedestrian" speed="7.34" length="11.77" width="3.20" shape="698.40,158.90 697.94,155.71 696.57,153.42 694.29,152.06 691.10,151.60"/>
    </edge>
    <edge id=":F0_2" function="internal">
        <lane id=":F0_2_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="691.10,145.20 697.09,146.06 701.38,148.62 703.94,152.91 704.80,158.90"/>
        <lane id=":F0_2_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="691.10,148.40 695.69,149.06 698.98,151.03 700.94,154.31 701.60,158.90"/>
    </edge>
    <edge id=":F0_c0" function="crossing" crossingEdges="F0F1 F1F0">
        <lane id=":F0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="706.40,156.90 693.60,156.90" outlineShape="706.40,158.90 693.60,158.90 693.53,158.14 693.32,157.51 692.98,157.03 692.49,156.68 691.86,156.47 691.46,156.43 693.60,154.90 706.40,154.90 706.04,154.90"/>
    </edge>
    <edge id=":F0_w0" function="walkingarea">
        <lane id=":F0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="691.10,156.40 691.10,158.90 693.60,158.90 693.53,158.14 693.32,157.51 692.98,157.03 692.49,156.68 691.86,156.47"/>
    </edge>
    <edge id=":F0_w1" function="walkingarea">
        <lane id=":F0_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="706.40,158.90 708.90,158.90 708.41,153.46 706.92,149.01 704.45,145.55 700.99,143.08 696.54,141.59 691.10,141.10 691.10,143.60 695.78,144.03 699.60,145.30 702.58,147.42 704.70,150.40 705.98,154.22"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="695.20,270.40 694.85,267.95 693.80,266.20 693.60,266.08"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="695.20,270.40 695.20,249.60"/>
        <lane id=":F1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="698.40,270.40 698.40,249.60"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="698.40,270.40 699.11,265.44"/>
    </edge>
    <edge id=":F1_16" function="internal">
        <lane id=":F1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="693.60,266.08 692.05,265.15 689.60,264.80"/>
    </edge>
    <edge id=":F1_17" function="internal">
        <lane id=":F1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="699.11,265.44 699.15,265.15 701.40,261.40 705.15,259.15 710.40,258.40"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="710.40,264.80 707.95,265.15 706.20,266.20 706.08,266.40"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="710.40,264.80 689.60,264.80"/>
        <lane id=":F1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="710.40,261.60 689.60,261.60"/>
    </edge>
    <edge id=":F1_7" function="internal">
        <lane id=":F1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="710.40,261.60 705.44,260.89"/>
    </edge>
    <edge id=":F1_18" function="internal">
        <lane id=":F1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="706.08,266.40 705.15,267.95 704.80,270.40"/>
    </edge>
    <edge id=":F1_19" function="internal">
        <lane id=":F1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="705.44,260.89 705.15,260.85 701.40,258.60 699.15,254.85 698.40,249.60"/>
    </edge>
    <edge id=":F1_8" function="internal">
        <lane id=":F1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="704.80,249.60 705.15,252.05 706.20,253.80 706.40,253.92"/>
    </edge>
    <edge id=":F1_9" function="internal">
        <lane id=":F1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="704.80,249.60 704.80,270.40"/>
        <lane id=":F1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="701.60,249.60 701.60,270.40"/>
    </edge>
    <edge id=":F1_11" function="internal">
        <lane id=":F1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="701.60,249.60 700.89,254.56"/>
    </edge>
    <edge id=":F1_20" function="internal">
        <lane id=":F1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="706.40,253.92 707.95,254.85 710.40,255.20"/>
    </edge>
    <edge id=":F1_21" function="internal">
        <lane id=":F1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="700.89,254.56 700.85,254.85 698.60,258.60 694.85,260.85 689.60,261.60"/>
    </edge>
    <edge id=":F1_12" function="internal">
        <lane id=":F1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="689.60,255.20 692.05,254.85 693.80,253.80 693.92,253.60"/>
    </edge>
    <edge id=":F1_13" function="internal">
        <lane id=":F1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="689.60,255.20 710.40,255.20"/>
        <lane id=":F1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="689.60,258.40 710.40,258.40"/>
    </edge>
    <edge id=":F1_15" function="internal">
        <lane id=":F1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="689.60,258.40 694.56,259.11"/>
    </edge>
    <edge id=":F1_22" function="internal">
        <lane id=":F1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="693.92,253.60 694.85,252.05 695.20,249.60"/>
    </edge>
    <edge id=":F1_23" function="internal">
        <lane id=":F1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="694.56,259.11 694.85,259.15 698.60,261.40 700.85,265.15 701.60,270.40"/>
    </edge>
    <edge id=":F1_c0" function="crossing" crossingEdges="F1F2 F2F1">
        <lane id=":F1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="706.40,268.40 693.60,268.40" outlineShape="706.40,270.40 693.60,270.40 689.60,266.40 689.60,268.90 691.10,270.40 693.60,270.40 689.60,266.40 710.40,266.40 709.18,266.51 708.18,266.84 707.40,267.40 706.84,268.18 706.51,269.18"/>
    </edge>
    <edge id=":F1_c1" function="crossing" crossingEdges="F1RE1 RE1F1">
        <lane id=":F1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="708.40,253.60 708.40,266.40" outlineShape="710.40,253.50 710.40,266.40 706.40,270.40 708.90,270.40 710.40,268.90 710.40,266.40 706.40,270.40 706.40,249.60 706.51,250.82 706.84,251.82 707.40,252.60 708.18,253.16 709.18,253.49"/>
    </edge>
    <edge id=":F1_c2" function="crossing" crossingEdges="F1F0 F0F1">
        <lane id=":F1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="693.60,251.60 706.40,251.60" outlineShape="693.60,249.60 706.40,249.60 710.40,253.60 710.40,251.10 708.90,249.60 706.40,249.60 710.40,253.60 689.60,253.60 690.82,253.49 691.82,253.16 692.60,252.60 693.16,251.82 693.49,250.82"/>
    </edge>
    <edge id=":F1_c3" function="crossing" crossingEdges="F1E1 E1F1">
        <lane id=":F1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="691.60,266.40 691.60,253.60" outlineShape="689.60,266.40 689.60,253.50 693.60,249.60 691.10,249.60 689.60,251.10 689.60,253.60 693.60,249.60 693.60,270.40 693.49,269.18 693.16,268.18 692.60,267.40 691.82,266.84 690.82,266.51"/>
    </edge>
    <edge id=":F1_w0" function="walkingarea">
        <lane id=":F1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="689.60,266.40 689.60,268.90 691.10,270.40 693.60,270.40 693.49,269.18 693.16,268.18 692.60,267.40 691.82,266.84 690.82,266.51"/>
    </edge>
    <edge id=":F1_w1" function="walkingarea">
        <lane id=":F1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="706.40,270.40 708.90,270.40 710.40,268.90 710.40,266.40 709.18,266.51 708.18,266.84 707.40,267.40 706.84,268.18 706.51,269.18"/>
    </edge>
    <edge id=":F1_w2" function="walkingarea">
        <lane id=":F1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="710.40,253.60 710.40,251.10 708.90,249.60 706.40,249.60 706.51,250.82 706.84,251.82 707.40,252.60 708.18,253.16 709.18,253.49"/>
    </edge>
    <edge id=":F1_w3" function="walkingarea">
        <lane id=":F1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="693.60,249.60 691.10,249.60 689.60,251.10 689.60,253.60 690.82,253.49 691.82,253.16 692.60,252.60 693.16,251.82 693.49,250.82"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="695.20,380.40 694.85,377.95 693.80,376.20 693.60,376.08"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="695.20,380.40 695.20,359.60"/>
        <lane id=":F2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="698.40,380.40 698.40,359.60"/>
    </edge>
    <edge id=":F2_9" function="internal">
        <lane id=":F2_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="693.60,376.08 692.05,375.15 689.60,374.80"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="704.80,359.60 704.80,380.40"/>
        <lane id=":F2_3_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="701.60,359.60 701.60,380.40"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="701.60,359.60 700.89,364.56"/>
    </edge>
    <edge id=":F2_10" function="internal">
        <lane id=":F2_10_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="700.89,364.56 700.85,364.85 698.60,368.60 694.85,370.85 689.60,371.60"/>
    </edge>
    <edge id=":F2_6" function="internal">
        <lane id=":F2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="689.60,365.20 692.05,364.85 693.80,363.80 693.92,363.60"/>
        <lane id=":F2_6_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="689.60,368.40 693.45,367.85 696.20,366.20 697.76,363.60"/>
    </edge>
    <edge id=":F2_8" function="internal">
        <lane id=":F2_8_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="689.60,368.40 694.85,369.15 698.60,371.40 700.85,375.15 701.03,376.40"/>
    </edge>
    <edge id=":F2_11" function="internal">
        <lane id=":F2_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="693.92,363.60 694.85,362.05 695.20,359.60"/>
        <lane id=":F2_11_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="697.76,363.60 697.85,363.45 698.40,359.60"/>
    </edge>
    <edge id=":F2_12" function="internal">
        <lane id=":F2_12_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="701.03,376.40 701.60,380.40"/>
    </edge>
    <edge id=":F2_c0" function="crossing" crossingEdges="F2F3 F3F2">
        <lane id=":F2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="706.40,378.40 693.60,378.40" outlineShape="706.40,380.40 693.60,380.40 689.60,376.40 689.60,378.90 691.10,380.40 693.60,380.40 689.60,376.40 706.40,376.40"/>
    </edge>
    <edge id=":F2_c1" function="crossing" crossingEdges="F2F1 F1F2">
        <lane id=":F2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="693.60,361.60 706.40,361.60" outlineShape="693.60,359.60 706.40,359.60 706.40,363.60 689.60,363.60 690.82,363.49 691.82,363.16 692.60,362.60 693.16,361.82 693.49,360.82"/>
    </edge>
    <edge id=":F2_c2" function="crossing" crossingEdges="F2E2 E2F2">
        <lane id=":F2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="691.60,376.40 691.60,363.60" outlineShape="689.60,376.40 689.60,363.60 693.60,359.60 691.10,359.60 689.60,361.10 689.60,363.60 693.60,359.60 693.60,380.40 693.49,379.18 693.16,378.18 692.60,377.40 691.82,376.84 690.82,376.51"/>
    </edge>
    <edge id=":F2_w0" function="walkingarea">
        <lane id=":F2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="689.60,376.40 689.60,378.90 691.10,380.40 693.60,380.40 693.49,379.18 693.16,378.18 692.60,377.40 691.82,376.84 690.82,376.51"/>
    </edge>
    <edge id=":F2_w1" function="walkingarea">
        <lane id=":F2_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="706.40,376.40 706.40,380.40 708.90,380.40 708.90,359.60 706.40,359.60 706.40,363.60"/>
    </edge>
    <edge id=":F2_w2" function="walkingarea">
        <lane id=":F2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="693.60,359.60 691.10,359.60 689.60,361.10 689.60,363.60 690.82,363.49 691.82,363.16 692.60,362.60 693.16,361.82 693.49,360.82"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="695.20,490.40 694.85,487.95 693.80,486.20 693.60,486.08"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="695.20,490.40 695.20,469.60"/>
        <lane id=":F3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="698.40,490.40 698.40,469.60"/>
    </edge>
    <edge id=":F3_9" function="internal">
        <lane id=":F3_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="693.60,486.08 692.05,485.15 689.60,484.80"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="704.80,469.60 704.80,490.40"/>
        <lane id=":F3_3_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="701.60,469.60 701.60,490.40"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="701.60,469.60 700.89,474.56"/>
    </edge>
    <edge id=":F3_10" function="internal">
        <lane id=":F3_10_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="700.89,474.56 700.85,474.85 698.60,478.60 694.85,480.85 689.60,481.60"/>
    </edge>
    <edge id=":F3_6" function="internal">
        <lane id=":F3_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="689.60,475.20 692.05,474.85 693.80,473.80 693.92,473.60"/>
        <lane id=":F3_6_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="689.60,478.40 693.45,477.85 696.20,476.20 697.76,473.60"/>
    </edge>
    <edge id=":F3_8" function="internal">
        <lane id=":F3_8_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="689.60,478.40 694.85,479.15 698.60,481.40 700.85,485.15 701.03,486.40"/>
    </edge>
    <edge id=":F3_11" function="internal">
        <lane id=":F3_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="693.92,473.60 694.85,472.05 695.20,469.60"/>
        <lane id=":F3_11_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="697.76,473.60 697.85,473.45 698.40,469.60"/>
    </edge>
    <edge id=":F3_12" function="internal">
        <lane id=":F3_12_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="701.03,486.40 701.60,490.40"/>
    </edge>
    <edge id=":F3_c0" function="crossing" crossingEdges="F3F4 F4F3">
        <lane id=":F3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="706.40,488.40 693.60,488.40" outlineShape="706.40,490.40 693.60,490.40 689.60,486.40 689.60,488.90 691.10,490.40 693.60,490.40 689.60,486.40 706.40,486.40"/>
    </edge>
    <edge id=":F3_c1" function="crossing" crossingEdges="F3F2 F2F3">
        <lane id=":F3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="693.60,471.60 706.40,471.60" outlineShape="693.60,469.60 706.40,469.60 706.40,473.60 689.60,473.60 690.82,473.49 691.82,473.16 692.60,472.60 693.16,471.82 693.49,470.82"/>
    </edge>
    <edge id=":F3_c2" function="crossing" crossingEdges="F3E3 E3F3">
        <lane id=":F3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="691.60,486.40 691.60,473.60" outlineShape="689.60,486.40 689.60,473.60 693.60,469.60 691.10,469.60 689.60,471.10 689.60,473.60 693.60,469.60 693.60,490.40 693.49,489.18 693.16,488.18 692.60,487.40 691.82,486.84 690.82,486.51"/>
    </edge>
    <edge id=":F3_w0" function="walkingarea">
        <lane id=":F3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="689.60,486.40 689.60,488.90 691.10,490.40 693.60,490.40 693.49,489.18 693.16,488.18 692.60,487.40 691.82,486.84 690.82,486.51"/>
    </edge>
    <edge id=":F3_w1" function="walkingarea">
        <lane id=":F3_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="706.40,486.40 706.40,490.40 708.90,490.40 708.90,469.60 706.40,469.60 706.40,473.60"/>
    </edge>
    <edge id=":F3_w2" function="walkingarea">
        <lane id=":F3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="693.60,469.60 691.10,469.60 689.60,471.10 689.60,473.60 690.82,473.49 691.82,473.16 692.60,472.60 693.16,471.82 693.49,470.82"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="695.20,600.40 694.85,597.95 693.80,596.20 693.60,596.08"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="695.20,600.40 695.20,579.60"/>
        <lane id=":F4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="698.40,600.40 698.40,579.60"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="698.40,600.40 699.11,595.44"/>
    </edge>
    <edge id=":F4_16" function="internal">
        <lane id=":F4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="693.60,596.08 692.05,595.15 689.60,594.80"/>
    </edge>
    <edge id=":F4_17" function="internal">
        <lane id=":F4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="699.11,595.44 699.15,595.15 701.40,591.40 705.15,589.15 710.40,588.40"/>
    </edge>
    <edge id=":F4_4" function="internal">
        <lane id=":F4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="710.40,594.80 707.95,595.15 706.20,596.20 706.08,596.40"/>
    </edge>
    <edge id=":F4_5" function="internal">
        <lane id=":F4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="710.40,594.80 689.60,594.80"/>
        <lane id=":F4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="710.40,591.60 689.60,591.60"/>
    </edge>
    <edge id=":F4_7" function="internal">
        <lane id=":F4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="710.40,591.60 705.44,590.89"/>
    </edge>
    <edge id=":F4_18" function="internal">
        <lane id=":F4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="706.08,596.40 705.15,597.95 704.80,600.40"/>
    </edge>
    <edge id=":F4_19" function="internal">
        <lane id=":F4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="705.44,590.89 705.15,590.85 701.40,588.60 699.15,584.85 698.40,579.60"/>
    </edge>
    <edge id=":F4_8" function="internal">
        <lane id=":F4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="704.80,579.60 705.15,582.05 706.20,583.80 706.40,583.92"/>
    </edge>
    <edge id=":F4_9" function="internal">
        <lane id=":F4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="704.80,579.60 704.80,600.40"/>
        <lane id=":F4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="701.60,579.60 701.60,600.40"/>
    </edge>
    <edge id=":F4_11" function="internal">
        <lane id=":F4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="701.60,579.60 700.89,584.56"/>
    </edge>
    <edge id=":F4_20" function="internal">
        <lane id=":F4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="706.40,583.92 707.95,584.85 710.40,585.20"/>
    </edge>
    <edge id=":F4_21" function="internal">
        <lane id=":F4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="700.89,584.56 700.85,584.85 698.60,588.60 694.85,590.85 689.60,591.60"/>
    </edge>
    <edge id=":F4_12" function="internal">
        <lane id=":F4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="689.60,585.20 692.05,584.85 693.80,583.80 693.92,583.60"/>
    </edge>
    <edge id=":F4_13" function="internal">
        <lane id=":F4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="689.60,585.20 710.40,585.20"/>
        <lane id=":F4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="689.60,588.40 710.40,588.40"/>
    </edge>
    <edge id=":F4_15" function="internal">
        <lane id=":F4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="689.60,588.40 694.56,589.11"/>
    </edge>
    <edge id=":F4_22" function="internal">
        <lane id=":F4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="693.92,583.60 694.85,582.05 695.20,579.60"/>
    </edge>
    <edge id=":F4_23" function="internal">
        <lane id=":F4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="694.56,589.11 694.85,589.15 698.60,591.40 700.85,595.15 701.60,600.40"/>
    </edge>
    <edge id=":F4_c0" function="crossing" crossingEdges="F4F5 F5F4">
        <lane id=":F4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="706.40,598.40 693.60,598.40" outlineShape="706.40,600.40 693.60,600.40 689.60,596.40 689.60,598.90 691.10,600.40 693.60,600.40 689.60,596.40 710.40,596.40 709.18,596.51 708.18,596.84 707.40,597.40 706.84,598.18 706.51,599.18"/>
    </edge>
    <edge id=":F4_c1" function="crossing" crossingEdges="F4RE4 RE4F4">
        <lane id=":F4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="708.40,583.60 708.40,596.40" outlineShape="710.40,583.60 710.40,596.40 706.40,600.40 708.90,600.40 710.40,598.90 710.40,596.40 706.40,600.40 706.40,579.60 706.51,580.82 706.84,581.82 707.40,582.60 708.18,583.16 709.18,583.49"/>
    </edge>
    <edge id=":F4_c2" function="crossing" crossingEdges="F4F3 F3F4">
        <lane id=":F4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="693.60,581.60 706.40,581.60" outlineShape="693.60,579.60 706.40,579.60 710.40,583.60 710.40,581.10 708.90,579.60 706.40,579.60 710.40,583.60 689.60,583.60 690.82,583.49 691.82,583.16 692.60,582.60 693.16,581.82 693.49,580.82"/>
    </edge>
    <edge id=":F4_c3" function="crossing" crossingEdges="F4E4 E4F4">
        <lane id=":F4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="691.60,596.40 691.60,583.60" outlineShape="689.60,596.40 689.60,583.60 693.60,579.60 691.10,579.60 689.60,581.10 689.60,583.60 693.60,579.60 693.60,600.40 693.49,599.18 693.16,598.18 692.60,597.40 691.82,596.84 690.82,596.51"/>
    </edge>
    <edge id=":F4_w0" function="walkingarea">
        <lane id=":F4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="689.60,596.40 689.60,598.90 691.10,600.40 693.60,600.40 693.49,599.18 693.16,598.18 692.60,597.40 691.82,596.84 690.82,596.51"/>
    </edge>
    <edge id=":F4_w1" function="walkingarea">
        <lane id=":F4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="706.40,600.40 708.90,600.40 710.40,598.90 710.40,596.40 709.18,596.51 708.18,596.84 707.40,597.40 706.84,598.18 706.51,599.18"/>
    </edge>
    <edge id=":F4_w2" function="walkingarea">
        <lane id=":F4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="710.40,583.60 710.40,581.10 708.90,579.60 706.40,579.60 706.51,580.82 706.84,581.82 707.40,582.60 708.18,583.16 709.18,583.49"/>
    </edge>
    <edge id=":F4_w3" function="walkingarea">
        <lane id=":F4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="693.60,579.60 691.10,579.60 689.60,581.10 689.60,583.60 690.82,583.49 691.82,583.16 692.60,582.60 693.16,581.82 693.49,580.82"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="704.80,691.10 703.94,697.09 701.37,701.38 697.09,703.94 691.10,704.80"/>
        <lane id=":F5_0_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="701.60,691.10 700.94,695.69 698.98,698.98 695.69,700.94 691.10,701.60"/>
    </edge>
    <edge id=":F5_2" function="internal">
        <lane id=":F5_2_0" index="0" disallow="pedestrian" speed="5.67" length="0.71" width="3.20" shape="691.10,695.20 691.80,695.10"/>
        <lane id=":F5_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.61" width="3.20" shape="691.10,698.40 694.29,697.94 696.58,696.57 697.46,695.10"/>
    </edge>
    <edge id=":F5_4" function="internal">
        <lane id=":F5_4_0" index="0" disallow="pedestrian" speed="5.67" length="5.91" width="3.20" shape="691.80,695.10 692.89,694.94 694.17,694.18 694.94,692.89 695.20,691.10"/>
        <lane id=":F5_4_1" index="1" disallow="pedestrian" speed="7.34" length="4.17" width="3.20" shape="697.46,695.10 697.94,694.29 698.40,691.10"/>
    </edge>
    <edge id=":F5_c0" function="crossing" crossingEdges="F5F4 F4F5">
        <lane id=":F5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="693.60,693.10 706.40,693.10" outlineShape="693.60,691.10 706.40,691.10 706.04,695.10 706.40,695.10 693.60,695.10 691.46,693.57 691.86,693.53 692.49,693.32 692.98,692.98 693.32,692.49 693.53,691.86"/>
    </edge>
    <edge id=":F5_w0" function="walkingarea">
        <lane id=":F5_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="691.10,706.40 691.10,708.90 696.54,708.41 700.99,706.92 704.45,704.45 706.92,700.99 708.41,696.54 708.90,691.10 706.40,691.10 705.98,695.78 704.70,699.60 702.57,702.58 699.60,704.70 695.78,705.98"/>
    </edge>
    <edge id=":F5_w1" function="walkingarea">
        <lane id=":F5_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="693.60,691.10 691.10,691.10 691.10,693.60 691.86,693.53 692.49,693.32 692.98,692.98 693.32,692.49 693.53,691.86"/>
    </edge>
    <edge id=":RE1_0" function="internal">
        <lane id=":RE1_0_0" index="0" disallow="pedestrian" speed="6.58" length="4.89" width="3.20" shape="841.25,270.40 840.89,267.95 839.81,266.20 839.50,266.02"/>
    </edge>
    <edge id=":RE1_1" function="internal">
        <lane id=":RE1_1_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="841.25,270.40 841.25,249.60"/>
        <lane id=":RE1_1_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="844.75,270.40 844.75,249.60"/>
        <lane id=":RE1_1_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="848.25,270.40 848.25,249.60"/>
    </edge>
    <edge id=":RE1_12" function="internal">
        <lane id=":RE1_12_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.20" shape="839.50,266.02 838.02,265.15 835.50,264.80"/>
    </edge>
    <edge id=":RE1_4" function="internal">
        <lane id=":RE1_4_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="858.75,249.60 858.75,270.40"/>
        <lane id=":RE1_4_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="855.25,249.60 855.25,270.40"/>
        <lane id=":RE1_4_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="851.75,249.60 851.75,270.40"/>
    </edge>
    <edge id=":RE1_7" function="internal">
        <lane id=":RE1_7_0" index="0" disallow="pedestrian" speed="10.05" length="4.56" width="3.20" shape="851.75,249.60 850.88,254.08"/>
    </edge>
    <edge id=":RE1_13" function="internal">
        <lane id=":RE1_13_0" index="0" disallow="pedestrian" speed="10.05" length="18.32" width="3.20" shape="850.88,254.08 850.73,254.85 847.69,258.60 842.61,260.85 835.50,261.60"/>
    </edge>
    <edge id=":RE1_8" function="internal">
        <lane id=":RE1_8_0" index="0" disallow="pedestrian" speed="6.55" length="4.86" width="3.50" shape="835.50,255.20 838.02,254.85 839.81,253.80 839.94,253.60"/>
        <lane id=":RE1_8_1" index="1" disallow="pedestrian" speed="8.10" length="10.49" width="3.50" shape="835.50,258.40 839.55,257.85 842.44,256.20 844.08,253.60"/>
    </edge>
    <edge id=":RE1_10" function="internal">
        <lane id=":RE1_10_0" index="0" disallow="pedestrian" speed="10.64" length="21.80" width="3.50" shape="835.50,258.40 844.14,259.15 850.31,261.40 854.02,265.15 854.31,266.40"/>
        <lane id=":RE1_10_1" index="1" disallow="pedestrian" speed="10.03" length="18.81" width="3.50" shape="835.50,258.40 842.61,259.15 847.69,261.40 850.73,265.15 850.98,266.40"/>
    </edge>
    <edge id=":RE1_14" function="internal">
        <lane id=":RE1_14_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" width="3.50" shape="839.94,253.60 840.89,252.05 841.25,249.60"/>
        <lane id=":RE1_14_1" index="1" disallow="pedestrian" speed="8.10" length="4.07" width="3.50" shape="844.08,253.60 844.17,253.45 844.75,249.60"/>
    </edge>
    <edge id=":RE1_15" function="internal">
        <lane id=":RE1_15_0" index="0" disallow="pedestrian" speed="10.64" length="4.11" width="3.50" shape="854.31,266.40 855.25,270.40"/>
        <lane id=":RE1_15_1" index="1" disallow="pedestrian" speed="10.03" length="4.07" width="3.50" shape="850.98,266.40 851.75,270.40"/>
    </edge>
    <edge id=":RE1_c0" function="crossing" crossingEdges="RE1RE4 RE4RE1">
        <lane id=":RE1_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="860.50,268.40 839.50,268.40" outlineShape="860.50,270.40 839.50,270.40 835.50,266.40 835.50,268.90 837.00,270.40 839.50,270.40 835.50,266.40 860.50,266.40"/>
    </edge>
    <edge id=":RE1_c1" function="crossing" crossingEdges="RE1RS4 RS4RE1">
        <lane id=":RE1_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="839.50,251.60 860.50,251.60" outlineShape="839.50,249.60 860.50,249.60 860.50,253.60 835.50,253.60 836.72,253.49 837.72,253.16 838.50,252.60 839.06,251.82 839.39,250.82"/>
    </edge>
    <edge id=":RE1_c2" function="crossing" crossingEdges="RE1F1 F1RE1">
        <lane id=":RE1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="837.50,266.40 837.50,253.60" outlineShape="835.50,266.40 835.50,253.50 839.50,249.60 837.00,249.60 835.50,251.10 835.50,253.60 839.50,249.60 839.50,270.40 839.39,269.18 839.06,268.18 838.50,267.40 837.72,266.84 836.72,266.51"/>
    </edge>
    <edge id=":RE1_w0" function="walkingarea">
        <lane id=":RE1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="835.50,266.40 835.50,268.90 837.00,270.40 839.50,270.40 839.39,269.18 839.06,268.18 838.50,267.40 837.72,266.84 836.72,266.51"/>
    </edge>
    <edge id=":RE1_w1" function="walkingarea">
        <lane id=":RE1_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="860.50,266.40 860.50,270.40 863.00,270.40 863.00,249.60 860.50,249.60 860.50,253.60"/>
    </edge>
    <edge id=":RE1_w2" function="walkingarea">
        <lane id=":RE1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="839.50,249.60 837.00,249.60 835.50,251.10 835.50,253.60 836.72,253.49 837.72,253.16 838.50,252.60 839.06,251.82 839.39,250.82"/>
    </edge>
    <edge id=":RE4_0" function="internal">
        <lane id=":RE4_0_0" index="0" disallow="pedestrian" speed="6.58" length="4.89" width="3.20" shape="841.25,600.40 840.89,597.95 839.81,596.20 839.50,596.02"/>
    </edge>
    <edge id=":RE4_1" function="internal">
        <lane id=":RE4_1_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="841.25,600.40 841.25,579.60"/>
        <lane id=":RE4_1_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="844.75,600.40 844.75,579.60"/>
        <lane id=":RE4_1_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="848.25,600.40 848.25,579.60"/>
    </edge>
    <edge id=":RE4_12" function="internal">
        <lane id=":RE4_12_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.20" shape="839.50,596.02 838.02,595.15 835.50,594.80"/>
    </edge>
    <edge id=":RE4_4" function="internal">
        <lane id=":RE4_4_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="858.75,579.60 858.75,600.40"/>
        <lane id=":RE4_4_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="855.25,579.60 855.25,600.40"/>
        <lane id=":RE4_4_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="851.75,579.60 851.75,600.40"/>
    </edge>
    <edge id=":RE4_7" function="internal">
        <lane id=":RE4_7_0" index="0" disallow="pedestrian" speed="10.05" length="4.56" width="3.20" shape="851.75,579.60 850.88,584.08"/>
    </edge>
    <edge id=":RE4_13" function="internal">
        <lane id=":RE4_13_0" index="0" disallow="pedestrian" speed="10.05" length="18.32" width="3.20" shape="850.88,584.08 850.73,584.85 847.69,588.60 842.61,590.85 835.50,591.60"/>
    </edge>
    <edge id=":RE4_8" function="internal">
        <lane id=":RE4_8_0" index="0" disallow="pedestrian" speed="6.55" length="4.86" width="3.50" shape="835.50,585.20 838.02,584.85 839.81,583.80 839.94,583.60"/>
        <lane id=":RE4_8_1" index="1" disallow="pedestrian" speed="8.10" length="10.49" width="3.50" shape="835.50,588.40 839.55,587.85 842.44,586.20 844.08,583.60"/>
    </edge>
    <edge id=":RE4_10" function="internal">
        <lane id=":RE4_10_0" index="0" disallow="pedestrian" speed="10.64" length="21.80" width="3.50" shape="835.50,588.40 844.14,589.15 850.31,591.40 854.02,595.15 854.31,596.40"/>
        <lane id=":RE4_10_1" index="1" disallow="pedestrian" speed="10.03" length="18.81" width="3.50" shape="835.50,588.40 842.61,589.15 847.69,591.40 850.73,595.15 850.98,596.40"/>
    </edge>
    <edge id=":RE4_14" function="internal">
        <lane id=":RE4_14_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" width="3.50" shape="839.94,583.60 840.89,582.05 841.25,579.60"/>
        <lane id=":RE4_14_1" index="1" disallow="pedestrian" speed="8.10" length="4.07" width="3.50" shape="844.08,583.60 844.17,583.45 844.75,579.60"/>
    </edge>
    <edge id=":RE4_15" function="internal">
        <lane id=":RE4_15_0" index="0" disallow="pedestrian" speed="10.64" length="4.11" width="3.50" shape="854.31,596.40 855.25,600.40"/>
        <lane id=":RE4_15_1" index="1" disallow="pedestrian" speed="10.03" length="4.07" width="3.50" shape="850.98,596.40 851.75,600.40"/>
    </edge>
    <edge id=":RE4_c0" function="crossing" crossingEdges="RE4RN4 RN4RE4">
        <lane id=":RE4_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="860.50,598.40 839.50,598.40" outlineShape="860.50,600.40 839.50,600.40 835.50,596.40 835.50,598.90 837.00,600.40 839.50,600.40 835.50,596.40 860.50,596.40"/>
    </edge>
    <edge id=":RE4_c1" function="crossing" crossingEdges="RE4RE1 RE1RE4">
        <lane id=":RE4_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="839.50,581.60 860.50,581.60" outlineShape="839.50,579.60 860.50,579.60 860.50,583.60 835.50,583.60 836.72,583.49 837.72,583.16 838.50,582.60 839.06,581.82 839.39,580.82"/>
    </edge>
    <edge id=":RE4_c2" function="crossing" crossingEdges="RE4F4 F4RE4">
        <lane id=":RE4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="837.50,596.40 837.50,583.60" outlineShape="835.50,596.40 835.50,583.60 839.50,579.60 837.00,579.60 835.50,581.10 835.50,583.60 839.50,579.60 839.50,600.40 839.39,599.18 839.06,598.18 838.50,597.40 837.72,596.84 836.72,596.51"/>
    </edge>
    <edge id=":RE4_w0" function="walkingarea">
        <lane id=":RE4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="835.50,596.40 835.50,598.90 837.00,600.40 839.50,600.40 839.39,599.18 839.06,598.18 838.50,597.40 837.72,596.84 836.72,596.51"/>
    </edge>
    <edge id=":RE4_w1" function="walkingarea">
        <lane id=":RE4_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="860.50,596.40 860.50,600.40 863.00,600.40 863.00,579.60 860.50,579.60 860.50,583.60"/>
    </edge>
    <edge id=":RE4_w2" function="walkingarea">
        <lane id=":RE4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="839.50,579.60 837.00,579.60 835.50,581.10 835.50,583.60 836.72,583.49 837.72,583.16 838.50,582.60 839.06,581.82 839.39,580.82"/>
    </edge>
    <edge id=":RN1_0" function="internal">
        <lane id=":RN1_0_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="270.40,858.75 249.60,858.75"/>
        <lane id=":RN1_0_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="270.40,855.25 249.60,855.25"/>
        <lane id=":RN1_0_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="270.40,851.75 249.60,851.75"/>
    </edge>
    <edge id=":RN1_3" function="internal">
        <lane id=":RN1_3_0" index="0" disallow="pedestrian" speed="10.05" length="4.56" width="3.20" shape="270.40,851.75 265.92,850.88"/>
    </edge>
    <edge id=":RN1_12" function="internal">
        <lane id=":RN1_12_0" index="0" disallow="pedestrian" speed="10.05" length="18.32" width="3.20" shape="265.92,850.88 265.15,850.73 261.40,847.69 259.15,842.61 258.40,835.50"/>
    </edge>
    <edge id=":RN1_4" function="internal">
        <lane id=":RN1_4_0" index="0" disallow="pedestrian" speed="6.55" length="4.86" width="3.50" shape="264.80,835.50 265.15,838.02 266.20,839.81 266.40,839.94"/>
        <lane id=":RN1_4_1" index="1" disallow="pedestrian" speed="8.10" length="10.49" width="3.50" shape="261.60,835.50 262.15,839.55 263.80,842.44 266.40,844.08"/>
    </edge>
    <edge id=":RN1_6" function="internal">
        <lane id=":RN1_6_0" index="0" disallow="pedestrian" speed="10.64" length="21.80" width="3.50" shape="261.60,835.50 260.85,844.14 258.60,850.31 254.85,854.02 253.60,854.31"/>
        <lane id=":RN1_6_1" index="1" disallow="pedestrian" speed="10.03" length="18.81" width="3.50" shape="261.60,835.50 260.85,842.61 258.60,847.69 254.85,850.73 253.60,850.98"/>
    </edge>
    <edge id=":RN1_13" function="internal">
        <lane id=":RN1_13_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" width="3.50" shape="266.40,839.94 267.95,840.89 270.40,841.25"/>
        <lane id=":RN1_13_1" index="1" disallow="pedestrian" speed="8.10" length="4.07" width="3.50" shape="266.40,844.08 266.55,844.17 270.40,844.75"/>
    </edge>
    <edge id=":RN1_14" function="internal">
        <lane id=":RN1_14_0" index="0" disallow="pedestrian" speed="10.64" length="4.11" width="3.50" shape="253.60,854.31 249.60,855.25"/>
        <lane id=":RN1_14_1" index="1" disallow="pedestrian" speed="10.03" length="4.07" width="3.50" shape="253.60,850.98 249.60,851.75"/>
    </edge>
    <edge id=":RN1_8" function="internal">
        <lane id=":RN1_8_0" index="0" disallow="pedestrian" speed="6.58" length="4.89" width="3.20" shape="249.60,841.25 252.05,840.89 253.80,839.81 253.98,839.50"/>
    </edge>
    <edge id=":RN1_9" function="internal">
        <lane id=":RN1_9_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="249.60,841.25 270.40,841.25"/>
        <lane id=":RN1_9_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="249.60,844.75 270.40,844.75"/>
        <lane id=":RN1_9_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="249.60,848.25 270.40,848.25"/>
    </edge>
    <edge id=":RN1_15" function="internal">
        <lane id=":RN1_15_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.20" shape="253.98,839.50 254.85,838.02 255.20,835.50"/>
    </edge>
    <edge id=":RN1_c0" function="crossing" crossingEdges="RN1RN4 RN4RN1">
        <lane id=":RN1_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="268.40,839.50 268.40,860.50" outlineShape="270.40,839.50 270.40,860.50 266.40,860.50 266.40,835.50 266.51,836.72 266.84,837.72 267.40,838.50 268.18,839.06 269.18,839.39"/>
    </edge>
    <edge id=":RN1_c1" function="crossing" crossingEdges="RN1B5 B5RN1">
        <lane id=":RN1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="253.60,837.50 266.40,837.50" outlineShape="253.50,835.50 266.40,835.50 270.40,839.50 270.40,837.00 268.90,835.50 266.40,835.50 270.40,839.50 249.60,839.50 250.82,839.39 251.82,839.06 252.60,838.50 253.16,837.72 253.49,836.72"/>
    </edge>
    <edge id=":RN1_c2" function="crossing" crossingEdges="RN1RW4 RW4RN1">
        <lane id=":RN1_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="251.60,860.50 251.60,839.50" outlineShape="249.60,860.50 249.60,839.50 253.60,835.50 251.10,835.50 249.60,837.00 249.60,839.50 253.60,835.50 253.60,860.50"/>
    </edge>
    <edge id=":RN1_w0" function="walkingarea">
        <lane id=":RN1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="253.60,860.50 249.60,860.50 249.60,863.00 270.40,863.00 270.40,860.50 266.40,860.50"/>
    </edge>
    <edge id=":RN1_w1" function="walkingarea">
        <lane id=":RN1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="270.40,839.50 270.40,837.00 268.90,835.50 266.40,835.50 266.51,836.72 266.84,837.72 267.40,838.50 268.18,839.06 269.18,839.39"/>
    </edge>
    <edge id=":RN1_w2" function="walkingarea">
        <lane id=":RN1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="253.60,835.50 251.10,835.50 249.60,837.00 249.60,839.50 250.82,839.39 251.82,839.06 252.60,838.50 253.16,837.72 253.49,836.72"/>
    </edge>
    <edge id=":RN4_0" function="internal">
        <lane id=":RN4_0_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="600.40,858.75 579.60,858.75"/>
        <lane id=":RN4_0_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="600.40,855.25 579.60,855.25"/>
        <lane id=":RN4_0_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="600.40,851.75 579.60,851.75"/>
    </edge>
    <edge id=":RN4_3" function="internal">
        <lane id=":RN4_3_0" index="0" disallow="pedestrian" speed="10.05" length="4.56" width="3.20" shape="600.40,851.75 595.92,850.88"/>
    </edge>
    <edge id=":RN4_12" function="internal">
        <lane id=":RN4_12_0" index="0" disallow="pedestrian" speed="10.05" length="18.32" width="3.20" shape="595.92,850.88 595.15,850.73 591.40,847.69 589.15,842.61 588.40,835.50"/>
    </edge>
    <edge id=":RN4_4" function="internal">
        <lane id=":RN4_4_0" index="0" disallow="pedestrian" speed="6.55" length="4.86" width="3.50" shape="594.80,835.50 595.15,838.02 596.20,839.81 596.40,839.94"/>
        <lane id=":RN4_4_1" index="1" disallow="pedestrian" speed="8.10" length="10.49" width="3.50" shape="591.60,835.50 592.15,839.55 593.80,842.44 596.40,844.08"/>
    </edge>
    <edge id=":RN4_6" function="internal">
        <lane id=":RN4_6_0" index="0" disallow="pedestrian" speed="10.64" length="21.80" width="3.50" shape="591.60,835.50 590.85,844.14 588.60,850.31 584.85,854.02 583.60,854.31"/>
        <lane id=":RN4_6_1" index="1" disallow="pedestrian" speed="10.03" length="18.81" width="3.50" shape="591.60,835.50 590.85,842.61 588.60,847.69 584.85,850.73 583.60,850.98"/>
    </edge>
    <edge id=":RN4_13" function="internal">
        <lane id=":RN4_13_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" width="3.50" shape="596.40,839.94 597.95,840.89 600.40,841.25"/>
        <lane id=":RN4_13_1" index="1" disallow="pedestrian" speed="8.10" length="4.07" width="3.50" shape="596.40,844.08 596.55,844.17 600.40,844.75"/>
    </edge>
    <edge id=":RN4_14" function="internal">
        <lane id=":RN4_14_0" index="0" disallow="pedestrian" speed="10.64" length="4.11" width="3.50" shape="583.60,854.31 579.60,855.25"/>
        <lane id=":RN4_14_1" index="1" disallow="pedestrian" speed="10.03" length="4.07" width="3.50" shape="583.60,850.98 579.60,851.75"/>
    </edge>
    <edge id=":RN4_8" function="internal">
        <lane id=":RN4_8_0" index="0" disallow="pedestrian" speed="6.58" length="4.89" width="3.20" shape="579.60,841.25 582.05,840.89 583.80,839.81 583.98,839.50"/>
    </edge>
    <edge id=":RN4_9" function="internal">
        <lane id=":RN4_9_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="579.60,841.25 600.40,841.25"/>
        <lane id=":RN4_9_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="579.60,844.75 600.40,844.75"/>
        <lane id=":RN4_9_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="579.60,848.25 600.40,848.25"/>
    </edge>
    <edge id=":RN4_15" function="internal">
        <lane id=":RN4_15_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.20" shape="583.98,839.50 584.85,838.02 585.20,835.50"/>
    </edge>
    <edge id=":RN4_c0" function="crossing" crossingEdges="RN4RE4 RE4RN4">
        <lane id=":RN4_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="598.40,839.50 598.40,860.50" outlineShape="600.40,839.50 600.40,860.50 596.40,860.50 596.40,835.50 596.51,836.72 596.84,837.72 597.40,838.50 598.18,839.06 599.18,839.39"/>
    </edge>
    <edge id=":RN4_c1" function="crossing" crossingEdges="RN4E5 E5RN4">
        <lane id=":RN4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="583.60,837.50 596.40,837.50" outlineShape="583.60,835.50 596.40,835.50 600.40,839.50 600.40,837.00 598.90,835.50 596.40,835.50 600.40,839.50 579.60,839.50 580.82,839.39 581.82,839.06 582.60,838.50 583.16,837.72 583.49,836.72"/>
    </edge>
    <edge id=":RN4_c2" function="crossing" crossingEdges="RN4RN1 RN1RN4">
        <lane id=":RN4_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="581.60,860.50 581.60,839.50" outlineShape="579.60,860.50 579.60,839.50 583.60,835.50 581.10,835.50 579.60,837.00 579.60,839.50 583.60,835.50 583.60,860.50"/>
    </edge>
    <edge id=":RN4_w0" function="walkingarea">
        <lane id=":RN4_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="583.60,860.50 579.60,860.50 579.60,863.00 600.40,863.00 600.40,860.50 596.40,860.50"/>
    </edge>
    <edge id=":RN4_w1" function="walkingarea">
        <lane id=":RN4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="600.40,839.50 600.40,837.00 598.90,835.50 596.40,835.50 596.51,836.72 596.84,837.72 597.40,838.50 598.18,839.06 599.18,839.39"/>
    </edge>
    <edge id=":RN4_w2" function="walkingarea">
        <lane id=":RN4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="583.60,835.50 581.10,835.50 579.60,837.00 579.60,839.50 580.82,839.39 581.82,839.06 582.60,838.50 583.16,837.72 583.49,836.72"/>
    </edge>
    <edge id=":RS1_0" function="internal">
        <lane id=":RS1_0_0" index="0" disallow="pedestrian" speed="6.55" length="4.86" width="3.50" shape="255.20,14.50 254.85,11.98 253.80,10.19 253.60,10.06"/>
        <lane id=":RS1_0_1" index="1" disallow="pedestrian" speed="8.10" length="10.49" width="3.50" shape="258.40,14.50 257.85,10.45 256.20,7.56 253.60,5.92"/>
    </edge>
    <edge id=":RS1_2" function="internal">
        <lane id=":RS1_2_0" index="0" disallow="pedestrian" speed="10.64" length="21.80" width="3.50" shape="258.40,14.50 259.15,5.86 261.40,-0.31 265.15,-4.02 266.40,-4.31"/>
        <lane id=":RS1_2_1" index="1" disallow="pedestrian" speed="10.03" length="18.81" width="3.50" shape="258.40,14.50 259.15,7.39 261.40,2.31 265.15,-0.73 266.40,-0.98"/>
    </edge>
    <edge id=":RS1_12" function="internal">
        <lane id=":RS1_12_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" width="3.50" shape="253.60,10.06 252.05,9.11 249.60,8.75"/>
        <lane id=":RS1_12_1" index="1" disallow="pedestrian" speed="8.10" length="4.07" width="3.50" shape="253.60,5.92 253.45,5.83 249.60,5.25"/>
    </edge>
    <edge id=":RS1_13" function="internal">
        <lane id=":RS1_13_0" index="0" disallow="pedestrian" speed="10.64" length="4.11" width="3.50" shape="266.40,-4.31 270.40,-5.25"/>
        <lane id=":RS1_13_1" index="1" disallow="pedestrian" speed="10.03" length="4.07" width="3.50" shape="266.40,-0.98 270.40,-1.75"/>
    </edge>
    <edge id=":RS1_4" function="internal">
        <lane id=":RS1_4_0" index="0" disallow="pedestrian" speed="6.58" length="4.89" width="3.20" shape="270.40,8.75 267.95,9.11 266.20,10.19 266.02,10.50"/>
    </edge>
    <edge id=":RS1_5" function="internal">
        <lane id=":RS1_5_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="270.40,8.75 249.60,8.75"/>
        <lane id=":RS1_5_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="270.40,5.25 249.60,5.25"/>
        <lane id=":RS1_5_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="270.40,1.75 249.60,1.75"/>
    </edge>
    <edge id=":RS1_14" function="internal">
        <lane id=":RS1_14_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.20" shape="266.02,10.50 265.15,11.98 264.80,14.50"/>
    </edge>
    <edge id=":RS1_8" function="internal">
        <lane id=":RS1_8_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="249.60,-8.75 270.40,-8.75"/>
        <lane id=":RS1_8_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="249.60,-5.25 270.40,-5.25"/>
        <lane id=":RS1_8_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="249.60,-1.75 270.40,-1.75"/>
    </edge>
    <edge id=":RS1_11" function="internal">
        <lane id=":RS1_11_0" index="0" disallow="pedestrian" speed="10.05" length="4.56" width="3.20" shape="249.60,-1.75 254.08,-0.88"/>
    </edge>
    <edge id=":RS1_15" function="internal">
        <lane id=":RS1_15_0" index="0" disallow="pedestrian" speed="10.05" length="18.32" width="3.20" shape="254.08,-0.88 254.85,-0.73 258.60,2.31 260.85,7.39 261.60,14.50"/>
    </edge>
    <edge id=":RS1_c0" function="crossing" crossingEdges="RS1B0 B0RS1">
        <lane id=":RS1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="266.40,12.50 253.60,12.50" outlineShape="266.40,14.50 253.50,14.50 249.60,10.50 249.60,13.00 251.10,14.50 253.60,14.50 249.60,10.50 270.40,10.50 269.18,10.61 268.18,10.94 267.40,11.50 266.84,12.28 266.51,13.28"/>
    </edge>
    <edge id=":RS1_c1" function="crossing" crossingEdges="RS1RS4 RS4RS1">
        <lane id=":RS1_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="268.40,-10.50 268.40,10.50" outlineShape="270.40,-10.60 270.40,10.60 266.40,14.50 268.90,14.50 270.40,13.00 270.40,10.50 266.40,14.50 266.40,-10.50"/>
    </edge>
    <edge id=":RS1_c2" function="crossing" crossingEdges="RS1RW1 RW1RS1">
        <lane id=":RS1_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="251.60,10.50 251.60,-10.50" outlineShape="249.60,10.60 249.60,-10.60 253.60,-10.50 253.60,14.50 253.49,13.28 253.16,12.28 252.60,11.50 251.82,10.94 250.82,10.61"/>
    </edge>
    <edge id=":RS1_w0" function="walkingarea">
        <lane id=":RS1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="249.60,10.50 249.60,13.00 251.10,14.50 253.60,14.50 253.49,13.28 253.16,12.28 252.60,11.50 251.82,10.94 250.82,10.61"/>
    </edge>
    <edge id=":RS1_w1" function="walkingarea">
        <lane id=":RS1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="266.40,14.50 268.90,14.50 270.40,13.00 270.40,10.50 269.18,10.61 268.18,10.94 267.40,11.50 266.84,12.28 266.51,13.28"/>
    </edge>
    <edge id=":RS1_w2" function="walkingarea">
        <lane id=":RS1_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="266.40,-10.50 270.40,-10.50 270.40,-13.00 249.60,-13.00 249.60,-10.50 253.60,-10.50"/>
    </edge>
    <edge id=":RS4_0" function="internal">
        <lane id=":RS4_0_0" index="0" disallow="pedestrian" speed="6.55" length="4.86" width="3.50" shape="585.20,14.50 584.85,11.98 583.80,10.19 583.60,10.06"/>
        <lane id=":RS4_0_1" index="1" disallow="pedestrian" speed="8.10" length="10.49" width="3.50" shape="588.40,14.50 587.85,10.45 586.20,7.56 583.60,5.92"/>
    </edge>
    <edge id=":RS4_2" function="internal">
        <lane id=":RS4_2_0" index="0" disallow="pedestrian" speed="10.64" length="21.80" width="3.50" shape="588.40,14.50 589.15,5.86 591.40,-0.31 595.15,-4.02 596.40,-4.31"/>
        <lane id=":RS4_2_1" index="1" disallow="pedestrian" speed="10.03" length="18.81" width="3.50" shape="588.40,14.50 589.15,7.39 591.40,2.31 595.15,-0.73 596.40,-0.98"/>
    </edge>
    <edge id=":RS4_12" function="internal">
        <lane id=":RS4_12_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" width="3.50" shape="583.60,10.06 582.05,9.11 579.60,8.75"/>
        <lane id=":RS4_12_1" index="1" disallow="pedestrian" speed="8.10" length="4.07" width="3.50" shape="583.60,5.92 583.45,5.83 579.60,5.25"/>
    </edge>
    <edge id=":RS4_13" function="internal">
        <lane id=":RS4_13_0" index="0" disallow="pedestrian" speed="10.64" length="4.11" width="3.50" shape="596.40,-4.31 600.40,-5.25"/>
        <lane id=":RS4_13_1" index="1" disallow="pedestrian" speed="10.03" length="4.07" width="3.50" shape="596.40,-0.98 600.40,-1.75"/>
    </edge>
    <edge id=":RS4_4" function="internal">
        <lane id=":RS4_4_0" index="0" disallow="pedestrian" speed="6.58" length="4.89" width="3.20" shape="600.40,8.75 597.95,9.11 596.20,10.19 596.02,10.50"/>
    </edge>
    <edge id=":RS4_5" function="internal">
        <lane id=":RS4_5_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="600.40,8.75 579.60,8.75"/>
        <lane id=":RS4_5_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="600.40,5.25 579.60,5.25"/>
        <lane id=":RS4_5_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="600.40,1.75 579.60,1.75"/>
    </edge>
    <edge id=":RS4_14" function="internal">
        <lane id=":RS4_14_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.20" shape="596.02,10.50 595.15,11.98 594.80,14.50"/>
    </edge>
    <edge id=":RS4_8" function="internal">
        <lane id=":RS4_8_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="579.60,-8.75 600.40,-8.75"/>
        <lane id=":RS4_8_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="579.60,-5.25 600.40,-5.25"/>
        <lane id=":RS4_8_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="579.60,-1.75 600.40,-1.75"/>
    </edge>
    <edge id=":RS4_11" function="internal">
        <lane id=":RS4_11_0" index="0" disallow="pedestrian" speed="10.05" length="4.56" width="3.20" shape="579.60,-1.75 584.08,-0.88"/>
    </edge>
    <edge id=":RS4_15" function="internal">
        <lane id=":RS4_15_0" index="0" disallow="pedestrian" speed="10.05" length="18.32" width="3.20" shape="584.08,-0.88 584.85,-0.73 588.60,2.31 590.85,7.39 591.60,14.50"/>
    </edge>
    <edge id=":RS4_c0" function="crossing" crossingEdges="RS4E0 E0RS4">
        <lane id=":RS4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="596.40,12.50 583.60,12.50" outlineShape="596.40,14.50 583.60,14.50 579.60,10.50 579.60,13.00 581.10,14.50 583.60,14.50 579.60,10.50 600.40,10.50 599.18,10.61 598.18,10.94 597.40,11.50 596.84,12.28 596.51,13.28"/>
    </edge>
    <edge id=":RS4_c1" function="crossing" crossingEdges="RS4RE1 RE1RS4">
        <lane id=":RS4_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="598.40,-10.50 598.40,10.50" outlineShape="600.40,-10.60 600.40,10.60 596.40,14.50 598.90,14.50 600.40,13.00 600.40,10.50 596.40,14.50 596.40,-10.50"/>
    </edge>
    <edge id=":RS4_c2" function="crossing" crossingEdges="RS4RS1 RS1RS4">
        <lane id=":RS4_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="581.60,10.50 581.60,-10.50" outlineShape="579.60,10.60 579.60,-10.60 583.60,-10.50 583.60,14.50 583.49,13.28 583.16,12.28 582.60,11.50 581.82,10.94 580.82,10.61"/>
    </edge>
    <edge id=":RS4_w0" function="walkingarea">
        <lane id=":RS4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="579.60,10.50 579.60,13.00 581.10,14.50 583.60,14.50 583.49,13.28 583.16,12.28 582.60,11.50 581.82,10.94 580.82,10.61"/>
    </edge>
    <edge id=":RS4_w1" function="walkingarea">
        <lane id=":RS4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="596.40,14.50 598.90,14.50 600.40,13.00 600.40,10.50 599.18,10.61 598.18,10.94 597.40,11.50 596.84,12.28 596.51,13.28"/>
    </edge>
    <edge id=":RS4_w2" function="walkingarea">
        <lane id=":RS4_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="596.40,-10.50 600.40,-10.50 600.40,-13.00 579.60,-13.00 579.60,-10.50 583.60,-10.50"/>
    </edge>
    <edge id=":RW1_0" function="internal">
        <lane id=":RW1_0_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="-8.75,270.40 -8.75,249.60"/>
        <lane id=":RW1_0_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="-5.25,270.40 -5.25,249.60"/>
        <lane id=":RW1_0_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="-1.75,270.40 -1.75,249.60"/>
    </edge>
    <edge id=":RW1_3" function="internal">
        <lane id=":RW1_3_0" index="0" disallow="pedestrian" speed="10.05" length="4.56" width="3.20" shape="-1.75,270.40 -0.88,265.92"/>
    </edge>
    <edge id=":RW1_12" function="internal">
        <lane id=":RW1_12_0" index="0" disallow="pedestrian" speed="10.05" length="18.32" width="3.20" shape="-0.88,265.92 -0.73,265.15 2.31,261.40 7.39,259.15 14.50,258.40"/>
    </edge>
    <edge id=":RW1_4" function="internal">
        <lane id=":RW1_4_0" index="0" disallow="pedestrian" speed="6.55" length="4.86" width="3.50" shape="14.50,264.80 11.98,265.15 10.19,266.20 10.06,266.40"/>
        <lane id=":RW1_4_1" index="1" disallow="pedestrian" speed="8.10" length="10.49" width="3.50" shape="14.50,261.60 10.45,262.15 7.56,263.80 5.92,266.40"/>
    </edge>
    <edge id=":RW1_6" function="internal">
        <lane id=":RW1_6_0" index="0" disallow="pedestrian" speed="10.64" length="21.80" width="3.50" shape="14.50,261.60 5.86,260.85 -0.31,258.60 -4.02,254.85 -4.31,253.60"/>
        <lane id=":RW1_6_1" index="1" disallow="pedestrian" speed="10.03" length="18.81" width="3.50" shape="14.50,261.60 7.39,260.85 2.31,258.60 -0.73,254.85 -0.98,253.60"/>
    </edge>
    <edge id=":RW1_13" function="internal">
        <lane id=":RW1_13_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" width="3.50" shape="10.06,266.40 9.11,267.95 8.75,270.40"/>
        <lane id=":RW1_13_1" index="1" disallow="pedestrian" speed="8.10" length="4.07" width="3.50" shape="5.92,266.40 5.83,266.55 5.25,270.40"/>
    </edge>
    <edge id=":RW1_14" function="internal">
        <lane id=":RW1_14_0" index="0" disallow="pedestrian" speed="10.64" length="4.11" width="3.50" shape="-4.31,253.60 -5.25,249.60"/>
        <lane id=":RW1_14_1" index="1" disallow="pedestrian" speed="10.03" length="4.07" width="3.50" shape="-0.98,253.60 -1.75,249.60"/>
    </edge>
    <edge id=":RW1_8" function="internal">
        <lane id=":RW1_8_0" index="0" disallow="pedestrian" speed="6.58" length="4.89" width="3.20" shape="8.75,249.60 9.11,252.05 10.19,253.80 10.50,253.98"/>
    </edge>
    <edge id=":RW1_9" function="internal">
        <lane id=":RW1_9_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="8.75,249.60 8.75,270.40"/>
        <lane id=":RW1_9_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="5.25,249.60 5.25,270.40"/>
        <lane id=":RW1_9_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="1.75,249.60 1.75,270.40"/>
    </edge>
    <edge id=":RW1_15" function="internal">
        <lane id=":RW1_15_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.20" shape="10.50,253.98 11.98,254.85 14.50,255.20"/>
    </edge>
    <edge id=":RW1_c0" function="crossing" crossingEdges="RW1RW4 RW4RW1">
        <lane id=":RW1_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="10.50,268.40 -10.50,268.40" outlineShape="10.60,270.40 -10.60,270.40 -10.50,266.40 14.50,266.40 13.28,266.51 12.28,266.84 11.50,267.40 10.94,268.18 10.61,269.18"/>
    </edge>
    <edge id=":RW1_c1" function="crossing" crossingEdges="RW1A1 A1RW1">
        <lane id=":RW1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="12.50,253.60 12.50,266.40" outlineShape="14.50,253.50 14.50,266.40 10.50,270.40 13.00,270.40 14.50,268.90 14.50,266.40 10.50,270.40 10.50,249.60 10.61,250.82 10.94,251.82 11.50,252.60 12.28,253.16 13.28,253.49"/>
    </edge>
    <edge id=":RW1_c2" function="crossing" crossingEdges="RW1RS1 RS1RW1">
        <lane id=":RW1_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="-10.50,251.60 10.50,251.60" outlineShape="-10.60,249.60 10.60,249.60 14.50,253.60 14.50,251.10 13.00,249.60 10.50,249.60 14.50,253.60 -10.50,253.60"/>
    </edge>
    <edge id=":RW1_w0" function="walkingarea">
        <lane id=":RW1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="-10.50,253.60 -10.50,249.60 -13.00,249.60 -13.00,270.40 -10.50,270.40 -10.50,266.40"/>
    </edge>
    <edge id=":RW1_w1" function="walkingarea">
        <lane id=":RW1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="10.50,270.40 13.00,270.40 14.50,268.90 14.50,266.40 13.28,266.51 12.28,266.84 11.50,267.40 10.94,268.18 10.61,269.18"/>
    </edge>
    <edge id=":RW1_w2" function="walkingarea">
        <lane id=":RW1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="14.50,253.60 14.50,251.10 13.00,249.60 10.50,249.60 10.61,250.82 10.94,251.82 11.50,252.60 12.28,253.16 13.28,253.49"/>
    </edge>
    <edge id=":RW4_0" function="internal">
        <lane id=":RW4_0_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="-8.75,600.40 -8.75,579.60"/>
        <lane id=":RW4_0_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="-5.25,600.40 -5.25,579.60"/>
        <lane id=":RW4_0_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="-1.75,600.40 -1.75,579.60"/>
    </edge>
    <edge id=":RW4_3" function="internal">
        <lane id=":RW4_3_0" index="0" disallow="pedestrian" speed="10.05" length="4.56" width="3.20" shape="-1.75,600.40 -0.88,595.92"/>
    </edge>
    <edge id=":RW4_12" function="internal">
        <lane id=":RW4_12_0" index="0" disallow="pedestrian" speed="10.05" length="18.32" width="3.20" shape="-0.88,595.92 -0.73,595.15 2.31,591.40 7.39,589.15 14.50,588.40"/>
    </edge>
    <edge id=":RW4_4" function="internal">
        <lane id=":RW4_4_0" index="0" disallow="pedestrian" speed="6.55" length="4.86" width="3.50" shape="14.50,594.80 11.98,595.15 10.19,596.20 10.06,596.40"/>
        <lane id=":RW4_4_1" index="1" disallow="pedestrian" speed="8.10" length="10.49" width="3.50" shape="14.50,591.60 10.45,592.15 7.56,593.80 5.92,596.40"/>
    </edge>
    <edge id=":RW4_6" function="internal">
        <lane id=":RW4_6_0" index="0" disallow="pedestrian" speed="10.64" length="21.80" width="3.50" shape="14.50,591.60 5.86,590.85 -0.31,588.60 -4.02,584.85 -4.31,583.60"/>
        <lane id=":RW4_6_1" index="1" disallow="pedestrian" speed="10.03" length="18.81" width="3.50" shape="14.50,591.60 7.39,590.85 2.31,588.60 -0.73,584.85 -0.98,583.60"/>
    </edge>
    <edge id=":RW4_13" function="internal">
        <lane id=":RW4_13_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" width="3.50" shape="10.06,596.40 9.11,597.95 8.75,600.40"/>
        <lane id=":RW4_13_1" index="1" disallow="pedestrian" speed="8.10" length="4.07" width="3.50" shape="5.92,596.40 5.83,596.55 5.25,600.40"/>
    </edge>
    <edge id=":RW4_14" function="internal">
        <lane id=":RW4_14_0" index="0" disallow="pedestrian" speed="10.64" length="4.11" width="3.50" shape="-4.31,583.60 -5.25,579.60"/>
        <lane id=":RW4_14_1" index="1" disallow="pedestrian" speed="10.03" length="4.07" width="3.50" shape="-0.98,583.60 -1.75,579.60"/>
    </edge>
    <edge id=":RW4_8" function="internal">
        <lane id=":RW4_8_0" index="0" disallow="pedestrian" speed="6.58" length="4.89" width="3.20" shape="8.75,579.60 9.11,582.05 10.19,583.80 10.50,583.98"/>
    </edge>
    <edge id=":RW4_9" function="internal">
        <lane id=":RW4_9_0" index="0" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="8.75,579.60 8.75,600.40"/>
        <lane id=":RW4_9_1" index="1" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="5.25,579.60 5.25,600.40"/>
        <lane id=":RW4_9_2" index="2" disallow="pedestrian" speed="16.67" length="20.80" width="3.50" shape="1.75,579.60 1.75,600.40"/>
    </edge>
    <edge id=":RW4_15" function="internal">
        <lane id=":RW4_15_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.20" shape="10.50,583.98 11.98,584.85 14.50,585.20"/>
    </edge>
    <edge id=":RW4_c0" function="crossing" crossingEdges="RW4RN1 RN1RW4">
        <lane id=":RW4_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="10.50,598.40 -10.50,598.40" outlineShape="10.60,600.40 -10.60,600.40 -10.50,596.40 14.50,596.40 13.28,596.51 12.28,596.84 11.50,597.40 10.94,598.18 10.61,599.18"/>
    </edge>
    <edge id=":RW4_c1" function="crossing" crossingEdges="RW4A4 A4RW4">
        <lane id=":RW4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="12.50,583.60 12.50,596.40" outlineShape="14.50,583.60 14.50,596.40 10.50,600.40 13.00,600.40 14.50,598.90 14.50,596.40 10.50,600.40 10.50,579.60 10.61,580.82 10.94,581.82 11.50,582.60 12.28,583.16 13.28,583.49"/>
    </edge>
    <edge id=":RW4_c2" function="crossing" crossingEdges="RW4RW1 RW1RW4">
        <lane id=":RW4_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="-10.50,581.60 10.50,581.60" outlineShape="-10.60,579.60 10.60,579.60 14.50,583.60 14.50,581.10 13.00,579.60 10.50,579.60 14.50,583.60 -10.50,583.60"/>
    </edge>
    <edge id=":RW4_w0" function="walkingarea">
        <lane id=":RW4_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.33" width="4.00" shape="-10.50,583.60 -10.50,579.60 -13.00,579.60 -13.00,600.40 -10.50,600.40 -10.50,596.40"/>
    </edge>
    <edge id=":RW4_w1" function="walkingarea">
        <lane id=":RW4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="10.50,600.40 13.00,600.40 14.50,598.90 14.50,596.40 13.28,596.51 12.28,596.84 11.50,597.40 10.94,598.18 10.61,599.18"/>
    </edge>
    <edge id=":RW4_w2" function="walkingarea">
        <lane id=":RW4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="14.50,583.60 14.50,581.10 13.00,579.60 10.50,579.60 10.61,580.82 10.94,581.82 11.50,582.60 12.28,583.16 13.28,583.49"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="5" type="avenue2">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="157.65,158.90 157.65,249.60"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="154.80,158.90 154.80,249.60"/>
        <lane id="A0A1_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="151.60,158.90 151.60,249.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="5" type="avenue2">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="158.90,142.35 249.60,142.35"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="158.90,145.20 249.60,145.20"/>
        <lane id="A0B0_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="158.90,148.40 249.60,148.40"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="5" type="avenue2">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="142.35,249.60 142.35,158.90"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="145.20,249.60 145.20,158.90"/>
        <lane id="A1A0_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="148.40,249.60 148.40,158.90"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="5" type="avenue2">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="157.65,270.40 157.65,359.60"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="154.80,270.40 154.80,359.60"/>
        <lane id="A1A2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="151.60,270.40 151.60,359.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="5" type="avenue2">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="160.40,252.35 249.60,252.35"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="160.40,255.20 249.60,255.20"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="160.40,258.40 249.60,258.40"/>
    </edge>
    <edge id="A1RW1" from="A1" to="RW1" priority="5" type="avenue2">
        <lane id="A1RW1_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="139.60,267.65 14.50,267.65"/>
        <lane id="A1RW1_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="139.60,264.80 14.50,264.80"/>
        <lane id="A1RW1_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="139.60,261.60 14.50,261.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="5" type="avenue2">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="142.35,359.60 142.35,270.40"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="145.20,359.60 145.20,270.40"/>
        <lane id="A2A1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="148.40,359.60 148.40,270.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="5" type="avenue2">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="157.65,380.40 157.65,469.60"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="154.80,380.40 154.80,469.60"/>
        <lane id="A2A3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="151.60,380.40 151.60,469.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="5" type="avenue2">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="160.40,362.35 249.60,362.35"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="160.40,365.20 249.60,365.20"/>
        <lane id="A2B2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="160.40,368.40 249.60,368.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="5" type="avenue2">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="142.35,469.60 142.35,380.40"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="145.20,469.60 145.20,380.40"/>
        <lane id="A3A2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="148.40,469.60 148.40,380.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="5" type="avenue2">
        <lane id="A3A4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="157.65,490.40 157.65,579.60"/>
        <lane id="A3A4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="154.80,490.40 154.80,579.60"/>
        <lane id="A3A4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="151.60,490.40 151.60,579.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="5" type="avenue2">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="160.40,472.35 249.60,472.35"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="160.40,475.20 249.60,475.20"/>
        <lane id="A3B3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="160.40,478.40 249.60,478.40"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="5" type="avenue2">
        <lane id="A4A3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="142.35,579.60 142.35,490.40"/>
        <lane id="A4A3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="145.20,579.60 145.20,490.40"/>
        <lane id="A4A3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="148.40,579.60 148.40,490.40"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="5" type="avenue2">
        <lane id="A4A5_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="157.65,600.40 157.65,691.10"/>
        <lane id="A4A5_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="154.80,600.40 154.80,691.10"/>
        <lane id="A4A5_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="151.60,600.40 151.60,691.10"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="5" type="avenue2">
        <lane id="A4B4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="160.40,582.35 249.60,582.35"/>
        <lane id="A4B4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="160.40,585.20 249.60,585.20"/>
        <lane id="A4B4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="160.40,588.40 249.60,588.40"/>
    </edge>
    <edge id="A4RW4" from="A4" to="RW4" priority="5" type="avenue2">
        <lane id="A4RW4_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="139.60,597.65 14.50,597.65"/>
        <lane id="A4RW4_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="139.60,594.80 14.50,594.80"/>
        <lane id="A4RW4_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="139.60,591.60 14.50,591.60"/>
    </edge>
    <edge id="A5A4" from="A5" to="A4" priority="5" type="avenue2">
        <lane id="A5A4_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="142.35,691.10 142.35,600.40"/>
        <lane id="A5A4_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="145.20,691.10 145.20,600.40"/>
        <lane id="A5A4_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="148.40,691.10 148.40,600.40"/>
    </edge>
    <edge id="A5B5" from="A5" to="B5" priority="5" type="avenue2">
        <lane id="A5B5_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="158.90,692.35 249.60,692.35"/>
        <lane id="A5B5_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="158.90,695.20 249.60,695.20"/>
        <lane id="A5B5_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="158.90,698.40 249.60,698.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="5" type="avenue2">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="249.60,157.65 158.90,157.65"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="249.60,154.80 158.90,154.80"/>
        <lane id="B0A0_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="249.60,151.60 158.90,151.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="5" type="avenue2">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="267.65,160.40 267.65,249.60"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="264.80,160.40 264.80,249.60"/>
        <lane id="B0B1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="261.60,160.40 261.60,249.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="5" type="avenue2">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="270.40,142.35 359.60,142.35"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,145.20 359.60,145.20"/>
        <lane id="B0C0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,148.40 359.60,148.40"/>
    </edge>
    <edge id="B0RS1" from="B0" to="RS1" priority="5" type="avenue2">
        <lane id="B0RS1_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="252.35,139.60 252.35,14.50"/>
        <lane id="B0RS1_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="255.20,139.60 255.20,14.50"/>
        <lane id="B0RS1_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="258.40,139.60 258.40,14.50"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="5" type="avenue2">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="249.60,267.65 160.40,267.65"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="249.60,264.80 160.40,264.80"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="249.60,261.60 160.40,261.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="5" type="avenue2">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="252.35,249.60 252.35,160.40"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="255.20,249.60 255.20,160.40"/>
        <lane id="B1B0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="258.40,249.60 258.40,160.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="5" type="avenue2">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="267.65,270.40 267.65,359.60"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="264.80,270.40 264.80,359.60"/>
        <lane id="B1B2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="261.60,270.40 261.60,359.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="5" type="avenue2">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="270.40,252.35 359.60,252.35"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,255.20 359.60,255.20"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,258.40 359.60,258.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="5" type="avenue2">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="249.60,377.65 160.40,377.65"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="249.60,374.80 160.40,374.80"/>
        <lane id="B2A2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="249.60,371.60 160.40,371.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="5" type="avenue2">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="252.35,359.60 252.35,270.40"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="255.20,359.60 255.20,270.40"/>
        <lane id="B2B1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="258.40,359.60 258.40,270.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="5" type="avenue2">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="267.65,380.40 267.65,469.60"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="264.80,380.40 264.80,469.60"/>
        <lane id="B2B3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="261.60,380.40 261.60,469.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="5" type="avenue2">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="270.40,362.35 359.60,362.35"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,365.20 359.60,365.20"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,368.40 359.60,368.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="5" type="avenue2">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="249.60,487.65 160.40,487.65"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="249.60,484.80 160.40,484.80"/>
        <lane id="B3A3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="249.60,481.60 160.40,481.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="5" type="avenue2">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="252.35,469.60 252.35,380.40"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="255.20,469.60 255.20,380.40"/>
        <lane id="B3B2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="258.40,469.60 258.40,380.40"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="5" type="avenue2">
        <lane id="B3B4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="267.65,490.40 267.65,579.60"/>
        <lane id="B3B4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="264.80,490.40 264.80,579.60"/>
        <lane id="B3B4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="261.60,490.40 261.60,579.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="5" type="avenue2">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="270.40,472.35 359.60,472.35"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,475.20 359.60,475.20"/>
        <lane id="B3C3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,478.40 359.60,478.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="5" type="avenue2">
        <lane id="B4A4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="249.60,597.65 160.40,597.65"/>
        <lane id="B4A4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="249.60,594.80 160.40,594.80"/>
        <lane id="B4A4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="249.60,591.60 160.40,591.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="5" type="avenue2">
        <lane id="B4B3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="252.35,579.60 252.35,490.40"/>
        <lane id="B4B3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="255.20,579.60 255.20,490.40"/>
        <lane id="B4B3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="258.40,579.60 258.40,490.40"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="5" type="avenue2">
        <lane id="B4B5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="267.65,600.40 267.65,689.60"/>
        <lane id="B4B5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="264.80,600.40 264.80,689.60"/>
        <lane id="B4B5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="261.60,600.40 261.60,689.60"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="5" type="avenue2">
        <lane id="B4C4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="270.40,582.35 359.60,582.35"/>
        <lane id="B4C4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,585.20 359.60,585.20"/>
        <lane id="B4C4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,588.40 359.60,588.40"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="5" type="avenue2">
        <lane id="B5A5_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="249.60,707.65 158.90,707.65"/>
        <lane id="B5A5_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="249.60,704.80 158.90,704.80"/>
        <lane id="B5A5_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="249.60,701.60 158.90,701.60"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="5" type="avenue2">
        <lane id="B5B4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="252.35,689.60 252.35,600.40"/>
        <lane id="B5B4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="255.20,689.60 255.20,600.40"/>
        <lane id="B5B4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="258.40,689.60 258.40,600.40"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="5" type="avenue2">
        <lane id="B5C5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="270.40,692.35 359.60,692.35"/>
        <lane id="B5C5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,695.20 359.60,695.20"/>
        <lane id="B5C5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="270.40,698.40 359.60,698.40"/>
    </edge>
    <edge id="B5RN1" from="B5" to="RN1" priority="5" type="avenue2">
        <lane id="B5RN1_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="267.65,710.40 267.65,835.50"/>
        <lane id="B5RN1_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="264.80,710.40 264.80,835.50"/>
        <lane id="B5RN1_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="261.60,710.40 261.60,835.50"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="5" type="avenue2">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="359.60,157.65 270.40,157.65"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,154.80 270.40,154.80"/>
        <lane id="C0B0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,151.60 270.40,151.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="5" type="avenue2">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="377.65,160.40 377.65,249.60"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="374.80,160.40 374.80,249.60"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="371.60,160.40 371.60,249.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="5" type="avenue2">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="380.40,142.35 469.60,142.35"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,145.20 469.60,145.20"/>
        <lane id="C0D0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,148.40 469.60,148.40"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="5" type="avenue2">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="359.60,267.65 270.40,267.65"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,264.80 270.40,264.80"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,261.60 270.40,261.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="5" type="avenue2">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="362.35,249.60 362.35,160.40"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="365.20,249.60 365.20,160.40"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="368.40,249.60 368.40,160.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="5" type="avenue2">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="377.65,270.40 377.65,359.60"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="374.80,270.40 374.80,359.60"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="371.60,270.40 371.60,359.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="5" type="avenue2">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="380.40,252.35 469.60,252.35"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,255.20 469.60,255.20"/>
        <lane id="C1D1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,258.40 469.60,258.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="5" type="avenue2">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="359.60,377.65 270.40,377.65"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,374.80 270.40,374.80"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,371.60 270.40,371.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="5" type="avenue2">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="362.35,359.60 362.35,270.40"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="365.20,359.60 365.20,270.40"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="368.40,359.60 368.40,270.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="5" type="avenue2">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="377.65,380.40 377.65,469.60"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="374.80,380.40 374.80,469.60"/>
        <lane id="C2C3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="371.60,380.40 371.60,469.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="5" type="avenue2">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="380.40,362.35 469.60,362.35"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,365.20 469.60,365.20"/>
        <lane id="C2D2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,368.40 469.60,368.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="5" type="avenue2">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="359.60,487.65 270.40,487.65"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,484.80 270.40,484.80"/>
        <lane id="C3B3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,481.60 270.40,481.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="5" type="avenue2">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="362.35,469.60 362.35,380.40"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="365.20,469.60 365.20,380.40"/>
        <lane id="C3C2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="368.40,469.60 368.40,380.40"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="5" type="avenue2">
        <lane id="C3C4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="377.65,490.40 377.65,579.60"/>
        <lane id="C3C4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="374.80,490.40 374.80,579.60"/>
        <lane id="C3C4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="371.60,490.40 371.60,579.60"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="5" type="avenue2">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="380.40,472.35 469.60,472.35"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,475.20 469.60,475.20"/>
        <lane id="C3D3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,478.40 469.60,478.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="5" type="avenue2">
        <lane id="C4B4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="359.60,597.65 270.40,597.65"/>
        <lane id="C4B4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,594.80 270.40,594.80"/>
        <lane id="C4B4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,591.60 270.40,591.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="5" type="avenue2">
        <lane id="C4C3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="362.35,579.60 362.35,490.40"/>
        <lane id="C4C3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="365.20,579.60 365.20,490.40"/>
        <lane id="C4C3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="368.40,579.60 368.40,490.40"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="5" type="avenue2">
        <lane id="C4C5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="377.65,600.40 377.65,689.60"/>
        <lane id="C4C5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="374.80,600.40 374.80,689.60"/>
        <lane id="C4C5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="371.60,600.40 371.60,689.60"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="5" type="avenue2">
        <lane id="C4D4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="380.40,582.35 469.60,582.35"/>
        <lane id="C4D4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,585.20 469.60,585.20"/>
        <lane id="C4D4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,588.40 469.60,588.40"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="5" type="avenue2">
        <lane id="C5B5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="359.60,707.65 270.40,707.65"/>
        <lane id="C5B5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,704.80 270.40,704.80"/>
        <lane id="C5B5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="359.60,701.60 270.40,701.60"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="5" type="avenue2">
        <lane id="C5C4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="362.35,689.60 362.35,600.40"/>
        <lane id="C5C4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="365.20,689.60 365.20,600.40"/>
        <lane id="C5C4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="368.40,689.60 368.40,600.40"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="5" type="avenue2">
        <lane id="C5D5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="380.40,692.35 469.60,692.35"/>
        <lane id="C5D5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,695.20 469.60,695.20"/>
        <lane id="C5D5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="380.40,698.40 469.60,698.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="5" type="avenue2">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="469.60,157.65 380.40,157.65"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,154.80 380.40,154.80"/>
        <lane id="D0C0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,151.60 380.40,151.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="5" type="avenue2">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="487.65,160.40 487.65,249.60"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="484.80,160.40 484.80,249.60"/>
        <lane id="D0D1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="481.60,160.40 481.60,249.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="5" type="avenue2">
        <lane id="D0E0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="490.40,142.35 579.60,142.35"/>
        <lane id="D0E0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,145.20 579.60,145.20"/>
        <lane id="D0E0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,148.40 579.60,148.40"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="5" type="avenue2">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="469.60,267.65 380.40,267.65"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,264.80 380.40,264.80"/>
        <lane id="D1C1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,261.60 380.40,261.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="5" type="avenue2">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="472.35,249.60 472.35,160.40"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="475.20,249.60 475.20,160.40"/>
        <lane id="D1D0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="478.40,249.60 478.40,160.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="5" type="avenue2">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="487.65,270.40 487.65,359.60"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="484.80,270.40 484.80,359.60"/>
        <lane id="D1D2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="481.60,270.40 481.60,359.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="5" type="avenue2">
        <lane id="D1E1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="490.40,252.35 579.60,252.35"/>
        <lane id="D1E1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,255.20 579.60,255.20"/>
        <lane id="D1E1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,258.40 579.60,258.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="5" type="avenue2">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="469.60,377.65 380.40,377.65"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,374.80 380.40,374.80"/>
        <lane id="D2C2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,371.60 380.40,371.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="5" type="avenue2">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="472.35,359.60 472.35,270.40"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="475.20,359.60 475.20,270.40"/>
        <lane id="D2D1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="478.40,359.60 478.40,270.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="5" type="avenue2">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="487.65,380.40 487.65,469.60"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="484.80,380.40 484.80,469.60"/>
        <lane id="D2D3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="481.60,380.40 481.60,469.60"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="5" type="avenue2">
        <lane id="D2E2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="490.40,362.35 579.60,362.35"/>
        <lane id="D2E2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,365.20 579.60,365.20"/>
        <lane id="D2E2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,368.40 579.60,368.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="5" type="avenue2">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="469.60,487.65 380.40,487.65"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,484.80 380.40,484.80"/>
        <lane id="D3C3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,481.60 380.40,481.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="5" type="avenue2">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="472.35,469.60 472.35,380.40"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="475.20,469.60 475.20,380.40"/>
        <lane id="D3D2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="478.40,469.60 478.40,380.40"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="5" type="avenue2">
        <lane id="D3D4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="487.65,490.40 487.65,579.60"/>
        <lane id="D3D4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="484.80,490.40 484.80,579.60"/>
        <lane id="D3D4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="481.60,490.40 481.60,579.60"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="5" type="avenue2">
        <lane id="D3E3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="490.40,472.35 579.60,472.35"/>
        <lane id="D3E3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,475.20 579.60,475.20"/>
        <lane id="D3E3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,478.40 579.60,478.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="5" type="avenue2">
        <lane id="D4C4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="469.60,597.65 380.40,597.65"/>
        <lane id="D4C4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,594.80 380.40,594.80"/>
        <lane id="D4C4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,591.60 380.40,591.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="5" type="avenue2">
        <lane id="D4D3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="472.35,579.60 472.35,490.40"/>
        <lane id="D4D3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="475.20,579.60 475.20,490.40"/>
        <lane id="D4D3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="478.40,579.60 478.40,490.40"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="5" type="avenue2">
        <lane id="D4D5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="487.65,600.40 487.65,689.60"/>
        <lane id="D4D5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="484.80,600.40 484.80,689.60"/>
        <lane id="D4D5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="481.60,600.40 481.60,689.60"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="5" type="avenue2">
        <lane id="D4E4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="490.40,582.35 579.60,582.35"/>
        <lane id="D4E4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,585.20 579.60,585.20"/>
        <lane id="D4E4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,588.40 579.60,588.40"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="5" type="avenue2">
        <lane id="D5C5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="469.60,707.65 380.40,707.65"/>
        <lane id="D5C5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,704.80 380.40,704.80"/>
        <lane id="D5C5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="469.60,701.60 380.40,701.60"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="5" type="avenue2">
        <lane id="D5D4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="472.35,689.60 472.35,600.40"/>
        <lane id="D5D4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="475.20,689.60 475.20,600.40"/>
        <lane id="D5D4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="478.40,689.60 478.40,600.40"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="5" type="avenue2">
        <lane id="D5E5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="490.40,692.35 579.60,692.35"/>
        <lane id="D5E5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,695.20 579.60,695.20"/>
        <lane id="D5E5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="490.40,698.40 579.60,698.40"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="5" type="avenue2">
        <lane id="E0D0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="579.60,157.65 490.40,157.65"/>
        <lane id="E0D0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,154.80 490.40,154.80"/>
        <lane id="E0D0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,151.60 490.40,151.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="5" type="avenue2">
        <lane id="E0E1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="597.65,160.40 597.65,249.60"/>
        <lane id="E0E1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="594.80,160.40 594.80,249.60"/>
        <lane id="E0E1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="591.60,160.40 591.60,249.60"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="5" type="avenue2">
        <lane id="E0F0_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="600.40,142.35 691.10,142.35"/>
        <lane id="E0F0_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="600.40,145.20 691.10,145.20"/>
        <lane id="E0F0_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="600.40,148.40 691.10,148.40"/>
    </edge>
    <edge id="E0RS4" from="E0" to="RS4" priority="5" type="avenue2">
        <lane id="E0RS4_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="582.35,139.60 582.35,14.50"/>
        <lane id="E0RS4_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="585.20,139.60 585.20,14.50"/>
        <lane id="E0RS4_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="588.40,139.60 588.40,14.50"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="5" type="avenue2">
        <lane id="E1D1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="579.60,267.65 490.40,267.65"/>
        <lane id="E1D1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,264.80 490.40,264.80"/>
        <lane id="E1D1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,261.60 490.40,261.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="5" type="avenue2">
        <lane id="E1E0_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="582.35,249.60 582.35,160.40"/>
        <lane id="E1E0_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="585.20,249.60 585.20,160.40"/>
        <lane id="E1E0_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="588.40,249.60 588.40,160.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="5" type="avenue2">
        <lane id="E1E2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="597.65,270.40 597.65,359.60"/>
        <lane id="E1E2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="594.80,270.40 594.80,359.60"/>
        <lane id="E1E2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="591.60,270.40 591.60,359.60"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="5" type="avenue2">
        <lane id="E1F1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="600.40,252.35 689.60,252.35"/>
        <lane id="E1F1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="600.40,255.20 689.60,255.20"/>
        <lane id="E1F1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="600.40,258.40 689.60,258.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="5" type="avenue2">
        <lane id="E2D2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="579.60,377.65 490.40,377.65"/>
        <lane id="E2D2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,374.80 490.40,374.80"/>
        <lane id="E2D2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,371.60 490.40,371.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="5" type="avenue2">
        <lane id="E2E1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="582.35,359.60 582.35,270.40"/>
        <lane id="E2E1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="585.20,359.60 585.20,270.40"/>
        <lane id="E2E1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="588.40,359.60 588.40,270.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="5" type="avenue2">
        <lane id="E2E3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="597.65,380.40 597.65,469.60"/>
        <lane id="E2E3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="594.80,380.40 594.80,469.60"/>
        <lane id="E2E3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="591.60,380.40 591.60,469.60"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="5" type="avenue2">
        <lane id="E2F2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="600.40,362.35 689.60,362.35"/>
        <lane id="E2F2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="600.40,365.20 689.60,365.20"/>
        <lane id="E2F2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="600.40,368.40 689.60,368.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="5" type="avenue2">
        <lane id="E3D3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="579.60,487.65 490.40,487.65"/>
        <lane id="E3D3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,484.80 490.40,484.80"/>
        <lane id="E3D3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,481.60 490.40,481.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="5" type="avenue2">
        <lane id="E3E2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="582.35,469.60 582.35,380.40"/>
        <lane id="E3E2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="585.20,469.60 585.20,380.40"/>
        <lane id="E3E2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="588.40,469.60 588.40,380.40"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="5" type="avenue2">
        <lane id="E3E4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="597.65,490.40 597.65,579.60"/>
        <lane id="E3E4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="594.80,490.40 594.80,579.60"/>
        <lane id="E3E4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="591.60,490.40 591.60,579.60"/>
    </edge>
    <edge id="E3F3" from="E3" to="F3" priority="5" type="avenue2">
        <lane id="E3F3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="600.40,472.35 689.60,472.35"/>
        <lane id="E3F3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="600.40,475.20 689.60,475.20"/>
        <lane id="E3F3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="600.40,478.40 689.60,478.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="5" type="avenue2">
        <lane id="E4D4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="579.60,597.65 490.40,597.65"/>
        <lane id="E4D4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,594.80 490.40,594.80"/>
        <lane id="E4D4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,591.60 490.40,591.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="5" type="avenue2">
        <lane id="E4E3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="582.35,579.60 582.35,490.40"/>
        <lane id="E4E3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="585.20,579.60 585.20,490.40"/>
        <lane id="E4E3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="588.40,579.60 588.40,490.40"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="5" type="avenue2">
        <lane id="E4E5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="597.65,600.40 597.65,689.60"/>
        <lane id="E4E5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="594.80,600.40 594.80,689.60"/>
        <lane id="E4E5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="591.60,600.40 591.60,689.60"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="5" type="avenue2">
        <lane id="E4F4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="600.40,582.35 689.60,582.35"/>
        <lane id="E4F4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="600.40,585.20 689.60,585.20"/>
        <lane id="E4F4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="600.40,588.40 689.60,588.40"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="5" type="avenue2">
        <lane id="E5D5_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="579.60,707.65 490.40,707.65"/>
        <lane id="E5D5_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,704.80 490.40,704.80"/>
        <lane id="E5D5_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="579.60,701.60 490.40,701.60"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="5" type="avenue2">
        <lane id="E5E4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="582.35,689.60 582.35,600.40"/>
        <lane id="E5E4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="585.20,689.60 585.20,600.40"/>
        <lane id="E5E4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="588.40,689.60 588.40,600.40"/>
    </edge>
    <edge id="E5F5" from="E5" to="F5" priority="5" type="avenue2">
        <lane id="E5F5_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="600.40,692.35 691.10,692.35"/>
        <lane id="E5F5_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="600.40,695.20 691.10,695.20"/>
        <lane id="E5F5_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="600.40,698.40 691.10,698.40"/>
    </edge>
    <edge id="E5RN4" from="E5" to="RN4" priority="5" type="avenue2">
        <lane id="E5RN4_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="597.65,710.40 597.65,835.50"/>
        <lane id="E5RN4_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="594.80,710.40 594.80,835.50"/>
        <lane id="E5RN4_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="591.60,710.40 591.60,835.50"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="5" type="avenue2">
        <lane id="F0E0_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="691.10,157.65 600.40,157.65"/>
        <lane id="F0E0_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="691.10,154.80 600.40,154.80"/>
        <lane id="F0E0_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="691.10,151.60 600.40,151.60"/>
    </edge>
    <edge id="F0F1" from="F0" to="F1" priority="5" type="avenue2">
        <lane id="F0F1_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="707.65,158.90 707.65,249.60"/>
        <lane id="F0F1_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="704.80,158.90 704.80,249.60"/>
        <lane id="F0F1_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="701.60,158.90 701.60,249.60"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="5" type="avenue2">
        <lane id="F1E1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="689.60,267.65 600.40,267.65"/>
        <lane id="F1E1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="689.60,264.80 600.40,264.80"/>
        <lane id="F1E1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="689.60,261.60 600.40,261.60"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="5" type="avenue2">
        <lane id="F1F0_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="692.35,249.60 692.35,158.90"/>
        <lane id="F1F0_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="695.20,249.60 695.20,158.90"/>
        <lane id="F1F0_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="698.40,249.60 698.40,158.90"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="5" type="avenue2">
        <lane id="F1F2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="707.65,270.40 707.65,359.60"/>
        <lane id="F1F2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="704.80,270.40 704.80,359.60"/>
        <lane id="F1F2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="701.60,270.40 701.60,359.60"/>
    </edge>
    <edge id="F1RE1" from="F1" to="RE1" priority="5" type="avenue2">
        <lane id="F1RE1_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="710.40,252.35 835.50,252.35"/>
        <lane id="F1RE1_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="710.40,255.20 835.50,255.20"/>
        <lane id="F1RE1_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="710.40,258.40 835.50,258.40"/>
    </edge>
    <edge id="F2E2" from="F2" to="E2" priority="5" type="avenue2">
        <lane id="F2E2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="689.60,377.65 600.40,377.65"/>
        <lane id="F2E2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="689.60,374.80 600.40,374.80"/>
        <lane id="F2E2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="689.60,371.60 600.40,371.60"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="5" type="avenue2">
        <lane id="F2F1_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="692.35,359.60 692.35,270.40"/>
        <lane id="F2F1_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="695.20,359.60 695.20,270.40"/>
        <lane id="F2F1_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="698.40,359.60 698.40,270.40"/>
    </edge>
    <edge id="F2F3" from="F2" to="F3" priority="5" type="avenue2">
        <lane id="F2F3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="707.65,380.40 707.65,469.60"/>
        <lane id="F2F3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="704.80,380.40 704.80,469.60"/>
        <lane id="F2F3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="701.60,380.40 701.60,469.60"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="5" type="avenue2">
        <lane id="F3E3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="689.60,487.65 600.40,487.65"/>
        <lane id="F3E3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="689.60,484.80 600.40,484.80"/>
        <lane id="F3E3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="689.60,481.60 600.40,481.60"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="5" type="avenue2">
        <lane id="F3F2_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="692.35,469.60 692.35,380.40"/>
        <lane id="F3F2_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="695.20,469.60 695.20,380.40"/>
        <lane id="F3F2_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="698.40,469.60 698.40,380.40"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="5" type="avenue2">
        <lane id="F3F4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="707.65,490.40 707.65,579.60"/>
        <lane id="F3F4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="704.80,490.40 704.80,579.60"/>
        <lane id="F3F4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="701.60,490.40 701.60,579.60"/>
    </edge>
    <edge id="F4E4" from="F4" to="E4" priority="5" type="avenue2">
        <lane id="F4E4_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="689.60,597.65 600.40,597.65"/>
        <lane id="F4E4_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="689.60,594.80 600.40,594.80"/>
        <lane id="F4E4_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="689.60,591.60 600.40,591.60"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="5" type="avenue2">
        <lane id="F4F3_0" index="0" allow="pedestrian" speed="13.89" length="89.20" width="2.50" shape="692.35,579.60 692.35,490.40"/>
        <lane id="F4F3_1" index="1" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="695.20,579.60 695.20,490.40"/>
        <lane id="F4F3_2" index="2" disallow="pedestrian" speed="13.89" length="89.20" width="3.20" shape="698.40,579.60 698.40,490.40"/>
    </edge>
    <edge id="F4F5" from="F4" to="F5" priority="5" type="avenue2">
        <lane id="F4F5_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="707.65,600.40 707.65,691.10"/>
        <lane id="F4F5_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="704.80,600.40 704.80,691.10"/>
        <lane id="F4F5_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="701.60,600.40 701.60,691.10"/>
    </edge>
    <edge id="F4RE4" from="F4" to="RE4" priority="5" type="avenue2">
        <lane id="F4RE4_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="710.40,582.35 835.50,582.35"/>
        <lane id="F4RE4_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="710.40,585.20 835.50,585.20"/>
        <lane id="F4RE4_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="710.40,588.40 835.50,588.40"/>
    </edge>
    <edge id="F5E5" from="F5" to="E5" priority="5" type="avenue2">
        <lane id="F5E5_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="691.10,707.65 600.40,707.65"/>
        <lane id="F5E5_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="691.10,704.80 600.40,704.80"/>
        <lane id="F5E5_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="691.10,701.60 600.40,701.60"/>
    </edge>
    <edge id="F5F4" from="F5" to="F4" priority="5" type="avenue2">
        <lane id="F5F4_0" index="0" allow="pedestrian" speed="13.89" length="90.70" width="2.50" shape="692.35,691.10 692.35,600.40"/>
        <lane id="F5F4_1" index="1" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="695.20,691.10 695.20,600.40"/>
        <lane id="F5F4_2" index="2" disallow="pedestrian" speed="13.89" length="90.70" width="3.20" shape="698.40,691.10 698.40,600.40"/>
    </edge>
    <edge id="RE1F1" from="RE1" to="F1" priority="5" type="avenue2">
        <lane id="RE1F1_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="835.50,267.65 710.40,267.65"/>
        <lane id="RE1F1_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="835.50,264.80 710.40,264.80"/>
        <lane id="RE1F1_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="835.50,261.60 710.40,261.60"/>
    </edge>
    <edge id="RE1RE4" from="RE1" to="RE4" priority="7" type="ring3">
        <lane id="RE1RE4_0" index="0" allow="pedestrian" speed="16.67" length="309.20" width="2.50" shape="861.75,270.40 861.75,579.60"/>
        <lane id="RE1RE4_1" index="1" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="858.75,270.40 858.75,579.60"/>
        <lane id="RE1RE4_2" index="2" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="855.25,270.40 855.25,579.60"/>
        <lane id="RE1RE4_3" index="3" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="851.75,270.40 851.75,579.60"/>
    </edge>
    <edge id="RE1RS4" from="RE1" to="RS4" priority="7" type="ring3" shape="850.00,260.00 850.00,80.00 848.78,66.11 845.18,52.64 839.28,40.00 831.28,28.58 821.42,18.72 810.00,10.72 797.36,4.82 783.89,1.22 770.00,0.00 590.00,0.00">
        <lane id="RE1RS4_0" index="0" allow="pedestrian" speed="16.67" length="453.88" width="2.50" shape="838.25,249.60 838.25,80.52 837.16,68.16 834.10,56.67 829.07,45.90 822.25,36.16 813.84,27.75 804.10,20.93 793.33,15.90 781.84,12.84 769.48,11.75 600.40,11.75"/>
        <lane id="RE1RS4_1" index="1" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="841.25,249.60 841.25,80.38 840.13,67.63 836.93,55.64 831.67,44.39 824.55,34.23 815.77,25.45 805.61,18.33 794.36,13.07 782.37,9.87 769.62,8.75 600.40,8.75"/>
        <lane id="RE1RS4_2" index="2" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="844.75,249.60 844.75,80.23 843.59,67.02 840.23,54.44 834.72,42.64 827.24,31.97 818.03,22.76 807.36,15.28 795.56,9.77 782.98,6.41 769.77,5.25 600.40,5.25"/>
        <lane id="RE1RS4_3" index="3" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="848.25,249.60 848.25,80.08 847.05,66.41 843.53,53.24 837.76,40.88 829.93,29.71 820.29,20.07 809.12,12.24 796.76,6.47 783.59,2.95 769.92,1.75 600.40,1.75"/>
    </edge>
    <edge id="RE4F4" from="RE4" to="F4" priority="5" type="avenue2">
        <lane id="RE4F4_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="835.50,597.65 710.40,597.65"/>
        <lane id="RE4F4_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="835.50,594.80 710.40,594.80"/>
        <lane id="RE4F4_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="835.50,591.60 710.40,591.60"/>
    </edge>
    <edge id="RE4RE1" from="RE4" to="RE1" priority="7" type="ring3">
        <lane id="RE4RE1_0" index="0" allow="pedestrian" speed="16.67" length="309.20" width="2.50" shape="838.25,579.60 838.25,270.40"/>
        <lane id="RE4RE1_1" index="1" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="841.25,579.60 841.25,270.40"/>
        <lane id="RE4RE1_2" index="2" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="844.75,579.60 844.75,270.40"/>
        <lane id="RE4RE1_3" index="3" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="848.25,579.60 848.25,270.40"/>
    </edge>
    <edge id="RE4RN4" from="RE4" to="RN4" priority="7" type="ring3" shape="850.00,590.00 850.00,770.00 848.78,783.89 845.18,797.36 839.28,810.00 831.28,821.42 821.42,831.28 810.00,839.28 797.36,845.18 783.89,848.78 770.00,850.00 590.00,850.00">
        <lane id="RE4RN4_0" index="0" allow="pedestrian" speed="16.67" length="475.53" width="2.50" shape="861.75,600.40 861.75,770.52 860.40,785.94 856.26,801.39 849.49,815.90 840.31,829.00 829.00,840.31 815.90,849.49 801.39,856.26 785.94,860.40 770.52,861.75 600.40,861.75"/>
        <lane id="RE4RN4_1" index="1" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="858.75,600.40 858.75,770.38 857.43,785.41 853.43,800.36 846.89,814.39 838.01,827.07 827.07,838.01 814.39,846.89 800.36,853.43 785.41,857.43 770.38,858.75 600.40,858.75"/>
        <lane id="RE4RN4_2" index="2" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="855.25,600.40 855.25,770.23 853.97,784.80 850.13,799.16 843.84,812.64 835.32,824.81 824.81,835.32 812.64,843.84 799.16,850.13 784.80,853.97 770.23,855.25 600.40,855.25"/>
        <lane id="RE4RN4_3" index="3" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="851.75,600.40 851.75,770.08 850.51,784.19 846.83,797.96 840.80,810.88 832.63,822.55 822.55,832.63 810.88,840.80 797.96,846.83 784.19,850.51 770.08,851.75 600.40,851.75"/>
    </edge>
    <edge id="RN1B5" from="RN1" to="B5" priority="5" type="avenue2">
        <lane id="RN1B5_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="252.35,835.50 252.35,710.40"/>
        <lane id="RN1B5_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="255.20,835.50 255.20,710.40"/>
        <lane id="RN1B5_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="258.40,835.50 258.40,710.40"/>
    </edge>
    <edge id="RN1RN4" from="RN1" to="RN4" priority="7" type="ring3">
        <lane id="RN1RN4_0" index="0" allow="pedestrian" speed="16.67" length="309.20" width="2.50" shape="270.40,838.25 579.60,838.25"/>
        <lane id="RN1RN4_1" index="1" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="270.40,841.25 579.60,841.25"/>
        <lane id="RN1RN4_2" index="2" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="270.40,844.75 579.60,844.75"/>
        <lane id="RN1RN4_3" index="3" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="270.40,848.25 579.60,848.25"/>
    </edge>
    <edge id="RN1RW4" from="RN1" to="RW4" priority="7" type="ring3" shape="260.00,850.00 80.00,850.00 66.11,848.78 52.64,845.18 40.00,839.28 28.58,831.28 18.72,821.42 10.72,810.00 4.82,797.36 1.22,783.89 0.00,770.00 0.00,590.00">
        <lane id="RN1RW4_0" index="0" allow="pedestrian" speed="16.67" length="475.53" width="2.50" shape="249.60,861.75 79.48,861.75 64.06,860.40 48.61,856.26 34.10,849.49 21.00,840.31 9.69,829.00 0.51,815.90 -6.26,801.39 -10.40,785.94 -11.75,770.52 -11.75,600.40"/>
        <lane id="RN1RW4_1" index="1" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="249.60,858.75 79.62,858.75 64.59,857.43 49.64,853.43 35.61,846.89 22.93,838.01 11.99,827.07 3.11,814.39 -3.43,800.36 -7.43,785.41 -8.75,770.38 -8.75,600.40"/>
        <lane id="RN1RW4_2" index="2" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="249.60,855.25 79.77,855.25 65.20,853.97 50.84,850.13 37.36,843.84 25.19,835.32 14.68,824.81 6.16,812.64 -0.13,799.16 -3.97,784.80 -5.25,770.23 -5.25,600.40"/>
        <lane id="RN1RW4_3" index="3" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="249.60,851.75 79.92,851.75 65.81,850.51 52.04,846.83 39.12,840.80 27.45,832.63 17.37,822.55 9.20,810.88 3.17,797.96 -0.51,784.19 -1.75,770.08 -1.75,600.40"/>
    </edge>
    <edge id="RN4E5" from="RN4" to="E5" priority="5" type="avenue2">
        <lane id="RN4E5_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="582.35,835.50 582.35,710.40"/>
        <lane id="RN4E5_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="585.20,835.50 585.20,710.40"/>
        <lane id="RN4E5_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="588.40,835.50 588.40,710.40"/>
    </edge>
    <edge id="RN4RE4" from="RN4" to="RE4" priority="7" type="ring3" shape="590.00,850.00 770.00,850.00 783.89,848.78 797.36,845.18 810.00,839.28 821.42,831.28 831.28,821.42 839.28,810.00 845.18,797.36 848.78,783.89 850.00,770.00 850.00,590.00">
        <lane id="RN4RE4_0" index="0" allow="pedestrian" speed="16.67" length="453.88" width="2.50" shape="600.40,838.25 769.48,838.25 781.84,837.16 793.33,834.10 804.10,829.07 813.84,822.25 822.25,813.84 829.07,804.10 834.10,793.33 837.16,781.84 838.25,769.48 838.25,600.40"/>
        <lane id="RN4RE4_1" index="1" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="600.40,841.25 769.62,841.25 782.37,840.13 794.36,836.93 805.61,831.67 815.77,824.55 824.55,815.77 831.67,805.61 836.93,794.36 840.13,782.37 841.25,769.62 841.25,600.40"/>
        <lane id="RN4RE4_2" index="2" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="600.40,844.75 769.77,844.75 782.98,843.59 795.56,840.23 807.36,834.72 818.03,827.24 827.24,818.03 834.72,807.36 840.23,795.56 843.59,782.98 844.75,769.77 844.75,600.40"/>
        <lane id="RN4RE4_3" index="3" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="600.40,848.25 769.92,848.25 783.59,847.05 796.76,843.53 809.12,837.76 820.29,829.93 829.93,820.29 837.76,809.12 843.53,796.76 847.05,783.59 848.25,769.92 848.25,600.40"/>
    </edge>
    <edge id="RN4RN1" from="RN4" to="RN1" priority="7" type="ring3">
        <lane id="RN4RN1_0" index="0" allow="pedestrian" speed="16.67" length="309.20" width="2.50" shape="579.60,861.75 270.40,861.75"/>
        <lane id="RN4RN1_1" index="1" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="579.60,858.75 270.40,858.75"/>
        <lane id="RN4RN1_2" index="2" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="579.60,855.25 270.40,855.25"/>
        <lane id="RN4RN1_3" index="3" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="579.60,851.75 270.40,851.75"/>
    </edge>
    <edge id="RS1B0" from="RS1" to="B0" priority="5" type="avenue2">
        <lane id="RS1B0_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="267.65,14.50 267.65,139.60"/>
        <lane id="RS1B0_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="264.80,14.50 264.80,139.60"/>
        <lane id="RS1B0_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="261.60,14.50 261.60,139.60"/>
    </edge>
    <edge id="RS1RS4" from="RS1" to="RS4" priority="7" type="ring3">
        <lane id="RS1RS4_0" index="0" allow="pedestrian" speed="16.67" length="309.20" width="2.50" shape="270.40,-11.75 579.60,-11.75"/>
        <lane id="RS1RS4_1" index="1" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="270.40,-8.75 579.60,-8.75"/>
        <lane id="RS1RS4_2" index="2" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="270.40,-5.25 579.60,-5.25"/>
        <lane id="RS1RS4_3" index="3" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="270.40,-1.75 579.60,-1.75"/>
    </edge>
    <edge id="RS1RW1" from="RS1" to="RW1" priority="7" type="ring3" shape="260.00,0.00 80.00,0.00 66.11,1.22 52.64,4.82 40.00,10.72 28.58,18.72 18.72,28.58 10.72,40.00 4.82,52.64 1.22,66.11 0.00,80.00 0.00,260.00">
        <lane id="RS1RW1_0" index="0" allow="pedestrian" speed="16.67" length="453.88" width="2.50" shape="249.60,11.75 80.52,11.75 68.16,12.84 56.67,15.90 45.90,20.93 36.16,27.75 27.75,36.16 20.93,45.90 15.90,56.67 12.84,68.16 11.75,80.52 11.75,249.60"/>
        <lane id="RS1RW1_1" index="1" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="249.60,8.75 80.38,8.75 67.63,9.87 55.64,13.07 44.39,18.33 34.23,25.45 25.45,34.23 18.33,44.39 13.07,55.64 9.87,67.63 8.75,80.38 8.75,249.60"/>
        <lane id="RS1RW1_2" index="2" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="249.60,5.25 80.23,5.25 67.02,6.41 54.44,9.77 42.64,15.28 31.97,22.76 22.76,31.97 15.28,42.64 9.77,54.44 6.41,67.02 5.25,80.23 5.25,249.60"/>
        <lane id="RS1RW1_3" index="3" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="249.60,1.75 80.08,1.75 66.41,2.95 53.24,6.47 40.88,12.24 29.71,20.07 20.07,29.71 12.24,40.88 6.47,53.24 2.95,66.41 1.75,80.08 1.75,249.60"/>
    </edge>
    <edge id="RS4E0" from="RS4" to="E0" priority="5" type="avenue2">
        <lane id="RS4E0_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="597.65,14.50 597.65,139.60"/>
        <lane id="RS4E0_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="594.80,14.50 594.80,139.60"/>
        <lane id="RS4E0_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="591.60,14.50 591.60,139.60"/>
    </edge>
    <edge id="RS4RE1" from="RS4" to="RE1" priority="7" type="ring3" shape="590.00,0.00 770.00,0.00 783.89,1.22 797.36,4.82 810.00,10.72 821.42,18.72 831.28,28.58 839.28,40.00 845.18,52.64 848.78,66.11 850.00,80.00 850.00,260.00">
        <lane id="RS4RE1_0" index="0" allow="pedestrian" speed="16.67" length="475.53" width="2.50" shape="600.40,-11.75 770.52,-11.75 785.94,-10.40 801.39,-6.26 815.90,0.51 829.00,9.69 840.31,21.00 849.49,34.10 856.26,48.61 860.40,64.06 861.75,79.48 861.75,249.60"/>
        <lane id="RS4RE1_1" index="1" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="600.40,-8.75 770.38,-8.75 785.41,-7.43 800.36,-3.43 814.39,3.11 827.07,11.99 838.01,22.93 846.89,35.61 853.43,49.64 857.43,64.59 858.75,79.62 858.75,249.60"/>
        <lane id="RS4RE1_2" index="2" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="600.40,-5.25 770.23,-5.25 784.80,-3.97 799.16,-0.13 812.64,6.16 824.81,14.68 835.32,25.19 843.84,37.36 850.13,50.84 853.97,65.20 855.25,79.77 855.25,249.60"/>
        <lane id="RS4RE1_3" index="3" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="600.40,-1.75 770.08,-1.75 784.19,-0.51 797.96,3.17 810.88,9.20 822.55,17.37 832.63,27.45 840.80,39.12 846.83,52.04 850.51,65.81 851.75,79.92 851.75,249.60"/>
    </edge>
    <edge id="RS4RS1" from="RS4" to="RS1" priority="7" type="ring3">
        <lane id="RS4RS1_0" index="0" allow="pedestrian" speed="16.67" length="309.20" width="2.50" shape="579.60,11.75 270.40,11.75"/>
        <lane id="RS4RS1_1" index="1" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="579.60,8.75 270.40,8.75"/>
        <lane id="RS4RS1_2" index="2" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="579.60,5.25 270.40,5.25"/>
        <lane id="RS4RS1_3" index="3" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="579.60,1.75 270.40,1.75"/>
    </edge>
    <edge id="RW1A1" from="RW1" to="A1" priority="5" type="avenue2">
        <lane id="RW1A1_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="14.50,252.35 139.60,252.35"/>
        <lane id="RW1A1_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="14.50,255.20 139.60,255.20"/>
        <lane id="RW1A1_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="14.50,258.40 139.60,258.40"/>
    </edge>
    <edge id="RW1RS1" from="RW1" to="RS1" priority="7" type="ring3" shape="0.00,260.00 0.00,80.00 1.22,66.11 4.82,52.64 10.72,40.00 18.72,28.58 28.58,18.72 40.00,10.72 52.64,4.82 66.11,1.22 80.00,0.00 260.00,0.00">
        <lane id="RW1RS1_0" index="0" allow="pedestrian" speed="16.67" length="475.53" width="2.50" shape="-11.75,249.60 -11.75,79.48 -10.40,64.06 -6.26,48.61 0.51,34.10 9.69,21.00 21.00,9.69 34.10,0.51 48.61,-6.26 64.06,-10.40 79.48,-11.75 249.60,-11.75"/>
        <lane id="RW1RS1_1" index="1" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="-8.75,249.60 -8.75,79.62 -7.43,64.59 -3.43,49.64 3.11,35.61 11.99,22.93 22.93,11.99 35.61,3.11 49.64,-3.43 64.59,-7.43 79.62,-8.75 249.60,-8.75"/>
        <lane id="RW1RS1_2" index="2" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="-5.25,249.60 -5.25,79.77 -3.97,65.20 -0.13,50.84 6.16,37.36 14.68,25.19 25.19,14.68 37.36,6.16 50.84,-0.13 65.20,-3.97 79.77,-5.25 249.60,-5.25"/>
        <lane id="RW1RS1_3" index="3" disallow="pedestrian" speed="16.67" length="475.53" width="3.50" shape="-1.75,249.60 -1.75,79.92 -0.51,65.81 3.17,52.04 9.20,39.12 17.37,27.45 27.45,17.37 39.12,9.20 52.04,3.17 65.81,-0.51 79.92,-1.75 249.60,-1.75"/>
    </edge>
    <edge id="RW1RW4" from="RW1" to="RW4" priority="7" type="ring3">
        <lane id="RW1RW4_0" index="0" allow="pedestrian" speed="16.67" length="309.20" width="2.50" shape="11.75,270.40 11.75,579.60"/>
        <lane id="RW1RW4_1" index="1" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="8.75,270.40 8.75,579.60"/>
        <lane id="RW1RW4_2" index="2" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="5.25,270.40 5.25,579.60"/>
        <lane id="RW1RW4_3" index="3" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="1.75,270.40 1.75,579.60"/>
    </edge>
    <edge id="RW4A4" from="RW4" to="A4" priority="5" type="avenue2">
        <lane id="RW4A4_0" index="0" allow="pedestrian" speed="13.89" length="125.10" width="2.50" shape="14.50,582.35 139.60,582.35"/>
        <lane id="RW4A4_1" index="1" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="14.50,585.20 139.60,585.20"/>
        <lane id="RW4A4_2" index="2" disallow="pedestrian" speed="13.89" length="125.10" width="3.20" shape="14.50,588.40 139.60,588.40"/>
    </edge>
    <edge id="RW4RN1" from="RW4" to="RN1" priority="7" type="ring3" shape="0.00,590.00 0.00,770.00 1.22,783.89 4.82,797.36 10.72,810.00 18.72,821.42 28.58,831.28 40.00,839.28 52.64,845.18 66.11,848.78 80.00,850.00 260.00,850.00">
        <lane id="RW4RN1_0" index="0" allow="pedestrian" speed="16.67" length="453.88" width="2.50" shape="11.75,600.40 11.75,769.48 12.84,781.84 15.90,793.33 20.93,804.10 27.75,813.84 36.16,822.25 45.90,829.07 56.67,834.10 68.16,837.16 80.52,838.25 249.60,838.25"/>
        <lane id="RW4RN1_1" index="1" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="8.75,600.40 8.75,769.62 9.87,782.37 13.07,794.36 18.33,805.61 25.45,815.77 34.23,824.55 44.39,831.67 55.64,836.93 67.63,840.13 80.38,841.25 249.60,841.25"/>
        <lane id="RW4RN1_2" index="2" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="5.25,600.40 5.25,769.77 6.41,782.98 9.77,795.56 15.28,807.36 22.76,818.03 31.97,827.24 42.64,834.72 54.44,840.23 67.02,843.59 80.23,844.75 249.60,844.75"/>
        <lane id="RW4RN1_3" index="3" disallow="pedestrian" speed="16.67" length="453.88" width="3.50" shape="1.75,600.40 1.75,769.92 2.95,783.59 6.47,796.76 12.24,809.12 20.07,820.29 29.71,829.93 40.88,837.76 53.24,843.53 66.41,847.05 80.08,848.25 249.60,848.25"/>
    </edge>
    <edge id="RW4RW1" from="RW4" to="RW1" priority="7" type="ring3">
        <lane id="RW4RW1_0" index="0" allow="pedestrian" speed="16.67" length="309.20" width="2.50" shape="-11.75,579.60 -11.75,270.40"/>
        <lane id="RW4RW1_1" index="1" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="-8.75,579.60 -8.75,270.40"/>
        <lane id="RW4RW1_2" index="2" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="-5.25,579.60 -5.25,270.40"/>
        <lane id="RW4RW1_3" index="3" disallow="pedestrian" speed="16.67" length="309.20" width="3.50" shape="-1.75,579.60 -1.75,270.40"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="37" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="37" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGGGgGrr"/>
        <phase duration="5"  state="rrrgGGGGgrrr"/>
        <phase duration="3"  state="rrryyyyyyrrr"/>
        <phase duration="37" state="gggrrrrrrrGG"/>
        <phase duration="5"  state="gggrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="37" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGGGgGrr"/>
        <phase duration="5"  state="rrrgGGGGgrrr"/>
        <phase duration="3"  state="rrryyyyyyrrr"/>
        <phase duration="37" state="gggrrrrrrrGG"/>
        <phase duration="5"  state="gggrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="37" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E5" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="F1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="F2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrrgggrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="F3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrrgggrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="F4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="RE1" type="static" programID="0" offset="0">
        <phase duration="36" state="gGGGGGGgrrrrrrG"/>
        <phase duration="5"  state="gGGGGGGgrrrrrrr"/>
        <phase duration="4"  state="yyyyyyyyrrrrrrr"/>
        <phase duration="36" state="rrrrrrrrggggGGr"/>
        <phase duration="5"  state="rrrrrrrrggggrrr"/>
        <phase duration="4"  state="rrrrrrrryyyyrrr"/>
    </tlLogic>
    <tlLogic id="RE4" type="static" programID="0" offset="0">
        <phase duration="36" state="gGGGGGGgrrrrrrG"/>
        <phase duration="5"  state="gGGGGGGgrrrrrrr"/>
        <phase duration="4"  state="yyyyyyyyrrrrrrr"/>
        <phase duration="36" state="rrrrrrrrggggGGr"/>
        <phase duration="5"  state="rrrrrrrrggggrrr"/>
        <phase duration="4"  state="rrrrrrrryyyyrrr"/>
    </tlLogic>
    <tlLogic id="RN1" type="static" programID="0" offset="0">
        <phase duration="36" state="GGGgrrrrgGGGrGr"/>
        <phase duration="5"  state="GGGgrrrrgGGGrrr"/>
        <phase duration="4"  state="yyyyrrrryyyyrrr"/>
        <phase duration="36" state="rrrrggggrrrrGrG"/>
        <phase duration="5"  state="rrrrggggrrrrrrr"/>
        <phase duration="4"  state="rrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="RN4" type="static" programID="0" offset="0">
        <phase duration="36" state="GGGgrrrrgGGGrGr"/>
        <phase duration="5"  state="GGGgrrrrgGGGrrr"/>
        <phase duration="4"  state="yyyyrrrryyyyrrr"/>
        <phase duration="36" state="rrrrggggrrrrGrG"/>
        <phase duration="5"  state="rrrrggggrrrrrrr"/>
        <phase duration="4"  state="rrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="RS1" type="static" programID="0" offset="0">
        <phase duration="36" state="rrrrgGGGGGGgGrr"/>
        <phase duration="5"  state="rrrrgGGGGGGgrrr"/>
        <phase duration="4"  state="rrrryyyyyyyyrrr"/>
        <phase duration="36" state="ggggrrrrrrrrrGG"/>
        <phase duration="5"  state="ggggrrrrrrrrrrr"/>
        <phase duration="4"  state="yyyyrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="RS4" type="static" programID="0" offset="0">
        <phase duration="36" state="rrrrgGGGGGGgGrr"/>
        <phase duration="5"  state="rrrrgGGGGGGgrrr"/>
        <phase duration="4"  state="rrrryyyyyyyyrrr"/>
        <phase duration="36" state="ggggrrrrrrrrrGG"/>
        <phase duration="5"  state="ggggrrrrrrrrrrr"/>
        <phase duration="4"  state="yyyyrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="RW1" type="static" programID="0" offset="0">
        <phase duration="36" state="GGGgrrrrgGGGrGr"/>
        <phase duration="5"  state="GGGgrrrrgGGGrrr"/>
        <phase duration="4"  state="yyyyrrrryyyyrrr"/>
        <phase duration="36" state="rrrrggggrrrrGrG"/>
        <phase duration="5"  state="rrrrggggrrrrrrr"/>
        <phase duration="4"  state="rrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="RW4" type="static" programID="0" offset="0">
        <phase duration="36" state="GGGgrrrrgGGGrGr"/>
        <phase duration="5"  state="GGGgrrrrgGGGrrr"/>
        <phase duration="4"  state="yyyyrrrryyyyrrr"/>
        <phase duration="36" state="rrrrggggrrrrGrG"/>
        <phase duration="5"  state="rrrrggggrrrrrrr"/>
        <phase duration="4"  state="rrrryyyyrrrrrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="150.00" y="150.00" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2 :A0_w1_0" intLanes=":A0_0_0 :A0_0_1 :A0_4_0 :A0_4_1 :A0_c0_0" shape="141.10,158.90 158.90,158.90 158.90,141.10 153.46,141.59 149.01,143.08 145.55,145.55 143.08,149.01 141.59,153.46">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="150.00" y="260.00" incLanes="A2A1_0 A2A1_1 A2A1_2 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 A0A1_2 RW1A1_0 RW1A1_1 RW1A1_2 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w0_0" intLanes=":A1_16_0 :A1_1_0 :A1_1_1 :A1_17_0 :A1_18_0 :A1_5_0 :A1_5_1 :A1_19_0 :A1_20_0 :A1_9_0 :A1_9_1 :A1_21_0 :A1_22_0 :A1_13_0 :A1_13_1 :A1_23_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0" shape="141.10,270.40 158.90,270.40 159.07,269.57 159.28,269.27 159.57,269.07 159.94,268.94 160.40,268.90 160.40,251.10 159.57,250.93 159.27,250.72 159.07,250.43 158.94,250.06 158.90,249.60 141.10,249.60 140.93,250.43 140.72,250.72 140.43,250.93 140.06,251.06 139.60,251.10 139.60,268.90 140.43,269.07 140.73,269.27 140.93,269.57 141.06,269.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="150.00" y="370.00" incLanes="A3A2_0 A3A2_1 A3A2_2 B2A2_0 B2A2_1 B2A2_2 A1A2_0 A1A2_1 A1A2_2 :A2_w1_0 :A2_w2_0 :A2_w0_0" intLanes=":A2_0_0 :A2_0_1 :A2_9_0 :A2_10_0 :A2_10_1 :A2_11_0 :A2_12_0 :A2_7_0 :A2_7_1 :A2_c0_0 :A2_c1_0 :A2_c2_0" shape="141.10,380.40 158.90,380.40 159.07,379.57 159.28,379.27 159.57,379.07 159.94,378.94 160.40,378.90 160.40,361.10 159.57,360.93 159.27,360.73 159.07,360.43 158.94,360.06 158.90,359.60 141.10,359.60">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="150.00" y="480.00" incLanes="A4A3_0 A4A3_1 A4A3_2 B3A3_0 B3A3_1 B3A3_2 A2A3_0 A2A3_1 A2A3_2 :A3_w1_0 :A3_w2_0 :A3_w0_0" intLanes=":A3_0_0 :A3_0_1 :A3_9_0 :A3_10_0 :A3_10_1 :A3_11_0 :A3_12_0 :A3_7_0 :A3_7_1 :A3_c0_0 :A3_c1_0 :A3_c2_0" shape="141.10,490.40 158.90,490.40 159.07,489.57 159.28,489.27 159.57,489.07 159.94,488.94 160.40,488.90 160.40,471.10 159.57,470.93 159.27,470.73 159.07,470.43 158.94,470.06 158.90,469.60 141.10,469.60">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="A4" type="traffic_light" x="150.00" y="590.00" incLanes="A5A4_0 A5A4_1 A5A4_2 B4A4_0 B4A4_1 B4A4_2 A3A4_0 A3A4_1 A3A4_2 RW4A4_0 RW4A4_1 RW4A4_2 :A4_w1_0 :A4_w2_0 :A4_w3_0 :A4_w0_0" intLanes=":A4_16_0 :A4_1_0 :A4_1_1 :A4_17_0 :A4_18_0 :A4_5_0 :A4_5_1 :A4_19_0 :A4_20_0 :A4_9_0 :A4_9_1 :A4_21_0 :A4_22_0 :A4_13_0 :A4_13_1 :A4_23_0 :A4_c0_0 :A4_c1_0 :A4_c2_0 :A4_c3_0" shape="141.10,600.40 158.90,600.40 159.07,599.57 159.28,599.27 159.57,599.07 159.94,598.94 160.40,598.90 160.40,581.10 159.57,580.93 159.27,580.73 159.07,580.43 158.94,580.06 158.90,579.60 141.10,579.60 140.93,580.43 140.72,580.73 140.43,580.93 140.06,581.06 139.60,581.10 139.60,598.90 140.43,599.07 140.73,599.27 140.93,599.57 141.06,599.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="A5" type="priority" x="150.00" y="700.00" incLanes="B5A5_0 B5A5_1 B5A5_2 A4A5_0 A4A5_1 A4A5_2 :A5_w1_0" intLanes=":A5_0_0 :A5_0_1 :A5_4_0 :A5_4_1 :A5_c0_0" shape="158.90,708.90 158.90,691.10 141.10,691.10 141.59,696.54 143.08,700.99 145.55,704.45 149.01,706.92 153.46,708.41">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="260.00" y="150.00" incLanes="B1B0_0 B1B0_1 B1B0_2 C0B0_0 C0B0_1 C0B0_2 RS1B0_0 RS1B0_1 RS1B0_2 A0B0_0 A0B0_1 A0B0_2 :B0_w1_0 :B0_w2_0 :B0_w3_0 :B0_w0_0" intLanes=":B0_16_0 :B0_1_0 :B0_1_1 :B0_17_0 :B0_18_0 :B0_5_0 :B0_5_1 :B0_19_0 :B0_20_0 :B0_9_0 :B0_9_1 :B0_21_0 :B0_22_0 :B0_13_0 :B0_13_1 :B0_23_0 :B0_c0_0 :B0_c1_0 :B0_c2_0 :B0_c3_0" shape="251.10,160.40 268.90,160.40 269.07,159.57 269.27,159.27 269.57,159.07 269.94,158.94 270.40,158.90 270.40,141.10 269.57,140.93 269.27,140.72 269.07,140.43 268.94,140.06 268.90,139.60 251.10,139.60 250.93,140.43 250.72,140.73 250.43,140.93 250.06,141.06 249.60,141.10 249.60,158.90 250.43,159.07 250.72,159.28 250.93,159.57 251.06,159.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="260.00" y="260.00" incLanes="B2B1_0 B2B1_1 B2B1_2 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 B0B1_2 A1B1_0 A1B1_1 A1B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_16_0 :B1_1_0 :B1_1_1 :B1_17_0 :B1_18_0 :B1_5_0 :B1_5_1 :B1_19_0 :B1_20_0 :B1_9_0 :B1_9_1 :B1_21_0 :B1_22_0 :B1_13_0 :B1_13_1 :B1_23_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="251.10,270.40 268.90,270.40 269.07,269.57 269.27,269.27 269.57,269.07 269.94,268.94 270.40,268.90 270.40,251.10 269.57,250.93 269.27,250.72 269.07,250.43 268.94,250.06 268.90,249.60 251.10,249.60 250.93,250.43 250.72,250.72 250.43,250.93 250.06,251.06 249.60,251.10 249.60,268.90 250.43,269.07 250.72,269.27 250.93,269.57 251.06,269.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="260.00" y="370.00" incLanes="B3B2_0 B3B2_1 B3B2_2 C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A2B2_0 A2B2_1 A2B2_2 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_16_0 :B2_1_0 :B2_1_1 :B2_17_0 :B2_18_0 :B2_5_0 :B2_5_1 :B2_19_0 :B2_20_0 :B2_9_0 :B2_9_1 :B2_21_0 :B2_22_0 :B2_13_0 :B2_13_1 :B2_23_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="251.10,380.40 268.90,380.40 269.07,379.57 269.27,379.27 269.57,379.07 269.94,378.94 270.40,378.90 270.40,361.10 269.57,360.93 269.27,360.73 269.07,360.43 268.94,360.06 268.90,359.60 251.10,359.60 250.93,360.43 250.72,360.73 250.43,360.93 250.06,361.06 249.60,361.10 249.60,378.90 250.43,379.07 250.72,379.27 250.93,379.57 251.06,379.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="260.00" y="480.00" incLanes="B4B3_0 B4B3_1 B4B3_2 C3B3_0 C3B3_1 C3B3_2 B2B3_0 B2B3_1 B2B3_2 A3B3_0 A3B3_1 A3B3_2 :B3_w1_0 :B3_w2_0 :B3_w3_0 :B3_w0_0" intLanes=":B3_16_0 :B3_1_0 :B3_1_1 :B3_17_0 :B3_18_0 :B3_5_0 :B3_5_1 :B3_19_0 :B3_20_0 :B3_9_0 :B3_9_1 :B3_21_0 :B3_22_0 :B3_13_0 :B3_13_1 :B3_23_0 :B3_c0_0 :B3_c1_0 :B3_c2_0 :B3_c3_0" shape="251.10,490.40 268.90,490.40 269.07,489.57 269.27,489.27 269.57,489.07 269.94,488.94 270.40,488.90 270.40,471.10 269.57,470.93 269.27,470.73 269.07,470.43 268.94,470.06 268.90,469.60 251.10,469.60 250.93,470.43 250.72,470.73 250.43,470.93 250.06,471.06 249.60,471.10 249.60,488.90 250.43,489.07 250.72,489.27 250.93,489.57 251.06,489.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B4" type="traffic_light" x="260.00" y="590.00" incLanes="B5B4_0 B5B4_1 B5B4_2 C4B4_0 C4B4_1 C4B4_2 B3B4_0 B3B4_1 B3B4_2 A4B4_0 A4B4_1 A4B4_2 :B4_w1_0 :B4_w2_0 :B4_w3_0 :B4_w0_0" intLanes=":B4_16_0 :B4_1_0 :B4_1_1 :B4_17_0 :B4_18_0 :B4_5_0 :B4_5_1 :B4_19_0 :B4_20_0 :B4_9_0 :B4_9_1 :B4_21_0 :B4_22_0 :B4_13_0 :B4_13_1 :B4_23_0 :B4_c0_0 :B4_c1_0 :B4_c2_0 :B4_c3_0" shape="251.10,600.40 268.90,600.40 269.07,599.57 269.27,599.27 269.57,599.07 269.94,598.94 270.40,598.90 270.40,581.10 269.57,580.93 269.27,580.73 269.07,580.43 268.94,580.06 268.90,579.60 251.10,579.60 250.93,580.43 250.72,580.73 250.43,580.93 250.06,581.06 249.60,581.10 249.60,598.90 250.43,599.07 250.72,599.27 250.93,599.57 251.06,599.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B5" type="traffic_light" x="260.00" y="700.00" incLanes="RN1B5_0 RN1B5_1 RN1B5_2 C5B5_0 C5B5_1 C5B5_2 B4B5_0 B4B5_1 B4B5_2 A5B5_0 A5B5_1 A5B5_2 :B5_w1_0 :B5_w2_0 :B5_w3_0 :B5_w0_0" intLanes=":B5_16_0 :B5_1_0 :B5_1_1 :B5_17_0 :B5_18_0 :B5_5_0 :B5_5_1 :B5_19_0 :B5_20_0 :B5_9_0 :B5_9_1 :B5_21_0 :B5_22_0 :B5_13_0 :B5_13_1 :B5_23_0 :B5_c0_0 :B5_c1_0 :B5_c2_0 :B5_c3_0" shape="251.10,710.40 268.90,710.40 269.07,709.57 269.27,709.27 269.57,709.07 269.94,708.94 270.40,708.90 270.40,691.10 269.57,690.93 269.27,690.73 269.07,690.43 268.94,690.06 268.90,689.60 251.10,689.60 250.93,690.43 250.72,690.73 250.43,690.93 250.06,691.06 249.60,691.10 249.60,708.90 250.43,709.07 250.72,709.27 250.93,709.57 251.06,709.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="370.00" y="150.00" incLanes="C1C0_0 C1C0_1 C1C0_2 D0C0_0 D0C0_1 D0C0_2 B0C0_0 B0C0_1 B0C0_2 :C0_w1_0 :C0_w2_0 :C0_w0_0" intLanes=":C0_9_0 :C0_9_1 :C0_10_0 :C0_11_0 :C0_4_0 :C0_4_1 :C0_6_0 :C0_6_1 :C0_12_0 :C0_c0_0 :C0_c1_0 :C0_c2_0" shape="361.10,160.40 378.90,160.40 379.07,159.57 379.27,159.27 379.57,159.07 379.94,158.94 380.40,158.90 380.40,141.10 359.60,141.10 359.60,158.90 360.43,159.07 360.73,159.28 360.93,159.57 361.06,159.94">
        <request index="0"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="1"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="2"  response="011111110000" foes="011111110000" cont="1"/>
        <request index="3"  response="011000000000" foes="011000000000" cont="1"/>
        <request index="4"  response="110000000111" foes="110100000111" cont="0"/>
        <request index="5"  response="110000000110" foes="110100000111" cont="0"/>
        <request index="6"  response="110000000000" foes="110000000100" cont="0"/>
        <request index="7"  response="110000000100" foes="110000000100" cont="0"/>
        <request index="8"  response="101000110100" foes="101000110100" cont="1"/>
        <request index="9"  response="000000000000" foes="000100001111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111110011" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="370.00" y="260.00" incLanes="C2C1_0 C2C1_1 C2C1_2 D1C1_0 D1C1_1 D1C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_16_0 :C1_1_0 :C1_1_1 :C1_17_0 :C1_18_0 :C1_5_0 :C1_5_1 :C1_19_0 :C1_20_0 :C1_9_0 :C1_9_1 :C1_21_0 :C1_22_0 :C1_13_0 :C1_13_1 :C1_23_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="361.10,270.40 378.90,270.40 379.07,269.57 379.27,269.27 379.57,269.07 379.94,268.94 380.40,268.90 380.40,251.10 379.57,250.93 379.27,250.72 379.07,250.43 378.94,250.06 378.90,249.60 361.10,249.60 360.93,250.43 360.73,250.72 360.43,250.93 360.06,251.06 359.60,251.10 359.60,268.90 360.43,269.07 360.73,269.27 360.93,269.57 361.06,269.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="370.00" y="370.00" incLanes="C3C2_0 C3C2_1 C3C2_2 D2C2_0 D2C2_1 D2C2_2 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_16_0 :C2_1_0 :C2_1_1 :C2_17_0 :C2_18_0 :C2_5_0 :C2_5_1 :C2_19_0 :C2_20_0 :C2_9_0 :C2_9_1 :C2_21_0 :C2_22_0 :C2_13_0 :C2_13_1 :C2_23_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="361.10,380.40 378.90,380.40 379.07,379.57 379.27,379.27 379.57,379.07 379.94,378.94 380.40,378.90 380.40,361.10 379.57,360.93 379.27,360.73 379.07,360.43 378.94,360.06 378.90,359.60 361.10,359.60 360.93,360.43 360.73,360.73 360.43,360.93 360.06,361.06 359.60,361.10 359.60,378.90 360.43,379.07 360.73,379.27 360.93,379.57 361.06,379.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="370.00" y="480.00" incLanes="C4C3_0 C4C3_1 C4C3_2 D3C3_0 D3C3_1 D3C3_2 C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2 :C3_w1_0 :C3_w2_0 :C3_w3_0 :C3_w0_0" intLanes=":C3_16_0 :C3_1_0 :C3_1_1 :C3_17_0 :C3_18_0 :C3_5_0 :C3_5_1 :C3_19_0 :C3_20_0 :C3_9_0 :C3_9_1 :C3_21_0 :C3_22_0 :C3_13_0 :C3_13_1 :C3_23_0 :C3_c0_0 :C3_c1_0 :C3_c2_0 :C3_c3_0" shape="361.10,490.40 378.90,490.40 379.07,489.57 379.27,489.27 379.57,489.07 379.94,488.94 380.40,488.90 380.40,471.10 379.57,470.93 379.27,470.73 379.07,470.43 378.94,470.06 378.90,469.60 361.10,469.60 360.93,470.43 360.73,470.73 360.43,470.93 360.06,471.06 359.60,471.10 359.60,488.90 360.43,489.07 360.73,489.27 360.93,489.57 361.06,489.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C4" type="traffic_light" x="370.00" y="590.00" incLanes="C5C4_0 C5C4_1 C5C4_2 D4C4_0 D4C4_1 D4C4_2 C3C4_0 C3C4_1 C3C4_2 B4C4_0 B4C4_1 B4C4_2 :C4_w1_0 :C4_w2_0 :C4_w3_0 :C4_w0_0" intLanes=":C4_16_0 :C4_1_0 :C4_1_1 :C4_17_0 :C4_18_0 :C4_5_0 :C4_5_1 :C4_19_0 :C4_20_0 :C4_9_0 :C4_9_1 :C4_21_0 :C4_22_0 :C4_13_0 :C4_13_1 :C4_23_0 :C4_c0_0 :C4_c1_0 :C4_c2_0 :C4_c3_0" shape="361.10,600.40 378.90,600.40 379.07,599.57 379.27,599.27 379.57,599.07 379.94,598.94 380.40,598.90 380.40,581.10 379.57,580.93 379.27,580.73 379.07,580.43 378.94,580.06 378.90,579.60 361.10,579.60 360.93,580.43 360.73,580.73 360.43,580.93 360.06,581.06 359.60,581.10 359.60,598.90 360.43,599.07 360.73,599.27 360.93,599.57 361.06,599.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C5" type="traffic_light" x="370.00" y="700.00" incLanes="D5C5_0 D5C5_1 D5C5_2 C4C5_0 C4C5_1 C4C5_2 B5C5_0 B5C5_1 B5C5_2 :C5_w1_0 :C5_w2_0 :C5_w0_0" intLanes=":C5_0_0 :C5_0_1 :C5_9_0 :C5_10_0 :C5_10_1 :C5_11_0 :C5_12_0 :C5_7_0 :C5_7_1 :C5_c0_0 :C5_c1_0 :C5_c2_0" shape="380.40,708.90 380.40,691.10 379.57,690.93 379.27,690.73 379.07,690.43 378.94,690.06 378.90,689.60 361.10,689.60 360.93,690.43 360.73,690.73 360.43,690.93 360.06,691.06 359.60,691.10 359.60,708.90">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="480.00" y="150.00" incLanes="D1D0_0 D1D0_1 D1D0_2 E0D0_0 E0D0_1 E0D0_2 C0D0_0 C0D0_1 C0D0_2 :D0_w1_0 :D0_w2_0 :D0_w0_0" intLanes=":D0_9_0 :D0_9_1 :D0_10_0 :D0_11_0 :D0_4_0 :D0_4_1 :D0_6_0 :D0_6_1 :D0_12_0 :D0_c0_0 :D0_c1_0 :D0_c2_0" shape="471.10,160.40 488.90,160.40 489.07,159.57 489.27,159.27 489.57,159.07 489.94,158.94 490.40,158.90 490.40,141.10 469.60,141.10 469.60,158.90 470.43,159.07 470.73,159.28 470.93,159.57 471.06,159.94">
        <request index="0"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="1"  response="101000110000" foes="101000110000" cont="1"/>
        <request index="2"  response="011111110000" foes="011111110000" cont="1"/>
        <request index="3"  response="011000000000" foes="011000000000" cont="1"/>
        <request index="4"  response="110000000111" foes="110100000111" cont="0"/>
        <request index="5"  response="110000000110" foes="110100000111" cont="0"/>
        <request index="6"  response="110000000000" foes="110000000100" cont="0"/>
        <request index="7"  response="110000000100" foes="110000000100" cont="0"/>
        <request index="8"  response="101000110100" foes="101000110100" cont="1"/>
        <request index="9"  response="000000000000" foes="000100001111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111110011" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="480.00" y="260.00" incLanes="D2D1_0 D2D1_1 D2D1_2 E1D1_0 E1D1_1 E1D1_2 D0D1_0 D0D1_1 D0D1_2 C1D1_0 C1D1_1 C1D1_2 :D1_w1_0 :D1_w2_0 :D1_w3_0 :D1_w0_0" intLanes=":D1_16_0 :D1_1_0 :D1_1_1 :D1_17_0 :D1_18_0 :D1_5_0 :D1_5_1 :D1_19_0 :D1_20_0 :D1_9_0 :D1_9_1 :D1_21_0 :D1_22_0 :D1_13_0 :D1_13_1 :D1_23_0 :D1_c0_0 :D1_c1_0 :D1_c2_0 :D1_c3_0" shape="471.10,270.40 488.90,270.40 489.07,269.57 489.27,269.27 489.57,269.07 489.94,268.94 490.40,268.90 490.40,251.10 489.57,250.93 489.27,250.72 489.07,250.43 488.94,250.06 488.90,249.60 471.10,249.60 470.93,250.43 470.73,250.72 470.43,250.93 470.06,251.06 469.60,251.10 469.60,268.90 470.43,269.07 470.73,269.27 470.93,269.57 471.06,269.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="480.00" y="370.00" incLanes="D3D2_0 D3D2_1 D3D2_2 E2D2_0 E2D2_1 E2D2_2 D1D2_0 D1D2_1 D1D2_2 C2D2_0 C2D2_1 C2D2_2 :D2_w1_0 :D2_w2_0 :D2_w3_0 :D2_w0_0" intLanes=":D2_16_0 :D2_1_0 :D2_1_1 :D2_17_0 :D2_18_0 :D2_5_0 :D2_5_1 :D2_19_0 :D2_20_0 :D2_9_0 :D2_9_1 :D2_21_0 :D2_22_0 :D2_13_0 :D2_13_1 :D2_23_0 :D2_c0_0 :D2_c1_0 :D2_c2_0 :D2_c3_0" shape="471.10,380.40 488.90,380.40 489.07,379.57 489.27,379.27 489.57,379.07 489.94,378.94 490.40,378.90 490.40,361.10 489.57,360.93 489.27,360.73 489.07,360.43 488.94,360.06 488.90,359.60 471.10,359.60 470.93,360.43 470.73,360.73 470.43,360.93 470.06,361.06 469.60,361.10 469.60,378.90 470.43,379.07 470.73,379.27 470.93,379.57 471.06,379.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="480.00" y="480.00" incLanes="D4D3_0 D4D3_1 D4D3_2 E3D3_0 E3D3_1 E3D3_2 D2D3_0 D2D3_1 D2D3_2 C3D3_0 C3D3_1 C3D3_2 :D3_w1_0 :D3_w2_0 :D3_w3_0 :D3_w0_0" intLanes=":D3_16_0 :D3_1_0 :D3_1_1 :D3_17_0 :D3_18_0 :D3_5_0 :D3_5_1 :D3_19_0 :D3_20_0 :D3_9_0 :D3_9_1 :D3_21_0 :D3_22_0 :D3_13_0 :D3_13_1 :D3_23_0 :D3_c0_0 :D3_c1_0 :D3_c2_0 :D3_c3_0" shape="471.10,490.40 488.90,490.40 489.07,489.57 489.27,489.27 489.57,489.07 489.94,488.94 490.40,488.90 490.40,471.10 489.57,470.93 489.27,470.73 489.07,470.43 488.94,470.06 488.90,469.60 471.10,469.60 470.93,470.43 470.73,470.73 470.43,470.93 470.06,471.06 469.60,471.10 469.60,488.90 470.43,489.07 470.73,489.27 470.93,489.57 471.06,489.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D4" type="traffic_light" x="480.00" y="590.00" incLanes="D5D4_0 D5D4_1 D5D4_2 E4D4_0 E4D4_1 E4D4_2 D3D4_0 D3D4_1 D3D4_2 C4D4_0 C4D4_1 C4D4_2 :D4_w1_0 :D4_w2_0 :D4_w3_0 :D4_w0_0" intLanes=":D4_16_0 :D4_1_0 :D4_1_1 :D4_17_0 :D4_18_0 :D4_5_0 :D4_5_1 :D4_19_0 :D4_20_0 :D4_9_0 :D4_9_1 :D4_21_0 :D4_22_0 :D4_13_0 :D4_13_1 :D4_23_0 :D4_c0_0 :D4_c1_0 :D4_c2_0 :D4_c3_0" shape="471.10,600.40 488.90,600.40 489.07,599.57 489.27,599.27 489.57,599.07 489.94,598.94 490.40,598.90 490.40,581.10 489.57,580.93 489.27,580.73 489.07,580.43 488.94,580.06 488.90,579.60 471.10,579.60 470.93,580.43 470.73,580.73 470.43,580.93 470.06,581.06 469.60,581.10 469.60,598.90 470.43,599.07 470.73,599.27 470.93,599.57 471.06,599.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D5" type="traffic_light" x="480.00" y="700.00" incLanes="E5D5_0 E5D5_1 E5D5_2 D4D5_0 D4D5_1 D4D5_2 C5D5_0 C5D5_1 C5D5_2 :D5_w1_0 :D5_w2_0 :D5_w0_0" intLanes=":D5_0_0 :D5_0_1 :D5_9_0 :D5_10_0 :D5_10_1 :D5_11_0 :D5_12_0 :D5_7_0 :D5_7_1 :D5_c0_0 :D5_c1_0 :D5_c2_0" shape="490.40,708.90 490.40,691.10 489.57,690.93 489.27,690.73 489.07,690.43 488.94,690.06 488.90,689.60 471.10,689.60 470.93,690.43 470.73,690.73 470.43,690.93 470.06,691.06 469.60,691.10 469.60,708.90">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="590.00" y="150.00" incLanes="E1E0_0 E1E0_1 E1E0_2 F0E0_0 F0E0_1 F0E0_2 RS4E0_0 RS4E0_1 RS4E0_2 D0E0_0 D0E0_1 D0E0_2 :E0_w1_0 :E0_w2_0 :E0_w3_0 :E0_w0_0" intLanes=":E0_16_0 :E0_1_0 :E0_1_1 :E0_17_0 :E0_18_0 :E0_5_0 :E0_5_1 :E0_19_0 :E0_20_0 :E0_9_0 :E0_9_1 :E0_21_0 :E0_22_0 :E0_13_0 :E0_13_1 :E0_23_0 :E0_c0_0 :E0_c1_0 :E0_c2_0 :E0_c3_0" shape="581.10,160.40 598.90,160.40 599.07,159.57 599.27,159.27 599.57,159.07 599.94,158.94 600.40,158.90 600.40,141.10 599.57,140.93 599.27,140.72 599.07,140.43 598.94,140.06 598.90,139.60 581.10,139.60 580.93,140.43 580.73,140.73 580.43,140.93 580.06,141.06 579.60,141.10 579.60,158.90 580.43,159.07 580.73,159.28 580.93,159.57 581.06,159.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="590.00" y="260.00" incLanes="E2E1_0 E2E1_1 E2E1_2 F1E1_0 F1E1_1 F1E1_2 E0E1_0 E0E1_1 E0E1_2 D1E1_0 D1E1_1 D1E1_2 :E1_w1_0 :E1_w2_0 :E1_w3_0 :E1_w0_0" intLanes=":E1_16_0 :E1_1_0 :E1_1_1 :E1_17_0 :E1_18_0 :E1_5_0 :E1_5_1 :E1_19_0 :E1_20_0 :E1_9_0 :E1_9_1 :E1_21_0 :E1_22_0 :E1_13_0 :E1_13_1 :E1_23_0 :E1_c0_0 :E1_c1_0 :E1_c2_0 :E1_c3_0" shape="581.10,270.40 598.90,270.40 599.07,269.57 599.27,269.27 599.57,269.07 599.94,268.94 600.40,268.90 600.40,251.10 599.57,250.93 599.27,250.72 599.07,250.43 598.94,250.06 598.90,249.60 581.10,249.60 580.93,250.43 580.73,250.72 580.43,250.93 580.06,251.06 579.60,251.10 579.60,268.90 580.43,269.07 580.73,269.27 580.93,269.57 581.06,269.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E2" type="traffic_light" x="590.00" y="370.00" incLanes="E3E2_0 E3E2_1 E3E2_2 F2E2_0 F2E2_1 F2E2_2 E1E2_0 E1E2_1 E1E2_2 D2E2_0 D2E2_1 D2E2_2 :E2_w1_0 :E2_w2_0 :E2_w3_0 :E2_w0_0" intLanes=":E2_16_0 :E2_1_0 :E2_1_1 :E2_17_0 :E2_18_0 :E2_5_0 :E2_5_1 :E2_19_0 :E2_20_0 :E2_9_0 :E2_9_1 :E2_21_0 :E2_22_0 :E2_13_0 :E2_13_1 :E2_23_0 :E2_c0_0 :E2_c1_0 :E2_c2_0 :E2_c3_0" shape="581.10,380.40 598.90,380.40 599.07,379.57 599.27,379.27 599.57,379.07 599.94,378.94 600.40,378.90 600.40,361.10 599.57,360.93 599.27,360.73 599.07,360.43 598.94,360.06 598.90,359.60 581.10,359.60 580.93,360.43 580.73,360.73 580.43,360.93 580.06,361.06 579.60,361.10 579.60,378.90 580.43,379.07 580.73,379.27 580.93,379.57 581.06,379.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E3" type="traffic_light" x="590.00" y="480.00" incLanes="E4E3_0 E4E3_1 E4E3_2 F3E3_0 F3E3_1 F3E3_2 E2E3_0 E2E3_1 E2E3_2 D3E3_0 D3E3_1 D3E3_2 :E3_w1_0 :E3_w2_0 :E3_w3_0 :E3_w0_0" intLanes=":E3_16_0 :E3_1_0 :E3_1_1 :E3_17_0 :E3_18_0 :E3_5_0 :E3_5_1 :E3_19_0 :E3_20_0 :E3_9_0 :E3_9_1 :E3_21_0 :E3_22_0 :E3_13_0 :E3_13_1 :E3_23_0 :E3_c0_0 :E3_c1_0 :E3_c2_0 :E3_c3_0" shape="581.10,490.40 598.90,490.40 599.07,489.57 599.27,489.27 599.57,489.07 599.94,488.94 600.40,488.90 600.40,471.10 599.57,470.93 599.27,470.73 599.07,470.43 598.94,470.06 598.90,469.60 581.10,469.60 580.93,470.43 580.73,470.73 580.43,470.93 580.06,471.06 579.60,471.10 579.60,488.90 580.43,489.07 580.73,489.27 580.93,489.57 581.06,489.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E4" type="traffic_light" x="590.00" y="590.00" incLanes="E5E4_0 E5E4_1 E5E4_2 F4E4_0 F4E4_1 F4E4_2 E3E4_0 E3E4_1 E3E4_2 D4E4_0 D4E4_1 D4E4_2 :E4_w1_0 :E4_w2_0 :E4_w3_0 :E4_w0_0" intLanes=":E4_16_0 :E4_1_0 :E4_1_1 :E4_17_0 :E4_18_0 :E4_5_0 :E4_5_1 :E4_19_0 :E4_20_0 :E4_9_0 :E4_9_1 :E4_21_0 :E4_22_0 :E4_13_0 :E4_13_1 :E4_23_0 :E4_c0_0 :E4_c1_0 :E4_c2_0 :E4_c3_0" shape="581.10,600.40 598.90,600.40 599.07,599.57 599.27,599.27 599.57,599.07 599.94,598.94 600.40,598.90 600.40,581.10 599.57,580.93 599.27,580.73 599.07,580.43 598.94,580.06 598.90,579.60 581.10,579.60 580.93,580.43 580.73,580.73 580.43,580.93 580.06,581.06 579.60,581.10 579.60,598.90 580.43,599.07 580.73,599.27 580.93,599.57 581.06,599.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E5" type="traffic_light" x="590.00" y="700.00" incLanes="RN4E5_0 RN4E5_1 RN4E5_2 F5E5_0 F5E5_1 F5E5_2 E4E5_0 E4E5_1 E4E5_2 D5E5_0 D5E5_1 D5E5_2 :E5_w1_0 :E5_w2_0 :E5_w3_0 :E5_w0_0" intLanes=":E5_16_0 :E5_1_0 :E5_1_1 :E5_17_0 :E5_18_0 :E5_5_0 :E5_5_1 :E5_19_0 :E5_20_0 :E5_9_0 :E5_9_1 :E5_21_0 :E5_22_0 :E5_13_0 :E5_13_1 :E5_23_0 :E5_c0_0 :E5_c1_0 :E5_c2_0 :E5_c3_0" shape="581.10,710.40 598.90,710.40 599.07,709.57 599.27,709.27 599.57,709.07 599.94,708.94 600.40,708.90 600.40,691.10 599.57,690.93 599.27,690.73 599.07,690.43 598.94,690.06 598.90,689.60 581.10,689.60 580.93,690.43 580.73,690.73 580.43,690.93 580.06,691.06 579.60,691.10 579.60,708.90 580.43,709.07 580.73,709.27 580.93,709.57 581.06,709.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="F0" type="priority" x="700.00" y="150.00" incLanes="F1F0_0 F1F0_1 F1F0_2 E0F0_0 E0F0_1 E0F0_2 :F0_w1_0" intLanes=":F0_0_0 :F0_0_1 :F0_2_0 :F0_2_1 :F0_c0_0" shape="691.10,158.90 708.90,158.90 708.41,153.46 706.92,149.01 704.45,145.55 700.99,143.08 696.54,141.59 691.10,141.10">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="F1" type="traffic_light" x="700.00" y="260.00" incLanes="F2F1_0 F2F1_1 F2F1_2 RE1F1_0 RE1F1_1 RE1F1_2 F0F1_0 F0F1_1 F0F1_2 E1F1_0 E1F1_1 E1F1_2 :F1_w1_0 :F1_w2_0 :F1_w3_0 :F1_w0_0" intLanes=":F1_16_0 :F1_1_0 :F1_1_1 :F1_17_0 :F1_18_0 :F1_5_0 :F1_5_1 :F1_19_0 :F1_20_0 :F1_9_0 :F1_9_1 :F1_21_0 :F1_22_0 :F1_13_0 :F1_13_1 :F1_23_0 :F1_c0_0 :F1_c1_0 :F1_c2_0 :F1_c3_0" shape="691.10,270.40 708.90,270.40 709.07,269.57 709.27,269.27 709.57,269.07 709.94,268.94 710.40,268.90 710.40,251.10 709.57,250.93 709.27,250.72 709.07,250.43 708.94,250.06 708.90,249.60 691.10,249.60 690.93,250.43 690.73,250.72 690.43,250.93 690.06,251.06 689.60,251.10 689.60,268.90 690.43,269.07 690.73,269.27 690.93,269.57 691.06,269.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="F2" type="traffic_light" x="700.00" y="370.00" incLanes="F3F2_0 F3F2_1 F3F2_2 F1F2_0 F1F2_1 F1F2_2 E2F2_0 E2F2_1 E2F2_2 :F2_w1_0 :F2_w2_0 :F2_w0_0" intLanes=":F2_9_0 :F2_1_0 :F2_1_1 :F2_3_0 :F2_3_1 :F2_10_0 :F2_11_0 :F2_11_1 :F2_12_0 :F2_c0_0 :F2_c1_0 :F2_c2_0" shape="691.10,380.40 708.90,380.40 708.90,359.60 691.10,359.60 690.93,360.43 690.73,360.73 690.43,360.93 690.06,361.06 689.60,361.10 689.60,378.90 690.43,379.07 690.73,379.27 690.93,379.57 691.06,379.94">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011111000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011110000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101000111110" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="F3" type="traffic_light" x="700.00" y="480.00" incLanes="F4F3_0 F4F3_1 F4F3_2 F2F3_0 F2F3_1 F2F3_2 E3F3_0 E3F3_1 E3F3_2 :F3_w1_0 :F3_w2_0 :F3_w0_0" intLanes=":F3_9_0 :F3_1_0 :F3_1_1 :F3_3_0 :F3_3_1 :F3_10_0 :F3_11_0 :F3_11_1 :F3_12_0 :F3_c0_0 :F3_c1_0 :F3_c2_0" shape="691.10,490.40 708.90,490.40 708.90,469.60 691.10,469.60 690.93,470.43 690.73,470.73 690.43,470.93 690.06,471.06 689.60,471.10 689.60,488.90 690.43,489.07 690.73,489.27 690.93,489.57 691.06,489.94">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011111000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011110000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101000111110" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="F4" type="traffic_light" x="700.00" y="590.00" incLanes="F5F4_0 F5F4_1 F5F4_2 RE4F4_0 RE4F4_1 RE4F4_2 F3F4_0 F3F4_1 F3F4_2 E4F4_0 E4F4_1 E4F4_2 :F4_w1_0 :F4_w2_0 :F4_w3_0 :F4_w0_0" intLanes=":F4_16_0 :F4_1_0 :F4_1_1 :F4_17_0 :F4_18_0 :F4_5_0 :F4_5_1 :F4_19_0 :F4_20_0 :F4_9_0 :F4_9_1 :F4_21_0 :F4_22_0 :F4_13_0 :F4_13_1 :F4_23_0 :F4_c0_0 :F4_c1_0 :F4_c2_0 :F4_c3_0" shape="691.10,600.40 708.90,600.40 709.07,599.57 709.27,599.27 709.57,599.07 709.94,598.94 710.40,598.90 710.40,581.10 709.57,580.93 709.27,580.73 709.07,580.43 708.94,580.06 708.90,579.60 691.10,579.60 690.93,580.43 690.73,580.73 690.43,580.93 690.06,581.06 689.60,581.10 689.60,598.90 690.43,599.07 690.73,599.27 690.93,599.57 691.06,599.94">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="F5" type="priority" x="700.00" y="700.00" incLanes="F4F5_0 F4F5_1 F4F5_2 E5F5_0 E5F5_1 E5F5_2 :F5_w1_0" intLanes=":F5_0_0 :F5_0_1 :F5_4_0 :F5_4_1 :F5_c0_0" shape="708.90,691.10 691.10,691.10 691.10,708.90 696.54,708.41 700.99,706.92 704.45,704.45 706.92,700.99 708.41,696.54">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="RE1" type="traffic_light" x="850.00" y="260.00" incLanes="RE4RE1_0 RE4RE1_1 RE4RE1_2 RE4RE1_3 RS4RE1_0 RS4RE1_1 RS4RE1_2 RS4RE1_3 F1RE1_0 F1RE1_1 F1RE1_2 :RE1_w1_0 :RE1_w2_0 :RE1_w0_0" intLanes=":RE1_12_0 :RE1_1_0 :RE1_1_1 :RE1_1_2 :RE1_4_0 :RE1_4_1 :RE1_4_2 :RE1_13_0 :RE1_14_0 :RE1_14_1 :RE1_15_0 :RE1_15_1 :RE1_c0_0 :RE1_c1_0 :RE1_c2_0" shape="837.00,270.40 863.00,270.40 863.00,249.60 837.00,249.60 836.83,250.43 836.62,250.72 836.33,250.93 835.96,251.06 835.50,251.10 835.50,268.90 836.33,269.07 836.62,269.27 836.83,269.57 836.96,269.94">
        <request index="0"  response="101000000000000" foes="101000000000000" cont="1"/>
        <request index="1"  response="011111100000000" foes="011111110000000" cont="0"/>
        <request index="2"  response="011111000000000" foes="011111110000000" cont="0"/>
        <request index="3"  response="011110000000000" foes="011111110000000" cont="0"/>
        <request index="4"  response="011000000000000" foes="011110000000000" cont="0"/>
        <request index="5"  response="011010000000000" foes="011110000000000" cont="0"/>
        <request index="6"  response="011110000000000" foes="011110000000000" cont="0"/>
        <request index="7"  response="110110000001110" foes="110110000001110" cont="1"/>
        <request index="8"  response="110000000001110" foes="110000000001110" cont="1"/>
        <request index="9"  response="110000000001110" foes="110000000001110" cont="1"/>
        <request index="10" response="101000011111110" foes="101000011111110" cont="1"/>
        <request index="11" response="101000011111110" foes="101000011111110" cont="1"/>
        <request index="12" response="000000000000000" foes="000110001111111" cont="0"/>
        <request index="13" response="000000000000000" foes="000001111111110" cont="0"/>
        <request index="14" response="000000000000000" foes="000111110000001" cont="0"/>
    </junction>
    <junction id="RE4" type="traffic_light" x="850.00" y="590.00" incLanes="RN4RE4_0 RN4RE4_1 RN4RE4_2 RN4RE4_3 RE1RE4_0 RE1RE4_1 RE1RE4_2 RE1RE4_3 F4RE4_0 F4RE4_1 F4RE4_2 :RE4_w1_0 :RE4_w2_0 :RE4_w0_0" intLanes=":RE4_12_0 :RE4_1_0 :RE4_1_1 :RE4_1_2 :RE4_4_0 :RE4_4_1 :RE4_4_2 :RE4_13_0 :RE4_14_0 :RE4_14_1 :RE4_15_0 :RE4_15_1 :RE4_c0_0 :RE4_c1_0 :RE4_c2_0" shape="837.00,600.40 863.00,600.40 863.00,579.60 837.00,579.60 836.83,580.43 836.62,580.73 836.33,580.93 835.96,581.06 835.50,581.10 835.50,598.90 836.33,599.07 836.62,599.27 836.83,599.57 836.96,599.94">
        <request index="0"  response="101000000000000" foes="101000000000000" cont="1"/>
        <request index="1"  response="011111100000000" foes="011111110000000" cont="0"/>
        <request index="2"  response="011111000000000" foes="011111110000000" cont="0"/>
        <request index="3"  response="011110000000000" foes="011111110000000" cont="0"/>
        <request index="4"  response="011000000000000" foes="011110000000000" cont="0"/>
        <request index="5"  response="011010000000000" foes="011110000000000" cont="0"/>
        <request index="6"  response="011110000000000" foes="011110000000000" cont="0"/>
        <request index="7"  response="110110000001110" foes="110110000001110" cont="1"/>
        <request index="8"  response="110000000001110" foes="110000000001110" cont="1"/>
        <request index="9"  response="110000000001110" foes="110000000001110" cont="1"/>
        <request index="10" response="101000011111110" foes="101000011111110" cont="1"/>
        <request index="11" response="101000011111110" foes="101000011111110" cont="1"/>
        <request index="12" response="000000000000000" foes="000110001111111" cont="0"/>
        <request index="13" response="000000000000000" foes="000001111111110" cont="0"/>
        <request index="14" response="000000000000000" foes="000111110000001" cont="0"/>
    </junction>
    <junction id="RN1" type="traffic_light" x="260.00" y="850.00" incLanes="RN4RN1_0 RN4RN1_1 RN4RN1_2 RN4RN1_3 B5RN1_0 B5RN1_1 B5RN1_2 RW4RN1_0 RW4RN1_1 RW4RN1_2 RW4RN1_3 :RN1_w1_0 :RN1_w2_0 :RN1_w0_0" intLanes=":RN1_0_0 :RN1_0_1 :RN1_0_2 :RN1_12_0 :RN1_13_0 :RN1_13_1 :RN1_14_0 :RN1_14_1 :RN1_15_0 :RN1_9_0 :RN1_9_1 :RN1_9_2 :RN1_c0_0 :RN1_c1_0 :RN1_c2_0" shape="270.40,863.00 270.40,837.00 269.57,836.83 269.27,836.62 269.07,836.33 268.94,835.96 268.90,835.50 251.10,835.50 250.93,836.33 250.72,836.62 250.43,836.83 250.06,836.96 249.60,837.00 249.60,863.00">
        <request index="0"  response="101000000000000" foes="101000011000000" cont="0"/>
        <request index="1"  response="101000001000000" foes="101000011000000" cont="0"/>
        <request index="2"  response="101000011000000" foes="101000011000000" cont="0"/>
        <request index="3"  response="011111011000000" foes="011111011000000" cont="1"/>
        <request index="4"  response="011111000000000" foes="011111000000000" cont="1"/>
        <request index="5"  response="011111000000000" foes="011111000000000" cont="1"/>
        <request index="6"  response="110111000001111" foes="110111000001111" cont="1"/>
        <request index="7"  response="110111000001111" foes="110111000001111" cont="1"/>
        <request index="8"  response="110000000000000" foes="110000000000000" cont="1"/>
        <request index="9"  response="101000011110000" foes="101000011111000" cont="0"/>
        <request index="10" response="101000011100000" foes="101000011111000" cont="0"/>
        <request index="11" response="101000011000000" foes="101000011111000" cont="0"/>
        <request index="12" response="000000000000000" foes="000111000111111" cont="0"/>
        <request index="13" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="14" response="000000000000000" foes="000111111000111" cont="0"/>
    </junction>
    <junction id="RN4" type="traffic_light" x="590.00" y="850.00" incLanes="RE4RN4_0 RE4RN4_1 RE4RN4_2 RE4RN4_3 E5RN4_0 E5RN4_1 E5RN4_2 RN1RN4_0 RN1RN4_1 RN1RN4_2 RN1RN4_3 :RN4_w1_0 :RN4_w2_0 :RN4_w0_0" intLanes=":RN4_0_0 :RN4_0_1 :RN4_0_2 :RN4_12_0 :RN4_13_0 :RN4_13_1 :RN4_14_0 :RN4_14_1 :RN4_15_0 :RN4_9_0 :RN4_9_1 :RN4_9_2 :RN4_c0_0 :RN4_c1_0 :RN4_c2_0" shape="600.40,863.00 600.40,837.00 599.57,836.83 599.27,836.62 599.07,836.33 598.94,835.96 598.90,835.50 581.10,835.50 580.93,836.33 580.73,836.62 580.43,836.83 580.06,836.96 579.60,837.00 579.60,863.00">
        <request index="0"  response="101000000000000" foes="101000011000000" cont="0"/>
        <request index="1"  response="101000001000000" foes="101000011000000" cont="0"/>
        <request index="2"  response="101000011000000" foes="101000011000000" cont="0"/>
        <request index="3"  response="011111011000000" foes="011111011000000" cont="1"/>
        <request index="4"  response="011111000000000" foes="011111000000000" cont="1"/>
        <request index="5"  response="011111000000000" foes="011111000000000" cont="1"/>
        <request index="6"  response="110111000001111" foes="110111000001111" cont="1"/>
        <request index="7"  response="110111000001111" foes="110111000001111" cont="1"/>
        <request index="8"  response="110000000000000" foes="110000000000000" cont="1"/>
        <request index="9"  response="101000011110000" foes="101000011111000" cont="0"/>
        <request index="10" response="101000011100000" foes="101000011111000" cont="0"/>
        <request index="11" response="101000011000000" foes="101000011111000" cont="0"/>
        <request index="12" response="000000000000000" foes="000111000111111" cont="0"/>
        <request index="13" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="14" response="000000000000000" foes="000111111000111" cont="0"/>
    </junction>
    <junction id="RS1" type="traffic_light" x="260.00" y="0.00" incLanes="B0RS1_0 B0RS1_1 B0RS1_2 RS4RS1_0 RS4RS1_1 RS4RS1_2 RS4RS1_3 RW1RS1_0 RW1RS1_1 RW1RS1_2 RW1RS1_3 :RS1_w1_0 :RS1_w2_0 :RS1_w0_0" intLanes=":RS1_12_0 :RS1_12_1 :RS1_13_0 :RS1_13_1 :RS1_14_0 :RS1_5_0 :RS1_5_1 :RS1_5_2 :RS1_8_0 :RS1_8_1 :RS1_8_2 :RS1_15_0 :RS1_c0_0 :RS1_c1_0 :RS1_c2_0" shape="251.10,14.50 268.90,14.50 269.07,13.67 269.27,13.38 269.57,13.17 269.94,13.04 270.40,13.00 270.40,-13.00 249.60,-13.00 249.60,13.00 250.43,13.17 250.72,13.38 250.93,13.67 251.06,14.04">
        <request index="0"  response="101000011100000" foes="101000011100000" cont="1"/>
        <request index="1"  response="101000011100000" foes="101000011100000" cont="1"/>
        <request index="2"  response="011111111100000" foes="011111111100000" cont="1"/>
        <request index="3"  response="011111111100000" foes="011111111100000" cont="1"/>
        <request index="4"  response="011000000000000" foes="011000000000000" cont="1"/>
        <request index="5"  response="110000000001111" foes="110100000001111" cont="0"/>
        <request index="6"  response="110000000001110" foes="110100000001111" cont="0"/>
        <request index="7"  response="110000000001100" foes="110100000001111" cont="0"/>
        <request index="8"  response="110000000000000" foes="110000000001100" cont="0"/>
        <request index="9"  response="110000000000100" foes="110000000001100" cont="0"/>
        <request index="10" response="110000000001100" foes="110000000001100" cont="0"/>
        <request index="11" response="101000011101100" foes="101000011101100" cont="1"/>
        <request index="12" response="000000000000000" foes="000100000011111" cont="0"/>
        <request index="13" response="000000000000000" foes="000011111111100" cont="0"/>
        <request index="14" response="000000000000000" foes="000111111100011" cont="0"/>
    </junction>
    <junction id="RS4" type="traffic_light" x="590.00" y="0.00" incLanes="E0RS4_0 E0RS4_1 E0RS4_2 RE1RS4_0 RE1RS4_1 RE1RS4_2 RE1RS4_3 RS1RS4_0 RS1RS4_1 RS1RS4_2 RS1RS4_3 :RS4_w1_0 :RS4_w2_0 :RS4_w0_0" intLanes=":RS4_12_0 :RS4_12_1 :RS4_13_0 :RS4_13_1 :RS4_14_0 :RS4_5_0 :RS4_5_1 :RS4_5_2 :RS4_8_0 :RS4_8_1 :RS4_8_2 :RS4_15_0 :RS4_c0_0 :RS4_c1_0 :RS4_c2_0" shape="581.10,14.50 598.90,14.50 599.07,13.67 599.27,13.38 599.57,13.17 599.94,13.04 600.40,13.00 600.40,-13.00 579.60,-13.00 579.60,13.00 580.43,13.17 580.73,13.38 580.93,13.67 581.06,14.04">
        <request index="0"  response="101000011100000" foes="101000011100000" cont="1"/>
        <request index="1"  response="101000011100000" foes="101000011100000" cont="1"/>
        <request index="2"  response="011111111100000" foes="011111111100000" cont="1"/>
        <request index="3"  response="011111111100000" foes="011111111100000" cont="1"/>
        <request index="4"  response="011000000000000" foes="011000000000000" cont="1"/>
        <request index="5"  response="110000000001111" foes="110100000001111" cont="0"/>
        <request index="6"  response="110000000001110" foes="110100000001111" cont="0"/>
        <request index="7"  response="110000000001100" foes="110100000001111" cont="0"/>
        <request index="8"  response="110000000000000" foes="110000000001100" cont="0"/>
        <request index="9"  response="110000000000100" foes="110000000001100" cont="0"/>
        <request index="10" response="110000000001100" foes="110000000001100" cont="0"/>
        <request index="11" response="101000011101100" foes="101000011101100" cont="1"/>
        <request index="12" response="000000000000000" foes="000100000011111" cont="0"/>
        <request index="13" response="000000000000000" foes="000011111111100" cont="0"/>
        <request index="14" response="000000000000000" foes="000111111100011" cont="0"/>
    </junction>
    <junction id="RW1" type="traffic_light" x="0.00" y="260.00" incLanes="RW4RW1_0 RW4RW1_1 RW4RW1_2 RW4RW1_3 A1RW1_0 A1RW1_1 A1RW1_2 RS1RW1_0 RS1RW1_1 RS1RW1_2 RS1RW1_3 :RW1_w1_0 :RW1_w2_0 :RW1_w0_0" intLanes=":RW1_0_0 :RW1_0_1 :RW1_0_2 :RW1_12_0 :RW1_13_0 :RW1_13_1 :RW1_14_0 :RW1_14_1 :RW1_15_0 :RW1_9_0 :RW1_9_1 :RW1_9_2 :RW1_c0_0 :RW1_c1_0 :RW1_c2_0" shape="-13.00,270.40 13.00,270.40 13.17,269.57 13.38,269.27 13.67,269.07 14.04,268.94 14.50,268.90 14.50,251.10 13.67,250.93 13.38,250.72 13.17,250.43 13.04,250.06 13.00,249.60 -13.00,249.60">
        <request index="0"  response="101000000000000" foes="101000011000000" cont="0"/>
        <request index="1"  response="101000001000000" foes="101000011000000" cont="0"/>
        <request index="2"  response="101000011000000" foes="101000011000000" cont="0"/>
        <request index="3"  response="011111011000000" foes="011111011000000" cont="1"/>
        <request index="4"  response="011111000000000" foes="011111000000000" cont="1"/>
        <request index="5"  response="011111000000000" foes="011111000000000" cont="1"/>
        <request index="6"  response="110111000001111" foes="110111000001111" cont="1"/>
        <request index="7"  response="110111000001111" foes="110111000001111" cont="1"/>
        <request index="8"  response="110000000000000" foes="110000000000000" cont="1"/>
        <request index="9"  response="101000011110000" foes="101000011111000" cont="0"/>
        <request index="10" response="101000011100000" foes="101000011111000" cont="0"/>
        <request index="11" response="101000011000000" foes="101000011111000" cont="0"/>
        <request index="12" response="000000000000000" foes="000111000111111" cont="0"/>
        <request index="13" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="14" response="000000000000000" foes="000111111000111" cont="0"/>
    </junction>
    <junction id="RW4" type="traffic_light" x="0.00" y="590.00" incLanes="RN1RW4_0 RN1RW4_1 RN1RW4_2 RN1RW4_3 A4RW4_0 A4RW4_1 A4RW4_2 RW1RW4_0 RW1RW4_1 RW1RW4_2 RW1RW4_3 :RW4_w1_0 :RW4_w2_0 :RW4_w0_0" intLanes=":RW4_0_0 :RW4_0_1 :RW4_0_2 :RW4_12_0 :RW4_13_0 :RW4_13_1 :RW4_14_0 :RW4_14_1 :RW4_15_0 :RW4_9_0 :RW4_9_1 :RW4_9_2 :RW4_c0_0 :RW4_c1_0 :RW4_c2_0" shape="-13.00,600.40 13.00,600.40 13.17,599.57 13.38,599.27 13.67,599.07 14.04,598.94 14.50,598.90 14.50,581.10 13.67,580.93 13.38,580.73 13.17,580.43 13.04,580.06 13.00,579.60 -13.00,579.60">
        <request index="0"  response="101000000000000" foes="101000011000000" cont="0"/>
        <request index="1"  response="101000001000000" foes="101000011000000" cont="0"/>
        <request index="2"  response="101000011000000" foes="101000011000000" cont="0"/>
        <request index="3"  response="011111011000000" foes="011111011000000" cont="1"/>
        <request index="4"  response="011111000000000" foes="011111000000000" cont="1"/>
        <request index="5"  response="011111000000000" foes="011111000000000" cont="1"/>
        <request index="6"  response="110111000001111" foes="110111000001111" cont="1"/>
        <request index="7"  response="110111000001111" foes="110111000001111" cont="1"/>
        <request index="8"  response="110000000000000" foes="110000000000000" cont="1"/>
        <request index="9"  response="101000011110000" foes="101000011111000" cont="0"/>
        <request index="10" response="101000011100000" foes="101000011111000" cont="0"/>
        <request index="11" response="101000011000000" foes="101000011111000" cont="0"/>
        <request index="12" response="000000000000000" foes="000111000111111" cont="0"/>
        <request index="13" response="000000000000000" foes="000000111111000" cont="0"/>
        <request index="14" response="000000000000000" foes="000111111000111" cont="0"/>
    </junction>

    <junction id=":A0_4_0" type="internal" x="158.20" y="154.90" incLanes=":A0_2_0" intLanes=":A0_c0_0"/>
    <junction id=":A0_4_1" type="internal" x="152.54" y="154.90" incLanes=":A0_2_1" intLanes=":A0_c0_0"/>
    <junction id=":A1_16_0" type="internal" x="143.60" y="266.08" incLanes=":A1_0_0" intLanes=":A1_5_0 :A1_5_1 :A1_11_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A1_17_0" type="internal" x="149.11" y="265.44" incLanes=":A1_3_0 A0A1_1 A0A1_2" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_18_0" type="internal" x="156.08" y="266.40" incLanes=":A1_4_0" intLanes=":A1_9_0 :A1_9_1 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_19_0" type="internal" x="155.44" y="260.89" incLanes=":A1_7_0 RW1A1_1 RW1A1_2" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_20_0" type="internal" x="156.40" y="253.92" incLanes=":A1_8_0" intLanes=":A1_3_0 :A1_13_0 :A1_13_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_21_0" type="internal" x="150.89" y="254.56" incLanes=":A1_11_0 A2A1_1 A2A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_22_0" type="internal" x="143.92" y="253.60" incLanes=":A1_12_0" intLanes=":A1_1_0 :A1_1_1 :A1_7_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_23_0" type="internal" x="144.56" y="259.11" incLanes=":A1_15_0 B1A1_1 B1A1_2" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A2_9_0" type="internal" x="149.11" y="375.44" incLanes=":A2_2_0 A1A2_1 A1A2_2" intLanes=":A2_5_0 :A2_7_0 :A2_7_1 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_10_0" type="internal" x="156.08" y="376.40" incLanes=":A2_3_0" intLanes=":A2_7_0 :A2_7_1 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_10_1" type="internal" x="152.24" y="376.40" incLanes=":A2_3_1" intLanes=":A2_7_0 :A2_7_1 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_11_0" type="internal" x="148.97" y="363.60" incLanes=":A2_5_0" intLanes=":A2_0_0 :A2_0_1 :A2_2_0 :A2_7_0 :A2_7_1 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_12_0" type="internal" x="156.40" y="363.92" incLanes=":A2_6_0" intLanes=":A2_c1_0 :A2_c2_0"/>
    <junction id=":A3_9_0" type="internal" x="149.11" y="485.44" incLanes=":A3_2_0 A2A3_1 A2A3_2" intLanes=":A3_5_0 :A3_7_0 :A3_7_1 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_10_0" type="internal" x="156.08" y="486.40" incLanes=":A3_3_0" intLanes=":A3_7_0 :A3_7_1 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_10_1" type="internal" x="152.24" y="486.40" incLanes=":A3_3_1" intLanes=":A3_7_0 :A3_7_1 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_11_0" type="internal" x="148.97" y="473.60" incLanes=":A3_5_0" intLanes=":A3_0_0 :A3_0_1 :A3_2_0 :A3_7_0 :A3_7_1 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_12_0" type="internal" x="156.40" y="473.92" incLanes=":A3_6_0" intLanes=":A3_c1_0 :A3_c2_0"/>
    <junction id=":A4_16_0" type="internal" x="143.60" y="596.08" incLanes=":A4_0_0" intLanes=":A4_5_0 :A4_5_1 :A4_11_0 :A4_c0_0 :A4_c3_0"/>
    <junction id=":A4_17_0" type="internal" x="149.11" y="595.44" incLanes=":A4_3_0 A3A4_1 A3A4_2" intLanes=":A4_5_0 :A4_5_1 :A4_7_0 :A4_8_0 :A4_9_0 :A4_9_1 :A4_13_0 :A4_13_1 :A4_15_0 :A4_c0_0 :A4_c1_0"/>
    <junction id=":A4_18_0" type="internal" x="156.08" y="596.40" incLanes=":A4_4_0" intLanes=":A4_9_0 :A4_9_1 :A4_15_0 :A4_c0_0 :A4_c1_0"/>
    <junction id=":A4_19_0" type="internal" x="155.44" y="590.89" incLanes=":A4_7_0 RW4A4_1 RW4A4_2" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_9_0 :A4_9_1 :A4_11_0 :A4_12_0 :A4_13_0 :A4_13_1 :A4_c1_0 :A4_c2_0"/>
    <junction id=":A4_20_0" type="internal" x="156.40" y="583.92" incLanes=":A4_8_0" intLanes=":A4_3_0 :A4_13_0 :A4_13_1 :A4_c1_0 :A4_c2_0"/>
    <junction id=":A4_21_0" type="internal" x="150.89" y="584.56" incLanes=":A4_11_0 A5A4_1 A5A4_2" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_5_0 :A4_5_1 :A4_7_0 :A4_13_0 :A4_13_1 :A4_15_0 :A4_c2_0 :A4_c3_0"/>
    <junction id=":A4_22_0" type="internal" x="143.92" y="583.60" incLanes=":A4_12_0" intLanes=":A4_1_0 :A4_1_1 :A4_7_0 :A4_c2_0 :A4_c3_0"/>
    <junction id=":A4_23_0" type="internal" x="144.56" y="589.11" incLanes=":A4_15_0 B4A4_1 B4A4_2" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_4_0 :A4_5_0 :A4_5_1 :A4_9_0 :A4_9_1 :A4_11_0 :A4_c0_0 :A4_c3_0"/>
    <junction id=":A5_4_0" type="internal" x="154.90" y="691.80" incLanes=":A5_2_0" intLanes=":A5_c0_0"/>
    <junction id=":A5_4_1" type="internal" x="154.90" y="697.46" incLanes=":A5_2_1" intLanes=":A5_c0_0"/>
    <junction id=":B0_16_0" type="internal" x="253.60" y="156.08" incLanes=":B0_0_0" intLanes=":B0_5_0 :B0_5_1 :B0_11_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B0_17_0" type="internal" x="259.11" y="155.44" incLanes=":B0_3_0 RS1B0_1 RS1B0_2" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_18_0" type="internal" x="266.08" y="156.40" incLanes=":B0_4_0" intLanes=":B0_9_0 :B0_9_1 :B0_15_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_19_0" type="internal" x="265.44" y="150.89" incLanes=":B0_7_0 A0B0_1 A0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_9_0 :B0_9_1 :B0_11_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_20_0" type="internal" x="266.40" y="143.92" incLanes=":B0_8_0" intLanes=":B0_3_0 :B0_13_0 :B0_13_1 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_21_0" type="internal" x="260.89" y="144.56" incLanes=":B0_11_0 B1B0_1 B1B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_22_0" type="internal" x="253.92" y="143.60" incLanes=":B0_12_0" intLanes=":B0_1_0 :B0_1_1 :B0_7_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_23_0" type="internal" x="254.56" y="149.11" incLanes=":B0_15_0 C0B0_1 C0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_9_0 :B0_9_1 :B0_11_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B1_16_0" type="internal" x="253.60" y="266.08" incLanes=":B1_0_0" intLanes=":B1_5_0 :B1_5_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_17_0" type="internal" x="259.11" y="265.44" incLanes=":B1_3_0 B0B1_1 B0B1_2" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_18_0" type="internal" x="266.08" y="266.40" incLanes=":B1_4_0" intLanes=":B1_9_0 :B1_9_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_19_0" type="internal" x="265.44" y="260.89" incLanes=":B1_7_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_20_0" type="internal" x="266.40" y="253.92" incLanes=":B1_8_0" intLanes=":B1_3_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_21_0" type="internal" x="260.89" y="254.56" incLanes=":B1_11_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_22_0" type="internal" x="253.92" y="253.60" incLanes=":B1_12_0" intLanes=":B1_1_0 :B1_1_1 :B1_7_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_23_0" type="internal" x="254.56" y="259.11" incLanes=":B1_15_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_16_0" type="internal" x="253.60" y="376.08" incLanes=":B2_0_0" intLanes=":B2_5_0 :B2_5_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_17_0" type="internal" x="259.11" y="375.44" incLanes=":B2_3_0 B1B2_1 B1B2_2" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_18_0" type="internal" x="266.08" y="376.40" incLanes=":B2_4_0" intLanes=":B2_9_0 :B2_9_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_19_0" type="internal" x="265.44" y="370.89" incLanes=":B2_7_0 A2B2_1 A2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_20_0" type="internal" x="266.40" y="363.92" incLanes=":B2_8_0" intLanes=":B2_3_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_21_0" type="internal" x="260.89" y="364.56" incLanes=":B2_11_0 B3B2_1 B3B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_22_0" type="internal" x="253.92" y="363.60" incLanes=":B2_12_0" intLanes=":B2_1_0 :B2_1_1 :B2_7_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_23_0" type="internal" x="254.56" y="369.11" incLanes=":B2_15_0 C2B2_1 C2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B3_16_0" type="internal" x="253.60" y="486.08" incLanes=":B3_0_0" intLanes=":B3_5_0 :B3_5_1 :B3_11_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B3_17_0" type="internal" x="259.11" y="485.44" incLanes=":B3_3_0 B2B3_1 B2B3_2" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_18_0" type="internal" x="266.08" y="486.40" incLanes=":B3_4_0" intLanes=":B3_9_0 :B3_9_1 :B3_15_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_19_0" type="internal" x="265.44" y="480.89" incLanes=":B3_7_0 A3B3_1 A3B3_2" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_20_0" type="internal" x="266.40" y="473.92" incLanes=":B3_8_0" intLanes=":B3_3_0 :B3_13_0 :B3_13_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_21_0" type="internal" x="260.89" y="474.56" incLanes=":B3_11_0 B4B3_1 B4B3_2" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_22_0" type="internal" x="253.92" y="473.60" incLanes=":B3_12_0" intLanes=":B3_1_0 :B3_1_1 :B3_7_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_23_0" type="internal" x="254.56" y="479.11" incLanes=":B3_15_0 C3B3_1 C3B3_2" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B4_16_0" type="internal" x="253.60" y="596.08" incLanes=":B4_0_0" intLanes=":B4_5_0 :B4_5_1 :B4_11_0 :B4_c0_0 :B4_c3_0"/>
    <junction id=":B4_17_0" type="internal" x="259.11" y="595.44" incLanes=":B4_3_0 B3B4_1 B3B4_2" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_13_0 :B4_13_1 :B4_15_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_18_0" type="internal" x="266.08" y="596.40" incLanes=":B4_4_0" intLanes=":B4_9_0 :B4_9_1 :B4_15_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_19_0" type="internal" x="265.44" y="590.89" incLanes=":B4_7_0 A4B4_1 A4B4_2" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_9_0 :B4_9_1 :B4_11_0 :B4_12_0 :B4_13_0 :B4_13_1 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_20_0" type="internal" x="266.40" y="583.92" incLanes=":B4_8_0" intLanes=":B4_3_0 :B4_13_0 :B4_13_1 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_21_0" type="internal" x="260.89" y="584.56" incLanes=":B4_11_0 B5B4_1 B5B4_2" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_5_0 :B4_5_1 :B4_7_0 :B4_13_0 :B4_13_1 :B4_15_0 :B4_c2_0 :B4_c3_0"/>
    <junction id=":B4_22_0" type="internal" x="253.92" y="583.60" incLanes=":B4_12_0" intLanes=":B4_1_0 :B4_1_1 :B4_7_0 :B4_c2_0 :B4_c3_0"/>
    <junction id=":B4_23_0" type="internal" x="254.56" y="589.11" incLanes=":B4_15_0 C4B4_1 C4B4_2" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_9_0 :B4_9_1 :B4_11_0 :B4_c0_0 :B4_c3_0"/>
    <junction id=":B5_16_0" type="internal" x="253.60" y="706.08" incLanes=":B5_0_0" intLanes=":B5_5_0 :B5_5_1 :B5_11_0 :B5_c0_0 :B5_c3_0"/>
    <junction id=":B5_17_0" type="internal" x="259.11" y="705.44" incLanes=":B5_3_0 B4B5_1 B4B5_2" intLanes=":B5_5_0 :B5_5_1 :B5_7_0 :B5_8_0 :B5_9_0 :B5_9_1 :B5_13_0 :B5_13_1 :B5_15_0 :B5_c0_0 :B5_c1_0"/>
    <junction id=":B5_18_0" type="internal" x="266.08" y="706.40" incLanes=":B5_4_0" intLanes=":B5_9_0 :B5_9_1 :B5_15_0 :B5_c0_0 :B5_c1_0"/>
    <junction id=":B5_19_0" type="internal" x="265.44" y="700.89" incLanes=":B5_7_0 A5B5_1 A5B5_2" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_9_0 :B5_9_1 :B5_11_0 :B5_12_0 :B5_13_0 :B5_13_1 :B5_c1_0 :B5_c2_0"/>
    <junction id=":B5_20_0" type="internal" x="266.40" y="693.92" incLanes=":B5_8_0" intLanes=":B5_3_0 :B5_13_0 :B5_13_1 :B5_c1_0 :B5_c2_0"/>
    <junction id=":B5_21_0" type="internal" x="260.89" y="694.56" incLanes=":B5_11_0 RN1B5_1 RN1B5_2" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_5_0 :B5_5_1 :B5_7_0 :B5_13_0 :B5_13_1 :B5_15_0 :B5_c2_0 :B5_c3_0"/>
    <junction id=":B5_22_0" type="internal" x="253.92" y="693.60" incLanes=":B5_12_0" intLanes=":B5_1_0 :B5_1_1 :B5_7_0 :B5_c2_0 :B5_c3_0"/>
    <junction id=":B5_23_0" type="internal" x="254.56" y="699.11" incLanes=":B5_15_0 C5B5_1 C5B5_2" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_4_0 :B5_5_0 :B5_5_1 :B5_9_0 :B5_9_1 :B5_11_0 :B5_c0_0 :B5_c3_0"/>
    <junction id=":C0_9_0" type="internal" x="363.60" y="156.08" incLanes=":C0_0_0" intLanes=":C0_4_0 :C0_4_1 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C0_9_1" type="internal" x="363.60" y="152.24" incLanes=":C0_0_1" intLanes=":C0_4_0 :C0_4_1 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C0_10_0" type="internal" x="376.40" y="148.97" incLanes=":C0_2_0" intLanes=":C0_4_0 :C0_4_1 :C0_6_0 :C0_6_1 :C0_8_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_11_0" type="internal" x="376.08" y="156.40" incLanes=":C0_3_0" intLanes=":C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_12_0" type="internal" x="364.56" y="149.11" incLanes=":C0_8_0 D0C0_1 D0C0_2" intLanes=":C0_2_0 :C0_4_0 :C0_4_1 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C1_16_0" type="internal" x="363.60" y="266.08" incLanes=":C1_0_0" intLanes=":C1_5_0 :C1_5_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_17_0" type="internal" x="369.11" y="265.44" incLanes=":C1_3_0 C0C1_1 C0C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_18_0" type="internal" x="376.08" y="266.40" incLanes=":C1_4_0" intLanes=":C1_9_0 :C1_9_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_19_0" type="internal" x="375.44" y="260.89" incLanes=":C1_7_0 B1C1_1 B1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_20_0" type="internal" x="376.40" y="253.92" incLanes=":C1_8_0" intLanes=":C1_3_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_21_0" type="internal" x="370.89" y="254.56" incLanes=":C1_11_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_22_0" type="internal" x="363.92" y="253.60" incLanes=":C1_12_0" intLanes=":C1_1_0 :C1_1_1 :C1_7_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_23_0" type="internal" x="364.56" y="259.11" incLanes=":C1_15_0 D1C1_1 D1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_16_0" type="internal" x="363.60" y="376.08" incLanes=":C2_0_0" intLanes=":C2_5_0 :C2_5_1 :C2_11_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_17_0" type="internal" x="369.11" y="375.44" incLanes=":C2_3_0 C1C2_1 C1C2_2" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_18_0" type="internal" x="376.08" y="376.40" incLanes=":C2_4_0" intLanes=":C2_9_0 :C2_9_1 :C2_15_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_19_0" type="internal" x="375.44" y="370.89" incLanes=":C2_7_0 B2C2_1 B2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_20_0" type="internal" x="376.40" y="363.92" incLanes=":C2_8_0" intLanes=":C2_3_0 :C2_13_0 :C2_13_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_21_0" type="internal" x="370.89" y="364.56" incLanes=":C2_11_0 C3C2_1 C3C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_22_0" type="internal" x="363.92" y="363.60" incLanes=":C2_12_0" intLanes=":C2_1_0 :C2_1_1 :C2_7_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_23_0" type="internal" x="364.56" y="369.11" incLanes=":C2_15_0 D2C2_1 D2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_16_0" type="internal" x="363.60" y="486.08" incLanes=":C3_0_0" intLanes=":C3_5_0 :C3_5_1 :C3_11_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C3_17_0" type="internal" x="369.11" y="485.44" incLanes=":C3_3_0 C2C3_1 C2C3_2" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_18_0" type="internal" x="376.08" y="486.40" incLanes=":C3_4_0" intLanes=":C3_9_0 :C3_9_1 :C3_15_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_19_0" type="internal" x="375.44" y="480.89" incLanes=":C3_7_0 B3C3_1 B3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_20_0" type="internal" x="376.40" y="473.92" incLanes=":C3_8_0" intLanes=":C3_3_0 :C3_13_0 :C3_13_1 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_21_0" type="internal" x="370.89" y="474.56" incLanes=":C3_11_0 C4C3_1 C4C3_2" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_22_0" type="internal" x="363.92" y="473.60" incLanes=":C3_12_0" intLanes=":C3_1_0 :C3_1_1 :C3_7_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_23_0" type="internal" x="364.56" y="479.11" incLanes=":C3_15_0 D3C3_1 D3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C4_16_0" type="internal" x="363.60" y="596.08" incLanes=":C4_0_0" intLanes=":C4_5_0 :C4_5_1 :C4_11_0 :C4_c0_0 :C4_c3_0"/>
    <junction id=":C4_17_0" type="internal" x="369.11" y="595.44" incLanes=":C4_3_0 C3C4_1 C3C4_2" intLanes=":C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_13_0 :C4_13_1 :C4_15_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_18_0" type="internal" x="376.08" y="596.40" incLanes=":C4_4_0" intLanes=":C4_9_0 :C4_9_1 :C4_15_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_19_0" type="internal" x="375.44" y="590.89" incLanes=":C4_7_0 B4C4_1 B4C4_2" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_9_0 :C4_9_1 :C4_11_0 :C4_12_0 :C4_13_0 :C4_13_1 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_20_0" type="internal" x="376.40" y="583.92" incLanes=":C4_8_0" intLanes=":C4_3_0 :C4_13_0 :C4_13_1 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_21_0" type="internal" x="370.89" y="584.56" incLanes=":C4_11_0 C5C4_1 C5C4_2" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_5_0 :C4_5_1 :C4_7_0 :C4_13_0 :C4_13_1 :C4_15_0 :C4_c2_0 :C4_c3_0"/>
    <junction id=":C4_22_0" type="internal" x="363.92" y="583.60" incLanes=":C4_12_0" intLanes=":C4_1_0 :C4_1_1 :C4_7_0 :C4_c2_0 :C4_c3_0"/>
    <junction id=":C4_23_0" type="internal" x="364.56" y="589.11" incLanes=":C4_15_0 D4C4_1 D4C4_2" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_9_0 :C4_9_1 :C4_11_0 :C4_c0_0 :C4_c3_0"/>
    <junction id=":C5_9_0" type="internal" x="375.44" y="700.89" incLanes=":C5_2_0 B5C5_1 B5C5_2" intLanes=":C5_5_0 :C5_7_0 :C5_7_1 :C5_c0_0 :C5_c1_0"/>
    <junction id=":C5_10_0" type="internal" x="376.40" y="693.92" incLanes=":C5_3_0" intLanes=":C5_7_0 :C5_7_1 :C5_c0_0 :C5_c1_0"/>
    <junction id=":C5_10_1" type="internal" x="376.40" y="697.76" incLanes=":C5_3_1" intLanes=":C5_7_0 :C5_7_1 :C5_c0_0 :C5_c1_0"/>
    <junction id=":C5_11_0" type="internal" x="363.60" y="701.03" incLanes=":C5_5_0" intLanes=":C5_0_0 :C5_0_1 :C5_2_0 :C5_7_0 :C5_7_1 :C5_c1_0 :C5_c2_0"/>
    <junction id=":C5_12_0" type="internal" x="363.92" y="693.60" incLanes=":C5_6_0" intLanes=":C5_c1_0 :C5_c2_0"/>
    <junction id=":D0_9_0" type="internal" x="473.60" y="156.08" incLanes=":D0_0_0" intLanes=":D0_4_0 :D0_4_1 :D0_c0_0 :D0_c2_0"/>
    <junction id=":D0_9_1" type="internal" x="473.60" y="152.24" incLanes=":D0_0_1" intLanes=":D0_4_0 :D0_4_1 :D0_c0_0 :D0_c2_0"/>
    <junction id=":D0_10_0" type="internal" x="486.40" y="148.97" incLanes=":D0_2_0" intLanes=":D0_4_0 :D0_4_1 :D0_6_0 :D0_6_1 :D0_8_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_11_0" type="internal" x="486.08" y="156.40" incLanes=":D0_3_0" intLanes=":D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_12_0" type="internal" x="474.56" y="149.11" incLanes=":D0_8_0 E0D0_1 E0D0_2" intLanes=":D0_2_0 :D0_4_0 :D0_4_1 :D0_c0_0 :D0_c2_0"/>
    <junction id=":D1_16_0" type="internal" x="473.60" y="266.08" incLanes=":D1_0_0" intLanes=":D1_5_0 :D1_5_1 :D1_11_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D1_17_0" type="internal" x="479.11" y="265.44" incLanes=":D1_3_0 D0D1_1 D0D1_2" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_18_0" type="internal" x="486.08" y="266.40" incLanes=":D1_4_0" intLanes=":D1_9_0 :D1_9_1 :D1_15_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_19_0" type="internal" x="485.44" y="260.89" incLanes=":D1_7_0 C1D1_1 C1D1_2" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_20_0" type="internal" x="486.40" y="253.92" incLanes=":D1_8_0" intLanes=":D1_3_0 :D1_13_0 :D1_13_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_21_0" type="internal" x="480.89" y="254.56" incLanes=":D1_11_0 D2D1_1 D2D1_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_22_0" type="internal" x="473.92" y="253.60" incLanes=":D1_12_0" intLanes=":D1_1_0 :D1_1_1 :D1_7_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_23_0" type="internal" x="474.56" y="259.11" incLanes=":D1_15_0 E1D1_1 E1D1_2" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D2_16_0" type="internal" x="473.60" y="376.08" incLanes=":D2_0_0" intLanes=":D2_5_0 :D2_5_1 :D2_11_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D2_17_0" type="internal" x="479.11" y="375.44" incLanes=":D2_3_0 D1D2_1 D1D2_2" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_18_0" type="internal" x="486.08" y="376.40" incLanes=":D2_4_0" intLanes=":D2_9_0 :D2_9_1 :D2_15_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_19_0" type="internal" x="485.44" y="370.89" incLanes=":D2_7_0 C2D2_1 C2D2_2" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_9_0 :D2_9_1 :D2_11_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_20_0" type="internal" x="486.40" y="363.92" incLanes=":D2_8_0" intLanes=":D2_3_0 :D2_13_0 :D2_13_1 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_21_0" type="internal" x="480.89" y="364.56" incLanes=":D2_11_0 D3D2_1 D3D2_2" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_22_0" type="internal" x="473.92" y="363.60" incLanes=":D2_12_0" intLanes=":D2_1_0 :D2_1_1 :D2_7_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_23_0" type="internal" x="474.56" y="369.11" incLanes=":D2_15_0 E2D2_1 E2D2_2" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_9_0 :D2_9_1 :D2_11_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D3_16_0" type="internal" x="473.60" y="486.08" incLanes=":D3_0_0" intLanes=":D3_5_0 :D3_5_1 :D3_11_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D3_17_0" type="internal" x="479.11" y="485.44" incLanes=":D3_3_0 D2D3_1 D2D3_2" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_18_0" type="internal" x="486.08" y="486.40" incLanes=":D3_4_0" intLanes=":D3_9_0 :D3_9_1 :D3_15_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_19_0" type="internal" x="485.44" y="480.89" incLanes=":D3_7_0 C3D3_1 C3D3_2" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_20_0" type="internal" x="486.40" y="473.92" incLanes=":D3_8_0" intLanes=":D3_3_0 :D3_13_0 :D3_13_1 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_21_0" type="internal" x="480.89" y="474.56" incLanes=":D3_11_0 D4D3_1 D4D3_2" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_22_0" type="internal" x="473.92" y="473.60" incLanes=":D3_12_0" intLanes=":D3_1_0 :D3_1_1 :D3_7_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_23_0" type="internal" x="474.56" y="479.11" incLanes=":D3_15_0 E3D3_1 E3D3_2" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_9_0 :D3_9_1 :D3_11_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D4_16_0" type="internal" x="473.60" y="596.08" incLanes=":D4_0_0" intLanes=":D4_5_0 :D4_5_1 :D4_11_0 :D4_c0_0 :D4_c3_0"/>
    <junction id=":D4_17_0" type="internal" x="479.11" y="595.44" incLanes=":D4_3_0 D3D4_1 D3D4_2" intLanes=":D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_13_0 :D4_13_1 :D4_15_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_18_0" type="internal" x="486.08" y="596.40" incLanes=":D4_4_0" intLanes=":D4_9_0 :D4_9_1 :D4_15_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_19_0" type="internal" x="485.44" y="590.89" incLanes=":D4_7_0 C4D4_1 C4D4_2" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_9_0 :D4_9_1 :D4_11_0 :D4_12_0 :D4_13_0 :D4_13_1 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_20_0" type="internal" x="486.40" y="583.92" incLanes=":D4_8_0" intLanes=":D4_3_0 :D4_13_0 :D4_13_1 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_21_0" type="internal" x="480.89" y="584.56" incLanes=":D4_11_0 D5D4_1 D5D4_2" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_5_0 :D4_5_1 :D4_7_0 :D4_13_0 :D4_13_1 :D4_15_0 :D4_c2_0 :D4_c3_0"/>
    <junction id=":D4_22_0" type="internal" x="473.92" y="583.60" incLanes=":D4_12_0" intLanes=":D4_1_0 :D4_1_1 :D4_7_0 :D4_c2_0 :D4_c3_0"/>
    <junction id=":D4_23_0" type="internal" x="474.56" y="589.11" incLanes=":D4_15_0 E4D4_1 E4D4_2" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_9_0 :D4_9_1 :D4_11_0 :D4_c0_0 :D4_c3_0"/>
    <junction id=":D5_9_0" type="internal" x="485.44" y="700.89" incLanes=":D5_2_0 C5D5_1 C5D5_2" intLanes=":D5_5_0 :D5_7_0 :D5_7_1 :D5_c0_0 :D5_c1_0"/>
    <junction id=":D5_10_0" type="internal" x="486.40" y="693.92" incLanes=":D5_3_0" intLanes=":D5_7_0 :D5_7_1 :D5_c0_0 :D5_c1_0"/>
    <junction id=":D5_10_1" type="internal" x="486.40" y="697.76" incLanes=":D5_3_1" intLanes=":D5_7_0 :D5_7_1 :D5_c0_0 :D5_c1_0"/>
    <junction id=":D5_11_0" type="internal" x="473.60" y="701.03" incLanes=":D5_5_0" intLanes=":D5_0_0 :D5_0_1 :D5_2_0 :D5_7_0 :D5_7_1 :D5_c1_0 :D5_c2_0"/>
    <junction id=":D5_12_0" type="internal" x="473.92" y="693.60" incLanes=":D5_6_0" intLanes=":D5_c1_0 :D5_c2_0"/>
    <junction id=":E0_16_0" type="internal" x="583.60" y="156.08" incLanes=":E0_0_0" intLanes=":E0_5_0 :E0_5_1 :E0_11_0 :E0_c0_0 :E0_c3_0"/>
    <junction id=":E0_17_0" type="internal" x="589.11" y="155.44" incLanes=":E0_3_0 RS4E0_1 RS4E0_2" intLanes=":E0_5_0 :E0_5_1 :E0_7_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_13_0 :E0_13_1 :E0_15_0 :E0_c0_0 :E0_c1_0"/>
    <junction id=":E0_18_0" type="internal" x="596.08" y="156.40" incLanes=":E0_4_0" intLanes=":E0_9_0 :E0_9_1 :E0_15_0 :E0_c0_0 :E0_c1_0"/>
    <junction id=":E0_19_0" type="internal" x="595.44" y="150.89" incLanes=":E0_7_0 D0E0_1 D0E0_2" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_9_0 :E0_9_1 :E0_11_0 :E0_12_0 :E0_13_0 :E0_13_1 :E0_c1_0 :E0_c2_0"/>
    <junction id=":E0_20_0" type="internal" x="596.40" y="143.92" incLanes=":E0_8_0" intLanes=":E0_3_0 :E0_13_0 :E0_13_1 :E0_c1_0 :E0_c2_0"/>
    <junction id=":E0_21_0" type="internal" x="590.89" y="144.56" incLanes=":E0_11_0 E1E0_1 E1E0_2" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_5_0 :E0_5_1 :E0_7_0 :E0_13_0 :E0_13_1 :E0_15_0 :E0_c2_0 :E0_c3_0"/>
    <junction id=":E0_22_0" type="internal" x="583.92" y="143.60" incLanes=":E0_12_0" intLanes=":E0_1_0 :E0_1_1 :E0_7_0 :E0_c2_0 :E0_c3_0"/>
    <junction id=":E0_23_0" type="internal" x="584.56" y="149.11" incLanes=":E0_15_0 F0E0_1 F0E0_2" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_9_0 :E0_9_1 :E0_11_0 :E0_c0_0 :E0_c3_0"/>
    <junction id=":E1_16_0" type="internal" x="583.60" y="266.08" incLanes=":E1_0_0" intLanes=":E1_5_0 :E1_5_1 :E1_11_0 :E1_c0_0 :E1_c3_0"/>
    <junction id=":E1_17_0" type="internal" x="589.11" y="265.44" incLanes=":E1_3_0 E0E1_1 E0E1_2" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0 :E1_c0_0 :E1_c1_0"/>
    <junction id=":E1_18_0" type="internal" x="596.08" y="266.40" incLanes=":E1_4_0" intLanes=":E1_9_0 :E1_9_1 :E1_15_0 :E1_c0_0 :E1_c1_0"/>
    <junction id=":E1_19_0" type="internal" x="595.44" y="260.89" incLanes=":E1_7_0 D1E1_1 D1E1_2" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_9_0 :E1_9_1 :E1_11_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_20_0" type="internal" x="596.40" y="253.92" incLanes=":E1_8_0" intLanes=":E1_3_0 :E1_13_0 :E1_13_1 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_21_0" type="internal" x="590.89" y="254.56" incLanes=":E1_11_0 E2E1_1 E2E1_2" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0 :E1_c2_0 :E1_c3_0"/>
    <junction id=":E1_22_0" type="internal" x="583.92" y="253.60" incLanes=":E1_12_0" intLanes=":E1_1_0 :E1_1_1 :E1_7_0 :E1_c2_0 :E1_c3_0"/>
    <junction id=":E1_23_0" type="internal" x="584.56" y="259.11" incLanes=":E1_15_0 F1E1_1 F1E1_2" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_9_0 :E1_9_1 :E1_11_0 :E1_c0_0 :E1_c3_0"/>
    <junction id=":E2_16_0" type="internal" x="583.60" y="376.08" incLanes=":E2_0_0" intLanes=":E2_5_0 :E2_5_1 :E2_11_0 :E2_c0_0 :E2_c3_0"/>
    <junction id=":E2_17_0" type="internal" x="589.11" y="375.44" incLanes=":E2_3_0 E1E2_1 E1E2_2" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_13_0 :E2_13_1 :E2_15_0 :E2_c0_0 :E2_c1_0"/>
    <junction id=":E2_18_0" type="internal" x="596.08" y="376.40" incLanes=":E2_4_0" intLanes=":E2_9_0 :E2_9_1 :E2_15_0 :E2_c0_0 :E2_c1_0"/>
    <junction id=":E2_19_0" type="internal" x="595.44" y="370.89" incLanes=":E2_7_0 D2E2_1 D2E2_2" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_9_0 :E2_9_1 :E2_11_0 :E2_12_0 :E2_13_0 :E2_13_1 :E2_c1_0 :E2_c2_0"/>
    <junction id=":E2_20_0" type="internal" x="596.40" y="363.92" incLanes=":E2_8_0" intLanes=":E2_3_0 :E2_13_0 :E2_13_1 :E2_c1_0 :E2_c2_0"/>
    <junction id=":E2_21_0" type="internal" x="590.89" y="364.56" incLanes=":E2_11_0 E3E2_1 E3E2_2" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_13_0 :E2_13_1 :E2_15_0 :E2_c2_0 :E2_c3_0"/>
    <junction id=":E2_22_0" type="internal" x="583.92" y="363.60" incLanes=":E2_12_0" intLanes=":E2_1_0 :E2_1_1 :E2_7_0 :E2_c2_0 :E2_c3_0"/>
    <junction id=":E2_23_0" type="internal" x="584.56" y="369.11" incLanes=":E2_15_0 F2E2_1 F2E2_2" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_9_0 :E2_9_1 :E2_11_0 :E2_c0_0 :E2_c3_0"/>
    <junction id=":E3_16_0" type="internal" x="583.60" y="486.08" incLanes=":E3_0_0" intLanes=":E3_5_0 :E3_5_1 :E3_11_0 :E3_c0_0 :E3_c3_0"/>
    <junction id=":E3_17_0" type="internal" x="589.11" y="485.44" incLanes=":E3_3_0 E2E3_1 E2E3_2" intLanes=":E3_5_0 :E3_5_1 :E3_7_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_13_0 :E3_13_1 :E3_15_0 :E3_c0_0 :E3_c1_0"/>
    <junction id=":E3_18_0" type="internal" x="596.08" y="486.40" incLanes=":E3_4_0" intLanes=":E3_9_0 :E3_9_1 :E3_15_0 :E3_c0_0 :E3_c1_0"/>
    <junction id=":E3_19_0" type="internal" x="595.44" y="480.89" incLanes=":E3_7_0 D3E3_1 D3E3_2" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_9_0 :E3_9_1 :E3_11_0 :E3_12_0 :E3_13_0 :E3_13_1 :E3_c1_0 :E3_c2_0"/>
    <junction id=":E3_20_0" type="internal" x="596.40" y="473.92" incLanes=":E3_8_0" intLanes=":E3_3_0 :E3_13_0 :E3_13_1 :E3_c1_0 :E3_c2_0"/>
    <junction id=":E3_21_0" type="internal" x="590.89" y="474.56" incLanes=":E3_11_0 E4E3_1 E4E3_2" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_5_0 :E3_5_1 :E3_7_0 :E3_13_0 :E3_13_1 :E3_15_0 :E3_c2_0 :E3_c3_0"/>
    <junction id=":E3_22_0" type="internal" x="583.92" y="473.60" incLanes=":E3_12_0" intLanes=":E3_1_0 :E3_1_1 :E3_7_0 :E3_c2_0 :E3_c3_0"/>
    <junction id=":E3_23_0" type="internal" x="584.56" y="479.11" incLanes=":E3_15_0 F3E3_1 F3E3_2" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_9_0 :E3_9_1 :E3_11_0 :E3_c0_0 :E3_c3_0"/>
    <junction id=":E4_16_0" type="internal" x="583.60" y="596.08" incLanes=":E4_0_0" intLanes=":E4_5_0 :E4_5_1 :E4_11_0 :E4_c0_0 :E4_c3_0"/>
    <junction id=":E4_17_0" type="internal" x="589.11" y="595.44" incLanes=":E4_3_0 E3E4_1 E3E4_2" intLanes=":E4_5_0 :E4_5_1 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_13_0 :E4_13_1 :E4_15_0 :E4_c0_0 :E4_c1_0"/>
    <junction id=":E4_18_0" type="internal" x="596.08" y="596.40" incLanes=":E4_4_0" intLanes=":E4_9_0 :E4_9_1 :E4_15_0 :E4_c0_0 :E4_c1_0"/>
    <junction id=":E4_19_0" type="internal" x="595.44" y="590.89" incLanes=":E4_7_0 D4E4_1 D4E4_2" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_9_0 :E4_9_1 :E4_11_0 :E4_12_0 :E4_13_0 :E4_13_1 :E4_c1_0 :E4_c2_0"/>
    <junction id=":E4_20_0" type="internal" x="596.40" y="583.92" incLanes=":E4_8_0" intLanes=":E4_3_0 :E4_13_0 :E4_13_1 :E4_c1_0 :E4_c2_0"/>
    <junction id=":E4_21_0" type="internal" x="590.89" y="584.56" incLanes=":E4_11_0 E5E4_1 E5E4_2" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_5_0 :E4_5_1 :E4_7_0 :E4_13_0 :E4_13_1 :E4_15_0 :E4_c2_0 :E4_c3_0"/>
    <junction id=":E4_22_0" type="internal" x="583.92" y="583.60" incLanes=":E4_12_0" intLanes=":E4_1_0 :E4_1_1 :E4_7_0 :E4_c2_0 :E4_c3_0"/>
    <junction id=":E4_23_0" type="internal" x="584.56" y="589.11" incLanes=":E4_15_0 F4E4_1 F4E4_2" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_9_0 :E4_9_1 :E4_11_0 :E4_c0_0 :E4_c3_0"/>
    <junction id=":E5_16_0" type="internal" x="583.60" y="706.08" incLanes=":E5_0_0" intLanes=":E5_5_0 :E5_5_1 :E5_11_0 :E5_c0_0 :E5_c3_0"/>
    <junction id=":E5_17_0" type="internal" x="589.11" y="705.44" incLanes=":E5_3_0 E4E5_1 E4E5_2" intLanes=":E5_5_0 :E5_5_1 :E5_7_0 :E5_8_0 :E5_9_0 :E5_9_1 :E5_13_0 :E5_13_1 :E5_15_0 :E5_c0_0 :E5_c1_0"/>
    <junction id=":E5_18_0" type="internal" x="596.08" y="706.40" incLanes=":E5_4_0" intLanes=":E5_9_0 :E5_9_1 :E5_15_0 :E5_c0_0 :E5_c1_0"/>
    <junction id=":E5_19_0" type="internal" x="595.44" y="700.89" incLanes=":E5_7_0 D5E5_1 D5E5_2" intLanes=":E5_1_0 :E5_1_1 :E5_3_0 :E5_9_0 :E5_9_1 :E5_11_0 :E5_12_0 :E5_13_0 :E5_13_1 :E5_c1_0 :E5_c2_0"/>
    <junction id=":E5_20_0" type="internal" x="596.40" y="693.92" incLanes=":E5_8_0" intLanes=":E5_3_0 :E5_13_0 :E5_13_1 :E5_c1_0 :E5_c2_0"/>
    <junction id=":E5_21_0" type="internal" x="590.89" y="694.56" incLanes=":E5_11_0 RN4E5_1 RN4E5_2" intLanes=":E5_0_0 :E5_1_0 :E5_1_1 :E5_5_0 :E5_5_1 :E5_7_0 :E5_13_0 :E5_13_1 :E5_15_0 :E5_c2_0 :E5_c3_0"/>
    <junction id=":E5_22_0" type="internal" x="583.92" y="693.60" incLanes=":E5_12_0" intLanes=":E5_1_0 :E5_1_1 :E5_7_0 :E5_c2_0 :E5_c3_0"/>
    <junction id=":E5_23_0" type="internal" x="584.56" y="699.11" incLanes=":E5_15_0 F5E5_1 F5E5_2" intLanes=":E5_1_0 :E5_1_1 :E5_3_0 :E5_4_0 :E5_5_0 :E5_5_1 :E5_9_0 :E5_9_1 :E5_11_0 :E5_c0_0 :E5_c3_0"/>
    <junction id=":F1_16_0" type="internal" x="693.60" y="266.08" incLanes=":F1_0_0" intLanes=":F1_5_0 :F1_5_1 :F1_11_0 :F1_c0_0 :F1_c3_0"/>
    <junction id=":F1_17_0" type="internal" x="699.11" y="265.44" incLanes=":F1_3_0 F0F1_1 F0F1_2" intLanes=":F1_5_0 :F1_5_1 :F1_7_0 :F1_8_0 :F1_9_0 :F1_9_1 :F1_13_0 :F1_13_1 :F1_15_0 :F1_c0_0 :F1_c1_0"/>
    <junction id=":F1_18_0" type="internal" x="706.08" y="266.40" incLanes=":F1_4_0" intLanes=":F1_9_0 :F1_9_1 :F1_15_0 :F1_c0_0 :F1_c1_0"/>
    <junction id=":F1_19_0" type="internal" x="705.44" y="260.89" incLanes=":F1_7_0 E1F1_1 E1F1_2" intLanes=":F1_1_0 :F1_1_1 :F1_3_0 :F1_9_0 :F1_9_1 :F1_11_0 :F1_12_0 :F1_13_0 :F1_13_1 :F1_c1_0 :F1_c2_0"/>
    <junction id=":F1_20_0" type="internal" x="706.40" y="253.92" incLanes=":F1_8_0" intLanes=":F1_3_0 :F1_13_0 :F1_13_1 :F1_c1_0 :F1_c2_0"/>
    <junction id=":F1_21_0" type="internal" x="700.89" y="254.56" incLanes=":F1_11_0 F2F1_1 F2F1_2" intLanes=":F1_0_0 :F1_1_0 :F1_1_1 :F1_5_0 :F1_5_1 :F1_7_0 :F1_13_0 :F1_13_1 :F1_15_0 :F1_c2_0 :F1_c3_0"/>
    <junction id=":F1_22_0" type="internal" x="693.92" y="253.60" incLanes=":F1_12_0" intLanes=":F1_1_0 :F1_1_1 :F1_7_0 :F1_c2_0 :F1_c3_0"/>
    <junction id=":F1_23_0" type="internal" x="694.56" y="259.11" incLanes=":F1_15_0 RE1F1_1 RE1F1_2" intLanes=":F1_1_0 :F1_1_1 :F1_3_0 :F1_4_0 :F1_5_0 :F1_5_1 :F1_9_0 :F1_9_1 :F1_11_0 :F1_c0_0 :F1_c3_0"/>
    <junction id=":F2_9_0" type="internal" x="693.60" y="376.08" incLanes=":F2_0_0" intLanes=":F2_c0_0 :F2_c2_0"/>
    <junction id=":F2_10_0" type="internal" x="700.89" y="364.56" incLanes=":F2_5_0 F3F2_1 F3F2_2" intLanes=":F2_1_0 :F2_1_1 :F2_8_0 :F2_c1_0 :F2_c2_0"/>
    <junction id=":F2_11_0" type="internal" x="693.92" y="363.60" incLanes=":F2_6_0" intLanes=":F2_1_0 :F2_1_1 :F2_c1_0 :F2_c2_0"/>
    <junction id=":F2_11_1" type="internal" x="697.76" y="363.60" incLanes=":F2_6_1" intLanes=":F2_1_0 :F2_1_1 :F2_c1_0 :F2_c2_0"/>
    <junction id=":F2_12_0" type="internal" x="701.03" y="376.40" incLanes=":F2_8_0" intLanes=":F2_1_0 :F2_1_1 :F2_3_0 :F2_3_1 :F2_5_0 :F2_c0_0 :F2_c2_0"/>
    <junction id=":F3_9_0" type="internal" x="693.60" y="486.08" incLanes=":F3_0_0" intLanes=":F3_c0_0 :F3_c2_0"/>
    <junction id=":F3_10_0" type="internal" x="700.89" y="474.56" incLanes=":F3_5_0 F4F3_1 F4F3_2" intLanes=":F3_1_0 :F3_1_1 :F3_8_0 :F3_c1_0 :F3_c2_0"/>
    <junction id=":F3_11_0" type="internal" x="693.92" y="473.60" incLanes=":F3_6_0" intLanes=":F3_1_0 :F3_1_1 :F3_c1_0 :F3_c2_0"/>
    <junction id=":F3_11_1" type="internal" x="697.76" y="473.60" incLanes=":F3_6_1" intLanes=":F3_1_0 :F3_1_1 :F3_c1_0 :F3_c2_0"/>
    <junction id=":F3_12_0" type="internal" x="701.03" y="486.40" incLanes=":F3_8_0" intLanes=":F3_1_0 :F3_1_1 :F3_3_0 :F3_3_1 :F3_5_0 :F3_c0_0 :F3_c2_0"/>
    <junction id=":F4_16_0" type="internal" x="693.60" y="596.08" incLanes=":F4_0_0" intLanes=":F4_5_0 :F4_5_1 :F4_11_0 :F4_c0_0 :F4_c3_0"/>
    <junction id=":F4_17_0" type="internal" x="699.11" y="595.44" incLanes=":F4_3_0 F3F4_1 F3F4_2" intLanes=":F4_5_0 :F4_5_1 :F4_7_0 :F4_8_0 :F4_9_0 :F4_9_1 :F4_13_0 :F4_13_1 :F4_15_0 :F4_c0_0 :F4_c1_0"/>
    <junction id=":F4_18_0" type="internal" x="706.08" y="596.40" incLanes=":F4_4_0" intLanes=":F4_9_0 :F4_9_1 :F4_15_0 :F4_c0_0 :F4_c1_0"/>
    <junction id=":F4_19_0" type="internal" x="705.44" y="590.89" incLanes=":F4_7_0 E4F4_1 E4F4_2" intLanes=":F4_1_0 :F4_1_1 :F4_3_0 :F4_9_0 :F4_9_1 :F4_11_0 :F4_12_0 :F4_13_0 :F4_13_1 :F4_c1_0 :F4_c2_0"/>
    <junction id=":F4_20_0" type="internal" x="706.40" y="583.92" incLanes=":F4_8_0" intLanes=":F4_3_0 :F4_13_0 :F4_13_1 :F4_c1_0 :F4_c2_0"/>
    <junction id=":F4_21_0" type="internal" x="700.89" y="584.56" incLanes=":F4_11_0 F5F4_1 F5F4_2" intLanes=":F4_0_0 :F4_1_0 :F4_1_1 :F4_5_0 :F4_5_1 :F4_7_0 :F4_13_0 :F4_13_1 :F4_15_0 :F4_c2_0 :F4_c3_0"/>
    <junction id=":F4_22_0" type="internal" x="693.92" y="583.60" incLanes=":F4_12_0" intLanes=":F4_1_0 :F4_1_1 :F4_7_0 :F4_c2_0 :F4_c3_0"/>
    <junction id=":F4_23_0" type="internal" x="694.56" y="589.11" incLanes=":F4_15_0 RE4F4_1 RE4F4_2" intLanes=":F4_1_0 :F4_1_1 :F4_3_0 :F4_4_0 :F4_5_0 :F4_5_1 :F4_9_0 :F4_9_1 :F4_11_0 :F4_c0_0 :F4_c3_0"/>
    <junction id=":F5_4_0" type="internal" x="691.80" y="695.10" incLanes=":F5_2_0" intLanes=":F5_c0_0"/>
    <junction id=":F5_4_1" type="internal" x="697.46" y="695.10" incLanes=":F5_2_1" intLanes=":F5_c0_0"/>
    <junction id=":RE1_12_0" type="internal" x="839.50" y="266.02" incLanes=":RE1_0_0" intLanes=":RE1_c0_0 :RE1_c2_0"/>
    <junction id=":RE1_13_0" type="internal" x="850.88" y="254.08" incLanes=":RE1_7_0 RE4RE1_1 RE4RE1_2 RE4RE1_3" intLanes=":RE1_1_0 :RE1_1_1 :RE1_1_2 :RE1_10_0 :RE1_10_1 :RE1_c1_0 :RE1_c2_0"/>
    <junction id=":RE1_14_0" type="internal" x="839.94" y="253.60" incLanes=":RE1_8_0" intLanes=":RE1_1_0 :RE1_1_1 :RE1_1_2 :RE1_c1_0 :RE1_c2_0"/>
    <junction id=":RE1_14_1" type="internal" x="844.08" y="253.60" incLanes=":RE1_8_1" intLanes=":RE1_1_0 :RE1_1_1 :RE1_1_2 :RE1_c1_0 :RE1_c2_0"/>
    <junction id=":RE1_15_0" type="internal" x="854.31" y="266.40" incLanes=":RE1_10_0" intLanes=":RE1_1_0 :RE1_1_1 :RE1_1_2 :RE1_4_0 :RE1_4_1 :RE1_4_2 :RE1_7_0 :RE1_c0_0 :RE1_c2_0"/>
    <junction id=":RE1_15_1" type="internal" x="850.98" y="266.40" incLanes=":RE1_10_1" intLanes=":RE1_1_0 :RE1_1_1 :RE1_1_2 :RE1_4_0 :RE1_4_1 :RE1_4_2 :RE1_7_0 :RE1_c0_0 :RE1_c2_0"/>
    <junction id=":RE4_12_0" type="internal" x="839.50" y="596.02" incLanes=":RE4_0_0" intLanes=":RE4_c0_0 :RE4_c2_0"/>
    <junction id=":RE4_13_0" type="internal" x="850.88" y="584.08" incLanes=":RE4_7_0 RN4RE4_1 RN4RE4_2 RN4RE4_3" intLanes=":RE4_1_0 :RE4_1_1 :RE4_1_2 :RE4_10_0 :RE4_10_1 :RE4_c1_0 :RE4_c2_0"/>
    <junction id=":RE4_14_0" type="internal" x="839.94" y="583.60" incLanes=":RE4_8_0" intLanes=":RE4_1_0 :RE4_1_1 :RE4_1_2 :RE4_c1_0 :RE4_c2_0"/>
    <junction id=":RE4_14_1" type="internal" x="844.08" y="583.60" incLanes=":RE4_8_1" intLanes=":RE4_1_0 :RE4_1_1 :RE4_1_2 :RE4_c1_0 :RE4_c2_0"/>
    <junction id=":RE4_15_0" type="internal" x="854.31" y="596.40" incLanes=":RE4_10_0" intLanes=":RE4_1_0 :RE4_1_1 :RE4_1_2 :RE4_4_0 :RE4_4_1 :RE4_4_2 :RE4_7_0 :RE4_c0_0 :RE4_c2_0"/>
    <junction id=":RE4_15_1" type="internal" x="850.98" y="596.40" incLanes=":RE4_10_1" intLanes=":RE4_1_0 :RE4_1_1 :RE4_1_2 :RE4_4_0 :RE4_4_1 :RE4_4_2 :RE4_7_0 :RE4_c0_0 :RE4_c2_0"/>
    <junction id=":RN1_12_0" type="internal" x="265.92" y="850.88" incLanes=":RN1_3_0 RW4RN1_1 RW4RN1_2 RW4RN1_3" intLanes=":RN1_6_0 :RN1_6_1 :RN1_9_0 :RN1_9_1 :RN1_9_2 :RN1_c0_0 :RN1_c1_0"/>
    <junction id=":RN1_13_0" type="internal" x="266.40" y="839.94" incLanes=":RN1_4_0" intLanes=":RN1_9_0 :RN1_9_1 :RN1_9_2 :RN1_c0_0 :RN1_c1_0"/>
    <junction id=":RN1_13_1" type="internal" x="266.40" y="844.08" incLanes=":RN1_4_1" intLanes=":RN1_9_0 :RN1_9_1 :RN1_9_2 :RN1_c0_0 :RN1_c1_0"/>
    <junction id=":RN1_14_0" type="internal" x="253.60" y="854.31" incLanes=":RN1_6_0" intLanes=":RN1_0_0 :RN1_0_1 :RN1_0_2 :RN1_3_0 :RN1_9_0 :RN1_9_1 :RN1_9_2 :RN1_c1_0 :RN1_c2_0"/>
    <junction id=":RN1_14_1" type="internal" x="253.60" y="850.98" incLanes=":RN1_6_1" intLanes=":RN1_0_0 :RN1_0_1 :RN1_0_2 :RN1_3_0 :RN1_9_0 :RN1_9_1 :RN1_9_2 :RN1_c1_0 :RN1_c2_0"/>
    <junction id=":RN1_15_0" type="internal" x="253.98" y="839.50" incLanes=":RN1_8_0" intLanes=":RN1_c1_0 :RN1_c2_0"/>
    <junction id=":RN4_12_0" type="internal" x="595.92" y="850.88" incLanes=":RN4_3_0 RN1RN4_1 RN1RN4_2 RN1RN4_3" intLanes=":RN4_6_0 :RN4_6_1 :RN4_9_0 :RN4_9_1 :RN4_9_2 :RN4_c0_0 :RN4_c1_0"/>
    <junction id=":RN4_13_0" type="internal" x="596.40" y="839.94" incLanes=":RN4_4_0" intLanes=":RN4_9_0 :RN4_9_1 :RN4_9_2 :RN4_c0_0 :RN4_c1_0"/>
    <junction id=":RN4_13_1" type="internal" x="596.40" y="844.08" incLanes=":RN4_4_1" intLanes=":RN4_9_0 :RN4_9_1 :RN4_9_2 :RN4_c0_0 :RN4_c1_0"/>
    <junction id=":RN4_14_0" type="internal" x="583.60" y="854.31" incLanes=":RN4_6_0" intLanes=":RN4_0_0 :RN4_0_1 :RN4_0_2 :RN4_3_0 :RN4_9_0 :RN4_9_1 :RN4_9_2 :RN4_c1_0 :RN4_c2_0"/>
    <junction id=":RN4_14_1" type="internal" x="583.60" y="850.98" incLanes=":RN4_6_1" intLanes=":RN4_0_0 :RN4_0_1 :RN4_0_2 :RN4_3_0 :RN4_9_0 :RN4_9_1 :RN4_9_2 :RN4_c1_0 :RN4_c2_0"/>
    <junction id=":RN4_15_0" type="internal" x="583.98" y="839.50" incLanes=":RN4_8_0" intLanes=":RN4_c1_0 :RN4_c2_0"/>
    <junction id=":RS1_12_0" type="internal" x="253.60" y="10.06" incLanes=":RS1_0_0" intLanes=":RS1_5_0 :RS1_5_1 :RS1_5_2 :RS1_c0_0 :RS1_c2_0"/>
    <junction id=":RS1_12_1" type="internal" x="253.60" y="5.92" incLanes=":RS1_0_1" intLanes=":RS1_5_0 :RS1_5_1 :RS1_5_2 :RS1_c0_0 :RS1_c2_0"/>
    <junction id=":RS1_13_0" type="internal" x="266.40" y="-4.31" incLanes=":RS1_2_0" intLanes=":RS1_5_0 :RS1_5_1 :RS1_5_2 :RS1_8_0 :RS1_8_1 :RS1_8_2 :RS1_11_0 :RS1_c0_0 :RS1_c1_0"/>
    <junction id=":RS1_13_1" type="internal" x="266.40" y="-0.98" incLanes=":RS1_2_1" intLanes=":RS1_5_0 :RS1_5_1 :RS1_5_2 :RS1_8_0 :RS1_8_1 :RS1_8_2 :RS1_11_0 :RS1_c0_0 :RS1_c1_0"/>
    <junction id=":RS1_14_0" type="internal" x="266.02" y="10.50" incLanes=":RS1_4_0" intLanes=":RS1_c0_0 :RS1_c1_0"/>
    <junction id=":RS1_15_0" type="internal" x="254.08" y="-0.88" incLanes=":RS1_11_0 RS4RS1_1 RS4RS1_2 RS4RS1_3" intLanes=":RS1_2_0 :RS1_2_1 :RS1_5_0 :RS1_5_1 :RS1_5_2 :RS1_c0_0 :RS1_c2_0"/>
    <junction id=":RS4_12_0" type="internal" x="583.60" y="10.06" incLanes=":RS4_0_0" intLanes=":RS4_5_0 :RS4_5_1 :RS4_5_2 :RS4_c0_0 :RS4_c2_0"/>
    <junction id=":RS4_12_1" type="internal" x="583.60" y="5.92" incLanes=":RS4_0_1" intLanes=":RS4_5_0 :RS4_5_1 :RS4_5_2 :RS4_c0_0 :RS4_c2_0"/>
    <junction id=":RS4_13_0" type="internal" x="596.40" y="-4.31" incLanes=":RS4_2_0" intLanes=":RS4_5_0 :RS4_5_1 :RS4_5_2 :RS4_8_0 :RS4_8_1 :RS4_8_2 :RS4_11_0 :RS4_c0_0 :RS4_c1_0"/>
    <junction id=":RS4_13_1" type="internal" x="596.40" y="-0.98" incLanes=":RS4_2_1" intLanes=":RS4_5_0 :RS4_5_1 :RS4_5_2 :RS4_8_0 :RS4_8_1 :RS4_8_2 :RS4_11_0 :RS4_c0_0 :RS4_c1_0"/>
    <junction id=":RS4_14_0" type="internal" x="596.02" y="10.50" incLanes=":RS4_4_0" intLanes=":RS4_c0_0 :RS4_c1_0"/>
    <junction id=":RS4_15_0" type="internal" x="584.08" y="-0.88" incLanes=":RS4_11_0 RE1RS4_1 RE1RS4_2 RE1RS4_3" intLanes=":RS4_2_0 :RS4_2_1 :RS4_5_0 :RS4_5_1 :RS4_5_2 :RS4_c0_0 :RS4_c2_0"/>
    <junction id=":RW1_12_0" type="internal" x="-0.88" y="265.92" incLanes=":RW1_3_0 RS1RW1_1 RS1RW1_2 RS1RW1_3" intLanes=":RW1_6_0 :RW1_6_1 :RW1_9_0 :RW1_9_1 :RW1_9_2 :RW1_c0_0 :RW1_c1_0"/>
    <junction id=":RW1_13_0" type="internal" x="10.06" y="266.40" incLanes=":RW1_4_0" intLanes=":RW1_9_0 :RW1_9_1 :RW1_9_2 :RW1_c0_0 :RW1_c1_0"/>
    <junction id=":RW1_13_1" type="internal" x="5.92" y="266.40" incLanes=":RW1_4_1" intLanes=":RW1_9_0 :RW1_9_1 :RW1_9_2 :RW1_c0_0 :RW1_c1_0"/>
    <junction id=":RW1_14_0" type="internal" x="-4.31" y="253.60" incLanes=":RW1_6_0" intLanes=":RW1_0_0 :RW1_0_1 :RW1_0_2 :RW1_3_0 :RW1_9_0 :RW1_9_1 :RW1_9_2 :RW1_c1_0 :RW1_c2_0"/>
    <junction id=":RW1_14_1" type="internal" x="-0.98" y="253.60" incLanes=":RW1_6_1" intLanes=":RW1_0_0 :RW1_0_1 :RW1_0_2 :RW1_3_0 :RW1_9_0 :RW1_9_1 :RW1_9_2 :RW1_c1_0 :RW1_c2_0"/>
    <junction id=":RW1_15_0" type="internal" x="10.50" y="253.98" incLanes=":RW1_8_0" intLanes=":RW1_c1_0 :RW1_c2_0"/>
    <junction id=":RW4_12_0" type="internal" x="-0.88" y="595.92" incLanes=":RW4_3_0 RW1RW4_1 RW1RW4_2 RW1RW4_3" intLanes=":RW4_6_0 :RW4_6_1 :RW4_9_0 :RW4_9_1 :RW4_9_2 :RW4_c0_0 :RW4_c1_0"/>
    <junction id=":RW4_13_0" type="internal" x="10.06" y="596.40" incLanes=":RW4_4_0" intLanes=":RW4_9_0 :RW4_9_1 :RW4_9_2 :RW4_c0_0 :RW4_c1_0"/>
    <junction id=":RW4_13_1" type="internal" x="5.92" y="596.40" incLanes=":RW4_4_1" intLanes=":RW4_9_0 :RW4_9_1 :RW4_9_2 :RW4_c0_0 :RW4_c1_0"/>
    <junction id=":RW4_14_0" type="internal" x="-4.31" y="583.60" incLanes=":RW4_6_0" intLanes=":RW4_0_0 :RW4_0_1 :RW4_0_2 :RW4_3_0 :RW4_9_0 :RW4_9_1 :RW4_9_2 :RW4_c1_0 :RW4_c2_0"/>
    <junction id=":RW4_14_1" type="internal" x="-0.98" y="583.60" incLanes=":RW4_6_1" intLanes=":RW4_0_0 :RW4_0_1 :RW4_0_2 :RW4_3_0 :RW4_9_0 :RW4_9_1 :RW4_9_2 :RW4_c1_0 :RW4_c2_0"/>
    <junction id=":RW4_15_0" type="internal" x="10.50" y="583.98" incLanes=":RW4_8_0" intLanes=":RW4_c1_0 :RW4_c2_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="2" toLane="2" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="A0A1" to="A1RW1" fromLane="2" toLane="2" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A0B0" to="B0RS1" fromLane="1" toLane="1" via=":B0_12_0" tl="B0" linkIndex="12" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_13_0" tl="B0" linkIndex="13" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="2" toLane="2" via=":B0_13_1" tl="B0" linkIndex="14" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_15_0" tl="B0" linkIndex="15" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="2" toLane="2" via=":A2_7_1" tl="A2" linkIndex="8" dir="s" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A1RW1" to="RW1RW4" fromLane="1" toLane="1" via=":RW1_4_0" tl="RW1" linkIndex="4" dir="r" state="o"/>
    <connection from="A1RW1" to="RW1RW4" fromLane="2" toLane="2" via=":RW1_4_1" tl="RW1" linkIndex="5" dir="r" state="o"/>
    <connection from="A1RW1" to="RW1RS1" fromLane="2" toLane="2" via=":RW1_6_0" tl="RW1" linkIndex="6" dir="l" state="o"/>
    <connection from="A1RW1" to="RW1RS1" fromLane="2" toLane="3" via=":RW1_6_1" tl="RW1" linkIndex="7" dir="l" state="o"/>
    <connection from="A2A1" to="A1RW1" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="2" toLane="2" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_6_0" tl="A3" linkIndex="6" dir="r" state="o"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_7_0" tl="A3" linkIndex="7" dir="s" state="o"/>
    <connection from="A2A3" to="A3A4" fromLane="2" toLane="2" via=":A3_7_1" tl="A3" linkIndex="8" dir="s" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="2" toLane="2" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="2" toLane="2" via=":A2_0_1" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="A3A2" to="A2B2" fromLane="2" toLane="2" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="1" toLane="1" via=":A4_8_0" tl="A4" linkIndex="8" dir="r" state="o"/>
    <connection from="A3A4" to="A4A5" fromLane="1" toLane="1" via=":A4_9_0" tl="A4" linkIndex="9" dir="s" state="o"/>
    <connection from="A3A4" to="A4A5" fromLane="2" toLane="2" via=":A4_9_1" tl="A4" linkIndex="10" dir="s" state="o"/>
    <connection from="A3A4" to="A4RW4" fromLane="2" toLane="2" via=":A4_11_0" tl="A4" linkIndex="11" dir="l" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="2" toLane="2" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="2" toLane="2" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_0" tl="A3" linkIndex="0" dir="s" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="2" toLane="2" via=":A3_0_1" tl="A3" linkIndex="1" dir="s" state="o"/>
    <connection from="A4A3" to="A3B3" fromLane="2" toLane="2" via=":A3_2_0" tl="A3" linkIndex="2" dir="l" state="o"/>
    <connection from="A4A5" to="A5B5" fromLane="1" toLane="1" via=":A5_2_0" dir="r" state="m"/>
    <connection from="A4A5" to="A5B5" fromLane="2" toLane="2" via=":A5_2_1" dir="r" state="m"/>
    <connection from="A4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_12_0" tl="B4" linkIndex="12" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_13_0" tl="B4" linkIndex="13" dir="s" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="2" toLane="2" via=":B4_13_1" tl="B4" linkIndex="14" dir="s" state="o"/>
    <connection from="A4B4" to="B4B5" fromLane="2" toLane="2" via=":B4_15_0" tl="B4" linkIndex="15" dir="l" state="o"/>
    <connection from="A4RW4" to="RW4RN1" fromLane="1" toLane="1" via=":RW4_4_0" tl="RW4" linkIndex="4" dir="r" state="o"/>
    <connection from="A4RW4" to="RW4RN1" fromLane="2" toLane="2" via=":RW4_4_1" tl="RW4" linkIndex="5" dir="r" state="o"/>
    <connection from="A4RW4" to="RW4RW1" fromLane="2" toLane="2" via=":RW4_6_0" tl="RW4" linkIndex="6" dir="l" state="o"/>
    <connection from="A4RW4" to="RW4RW1" fromLane="2" toLane="3" via=":RW4_6_1" tl="RW4" linkIndex="7" dir="l" state="o"/>
    <connection from="A5A4" to="A4RW4" fromLane="1" toLane="1" via=":A4_0_0" tl="A4" linkIndex="0" dir="r" state="o"/>
    <connection from="A5A4" to="A4A3" fromLane="1" toLane="1" via=":A4_1_0" tl="A4" linkIndex="1" dir="s" state="o"/>
    <connection from="A5A4" to="A4A3" fromLane="2" toLane="2" via=":A4_1_1" tl="A4" linkIndex="2" dir="s" state="o"/>
    <connection from="A5A4" to="A4B4" fromLane="2" toLane="2" via=":A4_3_0" tl="A4" linkIndex="3" dir="l" state="o"/>
    <connection from="A5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_12_0" tl="B5" linkIndex="12" dir="r" state="o"/>
    <connection from="A5B5" to="B5C5" fromLane="1" toLane="1" via=":B5_13_0" tl="B5" linkIndex="13" dir="s" state="o"/>
    <connection from="A5B5" to="B5C5" fromLane="2" toLane="2" via=":B5_13_1" tl="B5" linkIndex="14" dir="s" state="o"/>
    <connection from="A5B5" to="B5RN1" fromLane="2" toLane="2" via=":B5_15_0" tl="B5" linkIndex="15" dir="l" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_2_1" dir="r" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="2" toLane="2" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_6_0" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="2" toLane="2" via=":C0_6_1" tl="C0" linkIndex="7" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="B0RS1" to="RS1RW1" fromLane="1" toLane="1" via=":RS1_0_0" tl="RS1" linkIndex="0" dir="r" state="o"/>
    <connection from="B0RS1" to="RS1RW1" fromLane="2" toLane="2" via=":RS1_0_1" tl="RS1" linkIndex="1" dir="r" state="o"/>
    <connection from="B0RS1" to="RS1RS4" fromLane="2" toLane="2" via=":RS1_2_0" tl="RS1" linkIndex="2" dir="l" state="o"/>
    <connection from="B0RS1" to="RS1RS4" fromLane="2" toLane="3" via=":RS1_2_1" tl="RS1" linkIndex="3" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1RW1" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1RW1" fromLane="2" toLane="2" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="2" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0RS1" fromLane="1" toLane="1" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="o"/>
    <connection from="B1B0" to="B0RS1" fromLane="2" toLane="2" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="2" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="2" toLane="2" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="2" toLane="2" via=":A2_3_1" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="2" toLane="2" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="s" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="2" toLane="2" via=":B3_9_1" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="2" toLane="2" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="2" toLane="2" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="2" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="2" toLane="2" via=":A3_3_1" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="2" via=":A3_5_0" tl="A3" linkIndex="5" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="2" toLane="2" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="2" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_8_0" tl="B4" linkIndex="8" dir="r" state="o"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_9_0" tl="B4" linkIndex="9" dir="s" state="o"/>
    <connection from="B3B4" to="B4B5" fromLane="2" toLane="2" via=":B4_9_1" tl="B4" linkIndex="10" dir="s" state="o"/>
    <connection from="B3B4" to="B4A4" fromLane="2" toLane="2" via=":B4_11_0" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="2" toLane="2" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="2" toLane="2" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="B4A4" to="A4A5" fromLane="1" toLane="1" via=":A4_4_0" tl="A4" linkIndex="4" dir="r" state="o"/>
    <connection from="B4A4" to="A4RW4" fromLane="1" toLane="1" via=":A4_5_0" tl="A4" linkIndex="5" dir="s" state="o"/>
    <connection from="B4A4" to="A4RW4" fromLane="2" toLane="2" via=":A4_5_1" tl="A4" linkIndex="6" dir="s" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="2" toLane="2" via=":A4_7_0" tl="A4" linkIndex="7" dir="l" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="2" toLane="2" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="2" toLane="2" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="1" toLane="1" via=":B5_8_0" tl="B5" linkIndex="8" dir="r" state="o"/>
    <connection from="B4B5" to="B5RN1" fromLane="1" toLane="1" via=":B5_9_0" tl="B5" linkIndex="9" dir="s" state="o"/>
    <connection from="B4B5" to="B5RN1" fromLane="2" toLane="2" via=":B5_9_1" tl="B5" linkIndex="10" dir="s" state="o"/>
    <connection from="B4B5" to="B5A5" fromLane="2" toLane="2" via=":B5_11_0" tl="B5" linkIndex="11" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_12_0" tl="C4" linkIndex="12" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_13_0" tl="C4" linkIndex="13" dir="s" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="2" toLane="2" via=":C4_13_1" tl="C4" linkIndex="14" dir="s" state="o"/>
    <connection from="B4C4" to="C4C5" fromLane="2" toLane="2" via=":C4_15_0" tl="C4" linkIndex="15" dir="l" state="o"/>
    <connection from="B5A5" to="A5A4" fromLane="1" toLane="1" via=":A5_0_0" dir="l" state="M"/>
    <connection from="B5A5" to="A5A4" fromLane="2" toLane="2" via=":A5_0_1" dir="l" state="M"/>
    <connection from="B5B4" to="B4A4" fromLane="1" toLane="1" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="2" toLane="2" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="o"/>
    <connection from="B5B4" to="B4C4" fromLane="2" toLane="2" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_6_0" tl="C5" linkIndex="6" dir="r" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_7_0" tl="C5" linkIndex="7" dir="s" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="2" toLane="2" via=":C5_7_1" tl="C5" linkIndex="8" dir="s" state="o"/>
    <connection from="B5RN1" to="RN1RN4" fromLane="1" toLane="1" via=":RN1_4_0" tl="RN1" linkIndex="4" dir="r" state="o"/>
    <connection from="B5RN1" to="RN1RN4" fromLane="2" toLane="2" via=":RN1_4_1" tl="RN1" linkIndex="5" dir="r" state="o"/>
    <connection from="B5RN1" to="RN1RW4" fromLane="2" toLane="2" via=":RN1_6_0" tl="RN1" linkIndex="6" dir="l" state="o"/>
    <connection from="B5RN1" to="RN1RW4" fromLane="2" toLane="3" via=":RN1_6_1" tl="RN1" linkIndex="7" dir="l" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_5_1" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0" to="B0RS1" fromLane="2" toLane="2" via=":B0_7_0" tl="B0" linkIndex="7" dir="l" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_6_0" tl="D0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="2" toLane="2" via=":D0_6_1" tl="D0" linkIndex="7" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="2" toLane="2" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="2" toLane="2" via=":C0_0_1" tl="C0" linkIndex="1" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="2" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="2" toLane="2" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="2" toLane="2" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="2" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="2" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="2" toLane="2" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_12_0" tl="D2" linkIndex="12" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_13_0" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="2" toLane="2" via=":D2_13_1" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="2" toLane="2" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="2" toLane="2" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="2" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="2" toLane="2" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="r" state="o"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="s" state="o"/>
    <connection from="C3C4" to="C4C5" fromLane="2" toLane="2" via=":C4_9_1" tl="C4" linkIndex="10" dir="s" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="2" toLane="2" via=":C4_11_0" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_12_0" tl="D3" linkIndex="12" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_13_0" tl="D3" linkIndex="13" dir="s" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="2" toLane="2" via=":D3_13_1" tl="D3" linkIndex="14" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="2" toLane="2" via=":D3_15_0" tl="D3" linkIndex="15" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="r" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_5_0" tl="B4" linkIndex="5" dir="s" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="2" toLane="2" via=":B4_5_1" tl="B4" linkIndex="6" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="2" toLane="2" via=":B4_7_0" tl="B4" linkIndex="7" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="2" toLane="2" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="2" toLane="2" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="1" toLane="1" via=":C5_3_0" tl="C5" linkIndex="3" dir="r" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="2" toLane="2" via=":C5_3_1" tl="C5" linkIndex="4" dir="r" state="o"/>
    <connection from="C4C5" to="C5B5" fromLane="2" toLane="2" via=":C5_5_0" tl="C5" linkIndex="5" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_12_0" tl="D4" linkIndex="12" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_13_0" tl="D4" linkIndex="13" dir="s" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="2" toLane="2" via=":D4_13_1" tl="D4" linkIndex="14" dir="s" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="2" toLane="2" via=":D4_15_0" tl="D4" linkIndex="15" dir="l" state="o"/>
    <connection from="C5B5" to="B5RN1" fromLane="1" toLane="1" via=":B5_4_0" tl="B5" linkIndex="4" dir="r" state="o"/>
    <connection from="C5B5" to="B5A5" fromLane="1" toLane="1" via=":B5_5_0" tl="B5" linkIndex="5" dir="s" state="o"/>
    <connection from="C5B5" to="B5A5" fromLane="2" toLane="2" via=":B5_5_1" tl="B5" linkIndex="6" dir="s" state="o"/>
    <connection from="C5B5" to="B5B4" fromLane="2" toLane="2" via=":B5_7_0" tl="B5" linkIndex="7" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="1" toLane="1" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="2" toLane="2" via=":C4_1_1" tl="C4" linkIndex="2" dir="s" state="o"/>
    <connection from="C5C4" to="C4D4" fromLane="2" toLane="2" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_6_0" tl="D5" linkIndex="6" dir="r" state="o"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_7_0" tl="D5" linkIndex="7" dir="s" state="o"/>
    <connection from="C5D5" to="D5E5" fromLane="2" toLane="2" via=":D5_7_1" tl="D5" linkIndex="8" dir="s" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="2" toLane="2" via=":C0_4_1" tl="C0" linkIndex="5" dir="s" state="o"/>
    <connection from="D0D1" to="D1E1" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="2" toLane="2" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="2" toLane="2" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D0E0" to="E0RS4" fromLane="1" toLane="1" via=":E0_12_0" tl="E0" linkIndex="12" dir="r" state="o"/>
    <connection from="D0E0" to="E0F0" fromLane="1" toLane="1" via=":E0_13_0" tl="E0" linkIndex="13" dir="s" state="o"/>
    <connection from="D0E0" to="E0F0" fromLane="2" toLane="2" via=":E0_13_1" tl="E0" linkIndex="14" dir="s" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="2" toLane="2" via=":E0_15_0" tl="E0" linkIndex="15" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="2" toLane="2" via=":D0_0_1" tl="D0" linkIndex="1" dir="r" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="2" toLane="2" via=":D0_2_0" tl="D0" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="1" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="2" toLane="2" via=":D2_9_1" tl="D2" linkIndex="10" dir="s" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="2" toLane="2" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_12_0" tl="E1" linkIndex="12" dir="r" state="o"/>
    <connection from="D1E1" to="E1F1" fromLane="1" toLane="1" via=":E1_13_0" tl="E1" linkIndex="13" dir="s" state="o"/>
    <connection from="D1E1" to="E1F1" fromLane="2" toLane="2" via=":E1_13_1" tl="E1" linkIndex="14" dir="s" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="2" toLane="2" via=":E1_15_0" tl="E1" linkIndex="15" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="2" toLane="2" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="2" toLane="2" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="o"/>
    <connection from="D2D1" to="D1E1" fromLane="2" toLane="2" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="1" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="r" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_9_0" tl="D3" linkIndex="9" dir="s" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="2" toLane="2" via=":D3_9_1" tl="D3" linkIndex="10" dir="s" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="2" toLane="2" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_12_0" tl="E2" linkIndex="12" dir="r" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="1" toLane="1" via=":E2_13_0" tl="E2" linkIndex="13" dir="s" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="2" toLane="2" via=":E2_13_1" tl="E2" linkIndex="14" dir="s" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="2" toLane="2" via=":E2_15_0" tl="E2" linkIndex="15" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="2" toLane="2" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="2" toLane="2" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="2" toLane="2" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="o"/>
    <connection from="D3D2" to="D2E2" fromLane="2" toLane="2" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_8_0" tl="D4" linkIndex="8" dir="r" state="o"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_9_0" tl="D4" linkIndex="9" dir="s" state="o"/>
    <connection from="D3D4" to="D4D5" fromLane="2" toLane="2" via=":D4_9_1" tl="D4" linkIndex="10" dir="s" state="o"/>
    <connection from="D3D4" to="D4C4" fromLane="2" toLane="2" via=":D4_11_0" tl="D4" linkIndex="11" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_12_0" tl="E3" linkIndex="12" dir="r" state="o"/>
    <connection from="D3E3" to="E3F3" fromLane="1" toLane="1" via=":E3_13_0" tl="E3" linkIndex="13" dir="s" state="o"/>
    <connection from="D3E3" to="E3F3" fromLane="2" toLane="2" via=":E3_13_1" tl="E3" linkIndex="14" dir="s" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="2" toLane="2" via=":E3_15_0" tl="E3" linkIndex="15" dir="l" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="2" toLane="2" via=":C4_5_1" tl="C4" linkIndex="6" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="2" toLane="2" via=":C4_7_0" tl="C4" linkIndex="7" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="2" toLane="2" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="o"/>
    <connection from="D4D3" to="D3E3" fromLane="2" toLane="2" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="D4D5" to="D5E5" fromLane="1" toLane="1" via=":D5_3_0" tl="D5" linkIndex="3" dir="r" state="o"/>
    <connection from="D4D5" to="D5E5" fromLane="2" toLane="2" via=":D5_3_1" tl="D5" linkIndex="4" dir="r" state="o"/>
    <connection from="D4D5" to="D5C5" fromLane="2" toLane="2" via=":D5_5_0" tl="D5" linkIndex="5" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_12_0" tl="E4" linkIndex="12" dir="r" state="o"/>
    <connection from="D4E4" to="E4F4" fromLane="1" toLane="1" via=":E4_13_0" tl="E4" linkIndex="13" dir="s" state="o"/>
    <connection from="D4E4" to="E4F4" fromLane="2" toLane="2" via=":E4_13_1" tl="E4" linkIndex="14" dir="s" state="o"/>
    <connection from="D4E4" to="E4E5" fromLane="2" toLane="2" via=":E4_15_0" tl="E4" linkIndex="15" dir="l" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_0_0" tl="C5" linkIndex="0" dir="s" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="2" toLane="2" via=":C5_0_1" tl="C5" linkIndex="1" dir="s" state="o"/>
    <connection from="D5C5" to="C5C4" fromLane="2" toLane="2" via=":C5_2_0" tl="C5" linkIndex="2" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="1" toLane="1" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="o"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="o"/>
    <connection from="D5D4" to="D4D3" fromLane="2" toLane="2" via=":D4_1_1" tl="D4" linkIndex="2" dir="s" state="o"/>
    <connection from="D5D4" to="D4E4" fromLane="2" toLane="2" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="1" toLane="1" via=":E5_12_0" tl="E5" linkIndex="12" dir="r" state="o"/>
    <connection from="D5E5" to="E5F5" fromLane="1" toLane="1" via=":E5_13_0" tl="E5" linkIndex="13" dir="s" state="o"/>
    <connection from="D5E5" to="E5F5" fromLane="2" toLane="2" via=":E5_13_1" tl="E5" linkIndex="14" dir="s" state="o"/>
    <connection from="D5E5" to="E5RN4" fromLane="2" toLane="2" via=":E5_15_0" tl="E5" linkIndex="15" dir="l" state="o"/>
    <connection from="E0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="r" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="2" toLane="2" via=":D0_4_1" tl="D0" linkIndex="5" dir="s" state="o"/>
    <connection from="E0E1" to="E1F1" fromLane="1" toLane="1" via=":E1_8_0" tl="E1" linkIndex="8" dir="r" state="o"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_9_0" tl="E1" linkIndex="9" dir="s" state="o"/>
    <connection from="E0E1" to="E1E2" fromLane="2" toLane="2" via=":E1_9_1" tl="E1" linkIndex="10" dir="s" state="o"/>
    <connection from="E0E1" to="E1D1" fromLane="2" toLane="2" via=":E1_11_0" tl="E1" linkIndex="11" dir="l" state="o"/>
    <connection from="E0F0" to="F0F1" fromLane="1" toLane="1" via=":F0_2_0" dir="l" state="m"/>
    <connection from="E0F0" to="F0F1" fromLane="2" toLane="2" via=":F0_2_1" dir="l" state="m"/>
    <connection from="E0RS4" to="RS4RS1" fromLane="1" toLane="1" via=":RS4_0_0" tl="RS4" linkIndex="0" dir="r" state="o"/>
    <connection from="E0RS4" to="RS4RS1" fromLane="2" toLane="2" via=":RS4_0_1" tl="RS4" linkIndex="1" dir="r" state="o"/>
    <connection from="E0RS4" to="RS4RE1" fromLane="2" toLane="2" via=":RS4_2_0" tl="RS4" linkIndex="2" dir="l" state="o"/>
    <connection from="E0RS4" to="RS4RE1" fromLane="2" toLane="3" via=":RS4_2_1" tl="RS4" linkIndex="3" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="2" toLane="2" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="2" toLane="2" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="o"/>
    <connection from="E1E0" to="E0RS4" fromLane="1" toLane="1" via=":E0_1_0" tl="E0" linkIndex="1" dir="s" state="o"/>
    <connection from="E1E0" to="E0RS4" fromLane="2" toLane="2" via=":E0_1_1" tl="E0" linkIndex="2" dir="s" state="o"/>
    <connection from="E1E0" to="E0F0" fromLane="2" toLane="2" via=":E0_3_0" tl="E0" linkIndex="3" dir="l" state="o"/>
    <connection from="E1E2" to="E2F2" fromLane="1" toLane="1" via=":E2_8_0" tl="E2" linkIndex="8" dir="r" state="o"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_9_0" tl="E2" linkIndex="9" dir="s" state="o"/>
    <connection from="E1E2" to="E2E3" fromLane="2" toLane="2" via=":E2_9_1" tl="E2" linkIndex="10" dir="s" state="o"/>
    <connection from="E1E2" to="E2D2" fromLane="2" toLane="2" via=":E2_11_0" tl="E2" linkIndex="11" dir="l" state="o"/>
    <connection from="E1F1" to="F1F0" fromLane="1" toLane="1" via=":F1_12_0" tl="F1" linkIndex="12" dir="r" state="o"/>
    <connection from="E1F1" to="F1RE1" fromLane="1" toLane="1" via=":F1_13_0" tl="F1" linkIndex="13" dir="s" state="o"/>
    <connection from="E1F1" to="F1RE1" fromLane="2" toLane="2" via=":F1_13_1" tl="F1" linkIndex="14" dir="s" state="o"/>
    <connection from="E1F1" to="F1F2" fromLane="2" toLane="2" via=":F1_15_0" tl="F1" linkIndex="15" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="2" toLane="2" via=":D2_5_1" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="2" toLane="2" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="1" toLane="1" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="o"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="o"/>
    <connection from="E2E1" to="E1E0" fromLane="2" toLane="2" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="o"/>
    <connection from="E2E1" to="E1F1" fromLane="2" toLane="2" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="E2E3" to="E3F3" fromLane="1" toLane="1" via=":E3_8_0" tl="E3" linkIndex="8" dir="r" state="o"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_9_0" tl="E3" linkIndex="9" dir="s" state="o"/>
    <connection from="E2E3" to="E3E4" fromLane="2" toLane="2" via=":E3_9_1" tl="E3" linkIndex="10" dir="s" state="o"/>
    <connection from="E2E3" to="E3D3" fromLane="2" toLane="2" via=":E3_11_0" tl="E3" linkIndex="11" dir="l" state="o"/>
    <connection from="E2F2" to="F2F1" fromLane="1" toLane="1" via=":F2_6_0" tl="F2" linkIndex="6" dir="r" state="o"/>
    <connection from="E2F2" to="F2F1" fromLane="2" toLane="2" via=":F2_6_1" tl="F2" linkIndex="7" dir="r" state="o"/>
    <connection from="E2F2" to="F2F3" fromLane="2" toLane="2" via=":F2_8_0" tl="F2" linkIndex="8" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="s" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="2" toLane="2" via=":D3_5_1" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="2" toLane="2" via=":D3_7_0" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="1" toLane="1" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="o"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="o"/>
    <connection from="E3E2" to="E2E1" fromLane="2" toLane="2" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="o"/>
    <connection from="E3E2" to="E2F2" fromLane="2" toLane="2" via=":E2_3_0" tl="E2" linkIndex="3" dir="l" state="o"/>
    <connection from="E3E4" to="E4F4" fromLane="1" toLane="1" via=":E4_8_0" tl="E4" linkIndex="8" dir="r" state="o"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_9_0" tl="E4" linkIndex="9" dir="s" state="o"/>
    <connection from="E3E4" to="E4E5" fromLane="2" toLane="2" via=":E4_9_1" tl="E4" linkIndex="10" dir="s" state="o"/>
    <connection from="E3E4" to="E4D4" fromLane="2" toLane="2" via=":E4_11_0" tl="E4" linkIndex="11" dir="l" state="o"/>
    <connection from="E3F3" to="F3F2" fromLane="1" toLane="1" via=":F3_6_0" tl="F3" linkIndex="6" dir="r" state="o"/>
    <connection from="E3F3" to="F3F2" fromLane="2" toLane="2" via=":F3_6_1" tl="F3" linkIndex="7" dir="r" state="o"/>
    <connection from="E3F3" to="F3F4" fromLane="2" toLane="2" via=":F3_8_0" tl="F3" linkIndex="8" dir="l" state="o"/>
    <connection from="E4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_0" tl="D4" linkIndex="5" dir="s" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="2" toLane="2" via=":D4_5_1" tl="D4" linkIndex="6" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="2" toLane="2" via=":D4_7_0" tl="D4" linkIndex="7" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="1" toLane="1" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="o"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="o"/>
    <connection from="E4E3" to="E3E2" fromLane="2" toLane="2" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="o"/>
    <connection from="E4E3" to="E3F3" fromLane="2" toLane="2" via=":E3_3_0" tl="E3" linkIndex="3" dir="l" state="o"/>
    <connection from="E4E5" to="E5F5" fromLane="1" toLane="1" via=":E5_8_0" tl="E5" linkIndex="8" dir="r" state="o"/>
    <connection from="E4E5" to="E5RN4" fromLane="1" toLane="1" via=":E5_9_0" tl="E5" linkIndex="9" dir="s" state="o"/>
    <connection from="E4E5" to="E5RN4" fromLane="2" toLane="2" via=":E5_9_1" tl="E5" linkIndex="10" dir="s" state="o"/>
    <connection from="E4E5" to="E5D5" fromLane="2" toLane="2" via=":E5_11_0" tl="E5" linkIndex="11" dir="l" state="o"/>
    <connection from="E4F4" to="F4F3" fromLane="1" toLane="1" via=":F4_12_0" tl="F4" linkIndex="12" dir="r" state="o"/>
    <connection from="E4F4" to="F4RE4" fromLane="1" toLane="1" via=":F4_13_0" tl="F4" linkIndex="13" dir="s" state="o"/>
    <connection from="E4F4" to="F4RE4" fromLane="2" toLane="2" via=":F4_13_1" tl="F4" linkIndex="14" dir="s" state="o"/>
    <connection from="E4F4" to="F4F5" fromLane="2" toLane="2" via=":F4_15_0" tl="F4" linkIndex="15" dir="l" state="o"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_0_0" tl="D5" linkIndex="0" dir="s" state="o"/>
    <connection from="E5D5" to="D5C5" fromLane="2" toLane="2" via=":D5_0_1" tl="D5" linkIndex="1" dir="s" state="o"/>
    <connection from="E5D5" to="D5D4" fromLane="2" toLane="2" via=":D5_2_0" tl="D5" linkIndex="2" dir="l" state="o"/>
    <connection from="E5E4" to="E4D4" fromLane="1" toLane="1" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="o"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="o"/>
    <connection from="E5E4" to="E4E3" fromLane="2" toLane="2" via=":E4_1_1" tl="E4" linkIndex="2" dir="s" state="o"/>
    <connection from="E5E4" to="E4F4" fromLane="2" toLane="2" via=":E4_3_0" tl="E4" linkIndex="3" dir="l" state="o"/>
    <connection from="E5F5" to="F5F4" fromLane="1" toLane="1" via=":F5_2_0" dir="r" state="m"/>
    <connection from="E5F5" to="F5F4" fromLane="2" toLane="2" via=":F5_2_1" dir="r" state="m"/>
    <connection from="E5RN4" to="RN4RE4" fromLane="1" toLane="1" via=":RN4_4_0" tl="RN4" linkIndex="4" dir="r" state="o"/>
    <connection from="E5RN4" to="RN4RE4" fromLane="2" toLane="2" via=":RN4_4_1" tl="RN4" linkIndex="5" dir="r" state="o"/>
    <connection from="E5RN4" to="RN4RN1" fromLane="2" toLane="2" via=":RN4_6_0" tl="RN4" linkIndex="6" dir="l" state="o"/>
    <connection from="E5RN4" to="RN4RN1" fromLane="2" toLane="3" via=":RN4_6_1" tl="RN4" linkIndex="7" dir="l" state="o"/>
    <connection from="F0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_4_0" tl="E0" linkIndex="4" dir="r" state="o"/>
    <connection from="F0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_5_0" tl="E0" linkIndex="5" dir="s" state="o"/>
    <connection from="F0E0" to="E0D0" fromLane="2" toLane="2" via=":E0_5_1" tl="E0" linkIndex="6" dir="s" state="o"/>
    <connection from="F0E0" to="E0RS4" fromLane="2" toLane="2" via=":E0_7_0" tl="E0" linkIndex="7" dir="l" state="o"/>
    <connection from="F0F1" to="F1RE1" fromLane="1" toLane="1" via=":F1_8_0" tl="F1" linkIndex="8" dir="r" state="o"/>
    <connection from="F0F1" to="F1F2" fromLane="1" toLane="1" via=":F1_9_0" tl="F1" linkIndex="9" dir="s" state="o"/>
    <connection from="F0F1" to="F1F2" fromLane="2" toLane="2" via=":F1_9_1" tl="F1" linkIndex="10" dir="s" state="o"/>
    <connection from="F0F1" to="F1E1" fromLane="2" toLane="2" via=":F1_11_0" tl="F1" linkIndex="11" dir="l" state="o"/>
    <connection from="F1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_0" tl="E1" linkIndex="5" dir="s" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="2" toLane="2" via=":E1_5_1" tl="E1" linkIndex="6" dir="s" state="o"/>
    <connection from="F1E1" to="E1E0" fromLane="2" toLane="2" via=":E1_7_0" tl="E1" linkIndex="7" dir="l" state="o"/>
    <connection from="F1F0" to="F0E0" fromLane="1" toLane="1" via=":F0_0_0" dir="r" state="M"/>
    <connection from="F1F0" to="F0E0" fromLane="2" toLane="2" via=":F0_0_1" dir="r" state="M"/>
    <connection from="F1F2" to="F2F3" fromLane="1" toLane="1" via=":F2_3_0" tl="F2" linkIndex="3" dir="s" state="o"/>
    <connection from="F1F2" to="F2F3" fromLane="2" toLane="2" via=":F2_3_1" tl="F2" linkIndex="4" dir="s" state="o"/>
    <connection from="F1F2" to="F2E2" fromLane="2" toLane="2" via=":F2_5_0" tl="F2" linkIndex="5" dir="l" state="o"/>
    <connection from="F1RE1" to="RE1RS4" fromLane="1" toLane="1" via=":RE1_8_0" tl="RE1" linkIndex="8" dir="r" state="o"/>
    <connection from="F1RE1" to="RE1RS4" fromLane="2" toLane="2" via=":RE1_8_1" tl="RE1" linkIndex="9" dir="r" state="o"/>
    <connection from="F1RE1" to="RE1RE4" fromLane="2" toLane="2" via=":RE1_10_0" tl="RE1" linkIndex="10" dir="l" state="o"/>
    <connection from="F1RE1" to="RE1RE4" fromLane="2" toLane="3" via=":RE1_10_1" tl="RE1" linkIndex="11" dir="l" state="o"/>
    <connection from="F2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_4_0" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_0" tl="E2" linkIndex="5" dir="s" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="2" toLane="2" via=":E2_5_1" tl="E2" linkIndex="6" dir="s" state="o"/>
    <connection from="F2E2" to="E2E1" fromLane="2" toLane="2" via=":E2_7_0" tl="E2" linkIndex="7" dir="l" state="o"/>
    <connection from="F2F1" to="F1E1" fromLane="1" toLane="1" via=":F1_0_0" tl="F1" linkIndex="0" dir="r" state="o"/>
    <connection from="F2F1" to="F1F0" fromLane="1" toLane="1" via=":F1_1_0" tl="F1" linkIndex="1" dir="s" state="o"/>
    <connection from="F2F1" to="F1F0" fromLane="2" toLane="2" via=":F1_1_1" tl="F1" linkIndex="2" dir="s" state="o"/>
    <connection from="F2F1" to="F1RE1" fromLane="2" toLane="2" via=":F1_3_0" tl="F1" linkIndex="3" dir="l" state="o"/>
    <connection from="F2F3" to="F3F4" fromLane="1" toLane="1" via=":F3_3_0" tl="F3" linkIndex="3" dir="s" state="o"/>
    <connection from="F2F3" to="F3F4" fromLane="2" toLane="2" via=":F3_3_1" tl="F3" linkIndex="4" dir="s" state="o"/>
    <connection from="F2F3" to="F3E3" fromLane="2" toLane="2" via=":F3_5_0" tl="F3" linkIndex="5" dir="l" state="o"/>
    <connection from="F3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_4_0" tl="E3" linkIndex="4" dir="r" state="o"/>
    <connection from="F3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_0" tl="E3" linkIndex="5" dir="s" state="o"/>
    <connection from="F3E3" to="E3D3" fromLane="2" toLane="2" via=":E3_5_1" tl="E3" linkIndex="6" dir="s" state="o"/>
    <connection from="F3E3" to="E3E2" fromLane="2" toLane="2" via=":E3_7_0" tl="E3" linkIndex="7" dir="l" state="o"/>
    <connection from="F3F2" to="F2E2" fromLane="1" toLane="1" via=":F2_0_0" tl="F2" linkIndex="0" dir="r" state="o"/>
    <connection from="F3F2" to="F2F1" fromLane="1" toLane="1" via=":F2_1_0" tl="F2" linkIndex="1" dir="s" state="o"/>
    <connection from="F3F2" to="F2F1" fromLane="2" toLane="2" via=":F2_1_1" tl="F2" linkIndex="2" dir="s" state="o"/>
    <connection from="F3F4" to="F4RE4" fromLane="1" toLane="1" via=":F4_8_0" tl="F4" linkIndex="8" dir="r" state="o"/>
    <connection from="F3F4" to="F4F5" fromLane="1" toLane="1" via=":F4_9_0" tl="F4" linkIndex="9" dir="s" state="o"/>
    <connection from="F3F4" to="F4F5" fromLane="2" toLane="2" via=":F4_9_1" tl="F4" linkIndex="10" dir="s" state="o"/>
    <connection from="F3F4" to="F4E4" fromLane="2" toLane="2" via=":F4_11_0" tl="F4" linkIndex="11" dir="l" state="o"/>
    <connection from="F4E4" to="E4E5" fromLane="1" toLane="1" via=":E4_4_0" tl="E4" linkIndex="4" dir="r" state="o"/>
    <connection from="F4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_5_0" tl="E4" linkIndex="5" dir="s" state="o"/>
    <connection from="F4E4" to="E4D4" fromLane="2" toLane="2" via=":E4_5_1" tl="E4" linkIndex="6" dir="s" state="o"/>
    <connection from="F4E4" to="E4E3" fromLane="2" toLane="2" via=":E4_7_0" tl="E4" linkIndex="7" dir="l" state="o"/>
    <connection from="F4F3" to="F3E3" fromLane="1" toLane="1" via=":F3_0_0" tl="F3" linkIndex="0" dir="r" state="o"/>
    <connection from="F4F3" to="F3F2" fromLane="1" toLane="1" via=":F3_1_0" tl="F3" linkIndex="1" dir="s" state="o"/>
    <connection from="F4F3" to="F3F2" fromLane="2" toLane="2" via=":F3_1_1" tl="F3" linkIndex="2" dir="s" state="o"/>
    <connection from="F4F5" to="F5E5" fromLane="1" toLane="1" via=":F5_0_0" dir="l" state="M"/>
    <connection from="F4F5" to="F5E5" fromLane="2" toLane="2" via=":F5_0_1" dir="l" state="M"/>
    <connection from="F4RE4" to="RE4RE1" fromLane="1" toLane="1" via=":RE4_8_0" tl="RE4" linkIndex="8" dir="r" state="o"/>
    <connection from="F4RE4" to="RE4RE1" fromLane="2" toLane="2" via=":RE4_8_1" tl="RE4" linkIndex="9" dir="r" state="o"/>
    <connection from="F4RE4" to="RE4RN4" fromLane="2" toLane="2" via=":RE4_10_0" tl="RE4" linkIndex="10" dir="l" state="o"/>
    <connection from="F4RE4" to="RE4RN4" fromLane="2" toLane="3" via=":RE4_10_1" tl="RE4" linkIndex="11" dir="l" state="o"/>
    <connection from="F5E5" to="E5RN4" fromLane="1" toLane="1" via=":E5_4_0" tl="E5" linkIndex="4" dir="r" state="o"/>
    <connection from="F5E5" to="E5D5" fromLane="1" toLane="1" via=":E5_5_0" tl="E5" linkIndex="5" dir="s" state="o"/>
    <connection from="F5E5" to="E5D5" fromLane="2" toLane="2" via=":E5_5_1" tl="E5" linkIndex="6" dir="s" state="o"/>
    <connection from="F5E5" to="E5E4" fromLane="2" toLane="2" via=":E5_7_0" tl="E5" linkIndex="7" dir="l" state="o"/>
    <connection from="F5F4" to="F4E4" fromLane="1" toLane="1" via=":F4_0_0" tl="F4" linkIndex="0" dir="r" state="o"/>
    <connection from="F5F4" to="F4F3" fromLane="1" toLane="1" via=":F4_1_0" tl="F4" linkIndex="1" dir="s" state="o"/>
    <connection from="F5F4" to="F4F3" fromLane="2" toLane="2" via=":F4_1_1" tl="F4" linkIndex="2" dir="s" state="o"/>
    <connection from="F5F4" to="F4RE4" fromLane="2" toLane="2" via=":F4_3_0" tl="F4" linkIndex="3" dir="l" state="o"/>
    <connection from="RE1F1" to="F1F2" fromLane="1" toLane="1" via=":F1_4_0" tl="F1" linkIndex="4" dir="r" state="o"/>
    <connection from="RE1F1" to="F1E1" fromLane="1" toLane="1" via=":F1_5_0" tl="F1" linkIndex="5" dir="s" state="o"/>
    <connection from="RE1F1" to="F1E1" fromLane="2" toLane="2" via=":F1_5_1" tl="F1" linkIndex="6" dir="s" state="o"/>
    <connection from="RE1F1" to="F1F0" fromLane="2" toLane="2" via=":F1_7_0" tl="F1" linkIndex="7" dir="l" state="o"/>
    <connection from="RE1RE4" to="RE4RN4" fromLane="1" toLane="1" via=":RE4_4_0" tl="RE4" linkIndex="4" dir="s" state="o"/>
    <connection from="RE1RE4" to="RE4RN4" fromLane="2" toLane="2" via=":RE4_4_1" tl="RE4" linkIndex="5" dir="s" state="o"/>
    <connection from="RE1RE4" to="RE4RN4" fromLane="3" toLane="3" via=":RE4_4_2" tl="RE4" linkIndex="6" dir="s" state="o"/>
    <connection from="RE1RE4" to="RE4F4" fromLane="3" toLane="2" via=":RE4_7_0" tl="RE4" linkIndex="7" dir="l" state="o"/>
    <connection from="RE1RS4" to="RS4E0" fromLane="1" toLane="1" via=":RS4_4_0" tl="RS4" linkIndex="4" dir="r" state="o"/>
    <connection from="RE1RS4" to="RS4RS1" fromLane="1" toLane="1" via=":RS4_5_0" tl="RS4" linkIndex="5" dir="s" state="o"/>
    <connection from="RE1RS4" to="RS4RS1" fromLane="2" toLane="2" via=":RS4_5_1" tl="RS4" linkIndex="6" dir="s" state="o"/>
    <connection from="RE1RS4" to="RS4RS1" fromLane="3" toLane="3" via=":RS4_5_2" tl="RS4" linkIndex="7" dir="s" state="o"/>
    <connection from="RE4F4" to="F4F5" fromLane="1" toLane="1" via=":F4_4_0" tl="F4" linkIndex="4" dir="r" state="o"/>
    <connection from="RE4F4" to="F4E4" fromLane="1" toLane="1" via=":F4_5_0" tl="F4" linkIndex="5" dir="s" state="o"/>
    <connection from="RE4F4" to="F4E4" fromLane="2" toLane="2" via=":F4_5_1" tl="F4" linkIndex="6" dir="s" state="o"/>
    <connection from="RE4F4" to="F4F3" fromLane="2" toLane="2" via=":F4_7_0" tl="F4" linkIndex="7" dir="l" state="o"/>
    <connection from="RE4RE1" to="RE1F1" fromLane="1" toLane="1" via=":RE1_0_0" tl="RE1" linkIndex="0" dir="r" state="o"/>
    <connection from="RE4RE1" to="RE1RS4" fromLane="1" toLane="1" via=":RE1_1_0" tl="RE1" linkIndex="1" dir="s" state="o"/>
    <connection from="RE4RE1" to="RE1RS4" fromLane="2" toLane="2" via=":RE1_1_1" tl="RE1" linkIndex="2" dir="s" state="o"/>
    <connection from="RE4RE1" to="RE1RS4" fromLane="3" toLane="3" via=":RE1_1_2" tl="RE1" linkIndex="3" dir="s" state="o"/>
    <connection from="RE4RN4" to="RN4RN1" fromLane="1" toLane="1" via=":RN4_0_0" tl="RN4" linkIndex="0" dir="s" state="o"/>
    <connection from="RE4RN4" to="RN4RN1" fromLane="2" toLane="2" via=":RN4_0_1" tl="RN4" linkIndex="1" dir="s" state="o"/>
    <connection from="RE4RN4" to="RN4RN1" fromLane="3" toLane="3" via=":RN4_0_2" tl="RN4" linkIndex="2" dir="s" state="o"/>
    <connection from="RE4RN4" to="RN4E5" fromLane="3" toLane="2" via=":RN4_3_0" tl="RN4" linkIndex="3" dir="l" state="o"/>
    <connection from="RN1B5" to="B5A5" fromLane="1" toLane="1" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="o"/>
    <connection from="RN1B5" to="B5B4" fromLane="1" toLane="1" via=":B5_1_0" tl="B5" linkIndex="1" dir="s" state="o"/>
    <connection from="RN1B5" to="B5B4" fromLane="2" toLane="2" via=":B5_1_1" tl="B5" linkIndex="2" dir="s" state="o"/>
    <connection from="RN1B5" to="B5C5" fromLane="2" toLane="2" via=":B5_3_0" tl="B5" linkIndex="3" dir="l" state="o"/>
    <connection from="RN1RN4" to="RN4E5" fromLane="1" toLane="1" via=":RN4_8_0" tl="RN4" linkIndex="8" dir="r" state="o"/>
    <connection from="RN1RN4" to="RN4RE4" fromLane="1" toLane="1" via=":RN4_9_0" tl="RN4" linkIndex="9" dir="s" state="o"/>
    <connection from="RN1RN4" to="RN4RE4" fromLane="2" toLane="2" via=":RN4_9_1" tl="RN4" linkIndex="10" dir="s" state="o"/>
    <connection from="RN1RN4" to="RN4RE4" fromLane="3" toLane="3" via=":RN4_9_2" tl="RN4" linkIndex="11" dir="s" state="o"/>
    <connection from="RN1RW4" to="RW4RW1" fromLane="1" toLane="1" via=":RW4_0_0" tl="RW4" linkIndex="0" dir="s" state="o"/>
    <connection from="RN1RW4" to="RW4RW1" fromLane="2" toLane="2" via=":RW4_0_1" tl="RW4" linkIndex="1" dir="s" state="o"/>
    <connection from="RN1RW4" to="RW4RW1" fromLane="3" toLane="3" via=":RW4_0_2" tl="RW4" linkIndex="2" dir="s" state="o"/>
    <connection from="RN1RW4" to="RW4A4" fromLane="3" toLane="2" via=":RW4_3_0" tl="RW4" linkIndex="3" dir="l" state="o"/>
    <connection from="RN4E5" to="E5D5" fromLane="1" toLane="1" via=":E5_0_0" tl="E5" linkIndex="0" dir="r" state="o"/>
    <connection from="RN4E5" to="E5E4" fromLane="1" toLane="1" via=":E5_1_0" tl="E5" linkIndex="1" dir="s" state="o"/>
    <connection from="RN4E5" to="E5E4" fromLane="2" toLane="2" via=":E5_1_1" tl="E5" linkIndex="2" dir="s" state="o"/>
    <connection from="RN4E5" to="E5F5" fromLane="2" toLane="2" via=":E5_3_0" tl="E5" linkIndex="3" dir="l" state="o"/>
    <connection from="RN4RE4" to="RE4F4" fromLane="1" toLane="1" via=":RE4_0_0" tl="RE4" linkIndex="0" dir="r" state="o"/>
    <connection from="RN4RE4" to="RE4RE1" fromLane="1" toLane="1" via=":RE4_1_0" tl="RE4" linkIndex="1" dir="s" state="o"/>
    <connection from="RN4RE4" to="RE4RE1" fromLane="2" toLane="2" via=":RE4_1_1" tl="RE4" linkIndex="2" dir="s" state="o"/>
    <connection from="RN4RE4" to="RE4RE1" fromLane="3" toLane="3" via=":RE4_1_2" tl="RE4" linkIndex="3" dir="s" state="o"/>
    <connection from="RN4RN1" to="RN1RW4" fromLane="1" toLane="1" via=":RN1_0_0" tl="RN1" linkIndex="0" dir="s" state="o"/>
    <connection from="RN4RN1" to="RN1RW4" fromLane="2" toLane="2" via=":RN1_0_1" tl="RN1" linkIndex="1" dir="s" state="o"/>
    <connection from="RN4RN1" to="RN1RW4" fromLane="3" toLane="3" via=":RN1_0_2" tl="RN1" linkIndex="2" dir="s" state="o"/>
    <connection from="RN4RN1" to="RN1B5" fromLane="3" toLane="2" via=":RN1_3_0" tl="RN1" linkIndex="3" dir="l" state="o"/>
    <connection from="RS1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="r" state="o"/>
    <connection from="RS1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_0" tl="B0" linkIndex="9" dir="s" state="o"/>
    <connection from="RS1B0" to="B0B1" fromLane="2" toLane="2" via=":B0_9_1" tl="B0" linkIndex="10" dir="s" state="o"/>
    <connection from="RS1B0" to="B0A0" fromLane="2" toLane="2" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="RS1RS4" to="RS4RE1" fromLane="1" toLane="1" via=":RS4_8_0" tl="RS4" linkIndex="8" dir="s" state="o"/>
    <connection from="RS1RS4" to="RS4RE1" fromLane="2" toLane="2" via=":RS4_8_1" tl="RS4" linkIndex="9" dir="s" state="o"/>
    <connection from="RS1RS4" to="RS4RE1" fromLane="3" toLane="3" via=":RS4_8_2" tl="RS4" linkIndex="10" dir="s" state="o"/>
    <connection from="RS1RS4" to="RS4E0" fromLane="3" toLane="2" via=":RS4_11_0" tl="RS4" linkIndex="11" dir="l" state="o"/>
    <connection from="RS1RW1" to="RW1A1" fromLane="1" toLane="1" via=":RW1_8_0" tl="RW1" linkIndex="8" dir="r" state="o"/>
    <connection from="RS1RW1" to="RW1RW4" fromLane="1" toLane="1" via=":RW1_9_0" tl="RW1" linkIndex="9" dir="s" state="o"/>
    <connection from="RS1RW1" to="RW1RW4" fromLane="2" toLane="2" via=":RW1_9_1" tl="RW1" linkIndex="10" dir="s" state="o"/>
    <connection from="RS1RW1" to="RW1RW4" fromLane="3" toLane="3" via=":RW1_9_2" tl="RW1" linkIndex="11" dir="s" state="o"/>
    <connection from="RS4E0" to="E0F0" fromLane="1" toLane="1" via=":E0_8_0" tl="E0" linkIndex="8" dir="r" state="o"/>
    <connection from="RS4E0" to="E0E1" fromLane="1" toLane="1" via=":E0_9_0" tl="E0" linkIndex="9" dir="s" state="o"/>
    <connection from="RS4E0" to="E0E1" fromLane="2" toLane="2" via=":E0_9_1" tl="E0" linkIndex="10" dir="s" state="o"/>
    <connection from="RS4E0" to="E0D0" fromLane="2" toLane="2" via=":E0_11_0" tl="E0" linkIndex="11" dir="l" state="o"/>
    <connection from="RS4RE1" to="RE1RE4" fromLane="1" toLane="1" via=":RE1_4_0" tl="RE1" linkIndex="4" dir="s" state="o"/>
    <connection from="RS4RE1" to="RE1RE4" fromLane="2" toLane="2" via=":RE1_4_1" tl="RE1" linkIndex="5" dir="s" state="o"/>
    <connection from="RS4RE1" to="RE1RE4" fromLane="3" toLane="3" via=":RE1_4_2" tl="RE1" linkIndex="6" dir="s" state="o"/>
    <connection from="RS4RE1" to="RE1F1" fromLane="3" toLane="2" via=":RE1_7_0" tl="RE1" linkIndex="7" dir="l" state="o"/>
    <connection from="RS4RS1" to="RS1B0" fromLane="1" toLane="1" via=":RS1_4_0" tl="RS1" linkIndex="4" dir="r" state="o"/>
    <connection from="RS4RS1" to="RS1RW1" fromLane="1" toLane="1" via=":RS1_5_0" tl="RS1" linkIndex="5" dir="s" state="o"/>
    <connection from="RS4RS1" to="RS1RW1" fromLane="2" toLane="2" via=":RS1_5_1" tl="RS1" linkIndex="6" dir="s" state="o"/>
    <connection from="RS4RS1" to="RS1RW1" fromLane="3" toLane="3" via=":RS1_5_2" tl="RS1" linkIndex="7" dir="s" state="o"/>
    <connection from="RW1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="RW1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="RW1A1" to="A1B1" fromLane="2" toLane="2" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="RW1A1" to="A1A2" fromLane="2" toLane="2" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="RW1RS1" to="RS1RS4" fromLane="1" toLane="1" via=":RS1_8_0" tl="RS1" linkIndex="8" dir="s" state="o"/>
    <connection from="RW1RS1" to="RS1RS4" fromLane="2" toLane="2" via=":RS1_8_1" tl="RS1" linkIndex="9" dir="s" state="o"/>
    <connection from="RW1RS1" to="RS1RS4" fromLane="3" toLane="3" via=":RS1_8_2" tl="RS1" linkIndex="10" dir="s" state="o"/>
    <connection from="RW1RS1" to="RS1B0" fromLane="3" toLane="2" via=":RS1_11_0" tl="RS1" linkIndex="11" dir="l" state="o"/>
    <connection from="RW1RW4" to="RW4A4" fromLane="1" toLane="1" via=":RW4_8_0" tl="RW4" linkIndex="8" dir="r" state="o"/>
    <connection from="RW1RW4" to="RW4RN1" fromLane="1" toLane="1" via=":RW4_9_0" tl="RW4" linkIndex="9" dir="s" state="o"/>
    <connection from="RW1RW4" to="RW4RN1" fromLane="2" toLane="2" via=":RW4_9_1" tl="RW4" linkIndex="10" dir="s" state="o"/>
    <connection from="RW1RW4" to="RW4RN1" fromLane="3" toLane="3" via=":RW4_9_2" tl="RW4" linkIndex="11" dir="s" state="o"/>
    <connection from="RW4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_12_0" tl="A4" linkIndex="12" dir="r" state="o"/>
    <connection from="RW4A4" to="A4B4" fromLane="1" toLane="1" via=":A4_13_0" tl="A4" linkIndex="13" dir="s" state="o"/>
    <connection from="RW4A4" to="A4B4" fromLane="2" toLane="2" via=":A4_13_1" tl="A4" linkIndex="14" dir="s" state="o"/>
    <connection from="RW4A4" to="A4A5" fromLane="2" toLane="2" via=":A4_15_0" tl="A4" linkIndex="15" dir="l" state="o"/>
    <connection from="RW4RN1" to="RN1B5" fromLane="1" toLane="1" via=":RN1_8_0" tl="RN1" linkIndex="8" dir="r" state="o"/>
    <connection from="RW4RN1" to="RN1RN4" fromLane="1" toLane="1" via=":RN1_9_0" tl="RN1" linkIndex="9" dir="s" state="o"/>
    <connection from="RW4RN1" to="RN1RN4" fromLane="2" toLane="2" via=":RN1_9_1" tl="RN1" linkIndex="10" dir="s" state="o"/>
    <connection from="RW4RN1" to="RN1RN4" fromLane="3" toLane="3" via=":RN1_9_2" tl="RN1" linkIndex="11" dir="s" state="o"/>
    <connection from="RW4RW1" to="RW1RS1" fromLane="1" toLane="1" via=":RW1_0_0" tl="RW1" linkIndex="0" dir="s" state="o"/>
    <connection from="RW4RW1" to="RW1RS1" fromLane="2" toLane="2" via=":RW1_0_1" tl="RW1" linkIndex="1" dir="s" state="o"/>
    <connection from="RW4RW1" to="RW1RS1" fromLane="3" toLane="3" via=":RW1_0_2" tl="RW1" linkIndex="2" dir="s" state="o"/>
    <connection from="RW4RW1" to="RW1A1" fromLane="3" toLane="2" via=":RW1_3_0" tl="RW1" linkIndex="3" dir="l" state="o"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="1" via=":A0_4_0" dir="r" state="m"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="2" via=":A0_4_1" dir="r" state="m"/>
    <connection from=":A0_4" to="A0A1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":A1_0" to="A1RW1" fromLane="0" toLane="1" via=":A1_16_0" dir="r" state="m"/>
    <connection from=":A1_16" to="A1RW1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="2" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="1" via=":A1_18_0" dir="r" state="m"/>
    <connection from=":A1_18" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_5" to="A1RW1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1RW1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="2" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1A0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" via=":A1_20_0" dir="r" state="m"/>
    <connection from=":A1_20" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_11" to="A1RW1" fromLane="0" toLane="2" via=":A1_21_0" dir="l" state="m"/>
    <connection from=":A1_21" to="A1RW1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="1" via=":A1_22_0" dir="r" state="m"/>
    <connection from=":A1_22" to="A1A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="2" via=":A1_23_0" dir="l" state="m"/>
    <connection from=":A1_23" to="A1A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="2" via=":A2_9_0" dir="l" state="m"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="1" via=":A2_10_0" dir="r" state="m"/>
    <connection from=":A2_10" to="A2A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_3" to="A2A3" fromLane="1" toLane="2" via=":A2_10_1" dir="r" state="m"/>
    <connection from=":A2_10" to="A2A3" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="2" via=":A2_11_0" dir="l" state="m"/>
    <connection from=":A2_11" to="A2A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="1" via=":A2_12_0" dir="r" state="m"/>
    <connection from=":A2_12" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="2" via=":A3_9_0" dir="l" state="m"/>
    <connection from=":A3_9" to="A3B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_3" to="A3A4" fromLane="0" toLane="1" via=":A3_10_0" dir="r" state="m"/>
    <connection from=":A3_10" to="A3A4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_3" to="A3A4" fromLane="1" toLane="2" via=":A3_10_1" dir="r" state="m"/>
    <connection from=":A3_10" to="A3A4" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":A3_5" to="A3A2" fromLane="0" toLane="2" via=":A3_11_0" dir="l" state="m"/>
    <connection from=":A3_11" to="A3A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="1" via=":A3_12_0" dir="r" state="m"/>
    <connection from=":A3_12" to="A3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_7" to="A3A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A4_0" to="A4RW4" fromLane="0" toLane="1" via=":A4_16_0" dir="r" state="m"/>
    <connection from=":A4_16" to="A4RW4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A4_1" to="A4A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A4_3" to="A4B4" fromLane="0" toLane="2" via=":A4_17_0" dir="l" state="m"/>
    <connection from=":A4_17" to="A4B4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A4_4" to="A4A5" fromLane="0" toLane="1" via=":A4_18_0" dir="r" state="m"/>
    <connection from=":A4_18" to="A4A5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A4_5" to="A4RW4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_5" to="A4RW4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A4_7" to="A4A3" fromLane="0" toLane="2" via=":A4_19_0" dir="l" state="m"/>
    <connection from=":A4_19" to="A4A3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A4_8" to="A4B4" fromLane="0" toLane="1" via=":A4_20_0" dir="r" state="m"/>
    <connection from=":A4_20" to="A4B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A4_9" to="A4A5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_9" to="A4A5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A4_11" to="A4RW4" fromLane="0" toLane="2" via=":A4_21_0" dir="l" state="m"/>
    <connection from=":A4_21" to="A4RW4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A4_12" to="A4A3" fromLane="0" toLane="1" via=":A4_22_0" dir="r" state="m"/>
    <connection from=":A4_22" to="A4A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A4_13" to="A4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_13" to="A4B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A4_15" to="A4A5" fromLane="0" toLane="2" via=":A4_23_0" dir="l" state="m"/>
    <connection from=":A4_23" to="A4A5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A5_0" to="A5A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A5_2" to="A5B5" fromLane="0" toLane="1" via=":A5_4_0" dir="r" state="m"/>
    <connection from=":A5_4" to="A5B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A5_2" to="A5B5" fromLane="1" toLane="2" via=":A5_4_1" dir="r" state="m"/>
    <connection from=":A5_4" to="A5B5" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" via=":B0_16_0" dir="r" state="m"/>
    <connection from=":B0_16" to="B0A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_1" to="B0RS1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_1" to="B0RS1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="2" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="1" via=":B0_18_0" dir="r" state="m"/>
    <connection from=":B0_18" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_7" to="B0RS1" fromLane="0" toLane="2" via=":B0_19_0" dir="l" state="m"/>
    <connection from=":B0_19" to="B0RS1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="1" via=":B0_20_0" dir="r" state="m"/>
    <connection from=":B0_20" to="B0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="2" via=":B0_21_0" dir="l" state="m"/>
    <connection from=":B0_21" to="B0A0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_12" to="B0RS1" fromLane="0" toLane="1" via=":B0_22_0" dir="r" state="m"/>
    <connection from=":B0_22" to="B0RS1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="2" via=":B0_23_0" dir="l" state="m"/>
    <connection from=":B0_23" to="B0B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="2" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="r" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="2" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="1" via=":B1_22_0" dir="r" state="m"/>
    <connection from=":B1_22" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="2" via=":B1_23_0" dir="l" state="m"/>
    <connection from=":B1_23" to="B1B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" via=":B2_16_0" dir="r" state="m"/>
    <connection from=":B2_16" to="B2A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="2" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="2" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="r" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="2" via=":B2_21_0" dir="l" state="m"/>
    <connection from=":B2_21" to="B2A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="1" via=":B2_22_0" dir="r" state="m"/>
    <connection from=":B2_22" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="2" via=":B2_23_0" dir="l" state="m"/>
    <connection from=":B2_23" to="B2B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" via=":B3_16_0" dir="r" state="m"/>
    <connection from=":B3_16" to="B3A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="2" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="1" via=":B3_18_0" dir="r" state="m"/>
    <connection from=":B3_18" to="B3B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="2" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="1" via=":B3_20_0" dir="r" state="m"/>
    <connection from=":B3_20" to="B3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="2" via=":B3_21_0" dir="l" state="m"/>
    <connection from=":B3_21" to="B3A3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="1" via=":B3_22_0" dir="r" state="m"/>
    <connection from=":B3_22" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="2" via=":B3_23_0" dir="l" state="m"/>
    <connection from=":B3_23" to="B3B4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="1" via=":B4_16_0" dir="r" state="m"/>
    <connection from=":B4_16" to="B4A4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="2" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4C4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_4" to="B4B5" fromLane="0" toLane="1" via=":B4_18_0" dir="r" state="m"/>
    <connection from=":B4_18" to="B4B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_5" to="B4A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="2" via=":B4_19_0" dir="l" state="m"/>
    <connection from=":B4_19" to="B4B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="1" via=":B4_20_0" dir="r" state="m"/>
    <connection from=":B4_20" to="B4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_9" to="B4B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_11" to="B4A4" fromLane="0" toLane="2" via=":B4_21_0" dir="l" state="m"/>
    <connection from=":B4_21" to="B4A4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_12" to="B4B3" fromLane="0" toLane="1" via=":B4_22_0" dir="r" state="m"/>
    <connection from=":B4_22" to="B4B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_13" to="B4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_15" to="B4B5" fromLane="0" toLane="2" via=":B4_23_0" dir="l" state="m"/>
    <connection from=":B4_23" to="B4B5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B5_0" to="B5A5" fromLane="0" toLane="1" via=":B5_16_0" dir="r" state="m"/>
    <connection from=":B5_16" to="B5A5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B5_3" to="B5C5" fromLane="0" toLane="2" via=":B5_17_0" dir="l" state="m"/>
    <connection from=":B5_17" to="B5C5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B5_4" to="B5RN1" fromLane="0" toLane="1" via=":B5_18_0" dir="r" state="m"/>
    <connection from=":B5_18" to="B5RN1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_5" to="B5A5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B5_5" to="B5A5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B5_7" to="B5B4" fromLane="0" toLane="2" via=":B5_19_0" dir="l" state="m"/>
    <connection from=":B5_19" to="B5B4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B5_8" to="B5C5" fromLane="0" toLane="1" via=":B5_20_0" dir="r" state="m"/>
    <connection from=":B5_20" to="B5C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_9" to="B5RN1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B5_9" to="B5RN1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B5_11" to="B5A5" fromLane="0" toLane="2" via=":B5_21_0" dir="l" state="m"/>
    <connection from=":B5_21" to="B5A5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B5_12" to="B5B4" fromLane="0" toLane="1" via=":B5_22_0" dir="r" state="m"/>
    <connection from=":B5_22" to="B5B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_13" to="B5C5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B5_13" to="B5C5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B5_15" to="B5RN1" fromLane="0" toLane="2" via=":B5_23_0" dir="l" state="m"/>
    <connection from=":B5_23" to="B5RN1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" via=":C0_9_0" dir="r" state="m"/>
    <connection from=":C0_9" to="C0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="2" via=":C0_9_1" dir="r" state="m"/>
    <connection from=":C0_9" to="C0B0" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="2" via=":C0_10_0" dir="l" state="m"/>
    <connection from=":C0_10" to="C0D0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="1" via=":C0_11_0" dir="r" state="m"/>
    <connection from=":C0_11" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_8" to="C0C1" fromLane="0" toLane="2" via=":C0_12_0" dir="l" state="m"/>
    <connection from=":C0_12" to="C0C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_16_0" dir="r" state="m"/>
    <connection from=":C1_16" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="2" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_18_0" dir="r" state="m"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="2" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="1" via=":C1_20_0" dir="r" state="m"/>
    <connection from=":C1_20" to="C1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="2" via=":C1_21_0" dir="l" state="m"/>
    <connection from=":C1_21" to="C1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="1" via=":C1_22_0" dir="r" state="m"/>
    <connection from=":C1_22" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="2" via=":C1_23_0" dir="l" state="m"/>
    <connection from=":C1_23" to="C1C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_16_0" dir="r" state="m"/>
    <connection from=":C2_16" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="2" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_18_0" dir="r" state="m"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="2" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="1" via=":C2_20_0" dir="r" state="m"/>
    <connection from=":C2_20" to="C2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="2" via=":C2_21_0" dir="l" state="m"/>
    <connection from=":C2_21" to="C2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="1" via=":C2_22_0" dir="r" state="m"/>
    <connection from=":C2_22" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="2" via=":C2_23_0" dir="l" state="m"/>
    <connection from=":C2_23" to="C2C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" via=":C3_16_0" dir="r" state="m"/>
    <connection from=":C3_16" to="C3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="2" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="1" via=":C3_18_0" dir="r" state="m"/>
    <connection from=":C3_18" to="C3C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="2" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="1" via=":C3_20_0" dir="r" state="m"/>
    <connection from=":C3_20" to="C3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="2" via=":C3_21_0" dir="l" state="m"/>
    <connection from=":C3_21" to="C3B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="1" via=":C3_22_0" dir="r" state="m"/>
    <connection from=":C3_22" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="2" via=":C3_23_0" dir="l" state="m"/>
    <connection from=":C3_23" to="C3C4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="1" via=":C4_16_0" dir="r" state="m"/>
    <connection from=":C4_16" to="C4B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="2" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_4" to="C4C5" fromLane="0" toLane="1" via=":C4_18_0" dir="r" state="m"/>
    <connection from=":C4_18" to="C4C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="2" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="1" via=":C4_20_0" dir="r" state="m"/>
    <connection from=":C4_20" to="C4D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_9" to="C4C5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="2" via=":C4_21_0" dir="l" state="m"/>
    <connection from=":C4_21" to="C4B4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_12" to="C4C3" fromLane="0" toLane="1" via=":C4_22_0" dir="r" state="m"/>
    <connection from=":C4_22" to="C4C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_13" to="C4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_15" to="C4C5" fromLane="0" toLane="2" via=":C4_23_0" dir="l" state="m"/>
    <connection from=":C4_23" to="C4C5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C5_2" to="C5C4" fromLane="0" toLane="2" via=":C5_9_0" dir="l" state="m"/>
    <connection from=":C5_9" to="C5C4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C5_3" to="C5D5" fromLane="0" toLane="1" via=":C5_10_0" dir="r" state="m"/>
    <connection from=":C5_10" to="C5D5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_3" to="C5D5" fromLane="1" toLane="2" via=":C5_10_1" dir="r" state="m"/>
    <connection from=":C5_10" to="C5D5" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":C5_5" to="C5B5" fromLane="0" toLane="2" via=":C5_11_0" dir="l" state="m"/>
    <connection from=":C5_11" to="C5B5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C5_6" to="C5C4" fromLane="0" toLane="1" via=":C5_12_0" dir="r" state="m"/>
    <connection from=":C5_12" to="C5C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_7" to="C5D5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_7" to="C5D5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" via=":D0_9_0" dir="r" state="m"/>
    <connection from=":D0_9" to="D0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="2" via=":D0_9_1" dir="r" state="m"/>
    <connection from=":D0_9" to="D0C0" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":D0_2" to="D0E0" fromLane="0" toLane="2" via=":D0_10_0" dir="l" state="m"/>
    <connection from=":D0_10" to="D0E0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="1" via=":D0_11_0" dir="r" state="m"/>
    <connection from=":D0_11" to="D0D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_4" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_8" to="D0D1" fromLane="0" toLane="2" via=":D0_12_0" dir="l" state="m"/>
    <connection from=":D0_12" to="D0D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" via=":D1_16_0" dir="r" state="m"/>
    <connection from=":D1_16" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="2" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="1" via=":D1_18_0" dir="r" state="m"/>
    <connection from=":D1_18" to="D1D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="2" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="1" via=":D1_20_0" dir="r" state="m"/>
    <connection from=":D1_20" to="D1E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="2" via=":D1_21_0" dir="l" state="m"/>
    <connection from=":D1_21" to="D1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="1" via=":D1_22_0" dir="r" state="m"/>
    <connection from=":D1_22" to="D1D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="2" via=":D1_23_0" dir="l" state="m"/>
    <connection from=":D1_23" to="D1D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="1" via=":D2_16_0" dir="r" state="m"/>
    <connection from=":D2_16" to="D2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="2" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2E2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="1" via=":D2_18_0" dir="r" state="m"/>
    <connection from=":D2_18" to="D2D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="2" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="1" via=":D2_20_0" dir="r" state="m"/>
    <connection from=":D2_20" to="D2E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="2" via=":D2_21_0" dir="l" state="m"/>
    <connection from=":D2_21" to="D2C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="1" via=":D2_22_0" dir="r" state="m"/>
    <connection from=":D2_22" to="D2D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="2" via=":D2_23_0" dir="l" state="m"/>
    <connection from=":D2_23" to="D2D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="1" via=":D3_16_0" dir="r" state="m"/>
    <connection from=":D3_16" to="D3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="2" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3E3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="1" via=":D3_18_0" dir="r" state="m"/>
    <connection from=":D3_18" to="D3D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="2" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="1" via=":D3_20_0" dir="r" state="m"/>
    <connection from=":D3_20" to="D3E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="2" via=":D3_21_0" dir="l" state="m"/>
    <connection from=":D3_21" to="D3C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="1" via=":D3_22_0" dir="r" state="m"/>
    <connection from=":D3_22" to="D3D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="2" via=":D3_23_0" dir="l" state="m"/>
    <connection from=":D3_23" to="D3D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="1" via=":D4_16_0" dir="r" state="m"/>
    <connection from=":D4_16" to="D4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="2" via=":D4_17_0" dir="l" state="m"/>
    <connection from=":D4_17" to="D4E4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_4" to="D4D5" fromLane="0" toLane="1" via=":D4_18_0" dir="r" state="m"/>
    <connection from=":D4_18" to="D4D5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="2" via=":D4_19_0" dir="l" state="m"/>
    <connection from=":D4_19" to="D4D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="1" via=":D4_20_0" dir="r" state="m"/>
    <connection from=":D4_20" to="D4E4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_9" to="D4D5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_9" to="D4D5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_11" to="D4C4" fromLane="0" toLane="2" via=":D4_21_0" dir="l" state="m"/>
    <connection from=":D4_21" to="D4C4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_12" to="D4D3" fromLane="0" toLane="1" via=":D4_22_0" dir="r" state="m"/>
    <connection from=":D4_22" to="D4D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_13" to="D4E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_15" to="D4D5" fromLane="0" toLane="2" via=":D4_23_0" dir="l" state="m"/>
    <connection from=":D4_23" to="D4D5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D5_2" to="D5D4" fromLane="0" toLane="2" via=":D5_9_0" dir="l" state="m"/>
    <connection from=":D5_9" to="D5D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D5_3" to="D5E5" fromLane="0" toLane="1" via=":D5_10_0" dir="r" state="m"/>
    <connection from=":D5_10" to="D5E5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D5_3" to="D5E5" fromLane="1" toLane="2" via=":D5_10_1" dir="r" state="m"/>
    <connection from=":D5_10" to="D5E5" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":D5_5" to="D5C5" fromLane="0" toLane="2" via=":D5_11_0" dir="l" state="m"/>
    <connection from=":D5_11" to="D5C5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D5_6" to="D5D4" fromLane="0" toLane="1" via=":D5_12_0" dir="r" state="m"/>
    <connection from=":D5_12" to="D5D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D5_7" to="D5E5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D5_7" to="D5E5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="1" via=":E0_16_0" dir="r" state="m"/>
    <connection from=":E0_16" to="E0D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_1" to="E0RS4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_1" to="E0RS4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E0_3" to="E0F0" fromLane="0" toLane="2" via=":E0_17_0" dir="l" state="m"/>
    <connection from=":E0_17" to="E0F0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="1" via=":E0_18_0" dir="r" state="m"/>
    <connection from=":E0_18" to="E0E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_5" to="E0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E0_7" to="E0RS4" fromLane="0" toLane="2" via=":E0_19_0" dir="l" state="m"/>
    <connection from=":E0_19" to="E0RS4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E0_8" to="E0F0" fromLane="0" toLane="1" via=":E0_20_0" dir="r" state="m"/>
    <connection from=":E0_20" to="E0F0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E0_11" to="E0D0" fromLane="0" toLane="2" via=":E0_21_0" dir="l" state="m"/>
    <connection from=":E0_21" to="E0D0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E0_12" to="E0RS4" fromLane="0" toLane="1" via=":E0_22_0" dir="r" state="m"/>
    <connection from=":E0_22" to="E0RS4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_13" to="E0F0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_13" to="E0F0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E0_15" to="E0E1" fromLane="0" toLane="2" via=":E0_23_0" dir="l" state="m"/>
    <connection from=":E0_23" to="E0E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="1" via=":E1_16_0" dir="r" state="m"/>
    <connection from=":E1_16" to="E1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_3" to="E1F1" fromLane="0" toLane="2" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1F1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="1" via=":E1_18_0" dir="r" state="m"/>
    <connection from=":E1_18" to="E1E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="2" via=":E1_19_0" dir="l" state="m"/>
    <connection from=":E1_19" to="E1E0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_8" to="E1F1" fromLane="0" toLane="1" via=":E1_20_0" dir="r" state="m"/>
    <connection from=":E1_20" to="E1F1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="2" via=":E1_21_0" dir="l" state="m"/>
    <connection from=":E1_21" to="E1D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="1" via=":E1_22_0" dir="r" state="m"/>
    <connection from=":E1_22" to="E1E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_13" to="E1F1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_13" to="E1F1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="2" via=":E1_23_0" dir="l" state="m"/>
    <connection from=":E1_23" to="E1E2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="1" via=":E2_16_0" dir="r" state="m"/>
    <connection from=":E2_16" to="E2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_3" to="E2F2" fromLane="0" toLane="2" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2F2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="1" via=":E2_18_0" dir="r" state="m"/>
    <connection from=":E2_18" to="E2E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="2" via=":E2_19_0" dir="l" state="m"/>
    <connection from=":E2_19" to="E2E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E2_8" to="E2F2" fromLane="0" toLane="1" via=":E2_20_0" dir="r" state="m"/>
    <connection from=":E2_20" to="E2F2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_9" to="E2E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="2" via=":E2_21_0" dir="l" state="m"/>
    <connection from=":E2_21" to="E2D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="1" via=":E2_22_0" dir="r" state="m"/>
    <connection from=":E2_22" to="E2E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_13" to="E2F2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_13" to="E2F2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="2" via=":E2_23_0" dir="l" state="m"/>
    <connection from=":E2_23" to="E2E3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="1" via=":E3_16_0" dir="r" state="m"/>
    <connection from=":E3_16" to="E3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_3" to="E3F3" fromLane="0" toLane="2" via=":E3_17_0" dir="l" state="m"/>
    <connection from=":E3_17" to="E3F3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="1" via=":E3_18_0" dir="r" state="m"/>
    <connection from=":E3_18" to="E3E4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_7" to="E3E2" fromLane="0" toLane="2" via=":E3_19_0" dir="l" state="m"/>
    <connection from=":E3_19" to="E3E2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_8" to="E3F3" fromLane="0" toLane="1" via=":E3_20_0" dir="r" state="m"/>
    <connection from=":E3_20" to="E3F3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_9" to="E3E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_11" to="E3D3" fromLane="0" toLane="2" via=":E3_21_0" dir="l" state="m"/>
    <connection from=":E3_21" to="E3D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="1" via=":E3_22_0" dir="r" state="m"/>
    <connection from=":E3_22" to="E3E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_13" to="E3F3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_13" to="E3F3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_15" to="E3E4" fromLane="0" toLane="2" via=":E3_23_0" dir="l" state="m"/>
    <connection from=":E3_23" to="E3E4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="1" via=":E4_16_0" dir="r" state="m"/>
    <connection from=":E4_16" to="E4D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E4_3" to="E4F4" fromLane="0" toLane="2" via=":E4_17_0" dir="l" state="m"/>
    <connection from=":E4_17" to="E4F4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E4_4" to="E4E5" fromLane="0" toLane="1" via=":E4_18_0" dir="r" state="m"/>
    <connection from=":E4_18" to="E4E5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_5" to="E4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="2" via=":E4_19_0" dir="l" state="m"/>
    <connection from=":E4_19" to="E4E3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E4_8" to="E4F4" fromLane="0" toLane="1" via=":E4_20_0" dir="r" state="m"/>
    <connection from=":E4_20" to="E4F4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_9" to="E4E5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E4_9" to="E4E5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E4_11" to="E4D4" fromLane="0" toLane="2" via=":E4_21_0" dir="l" state="m"/>
    <connection from=":E4_21" to="E4D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E4_12" to="E4E3" fromLane="0" toLane="1" via=":E4_22_0" dir="r" state="m"/>
    <connection from=":E4_22" to="E4E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_13" to="E4F4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E4_13" to="E4F4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E4_15" to="E4E5" fromLane="0" toLane="2" via=":E4_23_0" dir="l" state="m"/>
    <connection from=":E4_23" to="E4E5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E5_0" to="E5D5" fromLane="0" toLane="1" via=":E5_16_0" dir="r" state="m"/>
    <connection from=":E5_16" to="E5D5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E5_1" to="E5E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E5_3" to="E5F5" fromLane="0" toLane="2" via=":E5_17_0" dir="l" state="m"/>
    <connection from=":E5_17" to="E5F5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E5_4" to="E5RN4" fromLane="0" toLane="1" via=":E5_18_0" dir="r" state="m"/>
    <connection from=":E5_18" to="E5RN4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E5_5" to="E5D5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E5_5" to="E5D5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E5_7" to="E5E4" fromLane="0" toLane="2" via=":E5_19_0" dir="l" state="m"/>
    <connection from=":E5_19" to="E5E4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E5_8" to="E5F5" fromLane="0" toLane="1" via=":E5_20_0" dir="r" state="m"/>
    <connection from=":E5_20" to="E5F5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E5_9" to="E5RN4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E5_9" to="E5RN4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E5_11" to="E5D5" fromLane="0" toLane="2" via=":E5_21_0" dir="l" state="m"/>
    <connection from=":E5_21" to="E5D5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E5_12" to="E5E4" fromLane="0" toLane="1" via=":E5_22_0" dir="r" state="m"/>
    <connection from=":E5_22" to="E5E4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E5_13" to="E5F5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E5_13" to="E5F5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E5_15" to="E5RN4" fromLane="0" toLane="2" via=":E5_23_0" dir="l" state="m"/>
    <connection from=":E5_23" to="E5RN4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":F0_2" to="F0F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F0_2" to="F0F1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="1" via=":F1_16_0" dir="r" state="m"/>
    <connection from=":F1_16" to="F1E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F1_1" to="F1F0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F1_3" to="F1RE1" fromLane="0" toLane="2" via=":F1_17_0" dir="l" state="m"/>
    <connection from=":F1_17" to="F1RE1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F1_4" to="F1F2" fromLane="0" toLane="1" via=":F1_18_0" dir="r" state="m"/>
    <connection from=":F1_18" to="F1F2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F1_5" to="F1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F1_5" to="F1E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F1_7" to="F1F0" fromLane="0" toLane="2" via=":F1_19_0" dir="l" state="m"/>
    <connection from=":F1_19" to="F1F0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F1_8" to="F1RE1" fromLane="0" toLane="1" via=":F1_20_0" dir="r" state="m"/>
    <connection from=":F1_20" to="F1RE1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F1_9" to="F1F2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F1_9" to="F1F2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F1_11" to="F1E1" fromLane="0" toLane="2" via=":F1_21_0" dir="l" state="m"/>
    <connection from=":F1_21" to="F1E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F1_12" to="F1F0" fromLane="0" toLane="1" via=":F1_22_0" dir="r" state="m"/>
    <connection from=":F1_22" to="F1F0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F1_13" to="F1RE1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F1_13" to="F1RE1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F1_15" to="F1F2" fromLane="0" toLane="2" via=":F1_23_0" dir="l" state="m"/>
    <connection from=":F1_23" to="F1F2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F2_0" to="F2E2" fromLane="0" toLane="1" via=":F2_9_0" dir="r" state="m"/>
    <connection from=":F2_9" to="F2E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F2_1" to="F2F1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F2_1" to="F2F1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F2_3" to="F2F3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F2_3" to="F2F3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F2_5" to="F2E2" fromLane="0" toLane="2" via=":F2_10_0" dir="l" state="m"/>
    <connection from=":F2_10" to="F2E2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F2_6" to="F2F1" fromLane="0" toLane="1" via=":F2_11_0" dir="r" state="m"/>
    <connection from=":F2_11" to="F2F1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F2_6" to="F2F1" fromLane="1" toLane="2" via=":F2_11_1" dir="r" state="m"/>
    <connection from=":F2_11" to="F2F1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":F2_8" to="F2F3" fromLane="0" toLane="2" via=":F2_12_0" dir="l" state="m"/>
    <connection from=":F2_12" to="F2F3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F3_0" to="F3E3" fromLane="0" toLane="1" via=":F3_9_0" dir="r" state="m"/>
    <connection from=":F3_9" to="F3E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F3_1" to="F3F2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F3_3" to="F3F4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F3_3" to="F3F4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F3_5" to="F3E3" fromLane="0" toLane="2" via=":F3_10_0" dir="l" state="m"/>
    <connection from=":F3_10" to="F3E3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F3_6" to="F3F2" fromLane="0" toLane="1" via=":F3_11_0" dir="r" state="m"/>
    <connection from=":F3_11" to="F3F2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F3_6" to="F3F2" fromLane="1" toLane="2" via=":F3_11_1" dir="r" state="m"/>
    <connection from=":F3_11" to="F3F2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":F3_8" to="F3F4" fromLane="0" toLane="2" via=":F3_12_0" dir="l" state="m"/>
    <connection from=":F3_12" to="F3F4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F4_0" to="F4E4" fromLane="0" toLane="1" via=":F4_16_0" dir="r" state="m"/>
    <connection from=":F4_16" to="F4E4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F4_1" to="F4F3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F4_3" to="F4RE4" fromLane="0" toLane="2" via=":F4_17_0" dir="l" state="m"/>
    <connection from=":F4_17" to="F4RE4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F4_4" to="F4F5" fromLane="0" toLane="1" via=":F4_18_0" dir="r" state="m"/>
    <connection from=":F4_18" to="F4F5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F4_5" to="F4E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F4_5" to="F4E4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F4_7" to="F4F3" fromLane="0" toLane="2" via=":F4_19_0" dir="l" state="m"/>
    <connection from=":F4_19" to="F4F3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F4_8" to="F4RE4" fromLane="0" toLane="1" via=":F4_20_0" dir="r" state="m"/>
    <connection from=":F4_20" to="F4RE4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F4_9" to="F4F5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F4_9" to="F4F5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F4_11" to="F4E4" fromLane="0" toLane="2" via=":F4_21_0" dir="l" state="m"/>
    <connection from=":F4_21" to="F4E4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F4_12" to="F4F3" fromLane="0" toLane="1" via=":F4_22_0" dir="r" state="m"/>
    <connection from=":F4_22" to="F4F3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F4_13" to="F4RE4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F4_13" to="F4RE4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":F4_15" to="F4F5" fromLane="0" toLane="2" via=":F4_23_0" dir="l" state="m"/>
    <connection from=":F4_23" to="F4F5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F5_0" to="F5E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F5_0" to="F5E5" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":F5_2" to="F5F4" fromLane="0" toLane="1" via=":F5_4_0" dir="r" state="m"/>
    <connection from=":F5_4" to="F5F4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F5_2" to="F5F4" fromLane="1" toLane="2" via=":F5_4_1" dir="r" state="m"/>
    <connection from=":F5_4" to="F5F4" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RE1_0" to="RE1F1" fromLane="0" toLane="1" via=":RE1_12_0" dir="r" state="m"/>
    <connection from=":RE1_12" to="RE1F1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RE1_1" to="RE1RS4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RE1_1" to="RE1RS4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RE1_1" to="RE1RS4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RE1_4" to="RE1RE4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RE1_4" to="RE1RE4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RE1_4" to="RE1RE4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RE1_7" to="RE1F1" fromLane="0" toLane="2" via=":RE1_13_0" dir="l" state="m"/>
    <connection from=":RE1_13" to="RE1F1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RE1_8" to="RE1RS4" fromLane="0" toLane="1" via=":RE1_14_0" dir="r" state="m"/>
    <connection from=":RE1_14" to="RE1RS4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RE1_8" to="RE1RS4" fromLane="1" toLane="2" via=":RE1_14_1" dir="r" state="m"/>
    <connection from=":RE1_14" to="RE1RS4" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RE1_10" to="RE1RE4" fromLane="0" toLane="2" via=":RE1_15_0" dir="l" state="m"/>
    <connection from=":RE1_15" to="RE1RE4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RE1_10" to="RE1RE4" fromLane="1" toLane="3" via=":RE1_15_1" dir="l" state="m"/>
    <connection from=":RE1_15" to="RE1RE4" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":RE4_0" to="RE4F4" fromLane="0" toLane="1" via=":RE4_12_0" dir="r" state="m"/>
    <connection from=":RE4_12" to="RE4F4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RE4_1" to="RE4RE1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RE4_1" to="RE4RE1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RE4_1" to="RE4RE1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RE4_4" to="RE4RN4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RE4_4" to="RE4RN4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RE4_4" to="RE4RN4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RE4_7" to="RE4F4" fromLane="0" toLane="2" via=":RE4_13_0" dir="l" state="m"/>
    <connection from=":RE4_13" to="RE4F4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RE4_8" to="RE4RE1" fromLane="0" toLane="1" via=":RE4_14_0" dir="r" state="m"/>
    <connection from=":RE4_14" to="RE4RE1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RE4_8" to="RE4RE1" fromLane="1" toLane="2" via=":RE4_14_1" dir="r" state="m"/>
    <connection from=":RE4_14" to="RE4RE1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RE4_10" to="RE4RN4" fromLane="0" toLane="2" via=":RE4_15_0" dir="l" state="m"/>
    <connection from=":RE4_15" to="RE4RN4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RE4_10" to="RE4RN4" fromLane="1" toLane="3" via=":RE4_15_1" dir="l" state="m"/>
    <connection from=":RE4_15" to="RE4RN4" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":RN1_0" to="RN1RW4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RN1_0" to="RN1RW4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RN1_0" to="RN1RW4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RN1_3" to="RN1B5" fromLane="0" toLane="2" via=":RN1_12_0" dir="l" state="m"/>
    <connection from=":RN1_12" to="RN1B5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RN1_4" to="RN1RN4" fromLane="0" toLane="1" via=":RN1_13_0" dir="r" state="m"/>
    <connection from=":RN1_13" to="RN1RN4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RN1_4" to="RN1RN4" fromLane="1" toLane="2" via=":RN1_13_1" dir="r" state="m"/>
    <connection from=":RN1_13" to="RN1RN4" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RN1_6" to="RN1RW4" fromLane="0" toLane="2" via=":RN1_14_0" dir="l" state="m"/>
    <connection from=":RN1_14" to="RN1RW4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RN1_6" to="RN1RW4" fromLane="1" toLane="3" via=":RN1_14_1" dir="l" state="m"/>
    <connection from=":RN1_14" to="RN1RW4" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":RN1_8" to="RN1B5" fromLane="0" toLane="1" via=":RN1_15_0" dir="r" state="m"/>
    <connection from=":RN1_15" to="RN1B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RN1_9" to="RN1RN4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RN1_9" to="RN1RN4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RN1_9" to="RN1RN4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RN4_0" to="RN4RN1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RN4_0" to="RN4RN1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RN4_0" to="RN4RN1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RN4_3" to="RN4E5" fromLane="0" toLane="2" via=":RN4_12_0" dir="l" state="m"/>
    <connection from=":RN4_12" to="RN4E5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RN4_4" to="RN4RE4" fromLane="0" toLane="1" via=":RN4_13_0" dir="r" state="m"/>
    <connection from=":RN4_13" to="RN4RE4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RN4_4" to="RN4RE4" fromLane="1" toLane="2" via=":RN4_13_1" dir="r" state="m"/>
    <connection from=":RN4_13" to="RN4RE4" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RN4_6" to="RN4RN1" fromLane="0" toLane="2" via=":RN4_14_0" dir="l" state="m"/>
    <connection from=":RN4_14" to="RN4RN1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RN4_6" to="RN4RN1" fromLane="1" toLane="3" via=":RN4_14_1" dir="l" state="m"/>
    <connection from=":RN4_14" to="RN4RN1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":RN4_8" to="RN4E5" fromLane="0" toLane="1" via=":RN4_15_0" dir="r" state="m"/>
    <connection from=":RN4_15" to="RN4E5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RN4_9" to="RN4RE4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RN4_9" to="RN4RE4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RN4_9" to="RN4RE4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RS1_0" to="RS1RW1" fromLane="0" toLane="1" via=":RS1_12_0" dir="r" state="m"/>
    <connection from=":RS1_12" to="RS1RW1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RS1_0" to="RS1RW1" fromLane="1" toLane="2" via=":RS1_12_1" dir="r" state="m"/>
    <connection from=":RS1_12" to="RS1RW1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RS1_2" to="RS1RS4" fromLane="0" toLane="2" via=":RS1_13_0" dir="l" state="m"/>
    <connection from=":RS1_13" to="RS1RS4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RS1_2" to="RS1RS4" fromLane="1" toLane="3" via=":RS1_13_1" dir="l" state="m"/>
    <connection from=":RS1_13" to="RS1RS4" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":RS1_4" to="RS1B0" fromLane="0" toLane="1" via=":RS1_14_0" dir="r" state="m"/>
    <connection from=":RS1_14" to="RS1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RS1_5" to="RS1RW1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RS1_5" to="RS1RW1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RS1_5" to="RS1RW1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RS1_8" to="RS1RS4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RS1_8" to="RS1RS4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RS1_8" to="RS1RS4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RS1_11" to="RS1B0" fromLane="0" toLane="2" via=":RS1_15_0" dir="l" state="m"/>
    <connection from=":RS1_15" to="RS1B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RS4_0" to="RS4RS1" fromLane="0" toLane="1" via=":RS4_12_0" dir="r" state="m"/>
    <connection from=":RS4_12" to="RS4RS1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RS4_0" to="RS4RS1" fromLane="1" toLane="2" via=":RS4_12_1" dir="r" state="m"/>
    <connection from=":RS4_12" to="RS4RS1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RS4_2" to="RS4RE1" fromLane="0" toLane="2" via=":RS4_13_0" dir="l" state="m"/>
    <connection from=":RS4_13" to="RS4RE1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RS4_2" to="RS4RE1" fromLane="1" toLane="3" via=":RS4_13_1" dir="l" state="m"/>
    <connection from=":RS4_13" to="RS4RE1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":RS4_4" to="RS4E0" fromLane="0" toLane="1" via=":RS4_14_0" dir="r" state="m"/>
    <connection from=":RS4_14" to="RS4E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RS4_5" to="RS4RS1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RS4_5" to="RS4RS1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RS4_5" to="RS4RS1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RS4_8" to="RS4RE1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RS4_8" to="RS4RE1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RS4_8" to="RS4RE1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RS4_11" to="RS4E0" fromLane="0" toLane="2" via=":RS4_15_0" dir="l" state="m"/>
    <connection from=":RS4_15" to="RS4E0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RW1_0" to="RW1RS1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RW1_0" to="RW1RS1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RW1_0" to="RW1RS1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RW1_3" to="RW1A1" fromLane="0" toLane="2" via=":RW1_12_0" dir="l" state="m"/>
    <connection from=":RW1_12" to="RW1A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RW1_4" to="RW1RW4" fromLane="0" toLane="1" via=":RW1_13_0" dir="r" state="m"/>
    <connection from=":RW1_13" to="RW1RW4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RW1_4" to="RW1RW4" fromLane="1" toLane="2" via=":RW1_13_1" dir="r" state="m"/>
    <connection from=":RW1_13" to="RW1RW4" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RW1_6" to="RW1RS1" fromLane="0" toLane="2" via=":RW1_14_0" dir="l" state="m"/>
    <connection from=":RW1_14" to="RW1RS1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RW1_6" to="RW1RS1" fromLane="1" toLane="3" via=":RW1_14_1" dir="l" state="m"/>
    <connection from=":RW1_14" to="RW1RS1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":RW1_8" to="RW1A1" fromLane="0" toLane="1" via=":RW1_15_0" dir="r" state="m"/>
    <connection from=":RW1_15" to="RW1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RW1_9" to="RW1RW4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RW1_9" to="RW1RW4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RW1_9" to="RW1RW4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RW4_0" to="RW4RW1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RW4_0" to="RW4RW1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RW4_0" to="RW4RW1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RW4_3" to="RW4A4" fromLane="0" toLane="2" via=":RW4_12_0" dir="l" state="m"/>
    <connection from=":RW4_12" to="RW4A4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RW4_4" to="RW4RN1" fromLane="0" toLane="1" via=":RW4_13_0" dir="r" state="m"/>
    <connection from=":RW4_13" to="RW4RN1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RW4_4" to="RW4RN1" fromLane="1" toLane="2" via=":RW4_13_1" dir="r" state="m"/>
    <connection from=":RW4_13" to="RW4RN1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RW4_6" to="RW4RW1" fromLane="0" toLane="2" via=":RW4_14_0" dir="l" state="m"/>
    <connection from=":RW4_14" to="RW4RW1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":RW4_6" to="RW4RW1" fromLane="1" toLane="3" via=":RW4_14_1" dir="l" state="m"/>
    <connection from=":RW4_14" to="RW4RW1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":RW4_8" to="RW4A4" fromLane="0" toLane="1" via=":RW4_15_0" dir="r" state="m"/>
    <connection from=":RW4_15" to="RW4A4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RW4_9" to="RW4RN1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RW4_9" to="RW4RN1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RW4_9" to="RW4RN1" fromLane="2" toLane="3" dir="s" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c3" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c3" fromLane="0" toLane="0" tl="A1" linkIndex="19" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1RW1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="16" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="17" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="18" dir="s" state="M"/>
    <connection from=":A1_w3" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RW1A1" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="11" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="9" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="10" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c1" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c2" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to=":A3_c2" fromLane="0" toLane="0" tl="A3" linkIndex="11" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" tl="A3" linkIndex="9" dir="s" state="M"/>
    <connection from=":A3_w1" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w2" to=":A3_c1" fromLane="0" toLane="0" tl="A3" linkIndex="10" dir="s" state="M"/>
    <connection from=":A3_w2" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A3" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c0" to=":A4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c1" to=":A4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c2" to=":A4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c3" to=":A4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w0" to=":A4_c3" fromLane="0" toLane="0" tl="A4" linkIndex="19" dir="s" state="M"/>
    <connection from=":A4_w0" to="A4RW4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A5A4" to=":A4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w1" to=":A4_c0" fromLane="0" toLane="0" tl="A4" linkIndex="16" dir="s" state="M"/>
    <connection from=":A4_w1" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4A4" to=":A4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w2" to=":A4_c1" fromLane="0" toLane="0" tl="A4" linkIndex="17" dir="s" state="M"/>
    <connection from=":A4_w2" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A4" to=":A4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w3" to=":A4_c2" fromLane="0" toLane="0" tl="A4" linkIndex="18" dir="s" state="M"/>
    <connection from=":A4_w3" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RW4A4" to=":A4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_c0" to=":A5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_w0" to="A5A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5A5" to=":A5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_w1" to=":A5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A5_w1" to="A5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4A5" to=":A5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c3" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c3" fromLane="0" toLane="0" tl="B0" linkIndex="19" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" tl="B0" linkIndex="16" dir="s" state="M"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" tl="B0" linkIndex="17" dir="s" state="M"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RS1B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w3" to=":B0_c2" fromLane="0" toLane="0" tl="B0" linkIndex="18" dir="s" state="M"/>
    <connection from=":B0_w3" to="B0RS1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="19" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="16" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="17" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="18" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" tl="B2" linkIndex="19" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="16" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="17" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="18" dir="s" state="M"/>
    <connection from=":B2_w3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c3" fromLane="0" toLane="0" tl="B3" linkIndex="19" dir="s" state="M"/>
    <connection from=":B3_w0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" tl="B3" linkIndex="16" dir="s" state="M"/>
    <connection from=":B3_w1" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" tl="B3" linkIndex="17" dir="s" state="M"/>
    <connection from=":B3_w2" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w3" to=":B3_c2" fromLane="0" toLane="0" tl="B3" linkIndex="18" dir="s" state="M"/>
    <connection from=":B3_w3" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c0" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c1" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c2" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c3" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w0" to=":B4_c3" fromLane="0" toLane="0" tl="B4" linkIndex="19" dir="s" state="M"/>
    <connection from=":B4_w0" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5B4" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w1" to=":B4_c0" fromLane="0" toLane="0" tl="B4" linkIndex="16" dir="s" state="M"/>
    <connection from=":B4_w1" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4B4" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w2" to=":B4_c1" fromLane="0" toLane="0" tl="B4" linkIndex="17" dir="s" state="M"/>
    <connection from=":B4_w2" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B4" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w3" to=":B4_c2" fromLane="0" toLane="0" tl="B4" linkIndex="18" dir="s" state="M"/>
    <connection from=":B4_w3" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4B4" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c0" to=":B5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c1" to=":B5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c2" to=":B5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c3" to=":B5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w0" to=":B5_c3" fromLane="0" toLane="0" tl="B5" linkIndex="19" dir="s" state="M"/>
    <connection from=":B5_w0" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RN1B5" to=":B5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w1" to=":B5_c0" fromLane="0" toLane="0" tl="B5" linkIndex="16" dir="s" state="M"/>
    <connection from=":B5_w1" to="B5RN1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5B5" to=":B5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w2" to=":B5_c1" fromLane="0" toLane="0" tl="B5" linkIndex="17" dir="s" state="M"/>
    <connection from=":B5_w2" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B5" to=":B5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w3" to=":B5_c2" fromLane="0" toLane="0" tl="B5" linkIndex="18" dir="s" state="M"/>
    <connection from=":B5_w3" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A5B5" to=":B5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c2" fromLane="0" toLane="0" tl="C0" linkIndex="11" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" tl="C0" linkIndex="9" dir="s" state="M"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" tl="C0" linkIndex="10" dir="s" state="M"/>
    <connection from=":C0_w2" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" tl="C1" linkIndex="19" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="16" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="17" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="18" dir="s" state="M"/>
    <connection from=":C1_w3" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c3" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="19" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="16" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="17" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="18" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c3" fromLane="0" toLane="0" tl="C3" linkIndex="19" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" tl="C3" linkIndex="16" dir="s" state="M"/>
    <connection from=":C3_w1" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" tl="C3" linkIndex="17" dir="s" state="M"/>
    <connection from=":C3_w2" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w3" to=":C3_c2" fromLane="0" toLane="0" tl="C3" linkIndex="18" dir="s" state="M"/>
    <connection from=":C3_w3" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c0" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c1" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c2" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c3" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w0" to=":C4_c3" fromLane="0" toLane="0" tl="C4" linkIndex="19" dir="s" state="M"/>
    <connection from=":C4_w0" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5C4" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w1" to=":C4_c0" fromLane="0" toLane="0" tl="C4" linkIndex="16" dir="s" state="M"/>
    <connection from=":C4_w1" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4C4" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w2" to=":C4_c1" fromLane="0" toLane="0" tl="C4" linkIndex="17" dir="s" state="M"/>
    <connection from=":C4_w2" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C4" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w3" to=":C4_c2" fromLane="0" toLane="0" tl="C4" linkIndex="18" dir="s" state="M"/>
    <connection from=":C4_w3" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4C4" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c0" to=":C5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c1" to=":C5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c2" to=":C5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w0" to=":C5_c2" fromLane="0" toLane="0" tl="C5" linkIndex="11" dir="s" state="M"/>
    <connection from=":C5_w0" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5C5" to=":C5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w1" to=":C5_c0" fromLane="0" toLane="0" tl="C5" linkIndex="9" dir="s" state="M"/>
    <connection from=":C5_w1" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C5" to=":C5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w2" to=":C5_c1" fromLane="0" toLane="0" tl="C5" linkIndex="10" dir="s" state="M"/>
    <connection from=":C5_w2" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5C5" to=":C5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c1" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c2" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to=":D0_c2" fromLane="0" toLane="0" tl="D0" linkIndex="11" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" tl="D0" linkIndex="9" dir="s" state="M"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w2" to=":D0_c1" fromLane="0" toLane="0" tl="D0" linkIndex="10" dir="s" state="M"/>
    <connection from=":D0_w2" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c3" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c3" fromLane="0" toLane="0" tl="D1" linkIndex="19" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" tl="D1" linkIndex="16" dir="s" state="M"/>
    <connection from=":D1_w1" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" tl="D1" linkIndex="17" dir="s" state="M"/>
    <connection from=":D1_w2" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w3" to=":D1_c2" fromLane="0" toLane="0" tl="D1" linkIndex="18" dir="s" state="M"/>
    <connection from=":D1_w3" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c1" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c3" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to=":D2_c3" fromLane="0" toLane="0" tl="D2" linkIndex="19" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" tl="D2" linkIndex="16" dir="s" state="M"/>
    <connection from=":D2_w1" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w2" to=":D2_c1" fromLane="0" toLane="0" tl="D2" linkIndex="17" dir="s" state="M"/>
    <connection from=":D2_w2" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w3" to=":D2_c2" fromLane="0" toLane="0" tl="D2" linkIndex="18" dir="s" state="M"/>
    <connection from=":D2_w3" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c1" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c2" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to=":D3_c3" fromLane="0" toLane="0" tl="D3" linkIndex="19" dir="s" state="M"/>
    <connection from=":D3_w0" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" tl="D3" linkIndex="16" dir="s" state="M"/>
    <connection from=":D3_w1" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" tl="D3" linkIndex="17" dir="s" state="M"/>
    <connection from=":D3_w2" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w3" to=":D3_c2" fromLane="0" toLane="0" tl="D3" linkIndex="18" dir="s" state="M"/>
    <connection from=":D3_w3" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c0" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c1" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c2" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c3" to=":D4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w0" to=":D4_c3" fromLane="0" toLane="0" tl="D4" linkIndex="19" dir="s" state="M"/>
    <connection from=":D4_w0" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5D4" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w1" to=":D4_c0" fromLane="0" toLane="0" tl="D4" linkIndex="16" dir="s" state="M"/>
    <connection from=":D4_w1" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4D4" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w2" to=":D4_c1" fromLane="0" toLane="0" tl="D4" linkIndex="17" dir="s" state="M"/>
    <connection from=":D4_w2" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D4" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w3" to=":D4_c2" fromLane="0" toLane="0" tl="D4" linkIndex="18" dir="s" state="M"/>
    <connection from=":D4_w3" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4D4" to=":D4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c0" to=":D5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c1" to=":D5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c2" to=":D5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w0" to=":D5_c2" fromLane="0" toLane="0" tl="D5" linkIndex="11" dir="s" state="M"/>
    <connection from=":D5_w0" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E5D5" to=":D5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w1" to=":D5_c0" fromLane="0" toLane="0" tl="D5" linkIndex="9" dir="s" state="M"/>
    <connection from=":D5_w1" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D5" to=":D5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w2" to=":D5_c1" fromLane="0" toLane="0" tl="D5" linkIndex="10" dir="s" state="M"/>
    <connection from=":D5_w2" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5D5" to=":D5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c1" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c2" to=":E0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c3" to=":E0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w0" to=":E0_c3" fromLane="0" toLane="0" tl="E0" linkIndex="19" dir="s" state="M"/>
    <connection from=":E0_w0" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w1" to=":E0_c0" fromLane="0" toLane="0" tl="E0" linkIndex="16" dir="s" state="M"/>
    <connection from=":E0_w1" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F0E0" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w2" to=":E0_c1" fromLane="0" toLane="0" tl="E0" linkIndex="17" dir="s" state="M"/>
    <connection from=":E0_w2" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RS4E0" to=":E0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w3" to=":E0_c2" fromLane="0" toLane="0" tl="E0" linkIndex="18" dir="s" state="M"/>
    <connection from=":E0_w3" to="E0RS4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0E0" to=":E0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c0" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c2" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c3" to=":E1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to=":E1_c3" fromLane="0" toLane="0" tl="E1" linkIndex="19" dir="s" state="M"/>
    <connection from=":E1_w0" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w1" to=":E1_c0" fromLane="0" toLane="0" tl="E1" linkIndex="16" dir="s" state="M"/>
    <connection from=":E1_w1" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1E1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w2" to=":E1_c1" fromLane="0" toLane="0" tl="E1" linkIndex="17" dir="s" state="M"/>
    <connection from=":E1_w2" to="E1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0E1" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w3" to=":E1_c2" fromLane="0" toLane="0" tl="E1" linkIndex="18" dir="s" state="M"/>
    <connection from=":E1_w3" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1E1" to=":E1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c0" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c1" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c3" to=":E2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w0" to=":E2_c3" fromLane="0" toLane="0" tl="E2" linkIndex="19" dir="s" state="M"/>
    <connection from=":E2_w0" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E2" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w1" to=":E2_c0" fromLane="0" toLane="0" tl="E2" linkIndex="16" dir="s" state="M"/>
    <connection from=":E2_w1" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F2E2" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w2" to=":E2_c1" fromLane="0" toLane="0" tl="E2" linkIndex="17" dir="s" state="M"/>
    <connection from=":E2_w2" to="E2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w3" to=":E2_c2" fromLane="0" toLane="0" tl="E2" linkIndex="18" dir="s" state="M"/>
    <connection from=":E2_w3" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2E2" to=":E2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c0" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c1" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c2" to=":E3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c3" to=":E3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w0" to=":E3_c3" fromLane="0" toLane="0" tl="E3" linkIndex="19" dir="s" state="M"/>
    <connection from=":E3_w0" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4E3" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w1" to=":E3_c0" fromLane="0" toLane="0" tl="E3" linkIndex="16" dir="s" state="M"/>
    <connection from=":E3_w1" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F3E3" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w2" to=":E3_c1" fromLane="0" toLane="0" tl="E3" linkIndex="17" dir="s" state="M"/>
    <connection from=":E3_w2" to="E3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E3" to=":E3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w3" to=":E3_c2" fromLane="0" toLane="0" tl="E3" linkIndex="18" dir="s" state="M"/>
    <connection from=":E3_w3" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3E3" to=":E3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c0" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c1" to=":E4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c2" to=":E4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c3" to=":E4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w0" to=":E4_c3" fromLane="0" toLane="0" tl="E4" linkIndex="19" dir="s" state="M"/>
    <connection from=":E4_w0" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E5E4" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w1" to=":E4_c0" fromLane="0" toLane="0" tl="E4" linkIndex="16" dir="s" state="M"/>
    <connection from=":E4_w1" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F4E4" to=":E4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w2" to=":E4_c1" fromLane="0" toLane="0" tl="E4" linkIndex="17" dir="s" state="M"/>
    <connection from=":E4_w2" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E4" to=":E4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w3" to=":E4_c2" fromLane="0" toLane="0" tl="E4" linkIndex="18" dir="s" state="M"/>
    <connection from=":E4_w3" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4E4" to=":E4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_c0" to=":E5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_c1" to=":E5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_c2" to=":E5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_c3" to=":E5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_w0" to=":E5_c3" fromLane="0" toLane="0" tl="E5" linkIndex="19" dir="s" state="M"/>
    <connection from=":E5_w0" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RN4E5" to=":E5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_w1" to=":E5_c0" fromLane="0" toLane="0" tl="E5" linkIndex="16" dir="s" state="M"/>
    <connection from=":E5_w1" to="E5RN4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F5E5" to=":E5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_w2" to=":E5_c1" fromLane="0" toLane="0" tl="E5" linkIndex="17" dir="s" state="M"/>
    <connection from=":E5_w2" to="E5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4E5" to=":E5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_w3" to=":E5_c2" fromLane="0" toLane="0" tl="E5" linkIndex="18" dir="s" state="M"/>
    <connection from=":E5_w3" to="E5E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5E5" to=":E5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_c0" to=":F0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_w0" to="F0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1F0" to=":F0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_w1" to=":F0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":F0_w1" to="F0F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0F0" to=":F0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c0" to=":F1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c1" to=":F1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c2" to=":F1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c3" to=":F1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w0" to=":F1_c3" fromLane="0" toLane="0" tl="F1" linkIndex="19" dir="s" state="M"/>
    <connection from=":F1_w0" to="F1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F2F1" to=":F1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w1" to=":F1_c0" fromLane="0" toLane="0" tl="F1" linkIndex="16" dir="s" state="M"/>
    <connection from=":F1_w1" to="F1F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RE1F1" to=":F1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w2" to=":F1_c1" fromLane="0" toLane="0" tl="F1" linkIndex="17" dir="s" state="M"/>
    <connection from=":F1_w2" to="F1RE1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F0F1" to=":F1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w3" to=":F1_c2" fromLane="0" toLane="0" tl="F1" linkIndex="18" dir="s" state="M"/>
    <connection from=":F1_w3" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1F1" to=":F1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_c0" to=":F2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_c1" to=":F2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_c2" to=":F2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_w0" to=":F2_c2" fromLane="0" toLane="0" tl="F2" linkIndex="11" dir="s" state="M"/>
    <connection from=":F2_w0" to="F2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F3F2" to=":F2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_w1" to=":F2_c0" fromLane="0" toLane="0" tl="F2" linkIndex="9" dir="s" state="M"/>
    <connection from=":F2_w1" to="F2F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1F2" to=":F2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_w2" to=":F2_c1" fromLane="0" toLane="0" tl="F2" linkIndex="10" dir="s" state="M"/>
    <connection from=":F2_w2" to="F2F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2F2" to=":F2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_c0" to=":F3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_c1" to=":F3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_c2" to=":F3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_w0" to=":F3_c2" fromLane="0" toLane="0" tl="F3" linkIndex="11" dir="s" state="M"/>
    <connection from=":F3_w0" to="F3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F4F3" to=":F3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_w1" to=":F3_c0" fromLane="0" toLane="0" tl="F3" linkIndex="9" dir="s" state="M"/>
    <connection from=":F3_w1" to="F3F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F2F3" to=":F3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_w2" to=":F3_c1" fromLane="0" toLane="0" tl="F3" linkIndex="10" dir="s" state="M"/>
    <connection from=":F3_w2" to="F3F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3F3" to=":F3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_c0" to=":F4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_c1" to=":F4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_c2" to=":F4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_c3" to=":F4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_w0" to=":F4_c3" fromLane="0" toLane="0" tl="F4" linkIndex="19" dir="s" state="M"/>
    <connection from=":F4_w0" to="F4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F5F4" to=":F4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_w1" to=":F4_c0" fromLane="0" toLane="0" tl="F4" linkIndex="16" dir="s" state="M"/>
    <connection from=":F4_w1" to="F4F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RE4F4" to=":F4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_w2" to=":F4_c1" fromLane="0" toLane="0" tl="F4" linkIndex="17" dir="s" state="M"/>
    <connection from=":F4_w2" to="F4RE4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F3F4" to=":F4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_w3" to=":F4_c2" fromLane="0" toLane="0" tl="F4" linkIndex="18" dir="s" state="M"/>
    <connection from=":F4_w3" to="F4F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4F4" to=":F4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_c0" to=":F5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_w0" to="F5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F4F5" to=":F5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_w1" to=":F5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":F5_w1" to="F5F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E5F5" to=":F5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE1_c0" to=":RE1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE1_c1" to=":RE1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE1_c2" to=":RE1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE1_w0" to=":RE1_c2" fromLane="0" toLane="0" tl="RE1" linkIndex="14" dir="s" state="M"/>
    <connection from=":RE1_w0" to="RE1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RE4RE1" to=":RE1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE1_w1" to=":RE1_c0" fromLane="0" toLane="0" tl="RE1" linkIndex="12" dir="s" state="M"/>
    <connection from=":RE1_w1" to="RE1RE4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RS4RE1" to=":RE1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE1_w2" to=":RE1_c1" fromLane="0" toLane="0" tl="RE1" linkIndex="13" dir="s" state="M"/>
    <connection from=":RE1_w2" to="RE1RS4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1RE1" to=":RE1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE4_c0" to=":RE4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE4_c1" to=":RE4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE4_c2" to=":RE4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE4_w0" to=":RE4_c2" fromLane="0" toLane="0" tl="RE4" linkIndex="14" dir="s" state="M"/>
    <connection from=":RE4_w0" to="RE4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RN4RE4" to=":RE4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE4_w1" to=":RE4_c0" fromLane="0" toLane="0" tl="RE4" linkIndex="12" dir="s" state="M"/>
    <connection from=":RE4_w1" to="RE4RN4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RE1RE4" to=":RE4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE4_w2" to=":RE4_c1" fromLane="0" toLane="0" tl="RE4" linkIndex="13" dir="s" state="M"/>
    <connection from=":RE4_w2" to="RE4RE1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F4RE4" to=":RE4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN1_c0" to=":RN1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN1_c1" to=":RN1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN1_c2" to=":RN1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN1_w0" to=":RN1_c2" fromLane="0" toLane="0" tl="RN1" linkIndex="14" dir="s" state="M"/>
    <connection from=":RN1_w0" to="RN1RW4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RN4RN1" to=":RN1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN1_w1" to=":RN1_c0" fromLane="0" toLane="0" tl="RN1" linkIndex="12" dir="s" state="M"/>
    <connection from=":RN1_w1" to="RN1RN4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5RN1" to=":RN1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN1_w2" to=":RN1_c1" fromLane="0" toLane="0" tl="RN1" linkIndex="13" dir="s" state="M"/>
    <connection from=":RN1_w2" to="RN1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RW4RN1" to=":RN1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN4_c0" to=":RN4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN4_c1" to=":RN4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN4_c2" to=":RN4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN4_w0" to=":RN4_c2" fromLane="0" toLane="0" tl="RN4" linkIndex="14" dir="s" state="M"/>
    <connection from=":RN4_w0" to="RN4RN1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RE4RN4" to=":RN4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN4_w1" to=":RN4_c0" fromLane="0" toLane="0" tl="RN4" linkIndex="12" dir="s" state="M"/>
    <connection from=":RN4_w1" to="RN4RE4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E5RN4" to=":RN4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN4_w2" to=":RN4_c1" fromLane="0" toLane="0" tl="RN4" linkIndex="13" dir="s" state="M"/>
    <connection from=":RN4_w2" to="RN4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RN1RN4" to=":RN4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS1_c0" to=":RS1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS1_c1" to=":RS1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS1_c2" to=":RS1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS1_w0" to=":RS1_c2" fromLane="0" toLane="0" tl="RS1" linkIndex="14" dir="s" state="M"/>
    <connection from=":RS1_w0" to="RS1RW1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0RS1" to=":RS1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS1_w1" to=":RS1_c0" fromLane="0" toLane="0" tl="RS1" linkIndex="12" dir="s" state="M"/>
    <connection from=":RS1_w1" to="RS1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RS4RS1" to=":RS1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS1_w2" to=":RS1_c1" fromLane="0" toLane="0" tl="RS1" linkIndex="13" dir="s" state="M"/>
    <connection from=":RS1_w2" to="RS1RS4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RW1RS1" to=":RS1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS4_c0" to=":RS4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS4_c1" to=":RS4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS4_c2" to=":RS4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS4_w0" to=":RS4_c2" fromLane="0" toLane="0" tl="RS4" linkIndex="14" dir="s" state="M"/>
    <connection from=":RS4_w0" to="RS4RS1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0RS4" to=":RS4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS4_w1" to=":RS4_c0" fromLane="0" toLane="0" tl="RS4" linkIndex="12" dir="s" state="M"/>
    <connection from=":RS4_w1" to="RS4E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RE1RS4" to=":RS4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS4_w2" to=":RS4_c1" fromLane="0" toLane="0" tl="RS4" linkIndex="13" dir="s" state="M"/>
    <connection from=":RS4_w2" to="RS4RE1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RS1RS4" to=":RS4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW1_c0" to=":RW1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW1_c1" to=":RW1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW1_c2" to=":RW1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW1_w0" to=":RW1_c2" fromLane="0" toLane="0" tl="RW1" linkIndex="14" dir="s" state="M"/>
    <connection from=":RW1_w0" to="RW1RS1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RW4RW1" to=":RW1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW1_w1" to=":RW1_c0" fromLane="0" toLane="0" tl="RW1" linkIndex="12" dir="s" state="M"/>
    <connection from=":RW1_w1" to="RW1RW4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1RW1" to=":RW1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW1_w2" to=":RW1_c1" fromLane="0" toLane="0" tl="RW1" linkIndex="13" dir="s" state="M"/>
    <connection from=":RW1_w2" to="RW1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RS1RW1" to=":RW1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW4_c0" to=":RW4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW4_c1" to=":RW4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW4_c2" to=":RW4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW4_w0" to=":RW4_c2" fromLane="0" toLane="0" tl="RW4" linkIndex="14" dir="s" state="M"/>
    <connection from=":RW4_w0" to="RW4RW1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RN1RW4" to=":RW4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW4_w1" to=":RW4_c0" fromLane="0" toLane="0" tl="RW4" linkIndex="12" dir="s" state="M"/>
    <connection from=":RW4_w1" to="RW4RN1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4RW4" to=":RW4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW4_w2" to=":RW4_c1" fromLane="0" toLane="0" tl="RW4" linkIndex="13" dir="s" state="M"/>
    <connection from=":RW4_w2" to="RW4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RW1RW4" to=":RW4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
