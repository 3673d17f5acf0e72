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
// Receivers are diffuse unless Settings::glossyReceivers asks for their GGX lobes too: the radiance a user
// sees is (ρ/π)·E, plus L_s (a second output) with glossy receivers. VPL-to-receiver visibility is off
// by default (V = 1); Settings::visibility = Exact traces a shadow ray per contributing VPL against the
// host's triangles (FrameInputs::geometry).
// Threading: every call must come from the thread whose GL context is current; several Contexts may
// coexist (one per GL context, or several in one). A Context may also render from another GL context that
// shares the one it was made in (its buffers, textures and programs): its container objects (vertex arrays,
// framebuffers) are made in whichever context is current, per pass; only TimingClock::Query's timer queries
// stay the first context's, so such a host times with TimingClock::Finish. GL state: render() gives back every piece of state its
// passes touch, as the host left it (framebuffers, viewport, scissor box, program, vertex array, the
// enables, cull/front face, polygon mode, blend equations and functions, colour mask, the raster passes'
// fixed-function state (primitive restart, logic op, sample state, polygon offset, sRGB writes, clip
// distances, clip control, depth range, provoking vertex: set to the module's own), texture and sampler
// bindings of units 0 .. SLC_UNITS − 1, image units 0 .. SLC_IMAGES − 1, storage bindings 0 ..
// SLC_STORAGE_BINDINGS − 1, uniform binding 0, all in <slc/shared.h>; the full list is in
// src/state_guard.h), and samples the host's textures with sampler 0 whatever sampler the host bound.
//
// Description and settings structs follow one rule: zero means "use the default"; resolveDefaults says
// which. Debugging hooks (tile and cluster lists) live in <slc/debug.h>.
//
// Loader-neutral: this header includes no GL header, so it goes before or after the host's own (glad 1 or
// 2, GLEW, libepoxy, <GL/gl.h>): GL names are std::uint32_t (GLuint), and the module loads the entry points
// it uses itself, through ContextDesc::getProcAddress, into a loader of its own whose symbols share no name
// with any host's (every one starts with slc_; see docs/integrating.md).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace slc {

// A GL object name (GLuint) of the host's: a texture.
using GlName = std::uint32_t;
// The context's get-proc function: eglGetProcAddress, glfwGetProcAddress, OSMesaGetProcAddress,
// wglGetProcAddress... cast to this type (they differ only in the pointer type they return).
using ProcLoader = void* (*)(const char* name);

enum class Method { Tiled, NoCull, Reference, Splat, Clustered };
// The values are SLC_BOUND_* of glsl/common/slc_bounds.glsl (static_asserted in the module): the shaders'
// bound mode is int(bound).
enum class Bound { Ellipsoid = 0, Sphere = 1, TightSphere = 2 };
// Temporal accumulation (Settings::temporal): Off renders each frame on its own; Accumulate draws a fresh
// VPL set per frame (FrameInputs::frameIndex advances the seeds) and blends it into a per-pixel history the
// context owns, reprojected through FrameInputs::previousViewProj (docs/temporal.md).
enum class Temporal { Off, Accumulate };
// What accumulation does with its history when the light or the scene changed (FrameInputs::rsmGeneration
// bumped, 0, or another light): Gradient keeps it except in the blocks whose new frame disagrees with it
// beyond its own noise (a temporal gradient test); Reset drops it everywhere (each such frame unbiased).
enum class TemporalChange { Gradient, Reset };
// The filter's edge-stopping weight besides the normal's (Settings::filterEdge): Plane, the neighbour's
// distance from the pixel's tangent plane in pixel footprints (open along a grazing floor); Depth, the
// relative view-depth step (the weight before Plane, which shuts between the rows of a grazing floor and
// leaves horizontal bands), for comparison.
enum class FilterEdge { Plane, Depth };
// What a glossy VPL emits (Settings::glossyVpls): Patch, the lobe of the RSM patch it stands for (the mean
// normal of the patch's texels, α widened by their spread; docs/derivations.md §4), which converges to the
// point VPLs' image as the sites grow (the patch shrinks to a texel); Point, the lobe of its sample texel
// alone (the paper's).
enum class GlossyVpls { Patch, Point };
// Where the sites fall in the RSM: one per stratum of a uniform grid (the paper's), or the same jittered
// pattern warped through the frame's CDF of expected contribution (unbiased by 1/pdf).
enum class SiteSampling { Strata, Importance };
enum class Conservative { Auto, Hardware, GeometryShader };
// The values are SLC_LIGHT_* of glsl/common/slc_abi.glsl (static_asserted in the module). The module
// needs only where ω_i points: towards LightDesc::position (Spot, Point) or against LightDesc::direction
// (Directional). A point light's RSM may use any parametrization of the sphere (the engine's is a 3×2 cube
// atlas), as long as each texel holds the flux arriving at its surface.
enum class LightType { Spot = 0, Directional = 1, Point = 2 };

