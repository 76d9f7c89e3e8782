<?xml version="1.0"?>
<!-- UH-60A hover at 10 ft wheel height (sea level, standard day), held for 60 s on the hold loops:
     attitude hold at the trimmed hover attitude, heading hold by pedal, height hold by collective and
     the hover position hold (ground velocity and displacement to zero), with a 1 s pulse of cyclic (0.1
     aft, 0.1 right) at 5 s as a disturbance. The wheels' bottoms are 1.76 m
     below the reference point O, so 10 ft (3.05 m) of wheel height puts O at 4.81 m. -->
<script name="UH-60A hover at 10 ft">
  <aircraft file="../../aircraft/uh60/uh60.xml"/>
  <initial>
    <height unit="m">4.81</height>
    <state name="propulsion/engine-1/power" unit="kW">600</state>
    <state name="propulsion/engine-2/power" unit="kW">600</state>
    <state name="rotor/main-rotor/induced-velocity" unit="m/s">12</state>
  </initial>
  <trim mode="level" airspeed="0 kt" height="4.81 m" heading="0 deg" unknowns="attitude" max_iterations="400">
    <control signal="controls/collective" min="0" max="1" initial="0.6"/>
    <control signal="controls/longitudinal" min="-1" max="1" initial="0"/>
    <control signal="controls/lateral" min="-1" max="1" initial="0.05"/>
    <control signal="controls/pedal" min="-1" max="1" initial="0.02"/>
  </trim>
  <run step="0.01 s" end="60 s"/>
  <event time="0 s">
    <set signal="autopilot/pitch" from="attitude/pitch"/><set signal="autopilot/roll" from="attitude/roll"/>
    <set signal="autopilot/heading" value="0 deg"/><set signal="autopilot/altitude" value="4.81 m"/>
    <set signal="autopilot/attitude-hold" value="1"/><set signal="autopilot/heading-hold" value="1"/>
    <set signal="autopilot/altitude-hold" value="1"/><set signal="autopilot/hover-hold" value="1"/>
  </event>
  <event time="5 s"><set signal="controls/longitudinal" value="0.1390474"/><set signal="controls/lateral" value="-0.040203"/></event>
  <event time="6 s"><set signal="controls/longitudinal" value="0.0390474"/><set signal="controls/lateral" value="-0.140203"/></event>
  <output file="uh60_hover.csv" rate="1 Hz">
    <column signal="time" unit="s" header="t"/>
    <column signal="position/height-agl" unit="m" header="agl_m"/>
    <column signal="velocity/north" unit="m/s" header="vn"/>
    <column signal="velocity/east" unit="m/s" header="ve"/>
    <column signal="attitude/pitch" unit="deg" header="pitch"/>
    <column signal="attitude/roll" unit="deg" header="roll"/>
    <column signal="attitude/yaw" unit="deg" header="yaw"/>
    <column signal="fcs/ap-hover-x" unit="m" header="x"/>
    <column signal="fcs/ap-hover-y" unit="m" header="y"/>
    <column signal="position/height" unit="m" header="h"/>
    <column signal="propulsion/rotor/rpm" unit="rpm" header="rpm"/>
  </output>
</script>
