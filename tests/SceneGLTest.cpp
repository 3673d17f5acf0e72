// GL tests of glTF scenes as the engine draws them: the Cornell box shows colour bleeding; every test scene
// (tests/scenes) renders a finite, non-black image; vertex colours, one-sided materials (a generated quad and
// Khronos's Box), texture transforms and UV sets reach the G-buffer; Khronos's BoxVertexColors has its known
// albedo; generated tangents render like supplied ones.
#include "gl_test.h"
#include "small_settings.h"

#include "io/image_io.h"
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
    std::printf("floor: G/R near the green wall %.3f x the middle's, R/G near the red wall %.3f x\n", greenRatio,
                redRatio);
    EXPECT_GE(greenRatio, 1.05);
    EXPECT_GE(redRatio, 1.05);
}

TEST_F(SceneGLTest, TestScenesRenderFiniteNonBlackImages) {
    for (const char* file :
         {"/CornellBox/cornellBox.gltf", "/DamagedHelmet/DamagedHelmet.gltf", "/BoxTextured/BoxTextured.gltf",
          "/Box/glTF-Embedded/Box.gltf", "/BoxVertexColors/glTF-Embedded/BoxVertexColors.gltf",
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
                ASSERT_NEAR(coloured.at(x, y, 6 + c), expected, 1e-3f * std::max(expected, 1e-3f) + 1e-4f)
                    << x << "," << y << " " << c;
            }
            ++compared;
        }
    EXPECT_GT(compared, plain.width * plain.height / 4);
}

}  // namespace

namespace {

// The pixels of a frame of `scene` that hold a surface (the G-buffer's mask).
int coveredPixels(engine::Renderer& renderer, const engine::Scene& scene, const engine::RenderSettings& settings) {
    renderer.setScene(scene);
    renderer.render(settings);
    const engine::ImageF g = renderer.readGbuffer();
    const int mask = engine::channelIndex(g, "mask");
    int covered = 0;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) covered += g.at(x, y, mask) != 0.0f ? 1 : 0;
    return covered;
}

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
        return coveredPixels(renderer, scene, settings);
    };
    const int front = coverage(false, 1.0f);
    EXPECT_GT(front, 32 * 24 / 10) << "the one-sided quad is not drawn from the front";
    EXPECT_EQ(coverage(false, -1.0f), 0) << "the one-sided quad is drawn from behind";
    EXPECT_EQ(coverage(true, 1.0f), front);
    EXPECT_EQ(coverage(true, -1.0f), front) << "the double-sided quad is not drawn from behind";
}

// Conformance: Khronos's Box (CC BY 4.0) has a one-sided material (glTF's default), so from inside the
// cube, where every face turns its back, nothing is drawn; from outside it is; with doubleSided it is drawn
// from inside too.
TEST_F(SceneGLTest, KhronosBoxIsOneSided) {
    engine::Scene scene = engine::loadGltf(kScenes + "/Box/glTF-Embedded/Box.gltf");
    ASSERT_FALSE(scene.materials.empty());
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    const engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{32, 24}, 32, 64, 256);
    auto coverage = [&](bool doubleSided, glm::vec3 eye) {
        for (engine::Material& m : scene.materials) m.doubleSided = doubleSided;
        scene.camera.position = eye;
        scene.camera.target = eye + glm::vec3(0.0f, 0.0f, -1.0f);
        scene.camera.znear = 0.01f;
        return coveredPixels(renderer, scene, settings);
    };
    const glm::vec3 inside(0.0f), outside(0.0f, 0.0f, 3.0f);
    EXPECT_FALSE(scene.materials[0].doubleSided) << "Box's material is glTF's default, one-sided";
    EXPECT_GT(coverage(false, outside), 32 * 24 / 20) << "the box is not drawn from outside";
    EXPECT_EQ(coverage(false, inside), 0) << "the one-sided box is drawn from inside";
    EXPECT_EQ(coverage(true, inside), 32 * 24) << "the double-sided box does not fill the view from inside";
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
    float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f}, plainLo[3] = {1e9f, 1e9f, 1e9f},
          plainHi[3] = {-1e9f, -1e9f, -1e9f};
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

// A texture on TEXCOORD_1 is sampled there (it was sampled at TEXCOORD_0): with every vertex's second set at
// one point, BoxTextured's logo gives one albedo.
TEST_F(SceneGLTest, ATextureOnTexcoordOneIsSampledThere) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    const engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{48, 32}, 64, 256, 1024);
    engine::Scene scene = engine::loadGltf(kScenes + "/BoxTextured/BoxTextured.gltf");
    for (engine::Mesh& m : scene.meshes)
        for (engine::Vertex& v : m.vertices) v.uv1 = glm::vec2(0.3f, 0.6f);
    auto albedoRange = [&](const engine::Scene& s) {
        renderer.setScene(s);
        renderer.render(settings);
        const engine::ImageF g = renderer.readGbuffer();
        float lo = 1e9f, hi = -1e9f;
        int covered = 0;
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) {
                if (g.at(x, y, 11) == 0.0f) continue;
                ++covered;
                lo = std::min(lo, g.at(x, y, 6));
                hi = std::max(hi, g.at(x, y, 6));
            }
        EXPECT_GT(covered, 100);
        return hi - lo;
    };
    EXPECT_GT(albedoRange(scene), 0.1f) << "on TEXCOORD_0 the logo varies";
    for (engine::Material& m : scene.materials) m.baseColorTexture.texCoord = 1;
    EXPECT_EQ(albedoRange(scene), 0.0f) << "on TEXCOORD_1 every pixel samples one point";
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
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(g.at(x, y, 6 + c), g.at(x, y, c), 2e-3f) << x << "," << y << " " << c;
        }
    EXPECT_GT(covered, 100);
}

}  // namespace

