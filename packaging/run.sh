#!/usr/bin/env bash
# One command from a fresh Debian 12 clone to a running ContourLab: installs what
# is missing, builds in build/, starts the app on the default scenario.
# Extra arguments go to the program (e.g. another scenario file).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/packaging/setup.sh"
contourlab_install_packages
contourlab_build
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
SCENARIO="$ROOT/resources/scenarios/default.json"
have_display() { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ] || [ "${QT_QPA_PLATFORM:-}" = offscreen ]; }
if [ -x "$BUILD_DIR/app/gui/contourlab" ] && ! have_display; then
  echo "run.sh: no display (DISPLAY/WAYLAND_DISPLAY unset): running the scenario with contourlab-cli instead;" >&2
  echo "        for the GUI without a screen: xvfb-run -a $BUILD_DIR/app/gui/contourlab SCENARIO --screenshot shot.png" >&2
fi
if [ -x "$BUILD_DIR/app/gui/contourlab" ] && have_display; then
  if [ $# -gt 0 ]; then exec "$BUILD_DIR/app/gui/contourlab" "$@"; fi
  exec "$BUILD_DIR/app/gui/contourlab" "$SCENARIO"
fi
OUT="${CONTOURLAB_OUT:-$BUILD_DIR/run-default}"
if [ $# -gt 0 ]; then SCENARIO="$1"; fi
exec "$BUILD_DIR/app/cli/contourlab-cli" run "$SCENARIO" --out "$OUT"
