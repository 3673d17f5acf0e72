// GL tests of the culling methods on built-in scenes:
//   identity: for fixed seeds, every method with every bound gives the `nocull` image (filter off), E and,
//             with glossy receivers, L_s;
//   counters: true positives do not depend on the bound, false positives fall sphere > tight > ellipsoid;
//   windows: tile lists over budget, worked through in windows, give the same image and counters; VPL
//            buffers bound in windows (forced small, and for real at 4,194,304 sites) give every method's
//            image of one buffer;
//   many VPLs: 2^20 sites (tiled) and 2^18 (raster methods) give the nocull image.
// (The filter's tests are in modules/slc/tests/TiledListGLTest.cpp.)
#include "gl_test.h"
#include "small_settings.h"

#include "io/image_compare.h"
#include "render/renderer.h"

#include <slc/testing.h>
#include <slc/shared.h>

#include <cmath>
#include <cstring>
#include <algorithm>
#include <functional>
#include <map>
#include <glm/gtc/matrix_transform.hpp>
#include <cstdio>

namespace {

using slctest::GLTest;
using slctest::readTexture;

class TiledGLTest : public GLTest {};

struct Frame {
    engine::Renderer renderer{GLTest::context().procAddress(), slc::TimingClock::Finish};
    engine::RenderSettings settings;
    // vplWindowSites: slc::testing::setVplWindowSites before the first frame (0 = the driver's block).
    Frame(
        const std::string& scene, glm::ivec2 size, int sites, int k,
        const std::function<void(engine::Scene&)>& edit = [](engine::Scene&) {}, std::uint32_t vplWindowSites = 0)
        : settings(slctest::smallSettings(size, 128, 256, sites)) {
        slc::testing::setVplWindowSites(renderer.slc(), vplWindowSites);
        engine::Scene built = engine::makeBuiltinScene(scene);
        edit(built);
        renderer.setScene(built);
        settings.slc.interleave = k;
        settings.slc.filter = false;
        settings.slc.seed = 11;
        settings.slc.vplSeed = 5;
        settings.slc.method = slc::Method::NoCull;
        renderer.render(settings);
    }
    std::vector<glm::vec4> run(slc::Settings s) {
        renderer.slc().render(renderer.slcInputs(), s, renderer.irradianceTexture());
        return readTexture(renderer.irradianceTexture(), settings.size);
    }
    // With glossy receivers on: E and L_s.
    std::pair<std::vector<glm::vec4>, std::vector<glm::vec4>> runGlossy(slc::Settings s) {
        s.glossyReceivers = true;
        renderer.slc().render(renderer.slcInputs(), s, renderer.irradianceTexture(), renderer.specularTexture());
        return {readTexture(renderer.irradianceTexture(), settings.size),
                readTexture(renderer.specularTexture(), settings.size)};
    }
};

// Pixels whose E (rgb) differs from the reference in any bit.
int pixelsDiffering(const std::vector<glm::vec4>& image, const std::vector<glm::vec4>& reference) {
    int differing = 0;
    for (std::size_t i = 0; i < image.size(); ++i)
        differing += std::memcmp(&image[i], &reference[i], sizeof(glm::vec3)) != 0 ? 1 : 0;
    return differing;
}

// Largest per-pixel difference, relative to the nocull value (engine::largestRelativeDifference): with the
// shared evaluation and the same summation order the differences are expected to be exactly zero.
double worstRelative(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b) {
    return engine::largestRelativeDifference(a, b);
}

TEST_F(TiledGLTest, EveryMethodAndBoundGivesTheNoCullImage) {
    struct Case {
        const char* scene;
        int sites, k;
    };
    // The last case has 10,000 sites in one class: 313 words per tile list.
    for (const Case& c :
         {Case{"room", 4096, 1}, Case{"room", 4096, 8}, Case{"caustic", 4096, 1}, Case{"caustic", 4096, 8},
          Case{"diffuse", 4096, 1}, Case{"diffuse", 4096, 8}, Case{"room", 10000, 1}}) {
        Frame frame(c.scene, {64, 48}, c.sites, c.k);
        slc::Settings s = frame.settings.slc;
        const std::vector<glm::vec4> reference = frame.run(s);
        float peak = 0.0f;
        for (const glm::vec4& v : reference) peak = std::max(peak, v.x);
        ASSERT_GT(peak, 0.0f) << c.scene;
        for (slc::Method method : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered})
            for (slc::Bound bound : {slc::Bound::Sphere, slc::Bound::TightSphere, slc::Bound::Ellipsoid}) {
                if (c.sites > 4096 && method != slc::Method::Tiled) continue;  // the chunking case is tiled's
                s.method = method;
                s.bound = bound;
                const double worst = worstRelative(frame.run(s), reference);
                std::printf("%s K=%d sites=%d %s %s: largest relative difference %.3g\n", c.scene, c.k, c.sites,
                            slc::toString(method), slc::toString(bound), worst);
                EXPECT_LE(worst, 1e-4) << c.scene << " K=" << c.k << " " << slc::toString(method) << " "
                                       << slc::toString(bound);
            }
    }
}

