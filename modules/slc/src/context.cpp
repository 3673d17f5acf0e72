// slc::Context: a frame's checks (settings.cpp, input_checks.cpp), the members of the frame block every
// method reads (the filter and the technique fill their own), the VPL cache (freeze, reuse), dispatch to
// the technique of Settings::method, and statistics. The techniques themselves live in method_*.cpp (see
// technique.h for the frame's flow and how to add one).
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

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

namespace slc {

namespace detail {

void FrameContext::bindSurface() const {
    // Unused entries (0) are skipped: glBindTextureUnit(unit, 0) would unbind every target of the unit.
    for (GLuint i = 0; i < 4; ++i)
        if (inputs.gbuffer[i]) glBindTextureUnit(GLuint(shared::SLC_UNIT_GBUFFER0) + i, inputs.gbuffer[i]);
    if (inputs.depth) glBindTextureUnit(GLuint(shared::SLC_UNIT_DEPTH), inputs.depth);
}

void FrameContext::dispatchOverPixels() const {
    const int group = shared::SLC_PIXEL_GROUP;
    glDispatchCompute(groupsFor(std::size_t(inputs.size.x), group), groupsFor(std::size_t(inputs.size.y), group), 1);
}

namespace {

// Split kinds (outputs.h): with the filter on and the glossy VPLs interleaved finer than the diffuse ones,
// their part of each output is written apart and filtered at its own radius (where the scene has glossy VPLs).
bool splitsKinds(const Settings& resolved) {
    return resolved.filter && resolved.glossyInterleave < resolved.interleave;
}

// The members of the block at SLC_BINDING_FRAME that every method reads; the filter and the technique fill
// their own (Filter::fillUniforms, Technique::fillUniforms).
shared::SlcFrameUniforms frameUniforms(const Settings& s, const FrameInputs& in, const VplBuffers& vpls) {
    shared::SlcFrameUniforms u{};
    u.view = in.view;
    u.inverseProj = glm::inverse(in.proj);
    u.inverseViewProj = glm::inverse(in.proj * in.view);
    u.lightPosition = glm::vec4(in.light.position, 1.0f);
    u.lightDirection = glm::vec4(in.light.direction, 0.0f);
    u.viewPosition = glm::inverse(in.view)[3];
    u.size = in.size;
    u.siteGrid = siteGrid(s.vplSites);
    // Tiles per class sub-image: the sub-image is ceil(size / K) pixels, cut into T × T tiles.
    const int kt = s.interleave * s.tile;
    u.tileGrid = {(in.size.x + kt - 1) / kt, (in.size.y + kt - 1) / kt};
    u.interleave = s.interleave;
    u.glossyInterleave = s.glossyInterleave;
    u.tile = s.tile;
    u.lightType = int(in.light.type);
    u.rsmWidth = in.rsmSize.x;
    u.rsmHeight = in.rsmSize.y;
    u.delta = s.delta;
    u.minDistance2 = std::max(shared::SLC_MIN_DISTANCE2, s.minDistance * s.minDistance);
    u.seed = s.seed;
    u.vplSeed = s.vplSeed;
    u.siteCount = std::uint32_t(s.vplSites);
    u.classCount = std::uint32_t(s.interleave * s.interleave);
    u.glossyGenerated = vpls.glossyGenerated() ? 1u : 0u;
    u.shadeDiffuse = includesDiffuse(s.kinds) ? 1u : 0u;
    u.shadeGlossy = vpls.glossyGenerated() && includesGlossy(s.kinds) ? 1u : 0u;
    u.classWords = vpls.classWords();
    u.vplWindowShift = vpls.windowShift();
    return u;
}

// Sums passes timed several times in one frame (per chunk), keeping first-seen order.
std::vector<PassTime> mergeSameNames(const std::vector<gl::TimedPass>& passes) {
    std::vector<PassTime> out;
    for (const gl::TimedPass& p : passes) {
        auto found = std::find_if(out.begin(), out.end(), [&](const PassTime& q) { return q.name == p.name; });
        if (found == out.end()) out.push_back({p.name, p.ms});
        else
            found->ms += p.ms;
    }
    return out;
}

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

TechniqueEnv makeEnv(const ContextDesc& desc) {
    TechniqueEnv env;
    env.label = desc.label ? desc.label : "slc";
    if (SLC_GLAD_GL_NV_conservative_raster) {
        env.hardwareConservative = GL_CONSERVATIVE_RASTERIZATION_NV;
        env.hardwareConservativeName = "hw-nv";
    } else if (SLC_GLAD_GL_INTEL_conservative_rasterization) {
        env.hardwareConservative = GL_CONSERVATIVE_RASTERIZATION_INTEL;
        env.hardwareConservativeName = "hw-intel";
    }
    return env;
}

const ContextDesc& loadGl(const ContextDesc& desc) {
    if (!desc.getProcAddress)
        throw std::runtime_error("slc::Context::create: getProcAddress (the context's get-proc function) is required");
    try {
        gl::loadEntryPoints(desc.getProcAddress);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("slc::Context::create: ") + e.what());
    }
    if (!desc.surfaceDecodeGlsl)
        throw std::runtime_error("slc::Context::create: surfaceDecodeGlsl (the host's slcDecodeSurface) is required");
    return desc;
}

class ContextImpl final : public Context, public ContextInternals {
public:
    ContextImpl(const ContextDesc& desc, const std::vector<TechniqueRegistration>& registry)
        : mEnv(makeEnv(loadGl(desc))), mProgramCache(mShaders, mEnv.label), mProxy(mEnv.label),
          mClock(resolveTimingClock(desc.timing, rendererName())),
          mTimer(mClock == TimingClock::Query ? gl::PassTimer::Clock::Query : gl::PassTimer::Clock::Finish),
          mTimerWithoutVisibility(mTimer.clock()) {
        // The module's own text (its resources are told from the host's by it: host_code.h).
        std::vector<ShaderSource> moduleSources = moduleShaderSources();
        mShaders.add(moduleSources);
        mStandardRsm = desc.rsmDecodeGlsl == nullptr;
        mShaders.add("slc/host_surface_decode.glsl", desc.surfaceDecodeGlsl);
        mShaders.add("slc/host_rsm_decode.glsl", desc.rsmDecodeGlsl ? desc.rsmDecodeGlsl : kStandardRsmDecodeGlsl);
        // The occlusion hook: the module's own opaque default (glsl/slc/host_occlusion.glsl) or the host's.
        if (desc.occlusionGlsl) mShaders.add("slc/host_occlusion.glsl", desc.occlusionGlsl);
        if (mStandardRsm) moduleSources.push_back({"slc/host_rsm_decode.glsl", kStandardRsmDecodeGlsl});
        // The techniques' own sources join the library before anything compiles (adding a source drops the
        // programs compiled so far).
        for (const TechniqueRegistration& entry : registry) {
            mTechniques.emplace_back(entry.method, entry.make(mEnv));
            const std::vector<ShaderSource> own = mTechniques.back().second->sources();
            mShaders.add(own);
            moduleSources.insert(moduleSources.end(), own.begin(), own.end());
        }
        const std::set<std::string> moduleNames = declaredResourceNames(moduleSources);
        // Compile the host's decode functions now (the surface's in the filter's guide, which every
        // filtered frame runs; the RSM's in VPL generation), so that a mistake fails here and names them.
        const gl::Program& decoding =
            compileHostCode(Filter::programs().front(), desc.surfaceDecodeName, "surfaceDecodeGlsl",
                            "host_surface_decode", moduleNames, GL_UNIFORM, "outGuide");
        // Which G-buffer slots the decode reads (its samplers the compiler kept): a frame that passes 0 for one
        // is refused, since the unit would hold whatever the host left there.
        for (int i = 0; i < kSurfaceSlots; ++i) mDecodeReads[i] = decoding.uniform(surfaceSampler(i).c_str()) >= 0;
        mSurfaceDecodeName = desc.surfaceDecodeName ? desc.surfaceDecodeName : "surfaceDecodeGlsl";
        compileHostCode(VplGenerator::programs().front(), desc.rsmDecodeName, "rsmDecodeGlsl", "host_rsm_decode",
                        moduleNames, GL_SHADER_STORAGE_BLOCK, "SlcRawDiffuseVplBlock");
        // The occlusion hook, where the host has one, in a program that casts shadow rays (`reference`'s).
        if (desc.occlusionGlsl) {
            const gl::Program& hook = compileHostCode(
                withVisibility(ProgramDesc::computeStage("slc/slc_shade_exhaustive.comp", "occlusion hook"),
                               Visibility::Exact),
                desc.occlusionName, "occlusionGlsl", "host_occlusion", moduleNames, GL_UNIFORM, "outIrradiance");
            // Which of FrameInputs::occlusion the hook reads: a frame must then pass it.
            mHookReadsData = hook.uniform("slcOcclusionData") >= 0;
            mHookReadsTextures = hook.uniform("slcOcclusionTextures") >= 0;
        }
        mOcclusionName = desc.occlusionName ? desc.occlusionName : "occlusionGlsl";
        mFrameBlock = gl::Buffer(mEnv.label + "/frame uniforms", sizeof(shared::SlcFrameUniforms));
    }

