# belief_prm_node parameters (private namespace ~). Paths that do not start
# with '/' are relative to the mptp package's source directory.

# world_file: the world YAML the roadmap is built on. (string)
world_file: config/worlds/office.yaml
# attachment: the motion module by registry name (belief_prm; table for
#   fixed costs). (string, default belief_prm)
attachment: belief_prm
# attachment_config: the module's YAML (documents every key). (string)
attachment_config: config/belief_prm.yaml
# cost_mode: euclidean | sigma_euclidean | petlon | mptp; "" keeps the
#   configuration's. A query's cost_mode overrides it. (string)
cost_mode: ""
# frame_id: frame of the map and markers (REP-105). (string, default map)
frame_id: map
# plan_topic: the task planner's latched last plan, whose belief ellipses are
#   republished on ~belief_ellipses. (string)
plan_topic: /task_planner/last_plan
# seed: >= 0 overrides the roadmap and observation seeds; -1 keeps the
#   configuration's. (int, default -1)
seed: -1
# density: > 0 overrides the roadmap density d [samples/m^2]; -1 keeps the
#   configuration's. (double, default -1)
density: -1
# attachment_set: extra KEY=VALUE overrides of the attachment's configuration,
#   applied after the ones above (as mptp_plan --set), e.g.
#   [clearance_margin=0.1] for the executed demos. (list of strings, default [])
attachment_set: []
# publish_views: publish the map, the world and roadmap markers and the plan's
#   belief ellipses; false for the extra motion workers of a task planner
#   (launch: workers:=N), which only serve ~motion_cost. (bool, default true)
publish_views: true
