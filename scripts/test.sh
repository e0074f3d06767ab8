#!/usr/bin/env bash
# The test command: installs what it needs, builds, and runs every test with CTest.
# Widget tests use Qt's offscreen platform, so no display is needed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
build_dir="${QNAV_BUILD_DIR:-$root/build}"
export QT_QPA_PLATFORM="${QT_QPA_PLATFORM:-offscreen}"
cd "$build_dir"
ctest --output-on-failure -j 2 --timeout 600 "$@"
