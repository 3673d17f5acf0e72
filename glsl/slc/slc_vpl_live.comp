// Range pass, step 1 of 3 (VplGenerator): one invocation per (word of 32 slots, class, kind) writes the
// mask of the word's live generated VPLs.
//   dispatch (⌈classWords / SLC_RANGE_GROUP⌉, K², kinds) ─► rangeWords[slcRangeMaskWord(k, kind, w)]
// The three steps compact each class's live VPLs without work-group barriers (on llvmpipe a barrier
// suspends every SIMD block of a group: the scan this replaces took 131 ms of 207 at 2^20 sites).
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"

layout(local_size_x = SLC_RANGE_GROUP) in;

void main() {
    uint word = gl_GlobalInvocationID.x, k = gl_GlobalInvocationID.y, kind = gl_GlobalInvocationID.z;
    SlcClassRange range = classRanges[k];
    if (word * 32u >= range.slots) {
        if (word < slcFrame.classWords) rangeWords[slcRangeMaskWord(k, kind, word, slcFrame.classWords)] = 0u;
        return;
    }
    uint mask = 0u;
    for (uint j = 0u; j < 32u && word * 32u + j < range.slots; ++j) {
        uint slot = range.first + word * 32u + j;
        bool live = kind == SLC_KIND_GLOSSY ? slcPackedLive(rawGlossyVpls[slot]) : slcPackedLive(rawDiffuseVpls[slot]);
        if (live) mask |= 1u << j;
    }
    rangeWords[slcRangeMaskWord(k, kind, word, slcFrame.classWords)] = mask;
}
