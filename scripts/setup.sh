#!/usr/bin/env bash
# Installs exactly the Debian 12 packages mptp needs (idempotent: skips what is
# installed), then builds the package: the build tree in build/, the devel
# space in devel/ (beside build/, not under it, so that rosrun finds the
# executables), the install space (cmake --build build --target install) in
# build/.install/ (a dot folder: roslaunch looks for `roslaunch mptp X.launch`
# in every folder under the package but those whose names begin with '.', so
# an install space elsewhere in the source tree makes every launch file
# ambiguous).
# Usage: scripts/setup.sh [--no-build] [--with-rviz]
set -euo pipefail
# A pyenv python3 ahead of /usr/bin breaks catkin (SETUP-NOTES pitfall 1).
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

PKGS=(
  build-essential cmake pkg-config git
  clang libclang-rt-14-dev
  catkin ros-message-generation ros-message-runtime
  libroscpp-dev librostest-dev python3-rostest python3-roslaunch python3-rosservice
  python3-rostopic python3-rosnode python3-rosparam python3-rosmsg rosbash rosout
  libstd-msgs-dev libgeometry-msgs-dev libnav-msgs-dev libsensor-msgs-dev libvisualization-msgs-dev
  ros-std-msgs ros-geometry-msgs ros-nav-msgs ros-sensor-msgs ros-visualization-msgs ros-tf2-msgs
  python3-std-msgs python3-geometry-msgs python3-nav-msgs python3-sensor-msgs python3-visualization-msgs
  python3-tf2-msgs python3-tf2-ros
  libactionlib-dev libactionlib-msgs-dev ros-actionlib-msgs python3-actionlib python3-actionlib-msgs
  ros-robot-state-publisher
  librosbag-dev python3-rosbag
  libtf2-dev libtf2-ros-dev libtf2-geometry-msgs-dev liburdf-dev liburdfdom-dev libroslib-dev
  libeigen3-dev libompl-dev libbullet-dev libapriltag-dev libopencv-dev libgtest-dev libyaml-cpp-dev python3-yaml
  python3-matplotlib
)
BUILD=1
for a in "$@"; do
  case "$a" in
    --no-build) BUILD=0 ;;
    --with-rviz) PKGS+=(rviz xvfb x11-utils imagemagick libgl1-mesa-dri) ;;
    *) echo "setup.sh: unknown option '$a'" >&2; exit 3 ;;
  esac
done

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#PKGS[@]} Debian packages already installed"
fi

# ROS needs the hostname to resolve (SETUP-NOTES pitfall 13).
if ! getent hosts "$(hostname)" >/dev/null 2>&1; then export ROS_HOSTNAME=localhost; fi

if ((BUILD)); then
  cmake -S "$REPO" -B "$REPO/build" -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
    -DCATKIN_DEVEL_PREFIX="$REPO/devel" -DCMAKE_INSTALL_PREFIX="$REPO/build/.install" >/dev/null
  # An install space of an older set-up, where roslaunch finds it.
  rm -rf "$REPO/build/install"
  cmake --build "$REPO/build" -j2
fi
