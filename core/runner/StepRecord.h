#pragma once
// One decision step as the history keeps it: 56 bytes, so 10^6 steps take 56 MB. The whole
// Q-table (or linear Q's weights) after each step is not stored: it is rebuilt by replaying each
// step's `update` from the episode's starting values (QTableCursor), which is what the CSV writer
// and the GUI timeline do.

#include "core/common/Action.h"

#include <array>
#include <cstdint>

namespace qnav {

struct StepRecord {
    enum Flag : std::uint8_t {
        kCollided = 1 << 0,    ///< the move was blocked by an obstacle
        kSubHealth = 1 << 1,   ///< the observation after the move was sub-health
        kEscaped = 1 << 2,     ///< the robot's centre reached the exit region on this step
        kProtection = 1 << 3,  ///< a protective backward move, not a choice
        kTruncated = 1 << 4,   ///< the episode's step limit ended it here
        kLearned = 1 << 5,     ///< the values were updated on this step
        /// The observation decided on (`readingsMm`) was sub-health; kSubHealth is the one after.
        kSubHealthBefore = 1 << 6,
        /// Protection on and a distance decided on below the protection distance: a protective
        /// move (kProtection) unless the guard let the learner choose.
        kProtectionZone = 1 << 7,
    };
    double tau = 0.0;     ///< temperature used for this step's choice
    double reward = 0.0;  ///< 0 on protection rows
    /// What the values' replay needs of the update (QTableCursor). For Q-learning, SARSA and
    /// Expected SARSA, which change one value: Q(state, action) after it (unchanged if not
    /// learned). For the trace learners and linear Q, which change many: the step they all took
    /// per unit of trace or feature (AgentLearning::valueStep); the cursor gives Q after.
    double update = 0.0;
    float xM = 0, yM = 0;  ///< pose when the decision was made
    float headingDeg = 0;  ///< in (-180, 180]
    float tEpisodeS = 0;   ///< simulated seconds since the episode began, at decision time
    std::array<std::uint16_t, 3> readingsMm{};      ///< left, right, front that defined `state`
    std::array<std::uint16_t, 3> nextReadingsMm{};  ///< left, right, front after the move
    std::uint8_t state = 0;
    std::uint8_t nextState = 0;
    Action action = Action::Left;
    std::uint8_t flags = 0;

    bool has(Flag f) const { return (flags & f) != 0; }
    /// In the protection zone, yet the learner chose: the last move was already protective.
    bool guarded() const { return has(kProtectionZone) && !has(kProtection); }
};

static_assert(sizeof(StepRecord) <= 64, "the history's memory budget is 64 bytes per step");

}  // namespace qnav