// The distance clamp (Settings::minDistance) only lowers roulette probabilities, so the lists built for the
// unclamped roulette still hold every VPL that passes: every method and bound gives the clamped `nocull`
// image, and the clamp bites: 0.2 m in these rooms of about 4 m removes 1.2 % (room) and 3.0 % (caustic)
// of E at 64 × 48.
TEST_F(TiledGLTest, DistanceClampGivesTheNoCullImageInEveryMethod) {
    for (const char* scene : {"room", "caustic"}) {
        Frame frame(scene, {64, 48}, 4096, 4);
        slc::Settings s = frame.settings.slc;
        const std::vector<glm::vec4> unclamped = frame.run(s);
        s.minDistance = 0.2f;
        const std::vector<glm::vec4> reference = frame.run(s);
        double sumUnclamped = 0.0, sumClamped = 0.0;
        for (std::size_t i = 0; i < reference.size(); ++i)
            for (int c = 0; c < 3; ++c) sumUnclamped += unclamped[i][c], sumClamped += reference[i][c];
        std::printf("%s: the clamp removes %.3g of E\n", scene, 1.0 - sumClamped / sumUnclamped);
        EXPECT_LT(sumClamped, sumUnclamped * 0.99) << scene << ": the clamp removes (almost) nothing here";
        EXPECT_GT(sumClamped, 0.0) << scene;
        for (slc::Method method : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered})
            for (slc::Bound bound : {slc::Bound::Sphere, slc::Bound::TightSphere, slc::Bound::Ellipsoid}) {
                s.method = method;
                s.bound = bound;
                const double worst = worstRelative(frame.run(s), reference);
                EXPECT_LE(worst, 1e-4) << scene << " " << slc::toString(method) << " " << slc::toString(bound);
            }
    }
}

// Many VPLs: 2^20 sites (on a 1024² RSM, a texel per site) for `tiled`, 2^18 for the raster methods, give
// `nocull`'s image bit for bit, both scenes, K = 8. CI time: `clustered` emulates conservative raster in a
// geometry shader on llvmpipe (32 s per 2^18-site frame), so it runs once, on `room` with the ellipsoid.
TEST_F(TiledGLTest, AMillionSitesGiveTheNoCullImage) {
    for (const char* scene : {"caustic", "room"})
        for (int sites : {262144, 1048576}) {
            Frame frame(scene, {40, 24}, sites, 8, [](engine::Scene&) {});
            frame.settings.rsmSize = 1024;
            frame.renderer.render(frame.settings);
            slc::Settings s = frame.settings.slc;
            const std::vector<glm::vec4> reference = frame.run(s);
            double sum = 0.0;
            for (const glm::vec4& v : reference) sum += double(v.x) + v.y + v.z;
            ASSERT_GT(sum, 0.0) << scene << ": nothing lit, nothing compared";
            for (slc::Method method : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered})
                for (slc::Bound bound : {slc::Bound::Sphere, slc::Bound::TightSphere, slc::Bound::Ellipsoid}) {
                    if (sites > 262144 && method != slc::Method::Tiled) continue;
                    if (method == slc::Method::Clustered &&
                        (std::string(scene) != "room" || bound != slc::Bound::Ellipsoid))
                        continue;
                    s.method = method;
                    s.bound = bound;
                    const std::vector<glm::vec4> image = frame.run(s);
                    EXPECT_EQ(pixelsDiffering(image, reference), 0)
                        << scene << " " << sites << " sites " << slc::toString(method) << " " << slc::toString(bound)
                        << ": pixels that differ from nocull";
                }
        }
}

