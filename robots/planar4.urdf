<?xml version="1.0"?>
<!-- planar4: the 4-link planar arm of the sketchmimic paper (reach 6 m), written for sketchmimic.
     The arm moves in the vertical XZ plane: every joint turns about the y axis and gravity (-z)
     loads it. Links are uniform rods of length 1.5 m. Limits are chosen so that fast sketches are
     infeasible: see planar4.limits.json for acceleration limits. Licence: CC0 (written here). -->
<robot name="planar4">
  <link name="base">
    <visual><origin xyz="0 0 -0.15" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.3"/></geometry>
      <material name="base_grey"><color rgba="0.35 0.35 0.38 1"/></material></visual>
    <collision><origin xyz="0 0 -0.15" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.3"/></geometry></collision>
    <inertial><origin xyz="0 0 -0.15"/><mass value="20"/><inertia ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0.5"/></inertial>
  </link>
  <link name="link1">
    <visual><origin xyz="0.75 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.09" length="1.5"/></geometry>
      <material name="link1_colour"><color rgba="0.85 0.45 0.10 1"/></material></visual>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.1350" length="0.2700"/></geometry>
      <material name="joint_grey"><color rgba="0.25 0.25 0.28 1"/></material></visual>
    <collision><origin xyz="0.75 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.09" length="1.5"/></geometry></collision>
    <inertial><origin xyz="0.75 0 0"/><mass value="8.0"/><inertia ixx="0.0324" ixy="0" ixz="0" iyy="1.5162" iyz="0" izz="1.5162"/></inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.9" upper="2.9" velocity="1.5" effort="800"/>
  </joint>
  <link name="link2">
    <visual><origin xyz="0.75 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.075" length="1.5"/></geometry>
      <material name="link2_colour"><color rgba="0.20 0.55 0.85 1"/></material></visual>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.1125" length="0.2250"/></geometry>
      <material name="joint_grey"><color rgba="0.25 0.25 0.28 1"/></material></visual>
    <collision><origin xyz="0.75 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.075" length="1.5"/></geometry></collision>
    <inertial><origin xyz="0.75 0 0"/><mass value="6.0"/><inertia ixx="0.016875" ixy="0" ixz="0" iyy="1.13344" iyz="0" izz="1.13344"/></inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.9" upper="2.9" velocity="1.8" effort="400"/>
  </joint>
  <link name="link3">
    <visual><origin xyz="0.75 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="1.5"/></geometry>
      <material name="link3_colour"><color rgba="0.30 0.70 0.35 1"/></material></visual>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0900" length="0.1800"/></geometry>
      <material name="joint_grey"><color rgba="0.25 0.25 0.28 1"/></material></visual>
    <collision><origin xyz="0.75 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="1.5"/></geometry></collision>
    <inertial><origin xyz="0.75 0 0"/><mass value="4.0"/><inertia ixx="0.0072" ixy="0" ixz="0" iyy="0.7536" iyz="0" izz="0.7536"/></inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.9" upper="2.9" velocity="2.2" effort="160"/>
  </joint>
  <link name="link4">
    <visual><origin xyz="0.75 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="1.5"/></geometry>
      <material name="link4_colour"><color rgba="0.80 0.25 0.45 1"/></material></visual>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0675" length="0.1350"/></geometry>
      <material name="joint_grey"><color rgba="0.25 0.25 0.28 1"/></material></visual>
    <collision><origin xyz="0.75 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="1.5"/></geometry></collision>
    <inertial><origin xyz="0.75 0 0"/><mass value="2.0"/><inertia ixx="0.002025" ixy="0" ixz="0" iyy="0.376013" iyz="0" izz="0.376013"/></inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.9" upper="2.9" velocity="2.6" effort="50"/>
  </joint>
  <link name="tip">
    <visual><geometry><sphere radius="0.07"/></geometry><material name="tip_colour"><color rgba="0.95 0.85 0.2 1"/></material></visual>
    <collision><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <joint name="tip_joint" type="fixed"><parent link="link4"/><child link="tip"/><origin xyz="1.5 0 0" rpy="0 0 0"/></joint>
</robot>
