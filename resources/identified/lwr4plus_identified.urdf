<?xml version="1.0"?>
<!--
  KUKA LWR 4+, identified from recordings of the real arm by scripts/identify
  (identification/lwr_identification; docs/identification.md).

  Model 'inertial_friction_stribeck': consistent inertial parameters + viscous_coulomb_stribeck +
  offsets.

  Inertial parameters: fitted together with the joint friction and the torque sensors' offsets,
  every link physically consistent (pseudo-inertia positive definite), regularised toward
  resources/kuka_lwr4plus.urdf (lambda = 1.1 N^2 m^2); what the recordings cannot identify keeps
  that description's value.

  <dynamics>: viscous damping [N m s/rad] and Coulomb friction [N m] with the arm FMU's tanh
  regularisation at 0.05 rad/s (the FMU's damping[j], coulomb[j], coulomb_velocity_scale).

  Stribeck break-away friction above the Coulomb level [N m], decaying as exp(-(qd / 0.1
  rad/s)^2), which URDF has no attribute for (the FMU's stribeck[j], stribeck_velocity): 0.589,
  0.328, 0.000, 0.233, 1.119, 0.023, 0.000.

  Sensor offsets (not part of the arm; subtract them from measured torques): 0.841, 0.696, -0.072,
  -0.318, -0.740, 0.511, -0.152 N m.

  Fitted on: measurements_1.csv (sha256 a213e87755bbf112..., 2513 of 5027 samples);
  measurements_2.csv (sha256 8cf5a77b776b00b9..., 2514 of 5027 samples).

  Hold-out: the faster half of the samples held out (speed = max_j |qd_j| / s_j with s_j = 0.495,
  0.717, 0.849, 0.637, 0.713, 0.920, 0.637 rad/s; held out above 0.7232).

  RMS torque error on the held-out data [N m], joints 1-7: 0.172 0.320 0.266 0.239 0.305 0.284
  0.219.

  Written by scripts/identify at commit 1f7bd85e5c2a7c4c5da37c35878db9a09e513293, 2026-12-17 (the
  command is in the JSON).

  Everything else (tables, base parameters, provenance):
  resources/identified/lwr4plus_identification.json.

  Kinematics, limits and shapes: as resources/kuka_lwr4plus.urdf.
-->
<robot name="kuka_lwr4plus">
  <link name="world" />
  <joint name="world_lwr_base_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="world" />
    <child link="lwr_base_link" />
  </joint>
  <link name="lwr_base_link">
    <inertial>
      <!-- cylinder_inertia_def radius=0.06 length=0.11 mass=2.0 -->
      <origin xyz="0 0 0.055" rpy="0 0 0" />
      <mass value="2.0" />
      <inertia ixx="0.0038166666666666666" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0038166666666666666" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.055" rpy="0 0 3.141592653589793" />
      <geometry><cylinder radius="0.07" length="0.11" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.055" rpy="0 0 3.141592653589793" />
      <geometry><cylinder radius="0.07" length="0.11" /></geometry>
    </collision>
  </link>
  <joint name="lwr_a1_joint" type="revolute">
    <origin xyz="0 0 0.11" rpy="0 0 0" />
    <parent link="lwr_base_link" />
    <child link="lwr_1_link" />
    <axis xyz="0 0 1.0" />
    <!-- +/-170 deg, 110 deg/s (velocity_scale=1) -->
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176.0" velocity="1.9198621771937625" />
    <dynamics damping="1.80806437266" friction="0.235427634886" />
  </joint>
  <link name="lwr_1_link">
    <inertial>
      <!-- identified (see the header): mass, centre of mass and inertia about it -->
      <origin xyz="-3.83087048275e-33 -0.0599532770102 0.13" rpy="0 0 0" />
      <mass value="2.3488311246" />
      <inertia ixx="0.0160480244248" ixy="-3.17909246514e-32" ixz="-5.83519814557e-35" iyy="0.00352497077812" iyz="-3.46944695195e-18" izz="0.0139329952029" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.06 0.2" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.03 0.1" rpy="-0.291 0 0" />
      <geometry><cylinder radius="0.07" length="0.208" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.06 0.2" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.03 0.1" rpy="-0.291 0 0" />
      <geometry><cylinder radius="0.07" length="0.208" /></geometry>
    </collision>
  </link>
  <joint name="lwr_a2_joint" type="revolute">
    <origin xyz="0 0 0.2005" rpy="0 0 0" />
    <parent link="lwr_1_link" />
    <child link="lwr_2_link" />
    <axis xyz="0 -1.0 0" />
    <!-- +/-120 deg, 110 deg/s (velocity_scale=1) -->
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176.0" velocity="1.9198621771937625" />
    <dynamics damping="7.02131939057e-11" friction="0.315339799177" />
  </joint>
  <link name="lwr_2_link">
    <inertial>
      <!-- identified (see the header): mass, centre of mass and inertia about it -->
      <origin xyz="7.63944010618e-06 0.0599577258565 0.0702138168541" rpy="0 0 0" />
      <mass value="2.40931211602" />
      <inertia ixx="0.0160478034314" ixy="-1.36642238693e-08" ixz="-9.98049011318e-09" iyy="0.00352475289843" iyz="-1.570828427e-07" izz="0.0139329999604" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 -0.06 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 -0.03 0.1" rpy="-0.291 0 0" />
      <geometry><cylinder radius="0.07" length="0.208" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.06 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.03 0.1" rpy="-0.291 0 0" />
      <geometry><cylinder radius="0.07" length="0.208" /></geometry>
    </collision>
  </link>
  <joint name="lwr_e1_joint" type="revolute">
    <origin xyz="0 0 0.2" rpy="0 0 0" />
    <parent link="lwr_2_link" />
    <child link="lwr_3_link" />
    <axis xyz="0 0 1.0" />
    <!-- +/-170 deg, 128 deg/s (velocity_scale=1) -->
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100.0" velocity="2.234021442552742" />
    <dynamics damping="0.139610089884" friction="0.462779374049" />
  </joint>
  <link name="lwr_3_link">
    <inertial>
      <!-- identified (see the header): mass, centre of mass and inertia about it -->
      <origin xyz="-6.22870386644e-05 0.0584138089854 0.130192409324" rpy="0 0 0" />
      <mass value="2.54705474998" />
      <inertia ixx="0.0160037838602" ixy="2.37529823797e-07" ixz="1.25361023692e-08" iyy="0.00352464544942" iyz="-8.30049143512e-07" izz="0.0138888412349" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 -0.06 0.2" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 -0.03 0.1" rpy="0.291 0 0" />
      <geometry><cylinder radius="0.07" length="0.208" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.06 0.2" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.03 0.1" rpy="0.291 0 0" />
      <geometry><cylinder radius="0.07" length="0.208" /></geometry>
    </collision>
  </link>
  <joint name="lwr_a3_joint" type="revolute">
    <origin xyz="0 0 0.2" rpy="0 0 0" />
    <parent link="lwr_3_link" />
    <child link="lwr_4_link" />
    <axis xyz="0 1.0 0" />
    <!-- +/-120 deg, 128 deg/s (velocity_scale=1) -->
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="100.0" velocity="2.234021442552742" />
    <dynamics damping="6.15422772031e-11" friction="0.457495789694" />
  </joint>
  <link name="lwr_4_link">
    <inertial>
      <!-- identified (see the header): mass, centre of mass and inertia about it -->
      <origin xyz="-5.2720388081e-05 -0.0611132990316 0.0697232590431" rpy="0 0 0" />
      <mass value="2.67347946685" />
      <inertia ixx="0.0160052032378" ixy="1.08550974989e-07" ixz="1.56052795129e-09" iyy="0.00352305755147" iyz="1.45576724996e-07" izz="0.0138920235421" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.06 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.03 0.1" rpy="0.291 0 0" />
      <geometry><cylinder radius="0.07" length="0.208" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.06 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.03 0.1" rpy="0.291 0 0" />
      <geometry><cylinder radius="0.07" length="0.208" /></geometry>
    </collision>
  </link>
  <joint name="lwr_a4_joint" type="revolute">
    <origin xyz="0 0 0.2" rpy="0 0 0" />
    <parent link="lwr_4_link" />
    <child link="lwr_5_link" />
    <axis xyz="0 0 1.0" />
    <!-- +/-170 deg, 204 deg/s (velocity_scale=1) -->
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100.0" velocity="3.560471674068432" />
    <dynamics damping="5.8164254858e-11" friction="0.774148514379" />
  </joint>
  <link name="lwr_5_link">
    <inertial>
      <!-- identified (see the header): mass, centre of mass and inertia about it -->
      <origin xyz="-2.36882919252e-05 0.00411144062996 0.12350998526" rpy="0 0 0" />
      <mass value="2.21937147141" />
      <inertia ixx="0.014785612323" ixy="-3.36627118825e-08" ixz="1.66447819368e-08" iyy="0.00352273798557" iyz="-5.49403916261e-06" izz="0.0126727693679" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.04 0.19" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.02 0.095" rpy="-0.207 0 0" />
      <geometry><cylinder radius="0.07" length="0.198" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.04 0.19" rpy="0 0 0" />
      <geometry><sphere radius="0.07" /></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.02 0.095" rpy="-0.207 0 0" />
      <geometry><cylinder radius="0.07" length="0.198" /></geometry>
    </collision>
  </link>
  <joint name="lwr_a5_joint" type="revolute">
    <origin xyz="0 0 0.19" rpy="0 0 0" />
    <parent link="lwr_5_link" />
    <child link="lwr_6_link" />
    <axis xyz="0 -1.0 0" />
    <!-- +/-120 deg, 184 deg/s (velocity_scale=1) -->
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="38.0" velocity="3.211405823669566" />
    <dynamics damping="0.233465340734" friction="0.178525405151" />
  </joint>
  <link name="lwr_6_link">
    <inertial>
      <!-- identified (see the header): mass, centre of mass and inertia about it -->
      <origin xyz="-0.000119373662354 0.000519728091953 0.0616174667006" rpy="0 0 0" />
      <mass value="0.963124491204" />
      <inertia ixx="0.0028627293633" ixy="-5.61940161932e-08" ixz="5.89762943738e-08" iyy="0.002863006909" iyz="-2.2337967371e-07" izz="0.00286323203573" />
    </inertial>
    <visual>
      <origin xyz="0 -0.01 0" rpy="0 0 3.141592653589793" />
      <geometry><sphere radius="0.08" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.01 0" rpy="0 0 3.141592653589793" />
      <geometry><sphere radius="0.08" /></geometry>
    </collision>
  </link>
  <joint name="lwr_a6_joint" type="revolute">
    <origin xyz="0 0 0.078" rpy="0 0 0" />
    <parent link="lwr_6_link" />
    <child link="lwr_7_link" />
    <axis xyz="0 0 1.0" />
    <!-- +/-170 deg, 184 deg/s (velocity_scale=1) -->
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="38.0" velocity="3.211405823669566" />
    <dynamics damping="0.13881181351" friction="0.0237963122742" />
  </joint>
  <link name="lwr_7_link">
    <inertial>
      <!-- identified (see the header): mass, centre of mass and inertia about it -->
      <origin xyz="-1.64652896316e-05 -0.000210673631983 -0.000116638038999" rpy="0 0 0" />
      <mass value="0.241882589495" />
      <inertia ixx="0.000416625300798" ixy="1.80174935308e-09" ixz="-8.49101030513e-10" iyy="0.000416631733746" iyz="1.62017154129e-08" izz="0.0004166091951" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.141592653589793" />
      <geometry><cylinder radius="0.04" length="0.05" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 3.141592653589793" />
      <geometry><cylinder radius="0.04" length="0.05" /></geometry>
    </collision>
  </link>
</robot>
