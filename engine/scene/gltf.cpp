// glTF 2.0 (.gltf, .glb) through tinygltf: meshes with their node hierarchy, metallic-roughness materials
// with textures, KHR_materials_specular, KHR_lights_punctual, cameras. Every error names the file and the
// element at fault, and nothing the file says is trusted before it is checked.
#include "scene/scene.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

namespace engine {

namespace {

class Loader {
public:
    explicit Loader(std::string path) : mPath(std::move(path)) {}

    Scene load() {
        tinygltf::TinyGLTF gltf;
        std::string error, warning;
        const bool binary = mPath.size() >= 4 && (mPath.compare(mPath.size() - 4, 4, ".glb") == 0 ||
                                                  mPath.compare(mPath.size() - 4, 4, ".GLB") == 0);
        const bool ok = binary ? gltf.LoadBinaryFromFile(&mModel, &error, &warning, mPath)
                               : gltf.LoadASCIIFromFile(&mModel, &error, &warning, mPath);
        if (!ok) fail("cannot load: " + (error.empty() ? std::string("unknown tinygltf error") : trim(error)));
        if (!warning.empty()) mScene.log.push_back("tinygltf: " + trim(warning));
        for (const std::string& ext : mModel.extensionsRequired)
            if (!kSupportedExtensions.count(ext)) fail("unsupported required extension '" + ext + "'");
        const std::size_t slash = mPath.find_last_of('/');
        mScene.name = slash == std::string::npos ? mPath : mPath.substr(slash + 1);
        loadMaterials();
        int sceneIndex = mModel.defaultScene >= 0 ? mModel.defaultScene : 0;
        if (mModel.scenes.empty()) fail("no scene");
        if (sceneIndex >= int(mModel.scenes.size())) fail("scene " + std::to_string(sceneIndex) + " does not exist");
        for (int node : mModel.scenes[std::size_t(sceneIndex)].nodes) visit(node, glm::mat4(1.0f), 0);
        if (mScene.meshes.empty()) fail("the scene has no triangle mesh");
        chooseCamera();
        chooseLight();
        return std::move(mScene);
    }

private:
    static inline const std::set<std::string> kSupportedExtensions = {"KHR_lights_punctual", "KHR_materials_specular",
                                                                      "KHR_materials_emissive_strength"};

    [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(mPath + ": " + what); }
    static std::string trim(std::string s) {
        while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
        return s;
    }

