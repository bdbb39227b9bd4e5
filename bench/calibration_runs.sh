#!/usr/bin/env bash
# Calibrates the planner's models on the simulator over several simulator
# seeds (each seed is one "power-up": its own gyro bias and pixel noise) and
# prints the fitted values side by side with the hand-set ones, so that what
# varies from run to run (and what a single run's interval does not cover)
# is visible (issue 12 items 4-5); then fits all seeds together as the runs
# of one robot (mptp_calibrate --recording ...: alpha and Q pooled, a
# heading-rate bias per run, their spread the EKF's prior on the bias).
#   bench/calibration_runs.sh [-s "1 2 3"] [-j 2] [-a "mptp_calibrate options"] [-k]
# Writes bench/out/calibration_sim_seed<S>.yaml (one run's fit), the runs'
# recordings (bench/out/calibration_sim_seed<S>.{segments,samples}.csv),
# bench/out/calibration_sim_pooled.yaml (all runs) and
# bench/out/calibration_runs.txt (the table). About 10 min per seed with the
# default routine; -j runs that many seeds at once (one core each); -a passes
# options to every run (e.g. "--segments 200 --stops 2000"); -k keeps the
# seeds already recorded in bench/out (their recording) instead of running
# them again, and refits them with the current mptp_calibrate.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
SEEDS="1 2 3"
JOBS=1
EXTRA=""
KEEP=0
while getopts "s:j:a:k" o; do
  case "$o" in
    s) SEEDS="$OPTARG" ;;
    j) JOBS="$OPTARG" ;;
    a) EXTRA="$OPTARG" ;;
    k) KEEP=1 ;;
    *) echo "usage: $0 [-s \"1 2 3\"] [-j 2] [-a \"options\"] [-k]" >&2; exit 2 ;;
  esac
done
OUT="$MPTP_REPO/bench/out"
mkdir -p "$OUT"
files=()
recordings=()
running=0
for s in $SEEDS; do
  f="$OUT/calibration_sim_seed$s.yaml"
  files+=("$f")
  recordings+=(--recording "$OUT/calibration_sim_seed$s")
  if [ "$KEEP" = 1 ] && [ -s "$OUT/calibration_sim_seed$s.samples.csv" ]; then
    # The recording is kept; the fit is redone with the current mptp_calibrate (seconds).
    (cd "$MPTP_REPO" && rosrun mptp mptp_calibrate --recording "$OUT/calibration_sim_seed$s" --out "$f" \
       >/dev/null 2>"$OUT/calibration_sim_seed$s.refit.log")
    echo "seed $s: recording kept, refitted (exit $?)"
    continue
  fi
  # shellcheck disable=SC2086
  (cd "$MPTP_REPO" && rosrun mptp mptp_calibrate --simulate --seed "$s" $EXTRA --out "$f" \
     --save-recording "$OUT/calibration_sim_seed$s" >/dev/null 2>"$OUT/calibration_sim_seed$s.log"
   echo "seed $s: exit $?") &
  running=$((running + 1))
  if [ "$running" -ge "$JOBS" ]; then wait -n; running=$((running - 1)); fi
done
wait
pooled="$OUT/calibration_sim_pooled.yaml"
(cd "$MPTP_REPO" && rosrun mptp mptp_calibrate "${recordings[@]}" --out "$pooled" >/dev/null 2>"$OUT/calibration_sim_pooled.log"
 echo "pooled: exit $?")
files+=("$pooled")
/usr/bin/python3 - "$MPTP_REPO/config/belief.yaml" "${files[@]}" <<'PY' | tee "$OUT/calibration_runs.txt"
import sys, yaml
belief = yaml.safe_load(open(sys.argv[1]))
runs = []
for path in sys.argv[2:]:
    try:
        runs.append((path, yaml.safe_load(open(path))))
    except Exception as e:
        print(f"{path}: not read ({e})")
def val(d, *keys):
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d.get("value") if isinstance(d, dict) else d
def fmt(v):
    return "-" if v is None else (f"{v:.3g}" if isinstance(v, float) else str(v))