// Lists larger than their budget are culled and shaded in windows of VPL words, E and the counters
// accumulating in place: image and counters equal those of one window, bit for bit, in both list modes.
TEST_F(TiledGLTest, WindowsOfTheTileListsGiveTheSameImageAndCounters) {
    Frame frame("room", {64, 48}, 10000, 1);
    slc::Settings s = frame.settings.slc;
    s.method = slc::Method::NoCull;
    const std::vector<glm::vec4> reference = frame.run(s);
    s.method = slc::Method::Tiled;
    s.counters = true;
    // 10,000 sites in one class: 313 words per list (10 summary words: the lists' summaries of summaries are
    // used). 64×48 at T = 16 is 12 tiles of 16 lists, so a budget of three words per list (2,304 B) makes 105
    // windows per kind (one summary word each: not used), and one of 40 words 8 windows (two: used).
    const std::size_t perWord = 12 * slc::shared::SLC_TILE_LISTS_SUB * sizeof(std::uint32_t);
    for (bool halfZ : {false, true}) {
        s.halfZLists = halfZ;
        slc::testing::setTileListBudget(frame.renderer.slc(), 0);
        const std::vector<glm::vec4> whole = frame.run(s);
        const std::vector<std::uint32_t> wholeCounters = frame.renderer.slc().pixelCounters();
        EXPECT_FALSE(wholeCounters.empty());
        EXPECT_EQ(pixelsDiffering(whole, reference), 0) << (halfZ ? "halfz" : "sub-tiles") << ", one window";
        for (std::size_t words : {3, 40}) {
            slc::testing::setTileListBudget(frame.renderer.slc(), words * perWord);
            const std::vector<glm::vec4> windowed = frame.run(s);
            const std::vector<std::uint32_t> windowedCounters = frame.renderer.slc().pixelCounters();
            slc::testing::setTileListBudget(frame.renderer.slc(), 0);
            ASSERT_EQ(windowed.size(), reference.size());
            EXPECT_EQ(pixelsDiffering(windowed, reference), 0)
                << (halfZ ? "halfz" : "sub-tiles") << ", " << words << " words: pixels that differ from nocull";
            EXPECT_EQ(windowedCounters, wholeCounters) << (halfZ ? "halfz" : "sub-tiles") << ", " << words << " words";
        }
    }
}

