<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town01">
    <waypoint x="345.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="73.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="1" town="town01">
    <waypoint x="298.400" y="172.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="330.400" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="2" town="town01">
    <waypoint x="198.400" y="241.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="274.300" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="3" town="town01">
    <waypoint x="98.400" y="123.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="301.600" y="24.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="4" town="town01">
    <waypoint x="271.400" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.600" y="165.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="5" town="town01">
    <waypoint x="145.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="250.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="25.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="6" town="town01">
    <waypoint x="47.300" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="141.900" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="7" town="town01">
    <waypoint x="339.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="398.400" y="238.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="398.400" y="184.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="8" town="town01">
    <waypoint x="98.400" y="62.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="32.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="201.600" y="233.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="9" town="town01">
    <waypoint x="398.400" y="18.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="248.200" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="10" town="town01">
    <waypoint x="266.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="56.600" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="11" town="town01">
    <waypoint x="42.100" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="148.000" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="178.700" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="12" town="town01">
    <waypoint x="281.400" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="183.100" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="13" town="town01">
    <waypoint x="98.400" y="65.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="324.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="14" town="town01">
    <waypoint x="60.500" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="279.900" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="15" town="town01">
    <waypoint x="62.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="143.300" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="16" town="town01">
    <waypoint x="252.700" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="135.400" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="17" town="town01">
    <waypoint x="38.600" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="261.000" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="18" town="town01">
    <waypoint x="125.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="64.500" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="19" town="town01">
    <waypoint x="198.400" y="133.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="345.100" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="20" town="town01">
    <waypoint x="398.400" y="222.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="298.400" y="81.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="21" town="town01">
    <waypoint x="398.400" y="52.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="325.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="301.600" y="178.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="22" town="town01">
    <waypoint x="198.400" y="41.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="26.800" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="23" town="town01">
    <waypoint x="301.600" y="126.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="234.900" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="24" town="town01">
    <waypoint x="1.600" y="142.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="171.700" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="177.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="227.000" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="25" town="town01">
    <waypoint x="198.400" y="261.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="246.800" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="26" town="town01">
    <waypoint x="98.400" y="122.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="169.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="131.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="27" town="town01">
    <waypoint x="37.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="105.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="28" town="town01">
    <waypoint x="98.400" y="45.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="167.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="365.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="29" town="town01">
    <waypoint x="38.700" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="251.200" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="30" town="town01">
    <waypoint x="1.600" y="143.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="249.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="260.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="31" town="town01">
    <waypoint x="280.200" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="344.300" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="398.400" y="198.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="32" town="town01">
    <waypoint x="228.600" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="336.700" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="33" town="town01">
    <waypoint x="1.600" y="273.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="198.400" y="221.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="298.400" y="119.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="34" town="town01">
    <waypoint x="45.000" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="273.700" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="35" town="town01">
    <waypoint x="275.500" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="33.900" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="36" town="town01">
    <waypoint x="136.500" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="127.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="37" town="town01">
    <waypoint x="301.600" y="231.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="282.800" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="38" town="town01">
    <waypoint x="301.600" y="235.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="131.500" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="39" town="town01">
    <waypoint x="101.600" y="133.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="401.600" y="170.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="40" town="town01">
    <waypoint x="401.600" y="17.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="298.400" y="25.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="41" town="town01">
    <waypoint x="98.400" y="82.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="51.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="218.400" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="42" town="town01">
    <waypoint x="271.800" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="173.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="124.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="45.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="43" town="town01">
    <waypoint x="298.400" y="272.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="23.000" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="44" town="town01">
    <waypoint x="275.000" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="298.400" y="215.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="174.500" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="45" town="town01">
    <waypoint x="101.600" y="170.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="232.700" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="46" town="town01">
    <waypoint x="401.600" y="133.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="401.600" y="267.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="47" town="town01">
    <waypoint x="298.400" y="115.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="301.600" y="168.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="48" town="town01">
    <waypoint x="267.700" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="57.800" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="49" town="town01">
    <waypoint x="133.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="230.800" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="320.700" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
</routes>
