#pragma once
// The importers' common check: the reader's contract, and an imported maze is a QNav maze that
// saves and reloads unchanged.

#include "core/maze/MazeJson.h"
#include "tests/fuzz/FuzzCheck.h"

namespace qnav::fuzz {

inline void requireImported(const Result<Maze>& imported) {
    requireReaderContract(imported);
    if (imported.ok()) {
        const Result<Maze> reloaded = parseMazeJson(mazeToJson(*imported));
        require(reloaded.ok() && *reloaded == *imported, "an imported maze reloads unchanged");
    }
}

}  // namespace qnav::fuzz
