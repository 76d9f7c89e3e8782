<?xml version="1.0"?>
<!-- C172S power-off stall, flaps full: trimmed idle glide at 65 KIAS at 3000 ft, then the airspeed target
     of the autopilot (airspeed by pitch, wings level) falls at 1 kt/s, the handbook's entry rate, until
     the wing stalls and the nose drops. The handbook gives 48 KCAS: the lowest kcas in the output. -->
<script name="C172S power-off stall, flaps full">
  <aircraft file="../../aircraft/c172/c172.xml"/>
  <ground elevation="0 ft"/>
  <initial>
    <latitude unit="deg">37.6</latitude>
    <longitude unit="deg">-122.4</longitude>
    <height unit="ft">3000</height>
    <true_airspeed unit="kt">68</true_airspeed>
    <attitude unit="deg"><yaw>90</yaw></attitude>
    <state name="propulsion/crankshaft/speed" unit="rpm">1000</state>
  </initial>
  <trim mode="climb" calibrated_airspeed="65 kt">
    <control signal="controls/elevator" min="-1" max="1"/>
    <set signal="controls/throttle" value="0"/>
    <set signal="controls/flaps" value="1"/>
  </trim>
  <run step="0.01 s" end="60 s"/>
  <event time="0 s">
    <set signal="autopilot/airspeed" value="65 kt"/><set signal="autopilot/airspeed-hold-pitch" value="1"/>
    <set signal="autopilot/wing-leveler" value="1"/>
    <ramp signal="autopilot/airspeed" to="30 kt" duration="35 s"/>
  </event>
  <output file="c172_stall_flaps_full.csv" rate="10 Hz">
    <column signal="time" unit="s" header="time_s"/>
    <column signal="position/height" unit="ft" header="height_ft"/>
    <column signal="velocity/calibrated-airspeed" unit="kt" header="kcas"/>
    <column signal="aero/alpha" unit="deg" header="alpha_deg"/>
    <column signal="attitude/pitch" unit="deg" header="pitch_deg"/>
    <column signal="velocity/climb-rate" unit="ft/min" header="climb_fpm"/>
    <column signal="fcs/elevator-command" header="elevator"/>
  </output>
</script>
