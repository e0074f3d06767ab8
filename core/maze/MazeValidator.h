#pragma once
// Named semantic checks on a maze value (the loader has already checked types and ranges).
// Errors make a maze unusable; warnings are shown but the maze still runs.

#include "core/maze/Maze.h"
#include "core/maze/MazeIssue.h"

namespace qnav {

/// Walls shorter than this are degenerate, metres.
inline constexpr double kMinWallLengthM = 1e-3;

/// Every check below, errors first.
std::vector<MazeIssue> validateMaze(const Maze& maze);

// The individual checks, each appending what it finds.
void checkDegenerateItems(const Maze& maze, std::vector<MazeIssue>& issues);
void checkExitRegion(const Maze& maze, std::vector<MazeIssue>& issues);
void checkStartClear(const Maze& maze, std::vector<MazeIssue>& issues);
void checkExitReachable(const Maze& maze, std::vector<MazeIssue>& issues);

/// True when the AmigoBot's outline at `pose` touches or overlaps a maze obstacle; `what` is set
/// to the obstacle's JSON pointer ("/walls/3").
bool robotOverlapsObstacle(const Maze& maze, const Pose2& pose, std::string* what = nullptr);

}  // namespace qnav
