#!/usr/bin/env bash
# The Debian package for real (issue 16 item 4): builds it with cpack, runs lintian
# (errors fail; warnings are printed), installs it with apt-get on this machine,
# checks the installed programs, man pages, completion and desktop files from /usr,
# opens installed presets in the installed GUI under xvfb-run, then removes the
# package again. Needs root (apt-get) and a configured, built BUILD_DIR.
#   packaging/check_deb.sh [BUILD_DIR]      (default: build)
# Run by `.ci/run` stage "release" (CI_STAGES="test release").
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="$(cd "${1:-$ROOT/build}" && pwd)"
[ "$(id -u)" -eq 0 ] || { echo "check_deb: needs root for apt-get install" >&2; exit 2; }
say() { echo "check_deb: $*"; }

cd "$BUILD_DIR"
rm -f contourlab_*.deb
cpack -G DEB >/dev/null
deb="$(ls contourlab_*.deb)"
say "built $deb ($(du -k "$deb" | cut -f1) KiB)"
dpkg-deb --field "$deb" Package Version Depends | sed 's/^/check_deb:   /'

# lintian: no errors. Warnings and infos are shown for the record.
set +e
lintian --tag-display-limit 0 --display-info "$deb" > lintian.txt 2>&1
set -e
cat lintian.txt
if grep -q '^E: ' lintian.txt; then
  say "lintian reports errors"
  exit 1
fi
say "lintian: $(grep -c '^E: ' lintian.txt) errors, $(grep -c '^W: ' lintian.txt) warnings, $(grep -c '^I: ' lintian.txt) infos"

if dpkg-query -W -f='${Status}' contourlab 2>/dev/null | grep -q "install ok installed"; then
  say "contourlab is already installed on this machine; not touching it"
  exit 2
fi
cleanup() { DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq contourlab >/dev/null 2>&1 || true; }
trap cleanup EXIT
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "./$deb" >/dev/null
say "installed with apt-get"

tmp="$(mktemp -d)"
cd "$tmp"  # nothing of the build tree in sight
/usr/bin/contourlab-cli --version
/usr/bin/contourlab-cli run /usr/share/contourlab/scenarios/default.json --out "$tmp/run" --quiet
test -s "$tmp/run/metrics.json"
man -w contourlab-cli >/dev/null && man -w contourlab >/dev/null
test "$(MANWIDTH=80 man --warnings contourlab-cli 2>&1 >/dev/null | wc -c)" -eq 0
bash -c 'source /usr/share/bash-completion/completions/contourlab-cli && complete -p contourlab-cli' >/dev/null
desktop-file-validate /usr/share/applications/contourlab.desktop
appstreamcli validate --no-net /usr/share/metainfo/io.github.contourlab.metainfo.xml >/dev/null
# dpkg's trigger ran update-mime-database: the types are in the system database.
grep -q '^application/x-contourlab-scenario$' /usr/share/mime/types
for preset in default.json seed001_table2_pid.json papers/seed001_table5_circle_ccc.json ballbar/backlash_x.json examples/pocket.ngc; do
  xvfb-run -a -s "-screen 0 1600x1000x24" /usr/bin/contourlab "/usr/share/contourlab/scenarios/$preset" \
    --screenshot "$tmp/shot.png" --size 1024x700
  test "$(stat -c %s "$tmp/shot.png")" -gt 30000
  say "GUI opened /usr/share/contourlab/scenarios/$preset ($(stat -c %s "$tmp/shot.png") bytes)"
  cp "$tmp/shot.png" "$BUILD_DIR/deb-shot-$(basename "$preset").png"
done
cd /
rm -rf "$tmp"
cleanup
trap - EXIT
dpkg-query -W -f='${Status}' contourlab 2>/dev/null | grep -q "install ok installed" && { say "remove failed"; exit 1; }
say "removed again; ok"
