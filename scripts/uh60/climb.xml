<?xml version="1.0"?>
<!-- UH-60A steady climb at 1000 ft/min and 70 kt from 1000 ft (sea level, standard day), on the hold
     loops. Trimmed level at 70 kt heading north; at 0 s attitude hold (at the trimmed attitude), heading
     hold (north), airspeed hold (70 kt), turn coordination and height hold (1000 ft) are engaged. At 5 s
     the height hold hands over to the vertical-speed hold, whose reference ramps 0 -> 1000 ft/min over
     5 s; the climb is held to 60 s.
     Pass criteria (tests/unit/uh60_manoeuvre_test.cpp): over the 30 s window 25 ... 55 s the climb rate
     stays within 1000 +- 100 ft/min; throughout, the airspeed stays within 70 +- 5 kt; no aircraft limit
     is exceeded. -->
<script name="UH-60A 1000 ft/min climb at 70 kt">
  <aircraft file="../../aircraft/uh60/uh60.xml"/>
  <initial>
    <height unit="ft">1000</height>
    <state name="propulsion/engine-1/power" unit="kW">300</state>
    <state name="propulsion/engine-2/power" unit="kW">300</state>
    <state name="rotor/main-rotor/induced-velocity" unit="m/s">5</state>
  </initial>
  <trim mode="level" airspeed="70 kt" height="1000 ft" heading="0 deg" unknowns="attitude" max_iterations="400">
    <control signal="controls/collective" min="0" max="1" initial="0.37"/>
    <control signal="controls/longitudinal" min="-1" max="1" initial="0.15"/>
    <control signal="controls/lateral" min="-1" max="1" initial="-0.24"/>
    <control signal="controls/pedal" min="-1" max="1" initial="-0.22"/>
  </trim>
  <run step="0.01 s" end="60 s"/>
  <event time="0 s">
    <set signal="autopilot/pitch" from="attitude/pitch"/><set signal="autopilot/roll" from="attitude/roll"/>
    <set signal="autopilot/heading" value="0 deg"/><set signal="autopilot/airspeed" value="70 kt"/>
    <set signal="autopilot/altitude" value="1000 ft"/><set signal="autopilot/vertical-speed" value="0 ft/min"/>
    <set signal="autopilot/attitude-hold" value="1"/><set signal="autopilot/heading-hold" value="1"/>
    <set signal="autopilot/airspeed-hold" value="1"/><set signal="autopilot/turn-coordination" value="1"/>
    <set signal="autopilot/altitude-hold" value="1"/>
  </event>
  <event time="5 s">
    <set signal="autopilot/altitude-hold" value="0"/><set signal="autopilot/vertical-speed-hold" value="1"/>
    <ramp signal="autopilot/vertical-speed" to="1000 ft/min" duration="5 s"/>
  </event>
  <output file="uh60_climb.csv" rate="10 Hz">
    <column signal="time" unit="s" header="t"/>
    <column signal="velocity/true-airspeed" unit="kt" header="ktas"/>
    <column signal="velocity/climb-rate" unit="ft/min" header="climb_fpm"/>
    <column signal="position/height" unit="ft" header="h_ft"/>
    <column signal="attitude/pitch" unit="deg" header="pitch"/>
    <column signal="attitude/roll" unit="deg" header="roll"/>
    <column signal="attitude/yaw" unit="deg" header="yaw"/>
    <column signal="aero/beta" unit="deg" header="beta"/>
    <column signal="fcs/ap-collective" header="ap_coll"/>
    <column signal="propulsion/rotor/rpm" unit="rpm" header="rpm"/>
  </output>
</script>
