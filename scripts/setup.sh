#!/usr/bin/env bash
# Installs the Debian 12 packages SLC needs (only the missing ones, showing each install), then configures
# and builds (Release, Ninja) into build/. Sourced by run.sh and test.sh; safe to run again.
set -euo pipefail

SLC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SLC_BUILD_DIR="${SLC_BUILD_DIR:-$SLC_ROOT/build}"

SLC_PACKAGES=(
  cmake ninja-build g++ pkg-config python3
  libglm-dev libgl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev
  libglfw3-dev libopenexr-dev libtinygltf-dev libstb-dev nlohmann-json3-dev libimgui-dev
  libgtest-dev libbenchmark-dev glslang-tools xvfb xauth libepoxy-dev libglew-dev
  clang libclang-rt-14-dev python3-matplotlib python3-venv
)

slc_missing_packages() {
  local missing=()
  for p in "${SLC_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  echo "${missing[@]:-}"
}

slc_install_packages() {
  local missing
  missing="$(slc_missing_packages)"
  if [ -z "$missing" ]; then
    echo "setup: all Debian packages present"
    return 0
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: these Debian packages are missing: $missing" >&2
    echo "setup: run as root (or: sudo apt-get install $missing), then run this script again" >&2
    exit 1
  fi
  echo "setup: installing Debian packages: $missing"
  export DEBIAN_FRONTEND=noninteractive
  # A fresh machine may have no package lists yet.
  apt-get update
  # shellcheck disable=SC2086
  apt-get install -y --no-install-recommends $missing
}

slc_build() {
  echo "setup: configuring and building in $SLC_BUILD_DIR (Release, Ninja)"
  cmake -S "$SLC_ROOT" -B "$SLC_BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
  cmake --build "$SLC_BUILD_DIR" --parallel
}

# Only the named targets (scripts/bench.sh: slc_bench and what it links).
slc_build_targets() {
  echo "setup: configuring and building $* in $SLC_BUILD_DIR (Release, Ninja)"
  cmake -S "$SLC_ROOT" -B "$SLC_BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$SLC_BUILD_DIR" --parallel --target "$@"
}
