// SLC: stochastic light culling of virtual point lights on GGX microsurfaces, as a drop-in GL 4.5 module.
//
// The module turns a host's reflective shadow map (RSM) into VPLs, gives each VPL a random range by
// Russian roulette, and writes the one-bounce indirect irradiance E of the host's G-buffer pixels into a
// host texture. It depends on GL 4.5 and GLM only. It takes the host's textures by GL name and owns none
// of them; it reads the G-buffer through a GLSL function the host supplies (see ContextDesc); it owns only
// its own buffers, each labelled.
//
//   host G-buffer + RSM (GL names) ─► VPL generation ─► range pass ─► cull + shade (Method) ─► E (RGBA32F)
//
// Receivers are diffuse: the radiance a user sees is (ρ/π)·E. VPL-to-receiver visibility is not evaluated.
// Threading: every call must come from the thread whose GL context is current; several Contexts may
// coexist (one per GL context, or several in one). GL state after render(): the bound program, storage
// buffer bindings 0–8, image unit 0, texture units 0–9 and the vertex array are unspecified; the raster
// methods leave framebuffer 0 bound, the viewport changed and depth test, blending, face culling, depth
// clamp and conservative rasterization disabled. Nothing else is touched.
//
// Description and settings structs follow one rule: zero means "use the default".
#pragma once

#include <slc/gl.h>
#include <slc/timer.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace slc {

enum class Method { Tiled, NoCull, Reference, Splat, Clustered };
enum class Bound { Ellipsoid, Sphere, TightSphere };
enum class Conservative { Auto, Hardware, GeometryShader };
enum class LightType { Spot, Directional };

// Which VPL kinds exist or are shaded. `All` = both.
enum class VplKinds : std::uint32_t { All = 0, Diffuse = 1, Glossy = 2 };
bool includesDiffuse(VplKinds kinds);
bool includesGlossy(VplKinds kinds);

const char* toString(Method method);
const char* toString(Bound bound);
const char* toString(VplKinds kinds);
// Parse the names toString gives; return false on an unknown name.
bool parse(const std::string& text, Method& out);
bool parse(const std::string& text, Bound& out);
bool parse(const std::string& text, VplKinds& out);

// Limits, stated where they are enforced and reported (never silently truncated) when hit.
constexpr int kDefaultVplSites = 65536;
constexpr int kMaxVplSites = 1 << 22;    // 4 Mi sites × 2 kinds × 128 B = 1 GiB of VPLs: beyond any sane use
constexpr int kDefaultInterleave = 8;
constexpr int kMaxInterleave = 32;       // 1024 pixel classes
constexpr int kDefaultTile = 16;
constexpr int kMaxTile = 32;             // T × T ≤ 1024 invocations per work group
// δ default: 2π·ε/E with a display error ε = 1/256 at exposure E = 1 (spec §1.1, JCGT form).
constexpr float kDefaultDelta = 2.0f * 3.14159265358979f / 256.0f;

struct ContextDesc {
    // Required unless the host already loaded GL through slc::gl::loadEntryPoints.
    gl::ProcLoader getProcAddress = nullptr;
    // GLSL that defines `SlcSurface slcDecodeSurface(ivec2 pixel)`, reading the host's G-buffer through
    // slcGbuffer0..3 and slcDepth and the helpers of glsl/slc/slc_surface.glsl. Required.
    const char* surfaceDecodeGlsl = nullptr;
    TimingClock timing = TimingClock::Auto;
    const char* label = nullptr;  // prefix of every GL label; default "slc"
};

struct LightDesc {
    LightType type = LightType::Spot;
    glm::vec3 position{0.0f};   // world; spot lights
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit, the way the light shines
};

struct FrameInputs {
    // The host's G-buffer, decoded by ContextDesc::surfaceDecodeGlsl. Unused entries may be 0.
    GLuint gbuffer[4] = {0, 0, 0, 0};
    GLuint depth = 0;              // depth texture the decode function may read
    glm::mat4 view{1.0f}, proj{1.0f};
    glm::ivec2 size{0, 0};         // G-buffer and output size in pixels
    // The RSM, in this layout (all 2D, same size, texel-centre sampling):
    //   rsm[0] RGBA32F  xyz = world position, w = 1 where there is a surface, 0 elsewhere
    //   rsm[1] RGBA16F+ xyz = unit world normal, w = perceptual roughness
    //   rsm[2] RGBA32F  rgb = flux Φ arriving at the texel (W), w = metallic
    //   rsm[3] RGBA16F+ rgb = base colour (linear), w = specular factor (KHR_materials_specular)
    GLuint rsm[4] = {0, 0, 0, 0};
    glm::ivec2 rsmSize{0, 0};
    LightDesc light;
    // The VPL kinds the host's surfaces can produce (the host knows its materials): a scene without glossy
    // surfaces generates, stores and shades no glossy VPLs. `All` when unsure.
    VplKinds sceneVplKinds = VplKinds::All;
};

struct Settings {
    Method method = Method::Tiled;
    Bound bound = Bound::Ellipsoid;
    float delta = 0.0f;            // 0 = kDefaultDelta
    std::uint32_t seed = 0;        // ξ per VPL = hash(seed, VPL id)
    std::uint32_t vplSeed = 0;     // sites' jitter and the class shuffle
    int vplSites = 0;              // 0 = kDefaultVplSites
    int interleave = 0;            // K; 0 = kDefaultInterleave
    int tile = 0;                  // 0 = kDefaultTile
    bool filter = true;
    bool counters = false;
    VplKinds kinds = VplKinds::All;  // which kinds to shade
    Conservative conservative = Conservative::Auto;
    // Keep last frame's VPLs, random ranges and bounds (no generation, no range pass) while the camera moves:
    // the viewer's "freeze culling". Ignored on the first frame and whenever sites, seeds or K change.
    bool freezeVpls = false;
    // Testing/debugging: keep the tiled method's per-tile lists (first 4096 VPLs of each class and kind)
    // for Context::tileLists. Costs a buffer and a write per tile.
    bool captureTileLists = false;
};

