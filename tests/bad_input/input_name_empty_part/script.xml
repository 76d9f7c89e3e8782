<?xml version="1.0"?>
<!-- Bad-input baseline script: a good file that every case under tests/bad_input/ breaks in exactly one place. -->
<script name="bad-input baseline">
  <aircraft file="aircraft.xml"/>
  <planet model="wgs84" gravity="j2" rotating="true"/>
  <atmosphere model="us1976"/>
  <initial>
    <latitude unit="deg">37</latitude>
    <longitude unit="deg">-122</longitude>
    <height unit="ft">5000</height>
    <velocity unit="ft/s" frame="ned">100 0 0</velocity>
    <attitude unit="deg"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></attitude>
    <rates unit="deg/s" frame="earth">0 0 0</rates>
  </initial>
  <run step="0.01 s" end="1 s"/>
  <event name="elevator" time="0.5 s">
    <set signal="controls/elevator" value="-2 deg"/>
  </event>
  <output file="out.csv" rate="10 Hz">
    <column signal="time" unit="s"/>
    <column signal="position/height" unit="ft" header="height_ft"/>
    <column signal="controls/elevator" unit="deg"/>
  </output>
</script>
