#pragma once
// What each episode of a run came to: the figures summary.json, runs.csv and every statistic over
// many runs are made of.

#include "core/runner/History.h"

#include <vector>

namespace qnav {

struct EpisodeOutcome {
    bool escaped = false;
    int steps = 0;  ///< steps taken (the step limit when it did not escape)
    int collisions = 0;
    int backwardMoves = 0;
    bool operator==(const EpisodeOutcome&) const = default;
};

/// One outcome per episode of the history, in order.
std::vector<EpisodeOutcome> episodeOutcomes(const History& history);

}  // namespace qnav