// Checks settings without a GL context; returns an empty string when they are valid, else the reason.
std::string validate(const Settings& settings);
std::string validate(const FrameInputs& inputs);

struct KindCounters {
    double positives = 0, truePositives = 0, falsePositives = 0;  // VPLs per pixel with geometry
};

struct FrameStats {
    std::vector<PassTime> passes;      // rsm is the host's; here: vpl_generation, cull_shade, filter, ...
    int vplSites = 0;
    int diffuseVpls = 0, glossyVpls = 0;   // live VPLs (zero flux dropped)
    std::vector<std::string> skippedPasses;
    TimingClock timingClock = TimingClock::Finish;
    bool countersValid = false;
    KindCounters glossy, diffuse;
    std::string conservative;          // clustered: "hw-nv", "hw-intel" or "gs" (emulation); else empty
};

// One VPL as the module stores it (for tests and --dump-vpls).
struct Vpl {
    bool glossy = false;
    std::uint32_t site = 0;
    glm::vec3 position{0.0f}, normal{0.0f}, wi{0.0f}, flux{0.0f}, albedo{0.0f}, f0{0.0f};
    float alpha = 0.0f, xi = 0.0f, range = 0.0f;
    glm::vec3 center{0.0f};       // bound centre (spheroid or diffuse sphere)
    glm::vec3 axis{0.0f};         // glossy: unit ω_r
    float a = 0.0f, b = 0.0f;     // glossy spheroid semi-axes
    float radius = 0.0f;          // diffuse sphere radius
    int interleaveClass = 0;
    int classIndex = 0;           // position among its class's live VPLs of its kind (tile lists use it)
};

// One tile's list from the tiled method (Settings::captureTileLists): the classIndex of each VPL of one
// kind that survived culling against one half (0 = near, 1 = far) of one tile of one class's sub-image.
struct TileList {
    int interleaveClass = 0, tileX = 0, tileY = 0, half = 0;
    bool glossy = false;
    std::vector<std::uint32_t> vplIndices;
};

class Context {
public:
    // Throws std::runtime_error with a clear message (no GL 4.5, no decode function, ...).
    static std::unique_ptr<Context> create(const ContextDesc& desc);
    virtual ~Context() = default;

    // Renders indirect irradiance E into `outIrradiance` (RGBA32F, inputs.size). Settings may change
    // between any two frames; nothing needs recreating. Throws std::invalid_argument on bad settings.
    virtual void render(const FrameInputs& inputs, const Settings& settings, GLuint outIrradiance) = 0;
    // Statistics of the last frame (reads back counts; not for the hot path).
    virtual FrameStats stats() = 0;
    // The last frame's pass times alone, without any read-back.
    virtual const std::vector<PassTime>& passTimes() const = 0;
    // The live VPLs of the last frame, read back from the GPU.
    virtual std::vector<Vpl> dumpVpls() = 0;
    virtual TimingClock timingClock() const = 0;
    // The per-pixel counters of the last frame rendered with Settings::counters: SLC_COUNTERS_PER_PIXEL (5)
    // uints per pixel, GL row order (bottom row first): glossy positives, glossy true positives, diffuse
    // positives, diffuse true positives, geometry (0/1). Empty without counters.
    virtual std::vector<std::uint32_t> pixelCounters() = 0;
    // Testing/debugging: the cluster lists `clustered` built last (the last chunk of the last kind shaded):
    // cluster id = ((class·tilesY + tileY)·tilesX + tileX)·slices + slice, slice = slcDepthSlice(view depth,
    // sliceNear, sliceScale, slices); lists hold class-local VPL indices (Vpl::classIndex) from chunkStart.
    struct ClusterLists {
        glm::ivec2 tiles{0, 0};
        int slices = 0;
        float sliceNear = 0.0f, sliceScale = 0.0f;
        std::uint32_t chunkStart = 0;
        std::vector<std::uint32_t> counts, offsets, lists;
    };
    virtual ClusterLists clusterLists() = 0;
    // Testing/debugging: the tile lists of the last tiled frame rendered with Settings::captureTileLists.
    virtual std::vector<TileList> tileLists() = 0;

protected:
    Context() = default;
};

// Interleaving helpers shared with the host and the tests (CPU reference of the module's choices).
// Site subsets: class k gets slots [first_k, first_k + count_k) of a fixed shuffle of the sites keyed on
// vplSeed; counts differ by at most one when sites is not a multiple of K². A class's VPLs carry
// sites / count_k times the flux (K² when it divides).
struct ClassSlots {
    std::uint32_t first = 0, count = 0;
    float fluxScale = 1.0f;  // sites / count
};
std::vector<ClassSlots> classSlots(int sites, int interleave);
// slot → site: a Fisher–Yates shuffle driven by slcHash, so C++ and any other host get the same order.
std::vector<std::uint32_t> shuffleSites(int sites, std::uint32_t vplSeed);
// The pixel class of a pixel: (x mod K) + K·(y mod K).
inline int pixelClass(int x, int y, int interleave) { return x % interleave + interleave * (y % interleave); }
// The RSM stratification: sites form a gridX × gridY grid with gridX·gridY = sites exactly (gridX is the
// largest divisor of sites not above its square root), so the strata tile the whole RSM.
glm::ivec2 siteGrid(int sites);

}  // namespace slc
