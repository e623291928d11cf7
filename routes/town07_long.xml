<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town07">
    <waypoint x="519.536" y="697.031" z="0.000" pitch="0.0" roll="0.0" yaw="-99.702"/>
    <waypoint x="479.200" y="501.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="99.675" y="527.380" z="0.000" pitch="0.0" roll="0.0" yaw="81.370"/>
    <waypoint x="536.566" y="866.848" z="0.000" pitch="0.0" roll="0.0" yaw="26.097"/>
  </route>
  <route id="1" town="town07">
    <waypoint x="476.553" y="125.648" z="0.000" pitch="0.0" roll="0.0" yaw="-89.667"/>
    <waypoint x="90.640" y="433.247" z="0.000" pitch="0.0" roll="0.0" yaw="87.149"/>
    <waypoint x="443.523" y="825.117" z="0.000" pitch="0.0" roll="0.0" yaw="22.652"/>
    <waypoint x="535.444" y="780.924" z="0.000" pitch="0.0" roll="0.0" yaw="-102.260"/>
  </route>
  <route id="2" town="town07">
    <waypoint x="172.825" y="762.009" z="0.000" pitch="0.0" roll="0.0" yaw="138.804"/>
    <waypoint x="907.793" y="463.809" z="0.000" pitch="0.0" roll="0.0" yaw="-93.355"/>
    <waypoint x="780.862" y="77.124" z="0.000" pitch="0.0" roll="0.0" yaw="-163.026"/>
  </route>
  <route id="3" town="town07">
    <waypoint x="104.897" y="561.786" z="0.000" pitch="0.0" roll="0.0" yaw="81.370"/>
    <waypoint x="859.700" y="851.619" z="0.000" pitch="0.0" roll="0.0" yaw="-14.085"/>
    <waypoint x="325.451" y="605.303" z="0.000" pitch="0.0" roll="0.0" yaw="128.508"/>
  </route>
  <route id="4" town="town07">
    <waypoint x="129.528" y="700.842" z="0.000" pitch="0.0" roll="0.0" yaw="-102.720"/>
    <waypoint x="790.522" y="80.073" z="0.000" pitch="0.0" roll="0.0" yaw="-163.026"/>
  </route>
  <route id="5" town="town07">
    <waypoint x="714.512" y="276.551" z="0.000" pitch="0.0" roll="0.0" yaw="-44.045"/>
    <waypoint x="560.100" y="501.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="172.900" y="761.943" z="0.000" pitch="0.0" roll="0.0" yaw="138.804"/>
  </route>
  <route id="6" town="town07">
    <waypoint x="132.155" y="143.884" z="0.000" pitch="0.0" roll="0.0" yaw="-145.549"/>
    <waypoint x="876.493" y="753.381" z="0.000" pitch="0.0" roll="0.0" yaw="33.747"/>
    <waypoint x="726.757" y="876.628" z="0.000" pitch="0.0" roll="0.0" yaw="175.691"/>
  </route>
  <route id="7" town="town07">
    <waypoint x="945.078" y="679.269" z="0.000" pitch="0.0" roll="0.0" yaw="77.746"/>
    <waypoint x="672.051" y="578.871" z="0.000" pitch="0.0" roll="0.0" yaw="46.452"/>
    <waypoint x="708.976" y="617.163" z="0.000" pitch="0.0" roll="0.0" yaw="44.194"/>
    <waypoint x="905.376" y="422.580" z="0.000" pitch="0.0" roll="0.0" yaw="-93.355"/>
  </route>
  <route id="8" town="town07">
    <waypoint x="462.106" y="49.278" z="0.000" pitch="0.0" roll="0.0" yaw="156.870"/>
    <waypoint x="151.921" y="157.847" z="0.000" pitch="0.0" roll="0.0" yaw="-144.709"/>
  </route>
  <route id="9" town="town07">
    <waypoint x="197.228" y="779.664" z="0.000" pitch="0.0" roll="0.0" yaw="2.502"/>
    <waypoint x="677.724" y="589.192" z="0.000" pitch="0.0" roll="0.0" yaw="-133.550"/>
    <waypoint x="612.222" y="516.313" z="0.000" pitch="0.0" roll="0.0" yaw="-131.062"/>
    <waypoint x="370.856" y="544.373" z="0.000" pitch="0.0" roll="0.0" yaw="125.414"/>
    <waypoint x="287.587" y="650.667" z="0.000" pitch="0.0" roll="0.0" yaw="130.643"/>
  </route>
  <route id="10" town="town07">
    <waypoint x="904.572" y="403.703" z="0.000" pitch="0.0" roll="0.0" yaw="-90.280"/>
    <waypoint x="812.388" y="201.358" z="0.000" pitch="0.0" roll="0.0" yaw="143.734"/>
    <waypoint x="250.520" y="785.573" z="0.000" pitch="0.0" roll="0.0" yaw="-175.239"/>
    <waypoint x="176.116" y="782.100" z="0.000" pitch="0.0" roll="0.0" yaw="-178.689"/>
    <waypoint x="164.376" y="765.430" z="0.000" pitch="0.0" roll="0.0" yaw="-41.194"/>
  </route>
  <route id="11" town="town07">
    <waypoint x="748.440" y="654.591" z="0.000" pitch="0.0" roll="0.0" yaw="41.495"/>
    <waypoint x="376.340" y="531.483" z="0.000" pitch="0.0" roll="0.0" yaw="-54.600"/>
    <waypoint x="567.900" y="498.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="501.500" y="423.800" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="12" town="town07">
    <waypoint x="803.920" y="866.142" z="0.000" pitch="0.0" roll="0.0" yaw="170.535"/>
    <waypoint x="314.867" y="618.605" z="0.000" pitch="0.0" roll="0.0" yaw="128.508"/>
    <waypoint x="89.502" y="232.131" z="0.000" pitch="0.0" roll="0.0" yaw="-85.948"/>
    <waypoint x="124.668" y="135.104" z="0.000" pitch="0.0" roll="0.0" yaw="34.461"/>
  </route>
  <route id="13" town="town07">
    <waypoint x="330.583" y="594.021" z="0.000" pitch="0.0" roll="0.0" yaw="-51.488"/>
    <waypoint x="196.687" y="187.036" z="0.000" pitch="0.0" roll="0.0" yaw="36.864"/>
    <waypoint x="527.391" y="725.127" z="0.000" pitch="0.0" roll="0.0" yaw="80.278"/>
  </route>
  <route id="14" town="town07">
    <waypoint x="744.470" y="651.079" z="0.000" pitch="0.0" roll="0.0" yaw="41.495"/>
    <waypoint x="432.300" y="401.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
  </route>
  <route id="15" town="town07">
    <waypoint x="659.085" y="46.254" z="0.000" pitch="0.0" roll="0.0" yaw="6.146"/>
    <waypoint x="479.027" y="227.992" z="0.000" pitch="0.0" roll="0.0" yaw="-93.939"/>
    <waypoint x="476.714" y="166.745" z="0.000" pitch="0.0" roll="0.0" yaw="-90.920"/>
    <waypoint x="236.115" y="115.202" z="0.000" pitch="0.0" roll="0.0" yaw="173.342"/>
  </route>
  <route id="16" town="town07">
    <waypoint x="503.673" y="528.248" z="0.000" pitch="0.0" roll="0.0" yaw="85.608"/>
    <waypoint x="887.733" y="117.787" z="0.000" pitch="0.0" roll="0.0" yaw="-156.768"/>
  </route>
  <route id="17" town="town07">
    <waypoint x="835.155" y="92.988" z="0.000" pitch="0.0" roll="0.0" yaw="19.962"/>
    <waypoint x="118.276" y="650.996" z="0.000" pitch="0.0" roll="0.0" yaw="-102.720"/>
  </route>
  <route id="18" town="town07">
    <waypoint x="198.506" y="782.725" z="0.000" pitch="0.0" roll="0.0" yaw="-177.492"/>
    <waypoint x="895.830" y="769.831" z="0.000" pitch="0.0" roll="0.0" yaw="-147.883"/>
  </route>
  <route id="19" town="town07">
    <waypoint x="849.620" y="98.827" z="0.000" pitch="0.0" roll="0.0" yaw="22.118"/>
    <waypoint x="334.129" y="321.620" z="0.000" pitch="0.0" roll="0.0" yaw="-130.820"/>
    <waypoint x="251.829" y="684.188" z="0.000" pitch="0.0" roll="0.0" yaw="-44.989"/>
  </route>
  <route id="20" town="town07">
    <waypoint x="356.873" y="89.456" z="0.000" pitch="0.0" roll="0.0" yaw="162.872"/>
    <waypoint x="475.100" y="501.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="86.371" y="293.145" z="0.000" pitch="0.0" roll="0.0" yaw="-87.663"/>
  </route>
  <route id="21" town="town07">
    <waypoint x="224.139" y="212.842" z="0.000" pitch="0.0" roll="0.0" yaw="-140.939"/>
    <waypoint x="128.769" y="118.180" z="0.000" pitch="0.0" roll="0.0" yaw="-0.637"/>
    <waypoint x="808.518" y="204.198" z="0.000" pitch="0.0" roll="0.0" yaw="143.734"/>
    <waypoint x="520.200" y="498.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="580.700" y="498.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="22" town="town07">
    <waypoint x="908.805" y="246.323" z="0.000" pitch="0.0" roll="0.0" yaw="-85.825"/>
    <waypoint x="777.445" y="867.508" z="0.000" pitch="0.0" roll="0.0" yaw="-9.442"/>
  </route>
  <route id="23" town="town07">
    <waypoint x="568.895" y="39.173" z="0.000" pitch="0.0" roll="0.0" yaw="1.003"/>
    <waypoint x="560.300" y="501.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="252.824" y="237.753" z="0.000" pitch="0.0" roll="0.0" yaw="-138.333"/>
  </route>
  <route id="24" town="town07">
    <waypoint x="189.486" y="181.636" z="0.000" pitch="0.0" roll="0.0" yaw="36.864"/>
    <waypoint x="770.660" y="70.875" z="0.000" pitch="0.0" roll="0.0" yaw="16.980"/>
    <waypoint x="715.236" y="280.024" z="0.000" pitch="0.0" roll="0.0" yaw="135.957"/>
  </route>
  <route id="25" town="town07">
    <waypoint x="179.650" y="116.834" z="0.000" pitch="0.0" roll="0.0" yaw="-3.778"/>
    <waypoint x="92.705" y="493.034" z="0.000" pitch="0.0" roll="0.0" yaw="-95.818"/>
  </route>
  <route id="26" town="town07">
    <waypoint x="108.585" y="585.601" z="0.000" pitch="0.0" roll="0.0" yaw="78.996"/>
    <waypoint x="450.999" y="828.237" z="0.000" pitch="0.0" roll="0.0" yaw="22.652"/>
    <waypoint x="659.986" y="880.598" z="0.000" pitch="0.0" roll="0.0" yaw="177.826"/>
  </route>
  <route id="27" town="town07">
    <waypoint x="912.990" y="516.135" z="0.000" pitch="0.0" roll="0.0" yaw="-96.581"/>
    <waypoint x="403.793" y="69.961" z="0.000" pitch="0.0" roll="0.0" yaw="-19.994"/>
  </route>
  <route id="28" town="town07">
    <waypoint x="664.048" y="326.902" z="0.000" pitch="0.0" roll="0.0" yaw="-46.191"/>
    <waypoint x="662.944" y="49.785" z="0.000" pitch="0.0" roll="0.0" yaw="-170.319"/>
    <waypoint x="343.557" y="795.470" z="0.000" pitch="0.0" roll="0.0" yaw="11.708"/>
  </route>
  <route id="29" town="town07">
    <waypoint x="640.989" y="44.305" z="0.000" pitch="0.0" roll="0.0" yaw="6.146"/>
    <waypoint x="777.200" y="223.573" z="0.000" pitch="0.0" roll="0.0" yaw="-38.807"/>
  </route>
  <route id="30" town="town07">
    <waypoint x="901.908" y="142.963" z="0.000" pitch="0.0" roll="0.0" yaw="148.233"/>
    <waypoint x="718.848" y="272.699" z="0.000" pitch="0.0" roll="0.0" yaw="-41.502"/>
    <waypoint x="913.553" y="494.886" z="0.000" pitch="0.0" roll="0.0" yaw="83.404"/>
    <waypoint x="917.682" y="783.547" z="0.000" pitch="0.0" roll="0.0" yaw="-147.883"/>
  </route>
  <route id="31" town="town07">
    <waypoint x="361.490" y="354.268" z="0.000" pitch="0.0" roll="0.0" yaw="-129.244"/>
    <waypoint x="517.666" y="857.697" z="0.000" pitch="0.0" roll="0.0" yaw="24.905"/>
  </route>
  <route id="32" town="town07">
    <waypoint x="942.837" y="683.078" z="0.000" pitch="0.0" roll="0.0" yaw="-102.252"/>
    <waypoint x="598.500" y="428.200" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="823.792" y="189.895" z="0.000" pitch="0.0" roll="0.0" yaw="-34.109"/>
    <waypoint x="801.645" y="84.006" z="0.000" pitch="0.0" roll="0.0" yaw="-160.034"/>
  </route>
  <route id="33" town="town07">
    <waypoint x="95.307" y="488.935" z="0.000" pitch="0.0" roll="0.0" yaw="84.185"/>
    <waypoint x="398.073" y="809.405" z="0.000" pitch="0.0" roll="0.0" yaw="15.711"/>
    <waypoint x="958.026" y="824.912" z="0.000" pitch="0.0" roll="0.0" yaw="-16.424"/>
    <waypoint x="570.900" y="398.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="34" town="town07">
    <waypoint x="570.995" y="39.210" z="0.000" pitch="0.0" roll="0.0" yaw="1.003"/>
    <waypoint x="899.811" y="772.329" z="0.000" pitch="0.0" roll="0.0" yaw="-147.883"/>
  </route>
  <route id="35" town="town07">
    <waypoint x="91.487" y="204.101" z="0.000" pitch="0.0" roll="0.0" yaw="-85.948"/>
    <waypoint x="528.389" y="730.739" z="0.000" pitch="0.0" roll="0.0" yaw="78.924"/>
    <waypoint x="772.683" y="680.051" z="0.000" pitch="0.0" roll="0.0" yaw="-138.495"/>
    <waypoint x="620.959" y="526.341" z="0.000" pitch="0.0" roll="0.0" yaw="-131.062"/>
  </route>
  <route id="36" town="town07">
    <waypoint x="428.000" y="401.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="644.867" y="44.723" z="0.000" pitch="0.0" roll="0.0" yaw="6.146"/>
    <waypoint x="721.165" y="274.656" z="0.000" pitch="0.0" roll="0.0" yaw="138.510"/>
    <waypoint x="386.672" y="521.877" z="0.000" pitch="0.0" roll="0.0" yaw="124.726"/>
  </route>
  <route id="37" town="town07">
    <waypoint x="532.000" y="398.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="134.727" y="142.008" z="0.000" pitch="0.0" roll="0.0" yaw="34.461"/>
    <waypoint x="383.368" y="526.644" z="0.000" pitch="0.0" roll="0.0" yaw="124.726"/>
  </route>
  <route id="38" town="town07">
    <waypoint x="876.559" y="158.820" z="0.000" pitch="0.0" roll="0.0" yaw="147.432"/>
    <waypoint x="836.547" y="856.670" z="0.000" pitch="0.0" roll="0.0" yaw="-11.961"/>
  </route>
  <route id="39" town="town07">
    <waypoint x="227.005" y="113.253" z="0.000" pitch="0.0" roll="0.0" yaw="-6.656"/>
    <waypoint x="792.029" y="695.568" z="0.000" pitch="0.0" roll="0.0" yaw="-141.306"/>
  </route>
  <route id="40" town="town07">
    <waypoint x="927.296" y="592.387" z="0.000" pitch="0.0" roll="0.0" yaw="80.345"/>
    <waypoint x="291.698" y="641.265" z="0.000" pitch="0.0" roll="0.0" yaw="-49.371"/>
    <waypoint x="509.049" y="590.514" z="0.000" pitch="0.0" roll="0.0" yaw="84.307"/>
  </route>
  <route id="41" town="town07">
    <waypoint x="94.321" y="168.213" z="0.000" pitch="0.0" roll="0.0" yaw="-85.049"/>
    <waypoint x="305.881" y="100.302" z="0.000" pitch="0.0" roll="0.0" yaw="-13.685"/>
    <waypoint x="185.850" y="750.472" z="0.000" pitch="0.0" roll="0.0" yaw="138.121"/>
    <waypoint x="278.145" y="784.865" z="0.000" pitch="0.0" roll="0.0" yaw="4.773"/>
  </route>
  <route id="42" town="town07">
    <waypoint x="673.077" y="880.101" z="0.000" pitch="0.0" roll="0.0" yaw="177.826"/>
    <waypoint x="598.500" y="448.100" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="733.527" y="259.711" z="0.000" pitch="0.0" roll="0.0" yaw="-41.502"/>
    <waypoint x="744.825" y="66.424" z="0.000" pitch="0.0" roll="0.0" yaw="-166.565"/>
    <waypoint x="189.499" y="119.190" z="0.000" pitch="0.0" roll="0.0" yaw="176.206"/>
  </route>
  <route id="43" town="town07">
    <waypoint x="276.958" y="657.725" z="0.000" pitch="0.0" roll="0.0" yaw="-47.119"/>
    <waypoint x="475.800" y="501.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="517.467" y="683.691" z="0.000" pitch="0.0" roll="0.0" yaw="-98.242"/>
  </route>
  <route id="44" town="town07">
    <waypoint x="446.900" y="498.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
    <waypoint x="520.935" y="705.212" z="0.000" pitch="0.0" roll="0.0" yaw="-99.702"/>
    <waypoint x="445.100" y="398.500" z="0.000" pitch="0.0" roll="0.0" yaw="0.000"/>
  </route>
  <route id="45" town="town07">
    <waypoint x="231.695" y="781.170" z="0.000" pitch="0.0" roll="0.0" yaw="2.502"/>
    <waypoint x="685.727" y="308.632" z="0.000" pitch="0.0" roll="0.0" yaw="133.805"/>
    <waypoint x="501.500" y="431.400" z="0.000" pitch="0.0" roll="0.0" yaw="90.000"/>
  </route>
  <route id="46" town="town07">
    <waypoint x="678.654" y="311.675" z="0.000" pitch="0.0" roll="0.0" yaw="-46.191"/>
    <waypoint x="709.876" y="622.219" z="0.000" pitch="0.0" roll="0.0" yaw="-135.804"/>
    <waypoint x="498.500" y="475.400" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="422.400" y="401.500" z="0.000" pitch="0.0" roll="0.0" yaw="180.000"/>
    <waypoint x="356.682" y="348.382" z="0.000" pitch="0.0" roll="0.0" yaw="-129.244"/>
  </route>
  <route id="47" town="town07">
    <waypoint x="881.657" y="760.445" z="0.000" pitch="0.0" roll="0.0" yaw="-146.246"/>
    <waypoint x="902.778" y="843.765" z="0.000" pitch="0.0" roll="0.0" yaw="164.380"/>
  </route>
  <route id="48" town="town07">
    <waypoint x="766.791" y="872.035" z="0.000" pitch="0.0" roll="0.0" yaw="173.203"/>
    <waypoint x="924.655" y="594.747" z="0.000" pitch="0.0" roll="0.0" yaw="-99.665"/>
    <waypoint x="894.900" y="120.864" z="0.000" pitch="0.0" roll="0.0" yaw="-156.768"/>
  </route>
  <route id="49" town="town07">
    <waypoint x="87.721" y="260.072" z="0.000" pitch="0.0" roll="0.0" yaw="-87.663"/>
    <waypoint x="241.645" y="694.369" z="0.000" pitch="0.0" roll="0.0" yaw="-44.989"/>
  </route>
</routes>
