// The plotted histories of a run: a step window holds those steps at full resolution, each point
// the Q-value after its step.
#include "core/runner/QTableCursor.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/session/SimulationController.h"

#include <QtTest>

#include <algorithm>
#include <filesystem>

using namespace qnav;

class HistorySeriesTest : public QObject {
    Q_OBJECT
  private slots:
    void theLearningCurveKeepsEveryEpisodeThenEachBucketsShortestAndLongest() {
        EpisodeOutcomes outcomes(8);
        for (int e = 1; e <= 8; ++e)
            outcomes.append({e, 100 + e, e % 2 == 0});
        QCOMPARE(outcomes.points().size(), std::size_t(8));  // exact while few
        QCOMPARE(outcomes.points()[2], (EpisodePoint{3, 103, false}));
        // Thousands of short episodes with one long failure among them: a fixed number of
        // points, in episode order, and the spike is one of them.
        for (int e = 9; e <= 5000; ++e)
            outcomes.append({e, e == 3333 ? 900 : 20 + e % 7, e != 3333});
        QCOMPARE(outcomes.count(), std::size_t(5000));
        QCOMPARE(outcomes.mostSteps(), 900);
        const auto points = outcomes.points();
        QVERIFY(points.size() <= 16);
        QVERIFY(outcomes.episodesPerBucket() >= 5000 / 8);
        for (std::size_t i = 1; i < points.size(); ++i)
            QVERIFY(points[i - 1].episode < points[i].episode);
        QVERIFY(std::find(points.begin(), points.end(), EpisodePoint{3333, 900, false}) !=
                points.end());
        const auto shortest = std::min_element(
            points.begin(), points.end(),
            [](const EpisodePoint& a, const EpisodePoint& b) { return a.steps < b.steps; });
        QCOMPARE(shortest->steps, 20);
        outcomes.clear();
        QCOMPARE(outcomes.points().size(), std::size_t(0));
    }

    void theLearningCurveFollowsTheFinishedEpisodesAsTheyCome() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.setPauseAtEpisodeEnd(false);
        SimulationParams params = c.params();
        params.maxSteps = 40;
        params.episodes = 1000;
        c.setParams(params);
        HistorySeries series(4);
        for (int round = 0; round < 10; ++round) {
            c.runSteps(35);
            series.consume(c.simulation().history(), 6);
            std::size_t finished = 0;
            for (const EpisodeRecord& e : c.simulation().history().episodes())
                finished += e.finished ? 1 : 0;
            QCOMPARE(series.episodes().count(), finished);
        }
        QVERIFY(series.episodes().count() > 4);  // bucketed by now
        QVERIFY(series.episodes().points().size() <= 8);
    }

    void aStepWindowHoldsThoseStepsAtFullResolution() {
        SimulationController c;
        c.setMaze(testing::bundledMaze(), "spiral.json");
        c.setPauseAtEpisodeEnd(false);
        c.runSteps(3000);
        const History& history = c.simulation().history();
        QCOMPARE(history.size(), std::size_t(3000));
        HistorySeries series(256);  // coarser than the window: the window must not be bucketed
        series.setStepWindow(1000, 1200);
        series.consume(history, 6);
        QCOMPARE(series.stepCount(), std::size_t(3000));
        QCOMPARE(series.windowFirst(), std::size_t(1000));
        QCOMPARE(series.windowLast(), std::size_t(1200));
        QCOMPARE(series.actions().sampleCount(), std::size_t(200));
        QCOMPARE(series.q(3, 1).samplesPerBucket(), std::size_t(1));
        // Every point is the Q-value after that step, replayed from the history.
        for (int cell = 0; cell < 18; ++cell) {
            const auto points = series.q(cell / 3, cell % 3).points(1000.0);
            QVERIFY(!points.isEmpty());
            for (const QPointF& p : points) {
                QVERIFY(p.x() >= 1001 && p.x() <= 1200);
                const auto index = static_cast<std::size_t>(p.x()) - 1;
                QCOMPARE(p.y(), QTableCursor::tableAfter(history, index)
                                    .values()[static_cast<std::size_t>(cell)]);
            }
        }
        series.clearStepWindow();
        series.consume(history, 6);
        QCOMPARE(series.actions().sampleCount(), std::size_t(3000));
    }

    // A run of hours keeps only its recent steps; its early ones are made again when read
    // (core/runner/StepRecreator.h). A zoom reads only the steps it shows, and going back to the
    // whole run reads nothing again: only an early zoom makes early steps again.
    void aZoomReadsOnlyItsStepsAndTheWholeRunComesBackUnread() {
        SimulationParams params;
        params.maxSteps = 500;
        params.episodes = 1000;
        Simulation straight(testing::bundledMaze(), params);
        Simulation bounded(testing::bundledMaze(), params);
        constexpr std::size_t kChunkBytes = ChunkedLog<StepRecord>::kChunkSize * sizeof(StepRecord);
        bounded.keepHistoryResidentWithin(kChunkBytes, std::filesystem::temp_directory_path(),
                                          4 * kChunkBytes);
        HistorySeries series(256);
        const int states = bounded.encoder().stateCount();
        for (int i = 0; i < 50'000; ++i) {
            straight.step();
            bounded.step();
            if (i % 1000 == 0)
                series.consume(bounded.history(), states);  // the charts follow the run
        }
        series.consume(bounded.history(), states);
        const History& history = bounded.history();
        QVERIFY(history.stepsLetGo() > 30'000);
        QCOMPARE(bounded.stepRecreator().restores(), std::size_t(0));
        QCOMPARE(series.actions().sampleCount(), std::size_t(50'000));
        // Zoomed into recent steps: no step made again, each point the Q-value after its step.
        series.setStepWindow(49'700, 49'900);
        series.consume(history, states);
        QCOMPARE(bounded.stepRecreator().restores(), std::size_t(0));
        QCOMPARE(series.actions().sampleCount(), std::size_t(200));
        QCOMPARE(series.stepCount(), std::size_t(50'000));
        const auto sameAsStraight = [&](std::size_t first, std::size_t last) {
            for (int cell = 0; cell < states * 3; ++cell)
                for (const QPointF& p :
                     series.q(cell / 3, cell % 3).points(static_cast<double>(first))) {
                    const auto index = static_cast<std::size_t>(p.x()) - 1;
                    if (index < first || index >= last)
                        return false;
                    if (p.y() != QTableCursor::tableAfter(straight.history(), index)
                                     .values()[static_cast<std::size_t>(cell)])
                        return false;
                }
            return true;
        };
        QVERIFY(sameAsStraight(49'700, 49'900));
        // The whole run again: as it was, without reading it again.
        series.clearStepWindow();
        series.consume(history, states);
        QCOMPARE(bounded.stepRecreator().restores(), std::size_t(0));
        QCOMPARE(series.actions().sampleCount(), std::size_t(50'000));
        // An early zoom makes those steps again, exactly.
        series.setStepWindow(1'000, 1'300);
        series.consume(history, states);
        QVERIFY(bounded.stepRecreator().restores() >= 1);
        QCOMPARE(series.actions().sampleCount(), std::size_t(300));
        QVERIFY(sameAsStraight(1'000, 1'300));
    }
};

QTEST_MAIN(HistorySeriesTest)
#include "HistorySeriesTest.moc"
