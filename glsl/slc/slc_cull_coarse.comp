// `tiled`, coarse culling (hierarchical culling): one invocation per (word of a class's VPLs, coarse
// tile, class × kind). A coarse tile is FrameUniforms::coarseTile² tiles of the class's sub-image; its
// region is the pyramid of the four side planes around its tiles' receivers (the union of their slots'
// slopes, widened as each tile's own region is, so it holds them). Each of the word's 32 VPLs that can
// reach the pyramid (slcVplInPyramid) sets its bit; with a receiver behind the eye, every VPL does.
//   dispatch (⌈maskWords / SLC_TILED_GROUP⌉, coarse tiles, K² × 2) ─► coarseMasks[slcCoarseMaskOffset + word]
#include "common/slc_shared.glsl"
#include "slc/slc_tiled_slots.glsl"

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
    ivec2 grid = slcFrame.tileGrid;
    int tiles = grid.x * grid.y;
    ivec2 coarseGrid = (grid + slcFrame.coarseTile - 1) / slcFrame.coarseTile;
    ivec2 firstTile = ivec2(int(coarse) % coarseGrid.x, int(coarse) / coarseGrid.x) * slcFrame.coarseTile;
    ivec2 lastTile = min(firstTile + slcFrame.coarseTile, grid) - 1;
    vec2 lo = vec2(3.0e38), hi = vec2(-3.0e38);
    bool anyReceiver = false, cullable = true;
    for (int y = firstTile.y; y <= lastTile.y; ++y)
        for (int x = firstTile.x; x <= lastTile.x; ++x) {
            uint slot = slcTileSlot(k, y * grid.x + x, tiles, 0);
            if (!slcSlotUsed(slot)) continue;
            anyReceiver = true;
            cullable = cullable && slcSlotBounded(slot);
            lo = min(lo, slcSlotSlope(slot, 0));
            hi = max(hi, slcSlotSlope(slot, 1));
        }
    SlcRegion pyramid = slcMakeRegionFromSlopes(lo, hi, 1.0, 1.0);
    SlcClassRange range = classRanges[k];
    uint base = (kind == SLC_KIND_GLOSSY ? slcFrame.glossyBase : 0u) + range.first;
    uint live = kind == SLC_KIND_GLOSSY ? range.liveGlossy : range.liveDiffuse;
    uint bits = 0u;
    for (uint i = word * 32u; i < min(live, word * 32u + 32u) && anyReceiver; ++i)
        if (!cullable || slcVplInPyramid(vpls[base + i], slcFrame.view, SLC_BOUND, pyramid)) bits |= 1u << (i % 32u);
    coarseMasks[slcCoarseMaskOffset(uint(k), coarse, uint(coarseGrid.x * coarseGrid.y), kind,
                                    slcFrame.coarseMaskWords) + word] = bits;
}