    ~ContextImpl() override {
        if (mReleased) mForgetNames.emplace();  // alive while every member below is destroyed
    }
    void release() override { mReleased = true; }

    TimingClock timingClock() const override { return mClock; }

    using Context::render;
    void render(const FrameInputs& in, const Settings& requested, const Outputs& outputs) override {
        if (mReleased)
            throw std::logic_error("slc::Context::render after release(): the context has forgotten its GL names");
        if (std::string why = validate(requested); !why.empty()) throw std::invalid_argument(why);
        if (std::string why = validate(in); !why.empty()) throw std::invalid_argument(why);
        // The outputs these settings write, and none other (an output they do not write is ignored).
        FrameOutputs out;
        for (const OutputChannel& c : outputChannels()) {
            if (!c.written(requested)) continue;
            if (outputs[c.output] == 0)
                throw std::invalid_argument(std::string(c.field) + " is 0" +
                                            (c.writtenWhen ? std::string(" while ") + c.writtenWhen : std::string()) +
                                            ": " + c.quantity + " needs an RGBA32F output");
            out.textures[c.output] = outputs[c.output];
        }
        if (std::string why = checkTextures(in, out, mStandardRsm); !why.empty()) throw std::invalid_argument(why);
        for (int i = 0; i < kSurfaceSlots; ++i)
            if (mDecodeReads[i] && (i < 4 ? in.gbuffer[i] : in.depth) == 0)
                throw std::invalid_argument(surfaceField(i) + " is 0, but the host's " + mSurfaceDecodeName +
                                            " reads " + surfaceSampler(i) + ": pass the texture it reads");
        const Settings resolved = resolveDefaults(requested);
        Technique& technique = techniqueFor(resolved.method);
        if (std::string why = technique.check(resolved); !why.empty()) throw std::invalid_argument(why);
        // Visibility's BVH, rebuilt when the geometry's version changed (it checks the host's buffers).
        const bool visibility = resolved.visibility != Visibility::Off;
        if (visibility) {
            if (std::string why =
                    checkOcclusionInputs(in.occlusion, mHookReadsData, mHookReadsTextures, mOcclusionName);
                !why.empty())
                throw std::invalid_argument(why);
            mBvh.prepare(in.geometry, mEnv.label);
        } else
            mBvh.release();
        // With accumulation, frame f of a run draws its own VPL set (the seeds advanced f steps).
        const bool accumulating = resolved.temporal == Temporal::Accumulate;
        if (accumulating) mTemporalPlan = mTemporal.plan(resolved, in);
        else
            mTemporal.release();
        const Settings s = accumulating ? accumulationFrameSettings(resolved, in.frameIndex) : resolved;
        mSettings = s;
        mInputs = in;
        mLast = &technique;
        mStats = FrameStats{};
        mStats.timingClock = mClock;
        mStats.vplSites = s.vplSites;

        const StateGuard hostState(mEnv.hardwareConservative);  // everything below is given back
        const float patchFrames = accumulating ? mTemporal.frames() : 1.0f;
        const VplKey key{
            s.seed,      s.delta,       includesGlossy(in.sceneVplKinds), scalesRangesByReceivers(s), s.glossyVpls,
            patchFrames, s.siteSampling};
        const bool layoutChanged = mVpls.ensure(s, key.glossy, in.size, mEnv.label);
        mProgramCache.setVplWindowed(mVpls.windowed());
        mProgramCache.setVplTexelReads(mVpls.texelReads());
        mStats.vplWindows = int(mVpls.windows());
        mStats.vplTexelReads = mVpls.texelReads();
        const bool valid = mFrameRendered && !layoutChanged && key == mVplKey;
        const bool frozen = valid && s.freezeVpls;  // ω_i stays the frozen light's
        const bool unchanged =
            valid && in.rsmGeneration != 0 && in.rsmGeneration == mVplRsmGeneration && sameLight(in.light, mVplLight);
        // Split kinds: the glossy VPLs' part of each output apart, filtered at its own radius (outputs.h).
        // (Also when this frame shades no glossy VPL: its glossy parts are then 0 and its filter the same.)
        const bool split = splitsKinds(s) && key.glossy;
        for (const OutputChannel& c : outputChannels()) {
            gl::Texture& part = mGlossyParts[int(c.output)];
            if (!split || !out.has(c.output)) {
                part = gl::Texture();
                continue;
            }
            if (part.width() != in.size.x || part.height() != in.size.y)
                part = gl::Texture(mEnv.label + "/glossy part of " + c.quantity, c.format, in.size.x, in.size.y);
            out.glossyParts[c.output] = part.id();
        }
        mUniforms = frameUniforms(s, in, mVpls);
        mUniforms.splitKinds = split ? 1u : 0u;
        Filter::fillUniforms(mUniforms, s);
        TemporalAccumulation::fillUniforms(mUniforms, s, in);
        mUniforms.glossyPatch = s.glossyVpls == GlossyVpls::Patch ? 1u : 0u;
        mUniforms.patchFrames = patchFrames;
        mUniforms.siteImportance = s.siteSampling == SiteSampling::Importance ? 1u : 0u;
        mUniforms.visibilityEpsilon = visibility ? mBvh.epsilon(s.visibilityEpsilon) : 0.0f;
        mUniforms.visibilityThreshold = s.visibilityRayThreshold * s.delta;
        technique.fillUniforms(mUniforms, s, in);
        mFrameBlock.upload(&mUniforms, sizeof(mUniforms));
        glBindBufferBase(GL_UNIFORM_BUFFER, shared::SLC_BINDING_FRAME, mFrameBlock.id());
        if (accumulating && in.rsmGeneration == 0 && !mWarnedRsmGeneration) {
            mWarnedRsmGeneration = true;
            warn(
                "FrameInputs::rsmGeneration is 0 under temporal accumulation: every frame counts as a change of the "
                "RSM and the change test drops history (give it a number that changes with the light and the "
                "scene)");
        }
        if (visibility && in.geometry.version == 0 && !mWarnedGeometryVersion) {
            mWarnedGeometryVersion = true;
            warn(
                "FrameInputs::geometry.version is 0: the BVH is rebuilt every frame (give it a number that changes "
                "with the geometry)");
        }
        if (visibility) {
            mBvh.bind();
            glBindTextureUnit(GLuint(shared::SLC_UNIT_OCCLUSION_DATA), in.occlusion.data);
            glBindTextureUnit(GLuint(shared::SLC_UNIT_OCCLUSION_TEXTURES), in.occlusion.textures);
            mStats.visibility = mBvh.stats();
            mStats.visibility.epsilon = mUniforms.visibilityEpsilon;
        }
        FrameContext frame{s, mInputs, mUniforms, mVpls, mProxy, mProgramCache, mTimer, mStats, mEnv.label};

        mTimer.beginFrame();
        try {
            // Ranges scaled by the receivers follow the camera: an unchanged RSM then keeps its raw VPLs only.
            if (frozen || (unchanged && !key.receiverScaled)) {
                mStats.skippedPasses.push_back(frozen ? "vpl_generation (frozen)" : "vpl_generation (reused)");
            } else {
                gl::PassTimer::Scope pass(mTimer, "vpl_generation");
                if (unchanged) {
                    mStats.skippedPasses.push_back("vpl_generation.generate (reused)");
                } else {
                    mGenerator.generate(frame);
                }
                mGenerator.assignRanges(frame);
                mVplKey = key;
                mVplRsmGeneration = in.rsmGeneration;
                mVplLight = in.light;
            }
            if (visibility && s.counters) timeShadingWithoutVisibility(technique, frame, out);
            if (s.counters) mVpls.clearCounters();
            {
                gl::PassTimer::Scope pass(mTimer, "cull_shade");
                technique.shade(frame, out);
            }
            if (!key.glossy) {
                mStats.skippedPasses.push_back("glossy_vpl_generation");
                mStats.skippedPasses.push_back("glossy_shading");
            } else if (!includesGlossy(s.kinds)) {
                mStats.skippedPasses.push_back("glossy_shading");
            }
            if (!includesDiffuse(s.kinds)) mStats.skippedPasses.push_back("diffuse_shading");
            if (accumulating) {
                gl::PassTimer::Scope pass(mTimer, "temporal");
                mTemporal.accumulate(frame, out, mTemporalPlan);
            }
            if (s.filter) {
                gl::PassTimer::Scope pass(mTimer, "filter");
                using Part = TemporalAccumulation::Part;
                mFilter.prepare(frame);
                for (const OutputChannel& c : outputChannels()) {
                    if (!c.filtered || !out.has(c.output)) continue;
                    mFilter.run(frame, out[c.output], accumulating ? mTemporal.history(c.output) : 0,
                                out.glossyParts[c.output],
                                accumulating && out.split() ? mTemporal.history(c.output, Part::GlossyPart) : 0);
                }
            } else {
                mStats.skippedPasses.push_back("filter");
            }
            // E is ready for any use the host makes of it: sampling, image loads, a framebuffer, a read-back.
            glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                            GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT);
        } catch (...) {
            // A frame an exception left half done reports no times and is no base for the next one (its VPLs
            // are made anew), so the context stays usable after the error.
            mTimer.abandonFrame();
            mFrameRendered = false;
            throw;
        }
        mTimer.endFrame();
        mStats.passes = mergeSameNames(mTimer.latest());
        mFrameRendered = true;
    }

