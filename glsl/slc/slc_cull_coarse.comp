// `tiled`, coarse culling (hierarchical culling): one invocation per (word of a class's VPLs, coarse
// tile, class × kind). A coarse tile is FrameUniforms::coarseTile² tiles of the class's sub-image; its
// region is the pyramid of the four side planes through the rectangle its tiles cover (no depth: nothing
// is decoded here). Each of the word's 32 VPLs that can reach the pyramid (slcVplInPyramid) sets its bit.
//   dispatch (⌈maskWords / SLC_TILED_GROUP⌉, coarse tiles, K² × 2) ─► coarseMasks[slcCoarseMaskOffset + word]
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"

#ifndef SLC_BOUND
#define SLC_BOUND 0
#endif

layout(local_size_x = SLC_TILED_GROUP) in;

void main() {
    uint word = gl_GlobalInvocationID.x;
    if (word >= slcFrame.coarseMaskWords) return;
    uint coarse = gl_WorkGroupID.y;
    int k = int(gl_WorkGroupID.z / 2u);
    uint kind = gl_WorkGroupID.z % 2u;
    if ((kind == SLC_KIND_DIFFUSE ? slcFrame.shadeDiffuse : slcFrame.shadeGlossy) == 0u) return;
    int interleave = slcFrame.interleave;
    ivec2 sub = ivec2(k % interleave, k / interleave);
    ivec2 coarseGrid = (slcFrame.tileGrid + slcFrame.coarseTile - 1) / slcFrame.coarseTile;
    // The rectangle of the coarse tile's tiles, by the tiles' own formula (so shared edges have the same
    // planes), clipped to the sub-image's tile grid.
    ivec2 firstTile = ivec2(int(coarse) % coarseGrid.x, int(coarse) / coarseGrid.x) * slcFrame.coarseTile;
    ivec2 lastTile = min(firstTile + slcFrame.coarseTile, slcFrame.tileGrid) - 1;
    ivec2 first = firstTile * slcFrame.tile * interleave + sub;
    ivec2 last = ((lastTile + 1) * slcFrame.tile - 1) * interleave + sub + 1;
    SlcRegion pyramid = slcMakeRegion(slcFrame.inverseProj, vec2(first) / vec2(slcSize) * 2.0 - 1.0,
                                      vec2(last) / vec2(slcSize) * 2.0 - 1.0, 1.0, 1.0);
    SlcClassRange range = classRanges[k];
    uint base = (kind == SLC_KIND_GLOSSY ? slcFrame.glossyBase : 0u) + range.first;
    uint live = kind == SLC_KIND_GLOSSY ? range.liveGlossy : range.liveDiffuse;
    uint bits = 0u;
    for (uint i = word * 32u; i < min(live, word * 32u + 32u); ++i)
        if (slcVplInPyramid(vpls[base + i], slcFrame.view, SLC_BOUND, pyramid)) bits |= 1u << (i % 32u);
    coarseMasks[slcCoarseMaskOffset(uint(k), coarse, uint(coarseGrid.x * coarseGrid.y), kind,
                                    slcFrame.coarseMaskWords) + word] = bits;
}
