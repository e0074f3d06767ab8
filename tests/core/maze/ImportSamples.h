#pragma once
// The inputs the importer tests share: the fixture files of tests/data (micromouse text mazes, a
// .maz file and an ARIA map, described in tests/data/README.md), a .maz layout built from its
// walls, an ARIA map as text, and the shape of a hostile-input case.

#include "core/maze/MazeImporters.h"
#include "tests/core/maze/GridEdges.h"
#include "tests/support/Files.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace qnav {

/// The repository's fixtures, tests/data.
inline const std::filesystem::path kTestDataDir = QNAV_TEST_DATA_DIR;
/// The micromouse text fixtures.
inline const std::filesystem::path kMicromouseDir = kTestDataDir / "micromouse";

using testing::readFile;

/// The micromouse text files of `dir` (the fixtures unless told), by name.
inline std::vector<std::filesystem::path> micromouseSamples(
    const std::filesystem::path& dir = kMicromouseDir) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".txt")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

/// A text that an importer must refuse, and where and how it says so.
struct BadText {
    const char* name;
    std::string text;
    std::string place;  ///< exact place of the first error, or "" for a whole-file error
    std::string mentions;
};

/// The wall bits of a .maz byte.
inline constexpr unsigned char kN = 1, kE = 2, kS = 4, kW = 8;

/// A .maz buffer with both sides of every wall set: `walls` holds unit edges as UnitEdge.
inline std::string mazBytes(const std::set<UnitEdge>& walls) {
    std::string bytes(kMazFileBytes, '\0');
    auto mark = [&](int x, int y, unsigned char bit) {
        if (x < 0 || y < 0 || x >= 16 || y >= 16)
            return;
        bytes[static_cast<std::size_t>(x * 16 + y)] |= static_cast<char>(bit);
    };
    for (const auto& [kind, x, y] : walls) {
        if (kind == 'h') {
            mark(x, y, kS);      // the cell north of the line
            mark(x, y - 1, kN);  // the cell south of it
        } else {
            mark(x, y, kW);
            mark(x - 1, y, kE);
        }
    }
    return bytes;
}

/// The outer boundary of the 16 x 16 grid, a wall east of column 0 up to row 14 (the start
/// corridor, open at the top) and a 2-cell wall south of the centre.
inline std::set<UnitEdge> knownMazLayout() {
    std::set<UnitEdge> walls;
    for (int i = 0; i < 16; ++i) {
        walls.insert({'h', i, 0});
        walls.insert({'h', i, 16});
        walls.insert({'v', 0, i});
        walls.insert({'v', 16, i});
    }
    for (int y = 0; y < 15; ++y)
        walls.insert({'v', 1, y});
    walls.insert({'h', 7, 7});
    walls.insert({'h', 8, 7});
    return walls;
}

/// An ARIA map of an 8 x 6 m room (mm), with a start, a goal, a dock and two laser points.
inline const std::string kAriaMap =
    "2D-Map\n"
    "MinPos: -2000 -2000\n"
    "MaxPos: 6000 4000\n"
    "NumPoints: 2\n"
    "LineMinPos: -2000 -2000\n"
    "LineMaxPos: 6000 4000\n"
    "NumLines: 4\n"
    "Resolution: 100\n"
    "Cairn: RobotHome 0 0 90.000000 \"\" ICON \"home\"\n"
    "Cairn: GoalWithHeading 5000 3000 0.000000 \"\" ICON \"exit\"\n"
    "Cairn: Dock 100 100 0 \"\" ICON \"dock\"\n"
    "LINES\n"
    "-2000 -2000 6000 -2000\n"
    "6000 -2000 6000 4000\n"
    "6000 4000 -2000 4000\n"
    "-2000 4000 -2000 -2000\n"
    "DATA\n"
    "1200 340\n"
    "1210 345\n";

}  // namespace qnav
