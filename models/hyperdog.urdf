<?xml version="1.0"?>
<!--
  HyperDog quadruped: the one model file of the twin (see models/README.md).
  SI units (m, kg, rad, N, N·m, s); degrees only where an attribute name says _deg.
  base_link: origin at the body's geometric centre, x forward, y left, z up.
  Legs in the order FR, FL, BR, BL; joint angles zero with the leg straight down.

  Joint dynamics (every joint, small on purpose):
  - revolute joints: damping 0.005 N·m·s/rad, friction 0.01 N·m: the passive bearings and
    linkage only. The servo's own back-EMF and gear friction (servo_type gear_friction_Nm)
    live in the servo model of the <twin> element, so they are not counted twice here.
  - paw joints: damping 0, friction 0: the whole spring-damper (preload, stiffness, damping,
    hard stop) is the <paw> element's; a second damping term here would double-count it.
  Limits: revolute effort 7 N·m (RDS5160 stall torque, paper III-B), velocity 6.981 rad/s
  (60 deg / 0.15 s no-load at 8.4 V, spec); paw effort 300 N (above the 248 N at the hard
  stop), velocity 5 m/s (above the ~3 m/s paw speed of a 0.5 m drop).
-->
<robot name="hyperdog">

  <!-- Materials (names are part of the model's interface, see models/README.md) -->
  <material name="hyperdog_body"><color rgba="0.30 0.32 0.36 1.0"/></material>
  <material name="hyperdog_front"><color rgba="0.95 0.45 0.10 1.0"/></material>
  <material name="hyperdog_servo"><color rgba="0.10 0.10 0.12 1.0"/></material>
  <material name="hyperdog_carbon"><color rgba="0.18 0.18 0.20 1.0"/></material>
  <material name="hyperdog_tpu"><color rgba="0.20 0.45 0.80 1.0"/></material>

  <!-- Body: 1.20 kg (battery, electronics, frame) as a uniform box 0.30 x 0.13 x 0.08 m:
       I = m/12 (b^2 + c^2) per axis -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.20"/>
      <inertia ixx="0.00233" ixy="0" ixz="0" iyy="0.00964" iyz="0" izz="0.01069"/>
    </inertial>
    <visual name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/body.obj"/></geometry>
      <material name="hyperdog_body"/>
    </visual>
    <visual name="head">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/head.obj"/></geometry>
      <material name="hyperdog_front"/>
    </visual>
    <collision name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.30 0.13 0.08"/></geometry>
    </collision>
  </link>

  <!-- ===== FR leg (front right: f = +1, s = -1), 0.95 kg ===== -->

  <!-- Hip link: 0.60 kg (hip, upper-leg and knee servos 3 x 0.150 kg + bracket 0.15 kg) as a
       solid cylinder along y, r 0.030 m, length 0.104 m (hip axis to upper-leg axis), COM at
       its middle: I_yy = m r^2 / 2, I_xx = I_zz = m (3 r^2 + L^2) / 12 -->
  <link name="FR_hip_link">
    <inertial>
      <origin xyz="0 -0.052 0" rpy="0 0 0"/>
      <mass value="0.60"/>
      <inertia ixx="0.0006758" ixy="0" ixz="0" iyy="0.00027" iyz="0" izz="0.0006758"/>
    </inertial>
    <visual name="FR_hip">
      <origin xyz="0 0 0" rpy="0 0 3.14159265"/>
      <geometry><mesh filename="meshes/hip.obj"/></geometry>
      <material name="hyperdog_servo"/>
    </visual>
    <collision name="FR_hip">
      <origin xyz="0 -0.052 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.030" length="0.104"/></geometry>
    </collision>
  </link>

  <joint name="FR_hip_joint" type="revolute">
    <parent link="base_link"/>
    <child link="FR_hip_link"/>
    <origin xyz="0.175 -0.066 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5707963" upper="1.5707963" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Upper leg: 0.20 kg as a solid cylinder along z, r 0.015 m, length 0.150 m, COM at its
       middle: I_zz = m r^2 / 2, I_xx = I_yy = m (3 r^2 + L^2) / 12 -->
  <link name="FR_upper_link">
    <inertial>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <mass value="0.20"/>
      <inertia ixx="0.00038625" ixy="0" ixz="0" iyy="0.00038625" iyz="0" izz="0.0000225"/>
    </inertial>
    <visual name="FR_upper">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/upper_leg.obj"/></geometry>
      <material name="hyperdog_carbon"/>
    </visual>
    <collision name="FR_upper">
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.150"/></geometry>
    </collision>
  </link>

  <joint name="FR_upper_joint" type="revolute">
    <parent link="FR_hip_link"/>
    <child link="FR_upper_link"/>
    <origin xyz="0 -0.104 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217305" upper="2.9670597" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Lower leg: 0.12 kg (carbon link + spring-damper barrel) as a solid cylinder along z,
       r 0.012 m, length 0.150 m (knee to paw centre), COM at its middle. Its collision
       cylinder stops at z = -0.130 m, the top of the paw sphere, so the ground meets the paw. -->
  <link name="FR_lower_link">
    <inertial>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00022932" ixy="0" ixz="0" iyy="0.00022932" iyz="0" izz="0.00000864"/>
    </inertial>
    <visual name="FR_lower">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/lower_leg.obj"/></geometry>
      <material name="hyperdog_carbon"/>
    </visual>
    <collision name="FR_lower">
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.130"/></geometry>
    </collision>
  </link>

  <joint name="FR_lower_joint" type="revolute">
    <parent link="FR_upper_link"/>
    <child link="FR_lower_link"/>
    <origin xyz="0 0 -0.150" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.5235988" upper="2.2689280" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Paw: 0.03 kg TPU ball as a solid sphere r 0.020 m at the link origin: I = 2 m r^2 / 5 -->
  <link name="FR_paw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="0.0000048" ixy="0" ixz="0" iyy="0.0000048" iyz="0" izz="0.0000048"/>
    </inertial>
    <visual name="FR_paw">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/paw.obj"/></geometry>
      <material name="hyperdog_tpu"/>
    </visual>
    <collision name="FR_paw">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.020"/></geometry>
    </collision>
  </link>

  <!-- Paw spring: coordinate = compression (0 = resting on the preload stop, +0.010 m = hard
       stop, positive toward the knee); the force law is FR's <paw> in <twin> -->
  <joint name="FR_paw_joint" type="prismatic">
    <parent link="FR_lower_link"/>
    <child link="FR_paw_link"/>
    <origin xyz="0 0 -0.150" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.010" effort="300" velocity="5.0"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- ===== FL leg (front left: f = +1, s = +1), 0.95 kg ===== -->

  <!-- Hip link: 0.60 kg (hip, upper-leg and knee servos 3 x 0.150 kg + bracket 0.15 kg) as a
       solid cylinder along y, r 0.030 m, length 0.104 m (hip axis to upper-leg axis), COM at
       its middle: I_yy = m r^2 / 2, I_xx = I_zz = m (3 r^2 + L^2) / 12 -->
  <link name="FL_hip_link">
    <inertial>
      <origin xyz="0 0.052 0" rpy="0 0 0"/>
      <mass value="0.60"/>
      <inertia ixx="0.0006758" ixy="0" ixz="0" iyy="0.00027" iyz="0" izz="0.0006758"/>
    </inertial>
    <visual name="FL_hip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/hip.obj"/></geometry>
      <material name="hyperdog_servo"/>
    </visual>
    <collision name="FL_hip">
      <origin xyz="0 0.052 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.030" length="0.104"/></geometry>
    </collision>
  </link>

  <joint name="FL_hip_joint" type="revolute">
    <parent link="base_link"/>
    <child link="FL_hip_link"/>
    <origin xyz="0.175 0.066 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5707963" upper="1.5707963" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Upper leg: 0.20 kg as a solid cylinder along z, r 0.015 m, length 0.150 m, COM at its
       middle: I_zz = m r^2 / 2, I_xx = I_yy = m (3 r^2 + L^2) / 12 -->
  <link name="FL_upper_link">
    <inertial>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <mass value="0.20"/>
      <inertia ixx="0.00038625" ixy="0" ixz="0" iyy="0.00038625" iyz="0" izz="0.0000225"/>
    </inertial>
    <visual name="FL_upper">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/upper_leg.obj"/></geometry>
      <material name="hyperdog_carbon"/>
    </visual>
    <collision name="FL_upper">
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.150"/></geometry>
    </collision>
  </link>

  <joint name="FL_upper_joint" type="revolute">
    <parent link="FL_hip_link"/>
    <child link="FL_upper_link"/>
    <origin xyz="0 0.104 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217305" upper="2.9670597" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Lower leg: 0.12 kg (carbon link + spring-damper barrel) as a solid cylinder along z,
       r 0.012 m, length 0.150 m (knee to paw centre), COM at its middle. Its collision
       cylinder stops at z = -0.130 m, the top of the paw sphere, so the ground meets the paw. -->
  <link name="FL_lower_link">
    <inertial>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00022932" ixy="0" ixz="0" iyy="0.00022932" iyz="0" izz="0.00000864"/>
    </inertial>
    <visual name="FL_lower">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/lower_leg.obj"/></geometry>
      <material name="hyperdog_carbon"/>
    </visual>
    <collision name="FL_lower">
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.130"/></geometry>
    </collision>
  </link>

  <joint name="FL_lower_joint" type="revolute">
    <parent link="FL_upper_link"/>
    <child link="FL_lower_link"/>
    <origin xyz="0 0 -0.150" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.5235988" upper="2.2689280" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Paw: 0.03 kg TPU ball as a solid sphere r 0.020 m at the link origin: I = 2 m r^2 / 5 -->
  <link name="FL_paw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="0.0000048" ixy="0" ixz="0" iyy="0.0000048" iyz="0" izz="0.0000048"/>
    </inertial>
    <visual name="FL_paw">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/paw.obj"/></geometry>
      <material name="hyperdog_tpu"/>
    </visual>
    <collision name="FL_paw">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.020"/></geometry>
    </collision>
  </link>

  <!-- Paw spring: coordinate = compression (0 = resting on the preload stop, +0.010 m = hard
       stop, positive toward the knee); the force law is FL's <paw> in <twin> -->
  <joint name="FL_paw_joint" type="prismatic">
    <parent link="FL_lower_link"/>
    <child link="FL_paw_link"/>
    <origin xyz="0 0 -0.150" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.010" effort="300" velocity="5.0"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- ===== BR leg (back right: f = -1, s = -1), 0.95 kg ===== -->

  <!-- Hip link: 0.60 kg (hip, upper-leg and knee servos 3 x 0.150 kg + bracket 0.15 kg) as a
       solid cylinder along y, r 0.030 m, length 0.104 m (hip axis to upper-leg axis), COM at
       its middle: I_yy = m r^2 / 2, I_xx = I_zz = m (3 r^2 + L^2) / 12 -->
  <link name="BR_hip_link">
    <inertial>
      <origin xyz="0 -0.052 0" rpy="0 0 0"/>
      <mass value="0.60"/>
      <inertia ixx="0.0006758" ixy="0" ixz="0" iyy="0.00027" iyz="0" izz="0.0006758"/>
    </inertial>
    <visual name="BR_hip">
      <origin xyz="0 0 0" rpy="0 0 3.14159265"/>
      <geometry><mesh filename="meshes/hip.obj"/></geometry>
      <material name="hyperdog_servo"/>
    </visual>
    <collision name="BR_hip">
      <origin xyz="0 -0.052 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.030" length="0.104"/></geometry>
    </collision>
  </link>

  <joint name="BR_hip_joint" type="revolute">
    <parent link="base_link"/>
    <child link="BR_hip_link"/>
    <origin xyz="-0.175 -0.066 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5707963" upper="1.5707963" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Upper leg: 0.20 kg as a solid cylinder along z, r 0.015 m, length 0.150 m, COM at its
       middle: I_zz = m r^2 / 2, I_xx = I_yy = m (3 r^2 + L^2) / 12 -->
  <link name="BR_upper_link">
    <inertial>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <mass value="0.20"/>
      <inertia ixx="0.00038625" ixy="0" ixz="0" iyy="0.00038625" iyz="0" izz="0.0000225"/>
    </inertial>
    <visual name="BR_upper">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/upper_leg.obj"/></geometry>
      <material name="hyperdog_carbon"/>
    </visual>
    <collision name="BR_upper">
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.150"/></geometry>
    </collision>
  </link>

  <joint name="BR_upper_joint" type="revolute">
    <parent link="BR_hip_link"/>
    <child link="BR_upper_link"/>
    <origin xyz="0 -0.104 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217305" upper="2.9670597" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Lower leg: 0.12 kg (carbon link + spring-damper barrel) as a solid cylinder along z,
       r 0.012 m, length 0.150 m (knee to paw centre), COM at its middle. Its collision
       cylinder stops at z = -0.130 m, the top of the paw sphere, so the ground meets the paw. -->
  <link name="BR_lower_link">
    <inertial>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00022932" ixy="0" ixz="0" iyy="0.00022932" iyz="0" izz="0.00000864"/>
    </inertial>
    <visual name="BR_lower">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/lower_leg.obj"/></geometry>
      <material name="hyperdog_carbon"/>
    </visual>
    <collision name="BR_lower">
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.130"/></geometry>
    </collision>
  </link>

  <joint name="BR_lower_joint" type="revolute">
    <parent link="BR_upper_link"/>
    <child link="BR_lower_link"/>
    <origin xyz="0 0 -0.150" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.5235988" upper="2.2689280" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Paw: 0.03 kg TPU ball as a solid sphere r 0.020 m at the link origin: I = 2 m r^2 / 5 -->
  <link name="BR_paw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="0.0000048" ixy="0" ixz="0" iyy="0.0000048" iyz="0" izz="0.0000048"/>
    </inertial>
    <visual name="BR_paw">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/paw.obj"/></geometry>
      <material name="hyperdog_tpu"/>
    </visual>
    <collision name="BR_paw">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.020"/></geometry>
    </collision>
  </link>

  <!-- Paw spring: coordinate = compression (0 = resting on the preload stop, +0.010 m = hard
       stop, positive toward the knee); the force law is BR's <paw> in <twin> -->
  <joint name="BR_paw_joint" type="prismatic">
    <parent link="BR_lower_link"/>
    <child link="BR_paw_link"/>
    <origin xyz="0 0 -0.150" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.010" effort="300" velocity="5.0"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- ===== BL leg (back left: f = -1, s = +1), 0.95 kg ===== -->

  <!-- Hip link: 0.60 kg (hip, upper-leg and knee servos 3 x 0.150 kg + bracket 0.15 kg) as a
       solid cylinder along y, r 0.030 m, length 0.104 m (hip axis to upper-leg axis), COM at
       its middle: I_yy = m r^2 / 2, I_xx = I_zz = m (3 r^2 + L^2) / 12 -->
  <link name="BL_hip_link">
    <inertial>
      <origin xyz="0 0.052 0" rpy="0 0 0"/>
      <mass value="0.60"/>
      <inertia ixx="0.0006758" ixy="0" ixz="0" iyy="0.00027" iyz="0" izz="0.0006758"/>
    </inertial>
    <visual name="BL_hip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/hip.obj"/></geometry>
      <material name="hyperdog_servo"/>
    </visual>
    <collision name="BL_hip">
      <origin xyz="0 0.052 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.030" length="0.104"/></geometry>
    </collision>
  </link>

  <joint name="BL_hip_joint" type="revolute">
    <parent link="base_link"/>
    <child link="BL_hip_link"/>
    <origin xyz="-0.175 0.066 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5707963" upper="1.5707963" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Upper leg: 0.20 kg as a solid cylinder along z, r 0.015 m, length 0.150 m, COM at its
       middle: I_zz = m r^2 / 2, I_xx = I_yy = m (3 r^2 + L^2) / 12 -->
  <link name="BL_upper_link">
    <inertial>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <mass value="0.20"/>
      <inertia ixx="0.00038625" ixy="0" ixz="0" iyy="0.00038625" iyz="0" izz="0.0000225"/>
    </inertial>
    <visual name="BL_upper">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/upper_leg.obj"/></geometry>
      <material name="hyperdog_carbon"/>
    </visual>
    <collision name="BL_upper">
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.150"/></geometry>
    </collision>
  </link>

  <joint name="BL_upper_joint" type="revolute">
    <parent link="BL_hip_link"/>
    <child link="BL_upper_link"/>
    <origin xyz="0 0.104 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217305" upper="2.9670597" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Lower leg: 0.12 kg (carbon link + spring-damper barrel) as a solid cylinder along z,
       r 0.012 m, length 0.150 m (knee to paw centre), COM at its middle. Its collision
       cylinder stops at z = -0.130 m, the top of the paw sphere, so the ground meets the paw. -->
  <link name="BL_lower_link">
    <inertial>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00022932" ixy="0" ixz="0" iyy="0.00022932" iyz="0" izz="0.00000864"/>
    </inertial>
    <visual name="BL_lower">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/lower_leg.obj"/></geometry>
      <material name="hyperdog_carbon"/>
    </visual>
    <collision name="BL_lower">
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.130"/></geometry>
    </collision>
  </link>

  <joint name="BL_lower_joint" type="revolute">
    <parent link="BL_upper_link"/>
    <child link="BL_lower_link"/>
    <origin xyz="0 0 -0.150" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.5235988" upper="2.2689280" effort="7.0" velocity="6.981"/>
    <dynamics damping="0.005" friction="0.01"/>
  </joint>

  <!-- Paw: 0.03 kg TPU ball as a solid sphere r 0.020 m at the link origin: I = 2 m r^2 / 5 -->
  <link name="BL_paw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="0.0000048" ixy="0" ixz="0" iyy="0.0000048" iyz="0" izz="0.0000048"/>
    </inertial>
    <visual name="BL_paw">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/paw.obj"/></geometry>
      <material name="hyperdog_tpu"/>
    </visual>
    <collision name="BL_paw">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.020"/></geometry>
    </collision>
  </link>

  <!-- Paw spring: coordinate = compression (0 = resting on the preload stop, +0.010 m = hard
       stop, positive toward the knee); the force law is BL's <paw> in <twin> -->
  <joint name="BL_paw_joint" type="prismatic">
    <parent link="BL_lower_link"/>
    <child link="BL_paw_link"/>
    <origin xyz="0 0 -0.150" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.010" effort="300" velocity="5.0"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- ===== Twin extension (schema: models/README.md); urdfdom ignores it ===== -->
  <twin version="1">
    <!-- Servo model. stall torque, voltage, current, mass: paper III-B; no-load speed: spec
         (typical for the class at 8.4 V); the rest typical for a 20 kg·cm-class digital
         servo. current_limit_A is the paper's 2.5 A, off by default (spec). -->
    <servo_type name="RDS5160"
        stall_torque_Nm="7.0" no_load_speed_s_per_60deg="0.15" nominal_voltage_V="8.4"
        idle_current_A="0.15" current_limit_A="2.5" current_limit_enabled="false"
        deadband_deg="0.3" full_drive_error_deg="4.0" gear_friction_Nm="0.05"
        pot_resolution_deg="0.25" mass_kg="0.150"
        source="paper III-B: stall_torque, nominal_voltage, current_limit, mass; spec: no_load_speed; typical for the class: idle_current, deadband, full_drive_error, gear_friction, pot_resolution"/>

    <!-- PWM driver: 25 MHz internal oscillator (PCA9685 datasheet), 50 Hz frames, 12 bit -->
    <pwm chip="PCA9685" oscillator_Hz="25000000" frequency_Hz="50" resolution_counts="4096"
        source="spec: chip, 50 Hz, 12 bit; datasheet: oscillator"/>

    <!-- Servo calibration, in servo space: pulse_us = center_us + direction * us_per_deg *
         (servo_deg - center_deg), clamped to min_us..max_us. 500..2500 us over 270 deg
         = 7.4074 us/deg (typical for the class, spec). Centre angles: hip 0 deg, upper 50 deg
         (middle of -70..170), knee servo 90 deg. Ranges (servo travel = centre +-135 deg):
           hip   -90..90 deg        -> 833..2167 us
           upper -70..170 deg       -> 611..2389 us
           knee  servo angle upper + lower; the travel covers -45..225 deg; the joint box
                 gives -40..300 deg, of which the part above 225 deg (upper leg swung far
                 back with a strongly bent knee) is outside the servo's travel. Every
                 reachable paw target 0.08..0.26 m below the upper-leg axis and within
                 +-0.20 m fore-aft (all stance and swing poses) needs -26..118 deg
                 -> 644..1706 us (test KneeServoCoversTheWorkspace). -->
    <servo joint="FR_hip_joint" type="RDS5160" channel="0"
        center_us="1500" us_per_deg="7.4074" center_deg="0" direction="1"
        min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="FR_upper_joint" type="RDS5160" channel="1"
        center_us="1500" us_per_deg="7.4074" center_deg="50" direction="1"
        min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="FR_lower_joint" type="RDS5160" channel="2" linkage="knee"
        upper_joint="FR_upper_joint" center_us="1500" us_per_deg="7.4074" center_deg="90"
        direction="1" min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="FL_hip_joint" type="RDS5160" channel="3"
        center_us="1500" us_per_deg="7.4074" center_deg="0" direction="1"
        min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="FL_upper_joint" type="RDS5160" channel="4"
        center_us="1500" us_per_deg="7.4074" center_deg="50" direction="1"
        min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="FL_lower_joint" type="RDS5160" channel="5" linkage="knee"
        upper_joint="FL_upper_joint" center_us="1500" us_per_deg="7.4074" center_deg="90"
        direction="1" min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="BR_hip_joint" type="RDS5160" channel="6"
        center_us="1500" us_per_deg="7.4074" center_deg="0" direction="1"
        min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="BR_upper_joint" type="RDS5160" channel="7"
        center_us="1500" us_per_deg="7.4074" center_deg="50" direction="1"
        min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="BR_lower_joint" type="RDS5160" channel="8" linkage="knee"
        upper_joint="BR_upper_joint" center_us="1500" us_per_deg="7.4074" center_deg="90"
        direction="1" min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="BL_hip_joint" type="RDS5160" channel="9"
        center_us="1500" us_per_deg="7.4074" center_deg="0" direction="1"
        min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="BL_upper_joint" type="RDS5160" channel="10"
        center_us="1500" us_per_deg="7.4074" center_deg="50" direction="1"
        min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>
    <servo joint="BL_lower_joint" type="RDS5160" channel="11" linkage="knee"
        upper_joint="BL_upper_joint" center_us="1500" us_per_deg="7.4074" center_deg="90"
        direction="1" min_us="500" max_us="2500" source="spec: 500..2500 us over 270 deg; derived: centre"/>

    <!-- Paw spring-damper. preload 148 N, 0.1 mm/N (= 10000 N/m), travel 10 mm: paper
         Table I. Damping and the hard stop's stiffness are not in the paper: assumed
         (150 N·s/m damps a paw impact within a few ms; 2e6 N/m keeps the stop within 0.1 mm
         at 200 N beyond it). -->
    <paw joint="FR_paw_joint" preload_N="148" stiffness_N_per_m="10000" travel_m="0.010"
        damping_Ns_per_m="150" stop_stiffness_N_per_m="2000000"
        source="paper Table I: preload, stiffness, travel; assumed: damping, stop_stiffness"/>
    <paw joint="FL_paw_joint" preload_N="148" stiffness_N_per_m="10000" travel_m="0.010"
        damping_Ns_per_m="150" stop_stiffness_N_per_m="2000000"
        source="paper Table I: preload, stiffness, travel; assumed: damping, stop_stiffness"/>
    <paw joint="BR_paw_joint" preload_N="148" stiffness_N_per_m="10000" travel_m="0.010"
        damping_Ns_per_m="150" stop_stiffness_N_per_m="2000000"
        source="paper Table I: preload, stiffness, travel; assumed: damping, stop_stiffness"/>
    <paw joint="BL_paw_joint" preload_N="148" stiffness_N_per_m="10000" travel_m="0.010"
        damping_Ns_per_m="150" stop_stiffness_N_per_m="2000000"
        source="paper Table I: preload, stiffness, travel; assumed: damping, stop_stiffness"/>

    <!-- Battery: 2S Li-ion, 8.4 V full, 8.8 Ah (paper); 3.2 V/cell empty and 60 mOhm pack
         resistance typical for the class; the pack's protection cuts off at 3.2 V a cell under
         load (typical range 3.0-3.2 V), so the charge left below that at the load's voltage
         drop is not usable -->
    <battery capacity_Ah="8.8" full_V="8.4" empty_V="6.4" internal_resistance_ohm="0.06"
        initial_soc="1.0" cutoff_V="6.4"
        source="paper: capacity, full; typical for the class: empty, resistance, cutoff; scenario default: initial_soc"/>

    <!-- Electronics on the same pack (paper section III; typical figures of the parts, not
         fitted to any runtime): NVIDIA Jetson Nano in its 5 W power mode (the other standard
         mode is 10 W; idle about 2 W), STM32F4 Discovery board about 0.4 W, PCA9685 + GY-91 +
         12 current sensors under 0.2 W together, buck regulators to 5 V / 3.3 V 85-90 %
         efficient -->
    <electronics computer_W="5.0" mcu_W="0.4" peripherals_W="0.2" regulator_efficiency="0.87"
        source="typical figures of the parts: Jetson Nano 5 W mode, STM32F4 Discovery, PCA9685 + GY-91 + current sensors, buck regulators"/>

    <!-- IMU on the body (paper: 10-DoF IMU); rate and noise typical for a MEMS IMU -->
    <imu link="base_link" rate_Hz="500" accel_noise_mps2="0.02" gyro_noise_radps="0.002"
        orientation_noise_rad="0.002" source="typical for the class"/>

    <!-- One current sensor per servo (paper); range, ADC and noise typical for the class -->
    <current_sensor range_A="10" adc_bits="12" noise_A="0.02" source="typical for the class"/>

    <!-- The controller's legs, in order FR, FL, BR, BL -->
    <leg name="FR" hip_joint="FR_hip_joint" upper_joint="FR_upper_joint"
        lower_joint="FR_lower_joint" paw_joint="FR_paw_joint" paw_link="FR_paw_link"/>
    <leg name="FL" hip_joint="FL_hip_joint" upper_joint="FL_upper_joint"
        lower_joint="FL_lower_joint" paw_joint="FL_paw_joint" paw_link="FL_paw_link"/>
    <leg name="BR" hip_joint="BR_hip_joint" upper_joint="BR_upper_joint"
        lower_joint="BR_lower_joint" paw_joint="BR_paw_joint" paw_link="BR_paw_link"/>
    <leg name="BL" hip_joint="BL_hip_joint" upper_joint="BL_upper_joint"
        lower_joint="BL_lower_joint" paw_joint="BL_paw_joint" paw_link="BL_paw_link"/>

    <!-- Gait geometry: neutral paw x under the hips (upstream controller, spec) -->
    <gait neutral_x_front_m="-0.010" neutral_x_back_m="-0.070" source="spec (upstream gait)"/>
  </twin>
</robot>
