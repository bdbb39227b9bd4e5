#!/usr/bin/env bash
# launch/calibrate.launch records a bag that mptp_calibrate --bag reads: a
# short run (6 segments, 40 observation stops) on its own master ends by
# itself, leaves a closed bag, and the tool finds the routine's segments and
# the camera's frames and detections in it.
#   calibrate_launch_test.sh   (in a sourced devel or install space)
set -euo pipefail
tmp=$(mktemp -d /tmp/mptp_calibrate_XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# A port the system says is free now (a random one in 20000-40000 reaches
# into the ephemeral range, where an outgoing connection may hold it).
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1]); s.close()')
export ROS_MASTER_URI="http://localhost:$port"
export ROS_HOME="$tmp/ros"
# By its path, as a script should (the install space is in build/.install,
# where roslaunch does not look, so the package name would do too).
launch_file="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/launch/calibrate.launch"
timeout 400 roslaunch -p "$port" "$launch_file" bag:="$tmp/c.bag" segments:=6 stops:=40 >"$tmp/launch.log" 2>&1 ||
  { tail -30 "$tmp/launch.log"; fail "roslaunch mptp calibrate.launch did not end cleanly"; }
grep -q "calibration_driver: done: 6 segments, 40 observation stops" "$tmp/launch.log" ||
  { tail -30 "$tmp/launch.log"; fail "the driver did not report the routine and the stops done"; }
[ -f "$tmp/c.bag" ] || fail "no closed bag $tmp/c.bag ($(ls "$tmp"))"
echo "ok: calibrate.launch recorded $(du -h "$tmp/c.bag" | cut -f1)"
rc=0
out=$(rosrun mptp mptp_calibrate --bag "$tmp/c.bag" --world "$(rospack find mptp)/config/worlds/office.yaml" 2>"$tmp/err") || rc=$?
# Too little data for every fit (exit 2) is expected here; bad input (3) is not.
[ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || { cat "$tmp/err"; fail "mptp_calibrate --bag exited $rc"; }
segments=$(sed -n 's/^  segments: \([0-9]*\).*/\1/p' <<<"$out" | head -1)
frames=$(sed -n 's/^  frames: \([0-9]*\).*/\1/p' <<<"$out")
detections=$(sed -n 's/^  detections: \([0-9]*\).*/\1/p' <<<"$out")
# The routine's 6 motions, and more: the base comes to a standstill between
# the phases of a routine segment (turn, drive, the last centimetre of the
# approach, turn), and each phase between standstills is a driven motion of
# its own (18-19 found for 6 segments in session 13: 0.0-0.005 m turns of
# 0.3-2.8 rad, drives of 0.34-2.45 m, 12 mm approaches; the odometry sees
# every one, so none is a body settling after set_pose).
[ -n "$segments" ] && [ "$segments" -ge 6 ] || fail "expected >= 6 segments in the bag, found '${segments}'"
[ -n "$frames" ] && [ "$frames" -gt 50 ] || fail "expected > 50 camera frames, found '${frames}'"
[ -n "$detections" ] && [ "$detections" -gt 0 ] || fail "expected detections, found '${detections}'"
echo "ok: mptp_calibrate --bag found $segments segments, $frames frames, $detections detections"
