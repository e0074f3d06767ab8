#include "core/config/ParamSources.h"

#include "core/common/FileBytes.h"
#include "core/common/JsonText.h"
#include "core/config/ParamRegistry.h"
#include "core/config/Presets.h"
#include "core/config/Scenarios.h"

namespace qnav {

using json = nlohmann::json;

Result<SimulationParams> applyConfigJson(SimulationParams params, const json& config) {
    if (!config.is_object())
        return errorAt("", "the top level must be a JSON object");
    if (const auto it = config.find("preset"); it != config.end()) {
        if (!it->is_string())
            return errorAt("/preset", "expected a preset name");
        auto applied = applyPreset(std::move(params), it->get<std::string>());
        if (!applied.ok())
            return Result<SimulationParams>::nestedIn("/preset", applied);
        params = std::move(*applied);
    }
    for (auto it = config.begin(); it != config.end(); ++it) {
        if (it.key() == "preset")
            continue;
        if (it.key() == "rewards") {
            auto rewards = rewardsFromJson(it.value(), params.rewards);
            if (!rewards.ok())
                return Result<SimulationParams>::nestedIn("/rewards", rewards);
            params.rewards = *rewards;
            continue;
        }
        auto applied = setParameterJson(std::move(params), it.key(), it.value());
        if (!applied.ok()) {
            // The key is the place; an unknown key has no place of its own.
            Issue issue = *applied.firstError();
            return errorAt("/" + it.key(), std::move(issue.message));
        }
        params = std::move(*applied);
    }
    return params;
}

Result<SimulationParams> applyConfigFile(SimulationParams params,
                                         const std::filesystem::path& path) {
    const auto text = readFileBytes(path, kMaxConfigFileBytes);
    if (!text.ok())
        return *text.firstError();
    return applyConfigText(std::move(params), *text);
}

Result<SimulationParams> applyConfigText(SimulationParams params, std::string_view text) {
    if (text.size() > kMaxConfigFileBytes)
        return errorAt("", "config file larger than 1 MiB");
    auto config = parseJsonText(text);
    if (!config.ok())
        return Result<SimulationParams>::nestedIn("", config);
    return applyConfigJson(std::move(params), *config);
}

Result<SimulationParams> applySetting(SimulationParams params, const std::string& assignment) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
        return errorAt("", "expected key=value, got \"" + assignment + "\"");
    return setParameter(std::move(params), assignment.substr(0, equals),
                        assignment.substr(equals + 1));
}

Result<SimulationParams> checkParamsConsistent(SimulationParams params) {
    if (params.encoding == StateEncoding::Binned && !(params.farMm > params.subHealthMm))
        return errorAt("", "far_mm must exceed subhealth_mm for the binned encoding");
    if (params.tauMin > params.tau0)
        return errorAt("", "tau_min must not exceed tau0");
    return params;
}

Result<SimulationParams> layerParams(const ParamLayers& layers) {
    SimulationParams params;
    std::optional<Issue> problem;
    // Each layer over the last; the first problem, placed inside its source, ends the layering.
    const auto apply = [&](Result<SimulationParams> layered, const std::string& source) {
        if (problem)
            return;
        if (!layered.ok()) {
            problem = *layered.firstError();
            if (!source.empty())
                problem->place = source + (problem->place.empty() ? "" : ": " + problem->place);
            return;
        }
        params = std::move(*layered);
    };
    if (!layers.preset.empty())
        apply(applyPresetOrScenario(params, layers.preset), "--preset");
    if (!layers.configFile.empty())
        apply(applyConfigFile(params, layers.configFile), layers.configFile.string());
    for (const std::string& setting : layers.settings)
        apply(applySetting(params, setting), "--set");
    if (layers.maxSteps)
        apply(setParameter(params, "max_steps", std::to_string(*layers.maxSteps)), "--steps");
    if (layers.episodes)
        apply(setParameter(params, "episodes", std::to_string(*layers.episodes)), "--episodes");
    if (layers.seed)
        apply(setParameter(params, "seed", *layers.seed), "--seed");
    apply(checkParamsConsistent(params), "");
    if (problem)
        return Result<SimulationParams>(*problem);
    return params;
}

}  // namespace qnav
