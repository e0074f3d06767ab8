// The update rule on worked examples, and the bootstrap values of the three learners.
#include "core/learning/TemporalDifference.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

/// The update as the agent makes it: the target, then Q moved toward it.
double updated(double q, double reward, double bootstrap, bool terminated, double eta,
               double beta) {
    return movedTowardTarget(q, temporalDifferenceTarget(reward, bootstrap, terminated, beta), eta);
}

TEST(TemporalDifference, WorkedExample) {
    // Q = 1.2, r = 5, max Q(s') = 2.1, eta = 0.5, beta = 0.8:
    // 0.5 * 1.2 + 0.5 * (5 + 0.8 * 2.1) = 0.6 + 0.5 * 6.68 = 3.94.
    EXPECT_NEAR(updated(1.2, 5.0, 2.1, false, 0.5, 0.8), 3.94, 1e-12);
    // Terminated: no bootstrap, 0.6 + 0.5 * 5 = 3.1.
    EXPECT_NEAR(updated(1.2, 5.0, 2.1, true, 0.5, 0.8), 3.1, 1e-12);
}

TEST(TemporalDifference, MoreExamples) {
    // eta = 1 replaces the value by the target.
    EXPECT_DOUBLE_EQ(updated(7.0, -3.0, 2.0, false, 1.0, 0.5), -2.0);
    // beta = 0 ignores the future.
    EXPECT_DOUBLE_EQ(updated(1.0, 1.0, 100.0, false, 0.5, 0.0), 1.0);
    // From a zero table with the defaults eta 0.5, beta 0.2.
    EXPECT_DOUBLE_EQ(updated(0.0, 5.0, 0.0, false, 0.5, 0.2), 2.5);
    EXPECT_DOUBLE_EQ(updated(2.5, 5.0, 2.5, false, 0.5, 0.2), 1.25 + 0.5 * 5.5);
    // The same arithmetic, in the same order, as a replay would do.
    const double q = 0.37, r = -1.0, b = 1.9, eta = 0.5, beta = 0.2;
    EXPECT_EQ(updated(q, r, b, false, eta, beta), (1.0 - eta) * q + eta * (r + beta * b));
}

TEST(TemporalDifference, RepeatedUpdatesConvergeToTheFixedPoint) {
    // Staying in one state with reward r: Q -> r / (1 - beta).
    double q = 0.0;
    for (int i = 0; i < 200; ++i)
        q = updated(q, 5.0, q, false, 0.5, 0.2);
    EXPECT_NEAR(q, 5.0 / 0.8, 1e-9);
}

TEST(TemporalDifference, BootstrapValues) {
    QTable table(6);
    table.setValue(3, Action::Left, 1.0);
    table.setValue(3, Action::Right, 4.0);
    table.setValue(3, Action::Forward, -2.0);
    const ActionProbabilities p{0.25, 0.5, 0.25};
    // Q-learning: the row maximum, whatever the next action.
    EXPECT_EQ(bootstrapValue(LearnerKind::QLearning, table.row(3), Action::Forward, p), 4.0);
    // SARSA: the value of the action actually drawn next.
    EXPECT_EQ(bootstrapValue(LearnerKind::Sarsa, table.row(3), Action::Forward, p), -2.0);
    EXPECT_EQ(bootstrapValue(LearnerKind::Sarsa, table.row(3), Action::Left, p), 1.0);
    // Expected SARSA: its expectation under the policy.
    EXPECT_DOUBLE_EQ(bootstrapValue(LearnerKind::ExpectedSarsa, table.row(3), Action::Left, p),
                     0.25 * 1.0 + 0.5 * 4.0 + 0.25 * -2.0);
    const ActionProbabilities greedy{0.0, 1.0, 0.0};
    EXPECT_EQ(bootstrapValue(LearnerKind::ExpectedSarsa, table.row(3), Action::Left, greedy), 4.0);
    // An untouched row is zero.
    EXPECT_EQ(bootstrapValue(LearnerKind::QLearning, table.row(0), Action::Left, p), 0.0);
    // A row of negatives: the maximum is negative, not zero.
    table.setValue(5, Action::Left, -1.0);
    table.setValue(5, Action::Right, -0.5);
    table.setValue(5, Action::Forward, -3.0);
    EXPECT_EQ(bootstrapValue(LearnerKind::QLearning, table.row(5), Action::Left, p), -0.5);
}

TEST(TemporalDifference, QTableBasics) {
    QTable table(12);
    EXPECT_EQ(table.stateCount(), 12);
    EXPECT_EQ(table.values().size(), 36u);
    for (double v : table.values())
        EXPECT_EQ(v, 0.0);  // zero-initialised as the paper says
    table.setValue(4, Action::Right, 2.5);
    EXPECT_EQ(table.values()[4 * 3 + 1], 2.5);
    EXPECT_EQ(table.row(4)[1], 2.5);
    EXPECT_EQ(table.rowMax(4), 2.5);
}

TEST(TemporalDifference, LearnerNames) {
    EXPECT_EQ(learnerName(LearnerKind::QLearning), "q_learning");
}

}  // namespace
}  // namespace qnav
