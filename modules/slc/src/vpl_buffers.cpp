#include "vpl_buffers.h"

#include <algorithm>
#include <stdexcept>

namespace slc::detail {

bool VplBuffers::ensure(const Settings& s, bool glossyGenerated, glm::ivec2 frameSize, const std::string& label) {
    const bool shapeChanged =
        s.vplSites != mSites || s.interleave != mInterleave || s.glossyInterleave != mGlossyInterleave;
    const bool layoutChanged = shapeChanged || s.vplSeed != mVplSeed;
    if (layoutChanged && !shapeChanged) {
        // Another shuffle of the same sites and classes (a new VPL seed: every frame of an accumulation),
        // made by refreshSlotSites inside the timed generation pass.
        mVplSeed = s.vplSeed;
        mSlotSitesStale = true;
    } else if (layoutChanged) {
        const std::vector<std::uint32_t> order = slotSites(s.vplSites, s.interleave, s.vplSeed, s.glossyInterleave);
        mSlotSites = gl::Buffer(label + "/slot sites", order.size() * sizeof(std::uint32_t), order.data());
        mSlotSitesStale = false;
        mSlots[shared::SLC_KIND_DIFFUSE] = classSlots(s.vplSites, s.interleave, s.glossyInterleave);
        const std::vector<ClassSlots> groups = glossyGroupSlots(s.vplSites, s.interleave, s.glossyInterleave);
        mSlots[shared::SLC_KIND_GLOSSY].clear();
        for (int k = 0; k < s.interleave * s.interleave; ++k)
            mSlots[shared::SLC_KIND_GLOSSY].push_back(
                groups[std::size_t(glossyGroup(k, s.interleave, s.glossyInterleave))]);
        mClassRangeTemplate.clear();
        for (std::size_t k = 0; k < mSlots[0].size(); ++k) {
            const ClassSlots &d = mSlots[shared::SLC_KIND_DIFFUSE][k], &g = mSlots[shared::SLC_KIND_GLOSSY][k];
            mClassRangeTemplate.push_back(
                {{d.first, g.first}, {d.count, g.count}, {0u, 0u}, glm::floatBitsToUint(1.0f)});
        }
        mClassRanges = gl::Buffer(label + "/class ranges", mClassRangeTemplate.size() * sizeof(shared::SlcClassRange),
                                  mClassRangeTemplate.data());
        mSites = s.vplSites;
        mVplSeed = s.vplSeed;
        mInterleave = s.interleave;
        mGlossyInterleave = s.glossyInterleave;
        // Masks and offsets: per class and kind, one word each per 32 slots (slcRangeMaskWord).
        mRangeWords =
            gl::Buffer(label + "/range pass words", 2 * mSlots[0].size() * 2 * classWords() * sizeof(std::uint32_t));
    }
    const std::size_t vplBytes = std::size_t(mSites) * sizeof(shared::SlcPackedVpl);
    if (mSites != mWindowsChosenFor.sites || mWindowSitesOverride != mWindowsChosenFor.override) chooseWindows();
    mGlossyGenerated = glossyGenerated;
    for (std::uint32_t kind = 0; kind < shared::SLC_KIND_COUNT; ++kind) {
        const bool used = kind == shared::SLC_KIND_DIFFUSE || glossyGenerated;
        const std::size_t bytes = used ? vplBytes : 0;
        if (mVpls[kind].size() == bytes) continue;
        const std::string name = kind == shared::SLC_KIND_GLOSSY ? "glossy" : "diffuse";
        mRawVpls[kind] = used ? gl::Buffer(label + "/generated " + name + " VPLs", bytes) : gl::Buffer();
        mVpls[kind] = used ? gl::Buffer(label + "/" + name + " VPLs", bytes) : gl::Buffer();
        mVplTexels[kind] = used ? gl::BufferTexture(label + "/" + name + " VPL texels", GL_RGBA32UI, mVpls[kind])
                                : gl::BufferTexture();
    }
    if (mMaxTexels == 0) mMaxTexels = gl::maxTextureBufferTexels();
    mTexelReads = mTexelReadsAllowed && std::size_t(mSites) * shared::SLC_VPL_TEXELS_PER_RECORD <= mMaxTexels;
    if (s.counters) {
        const std::size_t bytes = std::size_t(frameSize.x) * std::size_t(frameSize.y) * shared::SLC_COUNTERS_PER_PIXEL *
                                  sizeof(std::uint32_t);
        gl::checkStorageBlock(bytes,
                              "the per-pixel counters (" + std::to_string(frameSize.x) + "x" +
                                  std::to_string(frameSize.y) + " pixels × " +
                                  std::to_string(shared::SLC_COUNTERS_PER_PIXEL) + " uints)",
                              "render a smaller frame with counters, or turn them off");
        if (mCounters.size() != bytes) mCounters = gl::Buffer(label + "/counters", bytes);
    }
    return layoutChanged;
}

void VplBuffers::refreshSlotSites() {
    if (!mSlotSitesStale) return;
    const std::vector<std::uint32_t> order = slotSites(mSites, mInterleave, mVplSeed, mGlossyInterleave);
    mSlotSites.upload(order.data(), order.size() * sizeof(std::uint32_t));
    mSlotSitesStale = false;
}

void VplBuffers::chooseWindows() {
    using namespace shared;
    const std::size_t record = sizeof(SlcPackedVpl), block = gl::maxStorageBlockBytes();
    std::uint32_t shift = 0;
    if (mWindowSitesOverride != 0) {
        while ((std::uint32_t(1) << shift) < mWindowSitesOverride) ++shift;
    } else {
        while (shift < 31 && (record << (shift + 1)) <= block) ++shift;  // the largest power of two that fits
    }
    const std::size_t windowSites = std::size_t(1) << shift, windowBytes = windowSites * record;
    const std::size_t windows = std::max<std::size_t>(1, (std::size_t(mSites) + windowSites - 1) / windowSites);
    auto buffer = [&] {
        return "one kind's VPL buffer (" + std::to_string(mSites) + " sites × " + std::to_string(record) +
               " B = " + gl::mebibytesText(std::size_t(mSites) * record) + ")";
    };
    if (windows > std::size_t(SLC_MAX_VPL_WINDOWS))
        throw std::runtime_error(
            buffer() + " would need " + std::to_string(windows) + " windows of " + std::to_string(windowSites) +
            " records (" + gl::mebibytesText(windowBytes) +
            (mWindowSitesOverride ? ", set by debug::setVplWindowSites" : ", the driver's largest storage block") +
            "), more than the " + std::to_string(SLC_MAX_VPL_WINDOWS) + " the module binds; use at most " +
            std::to_string(std::size_t(SLC_MAX_VPL_WINDOWS) * windowSites) + " VPL sites");
    if (windows > 1) {
        GLint bindings = 0, alignment = 1;
        glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &bindings);
        glGetIntegerv(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &alignment);
        if (bindings < SLC_STORAGE_BINDINGS)
            throw std::runtime_error(buffer() + " is bound in windows at storage bindings up to " +
                                     std::to_string(SLC_STORAGE_BINDINGS - 1) + ", and the driver has " +
                                     std::to_string(bindings) + "; use at most " + std::to_string(windowSites) +
                                     " VPL sites");
        for (GLenum stage : {GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS, GL_MAX_FRAGMENT_SHADER_STORAGE_BLOCKS,
                             GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS}) {
            GLint blocks = 0;
            glGetIntegerv(stage, &blocks);
            if (blocks < kMaxWindowedProgramBlocks)
                throw std::runtime_error(buffer() + " is bound in windows, whose programs use up to " +
                                         std::to_string(kMaxWindowedProgramBlocks) +
                                         " storage blocks in one stage, and the driver has " + std::to_string(blocks) +
                                         "; use at most " + std::to_string(windowSites) + " VPL sites");
        }
        if (windowBytes % std::size_t(std::max(alignment, 1)) != 0)
            throw std::runtime_error("VPL windows of " + std::to_string(windowBytes) +
                                     " B are not a multiple of the driver's storage offset alignment (" +
                                     std::to_string(alignment) + " B)");
    }
    mWindowShift = shift;
    mWindows = std::uint32_t(windows);
    mWindowsChosenFor = {mSites, mWindowSitesOverride};
}

