#!/usr/bin/env bash
# The install space works on its own: a copy of it, moved away from the source
# tree and the build, runs a tool through rosrun and a launch file through
# roslaunch, and both read the package's files from the copy.
#   run_from_install_space.sh INSTALL_PREFIX SOURCE_DIR
# (`cmake --build build --target install` makes INSTALL_PREFIX; scripts/test.sh does.)
set -euo pipefail
prefix=$1
source_dir=$2
if [ ! -f "$prefix/setup.bash" ]; then
  echo "FAIL: no install space at $prefix (run: cmake --build build --target install)"
  exit 1
fi
tmp=$(mktemp -d /tmp/mptp_install_XXXXXX)
cleanup() {
  if [ -n "${launch_pid:-}" ]; then
    kill -INT -- "-$launch_pid" 2>/dev/null || true
    for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$launch_pid" 2>/dev/null || break; sleep 1; done
    kill -9 -- "-$launch_pid" 2>/dev/null || true
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
cp -a "$prefix" "$tmp/install"
# A port the system says is free now (a random one in 20000-40000 reaches
# into the ephemeral range, where an outgoing connection may hold it).
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1]); s.close()')
# A clean environment: nothing from the devel space or the source tree.
run() {
  ${SETSID:-} env -i HOME="$tmp" ROS_HOME="$tmp/ros" PATH=/usr/bin:/bin ${ROS_HOSTNAME:+ROS_HOSTNAME=$ROS_HOSTNAME} \
    ROS_MASTER_URI="http://localhost:$port" bash -c "set -eo pipefail; source '$tmp/install/setup.bash'; $1"
}
fail() { echo "FAIL: $*"; exit 1; }
# Checks read the output through here-strings, not `echo | grep -q`: with
# pipefail, grep -q closing the pipe early made a long echo fail (SIGPIPE).

share=$(run 'rospack find mptp')
[ "$share" = "$tmp/install/share/mptp" ] || fail "rospack find mptp gives '$share', not the copied install space"
echo "ok: rospack find mptp -> $share"

out=$(run "cd /; rosrun mptp mptp_plan '$share/pddl/office/domain.pddl' '$share/pddl/office/problems/office_c2.pddl' \
  --attachment belief_prm --attachment-config '$share/config/belief_prm.yaml'") || fail "rosrun mptp mptp_plan failed: $out"
grep -q "^; world_file: $share/config/worlds/office.yaml" <<< "$out" || fail "the tool did not take the world from the install space: $out"
grep -q "^; status: optimal" <<< "$out" || fail "no optimal plan: $out"
grep -q "$source_dir" <<< "$out" && fail "the tool's output names the source tree: $out"
echo "ok: rosrun mptp mptp_plan plans office c2 from the install space"

# In a process group of its own (setsid), so that the clean-up stops the whole graph.
SETSID=setsid run "echo \$\$ > '$tmp/launch.pid'; exec roslaunch -p $port mptp office_planning.launch" \
  > "$tmp/launch.log" 2>&1 &
for _ in $(seq 1 50); do [ -s "$tmp/launch.pid" ] && break; sleep 0.1; done
launch_pid=$(cat "$tmp/launch.pid")
for _ in $(seq 1 120); do
  services=$(run "rosservice list 2>/dev/null" || true)
  grep -q '^/task_planner/plan$' <<< "$services" && break
  kill -0 "$launch_pid" 2>/dev/null || { cat "$tmp/launch.log"; fail "roslaunch mptp office_planning.launch exited"; }
  sleep 1
done
answer=$(run "rosservice call /task_planner/plan \"{goal_regions: ['c2']}\"") || { cat "$tmp/launch.log"; fail "the plan service call failed: $answer"; }
grep -q "^status: 0" <<< "$answer" || { cat "$tmp/launch.log"; fail "the plan service did not plan: $answer"; }
grep -q "$source_dir" "$tmp/launch.log" && { cat "$tmp/launch.log"; fail "the launch log names the source tree"; }
echo "ok: roslaunch mptp office_planning.launch from the install space serves /task_planner/plan"
echo "ok: the install space passed its 3 checks"
