// The VPL storage every technique reads: allocated by the context, filled by VplGenerator.
//
//   slotSites     uint[N]               slot → RSM site (fixed shuffle keyed on vplSeed)  SLC_BINDING_SLOT_SITES
//   classRanges   SlcClassRange[K²]     class k: per kind slots [first, first + slots)    SLC_BINDING_CLASS_RANGES
//                                       (glossy: its glossy group's); live counts after
//                                       the range pass; the range scale S_k
//                                       (1, or slc_receiver_scale.comp's before the range pass)
//   rawVpls[kind] SlcPackedVpl[N]       generated VPLs of one kind in slot order          SLC_BINDING_RAW_*_VPLS
//   vpls[kind]    SlcPackedVpl[N]       the same, each class's live VPLs compacted to     SLC_BINDING_*_VPLS
//                                       its front, with their ranges
//   rangeWords    uint[2·K²·2·⌈N/K_g²/32⌉] live masks (set by the generator) and offsets    SLC_BINDING_RANGE_WORDS
//                                       (a glossy group's at its canonical class)
//   counters      uint[7·W·H]           per-pixel counters, allocated only when asked for SLC_BINDING_COUNTERS
//
// Memory per site: 4 B of slot site + 2 × 64 B per kind (raw and compacted) + 1/4 B of range words, about
// 260 B with glossy surfaces: 65,536 sites take 16.3 MiB, 2^20 sites 260 MiB, 2^22 sites 1.0 GiB.
//
// Windows: a VPL buffer that fits the driver's largest storage block (GL_MAX_SHADER_STORAGE_BLOCK_SIZE;
// 128 MiB = 2^21 sites on llvmpipe) is bound whole. A larger one is bound as windows of 2^s records (the
// largest power of two that fits the block; glBindBufferRange at binding SLC_BINDING_*_VPLS for window 0
// and SLC_VPL_WINDOW_BINDING for the others), and every program is built with SLC_VPL_WINDOWED, reading
// record i from window i >> s. The records stay where they are, so a method's lists, sums and images do
// not depend on the windows. Limit: SLC_MAX_VPL_WINDOWS windows per kind (on llvmpipe 2^23 sites, more
// than kMaxVplSites); ensure() throws, naming the sizes, beyond it or where the driver lacks the bindings. The glossy buffers exist only when glossy VPLs are
// generated (the diffuse ones are bound there otherwise).
//
// Reads: the passes that only read the compacted records (shading, bounds, proxies) fetch them as
// SLC_VPL_TEXELS_PER_RECORD RGBA32UI texels of a buffer texture on the same buffer (SLC_UNIT_*_VPLS,
// programs built with SLC_VPL_TEXELS) whenever a kind's buffer fits the driver's largest buffer texture
// (GL_MAX_TEXTURE_BUFFER_SIZE: 2^27 texels = 2^25 records on llvmpipe), windows or not; otherwise from the
// storage blocks. The bits read are the same either way (TiledGLTest: ...StorageReads...).
#pragma once

#include <glkit/gl.h>
#include <slc/shared.h>
#include <slc/slc.h>

#include <string>
#include <vector>

namespace slc::detail {

// The most storage blocks any windowed program uses in one stage: `clustered`'s shading, with every window of
// both kinds' compacted VPLs, its class ranges and counters and its 3 cluster blocks (counts, offsets,
// lists). SlcGLTest.EveryModuleProgramLinksWithVplWindows... checks it against every program of the
// catalogue; a driver with fewer per stage gets no windows.
constexpr int kBusiestProgramOtherBlocks = 2 + 3;
constexpr int kMaxWindowedProgramBlocks =
    int(shared::SLC_KIND_COUNT) * shared::SLC_MAX_VPL_WINDOWS + kBusiestProgramOtherBlocks;
static_assert(kMaxWindowedProgramBlocks <= 16,
              "within the 16 storage blocks per stage of llvmpipe and NVIDIA's drivers");

class VplBuffers {
public:
    // (Re)allocates for resolved settings. Returns true when the slot layout (sites, vplSeed, K, K_g) changed,
    // so VPLs made before are meaningless.
    bool ensure(const Settings& settings, bool glossyGenerated, glm::ivec2 frameSize, const std::string& label);
    // The slot sites of a VPL seed that ensure() saw change alone (the same sites and K): the CPU shuffle
    // and its upload, which the generator runs inside its timed pass.
    void refreshSlotSites();
    // Binds every buffer at its SLC_BINDING_* (counters: a placeholder buffer when there are none).
    void bind() const;
    // Class ranges with zero live counts, before a range pass rebuilds them.
    void resetClassRanges();
    void clearCounters() { mCounters.clearToZero(); }
    // Zero live masks (the first half of the range words) before the generator sets them.
    void clearLiveMasks();

