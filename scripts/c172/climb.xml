<?xml version="1.0"?>
<!-- C172S climb at Vy (74 KIAS) from sea level, full throttle, flaps up, 2550 lb, standard day: trimmed in
     the climb 100 ft above the runway, then held on the autopilot (airspeed by pitch, wings level) to
     3000 ft. The handbook gives 730 ft/min at sea level. -->
<script name="C172S climb at Vy from sea level">
  <aircraft file="../../aircraft/c172/c172.xml"/>
  <ground elevation="0 ft"/>
  <initial>
    <latitude unit="deg">37.6</latitude>
    <longitude unit="deg">-122.4</longitude>
    <height unit="ft">100</height>
    <true_airspeed unit="kt">74</true_airspeed>
    <attitude unit="deg"><yaw>280</yaw></attitude>
    <state name="propulsion/crankshaft/speed" unit="rpm">2350</state>
  </initial>
  <trim mode="climb" calibrated_airspeed="74 kt">
    <control signal="controls/elevator" min="-1" max="1"/>
    <set signal="controls/throttle" value="1"/>
  </trim>
  <run step="0.01 s" end="600 s"/>
  <event time="0 s">
    <set signal="autopilot/airspeed" value="74 kt"/><set signal="autopilot/airspeed-hold-pitch" value="1"/>
    <set signal="autopilot/wing-leveler" value="1"/>
  </event>
  <end when="position/height > 3000 ft"/>
  <output file="c172_climb.csv" rate="1 Hz">
    <column signal="time" unit="s" header="time_s"/>
    <column signal="position/height" unit="ft" header="height_ft"/>
    <column signal="velocity/calibrated-airspeed" unit="kt" header="kcas"/>
    <column signal="velocity/climb-rate" unit="ft/min" header="climb_fpm"/>
    <column signal="attitude/pitch" unit="deg" header="pitch_deg"/>
    <column signal="propulsion/engine/rpm" unit="rpm" header="rpm"/>
    <column signal="propulsion/engine/power" unit="hp" header="power_hp"/>
  </output>
</script>
