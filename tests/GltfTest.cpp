// CPU tests of the glTF loader (no GL): the real scenes in tests/scenes load with the right counts and
// bounds, and a suite of broken files each fails with a clear message that names the file, without a crash.
// Hostile files: sizes that wrap around, attributes shorter than POSITION, uris that leave the scene's
// folder, node graphs that are not trees, physical values that overflow float, bogus sampler enums and
// oversized images each fail with the element named.
// CI also runs this suite under AddressSanitizer and UndefinedBehaviorSanitizer (.ci/run).
#include "io/image_io.h"
#include "scene/gltf_document.h"
#include "scene/scene.h"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <sys/stat.h>
#include <utility>

namespace {

namespace fs = std::filesystem;

const fs::path kScenes = SLC_TEST_SCENES;

std::string slurp(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::stringstream s;
    s << file.rdbuf();
    return s.str();
}

void spit(const fs::path& path, const std::string& text) {
    std::ofstream file(path, std::ios::binary);
    file << text;
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "slc_gltf_test" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void expectBounds(const engine::Scene& s, glm::vec3 lo, glm::vec3 hi, float tolerance) {
    const engine::Bounds b = s.bounds();
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(b.min[i], lo[i], tolerance) << "min " << i;
        EXPECT_NEAR(b.max[i], hi[i], tolerance) << "max " << i;
    }
}

TEST(GltfTest, CornellBox) {
    const engine::Scene s = engine::loadGltf((kScenes / "CornellBox/cornellBox.gltf").string());
    EXPECT_EQ(s.meshes.size(), 10u);       // 9 meshes on 10 mesh nodes, one primitive each
    EXPECT_EQ(s.triangleCount(), 16732u);  // instanced triangles (tests/scenes/README.md)
    EXPECT_EQ(s.materials.size(), 9u);
    EXPECT_EQ(s.textures.size(), 0u);
    expectBounds(s, glm::vec3(-5.0f), glm::vec3(5.0f), 0.11f);  // 0.1-thick slabs around [-5, 5]³
    // glTF defaults: the green wall is metallic 1 (metallicFactor absent), the mirror sphere roughness 0.
    EXPECT_EQ(s.materials[2].metallic, 1.0f);
    EXPECT_EQ(s.materials[8].roughness, 0.0f);
    EXPECT_EQ(s.materials[7].alphaMode, engine::AlphaMode::Blend);
    // The emissive slab stands in for the missing punctual light, facing down from under the ceiling.
    EXPECT_EQ(s.light.type, engine::LightKind::Spot);
    EXPECT_NEAR(s.light.direction.y, -1.0f, 1e-3f);
    EXPECT_GT(s.light.position.y, 4.0f);
    EXPECT_LT(s.light.position.y, 4.7f);
    int emitters = 0;
    for (const engine::Mesh& m : s.meshes) emitters += m.castsShadow ? 0 : 1;
    EXPECT_EQ(emitters, 1);
    // The file's camera at (0, 0, 19.99) looking down −z.
    EXPECT_NEAR(s.camera.position.z, 19.99f, 0.01f);
    EXPECT_NEAR(s.camera.yfov, 0.7175f, 1e-3f);
}

TEST(GltfTest, DamagedHelmet) {
    const engine::Scene s = engine::loadGltf((kScenes / "DamagedHelmet/DamagedHelmet.gltf").string());
    EXPECT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.triangleCount(), 15452u);
    EXPECT_EQ(s.materials.size(), 1u);
    // Base colour, metallic-roughness, normal and emissive (the occlusion map is not used, so not loaded).
    EXPECT_EQ(s.textures.size(), 4u);
    for (const engine::Texture& t : s.textures) {
        EXPECT_EQ(t.width, 2048);
        EXPECT_EQ(t.height, 2048);
    }
    EXPECT_TRUE(s.textures[std::size_t(s.materials[0].baseColorTexture.texture)].srgb);
    EXPECT_FALSE(s.textures[std::size_t(s.materials[0].normalTexture.texture)].srgb);
    // No TANGENT: generated, unit and orthogonal to the normal.
    for (std::size_t i = 0; i < s.meshes[0].vertices.size(); i += 97) {
        const engine::Vertex& v = s.meshes[0].vertices[i];
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-3f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-3f);
    }
    expectBounds(s, {-0.95f, -0.90f, -1.19f}, {0.94f, 0.90f, 0.81f}, 0.02f);  // after the node's +90° about x
}

TEST(GltfTest, BoxTexturedSampler) {
    const engine::Scene s = engine::loadGltf((kScenes / "BoxTextured/BoxTextured.gltf").string());
    EXPECT_EQ(s.triangleCount(), 12u);
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].wrapS, 33648);     // MIRRORED_REPEAT
    EXPECT_EQ(s.textures[0].wrapT, 33071);     // CLAMP_TO_EDGE
    EXPECT_EQ(s.textures[0].minFilter, 9986);  // NEAREST_MIPMAP_LINEAR
    EXPECT_EQ(s.textures[0].width, 211);
    expectBounds(s, glm::vec3(-0.5f), glm::vec3(0.5f), 1e-4f);
}

TEST(GltfTest, BoxWithDataUri) {
    const engine::Scene s = engine::loadGltf((kScenes / "Box/glTF-Embedded/Box.gltf").string());
    EXPECT_EQ(s.triangleCount(), 12u);
    EXPECT_EQ(s.materials.size(), 1u);
    EXPECT_NEAR(s.materials[0].baseColor.x, 0.8f, 1e-6f);
    expectBounds(s, glm::vec3(-0.5f), glm::vec3(0.5f), 1e-4f);
}

// Loading must throw std::runtime_error whose message names the file and contains `element`.
void expectFailure(const fs::path& path, const std::string& element) {
    try {
        engine::loadGltf(path.string());
        ADD_FAILURE() << path << " loaded";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.string()), std::string::npos) << what;
        EXPECT_NE(what.find(element), std::string::npos) << "expected '" << element << "' in: " << what;
    }
}

// A copy of BoxTextured (external .bin and .png) whose JSON `edit` may change.
fs::path boxTextured(const std::string& name, const std::function<void(nlohmann::json&)>& edit, bool bin = true,
                     bool png = true) {
    const fs::path dir = scratch(name);
    nlohmann::json j = nlohmann::json::parse(slurp(kScenes / "BoxTextured/BoxTextured.gltf"));
    edit(j);
    spit(dir / "BoxTextured.gltf", j.dump());
    if (bin) fs::copy_file(kScenes / "BoxTextured/BoxTextured0.bin", dir / "BoxTextured0.bin");
    if (png) fs::copy_file(kScenes / "BoxTextured/CesiumLogoFlat.png", dir / "CesiumLogoFlat.png");
    return dir / "BoxTextured.gltf";
}

TEST(GltfTest, TruncatedJson) {
    const fs::path dir = scratch("truncated");
    const std::string text = slurp(kScenes / "Box/glTF-Embedded/Box.gltf");
    spit(dir / "Box.gltf", text.substr(0, text.size() / 2));
    expectFailure(dir / "Box.gltf", "not valid JSON");
}

TEST(GltfTest, WrongByteLength) {
    expectFailure(boxTextured("bytelength", [](nlohmann::json& j) { j["buffers"][0]["byteLength"] = 100000; }),
                  "File size mismatch");
}

TEST(GltfTest, MissingBin) {
    expectFailure(boxTextured(
                      "nobin", [](nlohmann::json&) {}, false, true),
                  "BoxTextured0.bin");
}

// A missing image said only "has no pixels": it names the uri and says it was not found.
TEST(GltfTest, MissingImage) {
    expectFailure(boxTextured(
                      "noimage", [](nlohmann::json&) {}, true, false),
                  "image 0 ('CesiumLogoFlat.png'): its file was not found");
}

TEST(GltfTest, IndicesOutOfRange) {
    // Four vertices left: the indices (up to 23) point past them.
    expectFailure(boxTextured("indices",
                              [](nlohmann::json& j) {
                                  const int position = j["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
                                  j["accessors"][std::size_t(position)]["count"] = 4;
                                  j["accessors"][std::size_t(position)].erase("min");
                                  j["accessors"][std::size_t(position)].erase("max");
                              }),
                  "out of range");
}

TEST(GltfTest, AccessorPastItsBufferView) {
    expectFailure(boxTextured("accessor",
                              [](nlohmann::json& j) {
                                  const int normal = j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"];
                                  j["accessors"][std::size_t(normal)]["byteOffset"] = 4000;
                              }),
                  "accessor");
}

TEST(GltfTest, NanPositions) {
    const fs::path path = boxTextured("nan", [](nlohmann::json&) {});
    const nlohmann::json j = nlohmann::json::parse(slurp(path));
    const int position = j["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    const auto& accessor = j["accessors"][std::size_t(position)];
    const auto& view = j["bufferViews"][accessor["bufferView"].get<std::size_t>()];
    const std::size_t offset = view.value("byteOffset", 0u) + accessor.value("byteOffset", 0u);
    std::string bin = slurp(path.parent_path() / "BoxTextured0.bin");
    const float nan = std::nanf("");
    std::memcpy(&bin[offset + 4], &nan, 4);
    spit(path.parent_path() / "BoxTextured0.bin", bin);
    expectFailure(path, "NaN");
}

TEST(GltfTest, UnsupportedRequiredExtension) {
    expectFailure(boxTextured("extension",
                              [](nlohmann::json& j) {
                                  j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
                                  j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
                              }),
                  "KHR_draco_mesh_compression");
}

TEST(GltfTest, MissingFile) { expectFailure(scratch("missing") / "none.gltf", "cannot open: No such file"); }

}  // namespace

namespace {

std::string base64(const std::string& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v =
            (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
        out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], table[v & 63]};
    }
    if (i + 1 == bytes.size()) {
        const unsigned v = (unsigned char)bytes[i] << 16;
        out += {table[v >> 18], table[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == bytes.size()) {
        const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
        out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
    }
    return out;
}

template <class T> void append(std::string& bytes, std::initializer_list<T> values) {
    for (T v : values) bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    while (bytes.size() % 4) bytes.push_back('\0');
}

// A glTF of one node with one mesh of one primitive over one embedded buffer (`bin`, as a data uri).
nlohmann::json oneMeshGltf(const std::string& bin, nlohmann::json bufferViews, nlohmann::json accessors,
                           nlohmann::json primitive) {
    return {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"buffers", {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}}},
            {"bufferViews", std::move(bufferViews)},
            {"accessors", std::move(accessors)},
            {"meshes", {{{"primitives", {std::move(primitive)}}}}}};
}

