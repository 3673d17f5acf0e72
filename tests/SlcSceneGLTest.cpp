// GL tests of the SLC module inside the engine, on built-in scenes.
//   Unbiasedness: over 64 seeds (same VPLs, same K) the mean of `nocull` converges to `reference`: the MSE
//   of the mean falls like 1/N, and 8×8-pixel block averages agree within 4 standard errors; for E and, with
//   glossy receivers, for L_s; and for four accumulated frames (Settings::temporal) against `reference`
//   accumulated over the same frames.
//   The `diffuse` scene generates no glossy VPL and reports the glossy passes skipped.
//   A 1e30 W/sr light and roughness at the α clamp stay finite in every method.
#include "gl_test.h"
#include "small_settings.h"

#include "render/renderer.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace {

using slctest::GLTest;
using slctest::readTexture;

class SlcSceneGLTest : public GLTest {};

// The mean of `nocull` over 64 seeds against `reference`, for one output (E, or L_s with glossy
// receivers): the MSE of the mean falls like 1/N, and 8×8-pixel block averages agree within 4 standard
// errors. `frame` renders one frame with the settings given and reads the output back.
void expectConvergence(const std::vector<glm::vec4>& reference, const slc::Settings& base, glm::ivec2 size,
                       const std::function<std::vector<glm::vec4>(const slc::Settings&)>& frame, const char* what) {
    SCOPED_TRACE(what);
    constexpr int kSeeds = 64;
    const std::size_t pixels = reference.size();
    std::vector<std::vector<glm::vec4>> images;
    for (int seed = 0; seed < kSeeds; ++seed) {
        slc::Settings s = base;
        s.method = slc::Method::NoCull;
        s.seed = std::uint32_t(seed * 7919 + 1);
        images.push_back(frame(s));
    }
    for (const auto& image : images)
        for (const glm::vec4& v : image) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));

    // MSE of the running mean against the reference, at N = 4 … 64; least-squares slope in log-log.
    std::vector<double> logN, logMse;
    for (int n = 4; n <= kSeeds; n *= 2) {
        double mse = 0.0;
        for (std::size_t i = 0; i < pixels; ++i)
            for (int c = 0; c < 3; ++c) {
                double mean = 0.0;
                for (int k = 0; k < n; ++k) mean += images[std::size_t(k)][i][c];
                mean /= n;
                const double e = mean - reference[i][c];
                mse += e * e;
            }
        mse /= double(pixels * 3);
        logN.push_back(std::log(double(n)));
        logMse.push_back(std::log(mse));
        std::printf("%s, N = %2d: MSE of the mean %.6g\n", what, n, mse);
    }
    const double mx = std::accumulate(logN.begin(), logN.end(), 0.0) / double(logN.size());
    const double my = std::accumulate(logMse.begin(), logMse.end(), 0.0) / double(logMse.size());
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < logN.size(); ++i) {
        sxy += (logN[i] - mx) * (logMse[i] - my);
        sxx += (logN[i] - mx) * (logN[i] - mx);
    }
    const double slope = sxy / sxx;
    std::printf("%s: log-log slope of the MSE %.3f\n", what, slope);
    EXPECT_NEAR(slope, -1.0, 0.25);

    // 8×8 blocks: seed mean of the block average within 4 standard errors of the reference block average.
    const int bw = size.x / 8, bh = size.y / 8;
    int blocks = 0, outside = 0;
    for (int by = 0; by < bh; ++by)
        for (int bx = 0; bx < bw; ++bx)
            for (int c = 0; c < 3; ++c) {
                auto blockAverage = [&](const std::vector<glm::vec4>& image) {
                    double sum = 0.0;
                    for (int y = 0; y < 8; ++y)
                        for (int x = 0; x < 8; ++x)
                            sum += image[std::size_t((by * 8 + y) * size.x + bx * 8 + x)][c];
                    return sum / 64.0;
                };
                const double ref = blockAverage(reference);
                std::vector<double> samples;
                for (const auto& image : images) samples.push_back(blockAverage(image));
                const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / kSeeds;
                double var = 0.0;
                for (double v : samples) var += (v - mean) * (v - mean);
                const double sd = std::sqrt(var / (kSeeds - 1));
                ++blocks;
                if (sd == 0.0) {
                    // No spread: every VPL passed with p = 1, so the estimate is the exact sum.
                    EXPECT_NEAR(mean, ref, 1e-5 * std::abs(ref) + 1e-30) << "block " << bx << "," << by;
                } else if (std::abs(mean - ref) > 4.0 * sd / std::sqrt(double(kSeeds))) {
                    ++outside;
                }
            }
    std::printf("%s: %d of %d block-channels outside 4 standard errors\n", what, outside, blocks);
    EXPECT_LE(outside, blocks / 100);
}


