#include "core/runner/QTableCursor.h"

namespace qnav {

QTableCursor::QTableCursor(const History& history)
    : history_(&history),
      generation_(history.generation()),
      features_(history.valueReplayRule().features),
      phi_(static_cast<std::size_t>(features_.count()), 0.0) {
    if (!history.episodes().empty())
        table_ = QTable(history.startTableAtOrBefore(0).values);
    if (usesTraces(history.valueReplayRule().learner))
        traces_ = EligibilityTraces(table_.values().size());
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
    if (walked_ == episodes[episode_].firstStep)
        traces_.clear();  // an episode's traces begin at zero
    applyUpdate(steps[walked_]);
    ++walked_;
    return true;
}

void QTableCursor::applyUpdate(const StepRecord& step) {
    qBefore_ = qAfter_ = step.update;
    // DQN keeps no values to rebuild: its network is re-created by replaying the run
    // (core/runner/StepReplay.h); the history has Q(o, a) after each step.
    if (step.action == Action::Backward || learnsNetwork(history_->valueReplayRule().learner))
        return;
    const int action = actionIndex(step.action);
    const std::size_t index = qTableIndex(step.state, action);
    std::vector<double>& values = table_.mutableValues();
    const ValueReplayRule& rule = history_->valueReplayRule();
    const bool learned = step.has(StepRecord::kLearned);
    if (learnsLinearWeights(rule.learner)) {
        features_.compute(GroupedDistances::ofWholeMillimetres(step.readingsMm), phi_);
        const auto column = static_cast<std::size_t>(action);
        qBefore_ = qAfter_ = linearActionValues(values, phi_)[column];
        if (learned) {
            addLinearStep(values, phi_, action, step.update);
            qAfter_ = linearActionValues(values, phi_)[column];
        }
        return;
    }
    qBefore_ = qAfter_ = values[index];
    if (!learned)
        return;
    if (usesTraces(rule.learner)) {
        // As the agent does (Agent::moveValues): the cut judged on the table the action was
        // drawn from, the one before this step's update.
        const bool cut = rule.learner == LearnerKind::QLambda &&
                         !isGreedyAction(table_.row(step.state), step.action);
        traces_.decay(cut ? 0.0 : episode().traceDecay);
        traces_.mark(index, rule.traces);
        traces_.addTo(values, step.update);
    } else {
        values[index] = step.update;
    }
    qAfter_ = values[index];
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
        traces_.clear();
        qBefore_ = qAfter_ = 0.0;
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
