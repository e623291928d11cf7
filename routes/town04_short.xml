<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town04">
    <waypoint x="601.600" y="414.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="416.700" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="1" town="town04">
    <waypoint x="1401.750" y="261.788" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1401.750" y="632.990" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="2" town="town04">
    <waypoint x="487.491" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="114.027" y="17.063" z="0.000" pitch="0.0" roll="0.0" yaw="165.012"/>
  </route>
  <route id="3" town="town04">
    <waypoint x="273.070" y="498.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="491.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="4" town="town04">
    <waypoint x="1112.970" y="988.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1386.686" y="867.774" z="0.000" pitch="0.0" roll="0.0" yaw="-84.994"/>
    <waypoint x="1388.250" y="760.242" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="5" town="town04">
    <waypoint x="409.481" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="243.053" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="6" town="town04">
    <waypoint x="798.400" y="608.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="777.700" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="598.400" y="411.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="7" town="town04">
    <waypoint x="398.400" y="613.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="637.100" y="498.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="8" town="town04">
    <waypoint x="892.300" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="891.300" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="9" town="town04">
    <waypoint x="-1.750" y="189.289" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="256.397" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="10" town="town04">
    <waypoint x="1058.230" y="505.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="855.100" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="748.600" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="11" town="town04">
    <waypoint x="489.600" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="344.100" y="501.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="12" town="town04">
    <waypoint x="863.624" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="553.089" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="13" town="town04">
    <waypoint x="1388.250" y="510.194" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1388.250" y="265.147" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="14" town="town04">
    <waypoint x="23.078" y="926.203" z="0.000" pitch="0.0" roll="0.0" yaw="-124.994"/>
    <waypoint x="-1.750" y="603.310" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="15" town="town04">
    <waypoint x="569.600" y="698.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="526.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="16" town="town04">
    <waypoint x="748.700" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="801.600" y="479.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="801.600" y="625.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="17" town="town04">
    <waypoint x="451.600" y="698.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="458.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="18" town="town04">
    <waypoint x="872.900" y="495.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1315.782" y="480.740" z="0.000" pitch="0.0" roll="0.0" yaw="-27.704"/>
  </route>
  <route id="19" town="town04">
    <waypoint x="11.750" y="347.857" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="258.670" y="494.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="354.670" y="494.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="20" town="town04">
    <waypoint x="798.400" y="319.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1001.600" y="452.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="21" town="town04">
    <waypoint x="805.660" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="933.146" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="22" town="town04">
    <waypoint x="753.800" y="498.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="973.600" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="23" town="town04">
    <waypoint x="-1.750" y="428.610" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.750" y="203.450" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="24" town="town04">
    <waypoint x="1398.250" y="832.341" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1148.016" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="25" town="town04">
    <waypoint x="738.400" y="498.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="702.300" y="701.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="26" town="town04">
    <waypoint x="479.900" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="451.800" y="495.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="27" town="town04">
    <waypoint x="301.300" y="501.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="11.750" y="717.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="28" town="town04">
    <waypoint x="1333.696" y="418.407" z="0.000" pitch="0.0" roll="0.0" yaw="127.149"/>
    <waypoint x="1401.750" y="810.511" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="29" town="town04">
    <waypoint x="682.000" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="522.700" y="504.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="30" town="town04">
    <waypoint x="1037.730" y="501.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1001.600" y="678.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="31" town="town04">
    <waypoint x="1052.930" y="501.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="998.400" y="340.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="32" town="town04">
    <waypoint x="347.603" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="197.787" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="33" town="town04">
    <waypoint x="774.600" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="623.500" y="504.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="34" town="town04">
    <waypoint x="165.470" y="498.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="398.400" y="327.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="35" town="town04">
    <waypoint x="479.500" y="701.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="473.700" y="498.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="36" town="town04">
    <waypoint x="1398.250" y="494.590" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1398.250" y="778.405" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="37" town="town04">
    <waypoint x="902.500" y="701.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="763.800" y="701.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="38" town="town04">
    <waypoint x="944.279" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1088.416" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="39" town="town04">
    <waypoint x="1234.491" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1050.051" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="960.554" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="40" town="town04">
    <waypoint x="526.699" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="216.439" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="186.757" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="41" town="town04">
    <waypoint x="1023.940" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="765.157" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="42" town="town04">
    <waypoint x="970.316" y="1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1273.800" y="3.840" z="0.000" pitch="0.0" roll="0.0" yaw="5.002"/>
  </route>
  <route id="43" town="town04">
    <waypoint x="572.800" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="562.900" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="545.200" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="398.400" y="469.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="44" town="town04">
    <waypoint x="867.500" y="698.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1078.000" y="498.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="45" town="town04">
    <waypoint x="1341.507" y="41.787" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
    <waypoint x="1238.975" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="46" town="town04">
    <waypoint x="1279.848" y="994.889" z="0.000" pitch="0.0" roll="0.0" yaw="164.996"/>
    <waypoint x="1154.435" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="47" town="town04">
    <waypoint x="17.218" y="914.678" z="0.000" pitch="0.0" roll="0.0" yaw="-114.998"/>
    <waypoint x="175.570" y="498.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="48" town="town04">
    <waypoint x="453.267" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="261.163" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="49" town="town04">
    <waypoint x="1052.808" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1206.796" y="1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
</routes>
