#pragma once
// The one way to know the Q-table (or linear Q's weights) after any recorded step. The history
// keeps only what each step's update needs (StepRecord::update: Q(s, a) after it, or the step
// the trace and linear learners took), not the whole table, so the table after step k is rebuilt
// from the table its episode began with and the updates of the episode's steps up to k, by the
// run's rule (History::valueReplayRule): the trace learners' traces and linear Q's features are
// made again from the steps with the agent's own code. Readers
// that walk the history (steps.csv, the figures' CSV files, the run analysis, the GUI's charts and
// timeline) all walk it with this cursor:
//
//   for (QTableCursor cursor(history); cursor.advance();)
//       use(cursor.step(), cursor.table());
//
// The cursor only reads: the history must outlive it and may grow between advances (the GUI's
// charts follow a running simulation that way).

#include "core/learning/QTable.h"
#include "core/runner/History.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace qnav {

class QTableCursor {
  public:
    /// Before the first step: table() is the first episode's starting table (empty when the
    /// history has no episode).
    explicit QTableCursor(const History& history);

    /// Walks one more step; false (and nothing changes) when every recorded step is walked.
    bool advance();
    /// Walks forward to just after step `index` (0-based); from the start again if the cursor
    /// is past it. Clamped to the recorded steps.
    void seek(std::size_t index);

    const History& history() const { return *history_; }
    /// The history's generation when the cursor was made: if history().generation() differs,
    /// the history was cleared since and the cursor must not be advanced.
    std::uint64_t generation() const { return generation_; }
    /// Steps walked so far: the index of the next step to walk.
    std::size_t stepsWalked() const { return walked_; }
    /// The last step walked (needs stepsWalked() > 0).
    const StepRecord& step() const { return history_->steps()[walked_ - 1]; }
    /// The episode of the last step walked (of the first step before any).
    const EpisodeRecord& episode() const { return history_->episodes()[episode_]; }
    /// 0-based index of the last step walked within its episode.
    std::size_t stepInEpisode() const { return walked_ - 1 - episode().firstStep; }
    /// Q(s, a) of the last step walked before its update (its update on protection steps, which
    /// have no Q column).
    double qBefore() const { return qBefore_; }
    /// Q(s, a) of the last step walked after its update (as qBefore() on protection steps).
    double qAfter() const { return qAfter_; }
    /// The trace learners' traces after the last step walked.
    const EligibilityTraces& traces() const { return traces_; }
    /// The Q-table after the last step walked.
    const QTable& table() const { return table_; }

    /// The Q-table after step `index` of `history`.
    static QTable tableAfter(const History& history, std::size_t index);

  private:
    /// The last step's update applied to table_ by the run's rule.
    void applyUpdate(const StepRecord& step);

    const History* history_;
    std::uint64_t generation_ = 0;
    std::size_t walked_ = 0;
    std::size_t episode_ = 0;
    double qBefore_ = 0.0;
    double qAfter_ = 0.0;
    QTable table_{0};
    EligibilityTraces traces_;
    LinearFeatures features_;
    std::vector<double> phi_;
};

}  // namespace qnav
