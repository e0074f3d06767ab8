#!/usr/bin/env bash
# Runs one `qnav-cli sweep` as N shards with GNU parallel (Debian package `parallel`), over the
# local cores or several hosts, then merges them: the files are the same bytes as the sweep run
# in one process.
#
#   scripts/sweep-parallel.sh --shards N --out DIR [--jobs J] [--sshlogin LOGINS] -- SWEEP_OPTIONS...
#   scripts/sweep-parallel.sh --shards 8 --out out/sweep -- --maze mazes/spiral.json \
#       --grid eta=0.1:0.9:0.2 --grid beta=0:0.8:0.2 --seeds 1..50
#
# Shard K goes to DIR/shards/K, one thread each (GNU parallel runs --jobs of them at once, by
# default one per core). Run the same command again after an interruption: every shard resumes
# from its journal, finished ones at once. --sshlogin is handed to GNU parallel (e.g.
# "4/host1,4/host2,:"); the hosts must see DIR, the maze and qnav-cli at the same paths (a shared
# file system). QNAV_CLI names the qnav-cli to run (default: this checkout's build/bin/qnav-cli).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="${QNAV_CLI:-${QNAV_BUILD_DIR:-$root/build}/bin/qnav-cli}"

usage() {
  echo "usage: $0 --shards N --out DIR [--jobs J] [--sshlogin LOGINS] -- SWEEP_OPTIONS..." >&2
  exit 2
}

shards="" out="" parallel_options=()
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards="${2:-}"; shift 2 ;;
    --out) out="${2:-}"; shift 2 ;;
    --jobs) parallel_options+=(--jobs "${2:-}"); shift 2 ;;
    --sshlogin) parallel_options+=(--sshlogin "${2:-}"); shift 2 ;;
    --) shift; break ;;
    *) echo "$0: unknown option \"$1\"" >&2; usage ;;
  esac
done
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "$0: --shards: expected a whole number >= 1, got \"$shards\"" >&2; usage; }
[ -n "$out" ] || { echo "$0: --out is required" >&2; usage; }
[ $# -gt 0 ] || { echo "$0: give the sweep's options after --" >&2; usage; }
command -v parallel >/dev/null || { echo "$0: GNU parallel is missing (scripts/deps.sh installs it)" >&2; exit 1; }
[ -x "$cli" ] || { echo "$0: $cli not found; build first (scripts/build.sh) or set QNAV_CLI" >&2; exit 1; }
for option in "$@"; do
  case "$option" in --out|--shard|--resume|--threads)
    echo "$0: $option is set by this script; give it the sweep's inputs only" >&2; exit 2 ;;
  esac
done

mkdir -p "$out/shards"
out="$(cd "$out" && pwd)"  # remote hosts get absolute paths
# Every shard's inputs are checked by qnav-cli before it starts; --halt stops the rest when one
# fails (e.g. exit 2 for bad input) rather than repeating the message N times. -q keeps each
# option one word, spaces and all; the shards' one-line reports are dropped, merge gives the
# sweep's.
parallel -q --halt now,fail=1 "${parallel_options[@]}" \
  "$cli" sweep "$@" --threads 1 --shard "{}/$shards" --out "$out/shards/{}" \
  ::: $(seq 1 "$shards") >/dev/null
shard_dirs=()
for k in $(seq 1 "$shards"); do shard_dirs+=("$out/shards/$k"); done
"$cli" merge --out "$out" "${shard_dirs[@]}"
