<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town05">
    <waypoint x="841.250" y="688.205" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="841.250" y="530.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="1" town="town05">
    <waypoint x="546.000" y="261.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="451.300" y="594.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="2" town="town05">
    <waypoint x="284.900" y="588.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="365.200" y="293.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="3" town="town05">
    <waypoint x="427.400" y="704.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="240.500" y="701.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="194.500" y="704.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="4" town="town05">
    <waypoint x="279.900" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="374.800" y="172.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="478.400" y="227.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="5" town="town05">
    <waypoint x="368.400" y="508.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="420.900" y="255.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="6" town="town05">
    <waypoint x="481.600" y="458.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="588.400" y="187.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="7" town="town05">
    <waypoint x="855.250" y="703.541" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="585.200" y="780.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="8" town="town05">
    <waypoint x="239.100" y="374.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="295.900" y="475.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="9" town="town05">
    <waypoint x="841.250" y="550.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="788.800" y="261.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="10" town="town05">
    <waypoint x="406.000" y="841.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="713.459" y="841.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="11" town="town05">
    <waypoint x="673.100" y="585.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="588.400" y="289.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="12" town="town05">
    <waypoint x="478.400" y="393.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="255.200" y="407.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="13" town="town05">
    <waypoint x="163.313" y="848.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="397.100" y="695.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="14" town="town05">
    <waypoint x="438.300" y="478.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="549.000" y="261.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="15" town="town05">
    <waypoint x="701.600" y="291.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="630.200" y="365.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="16" town="town05">
    <waypoint x="444.200" y="368.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="594.800" y="441.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="594.800" y="445.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="475.200" y="432.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="17" town="town05">
    <waypoint x="122.000" y="594.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="8.750" y="734.422" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="95.835" y="848.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="18" town="town05">
    <waypoint x="637.100" y="585.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="848.250" y="504.600" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="19" town="town05">
    <waypoint x="858.750" y="697.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="776.091" y="858.248" z="0.000" pitch="0.0" roll="0.0" yaw="174.981"/>
  </route>
  <route id="20" town="town05">
    <waypoint x="733.016" y="848.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="848.250" y="534.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="21" town="town05">
    <waypoint x="591.600" y="498.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="698.400" y="546.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="22" town="town05">
    <waypoint x="540.500" y="484.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="585.200" y="233.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="23" town="town05">
    <waypoint x="440.700" y="588.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="695.200" y="650.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="24" town="town05">
    <waypoint x="371.600" y="191.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="559.200" y="255.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="25" town="town05">
    <waypoint x="264.800" y="681.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="534.700" y="591.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="26" town="town05">
    <waypoint x="24.332" y="829.512" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
    <waypoint x="-8.750" y="647.420" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="27" town="town05">
    <waypoint x="594.800" y="81.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="704.800" y="458.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="28" town="town05">
    <waypoint x="264.800" y="230.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="481.600" y="195.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="29" town="town05">
    <waypoint x="484.800" y="455.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="261.600" y="652.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="30" town="town05">
    <waypoint x="701.600" y="289.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="547.600" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="31" town="town05">
    <waypoint x="374.800" y="661.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="136.811" y="855.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
</routes>
