#include "core/formats/RunSummary.h"

#include "core/config/ParamRegistry.h"
#include "core/formats/QTableFiles.h"

namespace qnav {

using json = nlohmann::json;

json runSummaryJson(const Simulation& simulation, const std::string& mazeFile) {
    json escaped = json::array(), stepsToExit = json::array(), steps = json::array(),
         collisions = json::array(), backward = json::array();
    for (const auto& o : episodeOutcomes(simulation.history())) {
        escaped.push_back(o.escaped);
        stepsToExit.push_back(o.escaped ? json(o.steps) : json(nullptr));
        steps.push_back(o.steps);
        collisions.push_back(o.collisions);
        backward.push_back(o.backwardMoves);
    }
    json summary = {
        {"format", "qnav-run-summary"},
        {"version", 1},
        {"maze", {{"file", mazeFile}, {"name", simulation.maze().name}}},
        {"seed", simulation.params().seed},
        {"params", paramsToJson(simulation.params())},
        {"episodes", simulation.history().episodes().size()},
        {"escaped", escaped},
        {"steps_to_exit", stepsToExit},
        {"steps", steps},
        {"collisions", collisions},
        {"backward_moves", backward},
        {"total_steps", simulation.history().size()},
        {"final_tau", simulation.tau()},
    };
    if (isTabular(simulation.agent().learner()))
        summary["q_table"] = qTableStatesJson(simulation.qTable(), simulation.encoder());
    else if (learnsNetwork(simulation.agent().learner()))
        summary["network"] = {{"parameters", simulation.agent().network().parameterCount()},
                              {"replay", simulation.agent().network().replaySize()}};
    else
        summary["weights"] =
            linearWeightsJson(simulation.qTable(), simulation.agent().linearFeatures());
    return summary;
}

}  // namespace qnav
