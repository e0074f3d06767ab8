#pragma once
// Memory for the old chunks of a long log that the process need not keep resident: the GUI's run
// records 56 bytes a step, so an hour at full speed would hold gigabytes; yet scrubbing back, a
// zoomed chart, steps.csv and the figures must still read any step exactly. The chunks live in
// a temporary file mapped into the process (MAP_SHARED), made in a given directory and unlinked
// at once, so it vanishes with the process, a crash included. Chunks that fall out of the
// resident window are evicted (madvise MADV_DONTNEED): they leave the process's resident memory,
// their contents stay in the file (the kernel's page cache, then the disk) and come back, page by
// page, when read. Addresses never change: the store reserves its whole address range up front
// (nothing resident or on disk until used) and maps the file into it as it grows.
//
// Written by hand on POSIX mmap: no Debian library offers a file-backed arena with stable
// addresses and eviction (Boost.Interprocess maps files but neither grows in place nor evicts).

#include <cstddef>
#include <filesystem>

namespace qnav {

class MappedChunkStore {
  public:
    /// 64 GiB of address space: over a billion 56-byte steps.
    static constexpr std::size_t kDefaultCapacityBytes = std::size_t{64} << 30;

    /// A store whose file is made in `directory` and unlinked at once. Throws std::runtime_error
    /// naming the directory when the file cannot be made or the address range reserved.
    explicit MappedChunkStore(const std::filesystem::path& directory,
                              std::size_t capacityBytes = kDefaultCapacityBytes);
    ~MappedChunkStore();
    MappedChunkStore(const MappedChunkStore&) = delete;
    MappedChunkStore& operator=(const MappedChunkStore&) = delete;

    /// `bytes` more memory at the end of the store (a multiple of pageBytes()), zero-filled;
    /// nullptr when the capacity or the disk is exhausted (the caller then uses the heap).
    void* extend(std::size_t bytes);
    /// Lets [begin, begin + bytes) of this store leave the resident memory; reading it later
    /// brings it back unchanged.
    void evict(const void* begin, std::size_t bytes);
    /// Empties the store (its memory may not be read again).
    void reset();

    static std::size_t pageBytes();

  private:
    int fd_ = -1;
    char* base_ = nullptr;
    std::size_t capacityBytes_ = 0;
    std::size_t usedBytes_ = 0;
};

}  // namespace qnav
