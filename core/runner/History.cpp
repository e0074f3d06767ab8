#include "core/runner/History.h"

#include <algorithm>

namespace qnav {

void History::clear() {
    ++generation_;
    steps_.clear();
    episodes_.clear();
    startTables_.clear();
    startTableSpacingSteps_ = policy_.spacingSteps;
    discardedFedTable_ = false;
}

void History::beginEpisode(int episode, const std::vector<double>& startTable, bool fed) {
    EpisodeRecord record;
    record.episode = episode;
    record.firstStep = steps_.size();
    episodes_.push_back(record);
    fed = fed || discardedFedTable_ || startTables_.empty();
    discardedFedTable_ = false;
    const std::size_t sinceKept =
        startTables_.empty()
            ? steps_.size()
            : steps_.size() - episodes_[startTables_.back().episodeIndex].firstStep;
    if (fed || sinceKept >= startTableSpacingSteps_)
        keepStartTable(startTable, fed);
}

void History::keepStartTable(const std::vector<double>& table, bool fed) {
    const std::size_t index = episodes_.size() - 1;
    if (!startTables_.empty() && startTables_.back().episodeIndex == index) {
        StartTable& kept = startTables_.back();
        kept.fed = kept.fed || fed;
        kept.values = table;
        return;
    }
    startTables_.push_back({.episodeIndex = index, .fed = fed, .values = table});
    const auto periodic = [this] {
        return static_cast<std::size_t>(std::count_if(startTables_.begin(), startTables_.end(),
                                                      [](const StartTable& t) { return !t.fed; }));
    };
    if (fed || periodic() <= policy_.maxPeriodic)
        return;
    // Every other periodic table goes (the first of them stays): a cursor then walks at most
    // twice as far, and the tables' memory stays bounded however long the run.
    bool drop = false;
    std::erase_if(startTables_, [&drop](const StartTable& t) {
        if (t.fed)
            return false;
        drop = !drop;
        return !drop;
    });
    startTableSpacingSteps_ *= 2;
}

void History::feedStartTable(const std::vector<double>& table) {
    keepStartTable(table, true);
}

void History::append(const StepRecord& step) {
    steps_.push_back(step);  // never moves the steps already stored (see ChunkedLog)
    ++episodes_.back().stepCount;
}

void History::discardEmptyEpisode() {
    if (episodes_.empty() || episodes_.back().stepCount != 0)
        return;
    const std::size_t index = episodes_.size() - 1;
    if (!startTables_.empty() && startTables_.back().episodeIndex == index) {
        // The episode begun again in its place begins with the table it would have had.
        discardedFedTable_ = startTables_.back().fed;
        startTables_.pop_back();
    }
    episodes_.pop_back();
}

const StartTable& History::startTableAtOrBefore(std::size_t episodeIndex) const {
    const auto after =
        std::upper_bound(startTables_.begin(), startTables_.end(), episodeIndex,
                         [](std::size_t i, const StartTable& t) { return i < t.episodeIndex; });
    return after == startTables_.begin() ? startTables_.front() : *(after - 1);
}

const std::vector<double>* History::startTableOf(std::size_t episodeIndex) const {
    if (startTables_.empty())
        return nullptr;
    const StartTable& kept = startTableAtOrBefore(episodeIndex);
    return kept.episodeIndex == episodeIndex ? &kept.values : nullptr;
}

void History::appendEpisodesOf(const History& other) {
    valueReplayRule_ = other.valueReplayRule_;
    const std::size_t episodeOffset = episodes_.size();
    for (EpisodeRecord episode : other.episodes_) {
        const std::size_t first = episode.firstStep;
        episode.firstStep = steps_.size();
        for (std::size_t i = first; i < first + episode.stepCount; ++i)
            steps_.push_back(other.steps_[i]);
        episodes_.push_back(episode);
    }
    // The other history's first table starts a stretch of its own: kept as fed.
    for (const StartTable& t : other.startTables_) {
        const bool fed = t.fed || startTables_.empty();
        startTables_.push_back(
            {.episodeIndex = t.episodeIndex + episodeOffset, .fed = fed, .values = t.values});
    }
}

void History::keepResidentWithin(std::unique_ptr<MappedChunkStore> stepStore,
                                 std::unique_ptr<MappedChunkStore> episodeStore,
                                 std::size_t residentBytes) {
    constexpr std::size_t kStepChunkBytes = ChunkedLog<StepRecord>::kChunkSize * sizeof(StepRecord);
    if (usesStore()) {
        // Its records may live in the stores it has: those stay, only the budget changes.
        steps_.setResidentChunks(residentBytes / kStepChunkBytes);
        return;
    }
    steps_.useStore(std::move(stepStore), residentBytes / kStepChunkBytes);
    // A few thousand recent episodes stay resident: the charts and the scenario figures read
    // the latest ones as the run goes.
    episodes_.useStore(std::move(episodeStore), 4);
}

void History::keepResidentWithin(std::size_t residentBytes, const std::filesystem::path& directory,
                                 std::size_t storeBytes) {
    if (usesStore()) {
        keepResidentWithin(nullptr, nullptr, residentBytes);
        return;
    }
    keepResidentWithin(std::make_unique<MappedChunkStore>(directory, storeBytes),
                       std::make_unique<MappedChunkStore>(directory, storeBytes), residentBytes);
}

std::size_t History::memoryBytes() const {
    std::size_t bytes = steps_.memoryBytes() + episodes_.memoryBytes() +
                        startTables_.capacity() * sizeof(StartTable);
    for (const auto& t : startTables_)
        bytes += t.values.capacity() * sizeof(double);
    return bytes;
}

std::size_t History::episodeOfStep(std::size_t index) const {
    const auto it =
        std::upper_bound(episodes_.begin(), episodes_.end(), index,
                         [](std::size_t i, const EpisodeRecord& e) { return i < e.firstStep; });
    return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - episodes_.begin()) - 1));
}

}  // namespace qnav
