// Every classroom scenario shows what its description says. Each claim is measured over seeds
// 1..60 (fixed, so the test is deterministic) with up to 1000 steps, against the defaults on the
// same seeds, and the thresholds sit well inside what was measured (numbers in the comments),
// so a pass is not luck and a change of defaults that makes a text untrue fails here.
#include "core/config/Presets.h"
#include "core/config/Scenarios.h"
#include "core/experiments/RunAnalysis.h"
#include "core/experiments/Statistics.h"
#include "core/maze/MazeJson.h"
#include "core/runner/Simulation.h"

#include "tests/support/TestMazes.h"

#include "tests/support/ResultChecks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>

namespace qnav {
namespace {

constexpr std::uint64_t kFirstSeed = 1;
constexpr std::uint64_t kLastSeed = 60;

/// What the descriptions talk about, over the seeds (episode 1 of each).
struct Measures {
    double escapeRate = 0;
    double meanCollisions = 0;
    double runsWithACollision = 0;  ///< fraction of runs that hit something at least once
    double medianBackwardMoves = 0;
    double meanTurnAlternation = 0;  ///< turnAlternationFraction
    double meanTurnFraction = 0;
    double medianSteps = 0;  ///< a run that did not get out counts as 1000
    /// Of the runs longer than 150 steps: backing up less often after step 150 than before it,
    /// and not at all after it.
    double fewerBackwardAfter150 = 0;
    double noBackwardAfter150 = 0;
    /// Of the runs that did not get out: their last 100 steps repeat a two-step cycle (a[t] ==
    /// a[t-2] != a[t-1] for at least 90% of them) of L R L R or F B F B.
    double failedInTwoStepLoop = 0;
};

struct RunNumbers {
    bool escaped = false;
    int collisions = 0, backward = 0;
    double alternation = 0, turns = 0;
    std::size_t steps = 0;
    BackwardMoveSplit split;
    bool twoStepLoop = false;
};

/// Turning in place: the fraction of the run's steps that are L or R.
double turnFraction(const History& history) {
    const auto& steps = history.steps();
    if (steps.empty())
        return 0.0;
    const auto turns = std::count_if(steps.begin(), steps.end(), [](const StepRecord& s) {
        return s.action == Action::Left || s.action == Action::Right;
    });
    return static_cast<double>(turns) / static_cast<double>(steps.size());
}

/// `params` for one seed's run as the descriptions count it: `episodes` of up to 1000 steps.
SimulationParams seededRun(SimulationParams params, std::uint64_t seed, int episodes = 1) {
    params.seed = seed;
    params.maxSteps = 1000;
    params.episodes = episodes;
    return params;
}

RunNumbers runNumbers(const Maze& maze, SimulationParams params, std::uint64_t seed) {
    Simulation simulation(maze, seededRun(params, seed));
    simulation.runAll();
    const History& h = simulation.history();
    const EpisodeRecord& e = h.episodes().front();
    RunNumbers n;
    n.escaped = e.escaped;
    n.collisions = e.collisions;
    n.backward = e.backwardMoves;
    n.alternation = turnAlternationFraction(h);
    n.turns = turnFraction(h);
    n.steps = e.stepCount;
    n.split = backwardMovesAround(h, 150);
    if (!e.escaped && h.size() > 102) {
        int cycling = 0;
        for (std::size_t t = h.size() - 100; t < h.size(); ++t) {
            const Action a = h.steps()[t].action;
            if (a == h.steps()[t - 2].action && a != h.steps()[t - 1].action)
                ++cycling;
        }
        // The loops the descriptions name: turning L, R, L, R or driving F into a wall and being
        // backed off (F, B, F, B).
        const Action last = h.steps().back().action, before = h.steps()[h.size() - 2].action;
        const auto pairIs = [&](Action x, Action y) {
            return (last == x && before == y) || (last == y && before == x);
        };
        n.twoStepLoop = cycling >= 90 && (pairIs(Action::Left, Action::Right) ||
                                          pairIs(Action::Forward, Action::Backward));
    }
    return n;
}

using testing::bundledMaze;

Measures measure(const Maze& maze, const SimulationParams& params) {
    const std::size_t count = kLastSeed - kFirstSeed + 1;
    std::vector<RunNumbers> runs(count);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i = next++; i < count; i = next++)
            runs[i] = runNumbers(maze, params, kFirstSeed + i);
    };
    std::thread helper(work);  // two cores: results are stored by seed, so order does not matter
    work();
    helper.join();

