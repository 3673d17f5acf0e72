// GL tests of VPL-to-receiver visibility (Settings::visibility = Exact) through the engine:
//   exact sum: `reference` (K = 1, filter off) equals a CPU sum over the dumped VPLs and the G-buffer with
//              an independent shadow-ray caster (double-precision Möller–Trumbore over every triangle) by
//              the documented convention;
//   identity:  every method gives nocull's E and L_s bit for bit with visibility, and traces its rays;
//   walls:     the closed two-room scene's far room is black with visibility and lit without;
//   inputs:    visibility without geometry, and hostile geometry, are refused by name or rendered right.
#include "convergence.h"
#include "gl_test.h"
#include "small_settings.h"
#include "vpl_record.h"

#include "render/renderer.h"

#include <slc/shared.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>

namespace {

using slctest::expectConvergence;
using slctest::GLTest;
using slctest::readTexture;

class VisibilityGLTest : public GLTest {};

const std::filesystem::path kScenes = SLC_TEST_SCENES;

struct Frame {
    engine::Renderer renderer{GLTest::context().procAddress(), slc::TimingClock::Finish};
    engine::RenderSettings settings;
    Frame(const engine::Scene& scene, glm::ivec2 size, int sites, int k)
        : settings(slctest::smallSettings(size, 128, 256, sites)) {
        renderer.setScene(scene);
        settings.slc.interleave = k;
        settings.slc.filter = false;
        settings.slc.seed = 3;
        settings.slc.vplSeed = 9;
        settings.slc.method = slc::Method::NoCull;
        settings.slc.visibility = slc::Visibility::Exact;
        renderer.render(settings);
    }
    slc::FrameInputs inputs() const { return renderer.slcInputs(); }
    std::vector<glm::vec4> run(slc::Settings s, bool glossy = false) {
        s.glossyReceivers = glossy;
        renderer.slc().render(inputs(), s, renderer.irradianceTexture(), glossy ? renderer.specularTexture() : 0);
        std::vector<glm::vec4> out = readTexture(renderer.irradianceTexture(), settings.size);
        if (glossy) {
            const std::vector<glm::vec4> specular = readTexture(renderer.specularTexture(), settings.size);
            out.insert(out.end(), specular.begin(), specular.end());
        }
        return out;
    }
};

double totalOf(const std::vector<glm::vec4>& image) {
    double sum = 0.0;
    for (const glm::vec4& p : image) sum += double(p.r) + double(p.g) + double(p.b);
    return sum;
}

int pixelsDiffering(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b) {
    int differing = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differing += std::memcmp(&a[i], &b[i], sizeof(glm::vec3)) != 0 ? 1 : 0;
    return differing;
}

// `room` with its torus replaced by a box on the floor: a larger occluder (V = 1 is 10 % too bright there
// against room's 6 %).
engine::Scene roomWithABox() {
    engine::Scene s = engine::makeBuiltinScene("room");
    s.name = "room with a box";
    s.meshes.pop_back();  // the torus
    s.meshes.push_back(engine::makeBox({-0.6f, 0.0f, -1.0f}, {0.4f, 1.1f, 0.2f}, 0, false));
    return s;
}

// An independent segment test: Möller–Trumbore in double over the triangle (a, b, c).
bool segmentHits(const glm::dvec3& o, const glm::dvec3& d, double tMax, const glm::dvec3& a, const glm::dvec3& b,
                 const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-300) return false;
    const glm::dvec3 s = o - a, q = glm::cross(s, e1);
    const double u = glm::dot(s, p) / det, v = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
    return u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0 && t < tMax;
}

