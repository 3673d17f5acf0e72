// slc_render's --camera and --light values, and --path files: a sequence of frames whose camera and light
// are interpolated between keys (docs/cli.md, "Paths"):
//
//   {"frames": N, "keys": [{"frame": 0, "camera": "X,Y,Z,DX,DY,DZ[,FOV]", "light": "TYPE,X,...,I"}, ...]}
//
// Each of camera and light is interpolated linearly between the keys that set it (position, direction
// renormalized, field of view, colour, intensity); before its first key and after its last the nearest
// key holds; a path that never sets one leaves the scene's. With a path, every image output is a printf
// pattern with one integer conversion (%d or %0Nd; %% for a percent sign), written once per frame.
#pragma once

#include "flags.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace slcrender {

// --camera X,Y,Z,DX,DY,DZ[,YFOV_DEGREES]
struct CameraSpec {
    glm::vec3 position{0.0f}, direction{0.0f, 0.0f, -1.0f};  // direction: unit
    float yfovDegrees = 0.0f;                                // 0 = keep the scene's
};
// --light TYPE,X,Y,Z,DX,DY,DZ,R,G,B,INTENSITY
struct LightSpec {
    std::string type = "spot";                                            // spot | directional | point
    glm::vec3 position{0.0f}, direction{0.0f, -1.0f, 0.0f}, color{1.0f};  // direction: unit
    float intensity = 1.0f;
};
// The narrowest vertical field of view a camera takes, in degrees (1e-30 rendered black).
constexpr float kMinFieldOfViewDegrees = 1e-6f;
// The flags' syntaxes; `what` names the value in errors (a flag, or a path file's key).
CameraSpec parseCamera(const std::string& what, const std::string& text);
LightSpec parseLight(const std::string& what, const std::string& text);
// The same syntaxes written back (round-trips through parseCamera / parseLight, float bits included).
std::string formatCamera(const CameraSpec& camera);
std::string formatLight(const LightSpec& light);
// A spec onto the engine's camera (target = position + direction, up +y unless the view is near vertical)
// or light (spot cones kept); and a camera as a spec (what the viewer records).
void applyCamera(const CameraSpec& spec, engine::Camera& camera);
void applyLight(const LightSpec& spec, engine::Light& light);
CameraSpec cameraSpec(const engine::Camera& camera);

struct PathKey {
    int frame = 0;
    std::optional<CameraSpec> camera;
    std::optional<LightSpec> light;
};
struct FramePath {
    int frames = 0;
    std::vector<PathKey> keys;  // frames strictly increasing, each < frames
    // The camera and light of a frame (nullopt: no key sets it, keep the scene's).
    std::optional<CameraSpec> cameraAt(int frame) const;
    std::optional<LightSpec> lightAt(int frame) const;
};
// At most 100,000 frames (at 16x9 pixels on llvmpipe that alone is about 55 minutes of rendering), and a
// path file of at most 16 MiB (a key is about 150 bytes: 100,000 keys fit), a regular file: a device or a
// FIFO (/dev/zero, /dev/urandom, a pipe) is refused before it is read.
constexpr int kMaxPathFrames = 100000;
constexpr std::uintmax_t kMaxPathFileBytes = std::uintmax_t(16) << 20;
// UsageError naming `what` unless the light's position is finite, its colour and intensity non-negative
// and each channel's colour × intensity at most engine::kMaxPhysicalValue.
void checkLight(const std::string& what, const LightSpec& light);
// A path file's JSON; every mistake is a UsageError naming `flag` and the key ("keys[2].light: ...").
FramePath parsePathJson(const std::string& flag, const std::string& json);
FramePath readPathFile(const std::string& flag, const std::string& file);
// The JSON of a path (what the viewer records), which parsePathJson reads back.
std::string pathJson(const FramePath& path);

// A frame pattern: exactly one %d or %0Nd (N in 1..9) and any number of %%; else a UsageError naming flag.
void checkFramePattern(const std::string& flag, const std::string& pattern);
// The pattern with `frame` in place of its conversion and % for each %%.
std::string framePatternPath(const std::string& pattern, int frame);

}  // namespace slcrender
