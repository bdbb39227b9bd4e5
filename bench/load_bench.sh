#!/usr/bin/env bash
# Issue 16 item 5: 1,000 plan requests in a row to one task_planner_node
# (office, MPTP cost, the service transport to belief_prm_node), checked by
# bench/load_bench.py, with the node's resident memory after 100 and 1000.
# Usage: bench/load_bench.sh [N]   (N requests, default 1000)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
n="${1:-1000}"
log="$(mktemp)"
roslaunch mptp office_planning.launch transport:=service >"$log" 2>&1 &
launch=$!
trap 'kill -INT $launch 2>/dev/null; wait $launch 2>/dev/null || true' EXIT
for _ in $(seq 120); do
  pid="$(pgrep -f '__name:=task_planner( |$)' | head -1 || true)"
  [ -n "$pid" ] && break
  sleep 1
done
[ -n "$pid" ] || { echo "load_bench: task_planner_node did not start (log $log)"; exit 2; }
motion_pid="$(pgrep -f '__name:=belief_prm( |$)' | head -1 || true)"
/usr/bin/python3 "$MPTP_REPO/bench/load_bench.py" "$pid" "$n" "${motion_pid:-0}"