// A quad as a triangle strip with UNSIGNED_BYTE indices and normalized UNSIGNED_SHORT texture coordinates
// (glTF allows normalized integer TEXCOORD_0), and as a fan with UNSIGNED_SHORT indices, under a node
// scaled by 2 and translated; no NORMAL, no material.
TEST(GltfTest, ComponentTypesStripsAndFans) {
    std::string bin;
    append<float>(bin, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});              // 0: positions, 48 B
    append<std::uint16_t>(bin, {0, 0, 65535, 0, 0, 65535, 65535, 65535});  // 48: uv, 16 B
    append<std::uint8_t>(bin, {0, 1, 2, 3});                               // 64: strip indices
    append<std::uint16_t>(bin, {0, 1, 3, 2});                              // 68: fan indices
    nlohmann::json j = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}, {"scale", {2, 2, 2}}, {"translation", {1, 0, 0}}}}},
        {"buffers", {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
          {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 16}},
          {{"buffer", 0}, {"byteOffset", 64}, {"byteLength", 4}},
          {{"buffer", 0}, {"byteOffset", 68}, {"byteLength", 8}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", 4},
           {"type", "VEC3"},
           {"min", {0, 0, 0}},
           {"max", {1, 1, 0}}},
          {{"bufferView", 1}, {"componentType", 5123}, {"normalized", true}, {"count", 4}, {"type", "VEC2"}},
          {{"bufferView", 2}, {"componentType", 5121}, {"count", 4}, {"type", "SCALAR"}},
          {{"bufferView", 3}, {"componentType", 5123}, {"count", 4}, {"type", "SCALAR"}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"indices", 2}, {"mode", 5}},
             {{"attributes", {{"POSITION", 0}}}, {"indices", 3}, {"mode", 6}}}}}}},
    };
    const fs::path dir = scratch("types");
    spit(dir / "quad.gltf", j.dump());
    const engine::Scene s = engine::loadGltf((dir / "quad.gltf").string());
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[0].indices.size(), 6u);  // a 4-index strip is 2 triangles
    EXPECT_EQ(s.meshes[1].indices.size(), 6u);  // so is a 4-index fan
    EXPECT_EQ(s.materials.size(), 1u);          // glTF's default material, added for primitives without one
    expectBounds(s, {1, 0, 0}, {3, 2, 0}, 1e-6f);
    // The UVs equal the untransformed positions here, so normalized 65535 must read as exactly 1.
    for (const engine::Vertex& v : s.meshes[0].vertices) {
        EXPECT_FLOAT_EQ(v.uv.x, (v.position.x - 1.0f) / 2.0f);
        EXPECT_FLOAT_EQ(v.uv.y, v.position.y / 2.0f);
    }
    // Without NORMAL: flat normals, ±z for this quad, all the same way within a primitive.
    for (const engine::Vertex& v : s.meshes[0].vertices) EXPECT_NEAR(std::abs(v.normal.z), 1.0f, 1e-6f);
}

