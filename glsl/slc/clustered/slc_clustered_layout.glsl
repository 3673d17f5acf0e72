// `clustered`'s own layout: clusters of T × T sub-image pixels × log depth slices.
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>.
#ifndef SLC_CLUSTERED_LAYOUT_GLSL
#define SLC_CLUSTERED_LAYOUT_GLSL

#include "common/slc_shared.glsl"

// `clustered`: clusters are T × T sub-image pixels × SLC_CLUSTER_SLICES log depth slices.
const int SLC_CLUSTER_SLICES = 32;
// A cluster of `clustered`: (class k, tile of its sub-image, slice) in a class-major, then row-major order.
SLC_FN uint slcClusterId(int k, ivec2 tile, ivec2 tileGrid, int slice, int slices) {
    return ((uint(k) * uint(tileGrid.y) + uint(tile.y)) * uint(tileGrid.x) + uint(tile.x)) * uint(slices) + uint(slice);
}

// `clustered` depth slices: `slices` slices spaced logarithmically from view depth `nearDepth`, with
// scale = slices / log(far / near); depths outside clamp to the first or last slice.
SLC_FN int slcDepthSlice(float d, float nearDepth, float scale, int slices) {
    return clamp(int(floor(log(max(d, nearDepth) / nearDepth) * scale)), 0, slices - 1);
}

#endif  // SLC_CLUSTERED_LAYOUT_GLSL
