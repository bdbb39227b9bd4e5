<launch>
  <!-- One trial of the executed Monte Carlo (bench/sim_monte_carlo.sh): the
       office or corridor demo without its mission client, the executor set to
       follow the plan on the estimate as the paper's trials do (no replanning,
       no scan stops or avoidance, no scan-matching recovery, no map check),
       and bench/ros/sim_trial_node, which plans, keeps the first `steps`
       steps, executes them, stops at the first contact and ends the launch.
       The simulator draws the EKF's start mean from the start belief with
       start_draw_seed (the robot starts at the world's start), so each trial
       starts from a sample of the prior, as the paper's do. -->
  <arg name="scenario" default="office"/>   <!-- office | corridor -->
  <arg name="goal_regions" default="[c3]"/>
  <arg name="steps" default="1"/>           <!-- plan steps to execute; 0 = all -->
  <arg name="cost_mode" default="mptp"/>
  <arg name="seed" default="1"/>            <!-- the planner's roadmap and observation seed -->
  <arg name="sim_seed" default="1"/>
  <arg name="start_draw_seed" default="1"/>
  <arg name="run" default="1"/>
  <arg name="trace_file" default=""/>
  <arg name="belief_config" default="config/belief.yaml"/>
  <include file="$(find mptp)/launch/$(arg scenario)_demo.launch">
    <arg name="mission" value="false"/>
    <arg name="real_time_factor" value="0"/>
    <arg name="cost_mode" value="$(arg cost_mode)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="sim_seed" value="$(arg sim_seed)"/>
    <arg name="start_draw_seed" value="$(arg start_draw_seed)"/>
    <arg name="belief_config" value="$(arg belief_config)"/>
    <arg name="eta_factor" value="1000000000.0"/>
    <arg name="trace_factor" value="1000000000.0"/>
  </include>
  <!-- Follow the plan, nothing else (these come after the executor's own
       configuration and replace it). -->
  <param name="/executor/max_replans" value="0"/>
  <param name="/executor/use_scan" value="false"/>
  <param name="/executor/avoid_obstacles" value="false"/>
  <param name="/executor/scan_match_recovery" value="false"/>
  <param name="/executor/map_check" value="false"/>
  <node pkg="mptp" type="sim_trial_node" name="sim_trial" output="screen" required="true">
    <rosparam param="goal_regions" subst_value="true">$(arg goal_regions)</rosparam>
    <param name="cost_mode" value="$(arg cost_mode)"/>
    <param name="steps" value="$(arg steps)"/>
    <param name="run" value="$(arg run)"/>
    <param name="trace_file" value="$(arg trace_file)"/>
  </node>
</launch>
