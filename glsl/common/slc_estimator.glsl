// The one evaluation of a VPL at a receiver (the roulette, its weight, the per-pixel tests), the
// receiver-aware roulette and the glossy receivers' L_s (docs/derivations.md §2).
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>.
#ifndef SLC_ESTIMATOR_GLSL
#define SLC_ESTIMATOR_GLSL

#include "common/slc_record.glsl"

// ---- the one evaluation function of a VPL at a receiver ----
// Shaders that evaluate pass SLC_PIXEL_TESTS (Settings::pixelTests, a program permutation: a compile-time
// constant costs nothing when off, where a uniform branch measured 10 % on llvmpipe).
#ifndef SLC_PIXEL_TESTS
#define SLC_PIXEL_TESTS 0
#endif
// Every method calls this, with the same inputs, so every method makes the same roulette decision for the
// same pixel and VPL (`precise` forbids the compiler from contracting the decisive arithmetic differently
// in different shaders).
//   roulette = false (`reference`): E += I(ω_o)/l² · cos θ_x, exactly.
//   roulette = true: p = min(1, max_c I_c / (δ l²)); evaluated iff ξ·δ·l² < max_c I_c (no division), and
//   then E += (I/l²)/p · cos θ_x, i.e. I/l² where p = 1 and I·δ/max_c I_c beyond.
//   With pixelTests (Settings::pixelTests), roulette mode first tests the receiver against the VPL's own
//   bound (the spheroid or the diffuse sphere, with SLC_BOUND_MARGIN, whatever bound the method culled
//   tiles with) and its tangent half-space: a receiver outside either fails the roulette test anyway
//   (l ≥ l_max(ω_o), or I(ω_o) = 0), so skipping it changes no image, only the work.
struct SlcEvaluation {
    vec3 irradiance;
    bool evaluated;  // I(ω_o) was computed: the receiver passed the bound and half-space tests
    bool passed;     // passed the exact roulette test (the VPL is a true positive for this receiver)
    vec3 incident;   // when passed: (I/l²)/p, the weighted irradiance at normal incidence (E = it · cos θ_x)
    vec3 towardsVpl; // when passed: −ω_o, unit, from the receiver to the VPL
    bool traced;     // a shadow ray was cast (Settings::visibility): passed with a non-zero contribution
};

// ---- the receiver-aware roulette (Settings::receiverRoulette, with glossy receivers; derivation in
// modules/slc/GLOSSY_RECEIVERS.md) ----
// A receiver raises its own probability: p(x, v) = min(1, max_c I_c · s / (δ l²)) with s = s(x, v) ∈ [1, U(x)],
// s = π·max_c f_s(x; −ω_o, ω_v)·cos θ_x: the receiver's GGX lobe towards this VPL against Lambert's 1/π (the
// roulette's I/l² already leaves out cos θ_x and ρ/π ≤ 1/π). s depends on the receiver and the VPL, never
// on ξ, so the estimator stays unbiased for E and L_s; s = 1 is the constant-δ roulette.
//   U(x) ≤ S(x) = min(SLC_RECEIVER_SCALE_MAX, max(1, max_c F_max / (2 α² s_v))) bounds s over every ω_o: with
// ω_v fixed, f_s·cos θ_x = F·D·z_x / (2 (s_v z_x + s_x z_v)) ≤ F·D / (2 s_v) ≤ F_max / (2π α² s_v), where
// s_v = sqrt(α² + (1 − α²) z_v²) and F_max = slcFresnelMax(F0, z_v). 1/S(x) is the issue's g(x), and
// SLC_RECEIVER_SCALE_MAX = 1/g_min keeps bounds finite: ranges scale as 1/√δ and every bound is homogeneous
// in r about the VPL, so a VPL whose receivers have S ≤ S_k is culled by its bound for δ/S_k, √S_k times
// the constant-δ bound (the fill grows with S_k, hence the floor).
const float SLC_RECEIVER_SCALE_MAX = 16.0f;
SLC_FN float slcReceiverScaleBound(vec3 nx, vec3 towardsViewer, float alpha, vec3 f0) {
    float zv = dot(nx, towardsViewer);
    if (!(zv > 0.0f)) return 1.0f;  // seen from behind: no specular lobe towards the viewer
    float a2 = alpha * alpha;
    float sv = sqrt(a2 + (1.0f - a2) * zv * zv);
    return clamp(slcMax3(slcFresnelMax(f0, zv)) / (2.0f * a2 * sv), 1.0f, SLC_RECEIVER_SCALE_MAX);
}
// What the evaluation knows of a receiver's lobe: its view direction, α and F0, U(x) = min(S(x), S_k) (the
// largest s it may use) and S_k (the scale its class's ranges were built with). slcConstantReceiver (both
// 1) is the constant-δ roulette, bit for bit.
struct SlcReceiver {
    vec3 towardsViewer;  // ω_v, unit
    float alpha;
    vec3 f0;
    float maxScale;      // U(x) ∈ [1, rangeScale]
    float rangeScale;    // S_k
};
SLC_FN SlcReceiver slcConstantReceiver() {
    SlcReceiver r;
    r.towardsViewer = vec3(0.0f, 0.0f, 1.0f);
    r.alpha = 1.0f;
    r.f0 = vec3(0.0f);
    r.maxScale = 1.0f;
    r.rangeScale = 1.0f;
    return r;
}
// s(x, v) for the VPL in direction towardsVpl: slcGlossyIntensity(n_x, ω_v, −ω_o, …, 1) = f_s·cos θ_x.
SLC_FN float slcReceiverScale(vec3 nx, SlcReceiver r, vec3 towardsVpl) {
    float lobe = SLC_PI * slcMax3(slcGlossyIntensity(nx, r.towardsViewer, towardsVpl, r.alpha, r.f0, vec3(1.0f)));
    return clamp(lobe, 1.0f, r.maxScale);
}

