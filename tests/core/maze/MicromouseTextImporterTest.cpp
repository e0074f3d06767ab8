// The micromouse text importer: the fixtures of tests/data/micromouse convert to mazes with
// exactly the source's walls (compared edge by edge with an independent reading of the text), the
// start in the S cell and the exit over the G cells; hostile input gives located errors.
#include "core/maze/MazeImporters.h"

#include "core/common/Rng.h"
#include "core/maze/MazeValidator.h"
#include "tests/core/maze/GridEdges.h"
#include "tests/core/maze/ImportSamples.h"
#include "tests/core/maze/LoadResultChecks.h"
#include "tests/core/maze/TextGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace qnav {
namespace {

std::pair<int, int> cellOf(const Vec2& pointM, double cellM) {
    return {static_cast<int>(std::floor(pointM.x() / cellM)),
            static_cast<int>(std::floor(pointM.y() / cellM))};
}

/// A fixture file, the test's own reading of it and its import at the default cell size.
struct ImportedSample {
    std::string name;
    TextGrid source;
    Result<Maze> result;
};

std::vector<ImportedSample> importEverySample() {
    std::vector<ImportedSample> samples;
    for (const auto& file : micromouseSamples()) {
        const std::string text = readFile(file);
        samples.push_back(
            {file.filename().string(), readTextGrid(text), importMicromouseText(text)});
    }
    return samples;
}

// ---- Micromouse text: the fixtures ------------------------------------------------------------

TEST(MicromouseImport, TheFixturesAreThereAndCoverTheCases) {
    ASSERT_EQ(micromouseSamples().size(), 6u) << kMicromouseDir;
    // What the fixtures cover, read from the files themselves: a marked start and goal, no marks
    // at all, odd and large grids, and walls on every border.
    int withS = 0, withG = 0, withoutMarks = 0, oddSized = 0, beyond16 = 0;
    for (const auto& file : micromouseSamples()) {
        SCOPED_TRACE(file.filename().string());
        const TextGrid grid = readTextGrid(readFile(file));
        withS += !grid.startCells.empty();
        withG += !grid.goalCells.empty();
        withoutMarks += grid.startCells.empty() && grid.goalCells.empty();
        oddSized += grid.columns % 2 == 1 || grid.rows % 2 == 1;
        beyond16 += grid.columns > 16;
        for (int x = 0; x < grid.columns; ++x) {
            EXPECT_TRUE(grid.edges.count({'h', x, 0}));
            EXPECT_TRUE(grid.edges.count({'h', x, grid.rows}));
        }
        for (int y = 0; y < grid.rows; ++y) {
            EXPECT_TRUE(grid.edges.count({'v', 0, y}));
            EXPECT_TRUE(grid.edges.count({'v', grid.columns, y}));
        }
    }
    EXPECT_EQ(withS, 4);
    EXPECT_EQ(withG, 4);
    EXPECT_EQ(withoutMarks, 2);
    EXPECT_EQ(oddSized, 2);  // 7 x 5 and 6 x 3
    EXPECT_EQ(beyond16, 1);  // 32 x 32
}

TEST(MicromouseImport, EverySampleHasTheSourceWalls) {
    for (const auto& [name, source, result] : importEverySample()) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(result.ok()) << describe(result);
        EXPECT_FALSE(hasErrors(validateMaze(*result.value)));
        const double cellM = kDefaultImportCellMm / 1000.0;
        const auto edges = unitEdgesOf(*result.value, cellM);
        EXPECT_EQ(edges, source.edges);
        EXPECT_GT(edges.size(), result.value->walls.size());  // merged into longer runs
        // Every wall lies within the grid.
        for (const auto& [kind, x, y] : edges) {
            EXPECT_LE(x, source.columns);
            EXPECT_LE(y, source.rows);
        }
    }
}

TEST(MicromouseImport, EverySampleStartsInItsSCellFacingNorth) {
    for (const auto& [name, source, result] : importEverySample()) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(result.ok()) << describe(result);
        const double cellM = 0.9;
        const auto& start = result.value->start;
        // No S: the micromouse start, the bottom-left cell.
        const auto expectedCell =
            source.startCells.empty() ? std::pair{0, 0} : source.startCells[0];
        EXPECT_EQ(cellOf(start.positionM, cellM), expectedCell);
        EXPECT_NEAR(start.positionM.x(), (expectedCell.first + 0.5) * cellM, 1e-12);
        EXPECT_NEAR(start.positionM.y(), (expectedCell.second + 0.5) * cellM, 1e-12);
        EXPECT_EQ(start.headingDeg, 90.0);
        EXPECT_EQ(source.startCells.empty(), hasWarningContaining(result, "no S cell"));
    }
}