// VPL buffers larger than one storage block are bound in windows of records (vpl_buffers.h). Windows of
// 256 records make 1,000 sites SLC_MAX_VPL_WINDOWS = 4 windows, the last one partial, and K = 2 puts class
// boundaries inside windows: VPLs generated, compacted and read through the windows give every method's
// image without windows, bit for bit, and the same live VPLs. So do both read paths (vpl_buffers.h): the
// records fetched as buffer texels (the default, windows or not) and read from the storage blocks (whole
// and windowed). One window more is refused, naming the limit.
TEST_F(TiledGLTest, VplWindowsAndBothReadPathsGiveTheImagesOfOneBuffer) {
    constexpr int kSites = 1000;
    constexpr std::uint32_t kWindow = 256;
    static_assert((kSites + int(kWindow) - 1) / int(kWindow) == slc::shared::SLC_MAX_VPL_WINDOWS, "the most windows");
    // `room` has both kinds of VPLs.
    Frame whole("room", {48, 32}, kSites, 2);
    Frame windowed(
        "room", {48, 32}, kSites, 2, [](engine::Scene&) {}, kWindow);
    const std::vector<slc::Vpl> wholeVpls = whole.renderer.slc().dumpVpls(),
                                windowedVpls = windowed.renderer.slc().dumpVpls();
    ASSERT_EQ(windowedVpls.size(), wholeVpls.size());
    ASSERT_GT(wholeVpls.size(), std::size_t(kWindow)) << "the VPLs fill more than one window";
    for (std::size_t i = 0; i < wholeVpls.size(); ++i) {
        const slc::Vpl &a = wholeVpls[i], &b = windowedVpls[i];
        ASSERT_TRUE(a.site == b.site && a.glossy == b.glossy && a.position == b.position && a.flux == b.flux &&
                    a.range == b.range && a.xi == b.xi)
            << "live VPL " << i << " differs with windows";
    }
    slc::Settings s = whole.settings.slc;
    for (slc::Method method : {slc::Method::Reference, slc::Method::NoCull, slc::Method::Tiled, slc::Method::Splat,
                               slc::Method::Clustered}) {
        s.method = method;
        const std::vector<glm::vec4> reference = whole.run(s);
        ASSERT_TRUE(whole.renderer.slc().stats().vplTexelReads) << "the records fit a buffer texture";
        double sum = 0.0;
        for (const glm::vec4& v : reference) sum += double(v.x) + v.y + v.z;
        EXPECT_GT(sum, 0.0) << slc::toString(method) << ": nothing lit, nothing compared";
        EXPECT_EQ(pixelsDiffering(windowed.run(s), reference), 0)
            << slc::toString(method) << ": pixels that differ with VPL windows";
        for (Frame* f : {&whole, &windowed}) {
            slc::testing::setVplTexelReads(f->renderer.slc(), false);
            const std::vector<glm::vec4> image = f->run(s);
            EXPECT_FALSE(f->renderer.slc().stats().vplTexelReads);
            EXPECT_EQ(pixelsDiffering(image, reference), 0)
                << slc::toString(method) << ": pixels that differ with storage reads"
                << (f == &windowed ? " in windows" : "");
            slc::testing::setVplTexelReads(f->renderer.slc(), true);
        }
    }
    slc::testing::setVplWindowSites(windowed.renderer.slc(), kWindow / 2);
    try {
        windowed.run(s);
        ADD_FAILURE() << "eight windows were not refused";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("more than the 4 the module binds"), std::string::npos) << e.what();
    }
    EXPECT_THROW(slc::testing::setVplWindowSites(windowed.renderer.slc(), 48), std::invalid_argument);
}

// The real windows: 4,194,304 sites (slc::kMaxVplSites) need 256 MiB per kind, two windows of llvmpipe's
// 128-MiB block; K = 1 also spreads the generator's and range pass's 65,536 groups over two rows (GL
// guarantees 65,535 per dimension). `tiled` gives `nocull`'s image.
TEST_F(TiledGLTest, FourMillionSitesInVplWindowsGiveTheNoCullImage) {
    GLint64 block = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block);
    const std::size_t bytes = std::size_t(slc::kMaxVplSites) * sizeof(slc::shared::SlcPackedVpl);
    if (std::size_t(block) >= bytes) GTEST_SKIP() << "the driver's storage block holds every VPL: no windows to test";
    Frame frame("room", {16, 12}, slc::kMaxVplSites, 1);
    EXPECT_GT(frame.renderer.slc().stats().vplWindows, 1);
    slc::Settings s = frame.settings.slc;
    const std::vector<glm::vec4> reference = frame.run(s);
    double sum = 0.0;
    for (const glm::vec4& v : reference) sum += double(v.x) + v.y + v.z;
    ASSERT_GT(sum, 0.0) << "nothing lit, nothing compared";
    s.method = slc::Method::Tiled;
    EXPECT_EQ(pixelsDiffering(frame.run(s), reference), 0) << "pixels that differ from nocull";
}

