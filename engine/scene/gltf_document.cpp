#include "scene/gltf_document.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <functional>
#include <set>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace engine {

namespace {

using nlohmann::json;

// GLB (glTF 2.0 spec, "Binary glTF Layout"): a 12-byte header (magic, version, length), then chunks of
// (length, type, bytes), each length a multiple of 4.
constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kGlbVersion = 2;
constexpr std::uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"
constexpr std::size_t kGlbHeaderBytes = 12, kGlbChunkHeaderBytes = 8;
// An index is a glTF integer that must fit tinygltf's int; sizes and offsets are JSON's exact integers.
constexpr double kMaxIndex = 2147483647.0;
constexpr double kMaxWhole = 9007199254740992.0;  // 2^53

[[noreturn]] void refuse(const std::string& where, const std::string& why) {
    throw std::runtime_error(where + ": " + why);
}

std::string readRegularFile(const std::string& path) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer before fstat can refuse it.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw std::runtime_error(std::string("cannot open: ") + std::strerror(errno));
    struct stat st;
    if (::fstat(fd, &st) != 0) {
        const int error = errno;
        ::close(fd);
        throw std::runtime_error(std::string("cannot examine: ") + std::strerror(error));
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        throw std::runtime_error(S_ISDIR(st.st_mode) ? "is a folder, not a glTF file"
                                                     : "is not a regular file (a FIFO, a device or a socket): refused");
    }
    std::string bytes(std::size_t(st.st_size), '\0');
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += std::size_t(n);
    }
    ::close(fd);
    if (done != bytes.size()) throw std::runtime_error("cannot read the whole file (it changed while it was read?)");
    return bytes;
}

std::uint32_t word(std::string_view bytes, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;  // GLB is little-endian, as every platform this builds for
}

std::string at(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string at(const std::string& path, std::size_t index) { return path + "[" + std::to_string(index) + "]"; }

std::string shown(const json& v) {
    std::string text = v.dump(-1, ' ', false, json::error_handler_t::replace);
    return text.size() > 40 ? text.substr(0, 40) + "..." : text;
}

void checkIndex(const json& v, const std::string& where) {
    const bool whole = v.is_number_integer() || (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
    if (!whole || v.get<double>() < 0.0 || v.get<double>() > kMaxIndex)
        refuse(where, shown(v) + " is not an index (a whole number from 0 to 2147483647)");
}
void checkWhole(const json& v, const std::string& where) {
    const bool whole = v.is_number_integer() || (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
    if (!whole || v.get<double>() < 0.0 || v.get<double>() >= kMaxWhole)
        refuse(where, shown(v) + " is not a size (a whole number from 0 to 2^53)");
}
void checkNumbers(const json& v, const std::string& where) {
    if (v.is_number()) return;
    if (v.is_array()) {
        for (std::size_t i = 0; i < v.size(); ++i)
            if (!v[i].is_number()) refuse(at(where, i), shown(v[i]) + " is not a number");
        return;
    }
    refuse(where, shown(v) + " is not a number");
}
void checkOneOf(const json& v, const std::string& where, const std::set<std::string>& allowed) {
    if (!v.is_string() || !allowed.count(v.get<std::string>())) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        refuse(where, shown(v) + " is not one of " + list);
    }
}

// Keys whose value (when it is not an object or array) is an index, a whole size, or numbers: the same
// name means the same thing wherever glTF and its extensions use it.
const std::set<std::string> kIndexKeys = {"mesh",   "camera",  "skin",   "bufferView", "buffer",
                                          "source", "sampler", "index",  "material",   "light",
                                          "node",   "input",   "output", "scene",      "indices"};
const std::set<std::string> kIndexArrayKeys = {"children", "nodes", "joints"};
const std::set<std::string> kWholeKeys = {"byteOffset",    "byteLength", "byteStride", "count",
                                          "componentType", "mode",       "texCoord",   "target"};
const std::set<std::string> kNumberKeys = {"znear",
                                           "zfar",
                                           "yfov",
                                           "aspectRatio",
                                           "xmag",
                                           "ymag",
                                           "alphaCutoff",
                                           "metallicFactor",
                                           "roughnessFactor",
                                           "strength",
                                           "intensity",
                                           "range",
                                           "innerConeAngle",
                                           "outerConeAngle",
                                           "specularFactor",
                                           "emissiveStrength",
                                           "translation",
                                           "rotation",
                                           "scale",
                                           "matrix",
                                           "baseColorFactor",
                                           "emissiveFactor",
                                           "color",
                                           "min",
                                           "max",
                                           "weights",
                                           "offset",
                                           "specularColorFactor"};

void walk(const json& v, const std::string& path) {
    if (v.is_array()) {
        for (std::size_t i = 0; i < v.size(); ++i) walk(v[i], at(path, i));
        return;
    }
    if (!v.is_object()) return;
    for (auto it = v.begin(); it != v.end(); ++it) {
        const std::string& key = it.key();
        const json& value = it.value();
        const std::string where = at(path, key);
        if (key == "extras") continue;
        if (key == "extensions" && value.is_object()) {
            for (auto e = value.begin(); e != value.end(); ++e)
                if (kReadGltfExtensions.count(e.key())) walk(e.value(), at(where, e.key()));
            continue;
        }
        const bool container = value.is_object() || value.is_array();
        if (kIndexKeys.count(key) && !container) checkIndex(value, where);
        else if (kWholeKeys.count(key) && !container)
            checkWhole(value, where);
        else if (kNumberKeys.count(key))
            checkNumbers(value, where);
        else if (kIndexArrayKeys.count(key) && value.is_array()) {
            for (std::size_t i = 0; i < value.size(); ++i)
                if (!value[i].is_object()) checkIndex(value[i], at(where, i));
        } else if (key == "attributes" && value.is_object()) {
            for (auto a = value.begin(); a != value.end(); ++a) checkIndex(a.value(), at(where, a.key()));
        } else if (key == "targets" && value.is_array()) {
            for (std::size_t t = 0; t < value.size(); ++t)
                if (value[t].is_object())
                    for (auto a = value[t].begin(); a != value[t].end(); ++a)
                        checkIndex(a.value(), at(at(where, t), a.key()));
        }
        if (container) walk(value, where);
    }
}

// "major.minor" with both whole numbers; false for anything else.
bool parseVersion(const json& v, int& major, int& minor) {
    if (!v.is_string()) return false;
    const std::string text = v.get<std::string>();
    const std::size_t dot = text.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) return false;
    for (std::size_t i = 0; i < text.size(); ++i)
        if (i != dot && (text[i] < '0' || text[i] > '9')) return false;
    if (dot > 4 || text.size() - dot - 1 > 4) return false;
    major = std::stoi(text.substr(0, dot));
    minor = std::stoi(text.substr(dot + 1));
    return true;
}

}  // namespace

