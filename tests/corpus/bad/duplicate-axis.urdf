<?xml version="1.0"?>
<!-- two <axis> in one joint -->
<robot name="bad">
  <link name="base"></link>
  <link name="arm"></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
