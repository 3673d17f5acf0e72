// glTF 2.0 (.gltf, .glb) through tinygltf: meshes with their node hierarchy, metallic-roughness materials
// with textures, KHR_materials_specular, KHR_lights_punctual, cameras. Every error names the file and the
// element at fault, and nothing the file says is trusted before it is checked.
#include "scene/scene.h"

#include "scene/gltf_document.h"

#include <stb_image.h>
#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <functional>
#include <limits>
#include <new>
#include <sstream>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <tuple>

namespace engine {

namespace {

// Whether any of the material's textures is sampled at UV set `set`.
bool usesUvSet(const Material& m, int set) {
    for (const TextureRef* ref :
         {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture, &m.emissiveTexture})
        if (ref->texture >= 0 && ref->texCoord == set) return true;
    return false;
}

namespace fs = std::filesystem;

// File access for tinygltf confined to the scene file's folder (GltfOptions::allowOutsideAssets lifts it).
// tinygltf joins a uri (already percent-decoded) to the scene's folder, then to the working directory; every
// candidate is resolved with symbolic links followed before it is read.
class ConfinedFiles {
public:
    // The folder is the one the path names, its final symlink not followed: a scene reached through a link
    // in another folder reads the .bin beside the link, as its uris say.
    ConfinedFiles(const std::string& scenePath, bool allowOutside, const nlohmann::json& document)
        : mAllowOutside(allowOutside) {
        std::error_code ec;
        const fs::path given = fs::absolute(scenePath, ec).lexically_normal();
        mScene = fs::weakly_canonical(given, ec);
        mFolder = fs::weakly_canonical(given.parent_path(), ec);
        mGivenFolder = given.parent_path().string();
        // A buffer file may be longer than its byteLength (the spec allows it; tinygltf wants them equal):
        // such a file is read up to byteLength.
        if (document.contains("buffers") && document["buffers"].is_array())
            for (const auto& b : document["buffers"])
                if (b.is_object() && b.contains("uri") && b["uri"].is_string() && b.contains("byteLength") &&
                    b["byteLength"].is_number_unsigned() && b["uri"].get<std::string>().rfind("data:", 0) != 0)
                    mBufferBytes[fs::weakly_canonical(given.parent_path() / percentDecoded(b["uri"].get<std::string>()),
                                                      ec)] = b["byteLength"].get<std::size_t>();
    }
    const std::string& folder() const { return mGivenFolder; }
    tinygltf::FsCallbacks callbacks() {
        tinygltf::FsCallbacks c;
        c.FileExists = [](const std::string& path, void*) {
            std::error_code ec;
            return fs::is_regular_file(path, ec);
        };
        c.ExpandFilePath = [](const std::string& path, void*) { return path; };  // no ~ or $VAR expansion
        c.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& path, void* self) {
            return static_cast<ConfinedFiles*>(self)->read(out, err, path);
        };
        c.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
            if (err) *err += "the loader writes no files";
            return false;
        };
        c.user_data = this;
        return c;
    }

private:
    bool inside(const fs::path& path) const {
        const auto mismatch = std::mismatch(mFolder.begin(), mFolder.end(), path.begin(), path.end());
        return mismatch.first == mFolder.end();
    }
    bool read(std::vector<unsigned char>* out, std::string* err, const std::string& path) {
        std::error_code ec;
        const fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
        if (!mAllowOutside && resolved != mScene && !inside(resolved)) {
            if (err)
                *err += "'" + path + "' resolves to '" + resolved.string() + "', outside the scene's folder '" +
                        mFolder.string() + "' (slc_render --allow-outside-assets reads it anyway)";
            return false;
        }
        if (!tinygltf::ReadWholeFile(out, err, resolved.string(), nullptr)) return false;
        if (auto found = mBufferBytes.find(resolved); found != mBufferBytes.end() && out->size() > found->second)
            out->resize(found->second);
        return true;
    }
    // A uri's %XX escapes decoded, as tinygltf decodes them before it reads a file.
    static std::string percentDecoded(const std::string& uri) {
        std::string out;
        for (std::size_t i = 0; i < uri.size(); ++i) {
            if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
                std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
                out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
                i += 2;
            } else {
                out += uri[i];
            }
        }
        return out;
    }

    bool mAllowOutside;
    fs::path mScene, mFolder;
    std::string mGivenFolder;
    std::map<fs::path, std::size_t> mBufferBytes;  // buffer files by resolved path: their byteLength
};

// Checked size arithmetic: a sum that wraps around is an error, not a small number.
bool addOverflows(std::size_t a, std::size_t b, std::size_t& sum) { return __builtin_add_overflow(a, b, &sum); }

std::string number(double v) {
    std::ostringstream text;
    text << v;
    return text.str();
}

class Loader {
public:
    Loader(std::string path, const GltfOptions& options) : mPath(std::move(path)), mOptions(options) {}

