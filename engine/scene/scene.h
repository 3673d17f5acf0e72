// Scenes: triangle meshes with glTF metallic-roughness materials, one light and one camera.
// Built-in procedural scenes need no files; glTF files come through the loader.
#pragma once

#include <slc/slc.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <cstddef>
#include <string>
#include <vector>

namespace engine {

// glTF 2.0 metallic-roughness plus KHR_materials_specular's factor (1 = glTF default; 0 makes a purely
// Lambertian surface). GGX α = roughness², clamped to [SLC_ALPHA_MIN, 1] where it is used.
enum class AlphaMode { Opaque, Mask, Blend };

// A texture reference: an index into Scene::textures (−1 = none) and its sampler.
struct TextureRef {
    int texture = -1;
    int texCoord = 0;    // the UV set: TEXCOORD_0 or _1 (Vertex::uv, uv1); later sets fall back to 0 with a warning
    float scale = 1.0f;  // normal map scale
    // KHR_texture_transform: the texture is sampled at uvLinear · uv + uvOffset (rotation × scale, then the
    // offset); the identity without the extension.
    glm::mat2 uvLinear{1.0f};
    glm::vec2 uvOffset{0.0f};
};

struct Material {
    std::string name;
    glm::vec3 baseColor{1.0f};
    float metallic = 0.0f;
    float roughness = 1.0f;
    float specular = 1.0f;
    glm::vec3 emissive{0.0f};
    float alpha = 1.0f;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    TextureRef baseColorTexture, metallicRoughnessTexture, normalTexture, emissiveTexture;
    // glTF's doubleSided: false culls the back faces (clockwise from the viewer) in the G-buffer, the
    // shadow map and the RSM; a back face of a double-sided surface shades with its normal turned to the
    // viewer. The built-in scenes' surfaces are two-sided; glTF's default is one-sided.
    bool doubleSided = true;
};

// 8-bit RGBA pixels, top row first, with the glTF sampler's GL enums.
struct Texture {
    std::string name;
    int width = 0, height = 0;
    std::vector<unsigned char> rgba;
    bool srgb = false;                           // base colour and emissive textures are sRGB-encoded
    int wrapS = 0x2901, wrapT = 0x2901;          // GL_REPEAT
    int minFilter = 0x2703, magFilter = 0x2601;  // GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR
};

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv{0.0f};
    glm::vec2 uv1{0.0f};                        // glTF TEXCOORD_1 (TEXCOORD_0 where a primitive has none)
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz world tangent, w = bitangent sign
    glm::vec4 color{1.0f};                      // glTF COLOR_0 (linear RGBA; alpha 1 from a VEC3), × base colour
};

// docs/limits.md states the size the geometry budget charges per vertex.
static_assert(sizeof(Vertex) == 72, "docs/limits.md: glTF geometry memory");

struct Mesh {
    std::string name;
    std::vector<Vertex> vertices;        // world space
    std::vector<std::uint32_t> indices;  // triangles
    int material = 0;
    // False for the emitter that stands in for the scene light: it is kept out of the shadow map and the RSM.
    bool castsShadow = true;
};

// Spot lights: radiant intensity `intensity`·colour (W/sr) on the axis, full inside `innerAngle`, falling
// smoothly to 0 at `outerAngle` (half-angles, radians). Point lights: `intensity`·colour W/sr in every
// direction. Directional lights: irradiance `intensity`·colour (W/m²) on a plane facing the light.
enum class LightKind { Spot, Directional, Point };
const char* toString(LightKind kind);

struct Light {
    LightKind type = LightKind::Spot;
    glm::vec3 position{0.0f, 2.0f, 0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};
    glm::vec3 color{1.0f};
    float intensity = 10.0f;
    float innerAngle = 0.6f, outerAngle = 0.75f;
    bool operator==(const Light& o) const {
        return type == o.type && position == o.position && direction == o.direction && color == o.color &&
               intensity == o.intensity && innerAngle == o.innerAngle && outerAngle == o.outerAngle;
    }
    bool operator!=(const Light& o) const { return !(*this == o); }
};

struct Camera {
    glm::vec3 position{0.0f, 1.0f, 3.0f};
    glm::vec3 target{0.0f, 1.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float yfov = 0.8f;  // radians
    float znear = 0.05f, zfar = 50.0f;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;  // reversed Z, zero to one (engine_shared.glsl)
};

struct Bounds {
    glm::vec3 min{1e30f}, max{-1e30f};
    void add(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    glm::vec3 center() const { return 0.5f * (min + max); }
    float radius() const { return 0.5f * glm::length(max - min); }
};

struct Scene {
    std::string name;
    std::vector<Material> materials;
    std::vector<Mesh> meshes;
    std::vector<Texture> textures;
    Light light;
    Camera camera;
    std::vector<std::string> log;  // what the loader decided and why (chosen light, fallbacks, warnings)