// Glossy receivers: every method and bound gives nocull's E and L_s bit for bit (one evaluation function,
// the same order of sums), with the constant-δ roulette (E then is the image without glossy receivers)
// and with the receiver-aware one (ranges for δ/S_k, receivers raising their probabilities; pixel tests
// against the bound shrunk to the pixel's own U), which must have raised S_k and changed E.
TEST_F(TiledGLTest, GlossyReceiversGiveTheNoCullImagesInEveryMethod) {
    struct Case {
        const char* scene;
        int k;
    };
    for (const Case& c : {Case{"room", 1}, Case{"room", 8}, Case{"caustic", 8}}) {
        Frame frame(c.scene, {64, 48}, 4096, c.k);
        slc::Settings s = frame.settings.slc;
        const std::vector<glm::vec4> withoutGlossy = frame.run(s);
        for (bool receiverRoulette : {false, true}) {
            s.method = slc::Method::NoCull;
            s.bound = slc::Bound::Ellipsoid;
            s.halfZLists = false;
            s.pixelTests = false;
            s.receiverRoulette = receiverRoulette;
            const auto [irradiance, specular] = frame.runGlossy(s);
            const std::string roulette = receiverRoulette ? " receiver roulette" : "";
            if (receiverRoulette) {
                // room's floor (α ≈ 0.1) raises S_k to the floor and changes E; caustic's receivers are rough.
                const float rangeScale = frame.renderer.slc().stats().rangeScale;
                std::printf("%s K=%d: largest S_k %.2f\n", c.scene, c.k, rangeScale);
                if (std::string(c.scene) == "room") {
                    EXPECT_EQ(rangeScale, slc::shared::SLC_RECEIVER_SCALE_MAX) << c.scene << ": S_k is not the floor's";
                    EXPECT_GT(pixelsDiffering(irradiance, withoutGlossy), 0)
                        << c.scene << " K=" << c.k << ": E did not change";
                }
            } else {
                EXPECT_EQ(frame.renderer.slc().stats().rangeScale, 1.0f) << c.scene;
                EXPECT_EQ(pixelsDiffering(irradiance, withoutGlossy), 0) << c.scene << " K=" << c.k << ": E changed";
            }
            int lit = 0;
            for (const glm::vec4& v : specular) {
                ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) << c.scene;
                lit += v.x + v.y + v.z > 0.0f ? 1 : 0;
            }
            EXPECT_GT(lit, int(specular.size()) / 20) << c.scene << " K=" << c.k << ": L_s is nearly black";
            for (slc::Method method : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered})
                for (slc::Bound bound : {slc::Bound::Sphere, slc::Bound::TightSphere, slc::Bound::Ellipsoid}) {
                    // The raster methods' lists per bound are the E tests' subject; L_s rides on the same lists.
                    if (method != slc::Method::Tiled && bound != slc::Bound::Ellipsoid) continue;
                    for (int variant = 0; variant < 3; ++variant) {  // sub-tile lists, HalfZ lists, pixel tests
                        if (variant > 0 && method != slc::Method::Tiled) continue;
                        s.method = method;
                        s.bound = bound;
                        s.halfZLists = variant == 1;
                        s.pixelTests = variant == 2;
                        const auto [e, l] = frame.runGlossy(s);
                        const std::string what = std::string(c.scene) + " K=" + std::to_string(c.k) + " " +
                                                 slc::toString(method) + " " + slc::toString(bound) +
                                                 (variant == 1   ? " halfz"
                                                  : variant == 2 ? " pixel tests"
                                                                 : "") +
                                                 roulette;
                        EXPECT_EQ(pixelsDiffering(e, irradiance), 0) << what << ": E differs from nocull's";
                        EXPECT_EQ(pixelsDiffering(l, specular), 0) << what << ": L_s differs from nocull's";
                    }
                }
        }
    }
}

// With glossy receivers: every culling method, with the sphere and the ellipsoid, gives nocull's E and L_s
// (`irradiance`, `specular`) bit for bit.
void expectEveryCullingMethodGives(Frame& frame, slc::Settings s, const std::vector<glm::vec4>& irradiance,
                                   const std::vector<glm::vec4>& specular, const std::string& what) {
    for (slc::Method method : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered})
        for (slc::Bound bound : {slc::Bound::Sphere, slc::Bound::Ellipsoid}) {
            s.method = method;
            s.bound = bound;
            const auto [e, l] = frame.runGlossy(s);
            const std::string where = what + " " + slc::toString(method) + " " + slc::toString(bound);
            EXPECT_EQ(pixelsDiffering(e, irradiance), 0) << where << ": E differs from nocull's";
            EXPECT_EQ(pixelsDiffering(l, specular), 0) << where << ": L_s differs from nocull's";
        }
}

