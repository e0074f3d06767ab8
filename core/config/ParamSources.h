#pragma once
// Parameter sources layered in order: defaults, then --preset, then --config FILE.json, then each
// --set key=value. A config file is a JSON object:
//   { "preset": "paper", "eta": 0.5, "beta": 0.5, ...,
//     "rewards": { "health": { "123": [0, 1, 5], ... }, "sub_health": { ... } } }
// Every problem is reported with its place; nothing is half-applied (each function returns new
// parameters or the error, never half of the change).

#include "core/common/Issues.h"
#include "core/runner/SimulationParams.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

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
/// `params` if the keys agree with each other (e.g. far_mm > subhealth_mm), which no single key's
/// bounds can check; else the error.
Result<SimulationParams> checkParamsConsistent(SimulationParams params);

}  // namespace qnav
