#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages + build) and runs the main demo:
# renders and summarises the office world, then plans the paper's office
# mission (collect from c3, c4, c6, c9, deliver through the lift) with fixed
# table costs and with the belief-space PRM (MPTP cost), and validates both
# plans independently; then executes the mission end to end, headless, in the
# simulator (roslaunch mptp office_demo.launch: Bullet TurtleBot, AprilTag
# camera, EKF, executor with replanning), printing each step as it runs.
# MPTP_DEMO_EXECUTE=0 skips the execution; MPTP_DEMO_RVIZ=1 shows it in rviz.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
"$MPTP_REPO/scripts/setup.sh"
mptp_source_devel

OUT="$MPTP_REPO/build/demo"
mkdir -p "$OUT"
cd "$MPTP_REPO"
rosrun mptp mptp_render_world config/worlds/office.yaml "$OUT/office.png"
DOMAIN=pddl/office/domain.pddl
PROBLEM=pddl/office/problems/office_c3_c4_c6_c9.pddl
echo
echo "== Office mission with table costs (distances between region centres)"
rosrun mptp mptp_plan "$DOMAIN" "$PROBLEM" --attachment table --attachment-config pddl/office/tables/office.yaml \
  | tee "$OUT/office_table.plan"
rosrun mptp mptp_validate "$DOMAIN" "$PROBLEM" "$OUT/office_table.plan" \
  --attachment table --attachment-config pddl/office/tables/office.yaml
echo
echo "== Office mission with belief-space motion costs (MPTP cost, d = 1.5)"
status=0
rosrun mptp mptp_plan "$DOMAIN" "$PROBLEM" --attachment belief_prm --attachment-config config/belief_prm.yaml \
  --set cost_mode=mptp -n -t "${MPTP_DEMO_TIME:-60}" --json "$OUT/office_mptp.json" \
  | tee "$OUT/office_mptp.plan" || status=$?
if [ "$status" -eq 0 ]; then
  grep -v '^; plan found' "$OUT/office_mptp.plan" | awk '/^; status/{p=1} p' > "$OUT/office_mptp_final.plan"
  rosrun mptp mptp_validate "$DOMAIN" "$PROBLEM" "$OUT/office_mptp_final.plan" \
    --attachment belief_prm --attachment-config config/belief_prm.yaml --set world_file=config/worlds/office.yaml
fi
if [ "${MPTP_DEMO_EXECUTE:-1}" != 0 ]; then
  echo
  echo "== Office mission executed in the simulator (roslaunch mptp office_demo.launch)"
  rviz=false
  [ "${MPTP_DEMO_RVIZ:-0}" = 1 ] && rviz=true
  # roslaunch exits 0 whatever the mission's outcome: the mission client's
  # last lines say it.
  roslaunch "$MPTP_REPO/launch/office_demo.launch" rviz:="$rviz" 2>&1 | tee "$OUT/office_execution.log" | grep -a --line-buffered "mission: \|executor: " || true
  if grep -aq "mission: mission complete" "$OUT/office_execution.log"; then
    echo "office mission executed: complete (log: $OUT/office_execution.log)"
  else
    echo "office mission executed: NOT complete (log: $OUT/office_execution.log)"
    [ "$status" -eq 0 ] && status=1
  fi
fi
echo
echo "demo outputs in $OUT"
exit $status
