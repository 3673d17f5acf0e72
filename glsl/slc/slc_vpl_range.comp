// Range pass, step 2 of 2: one invocation per (slot of its class, class) of one kind (glossy when
// SLC_RANGE_GLOSSY: a kind per program keeps a windowed program within 16 storage blocks, 2 × 4 windows
// and not 4 × 4). A live VPL goes to its class's front, after the live ones before it (its word's offset
// and the live bits below it in the word's mask: a stable compaction, so the VPL order and every sum over it are deterministic), with the random
// range of its decoded values and ξ = hash(seed, VPL id), for δ/S_k (S_k = 1 unless the receiver-aware
// roulette raised it, slc_receiver_scale.comp; δ/1 is δ exactly); the bound is derived where a record is decoded.
//   dispatch (⌈most class slots / SLC_RANGE_GROUP⌉ spread over rows, K², rows) per kind ─► diffuseVpls / glossyVpls
#include "common/slc_shared.glsl"
#define SLC_USES_RAW_VPLS
#define SLC_USES_VPLS
#define SLC_USES_CLASS_RANGES
#define SLC_USES_RANGE_WORDS
#if SLC_RANGE_GLOSSY
#define SLC_ONLY_GLOSSY_VPLS
#else
#define SLC_ONLY_DIFFUSE_VPLS
#endif
#include "slc/slc_buffers.glsl"

layout(local_size_x = SLC_RANGE_GROUP) in;

void main() {
    uint i = slcSpreadIndex(gl_GlobalInvocationID.x, gl_GlobalInvocationID.z, gl_NumWorkGroups.x * gl_WorkGroupSize.x);
    uint k = gl_GlobalInvocationID.y;
    const uint kind = SLC_RANGE_GLOSSY != 0 ? SLC_KIND_GLOSSY : SLC_KIND_DIFFUSE;
    // A glossy group's VPLs are compacted once, by its canonical class.
    if (kind == SLC_KIND_GLOSSY && uint(slcCanonicalClass(int(k), slcFrame.interleave, slcFrame.glossyInterleave)) != k) return;
    SlcClassRange range = classRanges[k];
    if (i >= range.slots[kind]) return;
    uint word = i / 32u, bit = i % 32u;
    uint mask = rangeWords[slcRangeMaskWord(k, kind, word, slcFrame.classWords)];
    if ((mask & (1u << bit)) == 0u) return;
    uint at = range.first[kind] + rangeWords[slcRangeOffsetWord(k, kind, word, slcFrame.classWords, slcFrame.classCount)] +
              uint(bitCount(mask & ((1u << bit) - 1u)));
    SlcPackedVpl p = slcLoadRawVpl(kind, range.first[kind] + i);
    SlcVpl v = slcUnpackVpl(p, slcFrame.seed);
    slcStoreVpl(kind, at, slcPackedWithRange(p, slcAssignRange(v, slcFrame.delta / uintBitsToFloat(range.rangeScaleBits), v.wiXi.w).fluxRange.w));
}