    Scene load() {
        try {
            return loadChecked();
        } catch (const std::bad_alloc&) {
            fail("out of memory while loading (a buffer, an image or a mesh is too large)");
        }
    }

private:
    // tinygltf would decode every image while it parses: an image no texture uses (an MSFT_texture_dds
    // alternative), each of many entries pointing at one file, a BMP that declares 16384² in 70 bytes. It
    // keeps the encoded bytes instead (as_is), and textureIndex decodes what a texture uses, once, within
    // the limits.
    static bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                                 const unsigned char* bytes, int size, void*) {
        image->image.assign(bytes, bytes + size);
        image->as_is = true;
        return true;
    }

    Scene loadChecked() {
        GltfDocument document;
        try {
            document = readGltfDocument(mPath);
        } catch (const std::runtime_error& e) {
            fail(e.what());
        }
        // readGltfDocument refused a file that needs an extension the loader lacks (Draco's accessors have no
        // bufferView, KTX2 images no PNG) before anything else: the parser would trip on what it cannot read.
        detachIndicesWithoutABufferView(document);
        dropImagesNoTextureUses(document);
        tinygltf::TinyGLTF gltf;
        ConfinedFiles files(mPath, mOptions.allowOutsideAssets, document.json);
        gltf.SetFsCallbacks(files.callbacks());
        gltf.SetImageLoader(&keepEncodedImage, nullptr);
        std::string error, warning;
        // The parser reads the checked bytes from memory, with uris relative to the folder the path names
        // (a scene reached through a symlink finds its .bin beside the link).
        const std::string folder = files.folder();
        bool ok = false;
        if (document.binary) {
            const std::string glb = minimalGlb(document);
            ok =
                gltf.LoadBinaryFromMemory(&mModel, &error, &warning, reinterpret_cast<const unsigned char*>(glb.data()),
                                          unsigned(glb.size()), folder);
        } else {
            ok = gltf.LoadASCIIFromString(&mModel, &error, &warning, document.jsonText.data(),
                                          unsigned(document.jsonText.size()), folder);
        }
        if (!ok) fail("cannot load: " + (error.empty() ? std::string("unknown tinygltf error") : trim(error)));
        if (!warning.empty()) logParserWarnings(warning);
        // Once, not per element: what the file uses that the loader does not read (README's extension list).
        std::string ignored;
        for (const std::string& ext : mModel.extensionsUsed)
            if (!kReadGltfExtensions.count(ext)) ignored += (ignored.empty() ? "" : ", ") + ext;
        if (!ignored.empty()) mScene.log.push_back("warning: the file uses extensions this loader ignores: " + ignored);
        const std::size_t slash = mPath.find_last_of('/');
        mScene.name = slash == std::string::npos ? mPath : mPath.substr(slash + 1);
        loadMaterials();
        int sceneIndex = mModel.defaultScene >= 0 ? mModel.defaultScene : 0;
        if (mModel.scenes.empty()) fail("no scene");
        if (sceneIndex >= int(mModel.scenes.size())) fail("scene " + std::to_string(sceneIndex) + " does not exist");
        checkTrees(sceneIndex);
        for (int node : mModel.scenes[std::size_t(sceneIndex)].nodes) visit(node, glm::dmat4(1.0));
        if (mScene.meshes.empty()) fail("the scene has no triangle mesh");
        logWarnings();
        chooseCamera();
        chooseLight();
        return std::move(mScene);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(mPath + ": " + what); }
    // ---- the log ----
    // A problem that many elements share is one line, not one per element (Sponza gave about 100 lines):
    // "warning: <problem>: <element>, <element>, <element> and N more (M in all)", in first-seen order.
    static constexpr std::size_t kLoggedElements = 3;
    // tinygltf's distinct warning lines logged; the rest are counted.
    static constexpr std::size_t kLoggedParserLines = 8;
    void warn(const std::string& problem, const std::string& element) {
        auto [it, fresh] = mWarnings.try_emplace(problem);
        if (fresh) mWarningOrder.push_back(problem);
        if (std::find(it->second.begin(), it->second.end(), element) == it->second.end()) it->second.push_back(element);
    }
    void logWarnings() {
        for (const std::string& problem : mWarningOrder) {
            const std::vector<std::string>& elements = mWarnings[problem];
            std::string line = "warning: " + problem + ": ";
            for (std::size_t i = 0; i < std::min(elements.size(), kLoggedElements); ++i)
                line += (i ? ", " : "") + elements[i];
            if (elements.size() > kLoggedElements)
                line += " and " + std::to_string(elements.size() - kLoggedElements) + " more (" +
                        std::to_string(elements.size()) + " in all)";
            mScene.log.push_back(line);
        }
    }
    // The parser's warnings, one per line: repeated lines once with their count, at most kLoggedParserLines.
    void logParserWarnings(const std::string& text) {
        std::vector<std::pair<std::string, int>> lines;
        for (std::size_t start = 0; start < text.size();) {
            std::size_t end = text.find('\n', start);
            if (end == std::string::npos) end = text.size();
            const std::string line = trim(text.substr(start, end - start));
            start = end + 1;
            if (line.empty()) continue;
            auto found = std::find_if(lines.begin(), lines.end(), [&](const auto& l) { return l.first == line; });
            if (found == lines.end()) lines.emplace_back(line, 1);
            else
                ++found->second;
        }
        for (std::size_t i = 0; i < std::min(lines.size(), kLoggedParserLines); ++i)
            mScene.log.push_back("tinygltf: " + lines[i].first +
                                 (lines[i].second > 1 ? " (" + std::to_string(lines[i].second) + " times)" : ""));
        if (lines.size() > kLoggedParserLines)
            mScene.log.push_back("tinygltf: and " + std::to_string(lines.size() - kLoggedParserLines) +
                                 " more distinct warnings");
    }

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
        if (have != components)
            fail(name + " has " + std::to_string(have) + " components, expected " + std::to_string(components));
        if (a.count > kMaxAccessorElements)
            fail(name + " has " + std::to_string(a.count) + " elements, more than the loader's limit of " +
                 std::to_string(kMaxAccessorElements));
        chargeGeometry(a.count * std::size_t(components) * sizeof(float), name);
        std::vector<float> out(a.count * std::size_t(components), 0.0f);
        auto convert = [&](const unsigned char* p, int type) -> float {
            switch (type) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                    float v;
                    std::memcpy(&v, p, 4);
                    return v;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                    return a.normalized ? float(*p) / 255.0f : float(*p);
                case TINYGLTF_COMPONENT_TYPE_BYTE: {
                    const auto v = float(std::int8_t(*p));
                    return a.normalized ? std::max(v / 127.0f, -1.0f) : v;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                    std::uint16_t v;
                    std::memcpy(&v, p, 2);
                    return a.normalized ? float(v) / 65535.0f : float(v);
                }
                case TINYGLTF_COMPONENT_TYPE_SHORT: {
                    std::int16_t v;
                    std::memcpy(&v, p, 2);
                    return a.normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
                    std::uint32_t v;
                    std::memcpy(&v, p, 4);
                    return float(v);
                }
            }
            fail(name + " has an unknown component type " + std::to_string(type));
        };
        if (a.bufferView >= 0)
            readElements(a.bufferView, a.byteOffset, a.count, a.componentType, components, name,
                         [&](std::size_t i, const unsigned char* p, int size) {
                             for (int c = 0; c < components; ++c)
                                 out[i * std::size_t(components) + std::size_t(c)] =
                                     convert(p + c * size, a.componentType);
                         });
        readSparse(a, components, name, [&](std::uint32_t target, const unsigned char* p, int size) {
            for (int c = 0; c < components; ++c)
                out[std::size_t(target) * std::size_t(components) + std::size_t(c)] =
                    convert(p + c * size, a.componentType);
        });
        return out;
    }

    // An accessor's sparse substitutions, each value (of `components` components) with its target element,
    // checked against the accessor's count; nothing without sparse.
    void readSparse(const tinygltf::Accessor& a, int components, const std::string& name,
                    const std::function<void(std::uint32_t, const unsigned char*, int)>& each) const {
        if (!a.sparse.isSparse) return;
        if (a.sparse.count < 0 || std::size_t(a.sparse.count) > a.count)
            fail(name + " has " + std::to_string(a.sparse.count) + " sparse values for " + std::to_string(a.count) +
                 " elements");
        std::vector<std::uint32_t> targets;
        readElements(a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset), std::size_t(a.sparse.count),
                     a.sparse.indices.componentType, 1, name + " sparse indices",
                     [&](std::size_t, const unsigned char* p, int size) {
                         std::uint32_t v = 0;
                         std::memcpy(&v, p, std::size_t(size));  // little-endian, as glTF
                         targets.push_back(v);
                     });
        std::size_t k = 0;
        readElements(a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset), std::size_t(a.sparse.count),
                     a.componentType, components, name + " sparse values",
                     [&](std::size_t, const unsigned char* p, int size) {
                         const std::uint32_t target = targets.at(k++);
                         if (target >= a.count)
                             fail(name + " sparse index " + std::to_string(target) + " is out of range");
                         each(target, p, size);
                     });
    }

    void readElements(int viewIndex, std::size_t offset, std::size_t count, int componentType, int components,
                      const std::string& name,
                      const std::function<void(std::size_t, const unsigned char*, int)>& each) const {
        if (viewIndex < 0 || viewIndex >= int(mModel.bufferViews.size()))
            fail(name + ": bufferView " + std::to_string(viewIndex) + " does not exist");
        const tinygltf::BufferView& view = mModel.bufferViews[std::size_t(viewIndex)];
        if (view.buffer < 0 || view.buffer >= int(mModel.buffers.size()))
            fail(name + ": buffer " + std::to_string(view.buffer) + " does not exist");
        const tinygltf::Buffer& buffer = mModel.buffers[std::size_t(view.buffer)];
        const int size = tinygltf::GetComponentSizeInBytes(std::uint32_t(componentType));
        if (size <= 0) fail(name + ": unknown component type " + std::to_string(componentType));
        const std::size_t element = std::size_t(size) * std::size_t(components);
        const std::string viewName = "bufferView " + std::to_string(viewIndex);
        if (view.byteStride > 0 && view.byteStride < element)
            fail(name + ": " + viewName + " has byteStride " + std::to_string(view.byteStride) + ", less than its " +
                 std::to_string(element) + "-byte elements");
        const std::size_t stride = view.byteStride > 0 ? view.byteStride : element;
        std::size_t viewEnd = 0;
        if (addOverflows(view.byteOffset, view.byteLength, viewEnd) || viewEnd > buffer.data.size())
            fail(name + ": " + viewName + " (offset " + std::to_string(view.byteOffset) + ", length " +
                 std::to_string(view.byteLength) + ") runs past buffer " + std::to_string(view.buffer) + " of " +
                 std::to_string(buffer.data.size()) + " bytes");
        // The last element ends at offset + stride·(count − 1) + element ≤ byteLength, checked without a wrap:
        // count − 1 ≤ (byteLength − offset − element) / stride.
        if (count > 0 && (offset > view.byteLength || element > view.byteLength - offset ||
                          count - 1 > (view.byteLength - offset - element) / stride))
            fail(name + ": " + std::to_string(count) + " elements from byte " + std::to_string(offset) + " (stride " +
                 std::to_string(stride) + ") run past " + viewName + " (" + std::to_string(view.byteLength) +
                 " bytes)");
        const unsigned char* base = buffer.data.data() + view.byteOffset + offset;
        for (std::size_t i = 0; i < count; ++i) each(i, base + i * stride, size);
    }

    std::vector<std::uint32_t> readIndices(int index, std::size_t vertexCount, const std::string& what) const {
        if (index < 0 || index >= int(mModel.accessors.size()))
            fail("accessor " + std::to_string(index) + " (" + what + ") does not exist");
        const tinygltf::Accessor& a = mModel.accessors[std::size_t(index)];
        const std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
        if (a.type != TINYGLTF_TYPE_SCALAR) fail(name + " is not SCALAR");
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(name + " has component type " + std::to_string(a.componentType) + "; indices must be unsigned");
        if (a.count > kMaxAccessorElements)
            fail(name + " has " + std::to_string(a.count) + " indices, more than the loader's limit of " +
                 std::to_string(kMaxAccessorElements));
        chargeGeometry(a.count * sizeof(std::uint32_t), name);
        auto unsignedAt = [](const unsigned char* p, int size) {
            std::uint32_t v = 0;
            std::memcpy(&v, p, std::size_t(size));  // little-endian, as glTF
            return v;
        };
        // Without a bufferView the indices start as zeros (glTF allows it, with sparse substitutions).
        std::vector<std::uint32_t> out(a.count, 0u);
        if (a.bufferView >= 0)
            readElements(a.bufferView, a.byteOffset, a.count, a.componentType, 1, name,
                         [&](std::size_t i, const unsigned char* p, int size) { out[i] = unsignedAt(p, size); });
        readSparse(a, 1, name,
                   [&](std::uint32_t target, const unsigned char* p, int size) { out[target] = unsignedAt(p, size); });
        for (std::uint32_t v : out)
            if (v >= vertexCount)
                fail(name + " holds index " + std::to_string(v) + ", out of range for " + std::to_string(vertexCount) +
                     " vertices");
        return out;
    }

    // glTF allows an index accessor without a bufferView (zeros and sparse substitutions); tinygltf 2.7
    // refuses the primitive ("invalid bufferView"). Such a primitive's "indices" is taken out of the JSON the
    // parser reads and kept here, and addMesh reads the accessor itself. Files without one pass unchanged.
    void detachIndicesWithoutABufferView(GltfDocument& document) {
        nlohmann::json& j = document.json;
        if (!j.contains("meshes") || !j["meshes"].is_array() || !j.contains("accessors") || !j["accessors"].is_array())
            return;
        bool changed = false;
        for (std::size_t m = 0; m < j["meshes"].size(); ++m) {
            nlohmann::json& mesh = j["meshes"][m];
            if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
            for (std::size_t p = 0; p < mesh["primitives"].size(); ++p) {
                nlohmann::json& prim = mesh["primitives"][p];
                if (!prim.is_object() || !prim.contains("indices")) continue;
                const std::size_t accessor =
                    prim["indices"].get<std::size_t>();  // an index: gltf_document.h checked it
                if (accessor >= j["accessors"].size() || !j["accessors"][accessor].is_object() ||
                    j["accessors"][accessor].contains("bufferView"))
                    continue;
                mDetachedIndices[{int(m), int(p)}] = int(accessor);
                prim.erase("indices");
                changed = true;
            }
        }
        if (changed) document.jsonText = j.dump();
    }

    // tinygltf reads every image's file while it parses, also those no texture's source names (Sponza's
    // 56 MB of MSFT_texture_dds alternatives, the extension's own `source`), and warns of each one absent:
    // such an image becomes a one-byte data uri it never decodes (textureIndex decodes only textures'
    // sources), keeping every image's index and name.
    void dropImagesNoTextureUses(GltfDocument& document) {
        nlohmann::json& j = document.json;
        if (!j.contains("images") || !j["images"].is_array()) return;
        std::vector<bool> used(j["images"].size(), false);
        if (j.contains("textures") && j["textures"].is_array())
            for (const nlohmann::json& t : j["textures"])
                if (t.is_object() && t.contains("source") && t["source"].is_number_unsigned() &&
                    t["source"].get<std::size_t>() < used.size())
                    used[t["source"].get<std::size_t>()] = true;
        bool changed = false;
        for (std::size_t i = 0; i < used.size(); ++i) {
            nlohmann::json& image = j["images"][i];
            if (used[i] || !image.is_object() || !image.contains("uri")) continue;
            nlohmann::json standIn = {{"uri", "data:application/octet-stream;base64,AA=="}};
            if (image.contains("name")) standIn["name"] = image["name"];
            image = std::move(standIn);
            changed = true;
        }
        if (changed) document.jsonText = j.dump();
    }

    // Every accessor the loader decodes, and every vertex it builds, is charged here: a 2 KB file whose
    // sparse accessor declares 16 Mi vertices took 3.4 GB. Past GltfOptions::geometryBytes
    // (kMaxGeometryBytes) loading fails naming the element, before its memory is taken.
    void chargeGeometry(std::size_t bytes, const std::string& name) const {
        const std::size_t budget = mOptions.geometryBytes ? mOptions.geometryBytes : kMaxGeometryBytes;
        if (bytes > budget || mGeometryBytes > budget - bytes)
            fail(name + ": decoding its " + std::to_string(bytes) +
                 " bytes would bring the scene's decoded accessors to " + std::to_string(mGeometryBytes + bytes) +
                 " bytes, past the budget of " + std::to_string(budget) + " bytes (GltfOptions::geometryBytes)");
        mGeometryBytes += bytes;
    }

    // A number the file gives for a physical quantity: finite and in [lo, hi], else an error naming it.
    double physical(double v, const std::string& what, double lo = 0.0, double hi = kMaxPhysicalValue) const {
        if (!(std::isfinite(v) && v >= lo && v <= hi))
            fail(what + " is " + number(v) + "; it must be a finite number in [" + number(lo) + ", " + number(hi) +
                 "]");
        return v;
    }

    // ---- materials and textures ----
    TextureRef texture(const tinygltf::TextureInfo& info, bool srgb, const std::string& what) {
        return textureRef(info.index, info.texCoord, info.extensions, srgb, what);
    }
    // A material's texture slot with its KHR_texture_transform (offset, rotation, scale, texCoord).
    TextureRef textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions, bool srgb,
                          const std::string& what) {
        TextureRef ref;
        const auto e = extensions.find("KHR_texture_transform");
        if (index >= 0 && e != extensions.end() && e->second.IsObject()) {
            const tinygltf::Value& t = e->second;
            const std::string where = what + " KHR_texture_transform";
            auto pair = [&](const char* key, double fallback) {
                glm::dvec2 v(fallback);
                if (!t.Has(key)) return v;
                const tinygltf::Value& a = t.Get(key);
                if (!a.IsArray() || a.ArrayLen() != 2) fail(where + " " + key + " is not two numbers");
                for (int i = 0; i < 2; ++i)
                    v[i] = physical(a.Get(i).GetNumberAsDouble(), where + " " + key, -kMaxPhysicalValue);
                return v;
            };
            const glm::dvec2 offset = pair("offset", 0.0), scale = pair("scale", 1.0);
            const double rotation = t.Has("rotation") ? physical(t.Get("rotation").GetNumberAsDouble(),
                                                                 where + " rotation", -kMaxPhysicalValue)
                                                      : 0.0;
            // Translation × rotation × scale, the rotation as the sample models (TextureTransformTest,
            // TextureTransformMultiTest), three.js and CesiumGltf take it: u' = u cos r + v sin r,
            // v' = v cos r − u sin r, columns (cos, −sin) and (sin, cos). The extension README's GLSL
            // listing turns the other way, which the models show as wrong (glTF's issue tracker knows it).
            const double c = std::cos(rotation), sn = std::sin(rotation);
            ref.uvLinear = glm::mat2(glm::dmat2(c, -sn, sn, c) * glm::dmat2(scale.x, 0.0, 0.0, scale.y));
            ref.uvOffset = glm::vec2(offset);
            if (t.Has("texCoord")) {
                if (!t.Get("texCoord").IsInt() || t.Get("texCoord").GetNumberAsInt() < 0)
                    fail(where + " texCoord is not a set index");
                texCoord = t.Get("texCoord").GetNumberAsInt();
            }
        }
        ref.texture = textureIndex(index, texCoord, srgb, what);
        ref.texCoord = texCoord > kMaxUvSet ? 0 : texCoord;
        return ref;
    }
    int textureIndex(int index, int texCoord, bool srgb, const std::string& what) {
        if (index < 0) return -1;
        if (index >= int(mModel.textures.size())) fail(what + ": texture " + std::to_string(index) + " does not exist");
        if (texCoord > kMaxUvSet)
            warn("TEXCOORD_" + std::to_string(texCoord) + " is not loaded, TEXCOORD_0 used", what);
        const tinygltf::Texture& t = mModel.textures[std::size_t(index)];
        if (t.source < 0 || t.source >= int(mModel.images.size()))
            fail("texture " + std::to_string(index) + ": image " + std::to_string(t.source) + " does not exist");
        // Textures that share an image and a sampler share the scene's texture (64 textures on one PNG were
        // 64 decoded copies).
        const auto key = std::make_tuple(t.source, t.sampler, srgb);
        if (auto found = mTextures.find(key); found != mTextures.end()) return found->second;
        Texture out = decodeImage(t.source);
        out.srgb = srgb;
        if (t.sampler >= int(mModel.samplers.size()))
            fail("texture " + std::to_string(index) + ": sampler " + std::to_string(t.sampler) + " does not exist");
        if (t.sampler >= 0) {
            const tinygltf::Sampler& s = mModel.samplers[std::size_t(t.sampler)];
            checkSampler(s, "texture " + std::to_string(index) + " sampler " + std::to_string(t.sampler));
            out.wrapS = s.wrapS;
            out.wrapT = s.wrapT;
            if (s.minFilter > 0) out.minFilter = s.minFilter;
            if (s.magFilter > 0) out.magFilter = s.magFilter;
        }
        mScene.textures.push_back(std::move(out));
        return mTextures[key] = int(mScene.textures.size() - 1);
    }

    // Image `source` decoded to RGBA8: a PNG or a JPEG (the formats glTF allows without an extension), its
    // declared size checked against kMaxTextureSize and the scene's budget before a byte is decoded.
    Texture decodeImage(int source) {
        const tinygltf::Image& image = mModel.images[std::size_t(source)];
        const std::string what =
            "image " + std::to_string(source) + (image.uri.empty() ? std::string() : " ('" + image.uri + "')");
        const std::vector<unsigned char>& bytes = image.image;
        if (bytes.empty()) {
            if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0)
                fail(what + ": its file was not found or could not be read");
            fail(what + " has no data");
        }
        static const unsigned char kPng[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A}, kJpeg[] = {0xFF, 0xD8, 0xFF};
        auto startsWith = [&](const unsigned char* magic, std::size_t n) {
            return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
        };
        if (!startsWith(kPng, sizeof kPng) && !startsWith(kJpeg, sizeof kJpeg))
            fail(what + ": not a PNG or a JPEG (the image formats glTF allows)");
        const int size = int(std::min<std::size_t>(bytes.size(), std::size_t(std::numeric_limits<int>::max())));
        int width = 0, height = 0, channels = 0;
        if (!stbi_info_from_memory(bytes.data(), size, &width, &height, &channels))
            fail(what + ": cannot read its header (" + std::string(stbi_failure_reason()) + ")");
        if (width > kMaxTextureSize || height > kMaxTextureSize)
            fail(what + " declares " + std::to_string(width) + "x" + std::to_string(height) + " texels, larger than " +
                 std::to_string(kMaxTextureSize) + " texels per side (refused before decoding)");
        const std::size_t rgbaBytes = std::size_t(width) * std::size_t(height) * 4;
        const std::size_t budget = mOptions.textureBytes ? mOptions.textureBytes : kMaxTextureBytes;
        if (mTextureBytes + rgbaBytes > budget)
            fail(what + ": its " + std::to_string(width) + "x" + std::to_string(height) +
                 " texels would bring the scene's decoded textures to " + std::to_string(mTextureBytes + rgbaBytes) +
                 " bytes, past the budget of " + std::to_string(budget) + " bytes (GltfOptions::textureBytes)");
        int w = 0, h = 0, n = 0;
        std::unique_ptr<unsigned char, decltype(&stbi_image_free)> pixels(
            stbi_load_from_memory(bytes.data(), size, &w, &h, &n, 4), &stbi_image_free);
        if (!pixels || w != width || h != height)
            fail(what + ": cannot decode (" + std::string(stbi_failure_reason()) + "; truncated?)");
        mTextureBytes += rgbaBytes;
        Texture out;
        out.name = image.name.empty() ? image.uri : image.name;
        out.width = w;
        out.height = h;
        out.rgba.assign(pixels.get(), pixels.get() + rgbaBytes);
        return out;
    }

    // glTF's sampler enums (GL's values); anything else would be a GL error at the first draw.
    void checkSampler(const tinygltf::Sampler& s, const std::string& what) const {
        const std::set<int> wraps = {TINYGLTF_TEXTURE_WRAP_REPEAT, TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE,
                                     TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT};
        const std::set<int> minFilters = {-1,
                                          TINYGLTF_TEXTURE_FILTER_NEAREST,
                                          TINYGLTF_TEXTURE_FILTER_LINEAR,
                                          TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST,
                                          TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST,
                                          TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR,
                                          TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR};
        const std::set<int> magFilters = {-1, TINYGLTF_TEXTURE_FILTER_NEAREST, TINYGLTF_TEXTURE_FILTER_LINEAR};
        if (!wraps.count(s.wrapS)) fail(what + ": wrapS " + std::to_string(s.wrapS) + " is not a glTF wrap mode");
        if (!wraps.count(s.wrapT)) fail(what + ": wrapT " + std::to_string(s.wrapT) + " is not a glTF wrap mode");
        if (!minFilters.count(s.minFilter))
            fail(what + ": minFilter " + std::to_string(s.minFilter) + " is not a glTF filter");
        if (!magFilters.count(s.magFilter))
            fail(what + ": magFilter " + std::to_string(s.magFilter) + " is not a glTF filter");
    }

    void loadMaterials() {
        for (std::size_t i = 0; i < mModel.materials.size(); ++i) {
            const tinygltf::Material& m = mModel.materials[i];
            const std::string what = "material " + std::to_string(i) + " ('" + m.name + "')";
            Material out;
            out.name = m.name;
            const auto& pbr = m.pbrMetallicRoughness;
            if (pbr.baseColorFactor.size() == 4) {
                for (int c = 0; c < 3; ++c)
                    out.baseColor[c] = float(physical(pbr.baseColorFactor[std::size_t(c)],
                                                      what + " baseColorFactor[" + std::to_string(c) + "]"));
                out.alpha = float(physical(pbr.baseColorFactor[3], what + " baseColorFactor[3] (alpha)", 0.0, 1.0));
            }
            out.metallic = float(physical(pbr.metallicFactor, what + " metallicFactor", 0.0, 1.0));
            out.roughness = float(physical(pbr.roughnessFactor, what + " roughnessFactor", 0.0, 1.0));
            double emissive[3] = {0.0, 0.0, 0.0};
            if (m.emissiveFactor.size() == 3)
                for (int c = 0; c < 3; ++c)
                    emissive[c] =
                        physical(m.emissiveFactor[std::size_t(c)], what + " emissiveFactor[" + std::to_string(c) + "]");
            double strength = 1.0;
            if (auto e = m.extensions.find("KHR_materials_emissive_strength");
                e != m.extensions.end() && e->second.Has("emissiveStrength"))
                strength = physical(e->second.Get("emissiveStrength").GetNumberAsDouble(), what + " emissiveStrength");
            for (int c = 0; c < 3; ++c)
                out.emissive[c] = float(physical(
                    emissive[c] * strength, what + " emissiveFactor[" + std::to_string(c) + "] × emissiveStrength"));
            if (auto e = m.extensions.find("KHR_materials_specular");
                e != m.extensions.end() && e->second.Has("specularFactor"))
                out.specular =
                    float(physical(e->second.Get("specularFactor").GetNumberAsDouble(), what + " specularFactor"));
            out.baseColorTexture = texture(pbr.baseColorTexture, true, what + " baseColorTexture");
            out.metallicRoughnessTexture =
                texture(pbr.metallicRoughnessTexture, false, what + " metallicRoughnessTexture");
            out.normalTexture = textureRef(m.normalTexture.index, m.normalTexture.texCoord, m.normalTexture.extensions,
                                           false, what + " normalTexture");
            out.normalTexture.scale =
                float(physical(m.normalTexture.scale, what + " normalTexture.scale", -kMaxPhysicalValue));
            out.emissiveTexture = texture(m.emissiveTexture, true, what + " emissiveTexture");
            if (m.alphaMode == "MASK") {
                out.alphaMode = AlphaMode::Mask;
                out.alphaCutoff = float(physical(m.alphaCutoff, what + " alphaCutoff", 0.0, 1.0));
            } else if (m.alphaMode == "BLEND") {
                out.alphaMode = AlphaMode::Blend;
                warn("alphaMode BLEND drawn opaque (deferred shading has no transparency)", what);
            }
            out.doubleSided = m.doubleSided;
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
            fallback.doubleSided = false;
            mScene.materials.push_back(fallback);
            mDefaultMaterial = int(mScene.materials.size() - 1);
        }
        return mDefaultMaterial;
    }

    // ---- nodes ----
    // glTF nodes form trees: no node has two parents (or is listed twice), and a scene's roots have none.
    // Trees bound the instances by the node count, so a small file cannot expand into millions of them.
    void checkTrees(int sceneIndex) const {
        std::vector<int> parent(mModel.nodes.size(), -1);
        for (std::size_t n = 0; n < mModel.nodes.size(); ++n)
            for (int child : mModel.nodes[n].children) {
                if (child < 0 || child >= int(mModel.nodes.size()))
                    fail("node " + std::to_string(n) + ": child " + std::to_string(child) + " does not exist");
                if (parent[std::size_t(child)] >= 0)
                    fail("node " + std::to_string(child) + " has two parents (nodes " +
                         std::to_string(parent[std::size_t(child)]) + " and " + std::to_string(n) +
                         "); glTF nodes form trees");
                parent[std::size_t(child)] = int(n);
            }
        std::set<int> roots;
        for (int root : mModel.scenes[std::size_t(sceneIndex)].nodes) {
            if (root < 0 || root >= int(mModel.nodes.size()))
                fail("scene " + std::to_string(sceneIndex) + ": node " + std::to_string(root) + " does not exist");
            if (parent[std::size_t(root)] >= 0)
                fail("scene " + std::to_string(sceneIndex) + " lists node " + std::to_string(root) +
                     " as a root, but node " + std::to_string(parent[std::size_t(root)]) + " is its parent");
            if (!roots.insert(root).second)
                fail("scene " + std::to_string(sceneIndex) + " lists node " + std::to_string(root) + " twice");
        }
    }

    glm::dmat4 localMatrix(const tinygltf::Node& node, int index) const {
        const std::string what = "node " + std::to_string(index);
        auto finite = [&](const std::vector<double>& values, const char* field) {
            for (double v : values)
                if (!std::isfinite(v)) fail(what + " " + field + " holds " + number(v) + "; it must be finite");
        };
        finite(node.matrix, "matrix");
        finite(node.translation, "translation");
        finite(node.rotation, "rotation");
        finite(node.scale, "scale");
        if (node.matrix.size() == 16) {
            glm::dmat4 m;
            for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = node.matrix[std::size_t(i)];
            return m;
        }
        glm::dmat4 m(1.0);
        if (node.translation.size() == 3)
            m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
        if (node.rotation.size() == 4) {
            const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
            if (!(glm::length(q) > 0.0)) fail(what + " rotation is not a unit quaternion");
            m *= glm::mat4_cast(glm::normalize(q));
        }
        if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
        return m;
    }

    // The tree under `root`, depth first with children in order (so the first camera and light are the file's
    // first), on an explicit stack: a chain of kMaxNodeDepth nodes overflowed the call stack under ASan.
    void visit(int root, const glm::dmat4& rootParent) {
        struct Pending {
            int index;
            glm::dmat4 parent;
            int depth;
        };
        std::vector<Pending> stack{{root, rootParent, 0}};
        while (!stack.empty()) {
            const Pending pending = stack.back();
            stack.pop_back();
            const int index = pending.index;
            if (index < 0 || index >= int(mModel.nodes.size()))
                fail("node " + std::to_string(index) + " does not exist");
            if (pending.depth > kMaxNodeDepth)
                fail("node " + std::to_string(index) + ": hierarchy deeper than " + std::to_string(kMaxNodeDepth) +
                     " levels (the limit)");
            const tinygltf::Node& node = mModel.nodes[std::size_t(index)];
            const glm::dmat4 world = pending.parent * localMatrix(node, index);
            if (node.mesh >= 0)
                for (const glm::dmat4& instance : instanceMatrices(node, index)) {
                    if (++mInstances > kMaxMeshInstances)
                        fail("node " + std::to_string(index) + ": more than " + std::to_string(kMaxMeshInstances) +
                             " mesh instances");
                    addMesh(node.mesh, world * instance, index);
                }
            if (node.camera >= 0 && !mCamera) {
                if (node.camera >= int(mModel.cameras.size()))
                    fail("node " + std::to_string(index) + ": camera " + std::to_string(node.camera) +
                         " does not exist");
                mCamera = true;
                mCameraNode = world;
                mCameraIndex = node.camera;
            }
            if (auto e = node.extensions.find("KHR_lights_punctual");
                e != node.extensions.end() && e->second.Has("light") && !mLight) {
                const int light = e->second.Get("light").GetNumberAsInt();
                if (light < 0 || light >= int(mModel.lights.size()))
                    fail("node " + std::to_string(index) + ": light " + std::to_string(light) + " does not exist");
                mLight = true;
                mLightNode = world;
                mLightIndex = light;
            }
            for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
                stack.push_back({*child, world, pending.depth + 1});
        }
    }

    // EXT_mesh_gpu_instancing: the node's mesh drawn once per instance, each under the node's transform times
    // its own translation × rotation × scale (accessors of one count; absent ones are the identity). Without
    // the extension, one identity. Each instance counts as a mesh instance against kMaxMeshInstances.
    std::vector<glm::dmat4> instanceMatrices(const tinygltf::Node& node, int index) const {
        const auto e = node.extensions.find("EXT_mesh_gpu_instancing");
        if (e == node.extensions.end() || !e->second.Has("attributes")) return {glm::dmat4(1.0)};
        const tinygltf::Value& attributes = e->second.Get("attributes");
        const std::string what = "node " + std::to_string(index) + " EXT_mesh_gpu_instancing ";
        std::size_t count = 0;
        bool any = false;
        auto read = [&](const char* name, int components) -> std::vector<float> {
            if (!attributes.Has(name)) return {};
            const tinygltf::Value& v = attributes.Get(name);
            if (!v.IsInt()) fail(what + name + " is not an accessor index");
            std::vector<float> values = readFloats(v.GetNumberAsInt(), components, what + name);
            const std::size_t n = values.size() / std::size_t(components);
            if (any && n != count)
                fail(what + name + " has " + std::to_string(n) + " instances, the other attributes " +
                     std::to_string(count));
            if (n > kMaxMeshInstances)
                fail(what + name + ": more than " + std::to_string(kMaxMeshInstances) + " instances");
            count = n;
            any = true;
            for (float f : values)
                if (!std::isfinite(f)) fail(what + name + " holds a value that is not finite");
            return values;
        };
        const std::vector<float> t = read("TRANSLATION", 3), r = read("ROTATION", 4), sc = read("SCALE", 3);
        if (!any) return {glm::dmat4(1.0)};
        std::vector<glm::dmat4> out(count, glm::dmat4(1.0));
        for (std::size_t i = 0; i < count; ++i) {
            glm::dmat4& m = out[i];
            if (!t.empty()) m = glm::translate(m, glm::dvec3(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
            if (!r.empty()) {
                const glm::dquat q(r[4 * i + 3], r[4 * i], r[4 * i + 1], r[4 * i + 2]);
                if (!(glm::length(q) > 0.0)) fail(what + "ROTATION " + std::to_string(i) + " is not a unit quaternion");
                m *= glm::mat4_cast(glm::normalize(q));
            }
            if (!sc.empty()) m = glm::scale(m, glm::dvec3(sc[3 * i], sc[3 * i + 1], sc[3 * i + 2]));
        }
        return out;
    }

    // A unit direction from a transform, computed in double: a zero or overflowing one is an error.
    glm::vec3 direction(const glm::dmat4& world, const glm::dvec4& axis, const std::string& what) const {
        const glm::dvec3 d = glm::dvec3(world * axis);
        const double length = glm::length(d);
        if (!(std::isfinite(length) && length > 0.0)) fail(what + ": its transform gives no finite direction");
        return glm::vec3(d / length);
    }

    // The static pose's morph weights: the node's, else the mesh's (glTF's rule); animations are not played.
    std::vector<double> morphWeights(const tinygltf::Mesh& mesh, int nodeIndex, const std::string& what) const {
        const std::vector<double>& given = nodeIndex >= 0 && std::size_t(nodeIndex) < mModel.nodes.size() &&
                                                   !mModel.nodes[std::size_t(nodeIndex)].weights.empty()
                                               ? mModel.nodes[std::size_t(nodeIndex)].weights
                                               : mesh.weights;
        std::vector<double> out;
        for (double w : given) out.push_back(physical(w, what + " morph weight", -kMaxPhysicalValue));
        return out;
    }
    // Each morph target's POSITION and NORMAL displacements, times its weight, added to the primitive's
    // (targets past the weights weigh 0; a normal is renormalized where the vertex is built).
    void applyMorphWeights(const tinygltf::Primitive& prim, const std::vector<double>& weights, std::size_t count,
                           std::vector<float>& positions, std::vector<float>& normals, const std::string& what) {
        for (std::size_t t = 0; t < prim.targets.size() && t < weights.size(); ++t) {
            if (weights[t] == 0.0) continue;
            const std::string target = what + " morph target " + std::to_string(t);
            for (const auto& [name, accessor] : prim.targets[t]) {
                std::vector<float>* values = name == "POSITION" ? &positions : name == "NORMAL" ? &normals : nullptr;
                if (!values || values->empty()) continue;  // TANGENT and others: the static pose keeps them
                const std::vector<float> delta = readFloats(accessor, 3, target + " " + name);
                if (delta.size() != 3 * count)
                    fail(target + " " + name + " (accessor " + std::to_string(accessor) + ") has " +
                         std::to_string(delta.size() / 3) + " elements, POSITION has " + std::to_string(count));
                for (std::size_t i = 0; i < delta.size(); ++i) {
                    (*values)[i] = float(double((*values)[i]) + weights[t] * double(delta[i]));
                    if (!std::isfinite((*values)[i])) fail(target + " " + name + " makes a non-finite value");
                }
            }
        }
    }

    // The triangles of a list, strip or fan (`mode`) into `out`, counter-clockwise after a mirroring
    // transform (`flip`) too, counted against the scene's limit.
    void addTriangles(int mode, const std::vector<std::uint32_t>& indices, bool flip, Mesh& out,
                      const std::string& what) {
        for (std::size_t i = 0; i + 2 < indices.size(); i += (mode == TINYGLTF_MODE_TRIANGLES ? 3 : 1)) {
            std::uint32_t a = indices[i], b = indices[i + 1], c = indices[i + 2];
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP && (i % 2 == 1)) std::swap(a, b);
            if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
                a = indices[0];
                b = indices[i + 1];
                c = indices[i + 2];
            }
            if (flip) std::swap(b, c);
            out.indices.insert(out.indices.end(), {a, b, c});
            if (++mTriangles > kMaxSceneTriangles)
                fail(what + ": the scene has more than " + std::to_string(kMaxSceneTriangles) + " triangles");
        }
    }

    void addMesh(int meshIndex, const glm::dmat4& world, int nodeIndex) {
        if (meshIndex >= int(mModel.meshes.size()))
            fail("node " + std::to_string(nodeIndex) + ": mesh " + std::to_string(meshIndex) + " does not exist");
        const tinygltf::Mesh& mesh = mModel.meshes[std::size_t(meshIndex)];
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
        const bool flip = glm::determinant(glm::dmat3(world)) < 0.0;
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& prim = mesh.primitives[p];
            const std::string what = "node " + std::to_string(nodeIndex) + " mesh " + std::to_string(meshIndex) +
                                     " ('" + mesh.name + "') primitive " + std::to_string(p);
            if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
                warn("primitives that are not triangles (mode " + std::to_string(prim.mode) + ") skipped", what);
                continue;
            }
            auto attribute = [&](const char* name) {
                const auto it = prim.attributes.find(name);
                return it == prim.attributes.end() ? -1 : it->second;
            };
            if (attribute("POSITION") < 0) fail(what + " has no POSITION");
            std::vector<float> positions = readFloats(attribute("POSITION"), 3, what + " POSITION");
            const std::size_t count = positions.size() / 3;
            for (float v : positions)
                if (!std::isfinite(v)) fail(what + " POSITION holds a NaN or infinite coordinate");
            std::vector<std::uint32_t> indices;
            const auto detached = mDetachedIndices.find({meshIndex, int(p)});
            const int indexAccessor = detached != mDetachedIndices.end() ? detached->second : prim.indices;
            if (indexAccessor >= 0) {
                indices = readIndices(indexAccessor, count, what + " indices");
            } else {
                for (std::size_t i = 0; i < count; ++i) indices.push_back(std::uint32_t(i));
            }
            // Every attribute has POSITION's count: a shorter one would be read past its end.
            auto readAttribute = [&](const char* name, int components) {
                std::vector<float> values;
                if (attribute(name) < 0) return values;
                values = readFloats(attribute(name), components, what + " " + name);
                if (values.size() / std::size_t(components) != count)
                    fail(what + " " + name + " (accessor " + std::to_string(attribute(name)) + ") has " +
                         std::to_string(values.size() / std::size_t(components)) + " elements, POSITION has " +
                         std::to_string(count));
                for (float v : values)
                    if (!std::isfinite(v)) fail(what + " " + name + " holds a NaN or infinite value");
                return values;
            };
            std::vector<float> normals = readAttribute("NORMAL", 3);
            const std::vector<float> uvs = readAttribute("TEXCOORD_0", 2), uvs1 = readAttribute("TEXCOORD_1", 2),
                                     tangents = readAttribute("TANGENT", 4);
            applyMorphWeights(prim, morphWeights(mesh, nodeIndex, what), count, positions, normals, what);
            // COLOR_0: VEC3 or VEC4, float or normalized unsigned byte or short (readFloats converts).
            const int colorAccessor = attribute("COLOR_0");
            const int colorComponents = colorAccessor >= 0 && colorAccessor < int(mModel.accessors.size()) &&
                                                mModel.accessors[std::size_t(colorAccessor)].type == TINYGLTF_TYPE_VEC3
                                            ? 3
                                            : 4;
            const std::vector<float> colors = readAttribute("COLOR_0", colorComponents);
            Mesh out;
            out.name = mesh.name.empty() ? what : mesh.name;
            if (prim.material >= int(mModel.materials.size()))
                fail(what + ": material " + std::to_string(prim.material) + " does not exist");
            out.material = prim.material >= 0 ? prim.material : defaultMaterial();
            mVertices += count;
            if (mVertices > kMaxSceneVertices)
                fail(what + ": the scene has more than " + std::to_string(kMaxSceneVertices) + " vertices");
            chargeGeometry(count * sizeof(Vertex), what + " vertices");
            out.vertices.resize(count);
            for (std::size_t i = 0; i < count; ++i) {
                Vertex& v = out.vertices[i];
                const glm::dvec3 position =
                    glm::dvec3(world * glm::dvec4(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2], 1.0));
                v.position = glm::vec3(position);
                if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) || !std::isfinite(v.position.z))
                    fail(what + " vertex " + std::to_string(i) + ": its transformed position overflows");
                if (!normals.empty()) {
                    const glm::dvec3 n =
                        normalMatrix * glm::dvec3(normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2]);
                    const double length = glm::length(n);
                    v.normal = std::isfinite(length) && length > 0.0 ? glm::vec3(n / length) : glm::vec3(0, 1, 0);
                }
                if (!uvs.empty()) v.uv = glm::vec2(uvs[i * 2], uvs[i * 2 + 1]);
                v.uv1 = uvs1.empty() ? v.uv : glm::vec2(uvs1[i * 2], uvs1[i * 2 + 1]);
                if (!colors.empty()) {
                    const float* c = &colors[i * std::size_t(colorComponents)];
                    v.color = glm::clamp(glm::vec4(c[0], c[1], c[2], colorComponents == 4 ? c[3] : 1.0f), 0.0f, 1.0f);
                }
                if (!tangents.empty()) {
                    const glm::dvec3 t =
                        glm::dmat3(world) * glm::dvec3(tangents[i * 4], tangents[i * 4 + 1], tangents[i * 4 + 2]);
                    const double length = glm::length(t);
                    v.tangent =
                        glm::vec4(std::isfinite(length) && length > 0.0 ? glm::vec3(t / length) : glm::vec3(1, 0, 0),
                                  tangents[i * 4 + 3] < 0 ? -1.0f : 1.0f);
                }
            }
            addTriangles(prim.mode, indices, flip, out, what);
            if (normals.empty()) {  // flat shading splits the vertices: one per triangle corner
                mVertices += out.indices.size() - std::min(out.indices.size(), count);
                if (mVertices > kMaxSceneVertices)
                    fail(what + ": the scene has more than " + std::to_string(kMaxSceneVertices) + " vertices");
                chargeGeometry(out.indices.size() * sizeof(Vertex), what + " flat-shaded vertices");
                flatNormals(out);
            }
            const Material& material = mScene.materials[std::size_t(out.material)];
            if (uvs1.empty() && usesUvSet(material, 1))
                warn("a texture is sampled at TEXCOORD_1, which the primitive lacks: TEXCOORD_0 used", what);
            if (tangents.empty() && material.normalTexture.texture >= 0)
                generateTangents(out, material.normalTexture.texCoord);
            mScene.meshes.push_back(std::move(out));
        }
    }

    // glTF: without NORMAL, flat shading. Vertices are split per triangle.
    static void flatNormals(Mesh& mesh) {
        std::vector<Vertex> vertices;
        std::vector<std::uint32_t> indices;
        for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            Vertex a = mesh.vertices[mesh.indices[i]], b = mesh.vertices[mesh.indices[i + 1]],
                   c = mesh.vertices[mesh.indices[i + 2]];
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
            const std::string what = "camera " + std::to_string(mCameraIndex);
            c.position = glm::vec3(mCameraNode * glm::dvec4(0, 0, 0, 1));
            if (!std::isfinite(glm::length(c.position))) fail(what + ": its node's position overflows");
            c.target = c.position + direction(mCameraNode, {0, 0, -1, 0}, what);
            c.up = direction(mCameraNode, {0, 1, 0, 0}, what);
            c.yfov = float(physical(p.yfov, what + " yfov", 1e-6, 3.14));
            // glTF requires znear > 0; a non-positive or non-finite one was replaced by 0.01 without a word.
            if (!(p.znear > 0.0) || !std::isfinite(p.znear))
                fail(what + " znear " + number(p.znear) + ": it must be positive and finite");
            c.znear = float(physical(p.znear, what + " znear"));
            c.zfar = p.zfar > p.znear ? float(physical(p.zfar, what + " zfar"))
                                      : c.znear + 20.0f * (glm::length(bounds.center() - c.position) + bounds.radius());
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
            const std::string what = "KHR_lights_punctual light " + std::to_string(mLightIndex);
            out.position = glm::vec3(mLightNode * glm::dvec4(0, 0, 0, 1));
            if (!std::isfinite(glm::length(out.position))) fail(what + ": its node's position overflows");
            out.direction = direction(mLightNode, {0, 0, -1, 0}, what);
            const double intensity = physical(l.intensity, what + " intensity");
            double color[3] = {1.0, 1.0, 1.0};
            if (l.color.size() == 3)
                for (int c = 0; c < 3; ++c)
                    color[c] = physical(l.color[std::size_t(c)], what + " color[" + std::to_string(c) + "]");
            for (int c = 0; c < 3; ++c)
                physical(color[c] * intensity, what + " color[" + std::to_string(c) + "] × intensity");
            out.color = glm::vec3(float(color[0]), float(color[1]), float(color[2]));
            out.intensity = float(intensity);
            if (l.type == "directional") out.type = LightKind::Directional;
            else if (l.type == "point")
                out.type = LightKind::Point;
            else {
                out.type = LightKind::Spot;
                out.innerAngle =
                    float(physical(l.spot.innerConeAngle, what + " spot.innerConeAngle", 0.0, 1.5707963267948966));
                out.outerAngle = float(
                    std::max(physical(l.spot.outerConeAngle, what + " spot.outerConeAngle", 0.0, 1.5707963267948966),
                             l.spot.innerConeAngle + 1e-3));
            }
            mScene.light = out;
            mScene.log.push_back(std::string("light: the file's KHR_lights_punctual ") + l.type + " light " +
                                 std::to_string(mLightIndex) + " (intensities read as W/sr and W/m²)");
            return;
        }
        // The brightest surface with a constant emissive factor stands in: a wide spot just in front of it.
        int best = -1;
        double bestPower = 0.0;
        glm::vec3 bestCentre(0.0f), bestNormal(0.0f);
        for (std::size_t i = 0; i < mScene.meshes.size(); ++i) {
            const Mesh& mesh = mScene.meshes[i];
            const Material& m = mScene.materials[std::size_t(mesh.material)];
            if (m.emissiveTexture.texture >= 0 || std::max({m.emissive.x, m.emissive.y, m.emissive.z}) <= 0.0f)
                continue;
            double area = 0.0;
            glm::dvec3 centre(0.0), normal(0.0);
            for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
                const glm::vec3 a = mesh.vertices[mesh.indices[t]].position,
                                b = mesh.vertices[mesh.indices[t + 1]].position,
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
            for (const Vertex& v : emitter.vertices)
                thickness = std::max(thickness, glm::dot(v.position - bestCentre, bestNormal));
            Light out;
            out.type = LightKind::Spot;
            out.position = bestCentre + bestNormal * (thickness + 1e-3f * bounds.radius());
            out.direction = bestNormal;
            out.innerAngle = 1.2f;
            out.outerAngle = 1.3963f;  // 80°
            const float peak = std::max({m.emissive.x, m.emissive.y, m.emissive.z});
            out.color = m.emissive / peak;
            // The emitter's power π·L·A spread over the cone's solid angle 2π(1 − cos 80°).
            out.intensity =
                float(physical(bestPower / (2.0 * 3.14159265358979 * (1.0 - std::cos(double(out.outerAngle)))),
                               "the stand-in light of emissive mesh '" + emitter.name +
                                   "' (its power pi·emission·area over an 80 degree cone)"));
            mScene.light = out;
            mScene.log.push_back("light: no KHR_lights_punctual light; a spot light (80 degree cone, " +
                                 number(bestPower) + " W) in front of emissive mesh '" + emitter.name +
                                 "', which is kept out of the shadow map and the RSM");
            return;
        }
        mScene.light = frameLight(bounds);
        mScene.log.push_back(
            "light: no light and no constant emitter in the file; a default spot light that frames the scene");
    }

    std::string mPath;
    GltfOptions mOptions;
    tinygltf::Model mModel;
    Scene mScene;
    std::map<std::string, std::vector<std::string>> mWarnings;  // problem -> elements (warn())
    std::vector<std::string> mWarningOrder;                     // problems, first seen first
    std::map<std::tuple<int, int, bool>, int> mTextures;        // (image, sampler, sRGB) -> Scene::textures
    std::size_t mTextureBytes = 0;                              // decoded so far, against kMaxTextureBytes
    mutable std::size_t mGeometryBytes = 0;                     // accessors decoded so far (chargeGeometry)
    std::map<std::pair<int, int>, int> mDetachedIndices;        // (mesh, primitive) -> its index accessor
    int mDefaultMaterial = -1;
    bool mCamera = false, mLight = false;
    glm::dmat4 mCameraNode{1.0}, mLightNode{1.0};
    std::size_t mInstances = 0, mTriangles = 0, mVertices = 0;
    int mCameraIndex = -1, mLightIndex = -1;
};

}  // namespace

Scene loadGltf(const std::string& path, const GltfOptions& options) { return Loader(path, options).load(); }

}  // namespace engine
