#pragma once
// The update rules. The paper's is Q-learning:
//   Q(s,a) <- (1 - eta) Q(s,a) + eta (r + beta max_a' Q(s',a'))
// SARSA bootstraps on the action actually drawn next, Expected SARSA on its expectation under the
// policy. No bootstrap on a terminated step (the exit was reached); a truncated step (step limit)
// still bootstraps, since the state it stopped in has a future.

#include "core/learning/ActionPolicy.h"
#include "core/learning/QTable.h"

#include <optional>
#include <string_view>

namespace qnav {

/// How the values are learned. The first three change one Q(s, a) per step; the trace learners
/// change every entry with a trace (core/learning/EligibilityTraces.h); linear Q learns weights
/// over features of the distances (core/learning/LinearFeatures.h) instead of a table; DQN a
/// small neural network with replay and a target network (core/learning/NeuralQ.h).
enum class LearnerKind { QLearning, Sarsa, ExpectedSarsa, QLambda, SarsaLambda, LinearQ, Dqn };
std::string_view learnerName(LearnerKind k);

/// Q(lambda) or SARSA(lambda): a table learned through eligibility traces.
constexpr bool usesTraces(LearnerKind k) {
    return k == LearnerKind::QLambda || k == LearnerKind::SarsaLambda;
}
/// Linear Q: weights over features, kept as a table of feature rows.
constexpr bool learnsLinearWeights(LearnerKind k) {
    return k == LearnerKind::LinearQ;
}
/// DQN: a neural network, no table of values at all.
constexpr bool learnsNetwork(LearnerKind k) {
    return k == LearnerKind::Dqn;
}
/// A Q-table indexed by the encoding's states (every learner but linear Q and DQN).
constexpr bool isTabular(LearnerKind k) {
    return !learnsLinearWeights(k) && !learnsNetwork(k);
}
/// The update changes the one value Q(s, a) of the step and nothing else.
constexpr bool changesOneValue(LearnerKind k) {
    return isTabular(k) && !usesTraces(k);
}
/// The learner bootstraps on the action it draws next (and so draws it while learning).
constexpr bool bootstrapsOnNextAction(LearnerKind k) {
    return k == LearnerKind::Sarsa || k == LearnerKind::SarsaLambda;
}
/// The learner bootstraps on the greedy value of the next state (Q-learning's max).
constexpr bool bootstrapsOnMaximum(LearnerKind k) {
    return k == LearnerKind::QLearning || k == LearnerKind::QLambda || k == LearnerKind::LinearQ ||
           k == LearnerKind::Dqn;
}

/// The value of the next state that the target bootstraps on, from its action values `next`
/// (its Q-table row, or linear Q's values at the next observation). `nextAction` is used by
/// SARSA and SARSA(lambda), `nextProbabilities` by Expected SARSA.
double bootstrapValue(LearnerKind kind, QRow next, Action nextAction,
                      const ActionProbabilities& nextProbabilities);

/// The target r + beta * bootstrap, with the bootstrap dropped when the step terminated.
inline double temporalDifferenceTarget(double reward, double bootstrap, bool terminated,
                                       double beta) {
    return reward + (terminated ? 0.0 : beta * bootstrap);
}

/// Q moved toward the target by the learning rate: (1 - eta) * q + eta * target.
inline double movedTowardTarget(double q, double target, double eta) {
    return (1.0 - eta) * q + eta * target;
}

}  // namespace qnav
