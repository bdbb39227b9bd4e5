#!/usr/bin/env bash
# Runs the paper's evaluation (issue 13): every model-based experiment, one
# bench program each, then the plots and summaries (bench/plot_paper.py) and
# the results page (scripts/results_page.py, from the CSVs and
# bench/paper_values.yaml).
#
#   bench/run_paper.sh [--quick] [--executed] [--out DIR] [--no-page] [--replot]
#
#   (default)   full runs (25 seeds or trials where the paper has them) into
#               bench/results/paper/, plots for the page into docs/results/,
#               and docs/results.md. About 4 minutes on this project's 2-core
#               machine (the figure at the end of the last run is in
#               bench/results/paper/timing.txt).
#   --quick     a smoke version (2 seeds or trials, fewer cells, one executed
#               trial in the simulator) of about a minute, into
#               bench/out/paper_quick/ with its page there (results.md); CI
#               runs it. Its figures are not evidence.
#   --executed  also the experiments in the simulator: the executed missions
#               (bench/office_execution_bench.sh, office c = 2, 4, 6 and the
#               corridor, 10 simulator seeds; about 45 minutes) and the
#               executed Monte Carlo (bench/sim_monte_carlo.sh, 25 trials per
#               scenario and cost; about 35 minutes).
#   --out DIR   write the CSVs, plots, summaries and the page (results.md)
#               to DIR instead; docs/ is then left alone.
#   --no-page   skip the results page.
#   --replot    run no bench: only the figures, summaries and page, from the
#               CSVs already in the output folder.
#
# Every run prints a progress line. A bench that fails stops the script
# (exit 1) with the bench's name.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
QUICK=0
EXECUTED=0
REPLOT=0
PAGE=1
OUT=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) QUICK=1 ;;
    --executed) EXECUTED=1 ;;
    --no-page) PAGE=0 ;;
    --replot) REPLOT=1 ;;
    --out) OUT="$2"; shift ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    *) echo "run_paper.sh: unknown option '$1' (see --help)" >&2; exit 3 ;;
  esac
  shift
done
cd "$MPTP_REPO"
DEFAULT_OUT=0
if [ -z "$OUT" ]; then
  DEFAULT_OUT=1
  if [ $QUICK = 1 ]; then OUT=bench/out/paper_quick; else OUT=bench/results/paper; fi
fi
mkdir -p "$OUT"
# The commit the benches run at (the page names it; --replot keeps it).
if [ $REPLOT = 0 ]; then
  { git rev-parse --short HEAD 2>/dev/null || echo unknown; } > "$OUT/commit.txt"
  if ! git diff --quiet HEAD -- src include bench config scripts pddl launch maps 2>/dev/null; then
    echo "with uncommitted changes" >> "$OUT/commit.txt"
  fi
fi
BIN="$MPTP_REPO/devel/lib/mptp"
for b in table1_bench validation_bench mptp_monte_carlo plan_length_bench corridor_scaling_bench doors_bench \
         petlon_loop_bench anytime_bounds_bench mptp_plan mptp_plot_plan mptp_render_world; do
  [ -x "$BIN/$b" ] || { echo "run_paper.sh: $BIN/$b is missing; build first (cmake --build build)" >&2; exit 3; }
done

if [ $QUICK = 1 ]; then
  SEEDS=2; TRIALS=2; MC_SEEDS="1"; MC_RUNS=5; T1_C=2,6; T1_D=1,2; SIZES=1,3,5; DOORS=1,3; WILLOW_SEEDS=1
  WILLOW_PROBLEMS=willow_k2,willow_k3; ANY_SEEDS=1
else
  SEEDS=25; TRIALS=25; MC_SEEDS="1 2 3 4 5"; MC_RUNS=25; T1_C=2,4,6; T1_D=1,1.5,2; SIZES=1,2,3,4,5,6,7,8,9
  DOORS=1,2,3,4,5; WILLOW_SEEDS=10; WILLOW_PROBLEMS=willow_k2,willow_k3,willow_k4; ANY_SEEDS=5
fi

