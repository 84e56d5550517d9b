<?xml version="1.0"?>
<!-- a finite joint offset of 1e300 m: the products of the dynamics overflow -->
<robot name="bad">
  <link name="base"></link>
  <link name="arm"><inertial>
    <mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
  </inertial></link>
  <joint name="shoulder" type="revolute">
    <origin xyz="1e300 1e300 0" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