    const std::vector<PassTime>& passTimes() const override { return mStats.passes; }

    FrameStats stats() override {
        mTimer.waitForAll();
        if (mFrameRendered) mStats.passes = mergeSameNames(mTimer.latest());
        FrameStats out = mStats;
        if (!mFrameRendered) return out;
        if (out.visibility.enabled && mSettings.counters) timeTrace(out);
        if (mSettings.temporal == Temporal::Accumulate) out.temporal = mTemporal.stats(mTemporalPlan);
        const std::vector<shared::SlcClassRange> ranges = mVpls.downloadClassRanges();
        for (std::size_t k = 0; k < ranges.size(); ++k) {
            const shared::SlcClassRange& r = ranges[k];
            out.diffuseVpls += int(r.live[shared::SLC_KIND_DIFFUSE]);
            // A glossy group's VPLs are counted once, at its canonical class.
            const bool canonical =
                shared::slcCanonicalClass(int(k), mVpls.interleave(), mVpls.glossyInterleave()) == int(k);
            out.glossyVpls += mVpls.glossyGenerated() && canonical ? int(r.live[shared::SLC_KIND_GLOSSY]) : 0;
            out.rangeScale = std::max(out.rangeScale, glm::uintBitsToFloat(r.rangeScaleBits));
        }
        if (mSettings.counters && mVpls.hasCounters()) averagePixelCounters(mVpls.downloadCounters(), out);
        return out;
    }

