#!/usr/bin/env bash
# Installs what is missing, builds, and renders the default built-in scene (room) headless.
set -euo pipefail
source "$(dirname "$0")/scripts/setup.sh"
slc_install_packages
slc_build
out="$SLC_ROOT/out"
mkdir -p "$out"
"$SLC_BUILD_DIR/samples/slc_render" --out "$out/room.exr" --png "$out/room.png" --stats "$out/room.json" "$@"
echo "run: image (linear EXR): $out/room.exr"
echo "run: image (PNG):        $out/room.png"
echo "run: stats (JSON):       $out/room.json"
