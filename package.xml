<?xml version="1.0"?>
<package format="2">
  <name>mptp</name>
  <version>0.1.0</version>
  <description>
    MPTP: motion-planning-aware temporal task planning for mobile-robot navigation
    in belief space. A POPF-style temporal PDDL planner with semantic attachments to
    a belief-space PRM, ROS planning and execution nodes, a Bullet-simulated
    diff-drive robot with an AprilTag camera, and benchmarks.
  </description>
  <maintainer email="mptp@example.org">mptp developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>

  <depend>eigen</depend>
  <depend>ompl</depend>
  <depend>bullet</depend>
  <depend>apriltag</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>urdfdom</depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
