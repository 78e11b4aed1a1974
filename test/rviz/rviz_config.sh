#!/usr/bin/env bash
# The shipped rviz config on a live deployment, under Xvfb (test_rviz_config.py says what it checks).
# Usage: rviz_config.sh DEVEL_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../rostest/script_env.sh"
script_env "$1" "$3"
exec /usr/bin/python3 "$here/test_rviz_config.py" --source "$2" --work "$3"
