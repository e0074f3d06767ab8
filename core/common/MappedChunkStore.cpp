#include "core/common/MappedChunkStore.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace qnav {

namespace {

std::runtime_error failure(const std::filesystem::path& directory, const char* what) {
    return std::runtime_error(directory.string() + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

std::size_t MappedChunkStore::pageBytes() {
    static const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    return page;
}

MappedChunkStore::MappedChunkStore(const std::filesystem::path& directory,
                                   std::size_t capacityBytes)
    : capacityBytes_(capacityBytes) {
    // O_TMPFILE: a file with no name at all; where the file system has none, a named one
    // unlinked at once.
    fd_ = ::open(directory.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd_ < 0) {
        std::string name = (directory / "qnav-steps-XXXXXX").string();
        fd_ = ::mkostemp(name.data(), O_CLOEXEC);
        if (fd_ < 0)
            throw failure(directory, "cannot make the step store's file");
        ::unlink(name.c_str());
    }
    // Address space only: no memory, no swap, no file space until extend() maps the file in.
    void* range = ::mmap(nullptr, capacityBytes_, PROT_NONE,
                         MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (range == MAP_FAILED) {
        ::close(fd_);
        throw failure(directory, "cannot reserve the step store's address range");
    }
    base_ = static_cast<char*>(range);
}

MappedChunkStore::~MappedChunkStore() {
    ::munmap(base_, capacityBytes_);
    ::close(fd_);
}

void* MappedChunkStore::extend(std::size_t bytes) {
    if (bytes == 0 || bytes % pageBytes() != 0 || usedBytes_ + bytes > capacityBytes_)
        return nullptr;
    const auto offset = static_cast<off_t>(usedBytes_);
    // Allocate the blocks now: a full disk is a nullptr here, not a SIGBUS on a later write.
    if (::posix_fallocate(fd_, offset, static_cast<off_t>(bytes)) != 0)
        return nullptr;
    void* at = ::mmap(base_ + usedBytes_, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_FIXED,
                      fd_, offset);
    if (at == MAP_FAILED)
        return nullptr;
    usedBytes_ += bytes;
    return at;
}

void MappedChunkStore::evict(const void* begin, std::size_t bytes) {
    const auto* from = static_cast<const char*>(begin);
    if (from < base_ || from + bytes > base_ + usedBytes_)
        return;
    // A shared file mapping keeps its data in the file: the pages only leave this process.
    ::madvise(const_cast<char*>(from), bytes, MADV_DONTNEED);
}

void MappedChunkStore::reset() {
    if (usedBytes_ == 0)
        return;
    // Back to reserved address space, and the file's blocks given back.
    ::mmap(base_, usedBytes_, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_FIXED,
           -1, 0);
    if (::ftruncate(fd_, 0) != 0) {
        // The blocks stay allocated until the store goes; the memory is reset all the same.
    }
    usedBytes_ = 0;
}

}  // namespace qnav
