<?xml version="1.0"?>
<!-- UH-60A acceleration from the hover to 100 kt and deceleration back to the hover, out of ground
     effect at 500 ft (sea level, standard day), flown on the hold loops with events on their references
     (no pilot input after the trim). Trimmed in the hover at 500 ft heading north; at 0 s attitude hold
     (at the trimmed hover attitude), heading hold (north), height hold (500 ft) and airspeed hold (0 kt)
     are engaged. From 5 s the airspeed reference ramps 0 -> 90 kt over 36 s, then 90 -> 100 kt over 20 s
     (the slower last part keeps the airspeed hold's integral from overshooting), while the pitch and roll
     references ramp from the hover's trimmed attitude to the 100 kt one (scripts/uh60/cruise_hold.xml).
     Turn coordination is engaged above 40 kt (the sideslip means nothing in the hover) and disengaged
     again below 35 kt on the way back. From 80 s the references ramp back to the hover's over 50 s.
     Below 10 kt the airspeed hold hands over to the hover position hold: the true airspeed is a
     magnitude, so the airspeed hold cannot hold 0 kt (once the aircraft drifts backwards, more nose-up
     makes it faster, and it ran away to 30 kt backwards when left on). The hover is held to 170 s.
     Pass criteria (tests/unit/uh60_manoeuvre_test.cpp): the peak true airspeed lies within 100 +- 3 kt,
     the airspeed is below 5 kt over the last 30 s (140 ... 170 s), the height stays within +-50 ft of
     500 ft throughout, and no aircraft limit is exceeded (the run completes to 170 s). -->
<script name="UH-60A hover - 100 kt - hover">
  <aircraft file="../../aircraft/uh60/uh60.xml"/>
  <initial>
    <height unit="ft">500</height>
    <state name="propulsion/engine-1/power" unit="kW">600</state>
    <state name="propulsion/engine-2/power" unit="kW">600</state>
    <state name="rotor/main-rotor/induced-velocity" unit="m/s">12</state>
  </initial>
  <trim mode="level" airspeed="0 kt" height="500 ft" heading="0 deg" unknowns="attitude" max_iterations="400">
    <control signal="controls/collective" min="0" max="1" initial="0.6"/>
    <control signal="controls/longitudinal" min="-1" max="1" initial="0"/>
    <control signal="controls/lateral" min="-1" max="1" initial="0.05"/>
    <control signal="controls/pedal" min="-1" max="1" initial="0.02"/>
  </trim>
  <run step="0.01 s" end="170 s"/>
  <event time="0 s">
    <set signal="autopilot/pitch" value="2.0372 deg"/><set signal="autopilot/roll" value="-2.3278 deg"/>
    <set signal="autopilot/heading" value="0 deg"/><set signal="autopilot/altitude" value="500 ft"/>
    <set signal="autopilot/airspeed" value="0 kt"/>
    <set signal="autopilot/attitude-hold" value="1"/><set signal="autopilot/heading-hold" value="1"/>
    <set signal="autopilot/altitude-hold" value="1"/><set signal="autopilot/airspeed-hold" value="1"/>
  </event>
  <event time="5 s">
    <ramp signal="autopilot/airspeed" to="90 kt" duration="36 s"/>
    <ramp signal="autopilot/pitch" to="-2.1773 deg" duration="36 s"/>
    <ramp signal="autopilot/roll" to="-0.8828 deg" duration="36 s"/>
  </event>
  <event time="41 s"><ramp signal="autopilot/airspeed" to="100 kt" duration="20 s"/></event>
  <event name="coordinate" when="velocity/true-airspeed > 40 kt"><set signal="autopilot/turn-coordination" value="1"/></event>
  <event time="80 s">
    <ramp signal="autopilot/airspeed" to="0 kt" duration="50 s"/>
    <ramp signal="autopilot/pitch" to="2.0372 deg" duration="50 s"/>
    <ramp signal="autopilot/roll" to="-2.3278 deg" duration="50 s"/>
  </event>
  <event name="uncoordinate" when="time > 80 s and velocity/true-airspeed &lt; 35 kt"><set signal="autopilot/turn-coordination" value="0"/></event>
  <event name="hover" when="time > 80 s and velocity/true-airspeed &lt; 10 kt">
    <set signal="autopilot/airspeed-hold" value="0"/><set signal="autopilot/hover-hold" value="1"/>
  </event>
  <output file="uh60_accel_decel.csv" rate="10 Hz">
    <column signal="time" unit="s" header="t"/>
    <column signal="velocity/true-airspeed" unit="kt" header="ktas"/>
    <column signal="position/height" unit="ft" header="h_ft"/>
    <column signal="attitude/pitch" unit="deg" header="pitch"/>
    <column signal="attitude/roll" unit="deg" header="roll"/>
    <column signal="attitude/yaw" unit="deg" header="yaw"/>
    <column signal="aero/beta" unit="deg" header="beta"/>
    <column signal="fcs/collective-command" header="coll"/>
    <column signal="fcs/ap-collective" header="ap_coll"/>
    <column signal="fcs/ap-longitudinal" header="ap_lon"/>
    <column signal="propulsion/rotor/rpm" unit="rpm" header="rpm"/>
  </output>
</script>
