#!/usr/bin/env bash
# The main job: installs what it needs, builds, and starts the GUI on the spiral maze. With no
# display it runs the headless experiment instead and says where the files went.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
bin="${QNAV_BUILD_DIR:-$root/build}/bin"
maze="$root/mazes/spiral.json"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$bin/qnav" ]; then
  exec "$bin/qnav" "$maze" "$@"
fi
out="$root/out/spiral-experiment"
echo "qnav: no display; running the headless experiment on $maze"
"$bin/qnav-cli" run --maze "$maze" --seed 7 --out "$out/run-seed7"
"$bin/qnav-cli" batch --maze "$maze" --seeds 1..100 --out "$out/batch-seeds1-100"
echo "qnav: the files are in $out (run-seed7/steps.csv, qtable.csv, summary.json;"
echo "      batch-seeds1-100/runs.csv, summary.json)"
