#pragma once
// One episode's outcome over many runs, a seed each: the summary that batches (summary.json),
// comparisons (comparison.csv), sweeps (cells.csv) and the paper report's context all state, made
// by one function so that they cannot count differently.

#include "core/experiments/Statistics.h"
#include "core/runner/EpisodeOutcome.h"

#include <cstdint>
#include <vector>

namespace qnav {

struct OutcomeSummary {
    Proportion escape;        ///< runs that got out, with the Wilson 95% interval
    Quartiles steps;          ///< steps of every run: one that did not get out counts its limit
    Quartiles escapedSteps;   ///< steps of the runs that got out only
    Quartiles collisions;     ///< collisions.mean is the mean number a run
    Quartiles backwardMoves;  ///< backwardMoves.mean likewise
    /// The seed whose steps are closest to the median, the smallest such seed on ties: a run to
    /// watch that is typical, not lucky. 0 when there are no runs.
    std::uint64_t typicalSeed = 0;
};

/// `outcomes[i]` is the outcome of the run of `seeds[i]` (seeds may be empty when the typical seed
/// is not wanted).
OutcomeSummary summariseOutcomes(const std::vector<EpisodeOutcome>& outcomes,
                                 const std::vector<std::uint64_t>& seeds = {});

}  // namespace qnav
