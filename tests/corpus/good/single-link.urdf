<?xml version="1.0"?>
<!-- A robot with one link and no joint: zero degrees of freedom. -->
<robot name="brick">
  <link name="brick">
    <inertial>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
