// The numbers of RunAnalysis.h on hand-made histories, and the History forms equal to the table
// forms (the ones the report tests recompute from CSV files) on a real run.
#include "core/experiments/RunAnalysis.h"
#include "core/maze/MazeJson.h"
#include "core/runner/QTableCursor.h"
#include "core/runner/Simulation.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

/// A one-episode history of the given actions (Q-table of one state, never learned).
History historyOf(const std::vector<Action>& actions, std::vector<int> episodeStarts = {0}) {
    History history;
    for (std::size_t i = 0; i < actions.size(); ++i) {
        if (std::find(episodeStarts.begin(), episodeStarts.end(), static_cast<int>(i)) !=
            episodeStarts.end())
            history.beginEpisode(static_cast<int>(history.episodes().size()) + 1,
                                 std::vector<double>(3, 0.0));
        StepRecord step;
        step.action = actions[i];
        history.append(step);
    }
    return history;
}

TEST(TrailingQRange, IsTheLargestRangeOfAnyEntryOverTheWindow) {
    // Two entries: the first steps from 0 to 4 at step 2, the second creeps up by 1 a step.
    const std::vector<std::vector<double>> q{{0, 0}, {0, 1}, {4, 2}, {4, 3}, {4, 4}, {4, 5}};
    const auto ranges = trailingQRange(q, 3);
    ASSERT_EQ(ranges.size(), 6u);
    EXPECT_DOUBLE_EQ(ranges[0], 0);  // one table: no change yet
    EXPECT_DOUBLE_EQ(ranges[1], 1);
    EXPECT_DOUBLE_EQ(ranges[2], 4);  // 0 -> 4 within steps 0..2
    EXPECT_DOUBLE_EQ(ranges[3], 4);
    EXPECT_DOUBLE_EQ(ranges[4], 2);  // the jump has left the window; the creep spans 2
    EXPECT_DOUBLE_EQ(ranges[5], 2);
    EXPECT_THROW(trailingQRange(q, 0), std::invalid_argument);
}

TEST(QSettleStep, IsTheStepAfterTheLastWindowAboveTheThreshold) {
    const SettleCriterion criterion{3, 0.5};
    EXPECT_EQ(qSettleStep(std::vector<double>{0.0, 2, 1, 0.4, 0.1, 0.0}, criterion), 3u);
    EXPECT_EQ(qSettleStep(std::vector<double>{0.1, 0.1, 0.1}, criterion), 0u);
    EXPECT_EQ(qSettleStep(std::vector<double>{0.1, 0.1, 0.9}, criterion), std::nullopt);
    EXPECT_EQ(qSettleStep(std::vector<double>{0.1, 0.1}, criterion), std::nullopt);  // < 1 window
}

TEST(BackwardMovesAround, SplitsAtTheGivenStep) {
    std::vector<int> codes(10, 2);
    codes[0] = codes[3] = codes[4] = 3;  // steps 1, 4, 5
    codes[9] = 3;                        // step 10
    const BackwardMoveSplit split = backwardMovesAround(codes, 5);
    EXPECT_EQ(split.before, 3);
    EXPECT_EQ(split.after, 1);
    EXPECT_EQ(split.stepsBefore, 5u);
    EXPECT_EQ(split.stepsAfter, 5u);
    EXPECT_DOUBLE_EQ(split.ratePer100Before(), 60.0);
    EXPECT_DOUBLE_EQ(split.ratePer100After(), 20.0);
    const BackwardMoveSplit shortRun = backwardMovesAround(std::vector<int>{3, 2}, 150);
    EXPECT_EQ(shortRun.stepsAfter, 0u);
    EXPECT_DOUBLE_EQ(shortRun.ratePer100After(), 0.0);
}

TEST(GreedyPolicySettleStep, IsTheLastStepThatChangedAnArgmax) {
    // Rows: the table before the run, then after each step; two states.
    const std::vector<std::vector<double>> q{
        {0, 0, 0, 0, 0, 0},  // step 0: L greedy everywhere (first on ties)
        {0, 0, 1, 0, 0, 0},  // step 1: state 0 -> F
        {0, 0, 2, 0, 0, 0},  // step 2: same greedy actions
        {0, 0, 2, 0, 3, 0},  // step 3: state 1 -> R
        {0, 0, 2, 0, 4, 0},  // step 4: same
    };
    EXPECT_EQ(greedyPolicySettleStep(q), 3u);
    EXPECT_EQ(greedyPolicySettleStep(std::vector<std::vector<double>>{{0, 0, 0}, {0, 0, 0}}), 0u);
}

TEST(TurnAlternationFraction, CountsLRAndRLPairsWithinEpisodes) {
    using enum Action;
    EXPECT_DOUBLE_EQ(turnAlternationFraction(historyOf({Left, Right, Left, Right, Left})), 1.0);
    EXPECT_DOUBLE_EQ(turnAlternationFraction(historyOf({Forward, Forward, Left, Left})), 0.0);
    // Pairs: LR, RF, FL -> one alternation in three.
    EXPECT_NEAR(turnAlternationFraction(historyOf({Left, Right, Forward, Left})), 1.0 / 3.0, 1e-12);
    // The R|L across the episode boundary is no pair: episodes {L, R} and {L, F}.
    EXPECT_DOUBLE_EQ(turnAlternationFraction(historyOf({Left, Right, Left, Forward}, {0, 2})), 0.5);
    // Steps 3..4 only: the pairs ending at steps 3 and 4 (R L and L F).
    EXPECT_DOUBLE_EQ(turnAlternationFraction(historyOf({Left, Right, Left, Forward}), 3, 4), 0.5);
}

TEST(RunAnalysis, HistoryFormsEqualTheTableFormsOnARealRun) {
    const auto maze = loadMazeFile(std::string(QNAV_MAZE_DIR) + "/spiral.json");
    ASSERT_TRUE(maze.ok());
    SimulationParams params;
    params.seed = 5;
    params.maxSteps = 400;
    params.episodes = 2;
    Simulation simulation(*maze.value, params);
    simulation.runAll();
    const History& history = simulation.history();
    std::vector<std::vector<double>> tables{history.startTables().front().values};
    std::vector<int> codes;
    for (QTableCursor cursor(history); cursor.advance();) {
        tables.push_back(cursor.table().values());
        codes.push_back(actionIndex(cursor.step().action));
    }
    const std::vector<std::vector<double>> afterSteps(tables.begin() + 1, tables.end());
    EXPECT_EQ(trailingQRange(history, 50), trailingQRange(afterSteps, 50));
    EXPECT_EQ(greedyPolicySettleStep(history), greedyPolicySettleStep(tables));
    const auto fromHistory = backwardMovesAround(history, 150);
    const auto fromCodes = backwardMovesAround(codes, 150);
    EXPECT_EQ(fromHistory.before, fromCodes.before);
    EXPECT_EQ(fromHistory.after, fromCodes.after);
    int backward = 0;
    for (const auto& e : history.episodes())
        backward += e.backwardMoves;
    EXPECT_EQ(fromHistory.before + fromHistory.after, backward);

    const EscapeSummary escape = escapeSummary(history);
    EXPECT_EQ(escape.episodes, 2);
    ASSERT_TRUE(history.episodes()[0].escaped);  // seed 5 gets out in episode 1
    EXPECT_EQ(escape.firstEscapeEpisode, 1);
    EXPECT_EQ(escape.firstEscapeStepInEpisode, history.episodes()[0].stepCount);
    EXPECT_EQ(escape.firstEscapeRunStep, history.episodes()[0].stepCount);
}

}  // namespace
}  // namespace qnav
