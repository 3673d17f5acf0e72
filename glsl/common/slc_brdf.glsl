// The GGX microfacet BRDF and the VPLs' radiant intensities (docs/derivations.md §1.2, §1.4).
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>.
#ifndef SLC_BRDF_GLSL
#define SLC_BRDF_GLSL

#include "common/slc_layouts.glsl"

SLC_FN float slcMax3(vec3 v) { return max(v.x, max(v.y, v.z)); }
SLC_FN float slcPow5(float x) { float x2 = x * x; return x2 * x2 * x; }
SLC_FN float slcClampAlpha(float roughness) { return clamp(roughness * roughness, SLC_ALPHA_MIN, 1.0f); }

// ---- patch lobes (GlossyVpls::Patch; docs/derivations.md §4) ----
// A glossy VPL stands for the RSM texels of its patch; their normals spread around their mean, and the
// patch reflects like one surface whose microfacet slopes are the texel's convolved with that spread. With
// meanLength = |Σ w_i n_i| / Σ w_i (1 for a flat patch), the spread's E[θ²] ≈ 2 (1 − meanLength), and a
// Gaussian slope spread adds to the squared roughness of the lobe it convolves (Beckmann's, which GGX
// matches at its peak): α'² = α² + SLC_PATCH_SPREAD_GAIN · (1 − meanLength), clamped to 1.
const float SLC_PATCH_SPREAD_GAIN = 2.0f;
SLC_FN float slcPatchAlpha(float alpha, float meanLength) {
    float spread = SLC_PATCH_SPREAD_GAIN * max(1.0f - min(meanLength, 1.0f), 0.0f);
    return min(sqrt(alpha * alpha + spread), 1.0f);
}
// The patch a site's VPL reads its normals from: at most this many texels a side of its stratum cell
// (strided beyond), so that generation costs the same for few sites on a large RSM.
const int SLC_PATCH_TAPS_PER_SIDE = 4;

// ---- GGX (docs/derivations.md §1.2, §1.4) ----
// D from the half vector's cos and sin², in the cancellation-free form α² / (π (sin² + α² cos²)²); the
// bracket is a convex combination of 1 and α², so it never falls below α².
SLC_FN float slcGgxD(float alpha, float cosH, float sin2H) {
    float a2 = alpha * alpha;
    float t = sin2H + a2 * cosH * cosH;
    return a2 / (SLC_PI * t * t);
}
// Smith Λ for GGX: (−1 + sqrt(1 + α² tan²θ)) / 2, written without tan: (s/|cos| − 1) / 2.
SLC_FN float slcSmithLambda(float alpha, float cosTheta) {
    float c = max(abs(cosTheta), 1.0e-30f);
    float s = sqrt(alpha * alpha + (1.0f - alpha * alpha) * c * c);
    return 0.5f * (s / c - 1.0f);
}
// G1^dist(ω)/|cos θ| = 2 / (|cos θ| + sqrt(α² + (1−α²) cos²θ)): no division by cos θ, → 2/α at grazing.
SLC_FN float slcG1DistOverCos(float alpha, float cosTheta) {
    float c = abs(cosTheta);
    return 2.0f / (c + sqrt(alpha * alpha + (1.0f - alpha * alpha) * c * c));
}
SLC_FN vec3 slcSchlick(vec3 f0, float cosD) {
    return f0 + (vec3(1.0f) - f0) * slcPow5(1.0f - clamp(cosD, 0.0f, 1.0f));
}
// F_max(ω_i): Schlick at the smallest ω_h·ω_i an upper-hemisphere ω_o allows, cos(π/4 + θ_i/2), written
// with half-angle identities (no acos).
SLC_FN vec3 slcFresnelMax(vec3 f0, float cosI) {
    float c = clamp(cosI, 0.0f, 1.0f);
    float minCosD = (sqrt(0.5f * (1.0f + c)) - sqrt(0.5f * (1.0f - c))) * 0.707106781186548f;
    return slcSchlick(f0, minCosD);
}

// Radiant intensity of a glossy VPL towards ω_o: Φ·f_GGX(ω_i, ω_o)·cos θ_o with Schlick F and
// height-correlated Smith G2, in the form f·cos θ_o = F·D·z_o / (2 (s_i z_o + s_o z_i)).
SLC_FN vec3 slcGlossyIntensity(vec3 n, vec3 wi, vec3 wo, float alpha, vec3 f0, vec3 flux) {
    float zo = dot(n, wo);
    float zi = dot(n, wi);
    if (zo <= 0.0f || zi <= 0.0f) return vec3(0.0f);
    vec3 h = normalize(wi + wo);  // |ω_i + ω_o| > 0: both have positive z
    float cosH = dot(n, h);
    vec3 nxh = cross(n, h);
    float d = slcGgxD(alpha, cosH, dot(nxh, nxh));
    float a2 = alpha * alpha;
    float si = sqrt(a2 + (1.0f - a2) * zi * zi);
    float so = sqrt(a2 + (1.0f - a2) * zo * zo);
    float fcos = d * zo / max(2.0f * (si * zo + so * zi), 1.0e-30f);
    return flux * slcSchlick(f0, dot(wi, h)) * fcos;
}
SLC_FN vec3 slcDiffuseIntensity(vec3 n, vec3 wo, vec3 albedo, vec3 flux) {
    return flux * albedo * (max(dot(n, wo), 0.0f) / SLC_PI);
}
SLC_FN vec3 slcVplIntensity(SlcVpl v, vec3 wo) {
    vec3 n = vec3(v.normalSite);
    if (uint(v.positionKind.w) == SLC_KIND_GLOSSY)
        return slcGlossyIntensity(n, vec3(v.wiXi), wo, v.albedoAlpha.w, vec3(v.f0), vec3(v.fluxRange));
    return slcDiffuseIntensity(n, wo, vec3(v.albedoAlpha), vec3(v.fluxRange));
}

#endif  // SLC_BRDF_GLSL
