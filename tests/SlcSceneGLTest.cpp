// GL tests of the SLC module inside the engine, on built-in scenes.
//   Unbiasedness: over 64 seeds (same VPLs, same K) the mean of `nocull` converges to `reference`: the MSE
//   of the mean falls like 1/N, and 8×8-pixel block averages agree within 4 standard errors; for E and, with
//   glossy receivers, for L_s; for four accumulated frames (Settings::temporal) against `reference`
//   accumulated over the same frames; with glossy groups.
//   Site sampling: over VPL sets, strata and importance-sampled sites converge to the RSM's exact sum.
//   The `diffuse` scene generates no glossy VPL and reports the glossy passes skipped.
//   A 1e30 W/sr light and roughness at the α clamp stay finite in every method.
//   A second context sharing the first's objects renders every method's image of the first.
#include "gl_test.h"
#include "convergence.h"
#include "small_settings.h"

#include "io/image_io.h"
#include "render/renderer.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

namespace {

using slctest::expectConvergence;
using slctest::GLTest;
using slctest::readTexture;

class SlcSceneGLTest : public GLTest {};

// Container objects (vertex arrays, framebuffers) are not shared between GL contexts: from a second EGL
// context sharing the first's objects, splat and clustered returned E = 0 and left GL_INVALID_OPERATION
// (their proxy passes drew with the first context's vertex array and framebuffer). Every method now gives
// the first context's image there, bit for bit, without a GL error.
TEST_F(SlcSceneGLTest, EveryMethodRendersFromASecondContextThatSharesTheFirstsObjects) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::makeBuiltinScene("room"));
    const glm::ivec2 size(64, 36);
    engine::RenderSettings settings = slctest::smallSettings(size, 128, 128, 1024);
    renderer.render(settings);  // the G-buffer and the RSM, in the first context
    for (slc::Method method : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered}) {
        slc::Settings s = settings.slc;
        s.method = method;
        renderer.slc().render(renderer.slcInputs(), s, renderer.irradianceTexture(), 0);
        const std::vector<glm::vec4> first = readTexture(renderer.irradianceTexture(), size);
        double total = 0.0;
        for (const glm::vec4& e : first) total += e.x + e.y + e.z;
        EXPECT_GT(total, 0.0) << slc::toString(method);
        {
            const std::unique_ptr<engine::GlContext> second = context().createSharing();
            renderer.slc().render(renderer.slcInputs(), s, renderer.irradianceTexture(), 0);
            const std::vector<glm::vec4> shared = readTexture(renderer.irradianceTexture(), size);
            EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << slc::toString(method);
            EXPECT_EQ(std::memcmp(shared.data(), first.data(), first.size() * sizeof(glm::vec4)), 0)
                << slc::toString(method) << ": the second context's image differs";
        }
        context().makeCurrent();
    }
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
    const double survival =
        (stats.diffuse.truePositives + stats.glossy.truePositives) / (stats.diffuse.positives + stats.glossy.positives);
    std::printf("roulette survival: %.3f of evaluated VPLs\n", survival);
    ASSERT_GT(survival, 0.02);
    ASSERT_LT(survival, 0.9);

    expectConvergence(
        reference, settings.slc, settings.size,
        [&](const slc::Settings& s) {
            renderer.slc().render(inputs, s, out);
            return readTexture(out, settings.size);
        },
        "E");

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

    // Glossy groups: glossy VPLs interleaved 2 × 2 at K = 4, each carrying its group's flux; with the filter
    // the glossy part is filtered apart. `reference` of the same VPLs is the limit.
    slc::Settings grouped = settings.slc;
    grouped.interleave = 4;
    grouped.glossyInterleave = 2;
    grouped.filter = true;
    grouped.method = slc::Method::Reference;
    renderer.slc().render(inputs, grouped, out);
    expectConvergence(
        readTexture(out, settings.size), grouped, settings.size,
        [&](const slc::Settings& s) {
            renderer.slc().render(inputs, s, out);
            return readTexture(out, settings.size);
        },
        "E, glossy VPLs at K_g = 2 of K = 4");

    // Glossy receivers: L_s of the same evaluations, against `reference`'s L_s (the receiver BRDF in the
    // exact sum); E is unchanged by them.
    slc::Settings glossy = settings.slc;
    glossy.glossyReceivers = true;
    const GLuint specular = renderer.specularTexture();
    renderer.slc().render(inputs, glossy, out, specular);
    EXPECT_EQ(
        std::memcmp(readTexture(out, settings.size).data(), reference.data(), reference.size() * sizeof(glm::vec4)), 0)
        << "glossy receivers changed reference's E";
    const std::vector<glm::vec4> referenceSpecular = readTexture(specular, settings.size);
    double lit = 0.0;
    for (const glm::vec4& v : referenceSpecular) lit += double(v.x) + v.y + v.z;
    ASSERT_GT(lit, 0.0) << "no L_s, nothing compared";
    expectConvergence(
        referenceSpecular, glossy, settings.size,
        [&](const slc::Settings& s) {
            renderer.slc().render(inputs, s, out, specular);
            return readTexture(specular, settings.size);
        },
        "L_s");

    // The receiver-aware roulette: other probabilities (raised by each receiver's lobe), the same limits.
    glossy.receiverRoulette = true;
    expectConvergence(
        referenceSpecular, glossy, settings.size,
        [&](const slc::Settings& s) {
            renderer.slc().render(inputs, s, out, specular);
            return readTexture(specular, settings.size);
        },
        "L_s, receiver-aware roulette");
    expectConvergence(
        reference, glossy, settings.size,
        [&](const slc::Settings& s) {
            renderer.slc().render(inputs, s, out, specular);
            return readTexture(out, settings.size);
        },
        "E, receiver-aware roulette");
}

