// GL tests of temporal accumulation (slc::Settings::temporal = Accumulate) on built-in scenes:
//   the first frame of an accumulation is the frame without it, bit for bit;
//   every method gives nocull's image frame by frame while accumulating (filter on);
//   a still history is the running mean of the frames' own VPL sets (accumulationFrameSettings);
//   disoccluded receivers (behind the torus as the camera moves) start afresh, the others keep their history;
//   a changed light resets (TemporalChange::Reset) or runs the gradient test, which keeps the history on
//   a 1 cm move and rejects most of it on a 30 cm jump; settings that change the estimator, a frame index
//   that does not follow and a method change (which does not) behave as documented.
// (The unbiasedness of accumulated frames is SlcSceneGLTest's.)
#include "gl_test.h"
#include "small_settings.h"

#include "io/image_compare.h"
#include "render/renderer.h"

#include <slc/debug.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

namespace {

using slctest::GLTest;
using slctest::readTexture;

class TemporalGLTest : public GLTest {};

int pixelsDiffering(const std::vector<glm::vec4>& image, const std::vector<glm::vec4>& reference) {
    int differing = 0;
    for (std::size_t i = 0; i < image.size(); ++i)
        differing += std::memcmp(&image[i], &reference[i], sizeof(glm::vec3)) != 0 ? 1 : 0;
    return differing;
}

struct Scene {
    engine::Renderer renderer{GLTest::context().procAddress(), slc::TimingClock::Finish};
    engine::RenderSettings settings;
    Scene(const std::string& name, glm::ivec2 size, int sites, int k)
        : settings(slctest::smallSettings(size, 128, 256, sites)) {
        renderer.setScene(engine::makeBuiltinScene(name));
        settings.slc.interleave = k;
        settings.slc.seed = 3;
        settings.slc.vplSeed = 9;
        settings.slc.method = slc::Method::NoCull;
        renderer.render(settings);
    }
    // Frames 0 .. count − 1 of an accumulation over the last frame's G-buffer and RSM, E after each.
    std::vector<std::vector<glm::vec4>> accumulate(slc::Settings s, int count, bool glossy = false) {
        s.temporal = slc::Temporal::Accumulate;
        s.glossyReceivers = glossy;
        slc::FrameInputs in = renderer.slcInputs();
        std::vector<std::vector<glm::vec4>> out;
        for (int f = 0; f < count; ++f) {
            in.frameIndex = std::uint32_t(f);
            renderer.slc().render(in, s, renderer.irradianceTexture(), glossy ? renderer.specularTexture() : 0);
            out.push_back(readTexture(renderer.irradianceTexture(), settings.size));
            if (glossy) out.push_back(readTexture(renderer.specularTexture(), settings.size));
        }
        return out;
    }
    // An engine frame (G-buffer, RSM when the light changed, module) numbered `index`.
    void frame(std::uint32_t index) {
        settings.frameIndex = index;
        renderer.render(settings);
    }
};

TEST_F(TemporalGLTest, TheFirstAccumulatedFrameIsTheFrameWithoutAccumulation) {
    for (const char* name : {"room", "caustic"})
        for (bool glossy : {false, true}) {
            Scene scene(name, {64, 48}, 2048, 8);
            slc::Settings off = scene.settings.slc;
            off.method = slc::Method::Tiled;
            off.glossyReceivers = glossy;
            const slc::GlName specular = glossy ? scene.renderer.specularTexture() : 0;
            scene.renderer.slc().render(scene.renderer.slcInputs(), off, scene.renderer.irradianceTexture(), specular);
            const std::vector<glm::vec4> e = readTexture(scene.renderer.irradianceTexture(), scene.settings.size);
            const std::vector<glm::vec4> l =
                glossy ? readTexture(specular, scene.settings.size) : std::vector<glm::vec4>{};
            const auto frames = scene.accumulate(off, 1, glossy);
            EXPECT_EQ(pixelsDiffering(frames[0], e), 0) << name << (glossy ? " glossy receivers" : "") << ": E";
            if (glossy) {
                EXPECT_EQ(pixelsDiffering(frames[1], l), 0) << name << ": L_s";
            }
            const slc::TemporalStats t = scene.renderer.slc().stats().temporal;
            EXPECT_TRUE(t.accumulating);
            EXPECT_FALSE(t.kept);
            EXPECT_EQ(t.meanHistory, 1.0);
            // The history's textures are what contextBytesPerPixel declares for accumulation: 80 B a pixel,
            // 128 B with glossy receivers, and 48 B more per output with split kinds (both scenes have glossy
            // VPLs, K_g = 4 of K = 8; docs/temporal.md).
            slc::Settings accumulated = off;
            accumulated.temporal = slc::Temporal::Accumulate;
            const std::size_t perPixel = slc::contextBytesPerPixel(accumulated) - slc::contextBytesPerPixel(off);
            EXPECT_EQ(perPixel, glossy ? 224u : 128u) << name;
            EXPECT_EQ(t.historyBytes, perPixel * std::size_t(scene.settings.size.x * scene.settings.size.y)) << name;
        }
}

TEST_F(TemporalGLTest, EveryMethodGivesTheNoCullImageFrameByFrameWhileAccumulating) {
    for (const char* name : {"room", "caustic"}) {
        Scene scene(name, {64, 48}, 2048, 4);
        slc::Settings s = scene.settings.slc;  // the filter on: it reads the histories' n
        for (bool glossy : {false, true}) {
            s.method = slc::Method::NoCull;
            const auto reference = scene.accumulate(s, 4, glossy);
            for (slc::Method method : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered}) {
                if (glossy && method != slc::Method::Tiled) continue;  // L_s rides on the same lists
                s.method = method;
                const auto frames = scene.accumulate(s, 4, glossy);
                for (std::size_t f = 0; f < frames.size(); ++f)
                    EXPECT_EQ(pixelsDiffering(frames[f], reference[f]), 0)
                        << name << " " << slc::toString(method) << (glossy ? " glossy receivers" : "") << ": image "
                        << f;
            }
        }
    }
}

