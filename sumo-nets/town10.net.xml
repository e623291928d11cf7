<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by tat-sumo (src/net/build.rs) from sumo-nets/town10/town10.netccfg with Eclipse SUMO netconvert 1.28.0.
     Do not edit: edit the sources (see sumo-nets/gen_towns.py) and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,300.00" origBoundary="0.00,0.00,400.00,300.00" projParameter="!"/>

    <type id="downtown" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="3.00"/>
    <type id="downtown_av2" priority="5" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="3.00"/>
    <type id="downtown_av3" priority="6" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="3.50"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.58" width="3.20" shape="-1.60,6.20 -1.11,2.79 0.35,0.35 2.79,-1.11 6.20,-1.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="5.96" length="2.64" width="3.20" shape="6.20,1.60 4.19,1.89 3.67,2.20"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" disallow="pedestrian" speed="5.96" length="4.78" width="3.20" shape="3.67,2.20 2.75,2.75 1.89,4.19 1.60,6.20"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,4.20 -3.20,4.20" outlineShape="3.20,6.20 -3.30,6.20 -3.20,6.20 -2.94,3.33 -2.56,2.20 -3.20,2.20 3.20,2.20 5.30,3.28 4.53,3.53 3.95,3.95 3.53,4.53 3.28,5.28"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.29" width="4.00" shape="6.20,-3.20 6.20,-6.20 2.41,-5.86 -0.69,-4.82 -3.10,-3.10 -4.82,-0.69 -5.86,2.41 -6.20,6.20 -3.20,6.20 -2.94,3.33 -2.16,0.98 -0.85,-0.85 0.98,-2.16 3.33,-2.94"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.55" width="4.00" shape="3.20,6.20 6.20,6.20 6.20,3.20 5.28,3.28 4.53,3.53 3.95,3.95 3.53,4.53 3.28,5.28"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="-1.60,85.90 -1.60,64.10"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="-1.60,85.90 -1.02,80.43 -0.94,80.25"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="-0.94,80.25 0.72,76.53 3.63,74.18 7.70,73.40"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="7.70,79.80 5.03,80.18 3.12,81.32 2.78,81.90"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="8.86" length="13.63" width="3.20" shape="7.70,76.60 3.63,75.82 0.73,73.47 -1.02,69.57 -1.17,68.10"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="2.78,81.90 1.98,83.23 1.60,85.90"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="8.86" length="4.02" width="3.20" shape="-1.17,68.10 -1.60,64.10"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="1.60,64.10 1.98,66.77 3.12,68.68 3.70,69.02"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="1.60,64.10 1.60,85.90"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="3.70,69.02 5.03,69.82 7.70,70.20"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,83.90 -3.20,83.90" outlineShape="3.20,85.90 -3.20,85.90 -3.20,81.90 5.20,81.90 4.33,82.53 3.70,83.40 3.33,84.53"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="5.70,68.60 5.70,81.40" outlineShape="7.70,68.50 7.70,81.50 6.32,81.52 5.20,81.90 4.33,82.53 3.70,83.40 3.70,66.60 4.32,67.48 5.20,68.10 6.32,68.48"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,66.10 3.20,66.10" outlineShape="-3.20,64.10 3.20,64.10 3.33,65.48 3.70,66.60 4.32,67.48 5.20,68.10 -3.20,68.10"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.05" width="4.00" shape="-3.20,68.10 -3.20,64.10 -6.20,64.10 -6.20,85.90 -3.20,85.90 -3.20,81.90"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="3.20,85.90 6.20,85.90 7.70,84.40 7.70,81.40 6.32,81.52 5.20,81.90 4.33,82.53 3.70,83.40 3.33,84.53"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="7.70,68.60 7.70,65.60 6.20,64.10 3.20,64.10 3.33,65.48 3.70,66.60 4.32,67.48 5.20,68.10 6.32,68.48"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="-1.60,164.60 -1.60,135.40"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="10.20" length="8.87" width="3.20" shape="-1.60,164.60 -1.02,156.11 -0.92,155.76"/>
        <lane id=":A2_1_1" index="1" disallow="pedestrian" speed="9.59" length="7.40" width="3.20" shape="-1.60,164.60 -1.02,157.51 -0.92,157.24"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="10.20" length="14.84" width="3.20" shape="-0.92,155.76 0.72,150.05 3.63,146.41 7.70,145.20"/>
        <lane id=":A2_7_1" index="1" disallow="pedestrian" speed="9.59" length="13.46" width="3.20" shape="-0.92,157.24 0.72,152.45 3.63,149.41 7.70,148.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="7.70,158.00 5.03,158.41 3.12,159.65 2.60,160.60"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="9.59" length="16.85" width="3.20" shape="7.70,151.60 3.63,150.59 0.73,147.55 -1.02,142.49 -1.27,139.40"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="2.60,160.60 1.98,161.71 1.60,164.60"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian" speed="9.59" length="4.01" width="3.20" shape="-1.27,139.40 -1.60,135.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="1.60,135.40 1.98,138.29 3.12,140.35 3.70,140.72"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="1.60,135.40 1.60,164.60"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="3.70,140.72 5.03,141.59 7.70,142.00"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,162.60 -3.20,162.60" outlineShape="3.20,164.60 -3.20,164.60 -3.20,160.60 4.64,160.60 4.32,160.85 3.70,161.82 3.32,163.07"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="5.70,140.40 5.70,159.60" outlineShape="7.70,140.30 7.70,159.70 6.32,159.74 5.20,160.16 4.32,160.85 3.70,161.82 3.70,138.18 4.32,139.15 5.20,139.84 6.32,140.26"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,137.40 3.20,137.40" outlineShape="-3.20,135.40 3.20,135.40 3.33,136.93 3.70,138.18 4.32,139.15 4.64,139.40 -3.20,139.40"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.98" width="4.00" shape="-3.20,139.40 -3.20,135.40 -6.20,135.40 -6.20,164.60 -3.20,164.60 -3.20,160.60"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="3.20,164.60 6.20,164.60 7.70,163.10 7.70,159.60 6.32,159.74 5.20,160.16 4.32,160.85 3.70,161.82 3.32,163.07"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="7.70,140.40 7.70,136.90 6.20,135.40 3.20,135.40 3.33,136.93 3.70,138.18 4.32,139.15 5.20,139.84 6.32,140.26"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="-1.60,235.90 -1.60,214.10"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="-1.60,235.90 -1.02,230.43 -0.94,230.25"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="-0.94,230.25 0.72,226.53 3.63,224.18 7.70,223.40"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="7.70,229.80 5.03,230.18 3.12,231.33 2.78,231.90"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" disallow="pedestrian" speed="8.86" length="13.63" width="3.20" shape="7.70,226.60 3.63,225.82 0.73,223.47 -1.02,219.57 -1.17,218.10"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="2.78,231.90 1.98,233.23 1.60,235.90"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" disallow="pedestrian" speed="8.86" length="4.02" width="3.20" shape="-1.17,218.10 -1.60,214.10"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="1.60,214.10 1.98,216.77 3.12,218.68 3.70,219.02"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="1.60,214.10 1.60,235.90"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="3.70,219.02 5.03,219.82 7.70,220.20"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3A4 A4A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,233.90 -3.20,233.90" outlineShape="3.20,235.90 -3.20,235.90 -3.20,231.90 5.20,231.90 4.33,232.53 3.70,233.40 3.33,234.53"/>
    </edge>
    <edge id=":A3_c1" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="5.70,218.60 5.70,231.40" outlineShape="7.70,218.50 7.70,231.50 6.33,231.53 5.20,231.90 4.33,232.53 3.70,233.40 3.70,216.60 4.32,217.48 5.20,218.10 6.32,218.47"/>
    </edge>
    <edge id=":A3_c2" function="crossing" crossingEdges="A3A2 A2A3">
        <lane id=":A3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,216.10 3.20,216.10" outlineShape="-3.20,214.10 3.30,214.10 3.20,214.10 3.33,215.48 3.70,216.60 4.32,217.48 5.20,218.10 -3.20,218.10"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.05" width="4.00" shape="-3.20,218.10 -3.20,214.10 -6.20,214.10 -6.20,235.90 -3.20,235.90 -3.20,231.90"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="3.20,235.90 6.20,235.90 7.70,234.40 7.70,231.40 6.33,231.53 5.20,231.90 4.33,232.53 3.70,233.40 3.33,234.53"/>
    </edge>
    <edge id=":A3_w2" function="walkingarea">
        <lane id=":A3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="7.70,218.60 7.70,215.60 6.20,214.10 3.20,214.10 3.33,215.48 3.70,216.60 4.32,217.48 5.20,218.10 6.32,218.47"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.58" width="3.20" shape="6.20,301.60 2.79,301.11 0.35,299.65 -1.11,297.21 -1.60,293.80"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" disallow="pedestrian" speed="5.96" length="2.64" width="3.20" shape="1.60,293.80 1.89,295.81 2.20,296.33"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" disallow="pedestrian" speed="5.96" length="4.78" width="3.20" shape="2.20,296.33 2.75,297.25 4.19,298.11 6.20,298.40"/>
    </edge>
    <edge id=":A4_c0" function="crossing" crossingEdges="A4B4 B4A4">
        <lane id=":A4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="4.20,296.80 4.20,303.20" outlineShape="6.20,296.80 6.20,303.20 6.20,303.30 6.20,303.20 3.33,302.94 2.20,302.56 2.20,303.20 2.20,296.80 3.28,294.70 3.53,295.47 3.95,296.05 4.53,296.47 5.28,296.72"/>
    </edge>
    <edge id=":A4_w0" function="walkingarea">
        <lane id=":A4_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.29" width="4.00" shape="-3.20,293.80 -6.20,293.80 -5.86,297.59 -4.82,300.69 -3.10,303.10 -0.69,304.82 2.41,305.86 6.20,306.20 6.20,303.20 3.33,302.94 0.98,302.16 -0.85,300.85 -2.16,299.02 -2.94,296.67"/>
    </edge>
    <edge id=":A4_w1" function="walkingarea">
        <lane id=":A4_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.55" width="4.00" shape="6.20,296.80 6.20,293.80 3.20,293.80 3.28,294.72 3.53,295.47 3.95,296.05 4.53,296.47 5.28,296.72"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="78.40,7.70 78.02,5.03 76.88,3.12 76.30,2.78"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="8.21" length="10.89" width="3.20" shape="78.40,7.70 78.98,3.63 80.72,0.72 83.63,-1.02"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="76.30,2.78 74.97,1.98 72.30,1.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="8.21" length="4.11" width="3.20" shape="83.63,-1.02 87.70,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="87.70,1.60 85.03,1.98 83.12,3.12 82.78,3.70"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="87.70,1.60 72.30,1.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="82.78,3.70 81.98,5.03 81.60,7.70"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="72.30,-1.60 87.70,-1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="8.21" length="4.23" width="3.20" shape="72.30,-1.60 76.37,-1.02 76.47,-0.96"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="8.21" length="10.77" width="3.20" shape="76.47,-0.96 79.28,0.72 81.02,3.63 81.60,7.70"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="83.20,5.70 76.80,5.70" outlineShape="83.30,7.70 76.70,7.70 76.68,6.32 76.30,5.20 75.68,4.33 74.80,3.70 85.20,3.70 84.32,4.32 83.70,5.20 83.32,6.32"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="85.70,-3.20 85.70,3.20" outlineShape="87.70,-3.20 87.70,3.20 86.33,3.33 85.20,3.70 84.32,4.32 83.70,5.20 83.70,-3.20"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="74.30,3.20 74.30,-3.20" outlineShape="72.30,3.20 72.30,-3.20 76.30,-3.20 76.30,5.20 75.68,4.33 74.80,3.70 73.68,3.33"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="72.30,3.20 72.30,6.20 73.80,7.70 76.80,7.70 76.68,6.32 76.30,5.20 75.68,4.33 74.80,3.70 73.68,3.33"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="83.20,7.70 86.20,7.70 87.70,6.20 87.70,3.20 86.33,3.33 85.20,3.70 84.32,4.32 83.70,5.20 83.32,6.32"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.79" width="4.00" shape="83.70,-3.20 87.70,-3.20 87.70,-6.20 72.30,-6.20 72.30,-3.20 76.30,-3.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="78.40,85.90 78.02,83.23 76.88,81.32 76.30,80.98"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="78.40,85.90 78.40,64.10"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="78.40,85.90 78.98,80.43 79.06,80.25"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="76.30,80.98 74.97,80.18 72.30,79.80"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="79.06,80.25 80.72,76.53 83.63,74.18 87.70,73.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="87.70,79.80 85.03,80.18 83.12,81.32 82.78,81.90"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="87.70,79.80 72.30,79.80"/>
        <lane id=":B1_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="87.70,76.60 72.30,76.60"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="87.70,76.60 83.97,75.88"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="82.78,81.90 81.98,83.23 81.60,85.90"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="83.97,75.88 83.63,75.82 80.72,73.47 78.98,69.57 78.40,64.10"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="81.60,64.10 81.98,66.77 83.12,68.67 83.70,69.02"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="81.60,64.10 81.60,85.90"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="81.60,64.10 81.02,69.57 80.94,69.75"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="83.70,69.02 85.03,69.82 87.70,70.20"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="80.94,69.75 79.28,73.47 76.37,75.82 72.30,76.60"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="72.30,70.20 74.97,69.82 76.88,68.68 77.22,68.10"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="72.30,70.20 87.70,70.20"/>
        <lane id=":B1_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="72.30,73.40 87.70,73.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="72.30,73.40 76.03,74.12"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="77.22,68.10 78.02,66.77 78.40,64.10"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="76.03,74.12 76.37,74.18 79.28,76.53 81.02,80.43 81.60,85.90"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="83.20,83.90 76.80,83.90" outlineShape="83.30,85.90 76.70,85.90 76.68,84.53 76.30,83.40 75.68,82.52 74.80,81.90 85.20,81.90 84.32,82.53 83.70,83.40 83.32,84.53"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="85.70,68.60 85.70,81.40" outlineShape="87.70,68.50 87.70,81.50 86.33,81.52 85.20,81.90 84.32,82.53 83.70,83.40 83.70,66.60 84.32,67.48 85.20,68.10 86.32,68.48"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="76.80,66.10 83.20,66.10" outlineShape="76.70,64.10 83.30,64.10 83.33,65.48 83.70,66.60 84.32,67.48 85.20,68.10 74.80,68.10 75.68,67.47 76.30,66.60 76.68,65.48"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="74.30,81.40 74.30,68.60" outlineShape="72.30,81.50 72.30,68.50 73.68,68.48 74.80,68.10 75.68,67.47 76.30,66.60 76.30,83.40 75.68,82.52 74.80,81.90 73.68,81.52"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="72.30,81.40 72.30,84.40 73.80,85.90 76.80,85.90 76.68,84.53 76.30,83.40 75.68,82.52 74.80,81.90 73.68,81.52"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="83.20,85.90 86.20,85.90 87.70,84.40 87.70,81.40 86.33,81.52 85.20,81.90 84.32,82.53 83.70,83.40 83.32,84.53"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="87.70,68.60 87.70,65.60 86.20,64.10 83.20,64.10 83.33,65.48 83.70,66.60 84.32,67.48 85.20,68.10 86.32,68.48"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="76.80,64.10 73.80,64.10 72.30,65.60 72.30,68.60 73.68,68.48 74.80,68.10 75.68,67.47 76.30,66.60 76.68,65.48"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="78.40,164.60 78.02,161.71 76.88,159.65 76.30,159.28"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="78.40,164.60 78.40,135.40"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="9.59" length="7.40" width="3.20" shape="78.40,164.60 78.98,157.51 79.08,157.24"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="76.30,159.28 74.97,158.41 72.30,158.00"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="9.59" length="13.46" width="3.20" shape="79.08,157.24 80.72,152.45 83.63,149.41 87.70,148.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="87.70,158.00 85.03,158.41 83.12,159.65 82.60,160.60"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="87.70,158.00 72.30,158.00"/>
        <lane id=":B2_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="87.70,154.80 72.30,154.80"/>
        <lane id=":B2_4_2" index="2" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="87.70,151.60 72.30,151.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="9.59" length="3.01" width="3.20" shape="87.70,151.60 84.78,150.87"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="82.60,160.60 81.98,161.71 81.60,164.60"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="9.59" length="17.85" width="3.20" shape="84.78,150.87 83.63,150.59 80.73,147.55 78.98,142.49 78.40,135.40"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="81.60,135.40 81.98,138.29 83.12,140.35 83.70,140.72"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="81.60,135.40 81.60,164.60"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian" speed="9.59" length="7.40" width="3.20" shape="81.60,135.40 81.02,142.49 80.92,142.76"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="83.70,140.72 85.03,141.59 87.70,142.00"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" disallow="pedestrian" speed="9.59" length="13.46" width="3.20" shape="80.92,142.76 79.28,147.55 76.37,150.59 72.30,151.60"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="72.30,142.00 74.97,141.59 76.88,140.35 77.40,139.40"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="72.30,142.00 87.70,142.00"/>
        <lane id=":B2_12_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="72.30,145.20 87.70,145.20"/>
        <lane id=":B2_12_2" index="2" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="72.30,148.40 87.70,148.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="9.59" length="3.01" width="3.20" shape="72.30,148.40 75.22,149.13"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="77.40,139.40 78.02,138.29 78.40,135.40"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" disallow="pedestrian" speed="9.59" length="17.85" width="3.20" shape="75.22,149.13 76.37,149.41 79.28,152.45 81.02,157.51 81.60,164.60"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="83.20,162.60 76.80,162.60" outlineShape="83.30,164.60 76.70,164.60 76.68,163.07 76.30,161.82 75.68,160.85 75.36,160.60 84.64,160.60 84.32,160.85 83.70,161.82 83.32,163.07"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="85.70,140.40 85.70,159.60" outlineShape="87.70,140.30 87.70,159.70 86.33,159.74 85.20,160.16 84.32,160.85 83.70,161.82 83.70,138.18 84.32,139.15 85.20,139.84 86.32,140.26"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="76.80,137.40 83.20,137.40" outlineShape="76.70,135.40 83.30,135.40 83.33,136.93 83.70,138.18 84.32,139.15 84.64,139.40 75.36,139.40 75.68,139.15 76.30,138.18 76.68,136.93"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="74.30,159.60 74.30,140.40" outlineShape="72.30,159.70 72.30,140.30 73.68,140.26 74.80,139.84 75.68,139.15 76.30,138.18 76.30,161.82 75.68,160.85 74.80,160.16 73.68,159.74"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="72.30,159.60 72.30,163.10 73.80,164.60 76.80,164.60 76.68,163.07 76.30,161.82 75.68,160.85 74.80,160.16 73.68,159.74"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="83.20,164.60 86.20,164.60 87.70,163.10 87.70,159.60 86.33,159.74 85.20,160.16 84.32,160.85 83.70,161.82 83.32,163.07"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="87.70,140.40 87.70,136.90 86.20,135.40 83.20,135.40 83.33,136.93 83.70,138.18 84.32,139.15 85.20,139.84 86.32,140.26"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="76.80,135.40 73.80,135.40 72.30,136.90 72.30,140.40 73.68,140.26 74.80,139.84 75.68,139.15 76.30,138.18 76.68,136.93"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="78.40,235.90 78.02,233.23 76.88,231.32 76.30,230.98"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="78.40,235.90 78.40,214.10"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="78.40,235.90 78.98,230.43 79.06,230.25"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="76.30,230.98 74.97,230.18 72.30,229.80"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="79.06,230.25 80.72,226.52 83.63,224.18 87.70,223.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="87.70,229.80 85.03,230.18 83.12,231.33 82.78,231.90"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="87.70,229.80 72.30,229.80"/>
        <lane id=":B3_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="87.70,226.60 72.30,226.60"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="87.70,226.60 83.97,225.88"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="82.78,231.90 81.98,233.23 81.60,235.90"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="83.97,225.88 83.63,225.82 80.72,223.47 78.98,219.57 78.40,214.10"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="81.60,214.10 81.98,216.77 83.12,218.68 83.70,219.02"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="81.60,214.10 81.60,235.90"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="81.60,214.10 81.02,219.57 80.94,219.75"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="83.70,219.02 85.03,219.82 87.70,220.20"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="80.94,219.75 79.28,223.47 76.37,225.82 72.30,226.60"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="72.30,220.20 74.97,219.82 76.88,218.67 77.22,218.10"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="72.30,220.20 87.70,220.20"/>
        <lane id=":B3_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="72.30,223.40 87.70,223.40"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="72.30,223.40 76.03,224.12"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="77.22,218.10 78.02,216.77 78.40,214.10"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="76.03,224.12 76.37,224.18 79.28,226.53 81.02,230.43 81.60,235.90"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3B4 B4B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="83.20,233.90 76.80,233.90" outlineShape="83.30,235.90 76.70,235.90 76.68,234.53 76.30,233.40 75.68,232.53 74.80,231.90 85.20,231.90 84.32,232.53 83.70,233.40 83.32,234.53"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="85.70,218.60 85.70,231.40" outlineShape="87.70,218.50 87.70,231.50 86.33,231.53 85.20,231.90 84.32,232.53 83.70,233.40 83.70,216.60 84.32,217.48 85.20,218.10 86.32,218.47"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="76.80,216.10 83.20,216.10" outlineShape="76.70,214.10 83.30,214.10 83.33,215.48 83.70,216.60 84.32,217.48 85.20,218.10 74.80,218.10 75.68,217.47 76.30,216.60 76.68,215.47"/>
    </edge>
    <edge id=":B3_c3" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="74.30,231.40 74.30,218.60" outlineShape="72.30,231.50 72.30,218.50 73.68,218.48 74.80,218.10 75.68,217.47 76.30,216.60 76.30,233.40 75.68,232.53 74.80,231.90 73.68,231.53"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="72.30,231.40 72.30,234.40 73.80,235.90 76.80,235.90 76.68,234.53 76.30,233.40 75.68,232.53 74.80,231.90 73.68,231.53"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="83.20,235.90 86.20,235.90 87.70,234.40 87.70,231.40 86.33,231.53 85.20,231.90 84.32,232.53 83.70,233.40 83.32,234.53"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="87.70,218.60 87.70,215.60 86.20,214.10 83.20,214.10 83.33,215.48 83.70,216.60 84.32,217.48 85.20,218.10 86.32,218.47"/>
    </edge>
    <edge id=":B3_w3" function="walkingarea">
        <lane id=":B3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="76.80,214.10 73.80,214.10 72.30,215.60 72.30,218.60 73.68,218.48 74.80,218.10 75.68,217.47 76.30,216.60 76.68,215.47"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="87.70,301.60 72.30,301.60"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" disallow="pedestrian" speed="8.21" length="4.23" width="3.20" shape="87.70,301.60 83.63,301.02 83.53,300.96"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" disallow="pedestrian" speed="8.21" length="10.77" width="3.20" shape="83.53,300.96 80.72,299.28 78.98,296.37 78.40,292.30"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="81.60,292.30 81.98,294.97 83.12,296.88 83.70,297.22"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" disallow="pedestrian" speed="8.21" length="10.89" width="3.20" shape="81.60,292.30 81.02,296.37 79.28,299.27 76.37,301.02"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="83.70,297.22 85.03,298.02 87.70,298.40"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" disallow="pedestrian" speed="8.21" length="4.11" width="3.20" shape="76.37,301.02 72.30,301.60"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="72.30,298.40 74.97,298.02 76.88,296.88 77.22,296.30"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="72.30,298.40 87.70,298.40"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="77.22,296.30 78.02,294.97 78.40,292.30"/>
    </edge>
    <edge id=":B4_c0" function="crossing" crossingEdges="B4C4 C4B4">
        <lane id=":B4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="85.70,296.80 85.70,303.20" outlineShape="87.70,296.80 87.70,303.20 83.70,303.20 83.70,294.80 84.32,295.67 85.20,296.30 86.32,296.67"/>
    </edge>
    <edge id=":B4_c1" function="crossing" crossingEdges="B4B3 B3B4">
        <lane id=":B4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="76.80,294.30 83.20,294.30" outlineShape="76.70,292.30 83.30,292.30 83.33,293.68 83.70,294.80 84.32,295.67 85.20,296.30 74.80,296.30 75.68,295.67 76.30,294.80 76.68,293.68"/>
    </edge>
    <edge id=":B4_c2" function="crossing" crossingEdges="B4A4 A4B4">
        <lane id=":B4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="74.30,303.20 74.30,296.80" outlineShape="72.30,303.20 72.30,296.80 73.68,296.68 74.80,296.30 75.68,295.67 76.30,294.80 76.30,303.20"/>
    </edge>
    <edge id=":B4_w0" function="walkingarea">
        <lane id=":B4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.79" width="4.00" shape="76.30,303.20 72.30,303.20 72.30,306.20 87.70,306.20 87.70,303.20 83.70,303.20"/>
    </edge>
    <edge id=":B4_w1" function="walkingarea">
        <lane id=":B4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="87.70,296.80 87.70,293.80 86.20,292.30 83.20,292.30 83.33,293.68 83.70,294.80 84.32,295.67 85.20,296.30 86.32,296.67"/>
    </edge>
    <edge id=":B4_w2" function="walkingarea">
        <lane id=":B4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="76.80,292.30 73.80,292.30 72.30,293.80 72.30,296.80 73.68,296.68 74.80,296.30 75.68,295.67 76.30,294.80 76.68,293.68"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="155.20,7.70 154.82,5.03 153.67,3.12 153.10,2.78"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="8.86" length="13.63" width="3.20" shape="158.40,7.70 159.18,3.63 161.53,0.73 165.43,-1.02 166.90,-1.17"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="153.10,2.78 151.77,1.98 149.10,1.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="8.86" length="4.02" width="3.20" shape="166.90,-1.17 170.90,-1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="170.90,1.60 168.23,1.98 166.32,3.12 165.98,3.70"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="170.90,1.60 149.10,1.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="165.98,3.70 165.18,5.03 164.80,7.70"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="149.10,-1.60 170.90,-1.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="149.10,-1.60 154.57,-1.02 154.75,-0.94"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="154.75,-0.94 158.47,0.72 160.82,3.63 161.60,7.70"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="166.40,5.70 153.60,5.70" outlineShape="166.50,7.70 153.50,7.70 153.48,6.32 153.10,5.20 152.47,4.33 151.60,3.70 168.40,3.70 167.52,4.32 166.90,5.20 166.53,6.32"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="168.90,-3.20 168.90,3.20" outlineShape="170.90,-3.20 170.90,3.30 170.90,3.20 169.53,3.33 168.40,3.70 167.52,4.32 166.90,5.20 166.90,-3.20"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="151.10,3.20 151.10,-3.20" outlineShape="149.10,3.20 149.10,-3.20 153.10,-3.20 153.10,5.20 152.47,4.33 151.60,3.70 150.47,3.33"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="149.10,3.20 149.10,6.20 150.60,7.70 153.60,7.70 153.48,6.32 153.10,5.20 152.47,4.33 151.60,3.70 150.47,3.33"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="166.40,7.70 169.40,7.70 170.90,6.20 170.90,3.20 169.53,3.33 168.40,3.70 167.52,4.32 166.90,5.20 166.53,6.32"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.05" width="4.00" shape="166.90,-3.20 170.90,-3.20 170.90,-6.20 149.10,-6.20 149.10,-3.20 153.10,-3.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="155.20,85.90 154.82,83.23 153.67,81.33 153.10,80.98"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="155.20,85.90 155.20,64.10"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="158.40,85.90 158.40,64.10"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="9.44" length="5.01" width="3.20" shape="158.40,85.90 159.11,80.94"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="153.10,80.98 151.77,80.18 149.10,79.80"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="9.44" length="15.15" width="3.20" shape="159.11,80.94 159.18,80.43 161.53,76.53 165.43,74.18 170.90,73.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="170.90,79.80 168.23,80.18 166.32,81.32 165.98,81.90"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="170.90,79.80 149.10,79.80"/>
        <lane id=":C1_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="170.90,76.60 149.10,76.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="9.44" length="5.01" width="3.20" shape="170.90,76.60 165.94,75.89"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="165.98,81.90 165.18,83.23 164.80,85.90"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="9.44" length="15.15" width="3.20" shape="165.94,75.89 165.43,75.82 161.53,73.47 159.18,69.57 158.40,64.10"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="164.80,64.10 165.18,66.77 166.33,68.67 166.90,69.02"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="164.80,64.10 164.80,85.90"/>
        <lane id=":C1_9_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="161.60,64.10 161.60,85.90"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="9.44" length="5.01" width="3.20" shape="161.60,64.10 160.89,69.06"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="166.90,69.02 168.23,69.82 170.90,70.20"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" disallow="pedestrian" speed="9.44" length="15.15" width="3.20" shape="160.89,69.06 160.82,69.57 158.47,73.47 154.57,75.82 149.10,76.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="149.10,70.20 151.77,69.82 153.68,68.68 154.02,68.10"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="149.10,70.20 170.90,70.20"/>
        <lane id=":C1_13_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="149.10,73.40 170.90,73.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="9.44" length="5.01" width="3.20" shape="149.10,73.40 154.06,74.11"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="154.02,68.10 154.82,66.77 155.20,64.10"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" disallow="pedestrian" speed="9.44" length="15.15" width="3.20" shape="154.06,74.11 154.57,74.18 158.47,76.53 160.82,80.43 161.60,85.90"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="166.40,83.90 153.60,83.90" outlineShape="166.50,85.90 153.50,85.90 153.48,84.53 153.10,83.40 152.47,82.53 151.60,81.90 168.40,81.90 167.53,82.53 166.90,83.40 166.53,84.53"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="168.90,68.60 168.90,81.40" outlineShape="170.90,68.50 170.90,81.50 169.53,81.52 168.40,81.90 167.53,82.53 166.90,83.40 166.90,66.60 167.53,67.48 168.40,68.10 169.53,68.48"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="153.60,66.10 166.40,66.10" outlineShape="153.50,64.10 166.50,64.10 166.53,65.48 166.90,66.60 167.53,67.48 168.40,68.10 151.60,68.10 152.48,67.47 153.10,66.60 153.48,65.48"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="151.10,81.40 151.10,68.60" outlineShape="149.10,81.50 149.10,68.50 150.48,68.48 151.60,68.10 152.48,67.47 153.10,66.60 153.10,83.40 152.47,82.53 151.60,81.90 150.47,81.53"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="149.10,81.40 149.10,84.40 150.60,85.90 153.60,85.90 153.48,84.53 153.10,83.40 152.47,82.53 151.60,81.90 150.47,81.53"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="166.40,85.90 169.40,85.90 170.90,84.40 170.90,81.40 169.53,81.52 168.40,81.90 167.53,82.53 166.90,83.40 166.53,84.53"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="170.90,68.60 170.90,65.60 169.40,64.10 166.40,64.10 166.53,65.48 166.90,66.60 167.53,67.48 168.40,68.10 169.53,68.48"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="153.60,64.10 150.60,64.10 149.10,65.60 149.10,68.60 150.48,68.48 151.60,68.10 152.48,67.47 153.10,66.60 153.48,65.48"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="155.20,164.60 154.82,161.71 153.67,159.65 153.10,159.28"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="155.20,164.60 155.20,135.40"/>
        <lane id=":C2_1_1" index="1" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="158.40,164.60 158.40,135.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="10.10" length="6.44" width="3.20" shape="158.40,164.60 159.11,158.20"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="153.10,159.28 151.77,158.41 149.10,158.00"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="10.10" length="16.78" width="3.20" shape="159.11,158.20 159.18,157.51 161.53,152.45 165.43,149.41 170.90,148.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="170.90,158.00 168.23,158.41 166.32,159.65 165.80,160.60"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="170.90,158.00 149.10,158.00"/>
        <lane id=":C2_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="170.90,154.80 149.10,154.80"/>
        <lane id=":C2_5_2" index="2" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="170.90,151.60 149.10,151.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="10.10" length="3.93" width="3.20" shape="170.90,151.60 167.04,150.88"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="165.80,160.60 165.18,161.71 164.80,164.60"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" disallow="pedestrian" speed="10.10" length="19.29" width="3.20" shape="167.04,150.88 165.43,150.59 161.53,147.55 159.18,142.49 158.40,135.40"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="164.80,135.40 165.18,138.29 166.33,140.35 166.90,140.72"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="164.80,135.40 164.80,164.60"/>
        <lane id=":C2_10_1" index="1" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="161.60,135.40 161.60,164.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="10.10" length="6.44" width="3.20" shape="161.60,135.40 160.89,141.80"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="166.90,140.72 168.23,141.59 170.90,142.00"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" disallow="pedestrian" speed="10.10" length="16.78" width="3.20" shape="160.89,141.80 160.82,142.49 158.47,147.55 154.57,150.59 149.10,151.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="149.10,142.00 151.77,141.59 153.68,140.35 154.20,139.40"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="149.10,142.00 170.90,142.00"/>
        <lane id=":C2_14_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="149.10,145.20 170.90,145.20"/>
        <lane id=":C2_14_2" index="2" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="149.10,148.40 170.90,148.40"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="10.10" length="3.93" width="3.20" shape="149.10,148.40 152.96,149.12"/>
    </edge>
    <edge id=":C2_24" function="internal">
        <lane id=":C2_24_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="154.20,139.40 154.82,138.29 155.20,135.40"/>
    </edge>
    <edge id=":C2_25" function="internal">
        <lane id=":C2_25_0" index="0" disallow="pedestrian" speed="10.10" length="19.29" width="3.20" shape="152.96,149.12 154.57,149.41 158.47,152.45 160.82,157.51 161.60,164.60"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="166.40,162.60 153.60,162.60" outlineShape="166.50,164.60 153.50,164.60 153.48,163.07 153.10,161.82 152.47,160.85 152.16,160.60 167.84,160.60 167.53,160.85 166.90,161.82 166.53,163.07"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="168.90,140.40 168.90,159.60" outlineShape="170.90,140.30 170.90,159.70 169.53,159.74 168.40,160.16 167.53,160.85 166.90,161.82 166.90,138.18 167.53,139.15 168.40,139.84 169.53,140.26"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="153.60,137.40 166.40,137.40" outlineShape="153.50,135.40 166.50,135.40 166.53,136.93 166.90,138.18 167.53,139.15 167.84,139.40 152.16,139.40 152.47,139.15 153.10,138.18 153.47,136.93"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="151.10,159.60 151.10,140.40" outlineShape="149.10,159.70 149.10,140.30 150.47,140.26 151.60,139.84 152.47,139.15 153.10,138.18 153.10,161.82 152.47,160.85 151.60,160.16 150.47,159.74"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="149.10,159.60 149.10,163.10 150.60,164.60 153.60,164.60 153.48,163.07 153.10,161.82 152.47,160.85 151.60,160.16 150.47,159.74"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="166.40,164.60 169.40,164.60 170.90,163.10 170.90,159.60 169.53,159.74 168.40,160.16 167.53,160.85 166.90,161.82 166.53,163.07"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="170.90,140.40 170.90,136.90 169.40,135.40 166.40,135.40 166.53,136.93 166.90,138.18 167.53,139.15 168.40,139.84 169.53,140.26"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="153.60,135.40 150.60,135.40 149.10,136.90 149.10,140.40 150.47,140.26 151.60,139.84 152.47,139.15 153.10,138.18 153.47,136.93"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="155.20,235.90 154.82,233.23 153.67,231.32 153.10,230.98"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="155.20,235.90 155.20,214.10"/>
        <lane id=":C3_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="158.40,235.90 158.40,214.10"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="9.44" length="5.01" width="3.20" shape="158.40,235.90 159.11,230.94"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="153.10,230.98 151.77,230.18 149.10,229.80"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian" speed="9.44" length="15.15" width="3.20" shape="159.11,230.94 159.18,230.43 161.53,226.52 165.43,224.18 170.90,223.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="170.90,229.80 168.23,230.18 166.32,231.33 165.98,231.90"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="170.90,229.80 149.10,229.80"/>
        <lane id=":C3_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="170.90,226.60 149.10,226.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="9.44" length="5.01" width="3.20" shape="170.90,226.60 165.94,225.89"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="165.98,231.90 165.18,233.23 164.80,235.90"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" disallow="pedestrian" speed="9.44" length="15.15" width="3.20" shape="165.94,225.89 165.43,225.82 161.53,223.47 159.18,219.57 158.40,214.10"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="164.80,214.10 165.18,216.77 166.33,218.68 166.90,219.02"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="164.80,214.10 164.80,235.90"/>
        <lane id=":C3_9_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="161.60,214.10 161.60,235.90"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian" speed="9.44" length="5.01" width="3.20" shape="161.60,214.10 160.89,219.06"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="166.90,219.02 168.23,219.82 170.90,220.20"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" disallow="pedestrian" speed="9.44" length="15.15" width="3.20" shape="160.89,219.06 160.82,219.57 158.47,223.47 154.57,225.82 149.10,226.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="149.10,220.20 151.77,219.82 153.68,218.67 154.02,218.10"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="149.10,220.20 170.90,220.20"/>
        <lane id=":C3_13_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="149.10,223.40 170.90,223.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian" speed="9.44" length="5.01" width="3.20" shape="149.10,223.40 154.06,224.11"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="154.02,218.10 154.82,216.77 155.20,214.10"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" disallow="pedestrian" speed="9.44" length="15.15" width="3.20" shape="154.06,224.11 154.57,224.18 158.47,226.53 160.82,230.43 161.60,235.90"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3C4 C4C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="166.40,233.90 153.60,233.90" outlineShape="166.50,235.90 153.50,235.90 153.48,234.53 153.10,233.40 152.47,232.53 151.60,231.90 168.40,231.90 167.52,232.53 166.90,233.40 166.53,234.53"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="168.90,218.60 168.90,231.40" outlineShape="170.90,218.50 170.90,231.50 169.53,231.53 168.40,231.90 167.52,232.53 166.90,233.40 166.90,216.60 167.53,217.48 168.40,218.10 169.53,218.47"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="153.60,216.10 166.40,216.10" outlineShape="153.50,214.10 166.50,214.10 166.53,215.48 166.90,216.60 167.53,217.48 168.40,218.10 151.60,218.10 152.48,217.47 153.10,216.60 153.48,215.47"/>
    </edge>
    <edge id=":C3_c3" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="151.10,231.40 151.10,218.60" outlineShape="149.10,231.50 149.10,218.50 150.48,218.48 151.60,218.10 152.48,217.47 153.10,216.60 153.10,233.40 152.47,232.53 151.60,231.90 150.47,231.53"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="149.10,231.40 149.10,234.40 150.60,235.90 153.60,235.90 153.48,234.53 153.10,233.40 152.47,232.53 151.60,231.90 150.47,231.53"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="166.40,235.90 169.40,235.90 170.90,234.40 170.90,231.40 169.53,231.53 168.40,231.90 167.52,232.53 166.90,233.40 166.53,234.53"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="170.90,218.60 170.90,215.60 169.40,214.10 166.40,214.10 166.53,215.48 166.90,216.60 167.53,217.48 168.40,218.10 169.53,218.47"/>
    </edge>
    <edge id=":C3_w3" function="walkingarea">
        <lane id=":C3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="153.60,214.10 150.60,214.10 149.10,215.60 149.10,218.60 150.48,218.48 151.60,218.10 152.48,217.47 153.10,216.60 153.48,215.47"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="170.90,301.60 149.10,301.60"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="170.90,301.60 165.43,301.02 165.25,300.94"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="165.25,300.94 161.53,299.28 159.18,296.37 158.40,292.30"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="164.80,292.30 165.18,294.97 166.33,296.88 166.90,297.22"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" disallow="pedestrian" speed="8.86" length="13.63" width="3.20" shape="161.60,292.30 160.82,296.37 158.47,299.27 154.57,301.02 153.10,301.17"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="166.90,297.22 168.23,298.02 170.90,298.40"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" disallow="pedestrian" speed="8.86" length="4.02" width="3.20" shape="153.10,301.17 149.10,301.60"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="149.10,298.40 151.77,298.02 153.68,296.88 154.02,296.30"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="149.10,298.40 170.90,298.40"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="154.02,296.30 154.82,294.97 155.20,292.30"/>
    </edge>
    <edge id=":C4_c0" function="crossing" crossingEdges="C4D4 D4C4">
        <lane id=":C4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="168.90,296.80 168.90,303.20" outlineShape="170.90,296.80 170.90,303.20 166.90,303.20 166.90,294.80 167.53,295.67 168.40,296.30 169.53,296.67"/>
    </edge>
    <edge id=":C4_c1" function="crossing" crossingEdges="C4C3 C3C4">
        <lane id=":C4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="153.60,294.30 166.40,294.30" outlineShape="153.50,292.30 166.50,292.30 166.53,293.68 166.90,294.80 167.53,295.67 168.40,296.30 151.60,296.30 152.48,295.67 153.10,294.80 153.48,293.68"/>
    </edge>
    <edge id=":C4_c2" function="crossing" crossingEdges="C4B4 B4C4">
        <lane id=":C4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="151.10,303.20 151.10,296.80" outlineShape="149.10,303.20 149.10,296.80 150.48,296.68 151.60,296.30 152.48,295.67 153.10,294.80 153.10,303.20"/>
    </edge>
    <edge id=":C4_w0" function="walkingarea">
        <lane id=":C4_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.05" width="4.00" shape="153.10,303.20 149.10,303.20 149.10,306.20 170.90,306.20 170.90,303.20 166.90,303.20"/>
    </edge>
    <edge id=":C4_w1" function="walkingarea">
        <lane id=":C4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="170.90,296.80 170.90,293.80 169.40,292.30 166.40,292.30 166.53,293.68 166.90,294.80 167.53,295.67 168.40,296.30 169.53,296.67"/>
    </edge>
    <edge id=":C4_w2" function="walkingarea">
        <lane id=":C4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="153.60,292.30 150.60,292.30 149.10,293.80 149.10,296.80 150.48,296.68 151.60,296.30 152.48,295.67 153.10,294.80 153.48,293.68"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="238.40,7.70 238.02,5.03 236.88,3.12 236.30,2.78"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian" speed="8.21" length="10.89" width="3.20" shape="238.40,7.70 238.98,3.63 240.73,0.73 243.63,-1.02"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="236.30,2.78 234.97,1.98 232.30,1.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" disallow="pedestrian" speed="8.21" length="4.11" width="3.20" shape="243.63,-1.02 247.70,-1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="247.70,1.60 245.03,1.98 243.12,3.12 242.78,3.70"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="247.70,1.60 232.30,1.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="242.78,3.70 241.98,5.03 241.60,7.70"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="232.30,-1.60 247.70,-1.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" disallow="pedestrian" speed="8.21" length="4.23" width="3.20" shape="232.30,-1.60 236.37,-1.02 236.47,-0.96"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" disallow="pedestrian" speed="8.21" length="10.77" width="3.20" shape="236.47,-0.96 239.28,0.72 241.02,3.63 241.60,7.70"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="243.20,5.70 236.80,5.70" outlineShape="243.30,7.70 236.70,7.70 236.68,6.32 236.30,5.20 235.68,4.33 234.80,3.70 245.20,3.70 244.32,4.32 243.70,5.20 243.32,6.32"/>
    </edge>
    <edge id=":D0_c1" function="crossing" crossingEdges="D0E0 E0D0">
        <lane id=":D0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="245.70,-3.20 245.70,3.20" outlineShape="247.70,-3.20 247.70,3.30 247.70,3.20 246.33,3.33 245.20,3.70 244.32,4.32 243.70,5.20 243.70,-3.20"/>
    </edge>
    <edge id=":D0_c2" function="crossing" crossingEdges="D0C0 C0D0">
        <lane id=":D0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.30,3.20 234.30,-3.20" outlineShape="232.30,3.20 232.30,-3.20 236.30,-3.20 236.30,5.20 235.68,4.33 234.80,3.70 233.68,3.33"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="232.30,3.20 232.30,6.20 233.80,7.70 236.80,7.70 236.68,6.32 236.30,5.20 235.68,4.33 234.80,3.70 233.68,3.33"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="243.20,7.70 246.20,7.70 247.70,6.20 247.70,3.20 246.33,3.33 245.20,3.70 244.32,4.32 243.70,5.20 243.32,6.32"/>
    </edge>
    <edge id=":D0_w2" function="walkingarea">
        <lane id=":D0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.79" width="4.00" shape="243.70,-3.20 247.70,-3.20 247.70,-6.20 232.30,-6.20 232.30,-3.20 236.30,-3.20"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="238.40,85.90 238.02,83.23 236.88,81.33 236.30,80.98"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="238.40,85.90 238.40,64.10"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="238.40,85.90 238.98,80.43 239.06,80.25"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="236.30,80.98 234.97,80.18 232.30,79.80"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="239.06,80.25 240.73,76.53 243.63,74.18 247.70,73.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="247.70,79.80 245.03,80.18 243.12,81.32 242.78,81.90"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="247.70,79.80 232.30,79.80"/>
        <lane id=":D1_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="247.70,76.60 232.30,76.60"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="247.70,76.60 243.97,75.88"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="242.78,81.90 241.98,83.23 241.60,85.90"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="243.97,75.88 243.63,75.82 240.72,73.47 238.98,69.57 238.40,64.10"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="241.60,64.10 241.98,66.77 243.12,68.67 243.70,69.02"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="241.60,64.10 241.60,85.90"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="241.60,64.10 241.02,69.57 240.94,69.75"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="243.70,69.02 245.03,69.82 247.70,70.20"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="240.94,69.75 239.27,73.47 236.37,75.82 232.30,76.60"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="232.30,70.20 234.97,69.82 236.88,68.68 237.22,68.10"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="232.30,70.20 247.70,70.20"/>
        <lane id=":D1_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="232.30,73.40 247.70,73.40"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="232.30,73.40 236.03,74.12"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="237.22,68.10 238.02,66.77 238.40,64.10"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="236.03,74.12 236.37,74.18 239.28,76.53 241.02,80.43 241.60,85.90"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="243.20,83.90 236.80,83.90" outlineShape="243.30,85.90 236.70,85.90 236.68,84.53 236.30,83.40 235.68,82.53 234.80,81.90 245.20,81.90 244.32,82.53 243.70,83.40 243.32,84.53"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1E1 E1D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="245.70,68.60 245.70,81.40" outlineShape="247.70,68.50 247.70,81.50 246.33,81.52 245.20,81.90 244.32,82.53 243.70,83.40 243.70,66.60 244.32,67.48 245.20,68.10 246.32,68.48"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="236.80,66.10 243.20,66.10" outlineShape="236.70,64.10 243.30,64.10 243.33,65.48 243.70,66.60 244.32,67.48 245.20,68.10 234.80,68.10 235.68,67.47 236.30,66.60 236.68,65.48"/>
    </edge>
    <edge id=":D1_c3" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="234.30,81.40 234.30,68.60" outlineShape="232.30,81.50 232.30,68.50 233.68,68.48 234.80,68.10 235.68,67.47 236.30,66.60 236.30,83.40 235.68,82.53 234.80,81.90 233.68,81.53"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="232.30,81.40 232.30,84.40 233.80,85.90 236.80,85.90 236.68,84.53 236.30,83.40 235.68,82.53 234.80,81.90 233.68,81.53"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="243.20,85.90 246.20,85.90 247.70,84.40 247.70,81.40 246.33,81.52 245.20,81.90 244.32,82.53 243.70,83.40 243.32,84.53"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="247.70,68.60 247.70,65.60 246.20,64.10 243.20,64.10 243.33,65.48 243.70,66.60 244.32,67.48 245.20,68.10 246.32,68.48"/>
    </edge>
    <edge id=":D1_w3" function="walkingarea">
        <lane id=":D1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="236.80,64.10 233.80,64.10 232.30,65.60 232.30,68.60 233.68,68.48 234.80,68.10 235.68,67.47 236.30,66.60 236.68,65.48"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="238.40,164.60 238.02,161.71 236.88,159.65 236.30,159.28"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="238.40,164.60 238.40,135.40"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" disallow="pedestrian" speed="9.59" length="7.40" width="3.20" shape="238.40,164.60 238.98,157.51 239.08,157.24"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="236.30,159.28 234.97,158.41 232.30,158.00"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" disallow="pedestrian" speed="9.59" length="13.46" width="3.20" shape="239.08,157.24 240.73,152.45 243.63,149.41 247.70,148.40"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="247.70,158.00 245.03,158.41 243.12,159.65 242.60,160.60"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="247.70,158.00 232.30,158.00"/>
        <lane id=":D2_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="247.70,154.80 232.30,154.80"/>
        <lane id=":D2_4_2" index="2" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="247.70,151.60 232.30,151.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="9.59" length="3.01" width="3.20" shape="247.70,151.60 244.78,150.87"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="242.60,160.60 241.98,161.71 241.60,164.60"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" disallow="pedestrian" speed="9.59" length="17.85" width="3.20" shape="244.78,150.87 243.63,150.59 240.72,147.55 238.98,142.49 238.40,135.40"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="241.60,135.40 241.98,138.29 243.12,140.35 243.70,140.72"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="241.60,135.40 241.60,164.60"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" disallow="pedestrian" speed="9.59" length="7.40" width="3.20" shape="241.60,135.40 241.02,142.49 240.92,142.76"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="243.70,140.72 245.03,141.59 247.70,142.00"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" disallow="pedestrian" speed="9.59" length="13.46" width="3.20" shape="240.92,142.76 239.27,147.55 236.37,150.59 232.30,151.60"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="232.30,142.00 234.97,141.59 236.88,140.35 237.40,139.40"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="232.30,142.00 247.70,142.00"/>
        <lane id=":D2_12_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="232.30,145.20 247.70,145.20"/>
        <lane id=":D2_12_2" index="2" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="232.30,148.40 247.70,148.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" disallow="pedestrian" speed="9.59" length="3.01" width="3.20" shape="232.30,148.40 235.22,149.13"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="237.40,139.40 238.02,138.29 238.40,135.40"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" disallow="pedestrian" speed="9.59" length="17.85" width="3.20" shape="235.22,149.13 236.37,149.41 239.28,152.45 241.02,157.51 241.60,164.60"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="243.20,162.60 236.80,162.60" outlineShape="243.30,164.60 236.70,164.60 236.68,163.07 236.30,161.82 235.68,160.85 235.36,160.60 244.64,160.60 244.32,160.85 243.70,161.82 243.32,163.07"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2E2 E2D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="245.70,140.40 245.70,159.60" outlineShape="247.70,140.30 247.70,159.70 246.33,159.74 245.20,160.16 244.32,160.85 243.70,161.82 243.70,138.18 244.32,139.15 245.20,139.84 246.32,140.26"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="236.80,137.40 243.20,137.40" outlineShape="236.70,135.40 243.30,135.40 243.33,136.93 243.70,138.18 244.32,139.15 244.64,139.40 235.36,139.40 235.68,139.15 236.30,138.18 236.68,136.93"/>
    </edge>
    <edge id=":D2_c3" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c3_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="234.30,159.60 234.30,140.40" outlineShape="232.30,159.70 232.30,140.30 233.68,140.26 234.80,139.84 235.68,139.15 236.30,138.18 236.30,161.82 235.68,160.85 234.80,160.16 233.68,159.74"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="232.30,159.60 232.30,163.10 233.80,164.60 236.80,164.60 236.68,163.07 236.30,161.82 235.68,160.85 234.80,160.16 233.68,159.74"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="243.20,164.60 246.20,164.60 247.70,163.10 247.70,159.60 246.33,159.74 245.20,160.16 244.32,160.85 243.70,161.82 243.32,163.07"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="247.70,140.40 247.70,136.90 246.20,135.40 243.20,135.40 243.33,136.93 243.70,138.18 244.32,139.15 245.20,139.84 246.32,140.26"/>
    </edge>
    <edge id=":D2_w3" function="walkingarea">
        <lane id=":D2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="236.80,135.40 233.80,135.40 232.30,136.90 232.30,140.40 233.68,140.26 234.80,139.84 235.68,139.15 236.30,138.18 236.68,136.93"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="238.40,235.90 238.02,233.23 236.88,231.32 236.30,230.98"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="238.40,235.90 238.40,214.10"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="238.40,235.90 238.98,230.43 239.06,230.25"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="236.30,230.98 234.97,230.18 232.30,229.80"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="239.06,230.25 240.73,226.53 243.63,224.18 247.70,223.40"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="247.70,229.80 245.03,230.18 243.12,231.33 242.78,231.90"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="247.70,229.80 232.30,229.80"/>
        <lane id=":D3_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="247.70,226.60 232.30,226.60"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="247.70,226.60 243.97,225.88"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="242.78,231.90 241.98,233.23 241.60,235.90"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="243.97,225.88 243.63,225.82 240.72,223.47 238.98,219.57 238.40,214.10"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="241.60,214.10 241.98,216.77 243.12,218.68 243.70,219.02"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="241.60,214.10 241.60,235.90"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="241.60,214.10 241.02,219.57 240.94,219.75"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="243.70,219.02 245.03,219.82 247.70,220.20"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="240.94,219.75 239.27,223.47 236.37,225.82 232.30,226.60"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="232.30,220.20 234.97,219.82 236.88,218.67 237.22,218.10"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="232.30,220.20 247.70,220.20"/>
        <lane id=":D3_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="232.30,223.40 247.70,223.40"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="232.30,223.40 236.03,224.12"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="237.22,218.10 238.02,216.77 238.40,214.10"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="236.03,224.12 236.37,224.18 239.28,226.53 241.02,230.43 241.60,235.90"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3D4 D4D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="243.20,233.90 236.80,233.90" outlineShape="243.30,235.90 236.70,235.90 236.68,234.53 236.30,233.40 235.68,232.53 234.80,231.90 245.20,231.90 244.32,232.53 243.70,233.40 243.32,234.53"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3E3 E3D3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="245.70,218.60 245.70,231.40" outlineShape="247.70,218.50 247.70,231.50 246.33,231.53 245.20,231.90 244.32,232.53 243.70,233.40 243.70,216.60 244.32,217.48 245.20,218.10 246.32,218.47"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="236.80,216.10 243.20,216.10" outlineShape="236.70,214.10 243.30,214.10 243.33,215.48 243.70,216.60 244.32,217.48 245.20,218.10 234.80,218.10 235.68,217.47 236.30,216.60 236.68,215.47"/>
    </edge>
    <edge id=":D3_c3" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="234.30,231.40 234.30,218.60" outlineShape="232.30,231.50 232.30,218.50 233.68,218.48 234.80,218.10 235.68,217.47 236.30,216.60 236.30,233.40 235.68,232.53 234.80,231.90 233.68,231.53"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="232.30,231.40 232.30,234.40 233.80,235.90 236.80,235.90 236.68,234.53 236.30,233.40 235.68,232.53 234.80,231.90 233.68,231.53"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="243.20,235.90 246.20,235.90 247.70,234.40 247.70,231.40 246.33,231.53 245.20,231.90 244.32,232.53 243.70,233.40 243.32,234.53"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="247.70,218.60 247.70,215.60 246.20,214.10 243.20,214.10 243.33,215.48 243.70,216.60 244.32,217.48 245.20,218.10 246.32,218.47"/>
    </edge>
    <edge id=":D3_w3" function="walkingarea">
        <lane id=":D3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="236.80,214.10 233.80,214.10 232.30,215.60 232.30,218.60 233.68,218.48 234.80,218.10 235.68,217.47 236.30,216.60 236.68,215.47"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="247.70,301.60 232.30,301.60"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" disallow="pedestrian" speed="8.21" length="4.23" width="3.20" shape="247.70,301.60 243.63,301.02 243.53,300.96"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" disallow="pedestrian" speed="8.21" length="10.77" width="3.20" shape="243.53,300.96 240.72,299.28 238.98,296.37 238.40,292.30"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="241.60,292.30 241.98,294.97 243.12,296.88 243.70,297.22"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" disallow="pedestrian" speed="8.21" length="10.89" width="3.20" shape="241.60,292.30 241.02,296.37 239.27,299.27 236.37,301.02"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="243.70,297.22 245.03,298.02 247.70,298.40"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" disallow="pedestrian" speed="8.21" length="4.11" width="3.20" shape="236.37,301.02 232.30,301.60"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="232.30,298.40 234.97,298.02 236.88,296.88 237.22,296.30"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="232.30,298.40 247.70,298.40"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="237.22,296.30 238.02,294.97 238.40,292.30"/>
    </edge>
    <edge id=":D4_c0" function="crossing" crossingEdges="D4E4 E4D4">
        <lane id=":D4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="245.70,296.80 245.70,303.20" outlineShape="247.70,296.80 247.70,303.20 243.70,303.20 243.70,294.80 244.32,295.67 245.20,296.30 246.32,296.67"/>
    </edge>
    <edge id=":D4_c1" function="crossing" crossingEdges="D4D3 D3D4">
        <lane id=":D4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="236.80,294.30 243.20,294.30" outlineShape="236.70,292.30 243.30,292.30 243.33,293.68 243.70,294.80 244.32,295.67 245.20,296.30 234.80,296.30 235.68,295.67 236.30,294.80 236.68,293.68"/>
    </edge>
    <edge id=":D4_c2" function="crossing" crossingEdges="D4C4 C4D4">
        <lane id=":D4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.30,303.20 234.30,296.80" outlineShape="232.30,303.20 232.30,296.80 233.68,296.68 234.80,296.30 235.68,295.67 236.30,294.80 236.30,303.20"/>
    </edge>
    <edge id=":D4_w0" function="walkingarea">
        <lane id=":D4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.79" width="4.00" shape="236.30,303.20 232.30,303.20 232.30,306.20 247.70,306.20 247.70,303.20 243.70,303.20"/>
    </edge>
    <edge id=":D4_w1" function="walkingarea">
        <lane id=":D4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="247.70,296.80 247.70,293.80 246.20,292.30 243.20,292.30 243.33,293.68 243.70,294.80 244.32,295.67 245.20,296.30 246.32,296.67"/>
    </edge>
    <edge id=":D4_w2" function="walkingarea">
        <lane id=":D4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="236.80,292.30 233.80,292.30 232.30,293.80 232.30,296.80 233.68,296.68 234.80,296.30 235.68,295.67 236.30,294.80 236.68,293.68"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="318.40,7.70 318.02,5.03 316.88,3.12 316.30,2.78"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" disallow="pedestrian" speed="8.21" length="10.89" width="3.20" shape="318.40,7.70 318.98,3.63 320.72,0.72 323.63,-1.02"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="316.30,2.78 314.97,1.98 312.30,1.60"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" disallow="pedestrian" speed="8.21" length="4.11" width="3.20" shape="323.63,-1.02 327.70,-1.60"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="327.70,1.60 325.03,1.98 323.12,3.12 322.78,3.70"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="327.70,1.60 312.30,1.60"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="322.78,3.70 321.98,5.03 321.60,7.70"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="312.30,-1.60 327.70,-1.60"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" disallow="pedestrian" speed="8.21" length="4.23" width="3.20" shape="312.30,-1.60 316.37,-1.02 316.47,-0.96"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" disallow="pedestrian" speed="8.21" length="10.77" width="3.20" shape="316.47,-0.96 319.27,0.72 321.02,3.63 321.60,7.70"/>
    </edge>
    <edge id=":E0_c0" function="crossing" crossingEdges="E0E1 E1E0">
        <lane id=":E0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="323.20,5.70 316.80,5.70" outlineShape="323.20,7.70 316.80,7.70 316.68,6.32 316.30,5.20 315.67,4.33 314.80,3.70 325.20,3.70 324.33,4.32 323.70,5.20 323.33,6.32"/>
    </edge>
    <edge id=":E0_c1" function="crossing" crossingEdges="E0F0 F0E0">
        <lane id=":E0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="325.70,-3.20 325.70,3.20" outlineShape="327.70,-3.20 327.70,3.20 326.33,3.33 325.20,3.70 324.33,4.32 323.70,5.20 323.70,-3.20"/>
    </edge>
    <edge id=":E0_c2" function="crossing" crossingEdges="E0D0 D0E0">
        <lane id=":E0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="314.30,3.20 314.30,-3.20" outlineShape="312.30,3.20 312.30,-3.20 316.30,-3.20 316.30,5.20 315.67,4.33 314.80,3.70 313.68,3.33"/>
    </edge>
    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="312.30,3.20 312.30,6.20 313.80,7.70 316.80,7.70 316.68,6.32 316.30,5.20 315.67,4.33 314.80,3.70 313.68,3.33"/>
    </edge>
    <edge id=":E0_w1" function="walkingarea">
        <lane id=":E0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="323.20,7.70 326.20,7.70 327.70,6.20 327.70,3.20 326.33,3.33 325.20,3.70 324.33,4.32 323.70,5.20 323.33,6.32"/>
    </edge>
    <edge id=":E0_w2" function="walkingarea">
        <lane id=":E0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.79" width="4.00" shape="323.70,-3.20 327.70,-3.20 327.70,-6.20 312.30,-6.20 312.30,-3.20 316.30,-3.20"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="318.40,85.90 318.02,83.23 316.88,81.32 316.30,80.98"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="318.40,85.90 318.40,64.10"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="318.40,85.90 318.98,80.43 319.06,80.25"/>
    </edge>
    <edge id=":E1_14" function="internal">
        <lane id=":E1_14_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="316.30,80.98 314.97,80.18 312.30,79.80"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="319.06,80.25 320.72,76.53 323.63,74.18 327.70,73.40"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="327.70,79.80 325.03,80.18 323.12,81.32 322.78,81.90"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="327.70,79.80 312.30,79.80"/>
        <lane id=":E1_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="327.70,76.60 312.30,76.60"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="327.70,76.60 323.97,75.88"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="322.78,81.90 321.98,83.23 321.60,85.90"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="323.97,75.88 323.63,75.82 320.73,73.47 318.98,69.57 318.40,64.10"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="321.60,64.10 321.98,66.77 323.12,68.67 323.70,69.02"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="321.60,64.10 321.60,85.90"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="321.60,64.10 321.02,69.57 320.94,69.75"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="323.70,69.02 325.03,69.82 327.70,70.20"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="320.94,69.75 319.28,73.47 316.37,75.82 312.30,76.60"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="312.30,70.20 314.97,69.82 316.88,68.68 317.22,68.10"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="312.30,70.20 327.70,70.20"/>
        <lane id=":E1_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="312.30,73.40 327.70,73.40"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="312.30,73.40 316.03,74.12"/>
    </edge>
    <edge id=":E1_20" function="internal">
        <lane id=":E1_20_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="317.22,68.10 318.02,66.77 318.40,64.10"/>
    </edge>
    <edge id=":E1_21" function="internal">
        <lane id=":E1_21_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="316.03,74.12 316.37,74.18 319.27,76.53 321.02,80.43 321.60,85.90"/>
    </edge>
    <edge id=":E1_c0" function="crossing" crossingEdges="E1E2 E2E1">
        <lane id=":E1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="323.20,83.90 316.80,83.90" outlineShape="323.20,85.90 316.80,85.90 316.68,84.53 316.30,83.40 315.67,82.52 314.80,81.90 325.20,81.90 324.33,82.53 323.70,83.40 323.33,84.53"/>
    </edge>
    <edge id=":E1_c1" function="crossing" crossingEdges="E1F1 F1E1">
        <lane id=":E1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="325.70,68.60 325.70,81.40" outlineShape="327.70,68.50 327.70,81.50 326.33,81.52 325.20,81.90 324.33,82.53 323.70,83.40 323.70,66.60 324.33,67.48 325.20,68.10 326.33,68.48"/>
    </edge>
    <edge id=":E1_c2" function="crossing" crossingEdges="E1E0 E0E1">
        <lane id=":E1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="316.80,66.10 323.20,66.10" outlineShape="316.80,64.10 323.20,64.10 323.33,65.48 323.70,66.60 324.33,67.48 325.20,68.10 314.80,68.10 315.67,67.47 316.30,66.60 316.67,65.48"/>
    </edge>
    <edge id=":E1_c3" function="crossing" crossingEdges="E1D1 D1E1">
        <lane id=":E1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="314.30,81.40 314.30,68.60" outlineShape="312.30,81.50 312.30,68.50 313.68,68.48 314.80,68.10 315.67,67.47 316.30,66.60 316.30,83.40 315.67,82.52 314.80,81.90 313.68,81.52"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="312.30,81.40 312.30,84.40 313.80,85.90 316.80,85.90 316.68,84.53 316.30,83.40 315.67,82.52 314.80,81.90 313.68,81.52"/>
    </edge>
    <edge id=":E1_w1" function="walkingarea">
        <lane id=":E1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="323.20,85.90 326.20,85.90 327.70,84.40 327.70,81.40 326.33,81.52 325.20,81.90 324.33,82.53 323.70,83.40 323.33,84.53"/>
    </edge>
    <edge id=":E1_w2" function="walkingarea">
        <lane id=":E1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="327.70,68.60 327.70,65.60 326.20,64.10 323.20,64.10 323.33,65.48 323.70,66.60 324.33,67.48 325.20,68.10 326.33,68.48"/>
    </edge>
    <edge id=":E1_w3" function="walkingarea">
        <lane id=":E1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="316.80,64.10 313.80,64.10 312.30,65.60 312.30,68.60 313.68,68.48 314.80,68.10 315.67,67.47 316.30,66.60 316.67,65.48"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="318.40,164.60 318.02,161.71 316.88,159.65 316.30,159.28"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="318.40,164.60 318.40,135.40"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" disallow="pedestrian" speed="9.59" length="7.40" width="3.20" shape="318.40,164.60 318.98,157.51 319.08,157.24"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="316.30,159.28 314.97,158.41 312.30,158.00"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" disallow="pedestrian" speed="9.59" length="13.46" width="3.20" shape="319.08,157.24 320.72,152.45 323.63,149.41 327.70,148.40"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="327.70,158.00 325.03,158.41 323.12,159.65 322.60,160.60"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="327.70,158.00 312.30,158.00"/>
        <lane id=":E2_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="327.70,154.80 312.30,154.80"/>
        <lane id=":E2_4_2" index="2" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="327.70,151.60 312.30,151.60"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" disallow="pedestrian" speed="9.59" length="3.01" width="3.20" shape="327.70,151.60 324.78,150.87"/>
    </edge>
    <edge id=":E2_18" function="internal">
        <lane id=":E2_18_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="322.60,160.60 321.98,161.71 321.60,164.60"/>
    </edge>
    <edge id=":E2_19" function="internal">
        <lane id=":E2_19_0" index="0" disallow="pedestrian" speed="9.59" length="17.85" width="3.20" shape="324.78,150.87 323.63,150.59 320.73,147.55 318.98,142.49 318.40,135.40"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="321.60,135.40 321.98,138.29 323.12,140.35 323.70,140.72"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="321.60,135.40 321.60,164.60"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" disallow="pedestrian" speed="9.59" length="7.40" width="3.20" shape="321.60,135.40 321.02,142.49 320.92,142.76"/>
    </edge>
    <edge id=":E2_20" function="internal">
        <lane id=":E2_20_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="323.70,140.72 325.03,141.59 327.70,142.00"/>
    </edge>
    <edge id=":E2_21" function="internal">
        <lane id=":E2_21_0" index="0" disallow="pedestrian" speed="9.59" length="13.46" width="3.20" shape="320.92,142.76 319.28,147.55 316.37,150.59 312.30,151.60"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="312.30,142.00 314.97,141.59 316.88,140.35 317.40,139.40"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="312.30,142.00 327.70,142.00"/>
        <lane id=":E2_12_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="312.30,145.20 327.70,145.20"/>
        <lane id=":E2_12_2" index="2" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="312.30,148.40 327.70,148.40"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" disallow="pedestrian" speed="9.59" length="3.01" width="3.20" shape="312.30,148.40 315.22,149.13"/>
    </edge>
    <edge id=":E2_22" function="internal">
        <lane id=":E2_22_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="317.40,139.40 318.02,138.29 318.40,135.40"/>
    </edge>
    <edge id=":E2_23" function="internal">
        <lane id=":E2_23_0" index="0" disallow="pedestrian" speed="9.59" length="17.85" width="3.20" shape="315.22,149.13 316.37,149.41 319.27,152.45 321.02,157.51 321.60,164.60"/>
    </edge>
    <edge id=":E2_c0" function="crossing" crossingEdges="E2E3 E3E2">
        <lane id=":E2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="323.20,162.60 316.80,162.60" outlineShape="323.20,164.60 316.80,164.60 316.68,163.07 316.30,161.82 315.67,160.85 315.36,160.60 324.64,160.60 324.33,160.85 323.70,161.82 323.33,163.07"/>
    </edge>
    <edge id=":E2_c1" function="crossing" crossingEdges="E2F2 F2E2">
        <lane id=":E2_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="325.70,140.40 325.70,159.60" outlineShape="327.70,140.30 327.70,159.70 326.33,159.74 325.20,160.16 324.33,160.85 323.70,161.82 323.70,138.18 324.33,139.15 325.20,139.84 326.33,140.26"/>
    </edge>
    <edge id=":E2_c2" function="crossing" crossingEdges="E2E1 E1E2">
        <lane id=":E2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="316.80,137.40 323.20,137.40" outlineShape="316.80,135.40 323.20,135.40 323.33,136.93 323.70,138.18 324.33,139.15 324.64,139.40 315.36,139.40 315.67,139.15 316.30,138.18 316.67,136.93"/>
    </edge>
    <edge id=":E2_c3" function="crossing" crossingEdges="E2D2 D2E2">
        <lane id=":E2_c3_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="314.30,159.60 314.30,140.40" outlineShape="312.30,159.70 312.30,140.30 313.68,140.26 314.80,139.84 315.67,139.15 316.30,138.18 316.30,161.82 315.67,160.85 314.80,160.16 313.68,159.74"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="312.30,159.60 312.30,163.10 313.80,164.60 316.80,164.60 316.68,163.07 316.30,161.82 315.67,160.85 314.80,160.16 313.68,159.74"/>
    </edge>
    <edge id=":E2_w1" function="walkingarea">
        <lane id=":E2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="323.20,164.60 326.20,164.60 327.70,163.10 327.70,159.60 326.33,159.74 325.20,160.16 324.33,160.85 323.70,161.82 323.33,163.07"/>
    </edge>
    <edge id=":E2_w2" function="walkingarea">
        <lane id=":E2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="327.70,140.40 327.70,136.90 326.20,135.40 323.20,135.40 323.33,136.93 323.70,138.18 324.33,139.15 325.20,139.84 326.33,140.26"/>
    </edge>
    <edge id=":E2_w3" function="walkingarea">
        <lane id=":E2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="316.80,135.40 313.80,135.40 312.30,136.90 312.30,140.40 313.68,140.26 314.80,139.84 315.67,139.15 316.30,138.18 316.67,136.93"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="318.40,235.90 318.02,233.23 316.88,231.32 316.30,230.98"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="318.40,235.90 318.40,214.10"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="318.40,235.90 318.98,230.43 319.06,230.25"/>
    </edge>
    <edge id=":E3_14" function="internal">
        <lane id=":E3_14_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="316.30,230.98 314.97,230.18 312.30,229.80"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="319.06,230.25 320.72,226.53 323.63,224.18 327.70,223.40"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="327.70,229.80 325.03,230.18 323.12,231.33 322.78,231.90"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="327.70,229.80 312.30,229.80"/>
        <lane id=":E3_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="327.70,226.60 312.30,226.60"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="327.70,226.60 323.97,225.88"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="322.78,231.90 321.98,233.23 321.60,235.90"/>
    </edge>
    <edge id=":E3_17" function="internal">
        <lane id=":E3_17_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="323.97,225.88 323.63,225.82 320.73,223.47 318.98,219.57 318.40,214.10"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="321.60,214.10 321.98,216.77 323.12,218.68 323.70,219.02"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="321.60,214.10 321.60,235.90"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="321.60,214.10 321.02,219.57 320.94,219.75"/>
    </edge>
    <edge id=":E3_18" function="internal">
        <lane id=":E3_18_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="323.70,219.02 325.03,219.82 327.70,220.20"/>
    </edge>
    <edge id=":E3_19" function="internal">
        <lane id=":E3_19_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="320.94,219.75 319.28,223.47 316.37,225.82 312.30,226.60"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="312.30,220.20 314.97,219.82 316.88,218.67 317.22,218.10"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="312.30,220.20 327.70,220.20"/>
        <lane id=":E3_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="312.30,223.40 327.70,223.40"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" disallow="pedestrian" speed="8.86" length="3.80" width="3.20" shape="312.30,223.40 316.03,224.12"/>
    </edge>
    <edge id=":E3_20" function="internal">
        <lane id=":E3_20_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="317.22,218.10 318.02,216.77 318.40,214.10"/>
    </edge>
    <edge id=":E3_21" function="internal">
        <lane id=":E3_21_0" index="0" disallow="pedestrian" speed="8.86" length="13.86" width="3.20" shape="316.03,224.12 316.37,224.18 319.27,226.53 321.02,230.43 321.60,235.90"/>
    </edge>
    <edge id=":E3_c0" function="crossing" crossingEdges="E3E4 E4E3">
        <lane id=":E3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="323.20,233.90 316.80,233.90" outlineShape="323.20,235.90 316.80,235.90 316.68,234.53 316.30,233.40 315.67,232.53 314.80,231.90 325.20,231.90 324.33,232.53 323.70,233.40 323.33,234.53"/>
    </edge>
    <edge id=":E3_c1" function="crossing" crossingEdges="E3F3 F3E3">
        <lane id=":E3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="325.70,218.60 325.70,231.40" outlineShape="327.70,218.50 327.70,231.50 326.33,231.53 325.20,231.90 324.33,232.53 323.70,233.40 323.70,216.60 324.33,217.48 325.20,218.10 326.33,218.47"/>
    </edge>
    <edge id=":E3_c2" function="crossing" crossingEdges="E3E2 E2E3">
        <lane id=":E3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="316.80,216.10 323.20,216.10" outlineShape="316.80,214.10 323.20,214.10 323.33,215.48 323.70,216.60 324.33,217.48 325.20,218.10 314.80,218.10 315.67,217.47 316.30,216.60 316.67,215.47"/>
    </edge>
    <edge id=":E3_c3" function="crossing" crossingEdges="E3D3 D3E3">
        <lane id=":E3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="314.30,231.40 314.30,218.60" outlineShape="312.30,231.50 312.30,218.50 313.68,218.48 314.80,218.10 315.67,217.47 316.30,216.60 316.30,233.40 315.67,232.53 314.80,231.90 313.68,231.53"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="312.30,231.40 312.30,234.40 313.80,235.90 316.80,235.90 316.68,234.53 316.30,233.40 315.67,232.53 314.80,231.90 313.68,231.53"/>
    </edge>
    <edge id=":E3_w1" function="walkingarea">
        <lane id=":E3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="323.20,235.90 326.20,235.90 327.70,234.40 327.70,231.40 326.33,231.53 325.20,231.90 324.33,232.53 323.70,233.40 323.33,234.53"/>
    </edge>
    <edge id=":E3_w2" function="walkingarea">
        <lane id=":E3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="327.70,218.60 327.70,215.60 326.20,214.10 323.20,214.10 323.33,215.48 323.70,216.60 324.33,217.48 325.20,218.10 326.33,218.47"/>
    </edge>
    <edge id=":E3_w3" function="walkingarea">
        <lane id=":E3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="316.80,214.10 313.80,214.10 312.30,215.60 312.30,218.60 313.68,218.48 314.80,218.10 315.67,217.47 316.30,216.60 316.67,215.47"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="327.70,301.60 312.30,301.60"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" disallow="pedestrian" speed="8.21" length="4.23" width="3.20" shape="327.70,301.60 323.63,301.02 323.53,300.96"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" disallow="pedestrian" speed="8.21" length="10.77" width="3.20" shape="323.53,300.96 320.73,299.28 318.98,296.37 318.40,292.30"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="321.60,292.30 321.98,294.97 323.12,296.88 323.70,297.22"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" disallow="pedestrian" speed="8.21" length="10.89" width="3.20" shape="321.60,292.30 321.02,296.37 319.28,299.27 316.37,301.02"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="323.70,297.22 325.03,298.02 327.70,298.40"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" disallow="pedestrian" speed="8.21" length="4.11" width="3.20" shape="316.37,301.02 312.30,301.60"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="312.30,298.40 314.97,298.02 316.88,296.88 317.22,296.30"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.40" width="3.20" shape="312.30,298.40 327.70,298.40"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="317.22,296.30 318.02,294.97 318.40,292.30"/>
    </edge>
    <edge id=":E4_c0" function="crossing" crossingEdges="E4F4 F4E4">
        <lane id=":E4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="325.70,296.80 325.70,303.20" outlineShape="327.70,296.80 327.70,303.20 323.70,303.20 323.70,294.80 324.33,295.67 325.20,296.30 326.33,296.67"/>
    </edge>
    <edge id=":E4_c1" function="crossing" crossingEdges="E4E3 E3E4">
        <lane id=":E4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="316.80,294.30 323.20,294.30" outlineShape="316.80,292.30 323.20,292.30 323.33,293.68 323.70,294.80 324.33,295.67 325.20,296.30 314.80,296.30 315.67,295.67 316.30,294.80 316.67,293.68"/>
    </edge>
    <edge id=":E4_c2" function="crossing" crossingEdges="E4D4 D4E4">
        <lane id=":E4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="314.30,303.20 314.30,296.80" outlineShape="312.30,303.20 312.30,296.80 313.68,296.68 314.80,296.30 315.67,295.67 316.30,294.80 316.30,303.20"/>
    </edge>
    <edge id=":E4_w0" function="walkingarea">
        <lane id=":E4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.79" width="4.00" shape="316.30,303.20 312.30,303.20 312.30,306.20 327.70,306.20 327.70,303.20 323.70,303.20"/>
    </edge>
    <edge id=":E4_w1" function="walkingarea">
        <lane id=":E4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="327.70,296.80 327.70,293.80 326.20,292.30 323.20,292.30 323.33,293.68 323.70,294.80 324.33,295.67 325.20,296.30 326.33,296.67"/>
    </edge>
    <edge id=":E4_w2" function="walkingarea">
        <lane id=":E4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="316.80,292.30 313.80,292.30 312.30,293.80 312.30,296.80 313.68,296.68 314.80,296.30 315.67,295.67 316.30,294.80 316.67,293.68"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" disallow="pedestrian" speed="5.96" length="7.42" width="3.20" shape="398.40,6.20 398.11,4.19 397.25,2.75 395.81,1.89 393.80,1.60"/>
    </edge>
    <edge id=":F0_1" function="internal">
        <lane id=":F0_1_0" index="0" disallow="pedestrian" speed="7.57" length="12.58" width="3.20" shape="393.80,-1.60 397.21,-1.11 399.65,0.35 401.11,2.79 401.60,6.20"/>
    </edge>
    <edge id=":F0_c0" function="crossing" crossingEdges="F0F1 F1F0">
        <lane id=":F0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,4.20 396.80,4.20" outlineShape="403.20,6.20 396.80,6.20 396.72,5.28 396.47,4.53 396.05,3.95 395.47,3.53 394.72,3.28 396.80,2.20 403.20,2.20 402.56,2.20 402.94,3.33"/>
    </edge>
    <edge id=":F0_w0" function="walkingarea">
        <lane id=":F0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.55" width="4.00" shape="393.80,3.20 393.80,6.20 396.80,6.20 396.72,5.28 396.47,4.53 396.05,3.95 395.47,3.53 394.72,3.28"/>
    </edge>
    <edge id=":F0_w1" function="walkingarea">
        <lane id=":F0_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.29" width="4.00" shape="403.20,6.20 406.20,6.20 405.86,2.41 404.82,-0.69 403.10,-3.10 400.69,-4.82 397.59,-5.86 393.80,-6.20 393.80,-3.20 396.67,-2.94 399.02,-2.16 400.85,-0.85 402.16,0.98 402.94,3.33"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="398.40,85.90 398.02,83.23 396.87,81.32 396.30,80.98"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="398.40,85.90 398.40,64.10"/>
    </edge>
    <edge id=":F1_6" function="internal">
        <lane id=":F1_6_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="396.30,80.98 394.97,80.18 392.30,79.80"/>
    </edge>
    <edge id=":F1_2" function="internal">
        <lane id=":F1_2_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="401.60,64.10 401.60,85.90"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="401.60,64.10 401.02,69.57 400.94,69.75"/>
    </edge>
    <edge id=":F1_7" function="internal">
        <lane id=":F1_7_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="400.94,69.75 399.28,73.47 396.37,75.82 392.30,76.60"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="392.30,70.20 394.97,69.82 396.88,68.68 397.22,68.10"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" disallow="pedestrian" speed="8.86" length="13.63" width="3.20" shape="392.30,73.40 396.37,74.18 399.27,76.53 401.02,80.43 401.17,81.90"/>
    </edge>
    <edge id=":F1_8" function="internal">
        <lane id=":F1_8_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="397.22,68.10 398.02,66.77 398.40,64.10"/>
    </edge>
    <edge id=":F1_9" function="internal">
        <lane id=":F1_9_0" index="0" disallow="pedestrian" speed="8.86" length="4.02" width="3.20" shape="401.17,81.90 401.60,85.90"/>
    </edge>
    <edge id=":F1_c0" function="crossing" crossingEdges="F1F2 F2F1">
        <lane id=":F1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,83.90 396.80,83.90" outlineShape="403.20,85.90 396.80,85.90 396.68,84.53 396.30,83.40 395.67,82.52 394.80,81.90 403.20,81.90"/>
    </edge>
    <edge id=":F1_c1" function="crossing" crossingEdges="F1F0 F0F1">
        <lane id=":F1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,66.10 403.20,66.10" outlineShape="396.80,64.10 403.20,64.10 403.20,68.10 394.80,68.10 395.67,67.47 396.30,66.60 396.67,65.48"/>
    </edge>
    <edge id=":F1_c2" function="crossing" crossingEdges="F1E1 E1F1">
        <lane id=":F1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="394.30,81.40 394.30,68.60" outlineShape="392.30,81.50 392.30,68.50 393.68,68.48 394.80,68.10 395.67,67.47 396.30,66.60 396.30,83.40 395.67,82.52 394.80,81.90 393.67,81.52"/>
    </edge>
    <edge id=":F1_w0" function="walkingarea">
        <lane id=":F1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="392.30,81.40 392.30,84.40 393.80,85.90 396.80,85.90 396.68,84.53 396.30,83.40 395.67,82.52 394.80,81.90 393.67,81.52"/>
    </edge>
    <edge id=":F1_w1" function="walkingarea">
        <lane id=":F1_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.05" width="4.00" shape="403.20,81.90 403.20,85.90 406.20,85.90 406.20,64.10 403.20,64.10 403.20,68.10"/>
    </edge>
    <edge id=":F1_w2" function="walkingarea">
        <lane id=":F1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="396.80,64.10 393.80,64.10 392.30,65.60 392.30,68.60 393.68,68.48 394.80,68.10 395.67,67.47 396.30,66.60 396.67,65.48"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" disallow="pedestrian" speed="6.89" length="5.96" width="3.20" shape="398.40,164.60 398.02,161.71 396.87,159.65 396.30,159.28"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="398.40,164.60 398.40,135.40"/>
    </edge>
    <edge id=":F2_7" function="internal">
        <lane id=":F2_7_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" width="3.20" shape="396.30,159.28 394.97,158.41 392.30,158.00"/>
    </edge>
    <edge id=":F2_2" function="internal">
        <lane id=":F2_2_0" index="0" disallow="pedestrian" speed="13.89" length="29.20" width="3.20" shape="401.60,135.40 401.60,164.60"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" disallow="pedestrian" speed="10.20" length="8.87" width="3.20" shape="401.60,135.40 401.02,143.89 400.92,144.24"/>
        <lane id=":F2_3_1" index="1" disallow="pedestrian" speed="9.59" length="7.40" width="3.20" shape="401.60,135.40 401.02,142.49 400.92,142.76"/>
    </edge>
    <edge id=":F2_8" function="internal">
        <lane id=":F2_8_0" index="0" disallow="pedestrian" speed="10.20" length="14.84" width="3.20" shape="400.92,144.24 399.28,149.95 396.37,153.59 392.30,154.80"/>
        <lane id=":F2_8_1" index="1" disallow="pedestrian" speed="9.59" length="13.46" width="3.20" shape="400.92,142.76 399.28,147.55 396.37,150.59 392.30,151.60"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" disallow="pedestrian" speed="6.89" length="6.06" width="3.20" shape="392.30,142.00 394.97,141.59 396.88,140.35 397.40,139.40"/>
    </edge>
    <edge id=":F2_6" function="internal">
        <lane id=":F2_6_0" index="0" disallow="pedestrian" speed="9.59" length="16.85" width="3.20" shape="392.30,148.40 396.37,149.41 399.27,152.45 401.02,157.51 401.27,160.60"/>
    </edge>
    <edge id=":F2_9" function="internal">
        <lane id=":F2_9_0" index="0" disallow="pedestrian" speed="6.89" length="4.18" width="3.20" shape="397.40,139.40 398.02,138.29 398.40,135.40"/>
    </edge>
    <edge id=":F2_10" function="internal">
        <lane id=":F2_10_0" index="0" disallow="pedestrian" speed="9.59" length="4.01" width="3.20" shape="401.27,160.60 401.60,164.60"/>
    </edge>
    <edge id=":F2_c0" function="crossing" crossingEdges="F2F3 F3F2">
        <lane id=":F2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,162.60 396.80,162.60" outlineShape="403.20,164.60 396.80,164.60 396.68,163.07 396.30,161.82 395.67,160.85 395.36,160.60 403.20,160.60"/>
    </edge>
    <edge id=":F2_c1" function="crossing" crossingEdges="F2F1 F1F2">
        <lane id=":F2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,137.40 403.20,137.40" outlineShape="396.80,135.40 403.20,135.40 403.20,139.40 395.36,139.40 395.67,139.15 396.30,138.18 396.67,136.93"/>
    </edge>
    <edge id=":F2_c2" function="crossing" crossingEdges="F2E2 E2F2">
        <lane id=":F2_c2_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="394.30,159.60 394.30,140.40" outlineShape="392.30,159.70 392.30,140.30 393.68,140.26 394.80,139.84 395.67,139.15 396.30,138.18 396.30,161.82 395.67,160.85 394.80,160.16 393.67,159.74"/>
    </edge>
    <edge id=":F2_w0" function="walkingarea">
        <lane id=":F2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="392.30,159.60 392.30,163.10 393.80,164.60 396.80,164.60 396.68,163.07 396.30,161.82 395.67,160.85 394.80,160.16 393.67,159.74"/>
    </edge>
    <edge id=":F2_w1" function="walkingarea">
        <lane id=":F2_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.98" width="4.00" shape="403.20,160.60 403.20,164.60 406.20,164.60 406.20,135.40 403.20,135.40 403.20,139.40"/>
    </edge>
    <edge id=":F2_w2" function="walkingarea">
        <lane id=":F2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="396.80,135.40 393.80,135.40 392.30,136.90 392.30,140.40 393.68,140.26 394.80,139.84 395.67,139.15 396.30,138.18 396.67,136.93"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="398.40,235.90 398.02,233.23 396.87,231.32 396.30,230.98"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="398.40,235.90 398.40,214.10"/>
    </edge>
    <edge id=":F3_6" function="internal">
        <lane id=":F3_6_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="396.30,230.98 394.97,230.18 392.30,229.80"/>
    </edge>
    <edge id=":F3_2" function="internal">
        <lane id=":F3_2_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="401.60,214.10 401.60,235.90"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" disallow="pedestrian" speed="8.86" length="5.70" width="3.20" shape="401.60,214.10 401.02,219.57 400.94,219.75"/>
    </edge>
    <edge id=":F3_7" function="internal">
        <lane id=":F3_7_0" index="0" disallow="pedestrian" speed="8.86" length="11.96" width="3.20" shape="400.94,219.75 399.28,223.47 396.37,225.82 392.30,226.60"/>
    </edge>
    <edge id=":F3_4" function="internal">
        <lane id=":F3_4_0" index="0" disallow="pedestrian" speed="6.76" length="5.59" width="3.20" shape="392.30,220.20 394.97,219.82 396.88,218.67 397.22,218.10"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" disallow="pedestrian" speed="8.86" length="13.63" width="3.20" shape="392.30,223.40 396.37,224.18 399.27,226.53 401.02,230.43 401.17,231.90"/>
    </edge>
    <edge id=":F3_8" function="internal">
        <lane id=":F3_8_0" index="0" disallow="pedestrian" speed="6.76" length="4.25" width="3.20" shape="397.22,218.10 398.02,216.77 398.40,214.10"/>
    </edge>
    <edge id=":F3_9" function="internal">
        <lane id=":F3_9_0" index="0" disallow="pedestrian" speed="8.86" length="4.02" width="3.20" shape="401.17,231.90 401.60,235.90"/>
    </edge>
    <edge id=":F3_c0" function="crossing" crossingEdges="F3F4 F4F3">
        <lane id=":F3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,233.90 396.80,233.90" outlineShape="403.20,235.90 396.80,235.90 396.68,234.53 396.30,233.40 395.67,232.53 394.80,231.90 403.20,231.90"/>
    </edge>
    <edge id=":F3_c1" function="crossing" crossingEdges="F3F2 F2F3">
        <lane id=":F3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,216.10 403.20,216.10" outlineShape="396.80,214.10 403.20,214.10 403.20,218.10 394.80,218.10 395.67,217.47 396.30,216.60 396.67,215.47"/>
    </edge>
    <edge id=":F3_c2" function="crossing" crossingEdges="F3E3 E3F3">
        <lane id=":F3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="394.30,231.40 394.30,218.60" outlineShape="392.30,231.50 392.30,218.50 393.68,218.48 394.80,218.10 395.67,217.47 396.30,216.60 396.30,233.40 395.67,232.53 394.80,231.90 393.67,231.53"/>
    </edge>
    <edge id=":F3_w0" function="walkingarea">
        <lane id=":F3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="392.30,231.40 392.30,234.40 393.80,235.90 396.80,235.90 396.68,234.53 396.30,233.40 395.67,232.53 394.80,231.90 393.67,231.53"/>
    </edge>
    <edge id=":F3_w1" function="walkingarea">
        <lane id=":F3_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.05" width="4.00" shape="403.20,231.90 403.20,235.90 406.20,235.90 406.20,214.10 403.20,214.10 403.20,218.10"/>
    </edge>
    <edge id=":F3_w2" function="walkingarea">
        <lane id=":F3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="396.80,214.10 393.80,214.10 392.30,215.60 392.30,218.60 393.68,218.48 394.80,218.10 395.67,217.47 396.30,216.60 396.67,215.47"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.58" width="3.20" shape="401.60,293.80 401.11,297.21 399.65,299.65 397.21,301.11 393.80,301.60"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" disallow="pedestrian" speed="5.96" length="2.64" width="3.20" shape="393.80,298.40 395.81,298.11 396.33,297.80"/>
    </edge>
    <edge id=":F4_2" function="internal">
        <lane id=":F4_2_0" index="0" disallow="pedestrian" speed="5.96" length="4.78" width="3.20" shape="396.33,297.80 397.25,297.25 398.11,295.81 398.40,293.80"/>
    </edge>
    <edge id=":F4_c0" function="crossing" crossingEdges="F4F3 F3F4">
        <lane id=":F4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,295.80 403.20,295.80" outlineShape="396.80,293.80 403.20,293.80 402.94,296.67 402.56,297.80 403.20,297.80 396.80,297.80 394.70,296.72 395.47,296.47 396.05,296.05 396.47,295.47 396.72,294.72"/>
    </edge>
    <edge id=":F4_w0" function="walkingarea">
        <lane id=":F4_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.29" width="4.00" shape="393.80,303.20 393.80,306.20 397.59,305.86 400.69,304.82 403.10,303.10 404.82,300.69 405.86,297.59 406.20,293.80 403.20,293.80 402.94,296.67 402.16,299.02 400.85,300.85 399.02,302.16 396.67,302.94"/>
    </edge>
    <edge id=":F4_w1" function="walkingarea">
        <lane id=":F4_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.55" width="4.00" shape="396.80,293.80 393.80,293.80 393.80,296.80 394.72,296.72 395.47,296.47 396.05,296.05 396.47,295.47 396.72,294.72"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="3" type="downtown">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="57.90" width="3.00" shape="4.70,6.20 4.70,64.10"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="57.90" width="3.20" shape="1.60,6.20 1.60,64.10"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="3" type="downtown">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="66.10" width="3.00" shape="6.20,-4.70 72.30,-4.70"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="66.10" width="3.20" shape="6.20,-1.60 72.30,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="3" type="downtown">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="57.90" width="3.00" shape="-4.70,64.10 -4.70,6.20"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="57.90" width="3.20" shape="-1.60,64.10 -1.60,6.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="3" type="downtown">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="4.70,85.90 4.70,135.40"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="1.60,85.90 1.60,135.40"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="5" type="downtown_av2">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="7.70,67.10 72.30,67.10"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="7.70,70.20 72.30,70.20"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="7.70,73.40 72.30,73.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="3" type="downtown">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="-4.70,135.40 -4.70,85.90"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="-1.60,135.40 -1.60,85.90"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="3" type="downtown">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="4.70,164.60 4.70,214.10"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="1.60,164.60 1.60,214.10"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="6" type="downtown_av3">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.50" shape="7.70,138.65 72.30,138.65"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="7.70,142.00 72.30,142.00"/>
        <lane id="A2B2_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="7.70,145.20 72.30,145.20"/>
        <lane id="A2B2_3" index="3" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="7.70,148.40 72.30,148.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="3" type="downtown">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="-4.70,214.10 -4.70,164.60"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="-1.60,214.10 -1.60,164.60"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="3" type="downtown">
        <lane id="A3A4_0" index="0" allow="pedestrian" speed="13.89" length="57.90" width="3.00" shape="4.70,235.90 4.70,293.80"/>
        <lane id="A3A4_1" index="1" disallow="pedestrian" speed="13.89" length="57.90" width="3.20" shape="1.60,235.90 1.60,293.80"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="5" type="downtown_av2">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="7.70,217.10 72.30,217.10"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="7.70,220.20 72.30,220.20"/>
        <lane id="A3B3_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="7.70,223.40 72.30,223.40"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="3" type="downtown">
        <lane id="A4A3_0" index="0" allow="pedestrian" speed="13.89" length="57.90" width="3.00" shape="-4.70,293.80 -4.70,235.90"/>
        <lane id="A4A3_1" index="1" disallow="pedestrian" speed="13.89" length="57.90" width="3.20" shape="-1.60,293.80 -1.60,235.90"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="3" type="downtown">
        <lane id="A4B4_0" index="0" allow="pedestrian" speed="13.89" length="66.10" width="3.00" shape="6.20,295.30 72.30,295.30"/>
        <lane id="A4B4_1" index="1" disallow="pedestrian" speed="13.89" length="66.10" width="3.20" shape="6.20,298.40 72.30,298.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="3" type="downtown">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="66.10" width="3.00" shape="72.30,4.70 6.20,4.70"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="66.10" width="3.20" shape="72.30,1.60 6.20,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="3" type="downtown">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="84.70,7.70 84.70,64.10"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="81.60,7.70 81.60,64.10"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="3" type="downtown">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="87.70,-4.70 149.10,-4.70"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="87.70,-1.60 149.10,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="5" type="downtown_av2">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="72.30,82.90 7.70,82.90"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="72.30,79.80 7.70,79.80"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="72.30,76.60 7.70,76.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="3" type="downtown">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="75.30,64.10 75.30,7.70"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="78.40,64.10 78.40,7.70"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="3" type="downtown">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="84.70,85.90 84.70,135.40"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="81.60,85.90 81.60,135.40"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="5" type="downtown_av2">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="87.70,67.10 149.10,67.10"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="87.70,70.20 149.10,70.20"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="87.70,73.40 149.10,73.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="6" type="downtown_av3">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.50" shape="72.30,161.35 7.70,161.35"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="72.30,158.00 7.70,158.00"/>
        <lane id="B2A2_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="72.30,154.80 7.70,154.80"/>
        <lane id="B2A2_3" index="3" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="72.30,151.60 7.70,151.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="3" type="downtown">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="75.30,135.40 75.30,85.90"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="78.40,135.40 78.40,85.90"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="3" type="downtown">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="84.70,164.60 84.70,214.10"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="81.60,164.60 81.60,214.10"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="6" type="downtown_av3">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.50" shape="87.70,138.65 149.10,138.65"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="87.70,142.00 149.10,142.00"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="87.70,145.20 149.10,145.20"/>
        <lane id="B2C2_3" index="3" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="87.70,148.40 149.10,148.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="5" type="downtown_av2">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="72.30,232.90 7.70,232.90"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="72.30,229.80 7.70,229.80"/>
        <lane id="B3A3_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="72.30,226.60 7.70,226.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="3" type="downtown">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="75.30,214.10 75.30,164.60"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="78.40,214.10 78.40,164.60"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="3" type="downtown">
        <lane id="B3B4_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="84.70,235.90 84.70,292.30"/>
        <lane id="B3B4_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="81.60,235.90 81.60,292.30"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="5" type="downtown_av2">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="87.70,217.10 149.10,217.10"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="87.70,220.20 149.10,220.20"/>
        <lane id="B3C3_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="87.70,223.40 149.10,223.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="3" type="downtown">
        <lane id="B4A4_0" index="0" allow="pedestrian" speed="13.89" length="66.10" width="3.00" shape="72.30,304.70 6.20,304.70"/>
        <lane id="B4A4_1" index="1" disallow="pedestrian" speed="13.89" length="66.10" width="3.20" shape="72.30,301.60 6.20,301.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="3" type="downtown">
        <lane id="B4B3_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="75.30,292.30 75.30,235.90"/>
        <lane id="B4B3_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="78.40,292.30 78.40,235.90"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="3" type="downtown">
        <lane id="B4C4_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="87.70,295.30 149.10,295.30"/>
        <lane id="B4C4_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="87.70,298.40 149.10,298.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="3" type="downtown">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="149.10,4.70 87.70,4.70"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="149.10,1.60 87.70,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="5" type="downtown_av2">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="167.90,7.70 167.90,64.10"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="164.80,7.70 164.80,64.10"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="161.60,7.70 161.60,64.10"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="3" type="downtown">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="170.90,-4.70 232.30,-4.70"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="170.90,-1.60 232.30,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="5" type="downtown_av2">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="149.10,82.90 87.70,82.90"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="149.10,79.80 87.70,79.80"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="149.10,76.60 87.70,76.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="5" type="downtown_av2">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="152.10,64.10 152.10,7.70"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="155.20,64.10 155.20,7.70"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="158.40,64.10 158.40,7.70"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="5" type="downtown_av2">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="167.90,85.90 167.90,135.40"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="164.80,85.90 164.80,135.40"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="161.60,85.90 161.60,135.40"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="5" type="downtown_av2">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="170.90,67.10 232.30,67.10"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="170.90,70.20 232.30,70.20"/>
        <lane id="C1D1_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="170.90,73.40 232.30,73.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="6" type="downtown_av3">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.50" shape="149.10,161.35 87.70,161.35"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="149.10,158.00 87.70,158.00"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="149.10,154.80 87.70,154.80"/>
        <lane id="C2B2_3" index="3" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="149.10,151.60 87.70,151.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="5" type="downtown_av2">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="152.10,135.40 152.10,85.90"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="155.20,135.40 155.20,85.90"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="158.40,135.40 158.40,85.90"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="5" type="downtown_av2">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="167.90,164.60 167.90,214.10"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="164.80,164.60 164.80,214.10"/>
        <lane id="C2C3_2" index="2" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="161.60,164.60 161.60,214.10"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="6" type="downtown_av3">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.50" shape="170.90,138.65 232.30,138.65"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="170.90,142.00 232.30,142.00"/>
        <lane id="C2D2_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="170.90,145.20 232.30,145.20"/>
        <lane id="C2D2_3" index="3" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="170.90,148.40 232.30,148.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="5" type="downtown_av2">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="149.10,232.90 87.70,232.90"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="149.10,229.80 87.70,229.80"/>
        <lane id="C3B3_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="149.10,226.60 87.70,226.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="5" type="downtown_av2">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="152.10,214.10 152.10,164.60"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="155.20,214.10 155.20,164.60"/>
        <lane id="C3C2_2" index="2" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="158.40,214.10 158.40,164.60"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="5" type="downtown_av2">
        <lane id="C3C4_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="167.90,235.90 167.90,292.30"/>
        <lane id="C3C4_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="164.80,235.90 164.80,292.30"/>
        <lane id="C3C4_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="161.60,235.90 161.60,292.30"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="5" type="downtown_av2">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="170.90,217.10 232.30,217.10"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="170.90,220.20 232.30,220.20"/>
        <lane id="C3D3_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="170.90,223.40 232.30,223.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="3" type="downtown">
        <lane id="C4B4_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="149.10,304.70 87.70,304.70"/>
        <lane id="C4B4_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="149.10,301.60 87.70,301.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="5" type="downtown_av2">
        <lane id="C4C3_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="152.10,292.30 152.10,235.90"/>
        <lane id="C4C3_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="155.20,292.30 155.20,235.90"/>
        <lane id="C4C3_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="158.40,292.30 158.40,235.90"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="3" type="downtown">
        <lane id="C4D4_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="170.90,295.30 232.30,295.30"/>
        <lane id="C4D4_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="170.90,298.40 232.30,298.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="3" type="downtown">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="232.30,4.70 170.90,4.70"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="232.30,1.60 170.90,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="3" type="downtown">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="244.70,7.70 244.70,64.10"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="241.60,7.70 241.60,64.10"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="3" type="downtown">
        <lane id="D0E0_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="247.70,-4.70 312.30,-4.70"/>
        <lane id="D0E0_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="247.70,-1.60 312.30,-1.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="5" type="downtown_av2">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="232.30,82.90 170.90,82.90"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="232.30,79.80 170.90,79.80"/>
        <lane id="D1C1_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="232.30,76.60 170.90,76.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="3" type="downtown">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="235.30,64.10 235.30,7.70"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="238.40,64.10 238.40,7.70"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="3" type="downtown">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="244.70,85.90 244.70,135.40"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="241.60,85.90 241.60,135.40"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="5" type="downtown_av2">
        <lane id="D1E1_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="247.70,67.10 312.30,67.10"/>
        <lane id="D1E1_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="247.70,70.20 312.30,70.20"/>
        <lane id="D1E1_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="247.70,73.40 312.30,73.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="6" type="downtown_av3">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.50" shape="232.30,161.35 170.90,161.35"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="232.30,158.00 170.90,158.00"/>
        <lane id="D2C2_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="232.30,154.80 170.90,154.80"/>
        <lane id="D2C2_3" index="3" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="232.30,151.60 170.90,151.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="3" type="downtown">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="235.30,135.40 235.30,85.90"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="238.40,135.40 238.40,85.90"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="3" type="downtown">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="244.70,164.60 244.70,214.10"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="241.60,164.60 241.60,214.10"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="6" type="downtown_av3">
        <lane id="D2E2_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.50" shape="247.70,138.65 312.30,138.65"/>
        <lane id="D2E2_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="247.70,142.00 312.30,142.00"/>
        <lane id="D2E2_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="247.70,145.20 312.30,145.20"/>
        <lane id="D2E2_3" index="3" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="247.70,148.40 312.30,148.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="5" type="downtown_av2">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="232.30,232.90 170.90,232.90"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="232.30,229.80 170.90,229.80"/>
        <lane id="D3C3_2" index="2" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="232.30,226.60 170.90,226.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="3" type="downtown">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="235.30,214.10 235.30,164.60"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="238.40,214.10 238.40,164.60"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="3" type="downtown">
        <lane id="D3D4_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="244.70,235.90 244.70,292.30"/>
        <lane id="D3D4_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="241.60,235.90 241.60,292.30"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="5" type="downtown_av2">
        <lane id="D3E3_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="247.70,217.10 312.30,217.10"/>
        <lane id="D3E3_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="247.70,220.20 312.30,220.20"/>
        <lane id="D3E3_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="247.70,223.40 312.30,223.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="3" type="downtown">
        <lane id="D4C4_0" index="0" allow="pedestrian" speed="13.89" length="61.40" width="3.00" shape="232.30,304.70 170.90,304.70"/>
        <lane id="D4C4_1" index="1" disallow="pedestrian" speed="13.89" length="61.40" width="3.20" shape="232.30,301.60 170.90,301.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="3" type="downtown">
        <lane id="D4D3_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="235.30,292.30 235.30,235.90"/>
        <lane id="D4D3_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="238.40,292.30 238.40,235.90"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="3" type="downtown">
        <lane id="D4E4_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="247.70,295.30 312.30,295.30"/>
        <lane id="D4E4_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="247.70,298.40 312.30,298.40"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="3" type="downtown">
        <lane id="E0D0_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="312.30,4.70 247.70,4.70"/>
        <lane id="E0D0_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="312.30,1.60 247.70,1.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="3" type="downtown">
        <lane id="E0E1_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="324.70,7.70 324.70,64.10"/>
        <lane id="E0E1_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="321.60,7.70 321.60,64.10"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="3" type="downtown">
        <lane id="E0F0_0" index="0" allow="pedestrian" speed="13.89" length="66.10" width="3.00" shape="327.70,-4.70 393.80,-4.70"/>
        <lane id="E0F0_1" index="1" disallow="pedestrian" speed="13.89" length="66.10" width="3.20" shape="327.70,-1.60 393.80,-1.60"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="5" type="downtown_av2">
        <lane id="E1D1_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="312.30,82.90 247.70,82.90"/>
        <lane id="E1D1_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="312.30,79.80 247.70,79.80"/>
        <lane id="E1D1_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="312.30,76.60 247.70,76.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="3" type="downtown">
        <lane id="E1E0_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="315.30,64.10 315.30,7.70"/>
        <lane id="E1E0_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="318.40,64.10 318.40,7.70"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="3" type="downtown">
        <lane id="E1E2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="324.70,85.90 324.70,135.40"/>
        <lane id="E1E2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="321.60,85.90 321.60,135.40"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="5" type="downtown_av2">
        <lane id="E1F1_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="327.70,67.10 392.30,67.10"/>
        <lane id="E1F1_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="327.70,70.20 392.30,70.20"/>
        <lane id="E1F1_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="327.70,73.40 392.30,73.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="6" type="downtown_av3">
        <lane id="E2D2_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.50" shape="312.30,161.35 247.70,161.35"/>
        <lane id="E2D2_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="312.30,158.00 247.70,158.00"/>
        <lane id="E2D2_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="312.30,154.80 247.70,154.80"/>
        <lane id="E2D2_3" index="3" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="312.30,151.60 247.70,151.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="3" type="downtown">
        <lane id="E2E1_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="315.30,135.40 315.30,85.90"/>
        <lane id="E2E1_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="318.40,135.40 318.40,85.90"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="3" type="downtown">
        <lane id="E2E3_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="324.70,164.60 324.70,214.10"/>
        <lane id="E2E3_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="321.60,164.60 321.60,214.10"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="6" type="downtown_av3">
        <lane id="E2F2_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.50" shape="327.70,138.65 392.30,138.65"/>
        <lane id="E2F2_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="327.70,142.00 392.30,142.00"/>
        <lane id="E2F2_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="327.70,145.20 392.30,145.20"/>
        <lane id="E2F2_3" index="3" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="327.70,148.40 392.30,148.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="5" type="downtown_av2">
        <lane id="E3D3_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="312.30,232.90 247.70,232.90"/>
        <lane id="E3D3_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="312.30,229.80 247.70,229.80"/>
        <lane id="E3D3_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="312.30,226.60 247.70,226.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="3" type="downtown">
        <lane id="E3E2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="315.30,214.10 315.30,164.60"/>
        <lane id="E3E2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="318.40,214.10 318.40,164.60"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="3" type="downtown">
        <lane id="E3E4_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="324.70,235.90 324.70,292.30"/>
        <lane id="E3E4_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="321.60,235.90 321.60,292.30"/>
    </edge>
    <edge id="E3F3" from="E3" to="F3" priority="5" type="downtown_av2">
        <lane id="E3F3_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="327.70,217.10 392.30,217.10"/>
        <lane id="E3F3_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="327.70,220.20 392.30,220.20"/>
        <lane id="E3F3_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="327.70,223.40 392.30,223.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="3" type="downtown">
        <lane id="E4D4_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="312.30,304.70 247.70,304.70"/>
        <lane id="E4D4_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="312.30,301.60 247.70,301.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="3" type="downtown">
        <lane id="E4E3_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="3.00" shape="315.30,292.30 315.30,235.90"/>
        <lane id="E4E3_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="318.40,292.30 318.40,235.90"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="3" type="downtown">
        <lane id="E4F4_0" index="0" allow="pedestrian" speed="13.89" length="66.10" width="3.00" shape="327.70,295.30 393.80,295.30"/>
        <lane id="E4F4_1" index="1" disallow="pedestrian" speed="13.89" length="66.10" width="3.20" shape="327.70,298.40 393.80,298.40"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="3" type="downtown">
        <lane id="F0E0_0" index="0" allow="pedestrian" speed="13.89" length="66.10" width="3.00" shape="393.80,4.70 327.70,4.70"/>
        <lane id="F0E0_1" index="1" disallow="pedestrian" speed="13.89" length="66.10" width="3.20" shape="393.80,1.60 327.70,1.60"/>
    </edge>
    <edge id="F0F1" from="F0" to="F1" priority="3" type="downtown">
        <lane id="F0F1_0" index="0" allow="pedestrian" speed="13.89" length="57.90" width="3.00" shape="404.70,6.20 404.70,64.10"/>
        <lane id="F0F1_1" index="1" disallow="pedestrian" speed="13.89" length="57.90" width="3.20" shape="401.60,6.20 401.60,64.10"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="5" type="downtown_av2">
        <lane id="F1E1_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="392.30,82.90 327.70,82.90"/>
        <lane id="F1E1_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="392.30,79.80 327.70,79.80"/>
        <lane id="F1E1_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="392.30,76.60 327.70,76.60"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="3" type="downtown">
        <lane id="F1F0_0" index="0" allow="pedestrian" speed="13.89" length="57.90" width="3.00" shape="395.30,64.10 395.30,6.20"/>
        <lane id="F1F0_1" index="1" disallow="pedestrian" speed="13.89" length="57.90" width="3.20" shape="398.40,64.10 398.40,6.20"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="3" type="downtown">
        <lane id="F1F2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="404.70,85.90 404.70,135.40"/>
        <lane id="F1F2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="401.60,85.90 401.60,135.40"/>
    </edge>
    <edge id="F2E2" from="F2" to="E2" priority="6" type="downtown_av3">
        <lane id="F2E2_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.50" shape="392.30,161.35 327.70,161.35"/>
        <lane id="F2E2_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="392.30,158.00 327.70,158.00"/>
        <lane id="F2E2_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="392.30,154.80 327.70,154.80"/>
        <lane id="F2E2_3" index="3" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="392.30,151.60 327.70,151.60"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="3" type="downtown">
        <lane id="F2F1_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="395.30,135.40 395.30,85.90"/>
        <lane id="F2F1_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="398.40,135.40 398.40,85.90"/>
    </edge>
    <edge id="F2F3" from="F2" to="F3" priority="3" type="downtown">
        <lane id="F2F3_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="404.70,164.60 404.70,214.10"/>
        <lane id="F2F3_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="401.60,164.60 401.60,214.10"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="5" type="downtown_av2">
        <lane id="F3E3_0" index="0" allow="pedestrian" speed="13.89" length="64.60" width="3.00" shape="392.30,232.90 327.70,232.90"/>
        <lane id="F3E3_1" index="1" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="392.30,229.80 327.70,229.80"/>
        <lane id="F3E3_2" index="2" disallow="pedestrian" speed="13.89" length="64.60" width="3.20" shape="392.30,226.60 327.70,226.60"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="3" type="downtown">
        <lane id="F3F2_0" index="0" allow="pedestrian" speed="13.89" length="49.50" width="3.00" shape="395.30,214.10 395.30,164.60"/>
        <lane id="F3F2_1" index="1" disallow="pedestrian" speed="13.89" length="49.50" width="3.20" shape="398.40,214.10 398.40,164.60"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="3" type="downtown">
        <lane id="F3F4_0" index="0" allow="pedestrian" speed="13.89" length="57.90" width="3.00" shape="404.70,235.90 404.70,293.80"/>
        <lane id="F3F4_1" index="1" disallow="pedestrian" speed="13.89" length="57.90" width="3.20" shape="401.60,235.90 401.60,293.80"/>
    </edge>
    <edge id="F4E4" from="F4" to="E4" priority="3" type="downtown">
        <lane id="F4E4_0" index="0" allow="pedestrian" speed="13.89" length="66.10" width="3.00" shape="393.80,304.70 327.70,304.70"/>
        <lane id="F4E4_1" index="1" disallow="pedestrian" speed="13.89" length="66.10" width="3.20" shape="393.80,301.60 327.70,301.60"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="3" type="downtown">
        <lane id="F4F3_0" index="0" allow="pedestrian" speed="13.89" length="57.90" width="3.00" shape="395.30,293.80 395.30,235.90"/>
        <lane id="F4F3_1" index="1" disallow="pedestrian" speed="13.89" length="57.90" width="3.20" shape="398.40,293.80 398.40,235.90"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="37" state="GggrrgGrGr"/>
        <phase duration="5"  state="GggrrgGrrr"/>
        <phase duration="3"  state="yyyrryyrrr"/>
        <phase duration="37" state="rrrggrrGrG"/>
        <phase duration="5"  state="rrrggrrrrr"/>
        <phase duration="3"  state="rrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGGgrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrgGGGgrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrryyyyyrrryyyyyrrrr"/>
        <phase duration="37" state="gGgrrrrrgGgrrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrrgGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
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
        <phase duration="37" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="37" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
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
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGGgrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrgGGGgrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrryyyyyrrryyyyyrrrr"/>
        <phase duration="37" state="gGgrrrrrgGgrrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrrgGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGGgrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrgGGGgrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrryyyyyrrryyyyyrrrr"/>
        <phase duration="37" state="gGgrrrrrgGgrrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrrgGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="F1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="F2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGggrrrrG"/>
        <phase duration="5"  state="gGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrr"/>
        <phase duration="37" state="rrrrrggGGr"/>
        <phase duration="5"  state="rrrrrggrrr"/>
        <phase duration="3"  state="rrrrryyrrr"/>
    </tlLogic>
    <tlLogic id="F3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 :A0_w1_0" intLanes=":A0_0_0 :A0_2_0 :A0_c0_0" shape="-6.20,6.20 6.20,6.20 6.20,-6.20 2.41,-5.86 -0.69,-4.82 -3.10,-3.10 -4.82,-0.69 -5.86,2.41">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="0.00" y="75.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_5_0 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-6.20,85.90 6.20,85.90 6.37,85.07 6.58,84.78 6.87,84.57 7.24,84.44 7.70,84.40 7.70,65.60 6.87,65.43 6.57,65.22 6.37,64.93 6.24,64.56 6.20,64.10 -6.20,64.10">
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
    <junction id="A2" type="traffic_light" x="0.00" y="150.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 B2A2_2 B2A2_3 A1A2_0 A1A2_1 :A2_w1_0 :A2_w2_0 :A2_w0_0" intLanes=":A2_0_0 :A2_7_0 :A2_7_1 :A2_8_0 :A2_9_0 :A2_10_0 :A2_6_0 :A2_c0_0 :A2_c1_0 :A2_c2_0" shape="-6.20,164.60 6.20,164.60 6.37,163.77 6.58,163.48 6.87,163.27 7.24,163.14 7.70,163.10 7.70,136.90 6.87,136.73 6.58,136.53 6.37,136.23 6.24,135.86 6.20,135.40 -6.20,135.40">
        <request index="0" response="1010010000" foes="1010010000" cont="0"/>
        <request index="1" response="0111010000" foes="0111010000" cont="1"/>
        <request index="2" response="0111010000" foes="0111010000" cont="1"/>
        <request index="3" response="0111000000" foes="0111000000" cont="1"/>
        <request index="4" response="1101000111" foes="1101000111" cont="1"/>
        <request index="5" response="1100000000" foes="1100000000" cont="1"/>
        <request index="6" response="1010011000" foes="1010011110" cont="0"/>
        <request index="7" response="0000000000" foes="0001001111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="0.00" y="225.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 B3A3_2 A2A3_0 A2A3_1 :A3_w1_0 :A3_w2_0 :A3_w0_0" intLanes=":A3_0_0 :A3_6_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_5_0 :A3_c0_0 :A3_c1_0 :A3_c2_0" shape="-6.20,235.90 6.20,235.90 6.37,235.07 6.58,234.78 6.87,234.57 7.24,234.44 7.70,234.40 7.70,215.60 6.87,215.43 6.58,215.22 6.37,214.93 6.24,214.56 6.20,214.10 -6.20,214.10">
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
    <junction id="A4" type="priority" x="0.00" y="300.00" incLanes="B4A4_0 B4A4_1 A3A4_0 A3A4_1 :A4_w1_0" intLanes=":A4_0_0 :A4_2_0 :A4_c0_0" shape="6.20,306.20 6.20,293.80 -6.20,293.80 -5.86,297.59 -4.82,300.69 -3.10,303.10 -0.69,304.82 2.41,305.86">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="80.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_6_0 :B0_7_0 :B0_8_0 :B0_3_0 :B0_4_0 :B0_9_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="73.80,7.70 86.20,7.70 86.37,6.87 86.58,6.57 86.87,6.37 87.24,6.24 87.70,6.20 87.70,-6.20 72.30,-6.20 72.30,6.20 73.13,6.37 73.43,6.58 73.63,6.87 73.76,7.24">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="80.00" y="75.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 A1B1_0 A1B1_1 A1B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_14_0 :B1_1_0 :B1_15_0 :B1_16_0 :B1_4_0 :B1_4_1 :B1_17_0 :B1_18_0 :B1_8_0 :B1_19_0 :B1_20_0 :B1_11_0 :B1_11_1 :B1_21_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="73.80,85.90 86.20,85.90 86.37,85.07 86.58,84.78 86.87,84.57 87.24,84.44 87.70,84.40 87.70,65.60 86.87,65.43 86.58,65.22 86.37,64.93 86.24,64.56 86.20,64.10 73.80,64.10 73.63,64.93 73.42,65.22 73.13,65.43 72.76,65.56 72.30,65.60 72.30,84.40 73.13,84.57 73.42,84.78 73.63,85.07 73.76,85.44">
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
    <junction id="B2" type="traffic_light" x="80.00" y="150.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 C2B2_2 C2B2_3 B1B2_0 B1B2_1 A2B2_0 A2B2_1 A2B2_2 A2B2_3 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_16_0 :B2_1_0 :B2_17_0 :B2_18_0 :B2_4_0 :B2_4_1 :B2_4_2 :B2_19_0 :B2_20_0 :B2_9_0 :B2_21_0 :B2_22_0 :B2_12_0 :B2_12_1 :B2_12_2 :B2_23_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="73.80,164.60 86.20,164.60 86.37,163.77 86.58,163.48 86.87,163.27 87.24,163.14 87.70,163.10 87.70,136.90 86.87,136.73 86.58,136.53 86.37,136.23 86.24,135.86 86.20,135.40 73.80,135.40 73.63,136.23 73.42,136.52 73.13,136.73 72.76,136.86 72.30,136.90 72.30,163.10 73.13,163.27 73.42,163.47 73.63,163.77 73.76,164.14">
        <request index="0"  response="10010000000001110000" foes="10010000000001110000" cont="1"/>
        <request index="1"  response="01011111100011110000" foes="01011111110011110000" cont="0"/>
        <request index="2"  response="00111111001011110000" foes="00111111001011110000" cont="1"/>
        <request index="3"  response="00110000000000000000" foes="00111000001000000000" cont="1"/>
        <request index="4"  response="10100000000000000101" foes="10101000011000000111" cont="0"/>
        <request index="5"  response="10100000000000000100" foes="10101000011000000111" cont="0"/>
        <request index="6"  response="10100000010000000100" foes="10101000011000000111" cont="0"/>
        <request index="7"  response="01100111110000000100" foes="01100111111000000110" cont="1"/>
        <request index="8"  response="01100111000000000000" foes="01100111000000000000" cont="1"/>
        <request index="9"  response="01011111000011111000" foes="01011111000011111100" cont="0"/>
        <request index="10" response="11001111000011110010" foes="11001111000011110010" cont="1"/>
        <request index="11" response="11000000000000000000" foes="11000000000010000010" cont="1"/>
        <request index="12" response="10100000010100000000" foes="10100000011110000110" cont="0"/>
        <request index="13" response="10100000010000000000" foes="10100000011110000110" cont="0"/>
        <request index="14" response="10100000010000000100" foes="10100000011110000110" cont="0"/>
        <request index="15" response="10010000010001111100" foes="10010000011001111110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000001000001111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000111000111111100" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000000111110000010" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111110001110001" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="80.00" y="225.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 C3B3_2 B2B3_0 B2B3_1 A3B3_0 A3B3_1 A3B3_2 :B3_w1_0 :B3_w2_0 :B3_w3_0 :B3_w0_0" intLanes=":B3_14_0 :B3_1_0 :B3_15_0 :B3_16_0 :B3_4_0 :B3_4_1 :B3_17_0 :B3_18_0 :B3_8_0 :B3_19_0 :B3_20_0 :B3_11_0 :B3_11_1 :B3_21_0 :B3_c0_0 :B3_c1_0 :B3_c2_0 :B3_c3_0" shape="73.80,235.90 86.20,235.90 86.37,235.07 86.58,234.78 86.87,234.57 87.24,234.44 87.70,234.40 87.70,215.60 86.87,215.43 86.58,215.22 86.37,214.93 86.24,214.56 86.20,214.10 73.80,214.10 73.63,214.93 73.42,215.22 73.13,215.43 72.76,215.56 72.30,215.60 72.30,234.40 73.13,234.57 73.42,234.78 73.63,235.07 73.76,235.44">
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
    <junction id="B4" type="traffic_light" x="80.00" y="300.00" incLanes="C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1 :B4_w1_0 :B4_w2_0 :B4_w0_0" intLanes=":B4_0_0 :B4_6_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_5_0 :B4_c0_0 :B4_c1_0 :B4_c2_0" shape="87.70,306.20 87.70,293.80 86.87,293.63 86.57,293.43 86.37,293.13 86.24,292.76 86.20,292.30 73.80,292.30 73.63,293.13 73.42,293.43 73.13,293.63 72.76,293.76 72.30,293.80 72.30,306.20">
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
    <junction id="C0" type="traffic_light" x="160.00" y="0.00" incLanes="C1C0_0 C1C0_1 C1C0_2 D0C0_0 D0C0_1 B0C0_0 B0C0_1 :C0_w1_0 :C0_w2_0 :C0_w0_0" intLanes=":C0_6_0 :C0_7_0 :C0_8_0 :C0_3_0 :C0_4_0 :C0_9_0 :C0_c0_0 :C0_c1_0 :C0_c2_0" shape="150.60,7.70 169.40,7.70 169.57,6.87 169.78,6.57 170.07,6.37 170.44,6.24 170.90,6.20 170.90,-6.20 149.10,-6.20 149.10,6.20 149.93,6.37 150.22,6.58 150.43,6.87 150.56,7.24">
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
    <junction id="C1" type="traffic_light" x="160.00" y="75.00" incLanes="C2C1_0 C2C1_1 C2C1_2 D1C1_0 D1C1_1 D1C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_16_0 :C1_1_0 :C1_1_1 :C1_17_0 :C1_18_0 :C1_5_0 :C1_5_1 :C1_19_0 :C1_20_0 :C1_9_0 :C1_9_1 :C1_21_0 :C1_22_0 :C1_13_0 :C1_13_1 :C1_23_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="150.60,85.90 169.40,85.90 169.57,85.07 169.78,84.78 170.07,84.57 170.44,84.44 170.90,84.40 170.90,65.60 170.07,65.43 169.78,65.22 169.57,64.93 169.44,64.56 169.40,64.10 150.60,64.10 150.43,64.93 150.22,65.22 149.93,65.43 149.56,65.56 149.10,65.60 149.10,84.40 149.93,84.57 150.22,84.78 150.43,85.07 150.56,85.44">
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
    <junction id="C2" type="traffic_light" x="160.00" y="150.00" incLanes="C3C2_0 C3C2_1 C3C2_2 D2C2_0 D2C2_1 D2C2_2 D2C2_3 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 B2C2_3 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_18_0 :C2_1_0 :C2_1_1 :C2_19_0 :C2_20_0 :C2_5_0 :C2_5_1 :C2_5_2 :C2_21_0 :C2_22_0 :C2_10_0 :C2_10_1 :C2_23_0 :C2_24_0 :C2_14_0 :C2_14_1 :C2_14_2 :C2_25_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="150.60,164.60 169.40,164.60 169.57,163.77 169.78,163.47 170.07,163.27 170.44,163.14 170.90,163.10 170.90,136.90 170.07,136.73 169.78,136.53 169.57,136.23 169.44,135.86 169.40,135.40 150.60,135.40 150.43,136.23 150.22,136.53 149.93,136.73 149.56,136.86 149.10,136.90 149.10,163.10 149.93,163.27 150.22,163.47 150.43,163.77 150.56,164.14">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="160.00" y="225.00" incLanes="C4C3_0 C4C3_1 C4C3_2 D3C3_0 D3C3_1 D3C3_2 C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2 :C3_w1_0 :C3_w2_0 :C3_w3_0 :C3_w0_0" intLanes=":C3_16_0 :C3_1_0 :C3_1_1 :C3_17_0 :C3_18_0 :C3_5_0 :C3_5_1 :C3_19_0 :C3_20_0 :C3_9_0 :C3_9_1 :C3_21_0 :C3_22_0 :C3_13_0 :C3_13_1 :C3_23_0 :C3_c0_0 :C3_c1_0 :C3_c2_0 :C3_c3_0" shape="150.60,235.90 169.40,235.90 169.57,235.07 169.78,234.78 170.07,234.57 170.44,234.44 170.90,234.40 170.90,215.60 170.07,215.43 169.78,215.22 169.57,214.93 169.44,214.56 169.40,214.10 150.60,214.10 150.43,214.93 150.22,215.22 149.93,215.43 149.56,215.56 149.10,215.60 149.10,234.40 149.93,234.57 150.22,234.78 150.43,235.07 150.56,235.44">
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
    <junction id="C4" type="traffic_light" x="160.00" y="300.00" incLanes="D4C4_0 D4C4_1 C3C4_0 C3C4_1 C3C4_2 B4C4_0 B4C4_1 :C4_w1_0 :C4_w2_0 :C4_w0_0" intLanes=":C4_0_0 :C4_6_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_5_0 :C4_c0_0 :C4_c1_0 :C4_c2_0" shape="170.90,306.20 170.90,293.80 170.07,293.63 169.78,293.43 169.57,293.13 169.44,292.76 169.40,292.30 150.60,292.30 150.43,293.13 150.22,293.43 149.93,293.63 149.56,293.76 149.10,293.80 149.10,306.20">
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
    <junction id="D0" type="traffic_light" x="240.00" y="0.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 C0D0_0 C0D0_1 :D0_w1_0 :D0_w2_0 :D0_w0_0" intLanes=":D0_6_0 :D0_7_0 :D0_8_0 :D0_3_0 :D0_4_0 :D0_9_0 :D0_c0_0 :D0_c1_0 :D0_c2_0" shape="233.80,7.70 246.20,7.70 246.37,6.87 246.57,6.57 246.87,6.37 247.24,6.24 247.70,6.20 247.70,-6.20 232.30,-6.20 232.30,6.20 233.13,6.37 233.43,6.58 233.63,6.87 233.76,7.24">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="240.00" y="75.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 E1D1_2 D0D1_0 D0D1_1 C1D1_0 C1D1_1 C1D1_2 :D1_w1_0 :D1_w2_0 :D1_w3_0 :D1_w0_0" intLanes=":D1_14_0 :D1_1_0 :D1_15_0 :D1_16_0 :D1_4_0 :D1_4_1 :D1_17_0 :D1_18_0 :D1_8_0 :D1_19_0 :D1_20_0 :D1_11_0 :D1_11_1 :D1_21_0 :D1_c0_0 :D1_c1_0 :D1_c2_0 :D1_c3_0" shape="233.80,85.90 246.20,85.90 246.37,85.07 246.57,84.78 246.87,84.57 247.24,84.44 247.70,84.40 247.70,65.60 246.87,65.43 246.57,65.22 246.37,64.93 246.24,64.56 246.20,64.10 233.80,64.10 233.63,64.93 233.43,65.22 233.13,65.43 232.76,65.56 232.30,65.60 232.30,84.40 233.13,84.57 233.43,84.78 233.63,85.07 233.76,85.44">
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
    <junction id="D2" type="traffic_light" x="240.00" y="150.00" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 E2D2_2 E2D2_3 D1D2_0 D1D2_1 C2D2_0 C2D2_1 C2D2_2 C2D2_3 :D2_w1_0 :D2_w2_0 :D2_w3_0 :D2_w0_0" intLanes=":D2_16_0 :D2_1_0 :D2_17_0 :D2_18_0 :D2_4_0 :D2_4_1 :D2_4_2 :D2_19_0 :D2_20_0 :D2_9_0 :D2_21_0 :D2_22_0 :D2_12_0 :D2_12_1 :D2_12_2 :D2_23_0 :D2_c0_0 :D2_c1_0 :D2_c2_0 :D2_c3_0" shape="233.80,164.60 246.20,164.60 246.37,163.77 246.57,163.48 246.87,163.27 247.24,163.14 247.70,163.10 247.70,136.90 246.87,136.73 246.57,136.53 246.37,136.23 246.24,135.86 246.20,135.40 233.80,135.40 233.63,136.23 233.43,136.52 233.13,136.73 232.76,136.86 232.30,136.90 232.30,163.10 233.13,163.27 233.43,163.47 233.63,163.77 233.76,164.14">
        <request index="0"  response="10010000000001110000" foes="10010000000001110000" cont="1"/>
        <request index="1"  response="01011111100011110000" foes="01011111110011110000" cont="0"/>
        <request index="2"  response="00111111001011110000" foes="00111111001011110000" cont="1"/>
        <request index="3"  response="00110000000000000000" foes="00111000001000000000" cont="1"/>
        <request index="4"  response="10100000000000000101" foes="10101000011000000111" cont="0"/>
        <request index="5"  response="10100000000000000100" foes="10101000011000000111" cont="0"/>
        <request index="6"  response="10100000010000000100" foes="10101000011000000111" cont="0"/>
        <request index="7"  response="01100111110000000100" foes="01100111111000000110" cont="1"/>
        <request index="8"  response="01100111000000000000" foes="01100111000000000000" cont="1"/>
        <request index="9"  response="01011111000011111000" foes="01011111000011111100" cont="0"/>
        <request index="10" response="11001111000011110010" foes="11001111000011110010" cont="1"/>
        <request index="11" response="11000000000000000000" foes="11000000000010000010" cont="1"/>
        <request index="12" response="10100000010100000000" foes="10100000011110000110" cont="0"/>
        <request index="13" response="10100000010000000000" foes="10100000011110000110" cont="0"/>
        <request index="14" response="10100000010000000100" foes="10100000011110000110" cont="0"/>
        <request index="15" response="10010000010001111100" foes="10010000011001111110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000001000001111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000111000111111100" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000000111110000010" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111110001110001" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="240.00" y="225.00" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 E3D3_2 D2D3_0 D2D3_1 C3D3_0 C3D3_1 C3D3_2 :D3_w1_0 :D3_w2_0 :D3_w3_0 :D3_w0_0" intLanes=":D3_14_0 :D3_1_0 :D3_15_0 :D3_16_0 :D3_4_0 :D3_4_1 :D3_17_0 :D3_18_0 :D3_8_0 :D3_19_0 :D3_20_0 :D3_11_0 :D3_11_1 :D3_21_0 :D3_c0_0 :D3_c1_0 :D3_c2_0 :D3_c3_0" shape="233.80,235.90 246.20,235.90 246.37,235.07 246.57,234.78 246.87,234.57 247.24,234.44 247.70,234.40 247.70,215.60 246.87,215.43 246.57,215.22 246.37,214.93 246.24,214.56 246.20,214.10 233.80,214.10 233.63,214.93 233.43,215.22 233.13,215.43 232.76,215.56 232.30,215.60 232.30,234.40 233.13,234.57 233.43,234.78 233.63,235.07 233.76,235.44">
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
    <junction id="D4" type="traffic_light" x="240.00" y="300.00" incLanes="E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1 :D4_w1_0 :D4_w2_0 :D4_w0_0" intLanes=":D4_0_0 :D4_6_0 :D4_7_0 :D4_8_0 :D4_9_0 :D4_5_0 :D4_c0_0 :D4_c1_0 :D4_c2_0" shape="247.70,306.20 247.70,293.80 246.87,293.63 246.57,293.43 246.37,293.13 246.24,292.76 246.20,292.30 233.80,292.30 233.63,293.13 233.43,293.43 233.13,293.63 232.76,293.76 232.30,293.80 232.30,306.20">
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
    <junction id="E0" type="traffic_light" x="320.00" y="0.00" incLanes="E1E0_0 E1E0_1 F0E0_0 F0E0_1 D0E0_0 D0E0_1 :E0_w1_0 :E0_w2_0 :E0_w0_0" intLanes=":E0_6_0 :E0_7_0 :E0_8_0 :E0_3_0 :E0_4_0 :E0_9_0 :E0_c0_0 :E0_c1_0 :E0_c2_0" shape="313.80,7.70 326.20,7.70 326.37,6.87 326.57,6.57 326.87,6.37 327.24,6.24 327.70,6.20 327.70,-6.20 312.30,-6.20 312.30,6.20 313.13,6.37 313.43,6.58 313.63,6.87 313.76,7.24">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="320.00" y="75.00" incLanes="E2E1_0 E2E1_1 F1E1_0 F1E1_1 F1E1_2 E0E1_0 E0E1_1 D1E1_0 D1E1_1 D1E1_2 :E1_w1_0 :E1_w2_0 :E1_w3_0 :E1_w0_0" intLanes=":E1_14_0 :E1_1_0 :E1_15_0 :E1_16_0 :E1_4_0 :E1_4_1 :E1_17_0 :E1_18_0 :E1_8_0 :E1_19_0 :E1_20_0 :E1_11_0 :E1_11_1 :E1_21_0 :E1_c0_0 :E1_c1_0 :E1_c2_0 :E1_c3_0" shape="313.80,85.90 326.20,85.90 326.37,85.07 326.57,84.78 326.87,84.57 327.24,84.44 327.70,84.40 327.70,65.60 326.87,65.43 326.57,65.22 326.37,64.93 326.24,64.56 326.20,64.10 313.80,64.10 313.63,64.93 313.43,65.22 313.13,65.43 312.76,65.56 312.30,65.60 312.30,84.40 313.13,84.57 313.43,84.78 313.63,85.07 313.76,85.44">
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
    <junction id="E2" type="traffic_light" x="320.00" y="150.00" incLanes="E3E2_0 E3E2_1 F2E2_0 F2E2_1 F2E2_2 F2E2_3 E1E2_0 E1E2_1 D2E2_0 D2E2_1 D2E2_2 D2E2_3 :E2_w1_0 :E2_w2_0 :E2_w3_0 :E2_w0_0" intLanes=":E2_16_0 :E2_1_0 :E2_17_0 :E2_18_0 :E2_4_0 :E2_4_1 :E2_4_2 :E2_19_0 :E2_20_0 :E2_9_0 :E2_21_0 :E2_22_0 :E2_12_0 :E2_12_1 :E2_12_2 :E2_23_0 :E2_c0_0 :E2_c1_0 :E2_c2_0 :E2_c3_0" shape="313.80,164.60 326.20,164.60 326.37,163.77 326.57,163.48 326.87,163.27 327.24,163.14 327.70,163.10 327.70,136.90 326.87,136.73 326.57,136.53 326.37,136.23 326.24,135.86 326.20,135.40 313.80,135.40 313.63,136.23 313.43,136.52 313.13,136.73 312.76,136.86 312.30,136.90 312.30,163.10 313.13,163.27 313.43,163.47 313.63,163.77 313.76,164.14">
        <request index="0"  response="10010000000001110000" foes="10010000000001110000" cont="1"/>
        <request index="1"  response="01011111100011110000" foes="01011111110011110000" cont="0"/>
        <request index="2"  response="00111111001011110000" foes="00111111001011110000" cont="1"/>
        <request index="3"  response="00110000000000000000" foes="00111000001000000000" cont="1"/>
        <request index="4"  response="10100000000000000101" foes="10101000011000000111" cont="0"/>
        <request index="5"  response="10100000000000000100" foes="10101000011000000111" cont="0"/>
        <request index="6"  response="10100000010000000100" foes="10101000011000000111" cont="0"/>
        <request index="7"  response="01100111110000000100" foes="01100111111000000110" cont="1"/>
        <request index="8"  response="01100111000000000000" foes="01100111000000000000" cont="1"/>
        <request index="9"  response="01011111000011111000" foes="01011111000011111100" cont="0"/>
        <request index="10" response="11001111000011110010" foes="11001111000011110010" cont="1"/>
        <request index="11" response="11000000000000000000" foes="11000000000010000010" cont="1"/>
        <request index="12" response="10100000010100000000" foes="10100000011110000110" cont="0"/>
        <request index="13" response="10100000010000000000" foes="10100000011110000110" cont="0"/>
        <request index="14" response="10100000010000000100" foes="10100000011110000110" cont="0"/>
        <request index="15" response="10010000010001111100" foes="10010000011001111110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000001000001111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000111000111111100" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000000111110000010" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111110001110001" cont="0"/>
    </junction>
    <junction id="E3" type="traffic_light" x="320.00" y="225.00" incLanes="E4E3_0 E4E3_1 F3E3_0 F3E3_1 F3E3_2 E2E3_0 E2E3_1 D3E3_0 D3E3_1 D3E3_2 :E3_w1_0 :E3_w2_0 :E3_w3_0 :E3_w0_0" intLanes=":E3_14_0 :E3_1_0 :E3_15_0 :E3_16_0 :E3_4_0 :E3_4_1 :E3_17_0 :E3_18_0 :E3_8_0 :E3_19_0 :E3_20_0 :E3_11_0 :E3_11_1 :E3_21_0 :E3_c0_0 :E3_c1_0 :E3_c2_0 :E3_c3_0" shape="313.80,235.90 326.20,235.90 326.37,235.07 326.57,234.78 326.87,234.57 327.24,234.44 327.70,234.40 327.70,215.60 326.87,215.43 326.57,215.22 326.37,214.93 326.24,214.56 326.20,214.10 313.80,214.10 313.63,214.93 313.43,215.22 313.13,215.43 312.76,215.56 312.30,215.60 312.30,234.40 313.13,234.57 313.43,234.78 313.63,235.07 313.76,235.44">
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
    <junction id="E4" type="traffic_light" x="320.00" y="300.00" incLanes="F4E4_0 F4E4_1 E3E4_0 E3E4_1 D4E4_0 D4E4_1 :E4_w1_0 :E4_w2_0 :E4_w0_0" intLanes=":E4_0_0 :E4_6_0 :E4_7_0 :E4_8_0 :E4_9_0 :E4_5_0 :E4_c0_0 :E4_c1_0 :E4_c2_0" shape="327.70,306.20 327.70,293.80 326.87,293.63 326.57,293.43 326.37,293.13 326.24,292.76 326.20,292.30 313.80,292.30 313.63,293.13 313.43,293.43 313.13,293.63 312.76,293.76 312.30,293.80 312.30,306.20">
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
    <junction id="F0" type="priority" x="400.00" y="0.00" incLanes="F1F0_0 F1F0_1 E0F0_0 E0F0_1 :F0_w1_0" intLanes=":F0_0_0 :F0_1_0 :F0_c0_0" shape="393.80,6.20 406.20,6.20 405.86,2.41 404.82,-0.69 403.10,-3.10 400.69,-4.82 397.59,-5.86 393.80,-6.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="F1" type="traffic_light" x="400.00" y="75.00" incLanes="F2F1_0 F2F1_1 F0F1_0 F0F1_1 E1F1_0 E1F1_1 E1F1_2 :F1_w1_0 :F1_w2_0 :F1_w0_0" intLanes=":F1_6_0 :F1_1_0 :F1_2_0 :F1_7_0 :F1_8_0 :F1_9_0 :F1_c0_0 :F1_c1_0 :F1_c2_0" shape="393.80,85.90 406.20,85.90 406.20,64.10 393.80,64.10 393.63,64.93 393.43,65.22 393.13,65.43 392.76,65.56 392.30,65.60 392.30,84.40 393.13,84.57 393.43,84.78 393.63,85.07 393.76,85.44">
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
    <junction id="F2" type="traffic_light" x="400.00" y="150.00" incLanes="F3F2_0 F3F2_1 F1F2_0 F1F2_1 E2F2_0 E2F2_1 E2F2_2 E2F2_3 :F2_w1_0 :F2_w2_0 :F2_w0_0" intLanes=":F2_7_0 :F2_1_0 :F2_2_0 :F2_8_0 :F2_8_1 :F2_9_0 :F2_10_0 :F2_c0_0 :F2_c1_0 :F2_c2_0" shape="393.80,164.60 406.20,164.60 406.20,135.40 393.80,135.40 393.63,136.23 393.43,136.52 393.13,136.73 392.76,136.86 392.30,136.90 392.30,163.10 393.13,163.27 393.43,163.47 393.63,163.77 393.76,164.14">
        <request index="0" response="1010000000" foes="1010000000" cont="1"/>
        <request index="1" response="0111100000" foes="0111111000" cont="0"/>
        <request index="2" response="0111000000" foes="0111000000" cont="0"/>
        <request index="3" response="1101000010" foes="1101000010" cont="1"/>
        <request index="4" response="1101000010" foes="1101000010" cont="1"/>
        <request index="5" response="1100000010" foes="1100000010" cont="1"/>
        <request index="6" response="1010011110" foes="1010011110" cont="1"/>
        <request index="7" response="0000000000" foes="0001000111" cont="0"/>
        <request index="8" response="0000000000" foes="0000111110" cont="0"/>
        <request index="9" response="0000000000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="F3" type="traffic_light" x="400.00" y="225.00" incLanes="F4F3_0 F4F3_1 F2F3_0 F2F3_1 E3F3_0 E3F3_1 E3F3_2 :F3_w1_0 :F3_w2_0 :F3_w0_0" intLanes=":F3_6_0 :F3_1_0 :F3_2_0 :F3_7_0 :F3_8_0 :F3_9_0 :F3_c0_0 :F3_c1_0 :F3_c2_0" shape="393.80,235.90 406.20,235.90 406.20,214.10 393.80,214.10 393.63,214.93 393.43,215.22 393.13,215.43 392.76,215.56 392.30,215.60 392.30,234.40 393.13,234.57 393.43,234.78 393.63,235.07 393.76,235.44">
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
    <junction id="F4" type="priority" x="400.00" y="300.00" incLanes="F3F4_0 F3F4_1 E4F4_0 E4F4_1 :F4_w1_0" intLanes=":F4_0_0 :F4_2_0 :F4_c0_0" shape="406.20,293.80 393.80,293.80 393.80,306.20 397.59,305.86 400.69,304.82 403.10,303.10 404.82,300.69 405.86,297.59">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":A0_2_0" type="internal" x="3.67" y="2.20" incLanes=":A0_1_0" intLanes=":A0_c0_0"/>
    <junction id=":A1_6_0" type="internal" x="-0.94" y="80.25" incLanes=":A1_1_0 A0A1_1" intLanes=":A1_3_0 :A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_7_0" type="internal" x="2.78" y="81.90" incLanes=":A1_2_0" intLanes=":A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_8_0" type="internal" x="-1.17" y="68.10" incLanes=":A1_3_0" intLanes=":A1_0_0 :A1_1_0 :A1_5_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_9_0" type="internal" x="3.70" y="69.02" incLanes=":A1_4_0" intLanes=":A1_c1_0 :A1_c2_0"/>
    <junction id=":A2_7_0" type="internal" x="-0.92" y="155.76" incLanes=":A2_1_0 A1A2_1" intLanes=":A2_4_0 :A2_6_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_7_1" type="internal" x="-0.92" y="157.24" incLanes=":A2_1_1 A1A2_1" intLanes=":A2_4_0 :A2_6_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_8_0" type="internal" x="2.60" y="160.60" incLanes=":A2_3_0" intLanes=":A2_6_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_9_0" type="internal" x="-1.27" y="139.40" incLanes=":A2_4_0" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_6_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_10_0" type="internal" x="3.70" y="140.72" incLanes=":A2_5_0" intLanes=":A2_c1_0 :A2_c2_0"/>
    <junction id=":A3_6_0" type="internal" x="-0.94" y="230.25" incLanes=":A3_1_0 A2A3_1" intLanes=":A3_3_0 :A3_5_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_7_0" type="internal" x="2.78" y="231.90" incLanes=":A3_2_0" intLanes=":A3_5_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_8_0" type="internal" x="-1.17" y="218.10" incLanes=":A3_3_0" intLanes=":A3_0_0 :A3_1_0 :A3_5_0 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_9_0" type="internal" x="3.70" y="219.02" incLanes=":A3_4_0" intLanes=":A3_c1_0 :A3_c2_0"/>
    <junction id=":A4_2_0" type="internal" x="2.20" y="296.33" incLanes=":A4_1_0" intLanes=":A4_c0_0"/>
    <junction id=":B0_6_0" type="internal" x="76.30" y="2.78" incLanes=":B0_0_0" intLanes=":B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B0_7_0" type="internal" x="83.63" y="-1.02" incLanes=":B0_1_0" intLanes=":B0_3_0 :B0_4_0 :B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_8_0" type="internal" x="82.78" y="3.70" incLanes=":B0_2_0" intLanes=":B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_9_0" type="internal" x="76.47" y="-0.96" incLanes=":B0_5_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_14_0" type="internal" x="76.30" y="80.98" incLanes=":B1_0_0" intLanes=":B1_4_0 :B1_4_1 :B1_9_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_15_0" type="internal" x="79.06" y="80.25" incLanes=":B1_2_0 B0B1_1" intLanes=":B1_4_0 :B1_4_1 :B1_6_0 :B1_7_0 :B1_8_0 :B1_11_0 :B1_11_1 :B1_13_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_16_0" type="internal" x="82.78" y="81.90" incLanes=":B1_3_0" intLanes=":B1_8_0 :B1_13_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_17_0" type="internal" x="83.97" y="75.88" incLanes=":B1_6_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_2_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_18_0" type="internal" x="83.70" y="69.02" incLanes=":B1_7_0" intLanes=":B1_2_0 :B1_11_0 :B1_11_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_19_0" type="internal" x="80.94" y="69.75" incLanes=":B1_9_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_4_1 :B1_6_0 :B1_11_0 :B1_11_1 :B1_13_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_20_0" type="internal" x="77.22" y="68.10" incLanes=":B1_10_0" intLanes=":B1_1_0 :B1_6_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_21_0" type="internal" x="76.03" y="74.12" incLanes=":B1_13_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_4_1 :B1_8_0 :B1_9_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_16_0" type="internal" x="76.30" y="159.28" incLanes=":B2_0_0" intLanes=":B2_4_0 :B2_4_1 :B2_4_2 :B2_10_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_17_0" type="internal" x="79.08" y="157.24" incLanes=":B2_2_0 B1B2_1" intLanes=":B2_4_0 :B2_4_1 :B2_4_2 :B2_7_0 :B2_8_0 :B2_9_0 :B2_12_0 :B2_12_1 :B2_12_2 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_18_0" type="internal" x="82.60" y="160.60" incLanes=":B2_3_0" intLanes=":B2_9_0 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_19_0" type="internal" x="84.78" y="150.87" incLanes=":B2_7_0 A2B2_1 A2B2_2 A2B2_3" intLanes=":B2_1_0 :B2_2_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_12_0 :B2_12_1 :B2_12_2 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_20_0" type="internal" x="83.70" y="140.72" incLanes=":B2_8_0" intLanes=":B2_2_0 :B2_12_0 :B2_12_1 :B2_12_2 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_21_0" type="internal" x="80.92" y="142.76" incLanes=":B2_10_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_4_1 :B2_4_2 :B2_7_0 :B2_12_0 :B2_12_1 :B2_12_2 :B2_15_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_22_0" type="internal" x="77.40" y="139.40" incLanes=":B2_11_0" intLanes=":B2_1_0 :B2_7_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_23_0" type="internal" x="75.22" y="149.13" incLanes=":B2_15_0 C2B2_1 C2B2_2 C2B2_3" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_4_1 :B2_4_2 :B2_9_0 :B2_10_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B3_14_0" type="internal" x="76.30" y="230.98" incLanes=":B3_0_0" intLanes=":B3_4_0 :B3_4_1 :B3_9_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B3_15_0" type="internal" x="79.06" y="230.25" incLanes=":B3_2_0 B2B3_1" intLanes=":B3_4_0 :B3_4_1 :B3_6_0 :B3_7_0 :B3_8_0 :B3_11_0 :B3_11_1 :B3_13_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_16_0" type="internal" x="82.78" y="231.90" incLanes=":B3_3_0" intLanes=":B3_8_0 :B3_13_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_17_0" type="internal" x="83.97" y="225.88" incLanes=":B3_6_0 A3B3_1 A3B3_2" intLanes=":B3_1_0 :B3_2_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_11_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_18_0" type="internal" x="83.70" y="219.02" incLanes=":B3_7_0" intLanes=":B3_2_0 :B3_11_0 :B3_11_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_19_0" type="internal" x="80.94" y="219.75" incLanes=":B3_9_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_4_1 :B3_6_0 :B3_11_0 :B3_11_1 :B3_13_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_20_0" type="internal" x="77.22" y="218.10" incLanes=":B3_10_0" intLanes=":B3_1_0 :B3_6_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_21_0" type="internal" x="76.03" y="224.12" incLanes=":B3_13_0 C3B3_1 C3B3_2" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_4_1 :B3_8_0 :B3_9_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B4_6_0" type="internal" x="83.53" y="300.96" incLanes=":B4_1_0 A4B4_1" intLanes=":B4_3_0 :B4_4_0 :B4_5_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_7_0" type="internal" x="83.70" y="297.22" incLanes=":B4_2_0" intLanes=":B4_5_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_8_0" type="internal" x="76.37" y="301.02" incLanes=":B4_3_0" intLanes=":B4_0_0 :B4_1_0 :B4_5_0 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_9_0" type="internal" x="77.22" y="296.30" incLanes=":B4_4_0" intLanes=":B4_1_0 :B4_c1_0 :B4_c2_0"/>
    <junction id=":C0_6_0" type="internal" x="153.10" y="2.78" incLanes=":C0_0_0" intLanes=":C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C0_7_0" type="internal" x="166.90" y="-1.17" incLanes=":C0_1_0" intLanes=":C0_3_0 :C0_4_0 :C0_5_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_8_0" type="internal" x="165.98" y="3.70" incLanes=":C0_2_0" intLanes=":C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_9_0" type="internal" x="154.75" y="-0.94" incLanes=":C0_5_0 D0C0_1" intLanes=":C0_1_0 :C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C1_16_0" type="internal" x="153.10" y="80.98" incLanes=":C1_0_0" intLanes=":C1_5_0 :C1_5_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_17_0" type="internal" x="159.11" y="80.94" incLanes=":C1_3_0 C0C1_1 C0C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_18_0" type="internal" x="165.98" y="81.90" incLanes=":C1_4_0" intLanes=":C1_9_0 :C1_9_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_19_0" type="internal" x="165.94" y="75.89" incLanes=":C1_7_0 B1C1_1 B1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_20_0" type="internal" x="166.90" y="69.02" incLanes=":C1_8_0" intLanes=":C1_3_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_21_0" type="internal" x="160.89" y="69.06" incLanes=":C1_11_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_22_0" type="internal" x="154.02" y="68.10" incLanes=":C1_12_0" intLanes=":C1_1_0 :C1_1_1 :C1_7_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_23_0" type="internal" x="154.06" y="74.11" incLanes=":C1_15_0 D1C1_1 D1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_18_0" type="internal" x="153.10" y="159.28" incLanes=":C2_0_0" intLanes=":C2_5_0 :C2_5_1 :C2_5_2 :C2_12_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_19_0" type="internal" x="159.11" y="158.20" incLanes=":C2_3_0 C1C2_1 C1C2_2" intLanes=":C2_5_0 :C2_5_1 :C2_5_2 :C2_8_0 :C2_9_0 :C2_10_0 :C2_10_1 :C2_14_0 :C2_14_1 :C2_14_2 :C2_17_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_20_0" type="internal" x="165.80" y="160.60" incLanes=":C2_4_0" intLanes=":C2_10_0 :C2_10_1 :C2_17_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_21_0" type="internal" x="167.04" y="150.88" incLanes=":C2_8_0 B2C2_1 B2C2_2 B2C2_3" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_10_0 :C2_10_1 :C2_12_0 :C2_13_0 :C2_14_0 :C2_14_1 :C2_14_2 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_22_0" type="internal" x="166.90" y="140.72" incLanes=":C2_9_0" intLanes=":C2_3_0 :C2_14_0 :C2_14_1 :C2_14_2 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_23_0" type="internal" x="160.89" y="141.80" incLanes=":C2_12_0 C3C2_1 C3C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_5_2 :C2_8_0 :C2_14_0 :C2_14_1 :C2_14_2 :C2_17_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_24_0" type="internal" x="154.20" y="139.40" incLanes=":C2_13_0" intLanes=":C2_1_0 :C2_1_1 :C2_8_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_25_0" type="internal" x="152.96" y="149.12" incLanes=":C2_17_0 D2C2_1 D2C2_2 D2C2_3" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_5_2 :C2_10_0 :C2_10_1 :C2_12_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_16_0" type="internal" x="153.10" y="230.98" incLanes=":C3_0_0" intLanes=":C3_5_0 :C3_5_1 :C3_11_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C3_17_0" type="internal" x="159.11" y="230.94" incLanes=":C3_3_0 C2C3_1 C2C3_2" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_18_0" type="internal" x="165.98" y="231.90" incLanes=":C3_4_0" intLanes=":C3_9_0 :C3_9_1 :C3_15_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_19_0" type="internal" x="165.94" y="225.89" incLanes=":C3_7_0 B3C3_1 B3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_20_0" type="internal" x="166.90" y="219.02" incLanes=":C3_8_0" intLanes=":C3_3_0 :C3_13_0 :C3_13_1 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_21_0" type="internal" x="160.89" y="219.06" incLanes=":C3_11_0 C4C3_1 C4C3_2" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_22_0" type="internal" x="154.02" y="218.10" incLanes=":C3_12_0" intLanes=":C3_1_0 :C3_1_1 :C3_7_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_23_0" type="internal" x="154.06" y="224.11" incLanes=":C3_15_0 D3C3_1 D3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C4_6_0" type="internal" x="165.25" y="300.94" incLanes=":C4_1_0 B4C4_1" intLanes=":C4_3_0 :C4_5_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_7_0" type="internal" x="166.90" y="297.22" incLanes=":C4_2_0" intLanes=":C4_5_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_8_0" type="internal" x="153.10" y="301.17" incLanes=":C4_3_0" intLanes=":C4_0_0 :C4_1_0 :C4_5_0 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_9_0" type="internal" x="154.02" y="296.30" incLanes=":C4_4_0" intLanes=":C4_c1_0 :C4_c2_0"/>
    <junction id=":D0_6_0" type="internal" x="236.30" y="2.78" incLanes=":D0_0_0" intLanes=":D0_3_0 :D0_c0_0 :D0_c2_0"/>
    <junction id=":D0_7_0" type="internal" x="243.63" y="-1.02" incLanes=":D0_1_0" intLanes=":D0_3_0 :D0_4_0 :D0_5_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_8_0" type="internal" x="242.78" y="3.70" incLanes=":D0_2_0" intLanes=":D0_5_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_9_0" type="internal" x="236.47" y="-0.96" incLanes=":D0_5_0 E0D0_1" intLanes=":D0_1_0 :D0_2_0 :D0_3_0 :D0_c0_0 :D0_c2_0"/>
    <junction id=":D1_14_0" type="internal" x="236.30" y="80.98" incLanes=":D1_0_0" intLanes=":D1_4_0 :D1_4_1 :D1_9_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D1_15_0" type="internal" x="239.06" y="80.25" incLanes=":D1_2_0 D0D1_1" intLanes=":D1_4_0 :D1_4_1 :D1_6_0 :D1_7_0 :D1_8_0 :D1_11_0 :D1_11_1 :D1_13_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_16_0" type="internal" x="242.78" y="81.90" incLanes=":D1_3_0" intLanes=":D1_8_0 :D1_13_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_17_0" type="internal" x="243.97" y="75.88" incLanes=":D1_6_0 C1D1_1 C1D1_2" intLanes=":D1_1_0 :D1_2_0 :D1_8_0 :D1_9_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_18_0" type="internal" x="243.70" y="69.02" incLanes=":D1_7_0" intLanes=":D1_2_0 :D1_11_0 :D1_11_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_19_0" type="internal" x="240.94" y="69.75" incLanes=":D1_9_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_4_1 :D1_6_0 :D1_11_0 :D1_11_1 :D1_13_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_20_0" type="internal" x="237.22" y="68.10" incLanes=":D1_10_0" intLanes=":D1_1_0 :D1_6_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_21_0" type="internal" x="236.03" y="74.12" incLanes=":D1_13_0 E1D1_1 E1D1_2" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_4_1 :D1_8_0 :D1_9_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D2_16_0" type="internal" x="236.30" y="159.28" incLanes=":D2_0_0" intLanes=":D2_4_0 :D2_4_1 :D2_4_2 :D2_10_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D2_17_0" type="internal" x="239.08" y="157.24" incLanes=":D2_2_0 D1D2_1" intLanes=":D2_4_0 :D2_4_1 :D2_4_2 :D2_7_0 :D2_8_0 :D2_9_0 :D2_12_0 :D2_12_1 :D2_12_2 :D2_15_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_18_0" type="internal" x="242.60" y="160.60" incLanes=":D2_3_0" intLanes=":D2_9_0 :D2_15_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_19_0" type="internal" x="244.78" y="150.87" incLanes=":D2_7_0 C2D2_1 C2D2_2 C2D2_3" intLanes=":D2_1_0 :D2_2_0 :D2_9_0 :D2_10_0 :D2_11_0 :D2_12_0 :D2_12_1 :D2_12_2 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_20_0" type="internal" x="243.70" y="140.72" incLanes=":D2_8_0" intLanes=":D2_2_0 :D2_12_0 :D2_12_1 :D2_12_2 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_21_0" type="internal" x="240.92" y="142.76" incLanes=":D2_10_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_4_1 :D2_4_2 :D2_7_0 :D2_12_0 :D2_12_1 :D2_12_2 :D2_15_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_22_0" type="internal" x="237.40" y="139.40" incLanes=":D2_11_0" intLanes=":D2_1_0 :D2_7_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_23_0" type="internal" x="235.22" y="149.13" incLanes=":D2_15_0 E2D2_1 E2D2_2 E2D2_3" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_4_1 :D2_4_2 :D2_9_0 :D2_10_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D3_14_0" type="internal" x="236.30" y="230.98" incLanes=":D3_0_0" intLanes=":D3_4_0 :D3_4_1 :D3_9_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D3_15_0" type="internal" x="239.06" y="230.25" incLanes=":D3_2_0 D2D3_1" intLanes=":D3_4_0 :D3_4_1 :D3_6_0 :D3_7_0 :D3_8_0 :D3_11_0 :D3_11_1 :D3_13_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_16_0" type="internal" x="242.78" y="231.90" incLanes=":D3_3_0" intLanes=":D3_8_0 :D3_13_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_17_0" type="internal" x="243.97" y="225.88" incLanes=":D3_6_0 C3D3_1 C3D3_2" intLanes=":D3_1_0 :D3_2_0 :D3_8_0 :D3_9_0 :D3_10_0 :D3_11_0 :D3_11_1 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_18_0" type="internal" x="243.70" y="219.02" incLanes=":D3_7_0" intLanes=":D3_2_0 :D3_11_0 :D3_11_1 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_19_0" type="internal" x="240.94" y="219.75" incLanes=":D3_9_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_4_1 :D3_6_0 :D3_11_0 :D3_11_1 :D3_13_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_20_0" type="internal" x="237.22" y="218.10" incLanes=":D3_10_0" intLanes=":D3_1_0 :D3_6_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_21_0" type="internal" x="236.03" y="224.12" incLanes=":D3_13_0 E3D3_1 E3D3_2" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_4_1 :D3_8_0 :D3_9_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D4_6_0" type="internal" x="243.53" y="300.96" incLanes=":D4_1_0 C4D4_1" intLanes=":D4_3_0 :D4_4_0 :D4_5_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_7_0" type="internal" x="243.70" y="297.22" incLanes=":D4_2_0" intLanes=":D4_5_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_8_0" type="internal" x="236.37" y="301.02" incLanes=":D4_3_0" intLanes=":D4_0_0 :D4_1_0 :D4_5_0 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_9_0" type="internal" x="237.22" y="296.30" incLanes=":D4_4_0" intLanes=":D4_1_0 :D4_c1_0 :D4_c2_0"/>
    <junction id=":E0_6_0" type="internal" x="316.30" y="2.78" incLanes=":E0_0_0" intLanes=":E0_3_0 :E0_c0_0 :E0_c2_0"/>
    <junction id=":E0_7_0" type="internal" x="323.63" y="-1.02" incLanes=":E0_1_0" intLanes=":E0_3_0 :E0_4_0 :E0_5_0 :E0_c0_0 :E0_c1_0"/>
    <junction id=":E0_8_0" type="internal" x="322.78" y="3.70" incLanes=":E0_2_0" intLanes=":E0_5_0 :E0_c0_0 :E0_c1_0"/>
    <junction id=":E0_9_0" type="internal" x="316.47" y="-0.96" incLanes=":E0_5_0 F0E0_1" intLanes=":E0_1_0 :E0_2_0 :E0_3_0 :E0_c0_0 :E0_c2_0"/>
    <junction id=":E1_14_0" type="internal" x="316.30" y="80.98" incLanes=":E1_0_0" intLanes=":E1_4_0 :E1_4_1 :E1_9_0 :E1_c0_0 :E1_c3_0"/>
    <junction id=":E1_15_0" type="internal" x="319.06" y="80.25" incLanes=":E1_2_0 E0E1_1" intLanes=":E1_4_0 :E1_4_1 :E1_6_0 :E1_7_0 :E1_8_0 :E1_11_0 :E1_11_1 :E1_13_0 :E1_c0_0 :E1_c1_0"/>
    <junction id=":E1_16_0" type="internal" x="322.78" y="81.90" incLanes=":E1_3_0" intLanes=":E1_8_0 :E1_13_0 :E1_c0_0 :E1_c1_0"/>
    <junction id=":E1_17_0" type="internal" x="323.97" y="75.88" incLanes=":E1_6_0 D1E1_1 D1E1_2" intLanes=":E1_1_0 :E1_2_0 :E1_8_0 :E1_9_0 :E1_10_0 :E1_11_0 :E1_11_1 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_18_0" type="internal" x="323.70" y="69.02" incLanes=":E1_7_0" intLanes=":E1_2_0 :E1_11_0 :E1_11_1 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_19_0" type="internal" x="320.94" y="69.75" incLanes=":E1_9_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_4_0 :E1_4_1 :E1_6_0 :E1_11_0 :E1_11_1 :E1_13_0 :E1_c2_0 :E1_c3_0"/>
    <junction id=":E1_20_0" type="internal" x="317.22" y="68.10" incLanes=":E1_10_0" intLanes=":E1_1_0 :E1_6_0 :E1_c2_0 :E1_c3_0"/>
    <junction id=":E1_21_0" type="internal" x="316.03" y="74.12" incLanes=":E1_13_0 F1E1_1 F1E1_2" intLanes=":E1_1_0 :E1_2_0 :E1_3_0 :E1_4_0 :E1_4_1 :E1_8_0 :E1_9_0 :E1_c0_0 :E1_c3_0"/>
    <junction id=":E2_16_0" type="internal" x="316.30" y="159.28" incLanes=":E2_0_0" intLanes=":E2_4_0 :E2_4_1 :E2_4_2 :E2_10_0 :E2_c0_0 :E2_c3_0"/>
    <junction id=":E2_17_0" type="internal" x="319.08" y="157.24" incLanes=":E2_2_0 E1E2_1" intLanes=":E2_4_0 :E2_4_1 :E2_4_2 :E2_7_0 :E2_8_0 :E2_9_0 :E2_12_0 :E2_12_1 :E2_12_2 :E2_15_0 :E2_c0_0 :E2_c1_0"/>
    <junction id=":E2_18_0" type="internal" x="322.60" y="160.60" incLanes=":E2_3_0" intLanes=":E2_9_0 :E2_15_0 :E2_c0_0 :E2_c1_0"/>
    <junction id=":E2_19_0" type="internal" x="324.78" y="150.87" incLanes=":E2_7_0 D2E2_1 D2E2_2 D2E2_3" intLanes=":E2_1_0 :E2_2_0 :E2_9_0 :E2_10_0 :E2_11_0 :E2_12_0 :E2_12_1 :E2_12_2 :E2_c1_0 :E2_c2_0"/>
    <junction id=":E2_20_0" type="internal" x="323.70" y="140.72" incLanes=":E2_8_0" intLanes=":E2_2_0 :E2_12_0 :E2_12_1 :E2_12_2 :E2_c1_0 :E2_c2_0"/>
    <junction id=":E2_21_0" type="internal" x="320.92" y="142.76" incLanes=":E2_10_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_4_0 :E2_4_1 :E2_4_2 :E2_7_0 :E2_12_0 :E2_12_1 :E2_12_2 :E2_15_0 :E2_c2_0 :E2_c3_0"/>
    <junction id=":E2_22_0" type="internal" x="317.40" y="139.40" incLanes=":E2_11_0" intLanes=":E2_1_0 :E2_7_0 :E2_c2_0 :E2_c3_0"/>
    <junction id=":E2_23_0" type="internal" x="315.22" y="149.13" incLanes=":E2_15_0 F2E2_1 F2E2_2 F2E2_3" intLanes=":E2_1_0 :E2_2_0 :E2_3_0 :E2_4_0 :E2_4_1 :E2_4_2 :E2_9_0 :E2_10_0 :E2_c0_0 :E2_c3_0"/>
    <junction id=":E3_14_0" type="internal" x="316.30" y="230.98" incLanes=":E3_0_0" intLanes=":E3_4_0 :E3_4_1 :E3_9_0 :E3_c0_0 :E3_c3_0"/>
    <junction id=":E3_15_0" type="internal" x="319.06" y="230.25" incLanes=":E3_2_0 E2E3_1" intLanes=":E3_4_0 :E3_4_1 :E3_6_0 :E3_7_0 :E3_8_0 :E3_11_0 :E3_11_1 :E3_13_0 :E3_c0_0 :E3_c1_0"/>
    <junction id=":E3_16_0" type="internal" x="322.78" y="231.90" incLanes=":E3_3_0" intLanes=":E3_8_0 :E3_13_0 :E3_c0_0 :E3_c1_0"/>
    <junction id=":E3_17_0" type="internal" x="323.97" y="225.88" incLanes=":E3_6_0 D3E3_1 D3E3_2" intLanes=":E3_1_0 :E3_2_0 :E3_8_0 :E3_9_0 :E3_10_0 :E3_11_0 :E3_11_1 :E3_c1_0 :E3_c2_0"/>
    <junction id=":E3_18_0" type="internal" x="323.70" y="219.02" incLanes=":E3_7_0" intLanes=":E3_2_0 :E3_11_0 :E3_11_1 :E3_c1_0 :E3_c2_0"/>
    <junction id=":E3_19_0" type="internal" x="320.94" y="219.75" incLanes=":E3_9_0 E4E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_4_0 :E3_4_1 :E3_6_0 :E3_11_0 :E3_11_1 :E3_13_0 :E3_c2_0 :E3_c3_0"/>
    <junction id=":E3_20_0" type="internal" x="317.22" y="218.10" incLanes=":E3_10_0" intLanes=":E3_1_0 :E3_6_0 :E3_c2_0 :E3_c3_0"/>
    <junction id=":E3_21_0" type="internal" x="316.03" y="224.12" incLanes=":E3_13_0 F3E3_1 F3E3_2" intLanes=":E3_1_0 :E3_2_0 :E3_3_0 :E3_4_0 :E3_4_1 :E3_8_0 :E3_9_0 :E3_c0_0 :E3_c3_0"/>
    <junction id=":E4_6_0" type="internal" x="323.53" y="300.96" incLanes=":E4_1_0 D4E4_1" intLanes=":E4_3_0 :E4_4_0 :E4_5_0 :E4_c0_0 :E4_c1_0"/>
    <junction id=":E4_7_0" type="internal" x="323.70" y="297.22" incLanes=":E4_2_0" intLanes=":E4_5_0 :E4_c0_0 :E4_c1_0"/>
    <junction id=":E4_8_0" type="internal" x="316.37" y="301.02" incLanes=":E4_3_0" intLanes=":E4_0_0 :E4_1_0 :E4_5_0 :E4_c1_0 :E4_c2_0"/>
    <junction id=":E4_9_0" type="internal" x="317.22" y="296.30" incLanes=":E4_4_0" intLanes=":E4_1_0 :E4_c1_0 :E4_c2_0"/>
    <junction id=":F1_6_0" type="internal" x="396.30" y="80.98" incLanes=":F1_0_0" intLanes=":F1_c0_0 :F1_c2_0"/>
    <junction id=":F1_7_0" type="internal" x="400.94" y="69.75" incLanes=":F1_3_0 F2F1_1" intLanes=":F1_1_0 :F1_5_0 :F1_c1_0 :F1_c2_0"/>
    <junction id=":F1_8_0" type="internal" x="397.22" y="68.10" incLanes=":F1_4_0" intLanes=":F1_1_0 :F1_c1_0 :F1_c2_0"/>
    <junction id=":F1_9_0" type="internal" x="401.17" y="81.90" incLanes=":F1_5_0" intLanes=":F1_1_0 :F1_2_0 :F1_3_0 :F1_c0_0 :F1_c2_0"/>
    <junction id=":F2_7_0" type="internal" x="396.30" y="159.28" incLanes=":F2_0_0" intLanes=":F2_c0_0 :F2_c2_0"/>
    <junction id=":F2_8_0" type="internal" x="400.92" y="144.24" incLanes=":F2_3_0 F3F2_1" intLanes=":F2_1_0 :F2_6_0 :F2_c1_0 :F2_c2_0"/>
    <junction id=":F2_8_1" type="internal" x="400.92" y="142.76" incLanes=":F2_3_1 F3F2_1" intLanes=":F2_1_0 :F2_6_0 :F2_c1_0 :F2_c2_0"/>
    <junction id=":F2_9_0" type="internal" x="397.40" y="139.40" incLanes=":F2_5_0" intLanes=":F2_1_0 :F2_c1_0 :F2_c2_0"/>
    <junction id=":F2_10_0" type="internal" x="401.27" y="160.60" incLanes=":F2_6_0" intLanes=":F2_1_0 :F2_2_0 :F2_3_0 :F2_3_1 :F2_c0_0 :F2_c2_0"/>
    <junction id=":F3_6_0" type="internal" x="396.30" y="230.98" incLanes=":F3_0_0" intLanes=":F3_c0_0 :F3_c2_0"/>
    <junction id=":F3_7_0" type="internal" x="400.94" y="219.75" incLanes=":F3_3_0 F4F3_1" intLanes=":F3_1_0 :F3_5_0 :F3_c1_0 :F3_c2_0"/>
    <junction id=":F3_8_0" type="internal" x="397.22" y="218.10" incLanes=":F3_4_0" intLanes=":F3_1_0 :F3_c1_0 :F3_c2_0"/>
    <junction id=":F3_9_0" type="internal" x="401.17" y="231.90" incLanes=":F3_5_0" intLanes=":F3_1_0 :F3_2_0 :F3_3_0 :F3_c0_0 :F3_c2_0"/>
    <junction id=":F4_2_0" type="internal" x="396.33" y="297.80" incLanes=":F4_1_0" intLanes=":F4_c0_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_5_0" tl="B0" linkIndex="5" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="r" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_6_0" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_11_1" tl="B1" linkIndex="12" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="2" via=":A1_1_0" tl="A1" linkIndex="1" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_4_0" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_5_0" tl="A3" linkIndex="5" dir="s" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_12_0" tl="B2" linkIndex="12" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_12_1" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="3" toLane="3" via=":B2_12_2" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="3" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="o"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="2" via=":A2_1_0" tl="A2" linkIndex="1" dir="l" state="o"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="3" via=":A2_1_1" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="1" toLane="1" via=":A4_1_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_10_0" tl="B3" linkIndex="10" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="2" toLane="2" via=":B3_11_1" tl="B3" linkIndex="12" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="2" toLane="1" via=":B3_13_0" tl="B3" linkIndex="13" dir="l" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_0" tl="A3" linkIndex="0" dir="s" state="o"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="2" via=":A3_1_0" tl="A3" linkIndex="1" dir="l" state="o"/>
    <connection from="A4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_5_0" tl="B4" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_1_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="2" via=":B1_9_0" tl="B1" linkIndex="9" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="2" via=":C0_5_0" tl="C0" linkIndex="5" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" tl="B0" linkIndex="1" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="3" via=":B2_10_0" tl="B2" linkIndex="10" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="3" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="2" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="s" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="2" via=":B3_9_0" tl="B3" linkIndex="9" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_14_0" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="2" toLane="2" via=":C2_14_1" tl="C2" linkIndex="15" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="3" toLane="3" via=":C2_14_2" tl="C2" linkIndex="16" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="3" toLane="2" via=":C2_17_0" tl="C2" linkIndex="17" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_2_0" tl="A3" linkIndex="2" dir="r" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="3" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_2_0" tl="B4" linkIndex="2" dir="r" state="o"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="2" toLane="2" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="2" toLane="2" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_0_0" dir="l" state="M"/>
    <connection from="B4B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="2" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_2_0" tl="B0" linkIndex="2" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="s" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_5_0" tl="D0" linkIndex="5" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_4_1" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="1" via=":C0_1_0" tl="C0" linkIndex="1" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="2" toLane="2" via=":C2_10_1" tl="C2" linkIndex="11" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="3" via=":C2_12_0" tl="C2" linkIndex="12" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_10_0" tl="D1" linkIndex="10" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="2" toLane="2" via=":D1_11_1" tl="D1" linkIndex="12" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_4_1" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="3" toLane="3" via=":B2_4_2" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="3" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="2" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="2" toLane="2" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_11_0" tl="D2" linkIndex="11" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_12_0" tl="D2" linkIndex="12" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="2" toLane="2" via=":D2_12_1" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="3" toLane="3" via=":D2_12_2" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="3" toLane="1" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="2" toLane="2" via=":B3_4_1" tl="B3" linkIndex="5" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="1" via=":B3_6_0" tl="B3" linkIndex="6" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="2" toLane="3" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="r" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="2" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_10_0" tl="D3" linkIndex="10" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_11_0" tl="D3" linkIndex="11" dir="s" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="2" toLane="2" via=":D3_11_1" tl="D3" linkIndex="12" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="2" toLane="1" via=":D3_13_0" tl="D3" linkIndex="13" dir="l" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_0_0" tl="B4" linkIndex="0" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_0" tl="B4" linkIndex="1" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="2" toLane="2" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="2" toLane="2" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_5_0" tl="D4" linkIndex="5" dir="s" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="s" state="o"/>
    <connection from="D0D1" to="D1E1" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="r" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="2" via=":D1_9_0" tl="D1" linkIndex="9" dir="l" state="o"/>
    <connection from="D0E0" to="E0F0" fromLane="1" toLane="1" via=":E0_4_0" tl="E0" linkIndex="4" dir="s" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_5_0" tl="E0" linkIndex="5" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_1_0" tl="D0" linkIndex="1" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="1" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="3" via=":D2_10_0" tl="D2" linkIndex="10" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_10_0" tl="E1" linkIndex="10" dir="r" state="o"/>
    <connection from="D1E1" to="E1F1" fromLane="1" toLane="1" via=":E1_11_0" tl="E1" linkIndex="11" dir="s" state="o"/>
    <connection from="D1E1" to="E1F1" fromLane="2" toLane="2" via=":E1_11_1" tl="E1" linkIndex="12" dir="s" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="2" toLane="1" via=":E1_13_0" tl="E1" linkIndex="13" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="2" toLane="2" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="3" toLane="3" via=":C2_5_2" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="3" toLane="2" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="2" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="1" toLane="1" via=":D3_7_0" tl="D3" linkIndex="7" dir="r" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="s" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="2" via=":D3_9_0" tl="D3" linkIndex="9" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_11_0" tl="E2" linkIndex="11" dir="r" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="1" toLane="1" via=":E2_12_0" tl="E2" linkIndex="12" dir="s" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="2" toLane="2" via=":E2_12_1" tl="E2" linkIndex="13" dir="s" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="3" toLane="3" via=":E2_12_2" tl="E2" linkIndex="14" dir="s" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="3" toLane="1" via=":E2_15_0" tl="E2" linkIndex="15" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="2" toLane="2" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="2" toLane="2" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="o"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="3" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_2_0" tl="D4" linkIndex="2" dir="r" state="o"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_10_0" tl="E3" linkIndex="10" dir="r" state="o"/>
    <connection from="D3E3" to="E3F3" fromLane="1" toLane="1" via=":E3_11_0" tl="E3" linkIndex="11" dir="s" state="o"/>
    <connection from="D3E3" to="E3F3" fromLane="2" toLane="2" via=":E3_11_1" tl="E3" linkIndex="12" dir="s" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="2" toLane="1" via=":E3_13_0" tl="E3" linkIndex="13" dir="l" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_0_0" tl="C4" linkIndex="0" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="2" via=":C4_1_0" tl="C4" linkIndex="1" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="o"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="2" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_4_0" tl="E4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4E4" to="E4F4" fromLane="1" toLane="1" via=":E4_5_0" tl="E4" linkIndex="5" dir="s" state="o"/>
    <connection from="E0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_2_0" tl="D0" linkIndex="2" dir="r" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="s" state="o"/>
    <connection from="E0E1" to="E1F1" fromLane="1" toLane="1" via=":E1_7_0" tl="E1" linkIndex="7" dir="r" state="o"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_8_0" tl="E1" linkIndex="8" dir="s" state="o"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="2" via=":E1_9_0" tl="E1" linkIndex="9" dir="l" state="o"/>
    <connection from="E0F0" to="F0F1" fromLane="1" toLane="1" via=":F0_1_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="2" toLane="2" via=":D1_4_1" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="2" toLane="1" via=":D1_6_0" tl="D1" linkIndex="6" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="o"/>
    <connection from="E1E0" to="E0F0" fromLane="1" toLane="1" via=":E0_1_0" tl="E0" linkIndex="1" dir="l" state="o"/>
    <connection from="E1E2" to="E2F2" fromLane="1" toLane="1" via=":E2_8_0" tl="E2" linkIndex="8" dir="r" state="o"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_9_0" tl="E2" linkIndex="9" dir="s" state="o"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="3" via=":E2_10_0" tl="E2" linkIndex="10" dir="l" state="o"/>
    <connection from="E1F1" to="F1F0" fromLane="1" toLane="1" via=":F1_4_0" tl="F1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1F1" to="F1F2" fromLane="2" toLane="1" via=":F1_5_0" tl="F1" linkIndex="5" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="2" toLane="2" via=":D2_4_1" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="3" toLane="3" via=":D2_4_2" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="3" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="1" toLane="1" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="o"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="o"/>
    <connection from="E2E1" to="E1F1" fromLane="1" toLane="2" via=":E1_2_0" tl="E1" linkIndex="2" dir="l" state="o"/>
    <connection from="E2E3" to="E3F3" fromLane="1" toLane="1" via=":E3_7_0" tl="E3" linkIndex="7" dir="r" state="o"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_8_0" tl="E3" linkIndex="8" dir="s" state="o"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="2" via=":E3_9_0" tl="E3" linkIndex="9" dir="l" state="o"/>
    <connection from="E2F2" to="F2F1" fromLane="1" toLane="1" via=":F2_5_0" tl="F2" linkIndex="5" dir="r" state="o"/>
    <connection from="E2F2" to="F2F3" fromLane="3" toLane="1" via=":F2_6_0" tl="F2" linkIndex="6" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="s" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="2" toLane="2" via=":D3_4_1" tl="D3" linkIndex="5" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="2" toLane="1" via=":D3_6_0" tl="D3" linkIndex="6" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="1" toLane="1" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="o"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="o"/>
    <connection from="E3E2" to="E2F2" fromLane="1" toLane="3" via=":E2_2_0" tl="E2" linkIndex="2" dir="l" state="o"/>
    <connection from="E3E4" to="E4F4" fromLane="1" toLane="1" via=":E4_2_0" tl="E4" linkIndex="2" dir="r" state="o"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_3_0" tl="E4" linkIndex="3" dir="l" state="o"/>
    <connection from="E3F3" to="F3F2" fromLane="1" toLane="1" via=":F3_4_0" tl="F3" linkIndex="4" dir="r" state="o"/>
    <connection from="E3F3" to="F3F4" fromLane="2" toLane="1" via=":F3_5_0" tl="F3" linkIndex="5" dir="l" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_0_0" tl="D4" linkIndex="0" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_0" tl="D4" linkIndex="1" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="1" toLane="1" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="o"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="o"/>
    <connection from="E4E3" to="E3F3" fromLane="1" toLane="2" via=":E3_2_0" tl="E3" linkIndex="2" dir="l" state="o"/>
    <connection from="E4F4" to="F4F3" fromLane="1" toLane="1" via=":F4_1_0" dir="r" state="m"/>
    <connection from="F0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_2_0" tl="E0" linkIndex="2" dir="r" state="o"/>
    <connection from="F0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_3_0" tl="E0" linkIndex="3" dir="s" state="o"/>
    <connection from="F0F1" to="F1F2" fromLane="1" toLane="1" via=":F1_2_0" tl="F1" linkIndex="2" dir="s" state="o"/>
    <connection from="F0F1" to="F1E1" fromLane="1" toLane="2" via=":F1_3_0" tl="F1" linkIndex="3" dir="l" state="o"/>
    <connection from="F1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="r" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_4_0" tl="E1" linkIndex="4" dir="s" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="2" toLane="2" via=":E1_4_1" tl="E1" linkIndex="5" dir="s" state="o"/>
    <connection from="F1E1" to="E1E0" fromLane="2" toLane="1" via=":E1_6_0" tl="E1" linkIndex="6" dir="l" state="o"/>
    <connection from="F1F0" to="F0E0" fromLane="1" toLane="1" via=":F0_0_0" dir="r" state="M"/>
    <connection from="F1F2" to="F2F3" fromLane="1" toLane="1" via=":F2_2_0" tl="F2" linkIndex="2" dir="s" state="o"/>
    <connection from="F1F2" to="F2E2" fromLane="1" toLane="2" via=":F2_3_0" tl="F2" linkIndex="3" dir="l" state="o"/>
    <connection from="F1F2" to="F2E2" fromLane="1" toLane="3" via=":F2_3_1" tl="F2" linkIndex="4" dir="l" state="o"/>
    <connection from="F2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="r" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_4_0" tl="E2" linkIndex="4" dir="s" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="2" toLane="2" via=":E2_4_1" tl="E2" linkIndex="5" dir="s" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="3" toLane="3" via=":E2_4_2" tl="E2" linkIndex="6" dir="s" state="o"/>
    <connection from="F2E2" to="E2E1" fromLane="3" toLane="1" via=":E2_7_0" tl="E2" linkIndex="7" dir="l" state="o"/>
    <connection from="F2F1" to="F1E1" fromLane="1" toLane="1" via=":F1_0_0" tl="F1" linkIndex="0" dir="r" state="o"/>
    <connection from="F2F1" to="F1F0" fromLane="1" toLane="1" via=":F1_1_0" tl="F1" linkIndex="1" dir="s" state="o"/>
    <connection from="F2F3" to="F3F4" fromLane="1" toLane="1" via=":F3_2_0" tl="F3" linkIndex="2" dir="s" state="o"/>
    <connection from="F2F3" to="F3E3" fromLane="1" toLane="2" via=":F3_3_0" tl="F3" linkIndex="3" dir="l" state="o"/>
    <connection from="F3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_3_0" tl="E3" linkIndex="3" dir="r" state="o"/>
    <connection from="F3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_4_0" tl="E3" linkIndex="4" dir="s" state="o"/>
    <connection from="F3E3" to="E3D3" fromLane="2" toLane="2" via=":E3_4_1" tl="E3" linkIndex="5" dir="s" state="o"/>
    <connection from="F3E3" to="E3E2" fromLane="2" toLane="1" via=":E3_6_0" tl="E3" linkIndex="6" dir="l" state="o"/>
    <connection from="F3F2" to="F2E2" fromLane="1" toLane="1" via=":F2_0_0" tl="F2" linkIndex="0" dir="r" state="o"/>
    <connection from="F3F2" to="F2F1" fromLane="1" toLane="1" via=":F2_1_0" tl="F2" linkIndex="1" dir="s" state="o"/>
    <connection from="F3F4" to="F4E4" fromLane="1" toLane="1" via=":F4_0_0" dir="l" state="M"/>
    <connection from="F4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_0_0" tl="E4" linkIndex="0" dir="s" state="o"/>
    <connection from="F4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_0" tl="E4" linkIndex="1" dir="l" state="o"/>
    <connection from="F4F3" to="F3E3" fromLane="1" toLane="1" via=":F3_0_0" tl="F3" linkIndex="0" dir="r" state="o"/>
    <connection from="F4F3" to="F3F2" fromLane="1" toLane="1" via=":F3_1_0" tl="F3" linkIndex="1" dir="s" state="o"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="1" via=":A0_2_0" dir="r" state="m"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="1" dir="r" state="m"/>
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
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="2" via=":A2_7_0" dir="l" state="m"/>
    <connection from=":A2_7" to="A2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_1" to="A2B2" fromLane="1" toLane="3" via=":A2_7_1" dir="l" state="m"/>
    <connection from=":A2_7" to="A2B2" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="1" via=":A2_8_0" dir="r" state="m"/>
    <connection from=":A2_8" to="A2A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_4" to="A2A1" fromLane="0" toLane="1" via=":A2_9_0" dir="l" state="m"/>
    <connection from=":A2_9" to="A2A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_5" to="A2B2" fromLane="0" toLane="1" via=":A2_10_0" dir="r" state="m"/>
    <connection from=":A2_10" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_6" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_1" to="A3B3" fromLane="0" toLane="2" via=":A3_6_0" dir="l" state="m"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_2" to="A3A4" fromLane="0" toLane="1" via=":A3_7_0" dir="r" state="m"/>
    <connection from=":A3_7" to="A3A4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_3" to="A3A2" fromLane="0" toLane="1" via=":A3_8_0" dir="l" state="m"/>
    <connection from=":A3_8" to="A3A2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A3_4" to="A3B3" fromLane="0" toLane="1" via=":A3_9_0" dir="r" state="m"/>
    <connection from=":A3_9" to="A3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_5" to="A3A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_1" to="A4B4" fromLane="0" toLane="1" via=":A4_2_0" dir="r" state="m"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" via=":B0_6_0" dir="r" state="m"/>
    <connection from=":B0_6" to="B0A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from=":B0_7" to="B0C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="1" via=":B0_8_0" dir="r" state="m"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="1" via=":B0_9_0" dir="l" state="m"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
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
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" via=":B2_16_0" dir="r" state="m"/>
    <connection from=":B2_16" to="B2A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="3" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2C2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="r" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_10" to="B2A2" fromLane="0" toLane="3" via=":B2_21_0" dir="l" state="m"/>
    <connection from=":B2_21" to="B2A2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":B2_11" to="B2B1" fromLane="0" toLane="1" via=":B2_22_0" dir="r" state="m"/>
    <connection from=":B2_22" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_12" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_12" to="B2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_12" to="B2C2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" via=":B2_23_0" dir="l" state="m"/>
    <connection from=":B2_23" to="B2B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" via=":B3_14_0" dir="r" state="m"/>
    <connection from=":B3_14" to="B3A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="2" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="1" via=":B3_16_0" dir="r" state="m"/>
    <connection from=":B3_16" to="B3B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_4" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_4" to="B3A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_7" to="B3C3" fromLane="0" toLane="1" via=":B3_18_0" dir="r" state="m"/>
    <connection from=":B3_18" to="B3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_8" to="B3B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_9" to="B3A3" fromLane="0" toLane="2" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3A3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_10" to="B3B2" fromLane="0" toLane="1" via=":B3_20_0" dir="r" state="m"/>
    <connection from=":B3_20" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_11" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_13" to="B3B4" fromLane="0" toLane="1" via=":B3_21_0" dir="l" state="m"/>
    <connection from=":B3_21" to="B3B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="1" via=":B4_6_0" dir="l" state="m"/>
    <connection from=":B4_6" to="B4B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_2" to="B4C4" fromLane="0" toLane="1" via=":B4_7_0" dir="r" state="m"/>
    <connection from=":B4_7" to="B4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_3" to="B4A4" fromLane="0" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from=":B4_8" to="B4A4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_4" to="B4B3" fromLane="0" toLane="1" via=":B4_9_0" dir="r" state="m"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_5" to="B4C4" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_18_0" dir="r" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="3" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2D2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_20_0" dir="r" state="m"/>
    <connection from=":C2_20" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="2" via=":C2_21_0" dir="l" state="m"/>
    <connection from=":C2_21" to="C2C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="1" via=":C2_22_0" dir="r" state="m"/>
    <connection from=":C2_22" to="C2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="3" via=":C2_23_0" dir="l" state="m"/>
    <connection from=":C2_23" to="C2B2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="1" via=":C2_24_0" dir="r" state="m"/>
    <connection from=":C2_24" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_14" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_14" to="C2D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_14" to="C2D2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C2_17" to="C2C3" fromLane="0" toLane="2" via=":C2_25_0" dir="l" state="m"/>
    <connection from=":C2_25" to="C2C3" fromLane="0" toLane="2" dir="l" state="m"/>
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
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="2" via=":C4_6_0" dir="l" state="m"/>
    <connection from=":C4_6" to="C4C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_2" to="C4D4" fromLane="0" toLane="1" via=":C4_7_0" dir="r" state="m"/>
    <connection from=":C4_7" to="C4D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_3" to="C4B4" fromLane="0" toLane="1" via=":C4_8_0" dir="l" state="m"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_4" to="C4C3" fromLane="0" toLane="1" via=":C4_9_0" dir="r" state="m"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_5" to="C4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" via=":D0_6_0" dir="r" state="m"/>
    <connection from=":D0_6" to="D0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_1" to="D0E0" fromLane="0" toLane="1" via=":D0_7_0" dir="l" state="m"/>
    <connection from=":D0_7" to="D0E0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="1" via=":D0_8_0" dir="r" state="m"/>
    <connection from=":D0_8" to="D0D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_3" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_4" to="D0E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0D1" fromLane="0" toLane="1" via=":D0_9_0" dir="l" state="m"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" via=":D1_14_0" dir="r" state="m"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="2" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="1" via=":D1_16_0" dir="r" state="m"/>
    <connection from=":D1_16" to="D1D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_6" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_7" to="D1E1" fromLane="0" toLane="1" via=":D1_18_0" dir="r" state="m"/>
    <connection from=":D1_18" to="D1E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_8" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="2" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_10" to="D1D0" fromLane="0" toLane="1" via=":D1_20_0" dir="r" state="m"/>
    <connection from=":D1_20" to="D1D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_11" to="D1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_13" to="D1D2" fromLane="0" toLane="1" via=":D1_21_0" dir="l" state="m"/>
    <connection from=":D1_21" to="D1D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="1" via=":D2_16_0" dir="r" state="m"/>
    <connection from=":D2_16" to="D2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_2" to="D2E2" fromLane="0" toLane="3" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2E2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="1" via=":D2_18_0" dir="r" state="m"/>
    <connection from=":D2_18" to="D2D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="1" via=":D2_20_0" dir="r" state="m"/>
    <connection from=":D2_20" to="D2E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_10" to="D2C2" fromLane="0" toLane="3" via=":D2_21_0" dir="l" state="m"/>
    <connection from=":D2_21" to="D2C2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":D2_11" to="D2D1" fromLane="0" toLane="1" via=":D2_22_0" dir="r" state="m"/>
    <connection from=":D2_22" to="D2D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_12" to="D2E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_12" to="D2E2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_12" to="D2E2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="1" via=":D2_23_0" dir="l" state="m"/>
    <connection from=":D2_23" to="D2D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="1" via=":D3_14_0" dir="r" state="m"/>
    <connection from=":D3_14" to="D3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_2" to="D3E3" fromLane="0" toLane="2" via=":D3_15_0" dir="l" state="m"/>
    <connection from=":D3_15" to="D3E3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="1" via=":D3_16_0" dir="r" state="m"/>
    <connection from=":D3_16" to="D3D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_4" to="D3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_6" to="D3D2" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_7" to="D3E3" fromLane="0" toLane="1" via=":D3_18_0" dir="r" state="m"/>
    <connection from=":D3_18" to="D3E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_8" to="D3D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_9" to="D3C3" fromLane="0" toLane="2" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_10" to="D3D2" fromLane="0" toLane="1" via=":D3_20_0" dir="r" state="m"/>
    <connection from=":D3_20" to="D3D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_11" to="D3E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_13" to="D3D4" fromLane="0" toLane="1" via=":D3_21_0" dir="l" state="m"/>
    <connection from=":D3_21" to="D3D4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="1" via=":D4_6_0" dir="l" state="m"/>
    <connection from=":D4_6" to="D4D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D4_2" to="D4E4" fromLane="0" toLane="1" via=":D4_7_0" dir="r" state="m"/>
    <connection from=":D4_7" to="D4E4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_3" to="D4C4" fromLane="0" toLane="1" via=":D4_8_0" dir="l" state="m"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D4_4" to="D4D3" fromLane="0" toLane="1" via=":D4_9_0" dir="r" state="m"/>
    <connection from=":D4_9" to="D4D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_5" to="D4E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="1" via=":E0_6_0" dir="r" state="m"/>
    <connection from=":E0_6" to="E0D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_1" to="E0F0" fromLane="0" toLane="1" via=":E0_7_0" dir="l" state="m"/>
    <connection from=":E0_7" to="E0F0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="1" via=":E0_8_0" dir="r" state="m"/>
    <connection from=":E0_8" to="E0E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_3" to="E0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_4" to="E0F0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_5" to="E0E1" fromLane="0" toLane="1" via=":E0_9_0" dir="l" state="m"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="1" via=":E1_14_0" dir="r" state="m"/>
    <connection from=":E1_14" to="E1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_2" to="E1F1" fromLane="0" toLane="2" via=":E1_15_0" dir="l" state="m"/>
    <connection from=":E1_15" to="E1F1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_3" to="E1E2" fromLane="0" toLane="1" via=":E1_16_0" dir="r" state="m"/>
    <connection from=":E1_16" to="E1E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_4" to="E1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_4" to="E1D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_6" to="E1E0" fromLane="0" toLane="1" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1E0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E1_7" to="E1F1" fromLane="0" toLane="1" via=":E1_18_0" dir="r" state="m"/>
    <connection from=":E1_18" to="E1F1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_8" to="E1E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_9" to="E1D1" fromLane="0" toLane="2" via=":E1_19_0" dir="l" state="m"/>
    <connection from=":E1_19" to="E1D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_10" to="E1E0" fromLane="0" toLane="1" via=":E1_20_0" dir="r" state="m"/>
    <connection from=":E1_20" to="E1E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_11" to="E1F1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_11" to="E1F1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_13" to="E1E2" fromLane="0" toLane="1" via=":E1_21_0" dir="l" state="m"/>
    <connection from=":E1_21" to="E1E2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="1" via=":E2_16_0" dir="r" state="m"/>
    <connection from=":E2_16" to="E2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_2" to="E2F2" fromLane="0" toLane="3" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2F2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":E2_3" to="E2E3" fromLane="0" toLane="1" via=":E2_18_0" dir="r" state="m"/>
    <connection from=":E2_18" to="E2E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_4" to="E2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_4" to="E2D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_4" to="E2D2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="1" via=":E2_19_0" dir="l" state="m"/>
    <connection from=":E2_19" to="E2E1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E2_8" to="E2F2" fromLane="0" toLane="1" via=":E2_20_0" dir="r" state="m"/>
    <connection from=":E2_20" to="E2F2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_9" to="E2E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_10" to="E2D2" fromLane="0" toLane="3" via=":E2_21_0" dir="l" state="m"/>
    <connection from=":E2_21" to="E2D2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":E2_11" to="E2E1" fromLane="0" toLane="1" via=":E2_22_0" dir="r" state="m"/>
    <connection from=":E2_22" to="E2E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_12" to="E2F2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_12" to="E2F2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_12" to="E2F2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="1" via=":E2_23_0" dir="l" state="m"/>
    <connection from=":E2_23" to="E2E3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="1" via=":E3_14_0" dir="r" state="m"/>
    <connection from=":E3_14" to="E3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_2" to="E3F3" fromLane="0" toLane="2" via=":E3_15_0" dir="l" state="m"/>
    <connection from=":E3_15" to="E3F3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_3" to="E3E4" fromLane="0" toLane="1" via=":E3_16_0" dir="r" state="m"/>
    <connection from=":E3_16" to="E3E4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_4" to="E3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_4" to="E3D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_6" to="E3E2" fromLane="0" toLane="1" via=":E3_17_0" dir="l" state="m"/>
    <connection from=":E3_17" to="E3E2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E3_7" to="E3F3" fromLane="0" toLane="1" via=":E3_18_0" dir="r" state="m"/>
    <connection from=":E3_18" to="E3F3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_8" to="E3E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_9" to="E3D3" fromLane="0" toLane="2" via=":E3_19_0" dir="l" state="m"/>
    <connection from=":E3_19" to="E3D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_10" to="E3E2" fromLane="0" toLane="1" via=":E3_20_0" dir="r" state="m"/>
    <connection from=":E3_20" to="E3E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_11" to="E3F3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_11" to="E3F3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_13" to="E3E4" fromLane="0" toLane="1" via=":E3_21_0" dir="l" state="m"/>
    <connection from=":E3_21" to="E3E4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="1" via=":E4_6_0" dir="l" state="m"/>
    <connection from=":E4_6" to="E4E3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E4_2" to="E4F4" fromLane="0" toLane="1" via=":E4_7_0" dir="r" state="m"/>
    <connection from=":E4_7" to="E4F4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_3" to="E4D4" fromLane="0" toLane="1" via=":E4_8_0" dir="l" state="m"/>
    <connection from=":E4_8" to="E4D4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E4_4" to="E4E3" fromLane="0" toLane="1" via=":E4_9_0" dir="r" state="m"/>
    <connection from=":E4_9" to="E4E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_5" to="E4F4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F0_1" to="F0F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="1" via=":F1_6_0" dir="r" state="m"/>
    <connection from=":F1_6" to="F1E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F1_1" to="F1F0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F1_2" to="F1F2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F1_3" to="F1E1" fromLane="0" toLane="2" via=":F1_7_0" dir="l" state="m"/>
    <connection from=":F1_7" to="F1E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F1_4" to="F1F0" fromLane="0" toLane="1" via=":F1_8_0" dir="r" state="m"/>
    <connection from=":F1_8" to="F1F0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F1_5" to="F1F2" fromLane="0" toLane="1" via=":F1_9_0" dir="l" state="m"/>
    <connection from=":F1_9" to="F1F2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":F2_0" to="F2E2" fromLane="0" toLane="1" via=":F2_7_0" dir="r" state="m"/>
    <connection from=":F2_7" to="F2E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F2_1" to="F2F1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F2_2" to="F2F3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F2_3" to="F2E2" fromLane="0" toLane="2" via=":F2_8_0" dir="l" state="m"/>
    <connection from=":F2_8" to="F2E2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F2_3" to="F2E2" fromLane="1" toLane="3" via=":F2_8_1" dir="l" state="m"/>
    <connection from=":F2_8" to="F2E2" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":F2_5" to="F2F1" fromLane="0" toLane="1" via=":F2_9_0" dir="r" state="m"/>
    <connection from=":F2_9" to="F2F1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F2_6" to="F2F3" fromLane="0" toLane="1" via=":F2_10_0" dir="l" state="m"/>
    <connection from=":F2_10" to="F2F3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":F3_0" to="F3E3" fromLane="0" toLane="1" via=":F3_6_0" dir="r" state="m"/>
    <connection from=":F3_6" to="F3E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F3_1" to="F3F2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F3_2" to="F3F4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F3_3" to="F3E3" fromLane="0" toLane="2" via=":F3_7_0" dir="l" state="m"/>
    <connection from=":F3_7" to="F3E3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":F3_4" to="F3F2" fromLane="0" toLane="1" via=":F3_8_0" dir="r" state="m"/>
    <connection from=":F3_8" to="F3F2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F3_5" to="F3F4" fromLane="0" toLane="1" via=":F3_9_0" dir="l" state="m"/>
    <connection from=":F3_9" to="F3F4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":F4_0" to="F4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="0" toLane="1" via=":F4_2_0" dir="r" state="m"/>
    <connection from=":F4_2" to="F4F3" fromLane="0" toLane="1" dir="r" state="m"/>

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
    <connection from=":A2_w0" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="9" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="7" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="8" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c1" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c2" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to=":A3_c2" fromLane="0" toLane="0" tl="A3" linkIndex="8" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" tl="A3" linkIndex="6" dir="s" state="M"/>
    <connection from=":A3_w1" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w2" to=":A3_c1" fromLane="0" toLane="0" tl="A3" linkIndex="7" dir="s" state="M"/>
    <connection from=":A3_w2" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A3" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c0" to=":A4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w0" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4A4" to=":A4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w1" to=":A4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A4_w1" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A4" to=":A4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" tl="B0" linkIndex="8" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" tl="B0" linkIndex="6" dir="s" state="M"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" tl="B0" linkIndex="7" dir="s" state="M"/>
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
    <connection from=":B3_w0" to=":B3_c3" fromLane="0" toLane="0" tl="B3" linkIndex="17" dir="s" state="M"/>
    <connection from=":B3_w0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" tl="B3" linkIndex="14" dir="s" state="M"/>
    <connection from=":B3_w1" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" tl="B3" linkIndex="15" dir="s" state="M"/>
    <connection from=":B3_w2" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w3" to=":B3_c2" fromLane="0" toLane="0" tl="B3" linkIndex="16" dir="s" state="M"/>
    <connection from=":B3_w3" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c0" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c1" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c2" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w0" to=":B4_c2" fromLane="0" toLane="0" tl="B4" linkIndex="8" dir="s" state="M"/>
    <connection from=":B4_w0" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4B4" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w1" to=":B4_c0" fromLane="0" toLane="0" tl="B4" linkIndex="6" dir="s" state="M"/>
    <connection from=":B4_w1" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B4" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w2" to=":B4_c1" fromLane="0" toLane="0" tl="B4" linkIndex="7" dir="s" state="M"/>
    <connection from=":B4_w2" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4B4" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="21" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="18" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="19" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="20" dir="s" state="M"/>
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
    <connection from=":C4_w0" to=":C4_c2" fromLane="0" toLane="0" tl="C4" linkIndex="8" dir="s" state="M"/>
    <connection from=":C4_w0" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4C4" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w1" to=":C4_c0" fromLane="0" toLane="0" tl="C4" linkIndex="6" dir="s" state="M"/>
    <connection from=":C4_w1" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C4" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w2" to=":C4_c1" fromLane="0" toLane="0" tl="C4" linkIndex="7" dir="s" state="M"/>
    <connection from=":C4_w2" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4C4" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c1" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c2" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to=":D0_c2" fromLane="0" toLane="0" tl="D0" linkIndex="8" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" tl="D0" linkIndex="6" dir="s" state="M"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w2" to=":D0_c1" fromLane="0" toLane="0" tl="D0" linkIndex="7" dir="s" state="M"/>
    <connection from=":D0_w2" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c3" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c3" fromLane="0" toLane="0" tl="D1" linkIndex="17" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" tl="D1" linkIndex="14" dir="s" state="M"/>
    <connection from=":D1_w1" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" tl="D1" linkIndex="15" dir="s" state="M"/>
    <connection from=":D1_w2" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w3" to=":D1_c2" fromLane="0" toLane="0" tl="D1" linkIndex="16" dir="s" state="M"/>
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
    <connection from=":D3_w0" to=":D3_c3" fromLane="0" toLane="0" tl="D3" linkIndex="17" dir="s" state="M"/>
    <connection from=":D3_w0" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" tl="D3" linkIndex="14" dir="s" state="M"/>
    <connection from=":D3_w1" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" tl="D3" linkIndex="15" dir="s" state="M"/>
    <connection from=":D3_w2" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w3" to=":D3_c2" fromLane="0" toLane="0" tl="D3" linkIndex="16" dir="s" state="M"/>
    <connection from=":D3_w3" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c0" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c1" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c2" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w0" to=":D4_c2" fromLane="0" toLane="0" tl="D4" linkIndex="8" dir="s" state="M"/>
    <connection from=":D4_w0" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4D4" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w1" to=":D4_c0" fromLane="0" toLane="0" tl="D4" linkIndex="6" dir="s" state="M"/>
    <connection from=":D4_w1" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D4" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w2" to=":D4_c1" fromLane="0" toLane="0" tl="D4" linkIndex="7" dir="s" state="M"/>
    <connection from=":D4_w2" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4D4" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c1" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c2" to=":E0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w0" to=":E0_c2" fromLane="0" toLane="0" tl="E0" linkIndex="8" dir="s" state="M"/>
    <connection from=":E0_w0" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w1" to=":E0_c0" fromLane="0" toLane="0" tl="E0" linkIndex="6" dir="s" state="M"/>
    <connection from=":E0_w1" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F0E0" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w2" to=":E0_c1" fromLane="0" toLane="0" tl="E0" linkIndex="7" dir="s" state="M"/>
    <connection from=":E0_w2" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0E0" to=":E0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c0" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c2" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c3" to=":E1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to=":E1_c3" fromLane="0" toLane="0" tl="E1" linkIndex="17" dir="s" state="M"/>
    <connection from=":E1_w0" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w1" to=":E1_c0" fromLane="0" toLane="0" tl="E1" linkIndex="14" dir="s" state="M"/>
    <connection from=":E1_w1" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1E1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w2" to=":E1_c1" fromLane="0" toLane="0" tl="E1" linkIndex="15" dir="s" state="M"/>
    <connection from=":E1_w2" to="E1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0E1" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w3" to=":E1_c2" fromLane="0" toLane="0" tl="E1" linkIndex="16" dir="s" state="M"/>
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
    <connection from=":E3_w0" to=":E3_c3" fromLane="0" toLane="0" tl="E3" linkIndex="17" dir="s" state="M"/>
    <connection from=":E3_w0" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4E3" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w1" to=":E3_c0" fromLane="0" toLane="0" tl="E3" linkIndex="14" dir="s" state="M"/>
    <connection from=":E3_w1" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F3E3" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w2" to=":E3_c1" fromLane="0" toLane="0" tl="E3" linkIndex="15" dir="s" state="M"/>
    <connection from=":E3_w2" to="E3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E3" to=":E3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w3" to=":E3_c2" fromLane="0" toLane="0" tl="E3" linkIndex="16" dir="s" state="M"/>
    <connection from=":E3_w3" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3E3" to=":E3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c0" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c1" to=":E4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c2" to=":E4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w0" to=":E4_c2" fromLane="0" toLane="0" tl="E4" linkIndex="8" dir="s" state="M"/>
    <connection from=":E4_w0" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F4E4" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w1" to=":E4_c0" fromLane="0" toLane="0" tl="E4" linkIndex="6" dir="s" state="M"/>
    <connection from=":E4_w1" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E4" to=":E4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w2" to=":E4_c1" fromLane="0" toLane="0" tl="E4" linkIndex="7" dir="s" state="M"/>
    <connection from=":E4_w2" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4E4" to=":E4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_c0" to=":F0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_w0" to="F0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1F0" to=":F0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_w1" to=":F0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":F0_w1" to="F0F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0F0" to=":F0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c0" to=":F1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c1" to=":F1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c2" to=":F1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w0" to=":F1_c2" fromLane="0" toLane="0" tl="F1" linkIndex="8" dir="s" state="M"/>
    <connection from=":F1_w0" to="F1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F2F1" to=":F1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w1" to=":F1_c0" fromLane="0" toLane="0" tl="F1" linkIndex="6" dir="s" state="M"/>
    <connection from=":F1_w1" to="F1F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F0F1" to=":F1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w2" to=":F1_c1" fromLane="0" toLane="0" tl="F1" linkIndex="7" dir="s" state="M"/>
    <connection from=":F1_w2" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1F1" to=":F1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_c0" to=":F2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_c1" to=":F2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_c2" to=":F2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_w0" to=":F2_c2" fromLane="0" toLane="0" tl="F2" linkIndex="9" dir="s" state="M"/>
    <connection from=":F2_w0" to="F2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F3F2" to=":F2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_w1" to=":F2_c0" fromLane="0" toLane="0" tl="F2" linkIndex="7" dir="s" state="M"/>
    <connection from=":F2_w1" to="F2F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1F2" to=":F2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_w2" to=":F2_c1" fromLane="0" toLane="0" tl="F2" linkIndex="8" dir="s" state="M"/>
    <connection from=":F2_w2" to="F2F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2F2" to=":F2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_c0" to=":F3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_c1" to=":F3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_c2" to=":F3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_w0" to=":F3_c2" fromLane="0" toLane="0" tl="F3" linkIndex="8" dir="s" state="M"/>
    <connection from=":F3_w0" to="F3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F4F3" to=":F3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_w1" to=":F3_c0" fromLane="0" toLane="0" tl="F3" linkIndex="6" dir="s" state="M"/>
    <connection from=":F3_w1" to="F3F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F2F3" to=":F3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_w2" to=":F3_c1" fromLane="0" toLane="0" tl="F3" linkIndex="7" dir="s" state="M"/>
    <connection from=":F3_w2" to="F3F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3F3" to=":F3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_c0" to=":F4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_w0" to="F4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F3F4" to=":F4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_w1" to=":F4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":F4_w1" to="F4F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4F4" to=":F4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
