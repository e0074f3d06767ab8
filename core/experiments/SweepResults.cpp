#include "core/experiments/SweepResults.h"

#include "core/common/NumberFormat.h"
#include "core/config/ParamRegistry.h"
#include "core/experiments/Batch.h"
#include "core/experiments/SweepJournal.h"

#include <cmath>
#include <limits>

namespace qnav {

using json = nlohmann::json;

namespace {

std::string keysHeader(const SweepSpec& spec) {
    std::string header;
    for (const auto& axis : spec.grid.axes())
        header += axis.key + ",";
    return header;
}

std::string valuesPrefix(const std::vector<std::string>& values) {
    std::string prefix;
    for (const auto& value : values)
        prefix += value + ",";
    return prefix;
}

}  // namespace

SweepCellSummary summariseSweepCell(const SweepSpec& spec, std::size_t cell,
                                    const std::vector<SweepUnitResult>& seedResults) {
    std::vector<EpisodeOutcome> outcomes;
    std::vector<std::uint64_t> seeds;
    for (const SweepUnitResult& r : seedResults) {
        outcomes.push_back(r.episodes.empty() ? EpisodeOutcome{} : r.episodes.front());
        seeds.push_back(r.seed);
    }
    SweepCellSummary summary;
    static_cast<OutcomeSummary&>(summary) = summariseOutcomes(outcomes, seeds);
    summary.cell = cell;
    summary.values = spec.grid.cellValues(cell);
    return summary;
}

std::vector<SweepCellSummary> summariseSweep(const SweepSpec& spec,
                                             const std::vector<SweepUnitResult>& results) {
    std::vector<SweepCellSummary> cells;
    const std::size_t seeds = spec.seedCount();
    for (std::size_t cell = 0; cell < spec.grid.cellCount(); ++cell) {
        const auto first = results.begin() + static_cast<std::ptrdiff_t>(cell * seeds);
        cells.push_back(
            summariseSweepCell(spec, cell, {first, first + static_cast<std::ptrdiff_t>(seeds)}));
    }
    return cells;
}

std::vector<std::pair<std::string, std::string>> finishedSweepFolderFiles(
    const SweepSpec& spec, const std::vector<SweepUnitResult>& results,
    const std::vector<SweepCellSummary>& cells) {
    std::string journal;
    for (const SweepUnitResult& result : results)
        journal += sweepJournalLine(result);
    std::vector<std::pair<std::string, std::string>> files{
        {kSweepFileName, sweepFileJson(spec, SweepShard{}).dump(2) + "\n"},
        {kSweepJournalName, journal}};
    for (auto& file : sweepResultFiles(spec, results, cells))
        files.push_back(std::move(file));
    return files;
}

std::vector<std::pair<std::string, std::string>> sweepResultFiles(
    const SweepSpec& spec, const std::vector<SweepUnitResult>& results,
    const std::vector<SweepCellSummary>& cells) {
    return {{"sweep.csv", sweepRowsCsv(spec, results)},
            {"cells.csv", sweepCellsCsv(spec, cells)},
            {"summary.json", sweepSummaryJson(spec, cells).dump(2) + "\n"}};
}

std::string sweepRowsCsv(const SweepSpec& spec, const std::vector<SweepUnitResult>& results) {
    std::string out = keysHeader(spec) + kBatchRunCsvColumns + "\n";
    for (const auto& r : results)
        out += valuesPrefix(spec.grid.cellValues(spec.cellOfUnit(r.unit))) +
               batchRunCsvRow({r.seed, r.episodes}) + "\n";
    return out;
}

std::string sweepCellsCsv(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells) {
    std::string out = keysHeader(spec) +
                      "runs,escaped,escape_rate,escape_ci95_low,escape_ci95_high,steps_min,"
                      "steps_q1,steps_median,steps_q3,steps_max,mean_collisions,"
                      "mean_backward_moves,typical_seed\n";
    for (const auto& c : cells) {
        out += valuesPrefix(c.values) + std::to_string(c.escape.trials) + "," +
               std::to_string(c.escape.successes);
        for (double v : {c.escape.estimate, c.escape.low, c.escape.high, c.steps.minimum,
                         c.steps.lower, c.steps.median, c.steps.upper, c.steps.maximum,
                         c.collisions.mean, c.backwardMoves.mean}) {
            out += ',';
            appendNumber(out, v);
        }
        out += "," + std::to_string(c.typicalSeed) + "\n";
    }
    return out;
}

std::string defaultValueOf(const std::string& key) {
    const ParamSpec* spec = findParameter(key);
    return spec ? spec->get(SimulationParams{}) : std::string();
}

json sweepSummaryJson(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells) {
    json grid = json::array();
    for (const auto& axis : spec.grid.axes()) {
        const ParamSpec* param = findParameter(axis.key);
        grid.push_back({{"key", axis.key},
                        {"unit", param ? param->unit : std::string()},
                        {"default", defaultValueOf(axis.key)},
                        {"values", axis.values}});
    }
    json cellList = json::array();
    const SweepCellSummary* best = nullptr;
    for (const auto& c : cells) {
        cellList.push_back({{"values", c.values},
                            {"runs", c.escape.trials},
                            {"escape_rate", c.escape.estimate},
                            {"escape_ci95", {c.escape.low, c.escape.high}},
                            {"median_steps_to_exit", c.steps.median},
                            {"steps_q1", c.steps.lower},
                            {"steps_q3", c.steps.upper},
                            {"mean_collisions", c.collisions.mean},
                            {"mean_backward_moves", c.backwardMoves.mean},
                            {"typical_seed", c.typicalSeed}});
        if (!best || c.escape.estimate > best->escape.estimate ||
            (c.escape.estimate == best->escape.estimate && c.steps.median < best->steps.median))
            best = &c;
    }
    SimulationParams shown = spec.params;
    shown.seed = spec.firstSeed;
    json summary = {{"format", "qnav-sweep-summary"},
                    {"version", 1},
                    {"sweep_id", sweepId(spec)},
                    {"maze", {{"file", spec.mazeFile}, {"name", spec.maze.name}}},
                    {"params", paramsToJson(shown)},
                    {"grid", grid},
                    {"seeds", {{"first", spec.firstSeed}, {"last", spec.lastSeed}}},
                    {"episodes", spec.params.episodes},
                    {"runs", spec.unitCount()},
                    {"cells", cellList}};
    if (best)
        summary["best_cell"] = {{"values", best->values},
                                {"escape_rate", best->escape.estimate},
                                {"median_steps_to_exit", best->steps.median}};
    return summary;
}

}  // namespace qnav