// The scene's occluders for the independent caster: each mesh's triangles in double, with its box, so that
// a segment tests only the meshes whose box it meets.
struct CpuMesh {
    glm::dvec3 lo{1e300}, hi{-1e300};
    std::vector<glm::dvec3> triangles;
};
std::vector<CpuMesh> cpuMeshes(const engine::Scene& scene) {
    std::vector<CpuMesh> out;
    for (const engine::Mesh& m : scene.meshes) {
        if (!m.castsShadow) continue;
        CpuMesh c;
        for (std::uint32_t i : m.indices) {
            const glm::dvec3 p(m.vertices[i].position);
            c.triangles.push_back(p);
            c.lo = glm::min(c.lo, p);
            c.hi = glm::max(c.hi, p);
        }
        out.push_back(std::move(c));
    }
    return out;
}
bool segmentMeetsBox(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi) {
    double enter = 0.0, leave = 1.0;
    for (int a = 0; a < 3; ++a) {
        const double margin = 1e-9 * (1.0 + std::abs(lo[a]) + std::abs(hi[a]));
        if (std::abs(d[a]) < 1e-300) {
            if (o[a] < lo[a] - margin || o[a] > hi[a] + margin) return false;
            continue;
        }
        double t0 = (lo[a] - margin - o[a]) / d[a], t1 = (hi[a] + margin - o[a]) / d[a];
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
    }
    return enter <= leave;
}

// `reference` (K = 1, filter off) with exact visibility against the same sum on the CPU: the dumped VPLs,
// the G-buffer read back, the C++ evaluation of the shared header, and the documented ray convention cast
// by the caster above, in double.
void expectReferenceEqualsIndependentSum(const engine::Scene& scene, glm::ivec2 size, int sites) {
    Frame f(scene, size, sites, 1);
    slc::Settings s = f.settings.slc;
    s.method = slc::Method::Reference;
    const std::vector<glm::vec4> gpu = f.run(s);
    const float epsilon = f.renderer.slc().stats().visibility.epsilon;
    ASSERT_GT(epsilon, 0.0f);
    std::vector<slc::shared::SlcVpl> vpls;
    for (const slc::Vpl& v : f.renderer.slc().dumpVpls()) vpls.push_back(slctest::toRecord(v));
    const std::vector<CpuMesh> meshes = cpuMeshes(scene);
    const engine::ImageF g = f.renderer.readGbuffer();
    int pixels = 0, close = 0, occludedPairs = 0;
    double gpuTotal = 0.0, cpuTotal = 0.0, openTotal = 0.0;
    for (int row = 0; row < g.height; ++row)
        for (int x = 0; x < g.width; ++x) {
            if (g.at(x, row, 11) == 0.0f) continue;
            const int y = g.height - 1 - row;  // GL rows
            const glm::vec3 p(g.at(x, row, 0), g.at(x, row, 1), g.at(x, row, 2));
            const glm::vec3 n(g.at(x, row, 3), g.at(x, row, 4), g.at(x, row, 5));
            glm::dvec3 sum(0.0);
            for (const slc::shared::SlcVpl& v : vpls) {
                const slc::shared::SlcEvaluation e = slc::shared::slcEvaluateVpl(v, p, n, s.delta, false, false);
                if (!(glm::dot(glm::dvec3(e.irradiance), glm::dvec3(1.0)) > 0.0)) continue;
                openTotal += double(e.irradiance.r + e.irradiance.g + e.irradiance.b);
                // The convention (glsl/common/slc_visibility.glsl), in double.
                const glm::dvec3 origin = glm::dvec3(p) + double(epsilon) * glm::dvec3(n);
                const glm::dvec3 end =
                    glm::dvec3(glm::vec3(v.positionKind)) + double(epsilon) * glm::dvec3(glm::vec3(v.normalSite));
                const glm::dvec3 d = end - origin;
                const double tMax = 1.0 - double(epsilon) / glm::length(d);
                bool blocked = false;
                for (const CpuMesh& m : meshes) {
                    if (blocked || !segmentMeetsBox(origin, d, m.lo, m.hi)) continue;
                    for (std::size_t t = 0; t < m.triangles.size() && !blocked; t += 3)
                        blocked = segmentHits(origin, d, tMax, m.triangles[t], m.triangles[t + 1], m.triangles[t + 2]);
                }
                occludedPairs += blocked ? 1 : 0;
                if (!blocked) sum += glm::dvec3(e.irradiance);
            }
            const glm::vec4 e = gpu[std::size_t(y) * std::size_t(g.width) + std::size_t(x)];
            const double a = double(e.r + e.g + e.b), b = sum.x + sum.y + sum.z;
            ++pixels;
            // 1e-2 relative (of a floor at 1e-3 for pixels almost black): the read-back positions and the
            // module's decode agree to float rounding, so a pixel differs only where a ray grazes an edge
            // (contact pixels).
            close += std::abs(a - b) <= 1e-2 * std::max(b, 1e-3) ? 1 : 0;
            gpuTotal += a;
            cpuTotal += b;
        }
    std::printf("%s: %d of %d pixels within 1e-2, totals GPU/CPU %.6f, visible/V=1 %.4f, %d occluded pairs\n",
                scene.name.c_str(), close, pixels, gpuTotal / cpuTotal, cpuTotal / openTotal, occludedPairs);
    ASSERT_GT(pixels, g.width * g.height / 3) << scene.name;
    EXPECT_GT(occludedPairs, 1000) << scene.name << ": the occluders must shadow a good share of the pairs";
    EXPECT_LT(cpuTotal, 0.97 * openTotal) << scene.name << ": visibility must remove a measurable share of the light";
    EXPECT_GE(double(close), 0.995 * pixels) << scene.name << ": " << close << " of " << pixels;
    EXPECT_NEAR(gpuTotal / cpuTotal, 1.0, 2e-3) << scene.name;
}

