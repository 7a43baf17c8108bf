<?xml version="1.0"?>
<!-- Hubo KHR-4 ("Jaemi Hubo") for throwkit. Written from /work/shared/docs/hubo-facts.md
     (sections 2.2, 3, 5); robots/hubo_khr4/README.md cites the source of every number.
     Frames: x forward, y left, z up. Zero pose: arms hanging, legs straight.
     Root = pelvis Body_Hip (waist joint axis, 0.1915 m below the shoulder line).
     Collision: protective-shell primitives only (cylinder/box). Units: m, kg, rad, rad/s, N m. -->
<robot name="hubo_khr4">
  <material name="shell"><color rgba="0.85 0.85 0.88 1"/></material>
  <material name="joint"><color rgba="0.35 0.35 0.40 1"/></material>
  <material name="finger"><color rgba="0.20 0.20 0.22 1"/></material>

  <link name="Body_Hip">
    <inertial>
      <origin xyz="0 0 -0.04325" rpy="0 0 0"/>
      <mass value="4.436"/>
      <inertia ixx="0.0326449" ixy="0" ixz="0" iyy="0.0236309" iyz="0" izz="0.0481247"/>
    </inertial>
    <visual>
      <origin xyz="-0.007 0.024 -0.041" rpy="0 0 0"/>
      <geometry><cylinder radius="0.115" length="0.105"/></geometry>
      <material name="shell"/>
    </visual>
    <visual>
      <origin xyz="-0.007 -0.024 -0.041" rpy="0 0 0"/>
      <geometry><cylinder radius="0.115" length="0.105"/></geometry>
      <material name="shell"/>
    </visual>
    <collision>
      <origin xyz="-0.007 0.024 -0.041" rpy="0 0 0"/>
      <geometry><cylinder radius="0.115" length="0.105"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.007 -0.024 -0.041" rpy="0 0 0"/>
      <geometry><cylinder radius="0.115" length="0.105"/></geometry>
    </collision>
  </link>
  <joint name="WST" type="revolute">
    <parent link="Body_Hip"/>
    <child link="Body_Torso"/>
    <origin xyz="0 0 0.1915" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.570796" upper="1.570796" velocity="3.77" effort="71"/>
  </joint>
  <link name="Body_Torso">
    <inertial>
      <origin xyz="-0.0055 -0.0005 -0.0489" rpy="0 0 0"/>
      <mass value="7.957"/>
      <inertia ixx="0.0836" ixy="0" ixz="0" iyy="0.0522" iyz="0" izz="0.0758"/>
    </inertial>
    <visual>
      <origin xyz="-0.008 0.03 -0.062" rpy="0 0 0"/>
      <geometry><cylinder radius="0.125" length="0.256"/></geometry>
      <material name="shell"/>
    </visual>
    <visual>
      <origin xyz="-0.008 -0.03 -0.062" rpy="0 0 0"/>
      <geometry><cylinder radius="0.125" length="0.256"/></geometry>
      <material name="shell"/>
    </visual>
    <collision>
      <origin xyz="-0.008 0.03 -0.062" rpy="0 0 0"/>
      <geometry><cylinder radius="0.125" length="0.256"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.008 -0.03 -0.062" rpy="0 0 0"/>
      <geometry><cylinder radius="0.125" length="0.256"/></geometry>
    </collision>
  </link>
  <joint name="NKY" type="revolute">
    <parent link="Body_Torso"/>
    <child link="Body_NKY"/>
    <origin xyz="-0.0055 0 0.122" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" velocity="9.42" effort="2.7"/>
  </joint>
  <link name="Body_NKY">
    <inertial>
      <origin xyz="0.00275 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.80333e-05" ixy="0" ixz="0" iyy="6.80333e-05" iyz="0" izz="8e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.029" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.058"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.029" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.058"/></geometry>
    </collision>
  </link>
  <joint name="NK1" type="revolute">
    <parent link="Body_NKY"/>
    <child link="Body_NK1"/>
    <origin xyz="0.0055 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="9.42" effort="2.7"/>
  </joint>
  <link name="Body_NK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="8e-07" ixy="0" ixz="0" iyy="8e-07" iyz="0" izz="8e-07"/>
    </inertial>
  </link>
  <joint name="NK2" type="revolute">
    <parent link="Body_NK1"/>
    <child link="Body_NK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="9.42" effort="2.7"/>
  </joint>
  <link name="Body_NK2">
    <inertial>
      <origin xyz="0.01 0 0.035" rpy="0 0 0"/>
      <mass value="0.274"/>
      <inertia ixx="0.00133803" ixy="0" ixz="0" iyy="0.00133803" iyz="0" izz="0.00164857"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.19 0.19 0.15"/></geometry>
      <material name="shell"/>
    </visual>
    <collision>
      <origin xyz="0.01 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.19 0.19 0.15"/></geometry>
    </collision>
  </link>
  <joint name="LSP" type="revolute">
    <parent link="Body_Torso"/>
    <child link="Body_LSP"/>
    <origin xyz="0 0.1425 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" velocity="6.48" effort="35"/>
  </joint>
  <link name="Body_LSP">
    <inertial>
      <origin xyz="0.0125 0.036 0" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.00136155" ixy="0" ixz="0" iyy="0.0010527" iyz="0" izz="0.00136155"/>
    </inertial>
    <visual>
      <origin xyz="0 0.072 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0.072 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="LSR" type="revolute">
    <parent link="Body_LSP"/>
    <child link="Body_LSR"/>
    <origin xyz="0.025 0.072 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.174533" upper="3.141593" velocity="9.42" effort="35"/>
  </joint>
  <link name="Body_LSR">
    <inertial>
      <origin xyz="-0.01345 0 -0.01225" rpy="0 0 0"/>
      <mass value="0.348"/>
      <inertia ixx="0.00035235" ixy="0" ixz="0" iyy="0.000343679" iyz="0" izz="0.000343679"/>
    </inertial>
    <visual>
      <origin xyz="-0.027 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.076"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="-0.027 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.076"/></geometry>
    </collision>
  </link>
  <joint name="LSY" type="revolute">
    <parent link="Body_LSR"/>
    <child link="Body_LSY"/>
    <origin xyz="-0.0269 0 -0.0245" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.740167" upper="2.740167" velocity="9.42" effort="25"/>
  </joint>
  <link name="Body_LSY">
    <inertial>
      <origin xyz="0.01115 0 -0.0772" rpy="0 0 0"/>
      <mass value="1.407"/>
      <inertia ixx="0.00350746" ixy="0" ixz="0" iyy="0.00350746" iyz="0" izz="0.00142459"/>
    </inertial>
    <visual>
      <origin xyz="0.01115 0 -0.0772" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1544"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0.01115 0 -0.0772" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1544"/></geometry>
    </collision>
  </link>
  <joint name="LEB" type="revolute">
    <parent link="Body_LSY"/>
    <child link="Body_LEB"/>
    <origin xyz="0.0223 0 -0.1544" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.513274" upper="0.349066" velocity="7.85" effort="25"/>
  </joint>
  <link name="Body_LEB">
    <inertial>
      <origin xyz="-0.011 0 -0.0205" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="0.000110453" ixy="0" ixz="0" iyy="9.9405e-05" iyz="0" izz="0.000110453"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.047" length="0.09"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.047" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="LWY" type="revolute">
    <parent link="Body_LEB"/>
    <child link="Body_LWY"/>
    <origin xyz="-0.022 0 -0.041" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792527" upper="2.792527" velocity="9.42" effort="9"/>
  </joint>
  <link name="Body_LWY">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.278"/>
      <inertia ixx="0.000514393" ixy="0" ixz="0" iyy="0.000514393" iyz="0" izz="0.000281475"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.127"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.127"/></geometry>
    </collision>
  </link>
  <joint name="LWR" type="revolute">
    <parent link="Body_LWY"/>
    <child link="Body_LWR"/>
    <origin xyz="0 0 -0.122" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="9.42" effort="9"/>
  </joint>
  <link name="Body_LWR">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="1.2e-07" ixy="0" ixz="0" iyy="1.2e-07" iyz="0" izz="1.2e-07"/>
    </inertial>
  </link>
  <joint name="LWP" type="revolute">
    <parent link="Body_LWR"/>
    <child link="Body_LWP"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="9.42" effort="9"/>
  </joint>
  <link name="Body_LWP">
    <inertial>
      <origin xyz="-0.000123 0.00303 -0.060093" rpy="0 0 0"/>
      <mass value="0.165"/>
      <inertia ixx="0.000148966" ixy="0" ixz="0" iyy="0.000228661" iyz="0" izz="0.000123695"/>
    </inertial>
    <visual>
      <origin xyz="-0.000123 0.00303 -0.048046" rpy="0 0 0"/>
      <geometry><box size="0.086 0.04 0.096093"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="-0.000123 0.00303 -0.048046" rpy="0 0 0"/>
      <geometry><box size="0.086 0.04 0.096093"/></geometry>
    </collision>
  </link>
  <joint name="left_palm_joint" type="fixed">
    <parent link="Body_LWP"/>
    <child link="left_palm"/>
    <origin xyz="-0.000123 0.00303 -0.060093" rpy="0 0 0"/>
  </joint>
  <link name="left_palm"/>
  <joint name="LF1" type="revolute">
    <parent link="left_palm"/>
    <child link="Body_LF1"/>
    <origin xyz="0.03 0 -0.036" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_LF1">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="LF1_medial" type="revolute">
    <parent link="Body_LF1"/>
    <child link="Body_LF1_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF1" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF1_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="LF1_distal" type="revolute">
    <parent link="Body_LF1_medial"/>
    <child link="Body_LF1_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF1" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF1_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="LF2" type="revolute">
    <parent link="left_palm"/>
    <child link="Body_LF2"/>
    <origin xyz="0.01 0 -0.036" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_LF2">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="LF2_medial" type="revolute">
    <parent link="Body_LF2"/>
    <child link="Body_LF2_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF2" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF2_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="LF2_distal" type="revolute">
    <parent link="Body_LF2_medial"/>
    <child link="Body_LF2_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF2" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF2_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="LF3" type="revolute">
    <parent link="left_palm"/>
    <child link="Body_LF3"/>
    <origin xyz="-0.01 0 -0.036" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_LF3">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="LF3_medial" type="revolute">
    <parent link="Body_LF3"/>
    <child link="Body_LF3_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF3" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF3_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="LF3_distal" type="revolute">
    <parent link="Body_LF3_medial"/>
    <child link="Body_LF3_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF3" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF3_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="LF4" type="revolute">
    <parent link="left_palm"/>
    <child link="Body_LF4"/>
    <origin xyz="-0.03 0 -0.036" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_LF4">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="LF4_medial" type="revolute">
    <parent link="Body_LF4"/>
    <child link="Body_LF4_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF4" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF4_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="LF4_distal" type="revolute">
    <parent link="Body_LF4_medial"/>
    <child link="Body_LF4_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF4" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF4_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="LF5" type="revolute">
    <parent link="left_palm"/>
    <child link="Body_LF5"/>
    <origin xyz="0.052 -0.012 -0.01" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_LF5">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="LF5_medial" type="revolute">
    <parent link="Body_LF5"/>
    <child link="Body_LF5_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF5" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF5_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="LF5_distal" type="revolute">
    <parent link="Body_LF5_medial"/>
    <child link="Body_LF5_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="LF5" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_LF5_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="RSP" type="revolute">
    <parent link="Body_Torso"/>
    <child link="Body_RSP"/>
    <origin xyz="0 -0.1425 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.617994" upper="2.617994" velocity="6.48" effort="35"/>
  </joint>
  <link name="Body_RSP">
    <inertial>
      <origin xyz="0.0125 -0.036 0" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.00136155" ixy="0" ixz="0" iyy="0.0010527" iyz="0" izz="0.00136155"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.072 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 -0.072 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="RSR" type="revolute">
    <parent link="Body_RSP"/>
    <child link="Body_RSR"/>
    <origin xyz="0.025 -0.072 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.141593" upper="0.174533" velocity="9.42" effort="35"/>
  </joint>
  <link name="Body_RSR">
    <inertial>
      <origin xyz="-0.01345 0 -0.01225" rpy="0 0 0"/>
      <mass value="0.348"/>
      <inertia ixx="0.00035235" ixy="0" ixz="0" iyy="0.000343679" iyz="0" izz="0.000343679"/>
    </inertial>
    <visual>
      <origin xyz="-0.027 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.076"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="-0.027 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.076"/></geometry>
    </collision>
  </link>
  <joint name="RSY" type="revolute">
    <parent link="Body_RSR"/>
    <child link="Body_RSY"/>
    <origin xyz="-0.0269 0 -0.0245" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.740167" upper="2.740167" velocity="9.42" effort="25"/>
  </joint>
  <link name="Body_RSY">
    <inertial>
      <origin xyz="0.01115 0 -0.0772" rpy="0 0 0"/>
      <mass value="1.407"/>
      <inertia ixx="0.00350746" ixy="0" ixz="0" iyy="0.00350746" iyz="0" izz="0.00142459"/>
    </inertial>
    <visual>
      <origin xyz="0.01115 0 -0.0772" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1544"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0.01115 0 -0.0772" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1544"/></geometry>
    </collision>
  </link>
  <joint name="REB" type="revolute">
    <parent link="Body_RSY"/>
    <child link="Body_REB"/>
    <origin xyz="0.0223 0 -0.1544" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.513274" upper="0.349066" velocity="7.85" effort="25"/>
  </joint>
  <link name="Body_REB">
    <inertial>
      <origin xyz="-0.011 0 -0.0205" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="0.000110453" ixy="0" ixz="0" iyy="9.9405e-05" iyz="0" izz="0.000110453"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.047" length="0.09"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.047" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="RWY" type="revolute">
    <parent link="Body_REB"/>
    <child link="Body_RWY"/>
    <origin xyz="-0.022 0 -0.041" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792527" upper="2.792527" velocity="9.42" effort="9"/>
  </joint>
  <link name="Body_RWY">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.278"/>
      <inertia ixx="0.000514393" ixy="0" ixz="0" iyy="0.000514393" iyz="0" izz="0.000281475"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.127"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.127"/></geometry>
    </collision>
  </link>
  <joint name="RWR" type="revolute">
    <parent link="Body_RWY"/>
    <child link="Body_RWR"/>
    <origin xyz="0 0 -0.122" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="9.42" effort="9"/>
  </joint>
  <link name="Body_RWR">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="1.2e-07" ixy="0" ixz="0" iyy="1.2e-07" iyz="0" izz="1.2e-07"/>
    </inertial>
  </link>
  <joint name="RWP" type="revolute">
    <parent link="Body_RWR"/>
    <child link="Body_RWP"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="9.42" effort="9"/>
  </joint>
  <link name="Body_RWP">
    <inertial>
      <origin xyz="-0.000123 -0.00303 -0.060093" rpy="0 0 0"/>
      <mass value="0.165"/>
      <inertia ixx="0.000148966" ixy="0" ixz="0" iyy="0.000228661" iyz="0" izz="0.000123695"/>
    </inertial>
    <visual>
      <origin xyz="-0.000123 -0.00303 -0.048046" rpy="0 0 0"/>
      <geometry><box size="0.086 0.04 0.096093"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="-0.000123 -0.00303 -0.048046" rpy="0 0 0"/>
      <geometry><box size="0.086 0.04 0.096093"/></geometry>
    </collision>
  </link>
  <joint name="right_palm_joint" type="fixed">
    <parent link="Body_RWP"/>
    <child link="right_palm"/>
    <origin xyz="-0.000123 -0.00303 -0.060093" rpy="0 0 0"/>
  </joint>
  <link name="right_palm"/>
  <joint name="ball_joint" type="fixed">
    <parent link="right_palm"/>
    <child link="ball"/>
    <origin xyz="0 0.060606 0" rpy="0 0 0"/>
  </joint>
  <link name="ball"/>
  <joint name="RF1" type="revolute">
    <parent link="right_palm"/>
    <child link="Body_RF1"/>
    <origin xyz="0.03 0 -0.036" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_RF1">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="RF1_medial" type="revolute">
    <parent link="Body_RF1"/>
    <child link="Body_RF1_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF1" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF1_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="RF1_distal" type="revolute">
    <parent link="Body_RF1_medial"/>
    <child link="Body_RF1_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF1" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF1_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="RF2" type="revolute">
    <parent link="right_palm"/>
    <child link="Body_RF2"/>
    <origin xyz="0.01 0 -0.036" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_RF2">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="RF2_medial" type="revolute">
    <parent link="Body_RF2"/>
    <child link="Body_RF2_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF2" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF2_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="RF2_distal" type="revolute">
    <parent link="Body_RF2_medial"/>
    <child link="Body_RF2_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF2" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF2_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="RF3" type="revolute">
    <parent link="right_palm"/>
    <child link="Body_RF3"/>
    <origin xyz="-0.01 0 -0.036" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_RF3">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="RF3_medial" type="revolute">
    <parent link="Body_RF3"/>
    <child link="Body_RF3_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF3" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF3_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="RF3_distal" type="revolute">
    <parent link="Body_RF3_medial"/>
    <child link="Body_RF3_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF3" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF3_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="RF4" type="revolute">
    <parent link="right_palm"/>
    <child link="Body_RF4"/>
    <origin xyz="-0.03 0 -0.036" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_RF4">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="RF4_medial" type="revolute">
    <parent link="Body_RF4"/>
    <child link="Body_RF4_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF4" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF4_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="RF4_distal" type="revolute">
    <parent link="Body_RF4_medial"/>
    <child link="Body_RF4_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF4" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF4_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="RF5" type="revolute">
    <parent link="right_palm"/>
    <child link="Body_RF5"/>
    <origin xyz="0.052 0.012 -0.01" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
  </joint>
  <link name="Body_RF5">
    <inertial>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.28e-06" ixy="0" ixz="0" iyy="1.28e-06" iyz="0" izz="5.12e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.032"/></geometry>
    </collision>
  </link>
  <joint name="RF5_medial" type="revolute">
    <parent link="Body_RF5"/>
    <child link="Body_RF5_medial"/>
    <origin xyz="0 0 -0.027" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF5" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF5_medial">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="3.7e-07" ixy="0" ixz="0" iyy="3.7e-07" iyz="0" izz="2.56e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.022"/></geometry>
    </collision>
  </link>
  <joint name="RF5_distal" type="revolute">
    <parent link="Body_RF5_medial"/>
    <child link="Body_RF5_distal"/>
    <origin xyz="0 0 -0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" velocity="10" effort="1"/>
    <mimic joint="RF5" multiplier="1" offset="0"/>
  </joint>
  <link name="Body_RF5_distal">
    <inertial>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.34167e-07" ixy="0" ixz="0" iyy="7.34167e-07" iyz="0" izz="4.26667e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.025"/></geometry>
    </collision>
  </link>
  <joint name="LHY" type="revolute">
    <parent link="Body_Hip"/>
    <child link="Body_LHY"/>
    <origin xyz="0 0.0885 -0.0865" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.872665" upper="1.570796" velocity="3.77" effort="71"/>
  </joint>
  <link name="Body_LHY">
    <inertial>
      <origin xyz="0 0 -0.0455" rpy="0 0 0"/>
      <mass value="0.483"/>
      <inertia ixx="0.000774128" ixy="0" ixz="0" iyy="0.000774128" iyz="0" izz="0.000556416"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0355" rpy="0 0 0"/>
      <geometry><cylinder radius="0.048" length="0.111"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0355" rpy="0 0 0"/>
      <geometry><cylinder radius="0.048" length="0.111"/></geometry>
    </collision>
  </link>
  <joint name="LHR" type="revolute">
    <parent link="Body_LHY"/>
    <child link="Body_LHR"/>
    <origin xyz="0 0 -0.091" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="1.570796" velocity="1.86" effort="95"/>
  </joint>
  <link name="Body_LHR">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.645"/>
      <inertia ixx="0.00639385" ixy="0" ixz="0" iyy="0.00889249" iyz="0" izz="0.00639385"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.082" length="0.094"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.082" length="0.094"/></geometry>
    </collision>
  </link>
  <joint name="LHP" type="revolute">
    <parent link="Body_LHR"/>
    <child link="Body_LHP"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="4.71" effort="95"/>
  </joint>
  <link name="Body_LHP">
    <inertial>
      <origin xyz="-0.00085 0 -0.15025" rpy="0 0 0"/>
      <mass value="3.099"/>
      <inertia ixx="0.0368" ixy="0" ixz="0" iyy="0.0346" iyz="0" izz="0.0092"/>
    </inertial>
    <visual>
      <origin xyz="-0.00085 0 -0.15025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.3005"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="-0.00085 0 -0.15025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.3005"/></geometry>
    </collision>
  </link>
  <joint name="LKN" type="revolute">
    <parent link="Body_LHP"/>
    <child link="Body_LKN"/>
    <origin xyz="-0.0017 0 -0.3005" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.034907" upper="2.094395" velocity="4.71" effort="95"/>
  </joint>
  <link name="Body_LKN">
    <inertial>
      <origin xyz="0.00005 0 -0.14995" rpy="0 0 0"/>
      <mass value="1.56"/>
      <inertia ixx="0.0139841" ixy="0" ixz="0" iyy="0.0139841" iyz="0" izz="0.00299832"/>
    </inertial>
    <visual>
      <origin xyz="0.00005 0 -0.13495" rpy="0 0 0"/>
      <geometry><cylinder radius="0.062" length="0.3099"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0.00005 0 -0.13495" rpy="0 0 0"/>
      <geometry><cylinder radius="0.062" length="0.3099"/></geometry>
    </collision>
  </link>
  <joint name="LAP" type="revolute">
    <parent link="Body_LKN"/>
    <child link="Body_LAP"/>
    <origin xyz="0.0001 0 -0.2999" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745329" upper="1.745329" velocity="9.42" effort="71"/>
  </joint>
  <link name="Body_LAP">
    <inertial>
      <origin xyz="0 -0.00035 -0.00005" rpy="0 0 0"/>
      <mass value="1.675"/>
      <inertia ixx="0.00169594" ixy="0" ixz="0" iyy="0.00253693" iyz="0" izz="0.00253693"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.11"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="LAR" type="revolute">
    <parent link="Body_LAP"/>
    <child link="Body_LAR"/>
    <origin xyz="0 -0.0007 -0.0001" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="2.98" effort="71"/>
  </joint>
  <link name="Body_LAR">
    <inertial>
      <origin xyz="0.0155 0 -0.0525" rpy="0 0 0"/>
      <mass value="0.525"/>
      <inertia ixx="0.00102315" ixy="0" ixz="0" iyy="0.00237279" iyz="0" izz="0.00269504"/>
    </inertial>
    <visual>
      <origin xyz="0.031 0 -0.097" rpy="0 0 0"/>
      <geometry><box size="0.215 0.124 0.016"/></geometry>
      <material name="joint"/>
    </visual>
    <visual>
      <origin xyz="0.01 0 -0.05225" rpy="0 0 0"/>
      <geometry><box size="0.15 0.1 0.0735"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0.031 0 -0.097" rpy="0 0 0"/>
      <geometry><box size="0.215 0.124 0.016"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.01 0 -0.05225" rpy="0 0 0"/>
      <geometry><box size="0.15 0.1 0.0735"/></geometry>
    </collision>
  </link>
  <joint name="left_sole_joint" type="fixed">
    <parent link="Body_LAR"/>
    <child link="left_sole"/>
    <origin xyz="0.031 0 -0.105" rpy="0 0 0"/>
  </joint>
  <link name="left_sole"/>
  <joint name="RHY" type="revolute">
    <parent link="Body_Hip"/>
    <child link="Body_RHY"/>
    <origin xyz="0 -0.0885 -0.0865" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="0.872665" velocity="3.77" effort="71"/>
  </joint>
  <link name="Body_RHY">
    <inertial>
      <origin xyz="0 0 -0.0455" rpy="0 0 0"/>
      <mass value="0.483"/>
      <inertia ixx="0.000774128" ixy="0" ixz="0" iyy="0.000774128" iyz="0" izz="0.000556416"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0355" rpy="0 0 0"/>
      <geometry><cylinder radius="0.048" length="0.111"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0355" rpy="0 0 0"/>
      <geometry><cylinder radius="0.048" length="0.111"/></geometry>
    </collision>
  </link>
  <joint name="RHR" type="revolute">
    <parent link="Body_RHY"/>
    <child link="Body_RHR"/>
    <origin xyz="0 0 -0.091" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.570796" upper="0.523599" velocity="1.86" effort="95"/>
  </joint>
  <link name="Body_RHR">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.645"/>
      <inertia ixx="0.00639385" ixy="0" ixz="0" iyy="0.00889249" iyz="0" izz="0.00639385"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.082" length="0.094"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.082" length="0.094"/></geometry>
    </collision>
  </link>
  <joint name="RHP" type="revolute">
    <parent link="Body_RHR"/>
    <child link="Body_RHP"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="4.71" effort="95"/>
  </joint>
  <link name="Body_RHP">
    <inertial>
      <origin xyz="-0.00085 0 -0.15025" rpy="0 0 0"/>
      <mass value="3.099"/>
      <inertia ixx="0.0368" ixy="0" ixz="0" iyy="0.0346" iyz="0" izz="0.0092"/>
    </inertial>
    <visual>
      <origin xyz="-0.00085 0 -0.15025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.3005"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="-0.00085 0 -0.15025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.3005"/></geometry>
    </collision>
  </link>
  <joint name="RKN" type="revolute">
    <parent link="Body_RHP"/>
    <child link="Body_RKN"/>
    <origin xyz="-0.0017 0 -0.3005" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.034907" upper="2.094395" velocity="4.71" effort="95"/>
  </joint>
  <link name="Body_RKN">
    <inertial>
      <origin xyz="0.00005 0 -0.14995" rpy="0 0 0"/>
      <mass value="1.56"/>
      <inertia ixx="0.0139841" ixy="0" ixz="0" iyy="0.0139841" iyz="0" izz="0.00299832"/>
    </inertial>
    <visual>
      <origin xyz="0.00005 0 -0.13495" rpy="0 0 0"/>
      <geometry><cylinder radius="0.062" length="0.3099"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0.00005 0 -0.13495" rpy="0 0 0"/>
      <geometry><cylinder radius="0.062" length="0.3099"/></geometry>
    </collision>
  </link>
  <joint name="RAP" type="revolute">
    <parent link="Body_RKN"/>
    <child link="Body_RAP"/>
    <origin xyz="0.0001 0 -0.2999" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745329" upper="1.745329" velocity="9.42" effort="71"/>
  </joint>
  <link name="Body_RAP">
    <inertial>
      <origin xyz="0 0.00035 -0.00005" rpy="0 0 0"/>
      <mass value="1.675"/>
      <inertia ixx="0.00169594" ixy="0" ixz="0" iyy="0.00253693" iyz="0" izz="0.00253693"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.11"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="RAR" type="revolute">
    <parent link="Body_RAP"/>
    <child link="Body_RAR"/>
    <origin xyz="0 0.0007 -0.0001" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="2.98" effort="71"/>
  </joint>
  <link name="Body_RAR">
    <inertial>
      <origin xyz="0.0155 0 -0.0525" rpy="0 0 0"/>
      <mass value="0.525"/>
      <inertia ixx="0.00102315" ixy="0" ixz="0" iyy="0.00237279" iyz="0" izz="0.00269504"/>
    </inertial>
    <visual>
      <origin xyz="0.031 0 -0.097" rpy="0 0 0"/>
      <geometry><box size="0.215 0.124 0.016"/></geometry>
      <material name="joint"/>
    </visual>
    <visual>
      <origin xyz="0.01 0 -0.05225" rpy="0 0 0"/>
      <geometry><box size="0.15 0.1 0.0735"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0.031 0 -0.097" rpy="0 0 0"/>
      <geometry><box size="0.215 0.124 0.016"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.01 0 -0.05225" rpy="0 0 0"/>
      <geometry><box size="0.15 0.1 0.0735"/></geometry>
    </collision>
  </link>
  <joint name="right_sole_joint" type="fixed">
    <parent link="Body_RAR"/>
    <child link="right_sole"/>
    <origin xyz="0.031 0 -0.105" rpy="0 0 0"/>
  </joint>
  <link name="right_sole"/>
</robot>
