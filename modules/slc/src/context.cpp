// slc::Context: validation, default resolution, the frame's uniform block, the VPL cache (freeze), dispatch
// to the technique of Settings::method, and statistics. The techniques themselves live in method_*.cpp
// (see technique.h for the frame's flow and how to add one).
#include "filter.h"
#include "input_checks.h"
#include "proxy_mesh.h"
#include "state_guard.h"
#include "technique.h"
#include "vpl_buffers.h"
#include "vpl_generator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace slc {

Settings resolveDefaults(const Settings& requested) {
    Settings s = requested;
    if (s.delta == 0.0f) s.delta = kDefaultDelta;
    if (s.vplSites == 0) s.vplSites = kDefaultVplSites;
    if (s.interleave == 0) s.interleave = kDefaultInterleave;
    if (s.tile == 0) s.tile = kDefaultTile;
    return s;
}

std::string validate(const Settings& requested) {
    const Settings s = resolveDefaults(requested);
    std::ostringstream why;
    if (!(std::isfinite(requested.delta) && requested.delta >= 0.0f))
        why << "delta must be a finite number > 0 (got " << requested.delta << "); ";
    else if (s.delta < kMinDelta) why << "delta must be at least " << kMinDelta << " (got " << s.delta << "); ";
    if (s.vplSites < 1 || s.vplSites > kMaxVplSites) why << "VPL sites must be in [1, " << kMaxVplSites << "] (got " << s.vplSites << "); ";
    if (s.interleave < 1 || s.interleave > kMaxInterleave)
        why << "interleave must be in [1, " << kMaxInterleave << "] (got " << s.interleave << "); ";
    else if (s.vplSites >= 1 && s.vplSites < s.interleave * s.interleave)
        why << "VPL sites (" << s.vplSites << ") must be at least interleave² (" << s.interleave * s.interleave
            << ") so every class gets one; ";
    if (s.tile < 1 || s.tile > kMaxTile) why << "tile must be in [1, " << kMaxTile << "] (got " << s.tile << "); ";
    if (!(std::isfinite(s.minDistance) && s.minDistance >= 0.0f && s.minDistance <= shared::SLC_MAX_RANGE))
        why << "minDistance must be a finite number in [0, " << shared::SLC_MAX_RANGE << "] (got " << s.minDistance << "); ";
    std::string text = why.str();
    if (text.size() >= 2) text.resize(text.size() - 2);
    return text;
}

std::string validate(const FrameInputs& in) {
    if (in.size.x <= 0 || in.size.y <= 0) return "frame size must be positive";
    if (in.depth == 0 && in.gbuffer[0] == 0) return "no G-buffer texture given";
    if (in.rsmSize.x <= 0 || in.rsmSize.y <= 0) return "RSM size must be positive";
    return {};
}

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

