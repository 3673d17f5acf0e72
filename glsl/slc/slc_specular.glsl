// Glossy receivers (Settings::glossyReceivers): the shading passes' second output, L_s (rgba32f at
// SLC_IMAGE_SPECULAR), summed beside E from the same evaluations (slcReceiverSpecular). Programs built
// with SLC_GLOSSY_RECEIVERS 1 declare the image and compute it; without, every function here is empty
// and costs nothing.
#ifndef SLC_SPECULAR_GLSL
#define SLC_SPECULAR_GLSL
#include "slc/slc_surface.glsl"

#ifndef SLC_GLOSSY_RECEIVERS
#define SLC_GLOSSY_RECEIVERS 0
#endif
#if SLC_GLOSSY_RECEIVERS
layout(rgba32f, binding = SLC_IMAGE_SPECULAR) uniform image2D outSpecular;
#endif

// A receiver's lobe, resolved once per pixel, with what the receiver-aware roulette needs of it
// (SlcReceiver): the class's range scale S_k from its SlcClassRange, U = min(S(x), S_k). Without
// SLC_GLOSSY_RECEIVERS the receiver is slcConstantReceiver, a constant, so the evaluation's receiver branch
// folds away.
struct SlcReceiverLobe {
    vec3 normal;
    SlcReceiver receiver;
};
// The receiver as the roulette sees it, for ranges built with scale S_k (rangeScale): U = min(S(x), S_k),
// 1 when S_k is. The one resolution of the host's surface that every pass uses (the reduction, tiled's
// extents, the shading passes), so that they agree on U.
SlcReceiver slcReceiverOf(SlcSurface s, float rangeScale) {
    SlcReceiver r;
    r.towardsViewer = normalize(slcFrame.viewPosition.xyz - s.position);
    r.alpha = slcClampAlpha(clamp(s.roughness, 0.0, 1.0));
    r.f0 = clamp(s.f0, vec3(0.0), vec3(1.0));
    r.rangeScale = rangeScale;
    r.maxScale = rangeScale > 1.0 ? min(slcReceiverScaleBound(s.normal, r.towardsViewer, r.alpha, r.f0), rangeScale) : 1.0;
    return r;
}
SlcReceiverLobe slcReceiverLobe(SlcSurface s, SlcClassRange range) {
    SlcReceiverLobe r;
    r.normal = s.normal;
#if SLC_GLOSSY_RECEIVERS
    r.receiver = slcReceiverOf(s, uintBitsToFloat(range.rangeScaleBits));
#else
    r.receiver = slcConstantReceiver();
#endif
    return r;
}
// SLC_VISIBILITY: 0 off, 1 Visibility::Exact, 2 Visibility::Rays (the enum's values).
#ifndef SLC_VISIBILITY
#define SLC_VISIBILITY 0
#endif
#if SLC_VISIBILITY
#include "slc/slc_visibility.glsl"
// The shadow rays this invocation traced (SLC_COUNTER_RAYS, with counters).
uint slcTracedRays = 0u;
#endif
vec3 slcSpecularOf(SlcEvaluation e, SlcReceiverLobe r);
// The one evaluation every shading pass makes of VPL v at the receiver of `pixel` (slcEvaluateVplFor), up
// to its shadow ray. With SLC_VISIBILITY 1 (Settings::visibility = Exact), a VPL that passed the roulette
// and reaches the receiver's front (E's cos θ_x, and so L_s's, non-zero) needs a shadow ray: e.traced. With
// SLC_VISIBILITY 2 (Rays) such a VPL first passes the shadow-ray roulette (common/slc_visibility.glsl):
// traced with probability q, its terms weighted 1/q here, nothing when not traced. Neither roulette's
// decision depends on V, so the estimator stays unbiased for the visible sum. Every term a ray does not
// decide is an exact zero, so a pass may add the traced terms after the others (slcTraceQueuedRays) and
// still add, in its order, what every other pass adds: every method gives nocull's image.
SlcEvaluation slcEvaluateBeforeRay(SlcVpl v, SlcSurface s, SlcReceiverLobe lobe, bool roulette, bool pixelTests,
                                   ivec2 pixel) {
    SlcEvaluation e = slcEvaluateVplFor(v, s.position, s.normal, slcFrame.delta, roulette, pixelTests, lobe.receiver,
                                        slcFrame.minDistance2);
#if SLC_VISIBILITY
    if (e.passed && slcMax3(e.incident) > 0.0 && dot(s.normal, e.towardsVpl) > 0.0) {
#if SLC_VISIBILITY == 2
        precise float contribution = max(slcMax3(e.irradiance), SLC_PI * slcMax3(slcSpecularOf(e, lobe)));
        uint id = slcVplId(uint(v.normalSite.w), uint(v.positionKind.w));
        float u = slcShadowRayNumber(slcFrame.seed, uint(pixel.x), uint(pixel.y), id);
        if (!slcShadowRayTraced(u, contribution, slcFrame.visibilityThreshold)) {
            e.irradiance = vec3(0.0);
            e.incident = vec3(0.0);
            return e;
        }
        precise float weight = slcShadowRayWeight(contribution, slcFrame.visibilityThreshold);
        if (weight != 1.0) {
            e.irradiance = min(e.irradiance * weight, vec3(SLC_MAX_CONTRIBUTION));
            e.incident = e.incident * weight;
        }
#endif
        e.traced = true;
    }
#endif
    return e;
}
// The evaluation with its shadow ray traced at once (passes that evaluate one VPL at a time: splat's
// fragments): an occluded VPL contributes nothing to E or L_s.
SlcEvaluation slcEvaluateAt(SlcVpl v, SlcSurface s, SlcReceiverLobe lobe, bool roulette, bool pixelTests, ivec2 pixel) {
    SlcEvaluation e = slcEvaluateBeforeRay(v, s, lobe, roulette, pixelTests, pixel);
#if SLC_VISIBILITY
    if (e.traced) {
        ++slcTracedRays;
        if (!slcVisible(s.position, s.normal, v.positionKind.xyz, v.normalSite.xyz)) {
            e.irradiance = vec3(0.0);
            e.incident = vec3(0.0);
        }
    }
#endif
    return e;
}
// Shadow rays a shading loop queues instead of tracing them where it evaluates (slcQueueRay), and traces
// together, in queue order, after a run of evaluations (slcTraceQueuedRays): a SIMD driver (llvmpipe, a
// GPU's warp) runs a branch's code for every lane while any lane takes it, so a walk inside the loop over
// VPLs costs each lane a walk per VPL that any neighbour traces, and the walk's code costs every lane at
// every VPL even when none does; queued, the lanes walk their rays side by side, once per run. A loop
// makes its runs as long as slcRayQueueHasRoomFor allows. Without visibility nothing is queued and these
// cost nothing.
#if SLC_VISIBILITY
const uint SLC_RAY_QUEUE_LENGTH = 64u;  // two tile-list words' VPLs
uint slcQueuedRays = 0u;
vec3 slcQueuedVplPosition[SLC_RAY_QUEUE_LENGTH];
vec3 slcQueuedVplNormal[SLC_RAY_QUEUE_LENGTH];
vec3 slcQueuedIrradiance[SLC_RAY_QUEUE_LENGTH];  // the terms V decides
#if SLC_GLOSSY_RECEIVERS
vec3 slcQueuedSpecular[SLC_RAY_QUEUE_LENGTH];
#endif
#endif
// Whether n more evaluations can queue their rays.
bool slcRayQueueHasRoomFor(uint n) {
#if SLC_VISIBILITY
    return slcQueuedRays + n <= SLC_RAY_QUEUE_LENGTH;
#else
    return true;
#endif
}
// With visibility, queues e's ray when e needs one (e.traced) with its terms, E's and L_s's (`specular`,
// slcSpecularOf(e, lobe)), and says so: the caller then adds nothing for it.
bool slcQueueRay(SlcVpl v, SlcEvaluation e, vec3 specular) {
#if SLC_VISIBILITY
    if (!e.traced) return false;
    slcQueuedVplPosition[slcQueuedRays] = v.positionKind.xyz;
    slcQueuedVplNormal[slcQueuedRays] = v.normalSite.xyz;
    slcQueuedIrradiance[slcQueuedRays] = e.irradiance;
#if SLC_GLOSSY_RECEIVERS
    slcQueuedSpecular[slcQueuedRays] = specular;
#endif
    ++slcQueuedRays;
    return true;
#else
    return false;
#endif
}
// Traces the queued rays from receiver s and adds the terms of the visible VPLs to `sum` and `specular`.
void slcTraceQueuedRays(SlcSurface s, inout vec3 sum, inout vec3 specular) {
#if SLC_VISIBILITY
    for (uint r = 0u; r < slcQueuedRays; ++r) {
        ++slcTracedRays;
        if (!slcVisible(s.position, s.normal, slcQueuedVplPosition[r], slcQueuedVplNormal[r])) continue;
        sum += slcQueuedIrradiance[r];
#if SLC_GLOSSY_RECEIVERS
        specular += slcQueuedSpecular[r];
#endif
    }
    slcQueuedRays = 0u;
#endif
}
vec3 slcSpecularOf(SlcEvaluation e, SlcReceiverLobe r) {
#if SLC_GLOSSY_RECEIVERS
    return slcReceiverSpecular(e, r.normal, r.receiver.towardsViewer, r.receiver.alpha, r.receiver.f0);
#else
    return vec3(0.0);
#endif
}
vec3 slcLoadSpecular(ivec2 pixel) {
#if SLC_GLOSSY_RECEIVERS
    return imageLoad(outSpecular, pixel).rgb;
#else
    return vec3(0.0);
#endif
}
void slcStoreSpecular(ivec2 pixel, vec3 specular) {
#if SLC_GLOSSY_RECEIVERS
    imageStore(outSpecular, pixel, vec4(specular, 1.0));
#endif
}
// Split kinds, in a pass that shades both kinds: the glossy VPLs' part of L_s (read back by the resumable
// passes of visibility).
#if SLC_GLOSSY_RECEIVERS && SLC_VISIBILITY
layout(rgba32f, binding = SLC_IMAGE_GLOSSY_SPECULAR) uniform image2D outGlossySpecular;
#elif SLC_GLOSSY_RECEIVERS
layout(rgba32f, binding = SLC_IMAGE_GLOSSY_SPECULAR) uniform writeonly image2D outGlossySpecular;
#endif
#if SLC_VISIBILITY
vec3 slcLoadGlossySpecular(ivec2 pixel) {
#if SLC_GLOSSY_RECEIVERS
    return imageLoad(outGlossySpecular, pixel).rgb;
#else
    return vec3(0.0);
#endif
}
#endif
void slcStoreGlossySpecular(ivec2 pixel, vec3 specular) {
#if SLC_GLOSSY_RECEIVERS
    imageStore(outGlossySpecular, pixel, vec4(specular, 1.0));
#endif
}
#endif
