#pragma once
// Where the mazes that come with QNav are found, for the CLI, the GUI and the scenarios (which
// name their maze by file name): beside the running program first, ../share/qnav/mazes (installed,
// wherever the prefix is), then the source tree's mazes/ (a build tree) and ../../mazes (build/bin
// inside the source tree).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace qnav {

/// The folders searched, in order.
std::vector<std::filesystem::path> bundledMazeDirs();
/// `fileName` (e.g. "spiral.json") in the first of those folders that has it, or nothing.
std::optional<std::filesystem::path> findBundledMaze(const std::string& fileName);
/// The bundled maze a command-line argument names when it is not a file: a bare name with no
/// folder in it ("spiral" or "spiral.json") for which no file of that name exists in the working
/// folder. Nothing otherwise, so that every path keeps meaning the file it names.
std::optional<std::filesystem::path> bundledMazeNamed(const std::string& argument);
/// Whether `path` is a file in one of the bundled maze folders: a template, which the GUI never
/// saves over (a copy goes to the user's documents).
bool isBundledMazeFile(const std::filesystem::path& path);
/// The names of the bundled mazes (file names without ".json"), sorted; empty when none is found.
std::vector<std::string> bundledMazeNames();

}  // namespace qnav