// The mean over floor pixels (normal up, on the floor plane) of each image row from `firstRow` down (top row
// first), and the mean change from row to row over the mean.
double floorRowVariation(const engine::ImageF& indirect, const engine::ImageF& gbuffer, int firstRow) {
    const int ny = engine::channelIndex(gbuffer, "N.Y"), py = engine::channelIndex(gbuffer, "P.Y");
    std::vector<double> rows;
    for (int y = firstRow; y < indirect.height; ++y) {
        double sum = 0.0;
        int count = 0;
        for (int x = 0; x < indirect.width; ++x)
            if (gbuffer.at(x, y, ny) > 0.9f && gbuffer.at(x, y, py) < 0.05f) {
                for (int c = 0; c < 3; ++c) sum += indirect.at(x, y, c);
                ++count;
            }
        if (count > indirect.width / 2) rows.push_back(sum / count);
    }
    double change = 0.0, mean = 0.0;
    for (std::size_t i = 0; i + 1 < rows.size(); ++i) change += std::abs(rows[i + 1] - rows[i]);
    for (double v : rows) mean += v;
    return rows.size() < 2 || mean <= 0.0 ? 0.0 : (change / double(rows.size() - 1)) / (mean / double(rows.size()));
}

// A floor seen at a grazing angle (the camera 25 cm above it): with the depth weight the filter shuts
// between rows (a relative depth step of several σ_d from one row to the next) and the K row classes stay
// unaveraged, horizontal bands; the plane weight (the default) averages along the floor. Measured at
// 192 × 108, 16,384 sites, a 128² RSM: the floor's row-to-row variation is 1.07 % (plane) and 1.08 % (depth)
// at K = 1, at K = 8 9.27 % with the depth weight and 1.09 % with the plane weight (glossy groups at K_g = 4).
TEST_F(SlcSceneGLTest, ThePlaneWeightedFilterDoesNotBandAGrazingFloor) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    engine::Scene scene = engine::makeBuiltinScene("room");
    scene.camera.position = {0.0f, 0.25f, 1.9f};
    scene.camera.target = scene.camera.position + glm::vec3(0.0f, -0.12f, -1.0f);
    scene.camera.yfov = glm::radians(60.0f);
    renderer.setScene(scene);
    engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{192, 108}, 128, 256, 16384);
    std::map<std::pair<slc::FilterEdge, int>, double> variation;
    for (slc::FilterEdge edge : slc::allValues<slc::FilterEdge>())
        for (int k : {1, 8}) {
            settings.slc.filterEdge = edge;
            settings.slc.interleave = k;
            renderer.render(settings);
            variation[{edge, k}] = floorRowVariation(renderer.readIndirect(), renderer.readGbuffer(), 76);
            std::printf("%s weight, K = %d: floor row-to-row variation %.4f\n", slc::toString(edge), k,
                        variation[{edge, k}]);
        }
    const double plane1 = variation[{slc::FilterEdge::Plane, 1}], plane8 = variation[{slc::FilterEdge::Plane, 8}];
    const double depth1 = variation[{slc::FilterEdge::Depth, 1}], depth8 = variation[{slc::FilterEdge::Depth, 8}];
    ASSERT_GT(plane1, 0.0);
    EXPECT_LE(plane8, 3.0 * plane1);
    EXPECT_GT(depth8, 3.0 * depth1) << "no bands to remove: the test has no teeth";
}

