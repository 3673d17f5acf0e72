#include "path.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace slcrender {

CameraSpec parseCamera(const std::string& what, const std::string& text) {
    const std::vector<float> n = parseNumbers(what, text, 6, 7);
    CameraSpec c;
    c.position = {n[0], n[1], n[2]};
    c.direction = parseDirection(what, n[3], n[4], n[5]);
    if (n.size() == 7) {
        // Below 1e-6 degrees the projection's scale passes 1e8 and the frame came out black with exit 0.
        if (!(n[6] >= kMinFieldOfViewDegrees && n[6] < 180.0f))
            throw UsageError(what + ": the field of view must be in [1e-6, 180) degrees");
        c.yfovDegrees = n[6];
    }
    return c;
}

LightSpec parseLight(const std::string& what, const std::string& text) {
    const std::size_t comma = text.find(',');
    LightSpec l;
    l.type = text.substr(0, comma);
    if (l.type != "spot" && l.type != "directional" && l.type != "point")
        throw UsageError(what + ": expected spot, directional or point first, got '" + l.type + "'");
    if (comma == std::string::npos) throw UsageError(what + ": expected TYPE,X,Y,Z,DX,DY,DZ,R,G,B,INTENSITY");
    const std::vector<float> n = parseNumbers(what, text.substr(comma + 1), 10, 10);
    l.position = {n[0], n[1], n[2]};
    // A point light's direction is unused; any other must be a direction.
    l.direction = l.type == "point" && n[3] == 0.0f && n[4] == 0.0f && n[5] == 0.0f
                      ? glm::vec3(0.0f, -1.0f, 0.0f)
                      : parseDirection(what, n[3], n[4], n[5]);
    l.color = {n[6], n[7], n[8]};
    l.intensity = n[9];
    checkLight(what, l);
    return l;
}

void checkLight(const std::string& what, const LightSpec& l) {
    if (!std::isfinite(l.position.x) || !std::isfinite(l.position.y) || !std::isfinite(l.position.z))
        throw UsageError(what + ": the position must be finite");
    if (l.color.r < 0 || l.color.g < 0 || l.color.b < 0 || l.intensity < 0)
        throw UsageError(what + ": colour and intensity must not be negative");
    for (int c = 0; c < 3; ++c)
        // The cap as the float the numbers are parsed into (1e30 itself is allowed).
        if (double(l.color[c]) * double(l.intensity) > double(float(engine::kMaxPhysicalValue)))
            throw UsageError(what + ": colour × intensity must be at most " + formatNumber(engine::kMaxPhysicalValue) +
                             " (channel " + std::to_string(c) + ")");
}

namespace {

// Shortest text that reads back as the same float.
std::string exact(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(v));
    return text;
}
std::string joined(std::initializer_list<float> values) {
    std::string out;
    for (float v : values) out += (out.empty() ? "" : ",") + exact(v);
    return out;
}

}  // namespace

std::string formatCamera(const CameraSpec& c) {
    const glm::vec3 p = c.position, d = c.direction;
    std::string out = joined({p.x, p.y, p.z, d.x, d.y, d.z});
    if (c.yfovDegrees > 0.0f) out += "," + exact(c.yfovDegrees);
    return out;
}

std::string formatLight(const LightSpec& l) {
    const glm::vec3 p = l.position, d = l.direction, c = l.color;
    return l.type + "," + joined({p.x, p.y, p.z, d.x, d.y, d.z, c.x, c.y, c.z, l.intensity});
}

void applyCamera(const CameraSpec& c, engine::Camera& camera) {
    camera.position = c.position;
    camera.target = c.position + c.direction;  // unit (parseCamera)
    camera.up = std::abs(c.direction.y) > 0.99f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    if (c.yfovDegrees > 0.0f) camera.yfov = glm::radians(c.yfovDegrees);
}

void applyLight(const LightSpec& l, engine::Light& light) {
    light.type = l.type == "spot"          ? engine::LightKind::Spot
                 : l.type == "directional" ? engine::LightKind::Directional
                                           : engine::LightKind::Point;
    light.position = l.position;
    light.direction = l.direction;  // unit (parseLight)
    light.color = l.color;
    light.intensity = l.intensity;
}

CameraSpec cameraSpec(const engine::Camera& camera) {
    CameraSpec c;
    c.position = camera.position;
    c.direction = glm::normalize(camera.target - camera.position);
    c.yfovDegrees = glm::degrees(camera.yfov);
    return c;
}

