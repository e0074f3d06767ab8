// qnav-cli built without Qt (QNAV_BUILD_GUI=OFF): the figure commands say so.
#include "app/cli/CliSupport.h"
#include "app/cli/FigureCommands.h"

namespace qnav::cli {

int runReproduceCommand(const ReproduceOptions&) {
    throw std::runtime_error("reproduce: this qnav-cli was built without Qt (QNAV_BUILD_GUI=OFF)");
}

int runCompareCommand(const CompareOptions&) {
    throw std::runtime_error("compare: this qnav-cli was built without Qt (QNAV_BUILD_GUI=OFF)");
}

std::string sweepHeatMapFileNames() {
    return {};
}

bool writeSweepHeatMaps(const SweepSpec&, const std::vector<SweepCellSummary>&, const std::string&,
                        std::string* error) {
    *error = "sweep: the heat maps need a qnav-cli built with Qt (QNAV_BUILD_GUI=OFF)";
    return false;
}

}  // namespace qnav::cli
