<?xml version="1.0"?>
<!-- Bad-input baseline aircraft: a good file that every case under tests/bad_input/ breaks in exactly one place. -->
<aircraft name="bad-input baseline">
  <description>10 kg body with a drag table, a 2-D lift table and an elevator input.</description>
  <mass>
    <total unit="kg">10</total>
    <center_of_mass unit="m">0 0 0</center_of_mass>
    <inertia unit="kg*m2">
      <ixx>1.0</ixx>
      <iyy>2.0</iyy>
      <izz>2.5</izz>
      <ixz>0.1</ixz>
    </inertia>
  </mass>
  <inputs>
    <signal name="controls/elevator" unit="deg" initial="0 deg" description="elevator deflection"/>
  </inputs>
  <components>
    <aerodynamics name="body" axes="wind">
      <reference_area unit="m2">0.5</reference_area>
      <span unit="m">1.0</span>
      <chord unit="m">0.5</chord>
      <drag>
        <constant>0.05</constant>
        <table>
          <breakpoints of="mach">0 0.5 1.0</breakpoints>
          <values>0 0.01 0.05</values>
        </table>
      </drag>
      <lift>
        <table>
          <breakpoints of="alpha" unit="deg">-10 0 10</breakpoints>
          <breakpoints of="mach">0 1</breakpoints>
          <values>
            -0.8 -0.7
             0.0  0.0
             0.8  0.7
          </values>
        </table>
      </lift>
      <pitch>
        <derivative of="controls/elevator" unit="1/rad">-0.5</derivative>
        <damping rate="q" unit="1/rad">-5</damping>
      </pitch>
    </aerodynamics>
  </components>
</aircraft>