namespace {

// Linear in position and direction (renormalized; opposite directions fall back to the nearer key's).
glm::vec3 blendDirection(const glm::vec3& a, const glm::vec3& b, float t) {
    const glm::vec3 d = a + (b - a) * t;
    const float length = glm::length(d);
    return length > 1e-6f ? d / length : (t < 0.5f ? a : b);
}
CameraSpec blend(const CameraSpec& a, const CameraSpec& b, float t) {
    CameraSpec c;
    c.position = a.position + (b.position - a.position) * t;
    c.direction = blendDirection(a.direction, b.direction, t);
    // A field of view set by one key only holds where that key is the nearer one.
    c.yfovDegrees = a.yfovDegrees > 0.0f && b.yfovDegrees > 0.0f ? a.yfovDegrees + (b.yfovDegrees - a.yfovDegrees) * t
                                                                 : (t < 0.5f ? a.yfovDegrees : b.yfovDegrees);
    return c;
}
LightSpec blend(const LightSpec& a, const LightSpec& b, float t) {
    LightSpec l = a;
    l.position = a.position + (b.position - a.position) * t;
    l.direction = a.type == "point" ? a.direction : blendDirection(a.direction, b.direction, t);
    l.color = a.color + (b.color - a.color) * t;
    l.intensity = a.intensity + (b.intensity - a.intensity) * t;
    return l;
}

// The value of a member at `frame`, interpolated between the keys that set it.
template <class Spec>
std::optional<Spec> at(const std::vector<PathKey>& keys, int frame, std::optional<Spec> PathKey::*member) {
    const PathKey* before = nullptr;
    const PathKey* after = nullptr;
    for (const PathKey& key : keys) {
        if (!(key.*member)) continue;
        if (key.frame <= frame) before = &key;
        if (key.frame >= frame && !after) after = &key;
    }
    if (!before && !after) return std::nullopt;
    if (!before) return *(after->*member);
    if (!after || after == before) return *(before->*member);
    const float t = float(frame - before->frame) / float(after->frame - before->frame);
    return blend(*(before->*member), *(after->*member), t);
}

}  // namespace

std::optional<CameraSpec> FramePath::cameraAt(int frame) const { return at(keys, frame, &PathKey::camera); }
std::optional<LightSpec> FramePath::lightAt(int frame) const { return at(keys, frame, &PathKey::light); }

namespace {
// Every frame between two keys, as it will be rendered: interpolation can leave what each key allows (two
// lights of colour 1e30 and intensity 1 at either end give 5e29 × 5e29 halfway; positions at ±3e38 overflow).
void checkInterpolatedFrames(const std::string& flag, const FramePath& path) {
    const PathKey *lastLight = nullptr, *lastCamera = nullptr;
    for (const PathKey& key : path.keys) {
        if (key.light && lastLight)
            for (int f = lastLight->frame + 1; f < key.frame; ++f)
                checkLight(flag + ": frame " + std::to_string(f) + " (between keys at frames " +
                               std::to_string(lastLight->frame) + " and " + std::to_string(key.frame) + ")",
                           blend(*lastLight->light, *key.light,
                                 float(f - lastLight->frame) / float(key.frame - lastLight->frame)));
        if (key.camera && lastCamera)
            for (int f = lastCamera->frame + 1; f < key.frame; ++f) {
                const CameraSpec c = blend(*lastCamera->camera, *key.camera,
                                           float(f - lastCamera->frame) / float(key.frame - lastCamera->frame));
                if (!std::isfinite(c.position.x) || !std::isfinite(c.position.y) || !std::isfinite(c.position.z))
                    throw UsageError(flag + ": frame " + std::to_string(f) + ": the interpolated camera position " +
                                     "is not finite");
            }
        if (key.light) lastLight = &key;
        if (key.camera) lastCamera = &key;
    }
}
}  // namespace