START=$(date +%s)
step() {  # step NAME COMMAND...: runs one experiment, its output to $OUT/NAME.txt
  local name="$1"; shift
  local t0; t0=$(date +%s)
  echo "== $name: $*"
  set +e
  "$@" 2>&1 | tee "$OUT/$name.txt"
  local rc=${PIPESTATUS[0]}
  set -e
  if [ "$rc" != 0 ]; then echo "run_paper.sh: $name failed (exit $rc); its output: $OUT/$name.txt" >&2; exit 1; fi
  echo "== $name: done in $(( $(date +%s) - t0 )) s"
  echo "$name $(( $(date +%s) - t0 ))" >> "$OUT/timing.txt"
}
# The doors bench's world variants (about 120 kB of map each) go to
# bench/out/, not beside the results: the bench writes them again from its seed.
DOOR_WORLDS=bench/out/doors_worlds
[ $QUICK = 1 ] && DOOR_WORLDS="$OUT/doors_worlds"
if [ $REPLOT = 0 ]; then
: > "$OUT/timing.txt"
# Table 1 (office c x d x cost mode, both feasibility policies).
step table1 "$BIN/table1_bench" --seeds $SEEDS --c $T1_C --d $T1_D --out "$OUT/table1.csv"
# Validation: the Euclidean plan re-costed under sigma-Euclidean cost.
step validation "$BIN/validation_bench" --seeds $SEEDS --out "$OUT/validation.csv"
# Monte Carlo, model-based: office s -> c3 and corridor r1 -> r2, r3.
for s in $MC_SEEDS; do
  step "monte_carlo_seed$s" "$BIN/mptp_monte_carlo" --scenario all --runs $MC_RUNS --seed "$s" \
    --csv "$OUT/monte_carlo_seed$s.csv" --runs-csv "$OUT/monte_carlo_runs_seed$s.csv" --traces-dir "$OUT/mc_traces_seed$s"
done
# The plans the Monte Carlo runs follow, for the figures.
for m in petlon mptp; do
  "$BIN/mptp_plan" pddl/corridor/domain.pddl pddl/corridor/problems/corridor_r2_r3.pddl --attachment belief_prm \
    --set cost_mode=$m --json "$OUT/corridor_r2_r3_$m.json" > "$OUT/corridor_r2_r3_$m.txt"
done
# Plan length against planning time (PETLON cost, d = 1.5).
step plan_length "$BIN/plan_length_bench" --seeds $SEEDS --out "$OUT/plan_length.csv"
# Corridor scaling with |R|.
step corridor_scaling "$BIN/corridor_scaling_bench" --trials $TRIALS --sizes $SIZES --out "$OUT/corridor_scaling.csv"
# Doors: 7 rooms, 1..5 door-connected pairs.
rm -rf "$DOOR_WORLDS"
step doors "$BIN/doors_bench" --trials $TRIALS --doors $DOORS --out "$OUT/doors.csv" --worlds-dir "$DOOR_WORLDS"
# Willow: the attachment search against the PETLON loop, both costs.
step willow "$BIN/petlon_loop_bench" --seeds $WILLOW_SEEDS --problems $WILLOW_PROBLEMS --time-limit 300 \
  --out "$OUT/willow.csv"
# Anytime: Willow k = 3 under time bounds.
# The paper's bounds (1-4 s) and a finer grid below them, where this planner
# finds its plans.
step anytime "$BIN/anytime_bounds_bench" --seeds $ANY_SEEDS --out "$OUT/anytime_bounds.csv" \
  --bounds 0.02,0.05,0.06,0.07,0.08,0.09,0.1,0.15,0.25,0.5,1,2,3,4
if [ $QUICK = 1 ] && [ $EXECUTED = 0 ]; then
  # The smoke version runs one executed trial, so that CI sees the simulator
  # pipeline (launch, executor settings, trial node) work end to end.
  step sim_monte_carlo bash bench/sim_monte_carlo.sh -n 1 -m mptp -c office -o "$OUT/sim_mc"
  if ! grep -q '^office,mptp,1,1,1,[01],' "$OUT/sim_mc/sim_monte_carlo.csv"; then
    echo "run_paper.sh: the executed trial gave no result; see $OUT/sim_mc/logs/" >&2
    exit 1
  fi
fi
if [ $EXECUTED = 1 ]; then
  if [ $QUICK = 1 ]; then EXEC_SEEDS="1"; EXEC_MISSIONS="c2"; else EXEC_SEEDS="1 2 3 4 5 6 7 8 9 10"; EXEC_MISSIONS="c2 c4 c6 corridor"; fi
  step execution bash bench/office_execution_bench.sh -m "$EXEC_MISSIONS" -s "$EXEC_SEEDS" -t paper
  cp bench/out/office_execution_paper.csv "$OUT/execution.csv"
  # The Monte Carlo executed in the simulator (25 trials per scenario and cost).
  if [ $QUICK = 1 ]; then SIM_N=1; else SIM_N=25; fi
  step sim_monte_carlo bash bench/sim_monte_carlo.sh -n $SIM_N -o "$OUT/sim_mc"