// Filter off: after n still frames the history is the mean of the n frames rendered on their own with
// accumulationFrameSettings (the running mean differs from the direct mean by float rounding only). Point
// glossy VPLs: patch lobes shrink with the history (frame f's patches are √(f + 1) smaller than a frame's
// alone), so only point VPLs give the frames their images alone.
TEST_F(TemporalGLTest, AStillHistoryIsTheMeanOfTheFramesOwnVplSets) {
    Scene scene("room", {64, 48}, 2048, 4);
    slc::Settings s = scene.settings.slc;
    s.filter = false;
    s.glossyVpls = slc::GlossyVpls::Point;
    const auto frames = scene.accumulate(s, 5);
    const std::vector<glm::vec4> history = slc::debug::temporalHistory(scene.renderer.slc(), slc::Output::Irradiance);
    std::vector<glm::vec4> mean(frames[0].size(), glm::vec4(0.0f));
    std::vector<std::vector<glm::vec4>> own;
    for (std::uint32_t f = 0; f < 5; ++f) {
        slc::Settings alone = slc::accumulationFrameSettings(s, f);
        scene.renderer.slc().render(scene.renderer.slcInputs(), alone, scene.renderer.irradianceTexture());
        own.push_back(readTexture(scene.renderer.irradianceTexture(), scene.settings.size));
    }
    for (int n = 1; n <= 5; ++n) {
        std::vector<glm::vec4> m(frames[0].size(), glm::vec4(0.0f));
        for (int f = 0; f < n; ++f)
            for (std::size_t i = 0; i < m.size(); ++i) m[i] += own[std::size_t(f)][i] / float(n);
        const double worst = engine::largestRelativeDifference(frames[std::size_t(n - 1)], m);
        std::printf("after %d frames: largest relative difference from the mean of the frames %.3g\n", n, worst);
        // float rounding of a running mean of 5 terms (about 5 ulp) above the floor of 1e-6 of the peak.
        EXPECT_LE(worst, 1e-5) << n << " frames";
        if (n == 5) {
            EXPECT_EQ(pixelsDiffering(frames[4], history), 0) << "the output is not the history's mean";
        }
    }
    EXPECT_GT(pixelsDiffering(own[0], own[1]), int(own[0].size()) / 2) << "frames 0 and 1 drew the same VPL set";
    ASSERT_EQ(history.size(), frames[0].size());
    int surfaces = 0;
    for (const glm::vec4& h : history) {
        EXPECT_TRUE(h.w == 0.0f || h.w == 5.0f) << h.w;
        surfaces += h.w > 0.0f ? 1 : 0;
    }
    EXPECT_GT(surfaces, int(history.size()) / 2);
}

