<?xml version="1.0"?>
<!-- The NASA NESC check-case brick (NASA/TM-2015-218675, models/brick_*.dml): an 8 x 4 x 2.25 in
     face brick with rate damping only, as check case 3 flies it. -->
<aircraft name="NASA check-case brick with damping">
  <description>5 lbm brick; C_lp = C_mq = C_nr = -1 per radian with b/2V and c/2V, V floored at 0.5 ft/s.</description>
  <mass>
    <total unit="slug">0.155404754</total>
    <center_of_mass unit="ft">0 0 0</center_of_mass>
    <inertia unit="slug*ft2">
      <ixx>0.00189422</ixx>
      <iyy>0.006211019</iyy>
      <izz>0.007194665</izz>
      <ixy>0</ixy>
      <ixz>0</ixz>
      <iyz>0</iyz>
    </inertia>
  </mass>
  <components>
    <aerodynamics name="brick" axes="wind">
      <reference_area unit="ft2">0.22222</reference_area>
      <span unit="ft">0.33333</span>
      <chord unit="ft">0.66667</chord>
      <min_airspeed unit="ft/s">0.5</min_airspeed>
      <roll><damping rate="p" unit="1/rad">-1.0</damping></roll>
      <pitch><damping rate="q" unit="1/rad">-1.0</damping></pitch>
      <yaw><damping rate="r" unit="1/rad">-1.0</damping></yaw>
    </aerodynamics>
  </components>
</aircraft>
