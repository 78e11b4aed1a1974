# Sourced by the rostest scripts: `script_env DEVEL_DIR WORK_DIR` sources the devel space (its
# setup.bash reads unset variables) and makes WORK_DIR anew; `own_ros_home WORK_DIR` gives the
# script's ROS processes WORK_DIR/ros_home (logs, relative bag paths) on localhost; `fail MESSAGE`
# ends the script with it.
script_env() {
  set +u
  source "$1/setup.bash"
  set -u
  rm -rf "$2"
  mkdir -p "$2"
}
own_ros_home() {
  export ROS_HOME=$1/ros_home ROS_HOSTNAME=localhost
  mkdir -p "$ROS_HOME"
}
fail() { echo "FAIL: $*" >&2; exit 1; }
