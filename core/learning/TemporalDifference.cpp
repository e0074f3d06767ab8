#include "core/learning/TemporalDifference.h"

#include "core/common/NameTable.h"

namespace qnav {

namespace {
constexpr auto kLearnerNames = makeNameTable<LearnerKind>(
    std::pair{LearnerKind::QLearning, "q_learning"}, std::pair{LearnerKind::Sarsa, "sarsa"},
    std::pair{LearnerKind::ExpectedSarsa, "expected_sarsa"});
}  // namespace

std::string_view learnerName(LearnerKind k) {
    return kLearnerNames.name(k);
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
