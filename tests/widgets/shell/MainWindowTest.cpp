// The whole window: every panel shows, Fig. 11 follows its state pickers, the timeline scrubs,
// and dragging across a chart zooms into those steps.
#include "core/formats/QTableFiles.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/AllActionValuesChart.h"
#include "widgets/charts/ChosenStatesChart.h"
#include "widgets/charts/HistoryCharts.h"
#include "widgets/charts/PlotLineLayer.h"
#include "widgets/charts/StepRangeChartView.h"
#include "widgets/panels/ChartsPanel.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/PolicyOverlay.h"
#include "widgets/session/RunPresenter.h"
#include "widgets/session/RunTimeline.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"

#include <QChart>
#include <QComboBox>
#include <QLabel>
#include <QRegularExpression>
#include <QTableView>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QToolButton>
#include <QValueAxis>
#include <QtTest>

using namespace qnav;

class MainWindowTest : public QObject {
    Q_OBJECT
  private slots:
    void aHugeFiniteQValueLeavesTheWindowItsWidth() {
        QTemporaryDir dir;
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.resize(1200, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.findChild<QAction*>("showPolicyOnRobot")->setChecked(true);  // the card too
        window.controller()->runSteps(20);
        window.prepareForScreenshot();
        QCoreApplication::processEvents();
        const int width = window.width();

        // A table as File > Import Q-table reads it, every value near the largest double.
        const Simulation& sim = window.controller()->simulation();
        QTable huge = sim.qTable();
        double sign = 1.0;
        for (int s = 0; s < huge.stateCount(); ++s)
            for (Action a : kLearnedActions) {
                huge.setValue(s, a, sign * 1.7e308);
                sign = -sign;
            }
        const QString file = dir.filePath("huge.csv");
        {
            QFile out(file);
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write(QByteArray::fromStdString(qTableCsv(huge, sim.encoder())));
        }
        QString error;
        if (!window.files()->importQTable(file, &error, OnFailure::Quiet))
            // Refused at import: a run with extreme parameters can still reach such values.
            window.controller()->simulation().setQTable(huge);
        window.controller()->runSteps(5);  // This step, the card and the charts see them
        window.prepareForScreenshot();
        QCoreApplication::processEvents();

        QCOMPARE(window.width(), width);
        auto* table = window.findChild<QTableView*>("qTableView");
        for (int column = 0; column < table->model()->columnCount(); ++column)
            QVERIFY2(table->columnWidth(column) < 160,
                     qPrintable(
                         QString("column %1: %2 px").arg(column).arg(table->columnWidth(column))));
        QVERIFY2(table->model()->index(0, 0).data().toString().contains("e+308"),
                 qPrintable(table->model()->index(0, 0).data().toString()));
        static const QRegularExpression longNumber(QStringLiteral("\\d{12}"));
        const QString thisStep = window.findChild<QTextBrowser*>("decisionText")->toPlainText();
        QVERIFY2(!thisStep.contains(longNumber), qPrintable(thisStep));
        for (QGraphicsItem* item : window.mazeScene()->items())
            if (auto* card = dynamic_cast<ActionValueCard*>(item))
                QVERIFY2(card->boundingRect().width() < 200, qPrintable(card->lines().join(" | ")));
        for (QValueAxis* axis : window.findChildren<QValueAxis*>())
            QVERIFY(std::isfinite(axis->min()) && std::isfinite(axis->max()));
    }

    void runLiveForPausesAfterItsTimeAndSaysSo() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QSignalSpy ended(&window, &MainWindow::liveRunEnded);
        window.runLiveFor(0.4);
        QVERIFY(window.controller()->isRunning());
        QVERIFY(ended.wait(10000));
        QVERIFY(!window.controller()->isRunning());
        QVERIFY(window.isVisible());  // the window stays for the user
        const QString said = window.findChild<QLabel*>("statusMessage")->text();
        QVERIFY2(said.contains("paused"), qPrintable(said));
        // Closed while it runs (no nested event loop holds the program): the run stops.
        window.files()->setAsksBeforeDiscardingRun(false);
        window.runLiveFor(30);
        QVERIFY(window.close());
        QVERIFY(!window.controller()->isRunning());
    }

    void theWindowShowsEverything() {
        MainWindow window;
        window.resize(1500, 950);
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        window.controller()->runSteps(120);
        window.prepareForScreenshot();
        QCoreApplication::processEvents();
        const QPixmap shot = window.grab();
        QCOMPARE(shot.size(), window.size());
        QVERIFY(window.findChild<QWidget*>("qTableView")->isVisible());
        QVERIFY(window.findChild<QWidget*>("chartTabs")->isVisible());
        QCOMPARE(window.presenter()->series().stepCount(), std::size_t(120));
        // Fig. 11 follows the states picked above it ([2 3 1] and [2 1 3] by default).
        const auto boxes = window.findChildren<QComboBox*>("chosenStateBox");
        QCOMPARE(boxes.size(), 2);
        QCOMPARE(boxes[0]->currentText(), QString("[2 3 1]"));
        QCOMPARE(boxes[1]->currentText(), QString("[2 1 3]"));
        boxes[1]->setCurrentIndex(0);
        QCOMPARE(window.chartsPanel()->charts()->chosenStatesChart()->chosenStates(),
                 (std::vector<int>{3, 0}));
        // Scrubbing back shows an earlier step; Live returns.
        window.timeline()->showStep(10);
        QVERIFY(window.timeline()->replaying());
        window.timeline()->goLive();
        QVERIFY(!window.timeline()->replaying());
    }

