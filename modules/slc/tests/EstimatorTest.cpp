// CPU test of the roulette estimator (slcEvaluateVpl): over ξ ~ U(0, 1], the expected contribution equals
// the exact one I(ω_o)/l²·cos θ_x in every channel, for coloured Φ and F0, glossy and diffuse VPLs. Each
// draw's VPL gets its range and bound from its ξ (slcAssignRange), as the range pass gives them, so the
// expectation includes the evaluation's per-pixel bound and half-space tests.
#include <slc/shared.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace {

using namespace slc::shared;

SlcVpl makeVpl(uint kind, vec3 flux, vec3 color, float alpha, vec3 wi) {
    SlcVpl v{};
    v.positionKind = vec4(0.0f, 0.0f, 0.0f, float(kind));
    v.normalSite = vec4(0.0f, 0.0f, 1.0f, 0.0f);
    v.wiXi = vec4(normalize(wi), 1.0f);
    v.fluxRange = vec4(flux, 0.0f);
    v.albedoAlpha = vec4(kind == SLC_KIND_DIFFUSE ? color : vec3(0.0f), alpha);
    v.f0 = vec4(kind == SLC_KIND_GLOSSY ? color : vec3(0.0f), 1.0f);
    return v;
}

struct Case {
    uint kind;
    vec3 flux, color;
    float alpha;
    vec3 wi, receiver, receiverNormal;
};

TEST(EstimatorTest, ExpectationOverXiEqualsExactContribution) {
    const Case cases[] = {
        {SLC_KIND_GLOSSY,
         {3.0f, 1.0f, 0.2f},
         {1.0f, 0.7f, 0.3f},
         0.1f,
         {0.3f, 0.0f, 1.0f},
         {-0.8f, 0.05f, 1.1f},
         {0.6f, 0.0f, -0.8f}},
        {SLC_KIND_GLOSSY,
         {0.5f, 2.0f, 1.0f},
         {0.04f, 0.04f, 0.04f},
         0.5f,
         {-0.5f, 0.2f, 0.4f},
         {1.5f, -0.3f, 0.9f},
         {-0.7f, 0.1f, -0.7f}},
        {SLC_KIND_DIFFUSE,
         {2.0f, 1.0f, 0.5f},
         {0.7f, 0.2f, 0.1f},
         1.0f,
         {0.0f, 0.0f, 1.0f},
         {2.0f, 1.0f, 0.5f},
         {-1.0f, 0.0f, 0.0f}},
    };
    constexpr int kDraws = 1000000;
    for (const Case& c : cases) {
        const SlcVpl base = makeVpl(c.kind, c.flux, c.color, c.alpha, c.wi);
        const vec3 nx = normalize(c.receiverNormal);
        const SlcEvaluation exact = slcEvaluateVpl(base, c.receiver, nx, 1.0f, false, false);
        ASSERT_GT(slcMax3(exact.irradiance), 0.0f);
        // Choose δ so that the survival probability is about 0.3: the roulette matters.
        const vec3 d = c.receiver - vec3(base.positionKind);
        const float l2 = dot(d, d);
        const float peak = slcMax3(slcVplIntensity(base, d / std::sqrt(l2)));
        const float delta = peak / (0.3f * l2);
        const float p = std::min(1.0f, peak / (delta * l2));
        double sum[3] = {0, 0, 0};
        int passed = 0;
        for (int i = 0; i < kDraws; ++i) {
            const SlcVpl v = slcAssignRange(base, delta, slcVplXi(99u, uint(i)));
            const SlcEvaluation e = slcEvaluateVpl(v, c.receiver, nx, delta, true, true);
            passed += e.passed ? 1 : 0;
            for (int ch = 0; ch < 3; ++ch) sum[ch] += e.irradiance[ch];
        }
        EXPECT_NEAR(double(passed) / kDraws, p, 5.0 * std::sqrt(p * (1 - p) / kDraws));
        for (int ch = 0; ch < 3; ++ch) {
            const double mean = sum[ch] / kDraws;
            const double expected = exact.irradiance[ch];
            // The estimator is w·1[ξ < p] with w = expected/p: standard error w·sqrt(p(1−p)/n); 5σ.
            const double sigma = expected / p * std::sqrt(p * (1 - p) / kDraws);
            EXPECT_NEAR(mean, expected, 5.0 * sigma + 1e-6 * expected) << "kind " << c.kind << " channel " << ch;
        }
    }
}