// Glossy groups (Settings::glossyInterleave < K) with the filter on: the passes write the glossy VPLs'
// part of E and L_s apart and the filter adds it in at its own radius (split kinds). Every method and bound
// gives nocull's E and L_s bit for bit (also with the receiver-aware roulette, whose range scale is then
// the group's), and the frame is the diffuse VPLs' frame plus the glossy VPLs' frame, bit for bit: each
// part is filtered alone.
TEST_F(TiledGLTest, GlossyGroupsWithTheFilterGiveTheNoCullImagesInEveryMethod) {
    struct Case {
        const char* scene;
        int k, kg;
    };
    for (const Case& c : {Case{"room", 8, 4}, Case{"caustic", 8, 2}, Case{"room", 6, 3}}) {
        Frame frame(c.scene, {64, 48}, 4096, c.k);
        slc::Settings s = frame.settings.slc;
        s.filter = true;
        s.glossyInterleave = c.kg;
        for (bool receiverRoulette : {false, true}) {
            s.method = slc::Method::NoCull;
            s.bound = slc::Bound::Ellipsoid;
            s.receiverRoulette = receiverRoulette;
            s.kinds = slc::VplKinds::All;
            const auto [irradiance, specular] = frame.runGlossy(s);
            const std::string what = std::string(c.scene) + " K=" + std::to_string(c.k) +
                                     " K_g=" + std::to_string(c.kg) + (receiverRoulette ? " receiver roulette" : "");
            // The parts alone: diffuse VPLs filtered at K, glossy VPLs filtered at K_g.
            s.kinds = slc::VplKinds::Diffuse;
            const auto [diffuseE, diffuseL] = frame.runGlossy(s);
            s.kinds = slc::VplKinds::Glossy;
            const auto [glossyE, glossyL] = frame.runGlossy(s);
            s.kinds = slc::VplKinds::All;
            double glossyShare = 0.0, total = 0.0;
            for (std::size_t i = 0; i < irradiance.size(); ++i) {
                const glm::vec3 sumE = glm::vec3(diffuseE[i]) + glm::vec3(glossyE[i]),
                                sumL = glm::vec3(diffuseL[i]) + glm::vec3(glossyL[i]);
                ASSERT_EQ(std::memcmp(&sumE, &irradiance[i], sizeof(glm::vec3)), 0)
                    << what << ": E is not its parts' sum at " << i;
                ASSERT_EQ(std::memcmp(&sumL, &specular[i], sizeof(glm::vec3)), 0)
                    << what << ": L_s is not its parts' sum at " << i;
                glossyShare += glossyE[i].x;
                total += irradiance[i].x;
            }
            ASSERT_GT(glossyShare, 0.01 * total) << what << ": no glossy part, nothing split";
            expectEveryCullingMethodGives(frame, s, irradiance, specular, what);
        }
    }
}

// Importance-sampled sites (SiteSampling::Importance): other VPLs (sites warped through the RSM's CDF,
// fluxes weighted by 1/pdf), the same conservative culling: every method and bound gives nocull's E and
// L_s bit for bit, with interleaving and with the filter's split kinds, and every value is finite.
TEST_F(TiledGLTest, ImportanceSampledSitesGiveTheNoCullImagesInEveryMethod) {
    struct Case {
        const char* scene;
        int k;
        bool filter;
    };
    for (const Case& c : {Case{"room", 1, false}, Case{"caustic", 8, false}, Case{"room", 8, true}}) {
        Frame frame(c.scene, {64, 48}, 4096, c.k);
        slc::Settings s = frame.settings.slc;
        s.filter = c.filter;
        const std::vector<slc::Vpl> strata = frame.renderer.slc().dumpVpls();
        s.siteSampling = slc::SiteSampling::Importance;
        const auto [irradiance, specular] = frame.runGlossy(s);
        const std::string what = std::string(c.scene) + " K=" + std::to_string(c.k) + (c.filter ? " filter" : "");
        const std::vector<slc::Vpl> warped = frame.renderer.slc().dumpVpls();
        // Teeth: the warp moved sites (the same site index now samples another texel, another position).
        std::map<std::pair<std::uint32_t, bool>, glm::vec3> strataPosition;
        for (const slc::Vpl& v : strata) strataPosition[{v.site, v.glossy}] = v.position;
        std::size_t moved = 0;
        for (const slc::Vpl& v : warped) {
            const auto at = strataPosition.find({v.site, v.glossy});
            moved += at == strataPosition.end() || at->second != v.position ? 1 : 0;
        }
        EXPECT_GT(moved, warped.size() / 4) << what << ": importance sampling left the sites in place";
        for (const auto* image : {&irradiance, &specular})
            for (const glm::vec4& v : *image)
                ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) << what;
        expectEveryCullingMethodGives(frame, s, irradiance, specular, what);
    }
}

