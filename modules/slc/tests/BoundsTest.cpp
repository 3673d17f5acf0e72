// CPU property tests of the shared bound maths (glsl/common/slc_brdf.glsl, slc_bounds.glsl and tiled's slc_tiled_layout.glsl compiled as C++).
// Over 10^6 random configurations: the roulette range l_max(ω_o) never exceeds the bound s(ω_o); every
// point closer than l_max lies inside the spheroid and both baseline spheres; the reaches and the α = 1
// sphere are as derived; nothing is NaN or Inf at the extremes; the tile tests (a pixel's region, the
// tangent plane, the coarse pyramid) keep every receiver that passes the roulette, also 10^4 units away.
#include "test_shared.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>

namespace {

using namespace slc::shared;

// A unit vector at polar cos `c` and azimuth `phi` around +z.
vec3 polar(float c, float phi) {
    const float s = std::sqrt(std::max(0.0f, 1.0f - c * c));
    return {s * std::cos(phi), s * std::sin(phi), c};
}

// |A(p − C)| for the spheroid: ≤ 1 inside.
float spheroidNorm(const SlcSpheroid& e, vec3 p) {
    const vec3 d = p - e.center;
    const float along = dot(d, e.axis);
    const vec3 across = d - along * e.axis;
    const float u = along / e.a, w = std::sqrt(dot(across, across)) / e.b;
    return std::sqrt(u * u + w * w);
}

bool finite(float v) { return std::isfinite(v); }
bool finite(vec3 v) { return finite(v.x) && finite(v.y) && finite(v.z); }

// The worst ratios over `configurations` random VPLs whose α comes from alphaOf: the lobe's l_max against
// its range bound s(ω_o), and a point inside the range lobe against the spheroid and both spheres.
struct BoundWorst {
    double ratio = 0.0, inside = 0.0, tight = 0.0, centered = 0.0;
};
BoundWorst worstOverConfigurations(int configurations, std::uint32_t seed,
                                   const std::function<float(std::mt19937&)>& alphaOf) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const vec3 n(0.0f, 0.0f, 1.0f);
    const vec3 x(0.3f, -0.2f, 0.1f);
    BoundWorst worst;
    for (int i = 0; i < configurations; ++i) {
        const float alpha = alphaOf(rng);
        const float cosI = std::pow(1e-6f, unit(rng));
        const vec3 wi = polar(cosI, 6.2831853f * unit(rng));
        const vec3 f0(unit(rng), unit(rng), unit(rng));
        const vec3 flux = vec3(0.01f + unit(rng), 0.01f + unit(rng), 0.01f + unit(rng)) * 10.0f;
        const float delta = 0.01f + unit(rng);
        const float xi = 1.0f - slcUnitFloat(slcHash(uint(i)));
        // ω_o: half the samples near the mirror direction (where the bound is tight), half uniform.
        const vec3 mirror = slcMirror(n, wi);
        vec3 wo;
        if (i % 2 == 0) {
            const vec3 jitter = polar(1.0f - 0.5f * alpha * unit(rng), 6.2831853f * unit(rng));
            // rotate the jitter about +z into the mirror frame (approximate is enough: any ω_o is valid)
            wo = normalize(mirror + (jitter - vec3(0, 0, 1)));
        } else {
            wo = polar(unit(rng), 6.2831853f * unit(rng));
        }
        if (dot(wo, n) <= 0.0f) continue;

        const vec3 intensity = slcGlossyIntensity(n, wi, wo, alpha, f0, flux);
        const float lmax = std::sqrt(slcMax3(intensity) / (delta * xi));
        const float r = slcGlossyRange(flux, f0, cosI, alpha, delta, xi);
        const float cosTheta = clamp(dot(wo, mirror), -1.0f, 1.0f);
        // s(ω_o) = r·sqrt(π D(cos(θ/2))) = r · 2α / ((1+α²) − (1−α²) cos θ)  (docs/derivations.md §1.3)
        const float s = r * 2.0f * alpha / ((1.0f + alpha * alpha) - (1.0f - alpha * alpha) * cosTheta);
        EXPECT_TRUE(finite(lmax) && finite(s) && finite(r)) << "alpha " << alpha;
        if (s > 0.0f) worst.ratio = std::max(worst.ratio, double(lmax) / double(s));
        EXPECT_LE(lmax, s * (1.0f + 1e-4f)) << "alpha " << alpha << " cosI " << cosI;

        // A point strictly inside the range lobe is inside the spheroid and both baseline spheres.
        const float t = lmax * unit(rng);
        const vec3 p = x + wo * t;
        const SlcSpheroid e = slcGlossySpheroid(x, n, wi, alpha, r);
        const SlcSphere tight = slcGlossyTightSphere(e);
        const SlcSphere centered = slcGlossyCenteredSphere(x, alpha, r);
        worst.inside = std::max(worst.inside, double(spheroidNorm(e, p)));
        worst.tight = std::max(worst.tight, double(length(p - tight.center) / tight.radius));
        worst.centered = std::max(worst.centered, double(length(p - centered.center) / centered.radius));
    }
    return worst;
}

