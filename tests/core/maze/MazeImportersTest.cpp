// The importers of micromouse text, .maz and ARIA .map mazes: the real samples convert to mazes
// with exactly the source's walls (compared edge by edge with an independent reading of the text),
// the start in the S cell and the exit over the G cells; hostile input gives located errors.
#include "core/maze/MazeImporters.h"

#include "core/common/Rng.h"
#include "core/maze/MazeValidator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

namespace qnav {
namespace {

namespace fs = std::filesystem;

const fs::path kMicromouseDir = fs::path(QNAV_SHARED_DATA_DIR) / "micromouse";

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> micromouseSamples() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(kMicromouseDir))
        if (entry.path().extension() == ".txt")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

/// Every issue as "error|warning PLACE: message", for failure messages.
std::string describe(const MazeLoadResult& result) {
    std::string out;
    for (const auto& issue : result.issues)
        out += (issue.severity == MazeIssue::Severity::Error ? "error " : "warning ") +
               issue.place + ": " + issue.message + "\n";
    return out;
}

MazeIssue firstError(const MazeLoadResult& result) {
    EXPECT_FALSE(result.ok()) << describe(result);
    for (const auto& issue : result.issues)
        if (issue.severity == MazeIssue::Severity::Error)
            return issue;
    ADD_FAILURE() << "no error reported";
    return {};
}

bool mentions(const MazeIssue& issue, const std::string& word) {
    return issue.message.find(word) != std::string::npos;
}

bool hasWarningContaining(const MazeLoadResult& result, const std::string& word) {
    return std::any_of(result.issues.begin(), result.issues.end(), [&](const MazeIssue& issue) {
        return issue.severity == MazeIssue::Severity::Warning && mentions(issue, word);
    });
}

/// One unit edge of a cell grid: horizontal from grid corner (x, y) to (x + 1, y), or vertical
/// from (x, y) to (x, y + 1); y counts from the south edge.
using UnitEdge = std::tuple<char, int, int>;

/// What the test reads from a micromouse text grid, independently of the importer.
struct TextGrid {
    int columns = 0;
    int rows = 0;
    std::set<UnitEdge> edges;
    std::vector<std::pair<int, int>> startCells;
    std::vector<std::pair<int, int>> goalCells;
};

TextGrid readTextGrid(const std::string& text) {
    std::vector<std::string> lines;
    std::string line;
    for (char c : text) {
        if (c == '\n') {
            lines.push_back(line);
            line.clear();
        } else if (c != '\r') {
            line += c;
        }
    }
    if (!line.empty())
        lines.push_back(line);
    while (!lines.empty() && lines.back().find_first_not_of(' ') == std::string::npos)
        lines.pop_back();
    std::vector<std::size_t> posts;
    for (std::size_t i = 0; i < lines[0].size(); ++i)
        if (lines[0][i] == 'o')
            posts.push_back(i);
    TextGrid grid;
    grid.columns = static_cast<int>(posts.size()) - 1;
    grid.rows = static_cast<int>(lines.size() - 1) / 2;
    auto at = [&](std::size_t row, std::size_t column) {
        return column < lines[row].size() ? lines[row][column] : ' ';
    };
    for (std::size_t row = 0; row < lines.size(); ++row) {
        const int fromTop = static_cast<int>(row / 2);
        for (int x = 0; x <= grid.columns; ++x) {
            if (row % 2 == 0 && x < grid.columns && at(row, posts[x] + 1) == '-')
                grid.edges.insert({'h', x, grid.rows - fromTop});
            if (row % 2 == 1 && at(row, posts[x]) == '|')
                grid.edges.insert({'v', x, grid.rows - 1 - fromTop});
            if (row % 2 == 1 && x < grid.columns) {
                for (std::size_t i = posts[x] + 1; i < posts[x + 1]; ++i) {
                    if (at(row, i) == 'S')
                        grid.startCells.push_back({x, grid.rows - 1 - fromTop});
                    if (at(row, i) == 'G')
                        grid.goalCells.push_back({x, grid.rows - 1 - fromTop});
                }
            }
        }
    }
    return grid;
}

/// The unit edges covered by the maze's walls, which must all lie on the grid of `cellM`; fails
/// the test when two walls cover the same edge or when two collinear walls touch end to end
/// (they should have been merged into one).
std::set<UnitEdge> unitEdgesOf(const Maze& maze, double cellM) {
    std::set<UnitEdge> edges;
    auto onGrid = [&](double metres) {
        const double cells = metres / cellM;
        EXPECT_NEAR(cells, std::round(cells), 1e-9) << metres;
        return static_cast<int>(std::lround(cells));
    };
    std::set<std::tuple<char, int, int>> runEnds;  // (orientation, line, position) of each end
    for (const auto& wall : maze.walls) {
        const int x0 = onGrid(wall.fromM.x()), y0 = onGrid(wall.fromM.y());
        const int x1 = onGrid(wall.toM.x()), y1 = onGrid(wall.toM.y());
        EXPECT_TRUE(x0 == x1 || y0 == y1) << "diagonal wall";
        const char kind = y0 == y1 ? 'h' : 'v';
        const int line = kind == 'h' ? y0 : x0;
        const int lo = kind == 'h' ? std::min(x0, x1) : std::min(y0, y1);
        const int hi = kind == 'h' ? std::max(x0, x1) : std::max(y0, y1);
        EXPECT_LT(lo, hi);
        for (int i = lo; i < hi; ++i) {
            const UnitEdge edge = kind == 'h' ? UnitEdge{'h', i, line} : UnitEdge{'v', line, i};
            EXPECT_TRUE(edges.insert(edge).second) << "two walls cover one edge";
        }
        for (int end : {lo, hi})
            EXPECT_TRUE(runEnds.insert({kind, line, end}).second)
                << "collinear walls meet end to end at " << kind << " line " << line << ", " << end
                << ": not merged";
    }
    return edges;
}

std::pair<int, int> cellOf(const Vec2& pointM, double cellM) {
    return {static_cast<int>(std::floor(pointM.x() / cellM)),
            static_cast<int>(std::floor(pointM.y() / cellM))};
}

// ---- Micromouse text: the real samples --------------------------------------------------------

TEST(MicromouseImport, TheSamplesAreThere) {
    ASSERT_EQ(micromouseSamples().size(), 4u) << kMicromouseDir;
}

TEST(MicromouseImport, EverySampleHasTheSourceWalls) {
    for (const auto& file : micromouseSamples()) {
        SCOPED_TRACE(file.filename().string());
        const std::string text = readFile(file);
        const TextGrid source = readTextGrid(text);
        const auto result = importMicromouseText(text);
        ASSERT_TRUE(result.ok()) << describe(result);
        EXPECT_FALSE(hasErrors(validateMaze(*result.maze)));
        const double cellM = kDefaultImportCellMm / 1000.0;
        const auto edges = unitEdgesOf(*result.maze, cellM);
        EXPECT_EQ(edges, source.edges);
        EXPECT_GT(edges.size(), result.maze->walls.size());  // merged into longer runs
        // Every wall lies within the grid.
        for (const auto& [kind, x, y] : edges) {
            EXPECT_LE(x, source.columns);
            EXPECT_LE(y, source.rows);
        }
    }
}

TEST(MicromouseImport, EverySampleStartsInItsSCellFacingNorth) {
    for (const auto& file : micromouseSamples()) {
        SCOPED_TRACE(file.filename().string());
        const std::string text = readFile(file);
        const TextGrid source = readTextGrid(text);
        const auto result = importMicromouseText(text);
        ASSERT_TRUE(result.ok()) << describe(result);
        const double cellM = 0.9;
        const auto& start = result.maze->start;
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
    for (const auto& file : micromouseSamples()) {
        SCOPED_TRACE(file.filename().string());
        const std::string text = readFile(file);
        const TextGrid source = readTextGrid(text);
        const auto result = importMicromouseText(text);
        ASSERT_TRUE(result.ok()) << describe(result);
        const double cellM = 0.9;
        auto goals = source.goalCells;
        if (goals.empty()) {
            // No G: the centre 2 x 2 cells.
            const int cx = source.columns / 2, cy = source.rows / 2;
            goals = {{cx - 1, cy - 1}, {cx, cy - 1}, {cx - 1, cy}, {cx, cy}};
        }
        const ExitRegion& exit = result.maze->exit;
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
    // The competition mazes lead from S to G; the 8 x 8 training maze, with no G, encloses the
    // centre cells of its 16 x 16 field.
    for (const char* name :
         {"alljapan-001-1980.txt", "japan2008hef.txt", "training-8x8-test1.txt"}) {
        SCOPED_TRACE(name);
        const auto result = importMicromouseText(readFile(kMicromouseDir / name));
        ASSERT_TRUE(result.ok()) << describe(result);
        EXPECT_FALSE(hasWarningContaining(result, "cannot be reached")) << describe(result);
    }
    // The 10 x 5 training maze is closed in the bottom-left corner of its field and has no G: the
    // default centre goal lies outside it, and the validator rightly warns.
    const auto closed = importMicromouseText(readFile(kMicromouseDir / "maze-train-10x5-a.txt"));
    ASSERT_TRUE(closed.ok()) << describe(closed);
    EXPECT_TRUE(hasWarningContaining(closed, "cannot be reached")) << describe(closed);
}

TEST(MicromouseImport, TheCellSizeScalesTheMaze) {
    const std::string text = readFile(kMicromouseDir / "alljapan-001-1980.txt");
    const auto standard = importMicromouseText(text);
    const auto large = importMicromouseText(text, 1200.0);
    ASSERT_TRUE(standard.ok()) << describe(standard);
    ASSERT_TRUE(large.ok()) << describe(large);
    EXPECT_EQ(unitEdgesOf(*large.maze, 1.2), unitEdgesOf(*standard.maze, 0.9));
    EXPECT_NEAR(large.maze->start.positionM.x(), 0.6, 1e-12);
    // Whole cells are exact: 16 cells of 900 mm are 14.4 m as written in a file.
    Vec2 lo, hi;
    standard.maze->bounds(lo, hi);
    EXPECT_EQ(hi.x(), 14.4);
    EXPECT_EQ(lo.x(), 0.0);
}

TEST(MicromouseImport, RealMicromouseCellsAreTooSmallForTheAmigoBot) {
    // 180 mm cells: the 330 x 279 mm robot does not fit, and the validator says so.
    const auto result =
        importMicromouseText(readFile(kMicromouseDir / "alljapan-001-1980.txt"), 180.0);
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
    const Maze& maze = *result.maze;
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
    EXPECT_NEAR(result.maze->exit.minM.x(), 0.05, 1e-12);
    EXPECT_NEAR(result.maze->exit.minM.y(), 1.05, 1e-12);
    EXPECT_NEAR(result.maze->exit.maxM.x(), 2.95, 1e-12);
    EXPECT_NEAR(result.maze->exit.maxM.y(), 2.95, 1e-12);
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
    EXPECT_NEAR(result.maze->exit.minM.x(), 1.05, 1e-12);
    EXPECT_NEAR(result.maze->exit.maxM.y(), 1.95, 1e-12);
    EXPECT_EQ(result.maze->start.positionM, Vec2(0.5, 0.5));
}

// ---- Micromouse text: hostile input -------------------------------------------------------------

struct BadText {
    const char* name;
    std::string text;
    std::string place;  ///< exact place of the first error, or "" for a whole-file error
    std::string mentions;
};

TEST(MicromouseImport, BadTextGivesLocatedErrors) {
    const std::string sample = readFile(kMicromouseDir / "alljapan-001-1980.txt");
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

// ---- .maz ---------------------------------------------------------------------------------------

constexpr unsigned char kN = 1, kE = 2, kS = 4, kW = 8;

/// A .maz buffer with both sides of every wall set: `walls` holds unit edges as UnitEdge.
std::string mazBytes(const std::set<UnitEdge>& walls) {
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
std::set<UnitEdge> knownMazLayout() {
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

TEST(MazImport, AKnownLayoutHasItsWalls) {
    const auto result = importMazBytes(mazBytes(knownMazLayout()));
    ASSERT_TRUE(result.ok()) << describe(result);
    const Maze& maze = *result.maze;
    EXPECT_EQ(unitEdgesOf(maze, 0.9), knownMazLayout());
    // Four sides, the corridor wall, the centre wall: merged runs.
    EXPECT_EQ(maze.walls.size(), 6u);
    EXPECT_TRUE(std::find(maze.walls.begin(), maze.walls.end(), Wall{{0.9, 0.0}, {0.9, 13.5}}) !=
                maze.walls.end());
    EXPECT_EQ(maze.start.positionM, Vec2(0.45, 0.45));
    EXPECT_EQ(maze.start.headingDeg, 90.0);
    for (const Vec2& centre : {Vec2{7.5, 7.5}, Vec2{8.5, 7.5}, Vec2{7.5, 8.5}, Vec2{8.5, 8.5}})
        EXPECT_TRUE(maze.exit.contains(centre * 0.9)) << centre.transpose();
    EXPECT_FALSE(maze.exit.contains(Vec2{6.5, 7.5} * 0.9));
    EXPECT_FALSE(hasWarningContaining(result, "cannot be reached"));
    EXPECT_FALSE(hasWarningContaining(result, "lacks"));
}

TEST(MazImport, BytesAreColumnMajorFromTheStartCell) {
    // Byte 16 is cell (1, 0) (x * 16 + y), not (0, 1): its west wall is the line x = 1 between
    // y = 0 and y = 1.
    std::string bytes(kMazFileBytes, '\0');
    bytes[16] = static_cast<char>(kW);
    bytes[0] = static_cast<char>(kE);
    // And bit 0 is north: cell (5, 3) byte 83 with a north wall, cell (5, 4) with a south one.
    bytes[5 * 16 + 3] = static_cast<char>(kN);
    bytes[5 * 16 + 4] = static_cast<char>(kS);
    const auto result = importMazBytes(bytes, 1000.0);
    ASSERT_TRUE(result.ok()) << describe(result);
    const std::set<UnitEdge> expected{{'v', 1, 0}, {'h', 5, 4}};
    EXPECT_EQ(unitEdgesOf(*result.maze, 1.0), expected);
}

TEST(MazImport, AOneSidedWallIsKeptWithAWarningNamingItsByte) {
    std::string bytes(kMazFileBytes, '\0');
    bytes[2 * 16 + 5] = static_cast<char>(kE);  // cell (2, 5); cell (3, 5) lacks its west wall
    const auto result = importMazBytes(bytes);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_EQ(unitEdgesOf(*result.maze, 0.9), (std::set<UnitEdge>{{'v', 3, 5}}));
    const auto warning = std::find_if(result.issues.begin(), result.issues.end(),
                                      [](const MazeIssue& i) { return mentions(i, "lacks"); });
    ASSERT_NE(warning, result.issues.end()) << describe(result);
    EXPECT_EQ(warning->place, "byte offset 37");
    EXPECT_TRUE(mentions(*warning, "byte offset 53"));
}

TEST(MazImport, BadSizesGiveByteOffsets) {
    EXPECT_EQ(firstError(importMazBytes("")).place, "byte offset 0");
    EXPECT_EQ(firstError(importMazBytes(std::string(255, '\x0F'))).place, "byte offset 255");
    const auto tooLong = firstError(importMazBytes(std::string(257, '\0')));
    EXPECT_EQ(tooLong.place, "byte offset 256");
    EXPECT_TRUE(mentions(tooLong, "257 bytes")) << tooLong.message;
    EXPECT_TRUE(
        mentions(firstError(importMazBytes(std::string(kMazFileBytes, '\0'), -5.0)), "cell size"));
    EXPECT_TRUE(mentions(firstError(importMazBytes(std::string(kMazFileBytes, '\0'),
                                                   std::numeric_limits<double>::quiet_NaN())),
                         "cell size"));
}

TEST(MazImport, RandomBytesNeverCrash) {
    Rng rng(7);
    for (int round = 0; round < 40; ++round) {
        std::string bytes(kMazFileBytes, '\0');
        for (char& b : bytes)
            b = static_cast<char>(rng.uniformIndex(256));
        const auto result = importMazBytes(bytes);
        // Any 256 bytes are walls; the robot always fits in the centre of a 900 mm cell.
        EXPECT_TRUE(result.ok()) << describe(result);
        EXPECT_TRUE(hasWarningContaining(result, "bits 4-7"));
    }
}

// ---- ARIA .map ----------------------------------------------------------------------------------

const std::string kAriaMap =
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

TEST(AriaImport, ReadsLinesStartAndGoal) {
    const auto result = importAriaMap(kAriaMap);
    ASSERT_TRUE(result.ok()) << describe(result);
    const Maze& maze = *result.maze;
    const std::vector<Wall> expected{{{-2.0, -2.0}, {6.0, -2.0}},
                                     {{6.0, -2.0}, {6.0, 4.0}},
                                     {{6.0, 4.0}, {-2.0, 4.0}},
                                     {{-2.0, 4.0}, {-2.0, -2.0}}};
    EXPECT_EQ(maze.walls, expected);
    EXPECT_EQ(maze.start.positionM, Vec2(0.0, 0.0));
    EXPECT_EQ(maze.start.headingDeg, 90.0);
    EXPECT_NEAR(maze.exit.minM.x(), 4.6, 1e-12);
    EXPECT_NEAR(maze.exit.maxM.x(), 5.4, 1e-12);
    EXPECT_NEAR(maze.exit.minM.y(), 2.6, 1e-12);
    EXPECT_NEAR(maze.exit.maxM.y(), 3.4, 1e-12);
    EXPECT_TRUE(result.issues.empty()) << describe(result);
}

TEST(AriaImport, TheScaleMultipliesTheMap) {
    const auto result = importAriaMap(kAriaMap, 0.5);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_EQ(result.maze->walls[0], (Wall{{-1.0, -1.0}, {3.0, -1.0}}));
    // The goal moves with the map; the exit square keeps its size.
    EXPECT_NEAR(result.maze->exit.minM.x(), 2.5 - kAriaGoalSquareM / 2, 1e-12);
    EXPECT_NEAR(result.maze->exit.maxM.x(), 2.5 + kAriaGoalSquareM / 2, 1e-12);
}

TEST(AriaImport, WithoutRobotHomeTheStartIsTheOriginHeadingEast) {
    std::string text = kAriaMap;
    text.erase(text.find("Cairn: RobotHome"), text.find("Cairn: Goal") - text.find("Cairn: Robot"));
    const auto result = importAriaMap(text);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_EQ(result.maze->start, (StartPose{{0.0, 0.0}, 0.0}));
    EXPECT_TRUE(hasWarningContaining(result, "RobotHome"));
}

TEST(AriaImport, AcceptsAPlainGoalAndLinesWithoutHeaderCounts) {
    const std::string text =
        "2D-Map\r\n"
        "Cairn: Goal 2500 0 0 \"\" ICON \"g\"\r\n"
        "LINES\r\n"
        "-1000 -1000 3000 -1000\r\n"
        "-1000 1000 3000 1000\r\n"
        "1500 0 1500 0\r\n";
    const auto result = importAriaMap(text);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_EQ(result.maze->walls.size(), 2u);  // the zero-length line skipped
    const auto zero = std::find_if(result.issues.begin(), result.issues.end(),
                                   [](const MazeIssue& i) { return mentions(i, "zero length"); });
    ASSERT_NE(zero, result.issues.end());
    EXPECT_EQ(zero->place, "line 6, column 1");
    EXPECT_TRUE(result.maze->exit.contains({2.5, 0.0}));
}

TEST(AriaImport, ANumLinesMismatchIsAWarning) {
    std::string text = kAriaMap;
    text.replace(text.find("NumLines: 4"), 11, "NumLines: 5");
    const auto result = importAriaMap(text);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_TRUE(hasWarningContaining(result, "NumLines says 5"));
}

TEST(AriaImport, BadMapsGiveLocatedErrors) {
    auto edited = [](const std::string& from, const std::string& to) {
        std::string text = kAriaMap;
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    const BadText cases[] = {
        {"empty", "", "line 1, column 1", "empty"},
        {"no goal", edited("Cairn: GoalWithHeading", "Cairn: Dock"), "", "no goal"},
        {"no lines", "2D-Map\nCairn: Goal 0 0 0\nDATA\n1 2\n", "", "LINES"},
        {"bad number", edited("6000 -2000 6000 4000", "6000 -2000 6x00 4000"), "line 14, column 12",
         "6x00"},
        {"three numbers", edited("6000 -2000 6000 4000", "6000 -2000 6000"), "line 14, column 16",
         "4 numbers"},
        {"five numbers", edited("6000 -2000 6000 4000", "6000 -2000 6000 4000 7"),
         "line 14, column 22", "4 numbers"},
        {"overflow", edited("6000 -2000 6000 4000", "6000 -2000 1e400 4000"), "line 14, column 12",
         "1e400"},
        {"too far", edited("6000 -2000 6000 4000", "6000 -2000 2000000 4000"), "line 14, column 12",
         "beyond"},
        {"nan goal", edited("GoalWithHeading 5000", "GoalWithHeading nan"), "line 10, column 24",
         "nan"},
        {"bad NumLines", edited("NumLines: 4", "NumLines: four"), "line 7, column 11", "four"},
        {"nul", edited("LINES", std::string("LI\0ES", 5)), "line 12, column 3", "NUL"},
        {"start in a wall", edited("RobotHome 0 0", "RobotHome -2000 0"), "/start/position",
         "overlaps"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const auto issue = firstError(importAriaMap(c.text));
        EXPECT_EQ(issue.place, c.place) << issue.message;
        EXPECT_TRUE(mentions(issue, c.mentions)) << issue.message;
    }
    EXPECT_TRUE(mentions(firstError(importAriaMap(kAriaMap, 0.0)), "scale"));
    EXPECT_TRUE(
        mentions(firstError(importAriaMap(std::string(kMaxMazeFileBytes + 1, ' '))), "larger"));
}

TEST(AriaImport, JunkNeverCrashes) {
    Rng rng(11);
    for (int round = 0; round < 50; ++round) {
        std::string junk = round % 2 ? "2D-Map\nLINES\n" : "";
        const auto length = 1 + rng.uniformIndex(4000);
        for (std::uint64_t i = 0; i < length; ++i) {
            // Mostly digits, signs and spaces so that some lines parse as numbers.
            const char* const alphabet = "0123456789 -.e\n\t";
            junk += round % 3 ? alphabet[rng.uniformIndex(16)]
                              : static_cast<char>(1 + rng.uniformIndex(255));
        }
        const auto result = importAriaMap(junk);
        EXPECT_FALSE(result.ok());  // no goal, at least
        EXPECT_LE(result.issues.size(), 40u);
    }
}

// ---- Files
// ----------------------------------------------------------------------------------------

class MazeImportFile : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("qnav-import-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path write(const std::string& name, const std::string& bytes) {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    }
    fs::path dir_;
};

TEST_F(MazeImportFile, TheFormatFollowsTheExtension) {
    EXPECT_EQ(mazeFileFormatFromExtension("a/b.TXT"), MazeFileFormat::MicromouseText);
    EXPECT_EQ(mazeFileFormatFromExtension("b.maz"), MazeFileFormat::MazBinary);
    EXPECT_EQ(mazeFileFormatFromExtension("b.map"), MazeFileFormat::AriaMap);
    EXPECT_EQ(mazeFileFormatFromExtension("b.json"), MazeFileFormat::QnavJson);
    EXPECT_EQ(mazeFileFormatFromExtension("b.dat"), std::nullopt);
    for (auto format : {MazeFileFormat::QnavJson, MazeFileFormat::MicromouseText,
                        MazeFileFormat::MazBinary, MazeFileFormat::AriaMap})
        EXPECT_EQ(mazeFileFormatFromName(mazeFileFormatName(format)), format);
    EXPECT_EQ(mazeFileFormatFromName("qnav"), MazeFileFormat::QnavJson);
    EXPECT_EQ(mazeFileFormatFromName("png"), std::nullopt);
}

TEST_F(MazeImportFile, ImportsEachFormatNamedAfterTheFile) {
    const fs::path sample = kMicromouseDir / "alljapan-001-1980.txt";
    const auto micromouse = importMazeFile(sample, {});
    ASSERT_TRUE(micromouse.ok()) << describe(micromouse);
    EXPECT_EQ(micromouse.maze->name, "alljapan-001-1980");
    EXPECT_EQ(micromouse.maze->extraKeys.at("description"),
              "Imported from alljapan-001-1980.txt: micromouse text maze, 16 x 16 cells of 900 mm");

    const auto maz = importMazeFile(write("known.maz", mazBytes(knownMazLayout())), {});
    ASSERT_TRUE(maz.ok()) << describe(maz);
    EXPECT_EQ(maz.maze->walls.size(), 6u);

    const auto aria = importMazeFile(write("room.map", kAriaMap), {std::nullopt, 900.0, 0.5});
    ASSERT_TRUE(aria.ok()) << describe(aria);
    EXPECT_EQ(aria.maze->walls[0], (Wall{{-1.0, -1.0}, {3.0, -1.0}}));

    // A named format overrides the extension.
    const fs::path odd = write("maze.dat", readFile(sample));
    EXPECT_FALSE(importMazeFile(odd, {}).ok());
    const auto named = importMazeFile(odd, {MazeFileFormat::MicromouseText, 1000.0, 1.0});
    ASSERT_TRUE(named.ok()) << describe(named);
    EXPECT_EQ(named.maze->start.positionM, Vec2(0.5, 0.5));

    // A QNav file is loaded as it is, and the saved import loads back equal.
    const fs::path saved = dir_ / "saved.json";
    saveMazeFile(*micromouse.maze, saved);
    const auto reloaded = importMazeFile(saved, {});
    ASSERT_TRUE(reloaded.ok()) << describe(reloaded);
    EXPECT_EQ(*reloaded.maze, *micromouse.maze);
}

TEST_F(MazeImportFile, UnreadableFilesGiveErrors) {
    EXPECT_TRUE(mentions(firstError(importMazeFile(dir_ / "missing.txt", {})), "no such file"));
    EXPECT_TRUE(
        mentions(firstError(importMazeFile(dir_, {MazeFileFormat::MazBinary})), "directory"));
    EXPECT_TRUE(mentions(firstError(importMazeFile(write("x.png", "abc"), {})), "extension"));
    const fs::path huge = dir_ / "huge.txt";
    fs::resize_file(write("huge.txt", ""), kMaxMazeFileBytes + 100);
    EXPECT_TRUE(mentions(firstError(importMazeFile(huge, {})), "larger"));
}

}  // namespace
}  // namespace qnav
