// Fuzz target: the experiment file (File > Open experiment): the maze, the parameters and the
// Q-table in one JSON text. An experiment it accepts must save and reopen unchanged.
#include "core/formats/ExperimentFile.h"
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
    }
    return 0;
}
