// C++ view of glsl/engine/engine_shared.glsl: the engine's shader constants, in namespace engine::shared.
#pragma once

namespace engine::shared {
#include "engine/engine_shared.glsl"
}  // namespace engine::shared