TEST(BoundsTest, RangeNeverExceedsSpheroidBound) {
    constexpr int kConfigurations = 1000000;
    // α log-spaced over [α_min, 1]; cos θ_i log-spaced over [1e-6, 1] (down to 1e-6 from grazing).
    const BoundWorst worst = worstOverConfigurations(kConfigurations, 12345, [](std::mt19937& rng) {
        return SLC_ALPHA_MIN * std::pow(1.0f / SLC_ALPHA_MIN, std::uniform_real_distribution<float>(0.0f, 1.0f)(rng));
    });
    // Float rounding of the bound's inputs allows a few ulps; the derivation allows nothing more.
    EXPECT_LE(worst.inside, 1.0 + 1e-4);
    EXPECT_LE(worst.tight, 1.0 + 1e-4);
    EXPECT_LE(worst.centered, 1.0 + 1e-4);
    std::printf("largest l_max/s over %d configurations: %.6f; largest |A(p-C)| %.6f\n", kConfigurations, worst.ratio,
                worst.inside);
    // The bound must also be reasonably tight near the mirror direction, or the test proves little.
    EXPECT_GT(worst.ratio, 0.5);
}

// Patch lobes (GlossyVpls::Patch) are GGX lobes of the widened α' = slcPatchAlpha(α, |n̄|) about the mean
// normal: α' lies in [α, 1], is α for a flat patch and grows as the normals spread, and the bounds hold
// for the lobes of such α' as for any α.
TEST(BoundsTest, PatchLobesWidenWithTheSpreadAndKeepTheBounds) {
    for (float alpha : {SLC_ALPHA_MIN, 0.05f, 0.3f, 1.0f}) {
        EXPECT_NEAR(slcPatchAlpha(alpha, 1.0f), alpha, 1e-7f * alpha) << "a flat patch widens nothing";
        float last = slcPatchAlpha(alpha, 1.0f);
        for (float meanLength : {0.9999f, 0.999f, 0.99f, 0.9f, 0.5f, 0.0f}) {
            const float widened = slcPatchAlpha(alpha, meanLength);
            EXPECT_GE(widened, last) << alpha << " " << meanLength;
            EXPECT_LE(widened, 1.0f);
            last = widened;
        }
        EXPECT_EQ(slcPatchAlpha(alpha, 0.0f), 1.0f) << "opposed normals: the widest lobe";
    }
    // A spread of 1° (|n̄| = cos 1° for two normals 2° apart) on the gold torus's α = 0.05: α'² − α² =
    // 2 (1 − cos 1°) = 3.05e-4, so α' = 0.0529.
    EXPECT_NEAR(slcPatchAlpha(0.05f, std::cos(0.0174533f)), std::sqrt(0.0025f + 2.0f * (1.0f - std::cos(0.0174533f))),
                1e-6f);
    const BoundWorst worst = worstOverConfigurations(200000, 777, [](std::mt19937& rng) {
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        const float alpha = SLC_ALPHA_MIN * std::pow(1.0f / SLC_ALPHA_MIN, unit(rng));
        return slcPatchAlpha(alpha, 1.0f - 0.05f * unit(rng) * unit(rng));  // mostly small spreads
    });
    EXPECT_LE(worst.inside, 1.0 + 1e-4);
    EXPECT_LE(worst.tight, 1.0 + 1e-4);
    EXPECT_LE(worst.centered, 1.0 + 1e-4);
    EXPECT_GT(worst.ratio, 0.5);
}

