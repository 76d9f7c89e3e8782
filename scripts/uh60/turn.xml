<?xml version="1.0"?>
<!-- UH-60A coordinated level turn to the left, 25 deg of bank at 60 kt and 1000 ft (sea level,
     standard day), on the hold loops with events on their references. Trimmed level at 60 kt heading
     north; at 0 s attitude hold (at the trimmed attitude), airspeed hold (60 kt), height hold (1000 ft)
     and turn coordination (sideslip 0) are engaged. The heading hold stays off (its bank is limited to
     20 deg): at 5 s the roll reference ramps to 25 deg left over 3 s, is held to 40 s (about 315 deg of
     turn at 9 deg/s), then ramps back to the trimmed roll over 3 s; the run ends at 50 s.
     Why left: the same turn to the right diverges. A right bank drops the nose, the pitch hold runs
     into its +0.5 authority, the roll hold saturates at its -0.5 lateral authority without stopping the
     roll, and the aircraft rolls over (rotor tip on the ground at 21 s) with a 3 s roll-in at 20 or 25 deg and with an 8 s roll-in
     at 25 deg; a 15 s roll-in to 25 deg survives but overshoots to 32 deg.
     Pass criteria (tests/unit/uh60_manoeuvre_test.cpp): once the turn is established (10 ... 40 s) the
     sideslip stays within +-2 deg and the bank within 20 ... 30 deg left; throughout, the airspeed stays
     within 60 +- 5 kt and the height within 1000 +- 50 ft; the heading changes by at least 90 deg; no
     aircraft limit is exceeded (the run completes to 50 s). -->
<script name="UH-60A 60 kt coordinated turn">
  <aircraft file="../../aircraft/uh60/uh60.xml"/>
  <initial>
    <height unit="ft">1000</height>
    <state name="propulsion/engine-1/power" unit="kW">300</state>
    <state name="propulsion/engine-2/power" unit="kW">300</state>
    <state name="rotor/main-rotor/induced-velocity" unit="m/s">5</state>
  </initial>
  <trim mode="level" airspeed="60 kt" height="1000 ft" heading="0 deg" unknowns="attitude" max_iterations="400">
    <control signal="controls/collective" min="0" max="1" initial="0.38"/>
    <control signal="controls/longitudinal" min="-1" max="1" initial="0.15"/>
    <control signal="controls/lateral" min="-1" max="1" initial="-0.25"/>
    <control signal="controls/pedal" min="-1" max="1" initial="-0.25"/>
  </trim>
  <run step="0.01 s" end="50 s"/>
  <event time="0 s">
    <set signal="autopilot/pitch" from="attitude/pitch"/><set signal="autopilot/roll" from="attitude/roll"/>
    <set signal="autopilot/airspeed" value="60 kt"/><set signal="autopilot/altitude" value="1000 ft"/>
    <set signal="autopilot/sideslip" value="0 deg"/>
    <set signal="autopilot/attitude-hold" value="1"/><set signal="autopilot/airspeed-hold" value="1"/>
    <set signal="autopilot/altitude-hold" value="1"/><set signal="autopilot/turn-coordination" value="1"/>
  </event>
  <event time="5 s"><ramp signal="autopilot/roll" to="-25 deg" duration="3 s"/></event>
  <event time="40 s"><ramp signal="autopilot/roll" to="-0.9221 deg" duration="3 s"/></event>
  <output file="uh60_turn.csv" rate="10 Hz">
    <column signal="time" unit="s" header="t"/>
    <column signal="velocity/true-airspeed" unit="kt" header="ktas"/>
    <column signal="position/height" unit="ft" header="h_ft"/>
    <column signal="attitude/pitch" unit="deg" header="pitch"/>
    <column signal="attitude/roll" unit="deg" header="roll"/>
    <column signal="attitude/yaw" unit="deg" header="yaw"/>
    <column signal="aero/beta" unit="deg" header="beta"/>
    <column signal="fcs/ap-collective" header="ap_coll"/>
    <column signal="fcs/ap-pedal-beta" header="ap_ped"/>
    <column signal="fcs/ap-lateral" header="ap_lat"/>
    <column signal="fcs/lateral-command" header="lat_cmd"/>
    <column signal="fcs/ap-longitudinal" header="ap_lon"/>
    <column signal="rates/p" unit="deg/s" header="p"/>
    <column signal="propulsion/rotor/rpm" unit="rpm" header="rpm"/>
  </output>
</script>