// The receiver-aware roulette's ranges depend on the receivers: over an unchanged RSM (rsmGeneration kept)
// a frame seen from elsewhere reuses the generated VPLs only, recomputes S_k and the ranges, and gives the
// images of a frame that regenerates everything (rsmGeneration 0); S_k falls to 1 when the glossy floor
// turns away from the camera.
TEST_F(TiledGLTest, ReceiverScaledRangesFollowTheCameraOverAnUnchangedRsm) {
    // The floor is the only glossy receiver (the torus made rough, the walls are): S_k is the floor's.
    Frame frame("room", {64, 48}, 4096, 4, [](engine::Scene& scene) {
        for (engine::Material& m : scene.materials)
            if (m.name != "glossy floor") m.metallic = 0.0f, m.roughness = 1.0f;
    });
    slc::Settings s = frame.settings.slc;
    s.method = slc::Method::Tiled;
    s.glossyReceivers = true;
    s.receiverRoulette = true;
    slc::FrameInputs in = frame.renderer.slcInputs();
    ASSERT_NE(in.rsmGeneration, 0u);
    slc::Context& module = frame.renderer.slc();
    auto render = [&](const slc::FrameInputs& inputs) {
        module.render(inputs, s, frame.renderer.irradianceTexture(), frame.renderer.specularTexture());
        return std::make_pair(readTexture(frame.renderer.irradianceTexture(), frame.settings.size),
                              readTexture(frame.renderer.specularTexture(), frame.settings.size));
    };
    auto skipped = [&](const char* pass) {
        const auto list = module.stats().skippedPasses;
        return std::find(list.begin(), list.end(), pass) != list.end();
    };
    render(in);
    const float aboveScale = module.stats().rangeScale;
    // The camera turned upside down about its own x axis: the receivers (reconstructed from the same depths)
    // turn with it, their G-buffer normals do not, so the floor now faces away from the camera.
    in.view = glm::rotate(glm::mat4(1.0f), glm::pi<float>(), glm::vec3(1.0f, 0.0f, 0.0f)) * in.view;
    const auto [e, l] = render(in);
    EXPECT_TRUE(skipped("vpl_generation.generate (reused)"));
    EXPECT_FALSE(skipped("vpl_generation (reused)")) << "the ranges must follow the receivers";
    const float belowScale = module.stats().rangeScale;
    std::printf("largest S_k: %.2f from the camera, %.2f turned over\n", aboveScale, belowScale);
    EXPECT_EQ(aboveScale, slc::shared::SLC_RECEIVER_SCALE_MAX);
    EXPECT_EQ(belowScale, 1.0f);
    slc::FrameInputs fresh = in;
    fresh.rsmGeneration = 0;
    const auto [freshE, freshL] = render(fresh);
    EXPECT_EQ(pixelsDiffering(e, freshE), 0) << "E of the reused generation";
    EXPECT_EQ(pixelsDiffering(l, freshL), 0) << "L_s of the reused generation";
}

TEST_F(TiledGLTest, TruePositivesBelongToTheImageAndFalsePositivesFallWithTighterBounds) {
    Frame frame("caustic", {96, 64}, 16384, 4);
    slc::Settings s = frame.settings.slc;
    s.method = slc::Method::Tiled;
    s.counters = true;
    s.kinds = slc::VplKinds::Glossy;
    double falsePositives[3], truePositives[3];
    const slc::Bound bounds[3] = {slc::Bound::Sphere, slc::Bound::TightSphere, slc::Bound::Ellipsoid};
    for (int i = 0; i < 3; ++i) {
        s.bound = bounds[i];
        frame.run(s);
        const slc::FrameStats stats = frame.renderer.slc().stats();
        ASSERT_TRUE(stats.countersValid);
        falsePositives[i] = stats.glossy.falsePositives;
        truePositives[i] = stats.glossy.truePositives;
        std::printf("%s: positives %.2f, false positives %.2f, true positives %.3f per pixel\n",
                    slc::toString(bounds[i]), stats.glossy.positives, falsePositives[i], truePositives[i]);
    }
    EXPECT_GT(truePositives[0], 0.0);
    EXPECT_DOUBLE_EQ(truePositives[0], truePositives[1]);
    EXPECT_DOUBLE_EQ(truePositives[0], truePositives[2]);
    EXPECT_GT(falsePositives[0], falsePositives[1]);
    EXPECT_GT(falsePositives[1], falsePositives[2]);
    // nocull evaluates every VPL: the same true positives again.
    s.method = slc::Method::NoCull;
    frame.run(s);
    EXPECT_DOUBLE_EQ(frame.renderer.slc().stats().glossy.truePositives, truePositives[0]);
}

