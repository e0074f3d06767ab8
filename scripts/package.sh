#!/usr/bin/env bash
# Builds the Debian package of QNav with CPack (cmake/QNavPackaging.cmake) into build-package/,
# dependencies computed from the binaries by dpkg-shlibdeps, then lists lintian's findings.
# Install it with: apt-get install ./build-package/qnav_*.deb. Arguments go to CMake.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
# dpkg-shlibdeps (dpkg-dev) computes the dependencies; lintian checks the result.
qnav_install_deps dpkg-dev file lintian
export QNAV_BUILD_DIR="${QNAV_BUILD_DIR:-$root/build-package}"
# A release build without the tests and benchmarks: only what the package holds.
QNAV_BUILD_TYPE=Release "$root/scripts/build.sh" -DQNAV_BUILD_TESTS=OFF -DQNAV_BUILD_BENCHMARKS=OFF "$@"
cd "$QNAV_BUILD_DIR"
cpack -G DEB
deb="$(ls -t "$QNAV_BUILD_DIR"/qnav_*.deb | head -1)"
echo "package: $deb"
dpkg-deb --field "$deb" Package Version Architecture Depends
echo "lintian:"
lintian --tag-display-limit 0 "$deb" || true
