// All-or-nothing file output: a file either appears complete under its name or not at all.
//
// The bytes go to a temporary file in the same folder (so the rename cannot cross file systems), every
// write is checked, the file is flushed to disk (fsync) and closed, and only then renamed over the target.
// Any failure (a full disk, EFBIG under `ulimit -f`, a missing folder, no permission) removes the
// temporary and throws std::runtime_error naming the target and the system's reason.
#pragma once

#include <string>

namespace engine {

void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace engine
