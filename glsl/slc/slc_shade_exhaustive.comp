// `reference` and `nocull`: every pixel evaluates every live VPL of its interleave class through
// slcEvaluateVpl. SLC_ROULETTE 0 = reference (exact), 1 = nocull (the roulette estimator, no culling).
// SLC_COUNTERS 1 also counts, per pixel, the VPLs evaluated (positives) and those passing the roulette test.
#include "common/slc_shared.glsl"
#define SLC_USES_VPLS
#define SLC_USES_CLASS_RANGES
#define SLC_USES_COUNTERS
#include "slc/slc_buffers.glsl"
#include "slc/slc_surface.glsl"
#include "slc/slc_specular.glsl"

#ifndef SLC_ROULETTE
#define SLC_ROULETTE 1
#endif
#ifndef SLC_COUNTERS
#define SLC_COUNTERS 0
#endif

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform writeonly image2D outIrradiance;
// Split kinds: the glossy VPLs' part of E (and of L_s, slcStoreGlossySpecular) goes apart.
layout(rgba32f, binding = SLC_IMAGE_GLOSSY_OUTPUT) uniform writeonly image2D outGlossyIrradiance;

#if SLC_VISIBILITY
// With visibility the frame is shaded in regions, one dispatch each (method_exhaustive.cpp): the region's
// first pixel.
uniform ivec2 regionOffset;
#endif

void main() {
#if SLC_VISIBILITY
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy) + regionOffset;
#else
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
#endif
    if (any(greaterThanEqual(pixel, slcSize))) return;
    SlcSurface surface = slcDecodeSurface(pixel);
    vec3 sum = vec3(0.0), specular = vec3(0.0);
    // With split kinds the diffuse VPLs' sums, once the glossy ones start from zero; without, the glossy
    // VPLs add on to the diffuse ones' (the order of every other method).
    bool split = slcFrame.splitKinds != 0u;
    vec3 diffuseSum = vec3(0.0), diffuseSpecular = vec3(0.0);
    uint positives[SLC_KIND_COUNT], evaluated[SLC_KIND_COUNT], passed[SLC_KIND_COUNT];
    for (uint kind = 0u; kind < SLC_KIND_COUNT; ++kind) positives[kind] = evaluated[kind] = passed[kind] = 0u;
    if (surface.valid) {
        SlcClassRange range = classRanges[slcPixelClass(pixel, slcFrame.interleave)];
        SlcReceiverLobe lobe = slcReceiverLobe(surface, range);
        for (uint kind = 0u; kind < SLC_KIND_COUNT; ++kind) {
            if (split && kind == SLC_KIND_GLOSSY) {
                diffuseSum = sum, diffuseSpecular = specular;
                sum = specular = vec3(0.0);
            }
            if ((kind == SLC_KIND_DIFFUSE ? slcFrame.shadeDiffuse : slcFrame.shadeGlossy) == 0u) continue;
            uint base = range.first[kind];
            uint live = range.live[kind];
            for (uint i = 0u; i < live; ++i) {
                SlcEvaluation e = slcEvaluateAt(slcLoadVpl(kind, base + i), surface, lobe, SLC_ROULETTE != 0,
                                                SLC_PIXEL_TESTS != 0, pixel);
                sum += e.irradiance;
                specular += slcSpecularOf(e, lobe);
                evaluated[kind] += e.evaluated ? 1u : 0u;
                passed[kind] += e.passed ? 1u : 0u;
            }
            positives[kind] += live;
        }
    }
    if (split) {
        imageStore(outIrradiance, pixel, vec4(diffuseSum, 1.0));
        slcStoreSpecular(pixel, diffuseSpecular);
        imageStore(outGlossyIrradiance, pixel, vec4(sum, 1.0));
        slcStoreGlossySpecular(pixel, specular);
    } else {
        imageStore(outIrradiance, pixel, vec4(sum, 1.0));
        slcStoreSpecular(pixel, specular);
    }
#if SLC_COUNTERS
    uint index = uint(pixel.y * slcSize.x + pixel.x) * SLC_COUNTERS_PER_PIXEL;
    for (uint kind = 0u; kind < SLC_KIND_COUNT; ++kind) {
        counters[index + slcCounterSlot(kind, 0u)] = positives[kind];
        counters[index + slcCounterSlot(kind, 1u)] = passed[kind];
        counters[index + slcCounterSlot(kind, 2u)] = evaluated[kind];
    }
    counters[index + SLC_COUNTER_GEOMETRY] = surface.valid ? 1u : 0u;
#if SLC_VISIBILITY
    counters[index + SLC_COUNTER_RAYS] += slcTracedRays;
    counters[index + SLC_COUNTER_BVH_NODES] += slcVisitedNodes;
#endif
#endif
}
