#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages + build), then builds and runs the
# whole test suite: ROS-free gtests and rostests. Exits non-zero on any failure.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
"$MPTP_REPO/scripts/setup.sh"
cmake --build "$MPTP_REPO/build" -j2 --target tests
# The install space, for the test that runs from it (test/install/).
cmake --build "$MPTP_REPO/build" --target install >/dev/null
mptp_source_devel
cd "$MPTP_REPO/build"
status=0
ctest --output-on-failure || status=$?
# A second, independent check of every result file (SETUP-NOTES pitfall 9).
catkin_test_results test_results || status=$?
# The paper's evaluation, smoke version (issue 13 item 5): every experiment's
# bench with 1-2 seeds, its plots and the results page, into
# bench/out/paper_quick/ (the figures there are not evidence).
if ! bash "$MPTP_REPO/bench/run_paper.sh" --quick > "$MPTP_REPO/build/run_paper_quick.log" 2>&1; then
  echo "bench/run_paper.sh --quick failed; the end of build/run_paper_quick.log:"
  tail -30 "$MPTP_REPO/build/run_paper_quick.log"
  status=1
else
  echo "bench/run_paper.sh --quick: $(tail -1 "$MPTP_REPO/build/run_paper_quick.log")"
fi
# The unit tests again under ASan + UBSan, and each fuzz target for 30 s over
# its corpus (scripts/sanitize.sh, build-san/); MPTP_TEST_SANITIZE=0 skips it.
if [ "${MPTP_TEST_SANITIZE:-1}" != 0 ]; then
  "$MPTP_REPO/scripts/sanitize.sh" --no-setup || status=1
fi
exit $status
