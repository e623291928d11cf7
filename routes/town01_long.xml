<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town01">
    <waypoint x="270.100" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="40.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="32.500" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="398.400" y="249.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="385.700" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="1" town="town01">
    <waypoint x="301.600" y="247.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="56.000" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="346.500" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="57.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="136.900" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="2" town="town01">
    <waypoint x="148.400" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="66.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="127.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="279.500" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="3" town="town01">
    <waypoint x="269.500" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="265.500" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="356.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="26.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="260.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="38.300" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="4" town="town01">
    <waypoint x="-1.600" y="16.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="401.600" y="119.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="101.600" y="119.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="5" town="town01">
    <waypoint x="274.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="34.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="176.800" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="72.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="6" town="town01">
    <waypoint x="201.600" y="23.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="180.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="398.400" y="274.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="157.400" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="60.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="7" town="town01">
    <waypoint x="327.200" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="115.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.600" y="130.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="42.700" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="8" town="town01">
    <waypoint x="21.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="51.400" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="28.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="22.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="143.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="9" town="town01">
    <waypoint x="326.700" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="401.600" y="79.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="401.600" y="240.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="169.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="10" town="town01">
    <waypoint x="171.800" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="401.600" y="38.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="164.600" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="301.600" y="247.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="11" town="town01">
    <waypoint x="279.200" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.600" y="32.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="79.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.400" y="120.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="65.700" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="159.400" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="115.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="301.600" y="115.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="12" town="town01">
    <waypoint x="41.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="136.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="373.300" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="13" town="town01">
    <waypoint x="18.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="201.600" y="82.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="320.100" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="329.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="14" town="town01">
    <waypoint x="198.400" y="63.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="398.400" y="183.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="281.800" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="155.400" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="398.400" y="115.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="398.400" y="63.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="369.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="15" town="town01">
    <waypoint x="1.600" y="276.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="51.200" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="327.600" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="16" town="town01">
    <waypoint x="167.700" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="298.400" y="27.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="133.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="53.200" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="62.100" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="98.400" y="25.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="257.400" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="17" town="town01">
    <waypoint x="298.400" y="71.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="401.600" y="98.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="301.600" y="115.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="327.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="81.100" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="254.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="18" town="town01">
    <waypoint x="398.400" y="273.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="34.100" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="201.600" y="181.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="79.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="19" town="town01">
    <waypoint x="98.400" y="177.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="238.200" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="301.600" y="82.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="234.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="98.400" y="228.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="20" town="town01">
    <waypoint x="35.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="126.000" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="177.900" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="227.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="154.300" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="21" town="town01">
    <waypoint x="98.400" y="184.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="401.600" y="57.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="198.400" y="217.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="345.200" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="75.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="22" town="town01">
    <waypoint x="56.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="301.600" y="127.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="128.600" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="283.000" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="179.000" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="115.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="139.200" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="23" town="town01">
    <waypoint x="101.600" y="23.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="198.400" y="250.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="301.600" y="58.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="177.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="298.400" y="68.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="24" town="town01">
    <waypoint x="398.400" y="209.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="301.600" y="130.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="401.600" y="29.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="298.400" y="176.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="25" town="town01">
    <waypoint x="401.600" y="180.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="198.400" y="36.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="15.900" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="398.400" y="275.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="360.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="26" town="town01">
    <waypoint x="198.400" y="272.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="198.400" y="29.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="117.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="228.200" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="218.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="52.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="27" town="town01">
    <waypoint x="363.300" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="65.400" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="243.100" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="219.500" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="73.900" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="260.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="28" town="town01">
    <waypoint x="298.400" y="123.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="259.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="198.400" y="181.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="234.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="21.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="224.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="301.600" y="82.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="29" town="town01">
    <waypoint x="401.600" y="236.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="82.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="101.600" y="277.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="261.000" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="51.900" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="144.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="30" town="town01">
    <waypoint x="401.600" y="196.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="54.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="298.400" y="122.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="345.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="102.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="31" town="town01">
    <waypoint x="198.400" y="251.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="298.400" y="172.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="201.600" y="17.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="301.600" y="79.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="179.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="221.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="32" town="town01">
    <waypoint x="68.500" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="144.100" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="301.600" y="65.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="169.700" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="281.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="275.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="263.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="201.600" y="63.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="401.600" y="203.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="33" town="town01">
    <waypoint x="401.600" y="225.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="398.400" y="280.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="326.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="222.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="325.900" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="34" town="town01">
    <waypoint x="301.600" y="261.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="398.400" y="215.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="24.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="124.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="398.400" y="90.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="35" town="town01">
    <waypoint x="-1.600" y="156.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.400" y="117.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="71.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="398.400" y="67.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="270.800" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="233.400" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="36" town="town01">
    <waypoint x="121.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="62.100" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="372.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="261.500" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="276.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="37" town="town01">
    <waypoint x="232.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="30.000" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="298.400" y="224.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="375.600" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="38" town="town01">
    <waypoint x="132.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="285.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="367.800" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="39" town="town01">
    <waypoint x="298.400" y="69.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="277.100" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.400" y="129.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="68.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="226.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="229.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="40" town="town01">
    <waypoint x="230.900" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="250.800" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="260.200" y="201.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="25.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="183.600" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="41" town="town01">
    <waypoint x="64.600" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.400" y="254.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="101.600" y="36.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="49.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="280.100" y="98.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="360.800" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="301.600" y="45.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="42" town="town01">
    <waypoint x="298.400" y="42.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="350.400" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="135.400" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="43" town="town01">
    <waypoint x="145.900" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="69.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="398.400" y="215.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="227.500" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="44" town="town01">
    <waypoint x="301.600" y="69.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="401.600" y="35.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="298.400" y="60.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="167.400" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="137.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="45" town="town01">
    <waypoint x="101.600" y="179.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="346.900" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="201.600" y="26.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="62.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="46" town="town01">
    <waypoint x="279.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="383.100" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.600" y="279.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="101.600" y="118.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="47" town="town01">
    <waypoint x="-1.600" y="16.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="401.600" y="66.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="298.400" y="275.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="264.000" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="16.500" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="279.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="230.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="227.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="44.200" y="198.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="98.400" y="172.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="26.900" y="101.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="48" town="town01">
    <waypoint x="284.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="298.400" y="221.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="315.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="338.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="49" town="town01">
    <waypoint x="1.600" y="166.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="254.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="101.600" y="54.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="149.100" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="16.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
</routes>
