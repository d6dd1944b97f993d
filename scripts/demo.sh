#!/usr/bin/env bash
# The main job: set up, build the sortie executable, fly the bundled Giant Big Stik aileron-roll
# study (campaigns/bigstik-aileron-roll.xml: 200 dispersed runs) into an HDF5 archive, write its
# report, and print where both are. Output goes to out/demo/ (override: SORTIE_DEMO_OUT).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Only the executable: the demo must finish in a few minutes on a fresh 2-core machine.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
ninja -C build sortie >/dev/null
out="${SORTIE_DEMO_OUT:-$PWD/out/demo}"
mkdir -p "$out"
archive="$out/bigstik-aileron-roll.h5"
rm -f "$archive"
start=$(date +%s)
./build/cli/sortie campaign campaigns/bigstik-aileron-roll.xml --output "$archive"
./build/cli/sortie report "$archive"
echo
echo "demo: Big Stik aileron-roll campaign flown in $(( $(date +%s) - start )) s"
echo "demo: archive  $archive"
echo "demo: report   $out/bigstik-aileron-roll-report/index.html"
