// `clustered` (Örtegren & Persson 2016): clusters are T × T sub-image pixels × SLC_CLUSTER_SLICES log depth
// slices. Per chunk of VPLs and per kind:
//
//   assign:     proxies rasterized conservatively at cluster-grid resolution (hardware, or the geometry-
//               shader emulation) ─► entries[class][VPL][tile] = (near slice, far slice)    SLC_BINDING_CLUSTER_ENTRIES
//   list build: count ─► scan (one group) ─► read the total (one 4-byte read-back) ─► fill
//               clusterCounts, clusterOffsets, clusterLists        SLC_BINDING_CLUSTER_COUNTS/OFFSETS/LISTS
//   shade:      each pixel walks its cluster's sorted list ─► E (accumulated over chunks and kinds)
//
// Limits: a chunk's entries fit kClusterEntryBudget (the chunk shrinks to fit, down to one VPL); a chunk's
// lists must fit the driver's largest storage block, else the frame throws naming both sizes.
#include "technique.h"

#include "proxy_mesh.h"
#include "vpl_buffers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slc::detail {

namespace {

// Per (VPL, tile) the assignment keeps a near and a far slice (8 B); a chunk of VPLs is sized so that
// these entries fit the budget, and the VPL set is worked through chunk by chunk.
constexpr std::size_t kClusterEntryBudget = std::size_t(32) << 20;  // 32 MiB
constexpr std::size_t kEntryBytes = 2 * sizeof(std::uint32_t);
enum ListStep { kCount = 0, kScan = 1, kFill = 2 };

ProgramDesc assignProgram(bool emulate, bool coverageTest) {
    return ProgramDesc::rasterStages("slc/raster/slc_proxy.vert", "slc/clustered/slc_cluster_assign.frag",
                                     emulate ? "cluster assignment (gs)" : "cluster assignment (hw)")
        .withGeometryStage("slc/clustered/slc_conservative.geom")
        .define("SLC_CONSERVATIVE_GS", emulate)
        .define("SLC_COVERAGE_TEST", coverageTest);
}
ProgramDesc listProgram(ListStep step) {
    static const char* const names[] = {"cluster count", "cluster scan", "cluster fill"};
    return ProgramDesc::computeStage("slc/clustered/slc_cluster_lists.comp", names[step])
        .define("SLC_CLUSTER_STEP", step);
}
ProgramDesc shadeProgram(bool counters, bool pixelTests, bool glossyReceivers) {
    return ProgramDesc::computeStage("slc/clustered/slc_cluster_shade.comp", "cluster shade")
        .define("SLC_COUNTERS", counters)
        .define("SLC_PIXEL_TESTS", pixelTests)
        .define("SLC_GLOSSY_RECEIVERS", glossyReceivers);
}

struct AssignShader {
    explicit AssignShader(const gl::Program& p)
        : id(p.id()), proxy(p), inverseClassProj(p, "inverseClassProj"), entryBase(p, "entryBase") {}
    GLuint id;
    ProxyUniforms proxy;
    gl::Uniform<glm::mat4> inverseClassProj;
    gl::Uniform<GLuint> entryBase;
};
struct ScanShader {
    explicit ScanShader(const gl::Program& p) : id(p.id()), clusterCount(p, "clusterCount") {}
    GLuint id;
    gl::Uniform<GLuint> clusterCount;
};
struct ListShader {
    explicit ListShader(const gl::Program& p)
        : id(p.id()), clusterCount(p, "clusterCount"), chunkStart(p, "chunkStart"), chunkSize(p, "chunkSize"),
          kind(p, "kind") {}
    GLuint id;
    gl::Uniform<GLuint> clusterCount, chunkStart, chunkSize, kind;
};
struct ClusterShadeShader {
    explicit ClusterShadeShader(const gl::Program& p)
        : id(p.id()), chunkStart(p, "chunkStart"), kind(p, "kind"), accumulate(p, "accumulate") {}
    GLuint id;
    gl::Uniform<GLuint> chunkStart, kind;
    gl::Uniform<bool> accumulate;
};

class ClusteredTechnique final : public Technique {
public:
    explicit ClusteredTechnique(const TechniqueEnv& env) : mEnv(env) {}