// Patch lobes (the default) against point VPLs on room's 64² RSM: each glossy VPL's α′ − α, averaged, falls
// as the sites grow (the patch is a site's stratum cell: 4 × 4, then 2 × 2 texels) and is 0 once a site is
// a texel, where the two give the same image bit for bit: the patch estimator converges to the point one.
TEST_F(SlcSceneGLTest, PatchLobesShrinkToThePointVplsAsSitesGrow) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::makeBuiltinScene("room"));
    double lastWidening = 1e30;
    for (int sites : {256, 1024, 4096}) {
        engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{64, 48}, 64, 256, sites);
        settings.slc.interleave = 2;
        std::vector<glm::vec4> images[2];
        std::vector<slc::Vpl> vpls[2];
        for (slc::GlossyVpls mode : {slc::GlossyVpls::Point, slc::GlossyVpls::Patch}) {
            settings.slc.glossyVpls = mode;
            renderer.render(settings);
            images[int(mode)] = readTexture(renderer.irradianceTexture(), settings.size);
            vpls[int(mode)] = renderer.slc().dumpVpls();
        }
        const auto& point = vpls[int(slc::GlossyVpls::Point)];
        const auto& patch = vpls[int(slc::GlossyVpls::Patch)];
        ASSERT_EQ(point.size(), patch.size()) << sites;
        double widening = 0.0;
        int glossy = 0;
        for (std::size_t i = 0; i < point.size(); ++i) {
            ASSERT_EQ(point[i].site, patch[i].site);
            if (!point[i].glossy) continue;
            EXPECT_GE(patch[i].alpha, point[i].alpha * (1.0f - 1e-6f)) << "site " << point[i].site;
            widening += double(patch[i].alpha) - point[i].alpha;
            ++glossy;
        }
        ASSERT_GT(glossy, 0);
        widening /= glossy;
        std::printf("%d sites: mean widening of the glossy VPLs' alpha %.3g\n", sites, widening);
        if (sites == 4096) {
            EXPECT_EQ(widening, 0.0);
            EXPECT_EQ(std::memcmp(images[0].data(), images[1].data(), images[0].size() * sizeof(glm::vec4)), 0)
                << "a site per texel: patch and point VPLs differ";
        } else {
            EXPECT_GT(widening, 0.0) << sites;
            EXPECT_LT(widening, lastWidening) << sites;
        }
        lastWidening = widening;
    }
}

// Site sampling is unbiased over VPL sets: with a site per RSM texel (64² sites on a 64² RSM) every texel is
// a point VPL and `reference` is the exact sum over the RSM; the mean over 64 VPL seeds of 1,024 sites
// converges to it both with strata and with importance-sampled sites (fluxes weighted by 1/pdf), by the
// same measure as the roulette's (MSE slope, 8 × 8 blocks within 4 standard errors). K = 1, filter off,
// distance clamp 0.1 m, point VPLs: patch lobes are a different, consistent estimator (PatchLobesShrinkToThePointVplsAsSitesGrow).
TEST_F(SlcSceneGLTest, SiteSamplingConvergesToTheRsmSumOverVplSets) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::makeBuiltinScene("room"));
    engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{64, 48}, 64, 256, 4096);
    settings.slc.interleave = 1;
    settings.slc.filter = false;
    settings.slc.glossyVpls = slc::GlossyVpls::Point;
    settings.slc.method = slc::Method::Reference;
    // The distance clamp (in the sum and in every estimate alike) bounds the 1/l² of a site next to a
    // receiver, whose heavy tail would otherwise make the slope say little.
    settings.slc.minDistance = 0.1f;
    // The diffuse VPLs, then all with every roughness ×4: point VPLs of the gold torus's α = 0.05 are needles
    // whose heavy tail (one VPL set in 16 doubled strata's MSE of the mean) leaves the slope to chance.
    for (slc::VplKinds kinds : {slc::VplKinds::Diffuse, slc::VplKinds::All}) {
        settings.slc.kinds = kinds;
        settings.roughnessScale = kinds == slc::VplKinds::All ? 4.0f : 1.0f;
        renderer.render(settings);
        const GLuint out = renderer.irradianceTexture();
        const std::vector<glm::vec4> rsmSum = readTexture(out, settings.size);
        for (slc::SiteSampling sampling : {slc::SiteSampling::Strata, slc::SiteSampling::Importance}) {
            engine::RenderSettings sampled = settings;
            sampled.slc.vplSites = 1024;
            sampled.slc.siteSampling = sampling;
            const std::string what = std::string(slc::toString(sampling)) + ", " + slc::toString(kinds) + " VPLs";
            // expectConvergence varies Settings::seed; here it is the VPL set's seed, the roulette's stays fixed.
            expectConvergence(
                rsmSum, sampled.slc, settings.size,
                [&](const slc::Settings& s) {
                    sampled.slc.vplSeed = s.seed;
                    renderer.render(sampled);
                    return readTexture(renderer.irradianceTexture(), settings.size);
                },
                what.c_str());
        }
    }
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