TEST_F(SlcSceneGLTest, NoCullConvergesToReferenceOverSeeds) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::makeBuiltinScene("room"));
    engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{64, 48}, 128, 256, 1024);
    settings.slc.interleave = 2;
    // δ near the default: most VPL-pixel pairs are in the roulette regime (p < 1), so the test has teeth.
    settings.slc.delta = 0.02f;
    settings.slc.method = slc::Method::Reference;
    renderer.render(settings);
    const slc::FrameInputs inputs = renderer.slcInputs();
    const GLuint out = renderer.irradianceTexture();
    const std::vector<glm::vec4> reference = readTexture(out, settings.size);

    // How much of the work is stochastic: the share of evaluated VPLs that survive the roulette.
    slc::Settings counted = settings.slc;
    counted.method = slc::Method::NoCull;
    counted.counters = true;
    renderer.slc().render(inputs, counted, out);
    const slc::FrameStats stats = renderer.slc().stats();
    const double survival = (stats.diffuse.truePositives + stats.glossy.truePositives) /
                            (stats.diffuse.positives + stats.glossy.positives);
    std::printf("roulette survival: %.3f of evaluated VPLs\n", survival);
    ASSERT_GT(survival, 0.02);
    ASSERT_LT(survival, 0.9);

    expectConvergence(reference, settings.slc, settings.size, [&](const slc::Settings& s) {
        renderer.slc().render(inputs, s, out);
        return readTexture(out, settings.size);
    }, "E");

    // Temporal accumulation: four still frames, each its own VPL set (the same four for every seed: only
    // the roulette seed varies) blended into the history; the seed mean of the accumulated image converges
    // to `reference` accumulated over the same four frames.
    auto accumulated = [&](const slc::Settings& s) {
        slc::Settings a = s;
        a.temporal = slc::Temporal::Accumulate;
        slc::FrameInputs in = inputs;
        for (std::uint32_t f = 0; f < 4; ++f) {
            in.frameIndex = f;
            renderer.slc().render(in, a, out);
        }
        return readTexture(out, settings.size);
    };
    expectConvergence(accumulated(settings.slc), settings.slc, settings.size, accumulated, "E, 4 accumulated frames");

    // Glossy receivers: L_s of the same evaluations, against `reference`'s L_s (the receiver BRDF in the
    // exact sum); E is unchanged by them.
    slc::Settings glossy = settings.slc;
    glossy.glossyReceivers = true;
    const GLuint specular = renderer.specularTexture();
    renderer.slc().render(inputs, glossy, out, specular);
    EXPECT_EQ(std::memcmp(readTexture(out, settings.size).data(), reference.data(), reference.size() * sizeof(glm::vec4)), 0)
        << "glossy receivers changed reference's E";
    const std::vector<glm::vec4> referenceSpecular = readTexture(specular, settings.size);
    double lit = 0.0;
    for (const glm::vec4& v : referenceSpecular) lit += double(v.x) + v.y + v.z;
    ASSERT_GT(lit, 0.0) << "no L_s, nothing compared";
    expectConvergence(referenceSpecular, glossy, settings.size, [&](const slc::Settings& s) {
        renderer.slc().render(inputs, s, out, specular);
        return readTexture(specular, settings.size);
    }, "L_s");

    // The receiver-aware roulette: other probabilities (raised by each receiver's lobe), the same limits.
    glossy.receiverRoulette = true;
    expectConvergence(referenceSpecular, glossy, settings.size, [&](const slc::Settings& s) {
        renderer.slc().render(inputs, s, out, specular);
        return readTexture(specular, settings.size);
    }, "L_s, receiver-aware roulette");
    expectConvergence(reference, glossy, settings.size, [&](const slc::Settings& s) {
        renderer.slc().render(inputs, s, out, specular);
        return readTexture(out, settings.size);
    }, "E, receiver-aware roulette");
}

TEST_F(SlcSceneGLTest, DiffuseSceneGeneratesNoGlossyVpls) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::makeBuiltinScene("diffuse"));
    engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{32, 24}, 64, 128, 256);
    renderer.render(settings);
    const slc::FrameStats stats = renderer.slc().stats();
    EXPECT_EQ(stats.glossyVpls, 0);
    EXPECT_GT(stats.diffuseVpls, 0);
    for (const char* pass : {"glossy_vpl_generation", "glossy_shading"})
        EXPECT_NE(std::find(stats.skippedPasses.begin(), stats.skippedPasses.end(), pass), stats.skippedPasses.end())
            << pass;
    for (const slc::Vpl& v : renderer.slc().dumpVpls()) EXPECT_FALSE(v.glossy);
}

}  // namespace

namespace {

// Absurd input stays finite in every method: a 1e30 W/sr point light, and every roughness at the α clamp
// (roughness scale 0.01) so glossy VPLs are needles.
TEST_F(SlcSceneGLTest, ExtremeFluxAndRoughnessStayFinite) {
    engine::Scene scene = engine::makeBuiltinScene("room");
    scene.light.type = engine::LightKind::Point;
    scene.light.intensity = 1e30f;
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(scene);
    engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{48, 32}, 64, 128, 1024);
    settings.roughnessScale = 0.01f;
    settings.slc.interleave = 2;
    for (slc::Method m : {slc::Method::Tiled, slc::Method::NoCull, slc::Method::Reference, slc::Method::Splat,
                          slc::Method::Clustered}) {
        settings.slc.method = m;
        renderer.render(settings);
        const engine::ImageF radiance = renderer.readRadiance(), irradiance = renderer.readIrradiance();
        for (const engine::ImageF* image : {&radiance, &irradiance})
            for (float v : image->pixels) ASSERT_TRUE(std::isfinite(v)) << slc::toString(m);
    }
}

}  // namespace
