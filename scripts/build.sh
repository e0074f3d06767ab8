#!/usr/bin/env bash
# Installs what is missing, configures and builds QNav with Ninja into build/ (or $QNAV_BUILD_DIR).
# Two cores: -j2 unless QNAV_JOBS says otherwise.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
qnav_install_deps

build_dir="${QNAV_BUILD_DIR:-$root/build}"
build_type="${QNAV_BUILD_TYPE:-RelWithDebInfo}"
jobs="${QNAV_JOBS:-2}"
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "$@"
elif [ $# -gt 0 ]; then
  cmake "$build_dir" "$@"
fi
cmake --build "$build_dir" -j "$jobs"
