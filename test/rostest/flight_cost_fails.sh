#!/usr/bin/env bash
# The flight checker can fail, and its cost is pds_compare's: flight_cost.test run with a cost
# bound of 0 and a trim band the run cannot reach fails, naming the cost and the bound, the
# settled alpha and the band; the cost it wrote (~out) equals what
# `pds_compare --model-record OUT/run --flight FLIGHT` computes on the run it heard, to 1e-9; a
# flight that cannot be read fails it, naming the file.
# Usage: flight_cost_fails.sh DEVEL_DIR FLIGHT WORK_DIR
set -euo pipefail
devel=$1 flight=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/script_env.sh"
script_env "$devel" "$work"
own_ros_home "$work"

code=0
timeout 150 rostest "$here/flight_cost.test" max_cost:=0 min_alpha_deg:=80 max_alpha_deg:=90 out:="$work/out" \
  > "$work/rostest.log" 2>&1 || code=$?
test "$code" -ne 0 -a "$code" -ne 124 || { tail -40 "$work/rostest.log"; fail "rostest exited $code: the checker passed a cost above its bound"; }
test -f "$work/out/cost.txt" || { tail -40 "$work/rostest.log"; fail "no $work/out/cost.txt"; }
cost=$(sed -n 2p "$work/out/cost.txt")
grep -q "trajectory cost [0-9.e+]* of run 'short_p3d5' against flight .*p3d5_like is above the bound ~max_cost 0" "$work/rostest.log" \
  || { tail -40 "$work/rostest.log"; fail "the failure does not name the cost and the bound"; }
grep -q "settled parafoil alpha [0-9.e+-]* deg over the last 10 s is outside the trim band \[80, 90\] deg" "$work/rostest.log" \
  || { tail -40 "$work/rostest.log"; fail "the failure does not name the settled alpha and the band"; }

"$devel/lib/pds/pds_compare" --model-record "$work/out/run" --flight "$flight" --out "$work/compare" --no-plots --quiet \
  > "$work/compare.log"
/usr/bin/python3 - "$cost" "$work/compare/comparison.json" <<'PY'
import json, sys
checker = float(sys.argv[1])
d = json.load(open(sys.argv[2]))
models = [m for f in d["flights"] for m in f["models"]]
assert len(models) == 1, "expected one flight and one model in %s" % sys.argv[2]
compare = float(models[0]["cost"])
print("checker cost %.17g, pds_compare cost %.17g" % (checker, compare))
assert checker > 0, "the run's cost is not above the bound 0"
assert abs(checker - compare) <= 1e-9 * abs(compare), "the checker's cost differs from pds_compare's"
PY
code=0
timeout 150 rostest "$here/flight_cost.test" flight:="$work/no_such_flight" > "$work/bad_flight.log" 2>&1 || code=$?
test "$code" -ne 0 -a "$code" -ne 124 || { tail -40 "$work/bad_flight.log"; fail "rostest exited $code with a flight that does not exist"; }
grep -q "checker parameter ~flight: .*no_such_flight" "$work/bad_flight.log" \
  || { tail -40 "$work/bad_flight.log"; fail "the failure does not name the unreadable flight"; }
echo "the checker fails above its bound, outside its band and on an unreadable flight; its cost is pds_compare's"
