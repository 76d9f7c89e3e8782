<?xml version="1.0"?>
<!-- The NASA NESC check-case sphere (NASA/TM-2015-218675, models/cannonball_*.dml): a 1 slug,
     6 in diameter cannonball with a constant drag coefficient. Used by check cases 4, 5 and 6. -->
<aircraft name="NASA check-case sphere">
  <description>1 slug sphere, 3.6 slug*ft2 about every axis, C_D = 0.1 on 0.1963495 ft2.</description>
  <mass>
    <total unit="slug">1.0</total>
    <center_of_mass unit="ft">0 0 0</center_of_mass>
    <inertia unit="slug*ft2">
      <ixx>3.6</ixx>
      <iyy>3.6</iyy>
      <izz>3.6</izz>
    </inertia>
  </mass>
  <components>
    <aerodynamics name="sphere" axes="wind">
      <reference_area unit="ft2">0.1963495</reference_area>
      <drag><constant>0.1</constant></drag>
    </aerodynamics>
  </components>
</aircraft>
