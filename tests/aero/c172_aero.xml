<?xml version="1.0"?>
<!-- Cessna 172 aerodynamics from MScSim's data (shared/reference/aircraft/c172-data.md): the tail-off
     wing evaluated per half-wing and the two stabilizers, with an empty-aircraft mass at the MScSim CG.
     Test data for tests/unit/aero_components_test.cpp and the source of aircraft/c172/.
     Body reference point O: the wing aerodynamic centre line (MScSim BAS). Control deflections are
     signals in degrees; every control derivative is per radian, as in the data.
     Deviations from MScSim, on purpose: the drag increments of elevator and rudder are symmetric in the
     deflection (tables of |δ|), where MScSim's dCD/dδ·δ gives negative drag for negative δ; the downwash
     is the linear ε = 0.25·α that MScSim's table effectively is (see the data's note). -->
<aircraft name="c172 aerodynamics">
  <mass>
    <total unit="kg">754</total>
    <center_of_mass unit="m">-0.20 0 -0.06</center_of_mass>
    <inertia unit="kg*m2">
      <ixx>2028.2</ixx>
      <iyy>2270.8</iyy>
      <izz>3857.1</izz>
      <ixz>116.9</ixz>
    </inertia>
  </mass>
  <inputs>
    <signal name="controls/aileron" unit="deg" description="aileron deflection; positive rolls right (right wing down)"/>
    <signal name="controls/elevator" unit="deg" description="elevator deflection; positive trailing edge down (nose down)"/>
    <signal name="controls/elevator-trim" unit="deg" description="trim tab deflection; positive as the elevator"/>
    <signal name="controls/rudder" unit="deg" description="rudder deflection; positive trailing edge left (side force +y, nose left)"/>
    <signal name="controls/flaps" unit="deg" description="flap deflection, 0 to 30 deg"/>
  </inputs>
  <components>
  <tail_off name="wing">
    <area unit="m2">16.17</area>
    <mac unit="m">1.49</mac>
    <span unit="m">11.0</span>
    <left>
      <aero_center unit="m">0.0 -2.58 -0.73</aero_center>
      <roll><derivative of="controls/aileron" unit="1/rad">2.37</derivative></roll>
    </left>
    <right>
      <aero_center unit="m">0.0 2.58 -0.73</aero_center>
      <roll><derivative of="controls/aileron" unit="1/rad">2.37</derivative></roll>
    </right>
    <drag>
        <table>
          <breakpoints of="alpha" unit="deg">-180.0 -170.0 -160.0 -140.0 -130.0 -120.0 -110.0 -100.0 -90.0 -80.0 -70.0 -60.0 -50.0 -40.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 40.0 50.0 60.0 70.0 80.0 90.0 100.0 110.0 120.0 130.0 140.0 150.0 160.0 170.0 180.0</breakpoints>
          <values>0.0298 0.0967 0.2776 0.6842 0.8782 1.0930 1.2410 1.4079 1.4391 1.4722 1.3311 1.2737 1.0418 0.7928 0.5500 0.4280 0.3060 0.2303 0.1721 0.1383 0.0835 0.0718 0.0631 0.0520 0.0452 0.0391 0.0341 0.0299 0.0274 0.0260 0.0268 0.0267 0.0291 0.0319 0.0366 0.0417 0.0486 0.0562 0.0644 0.0740 0.0851 0.0969 0.1097 0.1235 0.1368 0.1545 0.1863 0.2641 0.3856 0.7971 1.0567 1.2355 1.5629 1.6306 1.6088 1.5656 1.4494 1.2192 1.0382 0.7815 0.5442 0.2884 0.0986 0.0299</values>
        </table>
        <table multiply="controls/flaps">
          <breakpoints of="alpha" unit="deg">-180.0 -120.0 -90.0 -60.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 60.0 90.0 120.0 150.0 180.0</breakpoints>
          <values unit="1/rad">0.0441 0.0441 -0.0979 -0.2644 -0.1690 -0.1614 -0.1180 -0.0850 -0.0502 -0.0983 -0.0236 -0.0133 -0.0028 0.0104 0.0207 0.0323 0.0411 0.0534 0.0630 0.0732 0.0809 0.0923 0.1004 0.1087 0.1161 0.1236 0.1291 0.1352 0.1410 0.1442 0.1453 0.1455 0.1413 0.1318 0.2143 0.1790 0.1853 0.2133 0.2616 0.2754 0.0194 -0.0695 -0.1833 0.0440</values>
        </table>
    </drag>
    <lift>
        <table>
          <breakpoints of="alpha" unit="deg">-180.0 -170.0 -160.0 -140.0 -130.0 -120.0 -110.0 -100.0 -90.0 -80.0 -70.0 -60.0 -50.0 -40.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 40.0 50.0 60.0 70.0 80.0 90.0 100.0 110.0 120.0 130.0 140.0 150.0 160.0 170.0 180.0</breakpoints>
          <values>-0.171 0.063 0.332 0.510 0.509 0.417 0.264 0.101 -0.087 -0.326 -0.533 -0.737 -0.816 -0.827 -0.771 -0.690 -0.633 -0.575 -0.601 -0.734 -0.639 -0.584 -0.517 -0.445 -0.364 -0.283 -0.200 -0.119 -0.036 0.050 0.137 0.224 0.313 0.401 0.485 0.576 0.654 0.735 0.820 0.898 0.968 1.032 1.096 1.150 1.166 1.196 0.982 0.960 0.813 0.838 0.837 0.741 0.621 0.416 0.085 -0.178 -0.364 -0.500 -0.632 -0.677 -0.657 -0.513 -0.469 -0.172</values>
        </table>
        <table multiply="controls/flaps">
          <breakpoints of="alpha" unit="deg">-180.0 -120.0 -90.0 -60.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 60.0 90.0 120.0 150.0 180.0</breakpoints>
          <values unit="1/rad">-0.289 -0.080 -0.025 0.245 0.469 0.516 0.501 0.510 0.421 0.867 0.971 1.026 1.044 1.080 1.100 1.103 1.107 1.120 1.115 1.119 1.110 1.106 1.098 1.081 1.070 1.059 1.030 1.002 0.978 0.931 0.887 0.846 0.760 0.630 0.131 0.017 0.177 0.298 0.403 0.133 0.021 -0.107 0.029 -0.288</values>
        </table>
    </lift>
    <pitch>
        <table>
          <breakpoints of="alpha" unit="deg">-180.0 -170.0 -160.0 -140.0 -130.0 -120.0 -110.0 -100.0 -90.0 -80.0 -70.0 -60.0 -50.0 -40.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 40.0 50.0 60.0 70.0 80.0 90.0 100.0 110.0 120.0 130.0 140.0 150.0 160.0 170.0 180.0</breakpoints>
          <values>-0.057 0.204 0.308 0.458 0.485 0.488 0.462 0.448 0.424 0.356 0.244 0.217 0.161 0.074 0.011 -0.003 -0.024 -0.056 -0.069 -0.084 -0.117 -0.109 -0.099 -0.092 -0.086 -0.079 -0.075 -0.068 -0.063 -0.060 -0.058 -0.055 -0.055 -0.055 -0.056 -0.058 -0.059 -0.062 -0.066 -0.070 -0.074 -0.076 -0.082 -0.084 -0.079 -0.085 -0.057 -0.065 -0.061 -0.130 -0.213 -0.263 -0.374 -0.410 -0.515 -0.604 -0.630 -0.632 -0.644 -0.609 -0.546 -0.451 -0.378 -0.057</values>
        </table>
        <table multiply="controls/flaps">
          <breakpoints of="alpha" unit="deg">-180.0 -120.0 -90.0 -60.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 60.0 90.0 120.0 150.0 180.0</breakpoints>
          <values unit="1/rad">0.006 -0.065 -0.123 -0.098 -0.183 -0.170 -0.162 -0.147 -0.132 -0.261 -0.190 -0.202 -0.207 -0.219 -0.227 -0.231 -0.233 -0.246 -0.251 -0.259 -0.259 -0.266 -0.269 -0.272 -0.272 -0.275 -0.271 -0.269 -0.266 -0.255 -0.245 -0.239 -0.216 -0.188 -0.168 -0.126 -0.161 -0.181 -0.207 -0.045 0.085 0.061 0.093 0.006</values>
        </table>
    </pitch>
    <ground_effect>
      <lift><table><breakpoints of="height_agl" unit="m">1.1 4.0</breakpoints><values>1.15 1.00</values></table></lift>
      <drag><table><breakpoints of="height_agl" unit="m">1.1 4.0</breakpoints><values>1.05 1.00</values></table></drag>
    </ground_effect>
    <compressibility max_mach="0.9"/>
  </tail_off>
  <stabilizer name="horizontal-tail" type="horizontal">
    <area unit="m2">2.0</area>
    <aero_center unit="m">-4.79 0.0 -0.28</aero_center>
    <incidence unit="deg">-2.5</incidence>
    <downwash_gradient>0.25</downwash_gradient>
    <drag>
        <table>
          <breakpoints of="alpha" unit="deg">-180.0 -150.0 -120.0 -90.0 -60.0 -50.0 -40.0 -30.0 -25.0 -20.0 -17.0 -16.0 -15.0 -14.0 -13.0 -12.0 -11.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 16.0 17.0 20.0 25.0 30.0 40.0 50.0 60.0 90.0 120.0 150.0 180.0</breakpoints>
          <values>0.0305 0.6429 1.5804 2.4000 1.5804 1.2300 0.9103 0.6429 0.4134 0.2534 0.1836 0.1640 0.1461 0.1298 0.1150 0.1016 0.0896 0.0788 0.0693 0.0609 0.0536 0.0473 0.0421 0.0379 0.0347 0.0323 0.0310 0.0305 0.0310 0.0323 0.0347 0.0379 0.0421 0.0473 0.0536 0.0609 0.0693 0.0788 0.0896 0.1016 0.1150 0.1298 0.1461 0.1640 0.1836 0.2534 0.4134 0.6429 0.9103 1.2300 1.5804 2.4000 1.5804 0.6429 0.0305</values>
        </table>
        <!-- 0.35 per rad of |elevator| -->
        <table>
          <breakpoints of="controls/elevator" unit="deg">-28 0 23</breakpoints>
          <values>0.1710423 0 0.1404990</values>
        </table>
    </drag>
    <lift>
        <table>
          <breakpoints of="alpha" unit="deg">-180.0 -150.0 -120.0 -90.0 -60.0 -50.0 -40.0 -30.0 -25.0 -20.0 -17.0 -16.0 -15.0 -14.0 -13.0 -12.0 -11.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 16.0 17.0 20.0 25.0 30.0 40.0 50.0 60.0 90.0 120.0 150.0 180.0</breakpoints>
          <values>0.000 1.093 1.441 0.000 -1.441 -1.524 -1.408 -1.093 -1.287 -1.208 -1.027 -0.967 -0.906 -0.846 -0.785 -0.725 -0.665 -0.604 -0.544 -0.483 -0.423 -0.363 -0.302 -0.242 -0.181 -0.121 -0.060 0.000 0.063 0.125 0.188 0.250 0.313 0.375 0.438 0.500 0.563 0.625 0.688 0.750 0.813 0.875 0.938 1.000 1.063 1.250 1.563 1.710 1.510 1.416 1.550 0.000 -1.550 -1.710 0.000</values>
        </table>
        <derivative of="controls/elevator" unit="1/rad">3.19</derivative>
        <derivative of="controls/elevator-trim" unit="1/rad">0.9</derivative>
    </lift>
    <ground_effect>
      <lift><table><breakpoints of="height_agl" unit="m">1.1 4.0</breakpoints><values>1.15 1.00</values></table></lift>
      <drag><table><breakpoints of="height_agl" unit="m">1.1 4.0</breakpoints><values>1.05 1.00</values></table></drag>
    </ground_effect>
    <compressibility max_mach="0.9"/>
  </stabilizer>
  <stabilizer name="vertical-tail" type="vertical">
    <area unit="m2">1.04</area>
    <aero_center unit="m">-4.79 0.0 -0.40</aero_center>
    <drag>
        <table>
          <breakpoints of="beta" unit="deg">-90.0 -70.0 -50.0 -30.0 -20.0 -14.0 -8.0 -4.0 0.0 4.0 8.0 14.0 20.0 30.0 50.0 70.0 90.0</breakpoints>
          <values>2.7200 2.6034 1.8990 0.9583 0.5551 0.2681 0.1079 0.0546 0.0374 0.0546 0.1079 0.2681 0.5551 0.9583 1.8990 2.6034 2.7200</values>
        </table>
        <!-- 1.15 per rad of |rudder| -->
        <table>
          <breakpoints of="controls/rudder" unit="deg">-17.7 0 17.7</breakpoints>
          <values>0.3552618 0 0.3552618</values>
        </table>
    </drag>
    <side>
        <table>
          <breakpoints of="beta" unit="deg">-90.0 -60.0 -45.0 -30.0 -15.0 0.0 15.0 30.0 45.0 60.0 90.0</breakpoints>
          <values>0.000 1.840 2.022 1.711 0.975 0.000 -0.975 -1.711 -2.022 -1.840 0.000</values>
        </table>
        <derivative of="controls/rudder" unit="1/rad">1.35</derivative>
    </side>
    <ground_effect>
      <lift><table><breakpoints of="height_agl" unit="m">1.1 4.0</breakpoints><values>1.15 1.00</values></table></lift>
      <drag><table><breakpoints of="height_agl" unit="m">1.1 4.0</breakpoints><values>1.05 1.00</values></table></drag>
    </ground_effect>
    <compressibility max_mach="0.9"/>
  </stabilizer>
  </components>
</aircraft>
