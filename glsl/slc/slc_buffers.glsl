// Storage blocks shared by the module's passes (layouts and binding numbers in common/slc_shared.glsl).
#ifndef SLC_BUFFERS_GLSL
#define SLC_BUFFERS_GLSL
#include "slc/slc_frame.glsl"
// Each kind's VPLs in a buffer of its own, so that a storage block holds 2^21 sites of one kind.
layout(std430, binding = SLC_BINDING_DIFFUSE_VPLS) buffer SlcDiffuseVplBlock { SlcPackedVpl diffuseVpls[]; };
layout(std430, binding = SLC_BINDING_GLOSSY_VPLS) buffer SlcGlossyVplBlock { SlcPackedVpl glossyVpls[]; };
layout(std430, binding = SLC_BINDING_CLASS_RANGES) buffer SlcClassRangeBlock { SlcClassRange classRanges[]; };
layout(std430, binding = SLC_BINDING_SLOT_SITES) readonly buffer SlcSlotSiteBlock { uint slotSites[]; };
layout(std430, binding = SLC_BINDING_COUNTERS) buffer SlcCounterBlock { uint counters[]; };
layout(std430, binding = SLC_BINDING_RAW_DIFFUSE_VPLS) buffer SlcRawDiffuseVplBlock { SlcPackedVpl rawDiffuseVpls[]; };
layout(std430, binding = SLC_BINDING_RAW_GLOSSY_VPLS) buffer SlcRawGlossyVplBlock { SlcPackedVpl rawGlossyVpls[]; };
layout(std430, binding = SLC_BINDING_TILE_LISTS) buffer SlcTileListBlock { uint tileLists[]; };
layout(std430, binding = SLC_BINDING_COARSE_MASKS) buffer SlcCoarseMaskBlock { uint coarseMasks[]; };
layout(std430, binding = SLC_BINDING_TILE_DEPTHS) buffer SlcTileDepthBlock { uint tileDepths[]; };
layout(std430, binding = SLC_BINDING_CULL_BOUNDS) buffer SlcCullBoundBlock { SlcCullBound cullBounds[]; };
layout(std430, binding = SLC_BINDING_RANGE_WORDS) buffer SlcRangeWordBlock { uint rangeWords[]; };

// The stored record of VPL i of a kind (an index into that kind's buffer), and the VPL it decodes to.
SlcPackedVpl slcLoadPackedVpl(uint kind, uint i) {
    if (kind == SLC_KIND_GLOSSY) return glossyVpls[i];
    return diffuseVpls[i];
}
SlcVpl slcLoadVpl(uint kind, uint i) { return slcUnpackVplOfKind(slcLoadPackedVpl(kind, i), slcFrame.seed, kind); }

// The parts of cullBounds[i] a test reads, loaded as the tests go: on llvmpipe every loaded word costs
// (a gather per lane), and most (VPL, region) pairs stop at the boxes.
void slcLoadCullBoundBoxes(uint i, inout SlcCullBound cb) {
    cb.slopes = cullBounds[i].slopes;
    cb.depths = cullBounds[i].depths;
}
void slcLoadCullBoundVpl(uint i, inout SlcCullBound cb) {
    cb.position = cullBounds[i].position;
    cb.normal = cullBounds[i].normal;
}
void slcLoadCullBoundShape(uint i, inout SlcCullBound cb) {
    cb.centreA = cullBounds[i].centreA;
    cb.axisB = cullBounds[i].axisB;
}
#endif
