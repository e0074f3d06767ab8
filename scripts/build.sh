#!/usr/bin/env bash
# Installs what is missing, configures and builds QNav with Ninja into build/ (or $QNAV_BUILD_DIR).
# Two cores: -j2 unless QNAV_JOBS says otherwise. Further arguments go to CMake.
#
#   scripts/build.sh --sanitize address,undefined   # ASan + UBSan, in build-sanitize-address-undefined/
#   scripts/build.sh --sanitize thread              # TSan, in build-sanitize-thread/
#
# A sanitizer build has a folder of its own (unless $QNAV_BUILD_DIR names one); every report
# stops the program, so a test with one fails. scripts/test.sh takes the same option.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
qnav_install_deps

sanitize=""
cmake_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) sanitize="${2:?--sanitize needs a list, e.g. address,undefined}"; shift 2 ;;
    --sanitize=*) sanitize="${1#--sanitize=}"; shift ;;
    *) cmake_args+=("$1"); shift ;;
  esac
done

default_dir="$root/build"
if [ -n "$sanitize" ]; then
  default_dir="$root/build-sanitize-${sanitize//,/-}"
  # The benchmarks measure speed; under a sanitizer they only cost build time.
  cmake_args+=("-DQNAV_SANITIZE=$sanitize" "-DQNAV_BUILD_BENCHMARKS=OFF")
fi
build_dir="${QNAV_BUILD_DIR:-$default_dir}"
build_type="${QNAV_BUILD_TYPE:-RelWithDebInfo}"
jobs="${QNAV_JOBS:-2}"
launcher=()
command -v ccache >/dev/null && launcher=("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "${launcher[@]}" \
    "${cmake_args[@]}"
elif [ ${#cmake_args[@]} -gt 0 ]; then
  cmake "$build_dir" "${cmake_args[@]}"
fi
cmake --build "$build_dir" -j "$jobs"
