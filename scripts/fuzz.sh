#!/usr/bin/env bash
# A long fuzzing run of one target (issue 16): grows test/fuzz/corpus/<target>
# in place, then minimises it (libFuzzer -merge=1: the smallest set of inputs
# with the same coverage; the seed_* files are always kept). Needs the
# build of scripts/sanitize.sh (build-san/). Prints the executions, the
# coverage (cov:, ft:) and any finding; a finding is left in
# build-san/fuzz-artifacts-<target>-* and fails the script. Make it a
# regression fixture: copy it to test/fuzz/regressions/<target>/.
# Usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer options...]
#        (TARGET: pddl, plan, world, options, plan_request)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
name="${1:?target}"; seconds="${2:?seconds}"; shift 2
B="$MPTP_REPO/build-san"
fuzzer="$B/${name}_fuzz"
corpus="$MPTP_REPO/test/fuzz/corpus/$name"
[ -x "$fuzzer" ] || { echo "fuzz.sh: $fuzzer missing: run scripts/sanitize.sh first" >&2; exit 3; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
log="$B/fuzz-long-$name.log"
status=0
"$fuzzer" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=3000 -print_final_stats=1 \
  -artifact_prefix="$B/fuzz-artifacts-$name-" "$@" "$corpus" >"$log" 2>&1 || status=$?
grep -E "^#[0-9]+ +(DONE|INITED|NEW|REDUCE|pulse)" "$log" | tail -1 || true
grep -E "stat::(number_of_executed_units|peak_rss_mb)" "$log" || true
if [ $status -ne 0 ]; then
  echo "fuzz.sh: $name found a failure (log $log):"; grep -E "ERROR|violated|SUMMARY|Test unit written" "$log" | head -20
  exit $status
fi
# Minimise: the seeds stay; of the rest, only what adds coverage to them.
merged="$(mktemp -d)"; grown="$(mktemp -d)"
cp "$corpus"/seed_* "$merged"/ 2>/dev/null || true
find "$corpus" -type f ! -name 'seed_*' -exec mv {} "$grown"/ \;
"$fuzzer" -merge=1 -timeout=20 -rss_limit_mb=3000 "$merged" "$grown" >"$B/fuzz-merge-$name.log" 2>&1 || {
  cp "$grown"/* "$corpus"/ 2>/dev/null; echo "fuzz.sh: merge failed (log $B/fuzz-merge-$name.log)"; exit 1; }
find "$merged" -type f ! -name 'seed_*' -exec cp {} "$corpus"/ \;
rm -rf "$merged" "$grown"
echo "fuzz.sh: $name corpus: $(ls "$corpus" | wc -l) files after merge"
