#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages + build) and runs the main demo:
# the office world is rendered to build/demo/office.png and summarised.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
"$MPTP_REPO/scripts/setup.sh"
mptp_source_devel
mkdir -p "$MPTP_REPO/build/demo"
cd "$MPTP_REPO"
"$MPTP_REPO/build/devel/lib/mptp/mptp_render_world" config/worlds/office.yaml build/demo/office.png
