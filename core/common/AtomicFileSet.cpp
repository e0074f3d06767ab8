#include "core/common/AtomicFileSet.h"

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <streambuf>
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

/// What errno `error` means for a user whose file could not be written, and what to do.
std::string writeProblem(int error) {
    switch (error) {
        case ENOSPC:
        case EDQUOT:
            return "the disk is full; nothing was written (free some space, or save elsewhere)";
        case EROFS:
            return "the folder is on a read-only disk; nothing was written (save elsewhere)";
        case EACCES:
        case EPERM:
            return "you may not write in its folder; nothing was written (save elsewhere)";
        case ENOENT:
        case ENOTDIR:
            return "its folder does not exist; nothing was written";
        case EIO:
            return "the disk reported an error; nothing was written (check the disk)";
        default:
            return std::string("nothing was written: ") + std::strerror(error);
    }
}

/// An output stream on a file descriptor that keeps the errno of a failed write, so that a full
/// disk is reported as one (std::ofstream only says that something failed).
class DescriptorBuffer : public std::streambuf {
  public:
    explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
    int error() const { return error_; }

  protected:
    int_type overflow(int_type c) override {
        if (sync() != 0)
            return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override {
        for (const char* next = pbase(); next < pptr() && error_ == 0;) {
            const ssize_t written = ::write(fd_, next, static_cast<std::size_t>(pptr() - next));
            if (written < 0 && errno != EINTR)
                error_ = errno;
            else if (written > 0)
                next += written;
        }
        setp(buffer_, buffer_ + sizeof buffer_);
        return error_ == 0 ? 0 : -1;
    }

  private:
    int fd_;
    int error_ = 0;
    char buffer_[1 << 16];
};

/// True when the file at `destination` exists and its owner made it read-only: renaming onto it
/// would replace it all the same (a rename asks only the folder), so a save refuses, as QSaveFile
/// does. Root may write any file, so for root the file's own write bits decide.
bool protectedFromWriting(const fs::path& destination) {
    struct stat existing {};
    if (::stat(destination.c_str(), &existing) != 0 || !S_ISREG(existing.st_mode))
        return false;
    if (::geteuid() == 0)
        return (existing.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0;
    return ::access(destination.c_str(), W_OK) != 0;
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
    std::error_code kindError;
    const auto kind = fs::status(destination, kindError).type();
    if (kind == fs::file_type::directory)
        throw DestinationRefused(requested.string() + ": is a folder; choose a file name");
    if (kind != fs::file_type::not_found && kind != fs::file_type::regular &&
        kind != fs::file_type::none)
        throw DestinationRefused(requested.string() +
                                 ": is a device, a pipe or a socket, not a file; not written");
    if (protectedFromWriting(destination))
        throw DestinationRefused(requested.string() +
                                 ": is read-only, so it was not replaced (save under another "
                                 "name, or make it writable first)");
    {
        // O_TRUNC, not O_EXCL: a temporary of this name left by a process whose id was reused
        // is overwritten, as a stream opened with std::ios::trunc did.
        const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
        if (fd < 0)
            throw std::runtime_error(requested.string() + ": " + writeProblem(errno));
        DescriptorBuffer buffer(fd);
        int error = 0;
        try {
            std::ostream stream(&buffer);
            write(stream);
            stream.flush();
            error = buffer.error();
            if (error == 0 && !stream)
                error = EIO;
        } catch (...) {
            // What the writer threw (a run that failed) goes on; its half file does not stay.
            ::close(fd);
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw;
        }
        if (::close(fd) != 0 && error == 0)
            error = errno;
        if (error != 0)
            fail(writeProblem(error));
    }
    // The file replaced keeps its permission bits (a new file gets the umask's, as any file).
    struct stat existing {};
    if (::stat(destination.c_str(), &existing) == 0 &&
        ::chmod(temporary.c_str(), existing.st_mode & 07777) != 0)
        fail("cannot keep the permissions of the file replaced");
    if (!syncToDisk(temporary))
        fail(writeProblem(errno));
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
