// The module's implementation behind slc::Context.
//
// Buffers (all owned here, labelled "<label>/..."):
//
//   slotSites    uint[N]            slot → RSM site (fixed shuffle keyed on vplSeed)
//   classRanges  SlcClassRange[K²]  class k: slots [first, first + slots); live counts after the range pass
//   rawVpls      SlcVpl[N | 2N]     generated VPLs in slot order: diffuse at [0, N), glossy at [N, 2N)
//   vpls         SlcVpl[N | 2N]     the same sections, each class's live VPLs compacted to its front
//   counters     uint[5·W·H]        per-pixel counters, allocated only when asked for
//
// With N = 65,536 sites and glossy surfaces: 2 × 16 MiB of VPLs + 256 KiB of slot sites.
#include <slc/shader.h>
#include <slc/shared.h>
#include <slc/slc.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <map>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace slc {

bool includesDiffuse(VplKinds kinds) { return kinds == VplKinds::All || kinds == VplKinds::Diffuse; }
bool includesGlossy(VplKinds kinds) { return kinds == VplKinds::All || kinds == VplKinds::Glossy; }

const char* toString(Method method) {
    switch (method) {
    case Method::NoCull: return "nocull";
    case Method::Reference: return "reference";
    case Method::Tiled: return "tiled";
    case Method::Splat: return "splat";
    case Method::Clustered: return "clustered";
    }
    return "?";
}
const char* toString(Bound bound) {
    switch (bound) {
    case Bound::Ellipsoid: return "ellipsoid";
    case Bound::Sphere: return "sphere";
    case Bound::TightSphere: return "tight-sphere";
    }
    return "?";
}
const char* toString(VplKinds kinds) {
    switch (kinds) {
    case VplKinds::All: return "all";
    case VplKinds::Diffuse: return "diffuse";
    case VplKinds::Glossy: return "glossy";
    }
    return "?";
}

namespace {
template <class Enum, std::size_t N>
bool parseEnum(const std::string& text, Enum& out, const Enum (&values)[N]) {
    for (Enum value : values)
        if (text == toString(value)) {
            out = value;
            return true;
        }
    return false;
}
}  // namespace

bool parse(const std::string& text, Method& out) {
    return parseEnum(text, out, {Method::NoCull, Method::Reference, Method::Tiled, Method::Splat, Method::Clustered});
}
bool parse(const std::string& text, Bound& out) {
    return parseEnum(text, out, {Bound::Ellipsoid, Bound::Sphere, Bound::TightSphere});
}
bool parse(const std::string& text, VplKinds& out) {
    return parseEnum(text, out, {VplKinds::All, VplKinds::Diffuse, VplKinds::Glossy});
}

std::vector<ClassSlots> classSlots(int sites, int interleave) {
    const int classes = interleave * interleave;
    std::vector<ClassSlots> out(static_cast<std::size_t>(classes));
    const int q = sites / classes, rem = sites % classes;
    std::uint32_t first = 0;
    for (int k = 0; k < classes; ++k) {
        out[std::size_t(k)].first = first;
        out[std::size_t(k)].count = std::uint32_t(q + (k < rem ? 1 : 0));
        out[std::size_t(k)].fluxScale = float(sites) / float(out[std::size_t(k)].count);
        first += out[std::size_t(k)].count;
    }
    return out;
}

std::vector<std::uint32_t> shuffleSites(int sites, std::uint32_t vplSeed) {
    std::vector<std::uint32_t> order(std::size_t(std::max(sites, 0)));
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
    for (std::size_t i = order.size(); i > 1; --i) {
        const std::uint32_t j = shared::slcHash2(vplSeed ^ 0x5bd1e995u, std::uint32_t(i)) % std::uint32_t(i);
        std::swap(order[i - 1], order[j]);
    }
    return order;
}

glm::ivec2 siteGrid(int sites) {
    int gridX = int(std::sqrt(double(sites)));
    while (gridX > 1 && sites % gridX != 0) --gridX;
    gridX = std::max(gridX, 1);
    return {gridX, sites / gridX};
}

std::string validate(const Settings& s) {
    std::ostringstream why;
    const int sites = s.vplSites == 0 ? kDefaultVplSites : s.vplSites;
    const int k = s.interleave == 0 ? kDefaultInterleave : s.interleave;
    const int tile = s.tile == 0 ? kDefaultTile : s.tile;
    if (!(std::isfinite(s.delta) && s.delta >= 0.0f)) why << "delta must be a finite number > 0 (got " << s.delta << "); ";
    else if (s.delta != 0.0f && s.delta < 1e-20f) why << "delta must be at least 1e-20 (got " << s.delta << "); ";
    if (sites < 1 || sites > kMaxVplSites) why << "VPL sites must be in [1, " << kMaxVplSites << "] (got " << sites << "); ";
    if (k < 1 || k > kMaxInterleave) why << "interleave must be in [1, " << kMaxInterleave << "] (got " << k << "); ";
    else if (sites >= 1 && sites < k * k)
        why << "VPL sites (" << sites << ") must be at least interleave² (" << k * k << ") so every class gets one; ";
    if (tile < 1 || tile > kMaxTile) why << "tile must be in [1, " << kMaxTile << "] (got " << tile << "); ";
    std::string text = why.str();
    if (text.size() >= 2) text.resize(text.size() - 2);
    return text;
}

std::string validate(const FrameInputs& in) {
    if (in.size.x <= 0 || in.size.y <= 0) return "frame size must be positive";
    if (in.depth == 0 && in.gbuffer[0] == 0) return "no G-buffer texture given";
    for (GLuint name : in.rsm)
        if (name == 0) return "all four RSM textures are required";
    if (in.rsmSize.x <= 0 || in.rsmSize.y <= 0) return "RSM size must be positive";
    return {};
}

