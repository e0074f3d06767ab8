#pragma once
// Maze generators: the bundled mazes and the editor's templates are made by these, so a spiral of
// any width, loop count, handedness or rotation can be produced and tested. A spec outside the
// documented ranges is a programming error (std::invalid_argument), not bad input: the callers
// check what a user typed first (qnav-cli generate, the template dialog's bounded fields).

#include "core/maze/Maze.h"

#include <cstdint>

namespace qnav {

/// The spirals the generator makes, and so the ranges qnav-cli generate and the editor's template
/// dialog offer: 5 to 40 wall segments, corridors 450 mm to 5 m wide (a 450 mm corridor is narrower
/// than the robot and its protection distance: the maze checker warns about it).
inline constexpr int kSpiralFewestSegments = 5;
inline constexpr int kSpiralMostSegments = 40;
inline constexpr double kSpiralNarrowestCorridorMm = 450.0;
inline constexpr double kSpiralWidestCorridorMm = 5000.0;

struct SpiralSpec {
    /// Wall segments of the square spiral; lengths run 1, 1, 2, 2, 3, 3, ... corridor widths, so
    /// 8 segments make two turns around the centre. kSpiralFewestSegments to kSpiralMostSegments.
    int segments = 8;
    double corridorWidthM = 1.1;  ///< centre-to-centre distance of neighbouring walls (see above)
    bool clockwise = false;       ///< false: the robot turns left to follow it outwards
    double rotationDeg = 0.0;     ///< the whole maze rotated about the start
    /// Walls: thin segments. ConesAndBoxes: the field test of Fig. 7, inner wall of plastic
    /// cones and outer loop of cardboard boxes.
    enum class Style { Walls, ConesAndBoxes } style = Style::Walls;
    double coneRadiusM = 0.12;
    double coneSpacingM = 0.30;  ///< centre to centre; leaves 6 cm gaps that the robot cannot pass
    double boxThicknessM = 0.30;
    double boxLengthM = 0.45;
};

/// A square spiral with the robot at its centre heading north (before rotation), and the exit
/// region at the mouth of the outermost corridor.
Maze makeSpiral(const SpiralSpec& spec);

/// A corridor of `widthM` along the polyline `pathM` (at least 2 points), closed behind the first
/// point, open past the last one, where the exit region is. The robot starts at the first point
/// facing along the first leg.
Maze makeCorridor(const std::vector<Vec2>& pathM, double widthM, const std::string& name);

/// A rectangular room of `sizeM` (lower-left at the origin) with a doorway in its right wall,
/// a few boxes and cones inside placed from `seed`, start near the left wall.
Maze makeOpenRoom(const Vec2& sizeM, double doorWidthM, std::uint64_t seed);

struct GridMazeSpec {
    std::uint64_t seed = 1;
    int rows = 4;
    int columns = 4;
    double cellSizeM = 1.0;  ///< square cells; must leave the robot room to turn (at least 0.6)
};

/// A "perfect" maze carved by a recursive backtracker on a rows x columns grid of cells with the
/// lower-left corner at the origin: every cell is reachable by exactly one path. The robot starts
/// in the lower-left cell facing an open side; the exit region lies beyond the upper-right cell,
/// through a gap in its east wall. Collinear wall pieces are merged into single walls.
Maze makeGridMaze(const GridMazeSpec& spec);

}  // namespace qnav
