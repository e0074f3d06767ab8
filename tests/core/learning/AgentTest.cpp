// The agent on its own, fed distances by hand: steps 2-5 (state, protection and its guard, the
// policy's draw) and 7-10 (sub-health, reward, update, temperature) of docs/algorithm.md.
#include "core/learning/Agent.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

constexpr GroupedDistances kOpen{800.0, 1500.0, 1200.0};   // [1 3 2], health
constexpr GroupedDistances kClose{150.0, 1500.0, 1200.0};  // left below 170 mm
constexpr GroupedDistances kNear{250.0, 1500.0, 1200.0};   // sub-health, no protection

TEST(Agent, DecidesOnTheEncodedState) {
    Agent agent{AgentSettings{}};
    agent.startEpisode(kOpen);
    EXPECT_EQ(agent.encoder().label(agent.state()), "132");
    Rng rng(1);
    const AgentDecision decision = agent.decide(rng);
    EXPECT_FALSE(decision.protection);
    EXPECT_EQ(decision.state, agent.state());
    EXPECT_DOUBLE_EQ(decision.tau, 0.9);
    const double total =
        decision.probabilities[0] + decision.probabilities[1] + decision.probabilities[2];
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_NE(decision.action, Action::Backward);
}

TEST(Agent, ProtectsBelowTheThresholdButNeverTwiceInARow) {
    Agent agent{AgentSettings{}};
    agent.startEpisode(kClose);
    Rng rng(1), untouched(1);
    const AgentDecision first = agent.decide(rng);
    EXPECT_TRUE(first.protection);
    EXPECT_EQ(first.action, Action::Backward);
    EXPECT_EQ(rng.next(), untouched.next());  // protection draws no random number
    const AgentLearning learning = agent.learn(first, kClose, false, rng);
    EXPECT_FALSE(learning.learned);
    EXPECT_EQ(learning.reward, 0.0);
    EXPECT_DOUBLE_EQ(agent.tau(), 0.9);          // no decay on protection
    EXPECT_FALSE(agent.decide(rng).protection);  // still close, but the guard lets it choose
}

TEST(Agent, LearnsWithTheTemporalDifferenceRule) {
    AgentSettings settings;
    settings.tauMin = 0.0;
    Agent agent(settings);
    agent.startEpisode(kOpen);
    Rng rng(3);
    const AgentDecision decision = agent.decide(rng);
    const AgentLearning learning = agent.learn(decision, kNear, false, rng);
    EXPECT_TRUE(learning.subHealth);
    EXPECT_EQ(learning.reward, settings.rewards.reward(decision.rankState, decision.action, true));
    EXPECT_EQ(learning.qBefore, 0.0);
    EXPECT_EQ(learning.bootstrap, 0.0);  // the zero table's row maximum
    EXPECT_EQ(learning.target, learning.reward);
    EXPECT_EQ(
        learning.qAfter,
        movedTowardTarget(0.0, temporalDifferenceTarget(learning.reward, 0.0, false, settings.beta),
                          settings.eta));
    EXPECT_EQ(agent.qTable().value(decision.state, decision.action), learning.qAfter);
    EXPECT_DOUBLE_EQ(agent.tau(), 0.81);
    EXPECT_EQ(agent.state(), learning.nextState);
}

TEST(Agent, ATerminatedStepDoesNotBootstrap) {
    Agent agent{AgentSettings{}};
    QTable table(6);
    table.setValue(1, Action::Forward, 10.0);  // [1 3 2]'s row maximum
    agent.setQTable(table);
    agent.startEpisode(kOpen);
    Rng rng(2);
    const AgentDecision decision = agent.decide(rng);
    const AgentLearning terminated = agent.learn(decision, kOpen, true, rng);
    EXPECT_EQ(terminated.bootstrap, 0.0);
    EXPECT_EQ(terminated.target, terminated.reward);
}

TEST(Agent, SarsaTakesTheActionItBootstrappedOn) {
    AgentSettings settings;
    settings.learner = LearnerKind::Sarsa;
    Agent agent(settings);
    agent.startEpisode(kOpen);
    Rng rng(4);
    agent.learn(agent.decide(rng), kOpen, false, rng);
    Rng copy = rng;
    const AgentDecision next = agent.decide(rng);
    EXPECT_EQ(rng.next(), copy.next());  // the pending action was used: no new draw
    EXPECT_NE(next.action, Action::Backward);
}

TEST(Agent, TheEncodingWaitsForAReset) {
    Agent agent{AgentSettings{}};
    AgentSettings binned;
    binned.encoding = StateEncoding::Binned;
    agent.setSettings(binned);
    EXPECT_EQ(agent.encoder().stateCount(), 6);
    agent.reset();
    EXPECT_EQ(agent.encoder().stateCount(), 60);
    EXPECT_EQ(agent.qTable().stateCount(), 60);
    EXPECT_THROW(agent.setQTable(QTable(6)), std::invalid_argument);
}

TEST(Agent, BaselinesDoNotLearn) {
    AgentSettings settings;
    settings.policy.policy = PolicyKind::LargestDistance;
    Agent agent(settings);
    agent.startEpisode(kOpen);
    Rng rng(1);
    const AgentDecision decision = agent.decide(rng);
    EXPECT_EQ(decision.action, Action::Right);  // the right side is the largest distance
    const AgentLearning learning = agent.learn(decision, kOpen, false, rng);
    EXPECT_FALSE(learning.learned);
    EXPECT_EQ(agent.qTable(), QTable(6));
}

}  // namespace
}  // namespace qnav
