#include "core/learning/TemporalDifference.h"

#include "core/common/NameTable.h"

namespace qnav {

namespace {
constexpr auto kLearnerNames = makeNameTable<LearnerKind>(
    std::pair{LearnerKind::QLearning, "q_learning"}, std::pair{LearnerKind::Sarsa, "sarsa"},
    std::pair{LearnerKind::ExpectedSarsa, "expected_sarsa"},
    std::pair{LearnerKind::QLambda, "q_lambda"},
    std::pair{LearnerKind::SarsaLambda, "sarsa_lambda"},
    std::pair{LearnerKind::LinearQ, "linear_q"}, std::pair{LearnerKind::Dqn, "dqn"});
}  // namespace

std::string_view learnerName(LearnerKind k) {
    return kLearnerNames.name(k);
}

double bootstrapValue(LearnerKind kind, QRow next, Action nextAction,
                      const ActionProbabilities& nextProbabilities) {
    switch (kind) {
        case LearnerKind::QLearning:
        case LearnerKind::QLambda:
        case LearnerKind::LinearQ:
        case LearnerKind::Dqn:
            return rowMaximum(next);
        case LearnerKind::Sarsa:
        case LearnerKind::SarsaLambda:
            return next[static_cast<std::size_t>(actionIndex(nextAction))];
        case LearnerKind::ExpectedSarsa: {
            return nextProbabilities[0] * next[0] + nextProbabilities[1] * next[1] +
                   nextProbabilities[2] * next[2];
        }
    }
    return 0.0;
}

}  // namespace qnav
