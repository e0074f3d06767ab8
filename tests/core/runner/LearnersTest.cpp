// Every learner beyond the paper's through the whole runner: the history rebuilds its values to
// the agent's bit after every step (traces and features made again from the steps), the same
// seed gives the same bytes and another seed others, and a batch gives the same runs on one
// thread as on two. Q(lambda)'s update and Watkins' cut are checked on numbers worked out here.
#include "core/config/ParamRegistry.h"
#include "core/experiments/Batch.h"
#include "core/runner/QTableCursor.h"
#include "core/runner/Simulation.h"

#include "tests/support/StepsCsvText.h"
#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace qnav {
namespace {

struct LearnerCase {
    std::string name;
    std::map<std::string, std::string> set;
};

void PrintTo(const LearnerCase& c, std::ostream* out) {
    *out << c.name;
}

std::vector<LearnerCase> learnerCases() {
    return {{"q_lambda", {{"learner", "q_lambda"}}},
            {"q_lambda_accumulating",
             {{"learner", "q_lambda"}, {"traces", "accumulating"}, {"beta", "0.9"}}},
            {"sarsa_lambda", {{"learner", "sarsa_lambda"}, {"lambda", "0.95"}}},
            {"sarsa_lambda_binned", {{"learner", "sarsa_lambda"}, {"encoding", "binned"}}},
            {"linear_q", {{"learner", "linear_q"}}},
            {"linear_q_distances_only",
             {{"learner", "linear_q"}, {"linear_rank_features", "0"}, {"rbf_centres", "4"}}},
            {"dqn", {{"learner", "dqn"}, {"dqn_hidden", "16"}}}};
}

SimulationParams paramsOf(const LearnerCase& c, std::uint64_t seed = 5) {
    SimulationParams p;
    for (const auto& [key, value] : c.set) {
        auto changed = setParameter(p, key, value);
        EXPECT_TRUE(changed.ok()) << key;
        p = *changed;
    }
    p.seed = seed;
    p.maxSteps = 400;
    p.episodes = 4;
    return p;
}

class Learners : public ::testing::TestWithParam<LearnerCase> {};

TEST_P(Learners, TheHistoryRebuildsTheAgentsValuesAfterEveryStep) {
    Simulation sim(testing::bundledMaze(), paramsOf(GetParam()));
    if (learnsNetwork(sim.agent().learner())) {
        // No table to rebuild: the history keeps Q(o, a) after each step, the network's own.
        while (!sim.allEpisodesDone()) {
            const StepRecord r = sim.step();
            if (r.action == Action::Backward)
                continue;
            const auto q =
                sim.agent().network().values(GroupedDistances::ofWholeMillimetres(r.readingsMm));
            ASSERT_EQ(r.update, q[static_cast<std::size_t>(actionIndex(r.action))]);
        }
        QTableCursor cursor(sim.history());
        ASSERT_TRUE(cursor.advance());
        EXPECT_TRUE(cursor.table().values().empty());
        return;
    }
    std::vector<std::vector<double>> agentValues;
    while (!sim.allEpisodesDone()) {
        sim.step();
        agentValues.push_back(sim.qTable().values());
    }
    ASSERT_GT(agentValues.size(), 400u);  // more than one episode
    bool changedSeveral = false;
    std::size_t k = 0;
    std::vector<double> before = sim.history().startTables().front().values;
    for (QTableCursor cursor(sim.history()); cursor.advance(); ++k) {
        ASSERT_EQ(cursor.table().values(), agentValues[k]) << "after step " << k;
        std::size_t changed = 0;
        for (std::size_t i = 0; i < before.size(); ++i)
            changed += before[i] != agentValues[k][i] ? 1 : 0;
        changedSeveral = changedSeveral || changed > 1;
        before = agentValues[k];
    }
    EXPECT_TRUE(changedSeveral) << "no step changed more than one value";
    // A seek from a kept table far into the run, and back, lands on the same values.
    const std::size_t last = agentValues.size() - 1;
    EXPECT_EQ(QTableCursor::tableAfter(sim.history(), last).values(), agentValues[last]);
    EXPECT_EQ(QTableCursor::tableAfter(sim.history(), last / 2).values(), agentValues[last / 2]);
}

TEST_P(Learners, TheSameSeedGivesTheSameBytesAndAnotherSeedOthers) {
    Simulation a(testing::bundledMaze(), paramsOf(GetParam(), 11));
    Simulation b(testing::bundledMaze(), paramsOf(GetParam(), 11));
    Simulation c(testing::bundledMaze(), paramsOf(GetParam(), 12));
    a.runAll();
    b.runAll();
    c.runAll();
    const std::string csv = testing::stepsCsvOf(a);
    EXPECT_EQ(csv, testing::stepsCsvOf(b));
    EXPECT_NE(csv, testing::stepsCsvOf(c));
}

TEST_P(Learners, ABatchGivesTheSameRunsOnOneThreadAsOnTwo) {
    const SimulationParams params = paramsOf(GetParam());
    const Maze maze = testing::bundledMaze();
    const BatchResult one = runBatch(maze, params, 1, 6, 1);
    const BatchResult two = runBatch(maze, params, 1, 6, 2);
    ASSERT_EQ(one.runs.size(), two.runs.size());
    for (std::size_t r = 0; r < one.runs.size(); ++r) {
        ASSERT_EQ(one.runs[r].episodes.size(), two.runs[r].episodes.size());
        for (std::size_t e = 0; e < one.runs[r].episodes.size(); ++e) {
            EXPECT_EQ(one.runs[r].episodes[e].steps, two.runs[r].episodes[e].steps);
            EXPECT_EQ(one.runs[r].episodes[e].escaped, two.runs[r].episodes[e].escaped);
            EXPECT_EQ(one.runs[r].episodes[e].collisions, two.runs[r].episodes[e].collisions);
        }
    }
}

// A run restored at any of its checkpoints goes on exactly as it went: the checkpoint keeps
// DQN's networks, Adam's moments and the replay ring, which a table learner has none of.
TEST(Dqn, ARunRestoredAtACheckpointGoesOnExactly) {
    SimulationParams p = paramsOf({"dqn", {{"learner", "dqn"}, {"dqn_hidden", "8"}}}, 3);
    p.episodes = 60;
    p.maxSteps = 500;
    Simulation sim(testing::bundledMaze(), p);
    sim.runAll();
    const RunJournal& journal = sim.journal();
    ASSERT_GE(journal.checkpoints.size(), 3u);
    for (std::size_t k = 1; k < journal.checkpoints.size(); ++k) {
        auto restored = Simulation::restore(testing::bundledMaze(), journal, k);
        const std::size_t from = journal.checkpoints[k].step;
        const std::size_t until = std::min(from + 600, sim.history().size());
        ASSERT_TRUE(restored->replayInputs(journal, until));
        for (std::size_t i = 0; i < until - from; ++i) {
            const StepRecord& a = sim.history().steps()[from + i];
            const StepRecord& b = restored->history().steps()[i];
            ASSERT_EQ(a.update, b.update) << "checkpoint " << k << ", step " << from + i;
            ASSERT_EQ(a.action, b.action);
            ASSERT_EQ(a.xM, b.xM);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EveryNewLearner, Learners, ::testing::ValuesIn(learnerCases()),
                         [](const auto& test) { return test.param.name; });

// Q(lambda) on hand-fed distances: each learned step moves every traced entry by eta * delta
// times its trace, the traces decaying by beta * lambda, and cut to nothing after an action that
// was not greedy.
TEST(QLambda, EveryTracedEntryMovesAndAnExploratoryActionCutsTheTraces) {
    AgentSettings settings;
    settings.learner = LearnerKind::QLambda;
    settings.lambda = 0.5;
    settings.tauMin = 5.0;  // hot: both greedy and exploratory actions are drawn
    settings.tau0 = 5.0;
    const double decay = settings.beta * settings.lambda;
    int cuts = 0, decays = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        Agent agent(settings);
        agent.startEpisode({800.0, 1500.0, 1200.0});
        Rng rng(seed);
        // Two states visited in turn, so that their rows soon hold values an action can miss.
        std::vector<GroupedDistances> path;
        for (int i = 0; i < 6; ++i)
            path.insert(path.end(), {{1500.0, 800.0, 1200.0}, {800.0, 1500.0, 1200.0}});
        std::vector<double> expected = agent.qTable().values();
        std::vector<double> traces(expected.size(), 0.0);
        for (const GroupedDistances& next : path) {
            const QTable table = agent.qTable();
            const AgentDecision d = agent.decide(rng);
            const AgentLearning l = agent.learn(d, next, false, rng);
            const std::size_t index = qTableIndex(d.state, actionIndex(d.action));
            const bool greedy = isGreedyAction(table.row(d.state), d.action);
            const double bootstrap = table.rowMax(agent.state());
            const double step =
                settings.eta * (l.reward + settings.beta * bootstrap - table.values()[index]);
            for (double& e : traces)
                e *= greedy ? decay : 0.0;
            (greedy ? decays : cuts) += 1;
            traces[index] = 1.0;
            for (std::size_t i = 0; i < expected.size(); ++i)
                expected[i] += traces[i] != 0.0 ? step * traces[i] : 0.0;
            for (std::size_t i = 0; i < expected.size(); ++i)
                EXPECT_NEAR(agent.qTable().values()[i], expected[i], 1e-12) << "seed " << seed;
            EXPECT_EQ(l.traceDecay, greedy ? decay : 0.0);
            EXPECT_EQ(l.valueStep, step);
        }
    }
    EXPECT_GT(cuts, 0);
    EXPECT_GT(decays, 0);
}

}  // namespace
}  // namespace qnav
