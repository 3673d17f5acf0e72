// Storage blocks shared by the module's passes (layouts in common/slc_layouts.glsl and tiled/slc_tiled_layout.glsl, bindings in common/slc_abi.glsl).
#ifndef SLC_BUFFERS_GLSL
#define SLC_BUFFERS_GLSL
#include "slc/slc_frame.glsl"
// A program declares only the blocks it reads or writes: it defines the SLC_USES_* it needs before the
// first include of this file. Drivers count every declared std430 block against their per-stage limit
// (16 on llvmpipe), used or not, and a windowed program (SLC_VPL_WINDOWED) has up to 8 VPL blocks.
//   SLC_USES_VPLS        diffuseVpls, glossyVpls: slcLoadPackedVpl, slcLoadVpl, slcStoreVpl
//   SLC_USES_RAW_VPLS    rawDiffuseVpls, rawGlossyVpls: slcLoadRawVpl, slcStoreRawVpl
//   SLC_ONLY_DIFFUSE_VPLS, SLC_ONLY_GLOSSY_VPLS   optional, with either: only that kind's VPL blocks (the
//                        accessors then ignore their kind)
//   SLC_USES_CLASS_RANGES, SLC_USES_SLOT_SITES, SLC_USES_COUNTERS, SLC_USES_TILE_LISTS, SLC_USES_COARSE_MASKS,
//   SLC_USES_TILE_EXTENTS, SLC_USES_CULL_BOUNDS (with slcLoadCullBound*), SLC_USES_RANGE_WORDS
#if !defined(SLC_ONLY_GLOSSY_VPLS)
#define SLC_DECLARES_DIFFUSE_VPLS
#endif
#if !defined(SLC_ONLY_DIFFUSE_VPLS)
#define SLC_DECLARES_GLOSSY_VPLS
#endif
// Each kind's VPLs in a buffer of its own (a storage block holds 2^21 sites of one kind on llvmpipe; beyond,
// the windows below).
#if defined(SLC_USES_VPLS) && defined(SLC_DECLARES_DIFFUSE_VPLS)
layout(std430, binding = SLC_BINDING_DIFFUSE_VPLS) buffer SlcDiffuseVplBlock { SlcPackedVpl diffuseVpls[]; };
#endif
#if defined(SLC_USES_VPLS) && defined(SLC_DECLARES_GLOSSY_VPLS)
layout(std430, binding = SLC_BINDING_GLOSSY_VPLS) buffer SlcGlossyVplBlock { SlcPackedVpl glossyVpls[]; };
#endif
#if defined(SLC_USES_RAW_VPLS) && defined(SLC_DECLARES_DIFFUSE_VPLS)
layout(std430, binding = SLC_BINDING_RAW_DIFFUSE_VPLS) buffer SlcRawDiffuseVplBlock { SlcPackedVpl rawDiffuseVpls[]; };
#endif
#if defined(SLC_USES_RAW_VPLS) && defined(SLC_DECLARES_GLOSSY_VPLS)
layout(std430, binding = SLC_BINDING_RAW_GLOSSY_VPLS) buffer SlcRawGlossyVplBlock { SlcPackedVpl rawGlossyVpls[]; };
#endif
#ifdef SLC_USES_CLASS_RANGES
layout(std430, binding = SLC_BINDING_CLASS_RANGES) buffer SlcClassRangeBlock { SlcClassRange classRanges[]; };
#endif
#ifdef SLC_USES_SLOT_SITES
layout(std430, binding = SLC_BINDING_SLOT_SITES) readonly buffer SlcSlotSiteBlock { uint slotSites[]; };
#endif
#ifdef SLC_USES_COUNTERS
layout(std430, binding = SLC_BINDING_COUNTERS) buffer SlcCounterBlock { uint counters[]; };
#endif
#ifdef SLC_USES_TILE_LISTS
layout(std430, binding = SLC_BINDING_TILE_LISTS) buffer SlcTileListBlock { uint tileLists[]; };
#endif
#ifdef SLC_USES_COARSE_MASKS
layout(std430, binding = SLC_BINDING_COARSE_MASKS) buffer SlcCoarseMaskBlock { uint coarseMasks[]; };
#endif
#ifdef SLC_USES_TILE_EXTENTS
layout(std430, binding = SLC_BINDING_TILE_EXTENTS) buffer SlcTileExtentBlock { uint tileExtents[]; };
#endif
#ifdef SLC_USES_CULL_BOUNDS
layout(std430, binding = SLC_BINDING_CULL_BOUNDS) buffer SlcCullBoundBlock { SlcCullBound cullBounds[]; };
#endif
#ifdef SLC_USES_RANGE_WORDS
layout(std430, binding = SLC_BINDING_RANGE_WORDS) buffer SlcRangeWordBlock { uint rangeWords[]; };
#endif