// VPL-to-receiver visibility (Settings::visibility; docs/visibility.md). Off: every VPL sees every receiver
// (V = 1, the paper's real-time setting), so indirect light leaks through occluders. Exact: a shadow ray
// for every VPL whose contribution is non-zero after the roulette, against the host's triangles
// (FrameInputs::geometry) in a BVH the context builds; every method still gives nocull's image bit for bit.
// Rays: a shadow ray for only some of those VPLs, by a second roulette (each traced with probability
// q = min(1, c / τ), c its contribution, τ = Settings::visibilityRayThreshold · δ, and weighted 1/q):
// unbiased for the same visible image, at fewer rays; every method still gives nocull's image.
// The values are SLC_VISIBILITY's (glsl/slc/slc_specular.glsl).
enum class Visibility { Off = 0, Exact = 1, Rays = 2 };
// Index width of a GeometryMesh's index buffer. The zero value is the default.
enum class IndexType { UInt32, UInt16 };

// Which VPL kinds exist or are shaded. `All` = both.
enum class VplKinds : std::uint32_t { All = 0, Diffuse = 1, Glossy = 2 };
bool includesDiffuse(VplKinds kinds);
bool includesGlossy(VplKinds kinds);

// How the module times its passes. Finish brackets each pass with glFinish and a steady clock (a stall by
// design: software renderers run a command when it is flushed, not when it is timed, so their timer queries
// measure nothing); Query uses GL_TIMESTAMP queries read back frames later, never stalling. Auto picks
// Finish on software renderers (llvmpipe, softpipe, swrast, SwiftShader) and Query elsewhere.
enum class TimingClock { Auto, Finish, Query };
TimingClock resolveTimingClock(TimingClock requested, const std::string& glRenderer);
bool isSoftwareRenderer(const std::string& glRenderer);

struct PassTime {
    std::string name;
    double ms = 0.0;
};

// What a method does, for hosts and tools that sweep methods (slc_bench) and must know which settings apply.
struct MethodTraits {
    bool roulette = false;  // evaluates VPLs by the roulette (Settings::delta applies); `reference` does not
    bool culls = false;     // skips VPLs whose ranges miss a receiver (Settings::bound and tile apply)
    bool raster = false;    // rasterizes the bounds' proxies (Settings::conservative applies to `clustered`)
};
MethodTraits methodTraits(Method method);

// Names of every public enum: toString gives the name the CLI and the stats use, parse reads it back and
// returns false on an unknown name. names<Enum>() lists every value's name in order, for usage texts.
const char* toString(Method method);
const char* toString(Bound bound);
const char* toString(VplKinds kinds);
const char* toString(Conservative conservative);
const char* toString(LightType type);
const char* toString(TimingClock clock);
bool parse(const std::string& text, Method& out);
bool parse(const std::string& text, Bound& out);
bool parse(const std::string& text, VplKinds& out);
bool parse(const std::string& text, Conservative& out);
bool parse(const std::string& text, LightType& out);
bool parse(const std::string& text, TimingClock& out);
const char* toString(Temporal temporal);
const char* toString(TemporalChange change);
const char* toString(FilterEdge edge);
const char* toString(GlossyVpls vpls);
const char* toString(SiteSampling sampling);
const char* toString(Visibility visibility);
bool parse(const std::string& text, Visibility& out);
bool parse(const std::string& text, Temporal& out);
bool parse(const std::string& text, TemporalChange& out);
bool parse(const std::string& text, FilterEdge& out);
bool parse(const std::string& text, GlossyVpls& out);
bool parse(const std::string& text, SiteSampling& out);
// Every value of an enum, in declaration order (Method, Bound, VplKinds, Conservative, LightType,
// TimingClock, Temporal, TemporalChange, FilterEdge, GlossyVpls, SiteSampling, Visibility), and "a|b|c" of their names.
template <class Enum> const std::vector<Enum>& allValues();
template <> const std::vector<Method>& allValues<Method>();
template <> const std::vector<Bound>& allValues<Bound>();
template <> const std::vector<VplKinds>& allValues<VplKinds>();
template <> const std::vector<Conservative>& allValues<Conservative>();
template <> const std::vector<LightType>& allValues<LightType>();
template <> const std::vector<TimingClock>& allValues<TimingClock>();
template <> const std::vector<Temporal>& allValues<Temporal>();
template <> const std::vector<TemporalChange>& allValues<TemporalChange>();
template <> const std::vector<FilterEdge>& allValues<FilterEdge>();
template <> const std::vector<GlossyVpls>& allValues<GlossyVpls>();
template <> const std::vector<SiteSampling>& allValues<SiteSampling>();
template <> const std::vector<Visibility>& allValues<Visibility>();
template <class Enum> std::string joinedNames(const char* separator = "|") {
    std::string out;
    for (Enum value : allValues<Enum>()) out += (out.empty() ? "" : separator) + std::string(toString(value));
    return out;
}

