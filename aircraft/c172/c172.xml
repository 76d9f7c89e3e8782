<?xml version="1.0"?>
<!-- Cessna 172S for Kestrel.
     Source: the MScSim C172 data in ../shared/reference/aircraft/c172-data.md (aerodynamic tables, geometry,
     mass, landing gear, engine and propeller), calibrated against the C172S handbook figures of
     c172s-poh.md. Every value changed from the source data is listed in README.md beside this file.
     Body axes: x forward, y right, z down; the reference point O is MScSim's: on the wing's
     aerodynamic-centre line. Pilot inputs are normalised; control channels turn them into surface
     deflections in degrees, which the aerodynamic components read as surfaces/*. -->
<aircraft name="Cessna 172S">
  <description>Four-seat high-wing single, Lycoming IO-360-L2A 180 hp, fixed-pitch propeller.</description>
  <mass>
    <!-- Empty aircraft (MScSim), products of inertia as integrals: I_xz = +116.9 kg m2. -->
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
    <signal name="controls/elevator" description="stick: -1 full aft (nose up) ... 1 full forward"/>
    <signal name="controls/aileron" description="wheel: -1 full left ... 1 full right (rolls right)"/>
    <signal name="controls/rudder" description="pedals: -1 full left ... 1 full right (yaws right); steers the nose wheel"/>
    <signal name="controls/elevator-trim" description="trim wheel: -1 full nose up ... 1 full nose down"/>
    <signal name="controls/flaps" description="flap lever: 0 up ... 1 full (30 deg)"/>
    <signal name="controls/throttle" description="0 idle ... 1 full"/>
    <signal name="controls/mixture" initial="1" description="0 cut-off ... 1 full rich"/>
    <signal name="controls/brake-left" description="left toe brake, 0 ... 1"/>
    <signal name="controls/brake-right" description="right toe brake, 0 ... 1"/>
    <signal name="autopilot/wing-leveler" description="1 engages the wing leveler"/>
    <signal name="autopilot/heading-hold" description="1 engages heading hold (with the wing leveler's roll loop)"/>
    <signal name="autopilot/heading" unit="deg" description="heading to hold, true"/>
    <signal name="autopilot/altitude-hold" description="1 engages altitude hold (by elevator, through a climb-rate loop)"/>
    <signal name="autopilot/altitude" unit="ft" description="height above the ellipsoid to hold"/>
    <signal name="autopilot/airspeed-hold-pitch" description="1 holds the airspeed by pitch (climbs, glides)"/>
    <signal name="autopilot/airspeed-hold-throttle" description="1 holds the airspeed by throttle"/>
    <signal name="autopilot/airspeed" unit="kt" description="calibrated airspeed to hold"/>
    <signal name="autopilot/vertical-speed-hold" description="1 holds the climb rate autopilot/vertical-speed"/>
    <signal name="autopilot/vertical-speed" unit="ft/min" description="climb rate to hold"/>
    <signal name="payload/pilot" unit="kg" initial="86" description="left front seat"/>
    <signal name="payload/copilot" unit="kg" initial="86" description="right front seat"/>
    <signal name="payload/passengers" unit="kg" initial="120" description="rear seats"/>
    <signal name="payload/baggage" unit="kg" initial="10" description="baggage area"/>
  </inputs>
  <!-- Limits (POH section 2, normal category): never exceed 163 KIAS, +3.8/-1.52 g flaps up. Structure
       points from the three-view (length 8.28 m, span 11.0 m, height 2.72 m, propeller ground clearance
       11 in): the lowest propeller tip, the belly, the tail tie-down, the wing, stabilizer and fin tips. -->
  <limits>
    <structure_point name="propeller tip" unit="m">1.75 0 0.96</structure_point>
    <structure_point name="nose belly" unit="m">1.0 0 0.5</structure_point>
    <structure_point name="belly" unit="m">-0.9 0 0.45</structure_point>
    <structure_point name="tail" unit="m">-4.3 0 0.2</structure_point>
    <structure_point name="left wingtip" unit="m">-0.1 -5.5 -0.82</structure_point>
    <structure_point name="right wingtip" unit="m">-0.1 5.5 -0.82</structure_point>
    <structure_point name="left stabilizer tip" unit="m">-4.8 -1.7 -0.25</structure_point>
    <structure_point name="right stabilizer tip" unit="m">-4.8 1.7 -0.25</structure_point>
    <structure_point name="fin top" unit="m">-5.2 0 -1.98</structure_point>
    <max_calibrated_airspeed unit="kt">163</max_calibrated_airspeed>
    <load_factor min="-1.52" max="3.8"/>
  </limits>
  <components>
  <!-- Autopilot, written only with control-system components (schemas/fcs.md). Each mode is engaged by
       an input (0 or 1) and has its target in an input. Outer loops command attitude, inner loops the
       controls; an engaged loop's output adds to the pilot's input before the control channels; a loop
       that is off holds its integrator at zero. Like the KAP 140 it stands for, it is a digital computer:
       sampling="step" computes each block once per integration step, at the step's end, and holds its
       output through the next step's RK4 stages. -->
  <sum name="ap-roll-engaged" sampling="step" unit=""><input>autopilot/wing-leveler</input><input>autopilot/heading-hold</input></sum>
  <limiter name="ap-roll-engage" sampling="step" unit=""><input>fcs/ap-roll-engaged</input><min>0</min><max>1</max></limiter>
  <sum name="ap-roll-off" sampling="step" unit=""><input weight="-1">fcs/ap-roll-engage</input><bias>1</bias></sum>
  <sum name="ap-pitch-engaged" sampling="step" unit=""><input>autopilot/altitude-hold</input><input>autopilot/airspeed-hold-pitch</input><input>autopilot/vertical-speed-hold</input></sum>
  <limiter name="ap-pitch-engage" sampling="step" unit=""><input>fcs/ap-pitch-engaged</input><min>0</min><max>1</max></limiter>
  <sum name="ap-pitch-off" sampling="step" unit=""><input weight="-1">fcs/ap-pitch-engage</input><bias>1</bias></sum>
  <sum name="ap-airspeed-pitch-off" sampling="step" unit=""><input weight="-1">autopilot/airspeed-hold-pitch</input><bias>1</bias></sum>
  <sum name="ap-airspeed-throttle-off" sampling="step" unit=""><input weight="-1">autopilot/airspeed-hold-throttle</input><bias>1</bias></sum>
  <!-- Heading hold: the heading error, wrapped into ±180°, commands up to ±20° of bank. -->
  <sum name="ap-heading-error" sampling="step" unit="rad"><input>autopilot/heading</input><input weight="-1">attitude/yaw</input></sum>
  <table name="ap-heading-wrap" sampling="step" unit="rad">
    <breakpoints of="fcs/ap-heading-error">-6.2831853 -3.1415927 -3.1415926 3.1415926 3.1415927 6.2831853</breakpoints>
    <values>0 3.1415927 -3.1415926 3.1415926 -3.1415927 0</values>
  </table>
  <gain name="ap-bank-from-heading" sampling="step" unit="rad"><input>fcs/ap-heading-wrap</input><gain>1.0</gain></gain>
  <limiter name="ap-bank-limit" sampling="step" unit="rad"><input>fcs/ap-bank-from-heading</input><min unit="deg">-20</min><max unit="deg">20</max></limiter>
  <product name="ap-bank-command" sampling="step" unit="rad"><input>fcs/ap-bank-limit</input><input>autopilot/heading-hold</input></product>
  <!-- Wing leveler / bank hold: roll attitude error to aileron, with roll-rate damping. -->
  <sum name="ap-roll-error" sampling="step" unit="rad"><input>fcs/ap-bank-command</input><input weight="-1">attitude/roll</input></sum>
  <pid name="ap-roll" sampling="step" unit="">
    <input>fcs/ap-roll-error</input>
    <kp>1.2</kp><ki>0.1</ki><kd>0.25</kd>
    <measurement>attitude/roll</measurement>
    <derivative_filter unit="s">0.1</derivative_filter>
    <min>-0.6</min><max>0.6</max>
    <reset>fcs/ap-roll-off</reset>
  </pid>
  <product name="ap-aileron" sampling="step" unit=""><input>fcs/ap-roll</input><input>fcs/ap-roll-engage</input></product>
  <sum name="aileron-command" unit=""><input>controls/aileron</input><input>fcs/ap-aileron</input></sum>
  <!-- Altitude hold: the height error commands a climb rate, at most 700 ft/min either way. -->
  <sum name="ap-altitude-error" sampling="step" unit="m"><input>autopilot/altitude</input><input weight="-1">position/height</input></sum>
  <gain name="ap-climb-from-altitude" sampling="step" unit="m/s"><input>fcs/ap-altitude-error</input><gain>0.16</gain></gain>
  <limiter name="ap-climb-limit" sampling="step" unit="m/s"><input>fcs/ap-climb-from-altitude</input><min unit="ft/min">-700</min><max unit="ft/min">700</max></limiter>
  <product name="ap-climb-a" sampling="step" unit="m/s"><input>fcs/ap-climb-limit</input><input>autopilot/altitude-hold</input></product>
  <!-- Airspeed hold by pitch: too fast climbs more, too slow climbs less (the integral holds the climb). -->
  <sum name="ap-airspeed-error" sampling="step" unit="m/s"><input>autopilot/airspeed</input><input weight="-1">velocity/calibrated-airspeed</input></sum>
  <pid name="ap-climb-from-airspeed" sampling="step" unit="m/s">
    <input>fcs/ap-airspeed-error</input>
    <kp>-0.8</kp><ki>-0.12</ki>
    <min unit="ft/min">-2000</min><max unit="ft/min">2000</max>
    <reset>fcs/ap-airspeed-pitch-off</reset>
  </pid>
  <product name="ap-climb-v" sampling="step" unit="m/s"><input>fcs/ap-climb-from-airspeed</input><input>autopilot/airspeed-hold-pitch</input></product>
  <product name="ap-climb-s" sampling="step" unit="m/s"><input>autopilot/vertical-speed</input><input>autopilot/vertical-speed-hold</input></product>
  <sum name="ap-climb-command" sampling="step" unit="m/s"><input>fcs/ap-climb-a</input><input>fcs/ap-climb-v</input><input>fcs/ap-climb-s</input></sum>
  <!-- Climb-rate loop: climb-rate error to elevator (positive elevator is nose down), pitch-rate damping. -->
  <sum name="ap-climb-error" sampling="step" unit="m/s"><input>fcs/ap-climb-command</input><input weight="-1">velocity/climb-rate</input></sum>
  <pid name="ap-pitch" sampling="step" unit="">
    <input>fcs/ap-climb-error</input>
    <kp>-0.02</kp><ki>-0.006</ki>
    <min>-1</min><max>1</max>
    <reset>fcs/ap-pitch-off</reset>
  </pid>
  <gain name="ap-pitch-damper" sampling="step" unit=""><input>rates/q</input><gain>0.4</gain></gain>
  <sum name="ap-pitch-out" sampling="step" unit=""><input>fcs/ap-pitch</input><input>fcs/ap-pitch-damper</input></sum>
  <product name="ap-elevator" sampling="step" unit=""><input>fcs/ap-pitch-out</input><input>fcs/ap-pitch-engage</input></product>
  <sum name="elevator-command" unit=""><input>controls/elevator</input><input>fcs/ap-elevator</input></sum>
  <!-- Airspeed hold by throttle. -->
  <pid name="ap-throttle-from-airspeed" sampling="step" unit="">
    <input>fcs/ap-airspeed-error</input>
    <kp>0.15</kp><ki>0.03</ki>
    <min>-1</min><max>1</max>
    <reset>fcs/ap-airspeed-throttle-off</reset>
  </pid>
  <product name="ap-throttle" sampling="step" unit=""><input>fcs/ap-throttle-from-airspeed</input><input>autopilot/airspeed-hold-throttle</input></product>
  <sum name="throttle-command" unit=""><input>controls/throttle</input><input>fcs/ap-throttle</input></sum>
  <limiter name="throttle-lever" unit=""><input>fcs/throttle-command</input><min>0</min><max>1</max></limiter>
  <!-- Control channels: travel of the C172 surfaces (MScSim). -->
  <control_channel name="elevator" input="fcs/elevator-command" output="surfaces/elevator" unit="deg">
    <table><breakpoints of="input">-1 0 1</breakpoints><values>-28 0 23</values></table>
  </control_channel>
  <control_channel name="aileron" input="fcs/aileron-command" output="surfaces/aileron" unit="deg">
    <table><breakpoints of="input">-1 0 1</breakpoints><values>-17.5 0 17.5</values></table>
  </control_channel>
  <!-- A positive rudder deflection is trailing edge left (nose left), so the right pedal deflects it negative. -->
  <control_channel name="rudder" input="controls/rudder" output="surfaces/rudder" unit="deg">
    <table><breakpoints of="input">-1 0 1</breakpoints><values>17.7 0 -17.7</values></table>
  </control_channel>
  <control_channel name="elevator-trim" input="controls/elevator-trim" output="surfaces/elevator-trim" unit="deg">
    <table><breakpoints of="input">-1 0 1</breakpoints><values>-22 0 19</values></table>
  </control_channel>
  <control_channel name="flaps" input="controls/flaps" output="surfaces/flaps" unit="deg">
    <table><breakpoints of="input">0 1</breakpoints><values>0 30</values></table>
  </control_channel>
  <control_channel name="nose-wheel" input="controls/rudder" output="surfaces/nose-wheel" unit="deg">
    <table><breakpoints of="input">-1 0 1</breakpoints><values>-10 0 10</values></table>
  </control_channel>
  <!-- Crew, passengers and baggage (MScSim stations). -->
  <point_mass name="pilot" mass="payload/pilot"><location unit="m">0.1 -0.3 0</location></point_mass>
  <point_mass name="copilot" mass="payload/copilot"><location unit="m">0.1 0.3 0</location></point_mass>
  <point_mass name="passengers" mass="payload/passengers"><location unit="m">-0.8 0 0</location></point_mass>
  <point_mass name="baggage" mass="payload/baggage"><location unit="m">-1.7 0 0.1</location></point_mass>
  <!-- The crankshaft turns the propeller directly: one shaft, engine and propeller on it. -->
  <shaft name="crankshaft" rotation="clockwise">
    <initial_rpm unit="rpm">1000</initial_rpm>
  </shaft>
  <piston_engine name="engine" shaft="crankshaft" throttle="fcs/throttle-lever" mixture="controls/mixture">
    <max_power unit="kW">134.2</max_power>
    <max_rpm unit="rpm">2700</max_rpm>
    <sfc unit="g/W*h">0.2534</sfc>
    <inertia unit="kg*m2">2.0</inertia>
    <!-- Calibrated (README): no extra friction term; power scales with charge density; the throttle
         plate sets the manifold pressure in proportion (idle about 9 inHg at sea level). -->
    <throttle_map><breakpoints of="throttle">0 1</breakpoints><values>0.3 1</values></throttle_map>
    <friction_coefficient>0</friction_coefficient>
    <temperature_exponent>1</temperature_exponent>
    <fuel_air_ratio><breakpoints of="mixture">0 1</breakpoints><values>0.04 0.08</values></fuel_air_ratio>
    <power_factor>
      <breakpoints of="fuel_air_ratio">0.05 0.06 0.07 0.08 0.09 0.10 0.11 0.12 0.13</breakpoints>
      <values>0 0.87 0.97 1.00 0.98 0.96 0.87 0.50 0</values>
    </power_factor>
  </piston_engine>
  <propeller name="propeller" shaft="crankshaft" rotation="clockwise">
    <diameter unit="m">1.93</diameter>
    <position unit="m">2.06 0 0</position>
    <inertia unit="kg*m2">0.8</inertia>
    <thrust_coefficient>
      <breakpoints of="advance_ratio">0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1 1.1 1.2 1.3 1.4 1.5 1.6 1.7 1.8 1.9 2 2.5 3 3.5 4 4.5 5</breakpoints>
      <values>0.104 0.104 0.103 0.101 0.093 0.081 0.069 0.055 0.039 0.023 0.007 -0.008 -0.024 -0.04 -0.055 -0.07 -0.084 -0.098 -0.112 -0.126 -0.139 -0.21 -0.284 -0.366 -0.454 -0.564 -0.673</values>
    </thrust_coefficient>
    <power_coefficient>
      <breakpoints of="advance_ratio">0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1 1.1 1.2 1.3 1.4 1.5 1.6 1.7 1.8 1.9 2 2.5 3 3.5 4 4.5 5</breakpoints>
      <values>0.066 0.065 0.064 0.062 0.06 0.058 0.054 0.047 0.037 0.025 0.011 -0.005 -0.02 -0.033 -0.044 -0.054 -0.064 -0.074 -0.084 -0.095 -0.106 -0.165 -0.232 -0.307 -0.387 -0.481 -0.575</values>
    </power_coefficient>
  </propeller>
  <!-- Wing tanks, selector on BOTH. -->
  <fuel_tank name="tanks" flow="propulsion/engine/fuel-flow">
    <compartment name="left">
      <location unit="m">-0.2 -0.2 -0.7</location>
      <capacity unit="kg">76.3</capacity>
      <contents unit="kg">50.5</contents>
    </compartment>
    <compartment name="right">
      <location unit="m">-0.2 0.2 -0.7</location>
      <capacity unit="kg">76.3</capacity>
      <contents unit="kg">50.5</contents>
    </compartment>
  </fuel_tank>
  <!-- Landing gear (MScSim): friction per surface of the script's <ground>; the data's mu_roll 0.02 on
       concrete_dry's 0.0135 is rolling_factor 1.48, mu_s 0.95 / mu_k 0.75 is friction_factor 1.05. -->
  <wheel name="nose">
    <attachment unit="m">1.15 0 0</attachment>
    <unloaded unit="m">1.15 0 1.25</unloaded>
    <stiffness unit="N/m">3.2e4</stiffness>
    <damping unit="N*s/m">7.0e3</damping>
    <friction_factor>1.05</friction_factor>
    <rolling_factor>1.48</rolling_factor>
    <steering signal="surfaces/nose-wheel" max="10 deg"/>
  </wheel>
  <wheel name="left" brake="controls/brake-left">
    <attachment unit="m">-0.48 -1.27 0</attachment>
    <unloaded unit="m">-0.48 -1.27 1.2</unloaded>
    <stiffness unit="N/m">4.2e4</stiffness>
    <damping unit="N*s/m">1.0e4</damping>
    <friction_factor>1.05</friction_factor>
    <rolling_factor>1.48</rolling_factor>
  </wheel>
  <wheel name="right" brake="controls/brake-right">
    <attachment unit="m">-0.48 1.27 0</attachment>
    <unloaded unit="m">-0.48 1.27 1.2</unloaded>
    <stiffness unit="N/m">4.2e4</stiffness>
    <damping unit="N*s/m">1.0e4</damping>
    <friction_factor>1.05</friction_factor>
    <rolling_factor>1.48</rolling_factor>
  </wheel>
  <tail_off name="wing">
    <area unit="m2">16.17</area>
    <mac unit="m">1.49</mac>
    <span unit="m">11.0</span>
    <left>
      <aero_center unit="m">0.0 -2.58 -0.73</aero_center>
      <roll><derivative of="surfaces/aileron" unit="1/rad">2.37</derivative></roll>
    </left>
    <right>
      <aero_center unit="m">0.0 2.58 -0.73</aero_center>
      <roll><derivative of="surfaces/aileron" unit="1/rad">2.37</derivative></roll>
    </right>
    <drag>
        <table>
          <breakpoints of="alpha" unit="deg">-180.0 -170.0 -160.0 -140.0 -130.0 -120.0 -110.0 -100.0 -90.0 -80.0 -70.0 -60.0 -50.0 -40.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 40.0 50.0 60.0 70.0 80.0 90.0 100.0 110.0 120.0 130.0 140.0 150.0 160.0 170.0 180.0</breakpoints>
          <values>0.0298 0.0967 0.2776 0.6842 0.8782 1.0930 1.2410 1.4079 1.4391 1.4722 1.3311 1.2737 1.0418 0.7928 0.5500 0.4280 0.3060 0.2303 0.1721 0.1383 0.0835 0.0718 0.0631 0.0520 0.0452 0.0391 0.0341 0.0299 0.0274 0.0260 0.0268 0.0267 0.0291 0.0319 0.0366 0.0417 0.0486 0.0562 0.0644 0.0740 0.0851 0.0969 0.1097 0.1235 0.1368 0.1545 0.1863 0.2641 0.3856 0.7971 1.0567 1.2355 1.5629 1.6306 1.6088 1.5656 1.4494 1.2192 1.0382 0.7815 0.5442 0.2884 0.0986 0.0299</values>
        </table>
        <table multiply="surfaces/flaps">
          <breakpoints of="alpha" unit="deg">-180.0 -120.0 -90.0 -60.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 60.0 90.0 120.0 150.0 180.0</breakpoints>
          <values unit="1/rad">0.0441 0.0441 -0.0979 -0.2644 -0.1690 -0.1614 -0.1180 -0.0850 -0.0502 -0.0983 -0.0236 -0.0133 -0.0028 0.0104 0.0207 0.0323 0.0411 0.0534 0.0630 0.0732 0.0809 0.0923 0.1004 0.1087 0.1161 0.1236 0.1291 0.1352 0.1410 0.1442 0.1453 0.1455 0.1413 0.1318 0.2143 0.1790 0.1853 0.2133 0.2616 0.2754 0.0194 -0.0695 -0.1833 0.0440</values>
        </table>
    </drag>
    <lift>
        <!-- calibrated from 9 to 20 deg: see README -->
        <table>
          <breakpoints of="alpha" unit="deg">-180.0 -170.0 -160.0 -140.0 -130.0 -120.0 -110.0 -100.0 -90.0 -80.0 -70.0 -60.0 -50.0 -40.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 16.0 17.0 18.0 20.0 25.0 40.0 50.0 60.0 70.0 80.0 90.0 100.0 110.0 120.0 130.0 140.0 150.0 160.0 170.0 180.0</breakpoints>
          <values>-0.171 0.063 0.332 0.510 0.509 0.417 0.264 0.101 -0.087 -0.326 -0.533 -0.737 -0.816 -0.827 -0.771 -0.690 -0.633 -0.575 -0.601 -0.734 -0.639 -0.584 -0.517 -0.445 -0.364 -0.283 -0.200 -0.119 -0.036 0.050 0.137 0.224 0.313 0.401 0.485 0.576 0.654 0.735 0.820 0.903 0.986 1.069 1.152 1.235 1.318 1.400 1.470 1.500 1.300 1.100 0.813 0.838 0.837 0.741 0.621 0.416 0.085 -0.178 -0.364 -0.500 -0.632 -0.677 -0.657 -0.513 -0.469 -0.172</values>
        </table>
        <table multiply="surfaces/flaps">
          <breakpoints of="alpha" unit="deg">-180.0 -120.0 -90.0 -60.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 60.0 90.0 120.0 150.0 180.0</breakpoints>
          <values unit="1/rad">-0.289 -0.080 -0.025 0.245 0.469 0.516 0.501 0.510 0.421 0.867 0.971 1.026 1.044 1.080 1.100 1.103 1.107 1.120 1.115 1.119 1.110 1.106 1.098 1.081 1.070 1.059 1.030 1.002 0.978 0.931 0.887 0.846 0.800 0.800 0.760 0.700 0.500 0.300 0.403 0.133 0.021 -0.107 0.029 -0.288</values>
        </table>
    </lift>
    <pitch>
        <table>
          <breakpoints of="alpha" unit="deg">-180.0 -170.0 -160.0 -140.0 -130.0 -120.0 -110.0 -100.0 -90.0 -80.0 -70.0 -60.0 -50.0 -40.0 -30.0 -25.0 -20.0 -17.0 -14.0 -12.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 17.0 20.0 25.0 40.0 50.0 60.0 70.0 80.0 90.0 100.0 110.0 120.0 130.0 140.0 150.0 160.0 170.0 180.0</breakpoints>
          <values>-0.057 0.204 0.308 0.458 0.485 0.488 0.462 0.448 0.424 0.356 0.244 0.217 0.161 0.074 0.011 -0.003 -0.024 -0.056 -0.069 -0.084 -0.117 -0.109 -0.099 -0.092 -0.086 -0.079 -0.075 -0.068 -0.063 -0.060 -0.058 -0.055 -0.055 -0.055 -0.056 -0.058 -0.059 -0.062 -0.066 -0.070 -0.074 -0.076 -0.082 -0.084 -0.079 -0.085 -0.057 -0.065 -0.061 -0.130 -0.213 -0.263 -0.374 -0.410 -0.515 -0.604 -0.630 -0.632 -0.644 -0.609 -0.546 -0.451 -0.378 -0.057</values>
        </table>
        <table multiply="surfaces/flaps">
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
          <breakpoints of="surfaces/elevator" unit="deg">-28 0 23</breakpoints>
          <values>0.1710423 0 0.1404990</values>
        </table>
    </drag>
    <lift>
        <table>
          <breakpoints of="alpha" unit="deg">-180.0 -150.0 -120.0 -90.0 -60.0 -50.0 -40.0 -30.0 -25.0 -20.0 -17.0 -16.0 -15.0 -14.0 -13.0 -12.0 -11.0 -10.0 -9.0 -8.0 -7.0 -6.0 -5.0 -4.0 -3.0 -2.0 -1.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 16.0 17.0 20.0 25.0 30.0 40.0 50.0 60.0 90.0 120.0 150.0 180.0</breakpoints>
          <values>0.000 1.093 1.441 0.000 -1.441 -1.524 -1.408 -1.093 -1.287 -1.208 -1.027 -0.967 -0.906 -0.846 -0.785 -0.725 -0.665 -0.604 -0.544 -0.483 -0.423 -0.363 -0.302 -0.242 -0.181 -0.121 -0.060 0.000 0.063 0.125 0.188 0.250 0.313 0.375 0.438 0.500 0.563 0.625 0.688 0.750 0.813 0.875 0.938 1.000 1.063 1.250 1.563 1.710 1.510 1.416 1.550 0.000 -1.550 -1.710 0.000</values>
        </table>
        <derivative of="surfaces/elevator" unit="1/rad">3.19</derivative>
        <derivative of="surfaces/elevator-trim" unit="1/rad">0.9</derivative>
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
          <breakpoints of="surfaces/rudder" unit="deg">-17.7 0 17.7</breakpoints>
          <values>0.3552618 0 0.3552618</values>
        </table>
    </drag>
    <side>
        <table>
          <breakpoints of="beta" unit="deg">-90.0 -60.0 -45.0 -30.0 -15.0 0.0 15.0 30.0 45.0 60.0 90.0</breakpoints>
          <values>0.000 1.840 2.022 1.711 0.975 0.000 -0.975 -1.711 -2.022 -1.840 0.000</values>
        </table>
        <derivative of="surfaces/rudder" unit="1/rad">1.35</derivative>
    </side>
    <ground_effect>
      <lift><table><breakpoints of="height_agl" unit="m">1.1 4.0</breakpoints><values>1.15 1.00</values></table></lift>
      <drag><table><breakpoints of="height_agl" unit="m">1.1 4.0</breakpoints><values>1.05 1.00</values></table></drag>
    </ground_effect>
    <compressibility max_mach="0.9"/>
  </stabilizer>
  <!-- Fixed landing gear, struts and cooling drag, absent from the MScSim tables (README). -->
  <fuselage name="gear-drag">
    <area unit="m2">16.17</area>
    <length unit="m">1.49</length>
    <aero_center unit="m">-0.2 0 0.8</aero_center>
    <drag><constant>0.007</constant></drag>
  </fuselage>
  </components>
</aircraft>
