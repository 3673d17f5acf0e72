// The heatmap's counts (CPU): brightness follows the chosen count (positives or evaluations), hue its false
// discovery rate; background stays black; the legend's maximum is the largest count shown.
#include "render/heatmap.h"

#include <slc/shared.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using slc::shared::slcCounterSlot;
constexpr std::uint32_t kGlossy = slc::shared::SLC_KIND_GLOSSY;

// Two pixels with geometry (left: 8 positives, 2 evaluations, 2 true positives; right: 8, 8, 1), one
// background pixel; a 3 × 1 frame.
std::vector<std::uint32_t> counters() {
    std::vector<std::uint32_t> c(3 * slc::shared::SLC_COUNTERS_PER_PIXEL, 0u);
    auto set = [&](int pixel, std::uint32_t positives, std::uint32_t evaluations, std::uint32_t truePositives) {
        std::uint32_t* p = &c[std::size_t(pixel) * slc::shared::SLC_COUNTERS_PER_PIXEL];
        p[slcCounterSlot(kGlossy, 0u)] = positives;
        p[slcCounterSlot(kGlossy, 1u)] = truePositives;
        p[slcCounterSlot(kGlossy, 2u)] = evaluations;
        p[slc::shared::SLC_COUNTER_GEOMETRY] = 1u;
    };
    set(0, 8, 2, 2);
    set(1, 8, 8, 1);
    return c;
}

int brightness(const engine::HeatmapImage& image, int x) {
    const unsigned char* p = &image.rgba[std::size_t(x) * 4];
    return std::max({int(p[0]), int(p[1]), int(p[2])});
}

TEST(HeatmapTest, BrightnessAndHueFollowTheChosenCount) {
    const engine::HeatmapImage positives = engine::makeHeatmap(counters(), 3, 1, engine::HeatmapCount::Positives);
    EXPECT_EQ(positives.maxPositives, 8u);
    EXPECT_EQ(brightness(positives, 0), brightness(positives, 1));  // both 8 positives
    EXPECT_EQ(brightness(positives, 2), 0);                         // background
    // FDR 6/8 (left) is yellow, 7/8 (right) orange: less green at the higher rate.
    EXPECT_LT(positives.rgba[4 + 1], positives.rgba[0 + 1]);

    const engine::HeatmapImage evaluations = engine::makeHeatmap(counters(), 3, 1, engine::HeatmapCount::Evaluations);
    EXPECT_EQ(evaluations.maxPositives, 8u);
    EXPECT_LT(brightness(evaluations, 0), brightness(evaluations, 1));  // 2 evaluations against 8
    // Left pixel: every evaluation a true positive (FDR 0): pure blue.
    EXPECT_EQ(evaluations.rgba[0], 0);
    EXPECT_GT(evaluations.rgba[2], 0);
    EXPECT_EQ(brightness(evaluations, 2), 0);
}

TEST(HeatmapTest, RaysShowTheTracedShareOfTheContributingVpls) {
    // Left: 2 rays of 8 contributing VPLs (6 diffuse + 2 glossy true positives); right: 4 rays of 4 (exact).
    std::vector<std::uint32_t> c(3 * slc::shared::SLC_COUNTERS_PER_PIXEL, 0u);
    auto set = [&](int pixel, std::uint32_t rays, std::uint32_t diffuse, std::uint32_t glossy) {
        std::uint32_t* p = &c[std::size_t(pixel) * slc::shared::SLC_COUNTERS_PER_PIXEL];
        p[slc::shared::SLC_COUNTER_RAYS] = rays;
        p[slcCounterSlot(slc::shared::SLC_KIND_DIFFUSE, 1u)] = diffuse;
        p[slcCounterSlot(kGlossy, 1u)] = glossy;
        p[slcCounterSlot(kGlossy, 0u)] = 100;  // positives: not what this view shows
        p[slc::shared::SLC_COUNTER_GEOMETRY] = 1u;
    };
    set(0, 2, 6, 2);
    set(1, 4, 2, 2);
    const engine::HeatmapImage rays = engine::makeHeatmap(c, 3, 1, engine::HeatmapCount::Rays);
    EXPECT_EQ(rays.maxPositives, 4u);
    EXPECT_LT(brightness(rays, 0), brightness(rays, 1));  // 2 rays against 4
    // Every contributing VPL traced (share 1): pure red; a quarter: cyan, no red.
    EXPECT_EQ(rays.rgba[4 + 0], 255);
    EXPECT_EQ(rays.rgba[4 + 2], 0);
    EXPECT_EQ(rays.rgba[0], 0);
    EXPECT_GT(rays.rgba[1], 0);
    EXPECT_EQ(brightness(rays, 2), 0);
}

}  // namespace
