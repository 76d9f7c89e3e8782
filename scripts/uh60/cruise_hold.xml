<?xml version="1.0"?>
<script name="UH-60A 100 kt holds">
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
  <run step="0.01 s" end="30 s"/>
  <event time="0 s">
    <set signal="autopilot/pitch" from="attitude/pitch"/><set signal="autopilot/roll" from="attitude/roll"/>
    <set signal="autopilot/heading" value="0 deg"/><set signal="autopilot/airspeed" value="100 kt"/>
    <set signal="autopilot/altitude" value="5250 ft"/>
    <set signal="autopilot/attitude-hold" value="1"/><set signal="autopilot/heading-hold" value="1"/>
    <set signal="autopilot/airspeed-hold" value="1"/><set signal="autopilot/turn-coordination" value="1"/><set signal="autopilot/altitude-hold" value="1"/>
  </event>
  <output file="uh60_cruise_hold.csv" rate="1 Hz">
    <column signal="time" unit="s" header="t"/>
    <column signal="position/height" unit="ft" header="h_ft"/>
    <column signal="velocity/true-airspeed" unit="kt" header="ktas"/>
    <column signal="attitude/pitch" unit="deg" header="pitch"/>
    <column signal="attitude/roll" unit="deg" header="roll"/>
    <column signal="attitude/yaw" unit="deg" header="yaw"/>
    <column signal="aero/beta" unit="deg" header="beta"/>
    <column signal="propulsion/rotor/rpm" unit="rpm" header="rpm"/>
  </output>
</script>
