#pragma once
// What the learner makes of every place of the maze: on a grid over the places the robot's
// centre can reach from the start, facing one heading, the noise-free sonar scan there, the
// distances grouped as the robot groups them, the state its encoding gives, and the learner's
// action values. Drawn over the maze (the View menu's maps) it shows perceptual aliasing, the
// places far apart that one state lumps together, and where the learned policy would turn.

#include "core/common/Geometry.h"
#include "core/learning/QTable.h"

#include <array>
#include <vector>

namespace qnav {

class Simulation;

struct PlaceSample {
    Vec2 centreM;
    int state = 0;  ///< the encoding's state of what the robot would sense there
    std::array<double, kLearnedActionCount> q{};  ///< the learner's Q(o, a) there
    int greedyAction = 0;                         ///< the first greedy action (L, R, F)
};

struct PlaceMap {
    double cellM = 0.0;
    double headingRad = 0.0;
    std::vector<PlaceSample> places;
};

/// Every place within the maze's bounds reachable from the start on a grid of `cellM` metres, at
/// `headingRad`. The values
/// are the learner's: `values` when given (a Q-table or linear Q's weights of a past step), else
/// the agent's own; DQN's network always. Uses no random numbers and changes nothing.
PlaceMap placeMapOf(const Simulation& sim, double headingRad, double cellM,
                    const QTable* values = nullptr);

}  // namespace qnav
