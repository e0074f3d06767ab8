#include "core/runner/RunJournal.h"

#include <algorithm>

namespace qnav {

std::size_t RunJournal::checkpointBefore(std::size_t step) const {
    const auto after =
        std::upper_bound(checkpoints.begin(), checkpoints.end(), step,
                         [](std::size_t s, const RunCheckpoint& c) { return s < c.step; });
    return after == checkpoints.begin() ? 0
                                        : static_cast<std::size_t>(after - checkpoints.begin()) - 1;
}

}  // namespace qnav
