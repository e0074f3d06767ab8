#!/usr/bin/env bash
# Checks that every C++ file of the repository is as clang-format (.clang-format) writes it;
# prints the files that are not and exits 1. .ci/run calls it before the tests.
#
#   scripts/check-format.sh          # check
#   scripts/check-format.sh --fix    # rewrite the files that differ
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
qnav_install_deps clang-format
cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
unformatted=()
for file in "${files[@]}"; do
  clang-format --dry-run --Werror "$file" >/dev/null 2>&1 || unformatted+=("$file")
done
if [ ${#unformatted[@]} -gt 0 ]; then
  echo "qnav: not as clang-format writes them (scripts/check-format.sh --fix rewrites them):" >&2
  printf '  %s\n' "${unformatted[@]}" >&2
  exit 1
fi
echo "qnav: all ${#files[@]} C++ files are clang-formatted"
