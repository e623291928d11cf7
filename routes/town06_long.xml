<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town06">
    <waypoint x="901.600" y="257.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-109.111" y="25.483" z="0.000" pitch="0.0" roll="0.0" yaw="-120.682"/>
  </route>
  <route id="1" town="town06">
    <waypoint x="1094.543" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2477.500" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="2" town="town06">
    <waypoint x="953.390" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="652.131" y="15.960" z="0.000" pitch="0.0" roll="0.0" yaw="-12.580"/>
    <waypoint x="1686.680" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="3" town="town06">
    <waypoint x="631.600" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="862.790" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="4" town="town06">
    <waypoint x="428.400" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2058.300" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="5" town="town06">
    <waypoint x="1606.148" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2089.883" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2565.690" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="6" town="town06">
    <waypoint x="1528.400" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1717.080" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1704.590" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="7" town="town06">
    <waypoint x="2029.200" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1569.300" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1030.700" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="792.700" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="498.400" y="286.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="8" town="town06">
    <waypoint x="285.390" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1228.767" y="44.299" z="0.000" pitch="0.0" roll="0.0" yaw="26.991"/>
    <waypoint x="1252.811" y="49.382" z="0.000" pitch="0.0" roll="0.0" yaw="-142.239"/>
  </route>
  <route id="9" town="town06">
    <waypoint x="1501.500" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="2101.750" y="150.020" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1737.300" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="10" town="town06">
    <waypoint x="2132.200" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="411.400" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="11" town="town06">
    <waypoint x="1631.900" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2076.957" y="72.008" z="0.000" pitch="0.0" roll="0.0" yaw="-128.671"/>
    <waypoint x="1630.090" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1570.690" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="12" town="town06">
    <waypoint x="1549.636" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2253.580" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2046.500" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="13" town="town06">
    <waypoint x="394.480" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1103.000" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="14" town="town06">
    <waypoint x="380.480" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="964.600" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="15" town="town06">
    <waypoint x="501.750" y="177.620" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="943.300" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1151.800" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="16" town="town06">
    <waypoint x="2192.006" y="26.697" z="0.000" pitch="0.0" roll="0.0" yaw="160.655"/>
    <waypoint x="2004.500" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1755.080" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="17" town="town06">
    <waypoint x="402.000" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="501.600" y="216.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="501.600" y="239.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="18" town="town06">
    <waypoint x="534.200" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="434.292" y="47.113" z="0.000" pitch="0.0" roll="0.0" yaw="26.991"/>
  </route>
  <route id="19" town="town06">
    <waypoint x="2191.100" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1900.000" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1445.600" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="20" town="town06">
    <waypoint x="2098.250" y="114.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="589.200" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="21" town="town06">
    <waypoint x="1469.920" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="850.390" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="22" town="town06">
    <waypoint x="1928.190" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="471.200" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="23" town="town06">
    <waypoint x="2077.000" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="456.200" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="24" town="town06">
    <waypoint x="1435.000" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="901.600" y="242.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1666.300" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="25" town="town06">
    <waypoint x="2500.880" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2182.004" y="30.209" z="0.000" pitch="0.0" roll="0.0" yaw="160.655"/>
    <waypoint x="1725.390" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1571.790" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="26" town="town06">
    <waypoint x="1754.590" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1094.890" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="961.680" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1104.025" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="27" town="town06">
    <waypoint x="1603.622" y="0.295" z="0.000" pitch="0.0" roll="0.0" yaw="-1.042"/>
    <waypoint x="1761.600" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="2094.750" y="154.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="28" town="town06">
    <waypoint x="1211.700" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1596.200" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="29" town="town06">
    <waypoint x="1792.190" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1236.800" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1202.500" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="30" town="town06">
    <waypoint x="1475.041" y="11.243" z="0.000" pitch="0.0" roll="0.0" yaw="-9.028"/>
    <waypoint x="1536.490" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="31" town="town06">
    <waypoint x="1625.400" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="967.090" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-34.437" y="32.036" z="0.000" pitch="0.0" roll="0.0" yaw="152.888"/>
  </route>
  <route id="32" town="town06">
    <waypoint x="891.590" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-87.687" y="-28.283" z="0.000" pitch="0.0" roll="0.0" yaw="-19.937"/>
    <waypoint x="505.250" y="135.320" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="33" town="town06">
    <waypoint x="1457.800" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="13.110" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="34" town="town06">
    <waypoint x="486.880" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1001.390" y="10.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="35" town="town06">
    <waypoint x="306.745" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1130.390" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="36" town="town06">
    <waypoint x="1298.250" y="148.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="958.980" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1416.061" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="37" town="town06">
    <waypoint x="666.000" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="806.922" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="38" town="town06">
    <waypoint x="901.600" y="300.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="92.190" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="39" town="town06">
    <waypoint x="670.300" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="706.700" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1138.100" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1098.000" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="40" town="town06">
    <waypoint x="1856.300" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="720.590" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="41" town="town06">
    <waypoint x="630.000" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="238.290" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-32.880" y="-17.238" z="0.000" pitch="0.0" roll="0.0" yaw="27.112"/>
    <waypoint x="361.857" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="532.280" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="863.380" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="42" town="town06">
    <waypoint x="2209.608" y="3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2346.290" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1766.590" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="43" town="town06">
    <waypoint x="2101.750" y="148.120" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="2636.586" y="36.653" z="0.000" pitch="0.0" roll="0.0" yaw="-159.624"/>
  </route>
  <route id="44" town="town06">
    <waypoint x="501.600" y="285.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1071.990" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1045.590" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="726.890" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="45" town="town06">
    <waypoint x="1008.900" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1848.200" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="46" town="town06">
    <waypoint x="114.500" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1391.300" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="47" town="town06">
    <waypoint x="577.800" y="17.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="996.878" y="0.303" z="0.000" pitch="0.0" roll="0.0" yaw="1.044"/>
  </route>
  <route id="48" town="town06">
    <waypoint x="498.400" y="296.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1432.858" y="-3.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="2128.080" y="0.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="49" town="town06">
    <waypoint x="877.200" y="328.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="181.100" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="353.900" y="331.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
</routes>
