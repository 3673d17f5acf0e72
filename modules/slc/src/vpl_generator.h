// VPL generation and the range pass: RSM → VPLs with random ranges, once per frame (or kept while
// Settings::freezeVpls holds).
//
//   RSM (4 host textures, SLC_UNIT_RSM0..) ─► slc_vpl_generate.comp ─► rawVpls[kind] (slot order, packed,
//                                                                          │          live ones marked)
//   classRanges (live counts reset) ◄─ slc_vpl_range.comp ◄────────────────┘  one group per (class, kind):
//   vpls[kind] (live VPLs compacted per class, with r)                        stable compaction, ξ, r
//
// Reads everything from the frame block (siteCount, siteGrid, vplSeed, classCount, glossyGenerated, light,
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
