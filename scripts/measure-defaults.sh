#!/usr/bin/env bash
# Re-measures the table behind QNav's default parameters (docs/algorithm.md, "Choosing the
# defaults"):
# 100 seeds of the spiral per row, one factor varied at a time from the defaults, the paper-literal
# preset, the baselines, and the other spirals with the defaults unchanged. Prints Markdown.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="${QNAV_BUILD_DIR:-$root/build}/bin/qnav-cli"
seeds="${SEEDS:-1..100}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
row() {  # label maze args...
  local label="$1" maze="$2"
  shift 2
  "$cli" batch --maze "$maze" --seeds "$seeds" "$@" --out "$tmp/b" >/dev/null
  python3 - "$label" "$tmp/b/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[2]))
print("| %s | %.2f | %.0f | %.1f | %.1f |" % (sys.argv[1], s["escape_rate"], s["median_steps_to_exit"],
      s["mean_collisions"], s["mean_backward_moves"]))
PY
}
spiral="$root/mazes/spiral.json"
echo "| configuration (spiral unless named; seeds $seeds; max_steps 1000) | escape rate | median steps to exit | mean collisions | mean backward moves |"
echo "|---|---|---|---|---|"
row "**defaults** (eta 0.5, beta 0.2, tau_min 0.8, noise 50 mm)" "$spiral"
row "preset paper-literal (tau_min 0, noise 0)" "$spiral" --preset paper-literal
for t in 0 0.3 0.6; do row "tau_min $t" "$spiral" --set tau_min=$t; done
for b in 0 0.5 0.8; do row "beta $b" "$spiral" --set beta=$b; done
for n in 0 20; do row "sonar_noise_mm $n" "$spiral" --set sonar_noise_mm=$n; done
for e in 0.2 0.8; do row "eta $e" "$spiral" --set eta=$e; done
row "baseline: largest_distance" "$spiral" --preset largest-distance
row "baseline: random" "$spiral" --preset random
# Other spirals, defaults unchanged.
gen() { "$cli" generate spiral "$tmp/$1.json" "${@:2}" >/dev/null; }
gen w100 --width-mm 1000; gen w130 --width-mm 1300; gen w090 --width-mm 900
gen cw --clockwise; gen rot30 --rotate-deg 30; gen rot135cw --rotate-deg 135 --clockwise
gen cones --style cones --width-mm 1300; gen s10 --segments 10
row "spiral 1.0 m corridors" "$tmp/w100.json"
row "spiral 1.3 m corridors" "$tmp/w130.json"
row "spiral 0.9 m corridors (tight-spiral.json)" "$tmp/w090.json"
row "spiral mirrored (clockwise)" "$tmp/cw.json"
row "spiral rotated 30 deg" "$tmp/rot30.json"
row "spiral clockwise, rotated 135 deg" "$tmp/rot135cw.json"
row "spiral of cones inside boxes (field-test.json)" "$tmp/cones.json"
row "spiral with 10 segments (max_steps 2000)" "$tmp/s10.json" --steps 2000
row "long-spiral.json, 12 segments (max_steps 3000)" "$root/mazes/long-spiral.json" --steps 3000