// Record i of a VPL buffer, whose windows are the arrays a0 .. a3 (common/slc_abi.glsl: SLC_MAX_VPL_WINDOWS).
// Without SLC_VPL_WINDOWED (a buffer within one storage block, the usual case) it is a0[i] and the other
// names are never declared; with it, window i >> vplWindowShift, entry i mod 2^vplWindowShift.
#ifdef SLC_VPL_WINDOWED
#if defined(SLC_USES_VPLS) && defined(SLC_DECLARES_DIFFUSE_VPLS)
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_DIFFUSE, 1)) buffer SlcDiffuseVplWindow1 { SlcPackedVpl diffuseVpls1[]; };
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_DIFFUSE, 2)) buffer SlcDiffuseVplWindow2 { SlcPackedVpl diffuseVpls2[]; };
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_DIFFUSE, 3)) buffer SlcDiffuseVplWindow3 { SlcPackedVpl diffuseVpls3[]; };
#endif
#if defined(SLC_USES_VPLS) && defined(SLC_DECLARES_GLOSSY_VPLS)
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_GLOSSY, 1)) buffer SlcGlossyVplWindow1 { SlcPackedVpl glossyVpls1[]; };
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_GLOSSY, 2)) buffer SlcGlossyVplWindow2 { SlcPackedVpl glossyVpls2[]; };
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_GLOSSY, 3)) buffer SlcGlossyVplWindow3 { SlcPackedVpl glossyVpls3[]; };
#endif
#if defined(SLC_USES_RAW_VPLS) && defined(SLC_DECLARES_DIFFUSE_VPLS)
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_RAW_DIFFUSE, 1)) buffer SlcRawDiffuseVplWindow1 { SlcPackedVpl rawDiffuseVpls1[]; };
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_RAW_DIFFUSE, 2)) buffer SlcRawDiffuseVplWindow2 { SlcPackedVpl rawDiffuseVpls2[]; };
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_RAW_DIFFUSE, 3)) buffer SlcRawDiffuseVplWindow3 { SlcPackedVpl rawDiffuseVpls3[]; };
#endif
#if defined(SLC_USES_RAW_VPLS) && defined(SLC_DECLARES_GLOSSY_VPLS)
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_RAW_GLOSSY, 1)) buffer SlcRawGlossyVplWindow1 { SlcPackedVpl rawGlossyVpls1[]; };
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_RAW_GLOSSY, 2)) buffer SlcRawGlossyVplWindow2 { SlcPackedVpl rawGlossyVpls2[]; };
layout(std430, binding = SLC_VPL_WINDOW_BINDING(SLC_VPL_BUFFER_RAW_GLOSSY, 3)) buffer SlcRawGlossyVplWindow3 { SlcPackedVpl rawGlossyVpls3[]; };
#endif
uint slcVplWindow(uint i) { return i >> slcFrame.vplWindowShift; }
uint slcVplInWindow(uint i) { return i & ((1u << slcFrame.vplWindowShift) - 1u); }
#define SLC_VPL_LOAD(a0, a1, a2, a3, i)                                                                        \
    (slcVplWindow(i) == 0u ? a0[slcVplInWindow(i)] : slcVplWindow(i) == 1u ? a1[slcVplInWindow(i)]              \
                                                  : slcVplWindow(i) == 2u ? a2[slcVplInWindow(i)] : a3[slcVplInWindow(i)])
#define SLC_VPL_STORE(a0, a1, a2, a3, i, value)                                                                \
    switch (slcVplWindow(i)) {                                                                                 \
    case 0u: a0[slcVplInWindow(i)] = value; break;                                                             \
    case 1u: a1[slcVplInWindow(i)] = value; break;                                                             \
    case 2u: a2[slcVplInWindow(i)] = value; break;                                                             \
    default: a3[slcVplInWindow(i)] = value; break;                                                             \
    }
#else
#define SLC_VPL_LOAD(a0, a1, a2, a3, i) a0[i]
#define SLC_VPL_STORE(a0, a1, a2, a3, i, value) a0[i] = value
#endif

// The accessors' kind branch: both kinds, or the one declared.
#if defined(SLC_ONLY_GLOSSY_VPLS)
#define SLC_BY_KIND(kind, glossy, diffuse) { glossy; }
#elif defined(SLC_ONLY_DIFFUSE_VPLS)
#define SLC_BY_KIND(kind, glossy, diffuse) { diffuse; }
#else
#define SLC_BY_KIND(kind, glossy, diffuse) if ((kind) == SLC_KIND_GLOSSY) { glossy; } else { diffuse; }
#endif

