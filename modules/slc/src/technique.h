// The module's inside: one culling-and-shading technique per unit, behind one interface.
//
// A frame (ContextImpl::render, context.cpp; its steps in context_frame.cpp), in order:
//
//   checks          the settings, the inputs and the host's textures (settings.cpp, input_checks.cpp)
//   VPL reuse       VplBuffers::ensure and the VplKey: the VPLs kept (frozen), their raw part kept
//                   (an unchanged RSM and light) or made anew
//   uniforms        one block; the filter, the temporal pass and the technique fill their own members
//   vpl_generation  VplGenerator: raw VPLs ─► range pass (ξ, ranges, bounds), unless kept
//   cull_shade      Technique::shade: reads FrameContext, writes FrameOutputs (with visibility, the
//                   BVH's shadow rays)
//   temporal        with accumulation: each output's history, reprojected and blended (temporal.h)
//   filter          each filtered output and its glossy part, with the history's sample counts
//
// Every pass reads the frame's constants from one std140 block (SlcFrameUniforms at SLC_BINDING_FRAME),
// written once per frame before the first pass; per-draw values go through typed gl::Uniform wrappers.
//
// Adding a method: write method_<name>.cpp with a class derived from Technique and a factory
// `std::unique_ptr<Technique> make<Name>Technique(const TechniqueEnv&)`, add its value to slc::Method and one
// line to SLC_TECHNIQUES in techniques.cpp. Nothing else changes: the catalogue of programs, the dispatch
// and the stats come from the registry.
#pragma once

#include "outputs.h"

#include <slc/debug.h>
#include <slc/shared.h>
#include <slc/slc.h>

#include <glkit/shader.h>
#include <glkit/timer.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace slc::detail {

class VplBuffers;
class ProxyMesh;

// What a technique may know about the context, fixed at creation.
struct TechniqueEnv {
    std::string label;                     // prefix of every GL label
    GLenum hardwareConservative = 0;       // GL_CONSERVATIVE_RASTERIZATION_NV or _INTEL; 0 = none
    std::string hardwareConservativeName;  // "hw-nv", "hw-intel"
};

// Compiles programs on first use (through the context's ShaderLibrary), labelled "<label>/<program>".
class Programs {
public:
    Programs(ShaderLibrary& library, std::string label) : mLibrary(library), mLabel(std::move(label)) {}
    const gl::Program& get(ProgramDesc desc) {
        desc.label = mLabel + "/" + desc.label;
        if (mVplWindowed) {
            desc.define("SLC_VPL_WINDOWED", 1);
            desc.label += " (VPL windows)";
        }
        if (mVplTexelReads) desc.define("SLC_VPL_TEXELS", 1);
        else
            desc.label += " (VPL storage reads)";
        return mLibrary.program(desc);
    }
    // Whether the frame's VPL buffers are bound in windows (VplBuffers::windowed): every program then
    // reads them through slc_buffers.glsl's windowed accessors.
    void setVplWindowed(bool windowed) { mVplWindowed = windowed; }
    // Whether readers fetch the compacted records as buffer texels (VplBuffers::texelReads).
    void setVplTexelReads(bool texels) { mVplTexelReads = texels; }

private:
    ShaderLibrary& mLibrary;
    std::string mLabel;
    bool mVplWindowed = false, mVplTexelReads = true;
};

// Typed shader wrappers (a struct of gl::Uniform members built from a gl::Program), made once per program
// right after it links, so every location is looked up once and a missing uniform fails at that point.
template <class Shader> class ShaderCache {
public:
    const Shader& get(Programs& programs, const ProgramDesc& desc) {
        const gl::Program& program = programs.get(desc);
        auto found = mShaders.find(&program);
        if (found == mShaders.end()) found = mShaders.emplace(&program, Shader(program)).first;
        return found->second;
    }

private:
    std::map<const gl::Program*, Shader> mShaders;  // the library keeps programs alive and in place
};

// One frame as a technique sees it. Settings are resolved (no zero means "default" any more).
struct FrameContext {
    const Settings& settings;
    const FrameInputs& inputs;
    const shared::SlcFrameUniforms& uniforms;  // the block bound at SLC_BINDING_FRAME
    VplBuffers& vpls;
    const ProxyMesh& proxy;
    Programs& programs;
    gl::PassTimer& timer;
    FrameStats& stats;
    const std::string& label;

    std::string name(const char* what) const { return label + "/" + what; }
    // Whether this frame shades VPLs of `kind` (SLC_KIND_*): asked for, and generated.
    bool shadesKind(std::uint32_t kind) const {
        return (kind == shared::SLC_KIND_GLOSSY ? uniforms.shadeGlossy : uniforms.shadeDiffuse) != 0u;
    }
    // Binds the host's G-buffer at SLC_UNIT_GBUFFER0.. and its depth at SLC_UNIT_DEPTH (slc_surface.glsl).
    void bindSurface() const;
    // One group per SLC_PIXEL_GROUP² pixels of the frame.
    void dispatchOverPixels() const;
};

