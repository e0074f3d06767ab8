#include "app/cli/ClassroomSupport.h"

#include "core/maze/MazeJson.h"
#include "core/sim/ExperimentConfig.h"
#include "core/sim/ParamRegistry.h"
#include "core/sim/Scenarios.h"

#include <charconv>
#include <iostream>
#include <string_view>

namespace qnav::cli {

namespace fs = std::filesystem;

Maze loadMazeForCommand(const std::string& file) {
    const auto result = loadMazeFile(file);
    std::string errors;
    for (const auto& issue : result.issues) {
        const std::string where = file + (issue.place.empty() ? "" : ": " + issue.place);
        if (issue.severity == MazeIssue::Severity::Warning)
            std::cerr << "qnav-cli: warning: " << where << ": " << issue.message << '\n';
        else
            errors += (errors.empty() ? "" : "\nqnav-cli: error: ") + where + ": " + issue.message;
    }
    if (!result.ok())
        throw ClassroomBadInput(errors.empty() ? file + ": cannot load" : errors);
    return *result.maze;
}

SimulationParams resolveCommandParams(const std::string& name,
                                      const std::vector<std::string>& settings,
                                      std::optional<int> steps, std::optional<int> episodes) {
    SimulationParams params;
    if (!name.empty())
        if (auto problem = applyPresetOrScenario(params, name))
            throw ClassroomBadInput("--preset: " + *problem);
    for (const auto& setting : settings)
        if (auto problem = applySetting(params, setting))
            throw ClassroomBadInput("--set: " + *problem);
    if (steps)
        if (auto problem = setParameter(params, "max_steps", std::to_string(*steps)))
            throw ClassroomBadInput("--steps: " + *problem);
    if (episodes)
        if (auto problem = setParameter(params, "episodes", std::to_string(*episodes)))
            throw ClassroomBadInput("--episodes: " + *problem);
    if (auto problem = checkParamsConsistent(params))
        throw ClassroomBadInput(*problem);
    return params;
}

std::pair<std::uint64_t, std::uint64_t> parseSeedRangeText(const std::string& text,
                                                           const char* flag) {
    auto parse = [&](std::string_view part) {
        std::uint64_t value = 0;
        const auto result = std::from_chars(part.data(), part.data() + part.size(), value);
        if (part.empty() || result.ec != std::errc() || result.ptr != part.data() + part.size())
            throw ClassroomBadInput(std::string(flag) +
                                    ": expected A..B with whole numbers, got \"" + text + "\"");
        return value;
    };
    const auto dots = text.find("..");
    if (dots == std::string::npos) {
        const auto seed = parse(text);
        return {seed, seed};
    }
    const auto first = parse(std::string_view(text).substr(0, dots));
    const auto last = parse(std::string_view(text).substr(dots + 2));
    if (last < first)
        throw ClassroomBadInput(std::string(flag) + ": " + text +
                                " is empty (B must not be below A)");
    if (last - first >= 1'000'000)
        throw ClassroomBadInput(std::string(flag) + ": " + text + " is more than 10^6 seeds");
    return {first, last};
}

fs::path bundledMazeFile(const std::string& file) {
    std::vector<fs::path> dirs;
#ifdef QNAV_MAZE_DIR
    dirs.emplace_back(QNAV_MAZE_DIR);
#endif
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (!error) {
        dirs.push_back(exe.parent_path() / ".." / ".." / "mazes");
        dirs.push_back(exe.parent_path() / ".." / "share" / "qnav" / "mazes");
    }
    for (const auto& dir : dirs)
        if (fs::is_regular_file(dir / file, error))
            return (dir / file).lexically_normal();
    throw ClassroomBadInput("cannot find the bundled maze " + file +
                            " (give its path with --maze)");
}

fs::path prepareOutputDir(const std::string& out) {
    const fs::path dir(out);
    std::error_code error;
    if (fs::exists(dir, error) && !fs::is_directory(dir, error))
        throw ClassroomBadInput("--out " + out + ": exists and is not a directory");
    fs::create_directories(dir, error);
    if (error)
        throw std::runtime_error("--out " + out +
                                 ": cannot create the directory: " + error.message());
    return dir;
}

}  // namespace qnav::cli