    std::vector<Vpl> dumpVpls() override {
        return mFrameRendered ? mVpls.downloadLiveVpls(mSettings.seed) : std::vector<Vpl>{};
    }

    std::vector<std::uint32_t> pixelCounters() override {
        if (!mFrameRendered || !mSettings.counters) return {};
        return mVpls.downloadCounters();
    }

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
    // `output` (of program interface `outputInterface`) is what the program writes: host_code.h.
    const gl::Program& compileHostCode(const ProgramDesc& program, const char* name, const char* field,
                                       const char* file, const std::set<std::string>& moduleNames,
                                       GLenum outputInterface, const char* output) {
        const std::string decodeName = name ? name : field;
        const gl::Program* compiled = nullptr;
        try {
            compiled = &mProgramCache.get(program);
        } catch (const std::exception& e) {
            // The driver's log names the failing file (its legend maps source-string numbers to paths), so
            // a mistake in the module's own code is not blamed on the host's text.
            throw std::runtime_error("slc::Context::create: a program that includes the host's " + decodeName +
                                     " (as slc/" + file + ".glsl) does not compile: " + e.what());
        }
        if (std::string why = checkHostProgram(compiled->id(), moduleNames, decodeName, outputInterface, output);
            !why.empty())
            throw std::runtime_error("slc::Context::create: " + why);
        return *compiled;
    }
    // With visibility and counters: the frame's shading pass once more with visibility off, timed on a timer of
    // its own, before the frame's own pass (which then writes every output, list and counter anew), so that
    // the stats can tell the shadow rays' share of cull_shade (VisibilityStats::traceMs). Both run the same
    // lists and counters; only the rays differ.
    void timeShadingWithoutVisibility(Technique& technique, const FrameContext& frame, const FrameOutputs& out) {
        Settings withoutVisibility = frame.settings;
        withoutVisibility.visibility = Visibility::Off;
        FrameStats scratch;  // what the pass reports of itself is the frame's own pass's to say
        FrameContext baseline{withoutVisibility, frame.inputs,   frame.uniforms,          frame.vpls,
                              frame.proxy,       frame.programs, mTimerWithoutVisibility, scratch,
                              frame.label};
        mTimerWithoutVisibility.beginFrame();
        try {
            gl::PassTimer::Scope pass(mTimerWithoutVisibility, "cull_shade");
            technique.shade(baseline, out);
        } catch (...) {
            mTimerWithoutVisibility.abandonFrame();
            throw;
        }
        mTimerWithoutVisibility.endFrame();
    }
    static double passMs(const std::vector<gl::TimedPass>& passes, const char* name) {
        double ms = 0.0;
        for (const gl::TimedPass& p : passes)
            if (p.name == name) ms += p.ms;
        return ms;
    }
    void timeTrace(FrameStats& out) {
        mTimerWithoutVisibility.waitForAll();
        out.visibility.cullShadeWithoutVisibilityMs = passMs(mTimerWithoutVisibility.latest(), "cull_shade");
        out.visibility.traceMs = passMs(mTimer.latest(), "cull_shade") - out.visibility.cullShadeWithoutVisibilityMs;
    }
    // A warning of the frame's (FrameStats::warnings), also as a GL debug message for hosts that log them.
    void warn(const std::string& text) {
        mStats.warnings.push_back(text);
        const std::string message = mEnv.label + ": " + text;
        glDebugMessageInsert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_PERFORMANCE, 0, GL_DEBUG_SEVERITY_MEDIUM,
                             GLsizei(message.size()), message.c_str());
    }
    static std::string rendererName() {
        const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        return renderer ? renderer : "";
    }
    Technique& techniqueFor(Method method) {
        for (auto& entry : mTechniques)
            if (entry.first == method) return *entry.second;
        throw std::invalid_argument("no technique is registered for method " + std::to_string(int(method)) + " (" +
                                    toString(method) + ")");
    }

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

}  // namespace

