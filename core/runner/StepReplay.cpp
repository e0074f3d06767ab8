#include "core/runner/StepReplay.h"

namespace qnav {

StepReplay::StepReplay(const Simulation& source)
    : source_(source), generation_(source.history().generation()) {}

StepReplay::~StepReplay() = default;

void StepReplay::clear() {
    replay_.reset();
    steps_.clear();
    firstIndex_ = 0;
    checkpoint_ = 0;
    generation_ = source_.history().generation();
}

std::optional<ReplayedStep> StepReplay::at(std::size_t index) {
    const History& history = source_.history();
    if (index >= history.size())
        return std::nullopt;
    if (history.generation() != generation_)
        clear();
    const std::size_t step = source_.stepIndex() - history.size() + index;
    if (step >= firstIndex_ && step - firstIndex_ < steps_.size())
        return steps_[step - firstIndex_];
    const RunJournal& journal = source_.journal();
    if (journal.checkpoints.empty())
        return std::nullopt;
    const std::size_t checkpoint = journal.checkpointBefore(step);
    const bool goesOn = replay_ && checkpoint == checkpoint_ && step >= replay_->stepIndex();
    if (!goesOn) {
        replay_ = Simulation::restore(source_.maze(), journal, checkpoint);
        replay_->setScanRear(true);  // the rear cones are drawn too (no random numbers)
        checkpoint_ = checkpoint;
        steps_.clear();
        firstIndex_ = journal.checkpoints[checkpoint].step;
    }
    const bool replayed = replay_->replayInputs(
        journal, step + 1, [this](const DecisionDetail& detail, const SonarScan& before) {
            steps_.push_back({detail, before, replay_->episodeNumber(),
                              static_cast<std::size_t>(replay_->stepInEpisode()),
                              replay_->params()});
            if (steps_.size() > kKeptSteps) {
                steps_.pop_front();
                ++firstIndex_;
            }
        });
    if (!replayed || step < firstIndex_ || step - firstIndex_ >= steps_.size())
        return std::nullopt;
    return steps_[step - firstIndex_];
}

}  // namespace qnav