// Limits, stated where they are enforced and reported (never silently truncated) when hit.
constexpr int kDefaultVplSites = 65536;
constexpr int kMaxVplSites = 1 << 22;  // 4 Mi sites × 2 kinds × 2 × 64 B = 1 GiB of VPLs; a kind's buffer
                                       // beyond a storage block is bound in at most 4 windows of one block
                                       // (VplBuffers; 2^21 sites each at llvmpipe's 128 MiB)
constexpr int kDefaultInterleave = 8;
constexpr int kMaxInterleave = 32;  // 1024 pixel classes
// Settings::glossyInterleave's default for K: K / 2 for an even K ≥ 4, else K. Glossy VPLs are few and
// sharp: at K = 8 the glossy VPLs at 4 × 4 take one frame of `caustic` at 160 × 90 from 0.99 to 0.66 of
// the baseline renderer's error against the converged truth, `room` from 0.68 to 0.65 (docs/derivations.md §7).
constexpr int defaultGlossyInterleave(int interleave) {
    return interleave >= 4 && interleave % 2 == 0 ? interleave / 2 : interleave;
}
constexpr int kDefaultTile = 16;
constexpr int kMaxTile = 32;  // T × T ≤ 1024 invocations per work group
// δ default: 2π·ε/E with a display error ε = 1/256 at exposure E = 1 (docs/derivations.md §1.1, JCGT form).
constexpr float kDefaultDelta = 2.0f * 3.14159265358979f / 256.0f;
// Temporal accumulation: a pixel's history counts at most this many frames (Settings::historyCap); the
// blend is the running mean 1/n up to the cap and an exponential average of weight 1/cap beyond it.
constexpr int kDefaultHistoryCap = 256;
constexpr int kMaxHistoryCap = 1 << 24;  // n is a float in the history texture: exact up to 2^24
// The smallest δ: ranges grow as δ^(-1/2) and are clamped at SLC_MAX_RANGE (1e12) beyond that.
constexpr float kMinDelta = 1e-20f;
// The largest Settings::visibilityEpsilon: a hundredth of the scene's diagonal already lets light through
// thin walls.
constexpr float kMaxVisibilityEpsilon = 1e-2f;
// Visibility::Rays' default τ / δ (docs/visibility.md has the rays a pixel and the error it gives) and its
// largest value (at 1e6 · δ almost nothing is traced).
constexpr float kDefaultVisibilityRayThreshold = 2.0f;
constexpr float kMaxVisibilityRayThreshold = 1e6f;

struct ContextDesc {
    // Required: the module loads the GL 4.5 entry points it uses through it (into its own loader).
    ProcLoader getProcAddress = nullptr;
    // GLSL that defines `SlcSurface slcDecodeSurface(ivec2 pixel)`, reading the host's G-buffer through
    // slcGbuffer0..3 and slcDepth and the helpers of glsl/slc/slc_surface.glsl. Required.
    // It may start from slcDefaultSurface(), so fields added to SlcSurface later keep defined values.
    // Context::create compiles it: a mistake fails there, with the driver's log and line numbers counted
    // within this text, named by surfaceDecodeName.
    const char* surfaceDecodeGlsl = nullptr;
    const char* surfaceDecodeName = nullptr;  // how errors name the decode text; default "surfaceDecodeGlsl"
    // Optional GLSL that defines `SlcRsmTexel slcDecodeRsm(ivec2 texel)`, reading an RSM of the host's own
    // layout through slcRsm0..3 (FrameInputs::rsm; unused entries 0), starting from slcDefaultRsmTexel()
    // (glsl/slc/slc_rsm.glsl documents each field). Null: the standard layout below (slc::Rsm writes it).
    // Compiled by Context::create like the surface decode, named by rsmDecodeName in errors.
    const char* rsmDecodeGlsl = nullptr;
    const char* rsmDecodeName = nullptr;  // default "rsmDecodeGlsl"
    // Optional GLSL that defines `bool slcOccludes(uint primitive, vec2 barycentrics)`: whether the host's
    // triangle `primitive` (meshes in GeometryMesh order, each mesh's triangles per instance) blocks a
    // shadow ray at the hit (barycentrics of its second and third vertex), e.g. by an alpha mask. It reads
    // the host's data through the module's samplers `samplerBuffer slcOcclusionData` and `sampler2DArray
    // slcOcclusionTextures` (FrameInputs::occlusion; a resource of its own is refused, like a decode's).
    // Null: every triangle is opaque.
    const char* occlusionGlsl = nullptr;
    const char* occlusionName = nullptr;  // default "occlusionGlsl"
    TimingClock timing = TimingClock::Auto;
    const char* label = nullptr;  // prefix of every GL label; default "slc"
};

struct LightDesc {
    LightType type = LightType::Spot;
    glm::vec3 position{0.0f};                // world; spot lights
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit, the way the light shines
};

