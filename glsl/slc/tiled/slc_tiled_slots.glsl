// `tiled`'s receiver extents (slots, layout in slc_tiled_layout.glsl): the depth passes add receivers,
// the culling passes read regions. A slot's region comes from its receivers' own view-space positions, so
// whatever positions the host's decode returns lie inside it.
#ifndef SLC_TILED_SLOTS_GLSL
#define SLC_TILED_SLOTS_GLSL
#ifndef SLC_USES_TILE_EXTENTS
#error "a program that includes slc_tiled_slots.glsl defines SLC_USES_TILE_EXTENTS before its first include of slc_buffers.glsl"
#endif
#include "slc/tiled/slc_tiled_layout.glsl"
#include "slc/slc_buffers.glsl"

uint slcSlotWord(uint slot, int i) { return slot * uint(SLC_TILE_SLOT_WORDS) + uint(i); }

// A slot's words (SLC_TILE_SLOT_WORDS = 13, in order), reduced in registers: in each uvec4, x and z are
// minima, y and w maxima; scale is a maximum (of positive floats' bits, which order as the floats).
struct SlcSlotWords {
    uvec4 a, b, c;
    uint scale;
};
SlcSlotWords slcEmptySlotWords() {
    SlcSlotWords w;
    w.a = w.b = w.c = uvec4(0xffffffffu, 0u, 0xffffffffu, 0u);
    w.scale = 0u;
    return w;
}
// A receiver at view-space position p and world position x, whose receiver-aware roulette may raise s up
// to `scale` (SlcReceiver::maxScale). One with no finite positive depth (behind the eye, or not a number)
// counts at depth −1, which makes its slots unbounded; one whose world position is not finite widens the
// box to ±infinity, which slcVplMissesBox never misses.
SlcSlotWords slcReceiverSlotWords(vec3 p, vec3 x, float scale) {
    float depth = -p.z;
    vec2 slope = vec2(p) / depth;
    bool bounded = depth > 0.0 && depth < 3.0e38 && all(lessThan(abs(slope), vec2(3.0e38)));
    if (!bounded) {
        depth = -1.0;
        slope = vec2(0.0);
    }
    bool finite = all(lessThan(abs(x), vec3(3.0e38)));
    vec3 lo = finite ? x : vec3(-1.0 / 0.0), hi = finite ? x : vec3(1.0 / 0.0);
    SlcSlotWords w;
    w.a = uvec4(slcOrderedBits(depth), slcOrderedBits(depth), slcOrderedBits(slope.x), slcOrderedBits(slope.x));
    w.b = uvec4(slcOrderedBits(slope.y), slcOrderedBits(slope.y), slcOrderedBits(lo.x), slcOrderedBits(hi.x));
    w.c = uvec4(slcOrderedBits(lo.y), slcOrderedBits(hi.y), slcOrderedBits(lo.z), slcOrderedBits(hi.z));
    w.scale = floatBitsToUint(scale);
    return w;
}
uvec4 slcMinMax(uvec4 s, uvec4 t) { return uvec4(min(s.x, t.x), max(s.y, t.y), min(s.z, t.z), max(s.w, t.w)); }
SlcSlotWords slcAddToSlotWords(SlcSlotWords s, SlcSlotWords t) {
    s.a = slcMinMax(s.a, t.a);
    s.b = slcMinMax(s.b, t.b);
    s.c = slcMinMax(s.c, t.c);
    s.scale = max(s.scale, t.scale);
    return s;
}
void slcStoreSlot(uint slot, SlcSlotWords w) {
    for (int i = 0; i < 4; ++i) {
        tileExtents[slcSlotWord(slot, i)] = w.a[i];
        tileExtents[slcSlotWord(slot, 4 + i)] = w.b[i];
        tileExtents[slcSlotWord(slot, 8 + i)] = w.c[i];
    }
    tileExtents[slcSlotWord(slot, 12)] = w.scale;
}

// The receivers of a slot, or of a union of slots.
struct SlcExtent {
    bool used;     // any receiver
    float d0, d1;  // depths
    vec2 lo, hi;   // slopes
    vec3 boxLo, boxHi;  // world positions
    float scale;   // the largest U(x) = min(S(x), S_k) of its receivers (1 without the receiver-aware roulette)
};

