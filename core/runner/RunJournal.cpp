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

void RunJournal::addCheckpoint(RunCheckpoint checkpoint) {
    checkpoints.push_back(std::move(checkpoint));
    if (checkpoints.size() <= kMaxCheckpoints)
        return;
    // The even-numbered ones stay: the first, and the one just added (an even index, since
    // kMaxCheckpoints is even).
    static_assert(kMaxCheckpoints % 2 == 0);
    // The first stays where it is: moving an element onto itself would empty its vectors and
    // strings (a self-move leaves a standard container unspecified, and libstdc++ clears it).
    std::size_t kept = 1;
    for (std::size_t i = 2; i < checkpoints.size(); i += 2)
        checkpoints[kept++] = std::move(checkpoints[i]);
    checkpoints.resize(kept);
    checkpointSpacingSteps *= 2;
}

}  // namespace qnav
