#pragma once
// Everything a run has done: a compact record per step and a record per episode. Owned by the
// Simulation; readers (CSV writer, GUI charts and timeline) take a const reference and walk it
// with a QTableCursor, which rebuilds the Q-table after each step.

#include "core/common/ChunkedLog.h"
#include "core/common/Geometry.h"
#include "core/runner/StepRecord.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace qnav {

struct EpisodeRecord {
    int episode = 1;            ///< 1-based
    std::size_t firstStep = 0;  ///< index into History::steps()
    std::size_t stepCount = 0;
    bool escaped = false;
    bool finished = false;  ///< escaped or truncated
    int collisions = 0;
    int backwardMoves = 0;
    std::vector<double> initialQ;  ///< the Q-table (row-major) when the episode began
    Pose2 finalPose;               ///< pose after its last step
};

class History {
  public:
    const ChunkedLog<StepRecord>& steps() const { return steps_; }
    const std::vector<EpisodeRecord>& episodes() const { return episodes_; }
    std::size_t size() const { return steps_.size(); }

    void clear();
    /// Changes on every clear(), so that a reader following the history knows to start again.
    std::uint64_t generation() const { return generation_; }
    void beginEpisode(int episode, const std::vector<double>& initialQ);
    void append(const StepRecord& step);
    EpisodeRecord& currentEpisode() { return episodes_.back(); }
    /// Drops the last episode if it has no step (an episode restarted before its first step).
    void discardEmptyEpisode();
    /// Puts back a recorded episode and its steps as they were (reading a saved session): its
    /// firstStep and stepCount become those of `steps` appended here.
    void restoreEpisode(EpisodeRecord episode, std::span<const StepRecord> steps);

    /// Puts `other`'s episodes and their steps after these, as they were (a run re-created in
    /// pieces: core/formats/SavedRun.cpp).
    void appendEpisodesOf(const History& other);

    /// Frees the step records before `index` that a reader has streamed out (whole chunks only,
    /// never the latest; see ChunkedLog::releaseBefore): `qnav-cli run` writes steps.csv as it
    /// goes and keeps only the episodes' records, so its memory stays flat however long it runs.
    /// The released steps may not be read again; size() and every index stay as they were.
    void releaseStepsBefore(std::size_t index) { steps_.releaseBefore(index); }
    /// The first step still held (0 unless some were released).
    std::size_t firstHeldStep() const { return steps_.firstHeld(); }

    /// Keeps at most about `residentBytes` of step records in resident memory from now on: the
    /// older ones go into `store` (a file mapped into memory) and are read back from there when
    /// asked for, exactly (ChunkedLog::useStore). The GUI's bounded memory.
    void keepStepsResidentWithin(std::unique_ptr<MappedChunkStore> store,
                                 std::size_t residentBytes) {
        steps_.useStore(std::move(store),
                        residentBytes / (ChunkedLog<StepRecord>::kChunkSize * sizeof(StepRecord)));
    }
    /// Sends the old steps out of resident memory again after a reader walked them.
    void evictOldSteps() { steps_.evictOldChunks(); }

    /// Bytes held, for the memory budget.
    std::size_t memoryBytes() const;

    /// Index of the episode holding step `index`.
    std::size_t episodeOfStep(std::size_t index) const;

  private:
    ChunkedLog<StepRecord> steps_;
    std::vector<EpisodeRecord> episodes_;
    std::uint64_t generation_ = 0;
};

}  // namespace qnav