rows = [
    ("alpha1", ("motion_fit", "alpha1"), belief["motion"]["alpha1"]),
    ("alpha2", ("motion_fit", "alpha2"), belief["motion"]["alpha2"]),
    ("alpha3", ("motion_fit", "alpha3"), belief["motion"]["alpha3"]),
    ("alpha4", ("motion_fit", "alpha4"), belief["motion"]["alpha4"]),
    ("heading drift [rad/s]", ("motion_fit", "heading_drift_rate"), None),
    ("heading bias stddev [rad/s]", ("motion_fit", "heading_bias_stddev"), belief["motion"].get("heading_bias_stddev")),
    ("translation scale", ("motion_fit", "translation_scale"), None),
    ("sigma_r0 [m]", ("observation_fit", "sigma_r0"), belief["observation"]["sigma_r0"]),
    ("k_r [m/m]", ("observation_fit", "k_r"), belief["observation"]["k_r"]),
    ("k_r2 [1/m]", ("observation_fit", "k_r2"), belief["observation"].get("k_r2", 0.0)),
    ("sigma_phi [rad]", ("observation_fit", "sigma_phi"), belief["observation"]["sigma_phi"]),
    ("range bias b0 [m]", ("observation_fit", "range_bias0"), None),
    ("range bias slope [m/m]", ("observation_fit", "range_bias_slope"), None),
    ("range bias r^2 [1/m]", ("observation_fit", "range_bias_quadratic"), None),
    ("range bias r^3 [1/m^2]", ("observation_fit", "range_bias_cubic"), None),
    ("bearing bias [rad]", ("observation_fit", "bearing_bias"), None),
    ("frames share, range", ("observation_fit", "repeats", "range_correlation"), 0.0),
    ("frames share, bearing", ("observation_fit", "repeats", "bearing_correlation"), 0.0),
    ("shared range fast: fraction", ("observation_fit", "shared_components", "range_fast", "fraction"), 0.0),
    ("shared range fast: length [m]", ("observation_fit", "shared_components", "range_fast", "length"), None),
    ("shared range slow: fraction", ("observation_fit", "shared_components", "range_slow", "fraction"), 0.0),
    ("shared range slow: length [m]", ("observation_fit", "shared_components", "range_slow", "length"), None),
    ("shared bearing fast: fraction", ("observation_fit", "shared_components", "bearing_fast", "fraction"), 0.0),
    ("shared bearing fast: length [m]", ("observation_fit", "shared_components", "bearing_fast", "length"), None),
    ("shared bearing slow: fraction", ("observation_fit", "shared_components", "bearing_slow", "fraction"), 0.0),
    ("shared bearing slow: length [m]", ("observation_fit", "shared_components", "bearing_slow", "length"), None),
    ("range_min [m]", ("sensing", "range_min"), None),
    ("range_max [m]", ("sensing", "range_max"), None),
    ("fov [rad]", ("sensing", "fov"), None),
    ("max_viewing_angle [rad]", ("sensing", "max_viewing_angle"), None),
]
head = ["quantity", "hand-set"] + [p.rsplit("_", 1)[-1].replace(".yaml", "") for p, _ in runs]
print(" | ".join(head))
print(" | ".join(["---"] * len(head)))
for name, keys, hand in rows:
    cells = [name, fmt(hand)]
    for _, r in runs:
        v = val(r, *keys)
        d = r
        for k in keys:
            d = d.get(k, {}) if isinstance(d, dict) else {}
        sig = " *" if isinstance(d, dict) and d.get("significant") else ""
        cells.append(fmt(v) + sig)
    print(" | ".join(cells))
print("(* = significant at the fit's 99.9 %; the hand-set sensing limits are derived from belief.yaml's camera)")
for path, r in runs:
    for e in (r.get("observation_fit", {}) or {}).get("quadratic_terms", []) or []:
        print(f"{path.rsplit('/', 1)[-1]}: {e['quantity']} {e['term']} term {e['coefficient']['value']:.3g}, "
              f"LR {e['lr_statistic']:.1f}, {'kept' if e.get('significant') else 'not significant'}")
    for e in (r.get("observation_fit", {}) or {}).get("effects", []) or []:
        if e.get("significant"):
            print(f"{path.rsplit('/', 1)[-1]}: {e['quantity']} noise depends on {e['term']} "
                  f"(coefficient {e['coefficient']['value']:.3g}, LR {e['lr_statistic']:.1f})")
PY
