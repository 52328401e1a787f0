<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT
     A five-finger robot hand for Haptic Explorer, written by the project with simple geometry.
     Its kinematics follow the published dimensions of the Shadow Dexterous Hand (E series):
     the knuckles on the palm, the phalanx lengths (45, 25 and 26 mm; the thumb 38, 32 and
     27.5 mm), the joint ranges, and the distal joints coupled to the middle ones (J1 follows
     J2). No wrist joints: the root link is the palm, z along the fingers, the palm facing -y,
     x towards the thumb. 22 joints, 18 of them independent. Metres and radians.
     The fingertip links, thumb first, are in five-finger-robot.tips.yaml beside this file. -->
<robot name="hx_five_finger_robot">
  <material name="shell"><color rgba="0.78 0.8 0.84 1"/></material>
  <material name="joint"><color rgba="0.25 0.27 0.3 1"/></material>
  <material name="pad"><color rgba="0.2 0.45 0.95 1"/></material>
  <link name="palm">
    <visual><origin xyz="0 0 0.0495" rpy="0 0 0"/><geometry><box size="0.084 0.022 0.099"/></geometry><material name="shell"/></visual>
  </link>
  <link name="th_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.024 0.02 0.03"/></geometry><material name="shell"/></visual>
  </link>
  <link name="th_proximal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.011"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.019" rpy="0 0 0"/><geometry><cylinder radius="0.0105" length="0.038"/></geometry><material name="shell"/></visual>
  </link>
  <link name="th_hub">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0102"/></geometry><material name="joint"/></visual>
  </link>
  <link name="th_middle">
    <visual><origin xyz="0 0 0.016" rpy="0 0 0"/><geometry><cylinder radius="0.0098" length="0.032"/></geometry><material name="shell"/></visual>
  </link>
  <link name="th_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0096"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.01375" rpy="0 0 0"/><geometry><cylinder radius="0.0092" length="0.0275"/></geometry><material name="shell"/></visual>
  </link>
  <link name="th_tip">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.004"/></geometry><material name="pad"/></visual>
  </link>
  <joint name="th_j5" type="revolute">
    <parent link="palm"/><child link="th_base"/>
    <origin xyz="0.034 -0.0085 0.029" rpy="0 0.785398 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.047198" upper="1.047198" effort="2" velocity="2"/>
  </joint>
  <joint name="th_j4" type="revolute">
    <parent link="th_base"/><child link="th_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.221730" effort="2" velocity="2"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_proximal"/><child link="th_hub"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.209440" upper="0.209440" effort="2" velocity="2"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_hub"/><child link="th_middle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="2" velocity="2"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_middle"/><child link="th_distal"/>
    <origin xyz="0 0 0.032" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.570796" effort="2" velocity="2"/>
  </joint>
  <joint name="th_tip_fixed" type="fixed"><parent link="th_distal"/><child link="th_tip"/><origin xyz="0 -0.006 0.0215"/></joint>
  <link name="ff_knuckle">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0105"/></geometry><material name="joint"/></visual>
  </link>
  <link name="ff_proximal">
    <visual><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.045"/></geometry><material name="shell"/></visual>
  </link>
  <link name="ff_middle">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0098"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.0125" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.025"/></geometry><material name="shell"/></visual>
  </link>
  <link name="ff_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0095"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.013" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.026"/></geometry><material name="shell"/></visual>
  </link>
  <link name="ff_tip">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.004"/></geometry><material name="pad"/></visual>
  </link>
  <joint name="ff_j4" type="revolute">
    <parent link="palm"/><child link="ff_knuckle"/>
    <origin xyz="0.033 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2" velocity="2"/>
  </joint>
  <joint name="ff_j3" type="revolute">
    <parent link="ff_knuckle"/><child link="ff_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.570796" effort="2" velocity="2"/>
  </joint>
  <joint name="ff_j2" type="revolute">
    <parent link="ff_proximal"/><child link="ff_middle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.570796" effort="2" velocity="2"/>
  </joint>
  <joint name="ff_j1" type="revolute">
    <parent link="ff_middle"/><child link="ff_distal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.570796" effort="2" velocity="2"/>
    <mimic joint="ff_j2" multiplier="1" offset="0"/>
  </joint>
  <joint name="ff_tip_fixed" type="fixed"><parent link="ff_distal"/><child link="ff_tip"/><origin xyz="0 -0.006 0.02"/></joint>
  <link name="mf_knuckle">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0105"/></geometry><material name="joint"/></visual>
  </link>
  <link name="mf_proximal">
    <visual><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.045"/></geometry><material name="shell"/></visual>
  </link>
  <link name="mf_middle">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0098"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.0125" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.025"/></geometry><material name="shell"/></visual>
  </link>
  <link name="mf_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0095"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.013" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.026"/></geometry><material name="shell"/></visual>
  </link>
  <link name="mf_tip">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.004"/></geometry><material name="pad"/></visual>
  </link>
  <joint name="mf_j4" type="revolute">
    <parent link="palm"/><child link="mf_knuckle"/>
    <origin xyz="0.011 0 0.099" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2" velocity="2"/>
  </joint>
  <joint name="mf_j3" type="revolute">
    <parent link="mf_knuckle"/><child link="mf_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.570796" effort="2" velocity="2"/>
  </joint>
  <joint name="mf_j2" type="revolute">
    <parent link="mf_proximal"/><child link="mf_middle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.570796" effort="2" velocity="2"/>
  </joint>
  <joint name="mf_j1" type="revolute">
    <parent link="mf_middle"/><child link="mf_distal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.570796" effort="2" velocity="2"/>
    <mimic joint="mf_j2" multiplier="1" offset="0"/>
  </joint>
  <joint name="mf_tip_fixed" type="fixed"><parent link="mf_distal"/><child link="mf_tip"/><origin xyz="0 -0.006 0.02"/></joint>
  <link name="rf_knuckle">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0105"/></geometry><material name="joint"/></visual>
  </link>
  <link name="rf_proximal">
    <visual><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.045"/></geometry><material name="shell"/></visual>
  </link>
  <link name="rf_middle">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0098"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.0125" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.025"/></geometry><material name="shell"/></visual>
  </link>
  <link name="rf_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0095"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.013" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.026"/></geometry><material name="shell"/></visual>
  </link>
  <link name="rf_tip">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.004"/></geometry><material name="pad"/></visual>
  </link>
  <joint name="rf_j4" type="revolute">
    <parent link="palm"/><child link="rf_knuckle"/>
    <origin xyz="-0.011 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2" velocity="2"/>
  </joint>
  <joint name="rf_j3" type="revolute">
    <parent link="rf_knuckle"/><child link="rf_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.570796" effort="2" velocity="2"/>
  </joint>
  <joint name="rf_j2" type="revolute">
    <parent link="rf_proximal"/><child link="rf_middle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.570796" effort="2" velocity="2"/>
  </joint>
  <joint name="rf_j1" type="revolute">
    <parent link="rf_middle"/><child link="rf_distal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.570796" effort="2" velocity="2"/>
    <mimic joint="rf_j2" multiplier="1" offset="0"/>
  </joint>
  <joint name="rf_tip_fixed" type="fixed"><parent link="rf_distal"/><child link="rf_tip"/><origin xyz="0 -0.006 0.02"/></joint>
  <link name="lf_metacarpal">
    <visual><origin xyz="0 0 0.033" rpy="0 0 0"/><geometry><box size="0.018 0.018 0.06"/></geometry><material name="shell"/></visual>
  </link>
  <joint name="lf_j5" type="revolute">
    <parent link="palm"/><child link="lf_metacarpal"/>
    <origin xyz="-0.033 0 0.02071" rpy="0 0 0"/>
    <axis xyz="0.573576 0 0.819152"/>
    <limit lower="0.000000" upper="0.785398" effort="2" velocity="2"/>
  </joint>
  <link name="lf_knuckle">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0105"/></geometry><material name="joint"/></visual>
  </link>
  <link name="lf_proximal">
    <visual><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.045"/></geometry><material name="shell"/></visual>
  </link>
  <link name="lf_middle">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0098"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.0125" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.025"/></geometry><material name="shell"/></visual>
  </link>
  <link name="lf_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0095"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0 0 0.013" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.026"/></geometry><material name="shell"/></visual>
  </link>
  <link name="lf_tip">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.004"/></geometry><material name="pad"/></visual>
  </link>
  <joint name="lf_j4" type="revolute">
    <parent link="lf_metacarpal"/><child link="lf_knuckle"/>
    <origin xyz="0 0 0.06579" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2" velocity="2"/>
  </joint>
  <joint name="lf_j3" type="revolute">
    <parent link="lf_knuckle"/><child link="lf_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.570796" effort="2" velocity="2"/>
  </joint>
  <joint name="lf_j2" type="revolute">
    <parent link="lf_proximal"/><child link="lf_middle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.570796" effort="2" velocity="2"/>
  </joint>
  <joint name="lf_j1" type="revolute">
    <parent link="lf_middle"/><child link="lf_distal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.000000" upper="1.570796" effort="2" velocity="2"/>
    <mimic joint="lf_j2" multiplier="1" offset="0"/>
  </joint>
  <joint name="lf_tip_fixed" type="fixed"><parent link="lf_distal"/><child link="lf_tip"/><origin xyz="0 -0.006 0.02"/></joint>
</robot>
