<?xml version="1.0"?>
<!-- two <mass> in one <inertial>: taking the first silently would hide the typo -->
<robot name="bad">
  <link name="base"></link>
  <link name="arm"><inertial>
    <mass value="1"/>
    <mass value="10"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
  </inertial></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
