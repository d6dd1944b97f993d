#!/usr/bin/env bash
# The main job, until campaigns exist (issue 5): set up, build, and fly the bundled NASA
# check-case decks (TM-2015-218675 Atmos_01..09) with `sortie run`, writing CSVs to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh >/dev/null
out="$PWD/out/demo"
mkdir -p "$out"
deck="$PWD/tests/acceptance/nasa"
for s in "$deck"/scripts/Atmos_*.xml; do
  name=$(basename "$s" .xml)
  mkdir -p "$out/$name"
  ./build/cli/sortie run --root="$deck" --script="scripts/$name.xml" --output-dir="$out/$name"
done
echo "demo: outputs in $out (one folder per NASA case)"
