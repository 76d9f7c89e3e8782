<?xml version="1.0"?>
<!-- C172S approach and landing to a full stop: on final at 500 ft above the runway, flaps full, power
     idle, 65 KIAS held by the autopilot (airspeed by pitch, wings level). At 25 ft the autopilot flares to
     120 ft/min down; once the main wheels touch, it lets go and the brakes go full until the aircraft stops. -->
<script name="C172S approach and landing">
  <aircraft file="../../aircraft/c172/c172.xml"/>
  <ground elevation="0 ft" surface="concrete_dry"/>
  <initial>
    <latitude unit="deg">37.6</latitude>
    <longitude unit="deg">-122.4</longitude>
    <height unit="ft">500</height>
    <true_airspeed unit="kt">65</true_airspeed>
    <attitude unit="deg"><yaw>280</yaw></attitude>
    <state name="propulsion/crankshaft/speed" unit="rpm">1000</state>
  </initial>
  <trim mode="climb" calibrated_airspeed="65 kt">
    <control signal="controls/elevator" min="-1" max="1"/>
    <set signal="controls/throttle" value="0"/>
    <set signal="controls/flaps" value="1"/>
  </trim>
  <run step="0.005 s" end="300 s"/>
  <event time="0 s">
    <set signal="autopilot/airspeed" value="65 kt"/><set signal="autopilot/airspeed-hold-pitch" value="1"/>
    <set signal="autopilot/wing-leveler" value="1"/>
  </event>
  <event name="flare" when="position/height-agl &lt; 25 ft">
    <set signal="autopilot/airspeed-hold-pitch" value="0"/>
    <set signal="autopilot/vertical-speed" value="-120 ft/min"/>
    <set signal="autopilot/vertical-speed-hold" value="1"/>
  </event>
  <event name="touchdown" when="gear/left/on-ground > 0.5 or gear/right/on-ground > 0.5">
    <notify message="touchdown">
      <signal name="velocity/calibrated-airspeed" unit="kt"/><signal name="velocity/climb-rate" unit="ft/min"/>
    </notify>
    <set signal="autopilot/vertical-speed-hold" value="0"/>
    <ramp signal="controls/brake-left" to="1" duration="1 s"/>
    <ramp signal="controls/brake-right" to="1" duration="1 s"/>
  </event>
  <end when="velocity/ground-speed &lt; 0.5 kt and time > 10 s"/>
  <output file="c172_landing.csv" rate="10 Hz">
    <column signal="time" unit="s" header="time_s"/>
    <column signal="position/height-agl" unit="ft" header="height_agl_ft"/>
    <column signal="velocity/calibrated-airspeed" unit="kt" header="kcas"/>
    <column signal="velocity/ground-speed" unit="kt" header="ground_speed_kt"/>
    <column signal="velocity/climb-rate" unit="ft/min" header="climb_fpm"/>
    <column signal="attitude/pitch" unit="deg" header="pitch_deg"/>
    <column signal="attitude/roll" unit="deg" header="roll_deg"/>
    <column signal="gear/nose/normal-force" header="nose_normal_n"/>
    <column signal="gear/left/normal-force" header="left_normal_n"/>
    <column signal="gear/right/normal-force" header="right_normal_n"/>
  </output>
</script>
