// `tiled`, culling: one invocation per (tile, class), for one kind and one window of the class's VPL words
// (method_tiled.cpp). It builds its receiver groups' regions from their slots (the frustum and depths that
// hold their receivers' own positions): the tile's (Modified HalfZ's two halves with SLC_HALFZ_LISTS), and
// each sub-tile's; then each VPL of the window (only those set in the coarse tile's mask, with
// hierarchical culling) is tested against the tile, and a survivor against every sub-tile, setting its
// bit in the lists the tile's pixels walk.
//   dispatch (⌈tiles / SLC_TILED_GROUP⌉, 1, K²) ─► tileLists[slcTileListWord(k, tile, ..., w, windowWords)]
// No barriers, no shared memory: on llvmpipe a barrier suspends every SIMD block of the group (a
// coroutine), which cost more than all the culling of a 1080p frame.
#include "common/slc_shared.glsl"
#include "slc/slc_tiled_slots.glsl"

#ifndef SLC_BOUND
#define SLC_BOUND 0
#endif
#ifndef SLC_HALFZ_LISTS
#define SLC_HALFZ_LISTS 0
#endif
const int LISTS = SLC_HALFZ_LISTS != 0 ? SLC_TILE_LISTS_HALFZ : SLC_TILE_LISTS_SUB;

layout(local_size_x = SLC_TILED_GROUP) in;

uniform uint kind;          // SLC_KIND_*
uniform uint windowFirst;   // first word of the class's VPL bits in this window
uniform uint windowWords;   // words per list in this window

void main() {
    ivec2 grid = slcFrame.tileGrid;
    int tiles = grid.x * grid.y;
    int tile = int(gl_GlobalInvocationID.x);
    if (tile >= tiles) return;
    int k = int(gl_GlobalInvocationID.z);
    // A tile without receivers: none of its pixels reads a list. One with a receiver behind the eye (a
    // host's position): every candidate goes on every list.
    SlcExtent whole = slcTileExtent(k, tile, tiles);
    if (!whole.used) return;
    bool cullable = slcExtentBounded(whole);

    // Tile level: the whole tile, or its two halves.
    const int TILE_REGIONS = SLC_HALFZ_LISTS != 0 ? 2 : 1;
    SlcRegion tileRegions[TILE_REGIONS];
    bool tileUsed[TILE_REGIONS];
    for (int i = 0; i < TILE_REGIONS; ++i) {
        SlcExtent e = SLC_HALFZ_LISTS != 0 ? slcSlotExtent(slcTileSlot(k, tile, tiles, SLC_TILE_SLOT_NEAR + i)) : whole;
        tileUsed[i] = e.used;
        if (e.used && cullable) tileRegions[i] = slcExtentRegion(e);
    }
#if !SLC_HALFZ_LISTS
    SlcRegion subRegions[SLC_SUB_TILES];
    bool subUsed[SLC_SUB_TILES];
    for (int i = 0; i < SLC_SUB_TILES; ++i) {
        SlcExtent e = slcSlotExtent(slcTileSlot(k, tile, tiles, i));
        subUsed[i] = e.used;
        if (e.used && cullable) subRegions[i] = slcExtentRegion(e);
    }
#endif

    SlcClassRange range = classRanges[k];
    uint base = range.first;
    uint live = kind == SLC_KIND_GLOSSY ? range.liveGlossy : range.liveDiffuse;
    bool coarse = slcFrame.coarseTile > 0;
    int coarseSide = max(slcFrame.coarseTile, 1);
    ivec2 coarseGrid = (grid + coarseSide - 1) / coarseSide;
    ivec2 tileXY = ivec2(tile % grid.x, tile / grid.x);
    uint coarseTile = uint((tileXY.y / coarseSide) * coarseGrid.x + tileXY.x / coarseSide);
    uint mask = slcCoarseMaskOffset(uint(k), coarseTile, uint(coarseGrid.x * coarseGrid.y), kind,
                                    slcFrame.coarseMaskWords);
    uint summary[LISTS];
    for (int l = 0; l < LISTS; ++l) summary[l] = 0u;
    for (uint w = 0u; w < windowWords; ++w) {
        uint word = windowFirst + w, first = word * 32u;
        uint candidates = first >= live ? 0u : (first + 32u <= live ? 0xffffffffu : (1u << (live - first)) - 1u);
        if (coarse && candidates != 0u) candidates &= coarseMasks[mask + word];
        uint kept[LISTS];
        for (int l = 0; l < LISTS; ++l) kept[l] = 0u;
        while (candidates != 0u) {
            int bit = findLSB(candidates);
            candidates &= candidates - 1u;
            SlcVpl v = slcLoadVpl(kind, base + first + uint(bit));
            // The VPL's tangent plane in view space: a region wholly behind it receives nothing.
            vec3 xv = vec3(slcFrame.view * vec4(vec3(v.positionKind), 1.0));
            vec3 nv = mat3(slcFrame.view) * vec3(v.normalSite);
            float slack = slcTileTestSlack(vec3(v.positionKind), slcFrame.view);
#if SLC_HALFZ_LISTS
            for (int h = 0; h < 2; ++h)
                if (tileUsed[h] && (!cullable || (slcVplInRegion(v, slcFrame.view, SLC_BOUND, tileRegions[h]) &&
                                                  !slcRegionBehindVpl(xv, nv, slack, tileRegions[h]))))
                    kept[h] |= 1u << uint(bit);
#else
            if (cullable && (!slcVplInRegion(v, slcFrame.view, SLC_BOUND, tileRegions[0]) ||
                             slcRegionBehindVpl(xv, nv, slack, tileRegions[0])))
                continue;
            for (int i = 0; i < SLC_SUB_TILES; ++i)
                if (subUsed[i] && (!cullable || (slcVplInRegion(v, slcFrame.view, SLC_BOUND, subRegions[i]) &&
                                                 !slcRegionBehindVpl(xv, nv, slack, subRegions[i]))))
                    kept[i] |= 1u << uint(bit);
#endif
        }
        for (int l = 0; l < LISTS; ++l) {
            tileLists[slcTileListWord(k, tile, tiles, l, LISTS, w, windowWords)] = kept[l];
            if (kept[l] != 0u) summary[l] |= 1u << (w % 32u);
        }
        if (w % 32u == 31u || w + 1u == windowWords) {
            for (int l = 0; l < LISTS; ++l) {
                tileLists[slcTileSummaryWord(k, tile, tiles, l, LISTS, w / 32u, windowWords, slcFrame.classCount)] = summary[l];
                summary[l] = 0u;
            }
        }
    }
}