    std::vector<ProgramDesc> programs() const override {
        std::vector<ProgramDesc> out = {assignProgram(false, false), assignProgram(true, false),
                                        assignProgram(true, true)};
        for (ListStep step : {kCount, kScan, kFill}) out.push_back(listProgram(step));
        for (bool glossyReceivers : {false, true}) {
            for (bool counters : {false, true}) out.push_back(shadeProgram(counters, false, glossyReceivers));
            out.push_back(shadeProgram(true, true, glossyReceivers));
            // Visibility's variants (rays with glossy receivers, the path that computes L_s in its roulette).
            out.push_back(withVisibility(shadeProgram(false, false, glossyReceivers),
                                         glossyReceivers ? Visibility::Rays : Visibility::Exact));
        }
        return out;
    }

    std::string check(const Settings& s) const override {
        if (s.conservative == Conservative::Hardware && mEnv.hardwareConservative == 0)
            return "--conservative hw: this driver has neither GL_NV_conservative_raster nor "
                   "GL_INTEL_conservative_rasterization (use auto or gs)";
        return {};
    }

    // The cluster grid's half cell (the conservative rasterizer's push) and its log depth slices.
    void fillUniforms(shared::SlcFrameUniforms& u, const Settings&, const FrameInputs& in) const override {
        u.clusterHalfCell = {1.0f / float(u.tileGrid.x), 1.0f / float(u.tileGrid.y)};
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
    }

    void shade(FrameContext& frame, const FrameOutputs& out) override {
        const Settings& s = frame.settings;
        const int classes = s.interleave * s.interleave;
        const glm::ivec2 grid = frame.uniforms.tileGrid;
        const std::size_t tiles = std::size_t(grid.x) * std::size_t(grid.y);
        const std::uint32_t clusters = std::uint32_t(std::size_t(classes) * tiles * shared::SLC_CLUSTER_SLICES);
        const std::uint32_t maxSlots = frame.vpls.maxClassSlots();
        const std::uint32_t chunk = std::uint32_t(
            std::clamp<std::size_t>(kClusterEntryBudget / (kEntryBytes * std::size_t(classes) * tiles), 1, maxSlots));
        const std::size_t entryBytes = std::size_t(chunk) * std::size_t(classes) * tiles * kEntryBytes;
        // The entries fit the budget unless one VPL per class alone exceeds it (a huge frame at a small tile).
        gl::checkStorageBlock(entryBytes,
                              "clustered: the cluster entries of one chunk (" + std::to_string(chunk) + " VPLs × " +
                                  std::to_string(classes) + " classes × " + std::to_string(tiles) + " tiles × " +
                                  std::to_string(kEntryBytes) + " B)",
                              "use a larger --tile or a smaller frame");
        gl::checkStorageBlock((std::size_t(clusters) + 1) * sizeof(std::uint32_t),
                              "clustered: the cluster offsets (" + std::to_string(clusters) + " clusters)",
                              "use a larger --tile or a smaller frame");
        if (mEntries.size() != entryBytes) mEntries = gl::Buffer(frame.name("cluster entries"), entryBytes);
        if (mCounts.size() != std::size_t(clusters) * sizeof(std::uint32_t)) {
            mCounts = gl::Buffer(frame.name("cluster counts"), std::size_t(clusters) * sizeof(std::uint32_t));
            mOffsets = gl::Buffer(frame.name("cluster offsets"), (std::size_t(clusters) + 1) * sizeof(std::uint32_t));
        }
        if (mLists.size() == 0) mLists = gl::Buffer(frame.name("cluster lists"), sizeof(std::uint32_t));
        const bool emulate = s.conservative == Conservative::GeometryShader || mEnv.hardwareConservative == 0;
        frame.stats.conservative = emulate ? "gs" : mEnv.hardwareConservativeName;
        mTiles = grid;
        mSliceNear = frame.uniforms.clusterSliceNear;
        mSliceScale = frame.uniforms.clusterSliceScale;
        mValid = true;
        bool accumulate = false, shaded = false;
        for (std::uint32_t kind = 0; kind < shared::SLC_KIND_COUNT; ++kind) {
            if (!frame.shadesKind(kind)) continue;
            // With split kinds the glossy VPLs' part starts from zero in its own textures.
            const FrameOutputs target = out.forKind(kind);
            if (out.split() && kind == shared::SLC_KIND_GLOSSY) accumulate = false;
            for (std::uint32_t start = 0; start < frame.vpls.maxSlots(kind); start += chunk) {
                {
                    gl::PassTimer::Scope pass(frame.timer, "cull_shade.assign");
                    assign(frame, start, chunk, kind, emulate);
                }
                {
                    gl::PassTimer::Scope pass(frame.timer, "cull_shade.list_build");
                    buildLists(frame, clusters, start, chunk, kind);
                    mChunkStart = start;
                }
                gl::PassTimer::Scope pass(frame.timer, "cull_shade.shade");
                const ClusterShadeShader& shader = mShade.get(
                    frame.programs,
                    withVisibility(shadeProgram(s.counters, s.pixelTests, out.has(Output::Specular)), s.visibility));
                glUseProgram(shader.id);
                frame.bindSurface();
                bindListBuffers();
                target.bindImages();
                shader.chunkStart.set(start);
                shader.kind.set(kind);
                shader.accumulate.set(accumulate);
                frame.dispatchOverPixels();
                glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
                accumulate = shaded = true;
            }
        }
        // No kind shaded: E = 0; with split kinds, a part no kind wrote is 0 too.
        const float zero[4] = {0, 0, 0, 0};
        if (!shaded) {
            out.clear(zero);
        } else if (out.split() && !frame.shadesKind(shared::SLC_KIND_GLOSSY)) {
            out.forKind(shared::SLC_KIND_GLOSSY).clear(zero);
        } else if (out.split() && !frame.shadesKind(shared::SLC_KIND_DIFFUSE)) {
            out.forKind(shared::SLC_KIND_DIFFUSE).clear(zero);
        }
    }