TEST(MicromouseImport, EverySampleHasItsExitOverTheGCells) {
    for (const auto& [name, source, result] : importEverySample()) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(result.ok()) << describe(result);
        const double cellM = 0.9;
        auto goals = source.goalCells;
        if (goals.empty()) {
            // No G: the centre 2 x 2 cells.
            const int cx = source.columns / 2, cy = source.rows / 2;
            goals = {{cx - 1, cy - 1}, {cx, cy - 1}, {cx - 1, cy}, {cx, cy}};
        }
        const ExitRegion& exit = result.value->exit;
        int x0 = 1 << 20, y0 = 1 << 20, x1 = -1, y1 = -1;
        for (const auto& [x, y] : goals) {
            EXPECT_TRUE(exit.contains({(x + 0.5) * cellM, (y + 0.5) * cellM})) << x << ", " << y;
            x0 = std::min(x0, x);
            y0 = std::min(y0, y);
            x1 = std::max(x1, x);
            y1 = std::max(y1, y);
        }
        // Strictly inside the goal cells' rectangle, so it touches none of their walls.
        EXPECT_GT(exit.minM.x(), x0 * cellM);
        EXPECT_GT(exit.minM.y(), y0 * cellM);
        EXPECT_LT(exit.maxM.x(), (x1 + 1) * cellM);
        EXPECT_LT(exit.maxM.y(), (y1 + 1) * cellM);
        EXPECT_NEAR(exit.minM.x(), (x0 + kExitInsetCellFraction) * cellM, 1e-12);
        EXPECT_NEAR(exit.maxM.y(), (y1 + 1 - kExitInsetCellFraction) * cellM, 1e-12);
        EXPECT_EQ(source.goalCells.empty(), hasWarningContaining(result, "no G cell"));
    }
}

TEST(MicromouseImport, TheExitIsReachableWhereTheSourceAllowsIt) {
    // The competition mazes and the odd grid are perfect mazes (every cell reaches every other)
    // from S to G; the 8 x 8 training maze, with no marks, opens into its 16 x 16 field, whose
    // centre cells are the default goal.
    for (const char* name : {"competition-16x16.txt", "half-size-32x32.txt", "odd-7x5.txt",
                             "training-no-marks-16x16.txt"}) {
        SCOPED_TRACE(name);
        const auto result = importMicromouseText(readFile(kMicromouseDir / name));
        ASSERT_TRUE(result.ok()) << describe(result);
        EXPECT_FALSE(hasWarningContaining(result, "cannot be reached")) << describe(result);
    }
    // The 10 x 5 maze is closed in the bottom-left corner of its field and has no G: the default
    // centre goal lies outside it; the 6 x 3 maze walls its G cell in on four sides. Both import,
    // and the validator rightly warns.
    for (const char* name : {"closed-corner-no-marks-16x16.txt", "unreachable-goal-6x3.txt"}) {
        SCOPED_TRACE(name);
        const auto closed = importMicromouseText(readFile(kMicromouseDir / name));
        ASSERT_TRUE(closed.ok()) << describe(closed);
        EXPECT_TRUE(hasWarningContaining(closed, "cannot be reached")) << describe(closed);
    }
}

TEST(MicromouseImport, TheOddGridHasItsMarkedCells) {
    // odd-7x5.txt: S in the middle of the bottom row, one G cell in the top-right corner.
    const auto result = importMicromouseText(readFile(kMicromouseDir / "odd-7x5.txt"), 1000.0);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_EQ(result.value->start.positionM, Vec2(3.5, 0.5));
    EXPECT_NEAR(result.value->exit.minM.x(), 6.05, 1e-12);
    EXPECT_NEAR(result.value->exit.minM.y(), 4.05, 1e-12);
    EXPECT_NEAR(result.value->exit.maxM.x(), 6.95, 1e-12);
    EXPECT_NEAR(result.value->exit.maxM.y(), 4.95, 1e-12);
    Vec2 lo, hi;
    result.value->bounds(lo, hi);
    EXPECT_EQ(hi, Vec2(7.0, 5.0));
    EXPECT_EQ(lo, Vec2(0.0, 0.0));
}

