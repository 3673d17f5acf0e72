// Summaries of per-frame times, shared by slc_render and slc_bench.
#pragma once

#include <algorithm>
#include <vector>

namespace engine {

// The median of the values (the mean of the middle two for an even count); 0 for none.
inline double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace engine
