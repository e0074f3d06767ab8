#include "widgets/shell/PresentationMode.h"

#include "widgets/charts/HistoryCharts.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/session/RunPresenter.h"

#include <QApplication>
#include <QChartView>
#include <QDockWidget>
#include <QMainWindow>
#include <QScreen>
#include <QTimer>

#include <algorithm>

namespace qnav {

PresentationMode::PresentationMode(QMainWindow* window, MazeScene* scene, HistoryCharts* charts,
                                   RunPresenter* presenter)
    : QObject(window), window_(window), scene_(scene), charts_(charts), presenter_(presenter) {}

void PresentationMode::setOn(bool on) {
    if (on == on_)
        return;
    on_ = on;
    if (on) {
        savedFont_ = QApplication::font();
        savedWindowState_ = window_->windowState();
        savedDocks_ = window_->saveState();
        savedGeometry_ = window_->saveGeometry();
        savedDockMinimums_.clear();
        for (QDockWidget* dock : window_->findChildren<QDockWidget*>())
            savedDockMinimums_.emplace_back(dock, dock->minimumSize());
        QFont large = savedFont_;
        large.setPointSizeF(14.0);
        QApplication::setFont(large);
    } else {
        QApplication::setFont(savedFont_);
    }
    const double scale = on ? 1.6 : 1.0;
    scene_->setLineScale(scale);
    charts_->setPresentationScale(scale);  // 1: the charts' own fonts and pens again
    if (!on) {
        // QChartView sets its minimum size to its chart's on every resize but only ever grows it
        // (Qt 6.4), so the large fonts' minimum would outlive presentation mode and keep the
        // charts dock taller than it was. Cleared here, the next resize sets the chart's own again.
        for (QChartView* view : window_->findChildren<QChartView*>())
            view->setMinimumSize(0, 0);
    }
    presenter_->refreshAll();
    if (on) {
        window_->showFullScreen();
        arrangeDocks();
        return;
    }
    if (savedWindowState_.testFlag(Qt::WindowMaximized))
        window_->showMaximized();
    else
        window_->showNormal();
    if (!savedWindowState_.testFlag(Qt::WindowMaximized))
        window_->restoreGeometry(savedGeometry_);
    restoreDockMinimums();
    window_->restoreState(savedDocks_);
    // The dock sizes are kept relative to the window: once the window manager has given the
    // window its old size back and the widgets have their normal fonts' size hints (after this
    // event), put them back again, exactly.
    QTimer::singleShot(0, this, [this] {
        // The tab bars of tabbed docks too: their normal font's height, before the sizes.
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        restoreDockMinimums();
        window_->restoreState(savedDocks_);
    });
}

void PresentationMode::restoreDockMinimums() {
    // restoreState() makes a dock a window for a moment, and a window's layout sets its minimum
    // size from its contents' size hints: with the large fonts' hints not yet updated, the
    // charts dock would keep a larger minimum than it had, and come back taller.
    for (const auto& [dock, minimum] : savedDockMinimums_)
        if (dock)
            dock->setMinimumSize(minimum);
}

void PresentationMode::arrangeDocks() {
    QDockWidget *qTable = nullptr, *decision = nullptr, *charts = nullptr;
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>()) {
        const QString name = dock->objectName();
        if (name == "qTableDock")
            qTable = dock;
        else if (name == "decisionDock")
            decision = dock;
        else if (name == "chartsDock")
            charts = dock;
        else
            dock->hide();  // still in the View menu
    }
    if (!qTable || !decision || !charts)
        return;
    for (QDockWidget* dock : {qTable, decision, charts})
        dock->show();
    window_->addDockWidget(Qt::RightDockWidgetArea, qTable);
    window_->splitDockWidget(qTable, decision, Qt::Vertical);
    window_->addDockWidget(Qt::BottomDockWidgetArea, charts);
    const QSize screen = window_->screen() ? window_->screen()->geometry().size() : window_->size();
    // The Q-table whole (its minimum), the rest of the right column for This step; the maze
    // view keeps most of the screen, the charts a third of its height.
    const int rightWidth =
        std::max(qTable->widget()->minimumSizeHint().width() + 16, screen.width() * 2 / 5);
    window_->resizeDocks({qTable}, {rightWidth}, Qt::Horizontal);
    window_->resizeDocks({qTable}, {qTable->widget()->minimumSizeHint().height() + 8},
                         Qt::Vertical);
    window_->resizeDocks({charts}, {screen.height() / 3}, Qt::Vertical);
}

}  // namespace qnav
