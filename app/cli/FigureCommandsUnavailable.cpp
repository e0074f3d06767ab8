// qnav-cli built without Qt (QNAV_BUILD_GUI=OFF): the figure commands say so.
#include "app/cli/CliSupport.h"
#include "app/cli/FigureCommands.h"

namespace qnav::cli {

bool figureCommandsAvailable() {
    return false;
}

int runReproduceCommand(const ReproduceOptions&) {
    throw std::runtime_error("reproduce: this qnav-cli was built without Qt (QNAV_BUILD_GUI=OFF)");
}

int runCompareCommand(const CompareOptions&) {
    throw std::runtime_error("compare: this qnav-cli was built without Qt (QNAV_BUILD_GUI=OFF)");
}

}  // namespace qnav::cli
