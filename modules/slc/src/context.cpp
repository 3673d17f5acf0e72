// slc::Context: made over the technique registry (its host code compiled and checked at creation), and
// its frame run in order: the checks, what the frame may reuse, its uniforms, its stages (the steps are in
// context_frame.cpp), and the statistics read back afterwards.
#include "context_impl.h"

#include <algorithm>
#include <stdexcept>

namespace slc {

namespace detail {

namespace {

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

}  // namespace

ContextImpl::ContextImpl(const ContextDesc& desc, const std::vector<TechniqueRegistration>& registry)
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
        compileHostCode(Filter::programs().front(), desc.surfaceDecodeName, "surfaceDecodeGlsl", "host_surface_decode",
                        moduleNames, GL_UNIFORM, "outGuide");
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

ContextImpl::~ContextImpl() {
    if (mReleased) mForgetNames.emplace();  // alive while every member below is destroyed
}

// The frame: its checks, what it can reuse, its uniforms, then its stages in order (vpl_generation,
// cull_shade, temporal, filter; technique.h draws them).
void ContextImpl::render(const FrameInputs& in, const Settings& requested, const Outputs& outputs) {
    if (mReleased)
        throw std::logic_error("slc::Context::render after release(): the context has forgotten its GL names");
    FrameOutputs out = checkedOutputs(in, requested, outputs);
    const Settings resolved = resolveDefaults(requested);
    Technique& technique = techniqueFor(resolved.method);
    if (std::string why = technique.check(resolved); !why.empty()) throw std::invalid_argument(why);
    prepareVisibility(resolved, in);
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
    const VplReuse vpls = planVpls(s, in, accumulating ? mTemporal.frames() : 1.0f);
    const bool split = attachGlossyParts(s, in, vpls.key.glossy, out);
    uploadUniforms(s, in, technique, vpls.key.patchFrames, split);
    warnOnce(s, in, accumulating);
    if (s.visibility != Visibility::Off) bindVisibility(in);
    FrameContext frame{s, mInputs, mUniforms, mVpls, mProxy, mProgramCache, mTimer, mStats, mEnv.label};
    mTimer.beginFrame();
    try {
        generateVpls(frame, vpls);
        shadeStage(technique, frame, out, vpls.key.glossy);
        if (accumulating) {
            gl::PassTimer::Scope pass(mTimer, "temporal");
            mTemporal.accumulate(frame, out, mTemporalPlan);
        }
        filterStage(frame, out, accumulating);
        // E is ready for any use the host makes of it: sampling, image loads, a framebuffer, a read-back.
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
                        GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT);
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

FrameStats ContextImpl::stats() {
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

std::vector<Vpl> ContextImpl::dumpVpls() {
    return mFrameRendered ? mVpls.downloadLiveVpls(mSettings.seed) : std::vector<Vpl>{};
}

std::vector<std::uint32_t> ContextImpl::pixelCounters() {
    if (!mFrameRendered || !mSettings.counters) return {};
    return mVpls.downloadCounters();
}

// `output` (of program interface `outputInterface`) is what the program writes: host_code.h.
const gl::Program& ContextImpl::compileHostCode(const ProgramDesc& program, const char* name, const char* field,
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

Technique& ContextImpl::techniqueFor(Method method) {
    for (auto& entry : mTechniques)
        if (entry.first == method) return *entry.second;
    throw std::invalid_argument("no technique is registered for method " + std::to_string(int(method)) + " (" +
                                toString(method) + ")");
}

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
