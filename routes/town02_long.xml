<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town02">
    <waypoint x="170.100" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="181.900" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="20.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="84.600" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="84.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="62.200" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="21.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="56.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="144.900" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="45.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="1" town="town02">
    <waypoint x="98.400" y="154.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="119.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="97.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="63.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="167.000" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="39.000" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="73.600" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="136.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="2" town="town02">
    <waypoint x="143.500" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="43.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="151.500" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="119.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="50.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="26.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="18.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="182.100" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="3" town="town02">
    <waypoint x="40.600" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="132.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="40.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="166.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="4" town="town02">
    <waypoint x="1.600" y="159.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="171.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="161.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="27.100" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.600" y="41.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="13.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="84.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="5" town="town02">
    <waypoint x="143.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="122.100" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="14.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="16.200" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="126.100" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="6" town="town02">
    <waypoint x="198.400" y="70.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.400" y="96.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.400" y="143.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="53.000" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="201.600" y="51.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="201.600" y="67.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="7" town="town02">
    <waypoint x="148.600" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="38.700" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="177.200" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="47.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="45.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="162.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="36.800" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="41.100" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="8" town="town02">
    <waypoint x="34.900" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="198.400" y="89.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="198.400" y="150.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="156.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="9" town="town02">
    <waypoint x="118.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="119.800" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="82.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="15.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="103.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="10" town="town02">
    <waypoint x="98.400" y="22.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="36.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="54.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="134.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="44.400" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="151.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="186.200" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="52.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="11" town="town02">
    <waypoint x="201.600" y="87.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="38.000" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="50.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="29.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="95.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="153.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="12" town="town02">
    <waypoint x="145.500" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="59.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="83.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.400" y="27.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="170.200" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="179.900" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="54.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="13" town="town02">
    <waypoint x="76.400" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="48.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="117.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="41.100" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="151.100" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="86.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="158.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="14" town="town02">
    <waypoint x="201.600" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="75.800" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="144.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="41.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="198.400" y="67.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="15" town="town02">
    <waypoint x="161.300" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.600" y="50.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="135.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="201.600" y="96.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="145.400" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="29.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="116.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="155.600" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="16" town="town02">
    <waypoint x="-1.600" y="125.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="64.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="17.400" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="159.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="17" town="town02">
    <waypoint x="21.100" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="52.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="98.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="149.800" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="77.300" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="98.400" y="30.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="159.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="18" town="town02">
    <waypoint x="117.500" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="18.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="156.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="39.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="58.700" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="152.300" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="160.400" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="182.400" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="19" town="town02">
    <waypoint x="16.100" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="146.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="26.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="74.900" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="182.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="172.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="20" town="town02">
    <waypoint x="169.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="185.300" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="95.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="128.500" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="68.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="141.400" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="31.800" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="137.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="21" town="town02">
    <waypoint x="98.400" y="151.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="149.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="74.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.600" y="155.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="24.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="29.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="45.600" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="22" town="town02">
    <waypoint x="50.400" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="23.200" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="139.500" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="49.600" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="94.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="152.900" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="138.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="23" town="town02">
    <waypoint x="45.700" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="17.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="149.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="168.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="23.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="24" town="town02">
    <waypoint x="201.600" y="97.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="151.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="23.300" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="184.000" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="47.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="25.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="26.100" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="98.400" y="99.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="25" town="town02">
    <waypoint x="119.100" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="98.400" y="86.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="85.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="83.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="78.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="198.400" y="147.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="137.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="26" town="town02">
    <waypoint x="76.800" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="171.000" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="174.700" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="42.900" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="49.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="99.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="27" town="town02">
    <waypoint x="155.700" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="164.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.600" y="140.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="76.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="138.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="28" town="town02">
    <waypoint x="124.500" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="133.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="130.400" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="162.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="146.800" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="42.800" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="44.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="14.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="201.600" y="32.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="29" town="town02">
    <waypoint x="101.600" y="103.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="67.400" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="166.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="162.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="198.400" y="91.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="79.200" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="25.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="65.100" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="55.000" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="30" town="town02">
    <waypoint x="-1.600" y="126.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="137.400" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="49.100" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="16.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="147.000" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="91.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="31" town="town02">
    <waypoint x="101.600" y="85.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="153.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="127.300" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="175.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="31.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="32" town="town02">
    <waypoint x="-1.600" y="50.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="114.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="58.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="161.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="149.800" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="33" town="town02">
    <waypoint x="60.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="78.200" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="21.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="102.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="14.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="201.600" y="138.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="162.000" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="74.000" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="31.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="34" town="town02">
    <waypoint x="198.400" y="65.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="139.000" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="143.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="153.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="35" town="town02">
    <waypoint x="98.400" y="15.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="164.400" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="97.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="77.200" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="182.600" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="157.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="26.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="36" town="town02">
    <waypoint x="181.400" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="198.400" y="68.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="130.700" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="201.600" y="84.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="138.400" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="37" town="town02">
    <waypoint x="201.600" y="153.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="77.100" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="15.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="143.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="22.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="101.600" y="51.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="201.600" y="17.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="147.000" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="38" town="town02">
    <waypoint x="101.600" y="25.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="179.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="182.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="98.400" y="104.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="62.100" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="198.400" y="156.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="39" town="town02">
    <waypoint x="165.100" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="163.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.400" y="21.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="127.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="160.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="27.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="139.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="158.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="40" town="town02">
    <waypoint x="1.600" y="96.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="29.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="198.400" y="42.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="46.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="44.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="21.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="145.900" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="110.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="103.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="90.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="41" town="town02">
    <waypoint x="98.400" y="149.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="198.400" y="64.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="42.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="201.600" y="101.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="47.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="42" town="town02">
    <waypoint x="117.200" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="44.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="77.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="118.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="121.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="154.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.400" y="17.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="33.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="43" town="town02">
    <waypoint x="130.100" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="28.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="58.200" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="130.500" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="98.400" y="23.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.400" y="18.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="46.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="163.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="44" town="town02">
    <waypoint x="101.600" y="91.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="83.200" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="177.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="120.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="21.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="201.600" y="91.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="45" town="town02">
    <waypoint x="101.600" y="104.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="27.900" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="42.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="60.900" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="151.200" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="140.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="46" town="town02">
    <waypoint x="101.600" y="153.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="172.700" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="120.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="171.800" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="47" town="town02">
    <waypoint x="30.100" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="151.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="89.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="160.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="198.400" y="102.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="43.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="160.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="48" town="town02">
    <waypoint x="1.600" y="158.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="157.000" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="98.400" y="39.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="177.900" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="139.500" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="90.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="36.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="83.500" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="49" town="town02">
    <waypoint x="128.400" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="98.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="48.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="55.600" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="173.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="30.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="152.900" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="164.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
</routes>