    debug::ClusterLists clusterLists() const override {
        debug::ClusterLists out;
        if (!mValid) return out;
        out.tiles = mTiles;
        out.slices = shared::SLC_CLUSTER_SLICES;
        out.sliceNear = mSliceNear;
        out.sliceScale = mSliceScale;
        out.chunkStart = mChunkStart;
        out.counts = mCounts.downloadAs<std::uint32_t>();
        out.offsets = mOffsets.downloadAs<std::uint32_t>();
        out.lists = mLists.downloadAs<std::uint32_t>();
        return out;
    }

private:
    void assign(FrameContext& frame, std::uint32_t start, std::uint32_t chunk, std::uint32_t kind, bool emulate) {
        const Settings& s = frame.settings;
        const int k = s.interleave, classes = k * k;
        const glm::ivec2 grid = frame.uniforms.tileGrid;
        const std::size_t tiles = std::size_t(grid.x) * std::size_t(grid.y);
        const std::uint32_t untouched[2] = {0xffffffffu, 0u};  // near = ~0 (atomicMin), far/touched = 0
        glClearNamedBufferData(mEntries.id(), GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT, untouched);
        frame.vpls.bind();
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_CLUSTER_ENTRIES, mEntries.id());
        const AssignShader& shader = mAssign.get(frame.programs, assignProgram(emulate, false));
        glUseProgram(shader.id);
        shader.proxy.bound.set(boundMode(s.bound));
        shader.proxy.kind.set(kind);
        shader.proxy.chunkStart.set(start);
        const ProxyMesh::Pass proxies(frame.proxy, frame.name("cluster grid (no attachments)"), grid);
        glNamedFramebufferParameteri(proxies.framebuffer(), GL_FRAMEBUFFER_DEFAULT_WIDTH, grid.x);
        glNamedFramebufferParameteri(proxies.framebuffer(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, grid.y);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        if (!emulate) glEnable(mEnv.hardwareConservative);
        const std::vector<ClassSlots>& ranges = frame.vpls.slots(kind);
        for (int c = 0; c < classes; ++c) {
            const ClassSlots& slots = ranges[std::size_t(c)];
            if (start >= slots.count) continue;
            const glm::mat4 proj = classProjection(frame.inputs.proj, frame.inputs.size, k, c % k, c / k, grid, s.tile);
            shader.proxy.classProj.set(proj);
            shader.inverseClassProj.set(glm::inverse(proj));
            shader.proxy.classIndex.set(GLuint(c));
            shader.entryBase.set(GLuint(std::size_t(c) * chunk * tiles));
            shader.proxy.vplBase.set(slots.first + start);
            proxies.draw(GLsizei(std::min(chunk, slots.count - start)), ProxyMesh::Pass::Quad::Without);
        }
        if (!emulate) glDisable(mEnv.hardwareConservative);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }

    void bindListBuffers() const {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_CLUSTER_COUNTS, mCounts.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_CLUSTER_OFFSETS, mOffsets.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_CLUSTER_LISTS, mLists.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_CLUSTER_ENTRIES, mEntries.id());
    }

    void buildLists(FrameContext& frame, std::uint32_t clusters, std::uint32_t start, std::uint32_t chunk,
                    std::uint32_t kind) {
        frame.vpls.bind();
        const GLuint clusterGroups =
            (clusters + GLuint(shared::SLC_CLUSTER_GROUP) - 1u) / GLuint(shared::SLC_CLUSTER_GROUP);
        for (ListStep step : {kCount, kScan, kFill}) {
            if (step == kFill) {
                // The exact size of this chunk's lists: one 4-byte read-back (a sync point of `clustered`).
                std::uint32_t total = 0;
                glGetNamedBufferSubData(mOffsets.id(), GLintptr(clusters) * GLintptr(sizeof(std::uint32_t)),
                                        sizeof(std::uint32_t), &total);
                const std::size_t bytes =
                    std::max<std::size_t>(std::size_t(total) * sizeof(std::uint32_t), sizeof(std::uint32_t));
                gl::checkStorageBlock(
                    bytes, "clustered: the cluster lists of one chunk (" + std::to_string(total) + " entries)",
                    "use fewer VPLs, a larger --tile or a larger interleave");
                if (mLists.size() < bytes) mLists = gl::Buffer(frame.name("cluster lists"), bytes);
            }
            bindListBuffers();
            if (step == kScan) {
                const ScanShader& shader = mScan.get(frame.programs, listProgram(step));
                glUseProgram(shader.id);
                shader.clusterCount.set(clusters);
                glDispatchCompute(1, 1, 1);
            } else {
                const ListShader& shader = mList.get(frame.programs, listProgram(step));
                glUseProgram(shader.id);
                shader.clusterCount.set(clusters);
                shader.chunkStart.set(start);
                shader.chunkSize.set(chunk);
                shader.kind.set(kind);
                glDispatchCompute(clusterGroups, 1, 1);
            }
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        }
    }

    TechniqueEnv mEnv;
    ShaderCache<AssignShader> mAssign;
    ShaderCache<ScanShader> mScan;
    ShaderCache<ListShader> mList;
    ShaderCache<ClusterShadeShader> mShade;
    gl::Buffer mEntries, mCounts, mOffsets, mLists;
    bool mValid = false;
    glm::ivec2 mTiles{0, 0};
    float mSliceNear = 0.0f, mSliceScale = 0.0f;
    std::uint32_t mChunkStart = 0;
};

}  // namespace

std::unique_ptr<Technique> makeClusteredTechnique(const TechniqueEnv& env) {
    return std::make_unique<ClusteredTechnique>(env);
}

}  // namespace slc::detail