TEST(BoundsTest, SpheroidReachesAndAlphaOneSphere) {
    const vec3 x(1.0f, 2.0f, 3.0f), n(0.0f, 1.0f, 0.0f);
    for (float alpha : {SLC_ALPHA_MIN, 0.02f, 0.1f, 0.5f, 1.0f}) {
        for (float cosI : {1.0f, 0.5f, 1e-3f}) {
            const vec3 wi = normalize(vec3(std::sqrt(1.0f - cosI * cosI), cosI, 0.0f));
            const float r = 2.5f;
            const SlcSpheroid e = slcGlossySpheroid(x, n, wi, alpha, r);
            const float forward = dot(e.center + e.axis * e.a - x, e.axis);
            const float backward = dot(x - (e.center - e.axis * e.a), e.axis);
            EXPECT_NEAR(forward, r / alpha, 1e-5f * r / alpha);
            EXPECT_NEAR(backward, r * alpha, 1e-4f * r);
            EXPECT_FLOAT_EQ(e.b, r);
            EXPECT_NEAR(length(slcMirror(n, wi) - e.axis), 0.0f, 1e-6f);
            if (alpha == 1.0f) {
                EXPECT_NEAR(length(e.center - x), 0.0f, 1e-6f);
                EXPECT_FLOAT_EQ(e.a, r);
                EXPECT_FLOAT_EQ(slcGlossyCenteredSphere(x, alpha, r).radius, r);
            }
        }
    }
}

TEST(BoundsTest, DiffuseSphereContainsRangeLobe) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const vec3 x(0.0f), n(0.0f, 0.0f, 1.0f);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        const vec3 flux(unit(rng) + 0.01f, unit(rng), unit(rng));
        const vec3 albedo(unit(rng), unit(rng) + 0.01f, unit(rng));
        const float delta = 0.001f + unit(rng), xi = 1.0f - unit(rng) * 0.999f;
        const float bigR = slcDiffuseRange(flux, albedo, delta, xi);
        const SlcSphere s = slcDiffuseSphere(x, n, bigR);
        const vec3 wo = polar(unit(rng), 6.2831853f * unit(rng));
        const float lmax = std::sqrt(slcMax3(slcDiffuseIntensity(n, wo, albedo, flux)) / (delta * xi));
        EXPECT_NEAR(lmax, bigR * std::sqrt(wo.z), 1e-4f * bigR);
        const vec3 p = x + wo * (lmax * unit(rng));
        worst = std::max(worst, double(length(p - s.center) / s.radius));
    }
    EXPECT_LE(worst, 1.0 + 1e-5);
}

TEST(BoundsTest, StableFormsMatchDefinitions) {
    for (float alpha : {0.01f, 0.1f, 0.7f, 1.0f})
        for (float c : {1.0f, 0.7f, 0.2f, 0.01f}) {
            // G1^dist/cos = 1/((1+Λ) cos)
            const float direct = 1.0f / ((1.0f + slcSmithLambda(alpha, c)) * c);
            EXPECT_NEAR(slcG1DistOverCos(alpha, c), direct, 1e-4f * direct);
            // Λ from tan: (−1 + sqrt(1 + α² tan²θ)) / 2
            const float tan2 = (1.0f - c * c) / (c * c);
            EXPECT_NEAR(slcSmithLambda(alpha, c), 0.5f * (-1.0f + std::sqrt(1.0f + alpha * alpha * tan2)),
                        1e-4f * (1.0f + slcSmithLambda(alpha, c)));
        }
    // Grazing limit 2/α, no division by zero.
    EXPECT_NEAR(slcG1DistOverCos(0.1f, 0.0f), 20.0f, 1e-4f);
    // F_max equals Schlick at cos(π/4 + θ_i/2).
    for (float c : {1.0f, 0.5f, 0.0f}) {
        const float expected = 0.04f + 0.96f * std::pow(1.0f - std::cos(0.785398f + 0.5f * std::acos(c)), 5.0f);
        EXPECT_NEAR(slcFresnelMax(vec3(0.04f), c).x, expected, 1e-5f);
    }
    // GGX D in the cancellation-free form equals the textbook form away from the peak.
    const float alpha = 0.3f, cosH = 0.8f;
    const float textbook = alpha * alpha / (SLC_PI * std::pow(cosH * cosH * (alpha * alpha - 1.0f) + 1.0f, 2.0f));
    EXPECT_NEAR(slcGgxD(alpha, cosH, 1.0f - cosH * cosH), textbook, 1e-5f * textbook);
}