// The binary container: BoxTextured's JSON and buffer packed into one .glb beside its image.
// A GLB of `json` and `bin` (padded as the spec says), with `version` in its header and an `extra` chunk of
// an unknown type between the two when it is not empty.
std::string makeGlb(std::string json, std::string bin, std::uint32_t version = 2, std::string extra = "") {
    while (json.size() % 4) json.push_back(' ');
    while (bin.size() % 4) bin.push_back('\0');
    while (extra.size() % 4) extra.push_back('\0');
    std::string glb;
    auto u32 = [&](std::uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
    u32(0x46546C67);  // "glTF"
    u32(version);
    u32(std::uint32_t(12 + 8 + json.size() + (extra.empty() ? 0 : 8 + extra.size()) + 8 + bin.size()));
    u32(std::uint32_t(json.size()));
    u32(0x4E4F534A);  // JSON
    glb += json;
    if (!extra.empty()) {
        u32(std::uint32_t(extra.size()));
        u32(0x54584554);  // "TEXT": no chunk type of glTF 2.0
        glb += extra;
    }
    u32(std::uint32_t(bin.size()));
    u32(0x004E4942);  // BIN
    glb += bin;
    return glb;
}

// BoxTextured as a GLB (its PNG beside it) in `dir`, written as `name`.
fs::path boxGlb(const fs::path& dir, const std::string& name, std::uint32_t version = 2,
                const std::string& extra = "") {
    nlohmann::json j = nlohmann::json::parse(slurp(kScenes / "BoxTextured/BoxTextured.gltf"));
    j["buffers"][0].erase("uri");
    fs::copy_file(kScenes / "BoxTextured/CesiumLogoFlat.png", dir / "CesiumLogoFlat.png",
                  fs::copy_options::overwrite_existing);
    spit(dir / name, makeGlb(j.dump(), slurp(kScenes / "BoxTextured/BoxTextured0.bin"), version, extra));
    return dir / name;
}

TEST(GltfTest, BinaryGlb) {
    const engine::Scene s = engine::loadScene(boxGlb(scratch("glb"), "box.glb").string());
    EXPECT_EQ(s.triangleCount(), 12u);
    EXPECT_EQ(s.textures.size(), 1u);
    expectBounds(s, glm::vec3(-0.5f), glm::vec3(0.5f), 1e-4f);
}

// ---- hostile files ----

// count × components wrapped around 2^64 and passed the old end check, then wrote out of bounds. Such a
// count is now refused before parsing (not a size below 2^53); a large count below it meets the limit.
TEST(GltfTest, AccessorCountThatWrapsAroundIsRefused) {
    for (const auto& [count, expected] :
         {std::pair<std::uint64_t, const char*>{6148914691236517206ull, ".count: "},  // 3 × count = 2^64 + 2
          std::pair<std::uint64_t, const char*>{1ull << 40, "limit"}})
        expectFailure(boxTextured("wrap",
                                  [&, count = count](nlohmann::json& j) {
                                      const int normal = j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"];
                                      j["accessors"][std::size_t(normal)]["count"] = count;
                                  }),
                      expected);
}

// A byteOffset near 2^64 wrapped offset + length around (the old check passed and read far outside the
// buffer). Refused before parsing now; a byteOffset below 2^53 runs past the buffer view.
TEST(GltfTest, ByteOffsetThatWrapsAroundIsRefused) {
    for (const auto& [offset, expected] :
         {std::pair<std::uint64_t, const char*>{18446744073709551416ull, ".byteOffset: "},  // 2^64 − 200
          std::pair<std::uint64_t, const char*>{1ull << 52, "run past"}})
        expectFailure(boxTextured("offset",
                                  [&, offset = offset](nlohmann::json& j) {
                                      const int normal = j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"];
                                      j["accessors"][std::size_t(normal)]["byteOffset"] = offset;
                                  }),
                      expected);
}

// A NORMAL accessor shorter than POSITION was read past its vector.
TEST(GltfTest, AttributeShorterThanPositionIsRefused) {
    expectFailure(boxTextured("short",
                              [](nlohmann::json& j) {
                                  const int normal = j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"];
                                  j["accessors"][std::size_t(normal)]["count"] = 3;
                              }),
                  "NORMAL (accessor");
}

// Buffer uris that leave the scene's folder, plainly or percent-encoded, are refused unless allowed.
TEST(GltfTest, UrisOutsideTheScenesFolderAreRefused) {
    for (const char* uri : {"../outside/BoxTextured0.bin", "..%2Foutside%2FBoxTextured0.bin"}) {
        const fs::path path = boxTextured(
            std::string("confined") + (uri[2] == '%' ? "_encoded" : ""),
            [&](nlohmann::json& j) { j["buffers"][0]["uri"] = uri; }, false, true);
        const fs::path outside = path.parent_path().parent_path() / "outside";
        fs::create_directories(outside);
        fs::copy_file(kScenes / "BoxTextured/BoxTextured0.bin", outside / "BoxTextured0.bin",
                      fs::copy_options::overwrite_existing);
        expectFailure(path, "outside the scene's folder");
        engine::GltfOptions allow;
        allow.allowOutsideAssets = true;
        EXPECT_EQ(engine::loadGltf(path.string(), allow).triangleCount(), 12u) << uri;
    }
}

// A node listed twice as a child (a DAG) expanded into millions of instances from a 2 KB file.
TEST(GltfTest, NodeWithTwoParentsIsRefused) {
    expectFailure(boxTextured("dag",
                              [](nlohmann::json& j) {
                                  nlohmann::json nodes = nlohmann::json::array();
                                  nodes.push_back({{"children", {1, 1}}});
                                  nodes.push_back({{"mesh", 0}});
                                  j["nodes"] = nodes;
                                  j["scenes"][0]["nodes"] = {0};
                              }),
                  "two parents");
    expectFailure(boxTextured("root",
                              [](nlohmann::json& j) {
                                  nlohmann::json nodes = nlohmann::json::array();
                                  nodes.push_back({{"children", {1}}});
                                  nodes.push_back({{"mesh", 0}});
                                  j["nodes"] = nodes;
                                  j["scenes"][0]["nodes"] = {0, 1};
                              }),
                  "as a root");
}

// Factors that overflow float (or are negative) gave Inf, NaN or negative radiance.
TEST(GltfTest, PhysicalValuesMustBeFiniteAndNonNegative) {
    expectFailure(boxTextured("basecolor",
                              [](nlohmann::json& j) {
                                  j["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1e39, 1, 1, 1};
                              }),
                  "baseColorFactor[0]");
    expectFailure(boxTextured("negative",
                              [](nlohmann::json& j) {
                                  j["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {0.5, -0.1, 1, 1};
                              }),
                  "baseColorFactor[1]");
    expectFailure(
        boxTextured("emissive",
                    [](nlohmann::json& j) {
                        j["materials"][0]["emissiveFactor"] = {1, 1, 1};
                        j["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = 1e31;
                    }),
        "emissiveStrength");
    auto withLight = [](double intensity, std::vector<double> color) {
        return [=](nlohmann::json& j) {
            j["extensionsUsed"] = {"KHR_lights_punctual"};
            j["extensions"]["KHR_lights_punctual"]["lights"] = {
                {{"type", "point"}, {"intensity", intensity}, {"color", color}}};
            j["nodes"].push_back(
                {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 3, 0}}});
            j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
        };
    };
    expectFailure(boxTextured("intensity", withLight(1e39, {1, 1, 1})), "intensity");
    expectFailure(boxTextured("negative_light", withLight(-5, {1, 1, 1})), "intensity");
    expectFailure(boxTextured("product", withLight(1e20, {1e20, 1, 1})), "color[0] × intensity");
    // The documented cap itself is accepted.
    EXPECT_NO_THROW(engine::loadGltf(boxTextured("cap", withLight(engine::kMaxPhysicalValue, {1, 1, 1})).string()));
}

// A bogus sampler enum surfaced only as a GL error after rendering; an image past GL's guaranteed size too.
TEST(GltfTest, SamplersAndImageSizesAreCheckedAtLoad) {
    expectFailure(boxTextured("sampler", [](nlohmann::json& j) { j["samplers"][0]["wrapS"] = 12345; }), "wrapS 12345");
    const fs::path path = boxTextured(
        "bigimage", [](nlohmann::json&) {}, true, false);
    engine::writePng((path.parent_path() / "CesiumLogoFlat.png").string(), engine::kMaxTextureSize + 1, 1,
                     std::vector<unsigned char>(std::size_t(engine::kMaxTextureSize + 1) * 4, 128));
    // Refused from the header, before stb_image decodes (and allocates) it.
    expectFailure(path, "declares 16385x1 texels, larger than 16384 texels per side (refused before decoding)");
}

// Found by the fuzzer: an emissive mesh scaled to 1e19 (area 1e38) gave its stand-in light a power past
// int's range, converted to int for the log (undefined behaviour), and an intensity past the physical cap.
TEST(GltfTest, StandInLightOfAHugeEmitterIsRefused) {
    expectFailure(boxTextured("huge_emitter",
                              [](nlohmann::json& j) {
                                  j["materials"][0]["emissiveFactor"] = {1, 1, 1};
                                  j["nodes"] = nlohmann::json::array({{{"mesh", 0}, {"scale", {1e19, 1e19, 1e19}}}});
                                  j["scenes"][0]["nodes"] = {0};
                              }),
                  "stand-in light");
    // A large but physical one loads, with its power in the log.
    const engine::Scene s =
        engine::loadGltf(boxTextured("big_emitter", [](nlohmann::json& j) {
                             j["materials"][0]["emissiveFactor"] = {1, 1, 1};
                             j["nodes"] = nlohmann::json::array({{{"mesh", 0}, {"scale", {1e6, 1e6, 1e6}}}});
                             j["scenes"][0]["nodes"] = {0};
                         }).string());
    EXPECT_EQ(s.light.type, engine::LightKind::Spot);
    EXPECT_TRUE(std::isfinite(s.light.intensity));
}

}  // namespace

// Generated tangents follow glTF's handedness: on a quad facing +z with an upright image (u along +x,
// v running down the image, so along −y), the bitangent cross(n, t)·w must point up the image, +y: t = +x,
// w = +1; mirrored in u (u along −x), t = −x and w = −1. Before the fix both signs were inverted, which
// flipped the green channel of every normal map without TANGENT (DamagedHelmet, Sponza).
TEST(GltfTest, GeneratedTangentsHaveGltfsHandedness) {
    for (bool mirrored : {false, true}) {
        std::string bin;
        append<float>(bin, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});  // 0: positions
        append<float>(bin, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});  // 48: normals
        const float u0 = mirrored ? 1.0f : 0.0f, u1 = 1.0f - u0;
        append<float>(bin, {u0, 1, u1, 1, u0, 0, u1, 0});  // 96: uv = (u(x), 1 − y)
        append<std::uint16_t>(bin, {0, 1, 2, 2, 1, 3});    // 128: indices
        nlohmann::json j = oneMeshGltf(
            bin,
            {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
             {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
             {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 32}},
             {{"buffer", 0}, {"byteOffset", 128}, {"byteLength", 12}}},
            {{{"bufferView", 0},
              {"componentType", 5126},
              {"count", 4},
              {"type", "VEC3"},
              {"min", {0, 0, 0}},
              {"max", {1, 1, 0}}},
             {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
             {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
             {{"bufferView", 3}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}},
            {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3}, {"material", 0}});
        j["images"] = {{{"uri", "CesiumLogoFlat.png"}}};
        j["textures"] = {{{"source", 0}}};
        j["materials"] = {{{"normalTexture", {{"index", 0}}}}};
        const fs::path dir = scratch(mirrored ? "tangents_mirrored" : "tangents");
        spit(dir / "quad.gltf", j.dump());
        fs::copy_file(kScenes / "BoxTextured/CesiumLogoFlat.png", dir / "CesiumLogoFlat.png",
                      fs::copy_options::overwrite_existing);
        const engine::Scene s = engine::loadGltf((dir / "quad.gltf").string());
        ASSERT_EQ(s.meshes.size(), 1u);
        for (const engine::Vertex& v : s.meshes[0].vertices) {
            EXPECT_NEAR(v.tangent.x, mirrored ? -1.0f : 1.0f, 1e-6f) << (mirrored ? "mirrored" : "upright");
            EXPECT_EQ(v.tangent.w, mirrored ? -1.0f : 1.0f) << (mirrored ? "mirrored" : "upright");
            const glm::vec3 bitangent = glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w;
            EXPECT_NEAR(bitangent.y, 1.0f, 1e-6f) << "the bitangent must point up the image";
        }
    }
}

// COLOR_0 is read as glTF stores it: a normalized UNSIGNED_BYTE VEC4 and a FLOAT VEC3 (alpha 1).
TEST(GltfTest, VertexColoursAreRead) {
    for (bool bytes : {true, false}) {
        std::string bin;
        append<float>(bin, {0, 0, 0, 1, 0, 0, 0, 1, 0});  // 0: positions, 36 B
        const std::size_t colours = bin.size();
        if (bytes) append<std::uint8_t>(bin, {255, 64, 128, 255, 255, 64, 128, 255, 255, 64, 128, 255});
        else
            append<float>(bin, {1.0f, 0.25f, 0.5f, 1.0f, 0.25f, 0.5f, 1.0f, 0.25f, 0.5f});
        nlohmann::json colourAccessor = {{"bufferView", 1}, {"count", 3}};
        if (bytes) colourAccessor.update({{"componentType", 5121}, {"normalized", true}, {"type", "VEC4"}});
        else
            colourAccessor.update({{"componentType", 5126}, {"type", "VEC3"}});
        const nlohmann::json j =
            oneMeshGltf(bin,
                        {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
                         {{"buffer", 0}, {"byteOffset", colours}, {"byteLength", bin.size() - colours}}},
                        {{{"bufferView", 0},
                          {"componentType", 5126},
                          {"count", 3},
                          {"type", "VEC3"},
                          {"min", {0, 0, 0}},
                          {"max", {1, 1, 0}}},
                         colourAccessor},
                        {{"attributes", {{"POSITION", 0}, {"COLOR_0", 1}}}});
        const fs::path dir = scratch(bytes ? "colours_bytes" : "colours_floats");
        spit(dir / "triangle.gltf", j.dump());
        const engine::Scene s = engine::loadGltf((dir / "triangle.gltf").string());
        ASSERT_EQ(s.meshes.size(), 1u);
        for (const engine::Vertex& v : s.meshes[0].vertices) {
            EXPECT_NEAR(v.color.r, 1.0f, 1e-6f);
            EXPECT_NEAR(v.color.g, bytes ? 64.0f / 255.0f : 0.25f, 1e-6f);
            EXPECT_NEAR(v.color.b, bytes ? 128.0f / 255.0f : 0.5f, 1e-6f);
            EXPECT_EQ(v.color.a, 1.0f);
        }
    }
}

