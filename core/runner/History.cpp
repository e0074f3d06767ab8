#include "core/runner/History.h"

#include <algorithm>

namespace qnav {

void History::clear() {
    ++generation_;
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

void History::discardEmptyEpisode() {
    if (!episodes_.empty() && episodes_.back().stepCount == 0)
        episodes_.pop_back();
}

void History::restoreEpisode(EpisodeRecord episode, std::span<const StepRecord> steps) {
    episode.firstStep = steps_.size();
    episode.stepCount = steps.size();
    for (const StepRecord& step : steps)
        steps_.push_back(step);
    episodes_.push_back(std::move(episode));
}

void History::appendEpisodesOf(const History& other) {
    for (EpisodeRecord episode : other.episodes_) {
        const std::size_t first = episode.firstStep;
        episode.firstStep = steps_.size();
        for (std::size_t i = first; i < first + episode.stepCount; ++i)
            steps_.push_back(other.steps_[i]);
        episodes_.push_back(std::move(episode));
    }
}

std::size_t History::memoryBytes() const {
    std::size_t bytes = steps_.memoryBytes() + episodes_.capacity() * sizeof(EpisodeRecord);
    for (const auto& e : episodes_)
        bytes += e.initialQ.capacity() * sizeof(double);
    return bytes;
}

std::size_t History::episodeOfStep(std::size_t index) const {
    const auto it =
        std::upper_bound(episodes_.begin(), episodes_.end(), index,
                         [](std::size_t i, const EpisodeRecord& e) { return i < e.firstStep; });
    return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - episodes_.begin()) - 1));
}

}  // namespace qnav
