<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town02">
    <waypoint x="-1.600" y="30.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="122.100" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="1" town="town02">
    <waypoint x="65.300" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="116.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="2" town="town02">
    <waypoint x="51.800" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="166.100" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="3" town="town02">
    <waypoint x="-1.600" y="89.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="136.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="4" town="town02">
    <waypoint x="177.800" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="149.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="5" town="town02">
    <waypoint x="40.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="29.400" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="180.400" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="6" town="town02">
    <waypoint x="201.600" y="166.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="92.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="7" town="town02">
    <waypoint x="51.000" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="30.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.600" y="25.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="8" town="town02">
    <waypoint x="76.900" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="58.800" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="9" town="town02">
    <waypoint x="198.400" y="149.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="198.400" y="17.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="179.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="10" town="town02">
    <waypoint x="54.500" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="141.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.400" y="104.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="11" town="town02">
    <waypoint x="201.600" y="103.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="101.600" y="150.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="20.500" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="12" town="town02">
    <waypoint x="198.400" y="148.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="21.500" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="19.800" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="13" town="town02">
    <waypoint x="148.100" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="61.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="46.200" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="14" town="town02">
    <waypoint x="-1.600" y="16.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="130.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="15" town="town02">
    <waypoint x="79.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="119.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="16" town="town02">
    <waypoint x="201.600" y="104.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="69.400" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="17" town="town02">
    <waypoint x="98.400" y="158.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="16.900" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="18" town="town02">
    <waypoint x="14.500" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="128.900" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="178.000" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="162.300" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="19" town="town02">
    <waypoint x="78.800" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="65.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="20" town="town02">
    <waypoint x="1.600" y="106.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="55.800" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="21" town="town02">
    <waypoint x="40.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="163.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="161.800" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="22" town="town02">
    <waypoint x="198.400" y="99.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="198.400" y="162.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="23" town="town02">
    <waypoint x="198.400" y="85.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="18.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="101.600" y="53.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="33.600" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="149.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="24" town="town02">
    <waypoint x="201.600" y="19.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="148.000" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="25" town="town02">
    <waypoint x="-1.600" y="154.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="63.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="100.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="26" town="town02">
    <waypoint x="135.500" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="79.400" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="27" town="town02">
    <waypoint x="54.800" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="99.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="28" town="town02">
    <waypoint x="130.700" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="129.300" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="29" town="town02">
    <waypoint x="82.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="51.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="147.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="30" town="town02">
    <waypoint x="71.600" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="109.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="32.100" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="31" town="town02">
    <waypoint x="168.200" y="181.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="71.600" y="68.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="32" town="town02">
    <waypoint x="198.400" y="141.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="146.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="65.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="33" town="town02">
    <waypoint x="176.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="98.400" y="155.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="34" town="town02">
    <waypoint x="132.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="19.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="35" town="town02">
    <waypoint x="-1.600" y="166.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="20.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="94.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="36" town="town02">
    <waypoint x="168.900" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="20.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="37" town="town02">
    <waypoint x="32.700" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="133.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="38" town="town02">
    <waypoint x="117.500" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="180.400" y="121.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="88.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="39" town="town02">
    <waypoint x="163.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="27.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="40" town="town02">
    <waypoint x="-1.600" y="48.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="140.600" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="40.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="41" town="town02">
    <waypoint x="134.900" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="182.700" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="45.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="42" town="town02">
    <waypoint x="201.600" y="163.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="140.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="43" town="town02">
    <waypoint x="98.400" y="45.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="29.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="44" town="town02">
    <waypoint x="1.600" y="29.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="34.500" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="45" town="town02">
    <waypoint x="154.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="198.400" y="36.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="159.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="46" town="town02">
    <waypoint x="37.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="35.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="47" town="town02">
    <waypoint x="53.300" y="178.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="77.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="48" town="town02">
    <waypoint x="39.100" y="71.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="46.400" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="49" town="town02">
    <waypoint x="98.400" y="48.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="148.900" y="118.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
</routes>