// A Draco file: its accessors have no bufferView (the data is in the extension), which tinygltf's parser
// refuses first ("accessor[0] invalid bufferView" was all 15 Draco variants said): the error now names the
// required extension the loader lacks.
// The core checks looked into extension objects: EXT_meshopt_compression's "mode": "INDICES" failed as "not
// a size" before the required-extension check, and a file that only uses meshopt (with its fallback data)
// or EXT_structural_metadata ("componentType": "FLOAT32") was refused although valid without them.
TEST(GltfTest, ExtensionObjectsTheLoaderDoesNotReadAreNotCheckedAsCore) {
    auto meshopt = [](nlohmann::json& j) {
        j["extensionsUsed"] = {"EXT_meshopt_compression", "EXT_structural_metadata"};
        j["bufferViews"][0]["extensions"]["EXT_meshopt_compression"] = {
            {"buffer", 0}, {"byteLength", 12}, {"byteStride", 2}, {"count", 6}, {"mode", "INDICES"}};
        j["extensions"]["EXT_structural_metadata"]["schema"]["classes"]["c"]["properties"]["p"] = {
            {"type", "SCALAR"}, {"componentType", "FLOAT32"}};
    };
    const engine::Scene s = engine::loadGltf(boxTextured("meshopt_used", meshopt).string());
    EXPECT_FALSE(s.meshes.empty());
    expectFailure(boxTextured("meshopt_required",
                              [&](nlohmann::json& j) {
                                  meshopt(j);
                                  j["extensionsRequired"] = {"EXT_meshopt_compression"};
                              }),
                  "unsupported required extension 'EXT_meshopt_compression'");
    // An extension the loader reads is still checked like the core.
    expectFailure(
        boxTextured(
            "transform_checked",
            [](nlohmann::json& j) {
                j["extensionsUsed"] = {"KHR_texture_transform"};
                j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"] = {
                    {"texCoord", "one"}};
            }),
        "texCoord");
}

// tinygltf read every image's file, also those no texture uses (Sponza's 56 MB of DDS alternatives), and
// warned of each absent one: an image no texture's source names is never read.
TEST(GltfTest, ImagesNoTextureUsesAreNeverRead) {
    const fs::path path = boxTextured("unused_images", [](nlohmann::json& j) {
        j["images"].push_back({{"uri", "absent.dds"}, {"name", "alternative"}});
        j["images"].push_back({{"uri", "../../outside.png"}});  // outside the folder: refused if it were read
        j["extensionsUsed"] = {"MSFT_texture_dds"};
        j["textures"][0]["extensions"]["MSFT_texture_dds"] = {{"source", 1}};
    });
    const engine::Scene s = engine::loadGltf(path.string());
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_GT(s.textures[0].width, 1);  // the used image is decoded as before
    for (const std::string& line : s.log) {
        EXPECT_EQ(line.find("absent.dds"), std::string::npos) << line;
        EXPECT_EQ(line.find("outside"), std::string::npos) << line;
        EXPECT_EQ(line.find("alternative"), std::string::npos) << line;
    }
}

TEST(GltfTest, ADracoFileIsRefusedNamingTheExtension) {
    expectFailure(boxTextured("draco",
                              [](nlohmann::json& j) {
                                  j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
                                  j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
                                  j["accessors"][0].erase("bufferView");
                                  j["accessors"][0].erase("byteOffset");
                              }),
                  "unsupported required extension 'KHR_draco_mesh_compression'");
}

// A problem many elements share is one log line: Sponza's per-element warnings were about 100 lines. Twelve
// BLEND materials on twelve meshes give one line naming the first three and the count.
TEST(GltfTest, WarningsThatManyElementsShareAreOneLine) {
    constexpr int kCopies = 12;
    const fs::path path = boxTextured("grouped_warnings", [&](nlohmann::json& j) {
        const nlohmann::json material = j["materials"][0], mesh = j["meshes"][0];
        j["materials"] = nlohmann::json::array();
        j["meshes"] = nlohmann::json::array();
        nlohmann::json& roots = j["scenes"][0]["nodes"];
        for (int i = 0; i < kCopies; ++i) {
            nlohmann::json m = material;
            m["alphaMode"] = "BLEND";
            m["name"] = "glass " + std::to_string(i);
            j["materials"].push_back(m);
            nlohmann::json copy = mesh;
            copy["primitives"][0]["material"] = i;
            j["meshes"].push_back(copy);
            if (i > 0) {
                roots.push_back(j["nodes"].size());
                j["nodes"].push_back({{"mesh", i}, {"translation", {2.0 * i, 0, 0}}});
            }
        }
        // The original nodes keep mesh 0.
    });
    const engine::Scene s = engine::loadGltf(path.string());
    int lines = 0;
    std::string line;
    for (const std::string& l : s.log)
        if (l.find("alphaMode BLEND") != std::string::npos) {
            ++lines;
            line = l;
        }
    EXPECT_EQ(lines, 1) << "one line per problem";
    EXPECT_NE(line.find("and 9 more (12 in all)"), std::string::npos) << line;
    EXPECT_NE(line.find("glass 0"), std::string::npos) << line;
}

// ---- crafted files (issue 29's categories), and valid files that were refused ----

