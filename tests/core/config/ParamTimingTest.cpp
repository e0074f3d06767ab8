// Each parameter's ParamSpec::timing checked by behaviour, not by reading the flag: two
// simulations of the same run, one of which gets a changed value in the middle of its first
// episode, are compared step by step for the rest of that episode, then over the next episode,
// then after Reset learning. A key that acts now makes the rest of the episode differ; one that
// acts from the next episode leaves the episode alone but changes the next; one that acts after
// Reset learning changes neither, only the run after the reset.
#include "core/config/ParamRegistry.h"
#include "core/runner/Simulation.h"

#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace qnav {
namespace {

/// What the other settings must be for a change of the key to show at all (epsilon needs
/// epsilon-greedy exploration...), and the changed value.
struct Probe {
    std::map<std::string, std::string> base;
    std::string changed;
};

/// One probe per registry key: the test fails on a key without one.
const std::map<std::string, Probe>& probes() {
    static const std::map<std::string, Probe> table{
        {"eta", {{}, "0.9"}},
        {"beta", {{}, "0.9"}},
        {"tau0", {{}, "0.3"}},
        {"tau_decay", {{{"tau_min", "0"}}, "0.5"}},  // with a floor the decay stops at once
        {"tau_min", {{}, "2"}},
        {"exploration", {{}, "epsilon_greedy"}},
        {"epsilon", {{{"exploration", "epsilon_greedy"}}, "0.9"}},
        {"learner", {{{"tau_min", "3"}}, "sarsa"}},  // a hot policy: SARSA's bootstrap differs
        {"lambda", {{{"learner", "q_lambda"}}, "0.1"}},
        {"traces", {{{"learner", "sarsa_lambda"}, {"lambda", "1"}, {"beta", "1"}}, "accumulating"}},
        {"rbf_centres", {{{"learner", "linear_q"}}, "3"}},
        {"rbf_max_mm", {{{"learner", "linear_q"}}, "500"}},
        {"linear_rank_features", {{{"learner", "linear_q"}}, "0"}},
        {"dqn_hidden", {{{"learner", "dqn"}}, "8"}},
        {"dqn_layers", {{{"learner", "dqn"}}, "1"}},
        {"dqn_learning_rate", {{{"learner", "dqn"}, {"dqn_batch", "4"}}, "0.5"}},
        {"dqn_batch", {{{"learner", "dqn"}, {"dqn_batch", "4"}}, "8"}},
        {"dqn_replay", {{{"learner", "dqn"}, {"dqn_batch", "4"}}, "5"}},
        {"dqn_target_steps", {{{"learner", "dqn"}, {"dqn_batch", "4"}}, "1"}},
        {"policy", {{}, "random"}},
        {"encoding", {{}, "binned"}},
        {"far_mm", {{{"encoding", "binned"}}, "400"}},
        {"protect_mm", {{}, "450"}},
        {"subhealth_mm", {{}, "1500"}},
        {"protection", {{{"protect_mm", "450"}}, "0"}},
        {"forward_mm", {{}, "300"}},
        {"backward_mm", {{{"protect_mm", "450"}}, "300"}},
        {"turn_deg", {{}, "45"}},
        {"sonar_noise_mm", {{}, "0"}},
        {"sonar_rays", {{}, "1"}},
        {"drive_speed_mm_s", {{}, "1000"}},
        {"turn_speed_deg_s", {{}, "300"}},
        {"physics_hz", {{}, "240"}},
        {"max_steps", {{}, "25"}},  // changed at step 20 of 40: the episode ends at 25
        {"episodes", {{}, "3"}},    // seen in allEpisodesDone() at the end of the episode
        {"seed", {{}, "12345"}},
    };
    return table;
}

constexpr int kStepsBeforeChange = 20;
constexpr int kStepLimit = 40;  // the first episode ends here (the spiral takes ~240 to escape)
constexpr int kStepsPerPhase = 30;

/// Everything a step shows, plus whether the run counts as done after it.
using StepTrace =
    std::tuple<double, double, double, float, float, float, float, std::array<std::uint16_t, 3>,
               std::array<std::uint16_t, 3>, int, int, int, int, bool, int>;

StepTrace traceOf(const StepRecord& r, const Simulation& sim) {
    return {r.tau,
            r.reward,
            r.update,
            r.xM,
            r.yM,
            r.headingDeg,
            r.tEpisodeS,
            r.readingsMm,
            r.nextReadingsMm,
            r.state,
            r.nextState,
            static_cast<int>(r.action),
            r.flags,
            sim.allEpisodesDone(),
            sim.episodeNumber()};
}

struct Phases {
    std::vector<StepTrace> restOfEpisode, nextEpisode, afterReset;
};

SimulationParams with(SimulationParams params, const std::string& key, const std::string& text) {
    auto set = setParameter(params, key, text);
    if (!set.ok())
        throw std::runtime_error(key + "=" + text + ": " + set.errorText());
    return *set;
}

/// The run of `base`, with `changed` given at step kStepsBeforeChange when it has a value.
Phases run(const SimulationParams& base, const std::optional<SimulationParams>& changed) {
    Simulation sim(testing::bundledMaze(), base);
    auto steps = [&sim](int count, std::vector<StepTrace>& into) {
        for (int i = 0; i < count; ++i) {
            const StepRecord r = sim.step();
            into.push_back(traceOf(r, sim));
        }
    };
    std::vector<StepTrace> before;
    steps(kStepsBeforeChange, before);
    if (changed)
        sim.updateParams(*changed);
    Phases phases;
    steps(kStepLimit - kStepsBeforeChange, phases.restOfEpisode);
    steps(kStepsPerPhase, phases.nextEpisode);
    sim.resetLearning();
    steps(kStepsPerPhase, phases.afterReset);
    return phases;
}

TEST(ParamTiming, EveryKeyActsWhenItsTimingSays) {
    for (const ParamSpec& spec : parameterSpecs()) {
        SCOPED_TRACE(spec.key + " (" + timingText(spec.timing) + ")");
        const auto probe = probes().find(spec.key);
        ASSERT_NE(probe, probes().end()) << "no probe for " << spec.key;
        SimulationParams base;
        base.maxSteps = kStepLimit;
        for (const auto& [key, value] : probe->second.base)
            base = with(base, key, value);
        const SimulationParams changed = with(base, spec.key, probe->second.changed);
        ASSERT_NE(spec.get(changed), spec.get(base));

        const Phases same = run(base, std::nullopt), edited = run(base, changed);
        const bool actsInEpisode = edited.restOfEpisode != same.restOfEpisode;
        const bool actsNextEpisode = edited.nextEpisode != same.nextEpisode;
        const bool actsAfterReset = edited.afterReset != same.afterReset;
        switch (spec.timing) {
            case ParamTiming::Now:
                EXPECT_TRUE(actsInEpisode);
                break;
            case ParamTiming::NextEpisode:
                EXPECT_FALSE(actsInEpisode);
                EXPECT_TRUE(actsNextEpisode);
                break;
            case ParamTiming::AfterReset:
                EXPECT_FALSE(actsInEpisode);
                EXPECT_FALSE(actsNextEpisode);
                EXPECT_TRUE(actsAfterReset);
                break;
        }
    }
}

TEST(ParamTiming, EveryProbeIsARegistryKey) {
    for (const auto& [key, probe] : probes())
        EXPECT_NE(findParameter(key), nullptr) << key;
}

}  // namespace
}  // namespace qnav
