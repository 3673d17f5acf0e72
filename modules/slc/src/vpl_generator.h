// VPL generation and the range pass: RSM → VPLs with random ranges and bounds, once per frame (or kept
// while Settings::freezeVpls holds).
//
//   RSM (4 host textures, SLC_UNIT_RSM0..) ─► slc_vpl_generate.comp ─► rawVpls (slot order, dead ones marked)
//                                                                          │
//   classRanges (live counts reset) ◄─ slc_vpl_range.comp ◄────────────────┘  one group per (class, kind):
//   vpls (live VPLs compacted per class, ξ, range, bound)                     stable compaction, ξ, r, bound
//
// Reads everything from the frame block (siteCount, siteGrid, vplSeed, classCount, glossyBase, light,
// seed, delta). Lifecycle: stateless beyond its programs; run() needs VplBuffers::ensure() first.
#pragma once

#include "technique.h"

namespace slc::detail {

class VplGenerator {
public:
    static std::vector<ProgramDesc> programs();
    void run(FrameContext& frame);
};

}  // namespace slc::detail
