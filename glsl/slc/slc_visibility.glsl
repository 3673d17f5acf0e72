// The shadow ray's traversal (Settings::visibility = Exact): an any-hit walk of the module's BVH over the
// host's triangles (FrameInputs::geometry; layout and tests in common/slc_visibility.glsl). Included by
// slc_specular.glsl, where the one evaluation of every shading pass (slcEvaluateAt) calls slcVisible, in
// programs built with SLC_VISIBILITY 1; without it nothing here exists.
#ifndef SLC_VISIBILITY_TRAVERSAL_GLSL
#define SLC_VISIBILITY_TRAVERSAL_GLSL
#include "common/slc_shared.glsl"
#include "slc/slc_frame.glsl"

layout(binding = SLC_UNIT_BVH_NODES) uniform samplerBuffer slcBvhNodes;
layout(binding = SLC_UNIT_BVH_TRIANGLES) uniform samplerBuffer slcBvhTriangles;

// The host's occlusion hook (ContextDesc::occlusionGlsl): whether the triangle `primitive` blocks light at
// the hit (barycentrics of its second and third vertex). Opaque by default. What it may read of the host's:
// FrameInputs::occlusion's two textures, here (and the frame's uniforms).
layout(binding = SLC_UNIT_OCCLUSION_DATA) uniform samplerBuffer slcOcclusionData;
layout(binding = SLC_UNIT_OCCLUSION_TEXTURES) uniform sampler2DArray slcOcclusionTextures;
#include "slc/host_occlusion.glsl"

// The nodes this invocation's walks visited (SLC_COUNTER_BVH_NODES, with counters), and the iterations of
// their loops, nodes and triangles (what llvmpipe's loop limit counts; slc_shade_exhaustive.comp).
uint slcVisitedNodes = 0u;
uint slcWalkIterations = 0u;

// Whether any triangle crosses the ray's segment: an any-hit query, so children go in stored order and the
// walk stops at the first hit the host's hook accepts.
bool slcOccluded(SlcShadowRay ray) {
    if (!(ray.tMax > 0.0)) return false;
    SlcWatertightRay w = slcWatertightRay(ray);
    vec3 inverse = slcRayInverse(ray.direction);
    uint stack[SLC_BVH_MAX_DEPTH];
    int depth = 0;
    uint node = 0u;
    for (;;) {
        ++slcVisitedNodes;
        ++slcWalkIterations;
        vec4 lo = texelFetch(slcBvhNodes, int(node) * SLC_BVH_NODE_TEXELS);
        vec4 hi = texelFetch(slcBvhNodes, int(node) * SLC_BVH_NODE_TEXELS + 1);
        if (slcRayHitsBox(ray.origin, inverse, ray.tMax, lo.xyz, hi.xyz)) {
            uint first = floatBitsToUint(lo.w);
            uint count = floatBitsToUint(hi.w);
            if (count == 0u) {
                stack[depth++] = first + 1u;
                node = first;
                continue;
            }
            for (uint i = first; i < first + count; ++i) {
                ++slcWalkIterations;
                int texel = int(i) * SLC_BVH_TRIANGLE_TEXELS;
                vec4 a = texelFetch(slcBvhTriangles, texel);
                vec4 b = texelFetch(slcBvhTriangles, texel + 1);
                vec3 c = texelFetch(slcBvhTriangles, texel + 2).xyz;
                SlcTriangleHit hit = slcRayHitsTriangle(w, a.xyz, b.xyz, c);
                if (hit.hit && (b.w == 0.0 || slcOccludes(floatBitsToUint(a.w), hit.barycentrics))) return true;
            }
        }
        if (depth == 0) return false;
        node = stack[--depth];
    }
    return false;
}

// V(x, x_v) for a receiver at x (normal n_x) and a VPL at x_v (normal n_v), by the shadow-ray convention.
bool slcVisible(vec3 x, vec3 nx, vec3 xv, vec3 nv) {
    return !slcOccluded(slcShadowRay(x, nx, xv, nv, slcFrame.visibilityEpsilon));
}
#endif