    Measures m;
    std::vector<double> steps, backward;
    std::size_t longRuns = 0, failed = 0;
    for (const auto& r : runs) {
        m.escapeRate += r.escaped;
        m.meanCollisions += r.collisions;
        m.runsWithACollision += r.collisions > 0;
        m.meanTurnAlternation += r.alternation;
        m.meanTurnFraction += r.turns;
        steps.push_back(static_cast<double>(r.steps));
        backward.push_back(r.backward);
        if (r.split.stepsAfter > 0) {
            ++longRuns;
            m.fewerBackwardAfter150 += r.split.ratePer100After() < r.split.ratePer100Before();
            m.noBackwardAfter150 += r.split.after == 0;
        }
        if (!r.escaped) {
            ++failed;
            m.failedInTwoStepLoop += r.twoStepLoop;
        }
    }
    const double n = static_cast<double>(count);
    m.escapeRate /= n;
    m.meanCollisions /= n;
    m.runsWithACollision /= n;
    m.meanTurnAlternation /= n;
    m.meanTurnFraction /= n;
    m.medianSteps = quartiles(steps).median;
    m.medianBackwardMoves = quartiles(backward).median;
    if (longRuns) {
        m.fewerBackwardAfter150 /= static_cast<double>(longRuns);
        m.noBackwardAfter150 /= static_cast<double>(longRuns);
    }
    if (failed)
        m.failedInTwoStepLoop /= static_cast<double>(failed);
    return m;
}

/// Measured once per name and shared by the tests ("" = the defaults on the spiral).
const Measures& measuresOf(const std::string& scenarioName) {
    static std::map<std::string, Measures> cache;
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    if (auto it = cache.find(scenarioName); it != cache.end())
        return it->second;
    SimulationParams params;
    std::string mazeFile = "spiral.json";
    if (!scenarioName.empty()) {
        const Scenario* scenario = findScenario(scenarioName);
        if (!scenario)
            throw std::runtime_error("no scenario " + scenarioName);
        if (const std::string problem = testing::apply(params, applyScenario(params, *scenario));
            !problem.empty())
            throw std::runtime_error(problem);
        mazeFile = scenario->mazeFile;
    }
    return cache[scenarioName] = measure(bundledMaze(mazeFile), params);
}

const Measures& defaults() {
    return measuresOf("");
}

TEST(Scenarios, AreWellFormedAndShared) {
    ASSERT_GE(scenarios().size(), 7u);
    for (const auto& s : scenarios()) {
        SCOPED_TRACE(s.name);
        EXPECT_EQ(findScenario(s.name), &s);
        EXPECT_EQ(findPreset(s.name), nullptr) << "a scenario name must not hide a preset";
        EXPECT_FALSE(s.title.empty());
        EXPECT_GT(s.description.size(), 150u) << "two or three sentences on what to watch for";
        EXPECT_NO_THROW(bundledMaze(s.mazeFile));
        SimulationParams params;
        EXPECT_EQ(testing::apply(params, applyScenario(params, s)), "");
        SimulationParams viaPreset;
        EXPECT_EQ(testing::apply(viaPreset, applyPresetOrScenario(viaPreset, s.name)), "");
        EXPECT_EQ(viaPreset, params);
    }
    SimulationParams params;
    const auto problem = testing::apply(params, applyPresetOrScenario(params, "no-such-thing"));
    ASSERT_FALSE(problem.empty());
    EXPECT_NE(problem.find("paper-run"), std::string::npos);
    EXPECT_NE(problem.find("sarsa"), std::string::npos);
}

TEST(Scenarios, WrongHabitEditsTheSubHealthForwardColumn) {
    SimulationParams params;
    ASSERT_EQ(testing::apply(params, applyScenario(params, *findScenario("wrong-habit"))), "");
    for (std::size_t s = 0; s < kRankStateCount; ++s) {
        EXPECT_DOUBLE_EQ(params.rewards.subHealth[s][actionIndex(Action::Forward)], 5.0);
        EXPECT_EQ(params.rewards.subHealth[s][0], RewardTables::paper().subHealth[s][0]);
        EXPECT_EQ(params.rewards.health[s], RewardTables::paper().health[s]);
    }
}

