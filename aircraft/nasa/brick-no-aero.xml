<?xml version="1.0"?>
<!-- The NASA check-case brick of case 2: the same body with no aerodynamics, tumbling freely. -->
<aircraft name="NASA check-case brick without aerodynamics">
  <mass>
    <total unit="slug">0.155404754</total>
    <inertia unit="slug*ft2">
      <ixx>0.00189422</ixx>
      <iyy>0.006211019</iyy>
      <izz>0.007194665</izz>
    </inertia>
  </mass>
</aircraft>
