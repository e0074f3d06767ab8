#pragma once
// A coarse occupancy grid of where the robot's centre can be, used to warn about exits the robot
// cannot reach. Obstacles are inflated by the robot's half width (the least clearance that lets
// the 279 mm body pass when aligned with a corridor); the grid is flood-filled from the start.

#include "core/maze/Maze.h"

#include <cstdint>
#include <vector>

namespace qnav {

class ReachabilityGrid {
  public:
    /// Builds the grid over the maze's bounds plus a margin. The cell size grows beyond
    /// `cellM` for very large mazes so that the grid never exceeds about a million cells.
    ReachabilityGrid(const Maze& maze, double clearanceM, double cellM = 0.05);

    bool exitReachable() const { return exitReachable_; }
    double cellSizeM() const { return cellM_; }
    int columns() const { return columns_; }
    int rows() const { return rows_; }
    bool blocked(int column, int row) const;
    bool reached(int column, int row) const;
    /// True when the cell holding `pointM` or one of its eight neighbours was reached (a cell's
    /// centre may be blocked by rounding while the point itself is clear).
    bool reachedNear(const Vec2& pointM) const;

  private:
    std::size_t index(int column, int row) const {
        return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
               static_cast<std::size_t>(column);
    }
    Vec2 cellCentre(int column, int row) const;
    void markObstacles(const Maze& maze, double clearanceM);
    void floodFrom(const Vec2& startM);

    Vec2 originM_;
    double cellM_ = 0.05;
    int columns_ = 0;
    int rows_ = 0;
    std::vector<std::uint8_t> blocked_;
    std::vector<std::uint8_t> reached_;
    bool exitReachable_ = false;
};

}  // namespace qnav
