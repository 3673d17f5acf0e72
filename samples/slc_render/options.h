// slc_render's command line: a stable public contract (flags are extended, never renamed).
#pragma once

#include "flags.h"
#include "gl/context.h"

#include <slc/slc.h>
#include <slc/slc.h>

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
    bool heatmapEvaluations = false;  // --heatmap-of evaluations
    int frames = 1;
    slc::TimingClock timing = slc::TimingClock::Auto;
    float exposure = 1.0f;
    bool deltaGiven = false;
    int rsmSize = 0, shadowSize = 2048;  // rsmSize 0: auto (engine::resolvedRsmSize)
    float roughnessScale = 1.0f;
    // --camera X,Y,Z,DX,DY,DZ[,YFOV_DEGREES]
    bool cameraGiven = false;
    glm::vec3 cameraPosition{0.0f}, cameraDirection{0.0f, 0.0f, -1.0f};
    float cameraYfovDegrees = 0.0f;  // 0 = keep the scene's
    // --light TYPE,X,Y,Z,DX,DY,DZ,R,G,B,INTENSITY
    bool lightGiven = false;
    std::string lightType;
    glm::vec3 lightPosition{0.0f}, lightDirection{0.0f, -1.0f, 0.0f}, lightColor{1.0f};
    float lightIntensity = 1.0f;
    bool allowOutsideAssets = false;  // --allow-outside-assets: glTF uris may leave the scene's folder
    slc::Settings slc;
    bool help = false;
};

// Throws UsageError with a one-line reason for an unknown flag, a missing value or a bad value.
Options parseOptions(const std::vector<std::string>& args);
std::string usage();

// The δ used when --delta is not given: 2π·ε/E with ε = 1/256 and E the exposure.
float defaultDelta(float exposure);

}  // namespace slcrender
