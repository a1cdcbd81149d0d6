<?xml version="1.0"?>
<!--
  minidog: a small quadruped described the way third-party robots ship (the Unitree A1's layout,
  scaled down), bundled so that the generic path (no <twin> element: a joint-space PD holds the
  joints) stays tested. Not the HyperDog. See models/minidog/README.md.
  SI units; base_link origin at the trunk's centre, x forward, y left, z up. Legs FR, FL, RR, RL.
  Joint angles zero with the leg straight down; a positive thigh angle swings the knee back,
  the calf angle (always negative) bends the foot forward under the hip.
  Ends of the link tree with collision geometry: the four sphere feet (*_foot), and, as on the
  A1, an imu_link with a small box and one shoulder cylinder per leg (*_thigh_shoulder): only
  the feet stand on the ground (the feet rule, sim/README.md "Feet").
  Visual meshes: Collada in millimetres and centimetres with Y up and node transforms, binary
  and ASCII STL, one in millimetres under <mesh scale> (models/minidog/meshes/README.md).
  Inertias are the closed forms of the collision primitives (I = m/12 (b^2 + c^2) for a box,
  m r^2 / 2 and m (3 r^2 + L^2) / 12 for a cylinder, 2/5 m r^2 for a sphere).
  Total mass 3.701 kg: trunk 1.5, imu 0.001, each leg 0.55 (hip 0.15, thigh 0.30, calf 0.08, foot 0.02).
