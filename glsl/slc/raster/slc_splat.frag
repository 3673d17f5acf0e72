// `splat` [Dachsbacher & Stamminger 2006]: the back faces of each VPL's proxy, drawn into its class's
// sub-image layer with additive blending. A fragment is a receiver pixel of that class; it is empty space
// (discarded) when the receiver lies behind the proxy's back face, and otherwise evaluates the VPL through
// slcEvaluateVpl. Depth clamp keeps back faces beyond the far plane, and since back faces are drawn, a
// camera inside a proxy loses no pixel. Convex proxies give each pixel at most one back-face fragment per
// VPL, and GL blends in primitive order, so each pixel adds its VPLs in ascending order, like `nocull`.
#include "common/slc_shared.glsl"
#define SLC_USES_VPLS
#define SLC_USES_COUNTERS
#define SLC_USES_CLASS_RANGES
#include "slc/slc_buffers.glsl"
#include "slc/slc_surface.glsl"
#include "slc/slc_specular.glsl"

#ifndef SLC_COUNTERS
#define SLC_COUNTERS 0
#endif

uniform uint vplBase;
uniform ivec2 classOffset;   // (s_x, s_y)
uniform int bound;           // SLC_BOUND_* (shared with slc_proxy.vert)
uniform uint kind;

flat in uint vplIndex;
flat in uint screenQuad;   // slc_proxy.vert with SLC_SCREEN_QUAD
in vec3 viewPosition;
layout(location = 0) out vec4 outIrradiance;
#if SLC_GLOSSY_RECEIVERS
layout(location = 1) out vec4 outSpecularFragment;  // blended into the second sub-image array
#endif

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy) * slcFrame.interleave + classOffset;
    if (any(greaterThanEqual(pixel, slcSize))) discard;
    SlcSurface surface = slcDecodeSurface(pixel);
    if (!surface.valid) discard;
    SlcVpl v = slcLoadVpl(kind, vplBase + vplIndex);
    if (screenQuad != 0u) {
        // A proxy too large on screen to rasterize exactly: the receiver is tested against the bound itself.
        if (!slcInsideBound(v, bound, surface.position)) discard;
    } else {
        float receiverDepth = -(slcFrame.view * vec4(surface.position, 1.0)).z;
        // Relative slack 1e-4 so that a receiver on the back face itself is kept, and the view transform's
        // absolute rounding far from the origin.
        float slack = slcViewRoundingSlack(surface.position, slcFrame.view);
        if (-viewPosition.z < receiverDepth * (1.0 - 1e-4) - slack) discard;
    }
    SlcReceiverLobe lobe = slcReceiverLobe(surface, classRanges[slcPixelClass(pixel, slcFrame.interleave)]);
    SlcEvaluation e = slcEvaluateAt(v, surface, lobe, true, SLC_PIXEL_TESTS != 0, pixel);
#if SLC_COUNTERS
    uint index = uint(pixel.y * slcSize.x + pixel.x) * SLC_COUNTERS_PER_PIXEL;
    atomicAdd(counters[index + slcCounterSlot(kind, 0u)], 1u);
    if (e.evaluated) atomicAdd(counters[index + slcCounterSlot(kind, 2u)], 1u);
    if (e.passed) atomicAdd(counters[index + slcCounterSlot(kind, 1u)], 1u);
#if SLC_VISIBILITY
    if (e.traced) atomicAdd(counters[index + SLC_COUNTER_RAYS], 1u);
    atomicAdd(counters[index + SLC_COUNTER_BVH_NODES], slcVisitedNodes);
#endif
#endif
    outIrradiance = vec4(e.irradiance, 0.0);
#if SLC_GLOSSY_RECEIVERS
    outSpecularFragment = vec4(slcSpecularOf(e, lobe), 0.0);
#endif
}
