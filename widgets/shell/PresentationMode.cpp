#include "widgets/shell/PresentationMode.h"

#include "widgets/charts/HistoryCharts.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/session/LiveView.h"

#include <QApplication>
#include <QDockWidget>
#include <QMainWindow>
#include <QScreen>
#include <QTimer>

#include <algorithm>

namespace qnav {

PresentationMode::PresentationMode(QMainWindow* window, MazeScene* scene, HistoryCharts* charts,
                                   LiveView* liveView)
    : QObject(window), window_(window), scene_(scene), charts_(charts), liveView_(liveView) {}

void PresentationMode::setOn(bool on) {
    if (on == on_)
        return;
    on_ = on;
    if (on) {
        savedFont_ = QApplication::font();
        savedWindowState_ = window_->windowState();
        savedDocks_ = window_->saveState();
        savedGeometry_ = window_->saveGeometry();
        QFont large = savedFont_;
        large.setPointSizeF(14.0);
        QApplication::setFont(large);
    } else {
        QApplication::setFont(savedFont_);
    }
    const double scale = on ? 1.6 : 1.0;
    scene_->setLineScale(scale);
    charts_->setPresentationScale(scale);  // 1: the charts' own fonts and pens again
    liveView_->refreshAll();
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
    window_->restoreState(savedDocks_);
    // The dock sizes are kept relative to the window: once the window manager has given the
    // window its old size back (after this event), put them back again, exactly.
    QTimer::singleShot(0, window_,
                       [window = window_, docks = savedDocks_] { window->restoreState(docks); });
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
