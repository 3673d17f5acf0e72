// Range pass, step 2 of 2: one invocation per (slot of its class, class, kind). A live VPL goes to its
// class's front, after the live ones before it (its word's offset and the live bits below it in the word's
// mask: a stable compaction, so the VPL order and every sum over it are deterministic), with the random
// range of its decoded values and ξ = hash(seed, VPL id); the bound is derived where a record is decoded.
//   dispatch (⌈most class slots / SLC_RANGE_GROUP⌉, K², kinds) ─► diffuseVpls / glossyVpls
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"

layout(local_size_x = SLC_RANGE_GROUP) in;

void main() {
    uint i = gl_GlobalInvocationID.x, k = gl_GlobalInvocationID.y, kind = gl_GlobalInvocationID.z;
    SlcClassRange range = classRanges[k];
    if (i >= range.slots) return;
    uint word = i / 32u, bit = i % 32u;
    uint mask = rangeWords[slcRangeMaskWord(k, kind, word, slcFrame.classWords)];
    if ((mask & (1u << bit)) == 0u) return;
    uint at = range.first + rangeWords[slcRangeOffsetWord(k, kind, word, slcFrame.classWords, slcFrame.classCount)] +
              uint(bitCount(mask & ((1u << bit) - 1u)));
    SlcPackedVpl p;
    if (kind == SLC_KIND_GLOSSY)
        p = rawGlossyVpls[range.first + i];
    else
        p = rawDiffuseVpls[range.first + i];
    SlcVpl v = slcUnpackVpl(p, slcFrame.seed);
    SlcPackedVpl ranged = slcPackedWithRange(p, slcAssignRange(v, slcFrame.delta, v.wiXi.w).fluxRange.w);
    if (kind == SLC_KIND_GLOSSY)
        glossyVpls[at] = ranged;
    else
        diffuseVpls[at] = ranged;
}
