<?xml version="1.0"?>
<!-- Prismatic and revolute joints without <limit>, a joint without <axis>
     (defaults to 1 0 0), negative and unaligned axes (normalised). -->
<robot name="axes">
  <link name="base"/>
  <link name="slider"/>
  <link name="rotor"/>
  <link name="tilted"/>
  <link name="plain"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/>
    <child link="slider"/>
    <axis xyz="0 0 -2"/>
  </joint>
  <joint name="rotate" type="revolute">
    <parent link="slider"/>
    <child link="rotor"/>
    <axis xyz="1 1 0"/>
  </joint>
  <joint name="tilt" type="prismatic">
    <parent link="rotor"/>
    <child link="tilted"/>
    <axis xyz="-1 2 -2"/>
    <limit lower="-0.1" upper="0.1" effort="5" velocity="0.5"/>
  </joint>
  <joint name="default_axis" type="continuous">
    <parent link="tilted"/>
    <child link="plain"/>
  </joint>
</robot>
