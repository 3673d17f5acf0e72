// slc_render's command line: a stable public contract (flags are extended, never renamed).
#pragma once

#include "flags.h"
#include "gl/context.h"
#include "path.h"
#include "render/heatmap.h"
#include "render/renderer.h"

#include <slc/slc.h>

#include <optional>

#include <glm/glm.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace slcrender {

struct Options {
    std::string scene = "room";
    glm::ivec2 size{960, 540};
    engine::Backend backend = engine::Backend::Auto;
    std::string outExr, outPng, outStats, outGbuffer, outIndirect, outIndirectSpecular, outDumpVpls, outHeatmap;
    engine::HeatmapCount heatmapOf = engine::HeatmapCount::Positives;  // --heatmap-of
    int frames = 1;
    slc::TimingClock timing = slc::TimingClock::Auto;
    float exposure = 1.0f;
    bool deltaGiven = false;
    int rsmSize = 0, shadowSize = 2048;  // rsmSize 0: auto (engine::resolvedRsmSize)
    float roughnessScale = 1.0f;
    std::optional<CameraSpec> camera;  // --camera
    std::optional<LightSpec> light;    // --light
    // --path FILE.json: the frames (their count replaces --frames) and each frame's camera and light; the
    // image outputs are then frame patterns (path.h).
    std::optional<FramePath> path;
    bool allowOutsideAssets = false;  // --allow-outside-assets: glTF uris may leave the scene's folder
    slc::Settings slc = [] {
        slc::Settings s;
        s.visibility = engine::kSampleVisibility;  // the visible image by default
        return s;
    }();
    bool help = false;
};

// The outputs written once per frame with --path (each then a frame pattern), by flag: all but --stats.
std::vector<std::pair<const char*, const std::string*>> imageOutputs(const Options& o);

// Throws UsageError with a one-line reason for an unknown flag, a missing value or a bad value.
Options parseOptions(const std::vector<std::string>& args);
std::string usage();

// The δ used when --delta is not given: 2π·ε/E with ε = 1/256 and E the exposure.
float defaultDelta(float exposure);

}  // namespace slcrender
