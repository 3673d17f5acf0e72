// `tiled`'s receiver extents (slots, layout in common/slc_shared.glsl): the depth passes add receivers,
// the culling passes read regions. A slot's region comes from its receivers' own view-space positions, so
// whatever positions the host's decode returns lie inside it.
#ifndef SLC_TILED_SLOTS_GLSL
#define SLC_TILED_SLOTS_GLSL
#include "slc/slc_buffers.glsl"

uint slcSlotWord(uint slot, int i) { return slot * uint(SLC_TILE_SLOT_WORDS) + uint(i); }

// A receiver at view-space position p. One with no finite positive depth (behind the eye, or not a number)
// is added at depth −1, which makes its slots unbounded.
void slcAddToSlot(uint slot, vec3 p) {
    float depth = -p.z;
    vec2 slope = vec2(p) / depth;
    bool bounded = depth > 0.0 && depth < 3.0e38 && all(lessThan(abs(slope), vec2(3.0e38)));
    if (!bounded) {
        depth = -1.0;
        slope = vec2(0.0);
    }
    atomicMin(tileDepths[slcSlotWord(slot, 0)], slcOrderedBits(depth));
    atomicMax(tileDepths[slcSlotWord(slot, 1)], slcOrderedBits(depth));
    atomicMin(tileDepths[slcSlotWord(slot, 2)], slcOrderedBits(slope.x));
    atomicMax(tileDepths[slcSlotWord(slot, 3)], slcOrderedBits(slope.x));
    atomicMin(tileDepths[slcSlotWord(slot, 4)], slcOrderedBits(slope.y));
    atomicMax(tileDepths[slcSlotWord(slot, 5)], slcOrderedBits(slope.y));
}

bool slcSlotUsed(uint slot) { return tileDepths[slcSlotWord(slot, 1)] != 0u; }
float slcSlotDepth(uint slot, int end) { return slcFromOrderedBits(tileDepths[slcSlotWord(slot, end)]); }
// Whether every receiver of a used slot is in front of the eye; if not, nothing can be culled for it.
bool slcSlotBounded(uint slot) { return slcSlotDepth(slot, 0) > 0.0; }
vec2 slcSlotSlope(uint slot, int end) {
    return vec2(slcFromOrderedBits(tileDepths[slcSlotWord(slot, 2 + end)]),
                slcFromOrderedBits(tileDepths[slcSlotWord(slot, 4 + end)]));
}
SlcRegion slcSlotRegion(uint slot) {
    return slcMakeRegionFromSlopes(slcSlotSlope(slot, 0), slcSlotSlope(slot, 1), slcSlotDepth(slot, 0),
                                   slcSlotDepth(slot, 1));
}

#endif
