#include "io/atomic_file.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

namespace engine {

namespace {
[[noreturn]] void fail(const std::string& path, const std::string& step, int error) {
    throw std::runtime_error("cannot write '" + path + "': " + step + ": " + std::strerror(error));
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& bytes) {
    // Same folder, unique per process and call: "<name>.tmp-<pid>-<n>".
    static unsigned counter = 0;
    const std::string temporary = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) fail(path, "creating '" + temporary + "'", errno);
    auto abandon = [&](const char* step) {
        const int error = errno;
        ::close(fd);
        ::unlink(temporary.c_str());
        fail(path, step, error);
    };
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = EIO;
            abandon("writing");
        }
        done += std::size_t(n);
    }
    if (::fsync(fd) != 0) abandon("flushing to disk");
    if (::close(fd) != 0) {
        const int error = errno;
        ::unlink(temporary.c_str());
        fail(path, "closing", error);
    }
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temporary.c_str());
        fail(path, "renaming the finished file into place", error);
    }
}

void reportFileSizeLimitAsAnError() { std::signal(SIGXFSZ, SIG_IGN); }

}  // namespace engine
