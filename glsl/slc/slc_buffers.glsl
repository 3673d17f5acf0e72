// Storage blocks shared by the module's passes (layouts and binding numbers in common/slc_shared.glsl).
#ifndef SLC_BUFFERS_GLSL
#define SLC_BUFFERS_GLSL
#include "slc/slc_frame.glsl"
layout(std430, binding = SLC_BINDING_VPLS) buffer SlcVplBlock { SlcVpl vpls[]; };
layout(std430, binding = SLC_BINDING_CLASS_RANGES) buffer SlcClassRangeBlock { SlcClassRange classRanges[]; };
layout(std430, binding = SLC_BINDING_SLOT_SITES) readonly buffer SlcSlotSiteBlock { uint slotSites[]; };
layout(std430, binding = SLC_BINDING_COUNTERS) buffer SlcCounterBlock { uint counters[]; };
layout(std430, binding = SLC_BINDING_RAW_VPLS) buffer SlcRawVplBlock { SlcVpl rawVpls[]; };
layout(std430, binding = SLC_BINDING_TILE_LISTS) buffer SlcTileListBlock { uint tileLists[]; };
layout(std430, binding = SLC_BINDING_COARSE_MASKS) buffer SlcCoarseMaskBlock { uint coarseMasks[]; };
layout(std430, binding = SLC_BINDING_TILE_DEPTHS) buffer SlcTileDepthBlock { uint tileDepths[]; };
#endif