    // ---- accessors ----
    // Reads `components` floats per element (normalized integers map to [0, 1] or [−1, 1]), checking every
    // bound, and applies sparse substitutions.
    std::vector<float> readFloats(int index, int components, const std::string& what) const {
        const std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
        if (index < 0 || index >= int(mModel.accessors.size())) fail(name + " does not exist");
        const tinygltf::Accessor& a = mModel.accessors[std::size_t(index)];
        const int have = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
        if (have != components) fail(name + " has " + std::to_string(have) + " components, expected " + std::to_string(components));
        std::vector<float> out(a.count * std::size_t(components), 0.0f);
        auto convert = [&](const unsigned char* p, int type) -> float {
            switch (type) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return a.normalized ? float(*p) / 255.0f : float(*p);
            case TINYGLTF_COMPONENT_TYPE_BYTE: { const auto v = float(std::int8_t(*p)); return a.normalized ? std::max(v / 127.0f, -1.0f) : v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, p, 2); return a.normalized ? float(v) / 65535.0f : float(v); }
            case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t v; std::memcpy(&v, p, 2); return a.normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v); }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, p, 4); return float(v); }
            }
            fail(name + " has an unknown component type " + std::to_string(type));
        };
        if (a.bufferView >= 0) readElements(a.bufferView, a.byteOffset, a.count, a.componentType, components, name,
                                            [&](std::size_t i, const unsigned char* p, int size) {
                                                for (int c = 0; c < components; ++c)
                                                    out[i * std::size_t(components) + std::size_t(c)] = convert(p + c * size, a.componentType);
                                            });
        if (a.sparse.isSparse) {
            std::vector<std::uint32_t> indices;
            readElements(a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset), std::size_t(a.sparse.count),
                         a.sparse.indices.componentType, 1, name + " sparse indices",
                         [&](std::size_t, const unsigned char* p, int size) {
                             std::uint32_t v = 0;
                             std::memcpy(&v, p, std::size_t(size));  // little-endian, as glTF
                             indices.push_back(v);
                         });
            std::size_t k = 0;
            readElements(a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset), std::size_t(a.sparse.count),
                         a.componentType, components, name + " sparse values",
                         [&](std::size_t, const unsigned char* p, int size) {
                             const std::uint32_t target = indices.at(k++);
                             if (target >= a.count) fail(name + " sparse index " + std::to_string(target) + " is out of range");
                             for (int c = 0; c < components; ++c)
                                 out[std::size_t(target) * std::size_t(components) + std::size_t(c)] = convert(p + c * size, a.componentType);
                         });
        }
        return out;
    }

    void readElements(int viewIndex, std::size_t offset, std::size_t count, int componentType, int components,
                      const std::string& name, const std::function<void(std::size_t, const unsigned char*, int)>& each) const {
        if (viewIndex < 0 || viewIndex >= int(mModel.bufferViews.size())) fail(name + ": bufferView " + std::to_string(viewIndex) + " does not exist");
        const tinygltf::BufferView& view = mModel.bufferViews[std::size_t(viewIndex)];
        if (view.buffer < 0 || view.buffer >= int(mModel.buffers.size())) fail(name + ": buffer " + std::to_string(view.buffer) + " does not exist");
        const tinygltf::Buffer& buffer = mModel.buffers[std::size_t(view.buffer)];
        const int size = tinygltf::GetComponentSizeInBytes(std::uint32_t(componentType));
        if (size <= 0) fail(name + ": unknown component type " + std::to_string(componentType));
        const std::size_t element = std::size_t(size) * std::size_t(components);
        const std::size_t stride = view.byteStride > 0 ? view.byteStride : element;
        if (view.byteOffset + view.byteLength > buffer.data.size())
            fail(name + ": bufferView " + std::to_string(viewIndex) + " (offset " + std::to_string(view.byteOffset) + ", length " +
                 std::to_string(view.byteLength) + ") runs past buffer " + std::to_string(view.buffer) + " of " +
                 std::to_string(buffer.data.size()) + " bytes");
        if (count > 0 && offset + stride * (count - 1) + element > view.byteLength)
            fail(name + ": " + std::to_string(count) + " elements run past bufferView " + std::to_string(viewIndex) + " (" +
                 std::to_string(view.byteLength) + " bytes)");
        const unsigned char* base = buffer.data.data() + view.byteOffset + offset;
        for (std::size_t i = 0; i < count; ++i) each(i, base + i * stride, size);
    }

    std::vector<std::uint32_t> readIndices(int index, std::size_t vertexCount, const std::string& what) const {
        if (index < 0 || index >= int(mModel.accessors.size())) fail("accessor " + std::to_string(index) + " (" + what + ") does not exist");
        const tinygltf::Accessor& a = mModel.accessors[std::size_t(index)];
        const std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
        if (a.type != TINYGLTF_TYPE_SCALAR) fail(name + " is not SCALAR");
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(name + " has component type " + std::to_string(a.componentType) + "; indices must be unsigned");
        const std::vector<float> values = readFloats(index, 1, what);  // exact: indices < 2^24 checked below
        std::vector<std::uint32_t> out;
        out.reserve(values.size());
        for (float v : values) {
            if (!(v >= 0.0f) || v >= float(vertexCount))
                fail(name + " holds index " + std::to_string(std::int64_t(v)) + ", out of range for " +
                     std::to_string(vertexCount) + " vertices");
            out.push_back(std::uint32_t(v));
        }
        return out;
    }

    // ---- materials and textures ----
    int texture(const tinygltf::TextureInfo& info, bool srgb, const std::string& what) {
        return textureIndex(info.index, info.texCoord, srgb, what);
    }
    int textureIndex(int index, int texCoord, bool srgb, const std::string& what) {
        if (index < 0) return -1;
        if (index >= int(mModel.textures.size())) fail(what + ": texture " + std::to_string(index) + " does not exist");
        if (texCoord != 0) mScene.log.push_back(what + ": TEXCOORD_" + std::to_string(texCoord) + " is not loaded, TEXCOORD_0 used");
        const auto key = std::make_pair(index, srgb);
        if (auto found = mTextures.find(key); found != mTextures.end()) return found->second;
        const tinygltf::Texture& t = mModel.textures[std::size_t(index)];
        if (t.source < 0 || t.source >= int(mModel.images.size())) fail("texture " + std::to_string(index) + ": image " + std::to_string(t.source) + " does not exist");
        const tinygltf::Image& image = mModel.images[std::size_t(t.source)];
        if (image.width <= 0 || image.height <= 0 || image.image.empty())
            fail("image " + std::to_string(t.source) + " ('" + image.uri + "') has no pixels");
        Texture out;
        out.name = image.name.empty() ? image.uri : image.name;
        out.width = image.width;
        out.height = image.height;
        out.srgb = srgb;
        const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
        const int channels = image.component, bytes = std::max(image.bits / 8, 1);
        if (image.image.size() < pixels * std::size_t(channels * bytes)) fail("image " + std::to_string(t.source) + " is truncated");
        out.rgba.resize(pixels * 4);
        for (std::size_t p = 0; p < pixels; ++p)
            for (int c = 0; c < 4; ++c) {
                unsigned char v = c == 3 ? 255 : 0;
                const int from = c < channels ? c : (channels == 1 && c < 3 ? 0 : -1);
                if (from >= 0) v = image.image[(p * std::size_t(channels) + std::size_t(from)) * std::size_t(bytes) + std::size_t(bytes - 1)];
                out.rgba[p * 4 + std::size_t(c)] = v;
            }
        if (t.sampler >= 0 && t.sampler < int(mModel.samplers.size())) {
            const tinygltf::Sampler& s = mModel.samplers[std::size_t(t.sampler)];
            out.wrapS = s.wrapS;
            out.wrapT = s.wrapT;
            if (s.minFilter > 0) out.minFilter = s.minFilter;
            if (s.magFilter > 0) out.magFilter = s.magFilter;
        }
        mScene.textures.push_back(std::move(out));
        return mTextures[key] = int(mScene.textures.size() - 1);
    }

    void loadMaterials() {
        for (std::size_t i = 0; i < mModel.materials.size(); ++i) {
            const tinygltf::Material& m = mModel.materials[i];
            const std::string what = "material " + std::to_string(i) + " ('" + m.name + "')";
            Material out;
            out.name = m.name;
            const auto& pbr = m.pbrMetallicRoughness;
            if (pbr.baseColorFactor.size() == 4) {
                out.baseColor = glm::vec3(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]), float(pbr.baseColorFactor[2]));
                out.alpha = float(pbr.baseColorFactor[3]);
            }
            out.metallic = float(pbr.metallicFactor);
            out.roughness = float(pbr.roughnessFactor);
            if (m.emissiveFactor.size() == 3)
                out.emissive = glm::vec3(float(m.emissiveFactor[0]), float(m.emissiveFactor[1]), float(m.emissiveFactor[2]));
            if (auto e = m.extensions.find("KHR_materials_emissive_strength"); e != m.extensions.end() && e->second.Has("emissiveStrength"))
                out.emissive *= float(e->second.Get("emissiveStrength").GetNumberAsDouble());
            if (auto e = m.extensions.find("KHR_materials_specular"); e != m.extensions.end() && e->second.Has("specularFactor"))
                out.specular = float(e->second.Get("specularFactor").GetNumberAsDouble());
            out.baseColorTexture.texture = texture(pbr.baseColorTexture, true, what + " baseColorTexture");
            out.metallicRoughnessTexture.texture = texture(pbr.metallicRoughnessTexture, false, what + " metallicRoughnessTexture");
            out.normalTexture.texture = textureIndex(m.normalTexture.index, m.normalTexture.texCoord, false, what + " normalTexture");
            out.normalTexture.scale = float(m.normalTexture.scale);
            out.emissiveTexture.texture = texture(m.emissiveTexture, true, what + " emissiveTexture");
            if (m.alphaMode == "MASK") {
                out.alphaMode = AlphaMode::Mask;
                out.alphaCutoff = float(m.alphaCutoff);
            } else if (m.alphaMode == "BLEND") {
                out.alphaMode = AlphaMode::Blend;
                mScene.log.push_back("warning: " + what + " has alphaMode BLEND; drawn opaque (deferred shading has no transparency)");
            }
            mScene.materials.push_back(out);
        }
    }

    // glTF's default material, added the first time a primitive has none.
    int defaultMaterial() {
        if (mDefaultMaterial < 0) {
            Material fallback;
            fallback.name = "glTF default";
            fallback.metallic = 1.0f;
            fallback.roughness = 1.0f;
            mScene.materials.push_back(fallback);
            mDefaultMaterial = int(mScene.materials.size() - 1);
        }
        return mDefaultMaterial;
    }

    // ---- nodes ----
    static glm::mat4 localMatrix(const tinygltf::Node& node) {
        if (node.matrix.size() == 16) {
            glm::mat4 m;
            for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[std::size_t(i)]);
            return m;
        }
        glm::mat4 m(1.0f);
        if (node.translation.size() == 3)
            m = glm::translate(m, glm::vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2])));
        if (node.rotation.size() == 4)
            m *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2])));
        if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2])));
        return m;
    }

    void visit(int index, const glm::mat4& parent, int depth) {
        if (index < 0 || index >= int(mModel.nodes.size())) fail("node " + std::to_string(index) + " does not exist");
        if (depth > 256) fail("node " + std::to_string(index) + ": hierarchy deeper than 256 (a cycle?)");
        const tinygltf::Node& node = mModel.nodes[std::size_t(index)];
        const glm::mat4 world = parent * localMatrix(node);
        if (node.mesh >= 0) addMesh(node.mesh, world, index);
        if (node.camera >= 0 && !mCamera) {
            if (node.camera >= int(mModel.cameras.size())) fail("node " + std::to_string(index) + ": camera " + std::to_string(node.camera) + " does not exist");
            mCamera = true;
            mCameraNode = world;
            mCameraIndex = node.camera;
        }
        if (auto e = node.extensions.find("KHR_lights_punctual"); e != node.extensions.end() && e->second.Has("light") && !mLight) {
            const int light = e->second.Get("light").GetNumberAsInt();
            if (light < 0 || light >= int(mModel.lights.size())) fail("node " + std::to_string(index) + ": light " + std::to_string(light) + " does not exist");
            mLight = true;
            mLightNode = world;
            mLightIndex = light;
        }
        for (int child : node.children) visit(child, world, depth + 1);
    }

    void addMesh(int meshIndex, const glm::mat4& world, int nodeIndex) {
        if (meshIndex >= int(mModel.meshes.size())) fail("node " + std::to_string(nodeIndex) + ": mesh " + std::to_string(meshIndex) + " does not exist");
        const tinygltf::Mesh& mesh = mModel.meshes[std::size_t(meshIndex)];
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
        const bool flip = glm::determinant(glm::mat3(world)) < 0.0f;
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& prim = mesh.primitives[p];
            const std::string what = "mesh " + std::to_string(meshIndex) + " ('" + mesh.name + "') primitive " + std::to_string(p);
            if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP && prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
                mScene.log.push_back("warning: " + what + " is not triangles (mode " + std::to_string(prim.mode) + "); skipped");
                continue;
            }
            auto attribute = [&](const char* name) {
                const auto it = prim.attributes.find(name);
                return it == prim.attributes.end() ? -1 : it->second;
            };
            if (attribute("POSITION") < 0) fail(what + " has no POSITION");
            const std::vector<float> positions = readFloats(attribute("POSITION"), 3, what + " POSITION");
            const std::size_t count = positions.size() / 3;
            for (float v : positions)
                if (!std::isfinite(v)) fail(what + " POSITION holds a NaN or infinite coordinate");
            std::vector<float> normals, uvs, tangents;
            if (attribute("NORMAL") >= 0) normals = readFloats(attribute("NORMAL"), 3, what + " NORMAL");
            if (attribute("TEXCOORD_0") >= 0) uvs = readFloats(attribute("TEXCOORD_0"), 2, what + " TEXCOORD_0");
            if (attribute("TANGENT") >= 0) tangents = readFloats(attribute("TANGENT"), 4, what + " TANGENT");
            std::vector<std::uint32_t> indices;
            if (prim.indices >= 0) {
                indices = readIndices(prim.indices, count, what + " indices");
            } else {
                for (std::size_t i = 0; i < count; ++i) indices.push_back(std::uint32_t(i));
            }
            Mesh out;
            out.name = mesh.name.empty() ? what : mesh.name;
            if (prim.material >= int(mModel.materials.size())) fail(what + ": material " + std::to_string(prim.material) + " does not exist");
            out.material = prim.material >= 0 ? prim.material : defaultMaterial();
            out.vertices.resize(count);
            for (std::size_t i = 0; i < count; ++i) {
                Vertex& v = out.vertices[i];
                v.position = glm::vec3(world * glm::vec4(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2], 1.0f));
                if (!normals.empty()) {
                    const glm::vec3 n = normalMatrix * glm::vec3(normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2]);
                    v.normal = glm::dot(n, n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 1, 0);
                }
                if (!uvs.empty()) v.uv = glm::vec2(uvs[i * 2], uvs[i * 2 + 1]);
                if (!tangents.empty()) {
                    const glm::vec3 t = glm::mat3(world) * glm::vec3(tangents[i * 4], tangents[i * 4 + 1], tangents[i * 4 + 2]);
                    v.tangent = glm::vec4(glm::dot(t, t) > 0.0f ? glm::normalize(t) : glm::vec3(1, 0, 0), tangents[i * 4 + 3] < 0 ? -1.0f : 1.0f);
                }
            }
            // Triangles from lists, strips and fans; counter-clockwise after a mirroring transform too.
            for (std::size_t i = 0; i + 2 < indices.size(); i += (prim.mode == TINYGLTF_MODE_TRIANGLES ? 3 : 1)) {
                std::uint32_t a = indices[i], b = indices[i + 1], c = indices[i + 2];
                if (prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP && (i % 2 == 1)) std::swap(a, b);
                if (prim.mode == TINYGLTF_MODE_TRIANGLE_FAN) {
                    a = indices[0];
                    b = indices[i + 1];
                    c = indices[i + 2];
                }
                if (flip) std::swap(b, c);
                out.indices.insert(out.indices.end(), {a, b, c});
            }
            if (normals.empty()) flatNormals(out);
            if (tangents.empty() && mScene.materials[std::size_t(out.material)].normalTexture.texture >= 0) generateTangents(out);
            mScene.meshes.push_back(std::move(out));
        }
    }

    // glTF: without NORMAL, flat shading. Vertices are split per triangle.
    static void flatNormals(Mesh& mesh) {
        std::vector<Vertex> vertices;
        std::vector<std::uint32_t> indices;
        for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            Vertex a = mesh.vertices[mesh.indices[i]], b = mesh.vertices[mesh.indices[i + 1]], c = mesh.vertices[mesh.indices[i + 2]];
            glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
            n = glm::dot(n, n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 1, 0);
            for (Vertex* v : {&a, &b, &c}) {
                v->normal = n;
                indices.push_back(std::uint32_t(vertices.size()));
                vertices.push_back(*v);
            }
        }
        mesh.vertices = std::move(vertices);
        mesh.indices = std::move(indices);
    }

    // ---- camera and light ----
    void chooseCamera() {
        const Bounds bounds = mScene.bounds();
        if (mCamera && mModel.cameras[std::size_t(mCameraIndex)].type == "perspective") {
            const tinygltf::PerspectiveCamera& p = mModel.cameras[std::size_t(mCameraIndex)].perspective;
            Camera c;
            c.position = glm::vec3(mCameraNode * glm::vec4(0, 0, 0, 1));
            c.target = c.position + glm::normalize(glm::vec3(mCameraNode * glm::vec4(0, 0, -1, 0)));
            c.up = glm::normalize(glm::vec3(mCameraNode * glm::vec4(0, 1, 0, 0)));
            c.yfov = float(p.yfov);
            c.znear = float(p.znear > 0 ? p.znear : 0.01);
            c.zfar = p.zfar > p.znear ? float(p.zfar) : c.znear + 20.0f * (glm::length(bounds.center() - c.position) + bounds.radius());
            mScene.camera = c;
            mScene.log.push_back("camera: the file's camera " + std::to_string(mCameraIndex));
        } else {
            mScene.camera = frameCamera(bounds);
            mScene.log.push_back("camera: none in the file; one that frames the scene");
        }
    }

    void chooseLight() {
        const Bounds bounds = mScene.bounds();
        if (mLight) {
            const tinygltf::Light& l = mModel.lights[std::size_t(mLightIndex)];
            Light out;
            out.position = glm::vec3(mLightNode * glm::vec4(0, 0, 0, 1));
            out.direction = glm::normalize(glm::vec3(mLightNode * glm::vec4(0, 0, -1, 0)));
            if (l.color.size() == 3) out.color = glm::vec3(float(l.color[0]), float(l.color[1]), float(l.color[2]));
            out.intensity = float(l.intensity);
            if (l.type == "directional") out.type = LightKind::Directional;
            else if (l.type == "point") out.type = LightKind::Point;
            else {
                out.type = LightKind::Spot;
                out.innerAngle = float(l.spot.innerConeAngle);
                out.outerAngle = float(std::max(l.spot.outerConeAngle, l.spot.innerConeAngle + 1e-3));
            }
            mScene.light = out;
            mScene.log.push_back(std::string("light: the file's KHR_lights_punctual ") + l.type + " light " + std::to_string(mLightIndex) +
                                 " (intensities read as W/sr and W/m²)");
            return;
        }
        // The brightest surface with a constant emissive factor stands in: a wide spot just in front of it.
        int best = -1;
        double bestPower = 0.0;
        glm::vec3 bestCentre(0.0f), bestNormal(0.0f);
        for (std::size_t i = 0; i < mScene.meshes.size(); ++i) {
            const Mesh& mesh = mScene.meshes[i];
            const Material& m = mScene.materials[std::size_t(mesh.material)];
            if (m.emissiveTexture.texture >= 0 || std::max({m.emissive.x, m.emissive.y, m.emissive.z}) <= 0.0f) continue;
            double area = 0.0;
            glm::dvec3 centre(0.0), normal(0.0);
            for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
                const glm::vec3 a = mesh.vertices[mesh.indices[t]].position, b = mesh.vertices[mesh.indices[t + 1]].position,
                                c = mesh.vertices[mesh.indices[t + 2]].position;
                const glm::vec3 n = mesh.vertices[mesh.indices[t]].normal + mesh.vertices[mesh.indices[t + 1]].normal +
                                    mesh.vertices[mesh.indices[t + 2]].normal;
                const double triangleArea = 0.5 * double(glm::length(glm::cross(b - a, c - a)));
                area += triangleArea;
                centre += glm::dvec3((a + b + c) / 3.0f) * triangleArea;
                normal += glm::dvec3(n) * triangleArea;
            }
            if (area <= 0.0) continue;
            const double power = 3.14159265358979 * double(std::max({m.emissive.x, m.emissive.y, m.emissive.z})) * area;
            // A closed emitter (a slab) has normals that cancel: take the face that looks at the scene centre.
            glm::vec3 n = glm::length(normal) > 1e-6 * area ? glm::normalize(glm::vec3(normal)) : glm::vec3(0.0f);
            const glm::vec3 c = glm::vec3(centre / area);
            if (glm::length(n) < 0.5f || glm::dot(n, bounds.center() - c) < 0.0f) {
                const glm::vec3 towards = bounds.center() - c;
                const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
                n = glm::vec3(0.0f);
                float bestDot = 0.0f;
                for (const glm::vec3& a : axes)
                    for (float sign : {-1.0f, 1.0f})
                        if (glm::dot(a * sign, towards) > bestDot) bestDot = glm::dot(a * sign, towards), n = a * sign;
                if (bestDot <= 0.0f) n = glm::vec3(0, -1, 0);
            }
            if (power > bestPower) best = int(i), bestPower = power, bestCentre = c, bestNormal = n;
        }
        if (best >= 0) {
            Mesh& emitter = mScene.meshes[std::size_t(best)];
            const Material& m = mScene.materials[std::size_t(emitter.material)];
            emitter.castsShadow = false;
            // Offset past the emitter itself (its extent along the normal).
            float thickness = 0.0f;
            for (const Vertex& v : emitter.vertices) thickness = std::max(thickness, glm::dot(v.position - bestCentre, bestNormal));
            Light out;
            out.type = LightKind::Spot;
            out.position = bestCentre + bestNormal * (thickness + 1e-3f * bounds.radius());
            out.direction = bestNormal;
            out.innerAngle = 1.2f;
            out.outerAngle = 1.3963f;  // 80°
            const float peak = std::max({m.emissive.x, m.emissive.y, m.emissive.z});
            out.color = m.emissive / peak;
            // The emitter's power π·L·A spread over the cone's solid angle 2π(1 − cos 80°).
            out.intensity = float(bestPower / (2.0 * 3.14159265358979 * (1.0 - std::cos(double(out.outerAngle)))));
            mScene.light = out;
            mScene.log.push_back("light: no KHR_lights_punctual light; a spot light (80 degree cone, " +
                                 std::to_string(int(bestPower)) + " W) in front of emissive mesh '" + emitter.name +
                                 "', which is kept out of the shadow map and the RSM");
            return;
        }
        mScene.light = frameLight(bounds);
        mScene.log.push_back("light: no light and no constant emitter in the file; a default spot light that frames the scene");
    }

    std::string mPath;
    tinygltf::Model mModel;
    Scene mScene;
    std::map<std::pair<int, bool>, int> mTextures;
    int mDefaultMaterial = -1;
    bool mCamera = false, mLight = false;
    glm::mat4 mCameraNode{1.0f}, mLightNode{1.0f};
    int mCameraIndex = -1, mLightIndex = -1;
};

}  // namespace

Scene loadGltf(const std::string& path) { return Loader(path).load(); }

}  // namespace engine
