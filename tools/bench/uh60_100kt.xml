<?xml version="1.0"?>
<!-- The UH-60A in level flight at 100 KTAS, 5250 ft, standard day: the benchmarks' helicopter case
     (tools/bench/README.md). The trim solves the attitude, the four controls and the trimmed component
     states (the governor's integral, the engines' powers, the rotor's inflow) from these first guesses. -->
<script name="UH-60A 100 kt">
  <aircraft file="../../aircraft/uh60/uh60.xml"/>
  <atmosphere model="us1976"/>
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
  <run step="0.01 s" end="60 s"/>
</script>
