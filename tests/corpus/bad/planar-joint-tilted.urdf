<?xml version="1.0"?>
<!-- a planar base moves in the x-y plane: its axis must be 0 0 1 -->
<robot name="bad">
  <link name="base"></link>
  <link name="slider"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="plane" type="planar">
    <parent link="base"/>
    <child link="slider"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
