#!/usr/bin/env bash
# Writes every output whose bytes a refactoring must not change into one folder, so that two
# builds (before and after) can be compared with `diff -r`:
#   scripts/behaviour-snapshot.sh BUILD_DIR OUT_DIR [SEEDS]
# For each bundled maze and seeds 1..20 (or SEEDS, as A..B): qnav-cli run (steps.csv, qtable.csv,
# summary.json) and a batch; runs of every learner, encoding and baseline preset and of several
# episodes; reproduce (figures as PNG, SVG, CSV and report.md), compare, the listings, validate and
# convert messages; and with a GUI build the README's screenshots. Not part of the tests: it takes a
# few minutes. Every command runs from a scratch folder holding a copy of mazes/, so paths written
# into summary.json are the same for both builds.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "$1" && pwd)"
mkdir -p "$2"
out="$(cd "$2" && pwd)"
seeds="${3:-1..20}"
first="${seeds%..*}"
last="${seeds#*..}"
cli="$build/bin/qnav-cli"
gui="$build/bin/qnav"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp -r "$root/mazes" "$work/mazes"
cp -r "$root/tests/data" "$work/data" 2>/dev/null || true
cd "$work"

for maze in mazes/*.json; do
  name="$(basename "$maze" .json)"
  for seed in $(seq "$first" "$last"); do
    "$cli" run --maze "$maze" --seed "$seed" --out "$out/run/$name/seed$seed" >/dev/null
  done
  "$cli" batch --maze "$maze" --seeds "$seeds" --threads 2 --out "$out/batch/$name" >/dev/null
done
for preset in paper-literal sarsa expected-sarsa epsilon-greedy largest-distance random \
  rank-health binned no-protection large-discount; do
  for seed in 1 2 3; do
    "$cli" run --maze mazes/spiral.json --seed "$seed" --preset "$preset" \
      --out "$out/preset/$preset/seed$seed" >/dev/null
  done
done
"$cli" run --maze mazes/spiral.json --seed 4 --episodes 5 --steps 400 --out "$out/episodes" >/dev/null
"$cli" reproduce --out "$out/reproduce" >/dev/null
"$cli" compare --maze mazes/spiral.json --presets default,paper-literal,random --seeds 1..10 \
  --episodes 2 --out "$out/compare" >/dev/null
"$cli" compare --maze mazes/spiral.json \
  --presets default,paper-literal,sarsa,epsilon-greedy,largest-distance,random --seeds 1..100 \
  --out "$out/compare-readme" >/dev/null
"$cli" params --markdown >"$out/params.md"
"$cli" params >"$out/params.txt"
"$cli" presets >"$out/presets.txt"
"$cli" scenarios >"$out/scenarios.txt"
"$cli" validate mazes/*.json >"$out/validate.txt" 2>&1 || true
printf '{"format": "qnav-maze", "version": 1, "walls": [{"from": [0, 0], "to": [0, 0]}]}' >bad.json
"$cli" validate bad.json >"$out/validate-bad.txt" 2>&1 || echo "exit $?" >>"$out/validate-bad.txt"
"$cli" run --maze mazes/spiral.json --set eta=7 --out x >"$out/run-bad.txt" 2>&1 ||
  echo "exit $?" >>"$out/run-bad.txt"
"$cli" generate spiral "$out/generated-spiral.json" --width-mm 1200 --segments 10 --clockwise \
  --rotate-deg 30 >/dev/null

if [ -x "$gui" ]; then
  export QT_QPA_PLATFORM=offscreen
  "$gui" mazes/spiral.json --decisions 200 --screenshot "$out/screenshot-spiral-200-steps.png"
  "$gui" mazes/field-test.json --decisions 150 --seed 3 --screenshot "$out/screenshot-field-test.png"
  for editor_test in test_widgets_editor test_widgets_maze_editor; do
    if [ -x "$build/bin/$editor_test" ]; then
      mkdir -p "$out/editor"
      QNAV_EDITOR_SCREENSHOT_DIR="$out/editor" "$build/bin/$editor_test" screenshotsWhenAsked \
        >/dev/null 2>&1 || echo "editor screenshots failed" >>"$out/editor/failed.txt"
    fi
  done
fi
echo "behaviour-snapshot: wrote $out"