// The half-space pre-test rejects only when dot(n, d) < −SLC_HALFSPACE_TOLERANCE·|d|₁: four float ulps of the
// dot product's terms, so that the evaluation's own cos θ_o = dot(n, ω_o) would surely not be positive.
const float SLC_HALFSPACE_TOLERANCE = 4.0f / 16777216.0f;
// With the receiver-aware roulette, p = min(1, max_c I_c · s / (δ l²)) (s above; 1 for slcConstantReceiver),
// and the bound test is against the stored bound (built for δ/S_k) shrunk about the VPL by √(U/S_k): a
// receiver that passes has ξ δ l² < max_c I_c · U, so d·√(S_k/U) lies in the bound for δ/S_k.
// minDistance2 (≥ SLC_MIN_DISTANCE2) floors l² in 1/l² and in the roulette's threshold, never in ω_o: a
// floor above SLC_MIN_DISTANCE2 is the biased distance clamp (Settings::minDistance). It only lowers p, so
// every receiver that passes still lies in the VPL's range and bound: culling stays exact.
SLC_FN SlcEvaluation slcEvaluateVplFor(SlcVpl v, vec3 x, vec3 nx, float delta, bool roulette, bool pixelTests,
                                       SlcReceiver receiver, float minDistance2) {
    SlcEvaluation result;
    result.irradiance = vec3(0.0f);
    result.evaluated = false;
    result.passed = false;
    result.incident = vec3(0.0f);
    result.towardsVpl = vec3(0.0f);
    result.traced = false;
    precise vec3 d = x - vec3(v.positionKind);
    bool receiverAware = roulette && receiver.maxScale > 1.0f;
    if (roulette && pixelTests) {
        precise float side = dot(vec3(v.normalSite), d);
        precise float size = abs(d.x) + abs(d.y) + abs(d.z);
        if (side < -SLC_HALFSPACE_TOLERANCE * size) return result;
        precise vec3 q = receiver.maxScale < receiver.rangeScale ? d * sqrt(receiver.rangeScale / receiver.maxScale) : d;
        if (!slcInsideBoundAt(v, SLC_BOUND_ELLIPSOID, q)) return result;
    }
    result.evaluated = true;
    precise float distance2 = max(dot(d, d), SLC_MIN_DISTANCE2);
    precise vec3 wo = d * inversesqrt(distance2);
    precise float l2 = max(distance2, minDistance2);
    precise vec3 intensity = slcVplIntensity(v, wo);
    precise float peak = slcMax3(intensity);
    if (!(peak > 0.0f)) return result;
    precise float threshold = delta * l2;
    precise float reach = receiverAware ? peak * slcReceiverScale(nx, receiver, -wo) : peak;
    if (roulette) {
        result.passed = v.wiXi.w * threshold < reach;
        if (!result.passed) return result;
    } else {
        result.passed = true;
    }
    precise float cosX = max(-dot(nx, wo), 0.0f);
    precise vec3 weighted = (!roulette || reach >= threshold) ? intensity / l2 : intensity * (delta / reach);
    result.irradiance = min(weighted * cosX, vec3(SLC_MAX_CONTRIBUTION));
    result.incident = weighted;
    result.towardsVpl = -wo;
    return result;
}
SLC_FN SlcEvaluation slcEvaluateVpl(SlcVpl v, vec3 x, vec3 nx, float delta, bool roulette, bool pixelTests) {
    return slcEvaluateVplFor(v, x, nx, delta, roulette, pixelTests, slcConstantReceiver(), SLC_MIN_DISTANCE2);
}

// ---- glossy receivers (Settings::glossyReceivers) ----
// A receiver's specular lobe is the same GGX as a glossy VPL's: α = roughness² clamped (slcClampAlpha) and
// F0 from the glTF material (slcF0, as the generator makes a VPL's). Its indirect radiance towards the
// viewer: L_s(x, ω_v) = Σ f_s(x; −ω_o, ω_v) · (I/l²)/p · cos θ_x over the VPLs that pass the roulette, with
// the same decision and the same weight 1/p as E: the decision does not depend on the receiver, so L_s is
// unbiased for any receiver BRDF. slcGlossyIntensity is reciprocal in its two directions (Schlick F at the
// half vector, GGX D, height-correlated G2) and puts the cosine on its third argument, so with ω_v second
// and −ω_o third it returns f_s · cos θ_x times its last argument: the cosine once.
SLC_FN vec3 slcF0(vec3 baseColor, float metallic, float specular) {
    return mix(vec3(min(0.04f * specular, 1.0f)), baseColor, metallic);
}
SLC_FN vec3 slcReceiverSpecular(SlcEvaluation e, vec3 nx, vec3 towardsViewer, float alphaX, vec3 f0X) {
    if (!e.passed) return vec3(0.0f);
    precise vec3 specular = slcGlossyIntensity(nx, towardsViewer, e.towardsVpl, alphaX, f0X, e.incident);
    return min(specular, vec3(SLC_MAX_CONTRIBUTION));
}

#endif  // SLC_ESTIMATOR_GLSL