namespace {

// Every program the module can use, with its permutations (moduleProgramCatalog lists them for tests).
ProgramDesc generateProgram() { return {"", "", "", "slc/slc_vpl_generate.comp", {}, "generate VPLs"}; }
ProgramDesc rangeProgram() { return {"", "", "", "slc/slc_vpl_range.comp", {}, "range pass"}; }
ProgramDesc shadeDirectProgram(bool roulette, bool counters) {
    return {"", "", "", "slc/slc_shade_direct.comp",
            {std::string("SLC_ROULETTE ") + (roulette ? "1" : "0"), std::string("SLC_COUNTERS ") + (counters ? "1" : "0")},
            roulette ? "nocull" : "reference"};
}

int boundDefine(Bound bound) {
    switch (bound) {
    case Bound::Ellipsoid: return shared::SLC_BOUND_ELLIPSOID;
    case Bound::Sphere: return shared::SLC_BOUND_SPHERE;
    case Bound::TightSphere: return shared::SLC_BOUND_TIGHT_SPHERE;
    }
    return shared::SLC_BOUND_ELLIPSOID;
}
ProgramDesc tiledProgram(int tile, Bound bound, bool counters, bool capture) {
    return {"", "", "", "slc/slc_cull_tiled.comp",
            {"SLC_TILE " + std::to_string(tile), "SLC_BOUND " + std::to_string(boundDefine(bound)),
             std::string("SLC_COUNTERS ") + (counters ? "1" : "0"), std::string("SLC_CAPTURE_LISTS ") + (capture ? "1" : "0")},
            std::string("tiled ") + toString(bound)};
}
ProgramDesc splatProgram(bool counters) {
    return {"slc/slc_proxy.vert", "", "slc/slc_splat.frag", "",
            {std::string("SLC_COUNTERS ") + (counters ? "1" : "0")}, "splat"};
}
ProgramDesc mergeProgram(bool counters) {
    return {"", "", "", "slc/slc_merge.comp", {std::string("SLC_COUNTERS ") + (counters ? "1" : "0")}, "merge sub-images"};
}
ProgramDesc clusterAssignProgram(bool emulate, bool coverageTest) {
    return {"slc/slc_proxy.vert", "slc/slc_conservative.geom", "slc/slc_cluster_assign.frag", "",
            {std::string("SLC_CONSERVATIVE_GS ") + (emulate ? "1" : "0"),
             std::string("SLC_COVERAGE_TEST ") + (coverageTest ? "1" : "0")},
            emulate ? "cluster assignment (gs)" : "cluster assignment (hw)"};
}
ProgramDesc clusterListProgram(int step) {
    static const char* const names[] = {"cluster count", "cluster scan", "cluster fill"};
    return {"", "", "", "slc/slc_cluster_lists.comp", {"SLC_CLUSTER_STEP " + std::to_string(step)}, names[step]};
}
ProgramDesc clusterShadeProgram(bool counters) {
    return {"", "", "", "slc/slc_cluster_shade.comp", {std::string("SLC_COUNTERS ") + (counters ? "1" : "0")},
            "cluster shade"};
}
ProgramDesc filterProgram(int axis) {
    return {"", "", "", "slc/slc_filter.comp", {"SLC_FILTER_AXIS " + std::to_string(axis)},
            axis == 0 ? "filter x" : "filter y"};
}

}  // namespace

std::vector<ProgramDesc> moduleProgramCatalog() {
    std::vector<ProgramDesc> out = {generateProgram(), rangeProgram(), filterProgram(0), filterProgram(1)};
    for (bool roulette : {false, true})
        for (bool counters : {false, true}) out.push_back(shadeDirectProgram(roulette, counters));
    for (Bound bound : {Bound::Ellipsoid, Bound::Sphere, Bound::TightSphere})
        for (bool counters : {false, true}) out.push_back(tiledProgram(kDefaultTile, bound, counters, false));
    out.push_back(tiledProgram(kMaxTile, Bound::Ellipsoid, true, true));  // the largest group, every option
    for (bool counters : {false, true}) {
        out.push_back(splatProgram(counters));
        out.push_back(mergeProgram(counters));
        out.push_back(clusterShadeProgram(counters));
    }
    for (bool emulate : {false, true}) out.push_back(clusterAssignProgram(emulate, false));
    out.push_back(clusterAssignProgram(true, true));
    for (int step = 0; step < 3; ++step) out.push_back(clusterListProgram(step));
    return out;
}

namespace {

constexpr int kGenerateGroup = 64;     // slc_vpl_generate.comp local size
constexpr int kShadeGroup = 8;         // slc_shade_direct.comp local size (8 × 8)
constexpr GLuint kRsmFirstUnit = 5;    // rsm[0..3] at units 5..8 (see slc_vpl_generate.comp)
constexpr GLuint kFilterInputUnit = 9; // slc_filter.comp's inIrradiance
constexpr std::uint32_t kCaptureWords = 128;  // SLC_CHUNK_WORDS of slc_cull_tiled.comp: the first chunk's list
// Cross-bilateral filter: radius max(K, 2); depth weight falls to 1/e at a 2 % relative depth step; normal
// weight (n·n')^16. Tuned on `room` so that edges between walls stay sharp.
constexpr int kMinFilterRadius = 2;
constexpr float kFilterDepthSigma = 0.02f;
constexpr float kFilterNormalPower = 16.0f;
// `clustered`: clusters are T × T sub-image pixels (T = Settings::tile) × kClusterSlices log depth slices.
// Per (VPL, tile) the assignment keeps a near and a far slice (8 B); a chunk of VPLs is sized so that these
// entries fit kClusterEntryBudget, and the VPL set is worked through chunk by chunk.
constexpr int kClusterSlices = 32;
constexpr std::size_t kClusterEntryBudget = std::size_t(32) << 20;  // 32 MiB
constexpr GLuint kClusterCountBinding = 6, kClusterOffsetBinding = 7, kClusterListBinding = 8;

class ContextImpl final : public Context {
public:
    explicit ContextImpl(const ContextDesc& desc) {
        if (!gl::entryPointsLoaded()) {
            if (!desc.getProcAddress)
                throw std::runtime_error("slc::Context::create: no getProcAddress and GL is not loaded");
            gl::loadEntryPoints(desc.getProcAddress);
        }
        if (!desc.surfaceDecodeGlsl)
            throw std::runtime_error("slc::Context::create: surfaceDecodeGlsl (the host's slcDecodeSurface) is required");
        mLabel = desc.label ? desc.label : "slc";
        mShaders.add(moduleShaderSources());
        mShaders.add("slc/host_surface_decode.glsl", desc.surfaceDecodeGlsl);
        const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        mClock = resolveTimingClock(desc.timing, renderer ? renderer : "");
        if (GLAD_GL_NV_conservative_raster) {
            mHardwareConservative = GL_CONSERVATIVE_RASTERIZATION_NV;
            mHardwareConservativeName = "hw-nv";
        } else if (GLAD_GL_INTEL_conservative_rasterization) {
            mHardwareConservative = GL_CONSERVATIVE_RASTERIZATION_INTEL;
            mHardwareConservativeName = "hw-intel";
        }
        buildProxyMesh();
    }