TEST_F(VisibilityGLTest, ReferenceEqualsAnIndependentShadowRaySum) {
    expectReferenceEqualsIndependentSum(engine::makeBuiltinScene("room"), {32, 18}, 128);
    expectReferenceEqualsIndependentSum(roomWithABox(), {64, 36}, 256);
    expectReferenceEqualsIndependentSum(engine::loadScene((kScenes / "TwoRooms/TwoRoomsDoorway.gltf").string(), {}),
                                        {64, 36}, 256);
    expectReferenceEqualsIndependentSum(engine::loadScene((kScenes / "CornellBox/cornellBox.gltf").string(), {}),
                                        {48, 27}, 256);
    // 8,192 evaluations a pixel, each walking the BVH: far past the 65,535 loop iterations llvmpipe lets
    // one invocation run (the resumable pass of slc_shade_exhaustive.comp; in one pass the sum came out
    // 0.67 of the truth).
    expectReferenceEqualsIndependentSum(engine::loadScene((kScenes / "TwoRooms/TwoRoomsDoorway.gltf").string(), {}),
                                        {24, 12}, 4096);
}

TEST_F(VisibilityGLTest, EveryMethodGivesTheNoCullImageWithVisibility) {
    for (const char* name : {"room", "caustic"}) {
        Frame f(engine::makeBuiltinScene(name), {96, 54}, 1024, 4);
        for (slc::Visibility visibility : {slc::Visibility::Exact, slc::Visibility::Rays})
            for (bool glossy : {false, true}) {
                slc::Settings s = f.settings.slc;
                s.visibility = visibility;
                const std::vector<glm::vec4> nocull = f.run(s, glossy);
                ASSERT_GT(totalOf(nocull), 0.0);
                for (slc::Method m : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered}) {
                    s.method = m;
                    EXPECT_EQ(pixelsDiffering(f.run(s, glossy), nocull), 0)
                        << name << " " << slc::toString(m) << " " << slc::toString(visibility)
                        << (glossy ? " with glossy receivers" : "");
                }
                s.method = slc::Method::NoCull;
                s.visibility = slc::Visibility::Off;
                EXPECT_GT(pixelsDiffering(f.run(s, glossy), nocull), 0) << name << ": visibility changes nothing";
            }
    }
}

TEST_F(VisibilityGLTest, NoCullInResumedPassesGivesTheTiledImage) {
    // K = 1 and 2,048 sites: 4,096 evaluations a pixel, so nocull's resumable pass takes several dispatches
    // (its loop budget); tiled shades in one dispatch per window. Same image, bit for bit.
    Frame f(engine::makeBuiltinScene("room"), {160, 90}, 2048, 1);
    slc::Settings s = f.settings.slc;
    const std::vector<glm::vec4> nocull = f.run(s);
    s.method = slc::Method::Tiled;
    EXPECT_EQ(pixelsDiffering(f.run(s), nocull), 0);
}

