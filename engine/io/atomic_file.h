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

// A write past the file-size limit (`ulimit -f`, RLIMIT_FSIZE) sends SIGXFSZ, which kills the process before
// the write can fail: no message, exit 153, the temporary left behind. Programs that write files call this
// first: the write then fails with EFBIG, which writeFileAtomically reports and cleans up like any other.
void reportFileSizeLimitAsAnError();

}  // namespace engine