TEST(MicromouseImport, TheCellSizeScalesTheMaze) {
    const std::string text = readFile(kMicromouseDir / "competition-16x16.txt");
    const auto standard = importMicromouseText(text);
    const auto large = importMicromouseText(text, 1200.0);
    ASSERT_TRUE(standard.ok()) << describe(standard);
    ASSERT_TRUE(large.ok()) << describe(large);
    EXPECT_EQ(unitEdgesOf(*large.value, 1.2), unitEdgesOf(*standard.value, 0.9));
    EXPECT_NEAR(large.value->start.positionM.x(), 0.6, 1e-12);
    // Whole cells are exact: 16 cells of 900 mm are 14.4 m as written in a file.
    Vec2 lo, hi;
    standard.value->bounds(lo, hi);
    EXPECT_EQ(hi.x(), 14.4);
    EXPECT_EQ(lo.x(), 0.0);
}

TEST(MicromouseImport, RealMicromouseCellsAreTooSmallForTheAmigoBot) {
    // 180 mm cells: the 330 x 279 mm robot does not fit, and the validator says so.
    const auto result =
        importMicromouseText(readFile(kMicromouseDir / "competition-16x16.txt"), 180.0);
    const auto issue = firstError(result);
    EXPECT_EQ(issue.place, "/start/position");
}

// ---- Micromouse text: layouts ------------------------------------------------------------------

TEST(MicromouseImport, ReadsWiderCellsCrlfAndMissingTrailingSpaces) {
    // 4-character gaps, Windows line ends, the trailing spaces of the cell rows cut.
    const std::string text =
        "o----o----o\r\n"
        "|       G |\r\n"
        "o    o    o\r\n"
        "| S  |\r\n"
        "o----o----o\r\n";
    const auto result = importMicromouseText(text, 1000.0);
    ASSERT_TRUE(result.ok()) << describe(result);
    const Maze& maze = *result.value;
    const std::set<UnitEdge> expected{{'h', 0, 0}, {'h', 1, 0}, {'h', 0, 2}, {'h', 1, 2},
                                      {'v', 0, 0}, {'v', 0, 1}, {'v', 1, 0}, {'v', 2, 1}};
    EXPECT_EQ(unitEdgesOf(maze, 1.0), expected);
    EXPECT_EQ(maze.walls.size(), 5u);  // two 2-cell runs, the west wall, two single walls
    EXPECT_EQ(maze.start.positionM, Vec2(0.5, 0.5));
    EXPECT_TRUE(maze.exit.contains({1.5, 1.5}));
    EXPECT_FALSE(maze.exit.contains({0.5, 1.5}));
}

TEST(MicromouseImport, TheGCellsBoundingRectangleIsTheExit) {
    const std::string text =
        "o---o---o---o\n"
        "| G         |\n"
        "o   o   o   o\n"
        "|         G |\n"
        "o   o   o   o\n"
        "| S         |\n"
        "o---o---o---o\n";
    const auto result = importMicromouseText(text, 1000.0);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_NEAR(result.value->exit.minM.x(), 0.05, 1e-12);
    EXPECT_NEAR(result.value->exit.minM.y(), 1.05, 1e-12);
    EXPECT_NEAR(result.value->exit.maxM.x(), 2.95, 1e-12);
    EXPECT_NEAR(result.value->exit.maxM.y(), 2.95, 1e-12);
    EXPECT_TRUE(hasWarningContaining(result, "do not fill a rectangle"));
}

TEST(MicromouseImport, AnOddGridWithoutMarksUsesTheCentreCell) {
    const std::string text =
        "o---o---o---o\n"
        "|           |\n"
        "o   o   o   o\n"
        "|           |\n"
        "o   o   o   o\n"
        "|           |\n"
        "o---o---o---o\n";
    const auto result = importMicromouseText(text, 1000.0);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_NEAR(result.value->exit.minM.x(), 1.05, 1e-12);
    EXPECT_NEAR(result.value->exit.maxM.y(), 1.95, 1e-12);
    EXPECT_EQ(result.value->start.positionM, Vec2(0.5, 0.5));
}

// ---- Micromouse text: hostile input -------------------------------------------------------------

