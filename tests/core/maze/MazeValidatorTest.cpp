// Semantic checks on a maze value: errors make it unusable, an unreachable exit is a warning.
#include "core/maze/MazeValidator.h"

#include "core/maze/MazeGenerators.h"
#include "core/maze/MazeJson.h"
#include "core/maze/NarrowPassages.h"
#include "core/maze/ReachabilityGrid.h"
#include "core/params/SimulationParams.h"
#include "core/robot/AmigoBot.h"

#include <gtest/gtest.h>

#include <numbers>

namespace qnav {
namespace {

/// A closed 4 x 4 m room around the origin with an exit region inside it.
Maze closedRoom() {
    Maze maze;
    maze.name = "room";
    maze.walls = {{{-2, -2}, {2, -2}}, {{2, -2}, {2, 2}}, {{2, 2}, {-2, 2}}, {{-2, 2}, {-2, -2}}};
    maze.start = {{0.0, 0.0}, 90.0};
    maze.exit = {{1.0, 1.0}, {1.8, 1.8}};
    return maze;
}

/// The room split by a wall at x = 0.8 with a gap of `gapM` in it; the exit lies beyond it.
Maze roomWithGap(double gapM) {
    Maze maze = closedRoom();
    maze.walls.push_back({{0.8, -2.0}, {0.8, -gapM / 2}});
    maze.walls.push_back({{0.8, gapM / 2}, {0.8, 2.0}});
    return maze;
}

int count(const Issues& issues, Issue::Severity severity) {
    int n = 0;
    for (const auto& issue : issues)
        n += issue.severity == severity ? 1 : 0;
    return n;
}

TEST(MazeValidator, AValidMazeHasNoIssues) {
    const auto issues = validateMaze(closedRoom());
    EXPECT_TRUE(issues.empty());
    EXPECT_TRUE(ReachabilityGrid(closedRoom(), amigo::kWidthM / 2).exitReachable());
}

TEST(MazeValidator, UnreachableExitIsAWarningNotAnError) {
    Maze maze = closedRoom();
    maze.exit = {{3.0, 3.0}, {4.0, 4.0}};  // outside the closed room
    const auto issues = validateMaze(maze);
    EXPECT_FALSE(hasErrors(issues));
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].severity, Issue::Severity::Warning);
    EXPECT_EQ(issues[0].place, "/exit");
    EXPECT_NE(issues[0].message.find("cannot be reached"), std::string::npos);
    // The loader still returns the maze, with the warning.
    const auto loaded = parseMazeJson(mazeToJson(maze));
    ASSERT_TRUE(loaded.ok());
    ASSERT_EQ(loaded.issues.size(), 1u);
    EXPECT_EQ(loaded.issues[0].severity, Issue::Severity::Warning);
}

TEST(MazeValidator, AGapNarrowerThanTheRobotBlocksTheWay) {
    // The body is 279 mm wide: a 200 mm gap stops it (and is no passage to warn about), a 700 mm
    // gap does not (and is wide enough not to trigger the protection either).
    const auto narrow = validateMaze(roomWithGap(0.2));
    EXPECT_FALSE(hasErrors(narrow));
    EXPECT_EQ(count(narrow, Issue::Severity::Warning), 1);
    EXPECT_EQ(narrow.at(0).place, "/exit");
    EXPECT_FALSE(ReachabilityGrid(roomWithGap(0.2), amigo::kWidthM / 2).exitReachable());
    EXPECT_TRUE(validateMaze(roomWithGap(0.7)).empty());
    EXPECT_TRUE(ReachabilityGrid(roomWithGap(0.7), amigo::kWidthM / 2).exitReachable());
}

TEST(MazeValidator, BoxesAndConesBlockTheWayToo) {
    Maze boxed = roomWithGap(0.7);
    boxed.boxes.push_back({{0.8, 0.0}, {0.2, 0.8}, 0.0});
    EXPECT_EQ(count(validateMaze(boxed), Issue::Severity::Warning), 1);
    Maze coned = roomWithGap(0.7);
    coned.cones.push_back({{0.8, 0.0}, 0.25});
    EXPECT_EQ(count(validateMaze(coned), Issue::Severity::Warning), 1);
}

