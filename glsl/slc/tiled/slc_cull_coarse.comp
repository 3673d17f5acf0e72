// `tiled`, coarse culling (hierarchical culling): one invocation per (coarse tile, list owner of the kind:
// slcListOwnerClass). A coarse tile is FrameUniforms::coarseTile² tiles of the owner's sub-images; its
// region is the pyramid of the four side planes around its tiles' receivers (the union of their extents'
// slopes, widened as each tile's own region is, so it holds them). Each owner VPL of the kind whose bound
// (cullBounds, slc_tiled_bounds.comp) can reach the pyramid (slcCullBoundInPyramid) and the box of their
// receivers (slcVplMissesBox: its tangent plane and lobe) sets its bit; with a receiver behind the eye, every VPL does; without
// receivers, none. A summary bit per mask word marks those with any bit. A bound is loaded part by part
// as the tests go (slcLoadCullBound*).
//   dispatch (⌈coarse tiles / SLC_TILED_GROUP⌉, 1, owners) per kind and window ─► coarseMasks[slcCoarseMaskOffset + word]
#include "common/slc_shared.glsl"
#include "slc/tiled/slc_tiled_layout.glsl"
#define SLC_USES_CLASS_RANGES
#define SLC_USES_COARSE_MASKS
#define SLC_USES_CULL_BOUNDS
#define SLC_USES_TILE_EXTENTS
#include "slc/tiled/slc_tiled_slots.glsl"

layout(local_size_x = SLC_TILED_GROUP) in;

uniform uint kind;          // SLC_KIND_*
uniform uint windowFirst;   // first word of the owner's VPL bits in this window
uniform uint windowWords;   // words in this window

void main() {
    ivec2 grid = slcFrame.tileGrid;
    ivec2 coarseGrid = (grid + slcFrame.coarseTile - 1) / slcFrame.coarseTile;
    uint coarse = gl_GlobalInvocationID.x;
    if (coarse >= uint(coarseGrid.x * coarseGrid.y)) return;
    int owner = int(gl_GlobalInvocationID.z), k = slcListOwnerClass(kind, owner, slcFrame.interleave, slcFrame.glossyInterleave);
    int tiles = grid.x * grid.y;
    ivec2 firstTile = ivec2(int(coarse) % coarseGrid.x, int(coarse) / coarseGrid.x) * slcFrame.coarseTile;
    ivec2 lastTile = min(firstTile + slcFrame.coarseTile, grid) - 1;
    SlcExtent e = slcEmptyExtent();
    for (int y = firstTile.y; y <= lastTile.y; ++y)
        for (int x = firstTile.x; x <= lastTile.x; ++x) e = slcUnion(e, slcOwnerTileExtent(kind, k, y * grid.x + x, tiles));
    bool cullable = slcExtentBounded(e);
    SlcRegion pyramid = slcMakeRegionFromSlopes(e.lo, e.hi, 1.0, 1.0);
    SlcClassRange range = classRanges[k];
    uint live = range.live[kind];
    uint coarseTiles = uint(coarseGrid.x * coarseGrid.y);
    uint mask = slcCoarseMaskOffset(uint(k), coarse, coarseTiles, kind, slcFrame.classWords);
    uint masks = slcCoarseSummaryOffset(uint(k), coarse, coarseTiles, kind, slcFrame.classWords, slcFrame.classCount);
    // The window's mask words, and the summary words over them (their bits outside the window are not
    // read before the next window's pass writes them again).
    uint end = windowFirst + windowWords;
    for (uint group = windowFirst / 32u; group * 32u < end; ++group) {
        uint summary = 0u;
        for (uint word = max(group * 32u, windowFirst); word < min(group * 32u + 32u, end) && word * 32u < live; ++word) {
            uint bits = 0u;
            for (uint i = word * 32u; i < min(live, word * 32u + 32u) && e.used; ++i) {
                uint index = slcWindowBoundIndex(uint(owner), i, windowFirst, windowWords);
                SlcCullBound cb;
                if (cullable) {
                    slcLoadCullBoundBoxes(index, cb);
                    if (slcSlopeBoxesApart(cb.slopes, pyramid.slopes)) continue;
                    slcLoadCullBoundVpl(index, cb);
                    if (slcVplMissesBox(cb, e.boxLo, e.boxHi)) continue;
                    slcLoadCullBoundShape(index, cb);
                    if (!slcCullBoundInPyramid(cb, pyramid)) continue;
                }
                bits |= 1u << (i % 32u);
            }
            coarseMasks[mask + word] = bits;
            if (bits != 0u) summary |= 1u << (word % 32u);
        }
        coarseMasks[masks + group] = summary;
    }
}