// The host's triangles, for visibility's shadow rays (FrameInputs::geometry): world-space positions read
// from the host's GL buffers, by name. Every triangle occludes, from both sides (the host's occlusion hook,
// ContextDesc::occlusionGlsl, may let light through where a material is cut out).
struct GeometryMesh {
    GlName positions = 0;            // GL buffer whose vertices start with three floats: the position
    std::size_t positionOffset = 0;  // bytes to the first vertex's position
    std::size_t positionStride = 0;  // bytes from one vertex to the next; 0 = 12 (packed positions)
    std::uint32_t vertexCount = 0;   // vertices the mesh may name (indices are checked against it)
    GlName indices = 0;              // GL buffer of triangle indices; 0 = vertices in order, three a triangle
    IndexType indexType = IndexType::UInt32;
    std::size_t indexOffset = 0;   // bytes to the mesh's first index
    std::uint32_t indexCount = 0;  // indices, three a triangle (ignored without an index buffer)
    // Object → world, one per instance; empty: once, as stored (the positions are world space).
    std::vector<glm::mat4> instances;
    // True: its triangles block every ray they meet without asking the occlusion hook (as opaque geometry
    // skips the any-hit shader in DXR and Vulkan ray tracing), which saves the hook's cost at each hit.
    // False: the hook (ContextDesc::occlusionGlsl) decides at each hit; the default hook blocks.
    bool opaque = false;
};
struct Geometry {
    std::vector<GeometryMesh> meshes;
    // A number the host changes whenever any mesh's positions, indices, instances or opaque flag change: the context
    // rebuilds its BVH only when it changes. 0: the module cannot know, and rebuilds every frame.
    std::uint64_t version = 0;
};
// Visibility's limit, stated here and refused by name when passed (never truncated): every mesh's
// triangles times its instances (twice the engine's glTF limit).
constexpr std::size_t kMaxGeometryTriangles = std::size_t(1) << 24;

// What the host's occlusion hook reads (ContextDesc::occlusionGlsl), bound while the frame casts shadow
// rays. A texture the hook reads must be given (a frame without it is refused, naming it); 0 otherwise.
struct OcclusionInputs {
    GlName data = 0;      // a GL_TEXTURE_BUFFER texture: slcOcclusionData (e.g. per-triangle texture coordinates)
    GlName textures = 0;  // a GL_TEXTURE_2D_ARRAY texture: slcOcclusionTextures (e.g. alpha masks)
};

struct FrameInputs {
    // The host's G-buffer, decoded by ContextDesc::surfaceDecodeGlsl. Unused entries may be 0.
    GlName gbuffer[4] = {0, 0, 0, 0};
    GlName depth = 0;  // depth texture the decode function may read
    glm::mat4 view{1.0f}, proj{1.0f};
    glm::ivec2 size{0, 0};  // G-buffer and output size in pixels
    // The RSM. Without ContextDesc::rsmDecodeGlsl, in this standard layout (all 2D, same size, texel-centre
    // sampling; <slc/rsm.h> allocates it, glsl/slc/slc_rsm_write.glsl writes it and defines the flux);
    // with it, in the host's layout: sites stratify [0, rsmSize) and each texel is read by slcDecodeRsm.
    //   rsm[0] RGBA32F  xyz = world position, w = 1 where there is a surface, 0 elsewhere
    //   rsm[1] RGBA16F+ xyz = unit world normal, w = perceptual roughness
    //   rsm[2] RGBA32F  rgb = flux Φ arriving at the texel (W), w = metallic
    //   rsm[3] RGBA16F+ rgb = base colour (linear), w = specular factor (KHR_materials_specular)
    GlName rsm[4] = {0, 0, 0, 0};
    glm::ivec2 rsmSize{0, 0};
    LightDesc light;
    // The VPL kinds the host's surfaces can produce (the host knows its materials): a scene without glossy
    // surfaces generates, stores and shades no glossy VPLs. `All` when unsure.
    VplKinds sceneVplKinds = VplKinds::All;
    // A number the host changes whenever the RSM's contents change (geometry, materials, light, RSM size).
    // VPLs, their random ranges and bounds depend on the RSM, the light and the settings, not on the camera:
    // when this is non-zero and equal to the frame that made the current VPLs (with the same light, seeds,
    // δ, sites and K), the frame reuses them and lists "vpl_generation (reused)" in skippedPasses; with
    // the receiver-aware roulette (Settings::receiverRoulette) ranges follow the receivers, so only the
    // generation is reused ("vpl_generation.generate (reused)") and the range pass runs. 0: the module
    // cannot know, and regenerates every frame.
    std::uint64_t rsmGeneration = 0;
    // Under temporal accumulation keep rsmGeneration honest too: left at 0, every frame counts as a change of
    // the RSM, so the change test runs each frame and drops good history (measured: 6–44 % of a static
    // scene's pixels a frame, the image 3.4 % off the converged one after 16 frames instead of 1.2 %); the
    // context warns of it once (FrameStats::warnings).
    // Temporal accumulation (Settings::temporal) only. The frame's number: the seeds of its VPL set advance
    // with it (frame 0 draws the set of Settings::seed and vplSeed), and the history carries on only from
    // the frame numbered one less; any other number starts a new accumulation.
    std::uint32_t frameIndex = 0;
    // The previous frame's proj · view, through which the history is reprojected. All zero (the default):
    // the same as this frame's (a still camera).
    glm::mat4 previousViewProj{0.0f};
    // The host's triangles, read with Settings::visibility = Exact (required then; ignored otherwise).
    Geometry geometry;
    OcclusionInputs occlusion;  // the occlusion hook's textures (ContextDesc::occlusionGlsl)
};