    TimingClock timingClock() const override { return mClock; }

    void render(const FrameInputs& in, const Settings& requested, GLuint outIrradiance) override {
        if (std::string why = validate(requested); !why.empty()) throw std::invalid_argument(why);
        if (std::string why = validate(in); !why.empty()) throw std::invalid_argument(why);
        Settings s = requested;
        if (s.delta == 0.0f) s.delta = kDefaultDelta;
        if (s.vplSites == 0) s.vplSites = kDefaultVplSites;
        if (s.interleave == 0) s.interleave = kDefaultInterleave;
        if (s.tile == 0) s.tile = kDefaultTile;
        if (s.method == Method::Clustered && s.conservative == Conservative::Hardware && mHardwareConservative == 0)
            throw std::invalid_argument("--conservative hw: this driver has neither GL_NV_conservative_raster nor "
                                        "GL_INTEL_conservative_rasterization (use auto or gs)");
        mSettings = s;
        mInputs = in;
        mStats = FrameStats{};
        mStats.timingClock = mClock;
        mStats.vplSites = s.vplSites;
        if (s.method == Method::Clustered) mStats.conservative = conservativeMode() == ConservativeMode::Emulated ? "gs" : mHardwareConservativeName;
        mGlossyGenerated = includesGlossy(in.sceneVplKinds);

        PassTimer timer(mClock);
        const bool reuse = s.freezeVpls && mFrameRendered && mSites == s.vplSites && mVplSeed == s.vplSeed &&
                           mInterleave == s.interleave && mSeed == s.seed && mDelta == s.delta &&
                           mGlossyGenerated == mLastGlossyGenerated;
        ensureBuffers();
        if (reuse) {
            mStats.skippedPasses.push_back("vpl_generation (frozen)");
        } else {
            PassTimer::Scope pass(timer, "vpl_generation");
            generate();
            mSeed = s.seed;
            mDelta = s.delta;
            mLastGlossyGenerated = mGlossyGenerated;
        }
        if (s.counters) mCounters.clearToZero();
        {
            PassTimer::Scope pass(timer, "cull_shade");
            if (s.method == Method::Splat)
                splat(outIrradiance, timer);
            else if (s.method == Method::Clustered)
                clustered(outIrradiance, timer);
            else
                shade(outIrradiance);
        }
        if (!mGlossyGenerated) {
            mStats.skippedPasses.push_back("glossy_vpl_generation");
            mStats.skippedPasses.push_back("glossy_shading");
        } else if (!includesGlossy(s.kinds)) {
            mStats.skippedPasses.push_back("glossy_shading");
        }
        if (!includesDiffuse(s.kinds)) {
            mStats.skippedPasses.push_back("diffuse_shading");
        }
        if (s.filter) {
            PassTimer::Scope pass(timer, "filter");
            filter(outIrradiance);
        } else {
            mStats.skippedPasses.push_back("filter");
        }
        mStats.passes = mergeSameNames(timer.collect());
        mFrameRendered = true;
    }

    const std::vector<PassTime>& passTimes() const override { return mStats.passes; }

    FrameStats stats() override {
        FrameStats out = mStats;
        if (!mFrameRendered) return out;
        const auto ranges = mClassRanges.downloadAs<shared::SlcClassRange>();
        for (const auto& r : ranges) {
            out.diffuseVpls += int(r.liveDiffuse);
            out.glossyVpls += mGlossyGenerated ? int(r.liveGlossy) : 0;
        }
        if (mSettings.counters && mCounters.size() > 0) {
            const auto values = mCounters.downloadAs<std::uint32_t>();
            std::uint64_t sums[4] = {0, 0, 0, 0}, pixels = 0;
            for (std::size_t i = 0; i + 4 < values.size(); i += shared::SLC_COUNTERS_PER_PIXEL) {
                if (values[i + 4] == 0) continue;
                ++pixels;
                for (int c = 0; c < 4; ++c) sums[c] += values[i + std::size_t(c)];
            }
            const double n = pixels > 0 ? double(pixels) : 1.0;
            out.glossy = {double(sums[0]) / n, double(sums[1]) / n, double(sums[0] - sums[1]) / n};
            out.diffuse = {double(sums[2]) / n, double(sums[3]) / n, double(sums[2] - sums[3]) / n};
            out.countersValid = true;
        }
        return out;
    }

    std::vector<Vpl> dumpVpls() override {
        std::vector<Vpl> out;
        if (!mFrameRendered) return out;
        const auto ranges = mClassRanges.downloadAs<shared::SlcClassRange>();
        const auto records = mVpls.downloadAs<shared::SlcVpl>();
        for (int kind = 0; kind < 2; ++kind) {
            if (kind == 1 && !mGlossyGenerated) continue;
            const std::size_t section = kind == 1 ? std::size_t(mGlossyBase) : 0;
            for (std::size_t k = 0; k < ranges.size(); ++k) {
                const std::uint32_t live = kind == 1 ? ranges[k].liveGlossy : ranges[k].liveDiffuse;
                for (std::uint32_t i = 0; i < live; ++i) {
                    const shared::SlcVpl& r = records[section + ranges[k].first + i];
                    Vpl v;
                    v.glossy = kind == 1;
                    v.site = std::uint32_t(r.normalSite.w);
                    v.position = glm::vec3(r.positionKind);
                    v.normal = glm::vec3(r.normalSite);
                    v.wi = glm::vec3(r.wiXi);
                    v.xi = r.wiXi.w;
                    v.flux = glm::vec3(r.fluxRange);
                    v.range = r.fluxRange.w;
                    v.albedo = glm::vec3(r.albedoAlpha);
                    v.alpha = r.albedoAlpha.w;
                    v.f0 = glm::vec3(r.f0);
                    v.center = glm::vec3(r.centerExtent);
                    if (v.glossy) {
                        v.a = r.centerExtent.w;
                        v.axis = glm::vec3(r.axisB);
                        v.b = r.axisB.w;
                    } else {
                        v.radius = r.centerExtent.w;
                    }
                    v.interleaveClass = int(k);
                    v.classIndex = int(i);
                    out.push_back(v);
                }
            }
        }
        return out;
    }

private:
    std::string name(const char* what) const { return mLabel + "/" + what; }
    const gl::Program& buildProgram(ProgramDesc desc) {
        desc.label = mLabel + "/" + desc.label;
        return mShaders.program(desc);
    }

