#pragma once
// What the classroom sub-commands (reproduce, compare, scenarios) share: their error type,
// loading a maze with located messages, resolving parameters (preset or scenario, --set,
// --steps, --episodes), seed ranges and finding the bundled mazes/ directory.

#include "core/maze/Maze.h"
#include "core/sim/SimulationParams.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace qnav::cli {

/// Bad input (usage, maze, parameter): exit status 2.
struct ClassroomBadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Loads a maze file; warnings go to stderr, errors throw ClassroomBadInput naming the place.
Maze loadMazeForCommand(const std::string& file);

/// Defaults, then the preset or scenario `name` (if not empty), then each key=value, then the
/// step limit and episode count if given. Throws ClassroomBadInput.
SimulationParams resolveCommandParams(const std::string& name,
                                      const std::vector<std::string>& settings,
                                      std::optional<int> steps, std::optional<int> episodes);

/// "A..B" or "A" as an inclusive range. Throws ClassroomBadInput.
std::pair<std::uint64_t, std::uint64_t> parseSeedRangeText(const std::string& text,
                                                           const char* flag);

/// `file` inside the bundled mazes/ directory: the source tree's, or one beside the executable
/// (../../mazes from build/bin, ../share/qnav/mazes when installed). Throws if none has it.
std::filesystem::path bundledMazeFile(const std::string& file);

/// Creates the output directory. Throws ClassroomBadInput when it is a file.
std::filesystem::path prepareOutputDir(const std::string& out);

}  // namespace qnav::cli
