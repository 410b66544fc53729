<?xml version="1.0"?>
<!--
  SCHUNK LWA 4D (7-DOF LWA4 arm), plain URDF for the subtask project.

  Kinematics: the current public description (ipa320/schunk_modular_robotics,
  schunk_description/urdf/lwa4d, default "DH" axis setting: every axis is +z of its joint frame).
  Position limits are the hardware limits minus a 0.02 rad safety margin; velocity [rad/s] and
  effort [N m] limits are SCHUNK's.

  INERTIALS ARE APPROXIMATIONS. The public files carry placeholders only; the values below are the
  2014 description's rough cylinder/sphere estimates, re-expressed in the current link frames
  (centre of mass on each link's z axis, inertia about the centre of mass, axes parallel to the
  link frame, products of inertia zero). Moving links total 11.95 kg. Replace them with
  identified values before trusting torques on hardware.

  Visuals: plain cylinders along each joint-to-joint segment and around each joint, for viewers
  only; their radii are estimates (robots/README.md).

  Check values: q = 0 puts the flange at (0, 0, 0.9734) m in arm_base_link;
  q = [0 -25 0 -35 0 0 0] deg puts it at (-0.4897, 0, 0.7400) m.
-->
<robot name="lwa4d">
  <material name="schunk_grey"><color rgba="0.62 0.64 0.68 1"/></material>

  <link name="arm_base_link"/>

  <joint name="arm_1_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="arm_base_link"/>
    <child link="arm_1_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.121593" upper="3.121593" velocity="0.43633" effort="216"/>
  </joint>
  <link name="arm_1_link">
    <inertial>
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <mass value="3.6"/>
      <inertia ixx="0.00999" ixy="0" ixz="0" iyy="0.00999" iyz="0" izz="0.00648"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="schunk_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.24"/></geometry>
      <material name="schunk_grey"/>
    </visual>
  </link>

  <joint name="arm_2_joint" type="revolute">
    <origin xyz="0 0 0.240" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <parent link="arm_1_link"/>
    <child link="arm_2_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.12" upper="2.12" velocity="0.43633" effort="216"/>
  </joint>
  <link name="arm_2_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.00555" ixy="0" ixz="0" iyy="0.00555" iyz="0" izz="0.0036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="schunk_grey"/>
    </visual>
  </link>

  <joint name="arm_3_joint" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <parent link="arm_2_link"/>
    <child link="arm_3_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.121593" upper="3.121593" velocity="0.4189" effort="81.5"/>
  </joint>
  <link name="arm_3_link">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0084667" ixy="0" ixz="0" iyy="0.0084667" iyz="0" izz="0.0036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="schunk_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.164" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.328"/></geometry>
      <material name="schunk_grey"/>
    </visual>
  </link>

  <joint name="arm_4_joint" type="revolute">
    <origin xyz="0 0 0.328" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <parent link="arm_3_link"/>
    <child link="arm_4_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.16" upper="2.16" velocity="0.4189" effort="81.5"/>
  </joint>
  <link name="arm_4_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00333" ixy="0" ixz="0" iyy="0.00333" iyz="0" izz="0.00216"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="schunk_grey"/>
    </visual>
  </link>

  <joint name="arm_5_joint" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <parent link="arm_4_link"/>
    <child link="arm_5_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.121593" upper="3.121593" velocity="0.43633" effort="20.7"/>
  </joint>
  <link name="arm_5_link">
    <inertial>
      <origin xyz="0 0 0.18" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00333" ixy="0" ixz="0" iyy="0.00333" iyz="0" izz="0.00216"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="schunk_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.1615" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.323"/></geometry>
      <material name="schunk_grey"/>
    </visual>
  </link>

  <joint name="arm_6_joint" type="revolute">
    <origin xyz="0 0 0.323" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <parent link="arm_5_link"/>
    <child link="arm_6_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.07" upper="2.07" velocity="1.2566" effort="15"/>
  </joint>
  <link name="arm_6_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.0019" ixy="0" ixz="0" iyy="0.0019" iyz="0" izz="0.0019"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="schunk_grey"/>
    </visual>
  </link>

  <joint name="arm_7_joint" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <parent link="arm_6_link"/>
    <child link="arm_7_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.94" upper="2.94" velocity="1.2566" effort="15"/>
  </joint>
  <link name="arm_7_link">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.63542e-05" ixy="0" ixz="0" iyy="1.63542e-05" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
      <material name="schunk_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0412" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.0824"/></geometry>
      <material name="schunk_grey"/>
    </visual>
  </link>

  <!-- The tool flange: the end-effector frame E without a tool. -->
  <joint name="arm_flange_joint" type="fixed">
    <origin xyz="0 0 0.0824" rpy="0 0 0"/>
    <parent link="arm_7_link"/>
    <child link="arm_flange_link"/>
  </joint>
  <link name="arm_flange_link"/>
</robot>
