// The window fits the screen and no dock is squeezed, on a screen of each size (this replaces the
// test that only sized the window for a screen): CTest runs this program once per screen of
// tests/data/screens (the offscreen platform given that screen: QT_QPA_PLATFORM=offscreen:
// configfile=...). The first window fits the screen; a geometry saved on a larger screen is
// shrunk to fit; in normal and in presentation mode every visible dock lies on the screen, the
// Q-table shows its six rows and no number of the Q-table or the reward tables is cut, wrapped or
// elided; leaving presentation mode gives back the layout it found.
#include "tests/widgets/support/TestSupport.h"
#include "widgets/panels/TableViews.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"
#include "widgets/shell/PresentationMode.h"

#include <QDockWidget>
#include <QGuiApplication>
#include <QHeaderView>
#include <QScreen>
#include <QSettings>
#include <QTableView>
#include <QtTest>

using namespace qnav;

namespace {

QString screenName() {
    const QSize s = QGuiApplication::primaryScreen()->geometry().size();
    return QString("%1x%2").arg(s.width()).arg(s.height());
}

/// Every visible dock lies inside `area` (window coordinates), and its content is not squeezed
/// below what it needs; the tables show their rows and numbers whole (a table longer than
/// kRowsShownWhole scrolls: its current row is in sight). The Q-table has `states` rows.
void expectEverythingReachable(MainWindow& window, const QRect& area, const QString& where,
                               int states = 6) {
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
        if (!dock->isVisible() || dock->visibleRegion().isEmpty())
            continue;  // folded away (View menu) or a tab behind another
        const QRect placed(dock->mapTo(&window, QPoint(0, 0)), dock->size());
        QVERIFY2(area.contains(placed), qPrintable(QString("%1: %2 at %3,%4 %5x%6 is off screen")
                                                       .arg(where, dock->objectName())
                                                       .arg(placed.x())
                                                       .arg(placed.y())
                                                       .arg(placed.width())
                                                       .arg(placed.height())));
        QVERIFY2(dock->widget()->width() >= dock->widget()->minimumSizeHint().width() ||
                     dock->widget()->minimumSizeHint().width() <= 0,
                 qPrintable(where + ": " + dock->objectName() + " is squeezed"));
    }
    for (QTableView* view : window.findChildren<QTableView*>()) {
        if (!view->isVisible() || view->visibleRegion().isEmpty())
            continue;
        const QAbstractItemModel* model = view->model();
        const QAbstractItemView* items = view;  // the size hints are public there
        for (int c = 0; c < model->columnCount(); ++c)
            QVERIFY2(view->columnWidth(c) >= items->sizeHintForColumn(c),
                     qPrintable(QString("%1: %2 column %3 is %4 px, its numbers need %5")
                                    .arg(where, view->objectName())
                                    .arg(c)
                                    .arg(view->columnWidth(c))
                                    .arg(items->sizeHintForColumn(c))));
        for (int r = 0; r < model->rowCount(); ++r)
            QVERIFY2(view->rowHeight(r) >= items->sizeHintForRow(r),
                     qPrintable(QString("%1: %2 row %3 is shorter than its text (wrapped)")
                                    .arg(where, view->objectName())
                                    .arg(r)));
        if (model->rowCount() > kRowsShownWhole)
            continue;  // it scrolls (below, for the Q-table)
        const int last = model->rowCount() - 1;
        QVERIFY2(
            view->rowViewportPosition(last) + view->rowHeight(last) <= view->viewport()->height(),
            qPrintable(where + ": the last row of " + view->objectName() + " is cut off"));
    }
    auto* qTable = window.findChild<QTableView*>("qTableView");
    QVERIFY2(qTable && qTable->isVisible() && !qTable->visibleRegion().isEmpty(),
             qPrintable(where + ": the Q-table is not shown"));
    QCOMPARE(qTable->model()->rowCount(), states);
    if (states > kRowsShownWhole) {
        const int current = window.controller()->simulation().currentState();
        const int top = qTable->rowViewportPosition(current);
        QVERIFY2(
            top >= 0 && top + qTable->rowHeight(current) <= qTable->viewport()->height(),
            qPrintable(
                QString("%1: the current state's row %2 is out of sight").arg(where).arg(current)));
    }
}

