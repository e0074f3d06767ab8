#pragma once
// The journal of a sweep (journal.csv in its output folder): one line per finished unit,
// appended as it finishes, so that a sweep stopped in any way (Ctrl+C, kill -9, a full disk) loses
// at most the runs in flight. A line carries a checksum of itself, so a line half written when
// the process died, or damaged since, is told apart and its unit run again:
//
//   unit,seed,escaped:steps:collisions:backward_moves;...per episode...,checksum
//   17,3,1:242:3:13,9c1f0e5a2b7d4c33
//
// Lines may come in any order (threads finish in any order); a unit found twice keeps its first
// good line (both are the same run).

#include "core/experiments/Sweep.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace qnav {

/// The journal line of `result`, with its newline.
std::string sweepJournalLine(const SweepUnitResult& result);
/// The result a journal line (without its newline) holds, or nothing when the line is damaged.
std::optional<SweepUnitResult> parseSweepJournalLine(std::string_view line);

/// Every good line of the journal at `path` (none when there is no file), by unit. Lines of
/// units outside [0, unitCount) are ignored; a line without its newline (the last one, when the
/// process died while writing it) is damaged.
std::map<std::size_t, SweepUnitResult> readSweepJournal(const std::filesystem::path& path,
                                                        std::size_t unitCount);

/// Appends lines to a journal; each line goes to the file in one write, and the file is flushed
/// to the disk every so often and when closed. Not thread-safe: one writer.
class SweepJournalWriter {
  public:
    /// Opens (creating if needed) `path` for appending. Throws std::runtime_error naming it.
    explicit SweepJournalWriter(const std::filesystem::path& path);
    ~SweepJournalWriter();
    SweepJournalWriter(const SweepJournalWriter&) = delete;
    SweepJournalWriter& operator=(const SweepJournalWriter&) = delete;

    /// Appends the result's line. Throws std::runtime_error when the write fails (a full disk):
    /// the lines before it are whole, and a resume redoes the rest.
    void append(const SweepUnitResult& result);
    /// Flushes the lines written so far to the disk (fsync).
    void sync();

  private:
    std::filesystem::path path_;
    int fd_ = -1;
    std::size_t unsynced_ = 0;
};

}  // namespace qnav
