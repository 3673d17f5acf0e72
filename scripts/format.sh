#!/usr/bin/env bash
# Formats the project's C++ with .clang-format (SortIncludes off: the shared headers are include-order
# dependent). GLSL is not formatted (the headers in glsl/common are GLSL and C++ at once), nor is vendored
# code (glad, in modules/glad and the CMake consumer test's hosts).
#   scripts/format.sh           rewrites the files in place
#   scripts/format.sh --check   lists the files that differ from the format and exits 1 if any does
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h' | grep -v -e '/glad/' -e '/KHR/')
if [ "${1:-}" = "--check" ]; then
  status=0
  for f in "${files[@]}"; do
    if ! clang-format --style=file "$f" | cmp -s - "$f"; then echo "format: $f"; status=1; fi
  done
  exit "$status"
fi
clang-format --style=file -i "${files[@]}"