ContextInternals& internalsOf(Context& context) {
    if (auto* found = dynamic_cast<ContextImpl*>(&context)) return *found;
    throw std::invalid_argument("slc::debug: the context was not made by slc::Context::create");
}

std::unique_ptr<Context> createContext(const ContextDesc& desc, const std::vector<TechniqueRegistration>& registry) {
    return std::make_unique<ContextImpl>(desc, registry);
}

}  // namespace detail

std::size_t contextBytesPerPixel(const Settings& requested) {
    const Settings s = resolveDefaults(requested);
    constexpr std::size_t kTexel = 16;  // RGBA32F or RGBA32UI: the filter's guide and temporaries, a glossy part
    const int outputs = s.glossyReceivers ? kOutputCount : 1;
    // Split kinds (a scene with glossy VPLs): a glossy part per output, accumulated too, and the filter's
    // second temporary.
    const bool split = detail::splitsKinds(s);
    const int parts = split ? outputs : 0;
    std::size_t bytes = kTexel * std::size_t(2 + (split ? 1 : 0) + parts);
    if (s.counters) bytes += shared::SLC_COUNTERS_PER_PIXEL * sizeof(std::uint32_t);
    if (s.temporal == Temporal::Accumulate) bytes += detail::TemporalAccumulation::bytesPerPixel(outputs + parts);
    return bytes;
}

std::unique_ptr<Context> Context::create(const ContextDesc& desc) {
    return detail::createContext(desc, detail::techniqueRegistry());
}


}  // namespace slc
