#pragma once
// Straight gaps between two obstacles of a maze, for the validator's "narrow passage" warning.
//
// A passage is the shortest free segment between two distinct obstacles (walls, boxes, cones):
// its ends lie on the two obstacles' surfaces and no third obstacle touches it. Requiring it to
// be free is what keeps a row of cones from reporting the gap between every second cone (the cone
// in between blocks it) and a polyline from reporting the corner between two of its segments
// (the segment in between lies on it). It must also leave room for the robot on both sides: the
// pocket at the corner of a cone wall, too small to hold the robot, is no passage.

#include "core/maze/Maze.h"

#include <array>
#include <string>
#include <vector>

namespace qnav {

struct Passage {
    std::string firstItem;   ///< JSON pointer of one obstacle ("/walls/3")
    std::string secondItem;  ///< ... and of the other, after the first in file order
    Vec2 fromM;              ///< the gap's end on the first obstacle's surface
    Vec2 toM;                ///< ... and on the second's
    /// Points on either side of the gap, `roomM` from its middle, clear of every obstacle by
    /// `roomM`: where the robot's centre is just before and just after passing.
    std::array<Vec2, 2> sidesM;
    double widthM() const { return (toM - fromM).norm(); }
};

/// Every free passage at least `minWidthM` wide and narrower than `maxWidthM` with room for a
/// disc of radius `roomM` on both sides, narrowest first. The shapes are filed on a sparse grid
/// (SparseCellIndex), so that only neighbours are compared: O(n log n) for n obstacles of bounded
/// length, for a maze of any extent.
std::vector<Passage> findNarrowPassages(const Maze& maze, double minWidthM, double maxWidthM,
                                        double roomM);

}  // namespace qnav
