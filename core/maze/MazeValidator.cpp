#include "core/maze/MazeValidator.h"

#include "core/common/Translatable.h"

#include "core/maze/NarrowPassages.h"
#include "core/maze/ReachabilityGrid.h"
#include "core/robot/AmigoBot.h"

#include <cmath>
#include <cstdio>

namespace qnav {

namespace {

void error(Issues& issues, std::string place, std::string message) {
    issues.push_back({Issue::Severity::Error, std::move(place), std::move(message)});
}

std::string item(const char* array, std::size_t i) {
    return std::string("/") + array + "/" + std::to_string(i);
}

template <std::size_t N>
bool segmentTouchesPolygon(const Vec2& a, const Vec2& b, const std::array<Vec2, N>& polygon) {
    if (pointInConvex(a, polygon) || pointInConvex(b, polygon))
        return true;
    for (std::size_t i = 0; i < N; ++i)
        if (segmentsIntersect(a, b, polygon[i], polygon[(i + 1) % N]))
            return true;
    return false;
}

}  // namespace

bool robotOverlapsObstacle(const Maze& maze, const Pose2& pose, std::string* what) {
    std::array<Vec2, 8> body{};
    const auto outline = amigo::bodyOutline();
    for (std::size_t i = 0; i < outline.size(); ++i)
        body[i] = toWorld(pose, outline[i]);
    auto found = [&](std::string place) {
        if (what)
            *what = std::move(place);
        return true;
    };
    for (std::size_t i = 0; i < maze.walls.size(); ++i)
        if (segmentTouchesPolygon(maze.walls[i].fromM, maze.walls[i].toM, body))
            return found(item("walls", i));
    for (std::size_t i = 0; i < maze.boxes.size(); ++i) {
        auto corners = maze.boxes[i].corners();
        if (maze.boxes[i].sizeM.x() * maze.boxes[i].sizeM.y() <= 0.0)
            continue;
        for (std::size_t k = 0; k < 4; ++k)
            if (segmentTouchesPolygon(corners[k], corners[(k + 1) % 4], body))
                return found(item("boxes", i));
        if (pointInConvex(pose.positionM, corners))
            return found(item("boxes", i));
    }
    for (std::size_t i = 0; i < maze.cones.size(); ++i) {
        const auto& cone = maze.cones[i];
        if (pointInConvex(cone.centerM, body))
            return found(item("cones", i));
        for (std::size_t k = 0; k < body.size(); ++k)
            if (pointSegmentDistance(cone.centerM, body[k], body[(k + 1) % body.size()]) <=
                cone.radiusM)
                return found(item("cones", i));
    }
    return false;
}

void checkDegenerateItems(const Maze& maze, Issues& issues) {
    for (std::size_t i = 0; i < maze.walls.size(); ++i)
        if ((maze.walls[i].toM - maze.walls[i].fromM).norm() < kMinWallLengthM)
            error(issues, item("walls", i),
                  QNAV_TRANSLATABLE("MazeProblems",
                                    "the wall has zero length (from and to coincide)"));
    for (std::size_t i = 0; i < maze.boxes.size(); ++i) {
        const Vec2& size = maze.boxes[i].sizeM;
        if (!(size.x() > 0.0) || !(size.y() > 0.0))
            error(issues, item("boxes", i) + "/size",
                  QNAV_TRANSLATABLE("MazeProblems", "box sizes must be positive"));
    }
    for (std::size_t i = 0; i < maze.cones.size(); ++i)
        if (!(maze.cones[i].radiusM > 0.0))
            error(issues, item("cones", i) + "/radius",
                  QNAV_TRANSLATABLE("MazeProblems", "the cone radius must be positive"));
}

void checkExitRegion(const Maze& maze, Issues& issues) {
    const Vec2 size = maze.exit.maxM - maze.exit.minM;
    if (!(size.x() > 0.0) || !(size.y() > 0.0))
        error(issues, "/exit",
              QNAV_TRANSLATABLE("MazeProblems",
                                "the exit region is empty: max must exceed min in x and in y"));
}

void checkStartClear(const Maze& maze, Issues& issues) {
    std::string obstacle;
    if (robotOverlapsObstacle(maze, maze.start.pose(), &obstacle))
        issues.push_back(templatedIssue(
            Issue::Severity::Error, "/start/position",
            QNAV_TRANSLATABLE("MazeProblems",
                              "the robot (330 x 279 mm) at the start overlaps the obstacle %1"),
            {obstacle}));
    if (maze.exit.contains(maze.start.positionM))
        issues.push_back(
            {Issue::Severity::Warning, "/start/position",
             QNAV_TRANSLATABLE("MazeProblems",
                               "the start is inside the exit region: every episode ends at once")});
}

void checkExitReachable(const Maze& maze, Issues& issues) {
    const ReachabilityGrid grid(maze, amigo::kWidthM / 2.0);
    if (!grid.checked())
        issues.push_back(
            {Issue::Severity::Warning, "/exit",
             QNAV_TRANSLATABLE("MazeProblems",
                               "the maze is too large to check whether the exit can be reached")});
    else if (!grid.exitReachable())
        issues.push_back(
            {Issue::Severity::Warning, "/exit",
             QNAV_TRANSLATABLE(
                 "MazeProblems",
                 "the exit cannot be reached from the start by the robot's 279 mm wide body")});
}

void checkNarrowPassages(const Maze& maze, Issues& issues, double protectMm) {
    if (!(protectMm > 0.0))
        return;
    const double halfWidthM = amigo::kWidthM / 2.0;
    // Where the shell keeps the protection distance from everything, the robot passes without a
    // protective move. If such room leads from the start to the exit, the robot never needs a
    // narrow passage; if the robot cannot reach the exit at all, checkExitReachable says so.
    // A 10 cm grid is fine enough for that room and keeps the check cheap for large mazes.
    constexpr double kComfortCellM = 0.10;
    if (ReachabilityGrid(maze, halfWidthM + protectMm / 1000.0, kComfortCellM).exitReachable())
        return;
    const ReachabilityGrid robot(maze, halfWidthM);
    if (!robot.exitReachable())
        return;
    const double robotMm = amigo::kWidthM * 1000.0;
    const double neededMm = robotMm + 2.0 * protectMm;
    std::vector<Passage> passages =
        findNarrowPassages(maze, amigo::kWidthM, neededMm / 1000.0, halfWidthM);
    // Only the passages the robot can get to: not those of a closed-off part of the maze.
    std::erase_if(passages, [&robot](const Passage& p) {
        return !robot.reachedNear(p.sidesM[0]) && !robot.reachedNear(p.sidesM[1]);
    });
    for (std::size_t i = 0; i < passages.size() && i < kMaxNarrowPassageWarnings; ++i) {
        const Passage& p = passages[i];
        const Vec2 middle = (p.fromM + p.toM) / 2.0;
        const auto fixed = [](double v, int decimals) {
            char text[64];
            std::snprintf(text, sizeof text, "%.*f", decimals, v);
            return std::string(text);
        };
        issues.push_back(templatedIssue(
            Issue::Severity::Warning, p.firstItem,
            QNAV_TRANSLATABLE("MazeProblems",
                              "the passage between %1 and %2 at (%3, %4) mm is %5 mm wide, under "
                              "%6 mm (robot %7 mm + 2 x %8 mm protection) and on the only way to "
                              "the exit: the robot backs up there instead of passing"),
            {p.firstItem, p.secondItem, std::to_string(std::lround(middle.x() * 1000.0)),
             std::to_string(std::lround(middle.y() * 1000.0)), fixed(p.widthM() * 1000.0, 0),
             fixed(neededMm, 0), fixed(robotMm, 0), fixed(protectMm, 0)}));
    }
    if (passages.size() > kMaxNarrowPassageWarnings)
        issues.push_back(templatedIssue(
            Issue::Severity::Warning, "",
            QNAV_TRANSLATABLE("MazeProblems", "%1 more passages are narrower than %2 mm"),
            {std::to_string(passages.size() - kMaxNarrowPassageWarnings),
             std::to_string(static_cast<int>(std::lround(neededMm)))}));
}

Issues validateMaze(const Maze& maze, double protectMm) {
    Issues issues;
    checkDegenerateItems(maze, issues);
    checkExitRegion(maze, issues);
    if (issues.empty()) {
        checkStartClear(maze, issues);
        if (!hasErrors(issues)) {
            checkExitReachable(maze, issues);
            checkNarrowPassages(maze, issues, protectMm);
        }
    }
    return issues;
}

}  // namespace qnav
