#pragma once
// Named parameter sets: the paper's numbers, the paper taken literally, the variants and the
// baselines. A preset is a list of key=value settings applied over the defaults, so it can be
// shown, combined with --set and written into summary.json as plain parameters.

#include "core/common/Issues.h"
#include "core/params/SimulationParams.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace qnav {

struct Preset {
    std::string name;
    std::string title;        ///< a short human name
    std::string description;  ///< what it is and what to watch for
    std::vector<std::pair<std::string, std::string>> settings;
};

const std::vector<Preset>& presets();
const Preset* findPreset(const std::string& name);
/// `params` with the preset's settings applied, or the error when the name is unknown.
Result<SimulationParams> applyPreset(SimulationParams params, const std::string& name);

}  // namespace qnav
