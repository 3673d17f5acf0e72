#!/usr/bin/env bash
# Renders every .gltf/.glb under a folder with slc_render, each in a 4 GiB address space and a time limit,
# and prints one tab-separated line a file: exit status, seconds, the file, the first line of its error.
# Exit 0 when no file crashed (status >= 128), hung (the limit) or ran out of memory; a refusal by name
# (status 1 or 2) is an answer, not a failure.
#   scripts/gltf_sweep.sh DIR [slc_render flags...]     e.g. scripts/gltf_sweep.sh ../shared/scenes --visibility off
# Environment: SLC_RENDER (the binary, default build/samples/slc_render), SWEEP_TIMEOUT (seconds a file, 300),
# SWEEP_MEMORY_KIB (address space, 4194304).
set -u
dir=${1:?usage: gltf_sweep.sh DIR [slc_render flags...]}
shift
render=${SLC_RENDER:-build/samples/slc_render}
limit=${SWEEP_TIMEOUT:-300}
memory=${SWEEP_MEMORY_KIB:-4194304}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
failed=0
while IFS= read -r -d '' file; do
    start=$(date +%s.%N)
    (ulimit -v "$memory" && exec timeout -k 10 "$limit" "$render" --scene "$file" --size 160x90 --out "$out/f.exr" "$@") \
        >"$out/log" 2>&1
    rc=$?
    seconds=$(echo "$(date +%s.%N) - $start" | bc)
    message=$(grep -m1 -iE 'error|what\(\)|bad_alloc|terminate' "$out/log" | cut -c1-200)
    printf '%d\t%.1f\t%s\t%s\n' "$rc" "$seconds" "$file" "$message"
    if [ "$rc" -ge 124 ] || grep -qiE 'bad_alloc|out of memory' "$out/log"; then failed=1; fi
done < <(find "$dir" \( -name '*.gltf' -o -name '*.glb' \) -print0 | sort -z)
exit $failed
