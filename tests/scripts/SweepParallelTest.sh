#!/usr/bin/env bash
# scripts/sweep-parallel.sh: a sweep run as 3 shards by GNU parallel and merged gives the same
# bytes as the sweep in one process (every file but the journal, whose lines come in the order
# runs finished); a second run of the script resumes and changes nothing; bad input exits 2.
#   SweepParallelTest.sh QNAV_CLI MAZE_DIR
set -euo pipefail
cli="$1" mazes="$2"
script="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/scripts/sweep-parallel.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
sweep=(--maze "$mazes/spiral.json" --grid eta=0.3,0.7 --grid beta=0:0.6:0.6 --seeds 1..24 --steps 200)
fail() { echo "FAIL: $*" >&2; exit 1; }

"$cli" sweep "${sweep[@]}" --threads 1 --out "$tmp/whole" >/dev/null 2>&1
QNAV_CLI="$cli" "$script" --shards 3 --jobs 2 --out "$tmp/parallel" -- "${sweep[@]}" >/dev/null 2>&1 \
  || fail "sweep-parallel.sh exited $?"
compare() {
  local count=0
  for file in "$tmp/whole"/*; do
    name="$(basename "$file")"
    [ "$name" = journal.csv ] && continue
    cmp -s "$file" "$tmp/parallel/$name" || fail "$name differs from the single-process sweep"
    count=$((count + 1))
  done
  [ "$count" -ge 4 ] || fail "only $count files compared"
}
compare
for k in 1 2 3; do
  [ "$(grep -c '' "$tmp/parallel/shards/$k/journal.csv")" -eq 32 ] || fail "shard $k does not hold 32 runs"
done
# Again: the shards are finished, the merge rewrites the same bytes.
QNAV_CLI="$cli" "$script" --shards 3 --out "$tmp/parallel" -- "${sweep[@]}" >/dev/null 2>&1 \
  || fail "the second run exited $?"
compare
# Bad input: the script's own options, and qnav-cli's exit status 2 passed on.
set +e
QNAV_CLI="$cli" "$script" --shards x --out "$tmp/bad" -- "${sweep[@]}" 2>/dev/null
[ $? -eq 2 ] || fail "--shards x did not exit 2"
QNAV_CLI="$cli" "$script" --shards 2 --out "$tmp/bad2" -- --maze "$mazes/spiral.json" --grid speed=1 2>"$tmp/err"
status=$?
set -e
[ "$status" -eq 2 ] || fail "a bad --grid exited $status, not 2"
grep -q 'unknown parameter "speed"' "$tmp/err" || fail "the bad --grid was not reported: $(cat "$tmp/err")"
[ ! -e "$tmp/bad2/sweep.csv" ] || fail "a bad sweep wrote results"
echo "sweep-parallel.sh: 3 shards merged = the single-process bytes"
