#!/usr/bin/env bash
# Looking at the window as a user sees it (not a test): starts a real X server (Xvfb) of the
# size asked for with a window manager (openbox), so that frames, dialogs and placement are real,
# and leaves it running for xdotool and screen captures. Installs what it needs (openbox,
# ImageMagick's import) like the other scripts. Settings and data live in a temporary HOME.
#
#   scripts/gui-look.sh start 1024x768 [DISPLAY_NUMBER]   # prints the DISPLAY and the HOME to use
#   scripts/gui-look.sh shot FILE.png [DISPLAY_NUMBER]     # the whole screen as PNG
#   scripts/gui-look.sh stop [DISPLAY_NUMBER]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
command="${1:?start, shot or stop}"
case "$command" in
  start)
    size="${2:-1024x768}"
    number="${3:-77}"
    qnav_install_deps openbox imagemagick
    state="/tmp/qnav-gui-look-$number"
    mkdir -p "$state/home"
    Xvfb ":$number" -screen 0 "${size}x24" -nolisten tcp >"$state/xvfb.log" 2>&1 &
    echo $! >"$state/xvfb.pid"
    for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$number" ] && break; sleep 0.1; done
    DISPLAY=":$number" HOME="$state/home" openbox >"$state/openbox.log" 2>&1 &
    echo $! >"$state/openbox.pid"
    sleep 1
    echo "DISPLAY=:$number HOME=$state/home"
    ;;
  shot)
    file="${2:?FILE.png}"
    number="${3:-77}"
    DISPLAY=":$number" import -window root "$file"
    echo "$file"
    ;;
  stop)
    number="${2:-77}"
    state="/tmp/qnav-gui-look-$number"
    for pid in openbox xvfb; do
      [ -f "$state/$pid.pid" ] && kill "$(cat "$state/$pid.pid")" 2>/dev/null || true
    done
    rm -rf "$state"
    ;;
  *) echo "gui-look.sh: start, shot or stop" >&2; exit 2 ;;
esac
