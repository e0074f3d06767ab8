// Issue 10, points 1-2, from widget geometry: laid out for 1024x768, 1366x768 and 1920x1080, the
// window's docks lie inside it, the Q-table shows all six rows, and no number in the Q-table or
// the reward tables is narrower than its text (wrapped or elided).
#include "tests/widgets/TestSupport.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"

#include <QDockWidget>
#include <QHeaderView>
#include <QTableView>
#include <QtTest>

using namespace qnav;

namespace {

/// Every cell of `view` is as wide as its contents, and every row is inside the viewport.
void expectWholeTable(const QTableView* view, const QString& where) {
    const QAbstractItemModel* model = view->model();
    const QAbstractItemView* items = view;
    for (int c = 0; c < model->columnCount(); ++c)
        QVERIFY2(view->columnWidth(c) >= items->sizeHintForColumn(c),
                 qPrintable(QString("%1: %2 column %3 is %4 px, its numbers need %5")
                                .arg(where, view->objectName())
                                .arg(c)
                                .arg(view->columnWidth(c))
                                .arg(items->sizeHintForColumn(c))));
    const int last = model->rowCount() - 1;
    QVERIFY2(view->rowViewportPosition(last) + view->rowHeight(last) <= view->viewport()->height(),
             qPrintable(where + ": the last row of " + view->objectName() + " is cut off"));
}

}  // namespace

class WindowGeometryTest : public QObject {
    Q_OBJECT
  private slots:
    void everyDockIsWholeOnEachScreenSize_data() {
        QTest::addColumn<QSize>("screen");
        QTest::newRow("1024x768") << QSize(1024, 768);
        QTest::newRow("1366x768") << QSize(1366, 768);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }

    void everyDockIsWholeOnEachScreenSize() {
        QFETCH(QSize, screen);
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr, true));
        // The available area of such a screen: less a task bar and the window's title bar.
        const QSize client(screen.width(), screen.height() - 60);
        window.arrangeDocksFor(client);
        window.resize(client);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.controller()->runSteps(150);
        QCoreApplication::processEvents();
        const QString where = QTest::currentDataTag();
        QVERIFY2(window.width() <= client.width() && window.height() <= client.height(),
                 qPrintable(QString("%1: the window is %2x%3")
                                .arg(where)
                                .arg(window.width())
                                .arg(window.height())));
        const QRect inside = window.rect();
        for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
            if (!dock->isVisible() || dock->visibleRegion().isEmpty())
                continue;  // hidden, or a tab behind another (one click away)
            const QRect placed(dock->mapTo(&window, QPoint(0, 0)), dock->size());
            QVERIFY2(inside.contains(placed),
                     qPrintable(where + ": " + dock->objectName() + " reaches outside"));
            QVERIFY2(dock->widget()->width() >= dock->widget()->minimumSizeHint().width() ||
                         dock->widget()->minimumSizeHint().width() <= 0,
                     qPrintable(where + ": " + dock->objectName() + " is squeezed"));
        }
        auto* qTable = window.findChild<QTableView*>("qTableView");
        QVERIFY(qTable && qTable->isVisible());
        QCOMPARE(qTable->model()->rowCount(), 6);
        expectWholeTable(qTable, where);
        for (QTableView* view : window.findChildren<QTableView*>())
            if (view != qTable && view->isVisible() && !view->visibleRegion().isEmpty())
                expectWholeTable(view, where);
    }
};

QTEST_MAIN(WindowGeometryTest)
#include "WindowGeometryTest.moc"
