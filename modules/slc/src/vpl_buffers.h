// The VPL storage every technique reads: allocated by the context, filled by VplGenerator.
//
//   slotSites    uint[N]            slot → RSM site (fixed shuffle keyed on vplSeed)    SLC_BINDING_SLOT_SITES
//   classRanges  SlcClassRange[K²]  class k: slots [first, first + slots); live counts  SLC_BINDING_CLASS_RANGES
//                                   after the range pass
//   rawVpls      SlcVpl[N | 2N]     generated VPLs in slot order: diffuse at [0, N),    SLC_BINDING_RAW_VPLS
//                                   glossy at [N, 2N) (glossyBase = N)
//   vpls         SlcVpl[N | 2N]     the same sections, each class's live VPLs           SLC_BINDING_VPLS
//                                   compacted to its front
//   counters     uint[5·W·H]        per-pixel counters, allocated only when asked for    SLC_BINDING_COUNTERS
//
// With N = 65,536 sites and glossy surfaces: 2 × 16 MiB of VPLs + 256 KiB of slot sites. Limit: the VPL
// buffer must fit the driver's largest storage block (GL_MAX_SHADER_STORAGE_BLOCK_SIZE); ensure() throws,
// naming both sizes, when it does not.
#pragma once

#include <glkit/gl.h>
#include <slc/shared.h>
#include <slc/slc.h>

#include <string>
#include <vector>

namespace slc::detail {

class VplBuffers {
public:
    // (Re)allocates for resolved settings. Returns true when the slot layout (sites, vplSeed, K) changed,
    // so VPLs made before are meaningless.
    bool ensure(const Settings& settings, bool glossyGenerated, glm::ivec2 frameSize, const std::string& label);
    // Binds every buffer at its SLC_BINDING_* (counters: a placeholder buffer when there are none).
    void bind() const;
    // Class ranges with zero live counts, before a range pass rebuilds them.
    void resetClassRanges();
    void clearCounters() { mCounters.clearToZero(); }

    int sites() const { return mSites; }
    std::uint32_t glossyBase() const { return mGlossyBase; }
    bool glossyGenerated() const { return mGlossyBase != 0u; }
    // The most slots any class has: ceil(sites / K²).
    std::uint32_t maxClassSlots() const;
    const std::vector<ClassSlots>& slots() const { return mSlots; }

    std::vector<shared::SlcClassRange> downloadClassRanges() const;
    std::vector<shared::SlcVpl> downloadVpls() const;
    bool hasCounters() const { return mCounters.size() > 0; }
    std::vector<std::uint32_t> downloadCounters() const;
    // The live VPLs of both kinds as the public Vpl records (class by class, in buffer order).
    std::vector<Vpl> downloadLiveVpls() const;

private:
    int mSites = -1, mInterleave = -1;
    std::uint32_t mVplSeed = 0, mGlossyBase = 0;
    std::vector<ClassSlots> mSlots;
    std::vector<shared::SlcClassRange> mClassRangeTemplate;
    gl::Buffer mSlotSites, mClassRanges, mRawVpls, mVpls, mCounters;
};

}  // namespace slc::detail