TEST_F(VisibilityGLTest, EveryMethodTracesTheSameRaysAndCountsThem) {
    // The rays are the (VPL, pixel) pairs that pass the roulette with a non-zero contribution: the same in
    // every method, so each pixel's ray and node counters are nocull's; at most its true positives.
    Frame f(engine::makeBuiltinScene("room"), {64, 36}, 1024, 4);
    slc::Settings s = f.settings.slc;
    s.counters = true;
    f.run(s);
    const std::vector<std::uint32_t> nocull = f.renderer.slc().pixelCounters();
    const slc::FrameStats stats = f.renderer.slc().stats();
    ASSERT_TRUE(stats.countersValid);
    EXPECT_GT(stats.visibility.raysPerPixel, 1.0);
    EXPECT_LE(stats.visibility.raysPerPixel, stats.diffuse.truePositives + stats.glossy.truePositives);
    EXPECT_GE(stats.visibility.nodesPerRay, 1.0);
    const std::size_t stride = slc::shared::SLC_COUNTERS_PER_PIXEL;
    for (slc::Method m : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered}) {
        s.method = m;
        f.run(s);
        const std::vector<std::uint32_t> counted = f.renderer.slc().pixelCounters();
        ASSERT_EQ(counted.size(), nocull.size());
        int differing = 0;
        for (std::size_t i = 0; i < nocull.size(); i += stride)
            for (std::uint32_t c : {slc::shared::SLC_COUNTER_RAYS, slc::shared::SLC_COUNTER_BVH_NODES})
                differing += counted[i + c] != nocull[i + c] ? 1 : 0;
        EXPECT_EQ(differing, 0) << slc::toString(m);
    }
    s.visibility = slc::Visibility::Off;
    f.run(s);
    EXPECT_EQ(f.renderer.slc().stats().visibility.raysPerPixel, 0.0);
}

TEST_F(VisibilityGLTest, CountersTimeTheRaysApartWithoutChangingTheImage) {
    // With counters a frame also shades once without visibility, first, to time the rays (traceMs); its own
    // pass then writes every output anew, so the image is the frame's without counters, bit for bit, in a
    // method of lists (tiled) and in the one that blends (splat).
    Frame f(engine::makeBuiltinScene("room"), {64, 36}, 1024, 4);
    slc::Settings s = f.settings.slc;
    for (slc::Method m : {slc::Method::Tiled, slc::Method::Splat}) {
        s.method = m;
        s.counters = false;
        const std::vector<glm::vec4> plain = f.run(s);
        EXPECT_EQ(f.renderer.slc().stats().visibility.cullShadeWithoutVisibilityMs, 0.0);
        s.counters = true;
        EXPECT_EQ(pixelsDiffering(f.run(s), plain), 0) << slc::toString(m);
        const slc::VisibilityStats v = f.renderer.slc().stats().visibility;
        // Exact traces about 20 rays a pixel here, which on llvmpipe costs more than the shading without
        // them (measured: the pass takes 2-4 times as long), far beyond the timing's noise.
        EXPECT_GT(v.cullShadeWithoutVisibilityMs, 0.0) << slc::toString(m);
        EXPECT_GT(v.traceMs, 0.0) << slc::toString(m);
    }
}

