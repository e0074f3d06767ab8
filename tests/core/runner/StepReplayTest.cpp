// Re-creating past steps from the run's journal: every step of a run with parameter changes,
// episode restarts, a Q-table put in and several checkpoints comes back exactly as it was made
// (the whole decision and the scan it was taken from), in any order of asking; and a restored
// checkpoint goes on as the run did.
#include "core/runner/StepReplay.h"

#include "core/formats/StepsCsv.h"
#include "core/runner/QTableCursor.h"

#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <sstream>
#include <vector>

namespace qnav {
namespace {

bool sameRecord(const StepRecord& a, const StepRecord& b) {
    return a.tau == b.tau && a.reward == b.reward && a.update == b.update && a.xM == b.xM &&
           a.yM == b.yM && a.headingDeg == b.headingDeg && a.tEpisodeS == b.tEpisodeS &&
           a.readingsMm == b.readingsMm && a.nextReadingsMm == b.nextReadingsMm &&
           a.state == b.state && a.nextState == b.nextState && a.action == b.action &&
           a.flags == b.flags;
}

struct Made {
    DecisionDetail detail;
    SonarScan scanBefore;
};

/// A run that exercises every kind of journal input; `made` gets each step as it happened.
void runWithInputs(Simulation& sim, std::vector<Made>& made, int steps) {
    sim.setScanRear(true);
    for (int i = 0; i < steps; ++i) {
        if (i == 300) {
            SimulationParams p = sim.params();
            p.eta = 0.25;              // acts now
            p.driveSpeedMmPerS = 800;  // from the next episode
            sim.updateParams(p);
        }
        if (i == 700)
            sim.restartEpisode();
        if (i == 900) {
            QTable q = sim.qTable();
            q.setValue(0, Action::Left, q.value(0, Action::Left) + 1.0);
            sim.setQTable(q);
        }
        if (i == 1100)
            sim.setTau(0.5);
        if (!sim.episodeRunning())
            sim.restartEpisode();
        Made m;
        m.scanBefore = sim.currentScan();
        sim.step({}, &m.detail);
        made.push_back(m);
    }
}

bool sameScan(const SonarScan& a, const SonarScan& b) {
    for (std::size_t u = 0; u < a.units.size(); ++u) {
        const SonarUnitReading &x = a.units[u], &y = b.units[u];
        if (x.rangeMm != y.rangeMm || x.echoRangeMm != y.echoRangeMm || x.rayCount != y.rayCount ||
            x.rayRangeMm != y.rayRangeMm)
            return false;
    }
    return true;
}

TEST(StepReplay, EveryStepComesBackAsItWasMade) {
    SimulationParams params;
    params.maxSteps = 500;
    params.episodes = 100;
    Simulation sim(testing::bundledMaze(), params);
    std::vector<Made> made;
    const int steps = 2 * static_cast<int>(RunJournal::kCheckpointSteps) + 700;
    runWithInputs(sim, made, steps);
    ASSERT_GE(sim.journal().checkpoints.size(), 3u);

    StepReplay replay(sim);
    // Out of order: backwards over a checkpoint, forwards, at random places.
    std::vector<std::size_t> asked;
    for (std::size_t i = made.size(); i-- > made.size() - 50;)
        asked.push_back(i);
    for (std::size_t i = 0; i < made.size(); i += 97)
        asked.push_back(i);
    asked.insert(asked.end(), {4100, 4095, 4096, 0, 1, 299, 300, 301, 699, 700, 8191, 8200});
    for (std::size_t index : asked) {
        SCOPED_TRACE(index);
        const auto step = replay.at(index);
        ASSERT_TRUE(step.has_value());
        EXPECT_TRUE(sameRecord(step->detail.record, sim.history().steps()[index]));
        EXPECT_TRUE(sameRecord(step->detail.record, made[index].detail.record));
        EXPECT_EQ(step->detail.probabilities, made[index].detail.probabilities);
        EXPECT_EQ(step->detail.qBefore, made[index].detail.qBefore);
        EXPECT_EQ(step->detail.target, made[index].detail.target);
        EXPECT_TRUE(sameScan(step->scanBefore, made[index].scanBefore));
        EXPECT_EQ(step->episode,
                  sim.history().episodes()[sim.history().episodeOfStep(index)].episode);
    }
    EXPECT_FALSE(replay.at(made.size()).has_value());
}

TEST(StepReplay, ARestoredCheckpointGoesOnAsTheRunDid) {
    SimulationParams params;
    params.maxSteps = 400;
    params.episodes = 100;
    Simulation sim(testing::bundledMaze(), params);
    std::vector<Made> made;
    runWithInputs(sim, made, static_cast<int>(RunJournal::kCheckpointSteps) + 1500);
    const RunJournal& journal = sim.journal();
    const std::size_t last = journal.checkpoints.size() - 1;
    ASSERT_GT(last, 0u);
    auto restored = Simulation::restore(sim.maze(), journal, last);
    ASSERT_TRUE(restored->replayInputs(journal, sim.stepIndex()));
    EXPECT_EQ(restored->stepIndex(), sim.stepIndex());
    EXPECT_EQ(restored->qTable(), sim.qTable());
    EXPECT_EQ(restored->tau(), sim.tau());
    // Both go on the same way.
    for (int i = 0; i < 300; ++i) {
        const StepRecord a = sim.step(), b = restored->step();
        ASSERT_TRUE(sameRecord(a, b)) << "step " << i;
    }
}

// Runs of hours: a history whose store is full lets its oldest steps go, and reading them makes
// them again from the journal, exactly; the run goes on without pausing and without the heap.
TEST(StepRecreator, AHistoryLongerThanItsStoreReadsTheStepsItLetGoExactly) {
    SimulationParams params;
    params.maxSteps = 500;
    params.episodes = 1000;
    Simulation straight(testing::bundledMaze(), params);
    Simulation bounded(testing::bundledMaze(), params);
    constexpr std::size_t kChunk = ChunkedLog<StepRecord>::kChunkSize;
    constexpr std::size_t kChunkBytes = kChunk * sizeof(StepRecord);
    // One chunk resident, four in the store: a run of twelve chunks lets most of them go.
    bounded.keepHistoryResidentWithin(kChunkBytes, std::filesystem::temp_directory_path(),
                                      4 * kChunkBytes);
    std::vector<Made> made, madeBounded;
    const int steps = 12 * static_cast<int>(kChunk) + 333;
    runWithInputs(straight, made, steps);
    runWithInputs(bounded, madeBounded, steps);
    const History& history = bounded.history();
    ASSERT_EQ(history.size(), straight.history().size());
    EXPECT_FALSE(history.storeFull());
    EXPECT_GE(history.stepsLetGo(), 8 * kChunk);
    EXPECT_EQ(bounded.stepRecreator().restores(), 0u);  // letting go makes nothing
    // Walking forwards through the whole run: every step as it was made, one replay in all.
    for (std::size_t i = 0; i < history.size(); ++i)
        ASSERT_TRUE(sameRecord(history.steps()[i], made[i].detail.record)) << "step " << i;
    EXPECT_EQ(bounded.stepRecreator().restores(), 1u);
    // Out of order too, and the readers that walk the history: the Q-table after an early step,
    // steps.csv byte for byte.
    std::mt19937 order(7);
    for (int k = 0; k < 200; ++k) {
        const std::size_t i = order() % history.size();
        ASSERT_TRUE(sameRecord(history.steps()[i], made[i].detail.record)) << "step " << i;
    }
    EXPECT_EQ(QTableCursor::tableAfter(history, 1000),
              QTableCursor::tableAfter(straight.history(), 1000));
    std::ostringstream csvBounded, csvStraight;
    writeStepsCsv(csvBounded, history, bounded.encoder());
    writeStepsCsv(csvStraight, straight.history(), straight.encoder());
    EXPECT_EQ(csvBounded.str(), csvStraight.str());
    // What the history holds stays bounded: the resident window, the chunks made again.
    EXPECT_LT(history.memoryBytes(),
              (ChunkedLog<StepRecord>::kRefilledChunks + 3) * kChunkBytes + 200'000);
    // And the run goes on as the straight one does.
    for (int i = 0; i < 500; ++i)
        ASSERT_TRUE(sameRecord(bounded.step(), straight.step())) << "step " << i;
    bounded.resetLearning();
    EXPECT_EQ(bounded.history().stepsLetGo(), 0u);
}

}  // namespace
}  // namespace qnav