// Everything constant over the frame, for the block at SLC_BINDING_FRAME.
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
    u.clusterHalfCell = {1.0f / float(u.tileGrid.x), 1.0f / float(u.tileGrid.y)};
    u.interleave = s.interleave;
    u.tile = s.tile;
    u.lightType = int(in.light.type);
    u.rsmWidth = in.rsmSize.x;
    u.rsmHeight = in.rsmSize.y;
    // Cluster slices span the view depths of the projection's near and far planes, in any depth convention:
    // NDC depth a is at view depth d = p32 / (a + p22) (clip w = -z), so the planes are among a = -1, 0, 1
    // (GL's [-1, 1], [0, 1], reversed Z). Infinite far planes give no finite far depth: the slices then
    // span kInfiniteFarSpan × near. Any span is conservative (depths outside clamp to the end slices).
    constexpr float kInfiniteFarSpan = 1.0e4f;
    const float p22 = in.proj[2][2], p32 = in.proj[3][2];
    float nearDepth = 0.0f, farDepth = 0.0f;
    for (float a : {-1.0f, 0.0f, 1.0f}) {
        const float d = p32 / (a + p22);
        if (!(d > 0.0f) || !std::isfinite(d)) continue;
        nearDepth = nearDepth > 0.0f ? std::min(nearDepth, d) : d;
        farDepth = std::max(farDepth, d);
    }
    if (!(nearDepth > 0.0f)) nearDepth = farDepth = 1.0f;  // not a perspective projection: one span
    if (farDepth <= nearDepth) farDepth = nearDepth * kInfiniteFarSpan;
    u.clusterSlices = shared::SLC_CLUSTER_SLICES;
    u.clusterSliceNear = nearDepth;
    u.clusterSliceScale = float(shared::SLC_CLUSTER_SLICES) / std::log(std::max(farDepth / nearDepth, 1.0001f));
    u.delta = s.delta;
    u.minDistance2 = std::max(shared::SLC_MIN_DISTANCE2, s.minDistance * s.minDistance);
    u.filterDepthSigma = shared::SLC_FILTER_DEPTH_SIGMA;
    u.filterNormalPower = shared::SLC_FILTER_NORMAL_POWER;
    u.filterRadius = std::max(s.interleave, shared::SLC_FILTER_MIN_RADIUS);
    u.seed = s.seed;
    u.vplSeed = s.vplSeed;
    u.siteCount = std::uint32_t(s.vplSites);
    u.classCount = std::uint32_t(s.interleave * s.interleave);
    u.glossyGenerated = vpls.glossyGenerated() ? 1u : 0u;
    u.shadeDiffuse = includesDiffuse(s.kinds) ? 1u : 0u;
    u.shadeGlossy = vpls.glossyGenerated() && includesGlossy(s.kinds) ? 1u : 0u;
    const CoarseTiles coarse = coarseTiles(s, u.tileGrid, vpls.classWords());
    u.coarseTile = coarse.side;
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
        else found->ms += p.ms;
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
    bool operator==(const VplKey& o) const {
        return seed == o.seed && delta == o.delta && glossy == o.glossy && receiverScaled == o.receiverScaled;
    }
};
bool sameLight(const LightDesc& a, const LightDesc& b) {
    return a.type == b.type && a.position == b.position && a.direction == b.direction;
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

class ContextImpl final : public Context {
public:
    ContextImpl(const ContextDesc& desc, const std::vector<TechniqueRegistration>& registry)
        : mEnv(makeEnv(loadGl(desc))), mProgramCache(mShaders, mEnv.label), mProxy(mEnv.label),
          mClock(resolveTimingClock(desc.timing, rendererName())),
          mTimer(mClock == TimingClock::Query ? gl::PassTimer::Clock::Query : gl::PassTimer::Clock::Finish) {
        mShaders.add(moduleShaderSources());
        mStandardRsm = desc.rsmDecodeGlsl == nullptr;
        mShaders.add("slc/host_surface_decode.glsl", desc.surfaceDecodeGlsl);
        mShaders.add("slc/host_rsm_decode.glsl", desc.rsmDecodeGlsl ? desc.rsmDecodeGlsl : kStandardRsmDecodeGlsl);
        // Compile the host's decode functions now (the surface's in the filter's program, which every
        // filtered frame uses; the RSM's in VPL generation), so that a mistake fails here and names them.
        compileHostCode(Filter::programs().front(), desc.surfaceDecodeName, "surfaceDecodeGlsl", "host_surface_decode");
        compileHostCode(VplGenerator::programs().front(), desc.rsmDecodeName, "rsmDecodeGlsl", "host_rsm_decode");
        for (const TechniqueRegistration& entry : registry) mTechniques.emplace_back(entry.method, entry.make(mEnv));
        mFrameBlock = gl::Buffer(mEnv.label + "/frame uniforms", sizeof(shared::SlcFrameUniforms));
    }

    TimingClock timingClock() const override { return mClock; }

    void render(const FrameInputs& in, const Settings& requested, GlName outIrradiance, GlName outSpecular) override {
        if (std::string why = validate(requested); !why.empty()) throw std::invalid_argument(why);
        if (std::string why = validate(in); !why.empty()) throw std::invalid_argument(why);
        if (requested.glossyReceivers && outSpecular == 0)
            throw std::invalid_argument("Settings::glossyReceivers is on and outSpecular is 0: L_s needs an RGBA32F output");
        if (!requested.glossyReceivers) outSpecular = 0;
        if (std::string why = checkTextures(in, outIrradiance, outSpecular, mStandardRsm); !why.empty())
            throw std::invalid_argument(why);
        const Settings s = resolveDefaults(requested);
        Technique& technique = techniqueFor(s.method);
        if (std::string why = technique.check(s); !why.empty()) throw std::invalid_argument(why);
        mSettings = s;
        mInputs = in;
        mLast = &technique;
        mStats = FrameStats{};
        mStats.timingClock = mClock;
        mStats.vplSites = s.vplSites;

        const StateGuard hostState(mEnv.hardwareConservative);  // everything below is given back
        const VplKey key{s.seed, s.delta, includesGlossy(in.sceneVplKinds), scalesRangesByReceivers(s)};
        const bool layoutChanged = mVpls.ensure(s, key.glossy, in.size, mEnv.label);
        mProgramCache.setVplWindowed(mVpls.windowed());
        mProgramCache.setVplTexelReads(mVpls.texelReads());
        mStats.vplWindows = int(mVpls.windows());
        mStats.vplTexelReads = mVpls.texelReads();
        const bool valid = mFrameRendered && !layoutChanged && key == mVplKey;
        const bool frozen = valid && s.freezeVpls;  // ω_i stays the frozen light's
        const bool unchanged = valid && in.rsmGeneration != 0 && in.rsmGeneration == mVplRsmGeneration &&
                               sameLight(in.light, mVplLight);
        mUniforms = frameUniforms(s, in, mVpls);
        mFrameBlock.upload(&mUniforms, sizeof(mUniforms));
        glBindBufferBase(GL_UNIFORM_BUFFER, shared::SLC_BINDING_FRAME, mFrameBlock.id());
        FrameContext frame{s, mInputs, mUniforms, mVpls, mProxy, mProgramCache, mTimer, mStats, mEnv.label};

        mTimer.beginFrame();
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
        if (s.counters) mVpls.clearCounters();
        {
            gl::PassTimer::Scope pass(mTimer, "cull_shade");
            technique.shade(frame, FrameOutputs{outIrradiance, outSpecular});
        }
        if (!key.glossy) {
            mStats.skippedPasses.push_back("glossy_vpl_generation");
            mStats.skippedPasses.push_back("glossy_shading");
        } else if (!includesGlossy(s.kinds)) {
            mStats.skippedPasses.push_back("glossy_shading");
        }
        if (!includesDiffuse(s.kinds)) mStats.skippedPasses.push_back("diffuse_shading");
        if (s.filter) {
            gl::PassTimer::Scope pass(mTimer, "filter");
            mFilter.run(frame, outIrradiance);
            if (outSpecular != 0) mFilter.run(frame, outSpecular);
        } else {
            mStats.skippedPasses.push_back("filter");
        }
        // E is ready for any use the host makes of it: sampling, image loads, a framebuffer, a read-back.
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
                        GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT);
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
        for (const auto& r : mVpls.downloadClassRanges()) {
            out.diffuseVpls += int(r.live[shared::SLC_KIND_DIFFUSE]);
            out.glossyVpls += mVpls.glossyGenerated() ? int(r.live[shared::SLC_KIND_GLOSSY]) : 0;
            out.rangeScale = std::max(out.rangeScale, glm::uintBitsToFloat(r.rangeScaleBits));
        }
        if (mSettings.counters && mVpls.hasCounters()) {
            const auto values = mVpls.downloadCounters();
            const std::size_t stride = shared::SLC_COUNTERS_PER_PIXEL;
            std::uint64_t sums[shared::SLC_COUNTERS_PER_PIXEL] = {}, pixels = 0;
            for (std::size_t i = 0; i + stride <= values.size(); i += stride) {
                if (values[i + shared::SLC_COUNTER_GEOMETRY] == 0) continue;
                ++pixels;
                for (std::size_t c = 0; c < stride; ++c) sums[c] += values[i + c];
            }
            const double n = pixels > 0 ? double(pixels) : 1.0;
            auto kind = [&](std::uint32_t k) {
                const double positives = double(sums[shared::slcCounterSlot(k, 0u)]) / n;
                const double truePositives = double(sums[shared::slcCounterSlot(k, 1u)]) / n;
                return KindCounters{positives, truePositives, positives - truePositives,
                                    double(sums[shared::slcCounterSlot(k, 2u)]) / n};
            };
            out.glossy = kind(shared::SLC_KIND_GLOSSY);
            out.diffuse = kind(shared::SLC_KIND_DIFFUSE);
            out.countersValid = true;
        }
        return out;
    }

    std::vector<Vpl> dumpVpls() override { return mFrameRendered ? mVpls.downloadLiveVpls(mSettings.seed) : std::vector<Vpl>{}; }

    std::vector<std::uint32_t> pixelCounters() override {
        if (!mFrameRendered || !mSettings.counters) return {};
        return mVpls.downloadCounters();
    }

    // slc/debug.h
    void setCaptureLists(bool capture) {
        for (auto& entry : mTechniques) entry.second->setCaptureLists(capture);
    }
    void setTileListBudget(std::size_t bytes) {
        for (auto& entry : mTechniques) entry.second->setTileListBudget(bytes);
    }
    void setVplWindowSites(std::uint32_t sites) { mVpls.setWindowSitesOverride(sites); }
    void setVplTexelReads(bool allowed) { mVpls.setTexelReadsAllowed(allowed); }
    const Technique* lastTechnique() const { return mFrameRendered ? mLast : nullptr; }

private:
    void compileHostCode(const ProgramDesc& program, const char* name, const char* field, const char* file) {
        try {
            mProgramCache.get(program);
        } catch (const std::exception& e) {
            // The driver's log names the failing file (its legend maps source-string numbers to paths), so
            // a mistake in the module's own code is not blamed on the host's text.
            throw std::runtime_error(std::string("slc::Context::create: a program that includes the host's ") +
                                     (name ? name : field) + " (as slc/" + file + ".glsl) does not compile: " + e.what());
        }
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

    TechniqueEnv mEnv;
    ShaderLibrary mShaders;
    Programs mProgramCache;
    ProxyMesh mProxy;
    TimingClock mClock;
    gl::PassTimer mTimer;
    std::vector<std::pair<Method, std::unique_ptr<Technique>>> mTechniques;
    VplBuffers mVpls;
    VplGenerator mGenerator;
    Filter mFilter;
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
    bool mStandardRsm = true;  // no rsmDecodeGlsl: FrameInputs::rsm is checked against the standard layout
};

ContextImpl& impl(Context& context) {
    if (auto* found = dynamic_cast<ContextImpl*>(&context)) return *found;
    throw std::invalid_argument("slc::debug: the context was not made by slc::Context::create");
}

}  // namespace

