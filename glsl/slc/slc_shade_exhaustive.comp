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
#if SLC_VISIBILITY
// With visibility a pixel's evaluations each walk the BVH, and a pixel of `reference` evaluates every VPL of
// its class: far more loop iterations than one invocation may run on llvmpipe, which ends every loop of an
// invocation after 65,535 iterations in all (LP_MAX_TGSI_LOOP_ITERATIONS), leaving the sum short without a
// word. So the pass resumes: each dispatch continues every unfinished pixel's running sums (kept in the
// outputs themselves, so the sum is the one-loop sum bit for bit) for about SLC_EXHAUSTIVE_LOOP_BUDGET loop
// iterations, records where it stopped, and counts the pixels left; the host dispatches again until none is
// (method_exhaustive.cpp). The budget is per invocation and the SIMD lanes of llvmpipe's 8-wide vectors
// share the limit, hence an eighth of it, less a margin for the pass's own loops.
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform image2D outIrradiance;
layout(rgba32f, binding = SLC_IMAGE_GLOSSY_OUTPUT) uniform image2D outGlossyIrradiance;
// Per pixel: the evaluations done so far (SLC_EXHAUSTIVE_DONE once finished); after them, the number of
// pixels this dispatch left unfinished.
layout(std430, binding = SLC_BINDING_METHOD_OWN) buffer SlcExhaustiveProgress { uint slcProgress[]; };
const uint SLC_EXHAUSTIVE_DONE = 0xffffffffu;
const uint SLC_EXHAUSTIVE_LOOP_BUDGET = 6144u;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    uint index = uint(pixel.y * slcSize.x + pixel.x);
    uint done = slcProgress[index];
    if (done == SLC_EXHAUSTIVE_DONE) return;
    SlcSurface surface = slcDecodeSurface(pixel);
    bool split = slcFrame.splitKinds != 0u;
    SlcClassRange range = classRanges[slcPixelClass(pixel, slcFrame.interleave)];
    // The evaluations in order: the diffuse VPLs, then the glossy ones (each kind only when shaded).
    uint lives[SLC_KIND_COUNT];
    for (uint kind = 0u; kind < SLC_KIND_COUNT; ++kind)
        lives[kind] = surface.valid && (kind == SLC_KIND_DIFFUSE ? slcFrame.shadeDiffuse : slcFrame.shadeGlossy) != 0u
                          ? range.live[kind]
                          : 0u;
    uint total = lives[SLC_KIND_DIFFUSE] + lives[SLC_KIND_GLOSSY];
    if (done == 0u) {  // the first dispatch: every sum starts at zero
        imageStore(outIrradiance, pixel, vec4(0.0, 0.0, 0.0, 1.0));
        slcStoreSpecular(pixel, vec3(0.0));
        if (split) {
            imageStore(outGlossyIrradiance, pixel, vec4(0.0, 0.0, 0.0, 1.0));
            slcStoreGlossySpecular(pixel, vec3(0.0));
        }
#if SLC_COUNTERS
        counters[index * SLC_COUNTERS_PER_PIXEL + SLC_COUNTER_GEOMETRY] = surface.valid ? 1u : 0u;
#endif
    }
    SlcReceiverLobe lobe = slcReceiverLobe(surface, range);
    uint g = done;
    while (g < total) {
        // This kind's running sums: the glossy part's own with split kinds, else the one output.
        uint kind = g < lives[SLC_KIND_DIFFUSE] ? SLC_KIND_DIFFUSE : SLC_KIND_GLOSSY;
        uint first = kind == SLC_KIND_DIFFUSE ? 0u : lives[SLC_KIND_DIFFUSE];
        bool apart = split && kind == SLC_KIND_GLOSSY;
        vec3 sum = apart ? imageLoad(outGlossyIrradiance, pixel).rgb : imageLoad(outIrradiance, pixel).rgb;
        vec3 specular = apart ? slcLoadGlossySpecular(pixel) : slcLoadSpecular(pixel);
        uint positives = 0u, evaluated = 0u, passed = 0u;
        for (; g < first + lives[kind] && slcWalkIterations + g - done < SLC_EXHAUSTIVE_LOOP_BUDGET; ++g) {
            SlcEvaluation e = slcEvaluateAt(slcLoadVpl(kind, range.first[kind] + g - first), surface, lobe,
                                            SLC_ROULETTE != 0, SLC_PIXEL_TESTS != 0, pixel);
            sum += e.irradiance;
            specular += slcSpecularOf(e, lobe);
            ++positives;
            evaluated += e.evaluated ? 1u : 0u;
            passed += e.passed ? 1u : 0u;
        }
        if (apart) {
            imageStore(outGlossyIrradiance, pixel, vec4(sum, 1.0));
            slcStoreGlossySpecular(pixel, specular);
        } else {
            imageStore(outIrradiance, pixel, vec4(sum, 1.0));
            slcStoreSpecular(pixel, specular);
        }
#if SLC_COUNTERS
        uint slots = index * SLC_COUNTERS_PER_PIXEL;
        counters[slots + slcCounterSlot(kind, 0u)] += positives;
        counters[slots + slcCounterSlot(kind, 1u)] += passed;
        counters[slots + slcCounterSlot(kind, 2u)] += evaluated;
#endif
        if (slcWalkIterations + g - done >= SLC_EXHAUSTIVE_LOOP_BUDGET) break;
    }
#if SLC_COUNTERS
    counters[index * SLC_COUNTERS_PER_PIXEL + SLC_COUNTER_RAYS] += slcTracedRays;
    counters[index * SLC_COUNTERS_PER_PIXEL + SLC_COUNTER_BVH_NODES] += slcVisitedNodes;
#endif
    slcProgress[index] = g >= total ? SLC_EXHAUSTIVE_DONE : g;
    if (g < total) atomicAdd(slcProgress[uint(slcSize.x * slcSize.y)], 1u);
}
#else
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform writeonly image2D outIrradiance;
// Split kinds: the glossy VPLs' part of E (and of L_s, slcStoreGlossySpecular) goes apart.
layout(rgba32f, binding = SLC_IMAGE_GLOSSY_OUTPUT) uniform writeonly image2D outGlossyIrradiance;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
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
#endif
}
#endif  // SLC_VISIBILITY