TEST(BoundsTest, NoNanOrInfAtExtremes) {
    const vec3 x(0.0f), n(0.0f, 0.0f, 1.0f);
    const float smallestXi = 1.0f - slcUnitFloat(0xffffffffu);  // 2^-24
    ASSERT_GT(smallestXi, 0.0f);
    for (float flux : {0.0f, 1e-30f, 1.0f, 1e30f})
        for (float alpha : {SLC_ALPHA_MIN, 1.0f})
            for (float cosI : {1e-6f, 1.0f})
                for (float xi : {smallestXi, 1.0f}) {
                    SlcVpl v{};
                    const vec3 wi = polar(cosI, 0.3f);
                    v.positionKind = vec4(x, float(SLC_KIND_GLOSSY));
                    v.normalSite = vec4(n, 0.0f);
                    v.wiXi = vec4(wi, 1.0f);
                    v.fluxRange = vec4(vec3(flux), 0.0f);
                    v.albedoAlpha = vec4(vec3(0.5f), alpha);
                    v.f0 = vec4(vec3(1.0f), 0.0f);
                    for (uint kind : {SLC_KIND_DIFFUSE, SLC_KIND_GLOSSY}) {
                        v.positionKind.w = float(kind);
                        const SlcVpl out = slcAssignRange(v, 1e-3f, xi);
                        EXPECT_TRUE(finite(vec3(out.fluxRange)) && finite(out.fluxRange.w));
                        EXPECT_TRUE(finite(vec3(out.centerExtent)) && finite(out.centerExtent.w));
                        EXPECT_TRUE(finite(vec3(out.axisB)) && finite(out.axisB.w));
                        EXPECT_EQ(out.f0.w > 0.0f, flux > 0.0f);
                        for (float distance : {0.0f, 1e-6f, 1.0f, 1e6f}) {
                            const vec3 receiver = x + normalize(vec3(0.1f, 0.2f, 1.0f)) * distance;
                            for (bool roulette : {false, true}) {
                                const SlcEvaluation e = slcEvaluateVpl(out, receiver, -n, 1e-3f, roulette, roulette);
                                EXPECT_TRUE(finite(e.irradiance)) << flux << " " << alpha << " " << distance;
                            }
                        }
                    }
                }
}

// Configuration i of the roulette property tests: a VPL facing +z with random α (log-uniform from α_min),
// ω_i, flux, albedo and F0, every fourth one diffuse, every second one 10^4 units from the origin, its
// range assigned at δ = 0.01 (it may be zero).
SlcVpl randomRangedVpl(std::mt19937& rng, int i) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const float alpha = SLC_ALPHA_MIN * std::pow(1.0f / SLC_ALPHA_MIN, unit(rng));
    const vec3 n = polar(1.0f, 0.0f);
    const vec3 wi = polar(std::pow(1e-3f, unit(rng)), 6.2831853f * unit(rng));
    const vec3 origin = i % 2 ? vec3(1e4f, -2e4f, 3e4f) : vec3(0.0f);
    SlcVpl v{};
    v.positionKind =
        vec4(origin + vec3(unit(rng), unit(rng), unit(rng)), float(i % 4 == 0 ? SLC_KIND_DIFFUSE : SLC_KIND_GLOSSY));
    v.normalSite = vec4(n, 0.0f);
    v.wiXi = vec4(wi, 1.0f);
    v.fluxRange = vec4(vec3(unit(rng), unit(rng), unit(rng)) * 0.05f, 0.0f);
    v.albedoAlpha = vec4(vec3(0.2f + unit(rng)), alpha);
    v.f0 = vec4(vec3(0.04f + unit(rng) * 0.9f), 0.0f);
    return slcAssignRange(v, 0.01f, 1.0f - slcUnitFloat(slcHash(uint(i))));
}

