<?xml version="1.0"?>
<!-- A gripper whose fingers follow one actuated joint: a chain of mimics
     (outer follows inner follows drive), declared before the joint they
     follow, and a meaningless <mimic> on a fixed joint (ignored). -->
<robot name="gripper">
  <link name="palm"/>
  <link name="drive_link"/>
  <link name="inner"/>
  <link name="outer"/>
  <link name="camera"/>
  <joint name="outer_joint" type="revolute">
    <parent link="inner"/>
    <child link="outer"/>
    <origin xyz="0 0 0.04"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1"/>
    <mimic joint="inner_joint" multiplier="-0.5" offset="0.1"/>
  </joint>
  <joint name="drive" type="prismatic">
    <parent link="palm"/>
    <child link="drive_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.05" effort="20" velocity="0.1"/>
  </joint>
  <joint name="inner_joint" type="revolute">
    <parent link="drive_link"/>
    <child link="inner"/>
    <origin xyz="0 0.02 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1"/>
    <mimic joint="drive" multiplier="20" offset="-0.25"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="palm"/>
    <child link="camera"/>
    <origin xyz="0 0 0.1"/>
    <mimic joint="drive"/>
  </joint>
</robot>
