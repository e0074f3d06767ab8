#pragma once
#include "core/maze/MazeJson.h"

#include <QtTest>

namespace qnav::testing {

inline Maze bundledMaze(const char* name = "spiral.json") {
    auto loaded = loadMazeFile(std::string(QNAV_MAZE_DIR) + "/" + name);
    if (!loaded.ok())
        qFatal("cannot load the bundled maze %s", name);
    return *loaded.maze;
}

}  // namespace qnav::testing
