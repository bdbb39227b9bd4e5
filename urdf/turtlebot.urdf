<?xml version="1.0"?>
<!--
  turtlebot.urdf — the simulated TurtleBot 2 (Kobuki base) of sim_node, for
  robot_state_publisher and rviz. Plain URDF (no xacro). REP-103 units, REP-105
  frames: base_link at the centre of the base on the floor, x forward, z up.

  Must agree with the simulator's configuration:
   - base radius 0.18 m = config/worlds/*.yaml robot.radius, height 0.2 m =
     config/sim.yaml robot.height (the collision cylinder of sim::BulletWorld);
   - camera_link at config/camera.yaml `mount` (x 0, y 0, z 0.4, yaw 0,
     pitch 0); test/ros/sim_node_test.cpp checks the published TF against it.
   - inertials = config/sim.yaml `base` (the simulator's dynamic body):
     base_inertia_link carries the chassis (mass, yaw inertia; KDL rejects an
     inertia on the root link), the wheels their mass and axle inertia, and
     the wheel joints sit at +-wheel_separation/2, at wheel_radius height;
     test/unit/sim_urdf_test.cpp checks these against sim.yaml.
  camera_optical_frame is the usual optical convention (z forward, x right,
  y down) and is the frame of camera/image. The wheel joints are continuous
  (axis +y: a positive angle rolls forward); sim_node publishes their
  joint_states, and a white spoke on each wheel shows it turning.
-->
<robot name="turtlebot">
  <material name="dark_grey"><color rgba="0.2 0.2 0.2 1.0"/></material>
  <material name="white"><color rgba="0.9 0.9 0.9 1.0"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1.0"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.18" length="0.2"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.18" length="0.2"/></geometry>
    </collision>
  </link>

  <!-- The chassis' mass: the Kobuki base (kobuki.urdf.xacro: 2.4 kg, centre
       of mass 1 cm ahead of the axle; yaw inertia of a cylinder of radius
       0.178 m and height 0.109 m). -->
  <link name="base_inertia_link">
    <inertial>
      <origin xyz="0.01 0 0.0595" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.0214032" ixy="0" ixz="0" iyy="0.0214032" iyz="0" izz="0.0380208"/>
    </inertial>
  </link>
  <joint name="base_inertia_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_inertia_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Plates and the camera post, visual only. -->
  <link name="plate_top_link">
    <visual>
      <geometry><cylinder radius="0.17" length="0.01"/></geometry>
      <material name="white"/>
    </visual>
  </link>
  <joint name="plate_top_joint" type="fixed">
    <parent link="base_link"/>
    <child link="plate_top_link"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
  </joint>

  <link name="wheel_left_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.035" length="0.02"/></geometry>
      <material name="black"/>
    </visual>
    <visual>
      <origin xyz="0 0.011 0.018" rpy="0 0 0"/>
      <geometry><box size="0.006 0.002 0.03"/></geometry>
      <material name="white"/>
    </visual>
    <!-- kobuki.urdf.xacro's 10 g wheel as a cylinder of r 35 mm, w 21 mm:
         axle (y) m r^2/2, across m (3 r^2 + w^2)/12. -->
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="3.43e-06" ixy="0" ixz="0" iyy="6.125e-06" iyz="0" izz="3.43e-06"/>
    </inertial>
  </link>
  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.115 0.035" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="wheel_right_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.035" length="0.02"/></geometry>
      <material name="black"/>
    </visual>
    <visual>
      <origin xyz="0 -0.011 0.018" rpy="0 0 0"/>
      <geometry><box size="0.006 0.002 0.03"/></geometry>
      <material name="white"/>
    </visual>
    <!-- kobuki.urdf.xacro's 10 g wheel as a cylinder of r 35 mm, w 21 mm:
         axle (y) m r^2/2, across m (3 r^2 + w^2)/12. -->
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="3.43e-06" ixy="0" ixz="0" iyy="6.125e-06" iyz="0" izz="3.43e-06"/>
    </inertial>
  </link>
  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.115 0.035" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- The AprilTag camera: config/camera.yaml mount (x, y, z, yaw, pitch). -->
  <link name="camera_link">
    <visual>
      <origin xyz="-0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.18 0.03"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/>
    <child link="camera_link"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
  </joint>

  <link name="camera_optical_frame"/>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>
</robot>
