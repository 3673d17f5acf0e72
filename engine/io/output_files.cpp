#include "io/output_files.h"

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace engine {

namespace {

// Symlinks followed before the path counts as a loop, as the kernel's own limit (ELOOP) has it.
constexpr int kMaxSymlinkHops = 40;
// Serial numbers tried for one temporary before giving up: a collision needs a stale file of this pid.
constexpr unsigned kTemporaryAttempts = 64;

[[noreturn]] void fail(const std::string& path, const std::string& step, int error, const std::string& after = "") {
    throw std::runtime_error("cannot write '" + path + "': " + step + ": " + std::strerror(error) + after);
}
[[noreturn]] void refuse(const std::string& path, const std::string& why) {
    throw std::runtime_error("cannot write '" + path + "': " + why);
}

std::string folderOf(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}
std::string nameOf(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The path with every symlink followed, also a dangling one (whose target is then created); the folder
// part made absolute and canonical.
std::string resolve(const std::string& path) {
    std::string current = path;
    for (int hop = 0;; ++hop) {
        struct stat st;
        if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) break;
        if (hop == kMaxSymlinkHops) fail(path, "following its symlinks", ELOOP);
        std::string target(std::size_t(st.st_size > 0 ? st.st_size : PATH_MAX) + 1, '\0');
        const ssize_t n = ::readlink(current.c_str(), target.data(), target.size());
        if (n < 0) fail(path, "reading the symlink '" + current + "'", errno);
        target.resize(std::size_t(n));
        current = (!target.empty() && target[0] == '/') ? target : folderOf(current) + "/" + target;
    }
    const std::string name = nameOf(current);
    if (name.empty() || name == "." || name == "..") refuse(path, "it names a folder, not a file");
    const std::string folder = folderOf(current);
    std::unique_ptr<char, decltype(&std::free)> real(::realpath(folder.c_str(), nullptr), &std::free);
    if (!real) fail(path, "its folder '" + folder + "'", errno);
    struct stat st;
    if (::stat(real.get(), &st) != 0 || !S_ISDIR(st.st_mode)) refuse(path, "'" + folder + "' is not a folder");
    const std::string base = real.get();
    return (base == "/" ? "" : base) + "/" + name;
}

bool writeAll(int fd, const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = EIO;
            return false;
        }
        done += std::size_t(n);
    }
    return true;
}

std::string quotedList(const std::vector<std::string>& paths) {
    std::string list;
    for (const std::string& p : paths) list += (list.empty() ? "'" : ", '") + p + "'";
    return list.empty() ? "none" : list;
}

}  // namespace

OutputTarget planOutput(const std::string& path) {
    if (path.empty()) refuse(path, "the path is empty");
    OutputTarget target;
    target.path = path;
    target.resolved = resolve(path);
    const std::string folder = folderOf(target.resolved);
    const bool folderWritable = ::access(folder.c_str(), W_OK | X_OK) == 0;
    struct stat st;
    if (::lstat(target.resolved.c_str(), &st) != 0) {
        if (errno != ENOENT) fail(path, "examining '" + target.resolved + "'", errno);
        if (!folderWritable) fail(path, "its folder '" + folder + "'", EACCES);
        return target;
    }
    const auto inPlace = [&](const std::string& why) {
        if (::access(target.resolved.c_str(), W_OK) != 0) fail(path, "opening " + why, errno);
        target.write = OutputWrite::InPlace;
        target.why = why;
        return target;
    };
    if (S_ISDIR(st.st_mode)) refuse(path, "it is a folder");
    if (S_ISSOCK(st.st_mode)) refuse(path, "it is a socket");
    if (S_ISCHR(st.st_mode)) return inPlace("a character device");
    if (S_ISBLK(st.st_mode)) return inPlace("a block device");
    if (S_ISFIFO(st.st_mode)) return inPlace("a FIFO");
    if (!S_ISREG(st.st_mode)) refuse(path, "it is not a regular file, a device or a FIFO");
    if (st.st_nlink > 1) return inPlace("a file with " + std::to_string(st.st_nlink) + " hard links");
    if (!folderWritable) return inPlace("a file in a folder that is not writable");
    return target;
}

std::string temporaryPath(const std::string& resolved, unsigned serial, long nameMax) {
    const std::string suffix = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(serial);
    std::string name = nameOf(resolved);
    const std::size_t limit = nameMax > 0 ? std::size_t(nameMax) : std::size_t(NAME_MAX);
    if (name.size() + suffix.size() > limit) name.resize(limit > suffix.size() ? limit - suffix.size() : 0);
    return folderOf(resolved) + "/" + name + suffix;
}

