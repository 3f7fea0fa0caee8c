<?xml version="1.0"?>
<!-- tests/urdf/models/tiago_defects.py: derive/models/urdf/diff_drive_base.urdf with TIAGo's
     two defects and a one-joint arm.
     The base: a differential-drive base (derive/models/mobile_ur5.py):
     a box chassis with two driven wheels on one axle and a passive swivel caster behind.
     The chassis frame sits on the axle centre, x forward, z up; the arm mounts on the
     link arm_mount on top of the chassis. Inertias: solid box and solid cylinders. -->
<robot name="tiago_defects">
  <link name="chassis">
    <inertial>
      <origin xyz="-0.05 0 0.05" rpy="0 0 0"/>
      <mass value="20.0"/>
      <!-- 0.6 x 0.4 x 0.15 m box: m/12 (b^2 + c^2) -->
      <inertia ixx="0.304166666667" iyy="0.6375" izz="0.866666666667" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="-0.05 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.6 0.4 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.05 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.6 0.4 0.15"/></geometry>
    </collision>
  </link>

  <!-- Driven wheels: radius 0.1 m, width 0.04 m, 1 kg; cylinder axis along the axle (y). -->
  <joint name="left_wheel_joint" type="continuous">
    <parent link="chassis"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.23 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="1.0"/>
      <!-- about the cylinder's own axes (z along its axis): m (3 r^2 + h^2)/12, m r^2/2 -->
      <inertia ixx="0.00263333333333" iyy="0.00263333333333" izz="0.005" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="chassis"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.23 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.00263333333333" iyy="0.00263333333333" izz="0.005" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
    </collision>
  </link>

  <!-- Passive caster 0.3 m behind the axle: a swivel fork and a 0.05 m wheel trailing it. -->
  <joint name="caster_swivel_joint" type="continuous">
    <parent link="chassis"/>
    <child link="caster_fork"/>
    <origin xyz="-0.3 0 -0.02" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="caster_fork">
    <inertial>
      <origin xyz="-0.01 0 -0.015" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" iyy="0.0001" izz="0.00005" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="caster_wheel_joint" type="continuous">
    <parent link="caster_fork"/>
    <child link="caster_wheel"/>
    <origin xyz="-0.03 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="caster_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00014" iyy="0.00014" izz="0.00025" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </collision>
  </link>

  <!-- Where an arm goes: a frame on the chassis top, 0.15 m ahead of the axle. -->
  <joint name="arm_mount_joint" type="fixed">
    <parent link="chassis"/>
    <child link="arm_mount"/>
    <origin xyz="0.15 0 0.125" rpy="0 0 0"/>
  </joint>
  <link name="arm_mount"/>

  <!-- TIAGo's defects, its numbers: an antenna whose tensor is indefinite by round-off
       (tiago_no_hand.urdf's base_antenna_left_link, principal moments -3.5e-8, 3.5e-8,
       9.1e-8 kg m^2) and a point mass (arm_tool_link: 0.1 kg, zero tensor). -->
  <joint name="antenna_joint" type="fixed">
    <parent link="chassis"/>
    <child link="antenna"/>
    <origin xyz="-0.2 0.15 0.12" rpy="0 0 0"/>
  </joint>
  <link name="antenna">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.000001"/>
      <inertia ixx="0.00000002371" ixy="0.00000006119" ixz="0.00000001179" iyy="0.00000002833" iyz="0.00000000774" izz="0.00000003849"/>
    </inertial>
  </link>
  <!-- A one-joint arm on the mount, its tool a point mass, its link's inertial rotated. -->
  <joint name="shoulder_joint" type="revolute">
    <parent link="arm_mount"/>
    <child link="upper_arm"/>
    <origin xyz="0.05 0 0.02" rpy="0 0.3 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.15 0.01 0.02" rpy="0.4 -0.7 1.1"/>
      <mass value="2.0"/>
      <inertia ixx="0.004" iyy="0.03" izz="0.032" ixy="0.0005" ixz="-0.0003" iyz="0.0002"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="upper_arm"/>
    <child link="tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>
