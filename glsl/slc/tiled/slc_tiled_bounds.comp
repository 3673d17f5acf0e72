// `tiled`, bounds: one invocation per live VPL of one kind in one window of VPL words (its list owner = z,
// its index in the window = x). It decodes the VPL once and writes the bound the tile tests use, in view space
// (slcMakeCullBound: the tested bound's centre, axis and semi-axes with margin and slack, its slope and
// depth boxes, the tangent plane), so that the coarse and cull passes neither decode nor transform.
//   dispatch (⌈windowWords · 32 / SLC_TILED_GROUP⌉, 1, owners) ─► cullBounds[slcWindowBoundIndex(owner, i, ...)]
#include "common/slc_shared.glsl"
#include "slc/tiled/slc_tiled_layout.glsl"
#define SLC_USES_VPLS
#define SLC_USES_CLASS_RANGES
#define SLC_USES_CULL_BOUNDS
#include "slc/slc_buffers.glsl"

#ifndef SLC_BOUND
#define SLC_BOUND 0
#endif

layout(local_size_x = SLC_TILED_GROUP) in;

uniform uint kind;          // SLC_KIND_*
uniform uint windowFirst;   // first word of the owner's VPL bits in this window
uniform uint windowWords;   // words in this window

void main() {
    uint owner = gl_GlobalInvocationID.z;
    SlcClassRange range = classRanges[slcListOwnerClass(kind, int(owner), slcFrame.interleave, slcFrame.glossyInterleave)];
    uint i = windowFirst * 32u + gl_GlobalInvocationID.x;
    if (gl_GlobalInvocationID.x >= windowWords * 32u || i >= range.live[kind])
        return;
    cullBounds[slcWindowBoundIndex(owner, i, windowFirst, windowWords)] =
        slcMakeCullBound(slcLoadVpl(kind, range.first[kind] + i), slcFrame.view, SLC_BOUND);
}
