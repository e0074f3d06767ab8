// The episode runner: protection and its livelock guard, sub-health, terminated vs truncated
// updates, the learners' bootstraps, determinism, episodes, and the history's memory budget.
#include "core/runner/QTableCursor.h"
#include "core/runner/Simulation.h"

#include "core/maze/MazeJson.h"
#include "core/maze/MazeValidator.h"

#include "tests/support/StepsCsvText.h"
#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace qnav {
namespace {

using testing::corridorToExit;

Maze spiral() {
    return testing::bundledMaze();
}

/// The robot at the origin facing north in a long corridor whose left wall is `leftGapM` from
/// the centre (the body is 139.5 mm wide each side) and whose right wall is 1 m away; the exit is
/// far ahead.
Maze corridorWithLeftWall(double leftGapM) {
    Maze maze;
    maze.name = "left wall";
    maze.walls = {{{-leftGapM, -3.0}, {-leftGapM, 12.0}},
                  {{1.0, -3.0}, {1.0, 12.0}},
                  {{-leftGapM, -3.0}, {1.0, -3.0}}};
    maze.start = {{0.0, 0.0}, 90.0};
    maze.exit = {{-leftGapM, 10.0}, {1.0, 11.0}};
    return maze;
}

SimulationParams noiseless(std::uint64_t seed = 1) {
    SimulationParams p;
    p.sonarNoiseMm = 0.0;
    p.seed = seed;
    return p;
}

int minimumOf(const std::array<std::uint16_t, 3>& mm) {
    return *std::min_element(mm.begin(), mm.end());
}

std::vector<StepRecord> run(Simulation& simulation, int steps) {
    std::vector<StepRecord> records;
    for (int i = 0; i < steps && !simulation.allEpisodesDone(); ++i)
        records.push_back(simulation.step());
    return records;
}

TEST(Simulation, TestMazesAreValid) {
    for (const Maze& maze : {corridorWithLeftWall(0.2), corridorWithLeftWall(0.35),
                             corridorToExit(0.05), corridorToExit(0.5)})
        EXPECT_FALSE(hasErrors(validateMaze(maze))) << maze.name;
}

TEST(Simulation, ProtectionBacksUpBelow170mm) {
    // Unit 0 is 100 mm left of the centre, the wall 200 mm: it reads 100 mm (< 170).
    Simulation simulation(corridorWithLeftWall(0.2), noiseless());
    const QTable before = simulation.qTable();
    DecisionDetail detail;
    const StepRecord first = simulation.step({}, &detail);
    EXPECT_EQ(first.readingsMm[0], 100);
    EXPECT_TRUE(first.has(StepRecord::kProtection));
    EXPECT_EQ(first.action, Action::Backward);
    EXPECT_EQ(first.reward, 0.0);
    EXPECT_FALSE(first.has(StepRecord::kLearned));
    EXPECT_EQ(simulation.qTable(), before);                 // no update
    EXPECT_EQ(simulation.tau(), simulation.params().tau0);  // no decay
    EXPECT_EQ(detail.probabilities, (ActionProbabilities{0.0, 0.0, 0.0}));
    EXPECT_LT(simulation.robotPose().positionM.y(), -0.09);  // it did back up 100 mm
    EXPECT_EQ(simulation.history().episodes().back().backwardMoves, 1);
}

TEST(Simulation, NeverTwoProtectionMovesInARow) {
    // Backing up does not clear the wall beside the robot: the literal rule would back up forever.
    Simulation simulation(corridorWithLeftWall(0.2), noiseless());
    const StepRecord first = simulation.step();
    ASSERT_TRUE(first.has(StepRecord::kProtection));
    const StepRecord second = simulation.step();
    EXPECT_LT(minimumOf(second.readingsMm), 170);       // still too close ...
    EXPECT_FALSE(second.has(StepRecord::kProtection));  // ... but the learner chooses
    EXPECT_NE(second.action, Action::Backward);
    EXPECT_TRUE(second.has(StepRecord::kLearned));

    // Over a long run: protection exactly when too close and the previous move was not one.
    const auto records = run(simulation, 300);
    std::vector<StepRecord> all{first, second};
    all.insert(all.end(), records.begin(), records.end());
    int protections = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const bool close = minimumOf(all[i].readingsMm) < 170;
        const bool previous = i > 0 && all[i - 1].has(StepRecord::kProtection);
        EXPECT_EQ(all[i].has(StepRecord::kProtection), close && !previous) << "step " << i;
        // What the display shows is recorded: the zone, and the guard that let the learner on.
        EXPECT_EQ(all[i].has(StepRecord::kProtectionZone), close) << "step " << i;
        EXPECT_EQ(all[i].guarded(), close && previous) << "step " << i;
        EXPECT_EQ(all[i].action == Action::Backward, all[i].has(StepRecord::kProtection));
        protections += all[i].has(StepRecord::kProtection) ? 1 : 0;
    }
    EXPECT_GE(protections, 2);
}

