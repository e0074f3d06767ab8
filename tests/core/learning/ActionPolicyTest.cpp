// Boltzmann selection computed stably, greedy limits with random tie-breaks, and the baselines.
#include "core/learning/ActionPolicy.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

namespace qnav {
namespace {

using Row = std::array<double, 3>;

ActionProbabilities softmax(const Row& q, double tau) {
    return boltzmannProbabilities(std::span<const double, 3>(q), tau);
}

void expectDistribution(const ActionProbabilities& p) {
    double sum = 0.0;
    for (double v : p) {
        EXPECT_TRUE(std::isfinite(v));
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
        sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
}

std::array<int, 3> drawMany(const ActionProbabilities& p, int n, std::uint64_t seed) {
    Rng rng(seed);
    std::array<int, 3> counts{};
    for (int i = 0; i < n; ++i)
        ++counts[static_cast<std::size_t>(actionIndex(drawAction(p, rng)))];
    return counts;
}

TEST(ActionPolicy, BoltzmannMatchesTheFormula) {
    const Row q{0.3, -1.2, 2.0};
    for (double tau : {0.9, 0.5, 2.0, 10.0}) {
        const auto p = softmax(q, tau);
        const double z = std::exp(0.3 / tau) + std::exp(-1.2 / tau) + std::exp(2.0 / tau);
        EXPECT_NEAR(p[0], std::exp(0.3 / tau) / z, 1e-15);
        EXPECT_NEAR(p[1], std::exp(-1.2 / tau) / z, 1e-15);
        EXPECT_NEAR(p[2], std::exp(2.0 / tau) / z, 1e-15);
        expectDistribution(p);
    }
    // Equal values: uniform.
    const auto uniform = softmax({1.5, 1.5, 1.5}, 0.9);
    for (double v : uniform)
        EXPECT_DOUBLE_EQ(v, 1.0 / 3.0);
}

TEST(ActionPolicy, BoltzmannDoesNotOverflow) {
    // The naive exp(1000 / 0.01) is inf and inf / inf is NaN.
    const auto p = softmax({1000.0, 999.0, 1000.0}, 0.01);
    expectDistribution(p);
    EXPECT_EQ(p[0], p[2]);
    EXPECT_GT(p[1], 0.0);  // exp(-100), tiny but not lost
    EXPECT_LT(p[1], 1e-40);
    EXPECT_DOUBLE_EQ(p[0], 0.5);
    const auto same = softmax({1000.0, 1000.0, 1000.0}, 0.01);
    expectDistribution(same);
    for (double v : same)
        EXPECT_DOUBLE_EQ(v, 1.0 / 3.0);
    const auto q = softmax({1000.0, 1000.0 - 0.01, -1000.0}, 0.01);
    expectDistribution(q);
    EXPECT_NEAR(q[0] / q[1], std::exp(1.0), 1e-9);
    // Huge negative values too.
    expectDistribution(softmax({-1e300, -1e300, -1e299}, 1e-3));
    // After 7000 decays by 0.9 from 0.9 the naive form would divide by a subnormal tau.
    double tau = 0.9;
    for (int i = 0; i < 7000; ++i)
        tau *= 0.9;
    expectDistribution(softmax({5.0, 1.0, 2.0}, tau));
}

TEST(ActionPolicy, TinyTemperatureIsGreedyAndFinite) {
    const auto p = softmax({0.2, 3.5, -1.0}, 1e-300);
    expectDistribution(p);
    EXPECT_EQ(p[0], 0.0);
    EXPECT_EQ(p[1], 1.0);
    EXPECT_EQ(p[2], 0.0);
    const auto counts = drawMany(p, 1000, 1);
    EXPECT_EQ(counts[1], 1000);
}

TEST(ActionPolicy, ZeroTemperatureIsGreedy) {
    for (double tau : {0.0, -1.0, std::numeric_limits<double>::denorm_min()}) {
        const auto p = softmax({0.2, -3.5, 1.0}, tau);
        expectDistribution(p);
        EXPECT_EQ(p[2], 1.0) << tau;
        EXPECT_EQ(p[0], 0.0) << tau;
        EXPECT_EQ(p[1], 0.0) << tau;
    }
}

TEST(ActionPolicy, GreedyTiesAreBrokenAtRandom) {
    for (double tau : {1e-300, 0.0}) {
        const auto p = softmax({4.0, 1.0, 4.0}, tau);
        expectDistribution(p);
        EXPECT_EQ(p[0], 0.5);
        EXPECT_EQ(p[1], 0.0);
        EXPECT_EQ(p[2], 0.5);
        // Over many draws both tied actions occur, about equally; the other never.
        const int n = 20000;
        const auto counts = drawMany(p, n, 42);
        EXPECT_EQ(counts[1], 0);
        EXPECT_NEAR(counts[0], n / 2, 500);  // sd ~ 71
        EXPECT_NEAR(counts[2], n / 2, 500);
    }
    // Three-way tie of a zero table: every action, not always L.
    for (double tau : {1e-300, 0.0}) {
        const auto p = softmax({0.0, 0.0, 0.0}, tau);
        const int n = 30000;
        const auto counts = drawMany(p, n, 7);
        for (int c : counts)
            EXPECT_NEAR(c, n / 3, 600);  // sd ~ 82
    }
}

TEST(ActionPolicy, EpsilonGreedy) {
    const Row q{1.0, 2.0, 0.5};
    const auto p = epsilonGreedyProbabilities(std::span<const double, 3>(q), 0.1);
    expectDistribution(p);
    EXPECT_DOUBLE_EQ(p[1], 0.9 + 0.1 / 3);
    EXPECT_DOUBLE_EQ(p[0], 0.1 / 3);
    EXPECT_DOUBLE_EQ(p[2], 0.1 / 3);
    const Row tied{2.0, 2.0, 0.5};
    const auto t = epsilonGreedyProbabilities(std::span<const double, 3>(tied), 0.3);
    expectDistribution(t);
    EXPECT_DOUBLE_EQ(t[0], 0.35 + 0.1);
    EXPECT_DOUBLE_EQ(t[1], 0.35 + 0.1);
    EXPECT_DOUBLE_EQ(t[2], 0.1);
    const auto greedy = epsilonGreedyProbabilities(std::span<const double, 3>(q), 0.0);
    EXPECT_EQ(greedy[1], 1.0);
}

TEST(ActionPolicy, LargestDistanceRule) {
    auto best = [](double left, double right, double front) {
        const auto p = largestDistanceProbabilities({left, right, front});
        expectDistribution(p);
        for (int a = 0; a < 3; ++a)
            if (p[static_cast<std::size_t>(a)] == 1.0)
                return static_cast<Action>(a);
        ADD_FAILURE() << "not deterministic";
        return Action::Backward;
    };
    EXPECT_EQ(best(300, 400, 900), Action::Forward);
    EXPECT_EQ(best(900, 400, 300), Action::Left);
    EXPECT_EQ(best(300, 900, 400), Action::Right);
    // Ties prefer F, then L.
    EXPECT_EQ(best(900, 400, 900), Action::Forward);
    EXPECT_EQ(best(900, 900, 300), Action::Left);
    EXPECT_EQ(best(500, 500, 500), Action::Forward);
}

TEST(ActionPolicy, DrawFollowsTheProbabilities) {
    const ActionProbabilities p{0.2, 0.5, 0.3};
    const int n = 50000;
    const auto counts = drawMany(p, n, 99);
    EXPECT_NEAR(counts[0], 0.2 * n, 600);  // sd ~ 89
    EXPECT_NEAR(counts[1], 0.5 * n, 600);  // sd ~ 112
    EXPECT_NEAR(counts[2], 0.3 * n, 600);  // sd ~ 102
    // The uniform baseline.
    const auto uniform = drawMany(kUniformProbabilities, 30000, 3);
    for (int c : uniform)
        EXPECT_NEAR(c, 10000, 600);
    // One random number per draw whatever the policy.
    Rng a(5), b(5);
    (void)drawAction(p, a);
    (void)b.next();
    EXPECT_EQ(a.next(), b.next());
}

TEST(ActionPolicy, Names) {
    EXPECT_EQ(policyName(PolicyKind::LargestDistance), "largest_distance");
    EXPECT_EQ(explorationName(ExplorationKind::EpsilonGreedy), "epsilon_greedy");
    EXPECT_EQ(actionLetter(Action::Left), "L");
    EXPECT_EQ(actionLetter(Action::Backward), "B");
    EXPECT_EQ(actionIndex(Action::Backward), 3);
}

}  // namespace
}  // namespace qnav
