# A task-motion plan, as task_planner_node returns and publishes it.
std_msgs/Header header        # frame of the paths (REP-105: map)
int32 status                  # mptp_plan's exit codes: 0 plan, 2 no plan, 3 input error, 4 time limit, 5 memory limit, 9 transport failure (the motion service was lost)
string status_name            # optimal, best found, unsolvable, no feasible plan, ...
string message
mptp/PlanStep[] steps
float64 total_cost
float64 makespan              # [s]
mptp/PlanStatistics statistics
