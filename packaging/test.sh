#!/usr/bin/env bash
# The same set-up as run.sh, then every test: core, CLI golden files, widgets
# under QT_QPA_PLATFORM=offscreen, GL/VTK under xvfb-run (ctest labels decide
# which tests need a display; see tests/CMakeLists.txt).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/packaging/setup.sh"
contourlab_install_packages
contourlab_build
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
cd "$BUILD_DIR"
jobs=$(nproc 2>/dev/null || echo 2)
export QT_QPA_PLATFORM=offscreen
status=0
# Everything that needs no display.
ctest --output-on-failure -j "$jobs" -LE display || status=1
# Tests that need a real X server (OpenGL / VTK, full-window screenshots).
if ctest -N -L display | grep -q "Total Tests: [1-9]"; then
  env -u QT_QPA_PLATFORM xvfb-run -a -s "-screen 0 1600x1000x24" \
    ctest --output-on-failure -L display || status=1
fi
exit $status
