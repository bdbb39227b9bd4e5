#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages + build) and runs the main demo:
# renders and summarises the office world, then plans the paper's office
# mission (collect from c3, c4, c6, c9, deliver through the lift) with fixed
# table costs and with the belief-space PRM (MPTP cost), and validates both
# plans independently.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
"$MPTP_REPO/scripts/setup.sh"
mptp_source_devel
B="$MPTP_REPO/build/devel/lib/mptp"
OUT="$MPTP_REPO/build/demo"
mkdir -p "$OUT"
cd "$MPTP_REPO"
"$B/mptp_render_world" config/worlds/office.yaml "$OUT/office.png"
DOMAIN=pddl/office/domain.pddl
PROBLEM=pddl/office/problems/office_c3_c4_c6_c9.pddl
echo
echo "== Office mission with table costs (distances between region centres)"
"$B/mptp_plan" "$DOMAIN" "$PROBLEM" --attachment table --attachment-config pddl/office/tables/office.yaml \
  | tee "$OUT/office_table.plan"
"$B/mptp_validate" "$DOMAIN" "$PROBLEM" "$OUT/office_table.plan" \
  --attachment table --attachment-config pddl/office/tables/office.yaml
echo
echo "== Office mission with belief-space motion costs (MPTP cost, d = 1.5)"
status=0
"$B/mptp_plan" "$DOMAIN" "$PROBLEM" --attachment belief_prm --attachment-config config/belief_prm.yaml \
  --set cost_mode=mptp -n -t "${MPTP_DEMO_TIME:-60}" --json "$OUT/office_mptp.json" \
  | tee "$OUT/office_mptp.plan" || status=$?
if [ "$status" -eq 0 ]; then
  grep -v '^; plan found' "$OUT/office_mptp.plan" | awk '/^; status/{p=1} p' > "$OUT/office_mptp_final.plan"
  "$B/mptp_validate" "$DOMAIN" "$PROBLEM" "$OUT/office_mptp_final.plan" \
    --attachment belief_prm --attachment-config config/belief_prm.yaml --set world_file=config/worlds/office.yaml
fi
echo
echo "demo outputs in $OUT"
exit $status
