<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by tat-sumo (src/net/build.rs) from sumo-nets/town07/town07.netccfg with Eclipse SUMO netconvert 1.28.0.
     Do not edit: edit the sources (see sumo-nets/gen_towns.py) and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="86.77,39.92,980.00,880.12" origBoundary="86.77,39.92,980.00,880.12" projParameter="!"/>

    <type id="rural" priority="4" numLanes="1" speed="22.22" disallow="pedestrian" width="3.00"/>
    <type id="rural_minor" priority="2" numLanes="1" speed="16.67" disallow="pedestrian" width="3.00"/>
    <type id="village" priority="3" numLanes="1" speed="13.89" width="3.00" sidewalkWidth="1.50"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="12.66" length="11.60" width="3.00" shape="398.50,407.00 398.41,403.50 397.98,400.99 396.96,398.80 395.12,396.26"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="7.86" length="13.71" width="3.00" shape="398.50,407.00 399.03,403.28 400.62,400.62 403.28,399.03 407.00,398.50"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" disallow="pedestrian" speed="6.43" length="8.87" width="3.00" shape="407.00,401.50 404.59,401.84 402.88,402.88 401.84,404.59 401.50,407.00"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" disallow="pedestrian" speed="10.95" length="13.44" width="3.00" shape="407.00,401.50 403.36,401.17 400.17,400.19 397.42,398.55 395.12,396.26"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian" speed="9.83" length="10.74" width="3.00" shape="397.47,394.40 399.29,396.19 401.48,397.47 404.05,398.24 407.00,398.50"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" disallow="pedestrian" speed="13.67" length="13.58" width="3.00" shape="397.47,394.40 399.41,397.09 400.65,399.69 401.31,402.79 401.50,407.00"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="403.00,405.00 397.00,405.00" outlineShape="403.00,407.00 397.00,407.00 397.00,404.77 396.92,403.07 407.00,403.00 405.78,403.11 404.78,403.44 404.00,404.00 403.44,404.78 403.11,405.78"/>
    </edge>
    <edge id=":A0_c1" function="crossing" crossingEdges="A0B0 B0A0">
        <lane id=":A0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="405.00,397.00 405.00,403.00" outlineShape="407.00,397.00 407.00,403.00 403.00,407.00 404.50,407.00 407.00,404.50 407.00,403.00 403.00,407.00 403.00,396.40 403.61,396.61 405.23,396.90"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="395.50,407.00 397.00,407.00 397.00,404.77 396.92,403.07 396.67,401.68 396.16,400.38 395.28,398.96"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="403.00,407.00 404.50,407.00 407.00,404.50 407.00,403.00 405.78,403.11 404.78,403.44 404.00,404.00 403.44,404.78 403.11,405.78"/>
    </edge>
    <edge id=":A0_w2" function="walkingarea">
        <lane id=":A0_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="407.00,397.00 407.00,395.50 399.66,394.55 400.82,395.43 402.14,396.12 403.61,396.61 405.23,396.90"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="9.34" length="10.61" width="3.00" shape="407.00,501.50 404.09,501.77 401.59,502.59 399.48,503.94 397.78,505.85"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="7.86" length="13.71" width="3.00" shape="407.00,501.50 403.28,500.97 400.62,499.38 399.03,496.72 398.50,493.00"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="6.43" length="8.87" width="3.00" shape="401.50,493.00 401.84,495.41 402.88,497.12 404.59,498.16 407.00,498.50"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="14.92" length="13.66" width="3.00" shape="401.50,493.00 401.32,497.25 400.71,500.39 399.56,503.04 397.78,505.85"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="13.92" length="11.87" width="3.00" shape="395.31,504.14 397.01,501.48 397.97,499.20 398.40,496.61 398.50,493.00"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="10.48" length="13.51" width="3.00" shape="395.31,504.14 397.50,501.67 400.18,499.91 403.35,498.85 407.00,498.50"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="405.00,497.00 405.00,503.00" outlineShape="407.00,497.00 407.00,503.00 405.27,503.10 403.70,503.41 403.00,503.67 403.00,493.00 403.11,494.22 403.44,495.22 404.00,496.00 404.78,496.56 405.78,496.89"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="397.00,495.00 403.00,495.00" outlineShape="397.00,493.00 403.00,493.00 407.00,497.00 407.00,495.50 404.50,493.00 403.00,493.00 407.00,497.00 396.92,497.00 396.99,495.31"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="407.00,504.50 407.00,503.00 405.27,503.10 403.70,503.41 402.29,503.92 401.04,504.64 399.94,505.57"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="407.00,497.00 407.00,495.50 404.50,493.00 403.00,493.00 403.11,494.22 403.44,495.22 404.00,496.00 404.78,496.56 405.78,496.89"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="397.00,493.00 395.50,493.00 395.35,501.37 396.19,499.85 396.68,498.50 396.92,497.06 396.99,495.31"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.43" length="8.87" width="3.00" shape="498.50,407.00 498.16,404.59 497.12,402.88 495.41,401.84 493.00,401.50"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="15.28" length="14.24" width="3.00" shape="498.50,407.00 498.44,402.48 498.25,399.10 497.92,396.12 497.46,392.81"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="7.86" length="13.71" width="3.00" shape="498.50,407.00 499.03,403.28 500.62,400.62 503.28,399.03 507.00,398.50"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="6.43" length="8.87" width="3.00" shape="507.00,401.50 504.59,401.84 502.88,402.88 501.84,404.59 501.50,407.00"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.00" shape="507.00,401.50 493.00,401.50"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="8.45" length="14.29" width="3.00" shape="507.00,401.50 503.29,400.96 500.47,399.33 498.52,396.61 497.46,392.81"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="7.14" length="9.93" width="3.00" shape="500.43,392.39 501.17,395.06 502.51,396.97 504.45,398.12 507.00,398.50"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="15.28" length="14.66" width="3.00" shape="500.43,392.39 500.90,395.73 501.23,398.81 501.43,402.32 501.50,407.00"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="7.54" length="13.88" width="3.00" shape="500.43,392.39 500.45,396.38 499.22,399.22 496.74,400.93 493.00,401.50"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="6.04" length="8.53" width="3.00" shape="493.00,398.50 495.26,398.14 496.75,397.08 497.49,395.30 497.46,392.81"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.00" shape="493.00,398.50 507.00,398.50"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian" speed="7.86" length="13.71" width="3.00" shape="493.00,398.50 496.72,399.03 499.38,400.62 500.97,403.28 501.50,407.00"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="503.00,405.00 497.00,405.00" outlineShape="503.00,407.00 497.00,407.00 493.00,403.00 493.00,404.50 495.50,407.00 497.00,407.00 493.00,403.00 507.00,403.00 505.78,403.11 504.78,403.44 504.00,404.00 503.44,404.78 503.11,405.78"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="505.00,397.00 505.00,403.00" outlineShape="507.00,397.00 507.00,403.00 503.00,407.00 504.50,407.00 507.00,404.50 507.00,403.00 503.00,407.00 503.00,395.13 503.53,395.80 504.48,396.46 505.64,396.87"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="495.00,403.00 495.00,397.00" outlineShape="493.00,403.00 493.00,397.00 494.07,396.89 494.91,396.56 495.52,396.01 495.90,395.23 495.96,394.84 497.00,397.00 497.00,403.00 496.67,405.11 496.56,404.78 496.00,404.00 495.22,403.44 494.22,403.11"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="493.00,403.00 493.00,404.50 495.50,407.00 497.00,407.00 496.89,405.78 496.56,404.78 496.00,404.00 495.22,403.44 494.22,403.11"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="503.00,407.00 504.50,407.00 507.00,404.50 507.00,403.00 505.78,403.11 504.78,403.44 504.00,404.00 503.44,404.78 503.11,405.78"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="507.00,397.00 507.00,395.50 502.25,393.65 502.79,394.86 503.53,395.80 504.48,396.46 505.64,396.87"/>
    </edge>
    <edge id=":B0_w3" function="walkingarea">
        <lane id=":B0_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="493.00,395.50 493.00,397.00 494.07,396.89 494.91,396.56 495.52,396.01 495.90,395.23 496.05,394.24"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.80" length="9.44" width="3.00" shape="499.06,507.34 498.51,504.78 497.32,502.96 495.48,501.86 493.00,501.50"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="15.28" length="14.35" width="3.00" shape="499.06,507.34 498.50,493.00"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="7.67" length="13.80" width="3.00" shape="499.06,507.34 499.30,503.47 500.70,500.71 503.27,499.05 507.00,498.50"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="6.21" length="8.68" width="3.00" shape="507.00,501.50 504.67,501.85 503.07,502.90 502.20,504.65 502.05,507.11"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.00" shape="507.00,501.50 493.00,501.50"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="7.86" length="13.71" width="3.00" shape="507.00,501.50 503.28,500.97 500.62,499.38 499.03,496.72 498.50,493.00"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="6.43" length="8.87" width="3.00" shape="501.50,493.00 501.84,495.41 502.88,497.12 504.59,498.16 507.00,498.50"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="15.28" length="14.12" width="3.00" shape="501.50,493.00 502.05,507.11"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="7.86" length="13.71" width="3.00" shape="501.50,493.00 500.97,496.72 499.38,499.38 496.72,500.97 493.00,501.50"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="6.43" length="8.87" width="3.00" shape="493.00,498.50 495.41,498.16 497.12,497.12 498.16,495.41 498.50,493.00"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.00" shape="493.00,498.50 507.00,498.50"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="8.16" length="14.01" width="3.00" shape="493.00,498.50 496.71,499.04 499.46,500.65 501.24,503.34 502.05,507.11"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="505.00,497.00 505.00,503.00" outlineShape="507.00,497.00 507.00,503.00 505.86,503.11 504.94,503.44 504.26,504.00 503.79,504.77 503.70,505.17 503.00,503.00 503.00,497.00 503.33,494.89 503.44,495.22 504.00,496.00 504.78,496.56 505.78,496.89"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="497.00,495.00 503.00,495.00" outlineShape="497.00,493.00 503.00,493.00 507.00,497.00 507.00,495.50 504.50,493.00 503.00,493.00 507.00,497.00 493.00,497.00 494.22,496.89 495.22,496.56 496.00,496.00 496.56,495.22 496.89,494.22"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="495.00,503.00 495.00,497.00" outlineShape="493.00,503.00 493.00,497.00 497.00,493.00 495.50,493.00 493.00,495.50 493.00,497.00 497.00,493.00 497.00,505.22 496.90,504.98 496.25,504.11 495.38,503.49 494.30,503.12"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="507.00,504.50 507.00,503.00 505.86,503.11 504.94,503.44 504.26,504.00 503.79,504.77 503.56,505.77"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="507.00,497.00 507.00,495.50 504.50,493.00 503.00,493.00 503.11,494.22 503.44,495.22 504.00,496.00 504.78,496.56 505.78,496.89"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="497.00,493.00 495.50,493.00 493.00,495.50 493.00,497.00 494.22,496.89 495.22,496.56 496.00,496.00 496.56,495.22 496.89,494.22"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="493.00,503.00 493.00,504.50 497.34,506.09 496.90,504.98 496.25,504.11 495.38,503.49 494.30,503.12"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.43" length="8.87" width="3.00" shape="598.50,407.00 598.16,404.59 597.12,402.88 595.41,401.84 593.00,401.50"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="12.86" length="13.54" width="3.00" shape="598.50,407.00 598.70,402.82 599.40,399.73 600.72,397.18 602.78,394.58"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="11.83" length="11.40" width="3.00" shape="605.03,396.57 603.08,399.01 602.02,401.13 601.59,403.57 601.50,407.00"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="11.40" length="13.40" width="3.00" shape="605.03,396.57 602.65,398.73 599.85,400.27 596.63,401.19 593.00,401.50"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="10.30" length="10.86" width="3.00" shape="593.00,398.50 595.98,398.26 598.61,397.52 600.87,396.30 602.78,394.58"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="7.86" length="13.71" width="3.00" shape="593.00,398.50 596.72,399.03 599.38,400.62 600.97,403.28 601.50,407.00"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="603.00,405.00 597.00,405.00" outlineShape="603.00,407.00 597.00,407.00 593.00,403.00 593.00,404.50 595.50,407.00 597.00,407.00 593.00,403.00 603.12,403.00 603.09,403.17 603.00,404.83"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="595.00,403.00 595.00,397.00" outlineShape="593.00,403.00 593.00,397.00 594.81,396.91 596.47,396.62 597.00,396.46 597.00,407.00 596.89,405.78 596.56,404.78 596.00,404.00 595.22,403.44 594.22,403.11"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="593.00,403.00 593.00,404.50 595.50,407.00 597.00,407.00 596.89,405.78 596.56,404.78 596.00,404.00 595.22,403.44 594.22,403.11"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="603.00,407.00 604.50,407.00 604.78,399.21 603.87,400.56 603.34,401.81 603.09,403.17 603.00,404.83"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="593.00,395.50 593.00,397.00 594.81,396.91 596.47,396.62 597.99,396.15 599.36,395.48 600.58,394.63"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="10.24" length="10.84" width="3.00" shape="602.75,505.44 600.85,503.72 598.60,502.48 595.98,501.75 593.00,501.50"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="12.96" length="13.54" width="3.00" shape="602.75,505.44 600.70,502.83 599.39,500.27 598.70,497.19 598.50,493.00"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="11.93" length="11.43" width="3.00" shape="601.50,493.00 601.59,496.43 602.02,498.89 603.08,501.02 605.01,503.47"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="7.86" length="13.71" width="3.00" shape="601.50,493.00 600.97,496.72 599.38,499.38 596.72,500.97 593.00,501.50"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="6.43" length="8.87" width="3.00" shape="593.00,498.50 595.41,498.16 597.12,497.12 598.16,495.41 598.50,493.00"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="11.34" length="13.40" width="3.00" shape="593.00,498.50 596.63,498.81 599.84,499.74 602.64,501.30 605.01,503.47"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="597.00,495.00 603.00,495.00" outlineShape="597.00,493.00 603.00,493.00 603.00,495.18 603.09,496.84 603.12,497.00 593.00,497.00 594.22,496.89 595.22,496.56 596.00,496.00 596.56,495.22 596.89,494.22"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="595.00,503.00 595.00,497.00" outlineShape="593.00,503.00 593.00,497.00 597.00,493.00 595.50,493.00 593.00,495.50 593.00,497.00 597.00,493.00 597.00,503.55 596.46,503.38 594.80,503.10"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="604.50,493.00 603.00,493.00 603.00,495.18 603.09,496.84 603.34,498.20 603.87,499.46 604.77,500.82"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="597.00,493.00 595.50,493.00 593.00,495.50 593.00,497.00 594.22,496.89 595.22,496.56 596.00,496.00 596.56,495.22 596.89,494.22"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.14" width="4.00" shape="593.00,503.00 593.00,504.50 600.55,505.38 599.33,504.52 597.97,503.86 596.46,503.38 594.80,503.10"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" disallow="pedestrian" speed="6.41" length="12.26" width="3.00" shape="110.27,128.87 106.30,126.58 103.38,125.87 101.52,126.76 100.71,129.24"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" disallow="pedestrian" speed="7.45" length="21.16" width="3.00" shape="110.27,128.87 104.84,124.34 103.56,121.08 106.43,119.08 113.47,118.35"/>
    </edge>
    <edge id=":F1_2" function="internal">
        <lane id=":F1_2_0" index="0" disallow="pedestrian" speed="5.36" length="10.15" width="3.00" shape="113.50,121.35 110.13,121.70 108.75,122.66 109.36,124.22 111.97,126.39"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" disallow="pedestrian" speed="8.92" length="16.61" width="3.00" shape="113.50,121.35 108.16,121.89 104.24,123.39 101.76,125.84 100.71,129.24"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" disallow="pedestrian" speed="9.99" length="21.09" width="3.00" shape="97.72,128.98 99.04,124.39 102.11,121.09 106.92,119.08 113.47,118.35"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" disallow="pedestrian" speed="7.87" length="7.16" width="3.00" shape="97.72,128.98 98.99,124.44 100.99,123.05"/>
    </edge>
    <edge id=":F1_6" function="internal">
        <lane id=":F1_6_0" index="0" disallow="pedestrian" speed="7.87" length="12.04" width="3.00" shape="100.99,123.05 101.79,122.50 106.11,123.15 111.97,126.39"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" disallow="pedestrian" speed="10.40" length="19.82" width="3.00" shape="161.68,781.77 155.90,781.03 151.43,779.09 148.28,775.97 146.44,771.65"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" disallow="pedestrian" speed="7.27" length="8.45" width="3.00" shape="161.68,781.77 155.60,780.97 153.75,779.56"/>
    </edge>
    <edge id=":F2_6" function="internal">
        <lane id=":F2_6_0" index="0" disallow="pedestrian" speed="7.27" length="10.52" width="3.00" shape="153.75,779.56 152.93,778.94 153.67,775.67 157.83,771.16"/>
    </edge>
    <edge id=":F2_2" function="internal">
        <lane id=":F2_2_0" index="0" disallow="pedestrian" speed="5.36" length="9.57" width="3.00" shape="159.80,773.41 157.71,775.69 157.33,777.34 158.68,778.37 161.74,778.77"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" disallow="pedestrian" speed="7.67" length="17.82" width="3.00" shape="159.80,773.41 154.96,776.81 151.12,777.65 148.28,775.93 146.44,771.65"/>
    </edge>
    <edge id=":F2_4" function="internal">
        <lane id=":F2_4_0" index="0" disallow="pedestrian" speed="6.16" length="11.01" width="3.00" shape="149.35,770.95 150.45,773.32 152.23,774.15 154.69,773.43 157.83,771.16"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" disallow="pedestrian" speed="9.34" length="15.86" width="3.00" shape="149.35,770.95 150.81,774.28 153.37,776.69 157.01,778.19 161.74,778.77"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" disallow="pedestrian" speed="9.57" length="20.46" width="3.00" shape="978.46,808.52 979.20,814.20 978.05,818.76 975.01,822.19 970.07,824.49"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" disallow="pedestrian" speed="7.26" length="8.92" width="3.00" shape="978.46,808.52 979.38,814.46 978.33,817.17"/>
    </edge>
    <edge id=":F3_6" function="internal">
        <lane id=":F3_6_0" index="0" disallow="pedestrian" speed="7.26" length="9.79" width="3.00" shape="978.33,817.17 978.18,817.57 974.85,817.86 969.40,815.32"/>
    </edge>
    <edge id=":F3_2" function="internal">
        <lane id=":F3_2_0" index="0" disallow="pedestrian" speed="5.37" length="9.51" width="3.00" shape="970.96,812.76 973.73,814.05 975.42,813.90 976.03,812.32 975.56,809.30"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" disallow="pedestrian" speed="7.30" length="18.33" width="3.00" shape="970.96,812.76 975.67,816.39 977.10,819.55 975.23,822.25 970.07,824.49"/>
    </edge>
    <edge id=":F3_4" function="internal">
        <lane id=":F3_4_0" index="0" disallow="pedestrian" speed="5.51" length="9.77" width="3.00" shape="969.23,821.61 971.90,820.43 972.82,818.99 971.98,817.29 969.40,815.32"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" disallow="pedestrian" speed="8.44" length="15.71" width="3.00" shape="969.23,821.61 972.98,819.85 975.28,817.21 976.14,813.70 975.56,809.30"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" disallow="pedestrian" speed="10.49" length="19.14" width="3.00" shape="911.62,124.77 915.92,127.33 918.85,130.74 920.41,135.00 920.60,140.10"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" disallow="pedestrian" speed="7.24" length="7.57" width="3.00" shape="911.62,124.77 916.02,127.38 917.22,129.53"/>
    </edge>
    <edge id=":F4_6" function="internal">
        <lane id=":F4_6_0" index="0" disallow="pedestrian" speed="7.24" length="9.30" width="3.00" shape="917.22,129.53 917.60,130.21 916.35,133.26 912.28,136.54"/>
    </edge>
    <edge id=":F4_2" function="internal">
        <lane id=":F4_2_0" index="0" disallow="pedestrian" speed="5.54" length="9.26" width="3.00" shape="910.70,133.99 912.96,132.18 913.66,130.50 912.82,128.95 910.43,127.53"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" disallow="pedestrian" speed="7.21" length="16.99" width="3.00" shape="910.70,133.99 915.47,131.81 918.71,132.09 920.42,134.86 920.60,140.10"/>
    </edge>
    <edge id=":F4_4" function="internal">
        <lane id=":F4_4_0" index="0" disallow="pedestrian" speed="5.47" length="9.14" width="3.00" shape="917.61,139.83 917.51,137.01 916.59,135.52 914.85,135.36 912.28,136.54"/>
    </edge>
    <edge id=":F4_5" function="internal">
        <lane id=":F4_5_0" index="0" disallow="pedestrian" speed="9.44" length="15.34" width="3.00" shape="917.61,139.83 917.46,135.73 916.22,132.31 913.87,129.58 910.43,127.53"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" disallow="pedestrian" speed="22.22" length="17.12" width="3.00" shape="566.35,881.52 562.32,881.08 557.99,879.97 553.76,878.44 550.01,876.78"/>
    </edge>
    <edge id=":F5_1" function="internal">
        <lane id=":F5_1_0" index="0" disallow="pedestrian" speed="9.42" length="3.84" width="3.00" shape="566.35,881.52 562.89,880.81 562.65,880.63"/>
    </edge>
    <edge id=":F5_6" function="internal">
        <lane id=":F5_6_0" index="0" disallow="pedestrian" speed="9.42" length="12.63" width="3.00" shape="562.65,880.63 560.02,878.69 557.76,875.18 556.11,870.26"/>
    </edge>
    <edge id=":F5_2" function="internal">
        <lane id=":F5_2_0" index="0" disallow="pedestrian" speed="8.26" length="12.46" width="3.00" shape="559.02,869.55 560.29,873.47 561.94,876.27 563.96,877.95 566.36,878.52"/>
    </edge>
    <edge id=":F5_3" function="internal">
        <lane id=":F5_3_0" index="0" disallow="pedestrian" speed="7.21" length="17.42" width="3.00" shape="559.02,869.55 559.65,874.95 558.36,877.96 555.15,878.57 550.01,876.78"/>
    </edge>
    <edge id=":F5_4" function="internal">
        <lane id=":F5_4_0" index="0" disallow="pedestrian" speed="5.43" length="9.23" width="3.00" shape="551.33,874.08 554.05,875.03 555.76,874.71 556.44,873.12 556.11,870.26"/>
    </edge>
    <edge id=":F5_5" function="internal">
        <lane id=":F5_5_0" index="0" disallow="pedestrian" speed="21.42" length="15.78" width="3.00" shape="551.33,874.08 554.87,875.70 558.66,877.12 562.53,878.13 566.36,878.52"/>
    </edge>
    <edge id=":F6_0" function="internal">
        <lane id=":F6_0_0" index="0" disallow="pedestrian" speed="6.98" length="10.37" width="3.00" shape="486.91,41.49 484.51,41.94 482.76,43.31 481.67,45.57 481.24,48.74"/>
    </edge>
    <edge id=":F6_1" function="internal">
        <lane id=":F6_1_0" index="0" disallow="pedestrian" speed="22.22" length="14.79" width="3.00" shape="486.91,41.49 483.21,41.73 479.60,42.41 476.07,43.45 472.59,44.80"/>
    </edge>
    <edge id=":F6_2" function="internal">
        <lane id=":F6_2_0" index="0" disallow="pedestrian" speed="22.22" length="15.98" width="3.00" shape="471.41,42.04 475.07,40.66 479.01,39.53 483.02,38.77 486.90,38.49"/>
    </edge>
    <edge id=":F6_3" function="internal">
        <lane id=":F6_3_0" index="0" disallow="pedestrian" speed="7.29" length="4.74" width="3.00" shape="471.41,42.04 475.84,40.83 475.98,40.86"/>
    </edge>
    <edge id=":F6_6" function="internal">
        <lane id=":F6_6_0" index="0" disallow="pedestrian" speed="7.29" length="10.82" width="3.00" shape="475.98,40.86 478.95,41.54 480.75,44.18 481.24,48.74"/>
    </edge>
    <edge id=":F6_4" function="internal">
        <lane id=":F6_4_0" index="0" disallow="pedestrian" speed="5.69" length="8.94" width="3.00" shape="478.24,48.65 477.96,46.03 476.92,44.51 475.13,44.10 472.59,44.80"/>
    </edge>
    <edge id=":F6_5" function="internal">
        <lane id=":F6_5_0" index="0" disallow="pedestrian" speed="8.31" length="15.08" width="3.00" shape="478.24,48.65 478.89,44.21 480.56,41.04 483.23,39.13 486.90,38.49"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="3" type="village">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="403.75,407.00 403.75,493.00"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="401.50,407.00 401.50,493.00"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="3" type="village">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="407.00,396.25 493.00,396.25"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="407.00,398.50 493.00,398.50"/>
    </edge>
    <edge id="A0F1" from="A0" to="F1" priority="2" type="rural_minor" shape="400.00,400.00 374.22,367.48 348.02,335.41 321.04,304.17 292.98,274.09 263.65,245.38 232.98,218.09 201.04,192.17 168.02,167.41 134.22,143.48 100.00,120.00">
        <lane id="A0F1_0" index="0" disallow="pedestrian" speed="16.67" length="392.84" width="3.00" shape="395.12,396.26 373.05,368.42 346.87,336.37 319.92,305.17 291.91,275.14 262.63,246.48 232.01,219.23 200.12,193.35 167.14,168.62 133.36,144.71 110.27,128.87"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="3" type="village">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="396.25,493.00 396.25,407.00"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="398.50,493.00 398.50,407.00"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="3" type="village">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="407.00,496.25 493.00,496.25"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="407.00,498.50 493.00,498.50"/>
    </edge>
    <edge id="A1F2" from="A1" to="F2" priority="2" type="rural_minor" shape="400.00,500.00 378.46,531.09 356.58,561.87 334.05,592.08 310.64,621.50 286.19,649.99 260.64,677.50 234.05,704.08 206.58,729.87 178.46,755.09 150.00,780.00">
        <lane id="A1F2_0" index="0" disallow="pedestrian" speed="16.67" length="359.41" width="3.00" shape="397.78,505.85 379.69,531.95 357.79,562.75 335.24,593.00 311.80,622.46 287.31,650.99 261.72,678.54 235.09,705.16 207.59,730.98 179.45,756.21 159.80,773.41"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="3" type="village">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="493.00,403.75 407.00,403.75"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="493.00,401.50 407.00,401.50"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="3" type="village">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="503.75,407.00 503.75,493.00"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="501.50,407.00 501.50,493.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="3" type="village">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="507.00,396.25 593.00,396.25"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="507.00,398.50 593.00,398.50"/>
    </edge>
    <edge id="B0F6" from="B0" to="F6" priority="2" type="rural_minor" shape="500.00,400.00 494.91,364.17 490.13,328.33 485.92,292.45 482.50,256.53 480.02,220.55 478.50,184.53 477.92,148.45 478.13,112.33 478.91,76.17 480.00,40.00">
        <lane id="B0F6_0" index="0" disallow="pedestrian" speed="16.67" length="345.32" width="3.00" shape="497.46,392.81 493.42,364.37 488.64,328.52 484.43,292.61 481.00,256.65 478.52,220.63 477.00,184.57 476.42,148.46 476.63,112.31 477.41,76.13 478.24,48.65"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="3" type="village">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="493.00,503.75 407.00,503.75"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="493.00,501.50 407.00,501.50"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="3" type="village">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="496.25,493.00 496.25,407.00"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="498.50,493.00 498.50,407.00"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="3" type="village">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="507.00,496.25 593.00,496.25"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="507.00,498.50 593.00,498.50"/>
    </edge>
    <edge id="B1F5" from="B1" to="F5" priority="2" type="rural_minor" shape="500.00,500.00 502.95,538.48 506.19,576.92 510.01,615.26 514.61,653.48 520.12,691.56 526.61,729.48 534.01,767.26 542.19,804.92 550.95,842.48 560.00,880.00">
        <lane id="B1F5_0" index="0" disallow="pedestrian" speed="16.67" length="367.47" width="3.00" shape="502.05,507.11 504.45,538.36 507.68,576.78 511.50,615.10 516.10,653.28 521.60,691.33 528.09,729.21 535.48,766.96 543.65,804.59 552.41,842.13 559.02,869.55"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="3" type="village">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="593.00,403.75 507.00,403.75"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="593.00,401.50 507.00,401.50"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="3" type="village">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="603.75,407.00 603.75,493.00"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="601.50,407.00 601.50,493.00"/>
    </edge>
    <edge id="C0F4" from="C0" to="F4" priority="2" type="rural_minor" shape="600.00,400.00 628.01,368.28 656.42,337.02 685.57,306.63 715.73,277.46 747.10,249.71 779.73,223.46 813.57,198.63 848.42,175.02 884.01,152.28 920.00,130.00">
        <lane id="C0F4_0" index="0" disallow="pedestrian" speed="16.67" length="405.55" width="3.00" shape="602.78,394.58 626.89,367.28 655.32,336.00 684.51,305.57 714.71,276.36 746.13,248.56 778.82,222.27 812.71,197.40 847.60,173.77 883.21,151.01 910.70,133.99"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="3" type="village">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="593.00,503.75 507.00,503.75"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="593.00,501.50 507.00,501.50"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="3" type="village">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="86.00" width="1.50" shape="596.25,493.00 596.25,407.00"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="86.00" width="3.00" shape="598.50,493.00 598.50,407.00"/>
    </edge>
    <edge id="C1F3" from="C1" to="F3" priority="2" type="rural_minor" shape="600.00,500.00 633.02,537.91 666.53,575.24 700.97,611.47 736.68,646.19 773.90,679.12 812.68,710.19 852.97,739.47 894.53,767.24 937.02,793.91 980.00,820.00">
        <lane id="C1F3_0" index="0" disallow="pedestrian" speed="16.67" length="481.99" width="3.00" shape="605.01,503.47 634.14,536.92 667.63,574.22 702.04,610.42 737.70,645.09 774.87,677.97 813.59,709.00 853.83,738.24 895.35,765.98 937.81,792.63 970.96,812.76"/>
    </edge>
    <edge id="F1A0" from="F1" to="A0" priority="2" type="rural_minor" shape="100.00,120.00 134.22,143.48 168.02,167.41 201.04,192.17 232.98,218.09 263.65,245.38 292.98,274.09 321.04,304.17 348.02,335.41 374.22,367.48 400.00,400.00">
        <lane id="F1A0_0" index="0" disallow="pedestrian" speed="16.67" length="393.74" width="3.00" shape="111.97,126.39 135.08,142.25 168.90,166.20 201.96,190.99 233.95,216.95 264.67,244.28 294.05,273.04 322.16,303.17 349.17,334.45 375.39,366.54 397.47,394.40"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="4" type="rural" shape="100.00,120.00 94.22,186.82 89.49,253.55 86.77,320.14 86.81,386.51 90.10,452.64 96.81,518.51 106.77,584.14 119.49,649.55 134.22,714.82 150.00,780.00">
        <lane id="F1F2_0" index="0" disallow="pedestrian" speed="22.22" length="647.81" width="3.00" shape="100.71,129.24 95.72,186.94 90.99,253.63 88.27,320.17 88.31,386.47 91.60,452.53 98.30,518.32 108.25,583.88 120.96,649.24 135.68,714.48 149.35,770.95"/>
    </edge>
    <edge id="F1F6" from="F1" to="F6" priority="4" type="rural" shape="100.00,120.00 139.59,119.56 179.03,118.38 218.17,115.79 256.90,111.27 295.15,104.46 332.90,95.27 370.17,83.79 407.03,70.38 443.59,55.56 480.00,40.00">
        <lane id="F1F6_0" index="0" disallow="pedestrian" speed="22.22" length="369.46" width="3.00" shape="113.47,118.35 139.56,118.06 178.96,116.88 218.03,114.30 256.68,109.79 294.84,102.99 332.50,93.82 369.69,82.37 406.49,68.98 443.01,54.18 471.41,42.04"/>
    </edge>
    <edge id="F2A1" from="F2" to="A1" priority="2" type="rural_minor" shape="150.00,780.00 178.46,755.09 206.58,729.87 234.05,704.08 260.64,677.50 286.19,649.99 310.64,621.50 334.05,592.08 356.58,561.87 378.46,531.09 400.00,500.00">
        <lane id="F2A1_0" index="0" disallow="pedestrian" speed="16.67" length="358.68" width="3.00" shape="157.83,771.16 177.47,753.97 205.57,728.76 233.01,703.00 259.56,676.46 285.07,648.99 309.48,620.54 332.86,591.16 355.37,560.99 377.23,530.23 395.31,504.14"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="4" type="rural" shape="150.00,780.00 134.22,714.82 119.49,649.55 106.77,584.14 96.81,518.51 90.10,452.64 86.81,386.51 86.77,320.14 89.49,253.55 94.22,186.82 100.00,120.00">
        <lane id="F2F1_0" index="0" disallow="pedestrian" speed="22.22" length="648.78" width="3.00" shape="146.44,771.65 132.76,715.16 118.02,649.86 105.29,584.40 95.32,518.70 88.60,452.75 85.31,386.55 85.27,320.11 87.99,253.47 92.72,186.70 97.72,128.98"/>
    </edge>
    <edge id="F2F5" from="F2" to="F5" priority="4" type="rural" shape="150.00,780.00 193.20,780.99 236.18,782.87 278.75,786.42 320.76,792.28 362.11,800.85 402.76,812.28 442.75,826.42 482.18,842.87 521.20,860.99 560.00,880.00">
        <lane id="F2F5_0" index="0" disallow="pedestrian" speed="22.22" length="405.74" width="3.00" shape="161.74,778.77 193.25,779.49 236.28,781.37 278.92,784.93 321.02,790.80 362.47,799.39 403.21,810.85 443.29,825.02 482.78,841.50 521.85,859.64 551.33,874.08"/>
    </edge>
    <edge id="F3C1" from="F3" to="C1" priority="2" type="rural_minor" shape="980.00,820.00 937.02,793.91 894.53,767.24 852.97,739.47 812.68,710.19 773.90,679.12 736.68,646.19 700.97,611.47 666.53,575.24 633.02,537.91 600.00,500.00">
        <lane id="F3C1_0" index="0" disallow="pedestrian" speed="16.67" length="482.92" width="3.00" shape="969.40,815.32 936.23,795.19 893.71,768.50 852.11,740.70 811.77,711.38 772.93,680.27 735.66,647.29 699.90,612.52 665.43,576.26 631.90,538.90 602.75,505.44"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="4" type="rural" shape="980.00,820.00 961.69,752.07 944.58,684.04 929.76,615.80 918.10,547.30 910.15,478.47 906.10,409.30 905.76,339.80 908.58,270.04 913.69,200.07 920.00,130.00">
        <lane id="F3F4_0" index="0" disallow="pedestrian" speed="22.22" length="677.26" width="3.00" shape="975.56,809.30 960.24,752.45 943.12,684.38 928.29,616.09 916.61,547.51 908.66,478.60 904.60,409.35 904.26,339.77 907.08,269.96 912.19,199.95 917.61,139.83"/>
    </edge>
    <edge id="F3F5" from="F3" to="F5" priority="4" type="rural" shape="980.00,820.00 938.87,832.12 897.66,843.64 856.29,854.02 814.69,862.83 772.83,869.80 730.69,874.83 688.29,878.02 645.66,879.64 602.87,880.12 560.00,880.00">
        <lane id="F3F5_0" index="0" disallow="pedestrian" speed="22.22" length="409.85" width="3.00" shape="970.07,824.49 939.28,833.56 898.04,845.09 856.63,855.48 814.97,864.30 773.04,871.29 730.84,876.32 688.37,879.52 645.70,881.14 602.88,881.62 566.35,881.52"/>
    </edge>
    <edge id="F4C0" from="F4" to="C0" priority="2" type="rural_minor" shape="920.00,130.00 884.01,152.28 848.42,175.02 813.57,198.63 779.73,223.46 747.10,249.71 715.73,277.46 685.57,306.63 656.42,337.02 628.01,368.28 600.00,400.00">
        <lane id="F4C0_0" index="0" disallow="pedestrian" speed="16.67" length="404.67" width="3.00" shape="912.28,136.54 884.81,153.55 849.24,176.27 814.43,199.86 780.64,224.65 748.07,250.86 716.75,278.56 686.63,307.69 657.52,338.04 629.13,369.28 605.03,396.57"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="4" type="rural" shape="920.00,130.00 913.69,200.07 908.58,270.04 905.76,339.80 906.10,409.30 910.15,478.47 918.10,547.30 929.76,615.80 944.58,684.04 961.69,752.07 980.00,820.00">
        <lane id="F4F3_0" index="0" disallow="pedestrian" speed="22.22" length="676.20" width="3.00" shape="920.60,140.10 915.19,200.19 910.08,270.12 907.26,339.83 907.60,409.25 911.64,478.34 919.59,547.09 931.23,615.51 946.04,683.70 963.14,751.69 978.46,808.52"/>
    </edge>
    <edge id="F4F6" from="F4" to="F6" priority="4" type="rural" shape="920.00,130.00 877.86,111.92 835.53,94.72 792.86,79.22 749.72,66.05 706.01,55.61 661.72,48.05 616.86,43.22 571.53,40.72 525.86,39.92 480.00,40.00">
        <lane id="F4F6_0" index="0" disallow="pedestrian" speed="22.22" length="436.69" width="3.00" shape="910.43,127.53 877.28,113.30 834.99,96.12 792.38,80.64 749.33,67.50 705.71,57.08 661.51,49.54 616.74,44.72 571.48,42.22 525.85,41.42 486.91,41.49"/>
    </edge>
    <edge id="F5B1" from="F5" to="B1" priority="2" type="rural_minor" shape="560.00,880.00 550.95,842.48 542.19,804.92 534.01,767.26 526.61,729.48 520.12,691.56 514.61,653.48 510.01,615.26 506.19,576.92 502.95,538.48 500.00,500.00">
        <lane id="F5B1_0" index="0" disallow="pedestrian" speed="16.67" length="367.96" width="3.00" shape="556.11,870.26 549.49,842.83 540.73,805.25 532.54,767.56 525.13,729.75 518.64,691.79 513.12,653.68 508.52,615.42 504.70,577.06 501.45,538.60 499.06,507.34"/>
    </edge>
    <edge id="F5F2" from="F5" to="F2" priority="4" type="rural" shape="560.00,880.00 521.20,860.99 482.18,842.87 442.75,826.42 402.76,812.28 362.11,800.85 320.76,792.28 278.75,786.42 236.18,782.87 193.20,780.99 150.00,780.00">
        <lane id="F5F2_0" index="0" disallow="pedestrian" speed="22.22" length="404.44" width="3.00" shape="550.01,876.78 520.55,862.34 481.58,844.24 442.21,827.82 402.31,813.71 361.75,802.31 320.50,793.76 278.58,787.91 236.08,784.37 193.15,782.49 161.68,781.77"/>
    </edge>
    <edge id="F5F3" from="F5" to="F3" priority="4" type="rural" shape="560.00,880.00 602.87,880.12 645.66,879.64 688.29,878.02 730.69,874.83 772.83,869.80 814.69,862.83 856.29,854.02 897.66,843.64 938.87,832.12 980.00,820.00">
        <lane id="F5F3_0" index="0" disallow="pedestrian" speed="22.22" length="408.98" width="3.00" shape="566.36,878.52 602.86,878.62 645.62,878.14 688.21,876.52 730.54,873.34 772.62,868.31 814.41,861.36 855.95,852.56 897.28,842.19 938.46,830.68 969.23,821.61"/>
    </edge>
    <edge id="F6B0" from="F6" to="B0" priority="2" type="rural_minor" shape="480.00,40.00 478.91,76.17 478.13,112.33 477.92,148.45 478.50,184.53 480.02,220.55 482.50,256.53 485.92,292.45 490.13,328.33 494.91,364.17 500.00,400.00">
        <lane id="F6B0_0" index="0" disallow="pedestrian" speed="16.67" length="344.81" width="3.00" shape="481.24,48.74 480.41,76.21 479.63,112.35 479.42,148.44 480.00,184.49 481.52,220.47 484.00,256.41 487.41,292.29 491.62,328.14 496.40,363.97 500.43,392.39"/>
    </edge>
    <edge id="F6F1" from="F6" to="F1" priority="4" type="rural" shape="480.00,40.00 443.59,55.56 407.03,70.38 370.17,83.79 332.90,95.27 295.15,104.46 256.90,111.27 218.17,115.79 179.03,118.38 139.59,119.56 100.00,120.00">
        <lane id="F6F1_0" index="0" disallow="pedestrian" speed="22.22" length="370.64" width="3.00" shape="472.59,44.80 444.17,56.94 407.57,71.78 370.65,85.21 333.30,96.72 295.46,105.93 257.12,112.75 218.31,117.28 179.10,119.88 139.62,121.06 113.50,121.35"/>
    </edge>
    <edge id="F6F4" from="F6" to="F4" priority="4" type="rural" shape="480.00,40.00 525.86,39.92 571.53,40.72 616.86,43.22 661.72,48.05 706.01,55.61 749.72,66.05 792.86,79.22 835.53,94.72 877.86,111.92 920.00,130.00">
        <lane id="F6F4_0" index="0" disallow="pedestrian" speed="22.22" length="437.91" width="3.00" shape="486.90,38.49 525.87,38.42 571.58,39.22 616.98,41.72 661.93,46.56 706.31,54.14 750.11,64.60 793.34,77.80 836.07,93.32 878.44,110.54 911.62,124.77"/>
    </edge>

    <junction id="A0" type="allway_stop" x="400.00" y="400.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 F1A0_0 :A0_w1_0 :A0_w2_0" intLanes=":A0_0_0 :A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_5_0 :A0_c0_0 :A0_c1_0" shape="395.50,407.00 404.50,407.00 404.78,405.61 405.12,405.12 405.61,404.78 406.24,404.57 407.00,404.50 407.00,395.50 404.90,395.44 403.08,395.27 401.54,394.99 400.29,394.60 399.33,394.09 398.65,393.47 393.95,397.19 395.13,398.93 395.72,400.36 395.88,401.69 395.78,403.12 395.60,404.82">
        <request index="0" response="00001000" foes="01001000" cont="0"/>
        <request index="1" response="10111000" foes="11111000" cont="0"/>
        <request index="2" response="01100000" foes="11100000" cont="0"/>
        <request index="3" response="00100011" foes="10100011" cont="0"/>
        <request index="4" response="10000010" foes="10000010" cont="0"/>
        <request index="5" response="00001110" foes="01001110" cont="0"/>
        <request index="6" response="00100011" foes="00100111" cont="0"/>
        <request index="7" response="00001100" foes="00011110" cont="0"/>
    </junction>
    <junction id="A1" type="allway_stop" x="400.00" y="500.00" incLanes="B1A1_0 B1A1_1 A0A1_0 A0A1_1 F2A1_0 :A1_w1_0 :A1_w2_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_c0_0 :A1_c1_0" shape="407.00,504.50 407.00,495.50 405.61,495.22 405.12,494.88 404.78,494.39 404.57,493.76 404.50,493.00 395.50,493.00 395.60,495.27 395.79,497.02 395.90,498.49 395.76,499.87 395.21,501.40 394.08,503.28 399.01,506.70 400.57,505.48 401.77,505.05 403.24,504.74 404.98,504.56">
        <request index="0" response="00001000" foes="01001000" cont="0"/>
        <request index="1" response="10111000" foes="11111000" cont="0"/>
        <request index="2" response="01100000" foes="11100000" cont="0"/>
        <request index="3" response="00100011" foes="10100011" cont="0"/>
        <request index="4" response="00000010" foes="10000010" cont="0"/>
        <request index="5" response="01001110" foes="01001110" cont="0"/>
        <request index="6" response="00000011" foes="00100111" cont="0"/>
        <request index="7" response="00011100" foes="00011110" cont="0"/>
    </junction>
    <junction id="B0" type="allway_stop" x="500.00" y="400.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 F6B0_0 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_5_0 :B0_6_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0 :B0_11_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="495.50,407.00 504.50,407.00 504.78,405.61 505.12,405.12 505.61,404.78 506.24,404.57 507.00,404.50 507.00,395.50 504.39,395.13 503.43,394.67 502.69,394.02 502.19,393.20 501.92,392.18 495.98,393.02 495.80,394.40 495.41,394.88 494.81,395.22 494.01,395.43 493.00,395.50 493.00,404.50 494.39,404.78 494.88,405.12 495.22,405.61 495.43,406.24">
        <request index="0"  response="100000100010000" foes="101000100010000" cont="0"/>
        <request index="1"  response="000111100110000" foes="001111100110000" cont="0"/>
        <request index="2"  response="010110111110000" foes="011110111110000" cont="0"/>
        <request index="3"  response="001100010000000" foes="011100010000000" cont="0"/>
        <request index="4"  response="000100110000111" foes="110100110000111" cont="0"/>
        <request index="5"  response="000011110000110" foes="010111110000110" cont="0"/>
        <request index="6"  response="010010000000100" foes="010010000000100" cont="0"/>
        <request index="7"  response="000110000111100" foes="001110000111100" cont="0"/>
        <request index="8"  response="100110000110011" foes="100110000110111" cont="0"/>
        <request index="9"  response="000000000100010" foes="100000000100010" cont="0"/>
        <request index="10" response="000000111100110" foes="110000111100110" cont="0"/>
        <request index="11" response="001000110111110" foes="101000110111110" cont="0"/>
        <request index="12" response="000000010000111" foes="000100010001111" cont="0"/>
        <request index="13" response="000010000111000" foes="000010001111100" cont="0"/>
        <request index="14" response="000111000010000" foes="000111100010001" cont="0"/>
    </junction>
    <junction id="B1" type="allway_stop" x="500.00" y="500.00" incLanes="F5B1_0 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1 :B1_w1_0 :B1_w2_0 :B1_w3_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_c0_0 :B1_c1_0 :B1_c2_0" shape="497.56,507.45 503.54,506.99 503.84,505.61 504.31,505.12 505.00,504.78 505.89,504.57 507.00,504.50 507.00,495.50 505.61,495.22 505.12,494.88 504.78,494.39 504.57,493.76 504.50,493.00 495.50,493.00 495.22,494.39 494.88,494.88 494.39,495.22 493.76,495.43 493.00,495.50 493.00,504.50 495.43,504.83 496.31,505.24 496.95,505.81 497.37,506.55">
        <request index="0"  response="100000100010000" foes="100000100010000" cont="0"/>
        <request index="1"  response="000111100110000" foes="010111100110000" cont="0"/>
        <request index="2"  response="001110011110000" foes="001110111110000" cont="0"/>
        <request index="3"  response="000100010000000" foes="001100010000000" cont="0"/>
        <request index="4"  response="000100110000111" foes="101100110000111" cont="0"/>
        <request index="5"  response="010011110000110" foes="011111110000110" cont="0"/>
        <request index="6"  response="001010000000100" foes="011010000000100" cont="0"/>
        <request index="7"  response="000110000111100" foes="010110000111100" cont="0"/>
        <request index="8"  response="100110000110111" foes="110110000110111" cont="0"/>
        <request index="9"  response="010000000100010" foes="110000000100010" cont="0"/>
        <request index="10" response="000000111100110" foes="101000111100110" cont="0"/>
        <request index="11" response="000000110111110" foes="100000110111110" cont="0"/>
        <request index="12" response="000010000111000" foes="000010001111100" cont="0"/>
        <request index="13" response="000000111000010" foes="000001111100010" cont="0"/>
        <request index="14" response="000111000010000" foes="000111100010001" cont="0"/>
    </junction>
    <junction id="C0" type="allway_stop" x="600.00" y="400.00" incLanes="C1C0_0 C1C0_1 F4C0_0 B0C0_0 B0C0_1 :C0_w1_0 :C0_w0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_5_0 :C0_c0_0 :C0_c1_0" shape="595.50,407.00 604.50,407.00 604.40,404.89 604.22,403.22 604.14,401.83 604.32,400.54 604.93,399.18 606.15,397.56 601.66,393.59 599.95,394.65 598.65,395.02 597.06,395.29 595.18,395.45 593.00,395.50 593.00,404.50 594.39,404.78 594.88,405.12 595.22,405.61 595.43,406.24">
        <request index="0" response="10001000" foes="11001000" cont="0"/>
        <request index="1" response="00111000" foes="01111000" cont="0"/>
        <request index="2" response="00100000" foes="01100000" cont="0"/>
        <request index="3" response="10100011" foes="10100011" cont="0"/>
        <request index="4" response="00000010" foes="10000010" cont="0"/>
        <request index="5" response="01001110" foes="11001110" cont="0"/>
        <request index="6" response="00000111" foes="00100111" cont="0"/>
        <request index="7" response="00110000" foes="00111001" cont="0"/>
    </junction>
    <junction id="C1" type="allway_stop" x="600.00" y="500.00" incLanes="F3C1_0 C0C1_0 C0C1_1 B1C1_0 B1C1_1 :C1_w1_0 :C1_w2_0" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_c0_0 :C1_c1_0" shape="601.62,506.42 606.14,502.48 604.92,500.86 604.31,499.48 604.14,498.19 604.22,496.79 604.40,495.12 604.50,493.00 595.50,493.00 595.22,494.39 594.88,494.88 594.39,495.22 593.76,495.43 593.00,495.50 593.00,504.50 595.17,504.55 597.04,504.71 598.62,504.98 599.91,505.36 600.91,505.84">
        <request index="0" response="10001000" foes="10001000" cont="0"/>
        <request index="1" response="00111000" foes="01111000" cont="0"/>
        <request index="2" response="00100000" foes="01100000" cont="0"/>
        <request index="3" response="10100011" foes="11100011" cont="0"/>
        <request index="4" response="01000010" foes="11000010" cont="0"/>
        <request index="5" response="00001110" foes="10001110" cont="0"/>
        <request index="6" response="00001110" foes="00011110" cont="0"/>
        <request index="7" response="00110000" foes="00111001" cont="0"/>
    </junction>
    <junction id="F1" type="priority_stop" x="100.00" y="120.00" incLanes="A0F1_0 F6F1_0 F2F1_0" intLanes=":F1_0_0 :F1_1_0 :F1_2_0 :F1_3_0 :F1_4_0 :F1_6_0" shape="109.42,130.10 112.82,125.16 111.43,123.90 111.35,123.45 111.66,123.13 112.39,122.93 113.52,122.85 113.45,116.85 108.47,117.23 104.34,118.26 101.04,119.94 98.59,122.26 96.99,125.24 96.22,128.85 102.20,129.37 103.16,127.68 104.18,127.56 105.56,127.93 107.31,128.77">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="F2" type="priority_stop" x="150.00" y="780.00" incLanes="F5F2_0 A1F2_0 F1F2_0" intLanes=":F2_0_0 :F2_6_0 :F2_2_0 :F2_3_0 :F2_4_0 :F2_5_0" shape="161.64,783.27 161.78,777.27 159.89,776.93 159.53,776.54 159.56,776.02 159.98,775.35 160.79,774.54 156.84,770.03 155.26,771.28 153.91,772.07 152.79,772.40 151.90,772.26 151.24,771.66 150.81,770.59 144.98,772.01 146.18,775.36 148.01,778.12 150.47,780.29 153.56,781.87 157.29,782.87">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F3" type="priority_stop" x="980.00" y="820.00" incLanes="F4F3_0 C1F3_0 F5F3_0" intLanes=":F3_0_0 :F3_6_0 :F3_2_0 :F3_3_0 :F3_4_0 :F3_5_0" shape="979.91,808.13 974.11,809.69 974.31,811.60 974.04,812.06 973.52,812.20 972.75,812.00 971.73,811.47 968.62,816.60 970.43,818.08 970.68,818.71 970.49,819.27 969.86,819.76 968.80,820.17 970.50,825.93 974.42,824.36 977.39,822.23 979.43,819.54 980.53,816.29 980.69,812.49">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F4" type="priority_stop" x="920.00" y="130.00" incLanes="F6F4_0 C0F4_0 F3F4_0" intLanes=":F4_0_0 :F4_6_0 :F4_2_0 :F4_3_0 :F4_4_0 :F4_5_0" shape="912.21,123.39 909.84,128.91 911.48,130.03 911.70,130.65 911.51,131.30 910.91,131.99 909.91,132.72 913.07,137.82 914.92,137.09 915.53,137.23 915.94,137.72 916.13,138.54 916.11,139.70 922.09,140.23 922.12,136.40 921.48,132.97 920.17,129.96 918.18,127.36 915.53,125.17">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F5" type="priority_stop" x="560.00" y="880.00" incLanes="F3F5_0 B1F5_0 F2F5_0" intLanes=":F5_0_0 :F5_6_0 :F5_2_0 :F5_3_0 :F5_4_0 :F5_5_0" shape="566.35,883.02 566.36,877.02 563.93,876.14 562.89,875.06 561.97,873.54 561.17,871.59 560.48,869.20 554.65,870.61 554.77,872.57 554.45,873.08 553.89,873.28 553.07,873.17 551.99,872.74 549.35,878.13 552.76,879.84 555.32,881.12 557.51,882.02 559.78,882.60 562.57,882.92">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F6" type="priority_stop" x="480.00" y="40.00" incLanes="F4F6_0 F1F6_0 B0F6_0" intLanes=":F6_0_0 :F6_1_0 :F6_2_0 :F6_6_0 :F6_4_0 :F6_5_0" shape="486.91,42.99 486.90,36.99 483.37,37.04 480.75,37.23 478.61,37.61 476.53,38.27 474.07,39.26 470.82,40.66 473.18,46.18 475.21,45.75 475.91,46.00 476.40,46.56 476.67,47.42 476.74,48.60 482.74,48.78 483.28,45.57 483.87,44.44 484.67,43.63 485.68,43.15">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>

    <junction id=":F1_6_0" type="internal" x="100.99" y="123.05" incLanes=":F1_5_0 F6F1_0" intLanes=":F1_1_0 :F1_2_0 :F1_3_0"/>
    <junction id=":F2_6_0" type="internal" x="153.75" y="779.56" incLanes=":F2_1_0 F1F2_0" intLanes=":F2_3_0 :F2_4_0 :F2_5_0"/>
    <junction id=":F3_6_0" type="internal" x="978.33" y="817.17" incLanes=":F3_1_0 F5F3_0" intLanes=":F3_3_0 :F3_4_0 :F3_5_0"/>
    <junction id=":F4_6_0" type="internal" x="917.22" y="129.53" incLanes=":F4_1_0 F3F4_0" intLanes=":F4_3_0 :F4_4_0 :F4_5_0"/>
    <junction id=":F5_6_0" type="internal" x="562.65" y="880.63" incLanes=":F5_1_0 F2F5_0" intLanes=":F5_3_0 :F5_4_0 :F5_5_0"/>
    <junction id=":F6_6_0" type="internal" x="475.98" y="40.86" incLanes=":F6_3_0 F4F6_0" intLanes=":F6_0_0 :F6_1_0 :F6_5_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" dir="r" state="w"/>
    <connection from="A0A1" to="A1F2" fromLane="1" toLane="0" via=":A1_3_0" dir="s" state="w"/>
    <connection from="A0B0" to="B0F6" fromLane="1" toLane="0" via=":B0_9_0" dir="r" state="w"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_10_0" dir="s" state="w"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_11_0" dir="l" state="w"/>
    <connection from="A0F1" to="F1F2" fromLane="0" toLane="0" via=":F1_0_0" dir="r" state="s"/>
    <connection from="A0F1" to="F1F6" fromLane="0" toLane="0" via=":F1_1_0" dir="l" state="s"/>
    <connection from="A1A0" to="A0F1" fromLane="1" toLane="0" via=":A0_0_0" dir="s" state="w"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_1_0" dir="l" state="w"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_9_0" dir="r" state="w"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_10_0" dir="s" state="w"/>
    <connection from="A1B1" to="B1F5" fromLane="1" toLane="0" via=":B1_11_0" dir="l" state="w"/>
    <connection from="A1F2" to="F2F5" fromLane="0" toLane="0" via=":F2_2_0" dir="r" state="s"/>
    <connection from="A1F2" to="F2F1" fromLane="0" toLane="0" via=":F2_3_0" dir="l" state="s"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_0" dir="r" state="w"/>
    <connection from="B0A0" to="A0F1" fromLane="1" toLane="0" via=":A0_3_0" dir="l" state="w"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_6_0" dir="r" state="w"/>
    <connection from="B0B1" to="B1F5" fromLane="1" toLane="0" via=":B1_7_0" dir="s" state="w"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_8_0" dir="l" state="w"/>
    <connection from="B0C0" to="C0F4" fromLane="1" toLane="0" via=":C0_4_0" dir="r" state="w"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_5_0" dir="l" state="w"/>
    <connection from="B0F6" to="F6F1" fromLane="0" toLane="0" via=":F6_4_0" dir="r" state="s"/>
    <connection from="B0F6" to="F6F4" fromLane="0" toLane="0" via=":F6_5_0" dir="l" state="s"/>
    <connection from="B1A1" to="A1F2" fromLane="1" toLane="0" via=":A1_0_0" dir="r" state="w"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_0" dir="l" state="w"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" dir="r" state="w"/>
    <connection from="B1B0" to="B0F6" fromLane="1" toLane="0" via=":B0_1_0" dir="s" state="w"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_2_0" dir="l" state="w"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_4_0" dir="r" state="w"/>
    <connection from="B1C1" to="C1F3" fromLane="1" toLane="0" via=":C1_5_0" dir="l" state="w"/>
    <connection from="B1F5" to="F5F3" fromLane="0" toLane="0" via=":F5_2_0" dir="r" state="s"/>
    <connection from="B1F5" to="F5F2" fromLane="0" toLane="0" via=":F5_3_0" dir="l" state="s"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_3_0" dir="r" state="w"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_4_0" dir="s" state="w"/>
    <connection from="C0B0" to="B0F6" fromLane="1" toLane="0" via=":B0_5_0" dir="l" state="w"/>
    <connection from="C0C1" to="C1F3" fromLane="1" toLane="0" via=":C1_2_0" dir="s" state="w"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_3_0" dir="l" state="w"/>
    <connection from="C0F4" to="F4F6" fromLane="0" toLane="0" via=":F4_2_0" dir="r" state="s"/>
    <connection from="C0F4" to="F4F3" fromLane="0" toLane="0" via=":F4_3_0" dir="l" state="s"/>
    <connection from="C1B1" to="B1F5" fromLane="1" toLane="0" via=":B1_3_0" dir="r" state="w"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_4_0" dir="s" state="w"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_5_0" dir="l" state="w"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="w"/>
    <connection from="C1C0" to="C0F4" fromLane="1" toLane="0" via=":C0_1_0" dir="s" state="w"/>
    <connection from="C1F3" to="F3F4" fromLane="0" toLane="0" via=":F3_2_0" dir="r" state="s"/>
    <connection from="C1F3" to="F3F5" fromLane="0" toLane="0" via=":F3_3_0" dir="l" state="s"/>
    <connection from="F1A0" to="A0B0" fromLane="0" toLane="1" via=":A0_4_0" dir="r" state="w"/>
    <connection from="F1A0" to="A0A1" fromLane="0" toLane="1" via=":A0_5_0" dir="s" state="w"/>
    <connection from="F1F2" to="F2A1" fromLane="0" toLane="0" via=":F2_4_0" dir="r" state="M"/>
    <connection from="F1F2" to="F2F5" fromLane="0" toLane="0" via=":F2_5_0" dir="R" state="M"/>
    <connection from="F1F6" to="F6F4" fromLane="0" toLane="0" via=":F6_2_0" dir="s" state="M"/>
    <connection from="F1F6" to="F6B0" fromLane="0" toLane="0" via=":F6_3_0" dir="l" state="m"/>
    <connection from="F2A1" to="A1A0" fromLane="0" toLane="1" via=":A1_4_0" dir="s" state="w"/>
    <connection from="F2A1" to="A1B1" fromLane="0" toLane="1" via=":A1_5_0" dir="l" state="w"/>
    <connection from="F2F1" to="F1F6" fromLane="0" toLane="0" via=":F1_4_0" dir="L" state="M"/>
    <connection from="F2F1" to="F1A0" fromLane="0" toLane="0" via=":F1_5_0" dir="l" state="m"/>
    <connection from="F2F5" to="F5B1" fromLane="0" toLane="0" via=":F5_4_0" dir="r" state="M"/>
    <connection from="F2F5" to="F5F3" fromLane="0" toLane="0" via=":F5_5_0" dir="s" state="M"/>
    <connection from="F3C1" to="C1B1" fromLane="0" toLane="1" via=":C1_0_0" dir="r" state="w"/>
    <connection from="F3C1" to="C1C0" fromLane="0" toLane="1" via=":C1_1_0" dir="s" state="w"/>
    <connection from="F3F4" to="F4C0" fromLane="0" toLane="0" via=":F4_4_0" dir="r" state="M"/>
    <connection from="F3F4" to="F4F6" fromLane="0" toLane="0" via=":F4_5_0" dir="R" state="M"/>
    <connection from="F3F5" to="F5F2" fromLane="0" toLane="0" via=":F5_0_0" dir="s" state="M"/>
    <connection from="F3F5" to="F5B1" fromLane="0" toLane="0" via=":F5_1_0" dir="l" state="m"/>
    <connection from="F4C0" to="C0C1" fromLane="0" toLane="1" via=":C0_2_0" dir="s" state="w"/>
    <connection from="F4C0" to="C0B0" fromLane="0" toLane="1" via=":C0_3_0" dir="l" state="w"/>
    <connection from="F4F3" to="F3F5" fromLane="0" toLane="0" via=":F3_0_0" dir="L" state="M"/>
    <connection from="F4F3" to="F3C1" fromLane="0" toLane="0" via=":F3_1_0" dir="l" state="m"/>
    <connection from="F4F6" to="F6B0" fromLane="0" toLane="0" via=":F6_0_0" dir="r" state="M"/>
    <connection from="F4F6" to="F6F1" fromLane="0" toLane="0" via=":F6_1_0" dir="s" state="M"/>
    <connection from="F5B1" to="B1A1" fromLane="0" toLane="1" via=":B1_0_0" dir="r" state="w"/>
    <connection from="F5B1" to="B1B0" fromLane="0" toLane="1" via=":B1_1_0" dir="s" state="w"/>
    <connection from="F5B1" to="B1C1" fromLane="0" toLane="1" via=":B1_2_0" dir="l" state="w"/>
    <connection from="F5F2" to="F2F1" fromLane="0" toLane="0" via=":F2_0_0" dir="L" state="M"/>
    <connection from="F5F2" to="F2A1" fromLane="0" toLane="0" via=":F2_1_0" dir="l" state="m"/>
    <connection from="F5F3" to="F3C1" fromLane="0" toLane="0" via=":F3_4_0" dir="r" state="M"/>
    <connection from="F5F3" to="F3F4" fromLane="0" toLane="0" via=":F3_5_0" dir="R" state="M"/>
    <connection from="F6B0" to="B0C0" fromLane="0" toLane="1" via=":B0_6_0" dir="r" state="w"/>
    <connection from="F6B0" to="B0B1" fromLane="0" toLane="1" via=":B0_7_0" dir="s" state="w"/>
    <connection from="F6B0" to="B0A0" fromLane="0" toLane="1" via=":B0_8_0" dir="l" state="w"/>
    <connection from="F6F1" to="F1A0" fromLane="0" toLane="0" via=":F1_2_0" dir="r" state="M"/>
    <connection from="F6F1" to="F1F2" fromLane="0" toLane="0" via=":F1_3_0" dir="R" state="M"/>
    <connection from="F6F4" to="F4F3" fromLane="0" toLane="0" via=":F4_0_0" dir="L" state="M"/>
    <connection from="F6F4" to="F4C0" fromLane="0" toLane="0" via=":F4_1_0" dir="l" state="m"/>

    <connection from=":A0_0" to="A0F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_3" to="A0F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_4" to="A0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_5" to="A0A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_0" to="A1F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_3" to="A1F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_4" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_1" to="B0F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_9" to="B0F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_3" to="B1F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_7" to="B1F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_1" to="C0F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_3" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_5" to="C1F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_0" to="F1F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_1" to="F1F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_2" to="F1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_3" to="F1F2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F1_4" to="F1F6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F1_5" to="F1A0" fromLane="0" toLane="0" via=":F1_6_0" dir="l" state="m"/>
    <connection from=":F1_6" to="F1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_0" to="F2F1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F2_1" to="F2A1" fromLane="0" toLane="0" via=":F2_6_0" dir="l" state="m"/>
    <connection from=":F2_6" to="F2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_2" to="F2F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_3" to="F2F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_4" to="F2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_5" to="F2F5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F3_0" to="F3F5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F3_1" to="F3C1" fromLane="0" toLane="0" via=":F3_6_0" dir="l" state="m"/>
    <connection from=":F3_6" to="F3C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_2" to="F3F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_3" to="F3F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_4" to="F3C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_5" to="F3F4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F4_0" to="F4F3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":F4_1" to="F4C0" fromLane="0" toLane="0" via=":F4_6_0" dir="l" state="m"/>
    <connection from=":F4_6" to="F4C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_2" to="F4F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_3" to="F4F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_4" to="F4C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_5" to="F4F6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":F5_0" to="F5F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_1" to="F5B1" fromLane="0" toLane="0" via=":F5_6_0" dir="l" state="m"/>
    <connection from=":F5_6" to="F5B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_2" to="F5F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_3" to="F5F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_4" to="F5B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_5" to="F5F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_0" to="F6B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_1" to="F6F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_2" to="F6F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_3" to="F6B0" fromLane="0" toLane="0" via=":F6_6_0" dir="l" state="m"/>
    <connection from=":F6_6" to="F6B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_4" to="F6F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_5" to="F6F4" fromLane="0" toLane="0" dir="l" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c1" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w2" to=":A0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w2" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w1" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w2" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w1" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w2" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w3" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w2" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
