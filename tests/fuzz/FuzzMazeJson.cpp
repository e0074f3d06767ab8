// Fuzz target: the QNav maze file (parseMazeJson: the guarded JSON reader, the field checks and
// the validator). A maze it accepts must survive a save and a reload unchanged.
#include "core/maze/MazeJson.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qnav;
    const Result<Maze> maze = parseMazeJson(fuzz::textOf(data, size));
    fuzz::requireReaderContract(maze);
    if (maze.ok()) {
        const Result<Maze> again = parseMazeJson(mazeToJson(*maze));
        fuzz::require(again.ok() && *again == *maze, "a saved maze reloads unchanged");
    }
    return 0;
}
