// GL tests of real glTF scenes: the Cornell box shows colour bleeding, and every test scene (tests/scenes) renders a
// finite, non-black image.
#include "gl_test.h"
#include "small_settings.h"

#include "render/renderer.h"

#include <cmath>
#include <cstdio>

namespace {

using slctest::GLTest;
class SceneGLTest : public GLTest {};

const std::string kScenes = SLC_TEST_SCENES;

TEST_F(SceneGLTest, CornellBoxBleedsColourOntoTheFloor) {
    engine::Scene scene = engine::loadGltf(kScenes + "/CornellBox/cornellBox.gltf");
    // tests/scenes/README.md: metallic only by glTF's default; the classic box is diffuse.
    for (int m : {2, 5, 6}) scene.materials[std::size_t(m)].metallic = 0.0f;
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(scene);
    engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{128, 96}, 256, 512, 16384);
    renderer.render(settings);
    const engine::ImageF g = renderer.readGbuffer();
    const engine::ImageF indirect = renderer.readIndirect();
    double red[3] = {0, 0, 0}, green[3] = {0, 0, 0};
    int counts[3] = {0, 0, 0};
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            // Floor pixels: geometry facing up at the bottom of the room.
            if (g.at(x, y, 11) == 0.0f || g.at(x, y, 4) < 0.95f || g.at(x, y, 1) > -4.8f) continue;
            const float px = g.at(x, y, 0);
            const int third = px < -5.0f / 3.0f ? 0 : px < 5.0f / 3.0f ? 1 : 2;  // 0: green wall side (x = −5)
            red[third] += indirect.at(x, y, 0);
            green[third] += indirect.at(x, y, 1);
            ++counts[third];
        }
    for (int i = 0; i < 3; ++i) ASSERT_GT(counts[i], 20) << "third " << i;
    const double greenRatio = (green[0] / red[0]) / (green[1] / red[1]);
    const double redRatio = (red[2] / green[2]) / (red[1] / green[1]);
    std::printf("floor: G/R near the green wall %.3f x the middle's, R/G near the red wall %.3f x\n", greenRatio, redRatio);
    EXPECT_GE(greenRatio, 1.05);
    EXPECT_GE(redRatio, 1.05);
}

TEST_F(SceneGLTest, TestScenesRenderFiniteNonBlackImages) {
    for (const char* file : {"/CornellBox/cornellBox.gltf", "/DamagedHelmet/DamagedHelmet.gltf",
                             "/BoxTextured/BoxTextured.gltf", "/Box/glTF-Embedded/Box.gltf",
                             "/BoxVertexColors/glTF-Embedded/BoxVertexColors.gltf",
                             "/SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf"}) {
        engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
        renderer.setScene(engine::loadGltf(kScenes + file));
        engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{64, 48}, 128, 256, 1024);
        renderer.render(settings);
        const engine::ImageF image = renderer.readRadiance();
        double sum = 0.0;
        for (float v : image.pixels) {
            ASSERT_TRUE(std::isfinite(v)) << file;
            sum += v;
        }
        EXPECT_GT(sum / double(image.pixels.size()), 1e-3) << file << " is black";
    }
}

}  // namespace

namespace {

// glTF's COLOR_0 multiplies the base colour (Vertex::color): the G-buffer's albedo of `diffuse` with every
// vertex coloured (1, 0.25, 0.5) is the plain scene's times that colour. Before, the colour was dropped.
TEST_F(SceneGLTest, VertexColoursMultiplyTheBaseColour) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    const engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{48, 32}, 64, 256, 1024);
    engine::Scene scene = engine::makeBuiltinScene("diffuse");
    renderer.setScene(scene);
    renderer.render(settings);
    const engine::ImageF plain = renderer.readGbuffer();
    const glm::vec3 colour(1.0f, 0.25f, 0.5f);
    for (engine::Mesh& mesh : scene.meshes)
        for (engine::Vertex& v : mesh.vertices) v.color = glm::vec4(colour, 1.0f);
    renderer.setScene(scene);
    renderer.render(settings);
    const engine::ImageF coloured = renderer.readGbuffer();
    int compared = 0;
    for (int y = 0; y < plain.height; ++y)
        for (int x = 0; x < plain.width; ++x) {
            if (plain.at(x, y, 11) == 0.0f) continue;  // no geometry
            for (int c = 0; c < 3; ++c) {
                const float expected = plain.at(x, y, 6 + c) * colour[c];
                // The G-buffer's base colour is RGBA16F: half a 2^-10 step of rounding.
                ASSERT_NEAR(coloured.at(x, y, 6 + c), expected, 1e-3f * std::max(expected, 1e-3f) + 1e-4f) << x << "," << y << " " << c;
            }
            ++compared;
        }
    EXPECT_GT(compared, plain.width * plain.height / 4);
}

}  // namespace