// The G-buffer's receivers in GL row order (bottom row first); valid where there is a surface.
struct Receiver {
    glm::vec3 position, normal;
    bool valid;
};
std::vector<Receiver> receivers(engine::Renderer& renderer) {
    const engine::ImageF g = renderer.readGbuffer();
    std::vector<Receiver> out(std::size_t(g.width) * std::size_t(g.height));
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x)
            out[std::size_t((g.height - 1 - y) * g.width + x)] = {{g.at(x, y, 0), g.at(x, y, 1), g.at(x, y, 2)},
                                                                  {g.at(x, y, 3), g.at(x, y, 4), g.at(x, y, 5)},
                                                                  g.at(x, y, 11) != 0.0f};
    return out;
}

// The camera slides 12 cm sideways after four still frames: the wall behind the torus that the old view
// did not see (every reprojection tap another surface, or off screen) must start afresh (n = 1: no
// ghost of the torus), and receivers the old view saw keep their history.
TEST_F(TemporalGLTest, DisoccludedReceiversStartAfreshAndSeenOnesKeepTheirHistory) {
    Scene scene("room", {96, 64}, 1024, 4);
    scene.settings.slc.temporal = slc::Temporal::Accumulate;
    scene.settings.slc.method = slc::Method::Tiled;
    engine::Camera camera = scene.renderer.scene().camera;
    camera.position = {0.25f, 0.9f, 0.6f};  // close to the torus, so that it hides part of the wall
    camera.target = {0.0f, 0.5f, -1.0f};
    scene.renderer.setCamera(camera);
    for (std::uint32_t f = 0; f < 4; ++f) scene.frame(f);
    const std::vector<Receiver> before = receivers(scene.renderer);
    const float aspect = float(scene.settings.size.x) / float(scene.settings.size.y);
    const glm::mat4 oldViewProj = camera.projection(aspect) * camera.view();
    camera.position.x -= 0.12f;
    camera.target.x -= 0.12f;
    scene.renderer.setCamera(camera);
    scene.frame(4);
    const std::vector<Receiver> after = receivers(scene.renderer);
    const std::vector<glm::vec4> history = slc::debug::temporalHistory(scene.renderer.slc(), slc::Output::Irradiance);
    ASSERT_EQ(history.size(), after.size());
    const glm::ivec2 size = scene.settings.size;
    int disoccluded = 0, ghosts = 0, seen = 0, kept = 0;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            const std::size_t i = std::size_t(y * size.x + x);
            const Receiver& r = after[i];
            if (!r.valid) continue;
            const glm::vec4 clip = oldViewProj * glm::vec4(r.position, 1.0f);
            const glm::vec2 at = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(size) - 0.5f;
            const glm::ivec2 base(glm::floor(at));
            // A tap on the receiver's own surface: within 5 cm of its tangent plane (a pixel is about 1.5 cm
            // here, many more along a grazing floor) and facing the same way; the torus in front of the wall
            // is 0.5 m off it.
            int near = 0, taps = 0;
            for (int t = 0; t < 4; ++t) {
                const glm::ivec2 q = base + glm::ivec2(t & 1, t >> 1);
                if (q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) continue;
                ++taps;
                const Receiver& p = before[std::size_t(q.y * size.x + q.x)];
                if (p.valid && std::abs(glm::dot(r.normal, p.position - r.position)) < 0.05f &&
                    glm::dot(r.normal, p.normal) > 0.5f)
                    ++near;
            }
            if (near == 0) {
                ++disoccluded;
                ghosts += history[i].w != 1.0f ? 1 : 0;
            } else if (near == taps && taps == 4) {
                ++seen;
                kept += history[i].w > 1.0f ? 1 : 0;
            }
        }
    std::printf("disoccluded %d pixels (%d with a history), seen %d (%d kept)\n", disoccluded, ghosts, seen, kept);
    ASSERT_GT(disoccluded, 20) << "the move revealed nothing: the test has no teeth";
    EXPECT_EQ(ghosts, 0);
    // Seen receivers whose taps all lie within 5 cm may still fail the 1-footprint plane test at the
    // torus's curved silhouette; measured: all but a few of them keep their history.
    EXPECT_GE(kept, seen * 95 / 100);
    const slc::TemporalStats t = scene.renderer.slc().stats().temporal;
    EXPECT_TRUE(t.kept);
    EXPECT_GT(t.rejectedShare, 0.0);
}

