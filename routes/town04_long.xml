<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town04">
    <waypoint x="164.170" y="494.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="598.400" y="529.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="998.400" y="434.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="998.400" y="368.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="601.600" y="454.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="1" town="town04">
    <waypoint x="479.412" y="1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="737.000" y="504.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="2" town="town04">
    <waypoint x="11.750" y="674.122" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="898.671" y="991.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="3" town="town04">
    <waypoint x="749.100" y="504.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="401.600" y="445.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="830.800" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1030.200" y="494.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="4" town="town04">
    <waypoint x="164.400" y="505.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="789.969" y="988.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1218.775" y="988.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1379.713" y="905.975" z="0.000" pitch="0.0" roll="0.0" yaw="-64.990"/>
  </route>
  <route id="5" town="town04">
    <waypoint x="1037.730" y="505.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1377.153" y="88.536" z="0.000" pitch="0.0" roll="0.0" yaw="-115.010"/>
  </route>
  <route id="6" town="town04">
    <waypoint x="896.700" y="701.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1388.250" y="163.830" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="7" town="town04">
    <waypoint x="1315.247" y="986.377" z="0.000" pitch="0.0" roll="0.0" yaw="155.004"/>
    <waypoint x="199.846" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="8" town="town04">
    <waypoint x="-1.750" y="803.710" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="935.700" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="841.000" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="9" town="town04">
    <waypoint x="1055.829" y="988.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1388.250" y="585.191" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1196.156" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="10" town="town04">
    <waypoint x="11.750" y="265.586" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1214.647" y="991.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="11" town="town04">
    <waypoint x="401.600" y="672.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="637.852" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="12" town="town04">
    <waypoint x="166.500" y="501.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1000.951" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="13" town="town04">
    <waypoint x="1086.530" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="358.800" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="159.670" y="498.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="14" town="town04">
    <waypoint x="488.300" y="495.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="567.900" y="701.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="8.649" y="311.389" z="0.000" pitch="0.0" roll="0.0" yaw="-103.733"/>
    <waypoint x="302.950" y="1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="15" town="town04">
    <waypoint x="1001.600" y="537.100" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="398.400" y="334.800" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="16" town="town04">
    <waypoint x="1344.443" y="955.277" z="0.000" pitch="0.0" roll="0.0" yaw="-45.000"/>
    <waypoint x="417.700" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="503.700" y="498.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="17" town="town04">
    <waypoint x="865.840" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="489.400" y="698.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="18" town="town04">
    <waypoint x="1064.290" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="254.170" y="494.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="445.500" y="498.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="19" town="town04">
    <waypoint x="798.400" y="576.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="419.342" y="991.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="20" town="town04">
    <waypoint x="434.200" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="11.750" y="815.827" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="21" town="town04">
    <waypoint x="1001.600" y="593.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="401.600" y="678.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="624.900" y="698.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="972.700" y="495.200" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="22" town="town04">
    <waypoint x="1128.408" y="991.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="879.912" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="23" town="town04">
    <waypoint x="859.237" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="234.277" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="8.250" y="216.960" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="334.170" y="498.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="337.970" y="498.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="401.600" y="611.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="494.800" y="698.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="24" town="town04">
    <waypoint x="1373.309" y="426.354" z="0.000" pitch="0.0" roll="0.0" yaw="-59.408"/>
    <waypoint x="686.844" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="25" town="town04">
    <waypoint x="1355.818" y="451.485" z="0.000" pitch="0.0" roll="0.0" yaw="-51.125"/>
    <waypoint x="405.201" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="56.479" y="43.801" z="0.000" pitch="0.0" roll="0.0" yaw="135.000"/>
    <waypoint x="11.750" y="248.135" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="26" town="town04">
    <waypoint x="1291.915" y="463.338" z="0.000" pitch="0.0" roll="0.0" yaw="137.259"/>
    <waypoint x="11.750" y="761.977" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="27" town="town04">
    <waypoint x="334.434" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1326.991" y="426.224" z="0.000" pitch="0.0" roll="0.0" yaw="130.838"/>
  </route>
  <route id="28" town="town04">
    <waypoint x="995.936" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="905.400" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="801.600" y="554.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="29" town="town04">
    <waypoint x="11.750" y="172.246" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="582.348" y="988.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="30" town="town04">
    <waypoint x="1283.777" y="6.164" z="0.000" pitch="0.0" roll="0.0" yaw="15.004"/>
    <waypoint x="622.700" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="879.300" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="31" town="town04">
    <waypoint x="750.800" y="504.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="801.600" y="464.000" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1395.669" y="890.456" z="0.000" pitch="0.0" roll="0.0" yaw="105.014"/>
    <waypoint x="1256.340" y="997.688" z="0.000" pitch="0.0" roll="0.0" yaw="174.998"/>
  </route>
  <route id="32" town="town04">
    <waypoint x="442.338" y="988.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="1391.750" y="201.778" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1240.980" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="33" town="town04">
    <waypoint x="904.849" y="988.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="760.500" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="601.600" y="658.500" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="34" town="town04">
    <waypoint x="787.926" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="210.851" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="237.440" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="35" town="town04">
    <waypoint x="1001.600" y="404.900" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="773.700" y="504.800" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="398.400" y="607.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="571.300" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="833.400" y="298.400" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="36" town="town04">
    <waypoint x="946.400" y="501.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1385.309" y="670.188" z="0.000" pitch="0.0" roll="0.0" yaw="71.007"/>
  </route>
  <route id="37" town="town04">
    <waypoint x="8.250" y="728.428" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1391.750" y="683.163" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="38" town="town04">
    <waypoint x="1398.250" y="561.490" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1051.389" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="25.194" y="929.225" z="0.000" pitch="0.0" roll="0.0" yaw="-124.994"/>
  </route>
  <route id="39" town="town04">
    <waypoint x="1354.649" y="59.889" z="0.000" pitch="0.0" roll="0.0" yaw="-135.000"/>
    <waypoint x="976.111" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="700.682" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="96.471" y="513.887" z="0.000" pitch="0.0" roll="0.0" yaw="158.811"/>
  </route>
  <route id="40" town="town04">
    <waypoint x="1391.750" y="251.315" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1176.652" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="527.859" y="11.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="116.372" y="12.814" z="0.000" pitch="0.0" roll="0.0" yaw="165.013"/>
  </route>
  <route id="41" town="town04">
    <waypoint x="1247.398" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="8.250" y="434.908" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="42" town="town04">
    <waypoint x="581.251" y="8.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="29.900" y="81.695" z="0.000" pitch="0.0" roll="0.0" yaw="115.013"/>
    <waypoint x="300.370" y="494.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="43" town="town04">
    <waypoint x="601.600" y="520.300" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="1127.855" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1016.719" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="44" town="town04">
    <waypoint x="709.100" y="701.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="172.888" y="988.250" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="45" town="town04">
    <waypoint x="998.400" y="456.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="1001.600" y="564.600" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
    <waypoint x="784.700" y="301.600" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="46" town="town04">
    <waypoint x="1126.759" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="375.050" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="1.750" y="240.736" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="47" town="town04">
    <waypoint x="978.683" y="-1.750" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="998.400" y="533.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="48" town="town04">
    <waypoint x="958.542" y="1001.750" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="11.750" y="724.581" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="49" town="town04">
    <waypoint x="1153.279" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="951.793" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="189.217" y="998.250" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="95.336" y="549.360" z="0.000" pitch="0.0" roll="0.0" yaw="-45.785"/>
    <waypoint x="63.904" y="531.377" z="0.000" pitch="0.0" roll="0.0" yaw="145.024"/>
  </route>
</routes>