    // debug::setVplWindowSites: records per window instead of the block's (0 = the block's).
    void setWindowSitesOverride(std::uint32_t sites) { mWindowSitesOverride = sites; }
    // Whether the VPL buffers are bound in windows (programs need SLC_VPL_WINDOWED), and log2 of the
    // records per window (SlcFrameUniforms::vplWindowShift).
    bool windowed() const { return mWindows > 1; }
    std::uint32_t windows() const { return mWindows; }
    std::uint32_t windowShift() const { return mWindowShift; }
    // Whether readers fetch the records as buffer texels (programs need SLC_VPL_TEXELS).
    bool texelReads() const { return mTexelReads; }
    // debug::setVplTexelReads: false reads the storage blocks even where the records fit a buffer texture.
    void setTexelReadsAllowed(bool allowed) { mTexelReadsAllowed = allowed; }

    int sites() const { return mSites; }
    bool glossyGenerated() const { return mGlossyGenerated; }
    // The most slots any class has of any kind: ceil(sites / K_g²) (a glossy group's, K_g ≤ K).
    std::uint32_t maxClassSlots() const;
    // Words of one bit per slot of the largest class: ceil(maxClassSlots / 32) (SlcFrameUniforms::classWords).
    std::uint32_t classWords() const { return (maxClassSlots() + 31u) / 32u; }
    // The most slots a class has of one kind (SLC_KIND_*).
    std::uint32_t maxSlots(std::uint32_t kind) const;
    // Each class's slots of one kind (SLC_KIND_*): a glossy class's are its glossy group's.
    const std::vector<ClassSlots>& slots(std::uint32_t kind) const { return mSlots[kind]; }
    int interleave() const { return mInterleave; }
    int glossyInterleave() const { return mGlossyInterleave; }

    std::vector<shared::SlcClassRange> downloadClassRanges() const;
    // One kind's compacted records (the whole buffer, live or not).
    std::vector<shared::SlcPackedVpl> downloadVpls(std::uint32_t kind) const;
    bool hasCounters() const { return mCounters.size() > 0; }
    std::vector<std::uint32_t> downloadCounters() const;
    // The live VPLs of both kinds as the public Vpl records (class by class, in buffer order), decoded
    // with ξ of `seed` (Settings::seed of the frame that drew the ranges).
    std::vector<Vpl> downloadLiveVpls(std::uint32_t seed) const;

private:
    // Window size and count for mSites (throws beyond SLC_MAX_VPL_WINDOWS or the driver's bindings); the
    // driver's limits are queried again only when the sites or the override change.
    void chooseWindows();

    int mSites = -1, mInterleave = -1, mGlossyInterleave = -1;
    std::uint32_t mWindowSitesOverride = 0, mWindowShift = 0, mWindows = 1;
    // What the windows were last chosen for: they change only with these (a failed choice is retried).
    struct {
        int sites = -1;
        std::uint32_t override = 0;
    } mWindowsChosenFor;
    std::uint32_t mVplSeed = 0;
    bool mSlotSitesStale = false;  // mVplSeed's shuffle is not uploaded yet (refreshSlotSites)
    bool mGlossyGenerated = false;
    std::vector<ClassSlots> mSlots[2];  // by SLC_KIND_*, per class
    std::vector<shared::SlcClassRange> mClassRangeTemplate;
    gl::Buffer mSlotSites, mClassRanges, mRangeWords, mCounters;
    gl::Buffer mRawVpls[2], mVpls[2];  // by SLC_KIND_*
    gl::BufferTexture mVplTexels[2];   // views of mVpls, by SLC_KIND_*
    bool mTexelReadsAllowed = true, mTexelReads = false;
    std::size_t mMaxTexels = 0;  // GL_MAX_TEXTURE_BUFFER_SIZE, queried once
};

// The per-pixel counters (VplBuffers::downloadCounters) averaged over the pixels with geometry into
// out.glossy and out.diffuse; sets out.countersValid.
void averagePixelCounters(const std::vector<std::uint32_t>& values, FrameStats& out);

}  // namespace slc::detail
