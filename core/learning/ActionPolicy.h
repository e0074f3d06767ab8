#pragma once
// How an action is picked among L, R, F. Every policy is expressed as a probability for each
// action, then one categorical draw: so the GUI can show P(a | s) for any of them, and a run draws
// exactly one random number per decision whatever the policy.

#include "core/common/Action.h"
#include "core/common/GroupedDistances.h"
#include "core/common/ParamDefaults.h"
#include "core/common/Rng.h"

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace qnav {

using ActionProbabilities = std::array<double, kLearnedActionCount>;

/// P(a) = exp(Q(s,a)/tau) / sum_l exp(Q(s,l)/tau), computed with the row maximum subtracted so it
/// never overflows. As tau goes to 0 it becomes greedy; tau <= 0 is greedy outright. Ties at the
/// maximum share the probability equally, so the draw breaks them at random (a first-max rule
/// would send every tie of a zero table to L).
ActionProbabilities boltzmannProbabilities(std::span<const double, kLearnedActionCount> q,
                                           double tau);

/// Greedy with probability 1 - epsilon (shared among tied maxima), uniform otherwise.
ActionProbabilities epsilonGreedyProbabilities(std::span<const double, kLearnedActionCount> q,
                                               double epsilon);

/// The behaviour-based rule the paper contrasts: head toward the largest distance (F when the
/// front is largest, else turn toward the larger side). Ties prefer F, then L.
ActionProbabilities largestDistanceProbabilities(const GroupedDistances& d);

inline constexpr ActionProbabilities kUniformProbabilities{1.0 / 3, 1.0 / 3, 1.0 / 3};

/// One draw from the probabilities.
Action drawAction(const ActionProbabilities& p, Rng& rng);

/// learned: exploration over the Q-table. random and largest_distance: fixed baselines that do
/// not learn.
enum class PolicyKind { Learned, Random, LargestDistance };
enum class ExplorationKind { Boltzmann, EpsilonGreedy };

/// Which policy picks the actions, and how a learned one explores.
struct PolicySettings {
    PolicyKind policy = PolicyKind::Learned;
    ExplorationKind exploration = ExplorationKind::Boltzmann;
    double epsilon = defaults::kEpsilon;  ///< for epsilon_greedy
};

/// P(a | s) under the policy: for a learned one from the row Q(s, .), by Boltzmann at
/// temperature `tau` or epsilon-greedy; uniform for random; for largest_distance from
/// `distances`, or all zero when there are none (that rule looks at distances, not at states).
/// The one place that says what each policy does: the runner draws from it, the GUI shows it.
ActionProbabilities policyProbabilities(const PolicySettings& settings,
                                        std::span<const double, kLearnedActionCount> qRow,
                                        double tau, const GroupedDistances* distances);

std::string_view policyName(PolicyKind k);
std::string_view explorationName(ExplorationKind k);

}  // namespace qnav
