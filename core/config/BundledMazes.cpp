#include "core/config/BundledMazes.h"

#include <algorithm>

namespace qnav {

namespace fs = std::filesystem;

std::vector<fs::path> bundledMazeDirs() {
    std::vector<fs::path> dirs;
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    // Installed first: an installed program uses its own mazes even where a source tree exists.
    if (!error)
        dirs.push_back(exe.parent_path() / ".." / "share" / "qnav" / "mazes");
#ifdef QNAV_MAZE_DIR
    dirs.emplace_back(QNAV_MAZE_DIR);
#endif
    if (!error)
        dirs.push_back(exe.parent_path() / ".." / ".." / "mazes");
    return dirs;
}

std::optional<fs::path> findBundledMaze(const std::string& fileName) {
    std::error_code error;
    for (const auto& dir : bundledMazeDirs())
        if (fs::is_regular_file(dir / fileName, error))
            return (dir / fileName).lexically_normal();
    return std::nullopt;
}

std::optional<fs::path> bundledMazeNamed(const std::string& argument) {
    std::error_code error;
    const fs::path path(argument);
    if (argument.empty() || path.has_parent_path() || fs::exists(path, error))
        return std::nullopt;
    if (path.extension() == ".json")
        return findBundledMaze(argument);
    return findBundledMaze(argument + ".json");
}

bool isBundledMazeFile(const fs::path& path) {
    std::error_code error;
    const fs::path folder = fs::weakly_canonical(fs::absolute(path, error).parent_path(), error);
    if (error)
        return false;
    for (const auto& dir : bundledMazeDirs()) {
        std::error_code dirError;
        const fs::path bundled = fs::weakly_canonical(dir, dirError);
        if (!dirError && fs::is_directory(bundled, dirError) && bundled == folder)
            return true;
    }
    return false;
}

std::vector<std::string> bundledMazeNames() {
    std::vector<std::string> names;
    std::error_code error;
    for (const auto& dir : bundledMazeDirs()) {
        if (!fs::is_directory(dir, error))
            continue;
        for (const auto& entry : fs::directory_iterator(dir, error))
            if (entry.path().extension() == ".json")
                names.push_back(entry.path().stem().string());
        break;  // the first folder found is the one findBundledMaze reads first
    }
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace qnav