namespace {

// The rendered form of the tangent pair (NormalTangentMirrorTest against a copy without TANGENT, whose
// files cannot be brought here): three quads facing the camera, their UVs upright, mirrored in u and turned a
// quarter, under one normal map tilted towards +x and up the image. With the tangents glTF defines
// (t = ∂P/∂u, bitangent = −∂P/∂v, the image's v running down) supplied, and then generated by the loader's
// generateTangents, the G-buffer normals agree to the half-float rounding and the image within 1 %: the
// old generator's bitangent sign tilted the normals the other way (34 % on NormalTangentMirrorTest).
TEST_F(SceneGLTest, GeneratedTangentsRenderLikeSuppliedOnes) {
    engine::Scene scene = engine::makeBuiltinScene("diffuse");
    const glm::vec3 tilt = glm::normalize(glm::vec3(0.3f, 0.4f, 0.866f));  // tangent space: +x right, +y up the image
    engine::Texture normalMap;
    normalMap.width = normalMap.height = 4;
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 4; ++c)
            normalMap.rgba.push_back(c == 3 ? 255 : (unsigned char)std::lround((tilt[c] * 0.5f + 0.5f) * 255.0f));
    scene.textures.push_back(normalMap);
    engine::Material bumpy;
    bumpy.baseColor = glm::vec3(0.8f);
    bumpy.normalTexture.texture = int(scene.textures.size()) - 1;
    scene.materials.push_back(bumpy);
    const int material = int(scene.materials.size()) - 1;
    // In front of the default camera of `diffuse`, facing it: one upright, one mirrored in u, one turned.
    const engine::Camera& camera = scene.camera;
    const glm::vec3 forward = glm::normalize(camera.target - camera.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up)), up = glm::cross(right, forward);
    const glm::vec3 centre = camera.position + forward * 1.5f;
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 corner = centre + right * (0.45f * float(k - 1) - 0.2f) - up * 0.2f;
        engine::Mesh quad = engine::makeQuad(corner, right * 0.4f, up * 0.4f, material);
        for (engine::Vertex& v : quad.vertices) {
            const glm::vec2 uv = v.uv;
            // v runs down the image: the quad's top (along +up) is v = 0.
            v.uv = k == 0   ? glm::vec2(uv.x, 1.0f - uv.y)
                   : k == 1 ? glm::vec2(1.0f - uv.x, 1.0f - uv.y)
                            : glm::vec2(uv.y, uv.x);
            const glm::vec3 dPdu = k == 0 ? right : k == 1 ? -right : up;
            const glm::vec3 dPdv = k == 2 ? right : -up;
            const float w = glm::dot(glm::cross(v.normal, dPdu), -dPdv) > 0.0f ? 1.0f : -1.0f;
            v.tangent = glm::vec4(dPdu, w);
        }
        scene.meshes.push_back(quad);
    }
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    const engine::RenderSettings settings = slctest::smallSettings(glm::ivec2{96, 64}, 256, 256, 1024);
    auto render = [&](const engine::Scene& s) {
        renderer.setScene(s);
        renderer.render(settings);
        return std::make_pair(renderer.readGbuffer(), renderer.readRadiance());
    };
    const auto supplied = render(scene);
    for (std::size_t m = scene.meshes.size() - 3; m < scene.meshes.size(); ++m) {
        for (engine::Vertex& v : scene.meshes[m].vertices) v.tangent = glm::vec4(0.0f);
        engine::generateTangents(scene.meshes[m]);
    }
    const auto generated = render(scene);
    double normalDiff = 0.0, imageDiff = 0.0, imageSum = 0.0;
    int bumpyPixels = 0;
    const engine::ImageF& g = supplied.first;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            if (g.at(x, y, 11) == 0.0f) continue;
            // The quads' pixels: their normal leans off the flat quad's, which faces the camera.
            const glm::vec3 n(g.at(x, y, 3), g.at(x, y, 4), g.at(x, y, 5));
            if (std::abs(glm::dot(n, -forward)) > 0.99f) continue;
            ++bumpyPixels;
            for (int c = 0; c < 3; ++c)
                normalDiff = std::max(normalDiff, double(std::abs(generated.first.at(x, y, 3 + c) - n[c])));
        }
    for (std::size_t i = 0; i < supplied.second.pixels.size(); ++i) {
        imageDiff += std::abs(generated.second.pixels[i] - supplied.second.pixels[i]);
        imageSum += std::abs(supplied.second.pixels[i]);
    }
    EXPECT_GT(bumpyPixels, 300) << "the quads are not in view";
    EXPECT_LT(normalDiff, 2e-3) << "RGBA16F normals: about 2^-11 of rounding";
    EXPECT_LT(imageDiff / imageSum, 0.01);
}

}  // namespace
