<launch>
  <!-- Publishes a world's map and markers. Usage: roslaunch mptp world.launch world:=office -->
  <arg name="world" default="office"/>
  <node pkg="mptp" type="world_server_node" name="world_server" output="screen">
    <rosparam command="load" file="$(find mptp)/config/world_server.yaml"/>
    <param name="world_file" value="$(find mptp)/config/worlds/$(arg world).yaml"/>
  </node>
</launch>
