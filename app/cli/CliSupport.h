#pragma once
// What every qnav-cli sub-command shares: the bad-input error (exit status 2), loading a maze with
// located messages, layering parameters (defaults, preset or scenario, config file, --set,
// --steps, --episodes, --seed), seed ranges, the bundled mazes/ directory and output directories.

#include "core/config/ParamSources.h"
#include "core/maze/Maze.h"
#include "core/maze/MazeJson.h"
#include "core/params/SimulationParams.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace qnav::cli {

/// Bad input (usage, maze, parameter): exit status 2.
struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The `severity` issues as message lines "FILE: PLACE: message", warnings prefixed
/// "qnav-cli: warning: ".
std::string formatIssueLines(const std::string& file, const Issues& issues,
                             Issue::Severity severity);

/// The maze of `result`, read from `file`: warnings go to stderr, errors throw BadInput naming
/// the place (one message, further errors on their own "qnav-cli: error: " lines).
Maze mazeOrThrow(const std::string& file, const Result<Maze>& result);
Maze loadMazeOrThrow(const std::string& file);

/// What --preset means when a command says nothing of its own.
inline constexpr const char* kPresetHelp =
    "Named parameter set or scenario (see qnav-cli presets, qnav-cli scenarios)";
/// Registers the parameter options of every command that makes runs, read into `layers`:
/// --steps (each episode's step limit), --episodes, --preset (with the command's own
/// `presetHelp`; none when null: compare names its sets with --presets), --config and --set,
/// each meaning the same everywhere. --seed and --seeds differ by command and stay theirs.
void addParamOptions(CLI::App* command, ParamLayers& layers, const char* presetHelp = kPresetHelp);
/// The parameters `layers` make (core's layerParams). Throws BadInput naming the option or file
/// at fault.
SimulationParams resolveParams(const ParamLayers& layers);
/// The parameters of `result`, or BadInput "SOURCE: PLACE: message" (the option or file).
SimulationParams valueOrThrow(Result<SimulationParams> result, const std::string& source);

/// "A..B" or "A" as an inclusive range of at most 10^7 seeds. Throws BadInput naming `flag`.
std::pair<std::uint64_t, std::uint64_t> parseSeedRange(const std::string& text,
                                                       const char* flag = "--seeds");

/// `file` among the bundled mazes (core/config/BundledMazes.h). Throws BadInput if none has it.
std::filesystem::path bundledMazeFile(const std::string& file);

/// Creates the output directory. Throws BadInput when it is a file.
std::filesystem::path prepareOutputDir(const std::string& out);

}  // namespace qnav::cli
