#!/usr/bin/env bash
# Starts Xvfb and rviz headless on the office planning launch, asks the plan
# service for "collect from c3 and c6" (MPTP cost), and saves a screenshot.
# Usage: scripts/rviz_screenshot.sh [OUT.png] [GOAL_REGION ...]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
[ "${MPTP_SKIP_SETUP:-0}" = 1 ] || "$MPTP_REPO/scripts/setup.sh" --with-rviz
mptp_source_devel
OUT="${1:-$MPTP_REPO/docs/rviz_office_c3_c6_mptp.png}"
shift || true
GOALS=("$@")
[ ${#GOALS[@]} -eq 0 ] && GOALS=(c3 c6)
goal_list=$(printf '"%s", ' "${GOALS[@]}"); goal_list="[${goal_list%, }]"
DISPLAY_NUM=:99
Xvfb "$DISPLAY_NUM" -screen 0 1280x800x24 >/dev/null 2>&1 &
XVFB=$!
export DISPLAY=$DISPLAY_NUM
export ROS_MASTER_URI=http://localhost:11390
roslaunch -p 11390 "$MPTP_REPO/launch/office_planning.launch" rviz:=true > /tmp/mptp_rviz_launch.log 2>&1 &
LAUNCH=$!
cleanup() { kill "$LAUNCH" 2>/dev/null || true; sleep 2; kill "$XVFB" 2>/dev/null || true; }
trap cleanup EXIT
for _ in $(seq 1 120); do rostopic list >/dev/null 2>&1 && break; sleep 0.5; done
rosservice call --wait /task_planner/plan "{goal_regions: $goal_list, cost_mode: mptp, time_limit: 120}" > /tmp/mptp_rviz_plan.txt
sleep 8   # let rviz draw the latched map, roadmap, path and ellipses
import -display "$DISPLAY_NUM" -window root "$OUT"
echo "screenshot: $OUT"
grep -E "^status|total_cost" /tmp/mptp_rviz_plan.txt | head -3 || true
