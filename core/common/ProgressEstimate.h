#pragma once
// When a long job (a batch, a sweep) will end, from how fast it has gone so far. Work done
// before the job started (the runs a resumed sweep finds in its journal) does not count towards
// the rate, or a resumed sweep would promise to end at once.

#include <cstddef>
#include <optional>
#include <string>

namespace qnav {

/// Seconds left when `done` of `total` units are finished, `doneAtStart` of them before this job
/// started, after `elapsedSeconds` of this job. Nothing while no unit of this job is finished.
std::optional<double> remainingSeconds(std::size_t doneAtStart, std::size_t done, std::size_t total,
                                       double elapsedSeconds);

/// A duration for people: "8 s", "3 min 05 s", "2 h 07 min" (rounded to the unit shown last).
std::string durationText(double seconds);

}  // namespace qnav
