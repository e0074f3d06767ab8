#pragma once
// The paper's Figs. 8 to 11 for one run, with the CSV behind each and report.md: what
// `qnav-cli reproduce` writes and what the GUI's File > Export figures writes for the current run.
// The charts are the window's (ActionHistoryChart, AllActionValuesChart, ChosenStatesChart), the
// trajectory the GUI's MazeScene, so the files look like the window. Needs a QApplication (the
// offscreen platform will do).

#include "core/experiments/PaperFigureCsv.h"
#include "core/experiments/PaperReportMarkdown.h"

#include <QSize>
#include <QString>
#include <QStringList>

#include <vector>

namespace qnav {

struct PaperFigureOptions {
    PaperReportOptions report;
    QSize chartSize{960, 560};       ///< Figs. 9 to 11, logical pixels (PNG at 2x)
    QSize trajectorySize{960, 760};  ///< Fig. 8
    /// Fig. 11's states (encoder indices); empty: the paper's [2 3 1] and [2 1 3].
    std::vector<int> chosenStates;
};

/// Writes into `dir` (created if missing): fig8_trajectory, fig9_actions, fig10_q_history and
/// fig11_q_states, each as .png, .svg and .csv, and report.md. The CSV files and the report
/// appear whole or not at all. Returns false and sets `error` on failure; `written` receives the
/// file names.
bool writePaperFigures(const Simulation& simulation, const QString& dir,
                       const PaperFigureOptions& options, QString* error,
                       QStringList* written = nullptr);

}  // namespace qnav
