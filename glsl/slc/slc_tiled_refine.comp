// `tiled`, culling at the list level: one invocation per (list, tile, class) — the tile's sub-tiles, or
// Modified HalfZ's two halves with SLC_HALFZ_LISTS — for one window of one kind's bounds. Its region
// holds its receivers' own positions (its slot); it tests its tile's survivors (slc_tiled_cull.comp)
// against it (slcCullBoundReaches: the bound, and the tangent plane and lobe against its own box of
// receivers), and writes the list its pixels walk: the words its summaries mark.
//   dispatch (⌈tiles × lists / SLC_TILED_GROUP⌉, 1, K²) ─► tileLists[slcTileListWord(...)], summaries
// A tile's lists are consecutive invocations: a SIMD block's lanes walk the same survivors and load the
// same bounds (uniform loads), each against its own region. No barriers, no shared memory.
#include "common/slc_shared.glsl"
#include "slc/slc_tiled_slots.glsl"

#ifndef SLC_HALFZ_LISTS
#define SLC_HALFZ_LISTS 0
#endif
const int LISTS = SLC_HALFZ_LISTS != 0 ? SLC_TILE_LISTS_HALFZ : SLC_TILE_LISTS_SUB;

layout(local_size_x = SLC_TILED_GROUP) in;

uniform uint windowFirst;   // first word of the class's VPL bits in this window
uniform uint windowWords;   // words per list in this window

void main() {
    ivec2 grid = slcFrame.tileGrid;
    int tiles = grid.x * grid.y;
    int tile = int(gl_GlobalInvocationID.x) / LISTS, list = int(gl_GlobalInvocationID.x) % LISTS;
    if (tile >= tiles) return;
    int k = int(gl_GlobalInvocationID.z);
    SlcExtent whole = slcTileExtent(k, tile, tiles);
    if (!whole.used) return;  // the tile level wrote no survivors either
    bool cullable = slcExtentBounded(whole);
    int slot = SLC_HALFZ_LISTS != 0 ? SLC_TILE_SLOT_NEAR + list : list;
    SlcExtent e = slcSlotExtent(slcTileSlot(k, tile, tiles, slot));
    SlcRegion region;
    if (e.used && cullable) region = slcExtentRegion(e);

    // The survivor words its summaries mark (a list without receivers is never read: it stays empty);
    // the list's own summaries mark what it writes.
    for (uint i = 0u; i < slcTileSummaryWords(windowWords); ++i) {
        uint survivors = e.used ? tileLists[slcTileSurvivorSummaryWord(k, tile, tiles, LISTS, i, windowWords, slcFrame.classCount)] : 0u;
        uint summary = 0u;
        while (survivors != 0u) {
            uint w = i * 32u + uint(findLSB(survivors));
            survivors &= survivors - 1u;
            uint candidates = tileLists[slcTileSurvivorWord(k, tile, tiles, LISTS, w, windowWords, slcFrame.classCount)];
            uint first = (windowFirst + w) * 32u, kept = 0u;
            while (candidates != 0u) {
                int bit = findLSB(candidates);
                candidates &= candidates - 1u;
                SlcCullBound cb = cullBounds[slcWindowBoundIndex(uint(k), first + uint(bit), windowFirst, windowWords)];
                if (!cullable || slcCullBoundReaches(cb, region, e))
                    kept |= 1u << uint(bit);
            }
            if (kept != 0u) {
                tileLists[slcTileListWord(k, tile, tiles, list, LISTS, w, windowWords)] = kept;
                summary |= 1u << (w % 32u);
            }
        }
        tileLists[slcTileSummaryWord(k, tile, tiles, list, LISTS, i, windowWords, slcFrame.classCount)] = summary;
    }
}
