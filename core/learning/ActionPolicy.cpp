#include "core/learning/ActionPolicy.h"

#include "core/common/NameTable.h"
#include "core/learning/QTable.h"

#include <algorithm>
#include <cmath>

namespace qnav {

namespace {
/// Equal shares for the entries equal to the row maximum.
ActionProbabilities greedyShares(std::span<const double, kLearnedActionCount> q) {
    ActionProbabilities p{};
    int ties = 0;
    for (Action a : kLearnedActions)
        ties += isGreedyAction(q, a) ? 1 : 0;
    for (Action a : kLearnedActions)
        p[static_cast<std::size_t>(actionIndex(a))] = isGreedyAction(q, a) ? 1.0 / ties : 0.0;
    return p;
}
}  // namespace

ActionProbabilities boltzmannProbabilities(std::span<const double, kLearnedActionCount> q,
                                           double tau) {
    if (!(tau > 0.0))
        return greedyShares(q);
    const double best = rowMaximum(q);
    ActionProbabilities p{};
    double sum = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        // (q - best) <= 0, so exp() is in (0, 1]: no overflow. For a tiny tau the quotient may be
        // -inf, whose exp() is exactly 0; the maximum's term is exp(0) = 1, so sum >= 1.
        p[i] = std::exp((q[i] - best) / tau);
        sum += p[i];
    }
    for (double& v : p)
        v /= sum;
    return p;
}

ActionProbabilities epsilonGreedyProbabilities(std::span<const double, kLearnedActionCount> q,
                                               double epsilon) {
    ActionProbabilities p = greedyShares(q);
    for (double& v : p)
        v = (1.0 - epsilon) * v + epsilon / kLearnedActionCount;
    return p;
}

ActionProbabilities largestDistanceProbabilities(const GroupedDistances& d) {
    if (d.frontMm >= d.leftMm && d.frontMm >= d.rightMm)
        return {0.0, 0.0, 1.0};
    if (d.leftMm >= d.rightMm)
        return {1.0, 0.0, 0.0};
    return {0.0, 1.0, 0.0};
}

ActionProbabilities policyProbabilities(const PolicySettings& settings,
                                        std::span<const double, kLearnedActionCount> qRow,
                                        double tau, const GroupedDistances* distances) {
    switch (settings.policy) {
        case PolicyKind::Random:
            return kUniformProbabilities;
        case PolicyKind::LargestDistance:
            return distances ? largestDistanceProbabilities(*distances) : ActionProbabilities{};
        case PolicyKind::Learned:
            break;
    }
    return settings.exploration == ExplorationKind::Boltzmann
               ? boltzmannProbabilities(qRow, tau)
               : epsilonGreedyProbabilities(qRow, settings.epsilon);
}

Action drawAction(const ActionProbabilities& p, Rng& rng) {
    return static_cast<Action>(rng.categorical(p));
}

namespace {
constexpr auto kPolicyNames = makeNameTable<PolicyKind>(
    std::pair{PolicyKind::Learned, "learned"}, std::pair{PolicyKind::Random, "random"},
    std::pair{PolicyKind::LargestDistance, "largest_distance"});
constexpr auto kExplorationNames =
    makeNameTable<ExplorationKind>(std::pair{ExplorationKind::Boltzmann, "boltzmann"},
                                   std::pair{ExplorationKind::EpsilonGreedy, "epsilon_greedy"});
}  // namespace

std::string_view policyName(PolicyKind k) {
    return kPolicyNames.name(k);
}

std::string_view explorationName(ExplorationKind k) {
    return kExplorationNames.name(k);
}

}  // namespace qnav
