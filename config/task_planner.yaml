# task_planner_node parameters (private namespace ~). Paths that do not start
# with '/' are relative to the mptp package's source directory.

# world_file: the world YAML (regions, landmarks, doors); used for goal_regions
#   requests and for the start region of a start_belief. (string)
world_file: config/worlds/office.yaml
# domain_file: the PDDL domain used when a request gives none. (string)
domain_file: pddl/office/domain.pddl
# attachment: the semantic attachment (motion module) by registry name:
#   belief_prm (belief-space PRM) or table (fixed costs from a YAML). (string)
attachment: belief_prm
# attachment_config: the attachment's YAML. (string)
attachment_config: config/belief_prm.yaml
# attachment_transport: in_process (call the module in this node) or service
#   (call belief_prm_node's motion_service, e.g. on another machine). Both give
#   identical plans. (string, default in_process)
attachment_transport: in_process
# motion_service: belief_prm_node's batch query service, for the service
#   transport; its sibling <namespace>/describe must exist too. (string)
motion_service: /belief_prm/motion_cost
# motion_workers: with the service transport, the number of belief_prm_node
#   workers a batch of motion queries is spread over: motion_service itself
#   and the same service of the nodes named <node>_1 .. <node>_(N-1) (e.g.
#   /belief_prm_1/motion_cost), each started with the same world,
#   configuration, seed and density (launch: workers:=N). Plans are the same
#   for any N. (int, default 1)
motion_workers: 1
# threads: with the in_process transport, the number of motion queries
#   evaluated at once on a thread pool; 0 = the number of cores, 1 = one at
#   a time. Plans are the same for any value. (int, default 0)
threads: 0
# cost_mode: euclidean | sigma_euclidean | petlon | mptp; "" keeps the
#   attachment configuration's. A request's cost_mode overrides it. (string)
cost_mode: ""
# frame_id: frame of the published plan paths (REP-105). (string, default map)
frame_id: map
# time_limit: planning time limit when a request gives 0 [s]. (double, default 60)
time_limit: 60.0
# memory_limit_mb: the planner stops cleanly above this resident memory [MB]. (double, default 4000)
memory_limit_mb: 4000.0
# epsilon: separation of dependent happenings [s]. (double, default 0.01)
epsilon: 0.01
# feasibility: prune (cheapest plan whose actions are all feasible) or
#   check_final (the paper's: search ignoring feasibility, then reject the
#   optimal plan if one of its actions is infeasible). (string, default prune)
feasibility: prune
# seed: >= 0 overrides the attachment's seed (roadmap sampling and simulated
#   observations); -1 keeps the configuration's. (int, default -1)
seed: -1
# defer_attachment_calls: call the motion module for a successor only when
#   the search pops it (fewer calls); false evaluates all successors of a
#   state in one batch (fewer round trips with the service transport).
#   (bool, default true)
defer_attachment_calls: true
# density: > 0 overrides the attachment's roadmap density d [samples/m^2]
#   (paper: 1, 1.5, 2); -1 keeps the configuration's. (double, default -1)
density: -1
# attachment_set: extra KEY=VALUE overrides of the attachment's configuration,
#   applied after the ones above (as mptp_plan --set), e.g.
#   [clearance_margin=0.1] for the executed demos. (list of strings, default [])
attachment_set: []
# motion_reconnect_seconds: with the service transport, how long a motion
#   worker that stopped answering mid-plan is waited for (a respawned
#   belief_prm_node rebuilds its roadmap, and ~describe's fingerprint must
#   match) before the request fails in transport [s]. (double, default 20)
motion_reconnect_seconds: 20.0
# fallback: with the service transport, what a request gets when the motion
#   service is lost: none (status 9, TRANSPORT_FAILURE, saying which service
#   and how long it was waited for) or in_process (the request is planned
#   again in this node, in the time left, with the same module built from the
#   same world, configuration, seed and density; its fingerprint must equal
#   the workers'). (string, default none)
fallback: none
