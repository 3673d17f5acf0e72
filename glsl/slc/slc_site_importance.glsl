// SiteSampling::Importance: what a texel's VPLs are expected to give, shared by the CDF passes
// (slc_site_cdf.comp) and the generator so that both weigh a texel alike.
//
// The texels fall into two regions: G, those whose site makes a glossy VPL (the generator's test), and D, the
// rest. Each region keeps the share of the sites it gets under uniform sampling (|G| / T of them, T texels),
// and within a region the sites follow the importance w. So the glossy VPLs are as many as with strata (they
// cost the most to cull and shade) and go where they matter: to the sharp, bright lobes. The pdf of texel t
// in region R, mixed with SLC_SITE_UNIFORM_SHARE (u) of the uniform pdf so that every texel keeps a floor:
//     p(t) = u / T + (1 − u) · a_R · w(t),   a_G = (|G| / T) / W_G,  a_D = (1 − |G| / T) / W_D
// (W_R = Σ_{t ∈ R} w(t); a_R = 0 where W_R = 0, the mass then being the other region's or the floor's).
#ifndef SLC_SITE_IMPORTANCE_GLSL
#define SLC_SITE_IMPORTANCE_GLSL
#include "slc/slc_rsm.glsl"

// A texel's importance by region: x = w where the texel is in G, y = w where it is in D, z = 1 in G (the
// count). w = flux × albedo (the diffuse VPL) + flux × F0 × min(1/α², SLC_SITE_SHARPNESS_MAX) (the glossy
// VPL), as luminance, each where `v` (slcTexelVpls(t)) says the site makes that VPL.
vec3 slcSiteImportance(SlcRsmTexel t, SlcTexelVpls v) {
    const vec3 luminance = vec3(0.2126, 0.7152, 0.0722);
    float diffuse = v.diffuse ? dot(t.flux * v.albedo, luminance) : 0.0;
    if (!v.glossy) return vec3(0.0, max(diffuse, 0.0), 0.0);
    float alpha = slcClampAlpha(t.roughness);
    float glossy = dot(t.flux * v.f0, luminance) * min(1.0 / (alpha * alpha), SLC_SITE_SHARPNESS_MAX);
    return vec3(max(diffuse + glossy, 0.0), 0.0, 1.0);
}

// The regions' scales a_G, a_D from the whole RSM's sums (W_G, W_D, |G|) and its texel count.
vec2 slcSiteRegionScales(vec3 whole, float texels) {
    float glossyShare = whole.x > 0.0 ? (whole.y > 0.0 ? whole.z / texels : 1.0) : 0.0;
    return vec2(whole.x > 0.0 ? glossyShare / whole.x : 0.0, whole.y > 0.0 ? (1.0 - glossyShare) / whole.y : 0.0);
}

// The unnormalized mass of a run of texels from its sums (Σw over G, Σw over D, count) and texel count:
// u/T per texel plus (1 − u) a_R w. The pdf of one texel is its mass over the whole RSM's.
float slcSiteMass(vec3 sums, float count, vec2 scales, float texels) {
    return SLC_SITE_UNIFORM_SHARE / texels * count + (1.0 - SLC_SITE_UNIFORM_SHARE) * (scales.x * sums.x + scales.y * sums.y);
}

#endif
