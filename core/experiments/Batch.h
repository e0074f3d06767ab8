#pragma once
// Many seeds of one configuration, spread over threads. Each seed is its own Simulation with its
// own generator, and results are stored by seed index, so the output is the same for any thread
// count.

#include "core/experiments/OutcomeSummary.h"
#include "core/maze/Maze.h"
#include "core/params/SimulationParams.h"
#include "core/runner/EpisodeOutcome.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>

namespace qnav {

struct BatchRun {
    std::uint64_t seed = 0;
    std::vector<EpisodeOutcome> episodes;
    /// Episode 1, which escape_rate and median_steps_to_exit describe (empty if there is none).
    EpisodeOutcome firstEpisode() const {
        return episodes.empty() ? EpisodeOutcome{} : episodes[0];
    }
};

struct BatchResult {
    std::vector<BatchRun> runs;  ///< in seed order
};

/// Runs seeds first..last inclusive. `threads` 0 means all cores. `onProgress(done, total)` is
/// called from worker threads after each run (serialised by the runner).
BatchResult runBatch(const Maze& maze, const SimulationParams& params, std::uint64_t firstSeed,
                     std::uint64_t lastSeed, unsigned threads,
                     const std::function<void(std::size_t, std::size_t)>& onProgress = {});

/// Episode 1 of every run, in seed order (an empty outcome for a run that has none).
std::vector<EpisodeOutcome> firstEpisodeOutcomes(const BatchResult& result);
/// Episode `episode` (0-based) of every run that has one, in seed order.
std::vector<EpisodeOutcome> episodeOutcomesOfRuns(const BatchResult& result, std::size_t episode);

/// The columns of one run in runs.csv (and sweep.csv): episode 1's outcome, then over every
/// episode how many escaped and the steps of each (';'-separated).
inline constexpr const char* kBatchRunCsvColumns =
    "seed,escaped,steps_to_exit,steps,collisions,backward_moves,episodes_escaped,"
    "steps_per_episode";
/// One run as those columns (no newline).
std::string batchRunCsvRow(const BatchRun& run);
/// runs.csv: the header, then one row per run.
std::string batchRunsCsv(const BatchResult& result);

/// summary.json of a batch: params, maze, seeds, runs, escape_rate and median_steps_to_exit of
/// episode 1 (a run that did not escape counts as its step limit), and the same per episode.
nlohmann::json batchSummaryJson(const BatchResult& result, const Maze& maze,
                                const SimulationParams& params, const std::string& mazeFile);

/// Episode `episode` (0-based) over the runs that have one (core/experiments/OutcomeSummary.h).
OutcomeSummary episodeSummary(const BatchResult& result, std::size_t episode);

}  // namespace qnav
