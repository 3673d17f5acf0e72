// Range pass, step 1 of 2 (the generator set the live masks): one invocation per (class, kind) sums its
// words' live counts in order (an exclusive prefix sum, serial: at most 2^15 words of a 2^20-site class) and
// stores the class's live count (a glossy group's, in every member class, from its canonical class).
//   dispatch (⌈K² / SLC_RANGE_GROUP⌉, kinds, 1) ─► rangeWords[slcRangeOffsetWord(...)], classRanges[k].live*
// The masks, these offsets and the scatter compact each class's live VPLs without work-group barriers (on
// llvmpipe a barrier suspends every SIMD block of a group: the scan this replaced took 131 ms at 2^20 sites).
#include "common/slc_shared.glsl"
#define SLC_USES_CLASS_RANGES
#define SLC_USES_RANGE_WORDS
#include "slc/slc_buffers.glsl"

layout(local_size_x = SLC_RANGE_GROUP) in;

void main() {
    uint k = gl_GlobalInvocationID.x, kind = gl_GlobalInvocationID.y;
    if (k >= slcFrame.classCount) return;
    int K = slcFrame.interleave, Kg = slcFrame.glossyInterleave;
    uint canonical = uint(slcCanonicalClass(int(k), K, Kg));
    if (kind == SLC_KIND_DIFFUSE) {
        // Every class of a glossy group takes the group's range scale, the largest of its members'
        // (slc_receiver_scale.comp raised the canonical class's): one S for the group's glossy ranges and for
        // the receivers of each member. K_g = K: each class its own.
        classRanges[k].rangeScaleBits = classRanges[canonical].rangeScaleBits;
    } else if (canonical != k) {
        return;  // a glossy group's live VPLs are counted once, for its canonical class
    }
    uint live = 0u;
    for (uint w = 0u; w < slcFrame.classWords; ++w) {
        rangeWords[slcRangeOffsetWord(k, kind, w, slcFrame.classWords, slcFrame.classCount)] = live;
        live += uint(bitCount(rangeWords[slcRangeMaskWord(k, kind, w, slcFrame.classWords)]));
    }
    if (kind == SLC_KIND_DIFFUSE) {
        classRanges[k].live[kind] = live;
        return;
    }
    int m = K / Kg, g = slcGlossyGroup(int(k), K, Kg);
    for (int j = 0; j < m * m; ++j) classRanges[slcClassAtPosition(g * m * m + j, K, Kg)].live[kind] = live;
}
