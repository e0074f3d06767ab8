#include "core/sim/History.h"

#include <algorithm>

namespace qnav {

namespace {
void applyStep(const StepRecord& step, std::vector<double>& q) {
    if (!step.has(StepRecord::kLearned))
        return;
    q[static_cast<std::size_t>(step.state) * kLearnedActionCount +
      static_cast<std::size_t>(actionIndex(step.action))] = step.qAfter;
}
}  // namespace

void History::clear() {
    steps_.clear();
    episodes_.clear();
}

void History::beginEpisode(int episode, const std::vector<double>& initialQ) {
    EpisodeRecord record;
    record.episode = episode;
    record.firstStep = steps_.size();
    record.initialQ = initialQ;
    episodes_.push_back(std::move(record));
}

void History::append(const StepRecord& step) {
    steps_.push_back(step);  // never moves the steps already stored (see ChunkedLog)
    ++episodes_.back().stepCount;
}

std::size_t History::memoryBytes() const {
    std::size_t bytes = steps_.memoryBytes() + episodes_.capacity() * sizeof(EpisodeRecord);
    for (const auto& e : episodes_)
        bytes += e.initialQ.capacity() * sizeof(double);
    return bytes;
}

void History::replay(const std::function<void(const StepRecord&, const EpisodeRecord&, std::size_t,
                                              double, const std::vector<double>&)>& visit) const {
    for (const auto& episode : episodes_) {
        std::vector<double> q = episode.initialQ;
        for (std::size_t i = 0; i < episode.stepCount; ++i) {
            const StepRecord& step = steps_[episode.firstStep + i];
            double qBefore = step.qAfter;
            if (step.action != Action::Backward)
                qBefore = q[static_cast<std::size_t>(step.state) * kLearnedActionCount +
                            static_cast<std::size_t>(actionIndex(step.action))];
            applyStep(step, q);
            visit(step, episode, i, qBefore, q);
        }
    }
}

std::size_t History::episodeOfStep(std::size_t index) const {
    const auto it =
        std::upper_bound(episodes_.begin(), episodes_.end(), index,
                         [](std::size_t i, const EpisodeRecord& e) { return i < e.firstStep; });
    return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - episodes_.begin()) - 1));
}

std::vector<double> History::qTableAfter(std::size_t index) const {
    const auto& episode = episodes_[episodeOfStep(index)];
    std::vector<double> q = episode.initialQ;
    for (std::size_t i = episode.firstStep; i <= index && i < steps_.size(); ++i)
        applyStep(steps_[i], q);
    return q;
}

}  // namespace qnav
