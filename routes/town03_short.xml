<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town03">
    <waypoint x="-1.600" y="215.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="148.400" y="98.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="1" town="town03">
    <waypoint x="511.000" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="220.950" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="2" town="town03">
    <waypoint x="598.400" y="34.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="369.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="3" town="town03">
    <waypoint x="130.300" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="236.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="63.200" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="68.900" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.400" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="4" town="town03">
    <waypoint x="399.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="176.434" y="174.174" z="0.000" pitch="0.0" roll="0.0" yaw="45.000"/>
  </route>
  <route id="5" town="town03">
    <waypoint x="298.400" y="22.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="97.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="6" town="town03">
    <waypoint x="90.900" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="173.110" y="170.850" z="0.000" pitch="0.0" roll="0.0" yaw="45.000"/>
  </route>
  <route id="7" town="town03">
    <waypoint x="506.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="451.600" y="221.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="8" town="town03">
    <waypoint x="219.350" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="366.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="384.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="480.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="9" town="town03">
    <waypoint x="304.800" y="381.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="395.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="10" town="town03">
    <waypoint x="207.150" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="339.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="11" town="town03">
    <waypoint x="-1.600" y="73.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="207.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="301.600" y="66.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="12" town="town03">
    <waypoint x="134.300" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="151.600" y="356.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="13" town="town03">
    <waypoint x="206.800" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="121.800" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="14" town="town03">
    <waypoint x="350.000" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="331.500" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="15" town="town03">
    <waypoint x="544.800" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="534.300" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="411.650" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="16" town="town03">
    <waypoint x="321.700" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="573.350" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="259.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="17" town="town03">
    <waypoint x="223.250" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="84.900" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="18" town="town03">
    <waypoint x="601.600" y="131.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="355.000" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="298.400" y="72.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="19" town="town03">
    <waypoint x="74.700" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="65.400" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="20" town="town03">
    <waypoint x="277.050" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="170.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="21" town="town03">
    <waypoint x="304.800" y="262.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="370.700" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="22" town="town03">
    <waypoint x="451.600" y="396.550" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="391.700" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="23" town="town03">
    <waypoint x="330.400" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="429.944" y="285.420" z="0.000" pitch="0.0" roll="0.0" yaw="-52.533"/>
  </route>
  <route id="24" town="town03">
    <waypoint x="253.050" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="178.413" y="176.153" z="0.000" pitch="0.0" roll="0.0" yaw="45.000"/>
  </route>
  <route id="25" town="town03">
    <waypoint x="298.400" y="21.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="74.600" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="26" town="town03">
    <waypoint x="569.200" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="499.400" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="27" town="town03">
    <waypoint x="598.400" y="17.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="451.600" y="206.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="28" town="town03">
    <waypoint x="326.700" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="448.400" y="35.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="29" town="town03">
    <waypoint x="356.800" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="205.250" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="148.400" y="195.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="30" town="town03">
    <waypoint x="239.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="488.500" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="31" town="town03">
    <waypoint x="601.600" y="84.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="534.000" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="32" town="town03">
    <waypoint x="295.200" y="209.950" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="343.400" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="33" town="town03">
    <waypoint x="390.100" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="179.590" y="181.850" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
  </route>
  <route id="34" town="town03">
    <waypoint x="295.200" y="427.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="151.600" y="274.150" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="35" town="town03">
    <waypoint x="261.472" y="263.732" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
    <waypoint x="151.600" y="247.750" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="51.400" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="36" town="town03">
    <waypoint x="-1.600" y="120.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="129.900" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="37" town="town03">
    <waypoint x="125.000" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="298.400" y="367.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="295.200" y="227.250" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="38" town="town03">
    <waypoint x="601.600" y="224.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="402.300" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="39" town="town03">
    <waypoint x="351.600" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="173.700" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="40" town="town03">
    <waypoint x="598.400" y="270.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="328.600" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="41" town="town03">
    <waypoint x="251.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="318.800" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="42" town="town03">
    <waypoint x="183.450" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="148.400" y="219.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="37.300" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="43" town="town03">
    <waypoint x="151.600" y="192.050" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="151.600" y="355.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="44" town="town03">
    <waypoint x="205.300" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="301.600" y="364.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="301.600" y="416.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="45" town="town03">
    <waypoint x="451.600" y="226.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="598.400" y="209.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="598.400" y="60.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="46" town="town03">
    <waypoint x="448.400" y="102.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="304.800" y="131.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="47" town="town03">
    <waypoint x="326.800" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="301.600" y="20.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="48" town="town03">
    <waypoint x="133.000" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="38.900" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="49" town="town03">
    <waypoint x="38.700" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="63.300" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
</routes>
