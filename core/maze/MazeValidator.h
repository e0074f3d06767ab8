#pragma once
// Named semantic checks on a maze value (the loader has already checked types and ranges).
// Errors make a maze unusable; warnings are shown but the maze still runs.

#include "core/common/Issues.h"
#include "core/maze/Maze.h"

namespace qnav {

/// Walls shorter than this are degenerate, metres.
inline constexpr double kMinWallLengthM = 1e-3;

/// The paper's protection distance: below it the robot backs up instead of choosing (mm). The
/// simulation's default (SimulationParams::protectMm) is the same number.
inline constexpr double kPaperProtectMm = 170.0;
/// At most this many narrow passages are listed one by one; the rest are counted.
inline constexpr std::size_t kMaxNarrowPassageWarnings = 10;

/// Every check below, errors first. `protectMm` is the protection distance the maze will run
/// with (0: protection off, no narrow-passage warning).
Issues validateMaze(const Maze& maze, double protectMm = kPaperProtectMm);

// The individual checks, each appending what it finds.
void checkDegenerateItems(const Maze& maze, Issues& issues);
void checkExitRegion(const Maze& maze, Issues& issues);
void checkStartClear(const Maze& maze, Issues& issues);
void checkExitReachable(const Maze& maze, Issues& issues);
/// Warns about narrow passages the robot needs: free gaps between two obstacles that it fits
/// through (at least its 279 mm width) but narrower than its width plus twice `protectMm`, when
/// no wider way leads from the start to the exit. Inside such a gap the shell is less than the
/// protection distance from an obstacle on one side at least; the side sonars sit just inside
/// the shell, so they read under the threshold and the robot takes the protective backward move
/// over and over instead of learning to pass (docs/algorithm.md, step 4). With the paper's
/// 170 mm: passages under 619 mm. (Centred and aligned, sonars 0 and 5, 100 mm off the axis,
/// read under 170 mm below 540 mm; the 619 mm bound leaves the robot the margin it needs for not
/// driving exactly centred.) "No wider way" is checked on a grid in which the robot keeps the
/// protection distance: if the exit is reachable there, no gap is needed and none is listed.
/// Gaps narrower than the robot are no passages (the 6 cm gaps of a cone wall), nor are pockets
/// too small to hold it; a gap is listed only when the robot can get to it. At most
/// kMaxNarrowPassageWarnings, narrowest first, then a count of the rest.
void checkNarrowPassages(const Maze& maze, Issues& issues, double protectMm = kPaperProtectMm);

/// True when the AmigoBot's outline at `pose` touches or overlaps a maze obstacle; `what` is set
/// to the obstacle's JSON pointer ("/walls/3").
bool robotOverlapsObstacle(const Maze& maze, const Pose2& pose, std::string* what = nullptr);

}  // namespace qnav