    void helpListsTheKeysAndAboutTheVersionAndThePaper() {
        QApplication::setApplicationVersion("9.8.7");
        MainWindow window;
        const QString keys = window.shortcutsHtml();
        for (const char* key : {"Space", "N", "F1", "F11", "Ctrl+Y", "Ctrl+Z", "Ctrl+S", "Left"})
            QVERIFY2(keys.contains(QString(">%1<").arg(key)) ||
                         keys.contains(QString(">%1,").arg(key)) ||
                         keys.contains(QString(", %1<").arg(key)),
                     qPrintable(QString("%1 is not in the shortcut list").arg(key)));
        const QString about = window.aboutHtml();
        QVERIFY(about.contains("QNav 9.8.7"));
        QVERIFY(about.contains("A Reinforcement Learning Based Robotic Navigation System"));
    }

    void theSpeedAsFastAsPossibleIsNotWhereTheNextSessionStarts() {
        const int fastest = static_cast<int>(SimulationController::speeds().size()) - 1;
        {
            MainWindow window;
            window.controller()->setSpeedIndex(fastest);
            window.close();  // saves the settings
        }
        MainWindow next;
        QCOMPARE(next.controller()->speedIndex(), fastest - 1);
    }

    void draggingAcrossAChartZoomsIntoThoseSteps() {
        MainWindow window;
        window.resize(1500, 950);
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.controller()->setPauseAtEpisodeEnd(false);
        window.controller()->runSteps(4000);
        window.presenter()->refreshChartsNow();
        QCoreApplication::processEvents();
        StepRangeChartView* view = nullptr;
        for (auto* v : window.findChildren<StepRangeChartView*>())
            if (v->chart() ==
                window.chartsPanel()->charts()->chart(HistoryCharts::Figure::AllQValues))
                view = v;
        QVERIFY(view);
        QChart* chart = view->chart();
        auto* axis = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).front());
        QVERIFY2(axis->max() >= 4000,
                 qPrintable(QString("axis max %1, steps %2")
                                .arg(axis->max())
                                .arg(window.presenter()->series().stepCount())));
        const QRect plot =
            view->mapFromScene(chart->mapRectToScene(chart->plotArea())).boundingRect();
        const double stepsPerPx = (axis->max() - axis->min()) / plot.width();
        const QPoint from(plot.left() + plot.width() / 4, plot.center().y());
        const QPoint to(plot.left() + plot.width() / 2, plot.center().y());
        const double expectedFirst = axis->min() + (from.x() - plot.left()) * stepsPerPx;
        const double expectedLast = axis->min() + (to.x() - plot.left()) * stepsPerPx;
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, from);
        QTest::mouseMove(view->viewport(), (from + to) / 2);
        QTest::mouseMove(view->viewport(), to);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, to);
        QCoreApplication::processEvents();
        QVERIFY(window.presenter()->series().hasStepWindow());
        QVERIFY2(std::abs(axis->min() - expectedFirst) < stepsPerPx + 2 &&
                     std::abs(axis->max() - expectedLast) < stepsPerPx + 2,
                 qPrintable(QString("%1..%2, expected %3..%4")
                                .arg(axis->min())
                                .arg(axis->max())
                                .arg(expectedFirst)
                                .arg(expectedLast)));
        // The lines hold only the zoomed steps.
        const auto& line =
            window.chartsPanel()->charts()->allActionValuesChart()->layer()->points(0);
        QVERIFY(!line.isEmpty());
        QVERIFY(line.front().x() >= axis->min() && line.back().x() <= axis->max() + 1);
        // The tab bar says so, with the way back.
        QToolButton* zoom = window.chartsPanel()->zoomButton();
        QVERIFY(zoom->isVisible());
        QVERIFY2(zoom->text().contains(QString::number(static_cast<int>(std::ceil(axis->max())))),
                 qPrintable(zoom->text()));
        // A right-click shows the whole run again.
        QTest::mouseClick(view->viewport(), Qt::RightButton, {}, plot.center());
        QCoreApplication::processEvents();
        QVERIFY(!window.presenter()->series().hasStepWindow());
        QVERIFY(axis->min() <= 0 && axis->max() >= 4000);
        QVERIFY(!zoom->isVisible());
        // And the button does too.
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, from);
        QTest::mouseMove(view->viewport(), to);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, to);
        QVERIFY(zoom->isVisible());
        zoom->click();
        QVERIFY(!window.presenter()->series().hasStepWindow());
        QVERIFY(!zoom->isVisible());
    }
};

QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
