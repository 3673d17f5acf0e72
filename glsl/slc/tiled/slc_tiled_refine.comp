// `tiled`, culling at the list level: one invocation per (list, tile, list owner: slcListOwnerClass) — the
// tile's sub-tiles, or Modified HalfZ's two halves with SLC_HALFZ_LISTS — for one window of one kind's
// bounds. Its region holds its receivers' own positions (its slot). The tile level (slc_tiled_cull.comp)
// wrote its list with the tile's survivors whose boxes meet the list's; this pass tests each of them
// against its box of receivers (slcVplMissesBox: tangent plane and lobe) and its region's corners
// (slcCullBoundMeetsRegion), shrunk to the list's receivers with the receiver-aware roulette
// (slcShrunkCullBound), and rewrites the marked words and both levels of summaries with what remains:
// the list its pixels walk.
//   dispatch (⌈tiles × lists / SLC_TILED_GROUP⌉, 1, owners) ─► tileLists[slcTileListWord(...)], summaries
// A tile's lists are consecutive invocations. No barriers, no shared memory.
#include "common/slc_shared.glsl"
#include "slc/tiled/slc_tiled_layout.glsl"
#define SLC_USES_CULL_BOUNDS
#define SLC_USES_TILE_LISTS
#define SLC_USES_TILE_EXTENTS
#define SLC_USES_CLASS_RANGES
#include "slc/tiled/slc_tiled_slots.glsl"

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
    int tile = int(gl_GlobalInvocationID.x) / LISTS, list = int(gl_GlobalInvocationID.x) % LISTS;
    if (tile >= tiles) return;
    int owner = int(gl_GlobalInvocationID.z), k = slcListOwnerClass(kind, owner, slcFrame.interleave, slcFrame.glossyInterleave);
    uint owners = uint(slcListOwners(kind, slcFrame.interleave, slcFrame.glossyInterleave));
    SlcExtent whole = slcOwnerTileExtent(kind, k, tile, tiles);
    // Without receivers in the tile, or with one behind the eye (every candidate stays), nothing to do; a
    // list without receivers is never read.
    if (!whole.used || !slcExtentBounded(whole)) return;
    int slot = SLC_HALFZ_LISTS != 0 ? SLC_TILE_SLOT_NEAR + list : list;
    SlcExtent e = slcOwnerSlotExtent(kind, k, tile, tiles, slot);
    if (!e.used) return;
    SlcRegion region = slcExtentRegion(e);
    // The receiver-aware roulette built the class's bounds for δ/S_k; this list's receivers raise s to at
    // most e.scale ≤ S_k, so its VPLs are tested with their bounds shrunk by sqrt(e.scale / S_k).
    float rangeScale = uintBitsToFloat(classRanges[k].rangeScaleBits);
    float shrink = e.scale < rangeScale ? sqrt(e.scale / rangeScale) : 1.0;
    // The summary words, all of them or those the summaries' summaries mark.
#if SLC_TILE_SUPERS
    for (uint j = 0u; j < slcTileSuperWords(windowWords); ++j) {
        uint superWord = slcTileSuperWord(owner, tile, tiles, list, LISTS, j, windowWords, owners);
        uint summaries = tileLists[superWord], super = summaries;
        while (summaries != 0u) {
            uint i = j * 32u + uint(findLSB(summaries));
            summaries &= summaries - 1u;
#else
    {
        for (uint i = 0u; i < slcTileSummaryWords(windowWords); ++i) {
#endif
            uint summaryWord = slcTileSummaryWord(owner, tile, tiles, list, LISTS, i, windowWords, owners);
            uint marked = tileLists[summaryWord], summary = marked;
            while (marked != 0u) {
                uint w = i * 32u + uint(findLSB(marked));
                marked &= marked - 1u;
                uint listWord = slcTileListWord(owner, tile, tiles, list, LISTS, w, windowWords);
                uint candidates = tileLists[listWord];
                uint first = (windowFirst + w) * 32u, kept = 0u;
                while (candidates != 0u) {
                    int bit = findLSB(candidates);
                    candidates &= candidates - 1u;
                    SlcCullBound cb = slcLoadCullBound(slcWindowBoundIndex(uint(owner), first + uint(bit), windowFirst, windowWords));
                    if (shrink < 1.0) cb = slcShrunkCullBound(cb, shrink, slcFrame.view);
                    if (!slcVplMissesBox(cb, e.boxLo, e.boxHi) && slcCullBoundMeetsRegion(cb, region))
                        kept |= 1u << uint(bit);
                }
                if (kept != 0u)
                    tileLists[listWord] = kept;
                else
                    summary &= ~(1u << (w % 32u));
            }
            tileLists[summaryWord] = summary;
#if SLC_TILE_SUPERS
            if (summary == 0u) super &= ~(1u << (i % 32u));
#endif
        }
#if SLC_TILE_SUPERS
        tileLists[superWord] = super;
#endif
    }
}
