#!/usr/bin/env bash
# The render set: room and caustic through every method and bound (and the paths that share their images:
# flat culling, HalfZ lists, pixel tests, glossy receivers with both roulettes), each frame's final EXR,
# indirect EXR and per-pixel counters. A refactoring must leave every line of the listing unchanged:
#   scripts/render_set.sh BUILD_DIR OUT_DIR    → OUT_DIR/render_set.sha256 (one line per image or counter set)
# Compare two commits with: diff A/render_set.sha256 B/render_set.sha256
set -euo pipefail
build="$1"
out="$2"
render="$build/samples/slc_render"
mkdir -p "$out"
: > "$out/render_set.sha256"
common=(--size 160x90 --vpls 4096 --counters --visibility off)
configs=(
  "reference|--method reference"
  "nocull|--method nocull"
  "tiled-ellipsoid|--method tiled --bound ellipsoid"
  "tiled-sphere|--method tiled --bound sphere"
  "tiled-tight-sphere|--method tiled --bound tight-sphere"
  "tiled-flat|--method tiled --cull flat"
  "tiled-halfz-pixel-tests|--method tiled --tile-lists halfz --pixel-tests on"
  "splat-ellipsoid|--method splat --bound ellipsoid"
  "splat-sphere|--method splat --bound sphere"
  "clustered-ellipsoid|--method clustered --bound ellipsoid"
  "clustered-tight-sphere|--method clustered --bound tight-sphere"
  "tiled-glossy-receivers|--method tiled --glossy-receivers on"
  "tiled-receiver-roulette|--method tiled --glossy-receivers on --receiver-roulette on"
)
for scene in room caustic; do
  for entry in "${configs[@]}"; do
    name="${entry%%|*}"
    read -r -a flags <<< "${entry#*|}"
    base="$out/$scene-$name"
    "$render" --scene "$scene" "${common[@]}" "${flags[@]}" --out "$base.exr" --indirect "$base-indirect.exr" \
        --stats "$base.json" > "$base.log" 2>&1 || { echo "render_set: $scene $name failed (see $base.log)" >&2; exit 1; }
    # The counters and VPL counts of the stats; the timings differ from run to run.
    python3 - "$base.json" > "$base.counters" <<'PY'
import json, sys
stats = json.load(open(sys.argv[1]))
print(json.dumps({k: stats[k] for k in sorted(stats) if k in ("counters", "vpls", "diffuse_vpls", "glossy_vpls", "range_scale")}, sort_keys=True))
PY
    (cd "$out" && sha256sum "$scene-$name.exr" "$scene-$name-indirect.exr" "$scene-$name.counters") >> "$out/render_set.sha256"
  done
done
echo "render_set: $(wc -l < "$out/render_set.sha256") files hashed in $out/render_set.sha256"
