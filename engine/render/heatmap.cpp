#include "render/heatmap.h"

#include <slc/shared.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace engine {

namespace {

using slc::shared::slcCounterSlot;
constexpr std::size_t kCountersPerPixel = slc::shared::SLC_COUNTERS_PER_PIXEL;
const std::uint32_t kPositives = slcCounterSlot(slc::shared::SLC_KIND_GLOSSY, 0u);
const std::uint32_t kEvaluations = slcCounterSlot(slc::shared::SLC_KIND_GLOSSY, 2u);
const std::uint32_t kTruePositives = slcCounterSlot(slc::shared::SLC_KIND_GLOSSY, 1u);
const std::uint32_t kDiffuseTruePositives = slcCounterSlot(slc::shared::SLC_KIND_DIFFUSE, 1u);
constexpr int kLegendHeight = 28;

// Hue for a false discovery rate in [0, 1]: 240° (blue, no false positives) to 0° (red, all false).
void hueColor(float fdr, float value, unsigned char* out) {
    const float h = (1.0f - std::clamp(fdr, 0.0f, 1.0f)) * 4.0f;  // 0..4 over red, yellow, green, cyan, blue
    float r = 0, g = 0, b = 0;
    const float f = h - std::floor(h);
    switch (int(std::floor(h))) {
        case 0:
            r = 1;
            g = f;
            break;
        case 1:
            r = 1 - f;
            g = 1;
            break;
        case 2:
            g = 1;
            b = f;
            break;
        case 3:
            g = 1 - f;
            b = 1;
            break;
        default:
            b = 1;
            break;
    }
    out[0] = (unsigned char)std::lround(255 * r * value);
    out[1] = (unsigned char)std::lround(255 * g * value);
    out[2] = (unsigned char)std::lround(255 * b * value);
    out[3] = 255;
}

// A 3 × 5 pixel font for the legend's numbers.
const unsigned short kDigits[10] = {0x7b6f, 0x2492, 0x73e7, 0x73cf, 0x5bc9, 0x79cf, 0x79ef, 0x7249, 0x7bef, 0x7bcf};

void drawNumber(HeatmapImage& image, int x, int y, const std::string& text, int scale) {
    for (char c : text) {
        if (c >= '0' && c <= '9') {
            const unsigned short glyph = kDigits[c - '0'];
            for (int row = 0; row < 5; ++row)
                for (int col = 0; col < 3; ++col)
                    if (glyph & (1 << (14 - row * 3 - col)))
                        for (int dy = 0; dy < scale; ++dy)
                            for (int dx = 0; dx < scale; ++dx) {
                                const int px = x + col * scale + dx, py = y + row * scale + dy;
                                if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
                                unsigned char* p =
                                    &image.rgba[(std::size_t(py) * std::size_t(image.width) + std::size_t(px)) * 4];
                                p[0] = p[1] = p[2] = p[3] = 255;
                            }
        } else if (c == '.') {
            for (int dy = 0; dy < scale; ++dy)
                for (int dx = 0; dx < scale; ++dx) {
                    const int px = x + dx, py = y + 4 * scale + dy;
                    if (px >= 0 && py >= 0 && px < image.width && py < image.height) {
                        unsigned char* p =
                            &image.rgba[(std::size_t(py) * std::size_t(image.width) + std::size_t(px)) * 4];
                        p[0] = p[1] = p[2] = p[3] = 255;
                    }
                }
            x -= 2 * scale;
        }
        x += 4 * scale;
    }
}

}  // namespace

HeatmapImage makeHeatmap(const std::vector<std::uint32_t>& counters, int width, int height, HeatmapCount count) {
    const std::uint32_t shown = count == HeatmapCount::Evaluations ? kEvaluations
                                : count == HeatmapCount::Rays      ? std::uint32_t(slc::shared::SLC_COUNTER_RAYS)
                                                                   : kPositives;
    HeatmapImage image;
    image.width = width;
    image.height = height + kLegendHeight;
    image.rgba.assign(std::size_t(image.width) * std::size_t(image.height) * 4, 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.maxPositives =
                std::max(image.maxPositives, counters[std::size_t(y * width + x) * kCountersPerPixel + shown]);
    const float scale = image.maxPositives > 0 ? 1.0f / std::log1p(float(image.maxPositives)) : 0.0f;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::uint32_t* c = &counters[std::size_t((height - 1 - y) * width + x) * kCountersPerPixel];
            unsigned char* out = &image.rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
            out[3] = 255;
            const std::uint32_t n = c[shown];
            if (c[slc::shared::SLC_COUNTER_GEOMETRY] == 0 || n == 0) continue;  // background or none: black
            // Rays: the traced share of the contributing VPLs; else the false discovery rate.
            const std::uint32_t contributing = c[kTruePositives] + c[kDiffuseTruePositives];
            const float hue = count == HeatmapCount::Rays
                                  ? (contributing > 0 ? std::min(1.0f, float(n) / float(contributing)) : 1.0f)
                                  : float(n - std::min(c[kTruePositives], n)) / float(n);
            // Brightness on a log scale, so both a few and hundreds of VPLs stay readable.
            hueColor(hue, std::log1p(float(n)) * scale, out);
        }
    // Legend: left half = hue for FDR (or traced share) 0 … 1 at full brightness; right half = brightness for
    // 0 … the largest count (log scale) at hue 0.5; numbers at the ends.
    const int barTop = height + 2, barHeight = 12, half = width / 2;
    for (int y = barTop; y < barTop + barHeight && y < image.height; ++y)
        for (int x = 0; x < width; ++x) {
            unsigned char* out = &image.rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
            if (x < half - 4) hueColor(float(x) / float(std::max(half - 5, 1)), 1.0f, out);
            else if (x >= half + 4)
                hueColor(0.5f, float(x - half - 4) / float(std::max(width - half - 5, 1)), out);
        }
    const int textY = barTop + barHeight + 2;
    drawNumber(image, 0, textY, "0", 2);
    drawNumber(image, half - 12, textY, "1", 2);
    drawNumber(image, half + 4, textY, "0", 2);
    const std::string top = std::to_string(image.maxPositives);
    drawNumber(image, width - int(top.size()) * 8, textY, top, 2);
    return image;
}

}  // namespace engine