struct Settings {
    Method method = Method::Tiled;
    Bound bound = Bound::Ellipsoid;
    float delta = 0.0f;         // 0 = kDefaultDelta
    std::uint32_t seed = 0;     // ξ per VPL = hash(seed, VPL id)
    std::uint32_t vplSeed = 0;  // sites' jitter and the class shuffle
    int vplSites = 0;           // 0 = kDefaultVplSites
    int interleave = 0;         // K; 0 = kDefaultInterleave
    // K_g: glossy VPLs are interleaved K_g × K_g, a divisor of K (each glossy group serves (K / K_g)² pixel
    // classes, and each pixel evaluates (K / K_g)² times as many glossy VPLs, of less flux each). With the
    // filter on and K_g < K, the glossy VPLs' part of each output is filtered apart at radius max(K_g, 2).
    // 0 = the default, defaultGlossyInterleave(K): K / 2 for an even K ≥ 4, else K.
    int glossyInterleave = 0;
    int tile = 0;  // 0 = kDefaultTile
    bool filter = true;
    FilterEdge filterEdge = FilterEdge::Plane;
    // Per-pixel counters (FrameStats::countersValid, Context::pixelCounters); with visibility a frame also
    // shades once more without its shadow rays, to time them (VisibilityStats::traceMs).
    bool counters = false;
    VplKinds kinds = VplKinds::All;  // which kinds to shade
    GlossyVpls glossyVpls = GlossyVpls::Patch;
    SiteSampling siteSampling = SiteSampling::Strata;
    Conservative conservative = Conservative::Auto;
    // Keep last frame's VPLs, random ranges and bounds (no generation, no range pass) while the camera moves:
    // the viewer's "freeze culling", even if the RSM or the light changed. Ignored on the first frame and
    // whenever sites, seeds, K or δ change.
    bool freezeVpls = false;
    // Per-pixel tests: a listed VPL is evaluated at a pixel only when the pixel lies in its own bound and in
    // front of its tangent plane. Never changes the image (only receivers the roulette rejects are skipped);
    // counters' `evaluations` then count what is left. Off by default: on llvmpipe it costs time (measured
    // 4 % on caustic, glossy only, 17 % on room at 1920×1080), since neighbouring pixels share SIMD lanes and
    // rarely skip together; on GPUs it is unmeasured here.
    bool pixelTests = false;
    // `tiled` only: each pixel walks the list of its Modified HalfZ half, as in the paper, instead of its
    // sub-tile's (the tile's 4 × 4 sub-tiles, each tested again: same image, lists about 2.8 times shorter
    // on caustic). For comparison.
    bool halfZLists = false;
    // `tiled` only: test every class VPL against every tile, as in the paper, instead of first against
    // coarse tiles of 4 × 4 tiles and then only the coarse tile's survivors per tile (same image, less
    // culling work). For comparison.
    bool flatCulling = false;
    // Glossy receivers (the paper's future work): besides E, the indirect radiance L_s that each receiver's
    // GGX lobe (SlcSurface::roughness and f0, from the host's decode) reflects towards the camera, from the
    // same VPLs, the same roulette decisions and the same 1/p weights (unbiased; every method gives nocull's
    // L_s bit for bit), into render()'s outSpecular. Off by default: E and the cost are then unchanged.
    bool glossyReceivers = false;
    // With glossyReceivers: the receiver-aware roulette. Each receiver raises its own probability of
    // evaluating a VPL by s = π·f_s·cos θ_x (its GGX lobe towards the VPL against Lambert's 1/π) clamped
    // to [1, SLC_RECEIVER_SCALE_MAX]: unbiased, lower variance of L_s on glossy receivers (and of E there),
    // more evaluations. Ranges are built for δ/S_k, S_k the largest bound of s over class k's receivers
    // (one reduction pass over the G-buffer), so they follow the camera: a frame with an unchanged RSM
    // then still runs the range pass. Off (the default): the constant-δ roulette, and E is the image
    // without glossy receivers. Ignored without glossyReceivers.
    bool receiverRoulette = false;
    // The classic VPL artefact fix, off by default (0): 1/l² is evaluated with l ≥ minDistance (world
    // units) in every method, `reference` included. Biased: it removes the energy of receivers closer than
    // minDistance to a VPL (the bright blotches next to VPLs), lowering variance; slc_render's stats report
    // the share of E it removed. Culling stays exact (it only lowers each roulette probability). At most
    // the shared header's SLC_MAX_RANGE (1e12, past which nothing is lit), so that minDistance² is finite.
    float minDistance = 0.0f;
    // Temporal accumulation (enum Temporal; docs/temporal.md). Off: each frame on its own, as before it
    // existed. With Accumulate, the first frame of an accumulation is the Off frame bit for bit; every
    // method still gives nocull's image, frame by frame.
    Temporal temporal = Temporal::Off;
    TemporalChange temporalChange = TemporalChange::Gradient;
    int historyCap = 0;  // frames a pixel's history counts at most; 0 = kDefaultHistoryCap
    // VPL-to-receiver visibility (enum Visibility). Exact needs FrameInputs::geometry.
    Visibility visibility = Visibility::Off;
    // The shadow ray's ε relative to the scene's bounding-box diagonal (glsl/common/slc_visibility.glsl
    // states the convention); 0 = SLC_VISIBILITY_DEFAULT_EPSILON (1e-4). At most kMaxVisibilityEpsilon.
    float visibilityEpsilon = 0.0f;
    // Visibility::Rays: τ / δ, the shadow-ray roulette's threshold in units of δ; 0 =
    // kDefaultVisibilityRayThreshold. A VPL contributing c ≥ τ is always traced; below, with probability c / τ.
    float visibilityRayThreshold = 0.0f;
};