TEST(MazeValidator, StartOverlappingAnObstacleIsAnError) {
    Maze wall = closedRoom();
    wall.walls.push_back({{-1.0, 0.1}, {1.0, 0.1}});  // crosses the body ahead of the centre
    auto issues = validateMaze(wall);
    ASSERT_TRUE(hasErrors(issues));
    EXPECT_EQ(issues[0].place, "/start/position");
    EXPECT_NE(issues[0].message.find("/walls/4"), std::string::npos);

    Maze box = closedRoom();
    box.boxes.push_back({{0.0, 0.0}, {1.0, 1.0}, 0.0});  // the whole robot inside the box
    issues = validateMaze(box);
    ASSERT_TRUE(hasErrors(issues));
    EXPECT_NE(issues[0].message.find("/boxes/0"), std::string::npos);

    Maze cone = closedRoom();
    cone.cones.push_back({{0.0, -0.2}, 0.05});  // touches the rear of the body
    issues = validateMaze(cone);
    ASSERT_TRUE(hasErrors(issues));
    EXPECT_NE(issues[0].message.find("/cones/0"), std::string::npos);
}

TEST(MazeValidator, OverlapFollowsTheBodyOutline) {
    Maze maze = closedRoom();
    maze.walls = {{{-1.0, 0.15}, {1.0, 0.15}}};  // 150 mm ahead of the centre
    std::string what;
    // Facing north the body reaches 160 mm forward: overlap.
    EXPECT_TRUE(robotOverlapsObstacle(maze, Pose2{{0, 0}, std::numbers::pi / 2}, &what));
    EXPECT_EQ(what, "/walls/0");
    // Facing east it reaches 139.5 mm to the side: clear.
    EXPECT_FALSE(robotOverlapsObstacle(maze, Pose2{{0, 0}, 0.0}));
    // Facing south the rear (170 mm) is toward the wall.
    EXPECT_TRUE(robotOverlapsObstacle(maze, Pose2{{0, 0}, -std::numbers::pi / 2}));
    maze.walls = {{{-1.0, 0.175}, {1.0, 0.175}}};
    EXPECT_FALSE(robotOverlapsObstacle(maze, Pose2{{0, 0}, -std::numbers::pi / 2}));
}

TEST(MazeValidator, StartInsideTheExitIsAWarning) {
    Maze maze = closedRoom();
    maze.exit = {{-0.5, -0.5}, {0.5, 0.5}};
    const auto issues = validateMaze(maze);
    EXPECT_FALSE(hasErrors(issues));
    ASSERT_FALSE(issues.empty());
    EXPECT_EQ(issues[0].place, "/start/position");
    EXPECT_EQ(issues[0].severity, Issue::Severity::Warning);
}

TEST(MazeValidator, DegenerateItems) {
    Maze maze = closedRoom();
    maze.walls.push_back({{1.0, -1.0}, {1.0005, -1.0}});  // 0.5 mm: below the 1 mm minimum
    maze.boxes.push_back({{-1.0, -1.0}, {0.3, 0.0}, 0.0});
    maze.cones.push_back({{-1.0, 1.0}, 0.0});
    Issues issues;
    checkDegenerateItems(maze, issues);
    ASSERT_EQ(issues.size(), 3u);
    EXPECT_EQ(issues[0].place, "/walls/4");
    EXPECT_EQ(issues[1].place, "/boxes/0/size");
    EXPECT_EQ(issues[2].place, "/cones/0/radius");
    // A wall of exactly the minimum length is fine.
    Maze ok = closedRoom();
    ok.walls.push_back({{0.0, -1.0}, {kMinWallLengthM, -1.0}});
    issues.clear();
    checkDegenerateItems(ok, issues);
    EXPECT_TRUE(issues.empty());
}

