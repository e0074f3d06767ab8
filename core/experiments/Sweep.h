#pragma once
// A parameter sweep (`qnav-cli sweep`, the GUI's Experiments > Parameter sweep): every cell of a
// grid of parameter values, each run for every seed of a range. The work is a list of units, one
// per (cell, seed), numbered cell by cell:
//
//   unit = cell * seedCount + (seed - firstSeed)
//
// Each unit is one deterministic run, so units can be computed in any order, on any number of
// threads or machines, stopped and resumed, and the results are the same. A shard K of N takes
// the K-th of N contiguous, balanced slices of the units.

#include "core/experiments/SweepGrid.h"
#include "core/maze/Maze.h"
#include "core/params/SimulationParams.h"
#include "core/runner/EpisodeOutcome.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace qnav {

/// Most units (cells x seeds) a sweep runs without being told that is meant (`--yes`).
inline constexpr std::size_t kLargeSweepUnits = 1'000'000;

/// Which part of the units a run computes: slice `index` (1-based) of `count`.
struct SweepShard {
    std::size_t index = 1;
    std::size_t count = 1;
    bool operator==(const SweepShard&) const = default;
};

/// Everything that decides a sweep's results.
struct SweepSpec {
    std::string mazeFile;  ///< as the user named it (written into summary.json)
    Maze maze;
    SimulationParams params;  ///< the base parameters; each run sets its cell's values and seed
    SweepGrid grid;
    std::uint64_t firstSeed = 1;
    std::uint64_t lastSeed = 1;

    std::size_t seedCount() const { return static_cast<std::size_t>(lastSeed - firstSeed) + 1; }
    std::size_t unitCount() const { return grid.cellCount() * seedCount(); }
    std::size_t cellOfUnit(std::size_t unit) const { return unit / seedCount(); }
    std::uint64_t seedOfUnit(std::size_t unit) const { return firstSeed + unit % seedCount(); }
};

/// The units [first, last) of a shard.
struct UnitRange {
    std::size_t first = 0;
    std::size_t last = 0;
    std::size_t size() const { return last - first; }
};
UnitRange shardUnits(std::size_t unitCount, const SweepShard& shard);
/// Reads a seed range "A..B" (or one seed "A"): the --seeds of every command and the GUI's sweep
/// form.
Result<std::pair<std::uint64_t, std::uint64_t>> parseSweepSeeds(const std::string& text);
/// Reads "K/N" (1 <= K <= N).
Result<SweepShard> parseSweepShard(const std::string& text);

/// What one unit came to.
struct SweepUnitResult {
    std::size_t unit = 0;
    std::uint64_t seed = 0;
    std::vector<EpisodeOutcome> episodes;
    bool operator==(const SweepUnitResult&) const = default;
};
SweepUnitResult runSweepUnit(const SweepSpec& spec, std::size_t unit);
/// Runs `units` on `threads` threads (0: all cores), handing each result to `onResult` as it
/// finishes (one call at a time, in the order they finish). When `cancel` becomes true, no new
/// unit starts; the function returns when the running ones are done.
void runSweepUnits(const SweepSpec& spec, const std::vector<std::size_t>& units, unsigned threads,
                   const std::function<void(const SweepUnitResult&)>& onResult,
                   const std::atomic<bool>* cancel = nullptr);

/// The inputs as JSON (the sweep's sweep.json without its shard): maze, parameters, grid, seeds.
nlohmann::json sweepSpecJson(const SweepSpec& spec);
/// A fingerprint of the inputs, the same for every shard of one sweep and different for any
/// change of maze, parameters, grid or seeds: 16 hex digits.
std::string sweepId(const SweepSpec& spec);

/// sweep.json of an output folder: the inputs, their id and the shard.
nlohmann::json sweepFileJson(const SweepSpec& spec, const SweepShard& shard);
struct SweepFile {
    SweepSpec spec;
    SweepShard shard;
    std::string id;
};
/// Reads sweep.json's text; errors are placed inside it.
Result<SweepFile> sweepFileFromJson(std::string_view text);

}  // namespace qnav
