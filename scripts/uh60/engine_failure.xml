<?xml version="1.0"?>
<!-- UH-60A single-engine failure in cruise: trimmed level at 100 kt true airspeed, 5250 ft, standard
     day, with the SAS and every forward-flight hold engaged at the trim (attitude, heading, turn
     coordination, airspeed, height: as scripts/uh60/cruise_hold.xml). Engine 1 fails at t = 5 s
     (controls/engine-1-failed = 1: its power spools down, its freewheel lets it go); the governor raises
     its demand and engine 2 carries the whole load alone; the holds keep flying, untouched, to t = 35 s
     (30 s after the failure).
     Pass criteria (tests/unit/uh60_power_test.cpp):
       - rotor speed propulsion/rotor/rpm within 95 ... 101 % of 258 rpm throughout (the minimum, the
         droop after the failure, is recorded; the power-on range is engineering judgement from common
         UH-60 operating figures, as aircraft/uh60/README.md lists it, not from the project's data);
       - engine 2's power rises to carry the load: over the last 5 s it delivers at least 1.8 times its
         trimmed power (the two shared the load at the trim), and engine 1 is under 1 kW from t = 10 s;
       - no aircraft limit exceeded (airspeed, load factor, structure contact);
       - the flight goes on: the run completes 35 s, airspeed within 2 kt and height within 20 ft of
         the trim. -->
<script name="UH-60A engine 1 failure at 100 kt">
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
  <run step="0.01 s" end="35 s"/>
  <event time="0 s">
    <set signal="autopilot/pitch" from="attitude/pitch"/><set signal="autopilot/roll" from="attitude/roll"/>
    <set signal="autopilot/heading" value="0 deg"/><set signal="autopilot/airspeed" value="100 kt"/>
    <set signal="autopilot/altitude" value="5250 ft"/>
    <set signal="autopilot/attitude-hold" value="1"/><set signal="autopilot/heading-hold" value="1"/>
    <set signal="autopilot/airspeed-hold" value="1"/><set signal="autopilot/turn-coordination" value="1"/><set signal="autopilot/altitude-hold" value="1"/>
  </event>
  <event name="engine 1 fails" time="5 s"><set signal="controls/engine-1-failed" value="1"/></event>
  <output file="uh60_engine_failure.csv" rate="10 Hz">
    <column signal="time" unit="s" header="t"/>
    <column signal="propulsion/rotor/rpm" unit="rpm" header="rpm"/>
    <column signal="propulsion/engine-1/power" unit="kW" header="p1_kW"/>
    <column signal="propulsion/engine-2/power" unit="kW" header="p2_kW"/>
    <column signal="propulsion/engine-2/power-available" unit="kW" header="p2_avail_kW"/>
    <column signal="propulsion/governor/demand" header="demand"/>
    <column signal="position/height" unit="ft" header="h_ft"/>
    <column signal="velocity/true-airspeed" unit="kt" header="ktas"/>
    <column signal="attitude/pitch" unit="deg" header="pitch"/>
    <column signal="attitude/roll" unit="deg" header="roll"/>
    <column signal="attitude/yaw" unit="deg" header="yaw"/>
  </output>
</script>
