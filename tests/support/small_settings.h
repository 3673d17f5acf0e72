// Render settings sized for llvmpipe, for the engine's GL tests.
#pragma once

#include "render/renderer.h"

namespace slctest {

// Frame size, RSM and shadow-map resolutions, VPL sites; the rest default.
inline engine::RenderSettings smallSettings(glm::ivec2 size, int rsmSize, int shadowSize, int vplSites) {
    engine::RenderSettings settings;
    settings.size = size;
    settings.rsmSize = rsmSize;
    settings.shadowSize = shadowSize;
    settings.slc.vplSites = vplSites;
    return settings;
}

}  // namespace slctest
