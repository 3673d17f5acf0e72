#pragma once
#include "options.h"

namespace slcrender {
// Renders as the options say; returns the process exit code (0 ok, 1 runtime error). Prints errors to stderr.
int run(const Options& options);
// Parses argv and runs; exit code 2 on a usage error.
int main(int argc, char** argv);
}  // namespace slcrender
