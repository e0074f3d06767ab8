#!/usr/bin/env bash
# Benchmarks (not part of the tests): decisions per second and Box2D overhead ratio, GUI frame
# and chart refresh times. Repetitions give medians; the machine is noisy.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
bin="${QNAV_BUILD_DIR:-$root/build}/bin"
"$bin/qnav-bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
if [ -x "$bin/qnav-gui-bench" ]; then
  QT_QPA_PLATFORM=offscreen "$bin/qnav-gui-bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
fi