Issues narrowPassageWarnings(const Maze& maze, double protectMm = kPaperProtectMm) {
    Issues issues;
    checkNarrowPassages(maze, issues, protectMm);
    return issues;
}

TEST(MazeValidator, TheProtectionDistanceIsTheSimulationDefault) {
    EXPECT_EQ(SimulationParams{}.protectMm, kPaperProtectMm);
}

TEST(MazeValidator, ANeededPassageNarrowerThanTheRobotPlusTheProtectionWarnsNamingBothWalls) {
    // The way to the exit leads through the doorway; 279 mm + 2 x 170 mm = 619 mm.
    const auto issues = validateMaze(roomWithGap(0.5));
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].severity, Issue::Severity::Warning);
    EXPECT_EQ(issues[0].place, "/walls/4");
    EXPECT_NE(issues[0].message.find("between /walls/4 and /walls/5 at (800, 0) mm"),
              std::string::npos)
        << issues[0].message;
    EXPECT_NE(issues[0].message.find("500 mm wide"), std::string::npos) << issues[0].message;
    EXPECT_NE(issues[0].message.find("619 mm"), std::string::npos) << issues[0].message;
    EXPECT_EQ(narrowPassageWarnings(roomWithGap(0.615)).size(), 1u);
    EXPECT_TRUE(narrowPassageWarnings(roomWithGap(0.625)).empty());
    EXPECT_TRUE(validateMaze(roomWithGap(0.625)).empty());
    // The bound follows the protection distance the run uses; without protection, no warning.
    EXPECT_TRUE(narrowPassageWarnings(roomWithGap(0.5), 100.0).empty());   // 479 mm
    EXPECT_EQ(narrowPassageWarnings(roomWithGap(0.5), 120.0).size(), 1u);  // 519 mm
    EXPECT_TRUE(validateMaze(roomWithGap(0.5), 0.0).empty());
}

TEST(MazeValidator, ANarrowGapWithAWiderWayAroundItIsNotNeeded) {
    // A second, 900 mm doorway in the same wall: the robot never has to squeeze through.
    Maze maze = roomWithGap(0.5);
    maze.walls[4].toM.y() = -1.4;
    maze.walls.push_back({{0.8, -0.5}, {0.8, -0.25}});  // the doorway from -1.4 to -0.5
    EXPECT_TRUE(validateMaze(maze).empty());
    // A narrow dead end off the way is not needed either.
    Maze deadEnd = closedRoom();
    deadEnd.walls.push_back({{-1.8, -0.25}, {-0.8, -0.25}});
    deadEnd.walls.push_back({{-1.8, 0.25}, {-0.8, 0.25}});
    EXPECT_TRUE(validateMaze(deadEnd).empty());
    EXPECT_EQ(findNarrowPassages(deadEnd, amigo::kWidthM, 0.619, amigo::kWidthM / 2).size(), 1u);
}

TEST(MazeValidator, NarrowPassagesBetweenBoxesConesAndWallsMeasureFromTheSurfaces) {
    Maze maze = closedRoom();
    maze.boxes.push_back({{-1.0, 1.0}, {0.4, 0.4}, 45.0});  // corner at x = -1 + 0.2 sqrt 2
    maze.cones.push_back({{-0.1, 1.0}, 0.1});               // 0.4 - 0.28284 m from the corner
    maze.cones.push_back({{1.0, -1.5}, 0.1});               // 0.4 m from the wall y = -2
    const auto passages = findNarrowPassages(maze, amigo::kWidthM, 0.619, amigo::kWidthM / 2);
    ASSERT_EQ(passages.size(), 2u);
    EXPECT_EQ(passages[0].firstItem, "/walls/0");  // narrowest first
    EXPECT_EQ(passages[0].secondItem, "/cones/1");
    EXPECT_NEAR(passages[0].widthM(), 0.4, 1e-9);
    EXPECT_NEAR(passages[0].fromM.y(), -2.0, 1e-9);
    EXPECT_NEAR(passages[0].toM.y(), -1.6, 1e-9);
    EXPECT_EQ(passages[1].firstItem, "/boxes/0");
    EXPECT_EQ(passages[1].secondItem, "/cones/0");
    EXPECT_NEAR(passages[1].widthM(), 0.9 - 0.2 * std::numbers::sqrt2 - 0.1, 1e-9);
}

