// The one implementation of slc::Context (and of the testing hooks, ContextInternals): what a context
// owns and the steps of its frame. context.cpp makes it and runs the frame in order; context_frame.cpp
// holds the frame's steps, from its checks to its stages (vpl_generation, cull_shade, temporal, filter).
// The techniques themselves live in method_*.cpp (technique.h: the frame's flow, how to add one).
#pragma once

#include "filter.h"
#include "input_checks.h"
#include "proxy_mesh.h"
#include "host_code.h"
#include "state_guard.h"
#include "temporal.h"
#include "technique.h"
#include "vpl_buffers.h"
#include "vpl_generator.h"
#include "visibility.h"

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace slc::detail {

// Split kinds (outputs.h): with the filter on and the glossy VPLs interleaved finer than the diffuse ones,
// their part of each output is written apart and filtered at its own radius (where the scene has glossy VPLs).
bool splitsKinds(const Settings& resolved);

// What the current VPLs' ranges were made with, beside the slot layout VplBuffers tracks: a frame may reuse
// them (frozen, or an unchanged RSM generation) only when the layout and all of this hold.
struct VplKey {
    std::uint32_t seed = 0;
    float delta = 0.0f;
    bool glossy = false;
    bool receiverScaled = false;  // ranges for δ/S_k (scalesRangesByReceivers)
    GlossyVpls glossyVpls = GlossyVpls::Patch;
    float patchFrames = 1.0f;  // the patches' shrink (SlcFrameUniforms::patchFrames)
    SiteSampling siteSampling = SiteSampling::Strata;
    bool operator==(const VplKey& o) const {
        return seed == o.seed && delta == o.delta && glossy == o.glossy && receiverScaled == o.receiverScaled &&
               glossyVpls == o.glossyVpls && patchFrames == o.patchFrames && siteSampling == o.siteSampling;
    }
};

class ContextImpl final : public Context, public ContextInternals {
public:
    ContextImpl(const ContextDesc& desc, const std::vector<TechniqueRegistration>& registry);

    ~ContextImpl() override;
    void release() override { mReleased = true; }

    TimingClock timingClock() const override { return mClock; }

    using Context::render;
    // The frame: its checks, what it can reuse, its uniforms, then its stages in order (vpl_generation,
    // cull_shade, temporal, filter; technique.h draws them).
    void render(const FrameInputs& in, const Settings& requested, const Outputs& outputs) override;

    const std::vector<PassTime>& passTimes() const override { return mStats.passes; }

    FrameStats stats() override;

    std::vector<Vpl> dumpVpls() override;

    std::vector<std::uint32_t> pixelCounters() override;

    // ContextInternals (slc/debug.h and the testing hooks, debug.cpp)
    void setCaptureLists(bool capture) override {
        for (auto& entry : mTechniques) entry.second->setCaptureLists(capture);
    }
    void setTileListBudget(std::size_t bytes) override {
        for (auto& entry : mTechniques) entry.second->setTileListBudget(bytes);
    }
    void setVplWindowSites(std::uint32_t sites) override { mVpls.setWindowSitesOverride(sites); }
    void setVplTexelReads(bool allowed) override { mVpls.setTexelReadsAllowed(allowed); }
    const Technique* lastTechnique() const override { return mFrameRendered ? mLast : nullptr; }
    std::vector<glm::vec4> temporalHistory(Output output) const override {
        return mFrameRendered && mSettings.temporal == Temporal::Accumulate ? mTemporal.download(output)
                                                                            : std::vector<glm::vec4>{};
    }

private:
    // The outputs these settings write, and none other (an output they do not write is ignored), after the
    // settings', inputs' and textures' checks: each refusal names what is wrong.
    FrameOutputs checkedOutputs(const FrameInputs& in, const Settings& requested, const Outputs& outputs) const;
    // Visibility's BVH, rebuilt when the geometry's version changed (it checks the host's buffers).
    void prepareVisibility(const Settings& resolved, const FrameInputs& in);
    // What of the last frame's VPLs this one may keep: all (frozen), the raw ones (an unchanged RSM and
    // light), or nothing; the VPL buffers sized for the frame.
    struct VplReuse {
        VplKey key;
        bool frozen = false, unchanged = false;
    };
    VplReuse planVpls(const Settings& s, const FrameInputs& in, float patchFrames);
    // Split kinds: the glossy VPLs' part of each output apart, filtered at its own radius (outputs.h). (Also
    // when this frame shades no glossy VPL: its glossy parts are then 0 and its filter the same.) Returns
    // whether the frame splits.
    bool attachGlossyParts(const Settings& s, const FrameInputs& in, bool glossy, FrameOutputs& out);
    // The frame's uniform block: the module's fields, then each unit's own (the filter's, the temporal
    // pass's, the technique's), bound at SLC_BINDING_FRAME.
    void uploadUniforms(const Settings& s, const FrameInputs& in, Technique& technique, float patchFrames, bool split);
    // Inputs that work but cost every frame what they need not: said once a context.
    void warnOnce(const Settings& s, const FrameInputs& in, bool accumulating);
    void bindVisibility(const FrameInputs& in);
    // Stage vpl_generation: the VPLs anew, or their ranges over kept raw VPLs, or nothing (frozen, reused).
    void generateVpls(FrameContext& frame, const VplReuse& vpls);
    // Stage cull_shade: the technique's culling and shading into the outputs.
    void shadeStage(Technique& technique, FrameContext& frame, const FrameOutputs& out, bool glossy);
    // Stage filter: each filtered output (and its glossy part) through the edge-aware filter, with its
    // history's sample counts under accumulation.
    void filterStage(FrameContext& frame, const FrameOutputs& out, bool accumulating);
    // `output` (of program interface `outputInterface`) is what the program writes: host_code.h.
    const gl::Program& compileHostCode(const ProgramDesc& program, const char* name, const char* field,
                                       const char* file, const std::set<std::string>& moduleNames,
                                       GLenum outputInterface, const char* output);
    // With visibility and counters: the frame's shading pass once more with visibility off, timed on a timer of
    // its own, before the frame's own pass (which then writes every output, list and counter anew), so that
    // the stats can tell the shadow rays' share of cull_shade (VisibilityStats::traceMs). Both run the same
    // lists and counters; only the rays differ.
    void timeShadingWithoutVisibility(Technique& technique, const FrameContext& frame, const FrameOutputs& out);
    static double passMs(const std::vector<gl::TimedPass>& passes, const char* name);
    void timeTrace(FrameStats& out);
    // A warning of the frame's (FrameStats::warnings), also as a GL debug message for hosts that log them.
    void warn(const std::string& text);
    static std::string rendererName() {
        const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        return renderer ? renderer : "";
    }
    Technique& techniqueFor(Method method);

    // First, so destroyed last: with release(), it makes every member's destruction forget its GL names.
    std::optional<gl::ForgetNamesScope> mForgetNames;
    bool mReleased = false;
    TechniqueEnv mEnv;
    ShaderLibrary mShaders;
    Programs mProgramCache;
    ProxyMesh mProxy;
    TimingClock mClock;
    gl::PassTimer mTimer;
    gl::PassTimer mTimerWithoutVisibility;  // the shading pass without its rays (timeShadingWithoutVisibility)
    std::vector<std::pair<Method, std::unique_ptr<Technique>>> mTechniques;
    VplBuffers mVpls;
    VplGenerator mGenerator;
    Filter mFilter;
    SceneBvh mBvh;                           // visibility's BVH (Settings::visibility = Exact)
    bool mWarnedGeometryVersion = false;     // the warning of a geometry version 0 went out
    bool mWarnedRsmGeneration = false;       // the warning of an RSM generation 0 under accumulation went out
    gl::Texture mGlossyParts[kOutputCount];  // split kinds: the glossy VPLs' part of each output (outputs.h)
    TemporalAccumulation mTemporal;
    TemporalAccumulation::Plan mTemporalPlan;
    gl::Buffer mFrameBlock;
    shared::SlcFrameUniforms mUniforms{};
    Settings mSettings;
    FrameInputs mInputs;
    FrameStats mStats;
    VplKey mVplKey;
    std::uint64_t mVplRsmGeneration = 0;  // FrameInputs::rsmGeneration of the RSM the current VPLs come from
    LightDesc mVplLight;
    const Technique* mLast = nullptr;
    bool mFrameRendered = false;
    bool mStandardRsm = true;               // no rsmDecodeGlsl: FrameInputs::rsm is checked against the standard layout
    bool mDecodeReads[kSurfaceSlots] = {};  // slcGbuffer0..3, slcDepth: read by the host's decode
    std::string mSurfaceDecodeName;
    bool mHookReadsData = false, mHookReadsTextures = false;  // the occlusion hook's slcOcclusionData, ..Textures
    std::string mOcclusionName;
};

}  // namespace slc::detail
