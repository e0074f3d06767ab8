#include "core/common/FileBytes.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace qnav {

namespace {

/// What errno `error` means for a user who named the file.
std::string openProblem(int error) {
    switch (error) {
        case ENOENT:
            return "no such file";
        case EACCES:
        case EPERM:
            return "permission denied: the file may not be read by you";
        case ENOTDIR:
            return "a folder on the way to it is no folder";
        default:
            return std::string("cannot open the file: ") + std::strerror(error);
    }
}

/// Closes the descriptor however the read ends.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0)
            ::close(fd);
    }
};

}  // namespace

Result<std::string> readFileBytes(const std::filesystem::path& path, std::size_t maxBytes) {
    // Opened without waiting (O_NONBLOCK): opening a pipe with no writer would otherwise hang.
    // What was opened is then asked what it is, so that nothing else can be put in its place
    // between a look and the read.
    const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (file.fd < 0)
        return errorAt("", openProblem(errno));
    struct stat info {};
    if (::fstat(file.fd, &info) != 0)
        return errorAt("", openProblem(errno));
    if (S_ISDIR(info.st_mode))
        return errorAt("", "is a folder, not a file");
    if (!S_ISREG(info.st_mode))
        return errorAt("", "is a device, a pipe or a socket, not a file; only files are read");
    std::string bytes;
    // Read in pieces: the whole limit is not allocated for a small file.
    constexpr std::size_t kPieceBytes = 1 << 16;
    while (bytes.size() <= maxBytes) {
        const std::size_t old = bytes.size();
        bytes.resize(old + std::min(kPieceBytes, maxBytes + 1 - old));
        const ssize_t got = ::read(file.fd, bytes.data() + old, bytes.size() - old);
        if (got < 0 && errno == EINTR) {
            bytes.resize(old);
            continue;
        }
        if (got < 0)
            return errorAt("", std::string("cannot read the file: ") + std::strerror(errno));
        bytes.resize(old + static_cast<std::size_t>(got));
        if (got == 0)
            break;
    }
    return bytes;
}

}  // namespace qnav
