<?xml version="1.0"?>
<!-- The end effector sits behind three fixed joints; the root link has mass
     and so does a link fixed to it (both go to the base inertia). -->
<robot name="fixed_chain">
  <link name="base">
    <inertial>
      <mass value="5"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.2"/>
      <mass value="2"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.25 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <link name="flange"/>
  <link name="tool">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="tcp"/>
  <joint name="pedestal_mount" type="fixed">
    <parent link="base"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0.1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="pedestal"/>
    <child link="arm"/>
    <origin xyz="0 0 0.4" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
  <joint name="flange_mount" type="fixed">
    <parent link="arm"/>
    <child link="flange"/>
    <origin xyz="0.5 0 0" rpy="0 1.57079632679 0"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="flange"/>
    <child link="tool"/>
    <origin xyz="0 0 0.02" rpy="0 0 0.7853981633974483"/>
  </joint>
  <joint name="tcp_offset" type="fixed">
    <parent link="tool"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.1"/>
  </joint>
</robot>
