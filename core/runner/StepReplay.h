#pragma once
// Any recorded step of a run, re-created whole: the decision as the "This step" panel writes it
// (probabilities, the update's numbers) and the sonar scan it was decided on, noise included. The
// history keeps only a compact record per step (core/runner/StepRecord.h); the rest is made again
// by restoring the run's checkpoint before the step and replaying its inputs (RunJournal), which
// the deterministic simulation does bit for bit. The steps from that checkpoint on are kept, so
// that stepping back and forth through them costs nothing after the first.

#include "core/runner/Simulation.h"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>

namespace qnav {

/// A step as it happened.
struct ReplayedStep {
    DecisionDetail detail;
    SonarScan scanBefore;           ///< the scan the decision was taken from (all eight units)
    int episode = 1;                ///< 1-based
    std::size_t stepInEpisode = 1;  ///< 1-based
    SimulationParams params;        ///< in effect at the step (the update's eta and beta)
};

class StepReplay {
  public:
    /// Re-creates steps of `source`, which must outlive this object (it may go on running).
    explicit StepReplay(const Simulation& source);
    ~StepReplay();

    /// Step `index` (0-based) of the source's history, or none when it has no such step or its
    /// journal does not replay (it was restored without the steps before its last checkpoint).
    std::optional<ReplayedStep> at(std::size_t index);
    /// Forgets what was re-created (call when the source's run starts over).
    void clear();

  private:
    const Simulation& source_;
    std::uint64_t generation_ = 0;        ///< the source history's when the steps were kept
    std::size_t checkpoint_ = 0;          ///< the checkpoint the kept steps start at
    std::unique_ptr<Simulation> replay_;  ///< restored at that checkpoint, gone on from there
    std::size_t firstIndex_ = 0;          ///< the source step index of steps_.front()
    std::deque<ReplayedStep> steps_;      ///< the last ones re-created (kKeptSteps at most)
    /// Steps kept (about 0.7 kB each): a very long episode is not kept whole.
    static constexpr std::size_t kKeptSteps = 8192;
};

}  // namespace qnav
