// Many seeds over threads: the same results for any thread count, and the escape rate of the
// defaults on the paper's spiral.
#include "core/experiments/Batch.h"
#include "core/runner/Simulation.h"

#include "core/maze/MazeJson.h"

#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <mutex>
#include <set>
#include <string>

namespace qnav {
namespace {

Maze spiral() {
    return testing::bundledMaze();
}

using json = nlohmann::json;

bool same(const std::vector<EpisodeOutcome>& a, const std::vector<EpisodeOutcome>& b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].escaped != b[i].escaped || a[i].steps != b[i].steps ||
            a[i].collisions != b[i].collisions || a[i].backwardMoves != b[i].backwardMoves)
            return false;
    return true;
}

TEST(Batch, ResultsDoNotDependOnTheThreadCount) {
    SimulationParams params;
    params.maxSteps = 400;
    params.episodes = 2;
    const Maze maze = spiral();
    const BatchResult one = runBatch(maze, params, 1, 8, 1);
    const BatchResult two = runBatch(maze, params, 1, 8, 2);
    const BatchResult many = runBatch(maze, params, 1, 8, 5);
    ASSERT_EQ(one.runs.size(), 8u);
    ASSERT_EQ(two.runs.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
        EXPECT_EQ(one.runs[i].seed, 1 + i);
        EXPECT_EQ(two.runs[i].seed, 1 + i);
        ASSERT_EQ(one.runs[i].episodes.size(), 2u);
        EXPECT_TRUE(same(one.runs[i].episodes, two.runs[i].episodes)) << "seed " << i + 1;
        EXPECT_TRUE(same(one.runs[i].episodes, many.runs[i].episodes)) << "seed " << i + 1;
    }
    EXPECT_EQ(batchRunsCsv(one), batchRunsCsv(two));
    EXPECT_EQ(batchSummaryJson(one, maze, params, "spiral.json").dump(2),
              batchSummaryJson(two, maze, params, "spiral.json").dump(2));
    // Seeds differ from each other.
    std::set<int> steps;
    for (const auto& run : one.runs)
        steps.insert(run.episodes[0].steps);
    EXPECT_GT(steps.size(), 1u);
}

TEST(Batch, EachRunIsTheSimulationOfItsSeed) {
    SimulationParams params;
    params.maxSteps = 300;
    const Maze maze = spiral();
    const BatchResult batch = runBatch(maze, params, 5, 6, 2);
    for (const auto& run : batch.runs) {
        SimulationParams p = params;
        p.seed = run.seed;
        Simulation simulation(maze, p);
        simulation.runAll();
        const auto outcomes = episodeOutcomes(simulation.history());
        EXPECT_TRUE(same(outcomes, run.episodes)) << run.seed;
    }
}

TEST(Batch, ProgressIsReportedOncePerRun) {
    SimulationParams params;
    params.maxSteps = 50;
    std::vector<std::size_t> done;
    std::mutex mutex;
    runBatch(spiral(), params, 10, 19, 2, [&](std::size_t d, std::size_t total) {
        std::lock_guard lock(mutex);
        EXPECT_EQ(total, 10u);
        done.push_back(d);
    });
    ASSERT_EQ(done.size(), 10u);
    for (std::size_t i = 0; i < done.size(); ++i)
        EXPECT_EQ(done[i], i + 1);
}

TEST(Batch, DefaultsEscapeTheSpiralReliably) {
    // Measured: 38 of seeds 1..40 escape in the first episode (1000-step limit). Require 36.
    const BatchResult result = runBatch(spiral(), SimulationParams{}, 1, 40, 2);
    const OutcomeSummary first = episodeSummary(result, 0);
    int escaped = 0;
    for (const auto& run : result.runs) {
        escaped += run.episodes[0].escaped ? 1 : 0;
        if (!run.episodes[0].escaped) {
            EXPECT_EQ(run.episodes[0].steps, 1000) << run.seed;
        }
    }
    EXPECT_GE(escaped, 36);
    EXPECT_DOUBLE_EQ(first.escape.estimate, escaped / 40.0);
    EXPECT_LT(first.steps.median, 600.0);
    EXPECT_EQ(first.escape.trials, 40u);
}

