<?xml version="1.0"?>
<!-- NASA/TM-2015-218675 check case 2 (Atmos_02_TumblingBrickNoDamping): tumbling brick, no aerodynamics, rotating WGS-84 Earth, J2 gravity.
     Compare with ../shared/reference/nasa-check-cases/Atmos_02_TumblingBrickNoDamping/. -->
<script name="NASA check case 2: tumbling brick, no aerodynamics, rotating WGS-84 Earth, J2 gravity">
  <aircraft file="../../aircraft/nasa/brick-no-aero.xml"/>
  <planet model="wgs84" gravity="j2" rotating="true"/>
  <atmosphere model="us1976"/>
  <initial>
    <latitude unit="deg">0</latitude>
    <longitude unit="deg">0</longitude>
    <height unit="ft">30000</height>
    <velocity unit="ft/s" frame="ned">0 0 0</velocity>
    <attitude unit="deg"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></attitude>
    <rates unit="deg/s" frame="inertial">10 20 30</rates>
  </initial>
  <run step="0.005 s" end="30 s"/>
  <output file="atmos_02.csv" rate="10 Hz">
    <column signal="time" unit="s" header="time"/>
    <column signal="position/eci-x" unit="ft" header="eiPosition_ft_X"/>
    <column signal="position/eci-y" unit="ft" header="eiPosition_ft_Y"/>
    <column signal="position/eci-z" unit="ft" header="eiPosition_ft_Z"/>
    <column signal="position/ecef-x" unit="ft" header="gePosition_ft_X"/>
    <column signal="position/ecef-y" unit="ft" header="gePosition_ft_Y"/>
    <column signal="position/ecef-z" unit="ft" header="gePosition_ft_Z"/>
    <column signal="velocity/eci-x" unit="ft/s" header="eiVelocity_ft_s_X"/>
    <column signal="velocity/eci-y" unit="ft/s" header="eiVelocity_ft_s_Y"/>
    <column signal="velocity/eci-z" unit="ft/s" header="eiVelocity_ft_s_Z"/>
    <column signal="velocity/north" unit="ft/s" header="feVelocity_ft_s_X"/>
    <column signal="velocity/east" unit="ft/s" header="feVelocity_ft_s_Y"/>
    <column signal="velocity/down" unit="ft/s" header="feVelocity_ft_s_Z"/>
    <column signal="position/height" unit="ft" header="altitudeMsl_ft"/>
    <column signal="position/longitude" unit="deg" header="longitude_deg"/>
    <column signal="position/latitude" unit="deg" header="latitude_deg"/>
    <column signal="gravity/magnitude" unit="ft/s2" header="localGravity_ft_s2"/>
    <column signal="attitude/yaw" unit="deg" header="eulerAngle_deg_Yaw"/>
    <column signal="attitude/pitch" unit="deg" header="eulerAngle_deg_Pitch"/>
    <column signal="attitude/roll" unit="deg" header="eulerAngle_deg_Roll"/>
    <column signal="rates/inertial-p" unit="deg/s" header="bodyAngularRateWrtEi_deg_s_Roll"/>
    <column signal="rates/inertial-q" unit="deg/s" header="bodyAngularRateWrtEi_deg_s_Pitch"/>
    <column signal="rates/inertial-r" unit="deg/s" header="bodyAngularRateWrtEi_deg_s_Yaw"/>
    <column signal="velocity/climb-rate" unit="ft/min" header="altitudeRateWrtMsl_ft_min"/>
    <column signal="atmosphere/speed-of-sound" unit="ft/s" header="speedOfSound_ft_s"/>
    <column signal="atmosphere/density" unit="slug/ft3" header="airDensity_slug_ft3"/>
    <column signal="atmosphere/pressure" unit="lbf/ft2" header="ambientPressure_lbf_ft2"/>
    <column signal="atmosphere/temperature" unit="degR" header="ambientTemperature_dgR"/>
    <column signal="aero/force-x" unit="lbf" header="aero_bodyForce_lbf_X"/>
    <column signal="aero/force-y" unit="lbf" header="aero_bodyForce_lbf_Y"/>
    <column signal="aero/force-z" unit="lbf" header="aero_bodyForce_lbf_Z"/>
    <column signal="aero/moment-l" unit="ft*lbf" header="aero_bodyMoment_ftlbf_L"/>
    <column signal="aero/moment-m" unit="ft*lbf" header="aero_bodyMoment_ftlbf_M"/>
    <column signal="aero/moment-n" unit="ft*lbf" header="aero_bodyMoment_ftlbf_N"/>
    <column signal="velocity/mach" header="mach"/>
    <column signal="aero/dynamic-pressure" unit="lbf/ft2" header="dynamicPressure_lbf_ft2"/>
    <column signal="velocity/true-airspeed" unit="kt" header="trueAirspeed_nmi_h"/>
  </output>
</script>
