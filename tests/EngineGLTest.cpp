// GL tests of the engine: every program builds on llvmpipe, the G-buffer of a plane facing the camera
// holds its analytic depth and normal and a zero mask on the background, the direct light of a Lambert
// plane under a spot or a point light (cube shadow atlas) matches the analytic radiance, and the RSM's flux
// adds up to the light's power.
#include "gl_test.h"
#include "small_settings.h"

#include "render/renderer.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace {

using slctest::GLTest;

class EngineGLTest : public GLTest {};

TEST_F(EngineGLTest, EveryEngineProgramCompilesAndLinks) {
    engine::Renderer renderer(context().procAddress(),
                              slc::TimingClock::Finish);  // holds the library with module + engine sources
    for (const engine::ProgramDesc& desc : engine::engineProgramCatalog())
        EXPECT_NO_THROW(renderer.shaders().program(desc)) << desc.label;
}

// The G-buffer of `scene` at `size`, direct light only.
engine::ImageF gbufferOf(engine::Renderer& renderer, const engine::Scene& scene, glm::ivec2 size) {
    renderer.setScene(scene);
    engine::RenderSettings settings;
    settings.size = size;
    settings.indirect = false;
    settings.shadowSize = 64;
    renderer.render(settings);
    return renderer.readGbuffer();
}

engine::Scene planeScene(float distance, bool spotAbove) {
    engine::Scene s;
    s.name = "test plane";
    engine::Material m;
    m.baseColor = glm::vec3(0.5f, 0.25f, 0.125f);
    m.specular = 0.0f;  // pure Lambert
    s.materials.push_back(m);
    if (!spotAbove) {
        // The plane z = −distance, facing the camera at the origin (looking down −z).
        s.meshes.push_back(engine::makeQuad({-50, -50, -distance}, {100, 0, 0}, {0, 100, 0}, 0));
        s.camera.position = {0, 0, 0};
        s.camera.target = {0, 0, -1};
        s.light.position = {0, 0, 0.5f};
        s.light.direction = {0, 0, -1};
    } else {
        // The floor y = 0 and a spot light straight above it at height `distance`.
        s.meshes.push_back(engine::makeQuad({-5, 0, 5}, {10, 0, 0}, {0, 0, -10}, 0));
        s.camera.position = {0.0f, 3.0f, 0.0f};
        s.camera.target = {0.0f, 0.0f, 0.0f};
        s.camera.up = {0.0f, 0.0f, -1.0f};
        s.light.position = {0.0f, distance, 0.0f};
        s.light.direction = {0.0f, -1.0f, 0.0f};
        s.light.intensity = 12.0f;
        s.light.color = {1.0f, 0.5f, 0.25f};
        s.light.innerAngle = 0.7f;
        s.light.outerAngle = 0.9f;
    }
    s.camera.yfov = 0.9f;
    s.camera.znear = 0.1f;
    s.camera.zfar = 20.0f;
    return s;
}

TEST_F(EngineGLTest, GbufferOfAPlaneHasAnalyticDepthAndNormal) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    const float distance = 2.0f;
    const engine::ImageF g = gbufferOf(renderer, planeScene(distance, false), {48, 32});
    const float tanHalf = std::tan(0.45f), aspect = 48.0f / 32.0f;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            ASSERT_EQ(g.at(x, y, 11), 1.0f) << "mask";
            // Window depth is D32F and the reconstruction goes through the inverse projection: 1e-4 of d.
            EXPECT_NEAR(g.at(x, y, 2), -distance, 1e-4f * distance);
            const float ndcX = (float(x) + 0.5f) / float(g.width) * 2 - 1;
            const float ndcY = 1 - (float(y) + 0.5f) / float(g.height) * 2;  // top row first
            EXPECT_NEAR(g.at(x, y, 0), ndcX * tanHalf * aspect * distance, 1e-4f);
            EXPECT_NEAR(g.at(x, y, 1), ndcY * tanHalf * distance, 1e-4f);
            EXPECT_FLOAT_EQ(g.at(x, y, 3), 0.0f);
            EXPECT_FLOAT_EQ(g.at(x, y, 4), 0.0f);
            EXPECT_FLOAT_EQ(g.at(x, y, 5), 1.0f);
            EXPECT_NEAR(g.at(x, y, 6), 0.5f, 1e-3f);  // RGBA16F base colour
            EXPECT_NEAR(g.at(x, y, 9), 1.0f, 1e-6f);  // roughness
        }
}

