// `tiled`, bounds: one invocation per live VPL of one kind (its class k = z, its index in the class = x).
// It decodes the VPL once and writes the bound the tile tests use, in view space (slcMakeCullBound: the
// tested bound's centre, axis and semi-axes with margin and slack, its slope and depth boxes, the tangent
// plane), to the same index as its record, so that the coarse and cull passes neither decode nor transform.
//   dispatch (⌈most class slots / SLC_TILED_GROUP⌉, 1, K²) ─► cullBounds[class first + i]
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"

#ifndef SLC_BOUND
#define SLC_BOUND 0
#endif

layout(local_size_x = SLC_TILED_GROUP) in;

uniform uint kind;  // SLC_KIND_*

void main() {
    SlcClassRange range = classRanges[gl_GlobalInvocationID.z];
    uint i = gl_GlobalInvocationID.x;
    if (i >= (kind == SLC_KIND_GLOSSY ? range.liveGlossy : range.liveDiffuse)) return;
    cullBounds[range.first + i] = slcMakeCullBound(slcLoadVpl(kind, range.first + i), slcFrame.view, SLC_BOUND);
}
