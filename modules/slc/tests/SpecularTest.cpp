// CPU tests of glossy receivers (slcReceiverSpecular, shared header): one VPL's L_s against GGX written
// out independently in double (Schlick F, D, Smith G2 = 1/(1 + Λ(ω_v) + Λ(ω_l)), f_s = F·D·G2/(4 cos θ_x
// cos θ_v), times I/l²·cos θ_x); its expectation over ξ equals the exact value (unbiased, with the roulette
// that ignores the receiver and with the receiver-aware one, for E too); the receiver scale's bound S(x)
// holds over every direction and is within 2× of the mirror direction's value; finite and non-negative at
// α_min, grazing views and F0 = 1.
#include <slc/shared.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace slc::shared;

struct D3 {
    double x, y, z;
};
D3 d3(vec3 v) { return {v.x, v.y, v.z}; }
double dot3(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 unit3(D3 a) {
    const double l = std::sqrt(dot3(a, a));
    return {a.x / l, a.y / l, a.z / l};
}

// f_s(ω_l, ω_v)·cos θ_l of a GGX surface with normal n, per channel of F0, from the textbook forms.
double ggxTimesCos(D3 n, D3 l, D3 v, double alpha, double f0) {
    const double cl = dot3(n, l), cv = dot3(n, v);
    if (cl <= 0.0 || cv <= 0.0) return 0.0;
    const D3 h = unit3({l.x + v.x, l.y + v.y, l.z + v.z});
    const double ch = dot3(n, h), a2 = alpha * alpha;
    const double t = ch * ch * (a2 - 1.0) + 1.0;
    const double d = a2 / (M_PI * t * t);
    auto lambda = [&](double c) { return 0.5 * (std::sqrt(1.0 + a2 * (1.0 - c * c) / (c * c)) - 1.0); };
    const double g2 = 1.0 / (1.0 + lambda(cl) + lambda(cv));
    const double f = f0 + (1.0 - f0) * std::pow(1.0 - dot3(l, h), 5.0);
    return f * d * g2 / (4.0 * cl * cv) * cl;
}

// Reproducible draws from slcHash: uniform numbers in (0, 1] and directions roughly uniform on the sphere.
struct Draws {
    std::uint32_t state;
    float unit() { return slcUnitFloat(state = slcHash(state)); }
    vec3 direction() { return normalize(vec3(unit() - 0.5f, unit() - 0.5f, unit() - 0.5f) + vec3(1e-6f)); }
};

SlcVpl diffuseVpl(vec3 position, vec3 normal, vec3 flux) {
    SlcVpl v{};
    v.positionKind = vec4(position, float(SLC_KIND_DIFFUSE));
    v.normalSite = vec4(normalize(normal), 0.0f);
    v.wiXi = vec4(normalize(normal), 1.0f);
    v.fluxRange = vec4(flux, 0.0f);
    v.albedoAlpha = vec4(0.8f, 0.6f, 0.4f, 1.0f);
    v.f0 = vec4(0.0f);
    return v;
}

TEST(SpecularTest, OneVplMatchesGgxWrittenOut) {
    struct Case {
        vec3 vplPosition, vplNormal, receiver, receiverNormal, viewer;
        float roughness;
        vec3 f0;
    };
    const Case cases[] = {
        {{0.0f, 1.0f, 0.0f},
         {0.3f, -1.0f, 0.1f},
         {0.2f, 0.0f, 0.1f},
         {0.0f, 1.0f, 0.0f},
         {-1.5f, 1.2f, -0.4f},
         0.3f,
         {0.9f, 0.6f, 0.3f}},
        {{2.0f, 0.5f, -1.0f},
         {-1.0f, 0.2f, 0.3f},
         {0.0f, 0.0f, 0.0f},
         {0.2f, 1.0f, 0.1f},
         {-3.0f, 1.0f, 1.0f},
         0.7f,
         {0.04f, 0.04f, 0.04f}},
        {{0.5f, 2.0f, 0.5f},
         {0.0f, -1.0f, 0.0f},
         {0.4f, 0.0f, 0.3f},
         {0.0f, 1.0f, 0.0f},
         {0.3f, 3.0f, 0.4f},
         0.05f,
         {1.0f, 0.8f, 0.5f}},
    };
    for (const Case& c : cases) {
        const SlcVpl v = diffuseVpl(c.vplPosition, c.vplNormal, {2.0f, 1.0f, 0.5f});
        const vec3 nx = normalize(c.receiverNormal), towardsViewer = normalize(c.viewer - c.receiver);
        const SlcEvaluation e = slcEvaluateVpl(v, c.receiver, nx, 1.0f, false, false);
        ASSERT_TRUE(e.passed);
        const float alpha = slcClampAlpha(c.roughness);
        const vec3 specular = slcReceiverSpecular(e, nx, towardsViewer, alpha, c.f0);
        // Independently: I(ω_o)/l² from the VPL's diffuse lobe, and the receiver's GGX towards the viewer.
        const D3 d{double(c.receiver.x - c.vplPosition.x), double(c.receiver.y - c.vplPosition.y),
                   double(c.receiver.z - c.vplPosition.z)};
        const double l2 = dot3(d, d), l = std::sqrt(l2);
        const D3 wo{d.x / l, d.y / l, d.z / l}, towardsVpl{-wo.x, -wo.y, -wo.z};
        const double cosO = std::max(0.0, dot3(d3(vec3(v.normalSite)), wo));
        for (int ch = 0; ch < 3; ++ch) {
            const double intensity = double(v.fluxRange[ch]) * double(v.albedoAlpha[ch]) * cosO / M_PI;
            const double expected =
                intensity / l2 * ggxTimesCos(d3(nx), towardsVpl, d3(towardsViewer), alpha, c.f0[ch]);
            ASSERT_GT(expected, 0.0);
            // float arithmetic against double: a few ulps of each of the ~40 operations.
            EXPECT_NEAR(specular[ch], expected, 2e-5 * expected) << "roughness " << c.roughness << " channel " << ch;
        }
    }
}

// L_s shares E's roulette decision and weight 1/p, which do not depend on the receiver: its mean over ξ is
// the exact L_s.
TEST(SpecularTest, ExpectationOverXiEqualsExactSpecular) {
    const SlcVpl base = diffuseVpl({0.0f, 1.0f, 0.0f}, {0.2f, -1.0f, 0.0f}, {3.0f, 1.0f, 0.2f});
    const vec3 x(0.3f, 0.0f, 0.1f), nx(0.0f, 1.0f, 0.0f), towardsViewer = normalize(vec3(-1.0f, 0.8f, -0.2f));
    const float alpha = slcClampAlpha(0.25f);
    const vec3 f0(0.95f, 0.64f, 0.54f);
    const vec3 exact =
        slcReceiverSpecular(slcEvaluateVpl(base, x, nx, 1.0f, false, false), nx, towardsViewer, alpha, f0);
    const vec3 d = x - vec3(base.positionKind);
    const float l2 = dot(d, d), peak = slcMax3(slcVplIntensity(base, d / std::sqrt(l2)));
    const float delta = peak / (0.3f * l2);  // p ≈ 0.3
    const double p = std::min(1.0, double(peak) / (double(delta) * l2));
    constexpr int kDraws = 1000000;
    double sum[3] = {0, 0, 0};
    for (int i = 0; i < kDraws; ++i) {
        const SlcVpl v = slcAssignRange(base, delta, slcVplXi(5u, uint(i)));
        const vec3 s = slcReceiverSpecular(slcEvaluateVpl(v, x, nx, delta, true, true), nx, towardsViewer, alpha, f0);
        for (int ch = 0; ch < 3; ++ch) sum[ch] += s[ch];
    }
    for (int ch = 0; ch < 3; ++ch) {
        ASSERT_GT(exact[ch], 0.0f);
        // w·1[ξ < p] with w = exact/p: standard error w·sqrt(p(1−p)/n); 5σ.
        const double sigma = exact[ch] / p * std::sqrt(p * (1 - p) / kDraws);
        EXPECT_NEAR(sum[ch] / kDraws, exact[ch], 5.0 * sigma + 1e-6 * exact[ch]) << "channel " << ch;
    }
}

// The receiver-aware roulette: p = min(1, peak·s/(δ l²)) with s = π f_s cos θ_x clamped to [1, U], ranges for
// δ/S_k. Over ξ, E and L_s both average to their exact values, and s really raised p here.
TEST(SpecularTest, ReceiverAwareRouletteIsUnbiasedForIrradianceAndSpecular) {
    const SlcVpl base = diffuseVpl({0.0f, 1.0f, 0.0f}, {0.2f, -1.0f, 0.0f}, {3.0f, 1.0f, 0.2f});
    const vec3 x(0.3f, 0.0f, 0.1f), nx(0.0f, 1.0f, 0.0f);
    SlcReceiver r;
    // The viewer near the mirror direction of the VPL, so that the lobe towards it is strong.
    r.towardsViewer = normalize(vec3(0.3f, 1.0f, 0.1f));
    r.alpha = slcClampAlpha(0.4f);
    r.f0 = vec3(0.95f, 0.64f, 0.54f);
    r.rangeScale = SLC_RECEIVER_SCALE_MAX;
    r.maxScale = std::min(slcReceiverScaleBound(nx, r.towardsViewer, r.alpha, r.f0), r.rangeScale);
    const SlcEvaluation exactEvaluation = slcEvaluateVpl(base, x, nx, 1.0f, false, false);
    const vec3 exactE = exactEvaluation.irradiance;
    const vec3 exactS = slcReceiverSpecular(exactEvaluation, nx, r.towardsViewer, r.alpha, r.f0);
    const vec3 d = x - vec3(base.positionKind);
    const float l2 = dot(d, d), peak = slcMax3(slcVplIntensity(base, d / std::sqrt(l2)));
    const float scale = slcReceiverScale(nx, r, -d / std::sqrt(l2));
    ASSERT_GT(scale, 1.5f) << "the receiver must raise p for the test to mean anything";
    ASSERT_LT(scale, r.maxScale);
    const float delta = peak / (0.05f * l2);  // p = 0.05 with constant δ, 0.05·s here
    const double p = std::min(1.0, double(peak) * scale / (double(delta) * l2));
    constexpr int kDraws = 1000000;
    double sumE[3] = {0, 0, 0}, sumS[3] = {0, 0, 0};
    for (int i = 0; i < kDraws; ++i) {
        const SlcVpl v = slcAssignRange(base, delta / r.rangeScale, slcVplXi(9u, uint(i)));
        const SlcEvaluation e = slcEvaluateVplFor(v, x, nx, delta, true, true, r, SLC_MIN_DISTANCE2);
        const vec3 specular = slcReceiverSpecular(e, nx, r.towardsViewer, r.alpha, r.f0);
        for (int ch = 0; ch < 3; ++ch) sumE[ch] += e.irradiance[ch], sumS[ch] += specular[ch];
    }
    for (int ch = 0; ch < 3; ++ch) {
        ASSERT_GT(exactS[ch], 0.0f);
        // As above: w·1[ξ < p], standard error w·sqrt(p(1−p)/n); 5σ.
        const double spread = std::sqrt(p * (1 - p) / kDraws) / p;
        EXPECT_NEAR(sumE[ch] / kDraws, exactE[ch], 5.0 * spread * exactE[ch] + 1e-6 * exactE[ch])
            << "E, channel " << ch;
        EXPECT_NEAR(sumS[ch] / kDraws, exactS[ch], 5.0 * spread * exactS[ch] + 1e-6 * exactS[ch])
            << "L_s, channel " << ch;
    }
}

// S(x) (the derivation beside slcReceiverScaleBound) bounds π·max_c f_s·cos θ_x over every direction towards
// a VPL, at any view, α and F0 (where it is not the SLC_RECEIVER_SCALE_MAX floor, clamped values compare),
// and with F0 = 1 (F ≡ 1) it is at most 2× the value in the mirror direction: tight enough to be worth it.
TEST(SpecularTest, ReceiverScaleBoundHoldsInEveryDirectionAndIsTight) {
    Draws draw{4242u};
    int belowFloor = 0;
    for (int i = 0; i < 2000; ++i) {
        SlcReceiver r = slcConstantReceiver();
        const vec3 nx = draw.direction();
        r.towardsViewer = draw.direction();
        if (dot(r.towardsViewer, nx) < 0.0f) r.towardsViewer = -r.towardsViewer;
        r.alpha = i % 5 == 0 ? SLC_ALPHA_MIN : slcClampAlpha(0.3f + 0.7f * draw.unit());
        r.f0 = i % 2 == 0 ? vec3(1.0f) : vec3(draw.unit(), draw.unit(), draw.unit());
        r.maxScale = 1e30f;  // slcReceiverScale unclamped above
        const float bound = slcReceiverScaleBound(nx, r.towardsViewer, r.alpha, r.f0);
        ASSERT_TRUE(bound >= 1.0f && bound <= SLC_RECEIVER_SCALE_MAX) << bound;
        for (int j = 0; j < 500; ++j) {
            const float s = std::min(slcReceiverScale(nx, r, draw.direction()), SLC_RECEIVER_SCALE_MAX);
            ASSERT_LE(s, bound * (1.0f + 1e-5f)) << "draw " << i << ", alpha " << r.alpha;
        }
        const vec3 mirror = slcMirror(nx, r.towardsViewer);
        const float atMirror = slcReceiverScale(nx, r, mirror);
        ASSERT_LE(std::min(atMirror, SLC_RECEIVER_SCALE_MAX), bound * (1.0f + 1e-5f));
        if (r.f0.x == 1.0f && bound < SLC_RECEIVER_SCALE_MAX && atMirror > 1.0f) {
            ++belowFloor;
            EXPECT_LE(bound, 2.0f * atMirror * (1.0f + 1e-4f))
                << "alpha " << r.alpha << ", cos view " << dot(nx, r.towardsViewer);
        }
    }
    EXPECT_GT(belowFloor, 100) << "the draws must reach bounds between 1 and the floor";
}

TEST(SpecularTest, FiniteAtTheSmallestRoughnessGrazingViewsAndFullFresnel) {
    Draws draw{777u};
    int positive = 0;
    for (int i = 0; i < 200000; ++i) {
        const vec3 nx = draw.direction();
        // Views from exactly grazing to below the surface, and one mirror-like case per draw.
        vec3 towardsViewer = draw.direction();
        towardsViewer = normalize(towardsViewer - nx * dot(towardsViewer, nx) * (i % 3 == 0 ? 1.0f : draw.unit()));
        const SlcVpl v = diffuseVpl(vec3(0.0f), draw.direction(), vec3(1e30f, 1.0f, 1e-30f));
        const vec3 x = draw.direction() * std::pow(10.0f, -6.0f + 8.0f * draw.unit());
        const SlcEvaluation e =
            slcEvaluateVpl(slcAssignRange(v, 1e-3f, slcVplXi(1u, uint(i))), x, nx, 1e-3f, true, false);
        const float alpha = i % 2 == 0 ? SLC_ALPHA_MIN : slcClampAlpha(draw.unit());
        const vec3 f0 = i % 4 == 0 ? vec3(1.0f) : vec3(draw.unit(), draw.unit(), draw.unit());
        const vec3 s = slcReceiverSpecular(e, nx, towardsViewer, alpha, f0);
        for (int ch = 0; ch < 3; ++ch) {
            ASSERT_TRUE(std::isfinite(s[ch]) && s[ch] >= 0.0f) << "draw " << i << " channel " << ch << ": " << s[ch];
            positive += s[ch] > 0.0f ? 1 : 0;
        }
    }
    EXPECT_GT(positive, 1000) << "the draws must reach the lobes";
}

}  // namespace
