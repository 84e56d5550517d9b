<?xml version="1.0"?>
<!-- limits in the wrong order on a prismatic joint -->
<robot name="bad">
  <link name="base"></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="slide" type="prismatic">
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="0.2" upper="0.1"/>
  </joint>
</robot>
