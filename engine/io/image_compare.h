// Comparisons of RGBA float read-backs (alpha ignored), shared by the tests and the benchmark.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace engine {

// The largest per-pixel difference over pixels and RGB channels, relative to the reference's value there.
// A floor of 1e-6 of the reference's peak keeps pixels whose value is ~0 from dividing by nothing; 0 for
// identical images.
inline double largestRelativeDifference(const std::vector<glm::vec4>& image, const std::vector<glm::vec4>& reference) {
    float peak = 0.0f;
    for (const glm::vec4& v : reference) peak = std::max({peak, v.x, v.y, v.z});
    double worst = 0.0;
    for (std::size_t i = 0; i < image.size(); ++i)
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(double(image[i][c]) - reference[i][c]) /
                                        std::max(double(std::abs(reference[i][c])), 1e-6 * peak));
    return worst;
}

}  // namespace engine
