#include "core/maze/ReachabilityGrid.h"

#include <algorithm>
#include <cmath>

namespace qnav {

namespace {
constexpr double kMarginM = 1.0;
constexpr double kMaxCells = 1.0e6;

bool insidePolygon(const Vec2& p, const std::array<Vec2, 4>& polygon) {
    bool inside = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2& a = polygon[i];
        const Vec2& b = polygon[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            inside = !inside;
    }
    return inside;
}
}  // namespace

ReachabilityGrid::ReachabilityGrid(const Maze& maze, double clearanceM, double cellM) {
    Vec2 lo, hi;
    maze.bounds(lo, hi);
    lo -= Vec2{kMarginM, kMarginM};
    hi += Vec2{kMarginM, kMarginM};
    const Vec2 extent = hi - lo;
    cellM_ = std::max(cellM, std::sqrt(extent.x() * extent.y() / kMaxCells));
    originM_ = lo;
    columns_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cellM_)));
    rows_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cellM_)));
    blocked_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0);
    reached_.assign(blocked_.size(), 0);
    markObstacles(maze, clearanceM);
    floodFrom(maze.start.positionM);
    for (int row = 0; row < rows_ && !exitReachable_; ++row)
        for (int column = 0; column < columns_ && !exitReachable_; ++column)
            exitReachable_ = reached(column, row) && maze.exit.contains(cellCentre(column, row));
}

bool ReachabilityGrid::blocked(int column, int row) const {
    return blocked_[index(column, row)] != 0;
}
bool ReachabilityGrid::reached(int column, int row) const {
    return reached_[index(column, row)] != 0;
}

bool ReachabilityGrid::reachedNear(const Vec2& pointM) const {
    const int c = static_cast<int>(std::floor((pointM.x() - originM_.x()) / cellM_));
    const int r = static_cast<int>(std::floor((pointM.y() - originM_.y()) / cellM_));
    for (int row = r - 1; row <= r + 1; ++row)
        for (int column = c - 1; column <= c + 1; ++column)
            if (column >= 0 && row >= 0 && column < columns_ && row < rows_ && reached(column, row))
                return true;
    return false;
}

Vec2 ReachabilityGrid::cellCentre(int column, int row) const {
    return originM_ + Vec2{(column + 0.5) * cellM_, (row + 0.5) * cellM_};
}

void ReachabilityGrid::markObstacles(const Maze& maze, double clearanceM) {
    // Visit only the cells inside each obstacle's inflated bounding box.
    auto markWithin = [&](Vec2 lo, Vec2 hi, auto&& isBlocked) {
        lo -= Vec2{clearanceM, clearanceM};
        hi += Vec2{clearanceM, clearanceM};
        const int c0 = std::clamp(static_cast<int>(std::floor((lo.x() - originM_.x()) / cellM_)), 0,
                                  columns_ - 1);
        const int c1 = std::clamp(static_cast<int>(std::floor((hi.x() - originM_.x()) / cellM_)), 0,
                                  columns_ - 1);
        const int r0 = std::clamp(static_cast<int>(std::floor((lo.y() - originM_.y()) / cellM_)), 0,
                                  rows_ - 1);
        const int r1 = std::clamp(static_cast<int>(std::floor((hi.y() - originM_.y()) / cellM_)), 0,
                                  rows_ - 1);
        for (int row = r0; row <= r1; ++row)
            for (int column = c0; column <= c1; ++column)
                if (isBlocked(cellCentre(column, row)))
                    blocked_[index(column, row)] = 1;
    };
    // Walls: visit only the cells near the segment, sampled along it every half cell, so that a
    // long diagonal wall costs its length, not the area of its bounding box.
    for (const auto& wall : maze.walls) {
        const double length = (wall.toM - wall.fromM).norm();
        const int samples = std::max(1, static_cast<int>(std::ceil(length / (0.5 * cellM_))));
        const Vec2 halfCell{0.5 * cellM_, 0.5 * cellM_};  // markWithin adds the clearance
        for (int k = 0; k <= samples; ++k) {
            const Vec2 p =
                wall.fromM + (wall.toM - wall.fromM) * (static_cast<double>(k) / samples);
            markWithin(p - halfCell, p + halfCell, [&](const Vec2& c) {
                return pointSegmentDistance(c, wall.fromM, wall.toM) < clearanceM;
            });
        }
    }
    for (const auto& box : maze.boxes) {
        const auto corners = box.corners();
        Vec2 lo = corners[0], hi = corners[0];
        for (const auto& c : corners) {
            lo = lo.cwiseMin(c);
            hi = hi.cwiseMax(c);
        }
        markWithin(lo, hi, [&](const Vec2& p) {
            if (insidePolygon(p, corners))
                return true;
            for (std::size_t i = 0; i < 4; ++i)
                if (pointSegmentDistance(p, corners[i], corners[(i + 1) % 4]) < clearanceM)
                    return true;
            return false;
        });
    }
    for (const auto& cone : maze.cones) {
        const Vec2 r{cone.radiusM, cone.radiusM};
        markWithin(cone.centerM - r, cone.centerM + r, [&](const Vec2& p) {
            return (p - cone.centerM).norm() < cone.radiusM + clearanceM;
        });
    }
}

void ReachabilityGrid::floodFrom(const Vec2& startM) {
    const int c = static_cast<int>(std::floor((startM.x() - originM_.x()) / cellM_));
    const int r = static_cast<int>(std::floor((startM.y() - originM_.y()) / cellM_));
    if (c < 0 || r < 0 || c >= columns_ || r >= rows_)
        return;
    std::vector<std::pair<int, int>> stack{{c, r}};
    // The start cell itself may be marked blocked by rounding when the robot starts close to a
    // wall; the validator has already checked the real footprint, so start from it regardless.
    reached_[index(c, r)] = 1;
    while (!stack.empty()) {
        const auto [column, row] = stack.back();
        stack.pop_back();
        constexpr int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
            const int nc = column + dc[k], nr = row + dr[k];
            if (nc < 0 || nr < 0 || nc >= columns_ || nr >= rows_)
                continue;
            const auto i = index(nc, nr);
            if (blocked_[i] || reached_[i])
                continue;
            reached_[i] = 1;
            stack.emplace_back(nc, nr);
        }
    }
}

}  // namespace qnav
