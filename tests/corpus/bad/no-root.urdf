<?xml version="1.0"?>
<!-- every link has a parent joint, so there is no root: reported as the cycle -->
<robot name="bad">
  <link name="upper"/>
  <link name="lower"/>
  <joint name="knee" type="revolute">
    <parent link="upper"/>
    <child link="lower"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="hip" type="revolute">
    <parent link="lower"/>
    <child link="upper"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
