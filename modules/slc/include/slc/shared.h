// C++ view of glsl/common/slc_shared.glsl: the same source, compiled as C++ inside namespace slc::shared.
// See that file for the definitions; this wrapper only supplies what GLSL has built in.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

namespace slc::shared {
using namespace glm;
using uint = glm::uint;

#define SLC_FN inline
#define precise
#include "common/slc_shared.glsl"
#undef precise
#undef SLC_FN

static_assert(sizeof(SlcVpl) == 128, "SlcVpl must match its std430 layout");
static_assert(sizeof(SlcClassRange) == 16, "SlcClassRange must match its std430 layout");
}  // namespace slc::shared
