#!/usr/bin/env bash
# The executed Monte Carlo (issue 13 item 4): the paper's Fig. BSP and BSP2
# trials run in the simulator instead of the planner's own model. Per
# scenario and cost mode, N trials (simulator seeds 1..N, each also drawing
# the EKF's start mean from the start belief), one planner seed: the executor
# follows the plan on the estimate without replanning or scan stops
# (bench/sim_monte_carlo.launch, bench/ros/sim_trial_node.cpp), and a trial
# ends at the first contact the simulator reports.
#
#   bench/sim_monte_carlo.sh [-n 25] [-m "petlon mptp"] [-c "office corridor"] [-o DIR]
#
#   office:   s -> c3 (the first step of the c3 mission), config/worlds/office.yaml
#   corridor: r1 -> r2, r3 (the whole plan), config/worlds/corridor.yaml
#
# Writes DIR/sim_monte_carlo.csv (one row per trial), DIR/sim_mc_traces_<scenario>_<mode>.csv
# (true and estimated poses at 10 Hz, the mptp_monte_carlo trace columns, for
# mptp_plot_plan --traces) and a log and full trace per trial under DIR/logs/; prints a line per trial and
# the collision counts. Default DIR: bench/out/sim_monte_carlo. About 30-60 s
# of wall time per trial on 2 cores. Run on purpose, not in CI.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
N=25
MODES="petlon mptp"
SCENARIOS="office corridor"
OUT="$MPTP_REPO/bench/out/sim_monte_carlo"
while getopts "n:m:c:o:" o; do
  case "$o" in
    n) N="$OPTARG" ;;
    m) MODES="$OPTARG" ;;
    c) SCENARIOS="$OPTARG" ;;
    o) OUT="$OPTARG" ;;
    *) echo "usage: $0 [-n 25] [-m \"petlon mptp\"] [-c \"office corridor\"] [-o DIR]" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT/logs"
# Absolute: roslaunch runs its nodes in $ROS_HOME, where a relative trace path would point.
OUT="$(cd "$OUT" && pwd)"
CSV="$OUT/sim_monte_carlo.csv"
{
  echo "# bench/sim_monte_carlo.sh -n $N -m \"$MODES\" -c \"$SCENARIOS\" at $(git -C "$MPTP_REPO" rev-parse --short HEAD 2>/dev/null); machine: $(uname -nsrm)"
  echo "scenario,mode,run,sim_seed,planner_seed,collided,contact_t,contact_x,contact_y,contact_kind,contact_name,status,time_s,completed,final_error_m,final_trace,steps"
} > "$CSV"
# A master of its own per trial, away from a user's roscore and from another
# run of this script (MPTP_SIM_MC_PORT to choose it).
PORT=${MPTP_SIM_MC_PORT:-$(( 12000 + $$ % 4000 ))}
export ROS_MASTER_URI=http://localhost:$PORT
declare -A HITS=() RUNS=()
for sc in $SCENARIOS; do
  case "$sc" in
    office) GOALS="[c3]"; STEPS=1 ;;
    corridor) GOALS="[r2, r3]"; STEPS=0 ;;
    *) echo "unknown scenario '$sc' (office, corridor)" >&2; exit 2 ;;
  esac
  for m in $MODES; do
    traces="$OUT/sim_mc_traces_${sc}_$m.csv"
    echo "run,collided,t,true_x,true_y,true_theta,est_x,est_y,est_theta" > "$traces"
    for s in $(seq 1 "$N"); do
      log="$OUT/logs/${sc}_${m}_s$s.log"
      tr="$OUT/logs/${sc}_${m}_s$s.csv"
      # roslaunch starts a master on the port when none runs there, and stops it at the end.
      timeout 900 roslaunch -p "$PORT" mptp sim_monte_carlo.launch scenario:="$sc" goal_regions:="$GOALS" \
        steps:="$STEPS" cost_mode:="$m" sim_seed:="$s" start_draw_seed:="$s" run:="$s" trace_file:="$tr" \
        > "$log" 2>&1
      line=$(grep -ao 'sim_trial run=.*' "$log" | tail -1)
      RUNS[$sc/$m]=$(( ${RUNS[$sc/$m]:-0} + 1 ))
      if [ -z "$line" ]; then
        echo "$sc $m run $s: no result (see $log)"
        echo "$sc,$m,$s,$s,1,,,,,,,none,,,,," >> "$CSV"
        continue
      fi
      get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< " $line"; }
      [ "$(get collided)" = 1 ] && HITS[$sc/$m]=$(( ${HITS[$sc/$m]:-0} + 1 ))
      echo "$sc,$m,$s,$s,1,$(get collided),$(get contact_t),$(get contact_x),$(get contact_y),$(get kind),$(get name),$(get status),$(get time),$(get completed),$(get final_error),$(get final_trace),$(get steps)" >> "$CSV"
      # Every 5th pose (10 Hz) for the figures; the trial's full trace stays in logs/.
      [ -f "$tr" ] && tail -n +2 "$tr" | awk 'NR % 5 == 1' >> "$traces"
      printf "%-8s %-6s run %2d: collided %s at t=%s (%s %s), completed %s, final error %s m\n" "$sc" "$m" "$s" \
        "$(get collided)" "$(get contact_t)" "$(get kind)" "$(get name)" "$(get completed)" "$(get final_error)"
    done
  done
done
echo "CSV: $CSV"
for sc in $SCENARIOS; do
  for m in $MODES; do
    echo "$sc $m: ${HITS[$sc/$m]:-0}/${RUNS[$sc/$m]:-0} trials hit something"
  done
done