TEST(Simulation, ProtectionThresholdIsAParameter) {
    // 200 mm from the wall, unit 0 reads 200: no protection at 170 mm, protection at 250 mm.
    SimulationParams params = noiseless();
    Simulation at170(corridorWithLeftWall(0.3), params);
    const StepRecord a = at170.step();
    EXPECT_EQ(a.readingsMm[0], 200);
    EXPECT_FALSE(a.has(StepRecord::kProtection));
    params.protectMm = 250.0;
    Simulation at250(corridorWithLeftWall(0.3), params);
    EXPECT_TRUE(at250.step().has(StepRecord::kProtection));
    // protection = 0, or protect_mm = 0, turns it off.
    params = noiseless();
    params.protection = false;
    Simulation off(corridorWithLeftWall(0.2), params);
    for (const auto& r : run(off, 50)) {
        EXPECT_FALSE(r.has(StepRecord::kProtection));
        EXPECT_FALSE(r.has(StepRecord::kProtectionZone));  // no zone when protection is off
    }
    params = noiseless();
    params.protectMm = 0.0;
    Simulation zero(corridorWithLeftWall(0.2), params);
    for (const auto& r : run(zero, 50))
        EXPECT_FALSE(r.has(StepRecord::kProtection));
}

TEST(Simulation, SubHealthBelow300mmSelectsTheSubHealthRewards) {
    // 350 mm from the wall unit 0 reads 250 mm: sub-health, but no protection.
    Simulation simulation(corridorWithLeftWall(0.35), noiseless());
    DecisionDetail detail;
    const StepRecord first = simulation.step({}, &detail);
    EXPECT_EQ(first.readingsMm[0], 250);
    EXPECT_FALSE(first.has(StepRecord::kProtection));
    EXPECT_LT(minimumOf(first.nextReadingsMm), 300);
    EXPECT_TRUE(first.has(StepRecord::kSubHealth));
    // Left nearest (250); the front cone's edge meets the left wall at 640 mm; right 900 mm.
    EXPECT_EQ(first.readingsMm[1], 900);
    EXPECT_EQ(kRankStateLabels[first.state], "132");
    const RewardTables paper = RewardTables::paper();
    EXPECT_EQ(first.reward, paper.subHealth[first.state][static_cast<std::size_t>(first.action)]);
    EXPECT_EQ(first.reward, paper.reward(detail.rankState, first.action, true));

    // With the threshold at 200 mm the same step is health.
    SimulationParams params = noiseless();
    params.subHealthMm = 200.0;
    Simulation relaxed(corridorWithLeftWall(0.35), params);
    const StepRecord healthy = relaxed.step();
    EXPECT_EQ(healthy.action, first.action);  // same seed, same draw
    EXPECT_FALSE(healthy.has(StepRecord::kSubHealth));
    EXPECT_EQ(healthy.reward,
              paper.health[healthy.state][static_cast<std::size_t>(healthy.action)]);
}

