// The stored record (SlcPackedVpl): packing a VPL and decoding it again, bound included.
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>.
#ifndef SLC_RECORD_GLSL
#define SLC_RECORD_GLSL

#include "common/slc_bounds.glsl"

// ---- the stored record (SlcPackedVpl) ----
// Octahedral coordinates of a unit vector (|p.x| + |p.y| ≤ 1), kept as two float32, and back: the
// round trip moves a vector by ~1e-7 rad, and every pass decodes the same bits to the same vector.
SLC_FN vec2 slcOctEncode(vec3 n) {
    float s = max(abs(n.x) + abs(n.y) + abs(n.z), 1.0e-30f);
    vec2 p = vec2(n.x, n.y) / s;
    if (n.z >= 0.0f) return p;
    return vec2((1.0f - abs(p.y)) * (p.x >= 0.0f ? 1.0f : -1.0f), (1.0f - abs(p.x)) * (p.y >= 0.0f ? 1.0f : -1.0f));
}
SLC_FN vec3 slcOctDecode(vec2 p) {
    precise vec3 v = vec3(p.x, p.y, 1.0f - abs(p.x) - abs(p.y));
    precise float t = max(-v.z, 0.0f);
    v.x += v.x >= 0.0f ? -t : t;
    v.y += v.y >= 0.0f ? -t : t;
    return normalize(v);
}
SLC_FN vec3 slcBitsToVec3(uint x, uint y, uint z) { return vec3(uintBitsToFloat(x), uintBitsToFloat(y), uintBitsToFloat(z)); }

// The record of a VPL whose position, normal, ω_i, Φ, range, α and its kind's colour (ρ or F0) and site
// are set (the generator's raw VPLs: range 0); live sets SLC_VPL_LIVE.
SLC_FN SlcPackedVpl slcPackVpl(SlcVpl v, bool live) {
    uint kind = uint(v.positionKind.w);
    bool glossy = kind == SLC_KIND_GLOSSY;
    vec2 n = slcOctEncode(vec3(v.normalSite));
    vec2 wi = slcOctEncode(vec3(v.wiXi));
    vec3 colour = glossy ? vec3(v.f0) : vec3(v.albedoAlpha);
    SlcPackedVpl p;
    p.positionId = uvec4(floatBitsToUint(v.positionKind.x), floatBitsToUint(v.positionKind.y),
                         floatBitsToUint(v.positionKind.z), slcVplId(uint(v.normalSite.w), kind) | (live ? SLC_VPL_LIVE : 0u));
    p.directions = uvec4(floatBitsToUint(n.x), floatBitsToUint(n.y), floatBitsToUint(wi.x), floatBitsToUint(wi.y));
    p.fluxRange = uvec4(floatBitsToUint(v.fluxRange.x), floatBitsToUint(v.fluxRange.y), floatBitsToUint(v.fluxRange.z),
                        floatBitsToUint(v.fluxRange.w));
    p.alphaColor = uvec4(floatBitsToUint(glossy ? v.albedoAlpha.w : 1.0f), floatBitsToUint(colour.x),
                         floatBitsToUint(colour.y), floatBitsToUint(colour.z));
    return p;
}
SLC_FN bool slcPackedLive(SlcPackedVpl p) { return (p.positionId.w & SLC_VPL_LIVE) != 0u; }
SLC_FN uint slcPackedKind(SlcPackedVpl p) { return (p.positionId.w & ~SLC_VPL_LIVE) % SLC_KIND_COUNT; }
SLC_FN uint slcPackedSite(SlcPackedVpl p) { return (p.positionId.w & ~SLC_VPL_LIVE) / SLC_KIND_COUNT; }

// The VPL a record of the given kind stores (slcPackedKind(p) == kind), with ξ = slcVplXi(seed, id) and the
// bound of its decoded values. A pass that knows the kind at compile time passes it, so that the compiler
// keeps only that kind's code.
SLC_FN SlcVpl slcUnpackVplOfKind(SlcPackedVpl p, uint seed, uint kind) {
    uint id = slcVplId(slcPackedSite(p), kind);
    bool glossy = kind == SLC_KIND_GLOSSY;
    vec3 n = slcOctDecode(vec2(uintBitsToFloat(p.directions.x), uintBitsToFloat(p.directions.y)));
    vec3 wi = slcOctDecode(vec2(uintBitsToFloat(p.directions.z), uintBitsToFloat(p.directions.w)));
    vec3 colour = slcBitsToVec3(p.alphaColor.y, p.alphaColor.z, p.alphaColor.w);
    float live = slcPackedLive(p) ? 1.0f : 0.0f;
    SlcVpl v;
    v.positionKind = vec4(slcBitsToVec3(p.positionId.x, p.positionId.y, p.positionId.z), float(kind));
    v.normalSite = vec4(n, float(slcPackedSite(p)));
    v.wiXi = vec4(wi, slcVplXi(seed, id));
    v.fluxRange = vec4(slcBitsToVec3(p.fluxRange.x, p.fluxRange.y, p.fluxRange.z), uintBitsToFloat(p.fluxRange.w));
    v.albedoAlpha = glossy ? vec4(0.0f, 0.0f, 0.0f, uintBitsToFloat(p.alphaColor.x)) : vec4(colour, 1.0f);
    v.f0 = glossy ? vec4(colour, live) : vec4(0.0f, 0.0f, 0.0f, live);
    return slcWithBound(v);
}
SLC_FN SlcVpl slcUnpackVpl(SlcPackedVpl p, uint seed) { return slcUnpackVplOfKind(p, seed, slcPackedKind(p)); }

// The record with the range the range pass drew (every other word as the generator wrote it).
SLC_FN SlcPackedVpl slcPackedWithRange(SlcPackedVpl p, float range) {
    p.fluxRange.w = floatBitsToUint(range);
    return p;
}

#endif  // SLC_RECORD_GLSL
