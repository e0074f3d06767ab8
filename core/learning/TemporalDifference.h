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

enum class LearnerKind { QLearning, Sarsa, ExpectedSarsa };
std::string_view learnerName(LearnerKind k);

/// The value of the next state that the target bootstraps on.
/// `nextAction` is used by SARSA, `nextProbabilities` by Expected SARSA.
double bootstrapValue(LearnerKind kind, const QTable& q, int nextState, Action nextAction,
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
