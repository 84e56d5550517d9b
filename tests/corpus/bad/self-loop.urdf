<?xml version="1.0"?>
<!-- a joint whose parent is its child -->
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="orbit"/>
  <joint name="loop" type="continuous">
    <parent link="orbit"/>
    <child link="orbit"/>
  </joint>
</robot>
