<launch>
  <!-- The office mission end to end: the simulated TurtleBot (Bullet, AprilTag
       camera), EKF localisation, the MPTP planners, the executor, and a
       mission client that prints each step and ends the launch when done.
       roslaunch mptp office_demo.launch [cost_mode:=mptp] [rviz:=true] [real_time_factor:=0] -->
  <arg name="cost_mode" default="mptp"/>
  <arg name="density" default="1.5"/>
  <arg name="seed" default="1"/>         <!-- roadmap sampling and simulated observations -->
  <arg name="sim_seed" default="1"/>     <!-- the simulator's odometry and camera noise -->
  <arg name="start_draw_seed" default="0"/>  <!-- > 0: the EKF start mean drawn from the start belief (sim.launch) -->
  <!-- the planner's and the EKF's models (belief.yaml, or one including a calibration) -->
  <arg name="belief_config" default="config/belief.yaml"/>
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="0"/>   <!-- 0: as fast as possible -->
  <arg name="goal_regions" default="[c3, c4, c6, c9]"/>
  <arg name="plan_time_limit" default="30"/>
  <!-- Roadmap clearance beyond the robot's radius for executed paths: the
       robot steers on an uncertain estimate, so edges that graze walls at the
       planner's default (0) make it stop at door edges and corners. -->
  <arg name="clearance_margin" default="0.1"/>
  <!-- false: no mission client (the rostests send the mission themselves) -->
  <arg name="mission" default="true"/>
  <!-- executor: replan when tr(Sigma) > eta * eta_factor (config/executor.yaml) -->
  <arg name="eta_factor" default="1.5"/>
  <!-- executor: its uncertainty budget (the world's eta) -->
  <arg name="eta" default="3.0"/>
  <!-- executor: ... or when it exceeds trace_factor x the plan's own trace there -->
  <arg name="trace_factor" default="2.0"/>
  <arg name="world_file" default="config/worlds/office.yaml"/>
  <!-- executor: where missions are recorded for a restarted executor ("" = $ROS_HOME/mptp_missions) -->
  <arg name="executor_state_dir" default=""/>

  <include file="$(find mptp)/launch/sim.launch">
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="sim_seed" value="$(arg sim_seed)"/>
    <arg name="start_draw_seed" value="$(arg start_draw_seed)"/>
    <arg name="belief_config" value="$(arg belief_config)"/>
    <arg name="rviz" value="false"/>
  </include>
  <include file="$(find mptp)/launch/office_planning.launch">
    <arg name="cost_mode" value="$(arg cost_mode)"/>
    <arg name="density" value="$(arg density)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="attachment_set" value="[clearance_margin=$(arg clearance_margin), belief_file=$(arg belief_config)]"/>
  </include>
  <!-- The executor respawns; mission_node sends the mission again and the
       executor resumes it from its record (config/executor.yaml state_dir).
       mission_node stays required: its exit ends the launch. -->
  <node pkg="mptp" type="executor_node" name="executor" output="screen" respawn="true" respawn_delay="1">
    <rosparam command="load" file="$(find mptp)/config/executor.yaml"/>
    <param name="eta" value="$(arg eta)"/>
    <param name="replan_time_limit" value="$(arg plan_time_limit)"/>
    <param name="eta_factor" value="$(arg eta_factor)"/>
    <param name="trace_factor" value="$(arg trace_factor)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="state_dir" value="$(arg executor_state_dir)"/>
  </node>
  <node if="$(arg mission)" pkg="mptp" type="mission_node" name="mission" output="screen" required="true">
    <rosparam param="goal_regions" subst_value="true">$(arg goal_regions)</rosparam>
    <param name="cost_mode" value="$(arg cost_mode)"/>
  </node>
</launch>
