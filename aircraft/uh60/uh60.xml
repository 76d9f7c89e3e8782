<?xml version="1.0"?>
<!-- Sikorsky UH-60A Black Hawk for Kestrel: main and tail rotors on one drivetrain with two turboshafts
     and a governor, the fuselage, stabilator and fin in the main rotor's wash, the landing gear, the
     control rigging and the stabilator schedule.
     Sources (README.md beside this file says where each value came from): GenHel, NASA CR-166309, and
     NASA TM-85890, as MScSim lists them (marek-cel/mscsim data/fdm/uh60/uh60_fdm.xml and marek-cel/mscsim-docs);
     the flight-test conditions, stabilator schedule and control rigging of NASA TM-88360 (Ballin, 1987).
     Body axes: x forward, y right, z down. The reference point O is MScSim's and GenHel's BAS origin:
     on the main-rotor shaft axis, 1.62 m below the hub, at waterline 6.38 m. From the datum
     (stationline SL aft-positive, waterline WL up-positive, both in m):
       x = -(SL - 8.67 m),  z = -(WL - 6.38 m).
     Angles are SI inside (rad); unit="deg" is for reading only. -->
<aircraft name="Sikorsky UH-60A">
  <description>Utility helicopter, 4-blade articulated main rotor (counter-clockwise seen from above),
    canted tail rotor on the right of the pylon, two T700-GE-700 turboshafts, airspeed-scheduled
    stabilator.</description>
  <mass>
    <!-- The flight test's 16 000 lb at its centre of mass, FS 351.0 in, WL 231.5 in (NASA TM-88360):
         x = -(351.0 in x 0.0254 - 8.67) = -(8.9154 - 8.67) = -0.2454 m,
         z = -(231.5 in x 0.0254 - 6.38) = -(5.8801 - 6.38) = +0.4999 m.
         Inertia at 7258 kg (16 000 lb), NASA CR-166309. The product is the integral of xz dm, positive:
         the tail boom and tail rotor lie aft of and above the centre of mass (x < 0, z < 0), and
         MScSim's empty tensor holds -3753, i.e. an integral of +3753 of the same sign (README). -->
    <total unit="lbm">16000</total>
    <center_of_mass unit="m">-0.2454 0 0.4999</center_of_mass>
    <inertia unit="kg*m2">
      <ixx>7406</ixx>
      <iyy>53513</iyy>
      <izz>50012</izz>
      <ixz>2134</ixz>
    </inertia>
  </mass>
  <inputs>
    <!-- Flight-test percentages of travel (TM-88360) map to these as collective = %/100 and
         longitudinal, lateral, pedal = 2 x %/100 - 1. -->
    <signal name="controls/collective" description="collective lever: 0 full down ... 1 full up"/>
    <signal name="controls/longitudinal" description="cyclic stick: -1 full forward ... 1 full aft (nose up)"/>
    <signal name="controls/lateral" description="cyclic stick: -1 full left ... 1 full right (rolls right)"/>
    <signal name="controls/pedal" description="pedals: -1 full left ... 1 full right (yaws right)"/>
    <signal name="controls/stabilator-manual-mode" description="0 the stabilator follows its airspeed schedule, 1 it holds controls/stabilator-manual"/>
    <signal name="controls/stabilator-manual" unit="deg" description="stabilator angle in manual mode, trailing edge down positive (travel -30 ... 35 deg)"/>
    <signal name="controls/engine-1-failed" description="0 engine 1 runs, 1 it has failed"/>
    <signal name="controls/engine-2-failed" description="0 engine 2 runs, 1 it has failed"/>
    <signal name="controls/brake-left" description="left main wheel brake, 0 ... 1"/>
    <signal name="controls/brake-right" description="right main wheel brake, 0 ... 1"/>
    <!-- Stability augmentation and hold loops (the control laws at the top of <components>). -->
    <signal name="autopilot/sas" initial="1" description="1 (the default) engages the rate-damping SAS, 0 disengages it"/>
    <signal name="autopilot/attitude-hold" description="1 holds pitch autopilot/pitch and roll autopilot/roll by cyclic"/>
    <signal name="autopilot/pitch" unit="deg" description="pitch attitude to hold (the trimmed pitch; the airspeed and hover holds add to it)"/>
    <signal name="autopilot/roll" unit="deg" description="roll attitude to hold (the trimmed roll, or a bank angle; the hover hold adds to it)"/>
    <signal name="autopilot/heading-hold" description="1 holds autopilot/heading by pedal (hover and low speed)"/>
    <signal name="autopilot/heading" unit="deg" description="heading to hold, true"/>
    <signal name="autopilot/turn-coordination" description="1 drives the sideslip to autopilot/sideslip by pedal (forward flight)"/>
    <signal name="autopilot/sideslip" unit="deg" description="sideslip to hold (the trimmed one, normally about 0)"/>
    <signal name="autopilot/airspeed-hold" description="1 holds autopilot/airspeed by pitch attitude (needs autopilot/attitude-hold)"/>
    <signal name="autopilot/airspeed" unit="kt" description="true airspeed to hold"/>
    <signal name="autopilot/altitude-hold" description="1 holds autopilot/altitude by collective, through a climb-rate loop"/>
    <signal name="autopilot/altitude" unit="ft" description="height above the ellipsoid to hold"/>
    <signal name="autopilot/vertical-speed-hold" description="1 holds the climb rate autopilot/vertical-speed by collective"/>
    <signal name="autopilot/vertical-speed" unit="ft/min" description="climb rate to hold"/>
    <signal name="autopilot/hover-hold" description="1 holds the ground position where it was engaged, by pitch and roll attitude (needs autopilot/attitude-hold)"/>
  </inputs>
  <!-- Limits: never exceed 195 kt (Jane's, via MScSim's documentation, and MScSim's XML), load factors -1.8 ... 4.4 (MScSim). MScSim
       multiplies each by a crash factor of 1.5; Kestrel's limits are the limit values, as the C172's
       handbook ones are, so the factor is not applied. Structure points (MScSim): the nose, the tail
       bumper and the four rotor-blade tips of the undeflected disc, which is tilted 3 deg forward. -->
  <limits>
    <structure_point name="nose" unit="m">4.63 0 0.82</structure_point>
    <structure_point name="tail" unit="m">-9.57 0 0.75</structure_point>
    <structure_point name="rotor tip front" unit="m">8.18 0 -1.19</structure_point>
    <structure_point name="rotor tip rear" unit="m">-8.18 0 -2.05</structure_point>
    <structure_point name="rotor tip left" unit="m">0 -8.18 -1.62</structure_point>
    <structure_point name="rotor tip right" unit="m">0 8.18 -1.62</structure_point>
    <max_calibrated_airspeed unit="kt">195</max_calibrated_airspeed>
    <load_factor min="-1.8" max="4.4"/>
  </limits>
  <components>
  <!-- Stability augmentation (SAS) and hold loops, written only with control-system components
       (schemas/fcs.md). They add to the pilot's controls before the rigging: fcs/collective-command,
       fcs/longitudinal-command, fcs/lateral-command and fcs/pedal-command are controls/* plus the loops'
       outputs, and the rigging's fcs/stick-* tables read them (so the mechanical mixing acts on the sum,
       as the UH-60's SAS servos sit in series with the pilot's rods). At a trim every loop adds nothing:
       the SAS feeds back washed-out body rates, which are zero; each hold loop feeds back an error against
       its reference, zero when the reference is the trimmed value, and its integral starts at zero while
       the loop is off. All gains are engineering judgement (no data source), set from the rigging's
       sensitivities: 1 unit of longitudinal cyclic = 14.4 deg of theta_1s, lateral 8 deg of theta_1c,
       pedal 14.9 deg of tail-rotor pitch, collective 16 deg of theta_0.

       SAS: rate damping, an analogue loop (sampling="stage"), engaged by autopilot/sas (default 1). Each
       rate goes through a washout so a steady rate (a turn, a steady pull-up) is not opposed; each SAS
       output is limited to +-10 % of its control's travel (+-0.2 of the cyclic's and the pedal's -1...1),
       the real UH-60 SAS's authority.
       pitch: 0.6 per rad/s = 0.15 deg theta_1s per deg/s, washout 2 s;
       roll:  0.5 per rad/s = 0.07 deg theta_1c per deg/s, washout 2 s;
       yaw:   1.0 per rad/s = 0.26 deg tail-rotor pitch per deg/s, washout 4 s (a 60 kt rate-one turn,
       3 deg/s, is washed out in a few seconds). -->
  <sum name="sas-engage" unit=""><input>autopilot/sas</input></sum>
  <washout name="sas-q" unit="rad/s" start="input"><input>rates/q</input><time_constant unit="s">2</time_constant></washout>
  <washout name="sas-p" unit="rad/s" start="input"><input>rates/p</input><time_constant unit="s">2</time_constant></washout>
  <washout name="sas-r" unit="rad/s" start="input"><input>rates/r</input><time_constant unit="s">4</time_constant></washout>
  <table name="sas-pitch-gain" unit=""><input>fcs/sas-q</input><breakpoints of="fcs/sas-engage">0 1</breakpoints><values unit="s/rad">0 -0.6</values></table>
  <table name="sas-roll-gain" unit=""><input>fcs/sas-p</input><breakpoints of="fcs/sas-engage">0 1</breakpoints><values unit="s/rad">0 -0.5</values></table>
  <table name="sas-yaw-gain" unit=""><input>fcs/sas-r</input><breakpoints of="fcs/sas-engage">0 1</breakpoints><values unit="s/rad">0 -1.0</values></table>
  <limiter name="sas-longitudinal" unit=""><input>fcs/sas-pitch-gain</input><min>-0.2</min><max>0.2</max></limiter>
  <limiter name="sas-lateral" unit=""><input>fcs/sas-roll-gain</input><min>-0.2</min><max>0.2</max></limiter>
  <limiter name="sas-pedal" unit=""><input>fcs/sas-yaw-gain</input><min>-0.2</min><max>0.2</max></limiter>

  <!-- Hold loops (the flight director's outer loops, a digital computer: sampling="step"). Each mode is
       engaged by its autopilot/* input (0 or 1), its target is an input, and a mode that is off holds its
       integrals at zero. Authority (the UH-60's trim actuators have full authority; here a limit keeps a
       runaway visible): +-0.5 of the cyclic and pedal, +-0.3 of the collective. -->
  <sum name="ap-attitude-off" sampling="step" unit=""><input weight="-1">autopilot/attitude-hold</input><bias>1</bias></sum>
  <sum name="ap-heading-off" sampling="step" unit=""><input weight="-1">autopilot/heading-hold</input><bias>1</bias></sum>
  <sum name="ap-beta-off" sampling="step" unit=""><input weight="-1">autopilot/turn-coordination</input><bias>1</bias></sum>
  <sum name="ap-airspeed-off" sampling="step" unit=""><input weight="-1">autopilot/airspeed-hold</input><bias>1</bias></sum>
  <sum name="ap-hover-off" sampling="step" unit=""><input weight="-1">autopilot/hover-hold</input><bias>1</bias></sum>
  <sum name="ap-vertical-engaged" sampling="step" unit=""><input>autopilot/altitude-hold</input><input>autopilot/vertical-speed-hold</input></sum>
  <limiter name="ap-vertical-engage" sampling="step" unit=""><input>fcs/ap-vertical-engaged</input><min>0</min><max>1</max></limiter>
  <sum name="ap-vertical-off" sampling="step" unit=""><input weight="-1">fcs/ap-vertical-engage</input><bias>1</bias></sum>
  <!-- Airspeed hold by pitch attitude: 1 deg nose down per kt slow (0.034 rad per m/s), integral a tenth
       of that per second, at most +-10 deg of pitch. -->
  <sum name="ap-airspeed-error" sampling="step" unit="m/s"><input>autopilot/airspeed</input><input weight="-1">velocity/true-airspeed</input></sum>
  <pid name="ap-pitch-from-airspeed" sampling="step" unit="rad">
    <input>fcs/ap-airspeed-error</input>
    <kp>-0.034</kp><ki>-0.0034</ki>
    <min unit="deg">-10</min><max unit="deg">10</max>
    <reset>fcs/ap-airspeed-off</reset>
  </pid>
  <product name="ap-pitch-airspeed" sampling="step" unit="rad"><input>fcs/ap-pitch-from-airspeed</input><input>autopilot/airspeed-hold</input></product>
  <!-- Hover position hold: the ground displacement since engagement, the integral of the body-axis ground
       velocity (u forward, v right; the heading is held), commands attitude as a spring and damper,
       x'' = -g (K_u x' + K_x x): K_x = 0.006 rad/m and K_u = 0.04 rad/(m/s) give 0.24 rad/s at a damping
       ratio of 0.8, within +-10 deg (0.4 rad/s, with K_u = 0.065, let the hover's attitude loops
       oscillate). -->
  <integrator name="ap-hover-x" sampling="step" unit="m"><input>velocity/u</input><min>-50</min><max>50</max><reset>fcs/ap-hover-off</reset></integrator>
  <integrator name="ap-hover-y" sampling="step" unit="m"><input>velocity/v</input><min>-50</min><max>50</max><reset>fcs/ap-hover-off</reset></integrator>
  <gain name="ap-hover-pitch-u" sampling="step" unit="rad"><input>velocity/u</input><gain>0.04</gain></gain>
  <gain name="ap-hover-pitch-x" sampling="step" unit="rad"><input>fcs/ap-hover-x</input><gain>0.006</gain></gain>
  <gain name="ap-hover-roll-v" sampling="step" unit="rad"><input>velocity/v</input><gain>-0.04</gain></gain>
  <gain name="ap-hover-roll-y" sampling="step" unit="rad"><input>fcs/ap-hover-y</input><gain>-0.006</gain></gain>
  <sum name="ap-hover-pitch-sum" sampling="step" unit="rad"><input>fcs/ap-hover-pitch-u</input><input>fcs/ap-hover-pitch-x</input></sum>
  <sum name="ap-hover-roll-sum" sampling="step" unit="rad"><input>fcs/ap-hover-roll-v</input><input>fcs/ap-hover-roll-y</input></sum>
  <limiter name="ap-hover-pitch-limit" sampling="step" unit="rad"><input>fcs/ap-hover-pitch-sum</input><min unit="deg">-10</min><max unit="deg">10</max></limiter>
  <limiter name="ap-hover-roll-limit" sampling="step" unit="rad"><input>fcs/ap-hover-roll-sum</input><min unit="deg">-10</min><max unit="deg">10</max></limiter>
  <product name="ap-pitch-hover" sampling="step" unit="rad"><input>fcs/ap-hover-pitch-limit</input><input>autopilot/hover-hold</input></product>
  <product name="ap-roll-hover" sampling="step" unit="rad"><input>fcs/ap-hover-roll-limit</input><input>autopilot/hover-hold</input></product>
  <!-- Heading hold. The heading error, wrapped into +-180 deg, is held by bank in forward flight
       (1 deg of bank per deg of error, at most 20 deg, from 50 kt) and by pedal at low speed (below 30 kt;
       the two are blended between). -->
  <sum name="ap-heading-error" sampling="step" unit="rad"><input>autopilot/heading</input><input weight="-1">attitude/yaw</input></sum>
  <table name="ap-heading-wrap" sampling="step" unit="rad">
    <breakpoints of="fcs/ap-heading-error">-6.2831853 -3.1415927 -3.1415926 3.1415926 3.1415927 6.2831853</breakpoints>
    <values>0 3.1415927 -3.1415926 3.1415926 -3.1415927 0</values>
  </table>
  <table name="ap-bank-from-heading" sampling="step" unit="rad"><input>fcs/ap-heading-wrap</input><breakpoints of="velocity/true-airspeed" unit="kt">30 50</breakpoints><values>0 1</values></table>
  <limiter name="ap-bank-limit" sampling="step" unit="rad"><input>fcs/ap-bank-from-heading</input><min unit="deg">-20</min><max unit="deg">20</max></limiter>
  <product name="ap-roll-heading" sampling="step" unit="rad"><input>fcs/ap-bank-limit</input><input>autopilot/heading-hold</input></product>
  <table name="ap-heading-for-pedal" sampling="step" unit="rad"><input>fcs/ap-heading-wrap</input><breakpoints of="velocity/true-airspeed" unit="kt">30 50</breakpoints><values>1 0</values></table>
  <!-- Attitude hold: pitch error to longitudinal cyclic, 4 per rad (1 deg theta_1s per deg), integral
       0.6 per rad s, damping 2 per rad/s; roll error to lateral cyclic, 3 per rad (0.42 deg theta_1c per
       deg), integral 0.5, damping 1. Lower gains (a quarter of these) let a slow pitch-roll oscillation
       of 10-20 s grow at 100 kt. -->
  <sum name="ap-pitch-command" sampling="step" unit="rad"><input>autopilot/pitch</input><input>fcs/ap-pitch-airspeed</input><input>fcs/ap-pitch-hover</input></sum>
  <sum name="ap-pitch-error" sampling="step" unit="rad"><input>fcs/ap-pitch-command</input><input weight="-1">attitude/pitch</input></sum>
  <pid name="ap-pitch" sampling="step" unit="">
    <input>fcs/ap-pitch-error</input>
    <kp>4.0</kp><ki>0.6</ki><kd>2.0</kd>
    <measurement>attitude/pitch</measurement>
    <derivative_filter unit="s">0.1</derivative_filter>
    <min>-0.5</min><max>0.5</max>
    <reset>fcs/ap-attitude-off</reset>
  </pid>
  <product name="ap-longitudinal" sampling="step" unit=""><input>fcs/ap-pitch</input><input>autopilot/attitude-hold</input></product>
  <sum name="ap-roll-command" sampling="step" unit="rad"><input>autopilot/roll</input><input>fcs/ap-roll-hover</input><input>fcs/ap-roll-heading</input></sum>
  <sum name="ap-roll-error" sampling="step" unit="rad"><input>fcs/ap-roll-command</input><input weight="-1">attitude/roll</input></sum>
  <pid name="ap-roll" sampling="step" unit="">
    <input>fcs/ap-roll-error</input>
    <kp>3.0</kp><ki>0.5</ki><kd>1.0</kd>
    <measurement>attitude/roll</measurement>
    <derivative_filter unit="s">0.1</derivative_filter>
    <min>-0.5</min><max>0.5</max>
    <reset>fcs/ap-attitude-off</reset>
  </pid>
  <product name="ap-lateral" sampling="step" unit=""><input>fcs/ap-roll</input><input>autopilot/attitude-hold</input></product>
  <!-- Heading hold by pedal (low speed): 1.5 per rad (0.4 deg of tail-rotor pitch per deg), integral
       0.3, with yaw-rate damping 0.5 per rad/s. -->
  <pid name="ap-yaw" sampling="step" unit="">
    <input>fcs/ap-heading-for-pedal</input>
    <kp>1.5</kp><ki>0.3</ki>
    <min>-0.5</min><max>0.5</max>
    <reset>fcs/ap-heading-off</reset>
  </pid>
  <gain name="ap-yaw-damper" sampling="step" unit=""><input>rates/r</input><gain>-0.5</gain></gain>
  <sum name="ap-yaw-out" sampling="step" unit=""><input>fcs/ap-yaw</input><input>fcs/ap-yaw-damper</input></sum>
  <product name="ap-pedal-heading" sampling="step" unit=""><input>fcs/ap-yaw-out</input><input>autopilot/heading-hold</input></product>
  <!-- Turn coordination: sideslip to autopilot/sideslip by pedal, 1.5 per rad, integral 0.5 (sideslip
       from the right, beta > 0, is cured by right pedal). -->
  <sum name="ap-beta-error" sampling="step" unit="rad"><input>aero/beta</input><input weight="-1">autopilot/sideslip</input></sum>
  <pid name="ap-beta" sampling="step" unit="">
    <input>fcs/ap-beta-error</input>
    <kp>1.5</kp><ki>0.5</ki>
    <min>-0.5</min><max>0.5</max>
    <reset>fcs/ap-beta-off</reset>
  </pid>
  <product name="ap-pedal-beta" sampling="step" unit=""><input>fcs/ap-beta</input><input>autopilot/turn-coordination</input></product>
  <!-- Height and climb-rate hold by collective: the height error commands 0.15 m/s per m of climb, at
       most 1000 ft/min; the climb-rate error drives the collective, 0.03 per m/s (0.5 deg theta_0 per
       m/s), integral 0.01 per m. -->
  <sum name="ap-altitude-error" sampling="step" unit="m"><input>autopilot/altitude</input><input weight="-1">position/height</input></sum>
  <gain name="ap-climb-from-altitude" sampling="step" unit="m/s"><input>fcs/ap-altitude-error</input><gain>0.15</gain></gain>
  <limiter name="ap-climb-limit" sampling="step" unit="m/s"><input>fcs/ap-climb-from-altitude</input><min unit="ft/min">-1000</min><max unit="ft/min">1000</max></limiter>
  <product name="ap-climb-a" sampling="step" unit="m/s"><input>fcs/ap-climb-limit</input><input>autopilot/altitude-hold</input></product>
  <product name="ap-climb-s" sampling="step" unit="m/s"><input>autopilot/vertical-speed</input><input>autopilot/vertical-speed-hold</input></product>
  <sum name="ap-climb-command" sampling="step" unit="m/s"><input>fcs/ap-climb-a</input><input>fcs/ap-climb-s</input></sum>
  <sum name="ap-climb-error" sampling="step" unit="m/s"><input>fcs/ap-climb-command</input><input weight="-1">velocity/climb-rate</input></sum>
  <pid name="ap-vertical" sampling="step" unit="">
    <input>fcs/ap-climb-error</input>
    <kp>0.03</kp><ki>0.01</ki>
    <min>-0.3</min><max>0.3</max>
    <reset>fcs/ap-vertical-off</reset>
  </pid>
  <product name="ap-collective" sampling="step" unit=""><input>fcs/ap-vertical</input><input>fcs/ap-vertical-engage</input></product>
  <!-- The commands the rigging reads: the pilot's controls plus the SAS and hold-loop outputs. -->
  <sum name="collective-command" unit=""><input>controls/collective</input><input>fcs/ap-collective</input></sum>
  <sum name="longitudinal-command" unit=""><input>controls/longitudinal</input><input>fcs/sas-longitudinal</input><input>fcs/ap-longitudinal</input></sum>
  <sum name="lateral-command" unit=""><input>controls/lateral</input><input>fcs/sas-lateral</input><input>fcs/ap-lateral</input></sum>
  <sum name="pedal-command" unit=""><input>controls/pedal</input><input>fcs/sas-pedal</input><input>fcs/ap-pedal-heading</input><input>fcs/ap-pedal-beta</input></sum>
  <!-- Control rigging (GenHel: NASA CR-166309 and TM-85890, as TM-88360 lists it). The pilot's controls
       in inches of travel, clamped at the stops: x_c = 10 in (collective - 0.5) (the collective's travel
       in inches is not in the data: 10 in is assumed, and the mixing is measured from mid travel),
       x_b = 5 in longitudinal, x_a = 5 in lateral, x_p = 2.69 in pedal. -->
  <table name="stick-collective" unit="in"><breakpoints of="fcs/collective-command">0 1</breakpoints><values>-5 5</values></table>
  <table name="stick-longitudinal" unit="in"><breakpoints of="fcs/longitudinal-command">-1 1</breakpoints><values>-5 5</values></table>
  <table name="stick-lateral" unit="in"><breakpoints of="fcs/lateral-command">-1 1</breakpoints><values>-5 5</values></table>
  <table name="stick-pedal" unit="in"><breakpoints of="fcs/pedal-command">-1 1</breakpoints><values>-2.69 2.69</values></table>
  <!-- Mechanical mixing, inch per inch: x_p' = x_p - 0.289 x_c, x_b' = x_b - 0.164 x_c - 0.575 x_p,
       x_a' = x_a - 0.16 x_c. -->
  <sum name="mixed-pedal" unit="in">
    <input>fcs/stick-pedal</input>
    <input weight="-0.289">fcs/stick-collective</input>
  </sum>
  <sum name="mixed-longitudinal" unit="in">
    <input>fcs/stick-longitudinal</input>
    <input weight="-0.164">fcs/stick-collective</input>
    <input weight="-0.575">fcs/stick-pedal</input>
  </sum>
  <sum name="mixed-lateral" unit="in">
    <input>fcs/stick-lateral</input>
    <input weight="-0.16">fcs/stick-collective</input>
  </sum>
  <!-- Blade angles, which the rotors read (rad). Each map is a straight line; a table of two points
       writes it in the data's units. The ends of the cyclic and pedal lines, at +-10 in, lie beyond what
       the mixed signals can reach (|x_b'| <= 7.37 in, |x_a'| <= 5.8 in, |x_p'| <= 4.14 in), so they never
       clamp.
       theta_0 = 9.9 deg + 16 deg x collective: collective pitch at the blade cuff. -->
  <table name="main-rotor-collective" unit="deg"><breakpoints of="fcs/collective-command">0 1</breakpoints><values>9.9 25.9</values></table>
  <!-- theta_1s = -2.1 deg + 2.88 deg/in x_b': positive tilts the disc aft (aft stick). MScSim's range is
       12.3 deg one way and 16.5 deg the other, 28.8 deg = 10 in x 2.88 deg/in, centred 2.1 deg off; the
       larger part is taken as the forward one (-16.5 deg full forward ... +12.3 deg full aft), as a
       helicopter is rigged for its top speed. The other reading, 2.1 deg aft at mid stick, puts the
       hover trim 17 % of travel forward of the flight test (aircraft/uh60/README.md). -->
  <table name="main-rotor-cyclic-longitudinal" unit="deg"><breakpoints of="fcs/mixed-longitudinal" unit="in">-10 10</breakpoints><values>-30.9 26.7</values></table>
  <!-- theta_1c = -1.60 deg/in x_a': right stick gives a negative theta_1c, which tilts this
       counter-clockwise rotor's disc to the right. -->
  <table name="main-rotor-cyclic-lateral" unit="deg"><breakpoints of="fcs/mixed-lateral" unit="in">-10 10</breakpoints><values>16 -16</values></table>
  <!-- theta_TR = 15 deg - 5.54 deg/in x_p' at the tail rotor's blade root: right pedal lowers it (less
       anti-torque thrust, nose right). -->
  <table name="tail-rotor-collective" unit="deg"><breakpoints of="fcs/mixed-pedal" unit="in">-10 10</breakpoints><values>70.4 -40.4</values></table>
  <!-- The stabilator, trailing edge down positive (a positive incidence), as the flight test flew it
       against true airspeed (TM-88360; its near-hover point, flown at 3-15 KCAS, put at 0 kt), held at
       the ends. Near hover the schedule asks for more than the stabilator's travel (44.5 and 40.5 deg
       against +35 deg down): the limiter holds it there, up to 55.8 kt. -->
  <table name="stabilator-schedule" unit="deg">
    <breakpoints of="velocity/true-airspeed" unit="kt">0 50 72 96 118 140 163</breakpoints>
    <values>44.5 40.5 19.6 7.9 5.6 6.7 4.5</values>
  </table>
  <switch name="stabilator-command" unit="deg">
    <condition signal="controls/stabilator-manual-mode" test="gt" value="0.5"/>
    <then>controls/stabilator-manual</then>
    <else>fcs/stabilator-schedule</else>
  </switch>
  <!-- Travel: up -30 deg, down +35 deg (UH-60 operator's manual, via MScSim). -->
  <limiter name="stabilator-travel" output="fcs/stabilator" unit="deg"><input>fcs/stabilator-command</input><min>-30</min><max>35</max></limiter>

  <!-- The drivetrain: one shaft at the main rotor's speed, counter-clockwise seen from above (its spin
       vector up). Its inertia is the transmission's and the tail drive's, referred to the main rotor:
       500 kg m2 is engineering judgement (the data give none); the blades' own polar inertia comes with
       the rotor, and the engines' power turbines are left out, being behind their freewheels. -->
  <shaft name="rotor" rotation="clockwise">
    <direction>0 0 -1</direction>
    <inertia unit="kg*m2">500</inertia>
    <initial_rpm>258</initial_rpm>
  </shaft>
  <!-- Governor: holds 100 % (258 rpm, uh60-checks.md). Gains are engineering judgement: 0.25 of the
       demand per rad/s of droop, integral 0.12 per rad. -->
  <governor name="governor" shaft="rotor">
    <reference_rpm>258</reference_rpm>
    <proportional unit="s/rad">0.25</proportional>
    <integral unit="1/rad">0.12</integral>
    <initial_demand>0.6</initial_demand>
  </governor>
  <!-- Two T700-GE-700, 1163 kW each at sea level (uh60-data.md, Jane's), SFC 294.41 g/(kW h) at
       intermediate power. The lapse and the 0.5 s spool time are the component's stated defaults. -->
  <turboshaft name="engine-1" shaft="rotor" demand="propulsion/governor/demand" failed="controls/engine-1-failed">
    <rated_power unit="kW">1163</rated_power>
    <specific_fuel_consumption unit="g/kW*h">294.41</specific_fuel_consumption>
  </turboshaft>
  <turboshaft name="engine-2" shaft="rotor" demand="propulsion/governor/demand" failed="controls/engine-2-failed">
    <rated_power unit="kW">1163</rated_power>
    <specific_fuel_consumption unit="g/kW*h">294.41</specific_fuel_consumption>
  </turboshaft>
  <!-- Accessories: about 66 hp (uh60-flight-test.md). -->
  <shaft_load name="accessories" shaft="rotor">
    <power unit="hp">66</power>
  </shaft_load>
  <!-- Main rotor (GenHel, NASA CR-166309, via uh60-data.md). Profile drag 0.010, the top of
       uh60-checks.md's 0.008-0.010 (the source's 0.001 is not used). The twist is the straight line
       fitted to the data's twist table by least squares weighted by (r/R)^2, the span's weight in the
       thrust: -14.6 deg from root to tip, zero at r/R = 0.12, the cuff where the collective is
       measured (-9.2 deg at 0.75 R; the table has -9.65). -->
  <main_rotor name="main-rotor" shaft="rotor" rotation="counterclockwise"
              collective="fcs/main-rotor-collective" cyclic_lateral="fcs/main-rotor-cyclic-lateral"
              cyclic_longitudinal="fcs/main-rotor-cyclic-longitudinal">
    <hub unit="m">0 0 -1.62</hub>
    <shaft_inclination unit="deg">3</shaft_inclination>
    <blades>4</blades>
    <radius unit="m">8.18</radius>
    <chord unit="m">0.53</chord>
    <hinge_offset unit="m">0.38</hinge_offset>
    <blade_mass unit="kg">116.5</blade_mass>
    <blade_first_moment unit="kg*m">385.66</blade_first_moment>
    <blade_inertia unit="kg*m2">2050.81</blade_inertia>
    <lift_slope unit="1/rad">5.73</lift_slope>
    <tip_loss>0.97</tip_loss>
    <profile_drag>0.010</profile_drag>
    <twist unit="deg">-14.6</twist>
    <twist_reference>0.12</twist_reference>
    <nominal_rpm>258</nominal_rpm>
    <hub_inertia unit="kg*m2">500</hub_inertia>
  </main_rotor>
  <!-- Tail rotor (uh60-data.md): canted 20 deg from the vertical, so its axes are rolled 70 deg and its
       thrust points right and up. 1191 rpm at 100 % main-rotor speed: gear ratio 124.62/27.0. Its
       blades are taken as uniform rods of the source's 5.0 kg (no inertia is given), its twist -18 deg
       from the root, where the rigging gives its pitch. It turns with its top blade going aft
       (counter-clockwise seen from its thrust side): engineering judgement, the data do not say. Its
       inflow is solved at each evaluation: its dynamic time constant, under 5 ms at 150 kt, would be
       the step's limit. -->
  <tail_rotor name="tail-rotor" shaft="rotor" rotation="counterclockwise" collective="fcs/tail-rotor-collective"
              inflow="quasi-steady">
    <hub unit="m">-9.92 0.35 -1.87</hub>
    <cant unit="deg">70</cant>
    <gear_ratio>4.61556</gear_ratio>
    <blades>4</blades>
    <radius unit="m">1.675</radius>
    <chord unit="m">0.25</chord>
    <blade_mass unit="kg">5.0</blade_mass>
    <lift_slope unit="1/rad">5.73</lift_slope>
    <tip_loss>0.92</tip_loss>
    <profile_drag>0.010</profile_drag>
    <twist unit="deg">-18</twist>
    <nominal_rpm>1190</nominal_rpm>
  </tail_rotor>
  <!-- The main rotor's wash on the fuselage: GenHel's EKZWF (uh60-data.md) of the wake skew χ and the
       longitudinal flapping (its A1F, taken as the disc's aft tilt), times the rotor's induced velocity,
       blowing down body z. GenHel's EKXWF is left out: the data do not say which way its longitudinal
       part points. -->
  <table name="fuselage-wash-factor">
    <breakpoints of="rotor/main-rotor/wake-skew" unit="deg">0 10 20 30 40 50 60 70 80 90 100</breakpoints>
    <breakpoints of="rotor/main-rotor/flapping-aft" unit="deg">-6 0 6</breakpoints>
    <values>
      1.110 1.120 1.150
      1.090 1.120 1.150
      1.080 1.120 1.150
      1.065 1.120 1.150
      1.050 1.120 1.160
      1.040 1.120 1.170
      1.020 1.120 1.180
      1.010 1.120 1.220
      1.000 1.110 1.160
      0.880 0.960 0.980
      0.600 0.600 0.600
    </values>
  </table>
  <product name="fuselage-wash" unit="m/s"><input>fcs/fuselage-wash-factor</input><input>rotor/main-rotor/induced-velocity</input></product>
  <!-- The wash on the stabilator, from the wake's geometry (engineering judgement; the data give no
       table): the stabilator lies 9.12 m behind the shaft, 1.80 m below the hub, just outside the disc
       (R = 8.18 m) in hover. The wake, skewed aft by χ, covers it once 1.80 m·tan χ > 9.12 − 8.18 m, that
       is from χ ≈ 28°; the edge is spread over 22-32°. Inside, the wash is the contracting wake's
       1 + z/√(R² + z²) = 1.2 times the induced velocity at that depth. -->
  <table name="stabilator-wash-factor">
    <breakpoints of="rotor/main-rotor/wake-skew" unit="deg">0 22 32 90</breakpoints>
    <values>0 0 1.2 1.2</values>
  </table>
  <product name="stabilator-wash" unit="m/s"><input>fcs/stabilator-wash-factor</input><input>rotor/main-rotor/induced-velocity</input></product>

  <!-- Fuselage: GenHel's D/q, L/q, M/q of alpha_WF and their sideslip increments, and Y/q, R/q, N/q of
       sideslip (NASA CR-166309, via MScSim), in ft2 and ft3, times 0.3048^2 and 0.3048^3 exactly: with an
       area of 1 m2 and a length of 1 m each coefficient is the table's value in m2 or m3. GenHel's psi_WF is
       the fuselage's yaw relative to the wind, -beta: the sideslip tables are mirrored onto beta, so the
       side force opposes the sideslip (wind from the right pushes left) and the bare fuselage is unstable
       in yaw (C_n falls with beta). Lift up and pitching moment nose up as GenHel's. The rotor-wash
       factors EKXWF, EKZWF are left out (README). -->
  <fuselage name="fuselage">
    <area unit="m2">1</area>
    <length unit="m">1</length>
    <!-- SL 8.78 m, WL 5.94 m (MScSim's XML has x = +0.11, a sign slip: README) -->
    <aero_center unit="m">-0.11 0 0.44</aero_center>
    <local_wind z="fcs/fuselage-wash"/>
    <drag>
      <!-- dqfmp: GenHel ft2 x 0.09290304 -->
      <table>
        <breakpoints of="alpha" unit="deg">-180 -90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90 180</breakpoints>
        <values>2.7870912 13.935456 13.4709408 12.35610432 10.59094656 8.17546752 5.66708544 4.1806368 3.4912962432 2.9431683072 2.5529755392 2.3281501824 2.1906536832 2.1906536832 2.3300082432 2.5622658432 2.9060070912 3.3983932032 4.0022629632 4.7454872832 6.13160064 7.80385536 10.2193344 12.26320128 13.4709408 13.935456 2.7870912</values>
      </table>
      <!-- ddqfmp: GenHel ft2 x 0.09290304, of beta = -psi_WF -->
      <table>
        <breakpoints of="beta" unit="deg">-90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90</breakpoints>
        <values>15.83996832 15.74706528 15.28255008 13.14578016 10.54449504 7.10708256 3.57676704 2.60128512 1.514319552 0.83612736 0.37161216 0.09290304 0 0.09290304 0.37161216 0.83612736 1.514319552 2.60128512 3.57676704 7.10708256 10.54449504 13.14578016 15.28255008 15.74706528 15.83996832</values>
      </table>
    </drag>
    <side>
      <!-- yqfmp: GenHel ft2 x 0.09290304, of beta = -psi_WF -->
      <table>
        <breakpoints of="beta" unit="deg">-90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90</breakpoints>
        <values>3.43741248 5.94579456 7.80385536 9.290304 9.56901312 8.54707968 6.68901888 6.0386976 4.645152 3.2516064 2.13676992 1.02193344 0 -1.02193344 -2.13676992 -3.2516064 -4.645152 -6.0386976 -6.68901888 -8.54707968 -9.56901312 -9.290304 -7.80385536 -5.94579456 -3.43741248</values>
      </table>
    </side>
    <lift>
      <!-- lqfmp: GenHel ft2 x 0.09290304 -->
      <table>
        <breakpoints of="alpha" unit="deg">-180 -90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90 180</breakpoints>
        <values>0 -2.22967296 -5.01676416 -6.68901888 -7.52514624 -7.8967584 -7.71095232 -6.5032128 -4.83095808 -3.2516064 -2.322576 -1.20773952 -0.4645152 0.09290304 0.9290304 1.8580608 2.322576 2.7870912 3.15870336 3.43741248 3.99483072 4.45934592 4.645152 4.45934592 3.62321856 2.04386688 0</values>
      </table>
      <!-- dlqfmp: GenHel ft2 x 0.09290304, of beta = -psi_WF -->
      <table>
        <breakpoints of="beta" unit="deg">-30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30</breakpoints>
        <values>2.7870912 2.04386688 1.3935456 0.9290304 0.4645152 0.18580608 0 0.18580608 0.27870912 0.65032128 1.11483648 1.8580608 2.7870912</values>
      </table>
    </lift>
    <roll>
      <!-- rqfmp: GenHel ft3 x 0.028316846592, of beta = -psi_WF -->
      <table>
        <breakpoints of="beta" unit="deg">-90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90</breakpoints>
        <values>-2.8316846592 -2.8316846592 -2.8316846592 -2.860001505792 -2.916635198976 -3.001585738752 -3.11485312512 -3.39802159104 -2.1237634944 -0.84950539776 0 0 0 0 0 0.84950539776 2.1237634944 3.39802159104 3.11485312512 3.001585738752 2.916635198976 2.860001505792 2.8316846592 2.8316846592 2.8316846592</values>
      </table>
    </roll>
    <pitch>
      <!-- mqfmp: GenHel ft3 x 0.028316846592 -->
      <table>
        <breakpoints of="alpha" unit="deg">-180 -90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90 180</breakpoints>
        <values>0 -5.6633693184 -13.30891789824 -18.26436605184 -20.67129801216 -21.52080340992 -21.52080340992 -20.95446647808 -19.8217926144 -17.83961335296 -14.72476022784 -10.76040170496 -6.51287471616 -2.54851619328 0.28316846592 2.8316846592 8.21188551168 12.7425809664 16.9901079552 21.237634944 22.93664573952 23.3613984384 22.08714034176 18.4059502848 13.30891789824 5.6633693184 0</values>
      </table>
      <!-- dmqfmp: GenHel ft3 x 0.028316846592, of beta = -psi_WF -->
      <table>
        <breakpoints of="beta" unit="deg">-30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30</breakpoints>
        <values>5.09703238656 3.68119005696 2.54851619328 1.4158423296 0.56633693184 0.28316846592 0 0.28316846592 0.56633693184 1.4158423296 2.54851619328 3.68119005696 5.09703238656</values>
      </table>
    </pitch>
    <yaw>
      <!-- nqfmp: GenHel ft3 x 0.028316846592, of beta = -psi_WF -->
      <table>
        <breakpoints of="beta" unit="deg">-90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90</breakpoints>
        <values>-11.89307556864 -9.06139090944 -6.22970625024 -3.539605824 -0.84950539776 1.670693948928 3.96435852288 5.38020085248 6.79604318208 6.22970625024 5.09703238656 2.8316846592 0 -2.8316846592 -5.09703238656 -6.22970625024 -6.79604318208 -5.38020085248 -3.96435852288 1.13267386368 4.53069545472 7.334063267328 9.401193068544 11.100203864064 12.45941250048</values>
      </table>
    </yaw>
  </fuselage>
  <!-- Stabilator (NASA CR-166309 via MScSim): 4.18 m2 at SL 17.79 m, WL 6.20 m. MScSim's cx and cz act
       along the same aerodynamic axes as Kestrel's drag and lift (cx aft along the air, cz up), so they
       are C_D and C_L as they stand. Its incidence is fcs/stabilator. -->
  <stabilizer name="stabilator" type="horizontal">
    <area unit="m2">4.18</area>
    <aero_center unit="m">-9.12 0 0.18</aero_center>
    <incidence signal="fcs/stabilator"/>
    <local_wind z="fcs/stabilator-wash"/>
    <drag>
      <table>
        <breakpoints of="alpha" unit="deg">-180 -150 -120 -90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90 120 150 180</breakpoints>
        <values>0.01 0.43 0.888 1.2 1.161 1.05 0.888 0.702 0.531 0.43 0.37 0.36 0.19 0.04 0.022 0.01 0.022 0.04 0.19 0.36 0.37 0.43 0.531 0.702 0.888 1.05 1.161 1.2 0.888 0.43 0.01</values>
      </table>
    </drag>
    <lift>
      <table>
        <breakpoints of="alpha" unit="deg">-180 -150 -120 -90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90 120 150 180</breakpoints>
        <values>0 0.745 0.757 0 -0.294 -0.558 -0.745 -0.847 -0.847 -0.745 -0.795 -0.95 -1.03 -0.71 -0.356 0 0.356 0.71 1.03 0.95 0.795 0.745 0.847 0.847 0.745 0.558 0.294 0 -0.757 -0.745 0</values>
      </table>
    </lift>
  </stabilizer>
  <!-- Fin (NASA CR-166309 via MScSim): 3.0 m2 at SL 17.65 m, WL 6.93 m. MScSim's cx and cy of its local
       sideslip are C_D and C_Y: C_Y falls with beta (wind from the right pushes the tail left). The side
       force is the documentation's table (mscsim-docs), the mirror of MScSim's XML: +0.06 at beta = 0, to
       the right, as the fin's camber is meant to unload the tail rotor in forward flight (README). Its cy
       lists -90 deg twice, both 0: the duplicate is dropped. The tail rotor's blockage is left out. -->
  <stabilizer name="fin" type="vertical">
    <area unit="m2">3.0</area>
    <aero_center unit="m">-8.98 0 -0.55</aero_center>
    <drag>
      <table>
        <breakpoints of="beta" unit="deg">-90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90</breakpoints>
        <values>1.08 1.02 0.966 0.875 0.75 0.58 0.355 0.248 0.162 0.092 0.044 0.021 0.018 0.033 0.066 0.118 0.174 0.265 0.36 0.575 0.745 0.875 0.965 1.025 1.1</values>
      </table>
    </drag>
    <side>
      <table>
        <breakpoints of="beta" unit="deg">-90 -80 -70 -60 -50 -40 -30 -25 -20 -15 -10 -5 0 5 10 15 20 25 30 40 50 60 70 80 90</breakpoints>
        <values>0 0.12 0.28 0.46 0.66 0.88 1 1 0.93 0.73 0.5 0.28 0.06 -0.16 -0.38 -0.61 -0.82 -0.89 -0.89 -0.8 -0.63 -0.48 -0.32 -0.17 0</values>
      </table>
    </side>
  </stabilizer>
  <!-- Landing gear (MScSim): two braked main wheels and a castering tail wheel. Friction as the C172's:
       MScSim's mu_s 0.95, mu_k 0.75, mu_roll 0.02 on concrete_dry's 0.90, 0.75, 0.0135. -->
  <wheel name="left-main" brake="controls/brake-left">
    <attachment unit="m">1.09 -1.4 0</attachment>
    <unloaded unit="m">1.09 -1.4 1.76</unloaded>
    <stiffness unit="N/m">2.6e5</stiffness>
    <damping unit="N*s/m">1.0e4</damping>
    <friction_factor>1.05</friction_factor>
    <rolling_factor>1.48</rolling_factor>
  </wheel>
  <wheel name="right-main" brake="controls/brake-right">
    <attachment unit="m">1.09 1.4 0</attachment>
    <unloaded unit="m">1.09 1.4 1.76</unloaded>
    <stiffness unit="N/m">2.6e5</stiffness>
    <damping unit="N*s/m">1.0e4</damping>
    <friction_factor>1.05</friction_factor>
    <rolling_factor>1.48</rolling_factor>
  </wheel>
  <wheel name="tail">
    <attachment unit="m">-7.81 0 0</attachment>
    <unloaded unit="m">-7.81 0 1.76</unloaded>
    <stiffness unit="N/m">8.0e4</stiffness>
    <damping unit="N*s/m">8.0e3</damping>
    <friction_factor>1.05</friction_factor>
    <rolling_factor>1.48</rolling_factor>
    <caster/>
  </wheel>
  </components>
</aircraft>
