#pragma once
// Where the robot's centre can be, for the validator's "exit cannot be reached" warning and its
// narrow-passage search: the cells of a fine grid whose centre is at least the clearance (the
// robot's half width) from every obstacle, and which of them connect to the start.
//
// The grid is kept as runs, not as one byte per cell: each row of cells is the list of its free
// runs between the obstacles that cross that row, and a run is joined (union-find) with every run
// of the row below that shares a column with it, which is the 4-neighbour flood fill of a dense
// grid. The work is the number of (obstacle, row) crossings, about the obstacles' total height
// over the cell size, not the maze's area; so the cells stay 5 cm for a maze of any extent (a
// dense grid had to widen them above ~150 m, until a corridor looked closed).
//
//          column 0                                   columns-1
//   row 2   ####|.........|####|......|##########      #: a centre closer than the clearance
//   row 1   ####|....|#########|......|....|#####      .: a free run; the runs of rows 1 and 2
//   row 0   ####|....|##|...S..|......|....|#####         that share a column are joined
//
// A cell's state is exactly the dense grid's: its centre against each obstacle, with the same
// distance tests (the runs' ends are found from each obstacle's span on the row, then checked).

#include "core/maze/Maze.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace qnav {

class ReachabilityGrid {
  public:
    /// Most (obstacle, row) crossings a grid takes on: a real maze of 40,000 walls needs under a
    /// million; only a file of thousands of kilometre-long walls comes near. Beyond it the grid is
    /// left unchecked (checked() is false) rather than taking minutes.
    static constexpr std::size_t kMaxRowCrossings = 40'000'000;
    /// Most cells along either side (200 km at 5 cm): a maze file keeps to 2 km, only an item
    /// dragged absurdly far in the editor goes beyond, and the grid is then left unchecked.
    static constexpr double kMaxCellsPerSide = 4'000'000.0;

    /// Builds the grid over the maze's bounds plus a margin, with square cells of `cellM`
    /// (metres) at any maze size, obstacles inflated by `clearanceM`, and fills it from the start.
    ReachabilityGrid(const Maze& maze, double clearanceM, double cellM = 0.05);

    /// False when the maze is too large to check (kMaxRowCrossings, kMaxCellsPerSide): then nothing
    /// is reached.
    bool checked() const { return checked_; }
    bool exitReachable() const { return exitReachable_; }
    double cellSizeM() const { return cellM_; }
    int columns() const { return columns_; }
    int rows() const { return rows_; }
    /// The cell's centre is closer than the clearance to an obstacle.
    bool blocked(int column, int row) const;
    /// The cell is connected to the start (the start's own cell counts even when blocked by
    /// rounding: the validator has checked the real footprint there).
    bool reached(int column, int row) const;
    /// The centre of a cell, in the maze's coordinates (metres).
    Vec2 centreOf(int column, int row) const { return cellCentre(column, row); }
    /// True when the cell holding `pointM` or one of its eight neighbours was reached (a cell's
    /// centre may be blocked by rounding while the point itself is clear).
    bool reachedNear(const Vec2& pointM) const;

  private:
    /// Free cells first ... last of one row.
    struct Run {
        std::int32_t first;
        std::int32_t last;
    };
    Vec2 cellCentre(int column, int row) const;
    /// The index in runs_ of the free run of `row` holding `column`, or -1 when it is blocked.
    std::int64_t runAt(int column, int row) const;
    bool runReached(std::int64_t run) const;
    void buildRuns(const Maze& maze, double clearanceM);
    void joinRows();
    void findStart(const Vec2& startM);
    bool exitHasReachedCell(const ExitRegion& exit) const;

    Vec2 originM_;
    double cellM_ = 0.05;
    int columns_ = 0;
    int rows_ = 0;
    bool checked_ = true;
    /// The free runs of row r are runs_[rowStart_[r] ... rowStart_[r + 1]), left to right.
    std::vector<std::size_t> rowStart_;
    std::vector<Run> runs_;
    /// Per run, the run that stands for its connected set (union-find, flattened once built).
    std::vector<std::int32_t> component_;
    /// The connected sets the start belongs to: its own run's, or, when its cell is blocked by
    /// rounding, those of its free neighbours.
    std::vector<std::int32_t> startComponents_;
    int startColumn_ = -1;
    int startRow_ = -1;
    bool exitReachable_ = false;
};

}  // namespace qnav
