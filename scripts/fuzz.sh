#!/usr/bin/env bash
# The longer fuzz run: builds the fuzz targets of tests/fuzz with clang's libFuzzer, ASan and UBSan
# (in build-fuzz/, or $QNAV_BUILD_DIR) and runs each for SECONDS (default 300), seeded with its
# corpus in the repository (and the bundled mazes for the maze reader). New inputs go to
# build-fuzz/fuzz-corpus/NAME, crashes to build-fuzz/fuzz-artifacts/NAME; keep a crash's input
# in tests/fuzz/regressions/NAME/ once it is fixed, so that the regression test replays it.
#
#   scripts/fuzz.sh                    # every target, 300 s each
#   scripts/fuzz.sh 60 maze_json aria_map
#   QNAV_BUILD_DIR=build-asan scripts/fuzz.sh     # a build configured with -DQNAV_FUZZ=ON already
#   QNAV_FUZZ_RUNS=10000000 scripts/fuzz.sh 1800  # the issue's bar: 10^7 executions or 30 minutes
#
# Prints each target's executions; exit 1 when one found a crash, a leak or a timeout.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-300}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] &&
  targets=(maze_json micromouse_text maz_binary aria_map config_json experiment_file qtable_csv qtable_json)
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
# clang's libFuzzer and sanitizer runtimes: only this script needs them, not the tests.
qnav_install_deps clang-14 libclang-rt-14-dev
build_dir="${QNAV_BUILD_DIR:-$root/build-fuzz}"
if [ ! -f "$build_dir/build.ninja" ]; then
  launcher=()
  command -v ccache >/dev/null && launcher=("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 "${launcher[@]}" \
    -DQNAV_FUZZ=ON -DQNAV_SANITIZE=address,undefined \
    -DQNAV_BUILD_GUI=OFF -DQNAV_BUILD_BENCHMARKS=OFF
fi
# QNAV_FUZZ_SKIP_BUILD=1: the targets are built already (several runs of this script at once).
[ -n "${QNAV_FUZZ_SKIP_BUILD:-}" ] ||
  cmake --build "$build_dir" -j "${QNAV_JOBS:-2}" --target "${targets[@]/#/fuzz_}"

export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=0
for name in "${targets[@]}"; do
  work="$build_dir/fuzz-corpus/$name"
  artifacts="$build_dir/fuzz-artifacts/$name/"
  mkdir -p "$work" "$artifacts"
  seeds=("$root/tests/fuzz/corpus/$name")
  [ -d "$root/tests/fuzz/regressions/$name" ] && seeds+=("$root/tests/fuzz/regressions/$name")
  [ "$name" = maze_json ] && seeds+=("$root/mazes")
  log="$build_dir/fuzz-artifacts/$name.log"
  # -timeout: one input taking 10 s is a finding; -rss_limit_mb: so is one needing 2 GB.
  runs_limit=()
  [ -n "${QNAV_FUZZ_RUNS:-}" ] && runs_limit=("-runs=$QNAV_FUZZ_RUNS")
  if "$build_dir/bin/fuzz_$name" -max_total_time="$seconds" "${runs_limit[@]}" -timeout=10 -rss_limit_mb=2048 \
       -print_final_stats=1 -artifact_prefix="$artifacts" "$work" "${seeds[@]}" >"$log" 2>&1; then
    status=ok
  else
    status=FAILED
    failed=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  took=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o 'in [0-9]*' | grep -o '[0-9]*' || echo "$seconds")
  echo "fuzz_$name: $status, $runs executions in ${took} s (log: $log)"
done
exit "$failed"