FramePath parsePathJson(const std::string& flag, const std::string& text) {
    using nlohmann::json;
    json root;
    try {
        root = json::parse(text);
    } catch (const json::exception& e) {
        throw UsageError(flag + ": not JSON (" + e.what() + ")");
    }
    if (!root.is_object()) throw UsageError(flag + ": expected an object {\"frames\": N, \"keys\": [...]}");
    for (const auto& item : root.items())
        if (item.key() != "frames" && item.key() != "keys")
            throw UsageError(flag + ": unknown key '" + item.key() + "'");
    FramePath path;
    const auto frames = root.find("frames");
    if (frames == root.end() || !frames->is_number_integer() || frames->get<long long>() < 1 ||
        frames->get<long long>() > kMaxPathFrames)
        throw UsageError(flag + ": frames: expected an integer in [1, " + std::to_string(kMaxPathFrames) + "]");
    path.frames = frames->get<int>();
    const auto keys = root.find("keys");
    if (keys == root.end() || !keys->is_array()) throw UsageError(flag + ": keys: expected an array");
    for (std::size_t i = 0; i < keys->size(); ++i) {
        const json& k = (*keys)[i];
        const std::string where = flag + ": keys[" + std::to_string(i) + "]";
        if (!k.is_object()) throw UsageError(where + ": expected an object");
        PathKey key;
        for (const auto& item : k.items()) {
            const std::string& name = item.key();
            const json& value = item.value();
            if (name == "frame") {
                if (!value.is_number_integer() || value.get<long long>() < 0 || value.get<long long>() >= path.frames)
                    throw UsageError(where + ".frame: expected an integer in [0, frames − 1 = " +
                                     std::to_string(path.frames - 1) + "]");
                key.frame = value.get<int>();
            } else if (name == "camera" || name == "light") {
                if (!value.is_string()) throw UsageError(where + "." + name + ": expected a string");
                if (name == "camera") key.camera = parseCamera(where + ".camera", value.get<std::string>());
                else
                    key.light = parseLight(where + ".light", value.get<std::string>());
            } else {
                throw UsageError(where + ": unknown key '" + name + "'");
            }
        }
        if (!k.contains("frame")) throw UsageError(where + ": frame is missing");
        if (!path.keys.empty() && key.frame <= path.keys.back().frame)
            throw UsageError(where + ".frame: frames must increase (" + std::to_string(key.frame) + " after " +
                             std::to_string(path.keys.back().frame) + ")");
        if (key.light && !path.keys.empty())
            for (const PathKey& earlier : path.keys)
                if (earlier.light && earlier.light->type != key.light->type)
                    throw UsageError(where + ".light: a path's lights are all of one type ('" + key.light->type +
                                     "' after '" + earlier.light->type + "')");
        path.keys.push_back(std::move(key));
    }
    checkInterpolatedFrames(flag, path);
    return path;
}

FramePath readPathFile(const std::string& flag, const std::string& file) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
        throw UsageError(flag + ": cannot read '" + file + "'" +
                         (std::filesystem::exists(file, error) ? ": not a regular file (a device, a FIFO or a folder)"
                                                               : " (no such file)"));
    const std::uintmax_t bytes = std::filesystem::file_size(file, error);
    if (error || bytes > kMaxPathFileBytes)
        throw UsageError(flag + ": '" + file + "' is " + (error ? "unreadable" : std::to_string(bytes) + " bytes") +
                         ", more than a path file's limit of " + std::to_string(kMaxPathFileBytes) + " bytes");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw UsageError(flag + ": cannot read '" + file + "'");
    std::ostringstream text;
    text << in.rdbuf();
    return parsePathJson(flag + " " + file, text.str());
}

std::string pathJson(const FramePath& path) {
    nlohmann::json keys = nlohmann::json::array();
    for (const PathKey& key : path.keys) {
        nlohmann::json k = {{"frame", key.frame}};
        if (key.camera) k["camera"] = formatCamera(*key.camera);
        if (key.light) k["light"] = formatLight(*key.light);
        keys.push_back(std::move(k));
    }
    return nlohmann::json{{"frames", path.frames}, {"keys", keys}}.dump(2) + "\n";
}

namespace {
// The conversion of a pattern: where it starts and how long it is; npos when there is none.
struct Conversion {
    std::size_t at = std::string::npos, length = 0;
    int width = 0;  // %0Nd: N
};
Conversion findConversion(const std::string& flag, const std::string& pattern) {
    Conversion found;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            ++i;
            continue;
        }
        Conversion c;
        c.at = i;
        std::size_t j = i + 1;
        if (j + 1 < pattern.size() && pattern[j] == '0' && pattern[j + 1] >= '1' && pattern[j + 1] <= '9') {
            c.width = pattern[j + 1] - '0';
            j += 2;
        }
        if (j >= pattern.size() || pattern[j] != 'd')
            throw UsageError(flag + ": '" + pattern +
                             "': a frame pattern takes %d or %0Nd (N in 1..9) and %%, nothing else");
        c.length = j + 1 - i;
        if (found.at != std::string::npos)
            throw UsageError(flag + ": '" + pattern + "' has more than one frame number conversion");
        found = c;
        i = j;
    }
    return found;
}
}  // namespace

void checkFramePattern(const std::string& flag, const std::string& pattern) {
    if (findConversion(flag, pattern).at == std::string::npos)
        throw UsageError(flag + ": with --path, '" + pattern +
                         "' needs one frame number conversion (%d or %0Nd, e.g. out/f%04d.png)");
}

std::string framePatternPath(const std::string& pattern, int frame) {
    const Conversion c = findConversion("pattern", pattern);
    std::string number = std::to_string(frame);
    if (int(number.size()) < c.width) number.insert(0, std::size_t(c.width) - number.size(), '0');
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (i == c.at) {
            out += number;
            i += c.length - 1;
        } else if (pattern[i] == '%') {
            out += '%';
            ++i;  // %%
        } else {
            out += pattern[i];
        }
    }
    return out;
}

}  // namespace slcrender