TEST(Simulation, RewardAndSubHealthFollowTheRulesOnEveryStep) {
    Simulation simulation(spiral(), SimulationParams{});
    const RewardTables paper = RewardTables::paper();
    for (const auto& r : run(simulation, 400)) {
        EXPECT_EQ(r.has(StepRecord::kSubHealth), minimumOf(r.nextReadingsMm) < 300);
        EXPECT_EQ(r.has(StepRecord::kSubHealthBefore), minimumOf(r.readingsMm) < 300);
        if (r.has(StepRecord::kProtection)) {
            EXPECT_EQ(r.reward, 0.0);
        } else {
            const auto& table = r.has(StepRecord::kSubHealth) ? paper.subHealth : paper.health;
            EXPECT_EQ(r.reward, table[r.state][static_cast<std::size_t>(r.action)]);
        }
    }
}

/// Gives F the value 10 in every state: with a tiny tau the choice is F.
void makeForwardGreedy(Simulation& simulation) {
    QTable table(6);
    for (int s = 0; s < 6; ++s)
        table.setValue(s, Action::Forward, 10.0);
    simulation.setQTable(table);
}

SimulationParams greedyParams() {
    SimulationParams p = noiseless();
    p.tau0 = 1e-6;
    p.tauMin = 0.0;
    return p;
}

TEST(Simulation, TerminatedStepDoesNotBootstrap) {
    Simulation simulation(corridorToExit(0.05), greedyParams());
    makeForwardGreedy(simulation);
    DecisionDetail detail;
    const StepRecord r = simulation.step({}, &detail);
    ASSERT_EQ(r.action, Action::Forward);
    EXPECT_TRUE(detail.terminated);
    EXPECT_FALSE(detail.truncated);
    EXPECT_TRUE(r.has(StepRecord::kEscaped));
    EXPECT_EQ(detail.bootstrap, 0.0);
    EXPECT_EQ(detail.target, r.reward);
    EXPECT_EQ(r.update, (1.0 - 0.5) * 10.0 + 0.5 * r.reward);
    EXPECT_FALSE(simulation.episodeRunning());
    EXPECT_TRUE(simulation.allEpisodesDone());
    ASSERT_EQ(simulation.history().episodes().size(), 1u);
    EXPECT_TRUE(simulation.history().episodes()[0].escaped);
    EXPECT_TRUE(simulation.history().episodes()[0].finished);
}

TEST(Simulation, NonTerminalStepBootstraps) {
    Simulation simulation(corridorToExit(0.5), greedyParams());
    makeForwardGreedy(simulation);
    DecisionDetail detail;
    const StepRecord r = simulation.step({}, &detail);
    ASSERT_EQ(r.action, Action::Forward);
    EXPECT_FALSE(detail.terminated);
    EXPECT_FALSE(r.has(StepRecord::kEscaped));
    EXPECT_EQ(detail.bootstrap, 10.0);  // max Q(s') before the update
    EXPECT_EQ(r.update,
              movedTowardTarget(10.0, temporalDifferenceTarget(r.reward, 10.0, false, 0.2), 0.5));
    EXPECT_EQ(r.update, 0.5 * 10.0 + 0.5 * (r.reward + 0.2 * 10.0));
    EXPECT_TRUE(simulation.episodeRunning());
}

TEST(Simulation, TruncatedStepStillBootstraps) {
    SimulationParams params = greedyParams();
    params.maxSteps = 2;
    Simulation simulation(corridorToExit(3.0), params);
    makeForwardGreedy(simulation);
    simulation.step();
    const QTable before = simulation.qTable();
    DecisionDetail detail;
    const StepRecord r = simulation.step({}, &detail);
    EXPECT_TRUE(detail.truncated);
    EXPECT_FALSE(detail.terminated);
    EXPECT_TRUE(r.has(StepRecord::kTruncated));
    EXPECT_FALSE(r.has(StepRecord::kEscaped));
    EXPECT_EQ(detail.bootstrap, before.rowMax(r.nextState));
    EXPECT_NE(detail.bootstrap, 0.0);
    EXPECT_EQ(r.update, movedTowardTarget(
                            before.value(r.state, r.action),
                            temporalDifferenceTarget(r.reward, detail.bootstrap, false, 0.2), 0.5));
    EXPECT_FALSE(simulation.episodeRunning());
    EXPECT_FALSE(simulation.history().episodes()[0].escaped);
    EXPECT_TRUE(simulation.history().episodes()[0].finished);
}

