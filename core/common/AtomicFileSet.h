#pragma once
// Writes a group of output files so that they appear whole or not at all: each is written to a
// hidden temporary beside its destination, flushed to the disk (fsync, as QSaveFile does, so that
// a crash right after the rename cannot leave an empty file in place), and renamed into place only
// when every file of the set has been written. On any failure (or destruction before commit) the
// temporaries are removed and nothing at the destinations changes.
//
// Like QSaveFile, and beyond it: a destination that is a symbolic link is written through to the
// file it names (the link stays a link); a file replaced keeps its permission bits (a 600 file
// stays 600); the directory is flushed after the renames; and temporaries a killed process left
// beside a destination (".NAME.tmp-PID-N" of a process that is gone) are removed on the next save.
// A destination that is read-only (chmod 444: a rename would replace it all the same), a folder
// or a device is refused before anything is written, and every failure says what happened and
// what to do in one line ("the disk is full; nothing was written ...").

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace qnav {

/// A destination refused before anything was written (read-only, a folder, a device): the
/// caller named the wrong file, which a command line reports as bad input.
struct DestinationRefused : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class AtomicFileSet {
  public:
    AtomicFileSet() = default;
    AtomicFileSet(const AtomicFileSet&) = delete;
    AtomicFileSet& operator=(const AtomicFileSet&) = delete;
    ~AtomicFileSet();

    /// Stages `contents` for `destination`. Throws std::runtime_error naming the file on failure.
    void stage(const std::filesystem::path& destination, const std::string& contents);
    /// Stages what `write` streams for `destination`, never holding the whole file in memory
    /// (steps.csv of a long run). Throws std::runtime_error naming the file on failure.
    void stage(const std::filesystem::path& destination,
               const std::function<void(std::ostream&)>& write);

    /// Renames every staged file into place. Throws std::runtime_error naming the file on
    /// failure (files already renamed stay; the rest are removed).
    void commit();

  private:
    /// Numbers the temporaries of every set of this process, so that two sets never share one.
    static std::string nextTemporarySuffix();
    struct Staged {
        std::filesystem::path temporary;
        std::filesystem::path destination;
    };
    std::vector<Staged> staged_;
};

/// Convenience: writes one file atomically.
void writeFileAtomically(const std::filesystem::path& destination, const std::string& contents);

}  // namespace qnav
