// slc_bench --scaling: the module's frame time and culling counters against the VPL count.
//
// For each scene, every (sites, cull mode) configuration is visited once per repetition, in turn (A B A B),
// after one untimed visit each (JIT warm-up, and a frame with counters). A visit renders a whole frame
// with the light invalidated, so that the module generates its VPLs again: its time is every module pass
// of that frame (vpl_generation, cull_shade with its parts, filter), as a frame of a moving light has them.
// Per configuration: the medians (and module min / max) over the repetitions, positives, true positives
// and evaluations per pixel (both kinds), one JSON object per line in --results, and on stderr a table
// and the exponent p of the least-squares fit time ∝ sites^p per scene and cull mode.
#pragma once

#include "gl/context.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace slcbench {

struct ScalingOptions {
    std::vector<std::string> scenes{"room", "caustic"};
    std::vector<int> sites{4096, 16384, 65536, 262144, 1048576};
    std::vector<bool> flatCulling{false, true};  // hierarchical, flat
    glm::ivec2 size{960, 540};
    int interleave = 8;
    int frames = 5;
    std::string results;  // JSON lines; empty: stderr only
    engine::Backend backend = engine::Backend::Auto;
};

// Returns the process exit status (1 on a runtime error, reported on stderr).
int runScaling(const ScalingOptions& options);

}  // namespace slcbench