// Four still frames, then the light moves. Reset: the history starts afresh. Gradient: a 1 cm move keeps
// most of the history (the gradient test cuts it only where a block's difference is significant); a
// 30 cm jump (the lit patch moves; the truth changes by about 11 % on room) cuts and rejects far more.
// Measured at 96 × 64, K = 8, 4096 sites: mean history 4.26 (no move), 4.32 (1 cm) and 3.60 (30 cm) of
// 5; rejected shares 0.18, 0.15 and 0.33.
TEST_F(TemporalGLTest, AMovedLightResetsOrRunsTheGradientTest) {
    struct Case {
        slc::TemporalChange change;
        float move;
    };
    double smallMoveRejected = 0.0;
    for (const Case& c : {Case{slc::TemporalChange::Reset, 0.01f}, Case{slc::TemporalChange::Gradient, 0.01f},
                          Case{slc::TemporalChange::Gradient, 0.3f}}) {
        Scene scene("room", {96, 64}, 4096, 8);
        scene.settings.slc.temporal = slc::Temporal::Accumulate;
        scene.settings.slc.temporalChange = c.change;
        for (std::uint32_t f = 0; f < 4; ++f) scene.frame(f);
        EXPECT_EQ(scene.renderer.slc().stats().temporal.meanHistory, 4.0);
        engine::Light light = scene.renderer.scene().light;
        light.position.x += c.move;
        scene.renderer.setLight(light);
        scene.frame(4);
        const slc::TemporalStats t = scene.renderer.slc().stats().temporal;
        const std::string what = std::string(slc::toString(c.change)) + " " + std::to_string(c.move) + " m";
        std::printf("%s: kept %d, reset '%s', gradient test %d, rejected %.3f, mean history %.2f\n", what.c_str(),
                    t.kept, t.reset.c_str(), t.gradient, t.rejectedShare, t.meanHistory);
        if (c.change == slc::TemporalChange::Reset) {
            EXPECT_FALSE(t.kept) << what;
            EXPECT_EQ(t.reset, "light") << what;
            EXPECT_EQ(t.meanHistory, 1.0) << what;
        } else if (c.move < 0.1f) {
            EXPECT_TRUE(t.kept && t.gradient) << what;
            EXPECT_GE(t.meanHistory, 4.0) << what;
            smallMoveRejected = t.rejectedShare;
        } else {
            EXPECT_TRUE(t.kept && t.gradient) << what;
            EXPECT_LE(t.meanHistory, 3.9) << what;
            EXPECT_GE(t.rejectedShare, 1.5 * smallMoveRejected) << what;
        }
    }
}

// What carries a history on and what starts a new one (TemporalStats::reset).
TEST_F(TemporalGLTest, AnRsmGenerationOfZeroUnderAccumulationIsWarnedOnce) {
    // Left at 0 every frame is a change of the RSM: the change test then drops good history, without a word
    // before (an outside host's static scene ended 3.4 % off instead of 1.2 %).
    Scene scene("room", {32, 24}, 1024, 4);
    slc::Settings s = scene.settings.slc;
    s.temporal = slc::Temporal::Accumulate;
    slc::FrameInputs in = scene.renderer.slcInputs();
    ASSERT_NE(in.rsmGeneration, 0u);
    slc::Context& slc = scene.renderer.slc();
    auto warnings = [&](std::uint32_t index) {
        in.frameIndex = index;
        slc.render(in, s, scene.renderer.irradianceTexture());
        return slc.stats().warnings;
    };
    EXPECT_TRUE(warnings(0).empty());  // an honest generation: nothing to say
    in.rsmGeneration = 0;
    const std::vector<std::string> first = warnings(1);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_NE(first[0].find("rsmGeneration is 0 under temporal accumulation"), std::string::npos) << first[0];
    EXPECT_TRUE(warnings(2).empty());  // once a context
}

