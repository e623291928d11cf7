<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by tat-sumo (src/net/build.rs) from sumo-nets/town04/town04.netccfg with Eclipse SUMO netconvert 1.28.0.
     Do not edit: edit the sources (see sumo-nets/gen_towns.py) and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1400.00,1000.00" origBoundary="0.00,0.00,1400.00,1000.00" projParameter="!"/>

    <type id="avenue2" priority="5" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.50"/>
    <type id="connector" priority="4" numLanes="2" speed="16.67" disallow="pedestrian bicycle" width="3.50"/>
    <type id="local" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="motorway2" priority="10" numLanes="2" speed="27.78" disallow="pedestrian moped bicycle" oneway="1" width="3.50"/>
    <type id="ramp" priority="8" numLanes="1" speed="22.22" disallow="pedestrian moped bicycle" oneway="1" width="3.50"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="398.40,305.20 398.82,302.22 400.10,300.10 402.22,298.82 405.20,298.40"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="405.20,301.60 403.62,301.82 402.50,302.50 401.83,303.62 401.60,305.20"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,303.20 396.80,303.20" outlineShape="403.20,305.20 396.80,305.20 395.36,301.20 395.09,302.02 394.80,305.20 396.80,305.20 396.80,301.20 403.20,301.20 405.20,303.20 404.59,303.26 404.09,303.42 403.70,303.70 403.42,304.09 403.26,304.59"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="405.20,296.80 405.20,294.80 402.02,295.09 399.42,295.96 397.40,297.40 395.96,299.42 395.09,302.02 394.80,305.20 396.80,305.20 397.03,302.63 397.73,300.53 398.90,298.90 400.53,297.73 402.63,297.03"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="403.20,305.20 405.20,305.20 405.20,303.20 404.59,303.26 404.09,303.42 403.70,303.70 403.42,304.09 403.26,304.59"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian bicycle" speed="6.52" length="4.78" width="3.50" shape="398.40,510.90 398.05,508.43 397.00,506.66 396.80,506.54"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="398.40,510.90 398.40,489.10"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="8.77" length="5.79" width="3.20" shape="398.40,510.90 398.95,505.43 399.07,505.16"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" disallow="pedestrian bicycle" speed="6.52" length="4.29" width="3.50" shape="396.80,506.54 395.25,505.60 392.80,505.25"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian" speed="8.77" length="11.49" width="3.20" shape="399.07,505.16 400.60,501.52 403.35,499.18 407.20,498.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="6.64" length="5.23" width="3.20" shape="407.20,504.80 404.75,505.18 403.00,506.33 402.68,506.90"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="14.40" width="3.50" shape="407.20,504.80 392.80,505.25"/>
        <lane id=":A1_4_1" index="1" disallow="pedestrian bicycle" speed="15.28" length="14.40" width="3.50" shape="407.20,501.60 392.80,501.75"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="8.77" length="3.73" width="3.20" shape="407.20,501.60 403.55,500.86"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="6.64" length="4.21" width="3.20" shape="402.68,506.90 401.95,508.23 401.60,510.90"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="8.77" length="13.55" width="3.20" shape="403.55,500.86 403.35,500.82 400.60,498.48 398.95,494.57 398.40,489.10"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="6.64" length="5.11" width="3.20" shape="401.60,489.10 401.95,491.77 403.00,493.68 403.20,493.81"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="401.60,489.10 401.60,510.90"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian bicycle" speed="8.81" length="5.86" width="3.50" shape="401.60,489.10 401.05,494.63 400.93,494.91"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="6.64" length="4.33" width="3.20" shape="403.20,493.81 404.75,494.82 407.20,495.20"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian bicycle" speed="8.81" length="11.54" width="3.50" shape="400.93,494.91 399.40,498.59 396.65,500.96 392.80,501.75"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" disallow="pedestrian bicycle" speed="6.55" length="4.80" width="3.20" shape="392.80,494.75 395.25,494.40 397.00,493.34 397.14,493.10"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="14.40" width="3.20" shape="392.80,494.75 407.20,495.20"/>
        <lane id=":A1_11_1" index="1" disallow="pedestrian bicycle" speed="15.28" length="14.40" width="3.20" shape="392.80,498.25 407.20,498.40"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian bicycle" speed="8.83" length="3.93" width="3.20" shape="392.80,498.25 396.65,499.04"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" disallow="pedestrian bicycle" speed="6.55" length="4.27" width="3.20" shape="397.14,493.10 398.05,491.57 398.40,489.10"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" disallow="pedestrian bicycle" speed="8.83" length="13.48" width="3.20" shape="396.65,499.04 399.40,501.41 401.05,505.37 401.60,510.90"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,508.90 396.80,508.90" outlineShape="403.20,510.90 396.80,510.90 396.69,509.71 396.36,508.73 395.80,507.98 395.02,507.43 394.66,507.32 396.80,506.90 403.20,506.90 404.98,506.90 404.20,507.52 403.64,508.40 403.31,509.52"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="405.20,493.60 405.20,506.40" outlineShape="407.20,493.60 407.20,506.40 405.98,506.53 404.98,506.90 404.20,507.52 403.64,508.40 403.61,508.52 403.20,506.40 403.20,493.60 403.61,491.48 403.64,491.60 404.20,492.47 404.98,493.10 405.98,493.48"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,491.10 403.20,491.10" outlineShape="396.80,489.10 403.20,489.10 403.31,490.48 403.64,491.60 404.20,492.47 404.98,493.10 403.20,493.10 396.80,493.10 394.66,492.68 395.02,492.57 395.80,492.02 396.36,491.27 396.69,490.29"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1TW TWA1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="394.80,507.00 394.80,493.00" outlineShape="392.80,507.00 392.80,493.00 396.80,489.10 394.80,489.10 392.80,493.00 396.80,489.10 396.80,510.90 396.69,509.71 396.36,508.73 395.80,507.98 395.02,507.43 394.02,507.11"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.01" width="4.00" shape="392.80,507.00 394.80,510.90 396.80,510.90 396.69,509.71 396.36,508.73 395.80,507.98 395.02,507.43 394.02,507.11"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="403.20,510.90 405.20,510.90 407.20,508.90 407.20,506.40 405.98,506.53 404.98,506.90 404.20,507.52 403.64,508.40 403.31,509.52"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="407.20,493.60 407.20,491.10 405.20,489.10 403.20,489.10 403.31,490.48 403.64,491.60 404.20,492.47 404.98,493.10 405.98,493.48"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.01" width="4.00" shape="396.80,489.10 394.80,489.10 392.80,493.00 394.02,492.89 395.02,492.57 395.80,492.02 396.36,491.27 396.69,490.29"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="405.20,701.60 402.22,701.17 400.10,699.90 398.82,697.78 398.40,694.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="401.60,694.80 401.82,696.37 402.50,697.50 403.62,698.17 405.20,698.40"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,696.80 403.20,703.20" outlineShape="405.20,696.80 405.20,703.20 401.20,704.64 402.02,704.91 405.20,705.20 405.20,703.20 401.20,703.20 401.20,696.80 403.20,694.80 403.26,695.41 403.42,695.91 403.70,696.30 404.09,696.58 404.59,696.74"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="396.80,694.80 394.80,694.80 395.09,697.98 395.96,700.58 397.40,702.60 399.42,704.04 402.02,704.91 405.20,705.20 405.20,703.20 402.63,702.97 400.53,702.27 398.90,701.10 397.73,699.47 397.03,697.37"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="405.20,696.80 405.20,694.80 403.20,694.80 403.26,695.41 403.42,695.91 403.70,696.30 404.09,696.58 404.59,696.74"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="598.40,307.20 598.05,304.75 597.00,303.00 595.25,301.95 592.80,301.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="598.40,307.20 598.95,303.35 600.60,300.60 603.35,298.95 607.20,298.40"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="607.20,301.60 604.75,301.95 603.00,303.00 602.88,303.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="607.20,301.60 592.80,301.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="602.88,303.20 601.95,304.75 601.60,307.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="592.80,298.40 607.20,298.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="592.80,298.40 596.65,298.95 596.80,299.04"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="596.80,299.04 599.40,300.60 601.05,303.35 601.60,307.20"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="603.20,305.20 596.80,305.20" outlineShape="603.20,307.20 596.80,307.20 592.80,303.20 592.80,305.20 594.80,307.20 596.80,307.20 592.80,303.20 607.20,303.20 605.98,303.31 604.98,303.64 604.20,304.20 603.64,304.98 603.31,305.98"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="605.20,296.80 605.20,303.20" outlineShape="607.20,296.80 607.20,303.20 603.20,307.20 605.20,307.20 607.20,305.20 607.20,303.20 603.20,307.20 603.20,296.80"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="594.80,303.20 594.80,296.80" outlineShape="592.80,303.20 592.80,296.80 596.80,296.80 596.80,307.20 596.69,305.98 596.36,304.98 595.80,304.20 595.02,303.64 594.02,303.31"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="592.80,303.20 592.80,305.20 594.80,307.20 596.80,307.20 596.69,305.98 596.36,304.98 595.80,304.20 595.02,303.64 594.02,303.31"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="603.20,307.20 605.20,307.20 607.20,305.20 607.20,303.20 605.98,303.31 604.98,303.64 604.20,304.20 603.64,304.98 603.31,305.98"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="603.20,296.80 607.20,296.80 607.20,294.80 592.80,294.80 592.80,296.80 596.80,296.80"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="598.40,510.40 598.08,507.95 597.30,506.52"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="598.40,510.40 598.40,489.60"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="598.40,510.40 598.92,505.15 599.07,504.79"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="597.30,506.52 597.12,506.20 595.53,505.15 593.30,504.80"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="599.07,504.79 600.47,501.40 603.07,499.15 606.70,498.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="606.70,504.80 604.47,505.15 602.88,506.20 602.77,506.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="606.70,504.80 593.30,504.80"/>
        <lane id=":B1_4_1" index="1" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="606.70,501.60 593.30,501.60"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="8.58" length="3.50" width="3.20" shape="606.70,501.60 603.27,500.89"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="602.77,506.40 601.92,507.95 601.60,510.40"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="8.58" length="12.98" width="3.20" shape="603.27,500.89 603.07,500.85 600.48,498.60 598.92,494.85 598.40,489.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="601.60,489.60 601.92,492.05 602.70,493.48"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="601.60,489.60 601.60,510.40"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="601.60,489.60 601.08,494.85 600.93,495.21"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="602.70,493.48 602.88,493.80 604.47,494.85 606.70,495.20"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="600.93,495.21 599.53,498.60 596.93,500.85 593.30,501.60"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="593.30,495.20 595.53,494.85 597.12,493.80 597.23,493.60"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="593.30,495.20 606.70,495.20"/>
        <lane id=":B1_11_1" index="1" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="593.30,498.40 606.70,498.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="8.58" length="3.50" width="3.20" shape="593.30,498.40 596.73,499.11"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="597.23,493.60 598.08,492.05 598.40,489.60"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="8.58" length="12.98" width="3.20" shape="596.73,499.11 596.93,499.15 599.52,501.40 601.08,505.15 601.60,510.40"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="603.20,508.40 596.80,508.40" outlineShape="603.20,510.40 596.80,510.40 593.30,506.40 593.30,508.90 594.80,510.40 596.80,510.40 593.30,506.40 606.70,506.40 605.63,506.51 604.76,506.84 604.08,507.40 603.59,508.18 603.30,509.18"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="604.70,493.60 604.70,506.40" outlineShape="606.70,493.60 606.70,506.40 605.63,506.51 604.76,506.84 604.08,507.40 603.59,508.18 603.46,508.62 602.70,506.40 602.70,493.60 603.46,491.38 603.59,491.82 604.08,492.60 604.76,493.16 605.63,493.49"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.80,491.60 603.20,491.60" outlineShape="596.80,489.60 603.20,489.60 606.70,493.60 606.70,491.10 605.20,489.60 603.20,489.60 606.70,493.60 593.30,493.60 594.37,493.49 595.24,493.16 595.92,492.60 596.41,491.82 596.70,490.82"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="595.30,506.40 595.30,493.60" outlineShape="593.30,506.40 593.30,493.60 594.37,493.49 595.24,493.16 595.92,492.60 596.41,491.82 596.54,491.38 597.30,493.60 597.30,506.40 596.54,508.62 596.41,508.18 595.92,507.40 595.24,506.84 594.37,506.51"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="593.30,506.40 593.30,508.90 594.80,510.40 596.80,510.40 596.70,509.18 596.41,508.18 595.92,507.40 595.24,506.84 594.37,506.51"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="603.20,510.40 605.20,510.40 606.70,508.90 606.70,506.40 605.63,506.51 604.76,506.84 604.08,507.40 603.59,508.18 603.30,509.18"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="606.70,493.60 606.70,491.10 605.20,489.60 603.20,489.60 603.30,490.82 603.59,491.82 604.08,492.60 604.76,493.16 605.63,493.49"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="596.80,489.60 594.80,489.60 593.30,491.10 593.30,493.60 594.37,493.49 595.24,493.16 595.92,492.60 596.41,491.82 596.70,490.82"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="607.20,701.60 592.80,701.60"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="607.20,701.60 603.35,701.05 603.20,700.96"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="603.20,700.96 600.60,699.40 598.95,696.65 598.40,692.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="601.60,692.80 601.95,695.25 603.00,697.00 604.75,698.05 607.20,698.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="601.60,692.80 601.05,696.65 599.40,699.40 596.65,701.05 592.80,701.60"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="592.80,698.40 595.25,698.05 597.00,697.00 597.12,696.80"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="592.80,698.40 607.20,698.40"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="597.12,696.80 598.05,695.25 598.40,692.80"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="605.20,696.80 605.20,703.20" outlineShape="607.20,696.80 607.20,703.20 603.20,703.20 603.20,692.80 603.31,694.02 603.64,695.02 604.20,695.80 604.98,696.36 605.98,696.69"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.80,694.80 603.20,694.80" outlineShape="596.80,692.80 603.20,692.80 607.20,696.80 607.20,694.80 605.20,692.80 603.20,692.80 607.20,696.80 592.80,696.80 594.02,696.69 595.02,696.36 595.80,695.80 596.36,695.02 596.69,694.02"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="594.80,703.20 594.80,696.80" outlineShape="592.80,703.20 592.80,696.80 596.80,692.80 594.80,692.80 592.80,694.80 592.80,696.80 596.80,692.80 596.80,703.20"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="596.80,703.20 592.80,703.20 592.80,705.20 607.20,705.20 607.20,703.20 603.20,703.20"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="607.20,696.80 607.20,694.80 605.20,692.80 603.20,692.80 603.31,694.02 603.64,695.02 604.20,695.80 604.98,696.36 605.98,696.69"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="596.80,692.80 594.80,692.80 592.80,694.80 592.80,696.80 594.02,696.69 595.02,696.36 595.80,695.80 596.36,695.02 596.69,694.02"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="798.40,307.20 798.05,304.75 797.00,303.00 795.25,301.95 792.80,301.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="798.40,307.20 798.95,303.35 800.60,300.60 803.35,298.95 807.20,298.40"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="807.20,301.60 804.75,301.95 803.00,303.00 802.88,303.20"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="807.20,301.60 792.80,301.60"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="802.88,303.20 801.95,304.75 801.60,307.20"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="792.80,298.40 807.20,298.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="792.80,298.40 796.65,298.95 796.80,299.04"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="796.80,299.04 799.40,300.60 801.05,303.35 801.60,307.20"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="803.20,305.20 796.80,305.20" outlineShape="803.20,307.20 796.80,307.20 792.80,303.20 792.80,305.20 794.80,307.20 796.80,307.20 792.80,303.20 807.20,303.20 805.98,303.31 804.98,303.64 804.20,304.20 803.64,304.98 803.31,305.98"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="805.20,296.80 805.20,303.20" outlineShape="807.20,296.80 807.20,303.20 803.20,307.20 805.20,307.20 807.20,305.20 807.20,303.20 803.20,307.20 803.20,296.80"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="794.80,303.20 794.80,296.80" outlineShape="792.80,303.20 792.80,296.80 796.80,296.80 796.80,307.20 796.69,305.98 796.36,304.98 795.80,304.20 795.02,303.64 794.02,303.31"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="792.80,303.20 792.80,305.20 794.80,307.20 796.80,307.20 796.69,305.98 796.36,304.98 795.80,304.20 795.02,303.64 794.02,303.31"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="803.20,307.20 805.20,307.20 807.20,305.20 807.20,303.20 805.98,303.31 804.98,303.64 804.20,304.20 803.64,304.98 803.31,305.98"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="803.20,296.80 807.20,296.80 807.20,294.80 792.80,294.80 792.80,296.80 796.80,296.80"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="798.40,510.40 798.08,507.95 797.30,506.52"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="798.40,510.40 798.40,489.60"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="798.40,510.40 798.92,505.15 799.07,504.79"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="797.30,506.52 797.12,506.20 795.53,505.15 793.30,504.80"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="799.07,504.79 800.47,501.40 803.07,499.15 806.70,498.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="806.70,504.80 804.47,505.15 802.88,506.20 802.77,506.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="806.70,504.80 793.30,504.80"/>
        <lane id=":C1_4_1" index="1" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="806.70,501.60 793.30,501.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="8.58" length="3.50" width="3.20" shape="806.70,501.60 803.27,500.89"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="802.77,506.40 801.92,507.95 801.60,510.40"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="8.58" length="12.98" width="3.20" shape="803.27,500.89 803.07,500.85 800.48,498.60 798.92,494.85 798.40,489.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="801.60,489.60 801.92,492.05 802.70,493.48"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="801.60,489.60 801.60,510.40"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="801.60,489.60 801.08,494.85 800.93,495.21"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="802.70,493.48 802.88,493.80 804.47,494.85 806.70,495.20"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="800.93,495.21 799.53,498.60 796.93,500.85 793.30,501.60"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="793.30,495.20 795.53,494.85 797.12,493.80 797.23,493.60"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="793.30,495.20 806.70,495.20"/>
        <lane id=":C1_11_1" index="1" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="793.30,498.40 806.70,498.40"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="8.58" length="3.50" width="3.20" shape="793.30,498.40 796.73,499.11"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="797.23,493.60 798.08,492.05 798.40,489.60"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" disallow="pedestrian" speed="8.58" length="12.98" width="3.20" shape="796.73,499.11 796.93,499.15 799.52,501.40 801.08,505.15 801.60,510.40"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="803.20,508.40 796.80,508.40" outlineShape="803.20,510.40 796.80,510.40 793.30,506.40 793.30,508.90 794.80,510.40 796.80,510.40 793.30,506.40 806.70,506.40 805.63,506.51 804.76,506.84 804.08,507.40 803.59,508.18 803.30,509.18"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="804.70,493.60 804.70,506.40" outlineShape="806.70,493.60 806.70,506.40 805.63,506.51 804.76,506.84 804.08,507.40 803.59,508.18 803.46,508.62 802.70,506.40 802.70,493.60 803.46,491.38 803.59,491.82 804.08,492.60 804.76,493.16 805.63,493.49"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="796.80,491.60 803.20,491.60" outlineShape="796.80,489.60 803.20,489.60 806.70,493.60 806.70,491.10 805.20,489.60 803.20,489.60 806.70,493.60 793.30,493.60 794.37,493.49 795.24,493.16 795.92,492.60 796.41,491.82 796.70,490.82"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="795.30,506.40 795.30,493.60" outlineShape="793.30,506.40 793.30,493.60 794.37,493.49 795.24,493.16 795.92,492.60 796.41,491.82 796.54,491.38 797.30,493.60 797.30,506.40 796.54,508.62 796.41,508.18 795.92,507.40 795.24,506.84 794.37,506.51"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="793.30,506.40 793.30,508.90 794.80,510.40 796.80,510.40 796.70,509.18 796.41,508.18 795.92,507.40 795.24,506.84 794.37,506.51"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="803.20,510.40 805.20,510.40 806.70,508.90 806.70,506.40 805.63,506.51 804.76,506.84 804.08,507.40 803.59,508.18 803.30,509.18"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="806.70,493.60 806.70,491.10 805.20,489.60 803.20,489.60 803.30,490.82 803.59,491.82 804.08,492.60 804.76,493.16 805.63,493.49"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="796.80,489.60 794.80,489.60 793.30,491.10 793.30,493.60 794.37,493.49 795.24,493.16 795.92,492.60 796.41,491.82 796.70,490.82"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="807.20,701.60 792.80,701.60"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="807.20,701.60 803.35,701.05 803.20,700.96"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="803.20,700.96 800.60,699.40 798.95,696.65 798.40,692.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="801.60,692.80 801.95,695.25 803.00,697.00 804.75,698.05 807.20,698.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="801.60,692.80 801.05,696.65 799.40,699.40 796.65,701.05 792.80,701.60"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="792.80,698.40 795.25,698.05 797.00,697.00 797.12,696.80"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="792.80,698.40 807.20,698.40"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="797.12,696.80 798.05,695.25 798.40,692.80"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="805.20,696.80 805.20,703.20" outlineShape="807.20,696.80 807.20,703.20 803.20,703.20 803.20,692.80 803.31,694.02 803.64,695.02 804.20,695.80 804.98,696.36 805.98,696.69"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="796.80,694.80 803.20,694.80" outlineShape="796.80,692.80 803.20,692.80 807.20,696.80 807.20,694.80 805.20,692.80 803.20,692.80 807.20,696.80 792.80,696.80 794.02,696.69 795.02,696.36 795.80,695.80 796.36,695.02 796.69,694.02"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="794.80,703.20 794.80,696.80" outlineShape="792.80,703.20 792.80,696.80 796.80,692.80 794.80,692.80 792.80,694.80 792.80,696.80 796.80,692.80 796.80,703.20"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="796.80,703.20 792.80,703.20 792.80,705.20 807.20,705.20 807.20,703.20 803.20,703.20"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="807.20,696.80 807.20,694.80 805.20,692.80 803.20,692.80 803.31,694.02 803.64,695.02 804.20,695.80 804.98,696.36 805.98,696.69"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="796.80,692.80 794.80,692.80 792.80,694.80 792.80,696.80 794.02,696.69 795.02,696.36 795.80,695.80 796.36,695.02 796.69,694.02"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="998.40,305.20 998.17,303.62 997.50,302.50 996.37,301.83 994.80,301.60"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="994.80,298.40 997.77,298.82 999.90,300.10 1001.17,302.22 1001.60,305.20"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1003.20,303.20 996.80,303.20" outlineShape="1003.20,305.20 996.80,305.20 994.80,303.20 994.80,305.20 996.75,305.20 996.80,301.20 1003.20,301.20 1004.64,301.20 1004.04,299.42 1002.60,297.40 1000.58,295.96 997.98,295.09 994.80,294.80 994.80,296.80 997.37,297.03 999.47,297.73 1001.10,298.90 1002.27,300.53 1002.97,302.63"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="994.80,303.20 994.80,305.20 996.80,305.20 996.74,304.59 996.58,304.09 996.30,303.70 995.91,303.42 995.41,303.26"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="1003.20,305.20 1005.20,305.20 1004.91,302.02 1004.04,299.42 1002.60,297.40 1000.58,295.96 997.98,295.09 994.80,294.80 994.80,296.80 997.37,297.03 999.47,297.73 1001.10,298.90 1002.27,300.53 1002.97,302.63"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="998.40,510.40 998.08,507.95 997.30,506.52"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="998.40,510.40 998.40,489.60"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian bicycle" speed="8.61" length="5.73" width="3.50" shape="998.40,510.40 998.92,505.08 999.07,504.72"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="997.30,506.52 997.12,506.20 995.53,505.15 993.30,504.80"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian bicycle" speed="8.61" length="10.87" width="3.50" shape="999.07,504.72 1000.47,501.29 1003.07,499.01 1006.70,498.25"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="3.85" width="3.20" shape="1006.70,505.25 1004.47,505.57 1003.10,506.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="13.40" width="3.20" shape="1006.70,505.25 993.30,504.80"/>
        <lane id=":D1_4_1" index="1" disallow="pedestrian bicycle" speed="15.28" length="13.40" width="3.20" shape="1006.70,501.75 993.30,501.60"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian bicycle" speed="8.64" length="3.71" width="3.20" shape="1006.70,501.75 1003.07,500.99"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="4.41" width="3.20" shape="1003.10,506.40 1002.88,506.54 1001.92,508.15 1001.60,510.40"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian bicycle" speed="8.64" length="12.90" width="3.20" shape="1003.07,500.99 1000.48,498.71 998.92,494.92 998.40,489.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian bicycle" speed="6.26" length="3.80" width="3.50" shape="1001.60,489.60 1001.92,491.85 1002.70,493.17"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="1001.60,489.60 1001.60,510.40"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="1001.60,489.60 1001.08,494.85 1000.93,495.21"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" disallow="pedestrian bicycle" speed="6.26" length="4.46" width="3.50" shape="1002.70,493.17 1002.88,493.46 1004.47,494.43 1006.70,494.75"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="1000.93,495.21 999.53,498.60 996.93,500.85 993.30,501.60"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="993.30,495.20 995.53,494.85 997.12,493.80 997.23,493.60"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="13.40" width="3.50" shape="993.30,495.20 1006.70,494.75"/>
        <lane id=":D1_11_1" index="1" disallow="pedestrian bicycle" speed="15.28" length="13.40" width="3.50" shape="993.30,498.40 1006.70,498.25"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian" speed="8.58" length="3.55" width="3.20" shape="993.30,498.40 996.78,499.12"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="997.23,493.60 998.08,492.05 998.40,489.60"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" disallow="pedestrian" speed="8.58" length="12.92" width="3.20" shape="996.78,499.12 996.93,499.15 999.52,501.40 1001.08,505.15 1001.60,510.40"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1003.20,508.40 996.80,508.40" outlineShape="1003.20,510.40 996.80,510.40 996.70,509.18 996.41,508.18 995.92,507.40 995.24,506.84 994.71,506.64 996.80,506.40 1003.20,506.40 1005.44,507.15 1004.76,507.38 1004.08,507.85 1003.59,508.51 1003.30,509.36"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1TE TED1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="1004.70,493.00 1004.70,507.00" outlineShape="1006.70,493.00 1006.70,507.00 1005.63,507.09 1004.76,507.38 1004.08,507.85 1003.59,508.51 1003.35,509.22 1002.70,507.00 1002.70,493.00 1003.35,490.78 1003.59,491.49 1004.08,492.15 1004.76,492.62 1005.63,492.91"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="996.80,491.60 1003.20,491.60" outlineShape="996.80,489.60 1003.20,489.60 1003.30,490.64 1003.59,491.49 1004.08,492.15 1004.76,492.62 1005.44,492.85 1003.20,493.60 996.80,493.60 994.71,493.36 995.24,493.16 995.92,492.60 996.41,491.82 996.70,490.82"/>
    </edge>
    <edge id=":D1_c3" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="995.30,506.40 995.30,493.60" outlineShape="993.30,506.40 993.30,493.60 994.37,493.49 995.24,493.16 995.92,492.60 996.41,491.82 996.54,491.38 997.30,493.60 997.30,506.40 996.54,508.62 996.41,508.18 995.92,507.40 995.24,506.84 994.37,506.51"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="993.30,506.40 993.30,508.90 994.80,510.40 996.80,510.40 996.70,509.18 996.41,508.18 995.92,507.40 995.24,506.84 994.37,506.51"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.57" width="4.00" shape="1003.20,510.40 1005.20,510.40 1006.70,507.00 1005.63,507.09 1004.76,507.38 1004.08,507.85 1003.59,508.51 1003.30,509.36"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.57" width="4.00" shape="1006.70,493.00 1005.20,489.60 1003.20,489.60 1003.30,490.64 1003.59,491.49 1004.08,492.15 1004.76,492.62 1005.63,492.91"/>
    </edge>
    <edge id=":D1_w3" function="walkingarea">
        <lane id=":D1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="996.80,489.60 994.80,489.60 993.30,491.10 993.30,493.60 994.37,493.49 995.24,493.16 995.92,492.60 996.41,491.82 996.70,490.82"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="1001.60,694.80 1001.17,697.77 999.90,699.90 997.77,701.18 994.80,701.60"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="994.80,698.40 996.37,698.17 997.50,697.50 998.17,696.38 998.40,694.80"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="996.80,696.80 1003.20,696.80" outlineShape="996.80,694.80 1003.20,694.80 1004.64,698.80 1004.91,697.98 1005.20,694.80 1003.20,694.80 1003.20,698.80 996.80,698.80 994.80,696.80 995.41,696.74 995.91,696.58 996.30,696.30 996.58,695.91 996.74,695.41"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="994.80,703.20 994.80,705.20 997.98,704.91 1000.58,704.04 1002.60,702.60 1004.04,700.58 1004.91,697.98 1005.20,694.80 1003.20,694.80 1002.97,697.37 1002.27,699.47 1001.10,701.10 999.47,702.27 997.37,702.97"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="996.80,694.80 994.80,694.80 994.80,696.80 995.41,696.74 995.91,696.58 996.30,696.30 996.58,695.91 996.74,695.41"/>
    </edge>
    <edge id=":IE_D_0" function="internal">
        <lane id=":IE_D_0_0" index="0" disallow="pedestrian moped bicycle" speed="25.00" length="27.78" width="3.50" shape="1388.25,628.05 1387.72,620.24 1386.45,612.45 1384.93,605.62 1383.66,600.72"/>
    </edge>
    <edge id=":IE_D_1" function="internal">
        <lane id=":IE_D_1_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="27.56" width="3.50" shape="1388.25,628.05 1388.25,600.49"/>
        <lane id=":IE_D_1_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="27.56" width="3.50" shape="1391.75,628.05 1391.75,600.49"/>
    </edge>
    <edge id=":IE_M_0" function="internal">
        <lane id=":IE_M_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="27.56" width="3.50" shape="1388.25,399.51 1388.25,371.95"/>
        <lane id=":IE_M_0_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="27.56" width="3.50" shape="1391.75,399.51 1391.75,371.95"/>
    </edge>
    <edge id=":IE_M_2" function="internal">
        <lane id=":IE_M_2_0" index="0" disallow="pedestrian moped bicycle" speed="25.00" length="27.78" width="3.50" shape="1383.66,399.28 1384.93,394.38 1386.45,387.55 1387.72,379.76 1388.25,371.95"/>
    </edge>
    <edge id=":IW_D_0" function="internal">
        <lane id=":IW_D_0_0" index="0" disallow="pedestrian moped bicycle" speed="25.00" length="27.78" width="3.50" shape="11.75,371.95 12.28,379.76 13.55,387.55 15.07,394.38 16.34,399.28"/>
    </edge>
    <edge id=":IW_D_1" function="internal">
        <lane id=":IW_D_1_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="27.56" width="3.50" shape="11.75,371.95 11.75,399.51"/>
        <lane id=":IW_D_1_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="27.56" width="3.50" shape="8.25,371.95 8.25,399.51"/>
    </edge>
    <edge id=":IW_M_0" function="internal">
        <lane id=":IW_M_0_0" index="0" disallow="pedestrian moped bicycle" speed="25.00" length="27.78" width="3.50" shape="16.34,600.72 15.07,605.62 13.55,612.45 12.28,620.24 11.75,628.05"/>
    </edge>
    <edge id=":IW_M_1" function="internal">
        <lane id=":IW_M_1_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="27.56" width="3.50" shape="11.75,600.49 11.75,628.05"/>
        <lane id=":IW_M_1_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="27.56" width="3.50" shape="8.25,600.49 8.25,628.05"/>
    </edge>
    <edge id=":OE_D_0" function="internal">
        <lane id=":OE_D_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="29.35" width="3.50" shape="1401.75,272.34 1401.75,301.69"/>
        <lane id=":OE_D_0_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="29.35" width="3.50" shape="1398.25,272.34 1398.25,301.69"/>
    </edge>
    <edge id=":OE_D_2" function="internal">
        <lane id=":OE_D_2_0" index="0" disallow="pedestrian moped bicycle" speed="25.00" length="29.54" width="3.50" shape="1398.25,272.34 1397.72,280.43 1396.46,288.84 1394.97,296.29 1393.77,301.49"/>
    </edge>
    <edge id=":OE_M_0" function="internal">
        <lane id=":OE_M_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="29.35" width="3.50" shape="1401.75,698.31 1401.75,727.66"/>
        <lane id=":OE_M_0_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="29.35" width="3.50" shape="1398.25,698.31 1398.25,727.66"/>
    </edge>
    <edge id=":OE_M_2" function="internal">
        <lane id=":OE_M_2_0" index="0" disallow="pedestrian moped bicycle" speed="25.00" length="29.54" width="3.50" shape="1393.77,698.51 1394.97,703.71 1396.46,711.16 1397.72,719.57 1398.25,727.66"/>
    </edge>
    <edge id=":OW_D_0" function="internal">
        <lane id=":OW_D_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="29.35" width="3.50" shape="-1.75,727.66 -1.75,698.31"/>
        <lane id=":OW_D_0_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="29.35" width="3.50" shape="1.75,727.66 1.75,698.31"/>
    </edge>
    <edge id=":OW_D_2" function="internal">
        <lane id=":OW_D_2_0" index="0" disallow="pedestrian moped bicycle" speed="25.00" length="29.54" width="3.50" shape="1.75,727.66 2.28,719.57 3.54,711.16 5.03,703.71 6.23,698.51"/>
    </edge>
    <edge id=":OW_M_0" function="internal">
        <lane id=":OW_M_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="29.35" width="3.50" shape="-1.75,301.69 -1.75,272.34"/>
        <lane id=":OW_M_0_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="29.35" width="3.50" shape="1.75,301.69 1.75,272.34"/>
    </edge>
    <edge id=":OW_M_2" function="internal">
        <lane id=":OW_M_2_0" index="0" disallow="pedestrian moped bicycle" speed="25.00" length="29.54" width="3.50" shape="6.23,301.49 5.03,296.29 3.54,288.84 2.28,280.43 1.75,272.34"/>
    </edge>
    <edge id=":TE_0" function="internal">
        <lane id=":TE_0_0" index="0" disallow="pedestrian moped bicycle" speed="6.26" length="14.77" width="3.50" shape="1263.32,502.44 1258.11,501.89 1255.79,502.67 1256.36,504.78 1259.82,508.23"/>
    </edge>
    <edge id=":TE_1" function="internal">
        <lane id=":TE_1_0" index="0" disallow="pedestrian moped bicycle" speed="19.45" length="12.19" width="3.50" shape="1263.32,502.44 1260.27,502.50 1257.89,503.51 1255.30,504.68 1251.63,505.25"/>
    </edge>
    <edge id=":TE_2" function="internal">
        <lane id=":TE_2_0" index="0" disallow="pedestrian moped bicycle" speed="4.16" length="3.59" width="3.50" shape="1263.32,502.44 1262.42,501.60 1262.12,500.00 1262.25,499.29"/>
    </edge>
    <edge id=":TE_8" function="internal">
        <lane id=":TE_8_0" index="0" disallow="pedestrian moped bicycle" speed="4.16" length="2.14" width="3.50" shape="1262.25,499.29 1262.42,498.40 1263.32,497.56"/>
    </edge>
    <edge id=":TE_3" function="internal">
        <lane id=":TE_3_0" index="0" disallow="pedestrian moped bicycle" speed="6.26" length="14.77" width="3.50" shape="1259.82,491.77 1256.36,495.22 1255.79,497.33 1258.11,498.11 1263.32,497.56"/>
    </edge>
    <edge id=":TE_4" function="internal">
        <lane id=":TE_4_0" index="0" disallow="pedestrian moped bicycle" speed="8.80" length="19.63" width="3.50" shape="1259.82,491.77 1256.14,495.89 1254.91,500.00 1256.14,504.11 1259.82,508.23"/>
    </edge>
    <edge id=":TE_5" function="internal">
        <lane id=":TE_5_0" index="0" disallow="pedestrian moped bicycle" speed="13.36" length="13.76" width="3.50" shape="1259.82,491.77 1257.83,494.69 1256.71,497.97 1255.09,500.64 1251.63,501.75"/>
    </edge>
    <edge id=":TE_6" function="internal">
        <lane id=":TE_6_0" index="0" disallow="pedestrian moped bicycle" speed="19.45" length="12.19" width="3.50" shape="1251.63,494.75 1255.30,495.32 1257.89,496.49 1260.27,497.50 1263.32,497.56"/>
    </edge>
    <edge id=":TE_7" function="internal">
        <lane id=":TE_7_0" index="0" disallow="pedestrian moped bicycle" speed="13.36" length="4.41" width="3.50" shape="1251.63,498.25 1255.09,499.36 1255.49,500.02"/>
    </edge>
    <edge id=":TE_9" function="internal">
        <lane id=":TE_9_0" index="0" disallow="pedestrian moped bicycle" speed="13.36" length="9.35" width="3.50" shape="1255.49,500.02 1256.71,502.03 1257.83,505.31 1259.82,508.23"/>
    </edge>
    <edge id=":TW_0" function="internal">
        <lane id=":TW_0_0" index="0" disallow="pedestrian moped bicycle" speed="19.45" length="12.19" width="3.50" shape="148.37,505.25 144.70,504.68 142.11,503.51 139.73,502.50 136.68,502.44"/>
    </edge>
    <edge id=":TW_1" function="internal">
        <lane id=":TW_1_0" index="0" disallow="pedestrian moped bicycle" speed="13.36" length="4.41" width="3.50" shape="148.37,501.75 144.91,500.64 144.51,499.98"/>
    </edge>
    <edge id=":TW_8" function="internal">
        <lane id=":TW_8_0" index="0" disallow="pedestrian moped bicycle" speed="13.36" length="9.35" width="3.50" shape="144.51,499.98 143.29,497.97 142.17,494.69 140.18,491.77"/>
    </edge>
    <edge id=":TW_2" function="internal">
        <lane id=":TW_2_0" index="0" disallow="pedestrian moped bicycle" speed="6.26" length="14.77" width="3.50" shape="136.68,497.56 141.89,498.11 144.21,497.33 143.64,495.22 140.18,491.77"/>
    </edge>
    <edge id=":TW_3" function="internal">
        <lane id=":TW_3_0" index="0" disallow="pedestrian moped bicycle" speed="19.45" length="12.19" width="3.50" shape="136.68,497.56 139.73,497.50 142.11,496.49 144.70,495.32 148.37,494.75"/>
    </edge>
    <edge id=":TW_4" function="internal">
        <lane id=":TW_4_0" index="0" disallow="pedestrian moped bicycle" speed="4.16" length="3.59" width="3.50" shape="136.68,497.56 137.58,498.40 137.88,500.00 137.75,500.71"/>
    </edge>
    <edge id=":TW_9" function="internal">
        <lane id=":TW_9_0" index="0" disallow="pedestrian moped bicycle" speed="4.16" length="2.14" width="3.50" shape="137.75,500.71 137.58,501.60 136.68,502.44"/>
    </edge>
    <edge id=":TW_5" function="internal">
        <lane id=":TW_5_0" index="0" disallow="pedestrian moped bicycle" speed="6.26" length="14.77" width="3.50" shape="140.18,508.23 143.64,504.78 144.21,502.67 141.89,501.89 136.68,502.44"/>
    </edge>
    <edge id=":TW_6" function="internal">
        <lane id=":TW_6_0" index="0" disallow="pedestrian moped bicycle" speed="8.80" length="19.63" width="3.50" shape="140.18,508.23 143.86,504.11 145.09,500.00 143.86,495.89 140.18,491.77"/>
    </edge>
    <edge id=":TW_7" function="internal">
        <lane id=":TW_7_0" index="0" disallow="pedestrian moped bicycle" speed="13.36" length="13.76" width="3.50" shape="140.18,508.23 142.17,505.31 143.29,502.03 144.91,499.36 148.37,498.25"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="3" type="local">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="183.90" width="2.00" shape="404.20,305.20 404.20,489.10"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="183.90" width="3.20" shape="401.60,305.20 401.60,489.10"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="3" type="local">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="405.20,295.80 592.80,295.80"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" width="3.20" shape="405.20,298.40 592.80,298.40"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="3" type="local">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="183.90" width="2.00" shape="395.80,489.10 395.80,305.20"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="183.90" width="3.20" shape="398.40,489.10 398.40,305.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="3" type="local">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="183.90" width="2.00" shape="404.20,510.90 404.20,694.80"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="183.90" width="3.20" shape="401.60,510.90 401.60,694.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="5" type="avenue2">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="186.10" width="2.50" shape="407.20,492.35 593.30,492.35"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="186.10" width="3.20" shape="407.20,495.20 593.30,495.20"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.89" length="186.10" width="3.20" shape="407.20,498.40 593.30,498.40"/>
    </edge>
    <edge id="A1TW" from="A1" to="TW" priority="4" type="connector">
        <lane id="A1TW_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="244.43" width="3.50" shape="392.80,505.25 148.37,505.25"/>
        <lane id="A1TW_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="244.43" width="3.50" shape="392.80,501.75 148.37,501.75"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="3" type="local">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="183.90" width="2.00" shape="395.80,694.80 395.80,510.90"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="183.90" width="3.20" shape="398.40,694.80 398.40,510.90"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="3" type="local">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="405.20,695.80 592.80,695.80"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" width="3.20" shape="405.20,698.40 592.80,698.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="3" type="local">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="592.80,304.20 405.20,304.20"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" width="3.20" shape="592.80,301.60 405.20,301.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="3" type="local">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="182.40" width="2.00" shape="604.20,307.20 604.20,489.60"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="182.40" width="3.20" shape="601.60,307.20 601.60,489.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="3" type="local">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="607.20,295.80 792.80,295.80"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" width="3.20" shape="607.20,298.40 792.80,298.40"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="5" type="avenue2">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="186.10" width="2.50" shape="593.30,507.65 407.20,507.65"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="186.10" width="3.20" shape="593.30,504.80 407.20,504.80"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.89" length="186.10" width="3.20" shape="593.30,501.60 407.20,501.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="3" type="local">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="182.40" width="2.00" shape="595.80,489.60 595.80,307.20"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="182.40" width="3.20" shape="598.40,489.60 598.40,307.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="3" type="local">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="182.40" width="2.00" shape="604.20,510.40 604.20,692.80"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="182.40" width="3.20" shape="601.60,510.40 601.60,692.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="5" type="avenue2">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="186.60" width="2.50" shape="606.70,492.35 793.30,492.35"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="186.60" width="3.20" shape="606.70,495.20 793.30,495.20"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.89" length="186.60" width="3.20" shape="606.70,498.40 793.30,498.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="3" type="local">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="592.80,704.20 405.20,704.20"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" width="3.20" shape="592.80,701.60 405.20,701.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="3" type="local">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="182.40" width="2.00" shape="595.80,692.80 595.80,510.40"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="182.40" width="3.20" shape="598.40,692.80 598.40,510.40"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="3" type="local">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="607.20,695.80 792.80,695.80"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" width="3.20" shape="607.20,698.40 792.80,698.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="3" type="local">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="792.80,304.20 607.20,304.20"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" width="3.20" shape="792.80,301.60 607.20,301.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="3" type="local">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="182.40" width="2.00" shape="804.20,307.20 804.20,489.60"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="182.40" width="3.20" shape="801.60,307.20 801.60,489.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="3" type="local">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="807.20,295.80 994.80,295.80"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" width="3.20" shape="807.20,298.40 994.80,298.40"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="5" type="avenue2">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="186.60" width="2.50" shape="793.30,507.65 606.70,507.65"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="186.60" width="3.20" shape="793.30,504.80 606.70,504.80"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.89" length="186.60" width="3.20" shape="793.30,501.60 606.70,501.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="3" type="local">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="182.40" width="2.00" shape="795.80,489.60 795.80,307.20"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="182.40" width="3.20" shape="798.40,489.60 798.40,307.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="3" type="local">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="182.40" width="2.00" shape="804.20,510.40 804.20,692.80"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="182.40" width="3.20" shape="801.60,510.40 801.60,692.80"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="5" type="avenue2">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="186.60" width="2.50" shape="806.70,492.35 993.30,492.35"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="186.60" width="3.20" shape="806.70,495.20 993.30,495.20"/>
        <lane id="C1D1_2" index="2" disallow="pedestrian" speed="13.89" length="186.60" width="3.20" shape="806.70,498.40 993.30,498.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="3" type="local">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="792.80,704.20 607.20,704.20"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" width="3.20" shape="792.80,701.60 607.20,701.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="3" type="local">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="182.40" width="2.00" shape="795.80,692.80 795.80,510.40"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="182.40" width="3.20" shape="798.40,692.80 798.40,510.40"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="3" type="local">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="807.20,695.80 994.80,695.80"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" width="3.20" shape="807.20,698.40 994.80,698.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="3" type="local">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="994.80,304.20 807.20,304.20"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" width="3.20" shape="994.80,301.60 807.20,301.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="3" type="local">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="184.40" width="2.00" shape="1004.20,305.20 1004.20,489.60"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="184.40" width="3.20" shape="1001.60,305.20 1001.60,489.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="5" type="avenue2">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="186.60" width="2.50" shape="993.30,507.65 806.70,507.65"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="186.60" width="3.20" shape="993.30,504.80 806.70,504.80"/>
        <lane id="D1C1_2" index="2" disallow="pedestrian" speed="13.89" length="186.60" width="3.20" shape="993.30,501.60 806.70,501.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="3" type="local">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="184.40" width="2.00" shape="995.80,489.60 995.80,305.20"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="184.40" width="3.20" shape="998.40,489.60 998.40,305.20"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="3" type="local">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="184.40" width="2.00" shape="1004.20,510.40 1004.20,694.80"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.89" length="184.40" width="3.20" shape="1001.60,510.40 1001.60,694.80"/>
    </edge>
    <edge id="D1TE" from="D1" to="TE" priority="4" type="connector">
        <lane id="D1TE_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="244.93" width="3.50" shape="1006.70,494.75 1251.63,494.75"/>
        <lane id="D1TE_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="244.93" width="3.50" shape="1006.70,498.25 1251.63,498.25"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="3" type="local">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="994.80,704.20 807.20,704.20"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" width="3.20" shape="994.80,701.60 807.20,701.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="3" type="local">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="184.40" width="2.00" shape="995.80,694.80 995.80,510.40"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.89" length="184.40" width="3.20" shape="998.40,694.80 998.40,510.40"/>
    </edge>
    <edge id="IE" from="IE_D" to="IE_M" priority="10" type="motorway2" spreadType="center">
        <lane id="IE_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="200.99" width="3.50" shape="1388.25,600.49 1388.25,399.51"/>
        <lane id="IE_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="200.99" width="3.50" shape="1391.75,600.49 1391.75,399.51"/>
    </edge>
    <edge id="IE_DTE" from="IE_D" to="TE" priority="8" type="ramp" spreadType="center" shape="1390.00,650.00 1389.03,629.10 1386.11,609.72 1381.25,591.88 1374.44,575.56 1365.69,560.76 1355.00,547.50 1342.36,535.76 1327.78,525.56 1311.25,516.88 1292.78,509.72 1272.36,504.10 1250.00,500.00">
        <lane id="IE_DTE_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="164.97" width="3.50" shape="1383.66,600.72 1381.25,591.88 1374.44,575.56 1365.69,560.76 1355.00,547.50 1342.36,535.76 1327.78,525.56 1311.25,516.88 1292.78,509.72 1272.36,504.10 1263.32,502.44"/>
    </edge>
    <edge id="IN" from="IW_M" to="IE_D" priority="10" type="motorway2" spreadType="center" shape="10.00,650.00 10.00,850.00 12.13,874.31 18.44,897.88 28.76,920.00 42.75,939.99 60.01,957.25 80.00,971.24 102.12,981.56 125.69,987.87 150.00,990.00 1250.00,990.00 1274.31,987.87 1297.88,981.56 1320.00,971.24 1339.99,957.25 1357.25,939.99 1371.24,920.00 1381.56,897.88 1387.87,874.31 1390.00,850.00 1390.00,650.00">
        <lane id="IN_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="1983.16" width="3.50" shape="11.75,628.05 11.75,849.92 13.86,874.01 20.09,897.28 30.28,919.12 44.10,938.86 61.14,955.90 80.88,969.72 102.72,979.91 125.99,986.14 150.08,988.25 1249.92,988.25 1274.01,986.14 1297.28,979.91 1319.12,969.72 1338.86,955.90 1355.90,938.86 1369.72,919.12 1379.91,897.28 1386.14,874.01 1388.25,849.92 1388.25,628.05"/>
        <lane id="IN_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="1983.16" width="3.50" shape="8.25,628.05 8.25,850.08 10.40,874.61 16.79,898.48 27.24,920.88 41.40,941.12 58.88,958.60 79.12,972.76 101.52,983.21 125.39,989.60 149.92,991.75 1250.08,991.75 1274.61,989.60 1298.48,983.21 1320.88,972.76 1341.12,958.60 1358.60,941.12 1372.76,920.88 1383.21,898.48 1389.60,874.61 1391.75,850.08 1391.75,628.05"/>
    </edge>
    <edge id="IS" from="IE_M" to="IW_D" priority="10" type="motorway2" spreadType="center" shape="1390.00,350.00 1390.00,150.00 1387.87,125.69 1381.56,102.12 1371.24,80.00 1357.25,60.01 1339.99,42.75 1320.00,28.76 1297.88,18.44 1274.31,12.13 1250.00,10.00 150.00,10.00 125.69,12.13 102.12,18.44 80.00,28.76 60.01,42.75 42.75,60.01 28.76,80.00 18.44,102.12 12.13,125.69 10.00,150.00 10.00,350.00">
        <lane id="IS_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="1983.16" width="3.50" shape="1388.25,371.95 1388.25,150.08 1386.14,125.99 1379.91,102.72 1369.72,80.88 1355.90,61.14 1338.86,44.10 1319.12,30.28 1297.28,20.09 1274.01,13.86 1249.92,11.75 150.08,11.75 125.99,13.86 102.72,20.09 80.88,30.28 61.14,44.10 44.10,61.14 30.28,80.88 20.09,102.72 13.86,125.99 11.75,150.08 11.75,371.95"/>
        <lane id="IS_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="1983.16" width="3.50" shape="1391.75,371.95 1391.75,149.92 1389.60,125.39 1383.21,101.52 1372.76,79.12 1358.60,58.88 1341.12,41.40 1320.88,27.24 1298.48,16.79 1274.61,10.40 1250.08,8.25 149.92,8.25 125.39,10.40 101.52,16.79 79.12,27.24 58.88,41.40 41.40,58.88 27.24,79.12 16.79,101.52 10.40,125.39 8.25,149.92 8.25,371.95"/>
    </edge>
    <edge id="IW" from="IW_D" to="IW_M" priority="10" type="motorway2" spreadType="center">
        <lane id="IW_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="200.99" width="3.50" shape="11.75,399.51 11.75,600.49"/>
        <lane id="IW_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="200.99" width="3.50" shape="8.25,399.51 8.25,600.49"/>
    </edge>
    <edge id="IW_DTW" from="IW_D" to="TW" priority="8" type="ramp" spreadType="center" shape="10.00,350.00 10.97,370.90 13.89,390.28 18.75,408.12 25.56,424.44 34.31,439.24 45.00,452.50 57.64,464.24 72.22,474.44 88.75,483.12 107.22,490.28 127.64,495.90 150.00,500.00">
        <lane id="IW_DTW_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="164.97" width="3.50" shape="16.34,399.28 18.75,408.12 25.56,424.44 34.31,439.24 45.00,452.50 57.64,464.24 72.22,474.44 88.75,483.12 107.22,490.28 127.64,495.90 136.68,497.56"/>
    </edge>
    <edge id="OE" from="OE_D" to="OE_M" priority="10" type="motorway2" spreadType="center">
        <lane id="OE_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="396.62" width="3.50" shape="1401.75,301.69 1401.75,698.31"/>
        <lane id="OE_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="396.62" width="3.50" shape="1398.25,301.69 1398.25,698.31"/>
    </edge>
    <edge id="OE_DTE" from="OE_D" to="TE" priority="8" type="ramp" spreadType="center" shape="1400.00,250.00 1398.96,271.60 1395.83,293.06 1390.62,314.38 1383.33,335.56 1373.96,356.60 1362.50,377.50 1348.96,398.26 1333.33,418.89 1315.62,439.38 1295.83,459.72 1273.96,479.93 1250.00,500.00">
        <lane id="OE_DTE_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="236.89" width="3.50" shape="1393.77,301.49 1390.62,314.38 1383.33,335.56 1373.96,356.60 1362.50,377.50 1348.96,398.26 1333.33,418.89 1315.62,439.38 1295.83,459.72 1273.96,479.93 1259.82,491.77"/>
    </edge>
    <edge id="ON" from="OE_M" to="OW_D" priority="10" type="motorway2" spreadType="center" shape="1400.00,750.00 1400.00,850.00 1397.72,876.05 1390.95,901.30 1379.90,925.00 1364.91,946.42 1346.42,964.91 1325.00,979.90 1301.30,990.95 1276.05,997.72 1250.00,1000.00 150.00,1000.00 123.95,997.72 98.70,990.95 75.00,979.90 53.58,964.91 35.09,946.42 20.10,925.00 9.05,901.30 2.28,876.05 0.00,850.00 0.00,750.00">
        <lane id="ON_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="1815.32" width="3.50" acceleration="1" shape="1401.75,727.66 1401.75,850.08 1399.45,876.36 1392.60,901.90 1381.42,925.88 1366.26,947.55 1347.55,966.26 1325.88,981.42 1301.90,992.60 1276.36,999.45 1250.08,1001.75 149.92,1001.75 123.64,999.45 98.10,992.60 74.12,981.42 52.45,966.26 33.74,947.55 18.58,925.88 7.40,901.90 0.55,876.36 -1.75,850.08 -1.75,727.66"/>
        <lane id="ON_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="1815.32" width="3.50" shape="1398.25,727.66 1398.25,849.92 1395.99,875.74 1389.30,900.70 1378.38,924.12 1363.56,945.29 1345.29,963.56 1324.12,978.38 1300.70,989.30 1275.74,995.99 1249.92,998.25 150.08,998.25 124.26,995.99 99.30,989.30 75.88,978.38 54.71,963.56 36.44,945.29 21.62,924.12 10.70,900.70 4.01,875.74 1.75,849.92 1.75,727.66"/>
    </edge>
    <edge id="OS" from="OW_M" to="OE_D" priority="10" type="motorway2" spreadType="center" shape="0.00,250.00 0.00,150.00 2.28,123.95 9.05,98.70 20.10,75.00 35.09,53.58 53.58,35.09 75.00,20.10 98.70,9.05 123.95,2.28 150.00,0.00 1250.00,0.00 1276.05,2.28 1301.30,9.05 1325.00,20.10 1346.42,35.09 1364.91,53.58 1379.90,75.00 1390.95,98.70 1397.72,123.95 1400.00,150.00 1400.00,250.00">
        <lane id="OS_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="1815.32" width="3.50" acceleration="1" shape="-1.75,272.34 -1.75,149.92 0.55,123.64 7.40,98.10 18.58,74.12 33.74,52.45 52.45,33.74 74.12,18.58 98.10,7.40 123.64,0.55 149.92,-1.75 1250.08,-1.75 1276.36,0.55 1301.90,7.40 1325.88,18.58 1347.55,33.74 1366.26,52.45 1381.42,74.12 1392.60,98.10 1399.45,123.64 1401.75,149.92 1401.75,272.34"/>
        <lane id="OS_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="1815.32" width="3.50" shape="1.75,272.34 1.75,150.08 4.01,124.26 10.70,99.30 21.62,75.88 36.44,54.71 54.71,36.44 75.88,21.62 99.30,10.70 124.26,4.01 150.08,1.75 1249.92,1.75 1275.74,4.01 1300.70,10.70 1324.12,21.62 1345.29,36.44 1363.56,54.71 1378.38,75.88 1389.30,99.30 1395.99,124.26 1398.25,150.08 1398.25,272.34"/>
    </edge>
    <edge id="OW" from="OW_D" to="OW_M" priority="10" type="motorway2" spreadType="center">
        <lane id="OW_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="396.62" width="3.50" shape="-1.75,698.31 -1.75,301.69"/>
        <lane id="OW_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="396.62" width="3.50" shape="1.75,698.31 1.75,301.69"/>
    </edge>
    <edge id="OW_DTW" from="OW_D" to="TW" priority="8" type="ramp" spreadType="center" shape="0.00,750.00 1.04,728.40 4.17,706.94 9.38,685.62 16.67,664.44 26.04,643.40 37.50,622.50 51.04,601.74 66.67,581.11 84.38,560.62 104.17,540.28 126.04,520.07 150.00,500.00">
        <lane id="OW_DTW_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="236.89" width="3.50" shape="6.23,698.51 9.38,685.62 16.67,664.44 26.04,643.40 37.50,622.50 51.04,601.74 66.67,581.11 84.38,560.62 104.17,540.28 126.04,520.07 140.18,508.23"/>
    </edge>
    <edge id="TED1" from="TE" to="D1" priority="4" type="connector">
        <lane id="TED1_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="244.93" width="3.50" shape="1251.63,505.25 1006.70,505.25"/>
        <lane id="TED1_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="244.93" width="3.50" shape="1251.63,501.75 1006.70,501.75"/>
    </edge>
    <edge id="TEIE_M" from="TE" to="IE_M" priority="8" type="ramp" spreadType="center" shape="1250.00,500.00 1272.36,495.90 1292.78,490.28 1311.25,483.12 1327.78,474.44 1342.36,464.24 1355.00,452.50 1365.69,439.24 1374.44,424.44 1381.25,408.12 1386.11,390.28 1389.03,370.90 1390.00,350.00">
        <lane id="TEIE_M_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="164.97" width="3.50" shape="1263.32,497.56 1272.36,495.90 1292.78,490.28 1311.25,483.12 1327.78,474.44 1342.36,464.24 1355.00,452.50 1365.69,439.24 1374.44,424.44 1381.25,408.12 1383.66,399.28"/>
    </edge>
    <edge id="TEOE_M" from="TE" to="OE_M" priority="8" type="ramp" spreadType="center" shape="1250.00,500.00 1273.96,520.07 1295.83,540.28 1315.62,560.62 1333.33,581.11 1348.96,601.74 1362.50,622.50 1373.96,643.40 1383.33,664.44 1390.62,685.62 1395.83,706.94 1398.96,728.40 1400.00,750.00">
        <lane id="TEOE_M_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="236.89" width="3.50" shape="1259.82,508.23 1273.96,520.07 1295.83,540.28 1315.62,560.62 1333.33,581.11 1348.96,601.74 1362.50,622.50 1373.96,643.40 1383.33,664.44 1390.62,685.62 1393.77,698.51"/>
    </edge>
    <edge id="TWA1" from="TW" to="A1" priority="4" type="connector">
        <lane id="TWA1_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="244.43" width="3.50" shape="148.37,494.75 392.80,494.75"/>
        <lane id="TWA1_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="244.43" width="3.50" shape="148.37,498.25 392.80,498.25"/>
    </edge>
    <edge id="TWIW_M" from="TW" to="IW_M" priority="8" type="ramp" spreadType="center" shape="150.00,500.00 127.64,504.10 107.22,509.72 88.75,516.88 72.22,525.56 57.64,535.76 45.00,547.50 34.31,560.76 25.56,575.56 18.75,591.88 13.89,609.72 10.97,629.10 10.00,650.00">
        <lane id="TWIW_M_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="164.97" width="3.50" shape="136.68,502.44 127.64,504.10 107.22,509.72 88.75,516.88 72.22,525.56 57.64,535.76 45.00,547.50 34.31,560.76 25.56,575.56 18.75,591.88 16.34,600.72"/>
    </edge>
    <edge id="TWOW_M" from="TW" to="OW_M" priority="8" type="ramp" spreadType="center" shape="150.00,500.00 126.04,479.93 104.17,459.72 84.38,439.38 66.67,418.89 51.04,398.26 37.50,377.50 26.04,356.60 16.67,335.56 9.38,314.38 4.17,293.06 1.04,271.60 0.00,250.00">
        <lane id="TWOW_M_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="236.89" width="3.50" shape="140.18,491.77 126.04,479.93 104.17,459.72 84.38,439.38 66.67,418.89 51.04,398.26 37.50,377.50 26.04,356.60 16.67,335.56 9.38,314.38 6.23,301.49"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="36" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="4"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="36" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="4"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="36" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="4"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="36" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="4"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="TE" type="static" programID="0" offset="0">
        <phase duration="35" state="GGrrrrGg"/>
        <phase duration="5"  state="yyrrrryg"/>
        <phase duration="6"  state="rrGrrrrG"/>
        <phase duration="5"  state="rryrrrry"/>
        <phase duration="34" state="rrrGGGrr"/>
        <phase duration="5"  state="rrryyyrr"/>
    </tlLogic>
    <tlLogic id="TW" type="static" programID="0" offset="0">
        <phase duration="35" state="GgGGrrrr"/>
        <phase duration="5"  state="ygyyrrrr"/>
        <phase duration="6"  state="rGrrGrrr"/>
        <phase duration="5"  state="ryrryrrr"/>
        <phase duration="34" state="rrrrrGGG"/>
        <phase duration="5"  state="rrrrryyy"/>
    </tlLogic>

    <junction id="A0" type="priority" x="400.00" y="300.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 :A0_w1_0" intLanes=":A0_0_0 :A0_1_0 :A0_c0_0" shape="394.80,305.20 405.20,305.20 405.20,294.80 402.02,295.09 399.42,295.96 397.40,297.40 395.96,299.42 395.09,302.02">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="400.00" y="500.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 TWA1_0 TWA1_1 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w0_0" intLanes=":A1_14_0 :A1_1_0 :A1_15_0 :A1_16_0 :A1_4_0 :A1_4_1 :A1_17_0 :A1_18_0 :A1_8_0 :A1_19_0 :A1_20_0 :A1_11_0 :A1_11_1 :A1_21_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0" shape="394.80,510.90 405.20,510.90 405.42,509.79 405.70,509.40 406.09,509.12 406.59,508.96 407.20,508.90 407.20,491.10 406.09,490.88 405.70,490.60 405.42,490.21 405.26,489.71 405.20,489.10 394.80,489.10 394.58,491.27 394.30,492.02 393.91,492.57 393.41,492.89 392.80,493.00 392.80,507.00 393.91,507.43 394.30,507.98 394.58,508.73 394.74,509.71">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="400.00" y="700.00" incLanes="B2A2_0 B2A2_1 A1A2_0 A1A2_1 :A2_w1_0" intLanes=":A2_0_0 :A2_1_0 :A2_c0_0" shape="405.20,705.20 405.20,694.80 394.80,694.80 395.09,697.98 395.96,700.58 397.40,702.60 399.42,704.04 402.02,704.91">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="600.00" y="300.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_0_0 :B0_1_0 :B0_6_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="594.80,307.20 605.20,307.20 605.42,306.09 605.70,305.70 606.09,305.42 606.59,305.26 607.20,305.20 607.20,294.80 592.80,294.80 592.80,305.20 593.91,305.42 594.30,305.70 594.58,306.09 594.74,306.59">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="600.00" y="500.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 A1B1_0 A1B1_1 A1B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_14_0 :B1_1_0 :B1_15_0 :B1_16_0 :B1_4_0 :B1_4_1 :B1_17_0 :B1_18_0 :B1_8_0 :B1_19_0 :B1_20_0 :B1_11_0 :B1_11_1 :B1_21_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="594.80,510.40 605.20,510.40 605.37,509.57 605.58,509.27 605.87,509.07 606.24,508.94 606.70,508.90 606.70,491.10 605.87,490.93 605.58,490.73 605.37,490.43 605.24,490.06 605.20,489.60 594.80,489.60 594.63,490.43 594.42,490.73 594.13,490.93 593.76,491.06 593.30,491.10 593.30,508.90 594.13,509.07 594.42,509.27 594.63,509.57 594.76,509.94">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="600.00" y="700.00" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1 :B2_w1_0 :B2_w2_0 :B2_w0_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_7_0 :B2_5_0 :B2_c0_0 :B2_c1_0 :B2_c2_0" shape="607.20,705.20 607.20,694.80 606.09,694.58 605.70,694.30 605.42,693.91 605.26,693.41 605.20,692.80 594.80,692.80 594.58,693.91 594.30,694.30 593.91,694.58 593.41,694.74 592.80,694.80 592.80,705.20">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="800.00" y="300.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1 :C0_w1_0 :C0_w2_0 :C0_w0_0" intLanes=":C0_0_0 :C0_1_0 :C0_6_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_c0_0 :C0_c1_0 :C0_c2_0" shape="794.80,307.20 805.20,307.20 805.42,306.09 805.70,305.70 806.09,305.42 806.59,305.26 807.20,305.20 807.20,294.80 792.80,294.80 792.80,305.20 793.91,305.42 794.30,305.70 794.58,306.09 794.74,306.59">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="800.00" y="500.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 D1C1_2 C0C1_0 C0C1_1 B1C1_0 B1C1_1 B1C1_2 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_14_0 :C1_1_0 :C1_15_0 :C1_16_0 :C1_4_0 :C1_4_1 :C1_17_0 :C1_18_0 :C1_8_0 :C1_19_0 :C1_20_0 :C1_11_0 :C1_11_1 :C1_21_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="794.80,510.40 805.20,510.40 805.37,509.57 805.58,509.27 805.87,509.07 806.24,508.94 806.70,508.90 806.70,491.10 805.87,490.93 805.58,490.73 805.37,490.43 805.24,490.06 805.20,489.60 794.80,489.60 794.63,490.43 794.42,490.73 794.13,490.93 793.76,491.06 793.30,491.10 793.30,508.90 794.13,509.07 794.42,509.27 794.63,509.57 794.76,509.94">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="800.00" y="700.00" incLanes="D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 :C2_w1_0 :C2_w2_0 :C2_w0_0" intLanes=":C2_0_0 :C2_6_0 :C2_2_0 :C2_3_0 :C2_7_0 :C2_5_0 :C2_c0_0 :C2_c1_0 :C2_c2_0" shape="807.20,705.20 807.20,694.80 806.09,694.58 805.70,694.30 805.42,693.91 805.26,693.41 805.20,692.80 794.80,692.80 794.58,693.91 794.30,694.30 793.91,694.58 793.41,694.74 792.80,694.80 792.80,705.20">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="1000.00" y="300.00" incLanes="D1D0_0 D1D0_1 C0D0_0 C0D0_1 :D0_w1_0" intLanes=":D0_0_0 :D0_1_0 :D0_c0_0" shape="994.80,305.20 1005.20,305.20 1004.91,302.02 1004.04,299.42 1002.60,297.40 1000.58,295.96 997.98,295.09 994.80,294.80">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="1000.00" y="500.00" incLanes="D2D1_0 D2D1_1 TED1_0 TED1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1 C1D1_2 :D1_w1_0 :D1_w2_0 :D1_w3_0 :D1_w0_0" intLanes=":D1_14_0 :D1_1_0 :D1_15_0 :D1_16_0 :D1_4_0 :D1_4_1 :D1_17_0 :D1_18_0 :D1_8_0 :D1_19_0 :D1_20_0 :D1_11_0 :D1_11_1 :D1_21_0 :D1_c0_0 :D1_c1_0 :D1_c2_0 :D1_c3_0" shape="994.80,510.40 1005.20,510.40 1005.37,508.51 1005.58,507.85 1005.87,507.38 1006.24,507.09 1006.70,507.00 1006.70,493.00 1005.87,492.62 1005.58,492.15 1005.37,491.49 1005.24,490.64 1005.20,489.60 994.80,489.60 994.63,490.43 994.42,490.73 994.13,490.93 993.76,491.06 993.30,491.10 993.30,508.90 994.13,509.07 994.42,509.27 994.63,509.57 994.76,509.94">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110110" foes="110011100001110110" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="1000.00" y="700.00" incLanes="D1D2_0 D1D2_1 C2D2_0 C2D2_1 :D2_w1_0" intLanes=":D2_0_0 :D2_1_0 :D2_c0_0" shape="1005.20,694.80 994.80,694.80 994.80,705.20 997.98,704.91 1000.58,704.04 1002.60,702.60 1004.04,700.58 1004.91,697.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="IE_D" type="priority" x="1390.00" y="650.00" incLanes="IN_0 IN_1" intLanes=":IE_D_0_0 :IE_D_1_0 :IE_D_1_1" shape="1386.50,628.05 1393.50,628.05 1393.50,600.49 1386.50,600.49 1385.45,600.63 1381.87,600.81 1383.47,606.50 1384.68,610.73 1385.55,614.25 1386.11,617.81 1386.41,622.16">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="IE_M" type="priority" x="1390.00" y="350.00" incLanes="IE_0 IE_1 TEIE_M_0" intLanes=":IE_M_0_0 :IE_M_0_1 :IE_M_2_0" shape="1386.50,399.51 1393.50,399.51 1393.50,371.95 1386.50,371.95 1386.41,377.84 1386.11,382.19 1385.55,385.75 1384.68,389.27 1383.47,393.50 1381.87,399.19 1385.45,399.37">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="IW_D" type="priority" x="10.00" y="350.00" incLanes="IS_0 IS_1" intLanes=":IW_D_0_0 :IW_D_1_0 :IW_D_1_1" shape="6.50,399.51 13.50,399.51 14.55,399.37 18.13,399.19 16.53,393.50 15.32,389.27 14.45,385.75 13.89,382.19 13.59,377.84 13.50,371.95 6.50,371.95">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="IW_M" type="priority" x="10.00" y="650.00" incLanes="TWIW_M_0 IW_0 IW_1" intLanes=":IW_M_0_0 :IW_M_1_0 :IW_M_1_1" shape="6.50,628.05 13.50,628.05 13.59,622.16 13.89,617.81 14.45,614.25 15.32,610.73 16.53,606.50 18.13,600.81 14.55,600.63 13.50,600.49 6.50,600.49">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="OE_D" type="priority" x="1400.00" y="250.00" incLanes="OS_0 OS_1" intLanes=":OE_D_0_0 :OE_D_0_1 :OE_D_2_0" shape="1396.50,301.69 1403.50,301.69 1403.50,272.34 1396.50,272.34 1396.41,278.61 1396.11,283.23 1395.55,287.03 1394.71,290.78 1393.54,295.31 1391.99,301.40 1395.55,301.58">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="OE_M" type="priority" x="1400.00" y="750.00" incLanes="OE_0 OE_1 TEOE_M_0" intLanes=":OE_M_0_0 :OE_M_0_1 :OE_M_2_0" shape="1396.50,727.66 1403.50,727.66 1403.50,698.31 1396.50,698.31 1395.55,698.42 1391.99,698.60 1393.54,704.69 1394.71,709.22 1395.55,712.97 1396.11,716.77 1396.41,721.39">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="OW_D" type="priority" x="0.00" y="750.00" incLanes="ON_0 ON_1" intLanes=":OW_D_0_0 :OW_D_0_1 :OW_D_2_0" shape="-3.50,727.66 3.50,727.66 3.59,721.39 3.89,716.77 4.45,712.97 5.29,709.22 6.46,704.69 8.01,698.60 4.45,698.42 3.50,698.31 -3.50,698.31">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="OW_M" type="priority" x="0.00" y="250.00" incLanes="OW_0 OW_1 TWOW_M_0" intLanes=":OW_M_0_0 :OW_M_0_1 :OW_M_2_0" shape="-3.50,301.69 3.50,301.69 4.45,301.58 8.01,301.40 6.46,295.31 5.29,290.78 4.45,287.03 3.89,283.23 3.59,278.61 3.50,272.34 -3.50,272.34">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="TE" type="traffic_light" x="1250.00" y="500.00" incLanes="IE_DTE_0 OE_DTE_0 D1TE_0 D1TE_1" intLanes=":TE_0_0 :TE_1_0 :TE_8_0 :TE_3_0 :TE_4_0 :TE_5_0 :TE_6_0 :TE_9_0" shape="1258.70,509.57 1260.95,506.89 1263.01,504.16 1263.64,500.72 1263.64,499.28 1263.01,495.84 1260.95,493.11 1258.70,490.43 1256.42,492.17 1255.49,492.62 1254.49,492.87 1253.26,492.98 1251.63,493.00 1251.63,507.00 1254.49,507.13 1255.49,507.38 1256.42,507.83 1257.43,508.54">
        <request index="0" response="00000000" foes="10010000" cont="0"/>
        <request index="1" response="00000000" foes="10010000" cont="0"/>
        <request index="2" response="01000000" foes="01001000" cont="1"/>
        <request index="3" response="01000100" foes="01000100" cont="0"/>
        <request index="4" response="11000011" foes="11000011" cont="0"/>
        <request index="5" response="11000000" foes="11000000" cont="0"/>
        <request index="6" response="00000000" foes="00111100" cont="0"/>
        <request index="7" response="00000011" foes="00110011" cont="1"/>
    </junction>
    <junction id="TW" type="traffic_light" x="150.00" y="500.00" incLanes="A1TW_0 A1TW_1 IW_DTW_0 OW_DTW_0" intLanes=":TW_0_0 :TW_8_0 :TW_2_0 :TW_3_0 :TW_9_0 :TW_5_0 :TW_6_0 :TW_7_0" shape="148.37,507.00 148.37,493.00 145.51,492.87 144.51,492.62 143.58,492.17 142.57,491.46 141.30,490.43 139.05,493.11 136.99,495.84 136.36,499.28 136.36,500.72 136.99,504.16 139.05,506.89 141.30,509.57 143.58,507.83 144.51,507.38 145.51,507.13 146.74,507.02">
        <request index="0" response="00000000" foes="11110000" cont="0"/>
        <request index="1" response="00001100" foes="11001100" cont="1"/>
        <request index="2" response="00000000" foes="01000010" cont="0"/>
        <request index="3" response="00000000" foes="01000010" cont="0"/>
        <request index="4" response="00000001" foes="00100001" cont="1"/>
        <request index="5" response="00010001" foes="00010001" cont="0"/>
        <request index="6" response="00001111" foes="00001111" cont="0"/>
        <request index="7" response="00000011" foes="00000011" cont="0"/>
    </junction>

    <junction id=":A1_14_0" type="internal" x="396.80" y="506.54" incLanes=":A1_0_0" intLanes=":A1_4_0 :A1_4_1 :A1_9_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A1_15_0" type="internal" x="399.07" y="505.16" incLanes=":A1_2_0 A0A1_1" intLanes=":A1_4_0 :A1_4_1 :A1_6_0 :A1_7_0 :A1_8_0 :A1_11_0 :A1_11_1 :A1_13_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_16_0" type="internal" x="402.68" y="506.90" incLanes=":A1_3_0" intLanes=":A1_8_0 :A1_13_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_17_0" type="internal" x="403.55" y="500.86" incLanes=":A1_6_0 TWA1_0 TWA1_1" intLanes=":A1_1_0 :A1_2_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_11_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_18_0" type="internal" x="403.20" y="493.81" incLanes=":A1_7_0" intLanes=":A1_2_0 :A1_11_0 :A1_11_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_19_0" type="internal" x="400.93" y="494.91" incLanes=":A1_9_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_4_0 :A1_4_1 :A1_6_0 :A1_11_0 :A1_11_1 :A1_13_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_20_0" type="internal" x="397.14" y="493.10" incLanes=":A1_10_0" intLanes=":A1_1_0 :A1_6_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_21_0" type="internal" x="396.65" y="499.04" incLanes=":A1_13_0 B1A1_1 B1A1_2" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_4_1 :A1_8_0 :A1_9_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":B0_6_0" type="internal" x="602.88" y="303.20" incLanes=":B0_2_0" intLanes=":B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_7_0" type="internal" x="596.80" y="299.04" incLanes=":B0_5_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_14_0" type="internal" x="597.30" y="506.52" incLanes=":B1_0_0" intLanes=":B1_4_0 :B1_4_1 :B1_9_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_15_0" type="internal" x="599.07" y="504.79" incLanes=":B1_2_0 B0B1_1" intLanes=":B1_4_0 :B1_4_1 :B1_6_0 :B1_7_0 :B1_8_0 :B1_11_0 :B1_11_1 :B1_13_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_16_0" type="internal" x="602.77" y="506.40" incLanes=":B1_3_0" intLanes=":B1_8_0 :B1_13_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_17_0" type="internal" x="603.27" y="500.89" incLanes=":B1_6_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_2_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_18_0" type="internal" x="602.70" y="493.48" incLanes=":B1_7_0" intLanes=":B1_2_0 :B1_11_0 :B1_11_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_19_0" type="internal" x="600.93" y="495.21" incLanes=":B1_9_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_4_1 :B1_6_0 :B1_11_0 :B1_11_1 :B1_13_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_20_0" type="internal" x="597.23" y="493.60" incLanes=":B1_10_0" intLanes=":B1_1_0 :B1_6_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_21_0" type="internal" x="596.73" y="499.11" incLanes=":B1_13_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_4_1 :B1_8_0 :B1_9_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_6_0" type="internal" x="603.20" y="700.96" incLanes=":B2_1_0 A2B2_1" intLanes=":B2_3_0 :B2_4_0 :B2_5_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_7_0" type="internal" x="597.12" y="696.80" incLanes=":B2_4_0" intLanes=":B2_1_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":C0_6_0" type="internal" x="802.88" y="303.20" incLanes=":C0_2_0" intLanes=":C0_5_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_7_0" type="internal" x="796.80" y="299.04" incLanes=":C0_5_0 D0C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C1_14_0" type="internal" x="797.30" y="506.52" incLanes=":C1_0_0" intLanes=":C1_4_0 :C1_4_1 :C1_9_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_15_0" type="internal" x="799.07" y="504.79" incLanes=":C1_2_0 C0C1_1" intLanes=":C1_4_0 :C1_4_1 :C1_6_0 :C1_7_0 :C1_8_0 :C1_11_0 :C1_11_1 :C1_13_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_16_0" type="internal" x="802.77" y="506.40" incLanes=":C1_3_0" intLanes=":C1_8_0 :C1_13_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_17_0" type="internal" x="803.27" y="500.89" incLanes=":C1_6_0 B1C1_1 B1C1_2" intLanes=":C1_1_0 :C1_2_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_18_0" type="internal" x="802.70" y="493.48" incLanes=":C1_7_0" intLanes=":C1_2_0 :C1_11_0 :C1_11_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_19_0" type="internal" x="800.93" y="495.21" incLanes=":C1_9_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_4_1 :C1_6_0 :C1_11_0 :C1_11_1 :C1_13_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_20_0" type="internal" x="797.23" y="493.60" incLanes=":C1_10_0" intLanes=":C1_1_0 :C1_6_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_21_0" type="internal" x="796.73" y="499.11" incLanes=":C1_13_0 D1C1_1 D1C1_2" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_4_1 :C1_8_0 :C1_9_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_6_0" type="internal" x="803.20" y="700.96" incLanes=":C2_1_0 B2C2_1" intLanes=":C2_3_0 :C2_4_0 :C2_5_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_7_0" type="internal" x="797.12" y="696.80" incLanes=":C2_4_0" intLanes=":C2_1_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":D1_14_0" type="internal" x="997.30" y="506.52" incLanes=":D1_0_0" intLanes=":D1_4_0 :D1_4_1 :D1_9_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D1_15_0" type="internal" x="999.07" y="504.72" incLanes=":D1_2_0 D0D1_1" intLanes=":D1_4_0 :D1_4_1 :D1_6_0 :D1_7_0 :D1_8_0 :D1_11_0 :D1_11_1 :D1_13_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_16_0" type="internal" x="1003.10" y="506.40" incLanes=":D1_3_0" intLanes=":D1_8_0 :D1_13_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_17_0" type="internal" x="1003.07" y="500.99" incLanes=":D1_6_0 C1D1_1 C1D1_2" intLanes=":D1_1_0 :D1_2_0 :D1_8_0 :D1_9_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_18_0" type="internal" x="1002.70" y="493.17" incLanes=":D1_7_0" intLanes=":D1_2_0 :D1_11_0 :D1_11_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_19_0" type="internal" x="1000.93" y="495.21" incLanes=":D1_9_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_4_1 :D1_6_0 :D1_11_0 :D1_11_1 :D1_13_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_20_0" type="internal" x="997.23" y="493.60" incLanes=":D1_10_0" intLanes=":D1_1_0 :D1_6_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_21_0" type="internal" x="996.78" y="499.12" incLanes=":D1_13_0 TED1_0 TED1_1" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_4_1 :D1_8_0 :D1_9_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":TE_8_0" type="internal" x="1262.25" y="499.29" incLanes=":TE_2_0 D1TE_0" intLanes=":TE_3_0 :TE_6_0"/>
    <junction id=":TE_9_0" type="internal" x="1255.49" y="500.02" incLanes=":TE_7_0 IE_DTE_0" intLanes=":TE_0_0 :TE_1_0 :TE_4_0 :TE_5_0"/>
    <junction id=":TW_8_0" type="internal" x="144.51" y="499.98" incLanes=":TW_1_0 IW_DTW_0" intLanes=":TW_2_0 :TW_3_0 :TW_6_0 :TW_7_0"/>
    <junction id=":TW_9_0" type="internal" x="137.75" y="500.71" incLanes=":TW_4_0 A1TW_0" intLanes=":TW_0_0 :TW_5_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="r" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="s" state="o"/>
    <connection from="A0A1" to="A1TW" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="l" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_4_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_5_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_1_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_11_1" tl="B1" linkIndex="12" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="l" state="o"/>
    <connection from="A1TW" to="TWIW_M" fromLane="0" toLane="0" via=":TW_0_0" tl="TW" linkIndex="0" dir="s" state="O"/>
    <connection from="A1TW" to="TWOW_M" fromLane="1" toLane="0" via=":TW_1_0" tl="TW" linkIndex="1" dir="L" state="o"/>
    <connection from="A2A1" to="A1TW" fromLane="1" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="2" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_4_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_5_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_1_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="2" via=":B1_9_0" tl="B1" linkIndex="9" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_4_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_5_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1TW" fromLane="1" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="s" state="o"/>
    <connection from="B1A1" to="A1TW" fromLane="2" toLane="1" via=":A1_4_1" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="1" via=":A1_6_0" tl="A1" linkIndex="6" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_2_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_11_1" tl="C1" linkIndex="12" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="l" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_0" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="2" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_4_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_5_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_2_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="2" via=":C1_9_0" tl="C1" linkIndex="9" dir="l" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_1_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_4_1" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_2_0" dir="r" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_3_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_10_0" tl="D1" linkIndex="10" dir="r" state="o"/>
    <connection from="C1D1" to="D1TE" fromLane="1" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="s" state="o"/>
    <connection from="C1D1" to="D1TE" fromLane="2" toLane="1" via=":D1_11_1" tl="D1" linkIndex="12" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="l" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="2" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_3_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1TE" fromLane="1" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="r" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="2" via=":D1_9_0" tl="D1" linkIndex="9" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_4_1" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_0" dir="l" state="M"/>
    <connection from="D1TE" to="TEIE_M" fromLane="0" toLane="0" via=":TE_6_0" tl="TE" linkIndex="6" dir="s" state="O"/>
    <connection from="D1TE" to="TEOE_M" fromLane="1" toLane="0" via=":TE_7_0" tl="TE" linkIndex="7" dir="L" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" dir="s" state="M"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="D2D1" to="D1TE" fromLane="1" toLane="1" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="IE" to="IS" fromLane="0" toLane="0" via=":IE_M_0_0" dir="s" state="M"/>
    <connection from="IE" to="IS" fromLane="1" toLane="1" via=":IE_M_0_1" dir="s" state="M"/>
    <connection from="IE_DTE" to="TEOE_M" fromLane="0" toLane="0" via=":TE_0_0" tl="TE" linkIndex="0" dir="r" state="O"/>
    <connection from="IE_DTE" to="TED1" fromLane="0" toLane="0" via=":TE_1_0" tl="TE" linkIndex="1" dir="s" state="O"/>
    <connection from="IE_DTE" to="TEIE_M" fromLane="0" toLane="0" via=":TE_2_0" tl="TE" linkIndex="2" dir="l" state="o"/>
    <connection from="IN" to="IE_DTE" fromLane="0" toLane="0" via=":IE_D_0_0" dir="s" state="M"/>
    <connection from="IN" to="IE" fromLane="0" toLane="0" via=":IE_D_1_0" dir="s" state="M"/>
    <connection from="IN" to="IE" fromLane="1" toLane="1" via=":IE_D_1_1" dir="s" state="M"/>
    <connection from="IS" to="IW_DTW" fromLane="0" toLane="0" via=":IW_D_0_0" dir="s" state="M"/>
    <connection from="IS" to="IW" fromLane="0" toLane="0" via=":IW_D_1_0" dir="s" state="M"/>
    <connection from="IS" to="IW" fromLane="1" toLane="1" via=":IW_D_1_1" dir="s" state="M"/>
    <connection from="IW" to="IN" fromLane="0" toLane="0" via=":IW_M_1_0" dir="s" state="M"/>
    <connection from="IW" to="IN" fromLane="1" toLane="1" via=":IW_M_1_1" dir="s" state="M"/>
    <connection from="IW_DTW" to="TWOW_M" fromLane="0" toLane="0" via=":TW_2_0" tl="TW" linkIndex="2" dir="r" state="O"/>
    <connection from="IW_DTW" to="TWA1" fromLane="0" toLane="0" via=":TW_3_0" tl="TW" linkIndex="3" dir="s" state="O"/>
    <connection from="IW_DTW" to="TWIW_M" fromLane="0" toLane="0" via=":TW_4_0" tl="TW" linkIndex="4" dir="l" state="o"/>
    <connection from="OE" to="ON" fromLane="0" toLane="0" via=":OE_M_0_0" dir="s" state="M"/>
    <connection from="OE" to="ON" fromLane="1" toLane="1" via=":OE_M_0_1" dir="s" state="M"/>
    <connection from="OE_DTE" to="TEIE_M" fromLane="0" toLane="0" via=":TE_3_0" tl="TE" linkIndex="3" dir="r" state="o"/>
    <connection from="OE_DTE" to="TEOE_M" fromLane="0" toLane="0" via=":TE_4_0" tl="TE" linkIndex="4" dir="r" state="o"/>
    <connection from="OE_DTE" to="TED1" fromLane="0" toLane="1" via=":TE_5_0" tl="TE" linkIndex="5" dir="s" state="o"/>
    <connection from="ON" to="OW" fromLane="0" toLane="0" via=":OW_D_0_0" dir="s" state="M"/>
    <connection from="ON" to="OW" fromLane="1" toLane="1" via=":OW_D_0_1" dir="s" state="M"/>
    <connection from="ON" to="OW_DTW" fromLane="1" toLane="0" via=":OW_D_2_0" dir="s" state="M"/>
    <connection from="OS" to="OE" fromLane="0" toLane="0" via=":OE_D_0_0" dir="s" state="M"/>
    <connection from="OS" to="OE" fromLane="1" toLane="1" via=":OE_D_0_1" dir="s" state="M"/>
    <connection from="OS" to="OE_DTE" fromLane="1" toLane="0" via=":OE_D_2_0" dir="s" state="M"/>
    <connection from="OW" to="OS" fromLane="0" toLane="0" via=":OW_M_0_0" dir="s" state="M"/>
    <connection from="OW" to="OS" fromLane="1" toLane="1" via=":OW_M_0_1" dir="s" state="M"/>
    <connection from="OW_DTW" to="TWIW_M" fromLane="0" toLane="0" via=":TW_5_0" tl="TW" linkIndex="5" dir="r" state="o"/>
    <connection from="OW_DTW" to="TWOW_M" fromLane="0" toLane="0" via=":TW_6_0" tl="TW" linkIndex="6" dir="r" state="o"/>
    <connection from="OW_DTW" to="TWA1" fromLane="0" toLane="1" via=":TW_7_0" tl="TW" linkIndex="7" dir="s" state="o"/>
    <connection from="TED1" to="D1D2" fromLane="0" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="TED1" to="D1C1" fromLane="0" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="o"/>
    <connection from="TED1" to="D1C1" fromLane="1" toLane="2" via=":D1_4_1" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="TED1" to="D1D0" fromLane="1" toLane="1" via=":D1_6_0" tl="D1" linkIndex="6" dir="l" state="o"/>
    <connection from="TEIE_M" to="IS" fromLane="0" toLane="0" via=":IE_M_2_0" dir="s" state="m"/>
    <connection from="TEOE_M" to="ON" fromLane="0" toLane="1" via=":OE_M_2_0" dir="s" state="m"/>
    <connection from="TWA1" to="A1A0" fromLane="0" toLane="1" via=":A1_10_0" tl="A1" linkIndex="10" dir="r" state="o"/>
    <connection from="TWA1" to="A1B1" fromLane="0" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="s" state="o"/>
    <connection from="TWA1" to="A1B1" fromLane="1" toLane="2" via=":A1_11_1" tl="A1" linkIndex="12" dir="s" state="o"/>
    <connection from="TWA1" to="A1A2" fromLane="1" toLane="1" via=":A1_13_0" tl="A1" linkIndex="13" dir="l" state="o"/>
    <connection from="TWIW_M" to="IN" fromLane="0" toLane="0" via=":IW_M_0_0" dir="s" state="m"/>
    <connection from="TWOW_M" to="OS" fromLane="0" toLane="1" via=":OW_M_2_0" dir="s" state="m"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1TW" fromLane="0" toLane="0" via=":A1_14_0" dir="r" state="m"/>
    <connection from=":A1_14" to="A1TW" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="2" via=":A1_15_0" dir="l" state="m"/>
    <connection from=":A1_15" to="A1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="1" via=":A1_16_0" dir="r" state="m"/>
    <connection from=":A1_16" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_4" to="A1TW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_4" to="A1TW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_6" to="A1A0" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1A0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_7" to="A1B1" fromLane="0" toLane="1" via=":A1_18_0" dir="r" state="m"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_8" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1TW" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1TW" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_10" to="A1A0" fromLane="0" toLane="1" via=":A1_20_0" dir="r" state="m"/>
    <connection from=":A1_20" to="A1A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_11" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_13" to="A1A2" fromLane="0" toLane="1" via=":A1_21_0" dir="l" state="m"/>
    <connection from=":A1_21" to="A1A2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="1" via=":B0_6_0" dir="r" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_14_0" dir="r" state="m"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="2" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_6" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_8" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_9" to="B1A1" fromLane="0" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_10" to="B1B0" fromLane="0" toLane="1" via=":B1_20_0" dir="r" state="m"/>
    <connection from=":B1_20" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_11" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_13" to="B1B2" fromLane="0" toLane="1" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" via=":B2_6_0" dir="l" state="m"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_3" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="1" via=":B2_7_0" dir="r" state="m"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" via=":C0_6_0" dir="r" state="m"/>
    <connection from=":C0_6" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="1" via=":C0_7_0" dir="l" state="m"/>
    <connection from=":C0_7" to="C0C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_14_0" dir="r" state="m"/>
    <connection from=":C1_14" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="2" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="1" via=":C1_16_0" dir="r" state="m"/>
    <connection from=":C1_16" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_7" to="C1D1" fromLane="0" toLane="1" via=":C1_18_0" dir="r" state="m"/>
    <connection from=":C1_18" to="C1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_8" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_9" to="C1B1" fromLane="0" toLane="2" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_10" to="C1C0" fromLane="0" toLane="1" via=":C1_20_0" dir="r" state="m"/>
    <connection from=":C1_20" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_11" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_13" to="C1C2" fromLane="0" toLane="1" via=":C1_21_0" dir="l" state="m"/>
    <connection from=":C1_21" to="C1C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" via=":C2_6_0" dir="l" state="m"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_3" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C1" fromLane="0" toLane="1" via=":C2_7_0" dir="r" state="m"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_5" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_1" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" via=":D1_14_0" dir="r" state="m"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_2" to="D1TE" fromLane="0" toLane="1" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1TE" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="1" via=":D1_16_0" dir="r" state="m"/>
    <connection from=":D1_16" to="D1D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_6" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_7" to="D1TE" fromLane="0" toLane="0" via=":D1_18_0" dir="r" state="m"/>
    <connection from=":D1_18" to="D1TE" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":D1_8" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="2" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_10" to="D1D0" fromLane="0" toLane="1" via=":D1_20_0" dir="r" state="m"/>
    <connection from=":D1_20" to="D1D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_11" to="D1TE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1TE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_13" to="D1D2" fromLane="0" toLane="1" via=":D1_21_0" dir="l" state="m"/>
    <connection from=":D1_21" to="D1D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":IE_D_0" to="IE_DTE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":IE_D_1" to="IE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":IE_D_1" to="IE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":IE_M_0" to="IS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":IE_M_0" to="IS" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":IE_M_2" to="IS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":IW_D_0" to="IW_DTW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":IW_D_1" to="IW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":IW_D_1" to="IW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":IW_M_0" to="IN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":IW_M_1" to="IN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":IW_M_1" to="IN" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":OE_D_0" to="OE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":OE_D_0" to="OE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":OE_D_2" to="OE_DTE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":OE_M_0" to="ON" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":OE_M_0" to="ON" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":OE_M_2" to="ON" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":OW_D_0" to="OW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":OW_D_0" to="OW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":OW_D_2" to="OW_DTW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":OW_M_0" to="OS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":OW_M_0" to="OS" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":OW_M_2" to="OS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":TE_0" to="TEOE_M" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":TE_1" to="TED1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TE_2" to="TEIE_M" fromLane="0" toLane="0" via=":TE_8_0" dir="l" state="m"/>
    <connection from=":TE_8" to="TEIE_M" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":TE_3" to="TEIE_M" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":TE_4" to="TEOE_M" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":TE_5" to="TED1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":TE_6" to="TEIE_M" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TE_7" to="TEOE_M" fromLane="0" toLane="0" via=":TE_9_0" dir="L" state="m"/>
    <connection from=":TE_9" to="TEOE_M" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":TW_0" to="TWIW_M" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TW_1" to="TWOW_M" fromLane="0" toLane="0" via=":TW_8_0" dir="L" state="m"/>
    <connection from=":TW_8" to="TWOW_M" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":TW_2" to="TWOW_M" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":TW_3" to="TWA1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TW_4" to="TWIW_M" fromLane="0" toLane="0" via=":TW_9_0" dir="l" state="m"/>
    <connection from=":TW_9" to="TWIW_M" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":TW_5" to="TWIW_M" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":TW_6" to="TWOW_M" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":TW_7" to="TWA1" fromLane="0" toLane="1" dir="s" state="M"/>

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
    <connection from=":A1_w0" to=":A1_c3" fromLane="0" toLane="0" tl="A1" linkIndex="17" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="14" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="15" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="16" dir="s" state="M"/>
    <connection from=":A1_w3" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w1" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="17" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="14" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="15" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="16" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w1" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w2" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w2" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" tl="C1" linkIndex="17" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="14" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="15" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="16" dir="s" state="M"/>
    <connection from=":C1_w3" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w1" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w2" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c3" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c3" fromLane="0" toLane="0" tl="D1" linkIndex="17" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" tl="D1" linkIndex="14" dir="s" state="M"/>
    <connection from=":D1_w1" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" tl="D1" linkIndex="15" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w3" to=":D1_c2" fromLane="0" toLane="0" tl="D1" linkIndex="16" dir="s" state="M"/>
    <connection from=":D1_w3" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D2_w1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