// JSON nested 20,000 levels deep in extras crashed the process (the parser recurses): refused before
// parsing, naming the limit; the fuzz corpus has the seed.
TEST(GltfTest, JsonNestedPastTheLimitIsRefusedBeforeParsing) {
    for (const char* where : {"extras", "extensions"}) {
        const fs::path path = boxTextured(std::string("deep_") + where, [&](nlohmann::json& j) {
            j[where] = {{"deep", 0}};
        });
        std::string text = slurp(path);
        const std::string marker = "\"deep\":0";
        const std::size_t at = text.find(marker);
        ASSERT_NE(at, std::string::npos);
        text.replace(at, marker.size(), "\"deep\":" + std::string(20000, '[') + std::string(20000, ']'));
        spit(path, text);
        expectFailure(path, "nested deeper than " + std::to_string(engine::kMaxJsonDepth));
    }
    EXPECT_EQ(engine::jsonNestingDepth(R"({"a": "[[[{{{", "b": [[1], {"c": "\"]"}]})", 100),
              3);  // strings do not count
}

// A FIFO given as the scene hung in open(); it is refused at once, as any file that is not regular (a
// folder named like a scene too).
TEST(GltfTest, AFifoAsTheSceneIsRefusedWithoutWaiting) {
    const fs::path fifo = scratch("fifo") / "scene.gltf";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    expectFailure(fifo, "not a regular file");
    const fs::path folder = scratch("folder_scene") / "scene.gltf";
    fs::create_directories(folder);
    expectFailure(folder, "is a folder, not a glTF file");
}

// Indices of 2^32 wrapped to element 0; other fields of the wrong type read as 0 or were accepted.
TEST(GltfTest, FieldsOfTheWrongTypeOrRangeAreRefusedNamingThem) {
    const std::pair<std::function<void(nlohmann::json&)>, const char*> cases[] = {
        {[](nlohmann::json& j) { j["nodes"][0]["mesh"] = 4294967296ull; }, "nodes[0].mesh: 4294967296 is not an index"},
        {[](nlohmann::json& j) { j["nodes"][0]["camera"] = 4294967296ull; }, "nodes[0].camera"},
        {[](nlohmann::json& j) {
             j["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 4294967296ull}}}};
         },
         "nodes[0].extensions.KHR_lights_punctual.light"},
        {[](nlohmann::json& j) { j["accessors"][0]["byteOffset"] = "12"; },
         "accessors[0].byteOffset: \"12\" is not a size"},
        {[](nlohmann::json& j) { j["materials"][0]["pbrMetallicRoughness"]["metallicFactor"] = "0.5"; },
         "metallicFactor: \"0.5\" is not a number"},
        {[](nlohmann::json& j) { j["materials"][0]["alphaMode"] = "BOGUS"; },
         "materials[0].alphaMode: \"BOGUS\" is not one of"},
        {[](nlohmann::json& j) {
             j["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "area"}}}}}}};
         },
         "extensions.KHR_lights_punctual.lights[0].type: \"area\""},
        {[](nlohmann::json& j) { j["asset"]["version"] = "3.0"; }, "asset.version: \"3.0\": only glTF 2.x"},
        {[](nlohmann::json& j) { j["asset"]["minVersion"] = "2.1"; }, "asset.minVersion: \"2.1\""},
        {[](nlohmann::json& j) {
             j["accessors"][0]["sparse"] = {{"count", 1},
                                            {"indices", {{"bufferView", 0}, {"componentType", 5126}}},
                                            {"values", {{"bufferView", 0}}}};
         },
         "accessors[0].sparse.indices.componentType: \"5126\""},
        {[](nlohmann::json& j) {
             j["accessors"][0]["sparse"] = {{"count", 1},
                                            {"indices", {{"bufferView", 0}, {"componentType", 5120}}},
                                            {"values", {{"bufferView", 0}}}};
         },
         "accessors[0].sparse.indices.componentType: \"5120\""},
        {[](nlohmann::json& j) {
             j["accessors"][0]["sparse"] = {
                 {"count", 1},
                 {"indices", {{"bufferView", 0}, {"componentType", 5123}, {"byteOffset", 9223372036854775808ull}}},
                 {"values", {{"bufferView", 0}}}};
         },
         "accessors[0].sparse.indices.byteOffset"},
    };
    int n = 0;
    for (const auto& [edit, expected] : cases)
        expectFailure(boxTextured("field_" + std::to_string(n++), edit), expected);
    const fs::path dir = scratch("glb_version");
    expectFailure(boxGlb(dir, "box.glb", 3), "GLB header: version 3");
}

// Valid files that were refused: a .bin longer than its byteLength (the spec allows it), a GLB with a chunk
// of an unknown type (the spec says skip it), an extension in capitals, and a scene reached through a symlink
// from another folder whose .bin sits beside the link.
TEST(GltfTest, ValidFilesThatWereRefusedLoad) {
    const fs::path longer = boxTextured("longer_bin", [](nlohmann::json&) {});
    {
        std::ofstream bin(longer.parent_path() / "BoxTextured0.bin", std::ios::binary | std::ios::app);
        bin << std::string(100, 'x');
    }
    EXPECT_EQ(engine::loadGltf(longer.string()).triangleCount(), 12u);

    const fs::path dir = scratch("glb_valid");
    EXPECT_EQ(engine::loadScene(boxGlb(dir, "unknown_chunk.glb", 2, "a chunk nobody knows").string()).triangleCount(),
              12u);
    EXPECT_EQ(engine::loadScene(boxGlb(dir, "capitals.Glb").string()).triangleCount(), 12u);

    const fs::path real = boxTextured("link_target", [](nlohmann::json&) {});
    const fs::path linkDir = scratch("link_folder");
    fs::create_symlink(real, linkDir / "BoxTextured.gltf");
    fs::copy_file(real.parent_path() / "BoxTextured0.bin", linkDir / "BoxTextured0.bin");
    fs::copy_file(real.parent_path() / "CesiumLogoFlat.png", linkDir / "CesiumLogoFlat.png");
    fs::remove(real.parent_path() / "BoxTextured0.bin");  // only the link's folder has the buffer
    EXPECT_EQ(engine::loadGltf((linkDir / "BoxTextured.gltf").string()).triangleCount(), 12u);
}

// Images are decoded only when a texture uses them, once, in the formats glTF allows, within a budget:
// 64 textures on one PNG took 13.8 GB, six entries on a 70-byte BMP declaring 16384² 7.2 GB, and an
// MSFT_texture_dds alternative beside the PNG was decoded (and failed) though nothing needed it.
TEST(GltfTest, ImagesAreDecodedOnceWhenUsedAndWithinTheBudget) {
    // A DDS alternative (not decodable here) and an image no texture uses: neither is decoded.
    const fs::path dds = boxTextured("dds_alternative", [](nlohmann::json& j) {
        j["extensionsUsed"] = {"MSFT_texture_dds"};
        j["images"].push_back({{"uri", "CesiumLogoFlat.dds"}});
        j["images"].push_back({{"uri", "unused.bmp"}});
        j["textures"][0]["extensions"]["MSFT_texture_dds"]["source"] = 1;
    });
    spit(dds.parent_path() / "CesiumLogoFlat.dds", "DDS |not a real DDS, and never decoded");
    spit(dds.parent_path() / "unused.bmp", "BM and never decoded");
    const engine::Scene withDds = engine::loadGltf(dds.string());
    EXPECT_EQ(withDds.textures.size(), 1u);

    // 64 textures on one image and one sampler: one decoded texture.
    const fs::path shared = boxTextured("shared_image", [](nlohmann::json& j) {
        const nlohmann::json texture = j["textures"][0];
        for (int i = 0; i < 63; ++i) j["textures"].push_back(texture);
        j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 63;
        j["materials"][0]["emissiveTexture"]["index"] = 17;
        j["materials"][0]["emissiveFactor"] = {1, 1, 1};
    });
    EXPECT_EQ(engine::loadGltf(shared.string()).textures.size(), 1u)
        << "one image, one sampler, sRGB both: one texture";

    // A BMP (glTF allows PNG and JPEG): refused by its bytes, whatever its name, before decoding.
    const fs::path bmp = boxTextured("bmp", [](nlohmann::json& j) { j["images"][0]["uri"] = "huge.png"; });
    std::string header = "BM";
    header.resize(54, '\0');
    const std::int32_t side = 16384;
    std::memcpy(&header[18], &side, 4);
    std::memcpy(&header[22], &side, 4);
    spit(bmp.parent_path() / "huge.png", header);
    expectFailure(bmp, "image 0 ('huge.png'): not a PNG or a JPEG");

    // A truncated PNG names its uri.
    const fs::path truncated = boxTextured("truncated_png", [](nlohmann::json&) {});
    const std::string png = slurp(kScenes / "BoxTextured/CesiumLogoFlat.png");
    spit(truncated.parent_path() / "CesiumLogoFlat.png", png.substr(0, png.size() / 2));
    expectFailure(truncated, "image 0 ('CesiumLogoFlat.png'): cannot decode");

    // The budget: refused naming the image, before it is decoded.
    engine::GltfOptions small;
    small.textureBytes = 1024;
    try {
        engine::loadGltf(boxTextured("budget", [](nlohmann::json&) {}).string(), small);
        ADD_FAILURE() << "a texture past the budget loaded";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("image 0 ('CesiumLogoFlat.png')"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("past the budget of 1024 bytes"), std::string::npos) << e.what();
    }
}

// EXT_mesh_gpu_instancing drew one cube of SimpleInstancing's 125. Here 125 instances of BoxTextured's cube
// on a 5 × 5 × 5 grid 2 apart, each turned a quarter about y and scaled by 1 (the identity rotation for the
// corner instance): 1,500 triangles, and the bounds of the grid.
TEST(GltfTest, GpuInstancingDrawsEveryInstance) {
    std::string bin;
    for (int i = 0; i < 125; ++i)
        append<float>(bin, {2.0f * float(i % 5), 2.0f * float(i / 5 % 5), 2.0f * float(i / 25)});
    const std::size_t rotations = bin.size();
    for (int i = 0; i < 125; ++i)
        append<float>(bin, i == 0 ? std::initializer_list<float>{0, 0, 0, 1}
                                  : std::initializer_list<float>{0, 0.70710678f, 0, 0.70710678f});
    const std::size_t scales = bin.size();
    for (int i = 0; i < 125; ++i) append<float>(bin, {1, 1, 1});
    const fs::path path = boxTextured("instancing", [&](nlohmann::json& j) {
        const std::size_t buffer = j["buffers"].size(), view = j["bufferViews"].size(),
                          accessor = j["accessors"].size();
        j["buffers"].push_back(
            {{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}});
        j["bufferViews"].push_back({{"buffer", buffer}, {"byteOffset", 0}, {"byteLength", rotations}});
        j["bufferViews"].push_back({{"buffer", buffer}, {"byteOffset", rotations}, {"byteLength", scales - rotations}});
        j["bufferViews"].push_back({{"buffer", buffer}, {"byteOffset", scales}, {"byteLength", bin.size() - scales}});
        j["accessors"].push_back({{"bufferView", view}, {"componentType", 5126}, {"count", 125}, {"type", "VEC3"}});
        j["accessors"].push_back({{"bufferView", view + 1}, {"componentType", 5126}, {"count", 125}, {"type", "VEC4"}});
        j["accessors"].push_back({{"bufferView", view + 2}, {"componentType", 5126}, {"count", 125}, {"type", "VEC3"}});
        j["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
        for (auto& node : j["nodes"])
            if (node.contains("mesh"))
                node["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {
                    {"TRANSLATION", accessor}, {"ROTATION", accessor + 1}, {"SCALE", accessor + 2}};
    });
    const engine::Scene s = engine::loadGltf(path.string());
    EXPECT_EQ(s.triangleCount(), 1500u);
    EXPECT_EQ(s.meshes.size(), 125u);
}

// KHR_mesh_quantization (gltfpack marks it required) was refused: positions as SHORT integers (a stride of 8
// keeps them 4-byte aligned), normals as normalized BYTE. It loads, and an extension the loader does not
// read is named once in the log.
TEST(GltfTest, QuantizedMeshesLoadAndIgnoredExtensionsAreNamedOnce) {
    std::string bin;
    append<std::int16_t>(bin, {0, 0, 0, 0});
    append<std::int16_t>(bin, {100, 0, 0, 0});
    append<std::int16_t>(bin, {0, 100, 0, 0});
    const std::size_t normals = bin.size();
    for (int i = 0; i < 3; ++i) append<std::int8_t>(bin, {0, 0, 127, 0});
    nlohmann::json j = oneMeshGltf(
        bin,
        {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", normals}, {"byteStride", 8}},
         {{"buffer", 0}, {"byteOffset", normals}, {"byteLength", bin.size() - normals}, {"byteStride", 4}}},
        {{{"bufferView", 0}, {"componentType", 5122}, {"count", 3}, {"type", "VEC3"}},
         {{"bufferView", 1}, {"componentType", 5120}, {"normalized", true}, {"count", 3}, {"type", "VEC3"}}},
        {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}});
    j["extensionsUsed"] = {"KHR_mesh_quantization", "KHR_materials_sheen", "KHR_materials_clearcoat"};
    j["extensionsRequired"] = {"KHR_mesh_quantization"};
    const fs::path path = scratch("quantized") / "q.gltf";
    spit(path, j.dump());
    const engine::Scene s = engine::loadGltf(path.string());
    EXPECT_EQ(s.triangleCount(), 1u);
    expectBounds(s, glm::vec3(0.0f), glm::vec3(100.0f, 100.0f, 0.0f), 1e-4f);
    int lines = 0;
    for (const std::string& l : s.log)
        if (l.find("KHR_materials_sheen") != std::string::npos) {
            ++lines;
            EXPECT_NE(l.find("KHR_materials_clearcoat"), std::string::npos) << l;
            EXPECT_EQ(l.find("KHR_mesh_quantization"), std::string::npos) << l;
        }
    EXPECT_EQ(lines, 1);
}

// KHR_texture_transform's matrix is translation × rotation × scale with rotation's columns (cos, −sin) and
// (sin, cos), as the sample models define it (TheTextureTransformTestModelsArrowsPointAtTheirCorrectMarkers):
// a quarter turn of a (2, 3) scale has columns (0, −2) and (3, 0). (The extension README's GLSL, which
// this test once encoded, turns the other way.)
TEST(GltfTest, TextureTransformsAreReadAsTheExtensionDefinesThem) {
    const fs::path path = boxTextured("texture_transform", [](nlohmann::json& j) {
        j["extensionsUsed"] = {"KHR_texture_transform"};
        j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"] = {
            {"offset", {0.5, 0.25}}, {"rotation", 1.5707963267948966}, {"scale", {2, 3}}};
    });
    const engine::Scene s = engine::loadGltf(path.string());
    const engine::TextureRef& t = s.materials[0].baseColorTexture;
    EXPECT_NEAR(t.uvLinear[0][0], 0.0f, 1e-6f);
    EXPECT_NEAR(t.uvLinear[0][1], -2.0f, 1e-6f);
    EXPECT_NEAR(t.uvLinear[1][0], 3.0f, 1e-6f);
    EXPECT_NEAR(t.uvLinear[1][1], 0.0f, 1e-6f);
    EXPECT_EQ(t.uvOffset, glm::vec2(0.5f, 0.25f));
    for (const std::string& line : s.log) EXPECT_EQ(line.find("KHR_texture_transform"), std::string::npos) << line;
    expectFailure(
        boxTextured(
            "texture_transform_bad",
            [](nlohmann::json& j) {
                j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"] = {
                    {"offset", {1}}};
            }),
        "KHR_texture_transform offset");
}

// Khronos's TextureTransformTest, by its README: without a transform the arrow texture points at the
// "not supported" marker; the rotation quad's arrow must point at the green "correct" marker, not at the
// red "error" one (the opposite turn), and the quad with offset, rotation and scale at its correct marker.
// Checked on the loader's output from the model's own geometry, no render: the texel a surface point
// shows is T(uv(point)), T the material's transform and uv the quad's (affine) texture coordinates, so
// the arrow's tip, the texel at the "not supported" marker's point, must be what the "correct" marker's
// point shows through T.
TEST(GltfTest, TheTextureTransformTestModelsArrowsPointAtTheirCorrectMarkers) {
    const engine::Scene s =
        engine::loadGltf((kScenes / "TextureTransformTest/glTF/TextureTransformTest.gltf").string());
    auto centroid = [](const engine::Mesh& m) {
        glm::dvec3 c(0.0);
        for (const engine::Vertex& v : m.vertices) c += glm::dvec3(v.position);
        return glm::dvec2(c / double(m.vertices.size()));
    };
    auto find = [&](const std::string& name) -> const engine::Mesh& {
        for (const engine::Mesh& m : s.meshes)
            if (m.name == name) return m;
        throw std::runtime_error("no mesh " + name);
    };
    // The quad's uv at a point of its plane (z = 0): the affine map through three of its vertices.
    auto uvAt = [](const engine::Mesh& quad, glm::dvec2 p) {
        const engine::Vertex &a = quad.vertices[0], &b = quad.vertices[1], &c = quad.vertices[2];
        const glm::dmat2 positions(glm::dvec2(b.position) - glm::dvec2(a.position),
                                   glm::dvec2(c.position) - glm::dvec2(a.position));
        const glm::dmat2 uvs(glm::dvec2(b.uv) - glm::dvec2(a.uv), glm::dvec2(c.uv) - glm::dvec2(a.uv));
        return glm::dvec2(a.uv) + uvs * (glm::inverse(positions) * (p - glm::dvec2(a.position)));
    };
    auto shown = [&](const engine::Mesh& quad, glm::dvec2 p) {
        const engine::TextureRef& t = s.materials[std::size_t(quad.material)].baseColorTexture;
        return glm::dmat2(t.uvLinear) * uvAt(quad, p) + glm::dvec2(t.uvOffset);
    };
    // A quad's marker: the instance of the marker mesh nearest to the quad (they sit around its corner).
    auto markerOf = [&](const engine::Mesh& quad, const std::string& marker) {
        glm::dvec2 best(1e30);
        for (const engine::Mesh& m : s.meshes)
            if (m.name == marker && glm::distance(centroid(m), centroid(quad)) < glm::distance(best, centroid(quad)))
                best = centroid(m);
        return best;
    };
    const engine::Mesh& rotation = find("Rotation");
    const glm::dvec2 tip = uvAt(rotation, markerOf(rotation, "Not Supported Marker"));
    // The markers lie on a circle of radius 1.1 (in uv) about the rotation's pivot, uv (0, 0); a marker is
    // about 0.1 across, so within 0.06 is on it. The opposite turn lands 0.84 away, no turn 0.43.
    EXPECT_LT(glm::distance(shown(rotation, markerOf(rotation, "Correct Marker")), tip), 0.06);
    EXPECT_GT(glm::distance(shown(rotation, markerOf(rotation, "Error Marker")), tip), 0.2);
    const engine::Mesh& all = find("All");  // offset, rotation and scale: 0.7 away with the opposite turn
    EXPECT_LT(glm::distance(shown(all, markerOf(all, "Correct Marker")), tip), 0.06);
}

// Khronos's MorphPrimitivesTest, by its README: the mesh's weights [0.5] raise the centre of both primitives
// (an entirely flat model is the failure named there). Known answer from the file itself: the base positions
// lie at y = 0 (their accessors' min and max) and each target lifts y by up to its accessor's max (0.2), so the
// static pose peaks at 0.5 x 0.2 in each primitive. Node weights, where a node has them, win over the mesh's.
TEST(GltfTest, MorphWeightsShapeTheStaticPose) {
    const fs::path file = kScenes / "MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf";
    const nlohmann::json j = nlohmann::json::parse(slurp(file));
    auto highest = [](const engine::Mesh& m) {
        float y = -1e30f;
        for (const engine::Vertex& v : m.vertices) y = std::max(y, v.position.y);
        return y;
    };
    const engine::Scene s = engine::loadGltf(file.string());
    ASSERT_EQ(s.meshes.size(), 2u);
    for (std::size_t p = 0; p < 2; ++p) {
        const int target = j["meshes"][0]["primitives"][p]["targets"][0]["POSITION"];
        const double lift = j["accessors"][target]["max"][1].get<double>() * j["meshes"][0]["weights"][0].get<double>();
        EXPECT_NEAR(highest(s.meshes[p]), lift, 1e-6) << "primitive " << p;  // it was 0: flat
    }
    const fs::path weighted = scratch("morph_node_weights") / "MorphPrimitivesTest.gltf";
    nlohmann::json edited = j;
    edited["nodes"][1]["weights"] = {1.0};
    spit(weighted, edited.dump());
    fs::copy_file(file.parent_path() / "MorphPrimitivesTest.bin", weighted.parent_path() / "MorphPrimitivesTest.bin");
    fs::copy_file(file.parent_path() / "uv_texture.jpg", weighted.parent_path() / "uv_texture.jpg");
    EXPECT_NEAR(highest(engine::loadGltf(weighted.string()).meshes[0]), 0.2, 1e-6);
}

// Khronos's SimpleInstancing, by its README: one unit cube drawn at each of EXT_mesh_gpu_instancing's 125
// TRANSLATION, ROTATION and SCALE triples. Known answer from the file's own bytes, read here with nothing of
// the loader's: every instance's cube centre, t + R(S · (0.5, 0.5, 0.5)), is the centre of one loaded mesh.
TEST(GltfTest, SimpleInstancingDrawsACubeAtEveryInstance) {
    const fs::path file = kScenes / "SimpleInstancing/glTF/SimpleInstancing.gltf";
    const nlohmann::json j = nlohmann::json::parse(slurp(file));
    const std::string bin = slurp(file.parent_path() / "SimpleInstancing_data.bin");
    const nlohmann::json& attributes = j["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"];
    auto floats = [&](const char* name, int components) {
        const nlohmann::json& a = j["accessors"][attributes[name].get<int>()];
        const nlohmann::json& view = j["bufferViews"][a["bufferView"].get<int>()];
        const std::size_t at = view["byteOffset"].get<std::size_t>() + a.value("byteOffset", std::size_t(0));
        std::vector<float> out(a["count"].get<std::size_t>() * std::size_t(components));
        std::memcpy(out.data(), bin.data() + at, out.size() * sizeof(float));
        return out;
    };
    const std::vector<float> t = floats("TRANSLATION", 3), r = floats("ROTATION", 4), s = floats("SCALE", 3);
    const engine::Scene scene = engine::loadGltf(file.string());
    ASSERT_EQ(scene.meshes.size(), t.size() / 3);
    std::vector<glm::dvec3> centres;
    for (const engine::Mesh& m : scene.meshes) {
        glm::dvec3 c(0.0);
        for (const engine::Vertex& v : m.vertices) c += glm::dvec3(v.position);
        centres.push_back(c / double(m.vertices.size()));
    }
    for (std::size_t i = 0; i < t.size() / 3; ++i) {
        const glm::dquat q(r[4 * i + 3], r[4 * i], r[4 * i + 1], r[4 * i + 2]);  // x, y, z, w in the file
        const glm::dvec3 expected = glm::dvec3(t[3 * i], t[3 * i + 1], t[3 * i + 2]) +
                                    glm::normalize(q) * (glm::dvec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]) * 0.5);
        double nearest = 1e30;
        for (const glm::dvec3& c : centres) nearest = std::min(nearest, glm::distance(c, expected));
        EXPECT_LT(nearest, 1e-4) << "instance " << i;
    }
}

// Khronos's NegativeScaleTest, by its README: a node whose global transform has a negative determinant
// turns its primitives' winding clockwise, and a renderer that keeps culling counter-clockwise back faces
// shows the red X of its second row. Known answer from the model's geometry: in the loaded (world-space)
// scene every triangle's winding normal, cross(b - a, c - a), agrees with its vertices' normals, so the
// engine's counter-clockwise front faces are the file's front faces, mirrored nodes (scale -1) included.
TEST(GltfTest, NegativeScaleTestKeepsEveryFrontFaceInFront) {
    const engine::Scene s = engine::loadGltf((kScenes / "NegativeScaleTest/glTF/NegativeScaleTest.gltf").string());
    int triangles = 0, disagreeing = 0;
    for (const engine::Mesh& m : s.meshes)
        for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            const engine::Vertex &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]],
                                 &c = m.vertices[m.indices[t + 2]];
            const glm::vec3 winding = glm::cross(b.position - a.position, c.position - a.position);
            if (!(glm::dot(winding, winding) > 0.0f)) continue;  // degenerate: no winding
            ++triangles;
            disagreeing += glm::dot(winding, a.normal + b.normal + c.normal) > 0.0f ? 0 : 1;
        }
    EXPECT_GT(triangles, 1000);
    EXPECT_EQ(disagreeing, 0) << "of " << triangles;
}

