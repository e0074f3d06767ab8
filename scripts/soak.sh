#!/usr/bin/env bash
# Soak benchmark (not a test): QNav's window runs the spiral as fast as it can for MINUTES
# (default 30) and its resident memory is sampled every SAMPLE seconds (default 10), with the size
# of the history's step store on disk (the file the old steps go to, see
# core/common/MappedChunkStore.h). Prints CSV: seconds,rss_mb,heap_mb,store_mb (heap_mb: the
# anonymous part of the resident memory, RssAnon: what the program allocated, without the
# store's resident window); a summary line at the end (the first sample after warm-up, the last,
# the most, and the growth after warm-up in MB a minute). The settings, the cache and the store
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
budget_mb=160  # MainWindow::kDefaultHistoryMemoryMB
first_at=""
# Offscreen: no display needed, the window still lays out and paints every frame.
HOME="$home" XDG_CONFIG_HOME="$home/.config" XDG_CACHE_HOME="$home/.cache" \
  XDG_DATA_HOME="$home/.local/share" QT_QPA_PLATFORM=offscreen \
  "$qnav" "$root/mazes/spiral.json" --speed max --set episodes=1000000 \
  --run-seconds "$((seconds + 60))" >"$home/qnav.log" 2>&1 &
pid=$!
echo "seconds,rss_mb,heap_mb,store_mb"
start=$(date +%s)
most=0
first=""
while kill -0 "$pid" 2>/dev/null; do
  now=$(($(date +%s) - start))
  [ "$now" -gt "$seconds" ] && break
  rss_kb=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || echo 0)
  heap_kb=$(awk '/^RssAnon:/ {print $2}' "/proc/$pid/status" 2>/dev/null || echo 0)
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
  store_mb=$((store_bytes / 1048576))
  echo "$now,$rss_mb,$((heap_kb / 1024)),$store_mb"
  [ "$rss_mb" -gt "$most" ] && most=$rss_mb
  # Warm-up: at least two minutes (the window's caches), and until the store holds more than the
  # history's resident window (160 MB by default), so that the window is full.
  if [ -z "$first" ] && [ "$now" -ge 120 ] && [ "$store_mb" -gt "$budget_mb" ]; then
    first=$rss_mb
    first_at=$now
  fi
  sleep "$sample"
done
growth="?"
if [ -n "$first" ] && [ "$now" -gt "$first_at" ]; then
  growth=$(awk -v a="$first" -v b="$rss_mb" -v s="$((now - first_at))" 'BEGIN {printf "%.2f", (b - a) * 60 / s}')
fi
echo "# resident memory: ${first:-?} MB after warm-up (${first_at:-?} s), ${rss_mb:-?} MB at the end," \
     "${most} MB at most, ${growth} MB a minute after warm-up" \
     "(history budget: the setting historyMemoryMB, default ${budget_mb} MB)"
