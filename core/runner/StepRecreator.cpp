#include "core/runner/StepRecreator.h"

#include "core/runner/Simulation.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace qnav {

StepRecreator::StepRecreator(const Simulation& source) : source_(source) {}

StepRecreator::~StepRecreator() = default;

void StepRecreator::clear() {
    replay_.reset();
}

void StepRecreator::fill(std::size_t first, std::span<StepRecord> records) {
    const History& history = source_.history();
    // The source's history index `first` is this step of its run.
    const std::size_t runStepsBefore = source_.stepIndex() - history.size();
    const std::size_t from = runStepsBefore + first;
    const std::size_t until = from + records.size();
    const RunJournal& journal = source_.journal();
    if (journal.checkpoints.empty() || until > source_.stepIndex())
        throw std::logic_error("steps " + std::to_string(from) + " to " + std::to_string(until) +
                               " cannot be made again: the run has no checkpoint before them");
    if (history.generation() != generation_)
        replay_.reset();
    const std::size_t checkpoint = journal.checkpointBefore(from);
    const std::size_t checkpointStep = journal.checkpoints[checkpoint].step;
    const auto heldFrom = [this] {
        const History& made = replay_->history();
        return replay_->stepIndex() - made.size() + made.firstHeldStep();
    };
    // Walking on from where the replay is costs no more than starting at the checkpoint, and
    // steps it still holds cost nothing.
    const bool usable = replay_ && heldFrom() <= from &&
                        (from < replay_->stepIndex() || replay_->stepIndex() >= checkpointStep);
    if (!usable) {
        replay_ = Simulation::restore(source_.maze(), journal, checkpoint);
        generation_ = history.generation();
        ++restores_;
    }
    if (replay_->stepIndex() < until && !replay_->replayInputs(journal, until))
        throw std::logic_error("the run's journal does not replay to step " +
                               std::to_string(until));
    const History& made = replay_->history();
    const std::size_t madeBefore = replay_->stepIndex() - made.size();
    for (std::size_t i = 0; i < records.size(); ++i)
        records[i] = made.steps()[from - madeBefore + i];
    // The replay's own memory stays flat: only the last kKeptSteps stay.
    if (replay_->stepIndex() > madeBefore + kKeptSteps)
        replay_->releaseStepsBefore(replay_->stepIndex() - madeBefore - kKeptSteps);
}

}  // namespace qnav