-->
<robot name="minidog">

  <material name="minidog_trunk"><color rgba="0.85 0.85 0.80 1.0"/></material>
  <material name="minidog_motor"><color rgba="0.12 0.12 0.14 1.0"/></material>
  <material name="minidog_leg"><color rgba="0.35 0.38 0.42 1.0"/></material>
  <material name="minidog_foot"><color rgba="0.15 0.15 0.15 1.0"/></material>

  <!-- Trunk: 1.5 kg, box 0.26 x 0.12 x 0.07 m -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0024125" ixy="0" ixz="0" iyy="0.0090625" iyz="0" izz="0.01025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/trunk.dae"/></geometry>
      <material name="minidog_trunk"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.26 0.12 0.07"/></geometry>
    </collision>
  </link>

  <!-- IMU board: 1 g, a 1 cm box inside the trunk (a leaf with collision geometry, not a foot) -->
  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/>
    <child link="imu_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="imu_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1.6667e-08" ixy="0" ixz="0" iyy="1.6667e-08" iyz="0" izz="1.6667e-08"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.01 0.01"/></geometry>
    </collision>
  </link>

  <!-- ===== FR leg (front right), 0.55 kg ===== -->
  <joint name="FR_hip_joint" type="revolute">
    <parent link="base_link"/>
    <child link="FR_hip"/>
    <origin xyz="0.11 -0.045 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Hip motor: 0.15 kg, cylinder along y, r 0.025 m, length 0.03 m -->
  <link name="FR_hip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="3.46875e-05" ixy="0" ixz="0" iyy="4.6875e-05" iyz="0" izz="3.46875e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/hip.stl"/></geometry>
      <material name="minidog_motor"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.03"/></geometry>
    </collision>
  </link>
  <!-- Shoulder: the thigh motor's housing as a massless collision cylinder (as on the A1) -->
  <joint name="FR_thigh_shoulder_joint" type="fixed">
    <parent link="FR_hip"/>
    <child link="FR_thigh_shoulder"/>
    <origin xyz="0 -0.055 0" rpy="0 0 0"/>
  </joint>
  <link name="FR_thigh_shoulder">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.022" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="FR_thigh_joint" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.055 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="3.5" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Thigh: 0.30 kg, box 0.025 x 0.02 x 0.14 m hanging from the thigh axis (the collision box
       is given 0.14 m along its x and turned onto z, as the A1's) -->
  <link name="FR_thigh">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.30"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.000505625" iyz="0" izz="2.5625e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/thigh.dae"/></geometry>
      <material name="minidog_leg"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.14 0.02 0.025"/></geometry>
    </collision>
  </link>
  <joint name="FR_calf_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.9" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Calf: 0.08 kg, cylinder r 0.008 m from the knee to 0.02 m above the foot centre -->
  <link name="FR_calf">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="9.728e-05" ixy="0" ixz="0" iyy="9.728e-05" iyz="0" izz="2.56e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/calf.stl"/></geometry>
      <material name="minidog_leg"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="FR_foot_fixed" type="fixed">
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
  </joint>
  <!-- Foot: 0.02 kg rubber ball, sphere r 0.018 m (its mesh is in millimetres) -->
  <link name="FR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.592e-06" ixy="0" ixz="0" iyy="2.592e-06" iyz="0" izz="2.592e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/foot.stl" scale="0.001 0.001 0.001"/></geometry>
      <material name="minidog_foot"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
    </collision>
  </link>

  <!-- ===== FL leg (front left), 0.55 kg ===== -->
  <joint name="FL_hip_joint" type="revolute">
    <parent link="base_link"/>
    <child link="FL_hip"/>
    <origin xyz="0.11 0.045 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Hip motor: 0.15 kg, cylinder along y, r 0.025 m, length 0.03 m -->
  <link name="FL_hip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="3.46875e-05" ixy="0" ixz="0" iyy="4.6875e-05" iyz="0" izz="3.46875e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/hip.stl"/></geometry>
      <material name="minidog_motor"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.03"/></geometry>
    </collision>
  </link>
  <!-- Shoulder: the thigh motor's housing as a massless collision cylinder (as on the A1) -->
  <joint name="FL_thigh_shoulder_joint" type="fixed">
    <parent link="FL_hip"/>
    <child link="FL_thigh_shoulder"/>
    <origin xyz="0 0.055 0" rpy="0 0 0"/>
  </joint>
  <link name="FL_thigh_shoulder">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.022" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="FL_thigh_joint" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.055 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="3.5" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Thigh: 0.30 kg, box 0.025 x 0.02 x 0.14 m hanging from the thigh axis (the collision box
       is given 0.14 m along its x and turned onto z, as the A1's) -->
  <link name="FL_thigh">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.30"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.000505625" iyz="0" izz="2.5625e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/thigh.dae"/></geometry>
      <material name="minidog_leg"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.14 0.02 0.025"/></geometry>
    </collision>
  </link>
  <joint name="FL_calf_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.9" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Calf: 0.08 kg, cylinder r 0.008 m from the knee to 0.02 m above the foot centre -->
  <link name="FL_calf">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="9.728e-05" ixy="0" ixz="0" iyy="9.728e-05" iyz="0" izz="2.56e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/calf.stl"/></geometry>
      <material name="minidog_leg"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="FL_foot_fixed" type="fixed">
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
  </joint>
  <!-- Foot: 0.02 kg rubber ball, sphere r 0.018 m (its mesh is in millimetres) -->
  <link name="FL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.592e-06" ixy="0" ixz="0" iyy="2.592e-06" iyz="0" izz="2.592e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/foot.stl" scale="0.001 0.001 0.001"/></geometry>
      <material name="minidog_foot"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
    </collision>
  </link>

  <!-- ===== RR leg (rear right), 0.55 kg ===== -->
  <joint name="RR_hip_joint" type="revolute">
    <parent link="base_link"/>
    <child link="RR_hip"/>
    <origin xyz="-0.11 -0.045 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Hip motor: 0.15 kg, cylinder along y, r 0.025 m, length 0.03 m -->
  <link name="RR_hip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="3.46875e-05" ixy="0" ixz="0" iyy="4.6875e-05" iyz="0" izz="3.46875e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/hip.stl"/></geometry>
      <material name="minidog_motor"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.03"/></geometry>
    </collision>
  </link>
  <!-- Shoulder: the thigh motor's housing as a massless collision cylinder (as on the A1) -->
  <joint name="RR_thigh_shoulder_joint" type="fixed">
    <parent link="RR_hip"/>
    <child link="RR_thigh_shoulder"/>
    <origin xyz="0 -0.055 0" rpy="0 0 0"/>
  </joint>
  <link name="RR_thigh_shoulder">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.022" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="RR_thigh_joint" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="0 -0.055 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="3.5" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Thigh: 0.30 kg, box 0.025 x 0.02 x 0.14 m hanging from the thigh axis (the collision box
       is given 0.14 m along its x and turned onto z, as the A1's) -->
  <link name="RR_thigh">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.30"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.000505625" iyz="0" izz="2.5625e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/thigh.dae"/></geometry>
      <material name="minidog_leg"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.14 0.02 0.025"/></geometry>
    </collision>
  </link>
  <joint name="RR_calf_joint" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.9" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Calf: 0.08 kg, cylinder r 0.008 m from the knee to 0.02 m above the foot centre -->
  <link name="RR_calf">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="9.728e-05" ixy="0" ixz="0" iyy="9.728e-05" iyz="0" izz="2.56e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/calf.stl"/></geometry>
      <material name="minidog_leg"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
  </joint>
  <!-- Foot: 0.02 kg rubber ball, sphere r 0.018 m (its mesh is in millimetres) -->
  <link name="RR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.592e-06" ixy="0" ixz="0" iyy="2.592e-06" iyz="0" izz="2.592e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/foot.stl" scale="0.001 0.001 0.001"/></geometry>
      <material name="minidog_foot"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
    </collision>
  </link>

  <!-- ===== RL leg (rear left), 0.55 kg ===== -->
  <joint name="RL_hip_joint" type="revolute">
    <parent link="base_link"/>
    <child link="RL_hip"/>
    <origin xyz="-0.11 0.045 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Hip motor: 0.15 kg, cylinder along y, r 0.025 m, length 0.03 m -->
  <link name="RL_hip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="3.46875e-05" ixy="0" ixz="0" iyy="4.6875e-05" iyz="0" izz="3.46875e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/hip.stl"/></geometry>
      <material name="minidog_motor"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.03"/></geometry>
    </collision>
  </link>
  <!-- Shoulder: the thigh motor's housing as a massless collision cylinder (as on the A1) -->
  <joint name="RL_thigh_shoulder_joint" type="fixed">
    <parent link="RL_hip"/>
    <child link="RL_thigh_shoulder"/>
    <origin xyz="0 0.055 0" rpy="0 0 0"/>
  </joint>
  <link name="RL_thigh_shoulder">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.022" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="RL_thigh_joint" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0 0.055 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="3.5" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Thigh: 0.30 kg, box 0.025 x 0.02 x 0.14 m hanging from the thigh axis (the collision box
       is given 0.14 m along its x and turned onto z, as the A1's) -->
  <link name="RL_thigh">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.30"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.000505625" iyz="0" izz="2.5625e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/thigh.dae"/></geometry>
      <material name="minidog_leg"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.14 0.02 0.025"/></geometry>
    </collision>
  </link>
  <joint name="RL_calf_joint" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.9" effort="15" velocity="20"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <!-- Calf: 0.08 kg, cylinder r 0.008 m from the knee to 0.02 m above the foot centre -->
  <link name="RL_calf">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="9.728e-05" ixy="0" ixz="0" iyy="9.728e-05" iyz="0" izz="2.56e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/calf.stl"/></geometry>
      <material name="minidog_leg"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="RL_foot_fixed" type="fixed">
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
  </joint>
  <!-- Foot: 0.02 kg rubber ball, sphere r 0.018 m (its mesh is in millimetres) -->
  <link name="RL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.592e-06" ixy="0" ixz="0" iyy="2.592e-06" iyz="0" izz="2.592e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://minidog/meshes/foot.stl" scale="0.001 0.001 0.001"/></geometry>
      <material name="minidog_foot"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
    </collision>
  </link>

</robot>
