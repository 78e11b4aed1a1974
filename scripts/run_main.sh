#!/usr/bin/env bash
# The main job on the bundled scenario: installs what is missing, builds, simulates the default
# V-132 drop and prints the trim summary and where the output went.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
"$here/install_deps.sh"
"$here/build.sh"
out=${PDS_OUT:-$root/output/main}
"$bin/pds_sim" "$root/config/v132.yaml" --out "$out/sim"
echo "[pds] main job done: outputs in $out"
