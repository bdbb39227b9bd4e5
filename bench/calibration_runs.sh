#!/usr/bin/env bash
# Calibrates the planner's models on the simulator over several simulator
# seeds (each seed is one "power-up": its own gyro bias and pixel noise) and
# prints the fitted values side by side with the hand-set ones, so that what
# varies from run to run (and what a single run's interval does not cover)
# is visible (issue 12 items 4-5).
#   bench/calibration_runs.sh [-s "1 2 3"] [-j 2]
# Writes bench/out/calibration_sim_seed<S>.yaml (mptp_calibrate's output) and
# bench/out/calibration_runs.txt (the table). About 10 min per seed; -j runs
# that many seeds at once (one core each).
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/env.sh"
mptp_source_devel
SEEDS="1 2 3"
JOBS=1
while getopts "s:j:" o; do
  case "$o" in
    s) SEEDS="$OPTARG" ;;
    j) JOBS="$OPTARG" ;;
    *) echo "usage: $0 [-s \"1 2 3\"] [-j 2]" >&2; exit 2 ;;
  esac
done
OUT="$MPTP_REPO/bench/out"
mkdir -p "$OUT"
files=()
running=0
for s in $SEEDS; do
  f="$OUT/calibration_sim_seed$s.yaml"
  files+=("$f")
  (cd "$MPTP_REPO" && rosrun mptp mptp_calibrate --simulate --seed "$s" --out "$f" >/dev/null 2>"$OUT/calibration_sim_seed$s.log"
   echo "seed $s: exit $?") &
  running=$((running + 1))
  if [ "$running" -ge "$JOBS" ]; then wait -n; running=$((running - 1)); fi
done
wait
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
    ("translation scale", ("motion_fit", "translation_scale"), None),
    ("sigma_r0 [m]", ("observation_fit", "sigma_r0"), belief["observation"]["sigma_r0"]),
    ("k_r [m/m]", ("observation_fit", "k_r"), belief["observation"]["k_r"]),
    ("sigma_phi [rad]", ("observation_fit", "sigma_phi"), belief["observation"]["sigma_phi"]),
    ("range bias b0 [m]", ("observation_fit", "range_bias0"), None),
    ("range bias slope [m/m]", ("observation_fit", "range_bias_slope"), None),
    ("bearing bias [rad]", ("observation_fit", "bearing_bias"), None),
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
    for e in (r.get("observation_fit", {}) or {}).get("effects", []) or []:
        if e.get("significant"):
            print(f"{path.rsplit('/', 1)[-1]}: {e['quantity']} noise depends on {e['term']} "
                  f"(coefficient {e['coefficient']['value']:.3g}, LR {e['lr_statistic']:.1f})")
PY
