#!/usr/bin/env bash
# Executes office and corridor missions end to end through the simulator
# (office_mission.test, corridor_mission.test: sim_node, EKF, MPTP planner,
# executor) and prints, per run, the execution
# time in sim seconds, steps, replans, contacts and the localisation error
# statistics (EKF belief against the simulator's ground truth): mean and max
# position error, the run-average NEES and its 95 % bound (see
# test/ros/mission_run.h); then, per mission, how many runs completed.
#   bench/office_execution_bench.sh [-m "c2 c4 c6 full corridor"] [-s "1 2 3"] [-b belief.yaml] [-t tag]
# Missions: c2, c4, c6 are the paper's Table 1 problems
# (pddl/office/problems/office_c{2,4,6}.pddl; the paper reports 140 s, 366 s
# and 665 s); full is the demo's mission (c3, c4, c6, c9, then the lift);
# corridor visits r2 and r3 of the corridor world through its automatic doors.
# -s lists simulator seeds (odometry and camera noise; the planner's seed stays 1);
# the EKF's start mean is drawn from the world's start belief with the same
# seed (start_draw_seed), so that the initial error is a sample of the prior
# the NEES is measured against (the robot itself starts at the world's start).
# -b gives the planner's and the EKF's model (default config/belief.yaml; e.g.
# one that includes a calibration); -t names the output files (default: none).
# At the end, per mission: runs complete, and runs whose run-average NEES lies
# inside its two-sided 95 % bound (issue 12 item 6).
# Writes bench/out/office_execution.csv and a trace per run
# (bench/out/office_execution_<mission>_s<seed>.csv: t, truth, belief, NEES).
# Run on purpose, not in CI (about 2-5 min of wall time per run).
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
MISSIONS="c2 c4 c6"
SEEDS="1"
BELIEF="config/belief.yaml"
TAG=""
while getopts "m:s:b:t:" o; do
  case "$o" in
    m) MISSIONS="$OPTARG" ;;
    s) SEEDS="$OPTARG" ;;
    b) BELIEF="$OPTARG" ;;
    t) TAG="_$OPTARG" ;;
    *) echo "usage: $0 [-m \"c2 c4 c6 full corridor\"] [-s \"1 2 3\"] [-b belief.yaml] [-t tag]" >&2; exit 2 ;;
  esac
done
OUT="$MPTP_REPO/bench/out"
mkdir -p "$OUT"
CSV="$OUT/office_execution$TAG.csv"
declare -A GOALS=([c2]="[c2, c8]" [c4]="[c1, c4, c7, c9]" [c6]="[c1, c2, c4, c5, c7, c9]" [full]="[c3, c4, c6, c9]"
                  [corridor]="[r2, r3]")
echo "mission,sim_seed,status,time_s,steps,replans,collisions,err_mean_m,err_max_m,nees_avg,nees_lo,nees_hi,n_eff,max_trace,belief_config" > "$CSV"
echo "belief_config: $BELIEF"
printf "%-8s %-4s %-6s %8s %5s %7s %5s %8s %8s %7s %17s\n" mission seed status time_s steps replans coll err_mean err_max nees "nees 95% bound"
declare -A RUNS=() DONE=() INSIDE=()
for m in $MISSIONS; do
  [ -n "${GOALS[$m]:-}" ] || { echo "unknown mission '$m' (c2, c4, c6, full, corridor)" >&2; exit 2; }
  launch=office_mission.test
  [ "$m" = corridor ] && launch=corridor_mission.test
  for s in $SEEDS; do
    log="$OUT/office_execution${TAG}_${m}_s$s.log"
    RUNS[$m]=$(( ${RUNS[$m]:-0} + 1 ))
    MPTP_MISSION_TRACE="$OUT/office_execution${TAG}_${m}_s$s.csv" \
      rostest --text mptp "$launch" goal_regions:="${GOALS[$m]}" sim_seed:="$s" start_draw_seed:="$s" belief_config:="$BELIEF" > "$log" 2>&1
    line=$(grep -ao 'mission_summary .*' "$log" | tail -1)
    if [ -z "$line" ]; then
      printf "%-8s %-4s %s\n" "$m" "$s" "no result (see $log)"
      echo "$m,$s,none,,,,,,,,,,,,$BELIEF" >> "$CSV"
      continue
    fi
    get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$line"; }
    [ "$(get status)" = 0 ] && DONE[$m]=$(( ${DONE[$m]:-0} + 1 ))
    [ "$(get status)" = 0 ] && awk -v n="$(get nees)" -v lo="$(get nees_lo)" -v hi="$(get nees_hi)" 'BEGIN { exit !(n >= lo && n <= hi) }' &&
      INSIDE[$m]=$(( ${INSIDE[$m]:-0} + 1 ))
    printf "%-8s %-4s %-6s %8s %5s %7s %5s %8s %8s %7s  [%6s, %6s]\n" "$m" "$s" "$(get status)" "$(get time)" \
      "$(get steps)" "$(get replans)" "$(get collisions)" "$(get err_mean)" "$(get err_max)" "$(get nees)" \
      "$(get nees_lo)" "$(get nees_hi)"
    echo "$m,$s,$(get status),$(get time),$(get steps),$(get replans),$(get collisions),$(get err_mean),$(get err_max),$(get nees),$(get nees_lo),$(get nees_hi),$(get n_eff),$(get max_trace),$BELIEF" >> "$CSV"
  done
done
echo "(status 0 = mission complete; times in sim seconds; CSV: $CSV)"
for m in $MISSIONS; do
  echo "$m: ${DONE[$m]:-0}/${RUNS[$m]} runs complete, ${INSIDE[$m]:-0}/${RUNS[$m]} complete with the NEES inside its 95 % bound"
done