    void ensureBuffers() {
        const Settings& s = mSettings;
        const bool layoutChanged = s.vplSites != mSites || s.vplSeed != mVplSeed || s.interleave != mInterleave;
        if (layoutChanged) {
            const std::vector<std::uint32_t> order = shuffleSites(s.vplSites, s.vplSeed);
            mSlotSites = gl::Buffer(name("slot sites"), order.size() * sizeof(std::uint32_t), order.data());
            std::vector<shared::SlcClassRange> ranges;
            for (const ClassSlots& c : classSlots(s.vplSites, s.interleave)) ranges.push_back({c.first, c.count, 0u, 0u});
            mClassRangeTemplate = ranges;
            mClassRanges = gl::Buffer(name("class ranges"), ranges.size() * sizeof(shared::SlcClassRange), ranges.data());
            mSites = s.vplSites;
            mVplSeed = s.vplSeed;
            mInterleave = s.interleave;
        }
        const std::uint32_t sections = mGlossyGenerated ? 2u : 1u;
        const std::size_t vplBytes = std::size_t(mSites) * sections * sizeof(shared::SlcVpl);
        if (vplBytes > gl::maxStorageBlockBytes())
            throw std::runtime_error("the VPL buffer would need " + std::to_string(vplBytes >> 20) +
                                     " MiB, more than the driver's largest storage block (" +
                                     std::to_string(gl::maxStorageBlockBytes() >> 20) + " MiB); use fewer VPL sites");
        if (mVpls.size() != vplBytes) {
            mRawVpls = gl::Buffer(name("generated VPLs"), vplBytes);
            mVpls = gl::Buffer(name("VPLs"), vplBytes);
        }
        mGlossyBase = mGlossyGenerated ? std::uint32_t(mSites) : 0u;
        if (s.counters) {
            const std::size_t bytes = std::size_t(mInputs.size.x) * std::size_t(mInputs.size.y) *
                                      shared::SLC_COUNTERS_PER_PIXEL * sizeof(std::uint32_t);
            if (mCounters.size() != bytes) mCounters = gl::Buffer(name("counters"), bytes);
        }
    }

    void bindBuffers() {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_VPLS, mVpls.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_CLASS_RANGES, mClassRanges.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_SLOT_SITES, mSlotSites.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_RAW_VPLS, mRawVpls.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_COUNTERS,
                         mCounters.size() > 0 ? mCounters.id() : mVpls.id());
    }