SlcExtent slcSlotExtent(uint slot) {
    SlcExtent e;
    e.used = tileExtents[slcSlotWord(slot, 1)] != 0u;
    e.d0 = slcFromOrderedBits(tileExtents[slcSlotWord(slot, 0)]);
    e.d1 = slcFromOrderedBits(tileExtents[slcSlotWord(slot, 1)]);
    e.lo = vec2(slcFromOrderedBits(tileExtents[slcSlotWord(slot, 2)]), slcFromOrderedBits(tileExtents[slcSlotWord(slot, 4)]));
    e.hi = vec2(slcFromOrderedBits(tileExtents[slcSlotWord(slot, 3)]), slcFromOrderedBits(tileExtents[slcSlotWord(slot, 5)]));
    for (int i = 0; i < 3; ++i) {
        e.boxLo[i] = slcFromOrderedBits(tileExtents[slcSlotWord(slot, 6 + 2 * i)]);
        e.boxHi[i] = slcFromOrderedBits(tileExtents[slcSlotWord(slot, 7 + 2 * i)]);
    }
    e.scale = uintBitsToFloat(tileExtents[slcSlotWord(slot, 12)]);
    return e;
}

SlcExtent slcEmptyExtent() {
    SlcExtent e;
    e.used = false;
    e.d0 = 3.0e38;
    e.d1 = -3.0e38;
    e.lo = vec2(3.0e38);
    e.hi = vec2(-3.0e38);
    e.boxLo = vec3(3.0e38);
    e.boxHi = vec3(-3.0e38);
    e.scale = 0.0;
    return e;
}

SlcExtent slcUnion(SlcExtent a, SlcExtent b) {
    if (!b.used) return a;
    if (!a.used) return b;
    a.d0 = min(a.d0, b.d0);
    a.d1 = max(a.d1, b.d1);
    a.lo = min(a.lo, b.lo);
    a.hi = max(a.hi, b.hi);
    a.boxLo = min(a.boxLo, b.boxLo);
    a.boxHi = max(a.boxHi, b.boxHi);
    a.scale = max(a.scale, b.scale);
    return a;
}

// A tile's extent: the union of its sub-tiles' slots (the extent passes store only the sub-tiles' and halves').
SlcExtent slcTileExtent(int k, int tile, int tiles) {
    SlcExtent e = slcEmptyExtent();
    for (int i = 0; i < SLC_SUB_TILES; ++i) e = slcUnion(e, slcSlotExtent(slcTileSlot(k, tile, tiles, i)));
    return e;
}

// The receivers of one slot of a list owner's tile, given the owner's class (slcListOwnerClass): those of
// every class the owner stands for (its members, slcGroupMember); and of the owner's whole tile.
SlcExtent slcOwnerSlotExtent(uint kind, int ownerClass, int tile, int tiles, int slot) {
    int K = slcFrame.interleave, interleave = slcListInterleave(kind, K, slcFrame.glossyInterleave), m = K / interleave;
    SlcExtent e = slcSlotExtent(slcTileSlot(ownerClass, tile, tiles, slot));
    for (int j = 1; j < m * m; ++j)
        e = slcUnion(e, slcSlotExtent(slcTileSlot(slcGroupMember(ownerClass, j, K, interleave), tile, tiles, slot)));
    return e;
}
SlcExtent slcOwnerTileExtent(uint kind, int ownerClass, int tile, int tiles) {
    SlcExtent e = slcEmptyExtent();
    for (int i = 0; i < SLC_SUB_TILES; ++i) e = slcUnion(e, slcOwnerSlotExtent(kind, ownerClass, tile, tiles, i));
    return e;
}

// Whether every receiver is in front of the eye; if not (a host's position behind it), nothing is culled.
bool slcExtentBounded(SlcExtent e) { return e.d0 > 0.0; }
SlcRegion slcExtentRegion(SlcExtent e) { return slcMakeRegionFromSlopes(e.lo, e.hi, e.d0, e.d1); }
// The cheap tests of a VPL against an extent (its region, bounded): the bound's slope and depth boxes
// against the region's (most pairs of a VPL and a region far apart stop there), then its tangent plane
// and lobe against the box of world positions (a few operations). The region's corners are the refining
// pass's (slcCullBoundMeetsRegion).
bool slcCullBoundMayReach(SlcCullBound cb, SlcRegion region, SlcExtent e) {
    return !slcCullBoundBoxesApart(cb, region.slopes, vec2(region.d0, region.d1)) && !slcVplMissesBox(cb, e.boxLo, e.boxHi);
}

#endif
