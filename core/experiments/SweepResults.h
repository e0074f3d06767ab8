#pragma once
// What a finished sweep writes: sweep.csv (one row per cell and seed), cells.csv and summary.json
// (per cell: escape rate with its Wilson interval, quartiles of steps to exit, a typical seed).
// They are made from the units' results alone, so the same sweep gives the same bytes however it
// was run: at once or resumed, on one machine or merged from shards, on any number of threads.

#include "core/experiments/Statistics.h"
#include "core/experiments/Sweep.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace qnav {

/// One cell of the grid over its seeds, episode 1 of each run (a run that did not get out counts
/// as its step limit).
struct SweepCellSummary {
    std::size_t cell = 0;
    std::vector<std::string> values;  ///< of each key
    Proportion escape;                ///< with its Wilson 95% interval
    Quartiles steps;
    double meanCollisions = 0.0;
    double meanBackwardMoves = 0.0;
    /// The seed whose steps are closest to the cell's median (the smallest on ties): a run to
    /// watch that is typical of the cell, not lucky.
    std::uint64_t typicalSeed = 0;
};

/// `results` holds every unit's result, by unit (results[u].unit == u).
std::vector<SweepCellSummary> summariseSweep(const SweepSpec& spec,
                                             const std::vector<SweepUnitResult>& results);
/// One cell from its seeds' results, in seed order (the GUI fills its heat map cell by cell).
SweepCellSummary summariseSweepCell(const SweepSpec& spec, std::size_t cell,
                                    const std::vector<SweepUnitResult>& seedResults);

/// sweep.csv: the keys, then runs.csv's columns (core/experiments/Batch.h), a row per unit.
std::string sweepRowsCsv(const SweepSpec& spec, const std::vector<SweepUnitResult>& results);
/// cells.csv: the keys, runs, escaped, escape_rate, escape_ci95_low, escape_ci95_high,
/// steps_min, steps_q1, steps_median, steps_q3, steps_max, mean_collisions, mean_backward_moves,
/// typical_seed.
std::string sweepCellsCsv(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells);
/// summary.json: the inputs, the id and every cell's numbers.
nlohmann::json sweepSummaryJson(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells);

/// The files of a finished sweep made from its results (by unit): sweep.csv, cells.csv and
/// summary.json with their bytes, for the CLI and the GUI's export alike (the heat maps are
/// drawn by widgets/figures).
std::vector<std::pair<std::string, std::string>> sweepResultFiles(
    const SweepSpec& spec, const std::vector<SweepUnitResult>& results,
    const std::vector<SweepCellSummary>& cells);

/// The value a key takes in the default parameters (for the figures' marker on the defaults).
std::string defaultValueOf(const std::string& key);

}  // namespace qnav
