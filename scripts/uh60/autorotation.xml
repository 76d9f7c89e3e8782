<?xml version="1.0"?>
<!-- UH-60A entry into autorotation after a double engine failure: trimmed level at 100 kt true
     airspeed, 5250 ft (over sea-level ground: about 5250 ft above it), standard day, with the SAS and
     the forward-flight holds engaged at the trim (attitude, heading, turn coordination, airspeed,
     height: as scripts/uh60/cruise_hold.xml). Both engines fail at t = 5 s. After 1 s, the pilot's
     reaction time, the height hold is disengaged (it would pull collective and bleed the rotor) and the
     collective is lowered over 1.5 s to 0.1; the attitude, heading, turn-coordination and
     airspeed holds stay engaged, the airspeed target lowered to 80 kt (near the best-glide speed) by
     the pitch attitude. The rotor speed decays, then recovers in the descent, and is kept within the
     power-off range by the fixed lowered collective. Flown to t = 45 s (40 s after the failure).
     The power-off rotor-speed limits used here, 90 ... 110 % of 258 rpm, are engineering judgement
     from commonly quoted UH-60 operating figures, not from the project's data (as aircraft/uh60/README.md
     lists them too).
     Pass criteria (tests/unit/uh60_power_test.cpp):
       - rotor speed propulsion/rotor/rpm within 90 ... 110 % of 258 rpm from t = 10 s (5 s after the
         failure) to the end (the minimum over the whole run, the entry's droop, is recorded);
       - a steady descent: over the last 10 s the descent rate stays within 1500 ... 3500 ft/min and
         varies by less than 300 ft/min;
       - both engines deliver nothing once spooled down (under 1 kW from t = 10 s);
       - no aircraft limit exceeded, no structure contact (the run ends over 2500 ft above the ground). -->
<script name="UH-60A autorotation entry at 100 kt">
  <aircraft file="../../aircraft/uh60/uh60.xml"/>
  <initial>
    <height unit="ft">5250</height>
    <state name="propulsion/engine-1/power" unit="kW">330</state>
    <state name="propulsion/engine-2/power" unit="kW">330</state>
    <state name="rotor/main-rotor/induced-velocity" unit="m/s">3.4</state>
  </initial>
  <trim mode="level" airspeed="100 kt" height="5250 ft" heading="0 deg" unknowns="attitude" max_iterations="400">
    <control signal="controls/collective" min="0" max="1" initial="0.45"/>
    <control signal="controls/longitudinal" min="-1" max="1" initial="-0.17"/>
    <control signal="controls/lateral" min="-1" max="1" initial="0.05"/>
    <control signal="controls/pedal" min="-1" max="1" initial="0.02"/>
  </trim>
  <run step="0.01 s" end="45 s"/>
  <event time="0 s">
    <set signal="autopilot/pitch" from="attitude/pitch"/><set signal="autopilot/roll" from="attitude/roll"/>
    <set signal="autopilot/heading" value="0 deg"/><set signal="autopilot/airspeed" value="100 kt"/>
    <set signal="autopilot/altitude" value="5250 ft"/>
    <set signal="autopilot/attitude-hold" value="1"/><set signal="autopilot/heading-hold" value="1"/>
    <set signal="autopilot/airspeed-hold" value="1"/><set signal="autopilot/turn-coordination" value="1"/><set signal="autopilot/altitude-hold" value="1"/>
  </event>
  <event name="both engines fail" time="5 s">
    <set signal="controls/engine-1-failed" value="1"/><set signal="controls/engine-2-failed" value="1"/>
  </event>
  <event name="lower the collective" time="6 s">
    <set signal="autopilot/altitude-hold" value="0"/>
    <ramp signal="controls/collective" to="0.1" duration="1.5 s"/>
    <set signal="autopilot/airspeed" value="80 kt"/>
  </event>
  <output file="uh60_autorotation.csv" rate="10 Hz">
    <column signal="time" unit="s" header="t"/>
    <column signal="propulsion/rotor/rpm" unit="rpm" header="rpm"/>
    <column signal="velocity/climb-rate" unit="ft/min" header="climb_fpm"/>
    <column signal="position/height-agl" unit="ft" header="agl_ft"/>
    <column signal="velocity/true-airspeed" unit="kt" header="ktas"/>
    <column signal="propulsion/engine-1/power" unit="kW" header="p1_kW"/>
    <column signal="propulsion/engine-2/power" unit="kW" header="p2_kW"/>
    <column signal="controls/collective" header="collective"/>
    <column signal="attitude/pitch" unit="deg" header="pitch"/>
    <column signal="attitude/roll" unit="deg" header="roll"/>
    <column signal="attitude/yaw" unit="deg" header="yaw"/>
  </output>
</script>
