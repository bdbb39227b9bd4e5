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
  <depend>roslib</depend>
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
  <depend>rosbag</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>urdf</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>rosout</exec_depend>
  <exec_depend>rosservice</exec_depend>
  <exec_depend>rostopic</exec_depend>
  <exec_depend>rosnode</exec_depend>
  <exec_depend>rosparam</exec_depend>
  <exec_depend>rosmsg</exec_depend>

  <depend>eigen</depend>
  <depend>ompl</depend>
  <depend>bullet</depend>
  <depend>apriltag</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>urdfdom</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-yaml</test_depend>
  <!-- bench/plot_paper.py and scripts/results_page.py (bench/run_paper.sh) -->
  <test_depend>python3-matplotlib</test_depend>
</package>