// Khronos's NormalTangentMirrorTest, by its README: supplied tangents, half the blocks with mirrored UVs, must
// give normal maps the orientation of the geometry beside them. Known answer from the model's geometry: in
// the loaded scene each triangle's tangent runs along +u of its texture coordinates (dp/du) and its bitangent,
// cross(n, t) · w, along −v (glTF's normal maps: +Y is up in the image, v runs down), mirrored halves (w = −1)
// included.
TEST(GltfTest, NormalTangentMirrorTestTangentsFollowTheTextureCoordinates) {
    const engine::Scene s =
        engine::loadGltf((kScenes / "NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf").string());
    int triangles = 0, alongU = 0, againstV = 0, mirrored = 0;
    for (const engine::Mesh& m : s.meshes)
        for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            const engine::Vertex* v[3] = {&m.vertices[m.indices[t]], &m.vertices[m.indices[t + 1]],
                                          &m.vertices[m.indices[t + 2]]};
            const glm::dvec3 e1 = glm::dvec3(v[1]->position - v[0]->position),
                             e2 = glm::dvec3(v[2]->position - v[0]->position);
            const glm::dvec2 d1 = glm::dvec2(v[1]->uv - v[0]->uv), d2 = glm::dvec2(v[2]->uv - v[0]->uv);
            const double det = d1.x * d2.y - d2.x * d1.y;
            if (std::abs(det) < 1e-12) continue;  // no UV area: no gradient
            const glm::dvec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
            const glm::dvec3 n = glm::dvec3(v[0]->normal + v[1]->normal + v[2]->normal);
            const glm::dvec3 tangent =
                glm::dvec3(glm::vec3(v[0]->tangent) + glm::vec3(v[1]->tangent) + glm::vec3(v[2]->tangent));
            const double w = v[0]->tangent.w < 0.0f ? -1.0 : 1.0;
            ++triangles;
            mirrored += w < 0.0 ? 1 : 0;
            alongU += glm::dot(tangent, dpdu) > 0.0 ? 1 : 0;
            againstV += glm::dot(glm::cross(n, tangent) * w, dpdv) < 0.0 ? 1 : 0;
        }
    std::printf("%d triangles (%d mirrored): tangent along +u %d, bitangent along -v %d\n", triangles, mirrored, alongU,
                againstV);
    EXPECT_GE(mirrored, 20);  // the test needs its mirrored triangles (40 of them: w = -1)
    EXPECT_EQ(alongU, triangles);
    EXPECT_EQ(againstV, triangles);
}

