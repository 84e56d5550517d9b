<?xml version="1.0"?>
<!-- a joint that follows itself -->
<robot name="bad">
  <link name="base"></link>
  <link name="a"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="a"/>
    <mimic joint="j1"/>
  </joint>
</robot>
