// CPU tests of the stored VPL record (SlcPackedVpl, slcPackVpl / slcUnpackVpl in the shared header): what
// survives the 64 bytes exactly, how far the encoded unit vectors move, that no flux overflows or flushes,
// and that a range drawn from the decoded values bounds the decoded VPL's contributions (what the range
// pass and every method rely on).
#include "test_shared.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

namespace {

using namespace slc::shared;

vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> g(0.0f, 1.0f);
    for (;;) {
        const vec3 v(g(rng), g(rng), g(rng));
        if (dot(v, v) > 1e-6f) return normalize(v);
    }
}

SlcVpl generated(uint kind, uint site, vec3 position, vec3 n, vec3 wi, vec3 flux, vec3 colour, float alpha) {
    SlcVpl v{};
    v.positionKind = vec4(position, float(kind));
    v.normalSite = vec4(n, float(site));
    v.wiXi = vec4(wi, 1.0f);
    v.fluxRange = vec4(flux, 0.0f);
    v.albedoAlpha = vec4(kind == SLC_KIND_DIFFUSE ? colour : vec3(0.5f), alpha);
    v.f0 = vec4(kind == SLC_KIND_GLOSSY ? colour : vec3(0.04f), 0.0f);
    return v;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

TEST(PackedVplTest, RoundTripKeepsEveryScalarExactlyAndUnitVectorsToAMicroradian) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1e4f, 1e4f), c(0.0f, 1.0f), e(-30.0f, 30.0f);
    float worstAngle = 0.0f;
    for (int i = 0; i < 20000; ++i) {
        const uint kind = uint(i % 2);
        const uint site = uint(i * 209) % 4194304u;  // up to the largest site count
        const vec3 x(u(rng), u(rng), u(rng)), n = randomUnit(rng), wi = randomUnit(rng);
        const vec3 flux(std::pow(10.0f, e(rng)), std::pow(10.0f, e(rng)), 0.0f);
        const vec3 colour(c(rng), c(rng), c(rng));
        const float alpha = SLC_ALPHA_MIN + (1.0f - SLC_ALPHA_MIN) * c(rng);
        const SlcVpl v = generated(kind, site, x, n, wi, flux, colour, alpha);
        const SlcPackedVpl p = slcPackVpl(v, i % 3 != 0);
        EXPECT_EQ(slcPackedLive(p), i % 3 != 0);
        EXPECT_EQ(slcPackedKind(p), kind);
        EXPECT_EQ(slcPackedSite(p), site);
        const float range = 0.25f + c(rng);
        const SlcVpl d = slcUnpackVpl(slcPackedWithRange(p, range), 99u);
        EXPECT_EQ(uint(d.positionKind.w), kind);
        EXPECT_EQ(uint(d.normalSite.w), site);
        EXPECT_EQ(d.wiXi.w, slcVplXi(99u, slcVplId(site, kind)));  // ξ drawn again from the id
        for (int a = 0; a < 3; ++a) {
            EXPECT_TRUE(sameBits(d.positionKind[a], x[a]));
            EXPECT_TRUE(sameBits(d.fluxRange[a], flux[a]));
            EXPECT_TRUE(sameBits(kind == SLC_KIND_GLOSSY ? d.f0[a] : d.albedoAlpha[a], colour[a]));
        }
        EXPECT_TRUE(sameBits(d.fluxRange.w, range));
        EXPECT_EQ(d.f0.w, i % 3 != 0 ? 1.0f : 0.0f);
        EXPECT_TRUE(sameBits(d.albedoAlpha.w, kind == SLC_KIND_GLOSSY ? alpha : 1.0f));
        for (const auto& [in, out] : {std::pair{n, vec3(d.normalSite)}, std::pair{wi, vec3(d.wiXi)}}) {
            EXPECT_NEAR(length(out), 1.0f, 1e-6f);
            worstAngle = std::max(worstAngle, length(cross(in, out)));
        }
        // The bound is the one of the decoded values (what the range pass and slcAssignRange give).
        SlcVpl ranged = d;
        ranged.fluxRange.w = range;
        const SlcVpl expected = slcWithBound(ranged);
        for (int a = 0; a < 4; ++a) {
            EXPECT_EQ(d.centerExtent[a], expected.centerExtent[a]);
            EXPECT_EQ(d.axisB[a], expected.axisB[a]);
        }
    }
    // Float32 octahedral coordinates: the measured worst case is a few 1e-8 rad; 1e-6 leaves room for
    // other rounding while staying far below what a glossy lobe at α_min resolves (1e-2 rad).
    EXPECT_LT(worstAngle, 1e-6f);
}

// Φ keeps float32's whole exponent range: a 1e30 W/sr light's VPLs stay 1e30 (not Inf, as a half float's
// 65504 limit would make them), and the tiniest normal and subnormal fluxes do not flush to zero.
TEST(PackedVplTest, ExtremeFluxesSurviveUnchanged) {
    for (float f : {1e30f, 3.4e38f, 1.17549435e-38f, 1e-40f, 1e-45f}) {
        const SlcVpl v = generated(SLC_KIND_GLOSSY, 5u, vec3(1.0f), vec3(0.0f, 0.0f, 1.0f),
                                   normalize(vec3(0.3f, 0.0f, 1.0f)), vec3(f, f * 0.5f, f), vec3(1.0f), 0.1f);
        const SlcVpl d = slcUnpackVpl(slcPackVpl(v, true), 0u);
        EXPECT_TRUE(sameBits(d.fluxRange.x, f)) << f;
        EXPECT_TRUE(sameBits(d.fluxRange.y, f * 0.5f)) << f;
        EXPECT_GT(d.fluxRange.x, 0.0f) << f;
    }
}

// The range pass draws r from the decoded VPL, so the decoded VPL's exact range l_max(ω_o) lies inside r's
// bound in every direction (the property culling needs) even where encoding moved n and ω_i.
TEST(PackedVplTest, RangeOfTheDecodedVplBoundsItsExactRange) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> c(0.0f, 1.0f);
    const float delta = 1e-3f;
    int checked = 0;
    for (int i = 0; i < 4000; ++i) {
        const uint kind = uint(i % 2);
        const vec3 n = randomUnit(rng);
        vec3 wi = randomUnit(rng);
        if (dot(n, wi) < 0.0f) wi = -wi;
        const float alpha = SLC_ALPHA_MIN + (1.0f - SLC_ALPHA_MIN) * c(rng) * c(rng);
        const SlcVpl v = generated(kind, uint(i), vec3(0.0f), n, wi, vec3(1.0f + c(rng), c(rng), 0.5f),
                                   vec3(0.2f + 0.8f * c(rng)), alpha);
        const SlcPackedVpl p = slcPackVpl(v, true);
        const SlcVpl decoded = slcUnpackVpl(p, 3u);
        const float range = slcAssignRange(decoded, delta, decoded.wiXi.w).fluxRange.w;
        if (!(range > 0.0f)) continue;
        const SlcVpl d = slcUnpackVpl(slcPackedWithRange(p, range), 3u);
        for (int j = 0; j < 16; ++j) {
            const vec3 wo = randomUnit(rng);
            const float lmax = slcExactRange(d, wo, delta);
            if (!(lmax > 0.0f)) continue;
            EXPECT_TRUE(slcInsideBound(d, SLC_BOUND_ELLIPSOID, vec3(d.positionKind) + wo * (0.999f * lmax)))
                << "VPL " << i << " direction " << j;
            ++checked;
        }
    }
    EXPECT_GT(checked, 10000);
}

}  // namespace
