// slc_bench --temporal: temporal accumulation against the converged truth, over frames (docs/temporal.md).
//
//   truth      per (scene, size, camera, light): the mean of --truth-sets `reference` frames of --truth-sites
//              sites each (K = 1, filter off, point glossy VPLs, VPL seeds 1000, 1001, ...), cached on disk
//              (--cache); a single
//              frame of many sites is no truth (131,072 sites stay about 4 % off on `room`)
//   static     for VPL sets 0 .. --vpl-sets − 1 (--vpl-seed i --seed i): the frame without accumulation, and
//              an accumulation read after each frame count of --study-frames (1, 4, 16, 64)
//   paths      20 frames, still to frame 16, then the light (`light`) or the camera (`camera`) moves 1 cm a
//              frame (+x); each frame without and with accumulation, its change from the frame before
//              (mean |I_f − I_(f−1)| over mean I_(f−1)) and its error against the truth at its own position
//
// Errors of the indirect image ((ρ/π)·E, as slc_render --indirect): `mad` = Σ|x − t| / Σ t and relMSE (the
// sweep's, sweep.h). One JSON object per line in --results: kind `temporal_static` (scene, size, mode,
// frames, mad, relmse and the mean over the sets with their spread) or `temporal_path` (path, mode, frame,
// change, mad, relmse). scripts/bench_report.py plots them beside the time-against-error panels.
#pragma once

#include "gl/context.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace slcbench {

struct TemporalOptions {
    std::vector<std::string> scenes{"room"};
    glm::ivec2 size{160, 90};
    std::vector<int> frames{1, 4, 16, 64};  // accumulated frame counts read back (static views)
    int vplSets = 4;
    int truthSets = 32, truthSites = 32768;
    int stillFrames = 17, movingFrames = 3;  // paths: frames 0..16 still, then 3 moving frames
    float step = 0.01f;                      // metres per moving frame
    std::string results;                     // JSON lines (required)
    std::string cache;                       // truths; empty: beside --results
    std::string commit = "unknown";
    engine::Backend backend = engine::Backend::Auto;
};

// Returns the process exit status (1 on a runtime error).
int runTemporalStudy(const TemporalOptions& options);

}  // namespace slcbench
