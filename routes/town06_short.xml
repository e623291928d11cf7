<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town06">
    <waypoint x="955.380" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1108.469" y="8.623" z="0.000" pitch="0.0" roll="0.0" yaw="9.028"/>
    <waypoint x="1305.250" y="144.420" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="1" town="town06">
    <waypoint x="2296.745" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2488.080" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="2" town="town06">
    <waypoint x="560.500" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="441.700" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="169.990" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="3" town="town06">
    <waypoint x="884.400" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1172.000" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="4" town="town06">
    <waypoint x="282.290" y="5.283" z="0.000" pitch="0.0" roll="0.0" yaw="5.993"/>
    <waypoint x="442.834" y="42.746" z="0.000" pitch="0.0" roll="0.0" yaw="-148.790"/>
  </route>
  <route id="5" town="town06">
    <waypoint x="2511.290" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="2243.967" y="15.930" z="0.000" pitch="0.0" roll="0.0" yaw="174.623"/>
  </route>
  <route id="6" town="town06">
    <waypoint x="186.700" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="147.300" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="238.400" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="7" town="town06">
    <waypoint x="2464.290" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="2234.700" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="2010.500" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="8" town="town06">
    <waypoint x="2397.100" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="2129.800" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="9" town="town06">
    <waypoint x="1581.790" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1311.500" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="10" town="town06">
    <waypoint x="1407.600" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1277.100" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="11" town="town06">
    <waypoint x="784.190" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="593.000" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="12" town="town06">
    <waypoint x="123.710" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="295.119" y="6.630" z="0.000" pitch="0.0" roll="0.0" yaw="5.993"/>
  </route>
  <route id="13" town="town06">
    <waypoint x="1298.400" y="292.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1285.430" y="83.133" z="0.000" pitch="0.0" roll="0.0" yaw="-122.005"/>
  </route>
  <route id="14" town="town06">
    <waypoint x="809.790" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="501.750" y="170.120" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="15" town="town06">
    <waypoint x="1251.400" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="941.790" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="16" town="town06">
    <waypoint x="2139.693" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2262.180" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2364.039" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="17" town="town06">
    <waypoint x="1689.480" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1931.750" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="18" town="town06">
    <waypoint x="2537.480" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2632.229" y="34.832" z="0.000" pitch="0.0" roll="0.0" yaw="-152.898"/>
  </route>
  <route id="19" town="town06">
    <waypoint x="1354.900" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1080.900" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="20" town="town06">
    <waypoint x="1890.890" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1637.290" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="21" town="town06">
    <waypoint x="1519.530" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1851.580" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="22" town="town06">
    <waypoint x="2190.900" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="2007.800" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="23" town="town06">
    <waypoint x="1101.380" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1501.444" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="24" town="town06">
    <waypoint x="1845.590" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1448.746" y="15.481" z="0.000" pitch="0.0" roll="0.0" yaw="174.623"/>
  </route>
  <route id="25" town="town06">
    <waypoint x="1675.700" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1263.300" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="26" town="town06">
    <waypoint x="1244.196" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1719.780" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="27" town="town06">
    <waypoint x="431.780" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="625.911" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="28" town="town06">
    <waypoint x="2704.934" y="31.290" z="0.000" pitch="0.0" roll="0.0" yaw="133.638"/>
    <waypoint x="2428.890" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="29" town="town06">
    <waypoint x="758.890" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="559.314" y="50.804" z="0.000" pitch="0.0" roll="0.0" yaw="-33.374"/>
  </route>
  <route id="30" town="town06">
    <waypoint x="103.210" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="211.875" y="0.577" z="0.000" pitch="0.0" roll="0.0" yaw="1.044"/>
  </route>
  <route id="31" town="town06">
    <waypoint x="492.100" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="327.090" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="32" town="town06">
    <waypoint x="2036.519" y="48.248" z="0.000" pitch="0.0" roll="0.0" yaw="26.991"/>
    <waypoint x="2105.250" y="160.520" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="33" town="town06">
    <waypoint x="503.800" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="145.390" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="34" town="town06">
    <waypoint x="1017.090" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="757.090" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="694.290" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="35" town="town06">
    <waypoint x="2086.100" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1828.590" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1686.990" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="36" town="town06">
    <waypoint x="494.750" y="163.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="326.190" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="37" town="town06">
    <waypoint x="1701.600" y="231.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1434.800" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="38" town="town06">
    <waypoint x="1241.600" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1557.400" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="39" town="town06">
    <waypoint x="1301.750" y="123.820" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1442.600" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1590.100" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="40" town="town06">
    <waypoint x="1069.238" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1459.580" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="41" town="town06">
    <waypoint x="651.000" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1106.600" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="42" town="town06">
    <waypoint x="80.710" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="337.318" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="530.980" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="43" town="town06">
    <waypoint x="1326.300" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="831.000" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="44" town="town06">
    <waypoint x="673.600" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="898.400" y="226.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="953.600" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="45" town="town06">
    <waypoint x="1130.990" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1016.090" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="46" town="town06">
    <waypoint x="2536.390" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="2175.000" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="47" town="town06">
    <waypoint x="2386.180" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2673.385" y="-27.220" z="0.000" pitch="0.0" roll="0.0" yaw="-2.960"/>
  </route>
  <route id="48" town="town06">
    <waypoint x="2260.352" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2397.924" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2533.280" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="49" town="town06">
    <waypoint x="1005.190" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="629.198" y="17.829" z="0.000" pitch="0.0" roll="0.0" yaw="170.482"/>
  </route>
</routes>
