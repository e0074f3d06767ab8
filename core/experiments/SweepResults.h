#pragma once
// What a finished sweep writes: sweep.csv (one row per cell and seed), cells.csv and summary.json
// (per cell: escape rate with its Wilson interval, quartiles of steps to exit, a typical seed).
// They are made from the units' results alone, so the same sweep gives the same bytes however it
// was run: at once or resumed, on one machine or merged from shards, on any number of threads.

#include "core/experiments/OutcomeSummary.h"
#include "core/experiments/Sweep.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace qnav {

/// One cell of the grid over its seeds, episode 1 of each run (a run that did not get out counts
/// as its step limit).
struct SweepCellSummary : OutcomeSummary {
    std::size_t cell = 0;
    std::vector<std::string> values;  ///< of each key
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

/// A sweep's folder: its definition and the journal of the runs done, which `--resume` reads.
inline constexpr const char* kSweepFileName = "sweep.json";
inline constexpr const char* kSweepJournalName = "journal.csv";

/// The files of a finished sweep made from its results (by unit): sweep.csv, cells.csv and
/// summary.json with their bytes (the heat maps are drawn by widgets/figures).
std::vector<std::pair<std::string, std::string>> sweepResultFiles(
    const SweepSpec& spec, const std::vector<SweepUnitResult>& results,
    const std::vector<SweepCellSummary>& cells);

/// A finished sweep's whole folder, for `qnav-cli merge` and the GUI's export alike: sweep.json
/// of the whole sweep (no shard) and the journal of every run, so that a later --resume of the
/// folder runs nothing, then the result files of sweepResultFiles().
std::vector<std::pair<std::string, std::string>> finishedSweepFolderFiles(
    const SweepSpec& spec, const std::vector<SweepUnitResult>& results,
    const std::vector<SweepCellSummary>& cells);

/// The value a key takes in the default parameters (for the figures' marker on the defaults).
std::string defaultValueOf(const std::string& key);

}  // namespace qnav
