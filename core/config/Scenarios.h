#pragma once
// Classroom scenarios: a bundled maze, a parameter set and a few sentences on what to watch for.
// The CLI (`qnav-cli scenarios`, `--preset NAME`) and the GUI's Scenarios menu read this one list.
// Every claim in a description is measured over many seeds by tests/core/config/ScenariosTest.cpp,
// so a change of the defaults that makes a text untrue fails a test.

#include "core/common/Action.h"
#include "core/common/Issues.h"
#include "core/params/SimulationParams.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace qnav {

/// One cell of a reward table set to a new value.
struct RewardEdit {
    bool subHealth = false;  ///< which table: Fig. 6 (sub-health) or Fig. 5 (health)
    std::string state;       ///< "123" ... "321"
    Action action = Action::Forward;
    double reward = 0.0;
};

/// The chart a scenario's description tells the class to watch; the GUI shows it beside the
/// description while the scenario runs.
enum class WatchedChart { Actions, TauReward, AllQValues, StateQValues, LearningCurve };

struct Scenario {
    std::string name;      ///< for --preset and the menu, e.g. "wrong-habit"
    std::string title;     ///< a short human name
    std::string mazeFile;  ///< file name inside the bundled mazes/ directory
    std::string preset;    ///< applied first (see Presets.h)
    std::vector<std::pair<std::string, std::string>> settings;  ///< key=value over the preset
    std::vector<RewardEdit> rewardEdits;                        ///< applied last
    std::string description;  ///< what it shows and what to watch for (measured, see above)
    WatchedChart watchedChart = WatchedChart::Actions;  ///< the chart the description points at
};

const std::vector<Scenario>& scenarios();
const Scenario* findScenario(const std::string& name);

/// `params` with the scenario's preset, settings and reward edits applied (the maze is the
/// caller's), or the error.
Result<SimulationParams> applyScenario(SimulationParams params, const Scenario& scenario);

/// What `--preset NAME` does: a preset's settings, or else a scenario's parameters. The error of
/// an unknown name lists both.
Result<SimulationParams> applyPresetOrScenario(SimulationParams params, const std::string& name);

/// "sub-health 123 F = 5" and so on, for listings.
std::string rewardEditText(const RewardEdit& edit);

}  // namespace qnav
