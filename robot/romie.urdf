<?xml version="1.0"?>
<!--
  ROMIE: four-wheeled skid-steer soil-sampling robot with an earth auger and an XRF analyser.
  Frames follow REP 103 (x forward, y left, z up). base_link sits at axle height on the chassis
  centre line, so a robot resting on flat ground has base_link at z = wheel radius (0.20 m).
  Inertias are those of the solid primitive of each collision shape (box: m/12 (b^2 + c^2);
  cylinder about its axis: m r^2 / 2, across it: m (3 r^2 + h^2) / 12). Total mass 156.3 kg.
  Masses: chassis with batteries and electronics 118 kg, wheels 5.5 kg each (0.40 m diameter
  pneumatic tyre on a steel rim), mast 1.5 kg, lidar 0.8 kg (a 16-layer spinning lidar), XRF
  analyser 3 kg, auger bracket 2 kg, auger 9 kg (0.10 m flight, 0.60 m long).
-->
<robot name="romie">

  <!-- chassis: 1.20 m x 0.80 m x 0.30 m; underside 0.15 m above the ground -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <mass value="118.0"/>
      <inertia ixx="7.178" ixy="0" ixz="0" iyy="15.045" iyz="0" izz="20.453"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <geometry><box size="1.20 0.80 0.30"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <geometry><box size="1.20 0.80 0.30"/></geometry>
    </collision>
  </link>

  <!-- wheels: radius 0.20 m, width 0.16 m; wheelbase 0.80 m, track 1.00 m (wheel centres).
       The limit effort (N m) and velocity (rad/s) are the wheel motor's torque and speed:
       8 rad/s x 0.20 m = 1.6 m/s top wheel speed; 120 N m per wheel can spin every tyre on
       dry ground (4 x 120 / 0.20 = 2400 N > mu m g), as a skid-steer turn needs. -->
  <link name="wheel_front_left">
    <inertial>
      <mass value="5.5"/>
      <inertia ixx="0.06673" ixy="0" ixz="0" iyy="0.11" iyz="0" izz="0.06673"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.20" length="0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.20" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="wheel_front_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_front_left"/>
    <origin xyz="0.40 0.50 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="120" velocity="8"/>
  </joint>

  <link name="wheel_rear_left">
    <inertial>
      <mass value="5.5"/>
      <inertia ixx="0.06673" ixy="0" ixz="0" iyy="0.11" iyz="0" izz="0.06673"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.20" length="0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.20" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="wheel_rear_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_rear_left"/>
    <origin xyz="-0.40 0.50 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="120" velocity="8"/>
  </joint>

  <link name="wheel_front_right">
    <inertial>
      <mass value="5.5"/>
      <inertia ixx="0.06673" ixy="0" ixz="0" iyy="0.11" iyz="0" izz="0.06673"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.20" length="0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.20" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="wheel_front_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_front_right"/>
    <origin xyz="0.40 -0.50 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="120" velocity="8"/>
  </joint>

  <link name="wheel_rear_right">
    <inertial>
      <mass value="5.5"/>
      <inertia ixx="0.06673" ixy="0" ixz="0" iyy="0.11" iyz="0" izz="0.06673"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.20" length="0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.20" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="wheel_rear_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_rear_right"/>
    <origin xyz="-0.40 -0.50 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="120" velocity="8"/>
  </joint>

  <!-- lidar mast on the chassis front: 0.30 m tube, lidar optical centre 0.75 m above the ground -->
  <link name="mast">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.01159" ixy="0" ixz="0" iyy="0.01159" iyz="0" izz="0.000675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.30"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.30"/></geometry>
    </collision>
  </link>
  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/>
    <child link="mast"/>
    <origin xyz="0.50 0 0.25" rpy="0 0 0"/>
  </joint>

  <link name="lidar_link">
    <inertial>
      <mass value="0.8"/>
      <inertia ixx="0.000827" ixy="0" ixz="0" iyy="0.000827" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.05" length="0.07"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.07"/></geometry>
    </collision>
  </link>
  <joint name="lidar_joint" type="fixed">
    <parent link="mast"/>
    <child link="lidar_link"/>
    <origin xyz="0 0 0.30" rpy="0 0 0"/>
  </joint>

  <!-- XRF analyser on the chassis top, rear half -->
  <link name="xrf_analyser">
    <inertial>
      <mass value="3.0"/>
      <inertia ixx="0.01563" ixy="0" ixz="0" iyy="0.02125" iyz="0" izz="0.02563"/>
    </inertial>
    <visual>
      <geometry><box size="0.25 0.20 0.15"/></geometry>
    </visual>
    <collision>
      <geometry><box size="0.25 0.20 0.15"/></geometry>
    </collision>
  </link>
  <joint name="xrf_joint" type="fixed">
    <parent link="base_link"/>
    <child link="xrf_analyser"/>
    <origin xyz="-0.25 0 0.325" rpy="0 0 0"/>
  </joint>

  <!-- auger bracket behind the chassis, and the auger on its prismatic feed: raised, the auger
       tip is 0.15 m above the ground; the 0.55 m stroke takes it 0.40 m into the soil -->
  <link name="auger_bracket">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.02167" ixy="0" ixz="0" iyy="0.02093" iyz="0" izz="0.00407"/>
    </inertial>
    <visual>
      <geometry><box size="0.10 0.12 0.34"/></geometry>
    </visual>
    <collision>
      <geometry><box size="0.10 0.12 0.34"/></geometry>
    </collision>
  </link>
  <joint name="auger_bracket_joint" type="fixed">
    <parent link="base_link"/>
    <child link="auger_bracket"/>
    <origin xyz="-0.65 0 0.10" rpy="0 0 0"/>
  </joint>

  <link name="auger">
    <inertial>
      <origin xyz="0 0 -0.30" rpy="0 0 0"/>
      <mass value="9.0"/>
      <inertia ixx="0.2756" ixy="0" ixz="0" iyy="0.2756" iyz="0" izz="0.01125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.30" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.60"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.30" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.60"/></geometry>
    </collision>
  </link>
  <joint name="auger_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="auger"/>
    <origin xyz="-0.76 0 0.55" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.55" effort="2000" velocity="0.1"/>
  </joint>

</robot>