std::unique_ptr<Context> createContext(const ContextDesc& desc, const std::vector<TechniqueRegistration>& registry) {
    return std::make_unique<ContextImpl>(desc, registry);
}

}  // namespace detail

std::unique_ptr<Context> Context::create(const ContextDesc& desc) {
    return detail::createContext(desc, detail::techniqueRegistry());
}

namespace debug {
void setCaptureTileLists(Context& context, bool capture) { detail::impl(context).setCaptureLists(capture); }
void setTileListBudget(Context& context, std::size_t bytes) { detail::impl(context).setTileListBudget(bytes); }
void setVplWindowSites(Context& context, std::uint32_t sites) {
    if (sites != 0 && (sites < 4 || (sites & (sites - 1)) != 0))
        throw std::invalid_argument("slc::debug::setVplWindowSites: " + std::to_string(sites) +
                                    " records per window; use a power of two of at least 4, or 0 for the driver's block");
    detail::impl(context).setVplWindowSites(sites);
}
void setVplTexelReads(Context& context, bool allowed) { detail::impl(context).setVplTexelReads(allowed); }
std::vector<TileList> tileLists(Context& context) {
    const detail::Technique* last = detail::impl(context).lastTechnique();
    return last ? last->tileLists() : std::vector<TileList>{};
}
ClusterLists clusterLists(Context& context) {
    const detail::Technique* last = detail::impl(context).lastTechnique();
    return last ? last->clusterLists() : ClusterLists{};
}
}  // namespace debug

}  // namespace slc