TEST(Batch, OneSummaryOfOutcomesCountsEveryRunOnce) {
    // Seeds 7..11: three get out (120, 300, 200 steps), two stop at their limit of 500.
    const std::vector<EpisodeOutcome> outcomes{{true, 120, 2, 5},
                                               {false, 500, 9, 30},
                                               {true, 300, 1, 2},
                                               {false, 500, 0, 0},
                                               {true, 200, 3, 3}};
    const OutcomeSummary s = summariseOutcomes(outcomes, {7, 8, 9, 10, 11});
    EXPECT_EQ(s.escape.successes, 3u);
    EXPECT_EQ(s.escape.trials, 5u);
    EXPECT_DOUBLE_EQ(s.steps.median, 300.0);         // 120 200 300 500 500
    EXPECT_DOUBLE_EQ(s.escapedSteps.median, 200.0);  // 120 200 300
    EXPECT_EQ(s.escapedSteps.count, 3u);
    EXPECT_DOUBLE_EQ(s.collisions.mean, 3.0);
    EXPECT_DOUBLE_EQ(s.backwardMoves.mean, 8.0);
    EXPECT_EQ(s.typicalSeed, 9u);  // exactly the median
    // Two seeds equally close to the median (200 and 400 around 300): the smaller one.
    const OutcomeSummary tie = summariseOutcomes({{true, 400}, {true, 200}}, {5, 6});
    EXPECT_EQ(tie.typicalSeed, 5u);
    EXPECT_EQ(summariseOutcomes({{true, 200}, {true, 400}}, {6, 5}).typicalSeed, 5u);
    EXPECT_EQ(summariseOutcomes({}).typicalSeed, 0u);
}

TEST(Batch, RunsCsvAndSummary) {
    BatchResult result;
    result.runs.push_back({3, {{true, 120, 2, 5}, {true, 80, 0, 1}}});
    result.runs.push_back({4, {{false, 500, 9, 30}, {true, 300, 1, 2}}});
    result.runs.push_back({5, {{true, 200, 0, 0}, {false, 500, 4, 4}}});
    EXPECT_EQ(batchRunsCsv(result),
              "seed,escaped,steps_to_exit,steps,collisions,backward_moves,episodes_escaped,"
              "steps_per_episode\n"
              "3,1,120,120,2,5,2,120;80\n"
              "4,0,,500,9,30,1,500;300\n"
              "5,1,200,200,0,0,1,200;500\n");
    const OutcomeSummary first = episodeSummary(result, 0);
    EXPECT_DOUBLE_EQ(first.escape.estimate, 2.0 / 3.0);
    EXPECT_EQ(first.steps.median, 200.0);  // 120, 200 and the step limit 500
    EXPECT_DOUBLE_EQ(first.collisions.mean, 11.0 / 3.0);
    EXPECT_EQ(first.typicalSeed, 5u);  // its 200 steps are the median
    const OutcomeSummary second = episodeSummary(result, 1);
    EXPECT_EQ(second.steps.median, 300.0);

    SimulationParams params;
    params.episodes = 2;
    params.maxSteps = 500;
    const json summary = batchSummaryJson(result, spiral(), params, "mazes/spiral.json");
    for (const char* key : {"params", "seed", "maze", "runs", "escape_rate", "median_steps_to_exit",
                            "escaped", "steps_to_exit", "collisions", "backward_moves"})
        EXPECT_TRUE(summary.contains(key)) << key;
    EXPECT_EQ(summary.at("runs"), 3);
    EXPECT_EQ(summary.at("escape_rate"), 2.0 / 3.0);
    EXPECT_EQ(summary.at("median_steps_to_exit"), 200.0);
    EXPECT_EQ(summary.at("steps_to_exit"), json({120, nullptr, 200}));
    EXPECT_EQ(summary.at("seed").at("first"), 3);
    EXPECT_EQ(summary.at("seed").at("last"), 5);
    EXPECT_EQ(summary.at("maze").at("file"), "mazes/spiral.json");
    EXPECT_EQ(summary.at("per_episode").size(), 2u);
    EXPECT_EQ(summary.at("per_episode")[1].at("median_steps"), 300.0);
}

}  // namespace
}  // namespace qnav
