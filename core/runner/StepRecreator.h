#pragma once
// Makes a run's step records again from its journal, for a history that let them go: a run of
// hours at full speed fills any store, so the history lets its oldest chunks of steps go
// (ChunkedLog::setRefill) and asks for them here when the timeline, a chart or an export reads
// them. The run's checkpoint before the first step asked for is restored and its inputs replayed
// (RunJournal), which the deterministic simulation does bit for bit; the replay is kept and goes
// on from where it is when the next chunk asked for lies ahead, and it keeps the last steps it
// made, so that walking a long run forwards or stepping back a little costs one replay.

#include "core/runner/StepRecord.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

namespace qnav {

class Simulation;

class StepRecreator {
  public:
    /// Re-creates steps of `source`, which must outlive this object (it may go on running).
    explicit StepRecreator(const Simulation& source);
    ~StepRecreator();
    StepRecreator(const StepRecreator&) = delete;
    StepRecreator& operator=(const StepRecreator&) = delete;

    /// Fills `records` with the source history's steps from index `first` on, as they were
    /// made. Throws std::logic_error when the journal does not lead there (it always does for a
    /// run's own journal: a defect otherwise).
    void fill(std::size_t first, std::span<StepRecord> records);
    /// Forgets the replay (the source's run started over).
    void clear();
    /// Steps kept from the replay behind where it is (about 3.7 MB of 56-byte records).
    static constexpr std::size_t kKeptSteps = std::size_t{1} << 16;
    /// Replays made from a checkpoint so far (for tests: walking on costs none).
    std::size_t restores() const { return restores_; }

  private:
    const Simulation& source_;
    std::unique_ptr<Simulation> replay_;
    std::uint64_t generation_ = 0;  ///< the source history's when the replay was made
    std::size_t restores_ = 0;
};

}  // namespace qnav
