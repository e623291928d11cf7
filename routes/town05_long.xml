<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town05">
    <waypoint x="591.600" y="100.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="151.600" y="313.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="365.200" y="184.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="773.153" y="-4.993" z="0.000" pitch="0.0" roll="0.0" yaw="5.021"/>
  </route>
  <route id="1" town="town05">
    <waypoint x="264.800" y="53.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="145.200" y="673.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="109.300" y="588.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="148.400" y="524.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="2" town="town05">
    <waypoint x="625.800" y="371.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="382.500" y="-8.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="481.600" y="327.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="695.200" y="304.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="3" town="town05">
    <waypoint x="122.100" y="261.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="348.300" y="374.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="219.372" y="1.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="4" town="town05">
    <waypoint x="695.200" y="505.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="790.000" y="594.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="507.900" y="594.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="701.600" y="640.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="5" town="town05">
    <waypoint x="777.041" y="5.889" z="0.000" pitch="0.0" roll="0.0" yaw="-174.982"/>
    <waypoint x="192.400" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="190.204" y="-8.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="387.000" y="-5.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="6" town="town05">
    <waypoint x="284.600" y="374.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="459.600" y="588.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="204.228" y="848.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="678.158" y="848.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="7" town="town05">
    <waypoint x="701.600" y="341.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="413.700" y="368.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="5.250" y="621.418" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="8" town="town05">
    <waypoint x="203.100" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="521.200" y="585.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="145.200" y="190.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="9" town="town05">
    <waypoint x="261.600" y="201.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="8.750" y="115.598" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="145.200" y="176.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
</routes>