// Huge ranges and extreme projections: δ = 1e-20 (the smallest), the default δ at exposure 1e18, a
// 1e30 W/sr light (the cap) and a 1e-6° field of view. Before the fix `clustered` lost light (its emulated
// conservative raster overflowed float on 1e14-unit proxies and misread their faces) and `splat` and
// `clustered` lost pixels at the tiny field of view (float clipping of triangles projecting to 1e8 NDC).
// Identity is bit for bit here.
TEST_F(TiledGLTest, EveryMethodAndBoundGivesTheNoCullImageAtExtremes) {
    struct Case {
        const char* name;
        float delta;
        std::function<void(engine::Scene&)> edit;
    };
    const Case cases[] = {
        {"delta 1e-20", slc::kMinDelta, [](engine::Scene&) {}},
        {"exposure 1e18", slc::kDefaultDelta / 1e18f, [](engine::Scene&) {}},
        {"1e30 W/sr", slc::kDefaultDelta, [](engine::Scene& scene) { scene.light.intensity = 1e30f; }},
        {"1e-6 degree field of view", slc::kDefaultDelta,
         [](engine::Scene& scene) { scene.camera.yfov = glm::radians(1e-6f); }},
        {"delta 10", 10.0f, [](engine::Scene&) {}},
        // Far from the origin an ulp of a world coordinate is ~1e-3: bounds must be tested VPL-relative.
        {"translated 1e4 units", slc::kDefaultDelta,
         [](engine::Scene& scene) {
             const glm::vec3 t(1e4f, -1e4f, 1e4f);
             for (engine::Mesh& mesh : scene.meshes)
                 for (engine::Vertex& v : mesh.vertices) v.position += t;
             scene.light.position += t;
             scene.camera.position += t;
             scene.camera.target += t;
         }},
    };
    for (const char* scene : {"caustic", "room"})
        for (const Case& c : cases) {
            Frame frame(scene, {48, 32}, 1024, 2, c.edit);
            slc::Settings s = frame.settings.slc;
            s.delta = c.delta;
            const std::vector<glm::vec4> reference = frame.run(s);
            double sum = 0.0;
            for (const glm::vec4& v : reference) {
                ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) << scene << ", " << c.name;
                sum += double(v.x) + v.y + v.z;
            }
            EXPECT_GT(sum, 0.0) << scene << ", " << c.name << ": nothing lit, nothing compared";
            // Every method and bound, with and without the per-pixel tests (which never change an image).
            for (bool pixelTests : {false, true})
                for (slc::Method method :
                     {slc::Method::NoCull, slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered})
                    for (slc::Bound bound : {slc::Bound::Sphere, slc::Bound::TightSphere, slc::Bound::Ellipsoid}) {
                        if (method == slc::Method::NoCull && (!pixelTests || bound != slc::Bound::Ellipsoid)) continue;
                        s.method = method;
                        s.bound = bound;
                        s.pixelTests = pixelTests;
                        const std::vector<glm::vec4> image = frame.run(s);
                        const int differing = pixelsDiffering(image, reference);
                        EXPECT_EQ(differing, 0) << scene << ", " << c.name << ": " << slc::toString(method) << " "
                                                << slc::toString(bound) << (pixelTests ? " with pixel tests" : "")
                                                << " differs from nocull in " << differing << " pixels";
                    }
        }
}

}  // namespace
