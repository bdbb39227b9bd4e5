<launch>
  <!-- Records a calibration run for mptp_calibrate (issue 12 item 4):
       the simulated robot (no other robots, free-running) is driven by
       calibration_driver_node through the odometry routine and then placed
       at observation stops, while rosbag records odom, ground_truth and
       tag_detections. The launch ends when the driver is done; then fit the
       bag with mptp_calibrate's bag option (README, "Calibration"):
         roslaunch mptp calibrate.launch bag:=/tmp/calibration.bag
       A real robot: record the same topics (ground_truth from motion capture
       as nav_msgs/Odometry) while driving this routine with stops:=0. -->
  <arg name="world" default="office"/>
  <arg name="world_file" default="config/worlds/$(arg world).yaml"/>
  <arg name="bag" default="calibration.bag"/>         <!-- relative: in ~/.ros -->
  <arg name="segments" default="400"/>
  <arg name="stops" default="1500"/>
  <arg name="seed" default="1"/>                      <!-- routine, stops, and the simulator's noise -->
  <arg name="real_time_factor" default="1.0"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="mptp" type="sim_node" name="sim" output="screen" required="true">
    <rosparam command="load" file="$(find mptp)/config/sim_node.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="camera_seed" value="$(arg seed)"/>
    <param name="dynamic_obstacles" value="false"/>   <!-- an empty calibration floor -->
    <param name="lockstep" value="false"/>            <!-- nothing to wait for -->
  </node>

  <node pkg="mptp" type="calibration_driver_node" name="calibration_driver" output="screen" required="true">
    <rosparam command="load" file="$(find mptp)/config/calibration_driver.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="segments" value="$(arg segments)"/>
    <param name="stops" value="$(arg stops)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>

  <node pkg="rosbag" type="record" name="record" output="screen"
        args="--lz4 -O $(arg bag) /odom /ground_truth /tag_detections"/>
</launch>
