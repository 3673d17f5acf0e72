// Shared-header functions that only the module's CPU tests call: the baseline spheres of the glossy VPL,
// the exact range towards a direction, a tile region from an NDC rectangle, one VPL's tile tests from its
// decoded form. Written in the shared header's C++/GLSL dialect over <slc/shared.h>, but kept out of the
// production GLSL (no pass needs them).
#pragma once

#include <slc/shared.h>

namespace slc::shared {

#define SLC_FN inline
// Baseline "bounding sphere centred at the VPL": radius r/α.
SLC_FN SlcSphere slcGlossyCenteredSphere(vec3 position, float alpha, float r) {
    SlcSphere s;
    s.center = position;
    s.radius = r / alpha;
    return s;
}
// Baseline "tighter sphere enclosing the ellipsoid": the spheroid's centre, radius a.
SLC_FN SlcSphere slcGlossyTightSphere(SlcSpheroid e) {
    SlcSphere s;
    s.center = e.center;
    s.radius = e.a;
    return s;
}

// The exact range towards ω_o: l_max = sqrt(max_c I_c(ω_o) / (δ ξ)).
SLC_FN float slcExactRange(SlcVpl v, vec3 wo, float delta) {
    return sqrt(slcMax3(slcVplIntensity(v, wo))) * inversesqrt(delta * v.wiXi.w);
}

// The region of the view-space frustum through the NDC rectangle [ndcMin, ndcMax] between depths d0 ≤ d1.
SLC_FN SlcRegion slcMakeRegion(mat4 inverseProj, vec2 ndcMin, vec2 ndcMax, float d0, float d1) {
    vec3 rays[4];
    for (int i = 0; i < 4; ++i) {
        vec2 ndc = vec2((i == 1 || i == 2) ? ndcMax.x : ndcMin.x, (i >= 2) ? ndcMax.y : ndcMin.y);
        vec4 p = inverseProj * vec4(ndc.x, ndc.y, -1.0f, 1.0f);
        vec3 q = vec3(p) / p.w;
        rays[i] = q / (-q.z);  // the ray's point at depth 1
    }
    return slcMakeRegionFromRays(rays, d0, d1);
}

// The tests for one VPL, as the CPU tests call them (the passes make the SlcCullBound once per frame).
SLC_FN bool slcVplInRegion(SlcVpl v, mat4 view, int bound, SlcRegion region) {
    return slcCullBoundInRegion(slcMakeCullBound(v, view, bound), region);
}
SLC_FN bool slcVplInPyramid(SlcVpl v, mat4 view, int bound, SlcRegion region) {
    return slcCullBoundInPyramid(slcMakeCullBound(v, view, bound), region);
}
#undef SLC_FN

}  // namespace slc::shared
