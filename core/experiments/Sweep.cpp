#include "core/experiments/Sweep.h"

#include "core/common/Fingerprint.h"
#include "core/common/JsonText.h"
#include "core/common/ParallelWork.h"
#include "core/config/ParamRegistry.h"
#include "core/config/ParamSources.h"
#include "core/maze/MazeJson.h"
#include "core/runner/Simulation.h"

#include <charconv>
#include <cstdio>
#include <mutex>

namespace qnav {

using json = nlohmann::json;

namespace {

std::optional<std::size_t> parseCount(std::string_view text) {
    std::size_t value = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size())
        return std::nullopt;
    return value;
}

}  // namespace

UnitRange shardUnits(std::size_t unitCount, const SweepShard& shard) {
    // Balanced: the slices' sizes differ by at most one.
    return {unitCount * (shard.index - 1) / shard.count, unitCount * shard.index / shard.count};
}

Result<std::pair<std::uint64_t, std::uint64_t>> parseSweepSeeds(const std::string& text) {
    const auto dots = text.find("..");
    const auto first = parseCount(std::string_view(text).substr(0, dots));
    const auto last =
        dots == std::string::npos ? first : parseCount(std::string_view(text).substr(dots + 2));
    if (!first || !last)
        return errorAt("", "expected A..B with whole numbers, got \"" + text + "\"");
    if (*last < *first)
        return errorAt("", text + " is empty (B must not be below A)");
    return std::pair<std::uint64_t, std::uint64_t>{*first, *last};
}

Result<SweepShard> parseSweepShard(const std::string& text) {
    const auto slash = text.find('/');
    const auto index = parseCount(std::string_view(text).substr(0, slash));
    const auto count = slash == std::string::npos
                           ? std::nullopt
                           : parseCount(std::string_view(text).substr(slash + 1));
    if (!index || !count || *index < 1 || *index > *count)
        return errorAt("", "expected K/N with 1 <= K <= N, got \"" + text + "\"");
    return SweepShard{*index, *count};
}

SweepUnitResult runSweepUnit(const SweepSpec& spec, std::size_t unit) {
    SimulationParams params = spec.grid.cellParams(spec.params, spec.cellOfUnit(unit));
    params.seed = spec.seedOfUnit(unit);
    Simulation simulation(spec.maze, params);
    simulation.runAll();
    return {unit, params.seed, episodeOutcomes(simulation.history())};
}

void runSweepUnits(const SweepSpec& spec, const std::vector<std::size_t>& units, unsigned threads,
                   const std::function<void(const SweepUnitResult&)>& onResult,
                   const std::atomic<bool>* cancel) {
    std::mutex resultMutex;
    forEachInParallel(units.size(), threads, [&](std::size_t i) {
        if (cancel && *cancel)
            return;
        SweepUnitResult result = runSweepUnit(spec, units[i]);
        std::lock_guard lock(resultMutex);
        onResult(result);
    });
}

json sweepSpecJson(const SweepSpec& spec) {
    json grid = json::array();
    for (const auto& axis : spec.grid.axes())
        grid.push_back({{"key", axis.key}, {"values", axis.values}});
    SimulationParams shown = spec.params;
    shown.seed = spec.firstSeed;  // each run's own; the base's is not an input
    return {{"maze", {{"file", spec.mazeFile}, {"value", mazeToJsonValue(spec.maze)}}},
            {"params", paramsToJson(shown)},
            {"grid", grid},
            {"seeds", {{"first", spec.firstSeed}, {"last", spec.lastSeed}}}};
}

std::string sweepId(const SweepSpec& spec) {
    return fingerprintHex(sweepSpecJson(spec).dump());
}

json sweepFileJson(const SweepSpec& spec, const SweepShard& shard) {
    return {{"format", "qnav-sweep"},
            {"version", 1},
            {"sweep_id", sweepId(spec)},
            {"shard", {{"index", shard.index}, {"count", shard.count}}},
            {"inputs", sweepSpecJson(spec)}};
}