/// Runs `steps` steps, keeping each step's record, detail and the table before it.
struct Trace {
    std::vector<StepRecord> records;
    std::vector<DecisionDetail> details;
    std::vector<QTable> tablesBefore;
};

Trace trace(Simulation& simulation, int steps) {
    Trace t;
    for (int i = 0; i < steps && !simulation.allEpisodesDone(); ++i) {
        t.tablesBefore.push_back(simulation.qTable());
        DecisionDetail detail;
        t.records.push_back(simulation.step({}, &detail));
        t.details.push_back(detail);
    }
    return t;
}

/// The defaults with enough episodes that a 300-step trace never runs out of steps.
SimulationParams severalEpisodes(LearnerKind learner = LearnerKind::QLearning) {
    SimulationParams params;
    params.learner = learner;
    params.episodes = 5;
    return params;
}

TEST(Simulation, QLearningBootstrapsOnTheRowMaximumBeforeTheUpdate) {
    Simulation simulation(spiral(), severalEpisodes());
    const Trace t = trace(simulation, 300);
    int checked = 0;
    for (std::size_t k = 0; k < t.records.size(); ++k) {
        const auto& r = t.records[k];
        if (r.has(StepRecord::kProtection) || r.has(StepRecord::kEscaped))
            continue;
        EXPECT_EQ(t.details[k].bootstrap, t.tablesBefore[k].rowMax(r.nextState)) << k;
        EXPECT_EQ(t.details[k].qBefore, t.tablesBefore[k].value(r.state, r.action)) << k;
        ++checked;
    }
    EXPECT_GT(checked, 200);
}

TEST(Simulation, SarsaBootstrapsOnTheActionItTakesNext) {
    Simulation simulation(spiral(), severalEpisodes(LearnerKind::Sarsa));
    const Trace t = trace(simulation, 300);
    int checked = 0;
    for (std::size_t k = 0; k + 1 < t.records.size(); ++k) {
        const auto& r = t.records[k];
        const auto& next = t.records[k + 1];
        if (r.has(StepRecord::kProtection) || next.has(StepRecord::kProtection) ||
            r.has(StepRecord::kEscaped) || r.has(StepRecord::kTruncated))
            continue;
        EXPECT_EQ(t.details[k].bootstrap, t.tablesBefore[k].value(r.nextState, next.action)) << k;
        ++checked;
    }
    EXPECT_GT(checked, 150);
}

TEST(Simulation, ExpectedSarsaBootstrapsOnThePolicysExpectation) {
    Simulation simulation(spiral(), severalEpisodes(LearnerKind::ExpectedSarsa));
    const Trace t = trace(simulation, 300);
    int checked = 0;
    for (std::size_t k = 0; k + 1 < t.records.size(); ++k) {
        const auto& r = t.records[k];
        if (r.has(StepRecord::kProtection) || r.has(StepRecord::kEscaped))
            continue;
        const auto row = t.tablesBefore[k].row(r.nextState);
        const auto p = boltzmannProbabilities(row, t.records[k + 1].tau);
        EXPECT_DOUBLE_EQ(t.details[k].bootstrap, p[0] * row[0] + p[1] * row[1] + p[2] * row[2])
            << k;
        ++checked;
    }
    EXPECT_GT(checked, 200);
}

