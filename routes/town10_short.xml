<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town10">
    <waypoint x="-1.600" y="186.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="108.600" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="196.900" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="1" town="town10">
    <waypoint x="273.300" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="203.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="2" town="town10">
    <waypoint x="17.100" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="185.000" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="3" town="town10">
    <waypoint x="351.400" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="301.000" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="4" town="town10">
    <waypoint x="98.400" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="101.000" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="5" town="town10">
    <waypoint x="278.700" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="134.800" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="35.800" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="6" town="town10">
    <waypoint x="303.900" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="346.100" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="398.400" y="53.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="302.600" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="7" town="town10">
    <waypoint x="164.800" y="17.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="161.600" y="180.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="212.800" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="8" town="town10">
    <waypoint x="356.700" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="298.600" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="9" town="town10">
    <waypoint x="63.900" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="197.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="10" town="town10">
    <waypoint x="164.800" y="40.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="119.700" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="30.500" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="11" town="town10">
    <waypoint x="111.200" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="196.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="33.400" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="12" town="town10">
    <waypoint x="161.600" y="104.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="199.400" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="40.400" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="13" town="town10">
    <waypoint x="190.500" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="321.600" y="99.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="14" town="town10">
    <waypoint x="114.500" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="196.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="15" town="town10">
    <waypoint x="161.600" y="197.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="279.400" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="16" town="town10">
    <waypoint x="29.500" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="135.800" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="78.400" y="117.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="17" town="town10">
    <waypoint x="1.600" y="115.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="158.400" y="56.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="18" town="town10">
    <waypoint x="1.600" y="181.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="108.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="19" town="town10">
    <waypoint x="241.600" y="269.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="321.600" y="279.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="20" town="town10">
    <waypoint x="401.600" y="22.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="342.700" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="21" town="town10">
    <waypoint x="367.800" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="377.600" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="22" town="town10">
    <waypoint x="97.100" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="116.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="23" town="town10">
    <waypoint x="158.400" y="55.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="318.400" y="125.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="24" town="town10">
    <waypoint x="321.600" y="271.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="155.200" y="274.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="25" town="town10">
    <waypoint x="164.800" y="249.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="211.000" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="26" town="town10">
    <waypoint x="28.900" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="198.800" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="108.200" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="27" town="town10">
    <waypoint x="216.000" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="126.000" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="28" town="town10">
    <waypoint x="339.600" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="81.600" y="113.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="29" town="town10">
    <waypoint x="24.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="105.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="117.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="34.700" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="59.500" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="30" town="town10">
    <waypoint x="238.400" y="178.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="118.000" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="31" town="town10">
    <waypoint x="115.400" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="341.900" y="223.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="32" town="town10">
    <waypoint x="321.600" y="36.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="205.900" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="33" town="town10">
    <waypoint x="81.600" y="103.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="189.900" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="34" town="town10">
    <waypoint x="401.600" y="115.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="296.700" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="155.200" y="197.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="35" town="town10">
    <waypoint x="318.400" y="199.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="193.600" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="110.400" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="36" town="town10">
    <waypoint x="371.100" y="79.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="258.700" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="348.800" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="37" town="town10">
    <waypoint x="321.600" y="272.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="338.800" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="38" town="town10">
    <waypoint x="222.500" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="219.600" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="39" town="town10">
    <waypoint x="158.400" y="39.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="15.900" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="40" town="town10">
    <waypoint x="182.000" y="76.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="362.200" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="41" town="town10">
    <waypoint x="155.200" y="185.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="28.800" y="158.000" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="32.100" y="70.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="42" town="town10">
    <waypoint x="356.400" y="73.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="161.600" y="20.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="43" town="town10">
    <waypoint x="208.700" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="257.600" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="164.800" y="37.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="44" town="town10">
    <waypoint x="186.200" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="276.500" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="289.000" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="398.400" y="175.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="45" town="town10">
    <waypoint x="183.700" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="161.600" y="261.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="46" town="town10">
    <waypoint x="241.600" y="40.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="266.100" y="220.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="256.700" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="47" town="town10">
    <waypoint x="206.600" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="99.300" y="229.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="164.800" y="191.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="48" town="town10">
    <waypoint x="155.200" y="31.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1.600" y="32.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="49" town="town10">
    <waypoint x="127.800" y="142.000" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="185.300" y="226.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="155.200" y="280.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
</routes>