std::size_t OutputSet::plan(const std::string& path) {
    OutputTarget target = planOutput(path);
    // A device or a FIFO may take several outputs (--stats and --png both to a null device); a file may not.
    struct stat st;
    const bool deviceOrFifo = ::stat(target.resolved.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
    for (const OutputTarget& other : mTargets)
        if (other.resolved == target.resolved && !deviceOrFifo)
            refuse(path, "'" + other.path + "' is the same file: two outputs would overwrite each other");
    mTargets.push_back(std::move(target));
    mBytes.emplace_back();
    return mTargets.size() - 1;
}

void OutputSet::set(std::size_t index, std::string bytes) { mBytes.at(index) = std::move(bytes); }

void OutputSet::commit() {
    struct Temporary {
        std::size_t index;
        std::string path;
    };
    std::vector<Temporary> temporaries;
    auto removeTemporaries = [&](std::size_t from) {
        for (std::size_t i = from; i < temporaries.size(); ++i) ::unlink(temporaries[i].path.c_str());
    };
    // 1. Every temporary, complete and on disk. Nothing the user had is touched yet.
    for (std::size_t i = 0; i < mTargets.size(); ++i) {
        const OutputTarget& t = mTargets[i];
        if (!mBytes[i] || t.write != OutputWrite::Replace) continue;
        const long nameMax = ::pathconf(folderOf(t.resolved).c_str(), _PC_NAME_MAX);
        std::string temporary;
        int fd = -1;
        for (unsigned attempt = 0; attempt < kTemporaryAttempts && fd < 0; ++attempt) {
            temporary = temporaryPath(t.resolved, unsigned(i) * kTemporaryAttempts + attempt, nameMax);
            fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (fd < 0 && errno != EEXIST) break;
        }
        if (fd < 0) {
            const int error = errno;
            removeTemporaries(0);
            fail(t.path, "creating '" + temporary + "'", error, "; nothing was replaced");
        }
        temporaries.push_back({i, temporary});
        auto abandon = [&](const char* step) {
            const int error = errno;
            ::close(fd);
            removeTemporaries(0);
            fail(t.path, step, error, "; nothing was replaced");
        };
        // An existing file keeps its mode and, where the process may give it, its owner.
        struct stat old;
        if (::stat(t.resolved.c_str(), &old) == 0) {
            if (::fchmod(fd, old.st_mode & 07777) != 0) abandon("keeping the file's mode");
            if (::fchown(fd, old.st_uid, old.st_gid) != 0) (void)::fchown(fd, uid_t(-1), old.st_gid);
        }
        if (!writeAll(fd, *mBytes[i])) abandon("writing");
        if (::fsync(fd) != 0) abandon("flushing to disk");
        if (::close(fd) != 0) {
            const int error = errno;
            removeTemporaries(0);
            fail(t.path, "closing", error, "; nothing was replaced");
        }
    }
    // 2. The renames, 3. the in-place writes: from here a failure names what was already replaced.
    std::vector<std::string> replaced;
    for (std::size_t k = 0; k < temporaries.size(); ++k) {
        const OutputTarget& t = mTargets[temporaries[k].index];
        if (::rename(temporaries[k].path.c_str(), t.resolved.c_str()) != 0) {
            const int error = errno;
            removeTemporaries(k);
            fail(t.path, "renaming the finished file into place", error, "; already replaced: " + quotedList(replaced));
        }
        replaced.push_back(t.path);
    }
    for (std::size_t i = 0; i < mTargets.size(); ++i) {
        const OutputTarget& t = mTargets[i];
        if (!mBytes[i] || t.write != OutputWrite::InPlace) continue;
        struct stat st;
        const bool regular = ::stat(t.resolved.c_str(), &st) == 0 && S_ISREG(st.st_mode);
        const int fd = ::open(t.resolved.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY | (regular ? O_TRUNC : 0));
        if (fd < 0) fail(t.path, "opening " + t.why, errno, "; already written: " + quotedList(replaced));
        if (!writeAll(fd, *mBytes[i]) || (regular && ::fsync(fd) != 0)) {
            const int error = errno;
            ::close(fd);
            fail(t.path, "writing " + t.why + " in place", error, "; already written: " + quotedList(replaced));
        }
        if (::close(fd) != 0) fail(t.path, "closing", errno, "; already written: " + quotedList(replaced));
        replaced.push_back(t.path);
    }
    mTargets.clear();
    mBytes.clear();
}

void writeOutputFile(const std::string& path, const std::string& bytes) {
    OutputSet set;
    set.set(set.plan(path), bytes);
    set.commit();
}

void reportFileSizeLimitAsAnError() { std::signal(SIGXFSZ, SIG_IGN); }

}  // namespace engine
