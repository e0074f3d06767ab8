#pragma once
// The QNav maze file, format "qnav-maze" version 1 (docs/mazes.md):
//
//   {
//     "format": "qnav-maze", "version": 1, "name": "Spiral",
//     "walls": [ { "from": [x, y], "to": [x, y] } ],                      metres
//     "boxes": [ { "center": [x, y], "size": [w, h], "angle_deg": a } ],   degrees ccw from +x
//     "cones": [ { "center": [x, y], "radius": r } ],
//     "start": { "position": [x, y], "heading_deg": h },
//     "exit":  { "min": [x, y], "max": [x, y] },
//     ...any other key is kept as it is and written back on save
//   }
//
// Loading never throws and never crashes on hostile input: it returns the maze or every problem it
// found, each with its place (a JSON pointer, or line and column for syntax errors).

#include "core/common/Issues.h"
#include "core/maze/Maze.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace qnav {

/// Largest maze file accepted, in bytes: far above any real maze, small enough to parse at once.
inline constexpr std::size_t kMaxMazeFileBytes = 8 * 1024 * 1024;
/// Deepest nesting of arrays and objects accepted (a maze needs 4).
inline constexpr int kMaxMazeJsonDepth = 64;
/// Largest coordinate magnitude of a maze file, metres (the importers keep to it too).
inline constexpr double kMaxMazeCoordinateM = 1000.0;

/// Parses and validates maze JSON text.
Result<Maze> parseMazeJson(std::string_view text);
/// Reads, parses and validates a maze file.
Result<Maze> loadMazeFile(const std::filesystem::path& path);

/// The maze as file text: stable key order, 2-space indent, trailing newline.
std::string mazeToJson(const Maze& maze);
nlohmann::json mazeToJsonValue(const Maze& maze);
/// Builds a maze from an already parsed JSON value (used by experiment files that embed a maze).
Result<Maze> mazeFromJsonValue(const nlohmann::json& value);
/// Writes the maze atomically (temporary file, then rename). Throws std::runtime_error.
void saveMazeFile(const Maze& maze, const std::filesystem::path& path);

}  // namespace qnav
