// `tiled`, culling at the tile level: one invocation per (tile, list owner), for one kind and one window of
// the owner's VPL words (method_tiled.cpp; an owner is a class, or for glossy VPLs a glossy group, whose
// receivers are its member classes': slcListOwnerClass). It builds the region that holds its tile's
// receivers' own positions (slcExtentRegion of the union of its slots) and tests each VPL of the window (only those set
// in its coarse tile's mask, with hierarchical culling) by its view-space bound (cullBounds,
// slc_tiled_bounds.comp): the bound's slope and depth boxes meet the region's, and the tile's box of
// receivers is neither wholly behind the VPL's tangent plane nor, for a diffuse VPL, out of its lobe's
// reach (slcCullBoundMayReach). A survivor then goes into each of the tile's lists (its sub-tiles', or its
// halves') whose boxes its own meet: the boxes of all lists are at hand here, while
// slc_tiled_refine.comp, which finishes each list with the region's corners, would load the survivor's
// for each list again (at 2^20 sites that took the refining pass 1.9× as long: 65 % of the pairs fail the
// boxes). The corners are tested per list only: at the tile level as well they cost more than they saved
// (2^20 sites, `room`: 71 ms of 1,244).
//   dispatch (⌈coarse tiles × side² / SLC_TILED_GROUP⌉, 1, owners), flat: (⌈tiles / SLC_TILED_GROUP⌉, 1, owners)
//     ─► tileLists[slcTileListWord(owner, tile, ..., list, w, ...)] and their summaries
// Invocations run coarse tile by coarse tile (16 consecutive ones share a coarse tile's mask), so that a
// SIMD block's lanes walk the same candidates and load the same bounds. No barriers, no shared memory: on
// llvmpipe a barrier suspends every SIMD block of the group (a coroutine).
#include "common/slc_shared.glsl"
#include "slc/tiled/slc_tiled_layout.glsl"
#define SLC_USES_CLASS_RANGES
#define SLC_USES_COARSE_MASKS
#define SLC_USES_CULL_BOUNDS
#define SLC_USES_TILE_LISTS
#define SLC_USES_TILE_EXTENTS
#include "slc/tiled/slc_tiled_slots.glsl"

#ifndef SLC_BOUND
#define SLC_BOUND 0
#endif
#ifndef SLC_HALFZ_LISTS
#define SLC_HALFZ_LISTS 0
#endif
#ifndef SLC_TILE_SUPERS
#define SLC_TILE_SUPERS 0
#endif
const int LISTS = SLC_HALFZ_LISTS != 0 ? SLC_TILE_LISTS_HALFZ : SLC_TILE_LISTS_SUB;

layout(local_size_x = SLC_TILED_GROUP) in;

uniform uint kind;          // SLC_KIND_*
uniform uint windowFirst;   // first word of the owner's VPL bits in this window
uniform uint windowWords;   // words per list in this window

