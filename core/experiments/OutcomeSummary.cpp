#include "core/experiments/OutcomeSummary.h"

#include <cmath>
#include <limits>

namespace qnav {

OutcomeSummary summariseOutcomes(const std::vector<EpisodeOutcome>& outcomes,
                                 const std::vector<std::uint64_t>& seeds) {
    OutcomeSummary summary;
    std::size_t escaped = 0;
    std::vector<double> steps, escapedSteps, collisions, backward;
    for (const EpisodeOutcome& o : outcomes) {
        escaped += o.escaped ? 1 : 0;
        steps.push_back(o.steps);
        if (o.escaped)
            escapedSteps.push_back(o.steps);
        collisions.push_back(o.collisions);
        backward.push_back(o.backwardMoves);
    }
    summary.escape = wilsonInterval(escaped, outcomes.size());
    summary.steps = quartiles(steps);
    summary.escapedSteps = quartiles(escapedSteps);
    summary.collisions = quartiles(collisions);
    summary.backwardMoves = quartiles(backward);
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < seeds.size() && i < steps.size(); ++i) {
        const double distance = std::abs(steps[i] - summary.steps.median);
        if (distance < bestDistance ||
            (distance == bestDistance && seeds[i] < summary.typicalSeed)) {
            bestDistance = distance;
            summary.typicalSeed = seeds[i];
        }
    }
    return summary;
}

}  // namespace qnav