// The settings a frame runs with: every zero replaced by its default (delta → kDefaultDelta, vplSites →
// kDefaultVplSites, interleave → kDefaultInterleave, glossyInterleave → defaultGlossyInterleave(K), tile → kDefaultTile, historyCap → kDefaultHistoryCap); other fields unchanged. The
// module, slc_render's stats, the viewer and the bench all resolve through this one function. GPU-free.
Settings resolveDefaults(const Settings& settings);

// With Settings::temporal = Accumulate, frame `frameIndex` (FrameInputs::frameIndex) draws its VPL set with
// these settings: the seeds advanced frameIndex steps (frame 0: unchanged). Rendered without accumulation
// (with point glossy VPLs: patch lobes shrink as the history grows), they give that frame's own image, of
// which an accumulation's history is the running mean. GPU-free.
Settings accumulationFrameSettings(const Settings& settings, std::uint32_t frameIndex);

// The bytes a Context holds per pixel of a frame at these settings, beside its VPLs: the filter's guide
// (RGBA32UI) and temporary (RGBA32F), with split kinds (K_g < K, the filter on) a glossy part per output and a second
// temporary (RGBA32F each), the per-pixel counters with Settings::counters, and temporal accumulation's
// history with Settings::temporal (TemporalStats::historyBytes once allocated). For a host's memory
// budget. GPU-free.
std::size_t contextBytesPerPixel(const Settings& settings);

// Checks settings without a GL context; returns an empty string when they are valid, else the reason.
std::string validate(const Settings& settings);
std::string validate(const FrameInputs& inputs);

// VPLs per pixel with geometry: positives are in the pixel's list (tile, cluster, fragment; the paper's
// measure), evaluations had their intensity computed (they passed the per-pixel bound and half-space
// tests), true positives passed the roulette; truePositives ≤ evaluations ≤ positives.
struct KindCounters {
    double positives = 0, truePositives = 0, falsePositives = 0;
    double evaluations = 0;
};

// The state of temporal accumulation after a frame (Settings::temporal).
struct TemporalStats {
    bool accumulating = false;     // Settings::temporal was Accumulate
    bool kept = false;             // the frame blended into a history (false: it started one)
    std::string reset;             // why it started one: "first frame", "frame index", "settings", "size",
                                   // "light" (TemporalChange::Reset), "geometry" (visibility); empty when kept
    bool gradient = false;         // the light or scene had changed and the gradient test ran
    double meanHistory = 0.0;      // frames in the history, averaged over the pixels with geometry
    double rejectedShare = 0.0;    // of those pixels, the share whose history this frame rejected
                                   // (disoccluded, another surface, or a failed gradient test); 0 on a reset
    std::size_t historyBytes = 0;  // the context's memory for the history (every texture, both copies)
};

// Visibility after a frame (Settings::visibility = Exact; all zero otherwise).
struct VisibilityStats {
    bool enabled = false;
    bool rebuilt = false;              // this frame built the BVH (the geometry's version changed, or is 0)
    std::uint64_t version = 0;         // FrameInputs::geometry.version the BVH was built from
    std::size_t triangles = 0;         // in the BVH
    std::size_t skippedTriangles = 0;  // zero-area, non-finite or beyond SLC_MAX_RANGE: they occlude nothing
    std::size_t nodes = 0;
    int depth = 0;          // the deepest leaf's level
    std::size_t bytes = 0;  // the BVH's GPU memory
    double buildMs = 0.0;   // the last build: read-back, build and upload (CPU wall clock)
    float epsilon = 0.0f;   // the shadow ray's ε, world units
    // With Settings::counters (FrameStats::countersValid): shadow rays per pixel with geometry (the true
    // positives with a non-zero contribution) and BVH nodes each ray's walk visited, on average.
    double raysPerPixel = 0.0, nodesPerRay = 0.0;
    // With Settings::counters, the time of the shadow rays: a frame with counters shades twice, once with
    // visibility off (the same lists and counters, no rays: cullShadeWithoutVisibilityMs) and then as set,
    // and traceMs is the cull_shade pass's time less that one's (the shading's rays, their walks and their
    // divergence; it may come out slightly negative when the rays cost less than the timing's noise).
    double cullShadeWithoutVisibilityMs = 0.0, traceMs = 0.0;
};

