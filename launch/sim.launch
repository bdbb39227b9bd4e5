<launch>
  <!-- The simulated TurtleBot (Bullet + AprilTag camera), its URDF through
       robot_state_publisher and the EKF localisation, all on sim time.
       roslaunch mptp sim.launch world:=office real_time_factor:=1.0 rviz:=false -->
  <arg name="world" default="office"/>             <!-- office | corridor -->
  <arg name="world_file" default="config/worlds/$(arg world).yaml"/>
  <arg name="real_time_factor" default="1.0"/>     <!-- <= 0: as fast as possible -->
  <arg name="rviz" default="false"/>
  <arg name="sim_seed" default="1"/>               <!-- odometry and camera pixel noise -->
  <!-- the EKF's model (the simulator reads none): config/belief.yaml, or one
       that includes a calibration -->
  <arg name="belief_config" default="config/belief.yaml"/>
  <!-- > 0: the EKF's start mean is drawn from the world's start belief with
       this seed (the robot stands at the world's start); 0: that start -->
  <arg name="start_draw_seed" default="0"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find mptp)/urdf/turtlebot.urdf"/>

  <node pkg="mptp" type="sim_node" name="sim" output="screen" required="true">
    <rosparam command="load" file="$(find mptp)/config/sim_node.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg sim_seed)"/>
    <param name="camera_seed" value="$(arg sim_seed)"/>
  </node>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="20.0"/>
  </node>

  <!-- respawns: a new node of this launch resumes from the belief the old one
       recorded (config/ekf_localization.yaml state_file) -->
  <node pkg="mptp" type="ekf_localization_node" name="ekf_localization" output="screen"
        respawn="true" respawn_delay="0.5">
    <rosparam command="load" file="$(find mptp)/config/ekf_localization.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="belief_config" value="$(arg belief_config)"/>
    <param name="start_draw_seed" value="$(arg start_draw_seed)"/>
  </node>

  <!-- rviz (and the map it draws under the robot) only on request. -->
  <group if="$(arg rviz)">
    <node pkg="mptp" type="world_server_node" name="world_server">
      <rosparam command="load" file="$(find mptp)/config/world_server.yaml"/>
      <param name="world_file" value="$(arg world_file)"/>
    </node>
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find mptp)/config/sim.rviz"/>
  </group>
</launch>
