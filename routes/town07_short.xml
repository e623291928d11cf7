<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town07">
    <waypoint x="101.596" y="540.035" z="0.000" pitch="0.0" roll="0.0" yaw="81.370"/>
    <waypoint x="199.501" y="734.204" z="0.000" pitch="0.0" roll="0.0" yaw="-41.897"/>
    <waypoint x="289.224" y="644.149" z="0.000" pitch="0.0" roll="0.0" yaw="-49.371"/>
  </route>
  <route id="1" town="town07">
    <waypoint x="547.300" y="401.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="598.500" y="443.700" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="2" town="town07">
    <waypoint x="351.808" y="91.016" z="0.000" pitch="0.0" roll="0.0" yaw="162.872"/>
    <waypoint x="240.757" y="223.006" z="0.000" pitch="0.0" roll="0.0" yaw="41.658"/>
  </route>
  <route id="3" town="town07">
    <waypoint x="297.857" y="277.121" z="0.000" pitch="0.0" roll="0.0" yaw="46.986"/>
    <waypoint x="342.280" y="583.557" z="0.000" pitch="0.0" roll="0.0" yaw="126.703"/>
  </route>
  <route id="4" town="town07">
    <waypoint x="541.822" y="796.171" z="0.000" pitch="0.0" roll="0.0" yaw="77.750"/>
    <waypoint x="275.334" y="787.640" z="0.000" pitch="0.0" roll="0.0" yaw="-175.239"/>
  </route>
  <route id="5" town="town07">
    <waypoint x="584.500" y="401.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="321.031" y="610.858" z="0.000" pitch="0.0" roll="0.0" yaw="128.508"/>
  </route>
  <route id="6" town="town07">
    <waypoint x="971.224" y="781.678" z="0.000" pitch="0.0" roll="0.0" yaw="74.913"/>
    <waypoint x="640.297" y="881.201" z="0.000" pitch="0.0" roll="0.0" yaw="179.358"/>
  </route>
  <route id="7" town="town07">
    <waypoint x="87.704" y="260.472" z="0.000" pitch="0.0" roll="0.0" yaw="-87.663"/>
    <waypoint x="192.721" y="115.971" z="0.000" pitch="0.0" roll="0.0" yaw="-3.778"/>
  </route>
  <route id="8" town="town07">
    <waypoint x="232.973" y="784.234" z="0.000" pitch="0.0" roll="0.0" yaw="-177.492"/>
    <waypoint x="292.024" y="640.885" z="0.000" pitch="0.0" roll="0.0" yaw="-49.371"/>
  </route>
  <route id="9" town="town07">
    <waypoint x="531.054" y="759.980" z="0.000" pitch="0.0" roll="0.0" yaw="-101.088"/>
    <waypoint x="475.500" y="501.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="10" town="town07">
    <waypoint x="843.506" y="96.342" z="0.000" pitch="0.0" roll="0.0" yaw="22.118"/>
    <waypoint x="693.096" y="301.436" z="0.000" pitch="0.0" roll="0.0" yaw="135.957"/>
  </route>
  <route id="11" town="town07">
    <waypoint x="211.327" y="202.445" z="0.000" pitch="0.0" roll="0.0" yaw="-140.939"/>
    <waypoint x="289.291" y="103.979" z="0.000" pitch="0.0" roll="0.0" yaw="-10.104"/>
  </route>
  <route id="12" town="town07">
    <waypoint x="158.695" y="162.643" z="0.000" pitch="0.0" roll="0.0" yaw="-144.709"/>
    <waypoint x="259.953" y="109.207" z="0.000" pitch="0.0" roll="0.0" yaw="-10.104"/>
  </route>
  <route id="13" town="town07">
    <waypoint x="632.396" y="534.918" z="0.000" pitch="0.0" roll="0.0" yaw="48.949"/>
    <waypoint x="753.533" y="659.096" z="0.000" pitch="0.0" roll="0.0" yaw="41.495"/>
  </route>
  <route id="14" town="town07">
    <waypoint x="94.837" y="199.394" z="0.000" pitch="0.0" roll="0.0" yaw="94.057"/>
    <waypoint x="125.025" y="667.257" z="0.000" pitch="0.0" roll="0.0" yaw="77.285"/>
  </route>
  <route id="15" town="town07">
    <waypoint x="398.500" y="447.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="598.500" y="428.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="16" town="town07">
    <waypoint x="650.698" y="559.845" z="0.000" pitch="0.0" roll="0.0" yaw="-131.907"/>
    <waypoint x="574.600" y="501.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="17" town="town07">
    <waypoint x="889.284" y="844.196" z="0.000" pitch="0.0" roll="0.0" yaw="-14.085"/>
    <waypoint x="966.999" y="777.533" z="0.000" pitch="0.0" roll="0.0" yaw="-105.082"/>
    <waypoint x="946.015" y="695.889" z="0.000" pitch="0.0" roll="0.0" yaw="-104.117"/>
  </route>
  <route id="18" town="town07">
    <waypoint x="775.408" y="225.014" z="0.000" pitch="0.0" roll="0.0" yaw="-38.807"/>
    <waypoint x="859.350" y="166.260" z="0.000" pitch="0.0" roll="0.0" yaw="-32.585"/>
    <waypoint x="914.376" y="211.328" z="0.000" pitch="0.0" roll="0.0" yaw="94.179"/>
  </route>
  <route id="19" town="town07">
    <waypoint x="123.847" y="675.675" z="0.000" pitch="0.0" roll="0.0" yaw="-102.720"/>
    <waypoint x="85.294" y="359.423" z="0.000" pitch="0.0" roll="0.0" yaw="-90.034"/>
  </route>
  <route id="20" town="town07">
    <waypoint x="510.500" y="38.448" z="0.000" pitch="0.0" roll="0.0" yaw="-0.103"/>
    <waypoint x="893.491" y="148.175" z="0.000" pitch="0.0" roll="0.0" yaw="148.233"/>
  </route>
  <route id="21" town="town07">
    <waypoint x="398.500" y="428.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="517.707" y="664.400" z="0.000" pitch="0.0" roll="0.0" yaw="81.775"/>
  </route>
  <route id="22" town="town07">
    <waypoint x="912.899" y="489.223" z="0.000" pitch="0.0" roll="0.0" yaw="83.404"/>
    <waypoint x="946.544" y="685.703" z="0.000" pitch="0.0" roll="0.0" yaw="75.882"/>
  </route>
  <route id="23" town="town07">
    <waypoint x="535.421" y="766.657" z="0.000" pitch="0.0" roll="0.0" yaw="78.924"/>
    <waypoint x="664.345" y="877.428" z="0.000" pitch="0.0" roll="0.0" yaw="-2.178"/>
  </route>
  <route id="24" town="town07">
    <waypoint x="479.477" y="138.717" z="0.000" pitch="0.0" roll="0.0" yaw="90.333"/>
    <waypoint x="486.487" y="282.574" z="0.000" pitch="0.0" roll="0.0" yaw="84.571"/>
    <waypoint x="576.800" y="501.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="25" town="town07">
    <waypoint x="510.557" y="605.639" z="0.000" pitch="0.0" roll="0.0" yaw="84.307"/>
    <waypoint x="532.328" y="750.857" z="0.000" pitch="0.0" roll="0.0" yaw="78.924"/>
  </route>
  <route id="26" town="town07">
    <waypoint x="398.500" y="452.300" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="491.560" y="350.420" z="0.000" pitch="0.0" roll="0.0" yaw="-97.595"/>
    <waypoint x="476.580" y="120.848" z="0.000" pitch="0.0" roll="0.0" yaw="-89.667"/>
  </route>
  <route id="27" town="town07">
    <waypoint x="479.295" y="231.883" z="0.000" pitch="0.0" roll="0.0" yaw="-93.939"/>
    <waypoint x="641.983" y="44.412" z="0.000" pitch="0.0" roll="0.0" yaw="6.146"/>
  </route>
  <route id="28" town="town07">
    <waypoint x="119.790" y="643.222" z="0.000" pitch="0.0" roll="0.0" yaw="78.996"/>
    <waypoint x="323.875" y="791.392" z="0.000" pitch="0.0" roll="0.0" yaw="11.708"/>
  </route>
  <route id="29" town="town07">
    <waypoint x="452.100" y="401.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="598.500" y="468.900" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="30" town="town07">
    <waypoint x="878.308" y="154.143" z="0.000" pitch="0.0" roll="0.0" yaw="-32.585"/>
    <waypoint x="911.042" y="468.113" z="0.000" pitch="0.0" roll="0.0" yaw="86.653"/>
  </route>
  <route id="31" town="town07">
    <waypoint x="152.440" y="154.543" z="0.000" pitch="0.0" roll="0.0" yaw="35.305"/>
    <waypoint x="350.782" y="336.423" z="0.000" pitch="0.0" roll="0.0" yaw="50.749"/>
  </route>
  <route id="32" town="town07">
    <waypoint x="394.020" y="73.517" z="0.000" pitch="0.0" roll="0.0" yaw="-19.994"/>
    <waypoint x="480.229" y="189.906" z="0.000" pitch="0.0" roll="0.0" yaw="87.581"/>
  </route>
  <route id="33" town="town07">
    <waypoint x="337.945" y="797.376" z="0.000" pitch="0.0" roll="0.0" yaw="-168.290"/>
    <waypoint x="278.047" y="656.553" z="0.000" pitch="0.0" roll="0.0" yaw="-47.119"/>
  </route>
  <route id="34" town="town07">
    <waypoint x="272.875" y="662.121" z="0.000" pitch="0.0" roll="0.0" yaw="-47.119"/>
    <waypoint x="505.577" y="551.770" z="0.000" pitch="0.0" roll="0.0" yaw="85.194"/>
  </route>
  <route id="35" town="town07">
    <waypoint x="870.661" y="848.869" z="0.000" pitch="0.0" roll="0.0" yaw="-14.085"/>
    <waypoint x="917.603" y="553.343" z="0.000" pitch="0.0" roll="0.0" yaw="-99.665"/>
  </route>
  <route id="36" town="town07">
    <waypoint x="892.299" y="767.557" z="0.000" pitch="0.0" roll="0.0" yaw="-146.246"/>
    <waypoint x="675.312" y="586.656" z="0.000" pitch="0.0" roll="0.0" yaw="-133.550"/>
  </route>
  <route id="37" town="town07">
    <waypoint x="621.956" y="377.404" z="0.000" pitch="0.0" roll="0.0" yaw="131.448"/>
    <waypoint x="478.500" y="401.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="38" town="town07">
    <waypoint x="744.825" y="66.424" z="0.000" pitch="0.0" roll="0.0" yaw="-166.565"/>
    <waypoint x="558.794" y="41.998" z="0.000" pitch="0.0" roll="0.0" yaw="-178.996"/>
    <waypoint x="390.182" y="78.105" z="0.000" pitch="0.0" roll="0.0" yaw="160.011"/>
  </route>
  <route id="39" town="town07">
    <waypoint x="293.524" y="103.225" z="0.000" pitch="0.0" roll="0.0" yaw="-10.104"/>
    <waypoint x="480.727" y="65.732" z="0.000" pitch="0.0" roll="0.0" yaw="91.731"/>
  </route>
  <route id="40" town="town07">
    <waypoint x="684.039" y="53.383" z="0.000" pitch="0.0" roll="0.0" yaw="-170.319"/>
    <waypoint x="386.987" y="79.267" z="0.000" pitch="0.0" roll="0.0" yaw="160.011"/>
  </route>
  <route id="41" town="town07">
    <waypoint x="349.689" y="568.604" z="0.000" pitch="0.0" roll="0.0" yaw="-53.273"/>
    <waypoint x="598.500" y="433.500" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="42" town="town07">
    <waypoint x="523.219" y="700.782" z="0.000" pitch="0.0" roll="0.0" yaw="80.278"/>
    <waypoint x="333.343" y="796.422" z="0.000" pitch="0.0" roll="0.0" yaw="-168.290"/>
  </route>
  <route id="43" town="town07">
    <waypoint x="959.032" y="735.357" z="0.000" pitch="0.0" roll="0.0" yaw="75.882"/>
    <waypoint x="807.274" y="865.583" z="0.000" pitch="0.0" roll="0.0" yaw="170.535"/>
    <waypoint x="707.511" y="878.078" z="0.000" pitch="0.0" roll="0.0" yaw="175.691"/>
  </route>
  <route id="44" town="town07">
    <waypoint x="311.100" y="623.275" z="0.000" pitch="0.0" roll="0.0" yaw="130.643"/>
    <waypoint x="175.534" y="759.638" z="0.000" pitch="0.0" roll="0.0" yaw="138.804"/>
  </route>
  <route id="45" town="town07">
    <waypoint x="675.358" y="582.351" z="0.000" pitch="0.0" roll="0.0" yaw="46.452"/>
    <waypoint x="933.145" y="789.702" z="0.000" pitch="0.0" roll="0.0" yaw="32.114"/>
  </route>
  <route id="46" town="town07">
    <waypoint x="88.381" y="448.348" z="0.000" pitch="0.0" roll="0.0" yaw="-92.845"/>
    <waypoint x="89.841" y="227.343" z="0.000" pitch="0.0" roll="0.0" yaw="-85.948"/>
  </route>
  <route id="47" town="town07">
    <waypoint x="185.665" y="182.511" z="0.000" pitch="0.0" roll="0.0" yaw="-143.136"/>
    <waypoint x="91.929" y="240.392" z="0.000" pitch="0.0" roll="0.0" yaw="94.057"/>
  </route>
  <route id="48" town="town07">
    <waypoint x="821.482" y="718.439" z="0.000" pitch="0.0" roll="0.0" yaw="-143.990"/>
    <waypoint x="598.500" y="445.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="49" town="town07">
    <waypoint x="932.195" y="619.952" z="0.000" pitch="0.0" roll="0.0" yaw="77.746"/>
    <waypoint x="786.721" y="691.316" z="0.000" pitch="0.0" roll="0.0" yaw="-141.306"/>
  </route>
</routes>