struct FrameStats {
    std::vector<PassTime> passes;  // rsm is the host's; here: vpl_generation, cull_shade, filter, ...
    int vplSites = 0;
    int vplWindows = 1;                   // windows each VPL buffer is bound in: 1 within the driver's largest
                                          // storage block, up to 4 beyond it (kMaxVplSites)
    bool vplTexelReads = false;           // the passes read the VPL records as buffer texels (the records fit
                                          // the driver's largest buffer texture), not from the storage blocks
    int diffuseVpls = 0, glossyVpls = 0;  // live VPLs (zero flux dropped)
    float rangeScale = 1.0f;              // the largest S_k the ranges were built for δ/S_k with (1 unless
                                          // Settings::receiverRoulette)
    std::vector<std::string> skippedPasses;
    // What the context warns a host of, once per Context, in the frame that first meets it (also sent as
    // a GL debug message of type GL_DEBUG_TYPE_PERFORMANCE from GL_DEBUG_SOURCE_THIRD_PARTY): e.g. a
    // geometry version of 0 under visibility, which rebuilds the BVH every frame.
    std::vector<std::string> warnings;
    TimingClock timingClock = TimingClock::Finish;
    bool countersValid = false;
    KindCounters glossy, diffuse;
    std::string conservative;  // clustered: "hw-nv", "hw-intel" or "gs" (emulation); else empty
    TemporalStats temporal;
    VisibilityStats visibility;
};

// One VPL as every pass evaluates it: decoded from its stored 64-byte record (SlcPackedVpl in the shared
// header), for tests and --dump-vpls. A record keeps its kind's colour only: albedo is a diffuse VPL's ρ
// (0 for glossy ones), f0 and alpha a glossy VPL's (0 and 1 for diffuse ones).
struct Vpl {
    bool glossy = false;
    std::uint32_t site = 0;
    glm::vec3 position{0.0f}, normal{0.0f}, wi{0.0f}, flux{0.0f}, albedo{0.0f}, f0{0.0f};
    float alpha = 0.0f, xi = 0.0f, range = 0.0f;
    glm::vec3 center{0.0f};    // bound centre (spheroid or diffuse sphere)
    glm::vec3 axis{0.0f};      // glossy: unit ω_r
    float a = 0.0f, b = 0.0f;  // glossy spheroid semi-axes
    float radius = 0.0f;       // diffuse sphere radius
    int interleaveClass = 0;   // glossy: the canonical class of its glossy group (slcCanonicalClass)
    int classIndex = 0;        // position among its class's live VPLs of its kind (tile lists use it)
};

// The images render() writes, one per Output (identifiers with a count). Each is a host texture: RGBA32F,
// complete, at least FrameInputs::size, and no other output's texture.
enum class Output {
    Irradiance,  // E, the indirect irradiance: always written
    Specular,    // L_s, the receivers' indirect specular radiance: with Settings::glossyReceivers (else ignored)
    Count
};
constexpr int kOutputCount = int(Output::Count);
struct Outputs {
    GlName textures[kOutputCount] = {};  // 0: none (only for an output the settings do not write)
    GlName& operator[](Output output) { return textures[int(output)]; }
    GlName operator[](Output output) const { return textures[int(output)]; }
};

class Context {
public:
    // Throws std::runtime_error with a clear message (no GL 4.5, no decode function, ...).
    static std::unique_ptr<Context> create(const ContextDesc& desc);
    // Deletes the context's GL objects (buffers, textures, programs, queries): destroy it while its GL
    // context is current, before that context goes (afterwards the GL calls have nothing to act on, and
    // some drivers crash in them). A host whose GL context is already gone calls release() first.
    virtual ~Context() = default;
    // Forgets the context's GL names: its destruction then makes no GL call at all (the names went with the
    // GL context that held them). After it, only destruction is allowed: render() throws std::logic_error.
    virtual void release() = 0;

