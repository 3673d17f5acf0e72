// VPL generation and the range pass: RSM → VPLs with random ranges, once per frame (or kept while
// Settings::freezeVpls holds). No pass has a work-group barrier.
//
//   RSM (4 host textures, SLC_UNIT_RSM0..) ─► slc_vpl_generate.comp ─► rawVpls[kind] (slot order, packed;
//        one invocation per slot                  │                     live ones only) and live masks
//                                                 ▼
//   classRanges (live counts) ◄─ slc_vpl_offsets.comp: per (class, kind), each mask word's offset
//                                                 ▼
//   vpls[kind] ◄─ slc_vpl_range.comp: per slot, a live VPL to its class's front (stable), with r from its
//                 decoded values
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
