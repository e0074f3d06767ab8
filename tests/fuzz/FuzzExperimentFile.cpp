// Fuzz target: the experiment file (File > Open experiment): the maze, the parameters, the
// Q-table and the saved run in one JSON text. An experiment it accepts must save and reopen
// unchanged, and its run (when short enough to replay in a fuzzing budget) re-creates or is refused
// with a placed error, never a crash.
#include "core/formats/ExperimentFile.h"
#include "core/runner/Simulation.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qnav;
    const Result<Experiment> experiment = experimentFromJson(fuzz::textOf(data, size));
    fuzz::requireReaderContract(experiment);
    if (experiment.ok()) {
        const Result<Experiment> again = experimentFromJson(experimentToJson(*experiment));
        fuzz::require(again.ok() && again->maze == experiment->maze &&
                          again->params == experiment->params &&
                          again->qTable == experiment->qTable,
                      "a saved experiment reopens unchanged");
        if (experiment->run) {
            fuzz::require(
                again->run && savedRunToJson(*again->run) == savedRunToJson(*experiment->run),
                "a saved run reopens unchanged");
            constexpr std::size_t kMaxReplayedSteps = 2000;
            if (experiment->run->steps <= kMaxReplayedSteps) {
                const auto recreated = recreateRun(experiment->maze, *experiment->run);
                fuzz::require(recreated.ok() || (recreated.firstError() &&
                                                 recreated.firstError()->place == "/run"),
                              "a run re-creates or is refused at /run");
            }
        }
    }
    return 0;
}