// GL's default depth kept about 1 − znear/z of precision: with znear 1e-7 every depth was 1.0 (a black
// image, exit 0) and 1e-6 lost pixels. The engine's reversed zero-to-one depth (engine_shared.glsl) keeps
// the plane at 2 m whole and in place for every near plane, as at 0.1.
TEST_F(EngineGLTest, AnyPositiveNearPlaneKeepsTheWholeGbuffer) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    const float distance = 2.0f;
    for (float znear : {1e-7f, 1e-6f, 1e-3f, 0.1f}) {
        engine::Scene scene = planeScene(distance, false);
        scene.camera.znear = znear;
        scene.camera.zfar = 1e4f;
        const engine::ImageF g = gbufferOf(renderer, scene, {48, 32});
        int covered = 0;
        double worst = 0.0;
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) {
                covered += g.at(x, y, 11) == 1.0f ? 1 : 0;
                worst = std::max(worst, double(std::abs(g.at(x, y, 2) + distance)));
            }
        EXPECT_EQ(covered, g.width * g.height) << "znear " << znear;
        // D32F reversed depth keeps about 2^-24 relative of znear/z: 1e-5 of the distance is a wide margin.
        EXPECT_LT(worst, 1e-5 * distance) << "znear " << znear;
    }
}

TEST_F(EngineGLTest, BackgroundHasZeroMask) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    engine::Scene s = planeScene(2.0f, false);
    s.meshes[0] = engine::makeQuad({-0.1f, -0.1f, -2}, {0.2f, 0, 0}, {0, 0.2f, 0}, 0);  // a small square
    const engine::ImageF g = gbufferOf(renderer, s, {32, 32});
    EXPECT_EQ(g.at(0, 0, 11), 0.0f);
    EXPECT_EQ(g.at(16, 16, 11), 1.0f);
    EXPECT_EQ(g.at(0, 0, 2), 0.0f);
}

// Frames of an unchanged scene reuse the shadow map, the RSM and the VPLs, and give the same image; a new
// scene (or an invalidated light) renders them again.
TEST_F(EngineGLTest, AnUnchangedSceneReusesShadowRsmAndVpls) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::makeBuiltinScene("room"));
    const engine::RenderSettings settings = slctest::smallSettings({32, 24}, 64, 128, 256);
    auto skipped = [&]() {
        std::vector<std::string> out = renderer.render(settings).skippedPasses;
        for (const std::string& p : renderer.slc().stats().skippedPasses) out.push_back(p);
        return out;
    };
    auto has = [](const std::vector<std::string>& v, const char* name) {
        return std::find(v.begin(), v.end(), name) != v.end();
    };
    std::vector<std::string> first = skipped();
    EXPECT_FALSE(has(first, "shadow (reused)") || has(first, "rsm (reused)") || has(first, "vpl_generation (reused)"));
    const engine::ImageF image = renderer.readRadiance();
    const std::vector<std::string> second = skipped();
    EXPECT_TRUE(has(second, "shadow (reused)") && has(second, "rsm (reused)") &&
                has(second, "vpl_generation (reused)"));
    EXPECT_EQ(renderer.readRadiance().pixels, image.pixels) << "a reused frame is the same frame";
    renderer.invalidateLight();
    EXPECT_FALSE(has(skipped(), "rsm (reused)"));
    engine::Camera camera = renderer.scene().camera;
    camera.position += glm::vec3(0.1f, 0.0f, 0.0f);
    renderer.setCamera(camera);
    EXPECT_TRUE(has(skipped(), "rsm (reused)")) << "a camera move keeps the light's passes";
    engine::Light light = renderer.scene().light;
    renderer.setLight(light);
    EXPECT_TRUE(has(skipped(), "vpl_generation (reused)")) << "the same light";
    light.intensity *= 2.0f;
    renderer.setLight(light);
    EXPECT_FALSE(has(skipped(), "rsm (reused)")) << "a brighter light";
    engine::Scene moved = engine::makeBuiltinScene("room");
    moved.light.position += glm::vec3(0.05f, 0.0f, 0.0f);
    renderer.setScene(moved);
    const std::vector<std::string> afterMove = skipped();
    EXPECT_FALSE(has(afterMove, "shadow (reused)") || has(afterMove, "rsm (reused)") ||
                 has(afterMove, "vpl_generation (reused)"));
    EXPECT_NE(renderer.readRadiance().pixels, image.pixels);
}

class LightKindGLTest : public GLTest, public ::testing::WithParamInterface<engine::LightKind> {};

