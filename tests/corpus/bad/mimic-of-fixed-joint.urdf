<?xml version="1.0"?>
<!-- a mimic of a fixed joint has nothing to follow -->
<robot name="bad">
  <link name="base"></link>
  <link name="a"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="weld" type="fixed">
    <parent link="base"/>
    <child link="a"/>
    
  </joint>
  <joint name="j2" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <mimic joint="weld"/>
  </joint>
</robot>