#ifdef SLC_USES_VPLS
// The stored record of VPL i of a kind (an index into that kind's buffer), and the VPL it decodes to.
// With SLC_VPL_TEXELS (VplBuffers::texelReads: the buffer fits the driver's largest buffer texture) the
// record is read as SLC_VPL_TEXELS_PER_RECORD RGBA32UI texels of the same buffer at SLC_UNIT_*_VPLS: the
// same bits, but llvmpipe fetches texels 5-10x faster than it loads storage-block words, and VPL reads are
// most of every shading pass's time there. Without, it is read from the storage block (and its windows).
#ifdef SLC_VPL_TEXELS
#if defined(SLC_DECLARES_DIFFUSE_VPLS)
layout(binding = SLC_UNIT_DIFFUSE_VPLS) uniform usamplerBuffer slcDiffuseVplTexels;
#endif
#if defined(SLC_DECLARES_GLOSSY_VPLS)
layout(binding = SLC_UNIT_GLOSSY_VPLS) uniform usamplerBuffer slcGlossyVplTexels;
#endif
#define SLC_VPL_FETCH(texels, i)                                                                               \
    SlcPackedVpl(texelFetch(texels, int((i) * SLC_VPL_TEXELS_PER_RECORD)),                                    \
                 texelFetch(texels, int((i) * SLC_VPL_TEXELS_PER_RECORD + 1u)),                               \
                 texelFetch(texels, int((i) * SLC_VPL_TEXELS_PER_RECORD + 2u)),                               \
                 texelFetch(texels, int((i) * SLC_VPL_TEXELS_PER_RECORD + 3u)))
SlcPackedVpl slcLoadPackedVpl(uint kind, uint i) {
    SLC_BY_KIND(kind, return SLC_VPL_FETCH(slcGlossyVplTexels, i), return SLC_VPL_FETCH(slcDiffuseVplTexels, i))
}
#else
SlcPackedVpl slcLoadPackedVpl(uint kind, uint i) {
    SLC_BY_KIND(kind, return SLC_VPL_LOAD(glossyVpls, glossyVpls1, glossyVpls2, glossyVpls3, i),
                return SLC_VPL_LOAD(diffuseVpls, diffuseVpls1, diffuseVpls2, diffuseVpls3, i))
}
#endif
SlcVpl slcLoadVpl(uint kind, uint i) { return slcUnpackVplOfKind(slcLoadPackedVpl(kind, i), slcFrame.seed, kind); }
// The range pass's store of a ranged record.
void slcStoreVpl(uint kind, uint i, SlcPackedVpl p) {
    SLC_BY_KIND(kind, SLC_VPL_STORE(glossyVpls, glossyVpls1, glossyVpls2, glossyVpls3, i, p),
                SLC_VPL_STORE(diffuseVpls, diffuseVpls1, diffuseVpls2, diffuseVpls3, i, p))
}
#endif
#ifdef SLC_USES_RAW_VPLS
// The generator's records (slot order), which the range pass reads.
SlcPackedVpl slcLoadRawVpl(uint kind, uint i) {
    SLC_BY_KIND(kind, return SLC_VPL_LOAD(rawGlossyVpls, rawGlossyVpls1, rawGlossyVpls2, rawGlossyVpls3, i),
                return SLC_VPL_LOAD(rawDiffuseVpls, rawDiffuseVpls1, rawDiffuseVpls2, rawDiffuseVpls3, i))
}
void slcStoreRawVpl(uint kind, uint i, SlcPackedVpl p) {
    SLC_BY_KIND(kind, SLC_VPL_STORE(rawGlossyVpls, rawGlossyVpls1, rawGlossyVpls2, rawGlossyVpls3, i, p),
                SLC_VPL_STORE(rawDiffuseVpls, rawDiffuseVpls1, rawDiffuseVpls2, rawDiffuseVpls3, i, p))
}
#endif

#ifdef SLC_USES_CULL_BOUNDS
// The bounds pass writes cullBounds; the tests read the same buffer as texels at SLC_UNIT_CULL_BOUNDS
// (llvmpipe fetches texels several times faster than it loads storage words), member by member as the
// tests go: most (VPL, region) pairs stop at the boxes.
layout(binding = SLC_UNIT_CULL_BOUNDS) uniform usamplerBuffer slcCullBoundTexels;
vec4 slcCullBoundMember(uint i, uint member) {
    return uintBitsToFloat(texelFetch(slcCullBoundTexels, int(i * SLC_CULL_BOUND_TEXELS + member)));
}
void slcLoadCullBoundBoxes(uint i, inout SlcCullBound cb) {
    cb.slopes = slcCullBoundMember(i, 2u);
    cb.depths = slcCullBoundMember(i, 3u);
}
void slcLoadCullBoundVpl(uint i, inout SlcCullBound cb) {
    cb.position = slcCullBoundMember(i, 4u);
    cb.normal = slcCullBoundMember(i, 5u);
}
void slcLoadCullBoundShape(uint i, inout SlcCullBound cb) {
    cb.centreA = slcCullBoundMember(i, 0u);
    cb.axisB = slcCullBoundMember(i, 1u);
}
SlcCullBound slcLoadCullBound(uint i) {
    SlcCullBound cb;
    slcLoadCullBoundShape(i, cb);
    slcLoadCullBoundBoxes(i, cb);
    slcLoadCullBoundVpl(i, cb);
    return cb;
}
#endif
#endif
