#pragma once
// A whole experiment in one JSON file: the maze, the parameters (with the reward tables) and the
// Q-table, so a lesson can be saved and reopened where it was.
//   { "format": "qnav-experiment", "version": 1, "maze": {...qnav-maze...},
//     "params": {...key: value..., "rewards": {...}}, "q_table": {...qnav-qtable...} }

#include "core/common/Issues.h"
#include "core/learning/QTable.h"
#include "core/maze/Maze.h"
#include "core/runner/SimulationParams.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace qnav {

/// Largest experiment file read, in bytes: the largest maze file and room for the rest.
inline constexpr std::size_t kMaxExperimentFileBytes = 16 * 1024 * 1024;

struct Experiment {
    Maze maze;
    SimulationParams params;
    std::optional<QTable> qTable;
};

std::string experimentToJson(const Experiment& experiment);
/// Reads an experiment from its text; on failure the first problem with its place ("/params/eta",
/// or the line and column of a syntax error).
Result<Experiment> experimentFromJson(std::string_view text);
Result<Experiment> loadExperimentFile(const std::filesystem::path& path);

}  // namespace qnav
