// The GUI's simulation driver: run, pause, step, resets, speeds, frame budget, animation.
#include "widgets/session/SimulationController.h"

#include "tests/widgets/support/TestSupport.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace qnav;

class SimulationControllerTest : public QObject {
    Q_OBJECT
  private:
    static constexpr std::size_t kChunkBytes =
        ChunkedLog<StepRecord>::kChunkSize * sizeof(StepRecord);
    /// A long run on the spiral whose history file holds three chunks of steps, `residentChunks`
    /// of them in memory.
    static void onTheSpiralWithAStoreOfThreeChunks(SimulationController& c, const QString& folder,
                                                   std::size_t residentChunks) {
        SimulationParams p;
        p.episodes = 100000;
        c.setParams(p);
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.setHistoryMemoryBudget(residentChunks * kChunkBytes, folder, 3 * kChunkBytes);
    }

  private slots:
    void runPauseAndToggle() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        QSignalSpy running(&c, &SimulationController::runningChanged);
        c.run();
        QVERIFY(c.isRunning());
        c.run();  // no second signal
        c.pause();
        QVERIFY(!c.isRunning());
        c.toggleRun();
        QVERIFY(c.isRunning());
        c.toggleRun();
        QCOMPARE(running.count(), 4);
        QCOMPARE(running.at(0).at(0).toBool(), true);
        QCOMPARE(running.at(1).at(0).toBool(), false);
    }

    void stepMakesExactlyOneDecisionAndPauses() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.run();
        QSignalSpy stepped(&c, &SimulationController::stepped);
        c.stepOnce();
        QVERIFY(!c.isRunning());
        QCOMPARE(c.simulation().history().size(), std::size_t(1));
        QCOMPARE(stepped.count(), 1);
        QVERIFY(c.hasDecision());
        c.stepOnce();
        c.stepOnce();
        QCOMPARE(c.simulation().history().size(), std::size_t(3));
        QCOMPARE(c.lastDecision().record.xM, c.simulation().history().steps().back().xM);
    }

    void runningWalksTheSameSequenceAsTheCore() {
        // A run driven frame by frame gives exactly the steps of a plain core run.
        SimulationParams params;
        params.seed = 11;
        SimulationController c;
        c.setParams(params);
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.setSpeedIndex(static_cast<int>(SimulationController::speeds().size()) -
                        1);  // as fast as possible
        while (c.simulation().history().size() < 150)
            c.advanceFrame(0.016);
        Simulation reference(testing::bundledMaze(), params);
        for (std::size_t i = 0; i < c.simulation().history().size(); ++i) {
            const StepRecord r = reference.step();
            const StepRecord& g = c.simulation().history().steps()[i];
            QCOMPARE(g.xM, r.xM);
            QCOMPARE(g.update, r.update);
            QCOMPARE(int(g.action), int(r.action));
        }
    }

    void realTimeSpeedAnimatesSubsteps() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.setSpeedIndex(2);  // 1x real time
        QCOMPARE(SimulationController::speeds()[2], 1.0);
        const Pose2 start = c.displayPose();
        c.advanceFrame(0.05);  // 50 ms of a move of 0.2 to 0.3 s
        QCOMPARE(c.simulation().history().size(), std::size_t(1));
        const Pose2 mid = c.displayPose();
        const Pose2 end = c.simulation().robotPose();
        // Mid-move: not yet where the move ends (unless the move was blocked at once).
        if (!c.lastDecision().record.has(StepRecord::kCollided))
            QVERIFY((mid.positionM - end.positionM).norm() +
                        std::abs(mid.headingRad - end.headingRad) >
                    1e-4);
        // And it has moved on from the start, or is at it while turning.
        QVERIFY((mid.positionM - start.positionM).norm() +
                    std::abs(mid.headingRad - start.headingRad) >
                1e-6);
        // After enough frames the move has played out and the next decisions follow.
        for (int i = 0; i < 40; ++i)
            c.advanceFrame(0.016);
        QVERIFY(c.simulation().history().size() >= 2);
    }

    void fastestSpeedRunsManyDecisionsPerFrame() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.setSpeedIndex(static_cast<int>(SimulationController::speeds().size()) - 1);
        c.advanceFrame(0.016);
        // One frame's budget holds many decisions at ~20 us each; not a timing assertion:
        // only that the frame ran whole decisions without animation.
        QVERIFY(c.simulation().history().size() >= 1);
        QCOMPARE(c.displayPose().positionM, c.simulation().robotPose().positionM);
    }

    void theSimulationBudgetShrinksWhenTheViewsCostMore() {
        using C = SimulationController;
        QCOMPARE(C::frameBudgetFor(0.0), double(C::kFrameBudgetMs));
        QCOMPARE(C::frameBudgetFor(5.0), double(C::kFrameBudgetMs));  // 6 + 5 under 12
        QCOMPARE(C::frameBudgetFor(8.0), C::kFrameTargetMs - 8.0);
        QCOMPARE(C::frameBudgetFor(8.0), 4.0);
        QCOMPARE(C::frameBudgetFor(40.0), C::kMinFrameBudgetMs);
        SimulationController c;
        QCOMPARE(c.frameBudgetMs(), double(C::kFrameBudgetMs));
        for (int i = 0; i < 40; ++i)
            c.reportRepaintMs(9.0);  // a full-screen repaint, say
        QVERIFY(c.frameBudgetMs() < 3.5 && c.frameBudgetMs() > 2.5);
        c.reportRepaintMs(-1.0);  // nonsense is ignored
        QVERIFY(c.frameBudgetMs() < 3.5);
        for (int i = 0; i < 40; ++i)
            c.reportRepaintMs(2.0);
        QCOMPARE(c.frameBudgetMs(), double(C::kFrameBudgetMs));
    }

    void resetsKeepOrClearTheQTable() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.runSteps(60);
        const auto learned = c.simulation().qTable();
        QVERIFY(learned != QTable(6));
        c.resetEpisode();
        QCOMPARE(c.simulation().qTable(), learned);
        QCOMPARE(c.simulation().stepInEpisode(), 0);
        QSignalSpy reset(&c, &SimulationController::learningReset);
        c.resetLearning();
        QCOMPARE(reset.count(), 1);
        QCOMPARE(c.simulation().qTable(), QTable(6));
        QCOMPARE(c.simulation().history().size(), std::size_t(0));
    }

    void paramsNeedingResetArePending() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        SimulationParams p = c.params();
        p.eta = 0.3;  // acts at once
        c.setParams(p);
        QVERIFY(c.pendingKeys(ParamTiming::AfterReset).empty());
        QCOMPARE(c.simulation().params().eta, 0.3);
        p.seed = 99;  // needs a reset
        c.setParams(p);
        QVERIFY(!c.pendingKeys(ParamTiming::AfterReset).empty());
        c.resetLearning();
        QVERIFY(c.pendingKeys(ParamTiming::AfterReset).empty());
        QCOMPARE(c.simulation().params().seed, std::uint64_t(99));
    }

    void aRunBlockerStopsRunning() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        QSignalSpy message(&c, &SimulationController::message);
        c.setRunBlocker("the maze has errors");
        c.run();
        QVERIFY(!c.isRunning());
        QCOMPARE(message.count(), 1);
        QVERIFY(message.at(0).at(0).toString().contains("the maze has errors"));
        c.setRunBlocker({});
        c.run();
        QVERIFY(c.isRunning());
    }

    void aFullHistoryStoreLetsItsOldestStepsGoAndTheRunGoesOn() {
        SimulationController c;
        QTemporaryDir store;
        // One chunk resident, three in the file: the file is full after 12,288 steps.
        onTheSpiralWithAStoreOfThreeChunks(c, store.path(), 1);
        QSignalSpy message(&c, &SimulationController::message);
        c.runSteps(100000);
        const History& history = c.simulation().history();
        QCOMPARE(history.size(), std::size_t(100000));
        QVERIFY(!c.historyFull());
        QVERIFY(history.stepsLetGo() > 80000);
        QVERIFY(history.memoryBytes() < 16 * kChunkBytes);
        for (const QList<QVariant>& said : message)
            QVERIFY(!said.at(0).toString().contains("history is full"));
        c.run();
        QVERIFY(c.isRunning());
        c.pause();
    }

    void aStoreSmallerThanItsResidentWindowPausesTheRunAndSaysWhy() {
        SimulationController c;
        QTemporaryDir store;
        // Four chunks resident, three in the file: every stored step is in the resident window,
        // so none can be let go, and the history is full.
        onTheSpiralWithAStoreOfThreeChunks(c, store.path(), 4);
        QSignalSpy message(&c, &SimulationController::message);
        c.runSteps(100000);
        const std::size_t stored = 3 * ChunkedLog<StepRecord>::kChunkSize;
        QCOMPARE(c.simulation().history().size(), stored + 1);  // the step that found it full
        QVERIFY(c.historyFull());
        QVERIFY(!message.isEmpty() &&
                message.last().at(0).toString().contains("the run's history is full"));
        c.run();
        QVERIFY(!c.isRunning());  // refused, and says so
        QVERIFY(message.last().at(0).toString().startsWith("Cannot run"));
        c.resetLearning();  // afresh: the store is empty again
        QVERIFY(!c.historyFull());
        c.runSteps(10);
        QCOMPARE(c.simulation().history().size(), std::size_t(10));
    }

    void pausesWhenTheEpisodesAreDone() {
        SimulationParams p;
        p.maxSteps = 20;
        SimulationController c;
        c.setParams(p);
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.setSpeedIndex(static_cast<int>(SimulationController::speeds().size()) - 1);
        c.run();
        QSignalSpy finished(&c, &SimulationController::episodeFinished);
        for (int i = 0; i < 10 && c.isRunning(); ++i)
            c.advanceFrame(0.016);
        QVERIFY(!c.isRunning());
        QCOMPARE(finished.count(), 1);
        QCOMPARE(c.simulation().history().size(), std::size_t(20));
    }
};

QTEST_MAIN(SimulationControllerTest)
#include "SimulationControllerTest.moc"
