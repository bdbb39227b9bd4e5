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
  No <inertial>: the simulated body is kinematic (mass only informative, see
  config/sim.yaml), and KDL rejects an inertia on the root link.
  camera_optical_frame is the usual optical convention (z forward, x right,
  y down) and is the frame of camera/image. The wheels are drawn only: their
  joints are fixed because the simulator publishes no joint_states.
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
  </link>
  <joint name="wheel_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.115 0.035" rpy="0 0 0"/>
  </joint>

  <link name="wheel_right_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.035" length="0.02"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="wheel_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.115 0.035" rpy="0 0 0"/>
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