namespace {

// glTF's doubleSided: a one-sided quad (counter-clockwise towards +z) is drawn from the front and culled
// from behind, in the G-buffer as in the light's passes; a double-sided one is drawn from both sides.
// Before, back faces were always drawn.
TEST_F(SceneGLTest, OneSidedSurfacesAreCulledFromBehind) {
    engine::Scene scene;
    scene.name = "quad";
    scene.materials.push_back(engine::Material{});
    engine::Mesh quad;
    for (glm::vec2 p : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(-1, 1), glm::vec2(1, 1)})
        quad.vertices.push_back({glm::vec3(p, 0.0f), glm::vec3(0, 0, 1)});
    quad.indices = {0, 1, 2, 2, 1, 3};
    scene.meshes.push_back(quad);
    scene.light = engine::frameLight(scene.bounds());
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    const engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{32, 24}, 32, 64, 256);
    auto coverage = [&](bool doubleSided, float side) {
        scene.materials[0].doubleSided = doubleSided;
        scene.camera.position = {0.0f, 0.0f, 3.0f * side};
        scene.camera.target = {0.0f, 0.0f, 0.0f};
        renderer.setScene(scene);
        renderer.render(settings);
        const engine::ImageF g = renderer.readGbuffer();
        int covered = 0;
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) covered += g.at(x, y, 11) != 0.0f ? 1 : 0;
        return covered;
    };
    const int front = coverage(false, 1.0f);
    EXPECT_GT(front, 32 * 24 / 10) << "the one-sided quad is not drawn from the front";
    EXPECT_EQ(coverage(false, -1.0f), 0) << "the one-sided quad is drawn from behind";
    EXPECT_EQ(coverage(true, 1.0f), front);
    EXPECT_EQ(coverage(true, -1.0f), front) << "the double-sided quad is not drawn from behind";
}

}  // namespace

namespace {

// KHR_texture_transform reaches the albedo (it was dropped): BoxTextured's base colour with scale 0 and an
// offset samples one point of the texture, so every pixel of the box has one albedo, where the untransformed
// logo varies.
TEST_F(SceneGLTest, TextureTransformsMoveWhereTheAlbedoIsSampled) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    const engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{48, 32}, 64, 256, 1024);
    engine::Scene scene = engine::loadGltf(kScenes + "/BoxTextured/BoxTextured.gltf");
    auto albedo = [&](const engine::Scene& s) {
        renderer.setScene(s);
        renderer.render(settings);
        return renderer.readGbuffer();
    };
    const engine::ImageF plain = albedo(scene);
    for (engine::Material& m : scene.materials) {
        m.baseColorTexture.uvLinear = glm::mat2(0.0f);
        m.baseColorTexture.uvOffset = glm::vec2(0.3f, 0.6f);
    }
    const engine::ImageF point = albedo(scene);
    float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f}, plainLo[3] = {1e9f, 1e9f, 1e9f}, plainHi[3] = {-1e9f, -1e9f, -1e9f};
    int covered = 0;
    for (int y = 0; y < point.height; ++y)
        for (int x = 0; x < point.width; ++x) {
            if (point.at(x, y, 11) == 0.0f) continue;
            ++covered;
            for (int c = 0; c < 3; ++c) {
                lo[c] = std::min(lo[c], point.at(x, y, 6 + c));
                hi[c] = std::max(hi[c], point.at(x, y, 6 + c));
                plainLo[c] = std::min(plainLo[c], plain.at(x, y, 6 + c));
                plainHi[c] = std::max(plainHi[c], plain.at(x, y, 6 + c));
            }
        }
    ASSERT_GT(covered, 100);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(lo[c], hi[c]) << "channel " << c << ": one sample point gives one albedo";
        EXPECT_GT(plainHi[c] - plainLo[c], 0.1f) << "channel " << c << ": the untransformed logo should vary";
    }
}

}  // namespace

namespace {

// Khronos's BoxVertexColors: COLOR_0 is the vertex position, so wherever the unit cube is seen the G-buffer's
// albedo (base colour 1 × the interpolated colour) equals the surface position (rendered white before).
TEST_F(SceneGLTest, KhronosBoxVertexColorsHasItsPositionsAsAlbedo) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::loadGltf(kScenes + "/BoxVertexColors/glTF-Embedded/BoxVertexColors.gltf"));
    renderer.render(slctest::smallSettings(glm::ivec2{48, 32}, 64, 256, 1024));
    const engine::ImageF g = renderer.readGbuffer();
    int covered = 0;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            if (g.at(x, y, 11) == 0.0f) continue;
            ++covered;
            // Base colour in RGBA16F (a 2^-11 relative step) against the position in RGBA32F; the position is
            // the pixel centre's, the colour interpolated at the same point: equal but for rounding.
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(g.at(x, y, 6 + c), g.at(x, y, c), 2e-3f) << x << "," << y << " " << c;
        }
    EXPECT_GT(covered, 100);
}

}  // namespace
