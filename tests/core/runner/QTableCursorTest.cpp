// The one way to rebuild the Q-table after any recorded step: it must agree with the table the
// simulation held after that step, across episodes, abandoned episodes and seeks.
#include "core/runner/QTableCursor.h"

#include "core/maze/MazeJson.h"
#include "core/runner/Simulation.h"

#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace qnav {
namespace {

Maze spiral() {
    return testing::bundledMaze();
}

/// Runs `steps` decisions, keeping the live Q-table after each, with an episode abandoned before
/// its first step and another in the middle.
std::vector<std::vector<double>> runKeepingTables(Simulation& simulation, int steps) {
    std::vector<std::vector<double>> tables;
    for (int i = 0; i < steps; ++i) {
        if (i == 40 || i == 90) {
            simulation.restartEpisode();
            if (i == 90)
                simulation.restartEpisode();  // an episode with no step at all
        }
        simulation.step();
        tables.push_back(simulation.qTable().values());
    }
    return tables;
}

/// Short episodes, so that a run of a few hundred steps crosses several.
SimulationParams shortEpisodes(std::uint64_t seed, int maxSteps) {
    SimulationParams params;
    params.seed = seed;
    params.maxSteps = maxSteps;
    params.episodes = 10;
    return params;
}

TEST(QTableCursor, WalksTheTablesTheSimulationHeld) {
    Simulation simulation(spiral(), shortEpisodes(3, 60));
    const auto tables = runKeepingTables(simulation, 200);
    QTableCursor cursor(simulation.history());
    EXPECT_EQ(cursor.table().values(), QTable(6).values());
    std::size_t walked = 0;
    while (cursor.advance()) {
        ASSERT_LT(walked, tables.size());
        EXPECT_EQ(cursor.table().values(), tables[walked]) << "after step " << walked;
        const StepRecord& step = cursor.step();
        if (step.action != Action::Backward && walked > 0) {
            const std::size_t cell = static_cast<std::size_t>(step.state) * 3 +
                                     static_cast<std::size_t>(actionIndex(step.action));
            EXPECT_EQ(cursor.qBefore(), tables[walked - 1][cell]);  // the table carries over
        }
        ++walked;
    }
    EXPECT_EQ(walked, simulation.history().size());
    EXPECT_FALSE(cursor.advance());
}

TEST(QTableCursor, SeeksForwardAndBack) {
    Simulation simulation(spiral(), shortEpisodes(8, 70));
    const auto tables = runKeepingTables(simulation, 150);
    QTableCursor cursor(simulation.history());
    for (std::size_t index : {120u, 10u, 10u, 89u, 91u, 149u, 0u}) {
        cursor.seek(index);
        EXPECT_EQ(cursor.stepsWalked(), index + 1);
        EXPECT_EQ(cursor.table().values(), tables[index]) << index;
        EXPECT_EQ(QTableCursor::tableAfter(simulation.history(), index).values(), tables[index]);
    }
    cursor.seek(100000);  // clamped to the recorded steps
    EXPECT_EQ(cursor.stepsWalked(), simulation.history().size());
}

TEST(QTableCursor, FollowsEveryTablePutIn) {
    // A table put in begins an episode the previous one's last table does not: in the middle of
    // an episode (which restarts), at an episode with no step yet, at one then begun again
    // before its first step, twice in a row, and between two episodes.
    Simulation simulation(spiral(), shortEpisodes(5, 50));
    std::vector<std::vector<double>> tables;
    QTable fed(6);
    bool betweenEpisodes = false;
    for (int i = 0; i < 400; ++i) {
        if (i == 30) {
            fed.setValue(1, Action::Left, 2.5);
            simulation.setQTable(fed);
        }
        if (i == 70) {
            simulation.restartEpisode();
            fed.setValue(2, Action::Right, -1.0);
            simulation.setQTable(fed);
            simulation.restartEpisode();
        }
        if (i == 150) {
            fed.setValue(3, Action::Forward, 4.0);
            simulation.setQTable(fed);
            fed.setValue(3, Action::Forward, 5.0);
            simulation.setQTable(fed);
        }
        if (i > 200 && !betweenEpisodes && simulation.history().episodes().back().finished) {
            fed.setValue(4, Action::Left, -3.0);
            simulation.setQTable(fed);
            betweenEpisodes = true;
        }
        simulation.step();
        tables.push_back(simulation.qTable().values());
    }
    ASSERT_TRUE(betweenEpisodes);
    QTableCursor cursor(simulation.history());
    for (std::size_t walked = 0; cursor.advance(); ++walked)
        ASSERT_EQ(cursor.table().values(), tables[walked]) << "after step " << walked;
    for (std::size_t index : {399u, 0u, 29u, 30u, 31u, 69u, 70u, 150u, 250u, 201u, 71u})
        EXPECT_EQ(QTableCursor::tableAfter(simulation.history(), index).values(), tables[index])
            << index;
    // The first episode's table and the four put in are kept; the others are not needed.
    const auto& kept = simulation.history().startTables();
    EXPECT_EQ(std::count_if(kept.begin(), kept.end(), [](const StartTable& t) { return t.fed; }),
              5);
    EXPECT_LT(kept.size(), simulation.history().episodes().size());
}

TEST(QTableCursor, AHistoryOfAnyLengthKeepsFewTablesAndSeeksExactly) {
    // Small numbers for the policy (a table at least every 16 steps, at most 8 of them) stand
    // for 4096 and 1024: the same thinning, in thousands of steps instead of millions.
    History history(History::StartTablePolicy{.spacingSteps = 16, .maxPeriodic = 8});
    std::mt19937_64 random(7);
    std::vector<double> table(18, 0.0);
    std::vector<std::vector<double>> tables;  // after every step
    std::vector<std::vector<double>> fedTables;
    QTableCursor following(history);  // walks as the history grows, as the GUI's charts do
    int episode = 0;
    while (history.size() < 5000) {
        ++episode;
        const bool fed = episode % 37 == 0;
        if (fed) {
            for (double& q : table)
                q = static_cast<double>(random() % 1000) / 10.0;
            fedTables.push_back(table);
        }
        history.beginEpisode(episode, table, fed);
        const std::size_t length = 1 + random() % 40;
        for (std::size_t k = 0; k < length; ++k) {
            StepRecord step;
            step.state = static_cast<std::uint8_t>(random() % 6);
            step.action = static_cast<Action>(random() % 3);
            step.update = static_cast<double>(random() % 1000);
            step.flags = random() % 4 == 0 ? 0 : StepRecord::kLearned;
            if (step.has(StepRecord::kLearned))
                table[static_cast<std::size_t>(step.state) * 3 +
                      static_cast<std::size_t>(actionIndex(step.action))] = step.update;
            history.append(step);
            tables.push_back(table);
            ASSERT_TRUE(following.advance());
            ASSERT_EQ(following.table().values(), tables.back())
                << "following, after step " << tables.size();
        }
        history.currentEpisode().finished = true;
    }
    const auto& kept = history.startTables();
    const auto periodic =
        std::count_if(kept.begin(), kept.end(), [](const StartTable& t) { return !t.fed; });
    EXPECT_LE(periodic, 8);
    EXPECT_GE(history.startTableSpacingSteps(), 16u * 16);  // thinned several times
    std::vector<std::vector<double>> keptFed;
    for (const StartTable& t : kept)
        if (t.fed && t.episodeIndex > 0)
            keptFed.push_back(t.values);
    EXPECT_EQ(keptFed, fedTables);  // every table put in is kept
    QTableCursor cursor(history);
    for (std::size_t walked = 0; cursor.advance(); ++walked)
        ASSERT_EQ(cursor.table().values(), tables[walked]) << "after step " << walked;
    for (int i = 0; i < 300; ++i) {
        const std::size_t index = random() % history.size();
        cursor.seek(index);
        ASSERT_EQ(cursor.stepsWalked(), index + 1);
        ASSERT_EQ(cursor.table().values(), tables[index]) << "seeking step " << index;
        ASSERT_EQ(&cursor.step(), &history.steps()[index]);
    }
}

TEST(QTableCursor, AClearedHistoryChangesItsGeneration) {
    Simulation simulation(spiral(), SimulationParams{});
    simulation.step();
    const QTableCursor cursor(simulation.history());
    simulation.resetLearning();
    EXPECT_NE(cursor.generation(), simulation.history().generation());
}

}  // namespace
}  // namespace qnav
