// What one decision costs each learner, without the physics: the agent alone deciding (and
// learning) on observations recorded from a real run on the spiral, in a loop. "Decide" is the
// choice the robot waits for (the action values and the draw); "decide+learn" adds the update:
// one table entry, the traces, linear Q's features, or DQN's minibatch of 32 with Adam. DQN is
// measured with its replay ring full, as it runs after its first few hundred steps.
//
// Run: build/bin/qnav-bench --benchmark_filter=Learner  (or scripts/bench.sh).

#include "core/config/ParamRegistry.h"
#include "core/maze/MazeJson.h"
#include "core/runner/Simulation.h"

#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace qnav;

/// The observations of a run of the paper's learner on the spiral (a few thousand).
const std::vector<GroupedDistances>& recordedObservations() {
    static const std::vector<GroupedDistances> observations = [] {
        auto maze = loadMazeFile(std::string(QNAV_MAZE_DIR) + "/spiral.json");
        if (!maze.ok())
            throw std::runtime_error("cannot load spiral.json");
        SimulationParams p;
        p.episodes = 20;
        Simulation sim(*maze.value, p);
        sim.runAll();
        std::vector<GroupedDistances> out;
        for (std::size_t i = 0; i < sim.history().size(); ++i)
            out.push_back(
                GroupedDistances::ofWholeMillimetres(sim.history().steps()[i].readingsMm));
        return out;
    }();
    return observations;
}

AgentSettings settingsFor(const std::string& learner) {
    SimulationParams p;
    p = *setParameter(p, "learner", learner);
    p.protection = false;  // every step a choice and an update
    return agentSettingsOf(p);
}

void runLearner(benchmark::State& state, const std::string& learner, bool learn) {
    const auto& observations = recordedObservations();
    Agent agent(settingsFor(learner));
    Rng rng(1);
    agent.startEpisode(observations[0]);
    std::size_t next = 1;
    const auto oneStep = [&] {
        const AgentDecision decision = agent.decide(rng);
        benchmark::DoNotOptimize(decision.action);
        const GroupedDistances& seen = observations[next];
        next = next + 1 < observations.size() ? next + 1 : 1;
        if (learn) {
            benchmark::DoNotOptimize(agent.learn(decision, seen, false, rng).qAfter);
        } else {
            agent.startEpisode(seen);  // the next observation, nothing learned
        }
    };
    // DQN's ring fills (and the other learners' values take shape) before the clock starts.
    for (int i = 0; i < 3000; ++i)
        oneStep();
    for (auto _ : state)
        oneStep();
    state.SetItemsProcessed(state.iterations());
}

void BM_LearnerDecide_QLearning(benchmark::State& s) {
    runLearner(s, "q_learning", false);
}
void BM_LearnerDecideAndLearn_QLearning(benchmark::State& s) {
    runLearner(s, "q_learning", true);
}
void BM_LearnerDecideAndLearn_QLambda(benchmark::State& s) {
    runLearner(s, "q_lambda", true);
}
void BM_LearnerDecide_LinearQ(benchmark::State& s) {
    runLearner(s, "linear_q", false);
}
void BM_LearnerDecideAndLearn_LinearQ(benchmark::State& s) {
    runLearner(s, "linear_q", true);
}
void BM_LearnerDecide_Dqn(benchmark::State& s) {
    runLearner(s, "dqn", false);
}
void BM_LearnerDecideAndLearn_Dqn(benchmark::State& s) {
    runLearner(s, "dqn", true);
}

}  // namespace

BENCHMARK(BM_LearnerDecide_QLearning)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_LearnerDecideAndLearn_QLearning)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_LearnerDecideAndLearn_QLambda)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_LearnerDecide_LinearQ)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_LearnerDecideAndLearn_LinearQ)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_LearnerDecide_Dqn)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_LearnerDecideAndLearn_Dqn)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
