#!/usr/bin/env bash
# Installs the Debian bookworm packages QNav needs, when any is missing. Sourced by build.sh.
# Runs apt-get as root (or through sudo when available); says what to do otherwise.
QNAV_PACKAGES=(
  cmake ninja-build g++ pkg-config
  qt6-base-dev qt6-base-dev-tools qt6-charts-dev qt6-svg-dev libqt6opengl6-dev libgl-dev
  libbox2d-dev libeigen3-dev nlohmann-json3-dev libcli11-dev
  # LLVM's linker: a build links some sixty programs, each five times faster than with GNU ld
  lld
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  xvfb xauth xdotool fonts-dejavu-core
  # the sources of the German locale a test makes with localedef (the CLI writes the same bytes in it)
  locales
  # the installed files: man pages from --help, PNG icons, and the validators the install test runs
  help2man librsvg2-bin desktop-file-utils appstream
  # GNU parallel: scripts/sweep-parallel.sh and its test
  parallel
  # the GUI's translations: lupdate/lrelease (qt_add_translations) and Qt's own catalogues
  qt6-tools-dev qt6-l10n-tools qt6-translations-l10n
)

# qnav_missing_packages [EXTRA...]: the packages (QNav's and the extra ones a script needs) not installed.
qnav_missing_packages() {
  local missing=()
  for p in "${QNAV_PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  echo "${missing[@]}"
}

# qnav_install_deps [EXTRA...]: installs what qnav_missing_packages lists.
qnav_install_deps() {
  local missing
  missing=$(qnav_missing_packages "$@")
  [ -z "$missing" ] && return 0
  echo "qnav: installing Debian packages: $missing"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null; then sudo="sudo"; else
      echo "qnav: these packages are missing and I am not root: $missing" >&2
      echo "qnav: run as root, or: apt-get install $missing" >&2
      return 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq || return 1
  # shellcheck disable=SC2086
  $sudo apt-get install -y -qq --no-install-recommends $missing || return 1
}
