// The paper's false-positive view: brightness = positive glossy VPLs per pixel, hue = false discovery rate
// (false positives / positives, blue 0 → red 1), with a legend strip along the bottom.
#pragma once

#include <cstdint>
#include <vector>

namespace engine {

struct HeatmapImage {
    int width = 0, height = 0;            // height includes the legend
    std::vector<unsigned char> rgba;      // top row first
    unsigned maxPositives = 0;            // the count at full brightness
};

// counters: the module's per-pixel counters (5 per pixel, bottom row first), for a width × height frame.
HeatmapImage makeHeatmap(const std::vector<std::uint32_t>& counters, int width, int height);

}  // namespace engine
