#include "core/maze/MazeValidator.h"

#include "core/maze/ReachabilityGrid.h"
#include "core/robot/AmigoBot.h"

#include <cmath>

namespace qnav {

namespace {

void error(std::vector<MazeIssue>& issues, std::string place, std::string message) {
    issues.push_back({MazeIssue::Severity::Error, std::move(place), std::move(message)});
}

std::string item(const char* array, std::size_t i) {
    return std::string("/") + array + "/" + std::to_string(i);
}

template <std::size_t N>
bool pointInConvex(const Vec2& p, const std::array<Vec2, N>& polygon) {
    // Counter-clockwise convex polygon: p is inside when it is left of every edge.
    for (std::size_t i = 0; i < N; ++i)
        if (cross2(polygon[(i + 1) % N] - polygon[i], p - polygon[i]) < 0.0) return false;
    return true;
}

template <std::size_t N>
bool segmentTouchesPolygon(const Vec2& a, const Vec2& b, const std::array<Vec2, N>& polygon) {
    if (pointInConvex(a, polygon) || pointInConvex(b, polygon)) return true;
    for (std::size_t i = 0; i < N; ++i)
        if (segmentsIntersect(a, b, polygon[i], polygon[(i + 1) % N])) return true;
    return false;
}

}  // namespace

bool robotOverlapsObstacle(const Maze& maze, const Pose2& pose, std::string* what) {
    std::array<Vec2, 8> body{};
    const auto outline = amigo::bodyOutline();
    for (std::size_t i = 0; i < outline.size(); ++i) body[i] = toWorld(pose, outline[i]);
    auto found = [&](std::string place) {
        if (what) *what = std::move(place);
        return true;
    };
    for (std::size_t i = 0; i < maze.walls.size(); ++i)
        if (segmentTouchesPolygon(maze.walls[i].fromM, maze.walls[i].toM, body))
            return found(item("walls", i));
    for (std::size_t i = 0; i < maze.boxes.size(); ++i) {
        auto corners = maze.boxes[i].corners();
        if (maze.boxes[i].sizeM.x() * maze.boxes[i].sizeM.y() <= 0.0) continue;
        for (std::size_t k = 0; k < 4; ++k)
            if (segmentTouchesPolygon(corners[k], corners[(k + 1) % 4], body))
                return found(item("boxes", i));
        if (pointInConvex(pose.positionM, corners)) return found(item("boxes", i));
    }
    for (std::size_t i = 0; i < maze.cones.size(); ++i) {
        const auto& cone = maze.cones[i];
        if (pointInConvex(cone.centerM, body)) return found(item("cones", i));
        for (std::size_t k = 0; k < body.size(); ++k)
            if (pointSegmentDistance(cone.centerM, body[k], body[(k + 1) % body.size()]) <=
                cone.radiusM)
                return found(item("cones", i));
    }
    return false;
}

void checkDegenerateItems(const Maze& maze, std::vector<MazeIssue>& issues) {
    for (std::size_t i = 0; i < maze.walls.size(); ++i)
        if ((maze.walls[i].toM - maze.walls[i].fromM).norm() < kMinWallLengthM)
            error(issues, item("walls", i), "the wall has zero length (from and to coincide)");
    for (std::size_t i = 0; i < maze.boxes.size(); ++i) {
        const Vec2& size = maze.boxes[i].sizeM;
        if (!(size.x() > 0.0) || !(size.y() > 0.0))
            error(issues, item("boxes", i) + "/size", "box sizes must be positive");
    }
    for (std::size_t i = 0; i < maze.cones.size(); ++i)
        if (!(maze.cones[i].radiusM > 0.0))
            error(issues, item("cones", i) + "/radius", "the cone radius must be positive");
}

void checkExitRegion(const Maze& maze, std::vector<MazeIssue>& issues) {
    const Vec2 size = maze.exit.maxM - maze.exit.minM;
    if (!(size.x() > 0.0) || !(size.y() > 0.0))
        error(issues, "/exit", "the exit region is empty: max must exceed min in x and in y");
}

void checkStartClear(const Maze& maze, std::vector<MazeIssue>& issues) {
    std::string obstacle;
    if (robotOverlapsObstacle(maze, maze.start.pose(), &obstacle))
        error(issues, "/start/position",
              "the robot (330 x 279 mm) at the start overlaps the obstacle " + obstacle);
    if (maze.exit.contains(maze.start.positionM))
        issues.push_back({MazeIssue::Severity::Warning, "/start/position",
                          "the start is inside the exit region: every episode ends at once"});
}

void checkExitReachable(const Maze& maze, std::vector<MazeIssue>& issues) {
    const ReachabilityGrid grid(maze, amigo::kWidthM / 2.0);
    if (!grid.exitReachable())
        issues.push_back({MazeIssue::Severity::Warning, "/exit",
                          "the exit cannot be reached from the start by the robot's 279 mm "
                          "wide body"});
}

std::vector<MazeIssue> validateMaze(const Maze& maze) {
    std::vector<MazeIssue> issues;
    checkDegenerateItems(maze, issues);
    checkExitRegion(maze, issues);
    if (issues.empty()) {
        checkStartClear(maze, issues);
        if (!hasErrors(issues)) checkExitReachable(maze, issues);
    }
    return issues;
}

}  // namespace qnav
