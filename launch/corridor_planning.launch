<launch>
  <!-- MPTP planning for the corridor world: belief_prm_node (motion service, map,
       roadmap and belief ellipses) and task_planner_node (~plan service).
       roslaunch mptp corridor_planning.launch cost_mode:=mptp density:=1.5 seed:=1 rviz:=false
       Then: rosservice call /task_planner/plan ... (see README).
       Parallel motion queries: threads:=N (in_process, N = 0: the cores), or
       transport:=service workers:=N (N belief_prm_node workers; with
       worker_machine:=NAME the extra ones run on a <machine> declared by
       the including file: see motion_workers.launch). -->
  <arg name="cost_mode" default="mptp"/>   <!-- euclidean | sigma_euclidean | petlon | mptp -->
  <arg name="density" default="1.5"/>      <!-- pose instantiations per m^2 in each region -->
  <arg name="seed" default="1"/>           <!-- roadmap and simulated-observation seed -->
  <arg name="transport" default="in_process"/>  <!-- in_process | service -->
  <arg name="threads" default="0"/>        <!-- in_process: motion queries at once (0: the cores) -->
  <arg name="workers" default="1"/>        <!-- service: belief_prm_node workers -->
  <arg name="worker_machine" default=""/>  <!-- service: <machine> of the extra workers ("" = here) -->
  <arg name="rviz" default="false"/>
  <!-- respawn: a node that dies is started again (the motion workers rebuild
       the same roadmap; the planner waits for them, ~motion_reconnect_seconds) -->
  <arg name="respawn" default="true"/>
  <!-- service: none (a lost motion service is status 9) | in_process (plan in the planner node) -->
  <arg name="fallback" default="none"/>
  <!-- extra KEY=VALUE overrides of config/belief_prm.yaml, e.g. [clearance_margin=0.1] -->
  <arg name="attachment_set" default="[]"/>
  <arg name="world_file" default="config/worlds/corridor.yaml"/>

  <node pkg="mptp" type="belief_prm_node" name="belief_prm" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <rosparam command="load" file="$(find mptp)/config/belief_prm_node.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="cost_mode" value="$(arg cost_mode)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="density" value="$(arg density)"/>
    <rosparam param="attachment_set" subst_value="true">$(arg attachment_set)</rosparam>
  </node>

  <node pkg="mptp" type="task_planner_node" name="task_planner" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <rosparam command="load" file="$(find mptp)/config/task_planner.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="domain_file" value="pddl/corridor/domain.pddl"/>
    <param name="cost_mode" value="$(arg cost_mode)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="density" value="$(arg density)"/>
    <rosparam param="attachment_set" subst_value="true">$(arg attachment_set)</rosparam>
    <param name="attachment_transport" value="$(arg transport)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="motion_workers" value="$(arg workers)"/>
    <param name="fallback" value="$(arg fallback)"/>
  </node>

  <include if="$(eval arg('transport') == 'service' and arg('workers') > 1)"
           file="$(find mptp)/launch/motion_workers.launch">
    <arg name="count" value="$(eval arg('workers') - 1)"/>
    <arg name="machine" value="$(arg worker_machine)"/>
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="cost_mode" value="$(arg cost_mode)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="density" value="$(arg density)"/>
    <arg name="attachment_set" value="$(arg attachment_set)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mptp)/config/mptp.rviz"/>
</launch>
