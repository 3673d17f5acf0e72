// Output files that never destroy what a path names, written all or nothing where the file system allows it.
//
// A path is resolved first (symlinks followed to their final target, so a link stays a link and its target
// is what gets written). Then, by what it names:
//
//   nothing yet, or a regular file with one link    Replace: a temporary in the target's folder ("<name>.tmp-
//                                                   <pid>-<n>", the name shortened so the whole fits NAME_MAX),
//                                                   written, flushed (fsync), given the old file's mode and
//                                                   owner (owner where allowed), then renamed over the target:
//                                                   the file appears complete or not at all
//   a character device, a FIFO, a block device,     InPlace: opened without creating and written from start
//   a regular file with several links, a writable   once the whole content is ready (a regular file is
//   regular file in a folder that is not writable   truncated first): a device stays a device, hard links stay
//                                                   linked; not atomic (OutputTarget::why says so)
//   a folder, a socket, a missing folder            refused when planned, naming the path
//
// A set of outputs (OutputSet) is planned before any content exists (a caller plans before rendering), then
// committed in three steps: every temporary written, every rename, every in-place write. A failure in the
// first step removes the temporaries and leaves every old file as it was; a failure later names exactly the
// outputs already replaced. Errors throw std::runtime_error naming the path and the system's reason.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace engine {

enum class OutputWrite { Replace, InPlace };

struct OutputTarget {
    std::string path;      // as given: what messages name
    std::string resolved;  // the final target after symlinks: what is written
    OutputWrite write = OutputWrite::Replace;
    std::string why;  // for InPlace: what the path names, e.g. "a FIFO"
};

// Resolves `path` and decides how it is written, without writing; throws when it cannot be an output.
OutputTarget planOutput(const std::string& path);

// The name of the temporary for a Replace target: same folder, at most `nameMax` bytes, unique per process
// and `serial`.
std::string temporaryPath(const std::string& resolved, unsigned serial, long nameMax);

class OutputSet {
public:
    // Plans `path` (planOutput) now; its content comes with set(). Returns the output's index. Two outputs
    // that resolve to the same regular file are refused: one would silently overwrite the other.
    std::size_t plan(const std::string& path);
    void set(std::size_t index, std::string bytes);
    // Writes every output planned and set (an output planned but never set is skipped) and empties the set,
    // keeping nothing planned.
    void commit();
    const std::vector<OutputTarget>& targets() const { return mTargets; }

private:
    std::vector<OutputTarget> mTargets;
    std::vector<std::optional<std::string>> mBytes;  // by target; empty until set()
};

// One output on its own: planOutput, then the same commit.
void writeOutputFile(const std::string& path, const std::string& bytes);

// A write past the file-size limit (`ulimit -f`, RLIMIT_FSIZE) sends SIGXFSZ, which kills the process before
// the write can fail: no message, exit 153, the temporary left behind. Programs that write files call this
// first: the write then fails with EFBIG, which the commit reports and cleans up like any other.
void reportFileSizeLimitAsAnError();

}  // namespace engine