    Bounds bounds() const;
    std::size_t triangleCount() const;
    // Which VPL kinds the materials can produce: glossy when a specular lobe exists (specular > 0 or
    // metallic > 0), diffuse when base colour × (1 − metallic) is non-zero.
    slc::VplKinds vplKinds() const;
};

// Built-in scenes: "room" (default), "caustic", "diffuse". Throws std::invalid_argument for other names.
Scene makeBuiltinScene(const std::string& name);
// Limits of the glTF loader. A file past one is an error naming the element, never a crash or an
// out-of-memory: the loader trusts nothing in a file before it is checked.
constexpr std::size_t kMaxAccessorElements = std::size_t(1) << 24;  // elements of one accessor (16 Mi)
constexpr std::size_t kMaxSceneTriangles = std::size_t(1) << 23;    // triangles of all mesh instances (8 Mi)
constexpr std::size_t kMaxSceneVertices =
    std::size_t(1) << 24;  // vertices of all mesh instances (16 Mi; the geometry budget binds first)
constexpr std::size_t kMaxMeshInstances = std::size_t(1) << 16;  // nodes with a mesh, all scenes' trees
constexpr int kMaxNodeDepth = 1024;     // levels of a node tree (the loader's walk recurses once a level)
constexpr int kMaxTextureSize = 16384;  // texels per side: GL 4.5's smallest GL_MAX_TEXTURE_SIZE
constexpr std::size_t kMaxGeometryBytes = std::size_t(1) << 30;  // decoded accessors and built vertices (1 GiB)
constexpr std::size_t kMaxTextureBytes = std::size_t(1) << 30;   // decoded RGBA8 of all textures (1 GiB)
// Every colour, factor, intensity and product of them (colour × intensity, emissive × strength) must be
// finite, non-negative and at most this; SceneGLTest renders 1e30 W/sr and stays finite.
constexpr double kMaxPhysicalValue = 1e30;
// The last TEXCOORD_n the loader reads (Vertex::uv, uv1); a texture on a later set is sampled at TEXCOORD_0
// with a warning.
constexpr int kMaxUvSet = 1;

struct GltfOptions {
    // Buffer and image uris must resolve (after percent-decoding, following symbolic links) inside the
    // folder of the scene file; true lifts that confinement (slc_render --allow-outside-assets).
    bool allowOutsideAssets = false;
    // The budget of decoded texture bytes (RGBA8, all textures); 0: kMaxTextureBytes. Past it, loading fails
    // naming the image that would exceed it, before that image is decoded.
    std::size_t textureBytes = 0;
    // The budget of decoded geometry: accessors as floats and 32-bit indices, and the vertices built from them
    // (sizeof(Vertex) each), over every mesh instance; 0: kMaxGeometryBytes. Past it, loading fails naming
    // the element, before it is decoded.
    std::size_t geometryBytes = 0;
};

// A glTF 2.0 file (.gltf or .glb). Throws std::runtime_error naming the file and the element at fault.
Scene loadGltf(const std::string& path, const GltfOptions& options = {});
// A built-in name, or a path ending in .gltf / .glb.
Scene loadScene(const std::string& nameOrPath, const GltfOptions& options = {});
// Lights and cameras that frame a scene: used when a file has none.
Camera frameCamera(const Bounds& bounds);
Light frameLight(const Bounds& bounds);
// Tangents for meshes whose material has a normal map but no TANGENT attribute (per-triangle UV gradients,
// accumulated per vertex, Gram–Schmidt against the normal), with glTF's handedness: the bitangent
// cross(n, t)·w follows −∂P/∂v, up the image (glTF's v runs down it).
// From the UV set `uvSet` (0: Vertex::uv, 1: uv1), the one the mesh's normal map is sampled with.
void generateTangents(Mesh& mesh, int uvSet = 0);
std::vector<std::string> builtinSceneNames();

// Geometry helpers for procedural and test scenes (world space, outward normals unless `inward`).
Mesh makeQuad(const glm::vec3& corner, const glm::vec3& edgeU, const glm::vec3& edgeV, int material);
Mesh makeBox(const glm::vec3& min, const glm::vec3& max, int material, bool inward);
Mesh makeTorus(const glm::vec3& center, const glm::vec3& axis, float majorRadius, float minorRadius, int material,
               int segments = 96, int sides = 32);
// A thick-walled open cylinder (a band): radius `radius` to the outer wall, wall `thickness`, height `height`.
Mesh makeBand(const glm::vec3& baseCenter, float radius, float thickness, float height, int material,
              int segments = 192);

}  // namespace engine
