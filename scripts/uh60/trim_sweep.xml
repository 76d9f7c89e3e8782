<?xml version="1.0"?>
<!-- UH-60A level-flight trims at the flight test's conditions (uh60-flight-test.md: 16 000 lb, density
     altitude 5 250 ft, ISA, 100 % rotor speed), for kestrel trim --sweep:
       kestrel trim scripts/uh60/trim_sweep.xml --sweep airspeed=0:150:10kt -o uh60_sweep.csv
     The trim here is the hover; the sweep continues it to each airspeed. The first output's columns
     are the sweep's extra columns: power, flapping and inflow. -->
<script name="UH-60A level-flight trim sweep">
  <aircraft file="../../aircraft/uh60/uh60.xml"/>
  <atmosphere model="us1976"/>
  <ground elevation="-2000 m"/>
  <initial>
    <height unit="ft">5250</height>
    <state name="propulsion/engine-1/power" unit="kW">600</state>
    <state name="propulsion/engine-2/power" unit="kW">600</state>
    <state name="rotor/main-rotor/induced-velocity" unit="m/s">12</state>
  </initial>
  <trim mode="level" airspeed="0 kt" height="5250 ft" heading="0 deg" unknowns="attitude" max_iterations="400">
    <control signal="controls/collective" min="0" max="1" initial="0.6"/>
    <control signal="controls/longitudinal" min="-1" max="1" initial="0.05"/>
    <control signal="controls/lateral" min="-1" max="1" initial="-0.2"/>
    <control signal="controls/pedal" min="-1" max="1" initial="-0.5"/>
  </trim>
  <run step="0.01 s" end="1 s"/>
  <output file="uh60_trim.csv" rate="10 Hz">
    <column signal="rotor/main-rotor/power" unit="hp" header="main-rotor power [hp]"/>
    <column signal="rotor/tail-rotor/power" unit="hp" header="tail-rotor power [hp]"/>
    <column signal="propulsion/engine-1/power" unit="hp" header="engine 1 power [hp]"/>
    <column signal="fcs/main-rotor-collective" unit="deg" header="collective pitch [deg]"/>
    <column signal="fcs/main-rotor-cyclic-longitudinal" unit="deg" header="theta_1s [deg]"/>
    <column signal="fcs/main-rotor-cyclic-lateral" unit="deg" header="theta_1c [deg]"/>
    <column signal="fcs/tail-rotor-collective" unit="deg" header="tail-rotor pitch [deg]"/>
    <column signal="rotor/main-rotor/coning" unit="deg" header="coning [deg]"/>
    <column signal="rotor/main-rotor/flapping-aft" unit="deg" header="disc tilt aft [deg]"/>
    <column signal="rotor/main-rotor/flapping-right" unit="deg" header="disc tilt right [deg]"/>
    <column signal="rotor/main-rotor/induced-velocity" unit="m/s" header="induced velocity [m/s]"/>
    <column signal="rotor/main-rotor/inflow-ratio" header="inflow ratio"/>
    <column signal="rotor/main-rotor/advance-ratio" header="advance ratio"/>
    <column signal="fcs/stabilator" unit="deg" header="stabilator [deg]"/>
  </output>
</script>
