#!/usr/bin/env bash
# Transport overhead of the plan service: in-process motion module against
# belief_prm_node's service (deferred and batched queries), office problems,
# PETLON and MPTP cost. Prints a table; the plans must be identical.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
export ROS_MASTER_URI=http://localhost:11431
roslaunch -p 11431 "$MPTP_REPO/bench/transport_bench.launch" > /tmp/mptp_transport_bench.log 2>&1 &
LAUNCH=$!
trap 'kill $LAUNCH 2>/dev/null || true' EXIT
for _ in $(seq 1 120); do rostopic list >/dev/null 2>&1 && break; sleep 0.5; done
printf "%-34s %-8s %-18s %10s %12s %10s %10s\n" problem mode transport wall_s planner_s calls cost
for problem in office_c2 office_c3_c4_c6_c9; do
  for mode in petlon mptp; do
    for t in in_process service_deferred service_batched; do
      start=$(date +%s.%N)
      out=$(rosservice call --wait /$t/plan "{problem_path: pddl/office/problems/$problem.pddl, cost_mode: $mode, time_limit: 300}")
      end=$(date +%s.%N)
      planner=$(echo "$out" | awk '/total_seconds/{print $2}')
      calls=$(echo "$out" | awk '/attachment_calls/{print $2}')
      cost=$(echo "$out" | awk '/total_cost/{print $2}')
      printf "%-34s %-8s %-18s %10.3f %12.3f %10s %10.3f\n" "$problem" "$mode" "$t" "$(awk "BEGIN{print $end - $start}")" "$planner" "$calls" "$cost"
    done
  done
done
