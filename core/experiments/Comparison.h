#pragma once
// `qnav-cli compare`: several parameter sets (presets or scenarios) over the same seeds of one
// maze, summarised per set: escape rate with its Wilson 95% interval, quartiles of steps to exit,
// collisions and backward moves, and with several episodes the learning curve (median steps per
// episode, the Q-table kept between episodes). Runs through runBatch, so it is multithreaded and
// its results do not depend on the thread count.

#include "core/experiments/Batch.h"
#include "core/experiments/Statistics.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace qnav {

/// One parameter set of a comparison, with its name for tables and legends.
struct ComparedSet {
    std::string name;
    std::string title;
    SimulationParams params;  ///< the seed is replaced by each run's
};

/// One set's row: episode 1 of each seed summarised (the OutcomeSummary it is), and the rest.
struct ComparisonRow : OutcomeSummary {
    std::string name;
    std::string title;
    int maxSteps = 0;
    /// Per episode (index 0 = episode 1): the learning curve.
    std::vector<Proportion> escapePerEpisode;
    std::vector<Quartiles> stepsPerEpisode;
};

struct Comparison {
    std::string mazeFile;
    std::string mazeName;
    std::uint64_t firstSeed = 1;
    std::uint64_t lastSeed = 1;
    int episodes = 1;
    std::vector<ComparisonRow> rows;
};

/// Summarises one batch (see ComparisonRow).
ComparisonRow summariseBatch(const ComparedSet& set, const BatchResult& batch);

/// Runs every set over seeds first..last. `onProgress(done, total)` counts runs over all sets.
Comparison runComparison(const Maze& maze, const std::string& mazeFile,
                         const std::vector<ComparedSet>& sets, std::uint64_t firstSeed,
                         std::uint64_t lastSeed, unsigned threads,
                         const std::function<void(std::size_t, std::size_t)>& onProgress = {});

/// comparison.csv: one row per set. Columns: preset,title,runs,escaped,escape_rate,
/// escape_ci95_low,escape_ci95_high, then min,p10,q1,median,q3,p90,max,mean of steps (steps_*),
/// of the escaped runs' steps (escaped_steps_*), collisions_* and backward_moves_*, then
/// max_steps. The figure's boxes are q1..q3 and its whiskers p10..p90.
std::string comparisonCsv(const Comparison& comparison);
/// learning_curve.csv: episode, then per set <name>_escape_rate,<name>_steps_q1,
/// <name>_steps_median,<name>_steps_q3.
std::string learningCurveCsv(const Comparison& comparison);
/// comparison.md: the same as tables, with how each number is measured.
std::string comparisonMarkdown(const Comparison& comparison);

}  // namespace qnav
