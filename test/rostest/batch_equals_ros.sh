#!/usr/bin/env bash
# Batch equals ROS: the bag a roslaunch deployment records (record:=true) holds the same drop as
# the batch tool pds_sim writes for the same scenario, to 1e-9.
# Usage: batch_equals_ros.sh DEVEL_DIR SCENARIO WORK_DIR
set -euo pipefail
devel=$1 scenario=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/script_env.sh"
script_env "$devel" "$work"
export ROS_HOME=${ROS_HOME:-$work/ros_home} ROS_HOSTNAME=localhost
mkdir -p "$ROS_HOME"
# A master of our own on a free port, so parallel runs do not share one.
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://localhost:$port

# The launch ends by itself once the drop has ended and the bag holds all of it.
timeout 120 roslaunch -p "$port" pds deployment.launch scenario:="$scenario" record:=true \
  bag:="$work/ros.bag" > "$work/roslaunch.log" 2>&1 || true
test -f "$work/ros.bag" || { echo "no bag written; roslaunch said:"; tail -40 "$work/roslaunch.log"; exit 1; }

"$devel/lib/pds/pds_sim" --model "$scenario" --out "$work/batch" --name drop > "$work/pds_sim.log"
"$devel/lib/pds/pds_bag_to_record" "$work/ros.bag" --namespace /pds --out "$work/ros" --name drop
/usr/bin/python3 "$here/compare_runs.py" --tolerance 1e-9 "$work/batch/drop" "$work/ros/drop"
