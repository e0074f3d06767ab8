#include "core/learning/TemporalDifference.h"

namespace qnav {

std::string_view learnerName(LearnerKind k) {
    switch (k) {
        case LearnerKind::QLearning:
            return "q_learning";
        case LearnerKind::Sarsa:
            return "sarsa";
        case LearnerKind::ExpectedSarsa:
            return "expected_sarsa";
    }
    return "q_learning";
}

std::optional<LearnerKind> learnerFromName(std::string_view name) {
    for (auto k : {LearnerKind::QLearning, LearnerKind::Sarsa, LearnerKind::ExpectedSarsa})
        if (learnerName(k) == name)
            return k;
    return std::nullopt;
}

double bootstrapValue(LearnerKind kind, const QTable& q, int nextState, Action nextAction,
                      const ActionProbabilities& nextProbabilities) {
    switch (kind) {
        case LearnerKind::QLearning:
            return q.rowMax(nextState);
        case LearnerKind::Sarsa:
            return q.value(nextState, nextAction);
        case LearnerKind::ExpectedSarsa: {
            const auto row = q.row(nextState);
            return nextProbabilities[0] * row[0] + nextProbabilities[1] * row[1] +
                   nextProbabilities[2] * row[2];
        }
    }
    return 0.0;
}

}  // namespace qnav
