#include "widgets/HistorySeries.h"

#include <algorithm>

namespace qnav {

HistorySeries::HistorySeries(std::size_t maxBuckets)
    : maxBuckets_(maxBuckets), actions_(maxBuckets), tau_(maxBuckets), reward_(maxBuckets) {}

void HistorySeries::clear() {
    stateCount_ = 0;
    processed_ = 0;
    episodeIndex_ = 0;
    table_.clear();
    q_.clear();
    actions_.clear();
    tau_.clear();
    reward_.clear();
    episodes_.clear();
    ++revision_;
}

void HistorySeries::setStepWindow(std::size_t first, std::size_t last) {
    windowed_ = true;
    windowFirst_ = first;
    windowLast_ = std::max(first + 1, last);
    restartKeepingStates();
}

void HistorySeries::clearStepWindow() {
    if (!windowed_)
        return;
    windowed_ = false;
    restartKeepingStates();
}

void HistorySeries::restartKeepingStates() {
    const int states = stateCount_;
    clear();
    stateCount_ = states;
    q_.assign(static_cast<std::size_t>(states) * 3, MinMaxDownsampler(maxBuckets_));
}

std::size_t HistorySeries::windowLast() const {
    return windowed_ ? std::min(windowLast_, processed_) : processed_;
}

void HistorySeries::consume(const History& history, int stateCount) {
    if (history.size() < processed_ || stateCount != stateCount_) {
        clear();
        stateCount_ = stateCount;
        q_.assign(static_cast<std::size_t>(stateCount) * 3, MinMaxDownsampler(maxBuckets_));
    }
    const auto& steps = history.steps();
    const auto& episodeRecords = history.episodes();
    bool changed = false;
    while (processed_ < steps.size()) {
        // Entering a new episode: its table starts from the recorded initial Q.
        while (episodeIndex_ < episodeRecords.size() &&
               processed_ >= episodeRecords[episodeIndex_].firstStep +
                                 episodeRecords[episodeIndex_].stepCount &&
               episodeIndex_ + 1 < episodeRecords.size())
            ++episodeIndex_;
        const auto& episode = episodeRecords[episodeIndex_];
        if (processed_ == episode.firstStep)
            table_ = episode.initialQ;
        const StepRecord& step = steps[processed_];
        if (step.has(StepRecord::kLearned))
            table_[static_cast<std::size_t>(step.state) * 3 +
                   static_cast<std::size_t>(actionIndex(step.action))] = step.qAfter;
        if (!windowed_ || (processed_ >= windowFirst_ && processed_ < windowLast_)) {
            for (std::size_t i = 0; i < q_.size() && i < table_.size(); ++i)
                q_[i].append(table_[i]);
            actions_.append(actionIndex(step.action));
            tau_.append(step.tau);
            reward_.append(step.reward);
            changed = true;
        }
        ++processed_;
    }
    // Episode outcomes: finished episodes, plus the running one's progress.
    std::vector<EpisodePoint> points;
    for (const auto& e : episodeRecords)
        if (e.finished)
            points.push_back({e.episode, static_cast<int>(e.stepCount), e.escaped});
    if (points.size() != episodes_.size())
        changed = true;
    episodes_ = std::move(points);
    if (changed)
        ++revision_;
}

}  // namespace qnav