TEST(MazeValidator, ConeRowsAndPolylineCornersAreNoPassages) {
    // Neighbouring cones leave 60 mm (no passage: the robot does not fit); every second cone is
    // 360 mm apart but the cone between them fills that gap.
    Maze coneRow = closedRoom();
    for (int k = 0; k <= 12; ++k)  // wall to wall: 80 mm from the end cones to the room's walls
        coneRow.cones.push_back({{-1.8 + k * 0.3, 1.0}, 0.12});
    EXPECT_TRUE(findNarrowPassages(coneRow, amigo::kWidthM, 0.619, amigo::kWidthM / 2).empty());
    // An octagon of 450 mm sides: sides two apart meet the side between them at its ends.
    Maze octagon = closedRoom();
    const double radiusM = 0.45 / (2 * std::sin(std::numbers::pi / 8));
    for (int k = 0; k < 8; ++k) {
        auto corner = [radiusM](int i) {
            const double a = i * std::numbers::pi / 4;
            return Vec2{radiusM * std::cos(a), radiusM * std::sin(a)};
        };
        octagon.walls.push_back({corner(k), corner(k + 1)});
    }
    EXPECT_TRUE(findNarrowPassages(octagon, amigo::kWidthM, 0.619, amigo::kWidthM / 2).empty());
    // The same cones with one taken out and the next moved: that one gap is a passage.
    coneRow.cones.erase(coneRow.cones.begin() + 6);
    coneRow.cones[6].centerM.x() -= 0.06;  // 0.6 - 0.06 - 0.24 = 0.30 m between the cones
    const auto passages = findNarrowPassages(coneRow, amigo::kWidthM, 0.619, amigo::kWidthM / 2);
    ASSERT_EQ(passages.size(), 1u);
    EXPECT_EQ(passages[0].firstItem, "/cones/5");
    EXPECT_EQ(passages[0].secondItem, "/cones/6");
    EXPECT_NEAR(passages[0].widthM(), 0.30, 1e-9);
}

TEST(MazeValidator, TheSpiralsHaveNoNarrowPassagesUnlessTheirCorridorsAreNarrow) {
    for (const auto style : {SpiralSpec::Style::Walls, SpiralSpec::Style::ConesAndBoxes}) {
        SpiralSpec spec;
        spec.style = style;
        EXPECT_TRUE(narrowPassageWarnings(makeSpiral(spec)).empty());
    }
    SpiralSpec narrow;
    narrow.corridorWidthM = 0.55;
    const auto issues = narrowPassageWarnings(makeSpiral(narrow));
    EXPECT_FALSE(issues.empty());
    for (const auto& issue : issues)
        EXPECT_EQ(issue.severity, Issue::Severity::Warning);
}

TEST(MazeValidator, ManyNarrowPassagesAreListedUpToALimitAndCounted) {
    // Four walls across the room, each with three 450 mm doorways: 12 passages on the way.
    Maze maze = closedRoom();
    for (const double x : {-1.3, -0.65, 0.65, 1.3}) {
        double fromY = -2.0;
        for (const double doorY : {-1.2, 0.0, 1.2}) {
            maze.walls.push_back({{x, fromY}, {x, doorY - 0.225}});
            fromY = doorY + 0.225;
        }
        maze.walls.push_back({{x, fromY}, {x, 2.0}});
    }
    maze.exit = {{1.5, -1.8}, {1.9, 1.8}};
    const auto issues = validateMaze(maze);
    ASSERT_EQ(issues.size(), kMaxNarrowPassageWarnings + 1);
    EXPECT_NE(issues.front().message.find("450 mm wide"), std::string::npos);
    EXPECT_EQ(issues.back().place, "");
    EXPECT_NE(issues.back().message.find("2 more passages are narrower than 619 mm"),
              std::string::npos)
        << issues.back().message;
}

