<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by tat-sumo (src/net/build.rs) from sumo-nets/town06/town06.netccfg with Eclipse SUMO netconvert 1.28.0.
     Do not edit: edit the sources (see sumo-nets/gen_towns.py) and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-112.50,-29.02,2712.50,330.00" origBoundary="-112.50,-29.02,2712.50,330.00" projParameter="!"/>

    <type id="connector" priority="4" numLanes="2" speed="16.67" disallow="pedestrian bicycle" width="3.50"/>
    <type id="local" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="motorway3" priority="10" numLanes="3" speed="33.33" disallow="pedestrian moped bicycle" oneway="1" width="3.50"/>
    <type id="ramp" priority="8" numLanes="1" speed="22.22" disallow="pedestrian moped bicycle" oneway="1" width="3.50"/>
    <type id="turnloop" priority="9" numLanes="2" speed="16.67" disallow="pedestrian moped bicycle" oneway="1" width="3.50"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="98.40,205.20 98.83,202.22 100.10,200.10 102.22,198.83 105.20,198.40"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="105.20,201.60 103.62,201.82 102.50,202.50 101.82,203.62 101.60,205.20"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,203.20 96.80,203.20" outlineShape="103.30,205.20 96.70,205.20 95.36,201.20 95.09,202.02 94.80,205.20 96.80,205.20 96.80,201.20 103.20,201.20 105.20,203.20 104.59,203.26 104.09,203.42 103.70,203.70 103.42,204.09 103.26,204.59"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="105.20,196.80 105.20,194.80 102.02,195.09 99.42,195.96 97.40,197.40 95.96,199.42 95.09,202.02 94.80,205.20 96.80,205.20 97.03,202.63 97.73,200.53 98.90,198.90 100.53,197.73 102.63,197.03"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="103.20,205.20 105.20,205.20 105.20,203.20 104.59,203.26 104.09,203.42 103.70,203.70 103.42,204.09 103.26,204.59"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="105.20,331.60 102.22,331.18 100.10,329.90 98.82,327.78 98.40,324.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="101.60,324.80 101.83,326.38 102.50,327.50 103.62,328.17 105.20,328.40"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,326.80 103.20,333.20" outlineShape="105.20,326.80 105.20,333.20 101.20,334.64 102.02,334.91 105.20,335.20 105.20,333.20 101.20,333.20 101.20,326.80 103.20,324.80 103.26,325.41 103.42,325.91 103.70,326.30 104.09,326.58 104.59,326.74"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="96.80,324.80 94.80,324.80 95.09,327.98 95.96,330.58 97.40,332.60 99.42,334.04 102.02,334.91 105.20,335.20 105.20,333.20 102.63,332.97 100.53,332.27 98.90,331.10 97.73,329.47 97.03,327.37"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="105.20,326.80 105.20,324.80 103.20,324.80 103.26,325.41 103.42,325.91 103.70,326.30 104.09,326.58 104.59,326.74"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.97" length="6.43" width="3.20" shape="498.40,207.20 497.94,204.75 496.55,203.00 495.00,202.30"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="14.70" width="3.50" shape="498.40,207.20 497.83,202.86 496.57,200.00 495.32,197.14 494.75,192.80"/>
        <lane id=":B0_1_1" index="1" disallow="pedestrian bicycle" speed="15.28" length="14.70" width="3.50" shape="498.40,207.20 498.25,192.80"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="8.38" length="4.81" width="3.20" shape="498.40,207.20 499.06,203.35 499.59,202.62"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" disallow="pedestrian" speed="6.97" length="4.09" width="3.20" shape="495.00,202.30 494.24,201.95 491.00,201.60"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" disallow="pedestrian" speed="8.38" length="10.86" width="3.20" shape="499.59,202.62 501.05,200.60 504.36,198.95 509.00,198.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="6.97" length="6.05" width="3.20" shape="509.00,201.60 505.76,201.95 503.45,203.00 503.29,203.20"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="509.00,201.60 491.00,201.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian bicycle" speed="8.41" length="4.98" width="3.50" shape="509.00,201.60 504.30,201.05 504.08,200.94"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" disallow="pedestrian" speed="6.97" length="4.47" width="3.20" shape="503.29,203.20 502.06,204.75 501.60,207.20"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" disallow="pedestrian bicycle" speed="8.41" length="10.82" width="3.50" shape="504.08,200.94 500.94,199.40 498.92,196.65 498.25,192.80"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian bicycle" speed="6.06" length="7.60" width="3.20" shape="505.25,192.80 505.48,195.25 506.19,197.00 507.36,198.05 509.00,198.40"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="15.00" width="3.20" shape="505.25,192.80 504.68,197.14 503.43,200.00 502.17,202.86 501.60,207.20"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian bicycle" speed="8.44" length="4.02" width="3.20" shape="501.75,192.80 501.08,196.65 501.01,196.74"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" disallow="pedestrian bicycle" speed="8.44" length="11.78" width="3.20" shape="501.01,196.74 499.06,199.40 495.70,201.05 491.00,201.60"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" disallow="pedestrian bicycle" speed="6.03" length="3.47" width="3.50" shape="491.00,198.40 492.64,198.05 493.81,197.00 493.89,196.80"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="491.00,198.40 509.00,198.40"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" disallow="pedestrian" speed="8.38" length="4.91" width="3.20" shape="491.00,198.40 495.64,198.95 495.85,199.05"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" disallow="pedestrian bicycle" speed="6.03" length="4.13" width="3.50" shape="493.89,196.80 494.52,195.25 494.75,192.80"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" disallow="pedestrian" speed="8.38" length="10.76" width="3.20" shape="495.85,199.05 498.95,200.60 500.94,203.35 501.60,207.20"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="503.20,205.20 496.80,205.20" outlineShape="503.20,207.20 496.80,207.20 496.64,205.98 496.16,204.98 495.35,204.20 494.51,203.79 496.80,203.20 503.20,203.20 505.49,203.79 504.65,204.20 503.84,204.98 503.36,205.98"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="507.00,196.80 507.00,203.20" outlineShape="509.00,196.70 509.00,203.30 507.23,203.31 505.78,203.64 505.00,204.03 505.00,203.20 505.00,196.80 507.13,194.45 507.22,195.02 507.50,195.80 507.89,196.36 508.39,196.69"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0T500 T500B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="493.00,194.80 507.00,194.80" outlineShape="493.00,192.80 507.00,192.80 509.00,196.80 509.00,194.80 507.00,192.80 509.00,196.80 491.00,196.80 491.61,196.69 492.11,196.36 492.50,195.80 492.78,195.02 492.94,194.02"/>
    </edge>
    <edge id=":B0_c3" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="493.00,203.20 493.00,196.80" outlineShape="491.00,203.30 491.00,196.70 491.61,196.69 492.11,196.36 492.50,195.80 492.78,195.02 492.87,194.45 495.00,196.80 495.00,203.20 495.00,204.03 494.22,203.64 492.77,203.31"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.20" width="4.00" shape="491.00,203.20 491.00,205.20 494.80,207.20 496.80,207.20 496.64,205.98 496.16,204.98 495.35,204.20 494.22,203.64 492.77,203.31"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.20" width="4.00" shape="503.20,207.20 505.20,207.20 509.00,205.20 509.00,203.20 507.23,203.31 505.78,203.64 504.65,204.20 503.84,204.98 503.36,205.98"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="509.00,196.80 509.00,194.80 507.00,192.80 507.06,194.02 507.22,195.02 507.50,195.80 507.89,196.36 508.39,196.69"/>
    </edge>
    <edge id=":B0_w3" function="walkingarea">
        <lane id=":B0_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="493.00,192.80 491.00,194.80 491.00,196.80 491.61,196.69 492.11,196.36 492.50,195.80 492.78,195.02 492.94,194.02"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="507.20,331.60 492.80,331.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="507.20,331.60 503.35,331.05 503.20,330.96"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="503.20,330.96 500.60,329.40 498.95,326.65 498.40,322.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="501.60,322.80 501.95,325.25 503.00,327.00 504.75,328.05 507.20,328.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="501.60,322.80 501.05,326.65 499.40,329.40 496.65,331.05 492.80,331.60"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="492.80,328.40 495.25,328.05 497.00,327.00 497.12,326.80"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="492.80,328.40 507.20,328.40"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="497.12,326.80 498.05,325.25 498.40,322.80"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="505.20,326.80 505.20,333.20" outlineShape="507.20,326.80 507.20,333.20 503.20,333.20 503.20,322.80 503.31,324.02 503.64,325.02 504.20,325.80 504.98,326.36 505.98,326.69"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="496.80,324.80 503.20,324.80" outlineShape="496.80,322.80 503.20,322.80 507.20,326.80 507.20,324.80 505.20,322.80 503.20,322.80 507.20,326.80 492.80,326.80 494.02,326.69 495.02,326.36 495.80,325.80 496.36,325.02 496.69,324.02"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="494.80,333.20 494.80,326.80" outlineShape="492.80,333.20 492.80,326.80 496.80,322.80 494.80,322.80 492.80,324.80 492.80,326.80 496.80,322.80 496.80,333.20"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="496.80,333.20 492.80,333.20 492.80,335.20 507.20,335.20 507.20,333.20 503.20,333.20"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="507.20,326.80 507.20,324.80 505.20,322.80 503.20,322.80 503.31,324.02 503.64,325.02 504.20,325.80 504.98,326.36 505.98,326.69"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="496.80,322.80 494.80,322.80 492.80,324.80 492.80,326.80 494.02,326.69 495.02,326.36 495.80,325.80 496.36,325.02 496.69,324.02"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="898.40,207.20 898.05,204.75 897.00,203.00 895.25,201.95 892.80,201.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="898.40,207.20 898.95,203.35 900.60,200.60 903.35,198.95 907.20,198.40"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="907.20,201.60 904.75,201.95 903.00,203.00 902.88,203.20"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="907.20,201.60 892.80,201.60"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="902.88,203.20 901.95,204.75 901.60,207.20"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="892.80,198.40 907.20,198.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="892.80,198.40 896.65,198.95 896.80,199.04"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="896.80,199.04 899.40,200.60 901.05,203.35 901.60,207.20"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="903.20,205.20 896.80,205.20" outlineShape="903.20,207.20 896.80,207.20 892.80,203.20 892.80,205.20 894.80,207.20 896.80,207.20 892.80,203.20 907.20,203.20 905.98,203.31 904.98,203.64 904.20,204.20 903.64,204.98 903.31,205.98"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="905.20,196.80 905.20,203.20" outlineShape="907.20,196.70 907.20,203.30 903.20,207.20 905.20,207.20 907.20,205.20 907.20,203.20 903.20,207.20 903.20,196.80"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="894.80,203.20 894.80,196.80" outlineShape="892.80,203.30 892.80,196.70 896.80,196.80 896.80,207.20 896.69,205.98 896.36,204.98 895.80,204.20 895.02,203.64 894.02,203.31"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="892.80,203.20 892.80,205.20 894.80,207.20 896.80,207.20 896.69,205.98 896.36,204.98 895.80,204.20 895.02,203.64 894.02,203.31"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="903.20,207.20 905.20,207.20 907.20,205.20 907.20,203.20 905.98,203.31 904.98,203.64 904.20,204.20 903.64,204.98 903.31,205.98"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="903.20,196.80 907.20,196.80 907.20,194.80 892.80,194.80 892.80,196.80 896.80,196.80"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="907.20,331.60 892.80,331.60"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="907.20,331.60 903.35,331.05 903.20,330.96"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="903.20,330.96 900.60,329.40 898.95,326.65 898.40,322.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="901.60,322.80 901.95,325.25 903.00,327.00 904.75,328.05 907.20,328.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="901.60,322.80 901.05,326.65 899.40,329.40 896.65,331.05 892.80,331.60"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="892.80,328.40 895.25,328.05 897.00,327.00 897.12,326.80"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="892.80,328.40 907.20,328.40"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="897.12,326.80 898.05,325.25 898.40,322.80"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="905.20,326.80 905.20,333.20" outlineShape="907.20,326.80 907.20,333.20 903.20,333.20 903.20,322.80 903.31,324.02 903.64,325.02 904.20,325.80 904.98,326.36 905.98,326.69"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="896.80,324.80 903.20,324.80" outlineShape="896.80,322.80 903.20,322.80 907.20,326.80 907.20,324.80 905.20,322.80 903.20,322.80 907.20,326.80 892.80,326.80 894.02,326.69 895.02,326.36 895.80,325.80 896.36,325.02 896.69,324.02"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="894.80,333.20 894.80,326.80" outlineShape="892.80,333.20 892.80,326.80 896.80,322.80 894.80,322.80 892.80,324.80 892.80,326.80 896.80,322.80 896.80,333.20"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="896.80,333.20 892.80,333.20 892.80,335.20 907.20,335.20 907.20,333.20 903.20,333.20"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="907.20,326.80 907.20,324.80 905.20,322.80 903.20,322.80 903.31,324.02 903.64,325.02 904.20,325.80 904.98,326.36 905.98,326.69"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="896.80,322.80 894.80,322.80 892.80,324.80 892.80,326.80 894.02,326.69 895.02,326.36 895.80,325.80 896.36,325.02 896.69,324.02"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="6.97" length="6.43" width="3.20" shape="1298.40,207.20 1297.94,204.75 1296.55,203.00 1295.00,202.30"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="14.70" width="3.50" shape="1298.40,207.20 1297.83,202.86 1296.58,200.00 1295.32,197.14 1294.75,192.80"/>
        <lane id=":D0_1_1" index="1" disallow="pedestrian bicycle" speed="15.28" length="14.70" width="3.50" shape="1298.40,207.20 1298.25,192.80"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" disallow="pedestrian" speed="8.38" length="4.81" width="3.20" shape="1298.40,207.20 1299.06,203.35 1299.59,202.62"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" disallow="pedestrian" speed="6.97" length="4.09" width="3.20" shape="1295.00,202.30 1294.24,201.95 1291.00,201.60"/>
    </edge>
    <edge id=":D0_14" function="internal">
        <lane id=":D0_14_0" index="0" disallow="pedestrian" speed="8.38" length="10.86" width="3.20" shape="1299.59,202.62 1301.05,200.60 1304.36,198.95 1309.00,198.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" disallow="pedestrian" speed="6.97" length="6.05" width="3.20" shape="1309.00,201.60 1305.76,201.95 1303.45,203.00 1303.29,203.20"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="1309.00,201.60 1291.00,201.60"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" disallow="pedestrian bicycle" speed="8.41" length="4.98" width="3.50" shape="1309.00,201.60 1304.30,201.05 1304.08,200.94"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" disallow="pedestrian" speed="6.97" length="4.47" width="3.20" shape="1303.29,203.20 1302.06,204.75 1301.60,207.20"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" disallow="pedestrian bicycle" speed="8.41" length="10.82" width="3.50" shape="1304.08,200.94 1300.94,199.40 1298.92,196.65 1298.25,192.80"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" disallow="pedestrian bicycle" speed="6.06" length="7.60" width="3.20" shape="1305.25,192.80 1305.48,195.25 1306.19,197.00 1307.36,198.05 1309.00,198.40"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="15.00" width="3.20" shape="1305.25,192.80 1304.68,197.14 1303.42,200.00 1302.17,202.86 1301.60,207.20"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" disallow="pedestrian bicycle" speed="8.44" length="4.02" width="3.20" shape="1301.75,192.80 1301.08,196.65 1301.01,196.74"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" disallow="pedestrian bicycle" speed="8.44" length="11.78" width="3.20" shape="1301.01,196.74 1299.06,199.40 1295.70,201.05 1291.00,201.60"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" disallow="pedestrian bicycle" speed="6.03" length="3.47" width="3.50" shape="1291.00,198.40 1292.64,198.05 1293.81,197.00 1293.89,196.80"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="1291.00,198.40 1309.00,198.40"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" disallow="pedestrian" speed="8.38" length="4.91" width="3.20" shape="1291.00,198.40 1295.64,198.95 1295.85,199.05"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" disallow="pedestrian bicycle" speed="6.03" length="4.13" width="3.50" shape="1293.89,196.80 1294.52,195.25 1294.75,192.80"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" disallow="pedestrian" speed="8.38" length="10.76" width="3.20" shape="1295.85,199.05 1298.95,200.60 1300.94,203.35 1301.60,207.20"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1303.20,205.20 1296.80,205.20" outlineShape="1303.30,207.20 1296.70,207.20 1296.64,205.98 1296.16,204.98 1295.35,204.20 1294.51,203.79 1296.80,203.20 1303.20,203.20 1305.49,203.79 1304.65,204.20 1303.84,204.98 1303.36,205.98"/>
    </edge>
    <edge id=":D0_c1" function="crossing" crossingEdges="D0E0 E0D0">
        <lane id=":D0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1307.00,196.80 1307.00,203.20" outlineShape="1309.00,196.70 1309.00,203.30 1307.23,203.31 1305.78,203.64 1305.00,204.03 1305.00,203.20 1305.00,196.80 1307.13,194.45 1307.22,195.02 1307.50,195.80 1307.89,196.36 1308.39,196.69"/>
    </edge>
    <edge id=":D0_c2" function="crossing" crossingEdges="D0T1300 T1300D0">
        <lane id=":D0_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="1293.00,194.80 1307.00,194.80" outlineShape="1292.90,192.80 1307.10,192.80 1309.00,196.80 1309.00,194.80 1307.00,192.80 1309.00,196.80 1291.00,196.80 1291.61,196.69 1292.11,196.36 1292.50,195.80 1292.78,195.02 1292.94,194.02"/>
    </edge>
    <edge id=":D0_c3" function="crossing" crossingEdges="D0C0 C0D0">
        <lane id=":D0_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1293.00,203.20 1293.00,196.80" outlineShape="1291.00,203.30 1291.00,196.70 1291.61,196.69 1292.11,196.36 1292.50,195.80 1292.78,195.02 1292.87,194.45 1295.00,196.80 1295.00,203.20 1295.00,204.03 1294.22,203.64 1292.77,203.31"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.20" width="4.00" shape="1291.00,203.20 1291.00,205.20 1294.80,207.20 1296.80,207.20 1296.64,205.98 1296.16,204.98 1295.35,204.20 1294.22,203.64 1292.77,203.31"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.20" width="4.00" shape="1303.20,207.20 1305.20,207.20 1309.00,205.20 1309.00,203.20 1307.23,203.31 1305.78,203.64 1304.65,204.20 1303.84,204.98 1303.36,205.98"/>
    </edge>
    <edge id=":D0_w2" function="walkingarea">
        <lane id=":D0_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="1309.00,196.80 1309.00,194.80 1307.00,192.80 1307.06,194.02 1307.22,195.02 1307.50,195.80 1307.89,196.36 1308.39,196.69"/>
    </edge>
    <edge id=":D0_w3" function="walkingarea">
        <lane id=":D0_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="1293.00,192.80 1291.00,194.80 1291.00,196.80 1291.61,196.69 1292.11,196.36 1292.50,195.80 1292.78,195.02 1292.94,194.02"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="1307.20,331.60 1292.80,331.60"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="1307.20,331.60 1303.35,331.05 1303.20,330.96"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="1303.20,330.96 1300.60,329.40 1298.95,326.65 1298.40,322.80"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="1301.60,322.80 1301.95,325.25 1303.00,327.00 1304.75,328.05 1307.20,328.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="1301.60,322.80 1301.05,326.65 1299.40,329.40 1296.65,331.05 1292.80,331.60"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1292.80,328.40 1295.25,328.05 1297.00,327.00 1297.12,326.80"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="1292.80,328.40 1307.20,328.40"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="1297.12,326.80 1298.05,325.25 1298.40,322.80"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1E1 E1D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1305.20,326.80 1305.20,333.20" outlineShape="1307.20,326.80 1307.20,333.20 1303.20,333.20 1303.20,322.80 1303.31,324.02 1303.64,325.02 1304.20,325.80 1304.98,326.36 1305.98,326.69"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1296.80,324.80 1303.20,324.80" outlineShape="1296.70,322.80 1303.30,322.80 1303.31,324.02 1303.64,325.02 1304.20,325.80 1304.98,326.36 1305.31,326.47 1303.20,326.80 1296.80,326.80 1294.69,326.47 1295.02,326.36 1295.80,325.80 1296.36,325.02 1296.69,324.02"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1294.80,333.20 1294.80,326.80" outlineShape="1292.80,333.20 1292.80,326.80 1296.80,322.80 1294.80,322.80 1292.80,324.80 1292.80,326.80 1296.80,322.80 1296.80,333.20"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="1296.80,333.20 1292.80,333.20 1292.80,335.20 1307.20,335.20 1307.20,333.20 1303.20,333.20"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1307.20,326.80 1307.20,324.80 1305.20,322.80 1303.20,322.80 1303.31,324.02 1303.64,325.02 1304.20,325.80 1304.98,326.36 1305.98,326.69"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1296.80,322.80 1294.80,322.80 1292.80,324.80 1292.80,326.80 1294.02,326.69 1295.02,326.36 1295.80,325.80 1296.36,325.02 1296.69,324.02"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="1698.40,207.20 1698.05,204.75 1697.00,203.00 1695.25,201.95 1692.80,201.60"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="1698.40,207.20 1698.95,203.35 1700.60,200.60 1703.35,198.95 1707.20,198.40"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1707.20,201.60 1704.75,201.95 1703.00,203.00 1702.88,203.20"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="1707.20,201.60 1692.80,201.60"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="1702.88,203.20 1701.95,204.75 1701.60,207.20"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="1692.80,198.40 1707.20,198.40"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="1692.80,198.40 1696.65,198.95 1696.80,199.04"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="1696.80,199.04 1699.40,200.60 1701.05,203.35 1701.60,207.20"/>
    </edge>
    <edge id=":E0_c0" function="crossing" crossingEdges="E0E1 E1E0">
        <lane id=":E0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1703.20,205.20 1696.80,205.20" outlineShape="1703.30,207.20 1696.70,207.20 1696.69,205.98 1696.36,204.98 1695.80,204.20 1695.02,203.64 1694.69,203.53 1696.80,203.20 1703.20,203.20 1705.31,203.53 1704.98,203.64 1704.20,204.20 1703.64,204.98 1703.31,205.98"/>
    </edge>
    <edge id=":E0_c1" function="crossing" crossingEdges="E0F0 F0E0">
        <lane id=":E0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1705.20,196.80 1705.20,203.20" outlineShape="1707.20,196.70 1707.20,203.30 1703.20,207.20 1705.20,207.20 1707.20,205.20 1707.20,203.20 1703.20,207.20 1703.20,196.80"/>
    </edge>
    <edge id=":E0_c2" function="crossing" crossingEdges="E0D0 D0E0">
        <lane id=":E0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1694.80,203.20 1694.80,196.80" outlineShape="1692.80,203.30 1692.80,196.70 1696.80,196.80 1696.80,207.20 1696.69,205.98 1696.36,204.98 1695.80,204.20 1695.02,203.64 1694.02,203.31"/>
    </edge>
    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1692.80,203.20 1692.80,205.20 1694.80,207.20 1696.80,207.20 1696.69,205.98 1696.36,204.98 1695.80,204.20 1695.02,203.64 1694.02,203.31"/>
    </edge>
    <edge id=":E0_w1" function="walkingarea">
        <lane id=":E0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1703.20,207.20 1705.20,207.20 1707.20,205.20 1707.20,203.20 1705.98,203.31 1704.98,203.64 1704.20,204.20 1703.64,204.98 1703.31,205.98"/>
    </edge>
    <edge id=":E0_w2" function="walkingarea">
        <lane id=":E0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="1703.20,196.80 1707.20,196.80 1707.20,194.80 1692.80,194.80 1692.80,196.80 1696.80,196.80"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="1707.20,331.60 1692.80,331.60"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="1707.20,331.60 1703.35,331.05 1703.20,330.96"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="1703.20,330.96 1700.60,329.40 1698.95,326.65 1698.40,322.80"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="1701.60,322.80 1701.95,325.25 1703.00,327.00 1704.75,328.05 1707.20,328.40"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="1701.60,322.80 1701.05,326.65 1699.40,329.40 1696.65,331.05 1692.80,331.60"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1692.80,328.40 1695.25,328.05 1697.00,327.00 1697.12,326.80"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="1692.80,328.40 1707.20,328.40"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="1697.12,326.80 1698.05,325.25 1698.40,322.80"/>
    </edge>
    <edge id=":E1_c0" function="crossing" crossingEdges="E1F1 F1E1">
        <lane id=":E1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1705.20,326.80 1705.20,333.20" outlineShape="1707.20,326.80 1707.20,333.20 1703.20,333.20 1703.20,322.80 1703.31,324.02 1703.64,325.02 1704.20,325.80 1704.98,326.36 1705.98,326.69"/>
    </edge>
    <edge id=":E1_c1" function="crossing" crossingEdges="E1E0 E0E1">
        <lane id=":E1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1696.80,324.80 1703.20,324.80" outlineShape="1696.70,322.80 1703.30,322.80 1703.31,324.02 1703.64,325.02 1704.20,325.80 1704.98,326.36 1705.31,326.47 1703.20,326.80 1696.80,326.80 1694.69,326.47 1695.02,326.36 1695.80,325.80 1696.36,325.02 1696.69,324.02"/>
    </edge>
    <edge id=":E1_c2" function="crossing" crossingEdges="E1D1 D1E1">
        <lane id=":E1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1694.80,333.20 1694.80,326.80" outlineShape="1692.80,333.20 1692.80,326.80 1696.80,322.80 1694.80,322.80 1692.80,324.80 1692.80,326.80 1696.80,322.80 1696.80,333.20"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="1696.80,333.20 1692.80,333.20 1692.80,335.20 1707.20,335.20 1707.20,333.20 1703.20,333.20"/>
    </edge>
    <edge id=":E1_w1" function="walkingarea">
        <lane id=":E1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1707.20,326.80 1707.20,324.80 1705.20,322.80 1703.20,322.80 1703.31,324.02 1703.64,325.02 1704.20,325.80 1704.98,326.36 1705.98,326.69"/>
    </edge>
    <edge id=":E1_w2" function="walkingarea">
        <lane id=":E1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1696.80,322.80 1694.80,322.80 1692.80,324.80 1692.80,326.80 1694.02,326.69 1695.02,326.36 1695.80,325.80 1696.36,325.02 1696.69,324.02"/>
    </edge>
    <edge id=":EB0_0" function="internal">
        <lane id=":EB0_0_0" index="0" disallow="pedestrian moped bicycle" speed="8.66" length="5.98" width="3.50" shape="-3.90,-4.59 -2.90,-3.98 -2.16,-3.65 -1.36,-3.52 -0.19,-3.50"/>
        <lane id=":EB0_0_1" index="1" disallow="pedestrian moped bicycle" speed="10.53" length="5.98" width="3.50" shape="-5.79,-1.65 -4.29,-0.72 -3.16,-0.23 -1.95,-0.04 -0.19,0.00"/>
        <lane id=":EB0_0_2" index="2" disallow="pedestrian moped bicycle" speed="12.11" length="5.98" width="3.50" shape="-5.79,-1.65 -4.10,0.03 -3.22,1.70 -2.22,2.99 -0.19,3.50"/>
    </edge>
    <edge id=":EB2600_0" function="internal">
        <lane id=":EB2600_0_0" index="0" disallow="pedestrian moped bicycle" speed="10.79" length="7.15" width="3.50" shape="2600.19,0.00 2601.66,-0.49 2602.22,-1.70 2602.69,-3.20 2603.90,-4.59"/>
        <lane id=":EB2600_0_1" index="1" disallow="pedestrian moped bicycle" speed="12.11" length="7.15" width="3.50" shape="2600.19,3.50 2602.22,2.99 2603.22,1.70 2604.10,0.03 2605.79,-1.65"/>
    </edge>
    <edge id=":EBN1300_0" function="internal">
        <lane id=":EBN1300_0_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="7.98" width="3.50" shape="1615.94,-3.50 1623.98,-3.50"/>
        <lane id=":EBN1300_0_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="7.98" width="3.50" shape="1616.00,0.00 1623.98,0.00"/>
        <lane id=":EBN1300_0_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="7.98" width="3.50" shape="1616.07,3.50 1623.98,3.50"/>
    </edge>
    <edge id=":EBN1300_3" function="internal">
        <lane id=":EBN1300_3_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="8.44" width="3.50" shape="1616.00,0.07 1623.98,0.00"/>
        <lane id=":EBN1300_3_1" index="1" disallow="pedestrian moped bicycle" speed="27.77" length="8.44" width="3.50" shape="1616.00,0.07 1618.47,0.57 1619.99,1.76 1621.51,2.95 1623.98,3.50"/>
    </edge>
    <edge id=":EBN2100_0" function="internal">
        <lane id=":EBN2100_0_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="7.98" width="3.50" shape="2415.94,-3.50 2423.98,-3.50"/>
        <lane id=":EBN2100_0_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="7.98" width="3.50" shape="2416.00,0.00 2423.98,0.00"/>
        <lane id=":EBN2100_0_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="7.98" width="3.50" shape="2416.07,3.50 2423.98,3.50"/>
    </edge>
    <edge id=":EBN2100_3" function="internal">
        <lane id=":EBN2100_3_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="8.44" width="3.50" shape="2416.00,0.07 2423.98,0.00"/>
        <lane id=":EBN2100_3_1" index="1" disallow="pedestrian moped bicycle" speed="27.77" length="8.44" width="3.50" shape="2416.00,0.07 2418.47,0.57 2419.99,1.76 2421.51,2.95 2423.98,3.50"/>
    </edge>
    <edge id=":EBN500_0" function="internal">
        <lane id=":EBN500_0_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="7.98" width="3.50" shape="815.94,-3.50 823.98,-3.50"/>
        <lane id=":EBN500_0_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="7.98" width="3.50" shape="816.00,0.00 823.98,0.00"/>
        <lane id=":EBN500_0_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="7.98" width="3.50" shape="816.07,3.50 823.98,3.50"/>
    </edge>
    <edge id=":EBN500_3" function="internal">
        <lane id=":EBN500_3_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="8.44" width="3.50" shape="816.00,0.07 823.98,0.00"/>
        <lane id=":EBN500_3_1" index="1" disallow="pedestrian moped bicycle" speed="27.77" length="8.44" width="3.50" shape="816.00,0.07 818.47,0.57 819.99,1.76 821.51,2.95 823.98,3.50"/>
    </edge>
    <edge id=":EBX1300_0" function="internal">
        <lane id=":EBX1300_0_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="8.10" width="3.50" shape="975.99,-3.50 984.15,-3.50"/>
        <lane id=":EBX1300_0_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="8.10" width="3.50" shape="975.99,0.00 984.08,0.00"/>
        <lane id=":EBX1300_0_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="8.10" width="3.50" shape="975.99,3.50 984.02,3.50"/>
    </edge>
    <edge id=":EBX1300_3" function="internal">
        <lane id=":EBX1300_3_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="9.01" width="3.50" shape="975.99,3.50 978.49,2.95 980.04,1.76 981.58,0.58 984.08,0.07"/>
    </edge>
    <edge id=":EBX2100_0" function="internal">
        <lane id=":EBX2100_0_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="8.10" width="3.50" shape="1775.99,-3.50 1784.15,-3.50"/>
        <lane id=":EBX2100_0_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="8.10" width="3.50" shape="1775.99,0.00 1784.08,0.00"/>
        <lane id=":EBX2100_0_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="8.10" width="3.50" shape="1775.99,3.50 1784.02,3.50"/>
    </edge>
    <edge id=":EBX2100_3" function="internal">
        <lane id=":EBX2100_3_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="9.01" width="3.50" shape="1775.99,3.50 1778.49,2.95 1780.04,1.76 1781.58,0.58 1784.08,0.07"/>
    </edge>
    <edge id=":EBX500_0" function="internal">
        <lane id=":EBX500_0_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="8.10" width="3.50" shape="175.99,-3.50 184.15,-3.50"/>
        <lane id=":EBX500_0_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="8.10" width="3.50" shape="175.99,0.00 184.08,0.00"/>
        <lane id=":EBX500_0_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="8.10" width="3.50" shape="175.99,3.50 184.02,3.50"/>
    </edge>
    <edge id=":EBX500_3" function="internal">
        <lane id=":EBX500_3_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="9.01" width="3.50" shape="175.99,3.50 178.49,2.95 180.04,1.76 181.58,0.58 184.08,0.07"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" disallow="pedestrian" speed="6.97" length="6.43" width="3.20" shape="2098.40,207.20 2097.94,204.75 2096.55,203.00 2095.00,202.30"/>
    </edge>
    <edge id=":F0_1" function="internal">
        <lane id=":F0_1_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="14.70" width="3.50" shape="2098.40,207.20 2097.83,202.86 2096.57,200.00 2095.32,197.14 2094.75,192.80"/>
        <lane id=":F0_1_1" index="1" disallow="pedestrian bicycle" speed="15.28" length="14.70" width="3.50" shape="2098.40,207.20 2098.25,192.80"/>
    </edge>
    <edge id=":F0_3" function="internal">
        <lane id=":F0_3_0" index="0" disallow="pedestrian" speed="8.38" length="4.81" width="3.20" shape="2098.40,207.20 2099.06,203.35 2099.59,202.62"/>
    </edge>
    <edge id=":F0_13" function="internal">
        <lane id=":F0_13_0" index="0" disallow="pedestrian" speed="6.97" length="4.09" width="3.20" shape="2095.00,202.30 2094.24,201.95 2091.00,201.60"/>
    </edge>
    <edge id=":F0_14" function="internal">
        <lane id=":F0_14_0" index="0" disallow="pedestrian" speed="8.38" length="10.86" width="3.20" shape="2099.59,202.62 2101.05,200.60 2104.36,198.95 2109.00,198.40"/>
    </edge>
    <edge id=":F0_4" function="internal">
        <lane id=":F0_4_0" index="0" disallow="pedestrian" speed="6.97" length="6.05" width="3.20" shape="2109.00,201.60 2105.76,201.95 2103.45,203.00 2103.29,203.20"/>
    </edge>
    <edge id=":F0_5" function="internal">
        <lane id=":F0_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="2109.00,201.60 2091.00,201.60"/>
    </edge>
    <edge id=":F0_6" function="internal">
        <lane id=":F0_6_0" index="0" disallow="pedestrian bicycle" speed="8.41" length="4.98" width="3.50" shape="2109.00,201.60 2104.30,201.05 2104.08,200.94"/>
    </edge>
    <edge id=":F0_15" function="internal">
        <lane id=":F0_15_0" index="0" disallow="pedestrian" speed="6.97" length="4.47" width="3.20" shape="2103.29,203.20 2102.06,204.75 2101.60,207.20"/>
    </edge>
    <edge id=":F0_16" function="internal">
        <lane id=":F0_16_0" index="0" disallow="pedestrian bicycle" speed="8.41" length="10.82" width="3.50" shape="2104.08,200.94 2100.94,199.40 2098.92,196.65 2098.25,192.80"/>
    </edge>
    <edge id=":F0_7" function="internal">
        <lane id=":F0_7_0" index="0" disallow="pedestrian bicycle" speed="6.06" length="7.60" width="3.20" shape="2105.25,192.80 2105.48,195.25 2106.19,197.00 2107.36,198.05 2109.00,198.40"/>
    </edge>
    <edge id=":F0_8" function="internal">
        <lane id=":F0_8_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="15.00" width="3.20" shape="2105.25,192.80 2104.68,197.14 2103.42,200.00 2102.17,202.86 2101.60,207.20"/>
    </edge>
    <edge id=":F0_9" function="internal">
        <lane id=":F0_9_0" index="0" disallow="pedestrian bicycle" speed="8.44" length="4.02" width="3.20" shape="2101.75,192.80 2101.08,196.65 2101.01,196.74"/>
    </edge>
    <edge id=":F0_17" function="internal">
        <lane id=":F0_17_0" index="0" disallow="pedestrian bicycle" speed="8.44" length="11.78" width="3.20" shape="2101.01,196.74 2099.06,199.40 2095.70,201.05 2091.00,201.60"/>
    </edge>
    <edge id=":F0_10" function="internal">
        <lane id=":F0_10_0" index="0" disallow="pedestrian bicycle" speed="6.03" length="3.47" width="3.50" shape="2091.00,198.40 2092.64,198.05 2093.81,197.00 2093.89,196.80"/>
    </edge>
    <edge id=":F0_11" function="internal">
        <lane id=":F0_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="2091.00,198.40 2109.00,198.40"/>
    </edge>
    <edge id=":F0_12" function="internal">
        <lane id=":F0_12_0" index="0" disallow="pedestrian" speed="8.38" length="4.91" width="3.20" shape="2091.00,198.40 2095.64,198.95 2095.85,199.05"/>
    </edge>
    <edge id=":F0_18" function="internal">
        <lane id=":F0_18_0" index="0" disallow="pedestrian bicycle" speed="6.03" length="4.13" width="3.50" shape="2093.89,196.80 2094.52,195.25 2094.75,192.80"/>
    </edge>
    <edge id=":F0_19" function="internal">
        <lane id=":F0_19_0" index="0" disallow="pedestrian" speed="8.38" length="10.76" width="3.20" shape="2095.85,199.05 2098.95,200.60 2100.94,203.35 2101.60,207.20"/>
    </edge>
    <edge id=":F0_c0" function="crossing" crossingEdges="F0F1 F1F0">
        <lane id=":F0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="2103.20,205.20 2096.80,205.20" outlineShape="2103.30,207.20 2096.70,207.20 2096.64,205.98 2096.16,204.98 2095.35,204.20 2094.51,203.79 2096.80,203.20 2103.20,203.20 2105.49,203.79 2104.65,204.20 2103.84,204.98 2103.36,205.98"/>
    </edge>
    <edge id=":F0_c1" function="crossing" crossingEdges="F0G0 G0F0">
        <lane id=":F0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="2107.00,196.80 2107.00,203.20" outlineShape="2109.00,196.70 2109.00,203.30 2107.23,203.31 2105.78,203.64 2105.00,204.03 2105.00,203.20 2105.00,196.80 2107.13,194.45 2107.22,195.02 2107.50,195.80 2107.89,196.36 2108.39,196.69"/>
    </edge>
    <edge id=":F0_c2" function="crossing" crossingEdges="F0T2100 T2100F0">
        <lane id=":F0_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="2093.00,194.80 2107.00,194.80" outlineShape="2092.90,192.80 2107.10,192.80 2109.00,196.80 2109.00,194.80 2107.00,192.80 2109.00,196.80 2091.00,196.80 2091.61,196.69 2092.11,196.36 2092.50,195.80 2092.78,195.02 2092.94,194.02"/>
    </edge>
    <edge id=":F0_c3" function="crossing" crossingEdges="F0E0 E0F0">
        <lane id=":F0_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="2093.00,203.20 2093.00,196.80" outlineShape="2091.00,203.30 2091.00,196.70 2091.61,196.69 2092.11,196.36 2092.50,195.80 2092.78,195.02 2092.87,194.45 2095.00,196.80 2095.00,203.20 2095.00,204.03 2094.22,203.64 2092.77,203.31"/>
    </edge>
    <edge id=":F0_w0" function="walkingarea">
        <lane id=":F0_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.20" width="4.00" shape="2091.00,203.20 2091.00,205.20 2094.80,207.20 2096.80,207.20 2096.64,205.98 2096.16,204.98 2095.35,204.20 2094.22,203.64 2092.77,203.31"/>
    </edge>
    <edge id=":F0_w1" function="walkingarea">
        <lane id=":F0_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.20" width="4.00" shape="2103.20,207.20 2105.20,207.20 2109.00,205.20 2109.00,203.20 2107.23,203.31 2105.78,203.64 2104.65,204.20 2103.84,204.98 2103.36,205.98"/>
    </edge>
    <edge id=":F0_w2" function="walkingarea">
        <lane id=":F0_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="2109.00,196.80 2109.00,194.80 2107.00,192.80 2107.06,194.02 2107.22,195.02 2107.50,195.80 2107.89,196.36 2108.39,196.69"/>
    </edge>
    <edge id=":F0_w3" function="walkingarea">
        <lane id=":F0_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="2093.00,192.80 2091.00,194.80 2091.00,196.80 2091.61,196.69 2092.11,196.36 2092.50,195.80 2092.78,195.02 2092.94,194.02"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="2107.20,331.60 2092.80,331.60"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="2107.20,331.60 2103.35,331.05 2103.20,330.96"/>
    </edge>
    <edge id=":F1_6" function="internal">
        <lane id=":F1_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="2103.20,330.96 2100.60,329.40 2098.95,326.65 2098.40,322.80"/>
    </edge>
    <edge id=":F1_2" function="internal">
        <lane id=":F1_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="2101.60,322.80 2101.95,325.25 2103.00,327.00 2104.75,328.05 2107.20,328.40"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="2101.60,322.80 2101.05,326.65 2099.40,329.40 2096.65,331.05 2092.80,331.60"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="2092.80,328.40 2095.25,328.05 2097.00,327.00 2097.12,326.80"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="2092.80,328.40 2107.20,328.40"/>
    </edge>
    <edge id=":F1_7" function="internal">
        <lane id=":F1_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="2097.12,326.80 2098.05,325.25 2098.40,322.80"/>
    </edge>
    <edge id=":F1_c0" function="crossing" crossingEdges="F1G1 G1F1">
        <lane id=":F1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="2105.20,326.80 2105.20,333.20" outlineShape="2107.20,326.80 2107.20,333.20 2103.20,333.20 2103.20,322.80 2103.31,324.02 2103.64,325.02 2104.20,325.80 2104.98,326.36 2105.98,326.69"/>
    </edge>
    <edge id=":F1_c1" function="crossing" crossingEdges="F1F0 F0F1">
        <lane id=":F1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="2096.80,324.80 2103.20,324.80" outlineShape="2096.70,322.80 2103.30,322.80 2107.20,326.80 2107.20,324.80 2105.20,322.80 2103.20,322.80 2107.20,326.80 2092.80,326.80 2094.02,326.69 2095.02,326.36 2095.80,325.80 2096.36,325.02 2096.69,324.02"/>
    </edge>
    <edge id=":F1_c2" function="crossing" crossingEdges="F1E1 E1F1">
        <lane id=":F1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="2094.80,333.20 2094.80,326.80" outlineShape="2092.80,333.20 2092.80,326.80 2096.80,322.80 2094.80,322.80 2092.80,324.80 2092.80,326.80 2096.80,322.80 2096.80,333.20"/>
    </edge>
    <edge id=":F1_w0" function="walkingarea">
        <lane id=":F1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="2096.80,333.20 2092.80,333.20 2092.80,335.20 2107.20,335.20 2107.20,333.20 2103.20,333.20"/>
    </edge>
    <edge id=":F1_w1" function="walkingarea">
        <lane id=":F1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="2107.20,326.80 2107.20,324.80 2105.20,322.80 2103.20,322.80 2103.31,324.02 2103.64,325.02 2104.20,325.80 2104.98,326.36 2105.98,326.69"/>
    </edge>
    <edge id=":F1_w2" function="walkingarea">
        <lane id=":F1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="2096.80,322.80 2094.80,322.80 2092.80,324.80 2092.80,326.80 2094.02,326.69 2095.02,326.36 2095.80,325.80 2096.36,325.02 2096.69,324.02"/>
    </edge>
    <edge id=":G0_0" function="internal">
        <lane id=":G0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="2498.40,205.20 2498.18,203.62 2497.50,202.50 2496.38,201.82 2494.80,201.60"/>
    </edge>
    <edge id=":G0_1" function="internal">
        <lane id=":G0_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="2494.80,198.40 2497.78,198.82 2499.90,200.10 2501.17,202.23 2501.60,205.20"/>
    </edge>
    <edge id=":G0_c0" function="crossing" crossingEdges="G0G1 G1G0">
        <lane id=":G0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="2503.20,203.20 2496.80,203.20" outlineShape="2503.30,205.20 2496.70,205.20 2494.80,203.20 2494.80,205.20 2496.70,205.20 2496.80,201.20 2503.20,201.20 2504.64,201.20 2504.04,199.42 2502.60,197.40 2500.58,195.96 2497.98,195.09 2494.80,194.80 2494.80,196.80 2497.37,197.03 2499.47,197.73 2501.10,198.90 2502.27,200.53 2502.97,202.63"/>
    </edge>
    <edge id=":G0_w0" function="walkingarea">
        <lane id=":G0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="2494.80,203.20 2494.80,205.20 2496.80,205.20 2496.74,204.59 2496.58,204.09 2496.30,203.70 2495.91,203.42 2495.41,203.26"/>
    </edge>
    <edge id=":G0_w1" function="walkingarea">
        <lane id=":G0_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="2503.20,205.20 2505.20,205.20 2504.91,202.02 2504.04,199.42 2502.60,197.40 2500.58,195.96 2497.98,195.09 2494.80,194.80 2494.80,196.80 2497.37,197.03 2499.47,197.73 2501.10,198.90 2502.27,200.53 2502.97,202.63"/>
    </edge>
    <edge id=":G1_0" function="internal">
        <lane id=":G1_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="2501.60,324.80 2501.18,327.78 2499.90,329.90 2497.77,331.18 2494.80,331.60"/>
    </edge>
    <edge id=":G1_1" function="internal">
        <lane id=":G1_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="2494.80,328.40 2496.38,328.18 2497.50,327.50 2498.18,326.38 2498.40,324.80"/>
    </edge>
    <edge id=":G1_c0" function="crossing" crossingEdges="G1G0 G0G1">
        <lane id=":G1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="2496.80,326.80 2503.20,326.80" outlineShape="2496.70,324.80 2503.30,324.80 2504.64,328.80 2504.91,327.98 2505.20,324.80 2503.20,324.80 2503.20,328.80 2496.80,328.80 2494.80,326.80 2495.41,326.74 2495.91,326.58 2496.30,326.30 2496.58,325.91 2496.74,325.41"/>
    </edge>
    <edge id=":G1_w0" function="walkingarea">
        <lane id=":G1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="2494.80,333.20 2494.80,335.20 2497.98,334.91 2500.58,334.04 2502.60,332.60 2504.04,330.58 2504.91,327.98 2505.20,324.80 2503.20,324.80 2502.97,327.37 2502.27,329.47 2501.10,331.10 2499.47,332.27 2497.37,332.97"/>
    </edge>
    <edge id=":G1_w1" function="walkingarea">
        <lane id=":G1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="2496.80,324.80 2494.80,324.80 2494.80,326.80 2495.41,326.74 2495.91,326.58 2496.30,326.30 2496.58,325.91 2496.74,325.41"/>
    </edge>
    <edge id=":T1300_0" function="internal">
        <lane id=":T1300_0_0" index="0" disallow="pedestrian moped bicycle" speed="16.85" length="9.43" width="3.50" shape="1294.75,106.42 1294.89,103.61 1295.05,101.63 1294.84,99.74 1293.85,97.19"/>
    </edge>
    <edge id=":T1300_1" function="internal">
        <lane id=":T1300_1_0" index="0" disallow="pedestrian moped bicycle" speed="15.36" length="5.18" width="3.50" shape="1298.25,106.42 1299.33,103.12 1300.79,102.25"/>
    </edge>
    <edge id=":T1300_8" function="internal">
        <lane id=":T1300_8_0" index="0" disallow="pedestrian moped bicycle" speed="15.36" length="7.99" width="3.50" shape="1300.79,102.25 1301.91,101.59 1305.00,100.44 1307.61,98.27"/>
    </edge>
    <edge id=":T1300_2" function="internal">
        <lane id=":T1300_2_0" index="0" disallow="pedestrian moped bicycle" speed="5.74" length="14.07" width="3.50" shape="1306.02,97.46 1303.86,102.21 1303.41,103.93 1304.65,102.62 1307.61,98.27"/>
    </edge>
    <edge id=":T1300_3" function="internal">
        <lane id=":T1300_3_0" index="0" disallow="pedestrian moped bicycle" speed="16.60" length="9.15" width="3.50" shape="1306.02,97.46 1305.08,99.94 1304.91,101.77 1305.10,103.69 1305.25,106.42"/>
    </edge>
    <edge id=":T1300_4" function="internal">
        <lane id=":T1300_4_0" index="0" disallow="pedestrian moped bicycle" speed="6.57" length="7.85" width="3.50" shape="1306.02,97.46 1303.62,99.48 1299.94,100.07 1298.98,99.87"/>
    </edge>
    <edge id=":T1300_9" function="internal">
        <lane id=":T1300_9_0" index="0" disallow="pedestrian moped bicycle" speed="6.57" length="5.97" width="3.50" shape="1298.98,99.87 1296.25,99.29 1293.85,97.19"/>
    </edge>
    <edge id=":T1300_5" function="internal">
        <lane id=":T1300_5_0" index="0" disallow="pedestrian moped bicycle" speed="5.78" length="14.29" width="3.50" shape="1292.31,98.14 1295.29,102.53 1296.54,103.83 1296.06,102.05 1293.85,97.19"/>
    </edge>
    <edge id=":T1300_6" function="internal">
        <lane id=":T1300_6_0" index="0" disallow="pedestrian moped bicycle" speed="8.25" length="19.89" width="3.50" shape="1292.31,98.14 1296.15,102.60 1299.98,104.10 1303.80,102.66 1307.61,98.27"/>
    </edge>
    <edge id=":T1300_7" function="internal">
        <lane id=":T1300_7_0" index="0" disallow="pedestrian moped bicycle" speed="15.44" length="13.31" width="3.50" shape="1292.31,98.14 1294.94,100.32 1298.05,101.50 1300.66,103.07 1301.75,106.42"/>
    </edge>
    <edge id=":T2100_0" function="internal">
        <lane id=":T2100_0_0" index="0" disallow="pedestrian moped bicycle" speed="16.85" length="9.43" width="3.50" shape="2094.75,106.42 2094.89,103.61 2095.05,101.63 2094.84,99.74 2093.85,97.19"/>
    </edge>
    <edge id=":T2100_1" function="internal">
        <lane id=":T2100_1_0" index="0" disallow="pedestrian moped bicycle" speed="15.36" length="5.18" width="3.50" shape="2098.25,106.42 2099.33,103.12 2100.79,102.25"/>
    </edge>
    <edge id=":T2100_8" function="internal">
        <lane id=":T2100_8_0" index="0" disallow="pedestrian moped bicycle" speed="15.36" length="7.99" width="3.50" shape="2100.79,102.25 2101.91,101.59 2105.00,100.44 2107.61,98.27"/>
    </edge>
    <edge id=":T2100_2" function="internal">
        <lane id=":T2100_2_0" index="0" disallow="pedestrian moped bicycle" speed="5.74" length="14.07" width="3.50" shape="2106.02,97.46 2103.86,102.21 2103.41,103.93 2104.65,102.62 2107.61,98.27"/>
    </edge>
    <edge id=":T2100_3" function="internal">
        <lane id=":T2100_3_0" index="0" disallow="pedestrian moped bicycle" speed="16.60" length="9.15" width="3.50" shape="2106.02,97.46 2105.08,99.94 2104.91,101.77 2105.10,103.69 2105.25,106.42"/>
    </edge>
    <edge id=":T2100_4" function="internal">
        <lane id=":T2100_4_0" index="0" disallow="pedestrian moped bicycle" speed="6.57" length="7.85" width="3.50" shape="2106.02,97.46 2103.62,99.48 2099.94,100.07 2098.98,99.87"/>
    </edge>
    <edge id=":T2100_9" function="internal">
        <lane id=":T2100_9_0" index="0" disallow="pedestrian moped bicycle" speed="6.57" length="5.97" width="3.50" shape="2098.98,99.87 2096.25,99.29 2093.85,97.19"/>
    </edge>
    <edge id=":T2100_5" function="internal">
        <lane id=":T2100_5_0" index="0" disallow="pedestrian moped bicycle" speed="5.78" length="14.29" width="3.50" shape="2092.31,98.14 2095.29,102.53 2096.54,103.83 2096.06,102.05 2093.85,97.19"/>
    </edge>
    <edge id=":T2100_6" function="internal">
        <lane id=":T2100_6_0" index="0" disallow="pedestrian moped bicycle" speed="8.25" length="19.89" width="3.50" shape="2092.31,98.14 2096.15,102.60 2099.98,104.10 2103.80,102.66 2107.61,98.27"/>
    </edge>
    <edge id=":T2100_7" function="internal">
        <lane id=":T2100_7_0" index="0" disallow="pedestrian moped bicycle" speed="15.44" length="13.31" width="3.50" shape="2092.31,98.14 2094.94,100.32 2098.05,101.50 2100.66,103.07 2101.75,106.42"/>
    </edge>
    <edge id=":T500_0" function="internal">
        <lane id=":T500_0_0" index="0" disallow="pedestrian moped bicycle" speed="16.85" length="9.43" width="3.50" shape="494.75,106.42 494.89,103.61 495.05,101.63 494.84,99.74 493.85,97.19"/>
    </edge>
    <edge id=":T500_1" function="internal">
        <lane id=":T500_1_0" index="0" disallow="pedestrian moped bicycle" speed="15.36" length="5.18" width="3.50" shape="498.25,106.42 499.33,103.12 500.79,102.25"/>
    </edge>
    <edge id=":T500_8" function="internal">
        <lane id=":T500_8_0" index="0" disallow="pedestrian moped bicycle" speed="15.36" length="7.99" width="3.50" shape="500.79,102.25 501.91,101.59 505.00,100.44 507.61,98.27"/>
    </edge>
    <edge id=":T500_2" function="internal">
        <lane id=":T500_2_0" index="0" disallow="pedestrian moped bicycle" speed="5.74" length="14.07" width="3.50" shape="506.02,97.46 503.86,102.21 503.41,103.93 504.65,102.62 507.61,98.27"/>
    </edge>
    <edge id=":T500_3" function="internal">
        <lane id=":T500_3_0" index="0" disallow="pedestrian moped bicycle" speed="16.60" length="9.15" width="3.50" shape="506.02,97.46 505.08,99.94 504.91,101.77 505.10,103.69 505.25,106.42"/>
    </edge>
    <edge id=":T500_4" function="internal">
        <lane id=":T500_4_0" index="0" disallow="pedestrian moped bicycle" speed="6.57" length="7.85" width="3.50" shape="506.02,97.46 503.62,99.48 499.94,100.07 498.98,99.87"/>
    </edge>
    <edge id=":T500_9" function="internal">
        <lane id=":T500_9_0" index="0" disallow="pedestrian moped bicycle" speed="6.57" length="5.97" width="3.50" shape="498.98,99.87 496.25,99.29 493.85,97.19"/>
    </edge>
    <edge id=":T500_5" function="internal">
        <lane id=":T500_5_0" index="0" disallow="pedestrian moped bicycle" speed="5.78" length="14.29" width="3.50" shape="492.31,98.14 495.29,102.53 496.54,103.83 496.06,102.05 493.85,97.19"/>
    </edge>
    <edge id=":T500_6" function="internal">
        <lane id=":T500_6_0" index="0" disallow="pedestrian moped bicycle" speed="8.25" length="19.89" width="3.50" shape="492.31,98.14 496.15,102.60 499.98,104.10 503.80,102.66 507.61,98.27"/>
    </edge>
    <edge id=":T500_7" function="internal">
        <lane id=":T500_7_0" index="0" disallow="pedestrian moped bicycle" speed="15.44" length="13.31" width="3.50" shape="492.31,98.14 494.94,100.32 498.05,101.50 500.66,103.07 501.75,106.42"/>
    </edge>
    <edge id=":WB0_0" function="internal">
        <lane id=":WB0_0_0" index="0" disallow="pedestrian moped bicycle" speed="10.79" length="7.15" width="3.50" shape="-0.19,14.00 -1.66,14.49 -2.22,15.70 -2.69,17.20 -3.90,18.59"/>
        <lane id=":WB0_0_1" index="1" disallow="pedestrian moped bicycle" speed="12.11" length="7.15" width="3.50" shape="-0.19,10.50 -2.22,11.01 -3.22,12.30 -4.10,13.97 -5.79,15.65"/>
    </edge>
    <edge id=":WB2600_0" function="internal">
        <lane id=":WB2600_0_0" index="0" disallow="pedestrian moped bicycle" speed="8.66" length="5.95" width="3.50" shape="2603.90,18.59 2602.90,17.98 2602.16,17.65 2601.36,17.52 2600.19,17.50"/>
        <lane id=":WB2600_0_1" index="1" disallow="pedestrian moped bicycle" speed="10.46" length="5.95" width="3.50" shape="2603.90,18.59 2600.19,14.00"/>
        <lane id=":WB2600_0_2" index="2" disallow="pedestrian moped bicycle" speed="12.11" length="5.95" width="3.50" shape="2605.79,15.65 2604.10,13.97 2603.22,12.30 2602.22,11.01 2600.19,10.50"/>
    </edge>
    <edge id=":WBN1300_0" function="internal">
        <lane id=":WBN1300_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="27.53" width="3.50" shape="1191.74,22.02 1187.40,20.80 1181.54,19.30 1174.02,18.03 1164.69,17.50"/>
    </edge>
    <edge id=":WBN1300_1" function="internal">
        <lane id=":WBN1300_1_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="27.23" width="3.50" shape="1191.92,17.50 1164.69,17.50"/>
        <lane id=":WBN1300_1_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="27.23" width="3.50" shape="1191.92,14.00 1164.69,14.00"/>
        <lane id=":WBN1300_1_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="27.23" width="3.50" shape="1191.92,10.50 1164.69,10.50"/>
    </edge>
    <edge id=":WBN2100_0" function="internal">
        <lane id=":WBN2100_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="27.53" width="3.50" shape="1991.74,22.02 1987.40,20.80 1981.54,19.30 1974.02,18.03 1964.69,17.50"/>
    </edge>
    <edge id=":WBN2100_1" function="internal">
        <lane id=":WBN2100_1_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="27.23" width="3.50" shape="1991.92,17.50 1964.69,17.50"/>
        <lane id=":WBN2100_1_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="27.23" width="3.50" shape="1991.92,14.00 1964.69,14.00"/>
        <lane id=":WBN2100_1_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="27.23" width="3.50" shape="1991.92,10.50 1964.69,10.50"/>
    </edge>
    <edge id=":WBN500_0" function="internal">
        <lane id=":WBN500_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="27.53" width="3.50" shape="391.74,22.02 387.40,20.80 381.54,19.30 374.02,18.03 364.69,17.50"/>
    </edge>
    <edge id=":WBN500_1" function="internal">
        <lane id=":WBN500_1_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="27.23" width="3.50" shape="391.92,17.50 364.69,17.50"/>
        <lane id=":WBN500_1_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="27.23" width="3.50" shape="391.92,14.00 364.69,14.00"/>
        <lane id=":WBN500_1_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="27.23" width="3.50" shape="391.92,10.50 364.69,10.50"/>
    </edge>
    <edge id=":WBX1300_0" function="internal">
        <lane id=":WBX1300_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="8.91" width="3.50" shape="1484.00,17.50 1481.53,16.95 1480.00,15.76 1478.47,14.59 1476.00,14.12"/>
    </edge>
    <edge id=":WBX1300_1" function="internal">
        <lane id=":WBX1300_1_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="8.00" width="3.50" shape="1484.00,17.50 1476.00,17.50"/>
        <lane id=":WBX1300_1_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="8.00" width="3.50" shape="1484.00,14.00 1476.00,14.00"/>
        <lane id=":WBX1300_1_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="8.00" width="3.50" shape="1484.00,10.50 1476.00,10.50"/>
    </edge>
    <edge id=":WBX2100_0" function="internal">
        <lane id=":WBX2100_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="8.91" width="3.50" shape="2284.00,17.50 2281.53,16.95 2280.00,15.76 2278.47,14.59 2276.00,14.12"/>
    </edge>
    <edge id=":WBX2100_1" function="internal">
        <lane id=":WBX2100_1_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="8.00" width="3.50" shape="2284.00,17.50 2276.00,17.50"/>
        <lane id=":WBX2100_1_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="8.00" width="3.50" shape="2284.00,14.00 2276.00,14.00"/>
        <lane id=":WBX2100_1_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="8.00" width="3.50" shape="2284.00,10.50 2276.00,10.50"/>
    </edge>
    <edge id=":WBX500_0" function="internal">
        <lane id=":WBX500_0_0" index="0" disallow="pedestrian moped bicycle" speed="27.77" length="8.91" width="3.50" shape="684.00,17.50 681.53,16.95 680.00,15.76 678.47,14.59 676.00,14.12"/>
    </edge>
    <edge id=":WBX500_1" function="internal">
        <lane id=":WBX500_1_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="8.00" width="3.50" shape="684.00,17.50 676.00,17.50"/>
        <lane id=":WBX500_1_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="8.00" width="3.50" shape="684.00,14.00 676.00,14.00"/>
        <lane id=":WBX500_1_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="8.00" width="3.50" shape="684.00,10.50 676.00,10.50"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="3" type="local">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="119.60" width="2.00" shape="104.20,205.20 104.20,324.80"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="119.60" width="3.20" shape="101.60,205.20 101.60,324.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="3" type="local">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="385.80" width="2.00" shape="105.20,195.80 491.00,195.80"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="385.80" width="3.20" shape="105.20,198.40 491.00,198.40"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="3" type="local">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="119.60" width="2.00" shape="95.80,324.80 95.80,205.20"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="119.60" width="3.20" shape="98.40,324.80 98.40,205.20"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="3" type="local">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="387.60" width="2.00" shape="105.20,325.80 492.80,325.80"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="387.60" width="3.20" shape="105.20,328.40 492.80,328.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="3" type="local">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="385.80" width="2.00" shape="491.00,204.20 105.20,204.20"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="385.80" width="3.20" shape="491.00,201.60 105.20,201.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="3" type="local">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="504.20,207.20 504.20,322.80"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="501.60,207.20 501.60,322.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="3" type="local">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="383.80" width="2.00" shape="509.00,195.80 892.80,195.80"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="383.80" width="3.20" shape="509.00,198.40 892.80,198.40"/>
    </edge>
    <edge id="B0T500" from="B0" to="T500" priority="4" type="connector">
        <lane id="B0T500_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="494.75,192.80 494.75,106.42"/>
        <lane id="B0T500_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="498.25,192.80 498.25,106.42"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="3" type="local">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="387.60" width="2.00" shape="492.80,334.20 105.20,334.20"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="387.60" width="3.20" shape="492.80,331.60 105.20,331.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="3" type="local">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="495.80,322.80 495.80,207.20"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="498.40,322.80 498.40,207.20"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="3" type="local">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="385.60" width="2.00" shape="507.20,325.80 892.80,325.80"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="385.60" width="3.20" shape="507.20,328.40 892.80,328.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="3" type="local">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="383.80" width="2.00" shape="892.80,204.20 509.00,204.20"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="383.80" width="3.20" shape="892.80,201.60 509.00,201.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="3" type="local">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="904.20,207.20 904.20,322.80"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="901.60,207.20 901.60,322.80"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="3" type="local">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="383.80" width="2.00" shape="907.20,195.80 1291.00,195.80"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="383.80" width="3.20" shape="907.20,198.40 1291.00,198.40"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="3" type="local">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="385.60" width="2.00" shape="892.80,334.20 507.20,334.20"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="385.60" width="3.20" shape="892.80,331.60 507.20,331.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="3" type="local">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="895.80,322.80 895.80,207.20"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="898.40,322.80 898.40,207.20"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="3" type="local">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="385.60" width="2.00" shape="907.20,325.80 1292.80,325.80"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="385.60" width="3.20" shape="907.20,328.40 1292.80,328.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="3" type="local">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="383.80" width="2.00" shape="1291.00,204.20 907.20,204.20"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="383.80" width="3.20" shape="1291.00,201.60 907.20,201.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="3" type="local">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="1304.20,207.20 1304.20,322.80"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="1301.60,207.20 1301.60,322.80"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="3" type="local">
        <lane id="D0E0_0" index="0" allow="pedestrian" speed="13.89" length="383.80" width="2.00" shape="1309.00,195.80 1692.80,195.80"/>
        <lane id="D0E0_1" index="1" disallow="pedestrian" speed="13.89" length="383.80" width="3.20" shape="1309.00,198.40 1692.80,198.40"/>
    </edge>
    <edge id="D0T1300" from="D0" to="T1300" priority="4" type="connector">
        <lane id="D0T1300_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="1294.75,192.80 1294.75,106.42"/>
        <lane id="D0T1300_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="1298.25,192.80 1298.25,106.42"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="3" type="local">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="385.60" width="2.00" shape="1292.80,334.20 907.20,334.20"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="385.60" width="3.20" shape="1292.80,331.60 907.20,331.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="3" type="local">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="1295.80,322.80 1295.80,207.20"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="1298.40,322.80 1298.40,207.20"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="3" type="local">
        <lane id="D1E1_0" index="0" allow="pedestrian" speed="13.89" length="385.60" width="2.00" shape="1307.20,325.80 1692.80,325.80"/>
        <lane id="D1E1_1" index="1" disallow="pedestrian" speed="13.89" length="385.60" width="3.20" shape="1307.20,328.40 1692.80,328.40"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="3" type="local">
        <lane id="E0D0_0" index="0" allow="pedestrian" speed="13.89" length="383.80" width="2.00" shape="1692.80,204.20 1309.00,204.20"/>
        <lane id="E0D0_1" index="1" disallow="pedestrian" speed="13.89" length="383.80" width="3.20" shape="1692.80,201.60 1309.00,201.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="3" type="local">
        <lane id="E0E1_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="1704.20,207.20 1704.20,322.80"/>
        <lane id="E0E1_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="1701.60,207.20 1701.60,322.80"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="3" type="local">
        <lane id="E0F0_0" index="0" allow="pedestrian" speed="13.89" length="383.80" width="2.00" shape="1707.20,195.80 2091.00,195.80"/>
        <lane id="E0F0_1" index="1" disallow="pedestrian" speed="13.89" length="383.80" width="3.20" shape="1707.20,198.40 2091.00,198.40"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="3" type="local">
        <lane id="E1D1_0" index="0" allow="pedestrian" speed="13.89" length="385.60" width="2.00" shape="1692.80,334.20 1307.20,334.20"/>
        <lane id="E1D1_1" index="1" disallow="pedestrian" speed="13.89" length="385.60" width="3.20" shape="1692.80,331.60 1307.20,331.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="3" type="local">
        <lane id="E1E0_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="1695.80,322.80 1695.80,207.20"/>
        <lane id="E1E0_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="1698.40,322.80 1698.40,207.20"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="3" type="local">
        <lane id="E1F1_0" index="0" allow="pedestrian" speed="13.89" length="385.60" width="2.00" shape="1707.20,325.80 2092.80,325.80"/>
        <lane id="E1F1_1" index="1" disallow="pedestrian" speed="13.89" length="385.60" width="3.20" shape="1707.20,328.40 2092.80,328.40"/>
    </edge>
    <edge id="EB0EBX500" from="EB0" to="EBX500" priority="10" type="motorway3" spreadType="center">
        <lane id="EB0EBX500_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="176.18" width="3.50" shape="-0.19,-3.50 175.99,-3.50"/>
        <lane id="EB0EBX500_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="176.18" width="3.50" shape="-0.19,0.00 175.99,0.00"/>
        <lane id="EB0EBX500_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="176.18" width="3.50" shape="-0.19,3.50 175.99,3.50"/>
    </edge>
    <edge id="EB2600WB2600" from="EB2600" to="WB2600" priority="9" type="turnloop" spreadType="center" shape="2600.00,0.00 2617.97,-11.57 2634.38,-19.97 2649.22,-25.48 2662.50,-28.41 2674.22,-29.02 2684.38,-27.62 2692.97,-24.50 2700.00,-19.93 2705.47,-14.20 2709.37,-7.62 2711.72,-0.45 2712.50,7.00 2711.72,14.45 2709.38,21.62 2705.47,28.20 2700.00,33.93 2692.97,38.50 2684.38,41.62 2674.22,43.02 2662.50,42.41 2649.22,39.48 2634.38,33.97 2617.97,25.57 2600.00,14.00">
        <lane id="EB2600WB2600_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="267.20" width="3.50" shape="2603.90,-4.59 2617.10,-13.09 2633.67,-21.57 2648.72,-27.16 2662.26,-30.15 2674.29,-30.78 2684.80,-29.33 2693.76,-26.08 2701.12,-21.29 2706.87,-15.26 2710.97,-8.35 2713.44,-0.82 2714.26,7.00 2713.44,14.82 2710.98,22.35 2706.87,29.26 2701.12,35.29 2693.76,40.08 2684.80,43.33 2674.29,44.78 2662.26,44.15 2648.72,41.16 2633.67,35.57 2617.10,27.09 2603.90,18.59"/>
        <lane id="EB2600WB2600_1" index="1" disallow="pedestrian moped bicycle" speed="16.67" length="267.20" width="3.50" shape="2605.79,-1.65 2618.84,-10.05 2635.09,-18.37 2649.72,-23.80 2662.74,-26.67 2674.15,-27.26 2683.96,-25.91 2692.18,-22.92 2698.88,-18.57 2704.07,-13.14 2707.77,-6.89 2710.00,-0.08 2710.74,7.00 2710.00,14.08 2707.78,20.89 2704.07,27.14 2698.88,32.57 2692.18,36.92 2683.96,39.91 2674.15,41.26 2662.74,40.67 2649.72,37.80 2635.09,32.37 2618.84,24.05 2605.79,15.65"/>
    </edge>
    <edge id="EBN1300EBX2100" from="EBN1300" to="EBX2100" priority="10" type="motorway3" spreadType="center">
        <lane id="EBN1300EBX2100_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="152.01" width="3.50" acceleration="1" shape="1623.98,-3.50 1775.99,-3.50"/>
        <lane id="EBN1300EBX2100_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="152.01" width="3.50" acceleration="1" shape="1623.98,0.00 1775.99,0.00"/>
        <lane id="EBN1300EBX2100_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="152.01" width="3.50" shape="1623.98,3.50 1775.99,3.50"/>
    </edge>
    <edge id="EBN2100EB2600" from="EBN2100" to="EB2600" priority="10" type="motorway3" spreadType="center">
        <lane id="EBN2100EB2600_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="176.21" width="3.50" acceleration="1" shape="2423.98,-3.50 2600.19,-3.50"/>
        <lane id="EBN2100EB2600_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="176.21" width="3.50" acceleration="1" shape="2423.98,0.00 2600.19,0.00"/>
        <lane id="EBN2100EB2600_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="176.21" width="3.50" shape="2423.98,3.50 2600.19,3.50"/>
    </edge>
    <edge id="EBN500EBX1300" from="EBN500" to="EBX1300" priority="10" type="motorway3" spreadType="center">
        <lane id="EBN500EBX1300_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="152.01" width="3.50" acceleration="1" shape="823.98,-3.50 975.99,-3.50"/>
        <lane id="EBN500EBX1300_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="152.01" width="3.50" acceleration="1" shape="823.98,0.00 975.99,0.00"/>
        <lane id="EBN500EBX1300_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="152.01" width="3.50" shape="823.98,3.50 975.99,3.50"/>
    </edge>
    <edge id="EBX1300EBN1300" from="EBX1300" to="EBN1300" priority="10" type="motorway3" spreadType="center">
        <lane id="EBX1300EBN1300_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="631.92" width="3.50" shape="984.15,-3.50 1615.94,-3.50"/>
        <lane id="EBX1300EBN1300_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="631.92" width="3.50" shape="984.08,0.00 1616.00,0.00"/>
        <lane id="EBX1300EBN1300_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="631.92" width="3.50" shape="984.02,3.50 1616.07,3.50"/>
    </edge>
    <edge id="EBX1300T1300" from="EBX1300" to="T1300" priority="8" type="ramp" spreadType="center" shape="980.00,0.00 1021.94,0.76 1061.11,3.06 1097.50,6.88 1131.11,12.22 1161.94,19.10 1190.00,27.50 1215.28,37.43 1237.78,48.89 1257.50,61.88 1274.44,76.39 1288.61,92.43 1300.00,110.00">
        <lane id="EBX1300T1300_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="335.14" width="3.50" shape="984.08,0.07 1021.94,0.76 1061.11,3.06 1097.50,6.88 1131.11,12.22 1161.94,19.10 1190.00,27.50 1215.28,37.43 1237.78,48.89 1257.50,61.88 1274.44,76.39 1288.61,92.43 1292.31,98.14"/>
    </edge>
    <edge id="EBX2100EBN2100" from="EBX2100" to="EBN2100" priority="10" type="motorway3" spreadType="center">
        <lane id="EBX2100EBN2100_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="631.92" width="3.50" shape="1784.15,-3.50 2415.94,-3.50"/>
        <lane id="EBX2100EBN2100_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="631.92" width="3.50" shape="1784.08,0.00 2416.00,0.00"/>
        <lane id="EBX2100EBN2100_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="631.92" width="3.50" shape="1784.02,3.50 2416.07,3.50"/>
    </edge>
    <edge id="EBX2100T2100" from="EBX2100" to="T2100" priority="8" type="ramp" spreadType="center" shape="1780.00,0.00 1821.94,0.76 1861.11,3.06 1897.50,6.88 1931.11,12.22 1961.94,19.10 1990.00,27.50 2015.28,37.43 2037.78,48.89 2057.50,61.88 2074.44,76.39 2088.61,92.43 2100.00,110.00">
        <lane id="EBX2100T2100_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="335.14" width="3.50" shape="1784.08,0.07 1821.94,0.76 1861.11,3.06 1897.50,6.88 1931.11,12.22 1961.94,19.10 1990.00,27.50 2015.28,37.43 2037.78,48.89 2057.50,61.88 2074.44,76.39 2088.61,92.43 2092.31,98.14"/>
    </edge>
    <edge id="EBX500EBN500" from="EBX500" to="EBN500" priority="10" type="motorway3" spreadType="center">
        <lane id="EBX500EBN500_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="631.92" width="3.50" shape="184.15,-3.50 815.94,-3.50"/>
        <lane id="EBX500EBN500_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="631.92" width="3.50" shape="184.08,0.00 816.00,0.00"/>
        <lane id="EBX500EBN500_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="631.92" width="3.50" shape="184.02,3.50 816.07,3.50"/>
    </edge>
    <edge id="EBX500T500" from="EBX500" to="T500" priority="8" type="ramp" spreadType="center" shape="180.00,0.00 221.94,0.76 261.11,3.06 297.50,6.88 331.11,12.22 361.94,19.10 390.00,27.50 415.28,37.43 437.78,48.89 457.50,61.88 474.44,76.39 488.61,92.43 500.00,110.00">
        <lane id="EBX500T500_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="335.14" width="3.50" shape="184.08,0.07 221.94,0.76 261.11,3.06 297.50,6.88 331.11,12.22 361.94,19.10 390.00,27.50 415.28,37.43 437.78,48.89 457.50,61.88 474.44,76.39 488.61,92.43 492.31,98.14"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="3" type="local">
        <lane id="F0E0_0" index="0" allow="pedestrian" speed="13.89" length="383.80" width="2.00" shape="2091.00,204.20 1707.20,204.20"/>
        <lane id="F0E0_1" index="1" disallow="pedestrian" speed="13.89" length="383.80" width="3.20" shape="2091.00,201.60 1707.20,201.60"/>
    </edge>
    <edge id="F0F1" from="F0" to="F1" priority="3" type="local">
        <lane id="F0F1_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="2104.20,207.20 2104.20,322.80"/>
        <lane id="F0F1_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="2101.60,207.20 2101.60,322.80"/>
    </edge>
    <edge id="F0G0" from="F0" to="G0" priority="3" type="local">
        <lane id="F0G0_0" index="0" allow="pedestrian" speed="13.89" length="385.80" width="2.00" shape="2109.00,195.80 2494.80,195.80"/>
        <lane id="F0G0_1" index="1" disallow="pedestrian" speed="13.89" length="385.80" width="3.20" shape="2109.00,198.40 2494.80,198.40"/>
    </edge>
    <edge id="F0T2100" from="F0" to="T2100" priority="4" type="connector">
        <lane id="F0T2100_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="2094.75,192.80 2094.75,106.42"/>
        <lane id="F0T2100_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="2098.25,192.80 2098.25,106.42"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="3" type="local">
        <lane id="F1E1_0" index="0" allow="pedestrian" speed="13.89" length="385.60" width="2.00" shape="2092.80,334.20 1707.20,334.20"/>
        <lane id="F1E1_1" index="1" disallow="pedestrian" speed="13.89" length="385.60" width="3.20" shape="2092.80,331.60 1707.20,331.60"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="3" type="local">
        <lane id="F1F0_0" index="0" allow="pedestrian" speed="13.89" length="115.60" width="2.00" shape="2095.80,322.80 2095.80,207.20"/>
        <lane id="F1F0_1" index="1" disallow="pedestrian" speed="13.89" length="115.60" width="3.20" shape="2098.40,322.80 2098.40,207.20"/>
    </edge>
    <edge id="F1G1" from="F1" to="G1" priority="3" type="local">
        <lane id="F1G1_0" index="0" allow="pedestrian" speed="13.89" length="387.60" width="2.00" shape="2107.20,325.80 2494.80,325.80"/>
        <lane id="F1G1_1" index="1" disallow="pedestrian" speed="13.89" length="387.60" width="3.20" shape="2107.20,328.40 2494.80,328.40"/>
    </edge>
    <edge id="G0F0" from="G0" to="F0" priority="3" type="local">
        <lane id="G0F0_0" index="0" allow="pedestrian" speed="13.89" length="385.80" width="2.00" shape="2494.80,204.20 2109.00,204.20"/>
        <lane id="G0F0_1" index="1" disallow="pedestrian" speed="13.89" length="385.80" width="3.20" shape="2494.80,201.60 2109.00,201.60"/>
    </edge>
    <edge id="G0G1" from="G0" to="G1" priority="3" type="local">
        <lane id="G0G1_0" index="0" allow="pedestrian" speed="13.89" length="119.60" width="2.00" shape="2504.20,205.20 2504.20,324.80"/>
        <lane id="G0G1_1" index="1" disallow="pedestrian" speed="13.89" length="119.60" width="3.20" shape="2501.60,205.20 2501.60,324.80"/>
    </edge>
    <edge id="G1F1" from="G1" to="F1" priority="3" type="local">
        <lane id="G1F1_0" index="0" allow="pedestrian" speed="13.89" length="387.60" width="2.00" shape="2494.80,334.20 2107.20,334.20"/>
        <lane id="G1F1_1" index="1" disallow="pedestrian" speed="13.89" length="387.60" width="3.20" shape="2494.80,331.60 2107.20,331.60"/>
    </edge>
    <edge id="G1G0" from="G1" to="G0" priority="3" type="local">
        <lane id="G1G0_0" index="0" allow="pedestrian" speed="13.89" length="119.60" width="2.00" shape="2495.80,324.80 2495.80,205.20"/>
        <lane id="G1G0_1" index="1" disallow="pedestrian" speed="13.89" length="119.60" width="3.20" shape="2498.40,324.80 2498.40,205.20"/>
    </edge>
    <edge id="T1300D0" from="T1300" to="D0" priority="4" type="connector">
        <lane id="T1300D0_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="1305.25,106.42 1305.25,192.80"/>
        <lane id="T1300D0_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="1301.75,106.42 1301.75,192.80"/>
    </edge>
    <edge id="T1300EBN1300" from="T1300" to="EBN1300" priority="8" type="ramp" spreadType="center" shape="1300.00,110.00 1311.39,92.43 1325.56,76.39 1342.50,61.88 1362.22,48.89 1384.72,37.43 1410.00,27.50 1438.06,19.10 1468.89,12.22 1502.50,6.88 1538.89,3.06 1578.06,0.76 1620.00,0.00">
        <lane id="T1300EBN1300_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="335.38" width="3.50" shape="1307.61,98.27 1311.39,92.43 1325.56,76.39 1342.50,61.88 1362.22,48.89 1384.72,37.43 1410.00,27.50 1438.06,19.10 1468.89,12.22 1502.50,6.88 1538.89,3.06 1578.06,0.76 1616.00,0.07"/>
    </edge>
    <edge id="T1300WBN1300" from="T1300" to="WBN1300" priority="8" type="ramp" spreadType="center" shape="1300.00,110.00 1292.64,94.67 1283.89,80.67 1273.75,68.00 1262.22,56.67 1249.31,46.67 1235.00,38.00 1219.31,30.67 1202.22,24.67 1183.75,20.00 1163.89,16.67 1142.64,14.67 1120.00,14.00">
        <lane id="T1300WBN1300_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="131.00" width="3.50" shape="1293.85,97.19 1292.64,94.67 1283.89,80.67 1273.75,68.00 1262.22,56.67 1249.31,46.67 1235.00,38.00 1219.31,30.67 1202.22,24.67 1191.74,22.02"/>
    </edge>
    <edge id="T2100EBN2100" from="T2100" to="EBN2100" priority="8" type="ramp" spreadType="center" shape="2100.00,110.00 2111.39,92.43 2125.56,76.39 2142.50,61.88 2162.22,48.89 2184.72,37.43 2210.00,27.50 2238.06,19.10 2268.89,12.22 2302.50,6.88 2338.89,3.06 2378.06,0.76 2420.00,0.00">
        <lane id="T2100EBN2100_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="335.38" width="3.50" shape="2107.61,98.27 2111.39,92.43 2125.56,76.39 2142.50,61.88 2162.22,48.89 2184.72,37.43 2210.00,27.50 2238.06,19.10 2268.89,12.22 2302.50,6.88 2338.89,3.06 2378.06,0.76 2416.00,0.07"/>
    </edge>
    <edge id="T2100F0" from="T2100" to="F0" priority="4" type="connector">
        <lane id="T2100F0_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="2105.25,106.42 2105.25,192.80"/>
        <lane id="T2100F0_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="2101.75,106.42 2101.75,192.80"/>
    </edge>
    <edge id="T2100WBN2100" from="T2100" to="WBN2100" priority="8" type="ramp" spreadType="center" shape="2100.00,110.00 2092.64,94.67 2083.89,80.67 2073.75,68.00 2062.22,56.67 2049.31,46.67 2035.00,38.00 2019.31,30.67 2002.22,24.67 1983.75,20.00 1963.89,16.67 1942.64,14.67 1920.00,14.00">
        <lane id="T2100WBN2100_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="131.00" width="3.50" shape="2093.85,97.19 2092.64,94.67 2083.89,80.67 2073.75,68.00 2062.22,56.67 2049.31,46.67 2035.00,38.00 2019.31,30.67 2002.22,24.67 1991.74,22.02"/>
    </edge>
    <edge id="T500B0" from="T500" to="B0" priority="4" type="connector">
        <lane id="T500B0_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="505.25,106.42 505.25,192.80"/>
        <lane id="T500B0_1" index="1" disallow="pedestrian bicycle" speed="16.67" length="86.38" width="3.50" shape="501.75,106.42 501.75,192.80"/>
    </edge>
    <edge id="T500EBN500" from="T500" to="EBN500" priority="8" type="ramp" spreadType="center" shape="500.00,110.00 511.39,92.43 525.56,76.39 542.50,61.88 562.22,48.89 584.72,37.43 610.00,27.50 638.06,19.10 668.89,12.22 702.50,6.88 738.89,3.06 778.06,0.76 820.00,0.00">
        <lane id="T500EBN500_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="335.38" width="3.50" shape="507.61,98.27 511.39,92.43 525.56,76.39 542.50,61.88 562.22,48.89 584.72,37.43 610.00,27.50 638.06,19.10 668.89,12.22 702.50,6.88 738.89,3.06 778.06,0.76 816.00,0.07"/>
    </edge>
    <edge id="T500WBN500" from="T500" to="WBN500" priority="8" type="ramp" spreadType="center" shape="500.00,110.00 492.64,94.67 483.89,80.67 473.75,68.00 462.22,56.67 449.31,46.67 435.00,38.00 419.31,30.67 402.22,24.67 383.75,20.00 363.89,16.67 342.64,14.67 320.00,14.00">
        <lane id="T500WBN500_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="131.00" width="3.50" shape="493.85,97.19 492.64,94.67 483.89,80.67 473.75,68.00 462.22,56.67 449.31,46.67 435.00,38.00 419.31,30.67 402.22,24.67 391.74,22.02"/>
    </edge>
    <edge id="WB0EB0" from="WB0" to="EB0" priority="9" type="turnloop" spreadType="center" shape="0.00,14.00 -17.97,25.57 -34.38,33.97 -49.22,39.48 -62.50,42.41 -74.22,43.02 -84.38,41.62 -92.97,38.50 -100.00,33.93 -105.47,28.20 -109.37,21.62 -111.72,14.45 -112.50,7.00 -111.72,-0.45 -109.38,-7.62 -105.47,-14.20 -100.00,-19.93 -92.97,-24.50 -84.38,-27.62 -74.22,-29.02 -62.50,-28.41 -49.22,-25.48 -34.38,-19.97 -17.97,-11.57 0.00,0.00">
        <lane id="WB0EB0_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="267.20" width="3.50" shape="-3.90,18.59 -17.10,27.09 -33.67,35.57 -48.72,41.16 -62.26,44.15 -74.29,44.78 -84.80,43.33 -93.76,40.08 -101.12,35.29 -106.87,29.26 -110.97,22.35 -113.44,14.82 -114.26,7.00 -113.44,-0.82 -110.98,-8.35 -106.87,-15.26 -101.12,-21.29 -93.76,-26.08 -84.80,-29.33 -74.29,-30.78 -62.26,-30.15 -48.72,-27.16 -33.67,-21.57 -17.10,-13.09 -3.90,-4.59"/>
        <lane id="WB0EB0_1" index="1" disallow="pedestrian moped bicycle" speed="16.67" length="267.20" width="3.50" shape="-5.79,15.65 -18.84,24.05 -35.09,32.37 -49.72,37.80 -62.74,40.67 -74.15,41.26 -83.96,39.91 -92.18,36.92 -98.88,32.57 -104.07,27.14 -107.77,20.89 -110.00,14.08 -110.74,7.00 -110.00,-0.08 -107.78,-6.89 -104.07,-13.14 -98.88,-18.57 -92.18,-22.92 -83.96,-25.91 -74.15,-27.26 -62.74,-26.67 -49.72,-23.80 -35.09,-18.37 -18.84,-10.05 -5.79,-1.65"/>
    </edge>
    <edge id="WB2600WBX2100" from="WB2600" to="WBX2100" priority="10" type="motorway3" spreadType="center">
        <lane id="WB2600WBX2100_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="316.19" width="3.50" shape="2600.19,17.50 2284.00,17.50"/>
        <lane id="WB2600WBX2100_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="316.19" width="3.50" shape="2600.19,14.00 2284.00,14.00"/>
        <lane id="WB2600WBX2100_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="316.19" width="3.50" shape="2600.19,10.50 2284.00,10.50"/>
    </edge>
    <edge id="WBN1300WBX500" from="WBN1300" to="WBX500" priority="10" type="motorway3" spreadType="center">
        <lane id="WBN1300WBX500_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="480.69" width="3.50" shape="1164.69,17.50 684.00,17.50"/>
        <lane id="WBN1300WBX500_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="480.69" width="3.50" shape="1164.69,14.00 684.00,14.00"/>
        <lane id="WBN1300WBX500_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="480.69" width="3.50" shape="1164.69,10.50 684.00,10.50"/>
    </edge>
    <edge id="WBN2100WBX1300" from="WBN2100" to="WBX1300" priority="10" type="motorway3" spreadType="center">
        <lane id="WBN2100WBX1300_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="480.69" width="3.50" shape="1964.69,17.50 1484.00,17.50"/>
        <lane id="WBN2100WBX1300_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="480.69" width="3.50" shape="1964.69,14.00 1484.00,14.00"/>
        <lane id="WBN2100WBX1300_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="480.69" width="3.50" shape="1964.69,10.50 1484.00,10.50"/>
    </edge>
    <edge id="WBN500WB0" from="WBN500" to="WB0" priority="10" type="motorway3" spreadType="center">
        <lane id="WBN500WB0_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="364.88" width="3.50" shape="364.69,17.50 -0.19,17.50"/>
        <lane id="WBN500WB0_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="364.88" width="3.50" shape="364.69,14.00 -0.19,14.00"/>
        <lane id="WBN500WB0_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="364.88" width="3.50" shape="364.69,10.50 -0.19,10.50"/>
    </edge>
    <edge id="WBX1300T1300" from="WBX1300" to="T1300" priority="8" type="ramp" spreadType="center" shape="1480.00,14.00 1457.36,14.67 1436.11,16.67 1416.25,20.00 1397.78,24.67 1380.69,30.67 1365.00,38.00 1350.69,46.67 1337.78,56.67 1326.25,68.00 1316.11,80.67 1307.36,94.67 1300.00,110.00">
        <lane id="WBX1300T1300_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="199.67" width="3.50" shape="1476.00,14.12 1457.36,14.67 1436.11,16.67 1416.25,20.00 1397.78,24.67 1380.69,30.67 1365.00,38.00 1350.69,46.67 1337.78,56.67 1326.25,68.00 1316.11,80.67 1307.36,94.67 1306.02,97.46"/>
    </edge>
    <edge id="WBX1300WBN1300" from="WBX1300" to="WBN1300" priority="10" type="motorway3" spreadType="center">
        <lane id="WBX1300WBN1300_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="284.08" width="3.50" shape="1476.00,17.50 1191.92,17.50"/>
        <lane id="WBX1300WBN1300_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="284.08" width="3.50" shape="1476.00,14.00 1191.92,14.00"/>
        <lane id="WBX1300WBN1300_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="284.08" width="3.50" shape="1476.00,10.50 1191.92,10.50"/>
    </edge>
    <edge id="WBX2100T2100" from="WBX2100" to="T2100" priority="8" type="ramp" spreadType="center" shape="2280.00,14.00 2257.36,14.67 2236.11,16.67 2216.25,20.00 2197.78,24.67 2180.69,30.67 2165.00,38.00 2150.69,46.67 2137.78,56.67 2126.25,68.00 2116.11,80.67 2107.36,94.67 2100.00,110.00">
        <lane id="WBX2100T2100_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="199.67" width="3.50" shape="2276.00,14.12 2257.36,14.67 2236.11,16.67 2216.25,20.00 2197.78,24.67 2180.69,30.67 2165.00,38.00 2150.69,46.67 2137.78,56.67 2126.25,68.00 2116.11,80.67 2107.36,94.67 2106.02,97.46"/>
    </edge>
    <edge id="WBX2100WBN2100" from="WBX2100" to="WBN2100" priority="10" type="motorway3" spreadType="center">
        <lane id="WBX2100WBN2100_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="284.08" width="3.50" shape="2276.00,17.50 1991.92,17.50"/>
        <lane id="WBX2100WBN2100_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="284.08" width="3.50" shape="2276.00,14.00 1991.92,14.00"/>
        <lane id="WBX2100WBN2100_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="284.08" width="3.50" shape="2276.00,10.50 1991.92,10.50"/>
    </edge>
    <edge id="WBX500T500" from="WBX500" to="T500" priority="8" type="ramp" spreadType="center" shape="680.00,14.00 657.36,14.67 636.11,16.67 616.25,20.00 597.78,24.67 580.69,30.67 565.00,38.00 550.69,46.67 537.78,56.67 526.25,68.00 516.11,80.67 507.36,94.67 500.00,110.00">
        <lane id="WBX500T500_0" index="0" disallow="pedestrian moped bicycle" speed="22.22" length="199.67" width="3.50" shape="676.00,14.12 657.36,14.67 636.11,16.67 616.25,20.00 597.78,24.67 580.69,30.67 565.00,38.00 550.69,46.67 537.78,56.67 526.25,68.00 516.11,80.67 507.36,94.67 506.02,97.46"/>
    </edge>
    <edge id="WBX500WBN500" from="WBX500" to="WBN500" priority="10" type="motorway3" spreadType="center">
        <lane id="WBX500WBN500_0" index="0" disallow="pedestrian moped bicycle" speed="33.33" length="284.08" width="3.50" shape="676.00,17.50 391.92,17.50"/>
        <lane id="WBX500WBN500_1" index="1" disallow="pedestrian moped bicycle" speed="33.33" length="284.08" width="3.50" shape="676.00,14.00 391.92,14.00"/>
        <lane id="WBX500WBN500_2" index="2" disallow="pedestrian moped bicycle" speed="33.33" length="284.08" width="3.50" shape="676.00,10.50 391.92,10.50"/>
    </edge>

    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="31" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="4"  state="yyygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrr"/>
        <phase duration="4"  state="rrryrrrrryrrrrrrr"/>
        <phase duration="31" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="4"  state="rrrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="31" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="4"  state="yyygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrr"/>
        <phase duration="4"  state="rrryrrrrryrrrrrrr"/>
        <phase duration="31" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="4"  state="rrrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="F0" type="static" programID="0" offset="0">
        <phase duration="31" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="4"  state="yyygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrr"/>
        <phase duration="4"  state="rrryrrrrryrrrrrrr"/>
        <phase duration="31" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="4"  state="rrrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="T1300" type="static" programID="0" offset="0">
        <phase duration="35" state="GgGGrrrr"/>
        <phase duration="5"  state="ygyyrrrr"/>
        <phase duration="6"  state="rGrrGrrr"/>
        <phase duration="5"  state="ryrryrrr"/>
        <phase duration="34" state="rrrrrGGG"/>
        <phase duration="5"  state="rrrrryyy"/>
    </tlLogic>
    <tlLogic id="T2100" type="static" programID="0" offset="0">
        <phase duration="35" state="GgGGrrrr"/>
        <phase duration="5"  state="ygyyrrrr"/>
        <phase duration="6"  state="rGrrGrrr"/>
        <phase duration="5"  state="ryrryrrr"/>
        <phase duration="34" state="rrrrrGGG"/>
        <phase duration="5"  state="rrrrryyy"/>
    </tlLogic>
    <tlLogic id="T500" type="static" programID="0" offset="0">
        <phase duration="35" state="GgGGrrrr"/>
        <phase duration="5"  state="ygyyrrrr"/>
        <phase duration="6"  state="rGrrGrrr"/>
        <phase duration="5"  state="ryrryrrr"/>
        <phase duration="34" state="rrrrrGGG"/>
        <phase duration="5"  state="rrrrryyy"/>
    </tlLogic>

    <junction id="A0" type="priority" x="100.00" y="200.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 :A0_w1_0" intLanes=":A0_0_0 :A0_1_0 :A0_c0_0" shape="94.80,205.20 105.20,205.20 105.20,194.80 102.02,195.09 99.42,195.96 97.40,197.40 95.96,199.42 95.09,202.02">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="100.00" y="330.00" incLanes="B1A1_0 B1A1_1 A0A1_0 A0A1_1 :A1_w1_0" intLanes=":A1_0_0 :A1_1_0 :A1_c0_0" shape="105.20,335.20 105.20,324.80 94.80,324.80 95.09,327.98 95.96,330.58 97.40,332.60 99.42,334.04 102.02,334.91">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="500.00" y="200.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 T500B0_0 T500B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w3_0 :B0_w0_0" intLanes=":B0_13_0 :B0_1_0 :B0_1_1 :B0_14_0 :B0_15_0 :B0_5_0 :B0_16_0 :B0_7_0 :B0_8_0 :B0_17_0 :B0_18_0 :B0_11_0 :B0_19_0 :B0_c0_0 :B0_c1_0 :B0_c2_0 :B0_c3_0" shape="494.80,207.20 505.20,207.20 505.62,206.09 506.15,205.70 506.89,205.42 507.84,205.26 509.00,205.20 509.00,194.80 507.89,194.58 507.50,194.30 507.22,193.91 507.06,193.41 507.00,192.80 493.00,192.80 492.78,193.91 492.50,194.30 492.11,194.58 491.61,194.74 491.00,194.80 491.00,205.20 493.11,205.42 493.85,205.70 494.38,206.09 494.69,206.59">
        <request index="0"  response="10010000000000000" foes="10010001000100000" cont="1"/>
        <request index="1"  response="01011010000000000" foes="01011111001100000" cont="0"/>
        <request index="2"  response="01011000001000000" foes="01011111001100000" cont="0"/>
        <request index="3"  response="00111001111000000" foes="00111101111100000" cont="1"/>
        <request index="4"  response="00110000100000000" foes="00111000100000000" cont="1"/>
        <request index="5"  response="10100001100001111" foes="10101001100001111" cont="0"/>
        <request index="6"  response="01100101100001110" foes="01101101100001110" cont="1"/>
        <request index="7"  response="01100000000000000" foes="01100100000001000" cont="0"/>
        <request index="8"  response="01011000001010000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001000001000111" foes="11001100001101111" cont="1"/>
        <request index="10" response="11000000000000110" foes="11000000000000110" cont="1"/>
        <request index="11" response="10100001110001110" foes="10100001111001110" cont="0"/>
        <request index="12" response="10010001101111110" foes="10010001101111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000110" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="500.00" y="330.00" incLanes="C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1 :B1_w1_0 :B1_w2_0 :B1_w0_0" intLanes=":B1_0_0 :B1_6_0 :B1_2_0 :B1_3_0 :B1_7_0 :B1_5_0 :B1_c0_0 :B1_c1_0 :B1_c2_0" shape="507.20,335.20 507.20,324.80 506.09,324.58 505.70,324.30 505.42,323.91 505.26,323.41 505.20,322.80 494.80,322.80 494.58,323.91 494.30,324.30 493.91,324.58 493.41,324.74 492.80,324.80 492.80,335.20">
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
    <junction id="C0" type="priority" x="900.00" y="200.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1 :C0_w1_0 :C0_w2_0 :C0_w0_0" intLanes=":C0_0_0 :C0_1_0 :C0_6_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_c0_0 :C0_c1_0 :C0_c2_0" shape="894.80,207.20 905.20,207.20 905.42,206.09 905.70,205.70 906.09,205.42 906.59,205.26 907.20,205.20 907.20,194.80 892.80,194.80 892.80,205.20 893.91,205.42 894.30,205.70 894.58,206.09 894.74,206.59">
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
    <junction id="C1" type="priority" x="900.00" y="330.00" incLanes="D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1 :C1_w1_0 :C1_w2_0 :C1_w0_0" intLanes=":C1_0_0 :C1_6_0 :C1_2_0 :C1_3_0 :C1_7_0 :C1_5_0 :C1_c0_0 :C1_c1_0 :C1_c2_0" shape="907.20,335.20 907.20,324.80 906.09,324.58 905.70,324.30 905.42,323.91 905.26,323.41 905.20,322.80 894.80,322.80 894.58,323.91 894.30,324.30 893.91,324.58 893.41,324.74 892.80,324.80 892.80,335.20">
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
    <junction id="D0" type="traffic_light" x="1300.00" y="200.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 T1300D0_0 T1300D0_1 C0D0_0 C0D0_1 :D0_w1_0 :D0_w2_0 :D0_w3_0 :D0_w0_0" intLanes=":D0_13_0 :D0_1_0 :D0_1_1 :D0_14_0 :D0_15_0 :D0_5_0 :D0_16_0 :D0_7_0 :D0_8_0 :D0_17_0 :D0_18_0 :D0_11_0 :D0_19_0 :D0_c0_0 :D0_c1_0 :D0_c2_0 :D0_c3_0" shape="1294.80,207.20 1305.20,207.20 1305.62,206.09 1306.15,205.70 1306.89,205.42 1307.84,205.26 1309.00,205.20 1309.00,194.80 1307.89,194.58 1307.50,194.30 1307.22,193.91 1307.06,193.41 1307.00,192.80 1293.00,192.80 1292.78,193.91 1292.50,194.30 1292.11,194.58 1291.61,194.74 1291.00,194.80 1291.00,205.20 1293.11,205.42 1293.85,205.70 1294.38,206.09 1294.69,206.59">
        <request index="0"  response="10010000000000000" foes="10010001000100000" cont="1"/>
        <request index="1"  response="01011010000000000" foes="01011111001100000" cont="0"/>
        <request index="2"  response="01011000001000000" foes="01011111001100000" cont="0"/>
        <request index="3"  response="00111001111000000" foes="00111101111100000" cont="1"/>
        <request index="4"  response="00110000100000000" foes="00111000100000000" cont="1"/>
        <request index="5"  response="10100001100001111" foes="10101001100001111" cont="0"/>
        <request index="6"  response="01100101100001110" foes="01101101100001110" cont="1"/>
        <request index="7"  response="01100000000000000" foes="01100100000001000" cont="0"/>
        <request index="8"  response="01011000001010000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001000001000111" foes="11001100001101111" cont="1"/>
        <request index="10" response="11000000000000110" foes="11000000000000110" cont="1"/>
        <request index="11" response="10100001110001110" foes="10100001111001110" cont="0"/>
        <request index="12" response="10010001101111110" foes="10010001101111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000110" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="1300.00" y="330.00" incLanes="E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1 :D1_w1_0 :D1_w2_0 :D1_w0_0" intLanes=":D1_0_0 :D1_6_0 :D1_2_0 :D1_3_0 :D1_7_0 :D1_5_0 :D1_c0_0 :D1_c1_0 :D1_c2_0" shape="1307.20,335.20 1307.20,324.80 1306.09,324.58 1305.70,324.30 1305.42,323.91 1305.26,323.41 1305.20,322.80 1294.80,322.80 1294.58,323.91 1294.30,324.30 1293.91,324.58 1293.41,324.74 1292.80,324.80 1292.80,335.20">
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
    <junction id="E0" type="priority" x="1700.00" y="200.00" incLanes="E1E0_0 E1E0_1 F0E0_0 F0E0_1 D0E0_0 D0E0_1 :E0_w1_0 :E0_w2_0 :E0_w0_0" intLanes=":E0_0_0 :E0_1_0 :E0_6_0 :E0_3_0 :E0_4_0 :E0_7_0 :E0_c0_0 :E0_c1_0 :E0_c2_0" shape="1694.80,207.20 1705.20,207.20 1705.42,206.09 1705.70,205.70 1706.09,205.42 1706.59,205.26 1707.20,205.20 1707.20,194.80 1692.80,194.80 1692.80,205.20 1693.91,205.42 1694.30,205.70 1694.58,206.09 1694.74,206.59">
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
    <junction id="E1" type="priority" x="1700.00" y="330.00" incLanes="F1E1_0 F1E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1 :E1_w1_0 :E1_w2_0 :E1_w0_0" intLanes=":E1_0_0 :E1_6_0 :E1_2_0 :E1_3_0 :E1_7_0 :E1_5_0 :E1_c0_0 :E1_c1_0 :E1_c2_0" shape="1707.20,335.20 1707.20,324.80 1706.09,324.58 1705.70,324.30 1705.42,323.91 1705.26,323.41 1705.20,322.80 1694.80,322.80 1694.58,323.91 1694.30,324.30 1693.91,324.58 1693.41,324.74 1692.80,324.80 1692.80,335.20">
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
    <junction id="EB0" type="priority" x="0.00" y="0.00" incLanes="WB0EB0_0 WB0EB0_1" intLanes=":EB0_0_0 :EB0_0_1 :EB0_0_2" shape="-0.19,5.25 -0.19,-5.25 -1.28,-5.29 -1.66,-5.36 -2.02,-5.51 -2.43,-5.73 -2.95,-6.06 -6.74,-0.18 -4.40,2.25 -3.72,3.40 -2.98,4.35 -1.90,5.01">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="EB2600" type="priority" x="2600.00" y="0.00" incLanes="EBN2100EB2600_0 EBN2100EB2600_1 EBN2100EB2600_2" intLanes=":EB2600_0_0 :EB2600_0_1" shape="2606.74,-0.18 2602.95,-6.06 2602.02,-5.51 2601.66,-5.36 2601.28,-5.29 2600.81,-5.26 2600.19,-5.25 2600.19,5.25 2602.98,4.35 2603.72,3.40 2604.40,2.25 2605.31,1.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="EBN1300" type="priority" x="1620.00" y="0.00" incLanes="EBX1300EBN1300_0 EBX1300EBN1300_1 EBX1300EBN1300_2 T1300EBN1300_0" intLanes=":EBN1300_0_0 :EBN1300_0_1 :EBN1300_0_2 :EBN1300_3_0 :EBN1300_3_1" shape="1623.98,5.25 1623.98,-5.25 1615.91,-5.25 1616.04,1.82 1619.06,2.68 1620.01,3.51 1620.96,4.34 1622.19,4.99">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="EBN2100" type="priority" x="2420.00" y="0.00" incLanes="EBX2100EBN2100_0 EBX2100EBN2100_1 EBX2100EBN2100_2 T2100EBN2100_0" intLanes=":EBN2100_0_0 :EBN2100_0_1 :EBN2100_0_2 :EBN2100_3_0 :EBN2100_3_1" shape="2423.98,5.25 2423.98,-5.25 2415.91,-5.25 2416.04,1.82 2419.06,2.68 2420.01,3.51 2420.96,4.34 2422.19,4.99">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="EBN500" type="priority" x="820.00" y="0.00" incLanes="EBX500EBN500_0 EBX500EBN500_1 EBX500EBN500_2 T500EBN500_0" intLanes=":EBN500_0_0 :EBN500_0_1 :EBN500_0_2 :EBN500_3_0 :EBN500_3_1" shape="823.98,5.25 823.98,-5.25 815.91,-5.25 816.04,1.82 819.06,2.68 820.01,3.51 820.96,4.34 822.19,4.99">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="EBX1300" type="priority" x="980.00" y="0.00" incLanes="EBN500EBX1300_0 EBN500EBX1300_1 EBN500EBX1300_2" intLanes=":EBX1300_0_0 :EBX1300_0_1 :EBX1300_0_2 :EBX1300_3_0" shape="983.99,5.25 984.11,-1.68 981.02,-2.64 980.05,-3.49 979.08,-4.34 977.82,-4.99 975.99,-5.25 975.99,5.25">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="EBX2100" type="priority" x="1780.00" y="0.00" incLanes="EBN1300EBX2100_0 EBN1300EBX2100_1 EBN1300EBX2100_2" intLanes=":EBX2100_0_0 :EBX2100_0_1 :EBX2100_0_2 :EBX2100_3_0" shape="1783.99,5.25 1784.11,-1.68 1781.02,-2.64 1780.05,-3.49 1779.08,-4.34 1777.82,-4.99 1775.99,-5.25 1775.99,5.25">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="EBX500" type="priority" x="180.00" y="0.00" incLanes="EB0EBX500_0 EB0EBX500_1 EB0EBX500_2" intLanes=":EBX500_0_0 :EBX500_0_1 :EBX500_0_2 :EBX500_3_0" shape="183.99,5.25 184.11,-1.68 181.02,-2.64 180.05,-3.49 179.08,-4.34 177.82,-4.99 175.99,-5.25 175.99,5.25">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="F0" type="traffic_light" x="2100.00" y="200.00" incLanes="F1F0_0 F1F0_1 G0F0_0 G0F0_1 T2100F0_0 T2100F0_1 E0F0_0 E0F0_1 :F0_w1_0 :F0_w2_0 :F0_w3_0 :F0_w0_0" intLanes=":F0_13_0 :F0_1_0 :F0_1_1 :F0_14_0 :F0_15_0 :F0_5_0 :F0_16_0 :F0_7_0 :F0_8_0 :F0_17_0 :F0_18_0 :F0_11_0 :F0_19_0 :F0_c0_0 :F0_c1_0 :F0_c2_0 :F0_c3_0" shape="2094.80,207.20 2105.20,207.20 2105.62,206.09 2106.15,205.70 2106.89,205.42 2107.84,205.26 2109.00,205.20 2109.00,194.80 2107.89,194.58 2107.50,194.30 2107.22,193.91 2107.06,193.41 2107.00,192.80 2093.00,192.80 2092.78,193.91 2092.50,194.30 2092.11,194.58 2091.61,194.74 2091.00,194.80 2091.00,205.20 2093.11,205.42 2093.85,205.70 2094.38,206.09 2094.69,206.59">
        <request index="0"  response="10010000000000000" foes="10010001000100000" cont="1"/>
        <request index="1"  response="01011010000000000" foes="01011111001100000" cont="0"/>
        <request index="2"  response="01011000001000000" foes="01011111001100000" cont="0"/>
        <request index="3"  response="00111001111000000" foes="00111101111100000" cont="1"/>
        <request index="4"  response="00110000100000000" foes="00111000100000000" cont="1"/>
        <request index="5"  response="10100001100001111" foes="10101001100001111" cont="0"/>
        <request index="6"  response="01100101100001110" foes="01101101100001110" cont="1"/>
        <request index="7"  response="01100000000000000" foes="01100100000001000" cont="0"/>
        <request index="8"  response="01011000001010000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001000001000111" foes="11001100001101111" cont="1"/>
        <request index="10" response="11000000000000110" foes="11000000000000110" cont="1"/>
        <request index="11" response="10100001110001110" foes="10100001111001110" cont="0"/>
        <request index="12" response="10010001101111110" foes="10010001101111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000110" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>
    <junction id="F1" type="priority" x="2100.00" y="330.00" incLanes="G1F1_0 G1F1_1 F0F1_0 F0F1_1 E1F1_0 E1F1_1 :F1_w1_0 :F1_w2_0 :F1_w0_0" intLanes=":F1_0_0 :F1_6_0 :F1_2_0 :F1_3_0 :F1_7_0 :F1_5_0 :F1_c0_0 :F1_c1_0 :F1_c2_0" shape="2107.20,335.20 2107.20,324.80 2106.09,324.58 2105.70,324.30 2105.42,323.91 2105.26,323.41 2105.20,322.80 2094.80,322.80 2094.58,323.91 2094.30,324.30 2093.91,324.58 2093.41,324.74 2092.80,324.80 2092.80,335.20">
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
    <junction id="G0" type="priority" x="2500.00" y="200.00" incLanes="G1G0_0 G1G0_1 F0G0_0 F0G0_1 :G0_w1_0" intLanes=":G0_0_0 :G0_1_0 :G0_c0_0" shape="2494.80,205.20 2505.20,205.20 2504.91,202.02 2504.04,199.42 2502.60,197.40 2500.58,195.96 2497.98,195.09 2494.80,194.80">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="G1" type="priority" x="2500.00" y="330.00" incLanes="G0G1_0 G0G1_1 F1G1_0 F1G1_1 :G1_w1_0" intLanes=":G1_0_0 :G1_1_0 :G1_c0_0" shape="2505.20,324.80 2494.80,324.80 2494.80,335.20 2497.98,334.91 2500.58,334.04 2502.60,332.60 2504.04,330.58 2504.91,327.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="T1300" type="traffic_light" x="1300.00" y="110.00" incLanes="D0T1300_0 D0T1300_1 WBX1300T1300_0 EBX1300T1300_0" intLanes=":T1300_0_0 :T1300_8_0 :T1300_2_0 :T1300_3_0 :T1300_9_0 :T1300_5_0 :T1300_6_0 :T1300_7_0" shape="1293.00,106.42 1307.00,106.42 1307.10,103.52 1307.31,102.51 1307.68,101.55 1308.29,100.46 1309.18,99.06 1304.46,96.67 1302.97,99.24 1301.46,100.75 1299.95,101.21 1298.43,100.62 1296.89,98.97 1295.35,96.27 1290.82,99.06 1292.32,101.55 1292.69,102.51 1292.90,103.52 1292.98,104.77">
        <request index="0" response="00000000" foes="11110000" cont="0"/>
        <request index="1" response="00011100" foes="11011100" cont="1"/>
        <request index="2" response="00000000" foes="01000010" cont="0"/>
        <request index="3" response="00000000" foes="01000010" cont="0"/>
        <request index="4" response="00000001" foes="00100011" cont="1"/>
        <request index="5" response="00010001" foes="00010001" cont="0"/>
        <request index="6" response="00001111" foes="00001111" cont="0"/>
        <request index="7" response="00000011" foes="00000011" cont="0"/>
    </junction>
    <junction id="T2100" type="traffic_light" x="2100.00" y="110.00" incLanes="F0T2100_0 F0T2100_1 WBX2100T2100_0 EBX2100T2100_0" intLanes=":T2100_0_0 :T2100_8_0 :T2100_2_0 :T2100_3_0 :T2100_9_0 :T2100_5_0 :T2100_6_0 :T2100_7_0" shape="2093.00,106.42 2107.00,106.42 2107.10,103.52 2107.31,102.51 2107.68,101.55 2108.29,100.46 2109.18,99.06 2104.46,96.67 2102.97,99.24 2101.46,100.75 2099.95,101.21 2098.43,100.62 2096.89,98.97 2095.35,96.27 2090.82,99.06 2092.32,101.55 2092.69,102.51 2092.90,103.52 2092.98,104.77">
        <request index="0" response="00000000" foes="11110000" cont="0"/>
        <request index="1" response="00011100" foes="11011100" cont="1"/>
        <request index="2" response="00000000" foes="01000010" cont="0"/>
        <request index="3" response="00000000" foes="01000010" cont="0"/>
        <request index="4" response="00000001" foes="00100011" cont="1"/>
        <request index="5" response="00010001" foes="00010001" cont="0"/>
        <request index="6" response="00001111" foes="00001111" cont="0"/>
        <request index="7" response="00000011" foes="00000011" cont="0"/>
    </junction>
    <junction id="T500" type="traffic_light" x="500.00" y="110.00" incLanes="B0T500_0 B0T500_1 WBX500T500_0 EBX500T500_0" intLanes=":T500_0_0 :T500_8_0 :T500_2_0 :T500_3_0 :T500_9_0 :T500_5_0 :T500_6_0 :T500_7_0" shape="493.00,106.42 507.00,106.42 507.10,103.52 507.31,102.51 507.68,101.55 508.29,100.46 509.18,99.06 504.46,96.67 502.97,99.24 501.46,100.75 499.95,101.21 498.43,100.62 496.89,98.97 495.35,96.27 490.82,99.06 492.32,101.55 492.69,102.51 492.90,103.52 492.98,104.77">
        <request index="0" response="00000000" foes="11110000" cont="0"/>
        <request index="1" response="00011100" foes="11011100" cont="1"/>
        <request index="2" response="00000000" foes="01000010" cont="0"/>
        <request index="3" response="00000000" foes="01000010" cont="0"/>
        <request index="4" response="00000001" foes="00100011" cont="1"/>
        <request index="5" response="00010001" foes="00010001" cont="0"/>
        <request index="6" response="00001111" foes="00001111" cont="0"/>
        <request index="7" response="00000011" foes="00000011" cont="0"/>
    </junction>
    <junction id="WB0" type="priority" x="0.00" y="14.00" incLanes="WBN500WB0_0 WBN500WB0_1 WBN500WB0_2" intLanes=":WB0_0_0 :WB0_0_1" shape="-0.19,19.25 -0.19,8.75 -2.98,9.65 -3.72,10.60 -4.40,11.75 -5.31,12.98 -6.74,14.18 -2.95,20.06 -2.02,19.51 -1.66,19.36 -1.28,19.29 -0.81,19.26">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="WB2600" type="priority" x="2600.00" y="14.00" incLanes="EB2600WB2600_0 EB2600WB2600_1" intLanes=":WB2600_0_0 :WB2600_0_1 :WB2600_0_2" shape="2602.95,20.06 2606.74,14.18 2604.40,11.75 2603.72,10.60 2602.98,9.65 2601.90,8.99 2600.19,8.75 2600.19,19.25 2601.28,19.29 2601.66,19.36 2602.02,19.51 2602.43,19.73">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="WBN1300" type="priority" x="1120.00" y="14.00" incLanes="T1300WBN1300_0 WBX1300WBN1300_0 WBX1300WBN1300_1 WBX1300WBN1300_2" intLanes=":WBN1300_0_0 :WBN1300_1_0 :WBN1300_1_1 :WBN1300_1_2" shape="1191.68,23.81 1191.80,20.23 1191.92,19.25 1191.92,8.75 1164.69,8.75 1164.69,19.25 1170.52,19.35 1174.83,19.69 1178.35,20.27 1181.83,21.14 1186.03,22.31">
        <request index="0" response="1110" foes="1110" cont="0"/>
        <request index="1" response="0000" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="WBN2100" type="priority" x="1920.00" y="14.00" incLanes="T2100WBN2100_0 WBX2100WBN2100_0 WBX2100WBN2100_1 WBX2100WBN2100_2" intLanes=":WBN2100_0_0 :WBN2100_1_0 :WBN2100_1_1 :WBN2100_1_2" shape="1991.68,23.81 1991.80,20.23 1991.92,19.25 1991.92,8.75 1964.69,8.75 1964.69,19.25 1970.52,19.35 1974.83,19.69 1978.35,20.27 1981.83,21.14 1986.03,22.31">
        <request index="0" response="1110" foes="1110" cont="0"/>
        <request index="1" response="0000" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="WBN500" type="priority" x="320.00" y="14.00" incLanes="T500WBN500_0 WBX500WBN500_0 WBX500WBN500_1 WBX500WBN500_2" intLanes=":WBN500_0_0 :WBN500_1_0 :WBN500_1_1 :WBN500_1_2" shape="391.68,23.81 391.80,20.23 391.92,19.25 391.92,8.75 364.69,8.75 364.69,19.25 370.52,19.35 374.83,19.69 378.35,20.27 381.83,21.14 386.03,22.31">
        <request index="0" response="1110" foes="1110" cont="0"/>
        <request index="1" response="0000" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="WBX1300" type="priority" x="1480.00" y="14.00" incLanes="WBN2100WBX1300_0 WBN2100WBX1300_1 WBN2100WBX1300_2" intLanes=":WBX1300_0_0 :WBX1300_1_0 :WBX1300_1_1 :WBX1300_1_2" shape="1484.00,19.25 1484.00,8.75 1480.93,9.66 1479.97,10.51 1479.02,11.37 1477.77,12.06 1475.95,12.37 1476.05,15.87 1476.00,8.75 1476.00,19.25">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="WBX2100" type="priority" x="2280.00" y="14.00" incLanes="WB2600WBX2100_0 WB2600WBX2100_1 WB2600WBX2100_2" intLanes=":WBX2100_0_0 :WBX2100_1_0 :WBX2100_1_1 :WBX2100_1_2" shape="2284.00,19.25 2284.00,8.75 2280.93,9.66 2279.97,10.51 2279.02,11.37 2277.77,12.06 2275.95,12.37 2276.05,15.87 2276.00,8.75 2276.00,19.25">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="WBX500" type="priority" x="680.00" y="14.00" incLanes="WBN1300WBX500_0 WBN1300WBX500_1 WBN1300WBX500_2" intLanes=":WBX500_0_0 :WBX500_1_0 :WBX500_1_1 :WBX500_1_2" shape="684.00,19.25 684.00,8.75 680.93,9.66 679.97,10.51 679.02,11.37 677.77,12.06 675.95,12.37 676.05,15.87 676.00,8.75 676.00,19.25">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>

    <junction id=":B0_13_0" type="internal" x="495.00" y="202.30" incLanes=":B0_0_0" intLanes=":B0_5_0 :B0_9_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B0_14_0" type="internal" x="499.59" y="202.62" incLanes=":B0_3_0 T500B0_0" intLanes=":B0_5_0 :B0_6_0 :B0_7_0 :B0_8_0 :B0_11_0 :B0_12_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_15_0" type="internal" x="503.29" y="203.20" incLanes=":B0_4_0" intLanes=":B0_8_0 :B0_12_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_16_0" type="internal" x="504.08" y="200.94" incLanes=":B0_6_0 A0B0_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_8_0 :B0_9_0 :B0_10_0 :B0_11_0 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_17_0" type="internal" x="501.01" y="196.74" incLanes=":B0_9_0 B1B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_6_0 :B0_11_0 :B0_12_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_18_0" type="internal" x="493.89" y="196.80" incLanes=":B0_10_0" intLanes=":B0_1_0 :B0_1_1 :B0_6_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_19_0" type="internal" x="495.85" y="199.05" incLanes=":B0_12_0 C0B0_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_8_0 :B0_9_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B1_6_0" type="internal" x="503.20" y="330.96" incLanes=":B1_1_0 A1B1_1" intLanes=":B1_3_0 :B1_4_0 :B1_5_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_7_0" type="internal" x="497.12" y="326.80" incLanes=":B1_4_0" intLanes=":B1_1_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":C0_6_0" type="internal" x="902.88" y="203.20" incLanes=":C0_2_0" intLanes=":C0_5_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_7_0" type="internal" x="896.80" y="199.04" incLanes=":C0_5_0 D0C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C1_6_0" type="internal" x="903.20" y="330.96" incLanes=":C1_1_0 B1C1_1" intLanes=":C1_3_0 :C1_4_0 :C1_5_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_7_0" type="internal" x="897.12" y="326.80" incLanes=":C1_4_0" intLanes=":C1_1_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":D0_13_0" type="internal" x="1295.00" y="202.30" incLanes=":D0_0_0" intLanes=":D0_5_0 :D0_9_0 :D0_c0_0 :D0_c3_0"/>
    <junction id=":D0_14_0" type="internal" x="1299.59" y="202.62" incLanes=":D0_3_0 T1300D0_0" intLanes=":D0_5_0 :D0_6_0 :D0_7_0 :D0_8_0 :D0_11_0 :D0_12_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_15_0" type="internal" x="1303.29" y="203.20" incLanes=":D0_4_0" intLanes=":D0_8_0 :D0_12_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_16_0" type="internal" x="1304.08" y="200.94" incLanes=":D0_6_0 C0D0_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_8_0 :D0_9_0 :D0_10_0 :D0_11_0 :D0_c1_0 :D0_c2_0"/>
    <junction id=":D0_17_0" type="internal" x="1301.01" y="196.74" incLanes=":D0_9_0 D1D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_6_0 :D0_11_0 :D0_12_0 :D0_c2_0 :D0_c3_0"/>
    <junction id=":D0_18_0" type="internal" x="1293.89" y="196.80" incLanes=":D0_10_0" intLanes=":D0_1_0 :D0_1_1 :D0_6_0 :D0_c2_0 :D0_c3_0"/>
    <junction id=":D0_19_0" type="internal" x="1295.85" y="199.05" incLanes=":D0_12_0 E0D0_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_4_0 :D0_5_0 :D0_8_0 :D0_9_0 :D0_c0_0 :D0_c3_0"/>
    <junction id=":D1_6_0" type="internal" x="1303.20" y="330.96" incLanes=":D1_1_0 C1D1_1" intLanes=":D1_3_0 :D1_4_0 :D1_5_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_7_0" type="internal" x="1297.12" y="326.80" incLanes=":D1_4_0" intLanes=":D1_1_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":E0_6_0" type="internal" x="1702.88" y="203.20" incLanes=":E0_2_0" intLanes=":E0_5_0 :E0_c0_0 :E0_c1_0"/>
    <junction id=":E0_7_0" type="internal" x="1696.80" y="199.04" incLanes=":E0_5_0 F0E0_1" intLanes=":E0_1_0 :E0_2_0 :E0_3_0 :E0_c0_0 :E0_c2_0"/>
    <junction id=":E1_6_0" type="internal" x="1703.20" y="330.96" incLanes=":E1_1_0 D1E1_1" intLanes=":E1_3_0 :E1_4_0 :E1_5_0 :E1_c0_0 :E1_c1_0"/>
    <junction id=":E1_7_0" type="internal" x="1697.12" y="326.80" incLanes=":E1_4_0" intLanes=":E1_1_0 :E1_c1_0 :E1_c2_0"/>
    <junction id=":F0_13_0" type="internal" x="2095.00" y="202.30" incLanes=":F0_0_0" intLanes=":F0_5_0 :F0_9_0 :F0_c0_0 :F0_c3_0"/>
    <junction id=":F0_14_0" type="internal" x="2099.59" y="202.62" incLanes=":F0_3_0 T2100F0_0" intLanes=":F0_5_0 :F0_6_0 :F0_7_0 :F0_8_0 :F0_11_0 :F0_12_0 :F0_c0_0 :F0_c1_0"/>
    <junction id=":F0_15_0" type="internal" x="2103.29" y="203.20" incLanes=":F0_4_0" intLanes=":F0_8_0 :F0_12_0 :F0_c0_0 :F0_c1_0"/>
    <junction id=":F0_16_0" type="internal" x="2104.08" y="200.94" incLanes=":F0_6_0 E0F0_1" intLanes=":F0_1_0 :F0_1_1 :F0_3_0 :F0_8_0 :F0_9_0 :F0_10_0 :F0_11_0 :F0_c1_0 :F0_c2_0"/>
    <junction id=":F0_17_0" type="internal" x="2101.01" y="196.74" incLanes=":F0_9_0 F1F0_1" intLanes=":F0_0_0 :F0_1_0 :F0_1_1 :F0_5_0 :F0_6_0 :F0_11_0 :F0_12_0 :F0_c2_0 :F0_c3_0"/>
    <junction id=":F0_18_0" type="internal" x="2093.89" y="196.80" incLanes=":F0_10_0" intLanes=":F0_1_0 :F0_1_1 :F0_6_0 :F0_c2_0 :F0_c3_0"/>
    <junction id=":F0_19_0" type="internal" x="2095.85" y="199.05" incLanes=":F0_12_0 G0F0_1" intLanes=":F0_1_0 :F0_1_1 :F0_3_0 :F0_4_0 :F0_5_0 :F0_8_0 :F0_9_0 :F0_c0_0 :F0_c3_0"/>
    <junction id=":F1_6_0" type="internal" x="2103.20" y="330.96" incLanes=":F1_1_0 E1F1_1" intLanes=":F1_3_0 :F1_4_0 :F1_5_0 :F1_c0_0 :F1_c1_0"/>
    <junction id=":F1_7_0" type="internal" x="2097.12" y="326.80" incLanes=":F1_4_0" intLanes=":F1_1_0 :F1_c1_0 :F1_c2_0"/>
    <junction id=":T1300_8_0" type="internal" x="1300.79" y="102.25" incLanes=":T1300_1_0 :T1300_4_0 WBX1300T1300_0" intLanes=":T1300_9_0 :T1300_2_0 :T1300_3_0 :T1300_4_0 :T1300_6_0 :T1300_7_0"/>
    <junction id=":T1300_9_0" type="internal" x="1298.98" y="99.87" incLanes=":T1300_4_0 D0T1300_0" intLanes=":T1300_0_0 :T1300_1_0 :T1300_5_0"/>
    <junction id=":T2100_8_0" type="internal" x="2100.79" y="102.25" incLanes=":T2100_1_0 :T2100_4_0 WBX2100T2100_0" intLanes=":T2100_9_0 :T2100_2_0 :T2100_3_0 :T2100_4_0 :T2100_6_0 :T2100_7_0"/>
    <junction id=":T2100_9_0" type="internal" x="2098.98" y="99.87" incLanes=":T2100_4_0 F0T2100_0" intLanes=":T2100_0_0 :T2100_1_0 :T2100_5_0"/>
    <junction id=":T500_8_0" type="internal" x="500.79" y="102.25" incLanes=":T500_1_0 :T500_4_0 WBX500T500_0" intLanes=":T500_9_0 :T500_2_0 :T500_3_0 :T500_4_0 :T500_6_0 :T500_7_0"/>
    <junction id=":T500_9_0" type="internal" x="498.98" y="99.87" incLanes=":T500_4_0 B0T500_0" intLanes=":T500_0_0 :T500_1_0 :T500_5_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_1_0" dir="r" state="m"/>
    <connection from="A0B0" to="B0T500" fromLane="1" toLane="0" via=":B0_10_0" tl="B0" linkIndex="10" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_11_0" tl="B0" linkIndex="11" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_12_0" tl="B0" linkIndex="12" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_4_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_5_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_1_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_2_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_4_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_5_0" dir="l" state="m"/>
    <connection from="B0T500" to="T500WBN500" fromLane="0" toLane="0" via=":T500_0_0" tl="T500" linkIndex="0" dir="s" state="O"/>
    <connection from="B0T500" to="T500EBN500" fromLane="1" toLane="0" via=":T500_1_0" tl="T500" linkIndex="1" dir="L" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_0" dir="l" state="M"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0T500" fromLane="1" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="o"/>
    <connection from="B1B0" to="B0T500" fromLane="1" toLane="1" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_4_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_5_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0T500" fromLane="1" toLane="1" via=":B0_6_0" tl="B0" linkIndex="6" dir="l" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_2_0" dir="r" state="m"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_3_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0T1300" fromLane="1" toLane="0" via=":D0_10_0" tl="D0" linkIndex="10" dir="r" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_11_0" tl="D0" linkIndex="11" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_12_0" tl="D0" linkIndex="12" dir="l" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_4_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_5_0" dir="s" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_3_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1E1" fromLane="1" toLane="1" via=":D1_2_0" dir="r" state="m"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_3_0" dir="l" state="m"/>
    <connection from="D0E0" to="E0F0" fromLane="1" toLane="1" via=":E0_4_0" dir="s" state="M"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_5_0" dir="l" state="m"/>
    <connection from="D0T1300" to="T1300WBN1300" fromLane="0" toLane="0" via=":T1300_0_0" tl="T1300" linkIndex="0" dir="s" state="O"/>
    <connection from="D0T1300" to="T1300EBN1300" fromLane="1" toLane="0" via=":T1300_1_0" tl="T1300" linkIndex="1" dir="L" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" dir="s" state="M"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0T1300" fromLane="1" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="o"/>
    <connection from="D1D0" to="D0T1300" fromLane="1" toLane="1" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_4_0" dir="r" state="m"/>
    <connection from="D1E1" to="E1F1" fromLane="1" toLane="1" via=":E1_5_0" dir="s" state="M"/>
    <connection from="E0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_4_0" tl="D0" linkIndex="4" dir="r" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_5_0" tl="D0" linkIndex="5" dir="s" state="o"/>
    <connection from="E0D0" to="D0T1300" fromLane="1" toLane="1" via=":D0_6_0" tl="D0" linkIndex="6" dir="l" state="o"/>
    <connection from="E0E1" to="E1F1" fromLane="1" toLane="1" via=":E1_2_0" dir="r" state="m"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_3_0" dir="l" state="m"/>
    <connection from="E0F0" to="F0T2100" fromLane="1" toLane="0" via=":F0_10_0" tl="F0" linkIndex="10" dir="r" state="o"/>
    <connection from="E0F0" to="F0G0" fromLane="1" toLane="1" via=":F0_11_0" tl="F0" linkIndex="11" dir="s" state="o"/>
    <connection from="E0F0" to="F0F1" fromLane="1" toLane="1" via=":F0_12_0" tl="F0" linkIndex="12" dir="l" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" dir="s" state="M"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" dir="l" state="m"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_0" dir="r" state="m"/>
    <connection from="E1E0" to="E0F0" fromLane="1" toLane="1" via=":E0_1_0" dir="l" state="m"/>
    <connection from="E1F1" to="F1F0" fromLane="1" toLane="1" via=":F1_4_0" dir="r" state="m"/>
    <connection from="E1F1" to="F1G1" fromLane="1" toLane="1" via=":F1_5_0" dir="s" state="M"/>
    <connection from="EB0EBX500" to="EBX500EBN500" fromLane="0" toLane="0" via=":EBX500_0_0" dir="s" state="M"/>
    <connection from="EB0EBX500" to="EBX500EBN500" fromLane="1" toLane="1" via=":EBX500_0_1" dir="s" state="M"/>
    <connection from="EB0EBX500" to="EBX500EBN500" fromLane="2" toLane="2" via=":EBX500_0_2" dir="s" state="M"/>
    <connection from="EB0EBX500" to="EBX500T500" fromLane="2" toLane="0" via=":EBX500_3_0" dir="s" state="M"/>
    <connection from="EB2600WB2600" to="WB2600WBX2100" fromLane="0" toLane="0" via=":WB2600_0_0" dir="s" state="M"/>
    <connection from="EB2600WB2600" to="WB2600WBX2100" fromLane="0" toLane="1" via=":WB2600_0_1" dir="s" state="M"/>
    <connection from="EB2600WB2600" to="WB2600WBX2100" fromLane="1" toLane="2" via=":WB2600_0_2" dir="s" state="M"/>
    <connection from="EBN1300EBX2100" to="EBX2100EBN2100" fromLane="0" toLane="0" via=":EBX2100_0_0" dir="s" state="M"/>
    <connection from="EBN1300EBX2100" to="EBX2100EBN2100" fromLane="1" toLane="1" via=":EBX2100_0_1" dir="s" state="M"/>
    <connection from="EBN1300EBX2100" to="EBX2100EBN2100" fromLane="2" toLane="2" via=":EBX2100_0_2" dir="s" state="M"/>
    <connection from="EBN1300EBX2100" to="EBX2100T2100" fromLane="2" toLane="0" via=":EBX2100_3_0" dir="s" state="M"/>
    <connection from="EBN2100EB2600" to="EB2600WB2600" fromLane="1" toLane="0" via=":EB2600_0_0" dir="s" state="M"/>
    <connection from="EBN2100EB2600" to="EB2600WB2600" fromLane="2" toLane="1" via=":EB2600_0_1" dir="s" state="M"/>
    <connection from="EBN500EBX1300" to="EBX1300EBN1300" fromLane="0" toLane="0" via=":EBX1300_0_0" dir="s" state="M"/>
    <connection from="EBN500EBX1300" to="EBX1300EBN1300" fromLane="1" toLane="1" via=":EBX1300_0_1" dir="s" state="M"/>
    <connection from="EBN500EBX1300" to="EBX1300EBN1300" fromLane="2" toLane="2" via=":EBX1300_0_2" dir="s" state="M"/>
    <connection from="EBN500EBX1300" to="EBX1300T1300" fromLane="2" toLane="0" via=":EBX1300_3_0" dir="s" state="M"/>
    <connection from="EBX1300EBN1300" to="EBN1300EBX2100" fromLane="0" toLane="0" via=":EBN1300_0_0" dir="s" state="M"/>
    <connection from="EBX1300EBN1300" to="EBN1300EBX2100" fromLane="1" toLane="1" via=":EBN1300_0_1" dir="s" state="M"/>
    <connection from="EBX1300EBN1300" to="EBN1300EBX2100" fromLane="2" toLane="2" via=":EBN1300_0_2" dir="s" state="M"/>
    <connection from="EBX1300T1300" to="T1300WBN1300" fromLane="0" toLane="0" via=":T1300_5_0" tl="T1300" linkIndex="5" dir="r" state="o"/>
    <connection from="EBX1300T1300" to="T1300EBN1300" fromLane="0" toLane="0" via=":T1300_6_0" tl="T1300" linkIndex="6" dir="r" state="o"/>
    <connection from="EBX1300T1300" to="T1300D0" fromLane="0" toLane="1" via=":T1300_7_0" tl="T1300" linkIndex="7" dir="s" state="o"/>
    <connection from="EBX2100EBN2100" to="EBN2100EB2600" fromLane="0" toLane="0" via=":EBN2100_0_0" dir="s" state="M"/>
    <connection from="EBX2100EBN2100" to="EBN2100EB2600" fromLane="1" toLane="1" via=":EBN2100_0_1" dir="s" state="M"/>
    <connection from="EBX2100EBN2100" to="EBN2100EB2600" fromLane="2" toLane="2" via=":EBN2100_0_2" dir="s" state="M"/>
    <connection from="EBX2100T2100" to="T2100WBN2100" fromLane="0" toLane="0" via=":T2100_5_0" tl="T2100" linkIndex="5" dir="r" state="o"/>
    <connection from="EBX2100T2100" to="T2100EBN2100" fromLane="0" toLane="0" via=":T2100_6_0" tl="T2100" linkIndex="6" dir="r" state="o"/>
    <connection from="EBX2100T2100" to="T2100F0" fromLane="0" toLane="1" via=":T2100_7_0" tl="T2100" linkIndex="7" dir="s" state="o"/>
    <connection from="EBX500EBN500" to="EBN500EBX1300" fromLane="0" toLane="0" via=":EBN500_0_0" dir="s" state="M"/>
    <connection from="EBX500EBN500" to="EBN500EBX1300" fromLane="1" toLane="1" via=":EBN500_0_1" dir="s" state="M"/>
    <connection from="EBX500EBN500" to="EBN500EBX1300" fromLane="2" toLane="2" via=":EBN500_0_2" dir="s" state="M"/>
    <connection from="EBX500T500" to="T500WBN500" fromLane="0" toLane="0" via=":T500_5_0" tl="T500" linkIndex="5" dir="r" state="o"/>
    <connection from="EBX500T500" to="T500EBN500" fromLane="0" toLane="0" via=":T500_6_0" tl="T500" linkIndex="6" dir="r" state="o"/>
    <connection from="EBX500T500" to="T500B0" fromLane="0" toLane="1" via=":T500_7_0" tl="T500" linkIndex="7" dir="s" state="o"/>
    <connection from="F0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_2_0" dir="r" state="m"/>
    <connection from="F0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_3_0" dir="s" state="M"/>
    <connection from="F0F1" to="F1G1" fromLane="1" toLane="1" via=":F1_2_0" dir="r" state="m"/>
    <connection from="F0F1" to="F1E1" fromLane="1" toLane="1" via=":F1_3_0" dir="l" state="m"/>
    <connection from="F0G0" to="G0G1" fromLane="1" toLane="1" via=":G0_1_0" dir="l" state="m"/>
    <connection from="F0T2100" to="T2100WBN2100" fromLane="0" toLane="0" via=":T2100_0_0" tl="T2100" linkIndex="0" dir="s" state="O"/>
    <connection from="F0T2100" to="T2100EBN2100" fromLane="1" toLane="0" via=":T2100_1_0" tl="T2100" linkIndex="1" dir="L" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_0_0" dir="s" state="M"/>
    <connection from="F1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_0" dir="l" state="m"/>
    <connection from="F1F0" to="F0E0" fromLane="1" toLane="1" via=":F0_0_0" tl="F0" linkIndex="0" dir="r" state="o"/>
    <connection from="F1F0" to="F0T2100" fromLane="1" toLane="0" via=":F0_1_0" tl="F0" linkIndex="1" dir="s" state="o"/>
    <connection from="F1F0" to="F0T2100" fromLane="1" toLane="1" via=":F0_1_1" tl="F0" linkIndex="2" dir="s" state="o"/>
    <connection from="F1F0" to="F0G0" fromLane="1" toLane="1" via=":F0_3_0" tl="F0" linkIndex="3" dir="l" state="o"/>
    <connection from="F1G1" to="G1G0" fromLane="1" toLane="1" via=":G1_1_0" dir="r" state="m"/>
    <connection from="G0F0" to="F0F1" fromLane="1" toLane="1" via=":F0_4_0" tl="F0" linkIndex="4" dir="r" state="o"/>
    <connection from="G0F0" to="F0E0" fromLane="1" toLane="1" via=":F0_5_0" tl="F0" linkIndex="5" dir="s" state="o"/>
    <connection from="G0F0" to="F0T2100" fromLane="1" toLane="1" via=":F0_6_0" tl="F0" linkIndex="6" dir="l" state="o"/>
    <connection from="G0G1" to="G1F1" fromLane="1" toLane="1" via=":G1_0_0" dir="l" state="M"/>
    <connection from="G1F1" to="F1E1" fromLane="1" toLane="1" via=":F1_0_0" dir="s" state="M"/>
    <connection from="G1F1" to="F1F0" fromLane="1" toLane="1" via=":F1_1_0" dir="l" state="m"/>
    <connection from="G1G0" to="G0F0" fromLane="1" toLane="1" via=":G0_0_0" dir="r" state="M"/>
    <connection from="T1300D0" to="D0E0" fromLane="0" toLane="1" via=":D0_7_0" tl="D0" linkIndex="7" dir="r" state="o"/>
    <connection from="T1300D0" to="D0D1" fromLane="0" toLane="1" via=":D0_8_0" tl="D0" linkIndex="8" dir="s" state="o"/>
    <connection from="T1300D0" to="D0C0" fromLane="1" toLane="1" via=":D0_9_0" tl="D0" linkIndex="9" dir="l" state="o"/>
    <connection from="T1300EBN1300" to="EBN1300EBX2100" fromLane="0" toLane="1" via=":EBN1300_3_0" dir="s" state="m"/>
    <connection from="T1300EBN1300" to="EBN1300EBX2100" fromLane="0" toLane="2" via=":EBN1300_3_1" dir="s" state="m"/>
    <connection from="T1300WBN1300" to="WBN1300WBX500" fromLane="0" toLane="0" via=":WBN1300_0_0" dir="s" state="m"/>
    <connection from="T2100EBN2100" to="EBN2100EB2600" fromLane="0" toLane="1" via=":EBN2100_3_0" dir="s" state="m"/>
    <connection from="T2100EBN2100" to="EBN2100EB2600" fromLane="0" toLane="2" via=":EBN2100_3_1" dir="s" state="m"/>
    <connection from="T2100F0" to="F0G0" fromLane="0" toLane="1" via=":F0_7_0" tl="F0" linkIndex="7" dir="r" state="o"/>
    <connection from="T2100F0" to="F0F1" fromLane="0" toLane="1" via=":F0_8_0" tl="F0" linkIndex="8" dir="s" state="o"/>
    <connection from="T2100F0" to="F0E0" fromLane="1" toLane="1" via=":F0_9_0" tl="F0" linkIndex="9" dir="l" state="o"/>
    <connection from="T2100WBN2100" to="WBN2100WBX1300" fromLane="0" toLane="0" via=":WBN2100_0_0" dir="s" state="m"/>
    <connection from="T500B0" to="B0C0" fromLane="0" toLane="1" via=":B0_7_0" tl="B0" linkIndex="7" dir="r" state="o"/>
    <connection from="T500B0" to="B0B1" fromLane="0" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="s" state="o"/>
    <connection from="T500B0" to="B0A0" fromLane="1" toLane="1" via=":B0_9_0" tl="B0" linkIndex="9" dir="l" state="o"/>
    <connection from="T500EBN500" to="EBN500EBX1300" fromLane="0" toLane="1" via=":EBN500_3_0" dir="s" state="m"/>
    <connection from="T500EBN500" to="EBN500EBX1300" fromLane="0" toLane="2" via=":EBN500_3_1" dir="s" state="m"/>
    <connection from="T500WBN500" to="WBN500WB0" fromLane="0" toLane="0" via=":WBN500_0_0" dir="s" state="m"/>
    <connection from="WB0EB0" to="EB0EBX500" fromLane="0" toLane="0" via=":EB0_0_0" dir="s" state="M"/>
    <connection from="WB0EB0" to="EB0EBX500" fromLane="1" toLane="1" via=":EB0_0_1" dir="s" state="M"/>
    <connection from="WB0EB0" to="EB0EBX500" fromLane="1" toLane="2" via=":EB0_0_2" dir="s" state="M"/>
    <connection from="WB2600WBX2100" to="WBX2100T2100" fromLane="0" toLane="0" via=":WBX2100_0_0" dir="s" state="M"/>
    <connection from="WB2600WBX2100" to="WBX2100WBN2100" fromLane="0" toLane="0" via=":WBX2100_1_0" dir="s" state="M"/>
    <connection from="WB2600WBX2100" to="WBX2100WBN2100" fromLane="1" toLane="1" via=":WBX2100_1_1" dir="s" state="M"/>
    <connection from="WB2600WBX2100" to="WBX2100WBN2100" fromLane="2" toLane="2" via=":WBX2100_1_2" dir="s" state="M"/>
    <connection from="WBN1300WBX500" to="WBX500T500" fromLane="0" toLane="0" via=":WBX500_0_0" dir="s" state="M"/>
    <connection from="WBN1300WBX500" to="WBX500WBN500" fromLane="0" toLane="0" via=":WBX500_1_0" dir="s" state="M"/>
    <connection from="WBN1300WBX500" to="WBX500WBN500" fromLane="1" toLane="1" via=":WBX500_1_1" dir="s" state="M"/>
    <connection from="WBN1300WBX500" to="WBX500WBN500" fromLane="2" toLane="2" via=":WBX500_1_2" dir="s" state="M"/>
    <connection from="WBN2100WBX1300" to="WBX1300T1300" fromLane="0" toLane="0" via=":WBX1300_0_0" dir="s" state="M"/>
    <connection from="WBN2100WBX1300" to="WBX1300WBN1300" fromLane="0" toLane="0" via=":WBX1300_1_0" dir="s" state="M"/>
    <connection from="WBN2100WBX1300" to="WBX1300WBN1300" fromLane="1" toLane="1" via=":WBX1300_1_1" dir="s" state="M"/>
    <connection from="WBN2100WBX1300" to="WBX1300WBN1300" fromLane="2" toLane="2" via=":WBX1300_1_2" dir="s" state="M"/>
    <connection from="WBN500WB0" to="WB0EB0" fromLane="1" toLane="0" via=":WB0_0_0" dir="s" state="M"/>
    <connection from="WBN500WB0" to="WB0EB0" fromLane="2" toLane="1" via=":WB0_0_1" dir="s" state="M"/>
    <connection from="WBX1300T1300" to="T1300EBN1300" fromLane="0" toLane="0" via=":T1300_2_0" tl="T1300" linkIndex="2" dir="r" state="O"/>
    <connection from="WBX1300T1300" to="T1300D0" fromLane="0" toLane="0" via=":T1300_3_0" tl="T1300" linkIndex="3" dir="s" state="O"/>
    <connection from="WBX1300T1300" to="T1300WBN1300" fromLane="0" toLane="0" via=":T1300_4_0" tl="T1300" linkIndex="4" dir="l" state="o"/>
    <connection from="WBX1300WBN1300" to="WBN1300WBX500" fromLane="0" toLane="0" via=":WBN1300_1_0" dir="s" state="M"/>
    <connection from="WBX1300WBN1300" to="WBN1300WBX500" fromLane="1" toLane="1" via=":WBN1300_1_1" dir="s" state="M"/>
    <connection from="WBX1300WBN1300" to="WBN1300WBX500" fromLane="2" toLane="2" via=":WBN1300_1_2" dir="s" state="M"/>
    <connection from="WBX2100T2100" to="T2100EBN2100" fromLane="0" toLane="0" via=":T2100_2_0" tl="T2100" linkIndex="2" dir="r" state="O"/>
    <connection from="WBX2100T2100" to="T2100F0" fromLane="0" toLane="0" via=":T2100_3_0" tl="T2100" linkIndex="3" dir="s" state="O"/>
    <connection from="WBX2100T2100" to="T2100WBN2100" fromLane="0" toLane="0" via=":T2100_4_0" tl="T2100" linkIndex="4" dir="l" state="o"/>
    <connection from="WBX2100WBN2100" to="WBN2100WBX1300" fromLane="0" toLane="0" via=":WBN2100_1_0" dir="s" state="M"/>
    <connection from="WBX2100WBN2100" to="WBN2100WBX1300" fromLane="1" toLane="1" via=":WBN2100_1_1" dir="s" state="M"/>
    <connection from="WBX2100WBN2100" to="WBN2100WBX1300" fromLane="2" toLane="2" via=":WBN2100_1_2" dir="s" state="M"/>
    <connection from="WBX500T500" to="T500EBN500" fromLane="0" toLane="0" via=":T500_2_0" tl="T500" linkIndex="2" dir="r" state="O"/>
    <connection from="WBX500T500" to="T500B0" fromLane="0" toLane="0" via=":T500_3_0" tl="T500" linkIndex="3" dir="s" state="O"/>
    <connection from="WBX500T500" to="T500WBN500" fromLane="0" toLane="0" via=":T500_4_0" tl="T500" linkIndex="4" dir="l" state="o"/>
    <connection from="WBX500WBN500" to="WBN500WB0" fromLane="0" toLane="0" via=":WBN500_1_0" dir="s" state="M"/>
    <connection from="WBX500WBN500" to="WBN500WB0" fromLane="1" toLane="1" via=":WBN500_1_1" dir="s" state="M"/>
    <connection from="WBX500WBN500" to="WBN500WB0" fromLane="2" toLane="2" via=":WBN500_1_2" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" via=":B0_13_0" dir="r" state="m"/>
    <connection from=":B0_13" to="B0A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_1" to="B0T500" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0T500" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="1" via=":B0_14_0" dir="l" state="m"/>
    <connection from=":B0_14" to="B0C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="1" via=":B0_15_0" dir="r" state="m"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_6" to="B0T500" fromLane="0" toLane="1" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0T500" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_7" to="B0C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_9" to="B0A0" fromLane="0" toLane="1" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0A0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_10" to="B0T500" fromLane="0" toLane="0" via=":B0_18_0" dir="r" state="m"/>
    <connection from=":B0_18" to="B0T500" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":B0_11" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_12" to="B0B1" fromLane="0" toLane="1" via=":B0_19_0" dir="l" state="m"/>
    <connection from=":B0_19" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" via=":B1_6_0" dir="l" state="m"/>
    <connection from=":B1_6" to="B1B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_3" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B0" fromLane="0" toLane="1" via=":B1_7_0" dir="r" state="m"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_5" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" via=":C0_6_0" dir="r" state="m"/>
    <connection from=":C0_6" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="1" via=":C0_7_0" dir="l" state="m"/>
    <connection from=":C0_7" to="C0C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" via=":C1_6_0" dir="l" state="m"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_3" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C0" fromLane="0" toLane="1" via=":C1_7_0" dir="r" state="m"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_5" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" via=":D0_13_0" dir="r" state="m"/>
    <connection from=":D0_13" to="D0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_1" to="D0T1300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0T1300" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="1" via=":D0_14_0" dir="l" state="m"/>
    <connection from=":D0_14" to="D0E0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="1" via=":D0_15_0" dir="r" state="m"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_6" to="D0T1300" fromLane="0" toLane="1" via=":D0_16_0" dir="l" state="m"/>
    <connection from=":D0_16" to="D0T1300" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D0_7" to="D0E0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_8" to="D0D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_9" to="D0C0" fromLane="0" toLane="1" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D0_10" to="D0T1300" fromLane="0" toLane="0" via=":D0_18_0" dir="r" state="m"/>
    <connection from=":D0_18" to="D0T1300" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":D0_11" to="D0E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_12" to="D0D1" fromLane="0" toLane="1" via=":D0_19_0" dir="l" state="m"/>
    <connection from=":D0_19" to="D0D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" via=":D1_6_0" dir="l" state="m"/>
    <connection from=":D1_6" to="D1D0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_3" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D0" fromLane="0" toLane="1" via=":D1_7_0" dir="r" state="m"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_5" to="D1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E0_1" to="E0F0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="1" via=":E0_6_0" dir="r" state="m"/>
    <connection from=":E0_6" to="E0E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_3" to="E0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_4" to="E0F0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_5" to="E0E1" fromLane="0" toLane="1" via=":E0_7_0" dir="l" state="m"/>
    <connection from=":E0_7" to="E0E1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="1" via=":E1_6_0" dir="l" state="m"/>
    <connection from=":E1_6" to="E1E0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E1_2" to="E1F1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E1_3" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E0" fromLane="0" toLane="1" via=":E1_7_0" dir="r" state="m"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_5" to="E1F1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EB0_0" to="EB0EBX500" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EB0_0" to="EB0EBX500" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EB0_0" to="EB0EBX500" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":EB2600_0" to="EB2600WB2600" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EB2600_0" to="EB2600WB2600" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EBN1300_0" to="EBN1300EBX2100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EBN1300_0" to="EBN1300EBX2100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EBN1300_0" to="EBN1300EBX2100" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":EBN1300_3" to="EBN1300EBX2100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EBN1300_3" to="EBN1300EBX2100" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":EBN2100_0" to="EBN2100EB2600" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EBN2100_0" to="EBN2100EB2600" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EBN2100_0" to="EBN2100EB2600" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":EBN2100_3" to="EBN2100EB2600" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EBN2100_3" to="EBN2100EB2600" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":EBN500_0" to="EBN500EBX1300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EBN500_0" to="EBN500EBX1300" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EBN500_0" to="EBN500EBX1300" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":EBN500_3" to="EBN500EBX1300" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EBN500_3" to="EBN500EBX1300" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":EBX1300_0" to="EBX1300EBN1300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EBX1300_0" to="EBX1300EBN1300" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EBX1300_0" to="EBX1300EBN1300" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":EBX1300_3" to="EBX1300T1300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EBX2100_0" to="EBX2100EBN2100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EBX2100_0" to="EBX2100EBN2100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EBX2100_0" to="EBX2100EBN2100" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":EBX2100_3" to="EBX2100T2100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EBX500_0" to="EBX500EBN500" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EBX500_0" to="EBX500EBN500" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EBX500_0" to="EBX500EBN500" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":EBX500_3" to="EBX500T500" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="1" via=":F0_13_0" dir="r" state="m"/>
    <connection from=":F0_13" to="F0E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F0_1" to="F0T2100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_1" to="F0T2100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F0_3" to="F0G0" fromLane="0" toLane="1" via=":F0_14_0" dir="l" state="m"/>
    <connection from=":F0_14" to="F0G0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":F0_4" to="F0F1" fromLane="0" toLane="1" via=":F0_15_0" dir="r" state="m"/>
    <connection from=":F0_15" to="F0F1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F0_5" to="F0E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F0_6" to="F0T2100" fromLane="0" toLane="1" via=":F0_16_0" dir="l" state="m"/>
    <connection from=":F0_16" to="F0T2100" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":F0_7" to="F0G0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F0_8" to="F0F1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F0_9" to="F0E0" fromLane="0" toLane="1" via=":F0_17_0" dir="l" state="m"/>
    <connection from=":F0_17" to="F0E0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":F0_10" to="F0T2100" fromLane="0" toLane="0" via=":F0_18_0" dir="r" state="m"/>
    <connection from=":F0_18" to="F0T2100" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":F0_11" to="F0G0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F0_12" to="F0F1" fromLane="0" toLane="1" via=":F0_19_0" dir="l" state="m"/>
    <connection from=":F0_19" to="F0F1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="0" toLane="1" via=":F1_6_0" dir="l" state="m"/>
    <connection from=":F1_6" to="F1F0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":F1_2" to="F1G1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":F1_3" to="F1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":F1_4" to="F1F0" fromLane="0" toLane="1" via=":F1_7_0" dir="r" state="m"/>
    <connection from=":F1_7" to="F1F0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":F1_5" to="F1G1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":G0_0" to="G0F0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":G0_1" to="G0G1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_0" to="G1F1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G1_1" to="G1G0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T1300_0" to="T1300WBN1300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1300_1" to="T1300EBN1300" fromLane="0" toLane="0" via=":T1300_8_0" dir="L" state="m"/>
    <connection from=":T1300_8" to="T1300EBN1300" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":T1300_2" to="T1300EBN1300" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T1300_3" to="T1300D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1300_4" to="T1300WBN1300" fromLane="0" toLane="0" via=":T1300_9_0" dir="l" state="m"/>
    <connection from=":T1300_9" to="T1300WBN1300" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":T1300_5" to="T1300WBN1300" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T1300_6" to="T1300EBN1300" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T1300_7" to="T1300D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2100_0" to="T2100WBN2100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2100_1" to="T2100EBN2100" fromLane="0" toLane="0" via=":T2100_8_0" dir="L" state="m"/>
    <connection from=":T2100_8" to="T2100EBN2100" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":T2100_2" to="T2100EBN2100" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T2100_3" to="T2100F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2100_4" to="T2100WBN2100" fromLane="0" toLane="0" via=":T2100_9_0" dir="l" state="m"/>
    <connection from=":T2100_9" to="T2100WBN2100" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":T2100_5" to="T2100WBN2100" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T2100_6" to="T2100EBN2100" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T2100_7" to="T2100F0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T500_0" to="T500WBN500" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T500_1" to="T500EBN500" fromLane="0" toLane="0" via=":T500_8_0" dir="L" state="m"/>
    <connection from=":T500_8" to="T500EBN500" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":T500_2" to="T500EBN500" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T500_3" to="T500B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T500_4" to="T500WBN500" fromLane="0" toLane="0" via=":T500_9_0" dir="l" state="m"/>
    <connection from=":T500_9" to="T500WBN500" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":T500_5" to="T500WBN500" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T500_6" to="T500EBN500" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":T500_7" to="T500B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":WB0_0" to="WB0EB0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WB0_0" to="WB0EB0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":WB2600_0" to="WB2600WBX2100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WB2600_0" to="WB2600WBX2100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":WB2600_0" to="WB2600WBX2100" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":WBN1300_0" to="WBN1300WBX500" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBN1300_1" to="WBN1300WBX500" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBN1300_1" to="WBN1300WBX500" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":WBN1300_1" to="WBN1300WBX500" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":WBN2100_0" to="WBN2100WBX1300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBN2100_1" to="WBN2100WBX1300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBN2100_1" to="WBN2100WBX1300" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":WBN2100_1" to="WBN2100WBX1300" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":WBN500_0" to="WBN500WB0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBN500_1" to="WBN500WB0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBN500_1" to="WBN500WB0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":WBN500_1" to="WBN500WB0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":WBX1300_0" to="WBX1300T1300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBX1300_1" to="WBX1300WBN1300" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBX1300_1" to="WBX1300WBN1300" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":WBX1300_1" to="WBX1300WBN1300" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":WBX2100_0" to="WBX2100T2100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBX2100_1" to="WBX2100WBN2100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBX2100_1" to="WBX2100WBN2100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":WBX2100_1" to="WBX2100WBN2100" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":WBX500_0" to="WBX500T500" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBX500_1" to="WBX500WBN500" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":WBX500_1" to="WBX500WBN500" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":WBX500_1" to="WBX500WBN500" fromLane="2" toLane="2" dir="s" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w1" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c3" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c3" fromLane="0" toLane="0" tl="B0" linkIndex="16" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" tl="B0" linkIndex="13" dir="s" state="M"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" tl="B0" linkIndex="14" dir="s" state="M"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w3" to=":B0_c2" fromLane="0" toLane="0" tl="B0" linkIndex="15" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w1" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w2" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":C1_w0" to=":C1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w1" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w2" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c1" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c2" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c3" to=":D0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to=":D0_c3" fromLane="0" toLane="0" tl="D0" linkIndex="16" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" tl="D0" linkIndex="13" dir="s" state="M"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w2" to=":D0_c1" fromLane="0" toLane="0" tl="D0" linkIndex="14" dir="s" state="M"/>
    <connection from=":D0_w2" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w3" to=":D0_c2" fromLane="0" toLane="0" tl="D0" linkIndex="15" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w1" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":D1_w2" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c1" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c2" to=":E0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w0" to=":E0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E0_w0" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w1" to=":E0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E0_w1" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F0E0" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w2" to=":E0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E0_w2" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0E0" to=":E0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c0" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c2" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to=":E1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E1_w0" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w1" to=":E1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E1_w1" to="E1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0E1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w2" to=":E1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":E1_w2" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1E1" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_c0" to=":F0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_c1" to=":F0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_c2" to=":F0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_c3" to=":F0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_w0" to=":F0_c3" fromLane="0" toLane="0" tl="F0" linkIndex="16" dir="s" state="M"/>
    <connection from=":F0_w0" to="F0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1F0" to=":F0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_w1" to=":F0_c0" fromLane="0" toLane="0" tl="F0" linkIndex="13" dir="s" state="M"/>
    <connection from=":F0_w1" to="F0F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="G0F0" to=":F0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_w2" to=":F0_c1" fromLane="0" toLane="0" tl="F0" linkIndex="14" dir="s" state="M"/>
    <connection from=":F0_w2" to="F0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_w3" to=":F0_c2" fromLane="0" toLane="0" tl="F0" linkIndex="15" dir="s" state="M"/>
    <connection from="E0F0" to=":F0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c0" to=":F1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c1" to=":F1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_c2" to=":F1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w0" to=":F1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":F1_w0" to="F1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="G1F1" to=":F1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w1" to=":F1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":F1_w1" to="F1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F0F1" to=":F1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_w2" to=":F1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":F1_w2" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1F1" to=":F1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_c0" to=":G0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_w0" to="G0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="G1G0" to=":G0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_w1" to=":G0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":G0_w1" to="G0G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F0G0" to=":G0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_c0" to=":G1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_w0" to="G1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="G0G1" to=":G1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_w1" to=":G1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":G1_w1" to="G1G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F1G1" to=":G1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