TEST_F(TemporalGLTest, SettingsFrameIndicesAndMethodsResetOrKeepAsDocumented) {
    Scene scene("room", {32, 24}, 1024, 4);
    slc::Settings s = scene.settings.slc;
    s.temporal = slc::Temporal::Accumulate;
    slc::FrameInputs in = scene.renderer.slcInputs();
    slc::Context& slc = scene.renderer.slc();
    auto frame = [&](std::uint32_t index, const slc::Settings& settings) {
        in.frameIndex = index;
        slc.render(in, settings, scene.renderer.irradianceTexture());
        return slc.stats().temporal;
    };
    EXPECT_EQ(frame(0, s).reset, "first frame");
    EXPECT_TRUE(frame(1, s).kept);
    EXPECT_EQ(frame(3, s).reset, "frame index");  // 2 was skipped
    slc::Settings other = s;
    other.method = slc::Method::Tiled;  // every method has the same image: the history stays
    EXPECT_TRUE(frame(4, other).kept);
    other.delta = 0.05f;
    EXPECT_EQ(frame(5, other).reset, "settings");
    other.historyCap = 2;  // the cap does not change what a frame estimates
    EXPECT_TRUE(frame(6, other).kept);
    EXPECT_TRUE(frame(7, other).kept);
    EXPECT_EQ(slc.stats().temporal.meanHistory, 2.0) << "the cap of 2 frames";
    in.size = {16, 12};
    EXPECT_EQ(frame(8, other).reset, "size");
    in.size = scene.settings.size;
    slc::Settings off = other;
    off.temporal = slc::Temporal::Off;
    frame(9, off);
    EXPECT_FALSE(slc.stats().temporal.accumulating);
    EXPECT_TRUE(slc::debug::temporalHistory(slc, slc::Output::Irradiance).empty())
        << "the history outlived accumulation";
    EXPECT_EQ(frame(10, other).reset, "first frame");
    // The filter: with glossy groups (the default K_g = K/2) it decides whether the glossy VPLs' part is a
    // history of its own, so a toggle starts a new one, whose frame is the one without accumulation (a kept
    // history gave 0.077x the mean E after 12 filtered frames of an all-glossy RSM).
    slc::Settings unfiltered = other;
    unfiltered.filter = false;
    EXPECT_TRUE(frame(11, other).kept);
    EXPECT_EQ(frame(12, unfiltered).reset, "settings");
    const std::vector<glm::vec4> toggled = readTexture(scene.renderer.irradianceTexture(), scene.settings.size);
    slc::Settings alone = slc::accumulationFrameSettings(unfiltered, 12);
    alone.temporal = slc::Temporal::Off;
    frame(12, alone);
    const std::vector<glm::vec4> fresh = readTexture(scene.renderer.irradianceTexture(), scene.settings.size);
    EXPECT_EQ(std::memcmp(toggled.data(), fresh.data(), fresh.size() * sizeof(glm::vec4)), 0);
    EXPECT_EQ(frame(13, unfiltered).reset, "first frame");
    EXPECT_EQ(frame(14, other).reset, "settings");
}

