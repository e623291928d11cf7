<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town10">
    <waypoint x="188.500" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="346.500" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="129.800" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="336.100" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="270.900" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="289.400" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="318.400" y="52.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="1" town="town10">
    <waypoint x="81.600" y="255.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="359.700" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="155.200" y="121.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="398.400" y="277.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="401.600" y="18.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="351.200" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="2" town="town10">
    <waypoint x="135.600" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="99.100" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="401.600" y="44.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="130.400" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="20.000" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="3" town="town10">
    <waypoint x="318.400" y="20.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="81.600" y="279.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="97.500" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="266.700" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="4" town="town10">
    <waypoint x="22.300" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="81.600" y="200.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="337.600" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="291.100" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="78.400" y="112.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="5" town="town10">
    <waypoint x="380.200" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="383.300" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="63.300" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="158.400" y="45.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="6" town="town10">
    <waypoint x="61.800" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="261.700" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="105.500" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="244.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="7" town="town10">
    <waypoint x="367.000" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="299.300" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="269.900" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="119.100" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="296.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="241.600" y="265.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="78.400" y="252.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="158.400" y="185.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="184.400" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="260.500" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="8" town="town10">
    <waypoint x="-1.600" y="125.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="136.100" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="247.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="363.700" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="318.400" y="38.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="161.600" y="19.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="9" town="town10">
    <waypoint x="283.900" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="81.600" y="105.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="299.200" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="24.100" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="10" town="town10">
    <waypoint x="-1.600" y="112.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="276.700" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="370.600" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="155.200" y="119.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="11" town="town10">
    <waypoint x="271.900" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="192.300" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="295.500" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="299.600" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="287.500" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="207.700" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="195.800" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="12" town="town10">
    <waypoint x="373.600" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="18.600" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="267.200" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="398.400" y="251.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="300.500" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="185.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="13" town="town10">
    <waypoint x="54.700" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="321.600" y="178.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="158.400" y="202.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="219.000" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="47.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="32.000" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="17.900" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="78.400" y="43.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="14" town="town10">
    <waypoint x="100.100" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="321.600" y="38.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="370.600" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="78.400" y="191.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="47.500" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="17.000" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="210.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="15" town="town10">
    <waypoint x="187.200" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="119.700" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="135.600" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="213.200" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="113.300" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="285.500" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="123.300" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="16" town="town10">
    <waypoint x="114.900" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="274.300" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="44.200" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="191.600" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="321.600" y="99.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="401.600" y="202.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="17" town="town10">
    <waypoint x="164.800" y="251.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="318.400" y="39.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="98.700" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="296.600" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="18" town="town10">
    <waypoint x="303.400" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="197.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="304.000" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="155.200" y="259.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="61.600" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="114.600" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="19" town="town10">
    <waypoint x="279.400" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="16.200" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="108.700" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="199.900" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="104.400" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="20" town="town10">
    <waypoint x="112.300" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="164.800" y="251.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="238.400" y="183.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="401.600" y="53.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="284.900" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="21" town="town10">
    <waypoint x="81.600" y="253.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="57.300" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="202.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="401.600" y="178.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="238.400" y="118.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="22" town="town10">
    <waypoint x="107.200" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="18.600" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="318.400" y="205.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="81.600" y="254.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="49.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="115.700" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="158.400" y="115.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="184.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="23" town="town10">
    <waypoint x="61.800" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="78.400" y="257.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="238.400" y="262.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="204.200" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="318.400" y="48.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="241.600" y="118.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="134.300" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="131.000" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="190.600" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="321.600" y="99.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="24" town="town10">
    <waypoint x="380.200" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="375.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="15.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="294.900" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="39.800" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="25" town="town10">
    <waypoint x="45.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="267.700" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="318.400" y="113.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="378.600" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="110.400" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="115.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="26" town="town10">
    <waypoint x="113.300" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="98.100" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="161.600" y="268.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="318.400" y="254.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="190.700" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="345.300" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="292.500" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="200.800" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="27" town="town10">
    <waypoint x="164.800" y="255.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="321.600" y="33.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="96.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="267.000" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="78.400" y="125.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="28" town="town10">
    <waypoint x="337.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="318.400" y="266.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="155.200" y="101.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="251.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="161.600" y="98.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="274.500" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="321.600" y="180.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="29" town="town10">
    <waypoint x="158.400" y="105.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="377.100" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="203.900" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="398.400" y="51.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="81.600" y="113.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="30" town="town10">
    <waypoint x="125.700" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="184.100" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="29.600" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="209.600" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="318.400" y="186.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="318.400" y="52.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="31" town="town10">
    <waypoint x="18.900" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="35.000" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="300.800" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="51.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="137.000" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="32" town="town10">
    <waypoint x="181.700" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="103.800" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="78.400" y="268.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="189.400" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="161.600" y="203.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="289.900" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="398.400" y="274.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="33" town="town10">
    <waypoint x="155.200" y="259.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="20.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="358.300" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="161.600" y="174.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="257.700" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="373.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="258.300" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="34" town="town10">
    <waypoint x="81.600" y="43.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="96.800" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="385.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="271.000" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="338.000" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="286.100" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="35" town="town10">
    <waypoint x="241.600" y="205.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="210.700" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="161.600" y="26.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="155.200" y="257.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="258.700" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="36" town="town10">
    <waypoint x="335.700" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="22.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="55.300" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="398.400" y="124.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="238.400" y="201.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="385.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="37" town="town10">
    <waypoint x="59.400" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="261.700" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="238.400" y="24.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="297.600" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="295.500" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="356.900" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="286.000" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="38" town="town10">
    <waypoint x="279.200" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="130.500" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="78.400" y="192.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="58.300" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="383.100" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="117.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="39" town="town10">
    <waypoint x="-1.600" y="114.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="155.200" y="27.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="300.400" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="258.000" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="57.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="39.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="158.400" y="118.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="40" town="town10">
    <waypoint x="113.900" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="161.600" y="119.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="359.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="78.400" y="258.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="161.600" y="280.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="358.100" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="41" town="town10">
    <waypoint x="158.400" y="260.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="81.600" y="44.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="294.300" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="217.100" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="106.400" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="182.900" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="81.600" y="244.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="261.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="112.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="42" town="town10">
    <waypoint x="100.500" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="274.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="99.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="318.400" y="175.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="161.600" y="198.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="43" town="town10">
    <waypoint x="31.700" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="164.800" y="114.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="321.600" y="104.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="318.400" y="100.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="107.600" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="44" town="town10">
    <waypoint x="381.800" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="191.800" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="38.300" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="351.000" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="179.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="117.400" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="96.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="45" town="town10">
    <waypoint x="99.000" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="155.200" y="50.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="219.900" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="52.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="107.500" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="22.500" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="104.800" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="46" town="town10">
    <waypoint x="223.600" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="161.600" y="117.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="212.400" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="344.500" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="294.800" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="126.700" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="128.500" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="47" town="town10">
    <waypoint x="282.100" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="186.200" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="49.300" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="199.900" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="192.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="219.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="321.600" y="100.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="281.100" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="220.000" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="161.600" y="113.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="48" town="town10">
    <waypoint x="62.300" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="356.800" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="342.200" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="217.000" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="123.000" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="187.100" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="59.500" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="49" town="town10">
    <waypoint x="63.000" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="376.800" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="201.300" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="30.900" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="398.400" y="249.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="158.400" y="187.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="155.200" y="96.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
</routes>
