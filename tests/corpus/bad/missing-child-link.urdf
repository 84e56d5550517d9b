<?xml version="1.0"?>
<!-- the joint's child link is not declared -->
<robot name="bad">
  <link name="base"></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