// The filter narrows as a pixel's history grows (σ · (n / n_0)^(−1/2) past n_0 frames), so that an
// accumulated mean converges to the truth and not to the filter's bias. Measured here (fixed seeds, so
// deterministic): the filtered output differs from the unfiltered mean its history holds by 0.39 of the
// mean after one frame and by 0.023 after 64; with the narrowing removed (SLC_TEMPORAL_FILTER_FALLOFF = 0)
// it stays at 0.30, the full filter's bias on the room's edges. The limit sits between them, 3.5x above the
// narrowing filter's figure. (A filter that never narrowed once failed only the seed-convergence slope.)
TEST_F(TemporalGLTest, TheFilterNarrowsAsTheHistoryGrows) {
    Scene scene("room", {64, 48}, 1024, 4);
    slc::Settings s = scene.settings.slc;
    s.glossyInterleave = s.interleave;  // no split kinds: E's history holds the whole of E
    auto residual = [&](int frames) {
        const std::vector<glm::vec4> filtered = scene.accumulate(s, frames).back();
        const std::vector<glm::vec4> history =
            slc::debug::temporalHistory(scene.renderer.slc(), slc::Output::Irradiance);
        double difference = 0.0, total = 0.0;
        for (std::size_t i = 0; i < history.size(); ++i) {
            if (history[i].a <= 0.0f) continue;  // no surface
            for (int c = 0; c < 3; ++c) {
                difference += std::abs(double(filtered[i][c]) - history[i][c]);
                total += history[i][c];
            }
        }
        return difference / total;
    };
    const double one = residual(1), many = residual(64);
    std::printf("filtered against the history's mean: 1 frame %.4f, 64 frames %.4f\n", one, many);
    EXPECT_LT(many, 0.08) << "the filter did not narrow";
    EXPECT_GT(one, 0.08) << "one frame's filter moved nothing: the test sees no filter";
}

