// The paper's false-positive view: brightness = positive glossy VPLs per pixel, hue = false discovery rate
// (false positives / positives, blue 0 → red 1), with a legend strip along the bottom. Or the same of the
// evaluations (VPLs whose intensity was computed: what the per-pixel tests leave of the positives). Or,
// with visibility, the shadow rays a pixel: brightness = rays, hue = the share of its contributing VPLs
// (true positives of both kinds) it traced (blue 0 → red 1: `exact` traces every one, red).
#pragma once

#include <cstdint>
#include <vector>

namespace engine {

struct HeatmapImage {
    int width = 0, height = 0;        // height includes the legend
    std::vector<unsigned char> rgba;  // top row first
    unsigned maxPositives = 0;        // the count at full brightness
};

enum class HeatmapCount { Positives, Evaluations, Rays };

// counters: the module's per-pixel counters (SLC_COUNTERS_PER_PIXEL per pixel, bottom row first), for a
// width × height frame; maxPositives is then the largest count shown.
HeatmapImage makeHeatmap(const std::vector<std::uint32_t>& counters, int width, int height,
                         HeatmapCount count = HeatmapCount::Positives);

}  // namespace engine
