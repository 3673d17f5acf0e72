#pragma once
#include "options.h"

namespace slcrender {
// Renders as the options say; returns the process exit code (0 ok, 1 runtime error). Prints errors to stderr.
int run(const Options& options);
// The frame's shadow rays (VisibilityStats::raysPerPixel, with counters, over `size` pixels) a second of
// `ms`: the stats' rays_per_second over trace_ms (slc_bench's visibility curve reports the same); 0 when
// `ms` is not positive.
double raysPerSecond(const slc::VisibilityStats& v, glm::ivec2 size, double ms);
// Parses argv and runs; exit code 2 on a usage error.
int main(int argc, char** argv);
}  // namespace slcrender
