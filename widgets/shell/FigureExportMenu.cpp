#include "widgets/shell/FigureExportMenu.h"

#include "widgets/figures/FigureExport.h"
#include "widgets/panels/ChartsPanel.h"
#include "widgets/session/FailureReport.h"
#include "widgets/session/SessionFiles.h"

#include <QChartView>
#include <QDir>
#include <QFileDialog>
#include <QMainWindow>
#include <QStatusBar>

namespace qnav {

FigureExportMenu::FigureExportMenu(QWidget* mazeView, ChartsPanel* charts, QMainWindow* window,
                                   QWidget* parent)
    : QMenu(tr("Save &view as image"), parent), window_(window) {
    addAction(tr("Maze view\u2026"), window_, [this, mazeView] { exportFigure(mazeView, "maze"); });
    for (int f = 0; f < HistoryCharts::kFigureCount; ++f) {
        const auto figure = static_cast<HistoryCharts::Figure>(f);
        addAction(HistoryCharts::figureTitle(figure) + QStringLiteral("\u2026"), window_,
                  [this, charts, figure] {
                      exportFigure(charts->view(figure), HistoryCharts::figureFileName(figure));
                  });
    }
}

void FigureExportMenu::exportFigure(QWidget* source, const QString& baseName) {
    const QString path =
        QFileDialog::getSaveFileName(window_, tr("Save view as image"),
                                     QDir(SessionFiles::saveFolder()).filePath(baseName + ".png"),
                                     tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!saveWidgetFigure(source, path, &error))
        showFailure(window_, tr("Cannot export"), error);
    else
        window_->statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
}

}  // namespace qnav
