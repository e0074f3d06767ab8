// The heat maps of `qnav-cli sweep` and `merge`, drawn with the figures library (Qt offscreen).
#include "app/cli/FigureCommands.h"
#include "app/cli/HeadlessQt.h"
#include "widgets/figures/SweepHeatMap.h"

namespace qnav::cli {

bool writeSweepHeatMaps(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells,
                        const std::string& dir, std::string* error) {
    HeadlessQt qt;
    QString problem;
    if (saveSweepHeatMaps(spec, cells, QString::fromStdString(dir), &problem))
        return true;
    *error = problem.toStdString();
    return false;
}

std::string sweepHeatMapFileNames() {
    return sweepHeatMapFilesText().toStdString();
}

}  // namespace qnav::cli
