#pragma once
// Parameter sources layered in order: defaults, then --preset, then --config FILE.json, then each
// --set key=value, then the step limit, the episodes and the seed (layerParams, the one
// implementation qnav and qnav-cli both use). A config file is a JSON object:
//   { "preset": "paper", "eta": 0.5, "beta": 0.5, ...,
//     "rewards": { "health": { "123": [0, 1, 5], ... }, "sub_health": { ... } } }
// Every problem is reported with its place; nothing is half-applied (each function returns new
// parameters or the error, never half of the change).

#include "core/common/Issues.h"
#include "core/params/SimulationParams.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace qnav {

/// Largest config file read, in bytes.
inline constexpr std::size_t kMaxConfigFileBytes = 1u << 20;

/// `params` with a config JSON value applied, or the first error placed by JSON pointer
/// ("/eta", "/rewards/health/123/1"); nothing is half-applied.
Result<SimulationParams> applyConfigJson(SimulationParams params, const nlohmann::json& config);
/// The same from the text of a config file (syntax errors at their line and column).
Result<SimulationParams> applyConfigText(SimulationParams params, std::string_view text);
/// The same from a config file; errors are placed inside the file (the caller names the file).
Result<SimulationParams> applyConfigFile(SimulationParams params,
                                         const std::filesystem::path& path);
/// `params` with "key=value" applied; errors are placed at the key.
Result<SimulationParams> applySetting(SimulationParams params, const std::string& assignment);
/// Where a run's parameters come from, each applied over the ones before, over the defaults.
struct ParamLayers {
    std::string preset;                 ///< a preset or classroom scenario name, or empty
    std::filesystem::path configFile;   ///< a JSON config file, or empty
    std::vector<std::string> settings;  ///< each "key=value", in order
    std::optional<int> maxSteps;        ///< the step limit of each episode
    std::optional<int> episodes;
    std::optional<std::string> seed;  ///< as text, read by the parameter registry
};
/// The parameters `layers` make, checked for consistency, or the first problem. Its place starts
/// with the source that made it, as both programs name their options: "--preset", the config
/// file's name, "--set", "--steps", "--episodes", "--seed" (none for a consistency problem); so
/// errorText() reads "--set: eta: value 1.5 is outside (0, 1]".
Result<SimulationParams> layerParams(const ParamLayers& layers);

/// `params` if the keys agree with each other (e.g. far_mm > subhealth_mm), which no single key's
/// bounds can check; else the error.
Result<SimulationParams> checkParamsConsistent(SimulationParams params);

}  // namespace qnav