TEST(MazeValidator, EmptyExitRegion) {
    Maze maze = closedRoom();
    maze.exit = {{1.0, 1.0}, {1.0, 1.5}};
    Issues issues;
    checkExitRegion(maze, issues);
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].place, "/exit");
    EXPECT_TRUE(hasErrors(validateMaze(maze)));
}

/// A 0.5 m corridor from the start at the origin to an exit `lengthM` away along x, closed at
/// both ends, inside a square of side `extentM` (so that the maze is that wide); `gapM` > 0 puts
/// a wall across the corridor halfway with a gap of that width.
Maze corridorInWideSquare(double extentM, double lengthM, double gapM = 0.0) {
    Maze maze;
    maze.name = "wide";
    const double h = extentM / 2.0;
    maze.walls = {{{-h, -h}, {h, -h}}, {{h, -h}, {h, h}}, {{h, h}, {-h, h}}, {{-h, h}, {-h, -h}}};
    maze.walls.push_back({{-1.0, -0.25}, {lengthM + 0.5, -0.25}});
    maze.walls.push_back({{-1.0, 0.25}, {lengthM + 0.5, 0.25}});
    maze.walls.push_back({{-1.0, -0.25}, {-1.0, 0.25}});
    maze.walls.push_back({{lengthM + 0.5, -0.25}, {lengthM + 0.5, 0.25}});
    if (gapM > 0.0) {
        const double x = lengthM / 2.0;
        maze.walls.push_back({{x, -0.25}, {x, 0.25 - gapM}});
    }
    maze.start = {{0.0, 0.0}, 0.0};
    maze.exit = {{lengthM - 0.5, -0.2}, {lengthM, 0.2}};
    return maze;
}

TEST(MazeValidator, ReachabilityIsRightForMazesOfAnyExtent) {
    // Over ~150 m the grid once coarsened to cells wider than such a corridor and called its exit
    // unreachable; it now keeps its 5 cm cells at any extent.
    for (const double extentM : {10.0, 400.0, 1998.0}) {
        const Maze open = corridorInWideSquare(extentM, 4.0);
        const ReachabilityGrid grid(open, amigo::kWidthM / 2);
        EXPECT_TRUE(grid.checked()) << extentM;
        EXPECT_DOUBLE_EQ(grid.cellSizeM(), 0.05) << extentM;
        EXPECT_TRUE(grid.exitReachable()) << extentM;
        EXPECT_FALSE(hasErrors(validateMaze(open))) << extentM;
        for (const Issue& issue : validateMaze(open))
            EXPECT_EQ(issue.message.find("cannot be reached"), std::string::npos) << extentM;
        // A 0.2 m gap across the corridor stops the 279 mm robot, at any extent.
        EXPECT_FALSE(ReachabilityGrid(corridorInWideSquare(extentM, 4.0, 0.2), amigo::kWidthM / 2)
                         .exitReachable())
            << extentM;
        EXPECT_TRUE(ReachabilityGrid(corridorInWideSquare(extentM, 4.0, 0.45), amigo::kWidthM / 2)
                        .exitReachable())
            << extentM;
    }
}

TEST(MazeValidator, AMazeTooLargeToCheckSaysSoInsteadOfCallingTheExitUnreachable) {
    // The editor lets an item be dragged arbitrarily far; the grid does not try 10^12 cells.
    Maze maze = closedRoom();
    maze.walls.push_back({{-1e9, 5.0}, {1e9, 5.0}});
    EXPECT_FALSE(ReachabilityGrid(maze, amigo::kWidthM / 2).checked());
    const Issues issues = validateMaze(maze);
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].severity, Issue::Severity::Warning);
    EXPECT_NE(issues[0].message.find("too large to check"), std::string::npos);
}

}  // namespace
}  // namespace qnav