TEST_F(VisibilityGLTest, AVisibilityChangeOrANewGeometryVersionStartsANewHistory) {
    Frame f(engine::makeBuiltinScene("room"), {32, 18}, 256, 2);
    slc::Settings s = f.settings.slc;
    s.temporal = slc::Temporal::Accumulate;
    slc::FrameInputs in = f.inputs();
    auto frame = [&](std::uint32_t index) {
        in.frameIndex = index;
        f.renderer.slc().render(in, s, f.renderer.irradianceTexture());
        return f.renderer.slc().stats().temporal;
    };
    EXPECT_EQ(frame(0).reset, "first frame");
    EXPECT_TRUE(frame(1).kept);
    s.visibility = slc::Visibility::Off;
    EXPECT_EQ(frame(2).reset, "settings");
    s.visibility = slc::Visibility::Exact;
    EXPECT_EQ(frame(3).reset, "settings");
    EXPECT_TRUE(frame(4).kept);
    in.geometry.version += 1;
    EXPECT_EQ(frame(5).reset, "geometry");
    EXPECT_TRUE(frame(6).kept);
    s.visibilityEpsilon = 1e-3f;
    EXPECT_EQ(frame(7).reset, "settings");
    // Version 0: rebuilt every frame, warned once.
    EXPECT_TRUE(f.renderer.slc().stats().warnings.empty());
    in.geometry.version = 0;
    frame(8);
    const slc::FrameStats unknown = f.renderer.slc().stats();
    EXPECT_TRUE(unknown.visibility.rebuilt);
    ASSERT_EQ(unknown.warnings.size(), 1u);
    EXPECT_NE(unknown.warnings[0].find("geometry.version is 0"), std::string::npos);
    frame(9);
    EXPECT_TRUE(f.renderer.slc().stats().visibility.rebuilt);
    EXPECT_TRUE(f.renderer.slc().stats().warnings.empty());
}

TEST_F(VisibilityGLTest, RaysConvergeToExactVisibilityOverSeedsWithFewerRays) {
    // The seed mean of `rays` against `reference` with exact visibility (K = 1, filter off): MSE slope -1
    // and block means within 4 standard errors (expectConvergence). The doorway scene, where a third of
    // the V = 1 light is visible, so that V matters at every pixel.
    const engine::Scene doorway = engine::loadScene((kScenes / "TwoRooms/TwoRoomsDoorway.gltf").string(), {});
    Frame f(doorway, {64, 32}, 512, 1);
    slc::Settings s = f.settings.slc;
    s.method = slc::Method::Reference;
    const std::vector<glm::vec4> reference = f.run(s);
    s.method = slc::Method::NoCull;
    s.visibility = slc::Visibility::Rays;
    s.counters = true;
    f.run(s);
    const slc::FrameStats rays = f.renderer.slc().stats();
    s.visibility = slc::Visibility::Exact;
    f.run(s);
    const slc::FrameStats exact = f.renderer.slc().stats();
    std::printf("rays a pixel: exact %.2f, rays %.2f\n", exact.visibility.raysPerPixel, rays.visibility.raysPerPixel);
    EXPECT_LT(rays.visibility.raysPerPixel, 0.5 * exact.visibility.raysPerPixel);
    EXPECT_GT(rays.visibility.raysPerPixel, 0.0);
    s.counters = false;
    s.visibility = slc::Visibility::Rays;
    expectConvergence(
        reference, s, f.settings.size, [&](const slc::Settings& t) { return f.run(t); }, "E with shadow rays");
}

TEST_F(VisibilityGLTest, ALightMovedBehindAWallDarkensItsOldRoomWithinThreeFrames) {
    // The closed rooms, the light first in the camera's room (x > 0), accumulated with shadow rays; then
    // moved behind the shared wall. The camera's room then gets no light at all (direct and the visible
    // indirect are both 0), and the history, rejected by the gradient test, must follow within 3 frames.
    engine::Scene scene = engine::loadScene((kScenes / "TwoRooms/TwoRoomsClosed.gltf").string(), {});
    engine::Light light = scene.light;
    light.position.x = 2.0f;  // the camera's room
    scene.light = light;
    Frame f(scene, {64, 36}, 4096, 4);
    f.settings.slc.visibility = slc::Visibility::Rays;
    f.settings.slc.temporal = slc::Temporal::Accumulate;
    f.settings.slc.filter = true;
    auto meanE = [&](std::uint32_t frame) {
        f.settings.frameIndex = frame;
        f.renderer.render(f.settings);
        return totalOf(readTexture(f.renderer.irradianceTexture(), f.settings.size));
    };
    double lit = 0.0;
    for (std::uint32_t frame = 0; frame < 8; ++frame) lit = meanE(frame);
    ASSERT_GT(lit, 0.0);
    light.position.x = -2.0f;  // behind the wall
    f.renderer.setLight(light);
    double after[3];
    for (std::uint32_t k = 0; k < 3; ++k) after[k] = meanE(8 + k);
    std::printf("E in the old room: lit %.4g, then %.4g, %.4g, %.4g\n", lit, after[0], after[1], after[2]);
    EXPECT_LE(after[2], 0.01 * lit) << "the history kept the light behind the wall";
}

