#include "vpl_buffers.h"

#include <stdexcept>

namespace slc::detail {

bool VplBuffers::ensure(const Settings& s, bool glossyGenerated, glm::ivec2 frameSize, const std::string& label) {
    const bool layoutChanged = s.vplSites != mSites || s.vplSeed != mVplSeed || s.interleave != mInterleave;
    if (layoutChanged) {
        const std::vector<std::uint32_t> order = slotSites(s.vplSites, s.interleave, s.vplSeed);
        mSlotSites = gl::Buffer(label + "/slot sites", order.size() * sizeof(std::uint32_t), order.data());
        mSlots = classSlots(s.vplSites, s.interleave);
        mClassRangeTemplate.clear();
        for (const ClassSlots& c : mSlots) mClassRangeTemplate.push_back({c.first, c.count, 0u, 0u});
        mClassRanges = gl::Buffer(label + "/class ranges", mClassRangeTemplate.size() * sizeof(shared::SlcClassRange),
                                  mClassRangeTemplate.data());
        mSites = s.vplSites;
        mVplSeed = s.vplSeed;
        mInterleave = s.interleave;
        // Masks and offsets: per class and kind, one word each per 32 slots (slcRangeMaskWord).
        mRangeWords = gl::Buffer(label + "/range pass words", 2 * mSlots.size() * 2 * classWords() * sizeof(std::uint32_t));
    }
    const std::size_t vplBytes = std::size_t(mSites) * sizeof(shared::SlcPackedVpl);
    gl::checkStorageBlock(vplBytes, "one kind's VPL buffer (" + std::to_string(mSites) + " sites × " +
                                        std::to_string(sizeof(shared::SlcPackedVpl)) + " B)",
                          "use fewer VPL sites");
    mGlossyGenerated = glossyGenerated;
    for (std::uint32_t kind : {shared::SLC_KIND_DIFFUSE, shared::SLC_KIND_GLOSSY}) {
        const bool used = kind == shared::SLC_KIND_DIFFUSE || glossyGenerated;
        const std::size_t bytes = used ? vplBytes : 0;
        if (mVpls[kind].size() == bytes) continue;
        const std::string name = kind == shared::SLC_KIND_GLOSSY ? "glossy" : "diffuse";
        mRawVpls[kind] = used ? gl::Buffer(label + "/generated " + name + " VPLs", bytes) : gl::Buffer();
        mVpls[kind] = used ? gl::Buffer(label + "/" + name + " VPLs", bytes) : gl::Buffer();
    }
    if (s.counters) {
        const std::size_t bytes = std::size_t(frameSize.x) * std::size_t(frameSize.y) *
                                  shared::SLC_COUNTERS_PER_PIXEL * sizeof(std::uint32_t);
        gl::checkStorageBlock(bytes, "the per-pixel counters (" + std::to_string(frameSize.x) + "x" + std::to_string(frameSize.y) +
                                         " pixels × " + std::to_string(shared::SLC_COUNTERS_PER_PIXEL) + " uints)",
                              "render a smaller frame with counters, or turn them off");
        if (mCounters.size() != bytes) mCounters = gl::Buffer(label + "/counters", bytes);
    }
    return layoutChanged;
}

void VplBuffers::bind() const {
    // Programs declare every block whether they use it or not; any buffer satisfies an unused binding
    // (the diffuse VPLs stand in for the glossy ones and for absent counters).
    const GLuint diffuse = mVpls[shared::SLC_KIND_DIFFUSE].id(), rawDiffuse = mRawVpls[shared::SLC_KIND_DIFFUSE].id();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_DIFFUSE_VPLS, diffuse);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_GLOSSY_VPLS,
                     mGlossyGenerated ? mVpls[shared::SLC_KIND_GLOSSY].id() : diffuse);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_RAW_DIFFUSE_VPLS, rawDiffuse);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_RAW_GLOSSY_VPLS,
                     mGlossyGenerated ? mRawVpls[shared::SLC_KIND_GLOSSY].id() : rawDiffuse);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_CLASS_RANGES, mClassRanges.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_SLOT_SITES, mSlotSites.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_RANGE_WORDS, mRangeWords.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_COUNTERS, hasCounters() ? mCounters.id() : diffuse);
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
    const int classes = mInterleave * mInterleave;
    return std::uint32_t((mSites + classes - 1) / classes);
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
    for (std::uint32_t kind : {shared::SLC_KIND_DIFFUSE, shared::SLC_KIND_GLOSSY}) {
        const bool glossy = kind == shared::SLC_KIND_GLOSSY;
        if (glossy && !glossyGenerated()) continue;
        const auto records = downloadVpls(kind);
        for (std::size_t k = 0; k < ranges.size(); ++k) {
            const std::uint32_t live = glossy ? ranges[k].liveGlossy : ranges[k].liveDiffuse;
            for (std::uint32_t i = 0; i < live; ++i) {
                const shared::SlcVpl r = shared::slcUnpackVpl(records[ranges[k].first + i], seed);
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

}  // namespace slc::detail