// The colour the texture slot `ref` of a flat quad `tile` shows at (a, b) in [0, 1]^2 across the tile's bounds:
// the tile's first triangle's affine position-to-uv map on its two widest axes, the slot's set and
// KHR_texture_transform, the texture's wrap modes (repeat, mirrored repeat, clamp to edge), nearest texel.
glm::dvec3 texelShownAt(const engine::Scene& s, const engine::Mesh& tile, const engine::TextureRef& ref, double a,
                        double b) {
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const engine::Vertex& v : tile.vertices) {
        lo = glm::min(lo, glm::dvec3(v.position));
        hi = glm::max(hi, glm::dvec3(v.position));
    }
    const glm::dvec3 extent = hi - lo;
    const int flat = extent.x <= extent.y && extent.x <= extent.z ? 0 : extent.y <= extent.z ? 1 : 2;
    const int i = (flat + 1) % 3, j = (flat + 2) % 3;  // the tile's own axes
    auto uvOf = [&](const engine::Vertex& v) { return glm::dvec2(ref.texCoord == 1 ? v.uv1 : v.uv); };
    auto planar = [&](const glm::dvec3& p) { return glm::dvec2(p[i], p[j]); };
    const engine::Vertex &v0 = tile.vertices[tile.indices[0]], &v1 = tile.vertices[tile.indices[1]],
                         &v2 = tile.vertices[tile.indices[2]];
    const glm::dmat2 positions(planar(glm::dvec3(v1.position)) - planar(glm::dvec3(v0.position)),
                               planar(glm::dvec3(v2.position)) - planar(glm::dvec3(v0.position)));
    const glm::dmat2 uvs(uvOf(v1) - uvOf(v0), uvOf(v2) - uvOf(v0));
    glm::dvec3 p = lo;
    p[i] += a * extent[i];
    p[j] += b * extent[j];
    const glm::dvec2 uv = uvOf(v0) + uvs * (glm::inverse(positions) * (planar(p) - planar(glm::dvec3(v0.position))));
    const glm::dvec2 t = glm::dmat2(ref.uvLinear) * uv + glm::dvec2(ref.uvOffset);
    const engine::Texture& texture = s.textures[std::size_t(ref.texture)];
    auto wrap = [](double u, int mode) {
        constexpr int kMirroredRepeat = 0x8370, kClampToEdge = 0x812F;
        if (mode == kClampToEdge) return std::clamp(u, 0.0, 1.0 - 1e-9);
        if (mode == kMirroredRepeat) {
            const double m = u - 2.0 * std::floor(u / 2.0);  // [0, 2)
            return std::min(m < 1.0 ? m : 2.0 - m, 1.0 - 1e-9);
        }
        return u - std::floor(u);
    };
    const int x = int(wrap(t.x, texture.wrapS) * texture.width), y = int(wrap(t.y, texture.wrapT) * texture.height);
    const unsigned char* texel = &texture.rgba[(std::size_t(y) * std::size_t(texture.width) + std::size_t(x)) * 4];
    return glm::dvec3(texel[0], texel[1], texel[2]) / 255.0;
}

// Khronos's TextureTransformMultiTest, by its README: in each row the "UV 0" and "UV 1" tiles (a transformed
// texture on TEXCOORD_0 or TEXCOORD_1) look virtually identical to the row's "Sample" tile (the checkmark
// untransformed). Known answer from the model's geometry: at the same place in each tile, the texel the
// material's slot shows, T(uv of its set) in its texture, has the sample tile's colour; checked for the
// rows of the slots the engine reads (base colour, emission, normal, metallic-roughness), at 12 x 12 points.
TEST(GltfTest, TextureTransformMultiTestTilesShowTheirRowsSample) {
    const engine::Scene s =
        engine::loadGltf((kScenes / "TextureTransformMultiTest/glTF/TextureTransformMultiTest.gltf").string());
    auto meshOf = [&](const std::string& material) -> const engine::Mesh& {
        for (const engine::Mesh& m : s.meshes)
            if (m.material >= 0 && s.materials[std::size_t(m.material)].name == material) return m;
        throw std::runtime_error("no mesh of " + material);
    };
    auto shownAt = [&](const engine::Mesh& tile, const engine::TextureRef engine::Material::*slot, double a, double b) {
        return texelShownAt(s, tile, s.materials[std::size_t(tile.material)].*slot, a, b);
    };
    const std::pair<const char*, const engine::TextureRef engine::Material::*> rows[] = {
        {"BaseColor", &engine::Material::baseColorTexture},
        {"Emission", &engine::Material::emissiveTexture},
        {"Normal", &engine::Material::normalTexture},
        {"MetalRough", &engine::Material::metallicRoughnessTexture}};
    for (const auto& [row, slot] : rows) {
        const engine::Mesh& sample = meshOf(std::string(row) + "SampleMat");
        for (const char* test : {"Test0Mat", "Test1Mat"}) {
            const engine::Mesh& tile = meshOf(std::string(row) + test);
            double difference = 0.0, contrast = 0.0;
            const int n = 12;
            for (int u = 0; u < n; ++u)
                for (int v = 0; v < n; ++v) {
                    const double a = (u + 0.5) / n, b = (v + 0.5) / n;
                    const glm::dvec3 expected = shownAt(sample, slot, a, b);
                    difference += glm::length(shownAt(tile, slot, a, b) - expected) / (n * n);
                    contrast = std::max(contrast, glm::length(expected - shownAt(sample, slot, 0.5, 0.5)));
                }
            EXPECT_GT(contrast, 0.3) << row << test << ": the sample needs a visible checkmark";
            // Measured 0.097-0.100 (nearest texels of two differently drawn images, their edges apart); with the
            // rotation turned the other way 0.46-0.85.
            EXPECT_LT(difference, 0.2) << row << test;
        }
    }
}