// slcInsideBound (splat's exact test where a proxy becomes a screen quad) holds every receiver at which the
// roulette passes, for every bound and both kinds, also for VPLs 1e4 units from the origin, where the
// stored world-space centre would be off by an ulp of 1e4 (the test works from x − x_v instead).
TEST(BoundsTest, InsideBoundHoldsEveryReceiverThatPassesTheRoulette) {
    std::mt19937 rng(777);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int passed = 0;
    for (int i = 0; i < 200000; ++i) {
        const SlcVpl v = randomRangedVpl(rng, i);
        if (!(v.fluxRange.w > 0.0f)) continue;
        // A receiver within a few ranges of the VPL, facing it.
        const vec3 x =
            vec3(v.positionKind) + polar(unit(rng), 6.2831853f * unit(rng)) * (v.fluxRange.w * 1.5f * unit(rng));
        const vec3 nx = normalize(vec3(v.positionKind) - x + vec3(1e-6f));
        if (!slcEvaluateVpl(v, x, nx, 0.01f, true, false).passed) continue;
        ++passed;
        for (int bound : {SLC_BOUND_ELLIPSOID, SLC_BOUND_SPHERE, SLC_BOUND_TIGHT_SPHERE})
            ASSERT_TRUE(slcInsideBound(v, bound, x)) << "configuration " << i << " bound " << bound;
    }
    EXPECT_GT(passed, 10000) << "too few receivers passed the roulette to test anything";
}

// The tiled method's tests at one pixel: a receiver that passes the roulette, seen by a random camera and
// reconstructed from its pixel's depth (10^4 units out, many pixels off its pixel's ray), defines its
// region from its own view-space position as the extent passes do; no bound may miss that region, the
// region is not behind the VPL's tangent plane, and a coarse pyramid around it keeps the VPL.
TEST(BoundsTest, TileTestsKeepEveryReceiverThatPassesTheRoulette) {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int passed = 0;
    for (int i = 0; i < 100000; ++i) {
        const SlcVpl v = randomRangedVpl(rng, i);
        if (!(v.fluxRange.w > 0.0f)) continue;
        const vec3 near =
            vec3(v.positionKind) + polar(unit(rng), 6.2831853f * unit(rng)) * (v.fluxRange.w * 1.5f * unit(rng));
        // A camera 0.5 to 20 units from that point, looking at it from a random side.
        const vec3 eye = near + polar(2.0f * unit(rng) - 1.0f, 6.2831853f * unit(rng)) * (0.5f + 19.5f * unit(rng));
        const glm::mat4 view =
            glm::lookAt(eye, near + vec3(0.01f * unit(rng), 0.01f * unit(rng), 0.0f), vec3(0.3f, 0.0f, 1.0f));
        const glm::mat4 proj = glm::perspective(glm::radians(20.0f + 70.0f * unit(rng)), 16.0f / 9.0f, 0.05f, 100.0f);
        const vec4 clip = proj * view * vec4(near, 1.0f);
        if (!(clip.w > 0.0f)) continue;
        // The receiver as the engine has it: reconstructed at its 1920×1080 pixel's centre from the depth
        // (slcReconstructPosition), so off the exact ray by the rounding of its coordinates.
        const vec2 size(1920.0f, 1080.0f), pixel = 2.0f / size;
        const vec2 centre = (glm::floor((vec2(clip) / clip.w * 0.5f + 0.5f) * size) + 0.5f) / size * 2.0f - 1.0f;
        const vec4 world = glm::inverse(proj * view) * vec4(centre, clip.z / clip.w, 1.0f);
        const vec3 x = vec3(world) / world.w;
        const vec3 nx = normalize(vec3(v.positionKind) - x + vec3(1e-6f));
        if (!slcEvaluateVpl(v, x, nx, 0.01f, true, false).passed) continue;
        // Its region, from its own view-space position as slc_tiled_slots.glsl reduces it (slope = p.xy / d),
        // and a coarse pyramid around it with other receivers' slopes up to 64 pixels away.
        const vec3 p = vec3(view * vec4(x, 1.0f));
        const float depth = -p.z;
        const vec2 slope = vec2(p) / depth;
        const SlcRegion region = slcMakeRegionFromSlopes(slope, slope, depth, depth);
        const vec2 spread = 64.0f * pixel * glm::tan(glm::radians(45.0f));
        const SlcRegion coarse =
            slcMakeRegionFromSlopes(slope - spread * unit(rng), slope + spread * unit(rng), 1.0f, 1.0f);
        ++passed;
        ASSERT_FALSE(slcVplMissesBox(slcMakeCullBound(v, view, SLC_BOUND_ELLIPSOID), x, x)) << "configuration " << i;
        for (int bound : {SLC_BOUND_ELLIPSOID, SLC_BOUND_SPHERE, SLC_BOUND_TIGHT_SPHERE}) {
            ASSERT_TRUE(slcVplInRegion(v, view, bound, region)) << "configuration " << i << " bound " << bound;
            ASSERT_TRUE(slcVplInPyramid(v, view, bound, coarse)) << "configuration " << i << " bound " << bound;
        }
    }
    EXPECT_GT(passed, 5000) << "too few receivers passed the roulette to test anything";
}

