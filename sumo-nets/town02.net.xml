<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by tat-sumo (src/net/build.rs) from sumo-nets/town02/town02.netccfg with Eclipse SUMO netconvert 1.28.0.
     Do not edit: edit the sources (see sumo-nets/gen_towns.py) and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,180.00" origBoundary="0.00,0.00,200.00,180.00" projParameter="!"/>

    <type id="local" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="-1.60,5.20 -1.18,2.23 0.10,0.10 2.22,-1.17 5.20,-1.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="5.20,1.60 3.62,1.83 2.50,2.50 1.82,3.63 1.60,5.20"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,3.20 -3.20,3.20" outlineShape="3.20,5.20 -3.30,5.20 -4.64,1.20 -4.91,2.02 -5.20,5.20 -3.20,5.20 -3.20,1.20 3.20,1.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="5.20,-3.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="-1.60,77.20 -1.60,62.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="-1.60,77.20 -1.05,73.35 -0.96,73.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="-0.96,73.20 0.60,70.60 3.35,68.95 7.20,68.40"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="7.20,71.60 4.75,71.95 3.00,73.00 1.95,74.75 1.60,77.20"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="7.20,71.60 3.35,71.05 0.60,69.40 -1.05,66.65 -1.60,62.80"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1.60,62.80 1.95,65.25 3.00,67.00 3.20,67.12"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="1.60,62.80 1.60,77.20"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="3.20,67.12 4.75,68.05 7.20,68.40"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A3 A3A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,75.20 -3.20,75.20" outlineShape="3.20,77.20 -3.20,77.20 -5.20,73.20 -5.20,77.20 -3.20,77.20 -3.20,73.20 3.20,73.20 5.31,73.53 4.98,73.64 4.20,74.20 3.64,74.98 3.31,75.98"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="5.20,66.80 5.20,73.20" outlineShape="7.20,66.70 7.20,73.30 3.20,77.20 5.20,77.20 7.20,75.20 7.20,73.40 3.20,77.20 3.20,62.80 3.31,64.02 3.64,65.02 4.20,65.80 4.98,66.36 5.98,66.69"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,64.80 3.20,64.80" outlineShape="-3.20,62.80 3.20,62.80 3.31,64.02 3.64,65.02 4.20,65.80 4.98,66.36 5.31,66.47 3.20,66.80 -3.20,66.80"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="-3.20,66.80 -3.20,62.80 -5.20,62.80 -5.20,77.20 -3.20,77.20 -3.20,73.20"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.20,77.20 5.20,77.20 7.20,75.20 7.20,73.20 5.98,73.31 4.98,73.64 4.20,74.20 3.64,74.98 3.31,75.98"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.20,66.80 7.20,64.80 5.20,62.80 3.20,62.80 3.31,64.02 3.64,65.02 4.20,65.80 4.98,66.36 5.98,66.69"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="5.20,181.60 2.23,181.18 0.10,179.90 -1.17,177.77 -1.60,174.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="1.60,174.80 1.82,176.38 2.50,177.50 3.62,178.18 5.20,178.40"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,176.80 3.20,183.20" outlineShape="5.20,176.70 5.20,183.30 1.20,184.64 2.02,184.91 5.20,185.20 5.20,183.20 1.20,183.20 1.20,176.80 3.20,174.80 3.26,175.41 3.42,175.91 3.70,176.30 4.09,176.58 4.59,176.74"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="-3.20,174.80 -5.20,174.80 -4.91,177.98 -4.04,180.58 -2.60,182.60 -0.58,184.04 2.02,184.91 5.20,185.20 5.20,183.20 2.63,182.97 0.53,182.27 -1.10,181.10 -2.27,179.47 -2.97,177.37"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.20,176.80 5.20,174.80 3.20,174.80 3.26,175.41 3.42,175.91 3.70,176.30 4.09,176.58 4.59,176.74"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="98.40,7.20 98.05,4.75 97.00,3.00 95.25,1.95 92.80,1.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="98.40,7.20 98.95,3.35 100.60,0.60 103.35,-1.05 107.20,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="107.20,1.60 104.75,1.95 103.00,3.00 102.88,3.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="107.20,1.60 92.80,1.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="102.88,3.20 101.95,4.75 101.60,7.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="92.80,-1.60 107.20,-1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="92.80,-1.60 96.65,-1.05 96.80,-0.96"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="96.80,-0.96 99.40,0.60 101.05,3.35 101.60,7.20"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,5.20 96.80,5.20" outlineShape="103.30,7.20 96.70,7.20 92.80,3.20 92.80,5.20 94.80,7.20 96.80,7.20 92.80,3.20 107.20,3.20 105.98,3.31 104.98,3.64 104.20,4.20 103.64,4.98 103.31,5.98"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,-3.20 105.20,3.20" outlineShape="107.20,-3.20 107.20,3.20 105.98,3.31 104.98,3.64 104.20,4.20 103.64,4.98 103.53,5.31 103.20,3.20 103.20,-3.20"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,3.20 94.80,-3.20" outlineShape="92.80,3.20 92.80,-3.20 96.80,-5.20 92.80,-5.20 92.80,-3.20 96.80,-3.20 96.80,3.20 96.47,5.31 96.36,4.98 95.80,4.20 95.02,3.64 94.02,3.31"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.80,3.20 92.80,5.20 94.80,7.20 96.80,7.20 96.69,5.98 96.36,4.98 95.80,4.20 95.02,3.64 94.02,3.31"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.20,7.20 105.20,7.20 107.20,5.20 107.20,3.20 105.98,3.31 104.98,3.64 104.20,4.20 103.64,4.98 103.31,5.98"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="103.20,-3.20 107.20,-3.20 107.20,-5.20 92.80,-5.20 92.80,-3.20 96.80,-3.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="98.40,77.20 98.05,74.75 97.00,73.00 96.80,72.88"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="98.40,77.20 98.40,62.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="96.80,72.88 95.25,71.95 92.80,71.60"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="101.60,62.80 101.60,77.20"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="101.60,62.80 101.05,66.65 100.96,66.80"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="100.96,66.80 99.40,69.40 96.65,71.05 92.80,71.60"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="92.80,68.40 95.25,68.05 97.00,67.00 97.12,66.80"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="92.80,68.40 96.65,68.95 99.40,70.60 100.96,73.20"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="97.12,66.80 98.05,65.25 98.40,62.80"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="100.96,73.20 101.05,73.35 101.60,77.20"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,75.20 96.80,75.20" outlineShape="103.30,77.20 96.70,77.20 96.69,75.98 96.36,74.98 95.80,74.20 95.02,73.64 94.69,73.53 96.80,73.20 103.20,73.20"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,64.80 103.20,64.80" outlineShape="96.70,62.80 103.30,62.80 103.20,66.80 96.80,66.80 94.69,66.47 95.02,66.36 95.80,65.80 96.36,65.02 96.69,64.02"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,73.20 94.80,66.80" outlineShape="92.80,73.30 92.80,66.70 94.02,66.69 95.02,66.36 95.80,65.80 96.36,65.02 96.47,64.69 96.80,66.80 96.80,73.20 96.47,75.31 96.36,74.98 95.80,74.20 95.02,73.64 94.02,73.31"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.80,73.20 92.80,75.20 94.80,77.20 96.80,77.20 96.69,75.98 96.36,74.98 95.80,74.20 95.02,73.64 94.02,73.31"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="103.20,73.20 103.20,77.20 105.20,77.20 105.20,62.80 103.20,62.80 103.20,66.80"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.80,62.80 94.80,62.80 92.80,64.80 92.80,66.80 94.02,66.69 95.02,66.36 95.80,65.80 96.36,65.02 96.69,64.02"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="98.40,127.20 98.40,112.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="98.40,127.20 98.95,123.35 99.04,123.20"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="99.04,123.20 100.60,120.60 103.35,118.95 107.20,118.40"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="107.20,121.60 104.75,121.95 103.00,123.00 102.88,123.20"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="107.20,121.60 103.35,121.05 100.60,119.40 99.04,116.80"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="102.88,123.20 101.95,124.75 101.60,127.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="99.04,116.80 98.95,116.65 98.40,112.80"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="101.60,112.80 101.95,115.25 103.00,117.00 103.20,117.12"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="101.60,112.80 101.60,127.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="103.20,117.12 104.75,118.05 107.20,118.40"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,125.20 96.80,125.20" outlineShape="103.30,127.20 96.70,127.20 96.80,123.20 103.20,123.20 105.31,123.53 104.98,123.64 104.20,124.20 103.64,124.98 103.31,125.98"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,116.80 105.20,123.20" outlineShape="107.20,116.70 107.20,123.30 105.98,123.31 104.98,123.64 104.20,124.20 103.64,124.98 103.53,125.31 103.20,123.20 103.20,116.80 103.53,114.69 103.64,115.02 104.20,115.80 104.98,116.36 105.98,116.69"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,114.80 103.20,114.80" outlineShape="96.70,112.80 103.30,112.80 103.31,114.02 103.64,115.02 104.20,115.80 104.98,116.36 105.31,116.47 103.20,116.80 96.80,116.80"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="96.80,116.80 96.80,112.80 94.80,112.80 94.80,127.20 96.80,127.20 96.80,123.20"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.20,127.20 105.20,127.20 107.20,125.20 107.20,123.20 105.98,123.31 104.98,123.64 104.20,124.20 103.64,124.98 103.31,125.98"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.20,116.80 107.20,114.80 105.20,112.80 103.20,112.80 103.31,114.02 103.64,115.02 104.20,115.80 104.98,116.36 105.98,116.69"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="107.20,181.60 92.80,181.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="107.20,181.60 103.35,181.05 103.20,180.96"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="103.20,180.96 100.60,179.40 98.95,176.65 98.40,172.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="101.60,172.80 101.95,175.25 103.00,177.00 104.75,178.05 107.20,178.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="101.60,172.80 101.05,176.65 99.40,179.40 96.65,181.05 92.80,181.60"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="92.80,178.40 95.25,178.05 97.00,177.00 97.12,176.80"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="92.80,178.40 107.20,178.40"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="97.12,176.80 98.05,175.25 98.40,172.80"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,176.80 105.20,183.20" outlineShape="107.20,176.70 107.20,183.30 103.20,183.20 103.20,172.80 103.31,174.02 103.64,175.02 104.20,175.80 104.98,176.36 105.98,176.69"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,174.80 103.20,174.80" outlineShape="96.70,172.80 103.30,172.80 103.31,174.02 103.64,175.02 104.20,175.80 104.98,176.36 105.31,176.47 103.20,176.80 96.80,176.80 94.69,176.47 95.02,176.36 95.80,175.80 96.36,175.02 96.69,174.02"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,183.20 94.80,176.80" outlineShape="92.80,183.30 92.80,176.70 96.80,172.80 94.80,172.80 92.80,174.80 92.80,176.80 96.80,172.80 96.80,183.20"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="96.80,183.20 92.80,183.20 92.80,185.20 107.20,185.20 107.20,183.20 103.20,183.20"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.20,176.80 107.20,174.80 105.20,172.80 103.20,172.80 103.31,174.02 103.64,175.02 104.20,175.80 104.98,176.36 105.98,176.69"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.80,172.80 94.80,172.80 92.80,174.80 92.80,176.80 94.02,176.69 95.02,176.36 95.80,175.80 96.36,175.02 96.69,174.02"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="198.40,5.20 198.18,3.62 197.50,2.50 196.38,1.82 194.80,1.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="194.80,-1.60 197.78,-1.18 199.90,0.10 201.17,2.22 201.60,5.20"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C2 C2C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,3.20 196.80,3.20" outlineShape="203.30,5.20 196.70,5.20 194.80,3.20 194.80,5.20 196.80,5.20 196.80,1.20 203.20,1.20 204.64,1.20 204.04,-0.58 202.60,-2.60 200.58,-4.04 197.98,-4.91 194.80,-5.20 194.80,-3.20 197.37,-2.97 199.47,-2.27 201.10,-1.10 202.27,0.53 202.97,2.63"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="194.80,3.20 194.80,5.20 196.80,5.20 196.74,4.59 196.58,4.09 196.30,3.70 195.91,3.42 195.41,3.26"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="203.20,5.20 205.20,5.20 204.91,2.02 204.04,-0.58 202.60,-2.60 200.58,-4.04 197.98,-4.91 194.80,-5.20 194.80,-3.20 197.37,-2.97 199.47,-2.27 201.10,-1.10 202.27,0.53 202.97,2.63"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="198.40,127.20 198.05,124.75 197.00,123.00 196.80,122.88"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="198.40,127.20 198.40,112.80"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="196.80,122.88 195.25,121.95 192.80,121.60"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="201.60,112.80 201.60,127.20"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="201.60,112.80 201.05,116.65 200.96,116.80"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="200.96,116.80 199.40,119.40 196.65,121.05 192.80,121.60"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="192.80,118.40 195.25,118.05 197.00,117.00 198.05,115.25 198.40,112.80"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="192.80,118.40 196.65,118.95 199.40,120.60 201.05,123.35 201.60,127.20"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,125.20 196.80,125.20" outlineShape="203.30,127.20 196.70,127.20 192.80,123.20 192.80,125.20 194.80,127.20 196.80,127.20 192.80,123.20 203.20,123.20"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2C0 C0C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,114.80 203.20,114.80" outlineShape="196.70,112.80 203.30,112.80 203.20,116.80 192.80,116.80 194.02,116.69 195.02,116.36 195.80,115.80 196.36,115.02 196.69,114.02"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="194.80,123.20 194.80,116.80" outlineShape="192.80,123.30 192.80,116.70 194.02,116.69 195.02,116.36 195.80,115.80 196.36,115.02 196.47,114.69 196.80,116.80 196.80,123.20 196.47,125.31 196.36,124.98 195.80,124.20 195.02,123.64 194.02,123.31"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="192.80,123.20 192.80,125.20 194.80,127.20 196.80,127.20 196.69,125.98 196.36,124.98 195.80,124.20 195.02,123.64 194.02,123.31"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="203.20,123.20 203.20,127.20 205.20,127.20 205.20,112.80 203.20,112.80 203.20,116.80"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="196.80,112.80 194.80,112.80 192.80,114.80 192.80,116.80 194.02,116.69 195.02,116.36 195.80,115.80 196.36,115.02 196.69,114.02"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="201.60,174.80 201.18,177.78 199.90,179.90 197.77,181.17 194.80,181.60"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="194.80,178.40 196.38,178.18 197.50,177.50 198.18,176.38 198.40,174.80"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,176.80 203.20,176.80" outlineShape="196.70,174.80 203.30,174.80 204.64,178.80 204.91,177.98 205.20,174.80 203.20,174.80 203.20,178.80 196.80,178.80 194.80,176.80 195.41,176.74 195.91,176.58 196.30,176.30 196.58,175.91 196.74,175.41"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="194.80,183.20 194.80,185.20 197.98,184.91 200.58,184.04 202.60,182.60 204.04,180.58 204.91,177.98 205.20,174.80 203.20,174.80 202.97,177.37 202.27,179.47 201.10,181.10 199.47,182.27 197.37,182.97"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="196.80,174.80 194.80,174.80 194.80,176.80 195.41,176.74 195.91,176.58 196.30,176.30 196.58,175.91 196.74,175.41"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="3" type="local">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="57.60" width="2.00" shape="4.20,5.20 4.20,62.80"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="57.60" width="3.20" shape="1.60,5.20 1.60,62.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="3" type="local">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="5.20,-4.20 92.80,-4.20"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" width="3.20" shape="5.20,-1.60 92.80,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="3" type="local">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="57.60" width="2.00" shape="-4.20,62.80 -4.20,5.20"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="57.60" width="3.20" shape="-1.60,62.80 -1.60,5.20"/>
    </edge>
    <edge id="A1A3" from="A1" to="A3" priority="3" type="local">
        <lane id="A1A3_0" index="0" allow="pedestrian" speed="13.89" length="97.60" width="2.00" shape="4.20,77.20 4.20,174.80"/>
        <lane id="A1A3_1" index="1" disallow="pedestrian" speed="13.89" length="97.60" width="3.20" shape="1.60,77.20 1.60,174.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="3" type="local">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="7.20,65.80 92.80,65.80"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" width="3.20" shape="7.20,68.40 92.80,68.40"/>
    </edge>
    <edge id="A3A1" from="A3" to="A1" priority="3" type="local">
        <lane id="A3A1_0" index="0" allow="pedestrian" speed="13.89" length="97.60" width="2.00" shape="-4.20,174.80 -4.20,77.20"/>
        <lane id="A3A1_1" index="1" disallow="pedestrian" speed="13.89" length="97.60" width="3.20" shape="-1.60,174.80 -1.60,77.20"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="3" type="local">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="5.20,175.80 92.80,175.80"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" width="3.20" shape="5.20,178.40 92.80,178.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="3" type="local">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="92.80,4.20 5.20,4.20"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" width="3.20" shape="92.80,1.60 5.20,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="3" type="local">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="55.60" width="2.00" shape="104.20,7.20 104.20,62.80"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="55.60" width="3.20" shape="101.60,7.20 101.60,62.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="3" type="local">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="107.20,-4.20 194.80,-4.20"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" width="3.20" shape="107.20,-1.60 194.80,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="3" type="local">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="92.80,74.20 7.20,74.20"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" width="3.20" shape="92.80,71.60 7.20,71.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="3" type="local">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="55.60" width="2.00" shape="95.80,62.80 95.80,7.20"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="55.60" width="3.20" shape="98.40,62.80 98.40,7.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="3" type="local">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="35.60" width="2.00" shape="104.20,77.20 104.20,112.80"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="35.60" width="3.20" shape="101.60,77.20 101.60,112.80"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="3" type="local">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="35.60" width="2.00" shape="95.80,112.80 95.80,77.20"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="35.60" width="3.20" shape="98.40,112.80 98.40,77.20"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="3" type="local">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="45.60" width="2.00" shape="104.20,127.20 104.20,172.80"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="45.60" width="3.20" shape="101.60,127.20 101.60,172.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="3" type="local">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="107.20,115.80 192.80,115.80"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" width="3.20" shape="107.20,118.40 192.80,118.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="3" type="local">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="92.80,184.20 5.20,184.20"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" width="3.20" shape="92.80,181.60 5.20,181.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="3" type="local">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="45.60" width="2.00" shape="95.80,172.80 95.80,127.20"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="45.60" width="3.20" shape="98.40,172.80 98.40,127.20"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="3" type="local">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="107.20,175.80 194.80,175.80"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" width="3.20" shape="107.20,178.40 194.80,178.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="3" type="local">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="194.80,4.20 107.20,4.20"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" width="3.20" shape="194.80,1.60 107.20,1.60"/>
    </edge>
    <edge id="C0C2" from="C0" to="C2" priority="3" type="local">
        <lane id="C0C2_0" index="0" allow="pedestrian" speed="13.89" length="107.60" width="2.00" shape="204.20,5.20 204.20,112.80"/>
        <lane id="C0C2_1" index="1" disallow="pedestrian" speed="13.89" length="107.60" width="3.20" shape="201.60,5.20 201.60,112.80"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="3" type="local">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="85.60" width="2.00" shape="192.80,124.20 107.20,124.20"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="85.60" width="3.20" shape="192.80,121.60 107.20,121.60"/>
    </edge>
    <edge id="C2C0" from="C2" to="C0" priority="3" type="local">
        <lane id="C2C0_0" index="0" allow="pedestrian" speed="13.89" length="107.60" width="2.00" shape="195.80,112.80 195.80,5.20"/>
        <lane id="C2C0_1" index="1" disallow="pedestrian" speed="13.89" length="107.60" width="3.20" shape="198.40,112.80 198.40,5.20"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="3" type="local">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="47.60" width="2.00" shape="204.20,127.20 204.20,174.80"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="47.60" width="3.20" shape="201.60,127.20 201.60,174.80"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="3" type="local">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="87.60" width="2.00" shape="194.80,184.20 107.20,184.20"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="87.60" width="3.20" shape="194.80,181.60 107.20,181.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="3" type="local">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="47.60" width="2.00" shape="195.80,174.80 195.80,127.20"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="47.60" width="3.20" shape="198.40,174.80 198.40,127.20"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 :A0_w1_0" intLanes=":A0_0_0 :A0_1_0 :A0_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="70.00" incLanes="A3A1_0 A3A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_6_0 :A1_2_0 :A1_3_0 :A1_7_0 :A1_5_0 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-5.20,77.20 5.20,77.20 5.42,76.09 5.70,75.70 6.09,75.42 6.59,75.26 7.20,75.20 7.20,64.80 6.09,64.58 5.70,64.30 5.42,63.91 5.26,63.41 5.20,62.80 -5.20,62.80">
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
    <junction id="A3" type="priority" x="0.00" y="180.00" incLanes="B3A3_0 B3A3_1 A1A3_0 A1A3_1 :A3_w1_0" intLanes=":A3_0_0 :A3_1_0 :A3_c0_0" shape="5.20,185.20 5.20,174.80 -5.20,174.80 -4.91,177.98 -4.04,180.58 -2.60,182.60 -0.58,184.04 2.02,184.91">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="100.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_0_0 :B0_1_0 :B0_6_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="94.80,7.20 105.20,7.20 105.42,6.09 105.70,5.70 106.09,5.42 106.59,5.26 107.20,5.20 107.20,-5.20 92.80,-5.20 92.80,5.20 93.91,5.42 94.30,5.70 94.58,6.09 94.74,6.59">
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
    <junction id="B1" type="traffic_light" x="100.00" y="70.00" incLanes="B2B1_0 B2B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1 :B1_w1_0 :B1_w2_0 :B1_w0_0" intLanes=":B1_6_0 :B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_c0_0 :B1_c1_0 :B1_c2_0" shape="94.80,77.20 105.20,77.20 105.20,62.80 94.80,62.80 94.58,63.91 94.30,64.30 93.91,64.58 93.41,64.74 92.80,64.80 92.80,75.20 93.91,75.42 94.30,75.70 94.58,76.09 94.74,76.59">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="100.00" y="120.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 :B2_w1_0 :B2_w2_0 :B2_w0_0" intLanes=":B2_0_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_5_0 :B2_c0_0 :B2_c1_0 :B2_c2_0" shape="94.80,127.20 105.20,127.20 105.42,126.09 105.70,125.70 106.09,125.42 106.59,125.26 107.20,125.20 107.20,114.80 106.09,114.58 105.70,114.30 105.42,113.91 105.26,113.41 105.20,112.80 94.80,112.80">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="100.00" y="180.00" incLanes="C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1 :B3_w1_0 :B3_w2_0 :B3_w0_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_7_0 :B3_5_0 :B3_c0_0 :B3_c1_0 :B3_c2_0" shape="107.20,185.20 107.20,174.80 106.09,174.58 105.70,174.30 105.42,173.91 105.26,173.41 105.20,172.80 94.80,172.80 94.58,173.91 94.30,174.30 93.91,174.58 93.41,174.74 92.80,174.80 92.80,185.20">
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
    <junction id="C0" type="priority" x="200.00" y="0.00" incLanes="C2C0_0 C2C0_1 B0C0_0 B0C0_1 :C0_w1_0" intLanes=":C0_0_0 :C0_1_0 :C0_c0_0" shape="194.80,5.20 205.20,5.20 204.91,2.02 204.04,-0.58 202.60,-2.60 200.58,-4.04 197.98,-4.91 194.80,-5.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="200.00" y="120.00" incLanes="C3C2_0 C3C2_1 C0C2_0 C0C2_1 B2C2_0 B2C2_1 :C2_w1_0 :C2_w2_0 :C2_w0_0" intLanes=":C2_6_0 :C2_1_0 :C2_2_0 :C2_7_0 :C2_4_0 :C2_5_0 :C2_c0_0 :C2_c1_0 :C2_c2_0" shape="194.80,127.20 205.20,127.20 205.20,112.80 194.80,112.80 194.58,113.91 194.30,114.30 193.91,114.58 193.41,114.74 192.80,114.80 192.80,125.20 193.91,125.42 194.30,125.70 194.58,126.09 194.74,126.59">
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
    <junction id="C3" type="priority" x="200.00" y="180.00" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 :C3_w1_0" intLanes=":C3_0_0 :C3_1_0 :C3_c0_0" shape="205.20,174.80 194.80,174.80 194.80,185.20 197.98,184.91 200.58,184.04 202.60,182.60 204.04,180.58 204.91,177.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="-0.96" y="73.20" incLanes=":A1_1_0 A0A1_1" intLanes=":A1_3_0 :A1_4_0 :A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_7_0" type="internal" x="3.20" y="67.12" incLanes=":A1_4_0" intLanes=":A1_1_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":B0_6_0" type="internal" x="102.88" y="3.20" incLanes=":B0_2_0" intLanes=":B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_7_0" type="internal" x="96.80" y="-0.96" incLanes=":B0_5_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_6_0" type="internal" x="96.80" y="72.88" incLanes=":B1_0_0" intLanes=":B1_3_0 :B1_c0_0 :B1_c2_0"/>
    <junction id=":B1_7_0" type="internal" x="100.96" y="66.80" incLanes=":B1_3_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_5_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_8_0" type="internal" x="97.12" y="66.80" incLanes=":B1_4_0" intLanes=":B1_1_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_9_0" type="internal" x="100.96" y="73.20" incLanes=":B1_5_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_c0_0 :B1_c2_0"/>
    <junction id=":B2_6_0" type="internal" x="99.04" y="123.20" incLanes=":B2_1_0 B1B2_1" intLanes=":B2_3_0 :B2_4_0 :B2_5_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_7_0" type="internal" x="102.88" y="123.20" incLanes=":B2_2_0" intLanes=":B2_5_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_8_0" type="internal" x="99.04" y="116.80" incLanes=":B2_3_0" intLanes=":B2_0_0 :B2_1_0 :B2_5_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_9_0" type="internal" x="103.20" y="117.12" incLanes=":B2_4_0" intLanes=":B2_1_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B3_6_0" type="internal" x="103.20" y="180.96" incLanes=":B3_1_0 A3B3_1" intLanes=":B3_3_0 :B3_4_0 :B3_5_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_7_0" type="internal" x="97.12" y="176.80" incLanes=":B3_4_0" intLanes=":B3_1_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":C2_6_0" type="internal" x="196.80" y="122.88" incLanes=":C2_0_0" intLanes=":C2_3_0 :C2_c0_0 :C2_c2_0"/>
    <junction id=":C2_7_0" type="internal" x="200.96" y="116.80" incLanes=":C2_3_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_5_0 :C2_c1_0 :C2_c2_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_4_0" dir="r" state="m"/>
    <connection from="A0A1" to="A1A3" fromLane="1" toLane="1" via=":A1_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_4_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_5_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A3" to="A3B3" fromLane="1" toLane="1" via=":A3_1_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="A3A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_1_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_4_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_5_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_1_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_2_0" tl="B1" linkIndex="2" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B0C0" to="C0C2" fromLane="1" toLane="1" via=":C0_1_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A3" fromLane="1" toLane="1" via=":A1_2_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_3_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_2_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C0" fromLane="1" toLane="1" via=":C2_4_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_5_0" dir="l" state="m"/>
    <connection from="B3A3" to="A3A1" fromLane="1" toLane="1" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="s" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_2_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0C2" to="C2C3" fromLane="1" toLane="1" via=":C2_2_0" dir="s" state="M"/>
    <connection from="C0C2" to="C2B2" fromLane="1" toLane="1" via=":C2_3_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_2_0" tl="B2" linkIndex="2" dir="r" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" dir="l" state="M"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" dir="r" state="m"/>
    <connection from="C3C2" to="C2C0" fromLane="1" toLane="1" via=":C2_1_0" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="1" via=":A1_6_0" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_2" to="A1A3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="1" via=":A1_7_0" dir="r" state="m"/>
    <connection from=":A1_7" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_5" to="A1A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_1" to="A3B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="1" via=":B0_6_0" dir="r" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_6_0" dir="r" state="m"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1A1" fromLane="0" toLane="1" via=":B1_7_0" dir="l" state="m"/>
    <connection from=":B1_7" to="B1A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_4" to="B1B0" fromLane="0" toLane="1" via=":B1_8_0" dir="r" state="m"/>
    <connection from=":B1_8" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="1" via=":B1_9_0" dir="l" state="m"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_0" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2C2" fromLane="0" toLane="1" via=":B2_6_0" dir="l" state="m"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_2" to="B2B3" fromLane="0" toLane="1" via=":B2_7_0" dir="r" state="m"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="1" via=":B2_9_0" dir="r" state="m"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" via=":B3_6_0" dir="l" state="m"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_3" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="1" via=":B3_7_0" dir="r" state="m"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_1" to="C0C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_6_0" dir="r" state="m"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_2" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2B2" fromLane="0" toLane="1" via=":C2_7_0" dir="l" state="m"/>
    <connection from=":C2_7" to="C2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_4" to="C2C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w1" to="A1A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w1" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":B1_w0" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="8" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="6" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="7" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="8" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="6" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="7" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w1" to="C0C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w2" to="C2C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