TEST(EstimatorTest, WithinRangeIsExactAndBeyondIsHorvitzThompson) {
    const SlcVpl v0 = makeVpl(SLC_KIND_DIFFUSE, {1.0f, 0.5f, 0.25f}, {1.0f, 1.0f, 1.0f}, 1.0f, {0, 0, 1});
    const vec3 x(0.0f, 0.0f, 2.0f), nx(0.0f, 0.0f, -1.0f);
    const SlcEvaluation exact = slcEvaluateVpl(v0, x, nx, 1e-3f, false, false);
    // p = 1 (δ tiny): the roulette returns the exact value.
    SlcVpl v = slcAssignRange(v0, 1e-6f, 0.999f);
    const SlcEvaluation near = slcEvaluateVpl(v, x, nx, 1e-6f, true, true);
    EXPECT_TRUE(near.passed);
    for (int ch = 0; ch < 3; ++ch) EXPECT_FLOAT_EQ(near.irradiance[ch], exact.irradiance[ch]);
    // p < 1 and ξ below it: every channel is I_c·δ/max I (one weight for all channels, cos θ_x = 1 here).
    const float peak = slcMax3(slcVplIntensity(v, vec3(0, 0, 1)));
    const float delta = peak / 4.0f * 2.0f;  // p = peak/(δ l²) = 0.5
    v = slcAssignRange(v0, delta, 0.25f);
    const SlcEvaluation far = slcEvaluateVpl(v, x, nx, delta, true, true);
    EXPECT_TRUE(far.passed);
    const vec3 intensity = slcVplIntensity(v, vec3(0, 0, 1));
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(far.irradiance[ch], intensity[ch] * delta / peak, 1e-6f);
    v = slcAssignRange(v0, delta, 0.75f);
    EXPECT_FALSE(slcEvaluateVpl(v, x, nx, delta, true, true).passed);
}

// The per-pixel bound and half-space tests skip only receivers the roulette rejects: over random VPLs
// (both kinds, α from 0.01 to 1, δ from 1e-6 to 10, ξ random, ranges from slcAssignRange) and receivers,
// near the origin and 10^4 units away, the evaluation passes exactly when the bare roulette test
// ξ·δ·l² < max_c I_c passes, and evaluates whenever it passes.
TEST(EstimatorTest, PerPixelTestsSkipOnlyWhatTheRouletteRejects) {
    std::uint32_t state = 12345u;
    auto unit = [&]() { return slcUnitFloat(state = slcHash(state)); };
    auto direction = [&]() { return normalize(vec3(unit() - 0.5f, unit() - 0.5f, unit() - 0.5f) + vec3(1e-6f)); };
    int passed = 0, evaluated = 0, skipped = 0;
    constexpr int kConfigurations = 200000;
    for (int i = 0; i < kConfigurations; ++i) {
        const uint kind = unit() < 0.5f ? SLC_KIND_GLOSSY : SLC_KIND_DIFFUSE;
        const vec3 origin = i % 2 == 0 ? vec3(0.0f) : vec3(1e4f, -1e4f, 1e4f) * (0.5f + unit());
        SlcVpl v{};
        v.positionKind = vec4(origin + (vec3(unit(), unit(), unit()) - 0.5f), float(kind));
        const vec3 n = direction();
        vec3 wi = direction();
        if (dot(wi, n) < 0.0f) wi = -wi;
        v.normalSite = vec4(n, 0.0f);
        v.wiXi = vec4(wi, 1.0f);
        v.fluxRange = vec4(vec3(unit(), unit(), unit()) * 4.0f, 0.0f);
        const float alpha = slcClampAlpha(unit());
        const vec3 color(unit(), unit(), unit());
        v.albedoAlpha = vec4(kind == SLC_KIND_DIFFUSE ? color : vec3(0.0f), alpha);
        v.f0 = vec4(kind == SLC_KIND_GLOSSY ? color : vec3(0.0f), 1.0f);
        const float delta = std::pow(10.0f, -6.0f + 7.0f * unit());
        v = slcAssignRange(v, delta, slcVplXi(7u, uint(i)));
        const float reach = std::max(v.fluxRange.w, 1e-3f) * (kind == SLC_KIND_GLOSSY ? 1.0f / alpha : 1.0f);
        const vec3 x = vec3(v.positionKind) + direction() * (reach * 1.2f * unit());
        const vec3 nx = direction();
        const SlcEvaluation e = slcEvaluateVpl(v, x, nx, delta, true, true);
        ASSERT_EQ(e.passed, slcEvaluateVpl(v, x, nx, delta, true, false).passed) << "configuration " << i;
        // The bare roulette decision, as the evaluation makes it after its tests.
        const vec3 d = x - vec3(v.positionKind);
        const float l2 = std::max(dot(d, d), SLC_MIN_DISTANCE2);
        const float peak = slcMax3(slcVplIntensity(v, d * (1.0f / std::sqrt(l2))));
        const bool roulette = peak > 0.0f && v.wiXi.w * (delta * l2) < peak;
        ASSERT_EQ(e.passed, roulette) << "configuration " << i << " kind " << kind;
        ASSERT_TRUE(e.evaluated || !e.passed) << "configuration " << i;
        passed += e.passed ? 1 : 0;
        evaluated += e.evaluated ? 1 : 0;
        skipped += e.evaluated ? 0 : 1;
    }
    // The sampling puts receivers both inside and outside the bounds: the test is not vacuous.
    EXPECT_GT(passed, kConfigurations / 20);
    EXPECT_GT(skipped, kConfigurations / 5);
    EXPECT_GT(evaluated, passed);
}