int jsonNestingDepth(std::string_view text, int limit) {
    int depth = 0, deepest = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;  // the escaped character, a quote included
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
            if (deepest > limit) return deepest;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return deepest;
}

void checkGltfJson(const json& doc) {
    if (!doc.is_object()) refuse("the JSON", "is not an object");
    if (!doc.contains("asset") || !doc["asset"].is_object()) refuse("asset", "missing (every glTF file has one)");
    int major = 0, minor = 0;
    const json& asset = doc["asset"];
    if (!asset.contains("version") || !parseVersion(asset["version"], major, minor))
        refuse("asset.version", (asset.contains("version") ? shown(asset["version"]) : std::string("missing")) +
                                    " is not a glTF version");
    if (major != 2) refuse("asset.version", shown(asset["version"]) + ": only glTF 2.x is read");
    if (asset.contains("minVersion")) {
        if (!parseVersion(asset["minVersion"], major, minor))
            refuse("asset.minVersion", shown(asset["minVersion"]) + " is not a glTF version");
        if (major != 2 || minor > 0)
            refuse("asset.minVersion", shown(asset["minVersion"]) + ": this loader reads glTF 2.0");
    }
    // Before anything else is checked: a file that needs what the loader cannot read says so first.
    if (doc.contains("extensionsRequired") && doc["extensionsRequired"].is_array())
        for (const json& ext : doc["extensionsRequired"])
            if (!ext.is_string() || !kReadGltfExtensions.count(ext.get<std::string>()))
                refuse("extensionsRequired", "unsupported required extension '" +
                                                 (ext.is_string() ? ext.get<std::string>() : ext.dump()) + "'");
    walk(doc, "");
    auto each = [&](const char* array, const std::function<void(const json&, const std::string&)>& check) {
        if (doc.contains(array) && doc[array].is_array())
            for (std::size_t i = 0; i < doc[array].size(); ++i) check(doc[array][i], at(array, i));
    };
    each("materials", [](const json& m, const std::string& where) {
        if (m.is_object() && m.contains("alphaMode"))
            checkOneOf(m["alphaMode"], at(where, "alphaMode"), {"OPAQUE", "MASK", "BLEND"});
    });
    each("cameras", [](const json& c, const std::string& where) {
        if (c.is_object() && c.contains("type"))
            checkOneOf(c["type"], at(where, "type"), {"perspective", "orthographic"});
    });
    each("accessors", [](const json& a, const std::string& where) {
        if (!a.is_object()) return;
        if (a.contains("componentType") && a["componentType"].is_number())
            checkOneOf(json(std::to_string(a["componentType"].get<std::int64_t>())), at(where, "componentType"),
                       {"5120", "5121", "5122", "5123", "5125", "5126"});
        if (a.contains("type"))
            checkOneOf(a["type"], at(where, "type"), {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"});
        if (a.contains("sparse") && a["sparse"].is_object() && a["sparse"].contains("indices") &&
            a["sparse"]["indices"].is_object()) {
            const json& indices = a["sparse"]["indices"];
            const std::string place = at(at(at(where, "sparse"), "indices"), "componentType");
            if (!indices.contains("componentType") || !indices["componentType"].is_number()) refuse(place, "missing");
            checkOneOf(json(std::to_string(indices["componentType"].get<std::int64_t>())), place,
                       {"5121", "5123", "5125"});
        }
    });
    if (doc.contains("extensions") && doc["extensions"].is_object() &&
        doc["extensions"].contains("KHR_lights_punctual")) {
        const json& ext = doc["extensions"]["KHR_lights_punctual"];
        if (ext.is_object() && ext.contains("lights") && ext["lights"].is_array())
            for (std::size_t i = 0; i < ext["lights"].size(); ++i) {
                const json& l = ext["lights"][i];
                const std::string where = at("extensions.KHR_lights_punctual.lights", i);
                if (!l.is_object() || !l.contains("type")) refuse(at(where, "type"), "missing");
                checkOneOf(l["type"], at(where, "type"), {"directional", "point", "spot"});
            }
    }
}

std::string minimalGlb(const GltfDocument& document) {
    auto put = [](std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    std::string json = document.jsonText, out;
    while (json.size() % 4) json += ' ';  // chunks are 4-byte aligned; JSON pads with spaces
    std::string bin = document.bin;
    while (bin.size() % 4) bin += '\0';
    const std::size_t total =
        kGlbHeaderBytes + kGlbChunkHeaderBytes + json.size() + (bin.empty() ? 0 : kGlbChunkHeaderBytes + bin.size());
    put(out, kGlbMagic);
    put(out, kGlbVersion);
    put(out, std::uint32_t(total));
    put(out, std::uint32_t(json.size()));
    put(out, kGlbChunkJson);
    out += json;
    if (!document.bin.empty()) {
        put(out, std::uint32_t(bin.size()));
        put(out, kGlbChunkBin);
        out += bin;
    }
    return out;
}

GltfDocument readGltfDocument(const std::string& path) {
    const std::string bytes = readRegularFile(path);
    GltfDocument doc;
    std::string_view text = bytes;
    doc.binary = bytes.size() >= 4 && word(bytes, 0) == kGlbMagic;
    if (doc.binary) {
        if (bytes.size() < kGlbHeaderBytes) refuse("GLB header", "shorter than 12 bytes");
        if (word(bytes, 4) != kGlbVersion)
            refuse("GLB header", "version " + std::to_string(word(bytes, 4)) + " (only 2 exists)");
        const std::size_t length = word(bytes, 8);
        if (length > bytes.size())
            refuse("GLB header",
                   "length " + std::to_string(length) + " past the file's " + std::to_string(bytes.size()) + " bytes");
        bool json = false, bin = false;
        for (std::size_t at = kGlbHeaderBytes; at < length;) {
            if (length - at < kGlbChunkHeaderBytes)
                refuse("GLB chunk at byte " + std::to_string(at), "truncated header");
            const std::size_t size = word(bytes, at), type = word(bytes, at + 4);
            if (size > length - at - kGlbChunkHeaderBytes)
                refuse("GLB chunk at byte " + std::to_string(at), "its length runs past the file");
            const std::string_view chunk(bytes.data() + at + kGlbChunkHeaderBytes, size);
            if (!json) {
                if (type != kGlbChunkJson) refuse("GLB", "the first chunk is not JSON");
                text = chunk;
                json = true;
            } else if (type == kGlbChunkBin && !bin) {
                doc.bin.assign(chunk);
                bin = true;
            }  // any other chunk: skipped, as the spec says
            at += kGlbChunkHeaderBytes + size;
        }
        if (!json) refuse("GLB", "no JSON chunk");
    }
    if (jsonNestingDepth(text, kMaxJsonDepth) > kMaxJsonDepth)
        refuse("the JSON", "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (the limit)");
    doc.jsonText.assign(text);
    doc.json = json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.json.is_discarded()) refuse("the JSON", "not valid JSON");
    checkGltfJson(doc.json);
    return doc;
}

}  // namespace engine
