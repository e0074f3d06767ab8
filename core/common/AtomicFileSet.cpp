#include "core/common/AtomicFileSet.h"

#include <atomic>
#include <cerrno>
#include <charconv>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace qnav {

AtomicFileSet::~AtomicFileSet() {
    std::error_code ignored;
    for (const auto& file : staged_)
        std::filesystem::remove(file.temporary, ignored);
}

namespace {

namespace fs = std::filesystem;

/// Most symbolic links followed from a destination to its file (Linux's own limit, ELOOP).
constexpr int kMaxLinksFollowed = 40;

/// Forces a file's (or a directory's) data to the disk; false on failure.
bool syncToDisk(const fs::path& path, int flags = O_RDONLY) {
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    if (fd < 0)
        return false;
    const bool synced = ::fsync(fd) == 0;
    return ::close(fd) == 0 && synced;
}

/// The file a save to `destination` must replace: `destination` itself, or, when it is a
/// symbolic link (or a chain of them), the path the last one names (which may not exist yet).
/// Renaming onto the link would replace the link by a regular file.
fs::path followLinks(fs::path destination) {
    for (int followed = 0; followed < kMaxLinksFollowed; ++followed) {
        std::error_code error;
        if (!fs::is_symlink(fs::symlink_status(destination, error)))
            return destination;
        const fs::path target = fs::read_symlink(destination, error);
        if (error)
            return destination;
        destination = target.is_absolute() ? target : destination.parent_path() / target;
    }
    throw std::runtime_error(destination.string() + ": too many levels of symbolic links");
}

/// The directory of `path` ("." for a bare file name).
fs::path directoryOf(const fs::path& path) {
    return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

/// The prefix of the temporaries of `destination`: ".NAME.tmp-".
std::string temporaryPrefix(const fs::path& destination) {
    return "." + destination.filename().string() + ".tmp-";
}

/// Removes the temporaries of `destination` that a process no longer running left behind (a
/// save killed between its write and its rename). Those of a running process may be its save in
/// progress and are left alone; so is anything not named exactly like a temporary.
void removeStaleTemporaries(const fs::path& destination) {
    const std::string prefix = temporaryPrefix(destination);
    std::error_code error;
    for (fs::directory_iterator it(directoryOf(destination), error), end; !error && it != end;
         it.increment(error)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0)
            continue;
        // ".NAME.tmp-PID-N"
        const char* first = name.data() + prefix.size();
        const char* last = name.data() + name.size();
        long pid = 0;
        const auto [afterPid, parsed] = std::from_chars(first, last, pid);
        if (parsed != std::errc() || pid <= 0 || afterPid == last || *afterPid != '-')
            continue;
        unsigned long number = 0;
        const auto [afterNumber, numberParsed] = std::from_chars(afterPid + 1, last, number);
        if (numberParsed != std::errc() || afterNumber != last)
            continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)
            continue;  // running (or not ours to signal): maybe saving right now
        std::error_code ignored;
        fs::remove(it->path(), ignored);
    }
}

}  // namespace

std::string AtomicFileSet::nextTemporarySuffix() {
    static std::atomic<unsigned long> counter{0};
    return std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

void AtomicFileSet::stage(const fs::path& destination, const std::string& contents) {
    stage(destination, [&contents](std::ostream& out) {
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    });
}

void AtomicFileSet::stage(const fs::path& requested,
                          const std::function<void(std::ostream&)>& write) {
    const fs::path destination = followLinks(requested);
    removeStaleTemporaries(destination);
    const fs::path temporary =
        directoryOf(destination) / (temporaryPrefix(destination) + nextTemporarySuffix());
    auto fail = [&](const std::string& what) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw std::runtime_error(requested.string() + ": " + what);
    };
    {
        std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
        if (!stream)
            throw std::runtime_error(requested.string() + ": cannot create file");
        write(stream);
        stream.flush();
        if (!stream)
            fail("write failed");
    }
    // The file replaced keeps its permission bits (a new file gets the umask's, as any file).
    struct stat existing {};
    if (::stat(destination.c_str(), &existing) == 0 &&
        ::chmod(temporary.c_str(), existing.st_mode & 07777) != 0)
        fail("cannot keep the permissions of the file replaced");
    if (!syncToDisk(temporary))
        fail("cannot flush the file to the disk");
    staged_.push_back({temporary, destination});
}

void AtomicFileSet::commit() {
    while (!staged_.empty()) {
        const Staged file = staged_.front();
        std::error_code error;
        std::filesystem::rename(file.temporary, file.destination, error);
        if (error)
            throw std::runtime_error(file.destination.string() +
                                     ": cannot rename into place: " + error.message());
        staged_.erase(staged_.begin());
        // The rename itself is made durable by flushing the directory; a failure there is not
        // reported (some file systems cannot flush a directory, and the file is in place).
        syncToDisk(directoryOf(file.destination), O_RDONLY | O_DIRECTORY);
    }
}

void writeFileAtomically(const std::filesystem::path& destination, const std::string& contents) {
    AtomicFileSet files;
    files.stage(destination, contents);
    files.commit();
}

}  // namespace qnav
