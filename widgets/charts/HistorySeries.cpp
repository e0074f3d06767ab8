#include "widgets/charts/HistorySeries.h"

#include <algorithm>

namespace qnav {

HistorySeries::HistorySeries(std::size_t maxBuckets)
    : maxBuckets_(maxBuckets),
      actions_(maxBuckets),
      tau_(maxBuckets),
      reward_(maxBuckets),
      episodes_(maxBuckets) {}

void HistorySeries::clear() {
    stateCount_ = 0;
    processed_ = 0;
    cursor_.reset();
    q_.clear();
    actions_.clear();
    tau_.clear();
    reward_.clear();
    episodes_.clear();
    episodesFolded_ = 0;
    wholeRun_.reset();
}

HistorySeries::StepSeries HistorySeries::takeStepSeries() {
    StepSeries taken{processed_,          std::move(cursor_), std::move(q_),
                     std::move(actions_), std::move(tau_),    std::move(reward_)};
    cursor_.reset();
    processed_ = 0;
    return taken;
}

void HistorySeries::putStepSeries(StepSeries series) {
    processed_ = series.processed;
    cursor_ = std::move(series.cursor);
    q_ = std::move(series.q);
    actions_ = std::move(series.actions);
    tau_ = std::move(series.tau);
    reward_ = std::move(series.reward);
}

void HistorySeries::setStepWindow(std::size_t first, std::size_t last) {
    if (!windowed_)
        wholeRun_ = takeStepSeries();
    windowed_ = true;
    windowFirst_ = first;
    windowLast_ = std::max(first + 1, last);
    restartKeepingStates();
}

void HistorySeries::clearStepWindow() {
    if (!windowed_)
        return;
    windowed_ = false;
    if (wholeRun_) {
        putStepSeries(std::move(*wholeRun_));
        wholeRun_.reset();
        return;
    }
    restartKeepingStates();
}

void HistorySeries::restartKeepingStates() {
    cursor_.reset();
    processed_ = 0;
    actions_ = MinMaxDownsampler(maxBuckets_);
    tau_ = MinMaxDownsampler(maxBuckets_);
    reward_ = MinMaxDownsampler(maxBuckets_);
    q_.assign(static_cast<std::size_t>(stateCount_) * 3, MinMaxDownsampler(maxBuckets_));
}

std::size_t HistorySeries::windowLast() const {
    return windowed_ ? std::min(windowLast_, processed_) : processed_;
}

void HistorySeries::consume(const History& history, int stateCount) {
    // Another history, or this one cleared since (a reset of learning): read it from the start.
    const bool restarted = cursor_ && (&cursor_->history() != &history ||
                                       cursor_->generation() != history.generation());
    if (restarted || history.size() < processed_ || stateCount != stateCount_) {
        clear();
        stateCount_ = stateCount;
        q_.assign(static_cast<std::size_t>(stateCount) * 3, MinMaxDownsampler(maxBuckets_));
    }
    if (!cursor_) {
        cursor_.emplace(history);
        // A zoomed series starts at its window: the Q-table there from the nearest kept one.
        if (windowed_ && windowFirst_ > 0 && history.size() >= windowFirst_) {
            cursor_->seek(windowFirst_ - 1);
            processed_ = cursor_->stepsWalked();
        }
    }
    while (!(windowed_ && processed_ >= windowLast_) && cursor_->advance()) {
        const StepRecord& step = cursor_->step();
        const std::vector<double>& table = cursor_->table().values();
        if (!windowed_ || (processed_ >= windowFirst_ && processed_ < windowLast_)) {
            for (std::size_t i = 0; i < q_.size() && i < table.size(); ++i)
                q_[i].append(table[i]);
            actions_.append(actionIndex(step.action));
            tau_.append(step.tau);
            reward_.append(step.reward);
        }
        ++processed_;
    }
    // The steps after the window are not shown: counted as taken, never read.
    if (windowed_ && processed_ >= windowLast_)
        processed_ = std::max(processed_, history.size());
    // Episode outcomes: the episodes finished since the last call (they finish in order; only
    // the last may be running).
    const auto& episodes = history.episodes();
    for (; episodesFolded_ < episodes.size() && episodes[episodesFolded_].finished;
         ++episodesFolded_) {
        const EpisodeRecord& e = episodes[episodesFolded_];
        episodes_.append({e.episode, static_cast<int>(e.stepCount), e.escaped});
    }
}

}  // namespace qnav
