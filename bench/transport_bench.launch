<launch>
  <!-- Transport overhead: the same plans in-process and through belief_prm_node's
       ~motion_cost service, with deferred (one query per call) and batched
       (one call per expanded state) attachment evaluation. Run by bench/transport_bench.sh. -->
  <node pkg="mptp" type="belief_prm_node" name="belief_prm">
    <rosparam command="load" file="$(find mptp)/config/belief_prm_node.yaml"/>
  </node>
  <node pkg="mptp" type="task_planner_node" name="in_process">
    <rosparam command="load" file="$(find mptp)/config/task_planner.yaml"/>
  </node>
  <node pkg="mptp" type="task_planner_node" name="service_deferred">
    <rosparam command="load" file="$(find mptp)/config/task_planner.yaml"/>
    <param name="attachment_transport" value="service"/>
  </node>
  <node pkg="mptp" type="task_planner_node" name="service_batched">
    <rosparam command="load" file="$(find mptp)/config/task_planner.yaml"/>
    <param name="attachment_transport" value="service"/>
    <param name="defer_attachment_calls" value="false"/>
  </node>
</launch>
