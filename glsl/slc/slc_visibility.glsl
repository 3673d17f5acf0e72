// The shadow ray's traversal (Settings::visibility = Exact): an any-hit walk of the module's BVH over the
// host's triangles (FrameInputs::geometry; layout and tests in common/slc_visibility.glsl). Included by
// slc_specular.glsl, where the shading passes call slcVisible for the rays their one evaluation asks for
// (slcEvaluateAt, or queued: slcTraceQueuedRays), in programs built with SLC_VISIBILITY; without it nothing
// here exists.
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
// walk stops at the first hit the host's hook accepts. A hit on a triangle that asks the hook
// (GeometryMesh::opaque false) leaves the inner loop, the outer one calls the hook, and the walk resumes
// where it stopped (the rest of that leaf, then the stack): the hook's code sits outside the loop over
// nodes and triangles, since on a SIMD driver such as llvmpipe code in a branch costs every lane even when
// none takes it (the engine's alpha-mask hook inside the triangle loop doubled the rays' time of scenes
// without a mask). Nodes and triangles are visited in the same order either way.
bool slcOccluded(SlcShadowRay ray) {
    if (!(ray.tMax > 0.0)) return false;
    SlcWatertightRay w = slcWatertightRay(ray);
    vec3 inverse = slcRayInverse(ray.direction);
    uint stack[SLC_BVH_MAX_DEPTH];
    int depth = 0;
    uint node = 0u;
    bool nodesLeft = true;        // false once the stack ran empty
    uint next = 0u, end = 0u;     // the triangles of the last leaf reached that are not tested yet
    for (;;) {
        ++slcWalkIterations;
        uint primitive = 0u;
        vec2 barycentrics = vec2(0.0);
        for (;;) {
            ++slcWalkIterations;
            if (next < end) {
                int texel = int(next++) * SLC_BVH_TRIANGLE_TEXELS;
                vec4 a = texelFetch(slcBvhTriangles, texel);
                vec4 b = texelFetch(slcBvhTriangles, texel + 1);
                vec3 c = texelFetch(slcBvhTriangles, texel + 2).xyz;
                SlcTriangleHit hit = slcRayHitsTriangle(w, a.xyz, b.xyz, c);
                if (!hit.hit) continue;
                if (b.w == 0.0) return true;  // opaque: no need to ask
                primitive = floatBitsToUint(a.w);
                barycentrics = hit.barycentrics;
                break;
            }
            if (!nodesLeft) return false;
            ++slcVisitedNodes;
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
                next = first;
                end = first + count;
            }
            if (depth == 0) nodesLeft = false;
            else
                node = stack[--depth];
        }
        if (slcOccludes(primitive, barycentrics)) return true;
    }
    return false;
}

// V(x, x_v) for a receiver at x (normal n_x) and a VPL at x_v (normal n_v), by the shadow-ray convention.
bool slcVisible(vec3 x, vec3 nx, vec3 xv, vec3 nv) {
    return !slcOccluded(slcShadowRay(x, nx, xv, nv, slcFrame.visibilityEpsilon));
}
#endif
