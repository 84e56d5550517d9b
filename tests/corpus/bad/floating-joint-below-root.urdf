<?xml version="1.0"?>
<!-- a floating joint is the base joint only: its parent must be the root link -->
<robot name="bad">
  <link name="world"></link>
  <link name="base"></link>
  <link name="drone"></link>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="base"/>
  </joint>
  <joint name="float" type="floating">
    <parent link="base"/>
    <child link="drone"/>
    <origin xyz="0 0 1"/>
  </joint>
</robot>
