// report.md states numbers that the figures' CSV files give back: every key number is
// recomputed from the CSV text alone, for a run that gets out, one that does not and one of
// several episodes.
#include "tests/core/experiments/PaperReportParsing.h"

#include "core/experiments/PaperFigureCsv.h"
#include "core/experiments/PaperReportMarkdown.h"
#include "core/maze/MazeJson.h"

#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

Maze spiral() {
    return testing::bundledMaze();
}

struct Case {
    std::uint64_t seed;
    int maxSteps;
    int episodes;
    double threshold;
};

class PaperReportAgreesWithItsCsv : public ::testing::TestWithParam<Case> {};

TEST_P(PaperReportAgreesWithItsCsv, KeyNumbers) {
    const Case c = GetParam();
    SimulationParams params;
    params.seed = c.seed;
    params.maxSteps = c.maxSteps;
    params.episodes = c.episodes;
    Simulation simulation(spiral(), params);
    simulation.runAll();
    PaperReportOptions options;
    options.mazeFile = "mazes/spiral.json";
    options.settle.thresholdQ = c.threshold;
    const PaperFindings findings = analysePaperRun(simulation, options);
    const History& history = simulation.history();
    const std::string trajectory = trajectoryCsv(history, findings.trajectoryEpisode);
    const std::string actions = actionsCsv(history);
    const std::string qHistory =
        qHistoryCsv(history, simulation.encoder(), options.settle.windowSteps);
    const std::string report = paperReportMarkdown(simulation, findings, options);

    const auto fromCsv =
        testing::numbersFromCsv(trajectory, actions, qHistory, options.settle, 150);
    const auto key = testing::keyNumbers(report);
    namespace keys = report_keys;
    ASSERT_EQ(key.size(), 9u) << report;
    EXPECT_EQ(key.at(keys::kSteps), std::to_string(fromCsv.steps));
    EXPECT_EQ(key.at(keys::kEpisodes), std::to_string(c.episodes));
    EXPECT_EQ(key.at(keys::backwardBefore(150)), std::to_string(fromCsv.backward.before));
    EXPECT_EQ(key.at(keys::backwardAfter(150)), std::to_string(fromCsv.backward.after));
    EXPECT_EQ(key.at(keys::kQSettle), testing::orNone(fromCsv.qSettleStep));
    EXPECT_EQ(key.at(keys::kGreedySettle), std::to_string(fromCsv.greedySettleStep));
    EXPECT_EQ(fromCsv.largestRangeColumn, fromCsv.largestRangeRecomputed);
    if (c.episodes == 1) {
        // Fig. 8 draws the only episode, so it holds the escape and every collision.
        EXPECT_EQ(key.at(keys::kEscaped), fromCsv.escaped ? "yes" : "no");
        EXPECT_EQ(key.at(keys::kEscapeStep), testing::orNone(fromCsv.escapeStep));
        EXPECT_EQ(key.at(keys::kCollisions), std::to_string(fromCsv.collisions));
    }
    // The same numbers appear in the claims table.
    EXPECT_NE(
        report.find(std::to_string(fromCsv.backward.before) + " backward moves in steps 1 to 150"),
        std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Runs, PaperReportAgreesWithItsCsv,
                         ::testing::Values(Case{19, 1000, 1, 0.5},   // gets out
                                           Case{3, 120, 1, 0.5},     // cut at 120 steps
                                           Case{7, 400, 3, 0.5},     // several episodes
                                           Case{11, 1000, 1, 4.0}),  // a loose threshold settles
                         [](const auto& testInfo) {
                             return "seed" + std::to_string(testInfo.param.seed);
                         });

TEST(PaperReport, LooseThresholdSettlesAndStrictDoesNot) {
    SimulationParams params;
    params.seed = 11;
    Simulation simulation(spiral(), params);
    simulation.runAll();
    PaperReportOptions strict, loose;
    loose.settle.thresholdQ = 100.0;  // wider than any change: settled from the start
    EXPECT_EQ(analysePaperRun(simulation, loose).qSettleStep, 0u);
    const auto found = analysePaperRun(simulation, strict);
    // Strict (no Q-value moving by more than 0.5 within 50 steps): in this one-episode run of 185
    // steps every stretch still has a larger move (a reward of 5 at eta 0.5 moves a value by up
    // to 2.5), so it never settles; the greedy policy's last change is within the run.
    EXPECT_FALSE(found.qSettleStep.has_value()) << *found.qSettleStep;
    EXPECT_LE(found.greedySettleStep, found.steps);
}

TEST(PaperReport, TrajectoryCsvRunsFromTheStartPoseToTheLastPose) {
    SimulationParams params;
    params.seed = 19;
    Simulation simulation(spiral(), params);
    simulation.runAll();
    const auto& episode = simulation.history().episodes().front();
    ASSERT_TRUE(episode.escaped);
    const auto rows = testing::readCsv(trajectoryCsv(simulation.history(), 0));
    ASSERT_EQ(rows.size(), episode.stepCount + 2);  // header, start pose, one row per step
    EXPECT_EQ(rows[0][0], "episode");
    EXPECT_EQ(rows[1][1], "0");
    EXPECT_DOUBLE_EQ(std::stod(rows[1][2]), simulation.maze().start.positionM.x());
    EXPECT_DOUBLE_EQ(std::stod(rows[1][3]), simulation.maze().start.positionM.y());
    const auto& last = rows.back();
    EXPECT_EQ(last[7], "1");
    EXPECT_TRUE(simulation.maze().exit.contains({std::stod(last[2]), std::stod(last[3])}));
}

TEST(PaperReport, QStatesCsvHoldsTheChosenStatesColumnsOfTheQHistory) {
    SimulationParams params;
    params.seed = 2;
    params.maxSteps = 150;
    Simulation simulation(spiral(), params);
    simulation.runAll();
    const auto& encoder = simulation.encoder();
    const std::vector<int> chosen{*rankStateFromLabel("231"), *rankStateFromLabel("213")};
    const auto states = testing::readCsv(qStatesCsv(simulation.history(), encoder, chosen));
    const auto all = testing::readCsv(qHistoryCsv(simulation.history(), encoder, 50));
    ASSERT_EQ(states.size(), all.size());
    EXPECT_EQ(states[0][2], "Q_231_L");
    EXPECT_EQ(states[0][7], "Q_213_F");
    const std::size_t q231 = 2 + 3 * static_cast<std::size_t>(chosen[0]);
    const std::size_t q213 = 2 + 3 * static_cast<std::size_t>(chosen[1]);
    for (std::size_t r = 1; r < states.size(); ++r)
        for (std::size_t a = 0; a < 3; ++a) {
            EXPECT_EQ(states[r][2 + a], all[r][q231 + a]);
            EXPECT_EQ(states[r][5 + a], all[r][q213 + a]);
        }
}

TEST(PaperReport, MedianRunSeedIsTheTypicalRun) {
    BatchResult batch;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        BatchRun run{seed, {EpisodeOutcome{}}};
        run.episodes[0].steps = std::array{500, 200, 300, 310, 290}[seed - 1];
        batch.runs.push_back(run);
    }
    // Median 300: seed 3 exactly.
    EXPECT_EQ(medianRunSeed(batch), 3u);
    batch.runs[2].episodes[0].steps = 320;  // now median 310: seed 4
    EXPECT_EQ(medianRunSeed(batch), 4u);
    batch.runs[3].episodes[0].steps = 305;  // median 305: seed 4 again
    EXPECT_EQ(medianRunSeed(batch), 4u);
    const PaperRunContext context = paperRunContext(batch, 305);
    EXPECT_EQ(context.seedsFaster, 2u);  // 200 and 290
    EXPECT_EQ(context.firstSeed, 1u);
    EXPECT_EQ(context.lastSeed, 5u);
}

TEST(PaperReport, NamesTheEditedRewardTablesAndTheContext) {
    SimulationParams params;
    params.seed = 1;
    params.maxSteps = 100;
    params.rewards.subHealth[0][2] = 5.0;
    Simulation simulation(spiral(), params);
    simulation.runAll();
    PaperReportOptions options;
    PaperRunContext context;
    context.escape = wilsonInterval(9, 10);
    options.context = context;
    const std::string report =
        paperReportMarkdown(simulation, analysePaperRun(simulation, options), options);
    EXPECT_NE(report.find("edited (see below)"), std::string::npos);
    EXPECT_NE(report.find("## Reward tables used"), std::string::npos);
    EXPECT_NE(report.find("| 123 | 0 1 5 | -3 -1 5 |"), std::string::npos);
    EXPECT_NE(report.find("got out: 9 of 10 (90.0%, Wilson 95% interval"), std::string::npos);
    for (const char* figure :
         {"fig8_trajectory.png", "fig9_actions.png", "fig10_q_history.png", "fig11_q_states.png"})
        EXPECT_NE(report.find(figure), std::string::npos) << figure;
}

}  // namespace
}  // namespace qnav
