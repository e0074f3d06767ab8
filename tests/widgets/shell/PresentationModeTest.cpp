// Presentation mode: full screen, larger fonts and thicker lines; and back to exactly the fonts,
// lines and window state it found.
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/AllActionValuesChart.h"
#include "widgets/charts/ChosenStatesChart.h"
#include "widgets/charts/HistoryCharts.h"
#include "widgets/panels/ChartsPanel.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"
#include "widgets/shell/PresentationMode.h"

#include <QAction>
#include <QApplication>
#include <QChart>
#include <QLineSeries>
#include <QtTest>

using namespace qnav;

namespace {

/// Every font and pen presentation mode changes, as they are now.
struct Looks {
    QFont application;
    std::vector<QFont> chartFonts;
    std::vector<double> penWidths;
    bool operator==(const Looks&) const = default;

    static Looks of(const HistoryCharts& charts) {
        Looks looks;
        looks.application = QApplication::font();
        for (int f = 0; f < HistoryCharts::kFigureCount; ++f) {
            const QChart* chart = charts.chart(static_cast<HistoryCharts::Figure>(f));
            looks.chartFonts.push_back(chart->titleFont());
            looks.chartFonts.push_back(chart->legend()->font());
            for (const QAbstractAxis* axis : chart->axes()) {
                looks.chartFonts.push_back(axis->labelsFont());
                looks.chartFonts.push_back(axis->titleFont());
            }
            for (const QAbstractSeries* series : chart->series())
                if (const auto* line = qobject_cast<const QLineSeries*>(series))
                    looks.penWidths.push_back(line->pen().widthF());
        }
        return looks;
    }
};

QAction* presentationAction(const MainWindow& window) {
    for (QAction* action : window.findChildren<QAction*>())
        if (action->text() == "&Presentation mode")
            return action;
    return nullptr;
}

}  // namespace

class PresentationModeTest : public QObject {
    Q_OBJECT
  private slots:
    void onIsFullScreenWithLargerFontsAndThickerLines() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.controller()->runSteps(50);
        PresentationMode* mode = window.presentationMode();
        QVERIFY(!mode->isOn());
        HistoryCharts* charts = window.chartsPanel()->charts();
        QAction* action = presentationAction(window);
        QVERIFY(action);
        action->trigger();
        QVERIFY(mode->isOn());
        QVERIFY(window.isFullScreen());
        QCOMPARE(QApplication::font().pointSizeF(), 14.0);
        QCOMPARE(charts->chart(HistoryCharts::Figure::Actions)->titleFont().pointSizeF(),
                 11.0 * 1.6);
        QCOMPARE(charts->allActionValuesChart()->series(0, 0)->pen().widthF(), 2.0);
        auto* chosen =
            qobject_cast<QLineSeries*>(charts->chosenStatesChart()->chart()->series().front());
        QCOMPARE(chosen->pen().widthF(), 2.0 * 1.6);
        action->trigger();
        QVERIFY(!mode->isOn());
        QVERIFY(!window.isFullScreen());
    }

    void offRestoresExactlyWhatOnFound() {
        const QFont before = QApplication::font();
        QFont own = before;
        own.setPointSizeF(10.5);  // not the 9 pt a reset to a default would give
        QApplication::setFont(own);
        {
            MainWindow window;
            QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                             OnFailure::Quiet));
            window.showMaximized();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            window.controller()->runSteps(50);
            HistoryCharts* charts = window.chartsPanel()->charts();
            const Looks found = Looks::of(*charts);
            QAction* action = presentationAction(window);
            action->trigger();
            QVERIFY(!(Looks::of(*charts) == found));
            action->trigger();
            QVERIFY(Looks::of(*charts) == found);
            QCOMPARE(QApplication::font(), own);
            QVERIFY(window.isMaximized());
            // Twice over: the same again.
            action->trigger();
            action->trigger();
            QVERIFY(Looks::of(*charts) == found);
        }
        QApplication::setFont(before);
    }
};

QTEST_MAIN(PresentationModeTest)
#include "PresentationModeTest.moc"
