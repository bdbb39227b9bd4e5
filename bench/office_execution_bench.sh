#!/usr/bin/env bash
# Executes the office mission with c = 2, 4 and 6 cubicles (the paper's Table 1
# problems: pddl/office/problems/office_c{2,4,6}.pddl) end to end through the
# simulator (office_mission.test: sim_node, EKF, MPTP planner, executor) and
# prints, per run, the execution time in sim seconds and the localisation
# error statistics (EKF belief against the simulator's ground truth): mean and
# max position error, the run-average NEES and its 95 % bound (see
# test/ros/mission_run.h). The paper reports 140 s, 366 s and 665 s.
#   bench/office_execution_bench.sh [SEED]        (default seed 1)
# Writes bench/out/office_execution.csv; run on purpose, not in CI.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
SEED="${1:-1}"
OUT="$MPTP_REPO/bench/out"
mkdir -p "$OUT"
CSV="$OUT/office_execution.csv"
declare -A GOALS=([2]="[c2, c8]" [4]="[c1, c4, c7, c9]" [6]="[c1, c2, c4, c5, c7, c9]")
echo "c,seed,status,time_s,steps,replans,collisions,err_mean_m,err_max_m,nees_avg,nees_lo,nees_hi,n_eff,max_trace" > "$CSV"
printf "%-3s %-5s %-7s %9s %6s %8s %6s %9s %9s %8s %17s\n" c seed status time_s steps replans coll err_mean err_max nees "nees 95% bound"
for c in 2 4 6; do
  log="$OUT/office_execution_c$c.log"
  rostest --text mptp office_mission.test goal_regions:="${GOALS[$c]}" seed:="$SEED" > "$log" 2>&1
  line=$(grep -a '^mission_summary' "$log" | tail -1)
  if [ -z "$line" ]; then
    printf "%-3s %-5s %s\n" "$c" "$SEED" "no result (see $log)"
    echo "$c,$SEED,none,,,,,,,,,,," >> "$CSV"
    continue
  fi
  get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$line"; }
  printf "%-3s %-5s %-7s %9s %6s %8s %6s %9s %9s %8s  [%6s, %6s]\n" "$c" "$SEED" "$(get status)" "$(get time)" \
    "$(get steps)" "$(get replans)" "$(get collisions)" "$(get err_mean)" "$(get err_max)" "$(get nees)" \
    "$(get nees_lo)" "$(get nees_hi)"
  echo "$c,$SEED,$(get status),$(get time),$(get steps),$(get replans),$(get collisions),$(get err_mean),$(get err_max),$(get nees),$(get nees_lo),$(get nees_hi),$(get n_eff),$(get max_trace)" >> "$CSV"
done
echo "(status 0 = mission complete; times in sim seconds; CSV: $CSV)"
