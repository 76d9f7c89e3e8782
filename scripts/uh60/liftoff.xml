<?xml version="1.0"?>
<!-- UH-60A lift-off from rest on the ground into a 10 ft hover (sea level, standard day, calm).
     Trimmed at rest on its wheels (mode="ground"): collective full down, the cyclic and pedal at the
     10 ft hover trim's values (scripts/uh60/hover.xml), brakes on; the rotor turns at 258 rpm on the
     governor. The heading hold and the hover position hold are engaged from t = 0, so the hover hold's
     spot is where the helicopter rests (its integrators of the body ground velocity stay at zero on the
     ground; the hover hold acts through the attitude hold, engaged only once airborne so that its
     integrals do not wind up against the ground). From t = 2 s the collective is raised over 4 s to 0.5
     (the hover trim's 0.488 plus a little to climb). When the reference point O rises above 1.75 m
     (it rests at 1.648 m on the compressed tyres; the unloaded wheels' bottoms are 1.76 m below O, so
     the wheels are all but unloaded) the brakes come off and the attitude hold (the hover trim's
     attitude, pitch 2.2169 deg, roll -2.1433 deg) and the height hold (O at 4.81 m: 10 ft, 3.05 m, of
     wheel height) are engaged. Flown to t = 90 s.
     Pass criteria (tests/unit/uh60_power_test.cpp): no structure contact, no limit exceeded; lift-off
     (O above 1.75 m) before t = 8 s; over the hover, t = 30 ... 90 s (60 s), the reference point within
     1 m horizontally of where it rested (ECEF y and z: the start is latitude and longitude 0, so these
     are east and north) and its height above the ground within 0.5 m of 4.81 m.
     The 60 s window starts 24 s after the collective is up: the lift-off excites the coupled pitch-roll
     oscillation of the attitude and hover holds (period about 9 s, slowly damped), which takes the
     helicopter up to about 1.15 m from the spot around t = 15 s, and the height hold's climb-rate loop
     takes some 20 s to settle O at 4.81 m. -->
<script name="UH-60A lift-off to a 10 ft hover">
  <aircraft file="../../aircraft/uh60/uh60.xml"/>
  <initial>
    <height unit="m">1.8</height>
    <state name="propulsion/engine-1/power" unit="kW">300</state>
    <state name="propulsion/engine-2/power" unit="kW">300</state>
    <state name="rotor/main-rotor/induced-velocity" unit="m/s">5</state>
  </initial>
  <trim mode="ground" height="1.8 m" heading="0 deg" max_iterations="400">
    <set signal="controls/collective" value="0"/>
    <set signal="controls/longitudinal" value="0.0390474"/>
    <set signal="controls/lateral" value="-0.140203"/>
    <set signal="controls/pedal" value="-0.543715"/>
    <set signal="controls/brake-left" value="1"/>
    <set signal="controls/brake-right" value="1"/>
  </trim>
  <run step="0.01 s" end="90 s"/>
  <event name="heading and hover holds" time="0 s">
    <set signal="autopilot/heading" value="0 deg"/><set signal="autopilot/heading-hold" value="1"/>
    <set signal="autopilot/hover-hold" value="1"/>
  </event>
  <event name="raise the collective" time="2 s">
    <ramp signal="controls/collective" to="0.5" duration="4 s"/>
  </event>
  <event name="airborne" when="position/height-agl > 1.75 m">
    <set signal="controls/brake-left" value="0"/><set signal="controls/brake-right" value="0"/>
    <set signal="autopilot/pitch" value="2.2169 deg"/><set signal="autopilot/roll" value="-2.1433 deg"/><set signal="autopilot/altitude" value="4.81 m"/>
    <set signal="autopilot/attitude-hold" value="1"/>
    <set signal="autopilot/altitude-hold" value="1"/>
  </event>
  <output file="uh60_liftoff.csv" rate="10 Hz">
    <column signal="time" unit="s" header="t"/>
    <column signal="position/height-agl" unit="m" header="agl_m"/>
    <column signal="position/ecef-y" unit="m" header="east_m"/>
    <column signal="position/ecef-z" unit="m" header="north_m"/>
    <column signal="velocity/north" unit="m/s" header="vn"/>
    <column signal="velocity/east" unit="m/s" header="ve"/>
    <column signal="attitude/pitch" unit="deg" header="pitch"/>
    <column signal="attitude/roll" unit="deg" header="roll"/>
    <column signal="attitude/yaw" unit="deg" header="yaw"/>
    <column signal="controls/collective" header="coll"/>
    <column signal="propulsion/rotor/rpm" unit="rpm" header="rpm"/>
    <column signal="gear/left-main/normal-force" unit="N" header="nl"/>
    <column signal="gear/right-main/normal-force" unit="N" header="nr"/>
    <column signal="gear/tail/normal-force" unit="N" header="nt"/>
    <column signal="limits/structure-contact" header="contact"/>
  </output>
</script>
