# Sourced by the mptp scripts: a sane PATH for catkin on machines whose pyenv
# python3 shadows /usr/bin (SETUP-NOTES pitfall 1), ROS_HOSTNAME where the
# hostname does not resolve (pitfall 13), and the build's devel space
# (devel/, beside build/: rosrun skips executables under <package>/build/).
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
if ! getent hosts "$(hostname)" >/dev/null 2>&1; then export ROS_HOSTNAME=localhost; fi
MPTP_REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export MPTP_REPO
mptp_source_devel() {
  if [ -f "$MPTP_REPO/devel/setup.bash" ]; then
    set +u
    # shellcheck disable=SC1091
    source "$MPTP_REPO/devel/setup.bash"
    set -u
  fi
}