class Technique {
public:
    virtual ~Technique() = default;
    // Every program (each permutation once) the technique can build: the catalogue for shader tests.
    virtual std::vector<ProgramDesc> programs() const = 0;
    // GLSL of the technique's own beyond the module's embedded glsl/ (paths it names in programs()), added
    // to the context's library when the context is made. The built-in techniques' shaders are all in glsl/.
    virtual std::vector<ShaderSource> sources() const { return {}; }
    // Refuses settings this driver cannot run (empty = fine); called before any pass of the frame.
    virtual std::string check(const Settings&) const { return {}; }
    // Fills the technique's own members of the frame block (as Filament's Froxelizer fills its part of the
    // per-view block), after the context has filled the members every method reads; a technique without
    // constants of its own leaves the block alone.
    virtual void fillUniforms(shared::SlcFrameUniforms&, const Settings&, const FrameInputs&) const {}
    // Culls and shades the frame's VPLs into out[Output::Irradiance] (and every other output there is), timing its sub-passes on frame.timer as
    // "cull_shade.<part>" where it has parts.
    virtual void shade(FrameContext& frame, const FrameOutputs& out) = 0;
    // Testing/debugging (slc/debug.h): what the last frame built, for techniques that keep lists.
    virtual void setCaptureLists(bool) {}
    virtual void setTileListBudget(std::size_t) {}
    virtual std::vector<debug::TileList> tileLists() const { return {}; }
    virtual debug::ClusterLists clusterLists() const { return {}; }
};

// A shading program (one that calls slcEvaluateAt) for the frame's visibility: with Exact or Rays built with
// SLC_VISIBILITY 1 or 2, so its evaluations cast shadow rays (slc_specular.glsl); with Off unchanged.
inline ProgramDesc withVisibility(ProgramDesc desc, Visibility visibility) {
    if (visibility == Visibility::Off) return desc;
    desc.label += std::string(" (visibility ") + toString(visibility) + ")";
    return desc.define("SLC_VISIBILITY", int(visibility));
}

// Work groups of `group` invocations that cover `count` along one dispatch dimension.
inline GLuint groupsFor(std::size_t count, int group) {
    return GLuint((count + std::size_t(group) - 1) / std::size_t(group));
}
// Groups of `group` invocations that cover `count` as rows (x: groups per row, y: rows) of at most
// SLC_MAX_GROUPS_PER_DIMENSION groups each; the shader's index is slcSpreadIndex (common/slc_abi.glsl).
inline glm::uvec2 spreadGroups(std::size_t count, int group) {
    const std::size_t groups = groupsFor(count, group), most = std::size_t(shared::SLC_MAX_GROUPS_PER_DIMENSION);
    const std::size_t rows = std::max<std::size_t>(1, (groups + most - 1) / most);
    return {GLuint((groups + rows - 1) / rows), GLuint(rows)};
}

// Whether two lights send ω_i the same way (what the VPLs and a temporal history depend on).
inline bool sameLight(const LightDesc& a, const LightDesc& b) {
    return a.type == b.type && a.position == b.position && a.direction == b.direction;
}

// SLC_BOUND_* of a bound (the culling methods' shader permutations and proxy maps): Bound's values are them.
inline int boundMode(Bound bound) { return int(bound); }

// What slc/debug.h and the testing hooks (modules/slc/testing) reach inside a context made by createContext.
class ContextInternals {
public:
    virtual void setCaptureLists(bool capture) = 0;
    virtual void setTileListBudget(std::size_t bytes) = 0;
    virtual void setVplWindowSites(std::uint32_t sites) = 0;
    virtual void setVplTexelReads(bool allowed) = 0;
    virtual const Technique* lastTechnique() const = 0;  // the last frame's, or null before the first
    virtual std::vector<glm::vec4> temporalHistory(Output output) const = 0;

protected:
    ~ContextInternals() = default;
};
// Throws std::invalid_argument for a context that createContext did not make.
ContextInternals& internalsOf(Context& context);

using TechniqueFactory = std::unique_ptr<Technique> (*)(const TechniqueEnv&);
struct TechniqueRegistration {
    Method method;
    TechniqueFactory make;
};
// The module's techniques, one entry per Method.
const std::vector<TechniqueRegistration>& techniqueRegistry();

// The programs of the passes every method shares (generation, range pass, filter) and of a registry's
// techniques: the union that moduleProgramCatalog returns for the default registry.
std::vector<ProgramDesc> programCatalog(const std::vector<TechniqueRegistration>& registry);

// A context over any registry: Context::create uses techniqueRegistry(); tests add their own techniques.
std::unique_ptr<Context> createContext(const ContextDesc& desc, const std::vector<TechniqueRegistration>& registry);

}  // namespace slc::detail

namespace slc {
// The RSM decode without ContextDesc::rsmDecodeGlsl: FrameInputs::rsm in the standard layout.
constexpr const char* kStandardRsmDecodeGlsl =
    "SlcRsmTexel slcDecodeRsm(ivec2 texel) { return slcStandardRsmTexel(texel); }\n";
// The module's own embedded GLSL (glsl/common and glsl/slc; generated by slc_embed_shaders).
std::vector<ShaderSource> moduleShaderSources();
// Every program the module can build, each permutation once (for shader tests and warm-up).
std::vector<ProgramDesc> moduleProgramCatalog();
}  // namespace slc
