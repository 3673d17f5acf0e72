// A glTF file's bytes checked before tinygltf parses them: what the parser would crash on, wrap around or
// silently accept is refused here with the element named (a JSON path such as "nodes[3].mesh").
//
//   the file          a regular file (a FIFO would block the open, a device never end); .gltf or .glb told
//                     apart by the GLB magic, whatever the name's case
//   a GLB             version 2, its length within the file, chunks within it; JSON first, then at most one
//                     BIN; chunks of other types skipped (the spec says so)
//   the JSON          nested at most kMaxJsonDepth (the parser recurses: 20,000 levels crashed it), valid
//                     UTF-8 JSON, an object
//   asset             version "2.x" (major 2), minVersion at most 2.0
//   every index       (nodes[].mesh, .camera, .children[], accessors[].bufferView, textures[].source, a light's
//                     index, ...) a whole number in [0, 2^31): 2^32 wrapped to element 0
//   every number      (byteOffset, count, factors, znear, ...) a number, not a string; sizes and offsets
//                     whole, in [0, 2^53)
//   enumerations      alphaMode OPAQUE | MASK | BLEND, a punctual light's type directional | point | spot, a
//                     camera's type, sparse index components UNSIGNED_BYTE | SHORT | INT
//
// `extras` are never looked into (anything goes there but depth), nor the objects of extensions the loader
// does not read (kReadGltfExtensions); a file that requires one of those is refused first, by name.
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <string_view>

namespace engine {

// The extensions the loader reads (engine/scene/gltf.cpp): their objects are checked like the core's; any
// other extension's object is never looked into (its keys mean what that extension says: "mode":
// "INDICES" in EXT_meshopt_compression), and a file that requires one is refused by name.
inline const std::set<std::string> kReadGltfExtensions = {
    "KHR_lights_punctual",     "KHR_materials_specular", "KHR_materials_emissive_strength",
    "EXT_mesh_gpu_instancing", "KHR_mesh_quantization",  "KHR_texture_transform"};

// Arrays and objects nested deeper than this are refused before parsing.
constexpr int kMaxJsonDepth = 512;

struct GltfDocument {
    bool binary = false;
    std::string jsonText;  // the JSON as the file has it (a GLB's JSON chunk)
    nlohmann::json json;
    std::string bin;  // a GLB's BIN chunk, empty for .gltf
};

// A GLB of the document's JSON and BIN chunks only (what tinygltf reads: it refuses chunks it does not know).
std::string minimalGlb(const GltfDocument& document);
// Reads and checks `path`; throws std::runtime_error with the reason (the caller adds the file's name).
GltfDocument readGltfDocument(const std::string& path);
// The parts, for tests: the deepest nesting of arrays and objects in `text` (strings skipped), counting
// stops past `limit`; and the checks of a parsed document.
int jsonNestingDepth(std::string_view text, int limit);
void checkGltfJson(const nlohmann::json& document);

}  // namespace engine
