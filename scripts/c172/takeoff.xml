<?xml version="1.0"?>
<!-- C172S normal takeoff (handbook section 5 conditions): sea level, standard day, 2550 lb, flaps 10 deg,
     paved dry runway, no wind. Brakes held at full throttle, released at 5 s; rotation at 55 KIAS; through 15 ft the
     autopilot holds 400 ft/min, and from 100 ft and 72 KIAS it holds Vy (74 KIAS) by pitch and the wings level, up to 1000 ft above the runway.
     The ground roll runs from brake release to the moment no wheel touches (gear/*/on-ground). -->
<script name="C172S takeoff and climb to 1000 ft">
  <aircraft file="../../aircraft/c172/c172.xml"/>
  <planet model="wgs84"/>
  <atmosphere model="us1976"/>
  <ground elevation="0 ft" surface="concrete_dry"/>
  <initial>
    <latitude unit="deg">37.6</latitude>
    <longitude unit="deg">-122.4</longitude>
    <height unit="m">1.2</height>
    <attitude unit="deg"><yaw>280</yaw></attitude>
    <state name="propulsion/crankshaft/speed" unit="rpm">800</state>
  </initial>
  <trim mode="ground">
    <set signal="controls/brake-left" value="1"/>
    <set signal="controls/brake-right" value="1"/>
    <set signal="controls/flaps" value="0.3333"/>
  </trim>
  <run step="0.005 s" end="180 s"/>
  <event name="full throttle" time="0 s">
    <set signal="controls/throttle" value="1"/>
    <set signal="autopilot/wing-leveler" value="1"/>
  </event>
  <event name="brakes off" time="5 s">
    <set signal="controls/brake-left" value="0"/><set signal="controls/brake-right" value="0"/>
    <notify message="brakes released"><signal name="propulsion/engine/rpm" unit="rpm"/></notify>
  </event>
  <event name="rotate" when="velocity/calibrated-airspeed >= 55 kt">
    <ramp signal="controls/elevator" to="-0.25" duration="1.5 s"/>
  </event>
  <event name="lift-off" when="gear/nose/on-ground &lt; 0.5 and gear/left/on-ground &lt; 0.5 and gear/right/on-ground &lt; 0.5 and time > 6 s">
    <notify message="lift-off"><signal name="velocity/calibrated-airspeed" unit="kt"/></notify>
  </event>
  <event name="initial climb" when="position/height-agl > 15 ft">
    <set signal="autopilot/vertical-speed" value="400 ft/min"/>
    <set signal="autopilot/vertical-speed-hold" value="1"/>
    <ramp signal="controls/elevator" to="0" duration="1 s"/>
  </event>
  <event name="climb at Vy" when="position/height-agl > 100 ft and velocity/calibrated-airspeed >= 72 kt">
    <set signal="autopilot/vertical-speed-hold" value="0"/>
    <set signal="autopilot/airspeed" value="74 kt"/>
    <set signal="autopilot/airspeed-hold-pitch" value="1"/>
    <ramp signal="controls/flaps" to="0" duration="5 s"/>
  </event>
  <end when="position/height-agl > 1000 ft"/>
  <output file="c172_takeoff.csv" rate="10 Hz">
    <column signal="time" unit="s" header="time_s"/>
    <column signal="position/latitude" unit="deg" header="lat_deg"/>
    <column signal="position/longitude" unit="deg" header="lon_deg"/>
    <column signal="position/height-agl" unit="ft" header="height_agl_ft"/>
    <column signal="velocity/calibrated-airspeed" unit="kt" header="kcas"/>
    <column signal="velocity/ground-speed" unit="kt" header="ground_speed_kt"/>
    <column signal="velocity/climb-rate" unit="ft/min" header="climb_fpm"/>
    <column signal="attitude/pitch" unit="deg" header="pitch_deg"/>
    <column signal="attitude/roll" unit="deg" header="roll_deg"/>
    <column signal="attitude/yaw" unit="deg" header="heading_deg"/>
    <column signal="propulsion/engine/rpm" unit="rpm" header="rpm"/>
    <column signal="gear/nose/on-ground" header="nose_on_ground"/>
    <column signal="gear/left/on-ground" header="left_on_ground"/>
    <column signal="gear/right/on-ground" header="right_on_ground"/>
    <column signal="gear/left/normal-force" header="left_normal_n"/>
  </output>
</script>