fi
echo "total $(( $(date +%s) - START ))" >> "$OUT/timing.txt"

fi

# Figures and summaries.
# Only the default full run writes the committed page and its figures.
FIGS="$OUT/figures"
[ $QUICK = 0 ] && [ $DEFAULT_OUT = 1 ] && FIGS=docs/results
rm -rf "$FIGS"
mkdir -p "$FIGS"
"$BIN/mptp_plot_plan" --world config/worlds/office.yaml --out "$FIGS/monte_carlo_office.png" \
  --from start --to c3 --mode petlon --traces "$OUT/mc_traces_seed1/mc_traces_office_c3_petlon.csv" --title "PETLON cost" \
  --panel --from start --to c3 --mode mptp --traces "$OUT/mc_traces_seed1/mc_traces_office_c3_mptp.csv" --title "MPTP cost" \
  >/dev/null
"$BIN/mptp_plot_plan" --world config/worlds/corridor.yaml --out "$FIGS/monte_carlo_corridor.png" \
  --plan "$OUT/corridor_r2_r3_petlon.json" --traces "$OUT/mc_traces_seed1/mc_traces_corridor_r2_r3_petlon.csv" \
  --title "PETLON cost" \
  --panel --plan "$OUT/corridor_r2_r3_mptp.json" --traces "$OUT/mc_traces_seed1/mc_traces_corridor_r2_r3_mptp.csv" \
  --title "MPTP cost" >/dev/null
"$BIN/mptp_render_world" "$DOOR_WORLDS/$(ls "$DOOR_WORLDS" | grep -E '^doors_k[0-9]+_t1\.yaml$' | sort | tail -1)" \
  "$FIGS/doors_example.png" >/dev/null
# The executed trials (from --executed, this run or an earlier one into $OUT):
# the demos' roadmap (clearance_margin as the demo launches set it), the plan
# and the true traces.
if [ -f "$OUT/sim_mc/sim_mc_traces_office_petlon.csv" ] && [ -f "$OUT/sim_mc/sim_mc_traces_office_mptp.csv" ] &&
   [ -f "$OUT/sim_mc/sim_mc_traces_corridor_petlon.csv" ] && [ -f "$OUT/sim_mc/sim_mc_traces_corridor_mptp.csv" ]; then
  CM=$(sed -n 's/.*<arg name="clearance_margin" default="\([^"]*\)".*/\1/p' launch/office_demo.launch)
  "$BIN/mptp_plot_plan" --world config/worlds/office.yaml --out "$FIGS/sim_monte_carlo_office.png" \
    --set clearance_margin="$CM" \
    --from start --to c3 --mode petlon --traces "$OUT/sim_mc/sim_mc_traces_office_petlon.csv" \
    --title "PETLON cost, executed in the simulator" \
    --panel --from start --to c3 --mode mptp --traces "$OUT/sim_mc/sim_mc_traces_office_mptp.csv" \
    --title "MPTP cost, executed in the simulator" >/dev/null
  for m in petlon mptp; do
    "$BIN/mptp_plan" pddl/corridor/domain.pddl pddl/corridor/problems/corridor_r2_r3.pddl --attachment belief_prm \
      --set cost_mode=$m --set clearance_margin="$CM" --json "$OUT/sim_mc/corridor_r2_r3_$m.json" >/dev/null
  done
  "$BIN/mptp_plot_plan" --world config/worlds/corridor.yaml --out "$FIGS/sim_monte_carlo_corridor.png" \
    --set clearance_margin="$CM" \
    --plan "$OUT/sim_mc/corridor_r2_r3_petlon.json" --traces "$OUT/sim_mc/sim_mc_traces_corridor_petlon.csv" \
    --title "PETLON cost, executed in the simulator" \
    --panel --plan "$OUT/sim_mc/corridor_r2_r3_mptp.json" --traces "$OUT/sim_mc/sim_mc_traces_corridor_mptp.csv" \
    --title "MPTP cost, executed in the simulator" >/dev/null
fi
/usr/bin/python3 bench/plot_paper.py "$OUT" "$FIGS"
if [ $PAGE = 1 ]; then
  if [ $QUICK = 0 ] && [ $DEFAULT_OUT = 1 ]; then PAGE_OUT=docs/results.md; else PAGE_OUT="$OUT/results.md"; fi
  /usr/bin/python3 scripts/results_page.py --results "$OUT" --figures "$FIGS" --out "$PAGE_OUT"
  echo "results page: $PAGE_OUT"
fi
echo "run_paper.sh: done in $(( $(date +%s) - START )) s; CSVs and summaries in $OUT, figures in $FIGS"