Result<SweepFile> sweepFileFromJson(std::string_view text) {
    auto parsed = parseJsonText(text);
    if (!parsed.ok())
        return Result<SweepFile>::nestedIn("", parsed);
    const json& root = *parsed;
    if (stringMember(root, "format") != "qnav-sweep")
        return errorAt("/format", "expected \"qnav-sweep\"");
    const json* inputs = root.contains("inputs") ? &root.at("inputs") : nullptr;
    if (!inputs || !inputs->is_object())
        return errorAt("/inputs", "missing");
    SweepFile file;
    // The maze.
    const json* maze = inputs->contains("maze") ? &inputs->at("maze") : nullptr;
    if (!maze || !maze->contains("value"))
        return errorAt("/inputs/maze", "missing");
    file.spec.mazeFile = stringMember(*maze, "file").value_or("");
    auto loaded = mazeFromJsonValue(maze->at("value"));
    if (!loaded.ok())
        return Result<SweepFile>::nestedIn("/inputs/maze/value", loaded);
    file.spec.maze = std::move(*loaded);
    // The parameters, the seeds and the grid.
    if (inputs->contains("params")) {
        auto params = applyConfigJson(SimulationParams{}, inputs->at("params"));
        if (!params.ok())
            return Result<SweepFile>::nestedIn("/inputs/params", params);
        file.spec.params = std::move(*params);
    }
    const json* seeds = inputs->contains("seeds") ? &inputs->at("seeds") : nullptr;
    if (!seeds || !seeds->is_object() || !seeds->contains("first") || !seeds->contains("last") ||
        !seeds->at("first").is_number_unsigned() || !seeds->at("last").is_number_unsigned())
        return errorAt("/inputs/seeds", "expected {\"first\": A, \"last\": B}");
    file.spec.firstSeed = seeds->at("first").get<std::uint64_t>();
    file.spec.lastSeed = seeds->at("last").get<std::uint64_t>();
    if (file.spec.lastSeed < file.spec.firstSeed)
        return errorAt("/inputs/seeds", "last is below first");
    std::vector<SweepAxis> axes;
    const json* grid = inputs->contains("grid") ? &inputs->at("grid") : nullptr;
    if (!grid || !grid->is_array())
        return errorAt("/inputs/grid", "expected an array");
    for (std::size_t k = 0; k < grid->size(); ++k) {
        const json& item = grid->at(k);
        const std::string place = "/inputs/grid/" + std::to_string(k);
        const auto key = stringMember(item, "key");
        if (!key || !item.contains("values") || !item.at("values").is_array())
            return errorAt(place, "expected {\"key\": ..., \"values\": [...]}");
        std::string assignment = *key + "=";
        for (std::size_t v = 0; v < item.at("values").size(); ++v) {
            const json& value = item.at("values").at(v);
            if (!value.is_string())
                return errorAt(place + "/values/" + std::to_string(v), "expected a string");
            assignment += (v ? "," : "") + value.get<std::string>();
        }
        auto axis = parseSweepAxis(assignment);
        if (!axis.ok())
            return Result<SweepFile>::nestedIn(place, axis);
        axes.push_back(std::move(*axis));
    }
    auto made = SweepGrid::make(std::move(axes));
    if (!made.ok())
        return Result<SweepFile>::nestedIn("/inputs/grid", made);
    file.spec.grid = std::move(*made);
    // The shard and the id, which must be the inputs' own.
    const json* shard = root.contains("shard") ? &root.at("shard") : nullptr;
    if (!shard || !shard->contains("index") || !shard->contains("count") ||
        !shard->at("index").is_number_unsigned() || !shard->at("count").is_number_unsigned())
        return errorAt("/shard", "expected {\"index\": K, \"count\": N}");
    file.shard = {shard->at("index").get<std::size_t>(), shard->at("count").get<std::size_t>()};
    if (file.shard.index < 1 || file.shard.index > file.shard.count)
        return errorAt("/shard", "expected 1 <= index <= count");
    file.id = sweepId(file.spec);
    if (stringMember(root, "sweep_id") != file.id)
        return errorAt("/sweep_id", "does not match the inputs (the file was changed)");
    return file;
}

}  // namespace qnav
