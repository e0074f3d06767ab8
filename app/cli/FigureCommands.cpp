#include "app/cli/FigureCommands.h"

namespace qnav::cli {

bool figureCommandsAvailable() {
    // Set by app/CMakeLists.txt for a build with Qt, which compiles the commands themselves.
#ifdef QNAV_CLI_HAS_FIGURES
    return true;
#else
    return false;
#endif
}

}  // namespace qnav::cli
