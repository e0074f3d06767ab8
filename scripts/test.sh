#!/usr/bin/env bash
# The test command: installs what it needs, builds, and runs every test with CTest (the fuzz
# targets' corpus regression included: the tests labelled "fuzz"). Widget tests use Qt's
# offscreen platform, so no display is needed. Other arguments go to CTest.
#
#   scripts/test.sh                                  # the default build
#   scripts/test.sh --sanitize address,undefined     # the whole suite under ASan + UBSan
#   scripts/test.sh --sanitize thread -R 'Batch|controller'   # TSan on the threaded parts
#   scripts/test.sh -L slow                          # the opt-in long tests (runs of 10^7 steps)
#
# The tests labelled "slow" take minutes each and are left out unless a label is asked for.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_args=()
ctest_args=()
build_dir="${QNAV_BUILD_DIR:-$root/build}"
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize)
      build_args+=(--sanitize "$2")
      build_dir="${QNAV_BUILD_DIR:-$root/build-sanitize-${2//,/-}}"
      shift 2 ;;
    *) ctest_args+=("$1"); shift ;;
  esac
done
"$root/scripts/build.sh" "${build_args[@]}"
export QT_QPA_PLATFORM="${QT_QPA_PLATFORM:-offscreen}"
# Sanitizer reports fail the test that has one; leak checking stays on (ASan's default).
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"
cd "$build_dir"
label_args=(-LE slow)
for arg in "${ctest_args[@]}"; do
  case "$arg" in -L|-L*|--label-regex*) label_args=() ;; esac
done
ctest --output-on-failure -j 2 --timeout 1200 "${label_args[@]}" "${ctest_args[@]}"
