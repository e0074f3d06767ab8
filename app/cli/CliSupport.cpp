#include "app/cli/CliSupport.h"

#include "core/config/BundledMazes.h"
#include "core/config/ParamRegistry.h"
#include "core/config/ParamSources.h"
#include "core/config/Scenarios.h"
#include "core/experiments/Sweep.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>
#include <string_view>

namespace qnav::cli {

namespace fs = std::filesystem;

std::string formatIssueLines(const std::string& file, const Issues& issues,
                             Issue::Severity severity) {
    std::string out;
    for (const auto& issue : issues) {
        if (issue.severity != severity)
            continue;
        out += (out.empty() ? "" : "\n");
        if (severity == Issue::Severity::Warning)
            out += "qnav-cli: warning: ";
        out += file + (issue.place.empty() ? "" : ": " + issue.place) + ": " + issue.message;
    }
    return out;
}

Maze mazeOrThrow(const std::string& file, const Result<Maze>& result) {
    const std::string warnings = formatIssueLines(file, result.issues, Issue::Severity::Warning);
    if (!warnings.empty())
        std::cerr << warnings << '\n';
    if (!result.ok()) {
        const std::string errors = formatIssueLines(file, result.issues, Issue::Severity::Error);
        std::string joined;
        std::istringstream lines(errors);
        for (std::string line; std::getline(lines, line);)
            joined += (joined.empty() ? "" : "\nqnav-cli: error: ") + line;
        throw BadInput(joined.empty() ? file + ": cannot load" : joined);
    }
    return *result.value;
}

Maze loadMazeOrThrow(const std::string& file) {
    // A bare name that is no file here is a bundled maze: `--maze spiral` wherever QNav is
    // installed. The messages keep naming the argument as the user wrote it.
    if (const auto bundled = bundledMazeNamed(file))
        return mazeOrThrow(file, loadMazeFile(*bundled));
    std::error_code error;
    if (!file.empty() && !fs::path(file).has_parent_path() && !fs::exists(file, error)) {
        std::string names;
        for (const auto& name : bundledMazeNames())
            names += (names.empty() ? "" : ", ") + name;
        throw BadInput(file + ": no such file, nor a bundled maze of that name" +
                       (names.empty() ? std::string(" (no bundled mazes found)")
                                      : " (bundled: " + names + ")"));
    }
    return mazeOrThrow(file, loadMazeFile(file));
}

SimulationParams valueOrThrow(Result<SimulationParams> result, const std::string& source) {
    if (!result.ok())
        throw BadInput((source.empty() ? "" : source + ": ") + result.errorText());
    return std::move(*result);
}

void addParamOptions(CLI::App* command, ParamLayers& layers, const char* presetHelp) {
    command->add_option("--steps", layers.maxSteps, "Step limit of each episode (max_steps)");
    command->add_option("--episodes", layers.episodes,
                        "Episodes per run, the Q-table kept between them");
    if (presetHelp)
        command->add_option("--preset", layers.preset, presetHelp);
    command->add_option("--config", layers.configFile,
                        "JSON file of parameters (and \"preset\", \"rewards\")");
    command->add_option("--set", layers.settings, "key=value, repeatable (see qnav-cli params)")
        ->allow_extra_args(false);
}

SimulationParams resolveParams(const ParamLayers& layers) {
    return valueOrThrow(layerParams(layers), "");
}

std::pair<std::uint64_t, std::uint64_t> parseSeedRange(const std::string& text, const char* flag) {
    // The A..B syntax is the core's (the GUI's sweep dialog reads it too); the CLI adds its cap.
    const auto range = parseSweepSeeds(text);
    if (!range.ok())
        throw BadInput(std::string(flag) + ": " + range.errorText());
    const auto [first, last] = *range.value;
    if (last - first >= 10'000'000)
        throw BadInput(std::string(flag) + ": " + text + " is more than 10^7 seeds");
    return {first, last};
}

fs::path bundledMazeFile(const std::string& file) {
    if (auto path = findBundledMaze(file))
        return *path;
    throw BadInput("cannot find the bundled maze " + file + " (give its path with --maze)");
}

fs::path prepareOutputDir(const std::string& out) {
    const fs::path dir(out);
    std::error_code error;
    if (fs::exists(dir, error) && !fs::is_directory(dir, error))
        throw BadInput("--out " + out + ": exists and is not a directory");
    fs::create_directories(dir, error);
    if (error)
        throw std::runtime_error("--out " + out +
                                 ": cannot create the directory: " + error.message());
    return dir;
}

}  // namespace qnav::cli