// slcVplMissesBox (the tile tests' tangent-plane and lobe test) never misses a box that holds a receiver at
// which a VPL passes the roulette: receivers on, just above and just below the VPL's tangent plane (cos θ_o
// down to 1e-9, and points built in the plane, whose heights are pure rounding), at a diffuse lobe's edge
// or up to two ranges away, with random normals, diffuse and glossy (every third VPL, α = 0.001 to 1), 0
// or 2·10^4 units from the origin, each in the point box and in a random box around it. And it does cull:
// receivers in a diffuse VPL's plane farther than R/4 are out of reach almost always.
TEST(BoundsTest, BoxTestKeepsEveryReceiverThatPassesTheRoulette) {
    std::mt19937 rng(31337);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int passed = 0, glossyPassed = 0, inPlane = 0, inPlaneMissed = 0;
    for (int i = 0; i < 300000; ++i) {
        const vec3 n = polar(2.0f * unit(rng) - 1.0f, 6.2831853f * unit(rng));
        const vec3 t = normalize(cross(n, std::abs(n.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0)));
        const vec3 b = cross(n, t);
        const vec3 origin = i % 2 ? vec3(1e4f, -2e4f, 3e4f) * unit(rng) : vec3(0.0f);
        const bool glossy = i % 3 == 0;
        // Glossy: ω_i down to 1e-3 from grazing, so that mirror directions run along the tangent plane too.
        const float cosI = std::pow(10.0f, -3.0f * unit(rng)), alpha = std::pow(10.0f, -3.0f * unit(rng));
        const vec3 wi = glossy ? normalize(n * cosI + t * std::sqrt(1.0f - cosI * cosI)) : n;
        SlcVpl v{};
        v.positionKind =
            vec4(origin + vec3(unit(rng), unit(rng), unit(rng)), float(glossy ? SLC_KIND_GLOSSY : SLC_KIND_DIFFUSE));
        v.normalSite = vec4(n, 0.0f);
        v.wiXi = vec4(wi, 1.0f);
        v.fluxRange = vec4(vec3(unit(rng), unit(rng), unit(rng)) * 0.05f, 0.0f);
        v.albedoAlpha =
            vec4(glossy ? vec3(0.0f) : vec3(0.2f + unit(rng)), glossy ? std::max(alpha, SLC_ALPHA_MIN) : 1.0f);
        v.f0 = vec4(glossy ? vec3(0.04f + 0.9f * unit(rng)) : vec3(0.0f), 0.0f);
        v = slcAssignRange(v, 0.01f, 1.0f - slcUnitFloat(slcHash(uint(i))));
        const float range = v.fluxRange.w;
        if (!(range > 0.0f)) continue;
        const SlcCullBound cb = slcMakeCullBound(v, glm::mat4(1.0f), SLC_BOUND_ELLIPSOID);
        // A receiver at distance l in direction cos θ_o = c from the normal: in the tangent plane (c = 0,
        // built from two tangent vectors) 2R·10^-6 to 2R away; barely above it (c down to 1e-9) or anywhere
        // above it, within a relative 1e-5 of the diffuse lobe's edge l_max = R·sqrt(c); barely below it.
        // Glossy, also near its mirror direction, up to r/α away.
        const int shape = i % 4;
        const float c = shape == 0   ? 0.0f
                        : shape == 1 ? std::pow(10.0f, -9.0f * unit(rng))
                        : shape == 2 ? unit(rng)
                                     : -std::pow(10.0f, -9.0f * unit(rng));
        const float phi = 6.2831853f * unit(rng);
        const float l = shape == 1 || shape == 2 ? range * std::sqrt(c) * (1.0f + 1e-5f * (2.0f * unit(rng) - 1.0f))
                                                 : 2.0f * range * std::pow(10.0f, -6.0f * unit(rng));
        const vec3 along = t * std::cos(phi) + b * std::sin(phi);
        const vec3 mirror =
            slcMirror(n, wi) + vec3(2.0f * unit(rng) - 1.0f, 2.0f * unit(rng) - 1.0f, 2.0f * unit(rng) - 1.0f) * alpha;
        const vec3 x =
            glossy && shape == 2
                ? vec3(v.positionKind) + normalize(mirror) * (range / v.albedoAlpha.w * unit(rng) * unit(rng))
                : vec3(v.positionKind) + along * (l * std::sqrt(1.0f - c * c)) + n * (l * c);
        const vec3 nx = normalize(vec3(v.positionKind) - x + vec3(1e-6f));
        const bool pass = slcEvaluateVpl(v, x, nx, 0.01f, true, false).passed;
        const vec3 grow = vec3(unit(rng), unit(rng), unit(rng)) * (range * unit(rng));
        if (pass) {
            ++passed;
            glossyPassed += glossy ? 1 : 0;
            ASSERT_FALSE(slcVplMissesBox(cb, x, x)) << "configuration " << i;
            ASSERT_FALSE(slcVplMissesBox(cb, x - grow * unit(rng), x + grow * unit(rng))) << "configuration " << i;
        }
        if (!glossy && shape == 0 && l > 0.25f * range) {
            ++inPlane;
            inPlaneMissed += slcVplMissesBox(cb, x, x) ? 1 : 0;
        }
    }
    EXPECT_GT(passed, 20000) << "too few receivers passed the roulette to test anything";
    EXPECT_GT(glossyPassed, 5000) << "too few receivers passed a glossy VPL's roulette";
    // Measured: every one of them is missed; 0.99 leaves room for heights that rounding makes positive.
    EXPECT_GT(inPlaneMissed, 0.99 * inPlane) << inPlaneMissed << " of " << inPlane;
}

