// slc_bench --visibility-curve: what shadow rays cost against how far their image is from the visible truth
// (docs/visibility.md; scripts/bench.sh writes report/VISIBILITY.md from it).
//
//   truth   per scene: the mean of --truth-sets `exact` frames (filter off, VPL seeds 1000, 1001, ...), the
//           image every VPL's shadow ray traced gives in the mean, cached on disk (--cache)
//   modes   `off`, `rays` at each τ of --thresholds (Settings::visibilityRayThreshold, in units of δ) and
//           `exact`, each at the scene's default settings (the filter on): for VPL sets 0 .. --vpl-sets − 1
//           (--vpl-seed i --seed i) one frame, and with --accumulated-frames N > 0 an accumulation of N
//           frames (Settings::temporal = Accumulate)
//
// One JSON object per line in --results, kind `visibility`: scene, size, mode, ray_threshold (rays only),
// rays_per_pixel and nodes_per_ray (one frame with counters), rays_per_second, frame_ms (the median over
// the sets of the whole frame, engine passes included, each a new VPL set), mad (Σ|x − t| / Σ t of the
// indirect image, the mean over the sets, with mad_sd), mad_accumulated (after N frames) and the truth's
// size. Compare a mode's mad with exact's: the error the rays add; frame_ms with off's: what they cost.
#pragma once

#include "gl/context.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace slcbench {

struct VisibilityOptions {
    std::vector<std::string> scenes{"room"};
    glm::ivec2 size{160, 90};
    std::vector<float> thresholds{0.5f, 1.0f, 2.0f, 4.0f, 8.0f};  // τ / δ of the `rays` rows
    int vplSets = 4;
    int accumulatedFrames = 16;  // 0: no accumulated rows
    int truthSets = 64;
    std::string results;  // JSON lines (required)
    std::string cache;    // truths; empty: beside --results
    std::string commit = "unknown";
    engine::Backend backend = engine::Backend::Auto;
};

// Returns the process exit status (1 on a runtime error).
int runVisibilityStudy(const VisibilityOptions& options);

}  // namespace slcbench
