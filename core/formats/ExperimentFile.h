#pragma once
// A whole experiment in one JSON file: the maze, the parameters (with the reward tables), the
// Q-table and the run as its inputs plus checkpoints (core/formats/SavedRun.h), so that a lesson
// is saved and reopened where it was, history, charts and timeline included.
//   { "format": "qnav-experiment", "version": 2, "maze": {...qnav-maze...},
//     "params": {...key: value..., "rewards": {...}}, "q_table": {...qnav-qtable...},
//     "run": {"steps": N, "q_table": [...], "tau": t, "learning_run": {...params...},
//             "inputs": [...], "checkpoints": [...]} }
// Version 1 files (no "run") still open: the maze, the parameters and the Q-table.

#include "core/common/Issues.h"
#include "core/formats/SavedRun.h"
#include "core/learning/QTable.h"
#include "core/maze/Maze.h"
#include "core/params/SimulationParams.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace qnav {

/// Largest experiment file read, in bytes: the largest maze file and a run of some 10^7 steps.
inline constexpr std::size_t kMaxExperimentFileBytes = 64 * 1024 * 1024;

struct Experiment {
    Maze maze;
    SimulationParams params;
    std::optional<QTable> qTable;
    std::optional<SavedRun> run;  ///< the run itself (version 2)
    /// The maze file the run was started on, as it was named ("maze_file"; left out when empty):
    /// `qnav-cli replay` writes it into summary.json as `run` did.
    std::string mazeFile;
};

/// What `simulation` is and has done, as an experiment file keeps it: its maze, its parameters
/// now, its Q-table and its run.
Experiment experimentOf(const Simulation& simulation, std::string mazeFile = {});

std::string experimentToJson(const Experiment& experiment);
/// Reads an experiment from its text; on failure the first problem with its place ("/params/eta",
/// or the line and column of a syntax error).
Result<Experiment> experimentFromJson(std::string_view text);
Result<Experiment> loadExperimentFile(const std::filesystem::path& path);

}  // namespace qnav
