// The unbiasedness check the GL tests share: the mean of `nocull` over 64 seeds against a reference image.
#pragma once

#include <slc/slc.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <vector>

namespace slctest {

// The mean of `nocull` over 64 seeds against `reference`, for one output (E, or L_s with glossy
// receivers): the MSE of the mean falls like 1/N, and 8×8-pixel block averages agree within 4 standard
// errors. `frame` renders one frame with the settings given and reads the output back.
inline void expectConvergence(const std::vector<glm::vec4>& reference, const slc::Settings& base, glm::ivec2 size,
                              const std::function<std::vector<glm::vec4>(const slc::Settings&)>& frame,
                              const char* what) {
    SCOPED_TRACE(what);
    constexpr int kSeeds = 64;
    const std::size_t pixels = reference.size();
    std::vector<std::vector<glm::vec4>> images;
    for (int seed = 0; seed < kSeeds; ++seed) {
        slc::Settings s = base;
        s.method = slc::Method::NoCull;
        s.seed = std::uint32_t(seed * 7919 + 1);
        images.push_back(frame(s));
    }
    for (const auto& image : images)
        for (const glm::vec4& v : image) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));

    // MSE of the running mean against the reference, at N = 4 … 64; least-squares slope in log-log.
    std::vector<double> logN, logMse;
    for (int n = 4; n <= kSeeds; n *= 2) {
        double mse = 0.0;
        for (std::size_t i = 0; i < pixels; ++i)
            for (int c = 0; c < 3; ++c) {
                double mean = 0.0;
                for (int k = 0; k < n; ++k) mean += images[std::size_t(k)][i][c];
                mean /= n;
                const double e = mean - reference[i][c];
                mse += e * e;
            }
        mse /= double(pixels * 3);
        logN.push_back(std::log(double(n)));
        logMse.push_back(std::log(mse));
        std::printf("%s, N = %2d: MSE of the mean %.6g\n", what, n, mse);
    }
    const double mx = std::accumulate(logN.begin(), logN.end(), 0.0) / double(logN.size());
    const double my = std::accumulate(logMse.begin(), logMse.end(), 0.0) / double(logMse.size());
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < logN.size(); ++i) {
        sxy += (logN[i] - mx) * (logMse[i] - my);
        sxx += (logN[i] - mx) * (logN[i] - mx);
    }
    const double slope = sxy / sxx;
    std::printf("%s: log-log slope of the MSE %.3f\n", what, slope);
    EXPECT_NEAR(slope, -1.0, 0.25);

    // 8×8 blocks: seed mean of the block average within 4 standard errors of the reference block average.
    const int bw = size.x / 8, bh = size.y / 8;
    int blocks = 0, outside = 0;
    for (int by = 0; by < bh; ++by)
        for (int bx = 0; bx < bw; ++bx)
            for (int c = 0; c < 3; ++c) {
                auto blockAverage = [&](const std::vector<glm::vec4>& image) {
                    double sum = 0.0;
                    for (int y = 0; y < 8; ++y)
                        for (int x = 0; x < 8; ++x) sum += image[std::size_t((by * 8 + y) * size.x + bx * 8 + x)][c];
                    return sum / 64.0;
                };
                const double ref = blockAverage(reference);
                std::vector<double> samples;
                for (const auto& image : images) samples.push_back(blockAverage(image));
                const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / kSeeds;
                double var = 0.0;
                for (double v : samples) var += (v - mean) * (v - mean);
                const double sd = std::sqrt(var / (kSeeds - 1));
                ++blocks;
                if (sd == 0.0) {
                    // No spread: every VPL passed with p = 1, so the estimate is the exact sum.
                    EXPECT_NEAR(mean, ref, 1e-5 * std::abs(ref) + 1e-30) << "block " << bx << "," << by;
                } else if (std::abs(mean - ref) > 4.0 * sd / std::sqrt(double(kSeeds))) {
                    ++outside;
                }
            }
    std::printf("%s: %d of %d block-channels outside 4 standard errors\n", what, outside, blocks);
    EXPECT_LE(outside, blocks / 100);
}

}  // namespace slctest