TEST(EstimatorTest, XiIsInHalfOpenUnitInterval) {
    float lo = 1.0f, hi = 0.0f;
    for (uint i = 0; i < 100000u; ++i) {
        const float xi = slcVplXi(3u, i);
        lo = std::min(lo, xi);
        hi = std::max(hi, xi);
    }
    EXPECT_GT(lo, 0.0f);
    EXPECT_LE(hi, 1.0f);
    EXPECT_LT(lo, 1e-3f);
    EXPECT_GT(hi, 0.999f);
}

}  // namespace

// The distance clamp (Settings::minDistance, minDistance2 = l_min²): a receiver closer than l_min gets, in
// expectation over ξ, exactly what an unclamped receiver at l_min in the same direction gets (same ω_o, so
// the same intensity and cos θ_x; 1/l_min²), and the clamped roulette still passes only receivers the
// unclamped one passes (its p is lower), so every range and bound stays conservative. Receivers at l ≥ l_min
// are unchanged bit for bit.
TEST(EstimatorTest, DistanceClampEvaluatesOneOverLMinSquaredAndOnlyLowersTheProbability) {
    const SlcVpl base = makeVpl(SLC_KIND_GLOSSY, {3.0f, 1.0f, 0.2f}, {1.0f, 0.7f, 0.3f}, 0.2f, {0.3f, 0.0f, 1.0f});
    const float lMin = 0.5f, minDistance2 = lMin * lMin;
    const vec3 towards = normalize(vec3(-0.3f, 0.1f, 1.0f)), nx = normalize(vec3(0.2f, 0.0f, -1.0f));
    const vec3 close = towards * 0.1f, atLMin = towards * lMin, far = towards * 0.8f;
    // Roulette off: the clamped value at 0.1 is the unclamped value at l_min (float rounding of ω_o only).
    const SlcEvaluation clamped =
        slcEvaluateVplFor(base, close, nx, 1.0f, false, false, slcConstantReceiver(), minDistance2);
    const SlcEvaluation unclampedAtLMin = slcEvaluateVpl(base, atLMin, nx, 1.0f, false, false);
    const SlcEvaluation unclampedClose = slcEvaluateVpl(base, close, nx, 1.0f, false, false);
    ASSERT_GT(slcMax3(unclampedAtLMin.irradiance), 0.0f);
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_NEAR(clamped.irradiance[ch], unclampedAtLMin.irradiance[ch], 1e-5f * unclampedAtLMin.irradiance[ch]);
        EXPECT_NEAR(clamped.towardsVpl[ch], unclampedClose.towardsVpl[ch], 1e-7f);  // ω_o is the real one
        // (0.5 / 0.1)² = 25 times less than the unclamped value there
        EXPECT_NEAR(clamped.irradiance[ch] * 25.0f, unclampedClose.irradiance[ch],
                    1e-4f * unclampedClose.irradiance[ch]);
    }
    // Beyond l_min nothing changes, bit for bit.
    const SlcEvaluation farClamped =
        slcEvaluateVplFor(base, far, nx, 1.0f, false, false, slcConstantReceiver(), minDistance2);
    const SlcEvaluation farPlain = slcEvaluateVpl(base, far, nx, 1.0f, false, false);
    for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(farClamped.irradiance[ch], farPlain.irradiance[ch]);
    // Roulette on, p = 0.8 unclamped at l = 0.1 and 0.8/25 = 0.032 clamped: the mean over ξ is the clamped
    // value, and a draw that passes clamped passes unclamped (ranges come from the unclamped roulette).
    const float peak = slcMax3(slcVplIntensity(base, towards));  // ω_o: from the VPL to the receiver
    const float delta = peak / (0.8f * dot(close, close));
    const float p = std::min(1.0f, peak / (delta * minDistance2));
    constexpr int kDraws = 1000000;
    double sum[3] = {0, 0, 0};
    int passedUnclamped = 0;
    for (int i = 0; i < kDraws; ++i) {
        const SlcVpl v = slcAssignRange(base, delta, slcVplXi(5u, uint(i)));
        passedUnclamped += slcEvaluateVpl(v, close, nx, delta, true, true).passed ? 1 : 0;
        const SlcEvaluation e = slcEvaluateVplFor(v, close, nx, delta, true, true, slcConstantReceiver(), minDistance2);
        if (e.passed) {
            ASSERT_TRUE(slcEvaluateVpl(v, close, nx, delta, true, true).passed) << "draw " << i;
        }
        for (int ch = 0; ch < 3; ++ch) sum[ch] += e.irradiance[ch];
    }
    for (int ch = 0; ch < 3; ++ch) {
        const double expected = clamped.irradiance[ch];
        // w·1[ξ < p] with w = expected/p: standard error w·sqrt(p(1−p)/n); 5σ.
        const double sigma = expected / p * std::sqrt(p * (1 - p) / kDraws);
        EXPECT_NEAR(sum[ch] / kDraws, expected, 5.0 * sigma + 1e-6 * expected) << "channel " << ch;
    }
    EXPECT_NEAR(double(passedUnclamped) / kDraws, 0.8, 0.005);  // the unclamped roulette is not vacuous here
}