TEST(Scenarios, TheDefaultsNearlyAlwaysGetOut) {
    // Measured over seeds 1..60: 60/60; median 231 steps; 28% of runs hit something.
    EXPECT_GE(defaults().escapeRate, 0.9);
}

TEST(Scenarios, PaperRunBacksUpMostlyEarly) {
    // Measured: 100% out, median 231 steps (242 over seeds 1..100); of 60 runs, 88% back up less
    // often after step 150 than before and 70% never do after it.
    const Measures& m = measuresOf("paper-run");
    EXPECT_GE(m.escapeRate, 0.9);
    EXPECT_GE(m.medianSteps, 200);
    EXPECT_LE(m.medianSteps, 270);
    EXPECT_GE(m.fewerBackwardAfter150, 0.7);
    EXPECT_GT(m.noBackwardAfter150, 0.55);
}

TEST(Scenarios, TauToZeroLocksIntoATwoStepLoop) {
    // Measured: 6 of 60 get out; all 54 that do not end in a two-step cycle.
    const Measures& m = measuresOf("tau-to-zero");
    EXPECT_GE(m.escapeRate, 0.03);
    EXPECT_LE(m.escapeRate, 0.2);
    EXPECT_GE(m.failedInTwoStepLoop, 0.9);
}

TEST(Scenarios, TauToZeroIsGreedyAfterAbout50Steps) {
    SimulationParams params;
    ASSERT_EQ(testing::apply(params, applyScenario(params, *findScenario("tau-to-zero"))), "");
    params.maxSteps = 60;
    Simulation simulation(bundledMaze("spiral.json"), params);
    simulation.runAll();
    // tau of the 50th learning step (protection moves do not decay it, so look it up by count).
    int learned = 0;
    for (const auto& step : simulation.history().steps())
        if (step.has(StepRecord::kLearned) && ++learned == 50) {
            EXPECT_LT(step.tau, 0.01);  // Q-values a unit apart: odds above e^100 to 1
        }
    EXPECT_GE(learned, 50);
}

TEST(Scenarios, NoiselessSonarDithers) {
    // Measured: L-R alternations 0.357 of step pairs against 0.120 with noise (3.0 times);
    // 60% get out.
    const Measures& m = measuresOf("noiseless-dither");
    EXPECT_GE(m.meanTurnAlternation, 2.5 * defaults().meanTurnAlternation);
    EXPECT_LE(m.meanTurnAlternation, 4.0 * defaults().meanTurnAlternation);
    EXPECT_GE(m.escapeRate, 0.35);
    EXPECT_LE(m.escapeRate, 0.75);
    EXPECT_LE(m.escapeRate, defaults().escapeRate - 0.25);
}

TEST(Scenarios, LargeDiscountTurnsInPlace) {
    // Measured: 64% of steps are turns (41% with beta 0.2); 52% get out.
    EXPECT_EQ(SimulationParams{}.beta, 0.2);  // the description compares with beta = 0.2
    const Measures& m = measuresOf("large-discount-spin");
    EXPECT_GT(m.meanTurnFraction, 0.55);
    EXPECT_GE(m.meanTurnFraction, defaults().meanTurnFraction + 0.15);
    EXPECT_GE(m.escapeRate, 0.3);
    EXPECT_LE(m.escapeRate, 0.7);
}

TEST(Scenarios, NoProtectionCollidesMoreButIsNotSlower) {
    // Measured: 8.2 collisions a run against 3.3 (2.5 times); 57% of runs hit something against
    // 28%; all get out; median 202 steps against 231.
    const Measures& m = measuresOf("no-protection-bumps");
    EXPECT_GE(m.meanCollisions, 2.0 * defaults().meanCollisions);
    EXPECT_GT(m.runsWithACollision, 0.5);
    EXPECT_GE(defaults().runsWithACollision, 0.15);
    EXPECT_LE(defaults().runsWithACollision, 0.4);
    EXPECT_GE(m.escapeRate, defaults().escapeRate - 0.03);
    EXPECT_LE(m.medianSteps, defaults().medianSteps - 10);
}

