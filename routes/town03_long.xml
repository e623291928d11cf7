<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town03">
    <waypoint x="389.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="240.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="598.400" y="223.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="451.600" y="229.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="451.600" y="401.450" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="1" town="town03">
    <waypoint x="554.300" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="33.400" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="364.900" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="151.600" y="55.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="2" town="town03">
    <waypoint x="17.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="23.500" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="78.700" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="173.792" y="176.052" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
  </route>
  <route id="3" town="town03">
    <waypoint x="301.600" y="17.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="249.000" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="378.700" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="510.800" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="4" town="town03">
    <waypoint x="393.900" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="151.600" y="246.150" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="492.250" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="355.000" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="5" town="town03">
    <waypoint x="270.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="571.100" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="304.800" y="79.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="6" town="town03">
    <waypoint x="134.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="395.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="148.400" y="97.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="265.050" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="267.765" y="270.025" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
  </route>
  <route id="7" town="town03">
    <waypoint x="451.600" y="19.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="121.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="501.900" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="304.800" y="58.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="8" town="town03">
    <waypoint x="331.700" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="495.300" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="262.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="247.200" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="9" town="town03">
    <waypoint x="248.461" y="250.721" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
    <waypoint x="485.500" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="529.900" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="573.050" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="535.400" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="10" town="town03">
    <waypoint x="301.600" y="391.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="524.000" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="55.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="15.400" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="11" town="town03">
    <waypoint x="62.000" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="123.700" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="17.100" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="151.600" y="27.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="301.600" y="400.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="12" town="town03">
    <waypoint x="151.600" y="249.550" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="298.400" y="258.550" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="336.200" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="359.300" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="451.600" y="33.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="451.600" y="117.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="410.300" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="13" town="town03">
    <waypoint x="304.800" y="201.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="108.000" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="48.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="412.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="166.100" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="14" town="town03">
    <waypoint x="508.100" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="336.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="598.400" y="96.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="488.200" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="-1.600" y="100.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="15" town="town03">
    <waypoint x="451.600" y="401.850" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="581.400" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="151.600" y="190.750" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="116.100" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="35.800" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="16" town="town03">
    <waypoint x="80.800" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="148.400" y="424.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="369.750" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="235.500" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="281.500" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="219.800" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="17" town="town03">
    <waypoint x="61.000" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="407.200" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="295.200" y="423.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="391.300" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="18" town="town03">
    <waypoint x="301.600" y="231.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="431.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="85.600" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="298.400" y="95.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="295.200" y="89.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="298.400" y="36.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="151.600" y="26.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="19" town="town03">
    <waypoint x="1.600" y="316.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="298.400" y="226.750" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="26.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="148.400" y="130.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="339.800" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="20" town="town03">
    <waypoint x="601.600" y="234.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="412.400" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="555.500" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="532.350" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="601.600" y="407.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="21" town="town03">
    <waypoint x="195.950" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="301.600" y="211.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="532.700" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="129.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="124.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="22" town="town03">
    <waypoint x="258.750" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="250.679" y="248.419" z="0.000" pitch="0.0" roll="0.0" yaw="45.000"/>
    <waypoint x="151.600" y="54.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="-1.600" y="104.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="535.300" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="23" town="town03">
    <waypoint x="335.600" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="425.700" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="323.500" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="151.600" y="348.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="24" town="town03">
    <waypoint x="-1.600" y="208.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="451.600" y="361.650" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="451.600" y="60.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="25" town="town03">
    <waypoint x="357.000" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="408.300" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="210.250" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="26" town="town03">
    <waypoint x="451.600" y="259.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="148.400" y="355.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="407.400" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="27" town="town03">
    <waypoint x="472.700" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="506.600" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="151.600" y="17.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="301.600" y="256.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="28" town="town03">
    <waypoint x="-1.600" y="273.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="327.850" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="295.200" y="395.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="298.400" y="326.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="434.100" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="29" town="town03">
    <waypoint x="35.600" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="497.350" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="68.500" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="30" town="town03">
    <waypoint x="304.800" y="329.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="298.400" y="191.950" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="451.600" y="115.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="31" town="town03">
    <waypoint x="394.400" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="538.300" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="169.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="391.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="195.900" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="32" town="town03">
    <waypoint x="298.400" y="114.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="263.310" y="265.570" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
    <waypoint x="100.700" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="259.250" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="566.200" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="33" town="town03">
    <waypoint x="255.900" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1.600" y="401.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="355.000" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="116.400" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="34" town="town03">
    <waypoint x="478.600" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="246.835" y="249.095" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
    <waypoint x="295.200" y="50.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="133.400" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="-1.600" y="350.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="35" town="town03">
    <waypoint x="544.200" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="390.900" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="521.800" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="148.400" y="69.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="36" town="town03">
    <waypoint x="565.200" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="451.600" y="21.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="351.600" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="199.150" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="250.700" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="37" town="town03">
    <waypoint x="151.600" y="81.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1.600" y="230.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="129.200" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="541.400" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="38" town="town03">
    <waypoint x="304.800" y="110.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="173.155" y="175.415" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
    <waypoint x="507.700" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="39" town="town03">
    <waypoint x="570.300" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="253.200" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="552.600" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="266.900" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="40" town="town03">
    <waypoint x="538.900" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="570.650" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="131.400" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="41" town="town03">
    <waypoint x="217.450" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="276.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="522.100" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="365.000" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="210.700" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="42" town="town03">
    <waypoint x="-1.600" y="13.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="327.150" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="148.400" y="196.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="451.600" y="28.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="514.700" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="43" town="town03">
    <waypoint x="601.600" y="174.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="301.600" y="207.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="64.000" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="151.600" y="184.150" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="151.600" y="365.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="257.900" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="298.400" y="405.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="44" town="town03">
    <waypoint x="29.200" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="301.600" y="49.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="301.600" y="238.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="207.850" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="432.200" y="-1.600" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="531.800" y="148.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="25.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="45" town="town03">
    <waypoint x="221.600" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="301.600" y="128.200" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="538.000" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="298.400" y="74.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="253.050" y="145.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="46" town="town03">
    <waypoint x="551.700" y="451.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="385.100" y="154.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="357.700" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="57.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="47" town="town03">
    <waypoint x="359.600" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="106.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="513.850" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="298.400" y="39.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="48" town="town03">
    <waypoint x="295.200" y="184.250" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="238.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="38.000" y="1.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.600" y="415.700" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="106.600" y="448.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="49" town="town03">
    <waypoint x="301.600" y="212.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="301.600" y="81.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="566.400" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="325.700" y="151.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
</routes>