// TEXCOORD_1 is read and a texture names its set (textureInfo.texCoord, or KHR_texture_transform's, which
// overrides it): it was warned about and sampled at TEXCOORD_0. Here TEXCOORD_1 is an accessor without a
// bufferView (zeros), so it differs from BoxTextured's TEXCOORD_0 wherever that is not (0, 0). A texture on a
// set the primitive lacks, or past TEXCOORD_1, is sampled at TEXCOORD_0 with a warning.
TEST(GltfTest, TexcoordOneIsReadAndTexturesNameTheirSet) {
    auto withSet1 = [](nlohmann::json& j) {
        j["accessors"].push_back({{"componentType", 5126}, {"count", 24}, {"type", "VEC2"}});
        j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = j["accessors"].size() - 1;
    };
    const engine::Scene s =
        engine::loadGltf(boxTextured("texcoord1", [&](nlohmann::json& j) {
                             withSet1(j);
                             j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1;
                         }).string());
    EXPECT_EQ(s.materials[0].baseColorTexture.texCoord, 1);
    int differing = 0;
    for (const engine::Mesh& m : s.meshes)
        for (const engine::Vertex& v : m.vertices) {
            EXPECT_EQ(v.uv1, glm::vec2(0.0f));
            differing += v.uv != v.uv1 ? 1 : 0;
        }
    EXPECT_GT(differing, 0) << "TEXCOORD_0 is (0, 0) everywhere: nothing told the sets apart";
    for (const std::string& line : s.log) EXPECT_EQ(line.find("TEXCOORD"), std::string::npos) << line;

    const engine::Scene transformed = engine::loadGltf(
        boxTextured("texcoord1_transform", [&](nlohmann::json& j) {
            withSet1(j);
            j["extensionsUsed"] = {"KHR_texture_transform"};
            j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"] = {
                {"texCoord", 1}};
        }).string());
    EXPECT_EQ(transformed.materials[0].baseColorTexture.texCoord, 1);

    auto logMentions = [](const engine::Scene& scene, const std::string& text) {
        return std::any_of(scene.log.begin(), scene.log.end(),
                           [&](const std::string& l) { return l.find(text) != std::string::npos; });
    };
    const engine::Scene lacking =
        engine::loadGltf(boxTextured("texcoord1_missing", [](nlohmann::json& j) {
                             j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1;
                         }).string());
    EXPECT_TRUE(logMentions(lacking, "TEXCOORD_1, which the primitive lacks")) << "no warning";
    for (const engine::Mesh& m : lacking.meshes)
        for (const engine::Vertex& v : m.vertices) ASSERT_EQ(v.uv1, v.uv);
    const engine::Scene later =
        engine::loadGltf(boxTextured("texcoord2", [](nlohmann::json& j) {
                             j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 2;
                         }).string());
    EXPECT_TRUE(logMentions(later, "TEXCOORD_2 is not loaded")) << "no warning";
    EXPECT_EQ(later.materials[0].baseColorTexture.texCoord, 0);
}

// Generated tangents follow the UV set the normal map is sampled at: on a quad whose TEXCOORD_1 swaps u and
// v, the tangent (∂P/∂u) is one edge from set 0 and the other from set 1.
TEST(GltfTest, GeneratedTangentsFollowTheNormalMapsUvSet) {
    engine::Mesh quad = engine::makeQuad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);
    for (engine::Vertex& v : quad.vertices) v.uv1 = glm::vec2(v.uv.y, v.uv.x);
    engine::Mesh second = quad;
    engine::generateTangents(quad, 0);
    engine::generateTangents(second, 1);
    for (std::size_t i = 0; i < quad.vertices.size(); ++i) {
        EXPECT_NEAR(std::abs(quad.vertices[i].tangent.x), 1.0f, 1e-6f) << i;
        EXPECT_NEAR(std::abs(second.vertices[i].tangent.y), 1.0f, 1e-6f) << i;
    }
}

// Cameras: znear -1 or 0 was replaced by 0.01 without a word. A non-positive or non-finite znear is refused
// naming the camera; a tiny one is kept (the engine's reversed depth resolves it). KTX2
// (KHR_texture_basisu) is refused naming the extension, as Draco is.
TEST(GltfTest, CamerasNearPlanesAndKtx2) {
    auto withCamera = [](double znear) {
        return [=](nlohmann::json& j) {
            j["cameras"] = {
                {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", znear}, {"zfar", 100.0}}}}};
            j["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 3}}});
            j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
        };
    };
    expectFailure(boxTextured("znear_negative", withCamera(-1.0)), "camera 0 znear -1: it must be positive");
    expectFailure(boxTextured("znear_zero", withCamera(0.0)), "camera 0 znear 0: it must be positive");
    EXPECT_FLOAT_EQ(engine::loadGltf(boxTextured("znear_tiny", withCamera(1e-7)).string()).camera.znear,
                    1e-7f);  // kept: see EngineGLTest
    EXPECT_FLOAT_EQ(engine::loadGltf(boxTextured("znear_fine", withCamera(0.05)).string()).camera.znear, 0.05f);
    expectFailure(boxTextured("ktx2",
                              [](nlohmann::json& j) {
                                  j["extensionsUsed"] = {"KHR_texture_basisu"};
                                  j["extensionsRequired"] = {"KHR_texture_basisu"};
                              }),
                  "unsupported required extension 'KHR_texture_basisu'");
}

// An index accessor without a bufferView (zeros, then sparse substitutions; glTF allows it) was refused.
// And geometry has a budget: a 2 KB file whose sparse POSITION declares 16 Mi vertices took 3.4 GB; it is
// refused naming the accessor, before the memory is taken.
TEST(GltfTest, SparseIndicesWithoutABufferViewLoadAndGeometryHasABudget) {
    std::string bin;
    append<float>(bin, {0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t sparse = bin.size();
    append<std::uint8_t>(bin, {1, 2});  // targets
    append<std::uint8_t>(bin, {1, 2});  // values: indices (0, 1, 2)
    nlohmann::json j = oneMeshGltf(bin,
                                   {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", sparse}},
                                    {{"buffer", 0}, {"byteOffset", sparse}, {"byteLength", 2}},
                                    {{"buffer", 0}, {"byteOffset", sparse + 4}, {"byteLength", 2}}},
                                   {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                                    {{"componentType", 5121},
                                     {"count", 3},
                                     {"type", "SCALAR"},
                                     {"sparse",
                                      {{"count", 2},
                                       {"indices", {{"bufferView", 1}, {"componentType", 5121}}},
                                       {"values", {{"bufferView", 2}}}}}}},
                                   {{"attributes", {{"POSITION", 0}}}, {"indices", 1}});
    const fs::path path = scratch("sparse_indices") / "s.gltf";
    spit(path, j.dump());
    EXPECT_EQ(engine::loadGltf(path.string()).triangleCount(), 1u);

    // POSITION: 2^24 − 1 zeros (the accessor limit allows it) with no bufferView: 192 MiB of floats and 1 GiB
    // of vertices from a file of a few hundred bytes.
    j["accessors"][0] = {{"componentType", 5126}, {"count", (1 << 24) - 1}, {"type", "VEC3"}};
    j["meshes"][0]["primitives"][0].erase("indices");
    spit(path, j.dump());
    expectFailure(path, "past the budget of 1073741824 bytes");
}

// Khronos's SimpleSparseAccessor: 14 vertices in the plane z = 0, three of them moved up by sparse
// substitution, so the bounds reach y = 4 only when the substitutions are applied (y = 1 without them).
TEST(GltfTest, KhronosSimpleSparseAccessorHasItsSubstitutedVertices) {
    const engine::Scene s =
        engine::loadGltf((kScenes / "SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf").string());
    EXPECT_EQ(s.triangleCount(), 12u);
    expectBounds(s, glm::vec3(0.0f), glm::vec3(6.0f, 4.0f, 0.0f), 1e-6f);
}

// Hierarchies deeper than 256 were refused as "a cycle?"; the limit is kMaxNodeDepth, stated in the limits
// table: a chain of 300 nodes loads, one past the limit is refused naming it.
TEST(GltfTest, DeepHierarchiesLoadUpToTheStatedLimit) {
    for (const int depth : {300, engine::kMaxNodeDepth + 2}) {
        const fs::path path = boxTextured("deep_hierarchy_" + std::to_string(depth), [&](nlohmann::json& j) {
            const std::size_t first = j["nodes"].size();
            for (int i = 0; i < depth; ++i) {
                nlohmann::json node = {{"translation", {0, 0, 0}}};
                if (i + 1 < depth) node["children"] = {first + std::size_t(i) + 1};
                else
                    node["mesh"] = 0;
                j["nodes"].push_back(node);
            }
            j["scenes"][0]["nodes"].push_back(first);
        });
        if (depth <= engine::kMaxNodeDepth) EXPECT_EQ(engine::loadGltf(path.string()).triangleCount(), 24u) << depth;
        else
            expectFailure(path, "deeper than " + std::to_string(engine::kMaxNodeDepth) + " levels");
    }
}
