#!/usr/bin/env bash
# Executes office missions end to end through the simulator (office_mission.test:
# sim_node, EKF, MPTP planner, executor) and prints, per run, the execution
# time in sim seconds, steps, replans, contacts and the localisation error
# statistics (EKF belief against the simulator's ground truth): mean and max
# position error, the run-average NEES and its 95 % bound (see
# test/ros/mission_run.h); then, per mission, how many runs completed.
#   bench/office_execution_bench.sh [-m "c2 c4 c6 full"] [-s "1 2 3"]
# Missions: c2, c4, c6 are the paper's Table 1 problems
# (pddl/office/problems/office_c{2,4,6}.pddl; the paper reports 140 s, 366 s
# and 665 s); full is the demo's mission (c3, c4, c6, c9, then the lift).
# -s lists simulator seeds (odometry and camera noise; the planner's seed stays 1).
# Writes bench/out/office_execution.csv and a trace per run
# (bench/out/office_execution_<mission>_s<seed>.csv: t, truth, belief, NEES).
# Run on purpose, not in CI (about 2-5 min of wall time per run).
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
MISSIONS="c2 c4 c6"
SEEDS="1"
while getopts "m:s:" o; do
  case "$o" in
    m) MISSIONS="$OPTARG" ;;
    s) SEEDS="$OPTARG" ;;
    *) echo "usage: $0 [-m \"c2 c4 c6 full\"] [-s \"1 2 3\"]" >&2; exit 2 ;;
  esac
done
OUT="$MPTP_REPO/bench/out"
mkdir -p "$OUT"
CSV="$OUT/office_execution.csv"
declare -A GOALS=([c2]="[c2, c8]" [c4]="[c1, c4, c7, c9]" [c6]="[c1, c2, c4, c5, c7, c9]" [full]="[c3, c4, c6, c9]")
echo "mission,sim_seed,status,time_s,steps,replans,collisions,err_mean_m,err_max_m,nees_avg,nees_lo,nees_hi,n_eff,max_trace" > "$CSV"
printf "%-7s %-4s %-6s %8s %5s %7s %5s %8s %8s %7s %17s\n" mission seed status time_s steps replans coll err_mean err_max nees "nees 95% bound"
declare -A RUNS=() DONE=()
for m in $MISSIONS; do
  [ -n "${GOALS[$m]:-}" ] || { echo "unknown mission '$m' (c2, c4, c6, full)" >&2; exit 2; }
  for s in $SEEDS; do
    log="$OUT/office_execution_${m}_s$s.log"
    RUNS[$m]=$(( ${RUNS[$m]:-0} + 1 ))
    MPTP_MISSION_TRACE="$OUT/office_execution_${m}_s$s.csv" \
      rostest --text mptp office_mission.test goal_regions:="${GOALS[$m]}" sim_seed:="$s" > "$log" 2>&1
    line=$(grep -ao 'mission_summary .*' "$log" | tail -1)
    if [ -z "$line" ]; then
      printf "%-7s %-4s %s\n" "$m" "$s" "no result (see $log)"
      echo "$m,$s,none,,,,,,,,,,," >> "$CSV"
      continue
    fi
    get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$line"; }
    [ "$(get status)" = 0 ] && DONE[$m]=$(( ${DONE[$m]:-0} + 1 ))
    printf "%-7s %-4s %-6s %8s %5s %7s %5s %8s %8s %7s  [%6s, %6s]\n" "$m" "$s" "$(get status)" "$(get time)" \
      "$(get steps)" "$(get replans)" "$(get collisions)" "$(get err_mean)" "$(get err_max)" "$(get nees)" \
      "$(get nees_lo)" "$(get nees_hi)"
    echo "$m,$s,$(get status),$(get time),$(get steps),$(get replans),$(get collisions),$(get err_mean),$(get err_max),$(get nees),$(get nees_lo),$(get nees_hi),$(get n_eff),$(get max_trace)" >> "$CSV"
  done
done
echo "(status 0 = mission complete; times in sim seconds; CSV: $CSV)"
for m in $MISSIONS; do echo "$m: ${DONE[$m]:-0}/${RUNS[$m]} runs complete"; done
