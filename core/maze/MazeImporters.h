#pragma once
// Importers of other maze formats (docs/mazes.md): micromouse text mazes, 256-byte binary
// .maz files and the LINES section of ARIA .map files. Each takes the file's text or bytes and a
// size choice, and returns a QNav maze (checked by validateMaze) or every problem it found, each
// naming its place: "line L, column C" for text, "byte offset N" for .maz, a JSON pointer for
// problems the validator finds in the converted maze. No importer throws or crashes on hostile
// input (empty, truncated, huge, binary junk).
//
// Grid mazes (micromouse text, .maz) are laid out with the outer corner of the bottom-left cell at
// the origin, x east, y north. Their unit cell walls are merged into the longest straight runs
// (fewer physics edges, the same geometry). The robot starts in the centre of the start cell
// facing north; the exit region covers the goal cells, inset from their walls.
//
// Where each part lives: MicromouseTextImporter.cpp, MazBinaryImporter.cpp and AriaMapImporter.cpp
// (one format each, with a diagram of it); GridMaze and CellWalls (the grid formats' walls, start
// and exit); ImportIssueList (the issues and the validation of the result); MazeFileFormat (the
// formats' names and extensions); MazeImporters.cpp (importMazeFile).

#include "core/maze/Maze.h"
#include "core/maze/MazeFileFormat.h"
#include "core/maze/MazeJson.h"

#include <filesystem>
#include <optional>
#include <string_view>

namespace qnav {

/// Default side of one imported grid cell, millimetres. Micromouse cells are 180 mm; 900 mm gives
/// the 330 x 279 mm AmigoBot room to turn between the walls.
inline constexpr double kDefaultImportCellMm = 900.0;
/// Largest grid cell side accepted, millimetres.
inline constexpr double kMaxImportCellMm = 10000.0;
/// Most cells along either side of an imported grid (real micromouse mazes have 16 or 32).
inline constexpr int kMaxImportGridCells = 256;
/// Side of the cells of a .maz file's square grid, and its size in bytes (one byte per cell).
inline constexpr int kMazGridCells = 16;
inline constexpr std::size_t kMazFileBytes = 256;
/// The exit region of a grid maze stops this fraction of a cell short of the goal cells' walls.
inline constexpr double kExitInsetCellFraction = 0.05;
/// Side of the square exit region centred on an ARIA map's goal cairn, metres.
inline constexpr double kAriaGoalSquareM = 0.8;
/// Most lines read from an ARIA map's LINES section (real maps have hundreds to a few thousand).
inline constexpr std::size_t kMaxAriaLines = 50000;

/// A micromouse text maze (posts 'o', walls "---" and '|', 'S' and 'G' cells), each cell
/// `cellMm` millimetres square. No S cell: the robot starts in the bottom-left cell; no G cell:
/// the exit covers the centre 2 x 2 cells (a warning says so).
Result<Maze> importMicromouseText(std::string_view text, double cellMm = kDefaultImportCellMm);

/// A 256-byte .maz file: 16 x 16 cells, one byte each, index x * 16 + y from the start cell (the
/// bottom-left corner), bit 0 a wall on the north side, 1 east, 2 south, 3 west. Each cell
/// `cellMm` millimetres square; start in cell (0, 0) facing north, exit over the 4 centre cells.
Result<Maze> importMazBytes(std::string_view bytes, double cellMm = kDefaultImportCellMm);

/// The LINES section of an ARIA .map file ("x1 y1 x2 y2" per line, millimetres). Coordinates in
/// metres are the map's millimetres times `scale` / 1000. Start from "Cairn: RobotHome x y th"
/// (else the origin, heading 0 deg); the exit is a kAriaGoalSquareM square around the first
/// "Cairn: Goal" or "Cairn: GoalWithHeading" (a map without one is an error).
Result<Maze> importAriaMap(std::string_view text, double scale = 1.0);

struct MazeImportOptions {
    /// The file's format; none: from its extension.
    std::optional<MazeFileFormat> format;
    double cellMm = kDefaultImportCellMm;  ///< grid formats: side of one cell, millimetres
    double scale = 1.0;                    ///< ARIA maps: multiplies the map's millimetres
};

/// Reads `path` and imports it; a QNav JSON file is loaded as it is. The maze is named after the
/// file (its stem) and its "description" says where it came from.
Result<Maze> importMazeFile(const std::filesystem::path& path, const MazeImportOptions& options);

}  // namespace qnav
