<?xml version="1.0"?>
<!-- limits in the wrong order -->
<robot name="bad">
  <link name="base"></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="elbow" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="1.5" upper="-1.5" effort="10" velocity="2"/>
  </joint>
</robot>
