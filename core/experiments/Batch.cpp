#include "core/experiments/Batch.h"

#include "core/common/NumberFormat.h"
#include "core/common/ParallelWork.h"
#include "core/config/ParamRegistry.h"
#include "core/experiments/Statistics.h"
#include "core/runner/Simulation.h"

#include <mutex>

namespace qnav {

using json = nlohmann::json;

BatchResult runBatch(const Maze& maze, const SimulationParams& params, std::uint64_t firstSeed,
                     std::uint64_t lastSeed, unsigned threads,
                     const std::function<void(std::size_t, std::size_t)>& onProgress) {
    const std::size_t total = static_cast<std::size_t>(lastSeed - firstSeed) + 1;
    BatchResult result;
    result.runs.resize(total);
    std::size_t done = 0;
    std::mutex progressMutex;
    forEachInParallel(total, threads, [&](std::size_t i) {
        SimulationParams p = params;
        p.seed = firstSeed + i;
        Simulation simulation(maze, p);
        simulation.runAll();
        result.runs[i] = {p.seed, episodeOutcomes(simulation.history())};
        if (onProgress) {
            std::lock_guard lock(progressMutex);
            onProgress(++done, total);
        }
    });
    return result;
}

std::vector<EpisodeOutcome> firstEpisodeOutcomes(const BatchResult& result) {
    std::vector<EpisodeOutcome> outcomes;
    outcomes.reserve(result.runs.size());
    for (const auto& run : result.runs)
        outcomes.push_back(run.firstEpisode());
    return outcomes;
}

std::vector<EpisodeOutcome> episodeOutcomesOfRuns(const BatchResult& result, std::size_t episode) {
    std::vector<EpisodeOutcome> outcomes;
    for (const auto& run : result.runs)
        if (episode < run.episodes.size())
            outcomes.push_back(run.episodes[episode]);
    return outcomes;
}

std::string batchRunCsvRow(const BatchRun& run) {
    const EpisodeOutcome first = run.firstEpisode();
    int escapedCount = 0;
    std::string perEpisode;
    for (std::size_t e = 0; e < run.episodes.size(); ++e) {
        escapedCount += run.episodes[e].escaped ? 1 : 0;
        if (e)
            perEpisode += ';';
        perEpisode += std::to_string(run.episodes[e].steps);
    }
    return std::to_string(run.seed) + ',' + (first.escaped ? "1" : "0") + ',' +
           (first.escaped ? std::to_string(first.steps) : std::string()) + ',' +
           std::to_string(first.steps) + ',' + std::to_string(first.collisions) + ',' +
           std::to_string(first.backwardMoves) + ',' + std::to_string(escapedCount) + ',' +
           perEpisode;
}

std::string batchRunsCsv(const BatchResult& result) {
    std::string out = std::string(kBatchRunCsvColumns) + "\n";
    for (const auto& run : result.runs)
        out += batchRunCsvRow(run) + '\n';
    return out;
}

OutcomeSummary episodeSummary(const BatchResult& result, std::size_t episode) {
    std::vector<std::uint64_t> seeds;
    for (const auto& run : result.runs)
        if (episode < run.episodes.size())
            seeds.push_back(run.seed);
    return summariseOutcomes(episodeOutcomesOfRuns(result, episode), seeds);
}

json batchSummaryJson(const BatchResult& result, const Maze& maze, const SimulationParams& params,
                      const std::string& mazeFile) {
    const std::size_t episodes = static_cast<std::size_t>(params.episodes);
    const OutcomeSummary first = episodeSummary(result, 0);
    json perEpisode = json::array();
    for (std::size_t e = 0; e < episodes; ++e) {
        const OutcomeSummary episode = episodeSummary(result, e);
        perEpisode.push_back({{"episode", e + 1},
                              {"escape_rate", episode.escape.estimate},
                              {"median_steps", episode.steps.median},
                              {"mean_collisions", episode.collisions.mean},
                              {"mean_backward_moves", episode.backwardMoves.mean}});
    }
    json escaped = json::array(), stepsToExit = json::array(), collisions = json::array(),
         backward = json::array();
    for (const auto& o : firstEpisodeOutcomes(result)) {
        escaped.push_back(o.escaped);
        stepsToExit.push_back(o.escaped ? json(o.steps) : json(nullptr));
        collisions.push_back(o.collisions);
        backward.push_back(o.backwardMoves);
    }
    SimulationParams shown = params;
    shown.seed = result.runs.empty() ? params.seed : result.runs.front().seed;
    return {
        {"format", "qnav-batch-summary"},
        {"version", 1},
        {"maze", {{"file", mazeFile}, {"name", maze.name}}},
        {"params", paramsToJson(shown)},
        {"seed",
         {{"first", result.runs.empty() ? 0 : result.runs.front().seed},
          {"last", result.runs.empty() ? 0 : result.runs.back().seed}}},
        {"runs", result.runs.size()},
        {"escape_rate", first.escape.estimate},
        {"median_steps_to_exit", first.steps.median},
        {"mean_collisions", first.collisions.mean},
        {"mean_backward_moves", first.backwardMoves.mean},
        {"escaped", escaped},
        {"steps_to_exit", stepsToExit},
        {"collisions", collisions},
        {"backward_moves", backward},
        {"per_episode", perEpisode},
    };
}

}  // namespace qnav
