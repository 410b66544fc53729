<?xml version="1.0"?>
<!--
  Franka Emika Panda (7-DOF arm, no hand), plain URDF for the subtask project.

  Kinematics: Franka's published modified (Craig) Denavit-Hartenberg parameters ("Robot and
  interface specifications", Franka Control Interface documentation):
      a_(i-1) = [0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0] m,   d_i = [0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107] m,
      alpha_(i-1) = [0, -pi/2, pi/2, pi/2, -pi/2, pi/2, pi/2, 0],   theta_i = q_i (i = 8: the flange, fixed).
  Each joint origin is that transform: xyz = (a, -d sin(alpha), d cos(alpha)), rpy = (alpha, 0, 0).
  Limits (position [rad], velocity [rad/s], effort [N m]) are the same documentation's.

  Dynamics: the identified and physically feasible parameters of C. Gaz, M. Cognetti, A. Oliva,
  P. Robuffo Giordano, A. De Luca, "Dynamic Identification of the Franka Emika Panda Robot With
  Retrieval of Feasible Parameters Using Penalty-Based Optimization", IEEE RA-L 4(4), 2019,
  tables VIII and IX of its supplementary material (as given in the authors' repository
  marcocognetti/FrankaEmikaPandaDynModel, matlab/ConvertDynPars2VREP/DynPars2VREP.m): mass,
  centre of mass in the link (DH) frame, inertia about the centre of mass with axes parallel to
  the link frame. Link 7 is the arm's own (0.7355 kg), without a hand. Gaz et al. identify
  friction too; it is not modelled here (plant.viscous and plant.coulomb can add some).

  Visuals: plain cylinders along each joint-to-joint segment and around each joint, for viewers
  only; their radii are estimates (robots/README.md).

  Check values (tested): q = 0 puts the flange at (0.088, 0, 0.926) m in panda_link0, pointing
  down; q = [0 -45 0 -135 0 90 45] deg (Franka's "ready" pose) at (0.3069, 0, 0.5903) m.
-->
<robot name="panda">
  <material name="panda_white"><color rgba="0.92 0.92 0.92 1"/></material>

  <link name="panda_link0">
    <visual>
      <origin xyz="0 0 0.1665" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.333"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint1" type="revolute">
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0.003875 0.002081 0" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="7.0337e-01" ixy="-1.3900e-04" ixz="6.7720e-03" iyy="7.0661e-01" iyz="1.9169e-02" izz="9.1170e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint2" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.1750" effort="87"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="7.9620e-03" ixy="-3.9250e-03" ixz="1.0254e-02" iyy="2.8110e-02" iyz="7.0400e-04" izz="2.5995e-02"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 -0.158 0" rpy="0 1.5707963267949 -1.5707963267949"/>
      <geometry><cylinder radius="0.06" length="0.316"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint3" type="revolute">
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="3.7242e-02" ixy="-4.7610e-03" ixz="-1.1396e-02" iyy="3.6155e-02" iyz="-1.2805e-02" izz="1.0830e-02"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.04125 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.06" length="0.0825"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint4" type="revolute">
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.1750" effort="87"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="2.5853e-02" ixy="7.7960e-03" ixz="-1.3320e-03" iyy="1.9552e-02" iyz="8.6410e-03" izz="2.8323e-02"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="-0.04125 0.192 0" rpy="0 1.5707963267949 1.78242313556053"/>
      <geometry><cylinder radius="0.06" length="0.392762332715346"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint5" type="revolute">
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="3.5549e-02" ixy="-2.1170e-03" ixz="-4.0370e-03" iyy="2.9474e-02" iyz="2.2900e-04" izz="8.6270e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint6" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.6100" effort="12"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="1.9640e-03" ixy="1.0900e-04" ixz="-1.1580e-03" iyy="4.3540e-03" iyz="3.4100e-04" izz="5.4330e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.044 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.05" length="0.088"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <joint name="panda_joint7" type="revolute">
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="1.2516e-02" ixy="-4.2800e-04" ixz="-1.1960e-03" iyy="1.0027e-02" iyz="-7.4100e-04" izz="4.8150e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0535" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.107"/></geometry>
      <material name="panda_white"/>
    </visual>
  </link>

  <!-- the flange: d_8 = 0.107 m along joint 7's axis -->
  <joint name="panda_joint8" type="fixed">
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
  </joint>
  <link name="panda_link8"/>
</robot>
