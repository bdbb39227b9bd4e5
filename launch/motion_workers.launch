<launch>
  <!-- Extra motion workers for a task planner with the service transport:
       belief_prm_node instances named $(arg name)_1 .. $(arg name)_$(arg count),
       each with the same world, configuration, seed and density as the main
       $(arg name) node (the task planner checks that they describe the same
       module), serving only ~motion_cost and ~describe. Included by
       office_planning.launch and corridor_planning.launch (workers:=N starts
       N - 1 of them); it includes itself once per worker.

       machine: the <machine> each worker runs on ("" = this host). To spread
       the workers over several hosts, declare the hosts in the including
       launch file, e.g.
         <machine name="planner2" address="planner2.local" user="ros"
                  env-loader="/opt/mptp/env.sh"/>
       where env.sh sources the ROS set-up and the mptp devel or install space
       of that host and then runs exec "$@"; roslaunch starts nodes there over
       SSH (the host key must be in ~/.ssh/known_hosts). Every host needs the
       same mptp build and package files (world, config), and ROS_MASTER_URI
       must reach the master; set ROS_IP or ROS_HOSTNAME on each host. -->
  <arg name="count"/>
  <arg name="name" default="belief_prm"/>
  <arg name="machine" default=""/>
  <arg name="world_file"/>
  <arg name="cost_mode"/>
  <arg name="seed"/>
  <arg name="density"/>
  <arg name="attachment_set" default="[]"/>
  <arg name="respawn" default="true"/>

  <node pkg="mptp" type="belief_prm_node" name="$(arg name)_$(arg count)" machine="$(arg machine)"
        output="screen" respawn="$(arg respawn)" respawn_delay="1">
    <rosparam command="load" file="$(find mptp)/config/belief_prm_node.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="cost_mode" value="$(arg cost_mode)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="density" value="$(arg density)"/>
    <param name="publish_views" value="false"/>
    <rosparam param="attachment_set" subst_value="true">$(arg attachment_set)</rosparam>
  </node>

  <include if="$(eval arg('count') > 1)" file="$(find mptp)/launch/motion_workers.launch">
    <arg name="count" value="$(eval arg('count') - 1)"/>
    <arg name="name" value="$(arg name)"/>
    <arg name="machine" value="$(arg machine)"/>
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="cost_mode" value="$(arg cost_mode)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="density" value="$(arg density)"/>
    <arg name="attachment_set" value="$(arg attachment_set)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
</launch>
