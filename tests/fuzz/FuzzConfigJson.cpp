// Fuzz target: a --config file (applyConfigText, what qnav-cli run/batch --config reads), then
// the consistency check the CLI makes. Parameters it accepts must come back unchanged from the
// JSON summary.json writes of them.
#include "core/config/ParamRegistry.h"
#include "core/config/ParamSources.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qnav;
    const Result<SimulationParams> applied =
        applyConfigText(SimulationParams{}, fuzz::textOf(data, size));
    fuzz::requireReaderContract(applied);
    if (!applied.ok())
        return 0;
    fuzz::requireReaderContract(checkParamsConsistent(*applied));
    const Result<SimulationParams> again =
        applyConfigJson(SimulationParams{}, paramsToJson(*applied));
    fuzz::require(again.ok() && *again == *applied,
                  "parameters written as JSON read back unchanged");
    return 0;
}