// Every setting, changed in the middle of an accumulation (after 4 frames), against what docs/temporal.md
// says of it. One that changes what a frame estimates starts a new history, whose frame is the frame
// without accumulation bit for bit (a kept history would mix two estimators: the filter toggle once gave
// 0.077x the mean). One that only changes how the same image is computed (method, bound, tile, counters,
// the culling's structure) keeps the history and gives the unchanged run's frame bit for bit; the history
// cap and the filter's edge weight keep it and change only how it is blended or filtered. `temporal`
// itself is TemporalGLTest.SettingsFrameIndicesAndMethodsResetOrKeepAsDocumented's.
TEST_F(TemporalGLTest, EverySettingChangedMidAccumulationResetsOrKeepsAsDocumented) {
    // Every field of slc::Settings has a case below: a new field changes the size and fails here first.
    static_assert(sizeof(slc::Settings) == 100, "a new slc::Settings field: add its case to this walk");
    Scene scene("room", {32, 24}, 1024, 4);
    slc::Settings base = scene.settings.slc;
    base.method = slc::Method::Tiled;
    base.visibility = slc::Visibility::Rays;
    base.temporal = slc::Temporal::Accumulate;
    engine::RenderSettings withGeometry = scene.settings;
    withGeometry.slc = base;
    withGeometry.slc.temporal = slc::Temporal::Off;
    scene.renderer.render(withGeometry);  // the inputs then carry the scene's triangles
    slc::FrameInputs in = scene.renderer.slcInputs();
    slc::Context& slc = scene.renderer.slc();
    const glm::ivec2 size = scene.settings.size;
    auto frame = [&](std::uint32_t index, const slc::Settings& settings) {
        in.frameIndex = index;
        slc.render(in, settings, scene.renderer.irradianceTexture(), scene.renderer.specularTexture());
        return readTexture(scene.renderer.irradianceTexture(), size);
    };
    auto same = [](const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b) {
        return std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec4)) == 0;
    };
    enum class Expect { NewHistory, SameImage, KeptHistory };
    struct Case {
        const char* field;
        std::function<void(slc::Settings&)> change;
        Expect expect;
    };
    const std::vector<Case> cases = {
        {"method", [](slc::Settings& s) { s.method = slc::Method::Splat; }, Expect::SameImage},
        {"bound", [](slc::Settings& s) { s.bound = slc::Bound::Sphere; }, Expect::SameImage},
        {"tile", [](slc::Settings& s) { s.tile = 8; }, Expect::SameImage},
        {"counters", [](slc::Settings& s) { s.counters = true; }, Expect::SameImage},
        {"conservative", [](slc::Settings& s) { s.conservative = slc::Conservative::GeometryShader; },
         Expect::SameImage},
        {"pixelTests", [](slc::Settings& s) { s.pixelTests = true; }, Expect::SameImage},
        {"halfZLists", [](slc::Settings& s) { s.halfZLists = true; }, Expect::SameImage},
        {"flatCulling", [](slc::Settings& s) { s.flatCulling = true; }, Expect::SameImage},
        {"historyCap", [](slc::Settings& s) { s.historyCap = 2; }, Expect::KeptHistory},
        {"filterEdge", [](slc::Settings& s) { s.filterEdge = slc::FilterEdge::Depth; }, Expect::KeptHistory},
        {"filter", [](slc::Settings& s) { s.filter = false; }, Expect::NewHistory},
        {"seed", [](slc::Settings& s) { s.seed += 7; }, Expect::NewHistory},
        {"vplSeed", [](slc::Settings& s) { s.vplSeed += 7; }, Expect::NewHistory},
        {"delta", [](slc::Settings& s) { s.delta = 0.05f; }, Expect::NewHistory},
        {"vplSites", [](slc::Settings& s) { s.vplSites = 2048; }, Expect::NewHistory},
        {"interleave", [](slc::Settings& s) { s.interleave = 2, s.glossyInterleave = 2; }, Expect::NewHistory},
        {"glossyInterleave", [](slc::Settings& s) { s.glossyInterleave = 4; }, Expect::NewHistory},
        {"kinds", [](slc::Settings& s) { s.kinds = slc::VplKinds::Diffuse; }, Expect::NewHistory},
        {"glossyVpls", [](slc::Settings& s) { s.glossyVpls = slc::GlossyVpls::Point; }, Expect::NewHistory},
        {"siteSampling", [](slc::Settings& s) { s.siteSampling = slc::SiteSampling::Importance; }, Expect::NewHistory},
        {"freezeVpls", [](slc::Settings& s) { s.freezeVpls = true; }, Expect::NewHistory},
        {"glossyReceivers", [](slc::Settings& s) { s.glossyReceivers = true; }, Expect::NewHistory},
        {"receiverRoulette", [](slc::Settings& s) { s.glossyReceivers = s.receiverRoulette = true; },
         Expect::NewHistory},
        {"minDistance", [](slc::Settings& s) { s.minDistance = 0.01f; }, Expect::NewHistory},
        {"temporalChange", [](slc::Settings& s) { s.temporalChange = slc::TemporalChange::Reset; }, Expect::NewHistory},
        {"visibility", [](slc::Settings& s) { s.visibility = slc::Visibility::Exact; }, Expect::NewHistory},
        {"visibilityEpsilon", [](slc::Settings& s) { s.visibilityEpsilon = 2e-4f; }, Expect::NewHistory},
        {"visibilityRayThreshold", [](slc::Settings& s) { s.visibilityRayThreshold = 3.0f; }, Expect::NewHistory},
    };
    constexpr std::uint32_t kBefore = 4;  // frames accumulated before the change
    for (const Case& c : cases) {
        SCOPED_TRACE(c.field);
        slc::Settings changed = base;
        c.change(changed);
        ASSERT_EQ(slc::validate(changed), "");
        // The unchanged run's frame kBefore, then the same history with the change at frame kBefore.
        for (std::uint32_t f = 0; f < kBefore; ++f) frame(f, base);
        const std::vector<glm::vec4> unchanged = frame(kBefore, base);
        for (std::uint32_t f = 0; f < kBefore; ++f) frame(f, base);
        const std::vector<glm::vec4> image = frame(kBefore, changed);
        const slc::TemporalStats t = slc.stats().temporal;
        if (c.expect == Expect::NewHistory) {
            EXPECT_EQ(t.reset, "settings");
            slc::Settings alone = slc::accumulationFrameSettings(changed, kBefore);
            alone.temporal = slc::Temporal::Off;
            EXPECT_TRUE(same(image, frame(kBefore, alone))) << "not the frame without accumulation";
        } else {
            EXPECT_TRUE(t.kept) << t.reset;
            if (c.expect == Expect::SameImage) EXPECT_TRUE(same(image, unchanged)) << "not the unchanged run's frame";
            else
                EXPECT_FALSE(same(image, unchanged)) << "the change had no effect to test";
        }
    }
}

}  // namespace
