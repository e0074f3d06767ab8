// The heat maps of `qnav-cli sweep` and `merge`, drawn with the figures library (Qt offscreen).
#include "app/cli/FigureCommands.h"
#include "app/cli/HeadlessQt.h"
#include "widgets/figures/SweepHeatMap.h"

#include <QDir>

namespace qnav::cli {

bool writeSweepHeatMaps(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells,
                        const std::string& dir, std::string* error) {
    HeadlessQt qt;
    const SweepHeatMapData data = heatMapData(spec, cells);
    for (SweepMeasure measure : {SweepMeasure::EscapeRate, SweepMeasure::MedianSteps})
        for (const char* suffix : {".png", ".svg"}) {
            QString problem;
            const QString path =
                QDir(QString::fromStdString(dir)).filePath(sweepHeatMapName(measure) + suffix);
            if (!saveSweepHeatMap(data, measure, path, &problem)) {
                *error = problem.toStdString();
                return false;
            }
        }
    return true;
}

}  // namespace qnav::cli
