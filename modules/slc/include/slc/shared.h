// C++ view of the shared GLSL: glsl/common/slc_shared.glsl (the ABI, the shared layouts, the BRDF, the
// bounds, the estimator) and each method's own layouts (glsl/slc/tiled, clustered, raster), the same sources
// compiled as C++ inside namespace slc::shared. See those files for the definitions; this wrapper only
// supplies what GLSL has built in, and checks every layout against its std430 / std140 form.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace slc::shared {
using namespace glm;
using uint = glm::uint;

#define SLC_FN inline
#define precise
#include "common/slc_shared.glsl"
#include "slc/tiled/slc_tiled_layout.glsl"
#include "slc/clustered/slc_clustered_layout.glsl"
#include "slc/raster/slc_raster_layout.glsl"
#undef precise
#undef SLC_FN

// The fixed storage bindings: 0 .. SLC_BINDING_VPL_WINDOWS − 1, each once (binding 5 is the method's own,
// with tiled's and clustered's names for it), so that the windows after them collide with none.
constexpr int kFixedStorageBindings[] = {
    SLC_BINDING_DIFFUSE_VPLS,     SLC_BINDING_CLASS_RANGES, SLC_BINDING_SLOT_SITES,     SLC_BINDING_COUNTERS,
    SLC_BINDING_RAW_DIFFUSE_VPLS, SLC_BINDING_METHOD_OWN,   SLC_BINDING_CLUSTER_COUNTS, SLC_BINDING_CLUSTER_OFFSETS,
    SLC_BINDING_CLUSTER_LISTS,    SLC_BINDING_COARSE_MASKS, SLC_BINDING_TILE_EXTENTS,   SLC_BINDING_GLOSSY_VPLS,
    SLC_BINDING_RAW_GLOSSY_VPLS,  SLC_BINDING_CULL_BOUNDS,  SLC_BINDING_RANGE_WORDS};
constexpr bool slcBindingsAreZeroToCount() {
    constexpr int n = int(sizeof(kFixedStorageBindings) / sizeof(kFixedStorageBindings[0]));
    for (int b = 0; b < n; ++b) {
        int uses = 0;
        for (int i = 0; i < n; ++i) uses += kFixedStorageBindings[i] == b ? 1 : 0;
        if (uses != 1) return false;
    }
    return n == SLC_BINDING_VPL_WINDOWS;
}
static_assert(slcBindingsAreZeroToCount(),
              "the fixed storage bindings are 0 .. SLC_BINDING_VPL_WINDOWS - 1, each once");
static_assert(SLC_BINDING_TILE_LISTS == SLC_BINDING_METHOD_OWN && SLC_BINDING_CLUSTER_ENTRIES == SLC_BINDING_METHOD_OWN,
              "tiled's lists and clustered's entries are the method's own binding");

static_assert(sizeof(SlcPackedVpl) == 64, "SlcPackedVpl must match its std430 layout");
static_assert(sizeof(SlcPackedVpl) == SLC_VPL_TEXELS_PER_RECORD * sizeof(glm::uvec4),
              "SlcPackedVpl must be SLC_VPL_TEXELS_PER_RECORD RGBA32UI texels");
static_assert(sizeof(SlcCullBound) == 96, "SlcCullBound must match its std430 layout");
static_assert(sizeof(SlcCullBound) == SLC_CULL_BOUND_TEXELS * sizeof(glm::vec4) &&
                  offsetof(SlcCullBound, axisB) == 16 && offsetof(SlcCullBound, slopes) == 32 &&
                  offsetof(SlcCullBound, depths) == 48 && offsetof(SlcCullBound, position) == 64 &&
                  offsetof(SlcCullBound, normal) == 80,
              "slcLoadCullBound* read SlcCullBound's members as texels 0..5 in declaration order");
static_assert(SLC_PIXEL_GROUP == 8, "slcZOrderInGroup interleaves 3 bits per axis");
static_assert(sizeof(SlcClassRange) == 28, "SlcClassRange must match its std430 layout");
// SlcFrameUniforms is a std140 block: every member at its std140 offset, the size a multiple of 16.
static_assert(offsetof(SlcFrameUniforms, lightPosition) == 192, "std140: vec4 after three mat4");
static_assert(offsetof(SlcFrameUniforms, size) == 240, "std140: ivec2 on an 8-byte boundary");
static_assert(offsetof(SlcFrameUniforms, clusterHalfCell) == 264, "std140: vec2 on an 8-byte boundary");
static_assert(offsetof(SlcFrameUniforms, interleave) == 272, "std140: scalars follow the vec2 pairs");
static_assert(offsetof(SlcFrameUniforms, shadeGlossy) == 332, "std140: scalars are packed");
static_assert(offsetof(SlcFrameUniforms, viewProj) == 368, "std140: a mat4 on a 16-byte boundary");
static_assert(sizeof(SlcFrameUniforms) == 544, "std140 rounds the block up to 16 bytes");
}  // namespace slc::shared
