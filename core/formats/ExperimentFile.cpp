#include "core/formats/ExperimentFile.h"

#include "core/common/FileBytes.h"
#include "core/common/JsonText.h"
#include "core/config/ParamRegistry.h"
#include "core/config/ParamSources.h"
#include "core/formats/QTableFiles.h"
#include "core/maze/MazeJson.h"
#include "core/runner/Simulation.h"

namespace qnav {

using json = nlohmann::json;

Experiment experimentOf(const Simulation& simulation, std::string mazeFile) {
    return {simulation.maze(), simulation.params(), simulation.qTable(), savedRunOf(simulation),
            std::move(mazeFile)};
}

std::string experimentToJson(const Experiment& experiment) {
    json root = {{"format", "qnav-experiment"},
                 {"version", experiment.run ? 2 : 1},
                 {"maze", mazeToJsonValue(experiment.maze)},
                 {"params", paramsToJson(experiment.params)}};
    if (experiment.qTable && learnsNetwork(experiment.params.learner)) {
        // The network is in the saved run's checkpoints; it has no table to write.
    } else if (experiment.qTable && learnsLinearWeights(experiment.params.learner)) {
        root["weights"] = linearWeightsJson(
            *experiment.qTable, LinearFeatures(agentSettingsOf(experiment.params).linearFeatures));
    } else if (experiment.qTable) {
        const StateEncoder encoder(experiment.params.encoding, experiment.params.subHealthMm,
                                   experiment.params.farMm);
        root["q_table"] = qTableToJson(*experiment.qTable, encoder);
    }
    if (experiment.run)
        root["run"] = savedRunToJson(*experiment.run);
    if (!experiment.mazeFile.empty())
        root["maze_file"] = experiment.mazeFile;
    return root.dump(2) + "\n";
}

Result<Experiment> experimentFromJson(std::string_view text) {
    if (text.size() > kMaxExperimentFileBytes)
        return errorAt("", "the file is larger than " +
                               std::to_string(kMaxExperimentFileBytes / (1024 * 1024)) +
                               " MiB; no experiment is that large");
    auto parsed = parseJsonText(text);
    if (!parsed.ok())
        return Result<Experiment>::nestedIn("", parsed);
    const json& root = *parsed;
    if (stringMember(root, "format") != "qnav-experiment")
        return errorAt("/format", "expected \"qnav-experiment\"");
    if (const auto version = root.find("version");
        version != root.end() && (*version != 1 && *version != 2))
        return errorAt("/version", "expected 1 or 2 (a newer QNav wrote this file?)");
    Experiment experiment;
    const auto maze = root.find("maze");
    if (maze == root.end())
        return errorAt("/maze", "missing");
    auto loaded = mazeFromJsonValue(*maze);
    if (!loaded.ok())
        return errorAt("/maze" + loaded.firstError()->place, loaded.firstError()->message);
    experiment.maze = std::move(*loaded);
    if (const auto params = root.find("params"); params != root.end()) {
        auto applied = applyConfigJson(experiment.params, *params);
        if (!applied.ok())
            return Result<Experiment>::nestedIn("/params", applied);
        experiment.params = std::move(*applied);
    }
    if (const auto q = root.find("q_table"); q != root.end()) {
        const StateEncoder encoder(experiment.params.encoding, experiment.params.subHealthMm,
                                   experiment.params.farMm);
        auto table = qTableFromJson(*q, encoder);
        if (!table.ok())
            return Result<Experiment>::nestedIn("/q_table", table);
        experiment.qTable = std::move(*table);
    }
    if (const auto w = root.find("weights"); w != root.end()) {
        if (!learnsLinearWeights(experiment.params.learner))
            return errorAt("/weights", "weights are linear_q's; the file's learner is " +
                                           std::string(learnerName(experiment.params.learner)));
        auto weights = linearWeightsFromJson(
            *w, LinearFeatures(agentSettingsOf(experiment.params).linearFeatures));
        if (!weights.ok())
            return Result<Experiment>::nestedIn("/weights", weights);
        experiment.qTable = std::move(*weights);
    }
    if (const auto run = root.find("run"); run != root.end()) {
        auto saved = savedRunFromJson(*run);
        if (!saved.ok())
            return Result<Experiment>::nestedIn("/run", saved);
        experiment.run = std::move(*saved);
    }
    if (const auto file = root.find("maze_file"); file != root.end()) {
        if (!file->is_string())
            return errorAt("/maze_file", "expected the maze file's name as text");
        experiment.mazeFile = file->get<std::string>();
    }
    return experiment;
}

Result<Experiment> loadExperimentFile(const std::filesystem::path& path) {
    const auto text = readFileBytes(path, kMaxExperimentFileBytes);
    if (!text.ok())
        return *text.firstError();
    return experimentFromJson(*text);
}

}  // namespace qnav
