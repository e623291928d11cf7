<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by tat-sumo (src/net/build.rs) from sumo-nets/town03/town03.netccfg with Eclipse SUMO netconvert 1.28.0.
     Do not edit: edit the sources (see sumo-nets/gen_towns.py) and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,600.00,450.00" origBoundary="0.00,0.00,600.00,450.00" projParameter="!"/>

    <type id="avenue2" priority="5" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.50"/>
    <type id="local" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="-1.60,5.20 -1.18,2.22 0.10,0.10 2.22,-1.18 5.20,-1.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="5.20,1.60 3.62,1.82 2.50,2.50 1.82,3.62 1.60,5.20"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,3.20 -3.20,3.20" outlineShape="3.20,5.20 -3.20,5.20 -4.64,1.20 -4.91,2.02 -5.20,5.20 -3.20,5.20 -3.20,1.20 3.20,1.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="5.20,-3.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="-1.60,160.40 -1.60,139.60"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="-1.60,160.40 -1.08,155.15 -0.93,154.79"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="-0.93,154.79 0.48,151.40 3.07,149.15 6.70,148.40"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="6.70,154.80 4.47,155.15 2.87,156.20 2.77,156.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="8.58" length="12.46" width="3.20" shape="6.70,151.60 3.07,150.85 0.48,148.60 -1.08,144.85 -1.20,143.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="2.77,156.40 1.92,157.95 1.60,160.40"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="8.58" length="4.02" width="3.20" shape="-1.20,143.60 -1.60,139.60"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="1.60,139.60 1.92,142.05 2.70,143.48"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="1.60,139.60 1.60,160.40"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="2.70,143.48 2.88,143.80 4.47,144.85 6.70,145.20"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,158.40 -3.20,158.40" outlineShape="3.20,160.40 -3.20,160.40 -3.20,156.40 6.70,156.40 5.63,156.51 4.76,156.84 4.08,157.40 3.59,158.18 3.30,159.18"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="4.70,143.60 4.70,156.40" outlineShape="6.70,143.50 6.70,156.50 5.63,156.51 4.76,156.84 4.08,157.40 3.59,158.18 3.46,158.62 2.70,156.40 2.70,143.60 3.46,141.38 3.59,141.82 4.08,142.60 4.76,143.16 5.63,143.49"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,141.60 3.20,141.60" outlineShape="-3.20,139.60 3.20,139.60 6.70,143.60 6.70,141.10 5.20,139.60 3.20,139.60 6.70,143.60 -3.20,143.60"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="-3.20,143.60 -3.20,139.60 -5.20,139.60 -5.20,160.40 -3.20,160.40 -3.20,156.40"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="3.20,160.40 5.20,160.40 6.70,158.90 6.70,156.40 5.63,156.51 4.76,156.84 4.08,157.40 3.59,158.18 3.30,159.18"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="6.70,143.60 6.70,141.10 5.20,139.60 3.20,139.60 3.30,140.82 3.59,141.82 4.08,142.60 4.76,143.16 5.63,143.49"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="-1.60,307.20 -1.60,292.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="-1.60,307.20 -1.05,303.35 -0.96,303.20"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="-0.96,303.20 0.60,300.60 3.35,298.95 7.20,298.40"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="7.20,301.60 4.75,301.95 3.00,303.00 1.95,304.75 1.60,307.20"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="7.20,301.60 3.35,301.05 0.60,299.40 -1.05,296.65 -1.60,292.80"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1.60,292.80 1.95,295.25 3.00,297.00 3.20,297.12"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="1.60,292.80 1.60,307.20"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="3.20,297.12 4.75,298.05 7.20,298.40"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,305.20 -3.20,305.20" outlineShape="3.20,307.20 -3.20,307.20 -5.20,303.20 -5.20,307.20 -3.20,307.20 -3.20,303.20 3.20,303.20 5.31,303.53 4.98,303.64 4.20,304.20 3.64,304.98 3.31,305.98"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="5.20,296.80 5.20,303.20" outlineShape="7.20,296.80 7.20,303.20 3.20,307.20 5.20,307.20 7.20,305.20 7.20,303.20 3.20,307.20 3.20,292.80 3.31,294.02 3.64,295.02 4.20,295.80 4.98,296.36 5.98,296.69"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,294.80 3.20,294.80" outlineShape="-3.20,292.80 3.20,292.80 3.31,294.02 3.64,295.02 4.20,295.80 4.98,296.36 5.31,296.47 3.20,296.80 -3.20,296.80"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="-3.20,296.80 -3.20,292.80 -5.20,292.80 -5.20,307.20 -3.20,307.20 -3.20,303.20"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.20,307.20 5.20,307.20 7.20,305.20 7.20,303.20 5.98,303.31 4.98,303.64 4.20,304.20 3.64,304.98 3.31,305.98"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.20,296.80 7.20,294.80 5.20,292.80 3.20,292.80 3.31,294.02 3.64,295.02 4.20,295.80 4.98,296.36 5.98,296.69"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="5.20,451.60 2.22,451.18 0.10,449.90 -1.17,447.78 -1.60,444.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="1.60,444.80 1.82,446.38 2.50,447.50 3.62,448.17 5.20,448.40"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,446.80 3.20,453.20" outlineShape="5.20,446.80 5.20,453.20 1.20,454.64 2.02,454.91 5.20,455.20 5.20,453.20 1.20,453.20 1.20,446.80 3.20,444.80 3.26,445.41 3.42,445.91 3.70,446.30 4.09,446.58 4.59,446.74"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="-3.20,444.80 -5.20,444.80 -4.91,447.98 -4.04,450.58 -2.60,452.60 -0.58,454.04 2.02,454.91 5.20,455.20 5.20,453.20 2.63,452.97 0.53,452.27 -1.10,451.10 -2.27,449.47 -2.97,447.37"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.20,446.80 5.20,444.80 3.20,444.80 3.26,445.41 3.42,445.91 3.70,446.30 4.09,446.58 4.59,446.74"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="148.40,7.20 148.05,4.75 147.00,3.00 145.25,1.95 142.80,1.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="148.40,7.20 148.95,3.35 150.60,0.60 153.35,-1.05 157.20,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="157.20,1.60 154.75,1.95 153.00,3.00 152.88,3.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="157.20,1.60 142.80,1.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="152.88,3.20 151.95,4.75 151.60,7.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="142.80,-1.60 157.20,-1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="142.80,-1.60 146.65,-1.05 146.80,-0.96"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="146.80,-0.96 149.40,0.60 151.05,3.35 151.60,7.20"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="153.20,5.20 146.80,5.20" outlineShape="153.30,7.20 146.70,7.20 142.80,3.20 142.80,5.20 144.80,7.20 146.80,7.20 142.80,3.20 157.20,3.20 155.98,3.31 154.98,3.64 154.20,4.20 153.64,4.98 153.31,5.98"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="155.20,-3.20 155.20,3.20" outlineShape="157.20,-3.20 157.20,3.30 157.20,3.20 155.98,3.31 154.98,3.64 154.20,4.20 153.64,4.98 153.53,5.31 153.20,3.20 153.20,-3.20"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.80,3.20 144.80,-3.20" outlineShape="142.80,3.20 142.80,-3.20 146.80,-5.20 142.80,-5.20 142.80,-3.20 146.80,-3.20 146.80,3.20 146.47,5.31 146.36,4.98 145.80,4.20 145.02,3.64 144.02,3.31"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="142.80,3.20 142.80,5.20 144.80,7.20 146.80,7.20 146.69,5.98 146.36,4.98 145.80,4.20 145.02,3.64 144.02,3.31"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="153.20,7.20 155.20,7.20 157.20,5.20 157.20,3.20 155.98,3.31 154.98,3.64 154.20,4.20 153.64,4.98 153.31,5.98"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="153.20,-3.20 157.20,-3.20 157.20,-5.20 142.80,-5.20 142.80,-3.20 146.80,-3.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="7.56" length="7.79" width="3.20" shape="148.40,164.55 148.05,160.29 147.00,157.24 146.80,157.03"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.45" width="3.20" shape="148.40,164.55 148.40,139.10"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="11.25" length="4.13" width="3.20" shape="148.40,164.55 149.11,160.49"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="7.91" length="2.39" width="3.20" shape="148.40,164.55 149.14,162.28"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" disallow="pedestrian" speed="7.56" length="4.77" width="3.20" shape="146.80,157.03 145.25,155.41 142.80,154.80"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" disallow="pedestrian" speed="11.25" length="24.97" width="3.20" shape="149.11,160.49 149.64,157.49 153.36,152.44 159.57,149.41 168.25,148.40"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" disallow="pedestrian" speed="7.91" length="19.75" width="3.20" shape="149.14,162.28 150.08,159.42 154.29,157.73 159.72,159.03 165.12,162.86"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.97" length="7.30" width="3.20" shape="162.86,165.12 157.93,160.86 157.21,160.55"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.08" width="3.20" shape="162.86,165.12 157.74,160.61 152.68,157.38 147.71,155.45 146.80,155.33"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="13.89" length="26.41" width="3.20" shape="162.86,165.12 156.53,158.07 152.01,151.39 149.30,145.06 149.01,143.10"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="8.08" length="19.05" width="3.20" shape="162.86,165.12 159.42,159.60 159.31,154.17 162.32,150.04 164.25,149.51"/>
    </edge>
    <edge id=":B1_25" function="internal">
        <lane id=":B1_25_0" index="0" disallow="pedestrian" speed="6.97" length="9.52" width="3.20" shape="157.21,160.55 154.41,159.35 152.30,160.58 151.60,164.55"/>
    </edge>
    <edge id=":B1_26" function="internal">
        <lane id=":B1_26_0" index="0" disallow="pedestrian" speed="13.89" length="4.03" width="3.20" shape="146.80,155.33 142.80,154.80"/>
    </edge>
    <edge id=":B1_27" function="internal">
        <lane id=":B1_27_0" index="0" disallow="pedestrian" speed="13.89" length="4.05" width="3.20" shape="149.01,143.10 148.40,139.10"/>
    </edge>
    <edge id=":B1_28" function="internal">
        <lane id=":B1_28_0" index="0" disallow="pedestrian" speed="8.08" length="4.15" width="3.20" shape="164.25,149.51 168.25,148.40"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="6.41" length="9.97" width="3.20" shape="168.25,154.80 163.86,155.30 161.88,156.81 162.30,159.33 162.61,159.72"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="9.75" length="17.47" width="3.20" shape="168.25,154.80 160.97,155.41 155.76,157.24 152.64,160.29 152.58,160.55"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="13.89" length="25.45" width="3.20" shape="168.25,154.80 142.80,154.80"/>
        <lane id=":B1_10_1" index="1" disallow="pedestrian" speed="13.89" length="25.45" width="3.20" shape="168.25,151.60 142.80,151.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="10.73" length="7.85" width="3.20" shape="168.25,151.60 160.43,150.90"/>
    </edge>
    <edge id=":B1_29" function="internal">
        <lane id=":B1_29_0" index="0" disallow="pedestrian" speed="6.41" length="4.02" width="3.20" shape="162.61,159.72 165.12,162.86"/>
    </edge>
    <edge id=":B1_30" function="internal">
        <lane id=":B1_30_0" index="0" disallow="pedestrian" speed="9.75" length="4.12" width="3.20" shape="152.58,160.55 151.60,164.55"/>
    </edge>
    <edge id=":B1_31" function="internal">
        <lane id=":B1_31_0" index="0" disallow="pedestrian" speed="10.73" length="18.50" width="3.20" shape="160.43,150.90 159.57,150.82 153.36,148.47 149.64,144.57 148.40,139.10"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="9.21" length="15.14" width="3.20" shape="151.60,139.10 152.64,141.77 155.76,143.68 160.97,144.82 164.25,144.99"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="13.89" length="23.94" width="3.20" shape="151.60,139.10 152.45,144.42 154.98,150.16 159.21,156.30 162.44,159.89"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="13.89" length="25.45" width="3.20" shape="151.60,139.10 151.60,164.55"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="8.77" length="5.79" width="3.20" shape="151.60,139.10 151.05,144.57 150.93,144.84"/>
    </edge>
    <edge id=":B1_32" function="internal">
        <lane id=":B1_32_0" index="0" disallow="pedestrian" speed="9.21" length="4.01" width="3.20" shape="164.25,144.99 168.25,145.20"/>
    </edge>
    <edge id=":B1_33" function="internal">
        <lane id=":B1_33_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" width="3.20" shape="162.44,159.89 165.12,162.86"/>
    </edge>
    <edge id=":B1_34" function="internal">
        <lane id=":B1_34_0" index="0" disallow="pedestrian" speed="8.77" length="11.49" width="3.20" shape="150.93,144.84 149.40,148.47 146.65,150.82 142.80,151.60"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="6.64" length="5.23" width="3.20" shape="142.80,145.20 145.25,144.82 147.00,143.67 147.32,143.10"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="13.89" length="25.45" width="3.20" shape="142.80,145.20 168.25,145.20"/>
        <lane id=":B1_18_1" index="1" disallow="pedestrian" speed="13.89" length="25.45" width="3.20" shape="142.80,148.40 168.25,148.40"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="13.89" length="3.53" width="3.20" shape="142.80,148.40 146.26,149.12"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="9.51" length="2.88" width="3.20" shape="142.80,148.40 145.58,149.13"/>
    </edge>
    <edge id=":B1_35" function="internal">
        <lane id=":B1_35_0" index="0" disallow="pedestrian" speed="6.64" length="4.21" width="3.20" shape="147.32,143.10 148.05,141.77 148.40,139.10"/>
    </edge>
    <edge id=":B1_36" function="internal">
        <lane id=":B1_36_0" index="0" disallow="pedestrian" speed="13.89" length="23.55" width="3.20" shape="146.26,149.12 147.14,149.30 152.31,152.01 158.30,156.53 165.12,162.86"/>
    </edge>
    <edge id=":B1_37" function="internal">
        <lane id=":B1_37_0" index="0" disallow="pedestrian" speed="9.51" length="17.60" width="3.20" shape="145.58,149.13 146.65,149.41 149.40,152.44 151.05,157.49 151.60,164.55"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="153.20,162.55 146.80,162.55" outlineShape="153.30,164.55 146.70,164.55 146.69,162.06 146.44,160.55 146.80,160.55 153.20,160.55 155.32,161.57 154.15,161.71 153.44,162.70"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C2 C2B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="164.84,160.31 160.31,164.84" outlineShape="166.32,161.66 161.66,166.32 159.12,163.84 158.76,163.57 164.10,158.23 164.11,158.77 164.83,160.10"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="166.25,143.60 166.25,156.40" outlineShape="168.25,143.50 168.25,156.50 166.16,156.55 164.77,156.99 164.25,157.55 164.25,143.49"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.80,141.10 153.20,141.10" outlineShape="146.70,139.10 153.30,139.10 153.62,140.47 154.87,141.60 155.69,141.94 153.20,143.10 146.80,143.10 145.02,143.10 145.80,142.47 146.36,141.60 146.69,140.47"/>
    </edge>
    <edge id=":B1_c4" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c4_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="144.80,156.40 144.80,143.60" outlineShape="142.80,156.50 142.80,143.50 144.02,143.47 145.02,143.10 145.80,142.47 146.36,141.60 146.39,141.48 146.80,143.60 146.80,156.40 145.90,158.72 145.80,158.44 145.02,157.31 144.02,156.63"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="142.80,156.40 142.80,158.90 144.80,164.55 146.80,164.55 146.69,162.06 146.36,160.02 145.80,158.44 145.02,157.31 144.02,156.63"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="153.20,164.55 155.20,164.55 160.31,167.67 161.73,166.25 159.12,163.84 156.99,162.27 155.33,161.56 154.15,161.71 153.44,162.70"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.56" width="4.00" shape="166.25,161.73 167.67,160.31 168.25,158.90 168.25,156.40 166.16,156.55 164.77,156.99 164.09,157.73 164.11,158.77 164.83,160.10"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="10.05" width="4.00" shape="168.25,143.60 168.25,141.10 155.20,139.10 153.20,139.10 153.62,140.47 154.87,141.60 156.96,142.47 159.89,143.10 163.65,143.47"/>
    </edge>
    <edge id=":B1_w4" function="walkingarea">
        <lane id=":B1_w4_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="146.80,139.10 144.80,139.10 142.80,141.10 142.80,143.60 144.02,143.47 145.02,143.10 145.80,142.47 146.36,141.60 146.69,140.47"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="148.40,307.20 148.05,304.75 147.00,303.00 146.80,302.88"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="148.40,307.20 148.40,292.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="148.40,307.20 148.95,303.35 149.04,303.20"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="146.80,302.88 145.25,301.95 142.80,301.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="149.04,303.20 150.60,300.60 153.35,298.95 157.20,298.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="157.20,301.60 154.75,301.95 153.00,303.00 152.88,303.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="157.20,301.60 142.80,301.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="157.20,301.60 153.35,301.05 153.20,300.96"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="152.88,303.20 151.95,304.75 151.60,307.20"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="153.20,300.96 150.60,299.40 148.95,296.65 148.40,292.80"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="151.60,292.80 151.95,295.25 153.00,297.00 153.20,297.12"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="151.60,292.80 151.60,307.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="151.60,292.80 151.05,296.65 150.96,296.80"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="153.20,297.12 154.75,298.05 157.20,298.40"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="150.96,296.80 149.40,299.40 146.65,301.05 142.80,301.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="142.80,298.40 145.25,298.05 147.00,297.00 147.12,296.80"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="142.80,298.40 157.20,298.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="142.80,298.40 146.65,298.95 146.80,299.04"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="147.12,296.80 148.05,295.25 148.40,292.80"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="146.80,299.04 149.40,300.60 151.05,303.35 151.60,307.20"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="153.20,305.20 146.80,305.20" outlineShape="153.30,307.20 146.70,307.20 142.80,303.20 142.80,305.20 144.80,307.20 146.80,307.20 142.80,303.20 157.20,303.20 155.98,303.31 154.98,303.64 154.20,304.20 153.64,304.98 153.31,305.98"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="155.20,296.80 155.20,303.20" outlineShape="157.20,296.80 157.20,303.20 153.20,307.20 155.20,307.20 157.20,305.20 157.20,303.20 153.20,307.20 153.20,292.80 153.31,294.02 153.64,295.02 154.20,295.80 154.98,296.36 155.98,296.69"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.80,294.80 153.20,294.80" outlineShape="146.70,292.80 153.30,292.80 157.20,296.80 157.20,294.80 155.20,292.80 153.20,292.80 157.20,296.80 142.80,296.80 144.02,296.69 145.02,296.36 145.80,295.80 146.36,295.02 146.69,294.02"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.80,303.20 144.80,296.80" outlineShape="142.80,303.20 142.80,296.80 146.80,292.80 144.80,292.80 142.80,294.80 142.80,296.80 146.80,292.80 146.80,307.20 146.69,305.98 146.36,304.98 145.80,304.20 145.02,303.64 144.02,303.31"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="142.80,303.20 142.80,305.20 144.80,307.20 146.80,307.20 146.69,305.98 146.36,304.98 145.80,304.20 145.02,303.64 144.02,303.31"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="153.20,307.20 155.20,307.20 157.20,305.20 157.20,303.20 155.98,303.31 154.98,303.64 154.20,304.20 153.64,304.98 153.31,305.98"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="157.20,296.80 157.20,294.80 155.20,292.80 153.20,292.80 153.31,294.02 153.64,295.02 154.20,295.80 154.98,296.36 155.98,296.69"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="146.80,292.80 144.80,292.80 142.80,294.80 142.80,296.80 144.02,296.69 145.02,296.36 145.80,295.80 146.36,295.02 146.69,294.02"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="157.20,451.60 142.80,451.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="157.20,451.60 153.35,451.05 153.20,450.96"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="153.20,450.96 150.60,449.40 148.95,446.65 148.40,442.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="151.60,442.80 151.95,445.25 153.00,447.00 154.75,448.05 157.20,448.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="151.60,442.80 151.05,446.65 149.40,449.40 146.65,451.05 142.80,451.60"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="142.80,448.40 145.25,448.05 147.00,447.00 147.12,446.80"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="142.80,448.40 157.20,448.40"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="147.12,446.80 148.05,445.25 148.40,442.80"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="155.20,446.80 155.20,453.20" outlineShape="157.20,446.80 157.20,453.20 153.20,453.20 153.20,442.80 153.31,444.02 153.64,445.02 154.20,445.80 154.98,446.36 155.98,446.69"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.80,444.80 153.20,444.80" outlineShape="146.70,442.80 153.30,442.80 157.20,446.80 157.20,444.80 155.20,442.80 153.20,442.80 157.20,446.80 142.80,446.80 144.02,446.69 145.02,446.36 145.80,445.80 146.36,445.02 146.69,444.02"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.80,453.20 144.80,446.80" outlineShape="142.80,453.20 142.80,446.80 146.80,442.80 144.80,442.80 142.80,444.80 142.80,446.80 146.80,442.80 146.80,453.20"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="146.80,453.20 142.80,453.20 142.80,455.20 157.20,455.20 157.20,453.20 153.20,453.20"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="157.20,446.80 157.20,444.80 155.20,442.80 153.20,442.80 153.31,444.02 153.64,445.02 154.20,445.80 154.98,446.36 155.98,446.69"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="146.80,442.80 144.80,442.80 142.80,444.80 142.80,446.80 144.02,446.69 145.02,446.36 145.80,445.80 146.36,445.02 146.69,444.02"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="295.20,6.70 294.85,4.47 293.80,2.87 293.60,2.77"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="8.58" length="12.46" width="3.20" shape="298.40,6.70 299.15,3.07 301.40,0.48 305.15,-1.08 306.40,-1.20"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="293.60,2.77 292.05,1.92 289.60,1.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="8.58" length="4.02" width="3.20" shape="306.40,-1.20 310.40,-1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="310.40,1.60 307.95,1.92 306.52,2.70"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="310.40,1.60 289.60,1.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="306.52,2.70 306.20,2.88 305.15,4.47 304.80,6.70"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="289.60,-1.60 310.40,-1.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="289.60,-1.60 294.85,-1.08 295.21,-0.93"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="295.21,-0.93 298.60,0.48 300.85,3.07 301.60,6.70"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="306.40,4.70 293.60,4.70" outlineShape="306.40,6.70 293.60,6.70 293.49,5.63 293.16,4.76 292.60,4.08 291.82,3.59 291.38,3.46 293.60,2.70 306.40,2.70 308.62,3.46 308.18,3.59 307.40,4.08 306.84,4.76 306.51,5.63"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="308.40,-3.20 308.40,3.20" outlineShape="310.40,-3.20 310.40,3.20 306.40,6.70 308.90,6.70 310.40,5.20 310.40,3.20 306.40,6.70 306.40,-3.20"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="291.60,3.20 291.60,-3.20" outlineShape="289.60,3.20 289.60,-3.20 293.60,-3.20 293.60,6.70 293.49,5.63 293.16,4.76 292.60,4.08 291.82,3.59 290.82,3.30"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="289.60,3.20 289.60,5.20 291.10,6.70 293.60,6.70 293.49,5.63 293.16,4.76 292.60,4.08 291.82,3.59 290.82,3.30"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="306.40,6.70 308.90,6.70 310.40,5.20 310.40,3.20 309.18,3.30 308.18,3.59 307.40,4.08 306.84,4.76 306.51,5.63"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="306.40,-3.20 310.40,-3.20 310.40,-5.20 289.60,-5.20 289.60,-3.20 293.60,-3.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="295.20,160.40 294.85,157.95 293.80,156.20 293.60,156.08"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="295.20,160.40 295.20,139.60"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="298.40,160.40 298.40,139.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="298.40,160.40 299.11,155.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="293.60,156.08 292.05,155.15 289.60,154.80"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="299.11,155.44 299.15,155.15 301.40,151.40 305.15,149.15 310.40,148.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="310.40,154.80 307.95,155.15 306.20,156.20 306.08,156.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="310.40,154.80 289.60,154.80"/>
        <lane id=":C1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="310.40,151.60 289.60,151.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="310.40,151.60 305.44,150.89"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="306.08,156.40 305.15,157.95 304.80,160.40"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="305.44,150.89 305.15,150.85 301.40,148.60 299.15,144.85 298.40,139.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="304.80,139.60 305.15,142.05 306.20,143.80 306.40,143.92"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="304.80,139.60 304.80,160.40"/>
        <lane id=":C1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="301.60,139.60 301.60,160.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="301.60,139.60 300.89,144.56"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="306.40,143.92 307.95,144.85 310.40,145.20"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="300.89,144.56 300.85,144.85 298.60,148.60 294.85,150.85 289.60,151.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="289.60,145.20 292.05,144.85 293.80,143.80 293.92,143.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="289.60,145.20 310.40,145.20"/>
        <lane id=":C1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="289.60,148.40 310.40,148.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="289.60,148.40 294.56,149.11"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="293.92,143.60 294.85,142.05 295.20,139.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="294.56,149.11 294.85,149.15 298.60,151.40 300.85,155.15 301.60,160.40"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="306.40,158.40 293.60,158.40" outlineShape="306.40,160.40 293.60,160.40 289.60,156.40 289.60,158.90 291.10,160.40 293.60,160.40 289.60,156.40 310.40,156.40 309.18,156.51 308.18,156.84 307.40,157.40 306.84,158.18 306.51,159.18"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="308.40,143.60 308.40,156.40" outlineShape="310.40,143.50 310.40,156.50 306.40,160.40 308.90,160.40 310.40,158.90 310.40,156.40 306.40,160.40 306.40,139.60 306.51,140.82 306.84,141.82 307.40,142.60 308.18,143.16 309.18,143.49"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="293.60,141.60 306.40,141.60" outlineShape="293.60,139.60 306.40,139.60 310.40,143.60 310.40,141.10 308.90,139.60 306.40,139.60 310.40,143.60 289.60,143.60 290.82,143.49 291.82,143.16 292.60,142.60 293.16,141.82 293.49,140.82"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="291.60,156.40 291.60,143.60" outlineShape="289.60,156.50 289.60,143.50 293.60,139.60 291.10,139.60 289.60,141.10 289.60,143.60 293.60,139.60 293.60,160.40 293.49,159.18 293.16,158.18 292.60,157.40 291.82,156.84 290.82,156.51"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="289.60,156.40 289.60,158.90 291.10,160.40 293.60,160.40 293.49,159.18 293.16,158.18 292.60,157.40 291.82,156.84 290.82,156.51"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="306.40,160.40 308.90,160.40 310.40,158.90 310.40,156.40 309.18,156.51 308.18,156.84 307.40,157.40 306.84,158.18 306.51,159.18"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="310.40,143.60 310.40,141.10 308.90,139.60 306.40,139.60 306.51,140.82 306.84,141.82 307.40,142.60 308.18,143.16 309.18,143.49"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="293.60,139.60 291.10,139.60 289.60,141.10 289.60,143.60 290.82,143.49 291.82,143.16 292.60,142.60 293.16,141.82 293.49,140.82"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="7.34" length="7.71" width="3.20" shape="295.20,306.70 294.62,304.47 292.89,302.88 289.99,301.92"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.16" width="3.20" shape="295.20,306.70 294.58,302.04 292.71,297.28 289.59,292.43 287.88,290.50"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="13.89" length="24.45" width="3.20" shape="295.20,306.70 295.20,282.25"/>
        <lane id=":C2_2_1" index="1" disallow="pedestrian" speed="13.89" length="24.45" width="3.20" shape="298.40,306.70 298.40,282.25"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="8.58" length="3.50" width="3.20" shape="298.40,306.70 299.11,303.27"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" disallow="pedestrian" speed="7.34" length="4.06" width="3.20" shape="289.99,301.92 285.95,301.60"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" width="3.20" shape="287.88,290.50 285.23,287.49"/>
    </edge>
    <edge id=":C2_24" function="internal">
        <lane id=":C2_24_0" index="0" disallow="pedestrian" speed="8.58" length="12.98" width="3.20" shape="299.11,303.27 299.15,303.07 301.40,300.48 305.15,298.92 310.40,298.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="310.40,301.60 307.95,301.92 306.52,302.70"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="13.89" length="24.45" width="3.20" shape="310.40,301.60 285.95,301.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" width="3.20" shape="310.40,301.60 305.79,300.89"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="10.57" length="3.22" width="3.20" shape="310.40,301.60 307.26,300.88"/>
    </edge>
    <edge id=":C2_25" function="internal">
        <lane id=":C2_25_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="306.52,302.70 306.20,302.88 305.15,304.47 304.80,306.70"/>
    </edge>
    <edge id=":C2_26" function="internal">
        <lane id=":C2_26_0" index="0" disallow="pedestrian" speed="13.89" length="24.84" width="3.20" shape="305.79,300.89 304.68,300.72 298.58,298.07 292.09,293.67 285.23,287.49"/>
    </edge>
    <edge id=":C2_27" function="internal">
        <lane id=":C2_27_0" index="0" disallow="pedestrian" speed="10.57" length="22.34" width="3.20" shape="307.26,300.88 305.15,300.39 301.40,296.76 299.15,290.71 298.40,282.25"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="9.03" length="12.63" width="3.20" shape="304.80,282.25 305.15,289.31 306.20,294.36 306.40,294.71"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" disallow="pedestrian" speed="13.89" length="24.45" width="3.20" shape="304.80,282.25 304.80,306.70"/>
        <lane id=":C2_10_1" index="1" disallow="pedestrian" speed="13.89" length="24.45" width="3.20" shape="301.60,282.25 301.60,306.70"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="11.10" length="6.15" width="3.20" shape="301.60,282.25 300.89,288.36"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="8.00" length="2.74" width="3.20" shape="301.60,282.25 300.87,284.89"/>
    </edge>
    <edge id=":C2_28" function="internal">
        <lane id=":C2_28_0" index="0" disallow="pedestrian" speed="9.03" length="5.75" width="3.20" shape="306.40,294.71 307.95,297.39 310.40,298.40"/>
    </edge>
    <edge id=":C2_29" function="internal">
        <lane id=":C2_29_0" index="0" disallow="pedestrian" speed="11.10" length="22.14" width="3.20" shape="300.89,288.36 300.62,290.71 297.69,296.76 292.79,300.39 285.95,301.60"/>
    </edge>
    <edge id=":C2_30" function="internal">
        <lane id=":C2_30_0" index="0" disallow="pedestrian" speed="8.00" length="19.96" width="3.20" shape="300.87,284.89 299.99,288.04 295.95,290.98 290.64,290.87 285.23,287.49"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" disallow="pedestrian" speed="6.29" length="1.62" width="3.20" shape="287.49,285.23 288.76,286.25"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="13.89" length="22.95" width="3.20" shape="287.49,285.23 293.86,290.99 299.80,295.11 305.32,297.58 306.40,297.75"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="13.89" length="22.05" width="3.20" shape="287.49,285.23 293.67,291.86 298.07,297.65 300.72,302.60 300.74,302.70"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="7.83" length="17.45" width="3.20" shape="287.49,285.23 291.26,290.51 292.57,295.84 290.95,299.95 289.95,300.28"/>
    </edge>
    <edge id=":C2_31" function="internal">
        <lane id=":C2_31_0" index="0" disallow="pedestrian" speed="6.29" length="11.75" width="3.20" shape="288.76,286.25 290.87,287.93 293.27,288.34 294.72,286.44 295.20,282.25"/>
    </edge>
    <edge id=":C2_32" function="internal">
        <lane id=":C2_32_0" index="0" disallow="pedestrian" speed="13.89" length="4.05" width="3.20" shape="306.40,297.75 310.40,298.40"/>
    </edge>
    <edge id=":C2_33" function="internal">
        <lane id=":C2_33_0" index="0" disallow="pedestrian" speed="13.89" length="4.09" width="3.20" shape="300.74,302.70 301.60,306.70"/>
    </edge>
    <edge id=":C2_34" function="internal">
        <lane id=":C2_34_0" index="0" disallow="pedestrian" speed="7.83" length="4.21" width="3.20" shape="289.95,300.28 285.95,301.60"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.85" length="12.21" width="3.20" shape="285.95,298.40 289.72,297.72 290.86,295.67 289.37,292.27 287.86,290.52"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="9.58" length="16.78" width="3.20" shape="285.95,298.40 289.99,297.39 292.89,294.36 294.62,289.31 294.87,286.25"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" disallow="pedestrian" speed="13.89" length="24.45" width="3.20" shape="285.95,298.40 310.40,298.40"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" disallow="pedestrian" speed="9.33" length="7.40" width="3.20" shape="285.95,298.40 292.79,298.92 293.30,299.08"/>
    </edge>
    <edge id=":C2_35" function="internal">
        <lane id=":C2_35_0" index="0" disallow="pedestrian" speed="6.85" length="4.01" width="3.20" shape="287.86,290.52 285.23,287.49"/>
    </edge>
    <edge id=":C2_36" function="internal">
        <lane id=":C2_36_0" index="0" disallow="pedestrian" speed="9.58" length="4.01" width="3.20" shape="294.87,286.25 295.20,282.25"/>
    </edge>
    <edge id=":C2_37" function="internal">
        <lane id=":C2_37_0" index="0" disallow="pedestrian" speed="9.33" length="12.28" width="3.20" shape="293.30,299.08 297.69,300.47 300.62,303.07 301.60,306.70"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="306.40,304.70 293.60,304.70" outlineShape="306.40,306.70 293.60,306.70 293.39,305.63 292.75,304.76 291.69,304.08 291.20,303.92 293.60,302.70 306.40,302.70 308.62,303.46 308.18,303.59 307.40,304.08 306.84,304.76 306.51,305.63"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2RW RWC2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="308.40,296.80 308.40,303.20" outlineShape="310.40,296.80 310.40,303.20 309.18,303.30 308.18,303.59 307.40,304.08 306.84,304.76 306.64,305.29 306.40,303.20 306.40,296.80 307.82,294.25 308.18,295.18 309.18,296.40"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="293.60,284.25 306.40,284.25" outlineShape="293.60,282.25 306.40,282.25 306.50,286.25 293.60,286.25 291.60,286.11 292.36,286.12 293.05,285.49 293.46,284.19"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B1 B1C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="285.51,290.04 290.04,285.51" outlineShape="284.03,288.70 288.70,284.03 290.15,285.43 291.39,286.10 292.26,286.12 286.78,291.60 286.42,291.12"/>
    </edge>
    <edge id=":C2_c4" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c4_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="287.95,303.20 287.95,296.80" outlineShape="285.95,303.20 285.95,296.80 287.65,296.57 288.55,295.89 288.65,294.76 289.95,296.80 289.95,303.20 289.95,303.55 288.28,303.30"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.10" width="4.00" shape="285.95,303.20 285.95,305.20 291.10,306.70 293.60,306.70 293.39,305.63 292.75,304.76 291.69,304.08 290.20,303.59 288.28,303.30"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="306.40,306.70 308.90,306.70 310.40,305.20 310.40,303.20 309.18,303.30 308.18,303.59 307.40,304.08 306.84,304.76 306.51,305.63"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.66" width="4.00" shape="310.40,296.80 310.40,294.80 308.90,282.25 306.40,282.25 306.51,286.69 306.84,290.33 307.40,293.16 308.18,295.18 309.18,296.40"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="293.60,282.25 291.10,282.25 290.04,282.69 288.63,284.10 290.15,285.43 291.39,286.10 292.36,286.12 293.05,285.49 293.46,284.19"/>
    </edge>
    <edge id=":C2_w4" function="walkingarea">
        <lane id=":C2_w4_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="284.10,288.63 282.69,290.04 285.95,294.80 285.95,296.80 287.65,296.57 288.55,295.89 288.65,294.76 287.94,293.17 286.42,291.12"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="310.40,451.60 289.60,451.60"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="310.40,451.60 305.15,451.08 304.79,450.93"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="304.79,450.93 301.40,449.53 299.15,446.93 298.40,443.30"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="304.80,443.30 305.15,445.53 306.20,447.12 306.40,447.23"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="8.58" length="12.46" width="3.20" shape="301.60,443.30 300.85,446.93 298.60,449.52 294.85,451.08 293.60,451.20"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="306.40,447.23 307.95,448.08 310.40,448.40"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="8.58" length="4.02" width="3.20" shape="293.60,451.20 289.60,451.60"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="289.60,448.40 292.05,448.08 293.48,447.30"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="289.60,448.40 310.40,448.40"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="293.48,447.30 293.80,447.12 294.85,445.53 295.20,443.30"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="308.40,446.80 308.40,453.20" outlineShape="310.40,446.80 310.40,453.20 306.40,453.20 306.40,443.30 306.51,444.37 306.84,445.24 307.40,445.92 308.18,446.41 309.18,446.70"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="293.60,445.30 306.40,445.30" outlineShape="293.60,443.30 306.40,443.30 306.51,444.37 306.84,445.24 307.40,445.92 308.18,446.41 308.62,446.54 306.40,447.30 293.60,447.30 291.38,446.54 291.82,446.41 292.60,445.92 293.16,445.24 293.49,444.37"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="291.60,453.20 291.60,446.80" outlineShape="289.60,453.20 289.60,446.80 293.60,443.30 291.10,443.30 289.60,444.80 289.60,446.80 293.60,443.30 293.60,453.20"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="293.60,453.20 289.60,453.20 289.60,455.20 310.40,455.20 310.40,453.20 306.40,453.20"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="310.40,446.80 310.40,444.80 308.90,443.30 306.40,443.30 306.51,444.37 306.84,445.24 307.40,445.92 308.18,446.41 309.18,446.70"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="293.60,443.30 291.10,443.30 289.60,444.80 289.60,446.80 290.82,446.70 291.82,446.41 292.60,445.92 293.16,445.24 293.49,444.37"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="448.40,7.20 448.05,4.75 447.00,3.00 445.25,1.95 442.80,1.60"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="448.40,7.20 448.95,3.35 450.60,0.60 453.35,-1.05 457.20,-1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="457.20,1.60 454.75,1.95 453.00,3.00 452.88,3.20"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="457.20,1.60 442.80,1.60"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="452.88,3.20 451.95,4.75 451.60,7.20"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="442.80,-1.60 457.20,-1.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="442.80,-1.60 446.65,-1.05 446.80,-0.96"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="446.80,-0.96 449.40,0.60 451.05,3.35 451.60,7.20"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="453.20,5.20 446.80,5.20" outlineShape="453.20,7.20 446.80,7.20 442.80,3.20 442.80,5.20 444.80,7.20 446.80,7.20 442.80,3.20 457.20,3.20 455.98,3.31 454.98,3.64 454.20,4.20 453.64,4.98 453.31,5.98"/>
    </edge>
    <edge id=":D0_c1" function="crossing" crossingEdges="D0E0 E0D0">
        <lane id=":D0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="455.20,-3.20 455.20,3.20" outlineShape="457.20,-3.20 457.20,3.20 455.98,3.31 454.98,3.64 454.20,4.20 453.64,4.98 453.53,5.31 453.20,3.20 453.20,-3.20"/>
    </edge>
    <edge id=":D0_c2" function="crossing" crossingEdges="D0C0 C0D0">
        <lane id=":D0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="444.80,3.20 444.80,-3.20" outlineShape="442.80,3.20 442.80,-3.20 446.80,-5.20 442.80,-5.20 442.80,-3.20 446.80,-3.20 446.80,3.20 446.47,5.31 446.36,4.98 445.80,4.20 445.02,3.64 444.02,3.31"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="442.80,3.20 442.80,5.20 444.80,7.20 446.80,7.20 446.69,5.98 446.36,4.98 445.80,4.20 445.02,3.64 444.02,3.31"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="453.20,7.20 455.20,7.20 457.20,5.20 457.20,3.20 455.98,3.31 454.98,3.64 454.20,4.20 453.64,4.98 453.31,5.98"/>
    </edge>
    <edge id=":D0_w2" function="walkingarea">
        <lane id=":D0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="453.20,-3.20 457.20,-3.20 457.20,-5.20 442.80,-5.20 442.80,-3.20 446.80,-3.20"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="448.40,160.40 448.08,157.95 447.30,156.52"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="448.40,160.40 448.40,139.60"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="448.40,160.40 448.92,155.15 449.07,154.79"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="447.30,156.52 447.12,156.20 445.53,155.15 443.30,154.80"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="449.07,154.79 450.47,151.40 453.07,149.15 456.70,148.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="456.70,154.80 454.47,155.15 452.88,156.20 452.77,156.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="456.70,154.80 443.30,154.80"/>
        <lane id=":D1_4_1" index="1" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="456.70,151.60 443.30,151.60"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian" speed="8.58" length="3.50" width="3.20" shape="456.70,151.60 453.27,150.89"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="452.77,156.40 451.92,157.95 451.60,160.40"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian" speed="8.58" length="12.98" width="3.20" shape="453.27,150.89 453.07,150.85 450.48,148.60 448.92,144.85 448.40,139.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="451.60,139.60 451.92,142.05 452.70,143.48"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="451.60,139.60 451.60,160.40"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="451.60,139.60 451.08,144.85 450.93,145.21"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="452.70,143.48 452.88,143.80 454.47,144.85 456.70,145.20"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="450.93,145.21 449.53,148.60 446.93,150.85 443.30,151.60"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="443.30,145.20 445.53,144.85 447.12,143.80 447.23,143.60"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="443.30,145.20 456.70,145.20"/>
        <lane id=":D1_11_1" index="1" disallow="pedestrian" speed="13.89" length="13.40" width="3.20" shape="443.30,148.40 456.70,148.40"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian" speed="8.58" length="3.50" width="3.20" shape="443.30,148.40 446.73,149.11"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="447.23,143.60 448.08,142.05 448.40,139.60"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" disallow="pedestrian" speed="8.58" length="12.98" width="3.20" shape="446.73,149.11 446.93,149.15 449.52,151.40 451.08,155.15 451.60,160.40"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1RS RSD1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="453.20,158.40 446.80,158.40" outlineShape="453.20,160.40 446.80,160.40 443.30,156.40 443.30,158.90 444.80,160.40 446.80,160.40 443.30,156.40 456.70,156.40 455.63,156.51 454.76,156.84 454.08,157.40 453.59,158.18 453.30,159.18"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1E1 E1D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="454.70,143.60 454.70,156.40" outlineShape="456.70,143.50 456.70,156.50 455.63,156.51 454.76,156.84 454.08,157.40 453.59,158.18 453.46,158.62 452.70,156.40 452.70,143.60 453.46,141.38 453.59,141.82 454.08,142.60 454.76,143.16 455.63,143.49"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="446.80,141.60 453.20,141.60" outlineShape="446.80,139.60 453.20,139.60 456.70,143.60 456.70,141.10 455.20,139.60 453.20,139.60 456.70,143.60 443.30,143.60 444.37,143.49 445.24,143.16 445.92,142.60 446.41,141.82 446.70,140.82"/>
    </edge>
    <edge id=":D1_c3" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="445.30,156.40 445.30,143.60" outlineShape="443.30,156.50 443.30,143.50 444.37,143.49 445.24,143.16 445.92,142.60 446.41,141.82 446.54,141.38 447.30,143.60 447.30,156.40 446.54,158.62 446.41,158.18 445.92,157.40 445.24,156.84 444.37,156.51"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="443.30,156.40 443.30,158.90 444.80,160.40 446.80,160.40 446.70,159.18 446.41,158.18 445.92,157.40 445.24,156.84 444.37,156.51"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="453.20,160.40 455.20,160.40 456.70,158.90 456.70,156.40 455.63,156.51 454.76,156.84 454.08,157.40 453.59,158.18 453.30,159.18"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="456.70,143.60 456.70,141.10 455.20,139.60 453.20,139.60 453.30,140.82 453.59,141.82 454.08,142.60 454.76,143.16 455.63,143.49"/>
    </edge>
    <edge id=":D1_w3" function="walkingarea">
        <lane id=":D1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="446.80,139.60 444.80,139.60 443.30,141.10 443.30,143.60 444.37,143.49 445.24,143.16 445.92,142.60 446.41,141.82 446.70,140.82"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="457.20,451.60 442.80,451.60"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="457.20,451.60 453.35,451.05 453.20,450.96"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="453.20,450.96 450.60,449.40 448.95,446.65 448.40,442.80"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="451.60,442.80 451.95,445.25 453.00,447.00 454.75,448.05 457.20,448.40"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="451.60,442.80 451.05,446.65 449.40,449.40 446.65,451.05 442.80,451.60"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="442.80,448.40 445.25,448.05 447.00,447.00 447.12,446.80"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="442.80,448.40 457.20,448.40"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="447.12,446.80 448.05,445.25 448.40,442.80"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3E3 E3D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="455.20,446.80 455.20,453.20" outlineShape="457.20,446.80 457.20,453.20 453.20,453.20 453.20,442.80 453.31,444.02 453.64,445.02 454.20,445.80 454.98,446.36 455.98,446.69"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3RN RND3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="446.80,444.80 453.20,444.80" outlineShape="446.80,442.80 453.20,442.80 457.20,446.80 457.20,444.80 455.20,442.80 453.20,442.80 457.20,446.80 442.80,446.80 444.02,446.69 445.02,446.36 445.80,445.80 446.36,445.02 446.69,444.02"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="444.80,453.20 444.80,446.80" outlineShape="442.80,453.20 442.80,446.80 446.80,442.80 444.80,442.80 442.80,444.80 442.80,446.80 446.80,442.80 446.80,453.20"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="446.80,453.20 442.80,453.20 442.80,455.20 457.20,455.20 457.20,453.20 453.20,453.20"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="457.20,446.80 457.20,444.80 455.20,442.80 453.20,442.80 453.31,444.02 453.64,445.02 454.20,445.80 454.98,446.36 455.98,446.69"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="446.80,442.80 444.80,442.80 442.80,444.80 442.80,446.80 444.02,446.69 445.02,446.36 445.80,445.80 446.36,445.02 446.69,444.02"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="598.40,5.20 598.17,3.62 597.50,2.50 596.38,1.82 594.80,1.60"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="594.80,-1.60 597.77,-1.18 599.90,0.10 601.18,2.22 601.60,5.20"/>
    </edge>
    <edge id=":E0_c0" function="crossing" crossingEdges="E0E1 E1E0">
        <lane id=":E0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="603.20,3.20 596.80,3.20" outlineShape="603.20,5.20 596.80,5.20 594.80,3.20 594.80,5.20 596.80,5.20 596.80,1.20 603.20,1.20 604.64,1.20 604.04,-0.58 602.60,-2.60 600.58,-4.04 597.98,-4.91 594.80,-5.20 594.80,-3.20 597.37,-2.97 599.47,-2.27 601.10,-1.10 602.27,0.53 602.97,2.63"/>
    </edge>
    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="594.80,3.20 594.80,5.20 596.80,5.20 596.74,4.59 596.58,4.09 596.30,3.70 595.91,3.42 595.41,3.26"/>
    </edge>
    <edge id=":E0_w1" function="walkingarea">
        <lane id=":E0_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="603.20,5.20 605.20,5.20 604.91,2.02 604.04,-0.58 602.60,-2.60 600.58,-4.04 597.98,-4.91 594.80,-5.20 594.80,-3.20 597.37,-2.97 599.47,-2.27 601.10,-1.10 602.27,0.53 602.97,2.63"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" disallow="pedestrian" speed="6.38" length="4.10" width="3.20" shape="598.40,160.40 598.08,157.95 597.30,156.52"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="598.40,160.40 598.40,139.60"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" disallow="pedestrian" speed="6.38" length="4.53" width="3.20" shape="597.30,156.52 597.12,156.20 595.53,155.15 593.30,154.80"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="601.60,139.60 601.60,160.40"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" disallow="pedestrian" speed="8.58" length="5.66" width="3.20" shape="601.60,139.60 601.08,144.85 600.93,145.21"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" disallow="pedestrian" speed="8.58" length="10.82" width="3.20" shape="600.93,145.21 599.53,148.60 596.93,150.85 593.30,151.60"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" disallow="pedestrian" speed="6.38" length="4.39" width="3.20" shape="593.30,145.20 595.53,144.85 597.12,143.80 597.23,143.60"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" disallow="pedestrian" speed="8.58" length="12.46" width="3.20" shape="593.30,148.40 596.93,149.15 599.52,151.40 601.08,155.15 601.20,156.40"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" disallow="pedestrian" speed="6.38" length="4.24" width="3.20" shape="597.23,143.60 598.08,142.05 598.40,139.60"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" disallow="pedestrian" speed="8.58" length="4.02" width="3.20" shape="601.20,156.40 601.60,160.40"/>
    </edge>
    <edge id=":E1_c0" function="crossing" crossingEdges="E1E2 E2E1">
        <lane id=":E1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="603.20,158.40 596.80,158.40" outlineShape="603.20,160.40 596.80,160.40 593.30,156.40 593.30,158.90 594.80,160.40 596.80,160.40 593.30,156.40 603.20,156.40"/>
    </edge>
    <edge id=":E1_c1" function="crossing" crossingEdges="E1E0 E0E1">
        <lane id=":E1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.80,141.60 603.20,141.60" outlineShape="596.80,139.60 603.20,139.60 603.20,143.60 593.30,143.60 594.37,143.49 595.24,143.16 595.92,142.60 596.41,141.82 596.70,140.82"/>
    </edge>
    <edge id=":E1_c2" function="crossing" crossingEdges="E1D1 D1E1">
        <lane id=":E1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="595.30,156.40 595.30,143.60" outlineShape="593.30,156.50 593.30,143.50 594.37,143.49 595.24,143.16 595.92,142.60 596.41,141.82 596.54,141.38 597.30,143.60 597.30,156.40 596.54,158.62 596.41,158.18 595.92,157.40 595.24,156.84 594.37,156.51"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="593.30,156.40 593.30,158.90 594.80,160.40 596.80,160.40 596.70,159.18 596.41,158.18 595.92,157.40 595.24,156.84 594.37,156.51"/>
    </edge>
    <edge id=":E1_w1" function="walkingarea">
        <lane id=":E1_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="603.20,156.40 603.20,160.40 605.20,160.40 605.20,139.60 603.20,139.60 603.20,143.60"/>
    </edge>
    <edge id=":E1_w2" function="walkingarea">
        <lane id=":E1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="596.80,139.60 594.80,139.60 593.30,141.10 593.30,143.60 594.37,143.49 595.24,143.16 595.92,142.60 596.41,141.82 596.70,140.82"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="598.40,307.20 598.05,304.75 597.00,303.00 596.80,302.88"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="598.40,307.20 598.40,292.80"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="596.80,302.88 595.25,301.95 592.80,301.60"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="601.60,292.80 601.60,307.20"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="601.60,292.80 601.05,296.65 600.96,296.80"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="600.96,296.80 599.40,299.40 596.65,301.05 592.80,301.60"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="592.80,298.40 595.25,298.05 597.00,297.00 598.05,295.25 598.40,292.80"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="592.80,298.40 596.65,298.95 599.40,300.60 601.05,303.35 601.60,307.20"/>
    </edge>
    <edge id=":E2_c0" function="crossing" crossingEdges="E2E3 E3E2">
        <lane id=":E2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="603.20,305.20 596.80,305.20" outlineShape="603.20,307.20 596.80,307.20 592.80,303.20 592.80,305.20 594.80,307.20 596.80,307.20 592.80,303.20 603.20,303.20"/>
    </edge>
    <edge id=":E2_c1" function="crossing" crossingEdges="E2E1 E1E2">
        <lane id=":E2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.80,294.80 603.20,294.80" outlineShape="596.80,292.80 603.20,292.80 603.20,296.80 592.80,296.80 594.02,296.69 595.02,296.36 595.80,295.80 596.36,295.02 596.69,294.02"/>
    </edge>
    <edge id=":E2_c2" function="crossing" crossingEdges="E2RE REE2">
        <lane id=":E2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="594.80,303.20 594.80,296.80" outlineShape="592.80,303.20 592.80,296.80 596.80,292.80 594.80,292.80 592.80,294.80 592.80,296.80 596.80,292.80 596.80,307.20 596.69,305.98 596.36,304.98 595.80,304.20 595.02,303.64 594.02,303.31"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="592.80,303.20 592.80,305.20 594.80,307.20 596.80,307.20 596.69,305.98 596.36,304.98 595.80,304.20 595.02,303.64 594.02,303.31"/>
    </edge>
    <edge id=":E2_w1" function="walkingarea">
        <lane id=":E2_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="603.20,303.20 603.20,307.20 605.20,307.20 605.20,292.80 603.20,292.80 603.20,296.80"/>
    </edge>
    <edge id=":E2_w2" function="walkingarea">
        <lane id=":E2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="596.80,292.80 594.80,292.80 592.80,294.80 592.80,296.80 594.02,296.69 595.02,296.36 595.80,295.80 596.36,295.02 596.69,294.02"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="601.60,444.80 601.17,447.78 599.90,449.90 597.78,451.18 594.80,451.60"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="594.80,448.40 596.37,448.18 597.50,447.50 598.17,446.38 598.40,444.80"/>
    </edge>
    <edge id=":E3_c0" function="crossing" crossingEdges="E3E2 E2E3">
        <lane id=":E3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.80,446.80 603.20,446.80" outlineShape="596.80,444.80 603.20,444.80 604.64,448.80 604.91,447.98 605.20,444.80 603.20,444.80 603.20,448.80 596.80,448.80 594.80,446.80 595.41,446.74 595.91,446.58 596.30,446.30 596.58,445.91 596.74,445.41"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="594.80,453.20 594.80,455.20 597.98,454.91 600.58,454.04 602.60,452.60 604.04,450.58 604.91,447.98 605.20,444.80 603.20,444.80 602.97,447.37 602.27,449.47 601.10,451.10 599.47,452.27 597.37,452.97"/>
    </edge>
    <edge id=":E3_w1" function="walkingarea">
        <lane id=":E3_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="596.80,444.80 594.80,444.80 594.80,446.80 595.41,446.74 595.91,446.58 596.30,446.30 596.58,445.91 596.74,445.41"/>
    </edge>
    <edge id=":RE_0" function="internal">
        <lane id=":RE_0_0" index="0" disallow="pedestrian" speed="6.38" length="7.79" width="3.20" shape="479.45,301.60 477.37,301.89 475.80,302.76 474.74,304.20 474.18,306.22"/>
    </edge>
    <edge id=":RE_1" function="internal">
        <lane id=":RE_1_0" index="0" disallow="pedestrian" speed="6.38" length="3.30" width="3.20" shape="474.18,293.78 474.74,295.80 475.45,296.77"/>
    </edge>
    <edge id=":RE_2" function="internal">
        <lane id=":RE_2_0" index="0" disallow="pedestrian" speed="13.89" length="12.51" width="3.20" shape="474.18,293.78 474.64,297.46 474.79,300.00 474.64,302.54 474.18,306.22"/>
    </edge>
    <edge id=":RE_3" function="internal">
        <lane id=":RE_3_0" index="0" disallow="pedestrian" speed="6.38" length="4.48" width="3.20" shape="475.45,296.77 475.80,297.24 477.37,298.11 479.45,298.40"/>
    </edge>
    <edge id=":RE_c0" function="crossing" crossingEdges="REE2 E2RE">
        <lane id=":RE_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="477.45,296.80 477.45,303.20" outlineShape="479.45,296.80 479.45,303.20 478.44,303.29 477.59,303.56 476.90,304.01 476.36,304.64 475.99,305.45 475.45,303.20 475.45,296.80 475.99,294.55 476.36,295.36 476.90,295.99 477.59,296.44 478.44,296.71"/>
    </edge>
    <edge id=":RE_w0" function="walkingarea">
        <lane id=":RE_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="475.76,306.43 477.75,306.69 479.45,305.20 479.45,303.20 478.44,303.29 477.59,303.56 476.90,304.01 476.36,304.64 475.99,305.45"/>
    </edge>
    <edge id=":RE_w1" function="walkingarea">
        <lane id=":RE_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="479.45,296.80 479.45,294.80 477.75,293.31 475.76,293.57 475.99,294.55 476.36,295.36 476.90,295.99 477.59,296.44 478.44,296.71"/>
    </edge>
    <edge id=":RN_0" function="internal">
        <lane id=":RN_0_0" index="0" disallow="pedestrian" speed="6.38" length="7.79" width="3.20" shape="448.40,329.45 448.11,327.37 447.24,325.80 445.80,324.74 443.78,324.18"/>
    </edge>
    <edge id=":RN_1" function="internal">
        <lane id=":RN_1_0" index="0" disallow="pedestrian" speed="6.38" length="3.30" width="3.20" shape="456.22,324.18 454.20,324.74 453.23,325.45"/>
    </edge>
    <edge id=":RN_2" function="internal">
        <lane id=":RN_2_0" index="0" disallow="pedestrian" speed="13.89" length="12.51" width="3.20" shape="456.22,324.18 452.54,324.64 450.00,324.79 447.46,324.64 443.78,324.18"/>
    </edge>
    <edge id=":RN_3" function="internal">
        <lane id=":RN_3_0" index="0" disallow="pedestrian" speed="6.38" length="4.48" width="3.20" shape="453.23,325.45 452.76,325.80 451.89,327.37 451.60,329.45"/>
    </edge>
    <edge id=":RN_c0" function="crossing" crossingEdges="RND3 D3RN">
        <lane id=":RN_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="453.20,327.45 446.80,327.45" outlineShape="453.20,329.45 446.80,329.45 446.71,328.44 446.44,327.59 445.99,326.90 445.36,326.36 444.55,325.99 446.80,325.45 453.20,325.45 455.45,325.99 454.64,326.36 454.01,326.90 453.56,327.59 453.29,328.44"/>
    </edge>
    <edge id=":RN_w0" function="walkingarea">
        <lane id=":RN_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="443.57,325.76 443.31,327.75 444.80,329.45 446.80,329.45 446.71,328.44 446.44,327.59 445.99,326.90 445.36,326.36 444.55,325.99"/>
    </edge>
    <edge id=":RN_w1" function="walkingarea">
        <lane id=":RN_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="453.20,329.45 455.20,329.45 456.69,327.75 456.43,325.76 455.45,325.99 454.64,326.36 454.01,326.90 453.56,327.59 453.29,328.44"/>
    </edge>
    <edge id=":RS_0" function="internal">
        <lane id=":RS_0_0" index="0" disallow="pedestrian" speed="6.38" length="7.79" width="3.20" shape="451.60,270.55 451.89,272.63 452.76,274.20 454.20,275.26 456.22,275.82"/>
    </edge>
    <edge id=":RS_1" function="internal">
        <lane id=":RS_1_0" index="0" disallow="pedestrian" speed="6.38" length="3.30" width="3.20" shape="443.78,275.82 445.80,275.26 446.77,274.55"/>
    </edge>
    <edge id=":RS_2" function="internal">
        <lane id=":RS_2_0" index="0" disallow="pedestrian" speed="13.89" length="12.51" width="3.20" shape="443.78,275.82 447.46,275.36 450.00,275.21 452.54,275.36 456.22,275.82"/>
    </edge>
    <edge id=":RS_3" function="internal">
        <lane id=":RS_3_0" index="0" disallow="pedestrian" speed="6.38" length="4.48" width="3.20" shape="446.77,274.55 447.24,274.20 448.11,272.63 448.40,270.55"/>
    </edge>
    <edge id=":RS_c0" function="crossing" crossingEdges="RSD1 D1RS">
        <lane id=":RS_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="446.80,272.55 453.20,272.55" outlineShape="446.80,270.55 453.20,270.55 453.29,271.56 453.56,272.41 454.01,273.10 454.64,273.64 455.45,274.01 453.20,274.55 446.80,274.55 444.55,274.01 445.36,273.64 445.99,273.10 446.44,272.41 446.71,271.56"/>
    </edge>
    <edge id=":RS_w0" function="walkingarea">
        <lane id=":RS_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="456.43,274.24 456.69,272.25 455.20,270.55 453.20,270.55 453.29,271.56 453.56,272.41 454.01,273.10 454.64,273.64 455.45,274.01"/>
    </edge>
    <edge id=":RS_w1" function="walkingarea">
        <lane id=":RS_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="446.80,270.55 444.80,270.55 443.31,272.25 443.57,274.24 444.55,274.01 445.36,273.64 445.99,273.10 446.44,272.41 446.71,271.56"/>
    </edge>
    <edge id=":RW_0" function="internal">
        <lane id=":RW_0_0" index="0" disallow="pedestrian" speed="6.38" length="3.30" width="3.20" shape="425.82,306.22 425.26,304.20 424.55,303.23"/>
    </edge>
    <edge id=":RW_1" function="internal">
        <lane id=":RW_1_0" index="0" disallow="pedestrian" speed="13.89" length="12.51" width="3.20" shape="425.82,306.22 425.36,302.54 425.21,300.00 425.36,297.46 425.82,293.78"/>
    </edge>
    <edge id=":RW_3" function="internal">
        <lane id=":RW_3_0" index="0" disallow="pedestrian" speed="6.38" length="4.48" width="3.20" shape="424.55,303.23 424.20,302.76 422.63,301.89 420.55,301.60"/>
    </edge>
    <edge id=":RW_2" function="internal">
        <lane id=":RW_2_0" index="0" disallow="pedestrian" speed="6.38" length="7.79" width="3.20" shape="420.55,298.40 422.63,298.11 424.20,297.24 425.26,295.80 425.82,293.78"/>
    </edge>
    <edge id=":RW_c0" function="crossing" crossingEdges="RWC2 C2RW">
        <lane id=":RW_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="422.55,303.20 422.55,296.80" outlineShape="420.55,303.20 420.55,296.80 421.56,296.71 422.41,296.44 423.10,295.99 423.64,295.36 424.01,294.55 424.55,296.80 424.55,303.20 424.01,305.45 423.64,304.64 423.10,304.01 422.41,303.56 421.56,303.29"/>
    </edge>
    <edge id=":RW_w0" function="walkingarea">
        <lane id=":RW_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="420.55,303.20 420.55,305.20 422.25,306.69 424.24,306.43 424.01,305.45 423.64,304.64 423.10,304.01 422.41,303.56 421.56,303.29"/>
    </edge>
    <edge id=":RW_w1" function="walkingarea">
        <lane id=":RW_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="424.24,293.57 422.25,293.31 420.55,294.80 420.55,296.80 421.56,296.71 422.41,296.44 423.10,295.99 423.64,295.36 424.01,294.55"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="3" type="local">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="134.40" width="2.00" shape="4.20,5.20 4.20,139.60"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="134.40" width="3.20" shape="1.60,5.20 1.60,139.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="3" type="local">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="5.20,-4.20 142.80,-4.20"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="5.20,-1.60 142.80,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="3" type="local">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="134.40" width="2.00" shape="-4.20,139.60 -4.20,5.20"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="134.40" width="3.20" shape="-1.60,139.60 -1.60,5.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="3" type="local">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="4.20,160.40 4.20,292.80"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="1.60,160.40 1.60,292.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="5" type="avenue2">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="136.10" width="2.50" shape="6.70,142.35 142.80,142.35"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="136.10" width="3.20" shape="6.70,145.20 142.80,145.20"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.89" length="136.10" width="3.20" shape="6.70,148.40 142.80,148.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="3" type="local">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="-4.20,292.80 -4.20,160.40"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="-1.60,292.80 -1.60,160.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="3" type="local">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="4.20,307.20 4.20,444.80"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="1.60,307.20 1.60,444.80"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="3" type="local">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="7.20,295.80 142.80,295.80"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="7.20,298.40 142.80,298.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="3" type="local">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="-4.20,444.80 -4.20,307.20"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="-1.60,444.80 -1.60,307.20"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="3" type="local">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="5.20,445.80 142.80,445.80"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="5.20,448.40 142.80,448.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="3" type="local">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="142.80,4.20 5.20,4.20"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="142.80,1.60 5.20,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="3" type="local">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="131.90" width="2.00" shape="154.20,7.20 154.20,139.10"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="131.90" width="3.20" shape="151.60,7.20 151.60,139.10"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="3" type="local">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="157.20,-4.20 289.60,-4.20"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="157.20,-1.60 289.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="5" type="avenue2">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="136.10" width="2.50" shape="142.80,157.65 6.70,157.65"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="136.10" width="3.20" shape="142.80,154.80 6.70,154.80"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.89" length="136.10" width="3.20" shape="142.80,151.60 6.70,151.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="3" type="local">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="131.90" width="2.00" shape="145.80,139.10 145.80,7.20"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="131.90" width="3.20" shape="148.40,139.10 148.40,7.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="3" type="local">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="128.25" width="2.00" shape="154.20,164.55 154.20,292.80"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="128.25" width="3.20" shape="151.60,164.55 151.60,292.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="5" type="avenue2">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="121.35" width="2.50" shape="168.25,142.35 289.60,142.35"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="121.35" width="3.20" shape="168.25,145.20 289.60,145.20"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.89" length="121.35" width="3.20" shape="168.25,148.40 289.60,148.40"/>
    </edge>
    <edge id="B1C2" from="B1" to="C2" priority="3" type="local">
        <lane id="B1C2_0" index="0" allow="pedestrian" speed="13.89" length="173.06" width="2.00" shape="166.96,161.02 289.33,283.39"/>
        <lane id="B1C2_1" index="1" disallow="pedestrian" speed="13.89" length="173.06" width="3.20" shape="165.12,162.86 287.49,285.23"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="3" type="local">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="142.80,304.20 7.20,304.20"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="142.80,301.60 7.20,301.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="3" type="local">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="128.25" width="2.00" shape="145.80,292.80 145.80,164.55"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="128.25" width="3.20" shape="148.40,292.80 148.40,164.55"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="3" type="local">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="154.20,307.20 154.20,442.80"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="151.60,307.20 151.60,442.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="3" type="local">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="128.75" width="2.00" shape="157.20,295.80 285.95,295.80"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="128.75" width="3.20" shape="157.20,298.40 285.95,298.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="3" type="local">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="142.80,454.20 5.20,454.20"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="142.80,451.60 5.20,451.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="3" type="local">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="145.80,442.80 145.80,307.20"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="148.40,442.80 148.40,307.20"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="3" type="local">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="157.20,445.80 289.60,445.80"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="157.20,448.40 289.60,448.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="3" type="local">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="289.60,4.20 157.20,4.20"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="289.60,1.60 157.20,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="5" type="avenue2">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="132.90" width="2.50" shape="307.65,6.70 307.65,139.60"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="132.90" width="3.20" shape="304.80,6.70 304.80,139.60"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian" speed="13.89" length="132.90" width="3.20" shape="301.60,6.70 301.60,139.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="3" type="local">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="310.40,-4.20 442.80,-4.20"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="310.40,-1.60 442.80,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="5" type="avenue2">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="121.35" width="2.50" shape="289.60,157.65 168.25,157.65"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="121.35" width="3.20" shape="289.60,154.80 168.25,154.80"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.89" length="121.35" width="3.20" shape="289.60,151.60 168.25,151.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="5" type="avenue2">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="132.90" width="2.50" shape="292.35,139.60 292.35,6.70"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="132.90" width="3.20" shape="295.20,139.60 295.20,6.70"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian" speed="13.89" length="132.90" width="3.20" shape="298.40,139.60 298.40,6.70"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="5" type="avenue2">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="121.85" width="2.50" shape="307.65,160.40 307.65,282.25"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="121.85" width="3.20" shape="304.80,160.40 304.80,282.25"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian" speed="13.89" length="121.85" width="3.20" shape="301.60,160.40 301.60,282.25"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="5" type="avenue2">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="132.90" width="2.50" shape="310.40,142.35 443.30,142.35"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="132.90" width="3.20" shape="310.40,145.20 443.30,145.20"/>
        <lane id="C1D1_2" index="2" disallow="pedestrian" speed="13.89" length="132.90" width="3.20" shape="310.40,148.40 443.30,148.40"/>
    </edge>
    <edge id="C2B1" from="C2" to="B1" priority="3" type="local">
        <lane id="C2B1_0" index="0" allow="pedestrian" speed="13.89" length="173.06" width="2.00" shape="283.39,289.33 161.02,166.96"/>
        <lane id="C2B1_1" index="1" disallow="pedestrian" speed="13.89" length="173.06" width="3.20" shape="285.23,287.49 162.86,165.12"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="3" type="local">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="128.75" width="2.00" shape="285.95,304.20 157.20,304.20"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="128.75" width="3.20" shape="285.95,301.60 157.20,301.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="5" type="avenue2">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="121.85" width="2.50" shape="292.35,282.25 292.35,160.40"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="121.85" width="3.20" shape="295.20,282.25 295.20,160.40"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian" speed="13.89" length="121.85" width="3.20" shape="298.40,282.25 298.40,160.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="5" type="avenue2">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="136.60" width="2.50" shape="307.65,306.70 307.65,443.30"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="136.60" width="3.20" shape="304.80,306.70 304.80,443.30"/>
        <lane id="C2C3_2" index="2" disallow="pedestrian" speed="13.89" length="136.60" width="3.20" shape="301.60,306.70 301.60,443.30"/>
    </edge>
    <edge id="C2RW" from="C2" to="RW" priority="3" type="local">
        <lane id="C2RW_0" index="0" allow="pedestrian" speed="13.89" length="110.15" width="2.00" shape="310.40,295.80 420.55,295.80"/>
        <lane id="C2RW_1" index="1" disallow="pedestrian" speed="13.89" length="110.15" width="3.20" shape="310.40,298.40 420.55,298.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="3" type="local">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="289.60,454.20 157.20,454.20"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="289.60,451.60 157.20,451.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="5" type="avenue2">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="136.60" width="2.50" shape="292.35,443.30 292.35,306.70"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="136.60" width="3.20" shape="295.20,443.30 295.20,306.70"/>
        <lane id="C3C2_2" index="2" disallow="pedestrian" speed="13.89" length="136.60" width="3.20" shape="298.40,443.30 298.40,306.70"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="3" type="local">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="310.40,445.80 442.80,445.80"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="310.40,448.40 442.80,448.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="3" type="local">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="442.80,4.20 310.40,4.20"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="442.80,1.60 310.40,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="3" type="local">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="454.20,7.20 454.20,139.60"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="451.60,7.20 451.60,139.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="3" type="local">
        <lane id="D0E0_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="457.20,-4.20 594.80,-4.20"/>
        <lane id="D0E0_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="457.20,-1.60 594.80,-1.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="5" type="avenue2">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="132.90" width="2.50" shape="443.30,157.65 310.40,157.65"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="132.90" width="3.20" shape="443.30,154.80 310.40,154.80"/>
        <lane id="D1C1_2" index="2" disallow="pedestrian" speed="13.89" length="132.90" width="3.20" shape="443.30,151.60 310.40,151.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="3" type="local">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="445.80,139.60 445.80,7.20"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="448.40,139.60 448.40,7.20"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="5" type="avenue2">
        <lane id="D1E1_0" index="0" allow="pedestrian" speed="13.89" length="136.60" width="2.50" shape="456.70,142.35 593.30,142.35"/>
        <lane id="D1E1_1" index="1" disallow="pedestrian" speed="13.89" length="136.60" width="3.20" shape="456.70,145.20 593.30,145.20"/>
        <lane id="D1E1_2" index="2" disallow="pedestrian" speed="13.89" length="136.60" width="3.20" shape="456.70,148.40 593.30,148.40"/>
    </edge>
    <edge id="D1RS" from="D1" to="RS" priority="3" type="local">
        <lane id="D1RS_0" index="0" allow="pedestrian" speed="13.89" length="110.15" width="2.00" shape="454.20,160.40 454.20,270.55"/>
        <lane id="D1RS_1" index="1" disallow="pedestrian" speed="13.89" length="110.15" width="3.20" shape="451.60,160.40 451.60,270.55"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="3" type="local">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="442.80,454.20 310.40,454.20"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="442.80,451.60 310.40,451.60"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="3" type="local">
        <lane id="D3E3_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="457.20,445.80 594.80,445.80"/>
        <lane id="D3E3_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="457.20,448.40 594.80,448.40"/>
    </edge>
    <edge id="D3RN" from="D3" to="RN" priority="3" type="local">
        <lane id="D3RN_0" index="0" allow="pedestrian" speed="13.89" length="113.35" width="2.00" shape="445.80,442.80 445.80,329.45"/>
        <lane id="D3RN_1" index="1" disallow="pedestrian" speed="13.89" length="113.35" width="3.20" shape="448.40,442.80 448.40,329.45"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="3" type="local">
        <lane id="E0D0_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="594.80,4.20 457.20,4.20"/>
        <lane id="E0D0_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="594.80,1.60 457.20,1.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="3" type="local">
        <lane id="E0E1_0" index="0" allow="pedestrian" speed="13.89" length="134.40" width="2.00" shape="604.20,5.20 604.20,139.60"/>
        <lane id="E0E1_1" index="1" disallow="pedestrian" speed="13.89" length="134.40" width="3.20" shape="601.60,5.20 601.60,139.60"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="5" type="avenue2">
        <lane id="E1D1_0" index="0" allow="pedestrian" speed="13.89" length="136.60" width="2.50" shape="593.30,157.65 456.70,157.65"/>
        <lane id="E1D1_1" index="1" disallow="pedestrian" speed="13.89" length="136.60" width="3.20" shape="593.30,154.80 456.70,154.80"/>
        <lane id="E1D1_2" index="2" disallow="pedestrian" speed="13.89" length="136.60" width="3.20" shape="593.30,151.60 456.70,151.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="3" type="local">
        <lane id="E1E0_0" index="0" allow="pedestrian" speed="13.89" length="134.40" width="2.00" shape="595.80,139.60 595.80,5.20"/>
        <lane id="E1E0_1" index="1" disallow="pedestrian" speed="13.89" length="134.40" width="3.20" shape="598.40,139.60 598.40,5.20"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="3" type="local">
        <lane id="E1E2_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="604.20,160.40 604.20,292.80"/>
        <lane id="E1E2_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="601.60,160.40 601.60,292.80"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="3" type="local">
        <lane id="E2E1_0" index="0" allow="pedestrian" speed="13.89" length="132.40" width="2.00" shape="595.80,292.80 595.80,160.40"/>
        <lane id="E2E1_1" index="1" disallow="pedestrian" speed="13.89" length="132.40" width="3.20" shape="598.40,292.80 598.40,160.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="3" type="local">
        <lane id="E2E3_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="604.20,307.20 604.20,444.80"/>
        <lane id="E2E3_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="601.60,307.20 601.60,444.80"/>
    </edge>
    <edge id="E2RE" from="E2" to="RE" priority="3" type="local">
        <lane id="E2RE_0" index="0" allow="pedestrian" speed="13.89" length="113.35" width="2.00" shape="592.80,304.20 479.45,304.20"/>
        <lane id="E2RE_1" index="1" disallow="pedestrian" speed="13.89" length="113.35" width="3.20" shape="592.80,301.60 479.45,301.60"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="3" type="local">
        <lane id="E3D3_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="594.80,454.20 457.20,454.20"/>
        <lane id="E3D3_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="594.80,451.60 457.20,451.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="3" type="local">
        <lane id="E3E2_0" index="0" allow="pedestrian" speed="13.89" length="137.60" width="2.00" shape="595.80,444.80 595.80,307.20"/>
        <lane id="E3E2_1" index="1" disallow="pedestrian" speed="13.89" length="137.60" width="3.20" shape="598.40,444.80 598.40,307.20"/>
    </edge>
    <edge id="REE2" from="RE" to="E2" priority="3" type="local">
        <lane id="REE2_0" index="0" allow="pedestrian" speed="13.89" length="113.35" width="2.00" shape="479.45,295.80 592.80,295.80"/>
        <lane id="REE2_1" index="1" disallow="pedestrian" speed="13.89" length="113.35" width="3.20" shape="479.45,298.40 592.80,298.40"/>
    </edge>
    <edge id="RERN" from="RE" to="RN" priority="3" type="local" spreadType="center" shape="475.99,300.13 475.12,306.73 472.52,313.00 468.39,318.39 463.00,322.52 456.73,325.12 450.13,325.99">
        <lane id="RERN_0" index="0" allow="pedestrian" speed="13.89" length="28.31" width="2.00" shape="476.76,306.56 476.68,307.15 473.92,313.81 469.53,319.53 463.81,323.92 457.15,326.68 456.56,326.76"/>
        <lane id="RERN_1" index="1" disallow="pedestrian" speed="13.89" length="28.31" width="3.20" shape="474.18,306.22 474.15,306.47 471.65,312.50 467.68,317.68 462.50,321.65 456.47,324.15 456.22,324.18"/>
    </edge>
    <edge id="RND3" from="RN" to="D3" priority="3" type="local">
        <lane id="RND3_0" index="0" allow="pedestrian" speed="13.89" length="113.35" width="2.00" shape="454.20,329.45 454.20,442.80"/>
        <lane id="RND3_1" index="1" disallow="pedestrian" speed="13.89" length="113.35" width="3.20" shape="451.60,329.45 451.60,442.80"/>
    </edge>
    <edge id="RNRW" from="RN" to="RW" priority="3" type="local" spreadType="center" shape="449.87,325.99 443.27,325.12 437.00,322.52 431.61,318.39 427.48,313.00 424.88,306.73 424.01,300.13">
        <lane id="RNRW_0" index="0" allow="pedestrian" speed="13.89" length="28.31" width="2.00" shape="443.44,326.76 442.85,326.68 436.19,323.92 430.47,319.53 426.08,313.81 423.32,307.15 423.24,306.56"/>
        <lane id="RNRW_1" index="1" disallow="pedestrian" speed="13.89" length="28.31" width="3.20" shape="443.78,324.18 443.53,324.15 437.50,321.65 432.32,317.68 428.35,312.50 425.85,306.47 425.82,306.22"/>
    </edge>
    <edge id="RSD1" from="RS" to="D1" priority="3" type="local">
        <lane id="RSD1_0" index="0" allow="pedestrian" speed="13.89" length="110.15" width="2.00" shape="445.80,270.55 445.80,160.40"/>
        <lane id="RSD1_1" index="1" disallow="pedestrian" speed="13.89" length="110.15" width="3.20" shape="448.40,270.55 448.40,160.40"/>
    </edge>
    <edge id="RSRE" from="RS" to="RE" priority="3" type="local" spreadType="center" shape="450.13,274.01 456.73,274.88 463.00,277.48 468.39,281.61 472.52,287.00 475.12,293.27 475.99,299.87">
        <lane id="RSRE_0" index="0" allow="pedestrian" speed="13.89" length="28.31" width="2.00" shape="456.56,273.24 457.15,273.32 463.81,276.08 469.53,280.47 473.92,286.19 476.68,292.85 476.76,293.44"/>
        <lane id="RSRE_1" index="1" disallow="pedestrian" speed="13.89" length="28.31" width="3.20" shape="456.22,275.82 456.47,275.85 462.50,278.35 467.68,282.32 471.65,287.50 474.15,293.53 474.18,293.78"/>
    </edge>
    <edge id="RWC2" from="RW" to="C2" priority="3" type="local">
        <lane id="RWC2_0" index="0" allow="pedestrian" speed="13.89" length="110.15" width="2.00" shape="420.55,304.20 310.40,304.20"/>
        <lane id="RWC2_1" index="1" disallow="pedestrian" speed="13.89" length="110.15" width="3.20" shape="420.55,301.60 310.40,301.60"/>
    </edge>
    <edge id="RWRS" from="RW" to="RS" priority="3" type="local" spreadType="center" shape="424.01,299.87 424.88,293.27 427.48,287.00 431.61,281.61 437.00,277.48 443.27,274.88 449.87,274.01">
        <lane id="RWRS_0" index="0" allow="pedestrian" speed="13.89" length="28.31" width="2.00" shape="423.24,293.44 423.32,292.85 426.08,286.19 430.47,280.47 436.19,276.08 442.85,273.32 443.44,273.24"/>
        <lane id="RWRS_1" index="1" disallow="pedestrian" speed="13.89" length="28.31" width="3.20" shape="425.82,293.78 425.85,293.53 428.35,287.50 432.32,282.32 437.50,278.35 443.53,275.85 443.78,275.82"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="15" state="rrrrrrrrGGGGgrrrrgGGggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrGGGGgrrrrgGGggrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyygrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrrrrGrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrryrrrrrrryyrrrrr"/>
        <phase duration="16" state="gGggrrrrrrrrrGGGgrrrrrrrrrG"/>
        <phase duration="5"  state="gGggrrrrrrrrrGGGgrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrryyyyrrrrrrrrrr"/>
        <phase duration="16" state="rrrrgGGgrrrrrrrrrrrrrrGrGrr"/>
        <phase duration="5"  state="rrrrgGGgrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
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
        <phase duration="15" state="GGGGgrrrrgGGggrrrrrrrrrGrrr"/>
        <phase duration="5"  state="GGGGgrrrrgGGggrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyygrrrryyyggrrrrrrrrrrrrr"/>
        <phase duration="6"  state="rrrrGrrrrrrrGGrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrryyrrrrrrrrrrrrr"/>
        <phase duration="16" state="rrrrrgGggrrrrrrrrrGGGgGrrrr"/>
        <phase duration="5"  state="rrrrrgGggrrrrrrrrrGGGgrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrrrrrryyyyrrrrr"/>
        <phase duration="16" state="rrrrrrrrrrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrrryyyyrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 :A0_w1_0" intLanes=":A0_0_0 :A0_1_0 :A0_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="0.00" y="150.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_5_0 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-5.20,160.40 5.20,160.40 5.37,159.57 5.58,159.28 5.87,159.07 6.24,158.94 6.70,158.90 6.70,141.10 5.87,140.93 5.58,140.72 5.37,140.43 5.24,140.06 5.20,139.60 -5.20,139.60">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011101000" foes="011101000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000000" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="300.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 :A2_w1_0 :A2_w2_0 :A2_w0_0" intLanes=":A2_0_0 :A2_6_0 :A2_2_0 :A2_3_0 :A2_7_0 :A2_5_0 :A2_c0_0 :A2_c1_0 :A2_c2_0" shape="-5.20,307.20 5.20,307.20 5.42,306.09 5.70,305.70 6.09,305.42 6.59,305.26 7.20,305.20 7.20,294.80 6.09,294.58 5.70,294.30 5.42,293.91 5.26,293.41 5.20,292.80 -5.20,292.80">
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
    <junction id="A3" type="priority" x="0.00" y="450.00" incLanes="B3A3_0 B3A3_1 A2A3_0 A2A3_1 :A3_w1_0" intLanes=":A3_0_0 :A3_1_0 :A3_c0_0" shape="5.20,455.20 5.20,444.80 -5.20,444.80 -4.91,447.98 -4.04,450.58 -2.60,452.60 -0.58,454.04 2.02,454.91">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="150.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_0_0 :B0_1_0 :B0_6_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="144.80,7.20 155.20,7.20 155.42,6.09 155.70,5.70 156.09,5.42 156.59,5.26 157.20,5.20 157.20,-5.20 142.80,-5.20 142.80,5.20 143.91,5.42 144.30,5.70 144.58,6.09 144.74,6.59">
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
    <junction id="B1" type="traffic_light" x="150.00" y="150.00" incLanes="B2B1_0 B2B1_1 C2B1_0 C2B1_1 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 A1B1_0 A1B1_1 A1B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w4_0 :B1_w0_0" intLanes=":B1_22_0 :B1_1_0 :B1_23_0 :B1_24_0 :B1_25_0 :B1_26_0 :B1_27_0 :B1_28_0 :B1_29_0 :B1_30_0 :B1_10_0 :B1_10_1 :B1_31_0 :B1_32_0 :B1_33_0 :B1_15_0 :B1_34_0 :B1_35_0 :B1_18_0 :B1_18_1 :B1_36_0 :B1_37_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0 :B1_c4_0" shape="144.80,164.55 155.20,164.55 155.77,164.01 156.48,164.33 157.47,165.05 158.75,166.16 160.31,167.67 167.67,160.31 167.10,159.53 167.11,159.25 167.30,159.06 167.68,158.94 168.25,158.90 168.25,141.10 164.27,141.04 161.00,140.88 158.46,140.60 156.65,140.21 155.56,139.71 155.20,139.10 144.80,139.10 144.58,140.21 144.30,140.60 143.91,140.88 143.41,141.04 142.80,141.10 142.80,158.90 143.91,159.53 144.30,160.31 144.58,161.41 144.74,162.83">
        <request index="0"  response="100010000000000110000100000" foes="100010000000000110000100000" cont="1"/>
        <request index="1"  response="010011111100001110001100000" foes="010011111110001110001100000" cont="0"/>
        <request index="2"  response="001011111001101110011100000" foes="001011111001101110011100000" cont="1"/>
        <request index="3"  response="000111100001100001111100000" foes="000111100001100001111100000" cont="1"/>
        <request index="4"  response="000111000001000001000000000" foes="000111000001000001000000000" cont="1"/>
        <request index="5"  response="100101000001000111000001111" foes="100101000001000111000001111" cont="1"/>
        <request index="6"  response="010100111111001111000001110" foes="010100111111001111000001110" cont="1"/>
        <request index="7"  response="001100111000101111000001100" foes="001100111000101111000001100" cont="1"/>
        <request index="8"  response="001100000000100000000001000" foes="001100100000100000000001000" cont="1"/>
        <request index="9"  response="001010000000100000011111000" foes="001011100001100000011111000" cont="1"/>
        <request index="10" response="101000000000100000011100101" foes="101001100011100000011100111" cont="0"/>
        <request index="11" response="101000000010100000011000100" foes="101001100011100000011100111" cont="0"/>
        <request index="12" response="011000011110100000011000100" foes="011000011111100000011000110" cont="1"/>
        <request index="13" response="011000011000000000000000000" foes="011000011000000000000000000" cont="1"/>
        <request index="14" response="010100111000001111110000000" foes="010100111000001111110001100" cont="1"/>
        <request index="15" response="010011111000001111001110000" foes="010011111000001111001111100" cont="0"/>
        <request index="16" response="110001111000001110001000010" foes="110001111000001110001000010" cont="1"/>
        <request index="17" response="110000000000000000001000000" foes="110000000000001000001000010" cont="1"/>
        <request index="18" response="101000000010110000001000000" foes="101000000011111000011000110" cont="0"/>
        <request index="19" response="101000000010100000011000100" foes="101000000011111000011000110" cont="0"/>
        <request index="20" response="100100000010100111111001100" foes="100100000011100111111001110" cont="1"/>
        <request index="21" response="100010000010000111000111100" foes="100010000011000111000111110" cont="1"/>
        <request index="22" response="000000000000000000000000000" foes="000001000001000001000011111" cont="0"/>
        <request index="23" response="000000000000000000000000000" foes="000000100000100000111111000" cont="0"/>
        <request index="24" response="000000000000000000000000000" foes="000000011000011111110000100" cont="0"/>
        <request index="25" response="000000000000000000000000000" foes="000000000111111000001000010" cont="0"/>
        <request index="26" response="000000000000000000000000000" foes="000001111110000110000100001" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="150.00" y="300.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_12_0 :B2_1_0 :B2_13_0 :B2_14_0 :B2_4_0 :B2_15_0 :B2_16_0 :B2_7_0 :B2_17_0 :B2_18_0 :B2_10_0 :B2_19_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="144.80,307.20 155.20,307.20 155.42,306.09 155.70,305.70 156.09,305.42 156.59,305.26 157.20,305.20 157.20,294.80 156.09,294.58 155.70,294.30 155.42,293.91 155.26,293.41 155.20,292.80 144.80,292.80 144.58,293.91 144.30,294.30 143.91,294.58 143.41,294.74 142.80,294.80 142.80,305.20 143.91,305.42 144.30,305.70 144.58,306.09 144.74,306.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="150.00" y="450.00" incLanes="C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1 :B3_w1_0 :B3_w2_0 :B3_w0_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_7_0 :B3_5_0 :B3_c0_0 :B3_c1_0 :B3_c2_0" shape="157.20,455.20 157.20,444.80 156.09,444.58 155.70,444.30 155.42,443.91 155.26,443.41 155.20,442.80 144.80,442.80 144.58,443.91 144.30,444.30 143.91,444.58 143.41,444.74 142.80,444.80 142.80,455.20">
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
    <junction id="C0" type="traffic_light" x="300.00" y="0.00" incLanes="C1C0_0 C1C0_1 C1C0_2 D0C0_0 D0C0_1 B0C0_0 B0C0_1 :C0_w1_0 :C0_w2_0 :C0_w0_0" intLanes=":C0_6_0 :C0_7_0 :C0_8_0 :C0_3_0 :C0_4_0 :C0_9_0 :C0_c0_0 :C0_c1_0 :C0_c2_0" shape="291.10,6.70 308.90,6.70 309.07,5.87 309.27,5.58 309.57,5.37 309.94,5.24 310.40,5.20 310.40,-5.20 289.60,-5.20 289.60,5.20 290.43,5.37 290.73,5.58 290.93,5.87 291.06,6.24">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011000000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001010" foes="101001010" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="300.00" y="150.00" incLanes="C2C1_0 C2C1_1 C2C1_2 D1C1_0 D1C1_1 D1C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_16_0 :C1_1_0 :C1_1_1 :C1_17_0 :C1_18_0 :C1_5_0 :C1_5_1 :C1_19_0 :C1_20_0 :C1_9_0 :C1_9_1 :C1_21_0 :C1_22_0 :C1_13_0 :C1_13_1 :C1_23_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="291.10,160.40 308.90,160.40 309.07,159.57 309.27,159.27 309.57,159.07 309.94,158.94 310.40,158.90 310.40,141.10 309.57,140.93 309.27,140.72 309.07,140.43 308.94,140.06 308.90,139.60 291.10,139.60 290.93,140.43 290.73,140.73 290.43,140.93 290.06,141.06 289.60,141.10 289.60,158.90 290.43,159.07 290.73,159.28 290.93,159.57 291.06,159.94">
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
    <junction id="C2" type="traffic_light" x="300.00" y="300.00" incLanes="C3C2_0 C3C2_1 C3C2_2 RWC2_0 RWC2_1 C1C2_0 C1C2_1 C1C2_2 B1C2_0 B1C2_1 B2C2_0 B2C2_1 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w4_0 :C2_w0_0" intLanes=":C2_22_0 :C2_23_0 :C2_2_0 :C2_2_1 :C2_24_0 :C2_25_0 :C2_6_0 :C2_26_0 :C2_27_0 :C2_28_0 :C2_10_0 :C2_10_1 :C2_29_0 :C2_30_0 :C2_31_0 :C2_32_0 :C2_33_0 :C2_34_0 :C2_35_0 :C2_36_0 :C2_20_0 :C2_37_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0 :C2_c4_0" shape="291.10,306.70 308.90,306.70 309.07,305.87 309.27,305.57 309.57,305.37 309.94,305.24 310.40,305.20 310.40,294.80 309.57,293.41 309.27,291.66 309.07,289.22 308.94,286.08 308.90,282.25 291.10,282.25 290.98,282.96 290.83,283.11 290.63,283.11 290.36,282.97 290.04,282.69 282.69,290.04 284.10,291.49 285.16,292.68 285.88,293.61 286.25,294.27 286.27,294.67 285.95,294.80 285.95,305.20 288.81,305.37 289.81,305.57 290.53,305.87 290.96,306.24">
        <request index="0"  response="100010000100000000000000000" foes="100010000100001000001000000" cont="1"/>
        <request index="1"  response="010011011100000000010000000" foes="010011111100011000011000000" cont="1"/>
        <request index="2"  response="001011010011100000010000000" foes="001011110011111000111000000" cont="0"/>
        <request index="3"  response="001011000011000000110000000" foes="001011110011111000111000000" cont="0"/>
        <request index="4"  response="000111000011000111110000000" foes="000111100011000111111000000" cont="1"/>
        <request index="5"  response="000110000000000110000000000" foes="000110000000000110000000000" cont="1"/>
        <request index="6"  response="100100000110001110000011111" foes="100101000110001110000011111" cont="0"/>
        <request index="7"  response="010100111110011110000011110" foes="010100111110011110000011110" cont="1"/>
        <request index="8"  response="001100100001011110000011100" foes="001100100001011110000011100" cont="1"/>
        <request index="9"  response="001100000001000000000000000" foes="001100100001000000000010000" cont="1"/>
        <request index="10" response="001010000001000000110100000" foes="001011100011000000111110000" cont="0"/>
        <request index="11" response="001011000011000000110000000" foes="001011100011000000111110000" cont="0"/>
        <request index="12" response="101001000111000000110001111" foes="101001100111000000111001111" cont="1"/>
        <request index="13" response="011000011111000000110001110" foes="011000011111000000110001110" cont="1"/>
        <request index="14" response="011000010000000000000001100" foes="011000010000000000000001100" cont="1"/>
        <request index="15" response="010100110000011111100011100" foes="010100110000011111100011100" cont="1"/>
        <request index="16" response="010011110000011110011011100" foes="010011110000011110011011100" cont="1"/>
        <request index="17" response="110001110000011000011000011" foes="110001110000011000011000011" cont="1"/>
        <request index="18" response="110000000000010000000000010" foes="110000000000010000010000010" cont="1"/>
        <request index="19" response="101000000111110000000001110" foes="101000000111110000010001110" cont="1"/>
        <request index="20" response="100100000111001111000011110" foes="100100000111001111110011110" cont="0"/>
        <request index="21" response="100010000110001110001011110" foes="100010000110001110001011110" cont="1"/>
        <request index="22" response="000000000000000000000000000" foes="000001000010000110000111111" cont="0"/>
        <request index="23" response="000000000000000000000000000" foes="000000100001000001111110000" cont="0"/>
        <request index="24" response="000000000000000000000000000" foes="000000010000111111100001100" cont="0"/>
        <request index="25" response="000000000000000000000000000" foes="000000001111110000010000010" cont="0"/>
        <request index="26" response="000000000000000000000000000" foes="000001111100001000001000001" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="300.00" y="450.00" incLanes="D3C3_0 D3C3_1 C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 :C3_w1_0 :C3_w2_0 :C3_w0_0" intLanes=":C3_0_0 :C3_6_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_5_0 :C3_c0_0 :C3_c1_0 :C3_c2_0" shape="310.40,455.20 310.40,444.80 309.57,444.63 309.27,444.43 309.07,444.13 308.94,443.76 308.90,443.30 291.10,443.30 290.93,444.13 290.73,444.43 290.43,444.63 290.06,444.76 289.60,444.80 289.60,455.20">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011101000" foes="011101000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000000" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="450.00" y="0.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 C0D0_0 C0D0_1 :D0_w1_0 :D0_w2_0 :D0_w0_0" intLanes=":D0_0_0 :D0_1_0 :D0_6_0 :D0_3_0 :D0_4_0 :D0_7_0 :D0_c0_0 :D0_c1_0 :D0_c2_0" shape="444.80,7.20 455.20,7.20 455.42,6.09 455.70,5.70 456.09,5.42 456.59,5.26 457.20,5.20 457.20,-5.20 442.80,-5.20 442.80,5.20 443.91,5.42 444.30,5.70 444.58,6.09 444.74,6.59">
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
    <junction id="D1" type="traffic_light" x="450.00" y="150.00" incLanes="RSD1_0 RSD1_1 E1D1_0 E1D1_1 E1D1_2 D0D1_0 D0D1_1 C1D1_0 C1D1_1 C1D1_2 :D1_w1_0 :D1_w2_0 :D1_w3_0 :D1_w0_0" intLanes=":D1_14_0 :D1_1_0 :D1_15_0 :D1_16_0 :D1_4_0 :D1_4_1 :D1_17_0 :D1_18_0 :D1_8_0 :D1_19_0 :D1_20_0 :D1_11_0 :D1_11_1 :D1_21_0 :D1_c0_0 :D1_c1_0 :D1_c2_0 :D1_c3_0" shape="444.80,160.40 455.20,160.40 455.37,159.57 455.57,159.28 455.87,159.07 456.24,158.94 456.70,158.90 456.70,141.10 455.87,140.93 455.57,140.72 455.37,140.43 455.24,140.06 455.20,139.60 444.80,139.60 444.63,140.43 444.43,140.73 444.13,140.93 443.76,141.06 443.30,141.10 443.30,158.90 444.13,159.07 444.43,159.28 444.63,159.57 444.76,159.94">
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
    <junction id="D3" type="priority" x="450.00" y="450.00" incLanes="E3D3_0 E3D3_1 RND3_0 RND3_1 C3D3_0 C3D3_1 :D3_w1_0 :D3_w2_0 :D3_w0_0" intLanes=":D3_0_0 :D3_6_0 :D3_2_0 :D3_3_0 :D3_7_0 :D3_5_0 :D3_c0_0 :D3_c1_0 :D3_c2_0" shape="457.20,455.20 457.20,444.80 456.09,444.58 455.70,444.30 455.42,443.91 455.26,443.41 455.20,442.80 444.80,442.80 444.58,443.91 444.30,444.30 443.91,444.58 443.41,444.74 442.80,444.80 442.80,455.20">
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
    <junction id="E0" type="priority" x="600.00" y="0.00" incLanes="E1E0_0 E1E0_1 D0E0_0 D0E0_1 :E0_w1_0" intLanes=":E0_0_0 :E0_1_0 :E0_c0_0" shape="594.80,5.20 605.20,5.20 604.91,2.02 604.04,-0.58 602.60,-2.60 600.58,-4.04 597.98,-4.91 594.80,-5.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="600.00" y="150.00" incLanes="E2E1_0 E2E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1 D1E1_2 :E1_w1_0 :E1_w2_0 :E1_w0_0" intLanes=":E1_6_0 :E1_1_0 :E1_2_0 :E1_7_0 :E1_8_0 :E1_9_0 :E1_c0_0 :E1_c1_0 :E1_c2_0" shape="594.80,160.40 605.20,160.40 605.20,139.60 594.80,139.60 594.63,140.43 594.42,140.73 594.13,140.93 593.76,141.06 593.30,141.10 593.30,158.90 594.13,159.07 594.42,159.28 594.63,159.57 594.76,159.94">
        <request index="0" response="101000000" foes="101000000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100010" foes="110100010" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="600.00" y="300.00" incLanes="E3E2_0 E3E2_1 E1E2_0 E1E2_1 REE2_0 REE2_1 :E2_w1_0 :E2_w2_0 :E2_w0_0" intLanes=":E2_6_0 :E2_1_0 :E2_2_0 :E2_7_0 :E2_4_0 :E2_5_0 :E2_c0_0 :E2_c1_0 :E2_c2_0" shape="594.80,307.20 605.20,307.20 605.20,292.80 594.80,292.80 594.58,293.91 594.30,294.30 593.91,294.58 593.41,294.74 592.80,294.80 592.80,305.20 593.91,305.42 594.30,305.70 594.58,306.09 594.74,306.59">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="600.00" y="450.00" incLanes="E2E3_0 E2E3_1 D3E3_0 D3E3_1 :E3_w1_0" intLanes=":E3_0_0 :E3_1_0 :E3_c0_0" shape="605.20,444.80 594.80,444.80 594.80,455.20 597.98,454.91 600.58,454.04 602.60,452.60 604.04,450.58 604.91,447.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="RE" type="priority" x="475.00" y="300.00" incLanes="E2RE_0 E2RE_1 RSRE_0 RSRE_1 :RE_w1_0" intLanes=":RE_0_0 :RE_3_0 :RE_2_0 :RE_c0_0" shape="479.45,305.20 479.45,294.80 478.59,294.63 478.27,294.43 478.02,294.14 477.85,293.76 477.75,293.31 472.59,293.99 473.28,295.97 473.70,297.98 473.84,300.00 473.70,302.02 473.28,304.03 472.59,306.01 477.75,306.69 478.02,305.86 478.27,305.57 478.59,305.37 478.99,305.24">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="RN" type="priority" x="450.00" y="325.00" incLanes="D3RN_0 D3RN_1 RERN_0 RERN_1 :RN_w1_0" intLanes=":RN_0_0 :RN_3_0 :RN_2_0 :RN_c0_0" shape="444.80,329.45 455.20,329.45 455.37,328.59 455.57,328.27 455.86,328.02 456.24,327.85 456.69,327.75 456.01,322.59 454.03,323.28 452.02,323.70 450.00,323.84 447.98,323.70 445.97,323.28 443.99,322.59 443.31,327.75 444.14,328.02 444.43,328.27 444.63,328.59 444.76,328.99">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="RS" type="priority" x="450.00" y="275.00" incLanes="D1RS_0 D1RS_1 RWRS_0 RWRS_1 :RS_w1_0" intLanes=":RS_0_0 :RS_3_0 :RS_2_0 :RS_c0_0" shape="456.01,277.41 456.69,272.25 455.86,271.98 455.57,271.73 455.37,271.41 455.24,271.01 455.20,270.55 444.80,270.55 444.63,271.41 444.43,271.73 444.14,271.98 443.76,272.15 443.31,272.25 443.99,277.41 445.97,276.72 447.98,276.30 450.00,276.16 452.02,276.30 454.03,276.72">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="RW" type="priority" x="425.00" y="300.00" incLanes="RNRW_0 RNRW_1 C2RW_0 C2RW_1 :RW_w0_0" intLanes=":RW_3_0 :RW_1_0 :RW_2_0 :RW_c0_0" shape="422.25,306.69 427.41,306.01 426.72,304.03 426.30,302.02 426.16,300.00 426.30,297.98 426.72,295.97 427.41,293.99 422.25,293.31 421.98,294.14 421.73,294.43 421.41,294.63 421.01,294.76 420.55,294.80 420.55,305.20 421.41,305.37 421.73,305.57 421.98,305.86 422.15,306.24">
        <request index="0" response="1000" foes="1000" cont="1"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="-0.93" y="154.79" incLanes=":A1_1_0 A0A1_1" intLanes=":A1_3_0 :A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_7_0" type="internal" x="2.77" y="156.40" incLanes=":A1_2_0" intLanes=":A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_8_0" type="internal" x="-1.20" y="143.60" incLanes=":A1_3_0" intLanes=":A1_0_0 :A1_1_0 :A1_5_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_9_0" type="internal" x="2.70" y="143.48" incLanes=":A1_4_0" intLanes=":A1_c1_0 :A1_c2_0"/>
    <junction id=":A2_6_0" type="internal" x="-0.96" y="303.20" incLanes=":A2_1_0 A1A2_1" intLanes=":A2_3_0 :A2_4_0 :A2_5_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_7_0" type="internal" x="3.20" y="297.12" incLanes=":A2_4_0" intLanes=":A2_1_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":B0_6_0" type="internal" x="152.88" y="3.20" incLanes=":B0_2_0" intLanes=":B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_7_0" type="internal" x="146.80" y="-0.96" incLanes=":B0_5_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_22_0" type="internal" x="146.80" y="157.03" incLanes=":B1_0_0" intLanes=":B1_5_0 :B1_10_0 :B1_10_1 :B1_16_0 :B1_c0_0 :B1_c4_0"/>
    <junction id=":B1_23_0" type="internal" x="149.11" y="160.49" incLanes=":B1_2_0 B0B1_1" intLanes=":B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_10_1 :B1_12_0 :B1_13_0 :B1_14_0 :B1_15_0 :B1_18_0 :B1_18_1 :B1_20_0 :B1_21_0 :B1_c0_0 :B1_c2_0"/>
    <junction id=":B1_24_0" type="internal" x="149.14" y="162.28" incLanes=":B1_3_0 B0B1_1" intLanes=":B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_14_0 :B1_15_0 :B1_20_0 :B1_21_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_25_0" type="internal" x="157.21" y="160.55" incLanes=":B1_4_0" intLanes=":B1_9_0 :B1_15_0 :B1_21_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_26_0" type="internal" x="146.80" y="155.33" incLanes=":B1_5_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_9_0 :B1_10_0 :B1_10_1 :B1_15_0 :B1_16_0 :B1_21_0 :B1_c1_0 :B1_c4_0"/>
    <junction id=":B1_27_0" type="internal" x="149.01" y="143.10" incLanes=":B1_6_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_9_0 :B1_10_0 :B1_10_1 :B1_12_0 :B1_15_0 :B1_16_0 :B1_17_0 :B1_18_0 :B1_18_1 :B1_20_0 :B1_c1_0 :B1_c3_0"/>
    <junction id=":B1_28_0" type="internal" x="164.25" y="149.51" incLanes=":B1_7_0" intLanes=":B1_2_0 :B1_3_0 :B1_9_0 :B1_10_0 :B1_10_1 :B1_12_0 :B1_13_0 :B1_14_0 :B1_18_0 :B1_18_1 :B1_20_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_29_0" type="internal" x="162.61" y="159.72" incLanes=":B1_8_0" intLanes=":B1_3_0 :B1_14_0 :B1_20_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_30_0" type="internal" x="152.58" y="160.55" incLanes=":B1_9_0" intLanes=":B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_14_0 :B1_15_0 :B1_20_0 :B1_21_0 :B1_c0_0 :B1_c2_0"/>
    <junction id=":B1_31_0" type="internal" x="160.43" y="150.90" incLanes=":B1_12_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_2_0 :B1_6_0 :B1_7_0 :B1_14_0 :B1_15_0 :B1_16_0 :B1_17_0 :B1_18_0 :B1_18_1 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_32_0" type="internal" x="164.25" y="144.99" incLanes=":B1_13_0" intLanes=":B1_2_0 :B1_7_0 :B1_18_0 :B1_18_1 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_33_0" type="internal" x="162.44" y="159.89" incLanes=":B1_14_0" intLanes=":B1_2_0 :B1_3_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_10_1 :B1_12_0 :B1_18_0 :B1_18_1 :B1_20_0 :B1_c1_0 :B1_c3_0"/>
    <junction id=":B1_34_0" type="internal" x="150.93" y="144.84" incLanes=":B1_16_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_5_0 :B1_6_0 :B1_10_0 :B1_10_1 :B1_12_0 :B1_18_0 :B1_18_1 :B1_20_0 :B1_21_0 :B1_c3_0 :B1_c4_0"/>
    <junction id=":B1_35_0" type="internal" x="147.32" y="143.10" incLanes=":B1_17_0" intLanes=":B1_1_0 :B1_6_0 :B1_12_0 :B1_c3_0 :B1_c4_0"/>
    <junction id=":B1_36_0" type="internal" x="146.26" y="149.12" incLanes=":B1_20_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_10_1 :B1_14_0 :B1_15_0 :B1_16_0 :B1_c1_0 :B1_c4_0"/>
    <junction id=":B1_37_0" type="internal" x="145.58" y="149.13" incLanes=":B1_21_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_9_0 :B1_10_0 :B1_10_1 :B1_15_0 :B1_16_0 :B1_c0_0 :B1_c4_0"/>
    <junction id=":B2_12_0" type="internal" x="146.80" y="302.88" incLanes=":B2_0_0" intLanes=":B2_4_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_13_0" type="internal" x="149.04" y="303.20" incLanes=":B2_2_0 B1B2_1" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_14_0" type="internal" x="152.88" y="303.20" incLanes=":B2_3_0" intLanes=":B2_7_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_15_0" type="internal" x="153.20" y="300.96" incLanes=":B2_5_0 A2B2_1" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_16_0" type="internal" x="153.20" y="297.12" incLanes=":B2_6_0" intLanes=":B2_2_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_17_0" type="internal" x="150.96" y="296.80" incLanes=":B2_8_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_18_0" type="internal" x="147.12" y="296.80" incLanes=":B2_9_0" intLanes=":B2_1_0 :B2_5_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_19_0" type="internal" x="146.80" y="299.04" incLanes=":B2_11_0 C2B2_1" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B3_6_0" type="internal" x="153.20" y="450.96" incLanes=":B3_1_0 A3B3_1" intLanes=":B3_3_0 :B3_4_0 :B3_5_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_7_0" type="internal" x="147.12" y="446.80" incLanes=":B3_4_0" intLanes=":B3_1_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":C0_6_0" type="internal" x="293.60" y="2.77" incLanes=":C0_0_0" intLanes=":C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C0_7_0" type="internal" x="306.40" y="-1.20" incLanes=":C0_1_0" intLanes=":C0_3_0 :C0_4_0 :C0_5_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_8_0" type="internal" x="306.52" y="2.70" incLanes=":C0_2_0" intLanes=":C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_9_0" type="internal" x="295.21" y="-0.93" incLanes=":C0_5_0 D0C0_1" intLanes=":C0_1_0 :C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C1_16_0" type="internal" x="293.60" y="156.08" incLanes=":C1_0_0" intLanes=":C1_5_0 :C1_5_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_17_0" type="internal" x="299.11" y="155.44" incLanes=":C1_3_0 C0C1_1 C0C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_18_0" type="internal" x="306.08" y="156.40" incLanes=":C1_4_0" intLanes=":C1_9_0 :C1_9_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_19_0" type="internal" x="305.44" y="150.89" incLanes=":C1_7_0 B1C1_1 B1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_20_0" type="internal" x="306.40" y="143.92" incLanes=":C1_8_0" intLanes=":C1_3_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_21_0" type="internal" x="300.89" y="144.56" incLanes=":C1_11_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_22_0" type="internal" x="293.92" y="143.60" incLanes=":C1_12_0" intLanes=":C1_1_0 :C1_1_1 :C1_7_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_23_0" type="internal" x="294.56" y="149.11" incLanes=":C1_15_0 D1C1_1 D1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_22_0" type="internal" x="289.99" y="301.92" incLanes=":C2_0_0" intLanes=":C2_6_0 :C2_12_0 :C2_17_0 :C2_c0_0 :C2_c4_0"/>
    <junction id=":C2_23_0" type="internal" x="287.88" y="290.50" incLanes=":C2_1_0" intLanes=":C2_6_0 :C2_7_0 :C2_12_0 :C2_13_0 :C2_17_0 :C2_18_0 :C2_19_0 :C2_20_0 :C2_21_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_24_0" type="internal" x="299.11" y="303.27" incLanes=":C2_4_0 C1C2_1 C1C2_2" intLanes=":C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_10_1 :C2_15_0 :C2_16_0 :C2_20_0 :C2_21_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_25_0" type="internal" x="306.52" y="302.70" incLanes=":C2_5_0" intLanes=":C2_10_0 :C2_10_1 :C2_16_0 :C2_21_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_26_0" type="internal" x="305.79" y="300.89" incLanes=":C2_7_0 B2C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_2_1 :C2_4_0 :C2_10_0 :C2_10_1 :C2_12_0 :C2_13_0 :C2_16_0 :C2_17_0 :C2_18_0 :C2_19_0 :C2_20_0 :C2_c1_0 :C2_c3_0"/>
    <junction id=":C2_27_0" type="internal" x="307.26" y="300.88" incLanes=":C2_8_0 B2C2_1" intLanes=":C2_2_0 :C2_2_1 :C2_4_0 :C2_10_0 :C2_10_1 :C2_12_0 :C2_13_0 :C2_14_0 :C2_15_0 :C2_19_0 :C2_20_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_28_0" type="internal" x="306.40" y="294.71" incLanes=":C2_9_0" intLanes=":C2_4_0 :C2_15_0 :C2_20_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_29_0" type="internal" x="300.89" y="288.36" incLanes=":C2_12_0 C3C2_1 C3C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_2_0 :C2_2_1 :C2_6_0 :C2_7_0 :C2_8_0 :C2_15_0 :C2_16_0 :C2_17_0 :C2_20_0 :C2_21_0 :C2_c2_0 :C2_c4_0"/>
    <junction id=":C2_30_0" type="internal" x="300.87" y="284.89" incLanes=":C2_13_0 C3C2_1 C3C2_2" intLanes=":C2_1_0 :C2_2_0 :C2_2_1 :C2_7_0 :C2_8_0 :C2_15_0 :C2_16_0 :C2_17_0 :C2_18_0 :C2_19_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_31_0" type="internal" x="288.76" y="286.25" incLanes=":C2_14_0" intLanes=":C2_2_0 :C2_2_1 :C2_8_0 :C2_19_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_32_0" type="internal" x="306.40" y="297.75" incLanes=":C2_15_0" intLanes=":C2_2_0 :C2_2_1 :C2_4_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_10_1 :C2_12_0 :C2_13_0 :C2_19_0 :C2_20_0 :C2_c1_0 :C2_c3_0"/>
    <junction id=":C2_33_0" type="internal" x="300.74" y="302.70" incLanes=":C2_16_0" intLanes=":C2_2_0 :C2_2_1 :C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_10_1 :C2_12_0 :C2_13_0 :C2_19_0 :C2_20_0 :C2_21_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_34_0" type="internal" x="289.95" y="300.28" incLanes=":C2_17_0" intLanes=":C2_0_0 :C2_1_0 :C2_6_0 :C2_7_0 :C2_12_0 :C2_13_0 :C2_19_0 :C2_20_0 :C2_21_0 :C2_c3_0 :C2_c4_0"/>
    <junction id=":C2_35_0" type="internal" x="287.86" y="290.52" incLanes=":C2_18_0" intLanes=":C2_1_0 :C2_7_0 :C2_13_0 :C2_c3_0 :C2_c4_0"/>
    <junction id=":C2_36_0" type="internal" x="294.87" y="286.25" incLanes=":C2_19_0" intLanes=":C2_1_0 :C2_2_0 :C2_2_1 :C2_7_0 :C2_8_0 :C2_13_0 :C2_14_0 :C2_15_0 :C2_16_0 :C2_17_0 :C2_c2_0 :C2_c4_0"/>
    <junction id=":C2_37_0" type="internal" x="293.30" y="299.08" incLanes=":C2_21_0 RWC2_1" intLanes=":C2_1_0 :C2_2_0 :C2_2_1 :C2_4_0 :C2_5_0 :C2_6_0 :C2_10_0 :C2_10_1 :C2_12_0 :C2_16_0 :C2_17_0 :C2_c0_0 :C2_c4_0"/>
    <junction id=":C3_6_0" type="internal" x="304.79" y="450.93" incLanes=":C3_1_0 B3C3_1" intLanes=":C3_3_0 :C3_5_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_7_0" type="internal" x="306.40" y="447.23" incLanes=":C3_2_0" intLanes=":C3_5_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_8_0" type="internal" x="293.60" y="451.20" incLanes=":C3_3_0" intLanes=":C3_0_0 :C3_1_0 :C3_5_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_9_0" type="internal" x="293.48" y="447.30" incLanes=":C3_4_0" intLanes=":C3_c1_0 :C3_c2_0"/>
    <junction id=":D0_6_0" type="internal" x="452.88" y="3.20" incLanes=":D0_2_0" intLanes=":D0_5_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_7_0" type="internal" x="446.80" y="-0.96" incLanes=":D0_5_0 E0D0_1" intLanes=":D0_1_0 :D0_2_0 :D0_3_0 :D0_c0_0 :D0_c2_0"/>
    <junction id=":D1_14_0" type="internal" x="447.30" y="156.52" incLanes=":D1_0_0" intLanes=":D1_4_0 :D1_4_1 :D1_9_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D1_15_0" type="internal" x="449.07" y="154.79" incLanes=":D1_2_0 D0D1_1" intLanes=":D1_4_0 :D1_4_1 :D1_6_0 :D1_7_0 :D1_8_0 :D1_11_0 :D1_11_1 :D1_13_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_16_0" type="internal" x="452.77" y="156.40" incLanes=":D1_3_0" intLanes=":D1_8_0 :D1_13_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_17_0" type="internal" x="453.27" y="150.89" incLanes=":D1_6_0 C1D1_1 C1D1_2" intLanes=":D1_1_0 :D1_2_0 :D1_8_0 :D1_9_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_18_0" type="internal" x="452.70" y="143.48" incLanes=":D1_7_0" intLanes=":D1_2_0 :D1_11_0 :D1_11_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_19_0" type="internal" x="450.93" y="145.21" incLanes=":D1_9_0 RSD1_1" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_4_1 :D1_6_0 :D1_11_0 :D1_11_1 :D1_13_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_20_0" type="internal" x="447.23" y="143.60" incLanes=":D1_10_0" intLanes=":D1_1_0 :D1_6_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_21_0" type="internal" x="446.73" y="149.11" incLanes=":D1_13_0 E1D1_1 E1D1_2" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_4_1 :D1_8_0 :D1_9_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D3_6_0" type="internal" x="453.20" y="450.96" incLanes=":D3_1_0 C3D3_1" intLanes=":D3_3_0 :D3_4_0 :D3_5_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_7_0" type="internal" x="447.12" y="446.80" incLanes=":D3_4_0" intLanes=":D3_1_0 :D3_c1_0 :D3_c2_0"/>
    <junction id=":E1_6_0" type="internal" x="597.30" y="156.52" incLanes=":E1_0_0" intLanes=":E1_c0_0 :E1_c2_0"/>
    <junction id=":E1_7_0" type="internal" x="600.93" y="145.21" incLanes=":E1_3_0 E2E1_1" intLanes=":E1_1_0 :E1_5_0 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_8_0" type="internal" x="597.23" y="143.60" incLanes=":E1_4_0" intLanes=":E1_1_0 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_9_0" type="internal" x="601.20" y="156.40" incLanes=":E1_5_0" intLanes=":E1_1_0 :E1_2_0 :E1_3_0 :E1_c0_0 :E1_c2_0"/>
    <junction id=":E2_6_0" type="internal" x="596.80" y="302.88" incLanes=":E2_0_0" intLanes=":E2_3_0 :E2_c0_0 :E2_c2_0"/>
    <junction id=":E2_7_0" type="internal" x="600.96" y="296.80" incLanes=":E2_3_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_5_0 :E2_c1_0 :E2_c2_0"/>
    <junction id=":RE_3_0" type="internal" x="475.45" y="296.77" incLanes=":RE_1_0" intLanes=":RE_c0_0"/>
    <junction id=":RN_3_0" type="internal" x="453.23" y="325.45" incLanes=":RN_1_0" intLanes=":RN_c0_0"/>
    <junction id=":RS_3_0" type="internal" x="446.77" y="274.55" incLanes=":RS_1_0" intLanes=":RS_c0_0"/>
    <junction id=":RW_3_0" type="internal" x="424.55" y="303.23" incLanes=":RW_0_0" intLanes=":RW_c0_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_4_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_5_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_4_0" dir="r" state="m"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_5_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_17_0" tl="B1" linkIndex="17" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_18_0" tl="B1" linkIndex="18" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_18_1" tl="B1" linkIndex="19" dir="s" state="o"/>
    <connection from="A1B1" to="B1C2" fromLane="2" toLane="1" via=":B1_20_0" tl="B1" linkIndex="20" dir="L" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="1" via=":B1_21_0" tl="B1" linkIndex="21" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="2" via=":A1_1_0" tl="A1" linkIndex="1" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_1_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_1_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_4_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_5_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_1_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="r" state="o"/>
    <connection from="B0B1" to="B1C2" fromLane="1" toLane="1" via=":B1_14_0" tl="B1" linkIndex="14" dir="R" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="2" via=":B1_16_0" tl="B1" linkIndex="16" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="2" via=":C0_5_0" tl="C0" linkIndex="5" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B1C2" to="C2C1" fromLane="1" toLane="1" via=":C2_14_0" tl="C2" linkIndex="14" dir="r" state="o"/>
    <connection from="B1C2" to="C2RW" fromLane="1" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="R" state="o"/>
    <connection from="B1C2" to="C2C3" fromLane="1" toLane="2" via=":C2_16_0" tl="C2" linkIndex="16" dir="L" state="o"/>
    <connection from="B1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_17_0" tl="C2" linkIndex="17" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_2_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_3_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="2" via=":B1_2_0" tl="B1" linkIndex="2" dir="L" state="o"/>
    <connection from="B2B1" to="B1C2" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_2_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2B1" fromLane="1" toLane="1" via=":C2_18_0" tl="C2" linkIndex="18" dir="r" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_19_0" tl="C2" linkIndex="19" dir="R" state="o"/>
    <connection from="B2C2" to="C2RW" fromLane="1" toLane="1" via=":C2_20_0" tl="C2" linkIndex="20" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="2" via=":C2_21_0" tl="C2" linkIndex="21" dir="l" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_2_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_4_0" dir="s" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_5_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1C2" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="R" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_10_1" tl="B1" linkIndex="11" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="1" via=":C0_1_0" tl="C0" linkIndex="1" dir="l" state="o"/>
    <connection from="C1C2" to="C2RW" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="2" toLane="2" via=":C2_10_1" tl="C2" linkIndex="11" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="L" state="o"/>
    <connection from="C1C2" to="C2B1" fromLane="2" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_10_0" tl="D1" linkIndex="10" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="2" toLane="2" via=":D1_11_1" tl="D1" linkIndex="12" dir="s" state="o"/>
    <connection from="C1D1" to="D1RS" fromLane="2" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="l" state="o"/>
    <connection from="C2B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="R" state="o"/>
    <connection from="C2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="L" state="o"/>
    <connection from="C2B1" to="B1C1" fromLane="1" toLane="2" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="2" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="r" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C2RW" to="RWRS" fromLane="1" toLane="1" via=":RW_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2" to="C2B1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="R" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_0" tl="C2" linkIndex="2" dir="s" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_2_1" tl="C2" linkIndex="3" dir="s" state="o"/>
    <connection from="C3C2" to="C2RW" fromLane="2" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="l" state="o"/>
    <connection from="C3D3" to="D3RN" fromLane="1" toLane="1" via=":D3_4_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_5_0" dir="s" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="s" state="o"/>
    <connection from="D0D1" to="D1E1" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="r" state="o"/>
    <connection from="D0D1" to="D1RS" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="2" via=":D1_9_0" tl="D1" linkIndex="9" dir="l" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_1_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" dir="r" state="m"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_1_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="2" toLane="1" via=":E1_5_0" tl="E1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1RS" to="RSRE" fromLane="1" toLane="1" via=":RS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" tl="C3" linkIndex="0" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="2" via=":C3_1_0" tl="C3" linkIndex="1" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_0" dir="r" state="m"/>
    <connection from="D3RN" to="RNRW" fromLane="1" toLane="1" via=":RN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="E0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_2_0" dir="r" state="m"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_3_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_2_0" tl="E1" linkIndex="2" dir="s" state="o"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="2" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="E1D1" to="D1RS" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="2" toLane="2" via=":D1_4_1" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="2" toLane="1" via=":D1_6_0" tl="D1" linkIndex="6" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_0" dir="r" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_2_0" dir="s" state="M"/>
    <connection from="E1E2" to="E2RE" fromLane="1" toLane="1" via=":E2_3_0" dir="l" state="m"/>
    <connection from="E2E1" to="E1D1" fromLane="1" toLane="1" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="o"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="o"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_0_0" dir="l" state="M"/>
    <connection from="E2RE" to="RERN" fromLane="1" toLane="1" via=":RE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_0" dir="s" state="M"/>
    <connection from="E3D3" to="D3RN" fromLane="1" toLane="1" via=":D3_1_0" dir="l" state="m"/>
    <connection from="E3E2" to="E2RE" fromLane="1" toLane="1" via=":E2_0_0" dir="r" state="m"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_0" dir="s" state="M"/>
    <connection from="REE2" to="E2E1" fromLane="1" toLane="1" via=":E2_4_0" dir="r" state="m"/>
    <connection from="REE2" to="E2E3" fromLane="1" toLane="1" via=":E2_5_0" dir="l" state="m"/>
    <connection from="RERN" to="RND3" fromLane="1" toLane="1" via=":RN_1_0" dir="r" state="m"/>
    <connection from="RERN" to="RNRW" fromLane="1" toLane="1" via=":RN_2_0" dir="s" state="M"/>
    <connection from="RND3" to="D3E3" fromLane="1" toLane="1" via=":D3_2_0" dir="r" state="m"/>
    <connection from="RND3" to="D3C3" fromLane="1" toLane="1" via=":D3_3_0" dir="l" state="m"/>
    <connection from="RNRW" to="RWC2" fromLane="1" toLane="1" via=":RW_0_0" dir="r" state="m"/>
    <connection from="RNRW" to="RWRS" fromLane="1" toLane="1" via=":RW_1_0" dir="s" state="M"/>
    <connection from="RSD1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="RSD1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="RSD1" to="D1E1" fromLane="1" toLane="2" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="RSRE" to="REE2" fromLane="1" toLane="1" via=":RE_1_0" dir="r" state="m"/>
    <connection from="RSRE" to="RERN" fromLane="1" toLane="1" via=":RE_2_0" dir="s" state="M"/>
    <connection from="RWC2" to="C2C3" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="r" state="o"/>
    <connection from="RWC2" to="C2B2" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="RWC2" to="C2B1" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="L" state="o"/>
    <connection from="RWC2" to="C2C1" fromLane="1" toLane="2" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="RWRS" to="RSD1" fromLane="1" toLane="1" via=":RS_1_0" dir="r" state="m"/>
    <connection from="RWRS" to="RSRE" fromLane="1" toLane="1" via=":RS_2_0" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="2" via=":A1_6_0" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="1" via=":A1_7_0" dir="r" state="m"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="1" via=":A1_8_0" dir="l" state="m"/>
    <connection from=":A1_8" to="A1A0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="1" via=":A1_9_0" dir="r" state="m"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="1" via=":A2_6_0" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_2" to="A2A3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2B2" fromLane="0" toLane="1" via=":A2_7_0" dir="r" state="m"/>
    <connection from=":A2_7" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_5" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_1" to="A3B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="1" via=":B0_6_0" dir="r" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_22_0" dir="r" state="m"/>
    <connection from=":B1_22" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="2" via=":B1_23_0" dir="L" state="m"/>
    <connection from=":B1_23" to="B1C1" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":B1_3" to="B1C2" fromLane="0" toLane="1" via=":B1_24_0" dir="l" state="m"/>
    <connection from=":B1_24" to="B1C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_25_0" dir="r" state="m"/>
    <connection from=":B1_25" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" via=":B1_26_0" dir="R" state="m"/>
    <connection from=":B1_26" to="B1A1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":B1_6" to="B1B0" fromLane="0" toLane="1" via=":B1_27_0" dir="L" state="m"/>
    <connection from=":B1_27" to="B1B0" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="2" via=":B1_28_0" dir="l" state="m"/>
    <connection from=":B1_28" to="B1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_8" to="B1C2" fromLane="0" toLane="1" via=":B1_29_0" dir="r" state="m"/>
    <connection from=":B1_29" to="B1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" via=":B1_30_0" dir="R" state="m"/>
    <connection from=":B1_30" to="B1B2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":B1_10" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_10" to="B1A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="1" via=":B1_31_0" dir="l" state="m"/>
    <connection from=":B1_31" to="B1B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" via=":B1_32_0" dir="r" state="m"/>
    <connection from=":B1_32" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_14" to="B1C2" fromLane="0" toLane="1" via=":B1_33_0" dir="R" state="m"/>
    <connection from=":B1_33" to="B1C2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="2" via=":B1_34_0" dir="l" state="m"/>
    <connection from=":B1_34" to="B1A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" via=":B1_35_0" dir="r" state="m"/>
    <connection from=":B1_35" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_18" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_18" to="B1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_20" to="B1C2" fromLane="0" toLane="1" via=":B1_36_0" dir="L" state="m"/>
    <connection from=":B1_36" to="B1C2" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":B1_21" to="B1B2" fromLane="0" toLane="1" via=":B1_37_0" dir="l" state="m"/>
    <connection from=":B1_37" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" via=":B2_12_0" dir="r" state="m"/>
    <connection from=":B2_12" to="B2A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="1" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="1" via=":B2_14_0" dir="r" state="m"/>
    <connection from=":B2_14" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="r" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2A2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" via=":B3_6_0" dir="l" state="m"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_3" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="1" via=":B3_7_0" dir="r" state="m"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" via=":C0_6_0" dir="r" state="m"/>
    <connection from=":C0_6" to="C0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="1" via=":C0_7_0" dir="l" state="m"/>
    <connection from=":C0_7" to="C0D0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" via=":C0_8_0" dir="r" state="m"/>
    <connection from=":C0_8" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="2" via=":C0_9_0" dir="l" state="m"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="2" dir="l" state="m"/>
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
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_22_0" dir="r" state="m"/>
    <connection from=":C2_22" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2B1" fromLane="0" toLane="1" via=":C2_23_0" dir="R" state="m"/>
    <connection from=":C2_23" to="C2B1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_4" to="C2RW" fromLane="0" toLane="1" via=":C2_24_0" dir="l" state="m"/>
    <connection from=":C2_24" to="C2RW" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="1" via=":C2_25_0" dir="r" state="m"/>
    <connection from=":C2_25" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2B1" fromLane="0" toLane="1" via=":C2_26_0" dir="L" state="m"/>
    <connection from=":C2_26" to="C2B1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="2" via=":C2_27_0" dir="l" state="m"/>
    <connection from=":C2_27" to="C2C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_9" to="C2RW" fromLane="0" toLane="1" via=":C2_28_0" dir="r" state="m"/>
    <connection from=":C2_28" to="C2RW" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="1" via=":C2_29_0" dir="L" state="m"/>
    <connection from=":C2_29" to="C2B2" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C2_13" to="C2B1" fromLane="0" toLane="1" via=":C2_30_0" dir="l" state="m"/>
    <connection from=":C2_30" to="C2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_14" to="C2C1" fromLane="0" toLane="1" via=":C2_31_0" dir="r" state="m"/>
    <connection from=":C2_31" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_15" to="C2RW" fromLane="0" toLane="1" via=":C2_32_0" dir="R" state="m"/>
    <connection from=":C2_32" to="C2RW" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C2_16" to="C2C3" fromLane="0" toLane="2" via=":C2_33_0" dir="L" state="m"/>
    <connection from=":C2_33" to="C2C3" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":C2_17" to="C2B2" fromLane="0" toLane="1" via=":C2_34_0" dir="l" state="m"/>
    <connection from=":C2_34" to="C2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B1" fromLane="0" toLane="1" via=":C2_35_0" dir="r" state="m"/>
    <connection from=":C2_35" to="C2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_19" to="C2C1" fromLane="0" toLane="1" via=":C2_36_0" dir="R" state="m"/>
    <connection from=":C2_36" to="C2C1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C2_20" to="C2RW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_21" to="C2C3" fromLane="0" toLane="2" via=":C2_37_0" dir="l" state="m"/>
    <connection from=":C2_37" to="C2C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="2" via=":C3_6_0" dir="l" state="m"/>
    <connection from=":C3_6" to="C3C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="1" via=":C3_7_0" dir="r" state="m"/>
    <connection from=":C3_7" to="C3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_3" to="C3B3" fromLane="0" toLane="1" via=":C3_8_0" dir="l" state="m"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="1" via=":C3_9_0" dir="r" state="m"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_5" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_1" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="1" via=":D0_6_0" dir="r" state="m"/>
    <connection from=":D0_6" to="D0D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_3" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_4" to="D0E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0D1" fromLane="0" toLane="1" via=":D0_7_0" dir="l" state="m"/>
    <connection from=":D0_7" to="D0D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" via=":D1_14_0" dir="r" state="m"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="2" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_3" to="D1RS" fromLane="0" toLane="1" via=":D1_16_0" dir="r" state="m"/>
    <connection from=":D1_16" to="D1RS" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_6" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_7" to="D1E1" fromLane="0" toLane="1" via=":D1_18_0" dir="r" state="m"/>
    <connection from=":D1_18" to="D1E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_8" to="D1RS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="2" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_10" to="D1D0" fromLane="0" toLane="1" via=":D1_20_0" dir="r" state="m"/>
    <connection from=":D1_20" to="D1D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_11" to="D1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_13" to="D1RS" fromLane="0" toLane="1" via=":D1_21_0" dir="l" state="m"/>
    <connection from=":D1_21" to="D1RS" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_1" to="D3RN" fromLane="0" toLane="1" via=":D3_6_0" dir="l" state="m"/>
    <connection from=":D3_6" to="D3RN" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_2" to="D3E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_3" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3RN" fromLane="0" toLane="1" via=":D3_7_0" dir="r" state="m"/>
    <connection from=":D3_7" to="D3RN" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_5" to="D3E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E0_1" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="1" via=":E1_6_0" dir="r" state="m"/>
    <connection from=":E1_6" to="E1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_2" to="E1E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1D1" fromLane="0" toLane="2" via=":E1_7_0" dir="l" state="m"/>
    <connection from=":E1_7" to="E1D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_4" to="E1E0" fromLane="0" toLane="1" via=":E1_8_0" dir="r" state="m"/>
    <connection from=":E1_8" to="E1E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_5" to="E1E2" fromLane="0" toLane="1" via=":E1_9_0" dir="l" state="m"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E2_0" to="E2RE" fromLane="0" toLane="1" via=":E2_6_0" dir="r" state="m"/>
    <connection from=":E2_6" to="E2RE" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_2" to="E2E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2RE" fromLane="0" toLane="1" via=":E2_7_0" dir="l" state="m"/>
    <connection from=":E2_7" to="E2RE" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E2_4" to="E2E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E2_5" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RE_0" to="RERN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RE_1" to="REE2" fromLane="0" toLane="1" via=":RE_3_0" dir="r" state="m"/>
    <connection from=":RE_3" to="REE2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RE_2" to="RERN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RN_0" to="RNRW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RN_1" to="RND3" fromLane="0" toLane="1" via=":RN_3_0" dir="r" state="m"/>
    <connection from=":RN_3" to="RND3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RN_2" to="RNRW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RS_0" to="RSRE" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RS_1" to="RSD1" fromLane="0" toLane="1" via=":RS_3_0" dir="r" state="m"/>
    <connection from=":RS_3" to="RSD1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RS_2" to="RSRE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RW_0" to="RWC2" fromLane="0" toLane="1" via=":RW_3_0" dir="r" state="m"/>
    <connection from=":RW_3" to="RWC2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RW_1" to="RWRS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RW_2" to="RWRS" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="8" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="6" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="7" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w1" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":B1_c4" to=":B1_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c4" fromLane="0" toLane="0" tl="B1" linkIndex="26" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="22" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="23" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="24" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w4" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="25" dir="s" state="M"/>
    <connection from=":B1_w4" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" tl="B2" linkIndex="15" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="12" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="13" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="14" dir="s" state="M"/>
    <connection from=":B2_w3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w1" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w2" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c2" fromLane="0" toLane="0" tl="C0" linkIndex="8" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" tl="C0" linkIndex="6" dir="s" state="M"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" tl="C0" linkIndex="7" dir="s" state="M"/>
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
    <connection from=":C2_c4" to=":C2_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c4" fromLane="0" toLane="0" tl="C2" linkIndex="26" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="22" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RWC2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="23" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2RW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="24" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w4" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="25" dir="s" state="M"/>
    <connection from=":C2_w4" to="C2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c2" fromLane="0" toLane="0" tl="C3" linkIndex="8" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" tl="C3" linkIndex="6" dir="s" state="M"/>
    <connection from=":C3_w1" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" tl="C3" linkIndex="7" dir="s" state="M"/>
    <connection from=":C3_w2" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c1" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c2" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to=":D0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w2" to=":D0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D0_w2" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c3" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c3" fromLane="0" toLane="0" tl="D1" linkIndex="17" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RSD1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" tl="D1" linkIndex="14" dir="s" state="M"/>
    <connection from=":D1_w1" to="D1RS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" tl="D1" linkIndex="15" dir="s" state="M"/>
    <connection from=":D1_w2" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w3" to=":D1_c2" fromLane="0" toLane="0" tl="D1" linkIndex="16" dir="s" state="M"/>
    <connection from=":D1_w3" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c1" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c2" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to=":D3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w0" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w1" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RND3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D3_w2" to="D3RN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w0" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w1" to=":E0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E0_w1" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0E0" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c0" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c2" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to=":E1_c2" fromLane="0" toLane="0" tl="E1" linkIndex="8" dir="s" state="M"/>
    <connection from=":E1_w0" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w1" to=":E1_c0" fromLane="0" toLane="0" tl="E1" linkIndex="6" dir="s" state="M"/>
    <connection from=":E1_w1" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0E1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w2" to=":E1_c1" fromLane="0" toLane="0" tl="E1" linkIndex="7" dir="s" state="M"/>
    <connection from=":E1_w2" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1E1" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c0" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c1" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w0" to=":E2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E2_w0" to="E2RE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E2" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w1" to=":E2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E2_w1" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E2" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w2" to=":E2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E2_w2" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="REE2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c0" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w0" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E3" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w1" to=":E3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E3_w1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3E3" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE_c0" to=":RE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE_w0" to="RERN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2RE" to=":RE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE_w1" to=":RE_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE_w1" to="REE2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RSRE" to=":RE_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN_c0" to=":RN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN_w0" to="RNRW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3RN" to=":RN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN_w1" to=":RN_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN_w1" to="RND3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RERN" to=":RN_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS_c0" to=":RS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS_w0" to="RSRE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1RS" to=":RS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS_w1" to=":RS_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS_w1" to="RSD1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RWRS" to=":RS_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_c0" to=":RW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_w0" to=":RW_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_w0" to="RWC2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RNRW" to=":RW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_w1" to="RWRS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2RW" to=":RW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="RE RN RS RW" edges="RERN RNRW RSRE RWRS"/>

</net>