/// Where each dock is and whether it shows: the layout as the user sees it (a dock behind
/// another's tab is only said to be there: Qt sizes it when its tab is chosen).
QStringList dockRects(MainWindow& window) {
    QStringList out;
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
        if (!dock->isVisible()) {
            out << dock->objectName() + " hidden";
            continue;
        }
        if (dock->visibleRegion().isEmpty()) {
            out << dock->objectName() + " behind a tab";
            continue;
        }
        const QRect r(dock->mapTo(&window, QPoint(0, 0)), dock->size());
        out << QString("%1 shown %2,%3 %4x%5")
                   .arg(dock->objectName())
                   .arg(r.x())
                   .arg(r.y())
                   .arg(r.width())
                   .arg(r.height());
    }
    out.sort();
    return out;
}

}  // namespace

class ScreenFitTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QSettings().clear();
        qInfo("screen %s", qPrintable(screenName()));
    }

    void theWindowAndEveryModeFitTheScreen() {
        const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.controller()->runSteps(150);
        QCoreApplication::processEvents();
        const QString where = screenName();
        QVERIFY2(available.contains(window.frameGeometry()),
                 qPrintable(QString("%1: the first window is %2x%3")
                                .arg(where)
                                .arg(window.frameGeometry().width())
                                .arg(window.frameGeometry().height())));
        expectEverythingReachable(window, window.rect(), where + " normal");

        const QStringList normalDocks = dockRects(window);
        const QRect normalGeometry = window.geometry();
        window.presentationMode()->setOn(true);
        QCoreApplication::processEvents();
        QCOMPARE(window.geometry().size(),
                 QGuiApplication::primaryScreen()->geometry().size());  // full screen
        expectEverythingReachable(window, window.rect(), where + " presentation");
        window.presentationMode()->setOn(false);
        QCoreApplication::processEvents();
        // The same size; the offscreen platform may put it a title bar lower (it has no frames).
        QCOMPARE(window.geometry().size(), normalGeometry.size());
        QVERIFY(available.contains(window.frameGeometry()));
        // Every dock where it was, the same size (the fonts and pens: PresentationModeTest).
        QCOMPARE(dockRects(window), normalDocks);
        expectEverythingReachable(window, window.rect(), where + " after presentation");
        window.files()->setAsksBeforeDiscardingRun(false);  // the run's question: UnsavedRunTest
        window.close();  // saves its geometry and layout, as a user's session does
    }

    void aLongQTableScrollsAndTheWindowStillFitsInEveryMode() {
        // The binned encoding's 60 states: the table scrolls and follows the current state,
        // and neither it nor the charts' note for that many states widens the window.
        MainWindow window;
        window.files()->setAsksBeforeDiscardingRun(false);
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        SimulationParams params = window.controller()->params();
        params.encoding = StateEncoding::Binned;
        window.controller()->setParams(params);
        window.controller()->resetLearning();
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.controller()->runSteps(60);
        QCoreApplication::processEvents();
        const QString where = screenName() + " binned";
        expectEverythingReachable(window, window.rect(), where + " normal", kBinnedStateCount);
        window.presentationMode()->setOn(true);
        QCoreApplication::processEvents();
        QCOMPARE(window.geometry().size(), QGuiApplication::primaryScreen()->geometry().size());
        expectEverythingReachable(window, window.rect(), where + " presentation",
                                  kBinnedStateCount);
        window.presentationMode()->setOn(false);
        QCoreApplication::processEvents();
    }

    void aGeometrySavedOnALargerScreenIsShrunkToFit() {
        {
            MainWindow big;
            big.show();
            big.resize(3000, 2000);  // a 4K monitor's window
            QSettings().setValue(settings_keys::kGeometry, big.saveGeometry());
            QSettings().setValue(settings_keys::kWindowState, big.saveState());
        }
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCoreApplication::processEvents();
        const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
        QVERIFY2(available.contains(window.frameGeometry()),
                 qPrintable(QString("%1: the restored window is %2x%3")
                                .arg(screenName())
                                .arg(window.frameGeometry().width())
                                .arg(window.frameGeometry().height())));
        expectEverythingReachable(window, window.rect(), screenName() + " restored");
    }
};

QTEST_MAIN(ScreenFitTest)
#include "ScreenFitTest.moc"
