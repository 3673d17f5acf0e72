// slc_bench --sweep: run time against error over a product of configurations, in one process.
//
// Axes (each a comma-separated list; the product is swept, an axis a method ignores is not repeated for
// it: bound, tile size and cull mode only for the bounded methods (cull mode only for `tiled`), δ not for
// `reference`): scene (built-in names and .gltf / .glb paths), method, bound, δ, VPL sites, interleave K,
// tile size, filter, resolution, roughness scale, cull mode, distance clamp (Settings::minDistance).
//
// Lifecycle:
//   1. every configuration is validated (slc::validate) before a context exists: a bad axis value is a
//      usage error (exit 2);
//   2. per (scene, resolution, sites, roughness scale) one renderer, which keeps its buffers;
//   3. the targets, once each and untimed: `reference` at each swept K and at K = 1 per renderer, and the
//      converged image per (scene, resolution, roughness scale), cached on disk (--cache); K = 1 and the
//      converged image only where a configuration of the renderer gets every target (--errors on);
//   4. per configuration, untimed: one frame with counters, its images (saved as EXR under --out), its
//      unfiltered image, and --bias-seeds unfiltered frames with other roulette seeds;
//   5. --frames timed frames per configuration, interleaved (A B A B ...), each a whole frame with the
//      light invalidated (shadow, RSM, VPL generation, culling, shading, filter), as a moving light has it;
//      median, min and max of every pass;
//   6. one JSON object per configuration in --results (the schema: BENCHMARKS.md, "The results file").
//
// The errors, of E (the indirect irradiance the module writes) and of the final linear radiance:
//   (a)  the configuration's unfiltered image against `reference` at the same K, sites and seeds: the
//        noise the roulette adds (its own target: 0 for δ → 0);
//   (a′) the configuration's output (filtered when its filter is on) against `reference` at K = 1 with the
//        same sites: what the roulette, interleaving and the filter cost together;
//   (b)  the output against the converged image: `reference`, K = 1, --converged-sites sites on a
//        --converged-rsm-size² RSM at the configuration's resolution (closest to the true one-bounce);
//   (c)  the bias: the mean over --bias-seeds roulette seeds of the unfiltered image's mean difference to
//        (a)'s reference, with the standard error of that mean.
// --errors picks the targets: `on` all of them; `a` only (a) and the bias, whose target is a `reference` at
// the configuration's own K (N/K² VPLs per pixel: affordable at resolutions where the K = 1 reference and the
// converged image, N and --converged-sites per pixel, are not); `off` none (3. and 4. skipped: times and
// counters). --errors-up-to-sites N gives configurations with more sites none (the scaling axis beyond what a
// `reference` affords). Rows list their targets in error_targets and have err_* fields for those only.
// Metrics: RMSE, relMSE = mean (x − r)² / (r² + ε) with ε = (kRelMseEpsilonShare × mean r)² (scale-free:
// exposure and light power do not change it), both also with the worst kRobustShare of pixels excluded,
// and the share of the squared error those pixels hold. HDR-FLIP is added by scripts/bench_report.py from
// the saved EXRs.
#pragma once

#include "gl/context.h"
#include "render/renderer.h"

#include "slc/slc.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace slcbench {

// relMSE's ε as a share of the reference's mean value (ε = (share × mean)²).
constexpr double kRelMseEpsilonShare = 0.1;
// The robust metrics leave out this share of the pixels, those with the largest squared error: receivers
// next to a VPL (1/l² spikes) hold most of the squared error of a whole image.
constexpr double kRobustShare = 1e-4;

// Which errors a configuration gets (--errors on|a|off).
enum class ErrorTargets { All, AAndBias, None };

struct SweepOptions {
    std::vector<std::string> scenes{"room", "caustic"};
    std::vector<slc::Method> methods{slc::Method::Tiled, slc::Method::NoCull, slc::Method::Reference};
    std::vector<slc::Bound> bounds{slc::Bound::Ellipsoid};
    std::vector<float> deltas{0.0f};  // 0 = the module's default
    std::vector<int> sites{65536};
    std::vector<int> interleaves{8};
    std::vector<int> tiles{0};  // 0 = the module's default
    std::vector<bool> filters{true};
    std::vector<glm::ivec2> sizes{{480, 270}};
    std::vector<float> roughnessScales{1.0f};
    std::vector<bool> flatCulling{false};   // hierarchical
    std::vector<float> minDistances{0.0f};  // Settings::minDistance; 0 = off (the targets never clamp)
    int frames = 5;
    int biasSeeds = 8;
    int convergedSites = 1 << 17;
    int convergedRsmSize = 1024;
    std::string results;             // JSON lines (required)
    std::string out;                 // the EXRs and error maps; empty: beside --results
    std::string cache;               // converged images; empty: <out>/cache
    std::string commit = "unknown";  // recorded in every row (scripts/bench.sh passes git's)
    std::string tag = "sweep";       // prefixes ids and file names: sweeps can share --out
    ErrorTargets errors = ErrorTargets::All;
    int errorsUpToSites = 0;  // configurations with more sites get no errors; 0 = no limit
    engine::Backend backend = engine::Backend::Auto;
};

// Returns the process exit status: 2 for a configuration slc::validate refuses, 1 on a runtime error.
int runSweep(const SweepOptions& options);

// The errors of one image against one target (R G B images of the same size): the metrics above.
struct Errors {
    double rmse = 0, relMse = 0, rmseRobust = 0, relMseRobust = 0, worstShare = 0;
};
Errors compare(const engine::ImageF& image, const engine::ImageF& target);
// Σ|x − t| / Σ|t| over the pixels and channels (0 for a black target): the temporal and visibility studies'
// `mad`.
double meanAbsoluteError(const engine::ImageF& image, const engine::ImageF& target);

// Why a cached image cannot serve as a target of `size`: not readable, without R, G and B, of another
// size, or with a value that is not finite; empty when it can (its R G B in `out`). The caches of the sweep
// and of the temporal study render such a file again instead of trusting it.
std::string cachedImageProblem(const std::string& path, glm::ivec2 size, engine::ImageF& out);

}  // namespace slcbench