void VplBuffers::bind() const {
    using namespace shared;
    // A program may declare a block the frame does not use (nocull both kinds when no glossy VPLs exist,
    // counters when they are off), and every declared block needs a buffer: the diffuse VPLs stand in for
    // the glossy ones and for absent counters, and windows past a buffer's end, never read, repeat its
    // window 0.
    const std::size_t windowBytes = sizeof(SlcPackedVpl) << mWindowShift;
    auto bindVpls = [&](int buffer, int binding, const gl::Buffer& b) {
        if (!windowed()) {
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(binding), b.id());
            return;
        }
        for (std::uint32_t w = 0; w < std::uint32_t(SLC_MAX_VPL_WINDOWS); ++w) {
            const std::size_t offset = w < mWindows ? w * windowBytes : 0;
            glBindBufferRange(GL_SHADER_STORAGE_BUFFER,
                              w == 0 ? GLuint(binding) : GLuint(SLC_VPL_WINDOW_BINDING(buffer, int(w))), b.id(),
                              GLintptr(offset), GLsizeiptr(std::min(windowBytes, b.size() - offset)));
        }
    };
    const gl::Buffer& diffuse = mVpls[SLC_KIND_DIFFUSE];
    const gl::Buffer& rawDiffuse = mRawVpls[SLC_KIND_DIFFUSE];
    bindVpls(SLC_VPL_BUFFER_DIFFUSE, SLC_BINDING_DIFFUSE_VPLS, diffuse);
    bindVpls(SLC_VPL_BUFFER_GLOSSY, SLC_BINDING_GLOSSY_VPLS, mGlossyGenerated ? mVpls[SLC_KIND_GLOSSY] : diffuse);
    bindVpls(SLC_VPL_BUFFER_RAW_DIFFUSE, SLC_BINDING_RAW_DIFFUSE_VPLS, rawDiffuse);
    bindVpls(SLC_VPL_BUFFER_RAW_GLOSSY, SLC_BINDING_RAW_GLOSSY_VPLS,
             mGlossyGenerated ? mRawVpls[SLC_KIND_GLOSSY] : rawDiffuse);
    if (mTexelReads) {
        const gl::BufferTexture& diffuseTexels = mVplTexels[SLC_KIND_DIFFUSE];
        glBindTextureUnit(GLuint(SLC_UNIT_DIFFUSE_VPLS), diffuseTexels.id());
        glBindTextureUnit(GLuint(SLC_UNIT_GLOSSY_VPLS),
                          mGlossyGenerated ? mVplTexels[SLC_KIND_GLOSSY].id() : diffuseTexels.id());
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SLC_BINDING_CLASS_RANGES, mClassRanges.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SLC_BINDING_SLOT_SITES, mSlotSites.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SLC_BINDING_RANGE_WORDS, mRangeWords.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SLC_BINDING_COUNTERS, hasCounters() ? mCounters.id() : diffuse.id());
}

