#pragma once
// The plotted histories of a run, accumulated incrementally from the core History: every Q(s,a)
// over steps (Fig. 10/11), the action codes (Fig. 9), tau and reward, and per-episode outcomes
// (learning curve). Each series is a MinMaxDownsampler, so 10^6 steps cost the same to draw as
// 10^3.

#include "core/learning/ValueRows.h"
#include "core/runner/History.h"
#include "core/runner/QTableCursor.h"
#include "widgets/charts/EpisodeOutcomes.h"
#include "widgets/charts/MinMaxDownsampler.h"

#include <optional>
#include <vector>

namespace qnav {

class HistorySeries {
  public:
    explicit HistorySeries(std::size_t maxBuckets = 1024);

    /// Takes the steps added since the last call (restarting if the history was cleared).
    void consume(const History& history, int stateCount);
    /// Forgets the steps taken (the step window stays).
    void clear();

    /// Keeps only steps [first, last) (0-based) in the step-indexed series, at full resolution
    /// for that range: a chart zoomed into those steps. The next consume() reads only those
    /// steps, from the kept Q-table nearest before them (QTableCursor::seek): a zoom into a run
    /// of hours costs the steps shown, not the run. The whole run's series are put aside.
    void setStepWindow(std::size_t first, std::size_t last);
    /// Back to the whole run: the series put aside by the first setStepWindow come back and go
    /// on from where they were (nothing read again but the steps made since).
    void clearStepWindow();
    bool hasStepWindow() const { return windowed_; }
    std::size_t windowFirst() const { return windowed_ ? windowFirst_ : 0; }
    /// The last step (exclusive) the series can hold: the window's end, or the steps taken.
    std::size_t windowLast() const;

    std::size_t stepCount() const { return processed_; }
    int stateCount() const { return stateCount_; }
    const MinMaxDownsampler& q(int state, int action) const {
        return q_[qTableIndex(state, action)];
    }
    const MinMaxDownsampler& actions() const { return actions_; }
    const MinMaxDownsampler& tau() const { return tau_; }
    const MinMaxDownsampler& reward() const { return reward_; }
    /// The finished episodes' outcomes (the learning curve), folded in as they finish.
    const EpisodeOutcomes& episodes() const { return episodes_; }

  private:
    /// The step-indexed series and where the history was read to for them.
    struct StepSeries {
        std::size_t processed = 0;
        std::optional<QTableCursor> cursor;
        std::vector<MinMaxDownsampler> q;
        MinMaxDownsampler actions, tau, reward;
    };
    /// Empties the step-indexed series for a new read of the history, keeping the state count.
    void restartKeepingStates();
    StepSeries takeStepSeries();
    void putStepSeries(StepSeries series);

    std::size_t maxBuckets_;
    int stateCount_ = 0;
    std::size_t processed_ = 0;
    std::optional<QTableCursor> cursor_;  ///< where the history was read to, with its Q-table
    std::vector<MinMaxDownsampler> q_;
    MinMaxDownsampler actions_, tau_, reward_;
    EpisodeOutcomes episodes_;
    std::size_t episodesFolded_ = 0;  ///< the history's episodes folded into episodes_
    bool windowed_ = false;
    std::size_t windowFirst_ = 0, windowLast_ = 0;
    std::optional<StepSeries> wholeRun_;  ///< the whole run's series, while zoomed
};

}  // namespace qnav
