#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole CTest suite; exits non-zero on any failure.
# CPU tests: ctest -E GLTest; GL tests (EGL on Mesa llvmpipe): ctest -R GLTest.
set -euo pipefail
source "$(dirname "$0")/scripts/setup.sh"
slc_install_packages
slc_build
cd "$SLC_BUILD_DIR"
ctest --output-on-failure --timeout 1200 -j "${SLC_TEST_JOBS:-2}" "$@"