void VplBuffers::clearLiveMasks() {
    const std::uint32_t zero = 0;
    glClearNamedBufferSubData(mRangeWords.id(), GL_R32UI, 0, GLsizeiptr(mRangeWords.size() / 2), GL_RED_INTEGER,
                              GL_UNSIGNED_INT, &zero);
}

void VplBuffers::resetClassRanges() {
    mClassRanges.upload(mClassRangeTemplate.data(), mClassRangeTemplate.size() * sizeof(shared::SlcClassRange));
}

std::uint32_t VplBuffers::maxClassSlots() const {
    const int classes = mGlossyInterleave * mGlossyInterleave;
    return std::uint32_t((mSites + classes - 1) / classes);
}

std::uint32_t VplBuffers::maxSlots(std::uint32_t kind) const {
    std::uint32_t most = 0;
    for (const ClassSlots& c : mSlots[kind]) most = std::max(most, c.count);
    return most;
}

std::vector<shared::SlcClassRange> VplBuffers::downloadClassRanges() const {
    return mClassRanges.downloadAs<shared::SlcClassRange>();
}
std::vector<shared::SlcPackedVpl> VplBuffers::downloadVpls(std::uint32_t kind) const {
    return mVpls[kind].downloadAs<shared::SlcPackedVpl>();
}
std::vector<std::uint32_t> VplBuffers::downloadCounters() const { return mCounters.downloadAs<std::uint32_t>(); }

std::vector<Vpl> VplBuffers::downloadLiveVpls(std::uint32_t seed) const {
    std::vector<Vpl> out;
    const auto ranges = downloadClassRanges();
    for (std::uint32_t kind = 0; kind < shared::SLC_KIND_COUNT; ++kind) {
        const bool glossy = kind == shared::SLC_KIND_GLOSSY;
        if (glossy && !glossyGenerated()) continue;
        const auto records = downloadVpls(kind);
        for (std::size_t k = 0; k < ranges.size(); ++k) {
            // A glossy group's VPLs once, at its canonical class.
            if (glossy && shared::slcCanonicalClass(int(k), mInterleave, mGlossyInterleave) != int(k)) continue;
            const std::uint32_t live = ranges[k].live[kind];
            for (std::uint32_t i = 0; i < live; ++i) {
                const shared::SlcVpl r = shared::slcUnpackVpl(records[ranges[k].first[kind] + i], seed);
                Vpl v;
                v.glossy = glossy;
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
                if (glossy) {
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

void averagePixelCounters(const std::vector<std::uint32_t>& values, FrameStats& out) {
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
    out.visibility.raysPerPixel = double(sums[shared::SLC_COUNTER_RAYS]) / n;
    out.visibility.nodesPerRay = double(sums[shared::SLC_COUNTER_BVH_NODES]) /
                                 double(std::max<std::uint64_t>(1, sums[shared::SLC_COUNTER_RAYS]));
    out.glossy = kind(shared::SLC_KIND_GLOSSY);
    out.diffuse = kind(shared::SLC_KIND_DIFFUSE);
    out.countersValid = true;
}

}  // namespace slc::detail
