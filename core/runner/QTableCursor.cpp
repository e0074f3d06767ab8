#include "core/runner/QTableCursor.h"

namespace qnav {

QTableCursor::QTableCursor(const History& history)
    : history_(&history), generation_(history.generation()) {
    if (!history.episodes().empty())
        table_ = QTable(history.startTableAtOrBefore(0).values);
}

bool QTableCursor::advance() {
    const auto& steps = history_->steps();
    const auto& episodes = history_->episodes();
    if (walked_ >= steps.size())
        return false;
    // The episode holding the next step: past every episode that ends before it (an episode
    // abandoned before its first step ends where it began). An episode goes on from the last
    // table unless one was kept for it (a table put in begins it; any other kept table is that
    // same last table), also one passed over.
    auto takeKeptTable = [this] {
        if (const std::vector<double>* kept = history_->startTableOf(episode_))
            table_ = QTable(*kept);
    };
    if (walked_ == episodes[episode_].firstStep)
        takeKeptTable();
    while (episode_ + 1 < episodes.size() &&
           walked_ >= episodes[episode_].firstStep + episodes[episode_].stepCount) {
        ++episode_;
        takeKeptTable();
    }
    const StepRecord& next = steps[walked_];
    qBefore_ = next.qAfter;
    if (next.action != Action::Backward) {
        qBefore_ = table_.value(next.state, next.action);
        if (next.has(StepRecord::kLearned))
            table_.setValue(next.state, next.action, next.qAfter);
    }
    ++walked_;
    return true;
}

void QTableCursor::seek(std::size_t index) {
    const auto& episodes = history_->episodes();
    if (history_->steps().empty() || episodes.empty())
        return;
    index = std::min(index, history_->steps().size() - 1);
    // From the kept table nearest before the step's episode when that is closer than walking on
    // (or behind): at most a few thousand steps to walk, however long the run.
    const StartTable& start = history_->startTableAtOrBefore(history_->episodeOfStep(index));
    const std::size_t startStep = episodes[start.episodeIndex].firstStep;
    if (walked_ > index + 1 || (startStep > walked_ && start.episodeIndex > episode_)) {
        walked_ = startStep;
        episode_ = start.episodeIndex;
        table_ = QTable(start.values);
        qBefore_ = 0.0;
    }
    while (walked_ < index + 1 && advance()) {
    }
}

QTable QTableCursor::tableAfter(const History& history, std::size_t index) {
    QTableCursor cursor(history);
    cursor.seek(index);
    return cursor.table();
}

}  // namespace qnav