TEST(Simulation, TemperatureDecaysOnLearningStepsToItsFloor) {
    Simulation simulation(spiral(), SimulationParams{});
    const auto records = run(simulation, 200);
    double tau = 0.9;
    for (const auto& r : records) {
        EXPECT_EQ(r.tau, tau);
        if (!r.has(StepRecord::kProtection))
            tau = std::max(SimulationParams{}.tauMin, tau * 0.9);
    }
    EXPECT_EQ(simulation.tau(), SimulationParams{}.tauMin);
    // The literal paper: no floor, tau reaches 0 after enough steps and stays finite.
    SimulationParams literal;
    literal.tauMin = 0.0;
    literal.maxSteps = 8000;
    Simulation paper(spiral(), literal);
    for (const auto& r : run(paper, 8000)) {
        ASSERT_TRUE(std::isfinite(r.update));
        ASSERT_GE(r.tau, 0.0);
    }
}

TEST(Simulation, BaselinePoliciesDoNotLearn) {
    SimulationParams params;
    params.policy = PolicyKind::Random;
    Simulation random(spiral(), params);
    for (const auto& r : run(random, 100))
        EXPECT_FALSE(r.has(StepRecord::kLearned));
    EXPECT_EQ(random.qTable(), QTable(6));

    params.policy = PolicyKind::LargestDistance;
    Simulation rule(spiral(), params);
    for (const auto& r : run(rule, 100)) {
        EXPECT_FALSE(r.has(StepRecord::kLearned));
        if (r.has(StepRecord::kProtection))
            continue;
        const GroupedDistances d{double(r.readingsMm[0]), double(r.readingsMm[1]),
                                 double(r.readingsMm[2])};
        const auto p = largestDistanceProbabilities(d);
        EXPECT_EQ(p[static_cast<std::size_t>(r.action)], 1.0);
    }
}

TEST(Simulation, SameSeedGivesIdenticalStepsCsv) {
    SimulationParams params;
    params.seed = 7;
    params.maxSteps = 300;
    Simulation a(spiral(), params), b(spiral(), params);
    a.runAll();
    b.runAll();
    const std::string csv = testing::stepsCsvOf(a);
    EXPECT_EQ(csv, testing::stepsCsvOf(b));
    EXPECT_GT(csv.size(), 300u * 100u);

    params.seed = 8;
    Simulation c(spiral(), params);
    c.runAll();
    EXPECT_NE(testing::stepsCsvOf(c), csv);

    // Resetting replays the same run; so does drawing the rear sonars.
    a.resetLearning();
    a.runAll();
    EXPECT_EQ(testing::stepsCsvOf(a), csv);
    params.seed = 7;
    Simulation rear(spiral(), params);
    rear.setScanRear(true);
    rear.runAll();
    EXPECT_EQ(testing::stepsCsvOf(rear), csv);
    EXPECT_TRUE(rear.currentScan().rearScanned);
}

TEST(Simulation, SubstepCallbackDoesNotChangeTheRun) {
    SimulationParams params;
    params.maxSteps = 100;
    Simulation quiet(spiral(), params), watched(spiral(), params);
    quiet.runAll();
    long calls = 0;
    while (!watched.allEpisodesDone())
        watched.step([&](const Pose2&) { ++calls; });
    EXPECT_EQ(testing::stepsCsvOf(quiet), testing::stepsCsvOf(watched));
    EXPECT_GT(calls, 100 * 5);
    EXPECT_GT(watched.physicsCounters().worldSteps, 0u);
    EXPECT_GT(watched.physicsCounters().rayCasts, 0u);
}

TEST(Simulation, EscapesTheSpiralWithTheDefaults) {
    // Seed 3 is one of the 38 of seeds 1..40 that escape in the first episode.
    SimulationParams params;
    params.seed = 3;
    Simulation simulation(spiral(), params);
    const EpisodeRecord& episode = simulation.runEpisode();
    EXPECT_TRUE(episode.escaped);
    EXPECT_LT(episode.stepCount, 1000u);
    EXPECT_TRUE(simulation.history().steps().back().has(StepRecord::kEscaped));
    EXPECT_TRUE(simulation.maze().exit.contains(episode.finalPose().positionM));
}