TEST(MicromouseImport, BadTextGivesLocatedErrors) {
    // 33 lines of 65 characters and a newline: half of it ends on line 17 (a row of posts) after
    // its 33rd character, a post; the next post, at column 37, is missing.
    const std::string sample = readFile(kMicromouseDir / "competition-16x16.txt");
    ASSERT_EQ(sample.size(), 33u * 66u);
    const BadText cases[] = {
        {"empty", "", "line 1, column 1", "empty"},
        {"blank", "\n   \n\n", "line 1, column 1", "empty"},
        {"one post", "o\n", "line 1, column 2", "post"},
        {"no posts", "hello\n", "line 1, column 1", "posts"},
        {"posts only", "o---o\n", "line 2, column 1", "rows of cells"},
        {"no closing row", "o---o\n|   |\n", "line 3, column 1", "closing row"},
        {"junk in a cell", "o---o\n| x |\no---o\n", "line 2, column 3", "'x'"},
        {"tab", "o---o\n|\t  |\no---o\n", "line 2, column 2", "tab"},
        {"half a wall", "o---o\n|   |\no-- o\n", "line 3, column 4", "whole gap"},
        {"missing post", "o---o\n|   |\no--- \n", "line 3, column 5", "post"},
        {"bad vertical wall", "o---o\n-   |\no---o\n", "line 2, column 1", "'|'"},
        {"beyond the edge", "o---o\n|   |  x\no---o\n", "line 2, column 8", "right edge"},
        {"two starts", "o---o---o\n| S   S |\no---o---o\n", "line 2, column 7", "second S"},
        {"adjacent posts", "oo---o\n|    |\noo---o\n", "line 1, column 2", "no room"},
        {"binary", std::string("o---o\n|\x01  |\no---o\n"), "line 2, column 2", "0x01"},
        {"truncated sample", sample.substr(0, sample.size() / 2), "line 17, column 37", "post"},
        {"cell size", "o---o\n|   |\no---o\n", "", "cell size"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const double cellMm = std::string(c.name) == "cell size" ? 0.0 : 900.0;
        const auto issue = firstError(importMicromouseText(c.text, cellMm));
        EXPECT_EQ(issue.place, c.place) << issue.message;
        EXPECT_TRUE(mentions(issue, c.mentions)) << issue.message;
    }
}

TEST(MicromouseImport, HugeAndJunkInputGivesErrorsNotCrashes) {
    // Too large a file.
    EXPECT_TRUE(mentions(firstError(importMicromouseText(std::string(kMaxMazeFileBytes + 1, 'o'))),
                         "larger"));
    // Millions of blank lines, or of rows.
    EXPECT_TRUE(mentions(firstError(importMicromouseText(std::string(5'000'000, '\n'))), "empty"));
    std::string manyRows = "o---o\n";
    while (manyRows.size() < kMaxMazeFileBytes - 12)
        manyRows += "|   |\no---o\n";
    const auto manyRowsError = firstError(importMicromouseText(manyRows));
    EXPECT_EQ(manyRowsError.place, "line 514, column 1");
    EXPECT_TRUE(mentions(manyRowsError, "rows"));
    // Too many columns and rows.
    std::string wide;
    for (int i = 0; i < 300; ++i)
        wide += "o---";
    wide += "o\n";
    EXPECT_TRUE(mentions(firstError(importMicromouseText(wide)), "columns"));
    std::string tall = "o---o\n";
    for (int i = 0; i < 300; ++i)
        tall += "|   |\no---o\n";
    EXPECT_TRUE(mentions(firstError(importMicromouseText(tall)), "rows"));
    // Beyond the coordinate limit of a maze file: 256 cells of 10 m.
    std::string postRow;
    for (int i = 0; i < 256; ++i)
        postRow += "o---";
    postRow += "o\n";
    const std::string big = postRow + "|\n" + postRow;
    EXPECT_TRUE(mentions(firstError(importMicromouseText(big, 10000.0)), "across"));
    // Random bytes, some starting like a maze: errors, capped in number.
    Rng rng(99);
    for (int round = 0; round < 50; ++round) {
        std::string junk = round % 2 ? "o---o---o\n" : "";
        const auto length = 1 + rng.uniformIndex(4000);
        for (std::uint64_t i = 0; i < length; ++i)
            junk += static_cast<char>(rng.uniformIndex(256));
        const auto result = importMicromouseText(junk);
        EXPECT_FALSE(result.ok());
        EXPECT_LE(result.issues.size(), 30u);
    }
}

}  // namespace
}  // namespace qnav
