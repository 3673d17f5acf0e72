// slc_render's command line: a stable public contract (flags are extended, never renamed).
#pragma once

#include "gl/context.h"

#include <slc/slc.h>
#include <slc/timer.h>

#include <glm/glm.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace slcrender {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Options {
    std::string scene = "room";
    glm::ivec2 size{960, 540};
    engine::Backend backend = engine::Backend::Auto;
    std::string outExr, outPng, outStats, outGbuffer, outIndirect, outDumpVpls, outHeatmap;
    int frames = 1;
    slc::TimingClock timing = slc::TimingClock::Auto;
    float exposure = 1.0f;
    bool deltaGiven = false;
    int rsmSize = 512, shadowSize = 2048;
    slc::Settings slc;
    bool help = false;
};

// Throws UsageError with a one-line reason for an unknown flag, a missing value or a bad value.
Options parseOptions(const std::vector<std::string>& args);
std::string usage();

// The δ used when --delta is not given: 2π·ε/E with ε = 1/256 and E the exposure.
float defaultDelta(float exposure);

}  // namespace slcrender
