// The window as a class sees it on a projector: after every kind of reset
// and a scenario load, what is shown belongs to one moment (the robot's sensing at its start
// pose); replaying a step shows that step in This step, the Q-table, the status bar and a cursor
// on the charts; N and Space during a replay never make a hidden step; a refused Run says why;
// the end of an episode is announced; the run keys work again after editing a field.
#include "core/config/Scenarios.h"
#include "core/robot/AmigoBot.h"
#include "core/runner/QTableCursor.h"
#include "tests/widgets/support/ShownStep.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/HistoryChart.h"
#include "widgets/charts/HistoryCharts.h"
#include "widgets/panels/ActionValueTableModel.h"
#include "widgets/panels/ChartsPanel.h"
#include "widgets/panels/DecisionText.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/RobotItem.h"
#include "widgets/session/RunPresenter.h"
#include "widgets/session/RunTimeline.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/ClassroomMenus.h"
#include "widgets/shell/MainWindow.h"
#include "widgets/shell/Translations.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTextDocument>
#include <QValueAxis>
#include <QtTest>

using namespace qnav;

namespace {

QString textOf(MainWindow& window, const char* name) {
    auto* label = window.findChild<QLabel*>(name);
    return label ? label->text() : QString();
}

QString plainText(const QString& html) {
    QTextDocument doc;
    doc.setHtml(html);
    return doc.toPlainText();
}

QAction* actionWithShortcut(MainWindow& window, const QKeySequence& keys) {
    for (QAction* a : window.findChildren<QAction*>())
        if (a->shortcut() == keys)
            return a;
    return nullptr;
}

/// Everything shown at a reset is the simulation's sensing at the start pose, and nothing is
/// explained as decided.
void expectOneMomentAtTheStart(MainWindow& window, const char* after) {
    const Simulation& sim = window.controller()->simulation();
    const Pose2 start = sim.maze().start.pose();
    QVERIFY2(sim.robotPose().positionM == start.positionM, after);
    const SonarScan& sensed = sim.currentScan();
    QVERIFY2(sensed.grouped().minimumMm() > 0.0, after);  // sensed, not an empty reading
    const RobotSnapshot& drawn = window.mazeScene()->robot()->snapshot();
    QVERIFY2(drawn.pose.positionM == start.positionM, after);
    // The rear units too once the simulation reads them; before, the window draws them from the
    // same pose (they are never noisy).
    const std::size_t compared = sensed.rearScanned ? sensed.units.size() : amigo::kFrontSonarCount;
    for (std::size_t u = 0; u < compared; ++u) {
        QVERIFY2(drawn.scan.units[u].rangeMm == sensed.units[u].rangeMm, after);
        QVERIFY2(drawn.scan.units[u].rayRangeMm == sensed.units[u].rayRangeMm, after);
    }
    QVERIFY2(drawn.scan.rearScanned, after);
    const int state = sim.encoder().encode(sensed.grouped());
    QCOMPARE(window.actionValueModel()->snapshot().currentState, state);
    const QString label = QString::fromStdString(stateVectorText(sim.encoder().label(state)));
    QVERIFY2(textOf(window, "statusText").contains("state " + label),
             qPrintable(QString(after) + ": " + textOf(window, "statusText")));
    const QString explained = window.findChild<QTextBrowser*>("decisionText")->toPlainText();
    QVERIFY2(explained.contains("no decision yet") && explained.contains(label),
             qPrintable(QString(after) + ": " + explained));
}

}  // namespace

class ClassroomWindowTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        // As qnav starts in the C locale: English, with its plural forms ("1 episode done").
        installLanguage(QLocale::c());
    }

    void everyResetShowsTheSensingAtTheStart() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        expectOneMomentAtTheStart(window, "opening a maze");
        window.controller()->runSteps(169);
        window.controller()->resetEpisode();
        expectOneMomentAtTheStart(window, "reset episode");
        window.controller()->runSteps(40);
        window.controller()->resetLearning();
        expectOneMomentAtTheStart(window, "reset learning");
        window.controller()->runSteps(40);
        QString error;
        QVERIFY2(window.classroomMenus()->loadScenario(scenarios().front(), &error),
                 qPrintable(error));
        expectOneMomentAtTheStart(window, "loading a scenario");
    }

    void replayingAStepShowsItEverywhere() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        // The same run made by hand, to know what step 63 was.
        Simulation twin(window.controller()->maze(), window.controller()->params());
        twin.setScanRear(true);
        DecisionDetail detail63;
        SonarScan scan63;
        for (int i = 0; i < 63; ++i) {
            scan63 = twin.currentScan();
            twin.step({}, &detail63);
        }
        window.controller()->runSteps(169);
        window.timeline()->showStep(62);
        QVERIFY(window.timeline()->replaying());
        const QString explained = window.findChild<QTextBrowser*>("decisionText")->toPlainText();
        const QString expected = plainText(decisionHtml(
            detail63, scan63, twin.encoder(), twin.agent().linearFeatures(), twin.params(), 1, 63));
        QVERIFY2(explained.contains(expected), qPrintable(explained));
        QCOMPARE(window.actionValueModel()->snapshot().currentState,
                 static_cast<int>(detail63.record.state));
        QVERIFY2(textOf(window, "statusText").startsWith("Replaying step 63 of 169"),
                 qPrintable(textOf(window, "statusText")));
        QVERIFY(textOf(window, "runIndicator").contains("Replaying step 63"));
        // A cursor line on the step charts at step 63, and on the learning curve at episode 1.
        window.prepareForScreenshot();  // every chart tab drawn, as when each comes into view
        QCoreApplication::processEvents();
        QVERIFY(window.timeline()->replaying());
        HistoryCharts* charts = window.chartsPanel()->charts();
        for (auto figure : {HistoryCharts::Figure::AllQValues, HistoryCharts::Figure::Actions,
                            HistoryCharts::Figure::TauReward}) {
            HistoryChart* chart = charts->figure(figure);
            const auto line = chart->cursorLine();
            const auto* xAxis = qobject_cast<QValueAxis*>(chart->chart()->axes(Qt::Horizontal)[0]);
            QVERIFY2(line.has_value(), qPrintable(QString("figure %1 axis %2..%3 plot %4x%5")
                                                      .arg(int(figure))
                                                      .arg(xAxis->min())
                                                      .arg(xAxis->max())
                                                      .arg(chart->chart()->plotArea().width())
                                                      .arg(chart->chart()->plotArea().height())));
            const auto* axis = qobject_cast<QValueAxis*>(chart->chart()->axes(Qt::Horizontal)[0]);
            const QRectF plot = chart->chart()->plotArea();
            const double step = axis->min() + (line->x1() - plot.left()) / plot.width() *
                                                  (axis->max() - axis->min());
            QVERIFY2(std::abs(step - 63.0) < 1e-6, qPrintable(QString::number(step)));
        }
        // The scan drawn is the one step 63 was decided on.
        const RobotSnapshot& drawn = window.mazeScene()->robot()->snapshot();
        QCOMPARE(drawn.scan.units[2].rangeMm, scan63.units[2].rangeMm);
        // Left / Right step through the history; Live takes the cursor away.
        window.timeline()->previousStep();
        QCOMPARE(window.timeline()->shownStep(), 61);
        window.timeline()->nextStep();
        window.timeline()->nextStep();
        QCOMPARE(window.timeline()->shownStep(), 63);
        window.timeline()->goLive();
        QVERIFY(!charts->figure(HistoryCharts::Figure::AllQValues)->cursorLine().has_value());
    }

    void theGreedyActionAndQRowRideOnTheRobot() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        MazeScene* scene = window.mazeScene();
        QVERIFY(!scene->showsPolicy());  // a toggle, off at first
        QTest::keyClick(&window, Qt::Key_G);
        QVERIFY(scene->showsPolicy());
        QVERIFY(window.findChild<QAction*>("showPolicyOnRobot")->isChecked());
        // The same run made by hand: after 120 steps, the state the robot is in and its row.
        Simulation twin(window.controller()->maze(), window.controller()->params());
        twin.setScanRear(true);
        std::vector<int> stateBefore;
        for (int i = 0; i < 120; ++i) {
            stateBefore.push_back(twin.encoder().encode(twin.currentScan().grouped()));
            twin.step({});
        }
        window.controller()->runSteps(120);
        auto expectedLines = [&](int state, const QTable& q) {
            QStringList lines{"State " +
                              QString::fromStdString(stateVectorText(twin.encoder().label(state)))};
            for (const Action a : kLearnedActions)
                lines << QString("%1  %2%3")
                             .arg(QString::fromStdString(std::string(actionLetter(a))),
                                  QLocale().toString(q.value(state, a), 'f', 2),
                                  q.value(state, a) == q.rowMax(state) ? " \u2605" : "");
            return lines;
        };
        const int now = twin.encoder().encode(twin.currentScan().grouped());
        QCOMPARE(scene->actionValueCard()->lines(), expectedLines(now, twin.qTable()));
        QCOMPARE(window.actionValueModel()->snapshot().currentState, now);  // the same moment
        const Pose2 drawn = scene->robot()->snapshot().pose;
        QVERIFY(
            (scene->actionValueCard()->pos() - QPointF(drawn.positionM.x(), drawn.positionM.y()))
                .manhattanLength() < 0.5);  // beside the robot
        // Replaying step 63 shows the state it was decided in, with the table after it, as the
        // Q-table does.
        window.timeline()->showStep(62);
        const auto& history = window.controller()->simulation().history();
        const QTable after63 = QTableCursor::tableAfter(history, 62);
        QCOMPARE(scene->actionValueCard()->lines(), expectedLines(stateBefore[62], after63));
        QCOMPARE(window.actionValueModel()->snapshot().currentState, stateBefore[62]);
        window.timeline()->goLive();
        QCOMPARE(scene->actionValueCard()->lines(), expectedLines(now, twin.qTable()));
        QTest::keyClick(&window, Qt::Key_G);
        QVERIFY(!scene->showsPolicy());
    }

    void theScenarioFiguresShowTheSameMomentAsTheRest() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.findChild<QAction*>("scenario-wrong-habit")->trigger();
        QCoreApplication::processEvents();
        auto* figures = window.findChild<QLabel*>("scenarioFigures");
        QVERIFY(figures->isVisible() && !figures->visibleRegion().isEmpty());
        QVERIFY2(figures->text().contains("Steps: 0"), qPrintable(figures->text()));
        window.controller()->runSteps(60);  // by hand: every panel at once
        QVERIFY2(figures->text().contains("Steps: 60"), qPrintable(figures->text()));
        QVERIFY(textOf(window, "timelineLabel").contains("60"));
        // Running: the figures come with the charts, never after them.
        window.controller()->setSpeedIndex(1000);  // as fast as possible
        window.controller()->run();
        QTRY_VERIFY(window.controller()->simulation().history().size() > 200);
        window.controller()->pause();
        QCoreApplication::processEvents();
        const auto steps = window.controller()->simulation().history().size();
        QVERIFY2(figures->text().contains(QString("Steps: %1").arg(steps)),
                 qPrintable(figures->text()));
    }

    void scrubbingAnEarlyStepPastTheMemoryBudgetShowsItExactly() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QTemporaryDir store;
        // One chunk of steps in memory: an early step of a long run lives only in the file.
        window.controller()->setHistoryMemoryBudget(
            ChunkedLog<StepRecord>::kChunkSize * sizeof(StepRecord), store.path());
        SimulationParams params = window.controller()->params();
        params.episodes = 200;
        window.controller()->setParams(params);
        window.controller()->resetLearning();
        window.controller()->runSteps(40000);
        const History& history = window.controller()->simulation().history();
        QCOMPARE(history.size(), std::size_t(40000));
        QVERIFY(history.steps().usesStore());
        QVERIFY(history.memoryBytes() < 40000 * sizeof(StepRecord) / 4);  // within the budget
        // The same run made by hand, all in memory: what step 100 was.
        Simulation twin(window.controller()->maze(), params);
        twin.setScanRear(true);
        for (int i = 0; i < 100; ++i)
            twin.step({});
        const StepRecord& recorded = twin.history().steps()[99];
        window.timeline()->showStep(99);
        testing::compareShownStep(window, recorded, twin.qTable());
        if (QTest::currentTestFailed())
            return;
        QVERIFY2(textOf(window, "statusText").startsWith("Replaying step 100 of 40000"),
                 qPrintable(textOf(window, "statusText")));
        window.timeline()->goLive();
    }

    // A run longer than its store (a run of hours, in small): the window goes on without
    // pausing, its oldest steps are let go, and scrubbing to one of them shows it exactly, made
    // again from the run's checkpoints (core/runner/StepRecreator.h).
    void scrubbingAStepTheFullStoreLetGoShowsItExactly() {
        MainWindow window;
        QTemporaryDir store;
        constexpr std::size_t kChunkBytes = ChunkedLog<StepRecord>::kChunkSize * sizeof(StepRecord);
        // Before the maze: its run is made with this store.
        window.controller()->setHistoryMemoryBudget(kChunkBytes, store.path(), 3 * kChunkBytes);
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        SimulationParams params = window.controller()->params();
        params.episodes = 5000;
        window.controller()->setParams(params);
        window.controller()->resetLearning();
        window.controller()->runSteps(60000);
        const History& history = window.controller()->simulation().history();
        QCOMPARE(history.size(), std::size_t(60000));
        QVERIFY(!window.controller()->historyFull());
        QVERIFY(history.stepsLetGo() > 40000);
        QVERIFY(history.firstStoredStep() > 40000);
        Simulation twin(window.controller()->maze(), params);
        twin.setScanRear(true);
        for (int i = 0; i < 30000; ++i)
            twin.step({});
        for (const int index : {99, 29999}) {
            const StepRecord& recorded = twin.history().steps()[static_cast<std::size_t>(index)];
            window.timeline()->showStep(index);
            testing::compareShownStep(
                window, recorded,
                QTableCursor::tableAfter(twin.history(), static_cast<std::size_t>(index)));
            if (QTest::currentTestFailed())
                return;
            const QString expected = QString("Replaying step %1 of 60000").arg(index + 1);
            QVERIFY2(textOf(window, "statusText").startsWith(expected),
                     qPrintable(textOf(window, "statusText")));
        }
        window.timeline()->goLive();
        // And the run goes on where it was.
        window.controller()->runSteps(10);
        QCOMPARE(history.size(), std::size_t(60010));
        QVERIFY(!window.controller()->historyFull());
    }

    void theRunKeysNeverMakeAHiddenStepDuringAReplay() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        window.controller()->runSteps(50);
        window.timeline()->showStep(10);
        QTest::keyClick(&window, Qt::Key_N);
        QCOMPARE(window.controller()->simulation().history().size(), std::size_t(50));
        QCOMPARE(window.timeline()->shownStep(), 11);  // N acts on the replay
        window.timeline()->showStep(49);
        QTest::keyClick(&window, Qt::Key_N);  // after the last: back to live, said so
        QCOMPARE(window.controller()->simulation().history().size(), std::size_t(50));
        QVERIFY(!window.timeline()->replaying());
        QVERIFY(window.presenter()->messageText().contains("back to live"));
        QTest::keyClick(&window, Qt::Key_Left);
        QCOMPARE(window.timeline()->shownStep(), 49);
        QTest::keyClick(&window, Qt::Key_Space);  // leaves the replay and runs, said so
        QVERIFY(!window.timeline()->replaying());
        QVERIFY(window.controller()->isRunning());
        QVERIFY(window.presenter()->messageText().contains("back to live"));
        QVERIFY(textOf(window, "runIndicator").contains("Running"));
        QTest::keyClick(&window, Qt::Key_Space);
        QVERIFY(!window.controller()->isRunning());
        QVERIFY(textOf(window, "runIndicator").contains("Paused"));
        QVERIFY(!textOf(window, "statusText").contains("decisions/s"));
    }

    void aRefusedRunSaysWhyAndLeavesTheButtonUp() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        window.controller()->setRunBlocker("wall 3 is zero-length");
        QTest::keyClick(&window, Qt::Key_Space);
        QVERIFY(!window.controller()->isRunning());
        QVERIFY(window.presenter()->messageText().contains("Cannot run: wall 3 is zero-length"));
        QVERIFY(!actionWithShortcut(window, QKeySequence(Qt::Key_Space))->isChecked());
        QVERIFY(textOf(window, "statusMessage") == window.presenter()->messageText());
        QVERIFY(window.findChild<QLabel*>("statusMessage")->isVisible());
    }

    void theEndOfAnEpisodeIsAnnounced() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        SimulationParams p = window.controller()->params();
        p.maxSteps = 30;
        window.controller()->setParams(p);
        window.controller()->resetLearning();
        window.controller()->runSteps(100);
        QVERIFY2(window.presenter()->messageText().contains(
                     "Episode 1: step limit reached (30 steps). 1 episode done; paused. "
                     "Space runs episode 2."),
                 qPrintable(window.presenter()->messageText()));
    }

    void theRunKeysWorkAfterEditingAField() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        auto* eta = window.findChild<QDoubleSpinBox*>("param_eta");
        QVERIFY(eta);
        auto* etaText = eta->findChild<QLineEdit*>();
        QVERIFY(etaText);
        eta->setFocus();
        QVERIFY(eta->hasFocus());
        etaText->selectAll();
        QTest::keyClicks(etaText, "0.3");
        QTest::keyClick(etaText, Qt::Key_Return);
        QCOMPARE(window.controller()->params().eta, 0.3);
        QVERIFY(!eta->hasFocus());
        QTest::keyClick(&window, Qt::Key_N);
        QCOMPARE(window.controller()->simulation().history().size(), std::size_t(1));
        // Esc puts the value back and gives the keys back too.
        eta->setFocus();
        etaText->selectAll();
        QTest::keyClicks(etaText, "0.9");
        QTest::keyClick(etaText, Qt::Key_Escape);
        QCOMPARE(window.controller()->params().eta, 0.3);
        QCOMPARE(eta->value(), 0.3);
        QVERIFY(!eta->hasFocus());
        QTest::keyClick(&window, Qt::Key_N);
        QCOMPARE(window.controller()->simulation().history().size(), std::size_t(2));
    }
};

QTEST_MAIN(ClassroomWindowTest)
#include "ClassroomWindowTest.moc"
