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
# The unit tests again under ASan + UBSan, and each fuzz target for 30 s over
# its corpus (scripts/sanitize.sh, build-san/); MPTP_TEST_SANITIZE=0 skips it.
if [ "${MPTP_TEST_SANITIZE:-1}" != 0 ]; then
  "$MPTP_REPO/scripts/sanitize.sh" --no-setup || status=1
fi
exit $status
