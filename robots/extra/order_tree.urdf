<?xml version="1.0"?>
<!-- Written by tools/pinocchio/order_tree.py: kinodyn's and Pinocchio's joint orders differ. -->
<robot name="order_tree">
  <link name="world"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.02 -0.01 0.15" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="0.031" ixy="0.001" ixz="-0.002" iyy="0.027" iyz="0.0015" izz="0.012"/>
    </inertial>
  </link>
  <link name="fore_b">
    <inertial>
      <origin xyz="0.1 0.0 0.02" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.004" ixy="0" ixz="0.0005" iyy="0.011" iyz="0" izz="0.010"/>
    </inertial>
  </link>
  <link name="fore_a">
    <inertial>
      <origin xyz="0 0.05 0.03" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.006" ixy="-0.0004" ixz="0" iyy="0.003" iyz="0.0002" izz="0.005"/>
    </inertial>
  </link>
  <link name="mount">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <link name="hand">
    <inertial>
      <origin xyz="0.01 0.02 0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.0025" iyz="-0.0003" izz="0.0018"/>
    </inertial>
  </link>
  <link name="finger_a">
    <inertial>
      <origin xyz="0 0.01 0.03" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0.00001" izz="0.00005"/>
    </inertial>
  </link>
  <link name="finger_b">
    <inertial>
      <origin xyz="0 -0.01 0.03" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00025" ixy="0" ixz="0" iyy="0.00022" iyz="0" izz="0.00006"/>
    </inertial>
  </link>
  <link name="tip">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0.000002" ixy="0" ixz="0" iyy="0.000002" iyz="0" izz="0.000001"/>
    </inertial>
  </link>
  <link name="tool">
    <inertial>
      <origin xyz="-0.03 0 0.08" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.014" ixy="0" ixz="0.001" iyy="0.016" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <link name="s10">
    <inertial>
      <origin xyz="0.04 0.01 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0.0002" ixz="0" iyy="0.003" iyz="0" izz="0.0028"/>
    </inertial>
  </link>
  <link name="s9">
    <inertial>
      <origin xyz="0 0.06 0.01" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0035" ixy="0" ixz="0" iyy="0.0011" iyz="0.0003" izz="0.003"/>
    </inertial>
  </link>
  <link name="spin">
    <inertial>
      <origin xyz="0.01 0 0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0009" ixy="0" ixz="0" iyy="0.0009" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="Ω_spin" type="revolute">
    <origin xyz="0 -0.3 0.05" rpy="0 0 0.4"/>
    <parent link="world"/>
    <child link="spin"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="z_shoulder" type="revolute">
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="upper"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="elbow_b" type="revolute">
    <origin xyz="0 0.05 0.3" rpy="0.3 0 0"/>
    <parent link="upper"/>
    <child link="fore_b"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="elbow_a" type="prismatic">
    <origin xyz="0 -0.05 0.3" rpy="0 0 0"/>
    <parent link="upper"/>
    <child link="fore_a"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.2" effort="100" velocity="0.5"/>
  </joint>
  <joint name="m_mount" type="fixed">
    <origin xyz="0.25 0 0.1" rpy="0 0.2 0"/>
    <parent link="world"/>
    <child link="mount"/>
  </joint>
  <joint name="y_wrist" type="continuous">
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <parent link="mount"/>
    <child link="hand"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="finger_2" type="revolute">
    <origin xyz="0 -0.02 0.08" rpy="0 0 0"/>
    <parent link="hand"/>
    <child link="finger_b"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/><mimic joint="finger_1" multiplier="-0.5" offset="0.1"/>
  </joint>
  <joint name="finger_1" type="revolute">
    <origin xyz="0 0.02 0.08" rpy="0 0 0"/>
    <parent link="hand"/>
    <child link="finger_a"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <parent link="finger_b"/>
    <child link="tip"/>
  </joint>
  <joint name="A_tool" type="revolute">
    <origin xyz="-0.25 0 0.1" rpy="0 0 -0.7"/>
    <parent link="world"/>
    <child link="tool"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="a10" type="revolute">
    <origin xyz="0 0.3 0.1" rpy="0.2 0 0"/>
    <parent link="world"/>
    <child link="s10"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="a9" type="revolute">
    <origin xyz="0 0.3 -0.1" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="s9"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
</robot>
