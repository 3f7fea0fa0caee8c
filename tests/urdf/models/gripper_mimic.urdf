<?xml version="1.0"?>
<!-- tests/urdf/models/gripper_mimic.py: a fixed-base arm joint carrying a two-finger gripper
     whose right finger mimics the left one (multiplier -1, offset 0.02 m) and a knuckle
     that mimics the arm joint (multiplier 0.5, offset 0.3 rad). -->
<robot name="gripper_mimic">
  <link name="base"/>
  <joint name="arm_joint" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
  </joint>
  <link name="arm">
    <inertial>
      <origin xyz="0.2 0 0.01"/>
      <mass value="1.5"/>
      <inertia ixx="0.002" iyy="0.02" izz="0.021" ixy="0" ixz="0.0004" iyz="0"/>
    </inertial>
  </link>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="arm"/>
    <child link="finger_left"/>
    <origin xyz="0.4 0.01 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="finger_left">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00002" iyy="0.00003" izz="0.00004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="arm"/>
    <child link="finger_right"/>
    <origin xyz="0.4 -0.01 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.04" upper="0" effort="20" velocity="0.2"/>
    <mimic joint="finger_left_joint" multiplier="-1" offset="0.02"/>
  </joint>
  <link name="finger_right">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00002" iyy="0.00003" izz="0.00004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="knuckle_joint" type="revolute">
    <parent link="arm"/>
    <child link="knuckle"/>
    <origin xyz="0.3 0 0.03" rpy="0.2 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
    <mimic joint="arm_joint" multiplier="0.5" offset="0.3"/>
  </joint>
  <link name="knuckle">
    <inertial>
      <origin xyz="0 0.05 0.02"/>
      <mass value="0.3"/>
      <inertia ixx="0.0003" iyy="0.0002" izz="0.0004" ixy="0.00001" ixz="0" iyz="0"/>
    </inertial>
  </link>
</robot>