TEST_F(VisibilityGLTest, TheClosedRoomIsBlackWithVisibilityAndLitWithout) {
    const engine::Scene closed = engine::loadScene((kScenes / "TwoRooms/TwoRoomsClosed.gltf").string(), {});
    Frame f(closed, {96, 54}, 4096, 4);
    slc::Settings s = f.settings.slc;
    s.method = slc::Method::Tiled;
    const double exact = totalOf(f.run(s));
    s.visibility = slc::Visibility::Off;
    const double leaking = totalOf(f.run(s));
    s.visibility = slc::Visibility::Rays;
    const double rays = totalOf(f.run(s));
    EXPECT_GT(leaking, 0.0);
    EXPECT_LE(exact, 0.01 * leaking) << "exact " << exact << ", off " << leaking;
    EXPECT_LE(rays, 0.01 * leaking) << "rays " << rays << ", off " << leaking;
    const engine::Scene doorway = engine::loadScene((kScenes / "TwoRooms/TwoRoomsDoorway.gltf").string(), {});
    Frame g(doorway, {96, 54}, 4096, 4);
    slc::Settings t = g.settings.slc;
    t.method = slc::Method::Tiled;
    const double through = totalOf(g.run(t));
    EXPECT_GT(through, 0.01 * leaking) << "light comes through the doorway";
}

