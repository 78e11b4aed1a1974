#!/usr/bin/env bash
# Bring your own flight: the model against your drop records, the diagnosis in rounds, what it found
# added and compared again, in one command (the main job runs it on the bundled flights). Flights are
# drop records (doc/drop-record.md: NAME.csv + NAME.yaml, or the stem); the tools must be built
# (scripts/build.sh). Installed, it lies beside the tools: `rosrun pds diagnose_flights.sh ...`.
# Usage: scripts/diagnose_flights.sh --model SCENARIO.yaml --out DIR --flight RECORD [--flight RECORD ...]
# Writes DIR/compare_before/, DIR/diagnosis/ and, when something is found, DIR/compare_after/ (each
# with its index.html); prints the error before and after per flight and channel.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ -f "$here/env.sh" ]; then
  source "$here/env.sh"  # the source tree: the tools are in the build's devel space
else
  bin=$here  # installed (or the devel space's link): the tools and print_error_fall.py beside it
fi
model= out=
flights=()
usage() { sed -n '6p' "${BASH_SOURCE[0]}" | sed 's/^# //' >&2; exit 2; }
while [ $# -gt 0 ]; do
  case $1 in
    --model) [ $# -ge 2 ] || usage; model=$2; shift 2 ;;
    --out) [ $# -ge 2 ] || usage; out=$2; shift 2 ;;
    --flight) [ $# -ge 2 ] || usage; flights+=(--flight "$2"); shift 2 ;;
    *) echo "diagnose_flights: unknown argument '$1'" >&2; usage ;;
  esac
done
[ -n "$model" ] && [ -n "$out" ] && [ ${#flights[@]} -gt 0 ] || usage
for tool in pds_compare pds_diagnose; do
  [ -x "$bin/$tool" ] || { echo "diagnose_flights: $bin/$tool is not built (scripts/build.sh)" >&2; exit 1; }
done
mkdir -p "$out"
echo "[pds] comparing the model with the flights"
"$bin/pds_compare" --model "$model" "${flights[@]}" --out "$out/compare_before"
echo "[pds] diagnosing the missing effects (in rounds)"
"$bin/pds_diagnose" --model "$model" "${flights[@]}" --out "$out/diagnosis"
if [ ! -f "$out/diagnosis/overlay.yaml" ]; then
  echo "[pds] no effect found: see $out/diagnosis/index.html"
  exit 0
fi
echo "[pds] adding what was found and comparing again"
"$bin/pds_compare" --model "$model" --overlay "$out/diagnosis/overlay.yaml" "${flights[@]}" --out "$out/compare_after"
/usr/bin/python3 "$bin/print_error_fall.py" "$out/compare_after/comparison.json" "$out/diagnosis/diagnosis.json"
cat <<MSG
[pds] reports:
  model against flights, before:          $out/compare_before/index.html
  diagnosis (rounds, rankings):           $out/diagnosis/index.html
  before and after adding what it found:  $out/compare_after/index.html
  what it found, as a scenario overlay:   $out/diagnosis/overlay.yaml
MSG
