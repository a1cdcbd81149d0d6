<?xml version="1.0"?>
<!-- Seed of the URDF fuzzer: every element and attribute urdfdom reads, once. -->
<robot name="every_element">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.04"/>
    </inertial>
    <visual name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/body.obj" scale="1 1 1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="box"><geometry><box size="0.2 0.1 0.05"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><geometry><cylinder radius="0.01" length="0.1"/></geometry><material name="red"><color rgba="1 0 0 1"/></material></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 1.5708 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></collision>
  </link>
  <link name="slider">
    <inertial><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <link name="wheel">
    <inertial><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="5" velocity="3"/>
    <dynamics damping="0.01" friction="0.02"/>
    <safety_controller soft_lower_limit="-1.5" soft_upper_limit="1.5" k_position="10" k_velocity="1"/>
    <calibration rising="0.1" falling="-0.1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="arm"/><child link="slider"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.05" effort="20" velocity="0.5"/>
    <mimic joint="shoulder" multiplier="0.01" offset="0"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="base"/><child link="wheel"/>
    <axis xyz="1 0 0"/>
    <limit effort="1" velocity="10"/>
  </joint>
  <joint name="tip_fixed" type="fixed">
    <parent link="slider"/><child link="tip"/>
    <origin xyz="0 0 0.03"/>
  </joint>
</robot>