void main() {
    ivec2 grid = slcFrame.tileGrid;
    int tiles = grid.x * grid.y;
    int owner = int(gl_GlobalInvocationID.z), k = slcListOwnerClass(kind, owner, slcFrame.interleave, slcFrame.glossyInterleave);
    uint owners = uint(slcListOwners(kind, slcFrame.interleave, slcFrame.glossyInterleave));
    bool coarse = slcFrame.coarseTile > 0;
    int coarseSide = max(slcFrame.coarseTile, 1);
    ivec2 coarseGrid = (grid + coarseSide - 1) / coarseSide;
    // Invocation → (coarse tile, tile inside it), row by row in both.
    int i = int(gl_GlobalInvocationID.x), perCoarse = coarseSide * coarseSide;
    int coarseIndex = i / perCoarse, inCoarse = i % perCoarse;
    if (coarseIndex >= coarseGrid.x * coarseGrid.y) return;
    ivec2 tileXY = ivec2(coarseIndex % coarseGrid.x, coarseIndex / coarseGrid.x) * coarseSide +
                   ivec2(inCoarse % coarseSide, inCoarse / coarseSide);
    if (any(greaterThanEqual(tileXY, grid))) return;
    int tile = tileXY.y * grid.x + tileXY.x;
    // A tile without receivers: none of its pixels reads a list. One with a receiver behind the eye (a
    // host's position): every candidate goes into every list with receivers.
    SlcExtent whole = slcOwnerTileExtent(kind, k, tile, tiles);
    if (!whole.used) return;
    bool cullable = slcExtentBounded(whole);
    SlcRegion region;
    if (cullable) region = slcExtentRegion(whole);
    // Each list's boxes; a list without receivers gets an empty slope box, which every bound is apart from.
    SlcRegionBoxes boxes[LISTS];
    for (int list = 0; list < LISTS; ++list) {
        SlcExtent e = slcOwnerSlotExtent(kind, k, tile, tiles, SLC_HALFZ_LISTS != 0 ? SLC_TILE_SLOT_NEAR + list : list);
        boxes[list] = slcRegionBoxesFromSlopes(e.lo, e.hi, e.d0, e.d1);
        if (!e.used) boxes[list].slopes = vec4(SLC_HUGE_SLOPE, SLC_HUGE_SLOPE, -SLC_HUGE_SLOPE, -SLC_HUGE_SLOPE);
        else if (!cullable) {
            boxes[list].slopes = vec4(-SLC_HUGE_SLOPE, -SLC_HUGE_SLOPE, SLC_HUGE_SLOPE, SLC_HUGE_SLOPE);
            boxes[list].depths = vec2(-3.0e38, 3.0e38);
        }
    }

    SlcClassRange range = classRanges[k];
    uint live = range.live[kind];
    uint coarseTiles = uint(coarseGrid.x * coarseGrid.y);
    uint mask = slcCoarseMaskOffset(uint(k), uint(coarseIndex), coarseTiles, kind, slcFrame.classWords);
    uint masks = slcCoarseSummaryOffset(uint(k), uint(coarseIndex), coarseTiles, kind, slcFrame.classWords,
                                        slcFrame.classCount);
    for (int list = 0; list < LISTS; ++list)
        for (uint i = 0u; i < slcTileSummaryWords(windowWords); ++i)
            tileLists[slcTileSummaryWord(owner, tile, tiles, list, LISTS, i, windowWords, owners)] = 0u;
    // The window's words, 32 at a time: with coarse culling only those the coarse summary marks.
    uint end = windowFirst + windowWords;
    for (uint group = windowFirst / 32u; group * 32u < end; ++group) {
        uint lo = max(windowFirst, group * 32u) - group * 32u, hi = min(end, group * 32u + 32u) - group * 32u;
        uint words = (hi == 32u ? 0xffffffffu : (1u << hi) - 1u) & ~((1u << lo) - 1u);
        if (coarse) words &= coarseMasks[masks + group];
        while (words != 0u) {
            uint word = group * 32u + uint(findLSB(words));
            words &= words - 1u;
            uint first = word * 32u, w = word - windowFirst;
            uint candidates = first >= live ? 0u : (first + 32u <= live ? 0xffffffffu : (1u << (live - first)) - 1u);
            if (coarse && candidates != 0u) candidates &= coarseMasks[mask + word];
            uint kept[LISTS];
            for (int list = 0; list < LISTS; ++list) kept[list] = 0u;
            while (candidates != 0u) {
                int bit = findLSB(candidates);
                candidates &= candidates - 1u;
                uint index = slcWindowBoundIndex(uint(owner), first + uint(bit), windowFirst, windowWords);
                SlcCullBound cb;
                slcLoadCullBoundBoxes(index, cb);
                if (cullable && slcCullBoundBoxesApart(cb, region.slopes, vec2(region.d0, region.d1))) continue;
                slcLoadCullBoundVpl(index, cb);
                if (cullable && slcVplMissesBox(cb, whole.boxLo, whole.boxHi)) continue;
                for (int list = 0; list < LISTS; ++list)
                    if (!slcCullBoundBoxesApart(cb, boxes[list].slopes, boxes[list].depths)) kept[list] |= 1u << uint(bit);
            }
            // Only marked list words are ever read (slc_tiled_refine.comp, slc_tiled_shade.comp).
            for (int list = 0; list < LISTS; ++list) {
                if (kept[list] == 0u) continue;
                tileLists[slcTileListWord(owner, tile, tiles, list, LISTS, w, windowWords)] = kept[list];
                tileLists[slcTileSummaryWord(owner, tile, tiles, list, LISTS, w / 32u, windowWords, owners)] |=
                    1u << (w % 32u);
            }
        }
    }
#if SLC_TILE_SUPERS
    // The summaries' summaries, from the finished summaries (fewer writes than one per list word).
    for (int list = 0; list < LISTS; ++list)
        for (uint j = 0u; j < slcTileSuperWords(windowWords); ++j) {
            uint super = 0u;
            for (uint i = j * 32u; i < min(j * 32u + 32u, slcTileSummaryWords(windowWords)); ++i)
                if (tileLists[slcTileSummaryWord(owner, tile, tiles, list, LISTS, i, windowWords, owners)] != 0u)
                    super |= 1u << (i % 32u);
            tileLists[slcTileSuperWord(owner, tile, tiles, list, LISTS, j, windowWords, owners)] = super;
        }
#endif
}
