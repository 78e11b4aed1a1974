#!/usr/bin/env bash
# Node faults: kills the nodes of a recording deployment in turn and checks that the scenario ends
# cleanly (the checks and the two modes are described in node_fault.py).
# Usage: node_fault.sh DEVEL_DIR required|watchdog SCENARIO FLIGHT_RECORD WORK_DIR
set -euo pipefail
devel=$1 mode=$2 scenario=$3 flight=$4 work=$5
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/script_env.sh"
script_env "$devel" "$work"
exec /usr/bin/python3 "$here/node_fault.py" "$mode" "$work" "$scenario" "$flight"
