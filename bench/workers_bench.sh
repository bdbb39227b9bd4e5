#!/usr/bin/env bash
# Motion workers over ROS (issue 14 item 6): office_planning.launch with the
# service transport and workers:=N (N = 1, 2 by default: WORKERS="1 2 3"),
# MPTP cost. For each N a fresh launch (the workers' memos start empty), then
# one plan per problem; prints the wall time of the service call, the
# planner's own time, the attachment calls and the cost. The plans must be
# the same for every N (same cost printed).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
export ROS_MASTER_URI=http://localhost:11432
WORKERS=${WORKERS:-"1 2"}
printf "%-12s %7s %10s %12s %10s %12s\n" problem workers wall_s planner_s calls cost
for n in $WORKERS; do
  roslaunch -p 11432 "$MPTP_REPO/launch/office_planning.launch" transport:=service workers:="$n" \
    > "/tmp/mptp_workers_bench_$n.log" 2>&1 &
  LAUNCH=$!
  trap 'kill $LAUNCH 2>/dev/null || true' EXIT
  for _ in $(seq 1 240); do rosservice list 2>/dev/null | grep -q /task_planner/plan && break; sleep 0.5; done
  for problem in office_c4 office_c6; do
    start=$(date +%s.%N)
    out=$(rosservice call --wait /task_planner/plan "{problem_path: pddl/office/problems/$problem.pddl, time_limit: 300}")
    end=$(date +%s.%N)
    planner=$(echo "$out" | awk '/total_seconds/{print $2}')
    calls=$(echo "$out" | awk '/attachment_calls/{print $2}')
    cost=$(echo "$out" | awk '/total_cost/{print $2}')
    printf "%-12s %7s %10.3f %12.3f %10s %12.6f\n" "$problem" "$n" "$(awk "BEGIN{print $end - $start}")" "$planner" "$calls" "$cost"
  done
  kill $LAUNCH 2>/dev/null || true
  wait $LAUNCH 2>/dev/null || true
  sleep 2
done
