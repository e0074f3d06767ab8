#!/usr/bin/env bash
# Soak benchmark (not a test): QNav's window runs the spiral as fast as it can for MINUTES
# (default 30) and its resident memory is sampled every SAMPLE seconds (default 10), with the size
# of the history's step store on disk (the file the old steps go to, see
# core/common/MappedChunkStore.h). Prints CSV: seconds,rss_mb,store_mb; a summary line at the
# end (the first sample after warm-up, the last, the most). The settings, the cache and the store
# live in a temporary HOME, so the user's own are never touched.
#
#   scripts/soak.sh            # 30 minutes
#   scripts/soak.sh 5 5        # 5 minutes, a sample every 5 s
#   QNAV_BUILD_DIR=build-x scripts/soak.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
minutes="${1:-30}"
sample="${2:-10}"
build_dir="${QNAV_BUILD_DIR:-$root/build}"
qnav="$build_dir/bin/qnav"
[ -x "$qnav" ] || { echo "soak.sh: build first ($qnav is missing)" >&2; exit 1; }
home="$(mktemp -d)"
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$home"' EXIT
seconds=$((minutes * 60))
# Offscreen: no display needed, the window still lays out and paints every frame.
HOME="$home" XDG_CONFIG_HOME="$home/.config" XDG_CACHE_HOME="$home/.cache" \
  XDG_DATA_HOME="$home/.local/share" QT_QPA_PLATFORM=offscreen \
  "$qnav" "$root/mazes/spiral.json" --speed max --set episodes=1000000 \
  --run-seconds "$((seconds + 60))" >"$home/qnav.log" 2>&1 &
pid=$!
echo "seconds,rss_mb,store_mb"
start=$(date +%s)
most=0
first=""
while kill -0 "$pid" 2>/dev/null; do
  now=$(($(date +%s) - start))
  [ "$now" -gt "$seconds" ] && break
  rss_kb=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || echo 0)
  # The store is an unlinked file the process holds open.
  store_bytes=0
  for fd in /proc/"$pid"/fd/*; do
    target=$(readlink "$fd" 2>/dev/null || true)
    case "$target" in
      *"(deleted)"*) size=$(stat -L -c %s "$fd" 2>/dev/null || echo 0)
                     store_bytes=$((store_bytes + size)) ;;
    esac
  done
  rss_mb=$((rss_kb / 1024))
  echo "$now,$rss_mb,$((store_bytes / 1048576))"
  [ "$rss_mb" -gt "$most" ] && most=$rss_mb
  # Warm-up: the first two minutes (the window's caches, the first chunks of the history).
  [ -z "$first" ] && [ "$now" -ge 120 ] && first=$rss_mb
  sleep "$sample"
done
echo "# resident memory: ${first:-?} MB after warm-up, ${rss_mb:-?} MB at the end, ${most} MB at most" \
     "(history budget: the setting historyMemoryMB, default 192 MB)"