TEST(Scenarios, FieldTestConesGetOutInAbout220Steps) {
    // Measured: 100% out, median 219 steps, median 2 backward moves.
    const Measures& m = measuresOf("field-test-cones");
    EXPECT_GE(m.escapeRate, 0.9);
    EXPECT_GE(m.medianSteps, 190);
    EXPECT_LE(m.medianSteps, 250);
    EXPECT_LE(m.medianBackwardMoves, 5);
}

TEST(Scenarios, WrongHabitRamsTheWalls) {
    // Measured: median 489 backward moves; 37 collisions a run (11 times the defaults); 33% out.
    const Measures& m = measuresOf("wrong-habit");
    EXPECT_GE(m.medianBackwardMoves, 100);
    EXPECT_GE(m.meanCollisions, 3.0 * defaults().meanCollisions);
    EXPECT_GE(m.escapeRate, 0.15);
    EXPECT_LE(m.escapeRate, 0.45);
    EXPECT_LE(m.escapeRate, defaults().escapeRate - 0.4);
}

}  // namespace
}  // namespace qnav

namespace qnav {
namespace {

/// A scenario's parameters on the spiral.
SimulationParams scenarioParams(const std::string& name) {
    SimulationParams params;
    EXPECT_EQ(testing::apply(params, applyScenario(params, *findScenario(name))), "");
    return params;
}

TEST(Scenarios, TracesMoveAboutThreeValuesAStepAndStillGetOut) {
    // Measured over seeds 1..60, episode 1: SARSA(lambda) 3.13 values a learned step and 60/60
    // out (median 231.5 steps); Q-learning 0.99 (a value can stay as it was) and 60/60.
    const auto valuesMoved = [](const SimulationParams& base, int& escaped) {
        double moved = 0, learned = 0;
        escaped = 0;
        for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
            Simulation sim(bundledMaze(), seededRun(base, seed));
            while (!sim.allEpisodesDone()) {
                const std::vector<double> before = sim.qTable().values();
                if (!sim.step().has(StepRecord::kLearned))
                    continue;
                for (std::size_t i = 0; i < before.size(); ++i)
                    moved += sim.qTable().values()[i] != before[i] ? 1 : 0;
                ++learned;
            }
            escaped += sim.history().episodes().front().escaped ? 1 : 0;
        }
        return moved / learned;
    };
    int tracesOut = 0, tableOut = 0;
    EXPECT_GE(valuesMoved(scenarioParams("traces-reach-back"), tracesOut), 2.5);
    EXPECT_LE(valuesMoved(SimulationParams{}, tableOut), 1.0);
    EXPECT_GE(tracesOut, 54);  // nearly every run: 90% of 60
}

TEST(Scenarios, TheNetworkStartsSlowerAndCatchesUpByEpisodeFive) {
    // Measured over seeds 1..60: DQN episode 1 58/60 out, median 345.5 steps; episode 5 60/60,
    // median 177. The table: episode 1 median 231 (60/60); episode 5 median 178.5.
    const auto episodes = [](const SimulationParams& base) {
        std::vector<double> first, fifth;
        int fifthOut = 0;
        for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
            Simulation sim(bundledMaze(), seededRun(base, seed, 5));
            sim.runAll();
            const auto& e = sim.history().episodes();
            first.push_back(static_cast<double>(e[0].stepCount));
            fifth.push_back(static_cast<double>(e[4].stepCount));
            fifthOut += e[4].escaped ? 1 : 0;
        }
        return std::tuple{quartiles(first).median, quartiles(fifth).median, fifthOut};
    };
    const auto [networkFirst, networkFifth, networkOut] =
        episodes(scenarioParams("table-against-network"));
    const auto [tableFirst, tableFifth, tableOut] = episodes(SimulationParams{});
    EXPECT_GE(networkFirst, 1.3 * tableFirst);  // "about half again as many"
    EXPECT_LE(networkFirst, 1.7 * tableFirst);
    EXPECT_GE(networkOut, 54);
    EXPECT_GE(tableOut, 54);
    EXPECT_LE(networkFifth, 1.15 * tableFifth);  // "about the same"
    EXPECT_GE(networkFifth, 0.85 * tableFifth);
}

}  // namespace
}  // namespace qnav
