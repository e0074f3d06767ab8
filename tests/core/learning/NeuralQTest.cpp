// DQN's network on its own: the gradient of the minibatch loss against finite differences, the
// whole learner kept as numbers and put back exactly, and training that lowers the loss.
#include "core/learning/NeuralQ.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace qnav {
namespace {

std::vector<Transition> someTransitions(Rng& rng, int count) {
    std::vector<Transition> out;
    for (int i = 0; i < count; ++i) {
        Transition t;
        t.observation = {100 + 1900 * rng.uniform01(), 100 + 1900 * rng.uniform01(),
                         100 + 1900 * rng.uniform01()};
        t.next = {100 + 1900 * rng.uniform01(), 100 + 1900 * rng.uniform01(),
                  100 + 1900 * rng.uniform01()};
        t.action = static_cast<int>(rng.uniformIndex(3));
        t.reward = std::round(10 * rng.uniform01() - 4);
        t.terminated = rng.uniform01() < 0.1;
        out.push_back(t);
    }
    return out;
}

TEST(NeuralQ, TheGradientMatchesFiniteDifferences) {
    NeuralQ net({.hiddenWidth = 8, .hiddenLayers = 2});
    Rng rng(4);
    net.initialise(rng);
    const auto batch = someTransitions(rng, 16);
    std::vector<double> targets;
    for (std::size_t i = 0; i < batch.size(); ++i)
        targets.push_back(3.0 * rng.uniform01() -
                          1.0);  // some errors beyond Huber's 1, some within
    const std::vector<double> gradient = net.batchGradient(batch, targets);
    const std::vector<double> parameters = net.parameters();
    ASSERT_EQ(gradient.size(), parameters.size());
    ASSERT_EQ(parameters.size(), net.parameterCount());
    const double h = 1e-6;
    int checked = 0;
    double largest = 0.0;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        std::vector<double> plus = parameters, minus = parameters;
        plus[i] += h;
        minus[i] -= h;
        net.setParameters(plus);
        const double up = net.batchLoss(batch, targets);
        net.setParameters(minus);
        const double down = net.batchLoss(batch, targets);
        const double numeric = (up - down) / (2 * h);
        EXPECT_NEAR(gradient[i], numeric, 1e-6 + 1e-4 * std::abs(numeric)) << "parameter " << i;
        largest = std::max(largest, std::abs(numeric));
        ++checked;
    }
    net.setParameters(parameters);
    EXPECT_EQ(checked, static_cast<int>(9 * 8 + 8 + 8 * 8 + 8 + 8 * 3 + 3));
    EXPECT_GT(largest, 1e-3);  // the batch moves the loss: not a zero gradient checked against zero
}

TEST(NeuralQ, ItsStateIsKeptAndPutBackExactly) {
    const NeuralQSettings settings{.hiddenWidth = 6,
                                   .hiddenLayers = 1,
                                   .batchSize = 4,
                                   .replayCapacity = 10,
                                   .targetSyncSteps = 3};
    NeuralQ a(settings), b(settings);
    Rng rng(9);
    const auto transitions = someTransitions(rng, 30);
    for (int i = 0; i < 14; ++i)  // past the ring's capacity: it has wrapped
        a.learn(transitions[static_cast<std::size_t>(i)], 0.5, rng);
    ASSERT_TRUE(b.setState(a.state()));
    EXPECT_EQ(b.state(), a.state());
    Rng rngA = rng, rngB = rng;
    for (int i = 14; i < 30; ++i) {
        const auto& t = transitions[static_cast<std::size_t>(i)];
        EXPECT_EQ(a.learn(t, 0.5, rngA).loss, b.learn(t, 0.5, rngB).loss);
    }
    EXPECT_EQ(a.state(), b.state());
    std::vector<double> bad = a.state();
    bad.pop_back();
    EXPECT_FALSE(b.setState(bad));
    EXPECT_FALSE(NeuralQ({.hiddenWidth = 7}).setState(a.state()));  // another shape
}

TEST(NeuralQ, TrainingOnFixedTargetsLowersTheLoss) {
    NeuralQ net({.hiddenWidth = 16,
                 .hiddenLayers = 2,
                 .learningRate = 0.01,
                 .batchSize = 8,
                 .replayCapacity = 8,
                 .targetSyncSteps = 1000000});
    Rng rng(2);
    auto transitions = someTransitions(rng, 8);
    for (auto& t : transitions)
        t.terminated = true;  // targets are the rewards: a fixed regression
    std::vector<double> rewards;
    for (const auto& t : transitions)
        rewards.push_back(t.reward);
    for (const auto& t : transitions)
        net.learn(t, 0.9, rng);
    const double before = net.batchLoss(transitions, rewards);
    for (int i = 0; i < 400; ++i)
        net.learn(transitions[static_cast<std::size_t>(i % 8)], 0.9, rng);
    EXPECT_LT(net.batchLoss(transitions, rewards), 0.1 * before);
}

}  // namespace
}  // namespace qnav
