<?xml version="1.0"?>
<!-- floating base: not a fixed-base robot -->
<robot name="bad">
  <link name="world"></link>
  <link name="base"></link>
  <joint name="float" type="floating">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 1"/>
  </joint>
</robot>
