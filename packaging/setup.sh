#!/usr/bin/env bash
# Shared set-up for run.sh and test.sh: installs the Debian packages ContourLab
# needs (only the missing ones), then configures and builds in build/.
# Sourced, not run: expects ROOT to be set by the caller.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache git
  qt6-base-dev libqt6opengl6-dev libxkbcommon-dev libvulkan-dev libgl-dev qt6-svg-dev
  libqcustomplot-dev libqcustomplot2.1-qt6
  libvtk9-dev
  libeigen3-dev nlohmann-json3-dev libdxflib-dev libboost-math-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libnlopt-cxx-dev libopenmpi-dev openmpi-bin
  xvfb xauth poppler-utils
  desktop-file-utils appstream lintian dpkg-dev
  groff-base man-db shared-mime-info libglib2.0-bin
)

contourlab_install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "setup: all ${#PACKAGES[@]} Debian packages are present"
    return 0
  fi
  echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
      echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
      return 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

contourlab_build() {
  local build_dir="${BUILD_DIR:-$ROOT/build}"
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  local launcher=()
  if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  if [ ! -f "$build_dir/CMakeCache.txt" ]; then
    cmake -S "$ROOT" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCONTOURLAB_WERROR="${CONTOURLAB_WERROR:-ON}" "${launcher[@]}" ${CONTOURLAB_CMAKE_ARGS:-}
  fi
  cmake --build "$build_dir" -j "$jobs"
}

# For fuzzing and the sanitizer builds only (packaging/fuzz.sh, .ci/run): clang and
# libFuzzer are not needed for a normal build, so they are not in PACKAGES.
FUZZ_PACKAGES=(clang libfuzzer-14-dev)

contourlab_install_fuzz_packages() {
  local saved=("${PACKAGES[@]}")
  PACKAGES=("${FUZZ_PACKAGES[@]}")
  local rc=0
  contourlab_install_packages || rc=$?
  PACKAGES=("${saved[@]}")
  return $rc
}
