<?xml version="1.0"?>
<!-- The NASA check-case sphere of case 1: the same body with no aerodynamics at all. -->
<aircraft name="NASA check-case sphere without drag">
  <mass>
    <total unit="slug">1.0</total>
    <inertia unit="slug*ft2">
      <ixx>3.6</ixx>
      <iyy>3.6</iyy>
      <izz>3.6</izz>
    </inertia>
  </mass>
</aircraft>
