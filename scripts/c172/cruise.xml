<?xml version="1.0"?>
<!-- C172S cruise at 8000 ft pressure altitude, standard day, mixture leaned to best power: trimmed
     straight and level at 120 KTAS (nearly full throttle, about 2660 rpm), then flown for two minutes on
     the autopilot (altitude and heading hold). The handbook gives 124 KTAS at 2700 rpm; Kestrel's fastest
     level flight there is 120.5 KTAS at 2670 rpm (tests/unit/c172_handbook_test.cpp). -->
<script name="C172S cruise at 8000 ft">
  <aircraft file="../../aircraft/c172/c172.xml"/>
  <planet model="wgs84"/>
  <atmosphere model="us1976"/>
  <initial>
    <latitude unit="deg">37.6</latitude>
    <longitude unit="deg">-122.4</longitude>
    <height unit="ft">8000</height>
    <true_airspeed unit="kt">120</true_airspeed>
    <attitude unit="deg"><yaw>90</yaw></attitude>
    <state name="propulsion/crankshaft/speed" unit="rpm">2600</state>
  </initial>
  <trim mode="level" airspeed="120 kt" height="8000 ft" heading="90 deg">
    <control signal="controls/elevator" min="-1" max="1"/>
    <control signal="controls/throttle" min="0" max="1"/>
    <control signal="controls/aileron" min="-1" max="1"/>
    <control signal="controls/rudder" min="-1" max="1"/>
    <set signal="controls/mixture" value="0.57"/>
  </trim>
  <run step="0.01 s" end="120 s"/>
  <event time="0 s">
    <set signal="autopilot/altitude" value="8000 ft"/><set signal="autopilot/altitude-hold" value="1"/>
    <set signal="autopilot/heading" value="90 deg"/><set signal="autopilot/heading-hold" value="1"/>
  </event>
  <output file="c172_cruise.csv" rate="1 Hz">
    <column signal="time" unit="s" header="time_s"/>
    <column signal="position/height" unit="ft" header="height_ft"/>
    <column signal="velocity/true-airspeed" unit="kt" header="ktas"/>
    <column signal="velocity/calibrated-airspeed" unit="kt" header="kcas"/>
    <column signal="attitude/pitch" unit="deg" header="pitch_deg"/>
    <column signal="attitude/roll" unit="deg" header="roll_deg"/>
    <column signal="attitude/yaw" unit="deg" header="heading_deg"/>
    <column signal="propulsion/engine/rpm" unit="rpm" header="rpm"/>
    <column signal="propulsion/engine/power" unit="hp" header="power_hp"/>
    <column signal="propulsion/engine/fuel-flow" unit="kg/s" header="fuel_flow_kg_s"/>
    <column signal="fcs/throttle-lever" header="throttle"/>
    <column signal="mass/total" unit="kg" header="mass_kg"/>
  </output>
</script>
