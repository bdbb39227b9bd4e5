#!/usr/bin/env bash
# The sanitizer and fuzzing build (issue 16): mptp_core, its unit tests and the
# libFuzzer targets of test/fuzz/, compiled by clang with
# -fsanitize=address,undefined into build-san/ (no catkin, no ROS), then
#  1. every unit test under ASan + UBSan (leak checking on), and
#  2. every fuzz target for a short, bounded time over its committed corpus
#     (new inputs go to a scratch folder, not into the repository).
# Any sanitizer report, test failure or fuzzer finding fails the script.
# Called by scripts/test.sh; MPTP_FUZZ_SECONDS (default 30) sets the time per
# target, 0 skips the fuzzing.
# Usage: scripts/sanitize.sh [--no-setup]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
if [ "${1:-}" != "--no-setup" ]; then "$MPTP_REPO/scripts/setup.sh" --no-build; fi
B="$MPTP_REPO/build-san"
cmake -S "$MPTP_REPO" -B "$B" -DMPTP_CORE_ONLY=ON -DMPTP_SANITIZE=ON -DMPTP_FUZZ=ON \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DBUILD_SHARED_LIBS=ON >/dev/null
cmake --build "$B" -j2 --target tests
cmake --build "$B" -j2
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
(cd "$B" && ctest --output-on-failure -j2) || status=1
seconds="${MPTP_FUZZ_SECONDS:-30}"
if [ "$seconds" != 0 ]; then
  for fuzzer in "$B"/*_fuzz; do
    name="$(basename "$fuzzer" _fuzz)"
    scratch="$(mktemp -d)"
    echo "fuzz: $name for ${seconds} s over test/fuzz/corpus/$name"
    if ! "$fuzzer" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=3000 -print_final_stats=1 \
        -artifact_prefix="$B/fuzz-artifacts-$name-" "$scratch" "$MPTP_REPO/test/fuzz/corpus/$name" \
        >"$B/fuzz-$name.log" 2>&1; then
      echo "fuzz: $name FAILED (log $B/fuzz-$name.log):"; tail -40 "$B/fuzz-$name.log"; status=1
    else
      grep -E "stat::number_of_executed_units|#[0-9]+ +DONE" "$B/fuzz-$name.log" | tail -2
    fi
    rm -rf "$scratch"
  done
fi
exit $status