TEST(Simulation, EpisodesKeepTheQTableAndRestartAtTheStart) {
    SimulationParams params;
    params.episodes = 3;
    params.maxSteps = 150;
    Simulation simulation(spiral(), params);
    simulation.runAll();
    const auto& episodes = simulation.history().episodes();
    ASSERT_EQ(episodes.size(), 3u);
    EXPECT_EQ(simulation.episodeNumber(), 3);
    EXPECT_TRUE(simulation.allEpisodesDone());
    for (std::size_t e = 0; e < 3; ++e) {
        EXPECT_EQ(episodes[e].episode, static_cast<int>(e) + 1);
        EXPECT_TRUE(episodes[e].finished);
        const StepRecord& first = simulation.history().steps()[episodes[e].firstStep];
        EXPECT_FLOAT_EQ(first.xM, 0.0f);
        EXPECT_FLOAT_EQ(first.yM, 0.0f);
        EXPECT_EQ(first.tEpisodeS, 0.0f);
    }
    EXPECT_EQ(simulation.history().startTables().front().values, QTable(6).values());
    EXPECT_EQ(QTableCursor::tableAfter(simulation.history(), simulation.history().size() - 1),
              simulation.qTable());
}

TEST(Simulation, UpdateParamsKeepsTheLearningRunsSettingsUntilAReset) {
    Simulation simulation(spiral(), SimulationParams{});
    SimulationParams params;
    params.eta = 0.3;
    params.seed = 99;
    simulation.updateParams(params);
    EXPECT_EQ(simulation.params().eta, 0.3);
    EXPECT_EQ(simulation.learningRunParams().seed, 1u);
    simulation.resetLearning();
    EXPECT_EQ(simulation.learningRunParams().seed, 99u);
    EXPECT_EQ(simulation.learningRunParams().eta, 0.3);
}

TEST(Simulation, SetQTableChecksTheStateCount) {
    Simulation simulation(spiral(), SimulationParams{});
    EXPECT_THROW(simulation.setQTable(QTable(12)), std::invalid_argument);
    QTable table(6);
    table.setValue(2, Action::Left, 1.5);
    simulation.setQTable(table);
    EXPECT_EQ(simulation.qTable(), table);
}

TEST(Simulation, StepRecordFitsTheMemoryBudget) {
    EXPECT_LE(sizeof(StepRecord), 64u);
    History history;
    history.beginEpisode(1, std::vector<double>(18, 0.0));
    const std::size_t steps = 100000;
    for (std::size_t i = 0; i < steps; ++i) {
        StepRecord r;
        r.state = static_cast<std::uint8_t>(i % 6);
        r.action = static_cast<Action>(i % 3);
        r.update = static_cast<double>(i);
        r.flags = StepRecord::kLearned;
        history.append(r);
    }
    EXPECT_EQ(history.size(), steps);
    EXPECT_EQ(history.episodes()[0].stepCount, steps);
    // 64 bytes a step at most: 10^5 steps in under 6.4 MB, 10^6 in under 64 MB.
    EXPECT_LT(history.memoryBytes(), 6'400'000u);
    EXPECT_GE(history.memoryBytes(), steps * sizeof(StepRecord));
    // The Q-table after any step is rebuilt from the records.
    const auto q = QTableCursor::tableAfter(history, steps - 1);
    for (int s = 0; s < 6; ++s)
        for (int a = 0; a < 3; ++a) {
            // The last step with state s and action a: i % 6 == s and i % 3 == a.
            std::size_t last = 0;
            for (std::size_t i = steps - 1; i + 1 > 0; --i)
                if (i % 6 == static_cast<std::size_t>(s) && i % 3 == static_cast<std::size_t>(a)) {
                    last = i;
                    break;
                }
            const bool possible = (s % 3) == a;
            EXPECT_EQ(q.row(s)[static_cast<std::size_t>(a)], possible ? double(last) : 0.0);
        }
}

}  // namespace
}  // namespace qnav