TEST_F(VisibilityGLTest, MissingOrHostileGeometryIsRefusedByNameOrRenderedRight) {
    Frame f(engine::makeBuiltinScene("room"), {32, 18}, 256, 2);
    slc::FrameInputs in = f.inputs();
    slc::Settings s = f.settings.slc;
    auto refusal = [&](const slc::FrameInputs& inputs) -> std::string {
        try {
            f.renderer.slc().render(inputs, s, f.renderer.irradianceTexture());
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return {};
    };
    slc::FrameInputs none = in;
    none.geometry = {};
    EXPECT_NE(refusal(none).find("FrameInputs::geometry has no meshes"), std::string::npos) << refusal(none);
    slc::FrameInputs past = in;
    past.geometry.version = 77;
    past.geometry.meshes[0].indexCount += 3;  // runs into the next mesh's indices: fine; then past the buffer
    past.geometry.meshes.back().indexOffset = std::size_t(1) << 40;
    EXPECT_NE(refusal(past).find("meshes[" + std::to_string(past.geometry.meshes.size() - 1) + "].indices"),
              std::string::npos)
        << refusal(past);
    slc::FrameInputs notBuffer = in;
    notBuffer.geometry.version = 78;
    notBuffer.geometry.meshes[1].positions = 987654;
    EXPECT_NE(refusal(notBuffer).find("meshes[1].positions is 987654, no GL buffer"), std::string::npos);
    slc::FrameInputs outOfRange = in;
    outOfRange.geometry.version = 79;
    outOfRange.geometry.meshes[0].vertexCount = 2;
    EXPECT_NE(refusal(outOfRange).find("past its 2 vertices"), std::string::npos) << refusal(outOfRange);
    // Non-finite and huge instances are skipped and counted: nothing they hold occludes, and the frame is
    // the image without that mesh.
    slc::FrameInputs hostile = in;
    hostile.geometry.version = 80;
    hostile.geometry.meshes[0].instances = {glm::mat4(std::nanf("")), glm::mat4(1e30f), glm::mat4(0.0f)};
    EXPECT_EQ(refusal(hostile), "");
    const slc::VisibilityStats v = f.renderer.slc().stats().visibility;
    EXPECT_EQ(v.skippedTriangles, 3 * std::size_t(in.geometry.meshes[0].indexCount / 3));
    for (const glm::vec4& p : readTexture(f.renderer.irradianceTexture(), f.settings.size))
        ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
}

// The doorway scene with a quad filling its doorway (x = 0, 1 m wide at z = 0, 2 m high), of `material`, and
// three small opaque triangles after it (so that the engine's hook finds the quad's mesh among several).
engine::Scene doorwayWithAQuad(const engine::Material* material, const engine::Texture* texture) {
    engine::Scene s = engine::loadScene((kScenes / "TwoRooms/TwoRoomsDoorway.gltf").string(), {});
    if (material) {
        s.materials.push_back(*material);
        if (texture) {
            s.textures.push_back(*texture);
            s.materials.back().baseColorTexture.texture = int(s.textures.size()) - 1;
        }
        engine::Mesh quad;
        quad.name = "doorway quad";
        quad.material = int(s.materials.size()) - 1;
        const glm::vec3 corners[4] = {{0, 0, -0.5f}, {0, 0, 0.5f}, {0, 2, 0.5f}, {0, 2, -0.5f}};
        const glm::vec2 uvs[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
        for (int i = 0; i < 4; ++i) quad.vertices.push_back({corners[i], {1, 0, 0}, uvs[i]});
        quad.indices = {0, 1, 2, 0, 2, 3};
        s.meshes.push_back(quad);
    }
    for (int k = 0; k < 3; ++k) {
        engine::Mesh speck;
        speck.material = 0;
        const float x = 3.9f - 0.01f * float(k);
        for (const glm::vec3& p : {glm::vec3(x, 0.01f, 1.9f), glm::vec3(x, 0.02f, 1.9f), glm::vec3(x, 0.01f, 1.91f)})
            speck.vertices.push_back({p, {1, 0, 0}});
        speck.indices = {0, 1, 2};
        s.meshes.push_back(speck);
    }
    return s;
}

TEST_F(VisibilityGLTest, AlphaMaskedTrianglesLetShadowRaysThroughWhereTheirFragmentsAreCutOut) {
    // The engine's occlusion hook: a MASK triangle blocks a ray only where its alpha reaches the cutoff, as the
    // G-buffer, shadow map and RSM keep its fragments. A quad cut out everywhere (by its factor, or by its
    // texture) gives the image without it, bit for bit; one kept everywhere (a texture's alpha 1) gives the
    // opaque quad's; half cut out lies between. The far room is lit only through the doorway, so the quad
    // decides most of its light.
    const glm::ivec2 size{64, 36};
    auto render = [&](const engine::Material* material, const engine::Texture* texture) {
        Frame f(doorwayWithAQuad(material, texture), size, 1024, 4);
        return f.run(f.settings.slc);
    };
    auto alphaTexture = [](auto alphaAt) {
        engine::Texture t;
        t.name = "alpha";
        t.width = t.height = 8;
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) t.rgba.insert(t.rgba.end(), {255, 255, 255, (unsigned char)alphaAt(x)});
        return t;
    };
    engine::Material opaque;
    opaque.name = "opaque quad";
    engine::Material mask = opaque;
    mask.name = "masked quad";
    mask.alphaMode = engine::AlphaMode::Mask;

    const std::vector<glm::vec4> open = render(nullptr, nullptr);
    const std::vector<glm::vec4> closed = render(&opaque, nullptr);
    ASSERT_LT(totalOf(closed), 0.8 * totalOf(open));  // the quad matters

    engine::Material cutByFactor = mask;
    cutByFactor.alpha = 0.4f;  // below the cutoff 0.5
    EXPECT_EQ(pixelsDiffering(render(&cutByFactor, nullptr), open), 0);
    const engine::Texture clear = alphaTexture([](int) { return 0; });
    EXPECT_EQ(pixelsDiffering(render(&mask, &clear), open), 0);
    const engine::Texture solid = alphaTexture([](int) { return 255; });
    EXPECT_EQ(pixelsDiffering(render(&mask, &solid), closed), 0);
    const engine::Texture half = alphaTexture([](int x) { return x < 4 ? 0 : 255; });
    const double between = totalOf(render(&mask, &half));
    EXPECT_GT(between, totalOf(closed) + 0.2 * (totalOf(open) - totalOf(closed)));
    EXPECT_LT(between, totalOf(open) - 0.2 * (totalOf(open) - totalOf(closed)));
}

TEST_F(VisibilityGLTest, TheOcclusionHookDecidesWhatBlocksAndAMistakeFailsAtCreation) {
    const engine::Scene closed = engine::loadScene((kScenes / "TwoRooms/TwoRoomsClosed.gltf").string(), {});
    Frame f(closed, {48, 27}, 1024, 4);
    slc::Settings s = f.settings.slc;
    s.visibility = slc::Visibility::Off;
    const std::vector<glm::vec4> open = f.run(s);
    // A context whose hook lets every ray through: visibility then gives the V = 1 image bit for bit.
    slc::ContextDesc desc;
    desc.getProcAddress = GLTest::context().procAddress();
    desc.surfaceDecodeGlsl = f.renderer.surfaceDecodeGlsl().c_str();
    desc.occlusionGlsl = "bool slcOccludes(uint primitive, vec2 barycentrics) { return false; }\n";
    std::unique_ptr<slc::Context> through = slc::Context::create(desc);
    s.visibility = slc::Visibility::Exact;
    // The engine marks its meshes without an alpha mask opaque: the hook is never asked of them.
    slc::FrameInputs asking = f.inputs();
    ASSERT_FALSE(asking.geometry.meshes.empty());
    const std::vector<glm::vec4> blocked = f.run(s);
    EXPECT_LT(totalOf(blocked), 0.5 * totalOf(open));
    through->render(asking, s, f.renderer.irradianceTexture());
    EXPECT_EQ(pixelsDiffering(readTexture(f.renderer.irradianceTexture(), f.settings.size), blocked), 0);
    for (slc::GeometryMesh& m : asking.geometry.meshes) m.opaque = false;
    asking.geometry.version += 1;  // a new BVH: the flags are the geometry's
    through->render(asking, s, f.renderer.irradianceTexture());
    EXPECT_EQ(pixelsDiffering(readTexture(f.renderer.irradianceTexture(), f.settings.size), open), 0);
    EXPECT_GT(totalOf(open), 0.0);
    // The hook by its primitive: the shared wall's two triangles are the last two of the 22
    // (make_two_rooms.py); letting only them through lights the far room again.
    desc.occlusionGlsl = "bool slcOccludes(uint primitive, vec2 barycentrics) { return primitive < 20u; }\n";
    std::unique_ptr<slc::Context> wallless = slc::Context::create(desc);
    wallless->render(asking, s, f.renderer.irradianceTexture());
    EXPECT_GT(totalOf(readTexture(f.renderer.irradianceTexture(), f.settings.size)), 0.1 * totalOf(open));
    // A hook that reads FrameInputs::occlusion.data: a frame must pass it, as a buffer texture.
    desc.occlusionGlsl =
        "bool slcOccludes(uint primitive, vec2 barycentrics) {\n"
        "    return texelFetch(slcOcclusionData, int(primitive)).x >= 0.0;\n"
        "}\n";
    desc.occlusionName = "my data hook";
    std::unique_ptr<slc::Context> reading = slc::Context::create(desc);
    auto refusal = [&](const slc::FrameInputs& in) -> std::string {
        try {
            reading->render(in, s, f.renderer.irradianceTexture());
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "accepted";
    };
    slc::FrameInputs in = f.inputs();
    in.occlusion = {};
    EXPECT_NE(refusal(in).find("FrameInputs::occlusion.data is 0, but the host's my data hook reads slcOcclusionData"),
              std::string::npos)
        << refusal(in);
    in.occlusion.data = f.renderer.depthTexture();
    EXPECT_NE(refusal(in).find("is not a GL_TEXTURE_BUFFER (its target is GL_TEXTURE_2D)"), std::string::npos)
        << refusal(in);
    EXPECT_EQ(refusal(f.inputs()), "accepted");  // the engine's data: a buffer texture
    desc.occlusionGlsl = "bool slcOccludes(uint primitive, vec2 barycentrics) { return nonsense; }\n";
    desc.occlusionName = "my alpha mask";
    try {
        slc::Context::create(desc);
        ADD_FAILURE() << "a broken occlusion hook was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("my alpha mask"), std::string::npos) << e.what();
    }
    forgetExpectedGlErrors();  // the driver reported the broken hook's compile errors, as it should
}

}  // namespace
