# Sourced by the run scripts: where things are, and the environment ROS needs here.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PDS_BUILD_DIR:-$root/build}
bin=$build/devel/lib/pds
export ROS_HOME=${ROS_HOME:-$build/ros_home}
export ROS_HOSTNAME=${ROS_HOSTNAME:-localhost}
export ROS_LOG_DIR=${ROS_LOG_DIR:-$ROS_HOME/log}
mkdir -p "$ROS_HOME"
