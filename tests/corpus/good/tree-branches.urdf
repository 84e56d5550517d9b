<?xml version="1.0"?>
<!-- A tree: the torso has three children, the left arm two. Links are
     declared in another order than the joints: joint order decides. -->
<robot name="branches">
  <link name="torso"/>
  <link name="right_hand"/>
  <link name="head"/>
  <link name="left_upper"/>
  <link name="left_thumb"/>
  <link name="left_finger"/>
  <link name="right_upper"/>
  <joint name="left_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="left_upper"/>
    <origin xyz="0 0.2 0.5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="neck" type="continuous">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.6"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="left_finger_joint" type="revolute">
    <parent link="left_upper"/>
    <child link="left_finger"/>
    <origin xyz="0 0 -0.3"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1"/>
  </joint>
  <joint name="right_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="right_upper"/>
    <origin xyz="0 -0.2 0.5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="left_thumb_joint" type="revolute">
    <parent link="left_upper"/>
    <child link="left_thumb"/>
    <origin xyz="0.05 0 -0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1"/>
  </joint>
  <joint name="right_wrist" type="fixed">
    <parent link="right_upper"/>
    <child link="right_hand"/>
    <origin xyz="0 0 -0.3"/>
  </joint>
</robot>
