// `tiled`, extent passes: each slot's receivers (their view-space and world positions) reduced in
// registers by the one invocation that owns the slot, and stored whole (slc_tiled_slots.glsl), so that no
// two invocations write one word and no clear is needed (per-pixel atomics into the slots took 38 ms of a
// 960×540 frame). Pass 1: one invocation per (sub-tile, tile, class) over the sub-tile's pixels (slots
// 0–15; an empty sub-tile stores an empty slot). Pass 2 (SLC_TILED_HALVES, Settings::halfZLists only):
// one invocation per (tile, class) over the tile's pixels, HalfZ = the midpoint of the tile's depths, each
// pixel into its half's slot (Modified HalfZ's near and far ranges, slots 16 and 17). A slot also keeps its
// receivers' largest U (the receiver-aware roulette's; 1 without it), by which the refining pass shrinks
// each bound built for δ/S_k.
//   dispatch (⌈tiles × SLC_SUB_TILES / SLC_TILED_GROUP⌉, 1, K²), halves (⌈tiles / SLC_TILED_GROUP⌉, 1, K²)
//     ─► tileExtents[slcSlotWord(slcTileSlot(k, tile, tiles, slot), 0 .. SLC_TILE_SLOT_WORDS − 1)]
#include "common/slc_shared.glsl"
#include "slc/tiled/slc_tiled_layout.glsl"
#define SLC_USES_TILE_EXTENTS
#define SLC_USES_CLASS_RANGES
#include "slc/slc_specular.glsl"
#include "slc/tiled/slc_tiled_slots.glsl"

#ifndef SLC_TILED_HALVES
#define SLC_TILED_HALVES 0
#endif
const int SLOTS_PER_TILE = SLC_TILED_HALVES != 0 ? 1 : SLC_SUB_TILES;

layout(local_size_x = SLC_TILED_GROUP) in;

void main() {
    ivec2 grid = slcFrame.tileGrid;
    int tiles = grid.x * grid.y, T = slcFrame.tile, K = slcFrame.interleave;
    int tile = int(gl_GlobalInvocationID.x) / SLOTS_PER_TILE, sub = int(gl_GlobalInvocationID.x) % SLOTS_PER_TILE;
    if (tile >= tiles) return;
    int k = int(gl_GlobalInvocationID.z);
    ivec2 tileOrigin = ivec2(tile % grid.x, tile / grid.x) * T;
    ivec2 classOffset = ivec2(k % K, k / K);
    float rangeScale = uintBitsToFloat(classRanges[k].rangeScaleBits);
#if SLC_TILED_HALVES
    SlcExtent whole = slcTileExtent(k, tile, tiles);
    float halfZ = 0.5 * (whole.d0 + whole.d1);
    SlcSlotWords near = slcEmptySlotWords(), far = slcEmptySlotWords();
    ivec2 first = tileOrigin, last = tileOrigin + T;
#else
    int edge = slcSubTileEdge(T);
    ivec2 first = tileOrigin + ivec2(sub % SLC_SUB_TILES_PER_SIDE, sub / SLC_SUB_TILES_PER_SIDE) * edge;
    ivec2 last = min(first + edge, tileOrigin + T);
    SlcSlotWords words = slcEmptySlotWords();
#endif
    for (int y = first.y; y < last.y; ++y)
        for (int x = first.x; x < last.x; ++x) {
            ivec2 pixel = ivec2(x, y) * K + classOffset;
            if (any(greaterThanEqual(pixel, slcSize))) continue;
            SlcSurface surface = slcDecodeSurface(pixel);
            if (!surface.valid) continue;
            vec3 p = vec3(slcFrame.view * vec4(surface.position, 1.0));
            SlcSlotWords receiver = slcReceiverSlotWords(p, surface.position, slcReceiverOf(surface, rangeScale).maxScale);
#if SLC_TILED_HALVES
            if (-p.z < halfZ)
                near = slcAddToSlotWords(near, receiver);
            else
                far = slcAddToSlotWords(far, receiver);
#else
            words = slcAddToSlotWords(words, receiver);
#endif
        }
#if SLC_TILED_HALVES
    slcStoreSlot(slcTileSlot(k, tile, tiles, SLC_TILE_SLOT_NEAR), near);
    slcStoreSlot(slcTileSlot(k, tile, tiles, SLC_TILE_SLOT_NEAR + 1), far);
#else
    slcStoreSlot(slcTileSlot(k, tile, tiles, sub), words);
#endif
}
