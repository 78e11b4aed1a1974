#!/usr/bin/env bash
# How a launch ends (a script around real roslaunch and rostest processes):
#  1. a recorded-flight deployment (record:=true) ends by itself, roslaunch exits 0 and prints no
#     process death; the bag starts with the drop (bag_start_check.py); so does replay.launch;
#  2. a flight that cannot be read: roslaunch ends by itself, the replay's error names the
#     file, and roslaunch reports a death;
#  3. the run checker (run_check.test) passes on the good flight and fails, naming the file, on the
#     bad one: a failed replay makes a test fail although roslaunch exits 0.
# Usage: launch_end.sh DEVEL_DIR SCENARIO FLIGHT_RECORD WORK_DIR
set -euo pipefail
devel=$1 scenario=$2 flight=$3 work=$4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../rostest/script_env.sh"
script_env "$devel" "$work"
own_ros_home "$work"
free_port() { /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])'; }
launch() {  # LOG LAUNCH_FILE ARGS...: roslaunch on a master of its own; its exit code
  local log=$1 file=$2 port
  shift 2
  port=$(free_port)
  ROS_MASTER_URI=http://localhost:$port timeout 150 roslaunch -p "$port" pds "$file" "$@" > "$log" 2>&1
}

# 1. a clean end, and a bag that starts with the drop
code=0
launch "$work/good.log" deployment.launch scenario:="$scenario" flight:="$flight" record:=true bag:="$work/good.bag" || code=$?
test "$code" -eq 0 || { tail -40 "$work/good.log"; fail "roslaunch exited $code (124: did not end by itself)"; }
test -f "$work/good.bag" || { tail -40 "$work/good.log"; fail "no bag"; }
if grep -n "has died\|REQUIRED" "$work/good.log"; then fail "a clean end reported as a death"; fi
grep -q "run complete: ending the launch" "$work/good.log" || { tail -40 "$work/good.log"; fail "the launch did not end by the dynamics"; }
read -r release rate < <(/usr/bin/python3 -c '
import sys, yaml, os
def load(p):
    d = yaml.safe_load(open(p))
    if "base" in d:
        b = load(os.path.join(os.path.dirname(p), d["base"])); b.update(d); d = b
    return d
d = load(sys.argv[1]); print(d.get("release_time_s", 0.0), d.get("output_rate_hz", 50.0))' "$scenario")
/usr/bin/python3 "$here/bag_start_check.py" "$work/good.bag" "$release" "$rate"

# 1b. a replay alone (replay.launch) ends cleanly too
code=0
launch "$work/replay.log" replay.launch flight:="$flight" || code=$?
test "$code" -eq 0 || { tail -40 "$work/replay.log"; fail "replay.launch: roslaunch exited $code"; }
grep -q "ending the launch" "$work/replay.log" || { tail -40 "$work/replay.log"; fail "replay.launch did not end by the replay"; }
if grep -n "has died\|REQUIRED" "$work/replay.log"; then fail "replay.launch: a clean end reported as a death"; fi

# 2. a flight that cannot be read
mkdir -p "$work/bad"
cp "$flight.yaml" "$work/bad/broken.yaml"
head -5 "$flight.csv" > "$work/bad/broken.csv"
echo "1.0,not-a-number" >> "$work/bad/broken.csv"
code=0
launch "$work/bad.log" deployment.launch scenario:="$scenario" flight:="$work/bad/broken" || code=$?
test "$code" -ne 124 || fail "roslaunch did not end by itself with an unreadable flight"
grep -q "pds_replay: error: .*/bad/broken.csv: line 6" "$work/bad.log" || { tail -40 "$work/bad.log"; fail "no error naming the bad flight and line"; }
# The replay, or the dynamics that was waiting for it and refuses its failed status, dies first.
grep -q "REQUIRED process \[\(flight/replay\|pds/dynamics\)-[0-9]*\] has died" "$work/bad.log" \
  || { tail -40 "$work/bad.log"; fail "roslaunch does not report the death"; }

# 3. the run checker: passes on the good flight, fails naming the file on the bad one
rt() {  # LOG FLIGHT: rostest (a master of its own on a free port); its exit code
  timeout 150 rostest "$here/run_check.test" scenario:="$scenario" flight:="$2" > "$1" 2>&1
}
code=0
rt "$work/check_good.log" "$flight" || code=$?
test "$code" -eq 0 || { tail -40 "$work/check_good.log"; fail "the run checker failed a good run ($code)"; }
code=0
rt "$work/check_bad.log" "$work/bad/broken" || code=$?
test "$code" -ne 0 -a "$code" -ne 124 || { tail -40 "$work/check_bad.log"; fail "the run checker passed a failed replay ($code)"; }
grep -q "/flight/run_status: the run failed: .*broken" "$work/check_bad.log" \
  || { tail -40 "$work/check_bad.log"; fail "the checker's failure does not name the bad flight"; }
echo "clean end: exit 0, no death reported; bad flight: the error names it, the checker fails"
