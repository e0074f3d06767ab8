#!/usr/bin/env bash
# An install as a package would make it: `cmake --install` into a staging folder with DESTDIR and
# the prefix /usr, then the installed programs run from there (they find the installed mazes in
# ../share/qnav beside themselves), and the menu entry and AppStream metadata pass Debian's
# validators. Usage: staged-install-test.sh BUILD_DIR
set -euo pipefail
build="$1"
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT
DESTDIR="$stage" cmake --install "$build" --prefix /usr >/dev/null
usr="$stage/usr"
fail() { echo "FAIL: $*" >&2; exit 1; }

for f in bin/qnav bin/qnav-cli share/qnav/mazes/spiral.json \
         share/applications/io.github.qnav.QNav.desktop \
         share/metainfo/io.github.qnav.QNav.metainfo.xml \
         share/icons/hicolor/scalable/apps/io.github.qnav.QNav.svg \
         share/icons/hicolor/48x48/apps/io.github.qnav.QNav.png \
         share/icons/hicolor/256x256/apps/io.github.qnav.QNav.png \
         share/man/man1/qnav.1.gz share/man/man1/qnav-cli.1.gz share/doc/qnav/copyright; do
  [ -s "$usr/$f" ] || fail "not installed: /usr/$f"
done

# The installed CLI, from a folder with no maze in it, takes the bundled spiral by name.
work="$stage/work"
mkdir -p "$work"
(cd "$work" && "$usr/bin/qnav-cli" run --maze spiral --seed 3 --steps 50 --out run >/dev/null) ||
  fail "installed qnav-cli run --maze spiral"
[ "$(head -c 13 "$work/run/steps.csv")" = "episode,step," ] || fail "steps.csv of the installed run"
"$usr/bin/qnav-cli" --version | grep -q "^qnav-cli [0-9]" || fail "qnav-cli --version"

# The installed GUI opens the bundled spiral with no argument and saves a screenshot.
QT_QPA_PLATFORM=offscreen HOME="$stage/home" XDG_CONFIG_HOME="$stage/home/.config" \
  "$usr/bin/qnav" --decisions 20 --screenshot "$work/shot.png" >/dev/null 2>&1 ||
  fail "installed qnav --screenshot"
[ "$(head -c 8 "$work/shot.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] ||
  fail "the installed GUI's screenshot is no PNG"
QT_QPA_PLATFORM=offscreen "$usr/bin/qnav" --version | grep -q "[0-9]" || fail "qnav --version"

desktop-file-validate "$usr/share/applications/io.github.qnav.QNav.desktop" ||
  fail "desktop-file-validate"
appstreamcli validate --no-net --pedantic "$usr/share/metainfo/io.github.qnav.QNav.metainfo.xml" ||
  fail "appstreamcli validate"
zcat "$usr/share/man/man1/qnav-cli.1.gz" | grep -q "^\.SH" || fail "the man page of qnav-cli"
echo "staged install: ok"