    void generate() {
        const Settings& s = mSettings;
        // Live counts are rebuilt every frame by the range pass.
        mClassRanges.upload(mClassRangeTemplate.data(), mClassRangeTemplate.size() * sizeof(shared::SlcClassRange));
        bindBuffers();
        for (GLuint i = 0; i < 4; ++i) glBindTextureUnit(kRsmFirstUnit + i, mInputs.rsm[i]);
        {
            gl::DebugGroup group("slc: generate VPLs");
            const gl::Program& program = buildProgram(generateProgram());
            glUseProgram(program.id());
            const glm::ivec2 grid = siteGrid(mSites);
            glUniform1ui(program.uniform("siteCount"), GLuint(mSites));
            glUniform2i(program.uniform("siteGrid"), grid.x, grid.y);
            glUniform1ui(program.uniform("vplSeed"), s.vplSeed);
            glUniform1ui(program.uniform("classCount"), GLuint(s.interleave * s.interleave));
            glUniform1ui(program.uniform("glossyBase"), mGlossyBase);
            glUniform1i(program.uniform("lightType"), mInputs.light.type == LightType::Spot ? 0 : 1);
            glUniform3fv(program.uniform("lightPosition"), 1, glm::value_ptr(mInputs.light.position));
            glUniform3fv(program.uniform("lightDirection"), 1, glm::value_ptr(mInputs.light.direction));
            glDispatchCompute(GLuint((mSites + kGenerateGroup - 1) / kGenerateGroup), 1, 1);
        }
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        {
            gl::DebugGroup group("slc: range pass");
            const gl::Program& program = buildProgram(rangeProgram());
            glUseProgram(program.id());
            glUniform1ui(program.uniform("seed"), s.seed);
            glUniform1f(program.uniform("delta"), s.delta);
            glUniform1ui(program.uniform("glossyBase"), mGlossyBase);
            const GLuint classes = GLuint(s.interleave * s.interleave);
            // Work groups (class, kind); glossy rows only when the scene can produce glossy VPLs.
            glDispatchCompute(classes, mGlossyGenerated ? 2 : 1, 1);
        }
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT);
    }

    // Binds the G-buffer and sets the uniforms of slc_surface.glsl.
    void bindSurface(const gl::Program& program) {
        for (GLuint i = 0; i < 4; ++i) glBindTextureUnit(i, mInputs.gbuffer[i]);
        glBindTextureUnit(4, mInputs.depth);
        glUseProgram(program.id());
        const glm::mat4 inverseViewProj = glm::inverse(mInputs.proj * mInputs.view);
        glUniformMatrix4fv(program.uniform("slcInverseViewProj"), 1, GL_FALSE, glm::value_ptr(inverseViewProj));
        glUniform2i(program.uniform("slcSize"), mInputs.size.x, mInputs.size.y);
    }

    void shade(GLuint outIrradiance) {
        const Settings& s = mSettings;
        bindBuffers();
        glBindImageTexture(shared::SLC_IMAGE_OUTPUT, outIrradiance, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        const bool tiled = s.method == Method::Tiled;
        const gl::Program& program =
            tiled ? buildProgram(tiledProgram(s.tile, s.bound, s.counters, s.captureTileLists))
                  : buildProgram(shadeDirectProgram(s.method != Method::Reference, s.counters));
        bindSurface(program);
        glUniform1f(program.uniform("delta"), s.delta);
        glUniform1i(program.uniform("interleave"), s.interleave);
        glUniform1ui(program.uniform("glossyBase"), mGlossyBase);
        glUniform1i(program.uniform("shadeDiffuse"), includesDiffuse(s.kinds));
        glUniform1i(program.uniform("shadeGlossy"), mGlossyGenerated && includesGlossy(s.kinds));
        if (tiled) {
            glUniformMatrix4fv(program.uniform("view"), 1, GL_FALSE, glm::value_ptr(mInputs.view));
            const glm::mat4 inverseProj = glm::inverse(mInputs.proj);
            glUniformMatrix4fv(program.uniform("inverseProj"), 1, GL_FALSE, glm::value_ptr(inverseProj));
            const glm::ivec2 tiles = tileGrid();
            if (s.captureTileLists) {
                const std::size_t bytes = std::size_t(tiles.x) * std::size_t(tiles.y) * std::size_t(s.interleave * s.interleave) *
                                          2 * 2 * kCaptureWords * sizeof(std::uint32_t);
                if (mTileLists.size() != bytes) mTileLists = gl::Buffer(name("captured tile lists"), bytes);
                mTileLists.clearToZero();
                glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_TILE_LISTS, mTileLists.id());
                glUniform1ui(program.uniform("captureOffsetWords"), kCaptureWords);
            }
            glDispatchCompute(GLuint(tiles.x), GLuint(tiles.y), GLuint(s.interleave * s.interleave));
        } else {
            glDispatchCompute(GLuint((mInputs.size.x + kShadeGroup - 1) / kShadeGroup),
                              GLuint((mInputs.size.y + kShadeGroup - 1) / kShadeGroup), 1);
        }
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                        GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    }


    enum class ConservativeMode { Hardware, Emulated };
    ConservativeMode conservativeMode() const {
        if (mSettings.conservative == Conservative::GeometryShader || mHardwareConservative == 0) return ConservativeMode::Emulated;
        return ConservativeMode::Hardware;
    }

    // Sums passes timed several times in one frame (per chunk), keeping first-seen order.
    static std::vector<PassTime> mergeSameNames(const std::vector<PassTime>& passes) {
        std::vector<PassTime> out;
        for (const PassTime& p : passes) {
            auto found = std::find_if(out.begin(), out.end(), [&](const PassTime& q) { return q.name == p.name; });
            if (found == out.end()) out.push_back(p);
            else found->ms += p.ms;
        }
        return out;
    }

    // The proxy: an icosahedron subdivided once (80 faces) with vertices on the unit sphere, scaled by
    // 1/inradius (the smallest distance from the centre to a face plane) so that its faces enclose the unit
    // sphere. Faces wind counter-clockwise seen from outside.
    void buildProxyMesh() {
        const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
        std::vector<glm::vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
        std::vector<std::uint32_t> f = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4,
                                        11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8,
                                        3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
        for (glm::vec3& p : v) p = glm::normalize(p);
        std::vector<std::uint32_t> subdivided;
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            if (auto it = midpoints.find(key); it != midpoints.end()) return it->second;
            v.push_back(glm::normalize(v[a] + v[b]));
            return midpoints[key] = std::uint32_t(v.size() - 1);
        };
        for (std::size_t i = 0; i < f.size(); i += 3) {
            const std::uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            subdivided.insert(subdivided.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        float inradius = 1.0f;
        for (std::size_t i = 0; i < subdivided.size(); i += 3) {
            const glm::vec3 a = v[subdivided[i]], b = v[subdivided[i + 1]], c = v[subdivided[i + 2]];
            const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
            inradius = std::min(inradius, glm::dot(n, a));
        }
        for (glm::vec3& p : v) p /= inradius;
        mProxyIndexCount = GLsizei(subdivided.size());
        mProxyInradius = inradius;
        mProxyVertices = gl::Buffer(name("proxy vertices"), v.size() * sizeof(glm::vec3), v.data(), 0);
        mProxyIndices = gl::Buffer(name("proxy indices"), subdivided.size() * sizeof(std::uint32_t), subdivided.data(), 0);
        mProxyVao = gl::VertexArray(name("proxy mesh"));
        glVertexArrayVertexBuffer(mProxyVao.id(), 0, mProxyVertices.id(), 0, sizeof(glm::vec3));
        glVertexArrayElementBuffer(mProxyVao.id(), mProxyIndices.id());
        glEnableVertexArrayAttrib(mProxyVao.id(), 0);
        glVertexArrayAttribFormat(mProxyVao.id(), 0, 3, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(mProxyVao.id(), 0, 0);
    }

    // Clip-space map from the full frame onto class (sx, sy)'s grid of `grid` cells, each cell covering
    // `cell` sub-image pixels (cell = 1: the sub-image itself, sample points at the class's pixel centres;
    // cell = T: the cluster tiles, each covering the screen rectangle of its T × T sub-image pixels).
    glm::mat4 classProjection(int sx, int sy, glm::ivec2 grid, int cell) const {
        const int k = mSettings.interleave;
        const glm::vec2 size(mInputs.size);
        glm::vec2 scale, offset;
        const glm::ivec2 s(sx, sy);
        for (int i = 0; i < 2; ++i) {
            const float span = float(k * cell) * float(grid[i]);   // screen pixels the grid covers
            scale[i] = size[i] / span;
            // cell = 1: pixel centre K·i + s + 0.5 ↦ cell centre i + 0.5; cell = T: screen K·T·u + s ↦ cell edge u.
            const float shift = cell == 1 ? float(s[i]) + 0.5f - 0.5f * float(k) : float(s[i]);
            offset[i] = (size[i] - 2.0f * shift) / span - 1.0f;
        }
        glm::mat4 jitter(1.0f);
        jitter[0][0] = scale.x;
        jitter[1][1] = scale.y;
        jitter[3][0] = offset.x;
        jitter[3][1] = offset.y;
        return jitter * mInputs.proj;
    }

    std::uint32_t maxClassSlots() const {
        const int classes = mSettings.interleave * mSettings.interleave;
        return std::uint32_t((mSites + classes - 1) / classes);
    }

    // State shared by the raster methods' proxy draws: no depth test or scissor (empty space is rejected in
    // the fragment stage), depth clamp so proxies beyond the far plane still rasterize, the proxy mesh bound.
    void beginProxyPass(GLuint fbo, glm::ivec2 size) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glViewport(0, 0, size.x, size.y);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_SCISSOR_TEST);
        glEnable(GL_DEPTH_CLAMP);
        glBindVertexArray(mProxyVao.id());
    }
    void endProxyPass() {
        glDisable(GL_DEPTH_CLAMP);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    void setProxyUniforms(const gl::Program& program, int bound) {
        glUniformMatrix4fv(program.uniform("view"), 1, GL_FALSE, glm::value_ptr(mInputs.view));
        glUniform1i(program.uniform("bound"), bound);
    }

    // `splat`: per class, the back faces of its VPLs' proxies into layer k of a K²-layer sub-image array
    // (layers instead of viewports: llvmpipe has only 16), then one merge pass re-interleaves the layers.
    void splat(GLuint outIrradiance, PassTimer& timer) {
        const Settings& s = mSettings;
        const int k = s.interleave, classes = k * k;
        const glm::ivec2 sub((mInputs.size.x + k - 1) / k, (mInputs.size.y + k - 1) / k);
        if (mSubImages.width() != sub.x || mSubImages.height() != sub.y || mSubImageLayers != classes) {
            mSubImages = gl::Texture(name("splat sub-images"), GL_RGBA32F, sub.x, sub.y, classes);
            mSubImageLayers = classes;
            mSplatFbo = gl::Framebuffer(name("splat target"));
        }
        const auto ranges = classSlots(mSites, k);
        {
            PassTimer::Scope pass(timer, "cull_shade.splat");
            bindBuffers();
            const gl::Program& program = buildProgram(splatProgram(s.counters));
            bindSurface(program);
            setProxyUniforms(program, boundDefine(s.bound));
            glUniform1i(program.uniform("interleave"), k);
            glUniform1f(program.uniform("delta"), s.delta);
            glUniform1ui(program.uniform("chunkStart"), 0u);
            beginProxyPass(mSplatFbo.id(), sub);
            glEnable(GL_CULL_FACE);
            glCullFace(GL_FRONT);
            glFrontFace(GL_CCW);
            glEnable(GL_BLEND);
            glBlendEquation(GL_FUNC_ADD);
            glBlendFunc(GL_ONE, GL_ONE);
            const float zero[4] = {0, 0, 0, 0};
            for (int c = 0; c < classes; ++c) {
                glNamedFramebufferTextureLayer(mSplatFbo.id(), GL_COLOR_ATTACHMENT0, mSubImages.id(), 0, c);
                glNamedFramebufferDrawBuffer(mSplatFbo.id(), GL_COLOR_ATTACHMENT0);
                glClearNamedFramebufferfv(mSplatFbo.id(), GL_COLOR, 0, zero);
                const glm::mat4 proj = classProjection(c % k, c / k, sub, 1);
                glUniformMatrix4fv(program.uniform("classProj"), 1, GL_FALSE, glm::value_ptr(proj));
                glUniform2i(program.uniform("classOffset"), c % k, c / k);
                glUniform1ui(program.uniform("classIndex"), GLuint(c));
                for (std::uint32_t kind = 0; kind < 2; ++kind) {
                    if (kind == 0 ? !includesDiffuse(s.kinds) : !(mGlossyGenerated && includesGlossy(s.kinds))) continue;
                    glUniform1ui(program.uniform("kind"), kind);
                    glUniform1ui(program.uniform("vplBase"), (kind == 1 ? mGlossyBase : 0u) + ranges[std::size_t(c)].first);
                    glDrawElementsInstanced(GL_TRIANGLES, mProxyIndexCount, GL_UNSIGNED_INT, nullptr,
                                            GLsizei(ranges[std::size_t(c)].count));
                }
            }
            glDisable(GL_BLEND);
            glDisable(GL_CULL_FACE);
            endProxyPass();
            glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
        }
        PassTimer::Scope pass(timer, "cull_shade.merge");
        const gl::Program& merge = buildProgram(mergeProgram(s.counters));
        bindSurface(merge);
        glBindTextureUnit(kFilterInputUnit, mSubImages.id());
        glBindImageTexture(shared::SLC_IMAGE_OUTPUT, outIrradiance, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glUniform1i(merge.uniform("interleave"), k);
        glDispatchCompute(GLuint((mInputs.size.x + kShadeGroup - 1) / kShadeGroup),
                          GLuint((mInputs.size.y + kShadeGroup - 1) / kShadeGroup), 1);
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    }

    // `clustered`: per chunk of VPLs and per kind: conservative rasterization of the proxies at cluster-grid
    // resolution (assignment), exactly sized lists (count, scan, read the total, fill), then shading.
    void clustered(GLuint outIrradiance, PassTimer& timer) {
        const Settings& s = mSettings;
        const int k = s.interleave, classes = k * k;
        const glm::ivec2 grid = tileGrid();
        const std::size_t tiles = std::size_t(grid.x) * std::size_t(grid.y);
        const std::uint32_t clusters = std::uint32_t(std::size_t(classes) * tiles * kClusterSlices);
        const std::uint32_t chunk = std::uint32_t(std::clamp<std::size_t>(
            kClusterEntryBudget / (8 * std::size_t(classes) * tiles), 1, maxClassSlots()));
        const std::size_t entryBytes = std::size_t(chunk) * std::size_t(classes) * tiles * 8;
        if (mClusterEntries.size() != entryBytes) mClusterEntries = gl::Buffer(name("cluster entries"), entryBytes);
        if (mClusterCounts.size() != std::size_t(clusters) * 4) {
            mClusterCounts = gl::Buffer(name("cluster counts"), std::size_t(clusters) * 4);
            mClusterOffsets = gl::Buffer(name("cluster offsets"), (std::size_t(clusters) + 1) * 4);
        }
        if (mClusterLists.size() == 0) mClusterLists = gl::Buffer(name("cluster lists"), 4);
        // Slices from the projection's near and far planes (glm/GL perspective).
        const float p22 = mInputs.proj[2][2], p32 = mInputs.proj[3][2];
        const float nearDepth = p32 / (p22 - 1.0f), farDepth = p32 / (p22 + 1.0f);
        const float sliceScale = float(kClusterSlices) / std::log(std::max(farDepth / nearDepth, 1.0001f));
        const auto ranges = classSlots(mSites, k);
        const bool emulate = conservativeMode() == ConservativeMode::Emulated;
        mClusterSliceNear = nearDepth;
        mClusterSliceScale = sliceScale;
        bool accumulate = false;
        for (std::uint32_t kind = 0; kind < 2; ++kind) {
            if (kind == 0 ? !includesDiffuse(s.kinds) : !(mGlossyGenerated && includesGlossy(s.kinds))) continue;
            for (std::uint32_t start = 0; start < maxClassSlots(); start += chunk) {
                {
                    PassTimer::Scope pass(timer, "cull_shade.assign");
                    const std::uint32_t pattern[2] = {0xffffffffu, 0u};
                    glClearNamedBufferData(mClusterEntries.id(), GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT, pattern);
                    bindBuffers();
                    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_TILE_LISTS, mClusterEntries.id());
                    const gl::Program& program = buildProgram(clusterAssignProgram(emulate, false));
                    glUseProgram(program.id());
                    setProxyUniforms(program, boundDefine(s.bound));
                    glUniform2f(program.uniform("halfPixel"), 1.0f / float(grid.x), 1.0f / float(grid.y));
                    glUniform2i(program.uniform("gridSize"), grid.x, grid.y);
                    glUniform1i(program.uniform("slices"), kClusterSlices);
                    glUniform1f(program.uniform("sliceNear"), nearDepth);
                    glUniform1f(program.uniform("sliceScale"), sliceScale);
                    glUniform1ui(program.uniform("kind"), kind);
                    glUniform1ui(program.uniform("chunkStart"), start);
                    drawClusterProxies(program, grid, start, chunk, kind, ranges, emulate);
                }
                {
                    PassTimer::Scope pass(timer, "cull_shade.list_build");
                    buildClusterLists(grid, clusters, start, chunk, kind);
                    mClusterChunkStart = start;
                }
                {
                    PassTimer::Scope pass(timer, "cull_shade.shade");
                    const gl::Program& program = buildProgram(clusterShadeProgram(s.counters));
                    bindSurface(program);
                    bindClusterBuffers();
                    glBindImageTexture(shared::SLC_IMAGE_OUTPUT, outIrradiance, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
                    glUniformMatrix4fv(program.uniform("view"), 1, GL_FALSE, glm::value_ptr(mInputs.view));
                    glUniform1i(program.uniform("interleave"), k);
                    glUniform1i(program.uniform("tile"), s.tile);
                    glUniform2i(program.uniform("gridSize"), grid.x, grid.y);
                    glUniform1i(program.uniform("slices"), kClusterSlices);
                    glUniform1f(program.uniform("sliceNear"), nearDepth);
                    glUniform1f(program.uniform("sliceScale"), sliceScale);
                    glUniform1ui(program.uniform("chunkStart"), start);
                    glUniform1ui(program.uniform("kind"), kind);
                    glUniform1ui(program.uniform("glossyBase"), mGlossyBase);
                    glUniform1f(program.uniform("delta"), s.delta);
                    glUniform1i(program.uniform("accumulate"), accumulate ? 1 : 0);
                    glDispatchCompute(GLuint((mInputs.size.x + kShadeGroup - 1) / kShadeGroup),
                                      GLuint((mInputs.size.y + kShadeGroup - 1) / kShadeGroup), 1);
                    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
                    accumulate = true;
                }
            }
        }
        if (!accumulate) {  // no kind shaded: E = 0
            const float zero[4] = {0, 0, 0, 0};
            glClearTexImage(outIrradiance, 0, GL_RGBA, GL_FLOAT, zero);
        }
    }

    void drawClusterProxies(const gl::Program& program, glm::ivec2 grid, std::uint32_t start, std::uint32_t chunk,
                            std::uint32_t kind, const std::vector<ClassSlots>& ranges, bool emulate) {
        const int k = mSettings.interleave, classes = k * k;
        if (!mClusterFbo) mClusterFbo = gl::Framebuffer(name("cluster grid (no attachments)"));
        glNamedFramebufferParameteri(mClusterFbo.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, grid.x);
        glNamedFramebufferParameteri(mClusterFbo.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, grid.y);
        beginProxyPass(mClusterFbo.id(), grid);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        if (!emulate) glEnable(mHardwareConservative);
        const std::size_t tiles = std::size_t(grid.x) * std::size_t(grid.y);
        for (int c = 0; c < classes; ++c) {
            const ClassSlots& slots = ranges[std::size_t(c)];
            if (start >= slots.count) continue;
            const glm::mat4 proj = classProjection(c % k, c / k, grid, mSettings.tile);
            const glm::mat4 inverse = glm::inverse(proj);
            glUniformMatrix4fv(program.uniform("classProj"), 1, GL_FALSE, glm::value_ptr(proj));
            glUniformMatrix4fv(program.uniform("inverseClassProj"), 1, GL_FALSE, glm::value_ptr(inverse));
            glUniform1ui(program.uniform("classIndex"), GLuint(c));
            glUniform1ui(program.uniform("entryBase"), GLuint(std::size_t(c) * chunk * tiles));
            glUniform1ui(program.uniform("vplBase"), (kind == 1 ? mGlossyBase : 0u) + slots.first + start);
            glDrawElementsInstanced(GL_TRIANGLES, mProxyIndexCount, GL_UNSIGNED_INT, nullptr,
                                    GLsizei(std::min(chunk, slots.count - start)));
        }
        if (!emulate) glDisable(mHardwareConservative);
        endProxyPass();
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }

    void bindClusterBuffers() {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kClusterCountBinding, mClusterCounts.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kClusterOffsetBinding, mClusterOffsets.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kClusterListBinding, mClusterLists.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_TILE_LISTS, mClusterEntries.id());
    }

    void buildClusterLists(glm::ivec2 grid, std::uint32_t clusters, std::uint32_t start, std::uint32_t chunk,
                           std::uint32_t kind) {
        bindBuffers();
        for (int step = 0; step < 3; ++step) {
            if (step == 2) {
                // The exact size of this chunk's lists: one 4-byte read-back (a sync point of `clustered`).
                std::uint32_t total = 0;
                glGetNamedBufferSubData(mClusterOffsets.id(), GLintptr(clusters) * 4, 4, &total);
                const std::size_t bytes = std::max<std::size_t>(std::size_t(total) * 4, 4);
                if (bytes > gl::maxStorageBlockBytes())
                    throw std::runtime_error("clustered: the cluster lists of one chunk need " + std::to_string(bytes >> 20) +
                                             " MiB, more than the driver's largest storage block (" +
                                             std::to_string(gl::maxStorageBlockBytes() >> 20) +
                                             " MiB); use fewer VPLs, a larger --tile or a larger interleave");
                if (mClusterLists.size() < bytes) mClusterLists = gl::Buffer(name("cluster lists"), bytes);
            }
            bindClusterBuffers();
            const gl::Program& program = buildProgram(clusterListProgram(step));
            glUseProgram(program.id());
            glUniform2i(program.uniform("gridSize"), grid.x, grid.y);
            glUniform1i(program.uniform("slices"), kClusterSlices);
            glUniform1ui(program.uniform("clusterCount"), clusters);
            glUniform1ui(program.uniform("chunkStart"), start);
            glUniform1ui(program.uniform("chunkSize"), chunk);
            glUniform1ui(program.uniform("kind"), kind);
            glDispatchCompute(step == 1 ? 1u : (clusters + 63u) / 64u, 1, 1);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        }
    }

    // Tiles per class sub-image: the sub-image is ceil(size / K) pixels, cut into T × T tiles.
    glm::ivec2 tileGrid() const {
        const int k = mSettings.interleave, t = mSettings.tile;
        return {(mInputs.size.x + k * t - 1) / (k * t), (mInputs.size.y + k * t - 1) / (k * t)};
    }

    void filter(GLuint irradiance) {
        const Settings& s = mSettings;
        if (mFilterTemp.width() != mInputs.size.x || mFilterTemp.height() != mInputs.size.y)
            mFilterTemp = gl::Texture(name("filter temporary"), GL_RGBA32F, mInputs.size.x, mInputs.size.y);
        const GLuint source[2] = {irradiance, mFilterTemp.id()}, target[2] = {mFilterTemp.id(), irradiance};
        for (int axis = 0; axis < 2; ++axis) {
            const gl::Program& program = buildProgram(filterProgram(axis));
            bindSurface(program);
            glBindTextureUnit(kFilterInputUnit, source[axis]);
            glBindImageTexture(shared::SLC_IMAGE_OUTPUT, target[axis], 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
            glUniformMatrix4fv(program.uniform("view"), 1, GL_FALSE, glm::value_ptr(mInputs.view));
            glUniform1i(program.uniform("radius"), std::max(s.interleave, kMinFilterRadius));
            glUniform1f(program.uniform("depthSigma"), kFilterDepthSigma);
            glUniform1f(program.uniform("normalPower"), kFilterNormalPower);
            glDispatchCompute(GLuint((mInputs.size.x + kShadeGroup - 1) / kShadeGroup),
                              GLuint((mInputs.size.y + kShadeGroup - 1) / kShadeGroup), 1);
            glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
        }
    }

public:
    std::vector<std::uint32_t> pixelCounters() override {
        if (!mFrameRendered || !mSettings.counters) return {};
        return mCounters.downloadAs<std::uint32_t>();
    }

    ClusterLists clusterLists() override {
        ClusterLists out;
        if (!mFrameRendered || mSettings.method != Method::Clustered) return out;
        out.tiles = tileGrid();
        out.slices = kClusterSlices;
        out.sliceNear = mClusterSliceNear;
        out.sliceScale = mClusterSliceScale;
        out.chunkStart = mClusterChunkStart;
        out.counts = mClusterCounts.downloadAs<std::uint32_t>();
        out.offsets = mClusterOffsets.downloadAs<std::uint32_t>();
        out.lists = mClusterLists.downloadAs<std::uint32_t>();
        return out;
    }

    std::vector<TileList> tileLists() override {
        std::vector<TileList> out;
        if (!mFrameRendered || mSettings.method != Method::Tiled || !mSettings.captureTileLists) return out;
        const auto words = mTileLists.downloadAs<std::uint32_t>();
        const glm::ivec2 tiles = tileGrid();
        const int classes = mSettings.interleave * mSettings.interleave;
        for (int k = 0; k < classes; ++k)
            for (int ty = 0; ty < tiles.y; ++ty)
                for (int tx = 0; tx < tiles.x; ++tx)
                    for (int half = 0; half < 2; ++half)
                        for (int kind = 0; kind < 2; ++kind) {
                            TileList list{k, tx, ty, half, kind == 1, {}};
                            const std::size_t tile = (std::size_t(k) * std::size_t(tiles.y) + std::size_t(ty)) * std::size_t(tiles.x) + std::size_t(tx);
                            const std::size_t first = ((tile * 2 + std::size_t(half)) * 2 + std::size_t(kind)) * kCaptureWords;
                            for (std::uint32_t w = 0; w < kCaptureWords; ++w)
                                for (std::uint32_t bit = 0; bit < 32; ++bit)
                                    if (words[first + w] & (1u << bit)) list.vplIndices.push_back(w * 32 + bit);
                            out.push_back(std::move(list));
                        }
        return out;
    }

private:

    std::string mLabel;
    ShaderLibrary mShaders;
    TimingClock mClock = TimingClock::Finish;
    Settings mSettings;
    FrameInputs mInputs;
    FrameStats mStats;
    bool mFrameRendered = false;
    bool mGlossyGenerated = true;
    int mSites = -1, mInterleave = -1;
    std::uint32_t mVplSeed = 0, mGlossyBase = 0;
    std::vector<shared::SlcClassRange> mClassRangeTemplate;
    gl::Buffer mSlotSites, mClassRanges, mRawVpls, mVpls, mCounters, mTileLists;
    gl::Texture mFilterTemp;
    // Raster methods.
    GLenum mHardwareConservative = 0;
    std::string mHardwareConservativeName;
    gl::Buffer mProxyVertices, mProxyIndices;
    gl::VertexArray mProxyVao;
    GLsizei mProxyIndexCount = 0;
    float mProxyInradius = 1.0f;
    gl::Texture mSubImages;
    int mSubImageLayers = 0;
    gl::Framebuffer mSplatFbo, mClusterFbo;
    gl::Buffer mClusterEntries, mClusterCounts, mClusterOffsets, mClusterLists;
    float mClusterSliceNear = 0.0f, mClusterSliceScale = 0.0f;
    std::uint32_t mSeed = 0;          // the seed, δ and kinds the current VPL buffers were made with
    float mDelta = 0.0f;
    bool mLastGlossyGenerated = true;
    std::uint32_t mClusterChunkStart = 0;
};

}  // namespace

std::unique_ptr<Context> Context::create(const ContextDesc& desc) { return std::make_unique<ContextImpl>(desc); }

}  // namespace slc
