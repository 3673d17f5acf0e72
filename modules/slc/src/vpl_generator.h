// VPL generation and the range pass: RSM → VPLs with random ranges, once per frame (or kept while
// Settings::freezeVpls holds). No pass has a work-group barrier.
//
//   RSM (4 host textures, SLC_UNIT_RSM0..) ─► slc_vpl_generate.comp ─► rawVpls[kind] (slot order, packed;
//        one invocation per slot                  │                     live ones only) and live masks
//                                                 ▼
//   classRanges (live counts) ◄─ slc_vpl_offsets.comp: per (class, kind), each mask word's offset
//                                                 ▼
//   classRanges[k].rangeScaleBits ◄─ slc_receiver_scale.comp (receiver-aware roulette only): S_k, the
//                 largest S(x) of class k's receivers, from the host's G-buffer (SLC_UNIT_GBUFFER0..)
//                                                 ▼
//   vpls[kind] ◄─ slc_vpl_range.comp: per slot, a live VPL to its class's front (stable), with r from its
//                 decoded values, for δ/S_k
//
// Reads everything from the frame block (siteCount, siteGrid, vplSeed, classCount, glossyGenerated, light,
// seed, delta). Lifecycle: stateless beyond its programs; generate() and assignRanges() need
// VplBuffers::ensure() first. generate() depends on the RSM and the light only; assignRanges() also on the
// receivers when the ranges are scaled by them (scalesRangesByReceivers), and then runs every frame.
#pragma once

#include "technique.h"

namespace slc::detail {

// Whether the frame's ranges are built for δ/S_k (the receiver-aware roulette: Settings::receiverRoulette
// with Settings::glossyReceivers), and so depend on the receivers as well as on the RSM.
inline bool scalesRangesByReceivers(const Settings& s) { return s.glossyReceivers && s.receiverRoulette; }

class VplGenerator {
public:
    static std::vector<ProgramDesc> programs();
    // The VPLs of the RSM's sites (raw, slot order) and their live masks.
    void generate(FrameContext& frame);
    // The range pass: class ranges reset, S_k where receivers scale the ranges, then each class's live VPLs
    // compacted with their random ranges.
    void assignRanges(FrameContext& frame);

private:
    // SiteSampling::Importance: the RSM's importance sums, RGBA32F, (max(W, H) + 1) × (H + 1) (slc_site_cdf.comp).
    gl::Texture mSiteCdf;
};

}  // namespace slc::detail