    // Renders indirect irradiance E into outputs[Output::Irradiance] (`outIrradiance`: RGBA32F, complete, at
    // least inputs.size), and every other output its settings write (Output). Settings
    // may change between any two frames; nothing needs recreating. Throws std::invalid_argument on bad
    // settings or inputs, naming the field and what it got: a texture name that is no texture, an output
    // that is not RGBA32F, is incomplete or is smaller than inputs.size, a G-buffer texture smaller than
    // inputs.size, RSM textures not of the layout below or not of rsmSize. When it returns, E is visible to
    // every later GL command (the memory barrier is the module's): no barrier is needed before using it.
    // With Settings::glossyReceivers, also L_s into `outSpecular` (RGBA32F, complete, at least inputs.size,
    // not outIrradiance; checked as outIrradiance is), filtered as E is when Settings::filter is on; the
    // engine composites (ρ/π)·E + L_s. Without it outSpecular is ignored (0 is fine). The overloads with
    // GL names are the same call.
    virtual void render(const FrameInputs& inputs, const Settings& settings, const Outputs& outputs) = 0;
    void render(const FrameInputs& inputs, const Settings& settings, GlName outIrradiance, GlName outSpecular) {
        Outputs outputs;
        outputs[Output::Irradiance] = outIrradiance;
        outputs[Output::Specular] = outSpecular;
        render(inputs, settings, outputs);
    }
    void render(const FrameInputs& inputs, const Settings& settings, GlName outIrradiance) {
        render(inputs, settings, outIrradiance, 0);
    }
    // Statistics of the last frame (reads back counts and waits for its pass times; not for the hot path).
    virtual FrameStats stats() = 0;
    // Pass times without a wait or a read-back: with TimingClock::Finish those of the last frame; with
    // Query those of the newest frame whose timer queries have completed (a few frames back on a GPU;
    // empty until the first has), so timing never stalls the pipeline. stats() has the last frame's.
    virtual const std::vector<PassTime>& passTimes() const = 0;
    // The live VPLs of the last frame, read back from the GPU.
    virtual std::vector<Vpl> dumpVpls() = 0;
    virtual TimingClock timingClock() const = 0;
    // The per-pixel counters of the last frame rendered with Settings::counters: SLC_COUNTERS_PER_PIXEL (9)
    // uints per pixel, GL row order (bottom row first): glossy positives, glossy true positives, diffuse
    // positives, diffuse true positives, geometry (0/1), glossy evaluations, diffuse evaluations
    // (slcCounterSlot of the shared header), shadow rays, BVH nodes visited (0 without visibility). Empty
    // without counters.
    virtual std::vector<std::uint32_t> pixelCounters() = 0;

protected:
    Context() = default;
};

// Interleaving helpers shared with the host and the tests (CPU reference of the module's choices).
// Site subsets: class k gets slots [first_k, first_k + count_k) of a fixed shuffle of the sites keyed on
// vplSeed (in slotSites' order); counts differ by at most one when sites is not a multiple of K². A class's VPLs carry
// sites / count_k times the flux (K² when it divides).
struct ClassSlots {
    std::uint32_t first = 0, count = 0;
    float fluxScale = 1.0f;  // sites / count
};
// With glossy VPLs interleaved K_g × K_g (Settings::glossyInterleave, a divisor of K; 0 = K), the classes'
// runs are laid out so that each glossy group's member classes are one run (slcClassAtPosition): the same
// counts, other firsts. K_g = K gives the layout without glossy groups.
std::vector<ClassSlots> classSlots(int sites, int interleave, int glossyInterleave = 0);
// The glossy groups' slots: group g (glossyGroup) holds the runs of its (K / K_g)² member classes, and its
// glossy VPLs carry sites / count_g times the flux.
std::vector<ClassSlots> glossyGroupSlots(int sites, int interleave, int glossyInterleave);
// A Fisher–Yates shuffle of the sites driven by slcHash, so C++ and any other host get the same order: its
// slots [first_k, first_k + count_k) are class k's sites.
std::vector<std::uint32_t> shuffleSites(int sites, std::uint32_t vplSeed);
// slot → site as the module generates VPLs: the shuffle, each class's sites then sorted by the Morton
// code of their stratum (siteMortonKey), so that a class's VPLs run through the RSM, and so through the
// scene, in a space-filling order. The partition stays the shuffle's (each class a random subset); the
// order makes VPLs near each other neighbours in every list and mask (a tile's bits fall into few words).
std::vector<std::uint32_t> slotSites(int sites, int interleave, std::uint32_t vplSeed, int glossyInterleave = 0);
// The Morton (Z-order) code of a site's stratum cell (x, y) = (site mod grid.x, site / grid.x).
std::uint64_t siteMortonKey(std::uint32_t site, glm::ivec2 grid);
// The pixel class of a pixel: (x mod K) + K·(y mod K) (slcPixelClass of the shared header).
int pixelClass(int x, int y, int interleave);
// The glossy group of a pixel class: the pixel's class at K_g (slcGlossyGroup; 0 = K_g = K).
int glossyGroup(int pixelClass, int interleave, int glossyInterleave);
// The RSM stratification: sites form a gridX × gridY grid with gridX·gridY = sites exactly (gridX is the
// largest divisor of sites not above its square root), so the strata tile the whole RSM.
glm::ivec2 siteGrid(int sites);

}  // namespace slc
