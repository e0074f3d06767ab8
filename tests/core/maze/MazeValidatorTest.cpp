// Semantic checks on a maze value: errors make it unusable, an unreachable exit is a warning.
#include "core/maze/MazeValidator.h"

#include "core/maze/MazeJson.h"
#include "core/maze/ReachabilityGrid.h"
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

int count(const std::vector<MazeIssue>& issues, MazeIssue::Severity severity) {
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
    EXPECT_EQ(issues[0].severity, MazeIssue::Severity::Warning);
    EXPECT_EQ(issues[0].place, "/exit");
    EXPECT_NE(issues[0].message.find("cannot be reached"), std::string::npos);
    // The loader still returns the maze, with the warning.
    const auto loaded = parseMazeJson(mazeToJson(maze));
    ASSERT_TRUE(loaded.ok());
    ASSERT_EQ(loaded.issues.size(), 1u);
    EXPECT_EQ(loaded.issues[0].severity, MazeIssue::Severity::Warning);
}

TEST(MazeValidator, AGapNarrowerThanTheRobotBlocksTheWay) {
    // The body is 279 mm wide: a 200 mm gap stops it, a 600 mm gap does not.
    const auto narrow = validateMaze(roomWithGap(0.2));
    EXPECT_FALSE(hasErrors(narrow));
    EXPECT_EQ(count(narrow, MazeIssue::Severity::Warning), 1);
    EXPECT_FALSE(ReachabilityGrid(roomWithGap(0.2), amigo::kWidthM / 2).exitReachable());
    EXPECT_TRUE(validateMaze(roomWithGap(0.6)).empty());
    EXPECT_TRUE(ReachabilityGrid(roomWithGap(0.6), amigo::kWidthM / 2).exitReachable());
}

TEST(MazeValidator, BoxesAndConesBlockTheWayToo) {
    Maze boxed = roomWithGap(0.6);
    boxed.boxes.push_back({{0.8, 0.0}, {0.2, 0.7}, 0.0});
    EXPECT_EQ(count(validateMaze(boxed), MazeIssue::Severity::Warning), 1);
    Maze coned = roomWithGap(0.6);
    coned.cones.push_back({{0.8, 0.0}, 0.2});
    EXPECT_EQ(count(validateMaze(coned), MazeIssue::Severity::Warning), 1);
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
    EXPECT_EQ(issues[0].severity, MazeIssue::Severity::Warning);
}

TEST(MazeValidator, DegenerateItems) {
    Maze maze = closedRoom();
    maze.walls.push_back({{1.0, -1.0}, {1.0005, -1.0}});  // 0.5 mm: below the 1 mm minimum
    maze.boxes.push_back({{-1.0, -1.0}, {0.3, 0.0}, 0.0});
    maze.cones.push_back({{-1.0, 1.0}, 0.0});
    std::vector<MazeIssue> issues;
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

TEST(MazeValidator, EmptyExitRegion) {
    Maze maze = closedRoom();
    maze.exit = {{1.0, 1.0}, {1.0, 1.5}};
    std::vector<MazeIssue> issues;
    checkExitRegion(maze, issues);
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].place, "/exit");
    EXPECT_TRUE(hasErrors(validateMaze(maze)));
}

TEST(MazeValidator, ReachabilityGridStaysBoundedForHugeMazes) {
    Maze maze = closedRoom();
    maze.walls.push_back({{-999.0, -999.0}, {999.0, 999.0}});
    const ReachabilityGrid grid(maze, amigo::kWidthM / 2);
    EXPECT_LE(static_cast<long long>(grid.columns()) * grid.rows(), 1'200'000LL);
    EXPECT_GT(grid.cellSizeM(), 0.05);
}

}  // namespace
}  // namespace qnav