// A spot light (one shadow face) and a point light (six faces in a 3 × 2 atlas) above a Lambert plane.
TEST_P(LightKindGLTest, LambertPlaneMatchesAnalyticRadiance) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    const float height = 2.0f;
    engine::Scene scene = planeScene(height, true);
    scene.light.type = GetParam();
    renderer.setScene(scene);
    engine::RenderSettings settings;
    settings.size = {40, 40};
    settings.indirect = false;
    renderer.render(settings);
    const engine::ImageF g = renderer.readGbuffer();
    const engine::ImageF direct = renderer.readDirect();
    const glm::vec3 rho = scene.materials[0].baseColor;
    const glm::vec3 intensity = scene.light.color * scene.light.intensity;
    int checked = 0;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            if (g.at(x, y, 11) == 0.0f) continue;
            const glm::vec3 p(g.at(x, y, 0), g.at(x, y, 1), g.at(x, y, 2));
            const glm::vec3 toLight = scene.light.position - p;
            const float d = glm::length(toLight);
            const float cosTheta = toLight.y / d;  // at the floor and at the light, by symmetry
            if (scene.light.type == engine::LightKind::Spot && std::acos(cosTheta) > scene.light.innerAngle * 0.98f)
                continue;  // full intensity only
            const glm::vec3 expected = rho / glm::pi<float>() * intensity * cosTheta / (d * d);
            for (int c = 0; c < 3; ++c)  // float32 through depth reconstruction and PCF of a lit plane: 1e-3
                EXPECT_NEAR(direct.at(x, y, c), expected[c], 1e-3f * expected[c]) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 400);
}

INSTANTIATE_TEST_SUITE_P(Lights, LightKindGLTest, ::testing::Values(engine::LightKind::Spot, engine::LightKind::Point),
                         [](const auto& info) { return std::string(engine::toString(info.param)); });

}  // namespace

namespace {

// Inside the closed `room`, every direction from the light hits a wall, so the flux the RSM texels carry
// must add up to the light's power: 4π·I for a point light (six cube faces), 2π·I·∫ spot(θ) sin θ dθ for a
// spot light. This checks the texel solid angles (the cos³ term) of both projections.
class RsmFluxGLTest : public slctest::GLTest, public ::testing::WithParamInterface<engine::LightKind> {};

TEST_P(RsmFluxGLTest, RsmFluxAddsUpToTheLightsPower) {
    engine::Scene scene = engine::makeBuiltinScene("diffuse");
    scene.light.type = GetParam();
    scene.light.position = {0.1f, 1.5f, 0.2f};
    scene.light.intensity = 10.0f;
    scene.light.color = glm::vec3(1.0f);
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(scene);
    engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{16, 16}, 512, 64, 64);
    renderer.render(settings);
    const slc::FrameInputs& in = renderer.slcInputs();
    std::vector<glm::vec4> flux(std::size_t(in.rsmSize.x) * std::size_t(in.rsmSize.y));
    glGetTextureImage(in.rsm[2], 0, GL_RGBA, GL_FLOAT, GLsizei(flux.size() * sizeof(glm::vec4)), flux.data());
    double total = 0.0;
    for (const glm::vec4& f : flux) total += f.x;
    double expected = 4.0 * glm::pi<double>() * scene.light.intensity;
    if (GetParam() == engine::LightKind::Spot) {
        // ∫ smoothstep(cos outer, cos inner, cos θ) dω over the cone, numerically.
        const double lo = std::cos(double(scene.light.outerAngle)), hi = std::cos(double(scene.light.innerAngle));
        double sum = 0.0;
        const int steps = 100000;
        for (int i = 0; i < steps; ++i) {
            const double theta = (i + 0.5) / steps * double(scene.light.outerAngle);
            const double t = std::clamp((std::cos(theta) - lo) / (hi - lo), 0.0, 1.0);
            sum += t * t * (3 - 2 * t) * std::sin(theta) * double(scene.light.outerAngle) / steps;
        }
        expected = 2.0 * glm::pi<double>() * scene.light.intensity * sum;
    }
    // Texel-centre sampling of the solid angle and the spot's edge at 512² texels: 0.5 %.
    EXPECT_NEAR(total, expected, 5e-3 * expected) << engine::toString(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Lights, RsmFluxGLTest, ::testing::Values(engine::LightKind::Spot, engine::LightKind::Point),
                         [](const auto& info) { return std::string(engine::toString(info.param)); });

}  // namespace
