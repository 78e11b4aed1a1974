# Sourced by the figure scripts (make_*_figure.sh): env.sh, the built pds_sim as $sim, and a scratch
# folder $work removed on exit.
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
sim=$bin/pds_sim
[ -x "$sim" ] || { echo "$(basename "$0" .sh): $sim not built (scripts/build.sh)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
