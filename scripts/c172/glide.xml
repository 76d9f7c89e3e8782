<?xml version="1.0"?>
<!-- C172S best glide: 68 KIAS, engine off (mixture cut-off, propeller windmilling), flaps up, zero wind,
     from 3000 ft to 1000 ft on the autopilot (airspeed by pitch, wings level). The handbook gives about
     1.5 nm per 1000 ft, an L/D of about 9.1: ground_speed / sink rate in the output. -->
<script name="C172S best glide">
  <aircraft file="../../aircraft/c172/c172.xml"/>
  <ground elevation="0 ft"/>
  <initial>
    <latitude unit="deg">37.6</latitude>
    <longitude unit="deg">-122.4</longitude>
    <height unit="ft">3000</height>
    <true_airspeed unit="kt">71</true_airspeed>
    <attitude unit="deg"><yaw>90</yaw></attitude>
    <state name="propulsion/crankshaft/speed" unit="rpm">1200</state>
  </initial>
  <trim mode="climb" calibrated_airspeed="68 kt">
    <control signal="controls/elevator" min="-1" max="1"/>
    <set signal="controls/throttle" value="0"/>
    <set signal="controls/mixture" value="0"/>
  </trim>
  <run step="0.01 s" end="600 s"/>
  <event time="0 s">
    <set signal="autopilot/airspeed" value="68 kt"/><set signal="autopilot/airspeed-hold-pitch" value="1"/>
    <set signal="autopilot/wing-leveler" value="1"/>
  </event>
  <end when="position/height &lt; 1000 ft"/>
  <output file="c172_glide.csv" rate="1 Hz">
    <column signal="time" unit="s" header="time_s"/>
    <column signal="position/height" unit="ft" header="height_ft"/>
    <column signal="velocity/calibrated-airspeed" unit="kt" header="kcas"/>
    <column signal="velocity/ground-speed" unit="ft/min" header="ground_speed_fpm"/>
    <column signal="velocity/climb-rate" unit="ft/min" header="climb_fpm"/>
    <column signal="propulsion/engine/rpm" unit="rpm" header="rpm"/>
  </output>
</script>