// A bound grown by slcGrownSemiAxes holds every point within `slack` of the bound: its support function
// (sqrt(b² + (a² − b²)(ν·w)²) for a spheroid) exceeds the bound's by at least the slack in every direction
// ν. Adding the slack to each semi-axis fails this for needles: at a = 50b its support across the axis at
// an angle grows by 0.28·slack only.
TEST(BoundsTest, GrownSemiAxesHoldEveryPointWithinTheSlack) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> cosine(-1.0, 1.0);
    for (double ratio : {1.0, 1.5, 10.0, 50.0, 5000.0})
        for (double slackOverB : {1e-4, 1e-2, 1.0, 30.0}) {
            const float b = 0.37f, a = float(ratio) * b, slack = float(slackOverB) * b;
            const vec2 grown = slcGrownSemiAxes(a, b, slack);
            EXPECT_GE(grown.x, grown.y);
            for (int i = 0; i < 2000; ++i) {
                const double c = i == 0 ? 0.0 : i == 1 ? 1.0 : cosine(rng);  // ν·w
                const double h = std::sqrt(double(b) * b + (double(a) * a - double(b) * b) * c * c);
                const double g = std::sqrt(double(grown.y) * grown.y +
                                           (double(grown.x) * grown.x - double(grown.y) * grown.y) * c * c);
                ASSERT_GE(g, (h + slack) * (1.0 - 1e-6))
                    << "a/b " << ratio << " slack/b " << slackOverB << " cos " << c;
            }
        }
}

}  // namespace
